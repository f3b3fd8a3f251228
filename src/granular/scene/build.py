"""Scene files: a YAML description of a chain, validated into a :class:`System`.

A scene is a mapping (from a YAML file, or a slice of the pipeline's config). Every
entry is checked; the first problem raises :class:`~granular.base.errors.SceneError` naming
its key and the allowed range. The format is documented in docs/scenes.md ("Scene format").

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
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from granular.base.checks import (
    choice,
    in_range,
    integer,
    mapping,
    mass_in_range,
    nonnegative,
    positive,
    required,
)
from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials, resolve_material
from granular.core.settings import Numerics, Record
from granular.core.system import System
from granular.laws import contact as C
from granular.laws import registry
from granular.scene.precheck import SCENE_KEYS, precheck

__all__ = ["Scene", "build_scene", "scene_hash", "SCENE_KEYS"]

SHAPES = ("sphere", "cylinder", "hollow_cylinder")
SERIES = ("contact_force", "velocity", "displacement")

MAX_PARTICLES = 1_000_000  # scene building keeps one Python object per particle
GROUP_KEYS = {"shape", "material", "diameter", "count", "length", "thickness", "contact",
              "mass"}
STRIKER_KEYS = {"shape", "material", "diameter", "length", "mass", "velocity", "contact"}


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
    contact: C.Law | None = None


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


def _law_spec(spec: Any, key: str) -> C.Law:
    """A link law from the scene: ``{k, n}`` (power law, Zhang Eq. 3/45), or a mapping
    ``{law: <kind>, ...}`` with that kind's entries, parsed by the kind itself
    (``LawKind.parse``; :func:`granular.laws.registry.scene_kinds` lists them)."""
    if not isinstance(spec, dict):
        raise SceneError(key, "must be a mapping: {k, n}, {law: tabulated, approach, force} "
                              "or {law: elastoplastic, k, yield_force, ...}")
    kind = choice(spec.get("law", "power"), f"{key}.law", registry.scene_kinds())
    return registry.by_name(kind).parse(spec, key)


def _body_mass(shape: str, mat: Material, d: float, length: float, t: float | None) -> float:
    if shape == "sphere":
        return mat.rho * math.pi * d**3 / 6.0
    if shape == "cylinder":
        return mat.rho * math.pi * d**2 / 4.0 * length
    r = d / 2.0
    return mat.rho * math.pi * (r**2 - (r - t) ** 2) * length


def _auto_law(a: Body, b: Body | None, wall: Material | None, key: str) -> C.Law:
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


# ------------------------------------------------------------------ scene sections
MAX_SPEED = 1.0e4  # m/s: far above where any elastic contact law holds


@dataclass
class _Head:
    """Body 0: the striker or the piston."""

    body: Body
    law: C.Law | None
    velocity: float
    mass: float
    is_striker: bool


@dataclass
class _End:
    kind: str  # "free" or "wall"
    material: Material | None
    law: C.Law | None


def _particles(raw: dict, table: dict[str, Material]) -> list[Body]:
    """``particles``: the chain's groups, one Body per particle."""
    groups = required(raw, "particles", "", "a list of particle groups")
    if not isinstance(groups, list) or not groups:
        raise SceneError("particles", "must be a non-empty list of particle groups")
    bodies: list[Body] = []
    for gi, g in enumerate(groups):
        key = f"particles[{gi}]"
        mapping(g, key, GROUP_KEYS)
        shape = choice(required(g, "shape", key, f"one of {list(SHAPES)}"), f"{key}.shape",
                       SHAPES)
        mat = resolve_material(required(g, "material", key, "a material name or {E, rho, nu}"),
                               f"{key}.material", table)
        d = in_range(required(g, "diameter", key, "m, in (0, 100]"), f"{key}.diameter", 0.0,
                     100.0, "m", lo_open=True)
        count = integer(required(g, "count", key, "integer >= 1"), f"{key}.count", 1,
                        MAX_PARTICLES)
        if len(bodies) + count > MAX_PARTICLES:
            raise SceneError(f"{key}.count", f"the chain would hold {len(bodies) + count} "
                                             f"particles; at most {MAX_PARTICLES}")
        length = d
        if shape == "sphere":
            for k in ("length", "thickness"):
                if k in g:
                    raise SceneError(f"{key}.{k}", "not used by a sphere; remove it")
        else:
            length = in_range(g.get("length", d), f"{key}.length", 0.0, 100.0, "m",
                              lo_open=True)
        t = None
        if shape == "hollow_cylinder":
            t = in_range(required(g, "thickness", key, "m, in (0, diameter/2]"),
                         f"{key}.thickness", 0.0, d / 2, "m", lo_open=True)
        elif "thickness" in g:
            raise SceneError(f"{key}.thickness", f"only a hollow_cylinder has one, not a {shape}")
        law = _law_spec(g["contact"], f"{key}.contact") if "contact" in g else None
        # an explicit mass (composite or instrumented particles) overrides rho x volume
        m = mass_in_range(g["mass"] if "mass" in g else _body_mass(shape, mat, d, length, t),
                          f"{key}.mass" if "mass" in g else f"{key}.diameter", "mass" in g)
        for _ in range(count):
            bodies.append(Body(f"p{len(bodies) + 1}", shape, mat, d, length, m, gi, law))
    return bodies


