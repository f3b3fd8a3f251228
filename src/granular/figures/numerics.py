"""Work-precision figures and tables of the numerics study (target ``numerics``).

* :func:`figure` - one scene: (a) largest relative error of the reported observables
  against CPU time for every method, the chapter's default marked; (b) the same error
  against the time step for the fixed-step methods, with their fitted orders.
* :func:`cheapest` - the cheapest method per accuracy target and scene, beside the best
  scipy method and the default.
* :func:`orders` - fitted orders of the fixed-step methods against theory.
* :func:`ratio_vs_n`, :func:`ratio_table` - the default's speed-up over scipy and LAMMPS
  at equal error against chain length.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.ticker as mticker
import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_label, plt, save, write_table

__all__ = ["figure", "cheapest", "orders", "cheapest_rows", "ratio_vs_n", "ratio_table",
           "LABELS", "TARGETS"]

#: accuracy targets of the table (relative error)
TARGETS = (1e-3, 1e-6, 1e-9)
LABELS = {"verlet": "velocity Verlet (order 2)", "yoshida4": "triple jump (order 4)",
          "DOP853": "scipy DOP853", "LSODA": "scipy LSODA", "Radau": "scipy Radau",
          "RK45": "scipy RK45", "BDF": "scipy BDF"}
STYLE = {"verlet": ("o", "-"), "yoshida4": ("s", "-"), "DOP853": ("^", "--"),
         "LSODA": ("v", "--"), "Radau": ("D", "--"), "RK45": ("<", "--"), "BDF": (">", "--")}
FIXED = ("verlet", "yoshida4")


def _methods(ds: xr.Dataset) -> list[str]:
    seen: list[str] = []
    for m in ds.method.values:
        if str(m) not in seen:
            seen.append(str(m))
    return seen


def _floor(ds: xr.Dataset) -> float:
    """Smallest error drawn: errors at the reference's own accuracy are shown there."""
    return max(float(ds.reference_check.max()), 1e-15)


def _status(ds: xr.Dataset) -> np.ndarray:
    """Status of each point (datasets before the budget have none: all run or failed)."""
    if "status" in ds.coords:
        return ds.status.values.astype(str)
    return np.where(np.isnan(ds.cpu_time.values), "failed", "run")


def _budget(ds: xr.Dataset) -> float:
    b = ds.attrs.get("budget", "none")
    return float(b) if not isinstance(b, str) else float("nan")


def _log_x_ticks(ax) -> None:
    """Labels on a log x axis without overlap: none on the minor ticks, and on a span
    of under two decades major ticks at 1 and 3 times the powers of ten."""
    lo, hi = ax.get_xlim()
    ax.xaxis.set_minor_formatter(mticker.NullFormatter())
    if lo > 0 and hi / lo < 100.0:
        ax.xaxis.set_major_locator(mticker.LogLocator(base=10.0, subs=(1.0, 3.0)))
        ax.xaxis.set_major_formatter(mticker.LogFormatterSciNotation(labelOnlyBase=False))


