"""The reference path: the same right-hand side integrated by scipy's ``solve_ivp``.

Used by the tests (Verlet against DOP853) and the numerics study. It integrates the
forces of :func:`granular.numerics.kernel.link_forces`, so both paths share every law
of the registry. Link kinds that carry state are refused: their state is committed at
the Verlet kernel's full steps, and an adaptive solver would need their switches
located as events, which this path does not do.
"""

from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np

from granular.core.system import System
from granular.laws import registry
from granular.numerics import kernel
from granular.numerics.integrate import _bodies

__all__ = ["ReferenceResult", "SolveIvpFailed", "run_reference"]


class SolveIvpFailed(RuntimeError):
    """``solve_ivp`` itself stopped with an error; the message names the method, the
    tolerance and scipy's reason. Seen: at a loose tolerance its event location's root
    bracket ("f(a) and f(b) must have different signs": the interpolant between two
    steps does not change sign where the steps' own values do)."""


@dataclass
class ReferenceResult:
    """Output of :func:`run_reference`.

    Attributes
    ----------
    sol : scipy OdeResult
        ``sol.t`` (R,), ``sol.y`` (2B, R): displacements then velocities.
    peak_force : ndarray (nl,)
        Largest force of each requested link [N], located by event detection on the
        link's closing rate ``v_l - v_r`` (a maximum of a compression-only force).
    peak_force_time : ndarray (nl,)
    nfev : int
    wall_time : float
    """

    sol: object
    peak_force: np.ndarray
    peak_force_time: np.ndarray
    nfev: int
    wall_time: float


def run_reference(s: System, duration: float, links: list[int] | None = None,
                  rtol: float = 1e-12, atol: float | None = None,
                  t_eval: np.ndarray | None = None, method: str = "DOP853"
                  ) -> ReferenceResult:
    """Integrate the same right-hand side with ``scipy.integrate.solve_ivp``.

    Friction is non-smooth and is not supported here, nor are link kinds that carry
    state (see the module docstring): both raise ValueError.

    Parameters
    ----------
    links : list of int, optional
        Links whose force maxima are located (default: all).
    rtol, atol : float
        Tolerances; atol defaults to rtol times the scale of the state.
    method : str
        A ``solve_ivp`` method (``"DOP853"``, ``"LSODA"``, ``"Radau"``...).
    """
    from scipy.integrate import solve_ivp

    if s.friction_acc is not None:
        raise ValueError("run_reference does not integrate Coulomb friction")
    if s.stateful:
        names = sorted({registry.kind_of(c).name for c in np.unique(s.kind)
                        if registry.kind_of(c).n_state > 0})
        raise ValueError(f"run_reference does not integrate link kinds that carry state "
                         f"({', '.join(names)}): their state switches would need event "
                         "location; use granular.numerics.integrate.run and check it by "
                         "halving dt")
    B = s.n_bodies
    inv_m = s.inv_mass
    F = np.zeros(s.n_links)
    f = np.zeros(B)
    fd = np.zeros(B)
    dm = np.zeros(s.n_links)
    Bd = _bodies(s, inv_m)
    Lk = s.links()
    use_ext = s.f_ext is not None
    use_dash = s.dashpot is not None

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        u = y[:B]
        v = y[B:]
        kernel.link_forces(u, v, Bd, Lk, use_ext, use_dash, F, f, fd, dm, False)
        a = (f + (fd if use_dash else 0.0)) * inv_m - Bd.onsite * v * (inv_m > 0)
        return np.concatenate([v, a])

    links = list(range(s.n_links)) if links is None else list(links)
    events = []
    for l in links:
        i, j = int(s.left[l]), int(s.right[l])

        def ev(_t, y, i=i, j=j):
            return y[B + i] - y[B + j]

        ev.direction = -1.0
        events.append(ev)
    y0 = np.concatenate([s.u0, s.v0])
    vscale = max(float(np.max(np.abs(s.v0))), 1e-30)
    if atol is None:
        atol = rtol * vscale * duration
    t0 = _time.perf_counter()
    try:
        sol = solve_ivp(rhs, (0.0, duration), y0, method=method, rtol=rtol, atol=atol,
                        events=events, t_eval=t_eval, dense_output=False)
    except ValueError as exc:
        raise SolveIvpFailed(f"solve_ivp {method} at rtol {rtol:g} failed: {exc}") from exc
    wall = _time.perf_counter() - t0
    pk = np.zeros(len(links))
    pkt = np.zeros(len(links))
    for k, l in enumerate(links):
        for te, ye in zip(sol.t_events[k], sol.y_events[k], strict=True):
            Fv = kernel.eval_links(np.ascontiguousarray(ye[:B]), Lk)[1][l]
            if Fv > pk[k]:
                pk[k] = Fv
                pkt[k] = te
    return ReferenceResult(sol=sol, peak_force=pk, peak_force_time=pkt, nfev=int(sol.nfev),
                           wall_time=wall)
