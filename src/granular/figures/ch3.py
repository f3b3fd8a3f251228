"""Chapter 3 figures and tables (Zhang Tables 3-5, Figs. 16, 18, 20, 22, 56, 57, 59, 60).

Figure functions only read datasets of :mod:`granular.studies.ch3` (and draw theory
curves from :mod:`granular.physics.equivalence`); they never simulate.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_label, plt, save, write_table
from granular.physics import equivalence as eq

__all__ = ["table3", "table4", "table5", "table_groups", "fig16", "fig18", "fig20", "fig22",
           "fig56", "fig57", "fig59", "fig60", "values"]

_PRETTY = {
    "steel_t2": "stainless steel", "aluminum_t2": "aluminum", "brass_t2": "brass",
    "nylon_t2": "nylon", "delrin_ch3": "Delrin", "glass_ch3": "glass", "zinc_ch3": "zinc",
    "pmma_ch3": "PMMA", "pp_ch3": "PP", "abs_ch3": "ABS", "titanium_ch3": "titanium",
    "nickel_ch3": "nickel", "magnesium_ch3": "magnesium",
}


def _name(material: str) -> str:
    return _PRETTY.get(str(material), str(material))


def _refs(sensor: xr.Dataset, paper: dict | None = None) -> dict:
    """``{case: {role: [{id, value, pm}]}}``: the paper ids the sensor study names per
    case, with their values from ``paper`` (``{id: {value, pm}}`` of
    config/paper_values.yaml, given by the table rules) where one is given."""
    refs = json.loads(sensor.attrs.get("paper_refs", "{}"))
    if paper is None:
        return refs
    for roles in refs.values():
        for entries in roles.values():
            for e in entries:
                if e["id"] not in paper:
                    raise KeyError(f"{e['id']!r} (config/ch3.yaml sensor.cases[].paper) is "
                                   "not a ch3 id of config/paper_values.yaml")
                e.update(value=paper[e["id"]].get("value"), pm=paper[e["id"]].get("pm"))
    return refs


def _ref(refs: dict, case: str, role: str) -> dict | None:
    lst = refs.get(case, {}).get(role)
    if not lst or lst[0].get("value") is None:
        return None
    return lst[0]


def _pct(a: float, b: float | None) -> float:
    return float("nan") if b is None else 100.0 * (a / b - 1.0)




def _case(sensor: xr.Dataset, case: str) -> xr.Dataset:
    return sensor.sel(case=case)


# ----------------------------------------------------------------------------- tables
def table3(sensor: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Table 3: wave speeds, theory and DEM beside the dissertation's FE and experiment.

    Rows are the cases of the sensor study that carry a ``V_theory`` paper reference.
    Differences are relative to the DEM speed's reference column, in %.
    """
    refs = _refs(sensor, paper)
    rows = []
    for case in sensor.case.values:
        th = _ref(refs, str(case), "V_theory")
        if th is None:
            continue
        s = _case(sensor, case)
        fe = _ref(refs, str(case), "V_fe")
        ex = _ref(refs, str(case), "V_exp")
        V, Vt = float(s.V_dem), float(s.V_theory)
        rows.append({
            "chain": f"{_name(s.material.item())} 2R = {1e3 * float(s.diameter):g} mm, "
                     f"v_i = {float(s.striker_velocity):g} m/s",
            "V theory, this route (m/s)": Vt,
            "V theory, Zhang (m/s)": th["value"],
            "theory diff (%)": _pct(Vt, th["value"]),
            "V DEM (m/s)": V,
            "DEM vs own theory (%)": _pct(V, Vt),
            "V FE, Zhang (m/s)": None if fe is None else fe["value"],
            "DEM vs FE (%)": _pct(V, None if fe is None else fe["value"]),
            "V exp, Zhang (m/s)": None if ex is None else ex["value"],
            "exp ± (m/s)": None if ex is None else ex["pm"],
            "DEM vs exp (%)": _pct(V, None if ex is None else ex["value"]),
            "FE vs Zhang theory (%)": _pct(fe["value"], th["value"]) if fe else float("nan"),
        })
    note = ("Theory route: v_m = (2 sqrt(10)/9) v_i (Eqs. 39-42), V_s = (16/25)^(1/5) "
            "c^(4/5) v_m^(1/5) (Eq. 37) with c^2 = 2E/(pi rho (1 - nu^2)) (Eq. 5). DEM: "
            "N = 20 Hertz spheres, identical striker, rigid wall; V = 10R / (t_10 - t_5) "
            "from the maxima of the sensor-particle force (F_left + F_right)/2 (App. D).")
    return write_table(pd.DataFrame(rows), stem, note)


