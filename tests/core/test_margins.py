"""replicate.core.margins: the phase-margin definition on both sides of the real axis,
crossings at omega = 0 and on the grid's ends, and MarginGridWarning for crossings outside
the grid (python-control's own cases: tests/core/test_peer_python_control.py)."""
import numpy as np
import pytest

from replicate.core.lti import FrequencyResponse
from replicate.core.margins import (DC_ZERO_REL, MarginGridWarning, gain_crossovers, margins_dense,
                                    phase_crossovers)


def _tf(num, den):
    num, den = np.asarray(num, float), np.asarray(den, float)

    def L(w):
        s = 1j * np.asarray(w, dtype=float)
        return np.polyval(num, s) / np.polyval(den, s)

    return L


GRID = np.logspace(-5, 5, 20001)


def test_margins_match_python_control():
    control = pytest.importorskip("control")
    num, den = [4.0], [1.0, 3.0, 2.0, 0.0]  # 4 / (s (s + 1) (s + 2))
    G = control.tf(num, den)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(G)

    def L(w):
        s = 1j * np.asarray(w)
        return 4.0 / (s * (s + 1) * (s + 2))

    m = margins_dense(L, np.logspace(-2, 2, 4001))
    assert m["gm_db"] == pytest.approx(20 * np.log10(gm), abs=1e-6)
    assert m["gm_freq"] == pytest.approx(wpc, rel=1e-6)
    assert m["pm_deg"] == pytest.approx(pm, abs=1e-6)
    assert m["pm_freq"] == pytest.approx(wgc, rel=1e-6)
    assert m["outside_grid"] == []


def test_no_crossing_is_infinite_margin():
    m = margins_dense(lambda w: 0.5 / (1j * np.asarray(w) + 1.0), np.logspace(-2, 2, 401))
    assert m["gm_db"] is None and m["pm_deg"] is None


def test_positive_phase_at_gain_crossover_is_negative_margin():
    """python-control's typem1 with K = 2: L = 2 s / (s + 1) crosses |L| = 1 at 1/sqrt(3) with
    arg L = +60 deg, so PM = 180 + 60 - 360 = -120 deg (was +120: 180 - |arg L|)."""
    m = margins_dense(_tf([2.0, 0.0], [1.0, 1.0]), GRID)
    assert m["pm_deg"] == pytest.approx(-120.0, abs=1e-9)
    assert m["pm_freq"] == pytest.approx(1 / np.sqrt(3), rel=1e-12)
    assert m["phase_crossovers"] == [] and m["gm_db"] is None  # L(0) = 0: no crossing at 0


@pytest.mark.parametrize("arg_deg, pm_deg", [(-170.0, 10.0), (-90.0, 90.0), (-10.0, 170.0), (0.0, 180.0),
                                             (10.0, -170.0), (90.0, -90.0), (179.0, -1.0), (-179.0, 1.0)])
def test_phase_margin_is_180_plus_arg_wrapped(arg_deg, pm_deg):
    """PM = 180 + arg L wrapped to (-180, 180] on both half-planes: a constant phase ``arg_deg``
    with |L| = 1 / w, crossing |L| = 1 at w = 1 (a grid point: exact)."""
    rot = np.exp(1j * np.radians(arg_deg))
    m = margins_dense(lambda w: rot / np.asarray(w, dtype=float), np.logspace(-2, 2, 401))
    assert m["gain_crossovers"] == [pytest.approx(1.0, rel=1e-14)]
    assert m["pm_deg"] == pytest.approx(pm_deg, abs=1e-9)


def test_crossing_at_omega_zero():
    """python-control's example21 with K = 1: L(0) = -100 is a phase crossover at omega = 0
    with GM 0.01 (-40 dB), the smallest |GM|; the grid never reaches 0."""
    control = pytest.importorskip("control")
    s = control.TransferFunction.s
    G = 0.002 * (s + 0.02) * (s + 0.05) * (s + 5) * (s + 10) / (
        (s - 0.0005) * (s + 0.0001) * (s + 0.01) * (s + 0.2) * (s + 1) * (s + 100) ** 2)
    L = _tf(G.num[0][0], G.den[0][0])
    m = margins_dense(L, GRID)
    assert m["phase_crossovers"][0] == 0.0 and m["gm_freq"] == 0.0
    assert m["gm_db"] == pytest.approx(-40.0, abs=1e-9)
    assert m["pm_deg"] == pytest.approx(-14.5640, abs=1e-4)
    # the same with 0 in the grid: one crossing at 0, not two
    m0 = margins_dense(L, np.concatenate([[0.0], GRID]))
    assert m0["phase_crossovers"] == m["phase_crossovers"] and m0["gain_margins_db"] == m["gain_margins_db"]


