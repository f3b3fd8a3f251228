"""Link laws: a kind from the registry and its per-link parameters.

A :class:`Law` is what one link obeys: a registered kind (:mod:`granular.laws.kinds`)
with its parameters and initial state. The constructors here turn geometry and elastic
constants into laws: Hertz (Zhang Eqs. 1-4), Palmgren's line contact (Eqs. 16-17), the
general power law (Eq. 3/45), bonded springs, a tabulated law through calibration
points (for laws computed by mechanics models) and the elastic-plastic spring.

References: Zhang, Eqs. 1-4, 16-17, 3/45; Johnson, *Contact Mechanics* (1985), sec. 4.2
(elliptical Hertz contact, equivalent radius); Fritsch & Carlson (1980), monotone
piecewise cubic interpolation (the tabulated law's slopes, as scipy's PCHIP).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from granular.base.materials import Material
from granular.laws import registry
from granular.laws.kinds import N_PALMGREN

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


# exponents of the power-law family, for the K, n view of their laws
_EXPONENT = {"hertz": 1.5, "palmgren": N_PALMGREN, "bond": 1.0}


@dataclass(frozen=True)
class Law:
    """The law of one link: a registered kind, its parameters and initial state.

    Attributes
    ----------
    kind : str
        Registry name (``"hertz"``, ``"tabulated"``...).
    params : tuple of float
        Per-link parameters, in the kind's column order (see the kind's ``params``).
    state : tuple of float
        Initial per-link state (length ``n_state`` of the kind; empty for most).
    name : str
        Human-readable origin, e.g. ``"hertz sphere-sphere"``.
    """

    kind: str
    params: tuple[float, ...]
    state: tuple[float, ...] = ()
    name: str = ""
    _P: np.ndarray = field(init=False, repr=False, compare=False)
    _S: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        k = registry.kind_of(registry.code(self.kind))
        object.__setattr__(self, "params", tuple(float(x) for x in self.params))
        state = tuple(float(x) for x in self.state) or (0.0,) * k.n_state
        if len(state) != k.n_state:
            raise ValueError(f"a {self.kind} law has {k.n_state} state variables, got "
                             f"{len(state)}")
        object.__setattr__(self, "state", state)
        object.__setattr__(self, "_P", np.array([self.params], dtype=np.float64))
        object.__setattr__(self, "_S", np.array([state or (0.0,)], dtype=np.float64))

    # -- the kind and its codes
    @property
    def spec(self) -> registry.LawKind:
        """The registered :class:`~granular.laws.registry.LawKind`."""
        return registry.kind_of(self.code)

    @property
    def code(self) -> int:
        return registry.code(self.kind)

    @property
    def bonded(self) -> bool:
        return self.spec.bonded

    # -- the power-law view (K, n) of the closed-form kinds
    @property
    def K(self) -> float:
        """Coefficient of ``F = K d^n`` [N/m^n] (power-law family only)."""
        if self.kind not in _EXPONENT and self.kind != "power":
            raise AttributeError(f"a {self.kind} law has no single coefficient K")
        return self.params[0]

    @property
    def n(self) -> float:
        """Exponent of ``F = K d^n`` (power-law family only)."""
        if self.kind == "power":
            return self.params[1]
        if self.kind not in _EXPONENT:
            raise AttributeError(f"a {self.kind} law has no single exponent n")
        return _EXPONENT[self.kind]

    # -- evaluation (reference evaluations through the kind's own functions)
    def force(self, delta: float) -> float:
        """Force [N] at approach ``delta`` [m], at the initial state."""
        return float(self.spec.force(self._P, self._S, 0, float(delta)))

    def energy(self, delta: float) -> float:
        """Stored energy [J] at approach ``delta`` [m], at the initial state."""
        return float(self.spec.energy(self._P, self._S, 0, float(delta)))

    def tangent_stiffness(self, delta: float) -> float:
        """Time-step stiffness [N/m] once the approach has reached ``delta`` [m]."""
        return float(self.spec.stiffness(self._P, self._S, 0, float(delta)))

    def overlap_for_force(self, force: float) -> float:
        """Approach [m] that carries ``force`` [N] (static precompression)."""
        return float(self.spec.approach_for_force(self._P, 0, float(force)))

    def overlap_for_energy(self, energy: float) -> float:
        """Approach [m] at which the stored energy equals ``energy`` [J]."""
        return float(self.spec.approach_for_energy(self._P, 0, float(energy)))

    @property
    def valid_approach(self) -> float:
        """Largest approach [m] the law is calibrated for (inf for closed forms)."""
        return float(self.spec.valid_approach(self._P, 0))


def pack(laws: list[Law]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per-link arrays of a list of laws: kind codes (L,), parameters P (L, kp) and
    initial state S (L, ks), zero-padded to the widest law."""
    L = len(laws)
    kp = max((len(w.params) for w in laws), default=1)
    ks = max((len(w.state) for w in laws), default=0)
    kind = np.array([w.code for w in laws], dtype=np.int64)
    P = np.zeros((L, max(kp, 1)))
    S = np.zeros((L, ks))
    for i, w in enumerate(laws):
        P[i, : len(w.params)] = w.params
        S[i, : len(w.state)] = w.state
    return kind, P, S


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


