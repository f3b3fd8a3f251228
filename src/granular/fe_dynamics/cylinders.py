"""Chains of solid or layered cylinders struck by a sphere, in plane-strain FE.

Zhang sec. 5.1.3-5.1.4 (Table 10's experimental configurations): parts of solid
cylinders of one diameter and length, each part its own material, in a row on a fixed
rigid wall, struck on the first cylinder's side by a sphere; and sec. 2.1.3 (Chapter
2's composite chains): core-shell cylinders, the core and the shell tied. Every cylinder
is a meshed half section (:func:`.meshes.half_section`, one layer per material) of the
chain's plane-strain model; the sphere enters as an external :class:`.model.Striker` on
the local 3D sphere-cylinder Hertz law (:func:`.ch4.sphere_striker`) with the first
cylinder's outer material, spread over the cylinder's length.

The penalty stiffness of the contacts is set from the softest outer material of the
chain (:class:`.model.Options`), so a chain whose surfaces mix materials of very
different moduli (steel and nylon, 56 : 1) makes its stiff contacts far too compliant;
:func:`cylinder_chain` refuses a ratio of the outer layers' moduli above
:data:`MAX_MODULUS_RATIO`. The layers inside a body may differ by any ratio (a steel
shell on a nylon core): they are tied, not in contact.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from granular.base.checks import in_range
from granular.base.errors import SceneError
from granular.base.materials import Material

from .ch4 import sphere_striker
from .meshes import half_section
from .model import Body, Chain, Options, Result, run

__all__ = ["cylinder_chain", "contact_forces", "MAX_MODULUS_RATIO"]

#: the largest ratio of the contact surfaces' plane-strain moduli E / (1 - nu^2) accepted: the
#: penalty of the stiffest contacts is then at least 1/MAX_MODULUS_RATIO of its own
MAX_MODULUS_RATIO = 4.0


def cylinder_chain(materials: Sequence[Material | tuple[Material, ...]], a: float,
                   length: float, sphere: Material, sphere_diameter: float,
                   velocity: float, duration: float, h_contact: float, grading: float,
                   record_interval: float, hertz: str = "elliptical",
                   radii: tuple[float, ...] | None = None) -> tuple[Result, Chain]:
    """Run solid or layered cylinders (left to right) on a rigid wall, struck by a
    sphere, plane-strain FE.

    Parameters
    ----------
    materials : sequence, length N (2 to 60)
        The cylinders from the struck end: each a Material (a solid cylinder) or a tuple
        of Materials, one per layer of ``radii`` (core first).
    a, length : float
        Diameter 2R and length of every cylinder [m].
    sphere : Material
        The striker's material (its mass is that of a sphere of ``sphere_diameter``).
    sphere_diameter : float
        [m], > 0.
    velocity : float
        The sphere's speed [m/s], in (0, 20].
    duration : float
        Simulated time [s], > 0.
    h_contact : float
        Contact-surface element size [m], in (0, R / 4].
    grading : float
        Growth of the element size away from the contacts.
    record_interval : float
        Record interval [s], > 0.
    hertz : {"elliptical", "equivalent"}
        Hertz form of the sphere on the first cylinder.
    radii : tuple of float, optional
        Outer radius of each layer [m], increasing, the last ``a / 2``; default ``(a /
        2,)`` (solid). Every cylinder has these layers.

    Returns
    -------
    (Result, Chain)
        The run and the assembled chain; :func:`contact_forces` gives its contact
        forces in the DEM's order.
    """
    layers = [m if isinstance(m, tuple) else (m,) for m in materials]
    if not 2 <= len(layers) <= 60:
        raise SceneError("materials", f"need 2 to 60 cylinders, got {len(layers)}")
    R = 0.5 * float(a)
    radii = (R,) if radii is None else tuple(float(r) for r in radii)
    if not (all(0.0 < r0 < r1 for r0, r1 in zip(radii, radii[1:], strict=False))
            and radii[0] > 0.0 and math.isclose(radii[-1], R, rel_tol=1e-9)):
        raise SceneError("radii", f"must increase from above 0 to a / 2 = {R:.6g} m, got "
                                  f"{radii}")
    if any(len(m) != len(radii) for m in layers):
        raise SceneError("materials", f"every cylinder needs one material per layer "
                                      f"({len(radii)}), got {[len(m) for m in layers]}")
    in_range(h_contact, "h_contact", 0.0, 0.25 * R, "m, R/4 at most", lo_open=True)
    in_range(velocity, "velocity", 0.0, 20.0, "m/s", lo_open=True)
    ep = [m[-1].E / (1.0 - m[-1].nu**2) for m in layers]
    if max(ep) / min(ep) > MAX_MODULUS_RATIO:
        raise SceneError("materials", f"the contact surfaces' plane-strain moduli span "
                                      f"{max(ep) / min(ep):.3g} : 1, above "
                                      f"{MAX_MODULUS_RATIO:g}: the penalty (set from the "
                                      f"softest) would make the stiff contacts too "
                                      f"compliant")
    rs = 0.5 * float(sphere_diameter)
    mass = sphere.rho * 4.0 / 3.0 * math.pi * rs**3
    st = sphere_striker(sphere, float(sphere_diameter), layers[0][-1], R, mass,
                        float(velocity), hertz)
    if st.patch < h_contact:  # the patch must cover one contact segment
        st = replace(st, patch=float(h_contact))
    mesh = half_section(radii, 0.0, h_contact=h_contact, grading=grading)
    bodies = [Body(mesh, m, label=f"cylinder {i + 1}") for i, m in enumerate(layers)]
    chain = Chain.build(bodies, Options(kinematics="plane_strain", length=float(length),
                                        wall=True), striker=st)
    res = run(chain, float(duration),
              n_records=max(2, int(round(duration / record_interval))))
    return res, chain


def contact_forces(res: Result) -> np.ndarray:
    """Contact forces [N], shape (n_rec, N + 1): sphere-1, 1-2, ..., N-wall (the walls
    are the fixed right wall first, then the striker: :meth:`.model.Chain.build`)."""
    return np.column_stack([res.wall_force[:, 1], res.interface_force, res.wall_force[:, 0]])
