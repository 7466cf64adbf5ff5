"""Damaren 2000 closed loops of the sweep, cross-checked against replicate.damaren2000.model
and against straightforward simulations."""
import math
from pathlib import Path

import numpy as np
import pytest

from replicate.damaren2000 import model
from replicate.robustness.adapters import damaren2000 as ad


def _ctx(root, law="pd", sampled=False, mu=0.96):
    return ad.setup(Path(root) / "data", {"law": law, "sampled": sampled, "mu": mu})


@pytest.mark.parametrize("law", ["pd", "adaptive"])
def test_continuous_loop_matches_model(root, law):
    ctx = _ctx(root, law)
    a = ad.apparatus(dict(ctx.nominal, zeta=0.0))
    A_cl, _, _ = ad.continuous_loop(ctx, a)
    a_hat = a.M_t if law == "adaptive" else 0.0
    ref = model.pd_closed_loop(a, ctx.mu, ctx.Kd, ctx.Lambda, a_hat)
    np.testing.assert_allclose(A_cl, ref, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("law", ["pd", "adaptive"])
def test_sampled_loop_matches_model(root, law):
    ctx = _ctx(root, law, sampled=True)
    a = ad.apparatus(dict(ctx.nominal, zeta=0.0))
    Z, _, _ = ad.sampled_loop(ctx, a)
    a_hat = a.M_t if law == "adaptive" else 0.0
    ref = model.sampled_pd_closed_loop(a, ctx.mu, ctx.Kd, ctx.Lambda, ctx.Ts, a_hat, ctx.delay)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(Z)), np.sort_complex(np.linalg.eigvals(ref)),
                               rtol=1e-9, atol=1e-9)


def test_nominal_stability_and_mu_star_boundary(root):
    """Continuous PD: stable at mu = 0.96 < mu* = 0.973, unstable at mu = 0.99 > mu* (Sec. 3)."""
    for mu, stable in ((0.96, True), (0.99, False)):
        ctx = _ctx(root, "pd", mu=mu)
        assert (ad.evaluate(ctx, ctx.nominal).alpha < 0) is stable


def test_tip_rms_continuous_against_fine_simulation(root):
    """Exact integral (exosystem + Van Loan doubling) vs an exact-discretization simulation
    on a 1e-4 s grid with the reference held at mid-step (second-order accurate)."""
    from scipy.linalg import expm

    ctx = _ctx(root, "adaptive")
    a = ad.apparatus(dict(ctx.nominal, zeta=0.01))
    A, G, c = ad.continuous_loop(ctx, a)
    exact = ad.tip_rms_continuous(A, G, c, ctx.T, ctx.amplitude)
    h = 1e-4
    n = A.shape[0]
    E = expm(np.block([[A, np.eye(n)], [np.zeros((n, 2 * n))]]) * h)
    Ad, Bd = E[:n, :n], E[:n, n:]
    t = np.arange(int(round(2 * ctx.T / h))) * h
    R = np.column_stack(ad.quintic_reference(t + h / 2, ctx.T, ctx.amplitude)) @ G.T @ Bd.T
    rho = ad.quintic_reference(t, ctx.T, ctx.amplitude)[0]
    x = np.zeros(n)
    e2 = np.empty(t.size)
    for k in range(t.size):
        e2[k] = (c @ x - rho[k]) ** 2
        x = Ad @ x + R[k]
    np.testing.assert_allclose(exact, math.sqrt(np.mean(e2)), rtol=2e-3)


def test_tip_rms_sampled_against_explicit_control_law(root):
    """The closed-loop matrix form vs a simulation that forms f[k] from measured outputs."""
    from scipy.linalg import expm

    from dataclasses import replace

    ctx = replace(_ctx(root, "adaptive", sampled=True), delay=0)
    a = ad.apparatus(dict(ctx.nominal, zeta=0.01))
    Z, G, c = ad.sampled_loop(ctx, a)
    fast = ad.tip_rms_sampled(Z, G, c, ctx.Ts, ctx.T, ctx.amplitude)
    M, K = model.mass_matrix(a), model.stiffness_matrix(a)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ model.damping_matrix(a)]])
    B = np.vstack([np.zeros((3, 1)), Minv @ model.input_matrix()])
    rows = model.output_rows(ctx.mu)
    n = A.shape[0]
    E = expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * ctx.Ts)
    Ad, Bd = E[:n, :n], E[:n, n:]
    r = np.concatenate([rows["rho_mu"], np.zeros(3)])
    nc = np.concatenate([rows["rho_nc"], np.zeros(3)])
    a_hat = a.M_t
    N = int(math.ceil(2 * ctx.T / ctx.Ts - 1e-9))
    rd, vd, ad_ = ad.quintic_reference(np.arange(N) * ctx.Ts, ctx.T, ctx.amplitude)
    x = np.zeros(n)
    prev = 0.0
    err = []
    for k in range(N):
        rho = r @ x
        rate = (rho - prev) / ctx.Ts
        s = (rate - vd[k]) + ctx.Lambda * (rho - rd[k])
        f = a_hat * (ad_[k] - ctx.Lambda * (rate - vd[k])) - ctx.Kd * s
        err.append(nc @ x - rd[k])
        prev = rho
        x = Ad @ x + Bd[:, 0] * f
    np.testing.assert_allclose(fast, math.sqrt(np.mean(np.square(err))), rtol=1e-9)


def test_unstable_sample_has_no_cost(root):
    ctx = _ctx(root, "pd", mu=0.99)
    ev = ad.evaluate(ctx, ctx.nominal)
    assert ev.alpha > 0 and ev.cost is None


def test_settings_checked(root):
    from replicate.params import ParameterError

    with pytest.raises(ParameterError, match="unknown key 'gain'"):
        ad.check_settings({"law": "pd", "sampled": False, "mu": 0.9, "gain": 1})
    with pytest.raises(ParameterError, match="'sampled' must be"):
        ad.check_settings({"law": "pd", "sampled": 1, "mu": 0.9})
