"""Chapter 5 figures, tables and values (mismatch and multilayer chains).

Every chain is the DEM of :mod:`granular.studies.ch5`: parts of ten brass cylinders
(Palmgren contacts; hollow ones through the plane-strain FE tube law), a brass sphere
at 0.1 m/s (elliptical Hertz contact), a rigid wall. ``alpha_c`` is the ratio of
first-hump maxima of contacts 21 and 1 (two layers: also 41). The dissertation's
numbers (ABAQUS/Explicit 3D FE) are references, drawn where the text gives them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_title, paper_value, plt, save, write_table

__all__ = ["fig43", "fig44", "fig45", "fig46", "fig47", "fig48", "fig49", "fig50", "fig51",
           "fig52", "table9", "table10", "table_striker", "table_batches", "table_summary",
           "table_readings",
           "values", "headline", "grid"]

MODEL = "DEM: brass cylinders, Palmgren / FE tube law, elliptical-Hertz sphere striker"
#: Why the figures and tables show the first humps' alpha_c and not the run maxima
#: (``F_max``, ``alpha_max`` of the datasets): the largest force of a whole run is
#: reached in late collisions of separated particles, which amplify round-off; a change
#: of 1e-11 in a tube calibration moves one by 13 % while the first humps agree to 1e-12.
NOT_DRAWN = ("The run maxima (F_max, alpha_max in the datasets) are not shown: reached "
             "in late collisions that amplify round-off, they are not reproducible.")
BRASS = {"E": 103.0e9, "rho": 8500.0}


def _alpha(ds: xr.Dataset, which: str = "first", ratio: str | None = None) -> np.ndarray:
    """alpha per member: single layer ``alpha_c``; two layers the named ratio."""
    var = ds[f"alpha_{which}"]
    name = ratio or str(ds.ratio.values[-1])
    return var.sel(ratio=name).values


def grid(ds: xr.Dataset, x: str, y: str, z: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                                  np.ndarray]:
    """Values ``z`` (per member) on the ``x`` by ``y`` grid of a two-axis map.

    Returns the sorted axis values and ``Z[j, i]`` at ``(x_i, y_j)`` (NaN where a
    member is missing).
    """
    xs = np.unique(ds[x].values)
    ys = np.unique(ds[y].values)
    Z = np.full((ys.size, xs.size), np.nan)
    for xv, yv, zv in zip(ds[x].values, ds[y].values, z, strict=True):
        Z[np.searchsorted(ys, yv), np.searchsorted(xs, xv)] = zv
    return xs, ys, Z


def _force_map(ax, ex: xr.Dataset, case: str, title: str) -> None:
    """Time-contact map of one example, part boundaries dashed."""
    d = ex.sel(case=case)
    ok = np.isfinite(d.time.values)
    t = 1e3 * d.time.values[ok]
    F = d.contact_force.values[ok]
    links = np.flatnonzero(np.isfinite(F[0]))
    im = ax.pcolormesh(t, links, F[:, links].T, shading="nearest", cmap="magma",
                       rasterized=True)
    plt.colorbar(im, ax=ax, label="contact force (N)", pad=0.01)
    part = int(ex.attrs["part"])
    for b in range(part, int(links.max()), part):
        ax.axhline(b, color="w", ls="--", lw=0.8)
    a = d.alpha_first.values
    a = a[np.isfinite(a)]
    txt = (f"alpha_c = {a[0]:.3f}" if a.size == 1 else
           f"alpha_c1 = {a[0]:.3f}, alpha_c2 = {a[1]:.3f}, total = {a[2]:.3f}")
    ax.set(xlabel="time (ms)", ylabel="contact (0: striker)")
    panel_title(ax, f"{title}: {txt}")


def _curve(ax, ds: xr.Dataset, x: str, label: str, log: bool = False,
           transform=None) -> tuple[np.ndarray, np.ndarray]:
    xs = ds[x].values if transform is None else transform(ds[x].values)
    order = np.argsort(xs)
    # the run maxima (alpha_max of the dataset) are not drawn: see NOT_DRAWN
    af = _alpha(ds, "first")
    ax.plot(xs[order], af[order], "o-", color="C0", ms=4,
            label="first hump (alpha_c)")
    ax.set(xlabel=label, ylabel="compression ratio F3/F1")
    if log:
        ax.set_xscale("log")
    return xs[order], af[order]


def _single(ex: xr.Dataset, sweep: xr.Dataset, stem, paper, case: str, x: str,
            xlabel: str, title: str, ref: tuple[str, float, str] | None, log=False,
            transform=None) -> None:
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10.0, 3.6), constrained_layout=True,
                                 gridspec_kw={"width_ratios": [1.25, 1]})
    if case in ex.case.values:
        _force_map(a1, ex, case, f"(a) {title}")
    else:
        a1.set_axis_off()
        a1.text(0.5, 0.5, f"{case}: not in this configuration", ha="center")
    xs, af = _curve(a2, sweep, x, xlabel, log, transform)
    a2.axhline(af[0], color="0.5", ls=":", lw=1,
               label=f"uniform brass chain: {af[0]:.3f}")
    if ref is not None:
        key, xv, what = ref
        pv = paper_value(paper, key)
        if pv is not None:
            a2.plot([xv], [pv], "r*", ms=11, label=f"text: {pv:g} ({what})")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a2, "(b) alpha_c over the ratio")
    fig.suptitle(f"{MODEL}", fontsize=8)
    save(fig, stem)


def fig44(ex: xr.Dataset, sweep: xr.Dataset, stem: str | Path, paper: dict | None = None
          ) -> None:
    """Fig. 44: mass mismatch; (a) force map at m1,3/m2 = 4, (b) alpha_c over it."""
    _single(ex, sweep, stem, paper, "mass4", "mass", "m1,3 / m2", "m1,3/m2 = 4",
            ("ch5.mass_saturation", 15.0, "saturation near 15"))


def fig45(ex: xr.Dataset, sweep: xr.Dataset, stem: str | Path, paper: dict | None = None
          ) -> None:
    """Fig. 45: modulus mismatch; (a) force map at E1,3/E2 = 10, (b) alpha_c."""
    _single(ex, sweep, stem, paper, "modulus10", "modulus", "E1,3 / E2", "E1,3/E2 = 10",
            ("ch5.modulus_limit", 90.0, "limit near 90"), log=True)


def fig46(ex: xr.Dataset, sweep: xr.Dataset, solid: xr.Dataset, mass: xr.Dataset,
          stem: str | Path, paper: dict | None = None) -> None:
    """Fig. 46: thickness mismatch in both readings of the outer parts; (a) force map
    at t1,3/t2 = 2.67 with R/t = 3 outer tubes (and (a') with solid ones where the
    examples hold it), (b) alpha_c over the ratio, both readings (the solid reading's
    ratio 1 is the uniform solid chain, the mass map's member at ratio 1)."""
    have_solid = "thickness2.67_solid" in ex.case.values
    fig = plt.figure(figsize=(10.5, 6.4 if have_solid else 3.6), constrained_layout=True)
    gs = fig.add_gridspec(2 if have_solid else 1, 2, width_ratios=[1.25, 1])
    a1 = fig.add_subplot(gs[0, 0])
    if "thickness2.67" in ex.case.values:
        _force_map(a1, ex, "thickness2.67", "(a) t1,3/t2 = 2.67, outer R/t 3, tuning R/t 8")
    if have_solid:
        _force_map(fig.add_subplot(gs[1, 0]), ex, "thickness2.67_solid",
                   "(a') t1,3/t2 = 2.67, outer solid, tuning R/t 2.67")
    a2 = fig.add_subplot(gs[:, 1])
    try:
        k1 = _at(mass, mass=1.0)
        uniform = (np.array([1.0]), _alpha(mass, "first")[[k1]])
    except KeyError:
        uniform = (np.array([]), np.array([]))
    for ds, col, mk, lab, extra in (
            (sweep, "C0", "o-", "outer R/t = 3 tubes (t1,3 = 3.175 mm)", None),
            (solid, "C2", "D-", "outer solid (t1,3 = R)", uniform)):
        xs, af = ds.thickness.values, _alpha(ds, "first")
        if extra is not None:
            xs, af = np.concatenate([extra[0], xs]), np.concatenate([extra[1], af])
        o = np.argsort(xs)
        a2.plot(xs[o], af[o], mk, color=col, ms=4, label=f"{lab}, first hump")
    pv = paper_value(paper, "ch5.thickness_2.67")
    if pv is not None:
        a2.plot([8.0 / 3.0], [pv], "r*", ms=11, label=f"text: {pv:g} at 2.67")
    a2.set(xlabel="thickness ratio t1,3 / t2", ylabel="compression ratio F3/F1")
    a2.legend(fontsize=6.5, frameon=False, loc="lower left")
    panel_title(a2, "(b) alpha_c over the ratio, two readings")
    fig.suptitle(f"Thickness mismatch; {MODEL}; the solid reading's outer links are "
                 "Palmgren, its interfaces Palmgren half + tube half in series", fontsize=8)
    save(fig, stem)


def _contour_map(ax, ds: xr.Dataset, x: str, y: str, z: np.ndarray, xlabel: str,
                 ylabel: str, title: str, levels=None, mark_min: bool = False,
                 label: str = "alpha_c"):
    xs, ys, Z = grid(ds, x, y, z)
    lv = levels if levels is not None else np.round(np.linspace(0.1, 1.3, 13), 2)
    # one colour scale for every panel of a figure: 0 to 1.3 in steps of 0.025
    cf = ax.contourf(xs, ys, Z, levels=np.linspace(0.0, 1.3, 53), cmap="viridis",
                     extend="max")
    cs = ax.contour(xs, ys, Z, levels=lv, colors="w", linewidths=0.7)
    ax.clabel(cs, fontsize=6, fmt="%.2f")
    plt.colorbar(cf, ax=ax, label=label, pad=0.01, ticks=np.arange(0.0, 1.31, 0.2))
    ax.set(xlabel=xlabel, ylabel=ylabel)
    if mark_min:
        j, i = np.unravel_index(np.nanargmin(Z), Z.shape)
        ax.plot(xs[i], ys[j], "r*", ms=10)
        title += f"; lowest {Z[j, i]:.3f} (red star)"
    panel_title(ax, title)
    return xs, ys, Z


def fig47(mm: xr.Dataset, mt: xr.Dataset, et: xr.Dataset, stem: str | Path) -> None:
    """Fig. 47: Type I coupling maps (mass-modulus, mass-thickness, modulus-thickness)."""
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 3.7), constrained_layout=True)
    _contour_map(axes[0], mm, "mass", "modulus", _alpha(mm), "m1,3 / m2", "E1,3 / E2",
                 "(a) mass-modulus")
    _contour_map(axes[1], mt, "mass", "thickness", _alpha(mt), "m1,3 / m2", "t1,3 / t2",
                 "(b) mass-thickness")
    _contour_map(axes[2], et, "modulus", "thickness", _alpha(et), "E1,3 / E2", "t1,3 / t2",
                 "(c) modulus-thickness")
    fig.suptitle(f"Type I couplings, alpha_c = F3/F1 of first humps; {MODEL}", fontsize=8)
    save(fig, stem)


