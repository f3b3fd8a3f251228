"""Chapter 2 figures, tables and values (Zhang Figs. 6-13, 53, 54, Table 1).

Figures only read datasets written by :mod:`granular.studies.ch2`; they never simulate.
:func:`statements` and :func:`trends` are the code checks of the text's statements,
shared by the values file and the tests.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_label, plt, save, write_table

__all__ = ["fig6", "fig7", "fig8", "fig8m", "fig_layers", "fig9", "fig10", "fig11", "fig12",
           "fig13", "fig53", "fig54", "table1", "table_speed_definitions", "trends",
           "statements", "values", "mechanics_values"]

COLORS = {"S-W": "C0", "W-S": "C2", "S-W-S": "C0", "W-S-W": "C2"}




# ----------------------------------------------------------------------------- Fig. 6, 53
def fig6(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 6 (b, c) simulation half: contact forces at the two sensors of each chain."""
    fig, axs = plt.subplots(1, 2, figsize=(8.4, 3.0), constrained_layout=True)
    for ax, conf, lab in zip(axs, ["S-W", "W-S"], "bc", strict=True):
        sel = ds.sel(configuration=conf)
        for s in ds.sensor.values[:2]:
            ax.plot(ds.time * 1e3, sel.contact_force.sel(sensor=s),
                    label=f"particles {s}-{s + 1}")
        ax.set(xlabel="time (ms)", ylabel="contact force (N)",
               xlim=(0, float(ds.time.max()) * 1e3 * 0.6))
        ax.set_title(rf"{conf}, $\zeta$ = {float(sel.zeta):g}: V = {float(sel.V):.0f} m/s")
        ax.legend(loc="upper right")
        panel_label(ax, f"({lab})")
    fig.suptitle(f"DEM, E_e model: V(W-S)/V(S-W) = {ds.attrs['V_ratio_ws_over_sw']:.2f} "
                 f"(experiment {ds.attrs['experiment_ratio']:g})")
    save(fig, stem)


