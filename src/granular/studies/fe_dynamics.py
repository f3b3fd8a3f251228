"""Issue 22, phase 2: the elastodynamic FE model against the pipeline's DEM routes.

Zhang sec. 4.1.1.2 ran Chapter 4.1's chains as 3D ABAQUS/Explicit models of every
tube; the pipeline (target ``ch4_hc``) runs them as point masses whose links are the
static plane-strain calibration of the tube (``contact_laws/tubes_al6061``). This
study runs one reduced scene both ways and reports the point-mass routes' model error
against the FE on the same measures:

* the scene: ``count`` Al 6061 tubes (R/t = 20, 2R = l = 19.05 mm, ``al6061_ch4``) in a
  row on a fixed rigid wall, struck at each case's velocity by an impactor of the
  tube's mass (M/m = 1);
* the impactors: a **tube** of the chain's section (FE: a deformable body; DEM: the
  tube-tube link) and the pipeline's default **PTFE sphere** of 15.88 mm (FE: an
  external rigid :class:`granular.fe_dynamics.Striker` whose force follows the 3D Hertz
  law of a sphere on the tube's side, spread uniformly over the tube's length and over
  a patch of the section, the Hertz contact radius or at least one contact segment;
  DEM: that Hertz law in series with the tube's half ring compression from the
  calibration, ``ch4_hc.impactor_law``). Left out by the FE sphere route: the sphere's
  own deformation beyond Hertz and its waves, and the 3D localisation of its load on
  one point of the tube's length (plane strain spreads it over the whole length), the
  same as the DEM route leaves out; and at 10 m/s the Hertz contact radius (1.1 mm)
  is over twice the wall (0.48 mm), where a half-space law is itself a stretch, in both
  routes;
* the routes: ``fe`` (:func:`granular.fe_dynamics.ch4.hc_chain`, plane strain,
  total-Lagrangian, every body meshed) and the DEM chain of ``ch4_hc``
  (:func:`granular.studies.ch4_hc.chain_scene`) on the calibration as tabulated
  (``tabulated``) and as its fitted power law (``power``).

Measures (SPEC sec. 0), on the particle force ``(F_left + F_right) / 2`` of tube 1 and
of tube ``probe``, each route's records low-passed by the same filter (4th-order
Butterworth at ``lowpass`` Hz, forward and backward; 20 kHz keeps the tubes'
ovalisation mode, 3.4-3.6 kHz, docs/fe_dynamics.md): the low-passed peaks F_1, F_N,
their ratio F_N / F_1, the arrival time at the far side of tube N (the impulse through
the contact beyond it first reaching ``arrival_fraction`` of the impactor's momentum
M v: an integral of the force, so it does not jump between the FE's humps of similar
height as a threshold of the peak does) and the raw peaks (FE raw peaks carry the rings' wall
slaps and are mesh-converged only to about 10-20 %, benchmarks/fe_dynamics_mesh.md).
Model error ``(DEM - FE) / FE`` per quantity, and each route's CPU time (marked
``nondeterministic``: a measurement of the machine, not gated).

With a short chain the wall is next to tube N, so F_N / F_1 is not the text's mu(16)
(sec. 4.1.3.1); the full set (``set: full``) runs the text's 20 tubes at its four
speeds and reports mu(16).
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import replace

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.fe_dynamics.ch4 import hc_chain, lowpass, sphere_striker
from granular.fe_dynamics.provenance import fe_hash
from granular.io.dataset import study_attrs
from granular.measures.instrument import sensor_particle_force
from granular.mechanics.calibrated import geometry_of
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies import ch4_hc
from granular.studies.common import TIMING, integer, join_chunks

__all__ = ["check_config", "chain", "fe_hash", "fe_run", "measures", "merge_chain",
           "merge_switches", "momentum_of", "switches", "thickness", "IMPACTORS",
           "QUANTITIES", "ROUTES", "SWITCHES"]

IMPACTORS = ("tube", "sphere")
#: the FE first, then the DEM routes (the calibration's two forms, ch4_hc.FORMS)
ROUTES = ("fe",) + tuple(ch4_hc.FORMS)
#: the reported quantities: (variable, units, long name)
QUANTITIES = (
    ("f1_lp", "N", "peak particle force of tube 1, low-passed"),
    ("fn_lp", "N", "peak particle force of tube N, low-passed"),
    ("ratio_lp", "1", "F_N / F_1, low-passed peaks"),
    ("t_arrival", "s", "arrival time beyond tube N (the impulse through the contact on "
                       "its far side first at arrival_fraction of the impactor's momentum)"),
    ("f1_raw", "N", "peak particle force of tube 1, raw records"),
    ("fn_raw", "N", "peak particle force of tube N, raw records"),
    ("ratio_raw", "1", "F_N / F_1, raw peaks"),
)
#: the FE ingredient switches of :func:`switches`, each against the FE base run (Zhang
#: sec. 4.1.1.1-4.1.1.2: the experiment's 19.10 mm box around 19.05 mm tubes and its
#: 19.50 mm guide; ABAQUS/Explicit's default bulk viscosity b1 = 0.06, b2 = 1.2)
SWITCHES = {
    "small_strain": {"large_deformation": False},
    "guide_19.10mm": {"guide": 0.5 * 19.10e-3},
    "guide_19.50mm": {"guide": 0.5 * 19.50e-3},
    "bulk_viscosity": {"bulk_viscosity": True},
}


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """``set`` names one of ``sets``; each set's ``probe`` lies in its chain and its
    cases' velocities are distinct; the materials exist."""
    sets = cfg.get("sets") or {}
    name = cfg.get("set")
    if name not in sets:
        raise SceneError("set", f"must be one of {sorted(sets)}, got {name!r}")
    for sname, s in sets.items():
        count = integer(s.get("count"), f"sets.{sname}.count")
        probe = integer(s.get("probe"), f"sets.{sname}.probe")
        if not 2 <= probe <= count:
            raise SceneError(f"sets.{sname}.probe", f"must be in [2, count = {count}], got "
                                                    f"{probe}")
        vs = [float(c["velocity"]) for c in s.get("cases", [])]
        if len(set(vs)) != len(vs):
            raise SceneError(f"sets.{sname}.cases", f"velocities must differ, got {vs}")
        n = integer(s.get("chunks", 1), f"sets.{sname}.chunks")
        if not 1 <= n <= max(len(vs), 1):
            raise SceneError(f"sets.{sname}.chunks", f"must be in [1, number of cases = "
                                                     f"{len(vs)}], got {n}")
        sv = s.get("switch_velocities")
        if sv is not None and (not sv or any(float(x) not in vs for x in sv)
                               or len(set(sv)) != len(sv)):
            raise SceneError(f"sets.{sname}.switch_velocities",
                             f"must be distinct velocities of the set's cases {vs}, got {sv}")
        imp = s.get("switch_impactor", "tube")
        if imp not in IMPACTORS:
            raise SceneError(f"sets.{sname}.switch_impactor",
                             f"must be one of {IMPACTORS}, got {imp!r}")
    table = materials or load_materials()
    sc = cfg.get("chain") or {}
    for key, mat in (("chain.material", sc.get("material")),
                     ("chain.sphere.material", (sc.get("sphere") or {}).get("material"))):
        if mat not in table:
            raise SceneError(key, f"unknown material {mat!r}")


