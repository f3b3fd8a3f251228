"""The fe_dynamics target's full set (issue 22): Fig. 7's core-shell chains in FE, as the
pipeline wrote them.

Reads the full set's study ``core_shell``,

    snakemake results/fe_dynamics/core_shell.nc --cores 1 --config 'fe_dynamics={set: full}'

(results/fe_dynamics/core_shell.nc and its Snakemake benchmark file), renders its table
with the pipeline's own renderer and the paper values, lists the paper rows the target
writes for it and every mesh's cost, and writes benchmarks/fe_dynamics_core_shell.md,
keeping the hand-written reading below the heading ``## Reading``. It runs no
simulation.

    PYTHONPATH=src python benchmarks/fe_dynamics_core_shell.py [--results DIR]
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
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "fe_dynamics_core_shell.md")
    args = ap.parse_args(argv)
    entries = yaml.safe_load((REPO / "config" / "paper_values.yaml").read_text())
    paper = {e["id"]: {"value": e.get("value"), "pm": e.get("pm")} for e in entries["ch2"]}
    ds = xr.load_dataset(args.results / "fe_dynamics" / "core_shell.nc")
    with tempfile.TemporaryDirectory() as tmp:
        FF.core_shell_table(ds, Path(tmp) / "core_shell", paper)
        table = (Path(tmp) / "core_shell.md").read_text()
    rows = FF.values(ds)
    per_mesh = []
    for name in ds.configuration.values.astype(str):
        for k, h in enumerate(ds.mesh.values):
            c = ds.sel(configuration=name).isel(mesh=k)
            per_mesh.append({"configuration": name, "h (um)": 1e6 * h,
                             "elements": int(c.fe_elements), "dt (ns)": 1e9 * float(c.fe_dt),
                             "steps": int(c.fe_steps), "F_m raw (N)": float(c.F_m_fe),
                             "F_m LP (N)": float(c.F_m_fe_lp), "L_s raw": float(c.L5_fe),
                             "V raw (m/s)": float(c.V_fe),
                             "energy error": float(c.fe_energy_error),
                             "CPU (s)": float(c.cpu_time_fe)})
    jobs = []
    p = args.results / "benchmarks" / "fe_dynamics_study" / "core_shell.tsv"
    if p.is_file():
        b = pd.read_csv(p, sep="\t").iloc[0]
        jobs.append({"job": "core_shell", "wall (s)": float(b["s"]),
                     "CPU (s)": float(b["cpu_time"]), "max RSS (MB)": float(b["max_rss"])})
    old = args.out.read_text() if args.out.exists() else ""
    reading = old[old.index("## Reading"):] if "## Reading" in old else ""
    text = [
        "# fe_dynamics full set: Fig. 7's core-shell chains in FE (measured)", "",
        f"Written by benchmarks/fe_dynamics_core_shell.py on {_dt.date.today()} from the "
        f"pipeline's dataset (study `core_shell` of the full set).", "",
        "## The pipeline's table `fe_dynamics/core_shell`", "", table, "",
        "## Every mesh", "",
        pd.DataFrame(per_mesh).to_markdown(index=False, floatfmt=".5g"), "",
        "## Paper rows the target writes", "",
        "\n".join(f"- `{k}`: {v['value']:.5g} ({v['note']})" for k, v in sorted(rows.items()))
        or "(none: no measure is within the mesh tolerance)", "",
        "## Job (Snakemake's benchmark file)", "",
        pd.DataFrame(jobs).to_markdown(index=False, floatfmt=".1f") if jobs else "(none)", "",
    ]
    args.out.write_text("\n".join(text) + ("\n" + reading if reading else ""))
    print(args.out.read_text())


if __name__ == "__main__":
    main()
