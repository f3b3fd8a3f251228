"""Composite (core-shell and sandwich) cylinders of Zhang Chapter 2.

Three things live here:

1. **Particles.** :class:`CompositeCylinder` is a cylinder of nested layers (core first)
   with outer diameter a and length l. Its total mass is Eq. 20 (summed over layers) and
   its effective modulus Eq. 18, ``E_e = sum_k w_k E_k`` with weights that add to one.

   *Weights.* Write ``rho = r_in / r_out`` for the radius ratio of a core of radius R in a
   shell of thickness t, ``rho = 1/(1 + zeta)``. The core weights of the dissertation are

   * S-W, strong shell (Eq. 26): ``f_c = (1 + zeta)^(-3/2) = rho^(3/2)``;
   * W-S, weak shell (Eq. 27): ``f_c = (1 + 3 zeta)^(-1/2) = (rho / (3 - 2 rho))^(1/2)``.

   Both are a *cumulative weight* ``h(rho)`` with ``h(0) = 0`` and ``h(1) = 1``: the
   weight of everything inside radius r. The sandwich rule (our choice; the
   dissertation gives none) applies the same cumulative weight to every layer
   boundary, ``w_k = h(r_k / r_out) - h(r_(k-1) / r_out)``, with h chosen by the
   shell: ``rho^(3/2)`` when the shell is the stiffer material of the shell and its
   neighbour (S-W-S), the Eq. 27 form when it is the softer one (W-S-W). Because the
   weights telescope, giving two adjacent layers the same material merges their weights
   exactly, so the rule *is* Eq. 26 or 27 in every two-layer limit (tested), and it
   reduces to the homogeneous modulus when all layers are alike.

   The contact law is Palmgren's (Eq. 17) with E_e and the shell's Poisson ratio: the
   contact surfaces are shell material, and Eq. 17 carries a single nu.

2. **Long-wave theory for the exponent 10/9** (Eqs. 21-25), :func:`speed_theory` and
   :func:`speed_eq25`; derivation in :func:`speed_theory`.

3. **A layer-resolving reduced model** (:func:`layered_chain`), a stand-in for the
   dissertation's FE model in Figs. 9, 10, 12, 13; see its docstring.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from granular.base.errors import SceneError
from granular.base.materials import Material
from granular.core.system import System
from granular.laws.contact import (
    bonded_spring,
    hertz_sphere_cylinder,
    palmgren_cylinder_flat,
    palmgren_cylinders,
    power_law,
)

__all__ = [
    "N_PALMGREN",
    "CompositeCylinder",
    "core_shell",
    "sandwich",
    "solid",
    "h_strong_shell",
    "h_weak_shell",
    "f_core",
    "speed_theory",
    "speed_eq25",
    "strain_from_force",
    "LayeredChain",
    "layered_chain",
]

N_PALMGREN = 10.0 / 9.0
RULES = ("strong_shell", "weak_shell")


# ----------------------------------------------------------------------------- weights
def h_strong_shell(rho: float | np.ndarray) -> float | np.ndarray:
    """Cumulative weight of a strong shell, ``rho^(3/2)`` (Eq. 26 with rho = 1/(1+zeta))."""
    return np.asarray(rho, dtype=float) ** 1.5


def h_weak_shell(rho: float | np.ndarray) -> float | np.ndarray:
    """Cumulative weight of a weak shell, ``sqrt(rho/(3 - 2 rho))`` (Eq. 27)."""
    rho = np.asarray(rho, dtype=float)
    return np.sqrt(rho / (3.0 - 2.0 * rho))


_H = {"strong_shell": h_strong_shell, "weak_shell": h_weak_shell}


def f_core(zeta: float | np.ndarray, rule: str) -> float | np.ndarray:
    """Core coefficient f_c(zeta) of Eq. 26 (``strong_shell``) or Eq. 27 (``weak_shell``)."""
    zeta = np.asarray(zeta, dtype=float)
    if rule == "strong_shell":
        return (1.0 + zeta) ** -1.5
    if rule == "weak_shell":
        return (1.0 + 3.0 * zeta) ** -0.5
    raise ValueError(f"rule must be one of {RULES}, got {rule!r}")


# ----------------------------------------------------------------------------- particle
@dataclass(frozen=True)
class CompositeCylinder:
    """A cylinder of nested layers, core first.

    Attributes
    ----------
    label : str
        Configuration name, e.g. ``"S-W"``.
    materials : tuple of Material, shape (K,)
        Layer materials from the core outward; the last is the shell.
    radii : tuple of float, shape (K,)
        Outer radius of each layer [m], increasing; ``radii[-1] = a/2``.
    length : float
        Cylinder length l [m].
    rule : str
        ``"strong_shell"`` (Eq. 26 weights) or ``"weak_shell"`` (Eq. 27 weights).
    """

    label: str
    materials: tuple[Material, ...]
    radii: tuple[float, ...]
    length: float
    rule: str

    def __post_init__(self) -> None:
        if len(self.materials) != len(self.radii) or not self.materials:
            raise ValueError("materials and radii must be non-empty and of equal length")
        r = np.asarray(self.radii)
        if np.any(r <= 0) or np.any(np.diff(r) <= 0):
            raise ValueError(f"layer radii must be > 0 and increasing, got {self.radii}")
        if self.rule not in RULES:
            raise ValueError(f"rule must be one of {RULES}, got {self.rule!r}")
        if not self.length > 0:
            raise ValueError("length must be > 0")

    # -- geometry and mass
    @property
    def n_layers(self) -> int:
        return len(self.materials)

    @property
    def diameter(self) -> float:
        """Outer diameter a [m]."""
        return 2.0 * self.radii[-1]

    @property
    def layer_masses(self) -> np.ndarray:
        """Mass of each layer [kg], shape (K,)."""
        r = np.asarray(self.radii)
        r_in = np.concatenate([[0.0], r[:-1]])
        rho = np.array([m.rho for m in self.materials])
        return math.pi * self.length * rho * (r**2 - r_in**2)

    @property
    def mass(self) -> float:
        """Total mass m_t [kg] (Eq. 20, summed over the layers)."""
        return float(self.layer_masses.sum())

    # -- stiffness
    @property
    def weights(self) -> np.ndarray:
        """Layer weights w_k of Eq. 18, shape (K,), summing to 1."""
        rho = np.asarray(self.radii) / self.radii[-1]
        H = _H[self.rule](np.concatenate([[0.0], rho]))
        return np.diff(H)

    @property
    def E_e(self) -> float:
        """Effective modulus [Pa], ``sum_k w_k E_k`` (Eq. 18)."""
        return float(np.dot(self.weights, [m.E for m in self.materials]))

    @property
    def nu(self) -> float:
        """Poisson ratio of the contact law: the shell's."""
        return self.materials[-1].nu

    def effective_material(self) -> Material:
        """The particle as one homogeneous material (E_e, mean density, shell nu)."""
        vol = math.pi * self.radii[-1] ** 2 * self.length
        return Material(name=f"{self.label}_effective", E=self.E_e, rho=self.mass / vol,
                        nu=self.nu, source="Zhang Eqs. 18, 20, 26, 27 (granular.physics.composite)")

    def contact(self, other: CompositeCylinder | None = None):
        """Palmgren law (Eq. 17) with this particle and ``other`` (None: rigid flat)."""
        me = self.effective_material()
        if other is None:
            return palmgren_cylinder_flat(me, None, self.length)
        return palmgren_cylinders(me, other.effective_material(), min(self.length,
                                                                      other.length))

    def inner(self, j: int) -> CompositeCylinder:
        """The sub-particle made of the first ``j`` layers (1 <= j <= K).

        Its rule is set by its own outer layer against the layer inside it (a single
        layer is homogeneous and the rule does not matter).
        """
        if not 1 <= j <= self.n_layers:
            raise ValueError(f"j must be in [1, {self.n_layers}], got {j}")
        mats = self.materials[:j]
        rule = self.rule if j == self.n_layers else (
            "strong_shell" if j == 1 or mats[-1].E >= mats[-2].E else "weak_shell")
        return CompositeCylinder(f"{self.label}[:{j}]", mats, self.radii[:j], self.length,
                                 rule)

    def deformation_fractions(self) -> np.ndarray:
        """Diametral compression at each layer boundary over that of the whole particle.

        Returns
        -------
        ndarray, shape (K,)
            ``phi_j = D_j / D_outer`` at the outer surface of layer j (core first);
            ``phi_K = 1``. Increasing outward.

        Notes
        -----
        Eq. 18 is a parallel (Voigt) rule with weights w_k. The layers inside radius
        r_j carry the share ``lambda_j = sum_(k<=j) w_k E_k / E_e`` of the contact force
        and, inside this particle, act with the modulus of their own weighted layers,
        ``E^(j) = sum_(k<=j) w_k E_k / h(r_j / r_out)``. Loaded by ``lambda_j F`` they
        compress by the Palmgren law (Eq. 17) with ``E^(j)``, so

        ``phi_j = (lambda_j E_e / E^(j))^(9/10) = h(r_j / r_out)^(9/10)``,

        one Poisson ratio (the shell's) throughout. For a core-shell particle,
        ``phi_core = f_c^(9/10)``: the weights that set E_e also share the deformation.
        """
        rho = np.asarray(self.radii) / self.radii[-1]
        return np.asarray(_H[self.rule](rho), dtype=float) ** 0.9


