"""Chapter 1 against theory (stated tolerances) and against its golden numbers."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from granular.physics import theory
from granular.studies import ch1

from .goldens import check_golden

CFG = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "ch1.yaml").read_text())[
    "ch1"]


@pytest.fixture(scope="module")
def sweep():
    return ch1.speed_sweep(CFG["speed_sweep"])


@pytest.fixture(scope="module")
def shock():
    return ch1.shock(CFG["shock"])


@pytest.fixture(scope="module")
def solitary():
    return ch1.solitary(CFG["solitary"])


def test_hertz_speed_within_1pct_of_eq10_over_three_decades(sweep):
    h = sweep.sel(exponent=1.5)
    assert float(h.v_m.max() / h.v_m.min()) >= 1e3
    assert np.all(np.abs(h.speed_error) < 0.01), h.speed_error.values


def test_hertz_width_consistent_with_5a(sweep):
    # stated definition: support L implied by the 5 % width of the velocity hump
    h = sweep.sel(exponent=1.5)
    L = theory.solitary_width(1.0, 1.5)
    assert np.all(np.abs(h.support_dem / L - 1) < 0.07), h.support_dem.values


def test_other_exponents_follow_eqs_11_12(sweep):
    # the long-wave approximation degrades as n grows and the wave narrows
    other = sweep.sel(exponent=[n for n in sweep.exponent.values if n != 1.5])
    assert np.all(np.abs(other.speed_error) < 0.04)
    assert np.all(np.abs(other.support_dem / other.support_theory - 1) < 0.07)
    # amplitude law V ~ v_m^((n-1)/(n+1)): the ratio to theory is amplitude-independent
    spread = other.speed_error.max("striker_velocity") - other.speed_error.min("striker_velocity")
    assert np.all(spread < 1e-4)


def test_runs_are_accurate(sweep, shock, solitary):
    for ds in (sweep, shock, solitary):
        assert ds.attrs["energy_error"] <= 1e-6
        assert ds.attrs["stability_margin"] >= 5


def test_shock_reaches_rankine_hugoniot_state(shock):
    D = shock.attrs["D_theory"]
    assert np.all(np.abs(shock.shock_speed / D - 1) < 0.002), shock.shock_speed.values
    damped = shock.sel(eta=[e for e in shock.eta.values if e >= 0.15])
    assert np.all(np.abs(damped.final_ratio - 1) < 0.003)


def test_oscillatory_below_monotonic_above_critical_viscosity(shock):
    eta_c = shock.attrs["eta_c_dem"]
    thr = shock.attrs["overshoot_threshold"]
    for eta in shock.eta.values:
        over = float(shock.overshoot.sel(eta=eta))
        assert (over > thr) == (eta < eta_c), (eta, over)
    # the linear-tail estimate is an upper bound here; the DEM transition lies below it
    assert 0.2 < eta_c < shock.attrs["eta_c_theory"]


def test_solitary_speed_against_eq10(solitary):
    assert abs(solitary.attrs["V_dem"] / solitary.attrs["V_theory"] - 1) < 0.01


def test_ch1_golden(sweep, shock, solitary):
    vals = {}
    for n in sweep.exponent.values:
        for v in sweep.striker_velocity.values:
            s = sweep.sel(exponent=n, striker_velocity=v)
            for var in ("V_dem", "v_m", "width5_dem", "fwhm_dem"):
                vals[f"sweep.{var}.n{n:g}.v{v:g}"] = float(s[var])
    for eta in shock.eta.values:
        vals[f"shock.overshoot.eta{eta:g}"] = float(shock.overshoot.sel(eta=eta))
        vals[f"shock.speed.eta{eta:g}"] = float(shock.shock_speed.sel(eta=eta))
    vals["shock.eta_c_dem"] = shock.attrs["eta_c_dem"]
    vals["shock.eta_c_theory"] = shock.attrs["eta_c_theory"]
    vals["solitary.V_dem"] = solitary.attrs["V_dem"]
    vals["solitary.v_m"] = solitary.attrs["v_m"]
    vals["solitary.peak_force_40"] = float(solitary.peak_contact_force.sel(contact=40))
    # deterministic integrator: only rounding (compiler, libm) may move these
    check_golden("ch1", vals, rtol=1e-7, atol=1e-9)
