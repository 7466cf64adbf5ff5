"""Positive-real (PR) and strictly-positive-real (SPR) tests for SISO and square MIMO
LTI systems: the one SPR certificate of every paper (:func:`certify_spr`: frequency sweep
of Definitions 1-2 of Forbes 2011, optionally grid-free for SISO and with the KYP LMI) and
the KYP certificate (eqs. (1a)-(1b) of Forbes 2011) as an LMI feasibility problem
(:func:`kyp_lmi`: Clarabel called directly, or any cvxpy solver).

Paper-agnostic; heavy imports (clarabel, cvxpy) happen inside the functions.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from replicate.core.hybrid import real_part_crossings
from replicate.core.lti import balanced_realization, freqresp, spectral_abscissa
from replicate.errors import ComputeError

__all__ = ["certify_spr", "SPRCertificate", "min_hermitian_part", "kyp_certificate", "kyp_lmi", "KYPCertificate",
           "default_grid", "freqresp", "A_POSTERIORI_TOL", "kyp_margin", "kyp_check", "KYPCheck",
           "KYP_RESOLUTION", "KYP_MARGIN_FRACTION", "ispassive", "is_passive", "passivity_index",
           "PassivityCertificate", "PassivityError", "PASSIVITY_TOL", "PASSIVITY_SOLVER_TOL", "CAYLEY_COND_MAX"]


def default_grid(lo: float = 1e-4, hi: float = 1e6, per_decade: int = 200) -> np.ndarray:
    """Logarithmic frequency grid [rad/s] with ``per_decade`` points per decade."""
    if not (0 < lo < hi) or per_decade < 1:
        raise ValueError(f"frequency grid needs 0 < lo < hi and per_decade >= 1, got {lo}, {hi}, {per_decade}")
    n = int(round(np.log10(hi / lo) * per_decade)) + 1
    return np.logspace(np.log10(lo), np.log10(hi), n)


def min_hermitian_part(G) -> np.ndarray:
    """Minimum eigenvalue of ``(G + G^H)/2`` at each frequency (Fig. 9 of Forbes 2011)."""
    G = np.asarray(G)
    H = 0.5 * (G + np.conj(np.swapaxes(G, -1, -2)))
    return np.linalg.eigvalsh(H)[:, 0]


@dataclass(frozen=True)
class SPRCertificate:
    """Result of :func:`certify_spr`: the SPR conditions of Definitions 1-2 of Forbes 2011
    for a strictly proper square ``G(s) = C (sI - A)^-1 B`` (SISO is the 1 x 1 case) and,
    when asked for, the KYP LMI (eqs. (1a)-(1b)).

    Attributes
    ----------
    spr : bool
        The verdict: ``frequency_spr``, and ``kyp_feasible`` when the LMI was asked for.
    pr : bool
        Conditions 1 and 2 with ``>= -tol`` on the grid (positive real).
    frequency_spr : bool
        Conditions 1-3: ``hurwitz``, Hermitian part above ``tol`` (on the grid, or without a
        grid when ``exact``) and ``high_frequency_limit > 0``.
    hurwitz : bool
        All poles in the open left half plane (condition 1).
    spectral_abscissa : float
        ``max Re eig(A)`` [1/s].
    min_hermitian_part : float
        ``min_omega lambda_min((G(j omega) + G(j omega)^H) / 2)`` over the grid (condition 2;
        ``min Re g`` for SISO) [units of G].
    omega_min : float
        Grid frequency where that minimum occurs [rad/s].
    high_frequency_limit : float
        ``lim omega^2 lambda_min((G + G^H)/2) = lambda_min(-(CAB + (CAB)^T)/2)`` (condition 3,
        strictly proper G) [units of G rad^2/s^2]; -inf when ``CB`` is not symmetric (then
        ``(G + G^H)/2 ~ (CB - (CB)^T) / (2 j omega)`` is indefinite at high frequency).
    grid : tuple
        ``(omega_lo, omega_hi, points)`` of the frequency grid [rad/s, rad/s, -].
    exact : bool
        Condition 2 decided without the grid (SISO): no frequency where ``Re g(j w) = tol``
        and ``Re g(0) > tol``.
    re_crossings : tuple of float
        With ``exact``: the frequencies [rad/s] where ``Re g(j w) = tol``; () otherwise.
    kyp : KYPCertificate or None
        The LMI solve (None: not asked for, or not run because the grid already disproved SPR).
    kyp_feasible : bool or None
        The LMI accepted (see ``kyp_accept`` of :func:`certify_spr`); None: not asked for.
    kyp_solver, kyp_status : str or None
        The cvxpy solver and its status, or why the LMI was not run.
    kyp_realization, kyp_scaling : str or None
        The coordinates the LMI was solved in (``kyp_coordinates`` of :func:`certify_spr`).
    """

    spr: bool
    pr: bool
    frequency_spr: bool
    hurwitz: bool
    spectral_abscissa: float
    min_hermitian_part: float
    omega_min: float
    high_frequency_limit: float
    grid: tuple
    exact: bool = False
    re_crossings: tuple = ()
    kyp: KYPCertificate | None = field(default=None, repr=False)
    kyp_feasible: bool | None = None
    kyp_solver: str | None = None
    kyp_status: str | None = None
    kyp_realization: str | None = None
    kyp_scaling: str | None = None


#: a posteriori acceptance of a returned KYP matrix (``kyp_accept="a_posteriori"``): P > 0,
#: Q = -(PA + A^T P) > 0 (minimum eigenvalues above this) and ||P B - C^T|| / ||C|| below it
A_POSTERIORI_TOL = 1e-9


def certify_spr(A, B, C, omega, *, D=None, tol: float = 0.0, exact: bool = False, kyp: bool = False,
                kyp_solver: str = "CLARABEL", kyp_skip_if_disproved: bool = False,
                kyp_coordinates: str = "given", kyp_accept: str = "solver") -> SPRCertificate:
    """SPR certificate of a strictly proper, square ``G(s) = C (sI - A)^-1 B`` (Definitions
    1-2 of Forbes 2011; SISO is the 1 x 1 case): a frequency sweep and, optionally, the KYP LMI.

    Condition 3 uses the expansion ``G(j w) = CB/(j w) - CAB/w^2 + ...``, so
    ``lim w^2 (G + G^H)/2 = -(CAB + (CAB)^T)/2``.

    Parameters
    ----------
    A, B, C : array_like
        State-space matrices, shapes (n, n), (n, m), (m, n).
    omega : array_like
        Frequency grid [rad/s] of the sweep (never an optimizer's own grid).
    D : array_like or None
        Must be None or zero: only strictly proper systems are tested (the non-strict
        passivity of a system with D != 0, or poles on the imaginary axis, is :func:`ispassive`).
    tol : float
        Margin required of the Hermitian part for ``frequency_spr`` (and ``-tol`` for ``pr``).
    exact : bool
        SISO only: decide condition 2 without the grid, from the imaginary-axis zeros of
        ``g(s) + g(-s) - 2 tol`` (:func:`replicate.core.hybrid.real_part_crossings`) and
        ``Re g(0) > tol``; the grid minimum is still reported.
    kyp : bool
        Also solve the KYP LMI (:func:`kyp_certificate`); ``spr`` then needs it too.
    kyp_solver : str
        cvxpy solver of the LMI.
    kyp_skip_if_disproved : bool
        Do not solve the LMI when the grid already found a negative Hermitian part (a
        frequency with ``lambda_min < 0`` proves "not SPR"; the LMI would only cost time).
    kyp_coordinates : {"given", "balanced"}
        ``"balanced"``: the LMI is numerically realization-dependent, so solve it on
        ``T^T G T`` with ``T = (CB)^-1/2`` when ``CB`` is symmetric positive definite (an
        SPR-invariant congruence giving every channel unit high-frequency gain) in a balanced,
        truncated realization (:func:`replicate.core.lti.balanced_realization`; the given one
        if balancing fails). The two-link controllers need both: ``G = g Z`` with an
        ill-conditioned ``Z`` and the Jordan-block Ritz realization leave the strict LMI a
        margin below any solver tolerance otherwise.
    kyp_accept : {"solver", "a_posteriori"}
        ``"solver"``: ``kyp_feasible`` is :attr:`KYPCertificate.feasible`. ``"a_posteriori"``:
        also accept a returned P with ``P > 0``, ``Q > 0`` and ``P B = C^T`` to
        :data:`A_POSTERIORI_TOL`, whatever the solver's status string says (Clarabel's
        ``optimal_inaccurate`` on the 10th-order two-link Ritz controllers).

    Returns
    -------
    SPRCertificate
    """
    if kyp_coordinates not in ("given", "balanced"):
        raise ValueError(f"kyp_coordinates must be 'given' or 'balanced', got {kyp_coordinates!r}")
    if kyp_accept not in ("solver", "a_posteriori"):
        raise ValueError(f"kyp_accept must be 'solver' or 'a_posteriori', got {kyp_accept!r}")
    A, B, C, _ = _ss_matrices(A, B, C, None, "certify_spr")
    if C.shape[0] != B.shape[1]:
        raise ValueError(f"certify_spr needs a square transfer matrix, got {C.shape[0]} x {B.shape[1]}")
    if D is not None and np.any(np.asarray(D, dtype=float) != 0):
        raise ValueError("certify_spr tests strictly proper systems only (D = 0; SPR of Forbes 2011, Definitions "
                         "1-2); ispassive takes D != 0 and poles on the imaginary axis")
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        raise ValueError("frequency grid is empty")
    abscissa = spectral_abscissa(A)
    hurwitz = bool(abscissa < 0)
    mh = min_hermitian_part(freqresp(A, B, C, None, omega))
    k = int(np.argmin(mh))
    CAB, CB = C @ A @ B, C @ B
    hf = float(np.min(np.linalg.eigvalsh(-0.5 * (CAB + CAB.T))))
    if not np.allclose(CB, CB.T, rtol=1e-8, atol=0):
        hf = -np.inf  # He G(jw) ~ (CB - (CB)^T) / (2 j w): w^2 He G grows without bound, indefinite
    pr = bool(hurwitz and mh[k] >= -tol)
    crossings = ()
    if exact:
        if C.shape[0] != 1 or B.shape[1] != 1:
            raise ValueError(f"certify_spr: exact=True is for SISO systems, got {C.shape[0]} x {B.shape[1]}")
        w = real_part_crossings(A, B, C, None, tol)
        re0 = float((C @ -np.linalg.solve(A, B))[0, 0])
        crossings = tuple(float(x) for x in w)
        freq_spr = bool(hurwitz and w.size == 0 and re0 > tol and hf > 0)
    else:
        freq_spr = bool(hurwitz and mh[k] > tol and hf > 0)
    cert = dict(spr=freq_spr, pr=pr, frequency_spr=freq_spr, hurwitz=hurwitz, spectral_abscissa=abscissa,
                min_hermitian_part=float(mh[k]), omega_min=float(omega[k]), high_frequency_limit=hf,
                grid=(float(omega.min()), float(omega.max()), int(omega.size)), exact=bool(exact),
                re_crossings=crossings)
    if not kyp:
        return SPRCertificate(**cert)
    if kyp_skip_if_disproved and not freq_spr and mh[k] < 0:
        what = "Re g" if C.shape[0] == 1 else "lambda_min He G"
        return SPRCertificate(**dict(cert, spr=False, kyp_feasible=False, kyp_solver=kyp_solver,
                                     kyp_status=f"not run: {what}(j {omega[k]:.4g}) = {mh[k]:.3g} < 0"))
    realization = scaling = "given"
    Ak, Bk, Ck = A, B, C
    if kyp_coordinates == "balanced":
        scaling = "none"
        CB = C @ B
        CBs = 0.5 * (CB + CB.T)
        if np.allclose(CB, CB.T, rtol=1e-8, atol=0) and np.linalg.eigvalsh(CBs).min() > 0:
            ev, V = np.linalg.eigh(CBs)
            T = V @ np.diag(ev ** -0.5) @ V.T
            Bk, Ck = B @ T, T.T @ C
            scaling = "congruence by (Cc Bc)^-1/2"
        try:
            Ab, Bb, Cb = balanced_realization(A, Bk, Ck)
            realization = f"balanced, order {Ab.shape[0]} of {A.shape[0]}"
        except (np.linalg.LinAlgError, ValueError):
            Ab, Bb, Cb = A, Bk, Ck
            realization = "as designed (balancing failed: not minimal or not stable)"
        Ak, Bk, Ck = Ab, Bb, Cb
    ky = kyp_certificate(Ak, Bk, Ck, solver=kyp_solver)
    accepted = bool(ky.feasible)
    if kyp_accept == "a_posteriori":
        t = A_POSTERIORI_TOL
        accepted = bool(accepted or (ky.min_eig_P is not None and ky.min_eig_P > t and ky.min_eig_Q is not None
                                     and ky.min_eig_Q > t and ky.equality_residual is not None
                                     and ky.equality_residual < t))
    return SPRCertificate(**dict(cert, spr=bool(freq_spr and accepted), kyp=ky, kyp_feasible=accepted,
                                 kyp_solver=ky.solver, kyp_status=ky.status, kyp_realization=realization,
                                 kyp_scaling=scaling))


@dataclass(frozen=True)
class KYPCertificate:
    """Result of :func:`kyp_certificate`: ``feasible`` when P = P^T > 0 with
    ``P A + A^T P <= -eps I`` and ``P B = C^T`` (eqs. (1a)-(1b), Q = -(PA + A^T P) > 0)."""

    feasible: bool
    solver: str
    status: str
    min_eig_P: float | None
    min_eig_Q: float | None
    equality_residual: float | None


def _real_modal_form(A, B, C):
    """Similarity to real block-diagonal (modal) coordinates with states scaled so |B| ~ 1,
    or None when A is not diagonalizable with well-conditioned eigenvectors."""
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e8:
        return None
    cols, used = [], set()
    for i, lv in enumerate(lam):
        if i in used:
            continue
        if abs(lv.imag) <= 1e-12 * max(1.0, abs(lv)):
            cols.append(V[:, i].real)
            used.add(i)
            continue
        js = [k for k in range(lam.size) if k not in used and k != i and abs(lam[k] - np.conj(lv)) <= 1e-8 * max(1, abs(lv))]
        if not js:
            return None
        cols += [V[:, i].real, V[:, i].imag]
        used |= {i, js[0]}
    T = np.column_stack(cols)
    if np.linalg.cond(T) > 1e10:
        return None
    Ti = np.linalg.inv(T)
    A2, B2, C2 = Ti @ A @ T, Ti @ B, C @ T
    d = np.linalg.norm(B2, axis=1)
    d = np.where(d > 1e-12 * max(d.max(), 1e-300), d, 1.0)
    return (A2 / d[:, None]) * d[None, :], B2 / d[:, None], C2 * d[None, :]


def kyp_certificate(A, B, C, *, solver: str = "CLARABEL", eps: float = 1e-9, strict: bool = True) -> KYPCertificate:
    """KYP lemma as an LMI (eqs. (1a)-(1b) of Forbes 2011), solved by :func:`kyp_lmi`.

    Tried in the given (balanced) coordinates and, if that gives no certificate, in real
    modal coordinates (KYP is invariant under similarity; ill-conditioned realizations
    such as LQG controllers often need it). The returned status says which.
    """
    first = _kyp(A, B, C, solver=solver, eps=eps, strict=strict)
    if first.feasible:
        return first
    mf = _real_modal_form(*(np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C)))
    if mf is None:
        return first
    second = _kyp(*mf, solver=solver, eps=eps, strict=strict)
    if second.feasible:
        return KYPCertificate(True, solver, f"{second.status} (modal coordinates; given coordinates: {first.status})",
                              second.min_eig_P, second.min_eig_Q, second.equality_residual)
    return first


def _kyp_normalize(A, B, C):
    """The coordinates :func:`_kyp` solves the LMI in: similarity balancing ``T`` (the KYP
    conditions are invariant: P -> T^T P T), the input scaled so ||B|| = ||C|| (factor r,
    which only rescales P) and C divided by its norm s. Returns ``(A', B', C', T, r s)``: a
    certificate P of the given coordinates (P B = C^T) is ``T^T P T / (r s)`` there."""
    from scipy.linalg import matrix_balance

    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    _, T = matrix_balance(A, permute=False)
    Ti = np.linalg.inv(T)
    A, B, C = Ti @ A @ T, Ti @ B, C @ T
    r = np.linalg.norm(C) / max(np.linalg.norm(B), 1e-300)
    scale = max(np.linalg.norm(C), 1e-300)
    return A, B * r, C / scale, T, r * scale


def kyp_margin(A, B, C, P) -> float:
    """The margin ``t`` a given KYP certificate ``P`` (P = P^T > 0, P B = C^T, in the given
    coordinates) attains in the normalized LMI that :func:`kyp_certificate` maximizes:
    ``min(1, lambda_min(P'), lambda_min(-(P' A' + A'^T P')) / ||A'||_2)`` with ``P'`` the
    certificate in :func:`_kyp_normalize`'s coordinates. The LMI's optimum is never below it.

    Used to set an independent KYP check's threshold relative to the margin a design was
    built with (a design certified by ``Pc = I`` with ``Ac + Ac^T <= -eps I``), instead of an
    absolute number that a design's scale can put on either side (issue 23).
    """
    An, _, _, T, rs = _kyp_normalize(A, B, C)
    Pn = T.T @ np.asarray(P, dtype=float) @ T / rs
    Pn = 0.5 * (Pn + Pn.T)
    Q = -(Pn @ An + An.T @ Pn) / max(np.linalg.norm(An, 2), 1e-300)
    return float(min(1.0, np.linalg.eigvalsh(Pn).min(), np.linalg.eigvalsh(0.5 * (Q + Q.T)).min()))


#: absolute resolution of the margin t that :func:`kyp_lmi` returns in the normalized LMI
#: (P of unit scale, t <= 1): Clarabel's default feasibility and gap tolerances, 1e-8
KYP_RESOLUTION = 1e-8
#: an independent solve confirms a design's certificate when it attains this fraction of
#: the design's own margin (the LMI maximizes t, so its optimum is never below that margin)
KYP_MARGIN_FRACTION = 1e-2


@dataclass(frozen=True)
class KYPCheck:
    """Result of :func:`kyp_check`: ``verdict`` is ``"confirmed"`` (the independent solve
    returns a P whose margin ``t = min(lambda_min P, lambda_min Q)``, computed in numpy, is
    above :data:`KYP_MARGIN_FRACTION` of the design's own margin ``t_design``, with P B = C^T
    to 1e-6), ``"unresolved"`` (the design's margin is below the solver's resolution
    :data:`KYP_RESOLUTION`: the returned P > 0 satisfies P B = C^T and ``t > -KYP_RESOLUTION``,
    consistent with the design's certificate but unable to resolve its margin) or
    ``"contradicted"`` (anything else, no solution included)."""

    verdict: str
    status: str
    t: float | None
    t_design: float
    threshold: float
    min_eig_P: float | None
    min_eig_Q: float | None
    equality_residual: float | None


def kyp_check(A, B, C, P_design, *, solver: str = "CLARABEL") -> KYPCheck:
    """Check a design's own KYP certificate ``P_design`` (P B = C^T, P A + A^T P < 0) by an
    independent solve of the KYP LMI (:func:`kyp_lmi`, in :func:`_kyp_normalize`'s
    coordinates), with a threshold relative to the margin the design was built with
    (:func:`kyp_margin`), never an absolute number that the design's scale puts on either
    side (issue 23). See :class:`KYPCheck` for the verdicts.
    """
    An, Bn, Cs, _, _ = _kyp_normalize(A, B, C)
    t_design = kyp_margin(A, B, C, P_design)
    threshold = KYP_MARGIN_FRACTION * t_design
    status, Pv, t = kyp_lmi(An, Bn, Cs, strict=True, solver=solver)
    if Pv is None:
        return KYPCheck("contradicted", status, None, t_design, threshold, None, None, None)
    Pv = 0.5 * (Pv + Pv.T)
    Q = -(Pv @ An + An.T @ Pv) / max(np.linalg.norm(An, 2), 1e-300)
    eP, eQ = float(np.linalg.eigvalsh(Pv).min()), float(np.linalg.eigvalsh(0.5 * (Q + Q.T)).min())
    res = float(np.linalg.norm(Pv @ Bn - Cs.T) / max(np.linalg.norm(Cs), 1e-300))
    # the returned P is verified in numpy, whatever the solver's status string says (Clarabel
    # reports 'optimal_inaccurate' for P that pass every check with margins 1e3 x the threshold)
    t_np = min(eP, eQ)  # the margin t of the returned P itself
    base = status in _SOLUTION_PRESENT and res < 1e-6 and eP > 0
    if base and t_np > threshold:
        verdict = "confirmed"
    elif base and threshold < KYP_RESOLUTION and t_np > -KYP_RESOLUTION:
        verdict = "unresolved"
    else:
        verdict = "contradicted"
    return KYPCheck(verdict, status, t_np, t_design, threshold, eP, eQ, res)


def _kyp(A, B, C, *, solver: str = "CLARABEL", eps: float = 1e-9, strict: bool = True) -> KYPCertificate:
    """KYP lemma as an LMI (eqs. (1a)-(1b) of Forbes 2011), solved by :func:`kyp_lmi`.

    Finds ``P = P^T >= eps I`` with ``P A + A^T P <= -eps I`` (``strict``; ``<= 0`` for
    the PR test of a lossless plant) and ``P B = C^T``. The problem is scaled by
    ``P -> P / ||C||`` so ``eps`` is relative. Feasible means the solver returned
    ``optimal`` and the returned P passes the constraints to 1e-6 (relative)
    after the fact; the status string is the solver's (cvxpy's names).

    Parameters
    ----------
    A, B, C : array_like
        Minimal realization of a strictly proper, square transfer matrix.
    solver : str
        "CLARABEL" (called directly) or another cvxpy solver name (e.g. "SCS").
    """
    A, B, Cs, _, _ = _kyp_normalize(A, B, C)
    # balance A's scale so eps is meaningful for fast and slow systems alike
    Anorm = max(np.linalg.norm(A, 2), 1e-300)
    status, Pv, t = kyp_lmi(A, B, Cs, strict=strict, solver=solver)
    if Pv is None:
        return KYPCertificate(False, solver, status, None, None, None)
    Pv = 0.5 * (Pv + Pv.T)
    Q = -(Pv @ A + A.T @ Pv) / Anorm
    eP = float(np.min(np.linalg.eigvalsh(Pv)))
    eQ = float(np.min(np.linalg.eigvalsh(Q)))
    res = float(np.linalg.norm(Pv @ B - Cs.T) / max(np.linalg.norm(Cs), 1e-300))
    ok = status == "optimal" and res < 1e-6 and eP > 0 and (eQ > 0 if strict else eQ > -1e-9)
    # require a margin the solver tolerance cannot fake
    if strict:
        ok = ok and t is not None and t > eps
    return KYPCertificate(bool(ok), solver, status, eP, eQ, res)


#: Clarabel's statuses under cvxpy's names (the certificates' status strings, whichever
#: path solved the LMI); a status not listed is a solver error
_CLARABEL_STATUS = {"Solved": "optimal", "AlmostSolved": "optimal_inaccurate", "PrimalInfeasible": "infeasible",
                    "DualInfeasible": "unbounded", "AlmostPrimalInfeasible": "infeasible_inaccurate",
                    "AlmostDualInfeasible": "unbounded_inaccurate", "MaxIterations": "user_limit",
                    "MaxTime": "user_limit"}
#: statuses that come with a (possibly inaccurate) solution, as cvxpy's SOLUTION_PRESENT
_SOLUTION_PRESENT = ("optimal", "optimal_inaccurate", "user_limit")


def kyp_lmi(A, B, C, *, strict: bool = True, solver: str = "CLARABEL") -> tuple:
    """The KYP LMI of eqs. (1a)-(1b) (Forbes 2011) as a semidefinite program:

        maximize t  subject to  P >= t I,  -(P A + A^T P) / ||A||_2 >= t I  (``strict``;
        P A + A^T P <= 0 otherwise),  P B = C^T,  t <= 1,

    over symmetric P. Returns ``(status, P, t)``: cvxpy's status name, and P (n x n) and t
    when the solver returned a solution (``None, None`` otherwise).

    ``solver="CLARABEL"`` builds the conic problem ``A x + s = b, s in K`` itself and calls
    Clarabel directly: the same data, term for term, as cvxpy 1.9 gives Clarabel for this
    problem (x = [t, lower triangle of P by columns]; zero cone P B = C^T by columns,
    t <= 1, then the two PSD cones in Clarabel's scaled upper-triangle order), so the
    solution is bit-identical to ``cvxpy.Problem.solve(solver="CLARABEL")``
    (tests/core/test_passivity.py checks it) without cvxpy's ~0.6 s import in every job.
    Any other name is a cvxpy solver, used through cvxpy.
    """
    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    if solver != "CLARABEL":
        return _kyp_lmi_cvxpy(A, B, C, strict, solver)
    import clarabel
    from scipy import sparse

    n, p = B.shape
    Anorm = max(np.linalg.norm(A, 2), 1e-300)
    lower = [(i, j) for j in range(n) for i in range(j, n)]       # cvxpy's variables of P
    upper = [(i, j) for j in range(n) for i in range(j + 1)]      # Clarabel's svec order
    ui, uj = (np.array(v, dtype=int) for v in zip(*upper))
    diag = ui == uj
    scl = np.where(diag, 1.0, np.sqrt(2.0))
    m = len(upper)
    nx = 1 + len(lower)
    zero = np.zeros((n * p, nx))
    psd1 = np.zeros((m, nx))
    psd2 = np.zeros((m, nx))
    psd1[diag, 0] = 1.0
    if strict:
        psd2[diag, 0] = 1.0
    inv = 1.0 / Anorm
    for k, (a, b) in enumerate(lower):
        E = np.zeros((n, n))
        E[a, b] = E[b, a] = 1.0
        zero[:, 1 + k] = (E @ B).ravel(order="F")
        psd1[:, 1 + k] = -E[ui, uj] * scl
        L = (E @ A + A.T @ E)[ui, uj]
        psd2[:, 1 + k] = (L * inv) * scl if strict else L * scl
    Amat = sparse.csc_matrix(np.vstack([zero, np.eye(1, nx), psd1, psd2]))
    bvec = np.concatenate([C.T.ravel(order="F"), [1.0], np.zeros(2 * m)])
    q = np.zeros(nx)
    q[0] = -1.0
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    cones = [clarabel.ZeroConeT(n * p), clarabel.NonnegativeConeT(1), clarabel.PSDTriangleConeT(n),
             clarabel.PSDTriangleConeT(n)]
    sol = clarabel.DefaultSolver(sparse.csc_matrix((nx, nx)), q, Amat, bvec, cones, settings).solve()
    name = str(sol.status)
    status = _CLARABEL_STATUS.get(name)
    if status is None:
        return f"solver error: Clarabel stopped with {name}", None, None
    if status not in _SOLUTION_PRESENT:
        return status, None, None
    x = np.asarray(sol.x, dtype=float)
    P = np.zeros((n, n))
    li, lj = (np.array(v, dtype=int) for v in zip(*lower))
    P[li, lj] = x[1:]
    P[lj, li] = x[1:]
    return status, P, float(x[0])


def _kyp_lmi_cvxpy(A, B, C, strict: bool, solver: str) -> tuple:
    """:func:`kyp_lmi` through cvxpy (any installed cvxpy solver)."""
    import warnings

    import cvxpy as cp

    n = A.shape[0]
    Anorm = max(np.linalg.norm(A, 2), 1e-300)
    P = cp.Variable((n, n), symmetric=True)
    t = cp.Variable()
    lyap = P @ A + A.T @ P
    cons = [P >> t * np.eye(n), P @ B == C.T]
    if strict:
        cons.append(lyap / Anorm << -t * np.eye(n))
    else:
        cons.append(lyap << 0)
    cons.append(t <= 1.0)
    prob = cp.Problem(cp.Maximize(t), cons)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "solution may be inaccurate": read the status
            prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        return f"solver error: {str(exc).splitlines()[0]}", None, None
    if P.value is None:
        return str(prob.status), None, None
    return str(prob.status), np.array(P.value, dtype=float), None if t.value is None else float(t.value)


# ---------------------------------------------------------------------------------------------
# Passivity with a feedthrough, poles on the stability boundary and in discrete time: the
# dissipation LMI of python-control's ``ispassive`` (McCourt & Antsaklis 2013)
# ---------------------------------------------------------------------------------------------

#: default ``tol`` of :func:`ispassive`: passive when the LMI's margin ``t`` (in the coordinates
#: of :func:`_passivity_normalize`, where A, B, C, D and P are of unit scale) is at least
#: ``-PASSIVITY_TOL``. With Clarabel run to :data:`PASSIVITY_SOLVER_TOL`, a passive system on the
#: boundary (D = 0, or a pole on the imaginary axis: the optimal margin is exactly 0) returns
#: ``|t|`` below 1e-10 on python-control's cases, and a supply-rate violation of 1e-8 (its
#: indices' test takes 1e-6) gives ``t`` below -2e-9 (tests/core/test_passivity.py).
PASSIVITY_TOL = 1e-7
#: Clarabel's feasibility and gap tolerances in the passivity SDPs (its default is 1e-8)
PASSIVITY_SOLVER_TOL = 1e-10
#: a discrete-time system is solved through the Cayley transform when cond(A + I) is below this
#: (a pole at or near z = -1 makes it singular; the discrete-time LMI is solved directly then)
CAYLEY_COND_MAX = 1e8


class PassivityError(ComputeError):
    """A passivity SDP returned no solution (a solver error, or an index without a finite
    optimum): neither "passive" nor "not passive" was shown."""


def _ss_matrices(A, B, C, D, who: str):
    """``A, B, C, D`` as float64 2-D arrays, coerced and checked by
    :class:`replicate.core.lti.System` (python-control's rules; the matrix named in every
    error, prefixed by ``who``)."""
    from replicate.core.lti import System

    if D is None and np.size(A) == 0:
        raise ValueError(f"{who}: a system without states needs D")
    try:
        s = System(A, B, C, D)
    except ValueError as exc:
        raise ValueError(f"{who}: {exc}") from None
    return (np.array(s.A), np.array(s.B), np.array(s.C), np.array(s.D))


def _discrete(dt, who: str) -> bool:
    """Discrete time? (:func:`replicate.core.lti.timebase`, named in the error)."""
    from replicate.core.lti import timebase

    try:
        return timebase(dt) is not None
    except ValueError as exc:
        raise ValueError(f"{who}: {exc}") from None


def _cayley(A, B, C, D):
    """The continuous-time system of a discrete-time one under ``z = (1 + s) / (1 - s)``:
    ``Ac = (A + I)^-1 (A - I)``, ``Bc = sqrt 2 (A + I)^-1 B``, ``Cc = sqrt 2 C (A + I)^-1``,
    ``Dc = D - C (A + I)^-1 B``; None when cond(A + I) > :data:`CAYLEY_COND_MAX`.

    With ``x+ = A x + B u``, ``xi = (x + x+) / sqrt 2`` and the same u,
    ``x+^T P x+ - x^T P x = 2 xi^T P (Ac xi + Bc u)`` and ``y = Cc xi + Dc u``, and
    ``(x, u) -> (xi, u)`` is invertible: the discrete-time dissipation LMI at P is congruent to
    the continuous-time one at the same P (same feasibility, same storage).
    """
    n = A.shape[0]
    E = A + np.eye(n)
    if np.linalg.cond(E) > CAYLEY_COND_MAX:
        return None
    Ei = np.linalg.inv(E)
    return Ei @ (A - np.eye(n)), np.sqrt(2.0) * Ei @ B, np.sqrt(2.0) * C @ Ei, D - C @ Ei @ B


def _passivity_normalize(A, B, C, D, discrete: bool, w0_rule: str = "norm"):
    """The coordinates the passivity SDPs are solved in: similarity balancing ``T`` (LAPACK,
    powers of two), in continuous time the frequency scaling ``s -> w0 s`` with ``w0`` the
    2-norm of the balanced A (passivity is invariant under it), ``G -> G / gamma`` with
    ``gamma = max(||B|| ||C||, ||D||)`` and the input matrix scaled by r so ``||B'|| = ||C'||``.

    Returns ``(A', B', C', D', gamma, alpha, T)``: the dissipation LMI of the given system at
    ``P = alpha T^-T P' T^-1`` is ``gamma S M'(P') S``, ``S = diag(r I, I)`` (a congruence),
    where ``M'`` is the LMI of the normalized system with ``rho' = rho gamma``, ``nu' = nu / gamma``.
    """
    n = A.shape[0]
    t = np.ones(n)
    if n:
        from scipy.linalg import matrix_balance

        _, T = matrix_balance(A, permute=False)
        t = np.diag(T).copy()
        A, B, C = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
    w0 = 1.0
    if n and not discrete:
        w0 = float(np.linalg.norm(A, 2) if w0_rule == "norm" else np.max(np.abs(np.linalg.eigvals(A)))) or 1.0
        A, B = A / w0, B / w0
    nb, nc, nd = (float(np.linalg.norm(M, 2)) if M.size else 0.0 for M in (B, C, D))
    gamma = max(nb * nc, nd) or 1.0
    r = float(np.sqrt(nc / (gamma * nb))) if nb > 0 and nc > 0 else 1.0
    return A, B * r, C / (gamma * r), D / gamma, gamma, gamma * r * r / w0, t


def _dissipation_lmi(A, B, C, D, discrete: bool, rho: float, nu: float):
    """The dissipation LMI ``M(P) = M0 + sum_k P_k M_k <= 0`` of the supply rate
    ``w = (1 + rho nu) y^T u - rho |y|^2 - nu |u|^2`` with ``V = x^T P x`` (python-control's
    ``solve_passivity_LMI`` with ``rho = ofp_index``, ``nu = ifp_index``, its P halved):

    continuous ``[[A^T P + P A + 2 rho C^T C, P B - (1 + rho nu) C^T + 2 rho C^T D],
    [., 2 rho D^T D - (1 + rho nu)(D + D^T) + 2 nu I]]``; discrete ``A^T P + P A`` becomes
    ``A^T P A - P``, ``P B`` becomes ``A^T P B`` and ``B^T P B`` is added to the lower right.

    Returns ``M0``, the basis ``[M_k]`` over the lower triangle of P by columns and that list
    of ``(i, j)``, and ``dM/d rho``, ``dM/d nu`` at ``rho = nu = 0`` (for the index SDPs).
    """
    n, m = B.shape
    k = 1.0 + rho * nu
    off0 = -k * C.T + 2 * rho * C.T @ D
    M0 = np.block([[2 * rho * C.T @ C, off0], [off0.T, 2 * rho * D.T @ D - k * (D + D.T) + 2 * nu * np.eye(m)]])
    M_rho = np.block([[2 * C.T @ C, 2 * C.T @ D], [2 * D.T @ C, 2 * D.T @ D]])
    M_nu = np.block([[np.zeros((n, n)), np.zeros((n, m))], [np.zeros((m, n)), 2 * np.eye(m)]])
    lower = [(i, j) for j in range(n) for i in range(j, n)]
    basis = []
    for (a, b) in lower:
        E = _sym_unit(n, a, b)
        if discrete:
            tl, off, br = A.T @ E @ A - E, A.T @ E @ B, B.T @ E @ B
        else:
            tl, off, br = A.T @ E + E @ A, E @ B, np.zeros((m, m))
        basis.append(np.block([[tl, off], [off.T, br]]))
    return 0.5 * (M0 + M0.T), basis, lower, M_rho, M_nu


def _lmi_matrix(M0, basis, lower, P) -> np.ndarray:
    """``M0 + sum_k P_k M_k`` at a symmetric P."""
    M = M0.copy()
    for Mk, (a, b) in zip(basis, lower):
        M += P[a, b] * Mk
    return M


def _sym_unit(n: int, a: int, b: int) -> np.ndarray:
    """The symmetric n x n matrix with ones at (a, b) and (b, a), zeros elsewhere."""
    E = np.zeros((n, n))
    E[a, b] = E[b, a] = 1.0
    return E


def _solve_lmis(c, psd, nonneg):
    """Minimize ``c^T x`` subject to ``F0 + sum_k x_k F_k >= 0`` for each ``(F0, [F_k])`` of
    ``psd`` and ``g^T x <= h`` for each ``(g, h)`` of ``nonneg``, by Clarabel called directly
    (PSD-triangle cones: upper triangle by columns, off-diagonals times sqrt 2) to
    :data:`PASSIVITY_SOLVER_TOL`. Returns ``(status, x)``: cvxpy's status name, x None without
    a solution."""
    import clarabel
    from scipy import sparse

    rows, b, cones = [], [], []
    for F0, Fs in psd:
        k = F0.shape[0]
        ui, uj = (np.array(v, dtype=int) for v in zip(*[(i, j) for j in range(k) for i in range(j + 1)]))
        scl = np.where(ui == uj, 1.0, np.sqrt(2.0))
        rows.append(np.column_stack([-F[ui, uj] * scl for F in Fs]))
        b.append(F0[ui, uj] * scl)
        cones.append(clarabel.PSDTriangleConeT(k))
    if nonneg:
        rows.append(np.vstack([g for g, _ in nonneg]))
        b.append(np.array([h for _, h in nonneg], dtype=float))
        cones.append(clarabel.NonnegativeConeT(len(nonneg)))
    nx = c.size
    data = (sparse.csc_matrix((nx, nx)), np.asarray(c, dtype=float), sparse.csc_matrix(np.vstack(rows)),
            np.concatenate(b), cones)
    note = ""
    for tol in (PASSIVITY_SOLVER_TOL, None):  # None: Clarabel's defaults, after a solver error at the tight ones
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        if tol is not None:
            settings.tol_feas = settings.tol_gap_abs = settings.tol_gap_rel = tol
        sol = clarabel.DefaultSolver(*data, settings).solve()
        status = _CLARABEL_STATUS.get(str(sol.status))
        if status is not None:
            break
        note = f" (Clarabel's default tolerances: {sol.status} at {PASSIVITY_SOLVER_TOL:g})"
    if status is None:
        return f"solver error: Clarabel stopped with {sol.status}", None
    if status not in _SOLUTION_PRESENT:
        return status + note, None
    return status + note, np.asarray(sol.x, dtype=float)


def _passivity_problem(A, B, C, D, dt, who: str):
    """Validated input ``(A, B, C, D, discrete)`` and the coordinates to try, in order: a list
    of ``(A', B', C', D', gamma, alpha, t, solve_discrete, method)`` (:func:`_passivity_normalize`
    of the system, or of its Cayley transform, :func:`_cayley`). Continuous time: the frequency
    scaled by ||A||, then by the spectral radius; discrete time: the Cayley transform (both
    scalings), then the discrete-time LMI itself. A later entry is tried when the SDP in an
    earlier one returns no solution (Clarabel's InsufficientProgress on a few non-normal A)."""
    A, B, C, D = _ss_matrices(A, B, C, D, who)
    if B.shape[1] != C.shape[0]:
        raise ValueError(f"{who}: passivity needs as many inputs as outputs, got {C.shape[0]} outputs x "
                         f"{B.shape[1]} inputs")
    if B.shape[1] == 0:
        raise ValueError(f"{who}: the system has no inputs")
    discrete = _discrete(dt, who)
    if A.shape[0] == 0:
        forms = [((A, B, C, D), discrete, "static gain: eigenvalues of the constant LMI")]
    elif not discrete:
        forms = [((A, B, C, D), False, "continuous-time LMI")]
    else:
        cay = _cayley(A, B, C, D)
        forms = [] if cay is None else [(cay, False, "discrete-time LMI, solved as the congruent continuous-time "
                                                     "LMI of its Cayley transform")]
        forms.append(((A, B, C, D), True, "discrete-time LMI"))
    tries = []
    for sysm, solve_discrete, method in forms:
        for rule in ("norm",) if solve_discrete or A.shape[0] == 0 else ("norm", "radius"):
            tries.append((*_passivity_normalize(*sysm, solve_discrete, rule), solve_discrete,
                          method if rule == "norm" else f"{method} (frequency scaled by the spectral radius)"))
    return A, B, C, D, discrete, tries


def _p_basis(n: int, lower) -> list:
    """The PSD constraint ``P >= 0`` over ``x = [z, lower triangle of P]``."""
    return [np.zeros((n, n))] + [_sym_unit(n, a, b) for (a, b) in lower]


def _unpack_P(x, n: int, lower) -> np.ndarray:
    Pn = np.zeros((n, n))
    li, lj = (np.array(v, dtype=int) for v in zip(*lower))
    Pn[li, lj] = x[1:]
    Pn[lj, li] = x[1:]
    return Pn


@dataclass(frozen=True)
class PassivityCertificate:
    """Result of :func:`ispassive`; true in a boolean context when ``passive``.

    Attributes
    ----------
    passive : bool
        There is ``P = P^T >= 0`` with ``M(P) <= 0`` (the LMI of :func:`ispassive`), to ``tol``:
        ``margin >= -tol``, ``min_eig_P >= -tol`` and ``residual <= tol``.
    margin : float
        ``margin_kind == "input-feedforward"``: the largest t with ``M'(P') + t W <= 0``,
        ``W = diag(0, 2 I)``, i.e. the supply rate can lose ``t |u|^2`` more: for a minimal
        stable G, ``min_w lambda_min He G'(j w)`` of the normalized ``G' = G / gamma``
        (:func:`_passivity_normalize`) less the requested indices' share; > 0 strictly input
        passive, 0 on the boundary (D = 0, a pole on the imaginary axis or the unit circle),
        < 0 not passive, -inf when no t makes the LMI feasible (Clarabel's infeasibility
        certificate: an unstable or wrongly signed mode). ``"uniform"``: the largest t with
        ``M'(P') <= -t I`` (t <= 1), used only when the first SDP returned no solution in any
        coordinates, and only to show "not passive" (t < -tol) [-].
    margin_kind : {"input-feedforward", "uniform"}
    tol : float
        The tolerance of the verdict [-].
    discrete : bool
        Discrete time (``dt`` True or > 0).
    ofp_index, ifp_index : float
        The indices ``rho``, ``nu`` of the supply rate [-].
    method : str
        Which LMI was solved (continuous; discrete through the Cayley transform or directly;
        a static gain by eigenvalues) and in which frequency scaling.
    status : str
        Clarabel's status (cvxpy's names), with the failures of coordinates tried before, or
        ``"static"`` (no SDP).
    P : ndarray or None
        The storage ``V = x^T P x`` in the given coordinates (twice python-control's P; the
        certificate of :func:`kyp_certificate`'s convention ``P B = C^T`` when D = 0), (n, n).
    min_eig_P : float or None
        ``lambda_min P'`` in the normalized coordinates [-].
    residual : float or None
        ``lambda_max(M'(P') + margin W)`` at the returned P', in numpy: how far the solver's
        point is from satisfying its own LMI [-].
    """

    passive: bool
    margin: float
    margin_kind: str
    tol: float
    discrete: bool
    ofp_index: float
    ifp_index: float
    method: str
    status: str
    P: np.ndarray | None = field(default=None, repr=False)
    min_eig_P: float | None = None
    residual: float | None = None

    def __bool__(self) -> bool:
        return bool(self.passive)


def ispassive(A, B, C, D=None, *, dt=None, ofp_index: float = 0.0, ifp_index: float = 0.0,
              tol: float = PASSIVITY_TOL) -> PassivityCertificate:
    """Passivity of ``G = C (sI - A)^-1 B + D`` (``z`` for ``dt`` True or > 0) as python-control's
    ``ispassive`` defines it: a storage ``V = x^T P x``, ``P = P^T >= 0``, with ``dV/dt <= w``
    (``V(x[k+1]) - V(x[k]) <= w`` in discrete time) for the supply rate
    ``w = (1 + rho nu) y^T u - rho |y|^2 - nu |u|^2`` (``rho = ofp_index``, ``nu = ifp_index``;
    both 0: ``w = y^T u``), i.e. the LMI ``M(P) <= 0``, for rho = nu = 0

    continuous: ``[[A^T P + P A, P B - C^T], [B^T P - C, -(D + D^T)]] <= 0``,

    discrete: ``[[A^T P A - P, A^T P B - C^T], [B^T P A - C, B^T P B - (D + D^T)]] <= 0``

    (:func:`_dissipation_lmi` has the general form). Unlike :func:`certify_spr` this is the
    non-strict property, as in python-control: D != 0, poles on the imaginary axis (on the unit
    circle) and states that neither the input nor the output sees are allowed (``P >= 0``, not
    ``P > 0``).

    The SDP maximizes an input-feedforward slack t with ``M'(P') + t diag(0, 2 I) <= 0`` in
    the coordinates of :func:`_passivity_normalize` (unit scale), by Clarabel called directly
    (no cvxpy or cvxopt import): t is a frequency-domain margin (``He G' >= t`` for a minimal
    stable G), so the tolerance means the same on fast and slow, continuous and discrete
    systems. A discrete-time system is solved as the continuous-time LMI of its Cayley
    transform (:func:`_cayley`: a congruence, same P); the direct discrete-time LMI ends 1e-6
    off (or without a solution) on python-control's sampled index case, with poles near z = 1.
    Coordinates are tried in turn when an SDP returns no solution
    (:func:`_passivity_problem`). The verdict is checked on the returned P in numpy.

    Parameters
    ----------
    A, B, C : array_like
        State-space matrices, shapes (n, n), (n, m), (m, n): a square transfer matrix (a 1-D B
        or C of length n is the SISO column or row; nested lists are fine). An empty A is a
        static gain D.
    D : array_like or None
        Feedthrough, (m, m); None or 0 is zero.
    dt : None, 0, True or float
        Timebase as python-control's: None or 0 continuous, True or a sampling period > 0 [s]
        discrete (passivity does not depend on the period's value).
    ofp_index, ifp_index : float
        The output-feedback and input-feedforward passivity indices the supply rate asks for [-]
        (python-control's arguments of those names).
    tol : float
        Tolerance of the verdict on the normalized margin [-]; default :data:`PASSIVITY_TOL`.

    Returns
    -------
    PassivityCertificate

    Raises
    ------
    ValueError
        Malformed input (the matrix is named), a non-square transfer matrix or a bad ``dt``.
    PassivityError
        The SDP returned no solution.

    References
    ----------
    M. J. McCourt, P. J. Antsaklis, "Demonstrating passivity and dissipativity using
    computational methods", ISIS Technical Report ISIS-2013-008, University of Notre Dame, 2013.
    N. Kottenstette, P. J. Antsaklis, "Relationships between positive real, passive dissipative,
    & positive systems", ACC 2010, eq. (36).
    python-control 0.10, ``control.passivity.ispassive`` and ``solve_passivity_LMI``.
    """
    A, B, C, D, discrete, tries = _passivity_problem(A, B, C, D, dt, "ispassive")
    rho, nu = float(ofp_index), float(ifp_index)
    n, m = B.shape
    common = dict(tol=float(tol), discrete=discrete, ofp_index=rho, ifp_index=nu)
    W = np.zeros((n + m, n + m))
    W[n:, n:] = 2.0 * np.eye(m)  # the extra supply -t |u|^2: t is an input-feedforward slack
    failed = []
    for An, Bn, Cn, Dn, gamma, alpha, t, solve_discrete, method in tries:
        M0, basis, lower, _, _ = _dissipation_lmi(An, Bn, Cn, Dn, solve_discrete, rho * gamma, nu / gamma)
        if n == 0:
            margin = float(-np.linalg.eigvalsh(M0).max()) / 2.0
            return PassivityCertificate(passive=bool(margin >= -tol), margin=margin, margin_kind="input-feedforward",
                                        method=method, status="static", P=np.zeros((0, 0)), residual=0.0, **common)
        c = np.zeros(1 + len(lower))
        c[0] = -1.0
        status, x = _solve_lmis(c, [(np.zeros((n, n)), _p_basis(n, lower)), (-M0, [-W] + [-Mk for Mk in basis])], [])
        if status == "infeasible":  # Clarabel's certificate: no slack makes the LMI feasible
            return PassivityCertificate(passive=False, margin=-np.inf, margin_kind="input-feedforward", method=method,
                                        status=status, **common)
        if x is None:
            failed.append(status)
            continue
        Pn = _unpack_P(x, n, lower)
        margin = float(x[0])
        residual = float(np.linalg.eigvalsh(_lmi_matrix(M0, basis, lower, Pn) + margin * W).max())
        eP = float(np.linalg.eigvalsh(Pn).min())
        P = alpha * Pn / np.outer(t, t)
        if failed:
            status = f"{status} (after {'; '.join(failed)} in the coordinates tried before)"
        return PassivityCertificate(passive=bool(margin >= -tol and eP >= -tol and residual <= tol), margin=margin,
                                    margin_kind="input-feedforward", method=method, status=status,
                                    P=0.5 * (P + P.T), min_eig_P=eP, residual=residual, **common)
    # no coordinates gave the slack SDP a solution: the uniform margin M'(P') <= -t I has a
    # strictly feasible set for every system, and a clearly negative one shows "not passive"
    An, Bn, Cn, Dn, gamma, alpha, t, solve_discrete, method = tries[0]
    M0, basis, lower, _, _ = _dissipation_lmi(An, Bn, Cn, Dn, solve_discrete, rho * gamma, nu / gamma)
    c = np.zeros(1 + len(lower))
    c[0] = -1.0
    status, x = _solve_lmis(c, [(np.zeros((n, n)), _p_basis(n, lower)),
                                (-M0, [-np.eye(n + m)] + [-Mk for Mk in basis])], [(np.eye(1, c.size).ravel(), 1.0)])
    if x is None or x[0] >= -tol:
        raise PassivityError(f"ispassive: the SDP returned no solution ({'; '.join(failed)}); the uniform margin: "
                             f"{status}{'' if x is None else f', t = {x[0]:.3g}'}")
    Pn = _unpack_P(x, n, lower)
    residual = float(np.linalg.eigvalsh(_lmi_matrix(M0, basis, lower, Pn) + x[0] * np.eye(n + m)).max())
    return PassivityCertificate(passive=False, margin=float(x[0]), margin_kind="uniform", method=method,
                                status=f"{status} (input-feedforward slack: {'; '.join(failed)})",
                                P=alpha * Pn / np.outer(t, t), min_eig_P=float(np.linalg.eigvalsh(Pn).min()),
                                residual=residual, **common)


#: python-control's :func:`ispassive` under its PEP 8 name (the same function)
is_passive = ispassive


def passivity_index(A, B, C, D=None, *, kind: str, dt=None) -> float:
    """The largest passivity index of ``G = C (sI - A)^-1 B + D`` (or ``z``) for which
    :func:`ispassive` holds with the other index 0: python-control's ``get_input_ff_index``
    (``kind="ifp"``: the largest ``nu`` with ``G - nu I`` passive) and ``get_output_fb_index``
    (``kind="ofp"``: the largest ``rho`` with ``G`` in positive feedback with ``rho I`` passive).

    One SDP (maximize the index subject to ``M(P) <= 0``, ``P >= 0``; :func:`_dissipation_lmi`),
    in the coordinates of :func:`ispassive`.

    Parameters
    ----------
    A, B, C, D, dt
        As in :func:`ispassive`.
    kind : {"ifp", "ofp"}
        Input-feedforward or output-feedback index.

    Returns
    -------
    index : float
        [-]; negative when G itself is not passive.

    Raises
    ------
    PassivityError
        No finite optimum (e.g. "ofp" of G = 0: every rho works) or no solution.

    References
    ----------
    python-control 0.10, ``control.passivity.get_input_ff_index`` and ``get_output_fb_index``.
    """
    if kind not in ("ifp", "ofp"):
        raise ValueError(f"passivity_index: kind must be 'ifp' or 'ofp', got {kind!r}")
    A, B, C, D, _, tries = _passivity_problem(A, B, C, D, dt, "passivity_index")
    n = A.shape[0]
    failed = []
    for An, Bn, Cn, Dn, gamma, _, _, solve_discrete, _ in tries:
        M0, basis, lower, M_rho, M_nu = _dissipation_lmi(An, Bn, Cn, Dn, solve_discrete, 0.0, 0.0)
        c = np.zeros(1 + len(lower))
        c[0] = -1.0
        psd = [(-M0, [-(M_nu if kind == "ifp" else M_rho)] + [-Mk for Mk in basis])]
        if n:
            psd.insert(0, (np.zeros((n, n)), _p_basis(n, lower)))
        status, x = _solve_lmis(c, psd, [])
        if x is not None:
            return float(x[0] * gamma if kind == "ifp" else x[0] / gamma)
        failed.append(status)
        if status.startswith(("infeasible", "unbounded")):
            break
    why = ": no finite index" if failed[-1].startswith("unbounded") else ""
    raise PassivityError(f"passivity_index ({kind}): the SDP returned no solution ({'; '.join(failed)}{why})")
