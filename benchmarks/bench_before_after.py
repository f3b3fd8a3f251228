"""Before/after benchmark of the solver through its public entry points, in one run.

Run:  python benchmarks/bench_before_after.py [--before REV] [--repeat 5]

Checks out ``REV`` (default: the commit before the law registry, c223535) into a
temporary git worktree and times the same workloads with that tree and with this
one, each in its own subprocess (so each imports its own package and numba cache):

* fully loaded chains (every contact compressed, random motion; throughput in
  particle-steps per second of the kernel), Hertz, Palmgren (n = 10/9) and general
  power (n = 2.5), N = 100 and 1000;
* impact chains (striker + 100 spheres + wall at 0.3 m/s, mostly open contacts, the
  pipeline's real workload), whole ``run`` calls with the default numerics;
* a batch of 100 chains of 30 spheres (struck at 0.1-1 m/s), one kernel call through
  ``system.concatenate`` in both trees, and ``run_batch`` where it exists;
* ``granular run examples/steel_chain.yaml`` (the CLI, whole process).

Times are CPU seconds of the measuring process (``time.process_time``; the CLI: the
child's user + system time), so other load on the machine inflates them little; best
of ``--repeat`` timings per round, the trees alternating over ``--rounds``. The
Markdown table goes to stdout and benchmarks/before_after.md.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

WORKER = r'''
import json, math, sys, time
import numpy as np
from granular.core.materials import load_materials
from granular.core.system import concatenate
from granular.numerics.integrate import Numerics, Record, run
from granular.scene.chains import sphere_chain

repeat = int(sys.argv[1])
steel = load_materials()["steel_t2"]
R = 0.01
out = {}

def loaded(n, exponent):
    s = sphere_chain(steel, n, R, 0.0, wall=True, exponent=exponent)
    s.mass[0] = np.inf  # a wall at each end
    nb = s.n_bodies
    u0 = (s.n_links - np.arange(nb)) * 1e-6
    u0[-1] = 0.0
    v0 = np.random.default_rng(1).normal(0.0, 1e-3, nb)
    v0[0] = v0[-1] = 0.0
    return s.with_initial(u0, v0)

def best(f):
    f()
    b = math.inf
    for _ in range(repeat):
        b = min(b, f())
    return b

for name, e in (("hertz", 1.5), ("palmgren", 10 / 9), ("power", 2.5)):
    for n in (100, 1000):
        s = loaded(n, e)
        steps = max(200, int(2e7 / n))
        T = 1e-3
        num = Numerics(dt=T / steps, energy_tolerance=1.0, min_stability_margin=1.0,
                       energy_samples=10)
        rec = Record(links=(), bodies=(), fields=())
        def call():
            t0 = time.process_time()
            run(s, T, rec, num, check=False)
            return time.process_time() - t0
        w = best(call)
        out[f"loaded {name} N={n} (particle-steps/s)"] = s.n_bodies * steps / w

for name, e in (("hertz", 1.5), ("palmgren", 10 / 9), ("power", 2.5)):
    s = sphere_chain(steel, 100, R, 0.3, wall=True, exponent=e)
    rec = Record(links=(50, 90), bodies=(50, 90), fields=("contact_force",),
                 interval=1e-6)
    def call():
        t0 = time.process_time()
        run(s, 1.5e-3, rec)
        return time.process_time() - t0
    out[f"impact {name} N=100, whole run (s)"] = best(call)

systems = [sphere_chain(steel, 30, R, v, wall=True) for v in np.linspace(0.1, 1.0, 100)]
batch, _, _ = concatenate(systems)
rec = Record(links=(), bodies=(), fields=())
def call_cat():
    t0 = time.process_time()
    run(batch, 1e-3, rec)
    return time.process_time() - t0
out["batch 100x30, concatenate + run (s)"] = best(call_cat)
try:
    from granular.numerics.batch import run_batch
except ImportError:
    run_batch = None
if run_batch is not None:
    recm = Record(links=(10, 20), bodies=(), fields=())
    def call_b():
        t0 = time.process_time()
        run_batch(systems, 1e-3, recm)
        return time.process_time() - t0
    out["batch 100x30, run_batch (s)"] = best(call_b)
print(json.dumps(out))
'''


def measure(src: Path, repeat: int) -> dict:
    env = {**os.environ, "PYTHONPATH": str(src), "MPLBACKEND": "Agg"}
    res = subprocess.run([sys.executable, "-c", WORKER, str(repeat)], env=env,
                         capture_output=True, text=True, check=True)
    out = json.loads(res.stdout.strip().splitlines()[-1])
    scene = ROOT / "examples" / "steel_chain.yaml"
    cli = [sys.executable, "-c", "import sys; from granular.cli import main; "
           "sys.exit(main(sys.argv[1:]))"]
    with tempfile.TemporaryDirectory() as tmp:
        best = float("inf")
        for _ in range(repeat + 1):
            # CPU time of the child (user + system): robust to other load on the machine
            r0 = os.times()
            subprocess.run(cli + ["run", str(scene), "-o", f"{tmp}/o.nc"], env=env,
                           check=True, capture_output=True)
            r1 = os.times()
            best = min(best, (r1.children_user - r0.children_user)
                       + (r1.children_system - r0.children_system))
    out["granular run examples/steel_chain.yaml (s)"] = best
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", default="c223535")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        wt = Path(tmp) / "before"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "-q", "--detach",
                        str(wt), args.before], check=True)
        try:
            # alternate the trees over the rounds, keep the best of each
            before: dict = {}
            after: dict = {}
            for _ in range(args.rounds):
                for tree, acc in ((wt / "src", before), (ROOT / "src", after)):
                    for k, v in measure(tree, args.repeat).items():
                        better = max if "steps/s" in k else min
                        acc[k] = better(acc.get(k, v), v)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                            str(wt)], check=False)
    lines = [f"# Before/after ({time.strftime('%Y-%m-%d')}): {args.before} against "
             "this tree", "",
             "| workload | before | after | after/before | change |", "|---|---|---|---|---|"]
    for k, b in before.items():
        a = after.get(k)
        if a is None:
            continue
        ratio = a / b
        # throughput: higher is better; times: lower is better
        better = ratio > 1 if "steps/s" in k else ratio < 1
        change = (ratio - 1) if "steps/s" in k else (1 / ratio - 1)
        lines.append(f"| {k} | {b:.3g} | {a:.3g} | {ratio:.3f} | "
                     f"{'faster' if better else 'slower'} by {abs(change) * 100:.1f} % |")
    for k, a in after.items():
        if k not in before:
            lines.append(f"| {k} | — | {a:.3g} | | new |")
    text = "\n".join(lines) + "\n"
    print(text)
    (HERE / "before_after.md").write_text(text)


if __name__ == "__main__":
    main()
