"""Issue 6, part 5: numerical failures are surfaced, never a silently plausible number.

Each failure is forced in the real solver (SLSQP with an iteration limit of 1, an
infeasible SDP in CLARABEL and SCS, an integrator that cannot continue past a finite-time
blow-up, a closed loop that is unstable) inside a result's ``compute()``, run through
``python -m replicate compute`` (``cli.main``, in this process): the summary says
``status: failed`` with the solver's message, the declared MCAP logs exist and are empty,
and every published row of the result checks as ``failed`` carrying that message. The
project's own solver wrappers are forced the same way where they exist (Forbes 2012
hybrid design: SLSQP iteration limit, infeasible SOCP).
"""
import contextlib
import io
import json
import sys
import types
from pathlib import Path

import numpy as np
import pytest

from replicate import cli, registry
from replicate.check import check_result
from replicate.runtime.result import ComputeError, Result, Series
from replicate.io.mcaplog import read_log

PAPER, RESULT = "damaren2000", "forced_failure"


def _iteration_limit():
    from scipy.optimize import minimize, rosen

    r = minimize(rosen, np.array([-1.2, 1.0, 0.8]), method="SLSQP", options={"maxiter": 1})
    if not r.success:
        raise ComputeError(f"SLSQP did not converge: {r.message} (nit = {r.nit})")
    return r.x


def _infeasible_sdp(solver):
    import cvxpy as cp

    X = cp.Variable((2, 2), symmetric=True)
    prob = cp.Problem(cp.Minimize(cp.trace(X)), [X >> 0, X[0, 0] <= -1.0])
    try:
        prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        raise ComputeError(f"SDP: solver {solver} failed: {str(exc).splitlines()[0]}") from None
    if prob.status != cp.OPTIMAL:
        raise ComputeError(f"SDP: solver {solver} returned status '{prob.status}'")
    return X.value


def _integrator():
    from scipy.integrate import solve_ivp

    with np.errstate(over="ignore", invalid="ignore"):
        sol = solve_ivp(lambda t, y: y**2, (0.0, 2.0), [1.0], method="RK45", rtol=1e-8)  # y = 1/(1-t)
    if not sol.success:
        raise ComputeError(f"solve_ivp (RK45) failed at t = {sol.t[-1]:.6f} s: {sol.message}")
    return sol.y


def _unstable_loop():
    A = np.array([[0.0, 1.0], [2.0, -0.1]])
    B = np.array([[0.0], [1.0]])
    K = np.array([[1.0, 0.5]])  # too little stiffness: 2 - 1 > 0
    ev = np.linalg.eigvals(A - B @ K)
    if ev.real.max() >= 0:
        raise ComputeError(f"closed loop unstable: max Re(lambda) = {ev.real.max():.4g} 1/s")
    return ev


FAILURES = {
    "iteration_limit": (_iteration_limit, "Iteration limit reached"),
    "infeasible_sdp_clarabel": (lambda: _infeasible_sdp("CLARABEL"), "infeasible"),
    "infeasible_sdp_scs": (lambda: _infeasible_sdp("SCS"), "infeasible"),
    "integrator": (_integrator, "solve_ivp (RK45) failed"),
    "unstable_loop": (_unstable_loop, "closed loop unstable"),
}


@pytest.fixture
def forced_result(monkeypatch):
    """Register ``damaren2000/forced_failure`` (one MCAP log) whose compute runs ``which``."""
    import dataclasses

    entry = registry.Entry(PAPER, RESULT, logs=("run",), data=(), summary="x")  # a module only in sys.modules
    real = registry.paper
    with_entry = dataclasses.replace(real(PAPER), results=real(PAPER).results + (entry,))
    monkeypatch.setattr(registry, "paper", lambda name: with_entry if name == PAPER else real(name))
    mod = types.ModuleType(entry.module)
    monkeypatch.setitem(sys.modules, entry.module, mod)

    def install(which):
        fn, _ = FAILURES[which]

        def compute(options, data_dir):
            x = np.asarray(fn(), dtype=float)  # a failure raises before any value exists
            t = np.arange(3.0)
            return Result(values={"x": float(np.ravel(x)[0])},
                          series=(Series("run", t, {"/out": {"x": t}}, units={"x": "s"}),))

        mod.compute = compute
        return entry

    return install


