"""Chapter 2 study helpers: measures and config errors."""

import numpy as np
import pytest

from granular.base.errors import SceneError
from granular.figures import ch2 as F
from granular.measures.humps import first_hump, hump_width
from granular.studies import ch2

CHAIN = {"a": 0.01905, "length": 0.01905, "strong": {"material": "steel_ch2"},
         "weak": {"material": "nylon_ch2"}}


def test_first_hump_finds_the_incident_pulse_not_the_larger_reflection():
    t = np.linspace(0, 1, 2001)
    F_ = 1.0 * np.exp(-((t - 0.3) / 0.03) ** 2) + 1.5 * np.exp(-((t - 0.7) / 0.03) ** 2)
    h = first_hump(t, F_, 0.2)
    assert h.t_peak == pytest.approx(0.3, abs=1e-5)
    assert h.peak == pytest.approx(1.0, rel=1e-4)
    assert t[h.window][-1] < 0.7


def _walked_window(y: np.ndarray, i0: int, i1: int) -> slice:
    """The hump's window as the sample-by-sample walk defines it (the reference for the
    vectorized search of first_hump)."""
    lo = i0
    while lo > 0 and y[lo - 1] <= y[lo]:
        lo -= 1
    hi = i1 - 1
    while hi < y.size - 1 and y[hi + 1] <= y[hi]:
        hi += 1
    return slice(lo, hi + 1)


def test_hump_window_equals_the_walk_down_both_flanks():
    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 3001)
    pulse = np.exp(-((t - 0.4) / 0.05) ** 2)
    cases = [pulse, np.where(t < 0.3, 0.0, pulse),                     # flat zeros before
             np.where(t > 0.5, 0.0, pulse),                            # flat zeros after
             pulse + 0.01 * rng.standard_normal(t.size),               # ripples on both
             np.round(pulse, 2),                                       # plateaus (ties)
             np.exp(-((t - 0.002) / 0.05) ** 2) + 0.5 * np.exp(-((t - 0.9) / 0.02) ** 2)]
    for k, y in enumerate(cases):
        h = first_hump(t, y, 0.2)
        assert h.window == _walked_window(y, h.start, h.stop), k


def test_leading_width_is_smooth_where_a_trailing_tail_makes_the_full_width_jump():
    """A hump followed by a tail whose first minimum sits near the 5 % level: the full
    5 % width jumps when the minimum crosses it; the doubled leading half-width does
    not move (and equals the full width of the bare symmetric hump)."""
    t = np.linspace(0, 1, 20001)
    bare = np.cos(np.clip((t - 0.3) / 0.1, -0.5 * np.pi, 0.5 * np.pi)) ** 4
    h0 = first_hump(t, bare, 0.2)
    full0 = hump_width(t, bare, h0, 0.05)
    assert hump_width(t, bare, h0, 0.05, "leading") == pytest.approx(full0, rel=1e-4)
    widths = {"both": [], "leading": []}
    for tail in (0.06, 0.1):  # the minimum before the tail: below / above 5 %
        y = bare + tail * np.exp(-((t - 0.43) / 0.03) ** 2)
        h = first_hump(t, y, 0.2)
        for edge in widths:
            widths[edge].append(hump_width(t, y, h, 0.05, edge))
    assert abs(widths["both"][1] / widths["both"][0] - 1) > 0.1
    assert widths["leading"][1] == pytest.approx(widths["leading"][0], rel=1e-3)


def test_unknown_configuration_is_a_scene_error():
    with pytest.raises(SceneError, match="config"):
        ch2.particle_of("S-S", 0.1, CHAIN)


def test_nonpositive_zeta_is_a_scene_error():
    with pytest.raises(SceneError, match="zeta"):
        ch2.particle_of("S-W", -0.1, CHAIN)


def test_unknown_material_is_a_scene_error():
    bad = dict(CHAIN, strong={"material": "unobtainium"})
    with pytest.raises(SceneError, match="material"):
        ch2.particle_of("S-W", 0.1, bad)


def test_particle_of_sandwich_geometry():
    p = ch2.particle_of("W-S-W", 0.5, CHAIN)
    R, r2, r3 = p.radii
    assert r3 == pytest.approx(0.01905 / 2)
    assert (r2 - R) / R == pytest.approx(0.5)
    assert r3 - r2 == pytest.approx(R)
    assert p.rule == "weak_shell"


def test_table1_from_config(tmp_path):
    rows = [{"configuration": "S-W", "shell": "steel_ch2", "core": "nylon_ch2",
             "a": 0.01905, "zeta": 0.55, "count": 14}]
    df = F.table1(rows, tmp_path / "t1")
    assert df["a = l (mm)"].iloc[0] == pytest.approx(19.05)
    assert (tmp_path / "t1.md").is_file() and (tmp_path / "t1.csv").is_file()


def test_the_two_readings_of_the_first_peak():
    """A hump with a shoulder above the threshold: its maximum is the second peak, its
    first local maximum the first; a single-peaked hump gives both the same."""
    from granular.measures.humps import reading

    t = np.linspace(0, 1, 4001)
    two = 0.8 * np.exp(-((t - 0.30) / 0.03) ** 2) + 1.0 * np.exp(-((t - 0.38) / 0.03) ** 2)
    h = first_hump(t, two, 0.2)
    assert h.t_first_max < h.t_peak
    assert h.first_max < h.peak
    assert reading(h, "hump_max") == (h.t_peak, h.peak)
    assert reading(h, "first_max") == (h.t_first_max, h.first_max)
    one = np.exp(-((t - 0.3) / 0.03) ** 2)
    g = first_hump(t, one, 0.2)
    assert (g.t_first_max, g.first_max) == (g.t_peak, g.peak)
    with pytest.raises(ValueError, match="reading"):
        reading(g, "largest")