def _velocity(x: Any, key: str) -> float:
    v = in_range(x, key, -MAX_SPEED, MAX_SPEED, "m/s")
    if v == 0.0:
        raise SceneError(key, "must be != 0 (m/s), got 0")
    return v


def _loading(raw: dict, table: dict[str, Material], bodies: list[Body]) -> _Head:
    """``striker`` or ``piston``: body 0."""
    has_s, has_p = "striker" in raw, "piston" in raw
    if has_s == has_p:
        raise SceneError("striker", "give exactly one of striker (an impactor) or piston "
                                    "(a boundary driven at constant velocity)")
    if has_s:
        sk = "striker"
        s = mapping(raw["striker"], sk, STRIKER_KEYS)
        vel = _velocity(required(s, "velocity", sk, "m/s, finite, != 0"), f"{sk}.velocity")
        shape = choice(s.get("shape", "sphere"), f"{sk}.shape", ("sphere", "cylinder"))
        mat = resolve_material(required(s, "material", sk, "a material name or {E, rho, nu}"),
                               f"{sk}.material", table)
        d = in_range(required(s, "diameter", sk, "m, in (0, 100]"), f"{sk}.diameter", 0.0,
                     100.0, "m", lo_open=True)
        length = positive(s.get("length", d), f"{sk}.length", "m") if shape != "sphere" else d
        m = mass_in_range(s["mass"] if "mass" in s else _body_mass(shape, mat, d, length, None),
                          f"{sk}.mass" if "mass" in s else f"{sk}.diameter", "mass" in s)
        law = _law_spec(s["contact"], f"{sk}.contact") if "contact" in s else None
        return _Head(Body("striker", shape, mat, d, length, m, -1, law), law, vel, m, True)
    p = mapping(raw["piston"], "piston", {"velocity"})
    vel = _velocity(required(p, "velocity", "piston", "m/s, finite, != 0"), "piston.velocity")
    # the piston presses on particle 1 like one more particle of the first group
    b0 = bodies[0]
    head = Body("piston", b0.shape, b0.material, b0.diameter, b0.length, math.inf, b0.group,
                b0.contact)
    return _Head(head, None, vel, math.inf, False)


