"""Helpers for the Forbes 2012 figures: load saved systems and evaluate their frequency
response with numpy (plotting a saved system, no solver imports)."""
from __future__ import annotations

import json

import numpy as np

__all__ = ["load_systems", "response"]


def load_systems(path) -> dict:
    with open(path) as fh:
        return json.load(fh)


def response(sysd: dict, w) -> np.ndarray:
    """``C (jw I - A)^-1 B + D`` of a saved SISO system on ``w`` [rad/s]."""
    A, B, C, D = (np.array(sysd[k], dtype=float) for k in "ABCD")
    w = np.asarray(w, dtype=float)
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) < 1e8:  # modal sum: one eigendecomposition for the whole grid
        cb = (C @ V).ravel() * np.linalg.solve(V, B).ravel()
        return (cb[None, :] / (1j * w[:, None] - lam[None, :])).sum(axis=1) + D[0, 0]
    n = A.shape[0]
    return np.array([(C @ np.linalg.solve(1j * x * np.eye(n) - A, B))[0, 0] for x in w]) + D[0, 0]
