"""Shared figure and table helpers: style, saving (PNG and PDF side by side), panel
labels, tables (CSV and Markdown side by side), the dissertation's value of a paper id."""

from __future__ import annotations

from pathlib import Path

import matplotlib
import pandas as pd

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt", "save", "panel_label", "panel_title", "paper_value", "write_table"]

_RC = Path(__file__).resolve().parents[2] / "matplotlibrc"
if _RC.is_file():
    matplotlib.rc_file(_RC)


def save(fig: matplotlib.figure.Figure, stem: str | Path) -> list[Path]:
    """Write ``stem.png`` and ``stem.pdf`` and close the figure.

    Parameters
    ----------
    stem : str or Path
        Output path without suffix (or with .png/.pdf, which is stripped).
    """
    stem = Path(stem)
    if stem.suffix in (".png", ".pdf"):
        stem = stem.with_suffix("")
    stem.parent.mkdir(parents=True, exist_ok=True)
    out = []
    for ext in (".png", ".pdf"):
        p = stem.with_suffix(ext)
        fig.savefig(p)
        out.append(p)
    plt.close(fig)
    return out


def panel_label(ax: matplotlib.axes.Axes, text: str) -> None:
    """Put ``(a)``-style labels in the upper-left corner of an axis."""
    ax.text(0.02, 0.97, text, transform=ax.transAxes, va="top", ha="left", fontweight="bold")


def panel_title(ax: matplotlib.axes.Axes, text: str) -> None:
    """Put an ``(a)``-style label above the axis' upper-left corner, clear of the data
    (for panels whose data fill the corner)."""
    ax.set_title(text, loc="left", fontweight="bold", fontsize=9)


def write_table(df: pd.DataFrame, stem: str | Path, note: str = "",
                floatfmt: str = ".4g") -> pd.DataFrame:
    """Write ``stem.csv`` (6 significant digits) and ``stem.md`` (``floatfmt``), with an
    optional note under the Markdown table; returns ``df``."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(stem.with_suffix(".csv"), index=False, float_format="%.6g")
    md = df.to_markdown(index=False, floatfmt=floatfmt) + "\n"
    if note:
        md += "\n" + note + "\n"
    stem.with_suffix(".md").write_text(md)
    return df


def paper_value(paper: dict | None, key: str) -> float | None:
    """The dissertation's number of paper id ``key`` in ``paper`` (``{id: {value, pm}}``,
    config/paper_values.yaml as the workflow passes it), or None where it has none."""
    if not paper or key not in paper or paper[key].get("value") is None:
        return None
    return float(paper[key]["value"])
