"""Bounded input reading, atomic interruptible writes, the progress line and the
config index checks, tested in-process (the CLI end to end is in test_hostile.py)."""

from __future__ import annotations

import contextlib
import copy
import io
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest
import yaml

from granular.base.errors import OutputError, SceneError
from granular.base.safety import Limits, escape, load_yaml, read_text, show
from granular.io.atomic import TEMP_SUFFIX, check_output, write_atomic
from granular.studies import ch1, ch2, ch3

REPO = Path(__file__).resolve().parents[2]


# ----------------------------------------------------------------------------- YAML bounds
def test_bounded_loader_reads_the_repository_files_like_safe_load():
    files = [REPO / "examples" / "steel_chain.yaml", *sorted((REPO / "config").glob("*.yaml"))]
    assert len(files) >= 5
    for f in files:
        text = f.read_text()
        assert load_yaml(text, str(f), Limits(max_bytes=1 << 24)) == yaml.safe_load(text), f


def test_anchors_within_the_bounds_are_allowed():
    text = ("m: &steel {E: 2.0e+11, rho: 7800, nu: 0.3}\n"
            "a: *steel\nb: [*steel, *steel]\n")
    assert load_yaml(text, "s") == yaml.safe_load(text)


def _flat(n: int) -> str:
    return "[" + ", ".join(["1"] * (n - 1)) + "]"  # n nodes: the list and n - 1 scalars


def test_node_bound_is_exact_and_counts_alias_expansion():
    lim = Limits(max_nodes=50)
    assert len(load_yaml(_flat(50), "s", lim)) == 49
    with pytest.raises(SceneError, match="more than 50 YAML nodes"):
        load_yaml(_flat(51), "s", lim)
    # 1 mapping + key/value pairs; each alias use counts its 11-node list again
    doc = "a: &x " + _flat(11) + "\n" + "".join(f"k{i}: *x\n" for i in range(3))
    # mapping 1 + 4 keys + 11 + 3 x 11 = 49 nodes
    assert load_yaml(doc, "s", Limits(max_nodes=49))["k2"] == [1] * 10
    with pytest.raises(SceneError, match="nested aliases"):
        load_yaml(doc, "s", Limits(max_nodes=48))


def test_depth_bound_is_exact_and_counts_through_aliases():
    lim = Limits(max_depth=5)
    assert load_yaml("[" * 5 + "]" * 5, "s", lim) == [[[[[]]]]]
    with pytest.raises(SceneError, match="nested more than 5"):
        load_yaml("[" * 6 + "]" * 6, "s", lim)
    deep = "a: &x [[[[1]]]]\nb: [[*x]]\n"  # b nests the 4-deep list 2 levels further
    with pytest.raises(SceneError, match="nested more than 5"):
        load_yaml(deep, "s", lim)


def test_scalar_and_integer_bounds_name_the_line():
    with pytest.raises(SceneError, match=r"line 2, .*a text of 11 characters; at most 10"):
        load_yaml("a: 1\nb: xxxxxxxxxxx\n", "s", Limits(max_scalar=10))
    with pytest.raises(SceneError, match="integer of 31 digits; at most 30"):
        load_yaml("n: " + "1" * 31, "s")
    assert load_yaml("n: " + "1" * 30, "s")["n"] == int("1" * 30)
    assert load_yaml("n: -1_000", "s")["n"] == -1000


