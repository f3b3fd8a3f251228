"""Regression gate of the CI configuration: every pipeline number against its golden.

The CI configuration (``.test/config/*.yaml``) runs every chapter's rules on reduced
sweeps. This gate collects from its ``results/``

* every number of the paper-vs-pipeline join (each chapter's ``values.yaml``, at full
  precision: the CSV keeps six digits), under ``paper/<id>``;
* the golden observables: every numeric data variable of every study dataset (the
  chapters' and the numerics study's) with at most :data:`MAX_ELEMENTS` elements
  (speeds, peaks, errors, fits; not time series), under
  ``<chapter>/<study>:<variable>[<index>]``; variables marked ``nondeterministic``
  (the numerics study's CPU times) are left out;

and compares them with ``tests/regression/golden/pipeline_ci.json``: equal within
:data:`RTOL` relative (NaN equals NaN), no key added or lost, except the quantities of
:data:`TOLERANCES`, which repeat only roughly on another CPU and are compared within
the tolerance given there with its reason. A failure prints a table of what moved.

Update the goldens after an intended change (one command; review ``git diff``)::

    python tests/regression/gate.py --update

which runs the CI configuration in a scratch copy of the repository, rewrites the
golden file (one key per line, sorted, so the diff reads key by key) and prints the
table of what changed.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

REPO = Path(__file__).resolve().parents[2]
GOLDEN = Path(__file__).resolve().parent / "golden" / "pipeline_ci.json"
CI_CONFIGS = sorted((REPO / ".test" / "config").glob("*.yaml"))
RTOL = 1e-6
MAX_ELEMENTS = 64


@dataclass(frozen=True)
class Tolerance:
    """How closely a gated number must repeat: ``|new - old| <= max(rtol * max(|new|,
    |old|), atol)``.

    Attributes
    ----------
    rtol : float
        Relative tolerance.
    atol : float
        Absolute floor, in the variable's units.
    atol_attr : str, optional
        Take the floor from this attribute of the dataset instead (a bound the study
        itself states).
    adaptive_rtol : float, optional
        Relative tolerance of the elements where the dataset's boolean coordinate
        ``adaptive`` (on the variable's dimensions) is true.
    """

    rtol: float = RTOL
    atol: float = 0.0
    atol_attr: str | None = None
    adaptive_rtol: float | None = None


#: Points of an adaptive method (scipy's solve_ivp): within a factor of 100, a check
#: for gross failure only. Their controller accepts or rejects a step on the last
#: bits of the right-hand side, which numpy's SIMD kernels round differently on
#: different CPUs (and LSODA switches between its stiff and non-stiff methods on
#: them). Measured between two hosts (AMD EPYC of 12-15 and of 12-19): step counts
#: 0.2-9 %, values up to 1.5e-4, errors up to a factor 47 (LSODA, ch5_batch).
ADAPTIVE_RTOL = 0.99

#: The quantities that repeat only roughly across CPUs, as ``(pattern, tolerance,
#: why)``; the pattern is matched (fnmatch) against ``<target>/<study>:<variable>``,
#: the first match wins. Every entry was measured moving between two hosts (12-15
#: and 12-19, the largest move in the reason); all other numbers are gated at RTOL.
TOLERANCES: tuple[tuple[str, Tolerance, str], ...] = (
    ("*:*energy_error", Tolerance(rtol=1e-3),
     "a relative energy drift of 1e-10 to 1e-6: the difference of two nearly equal "
     "sums, whose last bits are round-off (moved 4.5e-5 of itself)"),
    ("numerics/*:reference_check", Tolerance(atol_attr="reference_max_check"),
     "the reference's own convergence check, 1e-14 to 3e-9: round-off; it only has "
     "to stay below the bound the study accepted it under (moved x4.5)"),
    ("numerics/*:default_*error", Tolerance(atol_attr="reference_max_check"),
     "a relative error against the reference is known to within the reference's "
     "accuracy (moved 7.7e-4 of itself, 2e-10 absolute)"),
    ("numerics/*:*error", Tolerance(atol_attr="reference_max_check",
                                    adaptive_rtol=ADAPTIVE_RTOL),
     "as default_error; scipy's points: ADAPTIVE_RTOL (moved x47)"),
    ("numerics/*:value", Tolerance(adaptive_rtol=ADAPTIVE_RTOL),
     "scipy's points: ADAPTIVE_RTOL (moved 1.5e-4)"),
    ("numerics/*:work", Tolerance(adaptive_rtol=ADAPTIVE_RTOL),
     "scipy's right-hand-side calls: ADAPTIVE_RTOL (moved 9 %)"),
    ("numerics/*:order", Tolerance(rtol=0.1),
     "a fitted slope over the errors above 100 x the reference check, whose points "
     "change with the check (moved 3.9 %)"),
    ("numerics/*:order_points", Tolerance(atol=1.0),
     "the number of those points (moved by 1)"),
    ("ch4_hc/*:optimum_err", Tolerance(rtol=1e-3),
     "a fit's standard error from its residuals (moved 4.7e-5)"),
    ("ch5/*:F_max", Tolerance(rtol=0.5),
     "the largest force of a 20 ms run at a contact, reached in late collisions that "
     "amplify round-off (moved 15 %; the first-hump forces F_first agree to 1e-11)"),
    ("ch5/*:alpha_max", Tolerance(rtol=0.5), "ratios of F_max (moved 18 %)"),
    ("ch5/*:alpha_c_max", Tolerance(rtol=0.5), "alpha_c of the run maxima, as alpha_max"),
)


def tolerance_of(name: str) -> Tolerance:
    """The :class:`Tolerance` of a ``<target>/<study>:<variable>`` name."""
    for pattern, tol, _ in TOLERANCES:
        if fnmatch.fnmatchcase(name, pattern):
            return tol
    return Tolerance()


# ----------------------------------------------------------------------------- collect
def _flat(name: str, values: np.ndarray) -> dict[str, float]:
    a = np.asarray(values, dtype=float)
    if a.ndim == 0:
        return {name: float(a)}
    return {f"{name}[{','.join(map(str, idx))}]": float(a[idx]) for idx in np.ndindex(a.shape)}


def study_datasets(results: Path) -> list[Path]:
    """Every dataset of a ``results/`` folder: one folder per target (ch*, contact_laws,
    numerics, ...); figures/, tables/, logs/ and report/ hold none."""
    return sorted(results.glob("*/*.nc"))


def _element_tolerances(name: str, ds: xr.Dataset, var: xr.DataArray
                        ) -> dict[str, tuple[float, float]]:
    """``(rtol, atol)`` of every element of a gated variable (keys as :func:`_flat`)."""
    tol = tolerance_of(name)
    atol = tol.atol
    if tol.atol_attr is not None:
        atol = float(ds.attrs[tol.atol_attr])
    rtol = np.full(var.shape, tol.rtol)
    if tol.adaptive_rtol is not None and "adaptive" in ds.coords and set(
            ds["adaptive"].dims) <= set(var.dims):
        mask = ds["adaptive"].astype(bool).broadcast_like(var).transpose(*var.dims).values
        rtol = np.where(mask, tol.adaptive_rtol, rtol)
    return {k: (float(r), atol) for k, r in _flat(name, rtol).items()}


def collect(results: Path, tolerances: dict[str, tuple[float, float]] | None = None
            ) -> dict[str, float]:
    """Every gated number of one pipeline run's ``results/`` folder.

    ``tolerances``, if given, is filled with the ``(rtol, atol)`` of every key whose
    tolerance is not the default ``(RTOL, 0)`` (:data:`TOLERANCES`).
    """
    out: dict[str, float] = {}
    # every target's folder (ch*, contact_laws, numerics, ...): figures/, tables/,
    # logs/ and report/ hold no values files or datasets
    for vf in sorted(results.glob("*/values.yaml")):
        for pid, entry in (yaml.safe_load(vf.read_text()) or {}).items():
            v = entry.get("value")
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out[f"paper/{pid}"] = float(v)
    for nc in sorted(study_datasets(results)):
        with xr.open_dataset(nc) as ds:
            for name, var in sorted(ds.data_vars.items()):
                if var.attrs.get("nondeterministic"):
                    continue  # a measurement of the machine (CPU time), not a result
                if var.size <= MAX_ELEMENTS and np.issubdtype(var.dtype, np.number):
                    key = f"{nc.parent.name}/{nc.stem}:{name}"
                    out.update(_flat(key, var.values))
                    if tolerances is not None:
                        tolerances.update({k: t for k, t in _element_tolerances(
                            key, ds, var).items() if t != (RTOL, 0.0)})
    return out


# ----------------------------------------------------------------------------- compare
def _same(new: float, old: float, rtol: float, atol: float = 0.0) -> bool:
    if math.isnan(new) or math.isnan(old):
        return math.isnan(new) and math.isnan(old)
    return abs(new - old) <= max(rtol * max(abs(old), abs(new)), atol) or new == old


def compare(new: dict[str, float], golden: dict[str, float], rtol: float = RTOL,
            tolerances: dict[str, tuple[float, float]] | None = None
            ) -> list[tuple[str, float | None, float | None, float | None]]:
    """Rows ``(key, golden, new, relative change)`` of every number that moved.

    Numbers are compared within ``rtol``, or the ``(rtol, atol)`` that ``tolerances``
    gives their key (:func:`collect`). A key only in ``golden`` has ``new`` None
    (lost), one only in ``new`` has ``golden`` None (added); the relative change is
    ``new / golden - 1`` where both are finite and the golden is not zero.
    """
    tolerances = tolerances or {}
    rows = []
    for key in sorted(set(new) | set(golden)):
        g, n = golden.get(key), new.get(key)
        if g is not None and n is not None and _same(n, g, *tolerances.get(key, (rtol,))):
            continue
        rel = None
        if g is not None and n is not None and g != 0 and math.isfinite(g) and math.isfinite(n):
            rel = n / g - 1.0
        rows.append((key, g, n, rel))
    return rows


def table(rows: list[tuple[str, float | None, float | None, float | None]],
          limit: int = 60) -> str:
    """The rows of :func:`compare` as a fixed-width text table (at most ``limit``)."""
    def f(x: float | None) -> str:
        return "-" if x is None else f"{x:.10g}"

    width = max([len("quantity")] + [len(r[0]) for r in rows[:limit]])
    lines = [f"{'quantity':<{width}}  {'golden':>18}  {'now':>18}  {'rel. change':>12}",
             "-" * (width + 54)]
    for key, g, n, rel in rows[:limit]:
        r = "lost" if n is None else "added" if g is None else (
            "-" if rel is None else f"{rel:+.3e}")
        lines.append(f"{key:<{width}}  {f(g):>18}  {f(n):>18}  {r:>12}")
    if len(rows) > limit:
        lines.append(f"... and {len(rows) - limit} more")
    return "\n".join(lines)


def check(results: Path, golden_path: Path = GOLDEN, rtol: float = RTOL) -> None:
    """Raise AssertionError with the table of :func:`compare` if anything moved."""
    tol: dict[str, tuple[float, float]] = {}
    new = collect(results, tol)
    if not new:
        raise AssertionError(f"no gated numbers under {results}: did the pipeline run?")
    golden = json.loads(golden_path.read_text())
    rows = compare(new, golden, rtol, tol)
    if rows:
        raise AssertionError(
            f"regression gate: {len(rows)} of {len(golden)} golden numbers moved beyond "
            f"{rtol:g} relative (or their tolerance in gate.TOLERANCES) "
            f"({golden_path.name}; after an intended change run "
            f"`python tests/regression/gate.py --update` and review the diff)\n"
            + table(rows))


def write_golden(values: dict[str, float], path: Path = GOLDEN) -> None:
    """Write the goldens, one key per line, sorted (NaN as JSON NaN)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(dict(sorted(values.items())), indent=1) + "\n")


