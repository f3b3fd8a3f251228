"""Chapter 5 (Zhang ch. 5, SPEC sec. 5): mass, modulus and thickness mismatch.

A chain is three parts of ten brass cylinders (launching, tuning, receiving), or five
(two layers: parts 2 and 4 tune), struck by a brass sphere, ending at a rigid wall.
The tuning part differs from brass by a mass ratio ``m1,3/m2`` (its density), a
modulus ratio ``E1,3/E2`` and, for hollow chains, a thickness ratio ``t1,3/t2``.

Contacts
--------
* Solid cylinders: Palmgren's line contact (Eqs. 16-17) with the pair's ``E*``; the
  wall: :func:`granular.laws.contact.palmgren_cylinder_flat`.
* Hollow cylinders (``t1,3 = 3.175 mm``, R/t = 3): the plane-strain FE curves of the
  ``contact_laws`` target for brass (``tubes_brass``), one per tuning R/t. A link's
  approach is the sum of its two cylinders' half compressions at the common force
  (:func:`granular.mechanics.calibrated.series_spec`), so the interfaces between a
  thick and a thin tube, or a stiff and a soft one, need no extra model. A softer
  tuning part scales its curve by ``E2/E_b`` (exact at equal Poisson ratio).
* **Two readings of the outer parts** of the thickness strategy and of Type II (a
  map's or case's ``outer``): ``tube`` (the text's ``t1,3 = 3.175 mm``, sec. 5.1.2:
  R/t = 3 tubes, the tuning part at ``t2 = t1,3 / ratio``) and ``solid`` (``t1,3 =
  R``, solid brass cylinders, the tuning part at ``R/t2 = ratio``): the text's Type II
  wave speeds (1245.2 and 1322.8 m/s, sec. 5.3.1) are those of a solid brass chain.
  In the solid reading the outer parts touch by Palmgren's law as the mass and
  modulus chains do, and the link between a solid and a hollow cylinder is the
  solid's Palmgren half approach in series with the tube's half compression (the
  ``series`` law, :func:`granular.mechanics.calibrated.series_law_spec`). For a
  ``solid`` map the ``r_over_t`` axis is the tuning part's R/t, which is the
  thickness ratio itself.
* The striker (sphere on the side of a cylinder): an elliptical Hertz contact, exact
  (:func:`granular.laws.contact.elliptical_hertz_coefficient`); the chain's study
  :func:`striker` gives alpha_c under the equivalent-radius Hertz law and a Palmgren
  line contact beside it. The ring bending of a hollow first particle under the
  sphere's point load is left out (its local contact is taken as a solid's).

The compression ratio
---------------------
``alpha_c = F3/F1`` (SPEC sec. 0): F1 is the force of contact 1 (between particles 1
and 2, the first two of the launching part), F3 of contact 21 (particles 21 and 22,
the first two of the receiving part); for two layers also F5 at contact 41, with
``alpha_c1 = F3/F1``, ``alpha_c2 = F5/F3`` and the total ``F5/F1``. Two readings of
"the force" are kept in every dataset:

* ``first`` (the one alpha_c uses): the maximum of the contact's first hump, the
  incident pulse (:func:`granular.measures.humps.first_hump`, samples above
  ``hump_threshold`` of the record's maximum, parabola-refined);
* ``max``: the largest force of the run at that contact (the kernel's maxima, exact to
  the integrator), which may be a reflection from an interface or the wall.

A member's run ends once the first hump of its last observed contact has closed; a
run cut too early is repeated with twice the time (so ``max`` covers at least that).

Maps run as batches (:func:`granular.numerics.batch.run_batch`): every member of a
chunk in one kernel call per step group; the pipeline splits each map into chunks, one
job each (``chunk``/``chunks`` in the config slice).

Every study function takes ``(cfg, materials=None, inputs=())``; ``inputs`` are the
calibration datasets (results/contact_laws/*.nc) the hollow chains read.
"""

from __future__ import annotations

import hashlib
import itertools
import logging
import math
import time
from dataclasses import dataclass

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials, resolve_material
from granular.base.version import __version__
from granular.core.results import RunResult
from granular.core.settings import Record
from granular.io.dataset import git_commit
from granular.laws import contact as C
from granular.measures import waves
from granular.measures.humps import first_hump, reading
from granular.measures.instrument import sensor_particle_force
from granular.mechanics.calibrated import series_law_spec, series_spec
from granular.numerics.batch import run_batch
from granular.numerics.integrate import run
from granular.scene import build_scene
from granular.studies.common import ChapterScene

__all__ = ["check_config", "Case", "Tubes", "case_scene", "measure_alpha", "sweep", "merge",
           "examples", "striker", "experiments", "STRIKER_LAWS", "map_cases"]

LOG = logging.getLogger("granular.progress")
STRIKER_LAWS = ("elliptical", "equivalent", "palmgren")
MODEL = "DEM, brass cylinders (Palmgren; hollow: plane-strain FE law)"


# ----------------------------------------------------------------------------- cases
@dataclass(frozen=True)
class Case:
    """One chain of a map.

    Attributes
    ----------
    layers : int
        1 (three parts) or 2 (five parts, parts 2 and 4 tune).
    mass, modulus : float
        ``m1,3/m2`` and ``E1,3/E2`` of the tuning parts (>= 0.01).
    r_over_t : float or None
        R/t of the tuning parts' tubes (None: solid chain). The thickness ratio
        ``t1,3/t2`` is ``r_over_t / (R/t1,3)``.
    outer : {"tube", "solid"}
        The outer parts of a hollow chain: tubes of ``t1,3`` (the chain's
        ``thickness``) or solid cylinders (``t1,3 = R``; then ``t1,3/t2 =
        r_over_t``).
    """

    layers: int = 1
    mass: float = 1.0
    modulus: float = 1.0
    r_over_t: float | None = None
    outer: str = "tube"


def _ratio(x, key: str, lo: float = 0.01, hi: float = 1.0e6) -> float:
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise SceneError(key, f"must be a number in [{lo:g}, {hi:g}], got {x!r}") from None
    if not lo <= v <= hi:
        raise SceneError(key, f"must be in [{lo:g}, {hi:g}], got {v:g}")
    return v


def map_cases(spec: dict, key: str) -> list[Case]:
    """The members of one map: the product of its axes.

    ``spec``: ``layers`` (1 or 2) and any of ``mass``, ``modulus``, ``r_over_t`` (lists;
    a missing axis is 1, or solid for ``r_over_t``), and ``outer`` (``tube``, the
    default, or ``solid``: see :class:`Case`).
    """
    layers = int(spec.get("layers", 1))
    if layers not in (1, 2):
        raise SceneError(f"{key}.layers", f"must be 1 or 2, got {layers}")
    outer = _outer(spec, key)
    axes = {}
    for name in ("mass", "modulus", "r_over_t"):
        vals = spec.get(name)
        if vals is None:
            axes[name] = [None] if name == "r_over_t" else [1.0]
            continue
        if not isinstance(vals, list) or not vals:
            raise SceneError(f"{key}.{name}", "must be a non-empty list")
        hi = 100.0 if name == "r_over_t" else 1.0e6
        lo = 1.0 if name == "r_over_t" else 0.01
        axes[name] = [_ratio(v, f"{key}.{name}[{i}]", lo, hi) for i, v in enumerate(vals)]
    return [Case(layers, m, e, rt, outer) for m, e, rt in
            itertools.product(axes["mass"], axes["modulus"], axes["r_over_t"])]


