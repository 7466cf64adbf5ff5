"""The sweep specification of the robustness Monte Carlo, loaded from
``data/robustness/montecarlo.yaml`` into frozen dataclasses, and the per-result options
(``robustness/montecarlo`` in ``workflow/config.yaml``) that override its defaults.

The default N (``Sweep.n_samples``) is not in montecarlo.yaml: it is the ``n_samples`` of
the robustness criterion, ``data/robustness/power.yaml`` (:mod:`replicate.robustness.power`),
computed there from a power calculation written before the run; montecarlo.yaml refuses an
``n_samples`` of its own, and an option ``n_samples`` (a cluster run) overrides it.

A bad file stops with a one-line :class:`~replicate.params.ParameterError` naming file,
key and problem (called by the Snakefile at DAG-build time through :func:`validate`).
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path

from replicate.params import ParameterError, check_keys, get, load_yaml
from replicate.robustness import power

__all__ = ["Distribution", "Plant", "ControllerSpec", "Sweep", "DISTRIBUTIONS", "load", "validate",
           "with_options", "FILE"]

FILE = "montecarlo.yaml"
DISTRIBUTIONS = ("lognormal", "uniform_rel", "uniform")
_DIST_KEYS = {"lognormal": ("sigma",), "uniform_rel": ("lo", "hi"), "uniform": ("lo", "hi")}


@dataclass(frozen=True)
class Distribution:
    """One perturbed parameter.

    ``lognormal``: nominal * exp(sigma z), z ~ N(0, 1); ``uniform_rel``: nominal * U(lo, hi);
    ``uniform``: U(lo, hi) in SI units, independent of the nominal value.
    """

    name: str
    dist: str
    sigma: float = 0.0
    lo: float = 0.0
    hi: float = 0.0
    unit: str = ""


@dataclass(frozen=True)
class Plant:
    name: str
    parameters: tuple  # of Distribution, sorted by name


@dataclass(frozen=True)
class ControllerSpec:
    """One swept controller: adapter module ``replicate.robustness.adapters.<adapter>``,
    its settings (JSON-able mapping, stored as sorted items), the plant it runs on."""

    name: str
    plant: str
    adapter: str
    label: str
    settings: tuple  # sorted (key, value) pairs
    #: the controller whose near-optimal set this one belongs to (``design_spread: true`` in
    #: montecarlo.yaml, issue 24); "" for a controller of the sweep itself. Members are
    #: evaluated like any controller and summarized only as their parent's design_spread.
    member_of: str = ""

    @property
    def settings_dict(self) -> dict:
        return dict(self.settings)


@dataclass(frozen=True)
class Sweep:
    n_samples: int
    n_shards: int
    seed: int
    plants: tuple  # of Plant
    controllers: tuple  # of ControllerSpec

    @property
    def swept(self) -> tuple:
        """The controllers of montecarlo.yaml, without the members of their near-optimal sets."""
        return tuple(c for c in self.controllers if not c.member_of)

    def plant(self, name: str) -> Plant:
        return {p.name: p for p in self.plants}[name]

    def fingerprint(self) -> str:
        """Hash of everything that determines the samples (not n_shards): shards from
        different sweeps are never merged."""
        doc = asdict(replace(self, n_shards=1))
        return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:16]


def _positive_int(doc, key, path, where, hi):
    return get(doc, key, f"{path}: {where}", kind=int, lo=1, hi=hi)


def _distribution(name, node, path, where) -> Distribution:
    if not isinstance(node, dict) or "dist" not in node:
        raise ParameterError(f"{path}: key '{where}' must be a mapping with 'dist'")
    dist = node["dist"]
    if dist not in DISTRIBUTIONS:
        raise ParameterError(f"{path}: key '{where}.dist' must be one of {', '.join(DISTRIBUTIONS)}, got {dist!r}")
    check_keys(node, ("dist", "unit", "reason") + _DIST_KEYS[dist], path, where)
    if not str(node.get("reason", "")).strip():
        raise ParameterError(f"{path}: key '{where}' needs a 'reason' (why this distribution)")
    kw = {k: get(node, k, f"{path}: {where}") for k in _DIST_KEYS[dist]}
    if dist == "lognormal" and not kw["sigma"] >= 0:
        raise ParameterError(f"{path}: key '{where}.sigma' must be non-negative, got {kw['sigma']}")
    if dist != "lognormal" and not kw["lo"] <= kw["hi"]:
        raise ParameterError(f"{path}: key '{where}': lo must not exceed hi, got [{kw['lo']}, {kw['hi']}]")
    if dist == "uniform_rel" and not kw["lo"] > 0:
        raise ParameterError(f"{path}: key '{where}.lo' must be positive (a factor of the nominal value)")
    return Distribution(name=name, dist=dist, unit=str(node.get("unit", "")), **kw)


def _settings(node, path, where) -> tuple:
    if not isinstance(node, dict):
        raise ParameterError(f"{path}: key '{where}.settings' must be a mapping")
    for k, v in node.items():
        if isinstance(v, float) and not math.isfinite(v) or not isinstance(v, (str, int, float, bool)):
            raise ParameterError(f"{path}: key '{where}.settings.{k}' must be a finite number, string or bool")
    return tuple(sorted(node.items()))


def load(data_dir) -> Sweep:
    """Load and validate ``data_dir/montecarlo.yaml``."""
    path = Path(data_dir) / FILE
    doc = load_yaml(path)
    check_keys(doc, ("sweep", "plants", "controllers"), path)
    for key in ("sweep", "plants", "controllers"):
        if key not in doc or not isinstance(doc[key], dict) or not doc[key]:
            raise ParameterError(f"{path}: key '{key}' must be a non-empty mapping")
    sw = doc["sweep"]
    if "n_samples" in sw:
        raise ParameterError(f"{path}: key 'sweep.n_samples': the default N is the criterion's "
                             f"({Path(data_dir) / power.FILE} criterion.n_samples, from its power calculation); "
                             f"a run's own N is the option robustness/montecarlo: n_samples")
    check_keys(sw, ("n_shards", "seed"), path, "sweep")
    n = power.load(data_dir).n_samples
    k = _positive_int(sw, "n_shards", path, "sweep", 10_000)
    seed = get(sw, "seed", f"{path}: sweep", kind=int, lo=0)
    plants = []
    for pname, pnode in doc["plants"].items():
        check_keys(pnode, ("source", "parameters"), path, f"plants.{pname}")
        params = pnode.get("parameters")
        if not isinstance(params, dict) or not params:
            raise ParameterError(f"{path}: key 'plants.{pname}.parameters' must be a non-empty mapping")
        plants.append(Plant(pname, tuple(_distribution(q, params[q], path, f"plants.{pname}.parameters.{q}")
                                         for q in sorted(params))))
    known = {p.name: p for p in plants}
    ctrls = []
    for cname, cnode in doc["controllers"].items():
        where = f"controllers.{cname}"
        check_keys(cnode, ("plant", "adapter", "label", "settings", "reason", "design_spread"), path, where)
        for key in ("plant", "adapter", "settings", "reason"):
            if key not in cnode:
                raise ParameterError(f"{path}: missing required key '{where}.{key}'")
        if cnode["plant"] not in known:
            raise ParameterError(f"{path}: key '{where}.plant': unknown plant {cnode['plant']!r} "
                                 f"(known: {', '.join(known)})")
        from replicate.robustness.adapters import NAMES
        from replicate.robustness.adapters import adapter as adapter_module

        if cnode["adapter"] not in NAMES:
            raise ParameterError(f"{path}: key '{where}.adapter': no adapter module "
                                 f"replicate.robustness.adapters.{cnode['adapter']} (known: {', '.join(NAMES)})")
        adapter = adapter_module(cnode["adapter"])
        settings = _settings(cnode["settings"], path, where)
        unknown = sorted(d.name for d in known[cnode["plant"]].parameters if d.name not in adapter.PARAMETERS)
        if unknown:
            raise ParameterError(f"{path}: key 'plants.{cnode['plant']}.parameters.{unknown[0]}': adapter "
                                 f"{cnode['adapter']} has no such parameter (known: {', '.join(adapter.PARAMETERS)})")
        try:
            adapter.check_settings(dict(settings))
        except ParameterError as exc:
            raise ParameterError(f"{path}: key '{where}.settings': {exc}") from None
        label = str(cnode.get("label", cname))
        ctrls.append(ControllerSpec(cname, cnode["plant"], cnode["adapter"], label, settings))
        ctrls += _members(cname, cnode, adapter, label, Path(data_dir).parent, path, where)
    return Sweep(n, k, seed, plants, tuple(ctrls))


def _members(cname, cnode, adapter, label, data_root, path, where) -> list:
    """The members of the controller's near-optimal set (``design_spread: true``), named
    ``<controller>__m<k>``: the adapter's ``spread_members``."""
    flag = cnode.get("design_spread", False)
    if not isinstance(flag, bool):
        raise ParameterError(f"{path}: key '{where}.design_spread' must be true or false, got {flag!r}")
    if not flag:
        return []
    fn = getattr(adapter, "spread_members", None)
    if fn is None:
        raise ParameterError(f"{path}: key '{where}.design_spread': adapter {cnode['adapter']} has no design spread")
    try:
        members = fn(data_root, dict(cnode["settings"]))
        for m in members:
            adapter.check_settings(m)
    except ParameterError as exc:
        raise ParameterError(f"{path}: key '{where}.design_spread': {exc}") from None
    return [ControllerSpec(f"{cname}__m{k}", cnode["plant"], cnode["adapter"], f"{label} (member {k})",
                           tuple(sorted(m.items())), member_of=cname) for k, m in enumerate(members)]


