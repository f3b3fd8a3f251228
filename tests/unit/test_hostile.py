"""Hostile input, output paths and signals against ``granular run`` / ``granular check``.

Every case runs the real command line in a subprocess and asserts docs/scenes.md's
promises: the exit status of its kind (2 input, 3 numerical refusal, 4 I/O, 130/143
signals), exactly one line on stderr starting with ``granular:``, no traceback, control
characters escaped, nothing written, an existing output byte-identical, no temporary
file left, and bounded wall time and peak memory (``os.wait4`` rusage of the child).

The cases are generated here (YAML bombs, binary files, wrong types, extreme numbers,
bad output paths); the subprocesses run a few at a time in a module fixture, so the
module takes well under a minute.
"""

from __future__ import annotations

import os
import re
import signal
import stat
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
SRC = REPO / "src"

GOOD = {
    "name": "hostile",
    "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 8}],
    "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "velocity": 0.3},
    "end": {"type": "wall"},
    "duration": 2.0e-4,
    "record": {"particles": [4], "contacts": [4], "series": ["velocity"]},
}
GOOD_TEXT = yaml.safe_dump(GOOD, sort_keys=False)
PREVIOUS = b"previous results \x00\x01 must survive"

# bounds of every case: a failure that comes before the numerical core (file and YAML
# checks) must also stay clear of numba's import (about 150 MB)
LIGHT_MB, HEAVY_MB = 120, 600
LIGHT_S, HEAVY_S = 10.0, 40.0


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(SRC) + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("GRANULAR_MATERIALS", None)
    return env


@dataclass
class Result:
    rc: int
    stdout: str
    stderr: str
    seconds: float
    max_rss_mb: float


# The child reports its own peak resident memory (VmHWM of its process image, counted
# from exec) at exit: the rusage of a forked child also counts the parent's memory at the
# fork, which in a long pytest session is hundreds of MB.
_RUNNER = """\
import atexit, os, runpy, sys
def _peak():
    with open("/proc/self/status") as f:
        kb = next(int(ln.split()[1]) for ln in f if ln.startswith("VmHWM:"))
    with open(os.environ["GRANULAR_TEST_PEAK"], "w") as f:
        f.write(str(kb))
atexit.register(_peak)
sys.argv = ["granular", *sys.argv[1:]]
runpy.run_module("granular.cli", run_name="__main__", alter_sys=True)
"""


