"""Kernel throughput and the speed-up over scipy's DOP853 at equal error.

Run:  python benchmarks/bench_kernel.py [--quick]

1. Throughput of the velocity-Verlet kernel in particle-steps per second (one core,
   nothing recorded) for chains of N = 20, 100, 1000, 10000 spheres with every contact
   loaded (a chain precompressed by 1 um per contact between two walls, random
   velocities of 1 mm/s), for the Hertz (n = 3/2), Palmgren (n = 10/9) and
   general-power (n = 2.5) laws; and the cost of the optional terms when
   they are switched on. (An impact chain is cheaper: unloaded contacts skip the law.)
2. Equal-error comparison on the numerics study's Hertz scene (20 spheres, rigid
   wall; every observable of the study: peak forces, their times, the wave speed):
   the chapters' default (Verlet, safety 400, checked), the cheapest Verlet and
   order-4 settings and the loosest tolerance of each scipy method (DOP853, LSODA,
   Radau) that give <= 1e-6 (reference: DOP853 at rtol 1e-13), CPU time of the whole
   call (``run`` with its time-step choice and checks; ``solve_ivp`` with its event
   location), best of 9; and LAMMPS at the default's step and step count.

Prints a Markdown report and writes it to benchmarks/results.md.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from pathlib import Path

import numpy as np

from granular.base.materials import load_materials
from granular.core.settings import Numerics, Record
from granular.core.system import System
from granular.laws.contact import Law, hertz_sphere_sphere
from granular.numerics.integrate import run
from granular.scene.chains import sphere_chain

HERE = Path(__file__).resolve().parent
R = 0.01


def chain(n: int, wall: bool = False, exponent: float = 1.5) -> System:
    """Steel spheres struck at 0.3 m/s (contacts rescaled for n != 3/2)."""
    return sphere_chain(load_materials()["steel_t2"], n, R, 0.3, wall=wall, exponent=exponent)


def loaded_chain(n: int, exponent: float = 1.5, seed: int = 1) -> System:
    """n spheres between two walls, every contact compressed by 1 um, random motion."""
    steel = load_materials()["steel_t2"]
    law = hertz_sphere_sphere(steel, R, steel, R)
    m = steel.rho * 4 / 3 * math.pi * R**3
    nb = n + 2
    mass = np.full(nb, m)
    mass[0] = mass[-1] = np.inf
    nl = n + 1
    d0 = 1e-6
    u0 = (nl - np.arange(nb)) * d0
    u0[-1] = 0.0
    v0 = np.random.default_rng(seed).normal(0.0, 1e-3, nb)
    v0[0] = v0[-1] = 0.0
    K = law.params[0] * d0 ** (1.5 - exponent)
    one = (Law("hertz", (K,)) if exponent == 1.5 else Law("palmgren", (K,))
           if exponent == 10 / 9 else Law("power", (K, exponent)))
    return System(mass=mass, u0=u0, v0=v0, left=np.arange(nl), right=np.arange(nl) + 1,
                  gap=np.zeros(nl), spacing=np.full(nl, 2 * R), laws=[one] * nl)


def throughput(s: System, steps: int, repeat: int = 3) -> float:
    """Best particle-steps per second of the kernel alone over ``repeat`` runs."""
    T = 1e-3
    num = Numerics(dt=T / steps, energy_tolerance=1.0, min_stability_margin=1.0,
                   energy_samples=10)
    rec = Record(links=(), bodies=(), fields=())
    run(s, T, rec, num, check=False)  # compile / warm up
    best = 0.0
    for _ in range(repeat):
        r = run(s, T, rec, num, check=False)
        best = max(best, s.n_bodies * r.nsteps / r.wall_time)
    return best


def _best_cpu(f, repeat: int) -> tuple[object, float]:
    """Result of ``f()`` and its best process time over ``repeat`` calls [s]."""
    out, best = None, math.inf
    for _ in range(repeat):
        t0 = time.process_time()
        out = f()
        best = min(best, time.process_time() - t0)
    return out, best


def equal_error(quick: bool) -> list[str]:
    """The numerics study's Hertz scene (config/numerics.yaml, ch3_hertz: 20 spheres,
    striker at 0.3 m/s, rigid wall, 0.9 ms; observables: peak forces and their times at
    contacts 5, 10, 15 and the wave speed between 5 and 15), measured as the study
    measures it: the largest relative error over the observables against DOP853 at rtol
    1e-13, CPU (process) time of the whole call, best of ``repeat``. The default is the
    chapters' setting (order 2, safety 400) with its checks; the sweeps are unchecked.
    LAMMPS runs the same chain at the default's step and step count."""
    import yaml

    from granular.numerics import lammps_chain as L
    from granular.studies import numerics as wp

    repeat = 3 if quick else 9
    cfg = yaml.safe_load((HERE.parent / "config" / "numerics.yaml").read_text())["numerics"]
    case = wp.case_of("ch3_hertz", cfg["scenes"]["ch3_hertz"])
    s = case.systems[0]
    rk, rt, _ = wp.run_scipy(case, "DOP853", 1e-13)
    ref = wp.observables(case, rk, rt)

    def err(pk, pt) -> float:
        return float(np.max(np.abs(wp.observables(case, pk, pt) / ref - 1.0)))

    lines = ["| method | setting | largest rel. error | CPU of the whole call (s) | note |",
             "|---|---|---|---|---|"]
    # the default, checked as the chapters run it
    wp.run_fixed(case, case.numerics, check=True)
    (pk, pt, res, dt), cpu_def = _best_cpu(
        lambda: wp.run_fixed(case, case.numerics, check=True), repeat)
    err_def = err(pk, pt)
    kern = min(wp.run_fixed(case, case.numerics, check=True)[2][0].wall_time
               for _ in range(repeat))
    few = Numerics(safety=case.numerics.safety, energy_samples=10)
    kern10 = min(wp.run_fixed(case, few, check=True)[2][0].wall_time for _ in range(repeat))
    nsteps = res[0].nsteps
    lines.append(f"| default: Verlet (order 2) | safety {case.numerics.safety:g} (dt = "
                 f"{dt:.3e} s, {nsteps} steps) | {err_def:.2e} | {cpu_def:.3e} | kernel "
                 f"{kern:.3e} s, of which energy samples {kern - kern10:.1e} s (2000 of "
                 "them; 10: the rest) |")
    best_fixed = {}
    for order, safeties in ((2, (200, 250, 300, 350, 400)), (4, (10, 15, 20, 30, 40))):
        for saf in safeties:
            num = Numerics(safety=saf, order=order, energy_tolerance=1.0,
                           min_stability_margin=1.0, refinements=0)
            wp.run_fixed(case, num)
            (pk, pt, r, dt), cpu = _best_cpu(lambda num=num: wp.run_fixed(case, num), repeat)
            e = err(pk, pt)
            name = "Verlet (order 2)" if order == 2 else "triple jump (order 4)"
            lines.append(f"| {name} | safety {saf} (dt = {dt:.3e} s) | {e:.2e} | "
                         f"{cpu:.3e} | unchecked |")
            if e <= 1e-6:
                best_fixed[order] = (saf, cpu)
                break
    best_scipy = None
    for meth, rtols in (("DOP853", (1e-6, 1e-7, 1e-8, 1e-9)),
                        ("LSODA", (1e-6, 1e-7, 1e-8, 1e-9)),
                        ("Radau", (1e-6, 1e-7, 1e-8))):
        for rtol in rtols:
            (pk, pt, nfev), cpu = _best_cpu(lambda m=meth, x=rtol: wp.run_scipy(case, m, x),
                                            max(1, repeat // 3))
            e = err(pk, pt)
            lines.append(f"| scipy {meth} | rtol {rtol:.0e} ({nfev} RHS calls) | {e:.2e} | "
                         f"{cpu:.3e} | |")
            if e <= 1e-6:
                if best_scipy is None or cpu < best_scipy[2]:
                    best_scipy = (meth, rtol, cpu)
                break
    lam = None
    if L.unavailable() is None:
        lam = min(L.lammps_chain(s, R, dt=res[0].dt, nsteps=nsteps, sample=False)["cpu"]
                  for _ in range(max(1, repeat // 3)))
        lines.append(f"| LAMMPS (velocity Verlet) | the default's dt and {nsteps} steps | "
                     f"the default's (they agree to 3e-10 at equal step) | {lam:.3e} | one `run` "
                     "command, set-up excluded |")
    lines.append("")
    if best_scipy:
        meth, rtol, cpu = best_scipy
        lines.append(f"At <= 1e-6 in every observable, the best scipy method is {meth} at "
                     f"rtol {rtol:.0e} ({cpu:.3e} s). Speed-up of the default (Verlet, "
                     f"safety {case.numerics.safety:g}, checked): **{cpu / cpu_def:.1f}x** "
                     f"(whole call; {cpu / kern:.1f}x its kernel alone).")
        for order, (saf, c) in sorted(best_fixed.items()):
            lines.append(f"The cheapest order-{order} setting meeting 1e-6 (safety {saf}, "
                         f"unchecked): **{cpu / c:.1f}x**.")
    if lam is not None:
        lines.append(f"Against LAMMPS at equal step and step count: LAMMPS {lam:.3e} s, the "
                     f"default's whole call {cpu_def:.3e} s: **{lam / cpu_def:.1f}x** "
                     f"({lam / kern:.1f}x the kernel alone).")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer steps, one repeat")
    args = ap.parse_args()
    out = [f"# Kernel benchmark ({time.strftime('%Y-%m-%d')})", "",
           f"Machine: {platform.processor() or platform.machine()}, Python "
           f"{platform.python_version()}, one core (the kernel is serial); load average "
           f"at the start {os.getloadavg()[0]:.1f} (other jobs inflate the times).", "",
           "## Throughput (particle-steps per second, nothing recorded)", "",
           "| N | Hertz n=3/2 | Palmgren n=10/9 | power n=2.5 |", "|---|---|---|---|"]
    budget = 2e6 if args.quick else 2e7  # particle-steps per timing
    for n in (20, 100, 1000, 10000):
        steps = int(budget / (n + 1))
        vals = [throughput(loaded_chain(n, exponent=e), steps, 1 if args.quick else 3)
                for e in (1.5, 10 / 9, 2.5)]
        out.append(f"| {n} | " + " | ".join(f"{v:.3g}" for v in vals) + " |")
    out += ["", "## Optional terms (N = 1000 Hertz)", "",
            "| terms switched on | particle-steps/s |", "|---|---|"]
    base = loaded_chain(1000)
    steps = int(budget / 1002)
    variants = {
        "none": {},
        "external force (gravity/precompression)": {"f_ext": np.zeros(1002)},
        "guide friction": {"friction_acc": np.zeros(1002)},
        "on-site damping": {"onsite_rate": np.zeros(1002)},
        "Eq. 14 dashpot": {"dashpot": np.zeros(1001)},
    }
    for name, extra in variants.items():
        s = System(**{**{k: getattr(base, k) for k in (
            "mass", "u0", "v0", "left", "right", "kind", "P", "S0", "gap", "spacing")},
            **extra})
        out.append(f"| {name} | {throughput(s, steps, 1 if args.quick else 3):.3g} |")
    out += ["", "## Equal error 1e-6 on the numerics study's Hertz chain, against scipy "
            "and LAMMPS", ""]
    out += equal_error(args.quick)
    text = "\n".join(out) + "\n"
    print(text)
    if not args.quick:
        (HERE / "results.md").write_text(text)


if __name__ == "__main__":
    main()
