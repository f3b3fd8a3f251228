"""Paper vs pipeline: the dissertation's numbers beside the pipeline's own.

``config/paper_values.yaml`` lists every number Zhang states as a result, by chapter.
Each chapter's pipeline writes a ``values.yaml`` mapping ids to ``{value, note}``
(``value`` a number, or ``holds``/``does not hold`` for trend ids). This module joins
them into one table; an id with no pipeline value yet is listed as ``missing``.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import yaml

__all__ = ["load_paper_values", "paper_vs_pipeline", "write_table"]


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
    stray = sorted(set(pipeline) - known)
    if stray:
        raise KeyError(f"pipeline values for ids not in paper_values.yaml: {stray}")
    rows = []
    for e in paper:
        pv = pipeline.get(e["id"])
        paper_val = e.get("value")
        row = {
            "id": e["id"], "chapter": e["chapter"], "quantity": e["quantity"],
            "where": e.get("where", ""), "unit": e.get("unit", ""),
            "source": e.get("source", ""), "paper": paper_val,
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
        rows.append(row)
    return pd.DataFrame(rows)


def write_table(df: pd.DataFrame, csv: str | Path, md: str | Path) -> None:
    """Write the table as CSV and as Markdown (relative differences in %)."""
    df.to_csv(csv, index=False, float_format="%.6g")
    view = df.copy()
    view["rel_diff (%)"] = [None if x is None or pd.isna(x) else round(100 * x, 2)
                            for x in view.pop("rel_diff")]
    n_missing = int((df.status == "missing").sum())
    head = (f"# Paper vs pipeline\n\n{len(df)} quantities, {len(df) - n_missing} with a "
            f"pipeline value, {n_missing} missing.\n\n")
    Path(md).write_text(head + view.to_markdown(index=False) + "\n")
