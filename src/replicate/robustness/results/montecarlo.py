"""The robustness Monte Carlo: for each controller, N sampled plants, the largest real
part of the closed-loop poles (``alpha`` [1/s], stable iff < 0) and the paper's cost.

The samples are cut into K shards (``robustness_shard`` rules, one job each, on a
cluster through the Slurm profile) and merged by ``compute`` (the ``robustness_aggregate``
rule). Sample i (i = -1: the nominal plant) goes to shard (i + 1) mod K, for every
controller; the plant of sample i is drawn from generators seeded by (seed, plant, i,
parameter) alone (:mod:`replicate.robustness.sampling`), and each sample is evaluated on
its own inside its stack (:mod:`replicate.robustness.batch`), so the merged columns, the
summary and the log are identical for any K and on any machine. ``compute`` without shard
files evaluates every sample in-process (K = 1).

A shard evaluates in stacks of at most :data:`CHUNK` samples: per plant, the sampled
parameters as arrays and the stacked perturbed plants (shared by the controllers of that
plant), then per controller the stacked closed loops, one ``numpy.linalg.eigvals`` call and
the batched cost (adapters' ``evaluate_batch``). :func:`evaluate_reference` is the
per-sample loop through the papers' models (adapters' ``evaluate``), kept to test and
time the batched path against.

Summary values, per controller ``<c>``: ``<c>_n``, ``<c>_n_stable``, ``<c>_p_stable``
with its 95% Wilson interval ``<c>_p_stable_lo``/``_hi`` (a description of the data), and
the one-sided exact (Clopper-Pearson) bounds the robustness rows decide on,
``<c>_p_stable_lower``/``_upper``, each at confidence 1 - alpha/m of the criterion
(data/robustness/power.yaml, :mod:`replicate.robustness.power`: 0.995); ``<c>_alpha_{min,median,max}``
[1/s]; over the stable samples ``<c>_cost_{median,p95,max}`` (null if none is stable);
the unperturbed plant's ``<c>_nominal_{alpha,cost,stable}``; and ``controllers`` (the
sweep order). A controller with ``design_spread: true`` (a searched optimum in a flat
valley, issue 24) also has ``<c>_design_spread``: ``{statistic: [lo, hi]}`` over the
members of its near-optimal set (:data:`SPREAD_STATISTICS`; each member a controller
``<c>__m<k>`` of the sweep, evaluated on the same plants, summarized only there). The
``samples`` log (time axis: the sample index, metadata ``time.time_axis = sample index``:
sample ``i`` at ``log_time`` = epoch + ``i`` s, so ``read_log``'s ``log_time`` / 1e9 is ``i``;
docs/formats.md) has one topic
``/<plant>`` per plant, one message per sample with the sampled parameters ``plant_<q>``
and, for every controller ``<c>`` of that plant, ``<c>_alpha``, ``<c>_cost`` (null when
unstable) and ``<c>_stable`` (a topic per plant rather than per controller: a quarter of
the messages, which is most of the time of writing the log at large N).
"""
from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness import params as rparams
from replicate.robustness import power
from replicate.robustness.adapters import adapter
from replicate.robustness.sampling import draw, draws

__all__ = ["SHARDS_ENV", "CHUNK", "draw", "draws", "shard_samples", "Sweeper", "evaluate", "evaluate_reference",
           "run_shard", "write_shard", "read_shards", "merge", "summarize", "compute", "wilson", "design_spread",
           "SPREAD_STATISTICS", "SAMPLE_INDEX"]

#: The ``time_axis`` of the ``samples`` log (its metadata record ``time``): message ``i`` is
#: sample ``i``, at ``log_time`` = epoch + ``i`` s.
SAMPLE_INDEX = "sample index"
#: Space-separated shard files for ``compute`` to merge (set by the aggregate rule).
SHARDS_ENV = "REPLICATE_ROBUSTNESS_SHARDS"
#: the largest stack of samples evaluated at once (memory: a two-link full-order stack of
#: 2048 complex 24 x 24 eigenvector matrices is 19 MB)
CHUNK = 2048
_Z95 = 1.959963984540054


