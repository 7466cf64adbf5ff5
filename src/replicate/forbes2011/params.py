"""Parameters of the single-link manipulator of Forbes & Damaren 2011 (Table 1, Secs. 3.2
and 5) and the choices the paper leaves open, as frozen dataclasses loaded from
``data/forbes2011/parameters.yaml``.

Bad values stop with a one-line :class:`~replicate.params.ParameterError` naming file and key.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

from replicate.params import ParameterError, check_keys, get, load_yaml, near_optimal, require_nonnegative, require_positive

__all__ = ["Link", "Weights", "Discretization", "OptimizerOptions", "Robustness", "RitzDesign", "Family", "Params",
           "load", "validate", "BASES", "NORMALIZATIONS", "CHANNELS", "PAPER_CHANNELS"]

BASES = ("clamped_tip_mass", "clamped_free")
NORMALIZATIONS = ("tip_unit", "mass")
#: disturbance/noise channels of the model (model.generalized_plant) and their intensity
CHANNELS = {"torque": "sigma_1", "rate_noise": "sigma_2", "position_noise": "sigma_3", "tip_force": "sigma_4"}
#: the channels of the paper (Sec. 4: hub torque disturbance w1, sensor noise w2 on the measurements)
PAPER_CHANNELS = ("torque", "rate_noise", "position_noise")


@dataclass(frozen=True)
class Link:
    """Euler-Bernoulli link on a hub with a tip mass (Table 1).

    L [m], m [kg] (uniform link mass), E [Pa], I [m^4], J_hub [kg m^2], m_tip [kg].
    """

    L: float
    m: float
    E: float
    I: float  # noqa: E741 (the paper's symbol)
    J_hub: float
    m_tip: float

    def __post_init__(self):
        require_positive("link", {k: getattr(self, k) for k in ("L", "m", "E", "I", "J_hub")})
        require_nonnegative("link", {"m_tip": self.m_tip})

    @property
    def EI(self) -> float:
        """Bending stiffness [N m^2]."""
        return self.E * self.I

    @property
    def rho(self) -> float:
        """Linear density [kg/m]."""
        return self.m / self.L

    def scaled(self, tip_mass: float = 1.0, EI: float = 1.0) -> "Link":
        """The link with its tip mass and its stiffness multiplied (robustness studies)."""
        return replace(self, m_tip=self.m_tip * tip_mass, E=self.E * EI)


@dataclass(frozen=True)
class Weights:
    """Scalars of B1, D21, C1, D12 of eq. (4) (see parameters.yaml 'weights'): hub-torque
    disturbance sigma_1, rate noise sigma_2, position noise sigma_3 (0: channel absent),
    tip-force disturbance sigma_4 (0: absent); tip position c_p, tip rate c_v, control r."""

    sigma_1: float
    sigma_2: float
    c_p: float
    c_v: float
    r: float
    sigma_3: float = 0.0
    sigma_4: float = 0.0

    def __post_init__(self):
        require_positive("weights", {k: getattr(self, k) for k in ("sigma_1", "sigma_2", "c_p", "c_v", "r")})
        require_nonnegative("weights", {k: getattr(self, k) for k in ("sigma_3", "sigma_4")})


@dataclass(frozen=True)
class Discretization:
    basis: str = "clamped_tip_mass"
    n_elastic: int = 2
    normalization: str = "tip_unit"
    quadrature_points: int = 200

    def __post_init__(self):
        if self.basis not in BASES:
            raise ParameterError(f"choices: 'basis' must be one of {', '.join(BASES)}, got {self.basis!r}")
        if self.normalization not in NORMALIZATIONS:
            raise ParameterError(f"choices: 'normalization' must be one of {', '.join(NORMALIZATIONS)}, "
                                 f"got {self.normalization!r}")
        if not (isinstance(self.n_elastic, int) and 1 <= self.n_elastic <= 12):
            raise ParameterError(f"choices: 'n_elastic' must be an integer in 1..12, got {self.n_elastic!r}")
        if not (isinstance(self.quadrature_points, int) and self.quadrature_points >= 20):
            raise ParameterError(f"choices: 'quadrature_points' must be an integer >= 20, got {self.quadrature_points!r}")


@dataclass(frozen=True)
class OptimizerOptions:
    omega_lo: float
    omega_hi: float
    per_decade: int
    spr_margin: float
    ftol: float
    maxiter: int


@dataclass(frozen=True)
class Robustness:
    tip_mass_factor: float
    map_tip_mass: tuple
    map_EI: tuple
    map_points: int
    t_final: float
    dt: float


@dataclass(frozen=True)
class DesignSpread:
    """parameters.yaml 'design_spread' (issue 24): which searched designs get a set of
    near-optimal members, how many, the start perturbation, the J2 band and the seed."""

    designs: tuple
    members: int
    sigma: float
    band: float
    seed: int
    claim_design: str


#: the designs a design spread can be computed for, and the claim_design readings
SPREAD_DESIGNS = ("table2_n5", "third_order", "full_order")
CLAIM_DESIGNS = ("worst", "reported")


@dataclass(frozen=True)
class RitzDesign:
    """One printed row of Table 2: order n, J2, Kp, a [1/s], h (n values)."""

    n: int
    J2: float
    Kp: float
    a: float
    h: tuple


@dataclass(frozen=True)
class Family:
    """A weight family (parameters.yaml 'families.sets'): its channels and fitted weights."""

    name: str
    channels: tuple
    weights: Weights


@dataclass(frozen=True)
class Params:
    link: Link
    mu: float
    rho0: float
    rhodot0: float
    disc: Discretization
    premise_damping: float
    weights: Weights
    calibration_starts: int
    calibration_seed: int
    optimizer: OptimizerOptions
    robustness: Robustness
    table2: tuple
    table1_extra: dict = None  # h, w, m_hub [m, m, kg]: printed, not used by the model
    full_order_start: tuple = ()  # [log q, log r, log qc, log Kp] of the Sec. 5.3 optimization
    families: tuple = ()  # Family, in file order
    primary: str = ""  # name of the primary family (its weights are ``weights``)
    design_spread: DesignSpread = None
    full_order_eq7_starts: dict = None  # {family: [log q, log r, log qc, log Kp]}: further eq. (7) starts

    def family(self, name: str) -> Family:
        """The family called ``name``."""
        for f in self.families:
            if f.name == name:
                return f
        raise KeyError(name)


def _sec(doc, key, path, allowed):
    if key not in doc:
        raise ParameterError(f"{path}: missing required key '{key}'")
    check_keys(doc[key], allowed, path, key)
    return doc[key]


def _range(doc, key, path):
    node = doc.get(key)
    v = node.get("value") if isinstance(node, dict) else node
    if not (isinstance(v, list) and len(v) == 2 and all(isinstance(x, (int, float)) and x > 0 for x in v)
            and v[0] < v[1]):
        raise ParameterError(f"{path}: key '{key}' must be [lo, hi] with 0 < lo < hi, got {v!r}")
    return tuple(float(x) for x in v)


def _start(doc, path):
    node = doc.get("full_order_start")
    v = node.get("value") if isinstance(node, dict) else node
    if not (isinstance(v, list) and v and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                               and math.isfinite(x) and abs(x) <= 12 for x in v)):
        raise ParameterError(f"{path}: key 'full_order_start' must be a list of finite log values in [-12, 12]")
    return tuple(float(x) for x in v)


def _eq7_starts(doc, path, families, n) -> dict:
    """``full_order_eq7_starts``: {family of 'families.sets': start of ``n`` finite log values in [-12, 12]}."""
    node = doc.get("full_order_eq7_starts")
    v = node.get("value") if isinstance(node, dict) else node
    names = [f.name for f in families]
    if not isinstance(v, dict):
        raise ParameterError(f"{path}: key 'full_order_eq7_starts' must map weight families to starts, got {v!r}")
    out = {}
    for name, x in v.items():
        if name not in names:
            raise ParameterError(f"{path}: key 'full_order_eq7_starts' names {name!r}, not a family of 'families.sets'")
        if not (isinstance(x, list) and len(x) == n and all(
                isinstance(y, (int, float)) and not isinstance(y, bool) and math.isfinite(y) and abs(y) <= 12
                for y in x)):
            raise ParameterError(f"{path}: key 'full_order_eq7_starts.{name}' must be {n} finite log values in "
                                 "[-12, 12] (as full_order_start)")
        out[str(name)] = tuple(float(y) for y in x)
    return out


def _design_spread(doc, path) -> DesignSpread:
    d = _sec(doc, "design_spread", path, ("designs", "members", "sigma", "band", "seed", "claim_design"))
    p = f"{path}: design_spread"
    node = d.get("designs")
    v = node.get("value") if isinstance(node, dict) else node
    if not (isinstance(v, list) and v and all(x in SPREAD_DESIGNS for x in v) and len(set(v)) == len(v)):
        raise ParameterError(f"{path}: key 'design_spread.designs' must be a list of distinct designs from "
                             f"{', '.join(SPREAD_DESIGNS)}, got {v!r}")
    claim = get(d, "claim_design", p, kind=str)
    if claim not in CLAIM_DESIGNS:
        raise ParameterError(f"{path}: key 'design_spread.claim_design' must be one of {', '.join(CLAIM_DESIGNS)}, "
                             f"got {claim!r}")
    return DesignSpread(tuple(v), get(d, "members", p, kind=int, lo=1, hi=100), get(d, "sigma", p, positive=True),
                        get(d, "band", p, positive=True), get(d, "seed", p, kind=int, lo=0), claim)


def _families(doc, path):
    """'families': criterion, primary, sets {name: {channels, reason, weights}}."""
    fam = _sec(doc, "families", path, ("criterion", "primary", "sets"))
    p = f"{path}: families"
    if not isinstance(fam.get("criterion"), str) or not fam["criterion"].strip():
        raise ParameterError(f"{p}: key 'criterion' must be a non-empty text (the primary's criterion)")
    sets = fam.get("sets")
    if not isinstance(sets, dict) or len(sets) < 2:
        raise ParameterError(f"{p}: key 'sets' must map at least two family names to their channels and weights")
    out = []
    for name, node in sets.items():
        q = f"{p}.sets.{name}"
        if not isinstance(node, dict):
            raise ParameterError(f"{q}: must be a mapping with channels, reason, weights")
        check_keys(node, ("channels", "reason", "weights"), path, f"families.sets.{name}")
        ch = node.get("channels")
        if not (isinstance(ch, list) and ch and all(isinstance(c, str) for c in ch)):
            raise ParameterError(f"{q}: key 'channels' must be a non-empty list of channel names")
        bad = [c for c in ch if c not in CHANNELS]
        if bad:
            raise ParameterError(f"{q}: key 'channels' names {bad[0]!r}, not a channel of the model "
                                 f"({', '.join(CHANNELS)})")
        if "torque" not in ch or "rate_noise" not in ch:
            raise ParameterError(f"{q}: key 'channels' must contain torque and rate_noise (sigma_1, sigma_2 > 0)")
        w = node.get("weights")
        allowed = ("c_p", "c_v", "r") + tuple(CHANNELS[c] for c in ch)
        if not isinstance(w, dict):
            raise ParameterError(f"{q}: key 'weights' must be a mapping")
        extra = [k for k in w if k not in allowed]
        if extra:
            raise ParameterError(f"{q}: key 'weights.{extra[0]}' is not a weight of this family's channels "
                                 f"({', '.join(allowed)})")
        vals = {k: get(w, k, f"{q}: weights", positive=True) for k in allowed}
        out.append(Family(str(name), tuple(ch), Weights(vals["sigma_1"], vals["sigma_2"], vals["c_p"], vals["c_v"],
                                                        vals["r"], sigma_3=vals.get("sigma_3", 0.0),
                                                        sigma_4=vals.get("sigma_4", 0.0))))
    prim = get(fam, "primary", p, kind=str)
    if prim not in sets:
        raise ParameterError(f"{p}: key 'primary' names {prim!r}, not a family of 'sets' ({', '.join(sets)})")
    return tuple(out), prim


def load(data_dir) -> Params:
    """Load and validate ``parameters.yaml`` from ``data_dir``."""
    path = Path(data_dir) / "parameters.yaml"
    doc = load_yaml(path)
    check_keys(doc, ("link", "control", "choices", "families", "calibration", "optimizer", "robustness", "table2",
                     "full_order_start", "full_order_eq7_starts", "design_spread", "near_optimal"), path)
    near_optimal(doc, path)  # validated here; read by the code that draws the set
    lk = _sec(doc, "link", path, ("L", "m", "E", "h", "w", "I", "m_hub", "J_hub", "m_tip"))
    p = f"{path}: link"
    vals = {k: get(lk, k, p, positive=True) for k in ("L", "m", "E", "h", "w", "I", "J_hub")}
    m_tip = get(lk, "m_tip", p, nonnegative=True)
    get(lk, "m_hub", p, nonnegative=True)
    if abs(vals["h"] * vals["w"] ** 3 / 12 - vals["I"]) > 1e-3 * vals["I"]:
        raise ParameterError(f"{path}: key 'link.I' = {vals['I']} differs from h w^3/12 = "
                             f"{vals['h'] * vals['w'] ** 3 / 12}")
    link = Link(vals["L"], vals["m"], vals["E"], vals["I"], vals["J_hub"], m_tip)
    c = _sec(doc, "control", path, ("mu", "rho0", "rhodot0"))
    mu = get(c, "mu", f"{path}: control", lo=0.0, hi=1.0)
    ch = _sec(doc, "choices", path, ("basis", "n_elastic", "normalization", "quadrature_points", "premise_damping"))
    pc = f"{path}: choices"
    disc = Discretization(get(ch, "basis", pc, kind=str), get(ch, "n_elastic", pc, kind=int),
                          get(ch, "normalization", pc, kind=str), get(ch, "quadrature_points", pc, kind=int))
    families, primary = _families(doc, path)
    weights = next(f.weights for f in families if f.name == primary)
    cal = _sec(doc, "calibration", path, ("starts", "seed"))
    o = _sec(doc, "optimizer", path, ("omega_lo", "omega_hi", "per_decade", "spr_margin", "ftol", "maxiter"))
    po = f"{path}: optimizer"
    opt = OptimizerOptions(get(o, "omega_lo", po, positive=True), get(o, "omega_hi", po, positive=True),
                           get(o, "per_decade", po, kind=int, lo=1, hi=1000), get(o, "spr_margin", po, nonnegative=True),
                           get(o, "ftol", po, positive=True), get(o, "maxiter", po, kind=int, lo=1, hi=100000))
    if not opt.omega_lo < opt.omega_hi:
        raise ParameterError(f"{path}: key 'optimizer.omega_lo' must be below 'omega_hi'")
    r = _sec(doc, "robustness", path, ("tip_mass_factor", "map_tip_mass", "map_EI", "map_points", "t_final", "dt"))
    pr = f"{path}: robustness"
    rob = Robustness(get(r, "tip_mass_factor", pr, positive=True), _range(r, "map_tip_mass", pr),
                     _range(r, "map_EI", pr), get(r, "map_points", pr, kind=int, lo=2, hi=200),
                     get(r, "t_final", pr, positive=True), get(r, "dt", pr, positive=True))
    t2 = _sec(doc, "table2", path, ("source", "rows"))
    rows = t2.get("rows")
    if not isinstance(rows, list) or not rows:
        raise ParameterError(f"{path}: key 'table2.rows' must be a non-empty list")
    table2 = []
    for i, row in enumerate(rows):
        where = f"{path}: key 'table2.rows[{i}]'"
        if not isinstance(row, dict) or set(row) != {"n", "J2", "Kp", "a", "h"}:
            raise ParameterError(f"{where} must have keys n, J2, Kp, a, h")
        n = get(row, "n", where, kind=int, lo=1, hi=10)
        get(row, "J2", where, positive=True)
        get(row, "Kp", where, positive=True)
        get(row, "a", where, positive=True)
        h = row["h"]
        if not (isinstance(h, list) and len(h) == n and all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in h)):
            raise ParameterError(f"{where}: 'h' must be a list of n = {n} finite numbers")
        table2.append(RitzDesign(int(row["n"]), float(row["J2"]), float(row["Kp"]), float(row["a"]),
                                 tuple(float(x) for x in h)))
    return Params(link, mu, get(c, "rho0", f"{path}: control"), get(c, "rhodot0", f"{path}: control"), disc,
                  get(ch, "premise_damping", pc, lo=0.0, hi=1.0), weights,
                  get(cal, "starts", f"{path}: calibration", kind=int, lo=1, hi=10000),
                  get(cal, "seed", f"{path}: calibration", kind=int, lo=0), opt, rob, tuple(table2),
                  {"h": vals["h"], "w": vals["w"], "m_hub": get(lk, "m_hub", p, nonnegative=True)},
                  _start(doc, path), families, primary, _design_spread(doc, path),
                  _eq7_starts(doc, path, families, len(_start(doc, path))))


def validate(data_dir) -> Params:
    """What the Snakefile calls at DAG-build time for the single-link ``parameters.yaml`` (the
    two-link ``twolink.yaml`` is :func:`replicate.forbes2011.twolink.params.validate`; both are
    named in the package's ``PAPER.parameter_modules``, so a single-link job never loads the two-link
    code)."""
    try:
        params = load(data_dir)
    except ParameterError as exc:
        msg = str(exc)
        path = str(Path(data_dir) / "parameters.yaml")
        raise ParameterError(msg if msg.startswith(path) or msg.startswith(str(data_dir)) else f"{path}: {msg}") from None
    return params