def fig48(ex: xr.Dataset, t2: xr.Dataset, t2s: xr.Dataset, stem: str | Path,
          paper: dict | None = None) -> None:
    """Fig. 48: Type II in both readings of the outer parts; (a) force maps at (2, 5,
    1.33) with the two parts' wave speeds and the bound a sqrt(k_max/m), (b) alpha_c
    over mass and modulus at each thickness ratio, one row per reading."""
    vl, vr = paper_value(paper, "ch5.type2.v_launch"), paper_value(paper, "ch5.type2.v_receive")
    rows = [(t2, "type2", "outer R/t 3 tubes"), (t2s, "type2_solid", "outer solid")]
    ncol = max(max(len(np.unique(d.thickness.values)) for d, _, _ in rows), 2)
    fig = plt.figure(figsize=(3.4 * ncol + 1.0, 11.5), constrained_layout=True)
    gs = fig.add_gridspec(4, ncol)
    z_ref = paper_value(paper, "ch5.type2.alpha_10_20_2")
    for r, (ds, case, label) in enumerate(rows):
        tick = "" if r == 0 else "'"
        a = fig.add_subplot(gs[2 * r, :])
        if case in ex.case.values:
            d = ex.sel(case=case)
            _force_map(a, ex, case, f"(a{tick}) m 2, E 5, t 1.33, {label}")
            a.text(0.99, 0.04, f"wave speed, launching part {float(d.v_launch):.1f} m/s "
                   f"(bound {float(d.v_bound_launch):.0f})" + (f", text {vl:g}" if vl else "")
                   + f"; receiving part {float(d.v_receive):.1f} m/s (bound "
                   f"{float(d.v_bound_receive):.0f})" + (f", text {vr:g}" if vr else ""),
                   transform=a.transAxes, ha="right", va="bottom", color="w", fontsize=7)
        else:
            a.set_axis_off()
        z = _alpha(ds)
        ths = np.unique(ds.thickness.values)
        for k, th in enumerate(ths):
            ax = fig.add_subplot(gs[2 * r + 1, k])
            sel = np.isclose(ds.thickness.values, th)
            sub = ds.isel(member=np.flatnonzero(sel))
            _contour_map(ax, sub, "mass", "modulus", z[sel], "m1,3 / m2", "E1,3 / E2",
                         f"(b{tick}{k + 1}) t1,3/t2 = {th:.2f}, {label}")
    fig.suptitle(f"Type II coupling; {MODEL}\nbound: a sqrt(k_max/m) at the part's largest "
                 "force" + (f"; text: alpha_c = {z_ref:g} at m 10, E 20, t 2" if z_ref
                            else ""), fontsize=8)
    save(fig, stem)


