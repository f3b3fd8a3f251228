"""CPU of the work-precision study (target ``numerics``), scene by scene and call by call.

Run:  python benchmarks/bench_numerics_study.py [--ci] [--calibration PATH]
          [--scenes a,b] [--out FILE]

Builds every scene's study config as ``workflow/rules/numerics.smk`` does (the chapter
blocks filled in from ``config/<chapter>.yaml``; ``--ci`` lays ``.test/config/*.yaml``
over them as ``snakemake --configfile`` does) and runs
:func:`granular.studies.numerics.work_precision` on each, one after another in this
process, after one untimed warm-up (numba's cache load, which every pipeline job pays
once at its start). It reports each scene's CPU (process) time and where it goes: every
call of the kernel path (``run_fixed``) and of scipy (``run_scipy``) is timed, grouped by
what it is (reference, reference check, warm-up, sweep point, default), so a cut can be
aimed at the largest share.

The machine is shared (2 cores, other sessions' jobs): CPU time, not wall time, is
compared; numbers repeat to about 10-20 % between runs. Prints Markdown and writes it to
``--out`` (default: benchmarks/numerics_study.md for the full configuration,
benchmarks/numerics_study_ci.md with ``--ci``).

``--calibration``: the tube calibration the hollow-cylinder scene builds on (a
``results/contact_laws/tubes_al6061.nc`` of the same configuration); without it that
scene is left out.
"""

from __future__ import annotations

import argparse
import copy
import os
import time
from collections import defaultdict
from pathlib import Path

import yaml

from granular.studies import numerics as wp

HERE = Path(__file__).resolve().parent
REPO = HERE.parent


def _merge(base: dict, over: dict) -> dict:
    """``over`` laid over ``base`` key by key (Snakemake's update of its config by a
    later ``--configfile``: mappings merge, everything else is replaced)."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(
            out.get(k), dict) else copy.deepcopy(v)
    return out


def load_config(ci: bool) -> dict:
    """The pipeline's config by target (``config/*.yaml``, with ``--ci`` the CI files
    laid over them)."""
    # the targets' files only (the Snakefile's configfiles; paper_values.yaml and
    # materials.yaml are read by the rules, not merged into the config)
    targets = {p.stem for p in (REPO / "workflow" / "rules").glob("*.smk")} - {
        "common", "targets", "summary"}
    cfg: dict = {}
    for p in sorted((REPO / "config").glob("*.yaml")):
        if p.stem in targets:
            cfg = _merge(cfg, yaml.safe_load(p.read_text()))
    if ci:
        for p in sorted((REPO / ".test" / "config").glob("*.yaml")):
            cfg = _merge(cfg, yaml.safe_load(p.read_text()))
    return cfg


def scene_cfg(config: dict, name: str) -> dict:
    """The study config of one scene, as ``workflow/rules/numerics.smk`` builds it."""
    num = config["numerics"]
    own = num["scenes"][name]
    entry = wp.filled_entry({k: v for k, v in own.items() if k != "budget"}, config)
    out = {"name": name, "entry": entry, "methods": own.get("methods", num["methods"]),
           "reference": num["reference"], "repeat": num["repeat"]}
    # keys of later versions of the study, where the config has them
    for k in ("long_call", "budget"):
        if k in num:
            out[k] = num[k]
    if "budget" in own:
        out["budget"] = own["budget"]
    return out


class Calls:
    """Times every ``run_fixed`` and ``run_scipy`` call of the study module."""

    def __init__(self) -> None:
        self.log: list[tuple[str, float]] = []
        self._fixed, self._scipy = wp.run_fixed, wp.run_scipy

    def install(self) -> None:
        def fixed(case, num, check=False, **kw):
            t0 = time.process_time()
            try:
                return self._fixed(case, num, check=check, **kw)
            finally:
                self.log.append((f"kernel order {num.order} safety {num.safety:g}"
                                 + (" checked" if check else ""),
                                 time.process_time() - t0))

        def scipy(case, method, rtol, per_member=False, **kw):
            t0 = time.process_time()
            try:
                return self._scipy(case, method, rtol, per_member=per_member, **kw)
            finally:
                self.log.append((f"{method} rtol {rtol:g}"
                                 + (" per member" if per_member and case.batch else ""),
                                 time.process_time() - t0))

        wp.run_fixed, wp.run_scipy = fixed, scipy

    def grouped(self) -> list[tuple[str, int, float]]:
        acc: dict[str, list[float]] = defaultdict(list)
        for k, t in self.log:
            acc[k].append(t)
        return sorted(((k, len(v), sum(v)) for k, v in acc.items()), key=lambda r: -r[2])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--ci", action="store_true", help="the CI configuration")
    ap.add_argument("--calibration", type=Path, help="tubes_al6061.nc for ch4_hollow")
    ap.add_argument("--scenes", help="comma-separated scene names (default: all)")
    ap.add_argument("--out", type=Path)
    ap.add_argument("--detail", type=int, default=8, help="calls shown per scene")
    ap.add_argument("--save", type=Path, help="write each scene's dataset to this folder")
    args = ap.parse_args()
    config = load_config(args.ci)
    names = list(config["numerics"]["scenes"])
    if args.scenes:
        names = [n for n in args.scenes.split(",")]
    if args.calibration is None and "ch4_hollow" in names:
        names.remove("ch4_hollow")
    inputs = [str(args.calibration)] if args.calibration else []
    # untimed warm-up: load numba's cache (every pipeline job pays it once)
    wp.work_precision({**scene_cfg(config, "ch3_hertz"), "repeat": 1,
                       "methods": {"verlet": {"safety": [100]}},
                       "reference": {**config["numerics"]["reference"],
                                     "rtol": 1e-6, "check_rtol": 1e-5, "max_check": 1.0}})
    calls = Calls()
    calls.install()
    label = "CI" if args.ci else "full"
    lines = [f"# CPU of the work-precision study, {label} configuration "
             f"({time.strftime('%Y-%m-%d %H:%M')})", "",
             f"Load average at the start {os.getloadavg()[0]:.1f} (2 cores, shared); CPU "
             "(process) time of `work_precision` per scene, one process, after a warm-up "
             "(numba's cache loaded); the calls listed are the kernel path (`run_fixed`) "
             "and scipy (`run_scipy`), summed over their repeats.", "",
             "| scene | points | CPU (s) | largest calls: what, how many, CPU (s) |",
             "|---|---|---|---|"]
    total = 0.0
    for name in names:
        calls.log.clear()
        t0 = time.process_time()
        ds = wp.work_precision(scene_cfg(config, name), inputs=inputs)
        cpu = time.process_time() - t0
        total += cpu
        if args.save:
            args.save.mkdir(parents=True, exist_ok=True)
            ds.to_netcdf(args.save / f"{name}.nc")
        top = "; ".join(f"{k} x{n}: {t:.2f}" for k, n, t in calls.grouped()[:args.detail])
        lines.append(f"| {name} | {ds.point.size} | {cpu:.2f} | {top} |")
        print(lines[-1], flush=True)
    lines += ["", f"All scenes: **{total:.1f} s** of CPU."]
    text = "\n".join(lines) + "\n"
    print(text)
    out = args.out or HERE / ("numerics_study_ci.md" if args.ci else "numerics_study.md")
    out.write_text(text)


if __name__ == "__main__":
    main()
