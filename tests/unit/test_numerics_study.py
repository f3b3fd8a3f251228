"""The work-precision study (granular.studies.numerics) and its figures' tables."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from granular.base.errors import SceneError
from granular.base.materials import load_materials
from granular.core.settings import Numerics, Record
from granular.figures import numerics as fig
from granular.numerics.integrate import run
from granular.numerics.lammps_chain import hermite_peaks, unavailable
from granular.scene.chains import sphere_chain
from granular.studies import numerics as wp
from tests.conftest import REPO

CONFIG = yaml.safe_load((REPO / "config" / "numerics.yaml").read_text())["numerics"]
CHAPTERS_CFG = {t: yaml.safe_load((REPO / "config" / f"{t}.yaml").read_text())[t]
                for t in ("ch4_hc", "ch4_kirigami", "ch5")}
CH5_CHAIN = CHAPTERS_CFG["ch5"]["chain"]
LAMMPS_REASON = unavailable()


@pytest.fixture(scope="module")
def tube_cal(tmp_path_factory):
    """A stand-in for the tube calibration (results/contact_laws/tubes_al6061.nc): the
    layout law_spec reads, R/t = 20, a curve F = k w^1.05 on 8 points (the FE
    calibration itself takes minutes; these tests check the study's plumbing)."""
    import xarray as xr

    w = np.linspace(2e-6, 3e-4, 8)
    k, n = 2.0e7, 1.05
    g, p = ("geometry",), ("geometry", "point")
    ds = xr.Dataset({"w": (p, w[None]), "force": (p, (k * w**n)[None]),
                     "n": (g, [n]), "k_link": (g, [k * 2**-n]), "k_wall": (g, [k]),
                     "r_over_t": (g, [20.0])}, coords={"geometry": ["R/t=20"]})
    path = tmp_path_factory.mktemp("cal") / "tubes_al6061.nc"
    ds.to_netcdf(path)
    return str(path)


def _filled(entry: dict) -> dict:
    """A config entry with the chapter blocks the rule fills in (numerics.smk)."""
    return wp.filled_entry(entry, CHAPTERS_CFG)


def _hertz_entry(duration: float = 0.9e-3) -> dict:
    return {"model": "Hertz spheres", "observables": {"contacts": [5, 10, 15],
                                                      "speed": [5, 15]},
            "scene": {"name": "t", "particles": [{"shape": "sphere", "material": "steel_t2",
                                                  "diameter": 0.02, "count": 20}],
                      "striker": {"shape": "sphere", "material": "steel_t2",
                                  "diameter": 0.02, "velocity": 0.3},
                      "end": {"type": "wall", "material": "rigid"}, "duration": duration}}


@pytest.mark.parametrize("name", sorted(CONFIG["scenes"]))
def test_every_scene_of_the_config_builds(name, tube_cal):
    case = wp.case_of(name, _filled(CONFIG["scenes"][name]), inputs=[tube_cal])
    assert case.systems and case.links
    names = wp.observable_names(case)
    assert len(names) == len(set(names)) and len(wp.observable_units(case)) == len(names)


def test_observables_speed_and_ratio():
    case = wp.case_of("t", {**_hertz_entry(), "observables": {"contacts": [5],
                                                              "speed": [5, 15],
                                                              "ratio": [5, 15]}})
    assert case.contacts == [5, 15] and case.speed == (5, 15, pytest.approx(0.2))
    pk = np.array([[10.0, 8.0]])
    pt = np.array([[1e-4, 5e-4]])
    v = wp.observables(case, pk, pt)
    # F5, F15, t5, t15, V = 0.2 m / 4e-4 s, F15/F5
    np.testing.assert_allclose(v, [10.0, 8.0, 1e-4, 5e-4, 500.0, 0.8])


def test_a_contact_outside_the_chain_is_refused():
    bad = {**_hertz_entry(), "observables": {"contacts": [25]}}
    with pytest.raises(SceneError, match=r"contact 25 is not in \[0, 20\]"):
        wp.case_of("t", bad)
    with pytest.raises(SceneError, match="exactly one of"):
        wp.case_of("t", {"model": "x", "observables": {"contacts": [1]}})


def test_fit_order_recovers_a_power_law():
    dt = np.array([1e-8, 2e-8, 4e-8, 8e-8, 1.6e-7])
    err = 3.0e8 * dt**2
    p, n = wp.fit_order(dt, err, 1e-12, 1e-2)
    assert p == pytest.approx(2.0, abs=1e-12) and n == 5
    assert np.isnan(wp.fit_order(dt[:1], err[:1], 0, 1)[0])


def test_work_precision_of_the_hertz_chain():
    cfg = {"name": "hertz", "entry": _hertz_entry(),
           "methods": {"verlet": {"safety": [50, 100, 200, 400]},
                       "yoshida4": {"safety": [5, 10]},
                       "scipy": {"DOP853": {"rtol": [1e-8]}}},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-12, "max_check": 1e-8},
           "repeat": 1}
    ds = wp.work_precision(cfg)
    assert ds.point.size == 7 and set(ds.method.values) == {"verlet", "yoshida4", "DOP853"}
    # the reference is converged far below the errors measured
    assert float(ds.reference_check.max()) < 1e-10
    # the default (order 2, safety 400) meets 1e-6 (measured 5.7e-7)
    assert float(ds.default_max_error) <= 1e-6
    # Verlet's measured order is 2 (measured 2.00)
    k = list(ds.fixed_method.values).index("verlet")
    assert float(ds.order[k]) == pytest.approx(2.0, abs=0.05)
    # Verlet errors fall by 4 per halving
    v = ds.max_error.values[ds.method.values == "verlet"]
    np.testing.assert_allclose(v[:-1] / v[1:], 4.0, rtol=0.05)
    # CPU times are marked as measurements (the gate and reproducibility skip them)
    assert ds.cpu_time.attrs["nondeterministic"] == "timing"
    assert ds.default_cpu_time.attrs["nondeterministic"] == "timing"
    rows = fig.cheapest_rows(ds)
    assert [r["target"] for r in rows] == list(fig.TARGETS)
    assert "order 4" in rows[1]["cheapest"] or "order 2" in rows[1]["cheapest"]