def _radius_check(x: float, key: str) -> float:
    if not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0):
        raise SceneError(key, f"must be a finite number > 0, got {x!r}")
    return float(x)


def solid(material: Material, a: float, length: float, label: str = "solid"
          ) -> CompositeCylinder:
    """A homogeneous cylinder of diameter a [m] and length [m]."""
    return CompositeCylinder(label, (material,), (a / 2.0,), length, "strong_shell")


def core_shell(core: Material, shell: Material, zeta: float, a: float, length: float,
               label: str = "", rule: str | None = None, cover: Material | None = None,
               cover_thickness: float = 0.0) -> CompositeCylinder:
    """Core-shell cylinder with ``zeta = t / R`` at fixed outer diameter ``a = 2(R + t)``.

    Parameters
    ----------
    core, shell : Material
    zeta : float
        Shell thickness over core radius, > 0.
    a, length : float
        Outer diameter and length [m].
    rule : str, optional
        Weight rule; default ``strong_shell`` when the shell is stiffer than the core
        (S-W, Eq. 26), else ``weak_shell`` (W-S, Eq. 27).
    cover, cover_thickness : Material, float
        Optional thin layer between core and shell (the PVC cover of sec. 2.1.2) taken
        out of the shell [m]; it enters mass and E_e like any layer.
    """
    zeta = _radius_check(zeta, "zeta")
    r_out = a / 2.0
    R = r_out / (1.0 + zeta)
    if rule is None:
        rule = "strong_shell" if shell.E >= core.E else "weak_shell"
    mats: tuple[Material, ...] = (core, shell)
    radii: tuple[float, ...] = (R, r_out)
    if cover is not None and cover_thickness > 0:
        if cover_thickness >= r_out - R:
            raise SceneError("cover_thickness", f"must be < the shell thickness "
                                                f"{r_out - R:.3e} m, got {cover_thickness}")
        mats = (core, cover, shell)
        radii = (R, R + cover_thickness, r_out)
    return CompositeCylinder(label or f"{core.name}/{shell.name}", mats, radii, length, rule)


