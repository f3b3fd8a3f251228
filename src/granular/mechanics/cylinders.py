"""Contact laws of parallel cylinders from plane-strain finite elements.

**The set-up and its symmetry.** The dissertation measures a law on two identical
cylinders pressed between rigid platens (Zhang sec. 4.1.1, App. B). For identical
frictionless bodies the plane between them is a plane of symmetry that stays flat and
carries no shear, so the set-up is two copies of *one cylinder between two rigid flats*.
Each cylinder is symmetric about its own two axes: the model is a quarter section
(:mod:`.fem`) whose flat moves by ``w``, the half diametral compression.

**Readings of one curve** (force F [N] for a cylinder of length l in plane strain):

* platen-to-platen displacement of the two-cylinder set-up: ``D = 4 w``;
* a *link* of the chain (centre-to-centre approach of two neighbours): ``delta = 2 w``.
  In a quasi-static column of N cylinders between two walls the shortening is
  ``N * 2w = (N - 1) delta_link + 2 delta_wall``, so the link takes one cylinder's
  diametral compression and
* a cylinder on a rigid flat (the chain's end) takes half of it, ``delta_wall = w``.

A power law fitted as ``F = k D^n`` on the set-up becomes ``k_link = 2^n k`` on a link
and ``k_wall = 4^n k = 2^n k_link`` on the wall; the exponent is the same in all
readings. For Palmgren's exponent 10/9 the wall coefficient is ``2^(10/9) = 2.16``
times the link's (:func:`granular.laws.contact.palmgren_cylinder_flat`).

**Checks** (tests): Johnson's diametral compression of a disc between two flats,
``2w = 2 P (1 - nu^2) / (pi E) (2 ln(4 R / b) - 1)`` with the Hertz half-width
``b = (4 P R (1 - nu^2) / (pi E))^(1/2)`` (P force per unit length; derived in the
module's tests from the half-plane and disc solutions); Roark's thin ring under
diametral loads; the FE half-width against b.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from granular.base.materials import Material

from .fem import Response, build_model, solve_linear, solve_nonlinear
from .mesh import quarter_mesh
from .readings import LINK, SETUP, WALL

__all__ = [
    "Section",
    "tube",
    "layered",
    "Curve",
    "compress",
    "compress_over_forces",
    "fit_power",
    "johnson_disc",
    "equivalent_modulus",
    "hertz_half_width",
    "roark_ring",
    "SETUP",
    "LINK",
    "WALL",
]


@dataclass(frozen=True)
class Section:
    """Cross-section of a cylinder: solid layers about an optional void.

    Attributes
    ----------
    materials : tuple of Material, shape (K,)
        Layer materials, innermost first.
    radii : tuple of float, shape (K,)
        Outer radius of each layer [m], increasing.
    r_void : float
        Radius of the central void [m] (0: solid core).
    length : float
        Cylinder length l [m] (plane strain: the force scales with it).
    label : str
    """

    materials: tuple[Material, ...]
    radii: tuple[float, ...]
    r_void: float
    length: float
    label: str = ""

    @property
    def r_out(self) -> float:
        return self.radii[-1]

    @property
    def thinnest(self) -> float:
        """Thickness of the thinnest layer [m]."""
        b = (self.r_void, *self.radii)
        return min(b[i + 1] - b[i] for i in range(len(self.radii)))

    def area(self) -> float:
        return math.pi * (self.r_out**2 - self.r_void**2)


def tube(material: Material, a: float, length: float, r_over_t: float) -> Section:
    """Hollow cylinder of outer diameter a [m], wall ``t = (a/2) / r_over_t`` (>= 1)."""
    if not (math.isfinite(r_over_t) and r_over_t >= 1.0):
        raise ValueError(f"R/t must be >= 1 (1: solid), got {r_over_t}")
    R = a / 2.0
    return Section((material,), (R,), R - R / r_over_t, length, f"R/t={r_over_t:g}")


def layered(materials: tuple[Material, ...], radii: tuple[float, ...], length: float,
            label: str = "") -> Section:
    """Solid layered cylinder (core-shell, sandwich), radii from the core outward."""
    return Section(tuple(materials), tuple(float(r) for r in radii), 0.0, length, label)


@dataclass
class Curve:
    """Compression of one cylinder between two rigid flats (per cylinder, not per
    unit length).

    Attributes
    ----------
    section : Section
    w : ndarray, shape (m,)
        Half diametral compression [m]; the approaches of the readings are
        ``SETUP * w``, ``LINK * w``, ``WALL * w``.
    force : ndarray, shape (m,)
        Contact force [N] (plane strain, times the length).
    half_width, vm_max, p0 : ndarray, shape (m,)
        Contact half-width [m], largest von Mises stress [Pa], peak pressure [Pa].
    vm_layer : ndarray, shape (m, K)
    nonlinear : bool
        Whether geometric nonlinearity (total Lagrangian) was on.
    mesh_info : dict
    """

    section: Section
    w: np.ndarray
    force: np.ndarray
    half_width: np.ndarray
    vm_max: np.ndarray
    vm_layer: np.ndarray
    p0: np.ndarray
    nonlinear: bool
    mesh_info: dict = field(default_factory=dict)

    def approach(self, reading: float) -> np.ndarray:
        return reading * self.w


def compress(section: Section, w: np.ndarray, nonlinear: bool = False,
             grading: float = 0.15, n_through: int = 3, h_min: float | None = None,
             stresses: bool = True, x_contact: float | None = None) -> Curve:
    """Force against half diametral compression ``w`` [m] of one cylinder.

    Parameters
    ----------
    section : Section
    w : array, shape (m,)
        Flat displacements [m], increasing, > 0.
    nonlinear : bool
        Total-Lagrangian (large rotation) model instead of small strain.
    grading, n_through : float, int
        Mesh controls (:func:`granular.mechanics.mesh.quarter_mesh`).
    h_min : float, optional
        Smallest element [m]; default a twentieth of the smallest Hertz half-width
        of a solid section of the outer layer at the first load (resolves the contact
        from its first node on).
    x_contact : float, optional
        Contact candidates reach this far from the axis [m]; default twice the Hertz
        half-width of a solid section of the outer layer at the last load.
    """
    w = np.asarray(w, dtype=float)
    if w.ndim != 1 or w.size == 0 or np.any(w <= 0) or np.any(np.diff(w) <= 0):
        raise ValueError("w must be a non-empty increasing array of positive values")
    R = section.r_out
    outer = section.materials[-1]
    # contact half-width estimates: a solid cylinder of the outer material bounds
    # it from above (a softer interior only makes the contact smaller at given w)
    p_hi = _johnson_force(2 * w[-1], outer, R)
    b_hi = hertz_half_width(p_hi, outer, R)
    p_lo = _johnson_force(2 * w[0], _softest(section), R) * _ring_factor(section)
    b_lo = hertz_half_width(p_lo, _softest(section), R)
    if h_min is None:
        h_min = max(b_lo / 20.0, 1e-9 * R)
    h_max = R / 8.0
    if x_contact is None:
        x_contact = 2.0 * b_hi + 20 * h_min
    mesh, model = _mesh_and_model(section, float(h_min), float(grading), int(n_through),
                                  float(h_max), float(min(x_contact, 0.6 * R)))
    solve = solve_nonlinear if nonlinear else solve_linear
    r: Response = solve(model, w, stresses=stresses)
    L = section.length
    return Curve(section=section, w=w, force=r.force * L, half_width=r.half_width,
                 vm_max=r.vm_max, vm_layer=r.vm_layer, p0=r.p0, nonlinear=nonlinear,
                 mesh_info={"elements": int(mesh.t.shape[1]), "dofs": int(model.n_dofs),
                            "h_min": float(h_min), "grading": float(grading),
                            "n_through": int(n_through),
                            "candidates": int(model.cand.size)})


# the meshes and models of the last few compress calls: a study solves one section's
# mesh again (a tube's small-strain curve beside its large-rotation one), and the model
# keeps its small-strain factorization (granular.mechanics.fem.solve_linear)
_MODELS: list[tuple[tuple, object, object]] = []
_MODELS_SIZE = 3


def _mesh_and_model(section: Section, h_min: float, grading: float, n_through: int,
                    h_max: float, x_contact: float):
    """The mesh and model of :func:`compress` (the same objects for the same inputs
    while they are among the last few; both are deterministic in their inputs)."""
    key = (section.radii, section.r_void, h_min, grading, n_through, h_max)
    mesh = next((m for k, m, _ in _MODELS if k[:6] == key), None)
    full = (*key, section.materials, x_contact)
    for k, m, model in _MODELS:
        if k == full:
            return m, model
    if mesh is None:
        mesh = quarter_mesh(section.radii, section.r_void, h_min=h_min, grading=grading,
                            n_through=n_through, h_max=h_max)
    model = build_model(mesh, list(section.materials), x_contact=x_contact)
    _MODELS.insert(0, (full, mesh, model))
    del _MODELS[_MODELS_SIZE:]
    return mesh, model


def compress_over_forces(section: Section, force_range: tuple[float, float], points: int,
                         grading: float = 0.15, n_through: int = 3,
                         nonlinear: bool = False) -> Curve:
    """:func:`compress` at ``points`` flat displacements spaced log-uniformly between
    those that give the ends of ``force_range`` [N] in small strain.

    ``nonlinear``: the fine pass is total-Lagrangian (its end forces then differ from
    the range's by the large-rotation correction; the range search stays small strain).

    A coarse first pass (grading 0.4, three loads between the Johnson bounds of the
    section's stiffest and softest layers) finds the flat displacements that give the
    end forces; the fine pass then resolves the contact only as far as it reaches.
    """
    f_lo, f_hi = (float(f) for f in force_range)
    if not 0.0 < f_lo < f_hi:
        raise ValueError(f"force_range must be 0 < lo < hi, got {force_range}")
    L, R = section.length, section.r_out
    stiff = max(section.materials, key=lambda m: m.E)
    soft = _softest(section)
    w_lo = 0.5 * johnson_disc(f_lo / L, stiff, R) / 2.0
    w_hi = 0.5 * johnson_disc(f_hi / L, soft, R) * 2.0 / _ring_factor(section)
    mesh = quarter_mesh(section.radii, section.r_void,
                        h_min=hertz_half_width(f_lo / L / 10.0, soft, R) / 10.0,
                        grading=0.4, n_through=2, h_max=R / 6.0)
    model = build_model(mesh, list(section.materials), x_contact=0.6 * R)
    coarse = None
    for _ in range(40):
        w0 = np.geomspace(w_lo, w_hi, 5)
        try:
            trial = solve_linear(model, w0, stresses=False)
        except RuntimeError:  # contact beyond 0.6 R: too large a w_hi
            if coarse is not None:
                break  # the last w_hi that solved is as far as the range goes
            w_hi /= 2.0
            continue
        coarse = trial
        if coarse.force[-1] * L >= f_hi:
            break
        # the ring-factor guess of a tube's compliance is rough: widen until the
        # upper force is inside
        w_hi *= 2.0
    if coarse is None:
        raise RuntimeError(f"{section.label}: no load range found for {force_range} N")
    w0 = coarse.w
    if coarse.force[-1] * L < f_hi or coarse.force[0] * L > f_lo:
        raise RuntimeError(f"{section.label}: the force range {force_range} N is not "
                           "reached within contact half-widths of 0.6 R")
    lw = np.interp(np.log([f_lo, f_hi]), np.log(coarse.force * L), np.log(w0))
    w = np.geomspace(math.exp(lw[0]), math.exp(lw[1]), int(points))
    b_max = float(np.interp(math.log(f_hi), np.log(coarse.force * L),
                            coarse.half_width))
    return compress(section, w, nonlinear=nonlinear, grading=grading, n_through=n_through,
                    x_contact=2.0 * b_max + 1e-6 * R)


def _softest(section: Section) -> Material:
    return min(section.materials, key=lambda m: m.E)


def _ring_factor(section: Section) -> float:
    """Ratio of a ring's bending stiffness to a solid disc's, rough (for mesh size)."""
    if section.r_void <= 0:
        return 1.0
    t = section.r_out - section.r_void
    return min(1.0, 10.0 * (t / section.r_out) ** 3)


def hertz_half_width(force_per_length: float, material: Material, R: float) -> float:
    """Hertz half-width [m] of a cylinder (radius R) on a rigid flat, load P [N/m]."""
    es = material.E / (1.0 - material.nu**2)
    return math.sqrt(4.0 * force_per_length * R / (math.pi * es))


def johnson_disc(force_per_length: float, material: Material, R: float) -> float:
    """Diametral compression [m] of a disc between two rigid flats, load P [N/m]
    (plane strain; Johnson, Contact Mechanics, 1985, sec. 5.6)."""
    es = material.E / (1.0 - material.nu**2)
    b = hertz_half_width(force_per_length, material, R)
    return 2.0 * force_per_length / (math.pi * es) * (2.0 * math.log(4.0 * R / b) - 1.0)


def equivalent_modulus(force: float, diametral: float, R: float, length: float,
                       nu: float) -> float:
    """Young's modulus [Pa] of the homogeneous cylinder (Poisson ratio nu, radius R,
    length l) whose diametral compression under ``force`` [N] is ``diametral`` [m]
    (Johnson's disc formula inverted; bisection on log E)."""
    P = force / length
    lo, hi = 1e3, 1e15
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        m = Material("trial", mid, 1.0, nu)
        if johnson_disc(P, m, R) > diametral:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def _johnson_force(diametral: float, material: Material, R: float) -> float:
    """Inverse of :func:`johnson_disc` by bisection on log P [N/m]."""
    lo, hi = 1e-12, 1e12
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        if johnson_disc(mid, material, R) < diametral:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def roark_ring(material: Material, r_out: float, t: float) -> float:
    """Diametral compliance [m per N/m] of a ring under two opposed line loads.

    Curved-beam energy solution with hoop-stretch and shear corrections (Roark's
    Formulas for Stress and Strain, ring case "diametrically opposed loads"):
    ``dD/P = (k1 pi/4 - 2 k2^2/pi) R^3 / (E' I)``, ``k1 = 1 - a + b``, ``k2 = 1 - a``,
    ``a = I / (A R^2)``, ``b = 1.2 (E'/G) a``; R the mean radius, plane strain
    ``E' = E/(1 - nu^2)``, ``I = t^3/12`` and ``A = t`` per unit length.
    """
    es = material.E / (1.0 - material.nu**2)
    g = material.E / (2.0 * (1.0 + material.nu))
    Rm = r_out - t / 2.0
    inertia = t**3 / 12.0
    alpha = inertia / (t * Rm**2)
    beta = 1.2 * es / g * alpha
    k1, k2 = 1.0 - alpha + beta, 1.0 - alpha
    return (k1 * math.pi / 4.0 - 2.0 * k2**2 / math.pi) * Rm**3 / (es * inertia)


def fit_power(d: np.ndarray, F: np.ndarray, how: str = "log") -> tuple[float, float]:
    """Fit ``F = k d^n``; returns (k [N/m^n], n).

    ``how="log"``: least squares of ln F on ln d (each point's *relative* error
    counts alike). ``how="force"``: least squares of F itself (nonlinear, started from
    the log fit; large forces dominate).
    """
    d = np.asarray(d, dtype=float)
    F = np.asarray(F, dtype=float)
    ok = (d > 0) & (F > 0)
    n, lnk = np.polyfit(np.log(d[ok]), np.log(F[ok]), 1)
    if how == "log":
        return float(math.exp(lnk)), float(n)
    if how != "force":
        raise ValueError(f"how must be 'log' or 'force', got {how!r}")
    from scipy.optimize import curve_fit

    (k2, n2), _ = curve_fit(lambda x, k, m: k * x**m, d[ok], F[ok],
                            p0=(math.exp(lnk), n), maxfev=10000)
    return float(k2), float(n2)
