"""Chapter 3: equivalent systems of Hertzian sphere chains (Zhang sec. 3.1-3.2, App. D-F).

* :func:`sensor` - N = 20 chains with sensor particles 5 and 10 (Tables 3, 4, 5,
  Fig. 16, Fig. 56): wave speed and peak interval from the maxima of the sensor-particle
  force ``(F_left + F_right)/2`` (App. D), v_m, and the coefficient alpha of Eq. 54.
* :func:`groups` - the four generalized and four restricted groups (Figs. 20, 22, 60,
  markers of Fig. 18), each pair integrated with one common time step, with the
  equivalence error ``max |v_a - v_b| / v_m`` at the dissertation's diameters and at the
  diameter of the beta rule (:func:`granular.physics.equivalence.generalized_diameter`).
* :func:`decay` - App. E: a 0.1 mm gap between particles 11 and 12 and guide friction
  f = 0.3 against the ideal chain (Figs. 57, 59).

Every chain is struck by a sphere identical to its particles (sec. 3.1.1, Eq. 39) and
ends on a rigid wall (the fixed rigid base plate of the FE model, sec. 3.1.3).

Measurement conventions (stated once, used by all three studies)
-----------------------------------------------------------------
* *First hump*: the part of a record from the first sample above ``hump_fraction`` of
  the record's maximum to the next sample below it. The wall reflects the wave and the
  returning wave can be larger ("increasing trend during rebounding", App. F), so
  maxima are always those of the first hump, never global ones.
* *Peak time*: the sample maximum of the first hump refined by the parabola through it
  and its two neighbours. Series are recorded at every time step for this, then
  decimated to ``samples`` points for storage.

Every study function takes ``(cfg, materials=None)``: ``materials`` (name -> Material)
is the table the scenes' material names resolve in; the pipeline passes the constants
of the rule's params, a direct call without it reads config/materials.yaml.
"""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials, resolve_material
from granular.core.results import RunResult
from granular.core.settings import Numerics, Record
from granular.io.dataset import study_attrs
from granular.io.progress import progress
from granular.laws.contact import hertz_sphere_sphere
from granular.measures import waves
from granular.measures.humps import first_hump
from granular.measures.instrument import instrument_vm, sensor_particle_force
from granular.numerics.integrate import choose_dt, run
from granular.physics import equivalence as eq
from granular.physics import theory
from granular.scene import build_scene
from granular.studies.common import increasing, int_list, integer, n_particles, within

