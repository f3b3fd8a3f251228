"""Contact laws of the chains' cylinders from plane-strain mechanics (target
``contact_laws``): hollow tubes (Zhang Ch. 4.1, Fig. 28; Ch. 5 thickness mismatch),
core-shell and sandwich cylinders (Ch. 2, Eqs. 26-27, Fig. 54).

Each family is one dataset, dims ``(geometry, point)``: the force of one cylinder
compressed between two rigid flats against ``w``, its half diametral compression, from
:func:`granular.mechanics.cylinders.compress`, with the approaches of the three
readings (set-up platen-to-platen ``4w``, chain link ``2w``, cylinder on a wall ``w``;
see :mod:`granular.mechanics.cylinders`) and the power laws fitted on them.

* Tubes: the flat displacement is sampled uniformly over the text's fitting range of
  the set-up, ``D = 0 ... setup_range`` (0.30 mm, sec. 4.1.1.2), and ``F = k D^n`` is
  fitted by least squares of ln F on ln D (``n``, ``k_setup``) and of F itself
  (``n_force_fit``). The link and wall coefficients follow as ``2^n`` and ``4^n`` times
  ``k_setup``.
* Tubes in a box (a tube block with ``box: {inner, guide}``): the text's set-up, the
  two tubes inside a box of inner width ``inner`` (19.10 mm, sec. 4.1.1.1): rigid
  frictionless side walls at ``(inner - a)/2`` from each side
  (:mod:`granular.mechanics.box`). The curve and its fits are the boxed ones (a chain
  reads them as any calibration); beside them the free curve on the same mesh, the
  walls' force, the side point's bulge, and the set-up displacement at which the
  box's walls and the chain's guide (``guide``, 19.50 mm) are first touched.
* Composites: the force range of the Chapter 2 chains (``force_range``), sampled
  log-uniformly, and the effective modulus that Palmgren's law (Eq. 17, exponent
  10/9) needs to match the mechanics over ``fit_range`` (least squares of ln F with
  the exponent held), beside Eq. 18 with the weights of Eq. 26/27.

Every study function takes ``(cfg, materials=None)``; ``materials`` (name -> Material)
is the table the material names resolve in (None: config/materials.yaml).
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

from granular.base.errors import SceneError
from granular.base.materials import Material, load_materials
from granular.base.version import __version__
from granular.io.dataset import git_commit
from granular.io.progress import progress
from granular.physics import composite as C
from granular.studies.common import join_chunks

# the mechanics (scipy, the FE) are imported by the functions that run a study: the
# workflow imports this module for check_config on every parse (each snakemake call)
if TYPE_CHECKING:
    from granular.mechanics import box as mbox
    from granular.mechanics import cylinders as cyl

__all__ = ["tubes", "merge_tubes", "composites", "mesh_study", "KINDS"]

KINDS = ("tube", "core_shell", "sandwich")
N_PALMGREN = 10.0 / 9.0


def _material(name: str, table: dict[str, Material], key: str) -> Material:
    try:
        return table[name]
    except KeyError:
        raise SceneError(key, f"unknown material {name!r}; see config/materials.yaml"
                         ) from None


def _mesh(cfg: dict) -> dict:
    m = cfg.get("mesh", {})
    return {"grading": float(m.get("grading", 0.15)),
            "n_through": int(m.get("n_through", 3))}


def _attrs(name: str, curves: list[cyl.Curve], t0: float, cfg: dict) -> dict:
    return {
        "title": f"granular contact laws: {name}",
        "source": f"granular-chains {__version__}",
        "granular_version": __version__,
        "git_commit": git_commit(),
        "model": "plane-strain P2 finite elements, one cylinder between two rigid "
                 "frictionless flats (quarter section), granular.mechanics",
        "geometric_nonlinearity": int(any(c.nonlinear for c in curves)),
        "elements_max": max(c.mesh_info["elements"] for c in curves),
        "grading": _mesh(cfg)["grading"],
        "n_through": _mesh(cfg)["n_through"],
        "wall_time": time.perf_counter() - t0,
        "readings": "approach = reading * w: setup 4, link 2, wall 1 (w: half diametral "
                    "compression of one cylinder)",
        "references": "W. Zhang, Stress Wave Propagation and Tunability in 1D Granular "
                      "Systems (PhD dissertation, dir. J. Xu)",
        "Conventions": "CF-1.10",
    }


def _curve_vars(curves: list[cyl.Curve]) -> dict:
    def stack(f):
        return np.array([f(c) for c in curves])

    dims = ("geometry", "point")
    return {
        "w": (dims, stack(lambda c: c.w), {"units": "m", "long_name":
                                           "half diametral compression of one cylinder"}),
        "force": (dims, stack(lambda c: c.force), {"units": "N", "long_name":
                                                   "contact force"}),
        "half_width": (dims, stack(lambda c: c.half_width),
                       {"units": "m", "long_name": "contact half-width"}),
        "vm_max": (dims, stack(lambda c: c.vm_max),
                   {"units": "Pa", "long_name": "largest von Mises stress"}),
        "p0": (dims, stack(lambda c: c.p0),
               {"units": "Pa", "long_name": "peak contact pressure (nodal estimate)"}),
        "elements": (("geometry",), stack(lambda c: c.mesh_info["elements"]),
                     {"units": "1", "long_name": "finite elements"}),
    }


# ----------------------------------------------------------------------------- tubes
def _tube_sweep(cfg: dict, materials: dict[str, Material] | None, key: str):
    """Material, outer diameter, length, R/t list and the set-up displacements D with
    their flat displacements ``w = D / 4`` of a tube block (tubes, mesh study); D is
    None for a block sampled over a force range (``force_range``)."""
    from granular.mechanics import cylinders as cyl
    mat = _material(cfg["material"], materials or load_materials(), key)
    npts = int(cfg["points"])
    D = (None if "force_range" in cfg
         else float(cfg["setup_range"]) * np.arange(1, npts + 1) / npts)
    rts = [float(x) for x in cfg["r_over_t"]]
    if "chunks" in cfg:  # one job's share of the family (merge_tubes joins them)
        k, n = int(cfg.get("chunk", 0)), int(cfg["chunks"])
        if not 0 <= k < n or n > len(rts):
            raise SceneError("contact_laws.chunks", f"chunk {k} of {n} must be in "
                                                    f"[0, {n - 1}], at most {len(rts)} "
                                                    f"(the family's R/t values)")
        rts = [rt for i, rt in enumerate(rts) if _share(i, n) == k]
    return (mat, float(cfg["a"]), float(cfg["length"]), rts, D,
            None if D is None else D / cyl.SETUP)


def _share(i: int, n: int) -> int:
    """The chunk of a family's ``i``-th R/t among ``n``: back and forth (0, 1, ..., n-1,
    n-1, ..., 0, 0, ...), since a family lists its R/t ascending and a thin tube's
    solve costs several times a thick one's."""
    j = i % (2 * n)
    return j if j < n else 2 * n - 1 - j