def test_read_text_refuses_size_binary_and_encoding(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_bytes(b"a: 1\n" * 10)
    assert read_text(p, "scene", Limits(max_bytes=50)) == "a: 1\n" * 10
    with pytest.raises(SceneError, match="51 bytes; at most 50"):
        p.write_bytes(b"a: 1\n" * 10 + b"\n")
        read_text(p, "scene", Limits(max_bytes=50))
    p.write_bytes(b"a: \xe9\n")
    with pytest.raises(SceneError, match=r"not UTF-8 text \(byte 0xe9 at offset 3\)"):
        read_text(p, "scene")
    p.write_bytes(b"a: 1\x00")
    with pytest.raises(SceneError, match="binary"):
        read_text(p, "scene")


def test_escape_and_show_make_one_printable_line():
    assert escape("a\x1b[2Jb\nc\u202ed\x00") == "a\\x1b[2Jb\\x0ac\\u202ed\\x00"
    assert escape("é ü 漢字") == "é ü 漢字"  # printable text stays as it is
    assert len(escape("x" * 10_000, 50)) <= 53
    assert show(10**5000).startswith("<an integer of")
    assert show(2.5) == "2.5" and show("ab") == "'ab'"
    lst: list = []
    lst.append(lst)
    assert show(lst) == "[[...]]"


# ----------------------------------------------------------------------------- writes
def _previous(tmp_path: Path) -> Path:
    p = tmp_path / "out.nc"
    p.write_bytes(b"previous")
    return p


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(TEMP_SUFFIX))


def test_interrupt_during_an_isolated_write_kills_the_writer_at_once(tmp_path):
    target = _previous(tmp_path)

    def slow_writer(tmp: str) -> None:
        with open(tmp, "wb") as fh:
            for _ in range(600):  # 60 s unless killed
                fh.write(b"x" * 100_000)
                fh.flush()
                time.sleep(0.1)

    def interrupt(_signum, _frame):
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, 0.5)
    t0 = time.perf_counter()
    try:
        with pytest.raises(KeyboardInterrupt):
            write_atomic(slow_writer, target, isolate=True)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert time.perf_counter() - t0 < 1.5
    assert target.read_bytes() == b"previous"
    assert _leftovers(tmp_path) == []


def test_a_signal_during_the_replacement_waits_until_it_is_recorded(tmp_path):
    target = _previous(tmp_path)

    class Stop(Exception):
        pass

    def handler(_signum, _frame):
        raise Stop

    seen = []

    def replaced() -> None:
        # to this thread, which holds the signal back until the record below is made; a
        # process-wide kill may go to another thread (MPI, BLAS pools) and not be held
        signal.pthread_kill(threading.get_ident(), signal.SIGTERM)
        seen.append(target.read_bytes())

    old = signal.signal(signal.SIGTERM, handler)
    try:
        with pytest.raises(Stop):
            write_atomic(lambda tmp: Path(tmp).write_bytes(b"new"), target, isolate=False,
                         on_replaced=replaced)
    finally:
        signal.signal(signal.SIGTERM, old)
    assert seen == [b"new"] and target.read_bytes() == b"new"
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("isolate", [True, False])
def test_writer_errors_leave_the_target_and_no_temp(tmp_path, isolate):
    target = _previous(tmp_path)

    def full_disk(tmp: str) -> None:
        Path(tmp).write_bytes(b"half")
        raise OSError(28, "No space left on device")

    with pytest.raises(OutputError, match="No space left on device"):
        write_atomic(full_disk, target, isolate=isolate)

    def buggy(tmp: str) -> None:
        Path(tmp).write_bytes(b"half")
        raise TypeError("an attribute netCDF cannot store")

    with pytest.raises((TypeError, RuntimeError), match="netCDF cannot store"):
        write_atomic(buggy, target, isolate=isolate)
    assert target.read_bytes() == b"previous"
    assert _leftovers(tmp_path) == []


def test_isolated_and_in_process_writes_give_the_same_file(tmp_path):
    def writer(tmp: str) -> None:
        Path(tmp).write_bytes(b"payload")

    a = write_atomic(writer, tmp_path / "a.nc", isolate=True)
    b = write_atomic(writer, tmp_path / "b.nc", isolate=False)
    assert a.read_bytes() == b.read_bytes() == b"payload"


