"""Chapter 1: Nesterenko solitary waves and damped shock-like waves (Zhang sec. 1.1-1.3).

* :func:`solitary` - one solitary wave in a monomer chain (Fig. 1(b)).
* :func:`speed_sweep` - DEM speed and width against the long-wave theory, for several
  contact exponents n over decades of amplitude.
* :func:`shock` - a chain pushed by a piston at constant speed, with the dissipative
  term of Eq. 14 (alpha = 1): oscillatory below and monotonic above a critical
  viscosity (Fig. 4(a)).

Every study function takes ``(cfg, materials=None)``: ``materials`` (name -> Material)
is the table the scenes' material names resolve in; the pipeline passes the constants
of the rule's params, a direct call without it reads config/materials.yaml.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material
from granular.base.safety import show
from granular.core.results import RunResult
from granular.core.settings import Record
from granular.io.dataset import study_attrs, to_dataset
from granular.io.progress import Progress, progress
from granular.measures import waves
from granular.numerics.integrate import run
from granular.physics import theory
from granular.scene import Scene, build_scene
from granular.studies.common import (
    below,
    distinct,
    increasing,
    int_list,
    integer,
    n_contacts,
    n_particles,
    study_block,
    within,
)

__all__ = ["solitary", "speed_sweep", "shock", "chain_constants"]


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Chapter 1: ``solitary.probes`` (recorded particles), ``speed_sweep.probes``
    (particles i < j; contact j is recorded), ``shock.probe_upstream < shock.probe``
    (contacts), each sweep's values once, the bisection's ``lo < hi``."""
    sol = cfg.get("solitary")
    if isinstance(sol, dict) and "probes" in sol:
        n = n_particles(sol.get("scene", {}))
        if n is not None:
            probes = int_list(sol["probes"], "solitary.probes")
            if len(probes) < 2:
                raise SceneError("solitary.probes", "needs at least two particles (the speed "
                                                    f"is taken between the last two), got "
                                                    f"{probes}")
            within(probes, "solitary.probes", 1, n, f"particles of the {n}-particle chain")
            rec = sol["scene"].get("record", {}) if isinstance(sol["scene"], dict) else {}
            recorded = rec.get("particles", "all") if isinstance(rec, dict) else "all"
            if isinstance(recorded, list):
                for k, p in enumerate(probes):
                    if p not in recorded:
                        raise SceneError(f"solitary.probes[{k}]", f"particle {p} is not in "
                                         f"scene.record.particles {show(recorded)}")
    sw, base, n = study_block(cfg, "speed_sweep", "probes")
    if n is not None:
        probes = int_list(sw["probes"], "speed_sweep.probes", 2)
        increasing(probes, "speed_sweep.probes")
        # particle j's contact (j, j+1) is recorded too
        within(probes, "speed_sweep.probes", 1, n_contacts(base, n) - 1,
                f"particles of the {n}-particle chain whose right contact exists")
    sh, base, n = study_block(cfg, "shock", "probe")
    if n is not None:
        last = n_contacts(base, n) - 1
        up = integer(sh.get("probe_upstream", 0), "shock.probe_upstream")
        probe = integer(sh["probe"], "shock.probe")
        what = f"contacts of the {n}-particle chain"
        within([up], "shock.probe_upstream", 0, last, what, False)
        within([probe], "shock.probe", 0, last, what, False)
        if not up < probe:
            raise SceneError("shock.probe_upstream", f"must be below shock.probe ({probe}),"
                                                     f" got {up}")
    for study, sweep in (("speed_sweep", "exponents"), ("speed_sweep", "striker_velocities"),
                         ("shock", "etas")):
        distinct((cfg.get(study) or {}).get(sweep), f"{study}.{sweep}")
    bis = (cfg.get("shock") or {}).get("bisection")
    if isinstance(bis, dict):
        below(bis.get("lo"), bis.get("hi"), "shock.bisection.lo", "shock.bisection.hi")


def chain_constants(scene: Scene) -> dict[str, float]:
    """Mass m [kg], spacing a [m], contact K and n of a uniform chain's interior."""
    s = scene.system
    mid = scene.n_particles // 2
    law = s.law(mid)
    return {"m": float(s.mass[mid]), "a": float(s.spacing[mid]), "K": law.K, "n": law.n}