def _tube_curves(cfg: dict, mat: Material, a: float, length: float, rts: list[float],
                 w: np.ndarray | None, nonlinear: bool) -> list[cyl.Curve]:
    """One FE curve per R/t: at the flat displacements ``w``, or (``force_range`` in
    ``cfg``) at displacements log-uniform between those of the range's end forces --
    the sampling a chain needs whose forces span decades (Chapter 5: 0.01-2000 N)."""
    from granular.mechanics import cylinders as cyl
    out = []
    for rt in progress(rts, f"tubes {cfg['material']}"):
        sec = cyl.tube(mat, a, length, rt)
        if w is None:
            f_lo, f_hi = (float(f) for f in cfg["force_range"])
            out.append(cyl.compress_over_forces(sec, (f_lo, f_hi), int(cfg["points"]),
                                                nonlinear=nonlinear, **_mesh(cfg)))
        else:
            out.append(cyl.compress(sec, w, nonlinear=nonlinear, **_mesh(cfg)))
    return out


def tubes(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Hollow cylinders over R/t: F(D) and the power law ``F = k D^n`` (Fig. 28)."""
    from granular.mechanics import box as mbox
    from granular.mechanics import cylinders as cyl
    t0 = time.perf_counter()
    mat, a, length, rts, D, w = _tube_sweep(cfg, materials, "contact_laws.material")
    npts = int(cfg["points"])
    nonlinear = bool(cfg.get("nonlinear", True))
    Y = float(cfg["yield_stress"])
    boxed = None
    if "box" in cfg:
        boxed = _boxed_curves(cfg, mat, a, length, rts, w, nonlinear)
        curves = [b.boxed for b in boxed]
    else:
        curves = _tube_curves(cfg, mat, a, length, rts, w, nonlinear)
    Ds = [cyl.SETUP * c.w for c in curves]  # each curve's own set-up displacements
    # the small-strain model beside it, to show what the wall's rotations change
    if boxed is not None:  # the boxed small-strain model on the same mesh
        small = [cyl.fit_power(Dc, mbox.compress_boxed(
            c.section, c.w, b.clearance, nonlinear=False, stresses=False,
            **_mesh(cfg)).boxed.force)[1] if nonlinear else cyl.fit_power(Dc, c.force)[1]
            for b, c, Dc in zip(boxed, curves, Ds, strict=True)]
    else:
        small = [cyl.fit_power(Dc, cyl.compress(c.section, c.w, nonlinear=False,
                                                stresses=False, **_mesh(cfg)).force)[1]
                 for c, Dc in zip(curves, Ds, strict=True)] if nonlinear else [
                     cyl.fit_power(Dc, c.force)[1] for c, Dc in zip(curves, Ds, strict=True)]
    fits = [cyl.fit_power(Dc, c.force, "log") for c, Dc in zip(curves, Ds, strict=True)]
    ffits = [cyl.fit_power(Dc, c.force, "force") for c, Dc in zip(curves, Ds, strict=True)]
    n = np.array([f[1] for f in fits])
    k_setup = np.array([f[0] for f in fits])
    yield_D = np.array([Dc[np.argmax(c.vm_max > Y)] if np.any(c.vm_max > Y) else np.nan
                        for c, Dc in zip(curves, Ds, strict=True)])
    g = ("geometry",)
    ds = xr.Dataset(
        {**_curve_vars(curves),
         "n": (g, n, {"units": "1", "long_name": "exponent, fit of ln F on ln D"}),
         "k_setup": (g, k_setup, {"units": "N m-n", "long_name":
                                  "coefficient on the set-up's platen displacement D"}),
         "k_link": (g, k_setup * 2.0**n, {"units": "N m-n", "long_name":
                                          "coefficient on a link's approach (2^n k)"}),
         "k_wall": (g, k_setup * 4.0**n, {"units": "N m-n", "long_name":
                                          "coefficient on a cylinder-wall approach"}),
         "n_force_fit": (g, [f[1] for f in ffits],
                         {"units": "1", "long_name": "exponent, least squares of F"}),
         "k_setup_force_fit": (g, [f[0] for f in ffits],
                               {"units": "N m-n", "long_name":
                                "coefficient, least squares of F (set-up reading)"}),
         "n_small_strain": (g, small, {"units": "1", "long_name":
                                       "exponent of the small-strain model (log fit)"}),
         "yield_D": (g, yield_D, {"units": "m", "long_name":
                                  "first set-up displacement with von Mises > yield"}),
         "r_over_t": (g, rts, {"units": "1", "long_name": "outer radius / wall"}),
         "mass": (g, [mat.rho * c.section.area() * length for c in curves],
                  {"units": "kg", "long_name": "particle mass at the material's density"}),
         },
        coords={"geometry": [f"R/t={rt:g}" for rt in rts], "point": np.arange(npts)},
    )
    if boxed is not None:
        ds = ds.assign(_box_vars(boxed, Ds, cfg, a))
    ds.attrs.update(_attrs(f"tubes {cfg['material']}", curves, t0, cfg))
    ds.attrs.update({"material": cfg["material"], "E": mat.E, "nu": mat.nu,
                     "rho": mat.rho, "a": a, "length": length,
                     "yield_stress": Y})
    if "chunks" in cfg:
        ds.attrs.update({"chunk": int(cfg.get("chunk", 0)), "chunks": int(cfg["chunks"]),
                         "family_r_over_t": [float(x) for x in cfg["r_over_t"]]})
    if boxed is not None:
        ds.attrs.update({"box_inner": float(cfg["box"]["inner"]),
                         "box_clearance": float(boxed[0].clearance),
                         "guide_inner": float(cfg["box"].get("guide", np.nan)),
                         "model": "plane-strain P2 finite elements, one cylinder between "
                                  "two rigid frictionless flats inside rigid frictionless "
                                  "side walls (quarter section), granular.mechanics.box"})
    if D is None:
        ds.attrs.update({"force_range": [float(f) for f in cfg["force_range"]],
                         "fit": "least squares of ln F on ln D over the sampled points "
                                "(log-uniform in D between the force range's ends)"})
    else:
        ds.attrs.update({"setup_range": float(cfg["setup_range"]),
                         "fit": "least squares of ln F on ln D over D in (0, setup_range]"})
    return ds


def merge_tubes(cfg: dict, materials: dict[str, Material] | None = None, inputs=()
                ) -> xr.Dataset:
    """Join a tube family's chunk datasets (``inputs``, each a share of its R/t values,
    :func:`_share`) in the family's order; check they are whole.
    Each R/t is its own mesh and solve, so the joined dataset is the one job's."""
    t0 = time.perf_counter()
    ds, parts = join_chunks(inputs, "geometry", "r_over_t", "family_r_over_t",
                            "contact_laws.chunks", "R/t", compat="override", join="override")
    # (the coordinate's strings are rebuilt: joined, they take the first part's width)
    ds = ds.assign_coords(geometry=[f"R/t={rt:g}" for rt in ds.r_over_t.values])
    ds.attrs = {k: v for k, v in parts[0].attrs.items()
                if k not in ("chunk", "chunks", "wall_time", "elements_max")}
    ds.attrs.update({"elements_max": int(max(p.attrs["elements_max"] for p in parts)),
                     "chunk_wall_times": [float(p.attrs["wall_time"]) for p in parts],
                     "wall_time": float(sum(p.attrs["wall_time"] for p in parts))
                     + time.perf_counter() - t0})
    return ds


