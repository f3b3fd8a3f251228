"""What a run returns: :class:`RunResult` (one chain) and :class:`BatchResult` (many
chains integrated together). Plain data; the integrators in :mod:`granular.numerics`
fill them and :mod:`granular.io.dataset` writes them."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from granular.core.settings import Numerics
from granular.core.system import Links, System

__all__ = ["RunResult", "BatchResult"]


@dataclass
class RunResult:
    """Everything a run produced. Arrays are views of what :class:`Record` asked for.

    Attributes
    ----------
    time : ndarray (R,)
        Sample times [s].
    contact_force : ndarray (R, nl) or None
    velocity, displacement : ndarray (R, nb) or None
    links, bodies : ndarray of int
        Recorded link and body indices.
    peak_force, peak_force_time : ndarray (nl,)
    peak_velocity, peak_velocity_time : ndarray (nb,)
    energy : ndarray (C, 5)
        Columns t [s], KE, PE, W_dissipated, W_input [J].
    u, v : ndarray (B,)
        Final state.
    impulse : ndarray (B,)
        Impulse received by each kinematic body [N s] (0 for mobile ones).
    dmax : ndarray (L,)
        Largest approach of each link [m].
    state : ndarray (L, ks)
        Final per-link state of state-carrying kinds (e.g. plastic deformation [m]).
    dt, dt_crit, stability_margin, energy_error : float
        ``energy_error`` is ``max_t |E(t) - E(0)|`` over the dynamic energy
        ``max_t [KE + |PE - PE(0)|] + max_t |W_input|`` (:func:`energy_errors`); for a
        batch, the largest over its members.
    member_energy : ndarray (C, M, 5)
        The energy samples of each batch member (M = 1 for a single chain).
    member_energy_error : ndarray (M,)
        Relative energy error of each member.
    nsteps : int
    wall_time : float
        Seconds spent in the kernel.
    refinements : int
        How many times the step was refined to meet ``energy_tolerance``.
    validity_limit : ndarray (L,)
        Largest approach [m] each link's law holds for: the smaller of its calibrated
        range (``Law.valid_approach``) and its small-strain limit
        (``System.size_limits``); inf where neither bounds it.
    """

    system: System
    time: np.ndarray
    links: np.ndarray
    bodies: np.ndarray
    contact_force: np.ndarray | None
    velocity: np.ndarray | None
    displacement: np.ndarray | None
    peak_force: np.ndarray
    peak_force_time: np.ndarray
    peak_velocity: np.ndarray
    peak_velocity_time: np.ndarray
    energy: np.ndarray
    u: np.ndarray
    v: np.ndarray
    impulse: np.ndarray
    dmax: np.ndarray
    state: np.ndarray
    dt: float
    dt_crit: float
    stability_margin: float
    energy_error: float
    nsteps: int
    wall_time: float
    numerics: Numerics = field(default_factory=Numerics)
    refinements: int = 0
    member_energy: np.ndarray | None = None
    member_energy_error: np.ndarray | None = None
    #: links (indices) whose largest approach exceeded their law's calibrated range
    #: (``Law.valid_approach``), found by the integrator at the end of the run
    beyond_range: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    #: the kernel's link arrays of the run (``System.links()``), kept so that queries
    #: of the result do not rebuild them
    link_arrays: Links | None = field(default=None, repr=False)
    validity_limit: np.ndarray | None = None

    # ------------------------------------------------------------ validity of the laws
    @property
    def beyond_validity(self) -> np.ndarray:
        """Links (indices) whose largest approach exceeded the range their law holds
        for (:attr:`validity_limit`; ``beyond_range`` is the calibrated part of it)."""
        if self.validity_limit is None:
            return np.zeros(0, dtype=np.int64)
        return np.flatnonzero(self.dmax > self.validity_limit)

    @property
    def validity_ratio(self) -> float:
        """Worst largest approach over its validity limit, over the links with a finite
        limit (> 1: beyond it; 0 when no link has one or none closed)."""
        if self.validity_limit is None:
            return 0.0
        lim = self.validity_limit
        ok = np.isfinite(lim) & (lim > 0)
        if not np.any(ok):
            return 0.0
        return float(max(0.0, np.max(np.maximum(self.dmax[ok], 0.0) / lim[ok])))

    @property
    def links_closed(self) -> int:
        """Links that carried load at some time: bonds always, contacts that closed
        (largest approach > 0)."""
        return int(np.count_nonzero(self.system.bonded | (self.dmax > 0.0)))

    @property
    def nothing_tested(self) -> str | None:
        """Why the run's checks saw nothing, or None when they did.

        An energy error of 0 relative to a dynamic energy of 0, or a stability margin
        that is infinite because no link ever carried stiffness, is not a perfect run:
        the checks had nothing to measure. Returns ``"no contact formed"`` (no link
        carried stiffness: a striker moving away, a piston pulling away, a striker
        stopped by damping before it touched), ``"no motion"`` (links loaded, but no
        kinetic energy, stored energy change or input work at any sample), else None.
        """
        if self.links_closed == 0 or not np.isfinite(self.stability_margin):
            return "no contact formed"
        E = self.member_energy if self.member_energy is not None else self.energy[:, None, :]
        dyn = (np.max(E[..., 1] + np.abs(E[..., 2] - E[0, :, 2]), axis=0)
               + np.max(np.abs(E[..., 4]), axis=0))
        if not np.any(dyn > 0):
            return "no motion"
        return None

    @property
    def momentum_error(self) -> float:
        """Relative error of ``p(T) - p(0) = impulse of f_ext - impulse on kinematic bodies``.

        Friction and on-site damping exchange momentum with the guide/medium, so the
        balance is meaningful only without them (NaN otherwise).
        """
        s = self.system
        if s.friction_acc is not None or s.onsite_rate is not None:
            return float("nan")
        mob = s.mobile
        p0 = float(np.sum(s.mass[mob] * s.v0[mob]))
        p1 = float(np.sum(s.mass[mob] * self.v[mob]))
        ext = 0.0 if s.f_ext is None else float(np.sum(s.f_ext[mob])) * self.nsteps * self.dt
        balance = p1 - p0 - ext + float(np.sum(self.impulse[~mob]))
        scale = max(abs(p0), abs(p1), float(np.sum(np.abs(self.impulse))), 1e-300)
        return abs(balance) / scale


@dataclass
class BatchResult:
    """Per-member results of a batch and how it was integrated.

    Attributes
    ----------
    members : list of RunResult
        One per input system, in input order, with that member's own records (local
        indices), maxima, energy samples and energy error; ``dt`` and ``nsteps`` are
        those of its group, ``wall_time`` its share of the group's kernel time.
    groups : list of list of int
        Member indices integrated together, one kernel call each.
    step_overhead : float
        Particle-steps taken / particle-steps at each member's own step (>= 1).
    wall_time : float
        Kernel time of all groups [s].
    """

    members: list[RunResult]
    groups: list[list[int]]
    step_overhead: float
    wall_time: float
    names: list[str] = field(default_factory=list)

    @property
    def energy_error(self) -> float:
        """Largest relative energy error over the members."""
        return max(r.energy_error for r in self.members)

    @property
    def stability_margin(self) -> float:
        """Smallest stability margin over the members."""
        return min(r.stability_margin for r in self.members)
