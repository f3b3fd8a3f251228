"""Where a build's time goes (granular.io.timing): the critical path of the job graph,
the join of the benchmark files, and a job's own clock."""

from __future__ import annotations

import json

import pytest

from granular.io import timing


def test_critical_path_is_the_longest_chain_by_wall_time():
    #   cal (10) -> study_a (5) -> render (1)
    #   study_b (12) ---------------^
    deps = {"cal": [], "study_a": ["cal"], "study_b": [], "render": ["study_a", "study_b"]}
    wall = {"cal": 10.0, "study_a": 5.0, "study_b": 12.0, "render": 1.0}
    path, total = timing.critical_path(deps, wall)
    assert path == ["cal", "study_a", "render"] and total == 16.0
    wall["study_b"] = 20.0
    path, total = timing.critical_path(deps, wall)
    assert path == ["study_b", "render"] and total == 21.0


def _bench(path, wall, cpu):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\t"
                    f"mean_load\tcpu_time\n{wall}\t0:00:01\t100.0\t200.0\t90.0\t95.0\t0\t0\t"
                    f"50\t{cpu}\n")


def test_timing_table_joins_benchmarks_and_clocks(tmp_path):
    b = tmp_path / "benchmarks"
    _bench(b / "ch1_study" / "shock.tsv", 30.0, 29.0)
    _bench(b / "ch1_render" / "render.tsv", 4.0, 3.5)
    (b / "ch1_study" / "shock.json").write_text(json.dumps(
        {"startup_cpu_s": 0.9, "import_s": 1.2, "compile_s": 20.0, "script_wall_s": 28.0}))
    jobs = {"ch1_study/shock": (str(b / "ch1_study" / "shock.tsv"), []),
            "ch1_render/render": (str(b / "ch1_render" / "render.tsv"), ["ch1_study/shock"]),
            "ch1_study/gone": (str(b / "ch1_study" / "gone.tsv"), [])}  # never ran: no row
    df = timing.timing_table(jobs)
    assert list(df.job) == ["ch1_study/shock", "ch1_render/render"]
    assert set(df.target) == {"ch1"} and df.critical.all()
    by = timing.summary_by(df, "target")
    assert by.loc[0, "jobs"] == 2 and by.loc[0, "cpu_s"] == pytest.approx(32.5)
    assert by.loc[0, "compile_s"] == pytest.approx(20.0)
    html = timing.write_timing(df, tmp_path / "t.csv", tmp_path / "t.md")
    md = (tmp_path / "t.md").read_text()
    assert "Critical path: 34 s over 2 jobs" in md and "<table" in html


def test_job_clock_records_numba_compilation(tmp_path):
    import numba as nb

    clock = timing.JobClock()
    with clock.compiling():
        @nb.njit
        def f(x):
            return x * 2.0 + 1.0

        assert f(2.0) == 5.0
    assert clock.compile_s > 0.0
    clock.write(tmp_path / "b" / "job.tsv")
    out = json.loads((tmp_path / "b" / "job.json").read_text())
    assert out["compile_s"] > 0.0 and out["startup_cpu_s"] > 0.0
