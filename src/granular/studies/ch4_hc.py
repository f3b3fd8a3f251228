"""Chapter 4.1: chains of hollow 6061-T6 cylinders (Zhang sec. 4.1, App. I-K).

Every chain: N tubes (2R = 19.05 mm, length 19.05 mm, R/t given) in a row ending on a
rigid wall, struck by a tube of the same geometry whose mass is M = (M/m) m (the text
sets M through the impactor's density). The links follow the plane-strain FE
calibration of the tube (``inputs[0]``, results/contact_laws/tubes_al6061.nc; a link
reads the curve at the centre-to-centre approach, the wall contact at the cylinder-wall
approach, granular.mechanics.calibrated), either as the FE curve itself
(``tabulated``) or as its fitted power law (``power``); every study runs both.

Measures (SPEC sec. 0, Zhang sec. 4.1.3.1), all on the *particle force*
``(F_left + F_right)/2`` of particle i (1..N):

* ``F_m(i)``: its first-hump maximum (:func:`granular.measures.humps.first_hump`); the
  force mitigation ratio ``mu(i) = F_m(i) / F_m(1)``, reported up to particle N - 4
  (the last four feel the wall);
* ``T_s(i)``: the hump's width between its 5 % points, ``V_s`` from the hump peaks of
  particles 6 and 11, ``L_s = T_s V_s`` in units of R;
* ``KE*(i, t) = KE_i(t) / max_t KE_1``;
* impulse duration (Table 6): the 5 % width of the first hump of the impactor-particle 1
  contact force (a heavy impactor stays in touch long after its pulse has passed, so
  the contact time, also stored, is not the pulse's duration).

Every study function takes ``(cfg, materials=None, inputs=...)``.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.results import RunResult
from granular.io.dataset import study_attrs
from granular.io.progress import progress
from granular.measures import waves
from granular.measures.humps import first_hump, hump_width
from granular.measures.mitigation import optimum
from granular.mechanics.calibrated import calibrated_range, geometry_of, law_spec
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies.common import ChapterScene, int_list, integer, within

__all__ = ["chain_scene", "numerics_scene", "measure", "velocity", "mass_ratio", "thickness",
           "length",
           "validation", "stress", "gravity",
           "text_exponent", "FORMS"]


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Chapter 4.1: every chain has at least 15 particles (the speed is taken between
    particles 6 and 11 and mu is reported up to N - 4, through particle 16 at N = 20);
    ``mass_ratio.probes`` particles in [1, N - 4]."""
    val = cfg.get("validation")
    if isinstance(val, dict) and "sensors" in val and "count" in val:
        n = int(val["count"])
        within(int_list(val["sensors"], "validation.sensors"), "validation.sensors", 1, n - 1,
                f"contacts between particles of the {n}-particle chain")
    for study in ("velocity", "mass_ratio", "thickness", "length", "text_exponent",
                  "stress", "gravity"):
        block = cfg.get(study)
        if not isinstance(block, dict):
            continue
        for key in ("count", "count_long"):
            if key in block:
                n = integer(block[key], f"{study}.{key}")
                within([n], f"{study}.{key}", 15, 10**5,
                        "particles (speed between 6 and 11, mu up to N - 4)", False)
        if study == "mass_ratio" and "probes" in block and "count" in block:
            n = int(block["count"])
            probes = int_list(block["probes"], "mass_ratio.probes")
            within(probes, "mass_ratio.probes", 1, n - 4,
                    f"particles of the {n}-particle chain before the last four")


FORMS = ("tabulated", "power")
#: the chapter's step, set from the work-precision study (target numerics, scene
#: ch4_hollow: R/t = 20, 1 m/s on the FE curve): velocity Verlet at safety 400 gives
#: 1.06e-6 in the peak forces, safety 800 2.6e-7, so the chapter runs at 800 (the
#: cheapest meeting 1e-6 among the study's steps)
SAFETY = 800.0


