"""Figures, tables and paper values of the FE-vs-DEM studies (issue 22; the datasets of
:mod:`granular.studies.fe_dynamics`: ``chain``, ``switches``, ``thickness``, and of
:mod:`granular.studies.fe_spheres`: ``spheres``; of :mod:`granular.studies.fe_ch5`:
``table10``; of :mod:`granular.studies.fe_ch2`: ``core_shell``).

The model error of each point-mass route, ``(DEM - FE) / FE``, on Chapter 4.1's tube
chain against each route's CPU time; the full set's mu(16) against velocity and Table 7
against R/t; Table 3's numerical wave speeds from an axisymmetric FE of every sphere;
Table 10's simulated compression ratio from a plane-strain FE of every cylinder;
Fig. 7's force amplitude and wave width from a plane-strain FE of every core-shell
cylinder. A renderer never simulates: every number is read from the datasets (Table 7's
readings of the peaks from their stored low-passed forces).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.lines import Line2D

from granular.figures.plotting import paper_value, plt, save, write_table

__all__ = ["core_shell", "core_shell_table", "model_error", "model_error_table", "mu16",
           "spheres", "spheres_table",
           "switches_table", "table10", "table10_table", "thickness", "thickness_table",
           "values"]

#: the panels of the figure: (variable, label)
PANELS = (("f1_lp", r"peak $F_1$ (low-passed)"), ("fn_lp", r"peak $F_N$ (low-passed)"),
          ("ratio_lp", r"$F_N/F_1$ (low-passed)"), ("t_arrival", "arrival time beyond tube N"))
ROUTE_LABELS = {"fe": "FE (plane strain)", "tabulated": "point masses, tabulated calibration",
                "power": "point masses, power-law fit"}
IMPACTOR_LABELS = {"tube": "tube impactor", "sphere": "PTFE sphere impactor"}
MARKERS = {"tube": "o", "sphere": "^"}
#: the measures of the core-shell study, as its dataset names them
MEASURES_CS = ("F_m", "L5", "V")


def model_error(ds: xr.Dataset, stem: str | Path) -> list[Path]:
    """Model error of each DEM route against its CPU time (log x), one panel per
    quantity; the FE runs (the reference) at zero error with their own CPU time.

    Parameters
    ----------
    ds : xarray.Dataset
        The ``chain`` study (dims velocity, impactor, route, dem_route).
    stem : str or Path
        Output path without suffix.
    """
    vel = ds.velocity.values
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, max(len(vel), 2)))
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.6), sharex=True)
    cpu = ds.cpu_time
    for ax, (name, label), tag in zip(axes.flat, PANELS, "abcd", strict=True):
        ax.axhline(0.0, color="0.6", lw=0.8)
        for iv, v in enumerate(vel):
            for imp in ds.impactor.values.astype(str):
                c = colours[iv]
                # the FE reference: at zero, its velocity's colour as a thick edge
                ax.plot(float(cpu.sel(velocity=v, impactor=imp, route="fe")), 0.0,
                        marker=MARKERS[imp], ms=10, mfc="none", mec=c, mew=2.2, ls="none")
                for route in ds.dem_route.values.astype(str):
                    e = 100 * float(ds[f"err_{name}"].sel(velocity=v, impactor=imp,
                                                          dem_route=route))
                    x = float(cpu.sel(velocity=v, impactor=imp, route=route))
                    ax.plot(x, e, marker=MARKERS[imp], ms=7, ls="none", mec=c,
                            mfc=c if route == "tabulated" else "none")
        ax.set_xscale("log")
        ax.set_ylabel("(DEM - FE) / FE [%]")
        # the label as a title: inside the axes it would sit on the points
        ax.set_title(f"({tag}) {label}", loc="left", fontsize="medium")
    for ax in axes[1]:
        ax.set_xlabel("CPU time of the run [s]")
    # one legend: colour = velocity, marker = impactor, fill = route
    h = [plt.Line2D([], [], color=colours[iv], marker="s", ls="none", label=f"{v:g} m/s")
         for iv, v in enumerate(vel)]
    h += [plt.Line2D([], [], color="0.3", marker=MARKERS[k], ls="none", label=lab)
          for k, lab in IMPACTOR_LABELS.items()]
    h += [plt.Line2D([], [], color="0.3", marker="o", ls="none", label="tabulated (filled)"),
          plt.Line2D([], [], color="0.3", marker="o", mfc="none", ls="none",
                     label="power law (open)"),
          plt.Line2D([], [], color="0.3", marker="o", ms=10, mfc="none", mew=2.2, ls="none",
                     label="FE reference (at 0)")]
    fig.legend(handles=h, loc="lower center", ncol=4, frameon=False, fontsize="small")
    fig.suptitle(f"Point masses against plane-strain FE, {int(ds.attrs['count'])} tubes "
                 f"R/t = {ds.attrs['r_over_t']:g}, M/m = {ds.attrs['mass_ratio']:g}, "
                 f"low-pass {ds.attrs['lowpass'] / 1e3:g} kHz", fontsize="medium")
    fig.tight_layout(rect=(0, 0.1, 1, 0.96))
    return save(fig, stem)


def model_error_table(ds: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Table: per velocity, impactor and route the measured quantities, the DEM routes'
    model error against the FE and every route's CPU time; the FE's step, steps,
    elements and energy error."""
    rows = []
    for v in ds.velocity.values:
        for imp in ds.impactor.values.astype(str):
            for route in ds.route.values.astype(str):
                sel = {"velocity": v, "impactor": imp}
                row = {"v (m/s)": float(v), "impactor": imp, "route": route}
                for name, _ in PANELS + (("f1_raw", ""), ("fn_raw", "")):
                    val = float(ds[name].sel(**sel, route=route))
                    row[name] = val * 1e6 if name == "t_arrival" else val
                    row[f"err {name}"] = (np.nan if route == "fe" else
                                          float(ds[f"err_{name}"].sel(**sel, dem_route=route)))
                row["CPU (s)"] = float(ds.cpu_time.sel(**sel, route=route))
                fe = route == "fe"
                row["FE dt (ns)"] = float(ds.fe_dt.sel(**sel)) * 1e9 if fe else np.nan
                row["FE steps"] = float(ds.fe_steps.sel(**sel)) if fe else np.nan
                row["FE elements"] = float(ds.fe_elements.sel(**sel)) if fe else np.nan
                row["FE energy error"] = float(ds.fe_energy_error.sel(**sel)) if fe else np.nan
                rows.append(row)
    df = pd.DataFrame(rows).rename(columns={"t_arrival": "t_arrival (us)"})
    note = (f"Forces in N (LP: low-passed at {ds.attrs['lowpass'] / 1e3:g} kHz), arrival in "
            f"us (the impulse through the contact beyond tube N first at "
            f"{ds.attrs['arrival_fraction']:g} of the impactor's momentum); "
            f"err: (DEM - FE) / FE. FE: plane-strain six-node triangles of every "
            f"body (granular.fe_dynamics), energy balance refused above "
            f"{ds.attrs['fe_energy_tolerance']:g}; DEM: point masses on the static "
            f"calibration ({ds.attrs['calibration']}). Chain: {int(ds.attrs['count'])} "
            f"tubes on a rigid wall, N = {int(ds.attrs['probe'])}" + (
                ": F_N/F_1 is the text's mu(16) (sec. 4.1.3.1). " if _is_mu16(ds) else
                ": with a short chain F_N/F_1 is not the text's mu(16). ") +
            "Raw FE peaks hold the rings' wall slaps and are mesh-converged to about "
            "10-20 % only (benchmarks/fe_dynamics_mesh.md). "
            "The FE reference is known to 1 % (mesh) and 2 % (step) at 0.1 m/s, to about "
            "8 % on the low-passed peaks at 10 m/s (benchmarks/fe_dynamics_mesh.md, "
            "fe_dynamics_step.md): a smaller error there is not resolved. "
            "CPU times are this machine's.")
    return write_table(df, stem, note, floatfmt=".4g")