def _boxed_curves(cfg: dict, mat: Material, a: float, length: float, rts: list[float],
                  w: np.ndarray | None, nonlinear: bool) -> list[mbox.BoxedCurve]:
    """One boxed and one free FE curve per R/t, on one mesh each (the set-up's w)."""
    from granular.mechanics import box as mbox
    from granular.mechanics import cylinders as cyl
    if w is None:
        raise SceneError("contact_laws.box", "a boxed family samples the set-up's range "
                                             "(setup_range), not a force_range")
    box = cfg["box"]
    try:
        c = mbox.clearance_of(float(box["inner"]), a)
    except (KeyError, TypeError, ValueError) as exc:
        raise SceneError("contact_laws.box.inner", f"must be the box's inner width [m], "
                                                   f">= a = {a} m ({exc})") from None
    out = []
    for rt in progress(rts, f"tubes {cfg['material']} in the box"):
        out.append(mbox.compress_boxed(cyl.tube(mat, a, length, rt), w, c,
                                       nonlinear=nonlinear, **_mesh(cfg)))
    return out


def _box_vars(boxed: list[mbox.BoxedCurve], Ds: list[np.ndarray], cfg: dict, a: float
              ) -> dict:
    """The box's extra variables: the free curve on the same mesh and its fit, the
    walls' force, the bulge, where the box's and the guide's walls are first touched."""
    from granular.mechanics import box as mbox
    from granular.mechanics import cylinders as cyl
    guide = cfg["box"].get("guide")
    c_guide = mbox.clearance_of(float(guide), a) if guide is not None else np.nan
    dims, g = ("geometry", "point"), ("geometry",)
    fits = [cyl.fit_power(Dc, b.free.force, "log") for b, Dc in zip(boxed, Ds, strict=True)]
    return {
        "force_free": (dims, np.array([b.free.force for b in boxed]),
                       {"units": "N", "long_name": "contact force without the side walls "
                                                   "(the same mesh)"}),
        "wall_force": (dims, np.array([b.wall_force for b in boxed]),
                       {"units": "N", "long_name": "force of one side wall on the tube"}),
        "bulge_free": (dims, np.array([b.bulge_free for b in boxed]),
                       {"units": "m", "long_name": "outward displacement of the side point "
                                                   "without the walls"}),
        "bulge_boxed": (dims, np.array([b.bulge_boxed for b in boxed]),
                        {"units": "m", "long_name": "the same inside the walls"}),
        "n_free_same_mesh": (g, [f[1] for f in fits],
                             {"units": "1", "long_name": "exponent without the walls, "
                                                         "the same mesh (log fit)"}),
        "D_touch_box": (g, [cyl.SETUP * b.w_touch() for b in boxed],
                        {"units": "m", "long_name": "set-up displacement at which the "
                                                    "box's walls are first touched (NaN: "
                                                    "not within the range)"}),
        "D_touch_guide": (g, [cyl.SETUP * b.w_touch(c_guide) for b in boxed],
                          {"units": "m", "long_name": "the same for the chain's guide"}),
        "elements_side": (g, [b.boxed.mesh_info["h_side"] for b in boxed],
                          {"units": "m", "long_name": "element size at the side point"}),
    }