def measures(t: np.ndarray, contact_force: np.ndarray, probe: int, fc: float,
             fraction: float, momentum: float) -> dict[str, float]:
    """The reported quantities of one run.

    Parameters
    ----------
    t : ndarray, shape (n_rec,)
        Uniform record times [s].
    contact_force : ndarray, shape (n_rec, N + 1)
        Contact forces [N]: impactor-1, 1-2, ..., N-wall.
    probe : int
        The tube N of the measures (1-based).
    fc : float
        Low-pass cut-off [Hz].
    fraction : float
        Arrival: the impulse through the contact beyond tube N first at this fraction of
        ``momentum``.
    momentum : float
        The impactor's momentum M v [N s].

    Returns
    -------
    dict
        ``{name: value}`` for every name of :data:`QUANTITIES` [N, 1, s]; the arrival
        NaN where the impulse does not reach the fraction within the run.
    """
    pf = sensor_particle_force(contact_force[:, :-1], contact_force[:, 1:])
    lp = lowpass(t, pf, fc)
    j = probe - 1
    f1, fn = float(lp[:, 0].max()), float(lp[:, j].max())
    r1, rn = float(pf[:, 0].max()), float(pf[:, j].max())
    # impulse through contact `probe` (tube N to its right neighbour or the wall),
    # trapezoidal, the crossing interpolated between records
    f = contact_force[:, probe]
    imp = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))])
    target = fraction * momentum
    k = int(np.argmax(imp >= target))
    t_arr = float("nan") if imp[k] < target else float(t[0]) if k == 0 else float(
        np.interp(target, [imp[k - 1], imp[k]], [t[k - 1], t[k]]))
    return {"f1_lp": f1, "fn_lp": fn, "ratio_lp": fn / f1, "t_arrival": t_arr,
            "f1_raw": r1, "fn_raw": rn, "ratio_raw": rn / r1}


def momentum_of(sc: dict, table: dict[str, Material], v: float) -> float:
    """The impactor's momentum M v [N s], M = (M/m) m with m the tube's mass (as
    ``ch4_hc.chain_scene`` sets it)."""
    m = ch4_hc.tube_mass(table[sc["material"]], float(sc["a"]), float(sc["length"]),
                         float(sc["r_over_t"]))
    return float(sc["mass_ratio"]) * m * float(v)


def _chain_block(sc: dict, impactor: str) -> dict:
    """The ch4_hc ``chain`` block of one impactor (ch4_hc.chain_scene reads it)."""
    imp = {"shape": "tube"} if impactor == "tube" else {
        "shape": "sphere", "material": sc["sphere"]["material"],
        "diameter": float(sc["sphere"]["diameter"]), "hertz": sc["sphere"]["hertz"],
        "ring": True}
    return {"material": sc["material"], "a": float(sc["a"]), "length": float(sc["length"]),
            "record_interval": float(sc["record_interval"]), "impactor": imp}


