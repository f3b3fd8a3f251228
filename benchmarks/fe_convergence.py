"""Convergence and cost of the elastodynamic FE solver (granular.fe_dynamics).

Writes benchmarks/fe_convergence.md (or ``--out``): measured numbers only.

Sections (``--sections``, default all):

* ``hertz``: two aluminium spheres (axisymmetric, R = 9.525 mm) at 1 m/s against Hertz,
  for four contact element sizes, and the step (safety 0.8 / 0.4 / 0.2) at one mesh;
* ``squeeze``: a solid cylinder squeezed between two rigid flats of 20 times its mass
  at 0.5 m/s against the quasi-static one-degree-of-freedom model with the static FE
  calibration (``granular.mechanics.cylinders.compress``), three contact sizes;
* ``pair``: two free solid cylinders at 0.5 m/s against the point-mass pair (a
  measured difference: free identical bodies have no quasi-static limit);
* ``cost``: the kernel's wall time per step and element by kinematics and switch;
* ``tube``: two R/t = 20 tubes (the Chapter 4.1 section) colliding at 0.5 m/s: raw
  peak force, its time, how often the contact opens, and the same for the force
  low-passed at 20 kHz, for several meshes, against the point-mass model with the
  static calibration.

Run from the worktree: ``PYTHONPATH=src python benchmarks/fe_convergence.py``.
One process, one core (numba, no threads); the machine's load is printed with the
table (wall times are inflated by other jobs on a shared host).
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator
from scipy.signal import butter, sosfiltfilt

# the moving module (granular.core -> granular.base) is imported in one place
from granular.base.materials import Material
from granular.fe_dynamics import Body, Chain, Flat, Options, half_section, run
from granular.fe_dynamics.analytic import hertz_impact
from granular.mechanics.cylinders import compress, tube

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
R = 0.01905 / 2
L = 0.01905
OUT = Path(__file__).with_suffix(".md")


def _row(cells) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def hertz_section() -> list[str]:
    lines = ["## Sphere pair against Hertz (axisymmetric, Al 6061, R = 9.525 mm, 1 m/s)", "",
             _row(["h_contact [um]", "grading", "safety", "elements", "dt [ns]", "steps",
                   "F_max err", "t_c err", "t(F_max) err", "energy err", "wall [s]",
                   "ns/(el step)"]),
             _row(["---"] * 12)]
    o = Options(kinematics="axisymmetric", wall=False)
    cases = [(2e-4, 0.4, 0.8), (1e-4, 0.4, 0.8), (5e-5, 0.3, 0.8), (2.5e-5, 0.25, 0.8),
             (1e-4, 0.4, 0.4), (1e-4, 0.4, 0.2)]
    for h, g, sf in cases:
        m = half_section((R,), 0.0, h_contact=h, grading=g)
        ch = Chain.build([Body(m, (AL,), velocity=1.0), Body(m, (AL,))],
                         Options(**{**o.__dict__, "safety": sf}))
        M = ch.body_mass(0)
        hz = hertz_impact(M, M, R, R, AL, AL, 1.0)
        r = run(ch, 1.3 * hz.duration, n_records=4000, stop_when_separated=True)
        F = r.interface_force[:, 0]
        on = np.nonzero(F > 0)[0]
        tc = r.t[on[-1]] - r.t[on[0]]
        lines.append(_row([f"{h * 1e6:.0f}", g, sf, ch.n_elements, f"{r.dt * 1e9:.3f}",
                           r.steps, f"{r.peak_interface[0] / hz.force - 1:+.2e}",
                           f"{tc / hz.duration - 1:+.2e}",
                           f"{r.t_peak_interface[0] / (hz.duration / 2) - 1:+.2e}",
                           f"{r.energy_error:.1e}", f"{r.wall_time:.1f}",
                           f"{r.ns_per_element_step:.0f}"]))
        print(lines[-1], flush=True)
    lines += ["", f"Hertz: F_max = {hz.force:.2f} N, t_c = {hz.duration * 1e6:.2f} us, "
                  f"contact radius {hz.half_width * 1e6:.0f} um. t_c is measured between "
                  "the first and last record with a positive force (records every "
                  "t_c/3000).", ""]
    return lines


def _calibration(section, w_max: float) -> PchipInterpolator:
    cur = compress(section, np.geomspace(1e-9, w_max, 40), nonlinear=True, stresses=False,
                   grading=0.3)
    return PchipInterpolator(np.r_[0.0, cur.w], np.r_[0.0, cur.force])


def squeeze_section() -> list[str]:
    V, ratio = 0.5, 20.0
    Fw = _calibration(tube(AL, 2 * R, L, 1.0), 3e-5)
    lines = ["## Solid cylinder squeezed between two flats of 20 cylinder masses, 0.5 m/s",
             "", "DEM: the flat's mass on the static calibration F(w) (one degree of "
             "freedom, the cylinder's centre at rest by symmetry).", "",
             _row(["h_contact [um]", "elements", "dt [ns]", "F_max FE [N]", "F_max DEM [N]",
                   "err", "t(F_max) err", "energy err", "wall [s]"]),
             _row(["---"] * 9)]
    o = Options(kinematics="plane_strain", length=L)
    for h, g in ((2e-4, 0.4), (1e-4, 0.35), (5e-5, 0.3)):
        m = half_section((R,), 0.0, h_contact=h, grading=g)
        M = ratio * Chain.build([Body(m, (AL,))], o).body_mass(0)
        ch = Chain.build([Body(m, (AL,))], o, flat=Flat(M, V), right_flat=Flat(M, -V))
        sol = solve_ivp(lambda t, y, M=M: [y[1], -Fw(max(y[0], 0.0)) / M], (0, 1.0), [0.0, V],
                        method="DOP853", rtol=1e-10, atol=1e-16, dense_output=True,
                        events=[lambda t, y: y[0] if t > 1e-7 else 1.0])
        te = sol.t_events[0][0]
        tt = np.linspace(0, te, 20001)
        F = Fw(np.maximum(sol.sol(tt)[0], 0.0))
        r = run(ch, 1.2 * te, n_records=3000, stop_when_separated=True)
        lines.append(_row([f"{h * 1e6:.0f}", ch.n_elements, f"{r.dt * 1e9:.3f}",
                           f"{r.peak_wall[0]:.1f}", f"{F.max():.1f}",
                           f"{r.peak_wall[0] / F.max() - 1:+.2e}",
                           f"{r.t_peak_wall[0] / tt[np.argmax(F)] - 1:+.2e}",
                           f"{r.energy_error:.1e}", f"{r.wall_time:.1f}"]))
        print(lines[-1], flush=True)
    return lines + [""]


def _point_mass_pair(law, mc: float, V: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Two point masses ``mc`` [kg] meeting at ``V`` [m/s] through ``law`` (force [N]
    of the approach [m]): DOP853 at rtol 1e-10 to their separation. Returns the contact
    time [s], 20001 times over it [s] and the force at those times [N]."""

    def rhs(t, y):
        d = y[0] - y[1]
        F = law(d) if d > 0 else 0.0
        return [y[2], y[3], -F / mc, F / mc]

    sol = solve_ivp(rhs, (0, 1.0), [0, 0, V, 0], method="DOP853", rtol=1e-10,
                    atol=1e-16, dense_output=True,
                    events=[lambda t, y: (y[0] - y[1]) if t > 1e-7 else 1.0])
    te = sol.t_events[0][0]
    tt = np.linspace(0, te, 20001)
    Y = sol.sol(tt)
    return te, tt, law(np.maximum(Y[0] - Y[1], 0.0))


