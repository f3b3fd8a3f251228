"""Mesh check of Table 7's FE scenes (issue 22): the thickness study's mesh at R/t 2, 4
and 16 against a finer one, on a short chain.

The ``thickness`` study of the full set (:func:`granular.studies.fe_dynamics.thickness`)
runs 20 tubes at 1 m/s, struck by the PTFE sphere, on the chain block's mesh with the
set's elements through the wall. A finer mesh on 20 tubes costs several times more, so
this script checks the mesh on a 4-tube chain of the same scene (F_4 / F_1, the
study's own measures): the study's mesh (2 elements through the wall, h_contact
0.4 mm, grading 0.5) against 3 through, 0.16 mm, grading 0.4. Writes
benchmarks/fe_dynamics_thickness.md. One process, one run at a time.

    PYTHONPATH=src python benchmarks/fe_dynamics_thickness.py
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import time
from pathlib import Path

import yaml

from granular.base.materials import load_materials
from granular.fe_dynamics.ch4 import lowpass
from granular.measures.instrument import sensor_particle_force
from granular.measures.reflection import first_hump_peak
from granular.studies.fe_dynamics import fe_run, measures, momentum_of

REPO = Path(__file__).resolve().parents[1]
#: the finer mesh: (elements through the wall, h_contact [m], grading); the study's is
#: the config's (the chain block's mesh, the thickness block's elements through the wall)
FINE = (3, 1.6e-4, 0.4)
QUANT = ("f1_lp", "fn_lp", "ratio_lp", "ratio_hump", "t_arrival", "f1_raw", "fn_raw")
COUNT = 4
#: the first-hump reading's threshold (ch4_hc's chain.hump_threshold)
HUMP = 0.2


def _hump_ratio(r, fc: float) -> float:
    """F_N / F_1 of the first humps of the low-passed particle forces."""
    lp = lowpass(r.t, sensor_particle_force(r.contact_force[:, :-1], r.contact_force[:, 1:]),
                 fc)
    return first_hump_peak(r.t, lp[:, COUNT - 1], HUMP) / first_hump_peak(r.t, lp[:, 0], HUMP)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path,
                    default=REPO / "benchmarks" / "fe_dynamics_thickness.md")
    ap.add_argument("--r-over-t", nargs="+", type=float, default=[2.0, 4.0, 16.0])
    args = ap.parse_args(argv)
    cfg = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    sc, th = cfg["chain"], cfg["sets"]["full"]["thickness"]
    v = float(th["velocity"])
    duration = (COUNT + 3) * 120e-6
    table = load_materials()
    meshes = {"study": (int(th["n_through"]), float(sc["mesh"]["h_contact"]),
                        float(sc["mesh"]["grading"])), "fine": FINE}
    rows = []
    for rt in args.r_over_t:
        sc_t = {**sc, "r_over_t": rt}
        res = {}
        for name, (nt, h, g) in meshes.items():
            t0 = time.process_time()
            r = fe_run(sc_t, table, COUNT, v, nt, duration, "sphere",
                       mesh={"h_contact": h, "grading": g})
            cpu = time.process_time() - t0
            m = measures(r.t, r.contact_force, COUNT, float(sc["lowpass"]),
                         float(sc["arrival_fraction"]), momentum_of(sc_t, table, v))
            m["ratio_hump"] = _hump_ratio(r, float(sc["lowpass"]))
            res[name] = (m, r.info, cpu)
            print(rt, name, f"{cpu:.1f} s", {k: round(m[k], 6) for k in QUANT}, flush=True)
        ref = res["fine"][0]
        for name in meshes:
            m, info, cpu = res[name]
            rows.append((rt, name, info, cpu, m, {k: m[k] / ref[k] - 1.0 for k in QUANT}))
    load = os.getloadavg()[0]
    lines = [
        "# fe_dynamics Table 7 scenes: mesh check at other wall thicknesses (measured)",
        "",
        f"{COUNT} Al 6061 tubes (2R = l = 19.05 mm) on a rigid wall, M/m = "
        f"{sc['mass_ratio']}, struck at {v:g} m/s by the PTFE sphere (FE striker on the "
        f"Hertz law, patch at least {1e3 * float(sc['sphere']['patch_min']):g} mm), "
        f"{1e6 * duration:g} us; measures of granular.studies.fe_dynamics.measures, "
        f"low-passed at {float(sc['lowpass']) / 1e3:g} kHz (LP), N = {COUNT}. Meshes: "
        "study = 2 elements through the wall, h_contact 0.4 mm, grading 0.5 (the full "
        "set's thickness study); fine = 3 through, 0.16 mm, grading 0.4. d = change of "
        "the study mesh against the fine one.",
        "",
        f"Host: 2 cores, shared; load average {load:.1f} at the end. Written by "
        f"benchmarks/fe_dynamics_thickness.py on {_dt.date.today()}.",
        "",
        "| R/t | mesh | elements | dt [ns] | steps | energy err | F_1 LP [N] | F_N LP [N] "
        "| F_N/F_1 LP | F_N/F_1 first hump | t_arr [us] | F_N/F_1 raw | d F_1 LP | "
        "d F_N LP | d ratio LP | d ratio hump | d t_arr | d F_1 raw | d F_N raw | CPU [s] |",
        "|---" * 20 + "|",
    ]
    for rt, name, info, cpu, m, d in rows:
        lines.append(
            f"| {rt:g} | {name} | {int(info['elements'])} | {1e9 * info['dt']:.3g} | "
            f"{int(info['steps'])} | {info['energy_error']:.1e} | {m['f1_lp']:.4g} | "
            f"{m['fn_lp']:.4g} | {m['ratio_lp']:.4f} | {m['ratio_hump']:.4f} | "
            f"{1e6 * m['t_arrival']:.1f} | "
            f"{m['ratio_raw']:.4f} | "
            + " | ".join(f"{100 * d[k]:+.1f} %" for k in QUANT) + f" | {cpu:.1f} |")
    args.out.write_text("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
