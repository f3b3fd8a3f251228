"""The FE's ingredient switches on the text's 20-tube chain (issue 22), run apart.

The full set's ``switches`` study reads its base run, the point masses and the other
impactor from the full set's chain study (four jobs, 2.3 h of CPU). This script runs
only what the switches add, one velocity per process so that two run side by side:
the FE base run (the PTFE sphere, large rotations, no guide, no bulk viscosity) and each
switch of :data:`granular.studies.fe_dynamics.SWITCHES`, with the same calls
(:func:`fe_run`, :func:`measures`) and the same set (config/fe_dynamics.yaml, full) as
the study. Each run's numbers are appended to ``<workdir>/v<velocity>.json`` as it
ends, so a run cut short keeps the ones before it; ``--report`` joins the files of both
velocities with the chain study's point-mass and tube-impactor readings of
benchmarks/fe_dynamics_full.md into benchmarks/fe_dynamics_switches_full.md.

    PYTHONPATH=src python benchmarks/fe_dynamics_switches_full.py --velocity 0.1 &
    PYTHONPATH=src python benchmarks/fe_dynamics_switches_full.py --velocity 10 &
    PYTHONPATH=src python benchmarks/fe_dynamics_switches_full.py --report
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import time
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[1]
#: the order of the runs: the base first (every change is against it), then one guide,
#: large rotations and bulk viscosity (twice the cost), the second guide last
ORDER = ("base", "guide_19.50mm", "small_strain", "bulk_viscosity", "guide_19.10mm")
#: the full set's chain study on the same scene (benchmarks/fe_dynamics_full.md, the
#: run of 6ecb796): mu(16) low-passed of the routes the switches do not rerun
CHAIN = {0.1: {"point_masses": 0.7887, "tube_impactor": 0.5583, "base": 0.931},
         10.0: {"point_masses": 0.7222, "tube_impactor": 0.5437, "base": 0.5294}}


def text_mu16() -> dict[float, float]:
    """The text's mu(16) at each velocity (config/paper_values.yaml, ``ch4.mu16.*``)."""
    from granular.figures.ch4_hc import MU16_KEYS
    from granular.io.paper import load_paper_values

    vals = {e["id"]: e["value"]
            for e in load_paper_values(REPO / "config" / "paper_values.yaml")}
    return {v: float(vals[f"ch4.mu16.{k}"]) for v, k in MU16_KEYS.items()}


def full_set() -> dict:
    """config/fe_dynamics.yaml's full set, merged as the pipeline merges it."""
    cfg = yaml.safe_load((REPO / "config" / "fe_dynamics.yaml").read_text())["fe_dynamics"]
    return {"set": "full", "chain": cfg["chain"], **cfg["sets"]["full"]}


def run(velocity: float, workdir: Path) -> None:
    """Every variant of :data:`ORDER` at one velocity, each appended as it ends."""
    from granular.base.materials import load_materials
    from granular.studies.fe_dynamics import SWITCHES, fe_run, measures, momentum_of

    cfg = full_set()
    case = next(c for c in cfg["cases"] if float(c["velocity"]) == velocity)
    sc, table = cfg["chain"], load_materials()
    out = workdir / f"v{velocity:g}.json"
    rows = json.loads(out.read_text()) if out.exists() else []
    done = {r["variant"] for r in rows}
    for name in ORDER:
        if name in done:
            continue
        t0, w0 = time.process_time(), time.perf_counter()
        res = fe_run(sc, table, int(cfg["count"]), velocity, int(case["n_through"]),
                     float(cfg["duration"]), str(cfg["switch_impactor"]),
                     switch=None if name == "base" else SWITCHES[name])
        cpu, wall = time.process_time() - t0, time.perf_counter() - w0
        q = measures(res.t, res.contact_force, int(cfg["probe"]), float(sc["lowpass"]),
                     float(sc["arrival_fraction"]), momentum_of(sc, table, velocity))
        np.savez_compressed(workdir / f"v{velocity:g}_{name}.npz", t=res.t,
                            contact_force=res.contact_force)
        rows.append({"variant": name, "velocity": velocity, **q, "cpu_s": cpu,
                     "wall_s": wall, "energy_error": float(res.info["energy_error"]),
                     "dt": float(res.info["dt"]), "steps": int(res.info.get("steps", -1))})
        out.write_text(json.dumps(rows, indent=1))
        print(f"v={velocity:g} {name}: mu(16) LP {q['ratio_lp']:.4f}, {cpu:.0f} s CPU",
              flush=True)