def fe_run(sc: dict, table: dict[str, Material], count: int, v: float, n_through: int,
           duration: float, impactor: str, mesh: dict | None = None,
           switch: dict | None = None, dt_factor: float = 1.0):
    """One FE run of the scene (:func:`granular.fe_dynamics.ch4.hc_chain`).

    Parameters
    ----------
    sc : dict
        The ``chain`` block (config/fe_dynamics.yaml).
    table : dict
        Material table.
    count : int
        Tubes.
    v : float
        Impact velocity [m/s].
    n_through : int
        Elements through the tube wall.
    duration : float
        Simulated time [s].
    impactor : {"tube", "sphere"}
    mesh : dict, optional
        ``{h_contact, grading}`` in place of the block's (the mesh benchmark).
    switch : dict, optional
        ``hc_chain`` ingredient switches (:data:`SWITCHES`): ``large_deformation``,
        ``guide`` [m], ``bulk_viscosity``.
    dt_factor : float
        The step as a fraction of the stable one, <= 1 (the step benchmark).

    Returns
    -------
    granular.fe_dynamics.ch4.HCRun
    """
    mat = table[sc["material"]]
    R = 0.5 * float(sc["a"])
    striker = None
    if impactor == "sphere":
        # the impactor's mass is the DEM chain's: M/m times the tube's
        s = sc["sphere"]
        striker = sphere_striker(table[s["material"]], float(s["diameter"]), mat, R,
                                 momentum_of(sc, table, v) / v, v, s["hertz"])
        # the load's patch: the Hertz contact radius of the impact (1.2 mm at 10 m/s,
        # 0.19 mm at 0.1 m/s), but at least one contact segment of the mesh
        if striker.patch < float(s["patch_min"]):
            striker = replace(striker, patch=float(s["patch_min"]))
    msh = mesh or sc["mesh"]
    return hc_chain(n=count, velocity=v, r_over_t=float(sc["r_over_t"]),
                    mass_ratio=float(sc["mass_ratio"]), material=mat, a=float(sc["a"]),
                    length=float(sc["length"]), duration=duration,
                    h_contact=float(msh["h_contact"]), grading=float(msh["grading"]),
                    n_through=int(n_through), lowpass=float(sc["lowpass"]),
                    record_interval=float(sc["record_interval"]), striker=striker,
                    dt_factor=dt_factor, **(switch or {}))


#: the FE run's numbers kept per run: (units, long name)
FE_VARS = {
    "dt": ("s", "FE time step (stable step x safety)"),
    "steps": ("1", "FE steps"),
    "elements": ("1", "FE elements (six-node triangles) of the chain"),
    "energy_error": ("1", "FE energy balance error max |E(t) - E(0)| / E(0)"),
    "transit_time_min": ("s", "smallest element's dilatational transit time"),
    "stability_safety": ("1", "FE step over the element-frequency stable bound"),
    "patch": ("m", "half-width of the sphere striker's loaded patch"),
    "ns_per_element_step": ("ns", "FE wall time per element and step"),
}


def _route_run(route: str, sc: dict, cal: xr.Dataset, block: dict,
               table: dict[str, Material], count: int, v: float, n_through: int,
               duration: float, impactor: str, key: dict, dem_results: list, hashes: list
               ) -> tuple[np.ndarray, np.ndarray, float, dict | None]:
    """One run of a route on the scene of the ``chain`` block ``sc`` (its R/t): the FE
    (:func:`fe_run`) or a point-mass route (``ch4_hc.chain_scene`` on the calibration
    ``cal`` with the ch4_hc block ``block``). Appends the DEM run to ``dem_results`` and
    the run's hash (the FE's from its info and ``key``) to ``hashes``.

    Returns
    -------
    (ndarray, ndarray, float, dict or None)
        Record times [s], shape (R,); contact forces [N], shape (R, count + 1); the
        run's CPU time [s]; the FE's numbers of :data:`FE_VARS` (None for the DEM).
    """
    t0 = time.process_time()
    if route == "fe":
        res = fe_run(sc, table, count, v, n_through, duration, impactor)
        info = res.info
        fe = {k: float(info[k]) for k in ("dt", "steps", "elements", "energy_error",
                                          "ns_per_element_step", "transit_time_min")}
        fe["stability_safety"] = float(info["safety"])
        fe["patch"] = float(info["striker_patch"]) if impactor == "sphere" else np.nan
        hashes.append(fe_hash(info, **key))
        return res.t, res.contact_force, time.process_time() - t0, fe
    raw, _m = ch4_hc.chain_scene(cal, block, table[sc["material"]], float(sc["r_over_t"]),
                                 count, v, float(sc["mass_ratio"]), route, duration,
                                 materials=table)
    s = build_scene(raw, table)
    r = run(s.system, s.duration, s.record, s.numerics)
    dem_results.append(r)
    hashes.append(s.hash)
    return r.time, r.contact_force[:, :count + 1], time.process_time() - t0, None