def fig49(ex: xr.Dataset, stem: str | Path) -> None:
    """Fig. 49(b-e): two-layer force maps (mass 5, modulus 10, thickness 1.33, 2.67)."""
    cases = [("two_mass5", "(b) m1,3,5/m2,4 = 5"), ("two_modulus10", "(c) E ratio 10"),
             ("two_thickness1.33", "(d) t ratio 1.33"), ("two_thickness2.67",
                                                         "(e) t ratio 2.67")]
    cases = [c for c in cases if c[0] in ex.case.values]
    fig, axes = plt.subplots(2, 2, figsize=(12.0, 7.0), constrained_layout=True)
    for ax, (c, title) in zip(axes.ravel(), cases, strict=False):
        _force_map(ax, ex, c, title)
    for ax in axes.ravel()[len(cases):]:
        ax.set_axis_off()
    fig.suptitle(f"Two-layer chains (parts 2 and 4 tune); {MODEL}", fontsize=8)
    save(fig, stem)


def fig50(m: xr.Dataset, e: xr.Dataset, t: xr.Dataset, stem: str | Path) -> None:
    """Fig. 50: per-layer and total alpha_c of two-layer chains, single strategies."""
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 3.6), constrained_layout=True)
    for ax, ds, x, lab, title, log in ((axes[0], m, "mass", "m1,3,5 / m2,4", "(a) mass",
                                        False),
                                       (axes[1], e, "modulus", "E1,3,5 / E2,4",
                                        "(b) modulus", True),
                                       (axes[2], t, "thickness", "t1,3,5 / t2,4",
                                        "(c) thickness", False)):
        xs = ds[x].values
        o = np.argsort(xs)
        for r, sty, name in (("alpha_c1", "o-", "alpha_c1 = F3/F1 (layer 1)"),
                             ("alpha_c2", "s-", "alpha_c2 = F5/F3 (layer 2)"),
                             ("alpha_total", "^--", "total F5/F1")):
            ax.plot(xs[o], _alpha(ds, "first", r)[o], sty, ms=4, label=name)
        ax.set(xlabel=lab, ylabel="compression ratio")
        if log:
            ax.set_xscale("log")
        panel_title(ax, title)
    axes[0].legend(fontsize=7, frameon=False)
    fig.suptitle(f"Two-layer chains, first-hump maxima of contacts 1, 21, 41; {MODEL}",
                 fontsize=8)
    save(fig, stem)


