"""Scene files and programmatic chain builders.

A scene (YAML file or config mapping) is validated section by section into a
:class:`~granular.core.system.System`; :mod:`granular.scene.chains` builds common
chains directly in Python.
"""

from granular.scene.build import SCENE_KEYS, Scene, build_scene, scene_hash
from granular.scene.load import load_scene

__all__ = ["Scene", "build_scene", "load_scene", "scene_hash", "SCENE_KEYS"]
