"""Link kind ``bond``: a linear bonded spring ``F = K d``, tension and compression,
the gap ignored; ``P = [K]`` (the internal springs of layered particles).

Validity: a linear spring stands for a piece of elastic solid at small strain (a layer of
a composite particle: its size is the layer's thickness), so it holds to a strain
``d / size`` of :data:`granular.laws.kinds.power.LINEAR_STRAIN` (10 %).
"""

from __future__ import annotations

import math

import numba as nb

from granular.laws.base import Law, LawKind
from granular.laws.kinds.power import LINEAR_STRAIN

__all__ = ["KIND", "bonded_spring"]


@nb.njit
def _bond_force(P, S, l, d):  # noqa: ARG001
    return P[l, 0] * d


@nb.njit
def _bond_energy(P, S, l, d):  # noqa: ARG001
    return 0.5 * P[l, 0] * d * d


@nb.njit
def _bond_stiffness(P, S, l, d):  # noqa: ARG001
    return P[l, 0]


@nb.njit
def _bond_d_energy(P, l, e):
    return math.sqrt(2.0 * e / P[l, 0])


@nb.njit
def _bond_d_force(P, l, F):
    return F / P[l, 0]


def bonded_spring(k: float, name: str = "bonded spring") -> Law:
    """Linear spring that carries tension and compression, ``F = k delta``."""
    return Law("bond", (float(k),), name=name)


KIND = LawKind(
    name="bond", params=(("K", "N m^-1"),), bonded=True,
    force=_bond_force, energy=_bond_energy, stiffness=_bond_stiffness,
    approach_for_energy=_bond_d_energy, approach_for_force=_bond_d_force,
    valid_strain=LINEAR_STRAIN,
    validity="a linear spring for an elastic solid at small strain: holds to 10 % of its "
             "length",
    description="linear bonded spring F = K d (tension and compression)")
