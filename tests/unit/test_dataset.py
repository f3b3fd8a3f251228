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
