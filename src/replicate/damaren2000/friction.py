"""The friction range of Damaren 2000's tracking claims, fixed first in ``parameters.yaml``
(choices.friction_range; criteria.yaml friction_range): b1 = b3 move together, with one
scale factor, over a 5-point grid evenly spaced in log10 from the range's low end to its
high end; friction off lies outside it (an inadmissible choice, shown). A friction-dependent
claim is 'depends' only if its verdict differs between grid points. Numbers in, numbers out."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.damaren2000.params import Apparatus

__all__ = ["GRID_POINTS", "grid", "at", "over_range"]

#: grid points of the range (the criterion: 5, evenly spaced in log10, ends included)
GRID_POINTS = 5


def grid(lo: float, hi: float, chosen: float) -> dict:
    """``{label: b}`` over the range [N m s/rad]: 'chosen' for the chosen value (which must be
    a grid point), '<k>x' for the others (k = b / chosen, three significant digits)."""
    bs = np.logspace(np.log10(lo), np.log10(hi), GRID_POINTS)
    if not np.any(np.isclose(bs, chosen, rtol=1e-9)):
        raise ValueError(f"the chosen friction {chosen} is not a point of the grid {bs.tolist()}")
    return {("chosen" if np.isclose(b, chosen, rtol=1e-9) else f"{b / chosen:.3g}x"): float(b) for b in bs}


def at(a: Apparatus, b: float) -> Apparatus:
    """The apparatus with b1 = b3 = b [N m s/rad]."""
    return replace(a, b1=b, b3=b)


def over_range(holds) -> str:
    """'holds' (at every grid point), 'fails' (at none) or 'flips' (at some, not others)."""
    holds = [bool(h) for h in holds]
    return "holds" if all(holds) else "fails" if not any(holds) else "flips"
