"""Issue 22: Table 10's simulated compression ratio from a plane-strain FE of every
cylinder.

Zhang sec. 5.1.3-5.1.5 ran Chapter 5's experimental configurations (Table 9: 6 + 6 + 5
cylinders, a launching, a tuning and a receiving part, struck by a steel sphere at
0.53 m/s) as ABAQUS FE models and gives their compression ratio alpha_c in Table 10
beside the experiment's. The pipeline's Chapter 5 (target ``ch5``) reports its DEM for
those ids: point masses on Palmgren's line contact (``granular.studies.ch5``). This
study runs the solid configurations named in the config with every cylinder deformable
(:func:`granular.fe_dynamics.cylinders.cylinder_chain`) and the same DEM beside it:

* the chain: config/ch5.yaml ``experiments`` (its striker, counts, materials and guide
  friction), solid parts only: a hollow configuration's tuning tubes take the table's
  mass ratio by their density, which the FE would have to model as well; and a chain
  whose moduli differ by more than
  :data:`granular.fe_dynamics.cylinders.MAX_MODULUS_RATIO` (configuration 2, steel and
  nylon) is refused by the FE's penalty;
* the measure is Chapter 5's: alpha_c = F_13 / F_1, the first-hump maxima (above
  ``hump_threshold`` of each record's maximum) of the contact forces at the film sensors,
  contacts 1 (particles 1-2) and 13 (13-14); and, as a check that the FE's contact
  ripple does not move them, the same on the records low-passed at ``lowpass`` Hz;
* the FE runs at every mesh of ``meshes`` (contact element sizes), so that the ratio's
  mesh convergence is part of the result; the DEM twice: with the text's guide friction
  (the ``ch5`` route) and without it (the FE's frictionless set-up).

Left out by the FE: the third dimension (the cylinders are as long as they are wide, and
the sphere loads one point of the first one's length: plane strain spreads its Hertz
force over the whole length), friction and the guide, gravity, the sphere's own
deformation beyond Hertz, plasticity. Left out by the DEM: the cylinders' own waves and
the plane-strain contact's departure from Palmgren's law.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from granular.base.checks import positive
from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.settings import Record
from granular.fe_dynamics.ch4 import lowpass
from granular.fe_dynamics.cylinders import MAX_MODULUS_RATIO, contact_forces, cylinder_chain
from granular.fe_dynamics.model import Options
from granular.fe_dynamics.provenance import fe_hash
from granular.io.dataset import study_attrs
from granular.measures.reflection import closed_first_hump
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies import ch5
from granular.studies.common import (
    TIMING,
    below_nyquist,
    padded_records,
    refining_meshes,
    stacked_on,
)

__all__ = ["check_config", "ratio", "table10"]

#: the DEM routes: ch5's chain with its guide friction, and without it
DEM_ROUTES = ("dem", "dem_frictionless")


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """The ``table10`` block of every set that has one: its configurations exist in
    config/ch5.yaml, are solid and within the FE's modulus range; the meshes refine in
    order and the duration is positive."""
    ch5cfg = (config or {}).get("ch5") or {}
    ex = ch5cfg.get("experiments") or {}
    known = ex.get("configurations") or {}
    table = materials or load_materials()
    R = 0.5 * float((ch5cfg.get("chain") or {}).get("a", 0.01905))
    for sname, s in (cfg.get("sets") or {}).items():
        block = s.get("table10")
        if not block:
            continue
        key = f"sets.{sname}.table10"
        law = (ex.get("striker") or {}).get("law", "elliptical")
        if law not in ("elliptical", "equivalent"):
            raise SceneError(f"{key}", f"the FE striker takes a Hertz law (elliptical, "
                                       f"equivalent); ch5.experiments.striker.law is {law!r}")
        counts = {tuple(known[str(n)]["counts"]) for n in block.get("configurations") or []
                  if str(n) in known}
        if len(counts) > 1:
            raise SceneError(f"{key}.configurations", f"must share their counts (the film "
                                                      f"sensors' contacts), got {counts}")
        for name in block.get("configurations") or []:
            c = known.get(str(name))
            if c is None:
                raise SceneError(f"{key}.configurations", f"{name!r} is not one of "
                                                          f"ch5.experiments.configurations "
                                                          f"{sorted(known)}")
            if c.get("hollow"):
                raise SceneError(f"{key}.configurations", f"configuration {name} is hollow; "
                                                          f"the FE study takes solid ones")
            for k in ("launching", "tuning"):
                if c.get(k) not in table:
                    raise SceneError(f"{key}.configurations", f"configuration {name}'s "
                                                              f"{k} material {c.get(k)!r} is "
                                                              f"not in the material table")
            ep = [table[c[k]].E / (1 - table[c[k]].nu ** 2) for k in ("launching", "tuning")]
            if max(ep) / min(ep) > MAX_MODULUS_RATIO:
                raise SceneError(f"{key}.configurations",
                                 f"configuration {name}'s moduli span {max(ep) / min(ep):.3g}"
                                 f" : 1, above the FE's {MAX_MODULUS_RATIO:g}")
        positive(block.get("duration"), f"{key}.duration", "s")
        refining_meshes(block.get("meshes"), f"{key}.meshes", R / 4)
        below_nyquist(block.get("lowpass"),
                      (ch5cfg.get("chain") or {}).get("record_interval"), f"{key}.lowpass",
                      "ch5.chain.record_interval")


def ratio(t: np.ndarray, F: np.ndarray, sensors: tuple[int, int], threshold: float
          ) -> tuple[float, float, float, tuple[float, float]]:
    """Chapter 5's compression ratio from one run's contact forces.

    Parameters
    ----------
    t : ndarray, shape (R,)
        Record times [s].
    F : ndarray, shape (R, N + 1)
        Contact forces [N]: striker-1, 1-2, ..., N-wall.
    sensors : (int, int)
        The observed contacts (0 is the striker's).
    threshold : float
        First-hump threshold (fraction of each record's maximum).

    Returns
    -------
    (float, float, float, (float, float))
        alpha_c = F_j / F_i, F_i [N], F_j [N] and the two peaks' times [s].

    Raises
    ------
    SceneError
        Where a sensor's first hump has not closed within the record.
    """
    peaks, times = [], []
    for k in sensors:
        h = closed_first_hump(t, F[:, k], threshold)
        if h is None:
            raise SceneError("table10.duration", f"contact {k}'s first hump has not "
                                                 f"closed by the record's end "
                                                 f"({t[-1]:.4g} s): run longer")
        peaks.append(h.peak)
        times.append(h.t_peak)
    return peaks[1] / peaks[0], peaks[0], peaks[1], (times[0], times[1])


def _warm_up(cfg: dict, table: dict[str, Material]) -> None:
    """One tiny run of each solver, untimed, so that no CPU time holds numba's
    compilation or the loading of its cache."""
    st, chain = cfg["striker"], cfg["chain"]
    a = float(chain["a"])
    m = table[st["material"]]
    cylinder_chain([m, m], a, float(chain["length"]), m, float(st["diameter"]),
                   float(st["velocity"]), 1e-6, a / 8, 0.6, 1e-7,
                   hertz=str(st.get("law", "elliptical")))
    c = next(iter(cfg["configurations"].values()))
    parts = ch5.experiment_parts(c, "tube", table[c["launching"]],
                                 table[c["tuning"]], [1, 1, 1], 0.5 * a,
                                 float(chain["length"]), 0.0, None)
    sc = build_scene(ch5.parts_scene(parts, chain, st, m, 1e-6), table)
    run(sc.system, sc.duration, sc.record, sc.numerics)


def table10(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
            ) -> xr.Dataset:
    """FE (every mesh) and DEM compression ratios of Table 10's solid configurations.

    Parameters
    ----------
    cfg : dict
        ``{table10: {configurations, duration, meshes: [{h_contact, grading}]},
        chain: {a, length, hump_threshold, record_interval}, striker: {material,
        diameter, velocity, law}, configurations: {name: {launching, tuning, counts,
        friction}}, set}`` (the set's block and config/ch5.yaml's chain and
        experiments).
    materials : dict, optional
        Material table.
    inputs : sequence
        None.

    Returns
    -------
    xarray.Dataset
        Dimensions ``configuration``, ``mesh`` (coarse to fine), ``dem_route``,
        ``route`` (``fe``: the finest mesh, then the DEM routes) of the records,
        ``sample`` and ``sensor``.
    """
    table = materials or load_materials()
    blk, chain, st = cfg["table10"], cfg["chain"], cfg["striker"]
    names = [str(n) for n in blk["configurations"]]
    meshes = list(blk["meshes"])
    a, length = float(chain["a"]), float(chain["length"])
    thr, rec_dt = float(chain["hump_threshold"]), float(chain["record_interval"])
    duration = float(blk["duration"])
    sphere = table[st["material"]]
    fc = float(blk["lowpass"])
    nc, nm, nd = len(names), len(meshes), len(DEM_ROUTES)
    fe = {k: np.full((nc, nm), np.nan) for k in ("alpha", "alpha_lp", "f_first", "f_last",
                                                   "t_first", "t_last", "cpu", "elements",
                                                   "dt", "steps", "energy_error")}
    dem = {k: np.full((nc, nd), np.nan) for k in ("alpha", "f_first", "f_last", "t_first",
                                                   "t_last", "cpu")}
    records = []
    dem_results, hashes = [], []
    sensors: tuple[int, int] = (1, 1)
    _warm_up(cfg, table)
    for ic, name in enumerate(names):
        c = cfg["configurations"][name]
        counts = [int(x) for x in c["counts"]]
        sensors = (1, counts[0] + counts[1] + 1)
        parts = ch5.experiment_parts(c, "tube", table[c["launching"]], table[c["tuning"]],
                                     counts, 0.5 * a, length, 0.0, None)
        mats = [p.material for p in parts for _ in range(p.count)]
        dem_F = []
        for idm, fr in enumerate((float(c["friction"]), 0.0)):
            t0 = time.process_time()
            sc = build_scene(ch5.parts_scene(parts, chain, st, sphere, duration, friction=fr,
                                             name=f"ch5 experiment {name}"), table)
            r = run(sc.system, sc.duration,
                    Record(links=None, bodies=(), fields=("contact_force",),
                           interval=rec_dt), sc.numerics)
            al, f1, f2, (t1, t2) = ratio(r.time, r.contact_force, sensors, thr)
            for k, x in (("alpha", al), ("f_first", f1), ("f_last", f2), ("t_first", t1),
                         ("t_last", t2), ("cpu", time.process_time() - t0)):
                dem[k][ic, idm] = x
            dem_results.append(r)
            hashes.append(sc.hash)
            dem_F.append((r.time, r.contact_force[:, list(sensors)]))
        for im, m in enumerate(meshes):
            t0 = time.process_time()
            res, chn = cylinder_chain(mats, a, length, sphere, float(st["diameter"]),
                                      float(st["velocity"]), duration,
                                      float(m["h_contact"]), float(m["grading"]), rec_dt,
                                      hertz=str(st.get("law", "elliptical")))
            F = contact_forces(res)
            al, f1, f2, (t1, t2) = ratio(res.t, F, sensors, thr)
            fe["alpha_lp"][ic, im] = ratio(res.t, lowpass(res.t, F, fc), sensors, thr)[0]
            for k, x in (("alpha", al), ("f_first", f1), ("f_last", f2), ("t_first", t1),
                         ("t_last", t2), ("cpu", time.process_time() - t0),
                         ("elements", chn.conn.shape[0]), ("dt", res.dt),
                         ("steps", res.steps), ("energy_error", res.energy_error)):
                fe[k][ic, im] = x
            hashes.append(fe_hash(
                {"dt": res.dt, "elements": int(chn.conn.shape[0]), **chn.info},
                scene="plane-strain cylinder chain", configuration=c, duration=duration,
                mesh=m, a=a, length=length, striker=st,
                materials={x.name: (x.E, x.rho, x.nu) for x in (*mats, sphere)}))
        records.append(stacked_on(res.t, F[:, list(sensors)], dem_F))
    return _dataset(cfg, names, sensors, fe, dem, records, dem_results, hashes)


def _dataset(cfg, names, sensors, fe, dem, records, dem_results, hashes) -> xr.Dataset:
    blk = cfg["table10"]
    t_all, force = padded_records(records)
    finest = fe["alpha"][:, -1]
    nm = fe["alpha"].shape[1]
    one = {"units": "1"}
    data = {
        "alpha_fe": (("configuration", "mesh"), fe["alpha"],
                     {**one, "long_name": "FE compression ratio F_13 / F_1, first humps"}),
        "f_first_fe": (("configuration", "mesh"), fe["f_first"],
                       {"units": "N", "long_name": "FE first-hump peak at contact 1"}),
        "f_last_fe": (("configuration", "mesh"), fe["f_last"],
                      {"units": "N", "long_name": "FE first-hump peak at contact 13"}),
        "t_first_fe": (("configuration", "mesh"), fe["t_first"],
                       {"units": "s", "long_name": "FE time of contact 1's peak"}),
        "t_last_fe": (("configuration", "mesh"), fe["t_last"],
                      {"units": "s", "long_name": "FE time of contact 13's peak"}),
        "alpha_fe_lp": (("configuration", "mesh"), fe["alpha_lp"],
                        {**one, "long_name": f"FE compression ratio, records low-passed at "
                                             f"{float(blk['lowpass']):g} Hz"}),
        "t_first_dem": (("configuration", "dem_route"), dem["t_first"],
                        {"units": "s", "long_name": "DEM time of contact 1's peak"}),
        "t_last_dem": (("configuration", "dem_route"), dem["t_last"],
                       {"units": "s", "long_name": "DEM time of contact 13's peak"}),
        "alpha_dem": (("configuration", "dem_route"), dem["alpha"],
                      {**one, "long_name": "DEM compression ratio, the same reading"}),
        "f_first_dem": (("configuration", "dem_route"), dem["f_first"],
                        {"units": "N", "long_name": "DEM first-hump peak at contact 1"}),
        "f_last_dem": (("configuration", "dem_route"), dem["f_last"],
                       {"units": "N", "long_name": "DEM first-hump peak at contact 13"}),
        "mesh_change": ("configuration", (fe["alpha"][:, -1] - fe["alpha"][:, -2])
                        / fe["alpha"][:, -1] if nm > 1 else np.full(len(names), np.nan),
                        {**one, "long_name": "FE ratio's change between the two finest "
                                             "meshes, relative to the finest"}),
        "err_dem": (("configuration", "dem_route"), (dem["alpha"] - finest[:, None])
                    / finest[:, None],
                    {**one, "long_name": "model error (DEM - FE) / FE of alpha_c, the finest "
                                         "mesh"}),
        "cpu_time_fe": (("configuration", "mesh"), fe["cpu"],
                        {"units": "s", "long_name": "FE CPU time (mesh, assembly, run)",
                         **TIMING}),
        "cpu_time_dem": (("configuration", "dem_route"), dem["cpu"],
                         {"units": "s", "long_name": "DEM CPU time", **TIMING}),
        "time": (("configuration", "sample"), t_all, {"units": "s",
                                                      "long_name": "time since impact"}),
        "force": (("configuration", "route", "sample", "sensor"), force,
                  {"units": "N", "long_name": "contact force at the film sensors (DEM "
                                              "interpolated to the FE's records)"}),
    }
    for k, units, long_name in (("elements", "1", "FE elements (six-node triangles)"),
                                ("dt", "s", "FE time step"), ("steps", "1", "FE steps"),
                                ("energy_error", "1", "FE energy balance error max |E(t) - "
                                                      "E(0)| / E(0)")):
        data[f"fe_{k}"] = (("configuration", "mesh"), fe[k], {"units": units,
                                                              "long_name": long_name})
    coords = {
        "configuration": ("configuration", names, {"long_name": "Table 9's configuration"}),
        "mesh": ("mesh", [float(m["h_contact"]) for m in blk["meshes"]],
                 {"units": "m", "long_name": "FE contact element size"}),
        "grading": ("mesh", [float(m["grading"]) for m in blk["meshes"]], one),
        "dem_route": ("dem_route", list(DEM_ROUTES),
                      {"long_name": "DEM: ch5's chain with the text's guide friction, or "
                                    "without friction"}),
        "route": ("route", ["fe", *DEM_ROUTES], {"long_name": "fe (plane-strain FE, the "
                                                               "finest mesh) or a DEM route"}),
        "sensor": ("sensor", list(sensors), {"units": "1", "long_name": "observed contact"}),
        "friction": ("configuration", [float(cfg["configurations"][n]["friction"])
                                       for n in names], one),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(dem_results, hashes, "fe_dynamics table10"))
    st = cfg["striker"]
    ds.attrs.update({
        "set": str(cfg.get("set", "")), "duration": float(blk["duration"]),
        "lowpass": float(blk["lowpass"]),
        "hump_threshold": float(cfg["chain"]["hump_threshold"]),
        "striker": f"{st['material']} sphere of {1e3 * float(st['diameter']):g} mm at "
                   f"{float(st['velocity']):g} m/s ({st.get('law', 'elliptical')} Hertz)",
        "dem_energy_error": float(ds.attrs["energy_error"]),
        "fe_energy_error_max": float(np.nanmax(fe["energy_error"])),
        "fe_energy_tolerance": Options().energy_tolerance,
        "model": "FE: plane-strain six-node triangles of every cylinder, total Lagrangian, "
                 "explicit central differences, smoothed-penalty contact, the sphere an "
                 "external striker on the 3D Hertz law (granular.fe_dynamics.cylinders); "
                 "DEM: ch5's point masses on Palmgren's line contact",
    })
    return ds

