"""Sequential-LMI synthesis of full-order SPR controllers that minimize J2 (issue 15).

The controller ``g(s) = b^T (sI - Ac)^-1 b`` is written in the coordinates where its
KYP matrix is the identity (eqs. (1a)-(1b) of Forbes & Damaren 2011 with ``Pc = I``), so
the SPR set is the convex set ``Ac + Ac^T <= -eps I`` (``Cc = b^T``); the proportional
prewrap ``Kp`` [N/m] enters the generalized plant affinely (eq. (4)). With the design
vector ``v = [vec(Ac), b, Kp]`` the closed loop ``(A(v), B(v), C(v))`` of
:func:`replicate.core.h2.closed_loop` is affine in ``v``.

Two LMI steps, both majorize-minimize (MM) steps of ``J2^2`` over that convex SPR set:

* primal (controllability) step: ``X`` fixed at the controllability Gramian of the
  current iterate shifted by ``sigma/2`` (``sigma = 2 tau alpha``, ``alpha`` the loop's
  stability margin [1/s]), so the current iterate is strictly feasible with slack
  ``sigma X``; minimize ``tr C(v) X C(v)^T`` subject to
  ``A(v) X + X A(v)^T + B(v) B(v)^T <= 0`` (Schur complement), which bounds the new
  Gramian by ``X``;
* dual (observability) step: the same on ``(A^T, C^T, B^T)``.

Each LMI is posed after the congruence ``X = T T^T`` (``T = X^(1/2)``), so its data are
O(1) whatever the Gramian's conditioning (the rescaling is recorded in the provenance).
Every candidate is re-evaluated exactly: J2 by a Lyapunov equation, the closed loop
Hurwitz, the SPR certificate; a candidate is accepted only if J2 does not increase, so
the sequence ``J2_history`` is non-increasing by construction.

The MM steps stall (a known property of fixed-Lyapunov alternation) well above a local
minimum; :func:`synthesize_qn` continues with quasi-Newton LMI steps: a BFGS model of J2
(exact adjoint gradient) minimized over the same convex SPR set within a trust region,
then an Armijo backtracking on the exact J2 along the segment, which stays in the
convex SPR set.
"""
from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from replicate.runtime.result import ComputeError

__all__ = ["AffineLoop", "LMIStep", "StepReport", "SynthesisResult", "synthesize", "synthesize_qn", "J2_and_gradient",
           "lmi_residuals", "TAUS", "RESIDUAL_TOL"]

#: Lyapunov margins tried per iteration (relative to ||B B^T||); the best candidate wins
TAUS = (1e-1, 1e-2, 1e-3)
#: an 'optimal' SDP whose LMIs are violated by more than this (relative) at the returned
#: point counts as inaccurate
RESIDUAL_TOL = 1e-6


