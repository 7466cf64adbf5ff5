"""The one format of ``systems.json``: every linear system is ``{A, B, C, D}``, and what this
module reads and writes is a :class:`replicate.core.lti.System`.

Writers build entries with :func:`system`, :func:`controller` and :func:`generalized_plant`
(from a System or its matrices, coerced and validated by System); readers take them apart
with :func:`read_system`, :func:`matrices` and :func:`split_plant` (never by hand), and load
a file with :func:`read_systems` (validated against ``workflow/schemas/systems.schema.json``,
where the loop convention is stated once: a controller ``K`` enters in negative feedback,
``u = -K y``). The format has no field for the time base: a discrete-time System is written
with its sampling period as ``parameters.Ts`` [s] and read back as ``dt``.

A generalized plant (eq. (4) of Forbes & Damaren 2011)::

    x' = A x + B1 w + B2 u
    z  = C1 x + D11 w + D12 u
    y  = C2 x + D21 w + D22 u

is written ``{A, B = [B1 B2], C = [C1; C2], D = [[D11, D12], [D21, D22]], inputs: {w, u},
outputs: {z, y}}``, the block order always ``w, u`` and ``z, y``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from replicate.core.lti import System
from replicate.io.schemas import load_json, validate

__all__ = ["system", "controller", "generalized_plant", "read_system", "matrices", "PlantBlocks", "split_plant",
           "read_systems"]


def _mat(x) -> np.ndarray:
    return np.atleast_2d(np.asarray(x, dtype=float))


def system(A, B=None, C=None, D=None, *, parameters: Mapping[str, Any] | None = None,
           description: str | None = None) -> dict:
    """A state-space system ``x' = A x + B u``, ``y = C x + D u`` as plain nested lists.

    Parameters
    ----------
    A : System or array_like
        The system, or its state matrix (n x n) with ``B, C, D`` beside it.
    B, C : array_like
        Input and output matrices (n x m, p x n), when ``A`` is a matrix.
    D : array_like, optional
        Feedthrough (p x m); zeros when omitted.
    parameters : mapping, optional
        Numbers that define the system beside its matrices (e.g. ``{"Kp": ...}`` [N/m]); a
        discrete-time System adds its sampling period ``Ts`` [s] (or must agree with it).
    description : str, optional
        States, inputs and outputs in words.
    """
    sys = A if isinstance(A, System) else System(A, B, C, D)
    out = {k: getattr(sys, k).tolist() for k in "ABCD"}
    if sys.is_discrete:
        if sys.dt is True:
            raise ValueError("systems.json: a discrete-time system needs its sampling period (dt = True has none)")
        parameters = dict(parameters or {})
        if float(parameters.setdefault("Ts", sys.dt)) != sys.dt:
            raise ValueError(f"systems.json: parameters Ts = {parameters['Ts']} is not the system's dt = {sys.dt}")
    if parameters is not None:
        out["parameters"] = {k: (float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float).tolist())
                             for k, v in parameters.items()}
    if description is not None:
        out["description"] = str(description)
    return out


def controller(Ac, Bc=None, Cc=None, Dc=None, **kwargs) -> dict:
    """A controller ``x_c' = Ac x_c + Bc y``, ``u = -(Cc x_c + Dc y)`` as ``{A, B, C, D}``
    (negative feedback, the convention of ``systems.schema.json``; ``Dc`` = 0 when omitted;
    ``Ac`` may be the controller's System)."""
    return system(Ac, Bc, Cc, Dc, **kwargs)


def generalized_plant(P, *, parameters: Mapping[str, Any] | None = None, description: str | None = None) -> dict:
    """A generalized plant as ``{A, B, C, D, inputs: {w, u}, outputs: {z, y}}``.

    Parameters
    ----------
    P : object
        With attributes ``A, B1, B2, C1, C2, D12, D21`` (e.g.
        :class:`replicate.core.h2.GeneralizedPlant`) and optionally ``D11``, ``D22`` (zeros
        when absent).
    parameters, description
        As in :func:`system`.
    """
    A, B1, B2, C1, C2 = (_mat(getattr(P, k)) for k in ("A", "B1", "B2", "C1", "C2"))
    nw, nu, nz, ny = B1.shape[1], B2.shape[1], C1.shape[0], C2.shape[0]
    D11, D22 = getattr(P, "D11", None), getattr(P, "D22", None)
    D11 = np.zeros((nz, nw)) if D11 is None else _mat(D11)
    D22 = np.zeros((ny, nu)) if D22 is None else _mat(D22)
    D = np.block([[D11, _mat(P.D12)], [_mat(P.D21), D22]])
    out = system(A, np.hstack([B1, B2]), np.vstack([C1, C2]), D, parameters=parameters, description=description)
    out["inputs"] = {"w": int(nw), "u": int(nu)}
    out["outputs"] = {"z": int(nz), "y": int(ny)}
    return out


def read_system(entry: Mapping) -> System:
    """The System of a ``systems.json`` entry (discrete time when ``parameters`` has ``Ts``)."""
    return System(entry["A"], entry["B"], entry["C"], entry["D"], dt=entry.get("parameters", {}).get("Ts"))


def matrices(entry: Mapping) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` of a ``systems.json`` entry as (read-only) float arrays (:func:`read_system`)."""
    sys = read_system(entry)
    return sys.A, sys.B, sys.C, sys.D


@dataclass(frozen=True)
class PlantBlocks:
    """The blocks of a generalized plant (see the module docstring)."""

    A: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    C1: np.ndarray
    C2: np.ndarray
    D11: np.ndarray
    D12: np.ndarray
    D21: np.ndarray
    D22: np.ndarray


def split_plant(entry: Mapping) -> PlantBlocks:
    """The blocks ``A, B1, B2, C1, C2, D11, D12, D21, D22`` of a generalized-plant entry,
    partitioned by its ``inputs: {w, u}`` and ``outputs: {z, y}``."""
    if "inputs" not in entry or "outputs" not in entry:
        raise ValueError("not a generalized plant: no 'inputs' / 'outputs' partition")
    A, B, C, D = matrices(entry)
    nw, nz = int(entry["inputs"]["w"]), int(entry["outputs"]["z"])
    if nw + int(entry["inputs"]["u"]) != B.shape[1] or nz + int(entry["outputs"]["y"]) != C.shape[0]:
        raise ValueError(f"partition {dict(entry['inputs'])}, {dict(entry['outputs'])} does not add up to "
                         f"B {B.shape}, C {C.shape}")
    return PlantBlocks(A=A, B1=B[:, :nw], B2=B[:, nw:], C1=C[:nz], C2=C[nz:], D11=D[:nz, :nw], D12=D[:nz, nw:],
                       D21=D[nz:, :nw], D22=D[nz:, nw:])


def read_systems(path) -> dict:
    """Load a ``systems.json`` and validate it; one-line
    :class:`replicate.io.schemas.SummaryError` if it is missing, not JSON or malformed."""
    doc = load_json(path)
    validate("systems", doc, path)
    return doc
