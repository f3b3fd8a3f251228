"""Fill numba's cache of the kernel once, before the jobs that use it.

numba compiles the kernel's functions the first time a process calls them and keeps the
machine code in ``__pycache__`` beside the sources (``cache=True``). Two jobs started
together on a cold cache both compile the same code, so a build on two cores pays the
compilation twice. The workflow runs this module first (rule ``numba_warmup``, while
the other core runs the FE calibrations, which do not use the kernel); every later
job then loads the code from the cache.

Run:  python -m granular.studies.warmup [--others] [FLAG]

It integrates tiny versions of the chains the studies integrate, through the same
calls (``run``, ``run_batch``): a chain of Hertz spheres with each record, the
fourth-order composition, a plain chain of mixed kinds, a layer-resolving Chapter 2
chain, a kirigami lantern chain with its stateful hinges, and a batch. ``FLAG``, if
given, is written at the end (atomically) with the time of each call. A study that
reaches a path not covered here compiles that part itself, as without this module.

``--others`` warms the rest of the package's compiled code instead (:func:`warm_others`:
the FE calibrations' assembly and Cholesky, the elastodynamic FE kernels, the scipy
reference's force call). The workflow does not run it: each of those is compiled by
the first job that needs it, with no second job beside it. The test suite runs both
halves at once before it starts (tests/conftest.py), so that its parallel workers and
the CI build load all of it from the cache instead of compiling it side by side.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

__all__ = ["main", "warm"]


def warm() -> list[tuple[str, float]]:
    """Run the tiny chains; returns ``(what, seconds)`` per call."""
    from granular.base.materials import Material
    from granular.core.settings import Numerics, Record
    from granular.core.system import System
    from granular.laws.contact import power_law
    from granular.numerics.batch import run_batch
    from granular.numerics.integrate import run
    from granular.physics import composite as C
    from granular.physics import kirigami as kg
    from granular.scene.chains import sphere_chain

    steel = Material("steel", 200e9, 7850.0, 0.3)
    nylon = Material("nylon", 3e9, 1140.0, 0.4)
    out: list[tuple[str, float]] = []

    def timed(what: str, fn) -> None:
        t0 = time.perf_counter()
        fn()
        out.append((what, time.perf_counter() - t0))

    dur = 1.0e-4
    hertz = sphere_chain(steel, 6, 0.01, 0.1, wall=True)
    rec = Record(links=(0, 3), bodies=(), fields=("contact_force",), interval=1e-5)
    every = Record(fields=("contact_force", "velocity", "displacement"), interval=1e-5)
    timed("Hertz chain", lambda: run(hertz, dur, rec))
    timed("Hertz chain, every field", lambda: run(hertz, dur, every))
    timed("Hertz chain, no record", lambda: run(hertz, dur, Record()))
    timed("Hertz chain, order 4",
          lambda: run(hertz, dur, rec, Numerics(order=4, safety=5.0)))
    timed("batch", lambda: run_batch([hertz, sphere_chain(steel, 4, 0.01, 0.2, wall=True)],
                                     dur, rec))

    # a plain chain of mixed kinds, long enough for the kind-by-kind layout
    n = 70
    laws = [power_law(1e9, 10.0 / 9.0 if i % 2 else 1.2) for i in range(n + 1)]
    mass = np.full(n + 2, 0.03)
    mass[-1] = np.inf
    v0 = np.zeros(n + 2)
    v0[0] = 0.1
    mixed = System(mass=mass, u0=np.zeros(n + 2), v0=v0, left=np.arange(n + 1),
                   right=np.arange(1, n + 2), gap=np.zeros(n + 1),
                   spacing=np.full(n + 1, 0.02), laws=laws)
    timed("mixed kinds", lambda: run(mixed, dur, rec))

    # Chapter 2's layer-resolving chain (particles of layers joined by bonds)
    a = 0.01905
    lc = C.layered_chain(C.core_shell(nylon, steel, 0.1, a, a), 4, steel, a, 0.1, 50.0)
    links = tuple(int(c) for c in lc.contact_links[:2])
    timed("layered chain", lambda: run(lc.system, dur, Record(
        links=links, fields=("contact_force", "displacement"), interval=1e-5),
        Numerics(safety=800.0)))

    # Chapter 4.2's lantern chain: state-carrying hinge links
    chain = kg.Chain()
    chain = replace(chain, contact_k=kg.contact_stiffness(chain))
    sheet = replace(kg.Sheet(), hinges=1)
    lantern = kg.build_chain(sheet, chain, 2.0, None)
    timed("lantern chain", lambda: run(lantern, dur, rec, Numerics(safety=600)))
    return out


def warm_others() -> list[tuple[str, float]]:
    """Compile the package's other numba code on tiny cases; returns ``(what, seconds)``
    per call: a large-rotation compression of a coarse tube section (the FE
    calibrations, :mod:`granular.mechanics`), a one-tube elastodynamic FE chain struck
    by a tube and by a sphere (:mod:`granular.fe_dynamics`), and the scipy reference's
    right-hand side (:func:`granular.numerics.reference.run_reference`)."""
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
    """Warm the cache (``--others``: :func:`warm_others`); write the flag file if given."""
    args = list(sys.argv[1:] if argv is None else argv)
    others = "--others" in args
    args = [a for a in args if a != "--others"]
    t0 = time.perf_counter()
    calls = warm_others() if others else warm()
    lines = [f"{what}: {sec:.2f} s" for what, sec in calls]
    lines.append(f"total: {time.perf_counter() - t0:.2f} s")
    if args:
        flag = Path(args[0])
        flag.parent.mkdir(parents=True, exist_ok=True)
        tmp = flag.with_name(f".{flag.name}.tmp")
        tmp.write_text("numba's cache of the kernel, filled by granular.studies.warmup\n"
                       + "\n".join(lines) + "\n")
        tmp.replace(flag)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
