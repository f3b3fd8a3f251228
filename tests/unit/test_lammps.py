"""LAMMPS as an independent engine (optional: skipped with the reason where LAMMPS is
absent; .ci/run installs "lammps[mpi]").

The same Hertz chain (20 steel spheres of 20 mm, identical striker at 0.3 m/s, rigid
wall; damping and tangential forces off) in LAMMPS and in this solver, peak contact
forces and their times at every contact, the same peak extraction applied to both
(:func:`granular.numerics.lammps_chain.hermite_peaks`):

* at equal step both are velocity Verlet on the same equations: within 1e-8 (measured
  2.7e-10 in force, 1.9e-10 in time: LAMMPS integrates absolute positions, ~0.4 m,
  whose round-off against 1e-5 m displacements is ~1e-11 per step);
* this solver at its default step (in-kernel peaks) against LAMMPS at a 50 times
  smaller step: within 1e-6 (measured 5.7e-7 in force, 2.8e-7 in time).

The measured worst cases and the timing at equal step go to
test-artifacts/lammps_crosscheck.txt.
"""

from __future__ import annotations

import numpy as np
import pytest

from granular.base.materials import load_materials
from granular.core.settings import Numerics, Record
from granular.numerics import lammps_chain as L
from granular.numerics.integrate import run
from granular.scene.chains import sphere_chain
from tests.pipeline.conftest import ARTIFACTS

REASON = L.unavailable()
pytestmark = pytest.mark.skipif(REASON is not None, reason=f"LAMMPS cross-check: {REASON}")

R = 0.01
T = 0.9e-3


@pytest.fixture(scope="module")
def chain():
    s = sphere_chain(load_materials()["steel_t2"], 20, R, 0.3, wall=True)
    links = list(range(s.n_links))
    default = run(s, T, Record(links=tuple(links), bodies=(), fields=()))
    return s, links, default


def _worst(a: np.ndarray, b: np.ndarray) -> tuple[float, int]:
    e = np.abs(a / b - 1.0)
    return float(e.max()), int(np.argmax(e))


def test_lammps_agrees_at_equal_step(chain):
    s, links, default = chain
    r = run(s, T, Record(links=tuple(links), bodies=None,
                         fields=("displacement", "velocity")), Numerics(dt=default.dt))
    lm = L.lammps_chain(s, R, r.dt, r.nsteps)
    assert lm["kn_wall"] == pytest.approx(2.0 * lm["kn_pair"], rel=1e-14)  # rigid wall
    F1, t1 = L.hermite_peaks(r.time, r.displacement, r.velocity, s, links)
    F2, t2 = L.hermite_peaks(lm["t"], lm["u"], lm["v"], s, links)
    eF, kF = _worst(F2, F1)
    et, kt = _worst(t2, t1)
    # timing side by side at equal step and step count (one core; kernel alone here,
    # LAMMPS one `run` command; particle-steps per second)
    lt = L.lammps_chain(s, R, r.dt, r.nsteps, sample=False)
    rec = Record(links=(10,), bodies=(), fields=())
    ours = min(run(s, T, rec, Numerics(dt=default.dt)).wall_time for _ in range(5))
    ps = (s.n_bodies - 1) * r.nsteps
    ARTIFACTS.mkdir(exist_ok=True)
    (ARTIFACTS / "lammps_crosscheck.txt").write_text(
        f"equal step dt = {r.dt:.4e} s, {r.nsteps} steps: worst peak force {eF:.2e} "
        f"(contact {kF}), worst peak time {et:.2e} (contact {kt})\n"
        f"timing at equal step: LAMMPS {lt['cpu']:.4f} s CPU ({ps / lt['cpu']:.3g} "
        f"particle-steps/s), this kernel {ours:.4f} s ({ps / ours:.3g}); ratio "
        f"{lt['cpu'] / ours:.1f}\n")
    assert eF <= 1e-8 and et <= 1e-8, (eF, kF, et, kt)


def test_default_step_against_lammps_at_a_50_times_smaller_step(chain):
    s, links, default = chain
    lm = L.lammps_chain(s, R, default.dt / 50, default.nsteps * 50, sample_every=50)
    F2, t2 = L.hermite_peaks(lm["t"], lm["u"], lm["v"], s, links)
    eF, kF = _worst(default.peak_force, F2)
    et, kt = _worst(default.peak_force_time, t2)
    with open(ARTIFACTS / "lammps_crosscheck.txt", "a") as fh:
        fh.write(f"default step {default.dt:.4e} s against LAMMPS at dt/50: worst peak "
                 f"force {eF:.2e} (contact {kF}), worst peak time {et:.2e} (contact {kt})\n")
    assert eF <= 1e-6 and et <= 1e-6, (eF, kF, et, kt)
