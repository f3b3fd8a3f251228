"""Progress lines (granular.io.progress): counts, elapsed time and ETA."""

import logging

import pytest

from granular.io.progress import Progress, progress


class _Clock:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def test_lines_count_and_estimate(caplog):
    clock = _Clock()
    p = Progress(4, "sweep", clock=clock)
    clock.t += 30.0
    with caplog.at_level(logging.INFO, logger="granular.progress"):
        line = p.step("x = 1")
    # one of four items in 30 s: 90 s left
    assert line == "sweep: 1/4 (25 %), elapsed 0:00:30, ETA 0:01:30 [x = 1]"
    assert caplog.records[-1].getMessage() == line
    clock.t += 3570.0
    assert p.step().startswith("sweep: 2/4 (50 %), elapsed 1:00:00, ETA 1:00:00")


def test_progress_wraps_a_loop(caplog):
    with caplog.at_level(logging.INFO, logger="granular.progress"):
        out = [x * 2 for x in progress([1, 2, 3], "three")]
    assert out == [2, 4, 6]
    msgs = [r.getMessage() for r in caplog.records if r.name == "granular.progress"]
    assert [m.split(",")[0] for m in msgs] == ["three: 1/3 (33 %)", "three: 2/3 (67 %)",
                                               "three: 3/3 (100 %)"]
    assert msgs[-1].endswith("ETA 0:00:00 [3]")


def test_bad_total():
    with pytest.raises(ValueError, match="progress total: must be >= 1, got 0"):
        Progress(0, "empty")