def test_check_output_creates_nothing(tmp_path):
    (tmp_path / "s.yaml").write_text("x")
    before = sorted(tmp_path.iterdir())
    assert check_output(tmp_path / "new" / "deeper" / "o.nc") == tmp_path / "new" / "deeper" \
        / "o.nc"
    assert check_output(tmp_path / "o.nc", [("scene", tmp_path / "s.yaml")]) == \
        tmp_path / "o.nc"
    assert sorted(tmp_path.iterdir()) == before
    with pytest.raises(SceneError, match="scene file itself"):
        os.symlink(tmp_path / "s.yaml", tmp_path / "l.nc")
        check_output(tmp_path / "l.nc", [("scene", tmp_path / "s.yaml")])


@contextlib.contextmanager
def _tmpfs(folder: Path, options: str):
    """Mount a small tmpfs on ``folder`` (root only; skips the test otherwise)."""
    if os.geteuid() != 0:
        pytest.skip("needs root to mount a small filesystem")
    folder.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)],
                       capture_output=True)
    if r.returncode != 0:
        pytest.skip("no permission to mount a filesystem here")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=True)


def test_read_only_folder_is_an_io_error(tmp_path):
    if os.geteuid() == 0:  # root writes through permission bits: use a read-only mount
        ctx = _tmpfs(tmp_path / "ro", "ro,size=1m")
    else:
        (tmp_path / "ro").mkdir(mode=0o555)
        ctx = contextlib.nullcontext(tmp_path / "ro")
    with ctx as ro:
        with pytest.raises(OutputError, match=r"cannot create a file in .*(Read-only|denied)"):
            check_output(ro / "o.nc")
        with pytest.raises(OutputError):
            write_atomic(lambda tmp: Path(tmp).write_bytes(b"x"), ro / "o.nc")


def test_full_disk_during_the_write_keeps_the_old_file_and_leaves_no_temp(tmp_path):
    import numpy as np
    import xarray as xr

    from granular.io.dataset import write_netcdf

    with _tmpfs(tmp_path / "small", "size=256k") as small:
        target = _previous(small)
        ds = xr.Dataset({"x": ("t", np.arange(100_000.0))})  # 800 kB
        check_output(target)  # a small probe fits: the run would start
        # HDF5 reports ENOSPC as "NetCDF: HDF error": an I/O failure (CLI exit status 4)
        with pytest.raises(OutputError, match="netCDF library failed writing .* MB free"):
            write_netcdf(ds, target)
        assert target.read_bytes() == b"previous"
        assert sorted(p.name for p in small.iterdir()) == ["out.nc"]


# ----------------------------------------------------------------------------- progress
class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


class _Clock:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def _progress(stream):
    from granular.cli import _Progress

    p = _Progress(stream)
    clock = _Clock()
    p._clock = clock
    p.start = p.pass_start = clock.t
    return p, clock


def test_progress_line_only_on_a_terminal_after_two_seconds():
    tty = _Tty()
    p, clock = _progress(tty)
    clock.t += 1.0
    p(100, 1000)
    assert tty.getvalue() == ""  # a short run stays silent
    clock.t += 3.0
    p(500, 1000)
    line = tty.getvalue()
    assert line.startswith("\rgranular: 500/1000 steps (50 %), ETA 4 s")
    clock.t += 0.1
    p(510, 1000)
    assert tty.getvalue() == line  # redrawn at most every 0.25 s
    p.close()
    assert tty.getvalue().endswith("\r\x1b[K")
    pipe = io.StringIO()
    q, clock = _progress(pipe)
    clock.t += 10.0
    q(500, 1000)
    q.close()
    assert pipe.getvalue() == ""


def test_progress_says_when_a_run_is_repeated():
    tty = _Tty()
    p, clock = _progress(tty)
    clock.t += 3.0
    p(900, 1000)
    clock.t += 1.0
    p(100, 2000)  # refinement: a second pass with a finer step
    clock.t += 1.0
    p(1100, 2000)
    assert "pass 2, finer step" in tty.getvalue()


# ----------------------------------------------------------------------------- config
def _config(chapter: str) -> dict:
    return yaml.safe_load((REPO / "config" / f"{chapter}.yaml").read_text())[chapter]