def test_negative_dc_gain_first_order():
    """L = -2 / (s + 1): on the negative real axis at omega = 0 only (GM -6.02 dB there);
    |L| = 1 at sqrt(3) with arg L = 180 - 60 deg, so PM = -60 deg."""
    m = margins_dense(_tf([-2.0], [1.0, 1.0]), GRID)
    assert m["phase_crossovers"] == [0.0]
    assert m["gm_db"] == pytest.approx(-20 * np.log10(2.0), abs=1e-12)
    assert m["pm_freq"] == pytest.approx(np.sqrt(3), rel=1e-12)
    assert m["pm_deg"] == pytest.approx(-60.0, abs=1e-9)


@pytest.mark.parametrize("path", ["poly", "auto"])
@pytest.mark.parametrize("order, pm", [(1, 144.9032), (2, 44.4593)])
def test_pole_at_omega_zero_is_no_crossing(path, order, pm):
    """python-control's type1, (s + 0.1) / (s (s + 1)), and type2, (s + 0.1) / (s^2 (s + 1)):
    type2's L -> -inf along the negative real axis as omega -> 0, which python-control does not
    count (GM inf; MATLAB gives 0) and neither does core. L(0) is inf or nan (polynomial, modal
    sum of type1) or a singular solve (type2's defective A): no warning, no error."""
    if path == "poly":
        L = _tf([1.0, 0.1], np.polymul([1.0, 1.0], [1.0] + [0.0] * order))
    else:
        # 1/(s+1) -> 1/s (-> 1/s), y = (s + 0.1) / (s^order (s + 1)) u
        A = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])[:order + 1, :order + 1]
        B = np.eye(order + 1)[0]
        C = np.array([1.0, 0.1]) if order == 1 else np.array([0.0, 1.0, 0.1])
        fr = FrequencyResponse(A, B, C, None)
        assert fr.method == ("eig" if order == 1 else "solve")
        L = lambda w: fr(w)[:, 0, 0]  # noqa: E731
    for grid in (GRID, np.concatenate([[0.0], GRID])):
        m = margins_dense(L, grid)
        assert m["gm_db"] is None and m["phase_crossovers"] == []
        assert m["pm_deg"] == pytest.approx(pm, abs=1e-4)


@pytest.mark.parametrize("dc", [1e-14 * (1 - 1j), -1e-14, 1e-14])
def test_round_off_zero_at_omega_zero_is_no_crossing(dc):
    """A loop with a zero at DC (Forbes 2012's rate loops: L(0) ~ 1e-13 of round-off) has no
    phase crossover at 0, even when the round-off is real and negative (DC_ZERO_REL)."""
    base = _tf([2.0, 0.0], [1.0, 1.0])
    m = margins_dense(lambda w: base(w) + dc, GRID)
    assert abs(dc) <= DC_ZERO_REL * 2.0
    assert m["phase_crossovers"] == [] and m["gm_db"] is None


def test_crossings_on_the_grid_ends():
    """Crossings exactly on the first and last grid points count once each (python-control's
    test_frd_indexing: 'evaluate at the first or last frequency point')."""
    w = np.linspace(1.0, 2.0, 11)
    bump = lambda w: 0.1 * (w - 1) * (w - 2) / (1 + w ** 2)  # noqa: E731  0 at w = 1 and 2 exactly
    m = margins_dense(lambda w: -0.6 + 1j * bump(np.asarray(w)), w)
    assert m["phase_crossovers"] == [1.0, 2.0]
    np.testing.assert_allclose(m["gain_margins_db"], -20 * np.log10(0.6), rtol=1e-14)
    m = margins_dense(lambda w: -1j * (1 + bump(np.asarray(w))), w)
    assert m["gain_crossovers"] == [1.0, 2.0]
    np.testing.assert_allclose(m["phase_margins_deg"], 90.0, rtol=1e-14)
    assert m["outside_grid"] == []