def _quantity_vars(dims: tuple[str, ...], q: dict, cpu: np.ndarray, fe_vars: dict,
                   fc: float) -> dict:
    """The data variables both studies write: each quantity of :data:`QUANTITIES` over
    ``dims + ("route",)``, its DEM routes' model error over ``dims + ("dem_route",)``,
    the CPU time, and the FE's numbers of :data:`FE_VARS` over ``dims``."""
    data = {}
    for name, units, long_name in QUANTITIES:
        lname = long_name.replace("low-passed", f"low-passed at {fc:g} Hz")
        data[name] = ((*dims, "route"), q[name], {"units": units, "long_name": lname})
        fe = q[name][..., :1]
        data[f"err_{name}"] = ((*dims, "dem_route"), (q[name][..., 1:] - fe) / fe,
                               {"units": "1", "long_name": f"model error (DEM - FE) / FE of: "
                                                          f"{lname}"})
    data["cpu_time"] = ((*dims, "route"), cpu,
                        {"units": "s", "long_name": "CPU time of the run (process time; FE: "
                                                    "mesh, assembly and run)", **TIMING})
    for k, (units, long_name) in FE_VARS.items():
        extra = TIMING if k == "ns_per_element_step" else {}
        data[f"fe_{k}"] = (dims, fe_vars[k], {"units": units, "long_name": long_name,
                                              **extra})
    return data


def _route_coords() -> dict:
    """The ``route`` and ``dem_route`` coordinates of both studies."""
    return {
        "route": ("route", list(ROUTES), {"units": "1", "long_name": "model: fe (plane-strain "
                  "FE of every body) or a point-mass route on the static calibration "
                  "(tabulated curve, fitted power law)"}),
        "dem_route": ("dem_route", list(ROUTES[1:]), {"units": "1", "long_name":
                      "point-mass route on the static calibration"}),
    }


def _keep_record(series: np.ndarray | None, t_series: np.ndarray | None,
                 lead: tuple[int, ...], index: tuple[int, ...], tt: np.ndarray,
                 F: np.ndarray, fc: float) -> tuple[np.ndarray, np.ndarray]:
    """Store one run's particle forces low-passed at ``fc`` [Hz] in ``series`` (shape
    ``lead + (R, N)``, made by the first run, whose record times ``t_series`` [s] all
    runs share: the routes' records share the interval, the first one's length is kept
    and a shorter record's tail stays NaN) at ``index``; returns ``(series, t_series)``.
    ``tt``, ``F``: the run's record times and contact forces, shapes (R,), (R, N + 1)."""
    lp = lowpass(tt, sensor_particle_force(F[:, :-1], F[:, 1:]), fc)
    if series is None:
        series, t_series = np.full((*lead, tt.size, lp.shape[1]), np.nan), tt
    n = min(tt.size, series.shape[-2])
    series[(*index, slice(0, n))] = lp[:n]
    return series, t_series


def _scene_attrs(cfg: dict, sc: dict, inputs, dem_energy_error: float,
                 fe_energy_error: np.ndarray) -> dict:
    """The global attributes both studies write of their scene and checks: the set, the
    chain, the measures' settings, the mesh, the calibration, the sphere, the DEM's and
    the FE's worst energy errors and the FE's refusal bound."""
    return {
        "set": str(cfg.get("set", "")), "count": int(cfg["count"]),
        "probe": int(cfg["probe"]), "duration": float(cfg["duration"]),
        "mass_ratio": float(sc["mass_ratio"]), "lowpass": float(sc["lowpass"]),
        "arrival_fraction": float(sc["arrival_fraction"]),
        "h_contact": float(sc["mesh"]["h_contact"]), "grading": float(sc["mesh"]["grading"]),
        "calibration": str(inputs[0]),
        "sphere": ch4_hc.impactor_label(_chain_block(sc, "sphere")["impactor"]),
        "dem_energy_error": float(dem_energy_error),
        "fe_energy_error_max": float(np.nanmax(fe_energy_error)),
        # the FE runs are refused above Options.energy_tolerance (hc_chain's default);
        # energy_error stays the DEM runs' (the report's numerics page bounds it by the
        # kernel's 1e-6)
        "fe_energy_tolerance": 1e-4,
    }


#: what both studies need first (their input)
_CALIBRATION = "the tube calibration dataset (results/contact_laws/tubes_al6061.nc)"


def _warm_up(sc: dict, mat: Material, cal: xr.Dataset, table: dict[str, Material]) -> None:
    """One tiny run of each solver, untimed, so that no route's CPU time holds numba's
    compilation or loading of its cache."""
    hc_chain(n=1, velocity=1.0, r_over_t=float(sc["r_over_t"]), material=mat,
             a=float(sc["a"]), length=float(sc["length"]), duration=4e-6, h_contact=1e-3,
             grading=0.6, n_through=1, lowpass=2e5, record_interval=2e-7)
    raw, _ = ch4_hc.chain_scene(cal, _chain_block(sc, "tube"), mat, float(sc["r_over_t"]),
                                2, 1.0, 1.0, ch4_hc.FORMS[0], 2e-5, materials=table)
    s = build_scene(raw, table)
    run(s.system, s.duration, s.record, s.numerics)


