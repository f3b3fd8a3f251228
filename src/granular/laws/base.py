"""What a link kind is (:class:`LawKind`), what one link obeys (:class:`Law`), and the
table of registered kinds that both read.

A link kind is a name, the names and units of its per-link parameters ``P[l, :]``,
the size of its per-link state ``S[l, :]``, whether it is a bond (carries tension,
ignores the gap), and numba functions with fixed signatures (``P`` float64[L, kp],
``S`` float64[L, ks], ``l`` the link, ``d`` its approach [m], compression > 0, net of
the gap for contacts)::

    force(P, S, l, d) -> float        elastic force [N]; non-decreasing in d at fixed state
    energy(P, S, l, d) -> float       stored energy [J]: the integral of force over d at
                                      fixed state (plus any energy locked in the state)
    stiffness(P, S, l, d) -> float    tangent stiffness [N/m] that bounds the link's
                                      frequency once its approach has reached d
    update(P, S, l, d) -> None        commit the state at a full step (state kinds)
    approach_for_energy(P, l, e)      approach [m] storing e [J] from the unloaded state
    approach_for_force(P, l, F)       approach [m] carrying F [N] from the unloaded state
    softening(P, l) -> bool           stiffness unbounded at first touch (F = K d^n,
                                      n < 1): the a-priori step takes it at 1 % of the
                                      bound
    valid_approach(P, l) -> float     largest approach the law is calibrated for (inf
                                      for closed forms); a run records links beyond it

Range of validity
-----------------
Every kind states where it holds, in two parts that a run checks after the kernel on
the largest approach of each link (``RunResult.dmax``):

* ``valid_approach(P, l)`` [m]: an absolute range from the law's own parameters (a
  tabulated law's last calibration point; inf for the closed forms);
* ``valid_strain`` (a plain float): the approach as a fraction of the link's size
  (``System.link_size``, the centre distance of the two bodies at touch unless the
  system says otherwise) at which the law's small-strain basis is gone, with the reason
  in ``validity``.

A link beyond ``min(valid_approach, valid_strain * size)`` is recorded in the dataset
and warned about; a link whose approach reaches its size itself (the bodies' centres
have met: they passed through each other) makes the run refused, whatever the law.

Only ``force``, ``energy`` and ``stiffness`` have to be written for a stateless kind:
the state update defaults to none, the two inverses to a bisection of the kind's own
energy and force (:func:`increasing_inverse`), softening to False and the calibrated
range to unbounded. A kind with state writes its own inverses (they start from the
unloaded state, which the defaults cannot build).

Dissipation is not declared as a separate formula: a state update changes the energy
function, and the kernel books ``energy(S_old, d) - energy(S_new, d)`` at the same
approach as dissipated work. Between updates the force is a conservative function of
d, so the energy balance goes on measuring the integrator's error only.

The design follows the idea of LAMMPS's GRANULAR sub-models (each normal model declares
its coefficient count and history size; history is updated only at full steps).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numba as nb
import numpy as np

__all__ = ["FUNCTIONS", "LawKind", "Law", "kinds", "code", "kind_of", "increasing_inverse",
           "no_update", "not_softening", "unbounded"]

#: The per-kind numba functions, in the order of the kernel's generated dispatch, with
#: the arguments of each (the dispatch prepends the kind code).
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


# ------------------------------------------------------------------- shared numba pieces
@nb.njit
def no_update(P, S, l, d):  # noqa: ARG001 - common signature
    """The state update of a kind without state."""
    return None


@nb.njit
def not_softening(P, l):  # noqa: ARG001
    """The stiffness is bounded at first touch."""
    return False


@nb.njit
def unbounded(P, l):  # noqa: ARG001
    """No calibrated range: a closed-form law."""
    return math.inf


def increasing_inverse(g: Any) -> Any:
    """A numba function ``inverse(P, l, target, lo, hi) -> x`` with ``g(P, l, x) =
    target`` for a non-decreasing ``g(P, l, x)`` (a numba function) and ``g(lo) <
    target <= g(hi)``: bisection to ``hi - lo <= 1e-15 hi`` (at most 200 halvings).

    The one bisection of the laws: the tabulated law's and the lantern unit's inverses
    and the default inverses of :class:`LawKind` all use it.
    """

    @nb.njit
    def inverse(P, l, target, lo, hi):
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if g(P, l, mid) < target:
                lo = mid
            else:
                hi = mid
            if hi - lo <= 1e-15 * hi:
                break
        return hi

    return inverse


def _bracketed_inverse(g: Any) -> Any:
    """``inverse(P, l, target) -> x`` of a non-decreasing ``g(P, l, x)`` with ``g(0) =
    0``: doubles an upper bound from 1 um until it brackets ``target`` (inf beyond 1 km),
    then :func:`increasing_inverse`."""
    bisect = increasing_inverse(g)

    @nb.njit
    def inverse(P, l, target):
        if target <= 0.0:
            return 0.0
        lo = 0.0
        hi = 1e-6
        while g(P, l, hi) < target:
            lo = hi
            hi = 2.0 * hi
            if hi > 1e3:
                return math.inf
        return bisect(P, l, target, lo, hi)

    return inverse


def _stateless(fn: Any) -> Any:
    """``g(P, l, d) = fn(P, S, l, d)`` for a kind that never reads ``S``."""

    @nb.njit
    def g(P, l, d):
        return fn(P, P, l, d)

    return g


# ----------------------------------------------------------------------------- LawKind
@dataclass(frozen=True, kw_only=True)
class LawKind:
    """One link kind (see the module docstring for the functions' signatures).

    Attributes
    ----------
    name : str
        Registry key, e.g. ``"hertz"``.
    params : tuple of (str, str)
        Names and units of the per-link parameters, in column order of ``P``.
    force, energy, stiffness : numba dispatchers
        The law; required.
    n_state : int
        Per-link state variables (0: the force depends on the approach alone).
    state_names : tuple of str
        Names of the state variables (for datasets).
    bonded : bool
        True: a bond (tension and compression, gap ignored, dashpot always on); False:
        a compression-only contact that opens and closes.
    update, approach_for_energy, approach_for_force, softening, valid_approach : numba
        dispatchers, optional
        Defaults: no update, bisection of ``energy`` and ``force`` (stateless kinds
        only), not softening, unbounded range.
    description : str
        One line for documentation and datasets.
    force_simd : numba dispatcher, optional
        The same force in a form LLVM vectorizes (no branch, no libm call; e.g. the
        power laws through :mod:`granular.laws.fastpow`), used by the plain-chain link
        loop, the one loop whose links are contiguous: there it runs as SIMD code,
        while anywhere else a scalar form is faster (a polynomial power's chain of
        dependent operations is slow unvectorized, and the scalar form's branch skips
        open contacts). It must agree with ``force`` to round-off.
    parse : callable, optional
        ``parse(spec, key) -> Law``: the kind's entry in a scene file (``{law: <name>,
        ...}``, checked, each bad entry a SceneError naming its key). None: the kind
        is not written in scenes (its laws come from geometry or from a study).
    width : callable, optional
        ``width(P_row) -> int``: how many columns of ``P`` one link's law uses, when it
        varies (a table); default ``len(params)``.
    valid_strain : float
        Largest approach as a fraction of the link's size (``System.link_size``) for
        which the law's basis holds (see the module docstring); inf: no such limit (the
        law's own ``valid_approach`` is its range). Not a numba function: the check
        runs after the kernel, and the kernel's generated code does not depend on it.
    validity : str
        One line: which limit ``valid_strain`` (or ``valid_approach``) is and why.
    inline : bool
        Whether the by-kind link loops inline the kind's functions with their call trees
        (:func:`granular.numerics.links.dispatch`): cheaper per link, but every loop
        then compiles its own copy; False for a kind whose functions are large (an
        iteration), where a call costs little beside the work and the copies would
        multiply the kernel's compile time.
    """

    name: str
    params: tuple[tuple[str, str], ...]
    force: Any
    energy: Any
    stiffness: Any
    n_state: int = 0
    bonded: bool = False
    update: Any = no_update
    approach_for_energy: Any = None
    approach_for_force: Any = None
    softening: Any = not_softening
    valid_approach: Any = unbounded
    state_names: tuple[str, ...] = ()
    description: str = ""
    force_simd: Any = None
    parse: Callable[[dict, str], Law] | None = None
    width: Callable[[np.ndarray], int] | None = None
    valid_strain: float = math.inf
    validity: str = ""
    inline: bool = True

    def __post_init__(self) -> None:
        if not self.valid_strain > 0.0:
            raise ValueError(f"link kind {self.name!r}: valid_strain must be > 0 (inf: no "
                             f"limit), got {self.valid_strain!r}")
        for fn, inv in (("approach_for_energy", self.energy),
                        ("approach_for_force", self.force)):
            if getattr(self, fn) is not None:
                continue
            if self.n_state:
                raise TypeError(f"link kind {self.name!r} carries state: give its own "
                                f"{fn} (from the unloaded state)")
            object.__setattr__(self, fn, _bracketed_inverse(_stateless(inv)))

    @property
    def n_params(self) -> int:
        """Number of per-link parameters (columns of ``P`` it uses; see ``width``)."""
        return len(self.params)

    @property
    def code(self) -> int:
        """Kind code in the kernel (position in the registry)."""
        return code(self.name)

    def columns(self, P_row: np.ndarray) -> int:
        """Columns of one link's parameter row that its law uses."""
        return self.n_params if self.width is None else int(self.width(P_row))


