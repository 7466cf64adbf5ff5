"""core.lti (the System type, frequency response, poles, zeros, DC gain, spectral abscissa,
diagonal balancing) and the Riccati / balanced-H2 functions of core.h2, against python-control
and SciPy."""
import dataclasses
import subprocess
import sys

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core import h2, lti
from replicate.core.lti import System


def _random_ss(seed, n=9, p=2, m=3, shift=0.5):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    A -= (np.max(np.linalg.eigvals(A).real) + shift) * np.eye(n)  # Hurwitz, spectral abscissa -shift
    return A, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


@pytest.mark.parametrize("method", ["auto", "eig", "solve"])
def test_freqresp_matches_python_control_mimo(method):
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(1)
    w = np.logspace(-2, 3, 301)
    G = lti.freqresp(A, B, C, D, w, method=method)
    assert G.shape == (w.size, 2, 3)
    ref = np.moveaxis(np.asarray(control.frequency_response(control.ss(A, B, C, D), w).complex), -1, 0)
    assert_allclose(G, ref, rtol=1e-10, atol=0)


def test_freqresp_matches_scipy_siso():
    from scipy.signal import StateSpace, freqresp

    A, B, C, D = _random_ss(2, n=7, p=1, m=1)
    w = np.logspace(-2, 3, 201)
    _, ref = freqresp(StateSpace(A, B, C, D), w)
    assert_allclose(lti.freqresp(A, B, C, D, w)[:, 0, 0], ref, rtol=1e-10, atol=0)
    # 1-D B and C are a column and a row; a scalar omega is one frequency
    g = lti.freqresp(A, B.ravel(), C.ravel(), float(D[0, 0]), w[17])
    assert g.shape == (1, 1, 1)
    assert_allclose(g[0, 0, 0], ref[17], rtol=1e-10, atol=0)


def test_freqresp_defective_a_falls_back_to_solves():
    # double integrator: A is a Jordan block (V singular), G(s) = 1/s^2
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B, C = np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]])
    w = np.array([0.1, 1.0, 10.0])
    for method in ("auto", "solve"):
        assert_allclose(lti.freqresp(A, B, C, None, w, method=method)[:, 0, 0], -1.0 / w**2, rtol=1e-12, atol=0)


def test_freqresp_rejects_bad_input():
    A, B, C, D = _random_ss(3, n=3, p=1, m=1)
    with pytest.raises(ValueError, match="empty"):
        lti.freqresp(A, B, C, D, [])
    with pytest.raises(ValueError, match="method"):
        lti.freqresp(A, B, C, D, [1.0], method="hessenberg")
    with pytest.raises(ValueError, match="shapes"):
        lti.freqresp(A, B, C[:, :2], D, [1.0])


def test_spectral_abscissa():
    rng = np.random.default_rng(4)
    Lam = np.zeros((5, 5))
    Lam[:2, :2] = [[-0.3, 2.0], [-2.0, -0.3]]  # -0.3 +- 2j
    Lam[2:, 2:] = np.diag([-1.0, -0.7, -4.0])
    T = rng.standard_normal((5, 5))
    A = T @ Lam @ np.linalg.inv(T)
    assert lti.spectral_abscissa(A) == pytest.approx(-0.3, abs=1e-10)
    assert lti.spectral_abscissa(A + 0.5 * np.eye(5)) == pytest.approx(0.2, abs=1e-10)
    assert h2.spectral_abscissa is lti.spectral_abscissa


def test_diagonal_balance_is_an_exact_similarity():
    A = np.array([[-1.0, 1e6, 0.0], [1e-6, -2.0, 1e3], [0.0, 1e-3, -3.0]])
    t = lti.diagonal_balance(A)
    assert np.all(np.log2(t) == np.round(np.log2(t)))  # powers of two
    Ab = A * (t[None, :] / t[:, None])
    assert_allclose(Ab * (t[:, None] / t[None, :]), A, rtol=0, atol=0)
    assert np.linalg.norm(Ab, 1) < 1e-3 * np.linalg.norm(A, 1)