def power_law(k: float, n: float, name: str = "power law") -> Law:
    """General compression-only ``F = k delta^n`` (Zhang Eq. 3 / Eq. 45), any n > 0."""
    n = float(n)
    if n == 1.5:
        return Law("hertz", (float(k),), name=name)
    if abs(n - N_PALMGREN) < 1e-15:
        return Law("palmgren", (float(k),), name=name)
    return Law("power", (float(k), n), name=name)


def bonded_spring(k: float, name: str = "bonded spring") -> Law:
    """Linear spring that carries tension and compression, ``F = k delta``."""
    return Law("bond", (float(k),), name=name)


def tabulated(approach: np.ndarray, force: np.ndarray, name: str = "tabulated law") -> Law:
    """Monotone law through calibration points ``(approach_i, force_i)``.

    The force between the points is the shape-preserving cubic Hermite interpolant of
    Fritsch and Carlson (the slopes of scipy's ``PchipInterpolator``), so a monotone
    table gives a monotone law with no overshoot; the stored energy is the exact
    integral of that cubic and the tangent stiffness its derivative. Beyond the last
    point the force continues linearly with the end slope; the last approach is the
    calibrated range (``Law.valid_approach``), and runs record links that exceed it.

    Parameters
    ----------
    approach : array, shape (m,)
        Approaches [m], strictly increasing, the first 0 (m >= 2).
    force : array, shape (m,)
        Forces [N], non-decreasing, the first 0.
    """
    from scipy.interpolate import PchipInterpolator

    x = np.asarray(approach, dtype=float).ravel()
    y = np.asarray(force, dtype=float).ravel()
    if x.size != y.size or x.size < 2:
        raise ValueError("a tabulated law needs at least 2 points, as many forces as "
                         "approaches")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("tabulated law: approaches and forces must be finite")
    if x[0] != 0.0 or y[0] != 0.0:
        raise ValueError("tabulated law: the first point must be (0 m, 0 N)")
    if np.any(np.diff(x) <= 0):
        raise ValueError("tabulated law: approaches must be strictly increasing")
    if np.any(np.diff(y) < 0):
        raise ValueError("tabulated law: forces must be non-decreasing (a monotone law)")
    if x.size == 2:
        s = np.full(2, (y[1] - y[0]) / (x[1] - x[0]))
    else:
        s = PchipInterpolator(x, y).derivative()(x)
    s = np.maximum(s, 0.0)
    h = np.diff(x)
    # exact integral of the cubic over each interval: h (y0 + y1)/2 + h^2 (s0 - s1)/12
    seg = h * (y[:-1] + y[1:]) / 2.0 + h**2 * (s[:-1] - s[1:]) / 12.0
    E = np.concatenate([[0.0], np.cumsum(seg)])
    # largest slope of the cubic on each interval: at its ends or where p'' = 0
    smax = np.maximum(s[:-1], s[1:])
    for i in range(h.size):
        a = 6.0 * (y[i] - y[i + 1]) / h[i] + 3.0 * (s[i] + s[i + 1])  # p' = a t^2 + b t + c
        b = -6.0 * (y[i] - y[i + 1]) / h[i] - 4.0 * s[i] - 2.0 * s[i + 1]
        if a < 0.0:
            t = -b / (2.0 * a)
            if 0.0 < t < 1.0:
                smax[i] = max(smax[i], a * t * t + b * t + s[i])
    M = np.concatenate([[s[0]], np.maximum.accumulate(smax)])
    params = np.concatenate([[float(x.size)], x, y, s, E, M])
    return Law("tabulated", tuple(params), name=name)


def elastoplastic(k: float, yield_compression: float, yield_tension: float | None = None,
                  hardening: float = 0.0, name: str = "elastic-plastic spring") -> Law:
    """Bilinear elastic-plastic bond with kinematic hardening.

    Parameters
    ----------
    k : float
        Elastic stiffness [N/m], > 0.
    yield_compression, yield_tension : float
        Yield forces [N], > 0 (tension defaults to the compression value).
    hardening : float
        Stiffness after yield k_h [N/m], 0 <= k_h < k.
    """
    fyt = yield_compression if yield_tension is None else yield_tension
    if not (k > 0 and yield_compression > 0 and fyt > 0 and 0 <= hardening < k):
        raise ValueError("elastoplastic: need k > 0, yield forces > 0 and 0 <= k_h < k")
    return Law("elastoplastic", (float(k), float(yield_compression), float(fyt),
                                 float(hardening)), name=name)
