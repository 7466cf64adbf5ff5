"""Result ``third_order``: the third-order SPR controller of Sec. 5.1 of Forbes & Damaren
2011 (eq. (5), Marquez-Damaren numerator, Figs. 2-3; printed J2 = 2.8293, no parameters).

Optimized for every weight family in ``calibration`` (:func:`replicate.forbes2011.families.design_set`);
this result evaluates the primary family's design. Start: the re-optimized Ritz n = 3 design (best of the
printed row 3 and the warm start from n = 2), written as eq. (5) (denominator (s + a)^3,
k1, k2, k3 from its numerator by inverting the linear map of Sec. 5.1), which satisfies
the constraints because it is SPR (Marquez & Damaren's conditions are necessary and
sufficient)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import ComputeError, Values
from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize
from replicate.forbes2011.results import table2
from replicate.forbes2011.evaluation import design_result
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


def compute(options, data_dir, needs):
    """The third-order SPR controller of Sec. 5.1 (eq. (5)), optimized in
    ``calibration`` under the primary family, evaluated here.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).
    needs : dict
        ``{"calibration": values}``: the fitted weight families and every family's designs
        (``families``, ``primary``).

    Returns
    -------
    Result
        J2 [-], a, b, c, k1..k3 and the numerator of eq. (5), the SPR certificate, responses
        (nominal, tip mass x1.5), roll-off frequency and robustness map; log ``responses``;
        ``systems.json``. ``failed`` when SLSQP did not converge.

    Raises
    ------
    ComputeError
        The stored design violates the Sec. 5.1 constraints.
    """
    from replicate.forbes2011.optimize import md_spr_slack

    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    fam = needs["calibration"]["families"][P.primary]["designs"]
    x = np.asarray(fam["third_order_x"], dtype=float)  # optimized in calibration (families.design_set)
    if controllers.md_feasible(*x[:6]):
        raise ComputeError("third-order design violates the Sec. 5.1 constraints: " + controllers.md_feasible(*x[:6]))
    ok = bool(fam["third_order_converged"])
    c = controllers.marquez_damaren(*x[:6])
    # eq. (5): g(s) = (n2 s^2 + n1 s + n0) / (s^3 + a s^2 + b s + c), g: y [m/s] -> u [N]
    extra = Values()
    extra.update({"a": x[0], "b": x[1], "c": x[2]}, {"a": "1/s", "b": "1/s^2", "c": "1/s^3"})
    extra.update({"k1": x[3], "k2": x[4], "k3": x[5]}, {"k1": "N/(m s)", "k2": "N/(m s^3)", "k3": "N/(m s^5)"})
    extra.add("numerator", list(controllers.md_numerator(*x[:6])), "[n2 N/m, n1 N/(m s), n0 N/(m s^2)]")
    extra.add("converged", ok, "bool (SLSQP converged)")
    extra.add("J2_start", fam["third_order_J2_start"], "")
    extra.add("optimizer_message", fam["third_order_message"], "SLSQP message")
    extra.add("spr_slack", md_spr_slack(x), "smallest relative slack of the Sec. 5.1 constraints (optimize.md_spr_slack)")
    extra.add("J2_by_family", table2.by_family(needs, "third_order"), "{weight family: J2 [-]}")
    extra.add("family", P.primary, "weight family (parameters.yaml primary)")
    return design_result(P, M, x[6], c.Ac, c.Bc, c.Cc, extra, status="ok" if ok else "failed",
                         message="" if ok else f"SLSQP did not converge: {fam['third_order_message']}",
                         provenance={"optimizer": "scipy SLSQP with adjoint J2 gradient (in calibration)",
                                     "iterations": fam["third_order_iterations"]})