class AffineLoop:
    """Closed loop ``(A(v), B(v), C(v))`` of a generalized plant affine in its
    proportional prewrap (scalar ``Kp`` [N/m] for one link, the entries
    ``(k11, k12, k22)`` of a symmetric 2 x 2 ``Kp`` for two links).

    Parameters
    ----------
    P1 : GeneralizedPlant
        Plant prewrapped with ``Kp = 1`` [N/m] (SISO).
    dA, dB1, dC1 : ndarray
        Derivatives of ``A``, ``B1``, ``C1`` with respect to ``Kp``.
    n : int
        Controller order.
    T : ndarray, optional
        Plant state similarity (rescaling; J2 is invariant).

    See :meth:`from_family` for the general (MIMO) form.
    """

    def __init__(self, P1, dA, dB1, dC1, n, T=None, *, k_ref=(1.0,), dirs=None, kp_matrix=False):
        N = P1.A.shape[0]
        T = np.eye(N) if T is None else np.asarray(T, dtype=float)
        Ti = np.linalg.inv(T)
        dirs = [(dA, dB1, dC1)] if dirs is None else dirs
        self.A0, self.B10, self.B2 = Ti @ P1.A @ T, Ti @ P1.B1, Ti @ P1.B2
        self.C1, self.C2 = P1.C1 @ T, P1.C2 @ T
        self.dirs = [(Ti @ a @ T, Ti @ b, c @ T) for a, b, c in dirs]
        self.D12, self.D21 = P1.D12, P1.D21
        self.m = self.B2.shape[1]
        if self.C2.shape[0] != self.m:
            raise ComputeError(f"the SPR synthesis needs a square plant, got {self.m} inputs and "
                               f"{self.C2.shape[0]} measurements")
        self.k_ref = np.asarray(k_ref, dtype=float)
        self.nk = len(self.dirs)
        self.kp_matrix = bool(kp_matrix)
        self.N, self.n, self.T = N, n, T
        self.nv = n * n + n * self.m + self.nk
        z = np.zeros(self.nv)
        self.Az, self.Bz, self.Cz = self.matrices(z)
        eye = np.eye(self.nv)
        self.EA = np.stack([(self.matrices(e)[0] - self.Az).ravel() for e in eye], 1)
        self.EB = np.stack([(self.matrices(e)[1] - self.Bz).ravel() for e in eye], 1)
        self.EC = np.stack([(self.matrices(e)[2] - self.Cz).ravel() for e in eye], 1)

    @classmethod
    def from_symmetric_kp(cls, plant, Kp_ref, n, T=None):
        """Two-link form: ``plant(Kp)`` affine in a symmetric 2 x 2 ``Kp`` (checked)."""
        Kp_ref = np.asarray(Kp_ref, dtype=float)
        basis = [np.array([[1.0, 0.0], [0.0, 0.0]]), np.array([[0.0, 1.0], [1.0, 0.0]]),
                 np.array([[0.0, 0.0], [0.0, 1.0]])]
        P0 = plant(Kp_ref)
        dirs = []
        for E in basis:
            Pe = plant(Kp_ref + E)
            dirs.append((Pe.A - P0.A, Pe.B1 - P0.B1, Pe.C1 - P0.C1))
        Pt = plant(Kp_ref + 0.5 * basis[0] - 0.25 * basis[1])
        dA = 0.5 * dirs[0][0] - 0.25 * dirs[1][0]
        if not np.allclose(Pt.A - P0.A, dA, rtol=1e-9, atol=1e-9 * np.abs(P0.A).max()):
            raise ComputeError("the plant is not affine in Kp")
        k_ref = (Kp_ref[0, 0], Kp_ref[0, 1], Kp_ref[1, 1])
        return cls(P0, None, None, None, n, T, k_ref=k_ref, dirs=dirs, kp_matrix=True)

    def unpack(self, v):
        """``(Ac, Bc, Cc, Kp)`` of the design vector (``Cc = Bc^T``; ``Kp`` a float, or a
        2 x 2 matrix for the two-link form)."""
        n, m = self.n, self.m
        v = np.asarray(v, dtype=float)
        Ac = v[:n * n].reshape(n, n)
        b = v[n * n:n * n + n * m].reshape(n, m)
        k = v[n * n + n * m:]
        Kp = np.array([[k[0], k[1]], [k[1], k[2]]]) if self.kp_matrix else float(k[0])
        return Ac, b, b.T.copy(), Kp

    def pack(self, Ac, b, Kp):
        if self.kp_matrix:
            Kp = np.asarray(Kp, dtype=float)
            k = [Kp[0, 0], 0.5 * (Kp[0, 1] + Kp[1, 0]), Kp[1, 1]]
        else:
            k = [float(Kp)]
        return np.concatenate([np.ravel(Ac), np.ravel(b), k])

    def k_constraints(self, vexpr, kmin=1e-3):
        """cvxpy constraints keeping the prewrap positive (definite)."""
        import cvxpy as cp

        k = vexpr[self.n * self.n + self.n * self.m:]
        if self.kp_matrix:
            K = cp.bmat([[k[0], k[1]], [k[1], k[2]]])
            return [0.5 * (K + K.T) >> kmin * np.eye(2)]
        return [k[0] >= kmin]

    def matrices(self, v):
        Ac, b, Cc, _ = self.unpack(v)
        k = np.asarray(v[self.n * self.n + self.n * self.m:], dtype=float) - self.k_ref
        Ap, B1, C1 = self.A0.copy(), self.B10.copy(), self.C1.copy()
        for ki, (a, bb, c) in zip(k, self.dirs):
            Ap, B1, C1 = Ap + ki * a, B1 + ki * bb, C1 + ki * c
        A = np.block([[Ap, -self.B2 @ Cc], [b @ self.C2, Ac]])
        B = np.vstack([B1, b @ self.D21])
        C = np.hstack([C1, -self.D12 @ Cc])
        return A, B, C

    def J2(self, v) -> float:
        """Exact J2 (H2 norm by the observability Gramian); inf for a non-Hurwitz loop."""
        from replicate.core.h2 import UnstableError, h2_norm

        A, B, C = self.matrices(v)
        try:
            return h2_norm(A, B, C)
        except UnstableError:
            return float("inf")


