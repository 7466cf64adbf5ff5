"""Result ``h2``: the H2 controller g2* of eq. (12) on g1* (Sec. IV, V-C of Forbes 2012),
Riccati solutions from scipy cross-checked with an independent Hamiltonian-eigenvector solution."""
from __future__ import annotations

import numpy as np

from replicate.core.h2 import closed_loop, h2_norm, h2_riccati
from replicate.core.lti import dcgain, poles
from replicate.runtime.result import Result, system_dict
from replicate.forbes2012.design import h2_controller, h2_generalized_plant, plants
from replicate.forbes2012.params import load
from replicate.io.systems import generalized_plant

__all__ = ["compute"]


def compute(options, data_dir) -> Result:
    """The H2 controller g2* of eq. (12) and its Riccati solutions (SciPy's solver,
    checked against the stable Hamiltonian eigenvectors, :func:`replicate.core.h2.care`).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2012/``: ``parameters.yaml`` (beam, loop, H2 weights, hybrid design,
        testbed).

    Returns
    -------
    Result
        The gains Kc, Ke, controller poles [rad/s], DC gain [N s/m], the Riccati cross-check
        and the closed-loop H2 norm; ``systems.json`` (g2*, the generalized plant).
    """
    P = load(data_dir)
    pl = plants(P)
    G = h2_generalized_plant(P, pl)
    g2s = h2_controller(P, pl)
    R, V = G.D12.T @ G.D12, G.D21 @ G.D21.T
    X, Y = h2_riccati(G)
    Xh, Yh = h2_riccati(G, method="eig")
    cl = closed_loop(G, g2s.A, g2s.B, g2s.C)
    values = {
        "D12tD12": float(R[0, 0]), "D21D21t": float(V[0, 0]),
        "Kc": np.ravel(g2s.C).tolist(), "Ke": np.ravel(g2s.B).tolist(),
        "controller_poles": [[float(z.real), float(z.imag)] for z in np.sort_complex(poles(g2s))],
        "controller_stable": bool(np.max(poles(g2s).real) < 0),
        "dc_gain": float(dcgain(g2s)[0, 0]),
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
                           "generalized_plant": generalized_plant(G)},
                  provenance={"riccati": "core.h2.care: scipy.linalg.solve_continuous_are; check: Hamiltonian eig"})
