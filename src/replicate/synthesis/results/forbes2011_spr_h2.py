"""Result ``forbes2011_spr_h2``: the full-order SPR-constrained H2 problem of Forbes &
Damaren 2011, Sec. 5.3 (same plant, primary weight family), by a sequence of LMIs
(:mod:`replicate.synthesis.lmi`), from a cold start and warm-started from the best NLP
design of the forbes2011 results.

Cold start (no NLP design, no printed parameter): ``Kp`` of the unconstrained H2 (LQG)
optimum (a bounded scalar search over log Kp, as ``forbes2011/h2_optimal``) and a
bank of ``n`` first-order lags ``b_i^2 / (s + omega_i)``, ``omega_i`` log-spaced from
1 rad/s to the plant's highest natural frequency (x 1.05), ``b_i^2`` proportional to
``omega_i`` with the LQG controller's DC gain: SPR with ``Pc = I`` by construction.

Each run (cold and warm) is two phases of LMI problems, every accepted iterate SPR with
the explicit certificate ``Pc = I`` (``max eig(Ac + Ac^T) < 0`` checked in numpy) and
J2 exact (Lyapunov), J2 non-increasing by acceptance: ``mm_iterations`` (option,
default 2) majorize-minimize steps (fixed closed-loop Gramians, :func:`synthesize`),
which move the cold start into a better basin, then up to ``qn_iterations`` (default
250) quasi-Newton LMI steps (:func:`synthesize_qn`). Option ``twolink: true`` adds the
two-link MIMO case (:mod:`replicate.synthesis.twolink`, about a minute; the
``twolink_*`` values are null without it). Option ``solver_survey: true`` adds the
cvxpy solver survey (:func:`replicate.synthesis.survey.solver_survey`: value
``solver_survey``, one row per installed solver; its times per solver in
``provenance.seconds.solver_survey``; absent without it). The final designs are re-verified
by an independent KYP solve (``certified``) and the cross-check tier
(:mod:`replicate.synthesis.crosscheck`). An SDP that is not ``optimal`` or whose LMI
residual exceeds :data:`replicate.synthesis.lmi.RESIDUAL_TOL` is never used (its status
is counted in ``provenance.sdp_status_counts``); when every SDP of the first iteration
fails the result is ``failed`` with the solver's message. The starts, the bound, the
re-verification and the NLP designs are the library :mod:`replicate.synthesis.design`.
"""
from __future__ import annotations

import time
from pathlib import Path

from replicate.runtime.result import ComputeError, Result, Values
from replicate.io.systems import controller
from replicate.synthesis.design import (builtin_certificate, certify, cold_start, load_model, lower_bound,
                                        make_loop, nlp_designs, warm_start)

__all__ = ["compute", "GOAL_REL", "TWOLINK_UNITS"]

#: the issue's goal: cold start within 0.5 % of the best NLP design (or better)
GOAL_REL = 5e-3
#: units of the values of the two-link case (option ``twolink``; :func:`replicate.synthesis.twolink.run`)
TWOLINK_UNITS = {"twolink_J2_certified": "(null: option twolink off)", "twolink_certified": "bool (re-verified)",
                 "twolink_J2_best_nlp": "(lowest J2 of the forbes2011 two-link designs; null: option twolink off)",
                 "twolink_J2_nlp_designs": "{forbes2011 result: J2 [-]}", "twolink_J2_lower_bound": "",
                 "twolink_J2_history": "(J2 per accepted iterate)", "twolink_iterations": "LMI steps",
                 "twolink_J2_cold_start": ""}


