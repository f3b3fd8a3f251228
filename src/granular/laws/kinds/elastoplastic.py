"""Link kind ``elastoplastic``: a bilinear elastic-plastic bond with kinematic hardening.

Elastic stiffness k, yield forces in compression and tension, hardening stiffness
k_h < k after yield; unloading is elastic, so a yielded spring keeps a residual
deformation, and reloading yields again where the shifted yield band says.
``P = [k, F_yc, F_yt, k_h]``, state ``S = [d_p]`` (plastic deformation [m]). The back
force is ``H d_p`` with ``H = k k_h / (k - k_h)`` (linear kinematic hardening): the
elastic band is ``H d_p - F_yt <= F <= H d_p + F_yc``. In a scene: ``{law:
elastoplastic, k, yield_force[, yield_tension, hardening]}``.

Validity: a bilinear spring with linear kinematics (the plastic deformation adds to the
elastic one, no change of the section): small-strain plasticity, which holds to a
strain ``d / size`` of :data:`granular.laws.kinds.power.LINEAR_STRAIN` (10 %); beyond it
the bar's shortening changes its own stiffness and yield force.
"""

from __future__ import annotations

import math

import numba as nb

from granular.base.checks import in_range, mapping, positive, required
from granular.laws.base import Law, LawKind
from granular.laws.kinds.power import LINEAR_STRAIN

__all__ = ["KIND", "elastoplastic"]


@nb.njit
def _ep_force(P, S, l, d):
    k = P[l, 0]
    kh = P[l, 3]
    dp = S[l, 0]
    H = k * kh / (k - kh)
    F = k * (d - dp)
    up = H * dp + P[l, 1]
    lo = H * dp - P[l, 2]
    if F > up:
        return up + kh * (d - dp - up / k)
    if F < lo:
        return lo + kh * (d - dp - lo / k)
    return F


@nb.njit
def _ep_energy(P, S, l, d):
    # free energy k (d - d_p)^2 / 2 + H d_p^2 / 2 in the band; beyond it, plus the work
    # of the hardening branch at fixed state (the force above is its derivative)
    k = P[l, 0]
    kh = P[l, 3]
    dp = S[l, 0]
    H = k * kh / (k - kh)
    locked = 0.5 * H * dp * dp
    F = k * (d - dp)
    up = H * dp + P[l, 1]
    lo = H * dp - P[l, 2]
    if F > up:
        r = d - dp - up / k
        return locked + 0.5 * up * up / k + up * r + 0.5 * kh * r * r
    if F < lo:
        r = d - dp - lo / k
        return locked + 0.5 * lo * lo / k + lo * r + 0.5 * kh * r * r
    return locked + 0.5 * k * (d - dp) * (d - dp)


@nb.njit
def _ep_stiffness(P, S, l, d):  # noqa: ARG001
    return P[l, 0]


@nb.njit
def _ep_update(P, S, l, d):
    # return mapping: the new plastic deformation puts the force on the band's edge
    k = P[l, 0]
    kh = P[l, 3]
    dp = S[l, 0]
    H = k * kh / (k - kh)
    F = k * (d - dp)
    if F > H * dp + P[l, 1]:
        S[l, 0] = (k * d - P[l, 1]) / (k + H)
    elif F < H * dp - P[l, 2]:
        S[l, 0] = (k * d + P[l, 2]) / (k + H)
    return None


@nb.njit
def _ep_d_energy(P, l, e):
    return math.sqrt(2.0 * e / P[l, 0])


@nb.njit
def _ep_d_force(P, l, F):
    k = P[l, 0]
    if F <= P[l, 1]:
        return F / k
    kh = P[l, 3]
    return P[l, 1] / k + (F - P[l, 1]) / kh if kh > 0.0 else math.inf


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


def parse(spec: dict, key: str) -> Law:
    """A scene's ``{law: elastoplastic, k, yield_force[, yield_tension, hardening]}``."""
    d = mapping(spec, key, {"law", "k", "yield_force", "yield_tension", "hardening"})
    k = positive(required(d, "k", key, "N/m, > 0"), f"{key}.k", "N/m")
    fy = positive(required(d, "yield_force", key, "N, > 0"), f"{key}.yield_force", "N")
    fyt = positive(d.get("yield_tension", fy), f"{key}.yield_tension", "N")
    kh = in_range(d.get("hardening", 0.0), f"{key}.hardening", 0.0, k, "N/m", hi_open=True)
    return elastoplastic(k, fy, fyt, kh, "elastic-plastic spring (scene)")


KIND = LawKind(
    name="elastoplastic", params=(("k", "N m^-1"), ("F_yc", "N"), ("F_yt", "N"),
                                  ("k_h", "N m^-1")),
    n_state=1, state_names=("plastic_deformation",), bonded=True,
    force=_ep_force, energy=_ep_energy, stiffness=_ep_stiffness, update=_ep_update,
    approach_for_energy=_ep_d_energy, approach_for_force=_ep_d_force, parse=parse,
    valid_strain=LINEAR_STRAIN,
    validity="small-strain (bilinear) plasticity of a bar: holds to 10 % of its length",
    description="bilinear elastic-plastic spring with kinematic hardening (residual "
                "deformation after yield)")