def _setup(cfg: dict, materials: dict[str, Material] | None, inputs, what: str):
    """What both studies read first: their input dataset (loaded), the material table,
    the ``chain`` block and its run numbers ``count, probe, duration [s], lowpass [Hz],
    arrival fraction``."""
    if not inputs:
        raise SceneError("fe_dynamics", f"needs {what}")
    with xr.open_dataset(inputs[0]) as f:
        data = f.load()
    sc = cfg["chain"]
    return (data, materials or load_materials(), sc, int(cfg["count"]), int(cfg["probe"]),
            float(cfg["duration"]), float(sc["lowpass"]), float(sc["arrival_fraction"]))


def chain(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
          ) -> xr.Dataset:
    """FE against the DEM routes on the reduced (or the full) Chapter 4.1 scene.

    Parameters
    ----------
    cfg : dict
        ``{chain, count, probe, duration, cases: [{velocity, n_through}], set}``
        (config/fe_dynamics.yaml: the chain block with the chosen set merged in).
    materials : dict, optional
        Material table.
    inputs : sequence of str
        The tube calibration dataset (results/contact_laws/tubes_al6061.nc).

    Returns
    -------
    xarray.Dataset
        Dimensions ``velocity`` (the cases), ``impactor`` (:data:`IMPACTORS`),
        ``route`` (:data:`ROUTES`), ``dem_route`` (the DEM routes).
    """
    cal, table, sc, count, probe, duration, fc, frac = _setup(cfg, materials, inputs,
                                                              _CALIBRATION)
    mat = table[sc["material"]]
    cases = _share(cfg)
    nv, ni, nr = len(cases), len(IMPACTORS), len(ROUTES)
    q = {name: np.full((nv, ni, nr), np.nan) for name, _, _ in QUANTITIES}
    cpu = np.full((nv, ni, nr), np.nan)
    fe_vars = {k: np.full((nv, ni), np.nan) for k in FE_VARS}
    series, t_series = None, None
    dem_results, hashes = [], []
    _warm_up(sc, mat, cal, table)
    for iv, case in enumerate(cases):
        v = float(case["velocity"])
        for ii, imp in enumerate(IMPACTORS):
            block = _chain_block(sc, imp)
            for ir, route in enumerate(ROUTES):
                tt, F, cpu[iv, ii, ir], info = _route_run(
                    route, sc, cal, block, table, count, v, int(case["n_through"]),
                    duration, imp, {"case": case}, dem_results, hashes)
                if info is not None:
                    for k in FE_VARS:
                        fe_vars[k][iv, ii] = info[k]
                for name, val in measures(tt, F, probe, fc, frac,
                                          momentum_of(sc, table, v)).items():
                    q[name][iv, ii, ir] = val
                series, t_series = _keep_record(series, t_series, (nv, ni, nr),
                                                (iv, ii, ir), tt, F, fc)
    return _dataset(cfg, cases, q, cpu, fe_vars, series, t_series, dem_results, hashes,
                    inputs)


def _chunk_of(items: list, cfg: dict, key: str, what: str) -> list:
    """The share of ``items`` a job runs: all of them, or with ``chunks`` n the
    ``chunk``-th k of n jobs the items k, k + n, k + 2n, ... (each item is its own runs,
    so a split study merged by :func:`merge_chain` or :func:`merge_switches` holds the
    one job's numbers)."""
    if "chunks" not in cfg:
        return items
    k, n = int(cfg.get("chunk", 0)), int(cfg["chunks"])
    if not 0 <= k < n <= len(items):
        raise SceneError(key, f"chunk {k} of {n} must be in [0, {n}) with {n} <= "
                              f"{len(items)} {what}")
    return items[k::n]


def _share(cfg: dict) -> list[dict]:
    """The cases a chain job runs (:func:`_chunk_of`)."""
    return _chunk_of(list(cfg["cases"]), cfg, "fe_dynamics.chunks", "cases")


#: attributes of a chunk that its merge combines (the rest are the chunks' common ones)
_MERGED_ATTRS = {"dt_min": min, "stability_margin": min, "dt_max": max,
                 "energy_error": max, "dem_energy_error": max, "fe_energy_error_max": max,
                 "validity_ratio_max": max, "energy_tolerance": max, "n_runs": sum,
                 "links_beyond_calibrated_range": sum, "links_beyond_validity": sum,
                 "links_closed": sum}


def merge_chain(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
                ) -> xr.Dataset:
    """Join the chunk datasets of a split ``chain`` study (``inputs``, each a share of
    the cases, :func:`_share`) in the config's order of the cases.

    The numbers are each case's own runs, so every data variable is the one job's; the
    global attributes are combined over the chunks (the worst energy error and
    stability margin, the sums of runs and links), and the scene hash is the hash of
    the chunks' hashes.
    """
    ds, parts = join_chunks(inputs, "velocity", "velocity", "cases_velocity",
                            "fe_dynamics.chunks", "velocities", compat="equals", join="exact")
    ds.attrs = _merged_attrs(parts)
    return ds


