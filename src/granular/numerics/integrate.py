"""Running a :class:`~granular.core.system.System`: time step, checks, and the two integrators.

``run`` is the production path (numba velocity Verlet, :mod:`granular.numerics.kernel`),
integrated in chunks of about :data:`CHUNK_SECONDS` of wall time so that interrupts
and progress reports come promptly. :func:`granular.numerics.reference.run_reference`
integrates the same right-hand side with scipy's solvers for tests and the numerics
study; :mod:`granular.numerics.batch` runs many independent chains in one call.

Time step
---------
The step comes from the scene. Every link's largest possible approach is bounded by
the energy available to it (initial kinetic + elastic energy, plus ``2 m v^2`` per
moving kinematic body, ``m`` the largest mobile mass: for a piston this bound is 1.9
times the Rankine-Hugoniot overlap of :func:`granular.physics.theory.shock_overlap`, and the
undamped shock of Chapter 1 reaches 1.74 times it), plus twice the static approach
under all external forces. The tangent stiffness ``n K d^(n-1)`` there bounds the
largest eigenfrequency through Gershgorin's theorem,
``w_max^2 <= max_i (2/m_i) sum_l k_l``, and the Verlet stability limit is
``dt_crit = 2 / w_max``. The step is ``dt_crit / safety``. For n < 1 the tangent
stiffness grows without bound at first touch; it is taken at 1 % of the bound
overlap and the energy check below is the guard.

Checks (a run that fails either is refused and nothing is returned)
---------------------------------------------------------------------
* stability margin: ``dt_crit / dt`` recomputed a posteriori from the largest approach
  each link actually reached must be >= ``min_stability_margin``;
* energy: ``max_t |E(t) - E(0)|`` with ``E = KE + PE + W_dissipated - W_input``, over
  the dynamic energy ``max_t [KE + |PE - PE(0)|] + max_t |W_input|``, must be <=
  ``energy_tolerance``. A run whose step came from ``safety`` and misses it is
  repeated with the step its error asks for (``Numerics.refinements``).

Bounds (checked before any step, by :func:`run_bounds`; ``granular check`` applies the
same ones with the same messages): the step count (``max_steps``), the work in
body-steps (``max_work``) and the memory of the records (``max_record_bytes``).

Validity of the laws (checked after the kernel on each link's largest approach): a
link beyond the range its law holds for (:func:`validity_limits`) is recorded and
warned about; a link whose approach reaches its size (the bodies passed through each
other) makes the run refused.
"""

from __future__ import annotations

import logging
import math
import time as _time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from granular.base.errors import RunRefused, SceneError
from granular.core.results import RunResult
from granular.core.settings import BODY_STEP_SECONDS, Numerics, Record
from granular.core.system import Links, System
from granular.numerics import kernel

__all__ = ["beyond_range", "check_interval", "choose_dt", "run", "run_bounds",
           "run_checked", "validity_limits", "refuse_pass_through", "warn_validity",
           "RunBounds",
           "stability_limit", "estimated_seconds",
           "energy_errors", "CHUNK_SECONDS"]

LOGGER = logging.getLogger("granular.run")

#: Wall time [s] that one kernel call (a chunk of steps) aims at: an interrupt, a
#: signal handler or a progress report takes effect between chunks.
CHUNK_SECONDS = 0.2
_FIRST_CHUNK = 4096  # steps of the first chunk, before the kernel's speed is known
# ... and at most this many body-steps in it (about 16 ms at the measured cost): a
# chain of 10^6 bodies takes 15 ms a step, and 4096 of its steps would hold a signal
# back for a minute
_FIRST_CHUNK_WORK = 2**20


def _energy_available(s: System, links: Links | None = None) -> float:
    """Initial kinetic + stored energy, plus ``2 m v^2`` per moving kinematic body
    (``m`` the largest mobile mass) [J]. ``links``: ``s.links()`` if already built."""
    mob = s.mobile
    e = 0.5 * float(np.sum(s.mass[mob] * s.v0[mob] ** 2))
    e += float(np.sum(kernel.eval_links(s.u0, s.links() if links is None else links)[2]))
    if np.any(~mob) and np.any(mob):
        mref = float(np.max(s.mass[mob]))
        e += float(np.sum(2.0 * mref * s.v0[~mob] ** 2))
    return e


