"""Batches of independent chains in one kernel call (numerics.batch)."""

from __future__ import annotations

import numpy as np
import pytest

from granular.base.errors import RunRefused
from granular.core.settings import Numerics, Record
from granular.numerics.batch import run_batch
from granular.numerics.integrate import choose_dt, energy_errors, run
from granular.scene.chains import sphere_chain

R = 0.01


def _members(steel, n=12, count=20):
    return [sphere_chain(steel, count, R, v, wall=True) for v in np.linspace(0.1, 1.0, n)]


def test_batch_members_match_their_own_runs(steel):
    systems = _members(steel)
    rec = Record(links=(5, 15), bodies=(5, 15), fields=("contact_force",), interval=2e-6)
    num = Numerics(dt=2e-8)
    b = run_batch(systems, 6e-4, rec, num)
    assert b.groups == [list(range(len(systems)))]
    for s, m in zip(systems, b.members, strict=True):
        r = run(s, 6e-4, rec, num)
        # same step, different force loop (scatter against the all-Hertz loop)
        np.testing.assert_allclose(m.peak_force, r.peak_force, rtol=1e-12)
        np.testing.assert_allclose(m.peak_force_time, r.peak_force_time, rtol=1e-12)
        np.testing.assert_allclose(m.contact_force, r.contact_force, rtol=1e-9, atol=1e-9)
        assert m.energy_error == pytest.approx(r.energy_error, rel=1e-6)
        assert m.momentum_error < 1e-12
        assert list(m.links) == [5, 15] and list(m.bodies) == [5, 15]


def test_members_are_grouped_by_step_and_the_overhead_is_bounded(steel):
    systems = _members(steel, n=12)
    b = run_batch(systems, 6e-4, Record(links=(10,), bodies=(), fields=()),
                  dt_spread=1.25)
    # striker speeds over a decade: a-priori steps spread by about 10^(1/5) = 1.58,
    # so at least two groups, each within 1.25
    own = np.array([choose_dt(s, 6e-4, Numerics())[0] for s in systems])
    assert own.max() / own.min() > 1.5
    assert len(b.groups) >= 2
    for g in b.groups:
        assert own[g].max() / own[g].min() <= 1.25
    assert 1.0 <= b.step_overhead <= 1.25
    one = run_batch(systems, 6e-4, Record(links=(10,), bodies=(), fields=()),
                    dt_spread=np.inf)
    assert len(one.groups) == 1 and one.step_overhead > b.step_overhead
    for a, c in zip(b.members, one.members, strict=True):
        # both meet the default energy tolerance, so the peaks agree to its order
        np.testing.assert_allclose(a.peak_force, c.peak_force, rtol=1e-5)
    assert b.energy_error <= 1e-6


def test_the_energy_check_covers_each_member(steel):
    """A small, light and stiff chain among thirty large ones, all at one step: its own
    energy error is the batch's, while the error of the summed energies (what a check
    of the whole batch would see) hides it under the large chains' energy."""
    good = _members(steel, n=30)
    bad = sphere_chain(steel, 20, 0.002, 0.5, wall=True)  # 125x lighter, 7.5x faster
    num = Numerics(dt=5e-8, energy_tolerance=1.0)
    b = run_batch([*good, bad], 3e-4, Record(fields=()), num)
    alone = run(bad, 3e-4, Record(fields=()), num)
    assert b.members[-1].energy_error == pytest.approx(alone.energy_error, rel=1e-6)
    assert b.energy_error == b.members[-1].energy_error
    E = np.stack([m.energy for m in b.members], axis=1)  # (C, M, 5)
    summed = np.concatenate([E[:, :, :1].mean(1, keepdims=True),
                             E[:, :, 1:].sum(1, keepdims=True)], axis=2)
    assert energy_errors(summed)[0] < 0.1 * b.energy_error
    tol = 3.0 * max(m.energy_error for m in b.members[:-1])
    assert b.energy_error > tol
    with pytest.raises(RunRefused, match=r"batch member\(s\) 30 "):
        run_batch([*good, bad], 3e-4, Record(fields=()),
                  Numerics(dt=5e-8, energy_tolerance=tol))


def test_batch_rejects_bad_input(steel):
    with pytest.raises(ValueError, match="at least one"):
        run_batch([], 1e-3)
    with pytest.raises(ValueError, match="dt_spread"):
        run_batch(_members(steel, 2), 1e-3, dt_spread=0.5)
    with pytest.raises(ValueError, match="record.links"):
        run_batch(_members(steel, 2, count=5), 1e-4, Record(links=(10,)))


def test_batch_dataset_has_a_member_dimension_with_the_swept_parameters(steel, tmp_path):
    import xarray as xr

    from granular.io.dataset import batch_dataset, write_netcdf

    vs = np.linspace(0.1, 1.0, 6)
    b = run_batch([sphere_chain(steel, 20, R, v, wall=True) for v in vs], 6e-4,
                  Record(links=(5, 15), bodies=(5,), fields=("contact_force",),
                         interval=1e-6), dt_spread=np.inf)
    ds = batch_dataset(b, {"striker_velocity": (vs, {"units": "m s-1",
                                                     "long_name": "striker velocity"})})
    assert ds.peak_contact_force.dims == ("member", "contact")
    assert ds.contact_force.dims == ("member", "time", "contact")
    np.testing.assert_array_equal(ds.striker_velocity.values, vs)
    np.testing.assert_array_equal(ds.peak_contact_force.values[3], b.members[3].peak_force)
    assert ds.peak_contact_force.attrs["units"] == "N"
    assert float(ds.energy_error.max()) == b.energy_error
    p = write_netcdf(ds, tmp_path / "b.nc")
    back = xr.load_dataset(p)
    np.testing.assert_array_equal(back.peak_contact_force.values, ds.peak_contact_force.values)
    # members in several groups have different sample grids: maxima only
    b2 = run_batch([sphere_chain(steel, 20, R, v, wall=True) for v in vs], 6e-4,
                   Record(links=(5,), bodies=(), fields=("contact_force",), interval=1e-6))
    ds2 = batch_dataset(b2, {"striker_velocity": (vs, {"units": "m s-1"})})
    assert len(b2.groups) > 1 and "contact_force" not in ds2 and "peak_time" in ds2
