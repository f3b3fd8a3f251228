"""Chapter 4.1: chains of hollow 6061-T6 cylinders (Zhang sec. 4.1, App. I-K).

Every chain: N tubes (2R = 19.05 mm, length 19.05 mm, R/t given) in a row ending on a
rigid wall, struck by an impactor of mass M = (M/m) m (the text sets M through the
impactor's density, sec. 4.1.3). The links follow the plane-strain FE calibration of
the tube (``inputs[0]``, results/contact_laws/tubes_al6061.nc; a link reads the curve
at the centre-to-centre approach, the wall contact at the cylinder-wall approach,
granular.mechanics.calibrated), either as the FE curve itself (``tabulated``) or as
its fitted power law (``power``); every study runs both.

The impactor (``chain.impactor``, :func:`impactor_of`): the text's FE model strikes
the chain with a **sphere** (its mesh is graded "from the contact point to the middle
plane of the sphere", sec. 4.1.1.2), whose size and material it does not state for
the parametric studies. The default is the experiment's PTFE ball (2R = 15.88 mm,
sec. 4.1.1.1) with its density set by M/m: the chapter's FE chain is said to be
consistent with the experiment's set-up and was validated with that ball (Fig.
24(b)), and the parametric studies are said to vary only the impactor's density. Its
contact is the sphere's Hertz indentation into the first tube's side in series with
that tube's own half ring compression from the calibration
(:func:`granular.mechanics.calibrated.sphere_on_tube_spec`, the ``series`` law kind).
``shape: tube`` is the earlier reading: a tube of the chain's geometry through the
tube-tube link. The study :func:`impactors` runs the chapter's headline cases under
each reading (PTFE, aluminium and steel spheres, with and without the ring term, and
the tube).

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
from granular.mechanics.calibrated import (
    calibrated_range,
    geometry_of,
    law_spec,
    sphere_on_tube_spec,
)
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies.common import ChapterScene, int_list, integer, within

__all__ = ["chain_scene", "tube_mass", "numerics_scene", "measure", "velocity", "mass_ratio",
           "thickness", "length", "impactor_of", "impactor_law", "impactor_label", "readings",
           "validation", "stress", "gravity",
           "text_exponent", "FORMS", "IMPACTOR_SHAPES", "HERTZ_MODELS"]


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Chapter 4.1: every chain has at least 15 particles (the speed is taken between
    particles 6 and 11 and mu is reported up to N - 4, through particle 16 at N = 20);
    ``mass_ratio.probes`` particles in [1, N - 4]."""
    table = materials or load_materials()
    chain = cfg.get("chain", {})
    if isinstance(chain, dict) and "impactor" in chain:
        impactor_of(chain, table, "chain.impactor")
    rd = cfg.get("readings")
    if isinstance(rd, dict) and isinstance(rd.get("variants"), dict):
        for name, v in rd["variants"].items():
            v = dict(v or {})
            which = v.pop("calibration", "free")
            if which not in ("free", "boxed"):
                raise SceneError(f"readings.variants.{name}.calibration",
                                 f"must be 'free' or 'boxed', got {which!r}")
            spec = {**chain.get("impactor", {}), **v}
            if spec.get("shape") == "tube":
                spec = {"shape": "tube"}
            impactor_of({**chain, "impactor": spec}, table, f"readings.variants.{name}")
        for k, r in enumerate(rd.get("routes", [])):
            if r not in rd["variants"]:
                raise SceneError(f"readings.routes[{k}]", f"{r!r} is not a variant "
                                                          f"({sorted(rd['variants'])})")
    val = cfg.get("validation")
    if isinstance(val, dict) and "sensors" in val and "count" in val:
        n = int(val["count"])
        within(int_list(val["sensors"], "validation.sensors"), "validation.sensors", 1, n - 1,
                f"contacts between particles of the {n}-particle chain")
    for study in ("velocity", "mass_ratio", "thickness", "length", "text_exponent",
                  "stress", "gravity", "readings"):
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


IMPACTOR_SHAPES = ("sphere", "tube")
HERTZ_MODELS = ("equivalent", "elliptical")
#: the impactor when the config gives none: the earlier reading (a tube of the chain's
#: geometry), so that a chain block without the key keeps its old scene
TUBE_IMPACTOR = {"shape": "tube"}