def test_a_scipy_point_that_scipy_cannot_finish_is_a_gap_with_its_reason(monkeypatch,
                                                                          tmp_path):
    """solve_ivp stopping with an error at one point (seen: LSODA's event location at
    rtol 1e-4) leaves that point without numbers, names it in the dataset, and the
    study, its figure and its table go on."""
    from granular.numerics import reference

    real = wp.run_reference

    def flaky(s, duration, method="DOP853", rtol=1e-12, **kw):
        if method == "LSODA":
            raise reference.SolveIvpFailed(
                f"solve_ivp LSODA at rtol {rtol:g} failed: f(a) and f(b) must have "
                "different signs")
        return real(s, duration, method=method, rtol=rtol, **kw)

    monkeypatch.setattr(wp, "run_reference", flaky)
    cfg = {"name": "hertz", "entry": _hertz_entry(),
           "methods": {"verlet": {"safety": [200, 400]},
                       "scipy": {"DOP853": {"rtol": [1e-8]}, "LSODA": {"rtol": [1e-6]}}},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-12, "max_check": 1e-8},
           "repeat": 1}
    ds = wp.work_precision(cfg)
    lsoda = ds.method.values == "LSODA"
    assert np.all(np.isnan(ds.value.values[lsoda])) and np.isnan(ds.work.values[lsoda]).all()
    assert np.isfinite(ds.max_error.values[~lsoda]).all()
    assert ds.attrs["failed_points"] == ("solve_ivp LSODA at rtol 1e-06 failed: f(a) and "
                                         "f(b) must have different signs")
    assert [p.suffix for p in fig.figure(ds, tmp_path / "w")] == [".png", ".pdf"]
    rows = fig.cheapest_rows(ds)
    assert "DOP853" in rows[0]["best scipy"]


