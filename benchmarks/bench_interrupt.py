"""Interrupt latency of ``granular run``: time from a signal to the process exit.

Two phases are measured, each with SIGINT and SIGTERM, ``--trials`` times:

* **kernel**: a 2000-sphere chain integrating for seconds; the signal is sent once the
  progress line has appeared on the pseudo-terminal (the kernel is running);
* **write**: a scene whose dataset is several hundred MB; the signal is sent once the
  temporary file holds ``--write-mb-at`` MB (the netCDF write is under way);
* **kernel 10^6**: a chain of 10^6 spheres (issue 25: SIGTERM took 1.41 s there, a
  step alone costing about 15 ms); the signal is sent a random 0-1 s after the progress
  line has appeared, so that it falls anywhere in a chunk.

Prints a Markdown table (median and worst latency, signal to first stderr line and to
exit, and the load average), and writes it to ``--out`` if given. Usage:
``python benchmarks/bench_interrupt.py [--trials 5] [--phases kernel,write,big]
[--out benchmarks/interrupt.md]``.
"""

from __future__ import annotations

import argparse
import os
import pty
import select
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
BASE = {
    "name": "latency",
    "particles": [{"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 2000}],
    "striker": {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "velocity": 0.3},
    "end": {"type": "wall"},
}
KERNEL = {**BASE, "duration": 0.2,
          "record": {"particles": [4], "contacts": [4], "series": ["velocity"],
                     "interval": 1.0e-5}}
WRITE = {**BASE, "particles": [{**BASE["particles"][0], "count": 300}], "duration": 4.0e-3,
         "record": {"series": ["velocity", "contact_force", "displacement"]}}
BIG = {**KERNEL, "particles": [{**BASE["particles"][0], "count": 1_000_000}],
       "duration": 0.01}


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "src") + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _read(fd: int, timeout: float) -> bytes:
    r, _, _ = select.select([fd], [], [], timeout)
    if not r:
        return b""
    try:
        return os.read(fd, 4096)
    except OSError:
        return b""


def kernel_trial(folder: Path, sig: int, scene: str = "k.yaml", jitter: float = 0.0
                 ) -> tuple[float, float, int]:
    """Signal once the progress line shows (and ``jitter`` more seconds, drawn
    uniformly); (to message, to exit, exit status)."""
    import random

    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "granular.cli", "run", scene, "-o",
                          "k.nc"], cwd=folder, env=_env(), stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    buf = b""
    end = time.monotonic() + 600
    while b" steps (" not in buf and time.monotonic() < end:
        buf += _read(master, 0.05)
    if b" steps (" not in buf:
        p.kill()
        raise RuntimeError(f"no progress line within 600 s: {buf[-300:]!r}")
    wait_until = time.monotonic() + random.uniform(0.0, jitter)
    while time.monotonic() < wait_until:
        _read(master, 0.01)
    t0 = time.perf_counter()
    p.send_signal(sig)
    t_msg = None
    while p.poll() is None or t_msg is None:
        chunk = _read(master, 0.01)
        if b"interrupted" in chunk and t_msg is None:
            t_msg = time.perf_counter() - t0
        if p.poll() is not None and not chunk:
            break
    p.wait()
    t_exit = time.perf_counter() - t0
    os.close(master)
    return (t_msg if t_msg is not None else float("nan")), t_exit, p.returncode


def write_trial(folder: Path, sig: int, at_mb: float) -> tuple[float, float, int]:
    """Signal once the temporary file holds ``at_mb`` MB."""
    p = subprocess.Popen([sys.executable, "-m", "granular.cli", "run", "w.yaml", "-o",
                          "w.nc"], cwd=folder, env=_env(), stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    end = time.monotonic() + 300
    while time.monotonic() < end and p.poll() is None:
        tmps = list(folder.glob(".w.nc.*.granular-tmp"))
        try:
            if tmps and tmps[0].stat().st_size > at_mb * 1e6:
                break
        except FileNotFoundError:
            pass
        time.sleep(0.002)
    t0 = time.perf_counter()
    p.send_signal(sig)
    line = p.stderr.readline()
    t_msg = time.perf_counter() - t0
    p.wait()
    t_exit = time.perf_counter() - t0
    assert b"interrupted" in line, line
    left = [x.name for x in folder.iterdir() if x.name.endswith(".granular-tmp")]
    assert not left, left
    return t_msg, t_exit, p.returncode


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=5)
    ap.add_argument("--write-mb-at", type=float, default=50.0)
    ap.add_argument("--phases", default="kernel,write,big",
                    help="comma-separated: kernel, write, big (10^6 particles, SIGTERM)")
    ap.add_argument("--out", type=Path, default=None, help="also write the table here")
    a = ap.parse_args()
    rows = []
    phases = [p.strip() for p in a.phases.split(",") if p.strip()]
    load0 = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        (folder / "k.yaml").write_text(yaml.safe_dump(KERNEL))
        (folder / "w.yaml").write_text(yaml.safe_dump(WRITE))
        (folder / "big.yaml").write_text(yaml.safe_dump(BIG))
        for phase in phases:
            sigs = (signal.SIGTERM,) if phase == "big" else (signal.SIGINT, signal.SIGTERM)
            for sig in sigs:
                if phase == "big":
                    res = [kernel_trial(folder, sig, "big.yaml", jitter=1.0)
                           for _ in range(a.trials)]
                elif phase == "kernel":
                    res = [kernel_trial(folder, sig) for _ in range(a.trials)]
                else:
                    res = [write_trial(folder, sig, a.write_mb_at) for _ in range(a.trials)]
                codes = sorted({r[2] for r in res})
                msg = [r[0] for r in res]
                ext = [r[1] for r in res]
                rows.append((phase, sig.name, codes, statistics.median(msg), max(msg),
                             statistics.median(ext), max(ext)))
    load1 = os.getloadavg()[0]
    lines = ["# Interrupt latency of `granular run` (`benchmarks/bench_interrupt.py`)", "",
             f"{time.strftime('%Y-%m-%d %H:%M')}, {a.trials} trials each, load average "
             f"{load0:.1f} at the start and {load1:.1f} at the end (the 2-core machine is "
             "shared with other sessions' jobs); seconds from the signal. Phase `big`: "
             "10^6 spheres, the signal 0-1 s after the progress line.", "",
             "| phase | signal | exit status | to message, median | worst | to exit, median "
             "| worst |", "|---|---|---|---|---|---|---|"]
    for ph, sg, codes, m1, m2, e1, e2 in rows:
        lines.append(f"| {ph} | {sg} | {', '.join(map(str, codes))} | {m1:.3f} | {m2:.3f} "
                     f"| {e1:.3f} | {e2:.3f} |")
    print("\n".join(lines))
    if a.out is not None:
        a.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
