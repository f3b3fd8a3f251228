"""The HTML report of the CI run, opened in a real headless Chromium, offline.

Checks: `snakemake --report` builds one self-contained file; the page renders with its
menu (scripts inline, no network); every embedded image decodes in the browser with a
real size; every figure that INVENTORY.md marks R, R* or S is in the report, or is one
the inventory itself says is not built (listed with its reason); the summary pages are
there. Screenshots are kept in test-artifacts/.
"""

from __future__ import annotations

import os
import re
import struct
from pathlib import Path

import pytest
import yaml

from granular.io import report as rp

from . import browser
from .conftest import ARTIFACTS, REPO, clone_run, smk


@pytest.fixture(scope="module")
def report(ci_run, tmp_path_factory) -> Path:
    # on a copy: the shared build stays as it was built while other workers read it
    work = clone_run(ci_run, tmp_path_factory.mktemp("report") / "run")
    r = smk(work, "--report", "results/report.html", "--cores", "2")
    # every caption is valid reStructuredText (docutils reports problems as (LEVEL/n))
    problems = [ln for ln in (r.stdout + r.stderr).splitlines()
                if "(WARNING/" in ln or "(ERROR/" in ln or "(SEVERE/" in ln]
    assert not problems, problems
    path = work / "results" / "report.html"
    assert path.stat().st_size > 100_000
    return path


@pytest.fixture(scope="module")
def chromium() -> str:
    binary = browser.chromium()
    if binary is None:
        msg = "Debian's chromium is not installed and cannot be installed here"
        if os.environ.get("CI"):
            pytest.fail(msg + " (CI must run the browser test: .ci/run installs it)")
        pytest.skip(msg)
    return binary


def _png_size(path: Path) -> tuple[int, int]:
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", head[16:24])


def test_report_is_self_contained(report):
    text = report.read_text()
    # no resource is loaded from elsewhere: no src/href to a URL, no external script
    external = re.findall(r"<(?:script|img|link|iframe)[^>]+(?:src|href)=[\"']?(https?:|//)",
                          text, re.I)
    assert not external, external
    results = browser.report_results(report)
    assert all(r["data_uri"].startswith("data:") for r in results.values())


def test_report_renders_offline_with_its_menu(report, chromium, tmp_path):
    html = browser.dom(chromium, report)
    for text in ("Chapter 1", "Chapter 2", "Chapter 3", "Summary", "How to read it"):
        assert text in html, text
    shot = browser.screenshot(chromium, report, ARTIFACTS / "report_front.png")
    w, h = _png_size(shot)
    assert (w, h) == (1400, 1000)
    assert shot.stat().st_size > 20_000  # a rendered page, not a blank one


def test_every_image_loads_in_the_browser(report, chromium, tmp_path):
    sizes = browser.image_sizes(chromium, report, tmp_path)
    results = browser.report_results(report)
    images = {p for p, r in results.items() if r["mime_type"].startswith("image/")}
    assert set(sizes) == images and len(images) >= 20
    broken = {p: s for p, s in sizes.items() if min(s) < 100}
    assert not broken, broken


def test_figure_and_summary_views(report, chromium, tmp_path):
    for path, cat, name in (("results/figures/ch2/fig7.png", "Chapter 2", "report_fig7.png"),
                            ("results/report/paper_vs_pipeline.html", "Summary",
                             "report_paper_vs_pipeline.png")):
        shot = browser.screenshot_result(chromium, report, path, cat, ARTIFACTS / name,
                                         tmp_path)
        assert shot.stat().st_size > 20_000, name


def test_figures_are_listed_in_the_dissertations_order(report, chromium, tmp_path):
    page = browser.subcategory_page(report, "Chapter 2", "Figures", tmp_path)
    html = browser.dom(chromium, page)
    found = re.findall(r">(Fig\. \d\d)<", html)
    assert found == ["Fig. 06", "Fig. 07", "Fig. 08", "Fig. 09", "Fig. 10", "Fig. 11",
                     "Fig. 12", "Fig. 13", "Fig. 53", "Fig. 54"], found
    browser.screenshot(chromium, page, ARTIFACTS / "report_ch2_figures.png")


