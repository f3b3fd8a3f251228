"""The fe_dynamics target on its CI configuration: its outputs in the shared CI build
(which the regression gate also checks against tests/regression/golden/pipeline_ci.json,
and where a second run has nothing to do: test_ci_workflow.py), and the full set one
config switch away."""

from __future__ import annotations

import xarray as xr

from tests.regression import gate

from .conftest import dry_jobs, smk


def test_fe_target_outputs_in_the_ci_build(ci_run):
    res = ci_run / "results"
    for rel in ("fe_dynamics/chain.nc", "figures/fe_dynamics/model_error.png",
                "figures/fe_dynamics/model_error.pdf", "tables/fe_dynamics/model_error.md",
                "tables/fe_dynamics/model_error.csv"):
        assert (res / rel).stat().st_size > 0, rel
    with xr.open_dataset(res / "fe_dynamics" / "chain.nc") as ds:
        assert ds.attrs["study"] == "fe_dynamics/chain"
        assert float(ds.fe_energy_error.max()) < ds.attrs["fe_energy_tolerance"]
    gated = [k for k in gate.collect(res, {}) if k.startswith("fe_dynamics/")]
    assert len(gated) > 50


def test_full_set_is_one_config_switch_away(tmp_path):
    """`--config 'fe_dynamics={set: full}'` selects the full set: the chain study as four
    chunk jobs (one per velocity) and their merge, the switch study as two (one per
    switch velocity) and their merge, the thickness study (Table 7), the spheres study
    (Table 3), the table10 study (Table 10) and the core_shell study (Fig. 7; the
    reduced set has none of them but one chain job), nothing else of the target; a set
    that does not exist stops the workflow at parse time, naming the key."""
    work = gate.scratch_copy(tmp_path / "full")
    jobs = dry_jobs(work, "fe_dynamics", "--config", "fe_dynamics={set: full}")
    assert jobs.get("fe_dynamics_chunk") == 6, jobs
    assert jobs.get("fe_dynamics_merge") == 2, jobs
    # the thickness, spheres, table10 and core_shell studies
    assert jobs.get("fe_dynamics_study") == 4, jobs
    assert dry_jobs(work, "fe_dynamics").get("fe_dynamics_study") == 1
    r = smk(work, "fe_dynamics", "-n", "--config", "fe_dynamics={set: huge}", check=False)
    assert r.returncode != 0
    assert "config fe_dynamics.set: must be one of ['full', 'reduced']" in r.stdout + r.stderr
