"""What the ``near_optimal`` result needs of the Forbes 2012 near-optimal set (issue 27, item 4):
the stored file's name and coordinates and the check that it is not stale. Apart from
:mod:`replicate.forbes2012.near_optimal`, which draws the set by hand (an H2 synthesis and a GKYP
SDP per point), so that the result's code inputs (the DAG's static import walk) are what its
job loads, not the drawing code's."""
from __future__ import annotations

import math

__all__ = ["COORDINATES", "CALIBRATION", "FILE", "COMMAND", "fitted_weights", "check_stored"]

COORDINATES = ("sigma_d", "q_p", "q_v")
CALIBRATION = "H2 weights (sigma_d, q_p, q_v) fitted to the printed controller features (weight_fit, u = tau)"
FILE = "near_optimal.yaml"
COMMAND = "PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.near_optimal"


def fitted_weights(P) -> list[float]:
    return [float(P.h2.sigma_d), float(P.h2.q_p), float(P.h2.q_v)]


def check_stored(doc: dict, P, spec, path) -> None:
    """Refuse a stored set that no longer matches the parameters: its sampler is not ``spec``,
    or member 0's weights are not the fitted weights the results use (one line, naming the
    command that redraws it)."""
    from replicate.core.near_optimal import SUMMARY_KEYS
    from replicate.runtime.result import ComputeError

    stale = f"{path} is stale ({{}}): rerun {COMMAND}"
    if not isinstance(doc, dict) or set(doc) != set(SUMMARY_KEYS):
        raise ComputeError(stale.format(f"its keys are not {', '.join(SUMMARY_KEYS)}"))
    if doc["sampler"] != spec.as_dict():
        raise ComputeError(stale.format(f"sampler {doc['sampler']} differs from parameters.yaml near_optimal "
                                        f"{spec.as_dict()}"))
    w0 = dict(zip(COORDINATES, fitted_weights(P)))
    got = doc["member_weights"][0] if doc["member_weights"] else {}
    if any(not math.isclose(float(got.get(k, math.nan)), v, rel_tol=0, abs_tol=0) for k, v in w0.items()):
        raise ComputeError(stale.format(f"member 0 has weights {got}, parameters.yaml h2 has {w0}"))
