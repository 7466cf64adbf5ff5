import numpy as np
import pytest

from replicate.core.margins import margins_dense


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


def test_no_crossing_is_infinite_margin():
    m = margins_dense(lambda w: 0.5 / (1j * np.asarray(w) + 1.0), np.logspace(-2, 2, 401))
    assert m["gm_db"] is None and m["pm_deg"] is None
