"""Parameters of the two-link arm (Forbes & Damaren 2011, Table 3, Sec. 6) and every open
choice, loaded from ``data/forbes2011/twolink.yaml`` into frozen dataclasses.

Bad input stops with one line naming file, key and problem
(:class:`~replicate.params.ParameterError`): e.g. a payload with negative inertia, joint
angles outside the workspace, a non-positive-definite matrix.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from replicate.params import ParameterError, check_keys, get, load_yaml, require_nonnegative, require_positive

__all__ = ["Table3", "Manoeuvre", "Choices", "TwoLinkParams", "load", "validate", "FILE", "WORKSPACE_DEG"]

FILE = "twolink.yaml"

#: joint-angle workspace [deg]: |theta_1| <= 180, |theta_2| < 180 (theta_2 = +-180 folds link 2 onto link 1)
WORKSPACE_DEG = (180.0, 179.0)


@dataclass(frozen=True)
class Table3:
    """Table 3 (SI): L [m], m_link [kg], E [Pa], h, w [m], I [m^4], payloads [kg, kg m^2]."""

    L: float
    m_link: float
    E: float
    h: float
    w: float
    I: float
    m_tip1: float
    J_tip1: float
    m_tip2: float
    J_tip2: float

    def __post_init__(self):
        require_positive("table3", {k: getattr(self, k) for k in ("L", "m_link", "E", "h", "w", "I", "m_tip1", "m_tip2")})
        require_nonnegative("table3", {k: getattr(self, k) for k in ("J_tip1", "J_tip2")}, what="payload inertia ")

    @property
    def EI(self) -> float:
        """Flexural rigidity E I [N m^2] with I as printed."""
        return self.E * self.I


@dataclass(frozen=True)
class Manoeuvre:
    theta_a: tuple  # [rad]
    theta_b: tuple  # [rad]
    mu: float


@dataclass(frozen=True)
class Choices:
    density: float
    n_modes: tuple
    quadrature_points: int
    J_hub1: float
    J_hub2: float
    slope_coupling: bool
    tb_minus_ta: float
    horizon: float
    method: str
    rtol: float
    atol: float
    n_out: int
    grid: tuple  # (lo, hi, per_decade)


@dataclass(frozen=True)
class TwoLinkParams:
    table3: Table3
    manoeuvre: Manoeuvre
    choices: Choices
    weights: dict  # name -> float
    table4: tuple  # of dict(n, J2, a, h)
    printed_J2: dict  # {"decoupled": ..., "full_order": ...}

    def arm(self, n_modes=None, payload_scale: float = 1.0):
        """The discretized :class:`~replicate.forbes2011.twolink.model.Arm`."""
        from replicate.forbes2011.twolink.model import build_arm

        if not (math.isfinite(payload_scale) and payload_scale > 0):
            raise ParameterError(f"payload scale must be positive, got {payload_scale}")
        t, c = self.table3, self.choices
        return build_arm(t.L, t.m_link, t.EI, t.m_tip1, t.J_tip1, t.m_tip2, t.J_tip2, c.J_hub1, c.J_hub2,
                         n_modes=n_modes or c.n_modes, n_quad=c.quadrature_points, slope_coupling=c.slope_coupling,
                         payload_scale=payload_scale)

    def W(self):
        from replicate.forbes2011.twolink.plant import Weights

        return Weights(**self.weights)

    def with_choices(self, **kw) -> "TwoLinkParams":
        return replace(self, choices=replace(self.choices, **kw))


def _sec(doc, key, path, allowed):
    if not isinstance(doc, dict) or key not in doc:
        raise ParameterError(f"{path}: missing required key '{key}'")
    check_keys(doc[key], allowed, path, key)
    return doc[key]


def _angles(sec, key, path):
    node = sec.get(key)
    v = node.get("value") if isinstance(node, dict) else node
    if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                         and math.isfinite(x) for x in v)):
        raise ParameterError(f"{path}: key 'manoeuvre.{key}' must be two finite angles [deg], got {v!r}")
    if abs(v[0]) > WORKSPACE_DEG[0] or abs(v[1]) > WORKSPACE_DEG[1]:
        raise ParameterError(f"{path}: key 'manoeuvre.{key}' = {v} deg is outside the workspace "
                             f"|theta_1| <= {WORKSPACE_DEG[0]}, |theta_2| <= {WORKSPACE_DEG[1]} deg")
    return tuple(math.radians(x) for x in v)


def load(data_dir) -> TwoLinkParams:
    """Load and validate ``twolink.yaml`` from ``data_dir``."""
    path = Path(data_dir) / FILE
    doc = load_yaml(path)
    check_keys(doc, ("table3", "manoeuvre", "choices", "weights", "printed_J2", "table4"), path)
    t = _sec(doc, "table3", path, ("L", "m_link", "E", "h", "w", "I", "m_tip1", "J_tip1", "m_tip2", "J_tip2"))
    units = {"L": "m", "m_link": "kg", "E": "Pa", "h": "m", "w": "m", "I": "m^4", "m_tip1": "kg", "J_tip1": "kg m^2",
             "m_tip2": "kg", "J_tip2": "kg m^2"}
    vals = {}
    for k, u in units.items():
        nonneg = k.startswith("J_")
        vals[k] = get(t, k, f"{path}: table3", unit=u, nonnegative=nonneg, positive=not nonneg)
    table3 = Table3(**vals)
    mv = _sec(doc, "manoeuvre", path, ("theta_a_deg", "theta_b_deg", "mu"))
    mu = get(mv, "mu", f"{path}: manoeuvre", lo=0.0, hi=1.0)
    man = Manoeuvre(_angles(mv, "theta_a_deg", path), _angles(mv, "theta_b_deg", path), mu)
    ch = _sec(doc, "choices", path, ("density", "basis", "n_modes", "quadrature_points", "J_hub1", "J_hub2",
                                     "J_tip1_rotates_with", "link2_base_follows_slope", "gravity", "tb_minus_ta",
                                     "horizon", "integrator", "n_out", "spr_grid"))
    cp = f"{path}: choices"
    basis = get(ch, "basis", cp, kind=str)
    if basis != "clamped_free":
        raise ParameterError(f"{path}: key 'choices.basis' must be 'clamped_free', got {basis!r}")
    nm = ch["n_modes"].get("value") if isinstance(ch.get("n_modes"), dict) else None
    if not (isinstance(nm, list) and len(nm) == 2 and all(isinstance(v, int) and not isinstance(v, bool)
                                                          and 1 <= v <= 6 for v in nm)):
        raise ParameterError(f"{path}: key 'choices.n_modes' must be two integers in 1..6, got {nm!r}")
    g = get(ch, "gravity", cp, nonnegative=True)
    if g != 0.0:
        raise ParameterError(f"{path}: key 'choices.gravity' must be 0 (planar arm in the horizontal plane)")
    rot = get(ch, "J_tip1_rotates_with", cp, kind=str)
    if rot != "link1_tip":
        raise ParameterError(f"{path}: key 'choices.J_tip1_rotates_with' must be 'link1_tip', got {rot!r}")
    integ = ch.get("integrator")
    check_keys(integ, ("method", "rtol", "atol", "reason"), path, "choices.integrator")
    method = get(integ, "method", f"{cp}.integrator", kind=str)
    if method not in ("LSODA", "RK45", "DOP853", "BDF", "Radau"):
        raise ParameterError(f"{path}: key 'choices.integrator.method' must be a solve_ivp method, got {method!r}")
    grid = ch.get("spr_grid")
    check_keys(grid, ("per_decade", "lo", "hi", "unit", "reason"), path, "choices.spr_grid")
    lo = get(grid, "lo", f"{cp}.spr_grid", positive=True)
    hi = get(grid, "hi", f"{cp}.spr_grid", positive=True)
    pd = get(grid, "per_decade", f"{cp}.spr_grid", kind=int, lo=1, hi=1000)
    if not hi > lo:
        raise ParameterError(f"{path}: key 'choices.spr_grid' is empty (hi <= lo)")
    choices = Choices(
        density=get(ch, "density", cp, positive=True), n_modes=tuple(nm),
        quadrature_points=get(ch, "quadrature_points", cp, kind=int, lo=4, hi=100),
        J_hub1=get(ch, "J_hub1", cp, nonnegative=True, unit="kg m^2"),
        J_hub2=get(ch, "J_hub2", cp, nonnegative=True, unit="kg m^2"),
        slope_coupling=get(ch, "link2_base_follows_slope", cp, kind=bool),
        tb_minus_ta=get(ch, "tb_minus_ta", cp, positive=True, unit="s"),
        horizon=get(ch, "horizon", cp, positive=True, unit="s"),
        method=method, rtol=get(integ, "rtol", f"{cp}.integrator", positive=True, hi=1e-2),
        atol=get(integ, "atol", f"{cp}.integrator", positive=True, hi=1e-2),
        n_out=get(ch, "n_out", cp, kind=int, lo=2, hi=100000), grid=(lo, hi, pd))
    if choices.horizon < choices.tb_minus_ta:
        raise ParameterError(f"{path}: key 'choices.horizon' ({choices.horizon} s) is shorter than the slew "
                             f"tb_minus_ta ({choices.tb_minus_ta} s)")
    w = _sec(doc, "weights", path, ("sigma_tau", "sigma_n", "sigma_p", "q_p", "q_v", "r"))
    weights = {k: get(w, k, f"{path}: weights", positive=True) for k in ("sigma_tau", "sigma_n", "q_p", "q_v", "r")}
    if "sigma_p" in w:
        weights["sigma_p"] = get(w, "sigma_p", f"{path}: weights", nonnegative=True)
    t4 = _sec(doc, "table4", path, ("source", "rows"))
    rows = t4.get("rows")
    if not isinstance(rows, list) or len(rows) != 5:
        raise ParameterError(f"{path}: key 'table4.rows' must list the five rows n = 1..5")
    table4 = []
    for i, row in enumerate(rows):
        check_keys(row, ("n", "J2", "a", "h"), path, f"table4.rows[{i}]")
        n = get(row, "n", f"{path}: table4.rows[{i}]", kind=int, lo=1, hi=10)
        h = row.get("h")
        if not (isinstance(h, list) and len(h) == n and all(isinstance(v, (int, float)) and math.isfinite(v)
                                                             for v in h)):
            raise ParameterError(f"{path}: key 'table4.rows[{i}].h' must be {n} finite numbers, got {h!r}")
        table4.append({"n": n, "J2": get(row, "J2", f"{path}: table4.rows[{i}]", positive=True),
                       "a": get(row, "a", f"{path}: table4.rows[{i}]", positive=True), "h": [float(v) for v in h]})
    pj = _sec(doc, "printed_J2", path, ("decoupled", "full_order"))
    printed = {k: get(pj, k, f"{path}: printed_J2", positive=True) for k in ("decoupled", "full_order")}
    return TwoLinkParams(table3, man, choices, weights, tuple(table4), printed)


def validate(data_dir) -> TwoLinkParams:
    """What the DAG-build validation calls for ``twolink.yaml`` (``forbes2011.PAPER.parameter_modules``; one-line errors)."""
    try:
        return load(data_dir)
    except ParameterError as exc:
        msg = str(exc)
        path = str(Path(data_dir) / FILE)
        raise ParameterError(msg if msg.startswith(path) else f"{path}: {msg}") from None


def grid_of(choices: Choices) -> np.ndarray:
    """The optimizer's SPR frequency grid [rad/s] (Sec. 5.2)."""
    lo, hi, pd = choices.grid
    n = int(round(np.log10(hi / lo) * pd)) + 1
    return np.logspace(np.log10(lo), np.log10(hi), n)
