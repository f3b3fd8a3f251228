"""The fe_dynamics target alone on its CI configuration, from a clean scratch copy: it
builds (with its input, the tube calibration of contact_laws), a second run has nothing
to do, and every gated number of its dataset repeats its golden
(tests/regression/golden/pipeline_ci.json, the gate's own collection and tolerances).
About 2 min (numba's warm-up, the calibration, the study)."""

from __future__ import annotations

import json

import xarray as xr

from tests.regression import gate

from .conftest import dry_jobs, smk


def test_fe_target_builds_and_repeats_its_goldens(tmp_path):
    work = gate.scratch_copy(tmp_path / "fe")
    smk(work, "fe_dynamics", "--cores", "1")
    res = work / "results"
    for rel in ("fe_dynamics/chain.nc", "figures/fe_dynamics/model_error.png",
                "figures/fe_dynamics/model_error.pdf", "tables/fe_dynamics/model_error.md",
                "tables/fe_dynamics/model_error.csv"):
        assert (res / rel).stat().st_size > 0, rel
    assert dry_jobs(work, "fe_dynamics") == {}
    with xr.open_dataset(res / "fe_dynamics" / "chain.nc") as ds:
        assert ds.attrs["study"] == "fe_dynamics/chain"
        assert float(ds.fe_energy_error.max()) < ds.attrs["fe_energy_tolerance"]
    tol: dict[str, tuple[float, float]] = {}
    new = {k: v for k, v in gate.collect(res, tol).items() if k.startswith("fe_dynamics/")}
    golden = json.loads(gate.GOLDEN.read_text())
    want = {k: v for k, v in golden.items() if k.startswith("fe_dynamics/")}
    assert len(want) > 50
    rows = gate.compare(new, want, gate.RTOL, tol)
    assert not rows, gate.table(rows)


def test_full_set_is_one_config_switch_away(tmp_path):
    """`--config 'fe_dynamics={set: full}'` selects the full set: the chain study and the
    switch study (the reduced set has no switches), nothing else of the target; a set
    that does not exist stops the workflow at parse time, naming the key."""
    work = gate.scratch_copy(tmp_path / "full")
    jobs = dry_jobs(work, "fe_dynamics", "--config", "fe_dynamics={set: full}")
    assert jobs.get("fe_dynamics_study") == 2, jobs
    assert dry_jobs(work, "fe_dynamics").get("fe_dynamics_study") == 1
    r = smk(work, "fe_dynamics", "-n", "--config", "fe_dynamics={set: huge}", check=False)
    assert r.returncode != 0
    assert "config fe_dynamics.set: must be one of ['full', 'reduced']" in r.stdout + r.stderr