def table4(sensor: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Table 4: DEM v_m and peak interval dT beside the experiment (brass and steel)."""
    refs = _refs(sensor, paper)
    j = int(np.atleast_1d(sensor.attrs["sensors"])[-1])
    rows = []
    for case in sensor.case.values:
        vm_ref = _ref(refs, str(case), "v_m_exp")
        dt_ref = _ref(refs, str(case), "dT_exp")
        if vm_ref is None and dt_ref is None:
            continue
        s = _case(sensor, case)
        vm = float(s.v_m_dem.sel(sensor=j))
        vmi = (float(s.v_m_instrument.sel(sensor=j)) if "v_m_instrument" in s
               else None)
        dT = float(s.dT_dem)
        rows.append({
            "chain": f"{_name(s.material.item())} 2R = {1e3 * float(s.diameter):g} mm",
            "v_i (m/s)": float(s.striker_velocity),
            "v_m DEM, particle 10 (m/s)": vm,
            "v_m theory Eq. 42 (m/s)": float(s.v_m_theory),
            "v_m exp (m/s)": None if vm_ref is None else vm_ref["value"],
            "v_m exp ±": None if vm_ref is None else vm_ref["pm"],
            "v_m DEM vs exp (%)": _pct(vm, None if vm_ref is None else vm_ref["value"]),
            "v_m DEM as measured, App. D (m/s)": vmi,
            "as measured vs exp (%)": _pct(vmi, None if vm_ref is None else vm_ref["value"]),
            "dT DEM (ms)": 1e3 * dT,
            "dT exp (ms)": None if dt_ref is None else 1e3 * dt_ref["value"],
            "dT exp ± (ms)": None if dt_ref is None else 1e3 * dt_ref["pm"],
            "dT DEM vs exp (%)": _pct(dT, None if dt_ref is None else dt_ref["value"]),
        })
    alpha = sensor.attrs.get("alpha_instrument")
    note = ("DEM v_m: first-hump maximum velocity of sensor particle 10; dT: interval "
            "between the sensor-particle force maxima of particles 5 and 10. The "
            "experiment infers v_m from the sensor force through App. D; the DEM reads "
            "it directly, and 'as measured' applies the experiment's route to the DEM: "
            "peak sensor-particle force x alpha"
            + (f" = {float(alpha):.4f} (the pipeline's mean, text 1.35)" if alpha else "")
            + ", then v_m from the solitary-wave relations (granular.measures.instrument).")
    return write_table(pd.DataFrame(rows), stem, note)


def table5(sensor: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Table 5: DEM phase speeds of the restricted pair (steel, aluminum) beside experiment."""
    refs = _refs(sensor, paper)
    rows = []
    for case in sensor.case.values:
        ex = refs.get(str(case), {}).get("V_exp", [])
        t5 = [e for e in ex if e["id"].startswith("ch3.t5.") and e["value"] is not None]
        if not t5:
            continue
        s = _case(sensor, case)
        V = float(s.V_dem)
        rows.append({
            "chain": f"{_name(s.material.item())} 2R = {1e3 * float(s.diameter):g} mm",
            "v_i (m/s)": float(s.striker_velocity),
            "V DEM (m/s)": V,
            "V theory (m/s)": float(s.V_theory),
            "V exp (m/s)": t5[0]["value"], "exp ± (m/s)": t5[0]["pm"],
            "DEM vs exp (%)": _pct(V, t5[0]["value"]),
        })
    return write_table(pd.DataFrame(rows), stem,
                        "DEM speed: 10R / (t_10 - t_5) from sensor-particle force maxima.")


def table_groups(groups: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """Equivalence errors of the eight groups, at Zhang's diameters and the beta rule's."""
    rows = []
    for g in groups.group.values:
        s = groups.sel(group=g)
        pa, pr = s.sel(variant="paper"), s.sel(variant="beta_rule")
        rows.append({
            "group": str(g), "kind": str(s.kind.item()),
            "a": f"{_name(s.material.sel(system='a').item())} "
                 f"{1e3 * float(pa.diameter.sel(system='a')):.4g} mm",
            "b": _name(s.material.sel(system="b").item()),
            "D_b Zhang (mm)": 1e3 * float(pa.diameter.sel(system="b")),
            "D_b beta rule (mm)": 1e3 * float(pr.diameter.sel(system="b")),
            "beta_b/beta_a - 1 (Zhang D)": float(pa.rel_dbeta),
            "c_b/c_a - 1": float(s.rel_dc),
            "error first pass (Zhang D)": float(pa.error_first),
            "error whole run (Zhang D)": float(pa.error_full),
            "error whole run (beta rule)": float(pr.error_full),
            "V_b/V_a - 1 DEM (Zhang D)": float(pa.V_dem.sel(system="b") / pa.V_dem.sel(
                system="a") - 1),
            "L_b/L_a - 1 DEM (Zhang D)": float(pa.width_dem.sel(system="b") / pa.width_dem.sel(
                system="a") - 1),
        })
    note = ("Equivalence error = max |v_a - v_b| / v_m over all particles and the samples "
            "of one common time step (first pass: until the wave's maximum reaches the "
            "last particle; whole run: including the return pass). 'beta rule': "
            "D_b = D_a (c_b / c_a)^(4/5), equal beta of Eq. 28. Materials: "
            "config/materials.yaml (the dissertation does not state the constants of its "
            "pairings).")
    return write_table(pd.DataFrame(rows), stem, note)


# ----------------------------------------------------------------------------- Fig. 16
def fig16(sensor: xr.Dataset, stem: str | Path, paper: dict | None = None) -> None:
    """Fig. 16 (simulation half): sensor-particle force of particles 5 and 10, with the
    dissertation's speeds from ``paper`` (see :func:`_refs`)."""
    refs = _refs(sensor, paper)
    cases = [str(c) for c in sensor.case.values if _ref(refs, str(c), "V_theory")]
    fig, axs = plt.subplots(1, len(cases), figsize=(4.6 * len(cases), 3.3),
                            constrained_layout=True, squeeze=False)
    for ax, case, lab in zip(axs[0], cases, "abcdef", strict=False):
        s = _case(sensor, case)
        t = 1e3 * s.time.values
        for k, p in enumerate(s.sensor.values):
            ax.plot(t, s.particle_force.sel(sensor=p), color=f"C{k}",
                    label=f"particle {int(p)} (group {'AB'[k]})")
            ax.plot(1e3 * float(s.t_peak.sel(sensor=p)),
                    float(s.peak_particle_force.sel(sensor=p)), "v", color=f"C{k}")
        ex = _ref(refs, case, "V_exp")
        txt = f"DEM V = {float(s.V_dem):.1f} m/s\ntheory {float(s.V_theory):.1f} m/s"
        fe = _ref(refs, case, "V_fe")
        if fe:
            txt += f"\nFE (Zhang) {fe['value']:.2f} m/s"
        if ex:
            txt += f"\nexp. (Zhang) {ex['value']:.2f} ± {ex['pm']:.2f} m/s"
        ax.text(0.97, 0.97, txt, transform=ax.transAxes, ha="right", va="top", fontsize=8)
        ax.set(xlabel="time (ms)", ylabel="sensor-particle force (N)",
               title=f"{_name(s.material.item())}, 2R = {1e3 * float(s.diameter):g} mm, "
                     f"v_i = {float(s.striker_velocity):g} m/s")
        valid = np.isfinite(t)
        ax.set_xlim(0, float(np.nanmax(t[valid])))
        ax.legend(loc="center right", fontsize=8)
        panel_label(ax, f"({lab})")
    save(fig, stem)


# ----------------------------------------------------------------------------- Fig. 56
def fig56(sensor: xr.Dataset, stem: str | Path) -> None:
    """App. D, Fig. 56: contact forces beside the sensor-particle average, and alpha."""
    case = str(sensor.case.values[0])
    s = _case(sensor, case)
    p = int(s.sensor.values[-1])
    fig, axs = plt.subplots(1, 2, figsize=(9.4, 3.3), constrained_layout=True,
                            gridspec_kw={"width_ratios": [1.5, 1]})
    t = 1e3 * s.time.values
    axs[0].plot(t, s.force_left.sel(sensor=p), "-", label=f"contact {p - 1}|{p}")
    axs[0].plot(t, s.force_right.sel(sensor=p), "-", label=f"contact {p}|{p + 1}")
    axs[0].plot(t, s.particle_force.sel(sensor=p), ":", color="k",
                label=f"particle {p}: (F_left + F_right)/2")
    a = float(s.alpha.sel(sensor=p))
    axs[0].set(xlabel="time (ms)", ylabel="force (N)",
               title=f"{_name(s.material.item())} 2R = {1e3 * float(s.diameter):g} mm, "
                     f"v_i = {float(s.striker_velocity):g} m/s")
    tp = float(s.t_peak.sel(sensor=p))
    w = 4 * float(s.diameter) / float(s.V_dem)
    axs[0].set_xlim(1e3 * (tp - w), 1e3 * (tp + w))
    axs[0].legend(loc="upper right", fontsize=8)
    axs[0].text(0.02, 0.80, f"alpha = {a:.3f}\n(Zhang FE: 1.35)", transform=axs[0].transAxes,
                fontsize=9)
    x = np.arange(sensor.case.size)
    for k, pp in enumerate(sensor.sensor.values):
        axs[1].plot(x, sensor.alpha.sel(sensor=pp), "os"[k], label=f"particle {int(pp)}")
    axs[1].axhline(1.35, color="0.5", ls="--", label="Zhang, App. D")
    axs[1].set_xticks(x, [str(c) for c in sensor.case.values], rotation=60, fontsize=7)
    axs[1].set(ylabel=r"$\alpha$ = max contact / max particle force", ylim=(1.3, 1.46))
    axs[1].legend(loc="lower right", fontsize=8)
    for ax, lab in zip(axs, "ab", strict=True):
        panel_label(ax, f"({lab})")
    save(fig, stem)


# ----------------------------------------------------------------------------- Fig. 18
def fig18(groups: xr.Dataset, sensor: xr.Dataset, stem: str | Path) -> None:
    """Mechanism maps: (a) V_s/c against R/(v_m tau) with lines of equal beta;
    (b) the instructive map, log10 beta over diameter and c, generalized pairs circled."""
    v_m = float(groups.attrs["v_m_theory"])
    tau = float(groups.attrs["unit_time"])
    paper = groups.sel(variant="paper")
    fig, axs = plt.subplots(1, 2, figsize=(11.0, 4.4), constrained_layout=True)
    ax = axs[0]
    betas = paper.beta.values.ravel()
    lo, hi = np.log10(np.nanmin(betas)) - 0.5, np.log10(np.nanmax(betas)) + 0.5
    Rb = np.logspace(np.log10(1.0e-3 / (v_m * tau)), np.log10(0.1 / (v_m * tau)), 200)
    for lb in np.arange(np.floor(lo), np.ceil(hi) + 0.01, 1.0):
        ax.loglog(Rb, eq.beta_line(10**lb, Rb, v_m, tau), color="0.8", lw=0.8, zorder=0)
        ax.text(Rb[-1], eq.beta_line(10**lb, Rb[-1:], v_m, tau)[0],
                rf" $10^{{{int(lb)}}}$", fontsize=7, va="center", color="0.4")
    for k, g in enumerate(paper.group.values):
        s = paper.sel(group=g)
        col = f"C{k}"
        mk = "o" if s.kind.item() == "generalized" else "s"
        xs, ys = s.R_bar.values, s.V_bar.values
        b = float(s.beta.sel(system="a"))
        ax.loglog(Rb, eq.beta_line(b, Rb, v_m, tau), color=col, lw=0.7, ls="--")
        ax.loglog(xs, ys, mk, color=col, mfc="none" if mk == "s" else col, ms=6,
                  label=f"{g}: {_name(s.material.sel(system='a').item())} & "
                        f"{_name(s.material.sel(system='b').item())}")
        ax.loglog(xs, s.V_bar_dem.values, "x", color=col, ms=5)
    ax.set(xlabel=r"normalized radius $R/(v_m\tau)$, $\tau$ = "
                  f"{tau:g} s, v_i = {float(groups.attrs['striker_velocity']):g} m/s",
           ylabel=r"normalized speed $V_s/c$ (Eq. 37)")
    ax.legend(loc="lower left", fontsize=6.5, ncol=2,
              title="filled o generalized, open s restricted; x DEM; dashed: their beta",
              title_fontsize=6.5)
    ax.text(0.99, 0.99, r"grey: lines of equal $\beta$ (m$^{-1/2}$ s$^{-2}$)",
            transform=ax.transAxes, ha="right", va="top", fontsize=7)
    # (b) instructive map
    ax = axs[1]
    D = np.logspace(np.log10(3e-3), np.log10(0.2), 220)
    c = np.logspace(np.log10(900.0), np.log10(5000.0), 200)
    DD, CC = np.meshgrid(D, c)
    B = np.log10(CC**2 * (0.5 * DD) ** -2.5 / (4 * np.sqrt(2.0)))
    cf = ax.contourf(DD * 1e3, CC, B, levels=24, cmap="viridis")
    fig.colorbar(cf, ax=ax, label=r"$\log_{10}\beta$ (m$^{-1/2}$ s$^{-2}$)")
    mats = {}
    for g in groups.group.values:
        for sname in ("a", "b"):
            mats[str(groups.material.sel(group=g, system=sname).item())] = float(
                groups.c.sel(group=g, system=sname))
    # materials whose c lie within 4 % share one label (the metals crowd near 4200 m/s)
    clusters: list[list[tuple[str, float]]] = []
    for m, cm in sorted(mats.items(), key=lambda kv: kv[1]):
        ax.axhline(cm, color="w", lw=0.5, alpha=0.7)
        if clusters and cm / clusters[-1][0][1] < 1.04:
            clusters[-1].append((m, cm))
        else:
            clusters.append([(m, cm)])
    for cl in clusters:
        ax.text(D[0] * 1e3 * 1.05, cl[0][1], " / ".join(_name(m) for m, _ in cl), color="w",
                fontsize=6.5, va="bottom")
    gen = paper.where(paper.kind == "generalized", drop=True)
    for g in gen.group.values:
        s = gen.sel(group=g)
        b = float(s.beta.sel(system="a"))
        ax.contour(DD * 1e3, CC, B, levels=[np.log10(b)], colors="w", linewidths=0.8,
                   linestyles="--")
        x = 1e3 * s.diameter.values
        y = s.c.values
        ax.plot(x, y, "o", mfc="none", mec="r", ms=9, mew=1.5)
        rule = 1e3 * float(groups.sel(group=g, variant="beta_rule").diameter.sel(system="b"))
        ax.plot(rule, y[1], "+", color="r", ms=8)
        ax.annotate(str(g), (x[0], y[0]), textcoords="offset points", xytext=(6, 4),
                    color="r", fontsize=8)
    for case in sensor.case.values:
        s = sensor.sel(case=case)
        ax.plot(1e3 * float(s.diameter), float(s.c), "^", color="orange", ms=5)
    ax.set(xscale="log", yscale="log", xlabel="sphere diameter 2R (mm)",
           ylabel=r"$c = [2E/(\pi\rho(1-\nu^2))]^{1/2}$ (m/s)")
    ax.set_title("o: generalized groups at Zhang's diameters; +: beta-rule diameter of b;\n"
                 "dashed: their equal-beta lines; triangles: Table 2 chains", fontsize=8)
    for a_, lab in zip(axs, "ab", strict=True):
        panel_label(a_, f"({lab})")
    save(fig, stem)


# ----------------------------------------------------------------------------- Figs. 20/22
def _group_panels(groups: xr.Dataset, kind: str, stem: str | Path,
                  particles: tuple[int, ...] = (1, 4, 7, 10)) -> None:
    sel = [g for g in groups.group.values if groups.kind.sel(group=g).item() == kind]
    fig, axs = plt.subplots(2, 2, figsize=(9.6, 6.4), constrained_layout=True)
    for ax, g, lab in zip(axs.ravel(), sel, "abcd", strict=False):
        s = groups.sel(group=g, variant="paper")
        t = 1e3 * s.time.values
        # first pass only: until the returning wave would mix in (the wall is at the end)
        n = int(groups.attrs["n_particles"])
        t_end = 1e3 * 1.4 * (n + 1) * float(s.diameter.sel(system="a")) / float(
            s.V_dem.sel(system="a"))
        for k, p in enumerate(particles):
            ax.plot(t, s.velocity.sel(system="a", particle=p), "-", color=f"C{k}",
                    label=f"p{p}")
            ax.plot(t, s.velocity.sel(system="b", particle=p), "--", color=f"C{k}")
        ma, mb = (_name(s.material.sel(system=x).item()) for x in ("a", "b"))
        da, db = (1e3 * float(s.diameter.sel(system=x)) for x in ("a", "b"))
        rule = groups.sel(group=g, variant="beta_rule")
        ax.set_title(f"{g}: {ma} {da:.4g} mm (solid) & {mb} {db:.4g} mm (dashed)", fontsize=9)
        ax.text(0.99, 0.97,
                f"error (Zhang D): {float(s.error_first):.3f} first pass\n"
                f"beta rule D_b = {1e3 * float(rule.diameter.sel(system='b')):.4g} mm: "
                f"{float(rule.error_full):.1e}",
                transform=ax.transAxes, ha="right", va="top", fontsize=7.5)
        ax.set(xlabel="time (ms)", ylabel="particle velocity (m/s)", xlim=(0, t_end))
        ax.legend(loc="lower left", fontsize=7, title="particle", title_fontsize=7, ncol=2)
        panel_label(ax, f"({lab})")
    save(fig, stem)


def fig20(groups: xr.Dataset, stem: str | Path) -> None:
    """Fig. 20: particle velocity-time of the four generalized groups (first pass)."""
    _group_panels(groups, "generalized", stem)


def fig22(groups: xr.Dataset, stem: str | Path) -> None:
    """Fig. 22: particle velocity-time of the four restricted groups (first pass)."""
    _group_panels(groups, "restricted", stem)


def fig60(groups: xr.Dataset, stem: str | Path, pairs: tuple[str, str] = ("g1", "r3"),
          particles: tuple[int, ...] = (2, 6, 10)) -> None:
    """App. F, Fig. 60: the return pass in a generalized and a restricted pair."""
    fig, axs = plt.subplots(1, 2, figsize=(10.0, 3.6), constrained_layout=True)
    for ax, g, lab in zip(axs, pairs, "ab", strict=True):
        for vi, variant in enumerate(("paper", "beta_rule")):
            s = groups.sel(group=g, variant=variant)
            if variant == "beta_rule" and s.kind.item() == "restricted":
                continue
            t = 1e3 * s.time.values
            for k, p in enumerate(particles):
                if variant == "paper":
                    ax.plot(t, s.velocity.sel(system="a", particle=p), "-", color=f"C{k}",
                            label=f"p{p}")
                ax.plot(t, s.velocity.sel(system="b", particle=p), "--" if vi == 0 else ":",
                        color=f"C{k}")
        s = groups.sel(group=g, variant="paper")
        ma, mb = (_name(s.material.sel(system=x).item()) for x in ("a", "b"))
        da, db = (1e3 * float(s.diameter.sel(system=x)) for x in ("a", "b"))
        r = groups.sel(group=g, variant="beta_rule")
        ax.set_title(f"{ma} {da:.4g} mm (solid) & {mb} {db:.4g} mm (dashed)"
                     + ("\ndotted: b at beta-rule D = "
                        f"{1e3 * float(r.diameter.sel(system='b')):.4g} mm, on top of solid"
                        if s.kind.item() == "generalized" else ""), fontsize=8.5)
        ax.text(0.01, 0.03, f"whole-run error: {float(s.error_full):.3f} (Zhang D), "
                            f"{float(r.error_full):.1e} (beta rule)",
                transform=ax.transAxes, fontsize=7.5)
        ax.set(xlabel="time (ms)", ylabel="particle velocity (m/s)")
        ax.legend(loc="upper right", fontsize=7)
        panel_label(ax, f"({lab})")
    save(fig, stem)


# ----------------------------------------------------------------------------- App. E
def _decay_fig(decay: xr.Dataset, case: str, label: str, stem: str | Path) -> None:
    fig, ax = plt.subplots(figsize=(6.0, 3.6), constrained_layout=True)
    t = 1e3 * decay.time.values
    for k, c in enumerate(decay.contact.values):
        grp = "AB"[k] if k < 2 else str(k)
        ax.plot(t, decay.contact_force.sel(case="ideal", contact=c), "-", color=f"C{k}",
                label=f"group {grp}: contact {int(c)}|{int(c) + 1}, ideal")
        r = float(decay.peak_ratio.sel(case=case, contact=c))
        ax.plot(t, decay.contact_force.sel(case=case, contact=c), "--", color=f"C{k}",
                label=f"... {label} (peak x {r:.4f})")
    ax.set(xlabel="time (ms)", ylabel="contact force (N)",
           title=f"{_name(decay.attrs['material'])} 2R = {1e3 * decay.attrs['diameter']:g} mm,"
                 f" N = 20, v_i = {decay.attrs['striker_velocity']:g} m/s")
    ax.legend(loc="upper right", fontsize=7.5)
    save(fig, stem)


def fig57(decay: xr.Dataset, stem: str | Path) -> None:
    """App. E, Fig. 57: a 0.1 mm gap between particles 11 and 12."""
    _decay_fig(decay, "gap", f"{1e3 * decay.attrs['gap_size']:g} mm gap after particle "
                             f"{decay.attrs['gap_after']}", stem)


def fig59(decay: xr.Dataset, stem: str | Path) -> None:
    """App. E, Fig. 59: guide friction f = 0.3 against the frictionless chain."""
    _decay_fig(decay, "friction", f"friction f = {decay.attrs['friction_coefficient']:g}",
               stem)


# ----------------------------------------------------------------------------- values
def values(sensor: xr.Dataset, groups: xr.Dataset, decay: xr.Dataset) -> dict:
    """Pipeline values for the paper-vs-pipeline table (all ch3 ids)."""
    out: dict = {}
    refs = _refs(sensor)
    j = int(np.atleast_1d(sensor.attrs["sensors"])[-1])
    for case, roles in refs.items():
        s = sensor.sel(case=case)
        for role, entries in roles.items():
            for e in entries:
                if role == "V_theory":
                    val = float(s.V_theory)
                    note = ("theory route Eq. 42 (v_m = 0.7027 v_i) then Eq. 37 with c of "
                            "Eq. 5")
                elif role in ("V_fe", "V_exp"):
                    val = float(s.V_dem)
                    src = "FE (ABAQUS)" if role == "V_fe" else "experiment"
                    note = (f"this pipeline's DEM speed for the quantity Zhang gives from "
                            f"{src}: 10R/(t_10 - t_5) from sensor-particle force maxima, "
                            f"N = 20, identical striker, rigid wall")
                elif role == "v_m_exp":
                    val = float(s.v_m_dem.sel(sensor=j))
                    note = (f"DEM maximum velocity of particle {j} (the experiment infers "
                            "v_m from its sensor force, App. D)")
                else:
                    val = float(s.dT_dem)
                    note = "DEM interval between the sensor-particle force maxima of 5 and 10"
                out[e["id"]] = {"value": val, "note": note}
                # the other reading of the first peak: each hump's first local maximum
                other = {"V_fe": "V_dem_first_max", "V_exp": "V_dem_first_max",
                         "dT_exp": "dT_dem_first_max"}.get(role)
                if role == "v_m_exp" and "v_m_dem_first_max" in s:
                    x = float(s.v_m_dem_first_max.sel(sensor=j))
                elif other is not None and other in s:
                    x = float(s[other])
                else:
                    continue
                out[f"{e['id']}@first_max"] = {
                    "value": x, "note": note + "; each hump's first local maximum instead "
                                               "of its maximum above the threshold"}
    g1 = groups.sel(group="g1")
    out["ch3.gen.brass_diameter"] = {
        "value": float(g1.sel(variant="beta_rule").diameter.sel(system="b")),
        "note": "equal beta of Eq. 28 with the Table 2 constants of steel and brass "
                "(D = D_ref (c/c_ref)^(4/5)); whole-run equivalence error at Zhang's "
                f"14.8 mm: {float(g1.sel(variant='paper').error_full):.3f}",
    }
    a = sensor.alpha.sel(case=str(sensor.case.values[0]))
    out["ch3.appD.alpha"] = {
        "value": float(a.sel(sensor=j)),
        "note": f"DEM (Hertz) at sensor particle {j}, {sensor.case.values[0]}; particle "
                f"{int(sensor.sensor.values[0])}: {float(a.isel(sensor=0)):.4f}; the same "
                "to 1e-6 for every material and velocity of the sensor study",
    }
    return out