OUTER = ("tube", "solid")


def _outer(spec: dict, key: str) -> str:
    """The ``outer`` reading of a map or case spec (checked)."""
    outer = spec.get("outer", "tube")
    if outer not in OUTER:
        raise SceneError(f"{key}.outer", f"must be one of {list(OUTER)}, got {outer!r}")
    if outer == "solid" and spec.get("r_over_t") is None:
        raise SceneError(f"{key}.outer", "outer: solid needs a hollow tuning part "
                                         "(r_over_t)")
    return outer


def case_of(spec: dict, key: str) -> Case:
    """One case of the examples or striker studies from its spec."""
    return Case(int(spec.get("layers", 1)), float(spec.get("mass", 1.0)),
                float(spec.get("modulus", 1.0)),
                None if spec.get("r_over_t") is None else float(spec["r_over_t"]),
                _outer(spec, key))


def _rts(spec: dict) -> list[float]:
    v = spec.get("r_over_t")
    return [] if v is None else ([float(x) for x in v] if isinstance(v, list) else [float(v)])


def check_config(cfg: dict, materials: dict[str, Material] | None = None,
                 config: dict | None = None) -> None:
    """Parse-time checks: every R/t is calibrated, chunks and probes fit their chains.

    Parameters
    ----------
    cfg : dict
        The ``ch5`` config slice.
    materials : dict, optional
        Material table (unused here).
    config : dict
        The whole workflow config: its ``contact_laws.families`` are the calibrations
        the rules read.

    Raises
    ------
    SceneError
        Naming the key and what is allowed.
    """
    families = (config or {}).get("contact_laws", {}).get("families", {})
    chain = cfg["chain"]
    R = 0.5 * float(chain["a"])
    rt1 = R / float(chain["thickness"])
    have: dict[str, list[float]] = {}
    for fam in families.values():
        if fam.get("kind") == "tube":
            have.setdefault(fam["material"], []).extend(float(x) for x in fam["r_over_t"])

    def calibrated(material: str, rt: float, key: str) -> None:
        if not any(abs(rt - h) <= 1e-9 * rt for h in have.get(material, [])):
            raise SceneError(key, f"R/t = {rt:g} of {material} is not calibrated; "
                                  f"config/contact_laws.yaml has "
                                  f"{sorted(have.get(material, []))}")

    brass = chain["material"]
    for name, spec in cfg["maps"].items():
        key = f"maps.{name}"
        cases = map_cases(spec, key)
        n = int(spec.get("chunks", chain["chunks"]))
        if not 1 <= n <= len(cases):
            raise SceneError(f"{key}.chunks", f"must be in [1, {len(cases)}] (the map's "
                                              f"members), got {n}")
        rts = _rts(spec)
        solid = _outer(spec, key) == "solid"
        for rt in rts + ([rt1] if rts and not solid else []):
            calibrated(brass, rt, f"{key}.r_over_t")
    part = int(chain["part"])
    for study in ("examples", "striker"):
        block = cfg.get(study, {})
        for name, spec in block.get("cases", {}).items():
            solid = _outer(spec, f"{study}.cases.{name}") == "solid"
            for rt in _rts(spec) + ([rt1] if _rts(spec) and not solid else []):
                calibrated(brass, rt, f"{study}.cases.{name}.r_over_t")
        for side, probes in block.get("speed_probes", {}).items():
            lo, hi = (1, part - 1) if side == "launching" else (2 * part + 1, 3 * part - 1)
            if len(probes) != 2 or not all(lo <= int(p) <= hi for p in probes) or \
                    probes[0] >= probes[1]:
                raise SceneError(f"{study}.speed_probes.{side}",
                                 f"must be two contacts i < j in [{lo}, {hi}] (inside "
                                 f"the {side} part), got {probes}")
    exp = cfg.get("experiments")
    if exp:
        t1 = float(exp["thickness"])
        for name, c in exp["configurations"].items():
            key = f"experiments.configurations.{name}"
            if len(c["counts"]) != 3 or min(int(x) for x in c["counts"]) < 2:
                raise SceneError(f"{key}.counts", "must be three part sizes >= 2")
            if c.get("hollow"):
                calibrated(c["launching"], round(R / t1, 6), key)
                calibrated(c["tuning"], round(R / t1 * float(c["thickness_ratio"]), 6), key)
                if "solid" in exp.get("outer", ["tube"]) and float(c["thickness_ratio"]) >= 1:
                    calibrated(c["tuning"], float(c["thickness_ratio"]), key)
        for k, o in enumerate(exp.get("outer", ["tube"])):
            if o not in OUTER:
                raise SceneError(f"experiments.outer[{k}]", f"must be one of {list(OUTER)}, "
                                                            f"got {o!r}")


# ----------------------------------------------------------------------------- laws
class Tubes:
    """The tube calibrations a study was given, by material name and R/t."""

    def __init__(self, inputs=()) -> None:
        self.sets = [xr.load_dataset(p) if not isinstance(p, xr.Dataset) else p
                     for p in inputs]

    def geometry(self, material: str, r_over_t: float) -> xr.Dataset:
        """One calibrated geometry; a clear error names what is calibrated."""
        have = []
        for ds in self.sets:
            if ds.attrs.get("material") != material or "r_over_t" not in ds:
                continue
            rt = np.asarray(ds.r_over_t.values, dtype=float)
            have += rt.tolist()
            k = np.flatnonzero(np.abs(rt - r_over_t) <= 1e-9 * r_over_t)
            if k.size:
                return ds.isel(geometry=int(k[0]))
        raise SceneError("ch5.r_over_t", f"R/t = {r_over_t:g} of {material} is not in the "
                                         f"tube calibrations given (calibrated: "
                                         f"{sorted(have)}); add it to "
                                         "config/contact_laws.yaml")


@dataclass
class Part:
    """One part of a chain: ``count`` equal particles."""

    count: int
    material: Material
    mass: float                # kg per particle
    thickness: float | None    # m (None: solid)
    tube: tuple[xr.Dataset, float] | None = None  # calibration geometry, force scale


def palmgren_half(material: Material, length: float) -> tuple[float, float]:
    """(k, n) of one solid cylinder's half approach in Palmgren's identical pair,
    ``delta/2 = (F / k)^(1/n)``: ``k = 2^n k_pair``, n = 10/9
    (:func:`granular.laws.contact.palmgren_cylinders`)."""
    law = C.palmgren_cylinders(material, material, length)
    return float(law.K) * 2.0 ** float(law.n), float(law.n)