def report(workdir: Path, out: Path) -> None:
    """benchmarks/fe_dynamics_switches_full.md from both velocities' files."""
    import pandas as pd

    rows = []
    for v in sorted(CHAIN):
        f = workdir / f"v{v:g}.json"
        rows += json.loads(f.read_text()) if f.exists() else []
    df = pd.DataFrame(rows)
    ratio = {(r.variant, r.velocity): r.ratio_lp for r in df.itertuples()}
    lo, hi = sorted(CHAIN)
    lines = [
        "# fe_dynamics: the FE's ingredients on the text's 20 tubes (measured)",
        "",
        "Full set of config/fe_dynamics.yaml: 20 Al 6061 tubes, R/t = 20, M/m = 1, the "
        "PTFE sphere on the 3D sphere-cylinder law, a rigid wall, 2.76 ms, two elements "
        "through the wall; mu(16) = F_16 / F_1 of the particle forces' peaks low-passed "
        "at 20 kHz (LP) or raw. base: large rotations, no guide, no bulk viscosity. "
        "Guides: rigid frictionless walls at half the clearance (19.10 mm: 25 um from a "
        "19.05 mm tube; 19.50 mm: 225 um). Bulk viscosity: ABAQUS/Explicit's b1 = 0.06, "
        "b2 = 1.2. Point masses and the tube impactor: the chain study's runs "
        "(benchmarks/fe_dynamics_full.md), not rerun.",
        "",
        f"Written by benchmarks/fe_dynamics_switches_full.py --report on "
        f"{_dt.date.today()}; host: 2 cores, the two velocities side by side (CPU "
        "times are each run's own).",
        "",
        "## Runs",
        "",
    ]
    cols = ["velocity", "variant", "ratio_lp", "f1_lp", "fn_lp", "ratio_raw", "t_arrival",
            "energy_error", "steps", "cpu_s"]
    show = df[cols].copy()
    show["t_arrival"] = show["t_arrival"] * 1e3
    show = show.rename(columns={
        "velocity": "v (m/s)", "ratio_lp": "mu(16) LP", "f1_lp": "F_1 LP (N)",
        "fn_lp": "F_16 LP (N)", "ratio_raw": "mu(16) raw", "t_arrival": "arrival (ms)",
        "energy_error": "energy error", "cpu_s": "CPU (s)"})
    lines += [show.to_markdown(index=False, floatfmt=".4g"), ""]
    lines += ["## mu(16) at 10 m/s over mu(16) at 0.1 m/s", "",
              "| variant | mu(16) 0.1 m/s | mu(16) 10 m/s | 10 / 0.1 | against base |",
              "|---|---|---|---|---|"]
    base = ratio.get(("base", hi), np.nan) / ratio.get(("base", lo), np.nan)
    missing = []
    for name in (*ORDER, "point_masses", "tube_impactor"):
        a = ratio.get((name, lo), CHAIN[lo].get(name, np.nan))
        b = ratio.get((name, hi), CHAIN[hi].get(name, np.nan))
        if np.isnan(a) or np.isnan(b):
            missing.append(name)
            continue
        lines.append(f"| {name} | {a:.4f} | {b:.4f} | {b / a:.3f} | "
                     f"{100 * (b / a / base - 1):+.1f} % |")
    if missing:
        lines += ["", "Not run at both velocities: " + ", ".join(missing) + " (the script "
                  "resumes where its files stop)."]
    text = text_mu16()
    lines += ["", f"The text (Zhang sec. 4.1.3.1, App. K): {text[lo]:g} and {text[hi]:g}, "
              f"10 / 0.1 = {text[hi] / text[lo]:.3f}. The chain study's base run gave "
              f"{CHAIN[lo]['base']} and {CHAIN[hi]['base']}.", ""]
    png = out.with_suffix(".png")
    figure(workdir, ratio, png)
    lines += [f"![mu(16) of each variant, and tube 16's force at 10 m/s]({png.name})", ""]
    out.write_text("\n".join(lines))
    print("wrote", out, png)