def switches_table(ds: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Table: per velocity and variant (the FE base run, one ingredient switched, ring
    dynamics off, the other impactor) the low-passed measures, their change against
    the base run, and the ratio's change between the lowest and highest velocity."""
    rows = []
    for v in ds.velocity.values:
        for w in ds.variant.values.astype(str):
            x = ds.sel(velocity=v, variant=w)
            rows.append({"v (m/s)": float(v), "variant": w,
                         "F_1 LP (N)": float(x.f1_lp), "F_N LP (N)": float(x.fn_lp),
                         "F_N/F_1 LP": float(x.ratio_lp),
                         "t_arrival (us)": 1e6 * float(x.t_arrival),
                         "d F_1": float(x.change_f1_lp), "d F_N": float(x.change_fn_lp),
                         "d ratio": float(x.change_ratio_lp),
                         "d t_arrival": float(x.change_t_arrival),
                         "ratio(v_max)/ratio(v_min)": float(
                             ds.ratio_velocity_change.sel(variant=w)),
                         "FE energy error": float(x.fe_energy_error),
                         "CPU (s)": float(x.cpu_time)})
    imp = str(ds.attrs.get("switch_impactor", "tube"))
    other = {"tube": "sphere_impactor: the PTFE sphere as an FE striker on the Hertz law",
             "sphere": "tube_impactor: a tube of the chain's section as the FE impactor"}
    note = (f"d: relative change against the FE base run ({IMPACTOR_LABELS[imp]}, large "
            f"rotations, no guide, no bulk viscosity). point_masses: ring dynamics off (the "
            f"point masses on the tabulated static calibration, the same impactor); "
            f"{other[imp]}. The last ratio column is the "
            "velocity dependence of F_N/F_1 under each variant. CPU times are this "
            "machine's.")
    return write_table(pd.DataFrame(rows), stem, note, floatfmt=".4g")


def _is_mu16(ds: xr.Dataset) -> bool:
    """Whether F_N / F_1 of the dataset is the text's mu(16): its 20 tubes, probe 16,
    R/t = 20, M/m = 1 (sec. 4.1.3.1)."""
    a = ds.attrs
    return (int(a["count"]) == 20 and int(a["probe"]) == 16 and float(a["r_over_t"]) == 20
            and float(a["mass_ratio"]) == 1)


#: the figure's curves: (impactor, route, label, line style)
MU16_CURVES = (("sphere", "fe", "FE, PTFE sphere impactor (the text's)", "-"),
               ("tube", "fe", "FE, tube impactor", "-"),
               ("sphere", "tabulated", "point masses, PTFE sphere", "--"),
               ("tube", "tabulated", "point masses, tube impactor", "--"))


def mu16(ds: xr.Dataset, stem: str | Path, paper: dict | None = None) -> list[Path]:
    """mu(16) = F_16 / F_1 against the impact velocity (Zhang sec. 4.1.3.1, App. K): the
    FE with each impactor, the point masses on the tabulated calibration with each, and
    the text's (3D ABAQUS/Explicit) values; (a) the low-passed peaks, (b) the raw ones.

    Parameters
    ----------
    ds : xarray.Dataset
        The ``chain`` study of the full set (20 tubes, probe 16).
    stem : str or Path
        Output path without suffix.
    paper : dict, optional
        ``{id: {value}}`` of the Chapter 4 entries (config/paper_values.yaml).
    """
    from granular.figures.ch4_hc import MU16_KEYS

    v = ds.velocity.values.astype(float)
    colours = {"sphere": "C0", "tube": "C1"}
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.9), sharey=True, layout="constrained")
    text = [paper_value(paper, f"ch4.mu16.{MU16_KEYS.get(float(x), '')}") for x in v]
    for ax, var, tag in zip(axes, ("ratio_lp", "ratio_raw"),
                            (f"(a) low-passed at {ds.attrs['lowpass'] / 1e3:g} kHz",
                             "(b) raw peaks"), strict=True):
        for imp, route, label, ls in MU16_CURVES:
            y = ds[var].sel(impactor=imp, route=route).values
            ax.plot(v, y, ls=ls, marker="^" if imp == "sphere" else "o",
                    color=colours[imp], mfc=colours[imp] if route == "fe" else "none",
                    label=label)
        tv = np.array([np.nan if t is None else float(t) for t in text])
        if np.isfinite(tv).any():
            ax.plot(v, tv, "k*", ms=9, ls=":", label="text (3D ABAQUS/Explicit)")
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity [m/s]")
        ax.set_title(tag, loc="left", fontsize="medium")
    axes[0].set_ylabel(r"$\mu(16) = F_{16} / F_1$")
    axes[0].legend(loc="best", fontsize="small")
    fig.suptitle(f"mu(16) of {int(ds.attrs['count'])} tubes R/t = "
                 f"{ds.attrs['r_over_t']:g}, M/m = {ds.attrs['mass_ratio']:g}: plane-strain "
                 "FE against point masses", fontsize="medium")
    return save(fig, stem)


