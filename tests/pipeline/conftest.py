"""One run of the CI configuration (every chapter, reduced sweeps) in a scratch copy of
the repository, shared by the pipeline tests of this folder that only read it; tests
that edit files work on copies of it (:func:`clone_run`)."""

from __future__ import annotations

import fcntl
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.regression import gate

REPO = gate.REPO
ARTIFACTS = REPO / "test-artifacts"
#: the whole CI configuration from clean: about 7 min on an idle 2-core machine; the
#: limit leaves room for a loaded one (CI allows 90 min in all)
CI_RUN_TIMEOUT = 2400.0


def smk(workdir: Path, *args: str, check: bool = True, src: Path | None = None,
        ci: bool = True, timeout: float = 900) -> subprocess.CompletedProcess:
    """Run snakemake in ``workdir`` (with the CI configuration unless ``ci`` is False),
    the package imported from ``src`` (default: this repository's)."""
    cmd = [sys.executable, "-m", "snakemake", *args]
    if ci:
        cmd += ["--configfile", *[str(c.relative_to(REPO)) for c in gate.CI_CONFIGS]]
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                       env=gate.pipeline_env(src or REPO / "src"))
    if check and r.returncode != 0:
        raise AssertionError(" ".join(cmd) + "\n" + r.stdout[-4000:] + r.stderr[-4000:])
    return r


def dry_jobs(workdir: Path, *targets: str, src: Path | None = None) -> dict[str, int]:
    """Job counts per rule of a dry run ('Job stats' table; empty: nothing to do)."""
    r = smk(workdir, *targets, "-n", "--cores", "2", src=src)
    text = r.stdout + r.stderr
    if "Nothing to be done" in text:
        return {}
    m = re.search(r"Job stats:\n(.*?)\n\s*total", text, re.S)
    assert m, text[-3000:]
    rows = [ln.split() for ln in m.group(1).splitlines()[2:]]
    return {row[0]: int(row[1]) for row in rows if len(row) == 2}


def clone_run(run_dir: Path, dest: Path) -> Path:
    """A copy of a finished run (files, results and Snakemake's metadata)."""
    shutil.copytree(run_dir, dest, symlinks=True)
    return dest


def _build_ci_run(root: Path) -> Path:
    work = gate.scratch_copy(root)
    t0 = time.perf_counter()
    smk(work, "--cores", "2", timeout=CI_RUN_TIMEOUT)
    elapsed = time.perf_counter() - t0
    gate.copy_numba_cache(work / "src", REPO / "src", overwrite=False)
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "ci_pipeline_time.txt").write_text(
        f"CI configuration, every chapter, from clean, --cores 2: {elapsed:.1f} s\n")
    return work


@pytest.fixture(scope="session")
def ci_run(tmp_path_factory) -> Path:
    """The CI configuration built once from a clean scratch copy (no results; numba's
    cache as the repository has it); its wall time is written to
    test-artifacts/ci_pipeline_time.txt. Afterwards the code numba compiled for the
    run goes into the repository's own ``__pycache__`` folders where they lack it, so
    that later scratch copies and the in-process tests start warm
    (gate.copy_numba_cache).

    Under pytest-xdist the workers share one build: the first to ask builds it under a
    file lock in the session's common temporary folder, the others wait for it (a
    failed build is reported to each of them, not retried). Tests never edit it; those
    that edit files work on copies (:func:`clone_run`)."""
    if "PYTEST_XDIST_WORKER" not in os.environ:
        return _build_ci_run(tmp_path_factory.mktemp("ci_run"))
    root = tmp_path_factory.getbasetemp().parent / "ci_run_shared"
    root.mkdir(exist_ok=True)
    work, failed = root / "run", root / "FAILED"
    with open(root / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if failed.exists():
            pytest.fail("the shared CI build failed in another worker:\n"
                        + failed.read_text()[-4000:])
        if not (root / "DONE").exists():
            try:
                _build_ci_run(work)
            except BaseException as exc:
                failed.write_text(str(exc))
                raise
            (root / "DONE").write_text("")
    return work
