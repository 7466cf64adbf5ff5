import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.runtime.result import ComputeError
from replicate.forbes2012 import design as D
from replicate.forbes2012.model import freqresp


def test_h2_controller_matches_python_control_lqr_lqe(P, design):
    control = pytest.importorskip("control")
    pl, g2s = design["pl"], design["g2s"]
    G = D.h2_generalized_plant(P, pl)
    K, _, _ = control.lqr(G.A, G.B2, G.C1.T @ G.C1, G.D12.T @ G.D12)
    Lk, _, _ = control.lqe(G.A, G.B1, G.C2, np.eye(G.B1.shape[1]), G.D21 @ G.D21.T)
    assert_allclose(g2s.C, K, rtol=1e-6)
    assert_allclose(g2s.B, Lk, rtol=1e-6)


def test_h2_riccati_cross_check(data_dir):
    from replicate.forbes2012.results.h2 import compute

    v = compute({}, data_dir).values
    assert v["riccati_X_rel_diff"] < 1e-8 and v["riccati_Y_rel_diff"] < 1e-8
    assert v["controller_stable"] is True
    assert v["D12tD12"] == pytest.approx(1e-2, rel=1e-12)
    assert v["D21D21t"] == pytest.approx(1e-4, rel=1e-12)


def test_butterworth(P):
    W = D.butterworth(4, 100.0)
    assert abs(freqresp(W, [1e-6])[0]) == pytest.approx(1.0, abs=1e-9)
    assert abs(freqresp(W, [100.0])[0]) == pytest.approx(2**-0.5, abs=1e-9)
    assert abs(freqresp(W, [1000.0])[0]) == pytest.approx(1e-4, rel=1e-3)  # -80 dB/decade


def test_objective_lyapunov_equals_frequency_integral(design):
    g2s, W, L, des = design["g2s"], design["W"], design["L"], design["des"]
    for C in (des.C, np.zeros(g2s.n_states), 0.5 * np.ravel(g2s.C)):
        J = D.objective(C, g2s.C, L)
        assert D.objective_integral(g2s, C, W) == pytest.approx(J, rel=1e-5)


def test_hybrid_solution_satisfies_constraints_without_grid(P, design):
    h = P.hybrid
    cert = D.certify(design["g2"], h.omega_c, h.gamma1)
    assert cert["delta2_certified"] and cert["gamma_certified"] and cert["stable"]
    assert cert["gamma1_gamma2"] < 1 and cert["delta2"] > 0
    # the optimum is not the H2 controller (it violates the gain constraint) and beats C = 0
    assert design["des"].J < D.objective(np.zeros(design["g2s"].n_states), design["g2s"].C, design["L"])
    assert not D.certify(design["g2s"], h.omega_c, h.gamma1)["gamma_certified"]


def test_socp_optimum_matches_the_papers_slsqp_route(P, design):
    """SLSQP with finite differences (per-frequency constraints, whitened objective) reaches
    the gridded SOCP's optimum on the same grid from above. The paper's scalar (non-smooth)
    constraints converge only sometimes: benchmarks/bench_forbes2012.py reports them."""
    h = P.hybrid
    g2s, L = design["g2s"], design["L"]
    kw = dict(delta_min=h.delta_min, gamma_margin=h.gamma_margin, points=h.grid_points, wmax=h.grid_max)
    socp = D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, **kw)
    s = D.hybrid_slsqp(g2s, L, h.omega_c, h.gamma1, constraints="vector", whiten=True, **kw)
    assert socp.J <= s.J * (1 + 1e-7)
    assert s.J == pytest.approx(socp.J, rel=1e-6)


def test_gkyp_design_against_a_dense_sweep_and_the_gridded_socp(P, design):
    """The design the DAG uses (one SDP, generalized KYP lemma) holds on a dense sweep and by
    the grid-free certificate; the gridded SOCP without back-off violates the true constraint
    between its grid points, so it is a relaxation (J below the exact optimum), and with its
    2 % back-off it is feasible but worse."""
    h = P.hybrid
    g2s, L, des = design["g2s"], design["L"], design["des"]
    assert h.design_method == "gkyp" and des.solver.startswith("GKYP")
    lo, hi = np.linspace(0.0, h.omega_c, 200001), np.logspace(np.log10(h.omega_c), 6, 200001)
    g2 = design["g2"]
    assert h.gamma1 * np.abs(freqresp(g2, hi)).max() <= 1.0
    assert freqresp(g2, lo).real.min() >= h.delta_min
    kw = dict(delta_min=h.delta_min, points=h.grid_points, wmax=h.grid_max)
    socp0 = D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, gamma_margin=0.0, **kw)
    socp = D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, gamma_margin=h.gamma_margin, **kw)
    g0 = D.controller_ss(g2s, socp0.C)
    assert h.gamma1 * np.abs(freqresp(g0, hi)).max() > 1.0
    assert not D.certify(g0, h.omega_c, h.gamma1)["gamma_certified"]
    assert socp0.J <= des.J <= socp.J
    assert des.J == pytest.approx(socp0.J, rel=1e-4)  # the grid relaxation converges to the exact optimum


