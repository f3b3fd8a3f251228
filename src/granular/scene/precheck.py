"""Checks of a raw scene mapping that come before :func:`~granular.scene.build.build_scene`.

They bound the text fields (a scene's ``name`` becomes a dataset attribute and a line
of output) and refuse entries of the wrong type that the builder would otherwise take
silently (``gaps: 0``) or fail on (``gaps: 5``).
"""

from __future__ import annotations

import unicodedata
from typing import Any

from granular.core.errors import SceneError
from granular.io.safety import show

__all__ = ["TEXT_LIMITS", "text", "precheck"]

#: longest accepted text of each text key [characters]
TEXT_LIMITS = {"name": 200, "description": 10_000}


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
    """Checks of the free-text fields (``name``, ``description``): cheap, and run before
    the solver modules are imported (:func:`granular.scene.load.read_scene`) as well as
    by :func:`~granular.scene.build.build_scene` for scenes from the pipeline config.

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
        raise SceneError("scene", f"must be a mapping of scene keys (README, 'Scene "
                                  f"format'), got {show(raw)}")
    for key, limit in TEXT_LIMITS.items():
        if key in raw:
            text(raw[key], key, limit, one_line=key == "name")