def test_a_reference_that_is_not_converged_is_refused():
    cfg = {"name": "hertz", "entry": _hertz_entry(), "methods": {},
           "reference": {"rtol": 1e-6, "check_rtol": 1e-5, "max_check": 1e-12},
           "repeat": 1}
    with pytest.raises(SceneError, match="tighten reference.rtol"):
        wp.work_precision(cfg)


def test_hermite_peak_extraction_matches_the_kernel():
    # the LAMMPS cross-check extracts peaks from sampled trajectories; on this solver's
    # own trajectory it gives the kernel's in-kernel peaks (measured 7e-14, 6e-11)
    s = sphere_chain(load_materials()["steel_t2"], 20, 0.01, 0.3, wall=True)
    links = list(range(21))
    r = run(s, 0.9e-3, Record(links=tuple(links), bodies=None,
                               fields=("displacement", "velocity")), Numerics())
    F, t = hermite_peaks(r.time, r.displacement, r.velocity, s, links)
    np.testing.assert_allclose(F, r.peak_force, rtol=1e-12)
    np.testing.assert_allclose(t, r.peak_force_time, rtol=1e-9)


def test_a_batch_may_vary_any_key_of_its_base_scene():
    base = _hertz_entry()["scene"]
    entry = {"model": "m", "observables": {"contacts": [5]},
             "batch": {"base": base, "vary": {"key": "particles[0].diameter",
                                              "values": [0.01, 0.02]}}}
    case = wp.case_of("b", entry)
    assert len(case.systems) == 2 and case.batch
    m = [s.mass[1] for s in case.systems]
    assert m[1] / m[0] == pytest.approx(8.0)  # diameter doubled: mass x 8
    bad = {**entry, "batch": {"base": base, "vary": {"key": "particles[3].diameter",
                                                     "values": [0.01]}}}
    with pytest.raises(SceneError, match="not a key of the batch's base scene"):
        wp.case_of("b", bad)


def test_a_hollow_cylinder_scene_needs_its_calibration_and_runs(tube_cal):
    entry = _filled(CONFIG["scenes"]["ch4_hollow"])
    with pytest.raises(SceneError, match="needs the tube calibration dataset"):
        wp.case_of("h", entry)
    case = wp.case_of("h", entry, inputs=[tube_cal])
    s = case.systems[0]
    # the chapter's chain: striker, 20 tubes, wall; every link the tabulated curve
    assert s.n_bodies == 22 and set(s.kind.tolist()) == {int(s.kind[0])}
    assert s.law(0).name == "tabulated"
    cfg = {"name": "h", "entry": entry,
           "methods": {"verlet": {"safety": [100, 400]}, "scipy": {"DOP853": {"rtol": [1e-8]}}},
           "reference": CONFIG["reference"], "repeat": 1}
    ds = wp.work_precision(cfg, inputs=[tube_cal])
    assert ds.attrs["reference_method"] == "DOP853 at rtol 1e-13"
    # measured on the stand-in law: reference check 1.9e-9 (the 8-point table's cubic
    # pieces), default error 9.3e-7
    assert float(ds.reference_check.max()) < 1e-8
    assert float(ds.default_max_error) < 2e-6


