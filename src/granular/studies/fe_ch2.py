"""Issue 22: Chapter 2's core-shell chains (Fig. 7, zeta = 0.1) from a plane-strain FE
of every composite cylinder.

Zhang sec. 2.1.3-2.2 ran chains of core-shell cylinders (outer diameter = length =
19.05 mm, the core and the shell tied, frictionless contacts, a rigid lateral guide)
struck by a 19.05 mm steel sphere at 0.1 m/s against a rigid wall as ABAQUS/Explicit
models and reads, at zeta = t / R = 0.1, the force amplitude F_m (S-W ~43 N, W-S ~23 N)
and the wave width L_s (~9 diameters in both) over a region of the chain. The pipeline's
Chapter 2 (target ``ch2``) gives two point-mass routes for them: Palmgren's law with the
Eq. 26/27 modulus E_e (route ``''``) and the plane-strain FE calibration of each particle
(route ``mechanics``). This study runs the same chain with every cylinder deformable
(:func:`granular.fe_dynamics.cylinders.cylinder_chain`, two layers per body) and both
point-mass routes beside it, on the same chain and with the same reading (the FE's
sphere follows the elliptical, exact Hertz form of a sphere on a cylinder; ch2's point
masses use its equivalent-radius form, a stiffness about 1 % lower):

* the chain: ``count`` particles of config/ch2.yaml's chain (its striker, materials,
  record interval) at Fig. 7's zeta (``ch2.maps.zeta``), shorter than Chapter 2's 100
  (the FE's cost grows with the chain): F_m, L_s and the speed are read over the
  contacts ``region`` of it, every route alike, so the model error is measured on one
  scene; the text's region is not stated;
* the measures are Chapter 2's (:func:`granular.studies.ch2.force_map_measures`): per
  contact the first-hump peak and the 5 % width (leading half, doubled) times the local
  speed, averaged over the region; the speed from the first and last peaks of the region;
  the same on the FE's records low-passed at ``lowpass`` Hz, as a check that the
  contact ripple does not move them;
* the FE at every mesh of ``meshes``, so that its mesh convergence is part of the result.

Left out by the FE: the third dimension (plane strain spreads the sphere's Hertz force
over the first cylinder's length and makes every contact a line), the guide, gravity.
Left out by the point masses: the particles' own waves and, in route ``''``, any law but
Palmgren's with E_e.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from granular.base.checks import positive
from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.fe_dynamics.ch4 import lowpass
from granular.fe_dynamics.cylinders import contact_forces, cylinder_chain
from granular.fe_dynamics.model import Options
from granular.fe_dynamics.provenance import fe_hash
from granular.io.dataset import study_attrs
from granular.measures.humps import first_hump
from granular.measures.reflection import closed_first_hump
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies import ch2
from granular.studies.common import (
    TIMING,
    below_nyquist,
    padded_records,
    refining_meshes,
    stacked_on,
)

__all__ = ["check_config", "core_shell", "region_measures"]

#: the point-mass routes: Palmgren with E_e (Eqs. 18, 26, 27) and the FE calibration
DEM_ROUTES = ("dem_ee", "dem_mechanics")
#: the measures of every route, averaged over the region (speed: its first to last peak)
MEASURES = ("F_m", "L5", "V")
#: the FE sphere's Hertz form (the exact one for a sphere on a cylinder)
HERTZ = "elliptical"
#: the point-mass runs last this many times the FE's duration: they cost milliseconds,
#: and the slower route (the FE calibration's) must see the region's last hump close too
DEM_DURATION_FACTOR = 2.0


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """The ``core_shell`` block of every set that has one: one or both of S-W and W-S,
    each with a positive duration, a chain of 8 to 60 particles whose region lies inside
    it (room for the local speed's +-5 contacts before the wall), meshes that refine in
    order within (0, R/4] and a low-pass cut-off below the record's Nyquist frequency."""
    ch2cfg = ((config or {}).get("ch2") or {}).get("chain") or {}
    R = 0.5 * float(ch2cfg.get("a", 0.01905))
    rec = ch2cfg.get("record_interval")
    for sname, s in (cfg.get("sets") or {}).items():
        block = s.get("core_shell")
        if not block:
            continue
        key = f"sets.{sname}.core_shell"
        durations = block.get("durations") or {}
        if not durations or any(c not in ch2.CORE_SHELL for c in durations):
            raise SceneError(f"{key}.durations", f"must map configurations of "
                                                 f"{ch2.CORE_SHELL} to run times, got "
                                                 f"{durations!r}")
        for c, d in durations.items():
            positive(d, f"{key}.durations.{c}", "s")
        n = block.get("count")
        if not (isinstance(n, int) and 8 <= n <= 60):
            raise SceneError(f"{key}.count", f"must be an integer in [8, 60], got {n!r}")
        reg = block.get("region")
        if not (isinstance(reg, list) and len(reg) == 2
                and all(isinstance(x, int) for x in reg)
                and 1 <= reg[0] < reg[1] <= n - 6):
            raise SceneError(f"{key}.region", f"must be two contacts [lo, hi] with 1 <= lo "
                                              f"< hi <= count - 6 = {n - 6}, got {reg!r}")
        refining_meshes(block.get("meshes"), f"{key}.meshes", R / 4)
        below_nyquist(block.get("lowpass"), rec, f"{key}.lowpass", "ch2.chain.record_interval")


def region_measures(t: np.ndarray, F: np.ndarray, region: tuple[int, int], a: float,
                    thr: float, key: str = "core_shell.durations", what: str = "the run"
                    ) -> dict[str, float]:
    """F_m, L5 and V of one run over a region of contacts, Chapter 2's reading.

    Parameters
    ----------
    t : ndarray, shape (R,)
        Record times [s].
    F : ndarray, shape (R, >= hi + 6)
        Contact forces [N], column 0 the striker's.
    region : (int, int)
        First and last contact read (lo, hi).
    a : float
        Particle diameter [m].
    thr : float
        First-hump threshold (fraction of each record's maximum).
    key, what : str
        The config key named where the record is too short, and the run's name.

    Returns
    -------
    dict
        ``F_m`` [N] and ``L5`` [diameters], means over contacts lo..hi; ``V`` [m/s], (hi -
        lo) a over the time between the two contacts' first-hump peaks.

    Raises
    ------
    SceneError
        Where the first hump of contact hi + 5 (the last the local speed reads) has not
        closed within the record.
    """
    lo, hi = region
    last = hi + 5
    if closed_first_hump(t, F[:, last], thr) is None:
        raise SceneError(key, f"{what}: contact {last}'s first hump has not closed by the "
                              f"record's end ({t[-1]:.4g} s): run longer")
    mm = ch2.force_map_measures(t, F, last + 1, a, thr)
    peaks = mm["F_m"]
    tp = [first_hump(t, F[:, c], thr).t_peak for c in (lo, hi)]
    return {"F_m": float(np.mean(peaks[lo - 1:hi])),
            "L5": float(np.mean(mm["L5"][lo - 1:hi])),
            "V": (hi - lo) * a / (tp[1] - tp[0])}


def _warm_up(cfg: dict, table: dict[str, Material], cal: xr.Dataset, zeta: float) -> None:
    """One tiny run of each solver, untimed, so that no CPU time holds numba's
    compilation or the loading of its cache."""
    chain = {**ch2._merge({"chain": cfg["chain"]}), ch2._TABLE: table}
    p = ch2.particle_of(ch2.CORE_SHELL[0], zeta, chain)
    st = chain["striker"]
    cylinder_chain([p.materials] * 2, p.diameter, p.length, table[st["material"]],
                   float(st["diameter"]), float(st["velocity"]), 1e-6, p.diameter / 8, 0.6,
                   1e-7, radii=p.radii)
    sc = build_scene(ch2._scene(p, chain, 2, float(st["velocity"]), 1e-6), table)
    run(sc.system, sc.duration, sc.record, sc.numerics)
    sc_map, _, _ = ch2._mech_scene(cal, f"{p.label} zeta={zeta:g}", chain, 2,
                                   float(st["velocity"]))
    sc = build_scene({**sc_map, "duration": 1e-6}, table)
    run(sc.system, sc.duration, sc.record, sc.numerics)


def core_shell(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
               ) -> xr.Dataset:
    """FE (every mesh) and point-mass F_m, L_s and V of Fig. 7's core-shell chains.

    Parameters
    ----------
    cfg : dict
        ``{core_shell: {durations: {S-W, W-S}, count, region, lowpass, meshes:
        [{h_contact, grading}]}, chain: config/ch2.yaml's chain block, zeta, set}``.
    materials : dict, optional
        Material table.
    inputs : sequence of str
        The core-shell calibration (results/contact_laws/core_shell_ch2.nc) for the
        route ``dem_mechanics``.

    Returns
    -------
    xarray.Dataset
        Dimensions ``configuration``, ``mesh`` (coarse to fine), ``dem_route``,
        ``route`` (``fe``: the finest mesh, then the point-mass routes) of the records,
        ``sample`` and ``contact`` (the region's first, middle and last).
    """
    if not inputs:
        raise SceneError("core_shell", "needs the core-shell calibration dataset "
                                       "(results/contact_laws/core_shell_ch2.nc)")
    table = materials or load_materials()
    blk = cfg["core_shell"]
    chain = ch2._merge({"chain": cfg["chain"]})
    chain[ch2._TABLE] = table
    zeta = float(cfg["zeta"])
    names = [c for c in ch2.CORE_SHELL if c in blk["durations"]]
    meshes = list(blk["meshes"])
    count = int(blk["count"])
    lo, hi = (int(x) for x in blk["region"])
    shown = [lo, (lo + hi) // 2, hi]
    thr, rec_dt = float(chain["hump_threshold"]), float(chain["record_interval"])
    st = chain["striker"]
    sphere = table[st["material"]]
    v0 = float(st["velocity"])
    fc = float(blk["lowpass"])
    with xr.open_dataset(inputs[0]) as f:
        cal = f.load()
    labels = set(cal.geometry.values.astype(str).tolist())
    for c in names:
        if f"{c} zeta={zeta:g}" not in labels:
            raise SceneError("core_shell", f"{c} zeta={zeta:g} is not in the calibration "
                                           f"{inputs[0]}: add zeta {zeta:g} to "
                                           f"contact_laws.families.core_shell_ch2.zeta")
    nc, nm, nd = len(names), len(meshes), len(DEM_ROUTES)
    fe = {k: np.full((nc, nm), np.nan) for k in (*MEASURES, *(f"{q}_lp" for q in MEASURES),
                                                   "cpu", "elements", "dt", "steps",
                                                   "energy_error")}
    dem = {k: np.full((nc, nd), np.nan) for k in (*MEASURES, "cpu")}
    records, dem_results, hashes = [], [], []
    _warm_up(cfg, table, cal, zeta)
    for ic, name in enumerate(names):
        p = ch2.particle_of(name, zeta, chain)
        duration = float(blk["durations"][name])
        dem_F = []
        for idm, route in enumerate(DEM_ROUTES):
            t0 = time.process_time()
            if route == "dem_ee":
                sc = build_scene(ch2._scene(p, chain, count, v0,
                                            DEM_DURATION_FACTOR * duration), table)
            else:
                sc_map, _, _ = ch2._mech_scene(cal, f"{name} zeta={zeta:g}", chain, count,
                                               v0)
                sc = build_scene({**sc_map, "duration": DEM_DURATION_FACTOR * duration},
                                 table)
            r = run(sc.system, sc.duration, sc.record, sc.numerics)
            m = region_measures(r.time, r.contact_force, (lo, hi), p.diameter, thr,
                                f"core_shell.durations.{name}",
                                f"{name}, {route} ({DEM_DURATION_FACTOR:g} x the duration)")
            for q in MEASURES:
                dem[q][ic, idm] = m[q]
            dem["cpu"][ic, idm] = time.process_time() - t0
            dem_results.append(r)
            hashes.append(sc.hash)
            dem_F.append((r.time, r.contact_force[:, shown]))
        for im, mesh in enumerate(meshes):
            t0 = time.process_time()
            res, chn = cylinder_chain([p.materials] * count, p.diameter, p.length, sphere,
                                      float(st["diameter"]), v0, duration,
                                      float(mesh["h_contact"]), float(mesh["grading"]),
                                      rec_dt, hertz=HERTZ, radii=p.radii)
            F = contact_forces(res)
            where = (f"core_shell.durations.{name}", f"{name}, FE at h_contact "
                                                      f"{float(mesh['h_contact']):g} m")
            m = region_measures(res.t, F, (lo, hi), p.diameter, thr, *where)
            m_lp = region_measures(res.t, lowpass(res.t, F, fc), (lo, hi), p.diameter, thr,
                                   *where)
            for q in MEASURES:
                fe[q][ic, im] = m[q]
                fe[f"{q}_lp"][ic, im] = m_lp[q]
            for k, x in (("cpu", time.process_time() - t0), ("elements", chn.conn.shape[0]),
                         ("dt", res.dt), ("steps", res.steps),
                         ("energy_error", res.energy_error)):
                fe[k][ic, im] = x
            hashes.append(fe_hash(
                {"dt": res.dt, "elements": int(chn.conn.shape[0]), **chn.info},
                scene="plane-strain core-shell chain", configuration=name, zeta=zeta,
                count=count, duration=duration, mesh=mesh, striker=st, hertz=HERTZ,
                radii=list(p.radii), length=p.length, record_interval=rec_dt,
                # in layer order (core first), then the sphere's
                layers=[(x.name, x.E, x.rho, x.nu) for x in p.materials],
                sphere=(sphere.name, sphere.E, sphere.rho, sphere.nu)))
        records.append(stacked_on(res.t, F[:, shown], dem_F))
    return _dataset(cfg, names, shown, fe, dem, records, dem_results, hashes)


def _dataset(cfg, names, shown, fe, dem, records, dem_results, hashes) -> xr.Dataset:
    blk = cfg["core_shell"]
    t_all, force = padded_records(records)
    nm = fe["F_m"].shape[1]
    units = {"F_m": "N", "L5": "1", "V": "m s-1"}
    what = {"F_m": "mean first-hump peak force over the region",
            "L5": "mean 5 % width (leading half, doubled) x local speed over the region, "
                  "diameters",
            "V": "speed between the region's first and last first-hump peaks"}
    cm = ("configuration", "mesh")
    cd = ("configuration", "dem_route")
    data: dict = {}
    for q in MEASURES:
        fin = fe[q][:, -1]
        data[f"{q}_fe"] = (cm, fe[q], {"units": units[q], "long_name": f"FE {what[q]}"})
        data[f"{q}_fe_lp"] = (cm, fe[f"{q}_lp"], {
            "units": units[q], "long_name": f"FE {what[q]}, records low-passed at "
                                            f"{float(blk['lowpass']):g} Hz"})
        data[f"{q}_dem"] = (cd, dem[q], {"units": units[q],
                                         "long_name": f"point masses: {what[q]}"})
        data[f"{q}_mesh_change"] = ("configuration", (fin - fe[q][:, -2]) / fin if nm > 1
                                    else np.full(len(names), np.nan),
                                    {"units": "1", "long_name": f"FE {q}'s change between "
                                                                f"the two finest meshes, "
                                                                f"relative to the finest"})
        data[f"{q}_err_dem"] = (cd, (dem[q] - fin[:, None]) / fin[:, None], {
            "units": "1", "long_name": f"model error (point masses - FE) / FE of {q}, the "
                                       f"finest mesh"})
    data.update({
        "cpu_time_fe": (cm, fe["cpu"], {"units": "s", "long_name": "FE CPU time (mesh, "
                                                                   "assembly, run)", **TIMING}),
        "cpu_time_dem": (cd, dem["cpu"], {"units": "s", "long_name": "point-mass CPU time",
                                          **TIMING}),
        "time": (("configuration", "sample"), t_all, {"units": "s",
                                                      "long_name": "time since impact"}),
        "force": (("configuration", "route", "sample", "contact"), force,
                  {"units": "N", "long_name": "contact force (point masses interpolated to "
                                              "the FE's records)"}),
    })
    for k, u, long_name in (("elements", "1", "FE elements (six-node triangles)"),
                            ("dt", "s", "FE time step"), ("steps", "1", "FE steps"),
                            ("energy_error", "1", "FE energy balance error max |E(t) - "
                                                  "E(0)| / E(0)")):
        data[f"fe_{k}"] = (cm, fe[k], {"units": u, "long_name": long_name})
    coords = {
        "configuration": ("configuration", names,
                          {"long_name": "S-W: steel shell, nylon core; W-S: the reverse"}),
        "mesh": ("mesh", [float(m["h_contact"]) for m in blk["meshes"]],
                 {"units": "m", "long_name": "FE contact element size"}),
        "grading": ("mesh", [float(m["grading"]) for m in blk["meshes"]], {"units": "1"}),
        "dem_route": ("dem_route", list(DEM_ROUTES),
                      {"long_name": "point masses: Palmgren with E_e (Eqs. 18, 26, 27), or "
                                    "the plane-strain FE calibration of the particle"}),
        "route": ("route", ["fe", *DEM_ROUTES],
                  {"long_name": "fe (the finest mesh) or a point-mass route"}),
        "contact": ("contact", shown, {"units": "1", "long_name": "contact k between "
                                                                  "particles k and k + 1"}),
        "duration": ("configuration", [float(blk["durations"][n]) for n in names],
                     {"units": "s", "long_name": "run time"}),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(dem_results, hashes, "fe_dynamics core_shell"))
    st = cfg["chain"]["striker"]
    ds.attrs.update({
        "set": str(cfg.get("set", "")), "zeta": float(cfg["zeta"]),
        "count": int(blk["count"]), "region": [int(x) for x in blk["region"]],
        "lowpass": float(blk["lowpass"]),
        "hump_threshold": float(cfg["chain"]["hump_threshold"]),
        "striker": f"{st['material']} sphere of {1e3 * float(st['diameter']):g} mm at "
                   f"{float(st['velocity']):g} m/s",
        "dem_energy_error": float(ds.attrs["energy_error"]),
        "fe_energy_error_max": float(np.nanmax(fe["energy_error"])),
        "fe_energy_tolerance": Options().energy_tolerance,
        "model": "FE: plane-strain six-node triangles of every core-shell cylinder (core "
                 "and shell tied), total Lagrangian, explicit central differences, "
                 "smoothed-penalty contact, the sphere an external striker on the 3D Hertz "
                 "law with the shell's material (granular.fe_dynamics.cylinders); point "
                 "masses: ch2's Palmgren chain with E_e, and with the particle's "
                 "plane-strain FE calibration",
    })
    return ds
