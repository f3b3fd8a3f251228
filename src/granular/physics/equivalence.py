"""Equivalent systems of Hertzian sphere chains (Zhang, Chapter 3, sec. 3.1.1, Eqs. 28-43).

Governing equation (Eq. 28)
---------------------------
A chain of identical spheres (radius R, Young's modulus E, density rho, Poisson's ratio
nu) with Hertz contacts obeys ``m u_i'' = K [d_{i-1}^(3/2) - d_i^(3/2)]`` with
``K = E sqrt(2R) / (3 (1 - nu^2))`` (Eq. 4) and ``m = (4/3) pi R^3 rho``. Dividing by m
gives Eq. 28 (gamma = 0, the idealized system),

    u_i'' = beta [(u_{i-1} - u_i)^(3/2) - (u_i - u_{i+1})^(3/2)],

    beta = K / m = E / (2 sqrt(2) pi rho (1 - nu^2)) * R^(-5/2)       [m^(-1/2) s^(-2)].

With Nesterenko's sound-speed parameter ``c^2 = 2E / (pi rho (1 - nu^2))`` (Eq. 5, the
``c = sqrt(E*/rho)`` of Eq. 28 read with ``E* = 2E / (pi (1 - nu^2))``) this is
``beta = c^2 R^(-5/2) / (4 sqrt(2))``, and the nondimensional variables of Eq. 30
(``u/2R``, ``t c/2R``) turn Eq. 28 into Eq. 31 with a unit coefficient. A sphere on a
rigid flat has ``K_w = (4/3) E/(1 - nu^2) sqrt(R)``, so ``K_w / m = 2 sqrt(2) beta``: the
wall contact scales with beta too.

Consequences used in this chapter
---------------------------------
* **Generalized equivalence** (sec. 3.1.1 (1)): two chains with equal beta, equal
  particle number and end condition and an identical striker moving at the same v_i
  obey the *same* ODE with the same initial data, so every particle has the same u(t)
  and v(t) in absolute time. Given a material and a reference system this fixes the
  diameter: ``D = D_ref (c / c_ref)^(4/5)`` (:func:`generalized_diameter`).
* **Restricted equivalence** (sec. 3.1.1 (2)): equal c and equal R imply equal beta and
  in addition equal solitary-wave speed (Eq. 37) and width (Eq. 43).
* **v_i -> v_m -> V_s route** (Eqs. 38-42, 37): the virial theorem gives
  ``E_k/E_p = 5/4`` in the solitary wave, so with the whole striker energy
  ``E_t = m v_i^2 / 2`` in the wave ``E_k = (5/9) E_t`` (Eq. 39); the central particle of
  the cos^4 hump carries ``E_k / (1 + 2 cos^8(pi/4))`` (Eq. 41, the two neighbours at
  a distance 2R sit at cos^4(pi/4) of the peak velocity, the others outside the support
  are neglected). Hence ``v_m = v_i sqrt((5/9) / (1 + 2 cos^8(pi/4))) = (2 sqrt(10)/9) v_i``
  (Eq. 42, 0.7027 v_i), and ``V_s = (16/25)^(1/5) c^(4/5) v_m^(1/5)`` (Eq. 37 in
  dimensional form, Eq. 10).
* **Width** (Eq. 43): ``L_s = (5 pi / sqrt(10)) 2R`` (about 10 R), independent of
  material and amplitude.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from granular.base.errors import SceneError
from granular.base.materials import Material
from granular.physics import theory

__all__ = [
    "BETA_PREFACTOR",
    "VM_OVER_VI",
    "beta",
    "beta_of",
    "sound_speed",
    "striker_vm",
    "speed_from_impact",
    "speed_from_vm",
    "width",
    "generalized_diameter",
    "RestrictedCheck",
    "restricted_equivalence",
    "equivalence_error",
    "map_coordinates",
    "beta_line",
]

#: ``beta = BETA_PREFACTOR * E / (rho (1 - nu^2)) * R^(-5/2)`` (Eq. 28).
BETA_PREFACTOR: float = 1.0 / (2.0 * math.sqrt(2.0) * math.pi)

#: Eq. 42: ``v_m / v_i`` for a striker identical to the chain particles, 2 sqrt(10)/9.
VM_OVER_VI: float = math.sqrt((5.0 / 9.0) / (1.0 + 2.0 * math.cos(math.pi / 4.0) ** 8))


def _check_positive(x: float, key: str, unit: str) -> float:
    v = float(x)
    if not (math.isfinite(v) and v > 0.0):
        raise SceneError(key, f"must be a finite number > 0 ({unit}), got {x!r}")
    return v


def beta(E: float, rho: float, nu: float, R: float) -> float:
    """Coefficient beta of Eq. 28 [m^(-1/2) s^(-2)].

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    rho : float
        Density [kg/m^3].
    nu : float
        Poisson's ratio [-], in (-1, 0.5).
    R : float
        Sphere radius [m].
    """
    _check_positive(E, "E", "Pa")
    _check_positive(rho, "rho", "kg/m^3")
    _check_positive(R, "R", "m")
    if not -1.0 < nu < 0.5:
        raise SceneError("nu", f"must be in (-1, 0.5), got {nu!r}")
    return BETA_PREFACTOR * E / (rho * (1.0 - nu * nu)) * R ** -2.5


def beta_of(material: Material, diameter: float) -> float:
    """beta [m^(-1/2) s^(-2)] of spheres of ``material`` and ``diameter`` [m]."""
    _check_positive(diameter, "diameter", "m")
    return beta(material.E, material.rho, material.nu, 0.5 * diameter)


def sound_speed(material: Material) -> float:
    """Nesterenko's c = sqrt(2E / (pi rho (1 - nu^2))) [m/s] (Eq. 5; c of Eqs. 30-37)."""
    return theory.hertz_c(material.E, material.rho, material.nu)