@pytest.mark.parametrize("method", h2.CARE_METHODS)
def test_care_matches_scipy(method):
    from scipy.linalg import solve_continuous_are

    rng = np.random.default_rng(5)
    n, m = 6, 2
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    Cq = rng.standard_normal((n, n))
    Q, R = Cq.T @ Cq, np.diag([0.5, 2.0])
    X = h2.care(A, B, Q, R, method=method)
    ref = solve_continuous_are(A, B, Q, R)
    assert_allclose(X, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
    K, X2 = h2.lqr(A, B, Q, R, method=method)
    assert_allclose(X2, X, rtol=0, atol=0)
    assert lti.spectral_abscissa(A - B @ K) < 0  # stabilizing
    residual = A.T @ X + X @ A - X @ B @ np.linalg.solve(R, B.T @ X) + Q
    assert np.abs(residual).max() < 1e-9 * np.abs(Q).max()


@pytest.mark.parametrize("method", ["schur", "eig"])
def test_care_without_stabilizing_solution_raises(method):
    # an uncontrollable, unobservable oscillator: Hamiltonian eigenvalues +-j on the axis
    A = np.array([[0.0, 1.0], [-1.0, 0.0]])
    with pytest.raises(h2.RiccatiError):
        h2.care(A, np.zeros((2, 1)), np.zeros((2, 2)), np.eye(1), method=method)


def test_h2_riccati_methods_agree_and_give_the_lqg_controller():
    rng = np.random.default_rng(6)
    n = 5
    A = rng.standard_normal((n, n))
    B2, C2 = rng.standard_normal((n, 1)), rng.standard_normal((1, n))
    P = h2.GeneralizedPlant(A, np.hstack([B2, np.zeros((n, 1))]), B2, np.vstack([np.eye(n)[:2], np.zeros((1, n))]),
                            C2, np.array([[0.0], [0.0], [0.3]]), np.array([[0.0, 0.1]]))
    Xs, Zs = h2.h2_riccati(P)
    for method in ("schur", "eig"):
        X, Z = h2.h2_riccati(P, method=method)
        assert_allclose(X, Xs, rtol=1e-8, atol=1e-10 * np.abs(Xs).max())
        assert_allclose(Z, Zs, rtol=1e-8, atol=1e-10 * np.abs(Zs).max())
    Ac, Bc, Cc = h2.h2_optimal_controller(P)
    cl = h2.closed_loop(P, Ac, Bc, Cc)
    assert lti.spectral_abscissa(cl.A) < 0
    # the H2 optimum: no other stabilizing gain on the same observer does better
    J = h2.h2_norm(cl.A, cl.B, cl.C)
    for scale in (0.9, 1.1):
        cl2 = h2.closed_loop(P, Ac + (1 - scale) * B2 @ Cc, Bc, scale * Cc)
        assert h2.h2_norm(cl2.A, cl2.B, cl2.C) > J


def test_h2_balanced_agrees_with_h2_norm_and_its_gradient():
    A, B, C, _ = _random_ss(7, n=6, p=2, m=2)
    assert h2.h2_balanced(A, B, C) == pytest.approx(h2.h2_norm(A, B, C), rel=1e-10)
    J, gA, gB, gC = h2.h2_balanced_and_gradient(A, B, C)
    J0, gA0, gB0, gC0 = h2.h2_norm_and_gradient(A, B, C)
    assert J == pytest.approx(J0, rel=1e-10)
    for g, g0 in ((gA, gA0), (gB, gB0), (gC, gC0)):
        assert_allclose(g, g0, rtol=1e-8, atol=1e-10 * np.abs(g0).max())
    # badly scaled: a state in micrometres beside one in metres (same system, exact similarity)
    t = np.array([1e-6, 1.0, 1.0, 1e3, 1.0, 1.0])
    As, Bs, Cs = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
    assert h2.h2_balanced(As, Bs, Cs) == pytest.approx(J0, rel=1e-9)


def test_old_names_still_importable():
    from replicate.core import passivity

    assert passivity.freqresp is lti.freqresp


@pytest.mark.parametrize("method", ["auto", "eig", "solve"])
def test_frequency_response_object_is_freqresp_prepared_once(method):
    A, B, C, D = _random_ss(8, n=6, p=2, m=2)
    w = np.logspace(-2, 3, 51)
    G = lti.FrequencyResponse(A, B, C, D, method=method)
    assert G.method == ("solve" if method == "solve" else "eig")
    # the same arithmetic as one freqresp call, on the grid and point by point
    assert_allclose(G(w), lti.freqresp(A, B, C, D, w, method=method), rtol=0, atol=0)
    assert_allclose(np.concatenate([G(x) for x in w[::10]]), G(w[::10]), rtol=0, atol=0)
    with pytest.raises(ValueError, match="empty"):
        G([])
    with pytest.raises(ValueError, match="method"):
        lti.FrequencyResponse(A, B, C, D, method="qz")


def test_evalfr_off_the_axis():
    # g(s) = 1 / (s + 2): G(s) at any complex point, and at s = j w the solve path of freqresp
    A, B, C = np.array([[-2.0]]), np.array([[1.0]]), np.array([[1.0]])
    s = np.array([1.0 + 1.0j, -1.0 + 3.0j, 0.5])
    assert_allclose(lti.evalfr(A, B, C, None, s)[:, 0, 0], 1.0 / (s + 2.0), rtol=1e-14, atol=0)
    A, B, C, D = _random_ss(9, n=5, p=2, m=3)
    w = np.array([0.3, 2.0, 40.0])
    assert_allclose(lti.evalfr(A, B, C, D, 1j * w), lti.freqresp(A, B, C, D, w, method="solve"), rtol=0, atol=0)


def test_balanced_realization_equal_diagonal_gramians_and_truncation():
    from scipy.linalg import solve_continuous_lyapunov

    A, B, C, _ = _random_ss(10, n=6, p=2, m=2)
    Ab, Bb, Cb = lti.balanced_realization(A, B, C)
    assert Ab.shape == (6, 6)
    Wc = solve_continuous_lyapunov(Ab, -Bb @ Bb.T)
    Wo = solve_continuous_lyapunov(Ab.T, -Cb.T @ Cb)
    assert_allclose(Wc, Wo, rtol=0, atol=1e-9 * np.abs(Wc).max())
    assert_allclose(Wc, np.diag(np.diag(Wc)), rtol=0, atol=1e-9 * np.abs(Wc).max())
    w = np.logspace(-2, 2, 41)
    assert_allclose(lti.freqresp(Ab, Bb, Cb, None, w), lti.freqresp(A, B, C, None, w), rtol=1e-9, atol=0)
    # an uncontrollable state (a decoupled mode the input does not reach) is dropped
    A2 = np.block([[A, np.zeros((6, 1))], [np.zeros((1, 6)), -np.ones((1, 1))]])
    B2, C2 = np.vstack([B, np.zeros((1, 2))]), np.hstack([C, np.ones((2, 1))])
    Ak, Bk, Ck = lti.balanced_realization(A2, B2, C2)
    assert Ak.shape == (6, 6)
    assert_allclose(lti.freqresp(Ak, Bk, Ck, None, w), lti.freqresp(A2, B2, C2, None, w), rtol=1e-8, atol=0)


def test_lyap_is_scipys_solver_bit_for_bit():
    # core.lti.lyap makes SciPy's LAPACK calls without its per-call overhead: the result must
    # be SciPy's to the last bit (the designs' J2 gradients rest on it), for C- and
    # F-ordered, transposed (non-contiguous) and ill-conditioned A
    from scipy.linalg import solve_continuous_lyapunov

    from replicate.core.lti import lyap

    rng = np.random.default_rng(7)
    for n in (1, 2, 5, 9, 16, 31):
        for k in range(6):
            A = rng.standard_normal((n, n)) - (1 + 3 * rng.random()) * np.eye(n)
            if k == 1:
                A = np.asfortranarray(A)
            if k == 2:
                A = A * np.logspace(-6, 6, n)[None, :]
            Q = rng.standard_normal((n, n))
            Q = -(Q @ Q.T)
            for a in (A, A.T):
                assert np.array_equal(lyap(a, Q), solve_continuous_lyapunov(a, Q))


def test_lyap_bad_input_as_scipy():
    from replicate.core.lti import lyap

    with pytest.raises(ValueError):
        lyap(np.array([[np.nan]]), np.array([[1.0]]))
    with pytest.raises(ValueError):
        lyap(np.eye(2), np.eye(3))
    # integer and complex input go to SciPy itself
    assert np.allclose(lyap(-np.eye(2, dtype=int), -2 * np.eye(2, dtype=int)), np.eye(2))
    assert np.allclose(lyap(-np.eye(2) + 0j, -2 * np.eye(2) + 0j), np.eye(2))


# ---------------------------------------------------------------- System: python-control's coercion

#: (name, A, B, C, D) that python-control's StateSpace accepts; System must give the same arrays
COERCION_CASES = [
    ("nested lists", [[1, 2], [3, 4]], [[1], [0]], [[0, 1]], [[0]]),
    ("1-D B of length n is a column, 1-D C a row", [[1, 2], [3, 4]], [1, 0], [0, 1], 0),
    ("1-D B with two inputs (n = 1) is a row", [[-1]], [1, 2], [1], 0),
    ("1-D C with two outputs (n = 1) is a column", [[-1]], [1], [1, 2], 0),
    ("scalars are 1 x 1", -2.0, 1.0, 3.0, 0.5),
    ("1-D D is a row", [[-1]], [[1, 2]], [[1]], [0.5, 0.25]),
    ("scalar 0 D is zeros (MIMO)", np.diag([-1.0, -2.0]), np.eye(2), np.ones((3, 2)), 0),
    ("integer arrays become float", np.array([[-3]]), np.array([[2]]), np.array([[1]]), np.array([[0]])),
]


@pytest.mark.parametrize("name,A,B,C,D", COERCION_CASES, ids=[c[0] for c in COERCION_CASES])
def test_system_coerces_as_python_control(name, A, B, C, D):
    control = pytest.importorskip("control")
    ref = control.StateSpace(A, B, C, D)
    sys_ = System(A, B, C, D)
    for k in "ABCD":
        got, want = getattr(sys_, k), getattr(ref, k)
        assert got.dtype == np.float64 and got.shape == want.shape, (k, got.shape, want.shape)
        assert_allclose(got, want, rtol=0, atol=0)
    assert (sys_.n_states, sys_.n_inputs, sys_.n_outputs) == (ref.nstates, ref.ninputs, ref.noutputs)


def test_system_d_omitted_is_zeros():
    s = System([[-1.0]], [[1.0, 2.0]], [[1.0], [0.0], [3.0]])
    assert s.D.shape == (3, 2) and not s.D.any()
    assert (s.n_states, s.n_inputs, s.n_outputs, s.is_discrete) == (1, 2, 3, False)


#: (name, A, B, C, D, the matrix named): python-control refuses these too (ControlDimension,
#: a ValueError)
SHAPE_ERRORS = [
    ("A not square", [[1, 2]], [[1]], [[1]], 0, "matrix A"),
    ("B with the wrong number of rows", np.eye(2), [[1], [0], [0]], [[1, 0]], 0, "matrix B"),
    ("C with the wrong number of columns", [[-1]], [[1]], [[1, 2, 3], [1, 2, 3]], 0, "matrix C"),
    ("D of the wrong shape", [[-1]], [[1]], [[1]], [[1, 2]], "matrix D"),
    ("a 3-D A", np.zeros((1, 1, 1)), [[1]], [[1]], 0, "matrix A"),
]


@pytest.mark.parametrize("name,A,B,C,D,named", SHAPE_ERRORS, ids=[c[0] for c in SHAPE_ERRORS])
def test_system_refuses_what_python_control_refuses_naming_the_matrix(name, A, B, C, D, named):
    control = pytest.importorskip("control")
    with pytest.raises(ValueError):
        control.StateSpace(A, B, C, D)
    with pytest.raises(ValueError, match=named) as exc:
        System(A, B, C, D)
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("kw,named", [
    ({"C": [[1.0, np.nan]]}, "matrix C has non-finite"),  # python-control accepts NaN and inf: a deliberate difference
    ({"A": [[0.0, 1.0], [np.inf, 0.0]]}, "matrix A has non-finite"),
    ({"B": [[1j], [0.0]]}, "matrix B must be real"),
    ({"D": "abc"}, "matrix D is not a numeric array"),
    ({"A": [[0.0, 1.0], [1.0]]}, "matrix A is not a numeric array"),  # ragged rows
])
def test_system_errors_name_the_matrix(kw, named):
    args = dict(A=np.zeros((2, 2)), B=[[0.0], [1.0]], C=[[1.0, 0.0]], D=None)
    args.update(kw)
    with pytest.raises(ValueError, match=named):
        System(**args)


@pytest.mark.parametrize("dt,stored", [(None, None), (0, None), (0.0, None), (0.01, 0.01), (np.float64(2.0), 2.0),
                                       (1, 1.0), (True, True)])
def test_system_dt(dt, stored):
    s = System([[0.5]], [[1.0]], [[1.0]], dt=dt)
    assert s.dt == stored and s.is_discrete is (stored is not None)
    assert type(s.dt) is type(stored)


@pytest.mark.parametrize("dt", [-0.1, float("nan"), float("inf"), "0.1", False, [0.1]])
def test_system_bad_dt(dt):
    with pytest.raises(ValueError, match="dt must be"):
        System([[0.5]], [[1.0]], [[1.0]], dt=dt)


def test_system_is_immutable_and_owns_its_arrays():
    A = np.array([[-1.0, 0.0], [1.0, -2.0]])
    s = System(A, [1.0, 0.0], [0.0, 1.0])
    A[0, 0] = 5.0  # the caller's array is copied
    assert s.A[0, 0] == -1.0
    with pytest.raises(ValueError, match="read-only"):
        s.A[0, 0] = 3.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.A = A


def test_system_static_gain_as_python_control():
    control = pytest.importorskip("control")
    s = System([], [], [], [[1.0, 2.0]])
    ref = control.StateSpace([], [], [], [[1.0, 2.0]])
    assert (s.A.shape, s.B.shape, s.C.shape, s.D.shape) == (ref.A.shape, ref.B.shape, ref.C.shape, ref.D.shape)
    assert lti.poles(s).size == 0 and lti.zeros(s).size == 0
    assert_allclose(lti.dcgain(s), [[1.0, 2.0]], rtol=0, atol=0)


@pytest.mark.parametrize("dt", [None, 0.05])
def test_system_converts_to_and_from_python_control(dt):
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(11, n=4, p=2, m=3)
    s = System(A, B, C, D, dt=dt)
    c = s.to_control()
    assert isinstance(c, control.StateSpace) and c.dt == (0 if dt is None else dt)
    for k in "ABCD":
        assert_allclose(getattr(c, k), getattr(s, k), rtol=0, atol=0)
    back = System.from_control(c)
    assert back.dt == s.dt
    for k in "ABCD":
        assert_allclose(getattr(back, k), getattr(s, k), rtol=0, atol=0)
    # anything control.ss converts: a transfer function 1 / (s^2 + 3 s + 2)
    g = System.from_control(control.tf([1.0], [1.0, 3.0, 2.0]))
    assert g.n_states == 2 and not g.is_discrete
    assert_allclose(lti.dcgain(g), [[0.5]], rtol=1e-14, atol=0)


def test_core_lti_and_io_systems_do_not_import_control():
    # DESIGN.md's start-up rule: `import control` costs ~2 s per job; only System.from_control /
    # to_control import it
    code = ("import sys; import replicate.core.lti, replicate.io.systems, replicate.core.hybrid; "
            "s = replicate.core.lti.System([[-1.0]], [[1.0]], [[1.0]]); replicate.core.lti.zeros(s); "
            "replicate.core.lti.dcgain(s); replicate.io.systems.system(s); "
            "print('control' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_freqresp_takes_what_system_takes():
    # a 1-D B with two inputs on a one-state system (python-control's rule): two columns
    G = lti.freqresp([[-2.0]], [1.0, 3.0], [1.0], None, [0.0, 1.0])
    assert G.shape == (2, 1, 2)
    assert_allclose(G[:, 0, 1], 3.0 / (1j * np.array([0.0, 1.0]) + 2.0), rtol=1e-15, atol=0)
    with pytest.raises(ValueError, match="matrix B has 3 rows"):
        lti.freqresp(np.eye(2), np.ones((3, 1)), np.ones((1, 2)), None, [1.0])


# ---------------------------------------------------------------- poles, zeros, DC gain


def _same_set(z, ref, rtol):
    """Equal multisets of complex numbers to ``rtol * max(1, |z|)`` (greedy nearest match)."""
    z, ref = np.sort_complex(np.asarray(z)), list(np.sort_complex(np.asarray(ref)))
    assert z.size == len(ref), (z, ref)
    for x in z:
        k = int(np.argmin([abs(x - y) for y in ref]))
        assert abs(x - ref[k]) <= rtol * max(1.0, abs(x)), (x, ref[k])
        ref.pop(k)


def test_poles_are_python_controls():
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(12, n=6, p=2, m=2)
    s = System(A, B, C, D)
    _same_set(lti.poles(s), control.ss(A, B, C, D).poles(), rtol=1e-13)


#: square systems (seed, n, p = m, with D): python-control's StateSpace.zeros() (no Slycot:
#: the Rosenbrock pencil, the same algorithm) within ZEROS_RTOL
SQUARE_ZERO_CASES = [(20, 5, 1, False), (21, 5, 1, True), (22, 6, 2, False), (23, 6, 2, True), (24, 7, 3, False),
                     (25, 7, 3, True)]
ZEROS_RTOL = 1e-10


@pytest.mark.parametrize("seed,n,m,with_d", SQUARE_ZERO_CASES)
def test_zeros_square_match_python_control(seed, n, m, with_d):
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(seed, n=n, p=m, m=m)
    D = D if with_d else 0 * D
    z = lti.zeros(System(A, B, C, D))
    assert z.dtype == complex and z.size == (n if with_d else n - m)  # generic: n - m zeros when D = 0
    _same_set(z, control.ss(A, B, C, D).zeros(), rtol=ZEROS_RTOL)
    if m == 1:  # core.hybrid's SISO ss_zeros is this function (bit for bit)
        from replicate.core.hybrid import ss_zeros

        assert np.array_equal(ss_zeros(A, B, C, D), z)


@pytest.mark.parametrize("with_d", [False, True])
@pytest.mark.parametrize("shape", ["tall", "wide"])
def test_zeros_non_square_match_python_control(shape, with_d):
    """A non-square system made of a square one and an output (tall) or input (wide) that is a
    combination of the others has the square system's zeros: python-control (no Slycot) gives
    those of the square one; without Slycot it refuses non-square systems itself."""
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(30, n=6, p=2, m=2)
    D = D if with_d else 0 * D
    ref = control.ss(A, B, C, D).zeros()
    if shape == "tall":
        C3, D3 = np.vstack([C, 0.3 * C[:1] - 1.7 * C[1:]]), np.vstack([D, 0.3 * D[:1] - 1.7 * D[1:]])
        sys_ = System(A, B, C3, D3)
    else:
        B3, D3 = np.hstack([B, 0.5 * B[:, :1] + 2.0 * B[:, 1:]]), np.hstack([D, 0.5 * D[:, :1] + 2.0 * D[:, 1:]])
        sys_ = System(A, B3, C, D3)
    assert sys_.n_inputs != sys_.n_outputs
    _same_set(lti.zeros(sys_), ref, rtol=1e-8)


def test_zeros_non_square_common_factor_and_generic():
    control = pytest.importorskip("control")
    # g1 = (s + 2) / ((s + 1)(s + 3)), g2 = s (s + 2) / ((s + 4)(s + 5)): [g1; g2] and [g1, g2]
    # (python-control converts MIMO transfer functions only with Slycot: stacked by hand) have
    # the one zero both entries share, s = -2
    g1 = System.from_control(control.tf([1.0, 2.0], [1.0, 4.0, 3.0]))
    g2 = System.from_control(control.tf([1.0, 2.0, 0.0], [1.0, 9.0, 20.0]))
    Z = np.zeros((2, 2))
    A = np.block([[g1.A, Z], [Z, g2.A]])
    tall = System(A, np.vstack([g1.B, g2.B]), np.block([[g1.C, 0 * g2.C], [0 * g1.C, g2.C]]), np.vstack([g1.D, g2.D]))
    wide = System(A, np.block([[g1.B, 0 * g1.B], [0 * g2.B, g2.B]]), np.hstack([g1.C, g2.C]), np.hstack([g1.D, g2.D]))
    for sys_ in (tall, wide):
        _same_set(lti.zeros(sys_), [-2.0], rtol=1e-10)
    # a generic non-square system has no finite zeros
    for p, m in ((3, 2), (2, 3), (3, 1), (1, 3)):
        A, B, C, D = _random_ss(31 + p + 3 * m, n=5, p=p, m=m)
        assert lti.zeros(System(A, B, C, D)).size == 0
        assert lti.zeros(System(A, B, C, 0 * D)).size == 0


def test_zeros_square_with_a_singular_pencil_are_reduced():
    # two equal outputs and two inputs: square, normal rank 1 (the Rosenbrock pencil is
    # singular, python-control without Slycot returns arbitrary numbers); the zeros are those
    # of the single-output system, none for a generic 2-input 1-output one, and s = -2 here
    control = pytest.importorskip("control")
    g1 = System.from_control(control.tf([1.0, 2.0], [1.0, 4.0, 3.0]))
    g2 = System.from_control(control.tf([1.0, 2.0, 0.0], [1.0, 9.0, 20.0]))
    Z = np.zeros((2, 2))
    A = np.block([[g1.A, Z], [Z, g2.A]])
    wide = System(A, np.block([[g1.B, 0 * g1.B], [0 * g2.B, g2.B]]), np.hstack([g1.C, g2.C]), np.hstack([g1.D, g2.D]))
    square = System(A, wide.B, np.vstack([wide.C, wide.C]), np.vstack([wide.D, wide.D]))
    assert square.n_inputs == square.n_outputs == 2
    _same_set(lti.zeros(square), [-2.0], rtol=1e-10)


def test_zeros_non_square_match_slycot():
    """With Slycot, python-control's zeros() is SLICOT's AB08ND for any shape (not in the lock:
    skipped here unless installed; checked once by hand with slycot 0.7.0, max relative
    difference 2e-15)."""
    control = pytest.importorskip("control")
    pytest.importorskip("slycot")
    for seed, (n, p, m) in enumerate([(4, 3, 2), (4, 2, 3), (6, 3, 1), (5, 4, 2), (5, 1, 2)]):
        A, B, C, D = _random_ss(40 + seed, n=n, p=p, m=m)
        Ct = np.vstack([C, C[:1] + C[1:2]])
        Dt = np.vstack([D, D[:1] + D[1:2]])
        _same_set(lti.zeros(System(A, B, Ct, Dt)), control.ss(A, B, Ct, Dt).zeros(), rtol=1e-8)


def _dc_cases():
    A, B, C, D = _random_ss(50, n=5, p=2, m=3)
    integrator_mimo = (np.diag([0.0, -1.0]), np.eye(2), np.eye(2), np.zeros((2, 2)))
    return {
        "stable SISO": ([[-1.0, 2.0], [0.0, -3.0]], [[0.0], [1.0]], [[1.0, 1.0]], [[0.5]], None),
        "stable MIMO with D": (A, B, C, D, None),
        "integrator 1/s": ([[0.0]], [[1.0]], [[1.0]], 0, None),
        "negative integrator -1/s": ([[0.0]], [[1.0]], [[-1.0]], 0, None),
        "double integrator": ([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], 0, None),
        "MIMO with one integrator": integrator_mimo + (None,),
        "discrete stable": ([[0.5, 0.1], [0.0, -0.2]], [[1.0], [1.0]], [[1.0, 2.0]], 0, 0.1),
        "discrete with a pole at z = 1": ([[1.0, 0.1], [0.0, 0.5]], [[0.0], [1.0]], [[1.0, 0.0]], 0, 0.1),
    }


@pytest.mark.parametrize("name", list(_dc_cases()))
def test_dcgain_matches_python_control(name):
    control = pytest.importorskip("control")
    A, B, C, D, dt = _dc_cases()[name]
    s = System(A, B, C, D, dt=dt)
    g = lti.dcgain(s)
    ref = np.reshape(control.dcgain(s.to_control()), (s.n_outputs, s.n_inputs))
    assert g.shape == ref.shape
    assert np.array_equal(np.isinf(g), np.isinf(ref)) and not np.isnan(g).any()
    assert np.all(g[np.isinf(g)] > 0)  # +inf, as python-control (-1/s too)
    fin = np.isfinite(g)
    assert_allclose(g[fin], ref[fin], rtol=1e-12, atol=0)


def test_dcgain_of_a_hidden_integrator_is_inf_where_python_control_gives_nan():
    # 1/(s + 1) with an extra integrator the input does not reach: python-control (without
    # Slycot) finds s = 0 among the zeros and returns NaN; here inf (the documented difference)
    control = pytest.importorskip("control")
    s = System([[0.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]])
    ref = control.dcgain(s.to_control())
    assert np.isnan(ref) or ref == np.inf  # inf with Slycot
    assert lti.dcgain(s)[0, 0] == np.inf
