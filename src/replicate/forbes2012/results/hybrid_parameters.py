"""Result ``hybrid_parameters``: omega_c (where g1 stops being positive real) and gamma1
(sup |g1| beyond omega_c) of the model, Sec. III-B and V-B of Forbes 2012, on a dense grid,
cross-checked with python-control, with their sensitivity to the unstated damping."""
from __future__ import annotations

import numpy as np

from replicate.core import hybrid as hy
from replicate.core.lti import freqresp
from replicate.runtime.result import ComputeError, Result
from replicate.forbes2012.design import plants
from replicate.forbes2012.params import load

__all__ = ["compute", "omega_c_gamma1"]

GRID = np.logspace(-2, 4, 30001)


def omega_c_gamma1(g1, omega=GRID):
    """(omega_c [rad/s], gamma1 [m/(N s)], where the sup is attained [rad/s])."""
    wc = hy.passivity_loss_frequency(g1.A, g1.B, g1.C, g1.D, omega)
    if wc is None:
        raise ComputeError("g1 never loses positive realness on the grid: omega_c undefined")
    hp = hy.hybrid_parameters(g1.A, g1.B, g1.C, g1.D, wc, omega)
    return wc, hp.gamma, hp.omega_gamma


def compute(options, data_dir) -> Result:
    """omega_c and gamma1 of g1 (Secs. III-B, V-B) on a dense grid, cross-checked by
    a per-frequency solve, and their sensitivity to the unstated damping.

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
        omega_c [rad/s], gamma1 and the published design inputs evaluated on the model.
    """
    P = load(data_dir)
    pl = plants(P)
    wc, g1, wg = omega_c_gamma1(pl.g1)
    # cross-check on an independent evaluation: a per-frequency linear solve (no eigenbasis);
    # the python-control frequency response of g1 is compared in the margins result (one
    # control import per DAG) and in tests/forbes2012/test_hybrid_parameters.py
    w = np.logspace(-2, 4, 4001)
    resp = freqresp(pl.g1.A, pl.g1.B, pl.g1.C, None, w, method="solve")[:, 0, 0]
    wc_ctrl = float(w[np.nonzero(resp.real < 0)[0][0]])
    g1_ctrl = float(np.abs(resp[w >= P.hybrid.omega_c]).max())
    # published design inputs evaluated on the model
    hp_pub = hy.hybrid_parameters(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D, P.hybrid.omega_c, GRID)
    # sensitivity to the damping the paper does not state
    sens = []
    for z in (0.005, 0.01, 0.02):
        for fb in (0.5, 1.0, 2.0):
            p2 = plants(P, modal_damping=z, hub_damping=fb * P.calibrated.hub_damping)
            a, b, _ = omega_c_gamma1(p2.g1, np.logspace(-2, 4, 6001))
            sens.append([z, fb * P.calibrated.hub_damping, a, b])
    sens = np.array(sens)
    # the printed input scaling u = tau / J_theta (eq. (5)), hub damping refitted to omega_c (errata E5)
    from replicate.forbes2012.calibration import fit_hub_damping

    bh_printed = fit_hub_damping(P, P.hybrid.omega_c, (0.1, 1.0), input_lever=None, points=4001, xtol=1e-5)
    _, g1_printed, _ = omega_c_gamma1(plants(P, hub_damping=bh_printed, input_lever=None).g1, np.logspace(-2, 4, 6001))
    values = {
        "omega_c": wc, "gamma1": g1, "gamma1_freq": wg,
        "omega_c_design": P.hybrid.omega_c, "gamma1_design": P.hybrid.gamma1,
        "gamma1_at_design_omega_c": hp_pub.gamma,
        "delta1_at_design_omega_c": hp_pub.delta,
        "omega_c_check_grid": wc_ctrl, "gamma1_check_grid": g1_ctrl,
        "sensitivity": sens.tolist(),
        "gamma1_printed_input_scaling": g1_printed, "hub_damping_printed_input_scaling": bh_printed,
        "omega_c_range": [float(sens[:, 2].min()), float(sens[:, 2].max())],
        "gamma1_range": [float(sens[:, 3].min()), float(sens[:, 3].max())],
    }
    units = {"omega_c": "rad/s", "gamma1": "m/(N s)", "gamma1_freq": "rad/s", "omega_c_design": "rad/s",
             "gamma1_design": "m/(N s)", "gamma1_at_design_omega_c": "m/(N s)", "delta1_at_design_omega_c": "m/(N s)",
             "omega_c_check_grid": "rad/s (first point of a 4001-point grid with Re g1 < 0, direct solve)",
             "gamma1_check_grid": "m/(N s) (direct solve, 4001 points)",
             "sensitivity": "rows [modal zeta, hub damping N m s/rad, omega_c rad/s, gamma1 m/(N s)]",
             "omega_c_range": "rad/s", "gamma1_range": "m/(N s)",
             "gamma1_printed_input_scaling": "m/(N s) (u = tau / J_theta as in eq. (5), hub damping refitted)",
             "hub_damping_printed_input_scaling": "N m s/rad"}
    return Result(values=values, units=units, provenance={"grid_points": GRID.size})