@dataclass
class StepReport:
    kind: str
    tau: float
    status: str
    J2: float | None
    residual: float | None


@dataclass
class SynthesisResult:
    v: np.ndarray
    J2_history: list
    iterations: int
    steps: list = field(default_factory=list)
    seconds: float = 0.0
    sdp_seconds: float = 0.0


def _maps(Tl, Tr, E, shape):
    r, c = shape
    return np.stack([(Tl @ E[:, j].reshape(r, c) @ Tr).ravel() for j in range(E.shape[1])], 1)


def _transpose_map(E, r, c):
    """Columns vec(M) (r x c, C order) -> vec(M^T)."""
    return E.reshape(r, c, -1).transpose(1, 0, 2).reshape(r * c, -1)


class LMIStep:
    """One parametrized (DPP) LMI step: compiled once, data refreshed per iterate."""

    def __init__(self, loop: AffineLoop, dual: bool, solver: str, eps: float, *, congruence=True,
                 equilibrate=True):
        import cvxpy as cp

        self.loop, self.dual, self.solver = loop, dual, solver
        # the rescalings (both on by default; off only to measure whether they are needed,
        # :mod:`replicate.synthesis.survey`)
        self.congruence, self.equilibrate = bool(congruence), bool(equilibrate)
        nx = loop.N + loop.n
        nw, nz = loop.Bz.shape[1], loop.Cz.shape[0]
        if dual:
            nw, nz = nz, nw
            self.E = (_transpose_map(loop.EA, nx, nx), _transpose_map(loop.EC, nz, nx),
                      _transpose_map(loop.EB, nx, nw))
            self.Z = (loop.Az.T, loop.Cz.T, loop.Bz.T)
        else:
            self.E = (loop.EA, loop.EB, loop.EC)
            self.Z = (loop.Az, loop.Bz, loop.Cz)
        nv, n = loop.nv, loop.n
        self.u = cp.Variable(nv)
        self.D = cp.Parameter(nv, nonneg=True)
        self.v = cp.multiply(self.D, self.u)
        self.MA, self.a0 = cp.Parameter((nx * nx, nv)), cp.Parameter(nx * nx)
        self.MB, self.b0 = cp.Parameter((nx * nw, nv)), cp.Parameter(nx * nw)
        self.MC, self.c0 = cp.Parameter((nz * nx, nv)), cp.Parameter(nz * nx)
        At = cp.reshape(self.MA @ self.u + self.a0, (nx, nx), order="C")
        Bt = cp.reshape(self.MB @ self.u + self.b0, (nx, nw), order="C")
        Ct = cp.reshape(self.MC @ self.u + self.c0, (nz, nx), order="C")
        L = cp.bmat([[-(At + At.T), Bt], [Bt.T, np.eye(nw)]])
        Ac = cp.reshape(self.v[:n * n], (n, n), order="C")
        S = Ac + Ac.T
        self.L, self.S, self.eps = L, S, eps
        self.prob = cp.Problem(cp.Minimize(cp.sum_squares(Ct)),
                               [0.5 * (L + L.T) >> 0, 0.5 * (S + S.T) << -eps * np.eye(n)]
                               + loop.k_constraints(self.v))
        self.nx = nx

    def solve(self, v, tau):
        """Candidate design vector (or None), status, relative LMI residual, SDP seconds."""
        from replicate.core.lti import lyap

        A, B, C = self.loop.matrices(v)
        if self.dual:
            A, B, C = A.T, C.T, B.T
        # margin proportional to X: (A + sigma/2 I) X + X (A + sigma/2 I)^T + B B^T = 0 with
        # sigma = tau * 2 * (stability margin), so the current iterate has slack sigma X
        # (sigma I after the congruence)
        alpha = -float(np.linalg.eigvals(A).real.max())
        sigma = tau * 2.0 * alpha
        # (+ 1e-9 ||B B^T|| I: uncontrollable controller states would leave X singular)
        Q = B @ B.T
        X = lyap(A + 0.5 * sigma * np.eye(self.nx), -(Q + 1e-9 * np.linalg.norm(Q, 2) * np.eye(self.nx)))
        ev, U = np.linalg.eigh(0.5 * (X + X.T))
        if ev.min() <= 0:
            return None, "Lyapunov solution not positive definite", None, 0.0
        T, Ti = (U * np.sqrt(ev)) @ U.T, (U / np.sqrt(ev)) @ U.T
        EA, EB, EC = self.E
        Az, Bz, Cz = self.Z
        if self.congruence:
            self.MA.value, self.a0.value = _maps(Ti, T, EA, Az.shape), (Ti @ Az @ T).ravel()
            self.MB.value, self.b0.value = _maps(Ti, np.eye(Bz.shape[1]), EB, Bz.shape), (Ti @ Bz).ravel()
        else:
            # the same LMI without the congruence: [[-(A X + X A^T), B], [B^T, I]] >= 0
            Xs = 0.5 * (X + X.T)
            self.MA.value, self.a0.value = _maps(np.eye(self.nx), Xs, EA, Az.shape), (Az @ Xs).ravel()
            self.MB.value, self.b0.value = EB.copy(), Bz.ravel()
        self.MC.value, self.c0.value = _maps(np.eye(Cz.shape[0]), T, EC, Cz.shape), (Cz @ T).ravel()
        # variable equilibration: v = D u with the columns of the scaled LMI data of unit norm
        col = np.sqrt(np.sum(self.MA.value ** 2, 0) + np.sum(self.MB.value ** 2, 0))
        D = 1.0 / np.where(col > 0, col, 1.0) if self.equilibrate else np.ones(col.size)
        self.D.value = D
        self.MA.value, self.MB.value, self.MC.value = self.MA.value * D, self.MB.value * D, self.MC.value * D
        msg, res, dt = _solve_checked(self.prob, self.solver, self.u,
                                      lambda: lmi_residuals(self.L.value, self.S.value, self.eps))
        if msg != "optimal":
            return None, msg, res, dt
        return np.array(self.D.value * self.u.value, dtype=float), msg, res, dt