def _far_end(raw: dict, table: dict[str, Material]) -> _End:
    """``end``: free, or a wall (rigid or of a material, optionally its own law)."""
    end = mapping(raw.get("end", {"type": "free"}), "end", {"type", "material", "contact"})
    etype = choice(end.get("type", "free"), "end.type", ("free", "wall"))
    if etype != "wall":
        for k in ("material", "contact"):
            if k in end:
                raise SceneError(f"end.{k}", "only a wall has one")
        return _End("free", None, None)
    wm = end.get("material", "rigid")
    mat = None if wm == "rigid" else resolve_material(wm, "end.material", table)
    law = _law_spec(end["contact"], "end.contact") if "contact" in end else None
    return _End("wall", mat, law)


def _forced_laws(raw: dict, L: int) -> dict[int, C.Law]:
    """``contacts``: explicit laws per contact index (striker = 0, wall = last)."""
    forced: dict[int, C.Law] = {}
    if "contacts" not in raw:
        return forced
    if not isinstance(raw["contacts"], list):
        raise SceneError("contacts", "must be a list of {index, k, n} (or {index, law, ...})")
    for ci, cdef in enumerate(raw["contacts"]):
        key = f"contacts[{ci}]"
        if not isinstance(cdef, dict):
            raise SceneError(key, "must be a mapping {index, k, n} (or {index, law, ...})")
        idx = integer(required(cdef, "index", key, f"contact index in [0, {L - 1}]"),
                      f"{key}.index", 0, L - 1)
        if idx in forced:
            raise SceneError(f"{key}.index", f"contact {idx} is given twice")
        forced[idx] = _law_spec({k: v for k, v in cdef.items() if k != "index"}, key)
    return forced


def _links(head: _Head, bodies: list[Body], end: _End, forced: dict[int, C.Law]
           ) -> tuple[list[C.Law], list[float], list[float], list[str]]:
    """Laws and touch spacings of every contact, masses and labels of every body."""
    N = len(bodies)
    mass = [head.mass] + [b.mass for b in bodies]
    labels = [head.body.label] + [b.label for b in bodies]
    if 0 in forced:
        laws = [forced[0]]
    elif head.law is not None:
        laws = [head.law]
    else:
        laws = [_auto_law(head.body, bodies[0], None, "striker.contact" if head.is_striker
                          else "particles[0].contact")]
    spacing = [0.5 * (head.body.diameter + bodies[0].diameter)]
    # the particles of a group are alike, so the law between two groups is one object
    # (built once, not once per contact: 10^6 contacts took most of a scene's build)
    between: dict[tuple[int, int], C.Law] = {}
    for k in range(N - 1):
        a, b = bodies[k], bodies[k + 1]
        if k + 1 in forced:
            laws.append(forced[k + 1])
        else:
            law = between.get((a.group, b.group))
            if law is None:
                key = (f"particles[{b.group}].contact" if a.group == b.group
                       else f"contacts (contact {k + 1}, between particles[{a.group}] and "
                            f"particles[{b.group}])")
                law = between[(a.group, b.group)] = _auto_law(a, b, None, key)
            laws.append(law)
        spacing.append(0.5 * (a.diameter + b.diameter))
    if end.kind == "wall":
        if N in forced:
            laws.append(forced[N])
        else:
            laws.append(end.law if end.law is not None else _auto_law(
                bodies[-1], None, end.material, "end.contact"))
        spacing.append(0.5 * bodies[-1].diameter)
        mass.append(math.inf)
        labels.append("wall")
    return laws, spacing, mass, labels


def _gaps(raw: dict, N: int, L: int) -> np.ndarray:
    """``gaps``: initial gaps [m] between particles i and i + 1."""
    gap = np.zeros(L)
    if "gaps" not in raw or raw["gaps"] is None:
        return gap
    # its type was checked by precheck
    for gi, g in enumerate(raw["gaps"]):
        key = f"gaps[{gi}]"
        mapping(g, key, {"after", "size"})
        after = integer(required(g, "after", key, f"particle number in [1, {N - 1}]"),
                        f"{key}.after", 1, max(1, N - 1))
        if after > N - 1:
            raise SceneError(f"{key}.after", f"must be an integer in [1, {N - 1}], got {after}")
        if gap[after] > 0:
            raise SceneError(f"{key}.after", f"a gap after particle {after} is given twice")
        gap[after] = positive(required(g, "size", key, "m, > 0"), f"{key}.size", "m")
    return gap


