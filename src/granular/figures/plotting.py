"""Shared figure helpers: style and saving (PNG and PDF side by side)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt", "save", "panel_label"]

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
