"""Each erratum of data/forbes2012/errata.yaml: the printed version fails, the right one holds."""
import numpy as np
import pytest

from replicate.forbes2012 import design as D
from replicate.forbes2012 import model
from replicate.params import load_yaml


def test_errata_file_lists_e1_to_e6(data_dir):
    ids = [e["id"] for e in load_yaml(data_dir / "errata.yaml")]
    assert ids == ["E1", "E2", "E3", "E4", "E5", "E6"]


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
    from replicate.forbes2012.hybrid_parameters import omega_c_gamma1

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
