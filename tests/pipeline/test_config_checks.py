"""A bad config entry stops the workflow before any job, in one line that names the key.

Each case edits one entry of a scratch copy's config and runs ``snakemake -n``: it must
fail with ``config <key>: <what is allowed>`` (not a traceback, not the dumped JSON
schema), and nothing may run. The cases are those a hostile user tried: values that
JSON-schema bounds let through (NaN, infinity), inverted brackets, repeated sweep
values, unknown keys, a key given twice, a sweep of ten thousand values; and a number
spelled as YAML 1.1 reads text (``1.0e1``), which must be taken as the number.
"""

from __future__ import annotations

import re

import pytest

from tests.regression import gate

from .conftest import smk


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return gate.scratch_copy(tmp_path_factory.mktemp("config_checks"))


CASES = [
    # (old text of config/ch1.yaml, new text, the message's key and words)
    ("exponents: [1.25, 1.5, 2.0, 2.5]", "exponents: [1.25, .nan, 2.0, 2.5]",
     "config ch1.speed_sweep.exponents[1]: must be a finite number, got nan"),
    ("exponents: [1.25, 1.5, 2.0, 2.5]", "exponents: [1.25, 1.5, .inf, 2.5]",
     "config ch1.speed_sweep.exponents[2]: must be a finite number, got inf"),
    ("overshoot_threshold: 1.0e-3", "overshoot_threshold: .nan",
     "config ch1.shock.overshoot_threshold: must be a finite number, got nan"),
    ("bisection: {lo: 0.1, hi: 0.6", "bisection: {lo: 0.6, hi: 0.1",
     "config ch1.shock.bisection.lo: must be below shock.bisection.hi (0.1), got 0.6"),
    ("etas: [0.05, 0.15, 0.25, 0.5, 1.0]", "etas: [0.05, 0.15, 0.15, 0.5, 1.0]",
     "config ch1.shock.etas[2]: repeats 0.15 (already at [1])"),
    ("  solitary:\n", "  solitary:\n    extra_key: 1\n",
     "config ch1.solitary: Additional properties are not allowed ('extra_key' was "
     "unexpected)"),
    ("  solitary:\n", "  solitary:\n    probes: [10, 20]\n",
     "config file config/ch1.yaml: line 8, column 5: the key 'probes' is given twice "
     "(first at line 7, column 5)"),
    ("exponents: [1.25, 1.5, 2.0, 2.5]",
     "exponents: [" + ", ".join(f"{1.01 + 1e-4 * k:.4f}" for k in range(10_000)) + "]",
     "config ch1.speed_sweep.exponents: a list of 10000 values; at most 1000"),
]


def _edit_and_dry_run(workdir, old, new):
    cfg = workdir / "config" / "ch1.yaml"
    text = cfg.read_text()
    assert old in text, old
    cfg.write_text(text.replace(old, new, 1))
    try:
        return smk(workdir, "ch1", "-n", check=False, ci=False)
    finally:
        cfg.write_text(text)


@pytest.mark.parametrize("old, new, message", CASES, ids=[c[2][:40] for c in CASES])
def test_a_bad_entry_stops_the_workflow_before_any_job(workdir, old, new, message):
    r = _edit_and_dry_run(workdir, old, new)
    out = r.stdout + r.stderr
    assert r.returncode != 0, out[-2000:]
    assert message in out, out[-3000:]
    assert "Job stats" not in out and "localrule" not in out  # nothing was scheduled
    assert "$schema" not in out and "Traceback" not in out, out[-3000:]
    # the message is one line
    line = next(ln for ln in out.splitlines() if message[:30] in ln)
    assert len(line) < 300, line


def test_a_number_in_any_yaml_spelling_is_a_number(workdir):
    # PyYAML reads 1.5e0 as text (YAML 1.1 floats need a signed exponent); the schema
    # wants a number, and the config takes it as one
    r = _edit_and_dry_run(workdir, "duration_factor: 1.5", "duration_factor: 1.5e0")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert re.search(r"ch1_study\s+\d", out), out[-3000:]
