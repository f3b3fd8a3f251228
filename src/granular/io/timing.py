"""Where a build's time goes: each job's start-up, imports and compilation, and the
joined table of every job's benchmark with the critical path.

A pipeline job's script measures itself with :class:`JobClock` (the CPU time spent
before the script's first line: the interpreter and Snakemake's preamble; the wall time
of its imports; the time numba spent compiling) and writes it beside Snakemake's
benchmark file of the job (``results/benchmarks/<rule>/<name>.tsv``: wall and CPU time,
memory) as ``<name>.json``. :func:`timing_table` joins both for every job of the build,
by rule and by target, and :func:`critical_path` finds the chain of jobs that bounds the
wall time however many cores run the rest.
"""

from __future__ import annotations

import json
import resource
import time
from contextlib import contextmanager
from pathlib import Path

import pandas as pd

__all__ = ["JobClock", "read_benchmark", "timing_table", "critical_path", "summary_by",
           "write_timing"]


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


class JobClock:
    """Timings of one job's script, written next to its benchmark file.

    Create it on the script's first line: the CPU time already spent then is the
    process start (Python and Snakemake's preamble). Wrap the imports in
    :meth:`imports` and the work in :meth:`compiling`, which records numba's compile
    events (numba's own event API: the time spent compiling, cache loads excluded).
    """

    def __init__(self) -> None:
        self.t0 = time.perf_counter()
        self.startup_cpu = _cpu()
        self.import_s = 0.0
        self.compile_s = 0.0

    @contextmanager
    def imports(self):
        t = time.perf_counter()
        try:
            yield
        finally:
            self.import_s += time.perf_counter() - t

    @contextmanager
    def compiling(self):
        """Record the outermost numba compilations inside the block."""
        try:
            from numba.core import event
        except ImportError:  # pragma: no cover - numba is a dependency
            yield
            return
        with event.install_recorder("numba:compile") as rec:
            yield
        depth, start = 0, 0.0
        for ts, ev in rec.buffer:
            if ev.is_start:
                if depth == 0:
                    start = ts
                depth += 1
            elif ev.is_end:
                depth -= 1
                if depth == 0:
                    self.compile_s += ts - start

    def write(self, benchmark: str | Path | None) -> None:
        """Write ``<benchmark>.json`` (nothing when the job has no benchmark file)."""
        if not benchmark:
            return
        out = Path(benchmark).with_suffix(".json")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps({
            "startup_cpu_s": round(self.startup_cpu, 3), "import_s": round(self.import_s, 3),
            "compile_s": round(self.compile_s, 3),
            "script_wall_s": round(time.perf_counter() - self.t0, 3)}) + "\n")


def read_benchmark(tsv: str | Path) -> dict:
    """Wall [s], CPU [s] and peak memory [MB] of a Snakemake benchmark file (its last
    row: a job rerun with ``--benchmark-repeats`` keeps every repeat), with the job's
    own clock (:class:`JobClock`) where its script wrote one."""
    df = pd.read_csv(tsv, sep="\t")
    row = df.iloc[-1]
    out = {"wall_s": float(row["s"]), "cpu_s": float(row.get("cpu_time", float("nan"))),
           "max_rss_mb": float(row.get("max_rss", float("nan")))}
    side = Path(tsv).with_suffix(".json")
    if side.is_file():
        out.update(json.loads(side.read_text()))
    return out


def timing_table(jobs: dict[str, tuple[str, list[str]]]) -> pd.DataFrame:
    """One row per job of ``jobs`` (``{job: (benchmark file, [jobs it waits for])}``,
    job ``<rule>/<name>``) whose benchmark file exists: rule, target, wall and CPU time,
    memory, start-up, import and compile times, and whether it is on the critical path.
    """
    rows = []
    for job, (tsv, _deps) in jobs.items():
        if not Path(tsv).is_file():
            continue
        rule, _, name = job.partition("/")
        b = read_benchmark(tsv)
        rows.append({"job": job, "rule": rule, "target": _target_of(rule), "name": name, **b})
    df = pd.DataFrame(rows)
    if df.empty:
        return df
    wall = dict(zip(df.job, df.wall_s, strict=True))
    path, _total = critical_path({j: d for j, (_t, d) in jobs.items() if j in wall}, wall)
    df["critical"] = df.job.isin(path)
    return df