MAX_FORCE = 1.0e12  # N: a static load beyond this crushes any particle the laws describe


def _static_loads(raw: dict, laws: list[C.Law], gap: np.ndarray, mass: list[float],
                  end: _End) -> tuple[np.ndarray, np.ndarray | None, float | None]:
    """``precompression`` and ``gravity``: initial displacements u0 [m] (static
    equilibrium), the constant external force [N] (None: none) and the gravity
    component across the guide [m/s^2] (for friction; None without gravity)."""
    B, L = len(mass), len(laws)
    u0 = np.zeros(B)
    f_ext = np.zeros(B)
    use_ext = False
    if "precompression" in raw:
        F0 = in_range(raw["precompression"], "precompression", 0.0, MAX_FORCE, "N")
        if F0 > 0:
            if np.any(gap > 0):
                raise SceneError("precompression", "cannot be combined with gaps (a "
                                                   "precompressed chain has no open gap)")
            if end.kind != "wall":
                raise SceneError("precompression", "needs end.type: wall (the chain is held "
                                                   "between the applied force and the wall)")
            # static equilibrium: every contact from particle 1 to the wall carries F0
            for k in range(L - 1, 0, -1):
                u0[k] = u0[k + 1] + laws[k].overlap_for_force(F0) + gap[k]
            u0[0] = u0[1]
            f_ext[1] += F0
            use_ext = True
    normal_g = None
    if "gravity" in raw:
        gk = mapping(raw["gravity"], "gravity", {"g", "angle_deg", "relaxed"})
        gval = in_range(gk.get("g", 9.81), "gravity.g", 0.0, 1e6, "m/s^2")
        ang = in_range(gk.get("angle_deg", 90.0), "gravity.angle_deg", -90.0, 90.0, "degrees")
        comp = gval * math.sin(math.radians(ang))
        normal_g = gval * math.cos(math.radians(ang))
        for i in range(B):
            if math.isfinite(mass[i]):
                f_ext[i] += mass[i] * comp
        use_ext = True
        relaxed = gk.get("relaxed", False)
        if not isinstance(relaxed, bool):
            raise SceneError("gravity.relaxed", f"must be true or false, got {relaxed!r}")
        if relaxed:
            if end.kind != "wall" or comp <= 0:
                raise SceneError("gravity.relaxed", "needs end.type: wall and gravity "
                                                    "towards it (angle_deg > 0): the chain "
                                                    "rests on the wall")
            if np.any(gap > 0):
                raise SceneError("gravity.relaxed", "cannot be combined with gaps")
            # static equilibrium of particles 1..N on the wall: the contact below
            # particle k carries the weight of particles 1..k (and any precompression);
            # the striker (body 0) just touches particle 1
            F = float(raw.get("precompression", 0.0) or 0.0)
            forces = np.zeros(L)
            for k in range(1, L):
                F += mass[k] * comp
                forces[k] = F
            u0[:] = 0.0
            for k in range(L - 1, 0, -1):
                u0[k] = u0[k + 1] + laws[k].overlap_for_force(float(forces[k]))
            u0[0] = u0[1]
    return u0, (f_ext if use_ext else None), normal_g


