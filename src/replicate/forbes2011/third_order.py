"""Result ``third_order``: the third-order SPR controller of Sec. 5.1 of Forbes & Damaren
2011 (eq. (5), Marquez-Damaren numerator, Figs. 2-3; printed J2 = 2.8293, no parameters).

Start: the Ritz n = 3 controller re-optimized from the printed Table 2 row 3, written as eq. (5) (denominator (s + a)^3,
k1, k2, k3 from its numerator by inverting the linear map of Sec. 5.1), which satisfies
the constraints because it is SPR (Marquez & Damaren's conditions are necessary and
sufficient)."""
from __future__ import annotations

import numpy as np

from replicate.core.result import ComputeError
from replicate.forbes2011 import controllers, design, table2
from replicate.forbes2011._design_result import design_result
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "md_from_ritz3"]


def md_from_ritz3(a, h):
    """``[a3, b3, c3, k1, k2, k3]`` of eq. (5) equal to the Ritz n = 3 controller (a, h)."""
    from numpy.polynomial import polynomial as Pl

    den = [3 * a, 3 * a ** 2, a ** 3]
    num = h[0] * Pl.polypow([a, 1], 2) + h[1] * Pl.polymul([-a, 1], [a, 1]) + h[2] * Pl.polypow([-a, 1], 2)
    n0, n1, n2 = num  # ascending
    A3, B3, C3 = den
    Mk = np.array([[B3 * C3, C3, A3], [C3 ** 2, A3 * C3, A3 ** 2], [0, 0, (A3 * B3 * C3 - C3 ** 2) / C3]]) / (
        A3 * B3 * C3 - C3 ** 2)
    k = np.linalg.solve(Mk, [n2, n1, n0])
    return np.array([A3, B3, C3, *k])


def compute(options, data_dir):
    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    r = P.table2[2]
    om = table2.optimizer_grid(P)
    r3 = design.optimize_ritz(M, np.array(list(r.h) + [r.a, r.Kp]), om, margin=P.optimizer.spr_margin,
                              ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter)
    x0 = np.concatenate([md_from_ritz3(r3.x[-2], r3.x[:-2]), [r3.x[-1]]])
    J_start = r3.J2
    if controllers.md_feasible(*x0[:6]):
        raise ComputeError("Ritz n = 3 start violates the Sec. 5.1 constraints: " + controllers.md_feasible(*x0[:6]))
    d = design.optimize_md(M, x0, ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter)
    c = controllers.marquez_damaren(*d.x[:6])
    extra = {"a": d.x[0], "b": d.x[1], "c": d.x[2], "k1": d.x[3], "k2": d.x[4], "k3": d.x[5],
             "numerator": list(controllers.md_numerator(*d.x[:6])), "converged": d.success,
             "J2_start": float(J_start), "optimizer_message": d.message}
    return design_result(P, M, d.x[6], c.Ac, c.Bc, c.Cc, extra, status="ok" if d.success else "failed",
                         message="" if d.success else f"SLSQP did not converge: {d.message}",
                         provenance={"optimizer": "scipy SLSQP with adjoint J2 gradient", "iterations": d.nit})
