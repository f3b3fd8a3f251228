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

from dataclasses import dataclass, field, replace

import numpy as np

from granular.laws.contact import ContactLaw, LinkKind

__all__ = ["System", "concatenate"]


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
    kind : ndarray of int64, shape (L,)
        :class:`~granular.laws.contact.LinkKind` code per link.
    K, n : ndarray, shape (L,)
        Law coefficient [N/m**n] and exponent [-].
    gap : ndarray, shape (L,)
        Initial gap [m]: the link carries force only once ``u_l - u_r > gap``.
    spacing : ndarray, shape (L,)
        Centre-to-centre distance [m] of the bodies at touch (for wave measures).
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
    body_label, link_label : list of str
        Names for datasets (``"striker"``, ``"p1"``, ``"wall"``...).
    """

    mass: np.ndarray
    u0: np.ndarray
    v0: np.ndarray
    left: np.ndarray
    right: np.ndarray
    kind: np.ndarray
    K: np.ndarray
    n: np.ndarray
    gap: np.ndarray
    spacing: np.ndarray
    f_ext: np.ndarray | None = None
    friction_acc: np.ndarray | None = None
    onsite_rate: np.ndarray | None = None
    dashpot: np.ndarray | None = None
    body_label: list[str] = field(default_factory=list)
    link_label: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.mass = np.asarray(self.mass, dtype=np.float64)
        b = self.mass.size
        self.u0 = np.asarray(self.u0, dtype=np.float64).copy()
        self.v0 = np.asarray(self.v0, dtype=np.float64).copy()
        self.left = np.asarray(self.left, dtype=np.int64)
        self.right = np.asarray(self.right, dtype=np.int64)
        self.kind = np.asarray(self.kind, dtype=np.int64)
        for name in ("K", "n", "gap", "spacing"):
            setattr(self, name, np.asarray(getattr(self, name), dtype=np.float64))
        nl = self.left.size
        for name, size in (("u0", b), ("v0", b), ("right", nl), ("kind", nl), ("K", nl),
                           ("n", nl), ("gap", nl), ("spacing", nl)):
            if getattr(self, name).shape != (size,):
                raise ValueError(f"System.{name} must have shape ({size},)")
        for name, size in (("f_ext", b), ("friction_acc", b), ("onsite_rate", b),
                           ("dashpot", nl)):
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

    def law(self, link: int) -> ContactLaw:
        """The force law of one link."""
        return ContactLaw(float(self.K[link]), float(self.n[link]), int(self.kind[link]),
                          LinkKind.NAMES[int(self.kind[link])])

    def approach(self, u: np.ndarray) -> np.ndarray:
        """Approach of every link [m], shape (L,), for displacements ``u`` (B,)."""
        d = u[self.left] - u[self.right]
        bond = self.kind == LinkKind.BOND
        return np.where(bond, d, d - self.gap)

    def link_force(self, u: np.ndarray) -> np.ndarray:
        """Elastic force of every link [N], shape (L,) (reference numpy evaluation)."""
        d = self.approach(u)
        bond = self.kind == LinkKind.BOND
        dp = np.maximum(d, 0.0)
        return np.where(bond, self.K * d, self.K * dp**self.n)

    def potential_energy(self, u: np.ndarray) -> float:
        """Elastic energy of all links plus the potential of ``f_ext`` [J]."""
        d = self.approach(u)
        bond = self.kind == LinkKind.BOND
        dp = np.maximum(d, 0.0)
        e = np.where(bond, 0.5 * self.K * d * d, self.K * dp ** (self.n + 1.0) / (self.n + 1.0))
        pe = float(e.sum())
        if self.f_ext is not None:
            pe -= float(np.dot(self.f_ext, u))
        return pe

    def kinetic_energy(self, v: np.ndarray) -> float:
        """Kinetic energy of the mobile bodies [J]."""
        mob = self.mobile
        return float(0.5 * np.sum(self.mass[mob] * v[mob] ** 2))

    @property
    def dissipative(self) -> bool:
        """True when any non-conservative term is switched on."""
        return any(x is not None for x in (self.friction_acc, self.onsite_rate, self.dashpot))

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
        K=np.concatenate([s.K for s in systems]),
        n=np.concatenate([s.n for s in systems]),
        gap=np.concatenate([s.gap for s in systems]),
        spacing=np.concatenate([s.spacing for s in systems]),
        f_ext=cat("f_ext", False),
        friction_acc=cat("friction_acc", False),
        onsite_rate=cat("onsite_rate", False),
        dashpot=cat("dashpot", True),
        body_label=[f"s{k}.{lab}" for k, s in enumerate(systems) for lab in s.body_label],
        link_label=[f"s{k}.{lab}" for k, s in enumerate(systems) for lab in s.link_label],
    )
    return batch, bsl, lsl
