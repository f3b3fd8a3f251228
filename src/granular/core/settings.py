"""Run settings: how a run integrates (:class:`Numerics`) and what it stores
(:class:`Record`). Plain data, read by the scene builder, the integrators and the
datasets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Numerics", "Record", "BODY_STEP_SECONDS", "MAX_WORK"]

#: Kernel time of one body and one step [s] as measured on the project's 2-core virtual
#: machine (``benchmarks/bench_work.py``, report ``benchmarks/work.md``): the median on
#: a plain Hertz chain of 10^6 spheres (velocity Verlet, one core), rounded. Used only
#: to estimate wall times (``granular check``, the work bound's message); a measurement
#: of one machine, not a promise: chains of 10^3-10^5 bodies measured 3-6 ns (the
#: estimate errs long there), tiny chains and optional terms cost more per body, and a
#: loaded machine takes longer.
BODY_STEP_SECONDS = 2.0e-8

#: Default bound of a run's work [body-steps] (``Numerics.max_work``): about 1.4 hours
#: at :data:`BODY_STEP_SECONDS`.
MAX_WORK = 2.5e11


@dataclass(frozen=True)
class Numerics:
    """Integrator settings.

    Attributes
    ----------
    safety : float
        ``dt = dt_crit / safety`` (> 1). The default keeps the relative energy error of
        an undamped Hertz impact below 1e-6 (measured in tests/unit/test_kernel.py).
    dt : float or None
        Explicit step [s]; overrides ``safety`` (still checked).
    energy_tolerance : float
        Largest accepted relative energy error.
    min_stability_margin : float
        Smallest accepted a-posteriori ``dt_crit / dt``.
    energy_samples : int
        How many times the energy balance is sampled over the run (>= 2).
    order : int
        2: velocity Verlet. 4: Yoshida's triple-jump composition of three Verlet
        substeps (weights 1.3512, -1.7024, 1.3512), three force evaluations per step,
        for conservative systems only (a negative substep would run dissipation
        backwards). ``dt_crit`` then refers to the largest substep. Fourth order holds
        on smooth links (bonds); Hertz contacts are only C1 where they open and close,
        and there its energy error converges at about second order (benchmarks/).
    refinements : int
        When the step came from ``safety`` and a run misses ``energy_tolerance`` (but is
        stable), it is rerun with the step the measured error asks for
        (``dt * 0.8 sqrt(tol/err)``, at most half), up to this many times. The dataset
        records how many were needed.
    max_steps : int
        A run that would need more steps is refused before it starts.
    max_record_bytes : float
        A run whose recorded time series would take more memory is refused before it
        starts (raise ``record.interval`` or record fewer bodies).
    max_work : float
        A run whose steps times bodies (its work, in body-steps) exceed this is refused
        before it starts; a scene raises it with ``numerics.max_work`` (default
        :data:`MAX_WORK`, about 1.4 hours at the measured :data:`BODY_STEP_SECONDS`).
    """

    safety: float = 400.0
    dt: float | None = None
    energy_tolerance: float = 1e-6
    min_stability_margin: float = 5.0
    energy_samples: int = 2000
    order: int = 2
    refinements: int = 2
    max_steps: int = 2_000_000_000
    max_record_bytes: float = 4.0 * 2**30
    max_work: float = MAX_WORK

    def substeps(self) -> np.ndarray:
        """Substep weights of one step (velocity Verlet: one; the triple jump: three)."""
        if self.order == 2:
            return np.array([1.0])
        if self.order == 4:
            w1 = 1.0 / (2.0 - 2.0 ** (1.0 / 3.0))
            return np.array([w1, 1.0 - 2.0 * w1, w1])
        raise ValueError(f"numerics.order must be 2 or 4, got {self.order}")


@dataclass(frozen=True)
class Record:
    """What a run stores.

    Attributes
    ----------
    links, bodies : sequence of int or None
        Link and body indices whose time series and maxima are stored; None: all.
    fields : tuple of str
        Time series among ``"contact_force"``, ``"velocity"``, ``"displacement"``.
        Maxima (peak force, peak velocity and their times) are always stored.
    interval : float or None
        Sampling interval of the time series [s]; rounded to a whole number of steps.
        None: every step.
    """

    links: tuple[int, ...] | None = None
    bodies: tuple[int, ...] | None = None
    fields: tuple[str, ...] = ("contact_force", "velocity")
    interval: float | None = None
