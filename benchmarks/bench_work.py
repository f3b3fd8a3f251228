"""Kernel cost per body and step: the constant behind ``granular check``'s estimate.

Runs plain Hertz chains of steel spheres (a striker, N spheres, a rigid wall; velocity
Verlet, the default step, nothing recorded but the maxima) of several sizes for a few
hundred steps each, ``--rounds`` times, and reports the kernel time per body-step
(``RunResult.wall_time / (nsteps * n_bodies)``): median and spread per size, and the
machine's load average while it ran. The cost per body-step is lowest for chains of
10^3-10^4 bodies (their arrays stay in the caches) and highest at 10^6, where the
kernel waits on memory; the constant kept in ``granular.core.settings.
BODY_STEP_SECONDS`` is the 10^6 median, rounded: the largest runs are the ones an
estimate is for, and for smaller chains it errs long.

Usage: ``python benchmarks/bench_work.py [--rounds 5] [--out benchmarks/work.md]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SIZES = (20, 1_000, 10_000, 100_000, 1_000_000)
#: body-steps per timed run: enough to dwarf the call's set-up, small enough for 10^6
WORK = 2.0e8


def measure(n: int, rounds: int) -> list[float]:
    """Kernel seconds per body-step of an n-sphere chain, one value per round."""
    from granular import Numerics, Record, load_materials, run, sphere_chain

    s = sphere_chain(load_materials()["steel_t2"], n, 0.01, 0.3, wall=True)
    rec = Record(links=(), bodies=(), fields=())
    dt_default = 5.02e-8  # the default step of this chain (granular check)
    steps = max(200, int(WORK / s.n_bodies))
    duration = steps * dt_default
    out = []
    run(s, min(duration, 200 * dt_default), rec, Numerics(energy_samples=2))  # warm-up
    for _ in range(rounds):
        res = run(s, duration, rec, Numerics(energy_samples=2))
        out.append(res.wall_time / (res.nsteps * s.n_bodies))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "work.md")
    a = ap.parse_args()
    load0 = os.getloadavg()
    rows = []
    for n in SIZES:
        vals = measure(n, a.rounds)
        rows.append((n, statistics.median(vals), min(vals), max(vals)))
        print(f"N = {n}: {statistics.median(vals) * 1e9:.2f} ns per body-step", flush=True)
    load1 = os.getloadavg()
    from granular.core.settings import BODY_STEP_SECONDS

    lines = [
        "# Kernel cost per body and step (`benchmarks/bench_work.py`)",
        "",
        f"{time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores; load average "
        f"{load0[0]:.1f} at the start, {load1[0]:.1f} at the end (other sessions' jobs "
        "share the machine: a loaded machine measures high).",
        "",
        "Plain Hertz chains of steel spheres (striker, N spheres, rigid wall), default "
        f"step, maxima only, {a.rounds} rounds of about {WORK:.0e} body-steps each "
        "(at least 200 steps).",
        "",
        "| N spheres | ns per body-step, median | min | max |",
        "|---|---|---|---|",
    ]
    lines += [f"| {n} | {m * 1e9:.2f} | {lo * 1e9:.2f} | {hi * 1e9:.2f} |"
              for n, m, lo, hi in rows]
    lines += [
        "",
        f"N = 10^6: **{rows[-1][1] * 1e9:.2f} ns**. Kept in "
        f"`granular.core.settings.BODY_STEP_SECONDS`: {BODY_STEP_SECONDS * 1e9:.3g} ns, the "
        "10^6 median rounded (the estimate of `granular check` and of the "
        "`numerics.max_work` message; it errs long for smaller chains).",
        "",
    ]
    a.out.write_text("\n".join(lines))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
