"""Gain and phase margins of a SISO loop on a dense frequency grid, every crossing.

``control.stability_margins`` reports one crossing per margin and can miss crossings on
sharp flexible-mode resonances; these functions list all of them (refined by bisection on
the grid) so the two can be cross-checked.
"""
from __future__ import annotations

import numpy as np

__all__ = ["phase_crossovers", "gain_crossovers", "margins_dense"]


def _refine(fun, lo, hi, iters=40):
    flo = fun(lo)
    for _ in range(iters):
        mid = np.sqrt(lo * hi)
        fm = fun(mid)
        if np.sign(fm) == np.sign(flo):
            lo, flo = mid, fm
        else:
            hi = mid
    return np.sqrt(lo * hi)


def phase_crossovers(L, omega) -> np.ndarray:
    """Frequencies [rad/s] where ``L(j omega)`` crosses the negative real axis.

    ``L`` is a callable returning the complex response on an array of frequencies.
    """
    omega = np.asarray(omega, dtype=float)
    v = L(omega)
    im = v.imag
    out = []
    for k in np.nonzero(np.sign(im[:-1]) * np.sign(im[1:]) < 0)[0]:
        if v.real[k] < 0 or v.real[k + 1] < 0:
            w = _refine(lambda x: L(np.array([x]))[0].imag, omega[k], omega[k + 1])
            if L(np.array([w]))[0].real < 0:
                out.append(w)
    return np.array(out)


def gain_crossovers(L, omega) -> np.ndarray:
    """Frequencies [rad/s] where ``|L(j omega)| = 1``."""
    omega = np.asarray(omega, dtype=float)
    m = np.log(np.abs(L(omega)))
    idx = np.nonzero(np.sign(m[:-1]) * np.sign(m[1:]) < 0)[0]
    return np.array([_refine(lambda x: np.log(abs(L(np.array([x]))[0])), omega[k], omega[k + 1]) for k in idx])


def margins_dense(L, omega) -> dict:
    """Every phase and gain crossover with its margin.

    Returns
    -------
    dict with ``phase_crossovers`` [rad/s], ``gain_margins_db`` (``-20 log10 |L|`` at each:
    positive = the gain may rise by that much, negative = it may fall), ``gain_crossovers``
    [rad/s], ``phase_margins_deg`` (``180 + arg L`` wrapped to (-180, 180]) and the
    smallest-magnitude ``gm_db`` / ``pm_deg`` with their frequencies (None when no crossing:
    an infinite margin).
    """
    wpc = phase_crossovers(L, omega)
    wgc = gain_crossovers(L, omega)
    gms = -20 * np.log10(np.abs(L(wpc))) if wpc.size else np.array([])
    pms = 180.0 - np.abs(np.degrees(np.angle(L(wgc)))) if wgc.size else np.array([])
    out = {"phase_crossovers": wpc.tolist(), "gain_margins_db": gms.tolist(),
           "gain_crossovers": wgc.tolist(), "phase_margins_deg": pms.tolist(),
           "gm_db": None, "gm_freq": None, "pm_deg": None, "pm_freq": None}
    if wpc.size:
        k = int(np.argmin(np.abs(gms)))
        out["gm_db"], out["gm_freq"] = float(gms[k]), float(wpc[k])
    if wgc.size:
        k = int(np.argmin(np.abs(pms)))
        out["pm_deg"], out["pm_freq"] = float(pms[k]), float(wgc[k])
    return out