def impactor_of(chain: dict, materials: dict[str, Material] | None = None,
                key: str = "chain.impactor") -> dict:
    """The impactor of a chain block, checked: ``{shape, material, diameter, hertz,
    ring}``.

    ``shape: sphere`` (the text's FE impactor): ``material`` (its E and nu; the density
    follows from M/m), ``diameter`` [m], ``hertz`` (``equivalent`` radius or exact
    ``elliptical`` Hertz, :func:`granular.laws.contact.hertz_sphere_cylinder`),
    ``ring`` (the struck tube's half ring compression in series with the Hertz
    indentation; False: Hertz alone). ``shape: tube``: a tube of the chain's geometry
    through the tube-tube link (no other key). No ``impactor`` key: the tube.

    Raises
    ------
    SceneError
        Naming the key of a bad entry.
    """
    raw = chain.get("impactor", TUBE_IMPACTOR)
    if not isinstance(raw, dict):
        raise SceneError(key, "must be a mapping {shape, material, diameter, hertz, ring}")
    shape = raw.get("shape", "sphere")
    if shape not in IMPACTOR_SHAPES:
        raise SceneError(f"{key}.shape", f"must be one of {list(IMPACTOR_SHAPES)}, got "
                                         f"{shape!r}")
    if shape == "tube":
        extra = sorted(set(raw) - {"shape"})
        if extra:
            raise SceneError(f"{key}.{extra[0]}", "a tube impactor takes no other key (it "
                                                  "is the chain's tube)")
        return {"shape": "tube"}
    allowed = {"shape", "material", "diameter", "hertz", "ring"}
    extra = sorted(set(raw) - allowed)
    if extra:
        raise SceneError(f"{key}.{extra[0]}", f"unknown key; a sphere impactor takes "
                                              f"{sorted(allowed)}")
    table = materials or load_materials()
    mat = raw.get("material")
    if mat not in table:
        raise SceneError(f"{key}.material", f"unknown material {mat!r}")
    try:
        diameter = float(raw.get("diameter"))
    except (TypeError, ValueError):
        raise SceneError(f"{key}.diameter", "must be a number (m)") from None
    if not (math.isfinite(diameter) and 0.0 < diameter < 1.0):
        raise SceneError(f"{key}.diameter", f"must be in (0, 1) m, got {diameter:g}")
    hertz = raw.get("hertz", "equivalent")
    if hertz not in HERTZ_MODELS:
        raise SceneError(f"{key}.hertz", f"must be one of {list(HERTZ_MODELS)}, got "
                                         f"{hertz!r}")
    ring = raw.get("ring", True)
    if not isinstance(ring, bool):
        raise SceneError(f"{key}.ring", f"must be true or false, got {ring!r}")
    return {"shape": "sphere", "material": mat, "diameter": diameter, "hertz": hertz,
            "ring": ring}


def impactor_label(imp: dict) -> str:
    """One line naming an impactor reading, for datasets and captions."""
    if imp["shape"] == "tube":
        return "a tube of the chain's geometry, tube-tube law (M/m through its density)"
    return (f"{imp['material']} sphere, {1e3 * imp['diameter']:g} mm, Hertz "
            f"({imp['hertz']} radius) on the tube's side"
            + (" in series with the tube's half ring compression" if imp["ring"] else
               " alone") + " (M/m through its density)")


def impactor_law(imp: dict, cal: xr.Dataset, r_over_t: float, tube: Material,
                 r_tube: float, materials: dict[str, Material] | None = None,
                 law: dict | None = None) -> dict:
    """Scene law of a sphere impactor on the first tube (see the module docstring).

    ``law``: a power-law link law ``{k, n}`` in place of the calibration (the text's
    exponent); its half compression ``(F / (2^n k))^(1/n)`` is then the ring part.
    """
    table = materials or load_materials()
    sphere = table[imp["material"]]
    rs = 0.5 * float(imp["diameter"])
    if law is not None:
        spec = sphere_on_tube_spec(None, sphere, rs, tube, r_tube, imp["hertz"])
        if imp["ring"]:
            spec["parts"].append({"k": float(law["k"]) * 2.0 ** float(law["n"]),
                                  "n": float(law["n"])})
        return spec
    g = geometry_of(cal, r_over_t) if imp["ring"] else None
    return sphere_on_tube_spec(g, sphere, rs, tube, r_tube, imp["hertz"])