def _solve_checked(prob, solver, u, residual):
    """Solve one SDP step: ``(message, residual, seconds)``. The message is ``"optimal"`` only
    when the solver says so, the variable ``u`` has a value and ``residual()`` (the largest
    relative LMI violation at the returned point) is within :data:`RESIDUAL_TOL`; otherwise
    it is the solver's error, its status, or "inaccurate: ..." (one implementation for the
    MM and the quasi-Newton steps)."""
    import cvxpy as cp

    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # read the status instead
            prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        return f"solver error: {str(exc).splitlines()[0]}", None, time.perf_counter() - t0
    dt = time.perf_counter() - t0
    if prob.status != "optimal" or u.value is None:
        return str(prob.status), None, dt
    res = residual()
    if res > RESIDUAL_TOL:
        return f"inaccurate: LMI residual {res:.2e} > {RESIDUAL_TOL:g}", res, dt
    return "optimal", res, dt


def _nsd_violation(S, eps) -> float:
    """Relative violation of ``S <= -eps I`` (S symmetrized)."""
    S = 0.5 * (S + S.T)
    return max(0.0, float(np.linalg.eigvalsh(S).max()) + eps) / max(1.0, float(np.abs(S).max()))


def lmi_residuals(L, S, eps) -> float:
    """Largest relative violation of ``L >= 0`` and ``S <= -eps I`` at a returned point."""
    L = 0.5 * (L + L.T)
    rL = max(0.0, -float(np.linalg.eigvalsh(L).min())) / max(1.0, float(np.abs(L).max()))
    return max(rL, _nsd_violation(S, eps))


