"""The registry of link kinds: every law is declared once, here or by ``register``.

A link kind is a :class:`LawKind`: a name, the names and units of its per-link
parameters ``P[l, :]``, the size of its per-link state ``S[l, :]``, whether it is a
bond (carries tension, ignores the gap), and six numba functions with fixed
signatures (``P`` float64[L, kp], ``S`` float64[L, ks], ``l`` the link, ``d`` its
approach [m], compression > 0, net of the gap for contacts)::

    force(P, S, l, d) -> float        elastic force [N]; non-decreasing in d at fixed state
    energy(P, S, l, d) -> float       stored energy [J]: the integral of force over d at
                                      fixed state (plus any energy locked in the state)
    stiffness(P, S, l, d) -> float    tangent stiffness [N/m] that bounds the link's
                                      frequency once its approach has reached d
    update(P, S, l, d) -> None        commit the state at a full step (state kinds)
    approach_for_energy(P, l, e)      approach [m] storing e [J] from the unloaded state
    approach_for_force(P, l, F)       approach [m] carrying F [N] from the unloaded state

and two scalar properties, ``softening(P, l)`` (stiffness unbounded at first touch, as
for ``F = K d^n`` with n < 1: the a-priori step takes it at 1 % of the bound) and
``valid_approach(P, l)`` (the largest approach the law is calibrated for, ``inf`` for
closed forms; a run records the links that went beyond it).

Dissipation is not declared as a separate formula: a state update changes the energy
function, and the kernel books ``energy(S_old, d) - energy(S_new, d)`` at the same
approach as dissipated work. Between updates the force is a conservative function of
d, so the energy balance goes on measuring the integrator's error only.

Kind codes are positions in the registry, generated here; the dispatch functions the
kernel calls (``if kind == 0: ... elif kind == 1: ...``) are generated from the same
list, so no code is written twice. Kinds must be registered before the kernel is
first imported (:func:`dispatch` freezes the registry); the kernel's numba cache is
invalidated whenever the registry's :func:`fingerprint` changes.

The design follows the idea of LAMMPS's GRANULAR sub-models (each normal model declares
its coefficient count and history size; history is updated only at full steps).
"""

from __future__ import annotations

import hashlib
import inspect
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numba as nb

__all__ = ["LawKind", "register", "kinds", "code", "kind_of", "dispatch", "fingerprint",
           "FUNCTIONS"]

#: The per-kind numba functions, in the order of the generated dispatch table, with the
#: arguments of each (the dispatch prepends the kind code).
FUNCTIONS = {
    "force": "P, S, l, d",
    "energy": "P, S, l, d",
    "stiffness": "P, S, l, d",
    "update": "P, S, l, d",
    "approach_for_energy": "P, l, e",
    "approach_for_force": "P, l, F",
    "softening": "P, l",
    "valid_approach": "P, l",
}
# functions on the hot path: inlined into the kernel's loops
_INLINE = {"force"}


@dataclass(frozen=True)
class LawKind:
    """One link kind.

    Attributes
    ----------
    name : str
        Registry key, e.g. ``"hertz"``.
    params : tuple of (str, str)
        Names and units of the per-link parameters, in column order of ``P``.
    n_state : int
        Per-link state variables (0: the force depends on the approach alone).
    state_names : tuple of str
        Names of the state variables (for datasets).
    bonded : bool
        True: a bond (tension and compression, gap ignored, dashpot always on); False:
        a compression-only contact that opens and closes.
    force, energy, stiffness, update, approach_for_energy, approach_for_force,
    softening, valid_approach : numba dispatchers
        See the module docstring for their signatures.
    description : str
        One line for documentation and datasets.
    """

    name: str
    params: tuple[tuple[str, str], ...]
    n_state: int
    bonded: bool
    force: Any
    energy: Any
    stiffness: Any
    update: Any
    approach_for_energy: Any
    approach_for_force: Any
    softening: Any
    valid_approach: Any
    state_names: tuple[str, ...] = ()
    description: str = ""

    @property
    def n_params(self) -> int:
        """Number of per-link parameters (columns of ``P`` it uses; tables use more,
        see the kind's own constructor)."""
        return len(self.params)

    @property
    def code(self) -> int:
        """Kind code in the kernel (position in the registry)."""
        return code(self.name)


_KINDS: list[LawKind] = []
_FROZEN: list[SimpleNamespace] = []