def stability_limit(s: System, d: np.ndarray, soft_floor: bool = True,
                    inv_mass: np.ndarray | None = None, state: np.ndarray | None = None,
                    links: Links | None = None) -> float:
    """Verlet limit ``2/w_max`` [s] with the links' time-step stiffnesses at approaches
    ``d`` (L,).

    See :func:`granular.numerics.kernel.stability_dt`; with a dashpot the limit is
    ``2 / (w_max + lam_c)``, ``lam_c = max_i inv_mass_i sum_l 2 c_l``. ``links``: the
    link arrays if already built (with their own state, or ``state`` if given).
    """
    inv_m = s.inv_mass if inv_mass is None else inv_mass
    if links is None:
        links = s.links(state)
    elif state is not None:
        links = links._replace(S=state)
    dt = kernel.stability_dt(links, np.asarray(d, dtype=np.float64), inv_m, soft_floor)
    if s.dashpot is not None:
        cl = np.bincount(s.left, 2.0 * s.dashpot, s.n_bodies) + np.bincount(
            s.right, 2.0 * s.dashpot, s.n_bodies)
        lam_c = float(np.max(cl * inv_m))
        if lam_c > 0:
            # a damped oscillator stays stable for dt (w + lam_c) < 2 (conservative
            # combination of the elastic and the viscous bound)
            w = 2.0 / dt if math.isfinite(dt) else 0.0
            dt = 2.0 / (w + lam_c)
    return dt


def choose_dt(s: System, duration: float, numerics: Numerics,
              inv_mass: np.ndarray | None = None, links: Links | None = None
              ) -> tuple[float, float]:
    """Time step [s] and its a-priori stability limit [s] for a scene (``links``:
    ``s.links()`` if already built)."""
    # largest approach each link could reach if all the energy went into it, plus twice
    # the static approach under all external forces at once (gravity, precompression:
    # work they do as the chain moves is not in the initial energy)
    f_tot = float(np.sum(np.abs(s.f_ext[s.mobile]))) if s.f_ext is not None else 0.0
    if links is None:
        links = s.links()
    bound = kernel.approach_bound(links, s.u0, _energy_available(s, links), f_tot)
    dt_crit = stability_limit(s, bound, inv_mass=inv_mass, links=links)
    dt_crit /= float(np.max(np.abs(numerics.substeps())))
    if numerics.dt is not None:
        dt = float(numerics.dt)
    else:
        dt = dt_crit / numerics.safety
        if not math.isfinite(dt):
            dt = duration / 1000.0
    dt = min(dt, duration / 10.0)
    if not (math.isfinite(dt) and dt > 0.0):
        raise RunRefused(f"the time step underflows to {dt:.3g} s (stability limit "
                         f"{dt_crit:.3g} s): the scene's energy or stiffness is beyond double "
                         "precision; check striker.velocity or piston.velocity, "
                         "precompression and the contact laws")
    return dt, dt_crit


def check_interval(record: Record, dt: float) -> None:
    """Refuse a record interval shorter than the time step (samples are whole steps, so
    it would record every step without saying so)."""
    interval = record.interval
    if interval is not None and interval < dt:
        raise SceneError("record.interval", f"{interval:.3g} s is shorter than the time step "
                                            f"{dt:.3g} s; give at least the time step, or "
                                            "leave it out to record every step")


@dataclass(frozen=True)
class RunBounds:
    """What a run will take, from :func:`run_bounds`.

    Attributes
    ----------
    nsteps : int
        Steps.
    work : float
        Steps times bodies [body-steps].
    record_bytes : float
        Memory of the recorded time series [bytes].
    seconds : float
        Estimated kernel time [s] (:func:`estimated_seconds`).
    """

    nsteps: int
    work: float
    record_bytes: float
    seconds: float


