"""Chapter 2: chains of composite (core-shell and sandwich) cylinders (Zhang sec. 2.1-2.3).

Every study takes its config slice (``config/ch2.yaml``: the shared ``chain`` block merged
with the study's own block) and returns an xarray Dataset.

* :func:`references` - solid steel and solid nylon chains ("S" and "W" lines of Fig. 8)
  and the speed-definition investigation (why Palmgren gives ~1.86 km/s, not 2381 m/s).
* :func:`validation` - Fig. 6 simulation half and Fig. 53 (14 particles, 0.63 m/s, PVC
  cover, guide friction).
* :func:`maps` - Fig. 7 (a, b, d, e): force maps, F_m and L_s along the chain, zeta = 0.1.
* :func:`core_shell_sweep`, :func:`sandwich_sweep` - Figs. 8(a) and 11(a, b): DEM speed and
  the long-wave theory against zeta / zeta*.
* :func:`core_shell_layers`, :func:`sandwich_layers` - Figs. 9, 10, 12, 13 with the
  layer-resolving reduced model (:func:`granular.physics.composite.layered_chain`).
* :func:`static` - Fig. 54 analogue: quasi-static compression of two W-S particles.

Measures (from :mod:`granular.measures`, shared with every chapter)
-------------------------------------------------------------------
* *First hump* of a contact force history (:func:`granular.measures.humps.first_hump`,
  threshold ``hump_threshold``): the incident pulse; the wall's reflection comes later.
* *Speed* ``V = (j - i) a / (t_j - t_i)`` from the first-hump peak times of probe
  contacts i < j (contact k joins particles k and k + 1).
* *Force amplitude* ``F_m``: mean first-hump peak over the probe contacts i..j.
* *Width* ``L_s = T_s V / a`` [diameters], T_s the 5 % width of the first hump at
  contact j (SPEC), measured on its leading half (:data:`WIDTH_EDGE`); the full width
  at half maximum is also kept.

Every study function takes ``(cfg, materials=None)``: ``materials`` (name -> Material)
is the table the scenes' material names resolve in; the pipeline passes the constants
of the rule's params, a direct call without it reads config/materials.yaml.
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import math

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.results import RunResult
from granular.core.settings import Numerics, Record
from granular.io.dataset import study_attrs
from granular.io.progress import progress
from granular.measures import waves
from granular.measures.humps import first_hump, hump_width
from granular.numerics.integrate import run
from granular.physics import composite as C
from granular.scene import build_scene
from granular.studies.common import ChapterScene, increasing, int_list, within

__all__ = [
    "references", "validation", "maps", "core_shell_sweep", "sandwich_sweep",
    "core_shell_layers", "sandwich_layers", "static", "particle_of", "mechanics",
]


_CH2_PROBED = ("references", "maps", "core_shell_sweep", "sandwich_sweep",
               "core_shell_layers", "sandwich_layers")


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Chapter 2 (``chain`` merged into each study, wall at the end): ``probes``
    contacts i < j in [1, count]; ``references.speed_pairs`` likewise;
    ``validation.sensors`` contacts in [1, count] of every Table 1 row;
    ``maps.region`` in [1, count - 1]."""
    chain = cfg.get("chain", {}) if isinstance(cfg.get("chain"), dict) else {}
    for study in _CH2_PROBED:
        block = cfg.get(study)
        if not isinstance(block, dict):
            continue
        merged = {**chain, **block}
        try:
            count = int(merged["count"])
        except (KeyError, TypeError, ValueError):
            continue
        where = study if "probes" in block else "chain"
        if "probes" in merged:
            probes = int_list(merged["probes"], f"{where}.probes", 2)
            increasing(probes, f"{where}.probes")
            within(probes, f"{where}.probes", 1, count,
                    f"contacts of the {count}-particle chain")
        if study == "references" and "speed_pairs" in block:
            if not isinstance(block["speed_pairs"], list):
                raise SceneError("references.speed_pairs", "must be a list of [i, j] pairs")
            for k, pr in enumerate(block["speed_pairs"]):
                key = f"references.speed_pairs[{k}]"
                pair = int_list(pr, key, 2)
                increasing(pair, key)
                within(pair, key, 1, count, f"contacts of the {count}-particle chain")
        if study == "maps" and "region" in block:
            region = int_list(block["region"], "maps.region", 2)
            if region[0] > region[1]:
                raise SceneError("maps.region", f"must be [lo, hi] with lo <= hi, got {region}")
            within(region, "maps.region", 1, count - 1,
                    f"contacts between particles of the {count}-particle chain")
    val = cfg.get("validation")
    if isinstance(val, dict) and "sensors" in val:
        sensors = int_list(val["sensors"], "validation.sensors")
        if len(sensors) < 2:
            raise SceneError("validation.sensors", "needs at least two contacts (the speed is "
                                                   f"taken between the first two), got {sensors}")
        if sensors[1] <= sensors[0]:
            raise SceneError("validation.sensors", f"the first two must be increasing, got "
                                                   f"{sensors}")
        rows = val.get("table1", [])
        for r, row in enumerate(rows if isinstance(rows, list) else []):
            try:
                count = int(row["count"])
            except (KeyError, TypeError, ValueError):
                continue
            within(sensors, "validation.sensors", 1, count,
                    f"contacts of the {count}-particle chain of validation.table1[{r}]")


CORE_SHELL = ("S-W", "W-S")
SANDWICH = ("S-W-S", "W-S-W")


# ----------------------------------------------------------------------------- helpers
# key of the merged cfg that carries the caller's material table (see _given)
_TABLE = "_material_table"


def _given(cfg: dict, materials: dict[str, Material] | None) -> dict:
    """The cfg with the caller's material table attached (None: config/materials.yaml)."""
    return cfg if materials is None else {**cfg, _TABLE: materials}


def _table(cfg: dict) -> dict[str, Material]:
    """The material table of a (merged) cfg."""
    return cfg.get(_TABLE) or load_materials()


def _materials(cfg: dict) -> tuple[Material, Material]:
    table = _table(cfg)
    try:
        return table[cfg["strong"]["material"]], table[cfg["weak"]["material"]]
    except KeyError as exc:
        raise SceneError(f"ch2.chain.{exc.args[0]}", "unknown material; see "
                                                     "config/materials.yaml") from None


def particle_of(config: str, x: float, cfg: dict, cover: dict | None = None
                ) -> C.CompositeCylinder:
    """The particle of a configuration label at zeta (core-shell) or zeta* (sandwich).

    Parameters
    ----------
    config : str
        ``S``, ``W`` (solid), ``S-W``, ``W-S``, ``S-W-S`` or ``W-S-W`` (shell last).
    x : float
        zeta = t/R or zeta* = t2/R (ignored for solids).
    cfg : dict
        The ``chain`` block (a, length, strong, weak).
    cover : dict, optional
        ``{material: name, thickness: m}``: a layer between core and shell.
    """
    S, W = _materials(cfg)
    a, length = float(cfg["a"]), float(cfg["length"])
    by = {"S": S, "W": W}
    if config in ("S", "W"):
        return C.solid(by[config], a, length, config)
    parts = config.split("-")
    if config in CORE_SHELL:
        cov = thick = None
        if cover:
            cov = _table(cfg)[cover["material"]]
            thick = float(cover["thickness"])
        return C.core_shell(by[parts[1]], by[parts[0]], x, a, length, config,
                            "strong_shell" if parts[0] == "S" else "weak_shell",
                            cov, thick or 0.0)
    if config in SANDWICH:
        return C.sandwich(by[parts[2]], by[parts[1]], by[parts[0]], x, a, length, config,
                          "strong_shell" if parts[0] == "S" else "weak_shell")
    raise SceneError("config", f"must be one of S, W, {CORE_SHELL + SANDWICH}, got {config!r}")


