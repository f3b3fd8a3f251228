"""The warm-ups (granular.studies.warmup, warmup_others): each runs every path it
names and writes its flag only at the end, atomically."""

from __future__ import annotations

from granular.studies import warmup


def test_warmup_runs_each_path_and_writes_its_flag(tmp_path):
    flag = tmp_path / "logs" / "numba_warmup.txt"
    assert warmup.main([str(flag)]) == 0
    lines = flag.read_text().splitlines()
    names = [ln.split(":")[0] for ln in lines[1:]]
    assert names == ["Hertz chain", "Hertz chain, every field", "Hertz chain, no record",
                     "Hertz chain, order 4", "batch", "mixed kinds", "layered chain",
                     "lantern chain", "total"]
    assert not list(flag.parent.glob(".*.tmp"))


def test_the_other_half_writes_the_fe_and_reference_code_to_the_cache(tmp_path):
    """warmup_others: the FE calibrations' assembly, the elastodynamic FE kernel and the
    scipy reference's force call, in both layouts the solvers pass (contiguous from
    DOP853, strided from LSODA and Radau), are in numba's cache on disk afterwards (the
    test suite's start runs it beside the kernel's half)."""
    from granular.fe_dynamics import kernels
    from granular.mechanics import fem
    from granular.numerics import kernel
    from granular.studies import warmup_others

    flag = tmp_path / "others.txt"
    assert warmup_others.main([str(flag)]) == 0
    names = [ln.split(":")[0] for ln in flag.read_text().splitlines()[1:]]
    assert names == ["FE calibration", "FE chain, tube", "FE chain, sphere",
                     "scipy reference", "scipy reference, implicit", "total"]

    def on_disk(fn) -> set[str]:  # the first argument's type of each cached version
        return {str(key[0][0]) for key in fn._cache._cache_file._load_index()}

    assert on_disk(fem._svk_kernel) and on_disk(kernels.advance)
    assert on_disk(kernel.link_forces) >= {"array(float64, 1d, C)", "array(float64, 1d, A)"}
