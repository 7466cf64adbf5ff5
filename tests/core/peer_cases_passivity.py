"""Case tables of python-control's own passivity and system-norm tests, for the peer suite
(tests/core/test_peer_python_control.py, sections "passivity" and "sysnorm").

Copied from ``control/tests/passivity_test.py`` and ``control/tests/sysnorm_test.py`` of
python-control 0.10.2 (the version environment.lock pins;
``.venv/lib/python3.11/site-packages/control/tests/``): the tables only (the systems, the
expected answers and the reference values as printed there), not their test code. Systems are
recipes so that this module imports nothing but numpy: ``("ss", (A, B, C, D))`` or
``("tf", (num, den))``, with ``sample`` = ``(Ts, method)`` when the file calls
``sample_system(sys, Ts, method=...)`` (``None`` method: python-control's default, 'zoh'). The
runner builds each system with python-control and gives both sides the same matrices.
"""
import numpy as np

#: python-control version the tables were copied from
PYTHON_CONTROL_VERSION = "0.10.2"

# ------------------------------------------------------------------------ passivity_test.py
_A = np.array([[0, 1], [-2, -2]])
_B = np.array([[0], [1]])
_C = np.array([[-1, 2]])
_D = np.array([[1.5]])

# module-level matrices of test_ispassive_edge_cases
A_d = np.array([[-2, 0], [0, 0]])
A = np.array([[-3, 0], [0, -2]])
B = np.array([[0], [1]])
C = np.array([[-1, 2]])
D = np.array([[1.5]])

#: (case, system recipe, sample, expected ispassive(sys)); every test of passivity_test.py that
#: asserts a verdict of ispassive on a system given by data
ISPASSIVE = [
    # test_ispassive_ctime: "happy path is passive", then D = -D "happy path not passive"
    ("ctime", ("ss", (_A, _B, _C, _D)), None, True),
    ("ctime_minus_D", ("ss", (_A, _B, _C, -_D)), None, False),
    # test_ispassive_dtime: sample_system(sys, 1, method='bilinear')
    ("dtime_bilinear", ("ss", (_A, _B, _C, _D)), (1, "bilinear"), True),
    # test_ispassive_edge_cases: parametrize "system_matrices, expected"
    ("edge_A_B_C_0", ("ss", (A, B, C, D * 0)), None, True),
    ("edge_Ad_B_C_D", ("ss", (A_d, B, C, D)), None, True),
    ("edge_A_0_0_D", ("ss", (A, B * 0, C * 0, D)), None, True),
    ("edge_0_B_C_D", ("ss", (A * 0, B, C, D)), None, True),
    ("edge_all_zero", ("ss", (A * 0, B * 0, C * 0, D * 0)), None, True),
    # test_transfer_function
    ("tf_stable", ("tf", ([1], [1, 2])), None, True),
    ("tf_unstable", ("tf", ([1], [1, -2])), None, False),
]
#: test_oo_style repeats ("ss", (_A, _B, _C, _D)) -> True and tf([1], [1, 2]) -> True through
#: sys.ispassive(): the same systems as "ctime" and "tf_stable", not separate cases
OO_STYLE_DUPLICATES = ("ctime", "tf_stable")

#: test_passivity_indices_ctime / _dtime: (case, system, sample, delta). The file computes
#: ``iff = get_input_ff_index(sys)``, ``ofb = get_output_fb_index(sys)`` and asserts
#: ``parallel(sys, -iff)`` and ``feedback(sys, ofb, sign=1)`` passive and
#: ``parallel(sys, -iff - delta)``, ``feedback(sys, ofb + delta, sign=1)`` not passive
INDICES = [
    ("indices_ctime", ("tf", ([1, 1, 5, 0.1], [1, 2, 3, 4])), None, 1e-6),
    ("indices_dtime", ("tf", ([1, 1, 5, 0.1], [1, 2, 3, 4])), (0.1, None), 1e-2),
]

#: test_system_dimension: two outputs, one input: ControlDimension
NON_SQUARE = ("ss", (_A, _B, np.array([[-1, 2], [0, 1]]), np.array([[1.5], [1]])))

