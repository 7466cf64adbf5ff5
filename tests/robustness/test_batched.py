"""The batched sweep against the per-sample loop through the papers' models, N = 200, every
controller (adapters' ``loop_stack`` / ``evaluate_batch`` against ``loop_matrices`` /
``evaluate``).

1. The stacked closed-loop matrices are the papers' matrices to 10 cond(M) eps (relative,
   Frobenius; M the sample's mass matrix, cond(M) 1.4e4 for Damaren's disks up to 3e7 for
   the Forbes 2012 finite elements): the stacks build M, K (or the lifted plant) as affine
   functions of the parameters and solve M where the models invert it.
2. alpha and cost agree to replicate diff's default tolerance (atol 1e-12 + rtol 1e-9), or,
   for a value beyond it, within three times the first-order bound on how far it moves for
   the measured matrix difference: for alpha, the eigenvalue's condition number times the
   difference plus n eps ||A|| (the backward error of either eigenvalue routine); for an H2
   cost, ||dJ/dA|| ||dA|| + ||dJ/dB|| ||dB|| + ||dJ/dC|| ||dC|| (adjoint Gramians,
   :func:`replicate.core.h2.h2_balanced_and_gradient`) plus n eps J. A few loops (the
   Forbes 2011 LQG, Forbes 2012 on g1*) have poles near the axis that move by ~1e-10 [1/s],
   and the lightly damped two-link loops have H2 norms that move by ~1e-9 (relative), for a
   last-bit change of the matrices.
"""
import numpy as np
import pytest
import scipy.linalg

from replicate.robustness import params
from replicate.robustness.results import montecarlo as mc

N = 200
RTOL, ATOL = 1e-9, 1e-12
EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def runs(root, tree, all_controllers):
    sw = params.with_options(params.load(root / "data" / "robustness"), {"n_samples": N})
    sp = mc.Sweeper(sw, tree / "data", tree / "results")
    idx = np.arange(-1, N)
    return sw, sp, mc.evaluate(sw, sp, idx), mc.evaluate_reference(sw, sp, idx)


def _stack(sw, sp, c, R):
    """The stacked closed-loop matrices of controller c and the per-sample ones."""
    spec = sw.controllers[c]
    mod, ctx = sp.get(c)
    cols = R["plants"][spec.plant]
    P = {q: v for q, v in cols.items()}
    pb = mod.plant_batch(ctx, P)
    stack = mod.loop_stack(ctx, pb)
    one = [mod.loop_matrices(ctx, {q: float(v[j]) for q, v in cols.items()}) for j in range(len(R["samples"]))]
    ref = [np.stack([m[k] for m in one]) for k in range(3)]
    return stack, ref, np.linalg.cond(pb["M"])


def _alpha_bound(A, dA, discrete: bool, Ts: float) -> float:
    """First-order bound on the change of alpha for a change dA of A (Wilkinson)."""
    lam, Y, X = scipy.linalg.eig(A, left=True, right=True)
    k = np.argmax(np.abs(lam) if discrete else lam.real)
    kappa = np.linalg.norm(X[:, k]) * np.linalg.norm(Y[:, k]) / abs(np.vdot(Y[:, k], X[:, k]))
    dlam = kappa * (np.linalg.norm(dA, 2) + A.shape[0] * EPS * np.linalg.norm(A, 2))
    return dlam / (abs(lam[k]) * Ts) if discrete else dlam


def _cost_bound(b, r, j) -> float:
    """First-order bound on the change of the H2 norm for the differences of (A, B, C) of sample j."""
    from replicate.core.h2 import h2_balanced_and_gradient

    J, gA, gB, gC = h2_balanced_and_gradient(r[0][j], r[1][j], r[2][j])
    d = sum(np.linalg.norm(g) * np.linalg.norm(x[j] - y[j]) for g, x, y in zip((gA, gB, gC), b, r))
    return d + r[0].shape[-1] * EPS * J


@pytest.mark.parametrize("c", range(15))
def test_batched_equals_per_sample_loop(runs, c):
    sw, sp, B, R = runs
    spec = sw.controllers[c]
    mod, ctx = sp.get(c)
    b, r = B["controllers"][spec.name], R["controllers"][spec.name]
    stack, ref, condM = _stack(sw, sp, c, R)
    A_b, A_r = stack[0], ref[0]
    rel = np.linalg.norm(A_b - A_r, axis=(1, 2)) / np.linalg.norm(A_r, axis=(1, 2))
    assert np.all(rel <= 10 * condM * EPS), f"{spec.name}: stacked loop off by {rel.max():.2g}"
    np.testing.assert_array_equal(np.isnan(b["cost"]), np.isnan(r["cost"]))  # the same samples have a cost
    np.testing.assert_array_equal(b["alpha"] < 0, r["alpha"] < 0)  # the same samples are stable
    ok = np.isfinite(r["cost"])
    errc = np.abs(b["cost"] - r["cost"])
    beyond = np.flatnonzero(ok & (errc > ATOL + RTOL * np.abs(r["cost"])))
    assert beyond.size <= 12, f"{spec.name}: {beyond.size} costs beyond tolerance"
    for j in beyond:
        assert mod.COST == "J2", f"{spec.name}: tip_rms beyond tolerance at sample {j}"
        bound = _cost_bound(stack, ref, j)
        assert errc[j] <= 3 * bound, (spec.name, j, b["cost"][j], r["cost"][j], bound)
    err = np.abs(b["alpha"] - r["alpha"])
    beyond = np.flatnonzero(err > ATOL + RTOL * np.abs(r["alpha"]))
    assert beyond.size <= 12, f"{spec.name}: {beyond.size} alphas beyond tolerance"
    sampled = getattr(ctx, "sampled", False)
    Ts = ctx.gains.Ts if sampled else 1.0
    for j in beyond:
        bound = _alpha_bound(A_r[j], A_b[j] - A_r[j], sampled, Ts)
        assert err[j] <= 3 * bound, (spec.name, j, b["alpha"][j], r["alpha"][j], bound)
