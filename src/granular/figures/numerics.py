"""Work-precision figures and tables of the numerics study (target ``numerics``).

* :func:`figure` - one scene: (a) largest relative error of the reported observables
  against CPU time for every method, the chapter's default marked; (b) the same error
  against the time step for the fixed-step methods, with their fitted orders.
* :func:`cheapest` - the cheapest method per accuracy target and scene, beside the best
  scipy method and the default.
* :func:`orders` - fitted orders of the fixed-step methods against theory.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_label, plt, save, write_table

__all__ = ["figure", "cheapest", "orders", "cheapest_rows", "LABELS", "TARGETS"]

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


def figure(ds: xr.Dataset, stem: str | Path) -> list[Path]:
    """Work-precision figure of one scene (see the module docstring)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 4.6))
    floor = _floor(ds)
    for m in _methods(ds):
        sel = ds.method.values == m
        err = np.maximum(ds.max_error.values[sel], floor)
        cpu = ds.cpu_time.values[sel]
        mk, ls = STYLE.get(m, ("x", ":"))
        order = np.argsort(cpu)
        lost = int(np.count_nonzero(np.isnan(cpu)))  # points solve_ivp could not finish
        lab = LABELS.get(m, m) + (f" ({lost} left out: solve_ivp failed)" if lost else "")
        a.loglog(cpu[order], err[order], marker=mk, ls=ls, ms=4, label=lab)
        if m in FIXED:
            dt = ds.dt.values[sel]
            k = list(ds.fixed_method.values).index(m)
            p = float(ds.order.values[k])
            lab = f"{LABELS[m]}: fitted order {p:.2f}" if np.isfinite(p) else LABELS[m]
            o2 = np.argsort(dt)
            b.loglog(dt[o2], err[o2], marker=mk, ls=ls, ms=4, label=lab)
    de = max(float(ds.default_max_error), floor)
    a.loglog([float(ds.default_cpu_time)], [de], marker="*", ms=14, ls="none", color="k",
             label=f"default (order {int(ds.attrs['default_order'])}, safety "
                   f"{ds.attrs['default_safety']:g})")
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
    ylo = floor / 3.0
    yhi = max(1.0, float(np.nanmax(ds.max_error.values)) * 3.0) if ds.point.size else 1.0
    for ax in (a, b):
        ax.set_ylim(ylo, yhi)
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
            row.update({"best scipy": "none reached it", "scipy CPU (s)": np.nan})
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
            "event location), best of the study's repeats, on this machine; the cheapest "
            "point of the sweep that meets the target; points solve_ivp itself could not "
            "finish are left out (named in the dataset's failed_points). DEFAULT rows: the "
            "chapter's production settings, checked as the chapters run them.")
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
