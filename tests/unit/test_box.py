"""The set-up inside a box (granular.mechanics.box): a tube between two flats with rigid
frictionless side walls.

Checks against ring theory and against reciprocity (small strain, a thin ring):

* without walls the tube's diametral compliance is Roark's ring (hoop and shear
  terms), and its side point moves out by about nine tenths of the flat's
  displacement (a thin ring in bending: 0.1366/0.1488 = 0.918);
* with the walls at zero clearance, Maxwell-Betti: the walls' force over the flat's
  equals the free bulge over the flat's displacement (the ring's flexibility is the
  same for its vertical and its horizontal diameter), and the flat's force rises by
  ``1 / (1 - r^2)``, r that ratio;
* at a clearance, the curve is the free one until the bulge reaches the wall, and the
  side point never passes the wall.
"""

from __future__ import annotations

import numpy as np
import pytest

from granular.base.materials import Material
from granular.mechanics import box
from granular.mechanics import cylinders as cyl

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
A = 0.01905
R = A / 2


@pytest.fixture(scope="module")
def ring():
    sec = cyl.tube(AL, A, A, 20.0)
    w = np.array([1e-7, 4e-7])
    return sec, w, box.compress_boxed(sec, w, 0.0, nonlinear=False, grading=0.2,
                                      stresses=False)


def test_free_ring_is_roarks_and_bulges_nine_tenths(ring):
    sec, w, b = ring
    t = R / 20.0
    P = b.free.force / A  # per unit length
    np.testing.assert_allclose(2 * w / P, cyl.roark_ring(AL, R, t), rtol=0.005)  # 0.07 %
    np.testing.assert_allclose(b.bulge_free / w, 0.918, rtol=0.01)  # measured 0.915


def test_walls_at_zero_clearance_obey_reciprocity(ring):
    _, w, b = ring
    r_bulge = b.bulge_free / w
    r_wall = b.wall_force / b.boxed.force
    np.testing.assert_allclose(r_wall, r_bulge, rtol=0.002)  # measured 3e-4
    np.testing.assert_allclose(b.boxed.force / b.free.force, 1 / (1 - r_bulge * r_wall),
                               rtol=0.01)  # 6.17 against 6.15
    assert np.all(np.abs(b.bulge_boxed) <= 1e-12)
    assert b.w_touch() == 0.0


def test_a_clearance_is_free_until_the_wall_is_touched():
    sec = cyl.tube(AL, A, A, 20.0)
    w = np.array([2e-7, 4e-7, 8e-7, 1.6e-6])
    c = 5e-7
    b = box.compress_boxed(sec, w, c, nonlinear=False, grading=0.2, stresses=False)
    before = b.bulge_free < c
    assert before.any() and (~before).any()
    np.testing.assert_allclose(b.boxed.force[before], b.free.force[before], rtol=1e-10)
    assert np.all(b.wall_force[before] == 0.0) and np.all(b.wall_force[~before] > 0.0)
    assert np.all(b.bulge_boxed <= c * (1 + 1e-9))
    wt = b.w_touch()
    assert w[before][-1] < wt < w[~before][0]
    assert np.interp(wt, w, b.bulge_free) == pytest.approx(c, rel=1e-9)
    assert np.isnan(b.w_touch(1.0))  # a wall a metre away is never reached
    with pytest.raises(ValueError, match="narrower"):
        box.clearance_of(0.019, A)
    assert box.clearance_of(0.01910, A) == pytest.approx(2.5e-5)
