"""Paper vs pipeline: the dissertation's numbers beside the pipeline's own.

``config/paper_values.yaml`` lists every number Zhang states as a result, by chapter.
Each chapter's pipeline writes a ``values.yaml`` mapping ids to ``{value, note}``
(``value`` a number, or ``holds``/``does not hold`` for trend ids). This module joins
them into one table; an id with no pipeline value yet is listed as ``missing``.

A key ``<id>@<route>`` is a second pipeline value of the same dissertation number by
another route (``@mechanics``: contact laws from the plane-strain FE instead of the
text's formula; a reading of the text's set-up that the figures do not use, such as
``@tube_impactor``, ``@solid_outer``, ``@boxed``, ``@first_max``); it gets its own row,
named in the ``route`` column, below the default route's. The default route is the
one the figures use; its note says which reading that is and why.

:func:`route_counts` tells per chapter (and per source) how many numbers are within
2 % and 10 % of the text under each route, beside the default route on the same ids;
:func:`route_changes` lists the numbers a route moves by more than a threshold.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import yaml

__all__ = ["load_paper_values", "paper_vs_pipeline", "route_counts", "route_changes",
           "write_table", "DEFAULT_ROUTE"]

#: how the default route is named in the summaries
DEFAULT_ROUTE = "default (the figures')"


def load_paper_values(path: str | Path) -> list[dict]:
    """Flatten the chapters of the paper-values file into one list of entries."""
    raw = yaml.safe_load(Path(path).read_text())
    out = []
    for chapter, entries in raw.items():
        for e in entries:
            out.append({"chapter": chapter, **e})
    return out


def paper_vs_pipeline(paper: list[dict], pipeline: dict[str, dict]) -> pd.DataFrame:
    """One row per paper id: paper value, pipeline value, relative difference.

    Parameters
    ----------
    paper : list of dict
        From :func:`load_paper_values`.
    pipeline : dict
        id -> ``{"value": float | str, "note": str}``, merged from the chapters.
    """
    known = {e["id"] for e in paper}
    stray = sorted(k for k in pipeline if k.split("@", 1)[0] not in known)
    if stray:
        raise KeyError(f"pipeline values for ids not in paper_values.yaml: {stray}")
    routes: dict[str, list[str]] = {}
    for k in sorted(pipeline):
        if "@" in k:
            base, route = k.split("@", 1)
            routes.setdefault(base, []).append(route)
    rows = []
    for e in paper:
        rows.append(_row(e, pipeline.get(e["id"]), ""))
        for route in routes.get(e["id"], []):
            rows.append(_row(e, pipeline[f"{e['id']}@{route}"], route))
    return pd.DataFrame(rows)


def _row(e: dict, pv: dict | None, route: str) -> dict:
    """One table row: a paper entry beside one pipeline value (None: missing)."""
    paper_val = e.get("value")
    row = {
        "id": e["id"], "route": route, "chapter": e["chapter"],
        "quantity": e["quantity"], "where": e.get("where", ""),
        "unit": e.get("unit", ""), "source": e.get("source", ""), "paper": paper_val,
        "pipeline": None, "rel_diff": None, "status": "missing", "note": "",
    }
    if pv is not None:
        val = pv["value"]
        row["pipeline"] = val
        row["note"] = pv.get("note", "")
        row["status"] = "ok"
        if isinstance(val, (int, float)) and isinstance(paper_val, (int, float)) \
                and paper_val != 0 and math.isfinite(float(val)):
            row["rel_diff"] = float(val) / float(paper_val) - 1.0
    return row


def _numeric(df: pd.DataFrame) -> pd.DataFrame:
    """Rows with a finite relative difference."""
    rel = pd.to_numeric(df.rel_diff, errors="coerce")
    return df[rel.notna()].assign(rel=rel[rel.notna()].abs())


def route_counts(df: pd.DataFrame, by: str = "chapter") -> pd.DataFrame:
    """How many numbers are within 2 % and 10 % of the text, per ``by`` (``chapter`` or
    ``source``) and route.

    For the default route: every number with a relative difference. For another route:
    the ids that have it, each with its own value, beside the default route on the same
    ids (``default within ...``), so that a route is compared on what it covers.
    """
    num = _numeric(df)
    base = num[num.route == ""].set_index("id")
    rows = []
    for key, g in num.groupby(by, sort=True):
        d = g[g.route == ""]
        rows.append({by: key, "route": DEFAULT_ROUTE, "numbers": len(d),
                     "within 2 %": int((d.rel < 0.02).sum()),
                     "within 10 %": int((d.rel < 0.10).sum()),
                     "default within 2 %": None, "default within 10 %": None})
        for route, r in sorted((k, v) for k, v in g.groupby("route") if k != ""):
            same = base.loc[base.index.intersection(r.id)]
            rows.append({by: key, "route": route, "numbers": len(r),
                         "within 2 %": int((r.rel < 0.02).sum()),
                         "within 10 %": int((r.rel < 0.10).sum()),
                         "default within 2 %": int((same.rel < 0.02).sum()),
                         "default within 10 %": int((same.rel < 0.10).sum())})
    return pd.DataFrame(rows)


def route_changes(df: pd.DataFrame, route: str, threshold: float = 0.02) -> pd.DataFrame:
    """The numbers whose value under ``route`` differs from the default route's by more
    than ``threshold`` (relative), with both values and the text's."""
    base = df[df.route == ""].set_index("id")
    rows = []
    for r in df[df.route == route].itertuples(index=False):
        if r.id not in base.index:
            continue
        a, b = base.loc[r.id, "pipeline"], r.pipeline
        try:
            a, b = float(a), float(b)
        except (TypeError, ValueError):
            continue
        if not (math.isfinite(a) and math.isfinite(b)) or a == 0.0:
            if math.isfinite(a) != math.isfinite(b):  # defined under one reading only
                rows.append({"id": r.id, "quantity": r.quantity, "paper": r.paper,
                             "default": a, route: b, "change (%)": None})
            continue
        change = b / a - 1.0
        if abs(change) > threshold:
            rows.append({"id": r.id, "quantity": r.quantity, "paper": r.paper,
                         "default": a, route: b, "change (%)": round(100 * change, 2)})
    return pd.DataFrame(rows, columns=["id", "quantity", "paper", "default", route,
                                       "change (%)"])


