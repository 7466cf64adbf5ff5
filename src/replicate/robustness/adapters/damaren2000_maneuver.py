"""The maneuver of the Damaren 2000 sweep's cost ``tip_rms`` (Sec. 5: the quintic rho_d from
0 to the amplitude in T and back in T, from rest), shared by the per-sample cost of
:mod:`replicate.robustness.adapters.damaren2000` and the batched cost of
:mod:`replicate.robustness.adapters.damaren2000_batch`.

Continuous loops: the quintic is the output of the exosystem ``w' = S w``,
``w = (rho_d, ..., rho_d^(5))`` (:func:`exosystem`: restarted at T for the return leg), and
each leg's integral of the squared tip error is ``z0^T W z0`` with the Gramian
``W = int_0^T exp(F^T t) h^T h exp(F t) dt`` of the loop augmented by it (:func:`gramian`:
Van Loan 1978, on a short step and doubled, :func:`doublings`). Sampled loops: the
quintic's samples k Ts (:func:`reference_samples`, by
:func:`replicate.core.trajectories.periodic_quintic`). Reference: the quintic's own
formula (:mod:`replicate.core.trajectories`); tests/robustness/test_damaren2000_adapter.py
holds the costs built on these to a fine simulation and to the explicit control law.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["doublings", "gramian", "exosystem", "reference_samples"]


def doublings(F, T: float):
    """Doublings s of :func:`gramian` for each (stacked) F: ||F h||_1 <= 1/2 on h = T / 2^s."""
    norm1 = np.abs(F).sum(axis=-2).max(axis=-1)
    return np.maximum(0, np.ceil(np.log2(np.maximum(norm1 * T / 0.5, 1.0)))).astype(int)


def gramian(F, Q, T: float):
    """exp(F T) and W = int_0^T exp(F^T t) Q exp(F t) dt, for F (m, m) or a stack (N, m, m)
    sharing Q and needing the same number of doublings.

    Van Loan's block exponential on a step h = T / 2^s short enough that the exponential
    is well conditioned (||F h||_1 <= 1/2: over the whole T, exp(-F^T T) would overflow
    for the fast modes of this plant), then s doublings W(2h) = W(h) + Phi^T W(h) Phi.
    """
    from scipy.linalg import expm

    F = np.asarray(F, dtype=float)
    stack = F.ndim == 3
    F3 = F if stack else F[None]
    m = F3.shape[-1]
    s = int(doublings(F3[:1], T)[0])
    step = T / 2**s
    Qb = np.broadcast_to(Q, F3.shape)
    blocks = np.concatenate([np.concatenate([-np.swapaxes(F3, -1, -2), Qb], axis=-1),
                             np.concatenate([np.zeros_like(F3), F3], axis=-1)], axis=-2) * step
    Em = np.stack([expm(b) for b in blocks])
    Phi = Em[:, m:, m:]
    W = np.swapaxes(Phi, -1, -2) @ Em[:, :m, m:]
    for _ in range(s):
        W = W + np.swapaxes(Phi, -1, -2) @ W @ Phi
        W = 0.5 * (W + np.swapaxes(W, -1, -2))
        Phi = Phi @ Phi
    return (Phi, W) if stack else (Phi[0], W[0])


def exosystem(A_cl, G, c_nc, T: float, amplitude: float):
    """``(F, h, w_up, w_down)`` of the loop (A_cl, G, c_nc) (one, or a stack ``(N, n, n)``,
    ``(N, n, 3)``) driven by the quintic: ``z = [x, w]``, ``z' = F z``, the tip error
    ``e = theta3 - rho_d = h z``, and the exosystem states ``w = (rho_d, ..., rho_d^(5))`` at
    the start of the leg up (t = 0, from rest) and of the leg down (t = T)."""
    n = A_cl.shape[-1]
    lead = A_cl.shape[:-2]
    S = np.broadcast_to(np.diag(np.ones(5), 1), lead + (6, 6))
    top = np.concatenate([A_cl, G, np.zeros(lead + (n, 3))], axis=-1)
    F = np.concatenate([top, np.concatenate([np.zeros(lead + (6, n)), S], axis=-1)], axis=-2)
    h = np.concatenate([c_nc, [-1.0], np.zeros(5)])
    A_, T3, T4, T5 = amplitude, amplitude / T**3, amplitude / T**4, amplitude / T**5
    w_up = np.array([0.0, 0.0, 0.0, 60 * T3, -360 * T4, 720 * T5])
    w_down = np.array([A_, 0.0, 0.0, -60 * T3, 360 * T4, -720 * T5])
    return F, h, w_up, w_down


def reference_samples(Ts: float, T: float, amplitude: float):
    """``[rho_d, rho_d', rho_d'']`` [rad, rad/s, rad/s^2] of the periodic quintic (Sec. 5) at
    the samples k Ts in [0, 2T), one row per sample."""
    from replicate.core.trajectories import periodic_quintic

    k = np.arange(int(math.ceil(2 * T / Ts - 1e-9)))
    return np.column_stack(periodic_quintic(k * Ts, T, amplitude))
