"""Sequential-LMI SPR-constrained H2 synthesis (replicate.synthesis, issue 15)."""
import json

import numpy as np
import pytest

from replicate.runtime.result import ComputeError
from replicate.synthesis import design
from replicate.synthesis.results import forbes2011_spr_h2 as mod
from replicate.synthesis.lmi import J2_and_gradient, lmi_residuals, synthesize, synthesize_qn


@pytest.fixture(scope="module")
def setup(root):
    P, M = design.load_model(root / "data" / "forbes2011")
    Jb, Kp, K = design.lower_bound(M)
    loop, _ = design.make_loop(M, Kp)
    return M, loop, Jb, Kp, design.cold_start(loop, M, Kp, K)


def test_cold_start_is_certified_spr_and_above_bound(setup):
    M, loop, Jb, Kp, v0 = setup
    c = design.certify(loop, v0)
    assert c["certified"], c
    assert loop.J2(v0) > Jb


def test_modal_rescaling_keeps_J2(setup):
    """J2 of the rescaled affine loop equals the forbes2011 closed loop's J2."""
    from replicate.core.h2 import closed_loop, h2_norm

    M, loop, Jb, Kp, v0 = setup
    Ac, Bc, Cc, Kp0 = loop.unpack(v0)
    cl = closed_loop(M.plant(Kp0), Ac, Bc, Cc)
    np.testing.assert_allclose(loop.J2(v0), h2_norm(cl.A, cl.B, cl.C), rtol=1e-9)


def test_iterations_decrease_and_stay_certified(setup):
    M, loop, Jb, Kp, v0 = setup
    res = synthesize(loop, v0, max_iter=2, certify=lambda v: design.certify(loop, v)["certified"])
    h = res.J2_history
    assert all(b <= a for a, b in zip(h, h[1:]))
    assert h[-1] < h[0]
    assert h[-1] >= Jb
    assert design.certify(loop, res.v)["certified"]
    np.testing.assert_allclose(loop.J2(res.v), h[-1], rtol=1e-12)


def test_quasi_newton_steps_decrease_and_stay_spr(setup):
    M, loop, Jb, Kp, v0 = setup
    res = synthesize_qn(loop, v0, max_iter=15)
    h = res.J2_history
    assert len(h) > 5
    assert all(b <= a for a, b in zip(h, h[1:]))
    assert Jb <= h[-1] < h[0]
    Ac = loop.unpack(res.v)[0]
    assert np.linalg.eigvalsh(Ac + Ac.T).max() < 0
    assert design.certify(loop, res.v)["certified"]


def test_gradient_matches_finite_differences(setup):
    M, loop, Jb, Kp, v0 = setup
    J, g = J2_and_gradient(loop, v0)
    e = np.random.default_rng(0).standard_normal(loop.nv) * 1e-4 * np.maximum(np.abs(v0), 1.0)
    fd = 0.5 * (loop.J2(v0 + e) - loop.J2(v0 - e))
    np.testing.assert_allclose(g @ e, fd, rtol=1e-4)


def test_wrong_controller_fails_certification(setup):
    """A controller pole moved across the imaginary axis fails the built-in certificate,
    the independent KYP solve and the closed-loop check."""
    M, loop, Jb, Kp, v0 = setup
    Ac, b, _, Kp0 = loop.unpack(v0)
    w_max = np.abs(np.linalg.eigvals(Ac)).max()
    bad = loop.pack(Ac + 1.5 * w_max * np.eye(Ac.shape[0]), b, Kp0)
    c = design.certify(loop, bad)
    assert not c["certified"]
    assert c["max_eig_Ac_sym"] > 0


def test_wrong_sign_controller_fails_kyp():
    """Cc = -b^T (a sign flipped) is not positive real: the KYP LMI is infeasible."""
    from replicate.core.passivity import kyp_certificate

    Ac = -np.diag([1.0, 10.0])
    b = np.array([[1.0], [2.0]])
    assert kyp_certificate(Ac, b, b.T).feasible
    assert not kyp_certificate(Ac, b, -b.T).feasible


def test_unusable_solver_is_a_compute_error(setup):
    """Every SDP failing (a solver that cannot do SDPs) is a ComputeError with its message."""
    M, loop, Jb, Kp, v0 = setup
    with pytest.raises(ComputeError, match="every SDP of the first iteration failed"):
        synthesize(loop, v0, max_iter=1, solver="OSQP")


def test_unstable_start_is_a_compute_error(setup):
    M, loop, Jb, Kp, v0 = setup
    Ac, b, _, Kp0 = loop.unpack(v0)
    with pytest.raises(ComputeError, match="does not stabilize"):
        synthesize(loop, loop.pack(-Ac, b, Kp0), max_iter=1)


def test_lmi_residuals():
    assert lmi_residuals(np.eye(2), -np.eye(2), 1e-9) == 0.0
    assert lmi_residuals(np.diag([1.0, -0.1]), -np.eye(2), 1e-9) == pytest.approx(0.1)
    assert lmi_residuals(np.eye(2), np.diag([-1.0, 0.5]), 0.0) == pytest.approx(0.5)


def test_summary_if_built(root):
    """The hand-run summary (python -m replicate.synthesis), when present, keeps the
    issue's keys and its invariants: certified, non-increasing, between bound and start."""
    p = root / "results" / "synthesis" / "forbes2011_spr_h2" / "summary.json"
    if not p.is_file():
        pytest.skip("results/synthesis/forbes2011_spr_h2 not built")
    s = json.loads(p.read_text())
    assert s["status"] == "ok", s["message"]
    v = s["values"]
    for k in ("J2_certified", "J2_certified_warm", "certified", "J2_lower_bound", "J2_best_nlp", "J2_paper_best",
              "iterations", "J2_history", "twolink_J2_certified", "twolink_J2_best_nlp"):
        assert k in v
    assert v["certified"] and v["nonincreasing"] and v["crosscheck_passed"]
    assert v["cold_within_goal"] == (v["J2_certified"] <= v["J2_best_nlp"] * (1 + mod.GOAL_REL))
    assert v["J2_lower_bound"] <= v["J2_certified"] <= v["J2_history"][0]
    assert v["J2_certified_warm"] <= v["J2_best_nlp"] * (1 + 1e-12) or v["best_nlp_design"] != "full_order"
    assert v["twolink_J2_certified"] is None and v["twolink_J2_best_nlp"] is None