def sandwich(core: Material, inter: Material, shell: Material, zeta_star: float, a: float,
             length: float, label: str = "", rule: str | None = None) -> CompositeCylinder:
    """Sandwich cylinder: core radius R, interlayer t2 = zeta* R, shell t1 = R (sec. 2.1.1).

    ``a = 2 (R + t2 + t1) = 2 R (2 + zeta*)``. ``rule`` defaults to ``strong_shell`` when
    the shell is stiffer than the interlayer (S-W-S), else ``weak_shell`` (W-S-W).
    """
    zs = _radius_check(zeta_star, "zeta_star")
    R = a / (2.0 * (2.0 + zs))
    if rule is None:
        rule = "strong_shell" if shell.E >= inter.E else "weak_shell"
    return CompositeCylinder(label or f"{core.name}/{inter.name}/{shell.name}",
                             (core, inter, shell), (R, R * (1.0 + zs), R * (2.0 + zs)),
                             length, rule)


# ----------------------------------------------------------------------------- theory
def strain_from_force(F_m: float, K: float, a: float, n: float = N_PALMGREN) -> float:
    """Strain amplitude ``xi_m = (F_m / K)^(1/n) / a`` (Eq. 23 for n = 10/9)."""
    return (F_m / K) ** (1.0 / n) / a


