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

import copy
import hashlib
import math
import re
import time
from collections.abc import Callable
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
from granular.studies.common import ChapterScene

__all__ = ["Case", "case_of", "filled_entry", "CHAPTER_BLOCKS", "set_key", "observables",
           "work_precision", "fit_order", "FIXED_STEP", "SCIPY_METHODS"]

#: the block each form takes from its own chapter's config: the scene is the chapter's
#: model, and editing that block reruns the scene (the workflow fills it in)
CHAPTER_BLOCKS = {"hollow": ("ch4_hc", "chain"), "kirigami": ("ch4_kirigami", "model"),
                  "ch5_map": ("ch5", "chain")}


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

#: attribute that marks a variable as a measurement of the machine (not gated)
TIMING = {"nondeterministic": "timing"}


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


#: a point whose first call takes longer than this [s] is not repeated (its timing
#: noise is small against its length)
LONG_CALL = 1.0


def _cpu(f: Callable[[], object], repeat: int) -> tuple[object, float]:
    """Result of ``f()`` and its best process time over ``repeat`` calls [s] (one call
    if it takes longer than :data:`LONG_CALL`)."""
    best = math.inf
    out = None
    for _ in range(max(1, repeat)):
        t0 = time.process_time()
        out = f()
        best = min(best, time.process_time() - t0)
        if best > LONG_CALL:
            break
    return out, best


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
def _sweep_numerics(order: int, safety: float) -> Numerics:
    # no checks, no refinement: the sweep measures the error of the step it was given
    return Numerics(safety=float(safety), order=order, energy_tolerance=1.0,
                    min_stability_margin=1.0, refinements=0, energy_samples=200)


