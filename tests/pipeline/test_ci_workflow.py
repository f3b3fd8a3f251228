"""The workflow on its CI configuration: lint, the regression gate, what reruns after an
edit (config, material, dissertation number, package code), reproducibility.

Every test works in a scratch copy (the session's CI run, or a copy of it when it
edits files); the repository itself is never touched.
"""

from __future__ import annotations

import copy
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from granular.io.digest import code_digest, module_closure
from granular.studies import ch3
from tests.regression import gate

from .conftest import REPO, clone_run, dry_jobs, smk

NUMERICS_SCENES = list(yaml.safe_load((REPO / "config" / "numerics.yaml").read_text())
                       ["numerics"]["scenes"])
STUDY_RULES = {"ch1_study": 3, "ch2_study": 9, "ch3_study": 3, "ch4_kirigami_study": 6,
               # numerics: one job per scene and the speed-up against chain length
               "ch4_hc_study": 9, "numerics_study": len(NUMERICS_SCENES) + 1,
               # FE against the point-mass routes: one study (its DEM routes run the kernel)
               "fe_dynamics_study": 1,
               # Chapter 5's CI maps: 15 in one job each, one in two chunks; 3 studies
               "ch5_study": 18, "ch5_chunk": 2}


def test_every_chapter_ran_and_a_second_run_has_nothing_to_do(ci_run):
    for rel in ("results/ch1/values.yaml", "results/ch2/values.yaml",
                "results/ch3/values.yaml", "results/tables/paper_vs_pipeline.csv",
                "results/figures/ch2/fig54.png", "results/figures/ch3/fig60.pdf",
                "results/report/numerics.html", "results/report/inventory.html"):
        assert (ci_run / rel).stat().st_size > 0, rel
    assert dry_jobs(ci_run) == {}


def test_the_kernels_warm_up_runs_first_on_both_cores(ci_run):
    """The build's first job is numba_warmup, and no other job starts before it has
    finished (rules/warmup.smk, threads: 2): a study beside it would compile the whole
    kernel a second time. At priority 100 Snakemake started two FE calibrations (50
    each) before it instead."""
    log = sorted((ci_run / ".snakemake" / "log").glob("*.snakemake.log"))[0].read_text()
    starts = [(m.start(), m.group(1)) for m in re.finditer(r"^localrule (\w+):", log, re.M)]
    assert starts[0][1] == "numba_warmup", starts[:3]
    done = re.search(r"^Finished jobid: \d+ \(Rule: numba_warmup\)", log, re.M)
    assert done and done.start() < starts[1][0], starts[:3]


def test_lint_reports_nothing(ci_run):
    r = smk(ci_run, "--lint", ci=False)
    out = r.stdout + r.stderr
    assert "Lints for" not in out, out
    assert "Congratulations, your workflow is in a good condition!" in out


def test_regression_gate_passes(ci_run):
    gate.check(ci_run / "results")


def test_gate_table_names_what_moved():
    golden = {"a": 1.0, "b": 2.0, "c": float("nan"), "d": 5.0}
    new = {"a": 1.0 + 5e-7, "b": 2.02, "c": float("nan"), "e": 1.0}
    rows = gate.compare(new, golden)
    assert [r[0] for r in rows] == ["b", "d", "e"]
    text = gate.table(rows)
    assert "+1.000e-02" in text and "lost" in text and "added" in text


def _study(results: Path, target: str, name: str, ds: xr.Dataset) -> None:
    (results / target).mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(results / target / f"{name}.nc")