def tube_mass(mat: Material, a: float, length: float, r_over_t: float) -> float:
    """Mass [kg] of a tube of outer diameter ``a`` [m], ``length`` [m] and wall
    ``t = (a/2) / r_over_t``."""
    R = a / 2
    t = R / r_over_t
    return mat.rho * math.pi * (R**2 - (R - t) ** 2) * length


def chain_scene(cal: xr.Dataset, cfg: dict, mat: Material, r_over_t: float, count: int,
                velocity: float, mass_ratio: float, form: str, duration: float,
                law: dict | None = None, materials: dict[str, Material] | None = None
                ) -> tuple[dict, float]:
    """Scene mapping of one hollow-cylinder chain, and the particle mass [kg].

    ``law`` overrides the calibrated link law (the wall keeps the calibrated wall law
    of the same form unless ``law`` is given, then both use it scaled by 2^n). The
    impactor is ``cfg["impactor"]`` (:func:`impactor_of`); its mass is ``mass_ratio``
    times the tube's.
    """
    a, length = float(cfg["a"]), float(cfg["length"])
    geometry_of(cal, r_over_t)  # the calibration must hold this R/t
    R = a / 2
    t = R / r_over_t
    m = tube_mass(mat, a, length, r_over_t)
    link = law if law is not None else law_spec(cal, r_over_t, "link", form)
    if law is None:
        wall = law_spec(cal, r_over_t, "wall", form)
    else:
        wall = {"k": law["k"] * 2.0 ** law["n"], "n": law["n"]}
    imp = impactor_of(cfg, materials)
    if imp["shape"] == "tube":
        # a tube of the same geometry, its mass set as through its density
        striker = {"shape": "cylinder", "material": cfg["material"], "diameter": a,
                   "length": length, "mass": mass_ratio * m, "velocity": float(velocity),
                   "contact": link}
        tag = ""
    else:
        # a sphere whose density gives M = (M/m) m (sec. 4.1.3)
        striker = {"shape": "sphere", "material": imp["material"],
                   "diameter": imp["diameter"], "mass": mass_ratio * m,
                   "velocity": float(velocity),
                   "contact": impactor_law(imp, cal, r_over_t, mat, R, materials, law)}
        tag = (f" impactor: {imp['material']} sphere {1e3 * imp['diameter']:g} mm "
               f"{'with' if imp['ring'] else 'without'} ring")
    sc = {
        "name": f"ch4_hc R/t={r_over_t:g} N={count} v={velocity:g} M/m={mass_ratio:g} {form}"
                f"{tag}",
        "particles": [{"shape": "hollow_cylinder", "material": cfg["material"],
                       "diameter": a, "length": length, "thickness": t,
                       "count": int(count), "contact": link}],
        "striker": striker,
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
        ``{r_over_t, count, velocity, mass_ratio, form, duration, chain}`` and an
        optional ``impactor`` (:func:`impactor_of`; default an identical tube):
        ``chain`` the chapter's ``chain`` block, ``form`` one of :data:`FORMS` (the FE
        curve itself or its power fit).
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
    # the work-precision scene strikes with an identical tube (config/numerics.yaml)
    # unless it names its own impactor
    chain["impactor"] = spec.get("impactor", TUBE_IMPACTOR)
    if chain.get("material") not in table:
        raise SceneError(f"{key}.chain.material", f"unknown material {chain.get('material')!r}")
    form = str(spec.get("form", "tabulated"))
    if form not in FORMS:
        raise SceneError(f"{key}.form", f"must be one of {FORMS}, got {form!r}")
    raw, _m = chain_scene(cal, chain, table[chain["material"]], float(spec["r_over_t"]),
                          int(spec["count"]), float(spec["velocity"]),
                          float(spec.get("mass_ratio", 1.0)), form, float(spec["duration"]),
                          materials=table)
    sc = build_scene(raw, table)
    return ChapterScene([sc.system], sc.duration, sc.numerics, sc.hash)


