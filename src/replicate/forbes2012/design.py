"""Plants, the H2 controller and the hybrid passivity/finite-gain controller (Forbes 2012, Sec. IV-V).

Sign convention everywhere: ``u = -g2(s) y`` (eq. (12)). The hybrid controller keeps
``A*``, ``B*`` of the H2 controller and optimizes the row ``C`` (Sec. IV) to minimize
``J(C) = (C - C*) L (C - C*)^T`` subject to ``delta_2 > 0`` below ``omega_c`` and
``gamma_1 gamma_2 < 1`` above it. Three solvers:

* :func:`hybrid_gkyp` -- the design the results use: for fixed ``A*``, ``B*`` both band
  constraints are LMIs linear in ``C`` by the generalized KYP lemma
  (:mod:`replicate.core.gkyp`), so the design is one SDP (cvxpy), exact and optimal.
* :func:`hybrid_convex` -- the gridded version (benchmark only): the frequency response
  ``g2(jw) = C v(w)``, ``v(w) = (jw I - A*)^-1 B*``, is linear in ``C``: ``Re g2 >= delta`` is a
  linear constraint and ``|g2| <= gamma`` a second-order cone per grid frequency, an SOCP
  that needs a back-off to hold between grid points.
* :func:`hybrid_slsqp` -- the paper's route: SQP (SciPy SLSQP) with finite-difference
  derivatives of the grid values ``delta_2(C)``, ``gamma_2(C)``.

Every design is certified afterwards without a grid (:mod:`replicate.core.hybrid`).
"""
from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import numpy as np

from replicate.core import gkyp
from replicate.core import hybrid as hy
from replicate.core.h2 import GeneralizedPlant, h2_optimal_controller
from replicate.core.lti import System, freqresp
from replicate.core.passivity import certify_spr
from replicate.runtime.result import ComputeError
from replicate.forbes2012.model import filter_ss, plant, series

__all__ = ["Plants", "plants", "h2_generalized_plant", "h2_controller", "butterworth", "augmented",
           "objective_matrix", "objective_matrix_printed", "objective", "objective_integral", "HybridDesign", "hybrid_convex", "hybrid_gkyp",
           "hybrid_slsqp", "band_grids", "certify", "closed_loop_poles", "controller_ss"]


@dataclass(frozen=True)
class Plants:
    gp: System
    g1star: System
    g1: System
    out: dict


def plants(P, beam=None, modal_damping=None, hub_damping=None, input_lever="params") -> Plants:
    """``g_p``, ``g1* = s g_p`` and ``g1 = f g_p`` (Sec. II-B, V-B) of the calibrated model.

    ``input_lever``: ``tau = input_lever u`` [m]; ``"params"`` takes ``P.loop.input_lever``,
    None the printed ``J_theta`` of eq. (5)."""
    c = P.calibrated
    lever = P.loop.input_lever if input_lever == "params" else input_lever
    d = plant(beam if beam is not None else P.beam(), P.loop.mu, P.loop.Kp,
              c.modal_damping if modal_damping is None else modal_damping, P.loop.n_modes,
              c.hub_damping if hub_damping is None else hub_damping, lever)
    g1 = series(d["gp"], filter_ss(P.loop.omega_f, P.loop.zeta_f))
    return Plants(d["gp"], d["g1star"], g1, d["out"])


def h2_generalized_plant(P, pl: Plants):
    """Generalized plant of Sec. IV on the nominal plant g1* (Sec. V-C):
    ``B1 = [sigma_d B2, 0]``, ``D21 = [0, D21]``, ``C1 = [q_p C_rho_mu; q_v C_rho_mu'; 0]``,
    ``D12 = [0; 0; D12]`` (so ``D12^T C1 = 0``, ``D21 B1^T = 0``)."""

    g, w = pl.g1star, P.h2
    n = g.n_states
    B1 = np.hstack([w.sigma_d * g.B, np.zeros((n, 1))])
    D21 = np.array([[0.0, w.D21]])
    C1 = np.vstack([w.q_p * pl.out["rho_mu"], w.q_v * pl.out["rho_mu_dot"], np.zeros(n)])
    D12 = np.array([[0.0], [0.0], [w.D12]])
    return GeneralizedPlant(g.A, B1, g.B, C1, g.C, D12, D21)