def synthesize(loop: AffineLoop, v0, *, max_iter=30, solver="CLARABEL", eps=1e-9, taus=TAUS, rtol=1e-7,
               time_budget=None, certify=None) -> SynthesisResult:
    """MM sequence from ``v0`` (an SPR design in KYP coordinates).

    Stops after ``max_iter`` iterations, when an iteration lowers J2 by less than ``rtol``
    (relative), or when ``time_budget`` [s] is spent. ``certify(v) -> bool`` re-verifies
    each accepted candidate (a candidate that fails it is rejected). Raises
    :class:`ComputeError` when every SDP of the first iteration fails (the solver's message).
    """
    t_start = time.perf_counter()
    v = np.asarray(v0, dtype=float)
    J = loop.J2(v)
    if not np.isfinite(J):
        raise ComputeError("the start does not stabilize the closed loop")
    steps = [LMIStep(loop, False, solver, eps), LMIStep(loop, True, solver, eps)]
    hist, reports, sdp = [J], [], 0.0
    it = 0
    for it in range(1, max_iter + 1):
        best = None
        for tau in taus:
            for st in steps:
                vn, status, res, dt = st.solve(v, tau)
                sdp += dt
                Jn = loop.J2(vn) if vn is not None else None
                reports.append(StepReport("dual" if st.dual else "primal", tau, status, Jn, res))
                if vn is not None and np.isfinite(Jn) and (best is None or Jn < best[0]):
                    best = (Jn, vn)
        if best is None and it == 1:
            msgs = sorted({r.status for r in reports})
            raise ComputeError(f"every SDP of the first iteration failed ({solver}): {'; '.join(msgs)}")
        improved = best is not None and best[0] <= J and (certify is None or certify(best[1]))
        if improved:
            dJ = J - best[0]
            v, J = best[1], best[0]
        hist.append(J)
        if not improved or dJ <= rtol * J:
            break
        if time_budget is not None and time.perf_counter() - t_start > time_budget:
            break
    return SynthesisResult(v, hist, it, reports, time.perf_counter() - t_start, sdp)


def J2_and_gradient(loop: AffineLoop, v):
    """Exact J2 and dJ2/dv (adjoint Lyapunov equations, chained through the affine maps);
    ``(inf, None)`` for a non-Hurwitz loop."""
    from replicate.core.h2 import UnstableError, h2_norm_and_gradient

    A, B, C = loop.matrices(v)
    try:
        J, gA, gB, gC = h2_norm_and_gradient(A, B, C)
    except UnstableError:
        return float("inf"), None
    return J, loop.EA.T @ gA.ravel() + loop.EB.T @ gB.ravel() + loop.EC.T @ gC.ravel()


class _QPStep:
    """Quasi-Newton LMI step: ``min g^T d + 1/2 d^T H d`` over the SPR set
    ``(Ac + dAc) + (Ac + dAc)^T <= -eps I``, ``Kp + dKp`` positive (definite),
    ``|d_i| <= Delta s_i``, posed in the scaled step ``u = d / s`` (``s``: the variables'
    magnitudes), so its data are O(1)."""

    def __init__(self, loop: AffineLoop, solver: str, eps: float):
        import cvxpy as cp

        n, nv = loop.n, loop.nv
        self.solver = solver
        # scaled step d = s * u (s: the variables' magnitudes), so the QP's data are O(1)
        self.u = cp.Variable(nv)
        self.sc = cp.Parameter(nv, nonneg=True)
        self.d = cp.multiply(self.sc, self.u)
        self.v0 = cp.Parameter(nv)
        self.g = cp.Parameter(nv)
        self.R = cp.Parameter((nv, nv))
        self.box = cp.Parameter(nv, nonneg=True)
        vn = self.v0 + self.d
        Ac = cp.reshape(vn[:n * n], (n, n), order="C")
        S = Ac + Ac.T
        self.S, self.eps = S, eps
        self.prob = cp.Problem(cp.Minimize(self.g @ self.u + 0.5 * cp.sum_squares(self.R @ self.u)),
                               [0.5 * (S + S.T) << -eps * np.eye(n), cp.abs(self.u) <= self.box]
                               + loop.k_constraints(vn))

    def solve(self, v, g, H, scale, delta):
        Hs = (H * scale[:, None]) * scale[None, :]
        w, U = np.linalg.eigh(0.5 * (Hs + Hs.T))
        self.v0.value, self.g.value, self.sc.value = v, g * scale, scale
        self.box.value = np.full(v.size, float(delta))
        self.R.value = (U * np.sqrt(np.clip(w, 0.0, None))).T
        msg, res, dt = _solve_checked(self.prob, self.solver, self.u, lambda: _nsd_violation(self.S.value, self.eps))
        if msg != "optimal":
            return None, msg, res, dt
        return np.array(self.sc.value * self.u.value, dtype=float), msg, res, dt


