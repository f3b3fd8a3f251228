"""Chapter 3's sphere chain as the text ran it, in axisymmetric FE.

Zhang sec. 3.1.3 (Table 3's "numerical" speeds): N identical elastic spheres in a row on
a fixed rigid base, struck on the chain's axis by a sphere identical to them, frictionless
and elastic throughout. A chain of spheres on its axis is exactly axisymmetric, so each
sphere here is a meshed half disc rotated about the axis (:func:`.meshes.half_section`,
:class:`.model.Options` ``kinematics="axisymmetric"``), graded towards its two contact
points; the striker is the first body.

The contact of two spheres is a Hertz contact of radius ``a`` (a few hundred micrometres
in Table 3's cases), and the FE resolves it only with contact segments well below ``a``:
:func:`contact_radius` gives the pair-impact radius that sizes the meshes
(``h_contact = a / per_radius``); the pipeline's study (``studies.fe_spheres``) reports
the chain's speed at every mesh of a sweep, so that its convergence is in the result
(benchmarks/fe_dynamics_tables_3_10.md, and coarser meshes in benchmarks/fe_ch3_speed.md).
"""

from __future__ import annotations

import math

import numpy as np

from granular.base.checks import in_range, integer
from granular.base.materials import Material

from .analytic import hertz_impact
from .meshes import half_section
from .model import Body, Chain, Options, Result, run

__all__ = ["contact_radius", "sphere_chain", "contact_forces"]


def contact_radius(material: Material, diameter: float, velocity: float) -> float:
    """Largest Hertz contact radius [m] of two identical spheres meeting at
    ``velocity`` [m/s] (:func:`.analytic.hertz_impact`): the striker's first contact,
    the largest of the chain's at the text's speeds (a solitary wave's contact forces
    lie below the pair impact's)."""
    r = 0.5 * diameter
    m = material.rho * 4.0 / 3.0 * math.pi * r**3
    return hertz_impact(m, m, r, r, material, material, velocity).half_width


def sphere_chain(n: int, material: Material, diameter: float, velocity: float,
                 duration: float, h_contact: float, grading: float,
                 record_interval: float) -> tuple[Result, Chain]:
    """Run ``n`` spheres on a rigid wall struck by an identical sphere, axisymmetric FE.

    Parameters
    ----------
    n : int
        Spheres of the chain, 2 to 60 (the striker is one more body).
    material : Material
        Of every sphere and the striker.
    diameter : float
        2R [m], > 0.
    velocity : float
        The striker's speed [m/s], in (0, 20].
    duration : float
        Simulated time [s], > 0.
    h_contact : float
        Contact-surface element size [m], in (0, R / 4].
    grading : float
        Growth of the element size away from the contacts (:func:`.meshes.half_section`).
    record_interval : float
        Record interval [s], > 0.

    Returns
    -------
    (Result, Chain)
        The run (contact forces: ``interface_force`` striker-1, 1-2, ...;
        ``wall_force[:, 0]`` the last sphere on the wall) and the assembled chain.
    """
    integer(n, "n", 2, 60)
    r = 0.5 * float(diameter)
    in_range(h_contact, "h_contact", 0.0, 0.25 * r, "m, R/4 at most", lo_open=True)
    in_range(velocity, "velocity", 0.0, 20.0, "m/s", lo_open=True)
    mesh = half_section((r,), 0.0, h_contact=h_contact, grading=grading)
    bodies = ([Body(mesh, (material,), velocity=float(velocity), label="striker")]
              + [Body(mesh, (material,), label=f"sphere {i + 1}") for i in range(n)])
    chain = Chain.build(bodies, Options(kinematics="axisymmetric", wall=True))
    res = run(chain, float(duration), n_records=max(2, int(round(duration / record_interval))))
    return res, chain


def contact_forces(res: Result) -> np.ndarray:
    """Contact forces [N], shape (n_rec, N + 1): striker-1, 1-2, ..., N-wall."""
    return np.column_stack([res.interface_force, res.wall_force[:, 0]])
