"""The one place where this layer imports from the rest of the package.

``granular.core.materials`` and ``granular.core.errors`` are moving to
``granular.base``; when they do, only these lines change.
"""

from __future__ import annotations

from granular.core.errors import RunRefused, SceneError
from granular.core.materials import Material, load_materials

__all__ = ["Material", "RunRefused", "SceneError", "load_materials"]
