"""Arrays of a discrete system: bodies, links and the optional physics terms.

A :class:`System` is what the kernel integrates. It knows nothing of scenes or files.
Bodies are lumped masses on a line; a body with ``inv_mass == 0`` is *kinematic*: it
moves at its initial velocity whatever the forces (a rigid wall at rest, a piston).
Links join any two bodies, so the same arrays describe a plain chain, layered particles
with internal bonded springs, or a batch of independent chains integrated together
(:func:`concatenate`).

Sign convention: displacement ``u`` and velocity ``v`` are positive toward the far end
(+x); the approach of link ``l`` is ``d = u[left] - u[right] - gap``, compression > 0.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import InitVar, dataclass, field, replace

import numpy as np

from granular.laws import registry
from granular.laws.contact import Law, pack

__all__ = ["System", "Links", "concatenate"]

#: The link arrays as the kernel takes them (see :mod:`granular.numerics.kernel`):
#: bodies, kind codes, parameters transposed PT (kp, L) (the kernel reads P = PT.T),
#: state S (L, ks), gaps, dashpots, P[:, 0]
#: contiguous, the runs of one kind (``seg``, ``seg_kind``), bond flags, effective gaps,
#: and the links sorted by kind (``order``; kind k at ``order[kstart[k]:kstart[k+1]]``).
Links = namedtuple("Links", "left right kind PT S gap dash K0 seg seg_kind bond gap_eff "
                            "order kstart")


@dataclass
class System:
    """A line of lumped masses joined by links.

    Attributes
    ----------
    mass : ndarray, shape (B,)
        Body masses [kg]; ``inf`` for kinematic bodies.
    u0, v0 : ndarray, shape (B,)
        Initial displacement [m] and velocity [m/s].
    left, right : ndarray of int64, shape (L,)
        Body indices of each link (left is at smaller x).
    gap : ndarray, shape (L,)
        Initial gap [m]: a contact carries force only once ``u_l - u_r > gap`` (bonds
        ignore it).
    spacing : ndarray, shape (L,)
        Centre-to-centre distance [m] of the bodies at touch (for wave measures).
    kind : ndarray of int64, shape (L,)
        Registry code of each link's kind (:mod:`granular.laws.registry`).
    P : ndarray, shape (L, kp)
        Per-link law parameters, zero-padded to the widest kind.
    S0 : ndarray, shape (L, ks)
        Initial per-link state (ks = 0 when no link carries state).
    laws : list of Law, optional (constructor only)
        Instead of ``kind``/``P``/``S0``: one :class:`~granular.laws.contact.Law` per link.
    f_ext : ndarray, shape (B,) or None
        Constant external force [N] (gravity, static precompression). None: off.
    friction_acc : ndarray, shape (B,) or None
        Coulomb guide friction as a deceleration magnitude ``mu g`` [m/s^2]. None: off.
    onsite_rate : ndarray, shape (B,) or None
        On-site viscous rate gamma [1/s] of ``-gamma u_dot`` (Zhang Eq. 28). None: off.
    dashpot : ndarray, shape (L,) or None
        Link dashpot coefficient c [N s/m]: force ``c (v_l - v_r)`` while the link is
        closed (bonds: always). Summed over both contacts of a body this is the
        discrete-Laplacian dissipation of Zhang Eq. 14 with exponent alpha = 1 where both
        contacts are closed; where only one is, that contact's half acts (a per-contact
        gate conserves momentum, which gating the whole Laplacian on both contacts
        would not). The total contact force (elastic + viscous) can be briefly tensile
        just before a contact opens, as in Eq. 14. None: off.
    length_scale : ndarray, shape (L,) or None
        Size [m] of each link against which its approach is judged: the kind's
        small-strain limit is ``valid_strain * size`` and an approach reaching the size
        means the bodies passed through each other (:attr:`link_size`). None: the
        spacing (centre distance at touch; for a wall link, the particle's centre to
        the wall). A link with a size <= 0 or not finite is not judged by size.
        It changes no step of the integration, only what a run reports and refuses.
    body_label, link_label : list of str
        Names for datasets (``"striker"``, ``"p1"``, ``"wall"``...).
    """

    mass: np.ndarray
    u0: np.ndarray
    v0: np.ndarray
    left: np.ndarray
    right: np.ndarray
    gap: np.ndarray
    spacing: np.ndarray
    kind: np.ndarray | None = None
    P: np.ndarray | None = None
    S0: np.ndarray | None = None
    f_ext: np.ndarray | None = None
    friction_acc: np.ndarray | None = None
    onsite_rate: np.ndarray | None = None
    dashpot: np.ndarray | None = None
    length_scale: np.ndarray | None = None
    body_label: list[str] = field(default_factory=list)
    link_label: list[str] = field(default_factory=list)
    laws: InitVar[list[Law] | None] = None

    def __post_init__(self, laws: list[Law] | None) -> None:
        self.mass = np.asarray(self.mass, dtype=np.float64)
        b = self.mass.size
        self.u0 = np.asarray(self.u0, dtype=np.float64).copy()
        self.v0 = np.asarray(self.v0, dtype=np.float64).copy()
        self.left = np.asarray(self.left, dtype=np.int64).reshape(-1)
        self.right = np.asarray(self.right, dtype=np.int64).reshape(-1)
        nl = self.left.size
        if laws is not None:
            if self.kind is not None or self.P is not None:
                raise ValueError("give either laws or kind/P, not both")
            if len(laws) != nl:
                raise ValueError(f"System needs one law per link ({nl}), got {len(laws)}")
            self.kind, self.P, self.S0 = pack(list(laws))
        if self.kind is None or self.P is None:
            raise ValueError("System needs the links' laws (laws=[...] or kind and P)")
        self.kind = np.asarray(self.kind, dtype=np.int64).reshape(-1)
        P = np.asarray(self.P, dtype=np.float64)
        self.P = np.ascontiguousarray(P.reshape(nl, -1) if P.size else np.zeros((nl, 1)))
        ks = max((registry.kind_of(c).n_state for c in np.unique(self.kind)), default=0)
        if self.S0 is None:
            self.S0 = np.zeros((nl, ks))
        S0 = np.asarray(self.S0, dtype=np.float64)
        self.S0 = np.ascontiguousarray(S0.reshape(nl, -1) if S0.size else np.zeros((nl, ks)))
        if self.S0.shape[1] < ks:
            raise ValueError(f"System.S0 needs {ks} state columns for its link kinds")
        for name in ("gap", "spacing"):
            setattr(self, name, np.asarray(getattr(self, name), dtype=np.float64))
        for name, size in (("u0", b), ("v0", b), ("right", nl), ("kind", nl), ("gap", nl),
                           ("spacing", nl)):
            if getattr(self, name).shape != (size,):
                raise ValueError(f"System.{name} must have shape ({size},)")
        n_kinds = len(registry.kinds())
        if nl and (self.kind.min() < 0 or self.kind.max() >= n_kinds):
            raise ValueError(f"System.kind: codes must be in [0, {n_kinds - 1}] (the "
                             "registered link kinds)")
        for name, size in (("f_ext", b), ("friction_acc", b), ("onsite_rate", b),
                           ("dashpot", nl), ("length_scale", nl)):
            arr = getattr(self, name)
            if arr is not None:
                arr = np.asarray(arr, dtype=np.float64)
                if arr.shape != (size,):
                    raise ValueError(f"System.{name} must have shape ({size},)")
                setattr(self, name, arr)
        if nl and (self.left.min() < 0 or self.right.max() >= b):
            raise ValueError("link body index out of range")
        if np.any(self.mass <= 0):
            raise ValueError("masses must be > 0 (inf for kinematic bodies)")
        if not self.body_label:
            self.body_label = [f"b{i}" for i in range(b)]
        if not self.link_label:
            self.link_label = [f"{self.body_label[i]}-{self.body_label[j]}"
                               for i, j in zip(self.left, self.right, strict=True)]

    # ------------------------------------------------------------------ queries
    @property
    def n_bodies(self) -> int:
        return int(self.mass.size)

    @property
    def n_links(self) -> int:
        return int(self.left.size)

    @property
    def inv_mass(self) -> np.ndarray:
        """1/m [1/kg]; 0 for kinematic bodies."""
        fin = np.isfinite(self.mass)
        return np.divide(1.0, self.mass, out=np.zeros_like(self.mass), where=fin)

    @property
    def mobile(self) -> np.ndarray:
        """Boolean mask of bodies that respond to forces."""
        return np.isfinite(self.mass)

    @property
    def bonded(self) -> np.ndarray:
        """Boolean mask (L,) of links whose kind is a bond (tension, no gap)."""
        flags = np.array([k.bonded for k in registry.kinds()], dtype=bool)
        return flags[self.kind] if self.n_links else np.zeros(0, dtype=bool)

    @property
    def link_size(self) -> np.ndarray:
        """Size [m] of every link, shape (L,): ``length_scale``, or the spacing."""
        return self.spacing if self.length_scale is None else self.length_scale

    def size_limits(self) -> np.ndarray:
        """Approach [m] of every link beyond which its law's small-strain basis is gone,
        shape (L,): the kind's ``valid_strain`` times :attr:`link_size` (inf where the
        kind has no such limit or the link no size)."""
        strain = np.array([k.valid_strain for k in registry.kinds()])[self.kind]
        size = self.link_size
        ok = np.isfinite(size) & (size > 0) & np.isfinite(strain)
        return np.where(ok, np.where(ok, strain, 0.0) * np.where(ok, size, 0.0), np.inf)

    def pass_through_limits(self) -> np.ndarray:
        """Approach [m] of every link at which its bodies' centres meet (they have
        passed through each other), shape (L,): :attr:`link_size` (inf where the link
        has no size)."""
        size = self.link_size
        return np.where(np.isfinite(size) & (size > 0), size, np.inf)

    @property
    def stateful(self) -> bool:
        """True when any link's kind carries per-link state."""
        return any(registry.kind_of(c).n_state > 0 for c in np.unique(self.kind))

    def law(self, link: int) -> Law:
        """The law of one link (at its initial state)."""
        k = registry.kind_of(int(self.kind[link]))
        width = k.columns(self.P[link])
        return Law(k.name, tuple(self.P[link, :width]), tuple(self.S0[link, : k.n_state]),
                   name=k.name)

    def links(self, state: np.ndarray | None = None, dashpot: bool = True) -> Links:
        """The link arrays as the kernel takes them (:data:`Links`; ``state`` defaults
        to a copy of ``S0``)."""
        S = self.S0.copy() if state is None else state
        dash = self.dashpot if (dashpot and self.dashpot is not None) else np.zeros(
            self.n_links)
        cut = np.flatnonzero(np.diff(self.kind)) + 1
        seg = np.concatenate([[0], cut, [self.n_links]]).astype(np.int64)
        seg_kind = self.kind[seg[:-1]] if self.n_links else np.zeros(0, dtype=np.int64)
        bond = self.bonded
        order = np.argsort(self.kind, kind="stable").astype(np.int64)
        kstart = np.searchsorted(self.kind[order], np.arange(len(registry.kinds()) + 1)
                                 ).astype(np.int64)
        # P travels transposed, C-contiguous (kp, L), and the kernel reads it as
        # P = PT.T, which numba types column-major whatever the shape: the by-kind link
        # loops then read P[l, k] at unit stride, which LLVM vectorizes (row-major,
        # stride kp, a runtime stride check sent the power-law loop to its scalar
        # version: 13 against 3 ns per link, numba 0.68; an (L, 1) array passed
        # column-major is still typed row-major by numba, and Palmgren stayed at 14 ns)
        return Links(self.left, self.right, self.kind, np.ascontiguousarray(self.P.T), S,
                     self.gap, dash,
                     np.ascontiguousarray(self.P[:, 0]), seg, seg_kind.astype(np.int64),
                     bond, np.where(bond, 0.0, self.gap), order, kstart)

    def approach(self, u: np.ndarray) -> np.ndarray:
        """Approach of every link [m], shape (L,), for displacements ``u`` (B,)."""
        d = u[self.left] - u[self.right]
        return np.where(self.bonded, d, d - self.gap)

    def kinetic_energy(self, v: np.ndarray) -> float:
        """Kinetic energy of the mobile bodies [J]."""
        mob = self.mobile
        return float(0.5 * np.sum(self.mass[mob] * v[mob] ** 2))

    @property
    def dissipative(self) -> bool:
        """True when any non-conservative term is switched on (friction, damping,
        dashpots, or a link kind that carries state and dissipates through it)."""
        return self.stateful or any(
            x is not None for x in (self.friction_acc, self.onsite_rate, self.dashpot))

    def with_laws(self, laws: list[Law]) -> System:
        """Copy with other link laws (one per link; same topology and gaps)."""
        return replace(self, kind=None, P=None, S0=None, laws=list(laws))

    def with_initial(self, u0: np.ndarray | None = None, v0: np.ndarray | None = None) -> System:
        """Copy with other initial conditions."""
        return replace(self, u0=self.u0 if u0 is None else u0, v0=self.v0 if v0 is None else v0)