# ----------------------------------------------------------------------------- run
def scratch_copy(dest: Path, repo: Path = REPO) -> Path:
    """Copy the repository's tracked and untracked-but-not-ignored files to ``dest``
    (no ``results/``, no ``.snakemake/``), and numba's compiled code where the
    repository has it (:func:`copy_numba_cache`)."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=repo,
                           capture_output=True, text=True, check=True).stdout.split()
    for rel in files:
        src = repo / rel
        if rel.startswith(("results/", ".snakemake/")) or not src.is_file():
            continue
        dst = dest / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dst)
    copy_numba_cache(repo / "src", dest / "src")
    return dest


#: numba's cache files in a package's ``__pycache__`` folders (index, compiled code)
#: and the registry's fingerprint beside them (granular.laws.registry.fingerprint)
NUMBA_CACHE_FILES = ("*.nbi", "*.nbc", "granular-kernel-registry.sha256")


def copy_numba_cache(src_root: Path, dest_root: Path, overwrite: bool = True) -> int:
    """Copy numba's cache of the package under ``src_root`` to the same folders under
    ``dest_root``; returns how many files were copied. Each file is written beside its
    target and renamed onto it, so that a process loading the cache at ``dest_root``
    meanwhile (another test worker) never reads half a file; ``overwrite=False`` keeps
    the files ``dest_root`` already has (its index may list more specializations).

    numba keys a cached function on its source file's modification time and size, not
    on its path, and :func:`scratch_copy` keeps both (``copy2``), so a scratch copy can
    use the code compiled for the original: a cold compile of the kernel takes about a
    minute of a core (61 s measured beside other jobs, 1.6 s warm), and every scratch
    pipeline paid it again, in every job that started before the first had written its
    cache. numba still checks each entry against the copy's sources, so a file that
    differs compiles afresh.
    """
    n = 0
    for cache in src_root.rglob("__pycache__"):
        target = dest_root / cache.relative_to(src_root)
        if not target.parent.is_dir():
            continue
        for pattern in NUMBA_CACHE_FILES:
            for f in cache.glob(pattern):
                dest = target / f.name
                if not overwrite and dest.exists():
                    continue
                target.mkdir(exist_ok=True)
                part = target / f".{f.name}.{os.getpid()}.part"
                shutil.copy2(f, part)
                os.replace(part, dest)
                n += 1
    return n


def ci_command(*targets: str, cores: int = 2) -> list[str]:
    """The snakemake command line of the CI configuration."""
    cmd = [sys.executable, "-m", "snakemake", *targets, "--cores", str(cores)]
    if CI_CONFIGS:
        cmd += ["--configfile", *[str(c.relative_to(REPO)) for c in CI_CONFIGS]]
    return cmd


def pipeline_env(src: Path = REPO / "src") -> dict[str, str]:
    """Environment of a pipeline subprocess: the package from ``src``, headless plots."""
    env = dict(os.environ, MPLBACKEND="Agg")
    env["PYTHONPATH"] = os.pathsep.join([str(src), *filter(None, [env.get("PYTHONPATH")])])
    return env


def run_ci(workdir: Path, *targets: str, timeout: float = 900) -> subprocess.CompletedProcess:
    """Run the CI configuration in ``workdir``; raise with the log tail on failure."""
    r = subprocess.run(ci_command(*targets), cwd=workdir, capture_output=True, text=True,
                       timeout=timeout, env=pipeline_env())
    if r.returncode != 0:
        raise RuntimeError("CI pipeline failed:\n" + r.stdout[-3000:] + r.stderr[-3000:])
    return r


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--update", action="store_true",
                    help="rewrite tests/regression/golden/pipeline_ci.json")
    ap.add_argument("--results", type=Path,
                    help="check an existing results/ folder of a CI-configuration run "
                         "instead of running it")
    ap.add_argument("--golden", type=Path, default=GOLDEN,
                    help="check against this golden file (default: %(default)s)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="granular-gate-") as tmp:
        if args.results:
            results = args.results
        else:
            work = scratch_copy(Path(tmp))
            run_ci(work)
            results = work / "results"
        if args.update:
            new = collect(results)
            old = json.loads(GOLDEN.read_text()) if GOLDEN.exists() else {}
            rows = compare(new, old)
            write_golden(new)
            print(f"wrote {GOLDEN} ({len(new)} numbers, {len(rows)} changed)")
            if rows:
                print(table(rows, limit=10**6))
            return 0
        try:
            check(results, args.golden)
        except AssertionError as exc:
            print(exc)
            return 1
        print(f"regression gate: all numbers within {RTOL:g} of {args.golden.name} (or "
              "their tolerance in TOLERANCES)")
        return 0


if __name__ == "__main__":
    sys.exit(main())
