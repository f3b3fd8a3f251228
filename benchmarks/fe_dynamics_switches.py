"""The FE's ingredient switches on the fe_dynamics target's reduced scene (issue 22).

Runs :func:`granular.studies.fe_dynamics.switches` (small strain, the two guides, bulk
viscosity; beside them the chain study's point masses and the other impactor; the
base run's impactor by ``--impactor``, default the tube) on the
reduced set of config/fe_dynamics.yaml, reading the chain study's dataset of a default
build (results/fe_dynamics/chain.nc), and writes benchmarks/fe_dynamics_switches.md.
The pipeline runs the same study on the full set only (its CPU budget).

    PYTHONPATH=src python benchmarks/fe_dynamics_switches.py [--impactor sphere]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import time
from pathlib import Path

import xarray as xr
import yaml

from granular.figures.fe_dynamics import switches_table
from granular.studies.fe_dynamics import SWITCHES, switches

REPO = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--chain", type=Path, default=REPO / "results" / "fe_dynamics" / "chain.nc")
    ap.add_argument("--impactor", choices=("tube", "sphere"), default="tube",
                    help="the base run's impactor (the full set's is the sphere)")
    ap.add_argument("--out", type=Path, default=None,
                    help="default benchmarks/fe_dynamics_switches.md (tube), "
                         "fe_dynamics_switches_sphere.md (sphere)")
    args = ap.parse_args(argv)
    if args.out is None:
        tail = "" if args.impactor == "tube" else "_sphere"
        args.out = REPO / "benchmarks" / f"fe_dynamics_switches{tail}.md"
    cfg = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    red = {"set": "reduced", "chain": cfg["chain"], **cfg["sets"]["reduced"],
           "switches": list(SWITCHES), "switch_impactor": args.impactor}
    with xr.open_dataset(args.chain) as f:
        if f.attrs.get("set") != "reduced" or f.attrs.get("count") != red["count"]:
            raise SystemExit(f"{args.chain} is not the reduced set's chain study")
    t0 = time.process_time()
    ds = switches(red, inputs=[str(args.chain)])
    cpu = time.process_time() - t0
    tmp = args.out.with_suffix(".tmp")
    switches_table(ds, tmp)
    table = tmp.with_suffix(".md").read_text()
    for ext in (".md", ".csv"):
        tmp.with_suffix(ext).unlink()
    dep = ds.ratio_velocity_change
    base = float(dep.sel(variant="base"))
    speeds = ", ".join(f"{float(c['velocity']):g}" for c in red["cases"])
    change = {w: float(dep.sel(variant=w)) for w in ds.variant.values.astype(str)}
    others = "; ".join(f"{w} {c:.4f} ({100 * (c / base - 1):+.1f} %)"
                       for w, c in change.items() if w != "base")
    lines = [
        "# fe_dynamics: the FE's ingredients one at a time (measured)",
        "",
        f"Reduced set of config/fe_dynamics.yaml ({red['count']} tubes, R/t = "
        f"{cfg['chain']['r_over_t']}, M/m = {cfg['chain']['mass_ratio']}, "
        f"{args.impactor} impactor, "
        f"velocities {speeds} m/s on the "
        "meshes of its cases); base = the chain study's FE run (large rotations, no guide, "
        "no bulk viscosity). Guides: rigid frictionless walls at half the clearance "
        "(19.10 mm: 25 um from a 19.05 mm tube; 19.50 mm: 225 um). Bulk viscosity: "
        "ABAQUS/Explicit's b1 = 0.06, b2 = 1.2.",
        "",
        f"Host: 2 cores, shared; load average {os.getloadavg()[0]:.1f} at the end; the "
        f"switches' runs took {cpu:.0f} s of CPU. Written by "
        f"benchmarks/fe_dynamics_switches.py on {_dt.date.today()}.",
        "",
        table,
        "",
        "## Which ingredient changes the ratio's dependence on velocity",
        "",
        f"F_N/F_1 (low-passed) at {max(ds.velocity.values):g} m/s over "
        f"{min(ds.velocity.values):g} m/s: base {base:.4f}; {others}.",
    ]
    args.out.write_text("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