def _calibration(inputs) -> xr.Dataset:
    if not inputs:
        raise SceneError("ch4_hc", "needs the tube calibration dataset "
                                   "(results/contact_laws/tubes_al6061.nc)")
    with xr.open_dataset(inputs[0]) as f:
        return f.load()


def _material(cfg: dict, materials: dict[str, Material] | None) -> Material:
    table = materials or load_materials()
    try:
        return table[cfg["material"]]
    except KeyError:
        raise SceneError("ch4_hc.chain.material", f"unknown material {cfg['material']!r}"
                         ) from None


def chain_scene(cal: xr.Dataset, cfg: dict, mat: Material, r_over_t: float, count: int,
                velocity: float, mass_ratio: float, form: str, duration: float,
                law: dict | None = None) -> tuple[dict, float]:
    """Scene mapping of one hollow-cylinder chain, and the particle mass [kg].

    ``law`` overrides the calibrated link law (the wall keeps the calibrated wall law
    of the same form unless ``law`` is given, then both use it scaled by 2^n).
    """
    a, length = float(cfg["a"]), float(cfg["length"])
    geometry_of(cal, r_over_t)  # the calibration must hold this R/t
    R = a / 2
    t = R / r_over_t
    m = mat.rho * math.pi * (R**2 - (R - t) ** 2) * length
    link = law if law is not None else law_spec(cal, r_over_t, "link", form)
    if law is None:
        wall = law_spec(cal, r_over_t, "wall", form)
    else:
        wall = {"k": law["k"] * 2.0 ** law["n"], "n": law["n"]}
    sc = {
        "name": f"ch4_hc R/t={r_over_t:g} N={count} v={velocity:g} M/m={mass_ratio:g} {form}",
        "particles": [{"shape": "hollow_cylinder", "material": cfg["material"],
                       "diameter": a, "length": length, "thickness": t,
                       "count": int(count), "contact": link}],
        # the impactor: a tube of the same geometry, its mass set as through its density
        "striker": {"shape": "cylinder", "material": cfg["material"], "diameter": a,
                    "length": length, "mass": mass_ratio * m, "velocity": float(velocity),
                    "contact": link},
        "end": {"type": "wall", "material": "rigid", "contact": wall},
        "duration": float(duration),
        "numerics": {"safety": SAFETY},
        "record": {"contacts": "all", "particles": list(range(1, count + 1)),
                   "series": ["contact_force", "velocity"],
                   "interval": float(cfg["record_interval"])},
    }
    return sc, m


def numerics_scene(spec: dict, table: dict[str, Material], inputs=(), key: str = "hollow"
                   ) -> ChapterScene:
    """One chain of the chapter (:func:`chain_scene`) for the work-precision study.

    Parameters
    ----------
    spec : dict
        ``{r_over_t, count, velocity, mass_ratio, form, duration, chain}``: ``chain`` the
        chapter's ``chain`` block, ``form`` one of :data:`FORMS` (the FE curve itself or
        its power fit).
    table : dict
        Material table.
    inputs : sequence of str
        The tube calibration dataset (results/contact_laws/<calibration>.nc).
    key : str
        Where the entry sits in the config (for messages).
    """
    if not inputs:
        raise SceneError(key, "needs the tube calibration dataset "
                              f"(results/contact_laws/{spec.get('calibration')}.nc) as the "
                              "rule's input")
    with xr.open_dataset(inputs[0]) as f:
        cal = f.load()
    chain = dict(spec["chain"])
    if chain.get("material") not in table:
        raise SceneError(f"{key}.chain.material", f"unknown material {chain.get('material')!r}")
    form = str(spec.get("form", "tabulated"))
    if form not in FORMS:
        raise SceneError(f"{key}.form", f"must be one of {FORMS}, got {form!r}")
    raw, _m = chain_scene(cal, chain, table[chain["material"]], float(spec["r_over_t"]),
                          int(spec["count"]), float(spec["velocity"]),
                          float(spec.get("mass_ratio", 1.0)), form, float(spec["duration"]))
    sc = build_scene(raw, table)
    return ChapterScene([sc.system], sc.duration, sc.numerics, sc.hash)


