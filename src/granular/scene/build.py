"""Scene files: a YAML description of a chain, validated into a :class:`System`.

A scene is a mapping (from a YAML file, or a slice of the pipeline's config). Every
entry is checked; the first problem raises :class:`~granular.core.errors.SceneError` naming
its key and the allowed range. The format is documented in the README ("Scene files").

Body and contact numbering
--------------------------
Body 0 is the striker (or piston), bodies 1..N the chain particles in order, body N+1
the wall when ``end.type`` is ``wall``. Contact k joins bodies k and k+1: contact 0 is
striker-particle 1, contact N is particle N-wall.
"""

from __future__ import annotations

import copy
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from granular.core.errors import SceneError
from granular.core.materials import Material, load_materials, resolve_material
from granular.core.system import System
from granular.laws import contact as C
from granular.numerics.integrate import Numerics, Record

__all__ = ["Scene", "build_scene", "load_scene", "scene_hash", "SCENE_KEYS"]

SHAPES = ("sphere", "cylinder", "hollow_cylinder")
SERIES = ("contact_force", "velocity", "displacement")

SCENE_KEYS = {
    "name", "description", "particles", "striker", "piston", "end", "precompression",
    "gaps", "contacts", "friction", "gravity", "damping", "duration", "record", "numerics",
}
MAX_PARTICLES = 1_000_000  # scene building keeps one Python object per particle
GROUP_KEYS = {"shape", "material", "diameter", "count", "length", "thickness", "contact",
              "mass"}
STRIKER_KEYS = {"shape", "material", "diameter", "length", "mass", "velocity", "contact"}


# ----------------------------------------------------------------------------- checks
def _num(x: Any, key: str, what: str) -> float:
    """A finite float; accepts numeric strings such as YAML's '1e-3'."""
    if isinstance(x, bool):
        raise SceneError(key, f"must be {what}, got {x!r}")
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise SceneError(key, f"must be {what}, got {x!r}") from None
    if not math.isfinite(v):
        raise SceneError(key, f"must be {what}, got {x!r}")
    return v


def _pos(x: Any, key: str, unit: str) -> float:
    v = _num(x, key, f"a finite number > 0 ({unit})")
    if v <= 0:
        raise SceneError(key, f"must be > 0 ({unit}), got {x!r}")
    return v


def _nonneg(x: Any, key: str, unit: str) -> float:
    v = _num(x, key, f"a finite number >= 0 ({unit})")
    if v < 0:
        raise SceneError(key, f"must be >= 0 ({unit}), got {x!r}")
    return v


def _range(x: Any, key: str, lo: float, hi: float, unit: str, lo_open: bool = False,
           hi_open: bool = False) -> float:
    lb = "(" if lo_open else "["
    rb = ")" if hi_open else "]"
    v = _num(x, key, f"a number in {lb}{lo}, {hi}{rb} ({unit})")
    if (v < lo or v > hi) or (lo_open and v == lo) or (hi_open and v == hi):
        raise SceneError(key, f"must be in {lb}{lo}, {hi}{rb} ({unit}), got {x!r}")
    return v


def _int(x: Any, key: str, lo: int, hi: int | None = None) -> int:
    if isinstance(x, bool) or not isinstance(x, (int, np.integer)):
        if isinstance(x, float) and x.is_integer():
            x = int(x)
        else:
            rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
            raise SceneError(key, f"must be an integer {rng}, got {x!r}")
    x = int(x)
    if x < lo or (hi is not None and x > hi):
        rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise SceneError(key, f"must be an integer {rng}, got {x!r}")
    return x


def _mapping(x: Any, key: str, allowed: set[str]) -> dict:
    if not isinstance(x, dict):
        raise SceneError(key, f"must be a mapping with keys from {sorted(allowed)}")
    unknown = sorted(set(x) - allowed)
    if unknown:
        raise SceneError(f"{key}.{unknown[0]}" if key else unknown[0],
                         f"unknown key; allowed: {sorted(allowed)}")
    return x