def _merged_attrs(parts: list[xr.Dataset]) -> dict:
    """The global attributes of a merged split study: the first chunk's, with those of
    :data:`_MERGED_ATTRS` combined over the chunks, the checks' notes joined, and the
    scene hash the hash of the chunks' hashes."""
    attrs = {k: v for k, v in parts[0].attrs.items() if k not in ("chunk", "chunks")}
    for k, how in _MERGED_ATTRS.items():
        if k in attrs:
            attrs[k] = type(attrs[k])(how(p.attrs[k] for p in parts))
    if "checks_note" in attrs:
        notes = sorted({p.attrs.get("checks_note", "") for p in parts} - {""})
        attrs["checks_note"] = "; ".join(notes)
    attrs["scene_hash"] = hashlib.sha256(
        "".join(str(p.attrs["scene_hash"]) for p in parts).encode()).hexdigest()
    attrs["chunks_merged"] = len(parts)
    return attrs


def _dataset(cfg, cases, q, cpu, fe_vars, series, t_series, dem_results, hashes, inputs
             ) -> xr.Dataset:
    sc = cfg["chain"]
    fc = float(sc["lowpass"])
    vel = [float(c["velocity"]) for c in cases]
    coords = {
        "velocity": ("velocity", vel, {"units": "m s-1", "long_name": "impact velocity"}),
        "impactor": ("impactor", list(IMPACTORS), {"units": "1", "long_name": "impactor: a "
                     "tube of the chain's section, or the PTFE sphere"}),
        **_route_coords(),
        "n_through": ("velocity", [int(c["n_through"]) for c in cases],
                      {"units": "1", "long_name": "FE elements through the tube wall"}),
        "time": ("time", t_series, {"units": "s", "long_name": "time since impact"}),
        "particle": ("particle", np.arange(1, int(cfg["count"]) + 1),
                     {"units": "1", "long_name": "tube number from the impactor"}),
    }
    data = _quantity_vars(("velocity", "impactor"), q, cpu, fe_vars, fc)
    data["force_lp"] = (("velocity", "impactor", "route", "time", "particle"), series,
                        {"units": "N", "long_name": f"particle force low-passed at {fc:g} Hz"})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(dem_results, hashes, "fe_dynamics chain"))
    ds.attrs.update({
        **_scene_attrs(cfg, sc, inputs, ds.attrs["energy_error"], fe_vars["energy_error"]),
        # every case of the set, in order, whichever share of them this job ran
        "cases_velocity": [float(c["velocity"]) for c in cfg["cases"]],
        "r_over_t": float(sc["r_over_t"]),
        "model": "FE: plane-strain six-node triangles, total Lagrangian, explicit central "
                 "differences, smoothed-penalty contact (granular.fe_dynamics); DEM: point "
                 "masses on the static plane-strain calibration (ch4_hc)",
    })
    return ds


def _switch_cases(cfg: dict) -> list[dict]:
    """The cases the switch study runs: those at ``switch_velocities`` (default: every
    case), or with ``chunks`` n the ``chunk``-th k of n jobs the k-th, (k + n)-th, ... of
    them (each velocity is its own runs, so :func:`merge_switches` joins the one job's
    numbers)."""
    wanted = cfg.get("switch_velocities")
    keep = None if wanted is None else {float(x) for x in wanted}
    cases = [c for c in cfg["cases"] if keep is None or float(c["velocity"]) in keep]
    return _chunk_of(cases, cfg, "fe_dynamics.switch_velocities", "velocities")


def _velocity_change(ds: xr.Dataset) -> xr.Dataset:
    """``ratio_velocity_change``: each variant's F_N / F_1 (low-passed) at the highest
    velocity of the dataset over the lowest."""
    r = ds.ratio_lp
    hi, lo = r.sel(velocity=float(ds.velocity.max())), r.sel(velocity=float(ds.velocity.min()))
    return ds.assign(ratio_velocity_change=(
        ("variant",), (hi / lo).values,
        {"units": "1", "long_name": "F_N / F_1 (low-passed) at the highest velocity over "
                                   "the lowest"}))


