"""The robustness Monte Carlo: for each controller, N sampled plants, the largest real
part of the closed-loop poles (``alpha`` [1/s], stable iff < 0) and the paper's cost.

The samples are cut into K shards (``robustness_shard`` rules, one job each, on a
cluster through the Slurm profile) and merged by ``compute`` (the ``robustness_aggregate``
rule). Work item j = (controller c, sample i) in sweep order goes to shard j mod K; the
plant of sample i is drawn from a generator seeded by (seed, plant, i, parameter) alone
(see :func:`draw`), so the merged rows, the summary and the log are identical for any K
and on any machine. ``compute`` without shard files runs every item in-process (K = 1).

Summary values, per controller ``<c>``: ``<c>_n``, ``<c>_n_stable``, ``<c>_p_stable``
with its 95% Wilson interval ``<c>_p_stable_lo``/``_hi``; ``<c>_alpha_{min,median,max}``
[1/s]; over the stable samples ``<c>_cost_{median,p95,max}`` (null if none is stable);
the unperturbed plant's ``<c>_nominal_{alpha,cost,stable}``; and ``controllers`` (the
sweep order). The ``samples`` log has one topic per controller, one message per sample
(``log_time`` = sample index in seconds) with ``alpha``, ``cost``, ``stable`` and the
sampled plant parameters.
"""
from __future__ import annotations

import json
import math
import os
import zlib
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness import params as rparams
from replicate.robustness.adapters import adapter

__all__ = ["SHARDS_ENV", "draw", "items", "shard_items", "run_shard", "write_shard", "read_shards", "merge",
           "summarize", "compute", "wilson"]

#: Space-separated shard files for ``compute`` to merge (set by the aggregate rule).
SHARDS_ENV = "REPLICATE_ROBUSTNESS_SHARDS"
_Z95 = 1.959963984540054


def _key(name: str) -> int:
    return zlib.crc32(name.encode())


def draw(plant: rparams.Plant, nominal: dict, seed: int, i: int) -> dict:
    """Sample ``i`` of ``plant``: the nominal parameters with each distributed one redrawn.

    Parameter q uses ``default_rng(SeedSequence(seed, spawn_key=(crc32(plant), i,
    crc32(q))))``: a seed per sample and parameter (never per shard or per batch).
    """
    out = dict(nominal)
    for d in plant.parameters:
        rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(_key(plant.name), i, _key(d.name))))
        if d.dist == "lognormal":
            out[d.name] = float(nominal[d.name] * math.exp(d.sigma * float(rng.standard_normal())))
        elif d.dist == "uniform_rel":
            out[d.name] = float(nominal[d.name] * rng.uniform(d.lo, d.hi))
        else:
            out[d.name] = float(rng.uniform(d.lo, d.hi))
    return out


def items(sweep: rparams.Sweep) -> list[tuple[int, int]]:
    """Every (controller index, sample index), in sweep order; sample -1 is the nominal
    (unperturbed) plant, evaluated by a shard like any sample."""
    return [(c, i) for c in range(len(sweep.controllers)) for i in range(-1, sweep.n_samples)]


def shard_items(sweep: rparams.Sweep, k: int, K: int) -> list[tuple[int, int]]:
    """Items of shard ``k`` of ``K``: item j goes to shard j mod K (balances controllers)."""
    if not (isinstance(K, int) and K >= 1 and isinstance(k, int) and 0 <= k < K):
        raise ParameterError(f"shard {k} of {K}: need 0 <= k < K")
    return items(sweep)[k::K]


class _Adapters:
    """Adapter contexts, set up once per process (a controller design is not per sample)."""

    def __init__(self, sweep, data_root, results_root=None):
        self.sweep, self.root, self._ctx = sweep, Path(data_root), {}
        self.results = None if results_root is None else Path(results_root)

    def get(self, c: int):
        if c not in self._ctx:
            spec = self.sweep.controllers[c]
            mod = adapter(spec.adapter)
            self._ctx[c] = (mod, mod.setup(self.root, spec.settings_dict, self.results))
        return self._ctx[c]