def fig51(mm: xr.Dataset, mt: xr.Dataset, et: xr.Dataset, stem: str | Path,
          paper: dict | None = None) -> None:
    """Fig. 51: total alpha_c of two-layer chains over the Type I couplings."""
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 3.7), constrained_layout=True)
    refs = []
    for ax, ds, x, y, xl, yl, title, key in (
            (axes[0], mm, "mass", "modulus", "m ratio", "E ratio", "(a) mass-modulus",
             "ch5.two_layer.mass_modulus"),
            (axes[1], mt, "mass", "thickness", "m ratio", "t ratio", "(b) mass-thickness",
             "ch5.two_layer.mass_thickness"),
            (axes[2], et, "modulus", "thickness", "E ratio", "t ratio",
             "(c) modulus-thickness", "ch5.two_layer.modulus_thickness")):
        _contour_map(ax, ds, x, y, _alpha(ds, "first", "alpha_total"), xl, yl, title,
                     levels=np.round(np.arange(0.05, 1.5, 0.05), 2), mark_min=True,
                     label="total F5/F1")
        pv = paper_value(paper, key)
        if pv is not None:
            refs.append(f"{title[4:]} {pv:g}")
    fig.suptitle(f"Two-layer chains, total F5/F1; {MODEL}"
                 + (f"; text's lowest: {', '.join(refs)}" if refs else ""), fontsize=8)
    save(fig, stem)


def fig52(classes: list[dict], ash: xr.Dataset, stem: str | Path) -> None:
    """Fig. 52: normalized Ashby map with alpha_c contours over material classes.

    Axes: rho2/rho_b and E2/E_b of the tuning part (solid cylinders, brass launching
    and receiving parts); the contours come from the ``ashby`` map, computed over its
    own domain only (dashed frame); the class rectangles are the table's.
    """
    fig, ax = plt.subplots(figsize=(9.0, 5.6), constrained_layout=True)
    for k, c in enumerate(classes):
        (e0, e1), (r0, r1) = c["E"], c["rho"]
        x0, x1 = r0 / BRASS["rho"], r1 / BRASS["rho"]
        y0, y1 = e0 / BRASS["E"], e1 / BRASS["E"]
        col = plt.get_cmap("tab10")(k % 10)
        ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=(*col[:3], 0.16),
                                   edgecolor=col, lw=1.0, label=c["class"]))
    rho = 1.0 / ash.mass.values
    E = 1.0 / ash.modulus.values
    xs, ys = np.unique(rho), np.unique(E)
    Z = np.full((ys.size, xs.size), np.nan)
    for xv, yv, zv in zip(rho, E, _alpha(ash), strict=True):
        Z[np.searchsorted(ys, yv), np.searchsorted(xs, xv)] = zv
    cs = ax.contour(xs, ys, Z, levels=[0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.9, 1.0, 1.1, 1.2],
                    colors="k", linewidths=0.8)
    ax.clabel(cs, fontsize=6.5, fmt="%.1f")
    c81 = ax.contour(xs, ys, Z, levels=[0.81], colors="r", linewidths=1.8)
    ax.clabel(c81, fontsize=7, fmt="%.2f")
    ax.add_patch(plt.Rectangle((xs[0], ys[0]), xs[-1] - xs[0], ys[-1] - ys[0], fill=False,
                               ls="--", lw=0.8, color="0.3"))
    ax.plot([1], [1], "k*", ms=10)
    ax.annotate("brass", (1, 1), xytext=(4, 4), textcoords="offset points", fontsize=7)
    ax.set(xscale="log", yscale="log", xlabel="rho2 / rho_brass", ylabel="E2 / E_brass",
           xlim=(1e-3, 4.0), ylim=(1e-6, 30.0))
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False,
              title="material classes", title_fontsize=7)
    ax.set_title("alpha_c contours (red: 0.81) inside the computed domain (dashed); "
                 f"classes: config/ashby_classes.yaml\n{MODEL}", fontsize=8)
    save(fig, stem)