def h2_controller(P, pl: Plants) -> System:
    """``g2*(s) = C* (sI - A*)^-1 B*`` of eq. (12) (scipy Riccati solutions)."""

    try:
        Ac, Bc, Cc = h2_optimal_controller(h2_generalized_plant(P, pl))
    except (ComputeError, ValueError, np.linalg.LinAlgError) as exc:  # RiccatiError, or SciPy's own
        raise ComputeError(f"H2 synthesis failed: {exc}") from None
    if np.max(np.linalg.eigvals(Ac).real) >= 0:
        raise ComputeError("H2 controller A* is not Hurwitz: the hybrid parameterization needs a stable A*")
    return System(Ac, Bc, Cc)


def controller_ss(g2star: System, C) -> System:
    """The hybrid controller ``{A*, B*, C, 0}``."""
    return System(g2star.A, g2star.B, np.atleast_2d(np.asarray(C, dtype=float)))


def butterworth(order: int, omega_o: float) -> System:
    """Lowpass Butterworth ``w(s)`` of ``order`` and cutoff ``omega_o`` [rad/s], unit DC gain,
    as a cascade of second-order (and one first-order) sections."""
    if order < 1 or not omega_o > 0:
        raise ComputeError(f"Butterworth filter needs order >= 1 and omega_o > 0, got {order}, {omega_o}")
    secs = []
    for k in range(order // 2):
        th = np.pi * (2 * k + 1) / (2 * order)
        z = np.sin(th)  # damping ratio of the pole pair
        secs.append(System(np.array([[0.0, 1.0], [-omega_o**2, -2 * z * omega_o]]), np.array([[0.0], [1.0]]),
                           np.array([[omega_o**2, 0.0]])))
    if order % 2:
        secs.append(System(np.array([[-omega_o]]), np.array([[1.0]]), np.array([[omega_o]])))
    W = secs[0]
    for s in secs[1:]:
        W = series(W, s)
    # series() puts the first section's state first; make it proper with D = 0 (strictly proper)
    return W


def augmented(g2star: System, W: System):
    """``A_bar``, ``B_bar`` of ``G2,w = G2 W`` (Sec. IV): the filter drives the controller."""
    n, m = g2star.n_states, W.n_states
    Ab = np.block([[g2star.A, g2star.B @ W.C], [np.zeros((m, n)), W.A]])
    Bb = np.vstack([g2star.B @ W.D, W.B])
    return Ab, Bb


def objective_matrix(g2star: System, W: System) -> np.ndarray:
    """``L``: upper n x n block of ``L_bar`` with ``A_bar L_bar + L_bar A_bar^T = -B_bar B_bar^T``
    (the controllability Gramian; the printed ``L_bar A_bar + A_bar^T L_bar = -B_bar B_bar^T``
    is an erratum, see errata.yaml)."""
    from replicate.core.lti import lyap

    Ab, Bb = augmented(g2star, W)
    Lb = lyap(Ab, -Bb @ Bb.T)
    Lb = 0.5 * (Lb + Lb.T)
    return Lb[:g2star.n_states, :g2star.n_states]


def objective_matrix_printed(g2star: System, W: System) -> np.ndarray:
    """The Lyapunov equation as printed in Sec. IV: ``L_bar A_bar + A_bar^T L_bar = -B_bar B_bar^T``."""
    from replicate.core.lti import lyap

    Ab, Bb = augmented(g2star, W)
    Lb = lyap(Ab.T, -Bb @ Bb.T)
    return 0.5 * (Lb + Lb.T)[:g2star.n_states, :g2star.n_states]


def objective(C, Cstar, L) -> float:
    """``J(C) = (C - C*) L (C - C*)^T`` (SISO, C a row)."""
    d = np.ravel(C) - np.ravel(Cstar)
    return float(d @ L @ d)


def objective_integral(g2star: System, C, W: System, n: int = 200001, wmax: float = 1e5) -> float:
    """``J(C) = (1/2 pi) int |H(jw)|^2 dw`` with ``H = (g2* - g2) W`` by quadrature (the
    frequency-domain integral the Lyapunov form stands for; used to check it)."""
    d = System(g2star.A, g2star.B, g2star.C - np.atleast_2d(C))
    w = np.concatenate([np.linspace(0, 10, 20001)[:-1], np.logspace(1, np.log10(wmax), n)])
    h = np.abs(freqresp(d.A, d.B, d.C, d.D, w)[:, 0, 0] * freqresp(W.A, W.B, W.C, W.D, w)[:, 0, 0]) ** 2
    return float(np.trapezoid(h, w) / np.pi)


def band_grids(omega_c: float, points: int, wmax: float):
    """Grids of the two bands: ``[0, omega_c]`` (linear + log) and ``[omega_c, wmax]`` (log)."""
    lo = np.unique(np.concatenate([[0.0], np.logspace(-3, np.log10(omega_c), points)]))
    hi = np.logspace(np.log10(omega_c), np.log10(wmax), points)
    return lo, hi


def _v(g2star: System, w):
    """``v(w) = (jw I - A*)^-1 B*`` for each w: shape (len(w), n), so ``g2(jw) = v(w) @ C``
    (:func:`replicate.core.lti.freqresp` with output matrix I)."""
    return freqresp(g2star.A, g2star.B, np.eye(g2star.n_states), None, w)[:, :, 0]


@dataclass(frozen=True)
class HybridDesign:
    """A solved hybrid design: row ``C``, objective ``J``, solver name, status, iterations, time."""

    C: np.ndarray
    J: float
    solver: str
    status: str
    iterations: int | None
    seconds: float


def hybrid_convex(g2star: System, L, omega_c, gamma1, *, delta_min, gamma_margin, points, wmax,
                  solver="CLARABEL", dc_min=None) -> HybridDesign:
    """The hybrid design as a convex SOCP (cvxpy): minimize ``||R (C - C*)||^2`` (``L = R^T R``)
    subject to ``Re g2(jw) >= delta_min`` on the passive band grid and
    ``|g2(jw)| <= (1 - gamma_margin) / gamma1`` on the finite-gain band grid;
    optionally ``g2(0) >= dc_min`` (the DC-gain constraint of Sec. V-E).

    Raises ComputeError on a status other than ``optimal`` (infeasible, inaccurate, error).
    """
    import cvxpy as cp

    n = g2star.n_states
    lo, hi = band_grids(omega_c, points, wmax)
    Vlo, Vhi = _v(g2star, lo), _v(g2star, hi)
    ev, U = np.linalg.eigh(0.5 * (L + L.T))
    scale = float(ev.max())
    R = (U * np.sqrt(np.clip(ev / scale, 0.0, None))).T  # L / scale = R^T R
    cs = np.ravel(g2star.C)
    c = cp.Variable(n)
    gmax = (1.0 - gamma_margin) / gamma1
    cons = [Vlo.real @ c >= delta_min,
            cp.SOC(gmax * np.ones(hi.size), cp.vstack([Vhi.real @ c, Vhi.imag @ c]), axis=0)]
    if dc_min is not None:
        v0 = -np.linalg.solve(g2star.A, g2star.B).ravel()
        dc_min = float(np.ravel(dc_min)[0])
        cons.append(v0 @ c >= dc_min)
    prob = cp.Problem(cp.Minimize(cp.sum_squares(R @ (c - cs))), cons)
    t0 = time.perf_counter()
    try:
        prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        raise ComputeError(f"hybrid SOCP: solver {solver} failed: {str(exc).splitlines()[0]}") from None
    dt = time.perf_counter() - t0
    if prob.status != cp.OPTIMAL or c.value is None:
        raise ComputeError(f"hybrid SOCP: solver {solver} returned status '{prob.status}'")
    C = np.asarray(c.value, dtype=float)
    iters = prob.solver_stats.num_iters if prob.solver_stats is not None else None
    return HybridDesign(C, objective(C, cs, L), solver, str(prob.status), iters, dt)


GKYP_RETRIES = ({}, {"static_regularization_constant": 1e-7}, {"equilibrate_enable": False})
"""Clarabel settings tried in turn when the SDP ends ``optimal_inaccurate`` (lightly damped
controller poles make the KYP multipliers large); the one that solved is named in ``solver``."""


def hybrid_gkyp(g2star: System, L, omega_c, gamma1, *, delta_min, gamma_margin=0.0, solver="CLARABEL",
                dc_min=None, eps=1e-9) -> HybridDesign:
    """The hybrid design as one SDP by the generalized KYP lemma (:mod:`replicate.core.gkyp`).

    Minimize ``J(C) = (C - C*) L (C - C*)^T`` subject to ``Re g2(jw) >= delta_min`` for
    ``|w| <= omega_c`` (delta_2 > 0) and ``|g2(jw)| <= (1 - gamma_margin) / gamma1`` for
    ``|w| >= omega_c`` (gamma1 gamma2 < 1), both as LMIs linear in ``C`` because ``A*, B*`` are
    fixed: exact, no frequency grid. Optionally ``g2(0) >= dc_min`` (Sec. V-E).

    Numerics: frequency scaled by ``omega_c``, states balanced on ``(A*, B*, C*)``
    (:func:`replicate.core.gkyp.normalize`), the output scaled by the gain bound;
    ``eps`` makes both LMIs strict (``<= -eps I`` in those units). Raises ComputeError on any
    solver status other than ``optimal`` (infeasible, inaccurate, error), with the status.
    """
    import cvxpy as cp


    n = g2star.n_states
    At, Bt, T = gkyp.normalize(g2star.A, g2star.B, omega_c, g2star.C)
    cs_t = (np.atleast_2d(g2star.C) @ T).ravel()
    gmax = (1.0 - gamma_margin) / gamma1
    s = gmax  # output scale: the SDP sees the gain bound |g2~| <= 1
    Ti = np.linalg.inv(T)
    Lt = Ti @ L @ Ti.T * s**2  # J = (c~ - c~*) Lt (c~ - c~*)^T with c = s c~ T^-1
    J0 = float(cs_t @ Lt @ cs_t) / s**2
    ev, U = np.linalg.eigh(0.5 * (Lt + Lt.T) / J0)
    R = (U * np.sqrt(np.clip(ev, 0.0, None))).T
    c = cp.Variable(n)
    cons_re, _ = gkyp.real_part_lmi(At, Bt, c, 0.0, delta_min / s, 1.0, eps=eps)
    cons_g, _ = gkyp.gain_lmi(At, Bt, c, 0.0, (gmax / s) ** 2, 1.0, eps=eps)
    cons = cons_re + cons_g
    if dc_min is not None:
        v0 = -np.linalg.solve(At, Bt).ravel()  # g2(0) = c~ (-A~^-1 B~) s
        cons.append(v0 @ c >= float(np.ravel(dc_min)[0]) / s)
    prob = cp.Problem(cp.Minimize(cp.sum_squares(R @ (c - cs_t / s))), cons)
    t0 = time.perf_counter()
    tried = []
    for opts in GKYP_RETRIES if solver == "CLARABEL" else ({},):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # cvxpy's "may be inaccurate": the status check below
                prob.solve(solver=solver, **opts)
        except cp.error.SolverError as exc:
            tried.append(f"{opts or 'defaults'}: {str(exc).splitlines()[0]}")
            continue
        if prob.status == cp.OPTIMAL and c.value is not None:
            break
        tried.append(f"{opts or 'defaults'}: status '{prob.status}'")
        if prob.status in (cp.INFEASIBLE, cp.UNBOUNDED):
            break
    dt = time.perf_counter() - t0
    if prob.status != cp.OPTIMAL or c.value is None:
        raise ComputeError(f"hybrid GKYP SDP: solver {solver} returned status '{prob.status}' ({'; '.join(tried)})")
    if tried:
        solver = f"{solver} {opts}"
    C = s * np.asarray(c.value, dtype=float) @ Ti
    iters = prob.solver_stats.num_iters if prob.solver_stats is not None else None
    return HybridDesign(C, objective(C, np.ravel(g2star.C), L), f"GKYP SDP cvxpy/{solver}", str(prob.status), iters,
                        dt)


def hybrid_slsqp(g2star: System, L, omega_c, gamma1, *, delta_min, gamma_margin, points, wmax,
                 x0=None, maxiter=1000, constraints="scalar", ftol=1e-10, whiten=False) -> HybridDesign:
    """The paper's route (Sec. IV): SQP (SciPy SLSQP) with finite-difference derivatives.

    ``constraints="scalar"``: the paper's three numbers, ``delta_2(C) = min Re g2`` and
    ``gamma_2(C) = max |g2|`` on the grids (non-smooth in C); ``"vector"``: one constraint
    per grid frequency (smooth). The objective is ``J(C) / J(0)`` in ``x = C / max|C*|``
    (``whiten=True``: in ``z`` with ``C = C* + U diag(ev)^-1/2 z``, ``L = U diag(ev) U^T``, so
    ``J = |z|^2``: L's condition number, ~1e6 here, no longer slows the search);
    default start ``C*`` (infeasible). Raises ComputeError if SLSQP fails or ends infeasible.
    """
    from scipy.optimize import minimize

    lo, hi = band_grids(omega_c, points, wmax)
    Vlo, Vhi = _v(g2star, lo), _v(g2star, hi)
    cs = np.ravel(g2star.C)
    s = float(np.abs(cs).max())
    J0 = objective(np.zeros_like(cs), cs, L)
    Ls = L * s**2 / J0
    gmax = (1.0 - gamma_margin) / gamma1

    if whiten:
        ev, U = np.linalg.eigh(0.5 * (L + L.T))
        T = U / np.sqrt(np.clip(ev, 1e-300, None))[None, :] * np.sqrt(J0) / s  # x = cs/s + T z

        def to_x(z):
            return cs / s + T @ z

        def J(z):
            return float(z @ z)
    else:
        def to_x(x):
            return x

        def J(x):
            d = x - cs / s
            return float(d @ Ls @ d)

    if constraints == "scalar":
        cons = [{"type": "ineq", "fun": lambda z: np.array([(Vlo.real @ (s * to_x(z))).min() / delta_min - 1.0])},
                {"type": "ineq", "fun": lambda z: np.array([1.0 - np.abs(Vhi @ (s * to_x(z))).max() / gmax])}]
    elif constraints == "vector":
        cons = [{"type": "ineq", "fun": lambda z: (Vlo.real @ (s * to_x(z))) / delta_min - 1.0},
                {"type": "ineq", "fun": lambda z: 1.0 - np.abs(Vhi @ (s * to_x(z))) ** 2 / gmax**2}]
    else:
        raise ComputeError(f"hybrid SLSQP: constraints must be 'scalar' or 'vector', got {constraints!r}")
    x0 = cs / s if x0 is None else np.ravel(x0) / s
    if whiten:
        x0 = np.linalg.solve(T, x0 - cs / s)
    t0 = time.perf_counter()
    r = minimize(J, x0, method="SLSQP", constraints=cons, options={"maxiter": maxiter, "ftol": ftol})
    dt = time.perf_counter() - t0
    C = to_x(r.x) * s
    feasible = all(float(np.min(cn["fun"](r.x))) >= -1e-6 for cn in cons)
    if not (r.success and feasible):
        raise ComputeError(f"hybrid SLSQP ({constraints}): {r.message} (feasible: {feasible}, nit {r.nit})")
    return HybridDesign(C, objective(C, cs, L), f"SLSQP finite differences ({constraints}{', whitened' if whiten else ''})", str(r.message),
                        int(r.nit), dt)


def certify(g2: System, omega_c, gamma1, *, delta_cert=0.0, dense=None) -> dict:
    """Grid-free certificate of the hybrid constraints plus dense-grid values.

    ``delta2_positive``: ``Re g2 > delta_cert`` on ``[0, omega_c]`` (no level crossing);
    ``gain_ok``: ``|g2| < 1/gamma1`` on ``[omega_c, inf)``; ``stable``: A* Hurwitz (kappa_2 < inf);
    ``spr``: ``Re g2 > 0`` at every frequency and ``lim w^2 Re g2 > 0`` (SPR, SISO; the grid-free
    :func:`replicate.core.passivity.certify_spr` with ``exact=True``).
    """

    A, B, C, D = g2.A, g2.B, g2.C, g2.D
    dense = np.logspace(-3, 5, 40001) if dense is None else dense
    hp = hy.hybrid_parameters(A, B, C, D, omega_c, dense)
    d_ok = hy.certify_real_part_above(A, B, C, D, delta_cert, (0.0, omega_c))
    g_ok = hy.certify_gain_below(A, B, C, D, 1.0 / gamma1, (omega_c, np.inf))
    # SPR without a grid: Hurwitz, no w with Re g2(jw) = 0, Re g2(0) > 0, lim w^2 Re g2 = -C A B > 0
    sc = certify_spr(A, B, C, dense, D=D, exact=True)
    return {"delta2": hp.delta, "kappa2": hp.kappa, "gamma2": hp.gamma, "gamma1_gamma2": gamma1 * hp.gamma,
            "delta2_certified": bool(d_ok), "gamma_certified": bool(g_ok), "stable": sc.hurwitz, "spr": sc.spr,
            "re_zero_crossings": list(sc.re_crossings)}


def closed_loop_poles(plant_ss: System, ctrl: System) -> np.ndarray:
    """Poles of the negative-feedback loop ``u = -g2 y`` (both strictly proper)."""
    A = np.block([[plant_ss.A, -plant_ss.B @ ctrl.C], [ctrl.B @ plant_ss.C, ctrl.A]])
    return np.linalg.eigvals(A)