def striker_law(variant: str, sphere: Material, r_sphere: float, part: Material,
                r_part: float, length: float) -> dict:
    """Scene law ``{k, n}`` of the sphere striker on the first cylinder."""
    if variant == "palmgren":
        law = C.palmgren_cylinders(sphere, part, length)
    elif variant in ("elliptical", "equivalent"):
        law = C.hertz_sphere_cylinder(sphere, r_sphere, part, r_part, model=variant)
    else:
        raise SceneError("ch5.striker.law", f"must be one of {list(STRIKER_LAWS)}, got "
                                            f"{variant!r}")
    return {"k": float(law.K), "n": float(law.n)}


def _mat(x: Material) -> dict:
    return {"E": float(x.E), "rho": float(x.rho), "nu": float(x.nu)}


def parts_scene(parts: list[Part], chain: dict, striker: dict, sphere: Material,
                duration: float, record: dict | None = None, friction: float | None = None,
                name: str = "ch5 chain") -> dict:
    """Scene mapping of a chain of parts with a sphere striker and a rigid wall."""
    a, length = float(chain["a"]), float(chain["length"])
    groups, contacts = [], []
    for p in parts:
        g = {"shape": "cylinder" if p.thickness is None else "hollow_cylinder",
             "material": _mat(p.material), "diameter": a, "length": length,
             "count": int(p.count), "mass": float(p.mass)}
        if p.thickness is not None:
            if p.tube is None:
                raise SceneError("ch5.parts", "a hollow part needs its tube calibration")
            g["thickness"] = float(p.thickness)
            g["contact"] = series_spec([p.tube, p.tube])
        groups.append(g)
    idx = 0
    for p, q in zip(parts[:-1], parts[1:], strict=True):
        idx += p.count
        if p.thickness is not None and q.thickness is not None:
            contacts.append({"index": idx, **series_spec([p.tube, q.tube])})
        elif p.thickness is not None or q.thickness is not None:
            # a solid against a tube: the solid's Palmgren half in series with the
            # tube's half compression at the common force
            solid, hollow = (q, p) if p.thickness is not None else (p, q)
            if hollow.tube is None:
                raise SceneError("ch5.parts", "a hollow part needs its tube calibration")
            contacts.append({"index": idx, **series_law_spec(
                curves=[hollow.tube], power=[palmgren_half(solid.material, length)])})
    end: dict = {"type": "wall", "material": "rigid"}
    if parts[-1].thickness is not None:
        end["contact"] = series_spec([parts[-1].tube])
    variant = striker.get("law", "elliptical")
    sc = {
        "name": name,
        "particles": groups,
        "striker": {"shape": "sphere", "material": _mat(sphere),
                    "diameter": float(striker["diameter"]),
                    "velocity": float(striker["velocity"]),
                    "contact": striker_law(variant, sphere, 0.5 * float(striker["diameter"]),
                                           parts[0].material, 0.5 * a, length)},
        "end": end,
        "duration": float(duration),
    }
    if contacts:
        sc["contacts"] = contacts
    if friction:
        sc["friction"] = {"coefficient": float(friction)}
    if record:
        sc["record"] = record
    return sc


def _table(materials: dict[str, Material] | None) -> dict[str, Material]:
    return load_materials() if materials is None else materials


def case_parts(case: Case, chain: dict, base: Material, tubes: Tubes) -> list[Part]:
    """The parts of a map member (SPEC sec. 5)."""
    a, length = float(chain["a"]), float(chain["length"])
    R = 0.5 * a
    n = int(chain["part"])
    tuned = Material("tuning", base.E / case.modulus, base.rho / case.mass, base.nu)
    if case.r_over_t is None:
        mb = base.rho * math.pi * R**2 * length
        brass = Part(n, base, mb, None)
        tune = Part(n, tuned, mb / case.mass, None)
    else:
        solid = case.outer == "solid"
        t1 = R if solid else float(chain["thickness"])
        rt1 = R / t1
        t2 = R / case.r_over_t
        mb = base.rho * math.pi * (R**2 - (R - t1) ** 2) * length
        m2 = mb / case.mass
        # the tuning part's density: its mass over its own volume (sec. 5.1.2 keeps
        # the masses equal in the thickness strategy, i.e. at mass ratio 1)
        rho2 = m2 / (math.pi * (R**2 - (R - t2) ** 2) * length)
        tuned = Material("tuning", base.E / case.modulus, rho2, base.nu)
        brass = (Part(n, base, mb, None) if solid else
                 Part(n, base, mb, t1, (tubes.geometry(base.name, rt1), 1.0)))
        tune = Part(n, tuned, m2, t2, (tubes.geometry(base.name, case.r_over_t),
                                        1.0 / case.modulus))
    return [brass, tune, brass] if case.layers == 1 else [brass, tune, brass, tune, brass]


def _observed(layers: int, part: int) -> tuple[int, ...]:
    """Contacts of F1, F3 (and F5): the first of the launching, middle and last parts."""
    return tuple(1 + 2 * k * part for k in range(layers + 1))


def case_scene(case: Case, cfg: dict, table: dict[str, Material], tubes: Tubes,
               duration: float, record: dict | None = None) -> dict:
    chain = cfg["chain"]
    base = resolve_material(chain["material"], "ch5.chain.material", table)
    parts = case_parts(case, chain, base, tubes)
    st = chain["striker"]
    sphere = resolve_material(st["material"], "ch5.chain.striker.material", table)
    return parts_scene(parts, chain, {**st, "law": cfg.get("striker_law", st.get("law",
                                                                          "elliptical"))},
                       sphere, duration, record,
                       name=f"ch5 layers={case.layers} m={case.mass:g} E={case.modulus:g} "
                            f"R/t={case.r_over_t}"
                            + (" outer=solid" if case.outer == "solid" else ""))


# ----------------------------------------------------------------------------- measures
class PulseCut(ValueError):
    """The first hump of an observed contact has not closed within the run."""