def register(kind: LawKind) -> LawKind:
    """Add a kind to the registry (before the kernel is imported). Returns it."""
    _ensure_builtin()
    if _FROZEN:
        raise RuntimeError(f"link kind {kind.name!r} registered after the kernel was built; "
                           "register kinds before importing granular.numerics")
    if any(k.name == kind.name for k in _KINDS):
        raise ValueError(f"link kind {kind.name!r} is registered twice")
    if kind.n_state < 0:
        raise ValueError("n_state must be >= 0")
    for fn in FUNCTIONS:
        if not hasattr(getattr(kind, fn), "py_func"):
            raise TypeError(f"link kind {kind.name!r}: {fn} must be a numba njit function")
    _KINDS.append(kind)
    return kind


def kinds() -> tuple[LawKind, ...]:
    """The registered kinds, in code order."""
    _ensure_builtin()
    return tuple(_KINDS)


def code(name: str) -> int:
    """Kind code of ``name``."""
    for i, k in enumerate(kinds()):
        if k.name == name:
            return i
    raise KeyError(f"no link kind {name!r}; registered: {[k.name for k in kinds()]}")


def kind_of(c: int) -> LawKind:
    """The kind with code ``c``."""
    ks = kinds()
    if not 0 <= int(c) < len(ks):
        raise KeyError(f"no link kind with code {c}")
    return ks[int(c)]


def fingerprint() -> str:
    """SHA-256 of the registry: names, order and the source of every kind's functions.

    The kernel's numba cache is dropped when it changes (numba's own cache does not see
    changes in functions defined in other files).
    """
    h = hashlib.sha256()
    for k in kinds():
        h.update(k.name.encode())
        h.update(repr((k.params, k.n_state, k.bonded)).encode())
        for fn in FUNCTIONS:
            try:
                src = inspect.getsource(getattr(k, fn).py_func)
            except (OSError, TypeError):  # pragma: no cover - functions without source
                src = repr(getattr(k, fn).py_func.__code__.co_code)
            h.update(src.encode())
    h.update(inspect.getsource(_generate).encode())
    return h.hexdigest()


def _generate(ks: tuple[LawKind, ...]) -> str:
    """Source of the dispatch functions: one if-chain per function over the kinds."""
    lines = []
    for fn, args in FUNCTIONS.items():
        lines.append(f"def {fn}(kind, {args}):")
        for i, _k in enumerate(ks):
            kw = "if" if i == 0 else "elif"
            lines.append(f"    {kw} kind == {i}:")
            lines.append(f"        return k{i}_{fn}({args})")
        # an unknown code cannot come from a System (it checks codes on construction)
        default = "None" if fn == "update" else ("False" if fn == "softening" else "0.0")
        lines.append(f"    return {default}")
        lines.append("")
    lines.append("def bonded(kind):")
    for i, k in enumerate(ks):
        kw = "if" if i == 0 else "elif"
        lines.append(f"    {kw} kind == {i}:")
        lines.append(f"        return {k.bonded}")
    lines.append("    return False")
    lines.append("")
    lines.append("def n_state(kind):")
    for i, k in enumerate(ks):
        kw = "if" if i == 0 else "elif"
        lines.append(f"    {kw} kind == {i}:")
        lines.append(f"        return {k.n_state}")
    lines.append("    return 0")
    return "\n".join(lines) + "\n"


def dispatch() -> SimpleNamespace:
    """Numba dispatch functions over all registered kinds (built once; freezes the
    registry). Attributes: the names of :data:`FUNCTIONS`, plus ``bonded(kind)`` and
    ``n_state(kind)``, and ``source`` (the generated code)."""
    if _FROZEN:
        return _FROZEN[0]
    ks = kinds()
    src = _generate(ks)
    ns: dict[str, Any] = {}
    for i, k in enumerate(ks):
        for fn in FUNCTIONS:
            ns[f"k{i}_{fn}"] = getattr(k, fn)
    exec(compile(src, "<granular.laws.registry dispatch>", "exec"), ns)  # noqa: S102
    out = SimpleNamespace(source=src, codes={k.name: i for i, k in enumerate(ks)})
    for fn in [*FUNCTIONS, "bonded", "n_state"]:
        opts = {"inline": "always"} if fn in _INLINE or fn in ("bonded", "n_state") else {}
        setattr(out, fn, nb.njit(**opts)(ns[fn]))
    _FROZEN.append(out)
    return out


_BUILTIN = {"loaded": False}


def _ensure_builtin() -> None:
    """Register the built-in kinds first, so that their codes never depend on what a
    user registers."""
    if not _BUILTIN["loaded"]:
        _BUILTIN["loaded"] = True
        from granular.laws import kinds as _builtin  # noqa: F401  (registers on import)
