"""Chapter 4.1 figures, tables and values (hollow-cylinder chains).

Every chain is the DEM of granular.studies.ch4_hc: N tubes on a rigid wall, struck by an
impactor of mass M (the chain's reading: a PTFE sphere whose density sets M/m, its
Hertz contact in series with the struck tube's ring compression; the study
``readings`` holds the others), links from the plane-strain FE calibration (tabulated
curve; its power-law fit beside it in the tables). The dissertation's numbers are
references.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_title, paper_value, plt, save, write_table
from granular.measures.mitigation import lognormal

__all__ = ["fig24b", "fig24cd", "fig63", "fig25b", "fig26", "fig27", "fig29", "fig30", "fig31",
           "fig64b", "fig65", "table6", "table7", "table8", "table_mu16", "table_impactors",
           "table_laws", "table_trends", "trends", "values", "MU16_KEYS", "ROUTE_NOTE"]

MODEL = "DEM, links from plane-strain FE (tabulated)"
#: impact velocity [m/s] -> the suffix of its mu(16) id in config/paper_values.yaml
MU16_KEYS = {0.1: "v0.1", 0.5: "v0.5", 1.0: "v1", 10.0: "v10"}


def _impactor(ds: xr.Dataset) -> str:
    """The impactor a dataset's chains were struck with (short, for titles)."""
    text = str(ds.attrs.get("impactor", ""))
    if text.startswith("a tube"):
        return "tube impactor"
    return text.split(",")[0] + (" + ring" if "ring compression" in text else "") \
        if text else "impactor not recorded"


#: the other reading of a hump's peak
FIRST_MAX_NOTE = ("each hump's first local maximum instead of its maximum above the "
                  "threshold (the figures' reading)")

#: what the default route of a ch4 number is and why the figures use it
ROUTE_NOTE = ("figures and this row: the sphere impactor of the text's FE model (sec. "
              "4.1.1.2) read as the experiment's PTFE ball with its density set by M/m, "
              "Hertz in series with the tube's ring compression")


def _map(ax, ds: xr.Dataset, case, var: str, label: str, lines: bool = True,
         cmap: str = "viridis") -> None:
    """Time-particle map of one case with the first-hump peak line and the front."""
    d = ds.sel(case=case)
    t = 1e3 * ds.time.values
    z = d[var].values.T  # (particle, time)
    im = ax.pcolormesh(t, ds.particle.values, z, shading="nearest", cmap=cmap,
                       rasterized=True)
    plt.colorbar(im, ax=ax, label=label, pad=0.01)
    if lines and var == "particle_force":
        pf = d.particle_force.values
        # the front: first sample above 5 % of the particle's first-hump maximum
        fm = d.F_m.sel(form="tabulated").values
        front = np.array([t[np.argmax(pf[:, i] > 0.05 * fm[i])] for i in range(pf.shape[1])])
        peak = np.array([t[_hump_peak_index(pf[:, i], 0.2)] for i in range(pf.shape[1])])
        ax.plot(peak, ds.particle.values, "r--", lw=1.2, label="first-hump peak")
        ax.plot(front, ds.particle.values, "w:", lw=1.4, label="front (5 %)")
        # upper left: the corner the incident wave has not reached yet
        ax.legend(loc="upper left", fontsize=6.5, framealpha=0.8)
    ax.set(xlabel="time (ms)", ylabel="particle")


def _cases(ds: xr.Dataset, wanted: tuple[float, ...]) -> list[float]:
    """The wanted cases the dataset holds (a reduced configuration may lack some)."""
    have = [float(c) for c in ds.case.values]
    return [c for c in wanted if any(abs(c - h) < 1e-12 for h in have)]


def _hump_peak_index(y: np.ndarray, fraction: float) -> int:
    above = np.flatnonzero(y > fraction * y.max())
    k0 = above[0]
    gaps = np.flatnonzero(np.diff(above) > 1)
    k1 = above[gaps[0]] + 1 if gaps.size else above[-1] + 1
    return int(k0 + np.argmax(y[k0:k1]))