def speed_theory(F_m: float | np.ndarray, K: float, m: float, a: float,
                 n: float = N_PALMGREN) -> float | np.ndarray:
    """Long-wave solitary-wave speed [m/s] for force amplitude F_m [N] (Eqs. 21-24).

    Derivation (Zhang Eqs. 19-24 by the route of sec. 1.1). With ``F = K d^n`` the
    equation of motion is ``u_i'' = A [(u_(i-1) - u_i)^n - (u_i - u_(i+1))^n]``,
    ``A = K/m`` (Eq. 19, K = E_e l^(8/9) / (2.81 (1 - nu^2))). Expanding the
    differences to fourth order in a gives the long-wave equation of a sonic vacuum
    ``u_tt = c^2 d/dx [xi^n + (a^2/6) n ... ]`` with ``xi = -u_x`` and
    ``c^2 = A a^(n+1)`` (Eq. 21: ``c^2 = A a^(19/9)`` for n = 10/9). Its travelling
    solution ``xi(x - V t)`` integrates twice to an energy balance whose turning point
    at ``xi_m`` fixes ``V^2 = 2 c^2 xi_m^(n-1) / (n + 1)``, i.e.
    ``V = (18/19)^(1/2) c xi_m^(1/18)`` (Eq. 22). The leading-order link between strain
    and force is ``F_m = K (a xi_m)^n`` (Eq. 23), whence

    ``V = (2/(n+1))^(1/2) a (K/m)^(1/2) (F_m/K)^((n-1)/(2n))``,

    which for n = 10/9 is ``(18/19)^(1/2) 2.81^(-9/20) F_m^(1/20) l^(2/5) a E_e^(9/20) /
    (m^(1/2) (1 - nu^2)^(9/20)) = 0.611 ...`` (Eq. 24; the amplitude enters with the
    power 1/20 only).

    Parameters
    ----------
    F_m : float or ndarray
        Force amplitude [N].
    K : float
        Contact coefficient [N/m^n] (the same law as the DEM).
    m : float
        Particle mass m_t [kg].
    a : float
        Centre spacing = outer diameter [m].
    """
    F_m = np.asarray(F_m, dtype=float)
    return math.sqrt(2.0 / (n + 1.0)) * a * math.sqrt(K / m) * (F_m / K) ** (
        (n - 1.0) / (2.0 * n))


def eq24_prefactor() -> float:
    """The numerical constant of Eq. 24, ``(18/19)^(1/2) / 2.81^(9/20)`` (0.611)."""
    return math.sqrt(18.0 / 19.0) / 2.81**0.45


def speed_eq25(zeta: float | np.ndarray, F_m: float | np.ndarray, core: Material,
               shell: Material, a: float, length: float, rule: str) -> np.ndarray:
    """Eq. 25: ``V = S [f_c s1 + 1 - f_c]^(9/20) [1 + (s2 - 1)(1 + zeta)^-2]^(-1/2)``.

    ``s1 = E_c/E_s``, ``s2 = rho_c/rho_s``; S collects Eq. 24 for a solid shell-material
    cylinder, ``S = 0.611 F_m^(1/20) l^(2/5) a E_s^(9/20) / ((1 - nu_s^2)^(9/20)
    (pi l rho_s a^2/4)^(1/2))``. Identical to :func:`speed_theory` with the particle's
    E_e and m_t (tested); kept separate because it is the form the dissertation plots.
    """
    zeta = np.asarray(zeta, dtype=float)
    fc = f_core(zeta, rule)
    s1 = core.E / shell.E
    s2 = core.rho / shell.rho
    m_s = math.pi * length * shell.rho * a**2 / 4.0
    S = (eq24_prefactor() * np.asarray(F_m, dtype=float) ** 0.05 * length**0.4 * a
         * shell.E**0.45 / ((1.0 - shell.nu**2) ** 0.45 * math.sqrt(m_s)))
    return S * (fc * s1 + 1.0 - fc) ** 0.45 * (1.0 + (s2 - 1.0) / (1.0 + zeta) ** 2) ** -0.5


