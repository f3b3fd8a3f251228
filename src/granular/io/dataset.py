"""Run results as self-describing xarray Datasets, and atomic netCDF writes.

Every variable carries CF-style ``units`` and ``long_name``; the provenance (package
version, git commit, scene hash, integrator, dt, stability margin, energy error) and
what the run's checks saw (links beyond the range their law holds for, links that
closed) sit in the global attributes.

Every file the package writes follows the CF conventions 1.8 (:func:`cf_encoded`:
``Conventions`` and ``history``, no fill value on coordinate variables, integers of the
types CF 1.8 knows), checked by the IOOS ``compliance-checker --test=cf:1.8`` in
``tests/unit/test_cf.py``. CF 1.8 is named, not 1.10: it is the newest version that
checker tests, and it reports a file naming another as not following it.
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

import numpy as np
import xarray as xr

from granular.base.errors import DatasetError, OutputError
from granular.base.version import __version__
from granular.core.results import BatchResult, RunResult
from granular.io.atomic import write_atomic
from granular.io.variables import attrs
from granular.laws import registry

__all__ = ["to_dataset", "batch_dataset", "write_netcdf", "provenance", "git_commit",
           "study_attrs", "open_study", "cf_encoded", "validity_attrs", "CHECKED_ATTRS",
           "CONVENTIONS"]

#: the conventions every written dataset names (see the module docstring)
CONVENTIONS = "CF-1.8"


@lru_cache(maxsize=1)
def git_commit() -> str:
    """Commit of the checkout the package runs from ("unknown" outside git)."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                             text=True, timeout=5, check=False)
        sha = out.stdout.strip()
        if out.returncode != 0 or not sha:
            return "unknown"
        # untracked files that git does not ignore (new modules) also make a build dirty
        dirty = subprocess.run(["git", "status", "--porcelain"],
                               cwd=here, capture_output=True, text=True, timeout=5,
                               check=False).stdout.strip()
        return sha + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def provenance(res: RunResult, scene_hash: str = "", scene_name: str = "") -> dict:
    """Global attributes describing how a dataset was made."""
    return {
        "title": f"granular chain run: {scene_name}" if scene_name else "granular chain run",
        "source": f"granular-chains {__version__}",
        "granular_version": __version__,
        "git_commit": git_commit(),
        "scene_name": scene_name,
        "scene_hash": scene_hash,
        "integrator": "velocity-verlet (numba)",
        "dt": res.dt,
        "dt_crit": res.dt_crit,
        "stability_margin": res.stability_margin,
        "energy_error": res.energy_error,
        "energy_tolerance": res.numerics.energy_tolerance,
        "links_beyond_calibrated_range": int(res.beyond_range.size),
        **validity_attrs([res]),
        "dt_refinements": res.refinements,
        "integrator_order": res.numerics.order,
        "momentum_error": res.momentum_error,
        "nsteps": res.nsteps,
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu)",
        "Conventions": CONVENTIONS,
    }


def validity_attrs(results: list[RunResult]) -> dict:
    """What the runs' checks saw, as global attributes.

    ``links_beyond_validity``: links (of all runs) whose largest approach went beyond
    the range their law holds for (the calibrated range of a tabulated law, which
    ``links_beyond_calibrated_range`` counts alone, or a closed-form law's small-strain
    limit); ``validity_ratio_max``: the worst largest approach over its limit (> 1:
    beyond it; 0: no law with a limit, or no link closed); ``links_closed``: links that
    carried load; ``checks_note``: ``"no contact formed"`` or ``"no motion"`` when the
    energy error and stability margin of a run measured nothing (empty otherwise).
    """
    notes = sorted({r.nothing_tested for r in results if r.nothing_tested})
    return {
        "links_beyond_validity": int(sum(r.beyond_validity.size for r in results)),
        "validity_ratio_max": float(max((r.validity_ratio for r in results), default=0.0)),
        "links_closed": int(sum(r.links_closed for r in results)),
        "checks_note": ", ".join(notes) if len(results) == 1 else
        (f"{sum(bool(r.nothing_tested) for r in results)} of {len(results)} runs: "
         + ", ".join(notes) if notes else ""),
    }


