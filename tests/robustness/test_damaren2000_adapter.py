"""Damaren 2000 closed loops of the sweep: the laws come from fig4's systems.json, the
adapter evaluates the paper's own model (replicate.damaren2000.model) of the perturbed
apparatus, and its costs agree with straightforward simulations."""
import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from replicate.core.lti import spectral_abscissa
from replicate.core.trajectories import periodic_quintic
from replicate.damaren2000 import model
from replicate.damaren2000 import params as dparams
from replicate.robustness.adapters import damaren2000 as ad

LOOPS = [("pd", False), ("adaptive", False), ("pd", True), ("adaptive", True)]


@pytest.fixture(scope="module")
def designs(tmp_path_factory, root):
    """results/damaren2000/fig4/systems.json, and one written at mu = 0.99 > mu*."""
    from replicate.damaren2000.results import fig4

    P = dparams.load(Path(root) / "data" / "damaren2000")
    out = {}
    for mu in (0.96, 0.99):
        r = tmp_path_factory.mktemp("results")
        f = r / "damaren2000" / "fig4" / "systems.json"
        f.parent.mkdir(parents=True)
        old, fig4.MU = fig4.MU, mu
        try:
            f.write_text(json.dumps(fig4.systems(P)))
        finally:
            fig4.MU = old
        out[mu] = r
    return out


@pytest.fixture(scope="module")
def make_ctx(designs, root):
    def make(law="pd", sampled=False, mu=0.96):
        return ad.setup(Path(root) / "data", {"law": law, "sampled": sampled}, designs[mu])

    return make


@pytest.mark.parametrize("law, sampled", LOOPS)
def test_nominal_plant_is_the_paper_model(root, monkeypatch, law, sampled, make_ctx):
    """The nominal sample is Table 1 of parameters.yaml, and its loop is built by the paper's
    model functions themselves (a spy on them sees the call), not by a copy in the adapter."""
    P = dparams.load(Path(root) / "data" / "damaren2000")
    name = "sampled_tracking_loop" if sampled else "tracking_loop"
    real, calls = getattr(model, name), []

    def spy(*args, **kw):
        calls.append(args)
        return real(*args, **kw)

    monkeypatch.setattr(model, name, spy)
    ctx = make_ctx(law, sampled)
    calls.clear()  # setup checks the stored loop against the model's
    c = P.controller
    assert ctx.apparatus == P.apparatus and ctx.trajectory == P.trajectory
    assert (ctx.gains.Kd, ctx.gains.Lambda, ctx.gains.mu) == (c.Kd, c.Lambda, 0.96)
    assert not sampled or (ctx.gains.Ts, ctx.gains.delay_samples) == (c.Ts, c.delay_samples)
    assert ad.nominal(ctx) == {k: getattr(P.apparatus, k) for k in ad.PARAMETERS}
    ad.evaluate(ctx, ad.nominal(ctx))
    assert len(calls) == 1 and calls[0][0] == P.apparatus and calls[0][1] == 0.96


@pytest.mark.parametrize("law, sampled", LOOPS)
def test_nominal_alpha_is_the_paper_models_closed_loop(root, law, sampled, make_ctx):
    """Value: alpha of the nominal sample is, to the bit, the spectral abscissa of the paper's
    regulation loops (model.pd_closed_loop / sampled_pd_closed_loop, eq. 41 with rho_d = 0).
    Undamped (nominal zeta = 0) the continuous loops are stable at mu = 0.96 < mu*, the sampled
    ones are not: sampling and the delay destabilize the undamped modes (Table 2's zeta)."""
    ctx = make_ctx(law, sampled)
    a, c = ctx.apparatus, dparams.load(Path(root) / "data" / "damaren2000").controller
    a_hat = a.M_t if law == "adaptive" else 0.0
    if sampled:
        Z = model.sampled_pd_closed_loop(a, 0.96, c.Kd, c.Lambda, c.Ts, a_hat, c.delay_samples, damped=True)
        ref = float(np.max(np.log(np.abs(np.linalg.eigvals(Z))))) / c.Ts
    else:
        ref = spectral_abscissa(model.pd_closed_loop(a, 0.96, c.Kd, c.Lambda, a_hat, damped=True))
    ev = ad.evaluate(ctx, ad.nominal(ctx))
    assert ev.alpha == ref
    assert (ev.alpha < 0) is (not sampled)
    assert (ev.cost is None) is sampled and (sampled or ev.cost > 0)


