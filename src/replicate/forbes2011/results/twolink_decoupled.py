"""Result ``twolink_decoupled``: two decoupled third-order SPR controllers, eq. (8) of
Forbes & Damaren 2011, Sec. 6.1 (printed J2 = 5538.3361), with the Marquez-Damaren
numerator parameterization, SPR certificates and the nonlinear tracking (Fig. 10).

Design variables as printed (a_ii, b_ii, c_ii, k_1..3,ii, Kp11, Kp12, Kp22), mapped onto an
unconstrained vector covering exactly the paper's open feasible set: every Hurwitz cubic is
``(s + p)(s^2 + beta s + gamma)`` with p, beta, gamma > 0, and ``k1 = e^x, k3 = e^z,
k2 = 2 sqrt(k1 k3)(e^y - 1)`` spans ``k1 > 0, k2 > -2 sqrt(k1 k3), k3 > 0`` (k1 = 0, weak SPR,
is the boundary). The starting design is a generic SPR low-pass, the same in both channels:
``G_ii = K (s + p)(s + z) / ((s + p)(s^2 + beta s + gamma))`` with K = 20, p = 50, z = 100,
beta = 200, gamma = 1e4 (DC gain 0.2 N s/m, roll-off near 100 rad/s) and Kp = diag(80, 120) N/m.
"""
from __future__ import annotations

import numpy as np

from replicate.core.j2opt import minimize_j2
from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import controllers as dz

__all__ = ["compute", "start_channel", "optimize"]


def start_channel(K=20.0, p=50.0, z=100.0, beta=200.0, gamma=1e4):
    """(a, b, c, k1, k2, k3) of the starting channel (see module docstring)."""
    a, b, c = p + beta, p * beta + gamma, p * gamma
    num = K * np.polymul([1.0, p], [1.0, z])
    return (a, b, c) + tuple(float(v) for v in dz.ks_from_numerator(a, b, c, *num))


def optimize(S):
    x0 = dz.decoupled_x_from(start_channel(), start_channel(), np.diag([80.0, 120.0]))
    r = minimize_j2(dz.decoupled_build(S.lin, S.W), x0, ftol=1e-12, maxiter=1000)
    if not r.success:
        raise ComputeError(f"decoupled SPR optimization did not converge: {r.message}")
    return r


def compute(options, data_dir) -> Result:
    """The decoupled third-order SPR design of eq. (8), Sec. 6.1 (module docstring).

    Parameters
    ----------
    options : dict
        Read by :class:`replicate.forbes2011.twolink.evaluation.Setup`: ``horizon`` [s] (the
        simulation horizon, at least the slew), ``weights_family`` (``position_noise``,
        default, or ``torque_noise``), ``weight_scale`` (default 1), ``workers`` (forked
        processes of the independent slews and searches; the numbers do not depend on it).
    data_dir : Path
        ``data/forbes2011/``: ``twolink.yaml`` (Table 3 arm, manoeuvre, weights, choices).

    Returns
    -------
    Result
        J2 [-] (and the J2 / J2 squared convention test against the printed 5538.3361), the
        SPR certificate, the channel parameters, Kp [N/m], frequency data and the tracking
        metrics (nominal, link-2 payload x1.5, x0.5); logs ``tracking``,
        ``tracking_payload150``, ``tracking_payload050`` (nonlinear slews); ``systems.json``.

    Raises
    ------
    ComputeError
        The optimization did not converge, or an option is invalid.
    """
    S = evaluation.setup(data_dir, options)
    r = optimize(S)
    p1, p2, Kp = dz.decoupled_params(r.x)
    Ac, Bc, Cc = dz.decoupled_ss(p1, p2)
    Pg = S.plant(Kp)
    cert = evaluation.certify(Ac, Bc, Cc, Pg)
    series, metrics = evaluation.track_all(S, Kp, Ac, Bc, Cc)
    nums = [dz.third_order_numerator(*p).tolist() for p in (p1, p2)]
    printed = S.P.printed_J2["decoupled"]
    v = Values()
    v.update({"J2": r.J2, "J2_printed": printed}, "")
    # issue 12: which convention could the printed 5538.3361 follow? (J2 squared: 74.42^2)
    v.add("J2_conventions", {"J2": float(r.J2), "J2_squared": float(r.J2) ** 2}, "{J2 [-], J2_squared [-]}")
    v.add("printed_over_conventions", {"J2": printed / float(r.J2), "J2_squared": printed / float(r.J2) ** 2},
          "{J2, J2_squared}: printed / that convention [-]")
    v.add("sqrt_printed", float(np.sqrt(printed)), "")
    v.add("J2_squared", float(r.J2) ** 2, "")
    v.add("spr_certified", cert["spr_certified"], "bool (frequency sweep and KYP LMI, evaluation.certify)")
    v.add("closed_loop_stable", cert["closed_loop_stable"], "bool (linear closed loop Hurwitz)")
    v.add("kyp_status", cert["kyp_status"], "KYP LMI solver status")
    v.add("min_hermitian_part", cert["min_hermitian_part"], "N s/m (min over omega of min eig (G + G^H)/2)")
    v.add("high_frequency_limit", cert["high_frequency_limit"], "N/(m s) (lim omega^2 of the min Hermitian part)")
    v.add("channel_parameters", [dict(zip(("a", "b", "c", "k1", "k2", "k3"), map(float, p))) for p in (p1, p2)],
          "a [rad/s], b [rad^2/s^2], c [rad^3/s^3], k1..k3 (Marquez-Damaren)")
    v.add("numerators", nums, "[n2, n1, n0] of eq. (5) per channel")
    v.add("Kp", Kp.tolist(), "N/m")
    v.add("frequency", evaluation.frequency_data(Ac, Bc, Cc),
          "omega [rad/s], sigma_max and min Hermitian part of G(j omega) [N s/m]")
    v.update(evaluation.flatten_tracking(metrics), evaluation.tracking_units(metrics))
    prov = {"optimizer": "scipy SLSQP, adjoint J2 gradients", "nit": r.n_iter, "nfev": r.n_eval, "message": r.message,
            "kyp_solver": cert["kyp_solver"], "kyp_realization": cert["kyp_realization"],
            "tracking_nfev": {k: m["nfev"] for k, m in metrics.items()}}
    return Result(v, series=tuple(series), systems=evaluation.systems_entry(Pg, Kp, Ac, Bc, Cc),
                  provenance=prov)