__all__ = ["hump_peak", "chain_scene", "sensor", "groups", "decay"]


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Chapter 3: ``sensor.sensors`` particles in [1, N - 1] (both neighbouring contacts
    inside the chain), ``groups.wave_probes`` particles 1 <= i < j <= N,
    ``decay.contacts`` in [1, N], ``decay.gap.after`` in [1, N - 1]."""
    sen = cfg.get("sensor")
    if isinstance(sen, dict) and "sensors" in sen:
        n = n_particles(sen.get("base", {}))
        if n is not None:
            sensors = int_list(sen["sensors"], "sensor.sensors", 2)
            within(sensors, "sensor.sensors", 1, n - 1, f"particles of the {n}-particle chain "
                                                         "with both contacts in it")
    gr = cfg.get("groups")
    if isinstance(gr, dict) and "wave_probes" in gr:
        n = n_particles(gr.get("base", {}))
        if n is not None:
            probes = int_list(gr["wave_probes"], "groups.wave_probes", 2)
            increasing(probes, "groups.wave_probes")
            within(probes, "groups.wave_probes", 1, n, f"particles of the {n}-particle chain")
    dec = cfg.get("decay")
    if isinstance(dec, dict):
        n = n_particles(dec.get("base", {}))
        if n is not None:
            if "contacts" in dec:
                contacts = int_list(dec["contacts"], "decay.contacts")
                within(contacts, "decay.contacts", 1, n, f"contacts of the {n}-particle chain")
            gap = dec.get("gap")
            if isinstance(gap, dict) and "after" in gap:
                after = integer(gap["after"], "decay.gap.after")
                within([after], "decay.gap.after", 1, n - 1,
                        f"a particle of the {n}-particle chain with a right neighbour", False)



# ----------------------------------------------------------------------------- helpers
def hump_peak(t: np.ndarray, y: np.ndarray, fraction: float) -> tuple[float, float]:
    """Time [s] and value of the first hump's maximum
    (:func:`granular.measures.humps.first_hump`)."""
    h = first_hump(t, y, fraction)
    return h.t_peak, h.peak


def _hump_fwhm(t: np.ndarray, y: np.ndarray, fraction: float) -> float:
    """Full width at half maximum [s] of the first hump."""
    h = first_hump(t, y, fraction)
    stop = min(y.size, h.stop + 1)
    return waves.crossing_width(t[:stop], y[:stop], 0.5)


def _decimate(n: int, samples: int) -> np.ndarray:
    """Indices of at most ``samples`` evenly strided records out of n (first kept)."""
    stride = max(1, int(math.ceil(n / samples)))
    idx = np.arange(0, n, stride)
    return idx[:samples]


def _pad(a: np.ndarray, size: int) -> np.ndarray:
    out = np.full((size,) + a.shape[1:], np.nan)
    out[: a.shape[0]] = a
    return out


def _material(spec: object, key: str, table: dict[str, Material]) -> Material:
    if spec is None:
        raise SceneError(key, "required (a material name or {E, rho, nu})")
    return resolve_material(spec, key, table)


def _positive(x: object, key: str, unit: str) -> float:
    try:
        v = float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise SceneError(key, f"must be a number > 0 ({unit}), got {x!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise SceneError(key, f"must be a finite number > 0 ({unit}), got {x!r}")
    return v


def _fraction(cfg: dict, key: str, where: str) -> float:
    f = cfg.get(key, 0.2)
    try:
        f = float(f)
    except (TypeError, ValueError):
        raise SceneError(f"{where}.{key}", f"must be a number in (0, 0.5), got {f!r}") from None
    if not 0.0 < f < 0.5:
        raise SceneError(f"{where}.{key}", f"must be in (0, 0.5), got {f!r}")
    return f


def _samples(cfg: dict, where: str) -> int:
    n = cfg.get("samples", 1000)
    if isinstance(n, bool) or not isinstance(n, int) or n < 10:
        raise SceneError(f"{where}.samples", f"must be an integer >= 10, got {n!r}")
    return n


def chain_scene(base: dict, material: str | dict, diameter: float, velocity: float,
                duration: float, count: int | None = None, **extra: object) -> dict:
    """The base scene with one sphere group and an identical striker, resized.

    Parameters
    ----------
    base : dict
        Scene mapping with one particle group and a striker.
    material : str or dict
        Material name or inline constants (chain and striker).
    diameter : float
        Sphere diameter [m] (chain and striker).
    velocity : float
        Striker velocity [m/s].
    duration : float
        Simulated time [s].
    count : int, optional
        Number of chain particles (default: the base's).
    **extra
        Further scene keys (``gaps``, ``friction`` ...).
    """
    sc = copy.deepcopy(base)
    if len(sc.get("particles", [])) != 1:
        raise SceneError("base.particles", "must hold exactly one particle group")
    grp = sc["particles"][0]
    grp.update({"material": material, "diameter": diameter})
    if count is not None:
        grp["count"] = count
    if "striker" not in sc:
        raise SceneError("base.striker", "required: the chain is struck by an identical sphere")
    sc["striker"] = {"shape": "sphere", "material": material, "diameter": diameter,
                     "velocity": velocity}
    sc["duration"] = duration
    sc.update(extra)
    return sc


# ----------------------------------------------------------------------------- sensor
def _sensor_case(base: dict, case: dict, key: str, sensors: tuple[int, int],
                 table: dict[str, Material], transits: float, frac: float
                 ) -> tuple[dict, RunResult, str]:
    mat = _material(case.get("material"), f"{key}.material", table)
    D = _positive(case.get("diameter"), f"{key}.diameter", "m")
    v = _positive(case.get("velocity"), f"{key}.velocity", "m/s")
    V_th = float(eq.speed_from_impact(mat, v))
    sc = build_scene(chain_scene(base, case["material"], D, v, transits * D / V_th), table)
    N = sc.n_particles
    for s in sensors:
        if not 1 <= s <= N - 1:
            raise SceneError("sensor.sensors", f"sensor particles must be in [1, {N - 1}] "
                                               f"(both neighbouring contacts inside the "
                                               f"chain), got {s}")
    links = tuple(x for s in sensors for x in (s - 1, s))
    rec = Record(links=links, bodies=sensors, fields=("contact_force", "velocity"))
    res = run(sc.system, sc.duration, rec, sc.numerics)
    F = res.contact_force
    out: dict = {"V_theory": V_th, "v_m_theory": float(eq.striker_vm(v)),
                 "c": eq.sound_speed(mat), "beta": eq.beta_of(mat, D)}
    t_force, t_vel, vm, pf, pc, alpha = [], [], [], [], [], []
    t_force1, t_vel1, vm1 = [], [], []  # the first local maxima (the other reading)
    avg = np.empty((res.time.size, 2))
    for j in range(2):
        left, right = F[:, 2 * j], F[:, 2 * j + 1]
        avg[:, j] = sensor_particle_force(left, right)
        hf = first_hump(res.time, avg[:, j], frac)
        hv = first_hump(res.time, res.velocity[:, j], frac)
        t_force1.append(hf.t_first_max)
        t_vel1.append(hv.t_first_max)
        vm1.append(hv.first_max)
        tf, fm = hump_peak(res.time, avg[:, j], frac)
        _, fl = hump_peak(res.time, left, frac)
        _, fr = hump_peak(res.time, right, frac)
        tv, vv = hump_peak(res.time, res.velocity[:, j], frac)
        t_force.append(tf)
        t_vel.append(tv)
        vm.append(vv)
        pf.append(fm)
        pc.append(0.5 * (fl + fr))
        alpha.append(0.5 * (fl + fr) / fm)
    dist = (sensors[1] - sensors[0]) * D
    out.update({
        "V_dem": waves.speed_from_peaks(t_force[0], t_force[1], dist),
        "V_dem_velocity": waves.speed_from_peaks(t_vel[0], t_vel[1], dist),
        "dT_dem": t_force[1] - t_force[0], "t_peak": t_force, "v_m_dem": vm,
        "V_dem_first_max": waves.speed_from_peaks(t_force1[0], t_force1[1], dist),
        "dT_dem_first_max": t_force1[1] - t_force1[0], "v_m_dem_first_max": vm1,
        "peak_particle_force": pf, "peak_contact_force": pc, "alpha": alpha,
        "avg": avg, "material_name": mat.name, "mat": mat, "diameter": D, "velocity": v,
    })
    return out, res, sc.hash


PAPER_ROLES = ("V_theory", "V_fe", "V_exp", "v_m_exp", "dT_exp")


def _paper_refs(cfg: dict, cases: list[dict], ids: list[str]) -> dict:
    """The dissertation's numbers each case is compared with: ``{case: {role: entry}}``.

    A case's optional ``paper`` mapping names, per role of :data:`PAPER_ROLES`, an id (or
    a list of ids: Tables 3 and 5 repeat a number) of config/paper_values.yaml;
    ``cfg["paper_values"]`` (supplied by the pipeline from that file) gives
    ``{id: {value, pm}}``. Without it only the ids are kept. Each entry is a list of
    ``{id, value, pm}``.
    """
    known = cfg.get("paper_values") or {}
    out: dict = {}
    for i, (case, cid) in enumerate(zip(cases, ids, strict=True)):
        refs = case.get("paper") or {}
        if not isinstance(refs, dict):
            raise SceneError(f"sensor.cases[{i}].paper", f"must map roles {list(PAPER_ROLES)} "
                                                         "to paper ids")
        for role, pid in refs.items():
            if role not in PAPER_ROLES:
                raise SceneError(f"sensor.cases[{i}].paper.{role}",
                                 f"unknown role; allowed: {list(PAPER_ROLES)}")
            pids = pid if isinstance(pid, list) else [pid]
            entries = []
            for p in pids:
                if known and p not in known:
                    raise SceneError(f"sensor.cases[{i}].paper.{role}",
                                     f"{p!r} is not a ch3 id of config/paper_values.yaml")
                e = known.get(p, {})
                entries.append({"id": str(p), "value": e.get("value"), "pm": e.get("pm")})
            out.setdefault(cid, {})[role] = entries
    return out


def sensor(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """N = 20 chains with sensor particles (Tables 3-5, Figs. 16 and 56).

    For every case (material, diameter, striker velocity) the chain of the base scene is
    struck by an identical sphere. Measured at the two sensor particles i < j:

    * ``V_dem = (j - i) 2R / (t_j - t_i)`` with t the first-hump maximum times of the
      sensor-particle force ``(F_left + F_right)/2`` (App. D; Table 3 and 5);
      ``dT_dem = t_j - t_i`` (Table 4); ``V_dem_velocity`` the same from the particle
      velocity maxima;
    * ``v_m_dem`` the first-hump maximum velocity of each sensor particle (Table 4);
    * ``alpha`` = mean of the two neighbouring contacts' maximum forces over the maximum
      sensor-particle force (the coefficient of Eq. 54 / Fig. 56).

    Theory: ``V_theory`` by Eq. 42 then Eq. 37 (c of Eq. 5), ``v_m_theory`` by Eq. 42.

    Parameters
    ----------
    cfg : dict
        ``sensors`` [i, j], ``duration_transits`` (run time in units of 2R/V_theory),
        ``hump_fraction``, ``samples``, ``base`` (scene), ``cases`` (list of
        ``{id, material, diameter, velocity[, paper]}``), optional ``paper_values``
        (see :func:`_paper_refs`; stored as the JSON attribute ``paper_refs``).
    """
    table = load_materials() if materials is None else materials
    base = cfg["base"]
    sensors = tuple(int(s) for s in cfg["sensors"])
    if len(sensors) != 2 or sensors[0] >= sensors[1]:
        raise SceneError("sensor.sensors", f"must be two particle numbers i < j, got {sensors}")
    transits = _positive(cfg.get("duration_transits", 22), "sensor.duration_transits", "-")
    frac = _fraction(cfg, "hump_fraction", "sensor")
    nsamp = _samples(cfg, "sensor")
    cases = cfg["cases"]
    if not isinstance(cases, list) or not cases:
        raise SceneError("sensor.cases", "must be a non-empty list of cases")
    ids = [str(c.get("id", f"case{i}")) for i, c in enumerate(cases)]
    if len(set(ids)) != len(ids):
        raise SceneError("sensor.cases", f"case ids must be unique, got {ids}")
    outs, results, hashes = [], [], []
    for i, case in enumerate(progress(cases, "ch3 sensor cases")):
        o, res, h = _sensor_case(base, case, f"sensor.cases[{i}]", sensors, table,
                                 transits, frac)
        idx = _decimate(res.time.size, nsamp)
        o["series"] = {
            "time": res.time[idx],
            "left": res.contact_force[idx][:, 0::2],
            "right": res.contact_force[idx][:, 1::2],
            "avg": o.pop("avg")[idx],
            "velocity": res.velocity[idx],
        }
        o.update({"energy_error": res.energy_error, "stability_margin": res.stability_margin,
                  "dt": res.dt})
        outs.append(o)
        results.append(res)
        hashes.append(h)
    # the instrument (App. D): each sensor particle's peak force times the pipeline's
    # own alpha (the mean over every case and sensor, as the text uses one 1.35), then
    # v_m from the solitary-wave relations (granular.measures.instrument)
    alpha_pipe = float(np.mean([o["alpha"] for o in outs]))
    for o in outs:
        m = o["mat"]
        K = hertz_sphere_sphere(m, o["diameter"] / 2, m, o["diameter"] / 2).K
        o["v_m_instrument"] = [instrument_vm(f, alpha_pipe, K, o["diameter"], o["c"])
                               for f in o["peak_particle_force"]]
    S = max(o["series"]["time"].size for o in outs)

    def stack(name: str) -> np.ndarray:
        return np.stack([_pad(o["series"][name], S) for o in outs])

    def scal(name: str) -> np.ndarray:
        return np.array([o[name] for o in outs], dtype=float)

    def cs(units: str, long: str) -> dict:
        return {"units": units, "long_name": long}

    ds = xr.Dataset(
        {
            "time": (("case", "sample"), stack("time"), cs("s", "sample time")),
            "force_left": (("case", "sample", "sensor"), stack("left"),
                           cs("N", "contact force on the striker side of the sensor particle")),
            "force_right": (("case", "sample", "sensor"), stack("right"),
                            cs("N", "contact force on the wall side of the sensor particle")),
            "particle_force": (("case", "sample", "sensor"), stack("avg"),
                               cs("N", "sensor-particle force (F_left + F_right)/2, App. D")),
            "velocity": (("case", "sample", "sensor"), stack("velocity"),
                         cs("m s-1", "sensor particle velocity")),
            "V_dem": ("case", scal("V_dem"),
                      cs("m s-1", "DEM speed from sensor-particle force maxima")),
            "V_dem_velocity": ("case", scal("V_dem_velocity"),
                               cs("m s-1", "DEM speed from sensor velocity maxima")),
            "V_theory": ("case", scal("V_theory"), cs("m s-1", "theory speed, Eqs. 42 and 37")),
            "dT_dem": ("case", scal("dT_dem"),
                       cs("s", "interval between the sensor-particle force maxima")),
            "V_dem_first_max": ("case", scal("V_dem_first_max"),
                                cs("m s-1", "the same speed from the first local maxima")),
            "dT_dem_first_max": ("case", scal("dT_dem_first_max"),
                                 cs("s", "the same interval between first local maxima")),
            "v_m_dem_first_max": (("case", "sensor"),
                                  np.array([o["v_m_dem_first_max"] for o in outs]),
                                  cs("m s-1", "first local maximum of the sensor velocity")),
            "v_m_theory": ("case", scal("v_m_theory"), cs("m s-1", "v_m of Eq. 42")),
            "v_m_dem": (("case", "sensor"), np.array([o["v_m_dem"] for o in outs]),
                        cs("m s-1", "first-hump maximum velocity of the sensor particle")),
            "v_m_instrument": (("case", "sensor"),
                               np.array([o["v_m_instrument"] for o in outs]),
                               cs("m s-1", "v_m as the experiment infers it: peak "
                                           "sensor-particle force x the pipeline's alpha, "
                                           "then the solitary-wave relations (App. D)")),
            "t_peak": (("case", "sensor"), np.array([o["t_peak"] for o in outs]),
                       cs("s", "time of the sensor-particle force maximum")),
            "peak_particle_force": (("case", "sensor"),
                                    np.array([o["peak_particle_force"] for o in outs]),
                                    cs("N", "maximum sensor-particle force")),
            "peak_contact_force": (("case", "sensor"),
                                   np.array([o["peak_contact_force"] for o in outs]),
                                   cs("N", "mean of the neighbouring contacts' maximum forces")),
            "alpha": (("case", "sensor"), np.array([o["alpha"] for o in outs]),
                      cs("1", "max contact force / max sensor-particle force (Eq. 54)")),
            "c": ("case", scal("c"), cs("m s-1", "sound-speed parameter c, Eq. 5")),
            "beta": ("case", scal("beta"), cs("m-1/2 s-2", "beta of Eq. 28")),
            "energy_error": ("case", scal("energy_error"), cs("1", "relative energy error")),
            "stability_margin": ("case", scal("stability_margin"), cs("1", "dt_crit / dt")),
            "dt": ("case", scal("dt"), cs("s", "time step")),
        },
        coords={
            "case": ("case", ids, {"long_name": "case id"}),
            "sensor": ("sensor", list(sensors), {"long_name": "sensor particle number"}),
            "material": ("case", [o["material_name"] for o in outs],
                         {"long_name": "material (config/materials.yaml)"}),
            "diameter": ("case", scal("diameter"), cs("m", "sphere diameter 2R")),
            "striker_velocity": ("case", scal("velocity"), cs("m s-1", "striker velocity v_i")),
        },
    )
    ds.attrs.update(study_attrs(results, hashes, "ch3 sensor chains"))
    ds.attrs.update({"paper_refs": json.dumps(_paper_refs(cfg, cases, ids)),
                     "sensors": list(sensors), "hump_fraction": frac,
                     "n_particles": int(base["particles"][0]["count"]),
                     "alpha_instrument": alpha_pipe,
                     "end": "rigid wall", "striker": "identical to the chain particles"})
    return ds


# ----------------------------------------------------------------------------- groups
def _pair_runs(base: dict, sys_a: tuple[Material, str | dict, float],
               sys_b: tuple[Material, str | dict, float], v: float, transits: float,
               table: dict[str, Material] | None = None
               ) -> tuple[RunResult, RunResult, str, str]:
    """Integrate two chains with one common dt and duration (aligned samples)."""
    N = int(base["particles"][0]["count"])
    durs = [transits * (N + 1) * D / float(eq.speed_from_impact(m, v))
            for m, _, D in (sys_a, sys_b)]
    duration = max(durs)
    scenes = [build_scene(chain_scene(base, spec, D, v, duration), table) for _, spec, D in
              (sys_a, sys_b)]
    # the same dt for both: with equal beta the two ODEs are then the same discrete
    # map and their solutions agree to round-off (the tests rely on this)
    dt = min(choose_dt(s.system, duration, s.numerics)[0] for s in scenes)
    rec = Record(links=(), bodies=tuple(range(1, N + 1)), fields=("velocity",))
    out = []
    for s in scenes:
        num = Numerics(dt=dt, energy_tolerance=s.numerics.energy_tolerance,
                       min_stability_margin=s.numerics.min_stability_margin,
                       energy_samples=s.numerics.energy_samples)
        out.append(run(s.system, s.duration, rec, num))
    return out[0], out[1], scenes[0].hash, scenes[1].hash


def _wave_measures(res: RunResult, probes: tuple[int, int], D: float, frac: float
                   ) -> tuple[float, float, float]:
    """DEM speed [m/s], FWHM width [m] and v_m [m/s] from two probe particles."""
    p1, p2 = probes
    t1, _ = hump_peak(res.time, res.velocity[:, p1 - 1], frac)
    t2, vm = hump_peak(res.time, res.velocity[:, p2 - 1], frac)
    V = waves.speed_from_peaks(t1, t2, (p2 - p1) * D)
    fwhm = _hump_fwhm(res.time, res.velocity[:, p2 - 1], frac) * V
    return V, fwhm, vm


def equivalence_errors(res_a: RunResult, res_b: RunResult, frac: float
                       ) -> tuple[float, float]:
    """Equivalence error over the whole run and over the first pass.

    The first pass ends at the first-hump velocity maximum of the last particle of
    system a (the wave reaching the wall).
    """
    va, vb = res_a.velocity, res_b.velocity
    full = eq.equivalence_error(va, vb)
    t_last, _ = hump_peak(res_a.time, va[:, -1], frac)
    k = int(np.searchsorted(res_a.time, t_last)) + 1
    first = eq.equivalence_error(va[:k], vb[:k])
    return full, first


def groups(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Generalized and restricted groups (Figs. 20, 22, 60; markers of Fig. 18).

    Each group is a pair (a, b) of 10-sphere chains with identical strikers at v_i. It
    is run twice: with b at the dissertation's diameter (variant ``paper``) and with b
    at the diameter :func:`granular.physics.equivalence.generalized_diameter` gives from a
    (variant ``beta_rule``, equal beta by construction). Both chains of a variant share
    one time step and duration, so their velocity records are sampled at the same
    times. Measured: equivalence error ``max |v_a - v_b| / v_m`` (whole run and first
    pass), DEM speed and FWHM width from the ``wave_probes`` particles' velocity humps.

    Parameters
    ----------
    cfg : dict
        ``velocity``, ``duration_transits``, ``wave_probes``, ``hump_fraction``,
        ``samples``, ``unit_time``, ``base`` (scene), ``generalized`` and ``restricted``
        (lists of ``{a: {material, diameter}, b: {material, diameter}}``).
    """
    table = load_materials() if materials is None else materials
    base = cfg["base"]
    v = _positive(cfg.get("velocity"), "groups.velocity", "m/s")
    transits = _positive(cfg.get("duration_transits", 2.6), "groups.duration_transits", "-")
    frac = _fraction(cfg, "hump_fraction", "groups")
    nsamp = _samples(cfg, "groups")
    tau = _positive(cfg.get("unit_time", 1.0), "groups.unit_time", "s")
    probes = tuple(int(p) for p in cfg["wave_probes"])
    N = int(base["particles"][0]["count"])
    if len(probes) != 2 or not 1 <= probes[0] < probes[1] <= N:
        raise SceneError("groups.wave_probes", f"must be two particle numbers "
                                               f"1 <= i < j <= {N}, got {probes}")
    entries: list[tuple[str, str, dict]] = []
    for kind in ("generalized", "restricted"):
        lst = cfg.get(kind, [])
        if not isinstance(lst, list):
            raise SceneError(f"groups.{kind}", "must be a list of pairs {a, b}")
        for i, g in enumerate(lst):
            entries.append((f"{kind[0]}{i + 1}", kind, g))
    if not entries:
        raise SceneError("groups", "needs at least one generalized or restricted pair")
    variants = ("paper", "beta_rule")
    G, P = len(entries), N
    vel = np.full((G, 2, 2, nsamp, P), np.nan)
    tim = np.full((G, 2, nsamp), np.nan)
    shape3 = (G, 2, 2)
    arr = {k: np.full(shape3, np.nan) for k in ("diameter", "beta", "V_dem", "width_dem",
                                                 "v_m_dem", "V_theory", "width_theory",
                                                 "energy_error")}
    err_full = np.full((G, 2), np.nan)
    err_first = np.full((G, 2), np.nan)
    dts = np.full((G, 2), np.nan)
    c = np.full((G, 2), np.nan)
    mats: list[list[str]] = []
    results, hashes = [], []
    fwhm_ratio = theory.crossing_width_over_support(1.5, 0.5)
    for gi, (gid, kind, g) in enumerate(progress(entries, "ch3 equivalent groups")):
        key = f"groups.{kind}[{int(gid[1:]) - 1}]"
        if not isinstance(g, dict) or set(g) != {"a", "b"}:
            raise SceneError(key, "must be a mapping with keys a and b")
        sys = []
        for s in ("a", "b"):
            spec = g[s]
            if not isinstance(spec, dict):
                raise SceneError(f"{key}.{s}", "must be {material, diameter}")
            m = _material(spec.get("material"), f"{key}.{s}.material", table)
            D = _positive(spec.get("diameter"), f"{key}.{s}.diameter", "m")
            sys.append((m, spec["material"], D))
        mats.append([sys[0][0].name, sys[1][0].name])
        c[gi] = [eq.sound_speed(sys[0][0]), eq.sound_speed(sys[1][0])]
        D_rule = eq.generalized_diameter(sys[1][0], sys[0][0], sys[0][2])
        for vi, variant in enumerate(variants):
            b = sys[1] if variant == "paper" else (sys[1][0], sys[1][1], D_rule)
            ra, rb, ha, hb = _pair_runs(base, sys[0], b, v, transits, table)
            results += [ra, rb]
            hashes += [ha, hb]
            err_full[gi, vi], err_first[gi, vi] = equivalence_errors(ra, rb, frac)
            dts[gi, vi] = ra.dt
            idx = _decimate(ra.time.size, nsamp)
            tim[gi, vi, : idx.size] = ra.time[idx]
            for si, (res, (m, _, D)) in enumerate(((ra, sys[0]), (rb, b))):
                vel[gi, vi, si, : idx.size] = res.velocity[idx]
                V, w, vm = _wave_measures(res, probes, D, frac)
                arr["diameter"][gi, vi, si] = D
                arr["beta"][gi, vi, si] = eq.beta_of(m, D)
                arr["V_dem"][gi, vi, si] = V
                arr["width_dem"][gi, vi, si] = w
                arr["v_m_dem"][gi, vi, si] = vm
                arr["V_theory"][gi, vi, si] = float(eq.speed_from_impact(m, v))
                arr["width_theory"][gi, vi, si] = fwhm_ratio * eq.width(D)
                arr["energy_error"][gi, vi, si] = res.energy_error
    v_m = float(eq.striker_vm(v))
    R_bar, V_bar = eq.map_coordinates(c[:, None, :], 0.5 * arr["diameter"], v_m, tau)
    dims3 = ("group", "variant", "system")

    def cs(units: str, long: str) -> dict:
        return {"units": units, "long_name": long}

    ds = xr.Dataset(
        {
            "time": (("group", "variant", "sample"), tim, cs("s", "sample time")),
            "velocity": (("group", "variant", "system", "sample", "particle"), vel,
                         cs("m s-1", "particle velocity")),
            "diameter": (dims3, arr["diameter"], cs("m", "sphere diameter 2R")),
            "beta": (dims3, arr["beta"], cs("m-1/2 s-2", "beta of Eq. 28")),
            "c": (("group", "system"), c, cs("m s-1", "sound-speed parameter c, Eq. 5")),
            "rel_dbeta": (("group", "variant"), arr["beta"][:, :, 1] / arr["beta"][:, :, 0] - 1,
                          cs("1", "beta_b / beta_a - 1")),
            "rel_dc": ("group", c[:, 1] / c[:, 0] - 1, cs("1", "c_b / c_a - 1")),
            "error_full": (("group", "variant"), err_full,
                           cs("1", "max |v_a - v_b| / v_m over the whole run")),
            "error_first": (("group", "variant"), err_first,
                            cs("1", "max |v_a - v_b| / v_m over the first pass")),
            "V_dem": (dims3, arr["V_dem"], cs("m s-1", "DEM speed between the wave probes")),
            "width_dem": (dims3, arr["width_dem"],
                          cs("m", "DEM FWHM of the probe velocity hump times V_dem")),
            "v_m_dem": (dims3, arr["v_m_dem"], cs("m s-1", "DEM maximum velocity at the probe")),
            "V_theory": (dims3, arr["V_theory"], cs("m s-1", "theory speed, Eqs. 42 and 37")),
            "width_theory": (dims3, arr["width_theory"],
                             cs("m", "FWHM of the cos^4 profile of support L_s, Eq. 43")),
            "R_bar": (dims3, R_bar, cs("1", "normalized radius R / (v_m tau)")),
            "V_bar": (dims3, V_bar, cs("1", "normalized theory speed V_s / c")),
            "V_bar_dem": (dims3, arr["V_dem"] / c[:, None, :],
                          cs("1", "normalized DEM speed V_dem / c")),
            "energy_error": (dims3, arr["energy_error"], cs("1", "relative energy error")),
            "dt": (("group", "variant"), dts, cs("s", "common time step of the pair")),
        },
        coords={
            "group": ("group", [e[0] for e in entries], {"long_name": "group id"}),
            "kind": ("group", [e[1] for e in entries], {"long_name": "equivalence type"}),
            "variant": ("variant", list(variants),
                        {"long_name": "diameter of system b: dissertation's or beta rule's"}),
            "system": ("system", ["a", "b"], {"long_name": "system of the pair"}),
            "material": (("group", "system"), np.array(mats, dtype=str),
                         {"long_name": "material (config/materials.yaml)"}),
            "particle": ("particle", np.arange(1, P + 1), {"long_name": "particle number"}),
        },
    )
    ds.attrs.update(study_attrs(results, hashes, "ch3 equivalent groups"))
    ds.attrs.update({"striker_velocity": v, "v_m_theory": v_m, "unit_time": tau,
                     "wave_probes": list(probes), "n_particles": N, "hump_fraction": frac,
                     "end": "rigid wall", "striker": "identical to the chain particles"})
    return ds