def measure_alpha(res: RunResult, observed: tuple[int, ...], threshold: float) -> dict:
    """First-hump and run maxima of the observed contacts, and the ratios.

    Returns ``first``, ``t_first``, ``max`` (arrays over ``observed``), and
    ``alpha_first`` / ``alpha_max``: consecutive ratios ``F_{k+1}/F_k`` then the total
    ``F_last/F_first`` (one ratio for a single layer); ``first_max`` and
    ``alpha_first_max`` the same with each hump's first local maximum (the other
    reading of the first peak, :mod:`granular.measures.humps`).
    """
    first, t_first, first_max = [], [], []
    pos = {int(k): j for j, k in enumerate(res.links)}
    for k in observed:
        y = res.contact_force[:, pos[k]]
        try:
            h = first_hump(res.time, y, threshold)
        except ValueError as exc:
            raise PulseCut(f"contact {k}: {exc}") from None
        if h.stop >= y.size:
            raise PulseCut(f"contact {k}: its first hump has not closed at the run's end")
        first.append(h.peak)
        t_first.append(h.t_peak)
        first_max.append(h.first_max)
    pk = {int(k): float(res.peak_force[j]) for j, k in enumerate(res.links)}
    mx = [pk[k] for k in observed]

    def ratios(F):
        r = [F[i + 1] / F[i] for i in range(len(F) - 1)]
        return r if len(F) == 2 else r + [F[-1] / F[0]]

    return {"first": first, "t_first": t_first, "max": mx, "first_max": first_max,
            "alpha_first": ratios(first), "alpha_max": ratios(mx),
            "alpha_first_max": ratios(first_max)}


# ----------------------------------------------------------------------------- sweeps
def _chunk(items: list, cfg: dict) -> tuple[list[int], int, int]:
    k, n = int(cfg.get("chunk", 0)), int(cfg.get("chunks", 1))
    if not 0 <= k < n:
        raise SceneError("ch5.chunk", f"must be in [0, {n - 1}], got {k}")
    return list(range(k, len(items), n)), k, n


def _run_members(scenes: list[dict], table, observed, threshold: float, interval: float,
                 label: str, max_doublings: int = 4, links="observed"
                 ) -> tuple[list[dict], list[RunResult], dict]:
    """Run scenes as batches; members whose pulse was cut rerun at twice the time.

    ``links``: the recorded contacts, ``"observed"`` (default) or a tuple, or None for
    all of them.
    """
    out: list[dict | None] = [None] * len(scenes)
    results: list[RunResult | None] = [None] * len(scenes)
    todo = list(range(len(scenes)))
    factor = np.ones(len(scenes))
    stats = {"batches": 0, "wall_time": 0.0, "step_overhead": [], "reruns": 0}
    t0 = time.perf_counter()
    rec = Record(links=observed if links == "observed" else links, bodies=(),
                 fields=("contact_force",), interval=interval)
    for attempt in range(max_doublings + 1):
        again = []
        # one batch per run length: members of one kernel call share its duration
        durs = {i: scenes[i]["duration"] * factor[i] for i in todo}
        for dur in sorted(set(durs.values())):
            part = [i for i in todo if durs[i] == dur]
            built = [build_scene({**scenes[i], "duration": dur}, table) for i in part]
            last = [0.0]
            n_part = len(part)

            def prog(done: int, total: int, _a=attempt, _last=last, _n=n_part) -> None:
                # one log line per 5 s of a chunk (and its end), never one per member
                now = time.perf_counter()
                if now - _last[0] < 5.0 and done < total:
                    return
                _last[0] = now
                el = now - t0
                eta = el / max(done, 1) * (total - done)
                LOG.info("%s: steps %d/%d (%.0f %%) of %d members, pass %d, elapsed "
                         "%.1f s, ETA of this batch %.1f s", label, done, total,
                         100.0 * done / max(total, 1), _n, _a + 1, el, eta)

            br = run_batch([b.system for b in built], dur, rec, built[0].numerics,
                           names=[scenes[i]["name"] for i in part], progress=prog)
            stats["batches"] += len(br.groups)
            stats["wall_time"] += br.wall_time
            stats["step_overhead"].append(br.step_overhead)
            for i, res in zip(part, br.members, strict=True):
                try:
                    out[i] = measure_alpha(res, observed, threshold)
                    results[i] = res
                except PulseCut:
                    again.append(i)
        LOG.info("%s: pass %d done, %d of %d members closed", label, attempt + 1,
                 len(todo) - len(again), len(todo))
        if not again:
            break
        todo = sorted(again)
        stats["reruns"] += len(again)
        factor[todo] *= 2.0
    else:
        raise SceneError("ch5.duration", f"{label}: the first hump of "
                                         f"{scenes[todo[0]]['name']} did not close within "
                                         f"{factor[todo[0]] / 2:g} x its first duration")
    return out, results, stats  # type: ignore[return-value]


def _length_factor(case: Case) -> float:
    """First guess of a member's run length over the uniform chain's, a power of 2.

    Long-wave estimate: a tuning part's transit time scales as its wave speed's
    inverse, ``sqrt(m2/k2) ~ sqrt((E1,3/E2) / (m1,3/m2))`` (solid; the tubes' ring
    law is left to the reruns), and the other parts keep the brass time. Powers of 2
    keep the number of distinct run lengths (one batch each) small; a guess too short
    is corrected by the reruns, one too long costs only time.
    """
    s = math.sqrt(case.modulus / case.mass)
    parts = 2 * case.layers + 1
    est = ((parts - case.layers) + case.layers * s) / parts
    return float(2.0 ** max(0, math.ceil(math.log2(est) - 1e-9)))


def _duration(cfg: dict, layers: int) -> float:
    d = float(cfg["chain"]["duration_per_part"]) * (2 * layers + 1)
    if not d > 0:
        raise SceneError("ch5.chain.duration_per_part", "must be > 0 (s)")
    return d


def numerics_scene(spec: dict, table: dict[str, Material], inputs=(),
                   key: str = "ch5_map") -> ChapterScene:
    """Members of a Chapter 5 map (solid chains) for the work-precision study, built as
    the map studies build them (:func:`case_scene`) and run as one batch over the
    longest member's first run length.

    Parameters
    ----------
    spec : dict
        ``{map: {layers, mass, modulus}, chain}``: ``chain`` the chapter's ``chain``
        block.
    table : dict
        Material table.
    inputs : unused
        The common signature of the chapters' scene functions.
    key : str
        Where the entry sits in the config (for messages).
    """
    cases = map_cases(spec["map"], f"{key}.map")
    if any(c.r_over_t is not None for c in cases):
        raise SceneError(f"{key}.map.r_over_t", "solid chains only here (the tubes' "
                                                "calibration is not an input of the "
                                                "numerics study)")
    cfg = {"chain": spec["chain"]}
    dur = max(_duration(cfg, c.layers) * _length_factor(c) for c in cases)
    scenes = [build_scene(case_scene(c, cfg, table, Tubes(), dur), table) for c in cases]
    h = hashlib.sha256("".join(sc.hash for sc in scenes).encode()).hexdigest()
    return ChapterScene([sc.system for sc in scenes], float(dur), scenes[0].numerics, h,
                        parameters={"mass": np.array([c.mass for c in cases]),
                                    "modulus": np.array([c.modulus for c in cases])})