def fig43(exp: xr.Dataset, stem: str | Path) -> None:
    """Fig. 43, simulation half: contact forces at the two film sensors (contacts 1 and
    13) of the five experimental configurations."""
    n = exp.sizes["configuration"]
    fig, axes = plt.subplots(1, n, figsize=(3.0 * n, 3.2), constrained_layout=True,
                             squeeze=False)
    for ax, c in zip(axes[0], exp.configuration.values, strict=True):
        d = exp.sel(configuration=c)
        ok = np.isfinite(d.time.values)
        t = 1e3 * d.time.values[ok]
        for s, col in ((1, "C0"), (13, "C3")):
            ax.plot(t, d.contact_force.values[ok, s], color=col,
                    label=f"particles {s}-{s + 1}")
        ax.set(xlabel="time (ms)", ylabel="contact force (N)")
        panel_title(ax, f"config. {c}: f = {float(d.friction):g}, alpha_c = "
                        f"{float(d.alpha_c):.2f}")
    axes[0][0].legend(fontsize=7, frameon=False)
    fig.suptitle("Table 9 chains (steel / Al / nylon, 6+6+5), steel sphere 0.53 m/s; "
                 "DEM with Coulomb guide friction f m g", fontsize=8)
    save(fig, stem)


# ----------------------------------------------------------------------------- tables
def table9(exp_cfg: dict, materials: dict, stem: str | Path) -> pd.DataFrame:
    """Table 9 from the config: the five experimental configurations."""
    rows = []
    for name, c in exp_cfg["configurations"].items():
        lo, tu = materials[c["launching"]], materials[c["tuning"]]
        hollow = bool(c.get("hollow"))
        m_ratio = float(c["mass_ratio"]) if hollow else lo["rho"] / tu["rho"]
        t_ratio = float(c["thickness_ratio"]) if hollow else 1.0
        for part, mat, count in (("launching", c["launching"], c["counts"][0]),
                                 ("tuning", c["tuning"], c["counts"][1]),
                                 ("receiving", c["launching"], c["counts"][2])):
            rows.append({"configuration": name, "part": part,
                         "particle": "hollow" if hollow else "solid", "number": count,
                         "material": mat, "m1,3/m2": m_ratio,
                         "E1,3/E2": lo["E"] / tu["E"], "t1,3/t2": t_ratio,
                         "guide friction f": c["friction"]})
    note = ("Rebuilt from config/ch5.yaml (experiments) and config/materials.yaml; the "
            "solid chains' mass ratio is the density ratio, the hollow ones' the "
            "table's (Zhang Table 9). Hollow: t1,3 = "
            f"{1e3 * float(exp_cfg['thickness']):.3f} mm (not stated; the FE model's).")
    return write_table(pd.DataFrame(rows), stem, note)


def table10(exp: xr.Dataset, stem: str | Path, paper: dict | None = None) -> pd.DataFrame:
    """Table 10: alpha_c of the five configurations, DEM beside the text's."""
    rows = []
    for c in exp.configuration.values:
        d = exp.sel(configuration=c)
        rows.append({
            "configuration": str(c),
            "alpha_c DEM, film sensors (first humps)": float(d.alpha_c),
            "alpha_c DEM, sensor particles 2 and 14": float(d.alpha_c_particle),
            **({"alpha_c DEM, outer parts solid": float(d.alpha_c_outer_solid),
                "solid reading": str(d.alpha_c_outer_solid_note.values)}
               if "alpha_c_outer_solid" in exp else {}),
            "alpha_c DEM, first local maxima": float(d.alpha_c_first_max),
            "text: simulation (FE)": paper_value(paper, f"ch5.t10.sim.{c}"),
            "text: experiment": paper_value(paper, f"ch5.t10.exp.{c}"),
            "links beyond calibration": int(d.links_beyond_range),
        })
    note = (f"{MODEL.replace('brass', 'steel/Al/nylon')}; steel sphere at 0.53 m/s, guide "
            "friction f m g. Film sensors sit between particles 1-2 and 13-14 (sec. "
            "5.1.4), so what they read is the contact force itself; the sensor-particle "
            "column shows what an instrumented particle (App. D) would read instead. "
            "Outer parts solid: the other reading of the hollow configurations' t1,3 "
            "(t1,3 = R, Table 9 calls them hollow); first local maxima: the other "
            "reading of the first peak. " + NOT_DRAWN)
    return write_table(pd.DataFrame(rows), stem, note)