CHAPTERS = {"ch1": ch1, "ch2": ch2, "ch3": ch3}


@pytest.mark.parametrize("chapter", ["ch1", "ch2", "ch3"])
def test_repository_configs_pass_the_index_checks(chapter):
    CHAPTERS[chapter].check_config(_config(chapter))


BAD_INDICES = [
    ("ch1", ("solitary", "probes"), [10, 20, 30, 4000], "ch1.solitary.probes[3]", "[1, 50]"),
    ("ch1", ("solitary", "probes"), [10], "ch1.solitary.probes", "at least two"),
    ("ch1", ("speed_sweep", "probes"), [60, 120], "ch1.speed_sweep.probes[1]", "[1, 119]"),
    ("ch1", ("speed_sweep", "probes"), [100, 60], "ch1.speed_sweep.probes", "increasing"),
    ("ch1", ("shock", "probe"), 100, "ch1.shock.probe", "[0, 99]"),
    ("ch1", ("shock", "probe_upstream"), 60, "ch1.shock.probe_upstream", "below"),
    ("ch2", ("chain", "probes"), [50, 101], "ch2.chain.probes[1]", "[1, 100]"),
    ("ch2", ("references", "speed_pairs"), [[1, 4], [80, 200]],
     "ch2.references.speed_pairs[1][1]", "[1, 100]"),
    ("ch2", ("validation", "sensors"), [1, 4, 15], "ch2.validation.sensors[2]", "[1, 14]"),
    ("ch2", ("maps", "region"), [10, 100], "ch2.maps.region[1]", "[1, 99]"),
    ("ch3", ("sensor", "sensors"), [5, 20], "ch3.sensor.sensors[1]", "[1, 19]"),
    ("ch3", ("groups", "wave_probes"), [3, 11], "ch3.groups.wave_probes[1]", "[1, 10]"),
    ("ch3", ("decay", "contacts"), [5, 21], "ch3.decay.contacts[1]", "[1, 20]"),
    ("ch3", ("decay", "gap", "after"), 20, "ch3.decay.gap.after", "[1, 19]"),
    ("ch3", ("decay", "contacts"), [5, True], "ch3.decay.contacts[1]", "integer"),
]


@pytest.mark.parametrize("chapter, path, value, key, allowed", BAD_INDICES)
def test_out_of_range_indices_are_named(chapter, path, value, key, allowed):
    cfg = copy.deepcopy(_config(chapter))
    node = cfg
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    with pytest.raises(SceneError) as exc:
        CHAPTERS[chapter].check_config(cfg)
    # the key within the chapter's block (the workflow names the chapter in front)
    assert f"{chapter}.{exc.value.key}" == key and allowed in exc.value.message


def test_progress_lines_on_a_pipe_at_a_fixed_interval():
    """Not a terminal (a log file, a pipe, a batch system): full lines, the first
    PROGRESS_LINE_SECONDS after the start, then one per interval; nothing to erase."""
    from granular.cli import PROGRESS_LINE_SECONDS

    pipe = io.StringIO()
    p, clock = _progress(pipe)
    clock.t += PROGRESS_LINE_SECONDS - 1.0
    p(100, 20_000_000)
    assert pipe.getvalue() == ""
    clock.t += 2.0
    p(1_000_000, 20_000_000)
    clock.t += 1.0
    p(1_100_000, 20_000_000)  # within the interval: no line
    clock.t += PROGRESS_LINE_SECONDS
    p(2_000_000, 20_000_000)
    p.close()
    lines = pipe.getvalue().splitlines()
    # ETA = elapsed (1 - f) / f: 31 s x 19 = 589 s, then 62 s x 9 = 558 s
    assert lines == ["granular: 1e+06/2e+07 steps (5 %), ETA 9.8 min",
                     "granular: 2e+06/2e+07 steps (10 %), ETA 9.3 min"], lines
    assert "\r" not in pipe.getvalue() and "\x1b" not in pipe.getvalue()


