import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.results import twolink_decoupled as decoupled
from replicate.forbes2011.twolink import controllers as dz
from replicate.io.tables import jsonable


@pytest.fixture(scope="module")
def dec_design(setup2):
    r = decoupled.optimize(setup2)
    p1, p2, Kp = dz.decoupled_params(r.x)
    return r, Kp, dz.decoupled_ss(p1, p2)


def test_systems_json_reload_recomputes_J2(setup2, dec_design):
    """systems.json (plain nested lists) reloaded; J2 recomputed by the controllability
    Gramian, tr(C W_c C^T), independent of the optimizer's observability-Gramian path."""
    from scipy.linalg import solve_continuous_lyapunov

    r, Kp, (Ac, Bc, Cc) = dec_design
    doc = json.loads(json.dumps(jsonable(evaluation.systems_entry(setup2.plant(Kp), Kp, Ac, Bc, Cc))))
    cl = {k: np.array(v) for k, v in doc["closed_loop"].items()}
    Wc = solve_continuous_lyapunov(cl["A"], -cl["B"] @ cl["B"].T)
    assert_allclose(np.sqrt(np.trace(cl["C"] @ Wc @ cl["C"].T)), r.J2, rtol=1e-7)
    # and the closed loop is rebuilt from the plant and controller blocks of the same file
    from replicate.io.systems import matrices, split_plant

    p = split_plant(doc["plant"])
    Ac, Bc, Cc, _ = matrices(doc["controller"])
    A = np.block([[p.A, -p.B2 @ Cc], [Bc @ p.C2, Ac]])
    assert_allclose(A, cl["A"], rtol=1e-14, atol=0)


def test_decoupled_design_spr_and_stable(setup2, dec_design):
    r, Kp, (Ac, Bc, Cc) = dec_design
    cert = evaluation.certify(Ac, Bc, Cc, setup2.plant(Kp))
    assert cert["spr_certified"] and cert["closed_loop_stable"] and cert["kyp_solver"] == "CLARABEL"
    assert r.J2 < 5538.3361  # far below the printed optimum (see published.yaml, twolink_decoupled)


def test_certify_rejects_non_spr():
    # g(s) = (s - 1)/((s + 1)(s + 2)) has Re g(0) < 0
    Ac = np.array([[0.0, 1.0], [-2.0, -3.0]])
    Bc = np.array([[0.0], [1.0]])
    Cc = np.array([[-1.0, 1.0]])
    cert = evaluation.certify(Ac, Bc, Cc)
    assert not cert["spr_frequency"] and not cert["spr_certified"]


def test_model_result(tmp_path):
    from pathlib import Path

    from replicate.forbes2011.results import twolink_model

    v = twolink_model.compute({}, Path(__file__).resolve().parents[3] / "data" / "forbes2011").values
    assert_allclose(v["tip_theta_b"], [0.8365, -0.4830], atol=5e-5)
    assert v["table3_consistent_w_5mm"] and not v["table3_consistent_as_printed"]
    assert v["mu1_not_passive"]
    assert -0.01 < v["passivity_mu08_residue_ratio_min"] < 0
    # the large-payload limit of ref. [20]: a 10x payload is closer to passive
    assert abs(v["passivity_mu08_residue_ratio_min_payload_x10"]) < abs(v["passivity_mu08_residue_ratio_min"])
    assert v["energy_relative_drift"] < 1e-2
