"""Contact laws between neighbouring bodies.

Every law is a compression-only power law ``F = K * max(delta, 0)**n`` of the approach
``delta`` [m] (or a bonded spring that also carries tension). The constructors turn
geometry and elastic constants into ``(K, n)``; the kernel specializes the exponents
that have a cheap evaluation (n = 3/2, n = 10/9, n = 1 bonded) and uses ``pow``
otherwise.

References: Zhang, Eqs. 1-4 (Hertz), Eqs. 16-17 (Palmgren line contact), Eq. 3/45
(general power law); Johnson, *Contact Mechanics* (1985), sec. 4.2 (elliptical Hertz
contact, equivalent radius).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from granular.core.materials import Material

__all__ = [
    "LinkKind",
    "ContactLaw",
    "effective_modulus",
    "hertz_sphere_sphere",
    "hertz_sphere_flat",
    "hertz_sphere_cylinder",
    "palmgren_cylinders",
    "palmgren_cylinder_flat",
    "power_law",
    "bonded_spring",
]


class LinkKind:
    """Integer codes of link kinds, as the kernel dispatches on them."""

    POWER = 0  #: compression-only ``K d**n``, any n > 0 (as exp(n log d))
    HERTZ = 1  #: compression-only ``K d**1.5`` as ``d*sqrt(d)``
    PALMGREN = 2  #: compression-only ``K d**(10/9)`` (exponent fixed at 10/9)
    BOND = 3  #: linear spring ``K d``, tension and compression, no gap

    NAMES = {POWER: "power", HERTZ: "hertz", PALMGREN: "palmgren", BOND: "bond"}


@dataclass(frozen=True)
class ContactLaw:
    """A link force law ``F = K * delta**n`` (compression positive).

    Attributes
    ----------
    K : float
        Stiffness coefficient [N / m**n].
    n : float
        Exponent [-], > 0.
    kind : int
        One of :class:`LinkKind`; chosen from n unless given.
    name : str
        Human-readable origin, e.g. ``"hertz sphere-sphere"``.
    """

    K: float
    n: float
    kind: int
    name: str = ""

    def force(self, delta: float) -> float:
        """Force [N] at approach ``delta`` [m] (reference evaluation, not the kernel)."""
        if self.kind == LinkKind.BOND:
            return self.K * delta
        return self.K * max(delta, 0.0) ** self.n

    def energy(self, delta: float) -> float:
        """Stored elastic energy [J] at approach ``delta`` [m]."""
        if self.kind == LinkKind.BOND:
            return 0.5 * self.K * delta * delta
        return self.K * max(delta, 0.0) ** (self.n + 1.0) / (self.n + 1.0)

    def overlap_for_energy(self, energy: float) -> float:
        """Approach [m] at which the stored energy equals ``energy`` [J]."""
        if self.kind == LinkKind.BOND:
            return math.sqrt(2.0 * energy / self.K)
        return (energy * (self.n + 1.0) / self.K) ** (1.0 / (self.n + 1.0))

    def overlap_for_force(self, force: float) -> float:
        """Approach [m] that carries ``force`` [N] (static precompression)."""
        if self.kind == LinkKind.BOND:
            return force / self.K
        return (force / self.K) ** (1.0 / self.n)

    def tangent_stiffness(self, delta: float) -> float:
        """``dF/d delta`` [N/m] at approach ``delta`` [m]."""
        if self.kind == LinkKind.BOND or self.n == 1.0:
            return self.K
        return self.n * self.K * max(delta, 0.0) ** (self.n - 1.0)


def kind_for_exponent(n: float) -> int:
    """Kernel specialization for a compression-only exponent."""
    if n == 1.5:
        return LinkKind.HERTZ
    if abs(n - 10.0 / 9.0) < 1e-15:
        return LinkKind.PALMGREN
    return LinkKind.POWER


def effective_modulus(m1: Material, m2: Material | None) -> float:
    """Hertz contact modulus ``E* = [(1-nu1^2)/E1 + (1-nu2^2)/E2]^-1`` [Pa].

    ``m2=None`` is a rigid counter-body (E2 = infinity).
    """
    s = (1.0 - m1.nu**2) / m1.E
    if m2 is not None:
        s += (1.0 - m2.nu**2) / m2.E
    return 1.0 / s


def hertz_sphere_sphere(m1: Material, r1: float, m2: Material, r2: float) -> ContactLaw:
    """Two spheres of radii r1, r2 [m]: ``K = (4/3) E* sqrt(R_eff)`` (Zhang Eq. 2).

    For identical spheres this is Eq. 4, ``K = E sqrt(2R) / (3 (1 - nu^2))``.
    """
    r_eff = r1 * r2 / (r1 + r2)
    k = 4.0 / 3.0 * effective_modulus(m1, m2) * math.sqrt(r_eff)
    return ContactLaw(k, 1.5, LinkKind.HERTZ, "hertz sphere-sphere")


def hertz_sphere_flat(m1: Material, r1: float, wall: Material | None) -> ContactLaw:
    """Sphere of radius r1 [m] on a flat of ``wall`` material (None: rigid)."""
    k = 4.0 / 3.0 * effective_modulus(m1, wall) * math.sqrt(r1)
    return ContactLaw(k, 1.5, LinkKind.HERTZ, "hertz sphere-flat")


def hertz_sphere_cylinder(
    m_sphere: Material, r_sphere: float, m_cyl: Material, r_cyl: float
) -> ContactLaw:
    """Sphere [radius r_sphere, m] on the curved side of a cylinder [radius r_cyl, m].

    The contact is elliptical. Principal relative radii are ``R' = r_s r_c/(r_s + r_c)``
    (across the cylinder axis) and ``R'' = r_s`` (along it); the law uses Johnson's
    equivalent radius ``R_e = sqrt(R' R'')`` in the circular Hertz law. The ellipticity
    correction that this drops changes the force at a given approach by about 1.0 % for
    ``R''/R' = 2`` (equal radii) and 2.4 % for 3 (Johnson 1985, sec. 4.2; computed).
    """
    r1 = r_sphere * r_cyl / (r_sphere + r_cyl)
    r_e = math.sqrt(r1 * r_sphere)
    k = 4.0 / 3.0 * effective_modulus(m_sphere, m_cyl) * math.sqrt(r_e)
    return ContactLaw(k, 1.5, LinkKind.HERTZ, "hertz sphere-cylinder side")


def palmgren_cylinders(m1: Material, m2: Material | None, length: float) -> ContactLaw:
    """Parallel cylinders of length ``length`` [m] in line contact (Zhang Eqs. 16-17).

    ``F = E' l^(8/9) delta^(10/9) / 2.81`` with ``E' = 2 E*``; for identical materials
    ``E' = E/(1 - nu^2)``, which is the form of Eq. 17. The law does not depend on the
    cylinder radius (Palmgren's empirical roller formula). ``m2=None``: rigid partner.
    """
    e_pair = 2.0 * effective_modulus(m1, m2)
    k = e_pair * length ** (8.0 / 9.0) / 2.81
    return ContactLaw(k, 10.0 / 9.0, LinkKind.PALMGREN, "palmgren line contact")


def palmgren_cylinder_flat(m1: Material, wall: Material | None, length: float) -> ContactLaw:
    """Cylinder on a flat wall: the Palmgren law with the wall as the partner."""
    law = palmgren_cylinders(m1, wall, length)
    return ContactLaw(law.K, law.n, law.kind, "palmgren cylinder-flat")


def power_law(k: float, n: float, name: str = "power law") -> ContactLaw:
    """General compression-only ``F = k delta^n`` (Zhang Eq. 3 / Eq. 45), any n > 0."""
    return ContactLaw(float(k), float(n), kind_for_exponent(float(n)), name)


def bonded_spring(k: float, name: str = "bonded spring") -> ContactLaw:
    """Linear spring that carries tension and compression, ``F = k delta``."""
    return ContactLaw(float(k), 1.0, LinkKind.BOND, name)