def cli(*args: object, cwd: Path, timeout: float = 120.0) -> Result:
    """Run the CLI (as ``python -m granular.cli ARGS``) and measure its wall time and
    peak memory."""
    import tempfile

    fd, peak_file = tempfile.mkstemp(prefix="granular-peak-")
    os.close(fd)
    env = _env()
    env["GRANULAR_TEST_PEAK"] = peak_file
    use_proc = Path("/proc/self/status").exists()
    cmd = [sys.executable, "-c", _RUNNER] if use_proc else [sys.executable, "-m",
                                                            "granular.cli"]
    t0 = time.perf_counter()
    p = subprocess.Popen([*cmd, *map(str, args)], cwd=cwd, env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    timer = threading.Timer(timeout, p.kill)
    timer.start()
    try:
        out, err = p.stdout.read(), p.stderr.read()
        _, status, usage = os.wait4(p.pid, 0)
    finally:
        timer.cancel()
    p.returncode = os.waitstatus_to_exitcode(status)
    seconds = time.perf_counter() - t0
    try:
        peak_mb = int(Path(peak_file).read_text()) / 1024.0 if use_proc else \
            usage.ru_maxrss / 1024.0
    except ValueError:  # the child died before reporting
        peak_mb = float("inf")
    finally:
        os.unlink(peak_file)
    return Result(p.returncode, out.decode(errors="replace"), err.decode(errors="replace"),
                  seconds, peak_mb)


def one_line(r: Result) -> str:
    lines = r.stderr.splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got {r.stderr!r}"
    line = lines[0]
    assert line.startswith("granular: "), line
    assert "Traceback" not in r.stderr
    assert not any(ord(c) < 32 or 0x7f <= ord(c) < 0xa0 for c in line), repr(line)
    assert "\u202e" not in line
    return line


# ----------------------------------------------------------------------------- cases
def _bomb(levels: int, width: int = 9, key: str = "name") -> str:
    lines = [f"l0: &l0 [{', '.join(['lol'] * width)}]"]
    for k in range(1, levels):
        lines.append(f"l{k}: &l{k} [{', '.join([f'*l{k - 1}'] * width)}]")
    return "\n".join(lines) + f"\n{key}: *l{levels - 1}\n"


def _with(text: str, line: str) -> str:
    return text + line + "\n"


def _mod(path: tuple, value: object) -> str:
    """GOOD with one entry replaced (or added), as YAML text."""
    import copy

    sc = copy.deepcopy(GOOD)
    node = sc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return yaml.safe_dump(sc, sort_keys=False)


P0 = ("particles", 0)


def _replace(old: str, new: str) -> str:
    assert old in GOOD_TEXT
    return GOOD_TEXT.replace(old, new, 1)


@dataclass
class Case:
    """A scene file (text or bytes) and the promised outcome."""

    content: str | bytes | None
    code: int
    says: str  # a piece of the one-line message (the key or path named)
    cmd: str = "run"
    args: tuple = ()
    heavy: bool = False  # the refusal needs the numerical core (time step, run)
    name: str = "scene.yaml"


# Scenes that `granular check` once passed (exit 0) and `granular run` refused (exit 3):
# check now applies the same bounds with the same one-line message
# (test_check_and_run_refuse_alike); name -> (scene text, a piece of the message)
_REC_ALL = ("record:\n  particles:\n  - 4\n  contacts:\n  - 4\n  series:\n  - velocity\n",
            "record:\n  particles: all\n  contacts: all\n"
            "  series: [contact_force, velocity, displacement]\n")
BOUNDS: dict[str, tuple[str, str]] = {
    "dt 1e-300": (_mod(("numerics",), {"dt": 1e-300}), "needs 2e+296 steps"),
    "particle mass 1e-30 kg": (_mod(P0 + ("mass",), 1e-30), "numerics.max_steps"),
    "dashpot 1e15": (_mod(("damping",), {"dashpot": 1e15}), "numerics.max_steps"),
    "duration 1e3 s": (_mod(("duration",), 1e3), "numerics.max_steps"),
    "near-vertical tabulated law": (
        # 4.4e8 steps of 4.6e-13 s, each one recorded (the GOOD scene records every step)
        _mod(P0 + ("contact",), {"law": "tabulated", "approach": [0.0, 1e-12],
                                 "force": [0.0, 1e6]}), "numerics.max_record_bytes"),
    "10^5 particles, record all": (_mod(P0 + ("count",), 100_000).replace(*_REC_ALL),
                                   "numerics.max_record_bytes"),
    "10^5 particles for 1 s": (
        _mod(P0 + ("count",), 100_000).replace("duration: 0.0002", "duration: 1.0"),
        "numerics.max_work"),
}

BIG_INT = "9" * 5000
CASES: dict[str, Case] = {
    # resource bounds, before anything is interpreted
    "billion laughs in name (706 bytes)": Case(_bomb(9), 2, "expands to more than"),
    "alias bomb, 582 bytes": Case(_bomb(7, 8), 2, "expands to more than"),
    "alias bomb in particles": Case(_bomb(8, key="particles"), 2, "expands"),
    "recursive alias": Case(_with(GOOD_TEXT, "description: &a [*a]"), 2, "recursive"),
    "nesting 5000 deep": Case("name: " + "[" * 5000 + "]" * 5000, 2, "nested more than"),
    "nesting via flow mappings": Case("name: " + "{a: " * 200 + "1" + "}" * 200, 2, "nested"),
    "file of 2 MB": Case(GOOD_TEXT + ("# padding\n" * 210_000), 2, "bytes; at most"),
    "scalar of 20000 characters": Case(_with(GOOD_TEXT, "description: " + "x" * 20_000), 2,
                                       "a text of 20000 characters"),
    "name of 5000 characters": Case(_mod(("name",), "n" * 5000), 2,
                                    "name: must be at most 200"),
    "name is a list": Case(_mod(("name",), ["a", "b"]), 2, "name: must be text"),
    "integer of 5000 digits": Case(_replace("count: 8", f"count: {BIG_INT}"), 2,
                                   "integer of 5000 digits"),
    "integer of 40 digits": Case(_replace("count: 8", "count: " + "1" * 40), 2, "digits"),
    "hex integer of 60 digits": Case(_replace("count: 8", "count: 0x" + "f" * 60), 2, "digits"),
    # not YAML text
    "binary file": Case(bytes(range(256)) * 8, 2, "binary"),
    "non-UTF-8 (latin-1)": Case(GOOD_TEXT.replace("hostile", "h\xe9t\xe9").encode("latin-1"),
                                2, "not UTF-8"),
    "UTF-16 with BOM": Case(GOOD_TEXT.encode("utf-16"), 2, "binary"),
    "gzip magic": Case(b"\x1f\x8b\x08\x00" + b"\xff" * 100, 2, "binary"),
    "Windows-1252 bytes": Case(b"name: \x93quoted\x94\n", 2, "not UTF-8 text (byte 0x93"),
    "empty file": Case("", 2, "scene: must be a mapping"),
    "top-level list": Case("- 1\n- 2\n", 2, "scene: must be a mapping"),
    "two documents": Case(GOOD_TEXT + "---\n" + GOOD_TEXT, 2, "another document"),
    "python object tag": Case(_with(GOOD_TEXT, "x: !!python/object/apply:os.system [ls]"),
                              2, "constructor"),
    "unclosed flow": Case("particles: [unclosed", 2, "not valid YAML"),
    "terminal escape in a key": Case(_with(GOOD_TEXT, '"\\e]0;pwned\\a\\e[2J": 1'), 2,
                                     "unknown key"),
    "bidi override in name": Case(_mod(("name",), "ab\u202ecd"), 2, "name: must be one line"),
    "newline in name": Case(_mod(("name",), "a\nb"), 2, "name: must be one line"),
    # wrong types and silent acceptance
    "gaps: 5": Case(_with(GOOD_TEXT, "gaps: 5"), 2, "gaps: must be a list"),
    "gaps: true": Case(_with(GOOD_TEXT, "gaps: true"), 2, "gaps: must be a list"),
    "gaps: 0": Case(_with(GOOD_TEXT, "gaps: 0"), 2, "gaps: must be a list"),
    "gaps: a mapping": Case(_with(GOOD_TEXT, "gaps: {after: 2, size: 1e-4}"), 2, "gaps"),
    "gap after the last particle": Case(_mod(("gaps",), [{"after": 8, "size": 1e-4}]), 2,
                                        "gaps[0].after", heavy=True),
    "particles: text": Case(_mod(("particles",), "x"), 2, "particles: must be a non-empty",
                            heavy=True),
    "material with integer keys": Case(_mod(P0 + ("material",), {1: 2, "E": 1e9}), 2,
                                       "particles[0].material.1: unknown key", heavy=True),
    "record interval 1e-15 s": Case(_mod(("record", "interval"), 1e-15), 2,
                                    "record.interval", heavy=True),
    "record interval 1e-15 s (check)": Case(_mod(("record", "interval"), 1e-15), 2,
                                            "record.interval", cmd="check", heavy=True),
    "duration .nan": Case(_mod(("duration",), float("nan")), 2, "duration", heavy=True),
    "duration .inf": Case(_mod(("duration",), float("inf")), 2, "duration", heavy=True),
    "velocity -0.0": Case(_mod(("striker", "velocity"), -0.0), 2, "striker.velocity",
                          heavy=True),
    "count 10**6 + 1": Case(_mod(P0 + ("count",), 10**6 + 1), 2, "particles[0].count",
                            heavy=True),
    "count as 1e400 text": Case(_mod(P0 + ("count",), "1e400"), 2, "particles[0].count",
                                heavy=True),
    "mass 1e29 kg": Case(_mod(P0 + ("mass",), 10**29), 2, "particles[0].mass", heavy=True),
    "diameter 10**25 (int)": Case(_mod(P0 + ("diameter",), 10**25), 2,
                                  "particles[0].diameter", heavy=True),
    # beyond any contact law: bounded input (the scene's own ranges)
    "velocity 1e300 (run)": Case(_mod(("striker", "velocity"), 1e300), 2,
                                 "striker.velocity: must be in [-10000.0, 10000.0]",
                                 heavy=True),
    "velocity 1e300 (check)": Case(_mod(("striker", "velocity"), 1e300), 2,
                                   "striker.velocity", cmd="check", heavy=True),
    "precompression 1e300 (run)": Case(_mod(("precompression",), 1e300), 2,
                                       "precompression: must be in [0.0, 1000000000000.0] (N)",
                                       heavy=True),
    "precompression 1e300 (check)": Case(_mod(("precompression",), 1e300), 2,
                                         "precompression", cmd="check", heavy=True),
    "velocity 1e150": Case(_mod(("striker", "velocity"), 1e150), 2, "striker.velocity",
                           heavy=True),
    # a key given twice (the loader refuses duplicates: granular.base.safety)
    "duration given twice": Case(_with(GOOD_TEXT, "duration: 1.0e-3"), 2,
                                 "the key 'duration' is given twice"),
    "duration given twice (check)": Case(_with(GOOD_TEXT, "duration: 1.0e-3"), 2,
                                         "the key 'duration' is given twice", cmd="check"),
    # a law that holds no load: the bodies would pass through each other
    "tabulated law of zero forces": Case(
        _mod(P0 + ("contact",), {"law": "tabulated", "approach": [0.0, 1e-3],
                                 "force": [0.0, 0.0]}), 2,
        "particles[0].contact.force: must rise above 0 N", heavy=True),
    # bodies passing through each other: refused after the run (exit 3)
    "velocity 1e4 m/s: centres pass each other": Case(
        _mod(("striker", "velocity"), 1.0e4), 3, "passed through each other", heavy=True),
    # check applies every bound run applies, with the same message (BOUNDS)
    **{f"{what} ({cmd})": Case(text, 3, says, cmd=cmd, heavy=True)
       for what, (text, says) in BOUNDS.items() for cmd in ("check", "run")},
    # the scene path itself
    "scene is a directory": Case(None, 2, "is a directory", args=(".",)),
    "scene does not exist": Case(None, 2, "file not found", args=("missing.yaml",)),
    "scene is /dev/zero": Case(None, 2, "not a regular file", args=("/dev/zero",)),
    "scene is a FIFO": Case("fifo", 2, "not a regular file"),
    # material tables
    "materials: a list": Case(GOOD_TEXT, 2, "materials", args=("--materials", "m.yaml")),
    "materials: binary": Case(GOOD_TEXT, 2, "binary", args=("--materials", "mbin.yaml")),
    "materials: alias bomb": Case(GOOD_TEXT, 2, "expands", args=("--materials", "mbomb.yaml")),
    "materials: missing": Case(GOOD_TEXT, 2, "not found", args=("--materials", "nope.yaml")),
    "materials: bad entry": Case(GOOD_TEXT, 2, "materials.steel_t2.E",
                                 args=("--materials", "mbad.yaml")),
    # arguments
    "no arguments": Case(None, 2, "arguments are required", cmd="run", args=("--",)),
    "unknown option": Case(GOOD_TEXT, 2, "unrecognized arguments", args=("--frobnicate",)),
}

# output paths (the scene is GOOD)
LONG = "x" * 300 + ".nc"
OUTPUTS: dict[str, tuple[str, int, str]] = {
    "output is the scene (.nc scene)": ("scene.nc", 2, "is the scene file itself"),
    "output is a symlink to the scene": ("link.nc", 2, "is the scene file itself"),
    "output is a hard link to the scene": ("hard.nc", 2, "is the scene file itself"),
    "output is the materials file": ("mat.nc", 2, "is the materials file itself"),
    "output under /proc": ("/proc/granular-out.nc", 4, "/proc"),
    "output under a regular file": ("plain.txt/out.nc", 4, "is a file, not a folder"),
    "output name too long": (LONG, 4, "at most 255"),
    "output folder too long": ("d" * 300 + "/out.nc", 4, "too long"),
    "output is a directory": ("adir.nc", 2, "is a directory"),
    "output is a FIFO": ("fifo.nc", 2, "not a regular file"),
    "output without .nc": ("out.txt", 2, "must end in .nc"),
    "output in /sys": ("/sys/granular-out.nc", 4, "/sys"),
    "output a symlink loop": ("loop.nc", 4, "symbolic link"),
}


def _prepare(tmp: Path, name: str, case: Case) -> list[str]:
    """Lay out the case's folder; return the command-line arguments."""
    tmp.mkdir(parents=True)
    (tmp / "out.nc").write_bytes(PREVIOUS)
    scene = tmp / case.name
    if case.content == "fifo":
        os.mkfifo(scene)
    elif isinstance(case.content, bytes):
        scene.write_bytes(case.content)
    elif case.content is not None:
        scene.write_text(case.content)
    (tmp / "m.yaml").write_text("- steel_t2\n- {E: 1}\n")
    (tmp / "mbin.yaml").write_bytes(b"\x00\x01\x02" * 100)
    (tmp / "mbomb.yaml").write_text(_bomb(9, key="steel_t2"))
    (tmp / "mbad.yaml").write_text("steel_t2: {E: -1, rho: 7800, nu: 0.3}\n")
    if case.args and case.args[0] != "--materials":
        if case.args == ("--",):
            return [case.cmd]
        if case.args[0].startswith("--"):
            return [case.cmd, case.name, *case.args] + (["-o", "out.nc"] if case.cmd == "run"
                                                         else [])
        return [case.cmd, *case.args] + (["-o", "out.nc"] if case.cmd == "run" else [])
    args = [case.cmd, case.name, *case.args]
    if case.cmd == "run":
        args += ["-o", "out.nc"]
    return args


def _prepare_output(tmp: Path, out: str) -> list[str]:
    tmp.mkdir(parents=True)
    (tmp / "out.nc").write_bytes(PREVIOUS)
    (tmp / "scene.yaml").write_text(GOOD_TEXT)
    (tmp / "scene.nc").write_text(GOOD_TEXT)
    (tmp / "link.nc").symlink_to("scene.yaml")
    os.link(tmp / "scene.yaml", tmp / "hard.nc")
    (tmp / "plain.txt").write_text("a file")
    (tmp / "adir.nc").mkdir()
    os.mkfifo(tmp / "fifo.nc")
    (tmp / "loop.nc").symlink_to("loop2.nc")
    (tmp / "loop2.nc").symlink_to("loop.nc")
    mats = REPO / "config" / "materials.yaml"
    (tmp / "mat.nc").write_bytes(mats.read_bytes())
    scene = "scene.nc" if out == "scene.nc" else "scene.yaml"
    extra = ["--materials", "mat.nc"] if out == "mat.nc" else []
    return ["run", scene, "-o", out, *extra]


def _snapshot(folder: Path) -> dict[str, bytes | str]:
    snap: dict[str, bytes | str] = {}
    for p in sorted(folder.rglob("*")):
        st = os.lstat(p)
        if stat.S_ISREG(st.st_mode):
            snap[str(p.relative_to(folder))] = p.read_bytes()
        else:
            snap[str(p.relative_to(folder))] = stat.filemode(st.st_mode)[0]
    return snap


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> dict[str, tuple[Result, dict, dict, Path]]:
    """Run every case (three at a time); keep the folder before and after."""
    root = tmp_path_factory.mktemp("hostile")
    jobs = {}
    for i, (name, case) in enumerate(CASES.items()):
        folder = root / f"c{i}"
        jobs[name] = (folder, _prepare(folder, name, case))
    for i, (name, (out, _, _)) in enumerate(OUTPUTS.items()):
        folder = root / f"o{i}"
        jobs[name] = (folder, _prepare_output(folder, out))

    def go(item):
        name, (folder, args) = item
        before = _snapshot(folder)
        r = cli(*args, cwd=folder, timeout=HEAVY_S * 2)
        return name, (r, before, _snapshot(folder), folder)

    with ThreadPoolExecutor(max_workers=3) as pool:
        out = dict(pool.map(go, jobs.items()))
    _table(out)
    return out


def _table(out: dict) -> None:
    """Every case's exit status, time, memory and line, for review (not asserted here):
    test-artifacts/hostile_cases.md."""
    rows = ["| case | exit | s | MB | stderr |", "|---|---|---|---|---|"]
    for name, (r, *_rest) in out.items():
        first = (r.stderr.splitlines() or [""])[0].replace("|", "\\|")[:160]
        rows.append(f"| {name} | {r.rc} | {r.seconds:.1f} | {r.max_rss_mb:.0f} | {first} |")
    art = REPO / "test-artifacts"
    art.mkdir(exist_ok=True)
    (art / "hostile_cases.md").write_text("\n".join(rows) + "\n")


def _promises(res: tuple[Result, dict, dict, Path], code: int, says: str, heavy: bool) -> str:
    r, before, after, folder = res
    assert r.rc == code, (r.rc, r.stderr)
    line = one_line(r)
    assert says in line, line
    assert r.stdout == ""
    # nothing written, nothing left: the folder is as it was, byte for byte
    assert after == before
    assert not list(folder.rglob("*.tmp")) and not list(folder.rglob("*granular-tmp"))
    assert r.seconds < (HEAVY_S if heavy else LIGHT_S), r.seconds
    assert r.max_rss_mb < (HEAVY_MB if heavy else LIGHT_MB), r.max_rss_mb
    return line


@pytest.mark.parametrize("name", list(CASES))
def test_hostile_scene(outcomes, name):
    case = CASES[name]
    _promises(outcomes[name], case.code, case.says, case.heavy)


@pytest.mark.parametrize("name", list(OUTPUTS))
def test_hostile_output_path(outcomes, name):
    out, code, says = OUTPUTS[name]
    _promises(outcomes[name], code, says, heavy=False)


def test_control_characters_are_escaped(outcomes):
    line = _promises(outcomes["terminal escape in a key"], 2, "unknown key", False)
    assert "\\x1b]0;pwned\\x07" in line
    line = _promises(outcomes["bidi override in name"], 2, "name", False)
    assert "\\u202e" in line


@pytest.mark.parametrize("what", list(BOUNDS))
def test_check_and_run_refuse_alike(outcomes, what):
    """``granular check`` said OK (exit 0, a 301-digit step count for dt 1e-300) where
    ``granular run`` refused: now both refuse, with exit 3 and the same line."""
    check = _promises(outcomes[f"{what} (check)"], 3, BOUNDS[what][1], True)
    run = _promises(outcomes[f"{what} (run)"], 3, BOUNDS[what][1], True)
    assert check == run
    # counts in short form: never a 301-digit number
    assert len(check) < 400 and re.search(r"\d{8,}", check) is None, check


def test_bombs_fail_fast_and_small(outcomes):
    for name in ("billion laughs in name (706 bytes)", "alias bomb, 582 bytes",
                 "nesting 5000 deep"):
        r = outcomes[name][0]
        assert r.seconds < 3.0 and r.max_rss_mb < 60.0, (name, r.seconds, r.max_rss_mb)
    assert len(CASES["billion laughs in name (706 bytes)"].content) < 1000


# ------------------------------------------------------------- runs that say what they saw
_PISTON = {k: v for k, v in GOOD.items() if k != "striker"}
#: runs that succeed (exit 0, the dataset written) but whose checks did not see a good
#: run: name -> (scene, a piece of the warning line, a piece of the result line,
#: the dataset attributes that record it)
WARNED: dict[str, tuple[dict, str, str, dict]] = {
    # Hertz at 300 m/s: 9 % of the diameter, a/R near 0.3 (the law holds to a/R = 0.1)
    "velocity 300 m/s: beyond Hertz's small contact": (
        {**GOOD, "striker": {**GOOD["striker"], "velocity": 300.0}},
        "link(s) beyond the range their law holds for; worst link",
        "energy error", {"links_beyond_validity": 9, "checks_note": ""}),
    "striker moving away": (
        {**GOOD, "striker": {**GOOD["striker"], "velocity": -0.3}},
        "warning: no contact formed", "checks saw nothing (no contact formed)",
        {"links_closed": 0, "checks_note": "no contact formed"}),
    "piston pulling away": (
        {**_PISTON, "piston": {"velocity": -0.3}},
        "warning: no contact formed", "checks saw nothing (no contact formed)",
        {"links_closed": 0, "checks_note": "no contact formed"}),
    "on-site damping 1e15 /s": (
        {**GOOD, "damping": {"onsite": 1e15}},
        "warning: no contact formed", "checks saw nothing (no contact formed)",
        {"links_closed": 0, "checks_note": "no contact formed"}),
}


@pytest.fixture(scope="module")
def warned(tmp_path_factory) -> dict[str, tuple[Result, Path]]:
    root = tmp_path_factory.mktemp("warned")

    def go(item):
        i, (name, (scene, _, _, _)) = item
        folder = root / f"w{i}"
        folder.mkdir()
        (folder / "scene.yaml").write_text(yaml.safe_dump(scene, sort_keys=False))
        (folder / "out.nc").write_bytes(PREVIOUS)
        return name, (cli("run", "scene.yaml", "-o", "out.nc", cwd=folder,
                          timeout=HEAVY_S * 2), folder)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(go, enumerate(WARNED.items())))


