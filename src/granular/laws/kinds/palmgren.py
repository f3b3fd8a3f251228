"""Link kind ``palmgren``: Palmgren's line contact of parallel cylinders ``F = K
d^(10/9)`` (Zhang Eqs. 16-17); ``P = [K]``. Its constructors from geometry are in
:mod:`granular.laws.contact`.

Validity: like Hertz's, a small-contact law (a contact strip of half-width ``b << R`` on
bodies that act as half-spaces; Palmgren fitted it to rollers under working loads).
The chord of the overlap gives ``b^2`` of the order of ``R* d``, so the same bound as
Hertz's, ``b / R = 0.1``, is an approach of 1 % of the centre distance at touch
(:data:`granular.laws.kinds.hertz.SMALL_CONTACT_STRAIN`).
"""

from __future__ import annotations

import math

import numba as nb

from granular.laws.base import LawKind
from granular.laws.fastpow import power as _fpow
from granular.laws.kinds.hertz import SMALL_CONTACT_STRAIN

__all__ = ["KIND", "N_PALMGREN"]

N_PALMGREN = 10.0 / 9.0


@nb.njit
def _palmgren_force(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        return P[l, 0] * d * math.exp(math.log(d) * (1.0 / 9.0))
    return 0.0


@nb.njit
def _palmgren_force_simd(P, S, l, d):  # noqa: ARG001
    # the vectorizable power, as for the power kind
    return P[l, 0] * _fpow(d, N_PALMGREN)


@nb.njit
def _palmgren_energy(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        return P[l, 0] * d ** (N_PALMGREN + 1.0) / (N_PALMGREN + 1.0)
    return 0.0


@nb.njit
def _palmgren_stiffness(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        return N_PALMGREN * P[l, 0] * math.exp((N_PALMGREN - 1.0) * math.log(d))
    return 0.0


@nb.njit
def _palmgren_d_energy(P, l, e):
    return (e * (N_PALMGREN + 1.0) / P[l, 0]) ** (1.0 / (N_PALMGREN + 1.0))


@nb.njit
def _palmgren_d_force(P, l, F):
    return (F / P[l, 0]) ** (1.0 / N_PALMGREN)


KIND = LawKind(
    name="palmgren", params=(("K", "N m^-10/9"),),
    force=_palmgren_force, energy=_palmgren_energy, stiffness=_palmgren_stiffness,
    approach_for_energy=_palmgren_d_energy, approach_for_force=_palmgren_d_force,
    force_simd=_palmgren_force_simd, valid_strain=SMALL_CONTACT_STRAIN,
    validity="Palmgren line contact of a narrow strip, b << R: holds to b/R = 0.1, an "
             "approach of 1 % of the centre distance",
    description="Palmgren line contact F = K d^(10/9) (Zhang Eqs. 16-17)")
