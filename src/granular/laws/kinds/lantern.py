"""Link kind ``lantern``: one folding unit of a kirigami lantern cell (Zhang sec. 4.2).

A unit is a ring of P petals, each a strip of length ``2a`` folded outward at its
middle crease and hinged to the uncut bands at its two ends (a "V" whose arms make the
angle theta with the cell axis, theta0 at rest). Compressing the unit by ``d`` [m]
turns every arm by the same angle::

    cos(theta) = cos(theta0) - d / (2a),      psi = theta - theta0,

so the middle crease turns by ``2 psi`` and each end hinge by ``psi``. The hinges of all
petals are lumped into one generalized moment ``Q(psi)`` [N m] that does the work
``Q dpsi``, and virtual work gives the axial force::

    F = Q(psi) dpsi/dd + F_dens = Q(psi) / (2 a sin(theta)) + k_d max(d - d_full, 0).

``Q`` is an elastic-plastic law with linear kinematic hardening in psi (the
``elastoplastic`` kind's return mapping, written in psi): elastic ``K (psi - psi_p)``
within the band ``H psi_p - Q_y <= Q <= H psi_p + Q_y``, hardening slope ``K_h`` beyond
it, ``H = K K_h / (K - K_h)``. The state is the plastic hinge rotation ``psi_p`` [rad];
it is committed at full steps and the drop of the energy function there is the
plastic work, booked as dissipated by the kernel (as for ``elastoplastic``).

The unit is fully folded at theta = 90 deg, ``d_full = 2 a cos(theta0)``. Beyond it the
kinematic map continues with its tangent there (``psi`` grows as ``d / (2a)``) and the
folded petals press on each other through their thickness: a linear densification
spring ``k_d``. In extension the map is continued with its tangent at
``theta_min`` (the petals cannot straighten past the axis), so the force stays a
smooth function of d everywhere.

``P = [a, cos(theta0), K, Q_y, K_h, k_d, theta_min, k_max, theta0, d_ext, g_ext,
1/(2a), d_full, H]`` (from theta0 on derived by the constructor, for speed: rest angle,
extension limit ``2a (cos theta0 - cos theta_min)``, ``1 / (2a sin theta_min)``,
``1/(2a)``, ``2a cos theta0`` and the back-stress modulus H), state ``S = [psi_p]``;
a bond (the cell is glued to both panels). ``k_max`` is a bound of the tangent
stiffness over the whole law, computed by the constructor
(:func:`granular.physics.kirigami.unit_law`); the time step takes it.

Validity (folding limit): the kinematic map above is exact from the extension limit
theta_min to the full fold theta = 90 deg (``d_full``); beyond it the unit is the
densification spring, the model's stated stand-in for the folded petals pressed
through their thickness (Chapter 4.2 drives its first cells into it on purpose). Neither
branch has a strain of its own to bound it (the paper's thickness is not among the
parameters), so the law is declared to hold until the unit is compressed to nothing:
no ``valid_strain``, and an approach reaching the unit's size (its rest length, the
link's spacing) is refused as bodies passing through each other. Extension below
theta_min is not judged (the run tracks the largest approach only).
"""

from __future__ import annotations

import math

import numba as nb

from granular.laws.base import Law, LawKind, increasing_inverse

__all__ = ["KIND", "P_NAMES", "lantern_law"]

P_NAMES = (("a", "m"), ("cos_theta0", "1"), ("K", "N m rad^-1"), ("Q_y", "N m"),
           ("K_h", "N m rad^-1"), ("k_d", "N m^-1"), ("theta_min", "rad"),
           ("k_max", "N m^-1"), ("theta0", "rad"), ("d_ext", "m"), ("g_ext", "m^-1"),
           ("inv_2a", "m^-1"), ("d_full", "m"), ("H", "N m rad^-1"))


@nb.njit
def lantern_map(P, l, d):
    """Hinge rotation psi [rad] of a unit compressed by d [m], and dpsi/dd [1/m]."""
    i2a = P[l, 11]
    d_full = P[l, 12]
    if d >= d_full:
        return 0.5 * math.pi - P[l, 8] + (d - d_full) * i2a, i2a
    if d <= P[l, 9]:
        # extension beyond theta_min: the map's tangent there (P[l, 10] = dpsi/dd)
        return P[l, 6] - P[l, 8] + (d - P[l, 9]) * P[l, 10], P[l, 10]
    c = P[l, 1] - d * i2a
    return math.acos(c) - P[l, 8], i2a / math.sqrt(1.0 - c * c)


@nb.njit
def _hinge_energy(K, qy, kh, psi, pp):
    """Hinge energy [J]: free energy in the band, plus the hardening branch's work."""
    H = K * kh / (K - kh)
    locked = 0.5 * H * pp * pp
    Q = K * (psi - pp)
    up = H * pp + qy
    lo = H * pp - qy
    if Q > up:
        r = psi - pp - up / K
        return locked + 0.5 * up * up / K + up * r + 0.5 * kh * r * r
    if Q < lo:
        r = psi - pp - lo / K
        return locked + 0.5 * lo * lo / K + lo * r + 0.5 * kh * r * r
    return locked + 0.5 * K * (psi - pp) * (psi - pp)


