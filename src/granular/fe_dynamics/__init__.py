"""Elastodynamic finite elements of chains of deformable bodies (2D).

The dissertation's simulated numbers come from 3D ABAQUS/Explicit models of whole
chains; the pipeline stands in for them with point-mass chains whose links come from a
static calibration (:mod:`granular.mechanics`). This layer is the check on that
reduction: explicit central-difference dynamics of every body of the chain, in plane
strain (cylinders, tubes, core-shell cylinders) or axisymmetric (spheres on their
common axis), total-Lagrangian St. Venant-Kirchhoff (or small strain), frictionless
unilateral contact between neighbours and with rigid walls.

* :mod:`.meshes` -- half sections of the bodies (the chain axis is a symmetry line);
* :mod:`.elements` -- six-node triangles, HRZ lumped mass, the element stable step;
* :mod:`.kernels` -- the numba element loop, the smoothed-penalty contact, the step;
* :mod:`.model` -- bodies, options, assembly, :func:`run` and its checks;
* :mod:`.analytic` -- closed forms the solver is validated against;
* :mod:`.calculix` -- the same scenes as CalculiX decks (independent cross-check).
"""

from . import calculix
from .meshes import BodyMesh, half_section, strip
from .model import Body, Chain, Flat, Options, Result, Striker, run, stable_step

__all__ = ["BodyMesh", "calculix", "half_section", "strip", "Body", "Chain", "Flat",
           "Options", "Result", "Striker", "run", "stable_step"]