@pytest.mark.parametrize("name", list(WARNED))
def test_runs_say_what_their_checks_saw(warned, name):
    """Exit 0, the dataset written, and one warning line that says the laws were left
    behind or that the energy error and margin measured nothing (they used to read
    "energy error 0.0e+00, stability margin inf", a perfect run)."""
    import xarray as xr

    _, warning, result, recorded = WARNED[name]
    r, folder = warned[name]
    assert r.rc == 0, r.stderr
    line = one_line(r)
    assert line.startswith("granular: warning: ") and warning in line, line
    out = r.stdout.splitlines()
    assert len(out) == 1 and result in out[0], r.stdout
    assert "stability margin inf" not in r.stdout
    assert r.seconds < HEAVY_S and r.max_rss_mb < HEAVY_MB, (r.seconds, r.max_rss_mb)
    with xr.open_dataset(folder / "out.nc") as ds:
        for key, want in recorded.items():
            assert ds.attrs[key] == want, (key, ds.attrs[key])
        if recorded.get("links_beyond_validity"):
            # the worst contact went 10x beyond a/R = 0.1, short of the centres meeting
            assert 10.0 < ds.attrs["validity_ratio_max"] < 100.0
            assert float((ds.max_overlap / ds.spacing).max()) < 1.0
    assert sorted(p.name for p in folder.iterdir()) == ["out.nc", "scene.yaml"]