def _openings(t: np.ndarray, F: np.ndarray, t_max: float) -> int:
    """Times the contact opens (force back to zero) after first touch, before t_max."""
    sel = t <= t_max
    on = F[sel] > 0
    return int(np.sum(on[:-1] & ~on[1:]))


def tube_section(V: float = 0.5, cases=((2e-4, 0.4, 2, True), (1e-4, 0.35, 2, True),
                                         (5e-5, 0.3, 2, True), (1e-4, 0.35, 3, True))
                 ) -> list[str]:
    sec = tube(AL, 2 * R, L, 20.0)
    Fw = _calibration(sec, 3e-4 * max(1.0, 0.5 * V))
    lines = [f"## Two R/t = 20 tubes colliding at {V:g} m/s (Al 6061, 2R = l = 19.05 mm)",
             "",
             "DEM: two point masses (the tubes' FE masses) on the static calibration in the "
             "link reading. Raw: the force at every step; LP: the recorded force "
             "low-passed at 20 kHz (4th-order Butterworth, forward-backward).", "",
             _row(["h_contact [um]", "n_through", "large def.", "elements", "dt [ns]",
                   "raw F_max [N]",
                   "t(raw F_max) [us]", "openings < 250 us", "LP F_max [N]",
                   "t(LP F_max) [us]", "DEM F_max [N]", "t DEM [us]", "energy err",
                   "wall [s]"]),
             _row(["---"] * 14)]
    for h, g, nt, large in cases:
        o = Options(kinematics="plane_strain", length=L, wall=False,
                    large_deformation=large)
        m = half_section((R,), sec.r_void, h_contact=h, grading=g, n_through=nt)
        ch = Chain.build([Body(m, (AL,), velocity=V), Body(m, (AL,))], o)
        law = PchipInterpolator(Fw.x * 2.0, Fw(Fw.x))
        te, tt, Fd = _point_mass_pair(law, ch.body_mass(0), V)
        r = run(ch, 1.3 * te, n_records=20000)
        F = r.interface_force[:, 0]
        fs = 1.0 / (r.t[1] - r.t[0])
        lp = sosfiltfilt(butter(4, 20e3, fs=fs, output="sos"), F)
        lines.append(_row([f"{h * 1e6:.0f}", nt, large, ch.n_elements, f"{r.dt * 1e9:.3f}",
                           f"{r.peak_interface[0]:.2f}",
                           f"{r.t_peak_interface[0] * 1e6:.2f}", _openings(r.t, F, 250e-6),
                           f"{lp.max():.3f}", f"{r.t[np.argmax(lp)] * 1e6:.1f}",
                           f"{Fd.max():.3f}", f"{tt[np.argmax(Fd)] * 1e6:.1f}",
                           f"{r.energy_error:.1e}", f"{r.wall_time:.1f}"]))
        print(lines[-1], flush=True)
    return lines + [""]


