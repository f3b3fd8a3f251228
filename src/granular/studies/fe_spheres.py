"""Issue 22: Table 3's "numerical" wave speeds from an axisymmetric FE of every sphere.

Zhang sec. 3.1.3 and Table 3 give, beside the theory and the experiment, the speed of
the solitary wave in an ABAQUS FE model of the sensor chain (steel 555.2 m/s, nylon
311.28 m/s). The pipeline's Chapter 3 (target ``ch3``) reports its Hertz DEM for those
ids. This study runs the text's set-up with every sphere deformable
(:func:`granular.fe_dynamics.spheres.sphere_chain`) and the same DEM beside it:

* the cases: Chapter 3's sensor cases that the text ran in FE (config/ch3.yaml
  ``sensor.cases`` whose ``paper`` names ``V_fe``), each a chain of identical spheres on
  a rigid wall struck by an identical sphere;
* the chain is shortened to ``count`` spheres (the wall's reflection reaches sphere 10
  after the incident pulse has passed it) and run for ``transits`` times 2R / V_theory;
* the measure is Chapter 3's: ``V = (j - i) 2R / (t_j - t_i)`` from the first-hump
  maxima of the sensor-particle forces ``(F_left + F_right) / 2`` of spheres i and j
  (``sensor.sensors``, threshold ``sensor.hump_fraction``; :mod:`granular.studies.ch3`),
  on the raw records and, as a check that the FE's contact ripple does not move them, on
  the records low-passed at ``lowpass`` Hz;
* the FE runs at every mesh of ``meshes``: contact segments of ``a / per_radius``, with
  ``a`` the Hertz contact radius of the striker's impact
  (:func:`granular.fe_dynamics.spheres.contact_radius`; 0.20 mm for steel at 0.3 m/s,
  0.49 mm for nylon at 1.654 m/s), so that the speed's mesh convergence is part of the
  result; the DEM (Chapter 3's scene on the same shortened chain) once.

Left out by both routes: friction, gravity, the guide and the material's damping; the
DEM also leaves out the spheres' own waves and the contact's departure from Hertz.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from granular.base.checks import positive
from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.fe_dynamics.ch4 import lowpass
from granular.fe_dynamics.model import Options
from granular.fe_dynamics.provenance import fe_hash
from granular.fe_dynamics.spheres import contact_forces, contact_radius, sphere_chain
from granular.io.dataset import study_attrs
from granular.measures import waves
from granular.measures.instrument import sensor_particle_force
from granular.measures.reflection import closed_first_hump
from granular.numerics.integrate import run
from granular.physics import equivalence as eq
from granular.scene import build_scene
from granular.studies.ch3 import chain_scene
from granular.studies.common import TIMING, integer

__all__ = ["check_config", "speeds", "spheres"]

#: the FE run's numbers kept per case and mesh: (units, long name)
FE_VARS = {
    "h_contact": ("m", "FE contact-surface element size"),
    "elements": ("1", "FE elements (six-node triangles) of the chain"),
    "dt": ("s", "FE time step (stable step x safety)"),
    "steps": ("1", "FE steps"),
    "energy_error": ("1", "FE energy balance error max |E(t) - E(0)| / E(0)"),
}


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """The ``spheres`` block of every set that has one: ``count`` holds the sensors,
    ``transits`` and ``per_radius`` are positive, the meshes refine in order."""
    ch3 = ((config or {}).get("ch3") or {}).get("sensor") or {}
    sensors = ch3.get("sensors", [5, 10])
    for sname, s in (cfg.get("sets") or {}).items():
        block = s.get("spheres")
        if not block:
            continue
        key = f"sets.{sname}.spheres"
        count = integer(block.get("count"), f"{key}.count")
        if not max(sensors) + 1 <= count <= 60:
            raise SceneError(f"{key}.count", f"must be in [{max(sensors) + 1}, 60] (the "
                                             f"sensors {sensors} inside the chain), got "
                                             f"{count}")
        for name, unit in (("transits", "2R / V_theory"), ("lowpass", "Hz"),
                           ("record_interval", "s")):
            positive(block.get(name), f"{key}.{name}", unit)
        per = [m.get("per_radius") for m in block.get("meshes") or []]
        if not per or any(not isinstance(p, (int, float)) or not p >= 1 for p in per) \
                or any(b <= a for a, b in zip(per, per[1:], strict=False)):
            raise SceneError(f"{key}.meshes", f"per_radius must be numbers >= 1 that "
                                              f"increase (coarse to fine), got {per}")


def speeds(t: np.ndarray, F: np.ndarray, sensors: tuple[int, int], diameter: float,
           fraction: float, fc: float) -> tuple[float, float, np.ndarray]:
    """Chapter 3's speed from one run's contact forces.

    Parameters
    ----------
    t : ndarray, shape (R,)
        Uniform record times [s].
    F : ndarray, shape (R, N + 1)
        Contact forces [N]: striker-1, 1-2, ..., N-wall.
    sensors : (int, int)
        Sensor spheres i < j (1-based).
    diameter : float
        2R [m].
    fraction : float
        First-hump threshold (fraction of the record's maximum).
    fc : float
        Low-pass cut-off [Hz] of the second reading.

    Returns
    -------
    (float, float, ndarray)
        Speed [m/s] from the raw records and from the low-passed ones, and the raw
        sensor-particle forces [N], shape (R, 2).

    Raises
    ------
    SceneError
        Where a sensor's first hump has not ended within the record (the run is too
        short for the reading: its maximum could lie beyond it).
    """
    pf = np.column_stack([sensor_particle_force(F[:, s - 1], F[:, s]) for s in sensors])
    out = []
    for rec in (pf, lowpass(t, pf, fc)):
        times = []
        for k, s in enumerate(sensors):
            h = closed_first_hump(t, rec[:, k], fraction)
            if h is None:
                raise SceneError("spheres.transits", f"sphere {s}'s first hump has not "
                                                     f"ended by the record's end "
                                                     f"({t[-1]:.4g} s): run longer")
            times.append(h.t_peak)
        out.append(waves.speed_from_peaks(times[0], times[1],
                                          (sensors[1] - sensors[0]) * diameter))
    return out[0], out[1], pf


def _warm_up(base: dict, case: dict, table: dict[str, Material]) -> None:
    """One tiny run of each solver, untimed, so that no CPU time holds numba's
    compilation or the loading of its cache."""
    D = float(case["diameter"])
    sphere_chain(2, table[case["material"]], D, float(case["velocity"]), 1e-6, D / 8, 0.6,
                 1e-7)
    sc = build_scene(chain_scene(base, case["material"], D, float(case["velocity"]), 1e-6,
                                 count=2), table)
    run(sc.system, sc.duration, sc.record, sc.numerics)


def spheres(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
            ) -> xr.Dataset:
    """FE (every mesh) and DEM speeds of Table 3's FE cases.

    Parameters
    ----------
    cfg : dict
        ``{spheres: {count, transits, record_interval, lowpass, meshes: [{per_radius,
        grading}]}, sensor: {sensors, hump_fraction, base}, cases: [{id, material,
        diameter, velocity}], set}`` (config/fe_dynamics.yaml's set and the ch3 sensor
        block with its cases that name ``V_fe``).
    materials : dict, optional
        Material table.
    inputs : sequence
        None.

    Returns
    -------
    xarray.Dataset
        Dimensions ``case``, ``mesh`` (coarse to fine), ``route`` (``fe``: the finest
        mesh, ``dem``) of the records, ``time`` and ``sensor``.
    """
    table = materials or load_materials()
    blk, sen = cfg["spheres"], cfg["sensor"]
    sensors = tuple(int(s) for s in sen["sensors"])
    frac, fc = float(sen["hump_fraction"]), float(blk["lowpass"])
    count, rec_dt = int(blk["count"]), float(blk["record_interval"])
    meshes = list(blk["meshes"])
    cases = list(cfg["cases"])
    if not cases:
        raise SceneError("ch3.sensor.cases", "no case names V_fe (Table 3's FE speed)")
    nc, nm = len(cases), len(meshes)
    v_fe, v_fe_lp = np.full((nc, nm), np.nan), np.full((nc, nm), np.nan)
    cpu_fe = np.full((nc, nm), np.nan)
    fe_vars = {k: np.full((nc, nm), np.nan) for k in FE_VARS}
    v_dem, v_dem_lp, cpu_dem, v_th, radius = (np.full(nc, np.nan) for _ in range(5))
    records: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    dem_results, hashes = [], []
    _warm_up(sen["base"], cases[0], table)
    for ic, case in enumerate(cases):
        mat = table[case["material"]]
        D, v = float(case["diameter"]), float(case["velocity"])
        v_th[ic] = float(eq.speed_from_impact(mat, v))
        duration = float(blk["transits"]) * D / v_th[ic]
        radius[ic] = contact_radius(mat, D, v)
        t0 = time.process_time()
        sc = build_scene(chain_scene(sen["base"], case["material"], D, v, duration,
                                     count=count, record={"contacts": "all",
                                                          "series": ["contact_force"],
                                                          "interval": rec_dt}), table)
        r = run(sc.system, sc.duration, sc.record, sc.numerics)
        v_dem[ic], v_dem_lp[ic], pf_dem = speeds(r.time, r.contact_force[:, :count + 1],
                                                 sensors, D, frac, fc)
        cpu_dem[ic] = time.process_time() - t0
        dem_results.append(r)
        hashes.append(sc.hash)
        for im, m in enumerate(meshes):
            h = radius[ic] / float(m["per_radius"])
            t0 = time.process_time()
            res, ch = sphere_chain(count, mat, D, v, duration, h, float(m["grading"]),
                                   rec_dt)
            F = contact_forces(res)
            v_fe[ic, im], v_fe_lp[ic, im], pf_fe = speeds(res.t, F, sensors, D, frac, fc)
            cpu_fe[ic, im] = time.process_time() - t0
            for k, x in (("h_contact", h), ("elements", ch.conn.shape[0]), ("dt", res.dt),
                         ("steps", res.steps), ("energy_error", res.energy_error)):
                fe_vars[k][ic, im] = x
            hashes.append(fe_hash(
                {"dt": res.dt, "elements": int(ch.conn.shape[0]), **ch.info},
                scene="axisymmetric sphere chain", case=case, count=count,
                duration=duration, h_contact=h, grading=float(m["grading"]),
                material=(mat.E, mat.rho, mat.nu)))
        records.append((res.t, pf_fe, np.interp(res.t, r.time, pf_dem[:, 0]),
                        np.interp(res.t, r.time, pf_dem[:, 1])))
    return _dataset(cfg, cases, sensors, v_th, radius, v_fe, v_fe_lp, cpu_fe, fe_vars,
                    v_dem, v_dem_lp, cpu_dem, records, dem_results, hashes)


def _dataset(cfg, cases, sensors, v_th, radius, v_fe, v_fe_lp, cpu_fe, fe_vars, v_dem,
             v_dem_lp, cpu_dem, records, dem_results, hashes) -> xr.Dataset:
    blk = cfg["spheres"]
    fc = float(blk["lowpass"])
    n_t = max(rec[0].size for rec in records)
    t_all = np.full((len(cases), n_t), np.nan)
    force = np.full((len(cases), 2, n_t, 2), np.nan)
    for ic, (tt, pf_fe, d0, d1) in enumerate(records):
        t_all[ic, :tt.size] = tt
        force[ic, 0, :tt.size] = pf_fe
        force[ic, 1, :tt.size, 0], force[ic, 1, :tt.size, 1] = d0, d1
    per = [float(m["per_radius"]) for m in blk["meshes"]]
    finest = v_fe[:, -1]
    cs = {"units": "m s-1"}
    data = {
        "V_theory": ("case", v_th, {**cs, "long_name": "theory speed (Table 3's route: "
                                                        "Eq. 42 then Eq. 37)"}),
        "V_fe": (("case", "mesh"), v_fe, {**cs, "long_name": "FE speed from the first-hump "
                                                             "maxima of the raw sensor forces"}),
        "V_fe_lp": (("case", "mesh"), v_fe_lp,
                    {**cs, "long_name": f"FE speed, sensor forces low-passed at {fc:g} Hz"}),
        "V_dem": ("case", v_dem, {**cs, "long_name": "Hertz DEM speed on the same chain, the "
                                                      "same reading"}),
        "V_dem_lp": ("case", v_dem_lp, {**cs, "long_name": f"Hertz DEM speed, low-passed at "
                                                            f"{fc:g} Hz"}),
        "mesh_change": ("case", (v_fe[:, -1] - v_fe[:, -2]) / v_fe[:, -1] if v_fe.shape[1] > 1
                        else np.full(len(cases), np.nan),
                        {"units": "1", "long_name": "FE speed's change between the two "
                                                    "finest meshes, relative to the finest"}),
        "err_dem": ("case", (v_dem - finest) / finest,
                    {"units": "1", "long_name": "model error (DEM - FE) / FE of the speed, "
                                                "the finest mesh"}),
        "contact_radius": ("case", radius, {"units": "m", "long_name": "Hertz contact radius "
                                                                        "of the striker's impact"}),
        "cpu_time_fe": (("case", "mesh"), cpu_fe,
                        {"units": "s", "long_name": "FE CPU time (mesh, assembly, run)",
                         **TIMING}),
        "cpu_time_dem": ("case", cpu_dem, {"units": "s", "long_name": "DEM CPU time",
                                           **TIMING}),
        "time": (("case", "sample"), t_all, {"units": "s", "long_name": "time since impact"}),
        "force": (("case", "route", "sample", "sensor"), force,
                  {"units": "N", "long_name": "sensor-particle force (F_left + F_right) / 2, "
                                              "raw (DEM interpolated to the FE's records)"}),
    }
    for k, (units, long_name) in FE_VARS.items():
        data[f"fe_{k}"] = (("case", "mesh"), fe_vars[k], {"units": units,
                                                          "long_name": long_name})
    coords = {
        "case": ("case", [str(c["id"]) for c in cases], {"long_name": "Chapter 3 sensor case"}),
        "mesh": ("mesh", per, {"units": "1", "long_name": "contact radius over contact "
                                                          "element size, a / h_contact"}),
        "route": ("route", ["fe", "dem"], {"long_name": "fe (axisymmetric FE, the finest "
                                                        "mesh) or dem (Hertz point masses)"}),
        "sensor": ("sensor", list(sensors), {"units": "1", "long_name": "sensor sphere"}),
        "material": ("case", [str(c["material"]) for c in cases], {}),
        "diameter": ("case", [float(c["diameter"]) for c in cases], {"units": "m"}),
        "velocity": ("case", [float(c["velocity"]) for c in cases], {"units": "m s-1"}),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(dem_results, hashes, "fe_dynamics spheres"))
    ds.attrs.update({
        "set": str(cfg.get("set", "")), "count": int(blk["count"]),
        "transits": float(blk["transits"]), "lowpass": fc,
        "hump_fraction": float(cfg["sensor"]["hump_fraction"]),
        "dem_energy_error": float(ds.attrs["energy_error"]),
        "fe_energy_error_max": float(np.nanmax(fe_vars["energy_error"])),
        "fe_energy_tolerance": Options().energy_tolerance,
        "model": "FE: axisymmetric six-node triangles of every sphere, total Lagrangian, "
                 "explicit central differences, smoothed-penalty contact "
                 "(granular.fe_dynamics.spheres); DEM: Hertz point masses (ch3)",
    })
    return ds