def measure(res: RunResult, count: int, a: float, thr: float, probes=(6, 11)) -> dict:
    """The chapter's measures from one run (see the module doc)."""
    t = res.time
    F = res.contact_force  # (R, N + 1): contact k joins bodies k and k + 1
    pf = 0.5 * (F[:, :count] + F[:, 1:count + 1])  # particles 1..N
    humps = [first_hump(t, pf[:, i], thr) for i in range(count)]
    Fm = np.array([h.peak for h in humps])
    Ts = np.array([hump_width(t, pf[:, i], humps[i], 0.05) for i in range(count)])
    i, j = probes
    Vs = waves.speed_from_peaks(humps[i - 1].t_peak, humps[j - 1].t_peak, (j - i) * a)
    v = res.velocity  # (R, N)
    m = res.system.mass[1:count + 1]
    ke = 0.5 * m[None, :] * v**2
    ke_star = ke / ke[:, 0].max()
    s = res.system
    ke_in = 0.5 * s.mass[0] * s.v0[0] ** 2 / ke[:, 0].max()  # the impactor's, at t = 0
    touching = F[:, 0] > 0
    contact_time = np.nan  # NaN: the impactor still touches at the end of the run
    if touching.any():
        k0 = int(np.argmax(touching))
        after = np.flatnonzero(~touching[k0:])
        if after.size:
            contact_time = t[k0 + after[0]] - t[k0]
    h0 = first_hump(t, F[:, 0], thr)
    dur = hump_width(t, F[:, 0], h0, 0.05)
    return {"pf": pf, "Fm": Fm, "mu": Fm / Fm[0], "Ts": Ts, "Vs": Vs,
            "Ls": Ts * Vs / (a / 2), "ke_star": ke_star, "duration": dur,
            "contact_time": contact_time, "ke_input_star": ke_in,
            "t_peak": np.array([h.t_peak for h in humps])}


def _duration(cfg: dict, count: int) -> float:
    return float(cfg["duration_per_particle"]) * count


def _run(cal, cfg, mat, rt, count, v, mr, form, results, hashes, law=None) -> dict:
    sc_map, m = chain_scene(cal, cfg, mat, rt, count, v, mr, form, _duration(cfg, count),
                            law)
    sc = build_scene(sc_map)
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    results.append(res)
    hashes.append(sc.hash)
    out = measure(res, count, float(cfg["a"]), float(cfg["hump_threshold"]))
    out["time"] = res.time
    out["beyond"] = int(res.beyond_range.size)
    out["d_max"] = float(np.max(res.dmax[np.isfinite(res.dmax)]))
    out["energy_error"] = res.energy_error
    out["mass"] = m
    return out


def _merge(cfg: dict) -> dict:
    out = dict(cfg.get("chain", {}))
    out.update({k: v for k, v in cfg.items() if k != "chain"})
    return out


