"""The batched Damaren 2000 model of the robustness sweep: the closed loops and the cost
``tip_rms`` of a whole stack of sampled apparatus at once (the adapter's ``plant_batch``,
``loop_stack``, ``evaluate_batch``; :mod:`replicate.robustness.adapters.damaren2000`
exposes them).

Its reference is the adapter's per-sample path, which closes one loop with the paper's
own functions: :func:`~replicate.robustness.adapters.damaren2000.loop_matrices`
(:func:`replicate.damaren2000.model.tracking_loop`,
:func:`~replicate.damaren2000.model.sampled_tracking_loop`),
:func:`~replicate.robustness.adapters.damaren2000.evaluate`,
:func:`~replicate.robustness.adapters.damaren2000.tip_rms_continuous` and
:func:`~replicate.robustness.adapters.damaren2000.tip_rms_sampled`. Here M, K of eq. (40)
and M_t are the affine functions of the parameters that
:func:`~replicate.damaren2000.model.mass_matrix` and
:func:`~replicate.damaren2000.model.stiffness_matrix` are
(:func:`replicate.robustness.batch.affine`), the modal damping of
:func:`~replicate.damaren2000.model.damping_matrix` is formed on the stack, the zero-order
hold is one matrix exponential per sample, and per sample the paper's
:func:`~replicate.damaren2000.model.pd_gains`,
:func:`~replicate.damaren2000.model.sampled_loop_matrix` and
:func:`~replicate.damaren2000.model.sampled_reference_input` close the loop; the costs
integrate every loop of the stack at once (:mod:`replicate.robustness.adapters.damaren2000_maneuver`).
tests/robustness/test_damaren2000_batch.py and tests/robustness/test_batched.py hold it to
the reference; benchmarks/bench_montecarlo.py times the two side by side. ``ctx`` is the
adapter's :class:`~replicate.robustness.adapters.damaren2000.Context`, ``P`` one array per
parameter of its ``PARAMETERS``.
"""
from __future__ import annotations

import functools
from dataclasses import replace

import numpy as np

from replicate.robustness.adapters import Batch
from replicate.robustness.adapters.damaren2000_maneuver import doublings, exosystem, gramian, reference_samples

__all__ = ["AFFINE", "plant_batch", "loop_stack", "evaluate_batch", "tip_rms_continuous_batch",
           "tip_rms_sampled_batch"]

#: the parameters M, K and M_t are affine in: the disk inertias J1, J2, J3 [kg m^2] and the
#: wire stiffnesses k1, k2 [N m/rad] of eq. (40) (the modal damping zeta enters apart)
AFFINE = ("J1", "J2", "J3", "k1", "k2")


@functools.lru_cache(maxsize=4)
def _fit(a):
    """M, K [eq. (40)] and M_t of apparatus ``a`` as affine functions of :data:`AFFINE`
    (the paper's functions, :func:`replicate.robustness.batch.affine`)."""
    from replicate.damaren2000 import model
    from replicate.robustness.batch import affine

    def mats(p):
        b = replace(a, **p)
        return {"M": model.mass_matrix(b), "K": model.stiffness_matrix(b), "M_t": np.array([b.M_t])}

    return affine(mats, {k: getattr(a, k) for k in AFFINE}, AFFINE, "damaren2000 model")


def plant_batch(ctx, P: dict) -> dict:
    """The stacked apparatus: the x = [q, q'] model A, B of M, K and the modal damping zeta
    (:func:`replicate.damaren2000.model.state_space` without friction), M, M_t [kg m^2]; the
    zero-order hold of :func:`_zoh` is added on first use (``"zoh"``)."""
    from replicate.damaren2000 import model
    from replicate.robustness.batch import modal_damping, solve_lower

    X = _fit(ctx.apparatus)(P)
    M, K = X["M"], X["K"]
    zeta = np.asarray(P["zeta"], dtype=float)
    D = modal_damping(M, K, zeta)
    D[zeta == 0] = 0.0  # damping_matrix adds the modal term only for zeta > 0
    N = M.shape[0]
    rhs = np.concatenate([-K, -D, np.broadcast_to(model.input_matrix(), (N, 3, 1))], axis=-1)
    low = solve_lower(M, rhs)
    top = np.broadcast_to(np.concatenate([np.zeros((3, 3)), np.eye(3), np.zeros((3, 1))], axis=-1), (N, 3, 7))
    AB = np.concatenate([top, low], axis=-2)
    return {"A": AB[:, :, :6], "B": AB[:, :, 6:], "M_t": X["M_t"][:, 0], "M": M}


def _zoh(pb: dict, Ts: float):
    """Ad, Bd of :func:`replicate.damaren2000.model.discretize` for each sample (the same
    flush of round-off entries, one matrix exponential per sample)."""
    from scipy.linalg import expm

    key = ("zoh", Ts)
    if key not in pb:
        A, B = pb["A"], pb["B"]
        N, n = A.shape[0], A.shape[-1]
        Gm = np.concatenate([np.concatenate([A, B], axis=-1), np.zeros((N, 1, n + 1))], axis=-2) * Ts
        tiny = np.finfo(float).eps * np.abs(Gm).max(axis=(-2, -1))
        Gm[np.abs(Gm) < tiny[:, None, None]] = 0.0
        E = np.stack([expm(g) for g in Gm])
        pb[key] = (E[:, :n, :n], E[:, :n, n:])
    return pb[key]