def fig24cd(vel: xr.Dataset, stem: str | Path, v: float = 0.1) -> None:
    """Fig. 24(c, d): particle-force and KE* maps of the baseline chain."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.4), constrained_layout=True)
    _map(a1, vel, v, "particle_force", "particle force (N)")
    _map(a2, vel, v, "ke_star", "KE* = KE_i / max KE_1", lines=False, cmap="magma")
    panel_title(a1, "(c)")
    panel_title(a2, "(d)")
    fig.suptitle(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1, N = {vel.attrs['count']}, "
                 f"{v:g} m/s; {MODEL}; {_impactor(vel)}", fontsize=8)
    save(fig, stem)


def fig25b(vel: xr.Dataset, stem: str | Path, paper: dict | None = None,
           velocities: tuple[float, ...] = (0.1, 0.5, 1.0)) -> None:
    """Fig. 25(b): wave width L_s along the chain at three velocities, speeds in the
    legend; the text's 9R -> 16R as a band."""
    fig, ax = plt.subplots(figsize=(5.0, 3.4), constrained_layout=True)
    upto = int(vel.attrs["report_up_to"])
    for k, v in enumerate(_cases(vel, velocities)):
        d = vel.sel(case=v, form="tabulated")
        p = vel.particle.values[:upto]
        ax.plot(p, d.L_s.values[:upto], "o-", ms=3, color=f"C{k}",
                label=f"{v:g} m/s, V_s = {float(d.V_s):.1f} m/s")
    lo, hi = paper_value(paper, "ch4.width_start"), paper_value(paper, "ch4.width_end")
    if lo is not None and hi is not None:
        ax.axhspan(lo, hi, color="0.9", zorder=0, label=f"text: {lo:g}R -> {hi:g}R")
    ax.set(xlabel="particle", ylabel="wave width L_s = T_s V_s (R)")
    ax.legend(fontsize=7, loc="lower right", frameon=False)
    ax.set_title(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1; {MODEL}; {_impactor(vel)}", fontsize=8)
    save(fig, stem)


def fig26(vel: xr.Dataset, stem: str | Path, velocities: tuple[float, ...] = (0.1, 0.5, 1.0)
          ) -> None:
    """Fig. 26: particle-force (a-c) and KE* (d-f) maps at three velocities."""
    velocities = _cases(vel, velocities)
    fig, axs = plt.subplots(2, len(velocities), figsize=(4.0 * len(velocities), 6.0),
                            constrained_layout=True, squeeze=False)
    for k, v in enumerate(velocities):
        _map(axs[0, k], vel, v, "particle_force", "particle force (N)")
        _map(axs[1, k], vel, v, "ke_star", "KE*", lines=False, cmap="magma")
        # the input: the impactor's kinetic energy at t = 0, on the KE* scale (named in
        # the panel's title: a legend would sit on the dark map)
        e_in = float(vel.ke_input_star.sel(case=v, form="tabulated"))
        axs[1, k].plot([0.0], [1.0], "o", ms=10, mfc="none", mec="w", mew=1.5,
                       clip_on=False)
        axs[0, k].set_title(f"{v:g} m/s", fontsize=8)
        axs[1, k].set_title(f"input (white circle): KE* = {e_in:.2f}", fontsize=8)
        panel_title(axs[0, k], "(" + "abc"[k] + ")")
        panel_title(axs[1, k], "(" + "def"[k] + ")")
    fig.suptitle(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1, N = {vel.attrs['count']}; "
                 f"{MODEL}; {_impactor(vel)}; white circle: the input (impactor's KE at "
                 "t = 0)", fontsize=8)
    save(fig, stem)


def fig27(mr: xr.Dataset, stem: str | Path) -> None:
    """Fig. 27: leading waveforms at particles 3, 6, 9, 12, F over the first-hump
    maximum against V_s (t - t_peak) / 2R, for every mass ratio."""
    probes = mr.probe.values
    fig, axs = plt.subplots(1, len(probes), figsize=(3.0 * len(probes), 3.0),
                            constrained_layout=True, sharey=True)
    a = float(mr.attrs["a"])
    t = mr.time.values
    cmap = plt.get_cmap("viridis")
    for k, p in enumerate(probes):
        ax = axs[k]
        for j, c in enumerate(mr.case.values):
            d = mr.sel(case=c)
            y = d.probe_force.sel(probe=p).values
            Vs = float(d.V_s.sel(form="tabulated"))
            x = Vs * (t - float(d.t_peak.sel(probe=p))) / a
            ax.plot(x, y / float(d.F_peak.sel(probe=p)), color=cmap(j / max(len(mr.case) - 1,
                                                                           1)), lw=1,
                    label=f"M/m = {c:g}")
        ax.set(xlim=(-6, 10), xlabel="V_s (t - t_peak) / 2R", title=f"particle {p}")
        panel_title(ax, f"({'abcd'[k]})")
    axs[0].set_ylabel("F / F_max")
    axs[-1].legend(fontsize=6, loc="upper right", frameon=False)
    fig.suptitle(f"R/t = {mr.attrs['r_over_t']:g}, {mr.attrs['velocity']:g} m/s, "
                 f"N = {mr.attrs['count']}; {MODEL}; {_impactor(mr)}", fontsize=8)
    save(fig, stem)


def fig29(th: xr.Dataset, stem: str | Path) -> None:
    """Fig. 29: particle-force maps at R/t = 2, 4, 16, 20 (1 m/s)."""
    cases = th.case.values
    fig, axs = plt.subplots(1, len(cases), figsize=(3.6 * len(cases), 3.2),
                            constrained_layout=True)
    for k, c in enumerate(cases):
        _map(axs[k], th, c, "particle_force", "particle force (N)")
        axs[k].set_title(f"R/t = {c:g}", fontsize=8)
        panel_title(axs[k], f"({'abcd'[k]})")
    fig.suptitle(f"M/m = 1, {th.attrs['velocity']:g} m/s; {MODEL}; {_impactor(th)}", fontsize=8)
    save(fig, stem)


def fig30(th: xr.Dataset, stem: str | Path, particles: tuple[int, ...] = (1, 6, 10)
          ) -> None:
    """Fig. 30: (a) KE* of particles 1, 6, 10 against time for each R/t; (b) wave
    width along the chain for each R/t."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.4), constrained_layout=True)
    a = float(th.attrs["a"])
    styles = ["-", "--", ":"]
    for k, c in enumerate(th.case.values):
        # time in particle transits at the chain's own speed: the R/t differ tenfold
        tau = th.time.values * float(th.V_s.sel(case=c, form="tabulated")) / a
        for s, p in zip(styles, particles, strict=False):
            a1.plot(tau, th.ke_star.sel(case=c, particle=p), s, color=f"C{k}", lw=1,
                    label=f"R/t = {c:g}, particle {p}")
        upto = int(th.attrs["report_up_to"])
        a2.plot(th.particle.values[:upto],
                th.L_s.sel(case=c, form="tabulated").values[:upto], "o-", ms=3,
                color=f"C{k}", label=f"R/t = {c:g}")
    a1.set(xlabel="V_s t / 2R (particle transits)", ylabel="KE* = KE_i / max KE_1",
           xlim=(0, 2.0 * int(th.attrs["count"])))
    a1.legend(fontsize=5.5, ncol=2, loc="upper right", frameon=False)
    a2.set(xlabel="particle", ylabel="wave width L_s (R)")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a1, "(a)")
    panel_title(a2, "(b)")
    fig.suptitle(f"M/m = 1, {th.attrs['velocity']:g} m/s; {MODEL}; {_impactor(th)}", fontsize=8)
    save(fig, stem)


def fig31(ln: xr.Dataset, stem: str | Path, paper: dict | None = None) -> None:
    """Fig. 31: (a) mu along the N = 50 chain with Eq. 50; (b) mu* with Eq. 51 and its
    peak."""

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.4), constrained_layout=True)
    upto = int(ln.attrs["report_up_to"])
    p = ln.particle.values[:upto]
    a1.plot(p, ln.mu.values[:upto], "o", ms=3, label="DEM")
    y, z = ln.attrs["fit_y"], ln.attrs["fit_z"]
    x = np.linspace(1, upto, 200)
    a1.plot(x, y * x**z, "-", label=f"Eq. 50: mu = {y:.3f} N^{z:.3f} "
                                    f"(+-{ln.attrs['fit_z_err']:.3f})")
    a1.set(xlabel="particle N*", ylabel="mu = F_m(N*) / F_m(1)")
    a1.legend(fontsize=7, frameon=False)
    panel_title(a1, "(a)")
    a2.plot(ln.position, ln.mu_star, "o", ms=3, label="DEM")
    pars = [ln.attrs[f"fit_{k}"] for k in ("mu0", "B", "b", "w")]
    pk, pe = ln.attrs["fit_peak"], ln.attrs["fit_peak_err"]
    if np.isfinite(pk):
        xs = np.linspace(float(ln.position.min()), float(ln.position.max()), 300)
        a2.plot(xs, lognormal(xs, *pars), "-", label="Eq. 51 (log-normal)")
        a2.plot([pk], [lognormal(np.array([pk]), *pars)[0]], "*", ms=12, color="C3",
                label=f"peak at {pk:.2f} +- {pe:.2f} particles")
    else:  # mu* falls from the first particle on: Eq. 51 has no peak to fit
        a2.plot([], [], " ", label="mu* has no interior maximum: no Eq. 51 peak")
    ref = paper_value(paper, "ch4.t8.v0.1")
    if ref is not None:
        a2.axvline(ref, color="0.5", ls=":", label=f"text: {ref:g}")
    a2.set(xlabel="particle N*", ylabel="mu* = (1 - mu)/N*")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a2, "(b)")
    fig.suptitle(f"R/t = {ln.attrs['r_over_t']:g}, M/m = 1, N = {ln.attrs['count_long']}, "
                 f"0.1 m/s; {MODEL}; {_impactor(ln)}", fontsize=8)
    save(fig, stem)


def fig65(vel: xr.Dataset, stem: str | Path, v: float = 10.0) -> None:
    """Fig. 65 (App. K): the baseline chain at 10 m/s, force map and mu along it, with
    the calibrated range of the law."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.4), constrained_layout=True)
    _map(a1, vel, v, "particle_force", "particle force (N)")
    upto = int(vel.attrs["report_up_to"])
    for k, c in enumerate(vel.case.values):
        a2.plot(vel.particle.values[:upto], vel.mu.sel(case=c, form="tabulated")
                .values[:upto], "o-", ms=3, color=f"C{k}", label=f"{c:g} m/s")
    d = vel.sel(case=v, form="tabulated")
    a2.text(0.03, 0.05, f"{v:g} m/s: largest link approach {1e3 * float(d.d_max):.2f} mm, "
            f"calibrated to {1e3 * vel.attrs['calibrated_approach']:.2f} mm "
            f"({int(d.links_beyond_range)} links beyond)", transform=a2.transAxes,
            fontsize=6.5)
    a2.set(xlabel="particle", ylabel="mu = F_m(i) / F_m(1)")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a1, "(a)")
    panel_title(a2, "(b)")
    fig.suptitle(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1, {v:g} m/s; {MODEL}; {_impactor(vel)}",
                 fontsize=8)
    save(fig, stem)


