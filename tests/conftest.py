"""Shared fixtures; the small chains come from :func:`granular.scene.chains.sphere_chain`."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from granular.base.materials import load_materials

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def materials():
    return load_materials(REPO / "config" / "materials.yaml")


@pytest.fixture(scope="session")
def steel(materials):
    """Table-2 stainless steel (Zhang), the material of the sphere-chain tests."""
    return materials["steel_t2"]


#: the order in which pytest-xdist hands out the test modules (``--dist loadscope``,
#: one module per worker at a time; pyproject.toml): the module that builds the shared
#: CI run first, then the long modules that do not need it, which the other worker
#: runs meanwhile, and the modules that read the build last, so that no worker waits
#: for it. The SLURM test mostly waits for the queue, so it overlaps the others well.
FIRST = ("tests/pipeline/test_ci_workflow.py",)
LONG = ("tests/unit/test_fe_dynamics_calculix.py", "tests/unit/test_laws.py",
        "tests/pipeline/test_pipeline.py", "tests/unit/test_hostile.py",
        "tests/regression/test_ch2_regression.py", "tests/unit/test_fe_dynamics.py")
LAST = ("tests/pipeline/test_slurm.py", "tests/pipeline/test_faults.py",
        "tests/pipeline/test_report.py", "tests/pipeline/test_fe_target.py")


def pytest_collection_modifyitems(config, items):
    def rank(item) -> tuple[int, int]:
        path = item.nodeid.split("::")[0]
        for group, names in enumerate((FIRST, LONG)):
            if path in names:
                return group, names.index(path)
        if path in LAST:
            return 3, LAST.index(path)
        return 2, 0

    items.sort(key=rank)  # stable: the order within a module is kept


def pytest_sessionstart(session) -> None:
    """Before the whole suite (not a chosen file or test), fill numba's cache of the
    repository once, in two processes at once on the two cores: the kernel
    (:mod:`granular.studies.warmup`) and the FE calibrations', the FE solver's and the
    scipy reference's code (:mod:`granular.studies.warmup_others`). Otherwise each test
    worker, and the shared CI build beside them, compiles them for itself (a minute of
    a core for the kernel alone), and the in-process tests on a cold cache take several
    times longer. Scratch copies of the repository take the cache with them
    (``tests.regression.gate.scratch_copy``)."""
    config = session.config
    if hasattr(config, "workerinput") or config.args_source != pytest.Config.ArgsSource.TESTPATHS:
        return
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(REPO / "src"), *filter(None, [os.environ.get("PYTHONPATH")])]))
    t0 = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, "-m", f"granular.studies.{mod}"], cwd=REPO,
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True)
             for mod in ("warmup", "warmup_others")]
    lines = []
    try:
        for proc in procs:
            out, err = proc.communicate(timeout=1800)
            if proc.returncode != 0:
                raise pytest.UsageError("numba warm-up failed:\n" + err[-3000:])
            lines.append(out.strip().splitlines()[-1])
    finally:
        for proc in procs:  # one half failed or timed out: do not leave the other running
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    (REPO / "test-artifacts").mkdir(exist_ok=True)
    (REPO / "test-artifacts" / "numba_warmup_time.txt").write_text(
        f"numba warm-up before the suite: {time.perf_counter() - t0:.1f} s (kernel "
        f"{lines[0]}; the others {lines[1]})\n")
