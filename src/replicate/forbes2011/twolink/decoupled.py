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

from replicate.core.result import ComputeError, Result
from replicate.forbes2011.twolink import common
from replicate.forbes2011.twolink import designs as dz
from replicate.forbes2011.twolink.optimize import minimize_j2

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
    S = common.setup(data_dir, options)
    r = optimize(S)
    p1, p2, Kp = dz.decoupled_params(r.x)
    Ac, Bc, Cc = dz.decoupled_ss(p1, p2)
    Pg = S.plant(Kp)
    cert = common.certify(Ac, Bc, Cc, Pg)
    series, metrics = common.track_all(S, Kp, Ac, Bc, Cc)
    nums = [dz.third_order_numerator(*p).tolist() for p in (p1, p2)]
    values = {
        "J2": r.J2,
        "J2_printed": S.P.printed_J2["decoupled"],
        # issue 12: which convention could the printed 5538.3361 follow? (J2 squared: 74.42^2)
        "J2_conventions": {"J2": float(r.J2), "J2_squared": float(r.J2) ** 2},
        "printed_over_conventions": {"J2": S.P.printed_J2["decoupled"] / float(r.J2),
                                     "J2_squared": S.P.printed_J2["decoupled"] / float(r.J2) ** 2},
        "sqrt_printed": float(np.sqrt(S.P.printed_J2["decoupled"])),
        "J2_squared": float(r.J2) ** 2,
        "spr_certified": cert["spr_certified"],
        "closed_loop_stable": cert["closed_loop_stable"],
        "kyp_status": cert["kyp_status"],
        "min_hermitian_part": cert["min_hermitian_part"],
        "high_frequency_limit": cert["high_frequency_limit"],
        "channel_parameters": [dict(zip(("a", "b", "c", "k1", "k2", "k3"), map(float, p))) for p in (p1, p2)],
        "numerators": nums,
        "Kp": Kp.tolist(),
        "frequency": common.frequency_data(Ac, Bc, Cc),
    }
    values.update(common.flatten_tracking(metrics))
    units = {"J2": "", "Kp": "N/m", "numerators": "[n2, n1, n0] of eq. (5) per channel",
             "channel_parameters": "a [rad/s], b [rad^2/s^2], c [rad^3/s^3], k1..k3 (Marquez-Damaren)",
             "frequency": "omega [rad/s], sigma_max and min Hermitian part of G(j omega) [N s/m]"}
    units.update(common.tracking_units(metrics))
    prov = {"optimizer": "scipy SLSQP, adjoint J2 gradients", "nit": r.nit, "nfev": r.nfev, "message": r.message,
            "kyp_solver": cert["kyp_solver"], "kyp_realization": cert["kyp_realization"],
            "tracking_nfev": {k: m["nfev"] for k, m in metrics.items()}}
    return Result(values=values, units=units, series=tuple(series), systems=common.systems_entry(Pg, Kp, Ac, Bc, Cc),
                  provenance=prov)