def figure(ds: xr.Dataset, stem: str | Path) -> list[Path]:
    """Work-precision figure of one scene (see the module docstring).

    Points ``solve_ivp`` could not finish are left out and counted in the legend;
    points beyond the scene's CPU budget for a scipy point are drawn as hollow
    markers on the budget's line at the top of panel (a) and counted in the legend.
    """
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 4.6))
    floor = _floor(ds)
    status = _status(ds)
    budget = _budget(ds)
    ylo = floor / 3.0
    yhi = max(1.0, float(np.nanmax(ds.max_error.values)) * 3.0) if np.any(
        np.isfinite(ds.max_error.values)) else 1.0
    n_over = 0  # hollow markers drawn so far (each method's below the previous one's)
    for m in _methods(ds):
        sel = ds.method.values == m
        err = np.maximum(ds.max_error.values[sel], floor)
        cpu = ds.cpu_time.values[sel]
        mk, ls = STYLE.get(m, ("x", ":"))
        order = np.argsort(cpu)
        lost = int(np.count_nonzero(status[sel] == "failed"))
        over = int(np.count_nonzero(status[sel] == "beyond budget"))
        notes = ([f"{lost} left out: solve_ivp failed"] if lost else []) + (
            [f"{over} not run: beyond the {budget:g} s budget"] if over else [])
        lab = LABELS.get(m, m) + (f" ({'; '.join(notes)})" if notes else "")
        (line,) = a.loglog(cpu[order], err[order], marker=mk, ls=ls, ms=4, label=lab)
        if over:
            # no error is known for them: hollow markers on the budget's line, near the
            # top of the panel, one per point, each below the one drawn before
            a.loglog(np.full(over, budget), yhi / 2.0 / 4.0 ** (n_over + np.arange(over)),
                     marker=mk, ls="none", ms=6, mfc="none", mec=line.get_color())
            n_over += over
        if m in FIXED:
            dt = ds.dt.values[sel]
            k = list(ds.fixed_method.values).index(m)
            p = float(ds.order.values[k])
            lab = f"{LABELS[m]}: fitted order {p:.2f}" if np.isfinite(p) else LABELS[m]
            o2 = np.argsort(dt)
            b.loglog(dt[o2], err[o2], marker=mk, ls=ls, ms=4, label=lab)
    if np.isfinite(budget) and np.any(status == "beyond budget"):
        a.axvline(budget, color="0.5", lw=0.8, ls=(0, (1, 2)),
                  label=f"CPU budget of a scipy point ({budget:g} s)")
    de = max(float(ds.default_max_error), floor)
    a.loglog([float(ds.default_cpu_time)], [de], marker="*", ms=14, ls="none", color="k",
             label=f"default (order {int(ds.attrs['default_order'])}, safety "
                   f"{ds.attrs['default_safety']:g}), timed as its curve")
    b.loglog([float(ds.default_dt)], [de], marker="*", ms=14, ls="none", color="k",
             label="default")
    for ax in (a, b):
        for t in TARGETS:
            ax.axhline(t, color="0.6", lw=0.6, ls=":")
        ax.axhline(floor, color="0.3", lw=0.6, ls="-.")
    # slopes 2 and 4 for the eye, each through its method's finest point, one decade
    for m, q, c in (("verlet", 2, "0.45"), ("yoshida4", 4, "0.7")):
        sel = ds.method.values == m
        if np.count_nonzero(sel) >= 2:
            dt = ds.dt.values[sel]
            err = np.maximum(ds.max_error.values[sel], floor)
            i = int(np.argmin(dt))
            x = np.array([dt[i], 10.0 * dt[i]])
            b.loglog(x, err[i] * (x / dt[i]) ** q, color=c, lw=0.8, ls=(0, (4, 2)),
                     label=f"slope {q}")
    a.set_xlabel("CPU time of the whole call (s)")
    a.set_ylabel("largest relative error of the observables")
    b.set_xlabel("time step dt (s)")
    b.set_ylabel("largest relative error of the observables")
    fig.suptitle(f"Work-precision, {ds.attrs['model']} (scene {ds.attrs['scene']})")
    a.set_title("error against CPU time")
    b.set_title("fixed-step methods: error against step")
    for ax in (a, b):
        ax.set_ylim(ylo, yhi)
        _log_x_ticks(ax)
    # legends below the panels: a work-precision cloud leaves no corner free
    a.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7)
    b.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=7)
    panel_label(a, "(a)")
    panel_label(b, "(b)")
    fig.tight_layout()
    return save(fig, stem)


def cheapest_rows(ds: xr.Dataset) -> list[dict]:
    """One row per accuracy target for one scene (see :func:`cheapest`)."""
    rows = []
    meth = ds.method.values.astype(str)
    err = ds.max_error.values
    cpu = ds.cpu_time.values
    scipy = np.array([m not in FIXED for m in meth])
    floor = float(ds.reference_check.max())
    # scipy points left unrun by the budget: "none reached it" would overstate
    unrun = ("none within the budget" if np.any(_status(ds) == "beyond budget")
             else "none reached it")
    for t in TARGETS:
        ok = err <= t
        row = {"scene": ds.attrs["scene"], "model": ds.attrs["model"], "target": t}
        if t < 10.0 * floor:
            # the reference itself is not 10x better than the target: no verdict
            row.update({"cheapest": f"not resolved (reference check {floor:.1e})",
                        "CPU (s)": np.nan, "error": np.nan, "best scipy": "",
                        "scipy CPU (s)": np.nan, "verlet CPU (s)": np.nan,
                        "yoshida4 CPU (s)": np.nan,
                        "speed-up of cheapest over best scipy": np.nan})
            rows.append(row)
            continue
        if np.any(ok):
            i = int(np.flatnonzero(ok)[np.argmin(cpu[ok])])
            row.update({"cheapest": f"{LABELS.get(meth[i], meth[i])}, "
                                    f"{'safety' if meth[i] in FIXED else 'rtol'} "
                                    f"{float(ds.setting.values[i]):g}",
                        "CPU (s)": float(cpu[i]), "error": float(err[i])})
        else:
            row.update({"cheapest": "none reached it", "CPU (s)": np.nan, "error": np.nan})
        oks = ok & scipy
        if np.any(oks):
            j = int(np.flatnonzero(oks)[np.argmin(cpu[oks])])
            row.update({"best scipy": f"{meth[j]}, rtol {float(ds.setting.values[j]):g}",
                        "scipy CPU (s)": float(cpu[j])})
        else:
            row.update({"best scipy": unrun, "scipy CPU (s)": np.nan})
        for m in FIXED:
            okm = ok & (meth == m)
            row[f"{m} CPU (s)"] = float(np.min(cpu[okm])) if np.any(okm) else np.nan
        row["speed-up of cheapest over best scipy"] = row["scipy CPU (s)"] / row["CPU (s)"]
        rows.append(row)
    return rows




