"""Reading scene files from disk, within resource bounds.

:func:`read_scene_file` needs neither numpy nor numba: the CLI refuses a bad file
before the numerical core is loaded. :func:`load_scene` then validates the mapping.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from granular.base.safety import LIMITS, Limits, load_yaml_file
from granular.scene.precheck import precheck

if TYPE_CHECKING:
    from granular.base.materials import Material
    from granular.scene.build import Scene

__all__ = ["load_scene", "read_scene_file"]


def read_scene_file(path: str | Path, limits: Limits = LIMITS) -> dict[str, Any]:
    """Read a YAML scene file and run the checks that precede building.

    Parameters
    ----------
    path : str or Path
    limits : Limits
        File size, YAML expansion, depth and scalar bounds
        (:class:`granular.base.safety.Limits`).

    Returns
    -------
    dict
        The raw scene mapping.

    Raises
    ------
    SceneError
        Missing, unreadable, oversized, binary or non-UTF-8 file; invalid or bounded-out
        YAML; a text field too long or with control characters; entries of a wrong type.
    """
    raw = load_yaml_file(path, "scene", limits)
    precheck(raw)
    return raw


def load_scene(path: str | Path, materials: dict[str, Material] | None = None) -> Scene:
    """Read a YAML scene file and validate it (see :func:`build_scene`)."""
    from granular.scene.build import build_scene

    return build_scene(read_scene_file(path), materials)
