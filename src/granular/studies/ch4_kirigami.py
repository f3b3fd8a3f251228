"""Chapter 4.2 studies: the kirigami lantern chain (Zhang sec. 4.2, App. L).

Every study runs the reduced chain of :mod:`granular.physics.kirigami` (cells as
``lantern`` links of the law registry) and measures what Zhang's figures show:

* the input and output accelerations, of the front panel of the first and of the last
  cell (Zhang's two sensors, sec. 4.2.1.3): the panel is a rigid body, so its
  acceleration is the net force on it over its mass, ``(F_left - F_right) / m``, from
  the link forces recorded at ``measurement.record_interval``;
* the transmission, max output over max input acceleration (sec. 4.2.2), taken over
  the time window ``[0, measurement.window]`` after an optional zero-phase low-pass
  filter (``measurement.filter_hz``; 4th-order Butterworth, forward and backward);
* the nominal strain of every cell ``(L0 - L) / L0`` and its maximum ``eps_m``;
* the 25 % wave width of cell 2 (sec. 4.2.3.2): the full width in time at 25 % of the
  maximum of its strain pulse (above the residual strain it settles at), times the
  speed between the arrivals at cells 2 and 3 (the times they first reach 25 % of the
  smaller of their two maxima), over L0;
* the energy books at the end of the run: kinetic, stored, and plastic work
  dissipated in the hinges, against the striker's energy.

The three measurement choices (contact stiffness, window, filter) are config entries
of ``model.measurement``; the ``sensitivity`` study moves each.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import replace

import numpy as np
import xarray as xr

from granular.base.errors import RunRefused, SceneError
from granular.base.materials import Material
from granular.base.safety import show
from granular.core.results import RunResult
from granular.core.settings import Numerics, Record
from granular.io.dataset import study_attrs
from granular.numerics.integrate import run
from granular.physics import kirigami as kg
from granular.studies.common import ChapterScene

__all__ = ["Model", "model_from_cfg", "check_config", "impact", "energy", "cells",
           "petals", "hinges", "repeat", "sensitivity", "accelerations", "transmission"]

_SHEET_RANGES = {  # key: (low, high, unit); open at low, closed at high
    "H": (0.0, 1.0, "m"), "L": (0.0, 1.0, "m"), "h": (0.0, 1.0, "m"),
    "t": (0.0, 0.01, "m"), "E": (0.0, 1e12, "Pa"), "sigma_y": (0.0, 1e10, "Pa"),
    "areal_density": (0.0, 100.0, "kg m-2"), "eps_max": (0.0, 1.0, ""),
    "ez_ratio": (0.0, 1.0, ""), "theta_min_ratio": (0.0, 1.0, ""),
}


class Model:
    """A validated chapter model: sheet, chain, measurement and numerics.

    Attributes
    ----------
    sheet : kirigami.Sheet
    chain : kirigami.Chain
        With the striker mass from the reference energy and velocity and the contact
        stiffness from the geometry times ``measurement.contact_scale``.
    velocity_ref, energy_ref : float
        The reference impact (1.6 J at 21.17 m/s) that fixes the striker mass.
    check_energy, check_velocity : float
        The second pair the text gives (0.64 J at 13.39 m/s).
    duration, window, record_interval : float
        [s].
    filter_hz : float or None
        Low-pass cut-off [Hz]; None: unfiltered.
    peak : str
        ``"signed"`` (maxima along +x, the impact direction) or ``"absolute"``.
    alt_windows, alt_filters : list of float
        The other windows [s] and cut-offs [Hz] every run is measured with as well
        (``measurement.alternatives``), with the other peak sign: the spread of each
        transmission over the measurement choices that need no rerun.
    contact_scale : float
    samples : int
        Stored samples of each time series.
    numerics : Numerics
    """

    def __init__(self, cfg: dict, materials: dict[str, Material] | None, where: str
                 ) -> None:
        sh = dict(_get(cfg, "sheet", where, dict))
        for key, (lo, hi, unit) in _SHEET_RANGES.items():
            if key in sh:
                sh[key] = _number(sh[key], f"{where}.sheet.{key}", lo, hi, unit)
        for key, lo, hi in (("petals", 3, 64), ("hinges", 1, 5)):
            if key in sh:
                sh[key] = _integer(sh[key], f"{where}.sheet.{key}", lo, hi)
        if "hardening" in sh:
            sh["hardening"] = _number(sh["hardening"], f"{where}.sheet.hardening", -1e-300,
                                      1.0 - 1e-9, "")
        if sh.get("section", "arc") not in ("arc", "flat"):
            raise SceneError(f"{where}.sheet.section", f"must be arc or flat, got "
                                                       f"{show(sh['section'])}")
        self.sheet = kg.Sheet(**sh)
        if not 2.0 * self.sheet.h < self.sheet.H:
            raise SceneError(f"{where}.sheet.h", f"must be below H/2 = {self.sheet.H / 2:g} "
                                                 f"m, got {self.sheet.h:g}")
        if not 0.0 < self.sheet.cos_theta0 < 1.0:
            raise SceneError(f"{where}.sheet.eps_max", "gives no folded rest shape: need "
                                                       "0 < (L0 - (H - 2h)) / 2h < 1")
        ch = _get(cfg, "chain", where, dict)
        cells = _integer(ch.get("cells", 11), f"{where}.chain.cells", 2, 200)
        panel = _get(ch, "panel", f"{where}.chain", dict)
        mname = panel.get("material")
        table = materials or {}
        if mname not in table:
            raise SceneError(f"{where}.chain.panel.material",
                             f"must name a material of config/materials.yaml, got "
                             f"{show(mname)}")
        mat = table[mname]
        od = _number(panel.get("od"), f"{where}.chain.panel.od", 0.0, 1.0, "m")
        idd = _number(panel.get("id"), f"{where}.chain.panel.id", -1e-300, od, "m")
        tp = _number(panel.get("t"), f"{where}.chain.panel.t", 0.0, 0.1, "m")
        ppj = _integer(ch.get("panels_per_junction", 2),
                       f"{where}.chain.panels_per_junction", 1, 2)
        st = _get(ch, "striker", f"{where}.chain", dict)
        self.energy_ref = _number(st.get("energy"), f"{where}.chain.striker.energy", 0.0,
                                  1e3, "J")
        self.velocity_ref = _number(st.get("velocity"), f"{where}.chain.striker.velocity",
                                    0.0, 1e3, "m s-1")
        chk = st.get("check", {}) or {}
        self.check_energy = _number(chk.get("energy", self.energy_ref),
                                    f"{where}.chain.striker.check.energy", 0.0, 1e3, "J")
        self.check_velocity = _number(chk.get("velocity", self.velocity_ref),
                                      f"{where}.chain.striker.check.velocity", 0.0, 1e3,
                                      "m s-1")
        me = _get(cfg, "measurement", where, dict)
        w = f"{where}.measurement"
        self.contact_scale = _number(me.get("contact_scale", 1.0), f"{w}.contact_scale",
                                     0.0, 1e4, "")
        self.duration = _number(me.get("duration"), f"{w}.duration", 0.0, 10.0, "s")
        self.window = _number(me.get("window", self.duration), f"{w}.window", 0.0,
                              self.duration, "s")
        self.record_interval = _number(me.get("record_interval"), f"{w}.record_interval",
                                       0.0, 1e-3, "s")
        fh = me.get("filter_hz")
        self.filter_hz = None if fh is None else _number(
            fh, f"{w}.filter_hz", 0.0, 0.5 / self.record_interval, "Hz (below Nyquist)")
        self.samples = _integer(me.get("samples", 1500), f"{w}.samples", 10, 10**6)
        alt = me.get("alternatives", {}) or {}
        if not isinstance(alt, dict):
            raise SceneError(f"{w}.alternatives", f"must be a mapping {{window: [...], "
                                                  f"filter_hz: [...]}}, got {show(alt)}")
        aw = f"{w}.alternatives"
        self.alt_windows = [_number(v, f"{aw}.window[{i}]", 0.0, self.duration, "s")
                            for i, v in enumerate(alt.get("window", []) or [])]
        self.alt_filters = [_number(v, f"{aw}.filter_hz[{i}]", 0.0,
                                    0.5 / self.record_interval, "Hz (below Nyquist)")
                            for i, v in enumerate(alt.get("filter_hz", []) or [])]
        self.peak = me.get("peak", "signed")
        if self.peak not in ("signed", "absolute"):
            raise SceneError(f"{w}.peak", f"must be signed or absolute, got {show(self.peak)}")
        nu = dict(cfg.get("numerics", {}) or {})
        if "safety" in nu:
            nu["safety"] = _number(nu["safety"], f"{where}.numerics.safety", 1.0, 1e6, "")
        self.numerics = Numerics(**{k: v for k, v in nu.items() if k in ("safety",)})
        chain = kg.Chain(cells=cells, panel_rho=mat.rho, panel_E=mat.E, panel_od=od,
                         panel_id=idd, panel_t=tp, panels_per_junction=ppj,
                         striker_mass=kg.striker_mass(self.energy_ref, self.velocity_ref))
        self.chain = replace(chain, contact_k=kg.contact_stiffness(chain, self.contact_scale))

    def velocity(self, energy: float) -> float:
        """Striker velocity [m/s] for an impact energy [J]."""
        return math.sqrt(2.0 * energy / self.chain.striker_mass)


def _get(cfg: dict, key: str, where: str, typ: type) -> dict:
    if not isinstance(cfg, dict) or not isinstance(cfg.get(key), typ):
        got = cfg.get(key) if isinstance(cfg, dict) else cfg
        raise SceneError(f"{where}.{key}", f"required: a mapping, got {show(got)}")
    return cfg[key]


def _number(x: object, key: str, lo: float, hi: float, unit: str) -> float:
    rng = f"in ({lo:g}, {hi:g}]" + (f" {unit}" if unit else "")
    if isinstance(x, bool):
        raise SceneError(key, f"must be a number {rng}, got {show(x)}")
    try:
        v = float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise SceneError(key, f"must be a number {rng}, got {show(x)}") from None
    if not (math.isfinite(v) and lo < v <= hi):
        raise SceneError(key, f"must be {rng}, got {show(x)}")
    return v


def _integer(x: object, key: str, lo: int, hi: int) -> int:
    if isinstance(x, bool) or not isinstance(x, int) or not lo <= x <= hi:
        raise SceneError(key, f"must be an integer in [{lo}, {hi}], got {show(x)}")
    return x


def _list(cfg: dict, key: str, where: str, conv) -> list:
    x = cfg.get(key)
    if not isinstance(x, list) or not x:
        raise SceneError(f"{where}.{key}", f"must be a non-empty list, got {show(x)}")
    return [conv(v, f"{where}.{key}[{i}]") for i, v in enumerate(x)]


def model_from_cfg(cfg: dict, materials: dict[str, Material] | None = None,
                   where: str = "ch4_kirigami") -> Model:
    """The :class:`Model` of a study's config (its ``model`` block merged in)."""
    return Model(_get(cfg, "model", where, dict), materials, f"{where}.model")


