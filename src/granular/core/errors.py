"""Exceptions raised by the package.

Every user-facing failure is one of these, so the CLI and the pipeline can turn it into
a one-line message that names the offending key and the allowed range.
"""

from __future__ import annotations

__all__ = ["GranularError", "SceneError", "RunRefused"]


class GranularError(Exception):
    """Base class of the package's own errors."""


class SceneError(GranularError, ValueError):
    """A scene (or config slice) is invalid.

    Parameters
    ----------
    key : str
        Dotted path of the offending entry, e.g. ``"particles[0].diameter"``.
    message : str
        What is wrong and what is allowed, e.g. ``"must be > 0 (m), got -1"``.
    """

    def __init__(self, key: str, message: str) -> None:
        self.key = key
        self.message = message
        super().__init__(f"{key}: {message}")


class RunRefused(GranularError, RuntimeError):
    """A run was integrated but is numerically untrustworthy (unstable or inaccurate).

    Nothing is written for a refused run.
    """
