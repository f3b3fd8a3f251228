"""Scene validation: every bad input names its key and the allowed range."""

import copy
import math

import pytest

from granular.base.errors import SceneError
from granular.laws.contact import LinkKind
from granular.scene import build_scene

BASE = {
    "name": "t",
    "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 5}],
    "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "velocity": 0.3},
    "end": {"type": "wall"},
    "duration": 1e-4,
}


def _with(path, value):
    sc = copy.deepcopy(BASE)
    node = sc
    *head, last = path
    for k in head:
        node = node[k]
    if value is KeyError:
        del node[last]
    else:
        node[last] = value
    return sc


BAD = [
    (("colour",), "red", "colour", "unknown key"),
    (("particles", 0, "material"), "unobtainium", "particles[0].material", "unknown material"),
    (("particles", 0, "material"), {"E": -1e9, "rho": 7800, "nu": 0.3},
     "particles[0].material.E", "> 0"),
    (("particles", 0, "material"), {"E": 1e9, "rho": 0, "nu": 0.3},
     "particles[0].material.rho", "> 0"),
    (("particles", 0, "material"), {"E": 1e9, "rho": 7800, "nu": 0.5},
     "particles[0].material.nu", "(-1, 0.5)"),
    (("particles", 0, "material"), {"E": 1e9, "rho": 7800, "nu": -1.0},
     "particles[0].material.nu", "(-1, 0.5)"),
    (("particles", 0, "diameter"), -0.02, "particles[0].diameter", "(0.0, 100.0]"),
    (("particles", 0, "diameter"), 1e300, "particles[0].diameter", "(0.0, 100.0]"),
    (("particles", 0, "diameter"), 1e-300, "particles[0].diameter", "mass"),
    (("particles", 0, "mass"), 1e-300, "particles[0].mass", "[1e-30, 1000000000.0]"),
    (("particles", 0, "count"), 10**9, "particles[0].count", "[1, 1000000]"),
    (("particles", 0, "material"), {"E": True, "rho": 7800, "nu": 0.3},
     "particles[0].material.E", "> 0"),
    (("particles", 0, "material"), {"E": 1e9, "rho": 7800, "nu": False},
     "particles[0].material.nu", "(-1, 0.5)"),
    (("gaps",), [{"after": 2, "size": 1e-4}, {"after": 2, "size": 2e-4}], "gaps[1].after",
     "twice"),
    (("record",), {"interval": 1.0}, "record.interval", "(0.0, 0.0001]"),
    (("numerics",), {"order": 3}, "numerics.order", "2 (velocity Verlet) or 4"),
    (("particles", 0, "diameter"), float("nan"), "particles[0].diameter", "(0.0, 100.0]"),
    (("particles", 0, "count"), 0, "particles[0].count", "[1, "),
    (("particles", 0, "count"), 2.5, "particles[0].count", "integer"),
    (("particles", 0, "contact"), {"k": 1e9, "n": 0.0}, "particles[0].contact.n", "(0.0, 10.0]"),
    (("particles", 0, "contact"), {"k": 1e9, "n": -1.5}, "particles[0].contact.n", "(0.0, 10.0]"),
    (("particles", 0, "shape"), "cube", "particles[0].shape", "one of"),
    (("duration",), -1e-3, "duration", "> 0"),
    (("duration",), 0.0, "duration", "> 0"),
    (("duration",), KeyError, "duration", "required"),
    (("striker", "velocity"), KeyError, "striker.velocity", "required"),
    (("striker", "velocity"), float("nan"), "striker.velocity", "[-10000.0, 10000.0] (m/s)"),
    (("striker", "velocity"), 1e300, "striker.velocity", "[-10000.0, 10000.0] (m/s)"),
    (("precompression",), 1e300, "precompression", "[0.0, 1000000000000.0] (N)"),
    (("gaps",), 5, "gaps", "must be a list"),
    (("gaps",), True, "gaps", "must be a list"),
    (("gaps",), 0, "gaps", "must be a list"),
    (("particles", 0, "contact"), {"law": "tabulated", "approach": [0, 1e-6],
                                    "force": [1.0, 2.0]}, "particles[0].contact",
     "first point must be (0 m, 0 N)"),
    (("particles", 0, "contact"), {"law": "tabulated", "approach": [0, 1e-6]},
     "particles[0].contact.force", "required"),
    (("particles", 0, "contact"), {"law": "elastoplastic", "k": 1e6, "yield_force": 5.0,
                                    "hardening": 2e6}, "particles[0].contact.hardening",
     "[0.0, 1000000.0)"),
    (("particles", 0, "contact"), {"law": "viscous", "k": 1.0}, "particles[0].contact.law",
     "must be one of"),
    (("striker", "velocity"), 0.0, "striker.velocity", "!= 0"),
    (("end", "type"), "sponge", "end.type", "one of"),
    (("numerics",), {"safety": 0.5}, "numerics.safety", "(1.0"),
    (("friction",), {"coefficient": 1.5}, "friction.coefficient", "[0.0, 1.0]"),
    (("record",), {"series": ["temperature"]}, "record.series[0]", "one of"),
    (("record",), {"particles": [99]}, "record.particles[0]", "[0, 5]"),
    (("gaps",), [{"after": 9, "size": 1e-4}], "gaps[0].after", "[1, 4]"),
]