def striker_vm(v_i: float | np.ndarray) -> float | np.ndarray:
    """Maximum particle velocity v_m [m/s] of the wave an identical striker at v_i makes.

    Eqs. 39-42: ``v_m = v_i sqrt((5/9) / (1 + 2 cos^8(pi/4)))``.
    """
    out = VM_OVER_VI * np.asarray(v_i, dtype=float)
    return float(out) if out.ndim == 0 else out


def speed_from_vm(v_m: float | np.ndarray, c: float) -> float | np.ndarray:
    """Solitary-wave speed [m/s] at maximum particle velocity v_m [m/s] (Eq. 37)."""
    return theory.solitary_speed(v_m, c, 1.5)


def speed_from_impact(material: Material, v_i: float | np.ndarray) -> float | np.ndarray:
    """Theory speed [m/s] of the wave an identical striker at v_i [m/s] launches.

    The route of Table 3's theory column: Eq. 42 for v_m, then Eq. 37 with c of Eq. 5.
    """
    return speed_from_vm(striker_vm(v_i), sound_speed(material))


def width(diameter: float) -> float:
    """Spatial width L_s [m] of the solitary wave, Eq. 43: ``(5 pi / sqrt(10)) * 2R``."""
    _check_positive(diameter, "diameter", "m")
    return theory.solitary_width(diameter, 1.5)


def generalized_diameter(material: Material, reference: Material,
                         reference_diameter: float) -> float:
    """Diameter [m] of ``material`` spheres whose chain is generalized-equivalent to the
    reference chain (equal beta of Eq. 28).

    ``beta ~ c^2 R^(-5/2)``, so ``D = D_ref (c / c_ref)^(4/5)``.

    Parameters
    ----------
    material : Material
        The material to size.
    reference : Material
        Material of the reference chain.
    reference_diameter : float
        Sphere diameter of the reference chain [m].
    """
    _check_positive(reference_diameter, "reference_diameter", "m")
    ratio = (material.E / (material.rho * (1.0 - material.nu**2))) / (
        reference.E / (reference.rho * (1.0 - reference.nu**2)))
    return reference_diameter * ratio**0.4


