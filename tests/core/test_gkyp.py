"""Generalized KYP LMIs (replicate.core.gkyp) against dense frequency sweeps."""
import warnings

import numpy as np
import pytest

from replicate.core import gkyp


def _resp(A, B, C, D, w):
    lam, V = np.linalg.eig(A)
    cb = (C @ V).ravel() * np.linalg.solve(V, B).ravel()
    return (cb[None, :] / (1j * w[:, None] - lam[None, :])).sum(axis=1) + D


def _lightly_damped(rng, n_pairs=2):
    """A random stable SISO system with lightly damped modes between 1 and 50 rad/s."""
    blocks = []
    for _ in range(n_pairs):
        wn, z = rng.uniform(1.0, 50.0), rng.uniform(0.01, 0.2)
        blocks.append(np.array([[0.0, 1.0], [-wn**2, -2 * z * wn]]))
    A = np.zeros((2 * n_pairs, 2 * n_pairs))
    for k, b in enumerate(blocks):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = b
    B = rng.normal(size=(2 * n_pairs, 1))
    C = rng.normal(size=(1, 2 * n_pairs)) * 10
    return A, B, C, float(rng.uniform(0.5, 2.0))


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_band_values_match_a_dense_sweep(seed):
    rng = np.random.default_rng(seed)
    A, B, C, D = _lightly_damped(rng)
    wc = rng.uniform(3.0, 20.0)
    lo = np.linspace(0.0, wc, 400001)
    hi = np.concatenate([np.linspace(wc, 200.0, 400001), np.logspace(np.log10(200.0), 6, 20001)])
    re_dense = _resp(A, B, C, D, lo).real.min()
    g_dense = np.abs(_resp(A, B, C, D, hi)).max()
    re_lmi = gkyp.band_real_part_min(A, B, C, D, wc)
    g_lmi = gkyp.band_gain_max(A, B, C, D, wc)
    scale = np.abs(_resp(A, B, C, D, np.logspace(-2, 3, 2001))).max()
    assert re_lmi.value == pytest.approx(re_dense, abs=1e-6 * scale)
    # the sweep can only miss a peak, never exceed it: the LMI bound is >= the sweep
    assert g_lmi.value >= g_dense * (1 - 1e-5)
    assert g_lmi.value == pytest.approx(g_dense, rel=1e-5)


def _feasible(cons):
    import cvxpy as cp

    prob = cp.Problem(cp.Minimize(0), cons)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "may be inaccurate": the status carries it
            prob.solve(solver="CLARABEL")
    except cp.error.SolverError:  # Clarabel gives up on some infeasible LMIs instead of certifying them
        return False
    return prob.status == cp.OPTIMAL


@pytest.mark.parametrize("factor", [0.99, 1.01])
def test_gain_lmi_feasible_iff_the_bound_holds(factor):
    """With C fixed the LMI is a certificate: feasible just below the dense-sweep sup, not above."""
    rng = np.random.default_rng(7)
    A, B, C, _ = _lightly_damped(rng)
    wc = 5.0
    hi = np.concatenate([np.linspace(wc, 200.0, 400001), np.logspace(np.log10(200.0), 6, 20001)])
    g = np.abs(_resp(A, B, C, 0.0, hi)).max()
    An, Bn, T = gkyp.normalize(A, B, wc)
    cons, _ = gkyp.gain_lmi(An, Bn, C @ T / g, 0.0, (1 / factor) ** 2, 1.0)
    # factor < 1: bound gamma = g / factor > g holds; factor > 1: gamma = g / factor < g fails
    assert _feasible(cons) is (factor < 1)


@pytest.mark.parametrize("shift", [-1e-2, 1e-2])
def test_real_part_lmi_feasible_iff_the_bound_holds(shift):
    rng = np.random.default_rng(11)
    A, B, C, D = _lightly_damped(rng)
    wc = 8.0
    lo = np.linspace(0.0, wc, 400001)
    re = _resp(A, B, C, D, lo).real.min()
    scale = np.abs(_resp(A, B, C, D, np.logspace(-2, 3, 2001))).max()
    An, Bn, T = gkyp.normalize(A, B, wc)
    cons, _ = gkyp.real_part_lmi(An, Bn, C @ T / scale, D / scale, (re + shift * scale) / scale, 1.0)
    assert _feasible(cons) is (shift < 0)


def test_bad_input_is_a_compute_error():
    from replicate.runtime.result import ComputeError

    A = np.array([[0.0, 1.0], [-4.0, 0.1]])  # unstable
    B, C = np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]])
    with pytest.raises(ComputeError, match="not Hurwitz"):
        gkyp.band_gain_max(A, B, C, 0.0, 1.0)
    with pytest.raises(ComputeError, match="positive frequency"):
        gkyp.band_real_part_min(-A, B, C, 0.0, -1.0)
