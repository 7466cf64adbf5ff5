"""Result ``near_optimal``: the near-optimal set of the H2 weight fit (issue 27, item 4).

The set is drawn by hand (:mod:`replicate.forbes2012.near_optimal`, an H2 synthesis and a GKYP
SDP per point: minutes, outside the DAG's budget) into ``data/forbes2012/near_optimal.yaml``;
this result reads it, refuses it when stale (its sampler is not parameters.yaml
``near_optimal``, or member 0 is not the fitted weights ``h2``) and publishes it, so the rows
that depend on the weights show their spread (``published.yaml`` ``spread``) and the claims
their named members (:mod:`replicate.claims`).
"""
from __future__ import annotations

import math

from replicate.core import near_optimal as N
from replicate.forbes2012.params import load
from replicate.params import load_yaml, near_optimal
from replicate.runtime.result import ComputeError, Result

__all__ = ["compute", "check_stored", "weights", "COORDINATES", "CALIBRATION", "FILE", "COMMAND"]

COORDINATES = ("sigma_d", "q_p", "q_v")
CALIBRATION = "H2 weights (sigma_d, q_p, q_v) fitted to the printed controller features (weight_fit, u = tau)"
FILE = "near_optimal.yaml"
#: what draws the stored set (replicate.forbes2012.near_optimal; not run by the DAG)
COMMAND = "PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.near_optimal"


def weights(P) -> list[float]:
    """The fitted H2 weights of ``P`` (member 0), in :data:`COORDINATES` order."""
    return [float(P.h2.sigma_d), float(P.h2.q_p), float(P.h2.q_v)]


def check_stored(doc: dict, P, spec, path) -> None:
    """Refuse a stored set that no longer matches the parameters: its sampler is not ``spec``,
    or member 0's weights are not the fitted weights the results use (one line, naming the
    command that redraws it)."""
    from replicate.core.near_optimal import SUMMARY_KEYS

    stale = f"{path} is stale ({{}}): rerun {COMMAND}"
    if not isinstance(doc, dict) or set(doc) != set(SUMMARY_KEYS):
        raise ComputeError(stale.format(f"its keys are not {', '.join(SUMMARY_KEYS)}"))
    if doc["sampler"] != spec.as_dict():
        raise ComputeError(stale.format(f"sampler {doc['sampler']} differs from parameters.yaml near_optimal "
                                        f"{spec.as_dict()}"))
    w0 = dict(zip(COORDINATES, weights(P)))
    got = doc["member_weights"][0] if doc["member_weights"] else {}
    if any(float(got.get(k, math.nan)) != v for k, v in w0.items()):  # carried over: equal, not close
        raise ComputeError(stale.format(f"member 0 has weights {got}, parameters.yaml h2 has {w0}"))


def compute(options, data_dir) -> Result:
    """The stored near-optimal set, checked against the parameters.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2012/``: ``parameters.yaml`` (``h2``, ``near_optimal``) and ``near_optimal.yaml``.
    """
    P = load(data_dir)
    spec = near_optimal(load_yaml(data_dir / "parameters.yaml"), data_dir / "parameters.yaml")
    path = data_dir / FILE
    doc = load_yaml(path)
    check_stored(doc, P, spec, path)
    try:
        values = N.from_stored(doc)
    except (ValueError, TypeError, KeyError):
        raise ComputeError(f"{path} is stale (its members are not one set): rerun {COMMAND}") from None
    return Result(values, units=N.units("sigma_d [-], q_p [1/m], q_v [s/m]",
                                        "margins in deg and dB, frequencies in rad/s, J ratio [-]"))
