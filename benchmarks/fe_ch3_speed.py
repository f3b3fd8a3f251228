"""Chapter 3, Table 3's "numerical" wave speed from an axisymmetric FE sphere chain
(issue 22, phase 2; not a pipeline rule: it does not fit the target's CPU budget).

Zhang sec. 3.1.3, Table 3: stainless-steel spheres (2R = 20 mm, ``steel_t2``) in a row
on a rigid wall, struck by an identical sphere at 0.3 m/s; the speed from the times of
the particle-force maxima of particles 5 and 10, distance 10 R (config/ch3.yaml,
``sensor``). The text's ABAQUS FE gives 555.2 m/s, the experiment 521.25 +- 5.16 m/s.
Here: the axisymmetric FE of every sphere (granular.fe_dynamics, three meshes) and the
pipeline's Hertz DEM on the same shortened chain (14 spheres: the wall's reflection
reaches particle 10 after its maximum), each speed from raw and from 50 kHz low-passed
particle forces. Each row is kept in benchmarks/fe_ch3_speed.json as it is measured, so
the finer meshes can run as separate processes (one core each) and the table is written
from every row measured so far: benchmarks/fe_ch3_speed.md.

    PYTHONPATH=src python benchmarks/fe_ch3_speed.py                # DEM and the 3 meshes
    PYTHONPATH=src python benchmarks/fe_ch3_speed.py --mesh 5e-5:0.3 --no-dem
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import time
from pathlib import Path

import numpy as np

from granular.base.materials import load_materials
from granular.fe_dynamics.ch4 import lowpass
from granular.fe_dynamics.meshes import half_section
from granular.fe_dynamics.model import Body, Chain, Options, run
from granular.numerics.integrate import run as dem_run
from granular.scene import build_scene

REPO = Path(__file__).resolve().parents[1]
N, V, D = 14, 0.3, 0.020
SENSORS = (5, 10)
DURATION = 5.0e-4
REC = 0.2e-6
FC = 50e3
MESHES = ((4e-4, 0.45), (2e-4, 0.4), (1e-4, 0.35))


def speeds(t: np.ndarray, F: np.ndarray) -> tuple[float, float]:
    """(raw, low-passed) speed [m/s] from contact forces F (n_rec, N + 1)."""
    pf = 0.5 * (F[:, :-1] + F[:, 1:])
    lp = lowpass(t, pf, FC)
    i, j = SENSORS[0] - 1, SENSORS[1] - 1
    dist = (SENSORS[1] - SENSORS[0]) * D
    return (dist / (t[np.argmax(pf[:, j])] - t[np.argmax(pf[:, i])]),
            dist / (t[np.argmax(lp[:, j])] - t[np.argmax(lp[:, i])]))


def _order(row: list) -> float:
    """DEM first, then the meshes from coarse to fine."""
    return float("-inf") if row[2] == "-" else -float(row[2])


def _dem(mats: dict, keep) -> None:
    """The Hertz DEM on the same chain."""
    t0 = time.process_time()
    sc = build_scene({
        "name": "ch3 sensor, 14 spheres", "duration": DURATION,
        "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": D,
                       "count": N}],
        "striker": {"shape": "sphere", "material": "steel_t2", "diameter": D,
                    "velocity": V},
        "end": {"type": "wall", "material": "rigid"},
        "record": {"contacts": "all", "series": ["contact_force"], "interval": REC}}, mats)
    r = dem_run(sc.system, sc.duration, sc.record, sc.numerics)
    vr, vl = speeds(r.time, r.contact_force[:, :N + 1])
    keep(("DEM (Hertz point masses)", "-", "-", "-", r.energy_error, vr, vl,
          time.process_time() - t0))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "fe_ch3_speed.md")
    ap.add_argument("--mesh", action="append", default=None, metavar="H:GRADING",
                    help="contact element size [m] and grading; repeatable "
                         "(default: the three of MESHES)")
    ap.add_argument("--no-dem", action="store_true", help="skip the DEM row")
    ap.add_argument("--write-only", action="store_true",
                    help="run nothing: write the table from the rows measured so far")
    args = ap.parse_args(argv)
    meshes = (() if args.write_only else MESHES if args.mesh is None else
              tuple(tuple(float(x) for x in m.split(":")) for m in args.mesh))
    mats = load_materials()
    st = mats["steel_t2"]
    store = args.out.with_suffix(".json")
    rows = {}
    if store.exists():
        rows = {r[0]: r for r in json.loads(store.read_text())}

    def keep(row: tuple) -> None:
        # re-read so that two processes measuring different meshes both land
        now = {r[0]: r for r in json.loads(store.read_text())} if store.exists() else {}
        now[row[0]] = [*row, str(_dt.date.today())]
        rows.clear()
        rows.update(now)
        store.write_text(json.dumps(sorted(now.values(), key=_order), indent=1) + "\n")
        print(row, flush=True)

    if not (args.no_dem or args.write_only):
        _dem(mats, keep)
    for h, g in meshes:
        t0 = time.process_time()
        mesh = half_section((D / 2,), 0.0, h_contact=h, grading=g)
        bodies = [Body(mesh, (st,), velocity=V)] + [Body(mesh, (st,)) for _ in range(N)]
        ch = Chain.build(bodies, Options(kinematics="axisymmetric", wall=True))
        res = run(ch, DURATION, n_records=int(round(DURATION / REC)))
        F = np.column_stack([res.interface_force, res.wall_force[:, 0]])
        vr, vl = speeds(res.t, F)
        keep((f"FE axisymmetric, h_contact {1e6 * h:g} um", ch.conn.shape[0],
              f"{1e9 * res.dt:.3g}", res.steps, res.energy_error, vr, vl,
              time.process_time() - t0))
    lines = [
        "# Chapter 3 Table 3's numerical speed from an axisymmetric FE sphere chain "
        "(measured)", "",
        f"{N} steel spheres (2R = 20 mm, steel_t2: E = {st.E:.3g} Pa, nu = {st.nu}, rho = "
        f"{st.rho}) on a rigid wall, an identical striker at {V} m/s, {1e6 * DURATION:g} us; "
        f"speed = 10 R / (t10 - t5) of the particle-force maxima of particles 5 and 10, raw "
        f"and low-passed at {FC / 1e3:g} kHz. Text (Table 3): FE 555.2 m/s, theory 527.4, "
        "experiment 521.25 +- 5.16; the pipeline's DEM (N = 20): config/ch3.yaml sensor.",
        "",
        "Host: 2 cores, shared (CPU times are process time; other jobs ran beside the "
        "finer meshes). Written by benchmarks/fe_ch3_speed.py.", "",
        "| model | elements | dt [ns] | steps | energy err | V raw [m/s] | V LP [m/s] | CPU [s] "
        "| measured |",
        "|---|---|---|---|---|---|---|---|---|"]
    for m, el, dt, steps, ee, vr, vl, cpu, day in sorted(rows.values(), key=_order):
        lines.append(f"| {m} | {el} | {dt} | {steps} | {ee:.1e} | {vr:.2f} | {vl:.2f} | "
                     f"{cpu:.1f} | {day} |")
    # the hand-written reading below the table is kept
    old = args.out.read_text() if args.out.exists() else ""
    reading = old[old.index("## Reading"):] if "## Reading" in old else ""
    args.out.write_text("\n".join(lines) + "\n" + ("\n" + reading if reading else ""))
    print("wrote", args.out)


if __name__ == "__main__":
    main()
