"""The mitigation fits of Chapter 4.1: Eq. 50 (``mu = y N^z``) and Eq. 51 (a log-normal
peak of the specific mitigation ``mu* = (1 - mu)/N*``), whose maximum is the text's
"optimal mitigating efficiency" position (Table 8)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["lognormal", "optimum"]


def lognormal(x, mu0, B, b, w):
    """Eq. 51 in the usual log-normal peak form ``mu0 + B/(sqrt(2 pi) w x)
    exp(-(ln(x/b))^2 / (2 w^2))``; its maximum is at ``x = b exp(-w^2)``."""
    return mu0 + B / (math.sqrt(2 * math.pi) * w * x) * np.exp(-np.log(x / b) ** 2
                                                               / (2 * w**2))


def optimum(mu: np.ndarray, positions: np.ndarray) -> dict:
    """Fits of Eqs. 50 and 51 to one chain's mitigation ratios.

    Parameters
    ----------
    mu : ndarray, shape (P,)
        mu(N*) at the particle positions ``positions`` (N* >= 2: mu(1) = 1 by
        definition).

    Returns
    -------
    dict
        ``y, z`` (Eq. 50, ``mu = y N^z``) with standard errors, ``mu0, B, b, w``
        (Eq. 51 on ``mu* = (1 - mu)/N*``) with standard errors, and the position of
        the largest mu* of the fit (``peak``), with its error from the covariance;
        NaN with the reason in ``why`` where mu* has no interior maximum.
    """
    from scipy.optimize import curve_fit  # here: the workflow's parse imports this module

    x = np.asarray(positions, dtype=float)
    y = np.asarray(mu, dtype=float)
    (py, pz), cov = curve_fit(lambda n, a, b: a * n**b, x, y, p0=(1.0, -0.1))
    ey, ez = np.sqrt(np.diag(cov))
    ms = (1.0 - y) / x
    k = int(np.argmax(ms))
    out = {"y": py, "z": pz, "y_err": ey, "z_err": ez, "mu_star": ms, "positions": x}
    nan = float("nan")
    if k == 0 or k == x.size - 1 or ms[k] <= 0.0:
        # no interior maximum (mu* falls from the first particle on, or mu > 1): the
        # optimum of Eq. 51 is not defined; say so instead of fitting a peak
        out.update({q: nan for q in ("mu0", "B", "b", "w", "mu0_err", "B_err", "b_err",
                                     "w_err", "peak", "peak_err")})
        out["why"] = ("mu* has no positive interior maximum (largest "
                      f"{ms[k]:.3g} at position {x[k]:g} of {x[0]:g}-{x[-1]:g})")
        return out
    p0 = (0.0, float(ms[k] * x[k] * 2.5), float(x[k] * 1.5), 0.6)
    popt, pcov = curve_fit(lognormal, x, ms, p0=p0, maxfev=20000,
                           bounds=([-np.inf, 0.0, 1e-3, 1e-3], [np.inf, np.inf, 1e3, 10.0]))
    perr = np.sqrt(np.diag(pcov))
    mu0, B, b, w = popt
    peak = b * math.exp(-(w**2))
    # d(peak) = exp(-w^2) db - 2 w b exp(-w^2) dw
    g = np.array([0.0, 0.0, math.exp(-(w**2)), -2 * w * b * math.exp(-(w**2))])
    peak_err = float(math.sqrt(max(g @ pcov @ g, 0.0)))
    out.update({"mu0": mu0, "B": B, "b": b, "w": w, "mu0_err": perr[0], "B_err": perr[1],
                "b_err": perr[2], "w_err": perr[3], "peak": peak, "peak_err": peak_err,
                "why": ""})
    return out