def estimated_seconds(work: float) -> float:
    """Kernel time [s] of ``work`` body-steps at the cost measured on the project's
    machine (:data:`granular.core.settings.BODY_STEP_SECONDS`)."""
    return float(work) * BODY_STEP_SECONDS


def _duration_text(seconds: float) -> str:
    """A wall time in the unit that reads best (``0.2 s``, ``14 min``, ``3.5 days``)."""
    if not math.isfinite(seconds):
        return "forever"
    for unit, size in (("years", 365.25 * 86400.0), ("days", 86400.0), ("h", 3600.0),
                       ("min", 60.0)):
        if seconds >= 2.0 * size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.2g} s"


def _steps_needed(duration: float, dt: float) -> float:
    """Steps of ``dt`` in ``duration`` (a float: it may be beyond any integer)."""
    return math.ceil(duration / dt - 1e-9) if duration / dt < 1e300 else math.inf


def run_bounds(s: System, duration: float, record: Record, numerics: Numerics,
               dt: float) -> RunBounds:
    """Check a run at step ``dt`` [s] against the bounds of ``numerics`` before it
    starts: its steps (``max_steps``), its work in body-steps (``max_work``) and the
    memory of its records (``max_record_bytes``). ``granular check`` calls this too,
    so it refuses what ``granular run`` refuses, with the same message.

    Raises
    ------
    RunRefused
        A bound is exceeded; the message names it and what to change.
    """
    steps_f = _steps_needed(duration, dt)
    if not steps_f <= numerics.max_steps:
        raise RunRefused(f"the run needs {steps_f:.3g} steps of {dt:.3e} s, above "
                         f"numerics.max_steps {numerics.max_steps:.3g}: shorten the "
                         "duration or check the contact stiffness and masses")
    nsteps = max(1, int(steps_f))
    work = float(nsteps) * s.n_bodies
    if work > numerics.max_work:
        raise RunRefused(f"the run is {work:.3g} body-steps ({nsteps:.3g} steps of "
                         f"{s.n_bodies:.3g} bodies, about "
                         f"{_duration_text(estimated_seconds(work))} at "
                         f"{BODY_STEP_SECONDS * 1e9:.3g} ns a body-step measured on the "
                         f"project's machine), above numerics.max_work "
                         f"{numerics.max_work:.3g}: shorten the duration or use fewer "
                         "particles, or raise numerics.max_work in the scene")
    dt_run = duration / nsteps
    every = 1 if record.interval is None else int(min(max(1.0, round(record.interval / dt_run)),
                                                      nsteps))
    nrec = nsteps // every + 1
    n_links = s.n_links if record.links is None else len(record.links)
    n_bodies = s.n_bodies if record.bodies is None else len(record.bodies)
    width = ((n_links if "contact_force" in record.fields else 0)
             + n_bodies * (int("velocity" in record.fields)
                           + int("displacement" in record.fields)) + 1)
    nbytes = 8.0 * nrec * width
    if nbytes > numerics.max_record_bytes:
        raise RunRefused(f"the recorded time series would take {nbytes / 2**30:.1f} "
                         f"GiB ({nrec:.3g} samples x {width:.3g} columns), above "
                         f"numerics.max_record_bytes: raise record.interval or record fewer "
                         "particles and contacts")
    return RunBounds(nsteps, work, nbytes, estimated_seconds(work))


def _index(sel, size: int) -> np.ndarray:
    if sel is None:
        return np.arange(size, dtype=np.int64)
    return np.asarray(sel, dtype=np.int64).reshape(-1)


Progress = Callable[[int, int], None]