def measure(res: RunResult, count: int, a: float, thr: float, probes=(6, 11)) -> dict:
    """The chapter's measures from one run (see the module doc)."""
    t = res.time
    F = res.contact_force  # (R, N + 1): contact k joins bodies k and k + 1
    pf = 0.5 * (F[:, :count] + F[:, 1:count + 1])  # particles 1..N
    humps = [first_hump(t, pf[:, i], thr) for i in range(count)]
    Fm = np.array([h.peak for h in humps])
    # the other reading of the first peak: each hump's first local maximum
    Fm1 = np.array([h.first_max for h in humps])
    Ts = np.array([hump_width(t, pf[:, i], humps[i], 0.05) for i in range(count)])
    i, j = probes
    Vs = waves.speed_from_peaks(humps[i - 1].t_peak, humps[j - 1].t_peak, (j - i) * a)
    try:
        Vs1 = waves.speed_from_peaks(humps[i - 1].t_first_max, humps[j - 1].t_first_max,
                                     (j - i) * a)
    except ValueError:  # the first local maxima do not travel forward
        Vs1 = float("nan")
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
            "Fm_first_max": Fm1, "mu_first_max": Fm1 / Fm1[0], "Vs_first_max": Vs1,
            "Ls_first_max": Ts * Vs1 / (a / 2),
            "contact_time": contact_time, "ke_input_star": ke_in,
            "t_peak": np.array([h.t_peak for h in humps])}


def _duration(cfg: dict, count: int) -> float:
    return float(cfg["duration_per_particle"]) * count


def _run(cal, cfg, mat, rt, count, v, mr, form, results, hashes, law=None,
         materials=None) -> dict:
    sc_map, m = chain_scene(cal, cfg, mat, rt, count, v, mr, form, _duration(cfg, count),
                            law, materials)
    sc = build_scene(sc_map, materials)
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
        "mu_first_max": (("case", "form", "particle"),
                         np.array([[runs[c, f]["mu_first_max"] for f in FORMS]
                                   for c in cases]),
                         {"units": "1", "long_name": "mu from each hump's first local "
                                                     "maximum"}),
        "L_s_first_max": (("case", "form", "particle"),
                          np.array([[runs[c, f]["Ls_first_max"] for f in FORMS]
                                    for c in cases]),
                          {"units": "1", "long_name": "L_s with V_s from the first local "
                                                      "maxima, units of R"}),
        "V_s_first_max": (("case", "form"), np.array([[runs[c, f]["Vs_first_max"]
                                                       for f in FORMS] for c in cases]),
                          {"units": "m s-1", "long_name": "speed between the first local "
                                                          "maxima of particles 6 and 11"}),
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
                              results, hashes, materials=materials)
    ds = _per_case(cases, key, runs, count, maps=maps, probes=probes)
    ds.attrs.update(study_attrs(results, hashes, name))
    ds.attrs.update({"key": key, "count": count, "a": float(cfg["a"]),
                     "calibration": str(inputs[0]),
                     "impactor": impactor_label(impactor_of(cfg, materials)),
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
                "tabulated", results, hashes, materials=materials)
    nl = int(c["count_long"])
    upto = nl - 4
    pos = np.arange(2, upto + 1)
    fit = optimum(long["mu"][1:upto], pos)
    cases = [("velocity", float(v), 1.0) for v in c["velocities"]] + [
        ("mass_ratio", float(c["velocity"]), float(m)) for m in c["mass_ratios"]]
    peaks, perr, labels, whys, peaks1, whys1 = [], [], [], [], [], []
    n20 = int(c["count"])
    for kind, v, mr in progress(cases, "ch4_hc optimum"):
        r = _run(cal, c, mat, rt, n20, v, mr, "tabulated", results, hashes,
                 materials=materials)
        o = optimum(r["mu"][1:n20 - 4], np.arange(2, n20 - 3))
        peaks.append(o["peak"])
        perr.append(o["peak_err"])
        whys.append(o["why"])
        p1, _e1, w1 = _optimum_of(r["mu_first_max"], n20)
        peaks1.append(p1)
        whys1.append(w1)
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
         "optimum_note": (("case",), whys),
         "optimum_first_max": (("case",), peaks1, {"units": "1", "long_name":
                               "the same from mu of the first local maxima"}),
         "optimum_first_max_note": (("case",), whys1)},
        coords={"particle": p, "position": pos, "case": labels},
    )
    for k in ("y", "z", "mu0", "B", "b", "w", "peak"):
        ds.attrs[f"fit_{k}"] = float(fit[k])
        ds.attrs[f"fit_{k}_err"] = float(fit[f"{k}_err"])
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc length"))
    ds.attrs.update({"r_over_t": rt, "count_long": nl, "report_up_to": upto,
                     "impactor": impactor_label(impactor_of(c, materials))})
    return ds


