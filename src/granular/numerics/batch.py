"""Batches: many independent chains integrated in one kernel call.

The parameter maps of Chapter 5 are thousands of small chains. Starting one kernel
call (or one process) per chain costs more than integrating it; a batch joins the
chains into one :class:`~granular.core.system.System` (:func:`granular.core.system.
concatenate`: disjoint bodies and links, the general force loop) and integrates them
together.

Time step
---------
Members of one kernel call share its step. A stiff member would force its small step
on soft ones, so :func:`run_batch` first gives every member its own a-priori step
(:func:`granular.numerics.integrate.choose_dt`) and groups members whose steps lie
within a factor ``dt_spread`` (default 1.25) of each other; each group is one kernel
call at its smallest step. The cost of sharing is reported as ``step_overhead``: the
particle-steps taken over the particle-steps each member alone would have needed
(1.0 = no overhead; at most ``dt_spread``).

Checks
------
The energy balance is kept per member (the kernel books kinetic, stored, dissipated
and input energy by member), so one bad chain cannot hide inside a large sum: a group
whose worst member misses the tolerance is refined or refused naming that member. The
stability margin of a group is that of its stiffest member.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from granular.core.results import BatchResult, RunResult
from granular.core.settings import Numerics, Record
from granular.core.system import System, concatenate
from granular.numerics import kernel
from granular.numerics.integrate import (
    Progress,
    beyond_range,
    choose_dt,
    run_checked,
    stability_limit,
)

__all__ = ["BatchResult", "run_batch"]


def _groups(dts: np.ndarray, spread: float) -> list[list[int]]:
    """Members grouped by step: each group's steps within ``spread`` of its largest."""
    order = np.argsort(-dts, kind="stable")
    groups: list[list[int]] = []
    top = math.inf
    for i in order:
        if not groups or top / dts[i] > spread:
            groups.append([])
            top = dts[i]
        groups[-1].append(int(i))
    return [sorted(g) for g in groups]


def run_batch(systems: Sequence[System], duration: float, record: Record | None = None,
              numerics: Numerics | None = None, dt_spread: float = 1.25,
              names: Sequence[str] | None = None, progress: Progress | None = None,
              check: bool = True) -> BatchResult:
    """Integrate independent chains together.

    Parameters
    ----------
    systems : sequence of System
        The members (any sizes; the optional terms may differ between members).
    duration : float
        Simulated time [s], the same for every member.
    record : Record, optional
        What to store of *each* member, with member-local link and body indices.
    numerics : Numerics, optional
        Shared settings; an explicit ``numerics.dt`` puts every member in one group.
    dt_spread : float
        Largest ratio of member steps within one kernel call (>= 1; ``inf``: one call).
    names : sequence of str, optional
        Member names for messages (default: their indices).
    progress : callable, optional
        ``progress(steps_done, steps_total)`` over all groups' steps.
    check : bool
        Refuse a group whose worst member fails the checks (see :func:`run`).

    Returns
    -------
    BatchResult
    """
    systems = list(systems)
    if not systems:
        raise ValueError("run_batch needs at least one system")
    if not dt_spread >= 1.0:
        raise ValueError(f"dt_spread must be >= 1, got {dt_spread!r}")
    record = record or Record()
    numerics = numerics or Numerics()
    names = [str(i) for i in range(len(systems))] if names is None else list(names)
    own = np.array([choose_dt(s, duration, numerics)[0] for s in systems])
    groups = ([list(range(len(systems)))] if numerics.dt is not None
              else _groups(own, dt_spread))
    members: list[RunResult | None] = [None] * len(systems)
    taken = needed = 0.0
    wall = 0.0
    total_steps = sum(math.ceil(duration / min(own[i] for i in g)) for g in groups)
    done_before = 0
    for g in groups:
        batch, bsl, lsl = concatenate([systems[i] for i in g])
        mb = np.concatenate([np.full(systems[i].n_bodies, k) for k, i in enumerate(g)])
        ml = np.concatenate([np.full(systems[i].n_links, k) for k, i in enumerate(g)])
        rec = _global_record(record, [systems[i] for i in g], bsl, lsl)
        prog = None
        if progress is not None:
            def prog(d: int, n: int, _b: int = done_before) -> None:
                progress(_b + d, max(total_steps, _b + n))
        res = run_checked(batch, duration, rec, numerics, check, prog,
                          (mb.astype(np.int64), ml.astype(np.int64), len(g)),
                          [names[i] for i in g])
        done_before += res.nsteps
        wall += res.wall_time
        for k, i in enumerate(g):
            members[i] = _member(res, systems[i], k, len(g), bsl[k], lsl[k], record)
            n_i = systems[i].n_bodies
            taken += n_i * res.nsteps
            needed += n_i * math.ceil(duration / own[i] - 1e-9)
    return BatchResult(members=[m for m in members if m is not None], groups=groups,
                       step_overhead=taken / needed, wall_time=wall, names=names)