def _row(sweep, adapters, c: int, i: int) -> dict:
    spec = sweep.controllers[c]
    mod, ctx = adapters.get(c)
    nominal = mod.nominal(ctx)
    plant = nominal if i < 0 else draw(sweep.plant(spec.plant), nominal, sweep.seed, i)
    ev = mod.evaluate(ctx, plant)
    return {"c": c, "i": i, "alpha": ev.alpha, "cost": ev.cost, "plant": plant}


def run_shard(sweep: rparams.Sweep, data_root, k: int, K: int, results_root=None) -> dict:
    """Evaluate shard ``k`` of ``K``; a JSON-able dict (rows + the sweep's fingerprint).
    ``results_root``: the ``results/`` tree adapters read designed controllers from."""
    adapters = _Adapters(sweep, data_root, results_root)
    rows = [_row(sweep, adapters, c, i) for c, i in shard_items(sweep, k, K)]
    return {"fingerprint": sweep.fingerprint(), "shard": k, "n_shards": K, "rows": rows}


def write_shard(path, shard: dict, provenance: dict) -> None:
    """Shard file: rows as JSON (floats round-trip exactly), provenance beside them."""
    from replicate.io.tables import write_json

    write_json(path, dict(shard, provenance=provenance))


def read_shards(paths) -> list[dict]:
    from replicate.core.result import ComputeError

    out = []
    for p in paths:
        try:
            out.append(json.loads(Path(p).read_text()))
        except (OSError, json.JSONDecodeError) as exc:
            raise ComputeError(f"shard {p}: unreadable ({type(exc).__name__}: {exc})") from None
    return out


def merge(sweep: rparams.Sweep, shards: list[dict]) -> list[dict]:
    """Rows of all shards in sweep order; every item exactly once, same sweep, or ComputeError."""
    from replicate.core.result import ComputeError

    fp = sweep.fingerprint()
    rows = {}
    for s in shards:
        if s.get("fingerprint") != fp:
            raise ComputeError(f"shard {s.get('shard')} of {s.get('n_shards')} was computed for another sweep "
                               f"(fingerprint {s.get('fingerprint')}, config gives {fp}); rerun the shards")
        for r in s["rows"]:
            key = (r["c"], r["i"])
            if key in rows:
                raise ComputeError(f"sample {key} appears in two shards")
            rows[key] = r
    want = items(sweep)
    missing = [k for k in want if k not in rows]
    if missing or len(rows) != len(want):
        raise ComputeError(f"shards cover {len(rows)} of {len(want)} samples (first missing: {missing[:1]})")
    return [rows[k] for k in want]


def wilson(k: int, n: int) -> tuple[float, float]:
    """95% Wilson score interval of a binomial proportion k/n."""
    if n == 0:
        return (0.0, 1.0)
    p, z2 = k / n, _Z95**2
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = _Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (0.0 if k == 0 else max(0.0, centre - half), 1.0 if k == n else min(1.0, centre + half))


