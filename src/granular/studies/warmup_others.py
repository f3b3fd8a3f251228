"""Fill numba's cache of the package's compiled code besides the kernel, for the test
suite.

:mod:`granular.studies.warmup` compiles the kernel (the workflow runs it first, rule
``numba_warmup``). This module compiles the rest on tiny cases: the FE calibrations'
assembly and Cholesky (:mod:`granular.mechanics`), the elastodynamic FE kernels
(:mod:`granular.fe_dynamics`) and the scipy reference's force call
(:mod:`granular.numerics.reference`). The workflow does not run it: each of those is
compiled by the first job that needs it. The test suite runs it beside the kernel's
warm-up before it starts (tests/conftest.py), so that its two workers and the CI build
load that code instead of compiling it side by side. It is a module of its own so that
the rule ``numba_warmup``'s code digest does not follow the FE solver.

Run:  python -m granular.studies.warmup_others [FLAG]

``FLAG``, if given, is written at the end (atomically) with the time of each call.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["main", "warm_others"]


def warm_others() -> list[tuple[str, float]]:
    """Compile the package's numba code besides the kernel on tiny cases.

    Returns
    -------
    list of (str, float)
        ``(what, seconds)`` per call: a large-rotation compression of a coarse tube
        section (the FE calibrations, :mod:`granular.mechanics`), a one-tube
        elastodynamic FE chain struck by a tube and by a sphere
        (:mod:`granular.fe_dynamics`), and the scipy reference's right-hand side
        (:func:`granular.numerics.reference.run_reference`) with an explicit and with
        the implicit solvers.
    """
    from granular.base.materials import Material
    from granular.fe_dynamics.ch4 import hc_chain, sphere_striker
    from granular.mechanics import cylinders as cyl
    from granular.numerics.reference import run_reference
    from granular.scene.chains import sphere_chain

    al = Material("al", 68.9e9, 2700.0, 0.33)
    ptfe = Material("ptfe", 0.5e9, 2200.0, 0.46)
    out: list[tuple[str, float]] = []

    def timed(what: str, fn) -> None:
        t0 = time.perf_counter()
        fn()
        out.append((what, time.perf_counter() - t0))

    a = 0.01905
    tube = cyl.tube(al, a, a, 8.0)
    timed("FE calibration", lambda: cyl.compress(tube, np.array([2e-6, 4e-6]),
                                                 nonlinear=True, h_min=2e-4, n_through=1))
    fe = {"n": 1, "velocity": 1.0, "r_over_t": 20.0, "material": al, "a": a, "length": a,
          "duration": 4e-6, "h_contact": 1e-3, "grading": 0.6, "n_through": 1,
          "lowpass": 2e5, "record_interval": 2e-7}
    timed("FE chain, tube", lambda: hc_chain(**fe))
    striker = sphere_striker(ptfe, 0.01588, al, 0.5 * a, 0.01, 1.0, "equivalent")
    timed("FE chain, sphere", lambda: hc_chain(**fe, striker=striker))
    steel = Material("steel", 200e9, 7850.0, 0.3)
    small = sphere_chain(steel, 3, 0.01, 0.1, wall=True)
    # DOP853 passes the force call C-contiguous states, LSODA and Radau strided views of
    # theirs: two specializations
    timed("scipy reference", lambda: run_reference(small, 2e-5, rtol=1e-6))
    timed("scipy reference, implicit", lambda: [
        run_reference(small, 2e-5, rtol=1e-4, method=m) for m in ("LSODA", "Radau")])
    return out


def main(argv: list[str] | None = None) -> int:
    """Warm the cache; write ``argv[0]`` (the flag file) if given (as
    :func:`granular.studies.warmup.main` does for the kernel)."""
    from granular.studies import warmup

    return warmup.main(argv, warm_others, "numba's cache of the code besides the kernel, "
                                          "filled by granular.studies.warmup_others")


if __name__ == "__main__":
    raise SystemExit(main())