def _req(d: dict, k: str, key: str, what: str) -> Any:
    if k not in d or d[k] is None:
        raise SceneError(f"{key}.{k}" if key else k, f"required ({what})")
    return d[k]


# ----------------------------------------------------------------------------- scene
@dataclass
class Body:
    """One particle as the scene describes it (for laws and datasets)."""

    label: str
    shape: str
    material: Material | None
    diameter: float
    length: float
    mass: float
    group: int
    contact: C.ContactLaw | None = None


@dataclass
class Scene:
    """A validated scene.

    Attributes
    ----------
    name : str
    system : System
    duration : float
        Simulated time [s].
    record : Record
    numerics : Numerics
    spacing : float
        Centre distance a [m] of the first chain group (for wave measures).
    n_particles : int
        Chain particles N (striker and wall excluded).
    spec : dict
        The scene as given.
    hash : str
        :func:`scene_hash` of the run the scene builds.
    """

    name: str
    system: System
    duration: float
    record: Record
    numerics: Numerics
    spacing: float
    n_particles: int
    spec: dict
    hash: str
    bodies: list[Body] = field(default_factory=list)


def _shape(x: Any, key: str, allowed: tuple[str, ...]) -> str:
    if x not in allowed:
        raise SceneError(key, f"must be one of {list(allowed)}, got {x!r}")
    return str(x)


def _override(spec: Any, key: str) -> C.ContactLaw:
    d = _mapping(spec, key, {"k", "n"})
    k = _pos(_req(d, "k", key, "N/m^n, > 0"), f"{key}.k", "N/m^n")
    n = _range(_req(d, "n", key, "exponent in (0, 10]"), f"{key}.n", 0.0, 10.0, "-",
               lo_open=True)
    return C.power_law(k, n, "power law (scene)")


MASS_RANGE = (1e-30, 1e9)  # kg: nanoparticles to bridge piers; outside, 1/m misbehaves


def _mass(m: Any, key: str, given: bool) -> float:
    """Check a body mass [kg] (given, or computed from the key's size) for range."""
    lo, hi = MASS_RANGE
    if given:
        return _range(m, key, lo, hi, "kg")
    if not (math.isfinite(m) and lo <= m <= hi):
        raise SceneError(key, f"gives a particle mass of {m:.3g} kg, outside [{lo}, {hi}] kg")
    return float(m)


def _body_mass(shape: str, mat: Material, d: float, length: float, t: float | None) -> float:
    if shape == "sphere":
        return mat.rho * math.pi * d**3 / 6.0
    if shape == "cylinder":
        return mat.rho * math.pi * d**2 / 4.0 * length
    r = d / 2.0
    return mat.rho * math.pi * (r**2 - (r - t) ** 2) * length


def _auto_law(a: Body, b: Body | None, wall: Material | None, key: str) -> C.ContactLaw:
    """Contact law between body a and body b (b None: the wall) from their shapes.

    A group's ``contact`` override holds between two particles of that group only;
    links to other bodies take their law from the shapes, or from an explicit
    override (``striker.contact``, ``end.contact``, ``contacts``), which the caller
    applies before this.
    """
    if b is not None and a.contact is not None and a.group == b.group:
        return a.contact
    for body in (a, b):
        if body is not None and body.shape == "hollow_cylinder":
            raise SceneError(key, "a contact of a hollow_cylinder with another body needs "
                                  "an explicit law {k: N/m^n > 0, n: in (0, 10]}")
    if b is None:
        if a.shape == "sphere":
            return C.hertz_sphere_flat(a.material, a.diameter / 2, wall)
        return C.palmgren_cylinder_flat(a.material, wall, a.length)
    if a.shape == "sphere" and b.shape == "sphere":
        return C.hertz_sphere_sphere(a.material, a.diameter / 2, b.material, b.diameter / 2)
    if a.shape == "sphere":
        return C.hertz_sphere_cylinder(a.material, a.diameter / 2, b.material, b.diameter / 2)
    if b.shape == "sphere":
        return C.hertz_sphere_cylinder(b.material, b.diameter / 2, a.material, a.diameter / 2)
    return C.palmgren_cylinders(a.material, b.material, min(a.length, b.length))