def _per_case(cases: list, key: str, runs: dict, count: int, extra=None,
              maps: bool = False, probes: list[int] | None = None) -> xr.Dataset:
    """Assemble a dataset over (case, form): scalars and per-particle measures; maps of
    the tabulated runs on their common time grid."""
    p = np.arange(1, count + 1)
    data = {
        "mu": (("case", "form", "particle"), np.array([[runs[c, f]["mu"] for f in FORMS]
                                                       for c in cases]),
               {"units": "1", "long_name": "force mitigation ratio F_m(i)/F_m(1)"}),
        "F_m": (("case", "form", "particle"), np.array([[runs[c, f]["Fm"] for f in FORMS]
                                                        for c in cases]),
                {"units": "N", "long_name": "first-hump maximum of the particle force"}),
        "T_s": (("case", "form", "particle"), np.array([[runs[c, f]["Ts"] for f in FORMS]
                                                        for c in cases]),
                {"units": "s", "long_name": "5 % width of the particle-force hump"}),
        "L_s": (("case", "form", "particle"), np.array([[runs[c, f]["Ls"] for f in FORMS]
                                                        for c in cases]),
                {"units": "1", "long_name": "wave width T_s V_s in units of R"}),
        "V_s": (("case", "form"), np.array([[runs[c, f]["Vs"] for f in FORMS]
                                            for c in cases]),
                {"units": "m s-1", "long_name": "speed between the humps of particles "
                                                "6 and 11"}),
        "impulse_duration": (("case", "form"), np.array([[runs[c, f]["duration"]
                                                          for f in FORMS] for c in cases]),
                             {"units": "s", "long_name": "5 % width of the impactor "
                                                         "contact force's first hump"}),
        "contact_time": (("case", "form"), np.array([[runs[c, f]["contact_time"]
                                                      for f in FORMS] for c in cases]),
                         {"units": "s", "long_name": "impactor-particle 1 contact time "
                                                     "(NaN: still touching at the end)"}),
        "ke_input_star": (("case", "form"), np.array([[runs[c, f]["ke_input_star"]
                                                       for f in FORMS] for c in cases]),
                          {"units": "1", "long_name": "impactor's initial KE / max KE_1"}),
        "links_beyond_range": (("case", "form"), np.array([[runs[c, f]["beyond"]
                                                            for f in FORMS] for c in cases]),
                               {"units": "1", "long_name": "links past the calibrated "
                                                           "approach"}),
        "d_max": (("case", "form"), np.array([[runs[c, f]["d_max"] for f in FORMS]
                                              for c in cases]),
                  {"units": "m", "long_name": "largest link approach of the run"}),
        "energy_error": (("case", "form"), np.array([[runs[c, f]["energy_error"]
                                                      for f in FORMS] for c in cases]),
                         {"units": "1", "long_name": "relative energy error"}),
    }
    coords = {"case": (("case",), cases, {"long_name": key}), "form": list(FORMS),
              "particle": p}
    if maps or probes:
        # each run samples at whole steps of its own dt: put all on one time grid
        tab = [runs[c, "tabulated"] for c in cases]
        t_end = min(r["time"][-1] for r in tab)
        step = min(float(np.median(np.diff(r["time"]))) for r in tab)
        tc = np.arange(0.0, t_end + 0.5 * step, step)
        coords["time"] = ("time", tc, {"units": "s"})

        def on_grid(r: dict, y: np.ndarray) -> np.ndarray:
            return np.stack([np.interp(tc, r["time"], y[:, k]) for k in range(y.shape[1])],
                            axis=1)
    if maps:
        data["particle_force"] = (("case", "time", "particle"),
                                  np.array([on_grid(r, r["pf"]) for r in tab]),
                                  {"units": "N", "long_name": "particle force (tabulated "
                                                              "law)"})
        data["ke_star"] = (("case", "time", "particle"),
                           np.array([on_grid(r, r["ke_star"]) for r in tab]),
                           {"units": "1", "long_name": "KE_i / max KE_1 (tabulated law)"})
    if probes:
        coords["probe"] = probes
        cols = np.array(probes) - 1
        data["probe_force"] = (("case", "time", "probe"),
                               np.array([on_grid(r, r["pf"][:, cols]) for r in tab]),
                               {"units": "N", "long_name": "particle force at the probes "
                                                           "(tabulated law)"})
        data["t_peak"] = (("case", "probe"), np.array([r["t_peak"][cols] for r in tab]),
                          {"units": "s", "long_name": "first-hump peak time"})
        data["F_peak"] = (("case", "probe"), np.array([r["Fm"][cols] for r in tab]),
                          {"units": "N", "long_name": "first-hump maximum"})
    if extra:
        data.update(extra)
    ds = xr.Dataset(data, coords=coords)
    ds["mu_gap"] = (ds.mu.sel(form="power") / ds.mu.sel(form="tabulated") - 1).assign_attrs(
        units="1", long_name="power-law fit against the FE curve, relative")
    return ds