# --------------------------------------------------------------- the table of kinds
#: The registered kinds in code order; filled by :mod:`granular.laws.registry` (the
#: built-ins in one fixed order when the laws package is imported, then a user's).
_KINDS: list[LawKind] = []


def kinds() -> tuple[LawKind, ...]:
    """The registered kinds, in code order."""
    return tuple(_KINDS)


def code(name: str) -> int:
    """Kind code of ``name``."""
    for i, k in enumerate(_KINDS):
        if k.name == name:
            return i
    raise KeyError(f"no link kind {name!r}; registered: {[k.name for k in _KINDS]}")


def kind_of(c: int) -> LawKind:
    """The kind with code ``c``."""
    if not 0 <= int(c) < len(_KINDS):
        raise KeyError(f"no link kind with code {c}")
    return _KINDS[int(c)]


# --------------------------------------------------------------------------------- Law
@dataclass(frozen=True)
class Law:
    """The law of one link: a registered kind, its parameters and initial state.

    Attributes
    ----------
    kind : str
        Registry name (``"hertz"``, ``"tabulated"``...).
    params : tuple of float
        Per-link parameters, in the kind's column order (see the kind's ``params``).
    state : tuple of float
        Initial per-link state (length ``n_state`` of the kind; empty for most).
    name : str
        Human-readable origin, e.g. ``"hertz sphere-sphere"``.
    """

    kind: str
    params: tuple[float, ...]
    state: tuple[float, ...] = ()
    name: str = ""
    _P: np.ndarray = field(init=False, repr=False, compare=False)
    _S: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        k = kind_of(code(self.kind))
        object.__setattr__(self, "params", tuple(float(x) for x in self.params))
        state = tuple(float(x) for x in self.state) or (0.0,) * k.n_state
        if len(state) != k.n_state:
            raise ValueError(f"a {self.kind} law has {k.n_state} state variables, got "
                             f"{len(state)}")
        object.__setattr__(self, "state", state)
        object.__setattr__(self, "_P", np.array([self.params], dtype=np.float64))
        object.__setattr__(self, "_S", np.array([state or (0.0,)], dtype=np.float64))

    # -- the kind and its codes
    @property
    def spec(self) -> LawKind:
        """The registered :class:`LawKind`."""
        return kind_of(self.code)

    @property
    def code(self) -> int:
        return code(self.kind)

    @property
    def bonded(self) -> bool:
        return self.spec.bonded

    # -- the power-law view (K, n) of the closed-form kinds
    @property
    def K(self) -> float:
        """Coefficient of ``F = K d^n`` [N/m^n] (power-law family only)."""
        if self.kind not in _EXPONENT and self.kind != "power":
            raise AttributeError(f"a {self.kind} law has no single coefficient K")
        return self.params[0]

    @property
    def n(self) -> float:
        """Exponent of ``F = K d^n`` (power-law family only)."""
        if self.kind == "power":
            return self.params[1]
        if self.kind not in _EXPONENT:
            raise AttributeError(f"a {self.kind} law has no single exponent n")
        return _EXPONENT[self.kind]

    # -- evaluation (reference evaluations through the kind's own functions)
    def force(self, delta: float) -> float:
        """Force [N] at approach ``delta`` [m], at the initial state."""
        return float(self.spec.force(self._P, self._S, 0, float(delta)))

    def energy(self, delta: float) -> float:
        """Stored energy [J] at approach ``delta`` [m], at the initial state."""
        return float(self.spec.energy(self._P, self._S, 0, float(delta)))

    def tangent_stiffness(self, delta: float) -> float:
        """Time-step stiffness [N/m] once the approach has reached ``delta`` [m]."""
        return float(self.spec.stiffness(self._P, self._S, 0, float(delta)))

    def overlap_for_force(self, force: float) -> float:
        """Approach [m] that carries ``force`` [N] (static precompression)."""
        return float(self.spec.approach_for_force(self._P, 0, float(force)))

    def overlap_for_energy(self, energy: float) -> float:
        """Approach [m] at which the stored energy equals ``energy`` [J]."""
        return float(self.spec.approach_for_energy(self._P, 0, float(energy)))

    @property
    def valid_approach(self) -> float:
        """Largest approach [m] the law is calibrated for (inf for closed forms)."""
        return float(self.spec.valid_approach(self._P, 0))


#: exponents of the closed-form power-law family, for the K, n view of their laws
_EXPONENT = {"hertz": 1.5, "palmgren": 10.0 / 9.0, "bond": 1.0}
