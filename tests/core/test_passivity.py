"""core.passivity: the one SPR certificate (certify_spr, SISO and MIMO, grid and grid-free,
with and without the KYP LMI) and the KYP certificate, on transfer functions whose SPR
status is known in closed form."""
import dataclasses

import numpy as np
import pytest
from numpy.testing import assert_allclose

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


# ------------------------------------------------------------------ ispassive, passivity_index
from replicate.core.passivity import (PASSIVITY_TOL, PassivityCertificate, PassivityError,  # noqa: E402
                                      _dissipation_lmi, _lmi_matrix, is_passive, ispassive, passivity_index)


def _lmi_max_eig(A, B, C, D, P, discrete):
    """lambda_max of the dissipation LMI (rho = nu = 0) at P in the given coordinates."""
    M0, basis, lower, _, _ = _dissipation_lmi(*(np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C, D)),
                                              discrete, 0.0, 0.0)
    return float(np.linalg.eigvalsh(_lmi_matrix(M0, basis, lower, P)).max())


@pytest.mark.parametrize("d", [1e-3, 0.0, -1e-3])
def test_ispassive_first_order_with_feedthrough(d):
    # g = 1/(s + 1) + d: Re g = 1/(1 + w^2) + d, infimum d (w -> inf): passive iff d >= 0; the
    # margin is the input-feedforward slack min Re g = d in the normalized G = g / max(1, |d|)
    c = ispassive([[-1.0]], [[1.0]], [[1.0]], [[d]])
    assert c.passive is (d >= 0) and bool(c) is c.passive
    assert c.margin_kind == "input-feedforward" and c.method == "continuous-time LMI" and not c.discrete
    assert_allclose(c.margin, d, rtol=1e-6, atol=1e-9)
    if d >= 0:
        assert _lmi_max_eig([[-1.0]], [[1.0]], [[1.0]], [[d]], c.P, False) <= 1e-8


@pytest.mark.parametrize("num, den, passive", [
    ([1.0], [1.0, 0.0], True),            # 1/s: a pole at the origin, lossless
    ([-1.0], [1.0, 0.0], False),          # -1/s: negative residue
    ([1.0], [1.0, 0.0, 0.0], False),      # 1/s^2: a double pole on the axis
    ([1.0, 0.0], [1.0, 0.0, 1.0], True),  # s/(s^2 + 1): lossless, poles at +-j
    ([1.0], [1.0, 0.0, 1.0], False),      # 1/(s^2 + 1): Re g changes sign at w = 1
    ([1.0], [1.0, -2.0], False),          # 1/(s - 2): unstable
])
def test_ispassive_poles_on_the_imaginary_axis(num, den, passive):
    from scipy.signal import tf2ss

    A, B, C, D = tf2ss(num, den)
    c = ispassive(A, B, C, D)
    assert c.passive is passive
    grid = np.logspace(-2, 2, 40)  # not through w = 1, the poles of s/(s^2 + 1)
    if len(den) > 1 and den[-1] == 0.0 or passive and den == [1.0, 0.0, 1.0]:
        assert not certify_spr(A, B, C, grid).spr  # not SPR: A is not Hurwitz


def test_ispassive_hidden_modes_as_python_control():
    # P >= 0, not P > 0 (python-control's LMI): an unstable state that neither the input nor the
    # output sees does not make g = 1/(s + 1) non-passive; one the input drives into the output does
    A, B, C = np.diag([1.0, -1.0]), np.array([[0.0], [1.0]]), np.array([[0.0, 1.0]])
    assert ispassive(A, B, C).passive
    assert not ispassive(np.array([[1.0, 0.0], [1.0, -1.0]]), np.array([[1.0], [0.0]]), C).passive


def test_ispassive_mimo_feedthrough():
    A, B, C = -np.diag([1.0, 2.0]), np.eye(2), np.diag([1.0, 2.0])
    assert ispassive(A, B, C, [[0.0, 1.0], [-1.0, 0.0]]).passive     # skew D: lossless feedthrough
    assert not ispassive(A, B, C, [[0.0, 1.0], [0.0, 0.0]]).passive  # He D indefinite
    assert ispassive(A, B, C, np.eye(2)).margin == pytest.approx(1.0, rel=1e-6)  # He G > 1 -> 1 (w -> inf)