def test_sampled_parameters_reach_the_model(root, make_ctx):
    """A sampled J3 moves mu* = J3 / M_t (eq. 21) across mu = 0.96: the undamped continuous PD
    loop is stable for mu < mu* and unstable above (Sec. 3), so the perturbation reaches the plant."""
    ctx = make_ctx("pd")
    nom = dict(ad.nominal(ctx), zeta=0.0)
    a = ctx.apparatus
    J3_at = lambda m: m * (a.J1 + a.J2) / (1 - m)  # noqa: E731  (the J3 giving mu* = m)
    for mu_star, stable in ((0.95, False), (0.97, True)):
        plant = dict(nom, J3=J3_at(mu_star))
        assert ad.apparatus(ctx, plant).mu_star == pytest.approx(mu_star)
        assert (ad.evaluate(ctx, plant).alpha < 0) is stable


def test_nominal_stability_and_mu_star_boundary(root, make_ctx):
    """Continuous PD: stable at mu = 0.96 < mu* = 0.973, unstable at mu = 0.99 > mu* (Sec. 3)."""
    for mu, stable in ((0.96, True), (0.99, False)):
        ctx = make_ctx("pd", mu=mu)
        assert (ad.evaluate(ctx, ad.nominal(ctx)).alpha < 0) is stable


def test_tip_rms_continuous_against_fine_simulation(root, make_ctx):
    """Exact integral (exosystem + Van Loan doubling) vs an exact-discretization simulation
    on a 1e-4 s grid with the reference held at mid-step (second-order accurate)."""
    from scipy.linalg import expm

    ctx = make_ctx("adaptive")
    tr = ctx.trajectory
    A, G, c = ad.loop(ctx, ad.apparatus(ctx, dict(ad.nominal(ctx), zeta=0.01)))
    exact = ad.tip_rms_continuous(A, G, c, tr.T, tr.amplitude)
    h = 1e-4
    n = A.shape[0]
    E = expm(np.block([[A, np.eye(n)], [np.zeros((n, 2 * n))]]) * h)
    Ad, Bd = E[:n, :n], E[:n, n:]
    t = np.arange(int(round(2 * tr.T / h))) * h
    R = np.column_stack(periodic_quintic(t + h / 2, tr.T, tr.amplitude)) @ G.T @ Bd.T
    rho = periodic_quintic(t, tr.T, tr.amplitude)[0]
    x = np.zeros(n)
    e2 = np.empty(t.size)
    for k in range(t.size):
        e2[k] = (c @ x - rho[k]) ** 2
        x = Ad @ x + R[k]
    np.testing.assert_allclose(exact, math.sqrt(np.mean(e2)), rtol=2e-3)


def test_tip_rms_sampled_against_explicit_control_law(root, make_ctx):
    """The closed-loop matrix form vs a simulation that forms f[k] from measured outputs, on a
    plant built here from the matrices of eq. (40)."""
    from scipy.linalg import expm

    ctx = make_ctx("adaptive", sampled=True)
    ctx = replace(ctx, gains=replace(ctx.gains, delay_samples=0))
    cn, tr = ctx.gains, ctx.trajectory
    a = ad.apparatus(ctx, dict(ad.nominal(ctx), zeta=0.01))
    Z, G, c = ad.loop(ctx, a)
    fast = ad.tip_rms_sampled(Z, G, c, cn.Ts, tr.T, tr.amplitude)
    M, K = model.mass_matrix(a), model.stiffness_matrix(a)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)],
                  [-Minv @ K, -Minv @ model.damping_matrix(a, friction=False)]])
    B = np.vstack([np.zeros((3, 1)), Minv @ model.input_matrix()])
    rows = model.output_rows(ctx.mu)
    n = A.shape[0]
    E = expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * cn.Ts)
    Ad, Bd = E[:n, :n], E[:n, n:]
    r = np.concatenate([rows["rho_mu"], np.zeros(3)])
    nc = np.concatenate([rows["rho_nc"], np.zeros(3)])
    a_hat = a.M_t
    N = int(math.ceil(2 * tr.T / cn.Ts - 1e-9))
    rd, vd, ad_ = periodic_quintic(np.arange(N) * cn.Ts, tr.T, tr.amplitude)
    x = np.zeros(n)
    prev = 0.0
    err = []
    for k in range(N):
        rho = r @ x
        rate = (rho - prev) / cn.Ts
        s = (rate - vd[k]) + cn.Lambda * (rho - rd[k])
        f = a_hat * (ad_[k] - cn.Lambda * (rate - vd[k])) - cn.Kd * s
        err.append(nc @ x - rd[k])
        prev = rho
        x = Ad @ x + Bd[:, 0] * f
    np.testing.assert_allclose(fast, math.sqrt(np.mean(np.square(err))), rtol=1e-9)