def _run_variables(res: RunResult) -> tuple[dict, dict]:
    """Coordinates and data variables of one run, as (name -> (dims, values))."""
    s = res.system
    coords = {
        "time": ("time", res.time),
        "contact": ("contact", res.links),
        "particle": ("particle", res.bodies),
        "contact_label": ("contact", np.array([s.link_label[i] for i in res.links],
                                              dtype=str)),
        "contact_kind": ("contact", np.array([registry.kind_of(int(s.kind[i])).name
                                              for i in res.links], dtype=str)),
        "particle_label": ("particle", np.array([s.body_label[i] for i in res.bodies],
                                                dtype=str)),
        "energy_time": ("energy_time", res.energy[:, 0]),
    }
    data = {
        "peak_contact_force": ("contact", res.peak_force),
        "peak_time": ("contact", res.peak_force_time),
        "peak_velocity": ("particle", res.peak_velocity),
        "peak_velocity_time": ("particle", res.peak_velocity_time),
        "max_overlap": ("contact", np.maximum(res.dmax[res.links], 0.0)),
        "mass": ("particle", s.mass[res.bodies]),
        "spacing": ("contact", s.spacing[res.links]),
        "kinetic_energy": ("energy_time", res.energy[:, 1]),
        "potential_energy": ("energy_time", res.energy[:, 2]),
        "dissipated_energy": ("energy_time", res.energy[:, 3]),
        "input_work": ("energy_time", res.energy[:, 4]),
    }
    if res.contact_force is not None:
        data["contact_force"] = (("time", "contact"), res.contact_force)
    if res.velocity is not None:
        data["velocity"] = (("time", "particle"), res.velocity)
    if res.displacement is not None:
        data["displacement"] = (("time", "particle"), res.displacement)
    return coords, data


def _with_attrs(table: dict) -> dict:
    return {k: (dims, val, attrs(k)) for k, (dims, val) in table.items()}


def to_dataset(res: RunResult, scene_hash: str = "", scene_name: str = "",
               extra_attrs: dict | None = None) -> xr.Dataset:
    """Convert a :class:`RunResult` into an xarray Dataset.

    Dimensions: ``time`` (R), ``contact`` (recorded links), ``particle`` (recorded
    bodies), ``energy_time`` (C). Peak variables are per recorded contact/particle.
    Units and long names come from :mod:`granular.io.variables`.
    """
    coords, data = _run_variables(res)
    ds = xr.Dataset(_with_attrs(data), coords=_with_attrs(coords))
    ds.attrs.update(provenance(res, scene_hash, scene_name))
    if extra_attrs:
        ds.attrs.update(extra_attrs)
    return ds


def batch_dataset(batch: BatchResult, parameters: dict[str, tuple[np.ndarray, dict]],
                  name: str = "batch") -> xr.Dataset:
    """One dataset for a batch: every run variable gains a leading ``member`` axis,
    with the swept parameters as coordinates along it.

    Parameters
    ----------
    batch : BatchResult
        Members with the same recorded contacts and particles (same local indices).
    parameters : dict
        ``name -> (values (M,), {units, long_name})``: what distinguishes the members.
    name : str
        Study name for the attributes.

    Time series are kept only when every member shares one sample grid (one kernel
    group); otherwise only the per-member maxima, energy errors and energy samples'
    summaries are stored.
    """
    M = len(batch.members)
    per = [_run_variables(r) for r in batch.members]
    coords = {"member": ("member", np.arange(M), attrs("member"))}
    for pname, (vals, pattrs) in parameters.items():
        vals = np.asarray(vals)
        if vals.shape != (M,):
            raise ValueError(f"parameter {pname!r} needs {M} values, got {vals.shape}")
        coords[pname] = ("member", vals, dict(pattrs))
    first_c, _ = per[0]
    for key in ("contact", "particle", "contact_label", "contact_kind", "particle_label"):
        coords[key] = (first_c[key][0], first_c[key][1], attrs(key))
    same_grid = all(np.array_equal(p[0]["time"][1], first_c["time"][1]) for p in per)
    same_E = all(np.array_equal(p[0]["energy_time"][1], first_c["energy_time"][1])
                 for p in per)
    if same_grid:
        coords["time"] = ("time", first_c["time"][1], attrs("time"))
    if same_E:
        coords["energy_time"] = ("energy_time", first_c["energy_time"][1],
                                 attrs("energy_time"))
    data = {}
    for key, (dims, _val) in per[0][1].items():
        dims = (dims,) if isinstance(dims, str) else tuple(dims)
        if ("time" in dims and not same_grid) or ("energy_time" in dims and not same_E):
            continue
        try:
            stacked = np.stack([p[1][key][1] for p in per])
        except ValueError:
            raise ValueError(f"batch members record different shapes of {key!r}: give "
                             "every member the same record") from None
        data[key] = (("member", *dims), stacked, attrs(key))
    data["energy_error"] = ("member", np.array([r.energy_error for r in batch.members]),
                            attrs("energy_error"))
    data["stability_margin"] = ("member", np.array([r.stability_margin
                                                    for r in batch.members]),
                                attrs("stability_margin"))
    data["dt"] = ("member", np.array([r.dt for r in batch.members]), attrs("dt"))
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(study_attrs(batch.members, [], name))
    ds.attrs["batch_groups"] = len(batch.groups)
    ds.attrs["step_overhead"] = batch.step_overhead
    return ds