def _study(cfg, materials, inputs, key, cases, rt_of, v_of, mr_of, count, name,
           maps=False, probes=None):
    cfg = _merge(cfg)
    cal = _calibration(inputs)
    mat = _material(cfg, materials)
    results, hashes, runs = [], [], {}
    for c in progress(cases, name):
        for f in FORMS:
            runs[c, f] = _run(cal, cfg, mat, rt_of(c), count, v_of(c), mr_of(c), f,
                              results, hashes)
    ds = _per_case(cases, key, runs, count, maps=maps, probes=probes)
    ds.attrs.update(study_attrs(results, hashes, name))
    ds.attrs.update({"key": key, "count": count, "a": float(cfg["a"]),
                     "calibration": str(inputs[0]),
                     "mass_particle": runs[cases[0], FORMS[0]]["mass"],
                     "report_up_to": count - 4})
    return ds, cal, cfg, mat


# ----------------------------------------------------------------------------- studies
def velocity(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
             ) -> xr.Dataset:
    """Figs. 24(c, d), 25, 26, 65: R/t = 20, M/m = 1, N = 20 at each impact velocity."""
    c = _merge(cfg)
    vs = [float(v) for v in c["velocities"]]
    ds, cal, cfg2, _ = _study(cfg, materials, inputs, "impact velocity [m/s]", vs,
                              lambda _: float(c["r_over_t"]), lambda v: v,
                              lambda _: float(c["mass_ratio"]), int(c["count"]),
                              "ch4_hc velocity", maps=True)
    d_cal, f_cal = calibrated_range(cal, float(c["r_over_t"]), "link")
    ds.attrs.update({"r_over_t": float(c["r_over_t"]), "calibrated_approach": d_cal,
                     "calibrated_force": f_cal})
    return ds


def mass_ratio(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
               ) -> xr.Dataset:
    """Fig. 27, Table 6: R/t = 20, 0.1 m/s, N = 20, M/m = 0.2 ... 10."""
    c = _merge(cfg)
    mrs = [float(x) for x in c["mass_ratios"]]
    ds, *_ = _study(cfg, materials, inputs, "impactor-to-particle mass ratio", mrs,
                    lambda _: float(c["r_over_t"]), lambda _: float(c["velocity"]),
                    lambda x: x, int(c["count"]), "ch4_hc mass ratio",
                    probes=[int(p) for p in c["probes"]])
    ds.attrs.update({"r_over_t": float(c["r_over_t"]), "velocity": float(c["velocity"])})
    return ds


def thickness(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
              ) -> xr.Dataset:
    """Figs. 29, 30, Table 7: R/t = 2, 4, 16, 20 at 1 m/s, M/m = 1, N = 20."""
    c = _merge(cfg)
    rts = [float(x) for x in c["r_over_t"]]
    ds, *_ = _study(cfg, materials, inputs, "R/t", rts, lambda x: x,
                    lambda _: float(c["velocity"]), lambda _: float(c["mass_ratio"]),
                    int(c["count"]), "ch4_hc thickness", maps=True)
    ds.attrs.update({"velocity": float(c["velocity"])})
    return ds