def test_ispassive_indices_arguments_and_passivity_index():
    # g = 1/(s + 1) + 1: Re g = 1 + 1/(1 + w^2) >= 1 (w -> inf): IFP index 1;
    # g = 1/(s + 1): Re(1/g) = 1: OFP index 1
    A, B, C = [[-1.0]], [[1.0]], [[1.0]]
    assert ispassive(A, B, C, [[1.0]], ifp_index=0.999).passive
    assert not ispassive(A, B, C, [[1.0]], ifp_index=1.001).passive
    assert_allclose(passivity_index(A, B, C, [[1.0]], kind="ifp"), 1.0, rtol=1e-8)
    assert_allclose(passivity_index(A, B, C, kind="ofp"), 1.0, rtol=1e-8)
    assert ispassive(A, B, C, ofp_index=0.999).passive and not ispassive(A, B, C, ofp_index=1.001).passive
    c = ispassive(A, B, C, ofp_index=0.5)
    assert c.ofp_index == 0.5 and c.ifp_index == 0.0
    with pytest.raises(ValueError, match="kind"):
        passivity_index(A, B, C, kind="both")
    with pytest.raises(PassivityError, match="no finite index"):
        passivity_index(A, [[0.0]], [[0.0]], kind="ofp")  # G = 0: every rho works


def test_ispassive_resolves_small_violations():
    # the indices' test of python-control perturbs by 1e-6; core resolves 1e-7 of the normalized G
    A, B, C = [[-1.0]], [[1.0]], [[1.0]]
    for d in (1e-6, 3e-7):
        assert ispassive(A, B, C, [[d]]).passive and not ispassive(A, B, C, [[-d]]).passive
    assert PASSIVITY_TOL == 1e-7


@pytest.mark.parametrize("d, passive", [(0.7, True), (2.0 / 3.0 + 1e-5, True), (0.6, False)])
def test_ispassive_discrete_closed_form(d, passive):
    # g(z) = 1/(z - 0.5) + d: Re g(e^jt) = (cos t - 0.5)/(1.25 - cos t) + d, minimum -2/3 + d at t = pi
    A, B, C, D = [[0.5]], [[1.0]], [[1.0]], [[d]]
    for dt in (True, 0.1):
        c = ispassive(A, B, C, D, dt=dt)
        assert c.passive is passive and c.discrete
        assert c.method.startswith("discrete-time LMI, solved as the congruent continuous-time LMI")
        if passive:
            assert _lmi_max_eig(A, B, C, D, c.P, True) <= 1e-8  # the same P certifies the z-domain LMI
    assert_allclose(passivity_index(A, B, C, D, kind="ifp", dt=True), d - 2.0 / 3.0, rtol=1e-7, atol=1e-9)


def test_ispassive_discrete_ofp_index_matches_the_unit_circle():
    # ofp index of a stable, passive g(z): min Re(1/g) on the unit circle (python-control's sampled case)
    from scipy.optimize import minimize_scalar
    from scipy.signal import cont2discrete, tf2ss

    A, B, C, D = tf2ss([1, 1, 5, 0.1], [1, 2, 3, 4])
    Ad, Bd, Cd, Dd, _ = cont2discrete((A, B, C, D), 0.1, method="zoh")

    def re_inv(t):
        g = Cd @ np.linalg.solve(np.exp(1j * t) * np.eye(3) - Ad, Bd) + Dd
        return float((1.0 / g[0, 0]).real)

    ts = np.linspace(0.0, np.pi, 4001)
    k = int(np.argmin([re_inv(t) for t in ts]))
    ref = minimize_scalar(re_inv, bounds=(ts[max(k - 1, 0)], ts[min(k + 1, ts.size - 1)]), method="bounded",
                          options={"xatol": 1e-12}).fun
    assert_allclose(passivity_index(Ad, Bd, Cd, Dd, kind="ofp", dt=0.1), ref, rtol=1e-8)


def test_ispassive_pole_at_minus_one_uses_the_discrete_lmi():
    # g(z) = 1/(z + 1) + d: A + I singular (no Cayley transform); the residue condition at z = -1
    # fails (g((1 + s)/(1 - s)) = (1 - s)/2 + d), so it is not passive for any d
    c = ispassive([[-1.0]], [[1.0]], [[1.0]], [[0.5]], dt=True)
    assert not c.passive and c.method == "discrete-time LMI"


def test_ispassive_static_gain():
    c = ispassive(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((2, 0)), [[1.0, 2.0], [-2.0, 1.0]])
    assert c.passive and c.status == "static" and c.margin == pytest.approx(1.0 / np.sqrt(5.0), rel=1e-12)
    assert not ispassive([], [], [], [[-1.0]]).passive


