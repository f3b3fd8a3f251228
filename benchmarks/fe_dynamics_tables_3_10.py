"""The fe_dynamics target's full set (issue 22): Table 3's numerical speeds and Table 10's
simulated ratio in FE, as the pipeline wrote them.

Reads the full set's studies ``spheres`` and ``table10``,

    snakemake results/fe_dynamics/spheres.nc results/fe_dynamics/table10.nc --cores 2 \\
        --config 'fe_dynamics={set: full}'

(results/fe_dynamics/{spheres,table10}.nc and their Snakemake benchmark files), renders
their tables with the pipeline's own renderers and the paper values, lists the paper rows
the target writes for them, and writes benchmarks/fe_dynamics_tables_3_10.md, keeping
the hand-written reading below the heading ``## Reading``. It runs no simulation.

    PYTHONPATH=src python benchmarks/fe_dynamics_tables_3_10.py [--results DIR]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import tempfile
from pathlib import Path

import pandas as pd
import xarray as xr
import yaml

from granular.figures import fe_dynamics as FF

REPO = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results")
    ap.add_argument("--out", type=Path,
                    default=REPO / "benchmarks" / "fe_dynamics_tables_3_10.md")
    args = ap.parse_args(argv)
    entries = yaml.safe_load((REPO / "config" / "paper_values.yaml").read_text())
    paper = {e["id"]: {"value": e.get("value"), "pm": e.get("pm")}
             for ch in ("ch3", "ch5") for e in entries[ch]}
    ch3 = yaml.safe_load((REPO / "config" / "ch3.yaml").read_text())["ch3"]["sensor"]
    refs = {c["id"]: c["paper"] for c in ch3["cases"] if "V_fe" in (c.get("paper") or {})}
    sph = xr.load_dataset(args.results / "fe_dynamics" / "spheres.nc")
    t10 = xr.load_dataset(args.results / "fe_dynamics" / "table10.nc")
    with tempfile.TemporaryDirectory() as tmp:
        FF.spheres_table(refs, sph, Path(tmp) / "spheres", paper)
        FF.table10_table(t10, Path(tmp) / "table10", paper)
        t3_md = (Path(tmp) / "spheres.md").read_text()
        t10_md = (Path(tmp) / "table10.md").read_text()
    rows = FF.values(sph, t10, t3=refs)
    jobs = []
    for name in ("spheres", "table10"):
        p = args.results / "benchmarks" / "fe_dynamics_study" / f"{name}.tsv"
        if p.is_file():
            b = pd.read_csv(p, sep="\t").iloc[0]
            jobs.append({"job": name, "wall (s)": float(b["s"]),
                         "CPU (s)": float(b["cpu_time"]), "max RSS (MB)": float(b["max_rss"])})
    per_mesh = []
    for case in sph.case.values.astype(str):
        for k, per in enumerate(sph.mesh.values):
            c = sph.sel(case=case).isel(mesh=k)
            per_mesh.append({"case": case, "a/h": per, "h (um)": 1e6 * float(c.fe_h_contact),
                             "elements": int(c.fe_elements), "dt (ns)": 1e9 * float(c.fe_dt),
                             "steps": int(c.fe_steps), "V raw (m/s)": float(c.V_fe),
                             "V LP (m/s)": float(c.V_fe_lp),
                             "energy error": float(c.fe_energy_error),
                             "CPU (s)": float(c.cpu_time_fe)})
    for name in t10.configuration.values.astype(str):
        for k, h in enumerate(t10.mesh.values):
            c = t10.sel(configuration=name).isel(mesh=k)
            per_mesh.append({"case": f"table10 configuration {name}", "h (um)": 1e6 * h,
                             "elements": int(c.fe_elements), "dt (ns)": 1e9 * float(c.fe_dt),
                             "steps": int(c.fe_steps), "alpha raw": float(c.alpha_fe),
                             "alpha LP": float(c.alpha_fe_lp),
                             "energy error": float(c.fe_energy_error),
                             "CPU (s)": float(c.cpu_time_fe)})
    old = args.out.read_text() if args.out.exists() else ""
    reading = old[old.index("## Reading"):] if "## Reading" in old else ""
    text = [
        "# fe_dynamics full set: Table 3's numerical speeds and Table 10's ratio in FE "
        "(measured)", "",
        f"Written by benchmarks/fe_dynamics_tables_3_10.py on {_dt.date.today()} from the "
        f"pipeline's datasets (studies `spheres` and `table10` of the full set).", "",
        "## Table 3 (the pipeline's table `fe_dynamics/spheres`)", "", t3_md, "",
        "## Table 10 (the pipeline's table `fe_dynamics/table10`)", "", t10_md, "",
        "## Every mesh", "",
        pd.DataFrame(per_mesh).to_markdown(index=False, floatfmt=".5g"), "",
        "## Paper rows the target writes for them", "",
        "\n".join(f"- `{k}`: {v['value']:.5g} ({v['note']})" for k, v in sorted(rows.items()))
        or "(none: no sweep is within the mesh tolerance)", "",
        "## Jobs (Snakemake's benchmark files)", "",
        pd.DataFrame(jobs).to_markdown(index=False, floatfmt=".1f") if jobs else "(none)", "",
    ]
    args.out.write_text("\n".join(text) + ("\n" + reading if reading else ""))
    print(args.out.read_text())


if __name__ == "__main__":
    main()