def _scene(p: C.CompositeCylinder, cfg: dict, count: int, velocity: float, duration: float,
           friction: float | None = None, record_contacts: list[int] | None = None) -> dict:
    """Scene mapping of an E_e chain (each particle one body, Palmgren contacts)."""
    me = p.effective_material()
    st = cfg["striker"]
    sc = {
        "name": f"ch2_{p.label}",
        "particles": [{"shape": "cylinder", "material": {"E": me.E, "rho": me.rho, "nu": me.nu},
                       "diameter": p.diameter, "length": p.length, "count": int(count),
                       "mass": p.mass}],
        "striker": {"shape": "sphere", "material": st["material"],
                    "diameter": float(st["diameter"]), "velocity": float(velocity)},
        "end": {"type": "wall"},
        "duration": float(duration),
        "record": {"particles": [0], "series": ["contact_force"],
                   "interval": float(cfg["record_interval"])},
    }
    if record_contacts is not None:
        sc["record"]["contacts"] = record_contacts
    if friction:
        sc["friction"] = {"coefficient": float(friction)}
    return sc


def _duration(p: C.CompositeCylinder, cfg: dict, count: int) -> float:
    """Run time: the theory travel time over the chain at 1 N, times duration_factor."""
    law = p.contact(p)
    v = float(C.speed_theory(1.0, law.K, p.mass, p.diameter))
    return float(cfg["duration_factor"]) * count * p.diameter / v


#: Numerics of the layer-resolving runs (Figs. 9, 10, 12, 13), chosen from the
#: work-precision study (target ``numerics``, scene ``ch2_layers``): at the default
#: safety 400 the S-W chain at zeta = 0.1 misses 1e-6 in its speed and first peak force
#: (2.3e-6; Verlet's order 2 measured 2.00 there); safety 800 meets it (6e-7). The
#: fourth-order composition is cheaper at that scene but its error is not monotone in
#: the step (Palmgren contacts: 1.1e-6 at safety 40, 7.2e-7 at 80), so it is not relied
#: on across the zeta sweeps.
LAYERS_NUMERICS = Numerics(safety=800.0, energy_tolerance=1e-6)


def composite_scene(spec: dict, table: dict[str, Material], inputs=(),
                    key: str = "composite") -> ChapterScene:
    """The chapter's sweep model of one chain for the work-precision study: one body per
    composite particle with the Palmgren law of its effective modulus (Eq. 18), struck
    as the sweeps strike it, over the sweeps' run length.

    Parameters
    ----------
    spec : dict
        ``{configuration, zeta, count, chain}``: ``chain`` the chapter's ``chain`` block.
    table : dict
        Material table.
    inputs, key : unused
        The common signature of the chapters' scene functions
        (:data:`granular.studies.numerics.CHAPTER_FORMS`).
    """
    chain = {**spec["chain"], _TABLE: table}
    p = particle_of(str(spec["configuration"]), float(spec["zeta"]), chain)
    count = int(spec["count"])
    st = spec["chain"]["striker"]
    raw = _scene(p, {**chain, "record_interval": 1e-6}, count, float(st["velocity"]),
                 _duration(p, chain, count))
    sc = build_scene(raw, table)
    return ChapterScene([sc.system], sc.duration, sc.numerics, sc.hash)


def layered_scene(spec: dict, table: dict[str, Material], inputs=(),
                  key: str = "layered") -> ChapterScene:
    """The chapter's layer-resolving reduced model (:func:`granular.physics.composite.
    layered_chain`) of one chain for the work-precision study, with the numerics the
    layer studies use (:data:`LAYERS_NUMERICS`).

    Parameters
    ----------
    spec : dict
        ``{configuration, zeta, count, F_ref, duration, chain}``.
    table : dict
        Material table.
    inputs, key : unused
        The common signature of the chapters' scene functions
        (:data:`granular.studies.numerics.CHAPTER_FORMS`).
    """
    chain = {**spec["chain"], _TABLE: table}
    p = particle_of(str(spec["configuration"]), float(spec["zeta"]), chain)
    st = spec["chain"]["striker"]
    count = int(spec["count"])
    lc = C.layered_chain(p, count, table[st["material"]], float(st["diameter"]),
                         float(st["velocity"]), float(spec["F_ref"]))
    h = hashlib.sha256(repr((p, float(spec["F_ref"]), count, spec["duration"])).encode()
                       ).hexdigest()
    return ChapterScene([lc.system], float(spec["duration"]), LAYERS_NUMERICS, h,
                        contact_links=np.asarray(lc.contact_links),
                        distance=lambda i, j: (j - i) * p.diameter)

#: The 5 % width L_s is measured on the leading half of the hump (twice the time from the
#: leading 5 % point to the peak): the trailing 5 % point of the still-forming pulse in
#: the Palmgren chains jumped between neighbouring contacts (Fig. 7(b, e): 14.8 -> 11.2
#: and 12.2 -> 6.1 diameters in the S-W chain at zeta = 0.1). The FWHM is full.
WIDTH_EDGE = "leading"


def _measure(res: RunResult, contacts: list[int], probes: tuple[int, int], a: float,
             thr: float) -> dict:
    """Speed, amplitude and widths from the recorded contact forces of one run."""
    t = res.time
    cols = {int(c): k for k, c in enumerate(res.links)}
    peaks = {}
    for c in contacts:
        peaks[c] = first_hump(t, res.contact_force[:, cols[c]], thr)
    i, j = probes
    V = waves.speed_from_peaks(peaks[i].t_peak, peaks[j].t_peak, (j - i) * a)
    Fm = float(np.mean([peaks[c].peak for c in contacts if i <= c <= j]))
    Fj = res.contact_force[:, cols[j]]
    w5 = hump_width(t, Fj, peaks[j], 0.05, WIDTH_EDGE)
    w50 = hump_width(t, Fj, peaks[j], 0.5)
    # the other reading of the first peak: each hump's first local maximum
    V1 = _speed_or_nan(peaks[i].t_first_max, peaks[j].t_first_max, (j - i) * a)
    Fm1 = float(np.mean([peaks[c].first_max for c in contacts if i <= c <= j]))
    w51 = hump_width(t, Fj, _at_first_max(peaks[j]), 0.05, WIDTH_EDGE)
    return {"V": V, "F_m": Fm, "L5": w5 * V / a, "L50": w50 * V / a, "peaks": peaks,
            "V_first_max": V1, "F_m_first_max": Fm1, "L5_first_max": w51 * V1 / a}