def _published(tmp_path):
    doc = {"paper": PAPER, "entries": [
        {"id": "forced_x", "result": RESULT, "key": "x", "quantity": "x", "value": 1.0, "printed": "1.0",
         "unit": "", "source": "test", "kind": "prediction", "tolerance": {"abs": 1e-6, "rel": 0},
         "reason": "forced failure test"}]}
    p = tmp_path / "published.yaml"
    p.write_text(json.dumps(doc).replace("1e-06", "1.0e-6"))  # PyYAML reads 1e-06 as a string
    return p


@pytest.mark.parametrize("which", sorted(FAILURES))
def test_forced_failure_gives_failed_summary_and_failed_check(which, forced_result, tmp_path):
    forced_result(which)
    out = tmp_path / "out"
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        rc = cli.main(["compute", PAPER, RESULT, "--out", str(out)])
    assert rc == 0, err.getvalue()  # the DAG finishes; the failure is in the summary
    summary = json.loads((out / "summary.json").read_text())
    expected = FAILURES[which][1]
    assert summary["status"] == "failed"
    assert expected in summary["message"], summary["message"]
    assert summary["values"] == {}, "a failed result carries no numbers"
    assert "FAILED" in err.getvalue() and expected in err.getvalue()
    log = read_log(out / "run.mcap")  # declared outputs exist so the DAG can finish ...
    assert log.channels == {}  # ... and hold no data
    rows = check_result(PAPER, RESULT, _published(tmp_path), out / "summary.json")
    assert [r["status"] for r in rows] == ["failed"]
    assert rows[0]["reproduced"] is None and expected in rows[0]["deviation"]


def test_nonfinite_value_never_checks_as_reproduced(tmp_path):
    """A NaN or infinity that slipped into ``values`` is written as null and fails its check."""
    from replicate.io.tables import write_json

    for bad in (float("nan"), float("inf")):
        p = tmp_path / "summary.json"
        write_json(p, {"paper": PAPER, "result": RESULT, "status": "ok", "message": "", "values": {"x": bad},
                       "units": {"x": ""}, "provenance": {}})
        assert json.loads(p.read_text())["values"]["x"] is None
        rows = check_result(PAPER, RESULT, _published(tmp_path), p)
        assert [r["status"] for r in rows] == ["failed"]


# ----------------------------------------------------------------- the project's own solvers
@pytest.fixture(scope="module")
def forbes2012_design():
    D = pytest.importorskip("replicate.forbes2012.design")
    H = pytest.importorskip("replicate.forbes2012.hybrid_design")
    params = pytest.importorskip("replicate.forbes2012.params")
    if not hasattr(H, "design_hybrid") or not hasattr(D, "hybrid_slsqp"):
        pytest.skip("Forbes 2012 hybrid design API not present")
    P = params.load(Path(registry.__file__).resolve().parents[2] / "data" / "forbes2012")
    syn = H.design_hybrid(P)
    return D, P, syn.g2star, syn.L


def _kw(P):
    h = P.hybrid
    return dict(delta_min=h.delta_min, gamma_margin=h.gamma_margin, points=h.grid_points, wmax=h.grid_max)


def test_forbes2012_slsqp_iteration_limit_is_a_compute_error(forbes2012_design):
    D, P, g2s, L = forbes2012_design
    with pytest.raises(ComputeError, match="hybrid SLSQP.*Iteration limit reached"):
        D.hybrid_slsqp(g2s, L, P.hybrid.omega_c, P.hybrid.gamma1, maxiter=1, **_kw(P))


def test_forbes2012_infeasible_socp_is_a_compute_error(forbes2012_design):
    D, P, g2s, L = forbes2012_design
    kw = _kw(P)
    kw["delta_min"] = 1e6  # Re g2 >= 1e6 on the passive band and |g2| small above it: infeasible
    with pytest.raises(ComputeError, match="hybrid SOCP: solver .* (returned status 'infeasible|failed)"):
        D.hybrid_convex(g2s, L, P.hybrid.omega_c, P.hybrid.gamma1, solver=P.hybrid.solver, **kw)