def _attrs(title: str, cfg: dict, t0: float) -> dict:
    return {
        "title": f"granular ch5: {title}",
        "source": f"granular-chains {__version__}",
        "granular_version": __version__, "git_commit": git_commit(),
        "model": MODEL,
        "alpha_definition": "alpha_c = F3/F1: contact 21 over contact 1 (two layers: "
                            "alpha_c1 = F(21)/F(1), alpha_c2 = F(41)/F(21), total "
                            "F(41)/F(1)); 'first' = maximum of the contact's first hump "
                            "(incident pulse), 'max' = largest force of the run",
        "striker_law": cfg.get("striker_law", cfg["chain"]["striker"].get("law",
                                                                          "elliptical")),
        "wall_time": time.perf_counter() - t0,
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu), ch. 5",
        "Conventions": "CF-1.10",
    }


def sweep(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
          ) -> xr.Dataset:
    """One chunk of a map (Figs. 44(b)-46(b), 47, 48(b), 50-52): alpha_c per member.

    ``cfg``: ``chain`` (shared block), ``layers`` and the axes (:func:`map_cases`),
    ``chunk``/``chunks`` (this job's share: members ``chunk::chunks``), optional
    ``striker_law``. Dims ``member`` (global index in the map) and ``contact``
    (the observed ones), ``ratio``.
    """
    t0 = time.perf_counter()
    table = _table(materials)
    tubes = Tubes(inputs)
    cases = map_cases(cfg, "ch5.map")
    mine, k, n = _chunk(cases, cfg)
    if not mine:
        raise SceneError("ch5.chunks", f"chunk {k} of {n} holds no member of the "
                                       f"{len(cases)}-member map")
    layers = cases[0].layers
    part = int(cfg["chain"]["part"])
    observed = _observed(layers, part)
    dur = _duration(cfg, layers)
    scenes = [case_scene(cases[i], cfg, table, tubes, dur * _length_factor(cases[i]))
              for i in mine]
    label = f"ch5 {cfg.get('name', 'map')} chunk {k + 1}/{n}"
    LOG.info("%s: %d of %d members", label, len(mine), len(cases))
    meas, results, stats = _run_members(scenes, table, observed,
                                        float(cfg["chain"]["hump_threshold"]),
                                        float(cfg["chain"]["record_interval"]), label)
    ds = _members_dataset([cases[i] for i in mine], mine, meas, results, observed, cfg)
    ds.attrs.update(_attrs(f"map {cfg.get('name', '')}", cfg, t0))
    ds.attrs.update({"chunk": k, "chunks": n, "map_members": len(cases),
                     "kernel_wall_time": stats["wall_time"], "batches": stats["batches"],
                     "reruns": stats["reruns"],
                     "step_overhead": float(max(stats["step_overhead"])),
                     "n_runs": len(mine), **_checks(results)})
    for key in ("wall_time", "kernel_wall_time"):
        ds.attrs[key] = float(ds.attrs[key])
    return ds


def _checks(results: list[RunResult]) -> dict:
    return {"energy_error": float(max(r.energy_error for r in results)),
            "stability_margin": float(min(r.stability_margin for r in results)),
            "links_beyond_calibrated_range": int(sum(r.beyond_range.size for r in results))}


def _members_dataset(cases: list[Case], index: list[int], meas: list[dict],
                     results: list[RunResult], observed: tuple[int, ...], cfg: dict
                     ) -> xr.Dataset:
    layers = cases[0].layers
    ratio_names = ["alpha_c"] if layers == 1 else ["alpha_c1", "alpha_c2", "alpha_total"]
    rt1 = 0.5 * float(cfg["chain"]["a"]) / float(cfg["chain"]["thickness"])

    def arr(key):
        return np.array([m[key] for m in meas], dtype=float)

    m = ("member",)
    mc, mr = ("member", "contact"), ("member", "ratio")
    thick = np.array([np.nan if c.r_over_t is None else
                      c.r_over_t / (1.0 if c.outer == "solid" else rt1) for c in cases])
    ds = xr.Dataset(
        {
            "F_first": (mc, arr("first"), {"units": "N", "long_name":
                                           "maximum of the contact's first hump"}),
            "t_first": (mc, arr("t_first"), {"units": "s", "long_name":
                                             "time of that maximum"}),
            "F_max": (mc, arr("max"), {"units": "N", "long_name":
                                       "largest force of the run at the contact (not "
                                       "reproducible: late collisions amplify round-off)"}),
            "alpha_first": (mr, arr("alpha_first"), {"units": "1", "long_name":
                                                     "compression ratio of first humps"}),
            "alpha_max": (mr, arr("alpha_max"), {"units": "1", "long_name":
                                                 "compression ratio of run maxima (not "
                                                 "reproducible, as F_max)"}),
            "F_first_max": (mc, arr("first_max"), {"units": "N", "long_name":
                                                   "first local maximum of the contact's "
                                                   "first hump"}),
            "alpha_first_max": (mr, arr("alpha_first_max"),
                                {"units": "1", "long_name": "compression ratio of the first "
                                                            "humps' first local maxima"}),
            "energy_error": (m, [r.energy_error for r in results],
                             {"units": "1", "long_name": "relative energy error"}),
            "stability_margin": (m, [r.stability_margin for r in results],
                                 {"units": "1", "long_name": "dt_crit / dt"}),
            "duration": (m, [float(r.time[-1]) for r in results],
                         {"units": "s", "long_name": "simulated time of the member"}),
            "links_beyond_range": (m, [r.beyond_range.size for r in results],
                                   {"units": "1", "long_name":
                                    "links beyond their calibrated range"}),
        },
        coords={
            "member": ("member", np.asarray(index, dtype=np.int64)),
            "contact": ("contact", list(observed)),
            "ratio": ("ratio", ratio_names),
            "mass": (m, [c.mass for c in cases], {"units": "1", "long_name": "m1,3/m2"}),
            "modulus": (m, [c.modulus for c in cases], {"units": "1",
                                                        "long_name": "E1,3/E2"}),
            "r_over_t": (m, [np.nan if c.r_over_t is None else c.r_over_t for c in cases],
                         {"units": "1", "long_name": "R/t of the tuning part (NaN: solid)"}),
            "thickness": (m, thick, {"units": "1", "long_name": "t1,3/t2 (NaN: solid)"}),
        },
    )
    ds.attrs["layers"] = layers
    ds.attrs["outer"] = cases[0].outer
    return ds


