"""Link kind ``hertz``: the Hertz point contact ``F = K d^(3/2)`` (Zhang Eqs. 1-4),
written as ``d sqrt(d)``; ``P = [K]``. Its constructors from geometry are in
:mod:`granular.laws.contact`."""

from __future__ import annotations

import math

import numba as nb

from granular.laws.base import LawKind

__all__ = ["KIND"]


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
    description="Hertz point contact F = K d^(3/2) (Zhang Eqs. 1-4)")