def table_readings(ex: xr.Dataset, th: xr.Dataset, ths: xr.Dataset, t2: xr.Dataset,
                   t2s: xr.Dataset, exp: xr.Dataset, stem: str | Path,
                   paper: dict | None = None) -> pd.DataFrame:
    """The thickness strategy and Type II under both readings of the outer parts, the
    Type II wave speeds beside the bound a sqrt(k_max/m)."""
    rows = []

    def add(what, tube, solid, key=None, note=""):
        rows.append({"quantity": what, "outer R/t 3 tubes (t1,3 = 3.175 mm)": tube,
                     "outer solid (t1,3 = R)": solid, "text": paper_value(paper, key or ""),
                     "note": note})

    def case(name, var):
        return float(ex[var].sel(case=name)) if name in ex.case.values else float("nan")

    for var, key, what in (("v_launch", "ch5.type2.v_launch", "launching part"),
                           ("v_receive", "ch5.type2.v_receive", "receiving part")):
        part = var.split("_")[1]
        add(f"Type II (2, 5, 1.33) wave speed, {what} (m/s)", case("type2", var),
            case("type2_solid", var), key, "first-hump peaks of the speed probes")
        add(f"  bound a sqrt(k_max/m), {what} (m/s)", case("type2", f"v_bound_{part}"),
            case("type2_solid", f"v_bound_{part}"), None,
            "the fastest wave the part can carry at its largest force "
            f"({case('type2', f'F_max_{part}'):.0f} N tubes, "
            f"{case('type2_solid', f'F_max_{part}'):.0f} N solid)")
    for ds_t, ds_s, key, what, axes_t, axes_s in (
            (th, ths, "ch5.thickness_2.67", "alpha_c at t1,3/t2 = 2.67",
             {"r_over_t": 8.0}, {"r_over_t": 2.67}),
            (t2, t2s, "ch5.type2.alpha_10_20_2", "Type II alpha_c at (10, 20, 2)",
             {"mass": 10.0, "modulus": 20.0, "r_over_t": 6.0},
             {"mass": 10.0, "modulus": 20.0, "r_over_t": 2.0})):
        vals = []
        for ds, axes in ((ds_t, axes_t), (ds_s, axes_s)):
            try:
                vals.append(float(_alpha(ds)[_at(ds, **axes)]))
            except KeyError:
                vals.append(float("nan"))
        add(what, *vals, key)
    for c in exp.configuration.values:
        d = exp.sel(configuration=c)
        add(f"Table 10 configuration {c}", float(d.alpha_c),
            float(d.alpha_c_outer_solid) if "alpha_c_outer_solid" in exp else float("nan"),
            f"ch5.t10.sim.{c}",
            str(d.alpha_c_outer_solid_note.values) if "alpha_c_outer_solid" in exp else "")
    return write_table(pd.DataFrame(rows), stem,
                       f"{MODEL}. The text fixes t1,3 = 3.175 mm (R/t = 3) for the thickness "
                       "strategy and Type II (sec. 5.1.2); the solid reading (t1,3 = R) is "
                       "what its Type II wave speeds point to. Bound: a chain of masses m "
                       "on links of tangent stiffness at most k_max (over the forces the "
                       "part met) carries no wave faster than a sqrt(k_max/m).")


STRIKER_IDS = {"mass15": "ch5.mass_saturation", "modulus90": "ch5.modulus_limit",
               "thickness2.67": "ch5.thickness_2.67",
               "type2_10_20_2": "ch5.type2.alpha_10_20_2"}


def table_striker(st: xr.Dataset, stem: str | Path, paper: dict | None = None
                  ) -> pd.DataFrame:
    """alpha_c (and the receiving-part speed) of the headline cases per striker law."""
    rows = []
    for c in st.case.values:
        d = st.sel(case=c)
        a = d.alpha_c.values
        row = {"case": str(c), **{f"alpha_c {law}": float(v)
                                  for law, v in zip(st.law.values, a, strict=True)},
               "spread (max - min)": float(np.nanmax(a) - np.nanmin(a)),
               "text": paper_value(paper, STRIKER_IDS.get(str(c), "")),
               "F1 elliptical (N)": float(d.F1.sel(law=st.law.values[0]))}
        rows.append(row)
        vr = d.v_receive.values
        rows.append({"case": f"{c}: v receiving (m/s)",
                     **{f"alpha_c {law}": float(v) for law, v in zip(st.law.values, vr,
                                                                      strict=True)},
                     "spread (max - min)": float(np.nanmax(vr) - np.nanmin(vr)),
                     "text": paper_value(paper, "ch5.type2.v_receive") if str(c) == "type2_2_5_1.33"
                     else None})
    note = ("Striker laws: elliptical = exact elliptical Hertz (the chapter's), "
            "equivalent = circular Hertz with R_e = sqrt(R' R''), palmgren = a line "
            f"contact as between two cylinders. {MODEL}.")
    return write_table(pd.DataFrame(rows), stem, note)


def table_batches(*maps_and_stem) -> pd.DataFrame:
    """How each map ran: members, chunks, kernel time, reruns, checks."""
    *maps, stem = maps_and_stem
    rows = []
    for ds in maps:
        a = ds.attrs
        rows.append({"map": a["title"].split("map ")[-1], "members": int(a["n_runs"]),
                     "chunks": int(a["chunks"]),
                     "kernel time (s)": float(a["kernel_wall_time"]),
                     "ms per chain": 1e3 * float(a["kernel_wall_time"]) / int(a["n_runs"]),
                     "reruns (pulse not passed)": int(a["reruns"]),
                     "worst energy error": float(a["energy_error"]),
                     "smallest stability margin": float(a["stability_margin"]),
                     "links beyond calibration": int(a["links_beyond_calibrated_range"])})
    note = ("Each map is a batch (granular.numerics.batch.run_batch) split into chunks, "
            "one Snakemake job each; kernel time summed over the chunks (timings vary "
            "with the machine's load and are not part of the regression gate).")
    return write_table(pd.DataFrame(rows), stem, note)


