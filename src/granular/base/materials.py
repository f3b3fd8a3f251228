"""Material table: named elastic constants with their sources.

The table lives in ``config/materials.yaml`` at the repository root. A scene names a
material (``material: steel_t2``) or gives the constants inline
(``material: {E: 200e9, rho: 7800, nu: 0.3}``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from granular.base.errors import SceneError
from granular.base.safety import escape, load_yaml_file, show

__all__ = ["Material", "default_materials_path", "load_materials", "resolve_material"]


@dataclass(frozen=True)
class Material:
    """Isotropic linear-elastic material.

    Attributes
    ----------
    name : str
        Key in the material table, or ``"inline"``.
    E : float
        Young's modulus [Pa], > 0.
    rho : float
        Density [kg/m^3], > 0.
    nu : float
        Poisson's ratio [-], in (-1, 0.5).
    source : str
        Where the values come from.
    """

    name: str
    E: float
    rho: float
    nu: float
    source: str = ""

    @property
    def bar_speed(self) -> float:
        """1D elastic (bar) wave speed ``sqrt(E/rho)`` [m/s]."""
        return math.sqrt(self.E / self.rho)


def default_materials_path() -> Path:
    """Path of the material table.

    ``$GRANULAR_MATERIALS`` if set, else ``config/materials.yaml`` of the checkout the
    package was installed from (editable install, the supported way).
    """
    env = os.environ.get("GRANULAR_MATERIALS")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[3] / "config" / "materials.yaml"


@lru_cache(maxsize=8)
def _load(path: str) -> dict[str, Material]:
    p = Path(path)
    if not p.exists():
        raise SceneError("materials", f"material table not found at {escape(str(p), 200)} "
                                      "(set GRANULAR_MATERIALS or give --materials)")
    raw = load_yaml_file(p, "materials")
    if raw is None:
        raw = {}
    if not isinstance(raw, dict):
        raise SceneError("materials", f"{escape(str(p), 200)} must be a mapping of material "
                                      "names to {E, rho, nu}, got " + show(raw))
    table: dict[str, Material] = {}
    for name, entry in raw.items():
        if not isinstance(name, str) or not name or len(name) > 100:
            raise SceneError("materials", f"material names must be text of 1 to 100 "
                                          f"characters, got {show(name)}")
        table[name] = check_material(entry, f"materials.{escape(name, 100)}", name=name)
    return table


def load_materials(path: str | Path | None = None) -> dict[str, Material]:
    """Load and validate the material table.

    Parameters
    ----------
    path : str or Path, optional
        YAML file; defaults to :func:`default_materials_path`.

    Returns
    -------
    dict of str to Material
    """
    return dict(_load(str(path or default_materials_path())))


def _positive(value: Any, key: str, unit: str) -> float:
    if isinstance(value, bool):
        raise SceneError(key, f"must be a number > 0 ({unit}), got {show(value)}")
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise SceneError(key, f"must be a number > 0 ({unit}), got {show(value)}") from None
    if not math.isfinite(x) or x <= 0.0:
        raise SceneError(key, f"must be a finite number > 0 ({unit}), got {show(value)}")
    return x


def check_material(entry: Any, key: str, name: str = "inline") -> Material:
    """Validate a mapping ``{E, rho, nu[, source, description]}`` into a Material."""
    if not isinstance(entry, dict):
        raise SceneError(key, "must be a mapping with E [Pa], rho [kg/m^3], nu [-]")
    allowed = {"E", "rho", "nu", "source", "description"}
    unknown = sorted((k for k in entry if k not in allowed), key=str)
    if unknown:
        raise SceneError(f"{key}.{escape(str(unknown[0]), 40)}",
                         f"unknown key; allowed: {sorted(allowed)}")
    for k in ("E", "rho", "nu"):
        if k not in entry:
            raise SceneError(f"{key}.{k}", "required")
    E = _positive(entry["E"], f"{key}.E", "Pa")
    rho = _positive(entry["rho"], f"{key}.rho", "kg/m^3")
    try:
        if isinstance(entry["nu"], bool):
            raise TypeError
        nu = float(entry["nu"])
    except (TypeError, ValueError, OverflowError):
        raise SceneError(f"{key}.nu",
                         f"must be a number in (-1, 0.5), got {show(entry['nu'])}") from None
    if not (-1.0 < nu < 0.5):
        raise SceneError(f"{key}.nu", f"must be in (-1, 0.5), got {show(entry['nu'])}")
    return Material(name=name, E=E, rho=rho, nu=nu, source=str(entry.get("source", "")))


def resolve_material(spec: Any, key: str, table: dict[str, Material]) -> Material:
    """Turn a scene's material entry (a name or an inline mapping) into a Material."""
    if isinstance(spec, str):
        if spec not in table:
            raise SceneError(key, f"unknown material {show(spec)}; known: {sorted(table)}")
        return table[spec]
    return check_material(spec, key)