@dataclass(frozen=True)
class RestrictedCheck:
    """How close two sphere chains are to restricted equivalence (equal c and R).

    Attributes
    ----------
    c_a, c_b : float
        Sound-speed parameters c of Eq. 5 [m/s].
    rel_dc : float
        ``c_b / c_a - 1``.
    rel_dR : float
        ``R_b / R_a - 1``.
    rel_dbeta : float
        ``beta_b / beta_a - 1`` (restricted implies generalized).
    rel_dV : float
        Relative difference of the theory speeds at equal v_i (Eq. 37 with Eq. 42):
        ``(c_b / c_a)^(4/5) - 1``.
    rel_dL : float
        Relative difference of the widths (Eq. 43): ``R_b / R_a - 1``.
    rtol : float
        Tolerance used for ``equivalent``.
    equivalent : bool
        ``|rel_dc| <= rtol`` and ``|rel_dR| <= rtol``.
    """

    c_a: float
    c_b: float
    rel_dc: float
    rel_dR: float
    rel_dbeta: float
    rel_dV: float
    rel_dL: float
    rtol: float
    equivalent: bool


def restricted_equivalence(a: Material, diameter_a: float, b: Material, diameter_b: float,
                           rtol: float = 1e-9) -> RestrictedCheck:
    """Whether chains of ``a`` and ``b`` spheres are restricted-equivalent, and by how much
    they differ.

    Parameters
    ----------
    a, b : Material
    diameter_a, diameter_b : float
        Sphere diameters [m].
    rtol : float
        Relative tolerance on c and R (> 0). Real material pairs are never equal to
        1e-9; pass a design tolerance (e.g. 0.01) to ask "equivalent within 1 %".
    """
    _check_positive(rtol, "rtol", "-")
    ca, cb = sound_speed(a), sound_speed(b)
    dc = cb / ca - 1.0
    dR = _check_positive(diameter_b, "diameter_b", "m") / _check_positive(
        diameter_a, "diameter_a", "m") - 1.0
    dbeta = beta_of(b, diameter_b) / beta_of(a, diameter_a) - 1.0
    return RestrictedCheck(c_a=ca, c_b=cb, rel_dc=dc, rel_dR=dR, rel_dbeta=dbeta,
                           rel_dV=(cb / ca) ** 0.8 - 1.0, rel_dL=dR, rtol=rtol,
                           equivalent=abs(dc) <= rtol and abs(dR) <= rtol)


def equivalence_error(v_a: np.ndarray, v_b: np.ndarray) -> float:
    """Equivalence error ``max |v_a - v_b| / v_m`` of two velocity records.

    Parameters
    ----------
    v_a, v_b : ndarray, same shape (R, P)
        Particle velocities [m/s] of the two systems at the same sample times.

    Returns
    -------
    float
        Largest absolute difference over samples and particles divided by the largest
        particle speed of system a (v_m of the record).
    """
    v_a = np.asarray(v_a, dtype=float)
    v_b = np.asarray(v_b, dtype=float)
    if v_a.shape != v_b.shape:
        raise ValueError(f"records differ in shape: {v_a.shape} vs {v_b.shape}")
    vm = float(np.max(np.abs(v_a)))
    if vm == 0.0:
        raise ValueError("system a does not move")
    return float(np.max(np.abs(v_a - v_b))) / vm


def map_coordinates(c: float | np.ndarray, R: float | np.ndarray, v_m: float,
                    tau: float) -> tuple[np.ndarray, np.ndarray]:
    """Mechanism-map coordinates of sec. 3.2.1 (Fig. 18a).

    Parameters
    ----------
    c : float or ndarray
        Sound-speed parameter [m/s].
    R : float or ndarray
        Sphere radius [m].
    v_m : float
        Maximum particle velocity [m/s] (from v_i by Eq. 42).
    tau : float
        The unit time of the normalized radius [s].

    Returns
    -------
    R_bar, V_bar : ndarray
        ``R / (v_m tau)`` and ``V_s / c`` with V_s of Eq. 37.
    """
    c, R = np.broadcast_arrays(np.asarray(c, dtype=float), np.asarray(R, dtype=float))
    return R / (v_m * tau), np.asarray(speed_from_vm(v_m, c)) / c


def beta_line(beta_value: float, R_bar: np.ndarray, v_m: float, tau: float) -> np.ndarray:
    """V_s/c along the line of constant beta in the map of :func:`map_coordinates`.

    ``c^2 = 4 sqrt(2) beta R^(5/2)`` on the line, so ``V_s/c ~ R^(-1/4)``.
    """
    R = np.asarray(R_bar, dtype=float) * v_m * tau
    c = np.sqrt(4.0 * math.sqrt(2.0) * beta_value * R**2.5)
    return np.asarray(speed_from_vm(v_m, c)) / c
