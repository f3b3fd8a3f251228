"""Figures, tables and values of the contact-law calibration (target ``contact_laws``):
Fig. 24(a) and Fig. 28 analogues (hollow tubes), a Fig. 54 analogue and the readings
of Eq. 27 (core-shell cylinders), the fitted laws and the mesh study as tables.

Every curve here is the plane-strain finite-element model of :mod:`granular.mechanics`
(one cylinder between two rigid flats; approaches in the readings of
:mod:`granular.mechanics.cylinders`); the dissertation's numbers are references.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_title, paper_value, plt, save, write_table

__all__ = ["table_box", "fig24a", "fig28", "fig54m", "table_tubes", "table_composites",
           "table_mesh", "values"]

FE = "plane-strain FE (granular.mechanics)"






def _geometry(ds: xr.Dataset, rt: float) -> xr.Dataset:
    k = int(np.argmin(np.abs(ds.r_over_t.values - rt)))
    if abs(float(ds.r_over_t[k]) - rt) > 1e-9:
        raise KeyError(f"R/t = {rt} not in the calibration ({ds.r_over_t.values})")
    return ds.isel(geometry=k)


# ----------------------------------------------------------------------------- tubes
def fig24a(tubes: xr.Dataset, boxed: xr.Dataset, stem: str | Path,
           paper: dict | None = None, r_over_t: float = 5.77) -> None:
    """Fig. 24(a) analogue: (a) F against the set-up's platen displacement at
    R/t = 5.77 with the power-law fit, free and inside the text's box (rigid side walls
    25 um from each tube; the text's experimental curves are not available); (b) the
    secant stiffness F/D, where an exponent below one shows as a falling line."""
    g = _geometry(tubes, r_over_t)
    gb = _geometry(boxed, r_over_t)
    ref = paper_value(paper, "ch4.n_rt5.77")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.8), constrained_layout=True)
    for ds_g, col, mk, name in ((g, "C0", "o", "free"), (gb, "C3", "s", "in the box")):
        D = 4.0 * ds_g.w.values  # set-up reading
        F = ds_g.force.values
        k, n = float(ds_g.k_setup), float(ds_g.n)
        Df = np.linspace(D[0] * 0.5, D[-1], 200)
        for ax, y, yf in ((a1, F, k * Df**n), (a2, F / D / 1e6, k * Df ** (n - 1) / 1e6)):
            ax.plot(1e3 * D, y, mk, ms=4, color=col, label=f"FE {name}")
            ax.plot(1e3 * Df, yf, "-", color=col, lw=1,
                    label=f"fit {name}: n = {n:.3f}")
    Dt = float(gb.D_touch_box)
    for ax in (a1, a2):
        if np.isfinite(Dt):
            ax.axvline(1e3 * Dt, color="C3", ls="--", lw=0.8,
                       label=f"box walls first touched (D = {1e3 * Dt:.3f} mm)")
        ax.set(xlabel="platen-to-platen displacement D of two tubes (mm)", xlim=(0, None))
    if ref is not None:
        a1.plot([], [], " ", label=f"text: n = {ref:g} (box, fit over 0-0.30 mm)")
    a1.set(ylabel="force F (N)", ylim=(0, None))
    a2.set(ylabel="secant stiffness F/D (N/um)")
    a1.legend(loc="upper left", fontsize=6.5, frameon=False)
    a2.legend(loc="upper left", fontsize=6.5, frameon=False)
    panel_title(a1, "(a)")
    panel_title(a2, "(b)")
    fig.suptitle(f"two 6061-T6 tubes, R/t = {r_over_t:g}, between rigid platens, free and "
                 f"in a box of inner width {1e3 * boxed.attrs['box_inner']:.2f} mm; {FE}",
                 fontsize=8)
    save(fig, stem)


def table_box(boxed: xr.Dataset, tubes: xr.Dataset, stem: str | Path,
              paper: dict | None = None) -> pd.DataFrame:
    """The set-up in the text's box: when the walls are touched and how the fitted
    exponent changes, per R/t."""
    rows = []
    for geo in boxed.geometry.values:
        b = boxed.sel(geometry=geo)
        rt = float(b.r_over_t)
        free = _geometry(tubes, rt) if rt in tubes.r_over_t.values else None
        rows.append({
            "R/t": rt,
            "n in the box": float(b.n),
            "n free, same mesh": float(b.n_free_same_mesh),
            "n free (tubes_al6061)": None if free is None else float(free.n),
            "box walls touched at D (mm)": 1e3 * float(b.D_touch_box),
            "guide walls touched at D (mm)": 1e3 * float(b.D_touch_guide),
            "wall force at the end (N)": float(b.wall_force.values[-1]),
            "force at the end, box / free": float(b.force.values[-1]
                                                  / b.force_free.values[-1]),
            "side bulge at the end, free (um)": 1e6 * float(b.bulge_free.values[-1]),
        })
    ref = paper_value(paper, "ch4.n_rt5.77")
    note = (f"{FE}: two tubes between rigid platens inside rigid frictionless side walls "
            f"{1e6 * boxed.attrs['box_clearance']:.0f} um from each tube (box inner width "
            f"{1e3 * boxed.attrs['box_inner']:.2f} mm, sec. 4.1.1.1); the guide of the "
            f"chain experiment has {1e3 * boxed.attrs['guide_inner']:.2f} mm. Touched at: "
            "the set-up displacement at which the free tube's side point reaches the wall "
            "(blank: not within the 0.30 mm)."
            + (f" Text: n = {ref:g} at R/t = 5.77." if ref is not None else ""))
    return write_table(pd.DataFrame(rows), stem, note)


def fig28(tubes: xr.Dataset, stem: str | Path, paper: dict | None = None,
          stars: tuple[float, ...] = (2, 4, 16, 20)) -> None:
    """Fig. 28 analogue: exponent n and coefficient k against R/t, n = 1 marked, the
    geometries that yield before the end of the fitting range marked."""
    rt = tubes.r_over_t.values
    n = tubes.n.values
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.0, 3.5), constrained_layout=True)
    a1.plot(rt, n, "o-", color="C0", ms=4, label="large rotations (total Lagrangian)")
    a1.plot(rt, tubes.n_small_strain.values, "s--", color="C1", ms=3, mfc="none",
            label="small strain")
    a1.axhline(1.0, color="r", ls="--", lw=1, label="n = 1 (hardening above)")
    st = np.isin(rt, stars)
    a1.plot(rt[st], n[st], "*", ms=11, color="C3", label="R/t = 2, 4, 16, 20 (chains)")
    yl = np.isfinite(tubes.yield_D.values)
    if yl.any():
        a1.plot(rt[yl], n[yl], "o", ms=10, mfc="none", mec="k",
                label=f"yields before D = {1e3 * tubes.attrs['setup_range']:.2f} mm")
    ref = paper_value(paper, "ch4.n_rt5.77")
    if ref is not None:
        a1.plot([5.77], [ref], "D", color="k", ms=5, label=f"text, R/t = 5.77: {ref:g}")
    lo = paper_value(paper, "ch4.n_solid")
    if lo is not None:
        a1.errorbar([1.0], [0.5 * (lo + 1.15)], yerr=[[0.5 * (1.15 - lo)], [0.5 * (1.15 - lo)]],
                    fmt="none", ecolor="k", capsize=4, label="text, solid: 1.11-1.15")
    cross = _crossing(rt, n)
    if cross is not None:
        a1.axvline(cross, color="0.6", lw=0.8)
        a1.text(cross, a1.get_ylim()[0], f" n = 1 at R/t = {cross:.2f}", fontsize=7,
                va="bottom", color="0.3")
    a1.set(xlabel="R/t", ylabel="exponent n")
    a1.legend(fontsize=6.5, loc="upper right", frameon=False)
    panel_title(a1, "(a)")
    a2.semilogy(rt, tubes.k_link.values, "o-", ms=4, label="link (centre-to-centre)")
    a2.semilogy(rt, tubes.k_setup.values, "^-", ms=4, label="set-up (platen-to-platen)")
    a2.semilogy(rt, tubes.k_wall.values, "v-", ms=4, label="cylinder on a rigid wall")
    a2.set(xlabel="R/t", ylabel="coefficient k (N m$^{-n}$)")
    a2.legend(fontsize=7, frameon=False, loc="upper right")
    panel_title(a2, "(b)")
    fig.suptitle(f"F = k d$^n$ of 6061-T6 tubes over D = 0-{1e3 * tubes.attrs['setup_range']:.2f}"
                 f" mm, {FE}", fontsize=8)
    save(fig, stem)


def _crossing(x: np.ndarray, y: np.ndarray, level: float = 1.0) -> float | None:
    """First x where y falls through ``level`` (linear interpolation)."""
    s = y - level
    for i in range(len(x) - 1):
        if s[i] >= 0 > s[i + 1]:
            return float(x[i] + (x[i + 1] - x[i]) * s[i] / (s[i] - s[i + 1]))
    return None


def table_tubes(tubes: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Fitted laws per R/t, in the three readings, with the yield check."""
    df = pd.DataFrame({
        "R/t": tubes.r_over_t.values,
        "n (ln F on ln D)": tubes.n.values,
        "n (least squares of F)": tubes.n_force_fit.values,
        "n small strain": tubes.n_small_strain.values,
        "k set-up (N/m^n)": tubes.k_setup.values,
        "k link (N/m^n)": tubes.k_link.values,
        "k wall (N/m^n)": tubes.k_wall.values,
        "F at range end (N)": tubes.force.values[:, -1],
        "von Mises at range end (MPa)": tubes.vm_max.values[:, -1] / 1e6,
        "yields at D (mm)": 1e3 * tubes.yield_D.values,
        "mass (g)": 1e3 * tubes.mass.values,
    })
    if "setup_range" in tubes.attrs:
        over = f"D = 0-{1e3 * tubes.attrs['setup_range']:.2f} mm"
    else:  # sampled over a force range (the Chapter 5 families)
        lo, hi = np.atleast_1d(tubes.attrs["force_range"])
        over = f"the set-up displacements of F = {lo:g}-{hi:g} N, log-uniform"
    note = (f"{FE}, {tubes.attrs['material']}, a = {1e3 * tubes.attrs['a']:.2f} mm, "
            f"l = {1e3 * tubes.attrs['length']:.2f} mm; fit over {over} "
            f"({tubes.sizes['point']} points). "
            "k link = 2^n k set-up, k wall = 4^n k set-up. Yield: von Mises above "
            f"{tubes.attrs['yield_stress'] / 1e6:.0f} MPa (blank: not within the range).")
    return write_table(df, stem, note)


