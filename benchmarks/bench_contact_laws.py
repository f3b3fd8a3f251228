"""Wall time of the contact-law calibrations (target contact_laws), one job at a time,
as the pipeline runs them, before and after a change, with the numbers compared.

Run:  python benchmarks/bench_contact_laws.py [--rounds 3] [--config full ci]
                                              [--before-src PATH] [--jobs NAME ...]
                                              [--cold]

Each job (a family of config/contact_laws.yaml, or the mesh study) runs in a fresh
Python process, as ``workflow/scripts/study.py`` runs it: the study function of
``granular.studies.contact_laws`` called with the rule's config block (``mesh``
merged in) and the material table, BLAS on one thread (snakemake sets
``OPENBLAS_NUM_THREADS`` to the rule's threads, 1 here). ``--config ci`` merges
.test/config/contact_laws.yaml over the defaults (mappings merged, lists replaced), as
the CI workflow does. Reported per job: the process's wall time (imports included;
compiled kernels loaded from numba's cache) and the study call's own, min and median
over the rounds. With ``--before-src`` (the ``src`` folder of the code to compare
with) each round runs that code and this one back to back, job by job, so that the
machine's load (2 shared cores) falls on both alike, and the largest relative move
of every data variable between the two datasets is reported. ``--cold`` also times
one run of each job with an empty numba cache (a fresh clone's first run compiles
the kernels).

Prints Markdown and writes benchmarks/contact_laws.md.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
KINDS = {"tube": "tubes", "core_shell": "composites", "sandwich": "composites"}

RUNNER = """
import json, sys, time
t0 = time.perf_counter()
from granular.base.materials import load_materials
import granular.studies.contact_laws as CL
cfg, func, out, materials = json.loads(sys.argv[1])
t1 = time.perf_counter()
ds = getattr(CL, func)(cfg, materials=load_materials(materials))
t2 = time.perf_counter()
ds.attrs.pop("git_commit", None)
ds.to_netcdf(out)
print(json.dumps({"study": t2 - t1, "imports": t1 - t0, "module": CL.__file__}))
"""


def _merge(a: dict, b: dict) -> dict:
    out = copy.deepcopy(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k),
                                                                           dict) else v
    return out


def _jobs(config: str) -> dict[str, tuple[dict, str]]:
    """Job name -> (study config, study function), as the rules build them."""
    cl = yaml.safe_load((REPO / "config" / "contact_laws.yaml").read_text())
    if config == "ci":
        cl = _merge(cl, yaml.safe_load((REPO / ".test" / "config" /
                                        "contact_laws.yaml").read_text()))
    cl = cl["contact_laws"]
    jobs = {f: ({**b, "mesh": cl["mesh"]}, KINDS[b["kind"]])
            for f, b in cl["families"].items()}
    jobs["mesh_study"] = ({**cl["mesh_study"], "mesh": cl["mesh"]}, "mesh_study")
    return jobs


def _run(src: Path, cfg: dict, func: str, out: Path, cache: str | None = None) -> dict:
    """One job in a fresh process on the package at ``src``; its times [s]."""
    env = {**os.environ, "PYTHONPATH": str(src)}
    for v in ("OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS",
              "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS"):
        env[v] = "1"
    if cache is not None:
        env["NUMBA_CACHE_DIR"] = cache
    arg = json.dumps([cfg, func, str(out), str(REPO / "config" / "materials.yaml")])
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-c", RUNNER, arg], env=env,
                         capture_output=True, text=True)
    if res.returncode:
        raise RuntimeError(f"job failed on {src}:\n{res.stderr[-3000:]}")
    wall = time.perf_counter() - t0
    info = json.loads(res.stdout.strip().splitlines()[-1])
    if not info["module"].startswith(str(src)):
        raise RuntimeError(f"ran {info['module']}, not the package at {src}")
    return {"wall": wall, "study": info["study"]}


def _largest_move(a: Path, b: Path) -> tuple[float, str]:
    """Largest relative difference of any data variable between two datasets."""
    A, B = xr.load_dataset(a), xr.load_dataset(b)
    worst, which = 0.0, ""
    for v in A.data_vars:
        x, y = A[v].values, B[v].values
        if x.dtype.kind not in "fiu":
            if not np.array_equal(x, y):
                return float("inf"), v
            continue
        x, y = x.astype(float), y.astype(float)
        if not np.array_equal(np.isnan(x), np.isnan(y)):
            return float("inf"), v
        ok = ~np.isnan(x)
        d = np.abs(x[ok] - y[ok])
        rel = np.where(x[ok] != 0, d / np.where(x[ok] != 0, np.abs(x[ok]), 1.0), d)
        m = float(rel.max()) if rel.size else 0.0
        if m > worst:
            worst, which = m, v
    return worst, which


def _stats(xs: list[float]) -> str:
    return f"{min(xs):.1f} / {statistics.median(xs):.1f}"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--config", nargs="+", default=["full", "ci"], choices=["full", "ci"])
    ap.add_argument("--before-src", type=Path, default=None)
    ap.add_argument("--jobs", nargs="*", default=None)
    ap.add_argument("--cold", action="store_true")
    ap.add_argument("--out", type=Path, default=HERE / "contact_laws.md")
    args = ap.parse_args()
    after = REPO / "src"
    trees = {"after": after} if args.before_src is None else {
        "before": args.before_src.resolve(), "after": after}
    lines = ["# Contact-law calibrations: wall time per job", "",
             f"`python benchmarks/bench_contact_laws.py --rounds {args.rounds} --config "
             f"{' '.join(args.config)}" + (" --before-src ..." if args.before_src else "")
             + "`: each job in a fresh process, BLAS on one thread, the two codes back "
             "to back job by job in each round. Times in s, min / median over "
             f"{args.rounds} rounds: the process (imports and numba cache load "
             "included) and, in brackets, the study call alone.", ""]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for config in args.config:
            jobs = _jobs(config)
            names = args.jobs or list(jobs)
            times = {(n, k): [] for n in names for k in trees}
            moves: dict[str, tuple[float, str]] = {}
            for r in range(args.rounds):
                for n in names:
                    cfg, func = jobs[n]
                    for k, src in trees.items():
                        out = tmp / f"{config}_{n}_{k}.nc"
                        t = _run(src, cfg, func, out)
                        times[(n, k)].append(t)
                        print(f"round {r + 1} {config} {n} {k}: {t['wall']:.1f} s "
                              f"(study {t['study']:.1f} s)", flush=True)
                    if "before" in trees and r == 0:
                        moves[n] = _largest_move(tmp / f"{config}_{n}_before.nc",
                                                 tmp / f"{config}_{n}_after.nc")
            head = "| job | " + " | ".join(f"{k} [s]" for k in trees)
            if "before" in trees:
                head += " | speed-up (median) | largest relative move (variable) |"
            else:
                head += " |"
            lines += [f"## {config} configuration", "", head,
                      "|" + " --- |" * (head.count("|") - 1)]
            for n in names:
                row = f"| {n} |"
                for k in trees:
                    ts = times[(n, k)]
                    row += (f" {_stats([t['wall'] for t in ts])} "
                            f"({_stats([t['study'] for t in ts])}) |")
                if "before" in trees:
                    med = {k: statistics.median(t["wall"] for t in times[(n, k)])
                           for k in trees}
                    mv, var = moves[n]
                    row += f" {med['before'] / med['after']:.1f}x | {mv:.1e} ({var}) |"
                lines.append(row)
            lines.append("")
            if args.cold:
                lines += [f"Cold numba cache ({config}, one run each, s):", ""]
                for n in names:
                    cfg, func = jobs[n]
                    with tempfile.TemporaryDirectory() as cache:
                        t = _run(after, cfg, func, tmp / "cold.nc", cache=cache)
                    lines.append(f"- {n}: {t['wall']:.1f} ({t['study']:.1f})")
                lines.append("")
    text = "\n".join(lines)
    print(text)
    args.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
