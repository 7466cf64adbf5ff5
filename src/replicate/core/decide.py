"""Decisions on computed numbers, with a stated tolerance band and a deterministic
tie-break (issue 23).

A decision taken on the last bits of a computed number (a strict minimum, a stall test, a
threshold) flips between machines whose BLAS kernels round differently. Every such decision
in the project goes through this module:

* :func:`select`: the winner of a set of candidate designs. Within ``band`` (relative) of
  the lowest J2 the *first* candidate in the caller's documented order wins, and the winner
  never exceeds the J2 of any *reference* candidate (a design whose J2 is a guarantee, such
  as the padded order-(n-1) design of a warm-start chain, carried over, never re-evaluated).
  "Non-increasing in n" then holds exactly: the order-(n-1) design is a reference at order n.
* :func:`improves`: a strict decrease counts only beyond the band.

:data:`J2_BAND` is the resolution of the J2 searches (SLSQP and L-BFGS-B in flat valleys).
Two searches whose inputs differ only by round-off end at points up to ~2e-5 apart in
relative J2: measured between the Haswell and SkylakeX OpenBLAS kernels on this project's
Table 2 order n = 2 (2.8256167 against 2.8255761 from the same starts, 1.4e-5) and in the
perturbation test (tests/reliability/test_roundoff.py), which reruns the designs with
their plant perturbed by 1e-12 relative. A difference below the band is not resolved by
the search, so it decides nothing: the earlier candidate in the documented order wins.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

__all__ = ["J2_BAND", "Candidate", "select", "improves", "nonincreasing"]

#: relative band of J2 inside which two searches' outcomes are not distinguished (see the
#: module docstring: 5x the largest spread measured between kernels, 1.4e-5)
J2_BAND = 1e-4


@dataclass(frozen=True)
class Candidate:
    """One candidate design: its ``label`` (reported as the winning start), its ``J2`` (the
    number reported with it), the design itself (``payload``) and whether its J2 is a
    guarantee the winner must not exceed (``reference``)."""

    label: str
    J2: float
    payload: Any = None
    reference: bool = False


def select(cands: Sequence[Candidate], band: float = J2_BAND) -> Candidate:
    """The first candidate, in the given order, with ``J2 <= min J2 * (1 + band)`` and
    ``J2 <= min J2 of the references``.

    Parameters
    ----------
    cands : sequence of Candidate
        In the documented tie-break order. Candidates with a non-finite or None J2 are
        never chosen. At least one candidate must have a finite J2.
    band : float
        Relative tolerance band [-] (default :data:`J2_BAND`).

    Returns
    -------
    Candidate
        The winner. Its J2 is the lowest up to ``band`` and never above a reference's J2
        (exact: the reference with the lowest J2 qualifies itself).
    """
    ok = [c for c in cands if c.J2 is not None and c.J2 == c.J2 and abs(c.J2) != float("inf")]
    if not ok:
        raise ValueError("select: no candidate has a finite J2")
    low = min(c.J2 for c in ok)
    cap = low + band * abs(low)
    refs = [c.J2 for c in ok if c.reference]
    if refs:
        cap = min(cap, min(refs))
    return next(c for c in ok if c.J2 <= cap)


def improves(new: float, old: float, band: float = J2_BAND) -> bool:
    """``new`` is lower than ``old`` by more than ``band`` relative (a resolved decrease)."""
    return bool(new is not None and old is not None and new < old - band * abs(old))


def nonincreasing(values: Sequence[float]) -> bool:
    """Exactly non-increasing (no tolerance: the chains carry J2 over, so equal means equal)."""
    return bool(all(b <= a for a, b in zip(values, values[1:])))