def test_gate_tolerances_follow_the_variable_and_the_adaptive_points(tmp_path):
    """The looser tolerances of gate.TOLERANCES apply where they are declared and
    nowhere else: a numerics error to within the reference's bound (its dataset's
    reference_max_check), an adaptive point within a factor of 100, an energy error to
    1e-3 of itself; a chapter number still at 1e-6."""
    def results(err_fixed: float, err_scipy: float, energy: float, speed: float) -> Path:
        out = tmp_path / f"r{len(list(tmp_path.iterdir()))}"
        _study(out, "numerics", "scene", xr.Dataset(
            {"max_error": (("point",), [err_fixed, err_scipy]),
             "energy_error": ((), energy)},
            coords={"adaptive": (("point",), [False, True])},
            attrs={"reference_max_check": 1e-8}))
        _study(out, "ch1", "study", xr.Dataset({"V": ((), speed)}))
        return out

    tol: dict = {}
    golden = gate.collect(results(3e-7, 1e-5, 1e-7, 500.0), tol)
    assert tol == {"numerics/scene:max_error[0]": (gate.RTOL, 1e-8),
                   "numerics/scene:max_error[1]": (gate.ADAPTIVE_RTOL, 1e-8),
                   "numerics/scene:energy_error": (1e-3, 0.0)}

    def moved(*args: float) -> list[str]:
        t: dict = {}
        new = gate.collect(results(*args), t)
        return [r[0] for r in gate.compare(new, golden, tolerances=t)]

    assert moved(3e-7 + 9e-9, 1e-5 * 40, 1e-7 * (1 + 9e-4), 500.0 * (1 + 9e-7)) == []
    assert moved(3e-7 + 2e-8, 1e-5 * 200, 1e-7 * (1 + 2e-3), 500.0 * (1 + 2e-6)) == [
        "ch1/study:V", "numerics/scene:energy_error", "numerics/scene:max_error[0]",
        "numerics/scene:max_error[1]"]


def _set_modulus(workdir: Path, name: str, factor: float) -> float:
    path = workdir / "config" / "materials.yaml"
    old = float(yaml.safe_load(path.read_text())[name]["E"])
    text = path.read_text()
    lines = text.splitlines(keepends=True)
    # the E line of that material's block (the file keeps one key per line)
    start = next(i for i, ln in enumerate(lines) if ln.startswith(f"{name}:"))
    k = next(i for i in range(start + 1, len(lines)) if lines[i].lstrip().startswith("E:"))
    indent = lines[k][: len(lines[k]) - len(lines[k].lstrip())]
    lines[k] = f"{indent}E: {old * factor!r}\n"
    path.write_text("".join(lines))
    assert yaml.safe_load(path.read_text())[name]["E"] == old * factor
    return old


def test_one_percent_modulus_change_fails_the_gate_with_a_table(ci_run, tmp_path):
    work = clone_run(ci_run, tmp_path / "perturbed")
    _set_modulus(work, "pvc_ch2", 1.01)
    # only the studies that use the material (the validation chains' PVC cover; the
    # mechanics study's Table 1 pair) and what reads them rerun
    jobs = dry_jobs(work)
    assert jobs.get("ch2_study") == 2 and "ch1_study" not in jobs and "ch3_study" not in jobs
    smk(work, "--cores", "2")
    with pytest.raises(AssertionError) as info:
        gate.check(work / "results")
    msg = str(info.value)
    assert "regression gate:" in msg and "rel. change" in msg
    assert "ch2/validation:V" in msg          # the Fig. 6 speeds moved
    assert "ch1/" not in msg and "ch3/" not in msg


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new, 1))


def test_editing_a_dissertation_number_reruns_no_simulation(ci_run, tmp_path):
    work = clone_run(ci_run, tmp_path / "paper_edit")
    _edit(work / "config" / "paper_values.yaml", "value: 521.25", "value: 522.5")
    jobs = dry_jobs(work)
    assert not any(rule.endswith(("_study", "_chunk", "_merge")) for rule in jobs), jobs
    # the chapter's figures and tables that show the number, and the paper table
    assert jobs == {"ch3_render": 1, "summary": 1, "timing": 1, "all": 1}, jobs
    smk(work, "--cores", "2")
    t3 = (work / "results" / "tables" / "ch3" / "table3.csv").read_text()
    assert "522.5" in t3


@pytest.fixture(scope="module")
def code_run(ci_run, tmp_path_factory) -> Path:
    """A copy of the CI run whose package is imported from the copy's own src/."""
    work = clone_run(ci_run, tmp_path_factory.mktemp("code") / "run")
    assert (work / "src" / "granular" / "numerics" / "kernel.py").is_file()
    return work