# ----------------------------------------------------------------------------- composites
def fig54m(cs: xr.Dataset, stem: str | Path, paper: dict | None = None,
           zeta: float = 0.57) -> None:
    """Fig. 54 analogue and the readings of Eq. 27: (a) two W-S particles compressed,
    the mechanics against Palmgren's law with Eq. 27's modulus (as printed and with the
    weights swapped); (b) the effective modulus against zeta for S-W and W-S."""
    from granular.physics.composite import N_PALMGREN

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.4, 3.6), constrained_layout=True)
    lab = f"W-S zeta={zeta:g}"
    g = cs.sel(geometry=lab)
    d = 2.0 * g.w.values  # link reading
    F = g.force.values
    length = float(cs.attrs["length"])
    nu = float(g.nu_shell)
    c0 = length ** (8.0 / 9.0) / (2.81 * (1.0 - nu**2))
    a1.loglog(1e6 * d, F, "o", ms=3, color="C0", label=f"FE, W-S at zeta = {zeta:g}")
    for name, E, st in (("Eq. 27 as printed", float(g.E_e_eq), "-"),
                        ("Eq. 27 weights swapped", float(g.E_e_swapped), "--"),
                        ("Palmgren fit to the FE", float(g.E_e_mechanics), ":")):
        a1.loglog(1e6 * d, E * c0 * d**N_PALMGREN, st,
                  label=f"Palmgren (Eq. 17), E_e = {E / 1e9:.1f} GPa ({name})")
    lo, hi = cs.attrs["fit_range"]
    a1.axhspan(lo, hi, color="0.92", zorder=0)
    ref = paper_value(paper, "ch2.exponent_ws_static")
    txt = f"free fit over {lo:g}-{hi:g} N: n = {float(g.n_free):.3f}"
    if ref is not None:
        txt += f" (text's test: {ref:g})"
    a1.text(0.98, 0.03, txt, transform=a1.transAxes, ha="right", va="bottom", fontsize=7)
    a1.set(xlabel="link approach (centre to centre) (um)", ylabel="force (N)")
    a1.legend(fontsize=6.5, loc="upper left", frameon=False)
    panel_title(a1, "(a)")
    a1.set_title("two W-S cylinders pressed together", fontsize=8)
    for conf, col in (("S-W", "C0"), ("W-S", "C3")):
        sel = cs.configuration == conf
        if not bool(sel.any()):
            continue
        z = cs.zeta.values[sel.values]
        o = np.argsort(z)
        for var, st, name in (("E_e_homogeneous", "o-", "FE: equivalent homogeneous"),
                              ("E_e_eq", "-", "Eq. 18 with Eq. 26/27 as printed"),
                              ("E_e_swapped", "--", "weights swapped")):
            a2.loglog(z[o], cs[var].values[sel.values][o] / 1e9, st, color=col, ms=3,
                      label=f"{conf}: {name}")
    for role, ls in (("strong", "-."), ("weak", ":")):
        mname, E = cs.attrs[role], float(cs.attrs[f"E_{role}"])
        a2.axhline(E / 1e9, color="0.5", ls=ls, lw=0.8)
        a2.text(a2.get_xlim()[0], E / 1e9, f" solid {mname}", fontsize=6, va="bottom",
                color="0.3")
    a2.set(xlabel="zeta = t/R", ylabel="effective modulus E_e (GPa)")
    a2.legend(fontsize=6, loc="lower center", ncol=2, frameon=False)
    panel_title(a2, "(b)")
    fig.suptitle(f"core-shell steel/nylon cylinders, {FE}", fontsize=8)
    save(fig, stem)


