"""Link kind ``hertz``: the Hertz point contact ``F = K d^(3/2)`` (Zhang Eqs. 1-4),
written as ``d sqrt(d)``; ``P = [K]``. Its constructors from geometry are in
:mod:`granular.laws.contact`.

Validity: Hertz's is a theory of a small contact, a contact radius ``a << R``, so that
each body is an elastic half-space near the contact and strains are small. With
``a^2 = R* d`` (``R*`` the effective radius), for two equal spheres (``R* = R/2``,
centre distance 2R) and for a sphere on a flat (``R* = R``, centre to flat R) alike
``d / size = (a / R)^2``, the size being the centre distance at touch. The law is taken
to hold to ``a / R = 0.1``, the usual bound of the half-space assumption:
:data:`SMALL_CONTACT_STRAIN` = 1 % of the size. (Yield is not judged: it needs a yield
stress the materials do not carry.)
"""

from __future__ import annotations

import math

import numba as nb

from granular.laws.base import LawKind

__all__ = ["KIND", "SMALL_CONTACT_STRAIN"]

#: approach / size at which a Hertz-type (small-contact) law's basis is gone:
#: (a/R)^2 at a/R = 0.1 (see the module docstring); Palmgren's line contact takes it too
SMALL_CONTACT_STRAIN = 0.01


@nb.njit
def _hertz_force(P, S, l, d):  # noqa: ARG001
    dp = max(d, 0.0)
    return P[l, 0] * dp * math.sqrt(dp)


@nb.njit
def _hertz_energy(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        return 0.4 * P[l, 0] * d * d * math.sqrt(d)
    return 0.0


@nb.njit
def _hertz_stiffness(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        return 1.5 * P[l, 0] * math.exp((1.5 - 1.0) * math.log(d))
    return 0.0


@nb.njit
def _hertz_d_energy(P, l, e):
    return (e * (1.5 + 1.0) / P[l, 0]) ** (1.0 / (1.5 + 1.0))


@nb.njit
def _hertz_d_force(P, l, F):
    return (F / P[l, 0]) ** (1.0 / 1.5)


KIND = LawKind(
    name="hertz", params=(("K", "N m^-1.5"),),
    force=_hertz_force, energy=_hertz_energy, stiffness=_hertz_stiffness,
    approach_for_energy=_hertz_d_energy, approach_for_force=_hertz_d_force,
    valid_strain=SMALL_CONTACT_STRAIN,
    validity="Hertz small-contact theory, a << R: holds to a/R = 0.1, an approach of 1 % "
             "of the centre distance",
    description="Hertz point contact F = K d^(3/2) (Zhang Eqs. 1-4)")
