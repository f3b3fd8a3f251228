"""The kernel's warm-up (granular.studies.warmup): it runs every path it names and
writes its flag only at the end, atomically."""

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


def test_the_other_half_compiles_the_fe_and_reference_code(tmp_path):
    """``--others``: the FE calibrations' assembly, the elastodynamic FE kernel and the
    scipy reference's force call each end up compiled (the test suite's start runs it
    beside the kernel's half)."""
    from granular.fe_dynamics import kernels
    from granular.mechanics import fem
    from granular.numerics import kernel

    flag = tmp_path / "others.txt"
    assert warmup.main(["--others", str(flag)]) == 0
    names = [ln.split(":")[0] for ln in flag.read_text().splitlines()[1:]]
    assert names == ["FE calibration", "FE chain, tube", "FE chain, sphere",
                     "scipy reference", "scipy reference, implicit", "total"]
    for fn in (fem._svk_kernel, kernels.advance):
        assert fn.signatures, fn
    # the force call in both layouts the solvers pass (contiguous, strided)
    assert {str(sig[0]) for sig in kernel.link_forces.signatures} >= {
        "array(float64, 1d, C)", "array(float64, 1d, A)"}
