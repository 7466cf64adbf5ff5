"""The calibrated values in parameters.yaml are what their fits give (fits in calibration.py)."""
import pytest

from replicate.forbes2012 import calibration


def test_link_fit_reproduces_stored_values(P):
    EI_factor, J_p = calibration.fit_link(P)
    assert EI_factor == pytest.approx(P.calibrated.EI_factor, rel=1e-7)
    assert J_p == pytest.approx(P.calibrated.payload_rotary_inertia, rel=1e-6)


def test_hub_damping_fit_reproduces_stored_value(P):
    assert calibration.fit_hub_damping(P) == pytest.approx(P.calibrated.hub_damping, rel=1e-6)


def test_stored_h2_weights_are_a_local_fit(P):
    h = P.h2
    r0 = calibration.h2_margin_residual(P, h.sigma_d, h.q_p, h.q_v)
    for f in (0.8, 1.25):
        assert calibration.h2_margin_residual(P, h.sigma_d * f, h.q_p, h.q_v) > r0
        assert calibration.h2_margin_residual(P, h.sigma_d, h.q_p * f, h.q_v) > r0
