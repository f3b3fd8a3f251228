"""The fast paths of granular.mechanics against the reference ones they replace.

* the compiled St. Venant-Kirchhoff assembly (``fem._nl_assemble``) against the einsum
  form (``fem._nl_assemble_reference``);
* the supernodal Cholesky (``mechanics._cholesky``) against SuperLU, with held DOFs and
  with the Schur complement of the contact candidates;
* the stresses' gradients and the mesh refinement against scikit-fem (bit for bit);
* the whole large-rotation and small-strain solves against the algorithm as it was
  written with SuperLU and the einsum assembly (``_reference_nonlinear`` below), on a
  small mesh.

The tolerances are set by the conditioning of the graded meshes: two exact solvers of
one tangent agree to about 1e-12 relative in the displacements; the nodal contact
forces of the large-rotation model carry a round-off floor near 1e-9 of the reactions
(the Newton residual is read there), so forces and peak pressures are compared at 1e-8.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import cholesky, solve_triangular
from scipy.optimize import nnls
from scipy.sparse.linalg import splu

from granular.base.materials import Material
from granular.mechanics import _cholesky, fem
from granular.mechanics import cylinders as cyl
from granular.mechanics import mesh as M

AL = Material("al6061", 68.9e9, 2700.0, 0.33)
STEEL = Material("steel", 200e9, 7800.0, 0.3)
NYLON = Material("nylon", 3.55e9, 1105.0, 0.42)
R = 0.01905 / 2


@pytest.fixture(scope="module")
def ring():
    m = M.quarter_mesh((R,), r_void=R - R / 8, h_min=2e-7, grading=0.3, n_through=2)
    return fem.build_model(m, [AL], x_contact=2e-3)


@pytest.fixture(scope="module")
def core_shell():
    m = M.quarter_mesh((R / 2, R), h_min=2e-7, grading=0.3, n_through=2)
    return fem.build_model(m, [STEEL, NYLON], x_contact=2e-3)


# ----------------------------------------------------------------------------- assembly
@pytest.mark.parametrize("scale", [1e-12, 1e-7, 1e-4])
def test_compiled_assembly_equals_the_einsum_form(ring, scale):
    u = scale * np.random.default_rng(3).standard_normal(ring.n_dofs)
    K0, r0 = fem._nl_assemble_reference(ring, u)
    K1, r1 = fem._nl_assemble(ring, u)
    # measured: 2e-16 of the largest entry (summation order only)
    assert abs(K1 - K0).max() < 1e-14 * abs(K0).max()
    assert np.abs(r1 - r0).max() < 1e-14 * np.abs(r0).max()
    assert abs(K1 - K1.T).max() == 0.0  # exactly symmetric: the upper triangle mirrored


def test_small_strain_stiffness_is_the_tangent_at_zero(ring):
    K = fem._small_strain_stiffness(ring)
    K0 = fem._stiffness(ring)  # scikit-fem's bilinear form
    assert abs(K - K0).max() < 1e-14 * abs(K0).max()  # measured: 2.7e-16


# ----------------------------------------------------------------------------- Cholesky
def _tangent(model, scale=1e-11):
    u = scale * np.random.default_rng(5).standard_normal(model.n_dofs)
    return fem._nl_assemble(model, u)[0]


def test_cholesky_with_held_dofs_solves_the_reduced_system(ring):
    K = _tangent(ring)
    presc = ring.cand[:7]
    unknown = np.setdiff1d(ring.free, presc)
    A = K[unknown][:, unknown].tocsc()
    b = np.random.default_rng(7).standard_normal(unknown.size)
    x_ref = splu(A).solve(b)
    x = fem._Held(ring, presc).factor(K.data).solve(b)
    # measured: 2.7e-13 relative; residual at round-off
    assert np.abs(x - x_ref).max() < 1e-10 * np.abs(x_ref).max()
    assert np.abs(A @ x - b).max() < 1e-10 * np.abs(b).max()


def test_cholesky_multiple_right_hand_sides(core_shell):
    K = fem._small_strain_stiffness(core_shell)
    A = K[core_shell.free][:, core_shell.free].tocsc()
    n = A.shape[0]
    order = np.random.default_rng(4).permutation(n)  # any order is exact, if slow
    fac = _cholesky.Symbolic(A.indptr, A.indices, order).factor(A.data)
    B = np.random.default_rng(2).standard_normal((n, 3))
    X = fac.solve(B)
    X_ref = splu(A).solve(B)
    assert np.abs(X - X_ref).max() < 1e-9 * np.abs(X_ref).max()  # measured: 1e-11
    assert np.array_equal(fac.solve(B[:, 1]), X[:, 1])  # one right-hand side alike


def test_not_positive_definite_is_reported():
    import scipy.sparse as sp

    A = sp.csc_matrix(np.array([[1.0, 2.0], [2.0, 1.0]]))
    sym = _cholesky.Symbolic(A.indptr, A.indices, np.arange(2))
    with pytest.raises(_cholesky.NotPositiveDefinite):
        sym.factor(A.data)


def test_condensed_compliance_equals_one_solve_per_candidate(core_shell):
    cond = fem._condensed(core_shell, factor=True)
    f = core_shell.free
    pos = np.searchsorted(f, core_shell.cand)
    lu = splu(cond.K[f][:, f].tocsc())
    B = np.zeros((f.size, pos.size))
    B[pos, np.arange(pos.size)] = 1.0
    C = lu.solve(B)[pos]
    C_fast = cond.L @ cond.L.T
    # measured: 8e-14 of the largest entry
    assert np.abs(C_fast - 0.5 * (C + C.T)).max() < 1e-9 * np.abs(C).max()


# ----------------------------------------------------------------------------- bit for bit
def test_gradients_are_skfem_interpolation_bit_for_bit(ring):
    u = 1e-6 * np.random.default_rng(11).standard_normal(ring.n_dofs)
    assert np.array_equal(fem._grad(ring, u), ring.basis.interpolate(u).grad)


@pytest.mark.parametrize("radii,r_void,grading", [((R,), R - R / 5.77, 0.2),
                                                   ((R / 2, R), 0.0, 0.3)])
def test_refinement_equals_scikit_fem_bit_for_bit(radii, r_void, grading, monkeypatch):
    fast = M.quarter_mesh(radii, r_void, h_min=1e-6, grading=grading, n_through=2)
    monkeypatch.setattr(M, "_refine", M._refine_reference)
    ref = M.quarter_mesh(radii, r_void, h_min=1e-6, grading=grading, n_through=2)
    assert np.array_equal(fast.p, ref.p)
    assert np.array_equal(fast.t, ref.t) and fast.t.dtype == ref.t.dtype
    assert np.array_equal(fast.layer, ref.layer)


# ----------------------------------------------------------------------------- whole solves
def _reference_nonlinear(model, w, rtol=1e-7, max_newton=40):
    """The large-rotation solve with SuperLU and the einsum assembly (the algorithm of
    fem.solve_nonlinear, its linear algebra as first written)."""
    basis = model.basis
    lin = _reference_linear(model, w)
    u = np.zeros(basis.N)
    R_ = model.mesh.r_out
    y0 = basis.doflocs[1, model.cand]
    forces, p0s = [], []
    for i, wi in enumerate(w):
        active = model.cand_x < lin[1][i]
        for _sweep in range(50):
            presc = model.cand[active]
            unknown = np.setdiff1d(model.free, presc)
            target = model.gap0[active] - wi
            lu, last = None, np.inf
            for it in range(max_newton):
                K, r = fem._nl_assemble_reference(model, u)
                dp = target - u[presc]
                res = np.linalg.norm(r[unknown])
                if it > 0 and res < rtol * max(np.linalg.norm(r[presc]), 1e-300) \
                        and not dp.any():
                    break
                Ku = K[unknown]
                rhs = -r[unknown] - Ku[:, presc] @ dp
                if lu is None or res > 0.1 * last:
                    lu = splu(Ku[:, unknown].tocsc())
                last = res
                du = lu.solve(rhs)
                u[unknown] += du
                u[presc] = target
                if it > 0 and np.abs(du).max() < 1e-10 * wi:
                    _, r = fem._nl_assemble_reference(model, u)
                    break
            p = np.zeros(model.cand.size)
            p[active] = -r[presc]
            gap = (R_ - wi) - (y0 + u[model.cand])
            pen = (~active) & (gap < -1e-9 * wi)
            pull = active & (p < 0)
            if not pen.any() and not pull.any():
                break
            active = (active & ~pull) | pen
        force, _, p0 = fem._contact_summary(model, np.maximum(p, 0.0))
        forces.append(force)
        p0s.append(p0)
    return np.array(forces), np.array(p0s)


def _reference_linear(model, w):
    """Small strain by one SuperLU solve per candidate (as first written)."""
    K = fem._stiffness(model)
    f = model.free
    lu = splu(K[f][:, f].tocsc())
    pos = np.searchsorted(f, model.cand)
    B = np.zeros((f.size, model.cand.size))
    B[pos, np.arange(model.cand.size)] = 1.0
    C = lu.solve(B)[pos]
    L = cholesky(0.5 * (C + C.T), lower=True)
    out = [fem._contact_summary(model, nnls(L.T, solve_triangular(L, wi - model.gap0,
                                                                  lower=True),
                                            maxiter=50 * model.cand.size)[0])
           for wi in w]
    return np.array([o[0] for o in out]), np.array([o[1] for o in out])


def test_large_rotation_solve_equals_the_reference_path(ring):
    w = np.array([2e-6, 1e-5, 3e-5])
    fast = fem.solve_nonlinear(ring, w, stresses=False)
    force, p0 = _reference_nonlinear(ring, w)
    # measured on this mesh: force 7e-13, peak pressure 1.9e-11
    assert np.allclose(fast.force, force, rtol=1e-8, atol=0.0)
    assert np.allclose(fast.p0, p0, rtol=1e-8, atol=0.0)


def test_small_strain_solve_equals_the_reference_path(core_shell):
    w = np.geomspace(1e-7, 2e-5, 6)
    fast = fem.solve_linear(core_shell, w, stresses=False, method="condensed")
    force, half = _reference_linear(core_shell, w)
    assert np.allclose(fast.force, force, rtol=1e-9, atol=0.0)  # measured: 3.5e-13
    assert np.array_equal(fast.half_width, half)


def test_compress_reuses_its_model_without_changing_a_number():
    sec = cyl.tube(AL, 2 * R, 2 * R, 10.0)
    w = np.array([5e-6, 2e-5])
    a = cyl.compress(sec, w, stresses=False, grading=0.3, n_through=2)
    b = cyl.compress(sec, w, stresses=False, grading=0.3, n_through=2)  # from the cache
    assert np.array_equal(a.force, b.force) and np.array_equal(a.p0, b.p0)
    # another material on the same geometry is another model
    c = cyl.compress(cyl.tube(STEEL, 2 * R, 2 * R, 10.0), w, stresses=False, grading=0.3,
                     n_through=2)
    assert np.allclose(c.force / a.force, STEEL.E / (1 - STEEL.nu**2)
                       / (AL.E / (1 - AL.nu**2)), rtol=0.05)
