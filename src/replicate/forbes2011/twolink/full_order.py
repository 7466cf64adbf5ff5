"""Result ``twolink_full_order``: the full-order MIMO SPR controller of Forbes & Damaren
2011, Sec. 6.3 (eq. 7 with the KYP construction of Sec. 5.3; printed J2 = 80.9141), its SPR
certificates and the nonlinear tracking (Fig. 14).

Design variables as printed: diag(Q) (12), diag(R) (2), diag(Qc) (12), Kp (3), optimized in
log coordinates (all positive) with Kp's log-Cholesky factor (Kp = Kp^T > 0). Start:
Q = I, R = I, Qc = I and Kp = diag(80, 120) N/m (the same Kp start as Sec. 6.1's).
``Kc`` from the LQR Riccati equation of the Kp-wrapped plant, ``Ac = A - B2 Kc``,
``Pc Ac + Ac^T Pc = -Qc``, ``Bc = Pc^-1 Kc^T``: SPR by construction (eqs. 1a-1b), certified
independently below.
"""
from __future__ import annotations

import numpy as np

from replicate.core.result import ComputeError, Result
from replicate.forbes2011.twolink import common
from replicate.forbes2011.twolink import designs as dz
from replicate.forbes2011.twolink.optimize import minimize_j2

__all__ = ["compute", "optimize"]


def optimize(S, maxiter=300):
    nx = S.lin["A"].shape[0]
    Kp0 = dz.chol2_inverse(np.diag([80.0, 120.0]))
    x0 = np.concatenate([np.zeros(nx), np.zeros(2), np.zeros(nx), Kp0])
    bounds = [(-25.0, 25.0)] * (2 * nx + 2) + [(-12.0, 12.0), (-1e3, 1e3), (-12.0, 12.0)]
    r = minimize_j2(dz.full_order_build(S.lin, S.W), x0, bounds=bounds, ftol=1e-10, maxiter=maxiter,
                    partial_grad=dz.full_order_partial_grad(S.lin, S.W))
    if not r.success:
        raise ComputeError(f"full-order SPR optimization did not converge: {r.message}")
    return r


def compute(options, data_dir) -> Result:
    S = common.setup(data_dir, options)
    r = optimize(S)
    nx = S.lin["A"].shape[0]
    q, rr, qc, Kp = dz.full_order_params(r.x, nx)
    Pg = S.plant(Kp)
    Ac, Bc, Cc = dz.full_order_ss(Pg.A, Pg.B2, q, rr, qc)
    cert = common.certify(Ac, Bc, Cc, Pg)
    series, metrics = common.track_all(S, Kp, Ac, Bc, Cc)
    values = {
        "J2": r.J2,
        "J2_printed": S.P.printed_J2["full_order"],
        "spr_certified": cert["spr_certified"],
        "closed_loop_stable": cert["closed_loop_stable"],
        "kyp_status": cert["kyp_status"],
        "min_hermitian_part": cert["min_hermitian_part"],
        "high_frequency_limit": cert["high_frequency_limit"],
        "diag_Q": q.tolist(), "diag_R": rr.tolist(), "diag_Qc": qc.tolist(), "Kp": Kp.tolist(),
        "controller_poles_max_abs": float(np.abs(np.linalg.eigvals(Ac)).max()),
        "frequency": common.frequency_data(Ac, Bc, Cc),
    }
    values.update(common.flatten_tracking(metrics))
    units = {"J2": "", "Kp": "N/m", "diag_Q": "(state weights, x = [q, q'])", "diag_R": "", "diag_Qc": "",
             "controller_poles_max_abs": "rad/s",
             "frequency": "omega [rad/s], sigma_max and min Hermitian part of G(j omega) [N s/m]"}
    units.update(common.tracking_units(metrics))
    prov = {"optimizer": "scipy SLSQP, adjoint J2 gradients (Riccati/Lyapunov maps by forward differences)",
            "nit": r.nit, "nfev": r.nfev, "message": r.message, "kyp_solver": cert["kyp_solver"],
            "kyp_realization": cert["kyp_realization"], "tracking_nfev": {k: m["nfev"] for k, m in metrics.items()}}
    return Result(values=values, units=units, series=tuple(series), systems=common.systems_entry(Pg, Kp, Ac, Bc, Cc),
                  provenance=prov)
