"""Chapter 5 batched maps through the pipeline: a 40 x 40 map of 30-particle chains.

Run:  python benchmarks/bench_ch5_batch.py [--side 40] [--cores 2]

1. ``snakemake results/ch5/bench.nc --cores 2`` in a scratch copy of the workflow, with
   one extra map ``bench``: mass ratio x modulus ratio, ``side`` x ``side`` solid brass
   chains (3 x 10 cylinders, the chapter's striker and wall), in two chunk jobs and a
   merge. Reported: the wall time of the whole command (process starts, numba cache
   loads, the two chunks in parallel, the merge), the kernel time per chain, the
   worst per-member energy error and the smallest stability margin.
2. One member of that map (its middle one) alone through ``granular run`` (process
   start subtracted: the same command on a 1-step scene), for the cost per chain
   unbatched.

Prints a Markdown report and writes it to benchmarks/ch5_batch.md.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

REPO = Path(__file__).resolve().parents[1]


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "src") + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _timed(cmd: list[str], cwd: Path) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, env=_env(), check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--side", type=int, default=40)
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    side = args.side
    mass = np.round(np.geomspace(1.0, 15.0, side), 6).tolist()
    modulus = np.round(np.geomspace(1.0, 30.0, side), 6).tolist()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in ("Snakefile", "workflow", "config", "matplotlibrc", "INVENTORY.md"):
            src = REPO / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)
        (work / "bench.yaml").write_text(yaml.safe_dump({"ch5": {"maps": {"bench": {
            "layers": 1, "mass": mass, "modulus": modulus, "chunks": args.cores}}}}))
        cmd = ["snakemake", "results/ch5/bench.nc", "--cores", str(args.cores),
               "--configfile", "bench.yaml"]
        wall = _timed(cmd, work)
        ds = xr.load_dataset(work / "results/ch5/bench.nc")
        n = ds.sizes["member"]
        kernel = float(ds.attrs["kernel_wall_time"])
        chunk_walls = [float(x) for x in np.atleast_1d(ds.attrs["chunk_wall_times"])]
        # one member alone through `granular run`
        sys.path.insert(0, str(REPO / "src"))
        from granular.base.materials import load_materials
        from granular.studies import ch5

        cfg = yaml.safe_load((REPO / "config/ch5.yaml").read_text())["ch5"]
        k = n // 2 + side // 2
        case = ch5.Case(1, float(ds.mass[k]), float(ds.modulus[k]))
        dur = float(ds.duration[k])
        scene = ch5.case_scene(case, cfg, load_materials(), ch5.Tubes(), dur)
        scene["record"] = {"contacts": [1, 21], "series": ["contact_force"],
                           "interval": 5.0e-7}
        (work / "one.yaml").write_text(yaml.safe_dump(scene))
        tiny = {k: v for k, v in scene.items() if k != "record"}
        (work / "tiny.yaml").write_text(yaml.safe_dump({**tiny, "duration": 1.0e-7}))
        gr = [shutil.which("granular") or "granular"]
        if shutil.which("granular") is None:
            gr = [sys.executable, "-c", "import sys; from granular.cli import main; "
                                        "sys.exit(main(sys.argv[1:]))"]
        one = min(_timed(gr + ["run", "one.yaml", "-o", "one.nc"], work) for _ in range(3))
        start = min(_timed(gr + ["run", "tiny.yaml", "-o", "tiny.nc"], work)
                    for _ in range(3))
    lines = [
        "# Chapter 5 batched map: throughput through the pipeline",
        "",
        f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; "
        f"`python benchmarks/bench_ch5_batch.py --side {side} --cores {args.cores}`.",
        "",
        "| quantity | value |",
        "|---|---|",
        f"| map | {side} x {side} = {n} chains of 30 brass cylinders (mass 1-15 x "
        "modulus 1-30) |",
        f"| `snakemake results/ch5/bench.nc --cores {args.cores}` wall time | {wall:.1f} s |",
        f"| chunk job wall times | {', '.join(f'{x:.1f}' for x in chunk_walls)} s |",
        f"| kernel time, summed over chunks | {kernel:.1f} s ({1e3 * kernel / n:.2f} ms "
        "per chain) |",
        f"| wall time per chain | {1e3 * wall / n:.2f} ms |",
        f"| one member alone, `granular run` minus process start | {one - start:.3f} s |",
        f"| `granular run` of a 1-step scene (process start, imports, checks) | "
        f"{start:.2f} s |",
        f"| batch kernel per chain / unbatched run per chain (start subtracted) | "
        f"{kernel / n / (one - start):.2f} |",
        f"| batch wall per chain / unbatched `granular run` per chain (with its start) | "
        f"{wall / n / one:.4f} |",
        f"| worst member energy error | {float(ds.energy_error.max()):.2e} (tolerance "
        "1e-6) |",
        f"| smallest stability margin | {float(ds.stability_margin.min()):.0f} |",
        f"| members rerun (pulse not yet through) | {int(ds.attrs['reruns'])} |",
        "",
    ]
    text = "\n".join(lines)
    print(text)
    (REPO / "benchmarks" / "ch5_batch.md").write_text(text)


if __name__ == "__main__":
    main()
