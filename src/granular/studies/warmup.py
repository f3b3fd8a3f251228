"""Fill numba's cache of the kernel once, before the jobs that use it.

numba compiles the kernel's functions the first time a process calls them and keeps the
machine code in ``__pycache__`` beside the sources (``cache=True``). Two jobs started
together on a cold cache both compile the same code, so a build on two cores pays the
compilation twice. The workflow runs this module first (rule ``numba_warmup``, while
the other core runs the FE calibrations, which do not use the kernel); every later
job then loads the code from the cache.

Run:  python -m granular.studies.warmup [FLAG]

It integrates tiny versions of the chains the studies integrate, through the same
calls (``run``, ``run_batch``): a chain of Hertz spheres with each record, the
fourth-order composition, a plain chain of mixed kinds, a layer-resolving Chapter 2
chain, a kirigami lantern chain with its stateful hinges, and a batch. ``FLAG``, if
given, is written at the end (atomically) with the time of each call. A study that
reaches a path not covered here compiles that part itself, as without this module.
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


def main(argv: list[str] | None = None, fill=warm,
         what: str = "numba's cache of the kernel, filled by granular.studies.warmup"
         ) -> int:
    """Warm the cache with ``fill`` (:func:`warm`, or another module's, which names
    itself in ``what``); write ``argv[0]`` (the flag file) if given, headed by ``what``
    and listing each call's time."""
    args = sys.argv[1:] if argv is None else argv
    t0 = time.perf_counter()
    calls = fill()
    lines = [f"{name}: {sec:.2f} s" for name, sec in calls]
    lines.append(f"total: {time.perf_counter() - t0:.2f} s")
    if args:
        flag = Path(args[0])
        flag.parent.mkdir(parents=True, exist_ok=True)
        tmp = flag.with_name(f".{flag.name}.tmp")
        tmp.write_text(what + "\n" + "\n".join(lines) + "\n")
        tmp.replace(flag)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
