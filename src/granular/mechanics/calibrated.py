"""Chain links from a contact-law calibration dataset (results/contact_laws/*.nc).

A calibration stores, per geometry, the force of one cylinder against ``w``, its half
diametral compression (:mod:`granular.mechanics.cylinders`). A link of the chain
(centre-to-centre approach of two neighbours) reads it at ``2w``, a cylinder on a rigid
wall at ``w``. The functions here return *scene law specs* (the mappings of the
scene format of docs/scenes.md), so the law a chain uses is part of its scene and its hash:

* ``{law: tabulated, approach, force}`` -- the FE curve itself, (0, 0) first; a run
  whose approach leaves the last point records it (``RunResult.beyond_range``);
* ``{k, n}`` -- the power law fitted over the calibration's range (tubes only);
* :func:`series_spec` -- a link between two *different* cylinders (other geometry,
  other modulus): each takes its own half approach at the common force, so the link's
  approach is the sum of the two curves' ``w`` at that force (a tabulated law);
* :func:`series_law_spec` -- the same sum of compliances at a common force as a law of
  the ``series`` kind (:mod:`granular.laws.kinds.series`), with closed-form parts
  beside the calibrated curves: e.g. :func:`sphere_on_tube_spec`, a sphere's local
  Hertz indentation into a tube's side in series with that tube's own half
  compression. Its energy is exact and its calibrated range is the approach at the
  smallest of the curves' largest forces.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from granular.base.materials import Material
from granular.laws import contact as C

from .readings import LINK, WALL

__all__ = ["READINGS", "law_spec", "calibrated_range", "geometry_of", "series_spec",
           "half_compression", "series_law_spec", "sphere_on_tube_spec"]

READINGS = {"link": LINK, "wall": WALL}


def geometry_of(ds: xr.Dataset, geometry: str | float) -> xr.Dataset:
    """One geometry of a calibration: by label (``"R/t=20"``, ``"W-S zeta=0.57"``) or,
    for tubes, by R/t."""
    if isinstance(geometry, str):
        if geometry not in ds.geometry.values:
            raise KeyError(f"geometry {geometry!r} not in the calibration "
                           f"({list(ds.geometry.values)})")
        return ds.sel(geometry=geometry)
    rt = np.asarray(ds.r_over_t.values, dtype=float)
    k = int(np.argmin(np.abs(rt - float(geometry))))
    if abs(rt[k] - float(geometry)) > 1e-9 * max(1.0, abs(float(geometry))):
        raise KeyError(f"R/t = {geometry} not in the calibration ({rt.tolist()})")
    return ds.isel(geometry=k)


def _reading(reading: str) -> float:
    try:
        return READINGS[reading]
    except KeyError:
        raise ValueError(f"reading must be one of {sorted(READINGS)}, got {reading!r}"
                         ) from None


def law_spec(ds: xr.Dataset, geometry: str | float, reading: str = "link",
             form: str = "tabulated") -> dict:
    """Scene law spec of one geometry in one reading.

    Parameters
    ----------
    ds : xarray.Dataset
        A calibration dataset.
    geometry : str or float
        Label, or R/t for tubes.
    reading : {"link", "wall"}
        Centre-to-centre approach of two neighbours, or cylinder on a rigid wall.
    form : {"tabulated", "power"}
        The FE curve itself, or the fitted ``F = k d^n`` (tubes only).
    """
    g = geometry_of(ds, geometry)
    r = _reading(reading)
    if form == "tabulated":
        d = np.concatenate([[0.0], r * g.w.values])
        F = np.concatenate([[0.0], g.force.values])
        return {"law": "tabulated", "approach": d.tolist(), "force": F.tolist()}
    if form == "power":
        if "n" not in g:
            raise ValueError("a power-law form needs a tube calibration (with n, k_link)")
        k = float(g.k_link if reading == "link" else g.k_wall)
        return {"k": k, "n": float(g.n)}
    raise ValueError(f"form must be 'tabulated' or 'power', got {form!r}")


def calibrated_range(ds: xr.Dataset, geometry: str | float, reading: str = "link"
                     ) -> tuple[float, float]:
    """(largest approach [m], largest force [N]) of the calibration in a reading."""
    g = geometry_of(ds, geometry)
    return float(_reading(reading) * g.w.values[-1]), float(g.force.values[-1])


def series_spec(parts: list[tuple[xr.Dataset, float]]) -> dict:
    """Tabulated scene law of cylinders in series at a common force.

    Parameters
    ----------
    parts : list of (geometry dataset, modulus scale)
        One entry per cylinder the link's approach passes through: two for a link
        between neighbours, one for a cylinder on a rigid wall. A geometry dataset is
        one ``geometry`` of a calibration (:func:`geometry_of`); the scale multiplies
        its forces: a cylinder of modulus ``s E`` and the same Poisson ratio carries
        ``s F(w)`` at every ``w`` (exact for the linear and for the St.
        Venant-Kirchhoff model, whose stresses are linear in E at a given strain).

    Returns
    -------
    dict
        ``{law: tabulated, approach, force}``: at every force of every part's curve
        (up to the smallest part's largest force) the approach ``sum_i w_i(F)``, each
        ``w_i(F)`` the monotone cubic (PCHIP) inverse of that part's curve. For two
        identical parts this is the ``link`` reading of :func:`law_spec`, point for
        point.
    """
    from scipy.interpolate import PchipInterpolator

    if not parts:
        raise ValueError("series_spec needs at least one part")
    curves = []
    for g, scale in parts:
        if not scale > 0:
            raise ValueError(f"modulus scale must be > 0, got {scale}")
        F = float(scale) * np.concatenate([[0.0], g.force.values])
        w = np.concatenate([[0.0], g.w.values])
        if np.any(np.diff(F) <= 0):
            raise ValueError(f"{g.geometry.values}: forces not increasing in w")
        curves.append((F, w))
    top = min(F[-1] for F, _ in curves)
    grid = np.unique(np.concatenate([F[F <= top] for F, _ in curves]))
    d = np.zeros_like(grid)
    for F, w in curves:
        d += PchipInterpolator(F, w)(grid)
    return {"law": "tabulated", "approach": d.tolist(), "force": grid.tolist()}


def half_compression(g: xr.Dataset, scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """One cylinder's curve as a compliance: (force [N], half compression w [m]), both
    from 0, arrays of shape (m + 1,).

    Parameters
    ----------
    g : xarray.Dataset
        One geometry of a calibration (:func:`geometry_of`).
    scale : float
        Modulus scale: a cylinder of modulus ``scale E`` (same Poisson ratio) carries
        ``scale F(w)`` (see :func:`series_spec`).
    """
    if not scale > 0:
        raise ValueError(f"modulus scale must be > 0, got {scale}")
    F = float(scale) * np.concatenate([[0.0], g.force.values])
    w = np.concatenate([[0.0], g.w.values])
    if np.any(np.diff(F) <= 0) or np.any(np.diff(w) <= 0):
        raise ValueError(f"{g.geometry.values}: the curve is not increasing")
    return F, w


def series_law_spec(curves: list[tuple[xr.Dataset, float]] = (),
                    power: list[tuple[float, float]] = ()) -> dict:
    """Scene law of kind ``series``: parts in series at a common force.

    Parameters
    ----------
    curves : list of (geometry dataset, modulus scale)
        Calibrated cylinders, each taking its own half compression ``w(F)``
        (:func:`half_compression`); two for a link between neighbours, one for a
        cylinder on a rigid wall or under a body whose own compliance is a power part.
    power : list of (k, n)
        Closed-form parts, each taking ``(F/k)^(1/n)`` [m]: a Hertz indentation
        (n = 3/2), the half of a Palmgren pair (n = 10/9, ``k = 2^n k_pair``).

    Returns
    -------
    dict
        ``{law: series, parts: [...]}`` for the scene format. With curves only it is
        the law of :func:`series_spec` (the same knots; between them a monotone cubic
        of the approach in the force rather than of the force in the approach).
    """
    if not curves and not power:
        raise ValueError("series_law_spec needs at least one part")
    parts: list[dict] = [{"k": float(k), "n": float(n)} for k, n in power]
    for g, scale in curves:
        F, w = half_compression(g, scale)
        parts.append({"force": F.tolist(), "approach": w.tolist()})
    return {"law": "series", "parts": parts}


def sphere_on_tube_spec(g: xr.Dataset | None, sphere: Material, r_sphere: float,
                        tube: Material, r_tube: float, model: str = "equivalent",
                        scale: float = 1.0) -> dict:
    """Scene law of a sphere striking a tube's side: the sphere's local Hertz
    indentation in series with the tube's own half ring compression.

    The Hertz part is the sphere on a cylinder of the tube's outer radius
    (:func:`granular.laws.contact.hertz_sphere_cylinder`, ``model`` its equivalent-radius
    or exact elliptical form). The ring part is the calibrated tube's ``w(F)``, the
    approach of its centre towards a loaded flat; the flat's own line-contact
    flattening is part of that curve, so the local term is counted twice for the
    part the flat's flattening takes (small for thin walls, where ring bending
    dominates), and the plane-strain curve spreads the load over the tube's length,
    where the sphere loads one point of it (a 3D ring would give more). ``g = None``
    leaves the ring out (the Hertz law alone, as a ``series`` law of one part).

    Parameters
    ----------
    g : xarray.Dataset or None
        The struck tube's calibration geometry (:func:`geometry_of`).
    sphere, tube : Material
        Elastic constants (the sphere's density does not enter).
    r_sphere, r_tube : float
        Radii [m].
    model : {"equivalent", "elliptical"}
        Hertz form.
    scale : float
        Modulus scale of the tube against its calibration.
    """
    hz = C.hertz_sphere_cylinder(sphere, r_sphere, tube, r_tube, model=model)
    return series_law_spec(curves=[] if g is None else [(g, scale)],
                           power=[(float(hz.K), 1.5)])