def run(s: System, duration: float, record: Record | None = None,
        numerics: Numerics | None = None, check: bool = True,
        progress: Progress | None = None) -> RunResult:
    """Integrate ``s`` for ``duration`` seconds with velocity Verlet.

    Parameters
    ----------
    s : System
    duration : float
        Simulated time [s], > 0.
    record : Record, optional
        What to store (default: force and velocity of everything, every step).
    numerics : Numerics, optional
    check : bool
        Refuse (raise :class:`~granular.base.errors.RunRefused`) a run whose stability
        margin or energy error is out of bounds. Only tests of the checks turn it off.
    progress : callable, optional
        ``progress(steps_done, steps_total)``, called between chunks of about
        :data:`CHUNK_SECONDS` of kernel time (an exception it raises stops the run).
        KeyboardInterrupt and signal handlers take effect between chunks too.

    Returns
    -------
    RunResult
    """
    return run_checked(s, duration, record, numerics, check, progress)


def run_checked(s: System, duration: float, record: Record | None = None,
                numerics: Numerics | None = None, check: bool = True,
                progress: Progress | None = None,
                members: tuple[np.ndarray, np.ndarray, int] | None = None,
                member_names: list[str] | None = None) -> RunResult:
    """:func:`run`, for a single chain or (``members``) a batch of independent chains
    whose energy balance is checked member by member (see
    :func:`granular.numerics.batch.run_batch`)."""
    record = record or Record()
    numerics = numerics or Numerics()
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"duration must be finite and > 0 s, got {duration!r}")
    if numerics.order != 2 and s.dissipative:
        raise ValueError("numerics.order 4 needs a conservative system (no friction, "
                         "damping, dashpot or state-carrying link): its negative substep "
                         "would run them backwards")
    inv_m = s.inv_mass
    links = s.links()  # built once per call: every step below reads the same arrays
    dt, dt_crit0 = choose_dt(s, duration, numerics, inv_m, links)
    check_interval(record, dt)
    res = _integrate(s, duration, record, numerics, dt, dt_crit0, inv_m, progress, members,
                     links)
    refined = 0
    first_error = res.energy_error
    while (check and numerics.dt is None and refined < numerics.refinements
           and res.stability_margin >= numerics.min_stability_margin
           and math.isfinite(res.energy_error)
           and res.energy_error > numerics.energy_tolerance):
        # Verlet's energy error scales as dt^2: take the step the measured error asks for
        dt = res.dt * min(0.5, 0.8 * math.sqrt(numerics.energy_tolerance / res.energy_error))
        res = _integrate(s, duration, record, numerics, dt, dt_crit0, inv_m, progress,
                         members, links)
        refined += 1
    res.refinements = refined
    if check:
        # bodies that passed through each other first: the energy and stability
        # figures of such a run would describe a chain that cannot exist
        refuse_pass_through(res, members, member_names)
        if not math.isfinite(res.energy_error) or res.energy_error > numerics.energy_tolerance:
            where = ""
            if members is not None and res.member_energy_error is not None:
                bad = np.flatnonzero(~(res.member_energy_error <= numerics.energy_tolerance))
                names = member_names or [str(i) for i in range(members[2])]
                where = (f" in batch member(s) {', '.join(names[i] for i in bad[:5])}"
                         + (" ..." if bad.size > 5 else ""))
            advice = "raise numerics.safety or lower numerics.dt"
            if refined and math.isfinite(res.energy_error) and not (
                    res.energy_error < 0.5 * first_error):
                # a smaller step did not lower the error: it is round-off, not the step
                advice = ("the error did not fall with the step (it was "
                          f"{first_error:.2e} at the first step): it is the round-off of "
                          "the stored energy, large against the dynamic energy (e.g. a "
                          "static precompression far above the motion); a smaller step "
                          "will not help, a larger motion or a smaller static load will")
            raise RunRefused(
                f"relative energy error {res.energy_error:.2e}{where} exceeds "
                f"energy_tolerance {numerics.energy_tolerance:.1e} (dt = {res.dt:.3e} s "
                f"after {refined} refinements, stability margin "
                f"{res.stability_margin:.1f}); {advice}")
        if res.stability_margin < numerics.min_stability_margin:
            raise RunRefused(
                f"stability margin dt_crit/dt = {res.stability_margin:.2f} is below "
                f"min_stability_margin {numerics.min_stability_margin} (dt = {res.dt:.3e} "
                f"s, dt_crit = {res.dt_crit:.3e} s); raise numerics.safety or lower "
                f"numerics.dt")
    warn_validity(res, members, member_names)
    return res