def concatenate(systems: list[System]) -> tuple[System, list[slice], list[slice]]:
    """Join independent systems into one batch that a single kernel call integrates.

    Parameters
    ----------
    systems : list of System
        Systems with the same optional terms switched on or off.

    Returns
    -------
    batch : System
    body_slices, link_slices : list of slice
        Where each input system's bodies and links sit in the batch.
    """
    if not systems:
        raise ValueError("concatenate needs at least one system")
    bo = lo = 0
    bsl, lsl = [], []
    for s in systems:
        bsl.append(slice(bo, bo + s.n_bodies))
        lsl.append(slice(lo, lo + s.n_links))
        bo += s.n_bodies
        lo += s.n_links
    offs = [sl.start for sl in bsl]

    def cat(name: str, per_link: bool) -> np.ndarray | None:
        arrs = [getattr(s, name) for s in systems]
        if all(a is None for a in arrs):
            return None
        out = []
        for s, a in zip(systems, arrs, strict=True):
            size = s.n_links if per_link else s.n_bodies
            out.append(np.zeros(size) if a is None else a)
        return np.concatenate(out)

    batch = System(
        mass=np.concatenate([s.mass for s in systems]),
        u0=np.concatenate([s.u0 for s in systems]),
        v0=np.concatenate([s.v0 for s in systems]),
        left=np.concatenate([s.left + o for s, o in zip(systems, offs, strict=True)]),
        right=np.concatenate([s.right + o for s, o in zip(systems, offs, strict=True)]),
        kind=np.concatenate([s.kind for s in systems]),
        P=_stack([s.P for s in systems]),
        S0=_stack([s.S0 for s in systems]),
        gap=np.concatenate([s.gap for s in systems]),
        spacing=np.concatenate([s.spacing for s in systems]),
        f_ext=cat("f_ext", False),
        friction_acc=cat("friction_acc", False),
        onsite_rate=cat("onsite_rate", False),
        dashpot=cat("dashpot", True),
        length_scale=(None if all(s.length_scale is None for s in systems)
                      else np.concatenate([s.link_size for s in systems])),
        body_label=[f"s{k}.{lab}" for k, s in enumerate(systems) for lab in s.body_label],
        link_label=[f"s{k}.{lab}" for k, s in enumerate(systems) for lab in s.link_label],
    )
    return batch, bsl, lsl


def _stack(arrs: list[np.ndarray]) -> np.ndarray:
    """Rows of several (L_i, k_i) arrays, zero-padded to the widest."""
    width = max(a.shape[1] for a in arrs)
    out = np.zeros((sum(a.shape[0] for a in arrs), width))
    r = 0
    for a in arrs:
        out[r:r + a.shape[0], : a.shape[1]] = a
        r += a.shape[0]
    return out