@nb.njit
def lantern_force(P, l, d, pp):
    """Axial force [N] of a unit at compression d [m] and plastic rotation pp [rad]."""
    psi, g = lantern_map(P, l, d)
    K = P[l, 2]
    H = P[l, 13]
    Q = K * (psi - pp)
    up = H * pp + P[l, 3]
    lo = H * pp - P[l, 3]
    if Q > up:
        Q = up + P[l, 4] * (psi - pp - up / K)
    elif Q < lo:
        Q = lo + P[l, 4] * (psi - pp - lo / K)
    F = Q * g
    if d > P[l, 12]:
        F += P[l, 5] * (d - P[l, 12])
    return F


@nb.njit
def lantern_energy(P, l, d, pp):
    """Stored energy [J] of a unit at compression d [m], plastic rotation pp [rad]."""
    psi, _g = lantern_map(P, l, d)
    e = _hinge_energy(P[l, 2], P[l, 3], P[l, 4], psi, pp)
    d_full = P[l, 12]
    if d > d_full:
        r = d - d_full
        e += 0.5 * P[l, 5] * r * r
    return e


@nb.njit
def _force(P, S, l, d):
    return lantern_force(P, l, d, S[l, 0])


@nb.njit
def _energy(P, S, l, d):
    return lantern_energy(P, l, d, S[l, 0])


@nb.njit
def _stiffness(P, S, l, d):  # noqa: ARG001 - a bound over the whole law
    return P[l, 7]


@nb.njit
def _update(P, S, l, d):
    # return mapping in psi: the new plastic rotation puts Q on the band's edge
    psi, _g = lantern_map(P, l, d)
    K = P[l, 2]
    qy = P[l, 3]
    H = P[l, 13]
    pp = S[l, 0]
    Q = K * (psi - pp)
    if Q > H * pp + qy:
        S[l, 0] = (K * psi - qy) / (K + H)
    elif Q < H * pp - qy:
        S[l, 0] = (K * psi + qy) / (K + H)
    return None


@nb.njit
def _loading_energy(P, l, d):
    return lantern_energy(P, l, d, 0.0)


@nb.njit
def _loading_force(P, l, d):
    return lantern_force(P, l, d, 0.0)


_energy_inverse = increasing_inverse(_loading_energy)
_force_inverse = increasing_inverse(_loading_force)


@nb.njit
def _d_energy(P, l, e):
    # monotone compression from the unloaded state: the work is the energy function at
    # the initial state (the hardening branch is the loading path), increasing in d
    if e <= 0.0:
        return 0.0
    lo = 0.0
    hi = P[l, 12]
    while lantern_energy(P, l, hi, 0.0) < e:
        lo = hi
        hi = 2.0 * hi + 1e-6
        if hi > 1e3:
            return math.inf
    return _energy_inverse(P, l, e, lo, hi)


@nb.njit
def _d_force(P, l, F):
    # smallest compression carrying F on the loading path (the force is not monotone:
    # the fold softens geometrically), then the densification branch
    if F <= 0.0:
        return 0.0
    d_full = P[l, 12]
    n = 400
    prev = 0.0
    for i in range(1, n + 1):
        x = d_full * i / n
        if lantern_force(P, l, x, 0.0) >= F:
            return _force_inverse(P, l, F, prev, x)
        prev = x
    return _force_inverse(P, l, F, d_full, d_full + F / P[l, 5])


def lantern_law(a: float, cos_theta0: float, K: float, Q_y: float, K_h: float, k_d: float,
               theta_min: float, k_max: float, plastic_rotation: float = 0.0,
               name: str = "lantern unit") -> Law:
    """The law of one folding unit from its geometry and hinge law (SI units, angles in
    rad); the derived columns of ``P`` (see the module docstring) are formed here.

    Parameters
    ----------
    a : float
        Half petal length [m].
    cos_theta0 : float
        Cosine of the rest angle of the arms with the cell axis.
    K, Q_y, K_h : float
        Hinge stiffness [N m/rad], yield moment [N m], hardening [N m/rad], all petals.
    k_d : float
        Densification stiffness [N/m].
    theta_min : float
        Smallest arm angle [rad] (extension limit).
    k_max : float
        Bound of the tangent stiffness over the whole law [N/m] (the time step's).
    plastic_rotation : float
        Initial plastic hinge rotation [rad].
    """
    d_ext = 2.0 * a * (cos_theta0 - math.cos(theta_min))
    H = K * K_h / (K - K_h)
    return Law("lantern", (a, cos_theta0, K, Q_y, K_h, k_d, theta_min, k_max,
                           math.acos(cos_theta0), d_ext,
                           1.0 / (2.0 * a * math.sin(theta_min)), 1.0 / (2.0 * a),
                           2.0 * a * cos_theta0, H),
               (float(plastic_rotation),), name=name)


KIND = LawKind(
    name="lantern", params=P_NAMES, n_state=1, state_names=("plastic_hinge_rotation",),
    bonded=True, force=_force, energy=_energy, stiffness=_stiffness, update=_update,
    approach_for_energy=_d_energy, approach_for_force=_d_force,
    validity="folding map exact to the full fold, then densification, to the unit's "
             "rest length",
    description="kirigami lantern folding unit: petals folding at elastic-plastic hinges "
                "(virtual work), then densification (Zhang sec. 4.2)")