def _flags(s: System, nsteps: int) -> kernel.Flags:
    n_runs = int(np.count_nonzero(np.diff(s.kind))) + 1 if s.n_links else 0
    return kernel.Flags(s.f_ext is not None, s.friction_acc is not None,
                        s.onsite_rate is not None, s.dashpot is not None, s.stateful,
                        kernel.link_layout(s.left, s.right, s.kind, s.n_bodies),
                        n_runs > kernel.MAX_SEGMENTS)


def _bodies(s: System, inv_m: np.ndarray) -> kernel.Bodies:
    z = np.zeros(s.n_bodies)
    return kernel.Bodies(np.where(np.isfinite(s.mass), s.mass, 0.0), inv_m,
                         s.f_ext if s.f_ext is not None else z,
                         s.friction_acc if s.friction_acc is not None else z,
                         s.onsite_rate if s.onsite_rate is not None else z)


def energy_errors(E: np.ndarray) -> np.ndarray:
    """Relative energy error of each member from energy samples ``E`` (C, M, 5).

    ``max_t |E(t) - E(0)|`` with ``E = KE + PE + W_dissipated - W_input``, over the
    dynamic energy ``max_t [KE + |PE - PE(0)|] + max_t |W_input|``: static stored energy
    (precompression, gravity) would dilute the error by the ratio of static to impact
    energy. Returns shape (M,).
    """
    total = E[..., 1] + E[..., 2] + E[..., 3] - E[..., 4]
    scale = (np.max(E[..., 1] + np.abs(E[..., 2] - E[0, :, 2]), axis=0)
             + np.max(np.abs(E[..., 4]), axis=0))
    err = np.max(np.abs(total - total[0]), axis=0)
    return np.divide(err, scale, out=np.zeros_like(err), where=scale > 0)


