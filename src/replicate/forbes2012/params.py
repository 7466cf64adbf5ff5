"""Parameters of Forbes 2012 (Sec. V) as frozen dataclasses, loaded from
``data/forbes2012/parameters.yaml``.

Constructors validate: a non-positive omega_c or gamma1, a filter with non-positive
damping, a negative inertia stops with a one-line :class:`~replicate.params.ParameterError`
naming the key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

from replicate.forbes2012.model import Beam
from replicate.params import ParameterError, check_keys, get, load_yaml, near_optimal, require_positive

__all__ = ["Link", "Loop", "Calibrated", "Hybrid", "H2Weights", "Trajectory", "Testbed", "Scaling", "SCALINGS",
           "Params", "load", "validate"]


def _pos(where, **kv):
    require_positive(where, kv)


@dataclass(frozen=True)
class Link:
    """Printed link and hub (Sec. V-A) with handbook steel [SI]."""

    length: float
    thickness: float
    height: float
    youngs_modulus: float
    density: float
    payload_mass: float
    hub_inertia: float
    n_elements: int = 12

    def __post_init__(self):
        _pos("link", length=self.length, thickness=self.thickness, height=self.height,
             youngs_modulus=self.youngs_modulus, density=self.density, payload_mass=self.payload_mass,
             hub_inertia=self.hub_inertia)

    @property
    def EI(self) -> float:
        """Bending stiffness E h t^3 / 12 [N m^2]."""
        return self.youngs_modulus * self.height * self.thickness**3 / 12.0

    @property
    def rhoA(self) -> float:
        """Mass per length [kg/m]."""
        return self.density * self.height * self.thickness

    def beam(self, EI_factor: float = 1.0, J_p: float = 0.0) -> Beam:
        return Beam(self.length, self.EI * EI_factor, self.rhoA, self.hub_inertia, self.payload_mass, J_p,
                    self.n_elements)


@dataclass(frozen=True)
class Loop:
    """mu-tip output, proportional loop and derivative filter (Sec. V-A, eq. (6))."""

    mu: float
    Kp: float
    omega_f: float
    zeta_f: float
    n_modes: int = 2
    input_lever: float = 1.0

    def __post_init__(self):
        _pos("loop", input_lever=self.input_lever)
        if not (0.0 <= self.mu <= 1.0):
            raise ParameterError(f"loop: 'mu' must lie in [0, 1], got {self.mu}")
        _pos("loop", Kp=self.Kp, omega_f=self.omega_f)
        if not (math.isfinite(self.zeta_f) and self.zeta_f > 0):
            raise ParameterError(f"loop: 'zeta_f' (derivative filter damping) must be positive, got {self.zeta_f}")


@dataclass(frozen=True)
class Calibrated:
    """Fitted and chosen model parameters (see parameters.yaml for each fit)."""

    EI_factor: float
    payload_rotary_inertia: float
    modal_damping: float
    hub_damping: float

    def __post_init__(self):
        _pos("calibrated", EI_factor=self.EI_factor)
        for k in ("payload_rotary_inertia", "modal_damping", "hub_damping"):
            v = getattr(self, k)
            if not (math.isfinite(v) and v >= 0):
                raise ParameterError(f"calibrated: '{k}' must be non-negative, got {v}")


DESIGN_METHODS = ("gkyp",)
"""``gkyp``: one SDP by the generalized KYP lemma (exact). The gridded SOCP is not a design
method of the results: benchmarks/bench_forbes2012.py runs it for comparison."""


@dataclass(frozen=True)
class Hybrid:
    """Hybrid design inputs (Sec. V-B, V-C) and solver choices."""

    omega_c: float
    gamma1: float
    delta_min: float
    gamma_margin: float
    omega_o: float
    filter_order: int
    omega_o_alternative: float
    grid_points: int
    grid_max: float
    solver: str = "CLARABEL"
    design_method: str = "gkyp"
    lmi_eps: float = 1e-9

    def __post_init__(self):
        if not (math.isfinite(self.omega_c) and self.omega_c > 0):
            raise ParameterError(f"hybrid: 'omega_c' must be positive, got {self.omega_c}")
        if not (math.isfinite(self.gamma1) and self.gamma1 > 0):
            raise ParameterError(f"hybrid: 'gamma1' must be positive, got {self.gamma1}")
        _pos("hybrid", delta_min=self.delta_min, omega_o=self.omega_o, omega_o_alternative=self.omega_o_alternative)
        if not (0 <= self.gamma_margin < 1):
            raise ParameterError(f"hybrid: 'gamma_margin' must lie in [0, 1), got {self.gamma_margin}")
        if self.grid_max <= self.omega_c:
            raise ParameterError(f"hybrid: 'grid_max' must exceed omega_c, got {self.grid_max}")
        if self.design_method not in DESIGN_METHODS:
            raise ParameterError(f"hybrid: 'design_method' must be one of {DESIGN_METHODS}, got {self.design_method!r}")
        if not (math.isfinite(self.lmi_eps) and self.lmi_eps >= 0):
            raise ParameterError(f"hybrid: 'lmi_eps' must be a non-negative number, got {self.lmi_eps}")


@dataclass(frozen=True)
class H2Weights:
    """H2 weights (Sec. V-C): D12, D21 printed; sigma_d, q_p, q_v calibrated."""

    D12: float
    D21: float
    sigma_d: float
    q_p: float
    q_v: float

    def __post_init__(self):
        _pos("h2", D12=self.D12, D21=self.D21, sigma_d=self.sigma_d)
        if self.q_p < 0 or self.q_v < 0 or self.q_p + self.q_v == 0:
            raise ParameterError(f"h2: 'q_p', 'q_v' must be non-negative and not both zero, got {self.q_p}, {self.q_v}")


SCALINGS = ("tau", "tau_over_J_theta")
"""Input scalings (errata E5): ``u = tau`` (input lever 1 m) or ``u = tau / J_theta`` as in eq. (5)."""


@dataclass(frozen=True)
class Scaling:
    """The primary input scaling and what the other one needs: its calibrated hub damping
    (omega_c fitted to 8.25 rad/s under it) and its H2 weights (fitted under it)."""

    primary: str
    other_hub_damping: float
    other_sigma_d: float
    other_q_p: float
    other_q_v: float

    def __post_init__(self):
        if self.primary not in SCALINGS:
            raise ParameterError(f"scaling: 'primary' must be one of {SCALINGS}, got {self.primary!r}")
        _pos("scaling", other_hub_damping=self.other_hub_damping, other_sigma_d=self.other_sigma_d)
        for k in ("other_q_p", "other_q_v"):
            v = getattr(self, k)
            if not (math.isfinite(v) and v >= 0):
                raise ParameterError(f"scaling: '{k}' must be non-negative, got {v}")

    @property
    def other(self) -> str:
        return SCALINGS[1 - SCALINGS.index(self.primary)]


@dataclass(frozen=True)
class Trajectory:
    theta_a: float
    theta_b: float
    t_f: float
    dwell: float


@dataclass(frozen=True)
class Testbed:
    sample_time: float
    encoder_counts: int
    strain_noise: float
    coulomb_friction: float
    seed: int


@dataclass(frozen=True)
class Params:
    link: Link
    loop: Loop
    calibrated: Calibrated
    hybrid: Hybrid
    h2: H2Weights
    trajectory: Trajectory
    testbed: Testbed
    scaling: Scaling

    def input_lever_of(self, scaling: str) -> float:
        """``tau = lever u`` [m] of an input scaling: 1 for u = tau, J_theta (the link length) for u = tau / J_theta."""
        if scaling not in SCALINGS:
            raise ParameterError(f"unknown input scaling {scaling!r} (one of {SCALINGS})")
        return 1.0 if scaling == "tau" else self.link.length

    def for_scaling(self, scaling: str) -> "Params":
        """These parameters under ``scaling``: the primary returns ``self``; the other swaps in its
        input lever, hub damping and H2 weights (parameters.yaml ``scaling``)."""
        lever = self.input_lever_of(scaling)
        if scaling == self.scaling.primary:
            return self
        sc = self.scaling
        return replace(self, loop=replace(self.loop, input_lever=lever),
                       calibrated=replace(self.calibrated, hub_damping=sc.other_hub_damping),
                       h2=replace(self.h2, sigma_d=sc.other_sigma_d, q_p=sc.other_q_p, q_v=sc.other_q_v))

    def beam_printed(self) -> Beam:
        """The link as printed, handbook steel, no payload rotary inertia."""
        return self.link.beam()

    def beam(self) -> Beam:
        """The calibrated link every result uses (EI_factor, payload rotary inertia)."""
        return self.link.beam(self.calibrated.EI_factor, self.calibrated.payload_rotary_inertia)

    def with_hybrid(self, **kw) -> "Params":
        return replace(self, hybrid=replace(self.hybrid, **kw))


SECTIONS = {
    "link": ("length", "thickness", "height", "youngs_modulus", "density", "payload_mass", "hub_inertia",
             "n_elements"),
    "loop": ("mu", "Kp", "omega_f", "zeta_f", "n_modes", "input_lever"),
    "calibrated": ("EI_factor", "payload_rotary_inertia", "modal_damping", "hub_damping"),
    "hybrid": ("omega_c", "gamma1", "delta_min", "gamma_margin", "omega_o", "filter_order", "omega_o_alternative",
               "grid_points", "grid_max", "solver", "design_method", "lmi_eps"),
    "h2": ("D12", "D21", "sigma_d", "q_p", "q_v"),
    "trajectory": ("theta_a", "theta_b", "t_f", "dwell"),
    "testbed": ("sample_time", "encoder_counts", "strain_noise", "coulomb_friction", "seed"),
    "scaling": ("primary", "other_hub_damping", "other_sigma_d", "other_q_p", "other_q_v"),
}
INTS = {"n_elements", "n_modes", "filter_order", "grid_points", "encoder_counts", "seed"}
STRS = {"solver", "design_method", "primary"}


def load(data_dir) -> Params:
    """Load and validate ``parameters.yaml`` from ``data_dir``."""
    path = Path(data_dir) / "parameters.yaml"
    doc = load_yaml(path)
    check_keys(doc, tuple(SECTIONS) + ("near_optimal", "link_solutions"), path)
    near_optimal(doc, path)  # validated here; read by the code that draws the set
    link_solutions(doc, path)  # validated here; read by replicate.forbes2012.link_solutions and the model result
    vals = {}
    for sec, keys in SECTIONS.items():
        if sec not in doc:
            raise ParameterError(f"{path}: missing required key '{sec}'")
        check_keys(doc[sec], keys, path, sec)
        where = f"{path}: {sec}"
        d = {}
        for k in keys:
            if k in INTS:
                d[k] = get(doc[sec], k, where, kind=int, lo=0)
            elif k in STRS:
                d[k] = get(doc[sec], k, where, kind=str)
            else:
                d[k] = get(doc[sec], k, where)
        vals[sec] = d
    try:
        P = Params(Link(**vals["link"]), Loop(**vals["loop"]), Calibrated(**vals["calibrated"]),
                      Hybrid(**vals["hybrid"]), H2Weights(**vals["h2"]), Trajectory(**vals["trajectory"]),
                      Testbed(**vals["testbed"]), Scaling(**vals["scaling"]))
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None
    lever = P.input_lever_of(P.scaling.primary)
    if abs(P.loop.input_lever - lever) > 1e-12 * lever:
        raise ParameterError(f"{path}: loop: 'input_lever' {P.loop.input_lever} does not match the primary scaling "
                             f"'{P.scaling.primary}' (lever {lever})")
    return P


LINK_SOLUTION_KEYS = ("EI_factor_box", "payload_rotary_inertia_box", "starts", "residual", "same", "hub_inertia",
                      "primary", "solutions")
SOLUTION_KEYS = ("name", "hub_inertia", "EI_factor", "payload_rotary_inertia", "primary", "natural_frequencies",
                 "mu_passive_limit", "reason")


def link_solutions(doc: dict, path) -> dict:
    """The ``link_solutions`` section (the criterion of the link calibration's multi-start and
    its stored solutions, issue 30 item 3), validated: ``{box, starts, residual, same,
    hub_inertia, solutions}`` with ``box = {EI_factor: (lo, hi), payload_rotary_inertia: (lo, hi)}``
    and ``solutions`` a list of dicts (``SOLUTION_KEYS``; empty before the search has run)."""
    if "link_solutions" not in doc:
        raise ParameterError(f"{path}: missing required key 'link_solutions'")
    sec = doc["link_solutions"]
    where = f"{path}: link_solutions"
    check_keys(sec, LINK_SOLUTION_KEYS, path, "link_solutions")
    box = {}
    for k in ("EI_factor", "payload_rotary_inertia"):
        v = sec.get(f"{k}_box", {}).get("value") if isinstance(sec.get(f"{k}_box"), dict) else None
        if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, float) and x > 0 for x in v) and v[0] < v[1]):
            raise ParameterError(f"{where}: key '{k}_box' must be [lo, hi] with 0 < lo < hi")
        box[k] = (float(v[0]), float(v[1]))
    hub = sec.get("hub_inertia", {}).get("value") if isinstance(sec.get("hub_inertia"), dict) else None
    if not (isinstance(hub, list) and hub and all(isinstance(x, float) and x > 0 for x in hub)):
        raise ParameterError(f"{where}: key 'hub_inertia' must be a list of positive inertias [kg m^2]")
    sols = sec.get("solutions", {}).get("value") if isinstance(sec.get("solutions"), dict) else None
    if not isinstance(sols, list):
        raise ParameterError(f"{where}: key 'solutions' must be a list")
    for i, s in enumerate(sols):
        check_keys(s, SOLUTION_KEYS, path, f"link_solutions.solutions[{i}]")
        missing = [k for k in SOLUTION_KEYS if k not in s]
        if missing:
            raise ParameterError(f"{where}: solutions[{i}] misses '{missing[0]}'")
    if sols and sum(bool(s["primary"]) for s in sols) != 1:
        raise ParameterError(f"{where}: exactly one solution is the primary")
    return {"box": box, "starts": get(sec, "starts", where, kind=int, positive=True),
            "residual": get(sec, "residual", where, positive=True), "same": get(sec, "same", where, positive=True),
            "hub_inertia": [float(x) for x in hub], "solutions": [dict(s) for s in sols]}


def validate(data_dir) -> Params:
    """What the Snakefile calls at DAG-build time."""
    return load(data_dir)
