"""The generalized plant of eq. (4) for the linearized two-link arm of Forbes & Damaren 2011
(Secs. 4 and 6), its weights, and the closed-loop J2 of a controller on it.

Every controller acts as ``u = -G y`` on the plant pre-wrapped with the proportional loop
``u = -Kp rho_mu + u_G`` (Sec. 4: "prewrapped with position-based proportional control").

Weights (Sec. 4, assumptions 1-4; the paper never prints them): ``w = [w_1; w_2]`` with
joint disturbance torques ``sigma_tau w_1`` and sensor noise ``sigma_n w_2`` on
``y = rho_mu' + sigma_n w_2``; ``z = [q_p rho_tip; q_v rho_tip'; r u]`` (mu = 1, the actual
tip, Sec. 4). Then ``D12^T C1 = 0`` and ``D21 B1^T = 0`` hold by construction.

The controllers of Sec. 6 are :mod:`replicate.forbes2011.twolink.controllers`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replicate.core import h2
from replicate.core.h2 import GeneralizedPlant, UnstableError, closed_loop
from replicate.errors import DesignError

__all__ = ["Weights", "generalized_plant", "j2"]


@dataclass(frozen=True)
class Weights:
    """Weights of eq. (4) (see module docstring).

    sigma_tau : joint disturbance torque intensity [N m]
    sigma_n : mu-tip rate sensor noise intensity [m/s]
    q_p : tip position weight [1/m]; q_v : tip rate weight [s/m]; r : control weight [1/(N)]
    sigma_p : noise on the mu-tip position the Kp loop measures [m] (0: channel absent; the
        single-link primary family's Kp penalty, option 'weights_family: position_noise')
    """

    sigma_tau: float
    sigma_n: float
    q_p: float
    q_v: float
    r: float
    sigma_p: float = 0.0

    def __post_init__(self):
        for k in ("sigma_tau", "sigma_n", "q_p", "q_v", "r"):
            v = getattr(self, k)
            if not (np.isfinite(v) and v > 0):
                raise DesignError(f"weight '{k}' must be positive and finite, got {v}")
        if not (np.isfinite(self.sigma_p) and self.sigma_p >= 0):
            raise DesignError(f"weight 'sigma_p' must be non-negative and finite, got {self.sigma_p}")


def generalized_plant(lin: dict, W: Weights, Kp) -> GeneralizedPlant:
    """Generalized plant of eq. (4) for the linearized arm with the Kp loop closed.

    ``A = A_lin - B2 Kp C_mu_pos``; ``B1 = [sigma_tau Bw, 0]``; ``B2 = B``;
    ``C1 = [q_p C_tip_pos; q_v C_tip_rate; 0]``, ``D12 = [0; 0; r I]``;
    ``C2 = C_mu_rate``, ``D21 = [0, sigma_n I]``.
    """
    Kp = np.asarray(Kp, dtype=float)
    A = lin["A"] - lin["B"] @ Kp @ lin["C_mu_pos"]
    nx = A.shape[0]
    B1 = np.hstack([W.sigma_tau * lin["Bw"], np.zeros((nx, 2))])
    D21 = np.hstack([np.zeros((2, 2)), W.sigma_n * np.eye(2)])
    if W.sigma_p > 0:  # u_tot = -Kp (rho_mu + sigma_p w3) + u_G
        B1 = np.hstack([B1, -W.sigma_p * lin["B"] @ Kp])
        D21 = np.hstack([D21, np.zeros((2, 2))])
    C1 = np.vstack([W.q_p * lin["C_tip_pos"], W.q_v * lin["C_tip_rate"], np.zeros((2, nx))])
    D12 = np.vstack([np.zeros((4, 2)), W.r * np.eye(2)])
    return GeneralizedPlant(A=A, B1=B1, B2=lin["B"], C1=C1, C2=lin["C_mu_rate"], D12=D12, D21=D21)


def j2(P: GeneralizedPlant, Ac, Bc, Cc) -> float:
    """Closed-loop H2 norm ``J2 = sqrt(tr B_zw^T P B_zw)`` (Sec. 4); inf if unstable."""
    cl = closed_loop(P, Ac, Bc, Cc)
    try:
        return h2.h2_balanced(cl.A, cl.B, cl.C)
    except UnstableError:
        return float("inf")
