"""The leave-one-out tolerance of the Table 2 mu_cr rows (Damaren 2000), the rule fixed
first in ``parameters.yaml`` (choices.mu_cr_tolerance_rule; criteria.yaml
mu_cr_tolerance_loo): refit the damping on all calibration rows but one, predict that one;
the tolerance is twice the rms of these out-of-sample errors, rounded up to the printed
resolution. The fit and the prediction are passed in, so this module holds only the rule."""
from __future__ import annotations

import numpy as np

__all__ = ["leave_one_out_errors", "tolerance"]


def leave_one_out_errors(calibration_rows, fit, predict) -> list:
    """Out-of-sample error of each calibration row.

    Parameters
    ----------
    calibration_rows : sequence of int
        The rows the calibration is fitted on (0-based).
    fit : callable
        ``fit(rows) -> parameter``: the calibration on those rows only.
    predict : callable
        ``predict(row, parameter) -> predicted - measured`` (None: no prediction).

    Returns
    -------
    list
        The error of row i predicted by the fit on the other rows, per calibration row.
    """
    out = []
    for i in calibration_rows:
        p = fit([j for j in calibration_rows if j != i])
        out.append(predict(i, p))
    return out


def tolerance(errors, resolution: float = 1e-3) -> tuple[float, float]:
    """(rms of the errors, twice it rounded up to ``resolution``); raises ValueError when a
    row could not be predicted."""
    if any(e is None for e in errors):
        raise ValueError("leave-one-out: a calibration row has no prediction (no stable interval at or below mu*)")
    rms = float(np.sqrt(np.mean(np.square(np.asarray(errors, dtype=float)))))
    return rms, float(np.ceil(round(2 * rms / resolution, 6)) * resolution)
