"""Command line: ``granular run SCENE.yaml -o OUT.nc`` and ``granular check SCENE.yaml``.

Every failure ends in one line on stderr naming the key or the path and what is
allowed, with the exit status of its kind (no traceback unless ``--debug``):

====  ==========================================================================
0     success
1     internal error (a bug: rerun with ``--debug`` and report the traceback)
2     bad input: scene, material table, arguments, output path given
3     the run was refused by the numerical checks (or would be too large)
4     the output could not be written (folder, permissions, space)
130   interrupted by SIGINT (Ctrl-C); 143 SIGTERM; 129 SIGHUP
====  ==========================================================================

Nothing is written unless the run succeeds; an existing output is replaced only by a
complete new file (see :mod:`granular.io.atomic`).
"""

from __future__ import annotations

import math
import os
import signal
import sys
from typing import TYPE_CHECKING, Any, NoReturn

# As a program, note a signal that arrives while the modules load; main() then stops
# with the one-line message (an import interrupted by KeyboardInterrupt would print a
# traceback). Imported as a library, nothing is changed.
_early: list[int] = []


def _note(signum: int, _frame: Any) -> None:
    _early.append(signum)


if __name__ == "__main__" or os.path.basename(sys.argv[0]) == "granular":
    for _sig in (signal.SIGINT, signal.SIGTERM):
        if signal.getsignal(_sig) is not signal.SIG_IGN:
            signal.signal(_sig, _note)

from granular.base.errors import Interrupted, OutputError, RunRefused, SceneError  # noqa: E402

if TYPE_CHECKING:
    import argparse
    from typing import IO

# Only the modules above are imported before main() installs its signal handlers; the
# rest (argparse, yaml, numpy, numba) load after, so an early Ctrl-C is caught too.

__all__ = ["main", "EXIT_INPUT", "EXIT_REFUSED", "EXIT_IO", "EXIT_INTERNAL"]

EXIT_INTERNAL = 1
EXIT_INPUT = 2
EXIT_REFUSED = 3
EXIT_IO = 4

_DESCRIPTION = ("Run a granular chain described in a YAML scene file and write a netCDF "
                "dataset, or check the scene. Exit status: 0 success, 2 bad input, 3 run "
                "refused by the numerical checks, 4 output not writable, 130/143 "
                "interrupted (SIGINT/SIGTERM), 1 internal error.")
_EPILOG = "Scene format and examples: docs/scenes.md."


class _UsageError(Exception):
    """Bad command-line arguments (argparse's complaint, as one line)."""


def _parser() -> argparse.ArgumentParser:
    import argparse
    from pathlib import Path

    from granular.base.version import __version__

    class _Parser(argparse.ArgumentParser):
        def error(self, message: str) -> NoReturn:
            raise _UsageError(message)

    p = _Parser(prog="granular", description=_DESCRIPTION, epilog=_EPILOG)
    p.add_argument("--version", action="version", version=f"granular-chains {__version__}")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--materials", type=Path, default=None, metavar="FILE",
                        help="material table (YAML; default: config/materials.yaml or "
                             "$GRANULAR_MATERIALS)")
    common.add_argument("--debug", action="store_true",
                        help="show the Python traceback of a failure")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND",
                           parser_class=_Parser)
    r = sub.add_parser("run", parents=[common], description="Integrate a scene and write "
                       "its dataset (atomically) to OUT.nc.",
                       help="integrate a scene and write a netCDF dataset")
    r.add_argument("scene", type=Path, metavar="SCENE.yaml")
    r.add_argument("-o", "--output", type=Path, required=True, metavar="OUT.nc",
                   help="output file (.nc); replaced only by a complete new file")
    c = sub.add_parser("check", parents=[common], description="Validate a scene and print "
                       "its time step and number of steps; nothing is written.",
                       help="validate a scene and print its time step")
    c.add_argument("scene", type=Path, metavar="SCENE.yaml")
    return p


# ----------------------------------------------------------------------------- signals
_CAUGHT = tuple(s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP"))
                if s is not None)
_first_signal: list[int] = []
_written: list[str] = []  # the output, once replaced (an interrupt after it says so)


def _on_signal(signum: int, _frame: Any) -> None:
    if _first_signal:  # already stopping: let the cleanup finish
        return
    _first_signal.append(signum)
    raise Interrupted(signum)