def _thickness_rows(ds: xr.Dataset, thick: xr.Dataset, hump: float | None = None
                    ) -> list[dict]:
    """Table 7's rows, R/t ascending, from the ``thickness`` study and, for the chain's
    own R/t, the ``chain`` study (the PTFE sphere at the thickness study's velocity)
    where it has that velocity and the thickness study lacks that R/t.

    Per route (``fe``, ``tabulated``, ``power``) mu(16) in the readings of the low-passed
    forces: the run maxima (``<route>``, the chain study's reading), the incident peaks
    before the pulse is at the wall (``<route>_incident``,
    :func:`granular.measures.reflection.before_reflection`, NaN where they overlap) and,
    with ``hump`` (a threshold), the first humps (``<route>_hump``,
    :func:`granular.measures.reflection.first_hump_peak`). Also ``fe_raw``, ``cpu_fe``
    [s], ``elements``, ``energy_error``, ``n_through``, and for the figure ``t``
    ``{route: ndarray (R,)}`` [s], ``force`` ``{route: ndarray (R, N)}`` [N], ``probe``,
    and per route the samples of
    tube N's run maximum and incident peak and the incident window's end [s]
    (``marks``)."""
    from granular.measures.reflection import before_reflection, first_hump_peak

    routes = [str(r) for r in thick.route.values]

    def readings(x: xr.Dataset, t: np.ndarray, probe: int, n_through: int) -> dict:
        out = {"t": {}, "force": {}, "marks": {}, "probe": probe, "n_through": n_through,
               "fe_raw": float(x.ratio_raw.sel(route="fe")),
               "cpu_fe": float(x.cpu_time.sel(route="fe")),
               "elements": int(x.fe_elements), "energy_error": float(x.fe_energy_error)}
        for r in routes:
            f = x.force_lp.sel(route=r).values
            ok = np.isfinite(f[:, 0])  # a shorter record's tail is NaN
            f = f[ok]
            out["t"][r], out["force"][r] = t[ok], f
            out[r] = float(x.ratio_lp.sel(route=r))
            fn, tw, kn = before_reflection(t[ok], f[:, probe - 1], f[:, -1])
            f1, _, _ = before_reflection(t[ok], f[:, 0], f[:, -1])
            out[f"{r}_incident"] = fn / f1
            out["marks"][r] = {"max": int(np.argmax(f[:, probe - 1])), "incident": kn,
                               "t_wall": tw, "finite": bool(np.isfinite(fn))}
            if hump is not None:
                out[f"{r}_hump"] = (first_hump_peak(t[ok], f[:, probe - 1], hump)
                                    / first_hump_peak(t[ok], f[:, 0], hump))
        return out

    rows = {float(rt): readings(thick.sel(r_over_t=rt), thick.time.values,
                                int(thick.attrs["probe"]), int(thick.attrs["n_through"]))
            for rt in thick.r_over_t.values}
    v = float(thick.attrs["velocity"])
    rt0 = float(ds.attrs["r_over_t"])
    if rt0 not in rows and v in ds.velocity.values.astype(float):
        x = ds.sel(velocity=v, impactor="sphere")
        rows[rt0] = readings(x, ds.time.values, int(ds.attrs["probe"]), int(x.n_through))
    return [{"r_over_t": rt, **rows[rt]} for rt in sorted(rows)]


def thickness(hump: float, ds: xr.Dataset, thick: xr.Dataset, stem: str | Path,
              paper: dict | None = None) -> list[Path]:
    """Table 7's records (Zhang sec. 4.1.3.2): per R/t the low-passed particle forces of
    tubes 1 and N against time, FE and point masses (tabulated calibration), with tube
    N's run maximum and incident peak marked (:func:`_thickness_rows`), the FE's
    incident window's end, and mu(16) of the three readings beside the text's in the
    panel's title.

    Parameters
    ----------
    hump : float
        Threshold of the first-hump reading (ch4_hc's ``chain.hump_threshold``).
    ds, thick : xarray.Dataset
        The ``chain`` study of the full set and the ``thickness`` study.
    stem : str or Path
        Output path without suffix.
    paper : dict, optional
        ``{id: {value}}`` of the Chapter 4 entries (config/paper_values.yaml).

    Returns
    -------
    list of Path
        The PNG and the PDF.
    """
    rows = _thickness_rows(ds, thick, hump)
    v = float(thick.attrs["velocity"])
    fig, axes = plt.subplots(len(rows), 1, figsize=(8.0, 2.1 * len(rows) + 0.6),
                             squeeze=False, layout="constrained")
    for ax, r in zip(axes[:, 0], rows, strict=True):
        pr = r["probe"]
        for route, ls in (("fe", "-"), ("tabulated", "--")):
            t, f, mk = 1e3 * r["t"][route], r["force"][route], r["marks"][route]
            for p_, c in ((1, "0.55"), (pr, "C0" if route == "fe" else "C3")):
                ax.plot(t, f[:, p_ - 1], ls=ls, color=c, lw=1.0,
                        label=f"{ROUTE_LABELS[route]}, tube {p_}")
            y = f[:, pr - 1]
            ax.plot(t[mk["max"]], y[mk["max"]], "^", color="k", ms=6, mfc="none")
            if mk["finite"]:
                ax.plot(t[mk["incident"]], y[mk["incident"]], "o", color="k", ms=8,
                        mfc="none")
            if route == "fe":
                ax.axvline(1e3 * mk["t_wall"], color="C0", ls=":", lw=1.0)
        text = paper_value(paper, f"ch4.t7.rt{r['r_over_t']:g}")
        ax.set_title(f"R/t = {r['r_over_t']:g}: mu(16) run maxima / incident / first humps: "
                     f"FE {r['fe']:.3g} / {r['fe_incident']:.3g} / {r['fe_hump']:.3g}, "
                     f"point masses {r['tabulated']:.3g} / {r['tabulated_incident']:.3g} / "
                     f"{r['tabulated_hump']:.3g}" + (f"; text {float(text):.3g}" if text
                                                     else ""),
                     loc="left", fontsize="small")
        ax.set_ylabel("particle force [N]")
    axes[-1, 0].set_xlabel("time since impact [ms]")
    pr = rows[-1]["probe"]
    h = axes[0, 0].get_legend_handles_labels()[0][:4]
    h += [plt.Line2D([], [], color="k", marker="^", mfc="none", ls="none",
                     label=f"run maximum of tube {pr}"),
          plt.Line2D([], [], color="k", marker="o", ms=8, mfc="none", ls="none",
                     label=f"incident peak of tube {pr} (before the last tube's peak)"),
          plt.Line2D([], [], color="C0", ls=":", label="FE: the last tube's peak")]
    fig.legend(handles=h, loc="outside lower center", ncol=2, fontsize="small",
               frameon=False)
    fig.suptitle(f"Table 7 in FE: {int(thick.attrs['count'])} tubes, {v:g} m/s, PTFE "
                 f"sphere, forces low-passed at {thick.attrs['lowpass'] / 1e3:g} kHz "
                 "(plane-strain FE against point masses)", fontsize="medium")
    return save(fig, stem)


