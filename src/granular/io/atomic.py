"""Atomic, interruptible file output.

Promises (docs/scenes.md, "Bad input, exit codes, interruption"):

* **Atomic**: the data go to a temporary file beside the output, which replaces the
  output only once complete (``os.replace``). A failed or interrupted write leaves an
  existing output byte-identical.
* **Recognisable temporary files**: ``.<name>.<pid>.<token>.granular-tmp``, hidden and
  not ending in ``.nc``, so a file left by a killed process (SIGKILL cannot be caught)
  is never mistaken for output. The next write to the same output removes the ones
  whose process is gone (:func:`remove_stale_temps`).
* **Interruptible**: :func:`write_atomic` runs the writer in a forked child process
  and waits for it; a signal (Ctrl-C, SIGTERM) in the parent kills the child at once,
  removes the temporary file and propagates. The netCDF/HDF5 library never sees the
  interrupt, so it cannot deadlock in it.
* **Symlinks and permissions, as with ``cp``**: an output that is a symbolic link is
  written through (the link stays, its target is replaced); a replaced file keeps its
  permission bits; a new file gets ``0666`` less the umask.

This module imports only the standard library.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import secrets
import signal
import stat
import sys
import threading
import time
from collections.abc import Callable, Iterable
from pathlib import Path

from granular.base.errors import OutputError, SceneError
from granular.base.safety import escape

__all__ = ["TEMP_SUFFIX", "resolve_output", "check_output", "temp_path", "remove_stale_temps",
           "write_atomic"]

TEMP_SUFFIX = ".granular-tmp"
_NAME_MAX = 255
_STEM_MAX = 180  # longer output names are shortened (with a hash) in temp names


def _say(p: str | Path) -> str:
    return escape(str(p), 200)


def resolve_output(path: str | Path) -> Path:
    """The file a write to ``path`` replaces: ``path`` itself, or the final target of a
    symbolic link (written through, as ``cp`` does; a dangling link gets its target
    created).

    Raises
    ------
    OutputError
        A symbolic-link loop.
    """
    p = Path(os.path.abspath(path))
    try:
        if not stat.S_ISLNK(os.lstat(p).st_mode):
            return p
    except OSError:  # missing, or a path the filesystem refuses: checked by the caller
        return p
    try:
        return Path(os.path.realpath(p, strict=True))
    except FileNotFoundError:
        return Path(os.path.realpath(p))  # dangling: create the target
    except OSError as exc:
        raise OutputError(_say(path), f"cannot follow the symbolic link ({exc.strerror})"
                          ) from None


def _stem(name: str) -> str:
    if len(name.encode()) <= _STEM_MAX:
        return name
    digest = hashlib.sha256(name.encode()).hexdigest()[:12]
    return name.encode()[:100].decode(errors="ignore") + "~" + digest


def temp_path(target: Path) -> Path:
    """A fresh temporary path beside ``target`` (``.<name>.<pid>.<token>.granular-tmp``)."""
    return target.parent / f".{_stem(target.name)}.{os.getpid()}.{secrets.token_hex(4)}" \
                           f"{TEMP_SUFFIX}"


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's live process
        return True
    return True


def remove_stale_temps(target: Path) -> list[Path]:
    """Remove temporary files of earlier writes to ``target`` whose process is gone.

    Also removes ``<name>.XXXXXXXX.tmp`` files of the package's earlier versions that have
    not changed for ten minutes. Returns the removed paths; errors are ignored (the
    cleanup is a courtesy, never a reason to fail).
    """
    removed: list[Path] = []
    prefix = f".{_stem(target.name)}."
    try:
        entries = list(os.scandir(target.parent))
    except OSError:
        return removed
    now = time.time()
    for e in entries:
        name = e.name
        stale = False
        if name.startswith(prefix) and name.endswith(TEMP_SUFFIX):
            parts = name[len(prefix):-len(TEMP_SUFFIX)].split(".")
            if len(parts) == 2 and parts[0].isdigit():
                stale = not _alive(int(parts[0]))
        elif (name.startswith(target.name + ".") and name.endswith(".tmp")
              and len(name) == len(target.name) + 13):  # mkstemp: 8 random characters
            with contextlib.suppress(OSError):
                stale = now - e.stat(follow_symlinks=False).st_mtime > 600
        if stale:
            try:
                if e.is_file(follow_symlinks=False):
                    os.unlink(e.path)
                    removed.append(Path(e.path))
            except OSError:
                pass
    return removed


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def check_output(path: str | Path, inputs: Iterable[tuple[str, str | Path]] = (),
                 suffix: str | None = ".nc") -> Path:
    """Check, before any work, that a result can be written to ``path``.

    Nothing is created or changed (a probe file is created and removed at once).

    Parameters
    ----------
    path : str or Path
        The output path as given.
    inputs : iterable of (key, path)
        Input files the output must not be (``("scene", "s.yaml")``).
    suffix : str or None
        Required suffix of the output name.

    Returns
    -------
    Path
        The file that will be replaced (:func:`resolve_output`).

    Raises
    ------
    SceneError
        Wrong suffix, the output is an input, a directory or not a regular file
        (exit status 2).
    OutputError
        The folder cannot take the file: missing below a regular file, read-only,
        not permitted, name too long (exit status 4).
    """
    given = Path(path)
    say = _say(path)
    if suffix is not None and given.suffix != suffix:
        raise SceneError("output", f"must end in {suffix}, got {say!r}")
    if len(given.name.encode()) > _NAME_MAX:
        raise OutputError(say, f"file name of {len(given.name.encode())} bytes; at most "
                               f"{_NAME_MAX}")
    target = resolve_output(given)
    for key, inp in inputs:
        if _same_file(target, Path(inp)):
            raise SceneError("output", f"{say} is the {key} file itself; choose another "
                                       "output name")
    if len(target.name.encode()) > _NAME_MAX:
        raise OutputError(say, f"file name of {len(target.name.encode())} bytes; at most "
                               f"{_NAME_MAX}")
    try:
        st = os.stat(target)
    except (FileNotFoundError, NotADirectoryError):  # the folder check below says which
        st = None
    except OSError as exc:
        raise OutputError(say, f"cannot use this path ({exc.strerror})") from None
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise SceneError("output", f"{say} is a directory")
        if not stat.S_ISREG(st.st_mode):
            raise SceneError("output", f"{say} exists and is not a regular file")
    # nearest existing folder
    folder = target.parent
    missing = []
    while True:
        try:
            fst = os.stat(folder)
            break
        except (FileNotFoundError, NotADirectoryError):
            missing.append(folder.name)
            folder = folder.parent
        except OSError as exc:
            raise OutputError(say, f"cannot use the folder {_say(folder)} ({exc.strerror})"
                              ) from None
    if not stat.S_ISDIR(fst.st_mode):
        raise OutputError(say, f"{_say(folder)} is a file, not a folder")
    if missing:
        # the folders would be created: check that the existing one takes a folder
        if not os.access(folder, os.W_OK | os.X_OK):
            raise OutputError(say, f"cannot create folders in {_say(folder)} (permission "
                                   "denied)")
        return target
    probe = temp_path(target)
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except OSError as exc:
        raise OutputError(say, f"cannot create a file in {_say(folder)} ({exc.strerror})"
                          ) from None
    try:
        os.close(fd)
    finally:  # also when a signal arrives just now
        _unlink(probe)
    return target


def _new_mode(target: Path) -> int:
    try:
        return stat.S_IMODE(os.stat(target).st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _kill_on_parent_death() -> None:
    """Linux: the child dies with its parent (a SIGKILLed CLI leaves no writer)."""
    if not sys.platform.startswith("linux"):
        return
    with contextlib.suppress(Exception):
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG


def _run_in_child(write: Callable[[str], None], tmp: str) -> None:
    """Run ``write(tmp)`` in a forked child; raise what it raised (OSError, or
    RuntimeError describing any other exception). Signals in the parent kill it."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # child
        code = 0
        try:
            os.close(r)
            for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
                signal.signal(sig, signal.SIG_DFL)
            _kill_on_parent_death()
            if os.getppid() == 1:
                os._exit(1)
            write(tmp)
        except BaseException as exc:  # noqa: BLE001 - reported to the parent
            code = 1
            info = {"type": type(exc).__name__, "message": str(exc)[:2000],
                    "errno": getattr(exc, "errno", None),
                    "strerror": getattr(exc, "strerror", None)}
            with contextlib.suppress(Exception):
                os.write(w, json.dumps(info).encode()[:60000])
        finally:
            os._exit(code)
    os.close(w)
    try:
        chunks = []
        while True:
            b = os.read(r, 65536)
            if not b:
                break
            chunks.append(b)
        _, status = os.waitpid(pid, 0)
        pid = 0
    except BaseException:
        if pid:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
            with contextlib.suppress(OSError):
                os.waitpid(pid, 0)
        raise
    finally:
        os.close(r)
    if os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0:
        return
    if chunks:
        info = json.loads(b"".join(chunks).decode())
        if info.get("errno"):
            raise OSError(info["errno"], info.get("strerror") or info["message"])
        raise RuntimeError(f"{info['type']}: {info['message']}")
    if os.WIFSIGNALED(status):
        raise RuntimeError(f"the writer process died of signal {os.WTERMSIG(status)}")
    raise RuntimeError(f"the writer process exited with status {os.WEXITSTATUS(status)}")