def test_code_digests_do_not_depend_on_the_checkout(code_run):
    # same code at another path: nothing to do
    assert dry_jobs(code_run, src=code_run / "src") == {}


def _jobs_after_edit(code_run: Path, module: str) -> dict[str, int]:
    """Dry-run job counts after appending a comment to one package module."""
    path = code_run / "src" / "granular" / module
    text = path.read_text()
    try:
        path.write_text(text + "\n# an edit\n")
        return dry_jobs(code_run, src=code_run / "src")
    finally:
        path.write_text(text)


def test_editing_a_figure_module_reruns_only_its_figures(code_run):
    jobs = _jobs_after_edit(code_run, "figures/ch2.py")
    # Chapter 2's render job (its 11 figures, 2 tables and values), then the summary
    assert jobs == {"ch2_render": 1, "summary": 1, "timing": 1, "all": 1}, jobs


def test_editing_the_kernel_reruns_every_study(code_run):
    jobs = _jobs_after_edit(code_run, "numerics/kernel.py")
    assert {r: jobs.get(r) for r in STUDY_RULES} == STUDY_RULES, jobs


def test_digest_follows_imports_transitively():
    studies = module_closure("granular.studies.ch1:solitary")
    assert {"granular.numerics.kernel", "granular.scene.build", "granular"} <= set(studies)
    figs = module_closure("granular.figures.ch2")
    assert "granular.numerics.kernel" not in figs
    assert code_digest("granular.figures.ch2") != code_digest("granular.figures.ch3")
    with pytest.raises(ValueError, match="not a module"):
        code_digest("granular.no_such_module")


def test_digest_changes_with_an_edit(tmp_path):
    root = tmp_path / "granular"
    shutil.copytree(REPO / "src" / "granular", root,
                    ignore=shutil.ignore_patterns("__pycache__"))
    before = code_digest("granular.studies.ch1", root=root)
    kernel = root / "numerics" / "kernel.py"
    kernel.write_text(kernel.read_text() + "\n# an edit\n")
    assert code_digest("granular.studies.ch1", root=root) != before
    assert code_digest("granular.figures.ch1", root=root) == code_digest("granular.figures.ch1")


def test_digest_is_the_same_from_the_scan_cache_or_without_it(tmp_path, monkeypatch):
    """The imports each file names are kept on disk by content (io.digest.SCAN_CACHE):
    a warm cache parses no file and gives the digests of a cold one; a damaged cache
    and an unwritable place for it give them too."""
    from granular.io import digest as D

    def fresh(cache: Path) -> None:  # a new process: nothing read yet
        monkeypatch.setattr(D, "SCAN_CACHE", cache)
        monkeypatch.setattr(D, "_scans", None)
        D._parse_imports.cache_clear()

    mods = ("granular.studies.ch1", "granular.figures.ch2", "granular.studies.contact_laws")
    cache = tmp_path / "scans.json"
    fresh(cache)
    cold = [D.code_digest(m) for m in mods]
    assert cache.is_file() and len(json.loads(cache.read_text())) > 20
    fresh(cache)
    scan = D._scan
    monkeypatch.setattr(D, "_scan", lambda *a: pytest.fail(f"parsed again: {a[1]}"))
    assert [D.code_digest(m) for m in mods] == cold
    monkeypatch.setattr(D, "_scan", scan)
    for damaged in ('{"not": "a list", ', '{"key": "not a list"}', '[1, 2]'):
        cache.write_text(damaged)
        fresh(cache)
        assert [D.code_digest(m) for m in mods] == cold, damaged
    (tmp_path / "a_file").write_text("")
    fresh(tmp_path / "a_file" / "scans.json")  # its folder cannot be made
    assert [D.code_digest(m) for m in mods] == cold


def _deep_merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _deep_merge(out[k], v) if isinstance(v, dict) and isinstance(
            out.get(k), dict) else copy.deepcopy(v)
    return out


