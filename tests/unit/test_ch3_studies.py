"""Chapter 3 DEM: equivalent systems give identical motions; measurement helpers; errors."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.settings import Numerics, Record
from granular.numerics.integrate import choose_dt, run
from granular.physics import equivalence as eq
from granular.scene import build_scene
from granular.studies import ch3

BASE = {
    "name": "t",
    "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 10}],
    "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "velocity": 0.4},
    "end": {"type": "wall", "material": "rigid"},
    "duration": 1e-3,
}


def _run_pair(spec_a, D_a, spec_b, D_b, v=0.4, duration=1.0e-3, same_dt=True, dt_scale=1.0):
    sa = build_scene(ch3.chain_scene(BASE, spec_a, D_a, v, duration))
    sb = build_scene(ch3.chain_scene(BASE, spec_b, D_b, v, duration))
    dt_a = choose_dt(sa.system, duration, sa.numerics)[0]
    dt_b = choose_dt(sb.system, duration, sb.numerics)[0]
    dt = min(dt_a, dt_b)
    rec = Record(links=(), bodies=tuple(range(1, 11)), fields=("velocity",))
    ra = run(sa.system, duration, rec, Numerics(dt=dt))
    rb = run(sb.system, duration, rec, Numerics(dt=dt if same_dt else dt * dt_scale))
    return ra, rb


def test_equal_beta_gives_identical_motions():
    """Generalized equivalence (Eq. 28): equal beta and v_i, rigid wall -> same v(t).

    Both systems are integrated with the SAME time step. The claim is about the ODE:
    with equal beta the two chains obey one ODE with one initial state, and velocity
    Verlet with one dt is then one discrete map, so the records agree to round-off.
    With different steps each run carries its own truncation error (3e-6 measured
    in the next test, interpolation onto common times included), which would hide the
    1e-9 equality under integrator error.
    """
    mats = load_materials()
    D_b = eq.generalized_diameter(mats["brass_t2"], mats["steel_t2"], 0.020)
    ra, rb = _run_pair("steel_t2", 0.020, "brass_t2", D_b)
    assert ra.dt == rb.dt and ra.nsteps == rb.nsteps
    err = eq.equivalence_error(ra.velocity, rb.velocity)
    assert err <= 1e-9
    # the masses really differ (not a trivially identical system)
    assert rb.system.mass[1] / ra.system.mass[1] == pytest.approx(0.468, abs=0.001)


def test_different_dt_hides_equivalence_under_truncation_error():
    """Why the equality tests share dt: a 30 % larger step changes the record by far more
    than 1e-9 (the Verlet truncation error), although beta is equal."""
    mats = load_materials()
    D_b = eq.generalized_diameter(mats["brass_t2"], mats["steel_t2"], 0.020)
    ra, rb = _run_pair("steel_t2", 0.020, "brass_t2", D_b, same_dt=False, dt_scale=1.3)
    assert rb.dt != ra.dt
    n = min(ra.time.size, rb.time.size)
    # compare at common times by interpolation of b on a's grid
    vb = np.stack([np.interp(ra.time[:n], rb.time, rb.velocity[:, k]) for k in range(10)], 1)
    err = eq.equivalence_error(ra.velocity[:n], vb)
    assert 1e-9 < err < 1e-2


def test_restricted_pair_equal_speed_and_width():
    """Restricted equivalence: equal c and equal R -> equal DEM wave speed and width."""
    a = {"E": 200e9, "rho": 7900.0, "nu": 0.28}
    nu_b, rho_b = 0.36, 4400.0
    E_b = a["E"] / (a["rho"] * (1 - a["nu"] ** 2)) * rho_b * (1 - nu_b**2)
    b = {"E": E_b, "rho": rho_b, "nu": nu_b}
    ra, rb = _run_pair(a, 0.02, b, 0.02)
    Va, La, _ = ch3._wave_measures(ra, (3, 7), 0.02, 0.2)
    Vb, Lb, _ = ch3._wave_measures(rb, (3, 7), 0.02, 0.2)
    assert abs(Vb / Va - 1) <= 1e-9
    assert abs(Lb / La - 1) <= 1e-9
    # the measured wave is the Nesterenko wave: speed within 3 % of Eq. 37 at the DEM v_m
    c = eq.sound_speed(Material("a", **a))
    _, _, vm = ch3._wave_measures(ra, (3, 7), 0.02, 0.2)
    assert abs(Va / float(eq.speed_from_vm(vm, c)) - 1) < 0.03


def test_hump_peak_on_analytic_records():
    t = np.linspace(0.0, 10.0, 2001)
    y = np.exp(-((t - 3.3337) ** 2) / 0.5) + 2.0 * np.exp(-((t - 7.0) ** 2) / 0.5)
    tp, yp = ch3.hump_peak(t, y, 0.2)
    # the first hump is chosen although the second is larger
    assert tp == pytest.approx(3.3337, abs=1e-5)
    assert yp == pytest.approx(1.0, abs=1e-5)
    with pytest.raises(ValueError, match="end of the record"):
        ch3.hump_peak(t[:600], np.exp(t[:600]), 0.2)


def _cfg(study):
    path = Path(__file__).resolve().parents[2] / "config" / "ch3.yaml"
    return copy.deepcopy(yaml.safe_load(path.read_text())["ch3"][study])


def test_config_errors_name_the_key():
    cfg = _cfg("sensor")
    cfg["sensors"] = [5, 25]
    cfg["cases"] = cfg["cases"][:1]
    with pytest.raises(SceneError, match=r"sensor\.sensors.*\[1, 19\]"):
        ch3.sensor(cfg)
    cfg = _cfg("sensor")
    cfg["cases"][0]["material"] = "unobtainium"
    with pytest.raises(SceneError, match=r"sensor\.cases\[0\]\.material"):
        ch3.sensor(cfg)
    cfg = _cfg("sensor")
    cfg["cases"][0]["paper"] = {"V_lab": "ch3.t3.exp.steel"}
    with pytest.raises(SceneError, match=r"cases\[0\]\.paper\.V_lab"):
        ch3.sensor(cfg)
    cfg = _cfg("sensor")
    cfg["hump_fraction"] = 0.7
    with pytest.raises(SceneError, match=r"sensor\.hump_fraction.*\(0, 0\.5\)"):
        ch3.sensor(cfg)
    cfg = _cfg("groups")
    cfg["wave_probes"] = [3, 12]
    with pytest.raises(SceneError, match=r"groups\.wave_probes.*<= 10"):
        ch3.groups(cfg)
    cfg = _cfg("groups")
    cfg["restricted"][1]["b"]["diameter"] = -0.01
    with pytest.raises(SceneError, match=r"groups\.restricted\[1\]\.b\.diameter"):
        ch3.groups(cfg)
    cfg = _cfg("decay")
    cfg["gap"]["after"] = 30
    with pytest.raises(SceneError, match=r"decay\.gap\.gaps\[0\]\.after"):
        ch3.decay(cfg)
