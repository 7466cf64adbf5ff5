"""Reference trajectories shared by the papers."""
from __future__ import annotations

import numpy as np

__all__ = ["quintic", "periodic_quintic"]


def quintic(t, T: float, amplitude: float):
    """Rest-to-rest quintic from 0 to ``amplitude`` in ``T`` [s]: position, rate and
    acceleration, with zero rate and acceleration at both ends; constant outside [0, T]."""
    tau = np.clip(np.asarray(t, dtype=float) / T, 0.0, 1.0)
    inside = (np.asarray(t) >= 0) & (np.asarray(t) <= T)
    p = amplitude * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)
    v = amplitude / T * (30 * tau**2 - 60 * tau**3 + 30 * tau**4) * inside
    a = amplitude / T**2 * (60 * tau - 180 * tau**2 + 120 * tau**3) * inside
    return p, v, a


def periodic_quintic(t, T: float, amplitude: float):
    """0 -> amplitude in T, back to 0 in T, repeating with period 2T (Damaren 2000, Sec. 5)."""
    t = np.asarray(t, dtype=float)
    ph = np.mod(t, 2 * T)
    up = ph < T
    p1, v1, a1 = quintic(ph, T, amplitude)
    p2, v2, a2 = quintic(ph - T, T, amplitude)
    p = np.where(up, p1, amplitude - p2)
    v = np.where(up, v1, -v2)
    a = np.where(up, a1, -a2)
    return p, v, a
