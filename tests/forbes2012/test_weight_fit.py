"""The H2 weights in parameters.yaml are a local optimum of the objective of
replicate.forbes2012.weight_fit (issue 13): no point of a small neighbourhood is better."""
import itertools

import numpy as np
import pytest

from replicate.forbes2012 import weight_fit as F

STEP = 0.05  # in log weight: +/- 5 %
REL = 1e-3  # a neighbour must not be better by more than 0.1 % (the search stops at fatol 1e-4, xatol 1e-3)


def _weights(P, scaling):
    Ps = P.for_scaling(scaling)
    return Ps, np.array([Ps.h2.sigma_d, Ps.h2.q_p, Ps.h2.q_v])


@pytest.mark.parametrize("scaling", F.SCALINGS)
def test_weights_are_a_local_optimum(P, scaling):
    from replicate.forbes2012 import design as D

    Ps, w = _weights(P, scaling)
    src = "other" if scaling == P.scaling.other else "primary"
    if src == "other" and np.allclose(w, [P.h2.sigma_d, P.h2.q_p, P.h2.q_v]):
        pytest.fail(f"{scaling}: the other scaling still carries the primary's weights (not fitted)")
    pl = D.plants(Ps)
    J = F.objective(Ps, pl, w)
    for k, sgn in itertools.product(range(3), (-1.0, 1.0)):
        x = np.log(w)
        x[k] += sgn * STEP
        Jn = F.objective(Ps, pl, np.exp(x))
        assert Jn >= J * (1 - REL), (scaling, k, sgn, Jn, J)


def test_bad_input_is_an_error_never_a_number(P):
    """A fit target naming a key that is not a feature, negative or non-finite weights."""
    from replicate.params import ParameterError

    f = {k: 1.0 for k in F.FIT_TARGETS}
    assert set(F.residuals(f)) == set(F.FIT_TARGETS)
    f["h2_g1star_gm_db"] = None  # a feature the design lacks costs MISSING
    assert F.residuals(f)["h2_g1star_gm_db"] == F.MISSING
    f.pop("h2_g1star_gm_db")
    with pytest.raises(KeyError, match="fit target 'h2_g1star_gm_db' is not a feature"):
        F.residuals(f)
    for w in ([-1.0, 1.0, 1.0], [1.0, np.nan, 1.0], [1.0, 1.0, -0.1]):
        with pytest.raises(ParameterError, match="weights"):
            F.objective(P, None, w)


def test_every_fit_target_is_a_feature(P):
    from replicate.forbes2012 import design as D

    f = F.features(P, D.plants(P), [P.h2.sigma_d, P.h2.q_p, P.h2.q_v])
    assert set(F.FIT_TARGETS) <= set(f) and set(F.PREDICTIONS) <= set(f)


def test_parameters_carry_the_stored_fit_and_the_criterion_count(P, data_dir):
    """parameters.yaml holds weight_fit.yaml's weights; the count behind the primary scaling
    (targets within one scale unit, parameters.yaml scaling) is the run's."""
    from replicate.forbes2012 import design as D
    from replicate.params import load_yaml

    fit = load_yaml(data_dir / "weight_fit.yaml")
    text = " ".join((data_dir / "parameters.yaml").read_text().split())
    counts = {}
    for sc in F.SCALINGS:
        Ps, w = _weights(P, sc)
        np.testing.assert_allclose(w, [fit[sc]["sigma_d"], fit[sc]["q_p"], fit[sc]["q_v"]], rtol=1e-8)
        r = F.residuals(F.features(Ps, D.plants(Ps), w))
        counts[sc] = sum(abs(x) <= 1.0 for x in r.values())
        assert fit[sc]["objective"] == pytest.approx(sum(x * x for x in r.values()), rel=1e-6)
        src = "weight_fit (u = tau), objective" if sc == "tau" else "weight_fit (u = tau / J_theta), objective"
        assert f"{src} {fit[sc]['objective']:.4g}" in text
    n = len(F.FIT_TARGETS)
    assert f"{counts['tau']} of {n} targets within one scale unit under either scaling" in text
    assert counts["tau"] == counts["tau_over_J_theta"] and P.scaling.primary == "tau"  # a tie keeps u = tau
