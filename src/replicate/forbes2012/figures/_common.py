"""Helpers for the Forbes 2012 figures: load saved systems and evaluate their frequency
response with :func:`replicate.core.lti.freqresp` (numpy only: no solver imports)."""
from __future__ import annotations

import numpy as np

from replicate.core.lti import freqresp

__all__ = ["load_systems", "response"]


def load_systems(path) -> dict:
    """A saved ``systems.json``, validated (:func:`replicate.io.systems.read_systems`)."""
    from replicate.io.systems import read_systems

    return read_systems(path)


def response(sysd: dict, w) -> np.ndarray:
    """``C (jw I - A)^-1 B + D`` of a saved SISO system on ``w`` [rad/s]
    (:func:`replicate.core.lti.freqresp`)."""
    A, B, C, D = (np.array(sysd[k], dtype=float) for k in "ABCD")
    return freqresp(A, B, C, D, w)[:, 0, 0]
