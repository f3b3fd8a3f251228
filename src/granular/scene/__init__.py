"""Scene files and programmatic chain builders.

A scene (YAML file or config mapping) is validated section by section into a
:class:`~granular.core.system.System`; :mod:`granular.scene.chains` builds common
chains directly in Python.

The names below are loaded on first use, so that reading and pre-checking a scene file
(:mod:`granular.scene.load`, :mod:`granular.scene.precheck`) does not import the
numerical core.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # the static form of the lazy names (type checkers, code digests)
    from granular.scene.build import SCENE_KEYS, Scene, build_scene, scene_hash
    from granular.scene.load import load_scene

__all__ = ["Scene", "build_scene", "load_scene", "scene_hash", "SCENE_KEYS"]

_WHERE = {"Scene": "build", "build_scene": "build", "scene_hash": "build", "SCENE_KEYS": "build",
          "load_scene": "load"}


def __getattr__(name: str) -> Any:
    if name in _WHERE:
        return getattr(import_module(f"granular.scene.{_WHERE[name]}"), name)
    raise AttributeError(f"module 'granular.scene' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(list(globals()) + __all__)