def work_precision(cfg: dict, materials: dict[str, Material] | None = None,
                   inputs: tuple | list = ()) -> xr.Dataset:
    """Run one scene of the study by every method and store errors against CPU time.

    Parameters
    ----------
    cfg : dict
        ``{name, entry, methods, reference, repeat, targets}``: ``entry`` one item of
        ``numerics.scenes``; ``methods`` ``{verlet: {safety: [...]}, yoshida4: {safety:
        [...]}, scipy: {METHOD: {rtol: [...]}}}``; ``reference`` ``{rtol, check_rtol,
        max_check}`` (and ``verlet_safety``, ``verlet_check_safety`` for scenes with
        state-carrying links); ``repeat`` timings per point (best kept).
    inputs : sequence of str
        Datasets the scene builds on (the rule's inputs).

    Returns
    -------
    Dataset
        Over ``point`` (one run of one method at one setting): ``value``, ``error``
        (point, observable), ``max_error``, ``cpu_time`` [s], ``dt`` [s] (fixed-step),
        ``rtol`` (scipy), ``work`` (steps or right-hand-side calls); the reference and its
        check; the default run (``default_*``); fitted orders of the fixed-step methods
        (``order``).
    """
    name = str(cfg["name"])
    case = case_of(name, cfg["entry"], materials, inputs)
    methods = cfg["methods"]
    ref_cfg = cfg["reference"]
    repeat = int(cfg.get("repeat", 1))
    names = observable_names(case)
    # state-carrying links (plastic hinges): no scipy (run_reference refuses them) and no
    # order-4 composition (refused for dissipative systems); Verlet is the reference
    stateful = any(s.stateful for s in case.systems)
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
        ck, ct, _ = run_scipy(case, "DOP853", float(ref_cfg["check_rtol"]), per_member=True)
        ref_name = f"DOP853 at rtol {float(ref_cfg['rtol']):g}" + (
            ", each member on its own" if case.batch else "")
        check_name = f"rtol {float(ref_cfg['check_rtol']):g}"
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

    points: list[dict] = []
    jobs: list[tuple[str, float]] = []
    for meth in FIXED_STEP:
        jobs += [(meth, float(x)) for x in methods.get(meth, {}).get("safety", [])]
    for meth, spec in (methods.get("scipy") or {}).items():
        if meth not in SCIPY_METHODS:
            raise SceneError(f"numerics.methods.scipy.{meth}",
                             f"must be one of {', '.join(SCIPY_METHODS)}")
        jobs += [(meth, float(x)) for x in spec["rtol"]]
    # warm up every method once, untimed, at its cheapest setting (numba's cache load
    # and specializations; scipy's first calls)
    warm: set[str] = set()
    for meth, _x in jobs:
        if meth in warm:
            continue
        warm.add(meth)
        if meth in FIXED_STEP:
            xs = [v for m, v in jobs if m == meth]
            run_fixed(case, _sweep_numerics(FIXED_STEP[meth], min(xs)))
        else:
            try:
                run_scipy(case, meth, max(v for m, v in jobs if m == meth))
            except SolveIvpFailed:
                pass  # recorded below, at its own point
    run_fixed(case, case.numerics, check=True)
    failed: list[str] = []
    for meth, x in progress(jobs, f"numerics {name}"):
        if meth in FIXED_STEP:
            num = _sweep_numerics(FIXED_STEP[meth], x)
            (pk, pt, res, dt), cpu = _cpu(lambda num=num: run_fixed(case, num), repeat)
            val = observables(case, pk, pt)
            points.append({"method": meth, "setting": x, "dt": dt, "rtol": np.nan,
                           "work": float(res[0].nsteps), "value": val, "cpu": cpu,
                           "energy_error": max(r.energy_error for r in res)})
        else:
            try:
                (pk, pt, nfev), cpu = _cpu(lambda m=meth, x=x: run_scipy(case, m, x),
                                           repeat)
            except SolveIvpFailed as exc:
                # a point scipy itself cannot finish: no numbers for it (NaN, drawn
                # as a gap), the reason in the dataset and the job's log
                failed.append(str(exc))
                LOGGER.warning("numerics %s: %s", name, exc)
                points.append({"method": meth, "setting": x, "dt": np.nan, "rtol": x,
                               "work": np.nan, "value": np.full(len(names), np.nan),
                               "cpu": np.nan, "energy_error": np.nan})
                continue
            val = observables(case, pk, pt)
            points.append({"method": meth, "setting": x, "dt": np.nan, "rtol": x,
                           "work": float(nfev), "value": val, "cpu": cpu,
                           "energy_error": np.nan})
    # the chapter's default (checked, as the production runs are)
    (dk, dtt, dres, ddt), dcpu = _cpu(lambda: run_fixed(case, case.numerics, check=True),
                                      repeat)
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
    ds = xr.Dataset(
        {
            "value": (("point", "observable"), value,
                      {"long_name": "observable of each run (units: observable_units)"}),
            "error": (("point", "observable"), error,
                      {"units": "1", "long_name": "relative error against the reference"}),
            "max_error": (("point",), maxerr,
                          {"units": "1", "long_name": "largest relative error over the "
                                                      "observables"}),
            "cpu_time": (("point",), np.array([p["cpu"] for p in points]),
                         {"units": "s", "long_name": "CPU (process) time of the whole call, "
                                                     f"best of {repeat}", **TIMING}),
            "dt": (("point",), dt_arr, {"units": "s", "long_name": "time step (fixed-step)"}),
            "work": (("point",), np.array([p["work"] for p in points]),
                     {"units": "1", "long_name": "steps (fixed-step) or right-hand-side "
                                                 "calls (scipy)"}),
            "run_energy_error": (("point",), np.array([p["energy_error"] for p in points]),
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
            "default_cpu_time": ((), float(dcpu), {"units": "s", **TIMING}),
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
            "observable": names,
            "observable_units": (("observable",), obs_units),
            "fixed_method": fixed,
        },
    )
    ds.attrs.update(study_attrs(dres, [case.hash], f"numerics {name}"))
    ds.attrs.update({
        "scene": name, "model": case.model, "duration": case.duration,
        "default_safety": case.numerics.safety, "default_order": case.numerics.order,
        "n_members": len(case.systems), "n_bodies": int(sum(s.n_bodies for s in case.systems)),
        "reference_rtol": float(ref_cfg["rtol"]) if not stateful else np.nan,
        "reference_method": ref_name,
        # the bound the reference was accepted under: every relative error above is
        # known to within it
        "reference_max_check": float(ref_cfg["max_check"]),
        "n_runs": P + 3,
        "note": "energy_error and stability_margin are the default run's (the sweep runs "
                "are unchecked by design)",
        "failed_points": "; ".join(failed) or "none",
    })
    return ds


def default_case_runs(case: Case) -> list[RunResult]:
    """The default run of a case (for tests)."""
    return run_fixed(case, case.numerics, check=True)[2]


__all__ += ["observable_names", "observable_units", "run_fixed", "run_scipy",
            "default_case_runs"]