def test_a_million_particles_for_a_second_is_refused_before_any_work(tmp_path):
    """Issue 25's case: 10^6 particles, duration 1 s. check printed 19918382 steps and
    exited 0; run started on days of work. Both now refuse in one line, naming the
    work in body-steps, the estimated time and numerics.max_work; raising it in the
    scene makes check pass (and print the estimate)."""
    scene = {**GOOD, "particles": [{**GOOD["particles"][0], "count": 10**6}],
             "duration": 1.0}
    (tmp_path / "big.yaml").write_text(yaml.safe_dump(scene))
    (tmp_path / "out.nc").write_bytes(PREVIOUS)
    lines = []
    for args in (("check", "big.yaml"), ("run", "big.yaml", "-o", "out.nc")):
        r = cli(*args, cwd=tmp_path, timeout=300)
        assert r.rc == 3, r.stderr
        lines.append(one_line(r))
        # building 10^6 particles in Python dominates; measured 37 s and 590 MB at a
        # load average of 16 on the 2-core machine
        assert r.seconds < 150 and r.max_rss_mb < 1500, (r.seconds, r.max_rss_mb)
    assert lines[0] == lines[1]
    assert "the run is 1.99e+13 body-steps (1.99e+07 steps of 1e+06 bodies" in lines[0]
    assert "days" in lines[0] and "numerics.max_work 2.5e+11" in lines[0]
    assert (tmp_path / "out.nc").read_bytes() == PREVIOUS
    scene["numerics"] = {"max_work": 1e14}
    (tmp_path / "big.yaml").write_text(yaml.safe_dump(scene))
    r = cli("check", "big.yaml", cwd=tmp_path, timeout=300)
    assert r.rc == 0, r.stderr
    assert "1.99e+07 steps, 1.99e+13 body-steps, estimated 4.6 days" in r.stdout, r.stdout