@pytest.mark.parametrize("path,value,key,phrase", BAD, ids=[b[2] + ":" + str(b[1]) for b in BAD])
def test_bad_input_names_key_and_range(materials, path, value, key, phrase):
    with pytest.raises(SceneError) as exc:
        build_scene(_with(path, value), materials)
    assert exc.value.key == key
    assert phrase in exc.value.message
    assert "\n" not in str(exc.value)


def test_precompression_with_gaps_is_rejected(materials):
    sc = _with(("precompression",), 5.0)
    sc["gaps"] = [{"after": 2, "size": 1e-4}]
    with pytest.raises(SceneError) as exc:
        build_scene(sc, materials)
    assert exc.value.key == "precompression"


def test_order4_needs_a_conservative_scene(materials):
    sc = _with(("numerics",), {"order": 4})
    assert build_scene(sc, materials).numerics.order == 4
    sc["friction"] = {"coefficient": 0.1}
    with pytest.raises(SceneError) as exc:
        build_scene(sc, materials)
    assert exc.value.key == "numerics.order"


def test_friction_normal_force_follows_the_guide_angle(materials):
    sc = _with(("friction",), {"coefficient": 0.5})
    sc["gravity"] = {"g": 9.81, "angle_deg": 60.0}
    s = build_scene(sc, materials).system
    assert s.friction_acc[1] == pytest.approx(0.5 * 9.81 * math.cos(math.radians(60)))
    assert s.f_ext[1] == pytest.approx(s.mass[1] * 9.81 * math.sin(math.radians(60)))


def test_yaml_style_numeric_strings_are_accepted(materials):
    # PyYAML reads 1e-4 (no dot) as a string; the scene accepts it as a number
    sc = build_scene(_with(("duration",), "1e-4"), materials)
    assert sc.duration == 1e-4


def test_chain_assembly_numbering_and_laws(materials):
    sc = build_scene(BASE, materials)
    s = sc.system
    assert s.n_bodies == 7 and s.n_links == 6
    assert s.body_label[0] == "striker" and s.body_label[-1] == "wall"
    assert math.isinf(s.mass[-1])
    assert all(k == LinkKind.HERTZ for k in s.kind)
    st = materials["steel_t2"]
    m = st.rho * math.pi * 0.02**3 / 6
    assert s.mass[1] == pytest.approx(m, rel=1e-14)
    # the wall contact is sphere-flat, stiffer than sphere-sphere
    assert s.law(s.n_links - 1).K > s.law(1).K


def test_cylinders_get_palmgren_and_sphere_striker_gets_hertz(materials):
    sc = build_scene({
        "particles": [{"shape": "cylinder", "material": "steel_ch2", "diameter": 0.01905,
                       "count": 3}],
        "striker": {"shape": "sphere", "material": "steel_ch2", "diameter": 0.01905,
                    "velocity": 0.1},
        "duration": 1e-4,
    }, materials)
    kinds = list(sc.system.kind)
    assert kinds[0] == LinkKind.HERTZ and kinds[1:] == [LinkKind.PALMGREN] * 2


def test_hollow_cylinder_requires_a_law(materials):
    sc = _with(("particles", 0), {"shape": "hollow_cylinder", "material": "steel_t2",
                                  "diameter": 0.02, "thickness": 0.002, "count": 3})
    with pytest.raises(SceneError, match="explicit law") as exc:
        build_scene(sc, materials)
    assert exc.value.key == "striker.contact"
    sc["particles"][0]["contact"] = {"k": 1e8, "n": 0.985}
    sc["striker"]["contact"] = {"k": 2e8, "n": 1.5}
    with pytest.raises(SceneError, match="explicit law") as exc:
        build_scene(sc, materials)
    assert exc.value.key == "end.contact"
    sc["end"]["contact"] = {"k": 3e8, "n": 1.1}
    s = build_scene(sc, materials).system
    assert [s.law(l).n for l in range(s.n_links)] == [1.5, 0.985, 0.985, 1.1]
    assert s.kind[1] == LinkKind.POWER