def merge(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
          ) -> xr.Dataset:
    """Join a map's chunk datasets (``inputs``) in member order; check they are whole."""
    t0 = time.perf_counter()
    parts = [xr.load_dataset(p) for p in inputs]
    if not parts:
        raise SceneError("ch5.chunks", "no chunk datasets to merge")
    ds = xr.concat(parts, dim="member").sortby("member")
    total = int(parts[0].attrs["map_members"])
    got = ds.member.values
    if got.size != total or np.any(got != np.arange(total)):
        raise SceneError("ch5.chunks", f"the chunks hold members {got.tolist()[:10]}..., "
                                       f"not 0..{total - 1}")
    ds.attrs = {k: v for k, v in parts[0].attrs.items()
                if k not in ("chunk", "wall_time", "kernel_wall_time", "n_runs")}
    ds.attrs.update({
        "energy_error": float(max(p.attrs["energy_error"] for p in parts)),
        "stability_margin": float(min(p.attrs["stability_margin"] for p in parts)),
        "links_beyond_calibrated_range": int(sum(p.attrs["links_beyond_calibrated_range"]
                                                 for p in parts)),
        "reruns": int(sum(p.attrs["reruns"] for p in parts)),
        "kernel_wall_time": float(sum(p.attrs["kernel_wall_time"] for p in parts)),
        "chunk_wall_times": [float(p.attrs["wall_time"]) for p in parts],
        "n_runs": total, "wall_time": time.perf_counter() - t0,
    })
    return ds


# ----------------------------------------------------------------------------- examples
def _stack_records(results: list[RunResult]) -> tuple[np.ndarray, np.ndarray]:
    """Sample times (C, S) and contact forces (C, S, L) of several runs, NaN-padded to
    the longest record and the most links."""
    S = max(r.time.size for r in results)
    L = max(r.contact_force.shape[1] for r in results)
    F = np.full((len(results), S, L), np.nan)
    T = np.full((len(results), S), np.nan)
    for i, r in enumerate(results):
        F[i, : r.time.size, : r.contact_force.shape[1]] = r.contact_force
        T[i, : r.time.size] = r.time
    return T, F


def _speed(t: np.ndarray, F: np.ndarray, links: np.ndarray, probes, a: float,
           thr: float, which: str = "hump_max") -> float:
    """Speed between the first-hump peaks of two contacts [m/s]; NaN (logged) where
    the second does not peak later (a part whose pulse breaks up: a precursor below
    the threshold at one probe, above it at the other)."""
    j = [int(np.flatnonzero(links == p)[0]) for p in probes]
    t1 = reading(first_hump(t, F[:, j[0]], thr), which)[0]
    t2 = reading(first_hump(t, F[:, j[1]], thr), which)[0]
    try:
        return waves.speed_from_peaks(t1, t2, (probes[1] - probes[0]) * a)
    except ValueError as exc:
        LOG.info("speed between contacts %s not defined: %s", list(probes), exc)
        return float("nan")


def speed_bound(res: RunResult, contacts: list[int], a: float) -> tuple[float, float]:
    """The fastest wave a part of equal particles can carry at the run's forces, and
    the largest force it met [N].

    Over the part's internal contacts (``contacts``, link k joins bodies k and k + 1)
    the largest tangent stiffness ``k_max`` of the link law up to the largest force the
    run put on them; a chain of masses m and springs of at most ``k_max`` carries no
    wave faster than its long-wave speed ``a sqrt(k_max / m)`` (the linear chain's
    fastest; a stiffening law's solitary wave runs slower than that at its peak).
    """
    s = res.system
    pos = {int(k): j for j, k in enumerate(res.links)}
    F_max = float(max(np.nanmax(res.contact_force[:, pos[k]]) for k in contacts))
    law = s.law(int(contacts[0]))
    d_top = law.overlap_for_force(F_max)
    d = np.linspace(0.0, d_top, 4001)
    F = np.array([law.force(x) for x in d])
    k_max = float(np.max(np.diff(F) / np.diff(d)))
    m = float(s.mass[int(contacts[0]) + 1])
    return a * math.sqrt(k_max / m), F_max


def examples(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
             ) -> xr.Dataset:
    """Force maps of single cases (Figs. 44(a), 45(a), 46(a), 48(a), 49(b-e)).

    Every contact is recorded; the wave speed in the launching and the receiving part
    comes from the first-hump maxima at two probes of each (``speed_probes``).
    """
    t0 = time.perf_counter()
    table = _table(materials)
    tubes = Tubes(inputs)
    part = int(cfg["chain"]["part"])
    a = float(cfg["chain"]["a"])
    thr = float(cfg["chain"]["hump_threshold"])
    interval = float(cfg["chain"]["record_interval"])
    names, rows, results = [], [], []
    for name, spec in cfg["cases"].items():
        case = case_of(spec, f"ch5.examples.cases.{name}")
        observed = _observed(case.layers, part)
        dur = float(spec.get("duration", _duration(cfg, case.layers)))
        N = part * (2 * case.layers + 1)
        (m,), (res,), _ = _run_members([case_scene(case, cfg, table, tubes, dur)], table,
                                       observed, thr, interval, f"ch5 example {name}",
                                       links=None)
        pl, pr = cfg["speed_probes"]["launching"], cfg["speed_probes"]["receiving"]
        pr = [p + (N - 3 * part) for p in pr]  # the last part's probes, any layers
        bl, fl = speed_bound(res, list(range(1, part)), a)
        br, fr = speed_bound(res, list(range(N - part + 1, N)), a)
        rows.append({**m, "v_launch": _speed(res.time, res.contact_force, res.links, pl, a,
                                             thr),
                     "v_receive": _speed(res.time, res.contact_force, res.links, pr, a,
                                         thr),
                     "v_launch_first_max": _speed(res.time, res.contact_force, res.links,
                                                  pl, a, thr, "first_max"),
                     "v_receive_first_max": _speed(res.time, res.contact_force, res.links,
                                                   pr, a, thr, "first_max"),
                     "v_bound_launch": bl, "v_bound_receive": br,
                     "F_max_launch": fl, "F_max_receive": fr,
                     "case": case})
        results.append(res)
        names.append(name)
    T, F = _stack_records(results)
    Lmax = F.shape[2]
    nr = max(len(r["alpha_first"]) for r in rows)

    def pad(x, size):
        return list(x) + [np.nan] * (size - len(x))

    c = ("case",)
    ds = xr.Dataset(
        {
            "time": (("case", "sample"), T, {"units": "s", "long_name": "sample time"}),
            "contact_force": (("case", "sample", "link"), F,
                              {"units": "N", "long_name": "contact force"}),
            "alpha_first": (("case", "ratio"), [pad(r["alpha_first"], nr) for r in rows],
                            {"units": "1", "long_name": "compression ratio, first humps"}),
            "alpha_max": (("case", "ratio"), [pad(r["alpha_max"], nr) for r in rows],
                          {"units": "1", "long_name": "compression ratio, run maxima"}),
            "alpha_first_max": (("case", "ratio"), [pad(r["alpha_first_max"], nr)
                                                    for r in rows],
                                {"units": "1", "long_name": "compression ratio, first local "
                                                            "maxima of the first humps"}),
            "v_launch": (c, [r["v_launch"] for r in rows],
                         {"units": "m s-1", "long_name": "wave speed in the launching part"}),
            "v_receive": (c, [r["v_receive"] for r in rows],
                          {"units": "m s-1", "long_name": "wave speed in the receiving part"}),
            "v_launch_first_max": (c, [r["v_launch_first_max"] for r in rows],
                                   {"units": "m s-1", "long_name": "the same from the first "
                                    "local maxima"}),
            "v_receive_first_max": (c, [r["v_receive_first_max"] for r in rows],
                                    {"units": "m s-1", "long_name": "the same from the first "
                                     "local maxima"}),
            "v_bound_launch": (c, [r["v_bound_launch"] for r in rows],
                               {"units": "m s-1", "long_name": "a sqrt(k_max/m) of the "
                                "launching part at the run's largest force in it"}),
            "v_bound_receive": (c, [r["v_bound_receive"] for r in rows],
                                {"units": "m s-1", "long_name": "the same, receiving part"}),
            "F_max_launch": (c, [r["F_max_launch"] for r in rows],
                             {"units": "N", "long_name": "largest force in the launching "
                                                         "part"}),
            "F_max_receive": (c, [r["F_max_receive"] for r in rows],
                              {"units": "N", "long_name": "largest force in the receiving "
                                                          "part"}),
            "energy_error": (c, [r.energy_error for r in results], {"units": "1"}),
            "stability_margin": (c, [r.stability_margin for r in results], {"units": "1"}),
        },
        coords={"case": names, "link": np.arange(Lmax), "ratio": np.arange(nr),
                "layers": (c, [r["case"].layers for r in rows]),
                "mass": (c, [r["case"].mass for r in rows]),
                "modulus": (c, [r["case"].modulus for r in rows]),
                "r_over_t": (c, [np.nan if r["case"].r_over_t is None else r["case"].r_over_t
                                 for r in rows]),
                "outer": (c, [r["case"].outer for r in rows])},
    )
    ds.attrs.update(_attrs("examples", cfg, t0))
    ds.attrs.update({"n_runs": len(rows), "part": part,
                     "speed_probes_launching": list(cfg["speed_probes"]["launching"]),
                     "speed_probes_receiving": list(cfg["speed_probes"]["receiving"]),
                     **_checks(results)})
    return ds