def _integrate(s: System, duration: float, record: Record, numerics: Numerics, dt: float,
               dt_crit0: float, inv_m: np.ndarray, progress: Progress | None = None,
               members: tuple[np.ndarray, np.ndarray, int] | None = None,
               link_arrays: Links | None = None) -> RunResult:
    """One kernel run at step ``dt`` (rounded to fit ``duration``), without the checks.

    ``members``: (member of each body int64[B], member of each link int64[L], M) for a
    batch of independent chains, whose energies are then balanced member by member.
    ``link_arrays``: ``s.links()`` if already built (the run starts from a copy of
    ``S0``).
    """
    if members is None:
        members = (np.zeros(s.n_bodies, dtype=np.int64), np.zeros(s.n_links, dtype=np.int64),
                   1)
    member_b, member_l, M = members
    subs = numerics.substeps()
    nsteps = run_bounds(s, duration, record, numerics, dt).nsteps
    dt = duration / nsteps
    every = 1 if record.interval is None else int(min(max(1.0, round(record.interval / dt)),
                                                      nsteps))
    chk = max(1, nsteps // max(1, numerics.energy_samples - 1))
    links = _index(record.links, s.n_links)
    bodies = _index(record.bodies, s.n_bodies)
    nrec = nsteps // every + 1
    nchk = nsteps // chk + 1
    rec_F = "contact_force" in record.fields
    rec_v = "velocity" in record.fields
    rec_u = "displacement" in record.fields
    Rc = kernel.Rec(every, links, bodies, rec_F, rec_v, rec_u,
                    np.zeros((nrec, links.size) if rec_F else (0, 0)),
                    np.zeros((nrec, bodies.size) if rec_v else (0, 0)),
                    np.zeros((nrec, bodies.size) if rec_u else (0, 0)),
                    np.zeros(nrec), chk, np.zeros((nchk + 1, M, 5)), member_b, member_l)
    Lk = s.links() if link_arrays is None else link_arrays._replace(S=s.S0.copy())
    Pk = kernel.Peaks(links, bodies, np.zeros(links.size), np.zeros(links.size),
                      np.zeros(bodies.size), np.zeros(bodies.size),
                      np.full(s.n_links, -np.inf), np.zeros(s.n_bodies),
                      s.left[links], s.right[links], Lk.gap_eff[links])
    nb_, nl = s.n_bodies, s.n_links
    W = kernel.Work(np.zeros(nl), np.zeros(nb_), np.zeros(nb_), np.zeros(links.size),
                    np.zeros(links.size), np.zeros(bodies.size), np.zeros(bodies.size),
                    np.zeros((M, 4)), np.zeros(nb_), np.zeros(M), np.zeros(M), np.zeros(M),
                    np.zeros(2, dtype=np.int64))
    u = s.u0.copy()
    v = s.v0.copy()
    B = _bodies(s, inv_m)
    Fl = _flags(s, nsteps)
    kin = np.flatnonzero(inv_m == 0.0).astype(np.int64)
    t0 = _time.perf_counter()
    kernel.start(u, v, B, Lk, Fl, kin, Rc, Pk, W)
    done = 0
    chunk = min(nsteps, _FIRST_CHUNK, max(1, _FIRST_CHUNK_WORK // max(1, s.n_bodies)))
    status = 0
    while done < nsteps:
        upto = min(nsteps, done + chunk)
        tc = _time.perf_counter()
        status, step = kernel.advance(u, v, B, Lk, Fl, dt, subs, kin, done, upto, Rc, Pk, W)
        el = _time.perf_counter() - tc
        if status != 0:
            raise RunRefused(f"state became non-finite at step {step} of {nsteps} "
                             f"(dt = {dt:.3e} s): the run is unstable")
        # size the next chunk to the measured speed (at most 8x the last one; a single
        # step when one step already takes longer than a chunk should)
        chunk = int(max(1, min(8 * chunk, CHUNK_SECONDS * (upto - done) / max(el, 1e-9))))
        done = upto
        if progress is not None and done < nsteps:
            progress(done, nsteps)
    kernel.finish(Pk, W, nsteps * dt)
    wall = _time.perf_counter() - t0
    # final energy sample (the last check may fall before the end)
    c = int(W.cnt[1])
    if nsteps % chk != 0:
        kernel._sample_energy(c, nsteps * dt, u, v, B, Lk, Fl.use_ext, Rc, W)
        c += 1
    member_E = Rc.out_E[:c]
    member_err = energy_errors(member_E)
    energy_error = float(np.max(member_err))
    out_E = member_E.sum(axis=1)
    out_E[:, 0] = member_E[:, 0, 0]
    dmax = Pk.dmax
    # links that never closed carry no stiffness during the run
    dt_crit = stability_limit(s, np.maximum(dmax, 0.0), soft_floor=False, inv_mass=inv_m,
                              links=Lk) / float(np.max(np.abs(subs)))
    if kernel.any_softening(Lk):
        # softening laws are stiffest at first touch: keep the a-priori floor
        dt_crit = min(dt_crit, dt_crit0)
    return RunResult(
        system=s, time=Rc.out_t, links=links, bodies=bodies,
        contact_force=Rc.out_F if rec_F else None, velocity=Rc.out_v if rec_v else None,
        displacement=Rc.out_u if rec_u else None,
        peak_force=Pk.F, peak_force_time=Pk.F_t, peak_velocity=Pk.V,
        peak_velocity_time=Pk.V_t, energy=out_E, u=u, v=v, impulse=Pk.impulse, dmax=dmax,
        state=Lk.S, dt=dt, dt_crit=dt_crit, stability_margin=dt_crit / dt,
        energy_error=energy_error, nsteps=nsteps, wall_time=wall, numerics=numerics,
        member_energy=member_E, member_energy_error=member_err,
        beyond_range=beyond_range(dmax, Lk), link_arrays=Lk,
        validity_limit=validity_limits(s, Lk))


def validity_limits(s: System, links: Links) -> np.ndarray:
    """Largest approach [m] each link's law holds for, shape (L,): the smaller of its
    calibrated range (``LawKind.valid_approach``, one numba pass) and its small-strain
    limit (``valid_strain`` times the link's size, :meth:`System.size_limits`)."""
    return np.minimum(kernel.valid_approaches(links), s.size_limits())


def _link_names(s: System, idx: np.ndarray, member_l: np.ndarray | None,
                member_names: list[str] | None) -> str:
    """``contact 3 (p3-p4)``, or with the batch member named, for messages."""
    out = []
    for l in idx:
        where = ""
        if member_l is not None:
            m = int(member_l[l])
            where = f" of batch member {member_names[m] if member_names else m}"
        out.append(f"link {int(l)} ({s.link_label[int(l)]}){where}")
    return ", ".join(out)


def refuse_pass_through(res: RunResult,
                        members: tuple[np.ndarray, np.ndarray, int] | None = None,
                        member_names: list[str] | None = None) -> None:
    """Refuse a run in which a link's largest approach reached its size
    (``System.pass_through_limits``): the bodies' centres met, they passed through each
    other, whatever the law said (a zero-stiffness law under load, an impact far beyond
    any contact law).

    Raises
    ------
    RunRefused
        Naming the worst link, its approach, its size and what its law holds to.
    """
    s = res.system
    dmax = res.dmax
    member_l = None if members is None else members[1]
    through = np.flatnonzero(dmax >= s.pass_through_limits())
    if through.size:
        w = through[np.argmax(dmax[through] / s.link_size[through])]
        kind = registry_name(s, int(w))
        raise RunRefused(
            f"the bodies of {_link_names(s, np.array([w]), member_l, member_names)} passed "
            f"through each other: its approach reached {dmax[w]:.3g} m, "
            f"{100 * dmax[w] / s.link_size[w]:.0f} % of the link's size {s.link_size[w]:.3g} m "
            f"({through.size} link(s) in all); its {kind} law holds to "
            f"{res.validity_limit[w]:.3g} m. The impact is far beyond what the contact "
            "laws describe: lower the striker or piston velocity, or give a stiffer law")


def warn_validity(res: RunResult,
                  members: tuple[np.ndarray, np.ndarray, int] | None = None,
                  member_names: list[str] | None = None) -> None:
    """Warn (on :data:`LOGGER`, one message) about the links whose largest approach went
    beyond the range their law holds for (``res.validity_limit``); the datasets record
    their count and the worst ratio."""
    s = res.system
    dmax = res.dmax
    member_l = None if members is None else members[1]
    out = res.beyond_validity
    if out.size:
        ratio = dmax[out] / res.validity_limit[out]
        w = out[np.argmax(ratio)]
        kind = registry_name(s, int(w))
        why = _validity_reason(kind)
        LOGGER.warning("%d link(s) beyond the range their law holds for; worst %s: approach "
                       "%.3g m, %.3g times its %s law's limit %.3g m (%s)", out.size,
                       _link_names(s, np.array([w]), member_l, member_names),
                       dmax[w], float(ratio.max()), kind, res.validity_limit[w], why)


def registry_name(s: System, link: int) -> str:
    """The kind name of a link's law."""
    from granular.laws import registry

    return registry.kind_of(int(s.kind[link])).name


def _validity_reason(kind: str) -> str:
    from granular.laws import registry

    return registry.by_name(kind).validity or "its calibrated range"


def beyond_range(dmax: np.ndarray, links: Links) -> np.ndarray:
    """Links (indices) whose largest approach ``dmax`` (L,) [m] exceeded their law's
    calibrated range (``Law.valid_approach``), in one numba pass over the links."""
    valid = np.where(np.isfinite(dmax), kernel.valid_approaches(links), np.inf)
    return np.flatnonzero(dmax > valid)
