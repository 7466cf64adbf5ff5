"""Peer suite: python-control's own test cases, run through the project's core and through
python-control, compared with a stated tolerance per case (issue 25, item 3).

The case tables are copied (tables, not test code) from python-control's test files into
``tests/core/peer_cases_<topic>.py``; this module holds one section per topic:

* margins (``peer_cases_margin.py``, from ``control/tests/margin_test.py``):
  :func:`replicate.core.margins.margins_dense` against ``control.stability_margins`` /
  ``control.margin`` / ``control.phase_crossover_frequencies``;
* passivity and sysnorm (``peer_cases_passivity.py``, from ``control/tests/passivity_test.py``
  and ``sysnorm_test.py``): :func:`replicate.core.passivity.ispassive` and ``passivity_index``
  against ``control.passivity`` (with cvxopt, pinned in environment.lock for it),
  :func:`replicate.core.h2.h2_norm` against ``control.system_norm(sys, p=2)``.

Adding a topic: put its tables in ``peer_cases_<topic>.py`` (importing nothing heavy), load
them with :func:`load_cases`, and write a section with one parametrized test per table that
calls :func:`compare` (asserts, and records the row that the table at the end of the module
prints), and list the topic's deliberate differences as ``DIFFERENCES[topic]`` (printed
below the table).

Each row records core's answer, python-control's, the tolerance and the time ratio
``t_core / t_python_control`` (the smallest of :data:`REPEATS` calls each; a measurement,
never asserted). The table is written to the terminal when the module's tests end
(``pytest tests/core/test_peer_python_control.py``); :data:`PEER_ROWS` holds it.
"""
from __future__ import annotations

import importlib.util
import math
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

control = pytest.importorskip("control")

HERE = Path(__file__).resolve().parent
#: calls per side for the time ratio (the smallest time counts)
REPEATS = 3
#: every compared case: {"topic", "case", "core", "peer", "tol", "t_core", "t_peer", "abs_dev", "rel_dev"}
PEER_ROWS: list[dict] = []
#: per topic, {case or quantity: why core deliberately differs from python-control there}
DIFFERENCES: dict[str, dict[str, str]] = {}