def test_materials_through_params_give_the_numbers_of_the_default_table(ci_run):
    # the pipeline passes the study its materials; a direct call reads materials.yaml
    full = yaml.safe_load((REPO / "config" / "ch3.yaml").read_text())["ch3"]["decay"]
    ci = yaml.safe_load((REPO / ".test" / "config" / "ch3.yaml").read_text())["ch3"]["decay"]
    direct = ch3.decay(_deep_merge(full, ci))
    with xr.open_dataset(ci_run / "results" / "ch3" / "decay.nc") as piped:
        for name, var in direct.data_vars.items():
            np.testing.assert_array_equal(piped[name].values, var.values, err_msg=name)
    rules = (REPO / "workflow" / "rules" / "common.smk").read_text()
    assert "os.environ" not in rules and "GRANULAR_MATERIALS" not in rules


#: One dataset of every rule that writes datasets, the cheapest on the CI
#: configuration (job times of 0.6-2.5 s; the rules' other datasets run the same code
#: on other parameters). A second clean run of all 62 took 215 s of the suite.
REPRO_DATASETS = ("ch1/solitary", "ch2/mechanics", "ch2/validation", "ch3/sensor",
                  "ch4_hc/text_exponent", "ch4_kirigami/cells", "ch5/mass_modulus",
                  "ch5/experiments", "ch5/two_mass", "contact_laws/tubes_steel_ch5",
                  "contact_laws/mesh_study", "numerics/ch3_hertz", "fe_dynamics/chain")


def test_two_clean_runs_give_bitwise_identical_data(ci_run, tmp_path):
    """A second clean run of one dataset of every dataset-writing rule (and what they
    need) gives bitwise-identical data variables and the same provenance."""
    work = gate.scratch_copy(tmp_path / "second")
    every = sorted(p.relative_to(ci_run) for p in gate.study_datasets(ci_run / "results"))
    # chapters (ch1-3: 15, ch4_hc: 9, ch4_kirigami: 6, ch5: 16 maps and 3 studies),
    # contact_laws (11), fe_dynamics (1), numerics (its scenes and the speed-up against
    # chain length)
    assert len(every) == 61 + len(NUMERICS_SCENES) + 1
    subset = [f"results/{d}.nc" for d in REPRO_DATASETS]
    # the subset reaches every rule that the whole set of datasets needs
    assert dry_jobs(ci_run, *subset, "--forceall").keys() == dry_jobs(
        ci_run, *map(str, every), "--forceall").keys()
    smk(work, *subset, "--cores", "2")
    datasets = sorted(p.relative_to(work) for p in gate.study_datasets(work / "results"))
    assert len(datasets) >= len(subset), datasets
    for rel in datasets:
        with xr.open_dataset(ci_run / rel) as a, xr.open_dataset(work / rel) as b:
            assert sorted(a.data_vars) == sorted(b.data_vars), rel
            for name in a.data_vars:
                if a[name].attrs.get("nondeterministic"):
                    continue  # CPU times of the numerics study: measurements
                va, vb = a[name].values, b[name].values
                assert va.dtype == vb.dtype and va.shape == vb.shape, (rel, name)
                assert va.tobytes() == vb.tobytes(), (rel, name)
            for key in ("git_commit", "config_digest", "code_digest", "version_numpy",
                        "version_numba", "version_scipy", "version_snakemake"):
                assert a.attrs[key] == b.attrs[key] and a.attrs[key], (rel, key)
    attrs = json.dumps({k: str(v) for k, v in a.attrs.items()})
    assert "version_numba" in attrs


def test_study_logs_report_progress(ci_run):
    log = (ci_run / "results" / "logs" / "ch2_core_shell_sweep.log").read_text()
    for conf in ("S-W", "W-S"):
        assert f"ch2 core-shell sweep {conf}: 3/3 (100 %), elapsed" in log, log[-2000:]
    assert "ETA" in log and "runs in" in log
    log3 = (ci_run / "results" / "logs" / "ch3_groups.log").read_text()
    assert "ch3 equivalent groups: 8/8 (100 %)" in log3
