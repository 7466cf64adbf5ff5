"""Each erratum of data/forbes2012/errata.yaml: the printed version fails, the right one holds."""
import numpy as np
import pytest

from replicate.core.lti import poles
from replicate.forbes2012 import design as D
from replicate.forbes2012 import model
from replicate.params import load_yaml


def test_errata_file_lists_e1_to_e6(data_dir):
    ids = [e["id"] for e in load_yaml(data_dir / "errata.yaml")]
    assert ids == ["E1", "E2", "E3", "E4", "E5", "E6", "E7", "E8", "E9"]


def test_e1_printed_lyapunov_equation_does_not_give_the_objective(design):
    g2s, W, des = design["g2s"], design["W"], design["des"]
    J_int = D.objective_integral(g2s, des.C, W)
    J_right = D.objective(des.C, g2s.C, D.objective_matrix(g2s, W))
    J_printed = D.objective(des.C, g2s.C, D.objective_matrix_printed(g2s, W))
    assert J_right == pytest.approx(J_int, rel=1e-5)
    assert abs(J_printed - J_int) > 0.5 * J_int


def test_e2_printed_transpose_is_not_defined(design):
    L = design["L"]
    d = np.atleast_2d(design["des"].C - np.ravel(design["g2s"].C))  # 1 x n row
    with pytest.raises(ValueError):
        d.T @ L @ d  # printed (C - C*)^T L (C - C*): (n x 1)(n x n)
    assert (d @ L @ d.T).shape == (1, 1)


def test_e3_printed_geometry_does_not_give_19_5(P):
    w = model.natural_frequencies(P.beam_printed(), 1)[0]
    assert abs(w - 19.5) > 20.0
    assert model.natural_frequencies(P.beam(), 1)[0] == pytest.approx(19.5, abs=1e-4)


def test_e4_mu_0_6_is_not_passive(P):
    for b in (P.beam_printed(), P.beam()):
        assert model.modal_residues(b, 0.6)[1] < 0
        assert model.mu_passive_limits(b, 1)[0] < 0.6


def test_e5_gamma1_needs_the_torque_input(P):
    from replicate.forbes2012.results.hybrid_parameters import omega_c_gamma1

    w = np.logspace(-2, 4, 6001)
    # printed u = tau / J_theta: gamma1 an order of magnitude below 0.85 (hub damping refitted)
    from replicate.core.hybrid import passivity_loss_frequency
    from scipy.optimize import brentq

    def wc(bh, lever):
        g1 = D.plants(P, hub_damping=bh, input_lever=lever).g1
        return passivity_loss_frequency(g1.A, g1.B, g1.C, g1.D, w)

    bh = brentq(lambda x: wc(x, None) - 8.25, 0.05, 1.0, xtol=1e-8)
    _, g_printed, _ = omega_c_gamma1(D.plants(P, hub_damping=bh, input_lever=None).g1, w)
    _, g_used, _ = omega_c_gamma1(D.plants(P).g1, w)
    assert g_printed < 0.2 * 0.85
    assert g_used == pytest.approx(0.85, rel=0.15)


def test_e6_the_constraint_is_the_one_stated_before(paper_text):
    """The garbled chain and the constraint stated two sentences earlier, in the text we hold
    (skipped where the paper text is not beside the checkout)."""
    t = paper_text("forbes2012_hybrid_passivity.txt")
    assert r"|g_2(j0)| \geq |g_2(j0)| \geq |g_2(j0)|" in t  # printed (as extracted)
    assert r"$|g_2(j0)| \ge |g_2^{\star}(j0)|$" in t  # the constraint as stated
    # the same paragraph renders g_2 as q_2 (OCR): the garbling may be the extraction's
    par = t[t.index("It is unfortunate that the optimal hybrid controller"):]
    par = par[:par.index("Picking different")]
    assert par.count("q_2") == 6


def test_e7_printed_output_is_not_the_rate_of_rho_mu(P):
    """rho_mu' of the model is d/dt of eq. (4)'s rho_mu; the printed J_theta theta + mu J_e q_e' is not."""
    d = model.plant(P.beam(), P.loop.mu, P.loop.Kp, P.calibrated.modal_damping, P.loop.n_modes,
                    P.calibrated.hub_damping, P.loop.input_lever)
    A, out = d["gp"].A, d["out"]
    Jt = P.link.length
    x = np.random.default_rng(0).normal(size=A.shape[0])
    rate = out["rho_mu"] @ (A @ x)  # d rho_mu / dt along the unforced dynamics
    assert out["rho_mu_dot"] @ x == pytest.approx(rate, rel=1e-12)
    printed = Jt * (out["theta"] @ x) + P.loop.mu * ((out["rho_dot"] - Jt * out["theta_dot"]) @ x)
    assert abs(printed - rate) > 0.1 * abs(rate)


def test_e8_epsilon_bar_is_delta_bar_over_kappa_squared(P, design):
    """Re g >= delta on the passive band implies Re g >= delta-bar + (delta-bar / kappa^2) |g|^2
    with delta-bar = delta / 2 and kappa = sup |g| there (the step of Sec. III-B, with kappa)."""
    from replicate.forbes2012.model import freqresp

    w = np.linspace(0.0, P.hybrid.omega_c, 20001)
    g = freqresp(design["g2"], w)
    delta, kappa = g.real.min(), np.abs(g).max()
    dbar = delta / 2
    assert delta > 0
    assert np.all(g.real >= dbar + dbar / kappa**2 * np.abs(g) ** 2 - 1e-12)


def test_e9_kp_loop_lowers_the_first_mode(P):
    """19.5 is fitted as the free mode; with the Kp loop closed the model's resonance falls
    below it, so 'free 19.5, loop-closed 19.6' is not what the model gives."""
    free = model.natural_frequencies(P.beam(), 1)[0]
    loop = np.sort(np.abs(poles(D.plants(P).g1star)))[2]  # rigid pair first, then mode 1
    assert free == pytest.approx(19.5, abs=1e-4)
    assert loop < free and abs(loop - 19.6) > 0.05
