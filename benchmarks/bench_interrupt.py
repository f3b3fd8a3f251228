"""Interrupt latency of ``granular run``: time from a signal to the process exit.

Two phases are measured, each with SIGINT and SIGTERM, ``--trials`` times:

* **kernel**: a 2000-sphere chain integrating for seconds; the signal is sent once the
  progress line has appeared on the pseudo-terminal (the kernel is running);
* **write**: a scene whose dataset is several hundred MB; the signal is sent once the
  temporary file holds ``--write-mb-at`` MB (the netCDF write is under way).

Prints a Markdown table (median and worst latency, signal to first stderr line and to
exit). Usage: ``python benchmarks/bench_interrupt.py [--trials 5]``.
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


def kernel_trial(folder: Path, sig: int) -> tuple[float, float, int]:
    """Signal once the progress line shows; (to message, to exit, exit status)."""
    master, slave = pty.openpty()
    p = subprocess.Popen([sys.executable, "-m", "granular.cli", "run", "k.yaml", "-o",
                          "k.nc"], cwd=folder, env=_env(), stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    buf = b""
    end = time.monotonic() + 120
    while b" steps (" not in buf and time.monotonic() < end:
        buf += _read(master, 0.05)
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
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        (folder / "k.yaml").write_text(yaml.safe_dump(KERNEL))
        (folder / "w.yaml").write_text(yaml.safe_dump(WRITE))
        for phase in ("kernel", "write"):
            for sig in (signal.SIGINT, signal.SIGTERM):
                res = [kernel_trial(folder, sig) if phase == "kernel"
                       else write_trial(folder, sig, a.write_mb_at) for _ in range(a.trials)]
                codes = sorted({r[2] for r in res})
                msg = [r[0] for r in res]
                ext = [r[1] for r in res]
                rows.append((phase, sig.name, codes, statistics.median(msg), max(msg),
                             statistics.median(ext), max(ext)))
    print(f"{a.trials} trials each; seconds from the signal\n")
    print("| phase | signal | exit status | to message, median | worst | to exit, median "
          "| worst |")
    print("|---|---|---|---|---|---|---|")
    for ph, sg, codes, m1, m2, e1, e2 in rows:
        print(f"| {ph} | {sg} | {', '.join(map(str, codes))} | {m1:.3f} | {m2:.3f} | "
              f"{e1:.3f} | {e2:.3f} |")


if __name__ == "__main__":
    main()
