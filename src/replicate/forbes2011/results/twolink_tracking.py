"""Result ``twolink_tracking``: the tracking of the three two-link designs of Forbes & Damaren
2011 (Sec. 6: decoupled, g(s) Z n = 5, full order) side by side, and a feedback-only slew.

* The tracking summary (peak, RMS, final error, settling, residual tip rate after the slew)
  of each design, nominal and link-2 payload x1.5 / x0.5, renamed ``<design>_tracking*``
  from the design results (their MCAP logs stay with them), and the ratios the paper's
  time-response statements are read against (Secs. 6.1.1, 6.3.1; rows
  ``twolink_decoupled_residual_x_vibration``, ``twolink_ritz_full_same_time``,
  ``twolink_full_beats_decoupled_time``).
* The feedback-only case (issue 29, item 6): the same slew without the rigid feedforward
  (tau = tau_fb, :func:`replicate.forbes2011.twolink.simulate.simulate` ``feedforward=False``),
  where the designs' feedback alone moves the arm. Each design runs to
  :data:`FEEDBACK_ONLY_HORIZON` (10 s), long enough for its tip error to settle within
  :data:`FEEDBACK_ONLY_BAND` (2 %) of the tip travel |rho_d(t_b) - rho_d(t_a)| or to show
  that it does not by then; logged to ``feedback_only.mcap``. Not the paper's experiment (its
  Figs. 10, 12, 14 use feedforward and feedback): an illustration of what the feedback does.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from replicate.errors import InputError
from replicate.io.schemas import SummaryError
from replicate.io.systems import read_systems
from replicate.io.mcaplog import topic_name
from replicate.runtime.parallel import default_workers, forked_map
from replicate.runtime.result import ComputeError, Result, Series, Values
from replicate.forbes2011 import time_response
from replicate.forbes2011.results.twolink_ordering import tracking_unit

__all__ = ["compute", "DESIGNS", "FEEDBACK_ONLY_HORIZON", "FEEDBACK_ONLY_BAND", "settling_time"]

#: design result -> summary prefix
DESIGNS = {"twolink_decoupled": "decoupled", "table4": "ritz_n5", "twolink_full_order": "full_order"}
#: horizon of the feedback-only slews [s] (issue 29: "until each error settles within 2 % or 10 s")
FEEDBACK_ONLY_HORIZON = 10.0
#: settling band of the feedback-only slews, a fraction of the tip travel [-]
FEEDBACK_ONLY_BAND = 0.02
#: logged samples per feedback-only run (120 Hz, as the design results' 301 over 2.5 s)
FEEDBACK_ONLY_SAMPLES = 1201


def settling_time(t, e, band: float):
    """First sample time after the last sample with ``e > band`` [s]; 0.0 when ``e`` never leaves
    the band, None when it is outside the band at the last sample (not settled by the horizon)."""
    out = np.nonzero(np.asarray(e) > band)[0]
    if not out.size:
        return 0.0
    return None if out[-1] == len(e) - 1 else float(t[out[-1] + 1])


def _controller(results: Path, name: str):
    """(Kp [N/m], Ac, Bc, Cc, closed-loop A) of a design result's ``systems.json`` (table4: n = 5)."""
    path = results / name / "systems.json"
    try:
        doc = read_systems(path)
    except SummaryError as exc:
        raise InputError(str(exc)) from None
    d = doc["designs_optimized"][-1] if name == "table4" else doc
    c, kp = d["controller"], d["plant"].get("parameters", {}).get("Kp")
    if kp is None:
        raise InputError(f"{path}: the plant has no parameters.Kp")
    return (np.asarray(kp, dtype=float), np.asarray(c["A"], dtype=float), np.asarray(c["B"], dtype=float),
            np.asarray(c["C"], dtype=float), np.asarray(d["closed_loop"]["A"], dtype=float))


def _feedback_only(args, design):
    """One feedback-only slew (module docstring) of ``design``: ``(design, sim)``."""
    from replicate.core.lti import System
    from replicate.forbes2011.twolink.simulate import simulate

    P, arm, ctrl = args
    Kp, Ac, Bc, Cc, Acl = ctrl[design]
    ch, mv = P.choices, P.manoeuvre
    sim = simulate(arm, Kp, System(Ac, Bc, Cc), mu=mv.mu, theta_a=mv.theta_a, theta_b=mv.theta_b, ta=0.0,
                   tb=ch.tb_minus_ta, horizon=FEEDBACK_ONLY_HORIZON, method=ch.method, rtol=ch.rtol, atol=ch.atol,
                   n_out=FEEDBACK_ONLY_SAMPLES, feedforward=False, jac=Acl)
    if not sim.success:
        raise ComputeError(f"feedback-only slew of {design} failed: {sim.message}")
    return design, sim


def _ratio(a, b):
    return None if a is None or b is None or b == 0 else float(a / b)