def _at_first_max(h):
    """The hump with its peak moved to its first local maximum (for widths measured
    from the peak)."""
    return dataclasses.replace(h, t_peak=h.t_first_max, peak=h.first_max)


def _speed_or_nan(t1: float, t2: float, distance: float) -> float:
    """Speed between two peak times; NaN where the second is not later."""
    try:
        return waves.speed_from_peaks(t1, t2, distance)
    except ValueError:
        return float("nan")


def _probe_run(p: C.CompositeCylinder, cfg: dict, extra: tuple[int, ...] = ()
               ) -> tuple[dict, RunResult, str]:
    count = int(cfg["count"])
    i, j = (int(x) for x in cfg["probes"])
    contacts = list(range(i, j + 1))
    rec = sorted(set(contacts) | set(extra))
    sc = build_scene(_scene(p, cfg, count, float(cfg["striker"]["velocity"]),
                            _duration(p, cfg, count), record_contacts=rec), _table(cfg))
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    return _measure(res, contacts, (i, j), p.diameter, float(cfg["hump_threshold"])), res, \
        sc.hash


def _merge(cfg: dict) -> dict:
    out = copy.deepcopy(cfg.get("chain", {}))
    out.update({k: v for k, v in cfg.items() if k != "chain"})
    return out


def _attrs_ok(ds: xr.Dataset, results: list[RunResult], hashes: list[str], name: str) -> None:
    ds.attrs.update(study_attrs(results, hashes, name))


