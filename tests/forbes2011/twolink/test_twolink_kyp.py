"""KYP matrices of the g(s) Z controllers from the spectral factor (twolink/kyp.py): the
re-optimized Table 4 designs of orders 3 and 5 (on the SPR boundary, where the LMI solver
cannot resolve the margin) are certified exactly, without changing the controller."""
import numpy as np
import pytest

from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink import kyp
from replicate.forbes2011.twolink.plant import j2

# (a [1/s], h) of the re-optimized Table 4 designs n = 3, 5 (position-noise family), rounded:
# inputs of the certificate, not checked results
DESIGNS = [(724.67858, [70.498885, -25.05827, 43.487175]),
           (312.86336, [36.364523, -11.949102, 17.987453, -11.181826, 20.636984])]
Z = np.array([[0.8, 0.1], [0.1, 1.3]])


@pytest.mark.parametrize("a, h", DESIGNS)
def test_spectral_kyp_certifies_the_boundary_designs(a, h):
    om = np.logspace(-4, 8, 2001)
    assert np.min(dz.ritz_re(a, h, om) * (1 + (om / a) ** 2)) < 1e-3 * np.max(np.abs(h)) / a  # near the boundary
    Ac, Bc, Cc, Pc = kyp.ritz_mimo_kyp(a, h, Z)
    assert np.min(np.linalg.eigvalsh(Pc)) > 0
    assert np.max(np.linalg.eigvalsh(Pc @ Ac + Ac.T @ Pc)) < 0
    np.testing.assert_allclose(Pc @ Bc, Cc.T, rtol=0, atol=1e-12 * np.abs(Cc).max())
    # the same transfer function as ritz_mimo (g(s) Z)
    A2, B2, C2 = dz.ritz_mimo(a, h, Z)
    for s in (1j * a, 10j * a, 0.1 * a):
        G1 = Cc @ np.linalg.solve(s * np.eye(Ac.shape[0]) - Ac, Bc)
        G2 = C2 @ np.linalg.solve(s * np.eye(A2.shape[0]) - A2, B2)
        np.testing.assert_allclose(G1, G2, rtol=1e-10)


def test_spectral_kyp_rejects_a_non_spr_controller():
    a, h = 300.0, [1.0, -3.0]  # Re g < 0 at high frequency
    Ag, Bg, Cg = dz.ritz_siso(a, h)
    with pytest.raises(dz.DesignError, match="positive real"):
        kyp.spectral_kyp(Ag, Bg, Cg, 1e-6 * a)


def test_spectral_kyp_rejects_a_stalled_order():
    """h_n = 0: the order-n realization has a pole-zero cancellation, P is singular."""
    a, h = 724.67858, [70.498885, -25.05827, 43.487175, 0.0]
    Ag, Bg, Cg = dz.ritz_siso(a, h)
    with pytest.raises(dz.DesignError):
        kyp.spectral_kyp(Ag, Bg, Cg, 1e-6 * a)


def _lyapunov_condition(A) -> float:
    """kappa_L = 2 ||A|| ||H|| (A^T H + H A = -I) of the diagonally balanced A: the relative condition of
    its Lyapunov equation (Hewer & Kenney, SIAM J. Control Optim. 26 (1988) 321-344), so u kappa_L bounds
    the relative error of a J2 from one Lyapunov solve there (core.h2.h2_balanced)."""
    from replicate.core.lti import diagonal_balance, lyap

    t = diagonal_balance(A)
    Ab = A * (t[None, :] / t[:, None])
    return 2 * np.linalg.norm(Ab, 2) * np.linalg.norm(lyap(Ab.T, -np.eye(len(Ab))), 2)