def test_gkyp_infeasible_and_dc_constraint_fail_visibly(P, design):
    """An infeasible SDP never gives a number: a ComputeError carrying the solver's status and
    every retry (Clarabel often ends these SDPs with a numerical failure rather than a
    certificate; hybrid.claims then certifies infeasibility by the gridded relaxation)."""
    h = P.hybrid
    g2s = design["g2s"]
    with pytest.raises(ComputeError, match=r"GKYP SDP: solver CLARABEL returned status '(infeasible|None)"):
        D.hybrid_gkyp(g2s, design["L"], h.omega_c, h.gamma1, delta_min=10.0)
    dc = abs(float((g2s.C @ -np.linalg.solve(g2s.A, g2s.B))[0, 0]))
    with pytest.raises(ComputeError, match="GKYP SDP.*infeasible"):
        D.hybrid_gkyp(g2s, design["L"], h.omega_c, h.gamma1, delta_min=h.delta_min, dc_min=dc)
    with pytest.raises(ComputeError, match="SOCP.*status 'infeasible'"):
        D.hybrid_convex(g2s, design["L"], h.omega_c, h.gamma1, delta_min=h.delta_min, gamma_margin=0.0,
                        points=h.grid_points, wmax=h.grid_max, dc_min=dc)


def test_infeasible_constraint_set_fails_visibly(P, design):
    h = P.hybrid
    with pytest.raises(ComputeError, match="infeasible"):
        # Re g2 >= 10 below omega_c and |g2| <= 1/0.85 above it cannot both hold near omega_c
        D.hybrid_convex(design["g2s"], design["L"], h.omega_c, h.gamma1, delta_min=10.0,
                        gamma_margin=h.gamma_margin, points=100, wmax=h.grid_max)


def test_dc_gain_constraint_is_infeasible(P, design):
    g2s = design["g2s"]
    dc = abs(float((g2s.C @ -np.linalg.solve(g2s.A, g2s.B))[0, 0]))
    h = P.hybrid
    with pytest.raises(ComputeError, match="infeasible"):
        D.hybrid_convex(g2s, design["L"], h.omega_c, h.gamma1, delta_min=h.delta_min,
                        gamma_margin=h.gamma_margin, points=h.grid_points, wmax=h.grid_max, dc_min=dc)


def test_hybrid_controller_is_spr(P, design):
    assert D.certify(design["g2"], P.hybrid.omega_c, P.hybrid.gamma1)["spr"]
    w = np.logspace(-3, 5, 20001)
    assert freqresp(design["g2"], w).real.min() > 0


def test_dc_infeasibility_falls_back_on_the_gridded_relaxation(P, design, monkeypatch):
    """When the exact SDP does not certify infeasibility (a numerical failure), hybrid.claims
    certifies it by the gridded SOCP without back-off, a relaxation; it never counts a failed
    solve as infeasible."""
    from replicate.forbes2012 import hybrid_design as H

    real = D.hybrid_gkyp

    def flaky(*a, dc_min=None, **kw):
        if dc_min is not None:
            raise ComputeError("hybrid GKYP SDP: solver CLARABEL returned status 'None' (numerical failure)")
        return real(*a, **kw)

    monkeypatch.setattr(D, "hybrid_gkyp", flaky)
    d = design
    hc = H.claims(P, d["pl"], d["syn"])
    assert hc.values["dc_constraint_infeasible"] is True
    assert "gridded relaxation" in hc.dc_status and "status 'infeasible'" in hc.dc_status


def test_design_hybrid_returns_named_fields(P, design):
    """design_hybrid returns a frozen HybridSynthesis (not a tuple): g2*, the design, L, W and
    the hybrid controller g2 = {A*, B*, C, 0}; claims takes it whole."""
    import dataclasses

    from replicate.forbes2012 import hybrid_design as H

    syn = design["syn"]
    assert isinstance(syn, H.HybridSynthesis) and not isinstance(syn, tuple)
    assert [f.name for f in dataclasses.fields(syn)] == ["g2star", "design", "L", "W"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        syn.L = None
    assert syn.L.shape == (syn.g2star.n_states, syn.g2star.n_states) and syn.W.n_states == P.hybrid.filter_order
    g2 = syn.g2
    assert np.array_equal(g2.A, syn.g2star.A) and np.array_equal(g2.B, syn.g2star.B)
    assert np.array_equal(g2.C, np.atleast_2d(syn.design.C)) and not np.array_equal(g2.C, syn.g2star.C)
    assert syn.design.J == pytest.approx(D.objective(syn.design.C, syn.g2star.C, syn.L), rel=1e-6)
