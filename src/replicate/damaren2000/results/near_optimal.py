"""Result ``near_optimal``: the near-optimal set of the modal-damping calibration of Table 2
(issue 27, item 4; :mod:`replicate.core.near_optimal`).

``table2`` fits one modal damping ratio zeta by least squares to the measured mu_cr of Table 2
rows 1-5 (:func:`replicate.damaren2000.results.table2.calibrate_zeta`) and predicts rows
6-10 with it. The sum of squares is flat near its minimum, so other zeta fit almost as well:
the set {zeta: J(zeta) <= (1 + tolerance) J*} is an interval, drawn by the ``interval``
sampler registered in ``parameters.yaml`` ``near_optimal`` (its ends by bisection in log10
zeta within +-``domain_decades`` of zeta*, ``points`` members evenly spaced in log10 zeta from
end to end). Member 0 is zeta* itself, read from ``table2``'s summary (carried over, never
re-fitted). Each member predicts mu_cr of every Table 2 row (``mu_cr_1`` .. ``mu_cr_10``,
1-based as printed) by the code path of ``table2``'s ``mu_cr`` (:func:`table2.sweep` with
the stable intervals mapped), under the linearization and delay ``table2`` chose.

The objective J is the one ``calibrate_zeta`` minimizes (:func:`table2.calibration_cost`):
the sum over rows 1-5 of (mu_cr computed - mu_cr measured)^2, 1e3 when a row has no mu_cr. J* is that same function evaluated at zeta*; it equals 5 x
``zeta_calibration_rms``^2 of ``table2`` (the fit's own value at its own optimum).
"""
from __future__ import annotations

import math
import sys
import time

import numpy as np

from replicate.core import near_optimal as N
from replicate.damaren2000.params import load
from replicate.damaren2000.results import table2
from replicate.params import load_yaml, near_optimal
from replicate.runtime.result import Result

__all__ = ["compute", "objective", "predictions", "CALIBRATION", "COORDINATE"]

CALIBRATION = "modal damping zeta fitted to Table 2 rows 1-5 mu_cr (table2.calibrate_zeta)"
COORDINATE = "zeta"
#: progress is printed once the computation has run this long [s]
PROGRESS_AFTER = 2.0


def objective(rows, c, mu_cr_measured, lin: str = "converged", delay: int = 0):
    """zeta -> the sum of squares ``table2.calibrate_zeta`` minimizes (:func:`table2.calibration_cost`)."""
    return table2.calibration_cost(rows, c, mu_cr_measured, lin=lin, delay=delay)


def predictions(rows, c, zeta: float, lin: str = "converged", delay: int = 0) -> list:
    """mu_cr of every row at ``zeta``: ``table2``'s own ``mu_cr`` code path (stable intervals
    on the 101-point grid, then the upper end of the one containing mu*; None if none)."""
    return [m for _, m in table2.sweep(rows, c, zeta, lin=lin, delay=delay)]


def compute(options, data_dir, needs) -> Result:
    """The near-optimal set of the Table 2 zeta calibration and each member's mu_cr.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/damaren2000/``: ``parameters.yaml`` (Table 2 inertias, controller, the
        registered sampler ``near_optimal``).
    needs : dict
        ``{"table2": values}``: ``zeta_calibrated`` (member 0), ``zeta_calibration_rms`` (the
        fit's own optimum, checked against J*), ``choice_chosen`` (linearization and delay),
        ``mu_cr_measured`` (the calibration input).

    Returns
    -------
    Result
        The values of :func:`replicate.core.near_optimal.summary`.
    """
    t0 = time.perf_counter()
    P = load(data_dir)
    no = near_optimal(load_yaml(data_dir / "parameters.yaml"), data_dir / "parameters.yaml")
    if no.sampler != "interval":
        raise ValueError(f"damaren2000 near_optimal: one parameter, sampler 'interval' expected, got {no.sampler!r}")
    t2 = needs["table2"]
    zeta_opt = t2["zeta_calibrated"]
    lin, delay = table2.CHOICES[t2["choice_chosen"]]
    c, rows = P.controller, P.table2
    cost = objective(rows, c, t2["mu_cr_measured"], lin=lin, delay=delay)
    evaluations = 0

    def J(z):
        nonlocal evaluations
        evaluations += 1
        return cost(z)

    J_opt = J(zeta_opt)
    rms_fit = t2["zeta_calibration_rms"]
    if not math.isclose(math.sqrt(J_opt / len(table2.CALIBRATION_ROWS)), rms_fit, rel_tol=1e-9):
        raise ValueError(f"damaren2000 near_optimal: J at zeta* = {zeta_opt!r} gives rms "
                         f"{math.sqrt(J_opt / len(table2.CALIBRATION_ROWS))!r}, table2's fit {rms_fit!r}")
    x_members, touched = N.interval_members(J, math.log10(zeta_opt), J_opt, no.tolerance, no.domain_decades,
                                            no.points)
    zetas = [zeta_opt] + [float(10.0 ** x) for x in x_members]
    member_J = [J_opt] + [J(z) for z in zetas[1:]]
    members = {f"mu_cr_{i + 1}": [] for i in range(len(rows))}
    n_pred = 1 + no.predictions_on
    for k, z in enumerate(zetas):
        if time.perf_counter() - t0 > PROGRESS_AFTER:
            print(f"damaren2000 near_optimal: member {k}/{len(zetas) - 1}, zeta = {z:.6g}", file=sys.stderr)
        mu = predictions(rows, c, z, lin=lin, delay=delay) if k < n_pred else [None] * len(rows)
        for i, m in enumerate(mu):
            members[f"mu_cr_{i + 1}"].append(m)
    values = N.summary(CALIBRATION, [COORDINATE], no.as_dict(), evaluations, J_opt, member_J,
                       [{COORDINATE: z} for z in zetas], [None] + list(range(no.points)),
                       [f"{COORDINATE} ({side})" for side in touched], members)
    units = {
        "calibration": "", "coordinates": "", "sampler": "parameters.yaml near_optimal",
        "points_evaluated": "objective evaluations (J*, the bisection of both ends, the members)",
        "n_members": "member 0 = zeta* of table2, then the interval members",
        "objective_optimum": "sum of squared mu_cr residuals, rows 1-5, at zeta* (= 5 x zeta_calibration_rms^2)",
        "member_objective": "the same per member", "member_weights": "{zeta: modal damping ratio} per member",
        "member_sample": "index in the interval (null: member 0, the optimum)",
        "edges": "coordinates whose interval end is the domain's edge (zeta* x 10^(+-domain_decades))",
        "members": "{mu_cr_<row>: [mu_cr per member]}, rows 1-based as printed (null: no stable interval)",
        "spread": "{mu_cr_<row>: [lo, hi] over the members}",
    }
    prov = {"method": "interval sampler (core.near_optimal.interval_members): bisection in log10 zeta to 1e-6 "
                      "of J(zeta) - (1 + tolerance) J*; mu_cr per member by table2.sweep",
            "calibration": f"linearization {lin!r}, delay {delay} samples (table2 choice {t2['choice_chosen']!r})",
            "compute_seconds": f"{time.perf_counter() - t0:.2f}"}
    return Result(values=values, units=units, provenance=prov)
