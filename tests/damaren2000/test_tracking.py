"""Sampled tracking (Figs. 4-6); the errata of the tracking laws are in test_errata.py."""
from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core.trajectories import periodic_quintic
from replicate.damaren2000 import model, tracking
from replicate.damaren2000.params import load


@pytest.fixture(scope="module")
def P(damaren_data):
    return load(damaren_data)


@pytest.fixture(scope="module")
def a(P):
    return replace(P.apparatus, zeta=0.011)


def test_quintic_boundary_conditions():
    t = np.array([0.0, 1.0, 2.0])
    p, v, acc = periodic_quintic(t, 1.0, np.pi)
    assert_allclose(p, [0, np.pi, 0], atol=1e-12)
    assert_allclose(v, [0, 0, 0], atol=1e-12)
    assert_allclose(acc, [0, 0, 0], atol=1e-12)


def test_quintic_rate_is_derivative():
    t = np.linspace(0, 4, 40001)
    p, v, _ = periodic_quintic(t, 1.0, np.pi)
    assert_allclose(np.gradient(p, t)[1:-1], v[1:-1], atol=2e-3)


def test_feedforward_beats_pd(P, a):
    runs = {law: tracking.simulate(a, P.controller, P.trajectory, 0.96, law, 2) for law in ("pd", "ff")}
    pk = {k: tracking.steady_peak(r, r.tip_error, 2.0) for k, r in runs.items()}
    assert pk["ff"] < 0.5 * pk["pd"]


def test_adaptive_estimate_converges_to_Mt(P, a):
    run = tracking.simulate(a, P.controller, P.trajectory, 0.96, "adaptive", 4)
    _, final = tracking.time_constant(run.t, run.a_hat[:, 0], 2.0)
    assert_allclose(final / a.M_t, 1.0, atol=0.05)


def test_time_constant_of_exponential():
    t = np.linspace(0, 10, 10001)
    y = 2.0 * (1 - np.exp(-t / 0.5))
    tau, final = tracking.time_constant(t, y, 2.0)
    assert_allclose(final, 2.0, rtol=1e-3)
    assert_allclose(tau, 0.5, atol=2e-3)
    assert_allclose(tracking.time_constant_fit(t, y, 2.0), 0.5, atol=1e-3)


def test_unknown_law_and_bad_mu(P, a):
    with pytest.raises(ValueError, match="unknown law"):
        tracking.simulate(a, P.controller, P.trajectory, 0.5, "bogus", 1)
    with pytest.raises(ValueError, match="mu"):
        tracking.simulate(a, P.controller, P.trajectory, 1.5, "pd", 1)


def test_setup_is_a_frozen_record_of_named_fields(damaren_data):
    """tracking.setup returns a Setup (not a tuple): Table 1 (or a Table 2 row with the Table 1
    friction) with the calibrated zeta, the periods option and the period 2T."""
    import dataclasses

    from replicate.params import ParameterError

    P = load(damaren_data)
    st = tracking.setup({"periods": 3}, damaren_data, {"table2": {"zeta_calibrated": 0.0123}})
    assert isinstance(st, tracking.Setup) and not isinstance(st, tuple)
    assert [f.name for f in dataclasses.fields(st)] == ["params", "apparatus", "periods", "period"]
    assert st.params == P and st.apparatus == replace(P.apparatus, zeta=0.0123)
    assert st.periods == 3 and st.period == 2 * P.trajectory.T
    with pytest.raises(dataclasses.FrozenInstanceError):
        st.periods = 4
    row = tracking.setup({}, damaren_data, {"table2": {"zeta_calibrated": 0.01}}, row=1)
    assert row.periods == 5
    assert row.apparatus == replace(P.table2[1], b1=P.apparatus.b1, b3=P.apparatus.b3, zeta=0.01)
    with pytest.raises(ParameterError, match="option periods = 1"):
        tracking.setup({"periods": 1}, damaren_data, {"table2": {"zeta_calibrated": 0.01}})


@pytest.mark.parametrize("delay", [0, 1])
def test_sampled_tracking_loop_is_the_sampled_pd_law(P, a, delay):
    """model.sampled_tracking_loop (the robustness adapter's loop) iterated from rest gives the
    tip error of the sampled PD law tracking the quintic: tracking.simulate (no quantization,
    no friction) for delay 0, and the same law with its command held one sample for delay 1."""
    af = replace(a, b1=0.0, b3=0.0)
    c = replace(P.controller, delay_samples=delay)
    mu, periods = 0.96, 2
    Z, G, cz = model.sampled_tracking_loop(af, mu, c.Kd, c.Lambda, c.Ts, 0.0, delay, damped=True)
    run = tracking.simulate(af, c, P.trajectory, mu, "pd", periods, quantize=False)
    R = np.column_stack(periodic_quintic(run.t, P.trajectory.T, P.trajectory.amplitude))
    z, tip = np.zeros(Z.shape[0]), np.empty(run.t.size)
    for k in range(run.t.size):
        tip[k] = cz @ z
        z = Z @ z + G @ R[k]
    if delay == 0:
        expected = run.theta[:, 2]
    else:  # the same law, its torque applied one sample late
        Ad, Bd, C = model.discretize(af, mu, c.Ts, damped=True)
        x, prev, f_old, expected = np.zeros(6), 0.0, 0.0, np.empty(run.t.size)
        for k in range(run.t.size):
            expected[k] = C[1] @ x
            rho = C[0] @ x
            s = ((rho - prev) / c.Ts - R[k, 1]) + c.Lambda * (rho - R[k, 0])
            prev, f = rho, -c.Kd * s
            x, f_old = Ad @ x + Bd[:, 0] * f_old, f
    assert_allclose(tip, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    assert np.abs(tip - R[:, 0]).max() > 1e-3  # a nontrivial tracking error is compared
