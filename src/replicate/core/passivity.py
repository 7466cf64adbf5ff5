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

__all__ = ["certify_spr", "SPRCertificate", "min_hermitian_part", "kyp_certificate", "kyp_lmi", "KYPCertificate",
           "default_grid", "freqresp", "A_POSTERIORI_TOL", "kyp_margin", "kyp_check", "KYPCheck",
           "KYP_RESOLUTION", "KYP_MARGIN_FRACTION"]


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
        Must be None or zero: only strictly proper systems are tested.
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
    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    if C.shape[0] != B.shape[1]:
        raise ValueError(f"certify_spr needs a square transfer matrix, got {C.shape[0]} x {B.shape[1]}")
    if D is not None and np.any(np.asarray(D, dtype=float) != 0):
        raise ValueError("certify_spr tests strictly proper systems only (D = 0)")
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