def write_table(df: pd.DataFrame, csv: str | Path, md: str | Path) -> None:
    """Write the table as CSV and as Markdown (relative differences in %), the Markdown
    followed by the counts per chapter, per source and route (:func:`route_counts`)
    and the numbers the first-peak reading moves by more than 2 %
    (:func:`route_changes`)."""
    df.to_csv(csv, index=False, float_format="%.6g")
    view = df.copy()
    view["rel_diff (%)"] = [None if x is None or pd.isna(x) else round(100 * x, 2)
                            for x in view.pop("rel_diff")]
    main = df[df.route == ""] if "route" in df else df
    n_missing = int((main.status == "missing").sum())
    n_routes = len(df) - len(main)
    head = (f"# Paper vs pipeline\n\n{len(main)} quantities, {len(main) - n_missing} with a "
            f"pipeline value, {n_missing} missing"
            + (f"; {n_routes} more rows by another route (column route)" if n_routes else "")
            + ".\n\n")
    tail = ""
    if "route" in df and "source" in df and len(df):
        tail += ("\n## Within 2 % and 10 % of the text, per chapter and route\n\n"
                 + route_counts(df, "chapter").to_markdown(index=False) + "\n")
        tail += ("\n## The same per source\n\n"
                 + route_counts(df, "source").to_markdown(index=False) + "\n")
        ch = route_changes(df, "first_max", 0.02)
        tail += ("\n## Numbers the first-peak reading moves by more than 2 %\n\n"
                 "Route `first_max` (each hump's first local maximum) against the default "
                 "(the maximum of the first hump above the threshold).\n\n"
                 + (ch.to_markdown(index=False) if len(ch) else "None.") + "\n")
    Path(md).write_text(head + view.to_markdown(index=False) + "\n" + tail)
