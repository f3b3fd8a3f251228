"""Programmatic builders of common chains (the Python route beside scene files).

Scene files (:mod:`granular.scene`) describe arbitrary chains; this module builds the
plain one that tests, benchmarks and quick studies keep needing, directly as a
:class:`~granular.core.system.System`.
"""

from __future__ import annotations

import math

import numpy as np

from granular.base.materials import Material
from granular.core.system import System
from granular.laws.contact import hertz_sphere_flat, hertz_sphere_sphere, power_law

__all__ = ["sphere_chain"]


def sphere_chain(mat: Material, n_particles: int, radius: float, v0: float,
                 wall: bool = False, exponent: float = 1.5,
                 reference_overlap: float = 1e-6, **extra: np.ndarray) -> System:
    """Striker (body 0) + ``n_particles`` identical spheres (+ a rigid wall), at rest, touching.

    Parameters
    ----------
    mat : Material
        Material of the striker and the spheres.
    n_particles : int
        Chain particles N (bodies 1..N).
    radius : float
        Sphere radius [m]; the striker is identical.
    v0 : float
        Striker velocity [m/s].
    wall : bool
        Add a rigid wall as body N+1 (Hertz sphere-flat contact).
    exponent : float
        Contact exponent n. For n != 3/2 every Hertz coefficient is rescaled to
        ``K (d_ref)^(3/2 - n)`` so that each contact carries its Hertz force at the
        reference overlap ``d_ref`` (``reference_overlap`` [m]).
    **extra
        Optional-term arrays passed to :class:`System` (``dashpot``, ``f_ext`` ...).
    """
    law = hertz_sphere_sphere(mat, radius, mat, radius)
    m = mat.rho * 4.0 / 3.0 * math.pi * radius**3
    nb = n_particles + 1 + (1 if wall else 0)
    mass = np.full(nb, m)
    K = [law.K] * n_particles
    if wall:
        mass[-1] = np.inf
        K.append(hertz_sphere_flat(mat, radius, None).K)
    nl = len(K)
    K = np.array(K)
    if exponent != 1.5:
        K = K * reference_overlap ** (1.5 - exponent)
    v = np.zeros(nb)
    v[0] = v0
    return System(mass=mass, u0=np.zeros(nb), v0=v, left=np.arange(nl),
                  right=np.arange(nl) + 1, laws=[power_law(k, exponent) for k in K],
                  gap=np.zeros(nl), spacing=np.full(nl, 2 * radius), **extra)
