"""Solver survey of the sequential-LMI SPR-constrained H2 synthesis (issue 15, item 3,
"Solver facts"): one function, :func:`solver_survey`, that the option
``solver_survey: true`` of ``synthesis/forbes2011_spr_h2`` and
``benchmarks/bench_synthesis.py`` both call.

Per cvxpy solver (default: every solver installed from the lock), the cold-start run of
the result (``mm_iterations`` majorize-minimize LMI steps, then up to ``qn_iterations``
quasi-Newton LMI steps, as :func:`replicate.synthesis.results.forbes2011_spr_h2.compute`), with
the solver used for every SDP:

* ``status`` ``ok`` or ``failed`` and the solver's ``message`` (a solver that takes no
  semidefinite cone fails at the first SDP with cvxpy's message; a run whose final design
  fails re-verification is ``failed`` too, never certified);
* ``J2`` reached [1] and ``certified`` (the final design re-verified by
  :func:`replicate.synthesis.design.certify`: ``Ac + Ac^T < 0``, an
  independent KYP solve by :data:`VERIFIER`, a Hurwitz closed loop);
* ``max_lmi_residual``: the largest relative LMI violation at the returned point of the
  SDPs whose solutions were used (status ``optimal``; :func:`replicate.synthesis.lmi.lmi_residuals`);
* ``iterations`` (accepted and rejected steps of both phases) and ``sdp_status_counts``;
* whether rescaling was needed: the first SDP of the run (the primal MM step at the cold
  start, margin ``TAUS[0]``) posed at each rung of :data:`SCALINGS`, from none to the full
  rescaling the synthesis uses; ``scaling_statuses`` holds the status of each rung,
  ``scaling_needed`` the first rung whose SDP is ``optimal`` with residual below
  :data:`replicate.synthesis.lmi.RESIDUAL_TOL` (``none``: no rescaling needed;
  null when no rung solves), ``rescaling_needed`` is ``scaling_needed != "none"`` (null
  when no rung solves).

Times [s] are returned apart from the rows (``seconds``): the result puts them in its
``provenance``, never in ``values``; the benchmark writes them into the committed table
``data/synthesis/solver_survey.json`` (:func:`load_survey` reads and checks it; the
report's synthesis section renders it as a benchmark table, not a DAG result).
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from replicate.errors import InputError
from replicate.runtime.result import ComputeError

__all__ = ["solver_survey", "load_survey", "SurveyError", "SCALINGS", "VERIFIER", "ROW_KEYS", "SURVEY_FILE"]

#: the solver of the independent KYP re-verification (the same for every row)
VERIFIER = "CLARABEL"
#: rungs of the rescaling, none to full: (name, plant in real modal coordinates, congruence
#: X = T T^T, variable equilibration)
SCALINGS = (
    ("none", False, False, False),
    ("modal", True, False, False),
    ("modal+congruence", True, True, False),
    ("modal+congruence+equilibration", True, True, True),
)
#: what each row holds (values; times are apart)
ROW_KEYS = ("solver", "status", "message", "J2", "certified", "max_lmi_residual", "iterations",
            "sdp_status_counts", "rescaling_needed", "scaling_needed", "scaling_statuses")
#: where the benchmark writes the table, relative to the project root
SURVEY_FILE = "data/synthesis/solver_survey.json"


class SurveyError(InputError):
    """A malformed survey file (one line: file, key, problem)."""


def _scaling_probe(M, Kp, v0, solver) -> dict:
    """Status of the first SDP of the run at each rung of :data:`SCALINGS`."""
    from replicate.synthesis.design import make_loop
    from replicate.synthesis.lmi import TAUS, AffineLoop, LMIStep

    modal, _ = make_loop(M, Kp)
    raw = AffineLoop(M.plant(1.0), M.dA_dKp, M.dB1_dKp, M.dC1_dKp, M.n_states)
    out = {}
    for name, use_modal, congruence, equilibrate in SCALINGS:
        step = LMIStep(modal if use_modal else raw, False, solver, 1e-9, congruence=congruence,
                     equilibrate=equilibrate)
        _, status, res, _ = step.solve(v0, TAUS[0])
        out[name] = status
    return out


def _run_one(M, Kp, loop, v0, solver, mm_iter, qn_iter) -> tuple[dict, float]:
    from replicate.synthesis.design import builtin_certificate, certify
    from replicate.synthesis.lmi import synthesize, synthesize_qn

    fast_cert = builtin_certificate(loop)

    row = dict.fromkeys(ROW_KEYS)
    row.update(solver=solver, certified=False, message="")
    t0 = time.perf_counter()
    try:
        probe = _scaling_probe(M, Kp, v0, solver)
        row["scaling_statuses"] = probe
        row["scaling_needed"] = next((k for k, s in probe.items() if s == "optimal"), None)
        row["rescaling_needed"] = None if row["scaling_needed"] is None else row["scaling_needed"] != "none"
        mm = synthesize(loop, v0, max_iter=mm_iter, solver=solver, certify=fast_cert)
        qn = synthesize_qn(loop, mm.v, max_iter=qn_iter, solver=solver, certify=fast_cert)
    except (ComputeError, ValueError, ArithmeticError) as exc:  # a survey row, not a result
        # (cvxpy's SolverError is caught inside the steps and reported through ComputeError)
        row.update(status="failed", message=str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
        return row, time.perf_counter() - t0, None
    steps = mm.steps + qn.steps
    counts: dict[str, int] = {}
    for s in steps:
        counts[s.status] = counts.get(s.status, 0) + 1
    hist = mm.J2_history + qn.J2_history[1:]
    cert = certify(loop, qn.v, solver=VERIFIER)
    row.update(J2=float(hist[-1]), certified=bool(cert["certified"]), iterations=mm.iterations + qn.iterations,
               sdp_status_counts=counts,
               max_lmi_residual=max((s.residual for s in steps if s.status == "optimal" and s.residual is not None),
                                    default=None))
    if row["certified"]:
        row["status"] = "ok"
    else:
        row.update(status="failed", message=f"final design fails re-verification ({VERIFIER}): "
                                            f"max eig(Ac + Ac^T) {cert['max_eig_Ac_sym']:.3g}, KYP check "
                                            f"{cert['kyp_check']} ({cert['kyp_status']}), closed-loop abscissa "
                                            f"{cert['closed_loop_abscissa']:.3g}")
    return row, time.perf_counter() - t0, hist


def solver_survey(M, Kp, K_h2, *, solvers=None, mm_iter=2, qn_iter=250) -> dict:
    """Run the cold-start synthesis with each solver.

    Parameters
    ----------
    M : replicate.forbes2011.model.Model
        The single-link model (primary weights).
    Kp : float
        ``Kp`` [N/m] of the unconstrained H2 optimum (the cold start's and the modal
        coordinates' reference).
    K_h2 : tuple of ndarray
        The unconstrained H2 (LQG) controller ``(Ac, Bc, Cc)`` at ``Kp``.
    solvers : sequence of str, optional
        cvxpy solver names (default: ``cvxpy.installed_solvers()``).
    mm_iter, qn_iter : int
        Majorize-minimize and quasi-Newton iterations per run.

    Returns
    -------
    dict
        ``rows`` (one dict per solver with :data:`ROW_KEYS`), ``seconds`` (solver -> wall
        time [s] of its row: provenance, never values), ``histories`` (solver -> J2 per
        iteration, None for a failed run), ``J2_cold_start`` [1],
        ``verifier``, ``scalings`` (the rung names) and ``options``.
    """
    import cvxpy as cp

    from replicate.synthesis.design import cold_start, make_loop

    solvers = list(cp.installed_solvers() if solvers is None else solvers)
    loop, _ = make_loop(M, Kp)
    v0 = cold_start(loop, M, Kp, K_h2)
    rows, seconds, histories = [], {}, {}
    for solver in solvers:
        row, dt, hist = _run_one(M, Kp, loop, v0, str(solver), int(mm_iter), int(qn_iter))
        rows.append(row)
        seconds[str(solver)] = round(dt, 3)
        histories[str(solver)] = hist
    return {"rows": rows, "seconds": seconds, "histories": histories, "J2_cold_start": float(loop.J2(v0)),
            "verifier": VERIFIER,
            "scalings": [s[0] for s in SCALINGS],
            "options": {"mm_iterations": int(mm_iter), "qn_iterations": int(qn_iter), "solvers": solvers}}


# ----------------------------------------------------------------------- the committed table
def _fail(path, key, problem):
    raise SurveyError(f"{path}: key '{key}': {problem}")


def load_survey(path) -> dict | None:
    """Read and check the benchmark's survey table; ``None`` if the file is absent.

    Raises
    ------
    SurveyError
        One line naming the file, the key and the problem.
    """
    path = Path(path)
    if not path.is_file():
        return None
    try:
        doc = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise SurveyError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(doc, dict):
        _fail(path, "(top level)", "not an object")
    for key, typ in (("git_commit", str), ("date", str), ("machine", dict), ("versions", dict), ("rows", list),
                     ("options", dict)):
        if key not in doc:
            _fail(path, key, "missing")
        if not isinstance(doc[key], typ):
            _fail(path, key, f"not a{'n' if typ is dict else ''} {typ.__name__}")
    for i, row in enumerate(doc["rows"]):
        where = f"rows[{i}]"
        if not isinstance(row, dict):
            _fail(path, where, "not an object")
        for k in ROW_KEYS + ("seconds",):
            if k not in row:
                _fail(path, f"{where}.{k}", "missing")
        if row["status"] not in ("ok", "failed"):
            _fail(path, f"{where}.status", f"'{row['status']}' is not ok or failed")
        if not isinstance(row["certified"], bool):
            _fail(path, f"{where}.certified", "not a boolean")
        if row["status"] == "failed" and row["certified"]:
            _fail(path, f"{where}.certified", "a failed row cannot be certified")
        for k in ("J2", "max_lmi_residual", "seconds"):
            if row[k] is not None and not isinstance(row[k], (int, float)):
                _fail(path, f"{where}.{k}", "not a number or null")
    return doc
