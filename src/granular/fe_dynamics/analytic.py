"""Closed forms the solver is checked against.

* Long-wave speeds of a bar: plane strain with free lateral faces (a plate strip)
  ``c = sqrt(E / (rho (1 - nu^2)))``; a rod of revolution with a free surface
  ``c0 = sqrt(E / rho)``; laterally constrained (uniaxial strain)
  ``c_d = sqrt((lam + 2 mu) / rho)``.
* Hertz's quasi-static impact of two spheres (Johnson, Contact Mechanics, sec. 11.4):
  ``E* = [(1 - nu1^2)/E1 + (1 - nu2^2)/E2]^-1``, ``1/R* = 1/R1 + 1/R2``,
  ``m* = m1 m2 / (m1 + m2)``, largest approach
  ``delta_m = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)``, peak force
  ``F_m = (4/3) E* sqrt(R*) delta_m^(3/2)``, contact time ``t_c = 2.9432 delta_m / v``
  (``2.9432 = 2 * int_0^1 dx / sqrt(1 - x^(5/2))``, evaluated here by quadrature).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.integrate import quad

from granular.base.materials import Material

__all__ = ["bar_speed", "HertzImpact", "hertz_impact"]


def bar_speed(material: Material, state: str) -> float:
    """Long-wave longitudinal speed [m/s] of a bar in ``state``: ``"plane_strain"``
    (free lateral faces), ``"rod"`` (axisymmetric, free surface) or ``"constrained"``
    (no lateral strain)."""
    E, nu, rho = material.E, material.nu, material.rho
    if state == "plane_strain":
        return math.sqrt(E / (rho * (1 - nu**2)))
    if state == "rod":
        return math.sqrt(E / rho)
    if state == "constrained":
        return math.sqrt(E * (1 - nu) / (rho * (1 + nu) * (1 - 2 * nu)))
    raise ValueError(f"state must be plane_strain, rod or constrained, got {state!r}")


@dataclass(frozen=True)
class HertzImpact:
    """Hertz impact of two elastic spheres (quasi-static contact).

    Attributes
    ----------
    approach : float
        Largest approach [m].
    force : float
        Peak force [N].
    duration : float
        Contact time [s].
    half_width : float
        Largest contact radius ``sqrt(R* delta_m)`` [m].
    """

    approach: float
    force: float
    duration: float
    half_width: float


def _tc_factor() -> float:
    val, _ = quad(lambda x: 1.0 / math.sqrt(1.0 - x**2.5), 0.0, 1.0, limit=200)
    return 2.0 * val


def hertz_impact(m1: float, m2: float, r1: float, r2: float, mat1: Material,
                 mat2: Material, v: float) -> HertzImpact:
    """Hertz impact of sphere 1 (mass m1 [kg], radius r1 [m]) on sphere 2 at relative
    speed v [m/s]; ``r2 = inf`` is a flat, ``m2 = inf`` a fixed one."""
    es = 1.0 / ((1 - mat1.nu**2) / mat1.E + (1 - mat2.nu**2) / mat2.E)
    rs = 1.0 / (1.0 / r1 + (0.0 if math.isinf(r2) else 1.0 / r2))
    ms = m1 if math.isinf(m2) else m1 * m2 / (m1 + m2)
    d = (15.0 * ms * v**2 / (16.0 * es * math.sqrt(rs))) ** 0.4
    F = 4.0 / 3.0 * es * math.sqrt(rs) * d**1.5
    return HertzImpact(approach=d, force=F, duration=_tc_factor() * d / v,
                       half_width=math.sqrt(rs * d))
