"""Link laws from geometry and elastic constants, and the constructors of every kind.

A :class:`~granular.laws.base.Law` is what one link obeys: a registered kind with its
parameters and initial state. The constructors here turn geometry and elastic constants
into laws: Hertz (Zhang Eqs. 1-4: sphere-sphere, sphere-flat, sphere on a cylinder's
side) and Palmgren's line contact (Eqs. 16-17). The kinds' own constructors (the
general power law of Eq. 3/45, bonded springs, a tabulated law through calibration
points, the elastic-plastic spring) live in their kind's module and are importable
from here too, so that one module offers every way to make a law.

References: Zhang, Eqs. 1-4, 16-17, 3/45; Johnson, *Contact Mechanics* (1985), sec. 4.2
(elliptical Hertz contact, equivalent radius); Fritsch & Carlson (1980), monotone
piecewise cubic interpolation (the tabulated law's slopes, as scipy's PCHIP).
"""

from __future__ import annotations

import math

import numpy as np

from granular.base.materials import Material
from granular.laws import registry
from granular.laws.base import Law
from granular.laws.kinds.bond import bonded_spring
from granular.laws.kinds.elastoplastic import elastoplastic
from granular.laws.kinds.power import power_law
from granular.laws.kinds.tabulated import tabulated

__all__ = [
    "Law",
    "LinkKind",
    "effective_modulus",
    "hertz_sphere_sphere",
    "hertz_sphere_flat",
    "hertz_sphere_cylinder",
    "elliptical_hertz_coefficient",
    "palmgren_cylinders",
    "palmgren_cylinder_flat",
    "power_law",
    "bonded_spring",
    "tabulated",
    "elastoplastic",
    "pack",
]


class LinkKind:
    """Kind codes of the built-in kinds, read from the registry (never written by hand)."""

    POWER = registry.code("power")
    HERTZ = registry.code("hertz")
    PALMGREN = registry.code("palmgren")
    BOND = registry.code("bond")
    TABULATED = registry.code("tabulated")
    ELASTOPLASTIC = registry.code("elastoplastic")


