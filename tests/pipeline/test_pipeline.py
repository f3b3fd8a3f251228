"""The Snakemake pipeline end to end, in a scratch copy of the repository.

Builds Chapters 1 and 3, then checks that a second dry run has nothing to do, that editing
one Chapter 1 parameter reruns only what depends on it, and that a bad scene in the
config stops the workflow before any job with the key and the allowed range.
"""

import re
import subprocess
from pathlib import Path

import pytest

from tests.regression import gate

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    # the repository's files without results, numba's cache as the repository has it
    return gate.scratch_copy(tmp_path_factory.mktemp("pipeline"))


def _smk(workdir, *args, check=True):
    r = subprocess.run(["snakemake", *args], cwd=workdir, capture_output=True, text=True,
                       timeout=900)
    if check and r.returncode != 0:
        raise AssertionError(r.stdout[-3000:] + r.stderr[-3000:])
    return r


def _jobs(text: str) -> dict[str, int]:
    """Job counts of a dry run's 'Job stats' table."""
    m = re.search(r"Job stats:\n(.*?)\n\s*total", text, re.S)
    if not m:
        return {}
    rows = [ln.split() for ln in m.group(1).splitlines()[2:]]
    return {r[0]: int(r[1]) for r in rows if len(r) == 2}


@pytest.fixture(scope="module")
def built(workdir):
    # two chapters, so that the tests can see that an edit in one leaves the other alone
    _smk(workdir, "ch1", "ch3", "--cores", "2")
    return workdir


def test_ch1_outputs(built):
    for rel in ("results/figures/ch1/fig1b.png", "results/figures/ch1/fig1b.pdf",
                "results/figures/ch1/fig4a.png", "results/figures/ch1/speed_width.pdf",
                "results/tables/ch1/speed_width.csv", "results/ch1/values.yaml"):
        assert (built / rel).stat().st_size > 0, rel


def test_second_run_has_nothing_to_do(built):
    r = _smk(built, "ch1", "ch3", "-n")
    assert "Nothing to be done" in r.stdout + r.stderr


def test_editing_one_parameter_reruns_only_its_study(built):
    cfg = built / "config" / "ch1.yaml"
    text = cfg.read_text()
    new = text.replace("etas: [0.05, 0.15, 0.25, 0.5, 1.0]", "etas: [0.05, 0.15, 0.5, 1.0]")
    assert new != text
    cfg.write_text(new)
    try:
        jobs = _jobs(_smk(built, "ch1", "ch3", "-n").stdout)
        # only the shock study and what reads it; nothing of Chapter 3
        assert jobs == {"ch1_study": 1, "ch1_render": 1, "ch1": 1}, jobs
    finally:
        cfg.write_text(text)


def test_bad_scene_in_config_stops_before_any_job(built):
    cfg = built / "config" / "ch1.yaml"
    text = cfg.read_text()
    cfg.write_text(text.replace("diameter: 0.020, count: 50", "diameter: -0.020, count: 50"))
    try:
        r = _smk(built, "ch1", "-n", check=False)
        assert r.returncode != 0
        msg = r.stdout + r.stderr
        assert ("config ch1.solitary.scene: particles[0].diameter: must be in (0.0, 100.0] "
                "(m), got -0.02") in msg
    finally:
        cfg.write_text(text)