def thickness_table(hump: float, ds: xr.Dataset, thick: xr.Dataset, stem: str | Path,
                    paper: dict | None = None) -> pd.DataFrame:
    """Table 7 (Zhang sec. 4.1.3.2) rebuilt in FE: mu(16) against R/t at one velocity,
    the PTFE sphere impactor, in the readings of :func:`_thickness_rows`; the text's
    (3D ABAQUS/Explicit) value beside the FE and the point-mass routes, and the FE's
    cost and checks. Parameters as :func:`thickness`; returns the table (also written
    as ``stem.csv`` and ``stem.md``).
    """
    out = []
    for r in _thickness_rows(ds, thick, hump):
        text = paper_value(paper, f"ch4.t7.rt{r['r_over_t']:g}")
        t = np.nan if text is None else float(text)
        out.append({"R/t": r["r_over_t"], "text mu(16)": t, "FE": r["fe"],
                    "FE vs text": r["fe"] / t - 1.0,
                    "point masses, tabulated": r["tabulated"],
                    "tabulated vs text": r["tabulated"] / t - 1.0,
                    "point masses, power law": r["power"],
                    "FE, incident": r["fe_incident"],
                    "FE incident vs text": r["fe_incident"] / t - 1.0,
                    "tabulated, incident": r["tabulated_incident"],
                    "FE, first humps": r["fe_hump"],
                    "tabulated, first humps": r["tabulated_hump"], "FE raw maxima": r["fe_raw"],
                    "FE CPU (s)": r["cpu_fe"], "FE elements": r["elements"],
                    "FE elements through wall": r["n_through"],
                    "FE energy error": r["energy_error"]})
    a = thick.attrs
    note = (f"mu(16) = F_16 / F_1 of {int(a['count'])} tubes, M/m = {a['mass_ratio']:g}, "
            f"{a['velocity']:g} m/s, struck by the {a['sphere']}; forces low-passed at "
            f"{a['lowpass'] / 1e3:g} kHz; FE, tabulated, power law: the largest values of "
            f"the {a['duration'] * 1e3:g} ms run (the chain study's reading of mu(16)); "
            f"incident: the largest values before tube {int(a['count'])}'s force peaks "
            f"(the pulse at the wall; empty where the incident pulse and its reflection "
            f"overlap at tube {int(a['probe'])}, so that its force still rises then); "
            f"first humps: the peaks of the first humps above {hump:g} of each record's "
            f"maximum (ch4_hc's reading; in FE a precursor can be that hump); FE raw "
            f"maxima: unfiltered. FE: plane-strain six-node "
            f"triangles of every tube (granular.fe_dynamics), the sphere on the 3D "
            f"sphere-cylinder law spread over the tube's length; point masses on the "
            f"static calibration ({a['calibration']}). The R/t = "
            f"{ds.attrs['r_over_t']:g} row is the chain study's. vs text: relative to "
            f"the text's Table 7 (3D ABAQUS/Explicit). CPU times are this machine's.")
    return write_table(pd.DataFrame(out), stem, note, floatfmt=".4g")


#: the text's Table 3 columns beside the FE: (role of config/ch3.yaml's case ``paper``,
#: label)
_T3 = (("V_theory", "text theory"), ("V_fe", "text FE (ABAQUS)"),
       ("V_exp", "text experiment"))

#: the largest change of an FE number between the two finest meshes of its sweep for
#: which it is a paper row (``@fe``); beyond it the study's table shows the sweep and
#: the paper table has no row
MESH_TOLERANCE = 0.03


def _t3_id(refs: dict, case: str, role: str) -> str | None:
    """The paper id that the ch3 sensor case ``case`` names for ``role`` (its config's
    ``paper`` map, ``refs``: ``{case: {role: id or [ids]}}``), the first of several."""
    x = (refs.get(case) or {}).get(role)
    return x[0] if isinstance(x, list) else x


def _records_panel(ax, c: xr.Dataset, sensors, noun: str, ylabel: str) -> None:
    """Top panel of :func:`spheres` and :func:`table10`: the FE's records (finest mesh,
    solid) and the DEM's (dashed) at each sensor, one colour per sensor."""
    t = 1e6 * c.time.values
    for j, s in enumerate(sensors):
        for route, lw, ls, who in (("fe", 1.4, "-", "FE"), ("dem", 1.0, "--", "DEM")):
            ax.plot(t, c.force.sel(route=route, sensor=s), color=f"C{j}", lw=lw, ls=ls,
                    label=f"{who}, {noun} {int(s)}")
    ax.set_xlabel(r"time since impact [$\mu$s]")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="best")


def _text_lines(ax, paper: dict | None, lines) -> None:
    """The dissertation's values as horizontal lines: ``lines`` of ``(paper id, label,
    colour)``, with a band of its spread where the id has one."""
    for pid, label, col in lines:
        v = paper_value(paper, pid)
        if v is None:
            continue
        ax.axhline(v, color=col, lw=1.0, label=label)
        pm = (paper or {})[pid].get("pm")
        if pm:
            ax.axhspan(v - pm, v + pm, color=col, alpha=0.12, lw=0)


def _mesh_axis(ax, x, label: str) -> None:
    """Bottom panel's x axis: the mesh sweep's values on a log-2 scale, and the legend
    below the axes (the reference lines span the whole width)."""
    ax.set_xscale("log", base=2)
    ax.set_xticks(x, [f"{v:g}" for v in x])
    ax.set_xlim(min(x) / 1.5, max(x) * 1.5)
    ax.set_xlabel(label)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)


