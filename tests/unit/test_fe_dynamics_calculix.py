"""Cross-check of granular.fe_dynamics against CalculiX (an independent engine).

Kept apart from tests/unit/test_fe_dynamics.py because ccx's implicit dynamics with
contact takes minutes on this host; it is skipped where ``ccx`` is not installed
(``apt-get install calculix-ccx``).
"""

from __future__ import annotations

import numpy as np
import pytest

# the moving module (granular.core -> granular.base) is imported in one place
from granular.base.materials import Material
from granular.fe_dynamics import Body, Chain, Options, calculix, half_section, run

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
R = 0.01905 / 2
L = 0.01905


@pytest.mark.skipif(calculix.ccx_available() is None,
                    reason="ccx (CalculiX) not installed: apt-get install calculix-ccx")
def test_calculix_cross_check(tmp_path):
    """Two solid aluminium cylinders (plane strain, the same mesh and penalty
    stiffness), one at 0.5 m/s, on a mesh that resolves the contact (36 um segments,
    contact half-width 50 um). CalculiX: the triangles extruded to C3D15 wedges,
    implicit alpha-method dynamics (consistent mass), face-to-face penalty contact,
    0.1 us increments. Peak force within 1 % and its time within 3 % (the increment
    is 1 % of it). Measured: -0.17 % and -1.2 % (ccx 637.0 N at 9.70 us, fe_dynamics
    638.1 N at 9.82 us), about 150 s for ccx on this host.

    On a mesh that does not resolve the contact (140 um segments) the two codes differ
    by 3-7 % (ccx 634 N at 0.1 us increments, 650 N at 0.2 us; fe_dynamics 604-617 N
    with the smoothing and penalty settings): each under-resolved contact has its own
    error, so the cross-check is made where both are converged."""
    m = half_section((R,), 0.0, h_contact=1e-4, grading=0.35)
    ch = Chain.build([Body(m, (AL,), velocity=0.5), Body(m, (AL,))],
                     Options(length=L, wall=False))
    t_end = 13e-6  # past the peak (about 10 us)
    r = run(ch, t_end, n_records=1000)
    dat = calculix.run_ccx(calculix.pair_deck(ch, t_end, 0.1e-6), tmp_path)
    t, F = calculix.contact_force(dat)
    i = int(np.argmax(F))
    assert i < F.size - 1  # the peak is inside the run
    assert F[i] == pytest.approx(r.peak_interface[0], rel=0.01)
    assert t[i] == pytest.approx(r.t_peak_interface[0], rel=0.03)
