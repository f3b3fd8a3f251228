"""Exceptions raised by the package.

Every user-facing failure is one of these, so the CLI and the pipeline can turn it into
a one-line message that names the offending key (or path) and what is allowed. The CLI
maps them to exit codes: :class:`SceneError` 2 (bad input), :class:`RunRefused` 3
(numerical refusal), :class:`OutputError` 4 (the filesystem failed), and
:class:`Interrupted` 128 + the signal number.
"""

from __future__ import annotations

__all__ = ["GranularError", "SceneError", "RunRefused", "OutputError", "DatasetError",
           "Interrupted"]


class GranularError(Exception):
    """Base class of the package's own errors."""


class SceneError(GranularError, ValueError):
    """A scene (or config slice, or input file) is invalid.

    Parameters
    ----------
    key : str
        Dotted path of the offending entry, e.g. ``"particles[0].diameter"``, or the
        name of the input (``"scene"``, ``"materials"``, ``"output"``).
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


class OutputError(GranularError, OSError):
    """Writing a result failed (permissions, missing folder, full disk, ...).

    Parameters
    ----------
    path : str
        The output path as the user gave it.
    message : str
        What failed, e.g. ``"cannot create a file in /proc (No such file or directory)"``.
    """

    def __init__(self, path: str, message: str) -> None:
        self.path = path
        self.message = message
        super().__init__(f"{path}: {message}")


class DatasetError(GranularError):
    """A dataset a pipeline job reads is not the one it expects (unreadable, another
    study's, or made with other settings or code).

    Parameters
    ----------
    path : str
        The dataset's path.
    message : str
        What is wrong and what was done about it, e.g. ``"holds ch1/shock, not
        ch1/speed_sweep; moved aside to ... (rerun to rebuild it)"``.
    """

    def __init__(self, path: str, message: str) -> None:
        self.path = path
        self.message = message
        super().__init__(f"{path}: {message}")


class Interrupted(KeyboardInterrupt):
    """A run was stopped by a signal (SIGINT, SIGTERM, SIGHUP).

    Derives from :class:`KeyboardInterrupt` (not :class:`Exception`), so that code which
    cleans up on Ctrl-C cleans up on these too and no ``except Exception`` swallows it.

    Parameters
    ----------
    signum : int
        The signal received.
    """

    def __init__(self, signum: int) -> None:
        import signal

        self.signum = int(signum)
        try:
            self.signame = signal.Signals(signum).name
        except ValueError:
            self.signame = f"signal {signum}"
        super().__init__(self.signame)