def spheres(refs: dict, ds: xr.Dataset, stem: str | Path, paper: dict | None = None
            ) -> list[Path]:
    """Table 3's numerical speed in FE: per case, (top) the sensor-particle forces of
    the two sensor spheres, FE on the finest mesh against the Hertz DEM, and (bottom)
    the FE speed against the contact mesh (contact radius over element size) beside the
    DEM, the theory and the text's FE and experiment.

    Parameters
    ----------
    refs : dict
        ``{case: {role: paper id}}``: each case's ``paper`` map of config/ch3.yaml.
    ds : xarray.Dataset
        The ``spheres`` study (dims case, mesh, route, sample, sensor).
    stem : str or Path
        Output path without suffix.
    paper : dict, optional
        ``{id: {value, pm}}`` of the dissertation (Table 3).
    """
    cases = ds.case.values.astype(str)
    fig, axes = plt.subplots(2, len(cases), figsize=(4.8 * max(len(cases), 1.5), 8.0),
                             squeeze=False)
    i, j = (int(x) for x in ds.sensor.values)
    for k, case in enumerate(cases):
        c = ds.sel(case=case)
        ax = axes[0, k]
        _records_panel(ax, c, ds.sensor.values, "sphere", "sensor-particle force [N]")
        ax.set_title(f"{c.material.item()}, 2R = {1e3 * float(c.diameter):g} mm, "
                     f"{float(c.velocity):g} m/s", fontsize=9)
        ax = axes[1, k]
        per = ds.mesh.values
        ax.plot(per, c.V_fe, "ko-", label="FE (raw)")
        ax.plot(per, c.V_fe_lp, "k^", mfc="none", ls="none",
                label=f"FE (low-passed {ds.attrs['lowpass'] / 1e3:g} kHz)")
        ax.axhline(float(c.V_dem), color="C2", ls="--", label="Hertz DEM, same chain")
        ax.axhline(float(c.V_theory), color="C4", ls=":", label="theory (Eq. 37, 42)")
        _text_lines(ax, paper, [(_t3_id(refs, case, role), label, col) for (role, label), col
                                in zip(_T3[1:], ("C3", "C1"), strict=True)])
        ax.set_ylabel(f"wave speed ({j} - {i}) 2R / (t$_{{{j}}}$ - t$_{{{i}}}$) [m/s]")
        _mesh_axis(ax, per, "contact radius / contact element size, a / h")
    fig.suptitle(f"Table 3's numerical speed: axisymmetric FE of every sphere\n"
                 f"(granular.fe_dynamics) against the Hertz DEM, {int(ds.attrs['count'])} "
                 f"spheres on a rigid wall", fontsize=10)
    fig.tight_layout()
    return save(fig, stem)


def spheres_table(refs: dict, ds: xr.Dataset, stem: str | Path, paper: dict | None = None
                  ) -> pd.DataFrame:
    """Table 3's speeds: the text's theory, FE and experiment beside the pipeline's
    theory, Hertz DEM and FE at each mesh, the FE's mesh change and cost, and the DEM's
    model error against the FE. Parameters as :func:`spheres`; returns the table (also
    written as ``stem.csv`` and ``stem.md``)."""
    out = []
    for case in ds.case.values.astype(str):
        c = ds.sel(case=case)
        row = {"case": case}
        for role, label in _T3:
            v = paper_value(paper, _t3_id(refs, case, role))
            row[f"{label} (m/s)"] = np.nan if v is None else v
        row["theory (m/s)"] = float(c.V_theory)
        row["DEM (m/s)"] = float(c.V_dem)
        for per in ds.mesh.values:
            m = c.sel(mesh=per)
            row[f"FE a/h={per:g} (m/s)"] = float(m.V_fe)
        row["FE low-passed, finest (m/s)"] = float(c.V_fe_lp.isel(mesh=-1))
        row["FE mesh change"] = float(c.mesh_change)
        row["FE vs text FE"] = float(c.V_fe.isel(mesh=-1)) / row["text FE (ABAQUS) (m/s)"] - 1
        row["DEM vs FE"] = float(c.err_dem)
        row["FE contact element (um)"] = 1e6 * float(c.fe_h_contact.isel(mesh=-1))
        row["FE elements"] = int(c.fe_elements.isel(mesh=-1))
        row["FE CPU (s)"] = float(c.cpu_time_fe.isel(mesh=-1))
        row["DEM CPU (s)"] = float(c.cpu_time_dem)
        row["FE energy error"] = float(c.fe_energy_error.isel(mesh=-1))
        out.append(row)
    a = ds.attrs
    i, j = (int(x) for x in ds.sensor.values)
    note = (f"Speeds ({j} - {i}) 2R / (t_{j} - t_{i}) from the first-hump maxima (above "
            f"{a['hump_fraction']:g} of each record's maximum) of the sensor-particle "
            f"forces of spheres {i} and {j}, Chapter 3's reading; {int(a['count'])} spheres "
            f"on a rigid wall struck by an identical sphere. FE: axisymmetric six-node "
            f"triangles of every sphere (granular.fe_dynamics), contact segments of a / h "
            f"with a the Hertz contact radius of the striker's impact; FE mesh change: "
            f"between the two finest meshes, relative to the finest. DEM: Hertz point "
            f"masses on the same chain. vs text FE: the finest FE mesh against the text's "
            f"3D ABAQUS value. CPU times are this machine's.")
    return write_table(pd.DataFrame(out), stem, note, floatfmt=".5g")


_DEM_LABELS = {"dem": "DEM (ch5: Palmgren, guide friction)",
               "dem_frictionless": "DEM without friction"}


