"""Fits behind the ``calibrated`` values of ``data/forbes2012/parameters.yaml`` (not run by
the DAG; run by hand with ``python -m replicate.forbes2012.calibration`` and checked by
``tests/forbes2012/test_calibration.py``).

* :func:`fit_link` -- effective bending stiffness factor and payload rotary inertia so the
  free (hub uncontrolled) modes are 19.5 rad/s (Sec. V-A) and 66.0 rad/s (Sec. V-C).
* :func:`fit_hub_damping` -- hub viscous damping so ``g1`` stops being positive real at
  8.25 rad/s (Sec. V-B, Fig. 3).
* :func:`fit_h2_weights` -- the earlier fit of ``sigma_d, q_p, q_v`` to the four H2 margins
  alone (5.1 dB at 25.0 rad/s, 49.6 deg at 131 rad/s, Sec. V-C); it lands in a corner of the
  family (q_p / q_v ~ 1e6) with a degenerate hybrid design. Kept for comparison only: the
  stored weights come from :mod:`replicate.forbes2012.weight_fit`, which fits every printed
  controller feature.
"""
from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np

from replicate.core.hybrid import passivity_loss_frequency
from replicate.core.margins import MarginGridWarning, margins_dense
from replicate.forbes2012 import model

__all__ = ["fit_link", "fit_hub_damping", "fit_h2_weights", "h2_margin_residual", "TARGETS"]

TARGETS = {"modes": (19.5, 66.0), "omega_c": 8.25, "h2": (5.1, 25.0, 49.6, 131.0)}


def fit_link(P, targets=TARGETS["modes"]):
    """(EI_factor, J_p [kg m^2]) with the first two free modes at ``targets`` [rad/s]."""
    from scipy.optimize import least_squares

    link = P.link

    def res(p):
        b = link.beam(np.exp(p[0]), np.exp(p[1]))
        return np.log(model.natural_frequencies(b, 2) / np.asarray(targets))

    r = least_squares(res, [np.log(0.25), np.log(3e-3)], xtol=1e-14, ftol=1e-14)
    return float(np.exp(r.x[0])), float(np.exp(r.x[1]))


def fit_hub_damping(P, omega_c=TARGETS["omega_c"], bracket=(0.02, 1.0), input_lever="params", points=20001,
                    xtol=1e-8):
    """Hub damping [N m s/rad] at which ``g1`` loses positive realness at ``omega_c`` [rad/s]
    (``input_lever``: as in :func:`replicate.forbes2012.design.plants`). Bisection (omega_c
    grows with the hub damping; no scipy.optimize import, which costs ~1.5 s in a DAG job)."""
    from replicate.forbes2012.design import plants

    w = np.logspace(-2, 4, points)

    def f(bh):
        g1 = plants(P, hub_damping=bh, input_lever=input_lever).g1
        return passivity_loss_frequency(g1.A, g1.B, g1.C, g1.D, w) - omega_c

    lo, hi = bracket
    flo, fhi = f(lo), f(hi)
    if flo * fhi > 0:
        raise ValueError(f"fit_hub_damping: omega_c = {omega_c} not bracketed by hub damping {bracket}")
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if fm * flo > 0:
            lo, flo = mid, fm
        else:
            hi = mid
    return float(0.5 * (lo + hi))


def h2_margin_residual(P, sigma_d, q_p, q_v, targets=TARGETS["h2"]):
    """Weighted squared distance of the H2 loop's margins on g1* to the printed ones."""
    from replicate.forbes2012 import design as D

    P2 = replace(P, h2=replace(P.h2, sigma_d=sigma_d, q_p=q_p, q_v=q_v))
    pl = D.plants(P2)
    try:
        g2s = D.h2_controller(P2, pl)
    except Exception:  # noqa: BLE001 (a failed synthesis is a bad point for the search)
        return 1e6
    w = np.logspace(-1, 4, 6000)
    with warnings.catch_warnings():
        # the H2 loop's low-frequency gain crossover (~0.02 rad/s, PM ~ -90 deg: |L| rises from
        # the rate loop's zero at DC) lies below this grid; the printed margins are the ones
        # near 25 and 131 rad/s, so the residual reads the grid's (a number for the search, no summary)
        warnings.simplefilter("ignore", MarginGridWarning)
        m = margins_dense(lambda x: model.freqresp(pl.g1star, x) * model.freqresp(g2s, x), w)
    if m["gm_db"] is None or m["pm_deg"] is None:
        return 1e6
    gm, wg, pm, wp = targets
    r = [(abs(m["gm_db"]) - gm) / 0.5, np.log(m["gm_freq"] / wg) / 0.02, (m["pm_deg"] - pm) / 1.0,
         np.log(m["pm_freq"] / wp) / 0.02]
    return float(np.sum(np.square(r)))


def fit_h2_weights(P, starts=((10.0, 10.0, 50.0), (30.0, 1.0, 30.0), (3.0, 30.0, 60.0)), maxiter=400):
    """Nelder-Mead (log parameters) from several starts; returns (sigma_d, q_p, q_v, residual)."""
    from scipy.optimize import minimize

    best = None
    for x0 in starts:
        r = minimize(lambda p: h2_margin_residual(P, *np.exp(p)), np.log(x0), method="Nelder-Mead",
                     options={"maxiter": maxiter, "xatol": 1e-4, "fatol": 1e-6})
        if best is None or r.fun < best[3]:
            best = (*np.exp(r.x).tolist(), float(r.fun))
    return best


if __name__ == "__main__":  # pragma: no cover - run by hand
    import sys

    from replicate.forbes2012.params import load
    from replicate.params import DATA_ROOT

    P = load(DATA_ROOT / "forbes2012")
    what = sys.argv[1:] or ["link", "hub", "h2"]
    if "link" in what:
        print("EI_factor, J_p =", fit_link(P))
    if "hub" in what:
        print("hub_damping =", fit_hub_damping(P))
    if "h2" in what:
        print("sigma_d, q_p, q_v, residual =", fit_h2_weights(P))