def test_a_kirigami_scene_runs_verlet_only_against_a_finer_verlet():
    entry = _filled({**CONFIG["scenes"]["ch4_kirigami"],
                     "observables": {"contacts": [0, 1], "ratio": [0, 1]}})
    entry["kirigami"]["duration"] = 1.5e-3
    case = wp.case_of("k", entry)
    s = case.systems[0]
    kirigami = CHAPTERS_CFG["ch4_kirigami"]["model"]
    assert s.stateful and case.numerics.safety == kirigami["numerics"]["safety"]
    ref = {**CONFIG["reference"], "verlet_safety": 9600, "verlet_check_safety": 4800}
    cfg = {"name": "k", "entry": entry,
           "methods": {"verlet": {"safety": [150, 600]}, "yoshida4": {"safety": [5]},
                       "scipy": {"DOP853": {"rtol": [1e-8]}}},
           "reference": ref, "repeat": 1}
    ds = wp.work_precision(cfg)
    # scipy cannot integrate the plastic hinges and the order-4 composition refuses
    # them: only the Verlet points are run
    assert set(ds.method.values) == {"verlet"}
    assert ds.attrs["reference_method"] == "velocity Verlet at safety 9600"
    # measured: reference check 7.2e-9; default (safety 600) error 6.1e-7; the Verlet
    # error falls by 16.1 from safety 150 to 600 (second order: 16)
    assert float(ds.reference_check.max()) < 1e-8
    assert float(ds.default_max_error) < 1e-6
    v = ds.max_error.values
    assert v[0] / v[1] == pytest.approx(16.0, rel=0.15)
    bad = {**cfg, "reference": {**ref, "verlet_check_safety": 300, "max_check": 1e-12}}
    with pytest.raises(SceneError, match="raise reference.verlet_safety"):
        wp.work_precision(bad)


def test_ch5_map_form_builds_the_chapters_members_and_refuses_tubes():
    """One batch of a Chapter 5 map: the members as granular.studies.ch5 builds them, at
    the longest member's run length; hollow members need a calibration the numerics
    study does not take, and are refused naming the key."""
    from granular.base.errors import SceneError

    entry = {"model": "ch5", "observables": {"contacts": [1, 21], "ratio": [1, 21]},
             "ch5_map": {"map": {"layers": 1, "mass": [1, 4], "modulus": [10]},
                         "chain": CH5_CHAIN}}
    case = wp.case_of("t", entry)
    assert case.batch and len(case.systems) == 2
    assert case.parameters["mass"].tolist() == [1.0, 4.0]
    assert all(s.n_bodies == 32 for s in case.systems)  # striker, 30 cylinders, wall
    bad = {**entry, "ch5_map": {**entry["ch5_map"],
                                "map": {"layers": 1, "r_over_t": [4]}}}
    with pytest.raises(SceneError, match="ch5_map.map.r_over_t"):
        wp.case_of("t", bad)
    # the reference form: each member integrated on its own, the same as a run of
    # that member alone
    from granular.numerics.reference import run_reference

    pk, pt, nfev = wp.run_scipy(case, "DOP853", 1e-8, per_member=True)
    for m, s in enumerate(case.systems):
        r = run_reference(s, case.duration, links=case.links, rtol=1e-8)
        np.testing.assert_array_equal(pk[m], r.peak_force)
        np.testing.assert_array_equal(pt[m], r.peak_force_time)
    joined = wp.run_scipy(case, "DOP853", 1e-8)[0]
    assert pk.shape == joined.shape == (2, 2)


def test_the_check_and_the_default_are_sweep_points_run_once():
    """The reference check (DOP853 at check_rtol) is the DOP853 sweep point at that
    tolerance, and the default is the Verlet point at its safety: one run each, the
    same numbers in both places."""
    cfg = {"name": "hertz", "entry": _hertz_entry(),
           "methods": {"verlet": {"safety": [100, 400]},
                       "scipy": {"DOP853": {"rtol": [1e-8, 1e-12]}}},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-12, "max_check": 1e-8},
           "repeat": 1}
    ds = wp.work_precision(cfg)
    assert ds.attrs["shared_runs"] == ("reference check = DOP853 point at rtol 1e-12; "
                                       "default = verlet point at safety 400")
    # 4 points, the reference; the check and the default shared
    assert ds.attrs["n_runs"] == 5
    k = int(np.flatnonzero((ds.method.values == "DOP853") & (ds.setting.values == 1e-12))[0])
    np.testing.assert_array_equal(ds.error.values[k], ds.reference_check.values)
    v = int(np.flatnonzero((ds.method.values == "verlet") & (ds.setting.values == 400))[0])
    np.testing.assert_array_equal(ds.value.values[v], ds.default_value.values)
    assert float(ds.default_cpu_time) == float(ds.cpu_time.values[v])
    assert float(ds.default_dt) == float(ds.dt.values[v])