def switches(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
             ) -> xr.Dataset:
    """The FE's ingredients one at a time on the same scene (issue 22): each switch of
    :data:`SWITCHES` named in ``cfg["switches"]`` against the FE base run, beside the
    other two ingredients the ``chain`` study (``inputs[0]``) already holds: ring
    dynamics off (the point masses on the tabulated calibration, the same impactor) and
    the other impactor.

    Parameters
    ----------
    cfg : dict
        The chain study's, with ``switches`` (names of :data:`SWITCHES`),
        ``switch_impactor`` (one of :data:`IMPACTORS`: the base run's; default tube) and
        ``switch_velocities`` (a subset of the cases' velocities; default all), and
        optionally ``chunk``, ``chunks`` (:func:`_switch_cases`).

    Returns
    -------
    xarray.Dataset
        Dimensions ``velocity`` and ``variant`` (base, the switches, point_masses, the
        other impactor's ``<impactor>_impactor``): the quantities of :data:`QUANTITIES`,
        the FE's energy error and step, ``ratio_velocity_change`` (ratio at the highest
        over the lowest velocity) and the CPU time.
    """
    base, table, sc, count, probe, duration, fc, frac = _setup(
        cfg, materials, inputs, "the chain study's dataset (results/fe_dynamics/chain.nc)")
    imp = str(cfg.get("switch_impactor", "tube"))
    other = next(i for i in IMPACTORS if i != imp)
    names = list(cfg["switches"])
    variants = ["base", *names, "point_masses", f"{other}_impactor"]
    cases = _switch_cases(cfg)
    nv, nw = len(cases), len(variants)
    q = {name: np.full((nv, nw), np.nan) for name, _, _ in QUANTITIES}
    cpu, eerr, dt = (np.full((nv, nw), np.nan) for _ in range(3))
    hashes = []
    for iv, case in enumerate(cases):
        v = float(case["velocity"])
        b = base.sel(velocity=v)
        # the ingredients the chain study ran already
        for var, route, im in (("base", "fe", imp), ("point_masses", "tabulated", imp),
                               (f"{other}_impactor", "fe", other)):
            iw = variants.index(var)
            for name, _, _ in QUANTITIES:
                q[name][iv, iw] = float(b[name].sel(impactor=im, route=route))
            cpu[iv, iw] = float(b.cpu_time.sel(impactor=im, route=route))
            if route == "fe":
                eerr[iv, iw] = float(b.fe_energy_error.sel(impactor=im))
                dt[iv, iw] = float(b.fe_dt.sel(impactor=im))
        for name in names:
            iw = variants.index(name)
            t0 = time.process_time()
            res = fe_run(sc, table, count, v, int(case["n_through"]), duration, imp,
                         switch=SWITCHES[name])
            cpu[iv, iw] = time.process_time() - t0
            for k, val in measures(res.t, res.contact_force, probe, fc, frac,
                                   momentum_of(sc, table, v)).items():
                q[k][iv, iw] = val
            eerr[iv, iw] = float(res.info["energy_error"])
            dt[iv, iw] = float(res.info["dt"])
            hashes.append(fe_hash(res.info, case=case, switch=name, impactor=imp))
    vel = [float(c["velocity"]) for c in cases]
    coords = {
        "velocity": ("velocity", vel, {"units": "m s-1", "long_name": "impact velocity"}),
        "variant": ("variant", variants, {"units": "1", "long_name": f"the FE base run "
                    f"({imp} impactor), one ingredient switched, ring dynamics off (point "
                    f"masses on the tabulated calibration) or the {other} impactor"}),
    }
    data = {}
    for name, units, long_name in QUANTITIES:
        data[name] = (("velocity", "variant"), q[name],
                      {"units": units,
                       "long_name": long_name.replace("low-passed", f"low-passed at {fc:g} Hz")})
        data[f"change_{name}"] = (("velocity", "variant"), q[name] / q[name][:, :1] - 1.0,
                                  {"units": "1", "long_name": f"relative change against the "
                                                             f"FE base run of: {long_name}"})
    data["fe_energy_error"] = (("velocity", "variant"), eerr,
                               {"units": "1", "long_name": "FE energy balance error (NaN: "
                                                          "point masses)"})
    data["fe_dt"] = (("velocity", "variant"), dt, {"units": "s", "long_name": "FE time step"})
    data["cpu_time"] = (("velocity", "variant"), cpu,
                        {"units": "s", "long_name": "CPU time of the run", **TIMING})
    ds = _velocity_change(xr.Dataset(data, coords=coords))
    h = hashlib.sha256(("".join(hashes) + str(base.attrs.get("scene_hash"))).encode())
    ds.attrs.update({
        "title": "granular study: fe_dynamics switches", "scene_name": "fe_dynamics switches",
        "scene_hash": h.hexdigest(), "n_runs": len(hashes),
        # FE runs only (their bound is 1e-4, not the kernel's 1e-6)
        "fe_energy_error_max": float(np.nanmax(eerr)), "fe_energy_tolerance": 1e-4,
        "count": count, "probe": probe, "set": str(cfg.get("set", "")),
        "switch_impactor": imp,
        # every velocity of the study, in order, whichever share of them this job ran
        "switch_velocities": [float(c["velocity"]) for c in _switch_cases(
            {k: v for k, v in cfg.items() if k not in ("chunk", "chunks")})],
        "chain_dataset": str(inputs[0]), "Conventions": base.attrs.get("Conventions", ""),
        "references": base.attrs.get("references", ""),
    })
    return ds