#: line style of each variant in the figure
STYLE = {"base": ("k", "-"), "guide_19.50mm": ("C0", "-"), "guide_19.10mm": ("C0", "--"),
         "small_strain": ("C1", "-"), "bulk_viscosity": ("C2", "-"),
         "point_masses": ("C3", ":"), "tube_impactor": ("C4", ":")}


def figure(workdir: Path, ratio: dict, png: Path) -> None:
    """(a) mu(16) at both velocities of each variant beside the text's; (b) tube 16's
    low-passed particle force at the highest velocity of each FE run."""
    from granular.fe_dynamics.ch4 import lowpass
    from granular.figures.plotting import plt
    from granular.measures.instrument import sensor_particle_force

    cfg = full_set()
    fc, probe = float(cfg["chain"]["lowpass"]), int(cfg["probe"])
    lo, hi = sorted(CHAIN)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10.0, 4.0), constrained_layout=True)
    for name, (color, ls) in STYLE.items():
        ys = [ratio.get((name, v), CHAIN[v].get(name, np.nan)) for v in (lo, hi)]
        if np.all(np.isnan(ys)):
            continue
        a.plot([lo, hi], ys, color=color, ls=ls, marker="o", label=name.replace("_", " "))
    text = text_mu16()
    a.plot(list(text), list(text.values()), "s", color="0.5", mfc="none",
           label="text (3D ABAQUS/Explicit)")
    a.set(xscale="log", xlabel="impact velocity (m/s)", ylabel="mu(16) = F_16 / F_1, "
          f"low-passed at {fc / 1e3:g} kHz", title="(a) mu(16) of each variant")
    a.legend(fontsize=7, loc="upper right")
    for name, (color, ls) in STYLE.items():
        f = workdir / f"v{hi:g}_{name}.npz"
        if not f.exists():
            continue
        with np.load(f) as z:
            t, cf = z["t"], z["contact_force"]
        pf = lowpass(t, sensor_particle_force(cf[:, :-1], cf[:, 1:]), fc)
        b.plot(t * 1e3, pf[:, probe - 1], color=color, ls=ls, label=name.replace("_", " "))
    b.set(xlabel="time (ms)", ylabel=f"tube {probe} particle force, low-passed (N)",
          title=f"(b) tube {probe} at {hi:g} m/s, FE runs")
    b.legend(fontsize=7, loc="upper left")
    fig.suptitle("20 Al 6061 tubes, R/t 20, PTFE sphere: plane-strain FE "
                 "(granular.fe_dynamics), one ingredient switched at a time; point "
                 "masses: the static calibration\nleft out: the third dimension (the "
                 "sphere's load spread over the tube's length); not run on 20 tubes: "
                 "bulk viscosity, the 19.10 mm guide", fontsize=8)
    fig.savefig(png, dpi=150)
    plt.close(fig)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--velocity", type=float, choices=sorted(CHAIN))
    ap.add_argument("--report", action="store_true")
    ap.add_argument("--workdir", type=Path, default=REPO / "results" / "switches_full")
    ap.add_argument("--out", type=Path,
                    default=REPO / "benchmarks" / "fe_dynamics_switches_full.md")
    args = ap.parse_args(argv)
    args.workdir.mkdir(parents=True, exist_ok=True)
    if args.report:
        report(args.workdir, args.out)
    elif args.velocity is None:
        ap.error("give --velocity or --report")
    else:
        run(args.velocity, args.workdir)


if __name__ == "__main__":
    main()