def shard_samples(sweep: rparams.Sweep, k: int, K: int) -> np.ndarray:
    """Sample indices of shard ``k`` of ``K``: i in -1 .. N-1 with (i + 1) mod K = k (every
    controller; the nominal plant, i = -1, is shard 0's)."""
    if not (isinstance(K, int) and K >= 1 and isinstance(k, int) and 0 <= k < K):
        raise ParameterError(f"shard {k} of {K}: need 0 <= k < K")
    return np.arange(-1 + k, sweep.n_samples, K, dtype=np.int64)


class Sweeper:
    """Adapter contexts, set up once per process (a controller design is not per sample),
    and the nominal parameters of each plant (every controller of a plant must agree)."""

    def __init__(self, sweep, data_root, results_root=None):
        self.sweep, self.root, self._ctx = sweep, Path(data_root), {}
        self.results = None if results_root is None else Path(results_root)

    def get(self, c: int):
        if c not in self._ctx:
            spec = self.sweep.controllers[c]
            mod = adapter(spec.adapter)
            self._ctx[c] = (mod, mod.setup(self.root, spec.settings_dict, self.results))
        return self._ctx[c]

    def nominals(self) -> dict:
        """``{plant: nominal parameters}`` (ComputeError if two controllers of a plant disagree)."""
        from replicate.runtime.result import ComputeError

        out = {}
        for c, spec in enumerate(self.sweep.controllers):
            mod, ctx = self.get(c)
            nom = mod.nominal(ctx)
            if out.setdefault(spec.plant, nom) != nom:
                raise ComputeError(f"controllers of plant {spec.plant} disagree on its nominal parameters")
        return out


def _columns(sweep, samples, nominals) -> dict:
    return {p.name: draws(p, nominals[p.name], sweep.seed, samples) for p in sweep.plants if p.name in nominals}


def evaluate(sweep: rparams.Sweep, sweeper: Sweeper, samples, chunk: int = CHUNK) -> dict:
    """The batched evaluation of ``samples`` (indices, -1 the nominal) for every controller.

    Returns ``{"samples": [...], "plants": {plant: {q: [...]}}, "controllers": {c: {"alpha",
    "cost"}}}`` as arrays (cost NaN where the loop is unstable)."""
    samples = np.asarray(samples, dtype=np.int64)
    nominals = sweeper.nominals()
    plants = _columns(sweep, samples, nominals)
    out = {c.name: {"alpha": np.empty(samples.size), "cost": np.empty(samples.size)} for c in sweep.controllers}
    for s in range(0, samples.size, chunk):
        sl = slice(s, min(s + chunk, samples.size))
        shared = {}
        for c, spec in enumerate(sweep.controllers):
            mod, ctx = sweeper.get(c)
            P = {q: v[sl] for q, v in plants[spec.plant].items()}
            key = (spec.adapter, mod.plant_key(ctx))
            if key not in shared:
                shared[key] = mod.plant_batch(ctx, P)
            b = mod.evaluate_batch(ctx, shared[key], P)
            out[spec.name]["alpha"][sl], out[spec.name]["cost"][sl] = b.alpha, b.cost
    return {"samples": samples, "plants": plants, "controllers": out}


def evaluate_reference(sweep: rparams.Sweep, sweeper: Sweeper, samples) -> dict:
    """:func:`evaluate` one sample at a time through the papers' models (adapters'
    ``evaluate``): the reference the batched path is tested and timed against."""
    samples = np.asarray(samples, dtype=np.int64)
    nominals = sweeper.nominals()
    plants = _columns(sweep, samples, nominals)
    out = {}
    for c, spec in enumerate(sweep.controllers):
        mod, ctx = sweeper.get(c)
        cols = plants[spec.plant]
        ev = [mod.evaluate(ctx, {q: float(v[j]) for q, v in cols.items()}) for j in range(samples.size)]
        out[spec.name] = {"alpha": np.array([e.alpha for e in ev]),
                          "cost": np.array([np.nan if e.cost is None else e.cost for e in ev])}
    return {"samples": samples, "plants": plants, "controllers": out}


def _jsonable(cols: dict) -> dict:
    def f(a):
        return [None if not math.isfinite(x) else x for x in np.asarray(a, dtype=float).tolist()]

    return {"samples": np.asarray(cols["samples"]).tolist(),
            "plants": {p: {q: f(v) for q, v in d.items()} for p, d in cols["plants"].items()},
            "controllers": {c: {k: f(v) for k, v in d.items()} for c, d in cols["controllers"].items()}}