def summarize(sweep: rparams.Sweep, rows: list[dict]):
    """Summary values, units and the ``samples`` Series from merged rows (no adapter is
    set up here: the nominal plant is a row too)."""
    from replicate.core.result import Series

    values, units, channels, field_units = {"controllers": [c.name for c in sweep.controllers]}, {}, {}, {}
    units["controllers"] = "names of the swept controllers, in order"
    n = sweep.n_samples
    for c, spec in enumerate(sweep.controllers):
        mod = adapter(spec.adapter)
        nom, mine = rows[c * (n + 1)], rows[c * (n + 1) + 1:(c + 1) * (n + 1)]
        alpha = np.array([r["alpha"] for r in mine])
        stable = alpha < 0
        cost = np.array([r["cost"] if r["cost"] is not None else np.nan for r in mine], dtype=float)
        good = cost[stable & np.isfinite(cost)]
        ns = int(stable.sum())
        lo, hi = wilson(ns, n)
        p = spec.name
        cu = mod.COST_UNIT
        values.update({
            f"{p}_n": n, f"{p}_n_stable": ns, f"{p}_p_stable": ns / n, f"{p}_p_stable_lo": lo,
            f"{p}_p_stable_hi": hi,
            f"{p}_alpha_min": float(alpha.min()), f"{p}_alpha_median": float(np.median(alpha)),
            f"{p}_alpha_max": float(alpha.max()),
            f"{p}_cost_median": float(np.median(good)) if good.size else None,
            f"{p}_cost_p95": float(np.quantile(good, 0.95)) if good.size else None,
            f"{p}_cost_max": float(good.max()) if good.size else None,
            f"{p}_nominal_alpha": nom["alpha"], f"{p}_nominal_cost": nom["cost"],
            f"{p}_nominal_stable": bool(nom["alpha"] < 0),
        })
        units.update({f"{p}_n": "samples", f"{p}_n_stable": "samples", f"{p}_p_stable": "",
                      f"{p}_p_stable_lo": "", f"{p}_p_stable_hi": "",
                      **{f"{p}_alpha_{q}": "1/s" for q in ("min", "median", "max")},
                      **{f"{p}_cost_{q}": f"{mod.COST} [{cu}]; over the stable samples, null if none"
                         for q in ("median", "p95", "max")},
                      f"{p}_nominal_alpha": "1/s", f"{p}_nominal_cost": f"{mod.COST} [{cu}]; null if unstable",
                      f"{p}_nominal_stable": "bool"})
        fields = {"alpha": alpha, "cost": cost, "stable": stable.astype(float)}
        for q in sorted(mine[0]["plant"]) if mine else ():
            fields[f"plant_{q}"] = np.array([r["plant"][q] for r in mine], dtype=float)
        channels[f"/{p}"] = fields
        field_units.update({"alpha": "1/s", "cost": f"{cu} (NaN/null if unstable)", "stable": "1 if alpha < 0"})
        for d in sweep.plant(spec.plant).parameters:
            field_units[f"plant_{d.name}"] = d.unit
    series = Series("samples", np.arange(n, dtype=float), channels, units=field_units,
                    solver={"method": "eigenvalues of the closed-loop matrix; costs per adapter docstring",
                            "seed": sweep.seed, "n_samples": n})
    return values, units, series


def compute(options: dict, data_dir: Path):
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
        the controllers' own papers' data and results are read from beside it.

    Returns
    -------
    Result
        Per controller the stability fraction with its Wilson interval, alpha [1/s] and
        cost statistics, the nominal plant's values (module docstring); log ``samples``.
    """
    import time

    from replicate.core.result import Result

    sweep = rparams.with_options(rparams.load(data_dir), options)
    data_root = Path(data_dir).parent
    t0 = time.perf_counter()
    files = os.environ.get(SHARDS_ENV, "").split()
    if files:
        shards = read_shards(files)
        rows = merge(sweep, shards)
        how = {"shards": len(files), "shard_hosts": sorted({s.get("provenance", {}).get("host", "?") for s in shards}),
               "slurm_job_ids": sorted({str(s.get("provenance", {}).get("slurm_job_id")) for s in shards
                                        if s.get("provenance", {}).get("slurm_job_id")})}
    else:
        rows = merge(sweep, [run_shard(sweep, data_root, 0, 1, results_root=data_root.parent / "results")])
        how = {"shards": 0}
    sweep_seconds = time.perf_counter() - t0
    values, units, series = summarize(sweep, rows)
    prov = dict(how, labels={c.name: c.label for c in sweep.controllers}, fingerprint=sweep.fingerprint(), n_samples=sweep.n_samples, seed=sweep.seed,
                evaluate_seconds=round(sweep_seconds, 3))
    return Result(values=values, units=units, series=(series,), provenance=prov)
