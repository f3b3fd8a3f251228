"""The fe_dynamics target's full set (issue 22): the text's 20 tubes at its four speeds.

Reads what the pipeline wrote for the full set,

    snakemake fe_dynamics --cores 2 --config 'fe_dynamics={set: full}'

(the chain study's merged dataset results/fe_dynamics/chain.nc and its chunk jobs'
Snakemake benchmark files; the thickness study's results/fe_dynamics/thickness.nc and
its table where they exist), and writes benchmarks/fe_dynamics_full.md: mu(16) =
F_16 / F_1 of every route beside the text (config/paper_values.yaml), the FE's
energy errors and steps, the CPU and wall time of each job, and Table 7 in FE. It
runs no simulation.

    PYTHONPATH=src python benchmarks/fe_dynamics_full.py [--results DIR]
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
from pathlib import Path

import pandas as pd
import xarray as xr
import yaml

from granular.figures.ch4_hc import MU16_KEYS

REPO = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results")
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "fe_dynamics_full.md")
    args = ap.parse_args(argv)
    ds = xr.load_dataset(args.results / "fe_dynamics" / "chain.nc")
    if ds.attrs.get("set") != "full":
        raise SystemExit(f"{args.results}/fe_dynamics/chain.nc is not the full set's")
    paper = {e["id"]: e["value"] for e in yaml.safe_load(
        (REPO / "config" / "paper_values.yaml").read_text())["ch4_hc"]}
    rows = []
    for v in ds.velocity.values.astype(float):
        text = paper.get(f"ch4.mu16.{MU16_KEYS.get(v, '')}")
        for imp in ds.impactor.values.astype(str):
            s = ds.sel(velocity=v, impactor=imp)
            row = {"v (m/s)": v, "impactor": imp}
            for r in ds.route.values.astype(str):
                row[f"{r} LP"] = float(s.ratio_lp.sel(route=r))
            row["fe raw"] = float(s.ratio_raw.sel(route="fe"))
            row["text"] = text
            row["fe LP / text - 1"] = row["fe LP"] / text - 1 if text else float("nan")
            row["tabulated / text - 1"] = (row["tabulated LP"] / text - 1 if text
                                           else float("nan"))
            row["FE F_1 LP (N)"] = float(s.f1_lp.sel(route="fe"))
            row["FE F_16 LP (N)"] = float(s.fn_lp.sel(route="fe"))
            row["FE energy error"] = float(s.fe_energy_error)
            row["FE steps"] = int(s.fe_steps)
            row["FE elements"] = int(s.fe_elements)
            row["FE CPU (s)"] = float(s.cpu_time.sel(route="fe"))
            rows.append(row)
    mu = pd.DataFrame(rows)
    jobs = []
    for p in [*sorted((args.results / "benchmarks" / "fe_dynamics_chunk").glob("*.tsv")),
              *sorted((args.results / "benchmarks" / "fe_dynamics_study").glob("*.tsv"))]:
        b = pd.read_csv(p, sep="\t").iloc[0]
        jobs.append({"job": p.stem, "wall (s)": float(b["s"]),
                     "CPU (s)": float(b["cpu_time"]), "max RSS (MB)": float(b["max_rss"])})
    jb = pd.DataFrame(jobs)
    host = f"{os.cpu_count()} cores"
    text = [
        "# fe_dynamics full set: mu(16) of the text's 20-tube chain (measured)",
        "",
        f"Written by benchmarks/fe_dynamics_full.py on {_dt.date.today()} from the "
        f"pipeline's full set ({host}). Chain: {int(ds.attrs['count'])} Al 6061 tubes, "
        f"R/t = {ds.attrs['r_over_t']:g}, M/m = {ds.attrs['mass_ratio']:g}, on a rigid "
        f"wall, {ds.attrs['duration'] * 1e3:g} ms; mu(16) = F_16 / F_1 of the particle "
        f"forces' peaks low-passed at {ds.attrs['lowpass'] / 1e3:g} kHz (LP) or raw. "
        "Routes: fe (plane-strain FE of every body), tabulated / power (point masses on "
        "the static calibration). text: Zhang sec. 4.1.3.1 and App. K (3D "
        "ABAQUS/Explicit, PTFE sphere impactor).",
        "",
        mu.to_markdown(index=False, floatfmt=".4g"),
        "",
        "Jobs (the chain study's chunks, one per velocity, and the other studies; "
        "Snakemake's benchmark files):",
        "",
        jb.to_markdown(index=False, floatfmt=".1f") if len(jb) else "(none found)",
        "",
    ]
    t7 = args.results / "tables" / "fe_dynamics" / "thickness.md"
    if t7.is_file():
        text += ["## Table 7 in FE (the thickness study; the pipeline's table)", "",
                 t7.read_text(), ""]
    args.out.write_text("\n".join(text))
    print(args.out.read_text())


if __name__ == "__main__":
    main()