def run_shard(sweep: rparams.Sweep, data_root, k: int, K: int, results_root=None) -> dict:
    """Evaluate shard ``k`` of ``K``; a JSON-able dict (columns + the sweep's fingerprint).
    ``results_root``: the ``results/`` tree adapters read the controllers from."""
    from replicate.runtime.result import ComputeError

    cols = evaluate(sweep, Sweeper(sweep, data_root, results_root), shard_samples(sweep, k, K))
    for c, d in cols["controllers"].items():
        if not np.all(np.isfinite(d["alpha"])):
            raise ComputeError(f"controller {c}: non-finite alpha")
    return dict(_jsonable(cols), fingerprint=sweep.fingerprint(), shard=k, n_shards=K)


def write_shard(path, shard: dict, provenance: dict) -> None:
    """Shard file: columns as JSON (floats round-trip exactly; null = NaN), provenance beside them."""
    from replicate.io.tables import write_json

    write_json(path, dict(shard, provenance=provenance))


def read_shards(paths) -> list[dict]:
    from replicate.runtime.result import ComputeError

    out = []
    for p in paths:
        try:
            out.append(json.loads(Path(p).read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            raise ComputeError(f"shard {p}: unreadable ({type(exc).__name__}: {exc})") from None
    return out


def merge(sweep: rparams.Sweep, shards: list[dict]) -> dict:
    """The shards' columns in sample order -1 .. N-1: every sample exactly once, same sweep,
    same controllers and plants, or ComputeError."""
    from replicate.runtime.result import ComputeError

    fp = sweep.fingerprint()
    names = [c.name for c in sweep.controllers]
    plants = sorted({c.plant for c in sweep.controllers})
    seen = {}
    for s in shards:
        if s.get("fingerprint") != fp:
            raise ComputeError(f"shard {s.get('shard')} of {s.get('n_shards')} was computed for another sweep "
                               f"(fingerprint {s.get('fingerprint')}, config gives {fp}); rerun the shards")
        try:
            if sorted(s["controllers"]) != sorted(names) or sorted(s["plants"]) != plants:
                raise ComputeError(f"shard {s.get('shard')}: controllers or plants differ from the sweep's")
            for j, i in enumerate(s["samples"]):
                if i in seen:
                    raise ComputeError(f"sample {i} appears in two shards")
                seen[i] = (s, j)
        except (KeyError, TypeError) as exc:
            raise ComputeError(f"shard {s.get('shard')}: malformed ({type(exc).__name__}: {exc})") from None
    want = range(-1, sweep.n_samples)
    missing = [i for i in want if i not in seen]
    if missing or len(seen) != sweep.n_samples + 1:
        raise ComputeError(f"shards cover {len(seen)} of {sweep.n_samples + 1} samples (first missing: {missing[:1]})")

    def col(get):
        return np.array([np.nan if (v := get(*seen[i])) is None else v for i in want], dtype=float)

    return {"samples": np.arange(-1, sweep.n_samples),
            "plants": {p: {q: col(lambda s, j, p=p, q=q: s["plants"][p][q][j]) for q in shards[0]["plants"][p]}
                       for p in plants},
            "controllers": {c: {k: col(lambda s, j, c=c, k=k: s["controllers"][c][k][j]) for k in ("alpha", "cost")}
                            for c in names}}


def wilson(k: int, n: int) -> tuple[float, float]:
    """95% Wilson score interval of a binomial proportion k/n."""
    if n == 0:
        return (0.0, 1.0)
    p, z2 = k / n, _Z95**2
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = _Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (0.0 if k == 0 else max(0.0, centre - half), 1.0 if k == n else min(1.0, centre + half))


#: the statistics a design spread reports (:func:`design_spread`)
SPREAD_STATISTICS = ("p_stable", "p_stable_lo", "p_stable_hi", "p_stable_lower", "p_stable_upper", "alpha_min", "alpha_median", "alpha_max",
                     "cost_median", "cost_p95", "cost_max", "nominal_cost")


def _statistics(d: dict, n: int, level: float) -> dict:
    """One controller's statistics from its merged columns (sample -1: the nominal plant);
    ``level``: the level of each one-sided Clopper-Pearson bound (the criterion's alpha/m)."""
    alpha, cost = d["alpha"][1:], d["cost"][1:]
    stable = alpha < 0
    good = cost[stable & np.isfinite(cost)]
    ns = int(stable.sum())
    lo, hi = wilson(ns, n)
    nom_cost = d["cost"][0]
    return {"n_stable": ns, "p_stable": ns / n, "p_stable_lo": lo, "p_stable_hi": hi,
            "p_stable_lower": power.lower(ns, n, level), "p_stable_upper": power.upper(ns, n, level),
            "alpha_min": float(alpha.min()), "alpha_median": float(np.median(alpha)), "alpha_max": float(alpha.max()),
            "cost_median": float(np.median(good)) if good.size else None,
            "cost_p95": float(np.quantile(good, 0.95)) if good.size else None,
            "cost_max": float(good.max()) if good.size else None,
            "nominal_alpha": float(d["alpha"][0]),
            "nominal_cost": float(nom_cost) if np.isfinite(nom_cost) else None,
            "nominal_stable": bool(d["alpha"][0] < 0)}


def design_spread(stats: list) -> dict:
    """``{statistic: [lo, hi]}`` over the members' :func:`_statistics` (issue 24); a statistic
    that is null for some member is ``[null, null]``."""
    out = {}
    for k in SPREAD_STATISTICS:
        vals = [s[k] for s in stats]
        out[k] = [None, None] if any(x is None for x in vals) else [float(min(vals)), float(max(vals))]
    return out


def summarize(sweep: rparams.Sweep, cols: dict, level: float):
    """Summary values, units and the ``samples`` Series from merged columns (no adapter is
    set up here: the nominal plant is sample -1); ``level``: the level of each one-sided
    bound ``_p_stable_lower``/``_upper`` (:attr:`replicate.robustness.power.Criterion.alpha`)."""
    from replicate.io.mcaplog import topic_name
    from replicate.runtime.result import Series, Values

    v = Values()
    v.add("controllers", [c.name for c in sweep.swept],
          "names of the swept controllers, in order")
    n = sweep.n_samples
    channels, field_units, notes = {}, {}, {}
    for plant in sweep.plants:
        if plant.name in cols["plants"]:
            channels[topic_name(plant.name)] = {f"plant_{q}": a[1:] for q, a in cols["plants"][plant.name].items()}
            # a pure number ("" in data/robustness/montecarlo.yaml) is "1" in a log's schema
            field_units.update({f"plant_{d.name}": d.unit or "1" for d in plant.parameters})
    stats = {spec.name: _statistics(cols["controllers"][spec.name], n, level) for spec in sweep.controllers}
    for spec in sweep.controllers:
        if spec.member_of:
            continue
        mod = adapter(spec.adapter)
        d = cols["controllers"][spec.name]
        alpha, cost = d["alpha"][1:], d["cost"][1:]
        stable = alpha < 0
        st = stats[spec.name]
        p, cu = spec.name, mod.COST_UNIT
        over = f"{mod.COST} [{cu}]; over the stable samples, null if none"
        v.add(f"{p}_n", n, "samples")
        v.add(f"{p}_n_stable", st["n_stable"], "samples")
        v.update({f"{p}_{k}": st[k] for k in ("p_stable", "p_stable_lo", "p_stable_hi")}, "")
        v.update({f"{p}_{k}": st[k] for k in ("p_stable_lower", "p_stable_upper")},
                 f"one-sided Clopper-Pearson bound at confidence {1 - level:.6g} (data/robustness/power.yaml)")
        v.update({f"{p}_{k}": st[k] for k in ("alpha_min", "alpha_median", "alpha_max")}, "1/s")
        v.update({f"{p}_{k}": st[k] for k in ("cost_median", "cost_p95", "cost_max")}, over)
        v.add(f"{p}_nominal_alpha", st["nominal_alpha"], "1/s")
        v.add(f"{p}_nominal_cost", st["nominal_cost"], f"{mod.COST} [{cu}]; null if unstable")
        v.add(f"{p}_nominal_stable", st["nominal_stable"], "bool")
        members = [c.name for c in sweep.controllers if c.member_of == p]
        if members:
            v.add(f"{p}_design_spread", design_spread([stats[m] for m in members]),
                  f"{{statistic: [lo, hi] over the {len(members)} members of the near-optimal set (member 0: this "
                  f"design; results/forbes2011/design_spread): p_stable, p_stable_lo, p_stable_hi, p_stable_lower, "
                  f"p_stable_upper [-], alpha_* "
                  f"[1/s], cost_* and nominal_cost [{mod.COST} {cu}]; null: undefined for some member}}")
        channels[topic_name(spec.plant)].update({f"{p}_alpha": alpha, f"{p}_cost": cost,
                                                 f"{p}_stable": stable.astype(float)})
        field_units.update({f"{p}_alpha": "1/s", f"{p}_cost": "1" if cu in ("", "-") else cu, f"{p}_stable": "1"})
        notes.update({f"{p}_alpha": "spectral abscissa of the closed loop (stable: < 0)",
                      f"{p}_cost": f"{mod.COST} [{cu}]; null if unstable", f"{p}_stable": "1 if alpha < 0, else 0"})
    series = Series("samples", np.arange(n, dtype=float), channels, units=field_units, descriptions=notes,
                    time_axis=SAMPLE_INDEX,
                    solver={"method": "eigenvalues of the stacked closed-loop matrices; costs per adapter docstring",
                            "seed": sweep.seed, "n_samples": n})
    return v, series


def compute(options: dict, data_dir: Path, results_root=None):
    """The sweep: merge the shard files named by ``$REPLICATE_ROBUSTNESS_SHARDS`` (the
    aggregate rule), or run every sample here when it is unset.

    Parameters
    ----------
    options : dict
        ``n_samples``, ``n_shards``, ``seed`` (override ``montecarlo.yaml``) and
        ``controllers`` (a subset of the swept controllers)
        (:func:`replicate.robustness.params.with_options`).
    data_dir : Path
        ``data/robustness/``: ``montecarlo.yaml`` (controllers, parameter distributions);
        the controllers' own papers' data are read from beside it.
    results_root : Path, optional
        The run's ``results/`` tree the controllers are read from when there are no shard
        files (default: ``results/`` beside ``data/``; ``python -m replicate compute`` passes
        its ``--into`` run's).

    Returns
    -------
    Result
        Per controller the stability fraction with its Wilson interval and the criterion's
        one-sided bounds (``power.yaml``), alpha [1/s] and
        cost statistics, the nominal plant's values (module docstring); log ``samples``.
    """
    import time

    from replicate.runtime.result import Result

    sweep = rparams.with_options(rparams.load(data_dir), options)
    data_root = Path(data_dir).parent
    t0 = time.perf_counter()
    files = os.environ.get(SHARDS_ENV, "").split()
    if files:
        shards = read_shards(files)
        cols = merge(sweep, shards)
        how = {"shards": len(files), "shard_hosts": sorted({s.get("provenance", {}).get("host", "?") for s in shards}),
               "slurm_job_ids": sorted({str(s.get("provenance", {}).get("slurm_job_id")) for s in shards
                                        if s.get("provenance", {}).get("slurm_job_id")})}
    else:
        results_root = Path(results_root) if results_root is not None else data_root.parent / "results"
        cols = merge(sweep, [run_shard(sweep, data_root, 0, 1, results_root=results_root)])
        how = {"shards": 0}
    sweep_seconds = time.perf_counter() - t0
    crit = power.load(data_dir)
    values, series = summarize(sweep, cols, crit.alpha)
    prov = dict(how, bound={"method": "one-sided Clopper-Pearson", "alpha_per_test": crit.alpha,
                            "familywise_alpha": crit.familywise_alpha, "m": crit.m,
                            "criterion_n_samples": crit.n_samples}, labels={c.name: c.label for c in sweep.swept}, groups={c.name: c.plant for c in sweep.swept},
                fingerprint=sweep.fingerprint(),
                n_samples=sweep.n_samples, seed=sweep.seed, evaluate_seconds=round(sweep_seconds, 3))
    return Result(values=values, series=(series,), provenance=prov)