def compute(options, data_dir, f2011_data=None, f2011_results=None, results_root=None) -> Result:
    """The full-order SPR-constrained H2 problem by LMIs, cold and warm started
    (module docstring).

    Parameters
    ----------
    options : dict
        ``solver`` (cvxpy solver of the LMI steps, default ``CLARABEL``),
        ``mm_iterations`` (default 2), ``qn_iterations`` (default 250), ``twolink``
        (default false: also the two-link MIMO case), ``twolink_qn_iterations`` (default
        250), ``solver_survey`` (default false: also the cvxpy solver survey).
    data_dir : Path
        ``data/synthesis/``; the forbes2011 inputs are found from it (project root
        ``data_dir/../..``) unless given.
    f2011_data : Path, optional
        ``data/forbes2011/`` (``parameters.yaml``: plant and primary weights).
    f2011_results : Path, optional
        ``results/forbes2011/``: ``full_order`` (summary, ``systems.json``: the warm start),
        ``third_order`` and ``table2`` summaries (the NLP designs compared with).
    results_root : Path, optional
        The run's ``results/`` tree (``python -m replicate compute`` passes its ``--into``
        run's): ``f2011_results`` defaults to its ``forbes2011/``, else to the project's.

    Returns
    -------
    Result
        J2 [-] of the certified cold and warm designs, the lower bound and the NLP designs,
        iteration counts and J2 histories, the re-verification and the cross-check;
        ``systems.json`` (the cold design).

    Raises
    ------
    ComputeError
        A forbes2011 input is missing or failed, every SDP of the first iteration failed,
        or the cold design fails re-verification.
    """
    from replicate.synthesis.lmi import synthesize, synthesize_qn

    root = Path(data_dir).resolve().parents[1]
    f2011_data = Path(f2011_data or root / "data" / "forbes2011")
    f2011_results = Path(f2011_results or Path(results_root or root / "results") / "forbes2011")
    solver = options.get("solver", "CLARABEL")
    mm_iter = int(options.get("mm_iterations", 2))
    qn_iter = int(options.get("qn_iterations", 250))
    P, M = load_model(f2011_data)
    ext = nlp_designs(f2011_results)
    t0 = time.perf_counter()
    Jb, Kp_b, K_h2 = lower_bound(M)
    loop, _ = make_loop(M, Kp_b)

    fast_cert = builtin_certificate(loop)

    def run(v0):
        mm = synthesize(loop, v0, max_iter=mm_iter, solver=solver, certify=fast_cert)
        qn = synthesize_qn(loop, mm.v, max_iter=qn_iter, solver=solver, certify=fast_cert)
        return mm, qn

    v_cold = cold_start(loop, M, Kp_b, K_h2)
    t1 = time.perf_counter()
    cold_mm, cold = run(v_cold)
    t2 = time.perf_counter()
    v_warm = warm_start(loop, ext["full_order_controller"], ext["full_order_Kp"])
    warm_mm, warm = run(v_warm)
    t3 = time.perf_counter()
    hist_cold = cold_mm.J2_history + cold.J2_history[1:]
    hist_warm = warm_mm.J2_history + warm.J2_history[1:]
    # the warm start is a candidate too, its J2 carried over from the forbes2011 summary (a
    # reference of core.decide.select): the LMI steps' design wins when it is not above it,
    # else the start itself is the warm design, so warm <= best NLP holds exactly
    from replicate.core.decide import Candidate, select

    warm_win = select([Candidate("LMI steps", hist_warm[-1], warm.v),
                       Candidate("warm start (forbes2011 full order)", ext["nlp"]["full_order"], v_warm,
                                 reference=True)])
    v_warm_final, Jw = warm_win.payload, warm_win.J2
    c_cold, c_warm = certify(loop, cold.v, solver), certify(loop, v_warm_final, solver)
    if not c_cold["certified"]:
        raise ComputeError(f"cold-start result fails re-verification: {c_cold}")
    from replicate.synthesis.crosscheck import crosscheck

    x_cold, x_warm = crosscheck(loop, cold.v), crosscheck(loop, v_warm_final)
    J_nlp = min(ext["nlp"].values())
    Jc = hist_cold[-1]
    v = Values()
    v.update({"J2_certified": Jc, "J2_certified_warm": Jw}, "")
    v.add("certified", bool(c_cold["certified"] and c_warm["certified"]),
          "bool (cold and warm designs re-verified: Ac + Ac^T < 0, independent KYP solve, Hurwitz loop, Kp > 0)")
    v.update({"J2_lower_bound": Jb, "J2_best_nlp": J_nlp}, "")
    v.add("best_nlp_design", min(ext["nlp"], key=ext["nlp"].get), "forbes2011 design with the lowest J2")
    v.add("J2_paper_best", min(ext["paper"].values()), "")
    v.add("J2_nlp_designs", dict(ext["nlp"]), "{forbes2011 design: J2 [-]}")
    v.add("J2_paper_designs", dict(ext["paper"]), "{printed Ritz design: J2 [-] under the same weights}")
    v.add("iterations", len(hist_cold) - 1, "LMI steps (cold start, majorize-minimize + quasi-Newton)")
    v.add("J2_history", hist_cold, "(J2 per accepted iterate, cold start)")
    v.add("iterations_warm", len(hist_warm) - 1, "LMI steps (warm start)")
    v.add("J2_history_warm", hist_warm, "(J2 per accepted iterate, warm start)")
    v.add("iterations_mm", len(cold_mm.J2_history) - 1, "majorize-minimize LMI steps (cold start)")
    v.add("iterations_mm_warm", len(warm_mm.J2_history) - 1, "majorize-minimize LMI steps (warm start)")
    v.update({"J2_cold_start": hist_cold[0], "J2_warm_start": hist_warm[0]}, "")
    v.add("cold_within_goal", bool(Jc <= J_nlp * (1 + GOAL_REL)), "bool (J2_certified <= J2_best_nlp (1 + GOAL_REL))")
    v.add("cold_gap_to_best_nlp_rel", (Jc - J_nlp) / J_nlp, "(J2_certified - J2_best_nlp) / J2_best_nlp")
    v.add("gap_to_bound_rel", (Jc - Jb) / Jb, "(J2_certified - J2_lower_bound) / J2_lower_bound")
    v.add("warm_le_best_nlp", bool(Jw <= ext["nlp"]["full_order"]),
          "bool (J2_certified_warm <= J2 of the forbes2011 full-order design; exactly: the start is a candidate)")
    v.add("warm_design", warm_win.label, "which candidate is the warm design (core.decide.select)")
    v.add("nonincreasing", bool(all(b <= a for a, b in zip(hist_cold, hist_cold[1:]))
                                and all(b <= a for a, b in zip(hist_warm, hist_warm[1:]))),
          "bool (J2_history and J2_history_warm non-increasing)")
    v.update({"Kp": loop.unpack(cold.v)[3], "Kp_warm": loop.unpack(v_warm_final)[3]}, "N/m")
    v.add("crosscheck_passed", bool(x_cold["passed"] and x_warm["passed"]),
          "bool (crosscheck of both designs: frequency sweep SPR, Hurwitz loop, J2 impulse = Lyapunov)")
    v.add("J2_impulse", x_cold["J2_impulse"], "(J2 of the cold design by the impulse-response integral)")
    v.add("min_re_g", x_cold["min_re_g"], "N s/m (min of Re g(j omega), cold design, crosscheck sweep)")
    if options.get("twolink", False):
        from replicate.synthesis import twolink

        t4 = time.perf_counter()
        v.update(twolink.run(f2011_data, f2011_results, solver=solver, mm_iter=mm_iter,
                             qn_iter=int(options.get("twolink_qn_iterations", 250))), TWOLINK_UNITS)
        t_twolink = round(time.perf_counter() - t4, 3)
    else:
        v.update({"twolink_J2_certified": None, "twolink_J2_best_nlp": None}, TWOLINK_UNITS)
        t_twolink = None
    survey_seconds = None
    if options.get("solver_survey", False):
        from replicate.synthesis.survey import ROW_KEYS, solver_survey

        sv = solver_survey(M, Kp_b, K_h2, mm_iter=mm_iter, qn_iter=qn_iter)
        v.add("solver_survey", sv["rows"], "per installed cvxpy solver: {" + ", ".join(ROW_KEYS) + "} "
                                           "(J2 [-]; see survey.solver_survey)")
        v.add("solver_survey_J2_cold_start", sv["J2_cold_start"], "")
        survey_seconds = sv["seconds"]
    Ac, Bc, Cc, Kp = loop.unpack(cold.v)
    status_counts = {}
    for s in cold_mm.steps + cold.steps + warm_mm.steps + warm.steps:
        status_counts[s.status] = status_counts.get(s.status, 0) + 1
    prov = {"solver": solver, "sdp_status_counts": status_counts,
            "rescaling": "plant in real modal coordinates of A(Kp of the H2 optimum); each LMI after the "
                         "congruence X = T T^T (T = X^(1/2)); variables equilibrated to unit-norm LMI columns",
            "seconds": {"lower_bound": round(t1 - t0, 3), "cold": round(t2 - t1, 3), "warm": round(t3 - t2, 3),
                        "sdp_cold": round(cold_mm.sdp_seconds + cold.sdp_seconds, 3),
                        "sdp_warm": round(warm_mm.sdp_seconds + warm.sdp_seconds, 3),
                        "twolink": t_twolink, "solver_survey": survey_seconds},
            "options": {"mm_iterations": mm_iter, "qn_iterations": qn_iter, "solver": solver,
                        "twolink": bool(options.get("twolink", False)),
                        "solver_survey": bool(options.get("solver_survey", False))},
            "certificate_cold": c_cold, "certificate_warm": c_warm, "family": P.primary}
    systems = {"controller_cold": controller(Ac, Bc, Cc, parameters={"Kp": Kp})}
    return Result(v, provenance=prov, systems=systems)
