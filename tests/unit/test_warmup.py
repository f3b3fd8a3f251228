"""The kernel's warm-up (granular.studies.warmup): it runs every path it names and
writes its flag only at the end, atomically."""

from __future__ import annotations

from granular.studies import warmup


def test_warmup_runs_each_path_and_writes_its_flag(tmp_path):
    flag = tmp_path / "logs" / "numba_warmup.txt"
    assert warmup.main([str(flag)]) == 0
    lines = flag.read_text().splitlines()
    names = [ln.split(":")[0] for ln in lines[1:]]
    assert names == ["Hertz chain", "Hertz chain, every field", "Hertz chain, no record",
                     "Hertz chain, order 4", "batch", "mixed kinds", "layered chain",
                     "lantern chain", "total"]
    assert not list(flag.parent.glob(".*.tmp"))
