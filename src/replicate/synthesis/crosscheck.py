"""Cross-check tier of the synthesis (issue 15, item 2): each certificate re-verified
independently of the LMIs that produced it.

* a dense frequency sweep of the controller's Hermitian part (SPR conditions 1-3 of
  Forbes 2011, :func:`replicate.core.passivity.certify_spr`);
* the closed-loop poles (Hurwitz);
* J2 by the Lyapunov equation and by a time-domain integral of the impulse response
  ``J2^2 = int_0^inf ||C e^(A t) B||_F^2 dt`` (exact step propagation by the matrix
  exponential, composite Simpson quadrature on a geometric grid out to 40 / stability margin).
"""
from __future__ import annotations

import numpy as np

from replicate.core.passivity import certify_spr, default_grid

__all__ = ["crosscheck", "impulse_J2"]


def impulse_J2(A, B, C, steps_per_segment=2000) -> float:
    """J2 by the time-domain impulse-response integral (inf for a non-Hurwitz A):
    composite Simpson on segments of ``steps_per_segment`` steps whose step doubles from
    ``0.05 / max |eig A|`` until ``40 / (stability margin)``; the response is propagated
    exactly by ``expm(A dt)``."""
    from scipy.linalg import expm

    lam = np.linalg.eigvals(A)
    alpha = -float(lam.real.max())
    if alpha <= 0:
        return float("inf")
    t_end, dt = 40.0 / alpha, 0.05 / float(np.abs(lam).max())
    m = steps_per_segment + steps_per_segment % 2
    X, t, total = B.copy(), 0.0, 0.0
    while t < t_end:
        Phi = expm(A * dt)
        f = [float(np.sum((C @ X) ** 2))]
        for _ in range(m):
            X = Phi @ X
            f.append(float(np.sum((C @ X) ** 2)))
        f = np.asarray(f)
        total += dt / 3.0 * (f[0] + f[-1] + 4.0 * f[1:-1:2].sum() + 2.0 * f[2:-1:2].sum())
        t += m * dt
        dt *= 2.0
    return float(np.sqrt(total))


def crosscheck(loop, v, *, rtol_J2=1e-6) -> dict:
    """Independent checks of design ``v`` of :class:`replicate.synthesis.lmi.AffineLoop`."""
    Ac, Bc, Cc, Kp = loop.unpack(v)
    fc = certify_spr(Ac, Bc, Cc, default_grid())
    A, B, C = loop.matrices(v)
    poles = np.linalg.eigvals(A)
    hurwitz = bool(poles.real.max() < 0)
    J_lyap = loop.J2(v)
    J_imp = impulse_J2(A, B, C)
    agree = bool(np.isfinite(J_lyap) and np.isfinite(J_imp) and abs(J_imp - J_lyap) <= rtol_J2 * J_lyap)
    return {"spr_frequency": bool(fc.frequency_spr), "min_re_g": fc.min_hermitian_part, "omega_min_re_g": fc.omega_min,
            "closed_loop_hurwitz": hurwitz, "closed_loop_abscissa": float(poles.real.max()),
            "J2_lyapunov": J_lyap, "J2_impulse": J_imp, "J2_agree": agree,
            "passed": bool(fc.frequency_spr and hurwitz and agree)}