def length(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
           ) -> xr.Dataset:
    """Fig. 31 and Table 8: the N = 50 chain (Eqs. 50, 51) and the optimum position of
    N = 20 chains against impact velocity and mass ratio."""
    c = _merge(cfg)
    cal = _calibration(inputs)
    mat = _material(c, materials)
    results, hashes = [], []
    rt = float(c["r_over_t"])
    long = _run(cal, c, mat, rt, int(c["count_long"]), float(c["velocity"]), 1.0,
                "tabulated", results, hashes)
    nl = int(c["count_long"])
    upto = nl - 4
    pos = np.arange(2, upto + 1)
    fit = optimum(long["mu"][1:upto], pos)
    cases = [("velocity", float(v), 1.0) for v in c["velocities"]] + [
        ("mass_ratio", float(c["velocity"]), float(m)) for m in c["mass_ratios"]]
    peaks, perr, labels, whys = [], [], [], []
    n20 = int(c["count"])
    for kind, v, mr in progress(cases, "ch4_hc optimum"):
        r = _run(cal, c, mat, rt, n20, v, mr, "tabulated", results, hashes)
        o = optimum(r["mu"][1:n20 - 4], np.arange(2, n20 - 3))
        peaks.append(o["peak"])
        perr.append(o["peak_err"])
        whys.append(o["why"])
        labels.append(f"{kind}={v if kind == 'velocity' else mr:g}")
    p = np.arange(1, nl + 1)
    ds = xr.Dataset(
        {"mu": (("particle",), long["mu"], {"units": "1", "long_name":
                                            "force mitigation ratio, N = 50"}),
         "mu_star": (("position",), fit["mu_star"], {"units": "1", "long_name":
                                                     "(1 - mu)/N*"}),
         "optimum": (("case",), peaks, {"units": "1", "long_name":
                                        "position of the largest fitted mu* (particles)"}),
         "optimum_err": (("case",), perr, {"units": "1", "long_name":
                                           "its standard error from the fit"}),
         "optimum_note": (("case",), whys)},
        coords={"particle": p, "position": pos, "case": labels},
    )
    for k in ("y", "z", "mu0", "B", "b", "w", "peak"):
        ds.attrs[f"fit_{k}"] = float(fit[k])
        ds.attrs[f"fit_{k}_err"] = float(fit[f"{k}_err"])
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc length"))
    ds.attrs.update({"r_over_t": rt, "count_long": nl, "report_up_to": upto})
    return ds


def text_exponent(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
                  ) -> xr.Dataset:
    """The velocity and thickness cases with the text's exponent: the power law with
    ``n`` from config (0.985 for R/t = 5.77, sec. 4.1.2, the only value the text
    gives) and ``k`` through the FE force at the middle of the calibrated range,
    beside the FE curve; how much of a mu gap the exponent closes."""
    c = _merge(cfg)
    cal = _calibration(inputs)
    mat = _material(c, materials)
    n = float(c["n"])
    results, hashes = [], []
    rows = []
    for rt, v in progress([(float(a), float(b)) for a, b in c["cases"]], "ch4_hc text n"):
        g = geometry_of(cal, rt)
        d = 2.0 * g.w.values
        F = g.force.values
        mid = d.size // 2
        law = {"k": float(F[mid] / d[mid] ** n), "n": n}
        fe = _run(cal, c, mat, rt, int(c["count"]), v, 1.0, "tabulated", results, hashes)
        tx = _run(cal, c, mat, rt, int(c["count"]), v, 1.0, "power", results, hashes,
                  law=law)
        rows.append((rt, v, fe["mu"][15], tx["mu"][15]))
    ds = xr.Dataset({"mu16_fe": (("case",), [r[2] for r in rows], {"units": "1"}),
                     "mu16_text_n": (("case",), [r[3] for r in rows], {"units": "1"}),
                     "r_over_t": (("case",), [r[0] for r in rows], {"units": "1"}),
                     "velocity": (("case",), [r[1] for r in rows], {"units": "m s-1"})},
                    coords={"case": np.arange(len(rows))})
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc text exponent"))
    ds.attrs["n_text"] = n
    return ds