def _friction(raw: dict, mass: list[float], normal_g: float | None) -> np.ndarray | None:
    """``friction``: Coulomb guide friction as a deceleration ``mu g`` per body."""
    if "friction" not in raw:
        return None
    fk = mapping(raw["friction"], "friction", {"coefficient", "g"})
    mu = in_range(required(fk, "coefficient", "friction", "in [0, 1]"),
                  "friction.coefficient", 0.0, 1.0, "-")
    if normal_g is not None:
        if "g" in fk:
            raise SceneError("friction.g", "with gravity the normal force is "
                                           "m g cos(angle): set gravity.g instead")
        gval = normal_g
    else:
        gval = in_range(fk.get("g", 9.81), "friction.g", 0.0, 1e6, "m/s^2", lo_open=True)
    return np.array([mu * gval if math.isfinite(m) else 0.0 for m in mass])


def _damping(raw: dict, mass: list[float], L: int
             ) -> tuple[np.ndarray | None, np.ndarray | None]:
    """``damping``: on-site rate per body [1/s] and dashpot per contact [N s/m]."""
    if "damping" not in raw:
        return None, None
    dk = mapping(raw["damping"], "damping", {"onsite", "dashpot"})
    onsite = dashpot = None
    if "onsite" in dk:
        rate = nonnegative(dk["onsite"], "damping.onsite", "1/s")
        onsite = np.array([rate if math.isfinite(m) else 0.0 for m in mass])
    if "dashpot" in dk:
        dashpot = np.full(L, nonnegative(dk["dashpot"], "damping.dashpot", "N s/m"))
    return onsite, dashpot


def _record(raw: dict, N: int, L: int, duration: float) -> Record:
    """``record``: what the run stores."""
    rec = mapping(raw.get("record", {}), "record", {"particles", "contacts", "series",
                                                     "interval"})

    def sel(x: Any, key: str, size: int) -> tuple[int, ...] | None:
        if x is None or x == "all":
            return None
        if not isinstance(x, list) or not x:
            raise SceneError(key, f"must be 'all' or a non-empty list of integers in "
                                  f"[0, {size - 1}]")
        return tuple(integer(i, f"{key}[{k}]", 0, size - 1) for k, i in enumerate(x))

    n_mobile = N + 1  # striker/piston and the chain; the wall is not recorded
    rb = sel(rec.get("particles"), "record.particles", n_mobile)
    rl = sel(rec.get("contacts"), "record.contacts", L)
    series = rec.get("series", ["contact_force", "velocity"])
    if not isinstance(series, list):
        raise SceneError("record.series", f"must be a list from {list(SERIES)}")
    for k, sname in enumerate(series):
        choice(sname, f"record.series[{k}]", SERIES)
    interval = None
    if "interval" in rec:
        interval = in_range(rec["interval"], "record.interval", 0.0, duration, "s",
                            lo_open=True)
    return Record(links=rl, bodies=rb if rb is not None else tuple(range(n_mobile)),
                  fields=tuple(series), interval=interval)


#: largest numerics.max_work a scene may give [body-steps] (years of computing)
MAX_WORK_LIMIT = 1.0e18


def _numerics(raw: dict) -> Numerics:
    """``numerics``: integrator settings."""
    nk = mapping(raw.get("numerics", {}), "numerics",
                 {"safety", "dt", "energy_tolerance", "min_stability_margin",
                  "energy_samples", "order", "refinements", "max_work"})
    defaults = Numerics()
    numerics = Numerics(
        safety=in_range(nk.get("safety", defaults.safety), "numerics.safety", 1.0, 1e9, "-",
                        lo_open=True),
        dt=positive(nk["dt"], "numerics.dt", "s") if "dt" in nk else None,
        energy_tolerance=in_range(nk.get("energy_tolerance", defaults.energy_tolerance),
                                  "numerics.energy_tolerance", 0.0, 1.0, "-", lo_open=True),
        min_stability_margin=in_range(nk.get("min_stability_margin",
                                             defaults.min_stability_margin),
                                      "numerics.min_stability_margin", 1.0, 1e9, "-"),
        energy_samples=integer(nk.get("energy_samples", defaults.energy_samples),
                               "numerics.energy_samples", 2, 10_000_000),
        order=integer(nk.get("order", defaults.order), "numerics.order", 2, 4),
        refinements=integer(nk.get("refinements", defaults.refinements),
                            "numerics.refinements", 0, 10),
        # the work bound [body-steps]: a user who means a long run raises it
        max_work=in_range(nk.get("max_work", defaults.max_work), "numerics.max_work", 1.0,
                          MAX_WORK_LIMIT, "body-steps"),
    )
    if numerics.order == 3:
        raise SceneError("numerics.order", "must be 2 (velocity Verlet) or 4 (triple jump), "
                                           "got 3")
    return numerics


