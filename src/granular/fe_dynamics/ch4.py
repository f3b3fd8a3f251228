"""Chapter 4.1's hollow-cylinder chain as the text ran it, in plane-strain FE.

Zhang sec. 4.1.1.2: N aluminium 6061-T6 tubes (2R = l = 19.05 mm, R/t = 20 at the
baseline) in a row on a fixed rigid wall, struck by an impactor of mass M = (M/m) m,
elastic and frictionless throughout. Here the impactor is a tube of the same section
whose density is scaled to give M (as the pipeline's point-mass chain does, and as the
text sets M "by its density"); the text's impactor is a sphere, which a plane-strain
model cannot hold. Every body is a deformable half section (:mod:`.meshes`).

Measures (SPEC sec. 0): the particle force ``(F_left + F_right) / 2`` of particle
i = 1..N (contacts with the impactor, the neighbours, the wall), its maximum
``F_i,max`` and the mitigation ratio ``mu(i) = F_i,max / F_1,max``, each twice: on the
raw force (recorded every ``record_interval``, the contacts' own peaks tracked at every
step) and on the force low-passed at ``lowpass`` Hz (4th-order Butterworth, run
forward and backward, so no delay). A thin ring's contact force carries wall slaps of a
few microseconds whose raw peaks are several times the pulse's (benchmarks/
fe_convergence.md, two tubes at 0.5 m/s: raw 27 N, low-passed at 20 kHz 6.0 N); the
text's measures are of the pulse, so ``mu`` is reported on both and the cut-off with it.

``ring_dynamics=False`` replaces the FE bodies by the point-mass chain on the static
large-deformation calibration (:func:`granular.mechanics.cylinders.compress`, link and
wall readings, :mod:`granular.mechanics.calibrated`): the reduced model the pipeline
uses, on the same measures, for a side-by-side.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials

from .meshes import half_section
from .model import Body, Chain, Options, Striker, run

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["HCRun", "hc_chain", "hc_dataset", "lowpass", "sphere_striker"]


@dataclass
class HCRun:
    """One chain run and its measures.

    Attributes
    ----------
    t : ndarray, shape (n_rec,)
        Record times [s].
    particle_force, particle_force_lp : ndarray, shape (n_rec, N)
        Raw and low-passed particle forces of particles 1..N [N].
    contact_force : ndarray, shape (n_rec, N + 1)
        Contact forces: impactor-1, 1-2, ..., N-wall [N].
    f_max, f_max_lp : ndarray, shape (N,)
        Largest particle force, raw and low-passed [N].
    mu, mu_lp : ndarray, shape (N,)
        ``F_i,max / F_1,max``.
    t_max_lp : ndarray, shape (N,)
        Time of the low-passed maximum [s].
    contact_peak : ndarray, shape (N + 1,)
        Contact force peaks tracked at every step [N] (FE only; NaN otherwise).
    wall_time : float
        [s]
    info : dict
        Mesh, step, energy error, settings.
    """

    t: np.ndarray
    particle_force: np.ndarray
    particle_force_lp: np.ndarray
    contact_force: np.ndarray
    f_max: np.ndarray
    f_max_lp: np.ndarray
    mu: np.ndarray
    mu_lp: np.ndarray
    t_max_lp: np.ndarray
    contact_peak: np.ndarray
    wall_time: float
    info: dict = field(default_factory=dict)


def lowpass(t: np.ndarray, y: np.ndarray, fc: float) -> np.ndarray:
    """The measures' low-pass: 4th-order Butterworth at ``fc`` [Hz], forward and
    backward (no delay), the record padded with zeros before ``t[0]`` (the force is 0
    before the impact).

    Parameters
    ----------
    t : ndarray, shape (n_rec,)
        Uniform record times [s].
    y : ndarray, shape (n_rec, ...)
        Records [any unit].
    fc : float
        Cut-off [Hz], below half the record rate.
    """
    return _lowpass(t, y, fc)


def _lowpass(t: np.ndarray, y: np.ndarray, fc: float) -> np.ndarray:
    from scipy.signal import butter, sosfiltfilt

    fs = 1.0 / (t[1] - t[0])
    if not 0 < fc < 0.5 * fs:
        raise SceneError("lowpass", f"must be in (0, {0.5 * fs:.4g}) Hz (half the record "
                                    f"rate), got {fc!r}")
    # the force is 0 before the impact: pad with zeros so the filter has no edge there
    pad = int(3 * fs / fc)
    z = np.zeros((pad,) + y.shape[1:])
    out = sosfiltfilt(butter(4, fc, fs=fs, output="sos"), np.concatenate([z, y]), axis=0)
    return out[pad:]


def hc_chain(n: int = 20, velocity: float = 0.1, r_over_t: float = 20.0,
             mass_ratio: float = 1.0, material: Material | None = None, a: float = 0.01905,
             length: float = 0.01905, duration: float | None = None,
             h_contact: float = 2e-4, grading: float = 0.4, n_through: int = 2,
             ring_dynamics: bool = True, large_deformation: bool = True,
             guide: float | None = None, bulk_viscosity: bool = False,
             lowpass: float = 20e3, record_interval: float = 0.2e-6,
             striker: Striker | None = None, dt_factor: float = 1.0) -> HCRun:
    """Run Chapter 4.1's chain and return its particle forces and mitigation ratios.

    Parameters
    ----------
    n : int
        Number of tubes, 1 to 60 (the text: 20).
    velocity : float
        Impact speed [m/s], in (0, 20] (the text: 0.1, 0.5, 1, 10; yield at 19.8).
    r_over_t : float
        R/t, >= 1.5 (1: solid is not a tube here).
    mass_ratio : float
        M/m, in (0, 100].
    material : Material, optional
        The tubes' material; default ``al6061_ch4`` of ``config/materials.yaml``.
    a, length : float
        Outer diameter and length [m].
    duration : float, optional
        Simulated time [s]; default ``(n + 3) * 120 us`` (the pulse's transit at the
        baseline, about 100 us per tube at 0.1 m/s, and its passage).
    h_contact, grading, n_through : float, float, int
        Mesh (:func:`granular.fe_dynamics.meshes.half_section`).
    ring_dynamics : bool
        FE bodies (True) or the point-mass chain on the static calibration (False).
    large_deformation : bool
        Total-Lagrangian (True) or small-strain kinematics.
    guide : float, optional
        Lateral guide walls at ``s = +-guide`` [m] (e.g. 19.10e-3 / 2 for a 19.05 mm
        tube in a 19.10 mm box).
    bulk_viscosity : bool
        ABAQUS/Explicit's default bulk viscosity (b1 = 0.06, b2 = 1.2).
    lowpass : float
        Cut-off of the low-passed measures [Hz].
    record_interval : float
        Interval of the force records [s].
    striker : Striker, optional
        An external striker (e.g. :func:`sphere_striker`) in place of the impactor
        tube: the FE chain is then the N tubes alone and the striker's own mass and
        velocity are used (``mass_ratio`` and ``velocity`` only label the run). FE only.
    dt_factor : float
        FE step as a fraction of the stable step :attr:`Chain.dt`, in (0, 1] (a
        step-size check).
    """
    if isinstance(dt_factor, bool) or not (isinstance(dt_factor, (int, float))
                                           and 0.0 < dt_factor <= 1.0):
        raise SceneError("dt_factor", f"must be in (0, 1], got {dt_factor!r}")
    if striker is not None and not ring_dynamics:
        raise SceneError("striker", "an external striker is an FE impactor; the point-mass "
                                    "chain strikes with a tube")
    if not (isinstance(n, int) and 1 <= n <= 60):
        raise SceneError("n", f"must be an integer in [1, 60], got {n!r}")
    for key, val, lo, hi in (("velocity", velocity, 0.0, 20.0),
                             ("mass_ratio", mass_ratio, 0.0, 100.0)):
        if not (isinstance(val, (int, float)) and lo < val <= hi):
            raise SceneError(key, f"must be in ({lo:g}, {hi:g}], got {val!r}")
    if not (isinstance(r_over_t, (int, float)) and 1.5 <= r_over_t <= 100):
        raise SceneError("r_over_t", f"must be in [1.5, 100], got {r_over_t!r}")
    if material is None:
        material = load_materials()["al6061_ch4"]
    R = a / 2.0
    r_void = R - R / r_over_t
    dur = (n + 3) * 120e-6 if duration is None else float(duration)
    if not dur > 0:
        raise SceneError("duration", f"must be > 0 (s), got {duration!r}")
    heavy = Material("impactor", material.E, material.rho * mass_ratio, material.nu,
                     f"{material.name} with its density x {mass_ratio:g} (M/m)")
    t0 = _time.perf_counter()
    if ring_dynamics:
        mesh = half_section((R,), r_void, h_contact=h_contact, grading=grading,
                            n_through=n_through)
        bodies = [] if striker is not None else [
            Body(mesh, (heavy,), velocity=float(velocity), label="impactor")]
        bodies += [Body(mesh, (material,), label=f"tube {i + 1}") for i in range(n)]
        o = Options(length=length, large_deformation=large_deformation, guide=guide,
                    bulk_viscosity=bulk_viscosity, wall=True)
        ch = Chain.build(bodies, o, striker=striker)
        n_rec = max(2, int(round(dur / record_interval)))
        r = run(ch, dur, n_records=n_rec, dt=dt_factor * ch.dt)
        t = r.t
        if striker is None:
            F = np.column_stack([r.interface_force, r.wall_force[:, 0]])
            peaks = np.concatenate([r.peak_interface, r.peak_wall[:1]])
        else:
            # walls: the fixed right wall first, then the striker (model.Chain.build)
            F = np.column_stack([r.wall_force[:, 1], r.interface_force, r.wall_force[:, 0]])
            peaks = np.concatenate([r.peak_wall[1:2], r.peak_interface, r.peak_wall[:1]])
        info = {**r.info, "dt": r.dt, "steps": r.steps, "energy_error": r.energy_error,
                "ns_per_element_step": r.ns_per_element_step,
                "tube_mass": ch.body_mass(len(bodies) - 1),
                "impactor_mass": striker.mass if striker is not None else ch.body_mass(0),
                "safety": o.safety, "transit_time_min": ch.transit,
                "impactor": "striker" if striker is not None else "tube",
                "striker_patch": striker.patch if striker is not None else None}
    else:
        t, F, info = _point_masses(n, velocity, r_over_t, mass_ratio, material, a, length,
                                   dur, record_interval)
        peaks = np.full(n + 1, np.nan)
    pf = 0.5 * (F[:, :-1] + F[:, 1:])
    lp = _lowpass(t, pf, lowpass)
    fmax = pf.max(axis=0)
    fmax_lp = lp.max(axis=0)
    info.update({"n": n, "velocity": velocity, "r_over_t": r_over_t,
                 "mass_ratio": mass_ratio, "ring_dynamics": ring_dynamics,
                 "large_deformation": large_deformation, "guide": guide,
                 "bulk_viscosity": bulk_viscosity, "lowpass": lowpass,
                 "duration": dur, "h_contact": h_contact, "grading": grading,
                 "n_through": n_through})
    return HCRun(t=t, particle_force=pf, particle_force_lp=lp, contact_force=F,
                 f_max=fmax, f_max_lp=fmax_lp, mu=fmax / fmax[0], mu_lp=fmax_lp / fmax_lp[0],
                 t_max_lp=t[np.argmax(lp, axis=0)], contact_peak=peaks,
                 wall_time=_time.perf_counter() - t0, info=info)


def _point_masses(n: int, velocity: float, r_over_t: float, mass_ratio: float,
                  material: Material, a: float, length: float, dur: float, dt_rec: float
                  ) -> tuple[np.ndarray, np.ndarray, dict]:
    """The point-mass chain on the static calibration: impactor, n tubes, wall."""
    from scipy.integrate import solve_ivp
    from scipy.interpolate import PchipInterpolator

    from granular.mechanics.cylinders import compress, tube

    sec = tube(material, a, length, r_over_t)
    cur = compress(sec, np.geomspace(1e-9, 0.05 * a / 2 * max(1.0, velocity), 48),
                   nonlinear=True, stresses=False, grading=0.3)
    w = np.r_[0.0, cur.w]
    f = np.r_[0.0, cur.force]
    link = PchipInterpolator(2.0 * w, f, extrapolate=True)  # centre-to-centre approach
    wall = PchipInterpolator(w, f, extrapolate=True)
    m = material.rho * math.pi * ((a / 2) ** 2 - sec.r_void**2) * length
    mass = np.r_[mass_ratio * m, np.full(n, m)]

    def forces(x):
        d = x[:-1] - x[1:]
        Fl = np.where(d > 0, link(np.maximum(d, 0.0)), 0.0)
        Fw = wall(x[-1]) if x[-1] > 0 else 0.0
        return Fl, Fw

    def rhs(_t, y):
        x, v = y[:n + 1], y[n + 1:]
        Fl, Fw = forces(x)
        acc = np.zeros(n + 1)
        acc[:-1] -= Fl
        acc[1:] += Fl
        acc[-1] -= Fw
        return np.r_[v, acc / mass]

    y0 = np.zeros(2 * (n + 1))
    y0[n + 1] = velocity
    t = np.arange(0.0, dur, dt_rec)
    sol = solve_ivp(rhs, (0.0, t[-1]), y0, method="DOP853", t_eval=t, rtol=1e-9,
                    atol=1e-15, max_step=dt_rec * 5)
    F = np.empty((t.size, n + 1))
    for k in range(t.size):
        Fl, Fw = forces(sol.y[:n + 1, k])
        F[k, :n] = Fl
        F[k, n] = Fw
    return t, F, {"tube_mass": m, "impactor_mass": mass[0], "calibration_points": w.size}


def hc_dataset(res: HCRun) -> xr.Dataset:
    """The run as an xarray Dataset (CF-style ``units`` and ``long_name`` on every
    variable and coordinate; the settings, mesh, step and energy error as attributes).

    Dimensions: ``time`` (records), ``particle`` (1..N), ``contact`` (0..N: contact k
    joins body k and k + 1, body 0 the impactor, body N + 1 the wall).
    """
    import xarray as xr

    n = res.f_max.size
    coords = {
        "time": ("time", res.t, {"units": "s", "long_name": "time since impact"}),
        "particle": ("particle", np.arange(1, n + 1),
                     {"units": "1", "long_name": "particle number from the impactor"}),
        "contact": ("contact", np.arange(n + 1),
                    {"units": "1", "long_name": "contact k between body k and k + 1 "
                                                "(0 the impactor, N + 1 the wall)"}),
    }
    fc = res.info["lowpass"]

    def var(dims, data, units, long_name):
        return (dims, np.asarray(data), {"units": units, "long_name": long_name})

    data = {
        "particle_force": var(("time", "particle"), res.particle_force, "N",
                              "particle force (F_left + F_right) / 2, raw"),
        "particle_force_lp": var(("time", "particle"), res.particle_force_lp, "N",
                                 f"particle force low-passed at {fc:g} Hz"),
        "contact_force": var(("time", "contact"), res.contact_force, "N",
                             "contact force, raw"),
        "contact_peak": var(("contact",), res.contact_peak, "N",
                            "contact force peak tracked at every step (NaN: point "
                            "masses)"),
        "f_max": var(("particle",), res.f_max, "N", "largest raw particle force"),
        "f_max_lp": var(("particle",), res.f_max_lp, "N",
                        f"largest particle force low-passed at {fc:g} Hz"),
        "mu": var(("particle",), res.mu, "1", "force mitigation ratio F_i,max / F_1,max, "
                                               "raw"),
        "mu_lp": var(("particle",), res.mu_lp, "1",
                     f"force mitigation ratio, low-passed at {fc:g} Hz"),
        "t_max_lp": var(("particle",), res.t_max_lp, "s",
                        "time of the low-passed particle force maximum"),
    }
    attrs = {"title": "Chapter 4.1 hollow-cylinder chain, plane-strain FE "
                      "(granular.fe_dynamics)",
             "wall_time_s": float(res.wall_time)}
    for k, v in res.info.items():
        attrs[k] = "none" if v is None else (int(v) if isinstance(v, bool) else v)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def sphere_striker(sphere: Material, diameter: float, tube: Material, r_tube: float,
                   mass: float, velocity: float, model: str = "equivalent",
                   patch: float | None = None, points: int = 160) -> Striker:
    """A sphere striking the first tube's side, as an external :class:`Striker` of a
    plane-strain chain.

    Its law is the *local* Hertz indentation of the sphere into a cylinder of the
    tube's outer radius (:func:`granular.laws.contact.hertz_sphere_cylinder`; the FE
    body resolves the ring's own compression below it, which the point-mass route adds
    in series), tabulated piecewise linear on a geometric grid up to three times the
    approach at which the sphere would stop on a rigid Hertz contact; the last slope
    continues. Plane strain spreads its force uniformly over the tube's length, where the
    3D sphere loads one point of it; the patch over which it is spread across the
    section is by default the Hertz contact radius at that approach.

    Parameters
    ----------
    sphere, tube : Material
        Elastic constants (the sphere's density does not enter: ``mass`` does).
    diameter : float
        Sphere diameter [m].
    r_tube : float
        Tube outer radius [m].
    mass, velocity : float
        Striker mass [kg] and impact speed [m/s].
    model : {"equivalent", "elliptical"}
        Hertz form.
    patch : float, optional
        Half-width of the loaded patch [m]; it must cover one contact segment of the
        mesh, so a coarse mesh needs more than a slow impact's contact radius.
    points : int
        Points of the tabulated law.
    """
    from granular.laws.contact import hertz_sphere_cylinder

    rs = 0.5 * float(diameter)
    K = float(hertz_sphere_cylinder(sphere, rs, tube, r_tube, model=model).params[0])
    # the approach at which the whole kinetic energy is in a Hertz contact on a rigid
    # body: an upper bound of the run's (the tube yields)
    d_stop = (1.25 * mass * velocity**2 / K) ** 0.4
    d = np.r_[0.0, np.geomspace(1e-4 * d_stop, 3.0 * d_stop, points - 1)]
    r1 = rs * r_tube / (rs + r_tube)
    if patch is None:
        patch = math.sqrt(math.sqrt(r1 * rs) * d_stop)
    return Striker(mass=float(mass), velocity=float(velocity), approach=tuple(d),
                   force=tuple(K * d**1.5), patch=float(patch))
