"""The batched Damaren 2000 model (replicate.robustness.adapters.damaren2000_batch) against its
reference, the adapter's per-sample path through the paper's model
(replicate.robustness.adapters.damaren2000: loop_matrices, tip_rms_continuous,
tip_rms_sampled), for the four laws (PD and adaptive, continuous and sampled) on 40
apparatus perturbed by up to 20 % (zeta in [0, 0.02], one sample exactly 0).

Tolerances:

1. Stacked loop matrices (A_cl or Z, G): each entry within ``10 cond(M) eps`` of the largest
   entry of the sample's reference matrix (as tests/robustness/test_batched.py, item 1). The
   stack forms M and K as affine functions of the parameters and solves M where the model
   inverts it: a different rounding of the same matrices, amplified by cond(M) (~2e4 for
   the three disks); measured below 0.3 cond(M) eps.
2. tip_rms of the same loop matrices, batched against per sample: within
   ``1e-12 x amplitude`` [rad]. The cost is the RMS of theta3 - rho_d, the difference of two
   signals of the size of the amplitude (the tip follows rho_d to 0.1-1 % of it), and the
   two paths sum the per-sample products in another order (einsum against gemv): rounding
   of eps x amplitude per operation, accumulated over the ~570 samples of a period (sampled)
   or the doublings of Van Loan's Gramian (continuous); measured below 70 eps x amplitude
   (1.5e-14 x amplitude), i.e. below 1e-9 relative to the cost, replicate diff's default.

The whole batched evaluation (alpha and cost, every controller of the sweep) is held to the
per-sample one in tests/robustness/test_batched.py; benchmarks/bench_montecarlo.py times
the two side by side.
"""
import numpy as np
import pytest

from replicate.robustness.adapters import damaren2000 as ad
from replicate.robustness.adapters import damaren2000_batch as bt

LOOPS = [("pd", False), ("adaptive", False), ("pd", True), ("adaptive", True)]
N = 40
EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def stacks(root, tree):
    """{(law, sampled): (ctx, P, per-sample loop matrices)} on the fixture tree's fig4 designs."""
    rng = np.random.default_rng(0)
    out = {}
    for law, sampled in LOOPS:
        ctx = ad.setup(root / "data", {"law": law, "sampled": sampled}, tree / "results")
        P = {k: v * (1 + 0.2 * rng.uniform(-1, 1, N)) for k, v in ad.nominal(ctx).items()}
        P["zeta"] = rng.uniform(0.0, 0.02, N)
        P["zeta"][0] = 0.0  # damping_matrix adds the modal term only for zeta > 0
        ref = [ad.loop_matrices(ctx, {k: float(v[j]) for k, v in P.items()}) for j in range(N)]
        out[law, sampled] = ctx, P, ref
    return out


def test_affine_parameters_are_the_adapters_but_zeta():
    assert bt.AFFINE + ("zeta",) == ad.PARAMETERS


@pytest.mark.parametrize("law, sampled", LOOPS)
def test_stacked_loops_are_the_models(stacks, law, sampled):
    """loop_stack of plant_batch against loop_matrices (the paper's model) of each sample."""
    ctx, P, ref = stacks[law, sampled]
    pb = bt.plant_batch(ctx, P)
    Z, G, c = bt.loop_stack(ctx, pb)
    condM = np.linalg.cond(pb["M"])
    for j, (Zr, Gr, cr) in enumerate(ref):
        np.testing.assert_allclose(Z[j], Zr, rtol=0, atol=10 * condM[j] * EPS * np.abs(Zr).max())
        np.testing.assert_allclose(G[j], Gr, rtol=0, atol=10 * condM[j] * EPS * np.abs(Gr).max())
        np.testing.assert_array_equal(c, cr)


@pytest.mark.parametrize("law, sampled", LOOPS)
def test_batched_costs_are_the_per_sample_costs(stacks, law, sampled):
    """tip_rms_continuous_batch / tip_rms_sampled_batch of the stable reference loops against
    tip_rms_continuous / tip_rms_sampled of each."""
    ctx, P, ref = stacks[law, sampled]
    tr, g = ctx.trajectory, ctx.gains
    Z, G = (np.stack([m[k] for m in ref]) for k in (0, 1))
    c = ref[0][2]
    if sampled:
        ok = np.flatnonzero(np.abs(np.linalg.eigvals(Z)).max(axis=-1) < 1)
        got = bt.tip_rms_sampled_batch(Z[ok], G[ok], c, g.Ts, tr.T, tr.amplitude)
        want = [ad.tip_rms_sampled(Z[j], G[j], c, g.Ts, tr.T, tr.amplitude) for j in ok]
    else:
        ok = np.flatnonzero(np.linalg.eigvals(Z).real.max(axis=-1) < 0)
        got = bt.tip_rms_continuous_batch(Z[ok], G[ok], c, tr.T, tr.amplitude)
        want = [ad.tip_rms_continuous(Z[j], G[j], c, tr.T, tr.amplitude) for j in ok]
    assert ok.size >= N - 2
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * tr.amplitude)