def merge_switches(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
                   ) -> xr.Dataset:
    """Join the chunk datasets of a split ``switches`` study (``inputs``, one velocity
    each, :func:`_switch_cases`) in the config's order and take the ratio's velocity
    dependence over all of them; the FE energy error is the worst chunk's, the runs
    their sum, the scene hash the hash of the chunks' hashes."""
    ds, parts = join_chunks(inputs, "velocity", "velocity", "switch_velocities",
                            "fe_dynamics.switch_velocities", "velocities", compat="equals",
                            join="exact")
    ds = _velocity_change(ds.drop_vars("ratio_velocity_change"))
    ds.attrs = _merged_attrs(parts)
    return ds


def thickness(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
              ) -> xr.Dataset:
    """Table 7 (Zhang sec. 4.1.3.2) in FE: the chain at each wall thickness of
    ``cfg["thickness"]["r_over_t"]`` at one velocity, struck by the PTFE sphere (the
    text's FE impactor), the FE beside the point-mass routes on the same calibration;
    the same runs and measures as :func:`chain`'s sphere runs at those R/t.

    The set's chain study covers the chain's own R/t (20), and the table of
    :func:`granular.figures.fe_dynamics.thickness_table` takes that row from it, so the
    full set lists the others only; an R/t listed here is run whatever it is.

    Parameters
    ----------
    cfg : dict
        The set's ``count``, ``probe``, ``duration`` and ``thickness: {r_over_t: [...],
        velocity [m/s], n_through}`` with the ``chain`` block.
    materials : dict, optional
        Material table.
    inputs : sequence of str
        The tube calibration dataset (results/contact_laws/tubes_al6061.nc), which must
        hold every R/t.

    Returns
    -------
    xarray.Dataset
        Dimensions ``r_over_t``, ``route`` (:data:`ROUTES`), ``dem_route``, ``time`` and
        ``particle``: the quantities of :data:`QUANTITIES`, the DEM routes' model error
        against the FE, the CPU time, the FE's numbers of :data:`FE_VARS` and the
        low-passed particle forces ``force_lp`` [N] (r_over_t, route, time, particle).
    """
    cal, table, sc, count, probe, duration, fc, frac = _setup(cfg, materials, inputs,
                                                              _CALIBRATION)
    th = cfg["thickness"]
    rts = [float(x) for x in th["r_over_t"]]
    v, n_through = float(th["velocity"]), int(th["n_through"])
    for rt in rts:  # before any run: a missing R/t is refused at once
        try:
            geometry_of(cal, rt)
        except KeyError as exc:
            raise SceneError(f"sets.{cfg.get('set', '')}.thickness.r_over_t",
                             f"{exc.args[0]} ({inputs[0]})") from None
    nt, nr = len(rts), len(ROUTES)
    q = {name: np.full((nt, nr), np.nan) for name, _, _ in QUANTITIES}
    cpu = np.full((nt, nr), np.nan)
    fe_vars = {k: np.full(nt, np.nan) for k in FE_VARS}
    dem_results, hashes = [], []
    series, t_series = None, None
    _warm_up(sc, table[sc["material"]], cal, table)
    block = _chain_block(sc, "sphere")
    for it, rt in enumerate(rts):
        sc_t = {**sc, "r_over_t": rt}
        for ir, route in enumerate(ROUTES):
            tt, F, cpu[it, ir], info = _route_run(
                route, sc_t, cal, block, table, count, v, n_through, duration, "sphere",
                {"r_over_t": rt}, dem_results, hashes)
            if info is not None:
                for k in FE_VARS:
                    fe_vars[k][it] = info[k]
            for name, val in measures(tt, F, probe, fc, frac,
                                      momentum_of(sc_t, table, v)).items():
                q[name][it, ir] = val
            # (the renderer reads its other readings of the peaks from the records)
            series, t_series = _keep_record(series, t_series, (nt, nr), (it, ir), tt, F,
                                            fc)
    coords = {
        "r_over_t": ("r_over_t", rts, {"units": "1", "long_name": "tube radius over wall "
                                                                  "thickness"}),
        **_route_coords(),
        "time": ("time", t_series, {"units": "s", "long_name": "time since impact"}),
        "particle": ("particle", np.arange(1, count + 1),
                     {"units": "1", "long_name": "tube number from the impactor"}),
    }
    data = _quantity_vars(("r_over_t",), q, cpu, fe_vars, fc)
    data["force_lp"] = (("r_over_t", "route", "time", "particle"), series,
                        {"units": "N", "long_name": f"particle force low-passed at {fc:g} Hz"})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(dem_results, hashes, "fe_dynamics thickness"))
    ds.attrs.update({
        **_scene_attrs(cfg, sc, inputs, ds.attrs["energy_error"], fe_vars["energy_error"]),
        "velocity": v, "n_through": n_through,
        "model": "FE: plane-strain six-node triangles, total Lagrangian, explicit central "
                 "differences, smoothed-penalty contact (granular.fe_dynamics), struck by "
                 "the PTFE sphere on the 3D sphere-cylinder law spread over the tube's "
                 "length; DEM: point masses on the static plane-strain calibration (ch4_hc)",
    })
    return ds