def loop_stack(ctx, pb: dict):
    """(A_cl or Z, G, c) of the stacked loops (:func:`~replicate.robustness.adapters.damaren2000.loop_matrices` of each sample; c
    is one row for all)."""
    from replicate.damaren2000 import model

    g = ctx.gains
    N = pb["A"].shape[0]
    a_hat = pb["M_t"] if ctx.law == "adaptive" else np.zeros(N)
    gains = [model.pd_gains(g.Kd, g.Lambda, float(x)) for x in a_hat]
    kp = gains[0][0]
    kv = np.array([x[1] for x in gains])
    gref = np.array([x[2] for x in gains])
    rows = model.output_rows(g.mu)
    r, nc = rows["rho_mu"], rows["rho_nc"]
    if ctx.sampled:
        Ad, Bd = _zoh(pb, g.Ts)
        r6 = np.concatenate([r, np.zeros(3)])  # rho_mu on x = [q, q'] (the C[0] of model.state_space)
        Z = np.stack([model.sampled_loop_matrix(Ad[i], Bd[i], r6, kp, kv[i], g.Ts, g.delay_samples)
                      for i in range(N)])
        G = np.stack([model.sampled_reference_input(Bd[i], gref[i], g.delay_samples) for i in range(N)])
        c = np.zeros(Z.shape[-1])
        c[:3] = nc
        return Z, G, c
    A, B = pb["A"], pb["B"]
    F = np.concatenate([np.broadcast_to(kp * r, (N, 3)), kv[:, None] * r[None, :]], axis=-1)
    return A - B * F[:, None, :], B * gref[:, None, :], np.concatenate([nc, np.zeros(3)])


def evaluate_batch(ctx, pb: dict, P: dict) -> Batch:
    """alpha [1/s] and tip_rms [rad] (NaN when unstable) of every sample of the stack
    (:func:`~replicate.robustness.adapters.damaren2000.evaluate` of each)."""
    from replicate.robustness.batch import abscissa, discrete_abscissa

    g, tr = ctx.gains, ctx.trajectory
    Z, G, c = loop_stack(ctx, pb)
    cost = np.full(Z.shape[0], np.nan)
    if ctx.sampled:
        alpha = discrete_abscissa(Z, g.Ts)
        ok = np.flatnonzero(alpha < 0)
        if ok.size:
            cost[ok] = tip_rms_sampled_batch(Z[ok], G[ok], c, g.Ts, tr.T, tr.amplitude)
    else:
        alpha = abscissa(Z)
        ok = np.flatnonzero(alpha < 0)
        if ok.size:
            cost[ok] = tip_rms_continuous_batch(Z[ok], G[ok], c, tr.T, tr.amplitude)
    return Batch(alpha=alpha, cost=cost)


def tip_rms_continuous_batch(A_cl, G, c_nc, T: float, amplitude: float) -> np.ndarray:
    """:func:`~replicate.robustness.adapters.damaren2000.tip_rms_continuous` of each loop of the stack (A_cl (N, n, n), G (N, n, 3),
    one output row c_nc), grouped by the number of doublings [rad]."""
    N, n = A_cl.shape[0], A_cl.shape[-1]
    F, h, w_up, w_down = exosystem(A_cl, G, c_nc, T, amplitude)
    s = doublings(F, T)
    out = np.empty(N)
    Q = np.outer(h, h)
    z0 = np.concatenate([np.zeros(n), w_up])
    for sv in np.unique(s):
        idx = np.flatnonzero(s == sv)
        Phi, W = gramian(F[idx], Q, T)
        zT = Phi @ z0
        z1 = np.concatenate([zT[:, :n], np.broadcast_to(w_down, (idx.size, 6))], axis=-1)
        # per-sample products only: a (k, m) @ (m,) gemv's rows depend on k
        J = np.einsum("nj,j->n", W @ z0, z0) + np.einsum("nj,nj->n", (W @ z1[..., None])[..., 0], z1)
        out[idx] = np.sqrt(np.maximum(J, 0.0) / (2 * T))
    return out


def tip_rms_sampled_batch(Z, G, c, Ts: float, T: float, amplitude: float) -> np.ndarray:
    """:func:`~replicate.robustness.adapters.damaren2000.tip_rms_sampled` of each loop of the stack (Z (N, m, m), G (N, m, 3)) [rad]."""
    R = reference_samples(Ts, T, amplitude)
    GR = R[None] @ np.swapaxes(G, -1, -2)            # (N, steps, m)
    z = np.zeros(Z.shape[:2])
    tip = np.empty((Z.shape[0], R.shape[0]))
    for i in range(R.shape[0]):
        tip[:, i] = np.einsum("nj,j->n", z, c)
        z = np.einsum("nij,nj->ni", Z, z) + GR[:, i]
    e = tip - R[None, :, 0]
    return np.sqrt(np.mean(e**2, axis=-1))