def build_scene(raw: dict, materials: dict[str, Material] | None = None) -> Scene:
    """Validate a scene mapping and build its :class:`System`.

    Parameters
    ----------
    raw : dict
        The scene (see README, "Scene files").
    materials : dict, optional
        Material table; defaults to ``config/materials.yaml``.

    Raises
    ------
    SceneError
        The first invalid entry, with its key and allowed range.
    """
    if not isinstance(raw, dict):
        raise SceneError("scene", "must be a mapping")
    raw = copy.deepcopy(raw)
    _mapping(raw, "", SCENE_KEYS)
    table = load_materials() if materials is None else materials
    name = str(raw.get("name", "scene"))

    # --- chain particles
    groups = _req(raw, "particles", "", "a list of particle groups")
    if not isinstance(groups, list) or not groups:
        raise SceneError("particles", "must be a non-empty list of particle groups")
    bodies: list[Body] = []
    for gi, g in enumerate(groups):
        key = f"particles[{gi}]"
        _mapping(g, key, GROUP_KEYS)
        shape = _shape(_req(g, "shape", key, f"one of {list(SHAPES)}"), f"{key}.shape", SHAPES)
        mat = resolve_material(_req(g, "material", key, "a material name or {E, rho, nu}"),
                               f"{key}.material", table)
        d = _range(_req(g, "diameter", key, "m, in (0, 100]"), f"{key}.diameter", 0.0, 100.0,
                   "m", lo_open=True)
        count = _int(_req(g, "count", key, "integer >= 1"), f"{key}.count", 1, MAX_PARTICLES)
        if len(bodies) + count > MAX_PARTICLES:
            raise SceneError(f"{key}.count", f"the chain would hold {len(bodies) + count} "
                                             f"particles; at most {MAX_PARTICLES}")
        length = d
        if shape == "sphere":
            for k in ("length", "thickness"):
                if k in g:
                    raise SceneError(f"{key}.{k}", "not used by a sphere; remove it")
        else:
            length = _range(g.get("length", d), f"{key}.length", 0.0, 100.0, "m",
                            lo_open=True)
        t = None
        if shape == "hollow_cylinder":
            t = _range(_req(g, "thickness", key, "m, in (0, diameter/2]"), f"{key}.thickness",
                       0.0, d / 2, "m", lo_open=True)
        elif "thickness" in g:
            raise SceneError(f"{key}.thickness", f"only a hollow_cylinder has one, not a {shape}")
        law = _override(g["contact"], f"{key}.contact") if "contact" in g else None
        # an explicit mass (composite or instrumented particles) overrides rho x volume
        m = _mass(g["mass"] if "mass" in g else _body_mass(shape, mat, d, length, t),
                  f"{key}.mass" if "mass" in g else f"{key}.diameter", "mass" in g)
        for _ in range(count):
            bodies.append(Body(f"p{len(bodies) + 1}", shape, mat, d, length, m, gi, law))
    N = len(bodies)

    # --- loading: striker or piston
    has_s, has_p = "striker" in raw, "piston" in raw
    if has_s == has_p:
        raise SceneError("striker", "give exactly one of striker (an impactor) or piston "
                                    "(a boundary driven at constant velocity)")
    if has_s:
        sk = "striker"
        s = _mapping(raw["striker"], sk, STRIKER_KEYS)
        vel = _num(_req(s, "velocity", sk, "m/s, finite, != 0"), f"{sk}.velocity",
                   "a finite number != 0 (m/s)")
        if vel == 0.0:
            raise SceneError(f"{sk}.velocity", "must be != 0 (m/s), got 0")
        shape = _shape(s.get("shape", "sphere"), f"{sk}.shape", ("sphere", "cylinder"))
        mat = resolve_material(_req(s, "material", sk, "a material name or {E, rho, nu}"),
                               f"{sk}.material", table)
        d = _range(_req(s, "diameter", sk, "m, in (0, 100]"), f"{sk}.diameter", 0.0, 100.0,
                   "m", lo_open=True)
        length = _pos(s.get("length", d), f"{sk}.length", "m") if shape != "sphere" else d
        m = _mass(s["mass"] if "mass" in s else _body_mass(shape, mat, d, length, None),
                  f"{sk}.mass" if "mass" in s else f"{sk}.diameter", "mass" in s)
        law = _override(s["contact"], f"{sk}.contact") if "contact" in s else None
        head = Body("striker", shape, mat, d, length, m, -1, law)
        head_law = law
        head_v = vel
        head_mass = m
    else:
        sk = "piston"
        p = _mapping(raw["piston"], sk, {"velocity"})
        head_v = _num(_req(p, "velocity", sk, "m/s, finite, != 0"), f"{sk}.velocity",
                      "a finite number != 0 (m/s)")
        if head_v == 0.0:
            raise SceneError(f"{sk}.velocity", "must be != 0 (m/s), got 0")
        # the piston presses on particle 1 like one more particle of the first group
        b0 = bodies[0]
        head = Body("piston", b0.shape, b0.material, b0.diameter, b0.length, math.inf,
                    b0.group, b0.contact)
        head_law = None
        head_mass = math.inf

    # --- far end
    end = _mapping(raw.get("end", {"type": "free"}), "end", {"type", "material", "contact"})
    etype = _shape(end.get("type", "free"), "end.type", ("free", "wall"))
    wall_mat: Material | None = None
    wall_law = None
    if etype == "wall":
        wm = end.get("material", "rigid")
        wall_mat = None if wm == "rigid" else resolve_material(wm, "end.material", table)
        if "contact" in end:
            wall_law = _override(end["contact"], "end.contact")
    else:
        for k in ("material", "contact"):
            if k in end:
                raise SceneError(f"end.{k}", "only a wall has one")

    # --- explicit laws per contact (striker = 0, wall = last)
    L = N + (1 if etype == "wall" else 0)
    forced: dict[int, C.ContactLaw] = {}
    if "contacts" in raw:
        if not isinstance(raw["contacts"], list):
            raise SceneError("contacts", "must be a list of {index, k, n}")
        for ci, cdef in enumerate(raw["contacts"]):
            key = f"contacts[{ci}]"
            _mapping(cdef, key, {"index", "k", "n"})
            idx = _int(_req(cdef, "index", key, f"contact index in [0, {L - 1}]"),
                       f"{key}.index", 0, L - 1)
            if idx in forced:
                raise SceneError(f"{key}.index", f"contact {idx} is given twice")
            forced[idx] = _override({k: v for k, v in cdef.items() if k != "index"}, key)

    mass = [head_mass] + [b.mass for b in bodies]
    labels = [head.label] + [b.label for b in bodies]
    if 0 in forced:
        laws = [forced[0]]
    elif head_law is not None:
        laws = [head_law]
    else:
        laws = [_auto_law(head, bodies[0], None, f"{head.label}.contact" if has_s
                          else "particles[0].contact")]
    spacing = [0.5 * (head.diameter + bodies[0].diameter)]
    for k in range(N - 1):
        a, b = bodies[k], bodies[k + 1]
        key = (f"particles[{b.group}].contact" if a.group == b.group
               else f"contacts (contact {k + 1}, between particles[{a.group}] and "
                    f"particles[{b.group}])")
        laws.append(forced[k + 1] if k + 1 in forced else _auto_law(a, b, None, key))
        spacing.append(0.5 * (a.diameter + b.diameter))
    if etype == "wall":
        if N in forced:
            laws.append(forced[N])
        else:
            laws.append(wall_law if wall_law is not None else _auto_law(
                bodies[-1], None, wall_mat, "end.contact"))
        spacing.append(0.5 * bodies[-1].diameter)
        mass.append(math.inf)
        labels.append("wall")
    B = len(mass)
    assert len(laws) == L
    left = np.arange(L)
    right = left + 1
    gap = np.zeros(L)

    for gi, g in enumerate(raw.get("gaps", []) or []):
        key = f"gaps[{gi}]"
        _mapping(g, key, {"after", "size"})
        after = _int(_req(g, "after", key, f"particle number in [1, {N - 1}]"), f"{key}.after",
                     1, max(1, N - 1))
        if after > N - 1:
            raise SceneError(f"{key}.after", f"must be an integer in [1, {N - 1}], got {after}")
        if gap[after] > 0:
            raise SceneError(f"{key}.after", f"a gap after particle {after} is given twice")
        gap[after] = _pos(_req(g, "size", key, "m, > 0"), f"{key}.size", "m")

    u0 = np.zeros(B)
    v0 = np.zeros(B)
    v0[0] = head_v
    f_ext = np.zeros(B)
    use_ext = False
    if "precompression" in raw:
        F0 = _nonneg(raw["precompression"], "precompression", "N")
        if F0 > 0:
            if np.any(gap > 0):
                raise SceneError("precompression", "cannot be combined with gaps (a "
                                                   "precompressed chain has no open gap)")
            if etype != "wall":
                raise SceneError("precompression", "needs end.type: wall (the chain is held "
                                                   "between the applied force and the wall)")
            # static equilibrium: every contact from particle 1 to the wall carries F0
            for k in range(L - 1, 0, -1):
                u0[k] = u0[k + 1] + laws[k].overlap_for_force(F0) + gap[k]
            u0[0] = u0[1]
            f_ext[1] += F0
            use_ext = True
    normal_g = None  # gravity component across the guide, for friction
    if "gravity" in raw:
        gk = _mapping(raw["gravity"], "gravity", {"g", "angle_deg"})
        gval = _nonneg(gk.get("g", 9.81), "gravity.g", "m/s^2")
        ang = _range(gk.get("angle_deg", 90.0), "gravity.angle_deg", -90.0, 90.0, "degrees")
        comp = gval * math.sin(math.radians(ang))
        normal_g = gval * math.cos(math.radians(ang))
        for i in range(B):
            if math.isfinite(mass[i]):
                f_ext[i] += mass[i] * comp
        use_ext = True

    friction = None
    if "friction" in raw:
        fk = _mapping(raw["friction"], "friction", {"coefficient", "g"})
        mu = _range(_req(fk, "coefficient", "friction", "in [0, 1]"), "friction.coefficient",
                    0.0, 1.0, "-")
        if normal_g is not None:
            if "g" in fk:
                raise SceneError("friction.g", "with gravity the normal force is "
                                               "m g cos(angle): set gravity.g instead")
            gval = normal_g
        else:
            gval = _pos(fk.get("g", 9.81), "friction.g", "m/s^2")
        friction = np.array([mu * gval if math.isfinite(m) else 0.0 for m in mass])
    onsite = dashpot = None
    if "damping" in raw:
        dk = _mapping(raw["damping"], "damping", {"onsite", "dashpot"})
        if "onsite" in dk:
            onsite = np.array([_nonneg(dk["onsite"], "damping.onsite", "1/s")
                               if math.isfinite(m) else 0.0 for m in mass])
        if "dashpot" in dk:
            dashpot = np.full(L, _nonneg(dk["dashpot"], "damping.dashpot", "N s/m"))

    duration = _pos(_req(raw, "duration", "", "s, > 0"), "duration", "s")

    # --- record
    rec = _mapping(raw.get("record", {}), "record", {"particles", "contacts", "series",
                                                     "interval"})

    def _sel(x: Any, key: str, size: int) -> tuple[int, ...] | None:
        if x is None or x == "all":
            return None
        if not isinstance(x, list) or not x:
            raise SceneError(key, f"must be 'all' or a non-empty list of integers in "
                                  f"[0, {size - 1}]")
        return tuple(_int(i, f"{key}[{k}]", 0, size - 1) for k, i in enumerate(x))

    n_mobile = N + 1  # striker/piston and the chain; the wall is not recorded
    rb = _sel(rec.get("particles"), "record.particles", n_mobile)
    rl = _sel(rec.get("contacts"), "record.contacts", L)
    series = rec.get("series", ["contact_force", "velocity"])
    if not isinstance(series, list):
        raise SceneError("record.series", f"must be a list from {list(SERIES)}")
    for k, sname in enumerate(series):
        _shape(sname, f"record.series[{k}]", SERIES)
    interval = None
    if "interval" in rec:
        interval = _range(rec["interval"], "record.interval", 0.0, duration, "s",
                          lo_open=True)
    record = Record(links=rl, bodies=rb if rb is not None else tuple(range(n_mobile)),
                    fields=tuple(series), interval=interval)

    # --- numerics
    nk = _mapping(raw.get("numerics", {}), "numerics",
                  {"safety", "dt", "energy_tolerance", "min_stability_margin",
                   "energy_samples", "order", "refinements"})
    defaults = Numerics()
    numerics = Numerics(
        safety=_range(nk.get("safety", defaults.safety), "numerics.safety", 1.0, 1e9, "-",
                      lo_open=True),
        dt=_pos(nk["dt"], "numerics.dt", "s") if "dt" in nk else None,
        energy_tolerance=_range(nk.get("energy_tolerance", defaults.energy_tolerance),
                                "numerics.energy_tolerance", 0.0, 1.0, "-", lo_open=True),
        min_stability_margin=_range(nk.get("min_stability_margin",
                                           defaults.min_stability_margin),
                                    "numerics.min_stability_margin", 1.0, 1e9, "-"),
        energy_samples=_int(nk.get("energy_samples", defaults.energy_samples),
                            "numerics.energy_samples", 2, 10_000_000),
        order=_int(nk.get("order", defaults.order), "numerics.order", 2, 4),
        refinements=_int(nk.get("refinements", defaults.refinements),
                         "numerics.refinements", 0, 10),
    )
    if numerics.order == 3:
        raise SceneError("numerics.order", "must be 2 (velocity Verlet) or 4 (triple jump), "
                                           "got 3")

    system = System(
        mass=np.array(mass), u0=u0, v0=v0, left=left, right=right,
        kind=np.array([lw.kind for lw in laws]), K=np.array([lw.K for lw in laws]),
        n=np.array([lw.n for lw in laws]), gap=gap, spacing=np.array(spacing),
        f_ext=f_ext if use_ext else None, friction_acc=friction, onsite_rate=onsite,
        dashpot=dashpot, body_label=labels,
        link_label=[f"{labels[i]}-{labels[i + 1]}" for i in range(L)],
    )
    if numerics.order == 4 and system.dissipative:
        raise SceneError("numerics.order", "4 needs a conservative scene (no friction, "
                                           "damping or dashpot)")
    h = scene_hash(system, duration, record, numerics)
    return Scene(name=name, system=system, duration=duration, record=record,
                 numerics=numerics, spacing=bodies[0].diameter, n_particles=N, spec=raw,
                 hash=h, bodies=[head] + bodies)


def scene_hash(system: System, duration: float, record: Record, numerics: Numerics) -> str:
    """SHA-256 of what a run integrates: the system's arrays, the duration, what is
    recorded and the numerics. Two scenes that build the same run (``0.02`` or
    ``"0.02"``, a material by name or inline) hash alike."""
    h = hashlib.sha256()
    for name in ("mass", "u0", "v0", "left", "right", "kind", "K", "n", "gap", "spacing",
                 "f_ext", "friction_acc", "onsite_rate", "dashpot"):
        arr = getattr(system, name)
        h.update(name.encode())
        if arr is not None:
            h.update(np.ascontiguousarray(arr).tobytes())
    h.update(repr((float(duration), record, numerics)).encode())
    return h.hexdigest()


def load_scene(path: str | Path, materials: dict[str, Material] | None = None) -> Scene:
    """Read a YAML scene file and validate it (see :func:`build_scene`)."""
    p = Path(path)
    if not p.is_file():
        raise SceneError("scene", f"file not found: {p}")
    try:
        raw = yaml.safe_load(p.read_text())
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else "invalid YAML"
        raise SceneError("scene", f"not valid YAML ({first})") from None
    return build_scene(raw, materials)