# ----------------------------------------------------------------------------- composites
def _composite(config: str, x: float, cfg: dict, table: dict[str, Material]
               ) -> C.CompositeCylinder:
    S = _material(cfg["strong"]["material"], table, "contact_laws.strong.material")
    W = _material(cfg["weak"]["material"], table, "contact_laws.weak.material")
    by = {"S": S, "W": W}
    a, length = float(cfg["a"]), float(cfg["length"])
    parts = config.split("-")
    if config in by:  # the solid references (S and W lines)
        return C.solid(by[config], a, length, config)
    if len(parts) == 2:
        return C.core_shell(by[parts[1]], by[parts[0]], x, a, length, config)
    if len(parts) == 3:
        return C.sandwich(by[parts[2]], by[parts[1]], by[parts[0]], x, a, length, config)
    raise SceneError("contact_laws.configurations", f"must be S, W, S-W, W-S, S-W-S or "
                                                    f"W-S-W, got {config!r}")


def swapped_modulus(p: C.CompositeCylinder) -> float:
    """Eq. 18 with the roles of core and shell weights exchanged [Pa]: the reading of
    Eq. 27 in which its coefficient weighs the *shell* (core-shell only)."""
    if p.n_layers != 2:
        return float("nan")
    w_core = float(np.asarray(p.weights)[0])
    return float(w_core * p.materials[1].E + (1.0 - w_core) * p.materials[0].E)


