"""Each erratum of data/damaren2000/errata.yaml: the printed form fails, the corrected one
holds. errata.yaml names these functions in its ``test:`` fields."""
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.damaren2000 import model, tracking
from replicate.damaren2000.params import load
from replicate.params import load_yaml
from replicate.testing import Published

DATA = Path(__file__).resolve().parents[2] / "data" / "damaren2000"
ZETA = 0.0115  # about the calibrated damping (table2: zeta_calibrated)


@pytest.fixture(scope="module")
def P():
    return load(DATA)


@pytest.fixture(scope="module")
def a(P):
    return replace(P.apparatus, zeta=ZETA)


#: every erratum names a test function of this file, and it exists (the shared harness's check)
test_every_erratum_names_a_test_here = Published("damaren2000").errata_test()


def test_eq41_printed_adaptation_sign_diverges(P, a):
    """Eq. (41) as printed (a_hat' = +Gamma W s) drives the estimate away; the sign of
    eqs. (37)/(39) tracks."""
    right = tracking.simulate(a, P.controller, P.trajectory, 0.96, "adaptive", 3)
    printed = tracking.simulate(a, P.controller, P.trajectory, 0.96, "adaptive", 3, gamma_sign=+1.0)
    ok = tracking.steady_peak(right, right.tip_error, 2.0)
    bad = tracking.steady_peak(printed, printed.tip_error, 2.0)
    assert ok is not None and ok < 0.05
    assert bad is None or bad > 10 * ok


def test_omega2_inconsistent_with_table1(P):
    """Table 1 gives 132.2 Hz, not 113 Hz within the stated 1 %; 113 Hz needs J2 = 0.011
    g m^2, with omega_1 and mu* unchanged at the printed digits: both readings are
    self-consistent, the printed pair is not."""
    from scipy.optimize import brentq

    a = P.apparatus
    f = model.natural_frequencies(a) / (2 * np.pi)
    assert abs(f[0] - 8.3) <= 0.083
    assert abs(f[1] - 113.0) > 0.01 * 113.0
    assert_allclose(f[1], 132.2, atol=0.05)
    J2 = brentq(lambda j: model.natural_frequencies(replace(a, J2=j))[1] / (2 * np.pi) - 113.0, 1e-7, 1e-3)
    assert round(J2 * 1e3, 3) == 0.011
    b = replace(a, J2=J2)
    assert abs(model.natural_frequencies(b)[0] / (2 * np.pi) - 8.3) <= 0.083
    assert round(b.mu_star, 3) == 0.973


def test_eq21_text_sign(P):
    """Small rate feedback u = -eps rho_mu' over mu from 0 to 1.2 (step 0.01): mode 1 is stable
    exactly where Y_mu = 1 - mu/mu* > 0 (the text prints Y_mu < 0 for mu < mu*, which holds at
    no such mu), and mode 2, the text's "all of them", stays stable above mu* up to its own
    limit (model mu_passive_limits[1] = 1.027)."""
    from replicate.damaren2000.results.model import SEC3_MU, small_rate_feedback

    a = P.apparatus
    lim1, lim2 = model.mu_passive_limits(a)
    checked = 0
    for mu in SEC3_MU:
        if a.mu_star <= mu <= lim1:  # between mu* and the exact limit (0.9732-0.9734): no grid point
            continue
        Y = 1 - mu / a.mu_star
        re1, re2 = small_rate_feedback(a, mu)
        assert (re1 < 0) == (Y > 0), mu
        if mu < a.mu_star:
            assert not Y < 0  # the printed "(Y_mu < 0)" for mu < mu*
        assert (re2 < 0) == (mu < lim2), mu
        checked += 1
    assert checked == len(SEC3_MU)
    assert [m for m in SEC3_MU if a.mu_star < m < lim2] == [0.98, 0.99, 1.0, 1.01, 1.02]


def test_eq35_a_tilde_definition(P, a):
    """Eqs. (32) and (35): u - u_d = W a~ + u_bar with a~ = a_hat - a, which the adaptive run
    drives to zero on average. The printed definition a~ = a~ - a, applied as written to that
    a~, shifts it by -a = -M_t at every sample: the identity then fails by W M_t and the
    'error' settles at -M_t instead of 0."""
    c, traj = P.controller, P.trajectory
    run = tracking.simulate(a, c, traj, 0.96, "adaptive", 3)
    M_t = a.M_t
    a_hat = run.a_hat[:, 0]
    right = a_hat - M_t
    printed = right - M_t  # "a~ = a~ - a" applied to a~
    last = run.t >= run.t[-1] - 2.0
    assert abs(np.mean(right[last])) < 0.05 * M_t
    assert abs(np.mean(printed[last]) + M_t) < 0.05 * M_t
    rng = np.random.default_rng(0)
    W, u_bar = rng.normal(size=2)
    for ah in a_hat[last][::50]:
        u, u_d = W * ah + u_bar, W * M_t
        assert math.isclose(u - u_d, W * (ah - M_t) + u_bar, rel_tol=1e-12, abs_tol=1e-15)
        assert not math.isclose(u - u_d, W * (ah - M_t - M_t) + u_bar, rel_tol=1e-3)