# ----------------------------------------------------------------------------- S and W
def references(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Solid steel (S) and solid nylon (W) chains: wave speed by several definitions.

    For each solid chain the run is the parametric scene (steel sphere at the chain's
    striker velocity, rigid wall). Speeds are taken from the first-hump peaks of the
    contact pairs listed in ``speed_pairs`` (force) and from the velocity maxima of the
    particles of the probe pair (velocity). The long-wave theory (Eq. 24) is evaluated
    at the DEM amplitude. Two variants of the steel chain isolate the Poisson ratio
    (nu = 0 in Eq. 17) and the striker contact (a steel cylinder striker of the same
    mass, Palmgren contact, instead of the sphere).
    """
    cfg = _given(cfg, materials)
    cfg = _merge(cfg)
    a = float(cfg["a"])
    thr = float(cfg["hump_threshold"])
    pairs = [tuple(int(x) for x in pr) for pr in cfg["speed_pairs"]]
    count = int(cfg["count"])
    pi_, pj = (int(x) for x in cfg["probes"])
    variants = ["S", "W", "S_nu0", "S_cylinder_striker"]
    V = np.full((len(variants), len(pairs)), np.nan)
    V1 = np.full((len(variants), len(pairs)), np.nan)
    Vvel = np.full(len(variants), np.nan)
    Fm = np.full(len(variants), np.nan)
    Vth = np.full(len(variants), np.nan)
    F1 = np.full(len(variants), np.nan)
    results, hashes = [], []
    contacts = sorted({c for pr in pairs for c in pr} | set(range(pi_, pj + 1)))
    for k, var in enumerate(variants):
        p = particle_of(var[0], 1.0, cfg)
        if var == "S_nu0":
            m0 = p.materials[0]
            p = C.solid(Material("steel_nu0", m0.E, m0.rho, 0.0), a, p.length, "S_nu0")
        sc_map = _scene(p, cfg, count, float(cfg["striker"]["velocity"]),
                        _duration(p, cfg, count), record_contacts=contacts)
        sc_map["record"]["particles"] = [pi_, pj]
        sc_map["record"]["series"] = ["contact_force", "velocity"]
        if var == "S_cylinder_striker":
            sc_map["striker"] = {"shape": "cylinder", "material": {
                "E": p.materials[0].E, "rho": p.materials[0].rho, "nu": p.materials[0].nu},
                "diameter": a, "length": p.length,
                "mass": 4.0 / 3.0 * math.pi * (float(cfg["striker"]["diameter"]) / 2) ** 3
                * _table(cfg)[cfg["striker"]["material"]].rho,
                "velocity": float(cfg["striker"]["velocity"])}
        sc = build_scene(sc_map, _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        m = _measure(res, contacts, (pi_, pj), a, thr)
        for q, (i, j) in enumerate(pairs):
            V[k, q] = waves.speed_from_peaks(m["peaks"][i].t_peak, m["peaks"][j].t_peak,
                                             (j - i) * a)
            V1[k, q] = _speed_or_nan(m["peaks"][i].t_first_max, m["peaks"][j].t_first_max,
                                     (j - i) * a)
        Vvel[k] = waves.speed_from_peaks(res.peak_velocity_time[0], res.peak_velocity_time[1],
                                         (pj - pi_) * a)
        Fm[k] = m["F_m"]
        F1[k] = m["peaks"][min(contacts)].peak
        law = p.contact(p)
        Vth[k] = float(C.speed_theory(Fm[k], law.K, p.mass, a))
    target = float(cfg["text_speed_steel"])
    pS = particle_of("S", 1.0, cfg)
    lawS = pS.contact(pS)
    # amplitude Eq. 24 would need for the text's speed, and the constant it would need
    F_needed = Fm[0] * (target / Vth[0]) ** 20
    c_needed = 2.81 * (Vth[0] / target) ** (20.0 / 9.0)
    ds = xr.Dataset(
        {
            "V_force": (("variant", "pair"), V, {"units": "m s-1", "long_name":
                        "speed from first-hump force peaks of a contact pair"}),
            "V_force_first_max": (("variant", "pair"), V1, {"units": "m s-1", "long_name":
                                  "the same from the humps' first local maxima"}),
            "V_velocity": ("variant", Vvel, {"units": "m s-1", "long_name":
                           "speed from the velocity maxima of the probe particles"}),
            "F_m": ("variant", Fm, {"units": "N", "long_name": "mean force amplitude at the "
                                    "probe contacts"}),
            "F_first": ("variant", F1, {"units": "N", "long_name":
                        "force amplitude at the first recorded contact"}),
            "V_theory": ("variant", Vth, {"units": "m s-1", "long_name":
                         "Eq. 24 at the DEM amplitude"}),
        },
        coords={"variant": variants,
                "pair": [f"{i}-{j}" for i, j in pairs]},
    )
    _attrs_ok(ds, results, hashes, "ch2 references")
    ds.attrs.update({"probes": [pi_, pj], "text_speed_steel": target,
                     "F_needed_for_text_speed": F_needed,
                     "constant_needed_for_text_speed": c_needed,
                     "K_steel": lawS.K, "m_steel": pS.mass})
    return ds


# ----------------------------------------------------------------------------- Fig. 6, 53
def validation(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 6 (b, c) simulation half and Fig. 53: the Table 1 chains at 0.63 m/s.

    E_e chains of 14 particles with the PVC cover (config ``cover``: a thin layer between
    core and shell; its thickness is not given in the text, ours is in the config),
    guide friction on every body, rigid wall. Contact forces at the sensor positions
    (``sensors``, contact k between particles k and k+1) are stored; the speed is taken
    between the first two sensors.
    """
    cfg = _given(cfg, materials)
    cfg = _merge(cfg)
    a = float(cfg["a"])
    thr = float(cfg["hump_threshold"])
    sensors = [int(s) for s in cfg["sensors"]]
    rows = cfg["table1"]
    series, results, hashes, V, Fm, labels, zetas, Ee, mt = [], [], [], [], [], [], [], [], []
    V1 = []
    times = None
    for row in rows:
        p = particle_of(row["configuration"], float(row["zeta"]), cfg, cfg.get("cover"))
        count = int(row["count"])
        sc = build_scene(_scene(p, cfg, count, float(cfg["velocity"]),
                                _duration(p, cfg, count), float(cfg["friction"]),
                                record_contacts=sensors), _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        pk = [first_hump(res.time, res.contact_force[:, k], thr) for k in range(len(sensors))]
        V.append(waves.speed_from_peaks(pk[0].t_peak, pk[1].t_peak,
                                        (sensors[1] - sensors[0]) * a))
        V1.append(_speed_or_nan(pk[0].t_first_max, pk[1].t_first_max,
                                (sensors[1] - sensors[0]) * a))
        Fm.append([x.peak for x in pk])
        labels.append(row["configuration"])
        zetas.append(float(row["zeta"]))
        Ee.append(p.E_e)
        mt.append(p.mass)
        series.append(res.contact_force)
        if times is None or res.time.size > times.size:
            times = res.time
    F = np.full((len(rows), times.size, len(sensors)), np.nan)
    for k, s in enumerate(series):
        F[k, : s.shape[0]] = s
    ds = xr.Dataset(
        {
            "contact_force": (("configuration", "time", "sensor"), F,
                              {"units": "N", "long_name": "contact force at the sensor"}),
            "V": ("configuration", V, {"units": "m s-1", "long_name":
                  "speed between the first two sensors"}),
            "F_peak": (("configuration", "sensor"), np.array(Fm),
                       {"units": "N", "long_name": "first-hump force peak at each sensor"}),
            "zeta": ("configuration", zetas, {"units": "1", "long_name": "t/R"}),
            "E_e": ("configuration", Ee, {"units": "Pa", "long_name": "effective modulus"}),
            "m_t": ("configuration", mt, {"units": "kg", "long_name": "particle mass"}),
        },
        coords={"configuration": labels, "time": ("time", times, {"units": "s"}),
                "sensor": ("sensor", sensors, {"long_name": "contact index k (k, k+1)"})},
    )
    _attrs_ok(ds, results, hashes, "ch2 validation")
    ds.attrs.update({"velocity": float(cfg["velocity"]), "friction": float(cfg["friction"]),
                     "cover_thickness": float(cfg["cover"]["thickness"]),
                     "V_ratio_ws_over_sw": float(V[labels.index("W-S")] / V[labels.index("S-W")]),
                     "V_ratio_ws_over_sw_first_max": float(V1[labels.index("W-S")]
                                                           / V1[labels.index("S-W")]),
                     "experiment_ratio": float(cfg["experiment_ratio"])})
    return ds


# ----------------------------------------------------------------------------- Fig. 7
def _local_speed(t_pk: np.ndarray, a: float) -> np.ndarray:
    """Local speed: slope of peak time against contact over +-5 contacts (a least-
    squares line; single differences jump where a train's pulses trade places)."""
    v_loc = np.full(t_pk.size, np.nan)
    for q in range(t_pk.size):
        w = slice(max(0, q - 5), min(t_pk.size, q + 6))
        slope = np.polyfit(np.arange(t_pk.size)[w], t_pk[w], 1)[0]
        v_loc[q] = a / slope if slope > 0 else np.nan
    return v_loc


def map_measures(res: RunResult, count: int, a: float, thr: float) -> dict:
    """Fig. 7's measures of one run with every contact recorded: per contact 1..N-1
    its first-hump peak ``F_m``, the widths ``L5`` (5 %, leading half doubled) and
    ``L50`` (FWHM) in diameters at the local speed ``V_local``; the same with each
    hump's first local maximum (``*_first_max``)."""
    return force_map_measures(res.time, res.contact_force, count, a, thr)


def force_map_measures(t: np.ndarray, F: np.ndarray, count: int, a: float, thr: float
                       ) -> dict:
    """:func:`map_measures` of any record of contact forces (a DEM run's or an FE's).

    Parameters
    ----------
    t : ndarray, shape (R,)
        Record times [s].
    F : ndarray, shape (R, >= count)
        Contact forces [N], column k the contact between bodies k and k + 1 (0: the
        striker's); contacts 1..count-1 are read.
    count : int
        One more than the last contact read.
    a : float
        Particle diameter [m] (speeds and widths in diameters).
    thr : float
        First-hump threshold, a fraction of each record's maximum.

    Returns
    -------
    dict
        Lists of length count - 1, as :func:`map_measures`.
    """
    pk = [first_hump(t, F[:, c], thr) for c in range(1, count)]
    v_loc = _local_speed(np.array([x.t_peak for x in pk]), a)
    v_loc1 = _local_speed(np.array([x.t_first_max for x in pk]), a)
    return {
        "F_m": [x.peak for x in pk],
        "L5": [hump_width(t, F[:, c], pk[c - 1], 0.05, WIDTH_EDGE) * v_loc[c - 1] / a
               for c in range(1, count)],
        "L50": [hump_width(t, F[:, c], pk[c - 1], 0.5) * v_loc[c - 1] / a
                for c in range(1, count)],
        "V_local": v_loc,
        "F_m_first_max": [x.first_max for x in pk],
        "L5_first_max": [hump_width(t, F[:, c], _at_first_max(pk[c - 1]), 0.05,
                                    WIDTH_EDGE) * v_loc1[c - 1] / a
                         for c in range(1, count)],
    }


def maps(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 7 (a, b, d, e): force of every contact against time, F_m and L_s per contact."""
    cfg = _given(cfg, materials)
    cfg = _merge(cfg)
    a = float(cfg["a"])
    thr = float(cfg["hump_threshold"])
    zeta = float(cfg["zeta"])
    count = int(cfg["count"])
    results, hashes, maps_, Fm, L5, L50, Vloc = [], [], [], [], [], [], []
    Fm1, L51 = [], []
    times = None
    for conf in CORE_SHELL:
        p = particle_of(conf, zeta, cfg)
        sc = build_scene(_scene(p, cfg, count, float(cfg["striker"]["velocity"]),
                                _duration(p, cfg, count)), _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        nc = count  # contacts 1..count-1 between particles and count (wall); keep 1..count-1
        mm = map_measures(res, count, a, thr)
        Fm.append(mm["F_m"])
        L5.append(mm["L5"])
        L50.append(mm["L50"])
        Vloc.append(mm["V_local"])
        Fm1.append(mm["F_m_first_max"])
        L51.append(mm["L5_first_max"])
        maps_.append(res.contact_force[:, 1:nc])
        times = res.time if times is None or res.time.size < times.size else times
    nt = min(m.shape[0] for m in maps_)
    ds = xr.Dataset(
        {
            "contact_force": (("configuration", "time", "contact"),
                              np.stack([m[:nt] for m in maps_]),
                              {"units": "N", "long_name": "contact force"}),
            "F_m": (("configuration", "contact"), np.array(Fm),
                    {"units": "N", "long_name": "first-hump force peak"}),
            "L5": (("configuration", "contact"), np.array(L5),
                   {"units": "1", "long_name": "5 % width (leading half, doubled) x local speed, "
                                               "diameters"}),
            "L50": (("configuration", "contact"), np.array(L50),
                    {"units": "1", "long_name": "FWHM x local speed, diameters"}),
            "V_local": (("configuration", "contact"), np.array(Vloc),
                        {"units": "m s-1",
                         "long_name": "local speed from peak times over +-5 contacts"}),
            "F_m_first_max": (("configuration", "contact"), np.array(Fm1),
                              {"units": "N", "long_name": "first local maximum of the "
                                                          "first hump"}),
            "L5_first_max": (("configuration", "contact"), np.array(L51),
                             {"units": "1", "long_name": "L5 measured to the first local "
                                                         "maximum, diameters"}),
        },
        coords={"configuration": list(CORE_SHELL), "time": ("time", times[:nt], {"units": "s"}),
                "contact": ("contact", np.arange(1, count),
                            {"long_name": "contact k between particles k and k+1"})},
    )
    _attrs_ok(ds, results, hashes, "ch2 maps")
    lo, hi = (int(x) for x in cfg["region"])
    ds.attrs.update({"zeta": zeta, "region": [lo, hi]})
    return ds


# ----------------------------------------------------------------------------- Figs. 8, 11
def _sweep(cfg: dict, configs: tuple[str, str], key: str, name: str) -> xr.Dataset:
    cfg = _merge(cfg)
    xs = [float(x) for x in cfg[key]]
    out = {q: np.full((2, len(xs)), np.nan) for q in ("V_dem", "V_theory", "F_m", "L5",
                                                      "E_e", "m_t", "V_dem_first_max")}
    results, hashes = [], []
    for ci, conf in enumerate(configs):
        for k, x in enumerate(progress(xs, f"{name} {conf}")):
            p = particle_of(conf, x, cfg)
            m, res, h = _probe_run(p, cfg)
            results.append(res)
            hashes.append(h)
            law = p.contact(p)
            out["V_dem"][ci, k] = m["V"]
            out["V_dem_first_max"][ci, k] = m["V_first_max"]
            out["F_m"][ci, k] = m["F_m"]
            out["L5"][ci, k] = m["L5"]
            out["V_theory"][ci, k] = float(C.speed_theory(m["F_m"], law.K, p.mass, p.diameter))
            out["E_e"][ci, k] = p.E_e
            out["m_t"][ci, k] = p.mass
    ref = {}
    for r in ("S", "W"):
        p = particle_of(r, 1.0, cfg)
        m, res, h = _probe_run(p, cfg)
        results.append(res)
        hashes.append(h)
        ref[r] = (m["V"], float(C.speed_theory(m["F_m"], p.contact(p).K, p.mass, p.diameter)))
    meta = {"V_dem": ("m s-1", "DEM speed between the probe contacts"),
            "V_dem_first_max": ("m s-1", "the same from the humps' first local maxima"),
            "V_theory": ("m s-1", "long-wave speed, Eq. 24, at the DEM amplitude"),
            "F_m": ("N", "mean first-hump force peak at the probes"),
            "L5": ("1", "5 % width (leading half, doubled) at the far probe, diameters"),
            "E_e": ("Pa", "effective modulus (Eq. 18)"), "m_t": ("kg", "particle mass (Eq. 20)")}
    ds = xr.Dataset({q: (("configuration", key), v, {"units": meta[q][0],
                                                     "long_name": meta[q][1]})
                     for q, v in out.items()},
                    coords={"configuration": list(configs), key: (key, xs, {"units": "1"})})
    ds["theory_error"] = (ds.V_dem / ds.V_theory - 1.0).assign_attrs(
        units="1", long_name="DEM / theory - 1")
    _attrs_ok(ds, results, hashes, name)
    ds.attrs.update({"V_S_dem": ref["S"][0], "V_S_theory": ref["S"][1],
                     "V_W_dem": ref["W"][0], "V_W_theory": ref["W"][1],
                     "probes": [int(x) for x in cfg["probes"]]})
    return ds


def core_shell_sweep(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 8(a): speed of S-W and W-S chains against zeta, DEM and Eq. 24, S/W lines."""
    cfg = _given(cfg, materials)
    ds = _sweep(cfg, CORE_SHELL, "zeta", "ch2 core-shell sweep")
    c = _merge(cfg)
    S, W = _materials(c)
    a, length = float(c["a"]), float(c["length"])
    # Eq. 25 at the DEM amplitudes, the form the dissertation plots (equal to Eq. 24)
    eq25 = np.stack([C.speed_eq25(ds.zeta.values, ds.F_m.sel(configuration="S-W").values,
                                  W, S, a, length, "strong_shell"),
                     C.speed_eq25(ds.zeta.values, ds.F_m.sel(configuration="W-S").values,
                                  S, W, a, length, "weak_shell")])
    ds["V_eq25"] = (("configuration", "zeta"), eq25,
                    {"units": "m s-1", "long_name": "Eq. 25 at the DEM amplitude"})
    return ds


def sandwich_sweep(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 11(a, b): speed of S-W-S and W-S-W chains against zeta*, DEM and Eq. 24."""
    cfg = _given(cfg, materials)
    return _sweep(cfg, SANDWICH, "zeta_star", "ch2 sandwich sweep")


# ----------------------------------------------------------------------------- Figs. 9-13
def _layers(cfg: dict, configs: tuple[str, str], key: str, name: str) -> xr.Dataset:
    """E_e run for F_ref, then the layer-resolving reduced model; particle 1's layers."""
    cfg = _merge(cfg)
    xs = [float(x) for x in cfg[key]]
    count = int(cfg["count"])
    pi_, pj = (int(x) for x in cfg["probes"])
    thr = float(cfg["hump_threshold"])
    st = cfg["striker"]
    smat = _table(cfg)[st["material"]]
    nt = int(cfg["samples"])
    nl = 3 if configs == SANDWICH else 2
    D = np.full((2, len(xs), nt, nl), np.nan)
    tt = np.full((2, len(xs), nt), np.nan)
    Dmax = np.full((2, len(xs), nl), np.nan)
    phi = np.full((2, len(xs), nl), np.nan)
    V_e = np.full((2, len(xs)), np.nan)
    V_l = np.full((2, len(xs)), np.nan)
    F_e = np.full((2, len(xs)), np.nan)
    F_l = np.full((2, len(xs)), np.nan)
    F1_e = np.full((2, len(xs)), np.nan)
    F1_l = np.full((2, len(xs)), np.nan)
    Dstr = np.full((2, len(xs)), np.nan)
    results, hashes = [], []
    for ci, conf in enumerate(configs):
        for k, x in enumerate(progress(xs, f"{name} {conf}")):
            p = particle_of(conf, x, cfg)
            m, res, h = _probe_run(p, cfg, extra=(1,))
            results.append(res)
            hashes.append(h)
            # F_ref: amplitude at contact 1 (particles 1-2) of the E_e chain
            F_ref = first_hump(res.time, res.contact_force[:, 0], thr).peak
            lc = C.layered_chain(p, count, smat, float(st["diameter"]),
                                 float(st["velocity"]), F_ref)
            links = [int(lc.contact_links[c]) for c in [1] + list(range(pi_, pj + 1))]
            res_l = run(lc.system, _duration(p, cfg, count),
                        Record(links=tuple(links), bodies=None,
                               fields=("contact_force", "displacement"),
                               interval=float(cfg["record_interval"])),
                        LAYERS_NUMERICS)
            results.append(res_l)
            hashes.append(hashlib.sha256(repr((p, F_ref, count)).encode()).hexdigest())
            # whole-chain check against the E_e model (same measures)
            # relabel the recorded links as contact indices for _measure
            res_l.links = np.array([1] + list(range(pi_, pj + 1)))
            ml = _measure(res_l, list(range(pi_, pj + 1)), (pi_, pj), p.diameter, thr)
            F1_e[ci, k] = F_ref
            F1_l[ci, k] = first_hump(res_l.time, res_l.contact_force[:, 0], thr).peak
            Dstr[ci, k] = float(lc.boundary_deformation(res_l.displacement, 1, True)[:, -1].max())
            V_e[ci, k], F_e[ci, k] = m["V"], m["F_m"]
            V_l[ci, k], F_l[ci, k] = ml["V"], ml["F_m"]
            dfm = lc.boundary_deformation(res_l.displacement, 1)
            Dmax[ci, k] = dfm.max(axis=0)
            phi[ci, k] = lc.phi
            # keep the window of particle 1's response, resampled to nt points
            t = res_l.time
            tq = np.linspace(0.0, float(cfg["window"]), nt)
            tt[ci, k] = tq
            for q in range(nl):
                D[ci, k, :, q] = np.interp(tq, t, dfm[:, q])
    layer_names = ["core", "interlayer", "shell"] if nl == 3 else ["core", "shell"]
    ds = xr.Dataset(
        {
            "deformation": (("configuration", key, "sample", "boundary"), D,
                            {"units": "m", "long_name": "diametral compression of particle 1 "
                             "at the outer surface of each layer"}),
            "time": (("configuration", key, "sample"), tt, {"units": "s"}),
            "max_deformation": (("configuration", key, "boundary"), Dmax,
                                {"units": "m", "long_name": "largest compression"}),
            "phi": (("configuration", key, "boundary"), phi,
                    {"units": "1", "long_name": "deformation fraction of the model"}),
            "V_Ee": (("configuration", key), V_e, {"units": "m s-1",
                     "long_name": "speed of the E_e chain"}),
            "V_layered": (("configuration", key), V_l, {"units": "m s-1",
                          "long_name": "speed of the layer-resolving chain"}),
            "F_Ee": (("configuration", key), F_e, {"units": "N",
                     "long_name": "force amplitude of the E_e chain at the probes"}),
            "F_layered": (("configuration", key), F_l, {"units": "N",
                          "long_name": "force amplitude of the layer-resolving chain"}),
            "F1_Ee": (("configuration", key), F1_e, {"units": "N",
                      "long_name": "force amplitude at contact 1 (particles 1-2), E_e chain"}),
            "F1_layered": (("configuration", key), F1_l, {"units": "N", "long_name":
                           "force amplitude at contact 1, layer-resolving chain"}),
            "max_outer_with_striker": (("configuration", key), Dstr, {"units": "m",
                                       "long_name": "largest outer compression of particle "
                                       "1 with its share of the striker indentation"}),
        },
        coords={"configuration": list(configs), key: (key, xs, {"units": "1"}),
                "boundary": layer_names},
    )
    _attrs_ok(ds, results, hashes, name)
    ds.attrs["model"] = ("R*: layer-resolving reduced model "
                         "(granular.physics.composite.layered_chain)")
    return ds


def core_shell_layers(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Figs. 9, 10: core and shell deformation of particle 1 (reduced layer model)."""
    cfg = _given(cfg, materials)
    return _layers(cfg, CORE_SHELL, "zeta", "ch2 core-shell layers")


def sandwich_layers(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Figs. 12, 13: core, interlayer and shell deformation of particle 1 (reduced model)."""
    cfg = _given(cfg, materials)
    return _layers(cfg, SANDWICH, "zeta_star", "ch2 sandwich layers")


# ----------------------------------------------------------------------------- Fig. 54
def static(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 54 analogue: two W-S particles pressed slowly between a piston and a wall.

    The piston moves at ``piston_velocity`` (quasi-static: far below the wave speeds);
    force (contact between the two particles) against piston displacement is fitted
    with ``F = k x^n`` by least squares in log-log over ``fit_range`` [N].
    """
    cfg = _given(cfg, materials)
    cfg = _merge(cfg)
    p = particle_of(cfg["configuration"], float(cfg["zeta"]), cfg)
    me = p.effective_material()
    sc = build_scene({
        "name": "ch2_static",
        "particles": [{"shape": "cylinder", "material": {"E": me.E, "rho": me.rho, "nu": me.nu},
                       "diameter": p.diameter, "length": p.length, "count": 2,
                       "mass": p.mass}],
        "piston": {"velocity": float(cfg["piston_velocity"])},
        "end": {"type": "wall"},
        "duration": float(cfg["duration"]),
        "record": {"particles": [0], "contacts": [1], "series": ["contact_force",
                                                               "displacement"],
                   "interval": float(cfg["duration"]) / 2000.0},
    }, _table(cfg))
    res = run(sc.system, sc.duration, sc.record, sc.numerics)
    x = res.displacement[:, 0]
    F = res.contact_force[:, 0]
    lo, hi = (float(v) for v in cfg["fit_range"])
    sel = (F >= lo) & (F <= hi)
    if sel.sum() < 10:
        raise SceneError("ch2.static.fit_range", f"only {int(sel.sum())} samples in "
                                                 f"[{lo}, {hi}] N; lengthen duration")
    n_fit, logk = np.polyfit(np.log(x[sel]), np.log(F[sel]), 1)
    ds = xr.Dataset(
        {"force": ("sample", F, {"units": "N", "long_name": "contact force between the particles"}),
         "displacement": ("sample", x, {"units": "m", "long_name": "piston displacement"})},
    )
    _attrs_ok(ds, [res], [sc.hash], "ch2 static")
    ds.attrs.update({"n_fit": float(n_fit), "k_fit": float(math.exp(logk)),
                     "fit_range": [lo, hi], "configuration": cfg["configuration"],
                     "zeta": float(cfg["zeta"]), "n_law": C.N_PALMGREN})
    return ds


# ----------------------------------------------------------------------------- mechanics
def _mech_scene(cal: xr.Dataset, label: str, cfg: dict, count: int, velocity: float,
                friction: float | None = None, record_contacts: list[int] | None = None
                ) -> tuple[dict, float, float]:
    """Scene of a chain whose links follow the FE calibration of one geometry.

    Particle-particle links take the calibrated curve in the link reading, the last
    particle on the rigid wall the wall reading (granular.mechanics.calibrated). The
    striker's sphere-on-cylinder Hertz contact and the particle material use the
    modulus of the homogeneous cylinder equivalent to the FE curve (its mass is the
    layers' own, Eq. 20): the scene is :func:`_scene`'s for that cylinder, with the
    calibrated laws put in. Returns (scene without its duration, particle mass [kg],
    equivalent modulus [Pa]).
    """
    from granular.mechanics.calibrated import law_spec

    g = cal.sel(geometry=label)
    a, length = float(cal.attrs["a"]), float(cal.attrs["length"])
    E = float(g.E_e_homogeneous)
    m = float(g.mass)
    vol = math.pi * (a / 2) ** 2 * length
    equivalent = C.solid(Material(f"FE {label}", E, m / vol, float(g.nu_shell)), a, length,
                         label)
    sc = _scene(equivalent, cfg, count, velocity, 0.0, friction, record_contacts)
    sc["name"] = f"ch2_mech_{label}"
    del sc["duration"]  # set by the caller
    sc["particles"][0]["contact"] = law_spec(cal, label, "link")
    sc["end"]["contact"] = law_spec(cal, label, "wall")
    return sc, m, E


def _mech_duration(cal: xr.Dataset, label: str, cfg: dict, count: int) -> float:
    """Run time from the Palmgren law of the FE-equivalent modulus (as :func:`_duration`)."""
    g = cal.sel(geometry=label)
    a, length = float(cal.attrs["a"]), float(cal.attrs["length"])
    K = float(g.E_e_mechanics) * length ** (8 / 9) / (2.81 * (1 - float(g.nu_shell) ** 2))
    v = float(C.speed_theory(1.0, K, float(g.mass), a))
    return float(cfg["duration_factor"]) * count * a / v


def mechanics(cfg: dict, materials: dict[str, Material] | None = None,
              inputs: list[str] | tuple[str, ...] = ()) -> xr.Dataset:
    """Every Chapter 2 number again with contact laws from mechanics.

    The links of every chain follow the plane-strain FE calibration of its particle
    (``inputs[0]``: results/contact_laws/core_shell_ch2.nc; ``inputs[1]``, optional:
    sandwich_ch2.nc) instead of Palmgren's law with the Eq. 26/27 modulus:

    * the Fig. 8 sweep (``zeta``, the parametric striker, rigid wall) for S-W and W-S,
      with the solid S and W chains as the lines (the S chain's speed is the steel
      reference speed of the text);
    * the Table 1 pair (14 particles, 0.63 m/s, guide friction) without the PVC cover
      (the calibration has none);
    * Fig. 7's chains (``maps``: S-W and W-S at its zeta, every contact recorded):
      F_m and L_s over its region;
    * particle 1 of the S-W chain at ``shell_zeta`` (5, the text's shell deformation):
      its compression as the reduced layer model reads it, ``max_t [w(F_1(t)) + s
      delta_H(F_0(t))]``: the calibration's half compression w at the first link's
      force, plus the particle's share s of the striker's Hertz approach delta_H (by
      the two bodies' compliances);
    * the Fig. 11 sweep (``zeta_star``) for S-W-S and W-S-W with the sandwich
      calibration, where it is given.

    Measures as in the E_e studies.
    """
    if not inputs:
        raise SceneError("ch2.mechanics", "needs the core-shell calibration dataset "
                                          "(results/contact_laws/core_shell_ch2.nc)")
    cfg = _given(cfg, materials)
    cfg = _merge(cfg)
    with xr.open_dataset(inputs[0]) as f:
        cal = f.load()
    zetas = [float(z) for z in cfg["zeta"]]
    labels = set(cal.geometry.values.tolist())
    missing = [f"{c} zeta={z:g}" for c in CORE_SHELL for z in zetas
               if f"{c} zeta={z:g}" not in labels]
    if missing:
        raise SceneError("ch2.mechanics.zeta", f"not in the calibration {inputs[0]}: "
                                               f"{missing[:4]}; add them to "
                                               "contact_laws.families.core_shell_ch2.zeta")
    count = int(cfg["count"])
    i, j = (int(x) for x in cfg["probes"])
    contacts = list(range(i, j + 1))
    thr = float(cfg["hump_threshold"])
    a = float(cal.attrs["a"])
    results, hashes = [], []

    def probe(label: str) -> dict:
        sc_map, _, _ = _mech_scene(cal, label, cfg, count, float(cfg["striker"]["velocity"]),
                                   record_contacts=contacts)
        sc_map["duration"] = _mech_duration(cal, label, cfg, count)
        sc = build_scene(sc_map, _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        return _measure(res, contacts, (i, j), a, thr)

    extra_attrs: dict = {}
    out = {q: np.full((2, len(zetas)), np.nan) for q in ("V_dem", "F_m", "L5", "E_e",
                                                         "V_dem_first_max")}
    for ci, conf in enumerate(CORE_SHELL):
        for k, z in enumerate(progress(zetas, f"ch2 mechanics {conf}")):
            lab = f"{conf} zeta={z:g}"
            m = probe(lab)
            out["V_dem"][ci, k] = m["V"]
            out["V_dem_first_max"][ci, k] = m["V_first_max"]
            out["F_m"][ci, k] = m["F_m"]
            out["L5"][ci, k] = m["L5"]
            out["E_e"][ci, k] = float(cal.sel(geometry=lab).E_e_homogeneous)
    refm = {r: probe(r) for r in ("S", "W") if r in labels}
    ref = {r: m["V"] for r, m in refm.items()}
    # Table 1 pair, 14 particles at 0.63 m/s with guide friction, no cover
    val = cfg["validation"]
    sensors = [int(s) for s in val["sensors"]]
    Vval, Vval1 = {}, {}
    for row in val["table1"]:
        lab = f"{row['configuration']} zeta={float(row['zeta']):g}"
        if lab not in labels:
            raise SceneError("ch2.mechanics.validation", f"{lab} not in the calibration")
        n = int(row["count"])
        sc_map, _, _ = _mech_scene(cal, lab, cfg, n, float(val["velocity"]),
                                   float(val["friction"]), record_contacts=sensors)
        sc_map["duration"] = _mech_duration(cal, lab, cfg, n)
        sc = build_scene(sc_map, _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        pk = [first_hump(res.time, res.contact_force[:, q], thr) for q in range(2)]
        Vval[row["configuration"]] = waves.speed_from_peaks(
            pk[0].t_peak, pk[1].t_peak, (sensors[1] - sensors[0]) * a)
        Vval1[row["configuration"]] = _speed_or_nan(
            pk[0].t_first_max, pk[1].t_first_max, (sensors[1] - sensors[0]) * a)
    meta = {"V_dem": ("m s-1", "DEM speed between the probe contacts, FE contact laws"),
            "V_dem_first_max": ("m s-1", "the same from the first local maxima"),
            "F_m": ("N", "mean first-hump force peak at the probes"),
            "L5": ("1", "5 % width (leading half, doubled) at the far probe, diameters"),
            "E_e": ("Pa", "modulus of the homogeneous cylinder equivalent to the FE law")}
    ds = xr.Dataset({q: (("configuration", "zeta"), v, {"units": meta[q][0],
                                                        "long_name": meta[q][1]})
                     for q, v in out.items()},
                    coords={"configuration": list(CORE_SHELL),
                            "zeta": ("zeta", zetas, {"units": "1"})})
    # Fig. 7's chains with the FE laws
    mp = cfg.get("maps")
    if mp:
        zm = float(mp["zeta"])
        lo, hi = (int(x) for x in mp["region"])
        for conf in CORE_SHELL:
            lab = f"{conf} zeta={zm:g}"
            if lab not in labels:
                raise SceneError("ch2.mechanics.maps", f"{lab} not in the calibration")
            sc_map, _, _ = _mech_scene(cal, lab, cfg, count, float(cfg["striker"]["velocity"]))
            sc_map["duration"] = _mech_duration(cal, lab, cfg, count)
            sc = build_scene(sc_map, _table(cfg))
            res = run(sc.system, sc.duration, sc.record, sc.numerics)
            results.append(res)
            hashes.append(sc.hash)
            mm = map_measures(res, count, a, thr)
            tag = conf.replace("-", "").lower()
            for q in ("F_m", "L5", "F_m_first_max", "L5_first_max"):
                extra_attrs[f"map_{q}_{tag}"] = float(np.mean(np.asarray(mm[q])[lo - 1:hi]))
        extra_attrs["map_zeta"] = zm
        extra_attrs["map_region"] = [lo, hi]
    # particle 1 of the S-W chain at shell_zeta: its compression from the FE curve
    zs = cfg.get("shell_zeta")
    lab = f"S-W zeta={float(zs):g}" if zs is not None else ""
    if lab in labels:
        from scipy.interpolate import PchipInterpolator

        sc_map, _, _ = _mech_scene(cal, lab, cfg, count, float(cfg["striker"]["velocity"]),
                                   record_contacts=[0, 1])
        sc_map["duration"] = _mech_duration(cal, lab, cfg, count)
        sc = build_scene(sc_map, _table(cfg))
        res = run(sc.system, sc.duration, sc.record, sc.numerics)
        results.append(res)
        hashes.append(sc.hash)
        g = cal.sel(geometry=lab)
        w_of = PchipInterpolator(np.concatenate([[0.0], g.force.values]),
                                 np.concatenate([[0.0], g.w.values]), extrapolate=True)
        F = np.clip(res.contact_force, 0.0, None)
        # as the reduced layer model reads particle 1 (granular.physics.composite): half
        # the first link's approach (one half compression w of the FE curve) plus the
        # particle's share of the striker's Hertz approach, by the two bodies'
        # compliances (1 - nu^2)/E (the particle's: the FE-equivalent modulus)
        K_hz = float(sc.system.law(0).K)
        st = _table(cfg)[cfg["striker"]["material"]]
        s_sph = (1.0 - st.nu**2) / st.E
        s_cyl = (1.0 - float(g.nu_shell) ** 2) / float(g.E_e_homogeneous)
        share = s_cyl / (s_sph + s_cyl)
        comp = w_of(F[:, 1]) + share * (F[:, 0] / K_hz) ** (2.0 / 3.0)
        extra_attrs["shell_compression_particle1"] = float(np.max(comp))
        extra_attrs["shell_striker_share"] = share
        extra_attrs["shell_zeta"] = float(zs)
        extra_attrs["shell_beyond_calibration"] = int(F.max() > float(g.force.values[-1]))
    # Fig. 11 with the sandwich calibration
    sw_data = {}
    if len(inputs) > 1 and cfg.get("zeta_star"):
        with xr.open_dataset(inputs[1]) as f:
            scal = f.load()
        slabels = set(scal.geometry.values.tolist())
        zst = [float(z) for z in cfg["zeta_star"]]
        Vs = np.full((len(SANDWICH), len(zst)), np.nan)
        Vs1 = np.full_like(Vs, np.nan)
        for ci, conf in enumerate(SANDWICH):
            for k, z in enumerate(progress(zst, f"ch2 mechanics {conf}")):
                lab = f"{conf} zeta_star={z:g}"
                if lab not in slabels:
                    raise SceneError("ch2.mechanics.zeta_star",
                                     f"{lab} not in the calibration {inputs[1]}; add it to "
                                     "contact_laws.families.sandwich_ch2.zeta_star")
                sc_map, _, _ = _mech_scene(scal, lab, cfg, count,
                                           float(cfg["striker"]["velocity"]),
                                           record_contacts=contacts)
                sc_map["duration"] = _mech_duration(scal, lab, cfg, count)
                sc = build_scene(sc_map, _table(cfg))
                res = run(sc.system, sc.duration, sc.record, sc.numerics)
                results.append(res)
                hashes.append(sc.hash)
                m = _measure(res, contacts, (i, j), a, thr)
                Vs[ci, k] = m["V"]
                Vs1[ci, k] = m["V_first_max"]
        sw_data = {"V_dem_sandwich": (("sandwich", "zeta_star"), Vs,
                                      {"units": "m s-1", "long_name": "DEM speed, sandwich "
                                       "chains with FE contact laws"}),
                   "V_dem_sandwich_first_max": (("sandwich", "zeta_star"), Vs1,
                                                {"units": "m s-1", "long_name": "the same "
                                                 "from the first local maxima"})}
    for q, v in sw_data.items():
        ds[q] = v
    if sw_data:
        ds = ds.assign_coords(sandwich=list(SANDWICH),
                              zeta_star=("zeta_star", [float(z) for z in cfg["zeta_star"]],
                                         {"units": "1"}))
    _attrs_ok(ds, results, hashes, "ch2 mechanics")
    ds.attrs.update(extra_attrs)
    ds.attrs.update({"V_S_dem_first_max": refm["S"]["V_first_max"] if "S" in refm
                     else float("nan"),
                     "V_S_dem": ref.get("S", float("nan")),
                     "V_W_dem": ref.get("W", float("nan")),
                     "V_validation_sw": Vval.get("S-W", float("nan")),
                     "V_validation_ws": Vval.get("W-S", float("nan")),
                     "V_ratio_ws_over_sw": Vval["W-S"] / Vval["S-W"],
                     "V_ratio_ws_over_sw_first_max": Vval1["W-S"] / Vval1["S-W"],
                     "experiment_ratio": float(val["experiment_ratio"]),
                     "probes": [i, j], "calibration": str(inputs[0]),
                     "contact_laws": "plane-strain FE (granular.mechanics), tabulated"})
    return ds
