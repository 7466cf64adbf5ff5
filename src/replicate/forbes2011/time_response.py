"""Time-response comparisons behind the time-response claims of Forbes & Damaren 2011
(issue 29, item 7): how far two responses are apart, the ratio of two settling times and
the residual motion once a slew has ended. The readings of the paper's words these numbers
are compared with ("almost identical", "residual vibration", "essentially the same") are
the thresholds of the rows at the end of ``data/forbes2011/published.yaml``, fixed before
this module existed (``data/forbes2011/criteria.yaml`` time_response_readings).

Pure numpy; callers pass sampled responses on one time grid.
"""
from __future__ import annotations

import numpy as np

__all__ = ["max_difference", "consecutive_differences", "consecutive_ratios", "rms_after"]


def max_difference(a, b, scale: float) -> float:
    """``max_t |a(t) - b(t)| / scale`` of two responses sampled on the same grid [-].

    Raises
    ------
    ValueError
        The two responses have different lengths, or ``scale`` is not positive.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"max_difference: responses of shapes {a.shape} and {b.shape} are not on one grid")
    if not scale > 0:
        raise ValueError(f"max_difference: scale must be positive, got {scale!r}")
    return float(np.max(np.abs(a - b)) / scale)


def consecutive_differences(responses, scale: float) -> list[float]:
    """``[max_difference(y_n, y_{n+1}, scale) for n = 1 .. N-1]`` of responses ordered by n."""
    return [max_difference(a, b, scale) for a, b in zip(responses, responses[1:])]


def consecutive_ratios(values) -> list:
    """``[v_{n+1} / v_n for n = 1 .. N-1]``; None where either is None (not settled) or v_n is 0."""
    return [None if a is None or b is None or a == 0 else float(b / a) for a, b in zip(values, values[1:])]


def rms_after(t, v, t0: float) -> float:
    """RMS of the samples of ``v`` at times ``t >= t0`` (per column for a 2-D ``v``)."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    late = t >= t0
    if not late.any():
        raise ValueError(f"rms_after: no sample at or after t0 = {t0} (last sample {t[-1]})")
    r = np.sqrt(np.mean(v[late] ** 2, axis=0))
    return r.tolist() if r.ndim else float(r)