def test_the_sweep_runs_the_scenes_own_settings():
    """Sweep points differ from the default only in step and order: the same energy
    samples, no refinement (so the default sits on its curve)."""
    case = wp.case_of("t", _hertz_entry())
    num = wp.sweep_numerics(case, 4, 20)
    assert (num.order, num.safety, num.refinements, num.dt) == (4, 20.0, 0, None)
    assert num.energy_samples == case.numerics.energy_samples == 2000
    assert num.energy_tolerance == case.numerics.energy_tolerance


def test_predicted_cpu_grows_at_least_with_the_methods_order():
    # one point: DOP853's nominal order 8, a decade costs 10**(1/8)
    assert wp.predicted_cpu("DOP853", [(1e-6, 1.0)], 1e-7) == pytest.approx(10 ** 0.125)
    # two points: their slope (here 1/2 per decade), within [1/order, 1]
    assert wp.predicted_cpu("DOP853", [(1e-6, 1.0), (1e-8, 10.0)], 1e-10) == pytest.approx(
        100.0)
    assert wp.predicted_cpu("Radau", [(1e-4, 1.0), (1e-6, 0.5)], 1e-8) == pytest.approx(
        0.5 * 100 ** 0.2)
    assert wp.predicted_cpu("LSODA", [], 1e-6) == 0.0


def test_a_call_beyond_its_cpu_cap_is_stopped():
    def busy() -> int:
        n = 0
        while True:  # only the cap ends it
            n += 1

    with pytest.raises(wp.OverBudget):
        wp._cpu(busy, 1, cap=0.05)
    import signal

    # the timer and the handler are restored
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)
    assert signal.getsignal(signal.SIGPROF) in (signal.SIG_DFL, None)
    out, best, calls = wp._cpu(lambda: 3, 3, long_call=1.0, cap=10.0)
    assert out == 3 and calls == 3  # short calls: timed up to `repeat` times


def test_scipy_points_beyond_the_budget_are_kept_without_numbers(monkeypatch, tmp_path):
    """A point predicted beyond the budget is not run; one that reaches it is stopped;
    the method's tighter points are not run; all are named and drawn as such. (Timing
    made deterministic: Radau's runs never end on their own, and DOP853's tightest
    point is predicted far beyond the budget.)"""
    real = wp.run_scipy
    calls = []
    full = wp.case_of("hertz", _hertz_entry()).duration

    def counted(case, method, rtol, per_member=False):
        calls.append((method, rtol))
        if method == "Radau" and case.duration == full:  # (not the short warm-up)
            while True:  # only the budget's cap ends it
                pass
        return real(case, method, rtol, per_member=per_member)

    real_guess = wp.predicted_cpu
    monkeypatch.setattr(wp, "run_scipy", counted)
    monkeypatch.setattr(wp, "predicted_cpu", lambda m, done, x: 1e9 if (
        m == "DOP853" and x < 1e-9) else real_guess(m, done, x))
    cfg = {"name": "hertz", "entry": _hertz_entry(),
           "methods": {"verlet": {"safety": [400]},
                       "scipy": {"DOP853": {"rtol": [1e-4, 1e-6, 1e-10]},
                                 "Radau": {"rtol": [1e-4, 1e-6]}}},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-11, "max_check": 1e-8},
           "repeat": 1, "budget": 0.5}
    ds = wp.work_precision(cfg)
    status = dict(zip(zip(ds.method.values, ds.setting.values, strict=True),
                      ds.status.values, strict=True))
    assert status == {("verlet", 400.0): "run", ("DOP853", 1e-4): "run",
                      ("DOP853", 1e-6): "run", ("DOP853", 1e-10): "beyond budget",
                      ("Radau", 1e-4): "beyond budget", ("Radau", 1e-6): "beyond budget"}
    assert ("Radau", 1e-6) not in calls and ("DOP853", 1e-10) not in calls
    assert ds.attrs["budget"] == 0.5
    assert ds.attrs["budget_points"] == (
        "DOP853 at rtol 1e-10: not run, beyond the budget of 0.5 s (predicted 1e+09 s "
        "from rtol 1e-06); Radau at rtol 0.0001: stopped at the budget of 0.5 s; Radau at "
        "rtol 1e-06: not run, beyond the budget of 0.5 s (a looser point was)")
    over = ds.status.values == "beyond budget"
    assert np.isnan(ds.max_error.values[over]).all() and np.isnan(ds.cpu_time.values[over]).all()
    assert np.isfinite(ds.max_error.values[~over]).all()
    assert [p.suffix for p in fig.figure(ds, tmp_path / "w")] == [".png", ".pdf"]
    # a DOP853 point run reaches 1e-3; 1e-6 only the unrun rtol 1e-10 point could have
    # (rtol 1e-6: 1.3e-6), and the table says why (never "none reached it")
    rows = fig.cheapest_rows(ds)
    assert rows[0]["best scipy"] in ("DOP853, rtol 0.0001", "DOP853, rtol 1e-06")
    assert rows[1]["target"] == 1e-6
    assert rows[1]["best scipy"] == "none within the budget"


