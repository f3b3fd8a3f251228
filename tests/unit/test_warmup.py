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


def test_the_kernels_halves_compile_for_the_types_a_run_passes():
    """warm_in_two compiles the step loop and the set-up in two processes
    (compile_part); each half must be compiled for the argument types a real run
    passes, or the warm-up would fill the cache with versions no study loads. After a
    real run in this process, compiling each half adds no second version, and the
    kernel's functions are its own again afterwards."""
    import pytest

    from granular.base.materials import Material
    from granular.core.settings import Record
    from granular.numerics import kernel
    from granular.numerics.integrate import run
    from granular.scene.chains import sphere_chain

    steel = Material("steel", 200e9, 7850.0, 0.3)
    run(sphere_chain(steel, 6, 0.01, 0.1, wall=True), 1e-4,
        Record(links=(0, 3), bodies=(), fields=("contact_force",), interval=1e-5))
    start, advance = kernel.start, kernel.advance
    versions = (len(start.overloads), len(advance.overloads))
    for part in ("step loop", "set-up"):
        [(name, seconds)] = warmup.compile_part(part)
        assert name == f"{part}, compiled alone" and seconds >= 0.0
    assert kernel.start is start and kernel.advance is advance
    assert (len(start.overloads), len(advance.overloads)) == versions == (1, 1)
    with pytest.raises(ValueError, match="'step loop' or 'set-up'"):
        warmup.compile_part("all of it")
    assert kernel.start is start and kernel.advance is advance
