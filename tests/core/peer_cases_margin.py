"""Case tables of python-control's own margin tests, for the peer suite
(tests/core/test_peer_python_control.py).

Copied from ``control/tests/margin_test.py`` of python-control 0.10.2 (the version
environment.lock pins; ``.venv/lib/python3.11/site-packages/control/tests/margin_test.py``):
the tables only (fixture parameters and ``parametrize`` lists), values and tolerances as
printed there, not its test code. Systems given there as expressions in ``s`` are functions
of ``s`` here, so that this module imports nothing (the runner passes
``control.TransferFunction.s``); ``sysfn`` names the constructor (``"tf"``, ``"ss"``) where the
file calls one.

Reference tuples are python-control's order: ``stability_margins`` gives
``(gm, pm, sm, wpc, wgc, wms)`` (gain margin as a ratio [-], phase margin [deg], stability
margin [-], then the three frequencies [rad/s]) and ``margin`` gives ``(gm, pm, wpc, wgc)``.
"""
from numpy import inf, nan

import numpy as np

#: python-control version the tables were copied from
PYTHON_CONTROL_VERSION = "0.10.2"

#: fixture ``tsys``: (name given here, sysfn, args, stability_margins(sys),
#: stability_margins(sys, returnall=True)); test_stability_margins compares at atol 1.5e-2,
#: test_stability_margins_omega / _3input / test_margin_sys / test_margin_3input at 1.5e-3
TSYS = [
    ("tf_s+2", "tf", ([1, 2], [1, 2, 3]),
     (inf, inf, inf, nan, nan, nan),
     ([], [], [], [], [], [])),
    ("tf_third_order", "tf", ([1], [1, 2, 3, 4]),
     (2., inf, 0.4170, 1.7321, nan, 1.6620),
     ([2.], [], [1.2500, 0.4170], [1.7321], [], [0.1690, 1.6620])),
    ("ss_unstable", "ss", ([[1., 4.],
                            [3., 2.]],
                           [[1.], [-4.]],
                           [[1., 0.]],
                           [[0.]]),
     (inf, 147.0743, inf, nan, 2.5483, nan),
     ([], [147.0743], [], [], [2.5483], [])),
    ("resonant", None, lambda s: ((8.75 * (4 * s**2 + 0.4 * s + 1))
                                  / ((100 * s + 1) * (s**2 + 0.22 * s + 1))
                                  / (s**2 / 10.**2 + 2 * 0.04 * s / 10. + 1)),
     (2.2716, 97.5941, 0.5591, 10.0053, 0.0850, 9.9918),
     ([2.2716], [97.5941, -157.7844, 134.7359], [1.0381, 0.5591],
      [10.0053], [0.0850, 0.9373, 1.0919], [0.4064, 9.9918])),
    ("first_order", None, lambda s: (1 / (1 + s)),  # no gain/phase crossovers
     (inf, inf, inf, nan, nan, nan),
     ([], [], [], [], [], [])),
    ("lead", None, lambda s: (3 * (10 + s) / (2 + s)),  # no gain/phase crossovers
     (inf, inf, inf, nan, nan, nan),
     ([], [], [], [], [], [])),
    ("nonminimum_phase", None, lambda s: 0.01 * (10 - s) / (2 + s) / (1 + s),  # no phase crossovers
     (300.0, inf, 0.9917, 5.6569, nan, 2.3171),
     ([300.0], [], [0.9917], [5.6569], [], 2.3171)),
]
#: frequency grid of test_stability_margins_omega / _3input / test_margin_3input [rad/s]
TSYS_OMEGA = np.logspace(-2, 2, 2000)

#: test_phase_crossover_frequencies: (tfargs, omega_ref, gain_ref), atol 1.5e-3; tfargs with a
#: third element is a discrete-time system (dt)
PHASE_CROSSOVER = [
    (([1], [1, 2, 3, 4]), [1.7325, 0.], [-0.5, 0.25]),
    (([1], [1, 1]), [0.], [1.]),
    (([2], [1, 3, 3, 1]), [1.732, 0.], [-0.25, 2.]),
    ((np.array([3, 11, 3]) * 1e-4, [1., -2.7145, 2.4562, -0.7408], .1),
     [1.6235, 0.], [-0.28598, 1.88889]),
    (([200.0], [1.0, 21.0, 20.0, 0.0]),
     [4.47213595, 0], [-0.47619048, inf]),
]