# ----------------------------------------------------------------------------- striker
def striker(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
            ) -> xr.Dataset:
    """alpha_c of the text's headline cases under each striker law (sensitivity table).

    ``cases``: name -> case spec (as :func:`examples`); ``laws``: striker variants.
    Also the launching and receiving wave speeds of each case.
    """
    t0 = time.perf_counter()
    table = _table(materials)
    tubes = Tubes(inputs)
    part = int(cfg["chain"]["part"])
    a = float(cfg["chain"]["a"])
    thr = float(cfg["chain"]["hump_threshold"])
    laws = list(cfg["laws"])
    for law in laws:
        if law not in STRIKER_LAWS:
            raise SceneError("ch5.striker.laws", f"must be in {list(STRIKER_LAWS)}, got "
                                                 f"{law!r}")
    names = list(cfg["cases"])
    alpha = np.full((len(names), len(laws)), np.nan)
    alpha_max = np.full_like(alpha, np.nan)
    alpha_fm = np.full_like(alpha, np.nan)
    F1 = np.full_like(alpha, np.nan)
    vl = np.full_like(alpha, np.nan)
    vr = np.full_like(alpha, np.nan)
    results = []
    for i, name in enumerate(names):
        spec = cfg["cases"][name]
        case = case_of(spec, f"ch5.striker.cases.{name}")
        N = part * (2 * case.layers + 1)
        observed = _observed(case.layers, part)
        pl = list(cfg["speed_probes"]["launching"])
        pr = [p + (N - 3 * part) for p in cfg["speed_probes"]["receiving"]]
        links = tuple(sorted(set(observed) | set(pl) | set(pr)))
        for j, law in enumerate(laws):
            (m,), (res,), _ = _run_members(
                [case_scene(case, {**cfg, "striker_law": law}, table, tubes,
                            _duration(cfg, case.layers))], table, observed, thr,
                float(cfg["chain"]["record_interval"]), f"ch5 striker {name} {law}",
                links=links)
            alpha[i, j] = m["alpha_first"][-1]
            alpha_max[i, j] = m["alpha_max"][-1]
            alpha_fm[i, j] = m["alpha_first_max"][-1]
            F1[i, j] = m["first"][0]
            vl[i, j] = _speed(res.time, res.contact_force, res.links, pl, a, thr)
            vr[i, j] = _speed(res.time, res.contact_force, res.links, pr, a, thr)
            results.append(res)
    d = ("case", "law")
    ds = xr.Dataset(
        {"alpha_c": (d, alpha, {"units": "1", "long_name": "alpha_c (total), first humps"}),
         "alpha_c_max": (d, alpha_max, {"units": "1", "long_name": "alpha_c, run maxima"}),
         "alpha_c_first_max": (d, alpha_fm, {"units": "1", "long_name": "alpha_c, first "
                                             "local maxima of the first humps"}),
         "F1": (d, F1, {"units": "N", "long_name": "first-hump maximum of contact 1"}),
         "v_launch": (d, vl, {"units": "m s-1"}), "v_receive": (d, vr, {"units": "m s-1"})},
        coords={"case": names, "law": laws,
                "mass": ("case", [float(cfg["cases"][n].get("mass", 1)) for n in names]),
                "modulus": ("case", [float(cfg["cases"][n].get("modulus", 1))
                                     for n in names]),
                "r_over_t": ("case", [float(cfg["cases"][n].get("r_over_t") or np.nan)
                                      for n in names])},
    )
    ds.attrs.update(_attrs("striker-law sensitivity", cfg, t0))
    ds.attrs.update({"n_runs": len(results), **_checks(results)})
    return ds


# ----------------------------------------------------------------------------- Table 10
def experiment_parts(c: dict, reading: str, outer: Material, inner: Material,
                     counts: list[int], R: float, length: float, t13: float,
                     tubes: Tubes) -> list[Part] | None:
    """The three parts of one experimental configuration (Table 9) in one reading of
    its outer parts (``tube``: t1,3 = ``t13``; ``solid``: t1,3 = R); None where the
    reading has no such chain (a tuning tube thicker than a solid cylinder)."""
    if not c.get("hollow"):
        m1 = outer.rho * math.pi * R**2 * length
        return [Part(counts[0], outer, m1, None),
                Part(counts[1], inner, inner.rho * math.pi * R**2 * length, None),
                Part(counts[2], outer, m1, None)]
    ratio = float(c["thickness_ratio"])
    t1 = R if reading == "solid" else t13
    t2 = t1 / ratio
    if t2 > R * (1 + 1e-12):
        return None
    m1 = outer.rho * math.pi * (R**2 - (R - t1) ** 2) * length
    m2 = m1 / float(c["mass_ratio"])
    pt = Part(counts[1], inner, m2, t2, (tubes.geometry(inner.name, round(R / t2, 6)), 1.0))
    if reading == "solid":
        return [Part(counts[0], outer, m1, None), pt, Part(counts[2], outer, m1, None)]
    po = Part(counts[0], outer, m1, t1, (tubes.geometry(outer.name, round(R / t1, 6)), 1.0))
    return [po, pt, Part(counts[2], outer, m1, t1, po.tube)]