def composites(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Core-shell or sandwich cylinders over zeta (zeta*): F(delta) and E_e (Ch. 2)."""
    from granular.mechanics import cylinders as cyl
    t0 = time.perf_counter()
    table = materials or load_materials()
    configs = list(cfg["configurations"])
    key = "zeta" if cfg["kind"] == "core_shell" else "zeta_star"
    xs = [float(x) for x in cfg[key]]
    f_lo, f_hi = (float(v) for v in cfg["force_range"])
    fit_lo, fit_hi = (float(v) for v in cfg["fit_range"])
    npts = int(cfg["points"])
    length = float(cfg["length"])
    curves, parts, labels = [], [], []
    for conf in configs:
        for x in progress(xs, f"{cfg['kind']} {conf}"):
            p = _composite(conf, x, cfg, table)
            if conf in ("S", "W") and conf in labels:
                continue  # a solid once, whatever the zeta list
            sec = cyl.layered(p.materials, p.radii, p.length, f"{conf} {key}={x:g}")
            curves.append(cyl.compress_over_forces(sec, (f_lo, f_hi), npts, **_mesh(cfg)))
            parts.append(p)
            labels.append(conf if conf in ("S", "W") else f"{conf} {key}={x:g}")
    nu_s = np.array([p.materials[-1].nu for p in parts])
    E_mech, E_hom, n_free, k_free = [], [], [], []
    for c, p in zip(curves, parts, strict=True):
        d = c.approach(cyl.LINK)
        sel = (c.force >= fit_lo) & (c.force <= fit_hi)
        if sel.sum() < 3:
            raise SceneError("contact_laws.fit_range", f"fewer than 3 points of {p.label} "
                                                       f"in [{fit_lo}, {fit_hi}] N")
        # Palmgren form on a link: F = E_e l^(8/9) d^(10/9) / (2.81 (1 - nu^2))
        lnk = float(np.mean(np.log(c.force[sel]) - N_PALMGREN * np.log(d[sel])))
        E_mech.append(math.exp(lnk) * 2.81 * (1 - p.materials[-1].nu ** 2)
                      / p.length ** (8.0 / 9.0))
        E_hom.append(math.exp(np.mean([math.log(cyl.equivalent_modulus(
            f, dd, p.radii[-1], p.length, p.materials[-1].nu))
            for f, dd in zip(c.force[sel], d[sel], strict=True)])))
        kf, nf = cyl.fit_power(d[sel], c.force[sel], "log")
        n_free.append(nf)
        k_free.append(kf)
    g = ("geometry",)
    ds = xr.Dataset(
        {**_curve_vars(curves),
         "E_e_mechanics": (g, E_mech, {"units": "Pa", "long_name":
                                       "modulus of the Palmgren law (n = 10/9) that "
                                       "fits the mechanics over fit_range"}),
         "E_e_homogeneous": (g, E_hom, {"units": "Pa", "long_name":
                                        "modulus of the homogeneous cylinder (shell nu) "
                                        "with the same F(delta) over fit_range, "
                                        "geometric mean (Johnson's disc formula)"}),
         "E_e_eq": (g, [p.E_e for p in parts], {"units": "Pa", "long_name":
                                                "Eq. 18 with the weights of Eq. 26/27"}),
         "E_e_swapped": (g, [swapped_modulus(p) for p in parts],
                         {"units": "Pa", "long_name": "Eq. 18, Eq. 26/27 weight on the "
                                                      "shell instead of the core"}),
         "n_free": (g, n_free, {"units": "1", "long_name":
                                "exponent of a free power-law fit over fit_range"}),
         "k_link_free": (g, k_free, {"units": "N m-n", "long_name":
                                     "coefficient of that fit, link reading"}),
         "nu_shell": (g, nu_s, {"units": "1", "long_name": "shell Poisson ratio"}),
         "configuration": (g, [p.label for p in parts]),
         key: (g, [np.nan if lab in ("S", "W") else float(lab.split("=")[1])
                   for lab in labels], {"units": "1"}),
         "mass": (g, [p.mass for p in parts], {"units": "kg", "long_name":
                                              "particle mass (Eq. 20)"}),
         },
        coords={"geometry": labels, "point": np.arange(npts)},
    )
    ds.attrs.update(_attrs(f"{cfg['kind']} {'/'.join(configs)}", curves, t0, cfg))
    ds.attrs.update({"kind": cfg["kind"], "strong": cfg["strong"]["material"],
                     "weak": cfg["weak"]["material"],
                     "E_strong": _material(cfg["strong"]["material"], table, "strong").E,
                     "E_weak": _material(cfg["weak"]["material"], table, "weak").E,
                     "a": float(cfg["a"]), "length": length,
                     "force_range": [f_lo, f_hi], "fit_range": [fit_lo, fit_hi],
                     "fit": "ln F - (10/9) ln delta_link averaged over fit_range"})
    return ds


# ----------------------------------------------------------------------------- mesh study
def mesh_study(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fitted exponent against mesh grading and elements through the wall."""
    from granular.mechanics import cylinders as cyl
    t0 = time.perf_counter()
    mat, a, length, rts, D, w = _tube_sweep(cfg, materials,
                                            "contact_laws.mesh_study.material")
    grads = [float(x) for x in cfg["grading"]]
    nts = [int(x) for x in cfg["n_through"]]
    combos = [(g, nts[len(nts) // 2]) for g in grads] + [
        (grads[len(grads) // 2], n) for n in nts if n != nts[len(nts) // 2]]
    n = np.full((len(rts), len(combos)), np.nan)
    F_end = np.full_like(n, np.nan)
    elems = np.zeros_like(n)
    curves = []
    for i, rt in enumerate(progress(rts, "mesh study")):
        for j, (g, nt) in enumerate(combos):
            if rt == 1.0 and nt != combos[0][1]:  # a solid has no wall to divide
                continue
            c = cyl.compress(cyl.tube(mat, a, length, rt), w,
                             nonlinear=bool(cfg.get("nonlinear", True)), grading=g,
                             n_through=nt, stresses=False)
            curves.append(c)
            n[i, j] = cyl.fit_power(D, c.force)[1]
            F_end[i, j] = c.force[-1]
            elems[i, j] = c.mesh_info["elements"]
    dims = ("geometry", "mesh")
    ds = xr.Dataset(
        {"n": (dims, n, {"units": "1", "long_name": "fitted exponent"}),
         "force_end": (dims, F_end, {"units": "N", "long_name": "force at setup_range"}),
         "elements": (dims, elems, {"units": "1", "long_name": "finite elements"}),
         "grading": (("mesh",), [c[0] for c in combos], {"units": "1"}),
         "n_through": (("mesh",), [c[1] for c in combos], {"units": "1"})},
        coords={"geometry": [f"R/t={rt:g}" for rt in rts], "mesh": np.arange(len(combos))},
    )
    ds.attrs.update(_attrs("mesh study", curves, t0, cfg))
    ds.attrs.update({"material": cfg["material"], "setup_range": float(cfg["setup_range"])})
    return ds