# ----------------------------------------------------------------------------- reduced model
@dataclass
class LayeredChain:
    """A layer-resolving chain and where its layers sit.

    Attributes
    ----------
    system : System
    particle : CompositeCylinder
    n_particles : int
    left, right : ndarray of int, shape (N, K-1)
        Body index of boundary j (core surface first) on the left / right side of
        particle i.
    contact_links : ndarray of int, shape (N + 1,)
        Striker-particle 1, particle-particle, last particle-wall links.
    phi : ndarray, shape (K,)
        Deformation fractions used (:meth:`CompositeCylinder.deformation_fractions`).
    F_ref : float
        Force [N] at which the internal springs reproduce the E_e law exactly.
    striker_share : float
        Fraction of the striker contact's approach that belongs to particle 1.
    """

    system: System
    particle: CompositeCylinder
    n_particles: int
    left: np.ndarray
    right: np.ndarray
    contact_links: np.ndarray
    phi: np.ndarray
    F_ref: float
    striker_share: float

    def boundary_deformation(self, u: np.ndarray, particle: int = 1,
                             with_striker: bool = False) -> np.ndarray:
        """Diametral compression of each layer boundary of a particle [m].

        Parameters
        ----------
        u : ndarray, shape (R, B)
            Displacement time series of all bodies.
        particle : int
            Particle number, 1-based (not the last one).
        with_striker : bool
            Outer value of particle 1 with the particle's share of the striker's Hertz
            indentation (closest to the FE's "displacement difference between the two
            contact points"); that indentation is not resolved into layers.

        Returns
        -------
        ndarray, shape (R, K)
            Core surface first, outer surface last. The outer value is the inner
            boundary's plus the shell share of the particle's contacts: the full
            approach of its right-hand particle contact (half from each side, both
            sides' worth), or with ``with_striker`` half of it plus ``striker_share`` of
            the striker contact's approach.
        """
        i = particle - 1
        if not 0 <= i < self.n_particles - 1:
            raise ValueError(f"particle must be in [1, {self.n_particles - 1}]")
        inner = u[:, self.left[i]] - u[:, self.right[i]]
        s = self.system

        def appr(link: int) -> np.ndarray:
            return np.maximum(u[:, s.left[link]] - u[:, s.right[link]] - s.gap[link], 0.0)

        d_r = appr(int(self.contact_links[i + 1]))
        if with_striker and i == 0:
            shell = 0.5 * d_r + self.striker_share * appr(int(self.contact_links[0]))
        elif i == 0:
            shell = d_r
        else:
            shell = 0.5 * d_r + 0.5 * appr(int(self.contact_links[i]))
        return np.column_stack([inner, inner[:, -1] + shell])