def test_every_inventory_figure_is_in_the_report(report):
    results = browser.report_results(report)
    names = {Path(p).stem for p in results}
    inventory = (REPO / "INVENTORY.md").read_text()
    missing = rp.missing_from_report(inventory, names)
    listing = "\n".join(f"Fig. {m['figure']}{m['panel']} ({m['kind']}): {m['reason']}"
                        for m in missing)
    (ARTIFACTS / "report_missing_figures.txt").write_text(listing + "\n")
    # what is missing is exactly what the inventory says is not built (yet)
    not_built = [m for m in missing if "not built" not in m["reason"]]
    assert not not_built, listing
    gone = {(m["figure"], m["panel"]) for m in missing}
    built = {e["figure"] for e in rp.inventory_entries(inventory)
             if (e["figure"], e["panel"]) not in gone}
    assert {1, 4, 6, 7, 8, 9, 10, 11, 12, 13, 16, 18, 19, 20, 21, 22, 24, 25, 26, 27, 28,
            29, 30, 31, 33, 34, 35, 36, 37, 38, 39, 40, 43, 44, 45, 46, 47, 48, 49, 50, 51,
            52, 53, 54, 56, 57, 59, 60, 63, 64, 65, 66} <= built


def test_figure_kinds_match_the_inventory(report):
    """Each figure's kind is declared once, in its target's table (workflow/rules/); the
    report's label must say what INVENTORY.md says of that figure (or panel)."""
    kinds = {(e["figure"], e["panel"]): e["kind"]
             for e in rp.inventory_entries((REPO / "INVENTORY.md").read_text())}
    checked = []
    for p, r in browser.report_results(report).items():
        if "/figures/" not in p or "/figures/numerics/" in p or "/figures/fe_dynamics/" in p:
            continue
        m = re.fullmatch(r"fig(\d+)([a-z]*)", Path(p).stem)
        if not m:
            continue  # an added figure (Chapter 1's speed and width)
        fig, tail = int(m.group(1)), m.group(2).removesuffix("m")  # fig8m: a variant
        want = {kinds[(fig, c)] for c in tail if (fig, c) in kinds} or {kinds[(fig, "")]}
        assert want == {r["labels"]["kind"]}, (p, want, r["labels"])
        checked.append(p)
    assert len(checked) == 54, sorted(checked)


def test_captions_name_kind_and_model(report):
    results = browser.report_results(report)
    # the dissertation's figures (chapters and contact laws)
    figs = {p: r for p, r in results.items()
            if "/figures/" in p and "/figures/numerics/" not in p
            and "/figures/fe_dynamics/" not in p}
    assert len(figs) == 55
    # the numerics study's figures, not the dissertation's: one work-precision figure
    # per scene, and the speed-up against chain length
    num = {p: r for p, r in results.items() if "/figures/numerics/" in p}
    scenes = yaml.safe_load((REPO / "config" / "numerics.yaml").read_text())["numerics"]
    assert len(num) == len(scenes["scenes"]) + 1, sorted(num)
    assert "results/figures/numerics/ratio_vs_n.png" in num
    for p, r in num.items():
        assert r["labels"]["kind"] == "numerics", p
        assert "work-precision" in r["caption"] and "DEM model" in r["caption"], p
    # the FE-vs-DEM figure (issue 22), not the dissertation's: beside the numerics
    fe = {p: r for p, r in results.items() if "/figures/fe_dynamics/" in p}
    assert set(fe) == {"results/figures/fe_dynamics/model_error.png"}, sorted(fe)
    for p, r in fe.items():
        assert r["labels"]["kind"] == "numerics", p
        assert "plane-strain elastodynamic FE" in r["caption"], p
        assert "point masses on the static plane-strain calibration" in r["caption"], p
    for p, r in figs.items():
        cap = r["caption"]
        assert re.search(r"kind (R\*?|S)\b", cap), (p, cap[:200])
        assert re.search(r"\bmodel\b|\bDEM\b", cap, re.I), (p, cap[:200])
        assert r["labels"]["kind"] in ("R", "R*", "S"), p


def test_summary_pages(report):
    results = browser.report_results(report)
    for page in ("paper_vs_pipeline", "inventory", "numerics"):
        assert f"results/report/{page}.html" in results, page
    for table in ("table1", "speed_definitions", "table3", "table4", "table5", "groups",
                  "speed_width", "sensitivity", "checks"):
        assert any(Path(p).stem == table for p in results), table
    html = (report.parent / "report" / "paper_vs_pipeline.html").read_text()
    # relative differences carry their colour class, and the legend counts them
    cells = re.findall(r'class="num (d[1-4])"', html)
    assert len(cells) >= 20
    legend = dict(re.findall(r"<span class=(d[1-4])>[^:]+: (\d+)</span>", html))
    assert sum(int(v) for v in legend.values()) == len(cells)
