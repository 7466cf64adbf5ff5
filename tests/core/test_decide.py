"""core.decide: banded selection with a deterministic tie-break and exact references."""
import math

import pytest

from replicate.core.decide import J2_BAND, Candidate, improves, nonincreasing, select


def test_first_within_band_wins():
    c = [Candidate("a", 1.0 + 0.5 * J2_BAND), Candidate("b", 1.0), Candidate("c", 2.0)]
    assert select(c).label == "a"  # within the band of the lowest: the first in order
    c = [Candidate("a", 1.0 + 2 * J2_BAND), Candidate("b", 1.0)]
    assert select(c).label == "b"  # beyond the band: the lowest


def test_never_above_a_reference():
    # 'a' is within the band of the lowest but above the reference 'r': it cannot win
    c = [Candidate("a", 1.0 + 0.5 * J2_BAND), Candidate("low", 1.0), Candidate("r", 1.0 + 0.2 * J2_BAND, reference=True)]
    w = select(c)
    assert w.label == "low" and w.J2 <= 1.0 + 0.2 * J2_BAND
    # the reference itself wins when nothing in front of it qualifies
    c = [Candidate("a", 1.0 + 0.5 * J2_BAND), Candidate("r", 1.0 + 0.1 * J2_BAND, reference=True)]
    assert select(c).label == "r"


def test_padded_reference_makes_a_chain_nonincreasing_exactly():
    # runs that end round-off above the previous order never win against the carried design
    prev = 139.554554604981
    c = [Candidate("padded", prev, reference=True), Candidate("run", prev * (1 + 2.6e-7))]
    assert select(c).J2 == prev and nonincreasing([prev, select(c).J2])


def test_non_finite_candidates_are_skipped():
    c = [Candidate("nan", math.nan), Candidate("none", None), Candidate("inf", math.inf), Candidate("ok", 3.0)]
    assert select(c).label == "ok"
    with pytest.raises(ValueError, match="no candidate"):
        select([Candidate("nan", math.nan)])


def test_improves_and_nonincreasing():
    assert improves(1.0 - 2 * J2_BAND, 1.0) and not improves(1.0 - 0.5 * J2_BAND, 1.0)
    assert not improves(None, 1.0)
    assert nonincreasing([3.0, 3.0, 2.0]) and not nonincreasing([3.0, 3.0 + 1e-15])
