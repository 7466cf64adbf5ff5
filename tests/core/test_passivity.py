"""core.passivity: the one SPR certificate (certify_spr, SISO and MIMO, grid and grid-free,
with and without the KYP LMI) and the KYP certificate, on transfer functions whose SPR
status is known in closed form."""
import dataclasses

import numpy as np
import pytest

from replicate.core.passivity import SPRCertificate, certify_spr, default_grid, kyp_certificate

GRID = default_grid(1e-3, 1e3, 50)


def _tf(num, den):
    from scipy.signal import tf2ss

    return tf2ss(num, den)[:3]


def test_spr_first_order():
    # g = 1/(s + 1): Re g = 1/(1 + w^2) > 0, lim w^2 Re g = 1, pole -1
    A, B, C = _tf([1.0], [1.0, 1.0])
    c = certify_spr(A, B, C, GRID)
    assert c.spr and c.pr and c.frequency_spr and c.hurwitz
    assert c.spectral_abscissa == pytest.approx(-1.0, rel=1e-12)
    assert c.omega_min == pytest.approx(1e3, rel=1e-12)  # Re g falls monotonically: the grid's end
    assert c.min_hermitian_part == pytest.approx(1.0 / (1.0 + 1e6), rel=1e-10)
    assert c.high_frequency_limit == pytest.approx(1.0, rel=1e-12)
    assert c.grid == (pytest.approx(1e-3), pytest.approx(1e3), GRID.size)
    assert c.kyp is None and c.kyp_feasible is None and not c.exact and c.re_crossings == ()
    assert kyp_certificate(A, B, C).feasible


def test_not_spr_nonminimum_phase():
    # g = (1 - s)/(s + 1)^2: Re g(jw) = (1 - 3 w^2)/(1 + w^2)^2 changes sign at w = 1/sqrt(3)
    A, B, C = _tf([-1.0, 1.0], [1.0, 2.0, 1.0])
    c = certify_spr(A, B, C, GRID)
    assert not c.spr and not c.pr and c.hurwitz and c.min_hermitian_part < 0
    # minimum of (1 - 3 w^2)/(1 + w^2)^2: -9/16 at w^2 = 5/3 (50 points per decade: ~2.3 % apart)
    assert c.min_hermitian_part == pytest.approx(-9.0 / 16.0, rel=1e-3)
    assert c.omega_min == pytest.approx(np.sqrt(5.0 / 3.0), rel=0.03)
    k = kyp_certificate(A, B, C)
    assert not k.feasible
    assert k.solver == "CLARABEL"
    e = certify_spr(A, B, C, GRID, exact=True)
    assert not e.spr and e.exact
    assert e.re_crossings == (pytest.approx(1.0 / np.sqrt(3.0), rel=1e-8),)


@pytest.mark.parametrize("a, spr, pr", [(1.0, True, True), (3.0, False, True), (4.0, False, False)])
def test_the_high_frequency_condition(a, spr, pr):
    # g = (s + a)/((s + 1)(s + 2)): Re g(jw) |den|^2 = 2a + (3 - a) w^2 and lim w^2 Re g = 3 - a,
    # so SPR for 0 < a < 3; a = 3 is PR with Re g > 0 at every w but fails condition 3
    A, B, C = _tf([1.0, a], [1.0, 3.0, 2.0])
    for exact in (False, True):
        c = certify_spr(A, B, C, default_grid(1e-3, 1e4, 50), exact=exact)
        assert c.spr is spr and c.frequency_spr is spr
        assert c.pr is pr
        assert c.high_frequency_limit == pytest.approx(3.0 - a, abs=1e-12)
        assert c.re_crossings == (() if (exact is False or a <= 3.0) else (pytest.approx(np.sqrt(2 * a / (a - 3))),))


def test_not_hurwitz():
    # g = 1/(s - 1): Re g = -1/(1 + w^2) < 0 and an unstable pole; g = 1/s: lossless, not Hurwitz
    for den in ([1.0, -1.0], [1.0, 0.0]):
        A, B, C = _tf([1.0], den)
        c = certify_spr(A, B, C, GRID)
        assert not c.hurwitz and not c.spr and not c.pr
        assert c.spectral_abscissa == pytest.approx(-den[1], abs=1e-12)


def test_tol_is_the_required_margin():
    A, B, C = _tf([1.0], [1.0, 1.0])
    c = certify_spr(A, B, C, GRID)
    assert certify_spr(A, B, C, GRID, tol=0.5 * c.min_hermitian_part).spr
    strict = certify_spr(A, B, C, GRID, tol=2.0 * c.min_hermitian_part)
    assert not strict.spr and strict.pr