# ----------------------------------------------------------------------------- decay
def decay(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """App. E: a gap and guide friction against the ideal chain (Figs. 57, 59).

    Three runs of the base scene with one common time step: ``ideal``, ``gap`` (the
    config's gap, default 0.1 mm between particles 11 and 12) and ``friction``
    (Coulomb guide friction ``mu g`` on every particle). Recorded: contact forces of the
    ``contacts`` (contact k joins particles k and k + 1) and their first-hump maxima.

    Parameters
    ----------
    cfg : dict
        ``contacts``, ``hump_fraction``, ``samples``, ``gap`` {after, size},
        ``friction`` {coefficient[, g]}, ``base`` (scene).
    """
    base = cfg["base"]
    frac = _fraction(cfg, "hump_fraction", "decay")
    nsamp = _samples(cfg, "decay")
    contacts = tuple(int(k) for k in cfg["contacts"])
    variants = {"ideal": {}, "gap": {"gaps": [dict(cfg["gap"])]},
                "friction": {"friction": dict(cfg["friction"])}}
    scenes = {}
    for name, extra in variants.items():
        sc = copy.deepcopy(base)
        sc.update(extra)
        try:
            scenes[name] = build_scene(sc, materials)
        except SceneError as exc:
            raise SceneError(f"decay.{name}.{exc.key}", exc.message) from None
    N = scenes["ideal"].n_particles
    for k in contacts:
        if not 1 <= k <= N:
            raise SceneError("decay.contacts", f"contact numbers must be in [1, {N}], got {k}")
    ideal = scenes["ideal"]
    dt = choose_dt(ideal.system, ideal.duration, ideal.numerics)[0]
    rec = Record(links=contacts, bodies=(), fields=("contact_force",))
    names = list(variants)
    results, hashes = [], []
    F = None
    peaks = np.full((len(names), len(contacts)), np.nan)
    peak_t = np.full_like(peaks, np.nan)
    for i, name in enumerate(names):
        s = scenes[name]
        num = Numerics(dt=dt, energy_tolerance=s.numerics.energy_tolerance,
                       min_stability_margin=s.numerics.min_stability_margin,
                       energy_samples=s.numerics.energy_samples)
        res = run(s.system, s.duration, rec, num)
        results.append(res)
        hashes.append(s.hash)
        idx = _decimate(res.time.size, nsamp)
        if F is None:
            F = np.full((len(names), idx.size, len(contacts)), np.nan)
            time = res.time[idx]
        F[i] = res.contact_force[idx]
        for j in range(len(contacts)):
            peak_t[i, j], peaks[i, j] = hump_peak(res.time, res.contact_force[:, j], frac)
    ds = xr.Dataset(
        {
            "contact_force": (("case", "time", "contact"), F,
                              {"units": "N", "long_name": "contact force"}),
            "peak_force": (("case", "contact"), peaks,
                           {"units": "N", "long_name": "first-hump maximum contact force"}),
            "peak_time": (("case", "contact"), peak_t,
                          {"units": "s", "long_name": "time of the first-hump maximum"}),
            "peak_ratio": (("case", "contact"), peaks / peaks[0],
                           {"units": "1", "long_name": "peak force / ideal chain's"}),
            "energy_error": ("case", [r.energy_error for r in results],
                             {"units": "1", "long_name": "relative energy error"}),
            "dissipated": ("case", [float(r.energy[-1, 3]) for r in results],
                           {"units": "J", "long_name": "energy removed by friction"}),
        },
        coords={"case": ("case", names), "time": ("time", time, {"units": "s"}),
                "contact": ("contact", list(contacts),
                            {"long_name": "contact k joins particles k and k+1"})},
    )
    ds.attrs.update(study_attrs(results, hashes, "ch3 amplitude decay"))
    g = cfg["gap"]
    ds.attrs.update({"gap_after": int(g["after"]), "gap_size": float(g["size"]),
                     "friction_coefficient": float(cfg["friction"]["coefficient"]),
                     "hump_fraction": frac, "dt": dt,
                     "striker_velocity": float(base["striker"]["velocity"]),
                     "material": str(base["particles"][0]["material"]),
                     "diameter": float(base["particles"][0]["diameter"])})
    return ds
