"""The library of the sequential-LMI SPR-constrained H2 synthesis of the single-link
problem (Forbes & Damaren 2011, Sec. 5.3; issue 15): the plant in real modal coordinates
as an :class:`~replicate.synthesis.lmi.AffineLoop`, the unconstrained H2 (LQG) bound, the
cold and warm starts, the re-verification of an iterate (:func:`certify`) and the
forbes2011 NLP designs it is compared with (read from their summaries).

Used by the result :mod:`replicate.synthesis.results.forbes2011_spr_h2` (its ``compute``),
the solver survey (:mod:`replicate.synthesis.survey`), the two-link case
(:mod:`replicate.synthesis.twolink`) and ``benchmarks/bench_synthesis.py``; it imports no
result module. Reference: the problem of Forbes & Damaren 2011, Sec. 5.3 (plant and
primary weights of ``data/forbes2011/parameters.yaml``), J2 exact (Lyapunov,
:meth:`~replicate.synthesis.lmi.AffineLoop.J2`) and the SPR certificate ``Pc = I``
(:func:`builtin_certificate`), re-verified by an independent KYP solve (:func:`certify`).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from replicate.io.systems import read_systems
from replicate.runtime.result import ComputeError

__all__ = ["load_model", "modal_transform", "make_loop", "lower_bound", "cold_start", "warm_start",
           "builtin_certificate", "certify", "ROUNDOFF", "read_values", "nlp_designs"]


def load_model(f2011_data):
    """``(P, M)``: the forbes2011 parameters (``f2011_data/parameters.yaml``) and the
    single-link :class:`~replicate.forbes2011.model.Model` of their primary weights."""
    from replicate.forbes2011.model import Model
    from replicate.forbes2011.params import load

    P = load(Path(f2011_data))
    return P, Model(P.link, P.disc, P.mu, P.weights)


def modal_transform(A):
    """Real modal coordinates of a plant whose poles are lightly damped pairs."""
    w, V = np.linalg.eig(A)
    idx = [i for i in range(w.size) if w[i].imag > 0]
    if 2 * len(idx) != w.size:
        raise ComputeError("plant has real open-loop poles: the modal rescaling expects lightly damped pairs")
    return np.hstack([np.column_stack([V[:, i].real, V[:, i].imag]) for i in idx])


def make_loop(M, Kp_ref):
    """:class:`AffineLoop` of the full-order problem, plant in real modal coordinates of
    ``A(Kp_ref)`` (a rescaling: J2 and the SPR set do not change)."""
    from replicate.synthesis.lmi import AffineLoop

    T = modal_transform(M.plant(Kp_ref).A)
    return AffineLoop(M.plant(1.0), M.dA_dKp, M.dB1_dKp, M.dC1_dKp, M.n_states, T), T


def lower_bound(M):
    """Unconstrained H2 optimum over Kp: (J2, Kp, (Ac, Bc, Cc))."""
    from scipy.optimize import minimize_scalar

    from replicate.forbes2011.optimize import lqg_J2

    res = minimize_scalar(lambda lk: lqg_J2(M, np.exp(lk))[0], bounds=(np.log(1e-2), np.log(1e3)),
                          method="bounded", options={"xatol": 1e-8})
    Kp = float(np.exp(res.x))
    J, K = lqg_J2(M, Kp)
    return J, Kp, K


def cold_start(loop, M, Kp, K_h2):
    """Design vector of the cold start (:mod:`replicate.synthesis.results.forbes2011_spr_h2`):
    a bank of ``n`` first-order lags ``b_i^2 / (s + omega_i)``, ``omega_i`` log-spaced from
    1 rad/s to 1.05 x the plant's highest natural frequency at ``Kp``, ``b_i^2`` proportional
    to ``omega_i`` with the DC gain of the LQG controller ``K_h2 = (Ah, Bh, Ch)``: SPR with
    ``Pc = I`` by construction."""
    Ah, Bh, Ch = K_h2
    n = loop.n
    w_max = float(np.abs(np.linalg.eigvals(M.plant(Kp).A)).max())
    om = np.logspace(0.0, np.log10(1.05 * w_max), n)
    dc = float((Ch @ np.linalg.solve(-Ah, Bh)).item())
    if dc <= 0:
        raise ComputeError(f"LQG controller DC gain {dc:.3g} is not positive: no lag bank matches it")
    return loop.pack(-np.diag(om), np.sqrt(om * dc / n), Kp)


def warm_start(loop, ctrl, Kp):
    """Design vector of a stored SPR controller (a ``systems.json`` entry ``{A, B, C, D}``,
    D = 0) in KYP coordinates."""
    from replicate.forbes2011.embedding import to_kyp_coordinates

    A, b = to_kyp_coordinates(ctrl["A"], ctrl["B"], ctrl["C"])
    return loop.pack(A, b, Kp)


def builtin_certificate(loop):
    """``v -> bool``: the explicit certificate ``Pc = I`` of an iterate of ``loop``
    (``Pc Bc = Cc^T`` holds by the parametrization): ``max eig(Ac + Ac^T) < 0``, checked in
    numpy (the ``certify`` callback of :func:`replicate.synthesis.lmi.synthesize` and
    :func:`~replicate.synthesis.lmi.synthesize_qn`, run at every accepted iterate)."""

    def check(v):
        Ac = loop.unpack(v)[0]
        return bool(np.linalg.eigvalsh(Ac + Ac.T).max() < 0)

    return check


#: the built-in certificate Pc = I counts when max eig(Ac + Ac^T) is below minus this
#: bound times n ||Ac + Ac^T||_2: eigvalsh is backward stable (error <~ n eps ||.||), x 64
ROUNDOFF = 64 * np.finfo(float).eps


def certify(loop, v, solver="CLARABEL") -> dict:
    """Re-verify an iterate: the built-in certificate ``Pc = I`` (``Ac + Ac^T < 0`` beyond
    its round-off bound :data:`ROUNDOFF`; ``Pc Bc = Cc^T`` holds by the parametrization), a
    Hurwitz closed loop, ``Kp > 0``, and an independent KYP solve that must not contradict
    it (:func:`replicate.core.passivity.kyp_check`: threshold relative to the margin that
    ``Pc = I`` has in the solve's normalization, not an absolute 1e-9, which the warm
    design's margin, ~2e-11 there, put on either side with the BLAS kernel; issue 23).

    ``kyp_check`` is "confirmed" when the solve resolves the margin, "unresolved" when the
    design's margin lies below the solver's resolution (the SDP is then consistent with the
    certificate, and the proof is the built-in certificate, exact in numpy)."""
    from replicate.core.passivity import kyp_check

    Ac, Bc, Cc, Kp = loop.unpack(v)
    S = Ac + Ac.T
    built_in = float(np.linalg.eigvalsh(S).max())
    bound = float(ROUNDOFF * Ac.shape[0] * np.linalg.norm(S, 2))
    chk = kyp_check(Ac, Bc, Cc, np.eye(Ac.shape[0]), solver=solver)
    A, _, _ = loop.matrices(v)
    abscissa = float(np.linalg.eigvals(A).real.max())
    kp_pos = bool(np.min(np.linalg.eigvalsh(np.atleast_2d(Kp))) > 0)
    ok = bool(built_in < -bound and chk.verdict != "contradicted" and abscissa < 0 and kp_pos
              and np.linalg.norm(Bc) > 0)
    return {"certified": ok, "max_eig_Ac_sym": built_in, "roundoff_bound": bound, "kyp_check": chk.verdict,
            "kyp_status": chk.status, "kyp_t": chk.t, "kyp_margin_design": chk.t_design,
            "kyp_threshold": chk.threshold, "closed_loop_abscissa": abscissa}


def read_values(results_dir, name) -> dict:
    """``values`` of ``<results_dir>/<name>/summary.json`` (a forbes2011 result); a missing
    or failed result is a :class:`ComputeError` naming it."""
    p = Path(results_dir) / name / "summary.json"
    if not p.is_file():
        raise ComputeError(f"{p}: missing (build forbes2011/{name} first)")
    s = json.loads(p.read_text())
    if s["status"] != "ok":
        raise ComputeError(f"forbes2011/{name} failed: {s.get('message', '')}")
    return s["values"]


def nlp_designs(results_dir) -> dict:
    """J2 of every SPR design of the forbes2011 results (primary family) and the printed
    Ritz designs evaluated under the same weights."""
    r = Path(results_dir)

    def read(name):
        return read_values(r, name)

    full, third, t2 = read("full_order"), read("third_order"), read("table2")
    nlp = {"full_order": full["J2"], "third_order": third["J2"]}
    nlp.update({f"ritz_n{n}": J for n, J in zip(t2["n"], t2["J2_optimized"])})
    paper = {f"ritz_n{n}": J for n, J in zip(t2["n"], t2["J2_at_published"])}
    systems = read_systems(r / "full_order" / "systems.json")
    return {"nlp": nlp, "paper": paper, "full_order_controller": systems["controller"],
            "full_order_Kp": full["Kp"]}