def _at(ds: xr.Dataset, **axes) -> int:
    sel = np.ones(ds.sizes["member"], dtype=bool)
    for k, v in axes.items():
        vals = ds[k].values
        sel &= np.isclose(vals, v) if v == v else np.isnan(vals)
    idx = np.flatnonzero(sel)
    if idx.size != 1:
        raise KeyError(f"no single member at {axes}")
    return int(idx[0])


def _spread(st: xr.Dataset, case: str) -> str:
    if case not in st.case.values:
        return ""
    a = st.alpha_c.sel(case=case).values
    return "; striker laws " + ", ".join(f"{law} {v:.3f}"
                                         for law, v in zip(st.law.values, a, strict=True))


def headline(mass: xr.Dataset, mod: xr.Dataset, th: xr.Dataset, t2: xr.Dataset,
             two_mm: xr.Dataset, two_mt: xr.Dataset, two_et: xr.Dataset,
             st: xr.Dataset, which: str = "first") -> dict:
    """The numeric ch5 ids the maps give (each with how it was read); ``which``:
    ``first`` (the first humps' maxima) or ``first_max`` (their first local maxima)."""
    out: dict = {}
    for ds, key, axes, case, what in (
            (mass, "ch5.mass_saturation", {"mass": 15.0}, "mass15", "at m ratio 15"),
            (mod, "ch5.modulus_limit", {"modulus": 90.0}, "modulus90", "at E ratio 90"),
            (th, "ch5.thickness_2.67", {"r_over_t": 8.0}, "thickness2.67",
             "at t ratio 2.67 (R/t 8)")):
        try:
            k = _at(ds, **axes)
        except KeyError:
            continue
        a = _alpha(ds, which)
        out[key] = {"value": float(a[k]),
                    "note": f"{MODEL}, {what}; over the sweep {a.min():.3f}-{a.max():.3f}"
                            + _spread(st, case)}
    try:
        k = _at(t2, mass=10.0, modulus=20.0, r_over_t=6.0)
        out["ch5.type2.alpha_10_20_2"] = {"value": float(_alpha(t2, which)[k]),
                                          "note": MODEL + _spread(st, "type2_10_20_2")}
    except KeyError:
        pass
    for ds, key in ((two_mm, "ch5.two_layer.mass_modulus"),
                    (two_mt, "ch5.two_layer.mass_thickness"),
                    (two_et, "ch5.two_layer.modulus_thickness")):
        a = _alpha(ds, which, "alpha_total")
        k = int(np.nanargmin(a))
        out[key] = {"value": float(a[k]),
                    "note": f"{MODEL}: lowest F5/F1 over the map, at m {float(ds.mass[k]):g}, "
                            f"E {float(ds.modulus[k]):g}, t ratio "
                            f"{float(ds.thickness[k]):.3g}"}
    return out


SOLID_NOTE = ("outer parts solid brass (t1,3 = R; the tuning tubes at R/t2 = the "
              "thickness ratio), the reading the text's Type II speeds point to; not the "
              "figures' default, which takes the text's t1,3 = 3.175 mm (R/t = 3)")
FIRST_MAX_NOTE = ("each hump's first local maximum instead of its maximum above the "
                  "threshold (the figures' reading)")


