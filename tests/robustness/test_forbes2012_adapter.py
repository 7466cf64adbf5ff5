"""Forbes 2012 controllers of the sweep, read from margins/systems.json: plumbing against
replicate.forbes2012.design and the paper's Sec. V-E claims for the nominal model."""
import json
from pathlib import Path

import numpy as np
import pytest

from replicate.forbes2012 import design as D
from replicate.robustness.adapters import forbes2012 as ad


@pytest.fixture(scope="module")
def ctxs(root, tree):
    return {(c, r): ad.setup(Path(root) / "data", {"controller": c, "rate": r}, tree / "results")
            for c in ("h2", "hybrid") for r in ("filtered", "ideal")}


def test_nominal_plant_is_the_design_plant(ctxs):
    ctx = ctxs[("hybrid", "filtered")]
    _, pl = ad.plants(ctx, ad.nominal(ctx))
    ref = D.plants(ctx.P)
    for a, b in ((pl.g1, ref.g1), (pl.g1star, ref.g1star)):
        np.testing.assert_allclose(a.A, b.A, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(a.B, b.B, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(a.C, b.C, rtol=1e-12, atol=1e-12)


def test_stacked_plants_are_the_models(ctxs):
    """plant_batch of three samples: the closed loops of design.plants (modal reduction of the
    FE model) for each, both rates."""
    ctx = ctxs[("hybrid", "ideal")]
    nom = ad.nominal(ctx)
    P = {k: np.array([v, 1.1 * v, 0.93 * v]) for k, v in nom.items()}
    pb = ad.plant_batch(ctx, P)
    for rate in ("ideal", "filtered"):
        c = ctxs[("hybrid", rate)]
        A, B, C = ad.loop_stack(c, pb)
        for j in range(3):
            Ar, Br, Cr = ad.loop_matrices(c, {k: float(v[j]) for k, v in P.items()})
            for x, y in ((A[j], Ar), (B[j], Br), (C[j], Cr)):
                np.testing.assert_allclose(x, y, rtol=0, atol=1e-9 * np.abs(y).max())


def test_sec_VE_claims_on_the_nominal_model(ctxs):
    """g2* on g1 (derivative filter) is unstable, g2 on g1 stable; g2* on g1* stable."""
    ev = {k: ad.evaluate(c, ad.nominal(c)) for k, c in ctxs.items()}
    assert ev[("h2", "filtered")].alpha > 0 and ev[("h2", "filtered")].cost is None
    assert ev[("hybrid", "filtered")].alpha < 0 and ev[("hybrid", "filtered")].cost > 0
    assert ev[("h2", "ideal")].alpha < 0
    # the optimal H2 controller has the lower H2 cost on its own design plant
    assert ev[("h2", "ideal")].cost < ev[("hybrid", "filtered")].cost


def test_fast_filter_approaches_ideal_rate(ctxs):
    """With omega_f -> large the filtered loop's poles approach the ideal loop's (plus fast filter poles)."""
    ctx = ctxs[("h2", "filtered")]
    fast = dict(ad.nominal(ctx), omega_f=1e4, zeta_f=0.9)
    a_fast = ad.evaluate(ctx, fast).alpha
    a_ideal = ad.evaluate(ctxs[("h2", "ideal")], ad.nominal(ctx)).alpha
    np.testing.assert_allclose(a_fast, a_ideal, atol=0.05)


def test_perturbation_reaches_the_plant(ctxs):
    ctx = ctxs[("hybrid", "filtered")]
    nom = ad.nominal(ctx)
    base = ad.evaluate(ctx, nom)
    for key, factor in (("EI", 1.1), ("m_p", 1.1), ("omega_f", 0.9), ("hub_damping", 2.0)):
        assert ad.evaluate(ctx, dict(nom, **{key: nom[key] * factor})).alpha != base.alpha, key


def test_settings_checked():
    from replicate.params import ParameterError

    with pytest.raises(ParameterError, match="'rate' must be one of"):
        ad.check_settings({"controller": "h2", "rate": "exact"})
    with pytest.raises(ParameterError, match="'controller' must be one of"):
        ad.check_settings({"controller": "lqg", "rate": "ideal"})


def test_stale_design_is_a_compute_error(root, tree, tmp_path):
    from replicate.runtime.result import ComputeError

    doc = json.loads((tree / "results" / "forbes2012" / "margins" / "systems.json").read_text())
    doc["g1"]["A"][0][0] += 1.0
    f = tmp_path / "forbes2012" / "margins" / "systems.json"
    f.parent.mkdir(parents=True)
    f.write_text(json.dumps(doc))
    with pytest.raises(ComputeError, match="stale"):
        ad.setup(Path(root) / "data", {"controller": "hybrid", "rate": "filtered"}, tmp_path)
