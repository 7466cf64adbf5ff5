"""The calibrated link and hub damping in parameters.yaml are what their fits give (calibration.py);
the H2 weights are checked against their fit in test_weight_fit.py."""
import pytest

from replicate.forbes2012 import calibration


def test_link_fit_reproduces_stored_values(P):
    EI_factor, J_p = calibration.fit_link(P)
    assert EI_factor == pytest.approx(P.calibrated.EI_factor, rel=1e-7)
    assert J_p == pytest.approx(P.calibrated.payload_rotary_inertia, rel=1e-6)


def test_hub_damping_fit_reproduces_stored_value(P):
    assert calibration.fit_hub_damping(P) == pytest.approx(P.calibrated.hub_damping, rel=1e-6)
