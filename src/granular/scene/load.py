"""Reading scene files from disk."""

from __future__ import annotations

from pathlib import Path

import yaml

from granular.core.errors import SceneError
from granular.core.materials import Material
from granular.scene.build import Scene, build_scene

__all__ = ["load_scene"]


def load_scene(path: str | Path, materials: dict[str, Material] | None = None) -> Scene:
    """Read a YAML scene file and validate it (see :func:`build_scene`)."""
    p = Path(path)
    if not p.is_file():
        raise SceneError("scene", f"file not found: {p}")
    try:
        raw = yaml.safe_load(p.read_text())
    except yaml.YAMLError as exc:
        first = str(exc).splitlines()[0] if str(exc) else "invalid YAML"
        raise SceneError("scene", f"not valid YAML ({first})") from None
    return build_scene(raw, materials)