def table10(ds: xr.Dataset, stem: str | Path, paper: dict | None = None) -> list[Path]:
    """Table 10's ratio in FE: per configuration, (top) the film sensors' contact
    forces, FE on the finest mesh against the DEM, and (bottom) alpha_c against the FE's
    contact element size beside the DEM and the text's simulation and experiment.

    Parameters
    ----------
    ds : xarray.Dataset
        The ``table10`` study (dims configuration, mesh, dem_route, route, sample,
        sensor).
    stem : str or Path
        Output path without suffix.
    paper : dict, optional
        ``{id: {value, pm}}`` of the dissertation (Table 10).
    """
    confs = ds.configuration.values.astype(str)
    fig, axes = plt.subplots(2, len(confs), figsize=(4.8 * max(len(confs), 1.5), 8.0),
                             squeeze=False)
    i, j = (int(x) for x in ds.sensor.values)
    for k, name in enumerate(confs):
        c = ds.sel(configuration=name)
        ax = axes[0, k]
        _records_panel(ax, c, ds.sensor.values, "contact", "contact force [N]")
        ax.set_title(f"configuration {name}: {ds.attrs['striker']}", fontsize=9)
        ax = axes[1, k]
        h = 1e6 * ds.mesh.values
        ax.plot(h, c.alpha_fe, "ko-", label="FE (plane strain)")
        for route, ls in zip(ds.dem_route.values.astype(str), ("--", ":"), strict=True):
            ax.axhline(float(c.alpha_dem.sel(dem_route=route)), color="C2", ls=ls,
                       label=_DEM_LABELS.get(route, route))
        _text_lines(ax, paper, [(f"ch5.t10.sim.{name}", "text FE (ABAQUS)", "C3"),
                                (f"ch5.t10.exp.{name}", "text experiment", "C1")])
        ax.set_ylabel(rf"$\alpha_c = F_{{{j}}} / F_{{{i}}}$ (first humps)")
        _mesh_axis(ax, h, r"FE contact element size [$\mu$m] (finer to the right)")
        ax.invert_xaxis()
    fig.suptitle("Table 10's compression ratio: plane-strain FE of every cylinder\n"
                 "(granular.fe_dynamics) against Chapter 5's DEM", fontsize=10)
    fig.tight_layout()
    return save(fig, stem)


def table10_table(ds: xr.Dataset, stem: str | Path, paper: dict | None = None
                  ) -> pd.DataFrame:
    """Table 10's ratio: the text's simulation and experiment beside the FE at each
    mesh and the DEM routes, the FE's mesh change and cost, and the DEM's model error.
    Parameters as :func:`table10`; returns the table (also ``stem.csv``, ``stem.md``)."""
    out = []
    for name in ds.configuration.values.astype(str):
        c = ds.sel(configuration=name)
        row = {"configuration": name}
        for role, label in (("sim", "text FE (ABAQUS)"), ("exp", "text experiment")):
            v = paper_value(paper, f"ch5.t10.{role}.{name}")
            row[label] = np.nan if v is None else v
        for route in ds.dem_route.values.astype(str):
            row[_DEM_LABELS.get(route, route)] = float(c.alpha_dem.sel(dem_route=route))
        for h in ds.mesh.values:
            row[f"FE h={1e6 * h:g} um"] = float(c.alpha_fe.sel(mesh=h))
        fin = float(c.alpha_fe[-1])
        row["FE mesh change"] = float(c.mesh_change)
        row["FE vs text FE"] = fin / row["text FE (ABAQUS)"] - 1
        row["DEM vs FE"] = float(c.err_dem.sel(dem_route="dem"))
        row["FE F_1 (N)"] = float(c.f_first_fe[-1])
        row["DEM F_1 (N)"] = float(c.f_first_dem.sel(dem_route="dem"))
        row["FE F_13 (N)"] = float(c.f_last_fe[-1])
        row["DEM F_13 (N)"] = float(c.f_last_dem.sel(dem_route="dem"))
        row["FE elements"] = int(c.fe_elements[-1])
        row["FE CPU (s)"] = float(c.cpu_time_fe[-1])
        row["DEM CPU (s)"] = float(c.cpu_time_dem.sel(dem_route="dem"))
        row["FE energy error"] = float(c.fe_energy_error[-1])
        out.append(row)
    a = ds.attrs
    i, j = (int(x) for x in ds.sensor.values)
    note = (f"alpha_c = F_{j} / F_{i}: the first-hump maxima (above {a['hump_threshold']:g} "
            f"of each record's maximum) of the contact forces at the film sensors, "
            f"Chapter 5's reading; struck by a {a['striker']}. FE: plane-strain six-node "
            f"triangles of every cylinder (granular.fe_dynamics), the sphere on the 3D "
            f"Hertz law spread over the first cylinder's length, frictionless; FE mesh "
            f"change: between the two finest meshes, relative to the finest. DEM: "
            f"Chapter 5's point masses on Palmgren's line contact, with the text's guide "
            f"friction and without it. vs text FE: the finest FE mesh against the "
            f"text's 3D ABAQUS value. CPU times are this machine's.")
    return write_table(pd.DataFrame(out), stem, note, floatfmt=".4g")


_CS_ROUTES = {"fe": ("FE (plane strain)", "k", "-"),
              "dem_ee": ("point masses, Palmgren with $E_e$ (ch2)", "C2", "--"),
              "dem_mechanics": ("point masses, FE calibration (ch2 mechanics)", "C4", ":")}
#: the text's Fig. 7 ids of each configuration: (F_m, L_s)
_CS_IDS = {"S-W": ("ch2.fm_sw_zeta0.1", "ch2.ls_sw_zeta0.1"),
           "W-S": ("ch2.fm_ws_zeta0.1", "ch2.ls_ws_zeta0.1")}


def _cs_ids(ds: xr.Dataset, name: str) -> tuple[str | None, str | None]:
    """The text's (F_m, L_s) ids of a configuration, where the study is at their zeta."""
    return _CS_IDS.get(name, (None, None)) if float(ds.attrs["zeta"]) == 0.1 else (None, None)