def _global_record(record: Record, systems: list[System], bsl: list[slice],
                   lsl: list[slice]) -> Record:
    """One Record for the joined system: each member's local indices, offset."""
    links, bodies = [], []
    for s, bs, ls in zip(systems, bsl, lsl, strict=True):
        loc_l = range(s.n_links) if record.links is None else record.links
        loc_b = range(s.n_bodies) if record.bodies is None else record.bodies
        for i in loc_l:
            if not 0 <= i < s.n_links:
                raise ValueError(f"record.links: {i} is not a link of a member with "
                                 f"{s.n_links} links")
        for i in loc_b:
            if not 0 <= i < s.n_bodies:
                raise ValueError(f"record.bodies: {i} is not a body of a member with "
                                 f"{s.n_bodies} bodies")
        links += [ls.start + i for i in loc_l]
        bodies += [bs.start + i for i in loc_b]
    return replace(record, links=tuple(links), bodies=tuple(bodies))


def _member(res: RunResult, s: System, k: int, m: int, bs: slice, ls: slice,
            record: Record) -> RunResult:
    """Member k's part of a group's result, in its own indices."""
    in_l = (res.links >= ls.start) & (res.links < ls.stop)
    in_b = (res.bodies >= bs.start) & (res.bodies < bs.stop)
    dmax = res.dmax[ls]
    Lk = s.links(res.state[ls])
    dt_crit = stability_limit(s, np.maximum(dmax, 0.0), soft_floor=False,
                              links=Lk) / float(
                                  np.max(np.abs(res.numerics.substeps())))
    if kernel.any_softening(Lk):
        # softening laws: the group's a-priori floor (see integrate._integrate)
        dt_crit = min(dt_crit, res.dt_crit)
    E = res.member_energy[:, k:k + 1, :]
    return RunResult(
        system=s, time=res.time, links=res.links[in_l] - ls.start,
        bodies=res.bodies[in_b] - bs.start,
        contact_force=None if res.contact_force is None else res.contact_force[:, in_l],
        velocity=None if res.velocity is None else res.velocity[:, in_b],
        displacement=None if res.displacement is None else res.displacement[:, in_b],
        peak_force=res.peak_force[in_l], peak_force_time=res.peak_force_time[in_l],
        peak_velocity=res.peak_velocity[in_b],
        peak_velocity_time=res.peak_velocity_time[in_b],
        energy=E[:, 0, :].copy(), u=res.u[bs], v=res.v[bs], impulse=res.impulse[bs],
        dmax=dmax, state=res.state[ls], dt=res.dt, dt_crit=dt_crit,
        stability_margin=dt_crit / res.dt,
        energy_error=float(res.member_energy_error[k]), nsteps=res.nsteps,
        wall_time=res.wall_time / m, numerics=res.numerics, refinements=res.refinements,
        member_energy=E, member_energy_error=res.member_energy_error[k:k + 1],
        beyond_range=beyond_range(dmax, Lk), link_arrays=Lk,
        validity_limit=None if res.validity_limit is None else res.validity_limit[ls])