def pair_section() -> list[str]:
    """Free identical solid cylinders: no quasi-static limit, a measured difference."""
    V = 0.5
    Fw = _calibration(tube(AL, 2 * R, L, 1.0), 3e-5)
    law = PchipInterpolator(Fw.x * 2.0, Fw(Fw.x))
    lines = ["## Two free solid cylinders colliding at 0.5 m/s against the point-mass pair",
             "", "DEM: two point masses on the static calibration in the link reading. "
             "Not a tolerance: the contact time and the cylinders' own modes scale alike "
             "(sqrt(m/k)) at any speed, so the difference is physics the point masses "
             "lack.", "",
             _row(["h_contact [um]", "elements", "F_max FE [N]", "F_max DEM [N]", "err",
                   "t(F_max) err", "t_c FE [us]", "t_c DEM [us]", "energy err"]),
             _row(["---"] * 9)]
    o = Options(kinematics="plane_strain", length=L, wall=False)
    for h, g in ((1e-4, 0.35), (5e-5, 0.3)):
        m = half_section((R,), 0.0, h_contact=h, grading=g)
        ch = Chain.build([Body(m, (AL,), velocity=V), Body(m, (AL,))], o)
        te, tt, Fd = _point_mass_pair(law, ch.body_mass(0), V)
        r = run(ch, 1.5 * te, n_records=3000, stop_when_separated=True)
        F = r.interface_force[:, 0]
        on = np.nonzero(F > 0)[0]
        lines.append(_row([f"{h * 1e6:.0f}", ch.n_elements, f"{r.peak_interface[0]:.1f}",
                           f"{Fd.max():.1f}", f"{r.peak_interface[0] / Fd.max() - 1:+.2e}",
                           f"{r.t_peak_interface[0] / tt[np.argmax(Fd)] - 1:+.2e}",
                           f"{(r.t[on[-1]] - r.t[on[0]]) * 1e6:.2f}", f"{te * 1e6:.2f}",
                           f"{r.energy_error:.1e}"]))
        print(lines[-1], flush=True)
    return lines + [""]


def cost_section() -> list[str]:
    """Wall time per step and element of the kernel, by kinematics and switch."""
    lines = ["## Cost per step and element (one core)", "",
             "A cylinder (or sphere) on a wall, 1 m/s, 20 000 steps after a warm-up run; "
             "the median of three.", "",
             _row(["kinematics", "large deformation", "bulk viscosity", "elements",
                   "ns/(el step)"]), _row(["---"] * 5)]
    m = half_section((R,), 0.0, h_contact=2e-4, grading=0.4)
    for kin, large, bv in (("plane_strain", True, False), ("plane_strain", False, False),
                           ("plane_strain", True, True), ("axisymmetric", True, False)):
        ch = Chain.build([Body(m, (AL,), velocity=1.0)],
                         Options(kinematics=kin, large_deformation=large, length=L,
                                 bulk_viscosity=bv))
        t_end = 20000 * ch.dt
        run(ch, 100 * ch.dt, check=False)
        ns = sorted(run(ch, t_end, check=False).ns_per_element_step for _ in range(3))[1]
        lines.append(_row([kin, large, bv, ch.n_elements, f"{ns:.0f}"]))
        print(lines[-1], flush=True)
    return lines + [""]


def tube_slow_section() -> list[str]:
    """The slowest case: 0.1 m/s, contact half-width about 2 um (not resolved)."""
    return tube_section(0.1, ((1e-4, 0.35, 2, True), (5e-5, 0.3, 2, True)))


def tube_fast_section() -> list[str]:
    """10 m/s (App. K): large rotations against small-strain kinematics."""
    return tube_section(10.0, ((1e-4, 0.35, 2, True), (1e-4, 0.35, 2, False)))


SECTIONS = {"hertz": hertz_section, "squeeze": squeeze_section, "tube": tube_section,
            "pair": pair_section, "cost": cost_section, "tube_slow": tube_slow_section,
            "tube_fast": tube_fast_section}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sections", nargs="*", default=list(SECTIONS), choices=list(SECTIONS))
    ap.add_argument("--out", type=Path, default=OUT, help="markdown file to write")
    args = ap.parse_args()
    out = ["# fe_dynamics: convergence and cost (measured)", "",
           f"Host: {os.cpu_count()} cores, load average at start "
           f"{os.getloadavg()[0]:.1f} (shared; wall times include other jobs). "
           f"Written by benchmarks/fe_convergence.py on {time.strftime('%Y-%m-%d')}.", ""]
    for name in args.sections:
        t0 = time.perf_counter()
        out += SECTIONS[name]()
        out.append(f"(section {name}: {time.perf_counter() - t0:.0f} s)")
        out.append("")
    args.out.write_text("\n".join(out) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
