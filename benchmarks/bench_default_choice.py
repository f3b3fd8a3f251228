"""Which integrator Chapters 1 and 3 should run: the observables they read from series.

Run:  python benchmarks/bench_default_choice.py [--quick]

The work-precision study (target ``numerics``) measures peaks that the kernel tracks
every step and locates between steps. Chapter 3 (Tables 3-5) reads its wave speeds,
arrival-time differences and the sensor particle's force from *recorded series* (the
sensor-particle force ``(F_left + F_right) / 2`` and the particle velocity, sampled
every step, maxima by :func:`granular.measures.humps.first_hump`), so their resolution
depends on the step as well as on the integrator's accuracy. This script runs three
of Chapter 3's sensor cases (config/ch3.yaml ``sensor``: steel 20 mm at 0.3 m/s,
nylon 15.875 mm at 1.654 m/s, brass 15 mm at 0.3 m/s) through the chapter's own code
(:func:`granular.studies.ch3._sensor_case`) with

* the default (velocity Verlet, safety 400),
* the fourth-order composition at safety 10, 20, 40 and 80,

against velocity Verlet at safety 6400 (itself checked against safety 3200), and
reports the largest relative error over the chapter's observables and the CPU time
of the whole case (scene building, the checked run, the hump extraction; best of
``repeat``). Prints Markdown and writes
benchmarks/default_choice.md.
"""

from __future__ import annotations

import argparse
import copy
import os
import time
from pathlib import Path

import numpy as np
import yaml

from granular.base.materials import load_materials
from granular.studies import ch3

HERE = Path(__file__).resolve().parent
KEYS = ("V_dem", "V_dem_velocity", "dT_dem", "v_m_dem", "peak_particle_force", "alpha")
CASES = ("steel_0.3", "nylon_1.654", "brass_0.3")


def _run(cfg: dict, case: dict, numerics: dict, table) -> tuple[dict, object]:
    base = copy.deepcopy(cfg["base"])
    base["numerics"] = numerics
    out, res, _ = ch3._sensor_case(base, case, "sensor", tuple(cfg["sensors"]), table,
                                   cfg["duration_transits"], cfg["hump_fraction"])
    return out, res


def _err(a: dict, ref: dict) -> float:
    return max(float(np.max(np.abs(np.asarray(a[k]) / np.asarray(ref[k]) - 1.0)))
               for k in KEYS)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="one case, one timing")
    args = ap.parse_args()
    repeat = 1 if args.quick else 5
    cfg = yaml.safe_load((HERE.parent / "config" / "ch3.yaml").read_text())["ch3"]["sensor"]
    table = load_materials()
    cases = [c for c in cfg["cases"] if c["id"] in CASES][: 1 if args.quick else None]
    settings = [("Verlet (default)", {"safety": 400})] + [
        (f"order 4, safety {s}", {"order": 4, "safety": s}) for s in (10, 20, 40, 80)]
    day = time.strftime("%Y-%m-%d")
    lines = [f"# Integrator choice for Chapter 3's series observables ({day})", "",
             f"Load average at the start {os.getloadavg()[0]:.1f}; CPU (process) time of "
             f"the whole case (scene, checked run, humps), best of {repeat}. Error: the "
             f"largest relative error over {', '.join(KEYS)} (both sensors) against "
             "velocity Verlet at safety 6400.", "",
             "| case | setting | steps (refinements) | largest rel. error | CPU of the case "
             "(ms) | kernel (ms) | kernel / default's |",
             "|---|---|---|---|---|---|---|"]
    for case in cases:
        ref, _ = _run(cfg, case, {"safety": 6400}, table)
        chk, _ = _run(cfg, case, {"safety": 3200}, table)
        lines.append(f"| {case['id']} | reference check: safety 3200 | | {_err(chk, ref):.1e} "
                     "| | | |")
        kern_def = None
        for name, num in settings:
            best = kern = float("inf")
            for _ in range(repeat + 1):  # one warm-up call
                t0 = time.process_time()
                out, res = _run(cfg, case, num, table)
                best = min(best, time.process_time() - t0)
                kern = min(kern, res.wall_time)
            kern_def = kern if kern_def is None else kern_def
            lines.append(f"| {case['id']} | {name} | {res.nsteps} ({res.refinements}) | "
                         f"{_err(out, ref):.1e} | {best * 1e3:.2f} | {kern * 1e3:.2f} | "
                         f"{kern / kern_def:.2f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if not args.quick:
        (HERE / "default_choice.md").write_text(text)


if __name__ == "__main__":
    main()