def with_options(sweep: Sweep, options: dict) -> Sweep:
    """The sweep with ``n_samples``, ``n_shards``, ``seed`` from the result's options
    (``workflow/config.yaml``: ``options: {robustness/montecarlo: {...}}``), and only the
    ``controllers`` named there (in montecarlo.yaml order) when that list is given."""
    keys = ("n_samples", "n_shards", "seed", "controllers")
    unknown = sorted(set(options) - set(keys))
    if unknown:
        raise ParameterError(f"options robustness/montecarlo: unknown key '{unknown[0]}' (allowed: {', '.join(keys)})")
    out = replace(sweep, **{k: int(options[k]) for k in keys[:3] if k in options})
    if "controllers" in options:
        names = list(options["controllers"])
        known = [c.name for c in sweep.controllers if not c.member_of]
        bad = [n for n in names if n not in known]
        if bad or not names:
            raise ParameterError(f"options robustness/montecarlo: key 'controllers': unknown controller "
                                 f"{bad[0] if bad else '(empty list)'!r} (known: {', '.join(known)})")
        out = replace(out, controllers=tuple(c for c in sweep.controllers
                                             if c.name in names or c.member_of in names))
    return out


def validate(data_dir) -> Sweep:
    """What the Snakefile calls at DAG-build time."""
    return load(data_dir)
