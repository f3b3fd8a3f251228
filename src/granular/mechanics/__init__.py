"""Quasi-static plane-strain mechanics of the chain's particles (finite elements).

The dissertation takes three contact laws from finite-element models or guesses: the
hollow-cylinder power law of Chapter 4.1 (Fig. 28), the same law for the brass tubes of
Chapter 5, and the effective modulus of core-shell and sandwich particles of Chapter 2
(Eqs. 26-27). This layer computes them from elasticity, once:

* :mod:`.mesh` -- graded triangle meshes of a quarter of a layered (or hollow) disc;
* :mod:`.fem` -- P2 plane-strain elasticity with unilateral frictionless contact
  against a rigid flat (small strain, or total-Lagrangian St. Venant-Kirchhoff);
* :mod:`.cylinders` -- the compression of one cylinder between two flats, its limits
  (Johnson's disc formula, Roark's ring, Hertz's half-width), the power-law fit and
  the link laws of the chain;
* :mod:`.readings` -- the set-up's readings of one curve (platen, link, wall), apart so
  that :mod:`.calibrated` reads calibrations without importing the FE solver.
"""