# ----------------------------------------------------------------------------- Fig. 1(b)
def solitary(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Run the Fig. 1(b) scene and attach the theory it is compared with.

    Parameters
    ----------
    cfg : dict
        ``{"scene": <scene mapping>, "probes": [particle numbers]}``.

    Returns
    -------
    Dataset
        The run (velocity of every particle, force of the probe contacts) with
        attributes ``c`` (Eq. 5), ``a``, and the theory speed for the measured v_m.
    """
    scene = build_scene(cfg["scene"], materials)
    res = run(scene.system, scene.duration, scene.record, scene.numerics)
    ds = to_dataset(res, scene.hash, scene.name)
    k = chain_constants(scene)
    c = theory.chain_c(k["K"], k["a"], k["m"], k["n"])
    probes = [int(p) for p in cfg["probes"]]
    t = ds.peak_velocity_time.sel(particle=probes).values
    vm = float(ds.peak_velocity.sel(particle=probes[-1]))
    ds.attrs.update({
        "c": c, "a": k["a"], "n": k["n"], "probes": probes,
        "v_m": vm,
        "V_dem": waves.speed_from_peaks(t[-2], t[-1], (probes[-1] - probes[-2]) * k["a"]),
        "V_theory": float(theory.solitary_speed(vm, c, k["n"])),
    })
    return ds


# ----------------------------------------------------------------------------- sweep
def _power_chain(base: dict, n: float, k_n: float, v_i: float, duration: float) -> dict:
    sc = copy.deepcopy(base)
    law = {"k": k_n, "n": n}
    sc["particles"][0]["contact"] = dict(law)
    sc["striker"]["contact"] = dict(law)
    sc["striker"]["velocity"] = v_i
    sc["duration"] = duration
    return sc


def speed_sweep(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """DEM solitary-wave speed and width against Eqs. 9-12, for several n and amplitudes.

    The chain's contact is ``F = K_n d^n`` with ``K_n = K_H d_ref^(3/2 - n)``: every
    exponent carries the Hertz force of the base scene's spheres at the reference
    overlap ``d_ref`` (config ``reference_overlap``), so the chains differ in n only.
    The striker is identical to the chain particles.

    Measures (stated definitions):

    * speed ``V = (j - i) a / (t_j - t_i)`` from the in-kernel times of maximum
      velocity of probe particles i, j (config ``probes``); ``v_m`` is the maximum
      velocity of particle j; theory is Eq. 12 at that v_m.
    * width: the temporal width of particle j's velocity hump between the points at
      ``fraction`` of its maximum, times V, in particle diameters; theory is the
      same width of the ``cos^(2/(n-1))`` profile of support L (Eq. 11).
      Both 5 % (the project's width definition, SPEC) and 50 % (FWHM) are stored.

    Parameters
    ----------
    cfg : dict
        ``base`` (scene mapping, one particle group and a striker), ``exponents``,
        ``striker_velocities`` [m/s], ``probes`` [i, j], ``reference_overlap`` [m],
        ``duration_factor`` (run time over the theory travel time to particle j + 10).
    """
    base = cfg["base"]
    exps = [float(x) for x in cfg["exponents"]]
    vels = [float(x) for x in cfg["striker_velocities"]]
    pi_, pj = (int(p) for p in cfg["probes"])
    d_ref = float(cfg["reference_overlap"])
    fac = float(cfg.get("duration_factor", 1.5))
    for i, n in enumerate(exps):
        if not n > 1.0:
            raise SceneError(f"exponents[{i}]", f"must be > 1 for solitary waves, got {n}")
    hertz = build_scene(base, materials)
    k0 = chain_constants(hertz)
    if k0["n"] != 1.5:
        raise SceneError("base.particles[0]", "the base chain must be Hertz spheres")
    a, m = k0["a"], k0["m"]
    shape = (len(exps), len(vels))
    out = {name: np.full(shape, np.nan) for name in (
        "v_m", "V_dem", "V_theory", "width5_dem", "width5_theory", "fwhm_dem",
        "fwhm_theory", "energy_error", "stability_margin", "dt", "K_n")}
    results: list[RunResult] = []
    hashes: list[str] = []
    prog = Progress(len(exps) * len(vels), "ch1 speed sweep")
    for i, n in enumerate(exps):
        k_n = k0["K"] * d_ref ** (1.5 - n)
        c = theory.chain_c(k_n, a, m, n)
        L = theory.solitary_width(a, n)
        for j, v_i in enumerate(vels):
            v_guess = 0.5 * v_i  # v_m is ~0.7 v_i; the lower guess lengthens the run
            travel = (pj + 10) * a / float(theory.solitary_speed(v_guess, c, n))
            sc = build_scene(_power_chain(base, n, k_n, v_i, fac * travel), materials)
            rec = Record(bodies=(pi_, pj), links=(pj,), fields=("velocity",))
            res = run(sc.system, sc.duration, rec, sc.numerics)
            results.append(res)
            hashes.append(sc.hash)
            prog.step(f"n = {n:g}, v_i = {v_i:g} m/s")
            t_i, t_j = res.peak_velocity_time
            V = waves.speed_from_peaks(t_i, t_j, (pj - pi_) * a)
            vm = float(res.peak_velocity[1])
            vt = res.velocity[:, 1]
            out["v_m"][i, j] = vm
            out["V_dem"][i, j] = V
            out["V_theory"][i, j] = float(theory.solitary_speed(vm, c, n))
            out["width5_dem"][i, j] = waves.crossing_width(res.time, vt, 0.05) * V / a
            out["fwhm_dem"][i, j] = waves.crossing_width(res.time, vt, 0.5) * V / a
            out["width5_theory"][i, j] = theory.crossing_width_over_support(n, 0.05) * L / a
            out["fwhm_theory"][i, j] = theory.crossing_width_over_support(n, 0.5) * L / a
            out["energy_error"][i, j] = res.energy_error
            out["stability_margin"][i, j] = res.stability_margin
            out["dt"][i, j] = res.dt
            out["K_n"][i, j] = k_n
    meta = {
        "v_m": ("m s-1", "maximum velocity of probe particle j"),
        "V_dem": ("m s-1", "DEM solitary-wave speed between the probes"),
        "V_theory": ("m s-1", "long-wave speed, Zhang Eq. 10/12, at the measured v_m"),
        "width5_dem": ("1", "DEM width at 5 % of maximum, particle diameters"),
        "width5_theory": ("1", "theory width at 5 % of maximum, particle diameters"),
        "fwhm_dem": ("1", "DEM full width at half maximum, particle diameters"),
        "fwhm_theory": ("1", "theory full width at half maximum, particle diameters"),
        "energy_error": ("1", "relative energy error of the run"),
        "stability_margin": ("1", "dt_crit / dt of the run"),
        "dt": ("s", "time step"),
        "K_n": ("N m-n", "contact coefficient"),
    }
    ds = xr.Dataset(
        {k: (("exponent", "striker_velocity"), v, {"units": meta[k][0],
                                                  "long_name": meta[k][1]})
         for k, v in out.items()},
        coords={"exponent": ("exponent", exps, {"units": "1", "long_name": "contact exponent n"}),
                "striker_velocity": ("striker_velocity", vels,
                                     {"units": "m s-1", "long_name": "striker velocity"})},
    )
    ds["speed_error"] = (ds.V_dem / ds.V_theory - 1.0).assign_attrs(
        units="1", long_name="DEM speed / theory speed - 1")
    ds["support_dem"] = (ds.width5_dem / ds.width5_theory
                         * xr.DataArray([theory.solitary_width(a, n) / a for n in exps],
                                        dims="exponent")).assign_attrs(
        units="1", long_name="support L implied by the DEM 5 % width, particle diameters")
    ds["support_theory"] = xr.DataArray([theory.solitary_width(a, n) / a for n in exps],
                                        dims="exponent").assign_attrs(
        units="1", long_name="support L of Eq. 11, particle diameters")
    ds.attrs.update(study_attrs(results, hashes, "ch1 speed sweep"))
    ds.attrs.update({"a": a, "m": m, "probes": [pi_, pj], "reference_overlap": d_ref})
    return ds


# ----------------------------------------------------------------------------- Fig. 4(a)
def _overshoot(F: np.ndarray, F_f: float) -> float:
    return float(F.max() / F_f - 1.0)


def _shock_run(base: dict, eta: float, c_unit: float, probes: tuple[int, int],
               materials: dict[str, Material] | None) -> tuple[RunResult, str]:
    sc = copy.deepcopy(base)
    if eta > 0:
        sc["damping"] = {"dashpot": eta * c_unit}
    scene = build_scene(sc, materials)
    rec = Record(links=probes, bodies=(), fields=("contact_force",))
    return run(scene.system, scene.duration, rec, scene.numerics), scene.hash


def _half_rise(t: np.ndarray, F: np.ndarray, F_f: float) -> float:
    """First time [s] the force reaches F_f / 2 (linear interpolation)."""
    k = int(np.argmax(F > 0.5 * F_f))
    if k == 0:
        raise ValueError("the front does not reach the probe within the run")
    return float(t[k - 1] + (0.5 * F_f - F[k - 1]) * (t[k] - t[k - 1]) / (F[k] - F[k - 1]))


def shock(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Shock-like waves under a sustained load with the Eq. 14 dissipation.

    A piston pushes the chain at constant speed v_p. Behind the front the contacts
    settle at the Rankine-Hugoniot overlap ``d_f`` (:func:`granular.physics.theory.shock_overlap`),
    with tangent stiffness ``k_t``. The dashpot is given as ``eta = c / sqrt(m k_t)``.
    A wave is called *oscillatory* when the probe contact force overshoots the final
    force ``F_f = K d_f^n`` by more than ``overshoot_threshold`` (config), else
    *monotonic*. The DEM critical eta is located by bisection on that criterion and
    set beside the linear-tail estimate :func:`granular.physics.theory.shock_critical_damping`.

    Parameters
    ----------
    cfg : dict
        ``base`` (scene with a piston), ``probe`` (contact index), ``probe_upstream``
        (a second contact for the front speed), ``etas`` (figure
        curves), ``bisection`` {lo, hi, tol}, ``overshoot_threshold``.
    """
    base = cfg["base"]
    probe = int(cfg["probe"])
    thr = float(cfg["overshoot_threshold"])
    scene = build_scene(base, materials)
    k = chain_constants(scene)
    v_p = float(base["piston"]["velocity"])
    d_f = theory.shock_overlap(v_p, k["K"], k["m"], k["n"])
    D = theory.shock_speed(v_p, k["K"], k["m"], k["a"], k["n"])
    F_f = k["K"] * d_f ** k["n"]
    k_t = k["n"] * k["K"] * d_f ** (k["n"] - 1.0)
    c_unit = math.sqrt(k["m"] * k_t)
    etas = [float(e) for e in cfg["etas"]]
    tau = np.linspace(-10.0, 30.0, 801)  # time after the half-rise, in a/D units
    curves = np.full((len(etas), tau.size), np.nan)
    over = np.full(len(etas), np.nan)
    final = np.full(len(etas), np.nan)
    arrival = np.full(len(etas), np.nan)
    results, hashes = [], []
    probes = (int(cfg["probe_upstream"]), probe)
    d_dem = np.full(len(etas), np.nan)
    for i, eta in enumerate(progress(etas, "ch1 shock etas")):
        res, h = _shock_run(base, eta, c_unit, probes, materials)
        results.append(res)
        hashes.append(h)
        F = res.contact_force[:, 1]
        t_half = _half_rise(res.time, F, F_f)
        t_up = _half_rise(res.time, res.contact_force[:, 0], F_f)
        d_dem[i] = (probes[1] - probes[0]) * k["a"] / (t_half - t_up)
        curves[i] = np.interp(t_half + tau * k["a"] / D, res.time, F / F_f, right=np.nan)
        over[i] = _overshoot(F, F_f)
        final[i] = F[-1] / F_f
        arrival[i] = t_half
    # bisection for the DEM critical eta
    bis = cfg["bisection"]
    lo, hi, tol = float(bis["lo"]), float(bis["hi"]), float(bis["tol"])
    r_lo, h_lo = _shock_run(base, lo, c_unit, probes, materials)
    r_hi, h_hi = _shock_run(base, hi, c_unit, probes, materials)
    if not (_overshoot(r_lo.contact_force[:, 1], F_f) > thr >= _overshoot(
            r_hi.contact_force[:, 1], F_f)):
        raise SceneError("ch1.shock.bisection", f"[{lo}, {hi}] does not bracket the "
                                                "oscillatory-monotonic transition")
    results += [r_lo, r_hi]
    hashes += [h_lo, h_hi]
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        r, h = _shock_run(base, mid, c_unit, probes, materials)
        results.append(r)
        hashes.append(h)
        if _overshoot(r.contact_force[:, 1], F_f) > thr:
            lo = mid
        else:
            hi = mid
    eta_c_dem = 0.5 * (lo + hi)
    eta_c_theory = theory.shock_critical_damping(k["n"])
    ds = xr.Dataset(
        {
            "force_ratio": (("eta", "tau"), curves,
                            {"units": "1", "long_name": "probe contact force / F_f"}),
            "overshoot": ("eta", over, {"units": "1", "long_name": "max force / F_f - 1"}),
            "final_ratio": ("eta", final,
                            {"units": "1", "long_name": "probe force at the end / F_f"}),
            "arrival_time": ("eta", arrival,
                             {"units": "s", "long_name": "time the probe force reaches F_f/2"}),
            "shock_speed": ("eta", d_dem,
                            {"units": "m s-1",
                             "long_name": "DEM front speed between the two probe contacts"}),
        },
        coords={"eta": ("eta", etas, {"units": "1", "long_name": "dashpot ratio c/sqrt(m k_t)"}),
                "tau": ("tau", tau, {"units": "1",
                                     "long_name": "(t - t_half) D / a, particle transit times"})},
    )
    ds.attrs.update(study_attrs(results, hashes, "ch1 damped shock"))
    ds.attrs.update({
        "piston_velocity": v_p, "probe_contact": probe, "F_f": F_f, "d_f": d_f,
        "D_theory": D, "k_t": k_t, "c_unit": c_unit, "overshoot_threshold": thr,
        "eta_c_dem": eta_c_dem, "eta_c_dem_tol": tol, "eta_c_theory": eta_c_theory,
    })
    return ds
