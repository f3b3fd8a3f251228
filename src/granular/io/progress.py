"""Progress lines of long studies and sweeps: done / total, elapsed time, ETA.

A study wraps its loop of runs in :func:`progress`; each finished item logs one line to
the ``granular.progress`` logger, which the pipeline's study glue sends to the job's
log file (``results/logs/<chapter>_<study>.log``). Outside the pipeline nothing is
configured and nothing is printed. The ETA is the mean time per item so far times the
items left.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterable, Iterator
from typing import TypeVar

__all__ = ["LOGGER", "Progress", "progress"]

LOGGER = logging.getLogger("granular.progress")
T = TypeVar("T")


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600:d}:{s // 60 % 60:02d}:{s % 60:02d}"


class Progress:
    """Counter of finished items with timing.

    Parameters
    ----------
    total : int
        Number of items (>= 1).
    label : str
        What is counted, e.g. ``"ch2 core-shell sweep"``.
    logger : logging.Logger
        Where the lines go (default :data:`LOGGER`).
    clock : callable
        Time source in seconds (for tests).
    """

    def __init__(self, total: int, label: str, logger: logging.Logger = LOGGER,
                 clock=time.perf_counter) -> None:
        if int(total) < 1:
            raise ValueError(f"progress total: must be >= 1, got {total}")
        self.total, self.label, self.logger, self.clock = int(total), label, logger, clock
        self.done = 0
        self.start = clock()

    def eta(self) -> float:
        """Seconds still expected (0 when done)."""
        if self.done == 0:
            return float("nan")
        return (self.clock() - self.start) / self.done * (self.total - self.done)

    def line(self, what: str = "") -> str:
        """The progress line for the current count."""
        elapsed = self.clock() - self.start
        eta = self.eta()
        text = (f"{self.label}: {self.done}/{self.total} ({100.0 * self.done / self.total:.0f} %)"
                f", elapsed {_clock(elapsed)}, ETA {'?' if eta != eta else _clock(eta)}")
        return f"{text} [{what}]" if what else text

    def step(self, what: str = "") -> str:
        """Count one finished item and log its line."""
        self.done = min(self.done + 1, self.total)
        text = self.line(what)
        self.logger.info(text)
        return text


def progress(items: Iterable[T], label: str, total: int | None = None,
             logger: logging.Logger = LOGGER) -> Iterator[T]:
    """Yield ``items``, logging a progress line after each one is processed.

    ``total`` defaults to ``len(items)``. Each line names the item if it is a number or
    a string, else its position.
    """
    seq = list(items)
    p = Progress(len(seq) if total is None else total, label, logger)
    for k, item in enumerate(seq):
        yield item
        p.step(str(item) if isinstance(item, (str, int, float)) else f"item {k + 1}")