def test_mimo_spr_and_not_spr():
    # G = diag(1/(s + 1), 2/(s + 2)): SPR, Hermitian part min(1/(1 + w^2), 4/(4 + w^2))
    A, B, C = -np.diag([1.0, 2.0]), np.eye(2), np.diag([1.0, 2.0])
    c = certify_spr(A, B, C, GRID)
    assert c.spr and c.hurwitz
    assert c.min_hermitian_part == pytest.approx(1.0 / (1.0 + 1e6), rel=1e-10)
    assert c.high_frequency_limit == pytest.approx(1.0, rel=1e-12)  # lambda_min(diag(1, 4))
    k = certify_spr(A, B, C, GRID, kyp=True)
    assert k.spr and k.kyp_feasible and k.kyp.feasible and k.kyp_realization == "given"
    # G = N / (s + 1), N = [[1, 3], [0, 1]]: He G = (He N - j w (N - N^T)/2) / (1 + w^2) has the
    # eigenvalues (1 +- 1.5 u) / u^2, u = sqrt(1 + w^2): minimum -9/16 at u = 4/3, w = sqrt(7)/3
    Cn = np.array([[1.0, 3.0], [0.0, 1.0]])
    n = certify_spr(-np.eye(2), np.eye(2), Cn, GRID)
    assert not n.spr and not n.pr and n.hurwitz
    assert n.min_hermitian_part == pytest.approx(-9.0 / 16.0, rel=1e-3)
    assert n.omega_min == pytest.approx(np.sqrt(7.0) / 3.0, rel=0.03)
    assert n.high_frequency_limit == -np.inf  # CB = N is not symmetric: condition 3 fails
    # symmetric CB, indefinite: G = [[1, 2], [2, 1]] / (s + 1) (eigenvalues 3 and -1 times 1/(s + 1))
    s = certify_spr(-np.eye(2), np.eye(2), np.array([[1.0, 2.0], [2.0, 1.0]]), GRID)
    assert not s.spr and s.high_frequency_limit == pytest.approx(-1.0, rel=1e-12)
    assert s.min_hermitian_part == pytest.approx(-1.0 / (1.0 + 1e-6), rel=1e-9)  # at the lowest frequency
    with pytest.raises(ValueError, match="square"):
        certify_spr(-np.eye(2), np.eye(2), np.ones((1, 2)), GRID)
    with pytest.raises(ValueError, match="SISO"):
        certify_spr(A, B, C, GRID, exact=True)


