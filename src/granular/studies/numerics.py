"""Work-precision study: error of each reported observable against CPU time.

One representative scene per chapter (``config/numerics.yaml``, key ``scenes``) is run
by every method of the study:

* velocity Verlet (order 2) over a sweep of ``safety`` (``dt = dt_crit / safety``);
* Yoshida's fourth-order composition of it (order 4), over its own ``safety`` sweep;
* scipy's ``solve_ivp`` (DOP853, LSODA, Radau) over a sweep of ``rtol``
  (:func:`granular.numerics.reference.run_reference`);

and by the chapter's default (the scene's own ``numerics``, which the production runs
use). Every result is compared with a reference: DOP853 at ``reference.rtol``, shown to
be converged by its difference from DOP853 at ``reference.check_rtol`` (stored as
``reference_check``; the study refuses a reference whose check exceeds
``reference.max_check``).

A scene is one config entry, in one of three forms:

* ``scene``: a scene mapping (docs/scenes.md, Scene format), run as it is;
* ``composite``: Chapter 2's chain of composite cylinders, one body per particle with
  the Palmgren law of its effective modulus (the model of the chapter's sweeps):
  ``{configuration, zeta, count, chain}`` with ``chain`` as the ``chain`` block of
  config/ch2.yaml (the duration is the chapter's own);
* ``layered``: Chapter 2's layer-resolving reduced model of composite cylinders
  (:func:`granular.physics.composite.layered_chain`): ``{configuration, zeta, count,
  F_ref, duration, chain}``, run with the chapter's numerics for it
  (:data:`granular.studies.ch2.LAYERS_NUMERICS`);
* ``batch``: ``{base: <scene mapping>, striker_velocities: [...]}`` or ``{base,
  vary: {key: "particles[1].material.E", values: [...]}}`` (any numeric key of the
  base scene), members run together through :func:`granular.numerics.batch.run_batch`
  (a batch of a parameter map); scipy integrates the joined system;
* ``ch5_map``: ``{map: {layers, mass, modulus}}``, members of a Chapter 5 map (solid
  chains) built by :mod:`granular.studies.ch5` with Chapter 5's ``chain`` block (the
  workflow fills it in), run as one batch;
* ``hollow``: Chapter 4.1's chain of hollow cylinders with the FE-calibrated law
  (:func:`granular.studies.ch4_hc.chain_scene`): ``{calibration, r_over_t, count,
  velocity, mass_ratio, form, duration, chain}``, ``calibration`` the name of the
  contact_laws dataset the rule passes as its input, ``form`` ``tabulated`` (the FE
  curve itself) or ``power`` (its fit), ``chain`` the ``chain`` block of
  config/ch4_hc.yaml (the rule fills it in from there);
* ``kirigami``: Chapter 4.2's lantern chain (:func:`granular.physics.kirigami.
  build_chain`): ``{energy, duration, model}``, the impact energy [J], the simulated
  time [s] and the ``model`` block of config/ch4_kirigami.yaml (the rule fills it in).
  Its cells carry state (plastic hinge rotations), which scipy's solve_ivp cannot
  integrate and the order-4 composition refuses (its negative substep would run the
  plastic flow backwards): the study runs velocity Verlet only, against Verlet at
  ``reference.verlet_safety`` (checked against ``reference.verlet_check_safety``).

Observables (``observables``; contact indices numbered as in docs/scenes.md, for a
batch in every member):

* ``contacts``: peak contact force [N] and its time [s] (the *arrival time*: the time
  of the force maximum, located between steps) at each listed contact;
* ``speed: [i, j]``: wave speed [m/s] between contacts i and j from their arrival
  times, over their centre distance;
* ``ratio: [i, j]``: transmission, peak force at contact j over that at contact i.

Error of an observable is ``|x - x_ref| / |x_ref|``; the error of a run is the largest
over its observables. CPU time is the process time of the whole call (``run`` or
``run_batch`` with the time-step choice and checks; ``solve_ivp`` with its event
location), best of ``repeat`` calls (one call above :data:`LONG_CALL`); it is a
measurement of this machine, marked ``nondeterministic = "timing"`` in the dataset
(the regression gate and the reproducibility test skip it).
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import hashlib
import math
import os
import re
import signal
import threading
import time
import types
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.core.results import RunResult
from granular.core.settings import Numerics, Record
from granular.core.system import System, concatenate
from granular.io.dataset import study_attrs
from granular.io.progress import LOGGER, progress
from granular.numerics.batch import run_batch
from granular.numerics.integrate import run
from granular.numerics.reference import SolveIvpFailed, run_reference
from granular.scene import build_scene
from granular.studies import ch2, ch4_hc, ch4_kirigami, ch5
from granular.studies.common import TIMING, ChapterScene

__all__ = ["check_config", "Case", "case_of", "filled_entry", "CHAPTER_BLOCKS", "set_key",
           "observables", "work_precision", "fit_order", "FIXED_STEP", "SCIPY_METHODS"]

#: the block each form takes from its own chapter's config: the scene is the chapter's
#: model, and editing that block reruns the scene (the workflow fills it in)
CHAPTER_BLOCKS = {"hollow": ("ch4_hc", "chain"), "kirigami": ("ch4_kirigami", "model"),
                  "ch5_map": ("ch5", "chain")}


def check_config(cfg: dict, materials: dict | None = None, config: dict | None = None
                 ) -> None:
    """Numerics: ``ratio_vs_n.scene`` names a scene of ``scenes`` in the plain ``scene``
    form (the one that scales with N), and ``ratio_vs_n.counts`` rise."""
    r = cfg.get("ratio_vs_n")
    if not isinstance(r, dict):
        return
    scenes = cfg.get("scenes") or {}
    name = r.get("scene")
    if name not in scenes:
        raise SceneError("ratio_vs_n.scene", f"must be one of the scenes ({', '.join(scenes)}),"
                                             f" got {name!r}")
    if "scene" not in scenes[name]:
        raise SceneError("ratio_vs_n.scene", f"{name!r} is not of the plain `scene` form: "
                                             "only a scene mapping scales with N")
    counts = r.get("counts") or []
    if any(b <= a for a, b in zip(counts, counts[1:], strict=False)):
        raise SceneError("ratio_vs_n.counts", f"must rise, got {counts}")


def filled_entry(entry: dict, config: dict) -> dict:
    """A ``numerics.scenes`` entry with its chapter block (:data:`CHAPTER_BLOCKS`) from
    ``config`` (the chapters' config slices by target name); the entry's own keys win."""
    out = dict(entry)
    for form, (chapter, block) in CHAPTER_BLOCKS.items():
        if form in entry:
            out[form] = {block: config[chapter][block], **entry[form]}
    return out


#: Fixed-step methods of the study and their theoretical orders.
FIXED_STEP = {"verlet": 2, "yoshida4": 4}
#: scipy methods the study may sweep.
SCIPY_METHODS = ("DOP853", "LSODA", "Radau", "RK45", "BDF")
#: forms of a scene entry (see the module docstring)
FORMS = ("scene", "composite", "layered", "batch", "hollow", "kirigami", "ch5_map")
#: the forms whose model a chapter builds: form -> the chapter's public scene function,
#: ``f(spec, table, inputs, key) -> ChapterScene``
CHAPTER_FORMS = {"composite": ch2.composite_scene, "layered": ch2.layered_scene,
                 "hollow": ch4_hc.numerics_scene, "kirigami": ch4_kirigami.numerics_scene,
                 "ch5_map": ch5.numerics_scene}


@dataclass
class Case:
    """One scene of the study, ready to run.

    Attributes
    ----------
    name : str
    systems : list of System
        One system, or the members of a batch.
    duration : float
        Simulated time [s].
    numerics : Numerics
        The chapter's default settings for this scene.
    links : list of int
        Links (per member) whose peaks the observables use, in observable order.
    contacts : list of int
        The contact index of each entry of ``links`` (docs/scenes.md, Numbering).
    speed : tuple of (int, int, float) or None
        Contacts i, j and their centre distance [m].
    ratio : tuple of (int, int) or None
    model : str
        What the scene is (for captions and tables).
    hash : str
    """

    name: str
    systems: list[System]
    duration: float
    numerics: Numerics
    links: list[int]
    contacts: list[int]
    speed: tuple[int, int, float] | None
    ratio: tuple[int, int] | None
    model: str
    hash: str
    batch: bool = False
    parameters: dict = field(default_factory=dict)


def _distance(s: System, i: int, j: int) -> float:
    """Centre distance [m] between contacts i < j of a plain chain (contact k midway
    between bodies k and k+1)."""
    sp = s.spacing
    return float(0.5 * sp[i] + np.sum(sp[i + 1:j]) + 0.5 * sp[j])


def _obs_cfg(obs: dict, key: str) -> tuple[list[int], tuple[int, int] | None,
                                          tuple[int, int] | None]:
    contacts = [int(c) for c in obs.get("contacts", [])]
    speed = tuple(int(c) for c in obs["speed"]) if "speed" in obs else None
    ratio = tuple(int(c) for c in obs["ratio"]) if "ratio" in obs else None
    for name, pair in (("speed", speed), ("ratio", ratio)):
        if pair is not None:
            if len(pair) != 2 or pair[0] >= pair[1]:
                raise SceneError(f"{key}.observables.{name}", f"must be [i, j] with i < j, "
                                                              f"got {list(pair)}")
            contacts += [c for c in pair if c not in contacts]
    if not contacts:
        raise SceneError(f"{key}.observables", "name at least one contact")
    return contacts, speed, ratio  # type: ignore[return-value]


def case_of(name: str, entry: dict, materials: dict[str, Material] | None = None,
            inputs: tuple | list = ()) -> Case:
    """Build the :class:`Case` of one config entry of ``numerics.scenes``.

    Parameters
    ----------
    name : str
        The entry's key.
    entry : dict
        ``{model, observables, scene | composite | layered | batch | hollow |
        kirigami}`` (see the module docstring).
    materials : dict, optional
        Material table (default: config/materials.yaml).
    inputs : sequence of str
        Datasets the scene builds on (``hollow``: the tube calibration).
    """
    table = materials or load_materials()
    key = f"numerics.scenes.{name}"
    contacts, speed, ratio = _obs_cfg(entry.get("observables", {}), key)
    model = str(entry.get("model", name))
    forms = [k for k in FORMS if k in entry]
    if len(forms) != 1:
        raise SceneError(key, f"needs exactly one of {', '.join(FORMS)}; got {forms}")
    form = forms[0]
    if form in CHAPTER_FORMS:
        cs = CHAPTER_FORMS[form](entry[form], table, inputs, f"{key}.{form}")
        return _case(name, cs, contacts, speed, ratio, model, key, batch=form == "ch5_map")
    if form == "scene":
        sc = build_scene(entry["scene"], table)
        cs = ChapterScene([sc.system], sc.duration, sc.numerics, sc.hash)
        return _case(name, cs, contacts, speed, ratio, model, key)
    b = entry["batch"]
    if "vary" in b:
        path = str(b["vary"]["key"])
        vals = [float(v) for v in b["vary"]["values"]]
    else:
        path, vals = "striker.velocity", [float(v) for v in b["striker_velocities"]]
    systems, hashes, num, dur = [], [], None, None
    for v in vals:
        raw = copy.deepcopy(b["base"])
        set_key(raw, path, v, f"{key}.batch.vary.key")
        sc = build_scene(raw, table)
        systems.append(sc.system)
        hashes.append(sc.hash)
        num, dur = sc.numerics, sc.duration
    h = hashlib.sha256("".join(hashes).encode()).hexdigest()
    cs = ChapterScene(systems, float(dur), num, h, parameters={path: np.array(vals)})
    return _case(name, cs, contacts, speed, ratio, model, key, batch=True)


def _case(name: str, cs: ChapterScene, contacts: list[int], speed, ratio, model: str,
          key: str, batch: bool = False) -> Case:
    """The :class:`Case` of a chapter's model: its observables' links and the speed's
    centre distance."""
    _check_contacts(contacts, cs.n_contacts, key)
    sp = None
    if speed:
        i, j = speed
        d = cs.distance(i, j) if cs.distance is not None else _distance(cs.systems[0], i, j)
        sp = (i, j, d)
    return Case(name, cs.systems, cs.duration, cs.numerics, [cs.link(c) for c in contacts],
                contacts, sp, ratio, model, cs.hash, batch=batch, parameters=cs.parameters)


def set_key(raw: dict, path: str, value: float, where: str) -> None:
    """Set ``raw[path] = value`` for a dotted path with list indices, e.g.
    ``particles[1].material.E`` (the key of a batch's ``vary``); the key must exist."""
    node = raw
    parts = [p for p in re.split(r"\.|(\[\d+\])", path) if p]
    for k, part in enumerate(parts):
        last = k == len(parts) - 1
        m = re.fullmatch(r"\[(\d+)\]", part)
        try:
            if m:
                i = int(m.group(1))
                if last:
                    node[i] = value
                else:
                    node = node[i]
            elif last:
                if part not in node:
                    raise KeyError(part)
                node[part] = value
            else:
                node = node[part]
        except (KeyError, IndexError, TypeError):
            raise SceneError(where, f"{path!r} is not a key of the batch's base scene "
                                    f"(stuck at {part!r})") from None


def _check_contacts(contacts: list[int], n_links: int, key: str) -> None:
    for c in contacts:
        if not 0 <= c < n_links:
            raise SceneError(f"{key}.observables", f"contact {c} is not in [0, {n_links - 1}]")


# ----------------------------------------------------------------------------- observables
def observable_names(case: Case) -> list[str]:
    """Names of the observables of a case, in the order of :func:`observables`."""
    members = [""] if not case.batch else [f"m{k}:" for k in range(len(case.systems))]
    out = []
    for m in members:
        out += [f"{m}F_peak[{c}]" for c in case.contacts]
        out += [f"{m}t_arrival[{c}]" for c in case.contacts]
        if case.speed:
            out.append(f"{m}V[{case.speed[0]}-{case.speed[1]}]")
        if case.ratio:
            out.append(f"{m}F_ratio[{case.ratio[1]}/{case.ratio[0]}]")
    return out


def observable_units(case: Case) -> list[str]:
    """Units of :func:`observable_names`."""
    out = []
    for name in observable_names(case):
        q = name.split(":")[-1]
        out.append({"F": "N", "t": "s", "V": "m s-1"}.get(q[0], "1") if not q.startswith(
            "F_ratio") else "1")
    return out


def observables(case: Case, peak: np.ndarray, peak_t: np.ndarray) -> np.ndarray:
    """Observable values from peak forces and their times.

    Parameters
    ----------
    peak, peak_t : ndarray (M, len(case.links))
        Peak force [N] and its time [s] of each member at each of ``case.links``.
    """
    pos = {c: k for k, c in enumerate(case.contacts)}
    rows = []
    for F, t in zip(peak, peak_t, strict=True):
        row = list(F) + list(t)
        if case.speed:
            i, j, dist = case.speed
            row.append(dist / (t[pos[j]] - t[pos[i]]))
        if case.ratio:
            i, j = case.ratio
            row.append(F[pos[j]] / F[pos[i]])
        rows += row
    return np.array(rows, dtype=float)


#: default of ``long_call``: a point is timed again (best kept, up to ``repeat`` calls)
#: only while its calls take less than this [s]. A longer call is timed once: the
#: relative spread of repeated CPU times shrinks with the call's length, and is largest
#: for calls of a few milliseconds
LONG_CALL = 0.1

#: the untimed warm-up of the fixed-step kernel (numba's cache load on a first call)
#: runs this fraction of the scene's duration
WARM_FRACTION = 0.02


def warm_kernel(case: Case, order: int, safety: float) -> None:
    """Untimed short runs of the kernel at this order and ``safety`` (unchecked: a loose
    sweep setting may miss the scene's bounds), so that every compiled function a timed
    run calls is loaded: the energy sample taken after
    the last step where the step count is not a multiple of the sampling interval
    included (three energy samples: an odd step count has one; the second run's count
    is one above the first's)."""
    num = dataclasses.replace(sweep_numerics(case, order, safety), energy_samples=3)
    short = dataclasses.replace(case, duration=case.duration * WARM_FRACTION)
    n = run_fixed(short, num)[2][0].nsteps
    if n % 2 == 0:
        run_fixed(dataclasses.replace(short, duration=short.duration * (n + 1) / n), num)


def warm_scipy(case: Case, method: str, rtol: float) -> None:
    """An untimed short ``solve_ivp`` run of ``method``: the right-hand side's compiled
    forms a method needs beyond the reference's (the implicit methods' finite-difference
    Jacobian calls it on other array layouts) are compiled or loaded here, not inside a
    timed, budgeted point (where the budget's stop would cut the compilation short,
    and every later scene would compile again)."""
    short = dataclasses.replace(case, duration=case.duration * WARM_FRACTION)
    with contextlib.suppress(SolveIvpFailed):
        run_scipy(short, method, rtol)

#: nominal orders of scipy's methods: a point's predicted cost (the budget) grows at
#: least as ``rtol**(-1/order)`` from the method's previous, looser point
SCIPY_ORDERS = {"DOP853": 8, "LSODA": 12, "Radau": 5, "RK45": 5, "BDF": 5}

#: methods whose cost need not grow as rtol falls: LSODA switches between its Adams
#: and BDF methods on its own stiffness test, so a looser tolerance can cost many times
#: a tighter one (the Chapter 5 batch). After such a method's point stops at the budget
#: its next point is predicted from its last point that ran; any other method's tighter
#: points are then not run.
NON_MONOTONE = frozenset({"LSODA"})


def _openblas_libraries() -> list[tuple[object, Callable, Callable]]:
    """(library, get, set) of every OpenBLAS loaded in this process (numpy's and scipy's
    wheels each bundle one), found in ``/proc/self/maps``; empty elsewhere."""
    import ctypes

    try:
        with open("/proc/self/maps") as fh:
            paths = sorted({ln.split()[-1] for ln in fh if "openblas" in ln.lower()
                            and ln.split()[-1].startswith("/")})
    except OSError:
        return []
    out = []
    for path in paths:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for pre in ("scipy_", ""):
            for suf in ("64_", "", "_"):
                g = getattr(lib, f"{pre}openblas_get_num_threads{suf}", None)
                st = getattr(lib, f"{pre}openblas_set_num_threads{suf}", None)
                if g is not None and st is not None:
                    out.append((path, g, st))
                    break
            else:
                continue
            break
    return out


@contextlib.contextmanager
def one_blas_thread() -> Iterator[str]:
    """Run the block with one OpenBLAS thread; yields what was limited (for the
    dataset).

    The fixed-step kernel runs on one core, and so should the methods it is compared
    with. scipy's implicit methods (Radau, LSODA's BDF) factorize through OpenBLAS,
    which by default starts a thread per core; on matrices of a few hundred rows its
    threads spin more than they work, and the process's CPU time then counts their
    spinning (Radau on the Chapter 5 batch).
    """
    libs = _openblas_libraries()
    old = [(get(), st) for _p, get, st in libs]
    for _p, _g, st in libs:
        st(1)
    try:
        yield (f"1 ({len(libs)} OpenBLAS libraries)" if libs
               else "not limited (no OpenBLAS found)")
    finally:
        for n, st in old:
            st(int(n))


class OverBudget(BaseException):
    """A timed call reached its CPU cap (:func:`_cpu_cap`). A BaseException, so that no
    ``except Exception`` on the way (scipy's, or run_reference's conversion to
    :class:`~granular.numerics.reference.SolveIvpFailed`) takes it for a failure."""


@contextlib.contextmanager
def _cpu_cap(seconds: float | None) -> Iterator[None]:
    """Raise :class:`OverBudget` in the block once this process has spent ``seconds`` of
    CPU time in it (``ITIMER_PROF``: user and system time, as ``time.process_time``).

    No cap where ``seconds`` is None, where the platform has no ``setitimer`` or off the
    main thread (signal handlers run only there); the budget's prediction still applies
    there.
    """
    if (seconds is None or not math.isfinite(seconds) or not hasattr(signal, "setitimer")
            or threading.current_thread() is not threading.main_thread()):
        yield
        return

    def stop(signum: int, frame: types.FrameType | None) -> None:
        # a handler runs between two bytecodes of whatever Python code is current: not
        # inside numba's or llvmlite's own (its dispatcher unpickles constants in Python, and an
        # exception there turns into a SystemError); try again 2 ms of CPU later
        if frame is not None and any(f"{os.sep}{d}{os.sep}" in frame.f_code.co_filename
                                     for d in ("numba", "llvmlite")):
            signal.setitimer(signal.ITIMER_PROF, 2e-3)
            return
        raise OverBudget(seconds)

    old = signal.signal(signal.SIGPROF, stop)
    signal.setitimer(signal.ITIMER_PROF, max(float(seconds), 1e-3))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0.0)
        signal.signal(signal.SIGPROF, old)


def _cpu(f: Callable[[], object], repeat: int, long_call: float = LONG_CALL,
         cap: float | None = None) -> tuple[object, float, int]:
    """Result of ``f()``, its best process time [s] and the number of calls: ``f`` is
    called up to ``repeat`` times while its best call takes less than ``long_call``
    seconds; with ``cap``, a call that reaches ``cap`` seconds of CPU raises
    :class:`OverBudget`."""
    best = math.inf
    out = None
    calls = 0
    for _ in range(max(1, repeat)):
        t0 = time.process_time()
        with _cpu_cap(cap):
            out = f()
        best = min(best, time.process_time() - t0)
        calls += 1
        if best >= long_call:
            break
    return out, best, calls


def predicted_cpu(method: str, done: list[tuple[float, float]], rtol: float) -> float:
    """CPU [s] a scipy point at ``rtol`` is expected to take, from the method's points
    run so far, ``done`` = [(rtol, CPU [s]), ...] loose to tight (0 without any).

    The cost grows as ``rtol**(-g)`` from the last point, ``g`` the slope of the last two
    points in log-log, at least ``1/order`` (:data:`SCIPY_ORDERS`: the work of an
    order-p method per unit accuracy) and at most 1 (timing noise of two close points
    cannot predict a fall, nor a blow-up).
    """
    if not done:
        return 0.0
    x1, c1 = done[-1]
    g = 1.0 / SCIPY_ORDERS.get(method, 5)
    if len(done) >= 2:
        x0, c0 = done[-2]
        if c0 > 0 and c1 > 0 and x0 > x1:
            g = min(1.0, max(g, math.log(c1 / c0) / math.log(x0 / x1)))
    return c1 * (x1 / rtol) ** g


def run_fixed(case: Case, num: Numerics, check: bool = False
              ) -> tuple[np.ndarray, np.ndarray, list[RunResult], float]:
    """Peaks of a Verlet-family run (the kernel) of a case: (peak (M, k), time (M, k),
    results, dt [s])."""
    rec = Record(links=tuple(case.links), bodies=(), fields=())
    if case.batch:
        b = run_batch(case.systems, case.duration, rec, num, check=check)
        res = b.members
    else:
        res = [run(case.systems[0], case.duration, rec, num, check=check)]
    pk = np.array([r.peak_force for r in res])
    pt = np.array([r.peak_force_time for r in res])
    return pk, pt, res, min(r.dt for r in res)


def run_scipy(case: Case, method: str, rtol: float, per_member: bool = False
              ) -> tuple[np.ndarray, np.ndarray, int]:
    """Peaks of a ``solve_ivp`` run of a case (a batch as one joined system, or with
    ``per_member`` each member on its own): (peak (M, k), time (M, k), right-hand-side
    calls). Raises :class:`granular.numerics.reference.SolveIvpFailed` where solve_ivp
    itself stops with an error."""
    if case.batch and per_member:
        rs = [run_reference(s, case.duration, links=case.links, rtol=rtol, method=method)
              for s in case.systems]
        return (np.array([r.peak_force for r in rs]),
                np.array([r.peak_force_time for r in rs]), sum(r.nfev for r in rs))
    if case.batch:
        joined, _, lsl = concatenate(case.systems)
        links = [sl.start + l for sl in lsl for l in case.links]
        r = run_reference(joined, case.duration, links=links, rtol=rtol, method=method)
        k = len(case.links)
        return (r.peak_force.reshape(-1, k), r.peak_force_time.reshape(-1, k), r.nfev)
    r = run_reference(case.systems[0], case.duration, links=case.links, rtol=rtol,
                      method=method)
    return r.peak_force[None, :], r.peak_force_time[None, :], r.nfev


def fit_order(dt: np.ndarray, err: np.ndarray, lo: float, hi: float) -> tuple[float, int]:
    """Slope of ``log err`` against ``log dt`` over the points with ``lo < err < hi``
    (least squares), and how many points it used (NaN below two)."""
    ok = np.isfinite(err) & (err > lo) & (err < hi) & (dt > 0)
    if np.count_nonzero(ok) < 2:
        return float("nan"), int(np.count_nonzero(ok))
    p = np.polyfit(np.log(dt[ok]), np.log(err[ok]), 1)
    return float(p[0]), int(np.count_nonzero(ok))


# ----------------------------------------------------------------------------- study
def sweep_numerics(case: Case, order: int, safety: float) -> Numerics:
    """Settings of a fixed-step sweep point: the scene's own (energy samples, limits),
    at this order and ``safety``, without refinement.

    The sweep and the chapter's default run through the same path
    (:func:`run_fixed` with the scene's settings), so the default's marker sits on its
    method's curve: the two differ only in the step and, for the default, in its
    checks, which cost nothing but a possible refinement (its runs are refused or
    repeated where the energy error is out of bounds; the sweep's are kept as they
    are, since the sweep measures the error of the step it was given).
    """
    return dataclasses.replace(case.numerics, safety=float(safety), order=int(order),
                               dt=None, refinements=0)


def _sweep_numerics(order: int, safety: float) -> Numerics:
    # unchecked settings for references and tests outside a case: no refinement, the
    # energy balance sampled 200 times
    return Numerics(safety=float(safety), order=order, energy_tolerance=1.0,
                    min_stability_margin=1.0, refinements=0, energy_samples=200)


def _fixed_name(order: int) -> str:
    return next(m for m, o in FIXED_STEP.items() if o == order)


def _settings(methods: dict) -> list[tuple[str, list[float]]]:
    """(method, settings loose to tight) of a scene's sweeps: fixed-step methods by
    rising ``safety``, scipy's by falling ``rtol``."""
    out = [(m, sorted(float(x) for x in methods.get(m, {}).get("safety", [])))
           for m in FIXED_STEP]
    for meth, spec in (methods.get("scipy") or {}).items():
        if meth not in SCIPY_METHODS:
            raise SceneError(f"numerics.methods.scipy.{meth}",
                             f"must be one of {', '.join(SCIPY_METHODS)}")
        out.append((meth, sorted((float(x) for x in spec["rtol"]), reverse=True)))
    return [(m, xs) for m, xs in out if xs]


class ScipySweep:
    """scipy's points of one scene, loose to tight per method, under a CPU budget.

    Parameters
    ----------
    case : Case
    name : str
        The scene (for the log).
    repeat, long_call : int, float
        Timing (:func:`_cpu`).
    budget : float
        CPU [s] one point may take (``inf``: none). A point predicted beyond it from
        the method's previous, looser point (:func:`predicted_cpu`) is not run, one that
        reaches it is stopped (:class:`OverBudget`); the method's tighter points are
        then not run either, except for the methods of :data:`NON_MONOTONE`, whose next
        point is predicted from their last point that ran. All are kept without
        numbers and named in :attr:`over`.

    Attributes
    ----------
    failed : list of str
        Points ``solve_ivp`` itself could not finish, with scipy's reason.
    over : list of str
        Points beyond the budget, with the prediction or the stop.
    """

    def __init__(self, case: Case, name: str, repeat: int, long_call: float,
                 budget: float) -> None:
        self.case, self.name = case, name
        self.repeat, self.long_call, self.budget = repeat, long_call, budget
        self.failed: list[str] = []
        self.over: list[str] = []
        self.done: dict[str, list[tuple[float, float]]] = {}  # points run: (rtol, cpu)
        self.beyond: set[str] = set()  # methods whose looser point was beyond it

    def _none(self, meth: str, x: float, status: str, guess: float) -> dict:
        n = len(observable_names(self.case))
        return {"method": meth, "setting": x, "dt": np.nan, "rtol": x, "work": np.nan,
                "value": np.full(n, np.nan), "cpu": np.nan, "calls": 0,
                "energy_error": np.nan, "status": status,
                "predicted": guess if guess > 0 else np.nan}

    def _beyond(self, meth: str, x: float, text: str, guess: float) -> dict:
        self.over.append(f"{meth} at rtol {x:g}: {text}")
        LOGGER.info("numerics %s: %s", self.name, self.over[-1])
        self.beyond.add(meth)
        return self._none(meth, x, "beyond budget", guess)

    def point(self, meth: str, x: float, shared: tuple | None = None) -> dict:
        """One point (a dict of the study's point fields); ``shared``: the result of a
        run already made at this setting, ``((peaks, times, nfev), cpu, calls)``."""
        guess = predicted_cpu(meth, self.done.get(meth, []), x)
        if shared is not None:
            (pk, pt, nfev), cpu, calls = shared
        elif meth in self.beyond and meth not in NON_MONOTONE:
            return self._beyond(meth, x, f"not run, beyond the budget of {self.budget:g} s "
                                         "(a looser point was)", np.nan)
        elif guess > self.budget:
            return self._beyond(meth, x, f"not run, beyond the budget of {self.budget:g} s "
                                         f"(predicted {guess:.2g} s from rtol "
                                         f"{self.done[meth][-1][0]:g})", guess)
        else:
            try:
                (pk, pt, nfev), cpu, calls = _cpu(
                    lambda: run_scipy(self.case, meth, x), self.repeat, self.long_call,
                    self.budget)
            except OverBudget:
                return self._beyond(meth, x, f"stopped at the budget of {self.budget:g} s",
                                    guess)
            except SolveIvpFailed as exc:
                # a point scipy itself cannot finish: no numbers for it (NaN, drawn
                # as a gap), the reason in the dataset and the job's log
                self.failed.append(str(exc))
                LOGGER.warning("numerics %s: %s", self.name, exc)
                return self._none(meth, x, "failed", guess)
        self.done.setdefault(meth, []).append((x, cpu))
        return {"method": meth, "setting": x, "dt": np.nan, "rtol": x, "work": float(nfev),
                "value": observables(self.case, pk, pt), "cpu": cpu, "calls": calls,
                "status": "run", "energy_error": np.nan,
                "predicted": guess if guess > 0 else np.nan}


def work_precision(cfg: dict, materials: dict[str, Material] | None = None,
                   inputs: tuple | list = ()) -> xr.Dataset:
    """Run one scene of the study by every method and store errors against CPU time
    (with one OpenBLAS thread, :func:`one_blas_thread`; see :func:`_work_precision`)."""
    with one_blas_thread() as blas:
        ds = _work_precision(cfg, materials, inputs)
    ds.attrs["blas_threads"] = blas
    return ds


def _work_precision(cfg: dict, materials: dict[str, Material] | None = None,
                    inputs: tuple | list = ()) -> xr.Dataset:
    """Run one scene of the study by every method and store errors against CPU time.

    Parameters
    ----------
    cfg : dict
        ``{name, entry, methods, reference, repeat[, long_call, budget]}``: ``entry``
        one item of ``numerics.scenes``; ``methods`` ``{verlet: {safety: [...]},
        yoshida4: {safety: [...]}, scipy: {METHOD: {rtol: [...]}}}``; ``reference``
        ``{rtol, check_rtol, max_check}`` (and ``verlet_safety``,
        ``verlet_check_safety`` for scenes with state-carrying links); ``repeat``
        timings of a point at most, while its calls are shorter than ``long_call``
        seconds (:data:`LONG_CALL`; best kept); ``budget`` the CPU [s] one scipy point
        may take (none without it): a point predicted beyond it from the method's
        previous, looser point (:func:`predicted_cpu`) is not run, one that reaches it
        is stopped, and both are kept as points without numbers, named in
        ``budget_points``.
    inputs : sequence of str
        Datasets the scene builds on (the rule's inputs).

    Returns
    -------
    Dataset
        Over ``point`` (one run of one method at one setting): ``value``, ``error``
        (point, observable), ``max_error``, ``cpu_time`` [s], ``dt`` [s] (fixed-step),
        ``rtol`` (scipy), ``work`` (steps or right-hand-side calls), ``status`` (run,
        failed, beyond budget); the reference and its check; the default run
        (``default_*``); fitted orders of the fixed-step methods (``order``).

    Notes
    -----
    Runs shared: the reference check (DOP853 at ``check_rtol``) is the DOP853 sweep
    point at that tolerance where the sweep has it (not for a batch, whose reference
    runs member by member), and the default is the fixed-step sweep point at its
    setting where the sweep has it (and it needed no refinement).
    """
    name = str(cfg["name"])
    case = case_of(name, cfg["entry"], materials, inputs)
    methods = cfg["methods"]
    ref_cfg = cfg["reference"]
    repeat = int(cfg.get("repeat", 1))
    long_call = float(cfg.get("long_call", LONG_CALL))
    budget = float(cfg["budget"]) if cfg.get("budget") is not None else math.inf
    names = observable_names(case)
    # state-carrying links (plastic hinges): no scipy (run_reference refuses them) and no
    # order-4 composition (refused for dissipative systems); Verlet is the reference
    stateful = any(s.stateful for s in case.systems)
    # runs made once and used twice: (method, setting) -> ((peaks, times, work), cpu,
    # calls)
    shared: dict[tuple[str, float], tuple[tuple, float, int]] = {}
    if stateful:
        methods = {"verlet": methods.get("verlet", {})}
        hi, lo_s = float(ref_cfg["verlet_safety"]), float(ref_cfg["verlet_check_safety"])
        rk, rt, _r, _d = run_fixed(case, _sweep_numerics(2, hi))
        ck, ct, _r, _d = run_fixed(case, _sweep_numerics(2, lo_s))
        ref_name = f"velocity Verlet at safety {hi:g}"
        check_name = f"safety {lo_s:g}"
    else:
        # a batch's reference integrates each member on its own: solve_ivp's error
        # norm is an RMS over the whole state, so in the joined system one member's
        # error can grow while the others' are small (Chapter 5's batch of four:
        # rtol 1e-12 against 1e-13 differed by 7.6e-8 in a member's peak force
        # joined, 4.2e-9 at most member by member; the joined rtol 1e-13 run was
        # within 6.4e-9 of the members' own)
        rk, rt, _ = run_scipy(case, "DOP853", float(ref_cfg["rtol"]), per_member=True)
        crtol = float(ref_cfg["check_rtol"])
        dop = dict(_settings(methods)).get("DOP853", [])
        if not case.batch and crtol in dop:
            # the check is the DOP853 sweep point at check_rtol: run once (timed as
            # the point), used twice
            (ck, ct, nfev), cpu, calls = _cpu(lambda: run_scipy(case, "DOP853", crtol),
                                              repeat, long_call)
            shared[("DOP853", crtol)] = ((ck, ct, nfev), cpu, calls)
        else:
            ck, ct, _ = run_scipy(case, "DOP853", crtol, per_member=True)
        ref_name = f"DOP853 at rtol {float(ref_cfg['rtol']):g}" + (
            ", each member on its own" if case.batch else "")
        check_name = f"rtol {crtol:g}"
    # reference, and its convergence check
    ref = observables(case, rk, rt)
    check = np.abs(observables(case, ck, ct) / ref - 1.0)
    if not np.max(check) <= float(ref_cfg["max_check"]):
        worst = names[int(np.argmax(check))]
        raise SceneError(f"numerics.reference ({name})",
                         f"{ref_name} and {check_name} differ by {np.max(check):.2e} in "
                         f"{worst}, above max_check {ref_cfg['max_check']:g}: "
                         + ("raise reference.verlet_safety" if stateful
                            else "tighten reference.rtol"))

    def err_of(val: np.ndarray) -> np.ndarray:
        return np.abs(val / ref - 1.0)

    sweeps = _settings(methods)
    dnum = case.numerics
    dkey = (_fixed_name(dnum.order), float(dnum.safety)) if dnum.dt is None else None
    jobs = []
    for m, xs in sweeps:
        jobs += [(m, x) for x in xs]
        if dkey and m == dkey[0] and dkey[1] not in xs:
            # the default's own run where its setting would be in the sweep, so that
            # both are timed at the same time of the job (on a shared machine the
            # speed drifts by tens of per cent over minutes)
            jobs.insert(len(jobs) - len(xs) + sum(x < dkey[1] for x in xs),
                        ("default", dkey[1]))
    # warm up every method once, untimed, on a short run (numba's cache load or
    # compilation of the forms it calls)
    for meth, xs in sweeps:
        if meth in FIXED_STEP:
            warm_kernel(case, FIXED_STEP[meth], xs[0])
        else:
            warm_scipy(case, meth, xs[0])
    default: tuple | None = None  # ((peaks, times, results, dt), cpu, calls)
    default_shared = False  # the default's run is also its sweep point
    points: list[dict] = []
    sweep = ScipySweep(case, name, repeat, long_call, budget)
    for meth, x in progress(jobs, f"numerics {name}"):
        if meth == "default":
            default = _cpu(lambda: run_fixed(case, dnum, check=True), repeat, long_call)
            continue
        if meth in FIXED_STEP:
            num = sweep_numerics(case, FIXED_STEP[meth], x)
            if (meth, x) == dkey:
                # the default's own run (checked, as the chapters run it) is this point
                default = _cpu(lambda: run_fixed(case, dnum, check=True), repeat,
                               long_call)
                default_shared = all(r.refinements == 0 for r in default[0][2])
            if (meth, x) == dkey and default_shared:
                (pk, pt, res, dt), cpu, calls = default
            else:  # (a refined default's step is not this point's)
                (pk, pt, res, dt), cpu, calls = _cpu(lambda num=num: run_fixed(case, num),
                                                     repeat, long_call)
            points.append({"method": meth, "setting": x, "dt": dt, "rtol": np.nan,
                           "work": float(res[0].nsteps), "value": observables(case, pk, pt),
                           "cpu": cpu, "calls": calls, "status": "run",
                           "energy_error": max(r.energy_error for r in res),
                           "predicted": np.nan})
        else:
            points.append(sweep.point(meth, x, shared.get((meth, x))))
    failed, over = sweep.failed, sweep.over
    if default is None:
        # the default's method is not swept: its own run, on the same path
        default = _cpu(lambda: run_fixed(case, dnum, check=True), repeat, long_call)
    (dk, dtt, dres, ddt), dcpu, _calls = default
    dval = observables(case, dk, dtt)
    derr = err_of(dval)

    P = len(points)
    value = np.array([p["value"] for p in points]).reshape(P, len(names))
    error = np.array([err_of(p["value"]) for p in points]).reshape(P, len(names))
    meth_arr = np.array([p["method"] for p in points], dtype=object)
    dt_arr = np.array([p["dt"] for p in points], dtype=float)
    maxerr = error.max(axis=1) if P else np.zeros(0)
    lo = 100.0 * max(float(np.max(check)), 1e-15)
    fixed = list(FIXED_STEP)
    orders = np.full(len(fixed), np.nan)
    used = np.zeros(len(fixed), dtype=np.int64)
    for k, meth in enumerate(fixed):
        sel = meth_arr == meth
        if np.any(sel):
            orders[k], used[k] = fit_order(dt_arr[sel], maxerr[sel], lo,
                                           float(cfg.get("order_fit_max_error", 1e-2)))
    obs_units = observable_units(case)
    timing = (f"best of up to {repeat} calls while they take less than {long_call:g} s, "
              "else one")
    ds = xr.Dataset(
        {
            "value": (("point", "observable"), value,
                      {"long_name": "observable of each run (units: observable_units)"}),
            "error": (("point", "observable"), error,
                      {"units": "1", "long_name": "relative error against the reference"}),
            "max_error": (("point",), maxerr,
                          {"units": "1", "long_name": "largest relative error over the "
                                                      "observables"}),
            "cpu_time": (("point",), np.array([p["cpu"] for p in points], dtype=float),
                         {"units": "s", "long_name": "CPU (process) time of the whole call, "
                                                     + timing, **TIMING}),
            "timing_calls": (("point",), np.array([p["calls"] for p in points],
                                                  dtype=np.int64),
                             {"units": "1", "long_name": "calls timed", **TIMING}),
            "predicted_cpu_time": (("point",), np.array([p["predicted"] for p in points],
                                                        dtype=float),
                                   {"units": "s", "long_name": "CPU time predicted for a "
                                    "scipy point from its method's previous point (the "
                                    "budget's test)", **TIMING}),
            "dt": (("point",), dt_arr, {"units": "s", "long_name": "time step (fixed-step)"}),
            "work": (("point",), np.array([p["work"] for p in points], dtype=float),
                     {"units": "1", "long_name": "steps (fixed-step) or right-hand-side "
                                                 "calls (scipy)"}),
            "run_energy_error": (("point",), np.array([p["energy_error"] for p in points],
                                                      dtype=float),
                                 {"units": "1", "long_name": "relative energy error of the "
                                                             "run (fixed-step)"}),
            "reference": (("observable",), ref, {"long_name": ref_name}),
            "reference_check": (("observable",), check,
                                {"units": "1", "long_name": "relative difference of the "
                                 f"reference from {ref_name.split(' at ')[0]} at "
                                 f"{check_name}"}),
            "default_value": (("observable",), dval),
            "default_error": (("observable",), derr, {"units": "1"}),
            "default_max_error": ((), float(np.max(derr)), {"units": "1"}),
            "default_dt": ((), float(ddt), {"units": "s"}),
            "default_cpu_time": ((), float(dcpu), {"units": "s", "long_name": "CPU time "
                                                   "of the default's checked run, " + timing,
                                                   **TIMING}),
            "default_energy_error": ((), float(max(r.energy_error for r in dres)),
                                     {"units": "1"}),
            "order": (("fixed_method",), orders,
                      {"units": "1", "long_name": "fitted order: slope of log(max_error) "
                       f"against log(dt) over {lo:.1e} < error < "
                       f"{float(cfg.get('order_fit_max_error', 1e-2)):.0e}"}),
            "order_points": (("fixed_method",), used, {"units": "1"}),
            "theory_order": (("fixed_method",), np.array([FIXED_STEP[m] for m in fixed])),
        },
        coords={
            "method": (("point",), meth_arr.astype(str)),
            # adaptive step-size control (scipy): its accept/reject decisions turn on
            # the last bits of the right-hand side, so these points repeat only
            # roughly on another CPU (the regression gate reads this)
            "adaptive": (("point",), np.isin(meth_arr, SCIPY_METHODS),
                         {"long_name": "the point's method chooses its own steps"}),
            "setting": (("point",), np.array([p["setting"] for p in points], dtype=float),
                        {"long_name": "safety (fixed-step: dt = dt_crit/safety) or rtol "
                                      "(scipy)"}),
            "status": (("point",), np.array([p["status"] for p in points], dtype=str),
                       {"long_name": "run; failed (solve_ivp stopped with an error: "
                                     "failed_points); beyond budget (not run or stopped: "
                                     "budget_points)"}),
            "observable": names,
            "observable_units": (("observable",), obs_units),
            "fixed_method": fixed,
        },
    )
    ds.attrs.update(study_attrs(dres, [case.hash], f"numerics {name}"))
    shared_runs = [f"reference check = DOP853 point at rtol {k[1]:g}" for k in shared]
    if default_shared:
        shared_runs.append(f"default = {dkey[0]} point at safety {dkey[1]:g}")
    ds.attrs.update({
        "scene": name, "model": case.model, "duration": case.duration,
        "default_safety": case.numerics.safety, "default_order": case.numerics.order,
        "default_refinements": int(max(r.refinements for r in dres)),
        "n_members": len(case.systems), "n_bodies": int(sum(s.n_bodies for s in case.systems)),
        "reference_rtol": float(ref_cfg["rtol"]) if not stateful else np.nan,
        "reference_method": ref_name,
        # the bound the reference was accepted under: every relative error above is
        # known to within it
        "reference_max_check": float(ref_cfg["max_check"]),
        # runs made (warm-up excluded): the points, the reference and its check, the
        # default, less those shared
        "n_runs": int(sum(p["status"] == "run" for p in points)) + 3 - len(shared_runs),
        "shared_runs": "; ".join(shared_runs) or "none",
        "note": "energy_error and stability_margin are the default run's (the sweep runs "
                "are unchecked by design)",
        "failed_points": "; ".join(failed) or "none",
        "budget": budget if math.isfinite(budget) else "none",
        "budget_points": "; ".join(over) or "none",
    })
    return ds


def default_case_runs(case: Case) -> list[RunResult]:
    """The default run of a case (for tests)."""
    return run_fixed(case, case.numerics, check=True)[2]


__all__ += ["observable_names", "observable_units", "run_fixed", "run_scipy",
            "default_case_runs", "sweep_numerics", "predicted_cpu", "OverBudget",
            "LONG_CALL"]


# ----------------------------------------------------------------------------- ratio
def scaled_entry(entry: dict, count: int) -> dict:
    """A plain-scene entry with its first particle group at ``count`` particles: the
    duration, the observed contacts and the speed's pair scaled by ``count / N``, so
    that the wave runs over the same share of the longer chain (the Hertz scene's
    0.9 ms at N = 20: the incident wave past contact 3N/4, the wall's reflection not
    back at it)."""
    if "scene" not in entry:
        raise SceneError("numerics.ratio_vs_n.scene", "must name a scene of the plain "
                                                      "`scene` form")
    out = copy.deepcopy(entry)
    sc = out["scene"]
    n0 = int(sc["particles"][0]["count"])
    f = int(count) / n0
    sc["particles"][0]["count"] = int(count)
    sc["duration"] = float(sc["duration"]) * f
    sc["name"] = f"{sc.get('name', 'scene')}_n{int(count)}"
    obs = out.get("observables", {})
    out["observables"] = {k: [int(round(c * f)) for c in v] for k, v in obs.items()}
    out["model"] = re.sub(r"N = \d+", f"N = {int(count)}", str(out.get("model", "")))
    return out


#: LAMMPS's trajectory is read every this many steps for its peaks (cubic Hermite
#: between samples, :func:`granular.numerics.lammps_chain.hermite_peaks`): close enough
#: to reading every step for the error compared (tests/unit/test_numerics_study.py),
#: and far cheaper on long chains
LAMMPS_SAMPLE_EVERY = 10


def _lammps_point(case: Case, res: RunResult, ref: np.ndarray, ours: np.ndarray,
                  repeat: int, long_call: float) -> tuple[float, float, float]:
    """LAMMPS (:mod:`granular.numerics.lammps_chain`) on the case's chain at the step and
    step count of this solver's run ``res``.

    Returns its CPU [s] (one ``run`` command, set-up excluded, as
    ``benchmarks/bench_kernel.py`` times it; best of up to ``repeat`` calls while they
    take less than ``long_call``), its error (largest relative error of its observables
    against the reference values ``ref``, its peaks from its trajectory read every
    :data:`LAMMPS_SAMPLE_EVERY` steps) and the largest relative difference of its
    observables from this solver's ``ours``.
    """
    from granular.numerics import lammps_chain as L

    s = case.systems[0]
    best = math.inf
    for _ in range(max(1, repeat)):
        best = min(best, L.lammps_chain(s, _radius(s), res.dt, res.nsteps,
                                        sample=False)["cpu"])
        if best >= long_call:
            break
    tr = L.lammps_chain(s, _radius(s), res.dt, res.nsteps,
                        sample_every=LAMMPS_SAMPLE_EVERY)
    F, t = L.hermite_peaks(tr["t"], tr["u"], tr["v"], s, case.links)
    val = observables(case, F[None, :], t[None, :])
    return (best, float(np.max(np.abs(val / ref - 1.0))),
            float(np.max(np.abs(val / ours - 1.0))))


def _radius(s: System) -> float:
    """Sphere radius [m] of a touching sphere chain: half its centre spacing."""
    return float(0.5 * s.spacing[0])


def ratio_vs_n(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """The default's speed-up over scipy and LAMMPS at equal error, against chain length
    (with one OpenBLAS thread, :func:`one_blas_thread`; see :func:`_ratio_vs_n`)."""
    with one_blas_thread() as blas:
        ds = _ratio_vs_n(cfg, materials)
    ds.attrs["blas_threads"] = blas
    return ds


def _ratio_vs_n(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """The default's speed-up over scipy and LAMMPS at equal error, against chain length.

    The work-precision study's Hertz scene (``entry``, a plain scene) is scaled to each
    of ``counts`` particles (:func:`scaled_entry`). At each length:

    * the reference, DOP853 at ``reference.rtol``, checked against ``check_rtol``;
    * the default (the scene's numerics, checked, timed as the study times it): its
      error (largest over the observables) and CPU;
    * scipy's methods over their ``rtol`` sweeps (``scipy``), under the ``budget``
      (:class:`ScipySweep`); the best scipy point is the cheapest whose error is at
      most the default's;
    * LAMMPS, where it runs here, at the default's step and step count: the same
      scheme (velocity Verlet) on the same equations, so at equal step its error is
      the default's up to its round-off (it integrates absolute positions); its own
      error is measured from its trajectory to show it (``lammps_error``,
      ``lammps_difference``).

    Parameters
    ----------
    cfg : dict
        ``{entry, counts, scipy: {METHOD: {rtol: [...]}}, reference: {rtol,
        check_rtol, max_check}, repeat[, long_call, budget, lammps]}``; ``lammps``
        False skips LAMMPS.

    Returns
    -------
    Dataset
        Over ``count``: the default's error, step, steps and CPU, the best scipy
        point's CPU and the speed-ups; over ``point`` (every scipy point of every
        length): ``max_error``, ``work``, ``cpu_time`` and their ``status``.
    """
    from granular.numerics import lammps_chain as L

    counts = [int(n) for n in cfg["counts"]]
    ref_cfg = cfg["reference"]
    repeat = int(cfg.get("repeat", 1))
    long_call = float(cfg.get("long_call", LONG_CALL))
    budget = float(cfg["budget"]) if cfg.get("budget") is not None else math.inf
    lammps_reason = L.unavailable() if cfg.get("lammps", True) else "switched off"
    sweeps = _settings({"scipy": cfg.get("scipy") or {}})
    rows: list[dict] = []
    points: list[dict] = []
    results: list[RunResult] = []
    hashes: list[str] = []
    failed: list[str] = []
    over: list[str] = []
    for n in progress(counts, "numerics ratio_vs_n"):
        entry = scaled_entry(cfg["entry"], n)
        case = case_of(f"n{n}", entry, materials)
        rk, rt, _ = run_scipy(case, "DOP853", float(ref_cfg["rtol"]))
        ck, ct, _ = run_scipy(case, "DOP853", float(ref_cfg["check_rtol"]))
        ref = observables(case, rk, rt)
        check = float(np.max(np.abs(observables(case, ck, ct) / ref - 1.0)))
        if not check <= float(ref_cfg["max_check"]):
            raise SceneError(f"numerics.ratio_vs_n (N = {n})",
                             f"DOP853 at rtol {ref_cfg['rtol']:g} and {ref_cfg['check_rtol']:g}"
                             f" differ by {check:.2e}, above max_check "
                             f"{ref_cfg['max_check']:g}: tighten reference.rtol")
        # the default, warmed up on a short run first (numba's cache load)
        warm_kernel(case, case.numerics.order, case.numerics.safety)
        (pk, pt, res, dt), dcpu, _c = _cpu(lambda c=case: run_fixed(c, c.numerics,
                                                                      check=True),
                                           repeat, long_call)
        derr = float(np.max(np.abs(observables(case, pk, pt) / ref - 1.0)))
        results += res
        hashes.append(case.hash)
        sweep = ScipySweep(case, f"ratio_vs_n N = {n}", repeat, long_call, budget)
        for m, xs in sweeps:
            warm_scipy(case, m, xs[0])
        mine = [sweep.point(m, x) for m, xs in sweeps for x in xs]
        failed += [f"N = {n}: {t}" for t in sweep.failed]
        over += [f"N = {n}: {t}" for t in sweep.over]
        best = None
        for p in mine:
            p["count"] = n
            p["max_error"] = float(np.max(np.abs(p["value"] / ref - 1.0)))
            if p["status"] == "run" and p["max_error"] <= derr and (
                    best is None or p["cpu"] < best["cpu"]):
                best = p
        points += mine
        lam_cpu = lam_err = lam_diff = np.nan
        if lammps_reason is None:
            lam_cpu, lam_err, lam_diff = _lammps_point(
                case, res[0], ref, observables(case, pk, pt), repeat, long_call)
        rows.append({"count": n, "n_bodies": case.systems[0].n_bodies, "check": check,
                     "default_error": derr, "default_cpu": dcpu, "dt": dt,
                     "steps": res[0].nsteps,
                     "best": f"{best['method']} at rtol {best['setting']:g}" if best
                     else "none at the default's error",
                     "best_cpu": best["cpu"] if best else np.nan,
                     "best_error": best["max_error"] if best else np.nan,
                     "lammps_cpu": lam_cpu, "lammps_error": lam_err,
                     "lammps_diff": lam_diff})
    col = {k: np.array([r[k] for r in rows]) for k in rows[0]}
    lam = {"nondeterministic": "optional engine (LAMMPS, where installed)"}
    ds = xr.Dataset(
        {
            "n_bodies": ("count", col["n_bodies"].astype(np.int64), {"units": "1"}),
            "reference_check": ("count", col["check"],
                                {"units": "1", "long_name": "largest relative difference "
                                 f"of the reference from DOP853 at rtol "
                                 f"{ref_cfg['check_rtol']:g}"}),
            "default_error": ("count", col["default_error"],
                              {"units": "1", "long_name": "the default's largest relative "
                                                          "error over the observables"}),
            "default_dt": ("count", col["dt"], {"units": "s"}),
            "default_steps": ("count", col["steps"].astype(np.int64), {"units": "1"}),
            "default_cpu_time": ("count", col["default_cpu"],
                                 {"units": "s", "long_name": "CPU time of the default's "
                                  "checked run", **TIMING}),
            "best_scipy": ("count", col["best"].astype(str),
                           {"long_name": "the cheapest scipy point whose error is at most "
                                         "the default's", **TIMING}),
            "best_scipy_cpu_time": ("count", col["best_cpu"], {"units": "s", **TIMING}),
            "best_scipy_error": ("count", col["best_error"], {"units": "1", **TIMING}),
            "speedup_over_scipy": ("count", col["best_cpu"] / col["default_cpu"],
                                   {"units": "1", "long_name": "best scipy CPU over the "
                                    "default's at equal error", **TIMING}),
            "lammps_cpu_time": ("count", col["lammps_cpu"],
                                {"units": "s", "long_name": "LAMMPS at the default's step "
                                 "and step count: one run command, set-up excluded",
                                 **TIMING}),
            "speedup_over_lammps": ("count", col["lammps_cpu"] / col["default_cpu"],
                                    {"units": "1", **TIMING}),
            "lammps_error": ("count", col["lammps_error"],
                             {"units": "1", "long_name": "LAMMPS's largest relative error "
                              "over the observables (its trajectory read every "
                              f"{LAMMPS_SAMPLE_EVERY} steps)", **lam}),
            "lammps_difference": ("count", col["lammps_diff"],
                                  {"units": "1", "long_name": "largest relative difference "
                                   "of LAMMPS's observables from this solver's at the same "
                                   "step", **lam}),
            "max_error": ("point", np.array([p["max_error"] for p in points], dtype=float),
                          {"units": "1", "long_name": "largest relative error over the "
                                                      "observables"}),
            "work": ("point", np.array([p["work"] for p in points], dtype=float),
                     {"units": "1", "long_name": "right-hand-side calls"}),
            "cpu_time": ("point", np.array([p["cpu"] for p in points], dtype=float),
                         {"units": "s", **TIMING}),
        },
        coords={
            "count": ("count", np.array(counts, dtype=np.int64),
                      {"long_name": "particles N of the chain"}),
            "point_count": ("point", np.array([p["count"] for p in points], dtype=np.int64)),
            "method": ("point", np.array([p["method"] for p in points], dtype=str)),
            "setting": ("point", np.array([p["setting"] for p in points], dtype=float),
                        {"long_name": "rtol"}),
            "adaptive": ("point", np.ones(len(points), dtype=bool),
                         {"long_name": "the point's method chooses its own steps"}),
            "status": ("point", np.array([p["status"] for p in points], dtype=str)),
        },
    )
    ds.attrs.update(study_attrs(results, hashes, "numerics ratio_vs_n"))
    ds.attrs.update({
        "scene": "ratio_vs_n", "model": scaled_entry(cfg["entry"], counts[0])["model"],
        "default_safety": results[0].numerics.safety,
        "default_order": results[0].numerics.order,
        "reference_method": f"DOP853 at rtol {float(ref_cfg['rtol']):g}",
        "reference_max_check": float(ref_cfg["max_check"]),
        "lammps": "ran" if lammps_reason is None else f"not run: {lammps_reason}",
        "failed_points": "; ".join(failed) or "none",
        "budget": budget if math.isfinite(budget) else "none",
        "budget_points": "; ".join(over) or "none",
    })
    return ds


__all__ += ["scaled_entry", "ratio_vs_n", "ScipySweep"]
