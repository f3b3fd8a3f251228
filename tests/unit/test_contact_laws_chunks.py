"""A tube family split into chunk jobs (``chunks`` in config/contact_laws.yaml) and
joined by :func:`granular.studies.contact_laws.merge_tubes` is the one job's dataset."""

from __future__ import annotations

import numpy as np
import pytest

from granular.base.errors import SceneError
from granular.studies import contact_laws as cl

#: a cheap family: three R/t, three loads, a coarse mesh (seconds)
FAMILY = {"kind": "tube", "material": "al6061_ch4", "a": 0.01905, "length": 0.01905,
          "r_over_t": [1.5, 2, 3], "setup_range": 1.0e-4, "points": 3, "nonlinear": True,
          "yield_stress": 2.7e8, "mesh": {"grading": 0.4, "n_through": 2}}


def test_the_chunks_joined_are_the_one_job(materials, tmp_path):
    whole = cl.tubes(dict(FAMILY), materials)
    paths = []
    for k in range(2):
        part = cl.tubes({**FAMILY, "chunk": k, "chunks": 2}, materials)
        paths.append(tmp_path / f"c{k}.nc")
        part.to_netcdf(paths[-1])
        # back and forth: R/t 1.5 in chunk 0, 2 and 3 in chunk 1
        assert [float(x) for x in part.r_over_t] == [[1.5], [2.0, 3.0]][k]
    joined = cl.merge_tubes({}, materials, inputs=paths[::-1])
    assert list(joined.geometry.values) == list(whole.geometry.values)
    assert sorted(joined.data_vars) == sorted(whole.data_vars)
    for name in whole.data_vars:
        np.testing.assert_array_equal(joined[name].values, whole[name].values, name)
    assert joined.attrs["elements_max"] == whole.attrs["elements_max"]


def test_a_missing_chunk_or_a_chunk_out_of_range_is_refused(materials, tmp_path):
    part = cl.tubes({**FAMILY, "r_over_t": [1.5, 2], "chunk": 0, "chunks": 2}, materials)
    part.to_netcdf(tmp_path / "c0.nc")
    with pytest.raises(SceneError, match="contact_laws.chunks: the chunks hold R/t"):
        cl.merge_tubes({}, materials, inputs=[tmp_path / "c0.nc"])
    with pytest.raises(SceneError, match=r"contact_laws.chunks: chunk 2 of 2 must be in"):
        cl.tubes({**FAMILY, "chunk": 2, "chunks": 2}, materials)