def cheapest(*args) -> pd.DataFrame:
    """Table: cheapest method per accuracy target and scene; then the default of each
    scene against 1e-6. Arguments: the scene datasets, then the output stem."""
    *datasets, stem = args
    rows = []
    for ds in datasets:
        rows += cheapest_rows(ds)
        d = float(ds.default_max_error)
        v = ds.max_error.values[ds.method.values == "verlet"]
        c = ds.cpu_time.values[ds.method.values == "verlet"]
        rows.append({"scene": ds.attrs["scene"], "model": ds.attrs["model"],
                     "target": 1e-6,
                     "cheapest": f"DEFAULT: order {int(ds.attrs['default_order'])}, safety "
                                 f"{ds.attrs['default_safety']:g}"
                                 + (" (meets 1e-6)" if d <= 1e-6 else " (MISSES 1e-6)"),
                     "CPU (s)": float(ds.default_cpu_time), "error": d,
                     "best scipy": "", "scipy CPU (s)": np.nan,
                     "verlet CPU (s)": float(np.min(c[v <= 1e-6])) if np.any(v <= 1e-6)
                     else np.nan, "yoshida4 CPU (s)": np.nan,
                     "speed-up of cheapest over best scipy": np.nan})
    df = pd.DataFrame(rows)
    by = {(r["scene"], r["target"]): r for r in rows if not str(r["cheapest"]).startswith(
        "DEFAULT")}
    df["default speed-up over best scipy"] = [
        by[(r["scene"], 1e-6)]["scipy CPU (s)"] / r["CPU (s)"]
        if str(r["cheapest"]).startswith("DEFAULT") else np.nan for r in rows]
    note = ("Error: the largest relative error over the scene's observables (peak contact "
            "forces, arrival times = times of the force maxima, wave speed, transmission) "
            "against DOP853 at rtol 1e-13 (a batch: each member on its own; checked "
            "against rtol 1e-12; scenes with "
            "state-carrying links, the kirigami cells, against velocity Verlet at the "
            "smaller step its dataset names, 32 times below the default: scipy cannot "
            "integrate them). "
            "CPU: process time "
            "of the whole call (time-step choice and checks included; scipy: solve_ivp with "
            "event location), best of up to 3 calls where a call takes less than 0.1 s "
            "(the dataset's cpu_time says its own), on this machine; the cheapest "
            "point of the sweep that meets the target; points solve_ivp itself could not "
            "finish are left out (named in the dataset's failed_points), and so are scipy "
            "points beyond the scene's CPU budget for one point (not run where the "
            "method's previous, looser point predicts it, else stopped at it; named in "
            "budget_points): 'none within the budget' says that only those could have "
            "reached the target. DEFAULT rows: the chapter's production settings, checked "
            "as the chapters run them, on the same path as the Verlet sweep (its point at "
            "the default's setting where the sweep has it).")
    return write_table(df, stem, note, floatfmt=".3g")


def orders(*args) -> pd.DataFrame:
    """Table: fitted order of each fixed-step method per scene against theory."""
    *datasets, stem = args
    rows = []
    for ds in datasets:
        for k, m in enumerate(ds.fixed_method.values):
            rows.append({"scene": ds.attrs["scene"], "model": ds.attrs["model"],
                         "method": LABELS[str(m)],
                         "theory order": int(ds.theory_order.values[k]),
                         "fitted order": float(ds.order.values[k]),
                         "points in fit": int(ds.order_points.values[k])})
    note = ("Fitted order: least-squares slope of log(largest relative error) against "
            "log(dt) over the sweep points with error between 100 times the reference's "
            "check and 1e-2. Hertz and Palmgren contacts are C1 only where they open and "
            "close (the force's second derivative is unbounded at touch), which limits "
            "the fourth-order composition; plastic hinges switch inside a step, which "
            "limits Verlet on the kirigami chain (it runs no order-4 method: the negative "
            "substep would run the plastic flow backwards); see docs/numerics.md, "
            "section The work-precision study.")
    return write_table(pd.DataFrame(rows), stem, note, floatfmt=".3g")