def test_embedding_keeps_J2_and_gradient(setup2):
    """The n = 5 design embedded in the full-order KYP coordinates (order 12) has the same J2,
    and the analytic gradient of the parameterization matches finite differences."""
    from replicate.core.h2 import closed_loop
    from replicate.core.j2opt import closed_loop_objective

    a, h = DESIGNS[1]
    Zs, Kp = np.array([[1.2, 0.2], [0.2, 0.9]]), np.array([[2.0, 0.1], [0.1, 1.5]])
    nx = setup2.lin["A"].shape[0]
    Ac, Bc, Cc, Pc = kyp.ritz_mimo_kyp(a, h, Zs)
    x = kyp.embed(Ac, Bc, Cc, Pc, Kp, nx)
    J_direct = j2(setup2.plant(Kp), *dz.ritz_mimo(a, h, Zs))
    build = kyp.build(setup2.lin, setup2.W, nx)
    obj = closed_loop_objective(build, partial_grad=kyp.partial_grad(setup2.lin, setup2.W, nx))
    J, g = obj.value_and_grad(x)
    # Each J2 is a balanced H2 norm from one Lyapunov solve, accurate to eps = u kappa_L (relative): kappa_L
    # ~ 2e10 on these 24-state loops (stiffnesses ~1e4 beside coordinates ~1e-3), eps ~ 2e-6. The two
    # realizations of the same G(s) agree to the sum of their eps (4e-8 measured)
    u = np.finfo(float).eps / 2
    eps = u * _lyapunov_condition(closed_loop(*build(x)).A)
    eps_direct = u * _lyapunov_condition(closed_loop(setup2.plant(Kp), *dz.ritz_mimo(a, h, Zs)).A)
    assert np.isfinite(J_direct) and J == pytest.approx(J_direct, rel=eps + eps_direct)
    # the scaled steepest-descent direction (entries of x up to ~1e3) and a central difference of relative
    # step 2e-3. Its error relative to g @ d: round-off 2 eps J / (2 step) = 4e-4 (the step must be large: at
    # 1e-5 this bound is 8e-2, and the measured noise of J2 alone, 2.5e-8 relative, moved the quotient by
    # 1e-3), plus the truncation step^2 |J'''| / 6, 1.3e-3 at step 1e-2 and quadratic in the step (1.2e-4 at
    # 3e-3): 5e-5 at 2e-3
    sc = np.maximum(1.0, np.abs(x))
    d = g * sc ** 2
    d *= np.max(np.abs(d / sc)) ** -1
    step = 2e-3
    value = closed_loop_objective(build).value
    fd = (value(x + step * d) - value(x - step * d)) / (2 * step)
    tol = eps * J / (step * abs(g @ d)) + 5e-5
    assert tol < 1e-3 and g @ d == pytest.approx(fd, rel=tol)


@pytest.mark.slow
def test_full_order_at_most_every_lower_order(twolink_results):
    """Issue 12, item 2: the full-order search runs from the embedded lower-order designs, so
    its J2 is <= the decoupled, every Table 4 order and the eq. (7) stage; each embedding keeps
    its design's J2 (same G(s), round-off of the realization) and the winner is one of them."""
    v = twolink_results["twolink_full_order"].values
    dec, t4 = twolink_results["twolink_decoupled"].values, twolink_results["table4"].values
    assert v["J2_le_every_lower_order"] and v["J2_le_eq7"]
    assert v["J2"] <= min([dec["J2"], v["J2_eq7"]] + list(t4["J2_optimized"])) * (1 + 1e-9)
    assert set(v["starts"]) >= {"eq7", "decoupled"} and v["winning_start"] in v["starts"]
    assert any(k.startswith("table4_n") for k in v["starts"])
    for s in v["starts"].values():
        assert s["J2_start"] == pytest.approx(s["J2_design"], rel=1e-6)
        assert s["J2_search"] <= s["J2_start"]
    assert v["J2"] == min(s["J2_search"] for s in v["starts"].values())
    assert v["spr_certified"] and v["closed_loop_stable"]


def test_kron_is_numpys_bit_for_bit():
    from replicate.forbes2011.twolink.controllers import kron

    rng = np.random.default_rng(5)
    for shapes in (((3, 3), (2, 2)), ((1, 4), (2, 2)), ((4, 1), (2, 3)), ((2, 5), (1, 1))):
        A, B = rng.standard_normal(shapes[0]) * 1e3, rng.standard_normal(shapes[1]) / 7
        assert np.array_equal(kron(A, B), np.kron(A, B)) and kron(A, B).shape == np.kron(A, B).shape
    assert np.array_equal(kron(np.arange(3.0), np.ones(2)), np.kron(np.arange(3.0), np.ones(2)))  # 1-D: numpy's