def validation(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
               ) -> xr.Dataset:
    """Fig. 24(b), simulation half: the experiment's chain (sec. 4.1.1.1).

    N = 20 tubes of R/t = 5.77 and mass 5.00 g (the text's, measured; the calibration's
    density gives a little less) on a rigid base, struck by a PTFE ball (15.88 mm,
    4.50 g) at 0.30 m/s. The ball's contact is Hertz's sphere on a cylinder's side
    (equivalent radius, granular.laws.contact.hertz_sphere_cylinder): the PTFE is 47
    times softer than the aluminium, so its indentation dwarfs the tube's ring
    compliance (at the peak force about 4 um of ring against 20 um of Hertz), which is
    left out. Gravity is off (Fig. 63 is the study of it). Contact forces between
    particles 1-2, 3-4, 6-7 and 8-9 (the film sensors).
    """
    c = _merge(cfg)
    cal = _calibration(inputs)
    rt = float(c["r_over_t"])
    count = int(c["count"])
    law = law_spec(cal, rt, "link", "tabulated")
    wall = law_spec(cal, rt, "wall", "tabulated")
    a, length = float(c["a"]), float(c["length"])
    st = c["striker"]
    sensors = [int(s) for s in c["sensors"]]
    sc_map = {
        "name": "ch4_hc validation",
        "particles": [{"shape": "hollow_cylinder", "material": c["material"], "diameter": a,
                       "length": length, "thickness": a / 2 / rt, "count": count,
                       "mass": float(c["particle_mass"]), "contact": law}],
        "striker": {"shape": "sphere", "material": st["material"],
                    "diameter": float(st["diameter"]), "mass": float(st["mass"]),
                    "velocity": float(st["velocity"])},
        "end": {"type": "wall", "material": "rigid", "contact": wall},
        "duration": float(c["duration"]),
        "record": {"contacts": sensors, "series": ["contact_force"],
                   "interval": float(c["record_interval"])},
    }
    # the ball on the first tube: Hertz sphere on a cylinder's side (stated above)
    from granular.laws.contact import hertz_sphere_cylinder

    table = materials or load_materials()
    hz = hertz_sphere_cylinder(table[st["material"]], float(st["diameter"]) / 2,
                               table[c["material"]], a / 2)
    sc_map["striker"]["contact"] = {"k": hz.K, "n": 1.5}
    sc = build_scene(sc_map, table)
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    ds = xr.Dataset(
        {"contact_force": (("time", "sensor"), res.contact_force,
                           {"units": "N", "long_name": "contact force at the film sensor"})},
        coords={"time": ("time", res.time, {"units": "s"}),
                "sensor": ("sensor", sensors, {"long_name": "contact k, particles k-k+1"})})
    ds.attrs.update(study_attrs([res], [sc.hash], "ch4_hc validation"))
    ds.attrs.update({"r_over_t": rt, "striker_K": hz.K, "velocity": float(st["velocity"])})
    return ds


def stress(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
           ) -> xr.Dataset:
    """App. J (Fig. 64(b) analogue): the largest stress in the chain's worst cases.

    The peak force of each link is put through the calibration's own stress curve
    (largest von Mises stress of the FE section against its force, interpolated; past
    the calibrated range it is extrapolated linearly and flagged) and set against the
    yield stress. The largest link approach stands for the particle's deformation.
    """
    c = _merge(cfg)
    cal = _calibration(inputs)
    mat = _material(c, materials)
    results, hashes, rows = [], [], []
    for rt, v, mr in progress([tuple(float(x) for x in r) for r in c["cases"]],
                              "ch4_hc stress"):
        r = _run(cal, c, mat, rt, int(c["count"]), v, mr, "tabulated", results, hashes)
        res = results[-1]
        F_peak = float(np.max(res.contact_force[:, :-1]))  # links between bodies
        g = geometry_of(cal, rt)
        F_cal, vm_cal = g.force.values, g.vm_max.values
        beyond = F_peak > F_cal[-1]
        if beyond:
            slope = (vm_cal[-1] - vm_cal[-2]) / (F_cal[-1] - F_cal[-2])
            vm = float(vm_cal[-1] + slope * (F_peak - F_cal[-1]))
        else:
            vm = float(np.interp(F_peak, np.concatenate([[0.0], F_cal]),
                                 np.concatenate([[0.0], vm_cal])))
        rows.append((rt, v, mr, F_peak, vm, float(r["d_max"]), int(beyond)))
    arr = np.array(rows)
    Y = float(c["yield_stress"])
    ds = xr.Dataset(
        {"r_over_t": (("case",), arr[:, 0], {"units": "1"}),
         "velocity": (("case",), arr[:, 1], {"units": "m s-1"}),
         "mass_ratio": (("case",), arr[:, 2], {"units": "1"}),
         "F_peak": (("case",), arr[:, 3], {"units": "N", "long_name":
                                           "largest link force of the run"}),
         "von_mises": (("case",), arr[:, 4], {"units": "Pa", "long_name":
                                              "largest von Mises stress (FE curve)"}),
         "d_max": (("case",), arr[:, 5], {"units": "m", "long_name":
                                          "largest link approach"}),
         "extrapolated": (("case",), arr[:, 6].astype(int), {"units": "1", "long_name":
                          "1: the force is past the calibrated range"})},
        coords={"case": np.arange(len(rows))})
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc stress"))
    ds.attrs["yield_stress"] = Y
    return ds


