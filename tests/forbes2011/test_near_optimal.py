"""The near-optimal set of the weight calibration (issue 27, item 4): the stored file
data/forbes2011/near_optimal.yaml is the registered sampler's set, member 0 is the DAG's
weights exactly, every member is within the tolerance, and the result refuses a stale file.
Nothing here re-evaluates the whole sample or re-runs a design search."""
import json
import math
import shutil

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from replicate.core import near_optimal as N
from replicate.forbes2011 import near_optimal as NO
from replicate.forbes2011.results import calibration as cal
from replicate.forbes2011.results import near_optimal as result
from replicate.params import load_yaml, near_optimal
from replicate.runtime.result import ComputeError

DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "forbes2011"

CALIBRATION_SUMMARY = DATA.parents[1] / "results" / "forbes2011" / "calibration" / "summary.json"


@pytest.fixture(scope="module")
def doc():
    return load_yaml(DATA / NO.FILE)


@pytest.fixture(scope="module")
def spec():
    return near_optimal(load_yaml(DATA / "parameters.yaml"), DATA / "parameters.yaml")


@pytest.fixture(scope="module")
def inputs(P):
    return NO.fit_inputs(P)


def test_the_file_is_the_registered_sampler(doc, spec):
    assert spec.as_dict() == {"tolerance": 0.10, "sampler": "sobol_local", "domain_decades": 1.0, "points": 16384,
                              "seed": 27, "predictions_on": 16, "axis_scale": 2.0}
    assert doc["sampler"] == spec.as_dict()
    assert doc["points_evaluated"] == spec.points
    assert doc["coordinates"] == list(NO.COORDINATES)
    assert set(N.SUMMARY_KEYS) <= set(doc) and set(doc) - set(N.SUMMARY_KEYS) == {NO.DIAGNOSTICS, NO.NUMERICS}


def test_member_0_is_the_weights_the_dag_designs_use(doc, P):
    # calibration designs every family under f.weights (families.design_set); the primary's are P.weights
    W = P.family(P.primary).weights
    assert doc["member_weights"][0] == {n: getattr(W, n) for n in NO.COORDINATES}
    assert NO.weights_of(P, doc["member_weights"][0]) == W == P.weights
    assert doc["member_sample"][0] is None


#: the stored objectives re-evaluated: 1e-9 on the kernel they were computed on; on another BLAS
#: kernel the channel norms (Lyapunov solutions) move by ~1e-10 relative and J*, a sum of squared
#: residuals of ~1e-2, by ~2e-9 (measured: OPENBLAS_CORETYPE=Haswell against the default kernel)
RTOL = 1e-9 if NO.numerics_label() == load_yaml(DATA / NO.FILE)[NO.NUMERICS] else 1e-7


def test_stored_objectives_are_the_calibrations(doc, inputs, P):
    # the objective is least_squares' cost of calibration.residuals (0.5 x sum of squares)
    w0 = doc["member_weights"][0]
    H, dH, J_pub = inputs
    r = cal.residuals(NO.log_weights(w0), H, dH, J_pub, cal.LAMBDA)
    assert math.isclose(doc["objective_optimum"], 0.5 * float(np.sum(r ** 2)), rel_tol=RTOL)
    assert doc["member_objective"][0] == doc["objective_optimum"]
    # member 0, two more members (if any) and the sample's best point
    picks = [0] + list(range(1, doc["n_members"]))[:2]
    for m in picks:
        assert math.isclose(NO.objective(doc["member_weights"][m], inputs), doc["member_objective"][m], rel_tol=RTOL)
    d = doc[NO.DIAGNOSTICS]
    J = NO.objective(d["objective_ratio_min_weights"], inputs)
    assert math.isclose(J / doc["objective_optimum"], d["objective_ratio_min"], rel_tol=2 * RTOL)


def test_members_are_the_sample_points_within_the_tolerance(doc, spec, P, inputs):
    J0 = doc["objective_optimum"]
    assert doc["n_members"] == len(doc["member_objective"]) == len(doc["member_weights"]) == len(doc["member_sample"])
    assert all(j <= (1 + spec.tolerance) * J0 for j in doc["member_objective"])
    idx = doc["member_sample"][1:]
    assert idx == sorted(idx) and len(set(idx)) == len(idx)
    # the points are the registered sample (regenerated: no objective evaluated). The local box's
    # axes come from the fit's Jacobian, so another BLAS kernel may move them in the last digits
    c, lo, hi = NO.domain(P, spec)
    x = NO.sample(P, spec, inputs)[0]
    for m, i in enumerate(idx, start=1):
        got = np.log10([doc["member_weights"][m][n] for n in NO.COORDINATES])
        assert_allclose(got, x[i], rtol=0, atol=1e-9)
    d = doc[NO.DIAGNOSTICS]
    i = d["objective_ratio_min_sample"]
    assert_allclose(np.log10([d["objective_ratio_min_weights"][n] for n in NO.COORDINATES]), x[i], rtol=0, atol=1e-9)
    # no sample point below the tolerance is left out: the best point is a member, or above it
    assert (i in idx) == (d["objective_ratio_min"] <= 1 + spec.tolerance)
    assert d["clipped_to_lower_bound"] == {n: int(np.sum(x[:, k] == lo)) for k, n in enumerate(NO.COORDINATES)}