def test_kyp_options():
    A, B, C = _tf([-1.0, 1.0], [1.0, 2.0, 1.0])  # not SPR
    skipped = certify_spr(A, B, C, GRID, kyp=True, kyp_skip_if_disproved=True)
    assert skipped.kyp is None and skipped.kyp_feasible is False and not skipped.spr
    assert skipped.kyp_status.startswith("not run: Re g(j ")
    solved = certify_spr(A, B, C, GRID, kyp=True)
    assert solved.kyp is not None and not solved.kyp_feasible and not solved.spr
    # G = g Z with an ill-conditioned Z: the balanced, congruence-scaled coordinates of the two-link code
    Z = np.array([[1.0, 0.999], [0.999, 1.0]])
    Ag, Bg, Cg = _tf([1.0, 2.0], [1.0, 4.0, 3.0])
    Am, Bm, Cm = np.kron(Ag, np.eye(2)), np.kron(Bg, Z), np.kron(Cg, np.eye(2))
    b = certify_spr(Am, Bm, Cm, GRID, kyp=True, kyp_coordinates="balanced", kyp_accept="a_posteriori")
    assert b.frequency_spr and b.kyp_feasible and b.spr
    assert b.kyp_scaling == "congruence by (Cc Bc)^-1/2"
    assert b.kyp_realization == "balanced, order 4 of 4"
    for bad in ({"kyp_coordinates": "modal"}, {"kyp_accept": "always"}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            certify_spr(A, B, C, GRID, **bad)


def test_certificate_is_one_frozen_dataclass():
    A, B, C = _tf([1.0], [1.0, 1.0])
    c = certify_spr(A, B, C, GRID)
    assert isinstance(c, SPRCertificate)
    names = {f.name for f in dataclasses.fields(SPRCertificate)}
    assert names == {"spr", "pr", "frequency_spr", "hurwitz", "spectral_abscissa", "min_hermitian_part", "omega_min",
                     "high_frequency_limit", "grid", "exact", "re_crossings", "kyp", "kyp_feasible", "kyp_solver",
                     "kyp_status", "kyp_realization", "kyp_scaling"}
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.spr = False


def test_bad_input():
    A, B, C = _tf([1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="empty"):
        certify_spr(A, B, C, np.array([]))
    with pytest.raises(ValueError, match="strictly proper"):
        certify_spr(A, B, C, GRID, D=[[0.5]])
    assert certify_spr(A, B, C, GRID, D=np.zeros((1, 1))).spr
    with pytest.raises(ValueError, match="grid"):
        default_grid(10.0, 1.0)


def _lmi_cases():
    """Random KYP LMIs (seeded): SISO and 2x2, strict and not, dense and sparse A, C = B^T
    (feasible) and unrelated C (mostly infeasible)."""
    rng = np.random.default_rng(3)
    for trial in range(24):
        n, p = int(rng.integers(1, 9)), int(rng.integers(1, 3))
        A = rng.standard_normal((n, n)) - rng.uniform(0, 4) * np.eye(n)
        if trial % 3 == 0:
            A[rng.random((n, n)) < 0.5] = 0.0
            A -= np.eye(n)
        B = rng.standard_normal((n, p))
        C = B.T.copy() if trial % 2 else rng.standard_normal((p, n))
        yield A, B, C, trial % 4 != 1


def test_direct_clarabel_lmi_is_cvxpys_problem_bit_for_bit():
    # kyp_lmi builds Clarabel's conic data itself (no cvxpy import in a job); it must be the
    # problem cvxpy builds, term for term: same status, and P and t equal to the last bit
    from replicate.core.passivity import _kyp_lmi_cvxpy, kyp_lmi

    statuses = set()
    for A, B, C, strict in _lmi_cases():
        s1, P1, t1 = kyp_lmi(A, B, C, strict=strict)
        s2, P2, t2 = _kyp_lmi_cvxpy(A, B, C, strict, "CLARABEL")
        statuses.add(s1)
        if s2.startswith("solver error"):
            assert s1.startswith("solver error: Clarabel stopped with ") and P1 is None
            continue
        assert s1 == s2
        assert (P1 is None) == (P2 is None)
        if P1 is not None:
            assert np.array_equal(P1, P2) and t1 == t2
    assert {"optimal", "infeasible"} <= statuses  # both outcomes were exercised


def test_kyp_lmi_other_solvers_go_through_cvxpy():
    from replicate.core.passivity import kyp_lmi

    A, B, C = _tf([1.0], [1.0, 1.0])
    status, P, t = kyp_lmi(A, B, C, solver="SCS")
    assert status in ("optimal", "optimal_inaccurate") and P[0, 0] > 0 and t > 0
    assert kyp_certificate(A, B, C, solver="SCS").solver == "SCS"


def test_kyp_margin_of_the_identity_certificate_and_kyp_check():
    """kyp_margin: the margin a given certificate attains in kyp_certificate's normalization
    (the LMI's optimum is never below it); kyp_check confirms a well-separated design and
    says 'unresolved', not 'contradicted', when the margin is below the solver's resolution."""
    from replicate.core.passivity import KYP_RESOLUTION, kyp_check, kyp_lmi, kyp_margin, _kyp_normalize

    rng = np.random.default_rng(3)
    n = 4
    L = rng.standard_normal((n, n))
    K = rng.standard_normal((n, n))
    A = (K - K.T) - (L @ L.T + 0.5 * np.eye(n))  # A + A^T = -2 (L L^T + I/2) < 0: P = I certifies it
    B = rng.standard_normal((n, 1))
    C = B.T  # P = I: P B = C^T
    t0 = kyp_margin(A, B, C, np.eye(n))
    assert 0 < t0 <= 1
    An, Bn, Cs, _, _ = _kyp_normalize(A, B, C)
    _, _, t = kyp_lmi(An, Bn, Cs)
    assert t >= t0 - KYP_RESOLUTION  # the SDP maximizes t: never below the identity's margin
    assert kyp_check(A, B, C, np.eye(n)).verdict == "confirmed"
    # the same system pushed to a margin far below the solver's resolution: A -> A + (1 - d) S / 2
    S = -(A + A.T)
    A2 = A + 0.5 * (1 - 1e-9) * S  # A2 + A2^T = -1e-9 S
    chk = kyp_check(A2, B, C, np.eye(n))
    assert chk.t_design < KYP_RESOLUTION and chk.verdict in ("confirmed", "unresolved")
    # a system that is not PR is contradicted
    chk = kyp_check(A, B, -C, np.eye(n))
    assert chk.verdict == "contradicted"