def numerics_scene(spec: dict, table: dict[str, Material], inputs=(),
                   key: str = "kirigami") -> ChapterScene:
    """The lantern chain struck at ``energy`` (:func:`granular.physics.kirigami.
    build_chain`) for the work-precision study. Contact k is link k (0: striker on the
    first panel; then the cells' units); the front runs one cell per ``hinges`` units,
    so neighbouring contacts are a cell's pitch over the hinge number apart.

    Parameters
    ----------
    spec : dict
        ``{energy, duration, model}``: the impact energy [J], the simulated time [s]
        (default: the model's) and the chapter's ``model`` block.
    table : dict
        Material table.
    inputs : unused
        The common signature of the chapters' scene functions.
    key : str
        Where the entry sits in the config (for messages).
    """
    mod = model_from_cfg({"model": spec["model"]}, table, key)
    v = mod.velocity(float(spec["energy"]))
    s = kg.build_chain(mod.sheet, mod.chain, v)
    duration = float(spec.get("duration", mod.duration))
    pitch = mod.sheet.L0 + mod.chain.panels_per_junction * mod.chain.panel_t
    h = hashlib.sha256(repr((mod.sheet, mod.chain, v, duration)).encode()).hexdigest()
    return ChapterScene([s], duration, mod.numerics, h,
                        distance=lambda i, j: (j - i) * pitch / mod.sheet.hinges)