def write_atomic(write: Callable[[str], None], path: str | Path,
                 isolate: bool | None = None,
                 on_replaced: Callable[[], None] | None = None) -> Path:
    """Write a file atomically through ``write(temporary_path)``.

    Parameters
    ----------
    write : callable
        Writes the complete file to the path it is given.
    path : str or Path
        Output path (a symbolic link is written through; missing folders are created).
    isolate : bool, optional
        Run ``write`` in a forked child process, so that a signal stops it at once and
        it can never deadlock on an interrupt. Default: where ``os.fork`` exists and
        the caller runs a single thread (forking a multi-threaded process is unsafe).
    on_replaced : callable, optional
        Called right after the output is replaced, with SIGINT, SIGTERM and SIGHUP held
        back from the replacement until it returns: a signal handler then always knows
        whether the output was written.

    Returns
    -------
    Path
        The file written (the link's target for a symbolic link).

    Raises
    ------
    OutputError
        The filesystem refused (folder, permissions, space); ``path`` is untouched.
    """
    target = resolve_output(path)
    say = _say(path)
    if isolate is None:
        isolate = hasattr(os, "fork") and threading.active_count() == 1
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(say, f"cannot create the folder {_say(target.parent)} "
                               f"({exc.strerror or exc})") from None
    remove_stale_temps(target)
    mode = _new_mode(target)
    tmp = temp_path(target)
    try:
        if isolate:
            _run_in_child(write, str(tmp))
        else:
            write(str(tmp))
        os.chmod(tmp, mode)
        with _signals_held():
            os.replace(tmp, target)
            if on_replaced is not None:
                on_replaced()
    except OSError as exc:
        _unlink(tmp)
        reason = exc.strerror or (errno.errorcode.get(exc.errno or 0) if exc.errno else None)
        raise OutputError(say, f"writing failed ({reason or exc})") from None
    except BaseException:
        _unlink(tmp)
        raise
    return target


@contextlib.contextmanager
def _signals_held():
    """Hold back SIGINT, SIGTERM and SIGHUP (delivered on exit) where possible."""
    held = {signal.SIGINT, signal.SIGTERM, getattr(signal, "SIGHUP", signal.SIGTERM)}
    try:
        old = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    except (AttributeError, OSError, ValueError):
        yield
        return
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _unlink(p: Path) -> None:
    # OSError, not only FileNotFoundError: a read-only filesystem answers EROFS even for
    # a file that was never created
    with contextlib.suppress(OSError):
        os.unlink(p)