def compute(options, data_dir, needs) -> Result:
    """The tracking summary of the three designs and their feedback-only slews.

    Parameters
    ----------
    options : dict
        ``workers`` (forked processes of the feedback-only slews; default one per design).
    data_dir : Path
        ``data/forbes2011/``: ``twolink.yaml`` (arm, manoeuvre, integrator); the design results'
        ``systems.json`` are read from ``results/forbes2011/`` beside it (rule inputs).
    needs : dict
        ``values`` of ``twolink_decoupled``, ``table4`` and ``twolink_full_order``: their
        ``tracking*`` keys, renamed ``<design>_tracking*``.

    Returns
    -------
    Result
        The tracking metrics of the three designs, ``all_stable_all_payloads``, the time-response
        ratios, and per design ``<design>_feedback_only_*``; logs ``feedback_only``.
    """
    from replicate.forbes2011.twolink.params import load

    v = Values()
    for res, tag in DESIGNS.items():
        for k, x in needs[res].items():
            if k.startswith("tracking"):
                v.add(f"{tag}_{k}", x, tracking_unit(k))
    v.add("all_stable_all_payloads", bool(all(needs[r]["tracking_stable_all_payloads"] for r in DESIGNS)),
          "bool (every design's tracking_stable_all_payloads)")
    dec, rz, fo = (needs[r] for r in DESIGNS)
    v.add("decoupled_over_full_order_residual_rate_x",
          _ratio(dec["tracking_residual_rate"][0], fo["tracking_residual_rate"][0]),
          "RMS tip x rate after the slew (t_b to the horizon), decoupled over full order, nominal [-]")
    v.add("ritz_n5_over_full_order_rms_error", _ratio(rz["tracking_rms_error"], fo["tracking_rms_error"]),
          "RMS tip tracking error, Ritz n = 5 over full order, nominal [-]")
    v.add("decoupled_over_full_order_rms_error", _ratio(dec["tracking_rms_error"], fo["tracking_rms_error"]),
          "RMS tip tracking error, decoupled over full order, nominal [-]")

    # --- the feedback-only slews ---
    P = load(data_dir)
    arm = P.arm()
    results = Path(data_dir).resolve().parents[1] / "results" / "forbes2011"
    ctrl = {tag: _controller(results, res) for res, tag in DESIGNS.items()}
    try:  # one forked worker per design unless option 'workers' says otherwise
        workers = default_workers(options) if "workers" in options else len(DESIGNS)
    except ValueError as exc:
        raise ComputeError(str(exc)) from None
    runs = dict(forked_map(_feedback_only, list(ctrl), workers, (P, arm, ctrl)))
    first = runs["decoupled"]
    travel = float(np.linalg.norm(first.rho_d[-1] - first.rho_d[0]))
    band = FEEDBACK_ONLY_BAND * travel
    v.add("feedback_only_horizon", FEEDBACK_ONLY_HORIZON, "s (each feedback-only slew runs to it)")
    v.add("feedback_only_band", band, f"m ({FEEDBACK_ONLY_BAND:g} of the tip travel |rho_d(t_b) - rho_d(t_a)| = "
                                      f"{travel:.4f} m)")
    settled = []
    channels, units = {}, {"rho": "m", "rho_d": "m", "rho_dot": "m/s", "error_norm": "m", "tau": "N m",
                           "q_e1": "m", "q_e2": "m"}
    notes = {"q_e1": "elastic coordinates of link 1 (unit-mean-square basis)",
             "q_e2": "elastic coordinates of link 2 (unit-mean-square basis)"}
    n1 = arm.n1
    for tag, sim in runs.items():
        e = np.linalg.norm(sim.rho - sim.rho_d, axis=1)
        ts = settling_time(sim.t, e, band)
        settled.append(ts is not None)
        pre = f"{tag}_feedback_only"
        v.add(f"{pre}_settling_time", ts, "s (first time after the last exit from the 2 % band; null: outside the "
                                          "band at the horizon)")
        v.add(f"{pre}_peak_error", float(e.max()), "m")
        v.add(f"{pre}_rms_error", float(np.sqrt(np.mean(e ** 2))), "m")
        v.add(f"{pre}_final_error", float(e[-1]), "m (at the horizon)")
        v.add(f"{pre}_peak_torque", np.abs(sim.tau).max(axis=0).tolist(), "N m (joint 1, joint 2)")
        v.add(f"{pre}_nfev", int(sim.nfev), "right-hand-side calls of the integrator")
        channels[topic_name(tag)] = {"rho": sim.rho, "rho_d": sim.rho_d, "rho_dot": sim.rho_dot, "error_norm": e,
                         "tau": sim.tau, "q_e1": sim.q[:, 2:2 + n1], "q_e2": sim.q[:, 2 + n1:]}
    v.add("feedback_only_all_settled", bool(all(settled)),
          "bool (every design's feedback-only tip error inside the 2 % band at the horizon)")
    ch = P.choices
    series = Series("feedback_only", first.t, channels, units, descriptions=notes,
                    solver={"method": ch.method, "rtol": ch.rtol, "atol": ch.atol, "feedforward": False,
                            "jacobian": "linearized closed loop about theta_b", "horizon": FEEDBACK_ONLY_HORIZON,
                            "tb_minus_ta": ch.tb_minus_ta})
    return Result(v, series=[series])
