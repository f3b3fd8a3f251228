"""Mesh convergence and cost of the fe_dynamics target's reduced scene (issue 22, phase 2).

Runs the FE route of :func:`granular.studies.fe_dynamics.chain` on the reduced set's
chain (config/fe_dynamics.yaml) at each velocity and impactor on the meshes given, and
writes the measures (the study's own :func:`granular.studies.fe_dynamics.measures`),
their change against the finest mesh, and the cost per element and step, to
benchmarks/fe_dynamics_mesh.md. One process, one run at a time.

    PYTHONPATH=src python benchmarks/fe_dynamics_mesh.py
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import time
from pathlib import Path

import yaml

from granular.base.materials import load_materials
from granular.studies.fe_dynamics import fe_run, measures, momentum_of

REPO = Path(__file__).resolve().parents[1]
#: (elements through the wall, h_contact [m], grading): the reduced set's mesh at one
#: and two elements through the wall, and a finer one at three
MESHES = {"nt1": (1, 4.0e-4, 0.5), "nt2": (2, 4.0e-4, 0.5), "nt3": (3, 1.6e-4, 0.4)}
#: per velocity the meshes run
PLAN = {0.1: ("nt1", "nt2"), 10.0: ("nt1", "nt2", "nt3")}
QUANT = ("f1_lp", "fn_lp", "ratio_lp", "t_arrival", "f1_raw", "fn_raw")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "fe_dynamics_mesh.md")
    ap.add_argument("--impactors", nargs="+", default=["tube", "sphere"])
    args = ap.parse_args(argv)
    cfg = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    sc, red = cfg["chain"], cfg["sets"]["reduced"]
    table = load_materials()
    rows = []
    for imp in args.impactors:
        for v, meshes in PLAN.items():
            res = {}
            for name in meshes:
                nt, h, g = MESHES[name]
                t0 = time.process_time()
                r = fe_run(sc, table, int(red["count"]), v, nt, float(red["duration"]), imp,
                           mesh={"h_contact": h, "grading": g})
                cpu = time.process_time() - t0
                m = measures(r.t, r.contact_force, int(red["probe"]), float(sc["lowpass"]),
                             float(sc["arrival_fraction"]), momentum_of(sc, table, v))
                res[name] = (m, r.info, cpu)
                print(imp, v, name, f"{cpu:.1f} s", {k: round(m[k], 6) for k in QUANT},
                      flush=True)
            ref = res[meshes[-1]][0]
            for name in meshes:
                m, info, cpu = res[name]
                rows.append((imp, v, name, info, cpu, m,
                             {k: m[k] / ref[k] - 1.0 for k in QUANT}))
    load = os.getloadavg()[0]
    lines = [
        "# fe_dynamics reduced scene: mesh convergence and cost (measured)",
        "",
        f"Chain of config/fe_dynamics.yaml, set `reduced`: {red['count']} Al 6061 tubes "
        f"(R/t = {sc['r_over_t']}, 2R = l = 19.05 mm) on a rigid wall, M/m = "
        f"{sc['mass_ratio']}, struck by a tube of the section or the PTFE sphere (FE "
        "striker on the Hertz law, patch half-width the Hertz "
        f"contact radius, at least {1e3 * float(sc['sphere']['patch_min']):g} mm), "
        f"{1e6 * float(red['duration']):g} us; "
        f"measures of granular.studies.fe_dynamics.measures: low-passed at "
        f"{float(sc['lowpass']) / 1e3:g} kHz (LP); arrival: the impulse through the "
        f"contact beyond tube N at {sc['arrival_fraction']} of the impactor's momentum. "
        "Meshes: nt1/nt2 = 1/2 elements through the wall, h_contact "
        "0.4 mm, grading 0.5; nt3 = 3 through, 0.16 mm, grading 0.4. d = change against "
        "the finest mesh of the row's velocity.",
        "",
        f"Host: 2 cores, shared; load average {load:.1f} at the end. Written by "
        f"benchmarks/fe_dynamics_mesh.py on {_dt.date.today()}.",
        "",
        "| impactor | v [m/s] | mesh | elements | dt [ns] | steps | energy err | F_1 LP [N] "
        "| F_N LP [N] | F_N/F_1 LP | t_arr [us] | F_1 raw [N] | F_N raw [N] | d F_1 LP | "
        "d F_N LP | d ratio | d t_arr | d F_1 raw | d F_N raw | CPU [s] | ns/(el step) |",
        "|---" * 21 + "|",
    ]
    for imp, v, name, info, cpu, m, d in rows:
        lines.append(
            f"| {imp} | {v:g} | {name} | {int(info['elements'])} | {1e9 * info['dt']:.3g} "
            f"| {int(info['steps'])} | {info['energy_error']:.1e} | {m['f1_lp']:.4g} | "
            f"{m['fn_lp']:.4g} | {m['ratio_lp']:.4f} | {1e6 * m['t_arrival']:.1f} | "
            f"{m['f1_raw']:.4g} | {m['fn_raw']:.4g} | "
            + " | ".join(f"{100 * d[k]:+.1f} %" for k in QUANT)
            + f" | {cpu:.1f} | {1e9 * cpu / (info['elements'] * info['steps']):.0f} |")
    args.out.write_text("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
