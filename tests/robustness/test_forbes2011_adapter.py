"""Forbes 2011 controllers of the sweep, read from a systems.json in the format of
replicate.forbes2011.evaluation.systems_object (here: an LQG design made by the test)."""
import json
from pathlib import Path

import numpy as np
import pytest

from replicate.core.result import ComputeError
from replicate.robustness.adapters import forbes2011 as ad


@pytest.fixture(scope="module")
def results(tmp_path_factory, root):
    """results/forbes2011/h2_optimal/systems.json with the LQG controller at Kp = 4 N/m."""
    from replicate.forbes2011.evaluation import systems_object
    from replicate.forbes2011.results.h2_optimal import lqg_J2
    from replicate.forbes2011.model import Model
    from replicate.forbes2011.params import load

    P = load(root / "data" / "forbes2011")
    M = Model(P.link, P.disc, P.mu, P.weights)
    J, (Ac, Bc, Cc) = lqg_J2(M, 4.0)
    out = tmp_path_factory.mktemp("results")
    f = out / "forbes2011" / "h2_optimal" / "systems.json"
    f.parent.mkdir(parents=True)
    f.write_text(json.dumps(systems_object(M.plant(4.0), 4.0, Ac, Bc, Cc)))
    return out, J


def test_reads_the_designed_controller_and_reproduces_its_J2(results, root):
    out, J = results
    ctx = ad.setup(Path(root) / "data", {"design": "h2_optimal"}, out)
    ev = ad.evaluate(ctx, ad.nominal(ctx))
    assert ev.alpha < 0
    # Model.plant builds the plant affine in Kp, the adapter directly: rounding only
    np.testing.assert_allclose(ev.cost, J, rtol=1e-8)


def test_tip_mass_perturbation_changes_the_loop(results, root):
    out, _ = results
    ctx = ad.setup(Path(root) / "data", {"design": "h2_optimal"}, out)
    nom = ad.nominal(ctx)
    heavy = ad.evaluate(ctx, dict(nom, m_tip=1.5 * nom["m_tip"]))
    assert heavy.alpha != ad.evaluate(ctx, nom).alpha


def test_missing_design_is_a_compute_error(tmp_path, root):
    with pytest.raises(ComputeError, match="no usable controller"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, tmp_path)
    with pytest.raises(ComputeError, match="no results directory"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, None)


def test_needs_names_the_result():
    assert ad.needs({"design": "full_order"}) == ("forbes2011/full_order/systems.json",)
