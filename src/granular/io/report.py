"""Pages of the Snakemake report that are not figures: the paper-vs-pipeline table,
the figure inventory and the numerics of every run.

Each page is one self-contained HTML file (inline style, no script, no external
resource), which Snakemake embeds in ``results/report.html``. The inventory check,
:func:`inventory_entries` and :func:`missing_from_report`, tells which figures that
INVENTORY.md marks R, R* or S have no result in the report, and why.
"""

from __future__ import annotations

import html
import math
import re
from pathlib import Path

import pandas as pd

__all__ = [
    "BANDS", "NUMERICS_COLUMNS", "band_of", "inventory_entries", "inventory_html",
    "markdown_to_html", "missing_from_report", "numerics_html", "paper_table_html", "page",
    "write",
]

# |relative difference| bands of the paper-vs-pipeline colours: (upper bound, class, label)
BANDS = (
    (0.01, "d1", "< 1 %"),
    (0.05, "d2", "1-5 %"),
    (0.20, "d3", "5-20 %"),
    (math.inf, "d4", ">= 20 %"),
)

_STYLE = """
body { font-family: sans-serif; font-size: 13px; margin: 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em 0; }
th, td { border: 1px solid #bbb; padding: 3px 6px; vertical-align: top; text-align: left; }
th { background: #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.d1 { background: #c8e6c9; } .d2 { background: #fff59d; }
.d3 { background: #ffcc80; } .d4 { background: #ef9a9a; }
.miss { color: #888; font-style: italic; }
code { background: #f3f3f3; padding: 0 2px; }
.legend span { padding: 2px 8px; margin-right: 6px; border: 1px solid #bbb; }
"""


def page(title: str, body: str) -> str:
    """A complete HTML document with the report's inline style."""
    return (f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
            f"</title><style>{_STYLE}</style></head><body>\n<h1>{html.escape(title)}</h1>\n"
            f"{body}\n</body></html>\n")


def band_of(rel: float) -> tuple[str, str]:
    """(css class, label) of a relative difference's magnitude band (:data:`BANDS`)."""
    a = abs(float(rel))
    for upper, cls, label in BANDS:
        if a < upper:
            return cls, label
    return BANDS[-1][1], BANDS[-1][2]


def _fmt(x: object) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, float):
        return f"{x:.6g}"
    return html.escape(str(x))


def paper_table_html(df: pd.DataFrame) -> str:
    """The paper-vs-pipeline table as a page; relative differences coloured by size.

    Parameters
    ----------
    df : DataFrame
        Columns of :func:`granular.io.paper.paper_vs_pipeline` (``id``, ``chapter``,
        ``quantity``, ``where``, ``unit``, ``source``, ``paper``, ``pipeline``,
        ``rel_diff``, ``status``, ``note``). The note names the mechanism behind a
        large difference.
    """
    counts = {cls: 0 for _, cls, _ in BANDS}
    rows = []
    for r in df.itertuples(index=False):
        rel = r.rel_diff
        has_rel = rel is not None and not pd.isna(rel)
        cls = band_of(rel)[0] if has_rel else ""
        if has_rel:
            counts[cls] += 1
        pipeline = _fmt(r.pipeline) if r.status != "missing" else "<span class=miss>missing</span>"
        route = getattr(r, "route", "")
        rows.append(
            f"<tr><td><code>{_fmt(r.id)}</code></td><td>{_fmt(route)}</td>"
            f"<td>{_fmt(r.quantity)}</td>"
            f"<td>{_fmt(r.where)}</td><td>{_fmt(r.source)}</td>"
            f"<td class=num>{_fmt(r.paper)}</td><td class=num>{pipeline}</td>"
            f"<td>{_fmt(r.unit)}</td>"
            f"<td class=\"num {cls}\">{f'{100 * float(rel):+.2f} %' if has_rel else ''}</td>"
            f"<td>{_fmt(r.note)}</td></tr>")
    legend = " ".join(f"<span class={cls}>{label}: {counts[cls]}</span>"
                      for _, cls, label in BANDS)
    main = df[df.route == ""] if "route" in df else df
    n_missing = int((main.status == "missing").sum())
    summary = ""
    if "route" in df and "source" in df and len(df):
        from granular.io.paper import route_changes, route_counts

        summary = (
            "<h2>Within 2 % and 10 % of the text, per chapter and route</h2>"
            "<p>The default route is the one the figures use; another route is counted on "
            "the ids it covers, beside the default route on the same ids.</p>"
            + _html_table(route_counts(df, "chapter"))
            + "<h2>The same per source</h2>" + _html_table(route_counts(df, "source"))
            + "<h2>Numbers the first-peak reading moves by more than 2 %</h2>"
            "<p>Route <code>first_max</code> (each hump's first local maximum) against the "
            "default (the maximum of the first hump above the threshold).</p>"
            + _html_table(route_changes(df, "first_max", 0.02)))
    body = (
        f"<p>{len(main)} quantities of <code>config/paper_values.yaml</code>, "
        f"{len(main) - n_missing} with a pipeline value, {n_missing} missing"
        + (f"; {len(df) - len(main)} more rows by another route (a reading of the text "
           "the figures do not use, or contact laws from mechanics)" if len(df) > len(main)
           else "")
        + ". Relative difference = pipeline / paper - 1; the note names what the pipeline "
        "measured and, for a large difference, the mechanism.</p>"
        + summary
        + "<h2>Every number</h2>"
        f"<p class=legend>{legend}</p>"
        "<table><tr><th>id</th><th>route</th><th>quantity</th><th>where</th><th>source</th>"
        "<th>paper</th><th>pipeline</th><th>unit</th><th>rel. diff.</th><th>note</th></tr>"
        + "\n".join(rows) + "</table>")
    return page("Paper vs pipeline", body)


