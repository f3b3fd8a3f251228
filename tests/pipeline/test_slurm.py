"""Chapter 3 through a real SLURM (single node on localhost) with the repository's
profile, against the local run of the same configuration.

The cluster (``tests/pipeline/slurm.py``) needs root to install Debian's slurm-wlm and
munge; where it cannot start, the test is skipped with the reason, and the dry run of
the profile still runs.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import xarray as xr

from tests.regression import gate

from . import slurm
from .conftest import dry_jobs

PROFILE = "workflow/profiles/slurm"


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    try:
        slurm.install()
        c = slurm.Cluster(tmp_path_factory.mktemp("slurm")).start()
    except slurm.Unavailable as exc:
        pytest.skip(f"SLURM cannot start here: {exc}")
    yield c
    c.stop()


def test_profile_dry_run(ci_run):
    jobs = dry_jobs(ci_run, "ch3", "--forceall", "--profile", PROFILE)
    assert jobs["ch3_study"] == 3 and jobs["ch3_render"] == 1, jobs


#: Chapter 3's studies and one of its tables: both kinds of job (a study's sweep and the
#: render job that reads them: every figure and table of the chapter)
SLURM_TARGETS = ("results/ch3/sensor.nc", "results/ch3/groups.nc", "results/ch3/decay.nc",
                 "results/tables/ch3/table3.csv")


def test_ch3_on_slurm_matches_the_local_run(ci_run, cluster, tmp_path):
    work = gate.scratch_copy(tmp_path / "slurm_run")
    env = dict(gate.pipeline_env(), SLURM_CONF=cluster.env["SLURM_CONF"])
    cmd = [sys.executable, "-m", "snakemake", *SLURM_TARGETS, "--profile", PROFILE,
           "--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks",
           "5", "--slurm-no-account", "--slurm-keep-successful-logs", "--configfile",
           *[str(c.relative_to(gate.REPO)) for c in gate.CI_CONFIGS]]
    r = subprocess.run(cmd, cwd=work, capture_output=True, text=True, env=env, timeout=1200)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:] + cluster.logs()
    assert "slurm" in (r.stdout + r.stderr).lower()
    logs = list((work / ".snakemake" / "slurm_logs").rglob("*.log"))
    assert len(logs) >= 3, "no SLURM job logs: did the jobs run through sbatch?"
    for study in ("sensor", "groups", "decay"):
        rel = f"results/ch3/{study}.nc"
        with xr.open_dataset(ci_run / rel) as a, xr.open_dataset(work / rel) as b:
            assert sorted(a.data_vars) == sorted(b.data_vars)
            for name in a.data_vars:
                assert a[name].values.tobytes() == b[name].values.tobytes(), (study, name)
                np.testing.assert_array_equal(a[name].values, b[name].values)
    # the table stage ran too, with the dissertation's numbers
    assert (work / "results" / "tables" / "ch3" / "table3.csv").stat().st_size > 0
    assert dry_jobs(work, *SLURM_TARGETS) == {}  # nothing left to do
