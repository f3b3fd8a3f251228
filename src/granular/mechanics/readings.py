"""The readings of one plane-strain compression curve: approach per unit flat
displacement ``w`` (the half diametral compression of one cylinder between flats).

* ``SETUP`` 4: platen-to-platen displacement of the two-cylinder set-up, ``D = 4 w``;
* ``LINK`` 2: centre-to-centre approach of two neighbours in a chain, ``delta = 2 w``;
* ``WALL`` 1: a cylinder on a rigid flat (the chain's end), ``delta_wall = w``.

Why these factors: :mod:`granular.mechanics.cylinders` (module doc). They live here,
apart from the FE model, so that a reader of calibrations
(:mod:`granular.mechanics.calibrated`) does not import the FE solver and scipy.
"""

from __future__ import annotations

__all__ = ["SETUP", "LINK", "WALL"]

SETUP, LINK, WALL = 4.0, 2.0, 1.0