#: test_rho_and_nu_are_none: solve_passivity_LMI(sys) with neither index given raises
#: ControlArgument; core has no such call (passivity_index takes kind="ifp" or "ofp"): listed,
#: not run
RHO_AND_NU_NONE = ("ss", (np.array([[0]]), np.array([[0]]), np.array([[0]]), np.array([[0]])))

# -------------------------------------------------------------------------- sysnorm_test.py
_A4 = np.array([[-1.017041847539126, -0.224182952826418, 0.042538079149249],
                [-0.310374015319095, -0.516461581407780, -0.119195790221750],
                [-1.452723568727942, 1.7995860837102088, -1.491935830615152]])
_B4 = np.array([[0.312858596637428, -0.164879019209038],
                [-0.864879917324456, 0.627707287528727],
                [-0.030051296196269, 1.093265669039484]])
_C4 = np.array([[1.109273297614398, 0.077359091130425, -1.113500741486764],
                [-0.863652821988714, -1.214117043615409, -0.006849328103348]])
_D4 = np.zeros((2, 2))

#: (case, system, sample, norm(sys, p=2) as the file asserts it (MATLAB's value, or inf),
#: the warning python-control gives (pytest.warns match) or None); np.allclose's default
#: tolerances there (rtol 1e-5, atol 1e-8) for the finite values
H2 = [
    # test_norm_1st_order_stable_system: G1 = 1/(s+1), Gd1 = sample_system(G1, 0.1)
    ("G1", ("tf", ([1], [1, 1])), None, 0.707106781186547, None),
    ("Gd1", ("tf", ([1], [1, 1])), (0.1, None), 0.223513699524858, None),
    # test_norm_1st_order_unstable_system: G2 = 1/(1-s)
    ("G2_unstable", ("tf", ([1], [-1, 1])), None, np.inf, "System is unstable!"),
    ("Gd2_unstable", ("tf", ([1], [-1, 1])), (0.1, None), np.inf, "System is unstable!"),
    # test_norm_2nd_order_system_imag_poles: G3 = 1/(s^2+1)
    ("G3_imag_poles", ("tf", ([1], [1, 0, 1])), None, np.inf, "Poles close to, or on, the imaginary axis."),
    ("Gd3_unit_circle", ("tf", ([1], [1, 0, 1])), (0.1, None), np.inf,
     "Poles close to, or on, the complex unit circle."),
    # test_norm_3rd_order_mimo_system: G4 "Random system generated in MATLAB"
    ("G4_mimo", ("ss", (_A4, _B4, _C4, _D4)), None, 2.237461821810309, None),
    ("Gd4_mimo", ("ss", (_A4, _B4, _C4, _D4)), (0.1, None), 0.707434962289554, None),
]

#: the same file's L-infinity norms (norm(sys, p='inf')): core has no L-infinity norm (no paper
#: needs one), so these are listed, not run: (case, value as asserted)
LINF_NOT_RUN = [("G1", 1.0), ("Gd1", 1.0), ("G2_unstable", 1.0), ("Gd2_unstable", 1.0),
                ("G3_imag_poles", np.inf), ("Gd3_unit_circle", np.inf), ("G4_mimo", 4.276759162964244),
                ("Gd4_mimo", 4.276759162964228)]

#: not in sysnorm_test.py: issue 25's finding (core's h2_norm ignored D), the H2 norm with a
#: feedthrough, against python-control's live answer (continuous: inf with the warning
#: "System has a direct feedthrough term!"; discrete: D contributes, sqrt(tr(C P C^T + D D^T)))
H2_FEEDTHROUGH = [
    ("G1_plus_D", ("ss", (np.array([[-1.0]]), np.array([[1.0]]), np.array([[1.0]]), np.array([[0.5]]))), None,
     "System has a direct feedthrough term!"),
    ("Gd1_plus_D", ("ss", (np.array([[-1.0]]), np.array([[1.0]]), np.array([[1.0]]), np.array([[0.5]]))),
     (0.1, None), None),
    ("G4_mimo_plus_D", ("ss", (_A4, _B4, _C4, np.array([[0.0, 0.3], [0.0, 0.0]]))), (0.1, None), None),
]
