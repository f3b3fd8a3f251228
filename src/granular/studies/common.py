"""What the chapters' studies share.

The index checks of the chapters' ``check_config`` (probes, sensors, recorded contacts
are plain numbers of ``config/<chapter>.yaml``; a number beyond the chain would only
fail after the study has simulated), each raising
:class:`~granular.base.errors.SceneError` naming the key and the allowed range.
Numbering (docs/scenes.md): particles 1..N, contact k joins bodies k and k+1, contact 0
the striker or piston, contact N the wall (when there is one).

:class:`ChapterScene` is how a chapter hands one of its models to the work-precision
study (:mod:`granular.studies.numerics`): each chapter whose model is not a plain scene
mapping offers a public ``numerics_scene`` function that builds it exactly as the
chapter's own studies do, so the study times the chapter's model and reads no private
part of it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from granular.base.errors import SceneError
from granular.base.safety import show
from granular.core.settings import Numerics
from granular.core.system import System

__all__ = ["ChapterScene", "n_particles", "study_block", "n_contacts", "int_list", "integer",
           "within", "increasing", "distinct", "below", "join_chunks", "padded_records",
           "refining_meshes", "below_nyquist", "stacked_on", "TIMING"]

#: attribute that marks a dataset variable as a measurement of the machine (CPU or wall
#: times): not gated, not compared between runs (tests/regression/gate.py)
TIMING = {"nondeterministic": "timing"}


def refining_meshes(meshes: Any, key: str, h_max: float) -> None:
    """An FE study's contact meshes: a list of ``{h_contact, ...}`` whose sizes [m] lie in
    (0, ``h_max``] and decrease (coarse to fine, so the last two show the convergence)."""
    hs = [m.get("h_contact") for m in meshes or []]
    if not hs or any(not isinstance(h, (int, float)) or not 0 < h <= h_max for h in hs) \
            or any(b >= a for a, b in zip(hs, hs[1:], strict=False)):
        raise SceneError(key, f"h_contact must be numbers in (0, R/4 = {h_max:g}] m that "
                              f"decrease (coarse to fine), got {hs}")


def below_nyquist(fc: Any, record_interval: Any, key: str,
                  interval_key: str = "record_interval") -> None:
    """A low-pass cut-off [Hz] in (0, 1 / (2 record_interval)): one the records can carry
    (``record_interval`` [s] a positive number, else the error names ``interval_key``)."""
    rec = record_interval
    if not (isinstance(rec, (int, float)) and not isinstance(rec, bool) and rec > 0):
        raise SceneError(interval_key, f"must be a number > 0 (s), got {rec!r}")
    if not (isinstance(fc, (int, float)) and 0 < fc < 0.5 / rec):
        raise SceneError(key, f"must be in (0, 1 / (2 record_interval) = {0.5 / rec:g}) Hz, "
                              f"got {fc!r}")


def stacked_on(t: np.ndarray, first: np.ndarray,
               others: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """One case's records of several routes on the first route's times.

    Parameters
    ----------
    t : ndarray, shape (R,)
        The first route's record times [s] (an FE run's).
    first : ndarray, shape (R, k)
        Its records.
    others : list of (t_j, F_j)
        The other routes' times, shape (R_j,), and records, shape (R_j, k), linearly
        interpolated to ``t`` (point-mass runs record on their own steps).

    Returns
    -------
    (ndarray, ndarray)
        ``t`` and the records, shape (1 + len(others), R, k): one entry of
        :func:`padded_records`.
    """
    rec = [first] + [np.column_stack([np.interp(t, tj, Fj[:, i]) for i in range(first.shape[1])])
                     for tj, Fj in others]
    return t, np.stack(rec)


def padded_records(records: list[tuple[np.ndarray, np.ndarray]]
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Records of different lengths (one per case) as NaN-padded arrays.

    Parameters
    ----------
    records : list of (t, F)
        Per case its record times ``t``, shape (R_i,), and values ``F``, shape
        (routes, R_i, k).

    Returns
    -------
    (ndarray, ndarray)
        Times, shape (cases, R), and values, shape (cases, routes, R, k), ``R`` the
        longest record; NaN after each shorter one's end.
    """
    n_t = max(t.size for t, _ in records)
    nr, _, k = records[0][1].shape
    t_all = np.full((len(records), n_t), np.nan)
    out = np.full((len(records), nr, n_t, k), np.nan)
    for i, (t, F) in enumerate(records):
        t_all[i, :t.size] = t
        out[i, :, :t.size] = F
    return t_all, out


