"""The default's speed-up over scipy and LAMMPS at equal error, against chain length.

Run:  python benchmarks/bench_ratio_vs_n.py [--counts 20,200,2000] [--budget 300]

Issue 24: the 100x over scipy of issue 12 is out of reach on the 20-sphere chain (the
default needs 17 927 steps for 1e-6); this measures how the ratio grows with the chain.
It runs :func:`granular.studies.numerics.ratio_vs_n`, the study the pipeline runs on its
reduced set of lengths (``config/numerics.yaml``, ``ratio_vs_n``), on the work-precision
study's Hertz scene (``ch3_hertz``) at every length of ``--counts``: the reference
(DOP853 at rtol 1e-13, checked at 1e-12), the default (Verlet at safety 400, checked),
DOP853 and LSODA over half-decade tolerance sweeps (the best: the cheapest point at most
the default's error), LAMMPS at the default's step and step count. It writes
benchmarks/ratio_vs_n.md (the study's table, the machine's load and what each length
cost) and benchmarks/ratio_vs_n.png (the pipeline's figure), and the dataset to
benchmarks/ratio_vs_n.nc (not tracked).

CPU (process) time throughout; the machine is shared, so each length's numbers are read
with the load printed beside them. N = 2000 takes several minutes of a core (its
reference alone integrates 4000 states at rtol 1e-13).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import yaml

from granular.figures import numerics as fig
from granular.studies import numerics as wp

HERE = Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--counts", default="20,200,2000")
    ap.add_argument("--budget", type=float, default=300.0,
                    help="CPU [s] one scipy point may take")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    cfg = yaml.safe_load((HERE.parent / "config" / "numerics.yaml").read_text())["numerics"]
    r = cfg["ratio_vs_n"]
    study = {"entry": cfg["scenes"][r["scene"]],
             "counts": [int(n) for n in args.counts.split(",")], "scipy": r["scipy"],
             "reference": cfg["reference"], "repeat": args.repeat,
             "long_call": cfg.get("long_call", wp.LONG_CALL), "budget": args.budget}
    load0 = os.getloadavg()[0]
    t0 = time.process_time()
    w0 = time.perf_counter()
    ds = wp.ratio_vs_n(study)
    cpu, wall = time.process_time() - t0, time.perf_counter() - w0
    ds.to_netcdf(HERE / "ratio_vs_n.nc")
    fig.ratio_vs_n(ds, HERE / "ratio_vs_n")
    (HERE / "ratio_vs_n.pdf").unlink(missing_ok=True)  # the PNG is the one looked at
    df = fig.ratio_table(ds, HERE / "ratio_vs_n_table")
    table = (HERE / "ratio_vs_n_table.md").read_text()
    for suffix in (".md", ".csv"):
        (HERE / f"ratio_vs_n_table{suffix}").unlink(missing_ok=True)
    points = [f"| {int(n)} | {m} | {x:g} | {st} | {e:.2e} | {c:.3g} |"
              for n, m, x, st, e, c in zip(ds.point_count.values, ds.method.values,
                                           ds.setting.values, ds.status.values,
                                           ds.max_error.values, ds.cpu_time.values,
                                           strict=True)]
    text = "\n".join([
        f"# Speed-up of the default against chain length ({time.strftime('%Y-%m-%d %H:%M')})",
        "",
        f"`python benchmarks/bench_ratio_vs_n.py --counts {args.counts} --budget "
        f"{args.budget:g}`: load average {load0:.1f} at the start, "
        f"{os.getloadavg()[0]:.1f} at the end (2 cores, shared); the whole run took "
        f"{cpu:.0f} s of CPU ({wall:.0f} s wall). Figure: [ratio_vs_n.png](ratio_vs_n.png).",
        "", table, "", "Every scipy point:", "",
        "| N | method | rtol | status | largest rel. error | CPU (s) |",
        "|---|---|---|---|---|---|", *points, ""])
    (HERE / "ratio_vs_n.md").write_text(text)
    print(text)
    print(df.to_string())


if __name__ == "__main__":
    main()