def write_netcdf(ds: xr.Dataset, path: str | Path, isolate: bool | None = None,
                 on_replaced: Callable[[], None] | None = None) -> Path:
    """Write ``ds`` to ``path`` atomically (see :mod:`granular.io.atomic`).

    The data go to a temporary file in the same folder, which replaces ``path`` only
    once complete: a failed or interrupted write leaves no file, and an existing file
    stays intact until the new one is whole. The netCDF library runs in a child process
    (``isolate``), so Ctrl-C or SIGTERM stops a large write at once instead of
    deadlocking in it. A symbolic link is written through; a replaced file keeps its
    permission bits.

    Parameters
    ----------
    ds : xarray.Dataset
    path : str or Path
    isolate, on_replaced : optional
        See :func:`granular.io.atomic.write_atomic`.

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    OutputError
        The filesystem refused the file.
    """
    ds = cf_encoded(ds)
    try:
        return write_atomic(lambda tmp: ds.to_netcdf(tmp, engine="netcdf4"), path, isolate,
                            on_replaced)
    except RuntimeError as exc:
        # the netCDF/HDF5 library reports a failed write (full disk, quota, I/O error) as
        # "NetCDF: HDF error" without an errno: an I/O failure, with the free space
        if "NetCDF:" not in str(exc) and "HDF" not in str(exc):
            raise
        folder = Path(os.path.abspath(path)).parent
        try:
            st = os.statvfs(folder)
            free = f"; {st.f_bavail * st.f_frsize / 1e6:.1f} MB free in {folder}"
        except OSError:
            free = ""
        msg = str(exc).split(": ", 1)[-1] if str(exc).startswith("RuntimeError") else str(exc)
        raise OutputError(str(path), f"the netCDF library failed writing ({msg}){free}"
                          ) from None