def build_scene(raw: dict, materials: dict[str, Material] | None = None) -> Scene:
    """Validate a scene mapping and build its :class:`System`, section by section.

    Parameters
    ----------
    raw : dict
        The scene (docs/scenes.md, "Scene format").
    materials : dict, optional
        Material table; defaults to ``config/materials.yaml``.

    Raises
    ------
    SceneError
        The first invalid entry, with its key and allowed range.
    """
    precheck(raw)  # top-level keys, text fields, the type of gaps
    raw = copy.deepcopy(raw)
    table = load_materials() if materials is None else materials
    name = str(raw.get("name", "scene"))

    bodies = _particles(raw, table)
    N = len(bodies)
    head = _loading(raw, table, bodies)
    end = _far_end(raw, table)
    L = N + (1 if end.kind == "wall" else 0)
    laws, spacing, mass, labels = _links(head, bodies, end, _forced_laws(raw, L))
    gap = _gaps(raw, N, L)
    u0, f_ext, normal_g = _static_loads(raw, laws, gap, mass, end)
    v0 = np.zeros(len(mass))
    v0[0] = head.velocity
    friction = _friction(raw, mass, normal_g)
    onsite, dashpot = _damping(raw, mass, L)
    duration = positive(required(raw, "duration", "", "s, > 0"), "duration", "s")
    record = _record(raw, N, L, duration)
    numerics = _numerics(raw)

    left = np.arange(L)
    system = System(
        mass=np.array(mass), u0=u0, v0=v0, left=left, right=left + 1, laws=laws, gap=gap,
        spacing=np.array(spacing), f_ext=f_ext, friction_acc=friction, onsite_rate=onsite,
        dashpot=dashpot, body_label=labels,
        link_label=[f"{labels[i]}-{labels[i + 1]}" for i in range(L)],
    )
    if numerics.order == 4 and system.dissipative:
        raise SceneError("numerics.order", "4 needs a conservative scene (no friction, "
                                           "damping, dashpot or state-carrying law)")
    h = scene_hash(system, duration, record, numerics)
    return Scene(name=name, system=system, duration=duration, record=record,
                 numerics=numerics, spacing=bodies[0].diameter, n_particles=N, spec=raw,
                 hash=h, bodies=[head.body] + bodies)


def scene_hash(system: System, duration: float, record: Record, numerics: Numerics) -> str:
    """SHA-256 of what a run integrates: the system's arrays, the duration, what is
    recorded and the numerics. Two scenes that build the same run (``0.02`` or
    ``"0.02"``, a material by name or inline) hash alike."""
    h = hashlib.sha256()
    for name in ("mass", "u0", "v0", "left", "right", "kind", "P", "S0", "gap", "spacing",
                 "f_ext", "friction_acc", "onsite_rate", "dashpot"):
        arr = getattr(system, name)
        h.update(name.encode())
        if arr is not None:
            h.update(np.ascontiguousarray(arr).tobytes())
    # max_work bounds a run, it does not change one; left out of the hash (as it was
    # before the bound existed) so that a scene's hash names the same run as before
    num = re.sub(r", max_work=[^,)]*", "", repr(numerics))
    h.update(repr((float(duration), record)).encode()[:-1] + b", " + num.encode() + b")")
    return h.hexdigest()


