"""Datasets other tools can trust: what the package writes passes the CF 1.8 checker.

Three representative kinds of dataset are written through
:func:`granular.io.dataset.write_netcdf` (the writer of the CLI and of every pipeline
job) and checked by the IOOS compliance checker (``compliance-checker --test=cf:1.8``,
a test dependency: ``pip install -e ".[test]"``): a single run (:func:`to_dataset`), a
batch (:func:`batch_dataset`) and a study dataset as :mod:`granular.studies.ch1`
returns it. The test is skipped, saying so, where the checker is not installed.

One finding of the checker is left standing, with its reason (:data:`ACCEPTED`): a
dimension named ``time`` whose coordinate is the elapsed simulated time in seconds.
The checker expects such a coordinate to carry ``standard_name: time``, and a
coordinate with that standard name to count from a reference date (``s since
<epoch>``). Neither fits an elapsed time from the impact, and either change would
break every reader (``units: s`` is what the figures and the CLI's users read; a
``since`` unit makes xarray turn the axis into calendar dates).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]

#: checker messages left standing, with the reason in the module docstring
ACCEPTED = ("Coordinate variable 'time' should have standard_name='time', found: 'None'",)


def _checker() -> str:
    exe = shutil.which("compliance-checker")
    if exe is None:
        pytest.skip("compliance-checker is not installed (pip install compliance-checker; "
                    "it is in the test extra of pyproject.toml)")
    return exe


def cf_errors(path: Path) -> list[str]:
    """The checker's errors (its high-priority findings) of one file, as
    ``"<section>: <message>"``."""
    exe = _checker()
    out = path.with_suffix(".cf.json")
    r = subprocess.run([exe, "--test=cf:1.8", "-f", "json", "-o", str(out), str(path)],
                       capture_output=True, text=True, timeout=600)
    assert out.is_file(), r.stdout + r.stderr
    report = json.loads(out.read_text())["cf:1.8"]
    return [f"{item['name']}: {msg}" for item in report["high_priorities"]
            for msg in item["msgs"]]


def _unaccepted(errors: list[str]) -> list[str]:
    return [e for e in errors if not any(a in e for a in ACCEPTED)]


def _chain(n: int, v: float):
    from granular import load_materials, sphere_chain

    return sphere_chain(load_materials()["steel_t2"], n, 0.01, v, wall=True)


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> dict[str, Path]:
    from granular import Record, batch_dataset, run, run_batch
    from granular.io.dataset import to_dataset, write_netcdf
    from granular.studies import ch1

    folder = tmp_path_factory.mktemp("cf")
    files = {}
    res = run(_chain(20, 0.3), 2e-4, Record(links=(5, 10), bodies=(5, 10),
                                            fields=("contact_force", "velocity")))
    files["run"] = write_netcdf(to_dataset(res, "hash", "cf run"), folder / "run.nc",
                                isolate=False)
    v = np.array([0.1, 0.2, 0.4])
    b = run_batch([_chain(10, x) for x in v], 1e-4, Record(links=(3, 7), bodies=(),
                                                           fields=()))
    files["batch"] = write_netcdf(batch_dataset(b, {"striker_velocity": (
        v, {"units": "m s-1", "long_name": "striker velocity"})}), folder / "batch.nc",
        isolate=False)
    cfg = yaml.safe_load((REPO / "config" / "ch1.yaml").read_text())["ch1"]
    files["study"] = write_netcdf(ch1.solitary(cfg["solitary"]), folder / "solitary.nc",
                                  isolate=False)
    return files


@pytest.mark.parametrize("kind", ["run", "batch", "study"])
def test_written_datasets_pass_the_cf_checker(written, kind):
    errors = cf_errors(written[kind])
    assert _unaccepted(errors) == [], errors


def test_the_written_file_keeps_every_value_and_names_its_conventions(written):
    """What CF asked for changed the file's encoding, not a value: coordinates read back
    equal (the index coordinates as 32-bit integers), data variables bitwise."""
    import xarray as xr

    from granular import Record, run
    from granular.io.dataset import to_dataset

    res = run(_chain(20, 0.3), 2e-4, Record(links=(5, 10), bodies=(5, 10),
                                            fields=("contact_force", "velocity")))
    mem = to_dataset(res, "hash", "cf run")
    with xr.open_dataset(written["run"]) as disk:
        assert disk.attrs["Conventions"] == "CF-1.8"
        assert "written by granular-chains" in disk.attrs["history"]
        for name in mem.data_vars:
            assert disk[name].values.tobytes() == mem[name].values.tobytes(), name
        for name in ("contact", "particle"):
            assert disk[name].dtype == np.int32
            assert disk[name].values.tolist() == mem[name].values.tolist()
        assert "_FillValue" not in disk["time"].encoding or \
            disk["time"].encoding["_FillValue"] is None
    assert "history" not in mem.attrs  # the dataset in memory is left as it was