def table_composites(cs: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Effective moduli per geometry: mechanics against Eq. 26/27 and its swap."""
    df = pd.DataFrame({
        "geometry": cs.geometry.values,
        "E_e FE homogeneous (GPa)": cs.E_e_homogeneous.values / 1e9,
        "E_e FE Palmgren fit (GPa)": cs.E_e_mechanics.values / 1e9,
        "E_e Eq. 26/27 (GPa)": cs.E_e_eq.values / 1e9,
        "E_e swapped (GPa)": cs.E_e_swapped.values / 1e9,
        "n free fit": cs.n_free.values,
    })
    lo, hi = cs.attrs["fit_range"]
    note = (f"{FE}. Fits over {lo:g}-{hi:g} N on the link approach. 'homogeneous': the "
            "modulus of a one-material cylinder (shell Poisson ratio) with the same force "
            "and approach (Johnson's disc formula), geometric mean over the range; "
            "'Palmgren fit': the modulus to put in Eq. 17 (exponent 10/9 held).")
    return write_table(df, stem, note)


def table_mesh(mesh: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Fitted exponent against the mesh."""
    rows = []
    for g in mesh.geometry.values:
        for j in mesh.mesh.values:
            m = mesh.sel(geometry=g, mesh=j)
            if not np.isfinite(float(m.n)):  # not run (a solid: no wall)
                continue
            rows.append({"geometry": str(g), "grading": float(m.grading),
                         "elements through the wall": int(m.n_through),
                         "elements": int(m.elements), "n": float(m.n),
                         "F at D end (N)": float(m.force_end)})
    df = pd.DataFrame(rows)
    df["n - n(finest)"] = np.nan
    for _g, sub in df.groupby("geometry"):
        fine = sub.loc[sub.elements.idxmax(), "n"]
        df.loc[sub.index, "n - n(finest)"] = sub.n - fine
    return write_table(df, stem, f"{FE}; set-up range {1e3 * mesh.attrs['setup_range']:.2f} mm.")


# ----------------------------------------------------------------------------- values
def values(tubes: xr.Dataset, cs: xr.Dataset, boxed: xr.Dataset | None = None) -> dict:
    """Pipeline values for the paper-vs-pipeline table (``<id>@mechanics`` rows, and
    ``ch4.n_rt5.77@boxed``: the set-up inside the text's box)."""
    out = {
        "ch4.n_rt5.77": {
            "value": float(_geometry(tubes, 5.77).n),
            "note": (f"{FE}, two tubes between platens, ln F on ln D over 0-0.30 mm "
                     f"(least squares of F: {float(_geometry(tubes, 5.77).n_force_fit):.4f})"
                     "; the free set-up (Fig. 24(a) shows the boxed one beside it)"),
        },
        "ch4.n_solid": {
            "value": float(_geometry(tubes, 1.0).n),
            "note": f"{FE}, solid 6061-T6 cylinders, same fit (yields early: see Fig. 28)",
        },
    }
    g = cs.sel(geometry="W-S zeta=0.57")
    lo, hi = cs.attrs["fit_range"]
    out["ch2.exponent_ws_static@mechanics"] = {
        "value": float(g.n_free),
        "note": f"{FE}, two W-S cylinders (zeta 0.57), free fit over {lo:g}-{hi:g} N",
    }
    if boxed is not None and 5.77 in boxed.r_over_t.values:
        b = _geometry(boxed, 5.77)
        Dt = float(b.D_touch_box)
        out["ch4.n_rt5.77@boxed"] = {
            "value": float(b.n),
            "note": f"{FE}, the set-up inside the text's box (side walls "
                    f"{1e6 * boxed.attrs['box_clearance']:.0f} um from each tube): walls "
                    + (f"first touched at D = {1e3 * Dt:.3f} mm" if np.isfinite(Dt) else
                       "not touched within 0.30 mm")
                    + f"; free on the same mesh n = {float(b.n_free_same_mesh):.4f}"}
    return out