def check_config(cfg: dict, materials: dict[str, Material], config: dict | None = None
                 ) -> None:
    """Parse-time check of the whole chapter config (every study's model and lists):
    raises :class:`SceneError` naming the key (within the chapter's block) and the
    allowed range. ``config``: the whole workflow config (unused here)."""
    if not isinstance(cfg.get("model"), dict):
        raise SceneError("model", f"required: a mapping, got {show(cfg.get('model'))}")
    Model(cfg["model"], materials, "model")
    en = lambda v, k: _number(v, k, 0.0, 1e3, "J")  # noqa: E731
    for study in ("energy", "cells", "petals", "hinges", "repeat", "sensitivity"):
        if not isinstance(cfg.get(study), dict):
            raise SceneError(study, f"required: a mapping, got {show(cfg.get(study))}")
        block = cfg[study]
        w = study
        if study == "energy":
            _list(block, "energies", w, en)
        else:
            en(block.get("energy"), f"{w}.energy")
        if study == "cells":
            _list(block, "cells", w, lambda v, k: _integer(v, k, 2, 200))
        if study == "petals":
            _list(block, "petals", w, lambda v, k: _integer(v, k, 3, 64))
        if study == "hinges":
            _list(block, "hinges", w, lambda v, k: _integer(v, k, 1, 5))
        if study == "repeat":
            _integer(block.get("impacts"), f"{w}.impacts", 1, 20)
            _number(block.get("recovery", 0.0), f"{w}.recovery", -1e-300, 1.0, "")
        if study == "sensitivity":
            _list(block, "contact_scale", w, lambda v, k: _number(v, k, 0.0, 1e4, ""))