def fig53(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 53 analogue: S-W waveforms at three sensor positions, shifted to their peaks."""
    sel = ds.sel(configuration="S-W")
    fig, ax = plt.subplots(figsize=(5.0, 3.2), constrained_layout=True)
    t = ds.time.values
    for k, s in enumerate(ds.sensor.values):
        F = sel.contact_force.sel(sensor=s).values
        ok = np.isfinite(F)
        tp = t[ok][np.argmax(F[ok])]
        ax.plot((t[ok] - tp) * 1e6, F[ok], label=f"position {k + 1}: particles {s}-{s + 1}")
    ax.set(xlabel=r"time from the peak ($\mu$s)", ylabel="contact force (N)", xlim=(-60, 60))
    ax.legend(loc="upper right")
    save(fig, stem)


# ----------------------------------------------------------------------------- Fig. 7
def fig7(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 7 (a, b, d, e): force maps and F_m, L_s along the chain, zeta = 0.1."""
    fig, axs = plt.subplots(2, 2, figsize=(8.4, 5.6), constrained_layout=True)
    lo, hi = (int(x) for x in ds.attrs["region"])
    for row, conf, labs in zip(axs, ["S-W", "W-S"], [("a", "b"), ("d", "e")], strict=True):
        sel = ds.sel(configuration=conf)
        # rasterized: a vector mesh of every contact at every sample is ~10 MB of PDF
        im = row[0].pcolormesh(ds.contact, ds.time * 1e3, sel.contact_force, shading="auto",
                               cmap="viridis", rasterized=True)
        fig.colorbar(im, ax=row[0], label="contact force (N)")
        row[0].axvline(lo, color="w", ls=":")
        row[0].axvline(hi, color="w", ls=":")
        row[0].set(xlabel="contact k (particles k, k+1)", ylabel="time (ms)",
                   title=rf"{conf}, $\zeta$ = {ds.attrs['zeta']:g}")
        row[1].plot(ds.contact, sel.F_m, "o-", ms=3, color="C3", label=r"$F_m$")
        row[1].set(xlabel="contact k", ylabel=r"$F_m$ (N)")
        ax2 = row[1].twinx()
        ax2.plot(ds.contact, sel.L5, "s", ms=3, color="C0", label=r"$L_s$ (5 %)")
        ax2.plot(ds.contact, sel.L50, "^", ms=3, color="C1", label=r"$L_s$ (FWHM)")
        ax2.set(ylabel=r"$L_s$ (diameters)", ylim=(0, 30))
        row[1].axvspan(lo, hi, color="0.92")
        h1, l1 = row[1].get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        row[1].legend(h1 + h2, l1 + l2, loc="lower right")
        panel_label(row[0], f"({labs[0]})")
        panel_label(row[1], f"({labs[1]})")
    save(fig, stem)


# ----------------------------------------------------------------------------- Figs. 8, 11
def _speed(ds: xr.Dataset, key: str, configs: list[str], axs, xlabel: str) -> None:
    for ax, conf in zip(axs, configs, strict=True):
        sel = ds.sel(configuration=conf)
        col = COLORS[conf]
        ax.semilogx(ds[key], sel.V_dem, "o", color=col, label=f"{conf} DEM")
        ax.semilogx(ds[key], sel.V_theory, "x", color="k", ms=6, label="theory (Eq. 24)")
        ax.axhline(ds.attrs["V_S_dem"], color="C0", ls="--", lw=0.8, label="S (solid steel)")
        ax.axhline(ds.attrs["V_W_dem"], color="C2", ls="--", lw=0.8, label="W (solid nylon)")
        ax.set(xlabel=xlabel, ylabel="wave speed (m/s)")
        ax.legend(loc="best")


def fig8(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 8(a): speed against zeta, S-W and W-S, DEM and theory, S and W lines."""
    fig, axs = plt.subplots(1, 2, figsize=(8.4, 3.2), constrained_layout=True)
    _speed(ds, "zeta", ["S-W"], [axs[0]], r"$\zeta = t/R$")
    sel = ds.sel(configuration="W-S")
    axs[0].semilogx(ds.zeta, sel.V_dem, "s", color=COLORS["W-S"], label="W-S DEM")
    axs[0].semilogx(ds.zeta, sel.V_theory, "x", color="k", ms=6)
    axs[0].legend(loc="best")
    for conf in ("S-W", "W-S"):
        axs[1].semilogx(ds.zeta, 100 * ds.theory_error.sel(configuration=conf), "o-",
                        color=COLORS[conf], label=conf)
    axs[1].axhspan(-3, 3, color="0.92")
    axs[1].set(xlabel=r"$\zeta$", ylabel="DEM / theory - 1 (%)", ylim=(-4, 4))
    axs[1].legend()
    panel_label(axs[0], "(a)")
    panel_label(axs[1], "(a')")
    save(fig, stem)


def fig8m(mech: xr.Dataset, cs: xr.Dataset, stem: str | Path) -> None:
    """Fig. 8(a) with contact laws from mechanics beside the Eq. 26/27 one: speed
    against zeta for S-W and W-S, with the S and W lines of each model."""
    fig, ax = plt.subplots(figsize=(5.6, 3.6), constrained_layout=True)
    for conf in ("S-W", "W-S"):
        c = COLORS[conf]
        ax.semilogx(mech.zeta, mech.V_dem.sel(configuration=conf), "o-", color=c,
                    label=f"{conf}, FE contact laws")
        ax.semilogx(cs.zeta, cs.V_dem.sel(configuration=conf), "s--", color=c,
                    mfc="none", label=f"{conf}, Palmgren with Eq. 26/27 E_e")
    for key, name, ls in (("V_S_dem", "S", "-"), ("V_W_dem", "W", ":")):
        ax.axhline(mech.attrs[key], color="k", ls=ls, lw=1,
                   label=f"{name} line, FE law ({mech.attrs[key]:.0f} m/s)")
        ax.axhline(cs.attrs[key], color="0.6", ls=ls, lw=1,
                   label=f"{name} line, Palmgren ({cs.attrs[key]:.0f} m/s)")
    ax.set(xlabel=r"$\zeta = t/R$", ylabel="wave speed (m/s)", yscale="log")
    ax.legend(fontsize=6.5, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    ax.set_title("DEM, 0.1 m/s steel sphere, rigid wall; links from plane-strain FE",
                 fontsize=8)
    save(fig, stem)


def fig11(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 11(a, b): sandwich speed against zeta*, DEM and theory, S and W lines."""
    fig, axs = plt.subplots(1, 2, figsize=(8.4, 3.2), constrained_layout=True)
    _speed(ds, "zeta_star", ["S-W-S", "W-S-W"], axs, r"$\zeta^* = t_2/R$")
    for ax, lab in zip(axs, "ab", strict=True):
        panel_label(ax, f"({lab})")
    save(fig, stem)


# ----------------------------------------------------------------------------- Figs. 9-13
def fig_layers(ds: xr.Dataset, conf: str, key: str, stem: str | Path) -> None:
    """Deformation of particle 1's layer boundaries against time, one panel per zeta."""
    xs = ds[key].values
    fig, axs = plt.subplots(1, len(xs), figsize=(2.4 * len(xs), 2.8), constrained_layout=True,
                            sharey=False)
    sym = r"\zeta^*" if key == "zeta_star" else r"\zeta"
    colors = {"shell": "C0" if conf.startswith("S") else "0.5",
              "core": "0.5" if conf.startswith("S") else "C0",
              "interlayer": "0.5" if conf.startswith("W") else "C0"}
    if len(conf.split("-")) == 3:
        colors["core"] = colors["shell"]
    for ax, x, lab in zip(axs, xs, "abcd", strict=False):
        sel = ds.sel(configuration=conf).sel({key: x})
        for b in ds.boundary.values[::-1]:
            ax.plot(sel.time * 1e6, sel.deformation.sel(boundary=b) * 1e6,
                    color=colors[b], ls="-" if b == "shell" else ("--" if b == "core" else ":"),
                    label=b)
        ax.set(xlabel=r"time ($\mu$s)", title=rf"${sym}$ = {x:g}")
        panel_label(ax, f"({lab})")
    axs[0].set_ylabel(r"deformation of particle 1 ($\mu$m)")
    axs[0].legend(loc="upper right")
    fig.suptitle(f"{conf}: reduced layer model (R*), not the FE")
    save(fig, stem)


def fig9(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 9: S-W core and shell deformation, zeta = 5, 1, 0.1, 0.02."""
    fig_layers(ds, "S-W", "zeta", stem)


def fig10(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 10: W-S core and shell deformation."""
    fig_layers(ds, "W-S", "zeta", stem)


def fig12(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 12: S-W-S layer deformations, zeta* = 5, 0.5, 0.1, 0.05."""
    fig_layers(ds, "S-W-S", "zeta_star", stem)


def fig13(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 13: W-S-W layer deformations."""
    fig_layers(ds, "W-S-W", "zeta_star", stem)


# ----------------------------------------------------------------------------- Fig. 54
def fig54(ds: xr.Dataset, stem: str | Path) -> None:
    """Fig. 54 analogue: quasi-static force-displacement of two W-S particles, power fit."""
    fig, ax = plt.subplots(figsize=(4.8, 3.4), constrained_layout=True)
    x = ds.displacement.values
    F = ds.force.values
    ax.plot(x * 1e6, F, "-", label="DEM (E_e model)")
    xf = np.linspace(x[F > 0].min(), x.max(), 200)
    ax.plot(xf * 1e6, ds.attrs["k_fit"] * xf ** ds.attrs["n_fit"], ":", color="k",
            label=rf"fit $F = k x^n$, n = {ds.attrs['n_fit']:.3f}")
    ax.set(xlabel=r"piston displacement ($\mu$m)", ylabel="force (N)",
           title=rf"two {ds.attrs['configuration']} particles, $\zeta$ = {ds.attrs['zeta']:g}")
    ax.legend(loc="upper left")
    save(fig, stem)


# ----------------------------------------------------------------------------- tables
def table1(rows: list[dict], stem: str | Path) -> pd.DataFrame:
    """Table 1 rendered from the config (``ch2.validation.table1``)."""
    out = []
    for r in rows:
        out.append({"configuration": r["configuration"], "shell": r["shell"],
                    "core": r["core"], "a = l (mm)": 1e3 * float(r["a"]),
                    "zeta": float(r["zeta"]), "total number": int(r["count"])})
    return write_table(pd.DataFrame(out), stem)


def table_speed_definitions(ds: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """The S/W speed investigation: speeds by definition beside Eq. 24 and the text."""
    rows = []
    for var in ds.variant.values:
        s = ds.sel(variant=var)
        row = {"chain": str(var), "F_m probes (N)": float(s.F_m)}
        for p in ds.pair.values:
            row[f"V force peaks {p} (m/s)"] = float(s.V_force.sel(pair=p))
        row["V velocity peaks (m/s)"] = float(s.V_velocity)
        row["V Eq. 24 (m/s)"] = float(s.V_theory)
        rows.append(row)
    return write_table(pd.DataFrame(rows), stem)


# ----------------------------------------------------------------------------- checks
def trends(cs: xr.Dataset, sw: xr.Dataset) -> dict[str, tuple[bool, str]]:
    """The four Fig. 8/11 trend statements, checked on the DEM speeds.

    Returns
    -------
    dict
        id -> (holds, explanation).
    """
    out = {}
    vS, vW = cs.attrs["V_S_dem"], cs.attrs["V_W_dem"]
    v = cs.V_dem.sel(configuration="S-W").values
    rise = bool(np.all(np.diff(v) > 0))
    between = bool(np.all((v > vW) & (v < vS)))
    out["ch2.trend_sw"] = (rise and between,
                           f"S-W DEM {v[0]:.0f} -> {v[-1]:.0f} m/s, monotonic rise: {rise}, "
                           f"between W {vW:.0f} and S {vS:.0f}: {between}")
    z = cs.zeta.values
    v = cs.V_dem.sel(configuration="W-S").values
    kmin = int(np.argmin(v))
    below = bool(np.all(v < vW))
    near = 0.05 <= z[kmin] <= 0.2
    fall_rise = 0 < kmin < v.size - 1 and bool(np.all(np.diff(v[: kmin + 1]) < 0)) and bool(
        np.all(np.diff(v[kmin:]) > 0))
    out["ch2.trend_ws"] = (fall_rise and near and below,
                           f"W-S DEM {v[0]:.0f} -> {v[-1]:.0f} m/s, minimum at zeta = "
                           f"{z[kmin]:g}, fall then rise: {fall_rise}, below W: {below} "
                           f"(max {v.max():.0f} m/s vs W {vW:.0f})")
    for conf, tid in (("S-W-S", "ch2.trend_sws"), ("W-S-W", "ch2.trend_wsw")):
        v = sw.V_dem.sel(configuration=conf).values
        fall = bool(np.all(np.diff(v) < 0))
        out[tid] = (fall, f"{conf} DEM {v[0]:.0f} -> {v[-1]:.0f} m/s over zeta* "
                          f"{float(sw.zeta_star[0]):g}..{float(sw.zeta_star[-1]):g}, "
                          f"monotonic fall: {fall}")
    return out


def statements(cl: xr.Dataset, sl: xr.Dataset, thr: dict) -> dict[str, tuple[bool, str]]:
    """The four reduced-model statements of sec. 2.3 (Figs. 9, 10, 12, 13).

    Ratios of the largest deformation of each boundary of particle 1 to the shell's
    (outer surface). Thresholds from config ``ch2.statements``.
    """
    r = cl.max_deformation / cl.max_deformation.sel(boundary="shell")
    sw = r.sel(configuration="S-W", boundary="core")
    ws = r.sel(configuration="W-S", boundary="core")
    zs = cl.zeta.values
    out = {}
    z_hi, z_lo = zs.max(), zs.min()
    ok = (float(sw.sel(zeta=z_hi)) < thr["near_zero"]
          and float(sw.sel(zeta=z_lo)) > thr["overlaps"]
          and bool(np.all(np.diff(sw.sortby("zeta").values) < 0)))
    out["S-W core"] = (ok, "core/shell " + ", ".join(
        f"{z:g}: {float(sw.sel(zeta=z)):.3f}" for z in zs))
    big = [z for z in zs if z >= 0.1]
    ok = all(float(ws.sel(zeta=z)) < thr["near_zero"] for z in big) and float(
        ws.sel(zeta=z_lo)) > thr["nonzero"]
    out["W-S core"] = (ok, "core/shell " + ", ".join(
        f"{z:g}: {float(ws.sel(zeta=z)):.3f}" for z in zs))
    m = sl.max_deformation
    s = m.sel(configuration="S-W-S")
    ok = bool(np.all((s.sel(boundary="shell") > s.sel(boundary="interlayer"))
                     & (s.sel(boundary="interlayer") > s.sel(boundary="core"))))
    out["S-W-S order"] = (ok, "shell > interlayer > core at every zeta*: " + str(ok))
    w = m.sel(configuration="W-S-W")
    rel = abs(w.sel(boundary="interlayer") / w.sel(boundary="core") - 1.0)
    small = w.sel(boundary="interlayer") / w.sel(boundary="shell")
    ok = bool(np.all(rel < thr["about_equal"]) and np.all(small < thr["much_smaller"]))
    out["W-S-W interlayer ~ core << shell"] = (ok, ", ".join(
        f"{x:g}: inter/core-1 = {float(rel.sel(zeta_star=x)):.2f}, inter/shell = "
        f"{float(small.sel(zeta_star=x)):.2f}" for x in sl.zeta_star.values))
    return out


def values(refs: xr.Dataset, val: xr.Dataset, mp: xr.Dataset, cs: xr.Dataset,
           sw: xr.Dataset, cl: xr.Dataset, st: xr.Dataset, mech: xr.Dataset | None = None
           ) -> dict:
    """Pipeline values for every ch2 id of config/paper_values.yaml; with ``mech`` (the
    mechanics study) also the ``<id>@mechanics`` rows of the mechanics route."""
    lo, hi = (int(x) for x in mp.attrs["region"])
    reg = mp.sel(contact=slice(lo, hi))
    S = refs.sel(variant="S")
    out = {
        "ch2.vws_over_vsw_validation": {
            "value": float(val.attrs["V_ratio_ws_over_sw"]),
            "note": "DEM (E_e model, PVC cover, f = 0.02, 0.63 m/s): speed between the "
                    "sensors at particles 1-2 and 4-5 "
                    f"(S-W {float(val.V.sel(configuration='S-W')):.0f} m/s, W-S "
                    f"{float(val.V.sel(configuration='W-S')):.0f} m/s); Eq. 27 makes W-S "
                    "particles stiff and light, so W-S is faster, not slower"},
    }
    for conf, tag in (("S-W", "sw"), ("W-S", "ws")):
        r = reg.sel(configuration=conf)
        out[f"ch2.fm_{tag}_zeta0.1"] = {
            "value": float(r.F_m.mean()),
            "note": f"DEM (E_e model), mean first-hump peak force over contacts {lo}-{hi}"}
        out[f"ch2.ls_{tag}_zeta0.1"] = {
            "value": float(r.L5.mean()),
            "note": f"DEM, 5 % width (leading half, doubled) x local speed, contacts "
                    f"{lo}-{hi} "
                    f"(FWHM: {float(r.L50.mean()):.2f} diameters)"}
    out["ch2.v_sw_zeta5"] = {
        "value": float(cs.V_dem.sel(configuration="S-W", zeta=5.0)),
        "note": "DEM (E_e model) speed between contacts "
                f"{cs.attrs['probes'][0]} and {cs.attrs['probes'][1]}"}
    out["ch2.v_ref_steel"] = {
        "value": float(S.V_force.sel(pair=f"{cs.attrs['probes'][0]}-{cs.attrs['probes'][1]}")),
        "note": "DEM solid steel chain, Palmgren with textbook constants, speed far from "
                f"the impact; over contacts 1-5 (pulse still forming) "
                f"{float(S.V_force.sel(pair='1-5')):.0f} m/s; Eq. 24 would need F_m = "
                f"{refs.attrs['F_needed_for_text_speed']:.0f} N (DEM {float(S.F_m):.0f} N) "
                "for 2381 m/s"}
    own = float(cl.max_deformation.sel(configuration="S-W", zeta=5.0, boundary="shell"))
    out["ch2.shell_def_sw_zeta5"] = {
        "value": float(cl.max_outer_with_striker.sel(configuration="S-W", zeta=5.0)),
        "note": "reduced layer model (R*), particle 1 outer compression with its share of "
                "the striker indentation; layers and particle contact only: "
                f"{own:.3g} m"}
    for tid, (ok, why) in trends(cs, sw).items():
        out[tid] = {"value": "holds" if ok else "does not hold",
                    "note": f"checked on the DEM (E_e model): {why}"}
    out["ch2.exponent_ws_static"] = {
        "value": float(st.attrs["n_fit"]),
        "note": "quasi-static DEM of two W-S particles (E_e model), log-log fit over "
                f"{st.attrs['fit_range'][0]:g}-{st.attrs['fit_range'][1]:g} N; "
                "the law's own exponent is 10/9 = 1.111"}
    if mech is not None:
        out.update(mechanics_values(mech, sw))
    out.update(first_max_values(val, mp, cs, refs))
    return out


def mechanics_values(mech: xr.Dataset, sw: xr.Dataset) -> dict:
    """The ``<id>@mechanics`` rows: every Chapter 2 number with contact laws from the
    plane-strain FE (granular.studies.ch2.mechanics) where the study holds it."""
    fe = "DEM with FE contact laws"
    out = {"ch2.vws_over_vsw_validation@mechanics": {
        "value": float(mech.attrs["V_ratio_ws_over_sw"]),
        "note": f"{fe} (no PVC cover), f = 0.02, 0.63 m/s, sensors "
                f"1-2 to 4-5 (S-W {mech.attrs['V_validation_sw']:.0f} m/s, W-S "
                f"{mech.attrs['V_validation_ws']:.0f} m/s)"}}
    if "map_zeta" in mech.attrs:
        lo, hi = (int(x) for x in mech.attrs["map_region"])
        for tag in ("sw", "ws"):
            out[f"ch2.fm_{tag}_zeta0.1@mechanics"] = {
                "value": float(mech.attrs[f"map_F_m_{tag}"]),
                "note": f"{fe}, mean first-hump peak force over contacts {lo}-{hi}"}
            out[f"ch2.ls_{tag}_zeta0.1@mechanics"] = {
                "value": float(mech.attrs[f"map_L5_{tag}"]),
                "note": f"{fe}, 5 % width (leading half, doubled) x local speed, contacts "
                        f"{lo}-{hi}"}
    if 5.0 in mech.zeta.values:
        out["ch2.v_sw_zeta5@mechanics"] = {
            "value": float(mech.V_dem.sel(configuration="S-W", zeta=5.0)),
            "note": f"{fe}, speed between contacts {mech.attrs['probes'][0]} and "
                    f"{mech.attrs['probes'][1]}"}
    if np.isfinite(mech.attrs.get("V_S_dem", np.nan)):
        out["ch2.v_ref_steel@mechanics"] = {
            "value": float(mech.attrs["V_S_dem"]),
            "note": f"{fe}: the solid steel cylinder's FE law, speed between contacts "
                    f"{mech.attrs['probes'][0]} and {mech.attrs['probes'][1]}"}
    if "shell_compression_particle1" in mech.attrs:
        out["ch2.shell_def_sw_zeta5@mechanics"] = {
            "value": float(mech.attrs["shell_compression_particle1"]),
            "note": f"{fe}: particle 1 of the S-W chain at zeta = "
                    f"{mech.attrs['shell_zeta']:g}, max over time of the FE curve's half "
                    "compression at the first link's force plus the particle's share "
                    f"({mech.attrs['shell_striker_share']:.2f}) of the striker's Hertz "
                    "approach, as the reduced model reads it"
                    + ("; forces beyond the calibration" if int(mech.attrs.get(
                        "shell_beyond_calibration", 0)) else "")}
    sand = sw
    if "V_dem_sandwich" in mech:
        sand = xr.Dataset({"V_dem": (("configuration", "zeta_star"),
                                     mech.V_dem_sandwich.values)},
                          coords={"configuration": list(mech.sandwich.values),
                                  "zeta_star": mech.zeta_star.values})
    t = trends(mech, sand)
    for tid in ("ch2.trend_sw", "ch2.trend_ws") + (
            ("ch2.trend_sws", "ch2.trend_wsw") if "V_dem_sandwich" in mech else ()):
        ok, why = t[tid]
        out[f"{tid}@mechanics"] = {"value": "holds" if ok else "does not hold",
                                   "note": f"checked on the {fe}: {why}"}
    return out


def first_max_values(val: xr.Dataset, mp: xr.Dataset, cs: xr.Dataset, refs: xr.Dataset
                     ) -> dict:
    """The ``<id>@first_max`` rows: the numbers read at each hump's first local maximum
    instead of its maximum above the threshold (the figures' reading)."""
    note = "each hump's first local maximum instead of its maximum above the threshold"
    lo, hi = (int(x) for x in mp.attrs["region"])
    reg = mp.sel(contact=slice(lo, hi))
    out = {"ch2.vws_over_vsw_validation@first_max": {
        "value": float(val.attrs["V_ratio_ws_over_sw_first_max"]),
        "note": f"DEM (E_e model, PVC cover, f = 0.02, 0.63 m/s); {note}"}}
    for conf, tag in (("S-W", "sw"), ("W-S", "ws")):
        r = reg.sel(configuration=conf)
        out[f"ch2.fm_{tag}_zeta0.1@first_max"] = {
            "value": float(r.F_m_first_max.mean()),
            "note": f"DEM (E_e model), contacts {lo}-{hi}; {note}"}
        out[f"ch2.ls_{tag}_zeta0.1@first_max"] = {
            "value": float(r.L5_first_max.mean()),
            "note": f"DEM (E_e model), contacts {lo}-{hi}; {note}"}
    if 5.0 in cs.zeta.values:
        out["ch2.v_sw_zeta5@first_max"] = {
            "value": float(cs.V_dem_first_max.sel(configuration="S-W", zeta=5.0)),
            "note": f"DEM (E_e model); {note}"}
    pair = f"{cs.attrs['probes'][0]}-{cs.attrs['probes'][1]}"
    out["ch2.v_ref_steel@first_max"] = {
        "value": float(refs.sel(variant="S").V_force_first_max.sel(pair=pair)),
        "note": f"DEM solid steel chain, contacts {pair}; {note}"}
    return out
