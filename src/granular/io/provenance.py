"""Provenance attributes a pipeline job adds to its dataset.

The package's own attributes (:func:`granular.io.dataset.study_attrs`) name the
package version, the commit and the scene hashes; a pipeline job adds the digest of
the configuration it ran with (its params: the study's config slice and the constants
of the materials it uses) and the versions of the libraries that computed it. Two runs
of one commit and one config give bitwise-identical data variables; these attributes
say which commit, config and library versions that was.
"""

from __future__ import annotations

import hashlib
import json
import platform
from importlib import metadata

__all__ = ["LIBRARIES", "config_digest", "job_provenance", "library_versions"]

LIBRARIES = ("numpy", "numba", "scipy", "xarray", "netCDF4", "snakemake")


def config_digest(*parts: object) -> str:
    """SHA-256 (first 16 hex digits) of a canonical JSON form of ``parts``.

    Keys are sorted and floats written with ``repr`` precision, so equal configs give
    equal digests whatever the order of their YAML keys.
    """
    text = json.dumps(parts, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def library_versions() -> dict[str, str]:
    """``{"version_<lib>": version}`` of :data:`LIBRARIES` and Python."""
    out = {"version_python": platform.python_version()}
    for lib in LIBRARIES:
        try:
            out[f"version_{lib}"] = metadata.version(lib)
        except metadata.PackageNotFoundError:
            out[f"version_{lib}"] = "not installed"
    return out


def job_provenance(cfg: object, materials: object, code: str | None = None) -> dict[str, str]:
    """Attributes of one pipeline job: config digest, code digest, library versions.

    Parameters
    ----------
    cfg : object
        The job's config slice (``params.cfg``).
    materials : object
        The material constants it uses (``params.materials``).
    code : str, optional
        The digest of the package code it ran (``params.code``).
    """
    out = {"config_digest": config_digest(cfg, materials)}
    if code:
        out["code_digest"] = code
    out.update(library_versions())
    return out