def gravity(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
            ) -> xr.Dataset:
    """Fig. 63 (App. I): the vertical baseline chain with gravity off and on.

    With gravity on, the chain first rests on the wall under its own weight (the
    static precompression of each contact is the weight above it, relaxed before the
    impact: ``gravity.relaxed`` of the scene format); the impactor falls onto it with
    the impact velocity. Measures as the velocity study, on the dynamic part of the
    particle force (the static weight subtracted).
    """
    c = _merge(cfg)
    cal = _calibration(inputs)
    mat = _material(c, materials)
    rt, v, count = float(c["r_over_t"]), float(c["velocity"]), int(c["count"])
    results, hashes, out = [], [], {}
    for on in (False, True):
        sc_map, m = chain_scene(cal, c, mat, rt, count, v, 1.0, "tabulated",
                                _duration(c, count))
        if on:
            sc_map["gravity"] = {"g": float(c["g"]), "angle_deg": 90.0, "relaxed": True}
        sc = build_scene(sc_map)
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        F = res.contact_force
        static = F[0].copy()  # the relaxed weights at t = 0 (zero without gravity)
        static[0] = 0.0
        pf = 0.5 * (F[:, :count] + F[:, 1:count + 1])
        dyn = pf - 0.5 * (static[:count] + static[1:count + 1])[None, :]
        thr = float(c["hump_threshold"])
        Fm = np.array([first_hump(res.time, dyn[:, i], thr).peak for i in range(count)])
        out[on] = {"mu": Fm / Fm[0], "Fm": Fm, "static": 0.5 * (static[:count]
                                                                 + static[1:count + 1]),
                   "time": res.time, "pf": pf}
    tc = out[False]["time"]
    ds = xr.Dataset(
        {"mu": (("gravity", "particle"), np.array([out[g]["mu"] for g in (False, True)]),
                {"units": "1", "long_name": "mitigation ratio of the dynamic force"}),
         "F_m": (("gravity", "particle"), np.array([out[g]["Fm"] for g in (False, True)]),
                 {"units": "N", "long_name": "first-hump maximum of the dynamic force"}),
         "static_force": (("gravity", "particle"), np.array([out[g]["static"]
                                                              for g in (False, True)]),
                          {"units": "N", "long_name": "particle force at rest (weight)"}),
         "particle_force": (("gravity", "time", "particle"),
                            np.array([np.stack([np.interp(tc, out[g]["time"],
                                                          out[g]["pf"][:, k])
                                                for k in range(count)], axis=1)
                                      for g in (False, True)]),
                            {"units": "N", "long_name": "particle force"})},
        coords={"gravity": ["off", "on"], "particle": np.arange(1, count + 1),
                "time": ("time", tc, {"units": "s"})})
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc gravity"))
    ds.attrs.update({"r_over_t": rt, "velocity": v, "count": count,
                     "report_up_to": count - 4})
    return ds
