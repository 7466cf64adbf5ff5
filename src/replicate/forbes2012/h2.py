"""Result ``h2``: the H2 controller g2* of eq. (12) on g1* (Sec. IV, V-C of Forbes 2012),
Riccati solutions from scipy cross-checked with an independent Hamiltonian-eigenvector solution."""
from __future__ import annotations

import numpy as np

from replicate.core.h2 import closed_loop, h2_norm
from replicate.core.result import Result, system_dict
from replicate.forbes2012.design import h2_controller, h2_generalized_plant, plants
from replicate.forbes2012.params import load

__all__ = ["compute", "care_hamiltonian"]


def care_hamiltonian(A, B, Q, R) -> np.ndarray:
    """Stabilizing solution of ``A^T X + X A - X B R^-1 B^T X + Q = 0`` from the stable
    invariant subspace of the Hamiltonian (numpy eig; independent of scipy's solver)."""
    n = A.shape[0]
    H = np.block([[A, -B @ np.linalg.solve(R, B.T)], [-Q, -A.T]])
    lam, V = np.linalg.eig(H)
    S = V[:, lam.real < 0]
    if S.shape[1] != n:
        raise ValueError("Hamiltonian has eigenvalues on the imaginary axis")
    X = np.real(S[n:] @ np.linalg.inv(S[:n]))
    return 0.5 * (X + X.T)


def compute(options, data_dir) -> Result:
    from scipy.linalg import solve_continuous_are

    P = load(data_dir)
    pl = plants(P)
    G = h2_generalized_plant(P, pl)
    g2s = h2_controller(P, pl)
    R, V = G.D12.T @ G.D12, G.D21 @ G.D21.T
    X = solve_continuous_are(G.A, G.B2, G.C1.T @ G.C1, R)
    Y = solve_continuous_are(G.A.T, G.C2.T, G.B1 @ G.B1.T, V)
    Xh = care_hamiltonian(G.A, G.B2, G.C1.T @ G.C1, R)
    Yh = care_hamiltonian(G.A.T, G.C2.T, G.B1 @ G.B1.T, V)
    cl = closed_loop(G, g2s.A, g2s.B, g2s.C)
    values = {
        "D12tD12": float(R[0, 0]), "D21D21t": float(V[0, 0]),
        "Kc": np.ravel(g2s.C).tolist(), "Ke": np.ravel(g2s.B).tolist(),
        "controller_poles": [[float(z.real), float(z.imag)] for z in np.sort_complex(g2s.poles())],
        "controller_stable": bool(np.max(g2s.poles().real) < 0),
        "dc_gain": float((g2s.C @ -np.linalg.solve(g2s.A, g2s.B))[0, 0]),
        "riccati_X_rel_diff": float(np.linalg.norm(X - Xh) / np.linalg.norm(X)),
        "riccati_Y_rel_diff": float(np.linalg.norm(Y - Yh) / np.linalg.norm(Y)),
        "closed_loop_h2_norm": h2_norm(cl.A, cl.B, cl.C),
    }
    units = {"D12tD12": "-", "D21D21t": "-", "Kc": "N / state", "Ke": "state / (m/s)",
             "controller_poles": "rad/s ([re, im])", "controller_stable": "bool", "dc_gain": "N s/m",
             "riccati_X_rel_diff": "- (scipy vs Hamiltonian)", "riccati_Y_rel_diff": "- (scipy vs Hamiltonian)",
             "closed_loop_h2_norm": "- (w -> z on g1*)"}
    return Result(values=values, units=units,
                  systems={"h2_controller": system_dict(g2s.A, g2s.B, g2s.C, g2s.D),
                           "generalized_plant": G.as_dict()},
                  provenance={"riccati": "scipy.linalg.solve_continuous_are; check: Hamiltonian eig"})