def _optimum_of(mu: np.ndarray, count: int) -> tuple[float, float, str]:
    """Table 8's optimum of one N-particle chain: (position, error, why not)."""
    try:
        o = optimum(mu[1:count - 4], np.arange(2, count - 3))
    except (RuntimeError, ValueError) as exc:  # the Eq. 51 fit did not converge
        return float("nan"), float("nan"), f"the Eq. 51 fit failed: {exc}"
    return float(o["peak"]), float(o["peak_err"]), str(o["why"])


def readings(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
             ) -> xr.Dataset:
    """The chapter's headline numbers under each reading of its set-up (sensitivity).

    ``variants``: name -> impactor entries merged over ``chain.impactor``
    (:func:`impactor_of`; e.g. ``{shape: tube}``, ``{material: steel_ch2, ring:
    false}``) and an optional ``calibration``: ``free`` (the default, ``inputs[0]``) or
    ``boxed`` (the tube compressed inside the text's box, ``inputs[1]``). For each, on
    the FE curve (tabulated): mu(16) at ``velocities`` (R/t =
    ``r_over_t``, M/m = 1), Table 6's impulse durations at ``mass_ratios`` (0.1 m/s),
    Table 7's mu(16) at ``thickness_ratios`` (1 m/s, M/m = 1) and Table 8's optimum
    positions at the velocities and at ``optimum_mass_ratios`` (N = ``count``). A case
    that two of these share runs once.
    """
    c = _merge(cfg)
    cals = {"free": _calibration(inputs)}
    if len(inputs) > 1:
        cals["boxed"] = _calibration(inputs[1:])
    mat = _material(c, materials)
    n = int(c["count"])
    rt0 = float(c["r_over_t"])
    v_tab7 = float(c["thickness_velocity"])
    v_tab6 = float(c["mass_ratio_velocity"])
    vel = [float(x) for x in c["velocities"]]
    mrs = [float(x) for x in c["mass_ratios"]]
    rts = [float(x) for x in c["thickness_ratios"]]
    omrs = [float(x) for x in c["optimum_mass_ratios"]]
    cases = sorted({(v, 1.0, rt0) for v in vel} | {(v_tab6, m, rt0) for m in mrs + omrs}
                   | {(v_tab7, 1.0, r) for r in rts})
    names = list(c["variants"])
    base = dict(c.get("impactor", TUBE_IMPACTOR))
    results, hashes = [], []
    nv, nc = len(names), len(cases)
    mu16 = np.full((nv, nc), np.nan)
    dur = np.full((nv, nc), np.nan)
    ctime = np.full((nv, nc), np.nan)
    Fm1 = np.full((nv, nc), np.nan)
    opt = np.full((nv, nc), np.nan)
    opt_err = np.full((nv, nc), np.nan)
    beyond = np.zeros((nv, nc), dtype=int)
    eerr = np.full((nv, nc), np.nan)
    notes = np.full((nv, nc), "", dtype=object)
    labels = []
    calib = []
    for i, name in enumerate(names):
        spec = {**base, **(c["variants"][name] or {})}
        which = spec.pop("calibration", "free")
        if which not in cals:
            raise SceneError(f"readings.variants.{name}.calibration",
                             f"must be one of {sorted(cals)} (the calibrations given)")
        cal = cals[which]
        calib.append(which)
        if spec.get("shape") == "tube":
            spec = {"shape": "tube"}
        chain = {**c, "impactor": spec}
        imp = impactor_of(chain, materials, f"readings.variants.{name}")
        labels.append(("tube of the chain's geometry (tube-tube law)" if imp["shape"] == "tube"
                       else f"{imp['material']} sphere {1e3 * imp['diameter']:g} mm, Hertz "
                            f"({imp['hertz']}) {'+ ring' if imp['ring'] else 'alone'}")
                      + ("" if which == "free" else f"; {which} tube law"))
        for j, (v, mr, rt) in enumerate(progress(cases, f"ch4_hc reading {name}")):
            r = _run(cal, chain, mat, rt, n, v, mr, "tabulated", results, hashes,
                     materials=materials)
            mu16[i, j] = r["mu"][15]
            dur[i, j] = r["duration"]
            ctime[i, j] = r["contact_time"]
            Fm1[i, j] = r["Fm"][0]
            opt[i, j], opt_err[i, j], notes[i, j] = _optimum_of(r["mu"], n)
            beyond[i, j] = r["beyond"]
            eerr[i, j] = r["energy_error"]
    arr = np.array(cases)
    d = ("variant", "case")
    ds = xr.Dataset(
        {"mu16": (d, mu16, {"units": "1", "long_name": "mu(16), first-hump maxima"}),
         "impulse_duration": (d, dur, {"units": "s", "long_name": "5 % width of the "
                                       "impactor contact force's first hump"}),
         "contact_time": (d, ctime, {"units": "s", "long_name": "impactor-particle 1 "
                                     "contact time (NaN: still touching at the end)"}),
         "F_m1": (d, Fm1, {"units": "N", "long_name": "first-hump maximum of particle 1"}),
         "optimum": (d, opt, {"units": "1", "long_name": "position of the largest fitted "
                                                         "mu* (particles)"}),
         "optimum_err": (d, opt_err, {"units": "1", "long_name": "its standard error"}),
         "optimum_note": (d, notes.astype(str)),
         "links_beyond_range": (d, beyond, {"units": "1", "long_name": "links past the "
                                            "calibrated approach"}),
         "energy_error": (d, eerr, {"units": "1", "long_name": "relative energy error"})},
        coords={"variant": names, "case": np.arange(nc),
                "description": ("variant", labels),
                "calibration": ("variant", calib),
                "velocity": ("case", arr[:, 0], {"units": "m s-1"}),
                "mass_ratio": ("case", arr[:, 1], {"units": "1"}),
                "r_over_t": ("case", arr[:, 2], {"units": "1"})})
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc readings"))
    ds.attrs.update({"count": n, "r_over_t": rt0, "mass_ratio_velocity": v_tab6,
                     "thickness_velocity": v_tab7, "default_impactor":
                     str(impactor_of(c, materials)),
                     "routes": ",".join(str(r) for r in c.get("routes", []))})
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
        fe = _run(cal, c, mat, rt, int(c["count"]), v, 1.0, "tabulated", results, hashes,
                  materials=materials)
        tx = _run(cal, c, mat, rt, int(c["count"]), v, 1.0, "power", results, hashes,
                  law=law, materials=materials)
        rows.append((rt, v, fe["mu"][15], tx["mu"][15]))
    ds = xr.Dataset({"mu16_fe": (("case",), [r[2] for r in rows], {"units": "1"}),
                     "mu16_text_n": (("case",), [r[3] for r in rows], {"units": "1"}),
                     "r_over_t": (("case",), [r[0] for r in rows], {"units": "1"}),
                     "velocity": (("case",), [r[1] for r in rows], {"units": "m s-1"})},
                    coords={"case": np.arange(len(rows))})
    ds.attrs.update(study_attrs(results, hashes, "ch4_hc text exponent"))
    ds.attrs["n_text"] = n
    ds.attrs["impactor"] = impactor_label(impactor_of(c, materials))
    return ds