def test_phase_and_gain_crossovers_match_margins_dense():
    L = _tf([1.0], [1.0, 2.0, 3.0, 4.0])
    m = margins_dense(L, GRID)
    assert phase_crossovers(L, GRID).tolist() == m["phase_crossovers"]
    assert gain_crossovers(L, GRID).tolist() == m["gain_crossovers"]


def test_gain_crossover_above_the_grid_warns():
    """10 / (s + 1) crosses |L| = 1 at sqrt(99) rad/s, above a grid that ends at 3.16 rad/s:
    the probe finds it, the warning names it, the margins stay the grid's (none)."""
    with pytest.warns(MarginGridWarning, match=r"gain crossover at 9\.9498.* above the grid's last"):
        m = margins_dense(_tf([10.0], [1.0, 1.0]), np.logspace(-2, 0.5, 501))
    assert m["pm_deg"] is None and len(m["outside_grid"]) == 1


def test_gain_crossover_beyond_the_probe_is_predicted_from_the_asymptote():
    """1e6 / (s + 1) crosses at ~1e6 rad/s, six decades above the grid (the probe covers three):
    the -1 slope of |L| predicts it."""
    with pytest.warns(MarginGridWarning, match=r"predicted near 1(\.0\d*)?e\+06 rad/s from the asymptote"):
        margins_dense(_tf([1e6], [1.0, 1.0]), np.logspace(-2, 0, 201))


def test_phase_crossover_above_the_grid_warns():
    """python-control's type0 with K = 0.8: the phase crossover at sqrt(3) (GM 20 dB) above a
    grid ending at 1 rad/s."""
    with pytest.warns(MarginGridWarning, match=r"phase crossover at 1\.73205 rad/s \(gain margin 20 dB\)"):
        m = margins_dense(_tf([0.8], [1.0, 3.0, 3.0, 1.0]), np.logspace(-2, 0, 201))
    assert m["gm_db"] is None


def test_gain_crossovers_below_the_grid_warn():
    """An integrator 0.5 / s crosses at 0.5 rad/s, below a grid from 1 rad/s (found by the probe);
    1e-4 / s crosses below the probe too: |L| -> inf at the pole, |L| < 1 at the probe's end."""
    with pytest.warns(MarginGridWarning, match=r"gain crossover at 0\.5 rad/s .* below the grid's first positive"):
        margins_dense(_tf([0.5], [1.0, 0.0]), np.logspace(0, 2, 201))
    with pytest.warns(MarginGridWarning, match=r"gain crossover between 0 and 0\.001 rad/s \(\|L\| = inf at 0"):
        margins_dense(_tf([1e-4], [1.0, 0.0]), np.logspace(0, 2, 201))


def test_no_warning_when_every_crossing_is_on_the_grid():
    """Loops whose |L| tends to 1 (biproper: python-control's example23) or to a constant,
    or whose phase tends to -180 deg, meet no line beyond the grid: no warning (warnings are
    errors here)."""
    m = margins_dense(_tf(np.polymul([1.0, 0.2, 1.01], [1.0, -0.1]), np.polymul([1.0, 0.2, 4.01], [1.0, 1.0])), GRID)
    assert m["outside_grid"] == [] and m["pm_deg"] == pytest.approx(10.5819, abs=1e-4)
    assert margins_dense(_tf([3.0, 30.0], [1.0, 2.0]), GRID)["outside_grid"] == []  # 3 (10 + s) / (2 + s)
    assert margins_dense(_tf([100.0], [1.0, 1.0, 0.0]), GRID)["outside_grid"] == []  # phase -> -180 from above


@pytest.mark.parametrize("omega", [[1.0, 0.5, 2.0], [-1.0, 1.0, 2.0], [1.0, np.nan, 2.0], [0.0, 1.0], [[1.0, 2.0]]])
def test_bad_grid_is_an_error(omega):
    with pytest.raises(ValueError, match="omega"):
        margins_dense(_tf([1.0], [1.0, 1.0]), omega)