def test_eq39_gamma_hat(P):
    """With Y_mu approximated by (1 - mu) (Implementation Issues), eq. (37)'s gain
    Gamma Y_mu^-1 is Gamma / (1 - mu): close to the exact SISO Gamma / Y_mu of eq. (21) for
    the Table 1 apparatus, and far from the printed (1 - mu) Gamma."""
    a, G = P.apparatus, P.controller.Gamma
    for mu in (0.3, 0.5, 0.7):
        exact = G / (1 - mu / a.mu_star)
        right, printed = G / (1 - mu), (1 - mu) * G
        assert abs(right - exact) < 0.1 * exact
        assert abs(printed - exact) > 0.5 * exact
    assert_allclose(G / (1 - 0.96) / ((1 - 0.96) * G), 625.0, rtol=1e-9)


def _y18(a, mu):
    return (1 - mu) - mu * a.M_co / a.M_nc


def _y_printed(a, mu):
    return 1 - mu * (1 - a.M_co / a.M_nc)


def test_ymu_implementation_sign(P):
    """Eq. (18) vanishes at mu* and tracks the exact residue of mode 1 (eq. 10) to first
    order; the Implementation Issues form does neither: it is 2 M_co / M_t at mu* and
    positive at mu = 1, where mode 1 is no longer passive."""
    a = P.apparatus
    assert_allclose(_y18(a, a.mu_star), 0.0, atol=1e-12)
    assert_allclose(_y_printed(a, a.mu_star), 2 * a.M_co / a.M_t, rtol=1e-12)
    assert model.modal_residues(a, 1.0)[0] < 0 < _y_printed(a, 1.0)
    r0 = model.modal_residues(a, 0.0)[0]
    for mu in (0.3, 0.6, 0.9):
        exact = model.modal_residues(a, mu)[0] / r0
        assert abs(exact - _y18(a, mu)) < 2e-3
        assert abs(exact - _y_printed(a, mu)) > 10 * abs(exact - _y18(a, mu))


def test_sec5_s_mu_printed_rate_fails_fig4(P, a):
    """Sec. 5's PD law with s_mu built on rho_mu' (as printed) misses Fig. 4's "order of
    +/- 4 deg" (published tolerance 2-6 deg); built on the error rate it is inside."""
    c, traj = P.controller, P.trajectory
    peaks = {}
    for rate in ("error", "output"):
        run = tracking.simulate(a, c, traj, 0.96, "pd", 2, s_rate=rate)
        peaks[rate] = np.degrees(tracking.steady_peak(run, run.tip_error, 2.0))
    assert 2.0 <= peaks["error"] <= 6.0
    assert peaks["output"] > 6.0


def _dims(unit: str) -> dict:
    """Exponents of kg, m, s, rad of a unit string like 'N m s/rad/s' (a '/' divides by the
    next factor only)."""
    base = {"N": {"kg": 1, "m": 1, "s": -2}, "m": {"m": 1}, "s": {"s": 1}, "rad": {"rad": 1}, "kg": {"kg": 1}}
    out: dict = {}
    for i, part in enumerate(unit.split("/")):
        for j, tok in enumerate(part.split()):
            sign = -1 if (i > 0 and j == 0) else 1
            for k, v in base[tok].items():
                out[k] = out.get(k, 0) + sign * v
    return {k: v for k, v in out.items() if v}


def test_kd_units():
    """Kd maps s_mu [rad/s] to torque [N m]: N m s/rad. The printed N m s/rad/s is a
    stiffness (N m/rad). parameters.yaml carries the corrected unit and quotes the printed."""
    torque, rate = _dims("N m"), _dims("rad/s")
    need = {k: torque.get(k, 0) - rate.get(k, 0) for k in set(torque) | set(rate)}
    need = {k: v for k, v in need.items() if v}
    assert _dims("N m s/rad") == need
    assert _dims("N m s/rad/s") != need
    assert _dims("N m s/rad/s") == _dims("N m/rad")
    kd = load_yaml(DATA / "parameters.yaml")["controller"]["Kd"]
    assert kd["unit"] == "N m s/rad" and "N m s/rad/s" in kd["source"]