def test_scaled_entry_keeps_the_share_of_the_chain():
    e = wp.scaled_entry(_hertz_entry(), 200)
    assert e["scene"]["particles"][0]["count"] == 200
    assert e["scene"]["duration"] == pytest.approx(9.0e-3)
    assert e["observables"] == {"contacts": [50, 100, 150], "speed": [50, 150]}
    same = wp.scaled_entry(_hertz_entry(), 20)
    assert same["observables"] == _hertz_entry()["observables"]
    with pytest.raises(SceneError, match="plain `scene` form"):
        wp.scaled_entry({"batch": {}}, 20)


def test_ratio_vs_n_on_two_short_chains():
    cfg = {"entry": _hertz_entry(), "counts": [10, 20],
           "scipy": {"DOP853": {"rtol": [1e-7, 1e-8, 1e-9]}},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-12, "max_check": 1e-8},
           "repeat": 1, "lammps": False}
    ds = wp.ratio_vs_n(cfg)
    assert ds["count"].values.tolist() == [10, 20]
    assert ds.n_bodies.values.tolist() == [12, 22]
    # the default meets 1e-6 at both lengths (N = 20: 5.65e-7 as in the study's scene)
    assert (ds.default_error.values <= 1e-6).all()
    assert float(ds.default_error.values[1]) == pytest.approx(5.65e-7, rel=0.02)
    assert ds.attrs["lammps"] == "not run: switched off"
    assert np.isnan(ds.lammps_cpu_time.values).all()
    # every point of every length; the best is at most the default's error
    assert ds.point.size == 6 and ds.point_count.values.tolist() == [10] * 3 + [20] * 3
    ok = np.isfinite(ds.best_scipy_error.values)
    assert (ds.best_scipy_error.values[ok] <= ds.default_error.values[ok]).all()
    assert ds.speedup_over_scipy.attrs["nondeterministic"] == "timing"


@pytest.mark.skipif(LAMMPS_REASON is not None, reason=f"LAMMPS: {LAMMPS_REASON}")
def test_ratio_vs_n_times_lammps_at_the_defaults_step():
    cfg = {"entry": _hertz_entry(), "counts": [20], "scipy": {},
           "reference": {"rtol": 1e-13, "check_rtol": 1e-12, "max_check": 1e-8},
           "repeat": 1}
    ds = wp.ratio_vs_n(cfg)
    assert ds.attrs["lammps"] == "ran"
    # the same scheme at the same step: the same error (measured 5.649e-7 against the
    # default's 5.651e-7; read every 10 steps, LAMMPS's peaks are within 2.1e-8 of this
    # solver's)
    assert float(ds.lammps_error[0]) == pytest.approx(float(ds.default_error[0]), rel=0.01)
    assert float(ds.lammps_difference[0]) < 5e-8
    assert float(ds.lammps_cpu_time[0]) > 0
