"""Atomic netCDF writes: a failed write leaves no file and keeps an existing one."""

import numpy as np
import pytest
import xarray as xr

from granular.io.dataset import write_netcdf


def test_write_roundtrip(tmp_path):
    ds = xr.Dataset({"x": ("t", np.arange(3.0), {"units": "m", "long_name": "x"})})
    p = write_netcdf(ds, tmp_path / "a.nc")
    assert xr.load_dataset(p).x.attrs["units"] == "m"


def test_failed_write_keeps_existing_file(tmp_path):
    target = tmp_path / "a.nc"
    target.write_bytes(b"old")
    bad = xr.Dataset({"x": ("t", np.arange(3.0))}, attrs={"bad": {"nested": 1}})
    with pytest.raises(Exception):  # noqa: B017 - netCDF4 raises TypeError here
        write_netcdf(bad, target)
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.nc"]


# ------------------------------------------------------------------ checked reading
def _study_file(path, study="ch1/shock", digest="abc"):
    ds = xr.Dataset({"V": ("x", np.arange(3.0))},
                    attrs={"study": study, "config_digest": digest, "code_digest": "c0"})
    write_netcdf(ds, path, isolate=False)
    return {"study": study, "config_digest": digest, "code_digest": "c0"}


def test_open_study_reads_the_dataset_its_study_wrote(tmp_path):
    from granular.io.dataset import open_study

    expect = _study_file(tmp_path / "shock.nc")
    ds = open_study(tmp_path / "shock.nc", expect)
    assert ds.V.values.tolist() == [0.0, 1.0, 2.0]
    assert open_study(tmp_path / "shock.nc", expect, load=False).attrs["study"] == "ch1/shock"


@pytest.mark.parametrize("bad, words", [
    ("other_study", "holds study ch1/speed_sweep, not ch1/shock"),
    ("other_config", "was made with other settings (config_digest zzz, expected abc)"),
    ("truncated", "not a readable netCDF file"),
    ("text", "not a readable netCDF file"),
])
def test_open_study_refuses_a_foreign_or_broken_file_and_sets_it_aside(tmp_path, bad, words):
    from granular.base.errors import DatasetError
    from granular.io.dataset import open_study

    path = tmp_path / "shock.nc"
    expect = _study_file(path)
    if bad == "other_study":
        _study_file(path, study="ch1/speed_sweep")
    elif bad == "other_config":
        _study_file(path, digest="zzz")
    elif bad == "truncated":
        path.write_bytes(path.read_bytes()[:200])
    else:
        path.write_text("not netCDF\n")
    before = path.read_bytes()
    with pytest.raises(DatasetError) as exc:
        open_study(path, expect)
    msg = str(exc.value)
    assert words in msg and str(path) in msg and "\n" not in msg
    # moved aside (nothing lost), so that the workflow rebuilds it
    assert not path.exists() and (tmp_path / "shock.nc.rejected").read_bytes() == before
    assert "rerun the workflow to rebuild it" in msg


def test_open_study_names_a_missing_file(tmp_path):
    from granular.base.errors import DatasetError
    from granular.io.dataset import open_study

    with pytest.raises(DatasetError, match="missing"):
        open_study(tmp_path / "none.nc", {"study": "ch1/shock"})
