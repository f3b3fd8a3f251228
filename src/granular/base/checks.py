"""Checks of scene entries: each returns the checked value or raises
:class:`~granular.base.errors.SceneError` naming the key and the allowed range."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from granular.base.errors import SceneError
from granular.base.safety import show

__all__ = ["number", "positive", "nonnegative", "in_range", "integer", "mapping",
           "required", "choice", "mass_in_range", "MASS_RANGE"]


def number(x: Any, key: str, what: str) -> float:
    """A finite float; accepts numeric strings such as YAML's '1e-3'."""
    if isinstance(x, bool):
        raise SceneError(key, f"must be {what}, got {show(x)}")
    try:
        v = float(x)
    except (TypeError, ValueError, OverflowError):  # OverflowError: int beyond 1e308
        raise SceneError(key, f"must be {what}, got {show(x)}") from None
    if not math.isfinite(v):
        raise SceneError(key, f"must be {what}, got {show(x)}")
    return v


def positive(x: Any, key: str, unit: str) -> float:
    v = number(x, key, f"a finite number > 0 ({unit})")
    if v <= 0:
        raise SceneError(key, f"must be > 0 ({unit}), got {show(x)}")
    return v


def nonnegative(x: Any, key: str, unit: str) -> float:
    v = number(x, key, f"a finite number >= 0 ({unit})")
    if v < 0:
        raise SceneError(key, f"must be >= 0 ({unit}), got {show(x)}")
    return v


def in_range(x: Any, key: str, lo: float, hi: float, unit: str, lo_open: bool = False,
           hi_open: bool = False) -> float:
    lb = "(" if lo_open else "["
    rb = ")" if hi_open else "]"
    v = number(x, key, f"a number in {lb}{lo}, {hi}{rb} ({unit})")
    if (v < lo or v > hi) or (lo_open and v == lo) or (hi_open and v == hi):
        raise SceneError(key, f"must be in {lb}{lo}, {hi}{rb} ({unit}), got {show(x)}")
    return v


def integer(x: Any, key: str, lo: int, hi: int | None = None) -> int:
    if isinstance(x, bool) or not isinstance(x, (int, np.integer)):
        if isinstance(x, float) and x.is_integer():
            x = int(x)
        else:
            rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
            raise SceneError(key, f"must be an integer {rng}, got {show(x)}")
    x = int(x)
    if x < lo or (hi is not None and x > hi):
        rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise SceneError(key, f"must be an integer {rng}, got {show(x)}")
    return x


def mapping(x: Any, key: str, allowed: set[str]) -> dict:
    if not isinstance(x, dict):
        raise SceneError(key, f"must be a mapping with keys from {sorted(allowed)}")
    unknown = sorted((k for k in x if k not in allowed), key=str)
    if unknown:
        name = show(unknown[0], 40) if not isinstance(unknown[0], str) else show(unknown[0],
                                                                                 40)[1:-1]
        raise SceneError(f"{key}.{name}" if key else name,
                         f"unknown key; allowed: {sorted(allowed)}")
    return x


def required(d: dict, k: str, key: str, what: str) -> Any:
    if k not in d or d[k] is None:
        raise SceneError(f"{key}.{k}" if key else k, f"required ({what})")
    return d[k]


def choice(x: Any, key: str, allowed: tuple[str, ...]) -> str:
    if x not in allowed:
        raise SceneError(key, f"must be one of {list(allowed)}, got {show(x)}")
    return str(x)


MASS_RANGE = (1e-30, 1e9)  # kg: nanoparticles to bridge piers; outside, 1/m misbehaves


def mass_in_range(m: Any, key: str, given: bool) -> float:
    """Check a body mass [kg] (given, or computed from the key's size) for range."""
    lo, hi = MASS_RANGE
    if given:
        return in_range(m, key, lo, hi, "kg")
    if not (math.isfinite(m) and lo <= m <= hi):
        raise SceneError(key, f"gives a particle mass of {m:.3g} kg, outside [{lo}, {hi}] kg")
    return float(m)