#: test_mag_phase_omega (gh-58): stability_margins(sys) against the (mag, phase, omega) input
MAG_PHASE_OMEGA = {"num": 15, "den": [1, 6, 11, 6], "omega": np.logspace(-2, 2, 1000), "atol": 1.5e-3}

#: test_frd: a measured frequency response (f [Hz], gain [dB], phase [deg]) times
#: C = K (1 + 1.9 s), G = 1 / s^2; pm 44.55 deg at atol .01
FRD = {
    "f": np.array([0.005, 0.010, 0.020, 0.030, 0.040,
                   0.050, 0.060, 0.070, 0.080, 0.090,
                   0.100, 0.200, 0.300, 0.400, 0.500,
                   0.750, 1.000, 1.250, 1.500, 1.750,
                   2.000, 2.250, 2.500, 2.750, 3.000,
                   3.250, 3.500, 3.750, 4.000, 4.250,
                   4.500, 4.750, 5.000, 6.000, 7.000,
                   8.000, 9.000, 10.000]),
    "gain": np.array([0.0, 0.0, 0.0, 0.0, 0.0,
                      0.0, 0.0, 0.0, 0.0, 0.0,
                      0.0, 0.1, 0.2, 0.3, 0.5,
                      0.5, -0.4, -2.3, -4.8, -7.3,
                      -9.6, -11.7, -13.6, -15.3, -16.9,
                      -18.3, -19.6, -20.8, -22.0, -23.1,
                      -24.1, -25.0, -25.9, -29.1, -31.9,
                      -34.2, -36.2, -38.1]),
    "phase": np.array([0, -1, -2, -3, -4,
                       -5, -6, -7, -8, -9,
                       -10, -19, -29, -40, -51,
                       -81, -114, -144, -168, -187,
                       -202, -214, -224, -233, -240,
                       -247, -253, -259, -264, -269,
                       -273, -277, -280, -292, -301,
                       -307, -313, -317]),
    "K": 1.,
    "C": lambda s, K: K * (1 + 1.9 * s),
    "G": lambda s: 1. / (s**2),
    "pm": 44.55, "atol": .01,
}

#: test_frd_indexing (gh-407): FRD data whose crossings fall on the grid's first and last
#: points; (name, omega, response(omega), quantity, reference values, reference
#: frequencies), atol 0.01
FRD_INDEXING = [
    # p crosses -180 at w[0]=1. and w[-1]=2.
    ("frd_gm_at_ends", np.linspace(.99, 2.01, 11),
     lambda w: 0.6 * np.exp(1J * np.pi / 180 * (-180 * (2 * w - 1))), "gm", [1 / 0.6, 1 / 0.6], [1., 2.]),
    # m crosses 1 at w[0]=1. and w[-1]=2.
    ("frd_pm_at_ends", np.linspace(.99, 2.01, 11),
     lambda w: (-(2 * w - 3)**4 + 2) * np.exp(1J * np.pi / 180 * -90.), "pm", [90., 90.], [1., 2.]),
    # minimum abs(d+1)=1-m at w[1]=1. and w[-2]=2., in nyquist plot
    ("frd_sm_at_ends", np.arange(.9, 2.1, 0.1),
     lambda w: 0.6 * np.exp(1J * np.pi / 180 * (-180 * (2 * w - 1))), "sm", [1 - 0.6, 1 - 0.6], [1., 2.]),
]


def zmore_systems(s):
    """Fixture ``tsys_zmoresystems``: "A cornucopia of tricky systems for phase / gain margin";
    ``example*`` from Y. Bavafi-Toosi, "A note on the Gain and Phase Margin Concepts",
    Journal of Control and Systems Engineering 3(1), 2015, 51-59."""
    systems = {
        'typem1': s/(s+1),
        'type0': 1/(s+1)**3,
        'type1': (s + 0.1)/s/(s+1),
        'type2': (s + 0.1)/s**2/(s+1),
        'type3': (s + 0.1)*(s+0.1)/s**3/(s+1),
        'example21': 0.002*(s+0.02)*(s+0.05)*(s+5)*(s+10) / (
                    (s-0.0005)*(s+0.0001)*(s+0.01)*(s+0.2)*(s+1)*(s+100)**2),
        'example23': ((s+0.1)**2 + 1)*(s-0.1)/(((s+0.1)**2+4)*(s+1)),
        'example25a': s/(s**2+2*s+2)**4,
        'example26a': ((s-0.1)**2 + 1)/((s + 0.1)*((s-0.2)**2 + 4)),
        'example26b': ((s-0.1)**2 + 1)/((s - 0.3)*((s-0.2)**2 + 4))
    }
    systems['example24'] = systems['example21'] * 20000
    systems['example25b'] = systems['example25a'] * 100
    systems['example22'] = systems['example21'] * (s**2 - 2*s + 401)
    return systems