def core_shell(ds: xr.Dataset, stem: str | Path, paper: dict | None = None) -> list[Path]:
    """Fig. 7's chains in FE: per configuration, (top) the contact forces at the region's
    first, middle and last contacts, FE on the finest mesh against both point-mass
    routes, and (middle, bottom) F_m and L_s against the FE's contact element size beside
    the point-mass routes and the text's values.

    Parameters
    ----------
    ds : xarray.Dataset
        The ``core_shell`` study (dims configuration, mesh, dem_route, route, sample,
        contact).
    stem : str or Path
        Output path without suffix.
    paper : dict, optional
        ``{id: {value, pm}}`` of the dissertation (Fig. 7's F_m and L_s).
    """
    confs = ds.configuration.values.astype(str)
    fig, axes = plt.subplots(3, len(confs), figsize=(5.0 * max(len(confs), 1.5), 11.0),
                             squeeze=False)
    lo, hi = (int(x) for x in ds.attrs["region"])
    h = 1e6 * ds.mesh.values
    for k, name in enumerate(confs):
        c = ds.sel(configuration=name)
        ax = axes[0, k]
        t = 1e6 * c.time.values
        for j, ct in enumerate(ds.contact.values):
            for route, (_, _, ls) in _CS_ROUTES.items():
                ax.plot(t, c.force.sel(route=route, contact=ct), color=f"C{j}", ls=ls,
                        lw=1.3 if route == "fe" else 1.0)
        ax.set_xlabel(r"time since impact [$\mu$s]")
        ax.set_ylabel("contact force [N]")
        ax.set_title(f"{name}, $\\zeta$ = {float(ds.attrs['zeta']):g}: {ds.attrs['striker']}",
                     fontsize=9)
        # line style: the route; colour: the contact
        handles = ([Line2D([], [], color="k", ls=ls, label=lab)
                    for lab, _, ls in _CS_ROUTES.values()]
                   + [Line2D([], [], color=f"C{j}", label=f"contact {int(ct)}")
                      for j, ct in enumerate(ds.contact.values)])
        ax.legend(handles=handles, fontsize=6.5, loc="upper center",
                  bbox_to_anchor=(0.5, -0.16), ncol=2)
        fm_id, ls_id = _cs_ids(ds, name)
        for ax, q, ylabel, pid in ((axes[1, k], "F_m", f"$F_m$, contacts {lo}-{hi} [N]", fm_id),
                                   (axes[2, k], "L5", f"$L_s$, contacts {lo}-{hi} "
                                                      f"[diameters]", ls_id)):
            ax.plot(h, c[f"{q}_fe"], "ko-", label="FE (plane strain, raw)")
            ax.plot(h, c[f"{q}_fe_lp"], "k^", mfc="none", ls="none",
                    label=f"FE (low-passed {ds.attrs['lowpass'] / 1e3:g} kHz)")
            for route in ds.dem_route.values.astype(str):
                lab, col, ls = _CS_ROUTES[route]
                ax.axhline(float(c[f"{q}_dem"].sel(dem_route=route)), color=col, ls=ls,
                           label=lab)
            _text_lines(ax, paper, [(pid, "text FE (ABAQUS, its region)", "C3")])
            # every line inside the axes (axhline does not widen them)
            vals = [*c[f"{q}_fe"].values, *c[f"{q}_fe_lp"].values, *c[f"{q}_dem"].values,
                    *([paper_value(paper, pid)] if paper_value(paper, pid) is not None
                      else [])]
            lo_v, hi_v = float(np.nanmin(vals)), float(np.nanmax(vals))
            pad = 0.08 * (hi_v - lo_v) or 0.05 * abs(hi_v) or 1.0
            ax.set_ylim(lo_v - pad, hi_v + pad)
            ax.set_ylabel(ylabel)
            _mesh_axis(ax, h, r"FE contact element size [$\mu$m] (finer to the right)")
            ax.invert_xaxis()
        axes[1, k].get_legend().remove()  # the bottom row's legend names the same lines
    fig.suptitle(f"Fig. 7's core-shell chains: plane-strain FE of every composite cylinder "
                 f"(granular.fe_dynamics)\nagainst Chapter 2's point masses, "
                 f"{int(ds.attrs['count'])} particles on a rigid wall", fontsize=10)
    fig.tight_layout()
    return save(fig, stem)


def core_shell_table(ds: xr.Dataset, stem: str | Path, paper: dict | None = None
                     ) -> pd.DataFrame:
    """Fig. 7's F_m, L_s and the speed: the text's beside the FE at each mesh and both
    point-mass routes, with the FE's mesh change and cost and each route's model error.
    Parameters as :func:`core_shell`; returns the table (also ``stem.csv``, ``stem.md``)."""
    out = []
    units = {"F_m": "N", "L5": "diameters", "V": "m/s"}
    for name in ds.configuration.values.astype(str):
        c = ds.sel(configuration=name)
        ids = dict(zip(("F_m", "L5"), _cs_ids(ds, name), strict=True))
        for q in MEASURES_CS:
            row = {"configuration": name, "quantity": f"{'L_s' if q == 'L5' else q} "
                                                      f"({units[q]})"}
            v = paper_value(paper, ids.get(q))
            row["text FE (ABAQUS)"] = np.nan if v is None else v
            for hh in ds.mesh.values:
                row[f"FE h={1e6 * hh:g} um"] = float(c[f"{q}_fe"].sel(mesh=hh))
            row["FE low-passed, finest"] = float(c[f"{q}_fe_lp"][-1])
            row["FE mesh change"] = float(c[f"{q}_mesh_change"])
            for route in ds.dem_route.values.astype(str):
                row[route] = float(c[f"{q}_dem"].sel(dem_route=route))
                row[f"{route} vs FE"] = float(c[f"{q}_err_dem"].sel(dem_route=route))
            row["FE CPU (s)"] = float(c.cpu_time_fe[-1])
            for route in ds.dem_route.values.astype(str):
                row[f"{route} CPU (s)"] = float(c.cpu_time_dem.sel(dem_route=route))
            row["FE energy error"] = float(c.fe_energy_error[-1])
            out.append(row)
    a = ds.attrs
    lo, hi = (int(x) for x in a["region"])
    note = (f"{int(a['count'])} core-shell cylinders at zeta = {a['zeta']:g} on a rigid wall, "
            f"struck by a {a['striker']}; every route read alike over contacts {lo}-{hi}: "
            f"F_m the mean first-hump peak (above {a['hump_threshold']:g} of each record's "
            f"maximum), L_s the mean 5 % width (leading half, doubled) times the local "
            f"speed, V from the first-hump peaks of contacts {lo} and {hi}. FE: "
            f"plane-strain six-node triangles of every cylinder, core and shell tied "
            f"(granular.fe_dynamics), frictionless, no guide; FE mesh change: between the "
            f"two finest meshes, relative to the finest. dem_ee: Palmgren's law with the "
            f"Eq. 26/27 modulus (ch2's route); dem_mechanics: the particle's plane-strain "
            f"FE calibration (ch2's route mechanics); vs FE: (route - FE) / FE on the "
            f"finest mesh. The text's values are read over its own (unstated) region of a "
            f"longer chain. CPU times are this machine's.")
    return write_table(pd.DataFrame(out), stem, note, floatfmt=".4g")


def _by_scene(datasets: tuple[xr.Dataset, ...], name: str) -> xr.Dataset | None:
    """The dataset among ``datasets`` written by the study ``fe_dynamics <name>``."""
    for d in datasets:
        if d.attrs.get("scene_name") == f"fe_dynamics {name}":
            return d
    return None


