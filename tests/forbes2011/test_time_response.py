"""The time-response comparisons of the issue 29 claims (replicate.forbes2011.time_response)
and the settling rule of the feedback-only slews (results.twolink_tracking.settling_time)."""
import numpy as np
import pytest

from replicate.forbes2011 import time_response as tr
from replicate.forbes2011.results.twolink_tracking import settling_time


def test_max_difference_is_relative_to_the_scale():
    t = np.linspace(0, 1, 11)
    assert tr.max_difference(np.sin(t), np.sin(t) + 0.1 * t, 2.0) == pytest.approx(0.05)


def test_max_difference_refuses_two_grids_and_a_bad_scale():
    with pytest.raises(ValueError, match="not on one grid"):
        tr.max_difference(np.zeros(3), np.zeros(4), 1.0)
    with pytest.raises(ValueError, match="scale must be positive"):
        tr.max_difference(np.zeros(3), np.zeros(3), 0.0)


def test_consecutive_differences_and_ratios():
    ys = [np.array([1.0, 0.0]), np.array([1.0, 0.5]), np.array([0.0, 0.5])]
    assert tr.consecutive_differences(ys, 0.5) == [1.0, 2.0]
    assert tr.consecutive_ratios([4.0, 2.0, None, 1.0]) == [0.5, None, None]
    assert tr.consecutive_ratios([0.0, 1.0]) == [None]


def test_rms_after_counts_only_the_late_samples():
    t = np.array([0.0, 1.0, 2.0, 3.0])
    v = np.array([[9.0, 9.0], [9.0, 9.0], [3.0, 0.0], [4.0, 0.0]])
    assert tr.rms_after(t, v, 2.0) == pytest.approx([np.sqrt(12.5), 0.0])
    assert tr.rms_after(t, v[:, 0], 2.5) == pytest.approx(4.0)
    with pytest.raises(ValueError, match="no sample"):
        tr.rms_after(t, v, 3.5)


def test_settling_time_is_after_the_last_exit():
    t = np.arange(6.0)
    assert settling_time(t, [5, 3, 0.5, 2, 0.1, 0.1], 1.0) == 4.0
    assert settling_time(t, [0.1] * 6, 1.0) == 0.0
    assert settling_time(t, [0.1, 0.1, 0.1, 0.1, 0.1, 2.0], 1.0) is None