# ----------------------------------------------------------------------------- tables
def _rd(rd: xr.Dataset, variant: str, var: str, v: float, mr: float, rt: float,
        text: bool = False):
    """One number of the readings study: variable ``var`` of ``variant`` at the case
    (velocity, M/m, R/t); NaN (or "" for ``text``) where the study does not hold
    that case."""
    k = np.flatnonzero((np.abs(rd.velocity.values - v) < 1e-12)
                       & (np.abs(rd.mass_ratio.values - mr) < 1e-12)
                       & (np.abs(rd.r_over_t.values - rt) < 1e-12))
    if variant not in rd.variant.values or not k.size:
        return "" if text else float("nan")
    x = rd[var].sel(variant=variant).values[k[0]]
    return str(x) if text else float(x)


def _routes(rd: xr.Dataset) -> list[str]:
    """The variants of the readings study that are routes of the paper table."""
    return [r for r in str(rd.attrs.get("routes", "")).split(",") if r]


def _pct(a, b):
    return None if a is None or b is None or not np.isfinite(a) or not b else \
        100.0 * (a / b - 1.0)


def _route_columns(rd: xr.Dataset, var: str, v: float, mr: float, rt: float,
                   scale: float = 1.0) -> dict:
    return {r: scale * _rd(rd, r, var, v, mr, rt) for r in _routes(rd)}