def test_group_law_holds_inside_its_group_only(materials):
    # a tube group between sphere groups: its law must not leak to the junctions
    sc = copy.deepcopy(BASE)
    sc["particles"] = [
        {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 2},
        {"shape": "cylinder", "material": "steel_t2", "diameter": 0.02, "count": 2,
         "contact": {"k": 5e8, "n": 1.2}},
        {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 2},
    ]
    s = build_scene(sc, materials).system
    # contacts: 0 striker-p1, 1 p1-p2, 2 p2-p3 (sphere-cylinder), 3 p3-p4 (group law),
    # 4 p4-p5 (cylinder-sphere), 5 p5-p6, 6 p6-wall
    assert s.law(3).n == 1.2 and s.law(3).K == 5e8
    assert s.law(2).n == 1.5 and s.law(4).n == 1.5 and s.law(2).K == s.law(4).K != 5e8
    # an explicit per-contact law overrides any other
    sc["contacts"] = [{"index": 2, "k": 7e8, "n": 1.3}]
    s = build_scene(sc, materials).system
    assert (s.law(2).K, s.law(2).n) == (7e8, 1.3)
    sc["contacts"].append({"index": 2, "k": 1.0, "n": 1.0})
    with pytest.raises(SceneError, match="given twice"):
        build_scene(sc, materials)


def test_optional_terms_are_off_unless_asked(materials):
    s = build_scene(BASE, materials).system
    assert s.f_ext is None and s.friction_acc is None and s.onsite_rate is None
    assert s.dashpot is None
    s2 = build_scene(_with(("friction",), {"coefficient": 0.3}), materials).system
    assert s2.friction_acc[1] == pytest.approx(0.3 * 9.81)
    assert s2.friction_acc[-1] == 0.0  # the wall does not slide


def test_scene_hash_tracks_content(materials):
    a = build_scene(BASE, materials).hash
    assert build_scene(copy.deepcopy(BASE), materials).hash == a
    assert build_scene(_with(("striker", "velocity"), 0.31), materials).hash != a
    # the same run written differently hashes alike
    assert build_scene(_with(("particles", 0, "diameter"), "0.02"), materials).hash == a
    st = materials["steel_t2"]
    inline = {"E": st.E, "rho": st.rho, "nu": st.nu}
    b = _with(("particles", 0, "material"), inline)
    b["striker"]["material"] = inline
    assert build_scene(b, materials).hash == a


def test_scene_laws_of_every_kind(materials):
    """A group law, an explicit contact and the wall contact as a table, a power law
    and an elastic-plastic bond: each reaches the system with its kind and parameters."""
    scene = _with(("particles", 0, "contact"), {"law": "tabulated",
                                                "approach": [0.0, 1e-6, 4e-6],
                                                "force": [0.0, 10.0, 90.0]}, )
    scene["contacts"] = [{"index": 2, "law": "elastoplastic", "k": 1e7, "yield_force": 50.0,
                          "hardening": 1e6},
                         {"index": 3, "k": 5e8, "n": 1.2}]
    s = build_scene(scene, materials).system
    kinds = [int(k) for k in s.kind]
    assert kinds[1] == LinkKind.TABULATED and kinds[4] == LinkKind.TABULATED
    assert kinds[2] == LinkKind.ELASTOPLASTIC and kinds[3] == LinkKind.POWER
    assert s.law(2).params == (1e7, 50.0, 50.0, 1e6)
    assert s.law(1).force(4e-6) == pytest.approx(90.0, rel=1e-12)
    assert s.law(1).valid_approach == 4e-6
    assert s.stateful and s.dissipative


def test_relaxed_gravity_starts_the_chain_at_rest_on_the_wall():
    """gravity.relaxed: contact k carries the weight of particles 1..k at t = 0 and the
    chain stays there (deep links do not move before the striker's signal arrives)."""
    import numpy as np

    from granular.numerics.integrate import run
    from granular.scene import build_scene

    sc = {"particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                         "count": 10}],
          "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                      "velocity": 1e-9},
          "end": {"type": "wall", "material": "rigid"},
          "gravity": {"g": 9.81, "angle_deg": 90, "relaxed": True},
          "duration": 5e-5, "record": {"contacts": "all", "series": ["contact_force"]}}
    s = build_scene(sc)
    r = run(s.system, s.duration, s.record, s.numerics)
    F = r.contact_force
    w = s.system.mass[1] * 9.81
    assert np.allclose(F[0, 1:], w * np.arange(1, 11), rtol=1e-9)
    assert np.max(np.abs(F[:, 6:] - F[0, 6:])) < 1e-6 * w  # measured: round-off


@pytest.mark.parametrize("change, msg", [
    ({"end": {"type": "free"}}, "needs end.type: wall"),
    ({"gravity": {"angle_deg": -30, "relaxed": True}}, "gravity towards it"),
    ({"gravity": {"relaxed": "yes"}}, "must be true or false"),
    ({"gaps": [{"after": 2, "size": 1e-4}]}, "cannot be combined with gaps"),
])
def test_relaxed_gravity_refuses_what_cannot_rest(change, msg):
    from granular.scene import build_scene

    sc = {"particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                         "count": 5}],
          "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                      "velocity": 0.1},
          "end": {"type": "wall", "material": "rigid"},
          "gravity": {"g": 9.81, "angle_deg": 90, "relaxed": True}, "duration": 1e-4}
    sc.update(change)
    with pytest.raises(SceneError, match=msg):
        build_scene(sc)