def pack(laws: list[Law]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per-link arrays of a list of laws: kind codes (L,), parameters P (L, kp) and
    initial state S (L, ks), zero-padded to the widest law."""
    # one row per distinct Law object, then indexed: a chain of 10^6 contacts holds a
    # handful of laws, and a Python loop over every link took most of a scene's build
    first: dict[int, int] = {}
    distinct: list[Law] = []
    idx = np.empty(len(laws), dtype=np.int64)
    for i, w in enumerate(laws):
        j = first.get(id(w))
        if j is None:
            j = first[id(w)] = len(distinct)
            distinct.append(w)
        idx[i] = j
    kp = max((len(w.params) for w in distinct), default=1)
    ks = max((len(w.state) for w in distinct), default=0)
    kind = np.array([w.code for w in distinct], dtype=np.int64)
    P = np.zeros((len(distinct), max(kp, 1)))
    S = np.zeros((len(distinct), ks))
    for i, w in enumerate(distinct):
        P[i, : len(w.params)] = w.params
        S[i, : len(w.state)] = w.state
    return kind[idx], P[idx], S[idx]


def effective_modulus(m1: Material, m2: Material | None) -> float:
    """Hertz contact modulus ``E* = [(1-nu1^2)/E1 + (1-nu2^2)/E2]^-1`` [Pa].

    ``m2=None`` is a rigid counter-body (E2 = infinity).
    """
    s = (1.0 - m1.nu**2) / m1.E
    if m2 is not None:
        s += (1.0 - m2.nu**2) / m2.E
    return 1.0 / s


def hertz_sphere_sphere(m1: Material, r1: float, m2: Material, r2: float) -> Law:
    """Two spheres of radii r1, r2 [m]: ``K = (4/3) E* sqrt(R_eff)`` (Zhang Eq. 2).

    For identical spheres this is Eq. 4, ``K = E sqrt(2R) / (3 (1 - nu^2))``.
    """
    r_eff = r1 * r2 / (r1 + r2)
    k = 4.0 / 3.0 * effective_modulus(m1, m2) * math.sqrt(r_eff)
    return Law("hertz", (k,), name="hertz sphere-sphere")


def hertz_sphere_flat(m1: Material, r1: float, wall: Material | None) -> Law:
    """Sphere of radius r1 [m] on a flat of ``wall`` material (None: rigid)."""
    k = 4.0 / 3.0 * effective_modulus(m1, wall) * math.sqrt(r1)
    return Law("hertz", (k,), name="hertz sphere-flat")


def elliptical_hertz_coefficient(e_star: float, r_major: float, r_minor: float) -> float:
    """Coefficient K of ``F = K delta^(3/2)`` for an elliptical Hertz contact [N/m^1.5].

    Exact Hertz theory (Johnson 1985, sec. 4.2 and Eq. 3.58 for the ellipsoidal
    pressure ``p0 sqrt(1 - x^2/a^2 - y^2/b^2)``): the gap is ``A x^2 + B y^2`` with
    ``A = 1/(2 r_major) <= B = 1/(2 r_minor)`` (principal relative radii), the semi-axes
    ``a >= b`` with eccentricity ``e^2 = 1 - b^2/a^2`` solve

        B/A = [E(e)/(1 - e^2) - K(e)] / [K(e) - E(e)],
        a^3 = 3 P [K(e) - E(e)] / (2 pi E* e^2 A),      delta = 3 P K(e) / (2 pi a E*),

    K(e), E(e) the complete elliptic integrals of modulus e. Hence ``delta ~ P^(2/3)``
    and ``K = P / delta^(3/2)`` at any P. For ``r_major = r_minor = R`` it is the
    circular ``(4/3) E* sqrt(R)``.
    """
    from scipy.optimize import brentq
    from scipy.special import ellipe, ellipk

    if not (r_major > 0 and r_minor > 0):
        raise ValueError(f"radii must be > 0, got {r_major}, {r_minor}")
    if r_minor > r_major:
        r_major, r_minor = r_minor, r_major
    ratio = r_major / r_minor  # B/A >= 1
    if ratio - 1.0 < 1e-12:
        return 4.0 / 3.0 * e_star * math.sqrt(r_major)
    A = 0.5 / r_major

    def bya(m: float) -> float:  # B/A at e^2 = m (scipy's parameter m = e^2)
        K, E = ellipk(m), ellipe(m)
        return (E / (1.0 - m) - K) / (K - E)

    m = brentq(lambda m: bya(m) - ratio, 1e-12, 1.0 - 1e-15, xtol=1e-16, rtol=1e-15)
    K, E = float(ellipk(m)), float(ellipe(m))
    a1 = (3.0 * (K - E) / (2.0 * math.pi * e_star * m * A)) ** (1.0 / 3.0)  # at P = 1 N
    d1 = 3.0 * K / (2.0 * math.pi * a1 * e_star)
    return d1 ** -1.5


def hertz_sphere_cylinder(
    m_sphere: Material, r_sphere: float, m_cyl: Material, r_cyl: float,
    model: str = "equivalent",
) -> Law:
    """Sphere [radius r_sphere, m] on the curved side of a cylinder [radius r_cyl, m].

    The contact is elliptical. Principal relative radii are ``R' = r_s r_c/(r_s + r_c)``
    (across the cylinder axis) and ``R'' = r_s`` (along it).

    model : {"equivalent", "elliptical"}
        ``"equivalent"``: Johnson's equivalent radius ``R_e = sqrt(R' R'')`` in the
        circular Hertz law (the default, as Chapters 2 and 3 use it). ``"elliptical"``:
        exact elliptical Hertz theory (:func:`elliptical_hertz_coefficient`); for equal
        radii (``R''/R' = 2``) its K is 1.0100 times the equivalent-radius one, for
        ``R''/R' = 3`` 1.0250 (tested).
    """
    r1 = r_sphere * r_cyl / (r_sphere + r_cyl)
    es = effective_modulus(m_sphere, m_cyl)
    if model == "equivalent":
        k = 4.0 / 3.0 * es * math.sqrt(math.sqrt(r1 * r_sphere))
        return Law("hertz", (k,), name="hertz sphere-cylinder side")
    if model == "elliptical":
        return Law("hertz", (elliptical_hertz_coefficient(es, r_sphere, r1),),
                   name="elliptical hertz sphere-cylinder side")
    raise ValueError(f"model must be 'equivalent' or 'elliptical', got {model!r}")


def palmgren_cylinders(m1: Material, m2: Material | None, length: float) -> Law:
    """Parallel cylinders of length ``length`` [m] in line contact (Zhang Eqs. 16-17).

    ``F = E' l^(8/9) delta^(10/9) / 2.81`` with ``E' = 2 E*``; for identical materials
    ``E' = E/(1 - nu^2)``, which is the form of Eq. 17. The law does not depend on the
    cylinder radius (Palmgren's empirical roller formula). ``m2=None``: rigid partner.
    """
    e_pair = 2.0 * effective_modulus(m1, m2)
    k = e_pair * length ** (8.0 / 9.0) / 2.81
    return Law("palmgren", (k,), name="palmgren line contact")


def palmgren_cylinder_flat(m1: Material, wall: Material | None, length: float) -> Law:
    """Cylinder on a flat wall in Palmgren's form, ``F = k delta^(10/9)``.

    Two identical frictionless cylinders press on each other across a plane of
    symmetry that stays flat, so each one takes half of the pair's approach, exactly
    as a cylinder on a rigid flat (granular.mechanics.cylinders). On a rigid wall
    ``k = 2^(10/9) k_pair`` with ``k_pair`` the identical-pair coefficient of the
    cylinder's own material (2.16 times, not the 2 of putting a rigid partner into
    the pair formula). An elastic wall adds its own half approach as if it were a
    cylinder of its material and the same length:
    ``delta = delta_half(F; cylinder) + delta_half(F; wall)``, which is the identical
    pair law when the wall is of the cylinder's material.
    """
    def half(m: Material) -> float:  # delta_half = c(m) F^(9/10)
        e = m.E / (1.0 - m.nu**2)
        return 0.5 * (2.81 / (e * length ** (8.0 / 9.0))) ** 0.9

    c = half(m1) + (half(wall) if wall is not None else 0.0)
    k = c ** (-10.0 / 9.0)
    return Law("palmgren", (k,), name="palmgren cylinder-flat")
