"""The stored near-optimal set of the H2 weight fit (issue 27, item 4; replicate.forbes2012.near_optimal).

The set is drawn by hand (a minute: an SDP per point); these tests hold the stored file to
the code and the parameters without redrawing it: member 0 is the fitted weights, carried
over; the sample is the registered one; re-evaluating members gives their stored objective
and predictions; and a stale file is refused in one line."""
import copy

import numpy as np
import pytest

from replicate.core import near_optimal as N
from replicate.forbes2012 import near_optimal as NO  # draw; check_stored and FILE are re-exported
from replicate.forbes2012 import weight_fit as W
from replicate.params import DATA_ROOT, load_yaml, near_optimal
from replicate.runtime.result import ComputeError

D = DATA_ROOT / "forbes2012"
DOC = load_yaml(D / NO.FILE)
SPEC = near_optimal(load_yaml(D / "parameters.yaml"), D / "parameters.yaml")
#: re-evaluation across BLAS kernels and solver builds: the SDP is solved to ~1e-8; margins move less than this
REL = 1e-5


def test_the_stored_set_is_the_registered_one(P):
    NO.check_stored(DOC, P, SPEC, D / NO.FILE)  # sampler as registered, member 0 = parameters.yaml h2
    assert DOC["points_evaluated"] == SPEC.points and DOC["member_sample"][0] is None
    samples = DOC["member_sample"][1:]
    assert samples == sorted(samples) and len(set(samples)) == len(samples)
    # every member lies in the registered box around the optimum, and is the sample point it claims to be
    pts = N.sobol_points(np.log10([P.h2.sigma_d, P.h2.q_p, P.h2.q_v]), SPEC.domain_decades, SPEC.points, SPEC.seed)
    for j, i in enumerate(samples, 1):
        w = [DOC["member_weights"][j][k] for k in NO.COORDINATES]
        assert np.allclose(np.log10(w), pts[i], rtol=0, atol=1e-12)
    J = np.array(DOC["member_objective"])
    assert (J <= (1 + SPEC.tolerance) * DOC["objective_optimum"]).all() and J[0] == DOC["objective_optimum"]


@pytest.mark.parametrize("j", [0, 2, -1])
def test_a_member_re_evaluates_to_what_is_stored(P, j):
    from replicate.forbes2012 import design as D2

    Ps = P.for_scaling(P.scaling.primary)
    w = [DOC["member_weights"][j][k] for k in NO.COORDINATES]
    f = W.features(Ps, D2.plants(Ps), w)
    J = sum(x * x for x in W.residuals(f).values())
    assert J == pytest.approx(DOC["member_objective"][j], rel=REL)
    for k in W.PREDICTIONS:
        stored = DOC["members"][k][j]
        assert (f[k] is None) == (stored is None), k
        if stored is not None:
            assert f[k] == pytest.approx(stored, rel=REL), k


@pytest.mark.parametrize("change, match", [
    (lambda d: d["sampler"].update(points=512), "is stale .*sampler"),
    (lambda d: d["member_weights"][0].update(q_p=1.0), "is stale .*member 0 has weights"),
    (lambda d: d.pop("spread"), "is stale .*its keys"),
])
def test_a_stale_file_is_refused_in_one_line(P, change, match):
    doc = copy.deepcopy(DOC)
    change(doc)
    with pytest.raises(ComputeError, match=match) as e:
        NO.check_stored(doc, P, SPEC, "near_optimal.yaml")
    assert "\n" not in str(e.value) and "rerun PYTHONPATH=src" in str(e.value)


def test_a_members_design_booleans_re_evaluate_to_what_is_stored(P):
    """The boolean rows that move with the weights (near_optimal.EXTRA), for one member other
    than the optimum, from its own designs."""
    from replicate.forbes2012 import design as D2

    Ps = P.for_scaling(P.scaling.primary)
    j = 2
    w = [DOC["member_weights"][j][k] for k in NO.COORDINATES]
    got = NO.member_predictions(Ps, D2.plants(Ps), w)
    assert got == {k: DOC["members"][k][j] for k in NO.EXTRA}