# ----------------------------------------------------------------------------- good paths
def test_help_and_version(tmp_path):
    r = cli("--help", cwd=tmp_path)
    assert r.rc == 0 and "``" not in r.stdout and "run" in r.stdout and "check" in r.stdout
    r = cli("run", "--help", cwd=tmp_path)
    assert r.rc == 0 and "``" not in r.stdout and "--debug" in r.stdout
    r = cli("--version", cwd=tmp_path)
    from granular import __version__

    assert r.rc == 0 and r.stdout.strip() == f"granular-chains {__version__}"


def test_debug_shows_the_traceback(tmp_path):
    (tmp_path / "s.yaml").write_text(_with(GOOD_TEXT, "gaps: 5"))
    r = cli("check", "s.yaml", "--debug", cwd=tmp_path)
    assert r.rc != 0 and "Traceback" in r.stderr and "SceneError" in r.stderr


def test_symlinked_output_is_written_through_and_modes_kept(tmp_path):
    (tmp_path / "s.yaml").write_text(GOOD_TEXT)
    real = tmp_path / "data" / "real.nc"
    real.parent.mkdir()
    real.write_bytes(PREVIOUS)
    os.chmod(real, 0o640)
    (tmp_path / "link.nc").symlink_to(real)
    r = cli("run", "s.yaml", "-o", "link.nc", cwd=tmp_path)
    assert r.rc == 0, r.stderr
    assert (tmp_path / "link.nc").is_symlink()  # the link stays, as with cp
    assert real.read_bytes()[:4] == b"\x89HDF"
    assert stat.S_IMODE(real.stat().st_mode) == 0o640
    # a new file: 0666 less the umask (not mkstemp's 0600)
    r = cli("run", "s.yaml", "-o", "new.nc", cwd=tmp_path)
    assert r.rc == 0, r.stderr
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE((tmp_path / "new.nc").stat().st_mode) == 0o666 & ~umask
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data", "link.nc", "new.nc",
                                                          "s.yaml"]