def join_chunks(inputs, dim: str, coord: str, order_attr: str, key: str, what: str,
                **concat) -> tuple:
    """The chunk datasets of a split study joined along ``dim``, in the study's order.

    Parameters
    ----------
    inputs : sequence of path
        The chunk datasets, each a share of the study's values of ``coord``.
    dim, coord : str
        The dimension they are joined along and the coordinate (along it) whose values
        name the shares.
    order_attr : str
        The global attribute of every chunk that lists all the study's values of
        ``coord`` in order.
    key, what : str
        The error's config key and the values' name in its message.
    **concat
        ``compat`` and ``join`` of :func:`xarray.concat`.

    Returns
    -------
    (xarray.Dataset, list of xarray.Dataset)
        The joined dataset in the order of ``order_attr`` (the first chunk's
        attributes), and the chunks, for the attributes the caller combines.
    """
    import xarray as xr

    parts = [xr.load_dataset(p) for p in inputs]
    if not parts:
        raise SceneError(key, "no chunk datasets to merge")
    order = [float(x) for x in parts[0].attrs[order_attr]]
    ds = xr.concat(parts, dim=dim, data_vars="minimal", coords="minimal", **concat)
    got = [float(x) for x in ds[coord].values]
    if sorted(got) != sorted(order) or len(set(got)) != len(got):
        raise SceneError(key, f"the chunks hold {what} {got}, not {order}")
    return ds.isel({dim: [got.index(x) for x in order]}), parts


@dataclass
class ChapterScene:
    """A chapter's model of one scene, ready to run.

    Attributes
    ----------
    systems : list of System
        One system, or the members of a batch (then ``parameters`` names what varies).
    duration : float
        Simulated time [s].
    numerics : Numerics
        The chapter's own settings for this model (its production default).
    hash : str
        What the runs integrate (a scene hash, or a digest of the model's inputs).
    contact_links : ndarray of int, optional
        The link of each contact (chapter numbering: contact k between particles k and
        k + 1, 0 the striker's); None: contact k is link k.
    distance : callable, optional
        ``distance(i, j)``: centre distance [m] between contacts i < j, where it does
        not follow from the systems' ``spacing`` (a layer-resolving model, the lantern
        chain); None: from the spacings.
    parameters : dict of str to ndarray
        A batch's swept values, one per member.
    """

    systems: list[System]
    duration: float
    numerics: Numerics
    hash: str
    contact_links: np.ndarray | None = None
    distance: Callable[[int, int], float] | None = None
    parameters: dict = field(default_factory=dict)

    @property
    def n_contacts(self) -> int:
        """Contacts the observables may name (per member)."""
        if self.contact_links is not None:
            return len(self.contact_links)
        return self.systems[0].n_links

    def link(self, contact: int) -> int:
        """Link index of a contact."""
        return int(contact if self.contact_links is None else self.contact_links[contact])


# ----------------------------------------------------------------------------- checks
def n_particles(scene: Any) -> int | None:
    """Particles of a scene mapping (None when it cannot tell: the scene checks report)."""
    try:
        return sum(int(g["count"]) for g in scene["particles"])
    except (KeyError, TypeError, ValueError):
        return None


def study_block(cfg: dict, study: str, key: str) -> tuple[dict, dict, int | None]:
    """A study block, its ``base`` scene and the scene's particle count (None when the
    block has no ``key`` or the count cannot be told)."""
    block = cfg.get(study)
    if not isinstance(block, dict) or key not in block:
        return {}, {}, None
    base = block.get("base", {})
    return block, base, n_particles(base)


def n_contacts(scene: Any, n: int) -> int:
    end = scene.get("end") if isinstance(scene, dict) else None
    wall = isinstance(end, dict) and end.get("type") == "wall"
    return n + 1 if wall else n


def int_list(x: Any, key: str, count: int | None = None) -> list[int]:
    if not isinstance(x, list) or (count is not None and len(x) != count) or not x:
        what = f"a list of {count} integers" if count else "a non-empty list of integers"
        raise SceneError(key, f"must be {what}, got {show(x)}")
    out = []
    for k, v in enumerate(x):
        if isinstance(v, bool) or not isinstance(v, int):
            raise SceneError(f"{key}[{k}]", f"must be an integer, got {show(v)}")
        out.append(v)
    return out


def integer(x: Any, key: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise SceneError(key, f"must be an integer, got {show(x)}")
    return x


def within(values: list[int], key: str, lo: int, hi: int, what: str,
            indexed: bool = True) -> None:
    for k, v in enumerate(values):
        if not lo <= v <= hi:
            raise SceneError(f"{key}[{k}]" if indexed else key,
                             f"must be in [{lo}, {hi}] ({what}), got {v}")


def increasing(values: list[int], key: str) -> None:
    if any(b <= a for a, b in zip(values, values[1:], strict=False)):
        raise SceneError(key, f"must be increasing (i < j), got {values}")


def distinct(values: Any, key: str) -> None:
    """A sweep names each value once (a repeated value runs the same chain twice and
    draws one point over another)."""
    if not isinstance(values, list):
        return
    seen: dict[Any, int] = {}
    for k, v in enumerate(values):
        if v in seen:
            raise SceneError(f"{key}[{k}]", f"repeats {show(v)} (already at [{seen[v]}]); "
                                            "each value of a sweep once")
        seen[v] = k


def below(lo: Any, hi: Any, key_lo: str, key_hi: str) -> None:
    """``lo < hi`` of a bracket (a bisection's bounds, a window)."""
    try:
        ok = float(lo) < float(hi)
    except (TypeError, ValueError):
        return  # the schema names a value that is not a number
    if not ok:
        raise SceneError(key_lo, f"must be below {key_hi} ({show(hi)}), got {show(lo)}")