# ----------------------------------------------------------------------------- run bounds
def _chain(n: int = 8, v: float = 0.3, **extra):
    from granular import load_materials, sphere_chain

    return sphere_chain(load_materials()["steel_t2"], n, 0.01, v, wall=True, **extra)


def test_run_bounds_refuse_before_the_run_with_the_checks_message():
    from granular.base.errors import RunRefused
    from granular.core.settings import Numerics, Record
    from granular.numerics.integrate import choose_dt, run, run_bounds

    s = _chain(1000)
    rec = Record(links=(), bodies=(), fields=())
    num = Numerics(max_work=1e6)
    dt, _ = choose_dt(s, 1e-3, num)
    with pytest.raises(RunRefused) as via_bounds:
        run_bounds(s, 1e-3, rec, num, dt)
    with pytest.raises(RunRefused) as via_run:
        run(s, 1e-3, rec, num)
    assert str(via_bounds.value) == str(via_run.value)
    msg = str(via_bounds.value)
    assert "body-steps (1.99e+04 steps of 1e+03 bodies" in msg and "max_work 1e+06" in msg
    b = run_bounds(s, 1e-3, rec, Numerics(), dt)
    assert b.nsteps == 19919 and b.work == 19919 * 1002 and b.record_bytes == 8.0 * 19920


def test_a_scene_raises_max_work():
    from granular.base.errors import SceneError
    from granular.core.settings import MAX_WORK
    from granular.scene.build import build_scene

    base = {"particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                           "count": 2}],
            "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
                        "velocity": 0.3}, "duration": 1e-4}
    assert build_scene(base).numerics.max_work == MAX_WORK
    assert build_scene({**base, "numerics": {"max_work": 1e13}}).numerics.max_work == 1e13
    with pytest.raises(SceneError, match=r"numerics.max_work: must be in \[1.0, 1e\+18\]"):
        build_scene({**base, "numerics": {"max_work": 0}})
    # the bound refuses a run, it does not change one: the scene's hash ignores it
    assert build_scene(base).hash == build_scene(
        {**base, "numerics": {"max_work": 1e13}}).hash


def test_chunk_boundaries_do_not_move_a_number(monkeypatch):
    """Chunks are sized by wall time (and now by work), so their boundaries must not
    change the integration: single-step chunks against the default, bitwise."""
    import numpy as np

    from granular.core.settings import Record
    from granular.numerics import integrate

    s = _chain(30, dashpot=np.full(31, 0.5))
    rec = Record(links=(5, 30), bodies=(3, 20), fields=("contact_force", "velocity"))
    a = integrate.run(s, 2e-4, rec)
    monkeypatch.setattr(integrate, "_FIRST_CHUNK_WORK", 1)
    monkeypatch.setattr(integrate, "CHUNK_SECONDS", 1e-12)
    b = integrate.run(s, 2e-4, rec)
    assert a.nsteps == b.nsteps > 1000
    for name in ("contact_force", "velocity", "peak_force", "peak_force_time", "energy",
                 "u", "v", "dmax"):
        assert getattr(a, name).tobytes() == getattr(b, name).tobytes(), name


# ----------------------------------------------------------------------------- validity
def test_validity_limits_of_each_kind():
    import math

    import numpy as np

    from granular.laws import registry
    from granular.laws.contact import tabulated
    from granular.numerics.integrate import validity_limits

    s = _chain(4)
    lim = validity_limits(s, s.links())
    # Hertz: a/R = 0.1 is an approach of 1 % of the centre distance at touch
    assert np.allclose(lim, 0.01 * s.spacing, rtol=1e-15)
    assert registry.by_name("hertz").valid_strain == 0.01
    assert registry.by_name("power").valid_strain == 0.1
    assert registry.by_name("bond").valid_strain == 0.1
    assert math.isinf(registry.by_name("tabulated").valid_strain)
    assert math.isinf(registry.by_name("lantern").valid_strain)
    for k in registry.kinds():
        assert k.validity, k.name  # every kind says where it holds and why
    # a tabulated law: its calibrated range, whatever the size
    t = s.with_laws([tabulated([0.0, 2e-5, 5e-5], [0.0, 10.0, 40.0])] * s.n_links)
    assert np.all(validity_limits(t, t.links()) == 5e-5)
    # a length scale of the system's own replaces the spacing
    t2 = type(s)(**{**{f: getattr(s, f) for f in ("mass", "u0", "v0", "left", "right",
                                                  "gap", "spacing", "kind", "P", "S0")},
                   "length_scale": np.full(s.n_links, 1e-3)})
    assert np.allclose(validity_limits(t2, t2.links()), 1e-5, rtol=1e-15)


