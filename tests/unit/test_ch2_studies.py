"""Chapter 2 study helpers: measures and config errors."""

import numpy as np
import pytest

from granular.core.errors import SceneError
from granular.figures import ch2 as F
from granular.studies import ch2

CHAIN = {"a": 0.01905, "length": 0.01905, "strong": {"material": "steel_ch2"},
         "weak": {"material": "nylon_ch2"}}


def test_first_hump_finds_the_incident_pulse_not_the_larger_reflection():
    t = np.linspace(0, 1, 2001)
    F_ = 1.0 * np.exp(-((t - 0.3) / 0.03) ** 2) + 1.5 * np.exp(-((t - 0.7) / 0.03) ** 2)
    tp, Fp, win = ch2.first_hump(t, F_, 0.2)
    assert tp == pytest.approx(0.3, abs=1e-5)
    assert Fp == pytest.approx(1.0, rel=1e-4)
    assert t[win][-1] < 0.7


def test_unknown_configuration_is_a_scene_error():
    with pytest.raises(SceneError, match="config"):
        ch2.particle_of("S-S", 0.1, CHAIN)


def test_nonpositive_zeta_is_a_scene_error():
    with pytest.raises(SceneError, match="zeta"):
        ch2.particle_of("S-W", -0.1, CHAIN)


def test_unknown_material_is_a_scene_error():
    bad = dict(CHAIN, strong={"material": "unobtainium"})
    with pytest.raises(SceneError, match="material"):
        ch2.particle_of("S-W", 0.1, bad)


def test_particle_of_sandwich_geometry():
    p = ch2.particle_of("W-S-W", 0.5, CHAIN)
    R, r2, r3 = p.radii
    assert r3 == pytest.approx(0.01905 / 2)
    assert (r2 - R) / R == pytest.approx(0.5)
    assert r3 - r2 == pytest.approx(R)
    assert p.rule == "weak_shell"


def test_table1_from_config(tmp_path):
    rows = [{"configuration": "S-W", "shell": "steel_ch2", "core": "nylon_ch2",
             "a": 0.01905, "zeta": 0.55, "count": 14}]
    df = F.table1(rows, tmp_path / "t1")
    assert df["a = l (mm)"].iloc[0] == pytest.approx(19.05)
    assert (tmp_path / "t1.md").is_file() and (tmp_path / "t1.csv").is_file()
