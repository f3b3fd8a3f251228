"""Link kind ``power``: the compression-only power law ``F = K d^n`` of Zhang Eq. 3/45,
any n > 0 (n < 1 softens: the stiffness is unbounded at first touch).

``P = [K, n]``. :func:`power_law` gives the Hertz or Palmgren kind when n is their
exponent (their closed forms are faster). In a scene: ``{k, n}`` or ``{law: power, k,
n}``.

Validity: a phenomenological law with no contact geometry of its own (a fitted contact,
a linear penalty contact of two flat faces, Eq. 45's softening contacts), so the bound
is that of small-strain elasticity of the bodies it joins: an approach of
:data:`LINEAR_STRAIN` = 10 % of the size (the centre distance at touch). For n = 1 this
is literally the strain of the spring's length; at 10 % the linear theory under any
such law is gone. (A power law with Hertz's or Palmgren's exponent is of their kind and
takes their tighter small-contact bound.)
"""

from __future__ import annotations

import math

import numba as nb

from granular.base.checks import in_range, mapping, positive, required
from granular.laws.base import Law, LawKind
from granular.laws.fastpow import power as _fpow
from granular.laws.kinds.palmgren import N_PALMGREN

__all__ = ["KIND", "LINEAR_STRAIN", "power_law"]

#: approach / size at which a law resting on small-strain elasticity is gone (10 %
#: engineering strain); the power, bond and elastic-plastic kinds take it
LINEAR_STRAIN = 0.1


@nb.njit
def _power_force(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        # exp(n log d): a little cheaper than libm's pow in numba, and d > 0 here
        return P[l, 0] * math.exp(P[l, 1] * math.log(d))
    return 0.0


@nb.njit
def _power_force_simd(P, S, l, d):  # noqa: ARG001
    # the vectorizable power (0 for d <= 0), for the plain-chain loop: there it runs as
    # SIMD code, 2.4 against 7.2 ns per link (numba 0.68, this AVX-512 machine)
    return P[l, 0] * _fpow(d, P[l, 1])


@nb.njit
def _power_energy(P, S, l, d):  # noqa: ARG001
    if d > 0.0:
        n = P[l, 1]
        return P[l, 0] * d ** (n + 1.0) / (n + 1.0)
    return 0.0


@nb.njit
def _power_stiffness(P, S, l, d):  # noqa: ARG001
    K = P[l, 0]
    n = P[l, 1]
    if n == 1.0:
        return K
    if d > 0.0:
        return n * K * math.exp((n - 1.0) * math.log(d))
    # an unloaded contact adds no stiffness
    return 0.0


@nb.njit
def _power_d_energy(P, l, e):
    n = P[l, 1]
    return (e * (n + 1.0) / P[l, 0]) ** (1.0 / (n + 1.0))


@nb.njit
def _power_d_force(P, l, F):
    return (F / P[l, 0]) ** (1.0 / P[l, 1])


@nb.njit
def _power_softening(P, l):
    return P[l, 1] < 1.0


def power_law(k: float, n: float, name: str = "power law") -> Law:
    """General compression-only ``F = k delta^n`` (Zhang Eq. 3 / Eq. 45), any n > 0."""
    n = float(n)
    if n == 1.5:
        return Law("hertz", (float(k),), name=name)
    if abs(n - N_PALMGREN) < 1e-15:
        return Law("palmgren", (float(k),), name=name)
    return Law("power", (float(k), n), name=name)


def parse(spec: dict, key: str) -> Law:
    """A scene's ``{k, n}`` entry (``k`` [N/m^n] > 0, ``n`` in (0, 10])."""
    d = mapping(spec, key, {"law", "k", "n"})
    k = positive(required(d, "k", key, "N/m^n, > 0"), f"{key}.k", "N/m^n")
    n = in_range(required(d, "n", key, "exponent in (0, 10]"), f"{key}.n", 0.0, 10.0, "-",
                 lo_open=True)
    return power_law(k, n, "power law (scene)")


KIND = LawKind(
    name="power", params=(("K", "N m^-n"), ("n", "1")),
    force=_power_force, energy=_power_energy, stiffness=_power_stiffness,
    approach_for_energy=_power_d_energy, approach_for_force=_power_d_force,
    softening=_power_softening, force_simd=_power_force_simd, parse=parse,
    valid_strain=LINEAR_STRAIN,
    validity="a contact law on small-strain elasticity: holds to an approach of 10 % of "
             "the centre distance",
    description="compression-only power law F = K d^n (Zhang Eq. 3/45)")
