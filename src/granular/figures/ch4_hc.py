"""Chapter 4.1 figures, tables and values (hollow-cylinder chains).

Every chain is the DEM of granular.studies.ch4_hc: N tubes on a rigid wall, struck by a
tube of mass M, links from the plane-strain FE calibration (tabulated curve; its
power-law fit beside it in the tables). The dissertation's numbers are references.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from granular.figures.plotting import panel_title, plt, save, write_table
from granular.measures.mitigation import lognormal

__all__ = ["fig24b", "fig24cd", "fig63", "fig25b", "fig26", "fig27", "fig29", "fig30", "fig31",
           "fig64b", "fig65", "table6", "table7", "table8", "table_laws", "table_trends",
           "trends", "values"]

MODEL = "DEM, links from plane-strain FE (tabulated)"


def _pv(paper: dict | None, key: str) -> float | None:
    if not paper or key not in paper or paper[key].get("value") is None:
        return None
    return float(paper[key]["value"])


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
        ax.legend(loc="lower right", fontsize=6.5, framealpha=0.6)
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
                 f"{v:g} m/s; {MODEL}", fontsize=8)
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
    lo, hi = _pv(paper, "ch4.width_start"), _pv(paper, "ch4.width_end")
    if lo is not None and hi is not None:
        ax.axhspan(lo, hi, color="0.9", zorder=0, label=f"text: {lo:g}R -> {hi:g}R")
    ax.set(xlabel="particle", ylabel="wave width L_s = T_s V_s (R)")
    ax.legend(fontsize=7, loc="lower right", frameon=False)
    ax.set_title(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1; {MODEL}", fontsize=8)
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
        # the input: the impactor's kinetic energy at t = 0, on the KE* scale
        e_in = float(vel.ke_input_star.sel(case=v, form="tabulated"))
        axs[1, k].plot([0.0], [1.0], "o", ms=10, mfc="none", mec="w", mew=1.5,
                       clip_on=False, label=f"input energy: KE* = {e_in:.2f}")
        axs[1, k].legend(loc="upper right", fontsize=6.5, framealpha=0.5)
        axs[0, k].set_title(f"{v:g} m/s", fontsize=8)
        panel_title(axs[0, k], "(" + "abc"[k] + ")")
        panel_title(axs[1, k], "(" + "def"[k] + ")")
    fig.suptitle(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1, N = {vel.attrs['count']}; "
                 f"{MODEL}; white circle: the input (impactor's KE at t = 0)", fontsize=8)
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
                 f"N = {mr.attrs['count']}; {MODEL}", fontsize=8)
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
    fig.suptitle(f"M/m = 1, {th.attrs['velocity']:g} m/s; {MODEL}", fontsize=8)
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
    fig.suptitle(f"M/m = 1, {th.attrs['velocity']:g} m/s; {MODEL}", fontsize=8)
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
    xs = np.linspace(float(ln.position.min()), float(ln.position.max()), 300)
    a2.plot(xs, lognormal(xs, *pars), "-", label="Eq. 51 (log-normal)")
    pk, pe = ln.attrs["fit_peak"], ln.attrs["fit_peak_err"]
    a2.plot([pk], [lognormal(np.array([pk]), *pars)[0]], "*", ms=12, color="C3",
            label=f"peak at {pk:.2f} +- {pe:.2f} particles")
    ref = _pv(paper, "ch4.t8.v0.1")
    if ref is not None:
        a2.axvline(ref, color="0.5", ls=":", label=f"text: {ref:g}")
    a2.set(xlabel="particle N*", ylabel="mu* = (1 - mu)/N*")
    a2.legend(fontsize=7, frameon=False)
    panel_title(a2, "(b)")
    fig.suptitle(f"R/t = {ln.attrs['r_over_t']:g}, M/m = 1, N = {ln.attrs['count_long']}, "
                 f"0.1 m/s; {MODEL}", fontsize=8)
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
    fig.suptitle(f"R/t = {vel.attrs['r_over_t']:g}, M/m = 1, {v:g} m/s; {MODEL}",
                 fontsize=8)
    save(fig, stem)


# ----------------------------------------------------------------------------- tables
def table6(mr: xr.Dataset, stem: str | Path, paper: dict | None = None) -> pd.DataFrame:
    rows = []
    for c in mr.case.values:
        key = f"ch4.t6.{c:g}"
        rows.append({"M/m": c,
                     "duration FE law (ms)": 1e3 * float(mr.impulse_duration.sel(
                         case=c, form="tabulated")),
                     "duration power law (ms)": 1e3 * float(mr.impulse_duration.sel(
                         case=c, form="power")),
                     "text (ms)": None if _pv(paper, key) is None else 1e3 * _pv(paper, key)})
    df = pd.DataFrame(rows)
    df["difference (%)"] = 100 * (df["duration FE law (ms)"] / df["text (ms)"] - 1)
    df["contact time FE law (ms)"] = [1e3 * float(mr.contact_time.sel(case=c, form="tabulated"))
                                      for c in mr.case.values]
    return write_table(df, stem, f"Zhang Table 6 beside the {MODEL}: the 5 % width of the "
                       "impactor-particle 1 contact force's first hump; the contact time "
                       "(first touch to first separation; blank: still touching at the "
                       "end of the run) beside it.")


def table7(th: xr.Dataset, stem: str | Path, paper: dict | None = None) -> pd.DataFrame:
    rows = []
    for c in th.case.values:
        rows.append({"R/t": c,
                     "mu(16) FE law": float(th.mu.sel(case=c, form="tabulated",
                                                      particle=16)),
                     "mu(16) power law": float(th.mu.sel(case=c, form="power", particle=16)),
                     "text": _pv(paper, f"ch4.t7.rt{c:g}")})
    df = pd.DataFrame(rows)
    df["difference (%)"] = 100 * (df["mu(16) FE law"] / df["text"] - 1)
    return write_table(df, stem, f"Zhang Table 7 beside the {MODEL}, 1 m/s, M/m = 1.")


def table8(ln: xr.Dataset, stem: str | Path, paper: dict | None = None) -> pd.DataFrame:
    rows = []
    for c in ln.case.values:
        kind, val = str(c).split("=")
        key = f"ch4.t8.v{float(val):g}" if kind == "velocity" else f"ch4.t8.mr{float(val):g}"
        rows.append({"case": str(c), "optimum (particles)": float(ln.optimum.sel(case=c)),
                     "fit error": float(ln.optimum_err.sel(case=c)),
                     "text": _pv(paper, key),
                     "note": str(ln.optimum_note.sel(case=c).values)})
    df = pd.DataFrame(rows)
    return write_table(df, stem, f"Zhang Table 8 beside the {MODEL}: position of the "
                       "largest mu* of the Eq. 51 fit, N = 20 chains (R/t = 20).")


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
           tx: xr.Dataset, val: xr.Dataset, st: xr.Dataset, yield_velocity: float,
           spread_max: float) -> dict:
    """Pipeline values for the ch4 ids of config/paper_values.yaml."""
    out: dict = {}
    tab = "tabulated"
    for v, key in ((0.1, "v0.1"), (0.5, "v0.5"), (1.0, "v1"), (10.0, "v10")):
        if v in vel.case.values:
            d = vel.sel(case=v, form=tab)
            out[f"ch4.mu16.{key}"] = {
                "value": float(d.mu.sel(particle=16)),
                "note": f"{MODEL}: first-hump maxima of the particle force, particle 16 "
                        f"over 1 (power-law fit: "
                        f"{float(vel.mu.sel(case=v, form='power', particle=16)):.4f})"
                        + (f"; {int(d.links_beyond_range)} links beyond the calibrated "
                           "range" if int(d.links_beyond_range) else "")}
    upto = int(vel.attrs["report_up_to"])
    base = vel.sel(case=vel.case.values[0], form=tab)
    out["ch4.width_start"] = {"value": float(base.L_s.sel(particle=2)),
                              "note": f"{MODEL}: L_s = T_s V_s at particle 2, "
                                      f"{float(vel.case.values[0]):g} m/s"}
    out["ch4.width_end"] = {"value": float(base.L_s.sel(particle=upto)),
                            "note": f"{MODEL}: L_s at particle {upto}"}
    Vs = vel.V_s.sel(form=tab).values
    spread = float((Vs.max() - Vs.min()) / Vs.mean())
    out["ch4.speed_amplitude_independent"] = {
        "value": "holds" if spread < spread_max else "does not hold",
        "note": f"{MODEL}: V_s over {vel.case.values.min():g}-{vel.case.values.max():g} m/s "
                f"spreads {100 * spread:.2f} % ({Vs.min():.1f}-{Vs.max():.1f} m/s), "
                f"threshold {100 * spread_max:g} %"}
    for c in mr.case.values:
        out[f"ch4.t6.{c:g}"] = {"value": float(mr.impulse_duration.sel(case=c, form=tab)),
                                "note": f"{MODEL}: 5 % width of the impactor contact pulse"}
    for c in th.case.values:
        out[f"ch4.t7.rt{c:g}"] = {"value": float(th.mu.sel(case=c, form=tab, particle=16)),
                                  "note": f"{MODEL}, 1 m/s"}
    for c in ln.case.values:
        kind, val = str(c).split("=")
        key = f"ch4.t8.v{float(val):g}" if kind == "velocity" else f"ch4.t8.mr{float(val):g}"
        why = str(ln.optimum_note.sel(case=c).values)
        out[key] = {"value": float(ln.optimum.sel(case=c)),
                    "note": f"{MODEL}: " + (why or "peak of the Eq. 51 fit, +- "
                                            f"{float(ln.optimum_err.sel(case=c)):.2f}")}
    appj = st.velocity.values <= 1.0  # App. J's cases (App. K's 10 m/s apart)
    if appj.any():
        k = int(np.argmax(np.where(appj, st.von_mises.values, -np.inf)))
        out["ch4.appJ.mises"] = {
            "value": float(st.von_mises[k]),
            "note": f"{MODEL}: FE section stress at the run's peak link force "
                    f"{float(st.F_peak[k]):.1f} N (R/t {float(st.r_over_t[k]):g}, "
                    f"{float(st.velocity[k]):g} m/s, M/m {float(st.mass_ratio[k]):g})"}
        out["ch4.appJ.deformation"] = {
            "value": float(st.d_max[k]),
            "note": f"{MODEL}: largest link approach of that run (one tube's "
                    "diametral compression)"}
    out["ch4.v_yield"] = {"value": float(yield_velocity),
                          "note": "Y / sqrt(E rho) with Y = 270 MPa and the material's "
                                  "E, rho"}
    return out


def trends(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset) -> dict:
    """The qualitative statements of sec. 4.1.3, each checked: (holds, explanation)."""
    tab = "tabulated"
    out = {}
    mu_v = [float(vel.mu.sel(case=v, form=tab, particle=16)) for v in vel.case.values]
    out["mitigation stronger at higher velocity"] = (
        bool(np.all(np.diff(mu_v) < 0)), "mu(16) over "
        + ", ".join(f"{float(v):g}" for v in vel.case.values) + " m/s: "
        + ", ".join(f"{m:.4f}" for m in mu_v))
    mu_t = [float(th.mu.sel(case=c, form=tab, particle=16)) for c in th.case.values]
    out["mitigation stronger at higher R/t"] = (
        bool(np.all(np.diff(mu_t) < 0)), "mu(16) over R/t "
        + ", ".join(f"{float(v):g}" for v in th.case.values) + ": "
        + ", ".join(f"{m:.4f}" for m in mu_t))
    pv = [float(ln.optimum.sel(case=c)) for c in ln.case.values
          if str(c).startswith("velocity")]
    pm = [float(ln.optimum.sel(case=c)) for c in ln.case.values
          if str(c).startswith("mass_ratio")]
    # NaN (no interior maximum) fails the comparison: the statement does not hold
    out["optimum closer with velocity"] = (bool(np.all(np.diff(pv) < 0)),
                                           "optimum " + ", ".join(f"{p:.2f}" for p in pv))
    out["optimum farther with M/m"] = (bool(np.all(np.diff(pm) > 0)),
                                       "optimum " + ", ".join(f"{p:.2f}" for p in pm)
                                       + " (nan: mu* without an interior maximum)")
    return out


def table_trends(vel: xr.Dataset, mr: xr.Dataset, th: xr.Dataset, ln: xr.Dataset,
                 stem: str | Path) -> pd.DataFrame:
    """The qualitative statements of sec. 4.1.3, each checked by :func:`trends`."""
    rows = [{"statement (Zhang sec. 4.1.3)": k, "holds": "yes" if ok else "no",
             "measured": why} for k, (ok, why) in trends(vel, mr, th, ln).items()]
    return write_table(pd.DataFrame(rows), stem, f"Checked on the {MODEL}.")


def fig24b(val: xr.Dataset, stem: str | Path) -> None:
    """Fig. 24(b), simulation half: contact forces at the four film sensors."""
    fig, ax = plt.subplots(figsize=(5.4, 3.4), constrained_layout=True)
    t = 1e3 * val.time.values
    for k, s in enumerate(val.sensor.values):
        ax.plot(t, val.contact_force.sel(sensor=s), color=f"C{k}",
                label=f"particles {int(s)}-{int(s) + 1}")
    ax.set(xlabel="time (ms)", ylabel="contact force (N)")
    ax.legend(fontsize=7, frameon=False)
    ax.set_title(f"R/t = {val.attrs['r_over_t']:g}, N = 20, PTFE ball at "
                 f"{val.attrs['velocity']:g} m/s (Hertz); {MODEL}", fontsize=8)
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
    ref = _pv(paper, "ch4.appJ.mises")
    if ref is not None:
        ax.axhline(ref / 1e6, color="0.4", ls=":", label=f"text's worst: {ref / 1e6:.0f} MPa")
    ax.set_xticks(x, labels, fontsize=7)
    top = 8.0 * max(st.attrs["yield_stress"], float(st.von_mises.max())) / 1e6
    ax.set(ylabel="largest von Mises stress (MPa)", yscale="log", ylim=(None, top))
    ax.legend(fontsize=7, frameon=False, loc="upper left", ncol=2)
    ax.set_title(f"App. J worst cases; {MODEL}, stress from the FE section", fontsize=8)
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
                 f"vertical, weight relaxed before the impact; {MODEL}", fontsize=8)
    save(fig, stem)
