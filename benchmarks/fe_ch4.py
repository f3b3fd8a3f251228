"""Chapter 4.1's tube chain in plane-strain FE against the point-mass chain (reduced set).

Writes benchmarks/fe_ch4.md: for short chains (N tubes, R/t = 20, M/m = 1, rigid wall)
at a few impact speeds, the raw and low-passed (20 kHz) peak particle forces, the
mitigation ratio mu(N) = F_N,max / F_1,max, with FE ring dynamics and with the
point-mass chain on the static calibration, and the wall time of each run. The text's
mu(16) needs N = 20 (``--n 20``, benchmarks/fe_ch4_n20.md): tens of minutes per speed
on this host, a long job rather than a pipeline rule.

Run from the worktree: ``PYTHONPATH=src python benchmarks/fe_ch4.py [--n 4]
[--velocities 0.1 1.0] [--duration 3.5e-3] [--out benchmarks/fe_ch4_n20.md]``.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from granular.fe_dynamics.ch4 import hc_chain, hc_dataset

OUT = Path(__file__).with_suffix(".md")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=4)
    ap.add_argument("--velocities", type=float, nargs="*", default=[0.1, 1.0])
    ap.add_argument("--h-contact", type=float, default=2.4e-4)
    ap.add_argument("--grading", type=float, default=0.45)
    ap.add_argument("--duration", type=float, default=None, help="simulated time [s]")
    ap.add_argument("--out", type=Path, default=OUT, help="markdown file to write")
    ap.add_argument("--save", type=Path, default=None,
                    help="folder for each run's netCDF dataset (not written by default)")
    args = ap.parse_args()
    rows = ["| v [m/s] | model | elements | dt [ns] | steps | energy err | F_1 raw [N] | "
            f"F_{args.n} raw [N] | F_1 LP [N] | F_{args.n} LP [N] | mu raw | mu LP | "
            "t(F_N LP) [us] | mu16 raw | mu16 LP | wall [s] | ns/(el step) |",
            "|" + "---|" * 17]
    for v in args.velocities:
        for ring in (True, False):
            r = hc_chain(n=args.n, velocity=v, ring_dynamics=ring, h_contact=args.h_contact,
                         grading=args.grading, duration=args.duration)
            i = r.info
            if args.save is not None:
                args.save.mkdir(parents=True, exist_ok=True)
                hc_dataset(r).to_netcdf(args.save / f"hc_n{args.n}_v{v:g}_"
                                                    f"{'fe' if ring else 'dem'}.nc")
            rows.append("| " + " | ".join([
                f"{v:g}", "FE rings" if ring else "point masses",
                str(i.get("elements", "-")),
                f"{i['dt'] * 1e9:.2f}" if ring else "-", str(i.get("steps", "-")),
                f"{i['energy_error']:.1e}" if ring else "-",
                f"{r.f_max[0]:.3f}", f"{r.f_max[-1]:.3f}", f"{r.f_max_lp[0]:.3f}",
                f"{r.f_max_lp[-1]:.3f}", f"{r.mu[-1]:.3f}", f"{r.mu_lp[-1]:.3f}",
                f"{r.t_max_lp[-1] * 1e6:.1f}",
                f"{r.mu[15]:.3f}" if args.n >= 16 else "-",
                f"{r.mu_lp[15]:.3f}" if args.n >= 16 else "-", f"{r.wall_time:.1f}",
                f"{i['ns_per_element_step']:.0f}" if ring else "-"]) + " |")
            print(rows[-1], flush=True)
    text = ["# Chapter 4.1 chain, plane-strain FE vs point masses (measured)", "",
            f"N = {args.n} tubes, R/t = 20, 2R = l = 19.05 mm, Al 6061 (E = 68.9 GPa, "
            "nu = 0.33, rho = 2700), impactor a tube of the same section (M/m = 1), rigid "
            f"wall; FE mesh h_contact = {args.h_contact * 1e6:.0f} um, grading "
            f"{args.grading}, 2 elements through the wall; particle force (F_l + F_r)/2; "
            "LP: low-passed at 20 kHz. mu = F_N,max / F_1,max of this chain; with N = 20 "
            "the mu16 column is the text's mu(16).", "",
            f"Host: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} "
            f"(shared). Written by benchmarks/fe_ch4.py on {time.strftime('%Y-%m-%d')}.",
            "", *rows, ""]
    args.out.write_text("\n".join(text) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