def experiments(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
                ) -> xr.Dataset:
    """The five experimental configurations (Table 9, Fig. 43, Table 10).

    6 + 6 + 5 particles; a steel sphere at ``velocity``; guide friction ``f`` per
    configuration (Coulomb, ``f m g`` on each particle, as the scene format's
    friction); hollow configurations use the steel and aluminum tube calibrations and
    the table's mass ratio (particle masses from it, the geometry from the thickness
    ratio with t1,3 = ``thickness``). Observed: the film sensors' contacts, between
    particles 1-2 and 13-14 (sec. 5.1.4): contacts 1 and 13. Beside the contact force
    (what a film sensor between two particles reads) the sensor-particle force of
    particles 2 and 14, ``(F_left + F_right)/2`` (App. D), shows what an instrumented
    particle would have read instead.
    """
    t0 = time.perf_counter()
    table = _table(materials)
    tubes = Tubes(inputs)
    chain = cfg["chain"]
    a, length = float(chain["a"]), float(chain["length"])
    R = 0.5 * a
    thr = float(chain["hump_threshold"])
    st = cfg["striker"]
    sphere = resolve_material(st["material"], "ch5.experiments.striker.material", table)
    names, rows, results = [], [], []
    readings = list(cfg.get("outer", ["tube"]))
    extra = {o: [] for o in readings if o != "tube"}
    checked: list[RunResult] = []  # the other readings' runs (their checks only)
    for name, c in cfg["configurations"].items():
        key = f"ch5.experiments.configurations.{name}"
        outer = resolve_material(c["launching"], f"{key}.launching", table)
        inner = resolve_material(c["tuning"], f"{key}.tuning", table)
        counts = [int(x) for x in c["counts"]]
        sensors = [1, counts[0] + counts[1] + 1]  # contacts 1 and 13

        parts = experiment_parts(c, "tube", outer, inner, counts, R, length,
                                 float(cfg["thickness"]), tubes)
        sc = build_scene(parts_scene(parts, chain, st, sphere, float(cfg["duration"]),
                                     friction=float(c["friction"]),
                                     name=f"ch5 experiment {name}"), table)
        rec = Record(links=None, bodies=(), fields=("contact_force",),
                     interval=float(chain["record_interval"]))
        res = run(sc.system, sc.duration, rec, sc.numerics)
        m = measure_alpha(res, tuple(sensors), thr)
        # sensor particles 2 and 14: the mean of their two contacts
        pf = []
        for s_ in sensors:
            avg = sensor_particle_force(res.contact_force[:, s_], res.contact_force[:, s_ + 1])
            pf.append(first_hump(res.time, avg, thr).peak)
        po, pt = parts[0], parts[1]
        rows.append({**m, "particle_alpha": pf[1] / pf[0], "particle_first": pf,
                     "mass_ratio": po.mass / pt.mass, "modulus_ratio": outer.E / inner.E,
                     "thickness_ratio": 1.0 if po.thickness is None
                     else po.thickness / pt.thickness, "friction": float(c["friction"])})
        results.append(res)
        names.append(str(name))
        for o in extra:
            if not c.get("hollow"):
                extra[o].append((m["alpha_first"][0], m["alpha_first_max"][0], ""))
                continue
            op = experiment_parts(c, o, outer, inner, counts, R, length,
                                  float(cfg["thickness"]), tubes)
            if op is None:
                extra[o].append((float("nan"), float("nan"),
                                 f"t2 = t1,3/{float(c['thickness_ratio']):g} > R with "
                                 f"t1,3 = R: no such tube"))
                continue
            sco = build_scene(parts_scene(op, chain, st, sphere, float(cfg["duration"]),
                                          friction=float(c["friction"]),
                                          name=f"ch5 experiment {name} outer={o}"), table)
            ro = run(sco.system, sco.duration,
                     Record(links=tuple(sensors), bodies=(), fields=("contact_force",),
                            interval=float(chain["record_interval"])), sco.numerics)
            checked.append(ro)
            mo = measure_alpha(ro, tuple(sensors), thr)
            extra[o].append((mo["alpha_first"][0], mo["alpha_first_max"][0],
                             f"R/t2 = {float(c['thickness_ratio']):g}"))
    T, F = _stack_records(results)
    Lm = F.shape[2]
    c_ = ("configuration",)
    ds = xr.Dataset(
        {"time": (("configuration", "sample"), T, {"units": "s"}),
         "contact_force": (("configuration", "sample", "link"), F, {"units": "N"}),
         "alpha_c": (c_, [r["alpha_first"][0] for r in rows],
                     {"units": "1", "long_name": "F(13)/F(1), first humps (film sensors)"}),
         "alpha_c_max": (c_, [r["alpha_max"][0] for r in rows],
                         {"units": "1", "long_name": "F(13)/F(1), run maxima"}),
         "alpha_c_first_max": (c_, [r["alpha_first_max"][0] for r in rows],
                               {"units": "1", "long_name": "F(13)/F(1), first local maxima "
                                                           "of the first humps"}),
         "alpha_c_particle": (c_, [r["particle_alpha"] for r in rows],
                              {"units": "1", "long_name":
                               "ratio of sensor-particle forces, particles 14 and 2"}),
         "F_first": (("configuration", "sensor"), [r["first"] for r in rows],
                     {"units": "N"}),
         "mass_ratio": (c_, [r["mass_ratio"] for r in rows], {"units": "1"}),
         "modulus_ratio": (c_, [r["modulus_ratio"] for r in rows], {"units": "1"}),
         "thickness_ratio": (c_, [r["thickness_ratio"] for r in rows], {"units": "1"}),
         "friction": (c_, [r["friction"] for r in rows], {"units": "1"}),
         "energy_error": (c_, [r.energy_error for r in results], {"units": "1"}),
         "links_beyond_range": (c_, [r.beyond_range.size for r in results], {"units": "1"}),
         **{f"alpha_c_outer_{o}": (c_, [x[0] for x in v],
                                   {"units": "1", "long_name": f"F(13)/F(1), first humps, "
                                    f"outer parts {o} (t1,3 = R)"}) for o, v in extra.items()},
         **{f"alpha_c_outer_{o}_first_max": (c_, [x[1] for x in v], {"units": "1"})
            for o, v in extra.items()},
         **{f"alpha_c_outer_{o}_note": (c_, [x[2] for x in v]) for o, v in extra.items()}},
        coords={"configuration": names, "link": np.arange(Lm), "sensor": [1, 2]},
    )
    ds.attrs.update(_attrs("experimental configurations (Table 9)", {**cfg, "chain": {
        **chain, "striker": st}}, t0))
    ds.attrs.update({"n_runs": len(rows) + len(checked), **_checks(results + checked)})
    return ds