def cf_encoded(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` as it is written, following CF 1.8.

    The values are not touched: a shallow copy gains ``Conventions`` (when it has none)
    and a line of ``history`` (appended to any it has), and the encoding of its
    variables (any they had is kept) writes coordinate variables without
    ``_FillValue`` (CF 2.5.1: a coordinate has no missing values) and integer
    coordinates (indices: ``contact``, ``particle``, ``member``) of 64 bits, which CF 1.8
    does not list (2.2), as 32-bit integers when their values fit (read back equal; 32
    bits, not fewer, so that arithmetic on an index does not wrap). Data variables keep
    their type, so that every number a reader gets is the same, bit for bit: an int64
    data variable is the one thing left for the module that makes it to change.

    Returns
    -------
    xarray.Dataset
        The copy to write (``ds`` itself is left as it was).
    """
    out = ds.copy(deep=False)
    out.attrs = dict(ds.attrs)
    out.attrs.setdefault("Conventions", CONVENTIONS)
    stamp = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    line = f"{stamp} written by granular-chains {__version__}"
    old = str(out.attrs.get("history", "")).strip()
    out.attrs["history"] = f"{old}\n{line}" if old else line
    i32 = np.iinfo(np.int32)
    for name, var in out.variables.items():
        if name in out.dims and var.dims == (name,):
            var.encoding["_FillValue"] = None
        if name not in out.coords or var.dtype.kind not in "iu" or var.dtype.itemsize < 8 \
                and var.dtype.kind == "i":
            continue
        vals = var.values
        if not vals.size or (i32.min <= int(vals.min()) and int(vals.max()) <= i32.max):
            var.encoding["dtype"] = np.dtype(np.int32)
    return out


def study_attrs(results: list[RunResult], hashes: list[str], name: str) -> dict:
    """Global attributes of a dataset assembled from several runs.

    The numerical-safety figures are the worst over the runs (largest energy error,
    smallest stability margin); the scene hash covers all the runs' scenes.
    """
    import hashlib

    h = hashlib.sha256("".join(hashes).encode()).hexdigest()
    return {
        "title": f"granular study: {name}",
        "source": f"granular-chains {__version__}",
        "granular_version": __version__,
        "git_commit": git_commit(),
        "scene_name": name,
        "scene_hash": h,
        "n_runs": len(results),
        "integrator": "velocity-verlet (numba)",
        "dt_min": min(r.dt for r in results),
        "dt_max": max(r.dt for r in results),
        "stability_margin": min(r.stability_margin for r in results),
        "energy_error": max(r.energy_error for r in results),
        # links of all runs whose tabulated law was used past its last point
        "links_beyond_calibrated_range": int(sum(r.beyond_range.size for r in results)),
        **validity_attrs(results),
        "energy_tolerance": max(r.numerics.energy_tolerance for r in results),
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu)",
        "Conventions": CONVENTIONS,
    }


#: the attributes a pipeline job's dataset carries and a reader checks (:func:`open_study`)
CHECKED_ATTRS = ("study", "config_digest", "code_digest")


def open_study(path: str | Path, expect: dict | None = None, load: bool = True) -> xr.Dataset:
    """Load a dataset a pipeline job reads, after checking it is the one it expects.

    A reader that trusted its input would fail inside a figure with a ``KeyError``
    (another study's file) or a chain of HDF tracebacks (a truncated file), and the file
    would stay to fail again. Here a bad file fails in one line that names it, and is
    moved aside (``<name>.rejected``) so that the next run of the workflow rebuilds it.

    Parameters
    ----------
    path : str or Path
        The dataset.
    expect : dict, optional
        What it must carry (:data:`CHECKED_ATTRS`): ``study`` (``<target>/<name>``), and
        the ``config_digest`` and ``code_digest`` of the job that writes it. None: only
        readability is checked.
    load : bool
        False: the attributes only (an empty Dataset that carries them), for readers of
        the provenance.

    Raises
    ------
    DatasetError
        Missing, unreadable, another study's, or made with other settings or code.
    """
    p = Path(path)
    if not p.is_file():
        raise DatasetError(str(path), "missing; rerun the workflow to make it")
    try:
        if load:
            ds = xr.load_dataset(p, engine="netcdf4")
        else:
            with xr.open_dataset(p, engine="netcdf4") as f:
                ds = xr.Dataset(attrs=dict(f.attrs))
    except (OSError, ValueError, RuntimeError, KeyError) as exc:
        reason = str(exc).splitlines()[0][:120] if str(exc) else type(exc).__name__
        raise DatasetError(str(path), f"not a readable netCDF file ({reason}); "
                                      + _set_aside(p)) from None
    for key in CHECKED_ATTRS if expect else ():
        want, got = expect.get(key), ds.attrs.get(key)
        if want is not None and got != want:
            what = ("holds study " + (f"{got}" if got else "(none named)") + f", not {want}"
                    if key == "study" else
                    f"was made with other {'settings' if key == 'config_digest' else 'code'}"
                    f" ({key} {got or '(none)'}, expected {want})")
            raise DatasetError(str(path), f"{what}; " + _set_aside(p))
    return ds


def _set_aside(p: Path) -> str:
    """Move a rejected dataset aside (nothing is deleted), so the workflow rebuilds it."""
    target = p.with_name(p.name + ".rejected")
    try:
        os.replace(p, target)
    except OSError as exc:
        return f"delete it and rerun (could not move it aside: {exc.strerror})"
    return f"moved aside to {target.name}; rerun the workflow to rebuild it"