def _html_table(df: pd.DataFrame) -> str:
    """A plain table of a small DataFrame (numbers right-aligned)."""
    if not len(df):
        return "<p>None.</p>"
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in df.columns)
    body = []
    for r in df.itertuples(index=False):
        cells = []
        for x in r:
            num = isinstance(x, (int, float)) and not isinstance(x, bool)
            cells.append(f"<td class=num>{_fmt(x)}</td>" if num else f"<td>{_fmt(x)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><tr>{head}</tr>" + "\n".join(body) + "</table>"


# columns of the numerics page: dataset path, then attributes of the dataset
NUMERICS_COLUMNS = ("dataset", "title", "n_runs", "energy_error", "stability_margin",
                    "dt_min", "dt_max", "git_commit", "config_digest")


def numerics_html(rows: list[dict]) -> str:
    """One row per dataset: the run checks stored in its attributes.

    Parameters
    ----------
    rows : list of dict
        Keys of :data:`NUMERICS_COLUMNS`; missing keys are left blank.
    """
    cols = NUMERICS_COLUMNS
    head = "".join(f"<th>{c}</th>" for c in cols)
    body = []
    for r in rows:
        cells = []
        for c in cols:
            v = r.get(c)
            num = isinstance(v, (int, float)) and not isinstance(v, bool)
            cells.append(f"<td{' class=num' if num else ''}>{_fmt(v)}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    text = ("<p>Every dataset's own checks (the largest over its runs): relative energy "
            "error (refused above 1e-6), smallest stability margin dt_crit/dt (refused "
            "below 5), smallest and largest time step. See docs/numerics.md, What every "
            "run knows about itself.</p>")
    return page("Numerics of every run", text + f"<table><tr>{head}</tr>"
                + "\n".join(body) + "</table>")


# ----------------------------------------------------------------------------- markdown
def _inline(text: str) -> str:
    out = html.escape(text, quote=False).replace("\\*", "&#42;").replace("\\|", "|")
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    out = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", out)
    out = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r"\1 (<code>\2</code>)", out)
    return out


def _cells(line: str) -> list[str]:
    line = line.strip().strip("|")
    return [c.strip() for c in re.split(r"(?<!\\)\|", line)]


def markdown_to_html(text: str) -> str:
    """The subset of Markdown INVENTORY.md uses: headings, paragraphs, pipe tables,
    inline code, bold and links (links become their text and target, the page stands
    alone)."""
    out: list[str] = []
    para: list[str] = []
    lines = text.splitlines()

    def flush() -> None:
        if para:
            out.append("<p>" + _inline(" ".join(para)) + "</p>")
            para.clear()

    i = 0
    while i < len(lines):
        ln = lines[i]
        m = re.match(r"^(#{1,6})\s+(.*)", ln)
        if m:
            flush()
            level = min(len(m.group(1)) + 1, 6)
            out.append(f"<h{level}>{_inline(m.group(2))}</h{level}>")
        elif ln.lstrip().startswith("|"):
            flush()
            block = []
            while i < len(lines) and lines[i].lstrip().startswith("|"):
                block.append(lines[i])
                i += 1
            rows = [_cells(b) for b in block if not re.match(r"^\s*\|[\s:|-]+\|\s*$", b)]
            head, *rest = rows
            t = "<table><tr>" + "".join(f"<th>{_inline(c)}</th>" for c in head) + "</tr>"
            for r in rest:
                t += "<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>"
            out.append(t + "</table>")
            continue
        elif not ln.strip():
            flush()
        else:
            para.append(ln.strip())
        i += 1
    flush()
    return "\n".join(out)


