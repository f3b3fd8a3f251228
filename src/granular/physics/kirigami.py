"""Reduced model of the kirigami lantern chain (Zhang sec. 4.2, App. L).

A lantern is a paper sheet (height H, length L, thickness t) folded in half along its
length, cut into P strips ("petals") over the length h from the fold on each side, and
closed into a tube of circumference L glued to a resin panel at each end. The uncut
bands (H - 2h in all) stay with the panels; the petals bow outward at the central
crease. Zhang's maximum nominal strain ``[L0 - (H - 2h)] / L0 = 0.64`` (sec. 4.2.3.1)
gives the rest length ``L0 = (H - 2h) / (1 - 0.64)`` and with it the rest angle of
the petal arms, ``cos(theta0) = (L0 - (H - 2h)) / (2h)``.

The cell law follows from this geometry and the paper's elastic-plastic constants by
virtual work (:mod:`granular.laws.kinds.lantern`); what it assumes:

* **Petal section.** A petal is a strip of width ``b = L/P`` cut from the tube, so it
  keeps the tube's transverse curvature (radius ``L / 2 pi``): its section is a
  circular arc of angle ``2 pi / P``. Bending the arm in the axial-radial plane bends
  this arc about its chord, so the second moment of area ``I`` and the fully plastic
  moment ``M_p`` are those of the arc (computed here by quadrature through the
  thickness), much larger than those of a flat strip (``b t^3 / 12``, ``sigma_y b t^2
  / 4``) for few, wide petals. With ``section: flat`` the flat strip's are used.
* **Elastic stage.** Before yield the petal bends with uniform curvature over its
  length ``2a``: the total hinge rotation ``4 psi`` of a unit (middle crease ``2 psi``,
  two ends ``psi`` each) spread over ``2a`` stores ``E I (2 psi / a)^2 a``, i.e. the
  generalized stiffness ``K = 8 E I / a`` per petal.
* **Plastic stage.** All three hinges at ``M_p``: the generalized yield moment
  ``Q_y = 4 M_p`` per petal (the work ``M_p (2 dpsi + dpsi + dpsi)``), with linear
  kinematic hardening ``K_h = hardening * K`` (0: perfectly plastic hinges).
* **Hinges per petal (Nh).** A cell with Nh hinges is Nh units in series, each of arm
  length ``a = h / Nh`` at the same theta0 (same L0 and initial hinge angle, the same
  paper so the same mass, as in Zhang sec. 4.2.3.4). Between units sits a body
  carrying the paper of the petals there, so the units fold one after the other when
  the law lets them.
* **Densification.** Fully folded (theta = 90 deg) the two arms of every petal lie
  flat on each other; the cell then compresses the paper through its thickness over
  the petals' area ``P b a``: ``k_d = E_z P b a / (2 t)``, with the through-thickness
  modulus ``E_z = ez_ratio * E`` (paper is far softer across its thickness than in its
  plane; the ratio is a stated assumption, not a dissertation number).
* **Recovery.** The plastic hinge rotation is kept: unloading is elastic, reverse
  loading (the cell pulled open by the chain's rebound) yields again in the reverse
  direction at ``H psi_p - Q_y``, so a cell folds and unfolds several times in one
  impact and ends with a residual rotation. Between repeated impacts (App. L) the
  residual rotation of every unit is carried over unchanged and the chain is set at
  rest at the residual lengths: no recovery beyond the elastic spring-back. Zhang's
  200 preconditioning cycles make the creases of a tested lantern a trained
  mechanism; the model's hinge has no cycle-dependence, so "reusable" here means that
  the residual strains stay small enough that the chain keeps working.

The chain: a resin striker (a cube; its mass from 1.6 J <-> 21.17 m/s), the front panel
of cell 1 (body 1), then one body per junction (the rear panel of cell i tied to the
front panel of cell i+1, plus the half-cells' paper), the rear panel of the last cell
fixed (a wall). The striker meets the front panel through a compression-only linear
contact whose stiffness is a measurement choice (see :func:`contact_stiffness`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from granular.core.system import System
from granular.laws.contact import Law, power_law
from granular.laws.kinds.lantern import lantern_law

__all__ = ["Sheet", "Chain", "arc_section", "unit_law", "unit_params", "rest_length",
           "build_chain", "contact_stiffness", "striker_mass", "panel_mass",
           "residual_lengths"]


@dataclass(frozen=True)
class Sheet:
    """Paper sheet and cut of one lantern (SI units).

    Attributes
    ----------
    H, L, h : float
        Sheet height and length, cut length [m] (Zhang: 60, 80, 20 mm).
    t : float
        Paper thickness [m] (0.47 mm).
    E, sigma_y : float
        Young's modulus and yield strength of the paper [Pa] (1.22 GPa, 7.31 MPa).
    areal_density : float
        Paper mass per area [kg/m^2] (300 g/m^2).
    eps_max : float
        Maximum nominal strain ``[L0 - (H - 2h)] / L0`` (0.64), which fixes L0.
    petals : int
        Petal number P (baseline 8).
    hinges : int
        Hinges per petal Nh (1, 2, 3).
    section : str
        ``"arc"`` (petal keeps the tube's transverse curvature) or ``"flat"``.
    hardening : float
        Kinematic hardening of the hinges, as a fraction of K, in [0, 1).
    ez_ratio : float
        Through-thickness over in-plane modulus of the paper (densification).
    theta_min_ratio : float
        Extension limit of the kinematic map, as a fraction of theta0, in (0, 1).
    """

    H: float = 0.060
    L: float = 0.080
    h: float = 0.020
    t: float = 0.47e-3
    E: float = 1.22e9
    sigma_y: float = 7.31e6
    areal_density: float = 0.300
    eps_max: float = 0.64
    petals: int = 8
    hinges: int = 1
    section: str = "arc"
    hardening: float = 0.0
    ez_ratio: float = 0.01
    theta_min_ratio: float = 0.5

    @property
    def L0(self) -> float:
        """Rest length of the cell [m]."""
        return rest_length(self)

    @property
    def cos_theta0(self) -> float:
        """Cosine of the rest angle of the petal arms to the cell axis."""
        return (self.L0 - (self.H - 2.0 * self.h)) / (2.0 * self.h)

    @property
    def mass(self) -> float:
        """Paper mass of one cell [kg]."""
        return self.areal_density * self.H * self.L


def rest_length(s: Sheet) -> float:
    """Cell rest length ``L0 = (H - 2h) / (1 - eps_max)`` [m] (Zhang sec. 4.2.3.1)."""
    return (s.H - 2.0 * s.h) / (1.0 - s.eps_max)


def arc_section(width: float, radius: float, t: float, n: int = 4001
                ) -> tuple[float, float]:
    """Second moment of area [m^4] and plastic-moment factor [m^3] of a circular-arc
    strip (width ``width`` along the arc, radius ``radius``, thickness ``t``) bent
    about an axis parallel to its chord.

    The arc is cut into ``n`` pieces along its length, each a flat strip of thickness
    t tilted with the arc; returns ``(I, Z_p)`` with ``M_p = sigma_y Z_p`` (the plastic
    neutral axis halves the area). ``radius = inf`` gives the flat strip
    (``width t^3 / 12``, ``width t^2 / 4``).
    """
    if not math.isfinite(radius):
        return width * t**3 / 12.0, width * t**2 / 4.0
    s = (np.arange(n) + 0.5) / n * width - 0.5 * width
    phi = s / radius
    y = radius * (1.0 - np.cos(phi))               # depth below the chord's mid-point
    ds = width / n
    # through the thickness at each station: offsets along the local normal
    m = 41
    z = ((np.arange(m) + 0.5) / m - 0.5) * t
    Y = (y[:, None] + z[None, :] * np.cos(phi)[:, None]).ravel()
    dA = np.full(Y.size, ds * t / m)
    ybar = float(np.sum(Y * dA) / np.sum(dA))
    # each sub-strip's own bending about its centre (its own t/m thickness) is tiny
    I_ = float(np.sum((Y - ybar) ** 2 * dA)) + width * (t / m) ** 2 * t / 12.0
    order = np.argsort(Y)
    cum = np.cumsum(dA[order])
    yn = float(Y[order][np.searchsorted(cum, 0.5 * cum[-1])])
    Zp = float(np.sum(np.abs(Y - yn) * dA))
    return I_, Zp


def unit_params(s: Sheet) -> dict[str, float]:
    """The constants of one folding unit of a cell, from geometry and material.

    Returns a dict with ``a`` [m], ``cos_theta0``, ``theta0`` [rad], ``b`` [m],
    ``I`` [m^4], ``M_p`` [N m] (one petal section), ``K`` [N m/rad] and ``Q_y`` [N m]
    (all petals of the unit), ``K_h``, ``k_d`` [N/m], ``theta_min`` [rad], ``d_full``
    [m] (fold of one unit), ``k_max`` [N/m] (bound of the tangent stiffness) and
    ``k0`` [N/m] (small-rotation elastic stiffness of one unit, ``K / (2a sin
    theta0)^2``).
    """
    a = s.h / s.hinges
    c0 = s.cos_theta0
    th0 = math.acos(c0)
    b = s.L / s.petals
    radius = s.L / (2.0 * math.pi) if s.section == "arc" else math.inf
    I_, Zp = arc_section(b, radius, s.t)
    Mp = s.sigma_y * Zp
    K = s.petals * 8.0 * s.E * I_ / a
    Qy = s.petals * 4.0 * Mp
    Kh = s.hardening * K
    kd = s.ez_ratio * s.E * s.petals * b * a / (2.0 * s.t)
    tmin = s.theta_min_ratio * th0
    # tangent bound: K psi'^2 + |Q| |psi''| + k_d over theta in [theta_min, pi/2]; |Q| is
    # bounded by Q_y + K_h (pi) within any reachable rotation
    g_max = 1.0 / (2.0 * a * math.sin(tmin))
    curv = math.cos(tmin) / (4.0 * a * a * math.sin(tmin) ** 3)
    k_max = K * g_max**2 + (Qy + Kh * math.pi + K * 1e-12) * curv + kd
    return {"a": a, "cos_theta0": c0, "theta0": th0, "b": b, "I": I_, "M_p": Mp, "K": K,
            "Q_y": Qy, "K_h": Kh, "k_d": kd, "theta_min": tmin, "d_full": 2.0 * a * c0,
            "k_max": k_max, "k0": K / (2.0 * a * math.sin(th0)) ** 2}


def unit_law(s: Sheet, plastic_rotation: float = 0.0) -> Law:
    """The ``lantern`` link law of one folding unit (:mod:`granular.laws.kinds.lantern`)."""
    p = unit_params(s)
    return lantern_law(p["a"], p["cos_theta0"], p["K"], p["Q_y"], p["K_h"], p["k_d"],
                       p["theta_min"], p["k_max"], plastic_rotation,
                       name=f"lantern unit P={s.petals} Nh={s.hinges}")


@dataclass(frozen=True)
class Chain:
    """The lantern chain around the cells (SI units).

    Attributes
    ----------
    cells : int
        Number of lanterns (Zhang: 11; the rear panel of the last one is fixed).
    panel_rho, panel_E : float
        Resin density [kg/m^3] and modulus [Pa] (1150, 1.5 GPa).
    panel_od, panel_id, panel_t : float
        Panel outer and inner diameter, thickness [m] (40, 11.5, 2 mm).
    panels_per_junction : int
        Panels in one junction body (2: each lantern carries its own two panels, tied
        to the neighbour's; 1: neighbours share one).
    striker_mass : float
        [kg] (:func:`striker_mass`).
    contact_k : float
        Striker-panel contact stiffness [N/m] (:func:`contact_stiffness`).
    """

    cells: int = 11
    panel_rho: float = 1150.0
    panel_E: float = 1.5e9
    panel_od: float = 0.040
    panel_id: float = 0.0115
    panel_t: float = 0.002
    panels_per_junction: int = 2
    striker_mass: float = 7.14e-3
    contact_k: float = 3.0e7


def panel_mass(c: Chain) -> float:
    """Mass of one resin panel [kg] (an annulus OD x ID x t)."""
    return c.panel_rho * math.pi / 4.0 * (c.panel_od**2 - c.panel_id**2) * c.panel_t


def striker_mass(energy: float, velocity: float) -> float:
    """Striker mass [kg] that carries ``energy`` [J] at ``velocity`` [m/s]."""
    return 2.0 * energy / velocity**2


def contact_stiffness(c: Chain, scale: float = 1.0) -> float:
    """Striker-panel contact stiffness [N/m].

    The cubic striker (side ``s = (m / rho)^(1/3)``) presses its face on the front
    panel; the contact spring is the axial compliance of the two bodies in series over
    the contact area (the face less the panel's hole): ``k = E A / (s/2 + t_panel)``
    times ``scale``. Both bodies are rigid in the chain model, so this spring is the
    only place their elasticity enters; it sets the width and height of the input
    acceleration spike, which is why its ``scale`` is a measurement choice in the
    sensitivity table (Zhang's FE used a penalty "hard" contact, sec. 4.2.1.3).
    """
    side = (c.striker_mass / c.panel_rho) ** (1.0 / 3.0)
    area = side**2 - math.pi * c.panel_id**2 / 4.0
    return scale * c.panel_E * area / (0.5 * side + c.panel_t)


def build_chain(s: Sheet, c: Chain, velocity: float,
                plastic_rotation: np.ndarray | None = None) -> System:
    """The chain as a :class:`System`.

    Bodies: 0 striker, 1 front panel of cell 1, then per cell its ``Nh - 1`` inner
    bodies and the junction after it; the last junction (rear panel of the last cell)
    is the wall. Links: 0 striker-panel contact, then the Nh units of each cell in
    order. ``plastic_rotation`` (cells * Nh,) starts the units from a residual state,
    the chain at rest at its residual lengths (:func:`residual_lengths`), e.g. for a
    repeated impact.
    """
    nh = s.hinges
    n_units = c.cells * nh
    mp = panel_mass(c)
    band = s.mass * (s.H - 2.0 * s.h) / s.H          # the uncut bands, half at each end
    petal = (s.mass - band) / nh                     # paper of the petals of one unit
    nb_ = 1 + n_units + 1
    mass = np.zeros(nb_)
    mass[0] = c.striker_mass
    mass[1] = mp + 0.5 * band
    for i in range(c.cells):
        for j in range(nh):
            k = 1 + i * nh + j                       # left body of unit (i, j)
            mass[k] += 0.5 * petal
            mass[k + 1] += 0.5 * petal
        end = 1 + (i + 1) * nh
        mass[end] += 0.5 * band + c.panels_per_junction * mp
        if i + 1 < c.cells:
            mass[end] += 0.5 * band
    mass[-1] = np.inf
    pr = np.zeros(n_units) if plastic_rotation is None else np.asarray(
        plastic_rotation, dtype=np.float64)
    if pr.shape != (n_units,):
        raise ValueError(f"plastic_rotation must have shape ({n_units},)")
    laws = [power_law(c.contact_k, 1.0, "striker-panel contact (linear)")]
    laws += [unit_law(s, float(pr[u])) for u in range(n_units)]
    left = np.arange(n_units + 1)
    right = left + 1
    v0 = np.zeros(nb_)
    v0[0] = velocity
    # residual lengths: body displacements accumulate the units' residual compressions
    # from the fixed end backwards (the wall does not move)
    res = residual_lengths(s, pr)
    u0 = np.zeros(nb_)
    for k in range(n_units - 1, -1, -1):
        u0[1 + k] = u0[2 + k] + res[k]
    u0[0] = u0[1]
    L0u = rest_length(s) / nh
    spacing = np.full(n_units + 1, L0u)
    spacing[0] = 0.5 * (c.striker_mass / c.panel_rho) ** (1.0 / 3.0) + c.panel_t
    labels = ["striker", "panel1"] + [f"b{k}" for k in range(2, n_units + 1)] + ["wall"]
    return System(mass, u0, v0, left, right, np.zeros(n_units + 1), spacing, laws=laws,
                  body_label=labels,
                  link_label=["contact"] + [f"cell{u // nh + 1}.{u % nh + 1}"
                                            for u in range(n_units)])


def residual_lengths(s: Sheet, plastic_rotation: np.ndarray) -> np.ndarray:
    """Compression [m] at which each unit carries no force, given its plastic rotation
    (the elastic spring-back leaves ``psi = psi_p``)."""
    p = unit_params(s)
    pr = np.asarray(plastic_rotation, dtype=np.float64)
    th = np.clip(p["theta0"] + pr, p["theta_min"], 0.5 * math.pi)
    d = 2.0 * p["a"] * (p["cos_theta0"] - np.cos(th))
    # beyond the fold or the extension limit the map is linear in psi
    over = p["theta0"] + pr - 0.5 * math.pi
    d = np.where(over > 0, p["d_full"] + 2.0 * p["a"] * over, d)
    under = p["theta_min"] - (p["theta0"] + pr)
    d_ext = 2.0 * p["a"] * (p["cos_theta0"] - math.cos(p["theta_min"]))
    return np.where(under > 0, d_ext - under * 2.0 * p["a"] * math.sin(p["theta_min"]), d)