def test_stale_temp_files_are_removed_live_ones_kept(tmp_path):
    from granular.io.atomic import remove_stale_temps

    (tmp_path / "s.yaml").write_text(GOOD_TEXT)
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".out.nc.{dead.pid}.0badf00d.granular-tmp"
    live = tmp_path / f".out.nc.{os.getpid()}.0badf00d.granular-tmp"
    other = tmp_path / f".other.nc.{dead.pid}.0badf00d.granular-tmp"
    legacy = tmp_path / "out.nc.ab12cd34.tmp"
    for p in (stale, live, other, legacy):
        p.write_bytes(b"partial")
    old = time.time() - 3600
    os.utime(legacy, (old, old))
    assert set(remove_stale_temps(tmp_path / "out.nc")) == {stale, legacy}
    assert live.exists() and other.exists()
    r = cli("run", "s.yaml", "-o", "out.nc", cwd=tmp_path)
    assert r.rc == 0, r.stderr
    assert live.exists() and other.exists()  # a live writer's file is not touched


# ----------------------------------------------------------------------------- signals
LONG_SCENE = {**GOOD, "particles": [{**GOOD["particles"][0], "count": 2000}],
              "duration": 0.1, "record": {"particles": [4], "contacts": [4],
                                          "series": ["velocity"], "interval": 1.0e-5}}
