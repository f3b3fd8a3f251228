"""The kernel-speed ratios of issue 12, measured so that the machine's noise shows.

Run:  python benchmarks/bench_ratios.py [--rounds 30]

On this 2-core virtual machine the throughput of one and the same kernel call varies by
up to 50 % from one call to the next (other tenants of the host; benchmarks/results.md),
so a ratio of two best-of-N figures taken minutes apart can land on either side of a
2x target. Here every round times the plain loaded Hertz chain and each variant back
to back in one process (the kernel's own timer, ``RunResult.wall_time``; nothing
recorded, the energy sampled 10 times, 3000 steps of bench_kernel.py's loaded chain:
N = 2000 between two walls, every contact compressed by 1 um, random motion of
1 mm/s), and the ratio of the round is variant time over Hertz time. Reported: the
median ratio, its quartiles and the ratio of the best times, for

* Palmgren (n = 10/9) and the general power law (n = 1.6) against Hertz (target <= 2);
* the optional terms switched on with zero coefficients (external force, guide
  friction, on-site damping, Eq. 14 dashpot) against the plain chain (target <= 2).

Prints Markdown and writes benchmarks/ratios.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time
from pathlib import Path

import numpy as np
from bench_kernel import loaded_chain  # the loaded chain of the kernel benchmark

from granular.core.settings import Numerics, Record
from granular.numerics.integrate import run

HERE = Path(__file__).resolve().parent
STEPS = 3000
T = 1e-3  # simulated time [s] of each call


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=30)
    args = ap.parse_args()
    base = loaded_chain(2000)
    nb, nl = base.n_bodies, base.n_links
    variants = {
        "Palmgren n = 10/9 (against Hertz)": loaded_chain(2000, 10 / 9),
        "power n = 1.6 (against Hertz)": loaded_chain(2000, 1.6),
        "external force (against the plain chain)": dataclasses.replace(
            base, f_ext=np.zeros(nb)),
        "guide friction": dataclasses.replace(base, friction_acc=np.zeros(nb)),
        "on-site damping": dataclasses.replace(base, onsite_rate=np.zeros(nb)),
        "Eq. 14 dashpot": dataclasses.replace(base, dashpot=np.zeros(nl)),
    }
    num = Numerics(dt=T / STEPS, energy_tolerance=1.0, min_stability_margin=1.0,
                   energy_samples=10)
    rec = Record(links=(), bodies=(), fields=())
    systems = {"Hertz": base, **variants}
    for s in systems.values():  # compile and warm
        run(s, T, rec, num, check=False)
    times = {k: [] for k in systems}
    load0 = os.getloadavg()[0]
    for _ in range(args.rounds):
        for k, s in systems.items():
            times[k].append(run(s, T, rec, num, check=False).wall_time)
    t = {k: np.array(v) for k, v in times.items()}
    h = t["Hertz"]
    lines = [f"# Kernel-speed ratios ({time.strftime('%Y-%m-%d')})", "",
             f"{args.rounds} rounds, each the plain Hertz chain and every variant back to "
             f"back in one process (N = 2000 loaded chain, {STEPS} steps, kernel time); "
             f"load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} at the end. "
             f"Hertz: median {np.median(h) / STEPS / nb * 1e9:.2f} ns per particle-step "
             f"(best {h.min() / STEPS / nb * 1e9:.2f}, worst "
             f"{h.max() / STEPS / nb * 1e9:.2f}).", "",
             "| variant | median ratio | quartiles | ratio of best times | target |",
             "|---|---|---|---|---|"]
    for k in variants:
        r = t[k] / h
        q1, q3 = np.percentile(r, [25, 75])
        lines.append(f"| {k} | {np.median(r):.2f} | {q1:.2f}-{q3:.2f} | "
                     f"{t[k].min() / h.min():.2f} | <= 2 |")
    text = "\n".join(lines) + "\n"
    print(text)
    (HERE / "ratios.md").write_text(text)


if __name__ == "__main__":
    main()