def ratio_vs_n(ds: xr.Dataset, stem: str | Path) -> list[Path]:
    """The default's speed-up at equal error against chain length (dataset of
    :func:`granular.studies.numerics.ratio_vs_n`): (a) CPU time of the default, of the
    best scipy point at most the default's error and of LAMMPS at the default's step,
    against N; (b) their ratios to the default, with issue 12's 100x."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 4.2))
    n = ds["count"].values.astype(float)
    d = ds.default_cpu_time.values
    a.loglog(n, d, marker="*", ms=10, color="k",
             label=f"default (Verlet, safety {ds.attrs['default_safety']:g}, checked)")
    a.loglog(n, ds.best_scipy_cpu_time.values, marker="v", ls="--", color="C1",
             label="best scipy at the default's error")
    b.semilogx(n, ds.speedup_over_scipy.values, marker="v", ls="--", color="C1",
               label="best scipy / default")
    ran = str(ds.attrs.get("lammps", "")) == "ran"
    if ran:
        a.loglog(n, ds.lammps_cpu_time.values, marker="o", ls="-.", color="C2",
                 label="LAMMPS at the default's step (run command)")
        b.semilogx(n, ds.speedup_over_lammps.values, marker="o", ls="-.", color="C2",
                   label="LAMMPS / default")
    else:
        b.text(0.5, 0.5, f"LAMMPS {ds.attrs.get('lammps', 'not run')}", ha="center",
               va="center", transform=b.transAxes, fontsize=8, color="0.3", wrap=True)
    b.axhline(100.0, color="0.5", lw=0.8, ls=":", label="issue 12's target (100x)")
    b.set_yscale("log")
    a.set_xlabel("particles N")
    a.set_ylabel("CPU time of the whole call (s)")
    b.set_xlabel("particles N")
    b.set_ylabel("CPU time over the default's (1)")
    a.set_title("CPU time at equal error")
    b.set_title("speed-up of the default")
    fig.suptitle(f"Speed-up against chain length, {ds.attrs['model'].split(',')[0]} "
                 f"(the work-precision study's Hertz scene scaled to N)")
    # the best scipy point of each N, under panel (b)'s legend (as text beside the
    # points it would cross the curves)
    best = "\n".join(f"N = {int(nn)}: {bs}" for nn, bs in
                      zip(n, ds.best_scipy.values.astype(str), strict=True))
    for ax, title in ((a, None), (b, f"best scipy point:\n{best}")):
        ax.set_xlim(n.min() / 1.5, n.max() * 1.5)
        ax.set_xticks(n)
        ax.set_xticklabels([str(int(v)) for v in n])
        ax.xaxis.set_minor_formatter(mticker.NullFormatter())
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1, fontsize=7,
                  title=title, title_fontsize=7)
    panel_label(a, "(a)")
    panel_label(b, "(b)")
    fig.tight_layout()
    return save(fig, stem)


def ratio_table(ds: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Table of :func:`ratio_vs_n`: one row per chain length."""
    rows = []
    for i, n in enumerate(ds["count"].values):
        rows.append({
            "N": int(n), "bodies": int(ds.n_bodies.values[i]),
            "default steps": int(ds.default_steps.values[i]),
            "default error": float(ds.default_error.values[i]),
            "default CPU (s)": float(ds.default_cpu_time.values[i]),
            "best scipy": str(ds.best_scipy.values[i]),
            "its error": float(ds.best_scipy_error.values[i]),
            "scipy CPU (s)": float(ds.best_scipy_cpu_time.values[i]),
            "speed-up over scipy": float(ds.speedup_over_scipy.values[i]),
            "LAMMPS CPU (s)": float(ds.lammps_cpu_time.values[i]),
            "speed-up over LAMMPS": float(ds.speedup_over_lammps.values[i]),
            "LAMMPS error": float(ds.lammps_error.values[i]),
            "LAMMPS against this solver": float(ds.lammps_difference.values[i]),
        })
    note = (f"The work-precision study's Hertz scene scaled to N particles (duration and "
            "observed contacts scaled with N). Error: the largest relative error over the "
            f"observables against {ds.attrs['reference_method']}. Default: the chapters' "
            "Verlet at its safety, checked, CPU of the whole call; best scipy: the "
            "cheapest point of the tolerance sweeps whose error is at most the "
            "default's (points beyond the CPU budget not run: "
            f"{ds.attrs.get('budget_points', 'none')}). LAMMPS: "
            f"{ds.attrs.get('lammps', '')}; velocity Verlet at the default's step and "
            "step count, so its error is the default's up to its round-off (it integrates "
            "absolute positions): LAMMPS error is measured from its trajectory read every "
            "10 steps (peaks by cubic Hermite interpolation between the samples), the last "
            "column is its difference from this solver's observables; CPU "
            "of its run command alone, set-up excluded. Timings: this machine, best of "
            "the study's repeats.")
    return write_table(pd.DataFrame(rows), stem, note, floatfmt=".3g")