def synthesize_qn(loop: AffineLoop, v0, *, max_iter=200, solver="CLARABEL", eps=1e-9, rtol=1e-9, delta=0.5,
                  certify=None, time_budget=None) -> SynthesisResult:
    """Sequential LMI (quasi-Newton) descent from ``v0``: each iteration solves the convex
    :class:`_QPStep` (BFGS model of J2, the exact SPR LMI, a trust region), then
    backtracks along the step until the exact J2 decreases (Armijo); the segment stays in
    the convex SPR set, so every iterate is SPR, and ``certify`` re-verifies it.
    A failed or inaccurate SDP, or a step without descent, restarts the model (fresh
    diagonal scaling); the run stops after three such in a row, when an accepted step
    lowers J2 by less than ``rtol`` (relative) three times in a row, or after
    ``max_iter`` iterations."""
    t_start = time.perf_counter()
    v = np.asarray(v0, dtype=float)
    J, g = J2_and_gradient(loop, v)
    if not np.isfinite(J):
        raise ComputeError("the start does not stabilize the closed loop")
    def fresh_model(v, g):
        s = np.maximum(np.abs(v), 1e-3 * max(1.0, float(np.abs(v).max())))
        return s, np.diag(1.0 / s ** 2) * max(1.0, float(np.abs(g * s).max()))

    s, H = fresh_model(v, g)
    fresh, box = True, delta  # the model is the fresh one; the trust region of the next SDP
    qp = _QPStep(loop, solver, eps)
    hist, reports, sdp, small, it, fails = [J], [], 0.0, 0, 0, 0
    for it in range(1, max_iter + 1):
        d, status, res, dt = qp.solve(v, g, H, s, box)
        sdp += dt
        reports.append(StepReport("quasi-newton", box, status, None, res))
        accepted = False
        if d is None and len(hist) == 1 and fails >= 2:
            raise ComputeError(f"the first quasi-Newton SDP failed ({solver}) three times, the trust region "
                               f"halved each time: {status}")
        if d is not None and float(g @ d) < 0:
            slope = float(g @ d)
            t = 1.0
            for _ in range(30):
                vn = v + t * d
                Jn, gn = J2_and_gradient(loop, vn)
                if np.isfinite(Jn) and Jn <= J + 1e-4 * t * slope and (certify is None or certify(vn)):
                    accepted = True
                    break
                t *= 0.5
        reports[-1].J2 = Jn if accepted else None
        if not accepted:
            # a failed/inaccurate SDP or no descent: restart the model (fresh scaling, the
            # BFGS memory dropped), or, when the model already is the fresh one (the same SDP
            # would fail again, e.g. the first iteration), halve the trust region; three in
            # a row end the run (before any accepted step: a ComputeError above)
            fails += 1
            if fails >= 3:
                break
            if fresh:
                box *= 0.5
            s, H = fresh_model(v, g)
            fresh = True
            continue
        fails, fresh, box = 0, False, delta
        sv, yv = vn - v, gn - g
        if sv @ yv > 1e-12 * np.linalg.norm(sv) * np.linalg.norm(yv):
            Hs = H @ sv
            H = H - np.outer(Hs, Hs) / (sv @ Hs) + np.outer(yv, yv) / (sv @ yv)
        dJ = J - Jn
        v, J, g = vn, Jn, gn
        hist.append(J)
        small = small + 1 if dJ <= rtol * J else 0
        if small >= 3:
            break
        if time_budget is not None and time.perf_counter() - t_start > time_budget:
            break
    return SynthesisResult(v, hist, it, reports, time.perf_counter() - t_start, sdp)
