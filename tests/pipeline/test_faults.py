"""The workflow when things go wrong: a foreign or truncated dataset, kill -9 of Snakemake
mid-run, two runs in one directory, a read-only and a full ``results/`` folder.

Each case must end in a clear message, leave no output marked complete that is not,
and the next run must recover (after ``snakemake --unlock`` where a killed run left its
lock). Every case works on a copy of the session's CI build and rebuilds Chapter 1 (the
cheapest target). The read-only and full-disk cases mount a small tmpfs over a results
folder (root and mount(8) needed; skipped with the reason otherwise).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from tests.regression import gate

from .conftest import REPO, clone_run, smk


def _same_data(a: Path, b: Path) -> None:
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        assert sorted(x.data_vars) == sorted(y.data_vars)
        for k in x.data_vars:
            np.testing.assert_array_equal(x[k].values, y[k].values, err_msg=k)


@pytest.mark.parametrize("damage", ["another_study", "truncated"])
def test_a_bad_dataset_fails_in_one_line_and_the_next_run_rebuilds_it(ci_run, tmp_path,
                                                                     damage):
    work = clone_run(ci_run, tmp_path / "run")
    target = work / "results" / "ch1" / "speed_sweep.nc"
    keep = tmp_path / "speed_sweep.nc"
    shutil.copy2(target, keep)
    if damage == "another_study":
        shutil.copy(work / "results" / "ch1" / "shock.nc", target)
        words = "holds study ch1/shock, not ch1/speed_sweep"
    else:
        data = target.read_bytes()
        target.write_bytes(data[: len(data) // 3])
        words = "not a readable netCDF file"
    r = smk(work, "ch1", "--cores", "2", check=False)
    out = r.stdout + r.stderr
    assert r.returncode != 0
    line = next(ln for ln in out.splitlines() if words in ln)
    assert line.startswith("granular: ") and "speed_sweep.nc" in line
    assert "rerun the workflow to rebuild it" in line
    assert "Traceback" not in out and "KeyError" not in out, out[-3000:]
    # moved aside, nothing deleted; the next run rebuilds it, as it was
    assert (target.parent / "speed_sweep.nc.rejected").is_file() and not target.exists()
    smk(work, "ch1", "--cores", "2")
    _same_data(keep, target)
    assert (work / "results" / "figures" / "ch1" / "speed_width.png").stat().st_size > 0


def _start(work: Path, *args: str) -> subprocess.Popen:
    cmd = [sys.executable, "-m", "snakemake", *args, "--configfile",
           *[str(c.relative_to(REPO)) for c in gate.CI_CONFIGS]]
    return subprocess.Popen(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env=gate.pipeline_env(), start_new_session=True)


def _wait_for_a_job(work: Path, timeout: float = 600) -> None:
    """Until a study job of the run has started (its log exists)."""
    t0 = time.monotonic()
    log = work / "results" / "logs" / "ch1_shock.log"
    while not log.exists():
        assert time.monotonic() - t0 < timeout, "no job started"
        time.sleep(0.5)


def test_kill_9_mid_run_then_unlock_and_the_next_run_recovers(ci_run, tmp_path):
    work = clone_run(ci_run, tmp_path / "run")
    (work / "results" / "logs" / "ch1_shock.log").unlink()
    p = _start(work, "ch1", "--cores", "1", "--forcerun", "ch1_study")
    _wait_for_a_job(work)
    # Snakemake and its running job at once, as a crash or a power cut would
    os.killpg(p.pid, signal.SIGKILL)
    p.wait(timeout=60)
    r = smk(work, "ch1", "--cores", "2", check=False)
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "--unlock" in out, out[-2000:]  # the stale lock, said
    smk(work, "--unlock")
    r = smk(work, "ch1", "--cores", "2")
    # the outputs the killed run left unfinished are rebuilt (profiles/default:
    # rerun-incomplete), and a dry run then has nothing to do
    r = smk(work, "ch1", "-n", "--cores", "2")
    assert "Nothing to be done" in r.stdout + r.stderr
    _same_data(ci_run / "results" / "ch1" / "shock.nc", work / "results" / "ch1" / "shock.nc")


def test_a_second_run_in_the_same_directory_is_refused_while_the_first_finishes(
        ci_run, tmp_path):
    work = clone_run(ci_run, tmp_path / "run")
    (work / "results" / "logs" / "ch1_shock.log").unlink()
    first = _start(work, "ch1", "--cores", "1", "--forcerun", "ch1_study")
    try:
        _wait_for_a_job(work)
        # the first run is held (SIGSTOP to Snakemake and its job) while the second
        # parses the workflow and tries the lock: the CI configuration's ch1 studies take
        # a few seconds, about what a parse takes on a loaded machine, so without the
        # hold the first run could finish and release its lock before the second asks
        os.killpg(first.pid, signal.SIGSTOP)
        try:
            r = smk(work, "ch1", "--cores", "1", "--forcerun", "ch1_render", check=False)
        finally:
            os.killpg(first.pid, signal.SIGCONT)
        out = r.stdout + r.stderr
        assert r.returncode != 0 and "cannot be locked" in out, out[-2000:]
    finally:
        out, _ = first.communicate(timeout=1200)
    assert first.returncode == 0, out[-3000:]
    r = smk(work, "ch1", "-n", "--cores", "2")
    assert "Nothing to be done" in r.stdout + r.stderr


@pytest.fixture
def mount_tmpfs():
    mounted: list[Path] = []

    def mount(where: Path, size: str, read_only: bool = False) -> None:
        where.mkdir(parents=True, exist_ok=True)
        opts = f"size={size}" + (",ro" if read_only else "")
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", opts, "tmpfs", str(where)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here ({r.stderr.strip() or r.returncode}): "
                        "the read-only and full-disk cases need root and mount(8)")
        mounted.append(where)

    yield mount
    for m in reversed(mounted):
        subprocess.run(["umount", "-l", str(m)], capture_output=True)


@pytest.mark.parametrize("fault, words", [
    ("read_only", "Read-only file system"),
    ("full", "No space left on device"),
])
def test_an_unwritable_results_folder_fails_clearly_and_the_next_run_recovers(
        ci_run, tmp_path, mount_tmpfs, fault, words):
    work = clone_run(ci_run, tmp_path / "run")
    # the figures folder: read-only, or a 64 kB disk (a figure is larger). Mounted one
    # level above Chapter 1's folder, so that Snakemake can remove the folder of a
    # failed job's outputs (a mount point itself cannot be removed: EBUSY)
    figures = work / "results" / "figures"
    shutil.rmtree(figures)
    mount_tmpfs(figures, "64k", read_only=fault == "read_only")
    datasets = {p.name: p.read_bytes() for p in (work / "results" / "ch1").glob("*.nc")}
    r = smk(work, "ch1", "--cores", "2", check=False)
    out = r.stdout + r.stderr
    assert r.returncode != 0
    line = next((ln for ln in out.splitlines() if words in ln), None)
    assert line is not None and "results/figures/ch1" in line, out[-3000:]
    if fault == "full":
        # the render job meets the full disk: one line of ours, no traceback
        assert line.startswith("granular: ") and "Traceback" not in out, out[-3000:]
    # (read-only: Snakemake meets it first, while it prepares the job, and prints its
    # own traceback; no job of ours has started)
    # nothing already built is lost, and no output of the failed job is left marked
    # complete
    assert {p.name: p.read_bytes()
            for p in (work / "results" / "ch1").glob("*.nc")} == datasets
    r = smk(work, "ch1", "-n", "--cores", "2")
    assert "ch1_render" in r.stdout + r.stderr
    subprocess.run(["umount", "-l", str(figures)], check=True)
    smk(work, "ch1", "--cores", "2")
    figures = figures / "ch1"
    for name in ("fig1b", "fig4a", "speed_width"):
        assert (figures / f"{name}.png").stat().st_size > 10_000, name