def table6(mr: xr.Dataset, rd: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Zhang Table 6: impulse durations against M/m, the chain's impactor beside the
    other readings (the readings study) and the text."""
    rows = []
    v = float(mr.attrs["velocity"])
    rt = float(mr.attrs["r_over_t"])
    for c in mr.case.values:
        key = f"ch4.t6.{c:g}"
        text = None if paper_value(paper, key) is None else 1e3 * paper_value(paper, key)
        d = 1e3 * float(mr.impulse_duration.sel(case=c, form="tabulated"))
        row = {"M/m": c, "duration (ms)": d,
               "power law (ms)": 1e3 * float(mr.impulse_duration.sel(case=c, form="power")),
               **{f"{r} (ms)": x for r, x in _route_columns(rd, "impulse_duration", v,
                                                             float(c), rt, 1e3).items()},
               "text (ms)": text, "difference (%)": _pct(d, text),
               "contact time (ms)": 1e3 * float(mr.contact_time.sel(case=c,
                                                                    form="tabulated"))}
        rows.append(row)
    return write_table(pd.DataFrame(rows), stem,
                       f"Zhang Table 6 beside the {MODEL}, {_impactor(mr)} (the chain's "
                       "reading; other readings from the readings study, FE curve): the "
                       "5 % width of the impactor-particle 1 contact force's first hump; "
                       "the contact time (first touch to first separation; blank: still "
                       "touching at the end of the run) beside it.")


def table7(th: xr.Dataset, rd: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Zhang Table 7: mu(16) against R/t at 1 m/s, M/m = 1, readings beside."""
    rows = []
    v = float(th.attrs["velocity"])
    for c in th.case.values:
        a = float(th.mu.sel(case=c, form="tabulated", particle=16))
        text = paper_value(paper, f"ch4.t7.rt{c:g}")
        rows.append({"R/t": c, "mu(16)": a,
                     "power law": float(th.mu.sel(case=c, form="power", particle=16)),
                     **_route_columns(rd, "mu16", v, 1.0, float(c)),
                     "text": text, "difference (%)": _pct(a, text)})
    return write_table(pd.DataFrame(rows), stem,
                       f"Zhang Table 7 beside the {MODEL}, {_impactor(th)} (the chain's "
                       f"reading; the others from the readings study), {v:g} m/s, M/m = 1.")


def table8(ln: xr.Dataset, rd: xr.Dataset, stem: str | Path, paper: dict | None = None
           ) -> pd.DataFrame:
    """Zhang Table 8: the optimum position, readings beside."""
    rows = []
    rt = float(ln.attrs["r_over_t"])
    v0 = float(rd.attrs["mass_ratio_velocity"])
    for c in ln.case.values:
        kind, val = str(c).split("=")
        x = float(val)
        key = f"ch4.t8.v{x:g}" if kind == "velocity" else f"ch4.t8.mr{x:g}"
        v, mr = (x, 1.0) if kind == "velocity" else (v0, x)
        rows.append({"case": str(c), "optimum (particles)": float(ln.optimum.sel(case=c)),
                     "fit error": float(ln.optimum_err.sel(case=c)),
                     **_route_columns(rd, "optimum", v, mr, rt),
                     "text": paper_value(paper, key),
                     "note": str(ln.optimum_note.sel(case=c).values)})
    return write_table(pd.DataFrame(rows), stem,
                       f"Zhang Table 8 beside the {MODEL}, {_impactor(ln)}: position of "
                       "the largest mu* of the Eq. 51 fit, N = 20 chains (R/t = 20); the "
                       "other readings from the readings study (blank where mu* has no "
                       "interior maximum: see the note).")


def table_mu16(vel: xr.Dataset, rd: xr.Dataset, stem: str | Path,
               paper: dict | None = None) -> pd.DataFrame:
    """mu(16) at each impact velocity (sec. 4.1.3.1), readings beside the text."""
    rows = []
    rt = float(vel.attrs["r_over_t"])
    keys = MU16_KEYS
    for c in vel.case.values:
        a = float(vel.mu.sel(case=c, form="tabulated", particle=16))
        text = paper_value(paper, f"ch4.mu16.{keys.get(float(c), '')}")
        rows.append({"velocity (m/s)": c, "mu(16)": a,
                     "power law": float(vel.mu.sel(case=c, form="power", particle=16)),
                     **_route_columns(rd, "mu16", float(c), 1.0, rt),
                     "text": text, "difference (%)": _pct(a, text),
                     "links beyond the calibration": int(vel.links_beyond_range.sel(
                         case=c, form="tabulated"))})
    return write_table(pd.DataFrame(rows), stem,
                       f"mu(16) = F_m(16)/F_m(1) (sec. 4.1.3.1, R/t = {rt:g}, M/m = 1) "
                       f"beside the text: {MODEL}, {_impactor(vel)} (the chain's reading; "
                       "the others from the readings study).")


def table_impactors(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset,
                    rd: xr.Dataset, stem: str | Path, paper: dict | None = None
                    ) -> pd.DataFrame:
    """The sensitivity table: every headline number under every reading of the set-up
    (rows: the quantities; columns: the readings study's variants and the text)."""
    rows = []
    rt0 = float(rd.attrs["r_over_t"])
    v6, v7 = float(rd.attrs["mass_ratio_velocity"]), float(rd.attrs["thickness_velocity"])
    keys = MU16_KEYS
    qs = []
    cases = list(zip(rd.velocity.values, rd.mass_ratio.values, rd.r_over_t.values,
                     strict=True))
    for v in sorted({float(v) for v, m, r in cases if m == 1.0 and r == rt0}):
        qs.append((f"mu(16) at {v:g} m/s", "mu16", (v, 1.0, rt0),
                   f"ch4.mu16.{keys.get(v, '')}", 1.0))
    for m in sorted({float(m) for v, m, r in cases if v == v6 and r == rt0}):
        qs.append((f"Table 6: duration at M/m = {m:g} (ms)", "impulse_duration",
                   (v6, m, rt0), f"ch4.t6.{m:g}", 1e3))
    for r in sorted({float(r) for v, m, r in cases if v == v7 and m == 1.0}):
        qs.append((f"Table 7: mu(16) at R/t = {r:g}", "mu16", (v7, 1.0, r),
                   f"ch4.t7.rt{r:g}", 1.0))
    for v in sorted({float(v) for v, m, r in cases if m == 1.0 and r == rt0 and v <= 1.0}):
        qs.append((f"Table 8: optimum at {v:g} m/s", "optimum", (v, 1.0, rt0),
                   f"ch4.t8.v{v:g}", 1.0))
    for m in sorted({float(m) for v, m, r in cases if v == v6 and r == rt0}):
        if f"ch4.t8.mr{m:g}" in (paper or {}):
            qs.append((f"Table 8: optimum at M/m = {m:g}", "optimum", (v6, m, rt0),
                       f"ch4.t8.mr{m:g}", 1.0))
    for label, var, (v, m, r), key, scale in qs:
        row = {"quantity": label}
        for name in rd.variant.values:
            row[str(name)] = scale * _rd(rd, str(name), var, v, m, r)
        p = paper_value(paper, key)
        row["text"] = None if p is None else scale * p
        rows.append(row)
    desc = "; ".join(f"{n}: {d}" for n, d in zip(rd.variant.values, rd.description.values,
                                                  strict=True))
    return write_table(pd.DataFrame(rows), stem,
                       f"Every headline number of sec. 4.1.3 under each reading of the "
                       f"set-up ({MODEL}, N = {rd.attrs['count']}, R/t = {rt0:g} unless "
                       f"stated). {desc}. The chain's own studies use "
                       f"{rd.attrs['default_impactor']}.")


def table_laws(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, tx: xr.Dataset,
               stem: str | Path) -> pd.DataFrame:
    """mu(16) with the FE curve, its power-law fit and the text's exponent."""
    rows = []
    for name, ds in (("velocity [m/s]", vel), ("M/m", mr), ("R/t", th)):
        for c in ds.case.values:
            a = float(ds.mu.sel(case=c, form="tabulated", particle=16))
            b = float(ds.mu.sel(case=c, form="power", particle=16))
            rows.append({"study": name, "case": float(c), "mu(16) FE curve": a,
                         "mu(16) power fit": b, "gap (%)": 100 * (b / a - 1)})
    df = pd.DataFrame(rows)
    note = f"Text's exponent n = {tx.attrs['n_text']:g} (k through the FE force mid-range): "
    note += "; ".join(f"R/t {float(r):g} at {float(v):g} m/s: mu(16) {float(b):.4f} "
                      f"against {float(a):.4f} with the FE curve"
                      for r, v, a, b in zip(tx.r_over_t.values, tx.velocity.values,
                                            tx.mu16_fe.values, tx.mu16_text_n.values,
                                            strict=True))
    return write_table(df, stem, note)


# ----------------------------------------------------------------------------- values
def values(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset,
           tx: xr.Dataset, rd: xr.Dataset, val: xr.Dataset, st: xr.Dataset,
           yield_velocity: float, spread_max: float) -> dict:
    """Pipeline values for the ch4 ids of config/paper_values.yaml.

    The default route is the chain's own reading (the figures'); every variant the
    readings study lists under ``routes`` gives ``<id>@<variant>`` for mu(16) and
    Tables 6-8.
    """
    out: dict = {}
    tab = "tabulated"
    imp = _impactor(vel)
    keys = MU16_KEYS
    for v, key in keys.items():
        if v in vel.case.values:
            d = vel.sel(case=v, form=tab)
            out[f"ch4.mu16.{key}"] = {
                "value": float(d.mu.sel(particle=16)),
                "note": f"{MODEL}, {imp}: first-hump maxima of the particle force, "
                        f"particle 16 over 1 (power-law fit: "
                        f"{float(vel.mu.sel(case=v, form='power', particle=16)):.4f})"
                        + (f"; {int(d.links_beyond_range)} links beyond the calibrated "
                           "range" if int(d.links_beyond_range) else "")
                        + f"; {ROUTE_NOTE}"}
    upto = int(vel.attrs["report_up_to"])
    base = vel.sel(case=vel.case.values[0], form=tab)
    out["ch4.width_start"] = {"value": float(base.L_s.sel(particle=2)),
                              "note": f"{MODEL}, {imp}: L_s = T_s V_s at particle 2, "
                                      f"{float(vel.case.values[0]):g} m/s"}
    out["ch4.width_end"] = {"value": float(base.L_s.sel(particle=upto)),
                            "note": f"{MODEL}, {imp}: L_s at particle {upto}"}
    Vs = vel.V_s.sel(form=tab).values
    spread = float((Vs.max() - Vs.min()) / Vs.mean())
    out["ch4.speed_amplitude_independent"] = {
        "value": "holds" if spread < spread_max else "does not hold",
        "note": f"{MODEL}, {imp}: V_s over {vel.case.values.min():g}-"
                f"{vel.case.values.max():g} m/s spreads {100 * spread:.2f} % "
                f"({Vs.min():.1f}-{Vs.max():.1f} m/s), threshold {100 * spread_max:g} %"}
    for c in mr.case.values:
        out[f"ch4.t6.{c:g}"] = {"value": float(mr.impulse_duration.sel(case=c, form=tab)),
                                "note": f"{MODEL}, {imp}: 5 % width of the impactor "
                                        f"contact pulse; {ROUTE_NOTE}"}
    for c in th.case.values:
        out[f"ch4.t7.rt{c:g}"] = {"value": float(th.mu.sel(case=c, form=tab, particle=16)),
                                  "note": f"{MODEL}, {imp}, 1 m/s; {ROUTE_NOTE}"}
    t8 = {}
    for c in ln.case.values:
        kind, val_ = str(c).split("=")
        key = f"ch4.t8.v{float(val_):g}" if kind == "velocity" else f"ch4.t8.mr{float(val_):g}"
        t8[key] = (kind, float(val_))
        why = str(ln.optimum_note.sel(case=c).values)
        out[key] = {"value": float(ln.optimum.sel(case=c)),
                    "note": f"{MODEL}, {imp}: " + (why or "peak of the Eq. 51 fit, +- "
                                                   f"{float(ln.optimum_err.sel(case=c)):.2f}")
                            + f"; {ROUTE_NOTE}"}
    # the other reading of the first peak: each hump's first local maximum
    fm = FIRST_MAX_NOTE
    for v, key in keys.items():
        if v in vel.case.values and f"ch4.mu16.{key}" in out:
            out[f"ch4.mu16.{key}@first_max"] = {
                "value": float(vel.mu_first_max.sel(case=v, form=tab, particle=16)),
                "note": f"{MODEL}, {imp}; {fm}"}
    out["ch4.width_start@first_max"] = {
        "value": float(base.L_s_first_max.sel(particle=2)), "note": f"{MODEL}, {imp}; {fm}"}
    out["ch4.width_end@first_max"] = {
        "value": float(base.L_s_first_max.sel(particle=upto)),
        "note": f"{MODEL}, {imp}; {fm}"}
    for c in th.case.values:
        out[f"ch4.t7.rt{c:g}@first_max"] = {
            "value": float(th.mu_first_max.sel(case=c, form=tab, particle=16)),
            "note": f"{MODEL}, {imp}, 1 m/s; {fm}"}
    for c in ln.case.values:
        kind, val_ = str(c).split("=")
        key = f"ch4.t8.v{float(val_):g}" if kind == "velocity" else f"ch4.t8.mr{float(val_):g}"
        why = str(ln.optimum_first_max_note.sel(case=c).values)
        out[f"{key}@first_max"] = {"value": float(ln.optimum_first_max.sel(case=c)),
                                   "note": f"{MODEL}, {imp}; {fm}" + (f"; {why}" if why
                                                                      else "")}
    # the other readings of the set-up, each a route of the same ids
    rt0 = float(rd.attrs["r_over_t"])
    v6, v7 = float(rd.attrs["mass_ratio_velocity"]), float(rd.attrs["thickness_velocity"])
    for r in _routes(rd):
        desc = str(rd.description.sel(variant=r).values)
        note = f"{MODEL}, reading {r!r}: {desc} (not the figures' reading)"

        def put(key, var, v, m, rt, _r=r, _note=note):
            if key not in out:
                return
            x = _rd(rd, _r, var, v, m, rt)
            extra = ""
            if var == "optimum" and not np.isfinite(x):
                extra = "; " + _rd(rd, _r, "optimum_note", v, m, rt, text=True)
            out[f"{key}@{_r}"] = {"value": x, "note": _note + extra}

        for v, key in keys.items():
            put(f"ch4.mu16.{key}", "mu16", v, 1.0, rt0)
        for c in mr.case.values:
            put(f"ch4.t6.{c:g}", "impulse_duration", v6, float(c), rt0)
        for c in th.case.values:
            put(f"ch4.t7.rt{c:g}", "mu16", v7, 1.0, float(c))
        for key, (kind, x) in t8.items():
            put(key, "optimum", *((x, 1.0) if kind == "velocity" else (v6, x)), rt0)
    appj = st.velocity.values <= 1.0  # App. J's cases (App. K's 10 m/s apart)
    if appj.any():
        k = int(np.argmax(np.where(appj, st.von_mises.values, -np.inf)))
        out["ch4.appJ.mises"] = {
            "value": float(st.von_mises[k]),
            "note": f"{MODEL}, {_impactor(st)}: FE section stress at the run's peak link "
                    f"force {float(st.F_peak[k]):.1f} N (R/t {float(st.r_over_t[k]):g}, "
                    f"{float(st.velocity[k]):g} m/s, M/m {float(st.mass_ratio[k]):g})"}
        out["ch4.appJ.deformation"] = {
            "value": float(st.d_max[k]),
            "note": f"{MODEL}, {_impactor(st)}: largest link approach of that run (one "
                    "tube's diametral compression)"}
    out["ch4.v_yield"] = {"value": float(yield_velocity),
                          "note": "Y / sqrt(E rho) with Y = 270 MPa and the material's "
                                  "E, rho"}
    return out


def trend_checks(mu_v: dict, mu_t: dict, opt_v: dict, opt_m: dict, dur: dict) -> dict:
    """The qualitative statements of sec. 4.1.3 on one set of numbers: each (holds,
    what was measured).

    Parameters
    ----------
    mu_v, mu_t : dict
        mu(16) by impact velocity [m/s] and by R/t.
    opt_v, opt_m : dict
        Table 8's optimum by velocity and by M/m (NaN: no interior maximum, which fails
        the statement).
    dur : dict
        Table 6's impulse duration [s] by M/m.
    """
    def seq(d):
        k = sorted(d)
        return k, [d[x] for x in k]

    out = {}
    kv, mv = seq(mu_v)
    out["mitigation stronger at higher velocity"] = (
        bool(np.all(np.diff(mv) < 0)),
        "mu(16) over " + ", ".join(f"{v:g}" for v in kv) + " m/s: "
        + ", ".join(f"{m:.4f}" for m in mv))
    kt, mt = seq(mu_t)
    out["mitigation stronger at higher R/t"] = (
        bool(np.all(np.diff(mt) < 0)),
        "mu(16) over R/t " + ", ".join(f"{v:g}" for v in kt) + ": "
        + ", ".join(f"{m:.4f}" for m in mt))
    ko, po = seq(opt_v)
    out["optimum closer with velocity"] = (bool(len(po) > 1 and np.all(np.diff(po) < 0)),
                                           "optimum " + ", ".join(f"{p:.2f}" for p in po))
    km, pm = seq(opt_m)
    out["optimum farther with M/m"] = (bool(len(pm) > 1 and np.all(np.diff(pm) > 0)),
                                       "optimum " + ", ".join(f"{p:.2f}" for p in pm)
                                       + " (nan: mu* without an interior maximum)")
    kd, dd = seq(dur)
    below = [d < 2e-4 for m, d in zip(kd, dd, strict=True) if m < 1]
    above = [d > 2e-4 for m, d in zip(kd, dd, strict=True) if m > 1]
    out["impulse shorter than 0.2 ms for M/m < 1, longer for M/m > 1"] = (
        bool(below and above and all(below) and all(above)),
        "durations " + ", ".join(f"{m:g}: {1e3 * d:.3f} ms" for m, d in zip(kd, dd,
                                                                              strict=True)))
    return out


def trends(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset) -> dict:
    """The statements of sec. 4.1.3 on the chain's own studies (:func:`trend_checks`)."""
    tab = "tabulated"
    opt = {str(c): float(ln.optimum.sel(case=c)) for c in ln.case.values}
    return trend_checks(
        {float(v): float(vel.mu.sel(case=v, form=tab, particle=16)) for v in vel.case.values},
        {float(c): float(th.mu.sel(case=c, form=tab, particle=16)) for c in th.case.values},
        {float(k.split("=")[1]): p for k, p in opt.items() if k.startswith("velocity")},
        {float(k.split("=")[1]): p for k, p in opt.items() if k.startswith("mass_ratio")},
        {float(c): float(mr.impulse_duration.sel(case=c, form=tab)) for c in mr.case.values})


def reading_trends(rd: xr.Dataset, variant: str) -> dict:
    """The statements of sec. 4.1.3 on one variant of the readings study."""
    rt0 = float(rd.attrs["r_over_t"])
    v6, v7 = float(rd.attrs["mass_ratio_velocity"]), float(rd.attrs["thickness_velocity"])
    cases = list(zip(rd.velocity.values, rd.mass_ratio.values, rd.r_over_t.values,
                     strict=True))
    vs = sorted({float(v) for v, m, r in cases if m == 1.0 and r == rt0})
    ms = sorted({float(m) for v, m, r in cases if v == v6 and r == rt0})
    rs = sorted({float(r) for v, m, r in cases if v == v7 and m == 1.0})

    def g(var, v, m, r):
        return _rd(rd, variant, var, v, m, r)

    return trend_checks({v: g("mu16", v, 1.0, rt0) for v in vs},
                        {r: g("mu16", v7, 1.0, r) for r in rs},
                        {v: g("optimum", v, 1.0, rt0) for v in vs if v <= 1.0},
                        {m: g("optimum", v6, m, rt0) for m in ms
                         if m in (0.1, 0.5, 1.0, 5.0)},
                        {m: g("impulse_duration", v6, m, rt0) for m in ms})


def table_trends(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset,
                 rd: xr.Dataset, stem: str | Path) -> pd.DataFrame:
    """The qualitative statements of sec. 4.1.3 checked on the chain's studies and on
    every reading of the readings study."""
    main = trends(vel, mr, th, ln)
    per = {str(v): reading_trends(rd, str(v)) for v in rd.variant.values}
    rows = []
    for k, (ok, why) in main.items():
        row = {"statement (Zhang sec. 4.1.3)": k, "holds (chain's studies)":
               "yes" if ok else "no", "measured": why}
        for v, t in per.items():
            row[v] = "yes" if t[k][0] else "no"
        rows.append(row)
    return write_table(pd.DataFrame(rows), stem,
                       f"Checked on the {MODEL}: the chain's studies ({_impactor(vel)}) "
                       "and each variant of the readings study (columns; its Table 8 "
                       "mass ratios are 0.1, 0.5, 1 and 5 where it holds them).")


def fig24b(val: xr.Dataset, stem: str | Path) -> None:
    """Fig. 24(b), simulation half: contact forces at the four film sensors, the ball's
    contact with the ring term (solid) and without it (dashed)."""
    fig, ax = plt.subplots(figsize=(5.6, 3.6), constrained_layout=True)
    t = 1e3 * val.time.values
    for k, s in enumerate(val.sensor.values):
        ax.plot(t, val.contact_force.sel(sensor=s), color=f"C{k}", lw=1.2,
                label=f"particles {int(s)}-{int(s) + 1}")
        ax.plot(t, val.contact_force_no_ring.sel(sensor=s), color=f"C{k}", lw=0.8,
                ls="--")
    ax.plot([], [], color="0.3", ls="--", lw=0.8, label="without the ring term")
    eff = 100 * np.abs(val.ring_effect.values).max()
    ax.set(xlabel="time (ms)", ylabel="contact force (N)")
    ax.legend(fontsize=7, frameon=False, loc="upper right")
    ax.set_title(f"R/t = {val.attrs['r_over_t']:g}, N = 20, PTFE ball at "
                 f"{val.attrs['velocity']:g} m/s: Hertz ({val.attrs['hertz']}) + ring "
                 f"compression in series\n(peaks move by at most {eff:.1f} % without the "
                 f"ring term); {MODEL}", fontsize=8)
    save(fig, stem)


def fig64b(st: xr.Dataset, stem: str | Path, paper: dict | None = None) -> None:
    """Fig. 64(b) analogue: the largest von Mises stress of the worst cases against
    the yield stress (from the FE section's stress at the run's peak link force)."""
    fig, ax = plt.subplots(figsize=(5.4, 3.4), constrained_layout=True)
    labels = [f"R/t {r:g}\n{v:g} m/s, M/m {m:g}" for r, v, m in
              zip(st.r_over_t.values, st.velocity.values, st.mass_ratio.values, strict=True)]
    x = np.arange(len(labels))
    ext = st.extrapolated.values.astype(bool)
    ax.bar(x[~ext], st.von_mises.values[~ext] / 1e6, color="C0", label="within the "
           "calibrated range")
    ax.bar(x[ext], st.von_mises.values[ext] / 1e6, color="C1", hatch="//",
           label="force past the calibrated range (extrapolated)")
    ax.axhline(st.attrs["yield_stress"] / 1e6, color="r", ls="--",
               label=f"yield {st.attrs['yield_stress'] / 1e6:.0f} MPa")
    ref = paper_value(paper, "ch4.appJ.mises")
    if ref is not None:
        ax.axhline(ref / 1e6, color="0.4", ls=":", label=f"text's worst: {ref / 1e6:.0f} MPa")
    ax.set_xticks(x, labels, fontsize=7)
    top = 8.0 * max(st.attrs["yield_stress"], float(st.von_mises.max())) / 1e6
    ax.set(ylabel="largest von Mises stress (MPa)", yscale="log", ylim=(None, top))
    ax.legend(fontsize=7, frameon=False, loc="upper left", ncol=2)
    ax.set_title(f"App. J worst cases; {MODEL}; {_impactor(st)}, stress from the FE "
                 "section", fontsize=8)
    save(fig, stem)


def fig63(gr: xr.Dataset, stem: str | Path) -> None:
    """Fig. 63 (App. I): gravity off and on in the vertical chain: (a) particle force
    of particles 1, 6, 11, 16 against time, (b) mu of the dynamic force."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.4), constrained_layout=True)
    t = 1e3 * gr.time.values
    for k, p in enumerate((1, 6, 11, 16)):
        for g, ls in (("off", "-"), ("on", "--")):
            a1.plot(t, gr.particle_force.sel(gravity=g, particle=p), ls, color=f"C{k}",
                    lw=1, label=f"particle {p}, gravity {g}")
    a1.set(xlabel="time (ms)", ylabel="particle force (N)")
    a1.legend(fontsize=6, ncol=2, frameon=False, loc="upper right")
    upto = int(gr.attrs["report_up_to"])
    for g, mk in (("off", "o-"), ("on", "s--")):
        a2.plot(gr.particle.values[:upto], gr.mu.sel(gravity=g).values[:upto], mk, ms=3,
                label=f"gravity {g}")
    a2.set(xlabel="particle", ylabel="mu of the dynamic force")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a1, "(a)")
    panel_title(a2, "(b)")
    fig.suptitle(f"R/t = {gr.attrs['r_over_t']:g}, M/m = 1, {gr.attrs['velocity']:g} m/s, "
                 f"vertical, weight relaxed before the impact; {MODEL}; {_impactor(gr)}",
                 fontsize=8)
    save(fig, stem)
