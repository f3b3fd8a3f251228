"""The same scene in CalculiX (``ccx``): an independent engine for a cross-check.

:func:`pair_deck` writes an ABAQUS-style deck of two bodies of a
:class:`~granular.fe_dynamics.model.Chain` in plane strain: the *same* nodes and
triangles, extruded into one layer of 15-node wedges (``C3D15``) with ``u_z = 0``, the
striker's initial velocity, the symmetry condition on the chain axis, a frictionless
``SURFACE TO SURFACE`` contact pair with a linear pressure-overclosure penalty equal to
the chain's (its two surface layers in series), and a direct-integration ``*DYNAMIC``
step (CalculiX's implicit alpha method, consistent mass, fixed increment, geometric
nonlinearity). :func:`run_ccx` runs it and :func:`contact_force` reads the total
contact force of the pair per increment from the ``.dat`` file.

What differs from :mod:`.model` and so is what the cross-check tests: the time
integrator (implicit, consistent mass vs explicit, HRZ-lumped), the contact
(CalculiX's face-to-face penalty vs the Gauss-point smoothed penalty), the element code
(a 15-node wedge in plane strain vs the six-node triangle).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np

from .model import Chain

__all__ = ["ccx_available", "pair_deck", "run_ccx", "contact_force"]

# six-node triangle faces (ABAQUS/CalculiX numbering): S1 = 1-2, S2 = 2-3, S3 = 3-1
_FACES = ((0, 1), (1, 2), (2, 0))


def ccx_available() -> str | None:
    """Path of the ``ccx`` executable, or None."""
    return shutil.which("ccx")


def _faces_on(conn: np.ndarray, nodes: np.ndarray) -> list[tuple[int, int]]:
    """(element, face number 1-3) of the faces whose two vertices are in ``nodes``."""
    inset = np.zeros(int(conn.max()) + 1, dtype=bool)
    inset[nodes] = True
    out = []
    for e in range(conn.shape[0]):
        for k, (i, j) in enumerate(_FACES):
            if inset[conn[e, i]] and inset[conn[e, j]]:
                out.append((e, k + 1))
    return out


def pair_deck(chain: Chain, t_end: float, dt: float) -> str:
    """CalculiX deck of a two-body plane-strain chain (no walls).

    The half sections are extruded into one layer of 15-node quadratic wedges
    (``C3D15``, the same nodes and triangles in the plane) of thickness ``2 l`` with
    ``u_z = 0`` everywhere: plane strain exactly, and no reliance on ccx's expansion of
    2D elements (which in 2.20 drops the initial velocity of the expanded nodes).

    Parameters
    ----------
    chain : Chain
        Two bodies, ``options.kinematics == "plane_strain"``, no wall, flat or guide.
    t_end, dt : float
        Step time and fixed increment [s].
    """
    o = chain.options
    if (len(chain.bodies) != 2 or o.kinematics != "plane_strain" or chain.wsurf.size
            or chain.gsurf.size):
        raise ValueError("pair_deck takes two plane-strain bodies without walls or guides")
    T = 2.0 * o.length  # the half section stands for the whole cylinder
    n = chain.n_nodes
    vert = np.unique(chain.conn[:, :3])
    L = ["** granular.fe_dynamics cross-check: two bodies, plane strain (one layer of "
         "C3D15, u_z = 0), half model", "*NODE"]
    # ccx reads 20-character fields: 12 digits
    for i, (a, s_) in enumerate(chain.X):
        L.append(f"{i + 1}, {a:.12e}, {s_:.12e}, 0.0")
        L.append(f"{n + i + 1}, {a:.12e}, {s_:.12e}, {T:.12e}")
    for i in vert:
        a, s_ = chain.X[i]
        L.append(f"{2 * n + i + 1}, {a:.12e}, {s_:.12e}, {0.5 * T:.12e}")
    ne1 = chain.bodies[0].mesh.n_elements
    for ib, name in enumerate(("B1", "B2")):
        L.append(f"*ELEMENT, TYPE=C3D15, ELSET={name}")
        rng = range(0, ne1) if ib == 0 else range(ne1, chain.n_elements)
        for e in rng:
            c = [int(x) + 1 for x in chain.conn[e]]
            ids = (c[:3] + [n + x for x in c[:3]] + c[3:] + [n + x for x in c[3:]]
                   + [2 * n + x for x in c[:3]])
            L.append(f"{e + 1}, " + ", ".join(str(x) for x in ids[:10]) + ",")
            L.append(", ".join(str(x) for x in ids[10:]))
    for ib, (b, name) in enumerate(zip(chain.bodies, ("M1", "M2"), strict=True)):
        if len(b.materials) != 1:
            raise ValueError("pair_deck takes single-material bodies")
        mat = b.materials[0]
        L += [f"*MATERIAL, NAME={name}", "*ELASTIC", f"{mat.E:.10e}, {mat.nu:.10e}",
              "*DENSITY", f"{mat.rho:.10e}",
              f"*SOLID SECTION, ELSET=B{ib + 1}, MATERIAL={name}"]
    off = chain.node_offset
    b1 = np.arange(off[0], off[1])
    b1v = b1[np.isin(b1, vert)]
    L.append("*NSET, NSET=N1")
    L += _chunks(np.concatenate([b1 + 1, n + b1 + 1, 2 * n + b1v + 1]))
    axis = np.concatenate([off[i] + b.mesh.axis for i, b in enumerate(chain.bodies)])
    axv = axis[np.isin(axis, vert)]
    L.append("*NSET, NSET=AXIS")
    L += _chunks(np.concatenate([axis + 1, n + axis + 1, 2 * n + axv + 1]))
    L.append("*NSET, NSET=ALL")
    L += _chunks(np.concatenate([np.arange(2 * n) + 1, 2 * n + vert + 1]))
    # element-face surfaces (wedge faces S3, S4, S5 = the triangle's edges 1-2, 2-3, 3-1)
    for name, nodes in (("SLAVE", off[1] + chain.bodies[1].mesh.left),
                        ("MASTER", off[0] + chain.bodies[0].mesh.right)):
        L.append(f"*SURFACE, NAME={name}, TYPE=ELEMENT")
        for e, k in _faces_on(chain.conn, nodes):
            L.append(f"{e + 1}, S{k + 2}")
    L += ["*SURFACE INTERACTION, NAME=SI",
          "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR",
          # one penalty layer on the pair: the chain's two surface layers in series
          f"{0.5 * chain.k:.10e}",
          "*CONTACT PAIR, INTERACTION=SI, TYPE=SURFACE TO SURFACE",
          "SLAVE, MASTER",
          "*BOUNDARY", "AXIS, 2, 2", "ALL, 3, 3",
          "*INITIAL CONDITIONS, TYPE=VELOCITY",
          f"N1, 1, {chain.bodies[0].velocity:.10e}",
          "*STEP, NLGEOM, INC=1000000",
          "*DYNAMIC, DIRECT",
          f"{dt:.10e}, {t_end:.10e}",
          "*CONTACT PRINT, FREQUENCY=1, SLAVE=SLAVE, MASTER=MASTER",
          "CF",
          "*END STEP"]
    return "\n".join(L) + "\n"


def _chunks(ids: np.ndarray, per: int = 12) -> list[str]:
    ids = [str(int(i)) for i in ids]
    return [", ".join(ids[i:i + per]) for i in range(0, len(ids), per)]


def run_ccx(deck: str, workdir: Path, name: str = "pair", timeout: float = 900.0) -> Path:
    """Write ``deck`` to ``workdir/name.inp``, run ccx there; return the .dat path.

    Raises
    ------
    FileNotFoundError
        ccx is not installed.
    RuntimeError
        ccx failed (its last output lines are in the message).
    """
    exe = ccx_available()
    if exe is None:
        raise FileNotFoundError("ccx (CalculiX) is not installed: apt-get install "
                                "calculix-ccx")
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / f"{name}.inp").write_text(deck)
    env = {"OMP_NUM_THREADS": "1", "CCX_NPROC_EQUATION_SOLVER": "1", "PATH": "/usr/bin:/bin"}
    p = subprocess.run([exe, "-i", name], cwd=workdir, capture_output=True, text=True,
                       timeout=timeout, env=env)
    out = p.stdout + p.stderr
    if p.returncode != 0 or "*ERROR" in out:
        tail = "\n".join(out.strip().splitlines()[-15:])
        raise RuntimeError(f"ccx failed (exit {p.returncode}):\n{tail}")
    return workdir / f"{name}.dat"


_STAT = re.compile(r"statistics for slave set \S+, master set \S+ and time\s+([0-9.Ee+-]+)"
                   r"\s+total surface force \(fx,fy,fz\)[^\n]*\n\s*([0-9.Ee+-]+)")


def contact_force(dat: Path) -> tuple[np.ndarray, np.ndarray]:
    """(time [s], magnitude of the total contact force along the chain axis [N]) per
    increment, from a ccx ``.dat`` file with ``*CONTACT PRINT, SLAVE=, MASTER=`` ``CF``
    (its "statistics for slave set ..." blocks; the force on the slave surface)."""
    text = Path(dat).read_text()
    rows = [(float(t), abs(float(fx))) for t, fx in _STAT.findall(text)]
    if not rows:
        raise RuntimeError(f"no contact statistics in {dat}")
    t, f = np.array(rows).T
    return t, f
