"""Before/after benchmark of the solver through its public entry points, in one run.

Run:  python benchmarks/bench_before_after.py [--before REV] [--repeat 5]

Checks out ``REV`` (default: 9f61d24, main before the kernel work of issue 12's second
round; b997c99 was main before its first) into
a temporary git worktree and times the same workloads with that tree and with this
one, each in its own subprocess (so each imports its own package and numba cache):

* the bare kernel (nothing recorded, energy sampled 10 times, the kernel's own timer
  ``RunResult.wall_time``, 3000 steps each) on loaded chains of N = 2000 (every contact
  compressed by 1 um between two walls, random motion of 1 mm/s), Hertz, Palmgren and
  n = 1.6, and with each optional term switched on (external force, guide friction,
  on-site damping, Eq. 14 dashpot);
* the same kind of chains through ``granular run scene.yaml`` (the CLI, a child process:
  scene checks, time step, the kernel with one contact recorded and the default energy
  sampling, the netCDF write), the process start, scene building and write subtracted
  by timing the same scene over a 50 times shorter duration: a precompressed N = 2000
  Hertz chain, the same with n = 1.6, and an impact chain (N = 2000 struck at 0.3 m/s,
  mostly open contacts); particle-steps per second;
* one study through snakemake (``results/ch3/decay.nc`` on the CI configuration, in a
  scratch copy of each tree, CPU time of the snakemake process and its jobs);

* fully loaded chains (every contact compressed, random motion; throughput in
  particle-steps per second of the kernel), Hertz, Palmgren (n = 10/9) and general
  power (n = 2.5), N = 100 and 1000;
* impact chains (striker + 100 spheres + wall at 0.3 m/s, mostly open contacts, the
  pipeline's real workload), whole ``run`` calls with the default numerics;
* a batch of 100 chains of 30 spheres (struck at 0.1-1 m/s), one kernel call through
  ``system.concatenate`` in both trees, and ``run_batch`` where it exists;
* ``granular run examples/steel_chain.yaml`` (the CLI, whole process).

Times are CPU seconds of the measuring process (``time.process_time``; the CLI: the
child's user + system time; the bare kernel rows: its own wall-clock timer), so other
load on the machine inflates them little; best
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
from granular.base.materials import load_materials
from granular.core.system import concatenate
from granular.core.settings import Numerics, Record
from granular.numerics.integrate import run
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
def with_terms(s, **extra):
    import dataclasses
    return dataclasses.replace(s, **extra)

# bare kernel, N = 2000 loaded chains: the kernel's own timer (RunResult.wall_time:
# start, the chunks of steps, finish; no set-up or checks), the same step count for
# every law and term (a fixed per-call cost must not favour one of them)
STEPS = 3000
for name, e in (("hertz", 1.5), ("palmgren", 10 / 9), ("n=1.6", 1.6)):
    s = loaded(2000, e)
    steps = STEPS
    T = 1e-3
    num = Numerics(dt=T / steps, energy_tolerance=1.0, min_stability_margin=1.0,
                   energy_samples=10)
    rec = Record(links=(), bodies=(), fields=())
    def call():
        return run(s, T, rec, num, check=False).wall_time
    out[f"bare kernel, loaded {name} N=2000 (particle-steps/s)"] = s.n_bodies * steps / best(call)
base = loaded(2000, 1.5)
nb_, nl_ = base.n_bodies, base.n_links
for name, extra in (("external force", {"f_ext": np.zeros(nb_)}),
                    ("guide friction", {"friction_acc": np.zeros(nb_)}),
                    ("on-site damping", {"onsite_rate": np.zeros(nb_)}),
                    ("Eq. 14 dashpot", {"dashpot": np.zeros(nl_)})):
    s = with_terms(base, **extra)
    steps = STEPS
    T = 1e-3
    num = Numerics(dt=T / steps, energy_tolerance=1.0, min_stability_margin=1.0,
                   energy_samples=10)
    rec = Record(links=(), bodies=(), fields=())
    def call():
        return run(s, T, rec, num, check=False).wall_time
    out[f"bare kernel, loaded hertz N=2000 + {name} (particle-steps/s)"] = (
        s.n_bodies * steps / best(call))
print(json.dumps(out))
'''

#: scenes timed through ``granular run`` (duration [s], about 5 s of kernel time each so
#: that the process start, ~1 s, and its noise do not dominate; the short run is 1/50)
SCENES = {
    "loaded hertz N=2000": ({"precompression": 10.0}, 0.05, None),
    "loaded n=1.6 N=2000": ({"precompression": 10.0}, 0.01, {"k": 1.0e10, "n": 1.6}),
    "impact hertz N=2000": ({}, 0.03, None),
}


def scene_text(extra: dict, duration: float, law: dict | None, interval: float) -> str:
    import yaml
    group = {"shape": "sphere", "material": "steel_t2", "diameter": 0.02, "count": 2000}
    striker = {"shape": "sphere", "material": "steel_t2", "diameter": 0.02,
               "velocity": 0.3 if not extra else 1e-3}
    if law:
        group["contact"] = dict(law)
        striker["contact"] = dict(law)
    sc = {"name": "bench", "particles": [group], "striker": striker,
          "end": {"type": "wall", "material": "rigid",
                  **({"contact": dict(law)} if law else {})},
          "duration": duration,
          "record": {"particles": [1000], "contacts": [1000], "series": ["contact_force"],
                     "interval": interval}, **extra}
    return yaml.safe_dump(sc)


def cli_cpu(cli: list[str], scene: Path, out: Path, env: dict, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        r0 = os.times()
        subprocess.run(cli + ["run", str(scene), "-o", str(out)], env=env, check=True,
                       capture_output=True)
        r1 = os.times()
        best = min(best, (r1.children_user - r0.children_user)
                   + (r1.children_system - r0.children_system))
    return best


def snakemake_cpu(tree: Path, env: dict) -> float:
    """CPU time of ``snakemake results/ch3/decay.nc`` (CI configuration) in a scratch
    copy of ``tree``."""
    sys.path.insert(0, str(ROOT))
    from tests.regression import gate

    with tempfile.TemporaryDirectory() as tmp:
        work = gate.scratch_copy(Path(tmp) / "w", repo=tree)
        confs = sorted(str(p.relative_to(work)) for p in (work / ".test" / "config").glob(
            "*.yaml"))
        r0 = os.times()
        subprocess.run([sys.executable, "-m", "snakemake", "results/ch3/decay.nc",
                        "--cores", "1", "--configfile", *confs], cwd=work, env=env,
                       check=True, capture_output=True)
        r1 = os.times()
    return (r1.children_user - r0.children_user) + (r1.children_system - r0.children_system)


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
    import xarray as xr
    with tempfile.TemporaryDirectory() as tmp:
        for name, (extra, T, law) in SCENES.items():
            sc_long = Path(tmp) / "long.yaml"
            sc_short = Path(tmp) / "short.yaml"
            sc_long.write_text(scene_text(extra, T, law, T / 100))
            sc_short.write_text(scene_text(extra, T / 50, law, T / 100))
            cl = cli_cpu(cli, sc_long, Path(tmp) / "l.nc", env, max(1, repeat // 2))
            cs = cli_cpu(cli, sc_short, Path(tmp) / "s.nc", env, max(1, repeat // 2))
            with xr.open_dataset(Path(tmp) / "l.nc") as a, xr.open_dataset(
                    Path(tmp) / "s.nc") as b:
                steps = int(a.attrs["nsteps"]) - int(b.attrs["nsteps"])
            nb = 2002  # striker, 2000 spheres, wall
            out[f"granular run, {name} (particle-steps/s)"] = nb * steps / max(cl - cs,
                                                                               1e-9)
    out["snakemake results/ch3/decay.nc, CI configuration (CPU s)"] = snakemake_cpu(
        src.parent, env)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--before", default="9f61d24")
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
             f"CPU (process) time, best of {args.repeat} per round, {args.rounds} rounds "
             "alternating the trees; one core of the 2-core machine (shared: other jobs "
             "ran beside it).", "",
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
    lines += ["", "Targets of issue 12 (ratios of the rows above, each tree):", "",
              "| target | before | after | met (after) |", "|---|---|---|---|"]

    def ratio(d: dict, a: str, b: str) -> float:
        return d[a] / d[b] if a in d and b in d else float("nan")

    bare = "bare kernel, loaded hertz N=2000 (particle-steps/s)"
    checks = [
        ("`granular run` path within 1.3x of the bare kernel (bare / run <= 1.3), "
         "loaded Hertz", lambda d: ratio(d, bare, "granular run, loaded hertz N=2000 "
                                         "(particle-steps/s)"), lambda x: x <= 1.3),
        ("general-n law within 2x of Hertz (Hertz / n=1.6 <= 2), bare kernel",
         lambda d: ratio(d, bare, "bare kernel, loaded n=1.6 N=2000 (particle-steps/s)"),
         lambda x: x <= 2.0),
        ("Palmgren within 2x of Hertz (Hertz / Palmgren <= 2), bare kernel",
         lambda d: ratio(d, bare, "bare kernel, loaded palmgren N=2000 (particle-steps/s)"),
         lambda x: x <= 2.0),
    ]
    for term in ("external force", "guide friction", "on-site damping", "Eq. 14 dashpot"):
        key = f"bare kernel, loaded hertz N=2000 + {term} (particle-steps/s)"
        checks.append((f"{term} at most 2x the plain chain (plain / with <= 2)",
                       lambda d, key=key: ratio(d, bare, key), lambda x: x <= 2.0))
    for label, f, ok in checks:
        b, a = f(before), f(after)
        lines.append(f"| {label} | {b:.2f} | {a:.2f} | {'yes' if ok(a) else 'no'} |")
    text = "\n".join(lines) + "\n"
    print(text)
    (HERE / "before_after.md").write_text(text)


if __name__ == "__main__":
    main()
