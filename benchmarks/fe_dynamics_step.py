"""Step-size check of the fe_dynamics target's reduced scene (issue 22, phase 2).

The FE runs of :func:`granular.studies.fe_dynamics.chain` at the stable step (safety
0.8) and at fractions of it, on the reduced set's meshes; writes the measures and their
change against the smallest step to benchmarks/fe_dynamics_step.md. One run at a time.

    PYTHONPATH=src python benchmarks/fe_dynamics_step.py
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
#: (impactor, velocity, elements through the wall, step fractions); 0.77: the step a
#: guide's penalty bound sets on the 0.1 m/s mesh (3.64 of 4.71 ns)
PLAN = (("tube", 0.1, 1, (1.0, 0.77, 0.5)), ("sphere", 0.1, 1, (1.0, 0.5)),
        ("tube", 10.0, 2, (1.0, 0.5)))
QUANT = ("f1_lp", "fn_lp", "ratio_lp", "t_arrival", "f1_raw", "fn_raw")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "fe_dynamics_step.md")
    args = ap.parse_args(argv)
    cfg = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    sc, red = cfg["chain"], cfg["sets"]["reduced"]
    table = load_materials()
    lines = [
        "# fe_dynamics reduced scene: step-size check (measured)",
        "",
        f"The reduced set's FE runs (config/fe_dynamics.yaml: {red['count']} tubes, "
        f"{1e6 * float(red['duration']):g} us) at fractions of the stable step (dt = 0.8 x "
        "the element-frequency bound); d = change against the smallest step. Measures "
        "as benchmarks/fe_dynamics_mesh.md.",
        "",
        "| impactor | v [m/s] | through wall | dt [ns] | energy err | F_1 LP [N] | F_N LP [N] "
        "| F_N/F_1 LP | t_arr [us] | F_1 raw [N] | F_N raw [N] | d F_1 LP | d F_N LP | "
        "d ratio | d t_arr | d F_1 raw | d F_N raw | CPU [s] |",
        "|---" * 18 + "|",
    ]
    for imp, v, nt, factors in PLAN:
        rows = []
        for f in factors:
            t0 = time.process_time()
            r = fe_run(sc, table, int(red["count"]), v, nt, float(red["duration"]), imp,
                       dt_factor=f)
            cpu = time.process_time() - t0
            m = measures(r.t, r.contact_force, int(red["probe"]), float(sc["lowpass"]),
                         float(sc["arrival_fraction"]), momentum_of(sc, table, v))
            rows.append((r.info, m, cpu))
            print(imp, v, f, f"{cpu:.1f} s", {k: round(m[k], 6) for k in QUANT}, flush=True)
        ref = rows[-1][1]
        for info, m, cpu in rows:
            lines.append(
                f"| {imp} | {v:g} | {nt} | {1e9 * info['dt']:.3g} | "
                f"{info['energy_error']:.1e} | {m['f1_lp']:.4g} | {m['fn_lp']:.4g} | "
                f"{m['ratio_lp']:.4f} | {1e6 * m['t_arrival']:.1f} | {m['f1_raw']:.4g} | "
                f"{m['fn_raw']:.4g} | "
                + " | ".join(f"{100 * (m[k] / ref[k] - 1):+.2f} %" for k in QUANT)
                + f" | {cpu:.1f} |")
    lines += ["", f"Host: 2 cores, shared; load average {os.getloadavg()[0]:.1f} at the end. "
              f"Written by benchmarks/fe_dynamics_step.py on {_dt.date.today()}."]
    args.out.write_text("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
