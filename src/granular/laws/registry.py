"""The registry of link kinds: the built-ins in one fixed order, then a user's.

Kind codes are positions in the registry. The built-in kinds (one module each under
:mod:`granular.laws.kinds`) are registered when the laws package is first imported, in
the order of :data:`BUILTIN`, so their codes never depend on what a user adds. A user
registers a kind with :func:`register` before the kernel is first imported: the kernel
generates its dispatch and per-kind link loops from the registry once
(:mod:`granular.numerics.links`), and freezes it then; its numba cache is dropped
whenever :func:`fingerprint` changes.

What a kind is and what its functions compute: :mod:`granular.laws.base`.
"""

from __future__ import annotations

import hashlib
import inspect
from typing import Any

from granular.laws.base import _KINDS, FUNCTIONS, Law, LawKind, code, kind_of, kinds
from granular.laws.kinds import (
    bond,
    elastoplastic,
    hertz,
    lantern,
    palmgren,
    power,
    series,
    tabulated,
)

__all__ = ["LawKind", "Law", "BUILTIN", "register", "freeze", "kinds", "code", "kind_of",
           "by_name", "scene_kinds", "fingerprint", "FUNCTIONS"]

#: The built-in kinds in code order (0, 1, ...).
BUILTIN: tuple[LawKind, ...] = (power.KIND, hertz.KIND, palmgren.KIND, bond.KIND,
                                tabulated.KIND, elastoplastic.KIND, lantern.KIND,
                                series.KIND)

_FROZEN = [False]


def register(kind: LawKind) -> LawKind:
    """Add a kind to the registry (before the kernel is imported). Returns it."""
    if _FROZEN[0]:
        raise RuntimeError(f"link kind {kind.name!r} registered after the kernel was built; "
                           "register kinds before importing granular.numerics")
    if any(k.name == kind.name for k in _KINDS):
        raise ValueError(f"link kind {kind.name!r} is registered twice")
    if kind.n_state < 0:
        raise ValueError("n_state must be >= 0")
    for fn in FUNCTIONS:
        if not hasattr(getattr(kind, fn), "py_func"):
            raise TypeError(f"link kind {kind.name!r}: {fn} must be a numba njit function")
    if kind.force_simd is not None and not hasattr(kind.force_simd, "py_func"):
        raise TypeError(f"link kind {kind.name!r}: force_simd must be a numba njit function")
    _KINDS.append(kind)
    return kind


def freeze() -> None:
    """Refuse further kinds (the kernel has generated its code from this registry)."""
    _FROZEN[0] = True


def by_name(name: str) -> LawKind:
    """The kind named ``name``."""
    return kind_of(code(name))


def scene_kinds() -> tuple[str, ...]:
    """Names of the kinds a scene file can write (``{law: <name>, ...}``), in code order."""
    return tuple(k.name for k in kinds() if k.parse is not None)


def fingerprint() -> str:
    """SHA-256 of the registry: names, order, and the source of every kind's functions
    and of the numba functions they call.

    numba's own cache does not see changes in functions defined in other files than the
    cached one, so the kernel drops its cache when this (or its code generator) changes.
    """
    h = hashlib.sha256()
    for k in kinds():
        h.update(k.name.encode())
        h.update(repr((k.params, k.n_state, k.bonded)).encode())
        fns = [getattr(k, fn) for fn in FUNCTIONS]
        if k.force_simd is not None:
            fns.append(k.force_simd)
        for fn in fns:
            h.update(_source(fn.py_func).encode())
            h.update(_callee_sources(fn.py_func).encode())
    return h.hexdigest()


def _source(func: Any) -> str:
    try:
        return inspect.getsource(func)
    except (OSError, TypeError):  # pragma: no cover - functions without source
        return repr(func.__code__.co_code)


def _callee_sources(func: Any, seen: set[int] | None = None) -> str:
    """Source of the modules of the numba functions that ``func`` calls, by a global
    name or through its closure (e.g. the vectorizable power of
    :mod:`granular.laws.fastpow`, the bisection of :func:`granular.laws.base.
    increasing_inverse`): the kernel compiles them into its own code, so a change there
    must drop its cache."""
    seen = set() if seen is None else seen
    callees = [func.__globals__.get(name) for name in func.__code__.co_names]
    callees += [c.cell_contents for c in (func.__closure__ or ())]
    out = []
    for obj in callees:
        if not hasattr(obj, "py_func") or id(obj) in seen:
            continue
        seen.add(id(obj))
        mod = inspect.getmodule(obj.py_func)
        try:
            out.append(inspect.getsource(mod) if mod is not None else "")
        except (OSError, TypeError):  # pragma: no cover - no source available
            out.append(repr(obj.py_func.__code__.co_code))
        out.append(_callee_sources(obj.py_func, seen))
    return "".join(out)


for _kind in BUILTIN:
    register(_kind)
