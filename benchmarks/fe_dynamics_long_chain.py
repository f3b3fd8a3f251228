"""Table 7's thick walls on a longer chain (issue 22): tube 16's incident peak with no
reflection from the wall within the record.

On the text's 20-tube chain on a rigid wall the PTFE sphere's pulse at R/t = 2 is
longer than the way from tube 16 to the wall and back, so the two overlap at tube 16
(benchmarks/fe_dynamics_full.md). Here the same scene has 30 tubes and lasts 0.75 ms:
the pulse passes tube 16 before any reflection returns, so the run maxima are the
incident peaks. At R/t = 4 this checks the incident reading of the 20-tube chain
(:func:`granular.measures.reflection.before_reflection`); at R/t = 2 it gives the
incident mu(16) that the 20-tube chain cannot. Runs the full set's ``thickness`` study
(:func:`granular.studies.fe_dynamics.thickness`) on that chain and writes
benchmarks/fe_dynamics_long_chain.md.

    PYTHONPATH=src python benchmarks/fe_dynamics_long_chain.py --calibration \\
        results/contact_laws/tubes_al6061.nc
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import time
from pathlib import Path

import yaml

from granular.studies.fe_dynamics import thickness

REPO = Path(__file__).resolve().parents[1]
COUNT, PROBE, DURATION = 30, 16, 0.75e-3


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--calibration", type=Path,
                    default=REPO / "results" / "contact_laws" / "tubes_al6061.nc")
    ap.add_argument("--out", type=Path,
                    default=REPO / "benchmarks" / "fe_dynamics_long_chain.md")
    args = ap.parse_args(argv)
    fe = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    th = fe["sets"]["full"]["thickness"]
    cfg = {"set": "long", "chain": fe["chain"], "count": COUNT, "probe": PROBE,
           "duration": DURATION, "thickness": {**th, "r_over_t": [2, 4]}}
    paper = {e["id"]: e["value"] for e in yaml.safe_load(
        (REPO / "config" / "paper_values.yaml").read_text())["ch4_hc"]}
    t0 = time.perf_counter()
    ds = thickness(cfg, inputs=[str(args.calibration)])
    wall = time.perf_counter() - t0
    lines = [
        "# fe_dynamics: Table 7's thick walls on a 30-tube chain (measured)",
        "",
        f"The full set's thickness study on {COUNT} tubes (probe {PROBE}), "
        f"{DURATION * 1e3:g} ms, {th['velocity']:g} m/s, PTFE sphere, "
        f"{th['n_through']} elements through the wall: no reflection from the wall "
        "reaches tube 16 within the record, so the run maxima of the low-passed forces "
        f"are the incident peaks. Written by benchmarks/fe_dynamics_long_chain.py on "
        f"{_dt.date.today()} ({os.cpu_count()} cores), {wall:.0f} s wall.",
        "",
        "| R/t | text mu(16) | FE mu(16) | FE vs text | point masses, tabulated | "
        "tabulated vs text | power law | FE F_1 [N] | FE F_16 [N] | FE energy error | "
        "FE CPU [s] |",
        "|---" * 11 + "|",
    ]
    for rt in ds.r_over_t.values.astype(float):
        x = ds.sel(r_over_t=rt)
        text = float(paper[f"ch4.t7.rt{rt:g}"])
        fe_, tab = float(x.ratio_lp.sel(route="fe")), float(x.ratio_lp.sel(route="tabulated"))
        lines.append(
            f"| {rt:g} | {text:.4g} | {fe_:.4f} | {100 * (fe_ / text - 1):+.1f} % | "
            f"{tab:.4f} | {100 * (tab / text - 1):+.1f} % | "
            f"{float(x.ratio_lp.sel(route='power')):.4f} | "
            f"{float(x.f1_lp.sel(route='fe')):.1f} | {float(x.fn_lp.sel(route='fe')):.1f} | "
            f"{float(x.fe_energy_error):.1e} | {float(x.cpu_time.sel(route='fe')):.0f} |")
    args.out.write_text("\n".join(lines) + "\n")
    print(args.out.read_text())


if __name__ == "__main__":
    main()
