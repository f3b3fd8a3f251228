"""Cross-check of granular.fe_dynamics against CalculiX (an independent engine).

Kept apart from tests/unit/test_fe_dynamics.py because ccx's implicit dynamics with
contact takes minutes on this host; it is skipped where ``ccx`` is not installed
(``apt-get install calculix-ccx``).
"""

from __future__ import annotations

import numpy as np
import pytest

from granular.core.materials import Material
from granular.fe_dynamics import Body, Chain, Options, calculix, half_section, run

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
R = 0.01905 / 2
L = 0.01905


@pytest.mark.skipif(calculix.ccx_available() is None,
                    reason="ccx (CalculiX) not installed: apt-get install calculix-ccx")
def test_calculix_cross_check(tmp_path):
    """Two solid aluminium cylinders (plane strain, the same mesh and penalty
    stiffness), one at 0.5 m/s. CalculiX: the triangles extruded to C3D15 wedges,
    implicit alpha-method dynamics (consistent mass), face-to-face penalty contact,
    0.2 us increments. Peak force within 3 % and its time within 5 %: the two codes
    differ in element, mass matrix, integrator and contact discretisation, none in the
    physics."""
    m = half_section((R,), 0.0, h_contact=4e-4, grading=0.45)
    ch = Chain.build([Body(m, (AL,), velocity=0.5), Body(m, (AL,))],
                     Options(length=L, wall=False, penalty_factor=10.0))
    t_end = 14e-6  # past the peak (about 10 us)
    r = run(ch, t_end, n_records=1000)
    dat = calculix.run_ccx(calculix.pair_deck(ch, t_end, 0.2e-6), tmp_path)
    t, F = calculix.contact_force(dat)
    i = int(np.argmax(F))
    assert i < F.size - 1  # the peak is inside the run
    assert F[i] == pytest.approx(r.peak_interface[0], rel=0.03)
    assert t[i] == pytest.approx(r.t_peak_interface[0], rel=0.05)
