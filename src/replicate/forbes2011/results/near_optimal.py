"""Result ``near_optimal``: the near-optimal set of the weight calibration (issue 27, item 4),
read from ``data/forbes2011/near_optimal.yaml``.

The set is drawn by hand (``python -m replicate.forbes2011.near_optimal``,
:mod:`replicate.forbes2011.near_optimal`): 16384 objective evaluations and a design set per
predicted member. This result reads the stored file and refuses it, in one line, when it is
stale: its sampler is not parameters.yaml 'near_optimal', or its member 0 is not the primary
family's weights (the numbers every design result uses). The values are
:func:`replicate.core.near_optimal.summary`'s, rebuilt from the stored members (so the
spreads are derived here, not read).

It imports neither the calibration nor the designs (a DAG job's code inputs are the import
closure of its module, tests/test_dag_code_inputs.py): that the stored objectives and member
0's predictions are the calibration's is checked by tests/forbes2011/test_near_optimal.py.
"""
from __future__ import annotations

from replicate.core import near_optimal as N
from replicate.forbes2011.params import load
from replicate.params import ParameterError, load_yaml, near_optimal
from replicate.runtime.result import ComputeError, Result, Values

__all__ = ["compute", "stored", "member0", "COORDINATES", "FIXED", "PREDICTIONS", "FILE", "COMMAND", "STALE", "UNITS"]

#: the fitted weights of the primary family (torque + rate noise + tip force: sigma_1 = 1 fixes
#: the scale, sigma_3 = 0), in the order of the set's coordinates
COORDINATES = ("sigma_2", "sigma_4", "c_p", "c_v", "r")
#: the primary family's weights not calibrated: {name: value}
FIXED = {"sigma_1": 1.0, "sigma_3": 0.0}
#: the predictions computed per member (``J2_at_published_k``: the calibrated J2 at the printed
#: Table 2 controller n = k; the others: the DAG's designs under the member's weights)
PREDICTIONS = (tuple(f"J2_ritz_{n}" for n in range(1, 6)) + ("J2_third_order", "J2_full_order", "J2_h2", "h2_is_spr")
               + tuple(f"J2_at_published_{n}" for n in range(1, 6))
               + tuple(f"{x}_ritz_{n}" for n in range(1, 6) for x in ("Kp", "a"))
               + tuple(f"h{i}_ritz_{n}" for n in range(1, 6) for i in range(1, n + 1)))
#: the stored file, under data/forbes2011/
FILE = "near_optimal.yaml"
COMMAND = "python -m replicate.forbes2011.near_optimal"
STALE = f"data/forbes2011/{FILE} is stale: rerun {COMMAND}"

UNITS = {
    "calibration": "text (the calibration, its coordinates' meaning and its objective)",
    "coordinates": "names of the calibrated weights, in the order of member_weights",
    "sampler": "parameters.yaml near_optimal (tolerance relative, domain_decades in log10)",
    "points_evaluated": "Sobol points whose objective was evaluated",
    "n_members": "members of the set, member 0 (the optimum) included",
    "objective_optimum": "J* = 0.5 x sum of squared calibration.residuals at member 0 [-]",
    "member_objective": "objective per member [-], member 0 first",
    "member_weights": "{coordinate: weight} per member (sigma_2, sigma_4 relative to sigma_1 = 1; c_p, c_v, r) [-]",
    "member_sample": "Sobol sample index per member (null: member 0, carried over)",
    "edges": "coordinates where a member reaches the domain's edge or the calibration's bound (spread a lower bound)",
    "members": "{prediction: value per member} of the first predictions_on members (J2 [-]; h2_is_spr bool; the "
               "re-optimized Table 2 designs' Kp_ritz_n [N/m], a_ritz_n [1/s], h<i>_ritz_n [-])",
    "spread": "{prediction: [lo, hi] over the predicted members} (null: not a number)",
}


def member0(P) -> dict:
    """The optimum, carried over: ``{coordinate: value}`` of the primary family's weights
    (parameters.yaml 'families.sets', ``P.weights``), the numbers the DAG's designs use
    (``calibration`` designs every family under its ``f.weights``)."""
    W = P.family(P.primary).weights
    if W != P.weights or any(getattr(W, n) != v for n, v in FIXED.items()):
        raise ComputeError(f"near_optimal: the primary family's weights {W} are not P.weights with "
                           + ", ".join(f"{n} = {v:g}" for n, v in FIXED.items()))
    return {n: float(getattr(W, n)) for n in COORDINATES}


def stored(data_dir) -> dict:
    """The parsed ``near_optimal.yaml`` of ``data_dir``, or a one-line :class:`ComputeError`."""
    path = data_dir / FILE
    if not path.is_file():
        raise ComputeError(f"data/forbes2011/{FILE} is missing: run {COMMAND}")
    try:
        doc = load_yaml(path)
    except ParameterError as exc:
        raise ComputeError(str(exc).splitlines()[0]) from None
    if not isinstance(doc, dict) or any(k not in doc for k in N.SUMMARY_KEYS):
        raise ComputeError(STALE)
    return doc


def compute(options, data_dir) -> Result:
    """The near-optimal set of the weight calibration, from the stored file (module docstring).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (near_optimal, the primary family's
        weights) and ``near_optimal.yaml`` (the set).

    Returns
    -------
    Result
        :data:`replicate.core.near_optimal.SUMMARY_KEYS`: the sampler, the members' objectives
        and weights, the edges, the predictions per member and their spread.
    """
    P = load(data_dir)
    spec = near_optimal(load_yaml(data_dir / "parameters.yaml"), data_dir / "parameters.yaml")
    doc = stored(data_dir)
    w = doc["member_weights"]
    if (doc["sampler"] != spec.as_dict() or list(doc["coordinates"]) != list(COORDINATES)
            or not isinstance(w, list) or not w or w[0] != member0(P)):
        raise ComputeError(STALE)
    try:
        vals = N.from_stored(doc)
    except (ValueError, TypeError, AttributeError):
        raise ComputeError(STALE) from None
    if vals["n_members"] != doc["n_members"] or list(vals["members"]) != list(PREDICTIONS):
        raise ComputeError(STALE)
    v = Values()
    for k in N.SUMMARY_KEYS:
        v.add(k, vals[k], UNITS[k])
    return Result(v, provenance={"file": f"data/forbes2011/{FILE}", "command": COMMAND})