#: test_zmore_margin: margin(sys * K) = (gm, pm, wpc, wgc)
ZMORE_MARGIN = [
    dict(sysname='typem1', K=2.0, atol=1.5e-3,
         result=(float('Inf'), -120.0007, float('NaN'), 0.5774)),
    dict(sysname='type0', K=0.8, atol=1.5e-3,
         result=(10.0014, float('inf'), 1.7322, float('nan'))),
    dict(sysname='type0', K=2.0, atol=1e-2,
         result=(4.000, 67.6058, 1.7322, 0.7663)),
    dict(sysname='type1', K=1.0, atol=1e-4,
         result=(float('Inf'), 144.9032, float('NaN'), 0.3162)),
    dict(sysname='type2', K=1.0, atol=1e-4,
         result=(float('Inf'), 44.4594, float('NaN'), 0.7907)),
    dict(sysname='type3', K=1.0, atol=1.5e-3,
         result=(0.0626, 37.1748, 0.1119, 0.7951)),
    dict(sysname='example21', K=1.0, atol=1e-2,
         result=(0.0100, -14.5640, 0, 0.0022)),
    dict(sysname='example21', K=1000.0, atol=1e-2,
         result=(0.1793, 22.5215, 0.0243, 0.0630)),
    dict(sysname='example21', K=5000.0, atol=1.5e-3,
         result=(4.5596, 21.2101, 0.4385, 0.1868)),
]

#: test_zmore_stability_margins: stability_margins(sys * K, returnall=True)
ZMORE_STABILITY_MARGINS = [
    dict(sysname='example21', K=1.0, rtol=1e-3, atol=1e-3,
         result=([0.01, 179.2931, 2.2798e+4, 1.5946e+07, 7.2477e+08],
                 [-14.5640],
                 [0.2496],
                 [0, 0.0243, 0.4385, 6.8640, 84.9323],
                 [0.0022],
                 [0.0022])),
]

#: systems of ``zmore_systems`` that margin_test.py defines but tests with no reference
#: ("TODO: still have to convert more to tests"): the peer suite compares them with
#: python-control's live answer at K = 1
ZMORE_UNTESTED = ['example22', 'example23', 'example24', 'example25a', 'example25b', 'example26a', 'example26b']

#: test_stability_margins_discrete: (cnum, cden, dt, ref, rtol, poly_is_inaccurate), the
#: continuous transfer function sampled at dt; ref = stability_margins(...)
DISCRETE = [
    ([2], [1, 3, 2, 0], 1e-2,  # gh-465
     [2.955761, 32.398492, 0.429535, 1.403725, 0.749367, 0.923898],
     1e-5, True),
    ([2], [1, 3, 3, 1], .1,  # 2/(s+1)**3
     [3.4927, 65.4212, 0.5763, 1.6283, 0.76625, 1.2019],
     1e-4, True),
    ([1.1 * 4 * np.pi**2], [1, 2 * 0.2 * 2 * np.pi, 4 * np.pi**2], .05,  # gh-523 a
     [2.3842, 18.161, 0.26953, 11.712, 8.7478, 9.1504],
     1e-4, False),
    ([5e4], [1., 101., 10101., 10100., 10000.], 1e-3,  # gh-523 b
     [18.8766, 26.3564, 0.406841, 9.76358, 2.32933, 2.55986],
     1e-5, True),
]

#: test_siso_disk_margin: L = tf(25, [1, 10, 10, 10]) on logspace(-1, 2, 1001), skew 0:
#: DM 0.46, DGM 4.05 dB, DPM 25.8 deg at atol 0.1
DISK_SISO = {"num": 25, "den": [1, 10, 10, 10], "omega": np.logspace(-1, 2, 1001), "DM": 0.46, "DGM": 4.05,
             "DPM": 25.8, "atol": 0.1}
