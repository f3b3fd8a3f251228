"""Run results as self-describing xarray Datasets, and atomic netCDF writes.

Every variable carries CF-style ``units`` and ``long_name``; the provenance (package
version, git commit, scene hash, integrator, dt, stability margin, energy error) sits
in the global attributes.
"""

from __future__ import annotations

import os
import subprocess
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

import numpy as np
import xarray as xr

from granular import __version__
from granular.core.errors import OutputError
from granular.io.atomic import write_atomic
from granular.numerics.integrate import RunResult

__all__ = ["to_dataset", "write_netcdf", "provenance", "git_commit", "study_attrs"]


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
        "dt_refinements": res.refinements,
        "integrator_order": res.numerics.order,
        "momentum_error": res.momentum_error,
        "nsteps": res.nsteps,
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu)",
        "Conventions": "CF-1.10",
    }


def to_dataset(res: RunResult, scene_hash: str = "", scene_name: str = "",
               extra_attrs: dict | None = None) -> xr.Dataset:
    """Convert a :class:`RunResult` into an xarray Dataset.

    Dimensions: ``time`` (R), ``contact`` (recorded links), ``particle`` (recorded
    bodies), ``energy_time`` (C). Peak variables are per recorded contact/particle.
    """
    s = res.system
    coords = {
        "time": ("time", res.time, {"units": "s", "long_name": "time"}),
        "contact": ("contact", res.links, {"long_name": "contact index (k joins bodies k, k+1)"}),
        "particle": ("particle", res.bodies, {"long_name": "body index (0 striker/piston)"}),
        "contact_label": ("contact", np.array([s.link_label[i] for i in res.links], dtype=str),
                          {"long_name": "bodies joined by the contact"}),
        "particle_label": ("particle", np.array([s.body_label[i] for i in res.bodies],
                                                dtype=str), {"long_name": "body name"}),
        "energy_time": ("energy_time", res.energy[:, 0], {"units": "s",
                                                          "long_name": "energy sample time"}),
    }
    data = {
        "peak_contact_force": ("contact", res.peak_force,
                               {"units": "N", "long_name": "maximum contact force"}),
        "peak_time": ("contact", res.peak_force_time,
                      {"units": "s", "long_name": "time of maximum contact force"}),
        "peak_velocity": ("particle", res.peak_velocity,
                          {"units": "m s-1", "long_name": "maximum particle velocity"}),
        "peak_velocity_time": ("particle", res.peak_velocity_time,
                               {"units": "s", "long_name": "time of maximum particle velocity"}),
        "max_overlap": ("contact", np.maximum(res.dmax[res.links], 0.0),
                        {"units": "m", "long_name": "largest approach of the contact"}),
        "mass": ("particle", s.mass[res.bodies], {"units": "kg", "long_name": "body mass"}),
        "spacing": ("contact", s.spacing[res.links],
                    {"units": "m", "long_name": "centre distance of the bodies at touch"}),
        "kinetic_energy": ("energy_time", res.energy[:, 1],
                           {"units": "J", "long_name": "kinetic energy"}),
        "potential_energy": ("energy_time", res.energy[:, 2],
                             {"units": "J", "long_name": "potential energy"}),
        "dissipated_energy": ("energy_time", res.energy[:, 3],
                              {"units": "J", "long_name": "energy removed by dissipation"}),
        "input_work": ("energy_time", res.energy[:, 4],
                       {"units": "J", "long_name": "work of driven boundaries"}),
    }
    if res.contact_force is not None:
        data["contact_force"] = (("time", "contact"), res.contact_force,
                                 {"units": "N", "long_name": "contact force (compression > 0)"})
    if res.velocity is not None:
        data["velocity"] = (("time", "particle"), res.velocity,
                            {"units": "m s-1", "long_name": "particle velocity"})
    if res.displacement is not None:
        data["displacement"] = (("time", "particle"), res.displacement,
                                {"units": "m", "long_name": "particle displacement"})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(provenance(res, scene_hash, scene_name))
    if extra_attrs:
        ds.attrs.update(extra_attrs)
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
        "energy_tolerance": max(r.numerics.energy_tolerance for r in results),
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu)",
        "Conventions": "CF-1.10",
    }