BIG_WRITE_SCENE = {**GOOD, "particles": [{**GOOD["particles"][0], "count": 200}],
                   "duration": 2.0e-3,
                   "record": {"series": ["velocity", "contact_force", "displacement"]}}


def _sigint_default() -> None:
    """Run in the child before exec: SIGINT to its default disposition. A shell without
    job control starts background jobs with SIGINT ignored, the ignore is inherited,
    and Python then installs no KeyboardInterrupt handler: pytest launched with ``&``
    from a script made the CLI sleep through the test's SIGINT (exit 0)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _spawn_on_tty(args: list[str], cwd: Path) -> tuple[subprocess.Popen, int]:
    """The CLI with stderr on a pseudo-terminal (so it draws its progress line)."""
    import pty

    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "granular.cli", *args], cwd=cwd, env=_env(),
                         stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=slave,
                         preexec_fn=_sigint_default)
    os.close(slave)
    return p, master


def _read_until(master: int, needle: bytes, timeout: float) -> bytes:
    import select

    buf = b""
    end = time.monotonic() + timeout
    while needle not in buf and time.monotonic() < end:
        r, _, _ = select.select([master], [], [], 0.05)
        if r:
            try:
                chunk = os.read(master, 4096)
            except OSError:
                break
            if not chunk:
                break
            buf += chunk
    return buf


def _drain(master: int) -> bytes:
    import select

    buf = b""
    while True:
        r, _, _ = select.select([master], [], [], 0.2)
        if not r:
            return buf
        try:
            chunk = os.read(master, 4096)
        except OSError:
            return buf
        if not chunk:
            return buf
        buf += chunk


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_during_the_kernel_stops_within_a_second(tmp_path, sig, code):
    (tmp_path / "long.yaml").write_text(yaml.safe_dump(LONG_SCENE))
    (tmp_path / "out.nc").write_bytes(PREVIOUS)
    p, master = _spawn_on_tty(["run", "long.yaml", "-o", "out.nc"], tmp_path)
    try:
        # the progress line appears once the kernel has run for 2 s: we are inside it
        seen = _read_until(master, b" steps (", timeout=60)
        assert b" steps (" in seen and b"ETA" in seen, seen
        t0 = time.perf_counter()
        p.send_signal(sig)
        p.wait(timeout=30)
        latency = time.perf_counter() - t0
        rest = _drain(master).decode(errors="replace")
    finally:
        p.kill()
        os.close(master)
    assert p.returncode == code
    assert latency < 1.0, latency
    # the progress line is erased ("\r" + erase-line) before the one-line message
    msg = [ln for ln in rest.replace("\x1b[K", "").replace("\r", "\n").splitlines()
           if ln.strip()]
    assert msg and msg[-1].startswith("granular: interrupted: " + sig.name), rest
    assert "Traceback" not in rest
    assert (tmp_path / "out.nc").read_bytes() == PREVIOUS
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.yaml", "out.nc"]


def _wait_for_temp(folder: Path, proc: subprocess.Popen, size: int, timeout: float) -> Path:
    end = time.monotonic() + timeout
    while time.monotonic() < end and proc.poll() is None:
        for t in folder.glob(".out.nc.*.granular-tmp"):
            try:
                if t.stat().st_size > size:
                    return t
            except FileNotFoundError:
                pass
        time.sleep(0.002)
    raise AssertionError("the write did not start")


def _start_big_write(folder: Path, pipe: int) -> subprocess.Popen:
    """``granular run`` of a scene whose dataset takes a while to write."""
    (folder / "big.yaml").write_text(yaml.safe_dump(BIG_WRITE_SCENE))
    (folder / "out.nc").write_bytes(PREVIOUS)
    return subprocess.Popen([sys.executable, "-m", "granular.cli", "run", "big.yaml", "-o",
                             "out.nc"], cwd=folder, env=_env(), stdin=subprocess.DEVNULL,
                            stdout=pipe, stderr=pipe, preexec_fn=_sigint_default)


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_signal_during_a_large_write_stops_within_a_second(tmp_path, sig, code):
    p = _start_big_write(tmp_path, subprocess.PIPE)
    try:
        _wait_for_temp(tmp_path, p, 1 << 20, timeout=60)
        t0 = time.perf_counter()
        p.send_signal(sig)
        out, err = p.communicate(timeout=30)
        latency = time.perf_counter() - t0
    finally:
        p.kill()
    assert p.returncode == code, err
    assert latency < 1.0, latency
    lines = err.decode().splitlines()
    assert lines == [f"granular: interrupted: {sig.name}; nothing was written"]
    assert (tmp_path / "out.nc").read_bytes() == PREVIOUS
    assert sorted(x.name for x in tmp_path.iterdir()) == ["big.yaml", "out.nc"]


def test_sigkill_during_a_write_leaves_only_a_hidden_temp_that_the_next_run_removes(tmp_path):
    p = _start_big_write(tmp_path, subprocess.DEVNULL)
    try:
        tmp = _wait_for_temp(tmp_path, p, 1 << 20, timeout=60)
        p.kill()
        p.wait(timeout=30)
    finally:
        p.kill()
    time.sleep(0.2)  # the writer child dies with its parent
    left = [x.name for x in tmp_path.iterdir() if x.name not in ("big.yaml", "out.nc")]
    assert left in ([], [tmp.name])
    for name in left:  # never mistaken for output: hidden, not *.nc
        assert name.startswith(".") and not name.endswith(".nc")
    assert (tmp_path / "out.nc").read_bytes() == PREVIOUS
    (tmp_path / "small.yaml").write_text(GOOD_TEXT)
    r = cli("run", "small.yaml", "-o", "out.nc", cwd=tmp_path)
    assert r.rc == 0, r.stderr
    assert sorted(x.name for x in tmp_path.iterdir()) == ["big.yaml", "out.nc", "small.yaml"]


def test_interrupt_while_numba_compiles_is_one_line(tmp_path):
    """SIGINT while numba compiles the kernel on a cold cache (its own, empty): the
    compiler calls back into Python, where the interrupt cannot propagate; Python would
    print "Exception ignored ... Traceback" and go on (exit 0, or an internal error
    from the half-compiled library). The CLI must still stop with the one line and 130.
    The moments are fractions of an uninterrupted cold check (11.7 s measured here)."""
    (tmp_path / "s.yaml").write_text(GOOD_TEXT)

    def cold(i: int, delay: float | None) -> tuple[int, str, float]:
        env = dict(_env(), NUMBA_CACHE_DIR=str(tmp_path / f"numba{i}"))
        t0 = time.perf_counter()
        p = subprocess.Popen([sys.executable, "-m", "granular.cli", "check", "s.yaml"],
                             cwd=tmp_path, env=env, stdin=subprocess.DEVNULL,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             preexec_fn=_sigint_default)
        if delay is not None:
            time.sleep(delay)
            p.send_signal(signal.SIGINT)
        _out, err = p.communicate(timeout=300)
        return p.returncode, err.decode(), time.perf_counter() - t0

    rc, err, took = cold(0, None)
    assert rc == 0, err
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda a: cold(*a), [(1, 0.35 * took), (2, 0.7 * took)]))
    for rc, err, _ in results:
        assert (rc, err) == (130, "granular: interrupted: SIGINT; nothing was written\n")


def test_interrupt_at_any_moment_of_start_up_is_one_line(tmp_path):
    """SIGINT while the CLI imports its modules (yaml, numpy, numba) and builds the
    scene: one line and 130, or a completed check; never a traceback. (The first few
    tens of milliseconds belong to the interpreter's own start-up, before any of the
    package runs, and are not tested.)"""
    (tmp_path / "s.yaml").write_text(GOOD_TEXT)

    def trial(delay: float) -> tuple[int, str]:
        p = subprocess.Popen([sys.executable, "-m", "granular.cli", "check", "s.yaml"],
                             cwd=tmp_path, env=_env(), stdin=subprocess.DEVNULL,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             preexec_fn=_sigint_default)
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        return p.returncode, err.decode()

    # the moments are fractions of an uninterrupted check's own duration (it depends on
    # the machine and on numba's cache), so that most of them fall inside the start-up
    t0 = time.perf_counter()
    whole = subprocess.run([sys.executable, "-m", "granular.cli", "check", "s.yaml"],
                           cwd=tmp_path, env=_env(), stdin=subprocess.DEVNULL,
                           capture_output=True, timeout=120)
    took = time.perf_counter() - t0
    assert whole.returncode == 0, whole.stderr
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(trial, [took * f for f in (0.2, 0.3, 0.4, 0.5, 0.6, 0.7,
                                                           0.8, 1.5)]))
    interrupted = 0
    for rc, err in results:
        assert "Traceback" not in err, err
        if rc == 130:
            assert err == "granular: interrupted: SIGINT; nothing was written\n"
            interrupted += 1
        else:
            assert rc == 0 and err == "", (rc, err)
    assert interrupted >= 4  # most trials land inside the start-up