def test_edges_and_spread_follow_from_the_members(doc, spec, P, inputs):
    c, lo, hi = NO.domain(P, spec)
    logs = np.array([np.log10([w[n] for n in NO.COORDINATES]) for w in doc["member_weights"]])
    _, t, h, V = NO.sample(P, spec, inputs)
    t_members = t[doc["member_sample"][1:]]
    bound = [f"{n} (bound)" for k, n in enumerate(NO.COORDINATES) if np.any(np.abs(logs[:, k] - lo) < 1e-12)
             or np.any(np.abs(logs[:, k] - hi) < 1e-12)]
    assert doc["edges"] == N.local_edges(t_members, h, V, NO.COORDINATES) + bound
    assert doc["spread"] == {k: N.spread(v) for k, v in doc["members"].items()}
    assert list(doc["members"]) == list(NO.PREDICTIONS)
    on = min(spec.predictions_on, doc["n_members"])
    for k, v in doc["members"].items():
        assert len(v) == on, k  # the first predictions_on members only: never "not computed"
        assert all(x is not None for x in v), k


def test_member_0_predictions_are_the_calibrations(doc, P, inputs):
    pred = {k: v[0] for k, v in doc["members"].items()}
    # cheap: the calibrated J2 at the printed controllers, as calibration computes J2_at_published
    at_pub = np.sqrt(inputs[0] @ cal.weight_vector(P.weights))
    assert_allclose([pred[f"J2_at_published_{n}"] for n in range(1, 6)], at_pub, rtol=RTOL, atol=0)
    if not CALIBRATION_SUMMARY.is_file():
        pytest.skip("results/forbes2011/calibration/summary.json not built: design predictions not compared")
    built = json.loads(CALIBRATION_SUMMARY.read_text())
    fam = built["values"]["families"][P.primary]
    d = fam["designs"]
    ours = [pred[f"J2_ritz_{n}"] for n in range(1, 6)] + [pred[k] for k in ("J2_third_order", "J2_full_order", "J2_h2")]
    theirs = d["ritz_J2"] + [d["third_order_J2"], d["full_order_J2"], d["h2_J2"]]
    assert pred["h2_is_spr"] == d["h2_is_spr"]
    from replicate.io.provenance import numerics_label
    if numerics_label(built["provenance"].get("numerics"), simd=True) == doc[NO.NUMERICS]:
        # the same kernel: the same code path gives the same numbers, bit for bit
        assert ours == theirs
        assert [pred[f"J2_at_published_{n}"] for n in range(1, 6)] == fam["J2_at_published"]
    else:  # another kernel: the searches agree to their stated resolution (core.decide.J2_BAND)
        from replicate.core.decide import J2_BAND
        assert_allclose(ours, theirs, rtol=J2_BAND, atol=0)


def test_result_returns_the_stored_summary(doc):
    r = result.compute({}, DATA)
    assert tuple(r.values) == N.SUMMARY_KEYS
    assert {k: r.values[k] for k in N.SUMMARY_KEYS} == {k: doc[k] for k in N.SUMMARY_KEYS}


def _copy(tmp_path):
    for f in ("parameters.yaml", NO.FILE):
        shutil.copy(DATA / f, tmp_path / f)
    return tmp_path


def _edit(path, fn):
    d = load_yaml(path)
    fn(d)
    path.write_text(yaml.safe_dump(d, sort_keys=False))


@pytest.mark.parametrize("edit", [
    lambda d: d["sampler"].__setitem__("seed", 28),
    lambda d: d["sampler"].__setitem__("points", 8192),
    lambda d: d["member_weights"][0].__setitem__("c_p", d["member_weights"][0]["c_p"] * (1 + 1e-12)),
    lambda d: d["members"]["J2_full_order"].append(1.0),
    lambda d: d.pop("spread"),
], ids=["seed", "points", "member0_weight", "lengths", "missing_key"])
def test_a_stale_file_is_refused_in_one_line(tmp_path, edit):
    data = _copy(tmp_path)
    _edit(data / NO.FILE, edit)
    with pytest.raises(ComputeError) as exc:
        result.compute({}, data)
    assert str(exc.value) == NO.STALE == (
        "data/forbes2011/near_optimal.yaml is stale: rerun python -m replicate.forbes2011.near_optimal")


def test_a_changed_criterion_makes_the_file_stale(tmp_path):
    data = _copy(tmp_path)
    _edit(data / "parameters.yaml", lambda d: d["near_optimal"]["tolerance"].__setitem__("value", 0.2))
    with pytest.raises(ComputeError, match="^data/forbes2011/near_optimal.yaml is stale: rerun"):
        result.compute({}, data)
    _copy(tmp_path)
    _edit(data / "parameters.yaml",
          lambda d: d["families"]["sets"][d["families"]["primary"]["value"]]["weights"].__setitem__("r", 0.0115))
    with pytest.raises(ComputeError, match="^data/forbes2011/near_optimal.yaml is stale: rerun"):
        result.compute({}, data)


def test_a_missing_file_is_one_line(tmp_path):
    shutil.copy(DATA / "parameters.yaml", tmp_path / "parameters.yaml")
    with pytest.raises(ComputeError, match="^data/forbes2011/near_optimal.yaml is missing: run python -m "
                                           r"replicate\.forbes2011\.near_optimal$"):
        result.compute({}, tmp_path)


def test_dump_round_trips(doc):
    text = NO.dump(doc).decode()
    assert text.startswith("# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2011.near_optimal")
    assert yaml.safe_load(text) == doc
