"""Checks of a raw scene mapping that come before :func:`~granular.scene.build.build_scene`.

They bound the text fields (a scene's ``name`` becomes a dataset attribute and a line
of output) and refuse entries of the wrong type that the builder would otherwise take
silently (``gaps: 0``) or fail on (``gaps: 5``).
"""

from __future__ import annotations

import unicodedata
from typing import Any

from granular.base.errors import SceneError
from granular.base.safety import show

__all__ = ["TEXT_LIMITS", "SCENE_KEYS", "text", "precheck"]

#: longest accepted text of each text key [characters]
TEXT_LIMITS = {"name": 200, "description": 10_000}

#: the keys of a scene (docs/scenes.md, "Scene format")
SCENE_KEYS = {
    "name", "description", "particles", "striker", "piston", "end", "precompression",
    "gaps", "contacts", "friction", "gravity", "damping", "duration", "record", "numerics",
}


def text(x: Any, key: str, limit: int, one_line: bool = True) -> str:
    """A label: a string (or a number, taken as its text) of at most ``limit``
    printable characters; ``one_line=False`` also allows newlines and tabs.

    Raises
    ------
    SceneError
        Not text, too long, or containing control characters.
    """
    if isinstance(x, bool) or not isinstance(x, (str, int, float)):
        raise SceneError(key, f"must be text (at most {limit} characters), got {show(x)}")
    s = str(x)
    if len(s) > limit:
        raise SceneError(key, f"must be at most {limit} characters, got {len(s)}")
    allowed = set() if one_line else {"\n", "\t"}
    for ch in s:
        if ch not in allowed and unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp"):
            what = "one line of printable text" if one_line else "printable text"
            raise SceneError(key, f"must be {what}, got {show(s)}")
    return s


def precheck(raw: Any) -> None:
    """The scene's top-level keys, its free-text fields (``name``, ``description``) and
    the type of ``gaps``: cheap checks, run before the solver modules are imported
    (:func:`granular.scene.load.read_scene`) and by
    :func:`~granular.scene.build.build_scene` (scenes from the pipeline config), which
    checks everything else.

    Parameters
    ----------
    raw : Any
        The scene as parsed from YAML.

    Raises
    ------
    SceneError
        The first problem, naming its key.
    """
    if not isinstance(raw, dict):
        raise SceneError("scene", f"must be a mapping of scene keys (docs/scenes.md, "
                                  f"'Scene format'), got {show(raw)}")
    unknown = sorted((k for k in raw if k not in SCENE_KEYS), key=str)
    if unknown:
        raise SceneError(show(unknown[0]) if not isinstance(unknown[0], str) else unknown[0],
                         f"unknown key; allowed: {sorted(SCENE_KEYS)}")
    for key, limit in TEXT_LIMITS.items():
        if key in raw:
            text(raw[key], key, limit, one_line=key == "name")
    if "gaps" in raw and raw["gaps"] is not None and not isinstance(raw["gaps"], list):
        raise SceneError("gaps", "must be a list of {after: i, size: g} (1 <= i < N, "
                                 f"g > 0 m), or left out; got {show(raw['gaps'])}")