def values(mass: xr.Dataset, mod: xr.Dataset, th: xr.Dataset, t2: xr.Dataset,
           ths: xr.Dataset, t2s: xr.Dataset,
           two_m: xr.Dataset, two_e: xr.Dataset, two_mm: xr.Dataset, two_mt: xr.Dataset,
           two_et: xr.Dataset, ash: xr.Dataset, ex: xr.Dataset, st: xr.Dataset,
           exp: xr.Dataset, classes: list[dict]) -> dict:
    """Pipeline values for the ch5 ids of config/paper_values.yaml; routes
    ``@solid_outer`` (the other reading of t1,3) and ``@first_max`` (the other reading
    of the first peak) beside the figures' default."""
    out = headline(mass, mod, th, t2, two_mm, two_mt, two_et, st)
    for key, v in headline(mass, mod, th, t2, two_mm, two_mt, two_et, st,
                           "first_max").items():
        out[f"{key}@first_max"] = {"value": v["value"],
                                   "note": f"{v['note']}; {FIRST_MAX_NOTE}"}
    for ds, key, axes in ((ths, "ch5.thickness_2.67", {"r_over_t": 2.67}),
                          (t2s, "ch5.type2.alpha_10_20_2",
                           {"mass": 10.0, "modulus": 20.0, "r_over_t": 2.0})):
        try:
            k = _at(ds, **axes)
        except KeyError:
            continue
        out[f"{key}@solid_outer"] = {"value": float(_alpha(ds)[k]),
                                     "note": f"{MODEL}; {SOLID_NOTE}"}
    for c in exp.configuration.values:
        a = float(exp.alpha_c.sel(configuration=c))
        note = (f"DEM, film-sensor contacts 1 and 13, first humps (sensor particles: "
                f"{float(exp.alpha_c_particle.sel(configuration=c)):.3f})")
        out[f"ch5.t10.sim.{c}"] = {"value": a, "note": note}
        out[f"ch5.t10.exp.{c}"] = {"value": a, "note": note}
        fm = float(exp.alpha_c_first_max.sel(configuration=c))
        for kind in ("sim", "exp"):
            out[f"ch5.t10.{kind}.{c}@first_max"] = {
                "value": fm, "note": f"DEM, film-sensor contacts 1 and 13; {FIRST_MAX_NOTE}"}
            if "alpha_c_outer_solid" in exp and float(exp.thickness_ratio.sel(
                    configuration=c)) != 1.0:
                why = str(exp.alpha_c_outer_solid_note.sel(configuration=c).values)
                out[f"ch5.t10.{kind}.{c}@solid_outer"] = {
                    "value": float(exp.alpha_c_outer_solid.sel(configuration=c)),
                    "note": f"DEM, outer parts solid steel (t1,3 = R; Table 9 calls them "
                            f"hollow): {why}"}
    if "type2" in ex.case.values:
        d = ex.sel(case="type2")
        out["ch5.type2.v_launch"] = {"value": float(d.v_launch),
                                     "note": f"{MODEL}: first-hump peaks of contacts "
                                             f"{ex.attrs['speed_probes_launching']}"}
        out["ch5.type2.v_receive"] = {"value": float(d.v_receive),
                                      "note": f"{MODEL}: contacts "
                                              f"{ex.attrs['speed_probes_receiving']}"}
        for part in ("launch", "receive"):
            out[f"ch5.type2.v_{part}"]["note"] += (
                f"; outer R/t = 3 tubes, whose fastest wave at the run's forces is "
                f"{float(d[f'v_bound_{part}']):.0f} m/s (a sqrt(k_max/m))")
            out[f"ch5.type2.v_{part}@first_max"] = {
                "value": float(d[f"v_{part}_first_max"]),
                "note": f"{MODEL}; {FIRST_MAX_NOTE}"}
    if "type2_solid" in ex.case.values:
        d = ex.sel(case="type2_solid")
        for part in ("launch", "receive"):
            out[f"ch5.type2.v_{part}@solid_outer"] = {
                "value": float(d[f"v_{part}"]),
                "note": f"{MODEL}; {SOLID_NOTE}; bound a sqrt(k_max/m) "
                        f"{float(d[f'v_bound_{part}']):.0f} m/s"}
    # trends
    a1, a2 = _alpha(two_m, "first", "alpha_c1"), _alpha(two_m, "first", "alpha_c2")
    sel = two_m.mass.values >= 2
    dev = float(np.max(np.abs(a2[sel] / a1[sel] - 1))) if sel.any() else float("nan")
    out["ch5.trend_layers_mass"] = {
        "value": "holds" if dev < 0.15 else "does not hold",
        "note": f"{MODEL}: |alpha_c2/alpha_c1 - 1| at most {100 * dev:.1f} % over mass "
                "ratios >= 2 (threshold 15 %)"}
    e1, e2 = _alpha(two_e, "first", "alpha_c1"), _alpha(two_e, "first", "alpha_c2")
    hi = two_e.modulus.values > 10
    lo = (two_e.modulus.values > 1) & (two_e.modulus.values <= 10)
    ok = bool(hi.any() and np.all(e2[hi] > e1[hi]))
    out["ch5.trend_layers_modulus"] = {
        "value": "holds" if ok else "does not hold",
        "note": f"{MODEL}: alpha_c2 - alpha_c1 above E ratio 10: "
                f"{', '.join(f'{v:+.3f}' for v in (e2[hi] - e1[hi]))}; at 10 or below: "
                f"{', '.join(f'{v:+.3f}' for v in (e2[lo] - e1[lo]))}"}
    wanted = ("metals and engineering alloys", "engineering composites", "porous ceramics")
    rho = 1.0 / ash.mass.values
    E = 1.0 / ash.modulus.values
    za = _alpha(ash)
    found = []
    for c in classes:
        if c["class"] not in wanted:
            continue
        (e0, e1_), (r0, r1) = c["E"], c["rho"]
        inside = ((rho >= r0 / BRASS["rho"]) & (rho <= r1 / BRASS["rho"])
                  & (E >= e0 / BRASS["E"]) & (E <= e1_ / BRASS["E"]))
        if inside.any():
            found.append((c["class"], float(za[inside].min()), float(za[inside].max())))
    reach = [f for f in found if f[1] <= 0.81 <= f[2]]
    out["ch5.ashby_0.81"] = {
        "value": "holds" if len(reach) == len(wanted) else "does not hold",
        "note": f"{MODEL}: alpha_c over the map points inside each class: "
                + "; ".join(f"{n} {a:.2f}-{b:.2f}" for n, a, b in found)}
    return out


def table_summary(mass, mod, th, t2, two_mm, two_mt, two_et, st, stem,
                  paper: dict | None = None) -> pd.DataFrame:
    """The chapter's headline numbers, text beside pipeline and the striker spread."""
    vals = headline(mass, mod, th, t2, two_mm, two_mt, two_et, st)
    rows = [{"id": key, "text": paper_value(paper, key), "pipeline": v["value"], "how": v["note"]}
            for key, v in vals.items()]
    return write_table(pd.DataFrame(rows), stem, f"{MODEL}.")