def _target_of(rule: str) -> str:
    for suffix in ("_study", "_chunk", "_merge", "_render"):
        if rule.endswith(suffix):
            return rule[: -len(suffix)]
    return rule


def critical_path(deps: dict[str, list[str]], wall: dict[str, float]
                  ) -> tuple[list[str], float]:
    """The longest chain of jobs through the dependency graph by wall time: no number of
    cores builds faster than its sum. Jobs missing from ``wall`` count as 0 s.

    Returns
    -------
    path : list of str
        Jobs from the first to the last.
    total : float
        Its wall time [s].
    """
    memo: dict[str, tuple[float, list[str]]] = {}

    def longest(j: str, seen: frozenset[str]) -> tuple[float, list[str]]:
        if j in memo:
            return memo[j]
        best: tuple[float, list[str]] = (0.0, [])
        for d in deps.get(j, ()):
            if d in seen:  # a circle cannot come from a workflow; guard anyway
                continue
            cand = longest(d, seen | {j})
            if cand[0] > best[0]:
                best = cand
        memo[j] = (best[0] + wall.get(j, 0.0), [*best[1], j])
        return memo[j]

    ends = [longest(j, frozenset()) for j in deps]
    total, path = max(ends, default=(0.0, []))
    return path, total


def summary_by(df: pd.DataFrame, key: str) -> pd.DataFrame:
    """Jobs, wall and CPU time, start-up, import and compile time summed by ``key``
    (``"rule"`` or ``"target"``), most CPU first."""
    cols = ["wall_s", "cpu_s", "startup_cpu_s", "import_s", "compile_s"]
    have = [c for c in cols if c in df]
    g = df.groupby(key)
    out = g[have].sum()
    out.insert(0, "jobs", g.size())
    return out.sort_values("cpu_s", ascending=False).reset_index()


def write_timing(df: pd.DataFrame, csv: str | Path, md: str | Path) -> str:
    """Write the job table (CSV) and the summary (Markdown: by target, by rule, the
    critical path); return the summary as HTML for the report page."""
    from granular.io.report import markdown_to_html

    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(csv, index=False)
    if df.empty:
        text = "No job of this build has a benchmark file yet.\n"
        Path(md).write_text(text)
        return markdown_to_html(text)
    crit = df[df.critical].copy()
    fmt = {"floatfmt": ".1f", "index": False}
    shares = {c: df[c].sum() for c in ("cpu_s", "startup_cpu_s", "import_s", "compile_s")
              if c in df}
    cpu = shares.get("cpu_s", float("nan"))
    parts = [
        "# Where the time goes\n",
        f"{len(df)} jobs, {df.wall_s.sum():.0f} s of job wall time, {cpu:.0f} s of CPU. "
        f"Critical path: {crit.wall_s.sum():.0f} s over {len(crit)} jobs (no number of "
        "cores builds faster). Start-up (interpreter and Snakemake's preamble, CPU): "
        f"{shares.get('startup_cpu_s', 0):.0f} s; imports (wall): "
        f"{shares.get('import_s', 0):.0f} s; numba compiling (wall): "
        f"{shares.get('compile_s', 0):.0f} s. Each job's numbers are from its last run "
        "(a rerun of one chapter updates its jobs only).\n",
        "## By target\n", summary_by(df, "target").to_markdown(**fmt), "\n",
        "## By rule\n", summary_by(df, "rule").to_markdown(**fmt), "\n",
        "## Critical path\n",
        crit[["job", "wall_s", "cpu_s"]].to_markdown(**fmt), "\n",
        "## Slowest jobs\n",
        df.sort_values("wall_s", ascending=False).head(15)[
            ["job", "wall_s", "cpu_s", "max_rss_mb"]].to_markdown(**fmt), "\n",
    ]
    text = "\n".join(parts)
    Path(md).write_text(text)
    return markdown_to_html(text)
