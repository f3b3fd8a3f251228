"""Closed forms of the long-wave (Nesterenko) theory of power-law chains.

A chain of identical bodies of mass m at spacing a with contacts ``F = K d^n`` (no
precompression, "sonic vacuum") obeys, in the long-wave limit,
``u_tt = c_n^2 d/dx[(-u_x)^n] + dispersion``, with ``c_n^2 = K a^(n+1) / m`` [m^2/s^2].
For Hertz spheres this is Zhang Eq. 5, ``c^2 = 2E / (pi rho (1 - nu^2))``.

Its stationary solitary wave (Nesterenko 2001, sec. 1.3; Zhang Eqs. 7-12) has strain
``xi(x) = xi_m cos^(2/(n-1))(pi x / L)`` on ``|x| <= L/2`` with

* width ``L = (pi a / (n-1)) sqrt(n (n+1) / 6)`` (Eq. 11; ``5 pi a / sqrt(10)`` for n = 3/2,
  Eq. 9);
* speed ``V_s = (2/(n+1))^(1/2) c_n xi_m^((n-1)/2)``, and with the particle velocity
  ``v = V_s xi`` this is ``V_s = (2/(n+1))^(1/(n+1)) c_n^(2/(n+1)) v_m^((n-1)/(n+1))``
  (Eq. 12; for n = 3/2, ``(16/25)^(1/5) c^(4/5) v_m^(1/5)``, Eq. 10).

A shock driven by a piston at constant speed ``v_p`` into the same chain has, behind a
steady front, a uniform overlap ``d_f`` and speed ``D`` fixed by mass and momentum
balance alone (exact for the discrete chain, whatever the dissipation):
``v_p = D d_f / a`` and ``K d_f^n = (m/a) D v_p``, so ``d_f = (m v_p^2 / K)^(1/(n+1))``
and ``D = a sqrt(K d_f^(n-1) / m)``.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "hertz_c",
    "chain_c",
    "solitary_speed",
    "solitary_speed_from_strain",
    "solitary_width",
    "solitary_profile",
    "crossing_width_over_support",
    "shock_overlap",
    "shock_speed",
    "shock_critical_damping",
]


def hertz_c(E: float, rho: float, nu: float) -> float:
    """Sound-speed parameter c of a Hertz sphere chain [m/s] (Zhang Eq. 5)."""
    return math.sqrt(2.0 * E / (math.pi * rho * (1.0 - nu**2)))


def chain_c(K: float, a: float, m: float, n: float) -> float:
    """``c_n = sqrt(K a^(n+1) / m)`` [m/s] of a power-law chain.

    Parameters
    ----------
    K : float
        Contact coefficient [N/m^n].
    a : float
        Centre spacing [m].
    m : float
        Body mass [kg].
    n : float
        Contact exponent (> 1 for compression solitary waves).
    """
    return math.sqrt(K * a ** (n + 1.0) / m)


def solitary_speed(v_m: float | np.ndarray, c: float, n: float = 1.5) -> float | np.ndarray:
    """Solitary-wave speed [m/s] for maximum particle velocity ``v_m`` [m/s] (Eq. 10/12)."""
    if n <= 1.0:
        raise ValueError(f"n must be > 1 for a compression solitary wave, got {n}")
    p = 1.0 / (n + 1.0)
    return (2.0 * p) ** p * c ** (2.0 * p) * np.asarray(v_m) ** ((n - 1.0) * p)


def solitary_speed_from_strain(xi_m: float, c: float, n: float = 1.5) -> float:
    """Solitary-wave speed [m/s] for strain amplitude ``xi_m`` (Eq. 6 with xi_0 = 0)."""
    return math.sqrt(2.0 / (n + 1.0)) * c * xi_m ** ((n - 1.0) / 2.0)


def solitary_width(a: float, n: float = 1.5) -> float:
    """Spatial width L [m] of the solitary wave (support of the cos profile, Eq. 9/11)."""
    if n <= 1.0:
        raise ValueError(f"n must be > 1, got {n}")
    return math.pi * a / (n - 1.0) * math.sqrt(n * (n + 1.0) / 6.0)


def solitary_profile(x: np.ndarray, a: float, n: float = 1.5) -> np.ndarray:
    """Normalized shape ``xi/xi_m = v/v_m`` at distance x [m] from the centre (0 outside)."""
    L = solitary_width(a, n)
    x = np.asarray(x, dtype=float)
    arg = np.clip(math.pi * x / L, -math.pi / 2, math.pi / 2)
    return np.where(np.abs(x) <= L / 2, np.cos(arg) ** (2.0 / (n - 1.0)), 0.0)


def crossing_width_over_support(n: float = 1.5, fraction: float = 0.5) -> float:
    """Width of the profile at ``fraction`` of its maximum divided by its support L.

    ``cos^p(pi x/L) = fraction`` with ``p = 2/(n-1)`` gives
    ``w/L = (2/pi) arccos(fraction^(1/p))``: 0.3641 at half maximum and 0.6864 at 5 %
    for n = 3/2.
    """
    p = 2.0 / (n - 1.0)
    return 2.0 / math.pi * math.acos(fraction ** (1.0 / p))


def shock_overlap(v_p: float, K: float, m: float, n: float = 1.5) -> float:
    """Overlap d_f [m] behind a steady shock driven at piston speed v_p [m/s]."""
    return (m * v_p**2 / K) ** (1.0 / (n + 1.0))


def shock_speed(v_p: float, K: float, m: float, a: float, n: float = 1.5) -> float:
    """Speed D [m/s] of a steady shock driven at piston speed v_p [m/s]."""
    d_f = shock_overlap(v_p, K, m, n)
    return a * math.sqrt(K * d_f ** (n - 1.0) / m)


def _shock_roots(g: float, n: float) -> tuple[complex, float]:
    """Decay roots of the linearized tail behind a steady damped shock.

    Behind the front the chain sits at overlap ``d_f`` with tangent stiffness
    ``k_t = n K d_f^(n-1)``; a perturbation ``w_i = exp(mu (i - V t))`` (V = D/a) of the
    dashpot chain satisfies ``mu^2 / n = (1 - g mu) 4 sinh^2(mu/2)`` with
    ``g = c V / k_t`` (``m V^2 = k_t / n`` for the Rankine-Hugoniot state). Returns the
    oscillatory root with the smallest positive real part (continued from the undamped
    root ``mu = i kappa``, ``sinc(kappa/2) = n^-1/2``) and the real root in (0, 1/g).
    """
    from scipy.optimize import brentq

    def h(mu: complex, gg: float) -> complex:
        return mu * mu / n - (1.0 - gg * mu) * 4.0 * np.sinh(mu / 2.0) ** 2

    def dh(mu: complex, gg: float) -> complex:
        return (2.0 * mu / n + 4.0 * gg * np.sinh(mu / 2.0) ** 2
                - (1.0 - gg * mu) * 2.0 * np.sinh(mu))

    kappa = brentq(lambda k: np.sin(k / 2) / (k / 2) - n**-0.5, 1e-6, 2 * math.pi - 1e-9)
    mu = complex(0.0, kappa)
    for gg in np.linspace(0.0, g, 80)[1:]:  # continuation in g, complex Newton per step
        for _ in range(50):
            step = h(mu, gg) / dh(mu, gg)
            mu -= step
            if abs(step) < 1e-14 * max(1.0, abs(mu)):
                break
    x = (mu.real, mu.imag)
    hi = min(1.0 / g - 1e-12, 60.0)
    mr = brentq(lambda m: h(m, g).real, 1e-9, hi) if h(hi, g).real > 0 else math.inf
    return complex(x[0], x[1]), mr


def shock_critical_damping(n: float = 1.5) -> float:
    """Critical dashpot ratio ``eta_c = c / sqrt(m k_t)`` of a steady shock (linear tail).

    Above ``eta_c`` the slowest-decaying mode of the *linearized tail* behind the front
    is real; below it, that mode is an oscillation. This says how the tail decays far
    behind the front, not whether the whole profile overshoots (which also depends on
    the nonlinear front), so it is an estimate of, not the same quantity as, the DEM
    overshoot criterion of :func:`granular.studies.ch1.shock`. ``eta`` is
    amplitude-independent because ``g = eta / sqrt(n)``. Returns 0.323 for n = 3/2.
    This is a linear estimate: the front itself is nonlinear, and the DEM of
    :mod:`granular.studies.ch1` locates the transition directly.
    """
    from scipy.optimize import brentq

    def f(g: float) -> float:
        mc, mr = _shock_roots(g, n)
        return mr - mc.real

    g = brentq(f, 0.05, 1.0, xtol=1e-8)
    return g * math.sqrt(n)