def values(*datasets: xr.Dataset, t3: dict | None = None) -> dict:
    """Routes ``@fe`` (the PTFE sphere, the text's impactor) and ``@fe_tube_impactor`` of
    the text's mu(16) ids (sec. 4.1.3.1, Table 7's R/t = 20 at 1 m/s): the low-passed
    F_16 / F_1 of the FE, where the dataset is the text's chain (the full set); none
    for a shorter chain, whose F_N / F_1 is another quantity. With the ``thickness``
    study (``thick``) of that chain at 1 m/s, Table 7's other R/t by the route ``@fe``
    (run maxima) and every R/t by ``@fe_incident`` (the incident peaks before the pulse
    is at the wall, where they do not overlap its reflection). With the ``spheres`` study,
    Table 3's numerical speeds by the route ``@fe`` (the ids ``t3`` names: ``{case:
    {role: id}}``, config/ch3.yaml), and with the ``table10`` study Table 10's simulated
    ratios, and with the ``core_shell`` study Fig. 7's F_m and L_s (zeta = 0.1), each
    from the finest mesh where it is within :data:`MESH_TOLERANCE` of the next coarser
    one. The datasets are told apart by their studies' names."""
    from granular.figures.ch4_hc import MU16_KEYS

    out: dict = {}
    sph = _by_scene(datasets, "spheres")
    if sph is not None:
        per = sph.mesh.values
        for case in sph.case.values.astype(str):
            c = sph.sel(case=case)
            note = (f"axisymmetric FE of every sphere (granular.fe_dynamics), "
                    f"{int(sph.attrs['count'])} spheres, contact elements of a/{per[-1]:g} "
                    f"= {1e6 * float(c.fe_h_contact[-1]):.3g} um")
            if per.size > 1:
                note += f", {float(c.mesh_change):+.2%} from a/{per[-2]:g}"
            pid = _t3_id(t3 or {}, case, "V_fe")
            if pid is None or not abs(float(c.mesh_change)) <= MESH_TOLERANCE:
                continue
            out[f"{pid}@fe"] = {
                "value": float(c.V_fe[-1]),
                "note": f"{note}; the Hertz DEM on the same chain: {float(c.V_dem):.5g} m/s"}
    t10 = _by_scene(datasets, "table10")
    if t10 is not None:
        for name in t10.configuration.values.astype(str):
            c = t10.sel(configuration=name)
            hs = 1e6 * t10.mesh.values
            note = (f"plane-strain FE of every cylinder (granular.fe_dynamics), frictionless,"
                    f" contact elements of {hs[-1]:g} um")
            if hs.size > 1:
                note += f", {float(c.mesh_change):+.2%} from {hs[-2]:g} um"
            if not abs(float(c.mesh_change)) <= MESH_TOLERANCE:
                continue
            out[f"ch5.t10.sim.{name}@fe"] = {
                "value": float(c.alpha_fe[-1]),
                "note": (f"{note}; F_13/F_1 of the first humps; Chapter 5's DEM on the "
                         f"same chain: {float(c.alpha_dem.sel(dem_route='dem')):.4g}")}
    cs = _by_scene(datasets, "core_shell")
    if cs is not None:
        hs = 1e6 * cs.mesh.values
        lo, hi = (int(x) for x in cs.attrs["region"])
        for name in cs.configuration.values.astype(str):
            c = cs.sel(configuration=name)
            for q, pid in zip(("F_m", "L5"), _cs_ids(cs, name), strict=True):
                change = float(c[f"{q}_mesh_change"])
                if pid is None or not abs(change) <= MESH_TOLERANCE:
                    continue
                note = (f"plane-strain FE of every core-shell cylinder (granular."
                        f"fe_dynamics), {int(cs.attrs['count'])} particles, contacts "
                        f"{lo}-{hi}, contact elements of {hs[-1]:g} um")
                if hs.size > 1:
                    note += f", {change:+.2%} from {hs[-2]:g} um"
                routes = ", ".join(f"{r} {float(c[f'{q}_dem'].sel(dem_route=r)):.4g}"
                                   for r in cs.dem_route.values.astype(str))
                out[f"{pid}@fe"] = {"value": float(c[f"{q}_fe"][-1]),
                                    "note": f"{note}; point masses on the same chain: "
                                            f"{routes}"}
    ds = _by_scene(datasets, "chain")
    if ds is None or not _is_mu16(ds):
        return out
    thick = _by_scene(datasets, "thickness")
    fc = ds.attrs["lowpass"] / 1e3
    if thick is not None and (int(thick.attrs["count"]), int(thick.attrs["probe"]),
                              float(thick.attrs["velocity"])) == (20, 16, 1.0):
        for r in _thickness_rows(ds, thick):
            base = (f"plane-strain FE of every body (granular.fe_dynamics), PTFE sphere "
                    f"impactor, {r['n_through']} elements through the wall; F_16/F_1 of the "
                    f"forces low-passed at {fc:g} kHz")
            if r["r_over_t"] != float(ds.attrs["r_over_t"]):  # the chain's own: below
                out[f"ch4.t7.rt{r['r_over_t']:g}@fe"] = {
                    "value": r["fe"],
                    "note": (f"{base}, run maxima (raw {r['fe_raw']:.4g}); point masses on "
                             f"the tabulated calibration, the same reading: "
                             f"{r['tabulated']:.4g}")}
            if np.isfinite(r["fe_incident"]):  # none where incident and reflection overlap
                out[f"ch4.t7.rt{r['r_over_t']:g}@fe_incident"] = {
                    "value": r["fe_incident"],
                    "note": (f"{base}, the largest values before tube 20's force peaks "
                             f"(before the wall's reflection); point masses on the "
                             f"tabulated calibration, the same reading: "
                             f"{r['tabulated_incident']:.4g}")}
    for imp, route in (("sphere", "fe"), ("tube", "fe_tube_impactor")):
        for x in ds.velocity.values.astype(float):
            key = MU16_KEYS.get(float(x))
            if key is None:
                continue
            sel = ds.sel(velocity=x, impactor=imp)
            val = float(sel.ratio_lp.sel(route="fe"))
            note = (f"plane-strain FE of every body (granular.fe_dynamics), "
                    f"{IMPACTOR_LABELS[imp]}, {int(sel.n_through)} elements through the "
                    f"wall; F_16/F_1 of the peaks low-passed at {fc:g} kHz (raw "
                    f"{float(sel.ratio_raw.sel(route='fe')):.4g}); point masses on the "
                    f"tabulated calibration: {float(sel.ratio_lp.sel(route='tabulated')):.4g}")
            out[f"ch4.mu16.{key}@{route}"] = {"value": val, "note": note}
            if key == "v1":
                out[f"ch4.t7.rt20@{route}"] = {"value": val, "note": note}
    return out