# ------------------------------------------------------------------ measurements
def accelerations(res: RunResult, sys_nodes: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Input and output accelerations [m/s^2] (front panels of the first and last cell)
    from the recorded link forces: ``(F_left - F_right) / m`` of each sensor body."""
    F = res.contact_force
    m = res.system.mass
    out = []
    for j, b in enumerate(sys_nodes):
        out.append((F[:, 2 * j] - F[:, 2 * j + 1]) / m[b])
    return out[0], out[1]


def _lowpass(x: np.ndarray, fs: float, fc: float | None) -> np.ndarray:
    if fc is None:
        return x
    # imported here: scipy.signal costs 1.6 s of CPU to import, and only the
    # sensitivity study's filtered readings need it
    from scipy.signal import butter, sosfiltfilt

    sos = butter(4, fc, btype="low", fs=fs, output="sos")
    return sosfiltfilt(sos, x)


def transmission(t: np.ndarray, a_in: np.ndarray, a_out: np.ndarray, window: float,
                 filter_hz: float | None, peak: str = "signed"
                 ) -> tuple[float, float, float]:
    """(transmission, max input, max output acceleration) over ``t <= window``, after
    the low-pass filter (None: none). ``peak="signed"``: maxima of the acceleration
    along +x (the direction of the impact); ``"absolute"``: of its magnitude."""
    fs = 1.0 / float(t[1] - t[0])
    ai = _lowpass(a_in, fs, filter_hz)
    ao = _lowpass(a_out, fs, filter_hz)
    if peak == "absolute":
        ai = np.abs(ai)
        ao = np.abs(ao)
    sel = t <= window * (1.0 + 1e-12)
    mi = float(np.max(ai[sel]))
    mo = float(np.max(ao[sel]))
    return mo / mi, mi, mo


def _width25(t: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """(full width in time at 25 % of the maximum of the pulse y [s], time of the
    maximum [s]).

    A plastic cell keeps a residual strain, so the pulse is measured above the level
    it settles at (its last value): the width runs from the up-crossing of 25 % of the
    maximum to the down-crossing of ``y_end + 0.25 (y_max - y_end)`` after it. NaN
    when y does not fall back there within the run.
    """
    k = int(np.argmax(y))
    up_lvl = 0.25 * y[k]
    dn_lvl = y[-1] + 0.25 * (y[k] - y[-1])
    up = np.flatnonzero(y[:k + 1] < up_lvl)
    dn = np.flatnonzero(y[k:] < dn_lvl)
    if up.size == 0 or dn.size == 0:
        return math.nan, float(t[k])

    def cross(i: int, j: int, lvl: float) -> float:
        return float(t[i] + (lvl - y[i]) * (t[j] - t[i]) / (y[j] - y[i]))

    i0 = int(up[-1])
    i1 = k + int(dn[0])
    return cross(i1 - 1, i1, dn_lvl) - cross(i0, i0 + 1, up_lvl), float(t[k])


def _arrival(t: np.ndarray, y: np.ndarray, lvl: float) -> float:
    """Time [s] at which y first reaches ``lvl`` (linear between samples)."""
    i = int(np.argmax(y >= lvl))
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (lvl - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]))


def impact(model: Model, sheet: kg.Sheet, chain: kg.Chain, velocity: float,
           plastic_rotation: np.ndarray | None = None, dt: float | None = None) -> dict:
    """One impact on the chain: measures and time series (see the module docstring).

    Returns a dict: ``transmission``, ``a_in_max``, ``a_out_max`` [m/s^2], ``eps_m``
    (cells,), ``eps_res`` (cells,) final strain, ``width25`` (Ls/L0 of cell 2),
    ``energy_in``, ``kinetic``, ``stored``, ``dissipated`` [J], ``balance_error``
    (``|KE + PE + W_p - E_in| / E_in`` at the end), ``energy_error``, ``dt``,
    ``stability_margin``, ``plastic_rotation`` (final, per unit), ``alternatives``
    (transmission, max input, max output for each window and filter of
    ``model.alt_windows``, ``model.alt_filters`` and the other peak sign), the
    decimated series
    ``t``, ``a_in``, ``a_out``, ``strain`` (samples, cells), and ``result``.
    """
    s = kg.build_chain(sheet, chain, velocity, plastic_rotation)
    nh = sheet.hinges
    n = chain.cells
    front_last = 1 + (n - 1) * nh                  # front panel of the last cell
    links = (0, 1, front_last - 1, front_last)
    bounds = [1 + i * nh for i in range(n + 1)]     # cell i between bounds[i], bounds[i+1]
    num = model.numerics if dt is None else replace(model.numerics, dt=dt)
    res = run(s, model.duration, Record(links=links, bodies=tuple(bounds),
                                        fields=("contact_force", "displacement"),
                                        interval=model.record_interval), num)
    a_in, a_out = accelerations(res, (1, front_last))
    t = res.time
    T, mi, mo = transmission(t, a_in, a_out, model.window, model.filter_hz, model.peak)
    alt = [transmission(t, a_in, a_out, win, model.filter_hz, model.peak)
           for win in model.alt_windows]
    alt += [transmission(t, a_in, a_out, model.window, fc, model.peak)
            for fc in model.alt_filters]
    other = "absolute" if model.peak == "signed" else "signed"
    alt.append(transmission(t, a_in, a_out, model.window, model.filter_hz, other))
    L0 = sheet.L0
    u = res.displacement                              # from the unstrained geometry
    d = u[:, :-1] - u[:, 1:]                          # cell compressions from L0
    strain = d / L0
    eps_m = strain.max(axis=0)
    w, _tmax = _width25(t, strain[:, 1])
    # arrival of the front: the same strain level in both cells, 25 % of the smaller
    # of their maxima
    lvl = 0.25 * float(min(eps_m[1], eps_m[2]))
    t2 = _arrival(t, strain[:, 1], lvl)
    t3 = _arrival(t, strain[:, 2], lvl)
    speed = (L0 + chain.panels_per_junction * chain.panel_t) / (t3 - t2) if t3 > t2 \
        else math.nan
    E = res.energy[-1]
    e_in = 0.5 * chain.striker_mass * velocity**2
    # energy stored in the units at the start (a repeated impact starts at rest at the
    # residual lengths: zero force, but the hardening's locked energy if any)
    pe0 = float(res.energy[0, 2])
    bal = abs(E[1] + (E[2] - pe0) + E[3] - e_in) / e_in
    if not bal <= num.energy_tolerance:
        raise RunRefused(f"energy balance at the end: |KE + PE + W_p - E_in| / E_in = "
                         f"{bal:.2e} exceeds energy_tolerance {num.energy_tolerance:.1e} "
                         f"(dt = {res.dt:.3e} s); raise numerics.safety")
    # stored samples: in each of `samples` bins the sample of the largest |a_in|, so
    # that the contact spikes (tens of microseconds) keep their peaks in the series
    edges = np.unique(np.linspace(0, t.size, model.samples + 1).round().astype(int))
    idx = np.array([lo + int(np.argmax(np.abs(a_in[lo:hi])))
                    for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
    idx = np.unique(np.concatenate([[0], idx, [t.size - 1]]))
    return {
        "transmission": T, "a_in_max": mi, "a_out_max": mo, "eps_m": eps_m,
        "alternatives": alt,
        "eps_res": strain[-1], "width25": w * speed / L0, "energy_in": e_in,
        "kinetic": float(E[1]), "stored": float(E[2] - pe0), "dissipated": float(E[3]),
        "balance_error": bal, "energy_error": res.energy_error, "dt": res.dt,
        "stability_margin": res.stability_margin,
        "plastic_rotation": res.state[1:, 0].copy(),
        "t": t[idx], "a_in": a_in[idx], "a_out": a_out[idx], "strain": strain[idx],
        "result": res,
    }


# ------------------------------------------------------------------ datasets
_SCALARS = {
    "transmission": ("1", "max output / max input acceleration"),
    "a_in_max": ("m s-2", "maximum input acceleration (front panel of cell 1)"),
    "a_out_max": ("m s-2", "maximum output acceleration (front panel of the last cell)"),
    "width25": ("1", "25 % wave width of cell 2 over L0"),
    "energy_in": ("J", "impact energy"),
    "kinetic": ("J", "kinetic energy at the end"),
    "stored": ("J", "elastic energy stored at the end"),
    "dissipated": ("J", "plastic work of the hinges"),
    "balance_error": ("1", "|KE + PE + W_p - E_in| / E_in at the end"),
    "energy_error": ("1", "relative energy error of the run"),
    "dt": ("s", "time step"),
    "stability_margin": ("1", "a-posteriori dt_crit / dt"),
}


def _alt_labels(model: Model) -> list[str]:
    other = "absolute" if model.peak == "signed" else "signed"
    return ([f"window {1e3 * w:g} ms" for w in model.alt_windows]
            + [f"low-pass {f / 1e3:g} kHz" for f in model.alt_filters]
            + [f"{other} peaks"])


def _dataset(runs: list[dict], dim: str, coord: np.ndarray, coord_attrs: dict,
             name: str, model: Model, series: bool = True,
             extra: dict | None = None) -> xr.Dataset:
    ncell = max(r["eps_m"].size for r in runs)
    nsamp = max(r["t"].size for r in runs)

    def pad(a: np.ndarray, n: int) -> np.ndarray:
        return np.concatenate([a, np.full(n - a.size, np.nan)])

    data = {k: (dim, np.array([r[k] for r in runs]), {"units": u, "long_name": ln})
            for k, (u, ln) in _SCALARS.items()}
    data["transmission_alt"] = ((dim, "alternative"), np.array(
        [[a[0] for a in r["alternatives"]] for r in runs]),
        {"units": "1", "long_name": "transmission under the alternative measurement "
                                    "choices (coordinate alternative)"})
    data["eps_m"] = ((dim, "cell"), np.array([pad(r["eps_m"], ncell) for r in runs]),
                     {"units": "1", "long_name": "maximum nominal strain of the cell"})
    data["eps_res"] = ((dim, "cell"), np.array([pad(r["eps_res"], ncell) for r in runs]),
                       {"units": "1", "long_name": "nominal strain at the end of the run"})
    if series:
        data["series_time"] = ((dim, "sample"), np.array([pad(r["t"], nsamp) for r in runs]),
                               {"units": "s", "long_name": "time of the stored samples"})
        for k, ln in (("a_in", "input acceleration"), ("a_out", "output acceleration")):
            data[k] = ((dim, "sample"), np.array([pad(r[k], nsamp) for r in runs]),
                       {"units": "m s-2", "long_name": ln})
        nc = min(4, ncell)
        data["strain"] = ((dim, "sample", "first_cell"), np.array(
            [np.vstack([pad(r["strain"][:, c], nsamp) for c in range(nc)]).T
             for r in runs]), {"units": "1", "long_name": "nominal strain of cells 1-4"})
    ds = xr.Dataset(data, coords={dim: (dim, coord, coord_attrs),
                                  "cell": ("cell", np.arange(1, ncell + 1)),
                                  "alternative": ("alternative", _alt_labels(model))})
    for k, v in (extra or {}).items():
        ds[k] = v
    ds.attrs.update(study_attrs([r["result"] for r in runs], [], name))
    ds.attrs["balance_error_max"] = float(max(r["balance_error"] for r in runs))
    return ds


def _model_attrs(ds: xr.Dataset, model: Model) -> None:
    p = kg.unit_params(model.sheet)
    ds.attrs.update({
        "L0": model.sheet.L0, "theta0_deg": math.degrees(p["theta0"]),
        "eps_full": model.sheet.hinges * p["d_full"] / model.sheet.L0,
        "striker_mass": model.chain.striker_mass,
        "striker_mass_check": kg.striker_mass(model.check_energy, model.check_velocity),
        "panel_mass": kg.panel_mass(model.chain), "contact_k": model.chain.contact_k,
        "contact_scale": model.contact_scale, "window": model.window, "peak": model.peak,
        "filter_hz": -1.0 if model.filter_hz is None else model.filter_hz,
        "duration": model.duration, "cell_mass": model.sheet.mass,
        "hinge_K": p["K"], "hinge_Q_y": p["Q_y"], "k_d": p["k_d"], "k0": p["k0"],
        "calibrated": "none (every constant from the text's geometry and material, or a "
                      "stated assumption: section, ez_ratio, hardening, contact)",
    })


def _dt_check(model: Model, sheet: kg.Sheet, chain: kg.Chain, v: float, base: dict,
              plastic_rotation: np.ndarray | None = None) -> dict:
    """Rerun at half the step; relative changes of the transmission and eps_m."""
    half = impact(model, sheet, chain, v, plastic_rotation, dt=0.5 * base["dt"])
    return {
        "dt_transmission": abs(half["transmission"] / base["transmission"] - 1.0),
        "dt_eps_m": float(np.max(np.abs(half["eps_m"] - base["eps_m"]))),
        "dt_balance_error": half["balance_error"],
    }


def law_path(sheet: kg.Sheet, path: list[float], points: int = 400
             ) -> tuple[np.ndarray, np.ndarray]:
    """Quasi-static force of one cell along a strain path [nominal strain, piecewise
    linear through ``path``], the hinge state committed at every point (a Nh = 1 cell:
    one unit). Returns (strain, force [N])."""
    from granular.laws.registry import kind_of

    law = kg.unit_law(replace(sheet, hinges=1))
    kind = kind_of(law.code)
    P = np.array([law.params])
    S = np.zeros((1, 1))
    eps = np.concatenate([np.linspace(a, b, points, endpoint=False)
                          for a, b in zip(path[:-1], path[1:], strict=True)] + [[path[-1]]])
    F = np.empty(eps.size)
    for i, e in enumerate(eps):
        d = e * sheet.L0
        kind.update(P, S, 0, d)
        F[i] = kind.force(P, S, 0, d)
    return eps, F


def energy(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 34-36: the 11-cell chain over impact energies (``energies`` [J]), with a dt
    convergence check at the largest."""
    m = model_from_cfg(cfg, materials)
    es = _list(cfg, "energies", "ch4_kirigami.energy",
               lambda v, k: _number(v, k, 0.0, 1e3, "J"))
    runs = [impact(m, m.sheet, m.chain, m.velocity(e)) for e in es]
    k = int(np.argmax(es))
    chk = _dt_check(m, m.sheet, m.chain, m.velocity(es[k]), runs[k])
    ds = _dataset(runs, "impact_energy", np.array(es), {"units": "J",
                                                         "long_name": "impact energy"},
                  "ch4_kirigami energy", m)
    ds["impact_velocity"] = ("impact_energy", [m.velocity(e) for e in es],
                             {"units": "m s-1", "long_name": "striker velocity"})
    # the cell law as used (Fig. 33c beside the paper's stress-strain law): load to
    # 0.35, unload, pull open, reload to full fold and densification, unload
    eps, F = law_path(m.sheet, [0.0, 0.35, 0.1, -0.05, 0.66, 0.2])
    ds["law_strain"] = ("law_point", eps, {"units": "1", "long_name": "nominal strain"})
    ds["law_force"] = ("law_point", F, {"units": "N", "long_name": "quasi-static cell "
                                                                   "force"})
    _model_attrs(ds, m)
    ds.attrs.update({**chk, "dt_check_energy": es[k]})
    return ds


def _variant(cfg: dict, materials: dict[str, Material] | None, key: str, lo: int,
             hi: int, field: str, name: str, long_name: str) -> xr.Dataset:
    m = model_from_cfg(cfg, materials)
    w = f"ch4_kirigami.{name}"
    e = _number(cfg.get("energy"), f"{w}.energy", 0.0, 1e3, "J")
    vals = _list(cfg, key, w, lambda v, k: _integer(v, k, lo, hi))
    runs = []
    for x in vals:
        if field == "cells":
            sheet, chain = m.sheet, replace(m.chain, cells=x)
        else:
            sheet, chain = replace(m.sheet, **{field: x}), m.chain
        runs.append(impact(m, sheet, chain, m.velocity(e)))
    ds = _dataset(runs, key, np.array(vals), {"long_name": long_name},
                  f"ch4_kirigami {name}", m, series=False)
    ds["cell_mass"] = (key, [replace(m.sheet, **({field: x} if field != "cells" else {})
                                     ).mass for x in vals],
                       {"units": "kg", "long_name": "paper mass of one cell"})
    _model_attrs(ds, m)
    ds.attrs["impact_energy"] = e
    return ds


def cells(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 37: cell number at one energy (0.64 J)."""
    return _variant(cfg, materials, "cells", 2, 200, "cells", "cells", "number of cells")


def petals(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 38: petal number at one energy."""
    return _variant(cfg, materials, "petals", 3, 64, "petals", "petals", "petal number")


def hinges(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Figs. 39(d), 40: hinges per petal at one energy (equal mass, L0 and theta0)."""
    return _variant(cfg, materials, "hinges", 1, 5, "hinges", "hinges",
                    "hinges per petal")


def repeat(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """Fig. 66 (App. L): repeated impacts at one energy, each starting from the residual
    plastic state of the one before (times ``1 - recovery``: the fraction of the
    residual hinge rotation that springs back between impacts, 0 by default), the chain
    at rest at its residual lengths; the last impact is rerun at half the step from the
    same state (dt check)."""
    m = model_from_cfg(cfg, materials)
    w = "ch4_kirigami.repeat"
    e = _number(cfg.get("energy"), f"{w}.energy", 0.0, 1e3, "J")
    n = _integer(cfg.get("impacts"), f"{w}.impacts", 1, 20)
    rec = _number(cfg.get("recovery", 0.0), f"{w}.recovery", -1e-300, 1.0, "")
    v = m.velocity(e)
    runs = []
    pr = None
    for _ in range(n):
        r = impact(m, m.sheet, m.chain, v, pr)
        runs.append(r)
        pr_last = pr
        pr = (1.0 - rec) * r["plastic_rotation"]
    chk = _dt_check(m, m.sheet, m.chain, v, runs[-1], pr_last)
    ds = _dataset(runs, "impact", np.arange(1, n + 1), {"long_name": "impact number"},
                  "ch4_kirigami repeat", m, series=False)
    ds["plastic_rotation"] = (("impact", "unit"), np.array([r["plastic_rotation"]
                                                            for r in runs]),
                              {"units": "rad", "long_name": "plastic hinge rotation after "
                                                            "the impact"})
    _model_attrs(ds, m)
    ds.attrs.update({**chk, "impact_energy": e, "recovery": rec})
    return ds


def sensitivity(cfg: dict, materials: dict[str, Material] | None = None) -> xr.Dataset:
    """The transmission against each measurement choice at one energy: the contact
    stiffness (``contact_scale``: reruns), and the windows, filters and peak sign of
    ``measurement.alternatives`` (the baseline run's accelerations, measured again)."""
    m = model_from_cfg(cfg, materials)
    w = "ch4_kirigami.sensitivity"
    e = _number(cfg.get("energy"), f"{w}.energy", 0.0, 1e3, "J")
    v = m.velocity(e)
    base = impact(m, m.sheet, m.chain, v)
    res = base["result"]
    rows: list[tuple[str, float, float, float, float]] = []
    rows.append(("baseline", 1.0, base["transmission"], base["a_in_max"],
                 base["a_out_max"]))
    results = [res]
    for sc in _list(cfg, "contact_scale", w, lambda x, k: _number(x, k, 0.0, 1e4, "")):
        ch = replace(m.chain, contact_k=kg.contact_stiffness(m.chain, sc * m.contact_scale))
        r = impact(m, m.sheet, ch, v)
        results.append(r["result"])
        rows.append(("contact_scale", sc, r["transmission"], r["a_in_max"], r["a_out_max"]))
    kinds = (["window"] * len(m.alt_windows) + ["filter_hz"] * len(m.alt_filters)
             + ["peak_absolute" if m.peak == "signed" else "peak_signed"])
    settings = [*m.alt_windows, *m.alt_filters, 0.0]
    for k, st_, (T, mi, mo) in zip(kinds, settings, base["alternatives"], strict=True):
        rows.append((k, st_, T, mi, mo))
    ds = xr.Dataset({
        "choice": ("row", [r[0] for r in rows], {"long_name": "measurement choice moved"}),
        "setting": ("row", [r[1] for r in rows],
                    {"long_name": "its setting (scale of the contact stiffness, window "
                                  "[s], or cut-off [Hz])"}),
        "transmission": ("row", [r[2] for r in rows], {"units": "1"}),
        "a_in_max": ("row", [r[3] for r in rows], {"units": "m s-2"}),
        "a_out_max": ("row", [r[4] for r in rows], {"units": "m s-2"}),
    }, coords={"row": np.arange(len(rows))})
    ds.attrs.update(study_attrs(results, [], "ch4_kirigami sensitivity"))
    _model_attrs(ds, m)
    ds.attrs["impact_energy"] = e
    ds.attrs["balance_error_max"] = float(base["balance_error"])
    return ds