def load_cases(topic):
    """The case-table module ``tests/core/peer_cases_<topic>.py`` (loaded by path: the tests
    directory is not a package)."""
    spec = importlib.util.spec_from_file_location(f"peer_cases_{topic}", HERE / f"peer_cases_{topic}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@dataclass(frozen=True)
class Tol:
    """Tolerance of one comparison: ``|core - peer| <= atol + rtol |peer|`` elementwise
    (inf equals inf, nan equals nan), and why it is that."""

    rtol: float
    atol: float
    why: str

    def __str__(self):
        return f"rtol {self.rtol:g}, atol {self.atol:g}"


def timed(fn, repeats=REPEATS):
    """``(fn(), seconds)``: the result of the last call and the smallest wall time of ``repeats``."""
    best, out = math.inf, None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return out, best


def _deviation(c, p):
    """Largest ``|c - p|`` and ``|c - p| / |p|`` over the finite pairs (inf = inf and nan = nan
    count as equal)."""
    both = np.isfinite(c) & np.isfinite(p)
    if not both.any():
        return 0.0, 0.0
    d = np.abs(c[both] - p[both])
    return float(d.max()), float(np.max(d / np.maximum(np.abs(p[both]), np.finfo(float).tiny)))


def compare(topic, case, core: dict, peer: dict, tol: Tol, t_core: float, t_peer: float):
    """Record the row (with the measured deviation), then assert that every quantity of
    ``peer`` is in ``core`` and agrees within ``tol`` (arrays of equal length, elementwise)."""
    assert set(peer) <= set(core), (case, sorted(set(peer) - set(core)))
    pairs = {k: (np.atleast_1d(np.asarray(core[k], dtype=float)), np.atleast_1d(np.asarray(p, dtype=float)))
             for k, p in peer.items()}
    same = all(c.shape == p.shape for c, p in pairs.values())
    devs = [_deviation(c, p) for c, p in pairs.values()] if same else [(math.inf, math.inf)]
    PEER_ROWS.append({"topic": topic, "case": case, "core": core, "peer": peer, "tol": tol, "t_core": t_core,
                      "t_peer": t_peer, "abs_dev": max(d[0] for d in devs), "rel_dev": max(d[1] for d in devs)})
    for k, (c, p) in pairs.items():
        assert c.shape == p.shape, (case, k, c.tolist(), p.tolist())
        assert_allclose(c, p, rtol=tol.rtol, atol=tol.atol, equal_nan=True, err_msg=f"{case}: {k} ({tol.why})")


def _fmt(peer, side):
    """The first four quantities: ``gm 0.01 pm -14.56 ...`` for scalars, ``w180 x5`` for lists of
    more than two (the deviation column covers every quantity)."""
    parts = []
    for k in list(peer)[:4]:
        a = np.atleast_1d(np.asarray(side[k], dtype=float))
        parts.append(f"{k} {a[0]:.5g}" if a.size == 1 and np.ndim(side[k]) == 0 else
                     f"{k} [{' '.join(f'{x:.4g}' for x in a)}]" if a.size <= 2 else f"{k} x{a.size}")
    return " ".join(parts)


def format_table(rows) -> list[str]:
    """One line per case: topic, case, core's answer, python-control's, the largest deviation
    (absolute, relative), the tolerance and the time ratio t_core / t_python_control."""
    head = (f"{'topic':7} {'case':34} {'core':50} {'python-control':50} {'max dev abs/rel':17} "
            f"{'tolerance':22} t_core/t_pc (ms)")
    out = [head, "-" * len(head)]
    for r in rows:
        out.append(f"{r['topic']:7} {r['case']:34} {_fmt(r['peer'], r['core']):50} {_fmt(r['peer'], r['peer']):50} "
                   f"{r['abs_dev']:7.1e}/{r['rel_dev']:7.1e}   {str(r['tol']):22} "
                   f"{r['t_core'] / r['t_peer']:.3g} ({1e3 * r['t_core']:.2g} / {1e3 * r['t_peer']:.2g})")
    return out


@pytest.fixture(scope="module", autouse=True)
def _peer_table(request):
    """Write the peer table to the terminal after the module's last test."""
    yield
    tr = request.config.pluginmanager.get_plugin("terminalreporter")
    capman = request.config.pluginmanager.get_plugin("capturemanager")
    if tr is None or capman is None or not PEER_ROWS:
        return
    with capman.global_and_fixture_disabled():  # past the output capture, to the terminal
        tr.write_line("")
        tr.write_line(f"peer suite: {len(PEER_ROWS)} cases against python-control {control.__version__}")
        for line in format_table(PEER_ROWS):
            tr.write_line(line)
        for topic, diffs in DIFFERENCES.items():
            tr.write_line(f"deliberate differences ({topic}):")
            for k, why in diffs.items():
                tr.write_line(f"  {k}: {why}")


# ==================================================================================== margins
from replicate.core.lti import FrequencyResponse, System  # noqa: E402
from replicate.core.margins import MarginGridWarning, loop_response, margins_dense  # noqa: E402

M = load_cases("margin")
S = control.TransferFunction.s
#: core's grid for the analytic (transfer-function) cases [rad/s]: 2000 points per decade over
#: ten decades, past every pole and zero of the tables' loops (1e-4 .. 100 rad/s)
GRID = np.logspace(-5, 5, 20001)

#: exact systems: both sides solve the same equations to round-off (python-control: np.roots
#: of the crossing polynomials, degree up to 16 for example22; core: bisection of the frequency
#: response on GRID to ~1e-16 relative); measured <= 1.1e-14 relative on every case (the
#: table's deviation column), so 1e-9 leaves five decades for other CPUs and root finders
EXACT = Tol(1e-9, 1e-12, "same loop, both to round-off")
#: same FRD callable on both sides (python-control's spline); brentq (xtol 2e-12) against
#: bisection
FRD_SAME = Tol(1e-8, 1e-10, "same interpolated FRD, brentq against bisection")
#: core on the exact loop, python-control on its spline-interpolated FRD of the same grid:
#: python-control's own tolerance for these cases (test_stability_margins_omega, atol 1.5e-3)
FRD_INTERP = Tol(0.0, 1.5e-3, "python-control interpolates the FRD (its own test's atol)")

#: cases or quantities where core deliberately differs, with the reason; each is checked to
#: still hold by test_margin_differences_hold
DIFFERENCES["margin"] = {
    "stability margin sm, wms": "core computes gain and phase margins only (no distance of the Nyquist "
                                "curve to -1): python-control's third and sixth outputs are not compared",
    "returnall: w = 0 with L(0) = 0": "python-control lists a 'phase crossover' with GM = inf at omega = 0 "
                                      "when L(0) = 0 (typem1, example25a, example25b); core reports no crossing "
                                      "there (|L| = 0 meets no line); the smallest margins agree",
    "PM at arg L = 0": "core wraps 180 + arg L to (-180, 180] (its documented definition): +180 deg where "
                       "python-control's remainder(arg, 360) - 180 gives -180; no table case has it",
    "disk margins": "core has no disk margin (test_siso_disk_margin, test_mimo_disk_margin: not run)",
    "frd_sm_at_ends": "a stability-margin case (sm only): not a core quantity",
    "positive real-axis crossings": "phase_crossover_frequencies lists every real-axis crossing; core's phase "
                                    "crossovers are those on the negative real axis (gain < 0) only",
}


def _poly_loop(num, den):
    """``w -> num(j w) / den(j w)`` (numpy only: the core's input is a callable)."""
    num, den = np.asarray(num, dtype=float), np.asarray(den, dtype=float)

    def L(w):
        s = 1j * np.asarray(w, dtype=float)
        return np.polyval(num, s) / np.polyval(den, s)

    return L


def _tf_loop(G):
    return _poly_loop(G.num[0][0], G.den[0][0])


def _ss_loop(A, B, C, D):
    fr = FrequencyResponse(A, B, C, D)
    return lambda w: fr(w)[:, 0, 0]


def _clipped(frd):
    """The FRD's response held constant outside its frequency range (the data say nothing
    there; python-control's spline would extrapolate)."""
    lo, hi = float(frd.omega[0]), float(frd.omega[-1])
    return lambda w: np.atleast_1d(frd(1j * np.clip(np.asarray(w, dtype=float), lo, hi)))


def _core_single(d):
    """core's (gm, pm, wpc, wgc) in python-control's conventions (gm as a ratio; inf / nan when
    no crossing)."""
    return {"gm": math.inf if d["gm_db"] is None else 10 ** (d["gm_db"] / 20),
            "pm": math.inf if d["pm_deg"] is None else d["pm_deg"],
            "wpc": math.nan if d["gm_freq"] is None else d["gm_freq"],
            "wgc": math.nan if d["pm_freq"] is None else d["pm_freq"]}


def _core_all(d):
    return {"GM": 10 ** (np.asarray(d["gain_margins_db"]) / 20), "PM": d["phase_margins_deg"],
            "w180": d["phase_crossovers"], "wc": d["gain_crossovers"]}


def _peer_single(gm, pm, wpc, wgc):
    return {"gm": float(gm), "pm": float(pm), "wpc": float(wpc), "wgc": float(wgc)}


def _peer_all(out):
    """python-control's returnall (GM, PM, SM, w_180, wc, wstab) without the w = 0 entries with
    GM = inf (DIFFERENCES['margin']['returnall: w = 0 with L(0) = 0'])."""
    GM, PM, _, w180, wc, _ = (np.atleast_1d(np.asarray(x, dtype=float)) for x in out)
    keep = ~((w180 == 0) & np.isinf(GM))
    return {"GM": GM[keep], "PM": PM, "w180": w180[keep], "wc": wc}


def _tsys(entry):
    name, sysfn, args = entry[:3]
    if sysfn == "tf":
        sys = control.TransferFunction(*args)
        return sys, _tf_loop(sys)
    if sysfn == "ss":
        return control.StateSpace(*args), _ss_loop(*args)
    sys = args(S)
    return sys, _tf_loop(sys)


@pytest.mark.parametrize("entry", M.TSYS, ids=[e[0] for e in M.TSYS])
def test_margin_tsys(entry):
    """Fixture ``tsys``: stability_margins(sys) and its returnall, against the exact loop."""
    sys, L = _tsys(entry)
    d, tc = timed(lambda: margins_dense(L, GRID))
    (ref, refall), tp = timed(lambda: (control.stability_margins(sys), control.stability_margins(sys, returnall=True)))
    core = {**_core_single(d), **_core_all(d)}
    peer = {**_peer_single(*np.asarray(ref)[[0, 1, 3, 4]]), **_peer_all(refall)}
    compare("margin", f"tsys/{entry[0]}", core, peer, EXACT, tc, tp)
    # and the table's printed reference at the table's own tolerance (test_margin_sys: 1.5e-3)
    assert_allclose([core[k] for k in ("gm", "pm", "wpc", "wgc")], np.array(entry[3])[[0, 1, 3, 4]], atol=1.5e-3)


@pytest.mark.parametrize("entry", M.TSYS, ids=[e[0] for e in M.TSYS])
def test_margin_tsys_omega(entry):
    """test_stability_margins_omega: python-control on the FRD of the loop on TSYS_OMEGA, core
    on the exact loop on the same grid."""
    sys, L = _tsys(entry)
    w = M.TSYS_OMEGA
    frd = control.FrequencyResponseData(sys, w)
    d, tc = timed(lambda: margins_dense(L, w))
    ref, tp = timed(lambda: control.stability_margins(frd))
    compare("margin", f"tsys_omega/{entry[0]}", _core_single(d), _peer_single(*np.asarray(ref)[[0, 1, 3, 4]]),
            FRD_INTERP, tc, tp)


CONTINUOUS_PHASE_CROSSOVER = [c for c in M.PHASE_CROSSOVER if len(c[0]) == 2]


@pytest.mark.parametrize("entry", CONTINUOUS_PHASE_CROSSOVER, ids=[str(c[0][1]) for c in CONTINUOUS_PHASE_CROSSOVER])
def test_margin_phase_crossover_frequencies(entry):
    """test_phase_crossover_frequencies: the crossings on the negative real axis (gain < 0),
    omega = 0 included, and the gain there."""
    tfargs, omega_ref, gain_ref = entry
    sys = control.TransferFunction(*tfargs)
    L = _tf_loop(sys)
    d, tc = timed(lambda: margins_dense(L, GRID))
    (om, gain), tp = timed(lambda: control.phase_crossover_frequencies(sys))
    neg = np.isfinite(gain) & (gain < 0)
    order = np.argsort(om[neg])
    core = {"w180": d["phase_crossovers"], "gain": -(10 ** (-np.asarray(d["gain_margins_db"]) / 20))}
    compare("margin", f"phase_crossover/{tfargs[1]}", core, {"w180": om[neg][order], "gain": gain[neg][order]},
            EXACT, tc, tp)
    ref = np.asarray(gain_ref) < 0
    assert_allclose(core["w180"], np.asarray(omega_ref)[ref], atol=1.5e-3)
    assert_allclose(core["gain"], np.asarray(gain_ref)[ref], atol=1.5e-3)


def test_margin_mag_phase_omega():
    """test_mag_phase_omega (gh-58): python-control on (mag, phase, omega) of the loop, core on
    the exact loop on the same grid."""
    c = M.MAG_PHASE_OMEGA
    sys = control.TransferFunction(c["num"], c["den"])
    mag, phase, w = sys.frequency_response(c["omega"])
    L = _tf_loop(sys)
    d, tc = timed(lambda: margins_dense(L, w))
    ref, tp = timed(lambda: control.stability_margins((mag, phase * 180 / np.pi, w)))
    compare("margin", "mag_phase_omega", _core_single(d), _peer_single(*np.asarray(ref)[[0, 1, 3, 4]]),
            FRD_INTERP, tc, tp)


def test_margin_frd():
    """test_frd: measured data times C G; both sides on python-control's interpolated FRD."""
    c = M.FRD
    resp = 10 ** (c["gain"] / 20) * np.exp(1j * c["phase"] / (180. / np.pi))
    fresp = control.FrequencyResponseData(resp, c["f"] * 2 * np.pi, smooth=True)
    s = control.TransferFunction([1, 0], [1])
    TFopen = fresp * c["C"](s, c["K"]) * c["G"](s)
    L = _clipped(TFopen)
    d, tc = timed(lambda: margins_dense(L, TFopen.omega))
    ref, tp = timed(lambda: control.stability_margins(TFopen))
    compare("margin", "frd", _core_single(d), _peer_single(*np.asarray(ref)[[0, 1, 3, 4]]), FRD_SAME, tc, tp)
    assert d["pm_deg"] == pytest.approx(c["pm"], abs=c["atol"])


FRD_INDEXING = [c for c in M.FRD_INDEXING if c[3] != "sm"]


@pytest.mark.parametrize("entry", FRD_INDEXING, ids=[c[0] for c in FRD_INDEXING])
def test_margin_frd_indexing(entry):
    """test_frd_indexing (gh-407): crossings on the grid's first and last points."""
    name, w, resp, quantity, ref, wref = entry
    frd = control.FrequencyResponseData(resp(w), w, smooth=True)
    L = _clipped(frd)
    d, tc = timed(lambda: margins_dense(L, w))
    out, tp = timed(lambda: control.stability_margins(frd, returnall=True))
    core, peer = _core_all(d), _peer_all(out)
    compare("margin", name, core, peer, FRD_SAME, tc, tp)
    key, wkey = ("GM", "w180") if quantity == "gm" else ("PM", "wc")
    assert_allclose(core[key], ref, atol=0.01)
    assert_allclose(core[wkey], wref, atol=0.01)


ZMORE = [(c["sysname"], c["K"], c["atol"], c["result"]) for c in M.ZMORE_MARGIN]


def _zmore(name, K):
    G = M.zmore_systems(S)[name] * K
    return G, _tf_loop(G)


@pytest.mark.parametrize("entry", ZMORE, ids=[f"{c[0]}_K{c[1]:g}" for c in ZMORE])
def test_margin_zmore(entry):
    """test_zmore_margin: margin(sys * K), and the table's printed result at its atol."""
    name, K, atol, result = entry
    G, L = _zmore(name, K)
    d, tc = timed(lambda: margins_dense(L, GRID))
    ref, tp = timed(lambda: control.margin(G))
    core = _core_single(d)
    compare("margin", f"zmore/{name}_K{K:g}", core, _peer_single(*ref), EXACT, tc, tp)
    assert_allclose([core[k] for k in ("gm", "pm", "wpc", "wgc")], result, atol=atol)


@pytest.mark.parametrize("entry", M.ZMORE_STABILITY_MARGINS, ids=lambda c: f"{c['sysname']}_K{c['K']:g}")
def test_margin_zmore_returnall(entry):
    """test_zmore_stability_margins: every crossing of example21, omega = 0 included."""
    G, L = _zmore(entry["sysname"], entry["K"])
    d, tc = timed(lambda: margins_dense(L, GRID))
    out, tp = timed(lambda: control.stability_margins(G, returnall=True))
    core = _core_all(d)
    compare("margin", f"zmore_returnall/{entry['sysname']}_K{entry['K']:g}", core, _peer_all(out), EXACT, tc, tp)
    ref = entry["result"]
    for k, i in (("GM", 0), ("PM", 1), ("w180", 3), ("wc", 4)):
        assert_allclose(core[k], ref[i], rtol=entry["rtol"], atol=entry["atol"])


@pytest.mark.parametrize("name", M.ZMORE_UNTESTED)
def test_margin_zmore_untested(name):
    """The tricky systems margin_test.py defines without a reference: every crossing, against
    python-control's live answer (K = 1)."""
    G, L = _zmore(name, 1.0)
    d, tc = timed(lambda: margins_dense(L, GRID))
    out, tp = timed(lambda: control.stability_margins(G, returnall=True))
    compare("margin", f"zmore_untested/{name}", {**_core_single(d), **_core_all(d)},
            {**_peer_single(*control.margin(G)), **_peer_all(out)}, EXACT, tc, tp)


@pytest.mark.parametrize("entry", ZMORE, ids=[f"{c[0]}_K{c[1]:g}" for c in ZMORE])
def test_margin_zmore_state_space(entry):
    """The same loops realized in state space and evaluated by core.lti.FrequencyResponse
    (modal sum, or a solve per frequency for the defective integrators of type2/type3): the
    same margins (not a separate row of the table)."""
    name, K, atol, result = entry
    G = M.zmore_systems(S)[name] * K
    Gs = control.ss(G)
    d = margins_dense(_ss_loop(Gs.A, Gs.B, Gs.C, Gs.D), GRID)
    core = _core_single(d)
    ref = _peer_single(*control.margin(G))
    for k in ref:
        assert_allclose(core[k], ref[k], rtol=1e-7, atol=1e-9, equal_nan=True, err_msg=f"{name}: {k}")


#: margins on the unit circle: python-control finds them from polynomial roots (its tables
#: flag 'poly_is_inaccurate'), core on a dense grid up to pi/dt with bisection; both against
#: the printed reference at the table's rtol, and against each other at that rtol
def _discrete(cnum, cden, dt):
    sysd = control.TransferFunction(cnum, cden).sample(dt)
    G = System.from_control(control.ss(sysd))
    grid = np.logspace(-4, np.log10(np.pi / dt), 20001)
    return sysd, G, grid


@pytest.mark.parametrize("entry", M.DISCRETE, ids=[f"dt{c[2]:g}_{i}" for i, c in enumerate(M.DISCRETE)])
def test_margin_discrete(entry):
    """test_stability_margins_discrete: a continuous loop sampled (zero-order hold) at dt."""
    cnum, cden, dt, ref, rtol, poly_is_inaccurate = entry
    sysd, G, grid = _discrete(cnum, cden, dt)
    d, tc = timed(lambda: margins_dense(loop_response(G), grid, dt=dt))

    def peer():
        with warnings.catch_warnings():  # python-control says it falls back to its 'frd' method
            if poly_is_inaccurate:
                warnings.filterwarnings("ignore", message="stability_margins: Falling back to 'frd'",
                                        category=UserWarning)
            return control.stability_margins(sysd)

    live, tp = timed(peer)
    core = _core_single(d)
    tol = Tol(rtol, 0.0, "the table's rtol (python-control's root finding on the unit circle)")
    for name, val in (("printed", ref), ("live", live)):
        peer = {"gm": float(val[0]), "pm": float(val[1]), "wpc": float(val[3]), "wgc": float(val[4])}
        compare("margin", f"discrete dt={dt:g} vs {name}", core, peer, tol, tc, tp)


def test_margin_phase_crossover_discrete():
    """The dt = 0.1 case of test_phase_crossover_frequencies: the crossover on the unit circle."""
    (num, den, dt), om_ref, gain_ref = next(c for c in M.PHASE_CROSSOVER if len(c[0]) == 3)
    G = System.from_control(control.ss(control.tf(num, den, dt)))
    d, tc = timed(lambda: margins_dense(loop_response(G), np.logspace(-3, np.log10(np.pi / dt), 20001), dt=dt))
    (om, gain), tp = timed(lambda: control.phase_crossover_frequencies(control.tf(num, den, dt)))
    neg = [(w, g) for w, g in zip(om, gain) if g < 0]  # core's phase crossovers: the negative real axis
    core = {"w180": d["phase_crossovers"], "gain": [-10 ** (-g / 20) for g in d["gain_margins_db"]]}
    peer = {"w180": [w for w, _ in neg], "gain": [g for _, g in neg]}
    compare("margin", "phase_crossover dt=0.1", core, peer, Tol(0.0, 1.5e-3, "the test's atol"), tc, tp)
    assert_allclose(core["w180"], [om_ref[0]], atol=1.5e-3)


def test_margin_discrete_grid_checks():
    """A grid above the Nyquist frequency is refused; a grid that stops short of it is probed
    up to pi/dt only (a crossing between the grid's end and pi/dt warns)."""
    cnum, cden, dt = M.DISCRETE[1][:3]
    _, G, _ = _discrete(cnum, cden, dt)
    with pytest.raises(ValueError, match="Nyquist"):
        margins_dense(loop_response(G), np.logspace(-3, np.log10(2 * np.pi / dt), 100), dt=dt)
    full = margins_dense(loop_response(G), np.logspace(-3, np.log10(np.pi / dt), 4001), dt=dt)
    with pytest.warns(MarginGridWarning, match="above the grid's last frequency"):
        short = margins_dense(loop_response(G), np.logspace(-3, np.log10(0.5 * full["gm_freq"]), 2001), dt=dt)
    assert short["gm_db"] is None and full["gm_db"] is not None


def test_margin_differences_hold():
    """The deliberate differences of DIFFERENCES are still differences (a fixed one would be
    listed for nothing)."""
    # returnall at omega = 0 with L(0) = 0: python-control lists it, core does not
    G, L = _zmore("typem1", 2.0)
    GM, _, _, w180, _, _ = control.stability_margins(G, returnall=True)
    assert list(w180) == [0.0] and np.isinf(GM[0])
    assert margins_dense(L, GRID)["phase_crossovers"] == []
    # PM at arg L = 0: |L| = 1 / w crosses 1 at w = 1 on the positive real axis: core +180 deg;
    # python-control's PM = np.remainder(np.angle(L, deg=True), 360.) - 180. gives -180 there
    d = margins_dense(lambda w: 1.0 / np.asarray(w, dtype=float) + 0j, np.logspace(-2, 2, 401))
    assert d["pm_deg"] == 180.0 and np.remainder(np.angle(1.0 + 0j, deg=True), 360.) - 180. == -180.0
    # positive real-axis crossings: 1 / (s + 1) crosses at w = 0 with gain 1; core has none
    om, gain = control.phase_crossover_frequencies(control.tf([1], [1, 1]))
    assert list(om) == [0.0] and gain[0] > 0
    assert margins_dense(_poly_loop([1], [1, 1]), GRID)["phase_crossovers"] == []


def test_margin_case_count():
    """Issue 25 asks for at least 30 cases over margins, passivity and sysnorm; the margin
    tables alone give this many (each a row of the printed table)."""
    n = (2 * len(M.TSYS) + len(CONTINUOUS_PHASE_CROSSOVER) + 1 + 1 + len(FRD_INDEXING) + len(ZMORE)
         + len(M.ZMORE_STABILITY_MARGINS) + len(M.ZMORE_UNTESTED) + len(M.DISCRETE) + 1)
    assert n >= 30, n
    assert M.PYTHON_CONTROL_VERSION == control.__version__  # the tables are of the pinned version


# ========================================================================== passivity, sysnorm
from replicate.core.h2 import UnstableError, h2_norm  # noqa: E402
from replicate.core.passivity import (PASSIVITY_TOL, certify_spr, default_grid, ispassive,  # noqa: E402
                                      passivity_index)

PZ = load_cases("passivity")
#: python-control's passivity functions need cvxopt; environment.lock pins it for this suite,
#: so the peer answer is python-control's own, live (without it: the verdict python-control's
#: test asserts, t_pc nan, and test_cvxopt_is_locked fails)
HAVE_CVXOPT = importlib.util.find_spec("cvxopt") is not None


def test_cvxopt_is_locked():
    """The passivity rows compare with python-control running, not with its asserted verdicts."""
    assert HAVE_CVXOPT, "cvxopt (environment.lock) is not installed: bash workflow/scripts/setup-env.sh"

VERDICT = Tol(0.0, 0.0, "a verdict: 1 passive (or raises), 0 not")
#: python-control's indices come from cvxopt at its default accuracy (relative gap 1e-7), core's
#: from Clarabel at 1e-10; measured <= 1.5e-7 relative (the sampled case's ofp index, where core
#: is within 1e-9 of the unit-circle minimum of Re 1/G and python-control 4e-8 above it)
INDEX = Tol(1e-6, 1e-8, "cvxopt at its default accuracy against Clarabel at 1e-10")
#: the same Gramian formula on both sides (python-control: controllability Gramian by
#: scipy's solve_continuous/discrete_lyapunov; core: observability Gramian); measured <= 4e-16
H2_SAME = Tol(1e-12, 0.0, "the same H2 formula, the other Gramian")
#: sysnorm_test.py's np.allclose (rtol 1e-5, atol 1e-8) against MATLAB's printed value
#: (Gd1: 1.1e-8 relative, MATLAB's sampled system)
H2_MATLAB = Tol(1e-5, 1e-8, "sysnorm_test.py's np.allclose against MATLAB's value")

#: where core deliberately differs from python-control here, with the reason; each is checked
#: to still hold by test_passivity_sysnorm_differences_hold
DIFFERENCES["passive"] = {
    "SPR is not passivity": "certify_spr is the strict SPR certificate of Forbes 2011 (Definitions 1-2): a "
                            "Hurwitz A and D = 0 (D != 0 raises); python-control's ispassive is "
                            "core.passivity.ispassive (poles on the imaginary axis, D != 0). edge_0_B_C_D and "
                            "edge_all_zero are passive and not SPR (A = 0 is not Hurwitz)",
    "discrete time through the Cayley transform": "core solves the discrete-time LMI as the congruent "
                                                  "continuous-time LMI of its Cayley transform (same P); "
                                                  "python-control solves it directly. Same verdicts; the "
                                                  "sampled case's ofp index is within 1e-8 of min Re 1/G on the "
                                                  "unit circle in core (tests/core/test_passivity.py), 1.5e-7 "
                                                  "above it in python-control (cvxopt)",
    "verdict tolerance": "core decides on the LMI's input-feedforward margin, passive when >= -1e-7 (normalized "
                         "G; PASSIVITY_TOL); python-control on cvxopt's status (x not None). A violation of "
                         "1e-6 (the indices' test) is resolved by both",
    "solve_passivity_LMI(sys) without rho and nu": "ControlArgument there; core has no such call "
                                                   "(passivity_index needs kind='ifp' or 'ofp'): not run",
}
DIFFERENCES["sysnorm"] = {
    "unstable": "h2_norm raises UnstableError for an unstable A, or a pole within 1e-8 of the stability "
                "boundary (the paper callers treat an unstable loop as an infeasible design); python-control "
                "returns inf with a warning. h2_norm(..., unstable='inf') returns inf (the rows use it)",
    "feedthrough": "continuous time with D != 0: both inf; python-control also warns, core does not (the value "
                   "is exact, not uncertain)",
    "L-infinity norm": "core has no L-infinity norm (no paper needs one): sysnorm_test.py's eight p='inf' "
                       "values are listed in LINF_NOT_RUN, not run",
}


def _peer_system(recipe, sample):
    """python-control's system of a table recipe, and its (A, B, C, D, dt) for core (dt None in
    continuous time): both sides get the same matrices."""
    kind, args = recipe
    sys = control.ss(*args) if kind == "ss" else control.tf(*args)
    if sample is not None:
        Ts, method = sample
        sys = control.sample_system(sys, Ts, **({} if method is None else {"method": method}))
    s = control.ss(sys)
    return sys, (s.A, s.B, s.C, s.D, s.dt if s.isdtime() else None)


def _pc_passive(sys, expected):
    """python-control's ispassive(sys) and its time, or the table's verdict (and nan) without cvxopt."""
    if not HAVE_CVXOPT:
        return bool(expected), math.nan
    return timed(lambda: bool(control.passivity.ispassive(sys)))


@pytest.mark.parametrize("entry", PZ.ISPASSIVE, ids=[e[0] for e in PZ.ISPASSIVE])
def test_passivity_ispassive(entry):
    """ispassive on every system of passivity_test.py that asserts a verdict."""
    name, recipe, sample, expected = entry
    sys, (A, B, C, D, dt) = _peer_system(recipe, sample)
    cert, tc = timed(lambda: ispassive(A, B, C, D, dt=dt))
    peer, tp = _pc_passive(sys, expected)
    compare("passive", name, {"passive": float(cert.passive)}, {"passive": float(peer)}, VERDICT, tc, tp)
    assert cert.passive is expected  # and the verdict the file asserts


@pytest.mark.parametrize("entry", PZ.INDICES, ids=[e[0] for e in PZ.INDICES])
def test_passivity_indices(entry):
    """test_passivity_indices_ctime / _dtime: the IFP and OFP indices, and the four verdicts the
    file asserts at the index and delta beyond it."""
    name, recipe, sample, delta = entry
    sys, (A, B, C, D, dt) = _peer_system(recipe, sample)

    def verdicts(nu, rho, passive):
        systems = [control.parallel(sys, -nu), control.feedback(sys, rho, sign=1),
                   control.parallel(sys, -nu - delta), control.feedback(sys, rho + delta, sign=1)]
        return [float(passive(control.ss(s))) for s in systems]

    def core():
        nu, rho = passivity_index(A, B, C, D, kind="ifp", dt=dt), passivity_index(A, B, C, D, kind="ofp", dt=dt)
        return {"ifp": nu, "ofp": rho,
                "verdicts": verdicts(nu, rho, lambda s: ispassive(s.A, s.B, s.C, s.D, dt=dt).passive)}

    def peer():
        nu, rho = control.passivity.get_input_ff_index(sys), control.passivity.get_output_fb_index(sys)
        return {"ifp": nu, "ofp": rho, "verdicts": verdicts(nu, rho, control.passivity.ispassive)}

    c, tc = timed(core)
    p, tp = timed(peer) if HAVE_CVXOPT else ({"verdicts": [1.0, 1.0, 0.0, 0.0]}, math.nan)
    compare("passive", name, c, p, INDEX, tc, tp)
    assert c["verdicts"] == [1.0, 1.0, 0.0, 0.0]


def test_passivity_non_square():
    """test_system_dimension: two outputs, one input is refused (ControlDimension there,
    ValueError naming the shapes here)."""
    sys, (A, B, C, D, dt) = _peer_system(PZ.NON_SQUARE, None)

    def raises(fn, exc):
        try:
            fn()
        except exc:
            return 1.0
        return 0.0

    c, tc = timed(lambda: raises(lambda: ispassive(A, B, C, D), ValueError))
    p, tp = (timed(lambda: raises(lambda: control.passivity.ispassive(sys), control.ControlDimension))
             if HAVE_CVXOPT else (1.0, math.nan))  # without cvxopt it raises ModuleNotFoundError first
    compare("passive", "system_dimension", {"raises": c}, {"raises": p}, VERDICT, tc, tp)


def _pc_h2(sys, warning):
    """control.system_norm(sys, p=2, method='scipy'), inside pytest.warns when the table names
    python-control's warning (warnings are errors in the tests)."""
    if warning is None:
        return control.system_norm(sys, p=2, method="scipy")
    with pytest.warns(UserWarning, match=warning):
        return control.system_norm(sys, p=2, method="scipy")


@pytest.mark.parametrize("entry", PZ.H2, ids=[e[0] for e in PZ.H2])
def test_sysnorm_h2(entry):
    """sysnorm_test.py's H2 norms: core's h2_norm (unstable='inf') against system_norm(p=2), and
    against the file's MATLAB value at the file's tolerance."""
    name, recipe, sample, value, warning = entry
    sys, (A, B, C, D, dt) = _peer_system(recipe, sample)
    c, tc = timed(lambda: h2_norm(A, B, C, D, dt=dt, unstable="inf"))
    p, tp = timed(lambda: _pc_h2(sys, warning))
    compare("sysnorm", name, {"h2": c}, {"h2": p}, H2_SAME, tc, tp)
    assert_allclose(c, value, rtol=H2_MATLAB.rtol, atol=H2_MATLAB.atol)


@pytest.mark.parametrize("entry", PZ.H2_FEEDTHROUGH, ids=[e[0] for e in PZ.H2_FEEDTHROUGH])
def test_sysnorm_h2_feedthrough(entry):
    """Issue 25: the H2 norm with D != 0 (inf in continuous time; D contributes in discrete)."""
    name, recipe, sample, warning = entry
    sys, (A, B, C, D, dt) = _peer_system(recipe, sample)
    c, tc = timed(lambda: h2_norm(A, B, C, D, dt=dt))
    p, tp = timed(lambda: _pc_h2(sys, warning))
    compare("sysnorm", name, {"h2": c}, {"h2": p}, H2_SAME, tc, tp)
    assert math.isinf(c) is (dt is None)


def test_passivity_sysnorm_differences_hold():
    """The deliberate differences of DIFFERENCES['passive'] and DIFFERENCES['sysnorm'] are still
    differences."""
    grid = default_grid(1e-3, 1e3, 20)
    cases = {e[0]: e for e in PZ.ISPASSIVE}
    # SPR is not passivity: passive, and not SPR (A = 0 is not Hurwitz); D != 0 is refused
    for name in ("edge_0_B_C_D", "edge_all_zero"):
        _, (A, B, C, D, _) = _peer_system(cases[name][1], None)
        assert ispassive(A, B, C, D).passive
        if np.any(D != 0):
            with pytest.raises(ValueError, match="strictly proper"):
                certify_spr(A, B, C, grid, D=D)
        else:
            assert not certify_spr(A, B, C, grid, D=D).spr
    # discrete time through the Cayley transform; the verdict's tolerance
    _, (A, B, C, D, dt) = _peer_system(cases["dtime_bilinear"][1], cases["dtime_bilinear"][2])
    assert ispassive(A, B, C, D, dt=dt).method.startswith("discrete-time LMI, solved as the congruent")
    assert PASSIVITY_TOL == 1e-7
    # unstable: core raises by default, python-control returns inf (with its warning)
    h2 = {e[0]: e for e in PZ.H2}
    for name in ("G2_unstable", "Gd2_unstable", "G3_imag_poles", "Gd3_unit_circle"):
        sys, (A, B, C, D, dt) = _peer_system(h2[name][1], h2[name][2])
        with pytest.raises(UnstableError):
            h2_norm(A, B, C, D, dt=dt)
        assert math.isinf(_pc_h2(sys, h2[name][4]))
    # feedthrough: python-control warns, core returns inf without a warning (warnings are errors)
    fd = PZ.H2_FEEDTHROUGH[0]
    _, (A, B, C, D, dt) = _peer_system(fd[1], fd[2])
    assert h2_norm(A, B, C, D, dt=dt) == math.inf
    # the L-infinity values are of the H2 table's systems
    assert [c[0] for c in PZ.LINF_NOT_RUN] == [c[0] for c in PZ.H2]


def test_passivity_sysnorm_case_count():
    """Issue 25 wants at least 30 cases over margins, passivity and sysnorm; these two tables
    give this many rows of the printed table."""
    n = len(PZ.ISPASSIVE) + len(PZ.INDICES) + 1 + len(PZ.H2) + len(PZ.H2_FEEDTHROUGH)
    assert n >= 12, n
    assert PZ.PYTHON_CONTROL_VERSION == control.__version__  # the tables are of the pinned version