# ----------------------------------------------------------------------------- inventory
def _numbers(spec: str) -> list[int]:
    """Figure numbers of an inventory cell: ``9, 10``, ``24–31``, ``55, 62``."""
    nums: list[int] = []
    for part in re.split(r",\s*", spec):
        m = re.match(r"^\s*(\d+)\s*[–-]\s*(\d+)\s*$", part)
        if m:
            nums.extend(range(int(m.group(1)), int(m.group(2)) + 1))
        elif part.strip().isdigit():
            nums.append(int(part))
    return nums


def inventory_entries(text: str) -> list[dict]:
    """The figures INVENTORY.md marks R, R* or S, one entry per figure (or panel).

    Returns
    -------
    list of dict
        ``{figure: int, panel: str (or ""), kind: str, status: str}``; a row whose kind
        names panels (``(a) —, (b) R``) gives one entry per rebuilt panel.
    """
    section = text.split("## Figures", 1)[1].split("\n## ", 1)[0]
    out = []
    for line in section.splitlines():
        if not line.lstrip().startswith("|"):
            continue
        cells = _cells(line)
        if len(cells) < 4 or not cells[0][:1].isdigit():
            continue
        figs, kind, status = _numbers(cells[0]), cells[2].replace("\\*", "*"), cells[3]
        panel_re = r"\(([a-z])\)\s*(R\*?|S|—)"
        for p, k in re.findall(panel_re, kind):
            if k != "—":
                out.extend({"figure": f, "panel": p, "kind": k, "status": status}
                           for f in figs)
        # what is left after the panels (``(a) —, S``) is the kind of the whole figure
        kinds = re.findall(r"(?<![A-Za-z])(R\*?|S)(?![A-Za-z])", re.sub(panel_re, "", kind))
        if kinds:
            out.extend({"figure": f, "panel": "", "kind": "/".join(dict.fromkeys(kinds)),
                        "status": status} for f in figs)
    return out


def _panel_reason(status: str, panel: str) -> str:
    if panel:
        m = re.search(rf"\({panel}\)\s*([^;]*)", status)
        if m:
            return m.group(1).strip()
    return status.strip()


def missing_from_report(inventory: str, report_names: set[str]) -> list[dict]:
    """Inventory figures (R, R*, S) with no result in the report, and why.

    Parameters
    ----------
    inventory : str
        Text of INVENTORY.md.
    report_names : set of str
        Stems of the report's results (``fig6``, ``table4``, ...).

    Returns
    -------
    list of dict
        ``{figure, panel, kind, reason}`` for each missing figure. A figure counts as
        present if a result ``fig<N>`` or ``fig<N><panel>`` exists, or, for figures
        the inventory says are given as tables, every table it names
        (``Tables 4 and 5``).
    """
    missing = []
    for e in inventory_entries(inventory):
        f, p = e["figure"], e["panel"]
        names = {f"fig{f}{p}"} if p else {f"fig{f}"} | {f"fig{f}{c}" for c in "abcdef"}
        if names & report_names:
            continue
        m = re.search(r"Tables? ([\d, and]+)", e["status"])
        if m:
            tables = {f"table{n}" for n in re.findall(r"\d+", m.group(1))}
            if tables and tables <= report_names:
                continue
        missing.append({"figure": f, "panel": p, "kind": e["kind"],
                        "reason": _panel_reason(e["status"], p)})
    return missing


def inventory_html(text: str) -> str:
    """INVENTORY.md as a report page."""
    body = re.sub(r"^# .*\n", "", text, count=1)
    return page("Figure and table inventory", markdown_to_html(body))


def write(path: str | Path, content: str) -> None:
    """Write a page, creating its folder."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(content)