def layered_chain(particle: CompositeCylinder, n_particles: int, striker: Material,
                  striker_diameter: float, striker_velocity: float, F_ref: float,
                  wall: bool = True, friction_acc: float | None = None) -> LayeredChain:
    """Layer-resolving reduced model of a chain of composite cylinders (stands in for FE).

    Each particle of K layers becomes ``2 (K - 1)`` bodies: one body on each side of
    the chain axis at every inner layer boundary (the core surface, ..., the inner
    surface of the shell). Links:

    * across the core, a linear BOND (the core's diametral compliance);
    * across each middle layer, on each side, a linear BOND (its thickness compliance);
    * between neighbouring particles, the Palmgren law ``K_c d^(10/9)`` carrying the
      shell's share (the contact flattening and the shell's own compression).

    Compliances come from the E_e model: at the force ``F_ref`` the particle compresses
    by ``D = (F_ref / K_e)^(9/10)`` (Eq. 17 with E_e), and the layers inside boundary j
    take ``phi_j D`` (:meth:`CompositeCylinder.deformation_fractions`). So the core BOND
    is ``F_ref / (phi_1 D)``, a middle layer's BOND on one side ``2 F_ref /
    ((phi_j - phi_(j-1)) D)``, and ``K_c = K_e (1 - phi_(K-1))^(-10/9)``. Centre to
    centre, the series sum equals the E_e law exactly at F_ref; away from it the linear
    part makes the particle slightly stiffer below F_ref and softer above.

    Masses: each layer's mass is split equally between its two sides, and each side's
    half goes to the bodies bounding the layer (all of the core to the core-surface
    bodies, all of the shell to the shell's inner-surface bodies, middle layers half to
    each). The total is m_t (Eq. 20).

    The striker (a sphere) keeps the E_e model's Hertz law on the curved side; the wall
    keeps the E_e Palmgren flat law stiffened like K_c.

    Parameters
    ----------
    particle : CompositeCylinder
        With at least two layers.
    n_particles : int
    striker : Material
        Sphere material; ``striker_diameter`` [m], ``striker_velocity`` [m/s].
    F_ref : float
        Force [N] where the reduced particle matches the E_e law (use the force
        amplitude of the E_e chain at the contact of interest).
    wall : bool
        Rigid wall after the last particle.
    friction_acc : float, optional
        Guide friction ``mu g`` [m/s^2] on every mobile body.
    """
    K = particle.n_layers
    if K < 2:
        raise ValueError("a layered chain needs a particle with at least two layers")
    if not (F_ref > 0 and math.isfinite(F_ref)):
        raise ValueError(f"F_ref must be > 0 N, got {F_ref}")
    if n_particles < 1:
        raise ValueError("n_particles must be >= 1")
    phi = particle.deformation_fractions()
    law_e = particle.contact(particle)
    D = (F_ref / law_e.K) ** (1.0 / law_e.n)
    # compliances [m/N] at F_ref
    c_core = phi[0] * D / F_ref
    c_mid = [(phi[j] - phi[j - 1]) * D / (2.0 * F_ref) for j in range(1, K - 1)]
    if c_core <= 0 or any(c <= 0 for c in c_mid) or phi[K - 2] >= 1.0:
        raise ValueError(f"deformation fractions must rise outward and stay < 1, got {phi}")
    stiff = (1.0 - phi[K - 2]) ** (-law_e.n)
    K_c = law_e.K * stiff
    wall_law = palmgren_cylinder_flat(particle.effective_material(), None, particle.length)
    me = particle.effective_material()
    r_s = striker_diameter / 2.0
    hz = hertz_sphere_cylinder(striker, r_s, me, particle.radii[-1])
    s_sph = (1.0 - striker.nu**2) / striker.E
    s_cyl = (1.0 - me.nu**2) / me.E
    striker_share = s_cyl / (s_sph + s_cyl)

    # body masses per side: boundary j (0-based) of K-1
    side = 0.5 * particle.layer_masses
    mb = np.zeros(K - 1)
    mb[0] += side[0]
    for k in range(1, K - 1):  # middle layers
        mb[k - 1] += 0.5 * side[k]
        mb[k] += 0.5 * side[k]
    mb[K - 2] += side[K - 1]

    masses = [4.0 / 3.0 * math.pi * r_s**3 * striker.rho]
    labels = ["striker"]
    nb = K - 1
    left_idx = np.zeros((n_particles, nb), dtype=np.int64)
    right_idx = np.zeros((n_particles, nb), dtype=np.int64)
    for i in range(n_particles):
        # left side, outer boundary first, then right side, core first
        for j in range(nb - 1, -1, -1):
            left_idx[i, j] = len(masses)
            masses.append(mb[j])
            labels.append(f"p{i + 1}.L{j + 1}")
        for j in range(nb):
            right_idx[i, j] = len(masses)
            masses.append(mb[j])
            labels.append(f"p{i + 1}.R{j + 1}")
    if wall:
        masses.append(math.inf)
        labels.append("wall")
    lk: list[tuple[int, int, float]] = []  # left, right, spacing
    laws = []
    contacts = [0]
    lk.append((0, int(left_idx[0, nb - 1]), 0.5 * (striker_diameter + particle.diameter)))
    laws.append(hz)
    for i in range(n_particles):
        for j in range(nb - 1, 0, -1):
            lk.append((int(left_idx[i, j]), int(left_idx[i, j - 1]),
                       particle.radii[j] - particle.radii[j - 1]))
            laws.append(bonded_spring(1.0 / c_mid[j - 1]))
        lk.append((int(left_idx[i, 0]), int(right_idx[i, 0]), 2.0 * particle.radii[0]))
        laws.append(bonded_spring(1.0 / c_core))
        for j in range(1, nb):
            lk.append((int(right_idx[i, j - 1]), int(right_idx[i, j]),
                       particle.radii[j] - particle.radii[j - 1]))
            laws.append(bonded_spring(1.0 / c_mid[j - 1]))
        if i < n_particles - 1:
            contacts.append(len(lk))
            lk.append((int(right_idx[i, nb - 1]), int(left_idx[i + 1, nb - 1]),
                       2.0 * (particle.radii[-1] - particle.radii[-2])))
            laws.append(power_law(K_c, law_e.n, "palmgren (outer layer)"))
    if wall:
        contacts.append(len(lk))
        lk.append((int(right_idx[-1, nb - 1]), len(masses) - 1,
                   particle.radii[-1] - particle.radii[-2]))
        laws.append(power_law(wall_law.K * stiff, wall_law.n, "palmgren (outer layer)"))
    arr = np.array(lk, dtype=float)
    B = len(masses)
    v0 = np.zeros(B)
    v0[0] = striker_velocity
    mass = np.array(masses)
    fric = None
    if friction_acc is not None and friction_acc > 0:
        fric = np.where(np.isfinite(mass), float(friction_acc), 0.0)
    system = System(mass=mass, u0=np.zeros(B), v0=v0, left=arr[:, 0].astype(np.int64),
                    right=arr[:, 1].astype(np.int64), laws=laws, gap=np.zeros(len(lk)),
                    spacing=arr[:, 2],
                    friction_acc=fric, body_label=labels)
    return LayeredChain(system, particle, n_particles, left_idx, right_idx,
                        np.array(contacts, dtype=np.int64), phi, float(F_ref), striker_share)
