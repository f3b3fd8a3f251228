"""Fill numba's cache of the kernel once, before the jobs that use it.

numba compiles the kernel's functions the first time a process calls them and keeps the
machine code in ``__pycache__`` beside the sources (``cache=True``). Two jobs started
together on a cold cache both compile the same code, so a build on two cores pays the
compilation twice. The workflow runs this module first (rule ``numba_warmup``, on both
cores: :func:`warm_in_two` compiles the kernel's two halves side by side); every later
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

__all__ = ["main", "warm", "warm_in_two", "compile_part"]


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


def compile_part(part: str) -> list[tuple[str, float]]:
    """Compile one half of the kernel for the argument types of a Hertz chain's run,
    without running the chain: ``"step loop"`` (:func:`granular.numerics.kernel.advance`
    and its callees) or ``"set-up"`` (what a run calls before its step loop: the step
    bound, ``start`` with the force loops).

    The kernel's compilation is one process's work, about half of it each part. Two
    processes that compile one part each, side by side, leave :func:`warm` to load both
    from the cache (:func:`warm_in_two`). The run goes as far as the step loop's first
    call, where it stops (the step loop compiled for the arguments' types, or not at
    all); for the step loop alone ``start`` is skipped too. No result is used, so the
    values the skipped calls would have written do not matter.
    """
    if part not in ("step loop", "set-up"):
        raise ValueError(f"part: 'step loop' or 'set-up', not {part!r}")
    import numba as nb

    from granular.base.materials import Material
    from granular.core.settings import Numerics, Record
    from granular.numerics import integrate, kernel
    from granular.scene.chains import sphere_chain

    class _Stop(Exception):
        pass

    step_loop = kernel.advance
    t0 = time.perf_counter()

    def stop(*args):
        if part == "step loop":
            step_loop.compile(tuple(nb.typeof(a) for a in args))
        raise _Stop

    s = sphere_chain(Material("steel", 200e9, 7850.0, 0.3), 6, 0.01, 0.1, wall=True)
    rec = Record(links=(0, 3), bodies=(), fields=("contact_force",), interval=1e-5)
    saved = kernel.start, kernel.advance
    kernel.advance = stop
    if part == "step loop":
        kernel.start = lambda *a: None
    try:
        if part == "step loop":
            integrate._integrate(s, 1.0e-4, rec, Numerics(), 1.0e-7, 1.0, s.inv_mass)
        else:
            integrate.run(s, 1.0e-4, rec)
    except _Stop:
        pass
    finally:
        kernel.start, kernel.advance = saved
    return [(f"{part}, compiled alone", time.perf_counter() - t0)]


def warm_in_two() -> list[tuple[str, float]]:
    """:func:`warm` after the kernel's two halves were compiled side by side, the set-up
    in a second process and the step loop in this one (:func:`compile_part`): on two
    cores two thirds to three quarters of :func:`warm`'s time (48.6-54.4 s against
    72.9-75.3 s measured; the callees both halves share are compiled in both). Returns
    every call's time."""
    import json
    import subprocess
    import tempfile

    code = ("import json, granular.studies.warmup as w; "
            "print(json.dumps(w.compile_part('set-up')))")
    # the child's output goes to files, not pipes: read only at the end, a pipe that
    # fills (numba's warnings) would stop the child until then
    with tempfile.TemporaryFile("w+") as fout, tempfile.TemporaryFile("w+") as ferr:
        child = subprocess.Popen([sys.executable, "-c", code], stdout=fout, stderr=ferr,
                                 text=True)
        try:
            out = compile_part("step loop")
        finally:
            child.wait()
        fout.seek(0)
        ferr.seek(0)
        lines = fout.read().strip().splitlines()
        if child.returncode != 0 or not lines:
            raise RuntimeError(f"the kernel's set-up failed to compile (exit "
                               f"{child.returncode}):\n" + ferr.read()[-3000:])
    out += [tuple(c) for c in json.loads(lines[-1])]
    return out + warm()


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
