"""Published parameters of the torsional apparatus (Table 1, Sec. 5, Table 2) as frozen
dataclasses, loaded from ``data/damaren2000/parameters.yaml``.

Constructors validate: a negative inertia, a zero stiffness or a NaN stops with a
one-line :class:`~replicate.params.ParameterError` naming file and key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

from replicate.params import ParameterError, check_keys, get, load_yaml, near_optimal, require_nonnegative, require_positive

__all__ = ["Apparatus", "ControlLaw", "Trajectory", "Choices", "Params", "load", "validate"]

G_M2 = 1e-3  # g m^2 -> kg m^2


@dataclass(frozen=True)
class Apparatus:
    """Three disks on two torsional wires.

    J1, J2, J3 : Disk inertias [kg m^2]; k1, k2 : wire stiffnesses [N m/rad];
    b1, b3 : viscous friction on disks 1 and 3 [N m s/rad]; zeta : modal damping ratio [-].
    """

    J1: float
    J2: float
    J3: float
    k1: float
    k2: float
    b1: float = 0.0
    b3: float = 0.0
    zeta: float = 0.0

    def __post_init__(self):
        require_positive("apparatus", {n: getattr(self, n) for n in ("J1", "J2", "J3", "k1", "k2")})
        require_nonnegative("apparatus", {n: getattr(self, n) for n in ("b1", "b3", "zeta")})

    @property
    def M_nc(self) -> float:
        """Noncollocated mass M_nc = J3 [kg m^2] (Sec. 5)."""
        return self.J3

    @property
    def M_co(self) -> float:
        """Collocated mass M_co = J1 + J2 [kg m^2] (Sec. 5)."""
        return self.J1 + self.J2

    @property
    def M_t(self) -> float:
        """Total inertia M_t = M_nc + M_co [kg m^2], eq. (17)."""
        return self.J1 + self.J2 + self.J3

    @property
    def mu_star(self) -> float:
        """mu* = M_nc / (M_nc + M_co), eq. (21)."""
        return self.M_nc / self.M_t


@dataclass(frozen=True)
class ControlLaw:
    """PD / adaptive law of Sec. 5: Kd [N m s/rad], Lambda [1/s], Ts [s],
    Gamma [kg m^2 s^2], encoder resolution [counts/rev], computational delay [samples].

    The law's numbers, not an LTI system: its linearized loops are
    :class:`replicate.core.lti.System` values built by :mod:`replicate.damaren2000.model`
    (the sampled controller: :func:`replicate.damaren2000.results.fig4.sampled_controller`)."""

    Kd: float
    Lambda: float
    Ts: float
    Gamma: float
    encoder_counts: int
    delay_samples: int = 0


@dataclass(frozen=True)
class Trajectory:
    """Quintic 0 -> amplitude in T, back to 0 in T, period 2T (Sec. 5)."""

    amplitude: float
    T: float


@dataclass(frozen=True)
class Choices:
    """The open choices and the criteria fixed first (``parameters.yaml`` choices):
    a_hat_linearization ('converged' | 'zero'); agreement_quite_good, the largest
    |mu_cr - mu*| read as "quite good" [-]; friction_range, (lo, hi) of b1 = b3 [N m s/rad];
    mu_cr_tolerance_rule ('leave-one-out'); Gamma_D, the adaptation gain of D_t_hat in the
    two-parameter law [kg m^2] (not printed)."""

    a_hat_linearization: str
    agreement_quite_good: float = 0.1
    friction_range: tuple = (0.4e-3, 10.0e-3)
    mu_cr_tolerance_rule: str = "leave-one-out"
    Gamma_D: float = 12.4e-3


@dataclass(frozen=True)
class Params:
    apparatus: Apparatus
    controller: ControlLaw
    trajectory: Trajectory
    choices: Choices
    table2: tuple  # of Apparatus, one per Table 2 row

    def with_inertias(self, J1, J2, J3) -> Apparatus:
        return replace(self.apparatus, J1=J1, J2=J2, J3=J3)


def _section(doc, key, path, allowed):
    if key not in doc:
        raise ParameterError(f"{path}: missing required key '{key}'")
    check_keys(doc[key], allowed, path, key)
    return doc[key]


def _modal_damping(ch, path) -> float:
    """``choices.modal_damping``: ``calibrated`` (fitted in table2; 0 until then) or a ratio."""
    node = ch.get("modal_damping")
    value = node.get("value") if isinstance(node, dict) else node
    if value == "calibrated":
        return 0.0
    return get(ch, "modal_damping", f"{path}: choices", lo=0.0, hi=1.0, unit="")


def load(data_dir) -> Params:
    """Load and validate ``parameters.yaml`` from ``data_dir``."""
    path = Path(data_dir) / "parameters.yaml"
    doc = load_yaml(path)
    check_keys(doc, ("apparatus", "controller", "trajectory", "choices", "table2_configurations", "near_optimal"), path)
    near_optimal(doc, path)  # validated here; read by the code that draws the set
    a = _section(doc, "apparatus", path, ("J1", "J2", "J3", "k1", "k2"))
    c = _section(doc, "controller", path, ("Kd", "Lambda", "Ts", "Gamma", "encoder_counts"))
    t = _section(doc, "trajectory", path, ("amplitude", "T"))
    ch = _section(doc, "choices", path, ("delay_samples", "a_hat_linearization", "friction_b1", "friction_b3",
                                         "modal_damping", "torque_loop", "agreement_quite_good",
                                         "friction_range", "mu_cr_tolerance_rule", "Gamma_D"))
    names = {id(a): "apparatus", id(c): "controller", id(t): "trajectory", id(ch): "choices"}

    def kw(sec, name, **k):
        return get(sec, name, f"{path}: {names[id(sec)]}", **k)

    inertia = {n: kw(a, n, positive=True, unit="kg m^2") for n in ("J1", "J2", "J3")}
    stiff = {n: kw(a, n, positive=True, unit="N m/rad") for n in ("k1", "k2")}
    b1 = kw(ch, "friction_b1", nonnegative=True, unit="N m s/rad")
    b3 = kw(ch, "friction_b3", nonnegative=True, unit="N m s/rad")
    zeta = _modal_damping(ch, path)
    apparatus = Apparatus(**inertia, **stiff, b1=b1, b3=b3, zeta=zeta)
    delay = get(ch, "delay_samples", f"{path}: choices", kind=int, lo=0, hi=10, unit="samples")
    controller = ControlLaw(
        Kd=kw(c, "Kd", positive=True, unit="N m s/rad"), Lambda=kw(c, "Lambda", positive=True, unit="1/s"),
        Ts=kw(c, "Ts", positive=True, unit="s"), Gamma=kw(c, "Gamma", positive=True, unit="kg m^2 s^2"),
        encoder_counts=get(c, "encoder_counts", f"{path}: controller", kind=int, positive=True, unit="counts/rev"),
        delay_samples=delay)
    trajectory = Trajectory(amplitude=kw(t, "amplitude", positive=True, unit="rad"), T=kw(t, "T", positive=True, unit="s"))
    lin = get(ch, "a_hat_linearization", f"{path}: choices", kind=str)
    if lin not in ("converged", "zero"):
        raise ParameterError(f"{path}: key 'choices.a_hat_linearization' must be 'converged' or 'zero', got {lin!r}")
    loop = get(ch, "torque_loop", f"{path}: choices", kind=str)
    if loop != "ideal":  # the only torque loop the model implements
        raise ParameterError(f"{path}: key 'choices.torque_loop' must be 'ideal' (f is the commanded torque), "
                             f"got {loop!r}")
    rows_doc = _section(doc, "table2_configurations", path, ("source", "unit", "rows", "printed", "printed_unit"))
    if rows_doc.get("unit") != "g m^2":  # rows are converted from g m^2 below
        raise ParameterError(f"{path}: key 'table2_configurations.unit' must be 'g m^2', got {rows_doc.get('unit')!r}")
    rows = rows_doc.get("rows")
    if not isinstance(rows, list) or not rows:
        raise ParameterError(f"{path}: key 'table2_configurations.rows' must be a non-empty list")
    table2 = []
    for i, row in enumerate(rows):
        if not (isinstance(row, list) and len(row) == 3 and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0 for v in row)):
            raise ParameterError(f"{path}: key 'table2_configurations.rows[{i}]' must be three positive inertias "
                                 f"[g m^2], got {row!r}")
        table2.append(Apparatus(row[0] * G_M2, row[1] * G_M2, row[2] * G_M2, stiff["k1"], stiff["k2"]))
    agree = get(ch, "agreement_quite_good", f"{path}: choices", positive=True, hi=1.0, unit="")
    fr = ch.get("friction_range", {}).get("value") if isinstance(ch.get("friction_range"), dict) else None
    if not (isinstance(fr, list) and len(fr) == 2 and all(isinstance(v, float) and math.isfinite(v) for v in fr)
            and 0 < fr[0] < fr[1]):
        raise ParameterError(f"{path}: key 'choices.friction_range' must be [lo, hi] with 0 < lo < hi [N m s/rad], "
                             f"got {fr!r}")
    if not fr[0] <= b1 <= fr[1] or b1 != b3:
        raise ParameterError(f"{path}: choices friction_b1 = {b1}, friction_b3 = {b3} must be equal and inside "
                             f"friction_range {fr} (b1 and b3 move together)")
    rule = get(ch, "mu_cr_tolerance_rule", f"{path}: choices", kind=str)
    if rule != "leave-one-out":
        raise ParameterError(f"{path}: key 'choices.mu_cr_tolerance_rule' must be 'leave-one-out', got {rule!r}")
    gamma_d = get(ch, "Gamma_D", f"{path}: choices", positive=True, unit="kg m^2")
    return Params(apparatus, controller, trajectory, Choices(lin, agree, tuple(fr), rule, gamma_d), tuple(table2))


def validate(data_dir) -> Params:
    """What the Snakefile calls at DAG-build time."""
    try:
        return load(data_dir)
    except ParameterError as exc:
        msg = str(exc)
        path = str(Path(data_dir) / "parameters.yaml")
        raise ParameterError(msg if msg.startswith(path) or msg.startswith(str(data_dir)) else f"{path}: {msg}") from None
