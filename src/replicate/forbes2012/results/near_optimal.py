"""Result ``near_optimal``: the near-optimal set of the H2 weight fit (issue 27, item 4).

The set is drawn by hand (:mod:`replicate.forbes2012.near_optimal`; the check of the stored file:
:mod:`replicate.forbes2012.near_optimal_stored`, an H2 synthesis and a GKYP
SDP per point: minutes, outside the DAG's budget) into ``data/forbes2012/near_optimal.yaml``;
this result reads it, refuses it when stale (its sampler is not parameters.yaml
``near_optimal``, or member 0 is not the fitted weights ``h2``) and publishes it, so the rows
that depend on the weights show their spread (``published.yaml`` ``spread``) and the claims
their named members (:mod:`replicate.claims`).
"""
from __future__ import annotations

from replicate.core import near_optimal as N
from replicate.forbes2012 import near_optimal_stored as NO
from replicate.forbes2012.params import load
from replicate.params import load_yaml, near_optimal
from replicate.runtime.result import Result

__all__ = ["compute"]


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
    path = data_dir / NO.FILE
    doc = load_yaml(path)
    NO.check_stored(doc, P, spec, path)
    values = N.summary(doc["calibration"], doc["coordinates"], doc["sampler"], doc["points_evaluated"],
                       doc["objective_optimum"], doc["member_objective"], doc["member_weights"], doc["member_sample"],
                       doc["edges"], doc["members"])
    return Result(values, units=N.units("sigma_d [-], q_p [1/m], q_v [s/m]",
                                        "margins in deg and dB, frequencies in rad/s, J ratio [-]"))