def test_ispassive_input_coercion_and_errors():
    # nested lists, a 1-D B (column) and C (row), scalars: as python-control's ss
    A = [[0.0, 1.0], [-2.0, -2.0]]
    ref = ispassive(np.array(A), np.array([[0.0], [1.0]]), np.array([[-1.0, 2.0]]), np.array([[1.5]]))
    c = ispassive(A, [0, 1], [-1, 2], 1.5)
    assert c.passive is ref.passive is True and is_passive is ispassive
    assert_allclose(c.margin, ref.margin, rtol=0, atol=0)
    for args, match in [((A, [[0.0], [1.0], [2.0]], [-1, 2], 1.5), "matrix B has 3 rows, expected 2"),
                        ((A, [0, 1], [[-1, 2, 3]], 1.5), "matrix C has 3 columns, expected 2"),
                        ((A, [0, 1], [-1, 2], [[1.5, 0.0]]), "matrix D has shape"),
                        (([[0.0, 1.0]], [0, 1], [-1, 2], 1.5), "matrix A must be square"),
                        ((A, [0, 1], [[-1, 2], [0, 1]], [[1.5], [1.0]]), "as many inputs as outputs"),
                        ((A, [0, np.nan], [-1, 2], 1.5), "matrix B has non-finite entries"),
                        ((A, [0, 1], [-1, 2], "x"), "matrix D is not a numeric array")]:
        with pytest.raises(ValueError, match=match):
            ispassive(*args)
    for dt in (-0.1, np.nan, "fast"):
        with pytest.raises(ValueError, match="dt must be"):
            ispassive(A, [0, 1], [-1, 2], 1.5, dt=dt)
    assert not ispassive(A, [0, 1], [-1, 2], 1.5, dt=0).discrete and ispassive(A, [0, 1], [-1, 2], 1.5, dt=1).discrete


def test_passivity_certificate_is_a_frozen_dataclass():
    c = ispassive([[-1.0]], [[1.0]], [[1.0]])
    assert isinstance(c, PassivityCertificate)
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.passive = False


def test_ispassive_agrees_with_the_frequency_response():
    # stable random systems, continuous and discrete, shifted to a known minimum of the Hermitian
    # part (+-1e-3 of their scale, on a dense grid): the verdict is the sign of the shift
    from replicate.core.lti import freqresp

    rng = np.random.default_rng(5)
    for trial in range(16):
        n, m, disc = int(rng.integers(1, 6)), int(rng.integers(1, 3)), trial % 2 == 1
        A = rng.standard_normal((n, n))
        if disc:
            A /= np.max(np.abs(np.linalg.eigvals(A))) * rng.uniform(1.05, 1.5)
            z = np.exp(1j * np.linspace(0.0, np.pi, 4001))
        else:
            A -= (np.max(np.linalg.eigvals(A).real) + rng.uniform(0.05, 1.0)) * np.eye(n)
        B, C, D0 = rng.standard_normal((n, m)), rng.standard_normal((m, n)), rng.standard_normal((m, m))
        if disc:
            G0 = np.array([C @ np.linalg.solve(zz * np.eye(n) - A, B) + D0 for zz in z])
        else:
            G0 = freqresp(A, B, C, D0, np.concatenate([[0.0], np.logspace(-4, 4, 8001)]))
        lmin = np.linalg.eigvalsh(0.5 * (G0 + np.conj(np.swapaxes(G0, 1, 2))))[:, 0].min()
        scale = max(np.linalg.norm(D0, 2), np.linalg.norm(B, 2) * np.linalg.norm(C, 2))
        for off in (1e-3, -1e-3):
            c = ispassive(A, B, C, D0 + (off * scale - lmin) * np.eye(m), dt=True if disc else None)
            assert c.passive is (off > 0), (trial, off, c)


def test_ispassive_when_the_slack_sdp_has_no_solution(monkeypatch):
    # every coordinate's slack SDP without a solution: the uniform margin shows "not passive"
    # when clearly negative, and anything else is a PassivityError (never a silent verdict)
    import replicate.core.passivity as pm

    real = pm._solve_lmis

    def no_slack(c, psd, nonneg):
        return ("solver error: Clarabel stopped with InsufficientProgress", None) if not nonneg else real(c, psd, nonneg)

    monkeypatch.setattr(pm, "_solve_lmis", no_slack)
    c = pm.ispassive([[-1.0]], [[1.0]], [[-1.0]])  # -1/(s + 1)
    assert not c.passive and c.margin_kind == "uniform" and c.margin < -PASSIVITY_TOL
    assert "InsufficientProgress" in c.status
    with pytest.raises(PassivityError, match="no solution"):
        pm.ispassive([[-1.0]], [[1.0]], [[1.0]])  # 1/(s + 1): the uniform margin cannot decide