def _install_signal_handlers() -> None:
    """SIGINT, SIGTERM and SIGHUP raise :class:`Interrupted` (a signal ignored when the
    process started, as under ``nohup``, stays ignored)."""
    _first_signal.clear()
    if _early:
        _first_signal.append(_early[0])
    for sig in _CAUGHT:
        try:
            if signal.getsignal(sig) is signal.SIG_IGN:
                continue
            signal.signal(sig, _on_signal)
        except (ValueError, OSError):  # not the main thread
            pass


# ----------------------------------------------------------------------------- progress
#: seconds between progress lines when stderr is not a terminal
PROGRESS_LINE_SECONDS = 30.0


def _count(n: float) -> str:
    """A count in short form: exact below a million, else three digits (``1.99e+07``)."""
    return f"{int(n)}" if n < 1e6 else f"{n:.3g}"


def _eta(seconds: float) -> str:
    """A time left in the unit that reads best (``4 s``, ``2.5 min``, ``3.5 days``)."""
    if not math.isfinite(seconds):
        return "?"
    for unit, size in (("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if seconds >= 2.0 * size:
            return (f"{seconds / size:.2g} {unit}" if seconds < 10 * size
                    else f"{seconds / size:.0f} {unit}")
    return f"{seconds:.0f} s" if seconds >= 1.0 else f"{seconds:.2g} s"


class _Progress:
    """Progress of a run on stderr: ``steps done / total (percent), ETA``.

    On a terminal: one line, drawn once the run has lasted ``after`` seconds, redrawn
    at most every ``every`` seconds and erased by :meth:`close`. Anywhere else (a file,
    a pipe, a batch system's log): a full line every ``every_line`` seconds
    (:data:`PROGRESS_LINE_SECONDS`), the first that long after the start, so that a long
    run says it is alive and how long it has left.
    """

    def __init__(self, stream: IO[str], after: float = 2.0, every: float = 0.25,
                 every_line: float | None = None) -> None:
        import time

        self._clock = time.monotonic
        try:
            self.tty = stream.isatty()
        except (AttributeError, ValueError):
            self.tty = False
        if every_line is None:
            every_line = PROGRESS_LINE_SECONDS
        self.stream = stream
        self.after = after if self.tty else every_line
        self.every = every if self.tty else every_line
        self.start = self._clock()
        self.pass_start = self.start
        self.last_draw = 0.0
        self.last_done = -1
        self.npass = 1
        self.drawn = False

    def __call__(self, done: int, total: int) -> None:
        now = self._clock()
        if done < self.last_done:  # the run is repeated with a finer step
            self.npass += 1
            self.pass_start = now
        self.last_done = done
        if now - self.start < self.after or now - self.last_draw < self.every or total <= 0:
            return
        self.last_draw = now
        frac = min(1.0, done / total)
        elapsed = now - self.pass_start
        eta = elapsed * (1.0 - frac) / frac if frac > 0 else math.inf
        again = f" (pass {self.npass}, finer step)" if self.npass > 1 else ""
        text = (f"granular: {_count(done)}/{_count(total)} steps ({100 * frac:.0f} %), "
                f"ETA {_eta(eta)}{again}")
        try:
            if self.tty:
                self.stream.write(f"\r{text}\x1b[K")
                self.drawn = True
            else:
                self.stream.write(text + "\n")
            self.stream.flush()
        except (OSError, ValueError):  # stderr closed: the run goes on
            pass

    def close(self) -> None:
        if self.drawn and self.tty:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
            self.drawn = False


# ----------------------------------------------------------------------------- commands
def _time_step(scene: Any) -> tuple[float, float, Any]:
    """The scene's step, its limit and what the run will take (steps, work, records,
    estimated time), or a refusal naming the cause: the checks
    :func:`granular.numerics.integrate.run` makes before its first step, with their
    messages (time step, record interval, ``max_steps``, ``max_work``,
    ``max_record_bytes``)."""
    from granular.numerics.integrate import check_interval, choose_dt, run_bounds

    dt, dt_crit = choose_dt(scene.system, scene.duration, scene.numerics)
    check_interval(scene.record, dt)
    return dt, dt_crit, run_bounds(scene.system, scene.duration, scene.record,
                                   scene.numerics, dt)


def _materials_path(args: argparse.Namespace) -> Any:
    from granular.base.materials import default_materials_path

    return args.materials if args.materials is not None else default_materials_path()


def _execute(args: argparse.Namespace) -> int:
    import inspect

    from granular.base.materials import load_materials
    from granular.base.safety import escape
    from granular.io.atomic import check_output
    from granular.scene.load import read_scene_file

    raw = read_scene_file(args.scene)
    mats = load_materials(args.materials) if args.materials is not None else None
    if args.cmd == "run":  # before the run: a long run must not end in a path error
        check_output(args.output, inputs=[("scene", args.scene),
                                          ("materials", _materials_path(args))])
    # the numerical core (numba) is loaded only for an input that passed the checks above
    from granular.scene.build import build_scene

    scene = build_scene(raw, mats)
    dt, dt_crit, bounds = _time_step(scene)
    if args.cmd == "check":
        from granular.core.settings import BODY_STEP_SECONDS

        print(f"{escape(scene.name, 200)}: {_count(scene.n_particles)} particles, "
              f"{_count(scene.system.n_links)} contacts, dt = {dt:.3e} s (limit "
              f"{dt_crit:.3e} s), {_count(bounds.nsteps)} steps, {bounds.work:.3g} "
              f"body-steps, estimated {_eta(bounds.seconds)} of computing (at "
              f"{BODY_STEP_SECONDS * 1e9:.3g} ns a body-step, measured on the project's "
              f"machine)")
        return 0
    from granular.io.dataset import to_dataset, write_netcdf
    from granular.numerics.integrate import run

    progress = _Progress(sys.stderr)
    kwargs = {"progress": progress} if "progress" in inspect.signature(run).parameters else {}
    try:
        with _warnings_as_lines(progress):
            res = run(scene.system, scene.duration, scene.record, scene.numerics, **kwargs)
    finally:
        progress.close()
    _written.clear()
    write_netcdf(to_dataset(res, scene.hash, scene.name), args.output,
                 on_replaced=lambda: _written.append(escape(str(args.output), 200)))
    nothing = res.nothing_tested
    if nothing:
        # an energy error of 0 and an infinite margin measured nothing: say so, on the
        # result line and as a warning
        what = "contact forces" if nothing == "no contact formed" else "motion"
        _say("warning", f"{nothing}: the energy error ({res.energy_error:.1e}) and the "
                        f"stability margin ({res.stability_margin:.3g}) measured no "
                        f"{what}; check striker.velocity (positive is toward the chain), "
                        "piston.velocity and damping")
        checks = f"checks saw nothing ({nothing})"
    else:
        checks = (f"energy error {res.energy_error:.1e}, stability margin "
                  f"{res.stability_margin:.0f}")
    print(f"{escape(str(args.output), 200)}: {_count(res.nsteps)} steps of {res.dt:.3e} s, "
          f"{checks}, {res.wall_time:.2f} s")
    return 0


def _warnings_as_lines(progress: _Progress) -> Any:
    """A context in which the run's warnings (logger ``granular``) go to stderr as
    ``granular: warning: ...``, one line each (a terminal's progress line erased
    first), and not through Python's last-resort handler."""
    import contextlib
    import logging

    class _Lines(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            try:
                progress.close()
                _say("warning", record.getMessage())
            except Exception:  # noqa: BLE001 - a warning must not stop the run
                pass

    @contextlib.contextmanager
    def ctx() -> Any:
        log = logging.getLogger("granular")
        handler = _Lines(logging.WARNING)
        log.addHandler(handler)
        old = log.propagate
        log.propagate = False
        try:
            yield
        finally:
            log.removeHandler(handler)
            log.propagate = old

    return ctx()


# invisible characters escaped even when granular.base.safety is not (or half) imported:
# bidirectional overrides and isolates, zero-width characters, line separators, BOM
_INVISIBLE = frozenset([*range(0x200B, 0x2010), *range(0x2028, 0x202F),
                        *range(0x2066, 0x206A), 0xFEFF])


def _basic_escape(text: str, limit: int) -> str:
    """Import-free fallback of :func:`granular.base.safety.escape`."""
    out = "".join(f"\\x{ord(c):02x}" if ord(c) < 0x20 or 0x7F <= ord(c) < 0xA0
                  else f"\\u{ord(c):04x}" if ord(c) in _INVISIBLE else c for c in text)
    return out if len(out) <= limit else out[: limit - 3] + "..."


def _say(kind: str, message: str) -> None:
    """Write the one line. Imports nothing: it also runs after an interrupt that may
    have left a module half imported."""
    safety = sys.modules.get("granular.base.safety")
    try:
        line = safety.escape(message, 600)  # type: ignore[union-attr]
    except Exception:  # noqa: BLE001 - not imported, or half imported
        line = _basic_escape(message, 600)
    try:
        sys.stderr.write(f"granular: {kind}: {line}\n")
        sys.stderr.flush()
    except (OSError, ValueError):
        pass


def _stopped_line(name: str) -> str:
    return f"{name}; " + (f"after {_written[0]} was written" if _written
                          else "nothing was written")


def _on_unraisable(hook: Any) -> None:
    """An interrupt raised where Python cannot pass it on, inside a C callback (numba's
    compiler calls back into Python while it compiles on a cold cache), would be printed
    as "Exception ignored ... Traceback" and then lost, the run going on: end the
    process here as :func:`main` would. Anything else goes to Python's own hook."""
    exc = hook.exc_value
    if isinstance(exc, Interrupted):
        import os

        _say("interrupted", _stopped_line(exc.signame))
        os._exit(128 + exc.signum)
    sys.__unraisablehook__(hook)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status (see the module docstring)."""
    _install_signal_handlers()
    debug = "--debug" in (sys.argv[1:] if argv is None else argv)
    if argv is None and not debug:  # a program, not a call (the hook ends the process)
        sys.unraisablehook = _on_unraisable
    try:
        code = _main(argv, debug)
        if argv is None:  # done: a signal during the interpreter's teardown changes nothing
            for sig in _CAUGHT:
                try:
                    signal.signal(sig, signal.SIG_IGN)
                except (ValueError, OSError):
                    pass
        return code
    except KeyboardInterrupt as exc:  # Interrupted, or Ctrl-C before the handlers
        signum = exc.signum if isinstance(exc, Interrupted) else int(signal.SIGINT)
        name = exc.signame if isinstance(exc, Interrupted) else "SIGINT"
        _say("interrupted", _stopped_line(name))
        if debug:
            raise
        if argv is None:  # a program, not a call: skip numba's 0.3 s of interpreter teardown
            import os

            try:
                sys.stdout.flush()
            except (OSError, ValueError):
                pass
            os._exit(128 + signum)
        return 128 + signum


def _main(argv: list[str] | None, debug: bool) -> int:
    import contextlib
    import os
    import warnings

    if not debug:  # numpy's overflow warnings would add lines to the one-line promise
        warnings.simplefilter("ignore")
    if _early:  # a signal arrived while the modules loaded
        raise Interrupted(_early[0])
    try:
        try:
            args = _parser().parse_args(argv)
        except SystemExit as exc:  # --help, --version
            return int(exc.code or 0)
        return _execute(args)
    except _UsageError as exc:
        if debug:
            raise
        _say("error", f"{exc} (see granular --help)")
        return EXIT_INPUT
    except SceneError as exc:
        if debug:
            raise
        _say("error", str(exc))
        return EXIT_INPUT
    except RunRefused as exc:
        if debug:
            raise
        _say("refused", str(exc))
        return EXIT_REFUSED
    except OutputError as exc:
        if debug:
            raise
        _say("error", f"output {exc}")
        return EXIT_IO
    except BrokenPipeError:  # stdout closed early (granular check s.yaml | head -c0)
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + 13
    except MemoryError:
        if debug:
            raise
        _say("refused", "out of memory; record less (raise record.interval, record fewer "
                        "particles and contacts) or shorten the run")
        return EXIT_REFUSED
    except OSError as exc:
        if debug:
            raise
        where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
        _say("error", f"I/O error{where}: {exc.strerror or exc}")
        return EXIT_IO
    except Exception as exc:  # a bug: one line, the traceback with --debug
        if debug:
            raise
        _say("internal error", f"{type(exc).__name__}: {exc} (rerun with --debug for the "
                               "traceback and report it)")
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