def test_beyond_the_law_warns_and_records_a_pass_through_is_refused(caplog):
    import logging

    import numpy as np

    from granular.base.errors import RunRefused
    from granular.core.settings import Record
    from granular.io.dataset import to_dataset
    from granular.numerics.integrate import run

    rec = Record(links=None, bodies=(), fields=())
    ok = run(_chain(8, 0.3), 2e-4, rec)
    assert ok.beyond_validity.size == 0 and 0.0 < ok.validity_ratio < 0.1
    with caplog.at_level(logging.WARNING, logger="granular.run"):
        hot = run(_chain(8, 300.0), 2e-4, rec)
    assert hot.beyond_validity.size == hot.system.n_links
    assert 10.0 < hot.validity_ratio < 100.0
    [msg] = [r.getMessage() for r in caplog.records]
    assert msg.startswith(f"{hot.system.n_links} link(s) beyond the range their law holds")
    assert "a/R = 0.1" in msg
    ds = to_dataset(hot)
    assert ds.attrs["links_beyond_validity"] == hot.system.n_links
    assert ds.attrs["validity_ratio_max"] == hot.validity_ratio
    assert ds.attrs["links_beyond_calibrated_range"] == 0  # the tabulated count, as before
    with pytest.raises(RunRefused, match=r"passed through each other: its approach "
                                         r"reached .* % of the link's size"):
        run(_chain(8, 1.0e4), 2e-4, rec)
    # a run with check=False still returns (only tests of the checks turn it off)
    wild = run(_chain(8, 1.0e4), 2e-4, rec, check=False)
    assert np.max(wild.dmax / wild.system.link_size) >= 1.0


def test_a_zero_stiffness_law_under_load_is_refused():
    """A tabulated law of zero force everywhere (refused in scene files; here built in
    Python) lets the striker pass through the particles: refused after the run."""
    from granular.base.errors import RunRefused
    from granular.core.settings import Record
    from granular.laws.contact import tabulated
    from granular.numerics.integrate import run

    s = _chain(4)
    z = s.with_laws([tabulated([0.0, 1e-3], [0.0, 0.0])] * s.n_links)
    # 0.2 s: the striker (0.3 m/s) travels 3 diameters through particle 1
    with pytest.raises(RunRefused, match=r"link 0 \(b0-b1\) passed through each other"):
        run(z, 0.2, Record(links=None, bodies=(), fields=()))


@pytest.mark.parametrize("case", ["striker away", "onsite 1e15"])
def test_checks_that_saw_nothing_say_so(case):
    import numpy as np

    from granular.core.settings import Record
    from granular.io.dataset import to_dataset
    from granular.numerics.integrate import run

    if case == "striker away":
        s = _chain(4, -0.3)
    else:
        s = _chain(4, 0.3, onsite_rate=np.full(6, 1e15))
    res = run(s, 2e-4, Record(links=None, bodies=(), fields=()))
    assert res.energy_error == 0.0 and res.stability_margin == float("inf")
    assert res.links_closed == 0 and res.nothing_tested == "no contact formed"
    assert to_dataset(res).attrs["checks_note"] == "no contact formed"
    assert run(_chain(4), 2e-4, Record(links=None, bodies=(), fields=())
               ).nothing_tested is None