def validation(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
               ) -> xr.Dataset:
    """Fig. 24(b), simulation half: the experiment's chain (sec. 4.1.1.1).

    N = 20 tubes of R/t = 5.77 and mass 5.00 g (the text's, measured; the calibration's
    density gives a little less) on a rigid base, struck by a PTFE ball (15.88 mm,
    4.50 g) at 0.30 m/s. The ball's contact is Hertz's sphere on a cylinder's side
    (``striker.hertz``: equivalent radius or elliptical) in series with the struck
    tube's half ring compression from the calibration (``striker.ring``; the
    ``series`` law, granular.mechanics.calibrated.sphere_on_tube_spec). The PTFE is
    47 times softer than the aluminium, so its indentation dwarfs the ring's: the run
    is repeated without the ring term and both are stored (``contact_force`` with it,
    ``contact_force_no_ring`` without), so the figure and the attributes say how small
    it is. Gravity is off (Fig. 63 is the study of it). Contact forces between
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
    table = materials or load_materials()
    hertz = str(st.get("hertz", "equivalent"))
    g = geometry_of(cal, rt)
    out = {}
    hashes = []
    for with_ring in (True, False):
        spec = sphere_on_tube_spec(g if with_ring else None, table[st["material"]],
                                   float(st["diameter"]) / 2, table[c["material"]], a / 2,
                                   hertz)
        sc_map = {
            "name": f"ch4_hc validation ({'with' if with_ring else 'without'} ring)",
            "particles": [{"shape": "hollow_cylinder", "material": c["material"],
                           "diameter": a, "length": length, "thickness": a / 2 / rt,
                           "count": count, "mass": float(c["particle_mass"]),
                           "contact": law}],
            "striker": {"shape": "sphere", "material": st["material"],
                        "diameter": float(st["diameter"]), "mass": float(st["mass"]),
                        "velocity": float(st["velocity"]), "contact": spec},
            "end": {"type": "wall", "material": "rigid", "contact": wall},
            "duration": float(c["duration"]),
            "record": {"contacts": [0, *sensors], "series": ["contact_force"],
                       "interval": float(c["record_interval"])},
        }
        sc = build_scene(sc_map, table)
        out[with_ring] = run(sc.system, sc.duration, sc.record, sc.numerics)
        hashes.append(sc.hash)
    res, bare = out[True], out[False]
    t = res.time
    tb = bare.time
    Fb = np.stack([np.interp(t, tb, bare.contact_force[:, k])
                   for k in range(bare.contact_force.shape[1])], axis=1)
    ds = xr.Dataset(
        {"contact_force": (("time", "sensor"), res.contact_force[:, 1:],
                           {"units": "N", "long_name": "contact force at the film sensor "
                                                       "(ball with the ring term)"}),
         "contact_force_no_ring": (("time", "sensor"), Fb[:, 1:],
                                   {"units": "N", "long_name": "the same without the "
                                                               "ring term"}),
         "peak_force": (("sensor",), res.peak_force[1:], {"units": "N", "long_name":
                        "largest force at the sensor (with the ring term)"}),
         "peak_force_no_ring": (("sensor",), bare.peak_force[1:], {"units": "N"}),
         "ring_effect": (("sensor",), bare.peak_force[1:] / res.peak_force[1:] - 1.0,
                         {"units": "1", "long_name": "peak force without the ring term "
                                                     "over with it, minus 1"}),
         "impact_peak": (("ring",), [float(res.peak_force[0]), float(bare.peak_force[0])],
                         {"units": "N", "long_name": "largest ball-particle 1 force"})},
        coords={"time": ("time", t, {"units": "s"}),
                "sensor": ("sensor", sensors, {"long_name": "contact k, particles k-k+1"}),
                "ring": ["with", "without"]})
    ds.attrs.update(study_attrs([res, bare], hashes, "ch4_hc validation"))
    hz = table[st["material"]]
    ds.attrs.update({"r_over_t": rt, "velocity": float(st["velocity"]),
                     "striker_material": st["material"], "striker_E": float(hz.E),
                     "hertz": hertz})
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
        r = _run(cal, c, mat, rt, int(c["count"]), v, mr, "tabulated", results, hashes,
                 materials=materials)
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
    ds.attrs["impactor"] = impactor_label(impactor_of(c, materials))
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
                                _duration(c, count), materials=materials)
        if on:
            sc_map["gravity"] = {"g": float(c["g"]), "angle_deg": 90.0, "relaxed": True}
        sc = build_scene(sc_map, materials)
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
                     "report_up_to": count - 4,
                     "impactor": impactor_label(impactor_of(c, materials))})
    return ds