def test_unstable_sample_has_no_cost(root, make_ctx):
    ctx = make_ctx("pd", mu=0.99)
    ev = ad.evaluate(ctx, ad.nominal(ctx))
    assert ev.alpha > 0 and ev.cost is None


def test_settings_checked(root):
    from replicate.params import ParameterError

    with pytest.raises(ParameterError, match="unknown key 'mu'"):
        ad.check_settings({"law": "pd", "sampled": False, "mu": 0.9})
    with pytest.raises(ParameterError, match="'sampled' must be"):
        ad.check_settings({"law": "pd", "sampled": 1})


def test_sampled_controller_entry_closes_to_the_loop(root):
    """fig4's discrete controller {A, B, C, D} around the ZOH plant gives the model's Z (u = -K y)."""
    from replicate.damaren2000.results import fig4
    from replicate.io.systems import matrices

    P = dparams.load(Path(root) / "data" / "damaren2000")
    a, c = P.apparatus, P.controller
    for delay in (0, 2):
        kp, kv, _ = model.pd_gains(c.Kd, c.Lambda, 0.0)
        Ak, Bk, Ck, Dk = matrices(fig4.sampled_controller(kp, kv, c.Ts, delay))
        Ad, Bd, C = model.discretize(a, 0.96, c.Ts)
        r = C[:1]
        n, m = Ad.shape[0], Ak.shape[0]
        # x[k+1] = Ad x - Bd (Ck xc + Dk r x), xc[k+1] = Ak xc + Bk r x
        Zk = np.block([[Ad - Bd @ Dk @ r, -Bd @ Ck], [Bk @ r, Ak]])
        Z = model.sampled_loop_matrix(Ad, Bd, C[0], kp, kv, c.Ts, delay)
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(Zk)), np.sort_complex(np.linalg.eigvals(Z)),
                                   rtol=1e-9, atol=1e-12)
        assert Zk.shape == Z.shape == (n + m, n + m)


def test_stale_or_malformed_design_is_a_compute_error(root, designs, tmp_path):
    from replicate.runtime.result import ComputeError

    f = tmp_path / "damaren2000" / "fig4" / "systems.json"
    f.parent.mkdir(parents=True)
    doc = json.loads((designs[0.96] / "damaren2000" / "fig4" / "systems.json").read_text())
    doc["pd"]["closed_loop"]["parameters"]["Kd"] = 0.7  # not the law the stored loop was built with
    f.write_text(json.dumps(doc))
    with pytest.raises(ComputeError, match="stale"):
        ad.setup(Path(root) / "data", {"law": "pd", "sampled": False}, tmp_path)
    del doc["pd"]["closed_loop"]["parameters"]["Lambda"]
    f.write_text(json.dumps(doc))
    with pytest.raises(ComputeError, match=r"pd\.closed_loop\.parameters\.Lambda"):
        ad.setup(Path(root) / "data", {"law": "pd", "sampled": False}, tmp_path)
    with pytest.raises(ComputeError, match="no usable controller"):
        ad.setup(Path(root) / "data", {"law": "pd", "sampled": False}, tmp_path / "nothing")


def test_bad_sample_is_a_one_line_parameter_error(root, make_ctx):
    """A non-physical sampled inertia stops in the Apparatus constructor, naming the key."""
    from replicate.params import ParameterError

    ctx = make_ctx()
    with pytest.raises(ParameterError, match="J2"):
        ad.evaluate(ctx, dict(ad.nominal(ctx), J2=-1.0))
