"""The decision rule and sample size of the robustness rows (issue 27, item 8), read from
``data/robustness/power.yaml`` (the criterion, committed before this module and before any
run at its N: criteria.yaml record ``robustness_power``).

Each robustness row is a one-sided exact binomial test on the k stable of the N sampled
plants of one controller. A *robust* row ("stays stable over the sampled plants") is shown
iff the one-sided Clopper-Pearson lower bound of P(stable) at confidence ``1 - alpha/m`` is
at least ``p0``; a *not-robust* row iff the one-sided upper bound at the same confidence is at
most ``p1``; ``alpha`` is the family-wise error over the ``m`` rows of the family
(Bonferroni). :func:`lower` and :func:`upper` are those bounds (the montecarlo summary's
``<c>_p_stable_lower`` / ``_p_stable_upper``, which the rows of published.yaml compare with
the thresholds). The N of the default sweep is the criterion's ``n_samples``; :func:`required_n`
recomputes it from the criterion's numbers (exact binomial power, safe against the sawtooth
of the exact power up to the criterion's horizon) and :func:`check` refuses a criterion whose
stated N, critical counts or family disagree with the computation or with published.yaml.

:func:`load` reads and shape-checks the file (cheap: the sweep loader calls it for N);
:func:`validate` (DAG-build validation, ``PAPER.parameter_modules``) adds the computation
and the cross-check with published.yaml. Bad input is a one-line
:class:`~replicate.params.ParameterError` naming file, key and problem.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from replicate.params import ParameterError, check_keys, load_yaml

__all__ = ["FILE", "Criterion", "load", "validate", "check", "lower", "upper", "critical_counts", "powers",
           "required_n", "shown", "ROW_KEYS"]

FILE = "power.yaml"
#: the summary statistic each kind of row compares (with its compare mode)
ROW_KEYS = {"robust": ("p_stable_lower", "ge"), "not_robust": ("p_stable_upper", "le")}
_KEYS = ("statement", "why", "power_calculation", "family", "m", "familywise_alpha", "correction", "sided",
         "bound", "robust", "not_robust", "power", "horizon", "n_samples", "critical")


@dataclass(frozen=True)
class Criterion:
    family: dict  # {"robust": (row ids), "not_robust": (row ids)}
    m: int
    familywise_alpha: float
    robust_threshold: float
    robust_alternative: float
    not_robust_threshold: float
    not_robust_alternative: float
    power: float
    horizon: int
    n_samples: int
    robust_min_stable: int
    not_robust_max_stable: int

    @property
    def alpha(self) -> float:
        """The level of each test: Bonferroni, ``familywise_alpha / m``."""
        return self.familywise_alpha / self.m

    @property
    def confidence(self) -> float:
        """The one-sided confidence of each bound, ``1 - alpha / m``."""
        return 1.0 - self.alpha


def _prob(node, key, path, lo_open=0.0, hi_open=1.0) -> float:
    v = node.get(key) if isinstance(node, dict) else None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not (lo_open < v < hi_open):
        raise ParameterError(f"{path}: key '{key}' must be a number in ({lo_open:g}, {hi_open:g}), got {v!r}")
    return float(v)


def _int(node, key, path, lo=1) -> int:
    v = node.get(key)
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise ParameterError(f"{path}: key '{key}' must be an integer >= {lo}, got {v!r}")
    return v


def load(data_dir) -> Criterion:
    """Read and shape-check ``data_dir/power.yaml`` (no power computation: :func:`validate`)."""
    path = Path(data_dir) / FILE
    doc = load_yaml(path)
    if not isinstance(doc, dict) or set(doc) != {"criterion"} or not isinstance(doc["criterion"], dict):
        raise ParameterError(f"{path}: top level must be a mapping with the one key 'criterion'")
    c = doc["criterion"]
    check_keys(c, _KEYS, path, "criterion")
    for k in _KEYS:
        if k not in c:
            raise ParameterError(f"{path}: missing required key 'criterion.{k}'")
    for k in ("statement", "why", "power_calculation"):
        if not isinstance(c[k], str) or not c[k].strip():
            raise ParameterError(f"{path}: key 'criterion.{k}' must be the criterion's text")
    fixed = {"correction": "bonferroni", "sided": "one", "bound": "clopper-pearson"}
    for k, want in fixed.items():
        if c[k] != want:
            raise ParameterError(f"{path}: key 'criterion.{k}' must be {want!r} (the only one this module "
                                 f"computes), got {c[k]!r}")
    fam = c["family"]
    if not isinstance(fam, dict) or set(fam) != set(ROW_KEYS):
        raise ParameterError(f"{path}: key 'criterion.family' must be {{robust: [row ids], not_robust: [row ids]}}")
    ids = []
    for kind in ROW_KEYS:
        rows = fam[kind]
        if not isinstance(rows, list) or not all(isinstance(r, str) and r for r in rows):
            raise ParameterError(f"{path}: key 'criterion.family.{kind}' must be a list of published row ids")
        ids += rows
    dup = sorted({r for r in ids if ids.count(r) > 1})
    if dup:
        raise ParameterError(f"{path}: key 'criterion.family': row '{dup[0]}' is listed twice")
    where = f"{path}: criterion"
    m = _int(c, "m", where)
    if m != len(ids):
        raise ParameterError(f"{path}: key 'criterion.m' is {m}, but the family lists {len(ids)} rows "
                             f"(the Bonferroni correction is over the rows tested)")
    for kind in ROW_KEYS:
        node = c[kind]
        if not isinstance(node, dict) or set(node) != {"threshold", "alternative"}:
            raise ParameterError(f"{path}: key 'criterion.{kind}' must be {{threshold: p, alternative: p}}")
    r, nr = c["robust"], c["not_robust"]
    rt, ra = _prob(r, "threshold", f"{where}.robust"), _prob(r, "alternative", f"{where}.robust")
    nt, na = _prob(nr, "threshold", f"{where}.not_robust"), _prob(nr, "alternative", f"{where}.not_robust")
    if not ra > rt:
        raise ParameterError(f"{path}: key 'criterion.robust.alternative' ({ra}) must exceed its threshold ({rt})")
    if not na < nt:
        raise ParameterError(f"{path}: key 'criterion.not_robust.alternative' ({na}) must be below its "
                             f"threshold ({nt})")
    crit = c["critical"]
    if not isinstance(crit, dict) or set(crit) != {"robust_min_stable", "not_robust_max_stable"}:
        raise ParameterError(f"{path}: key 'criterion.critical' must be {{robust_min_stable: k, not_robust_max_stable: k}}")
    n = _int(c, "n_samples", where)
    horizon = _int(c, "horizon", where)
    if horizon < n:
        raise ParameterError(f"{path}: key 'criterion.horizon' ({horizon}) must be at least n_samples ({n})")
    return Criterion(family={k: tuple(fam[k]) for k in ROW_KEYS}, m=m,
                     familywise_alpha=_prob(c, "familywise_alpha", where), robust_threshold=rt,
                     robust_alternative=ra, not_robust_threshold=nt, not_robust_alternative=na,
                     power=_prob(c, "power", where), horizon=horizon, n_samples=n,
                     robust_min_stable=_int(crit, "robust_min_stable", f"{where}.critical", lo=0),
                     not_robust_max_stable=_int(crit, "not_robust_max_stable", f"{where}.critical", lo=0))


# --- the bounds --------------------------------------------------------------------------------

def lower(k: int, n: int, alpha: float) -> float:
    """One-sided Clopper-Pearson lower bound of P from k successes in n at confidence
    ``1 - alpha``: the p with P(X >= k | n, p) = alpha (0 when k = 0)."""
    from scipy.special import betaincinv

    if not 0 <= k <= n or n < 1:
        raise ValueError(f"need 0 <= k <= n, n >= 1 (k={k}, n={n})")
    return 0.0 if k == 0 else float(betaincinv(k, n - k + 1, alpha))


def upper(k: int, n: int, alpha: float) -> float:
    """One-sided Clopper-Pearson upper bound: the p with P(X <= k | n, p) = alpha (1 when k = n)."""
    from scipy.special import betaincinv

    if not 0 <= k <= n or n < 1:
        raise ValueError(f"need 0 <= k <= n, n >= 1 (k={k}, n={n})")
    return 1.0 if k == n else float(betaincinv(k + 1, n - k, 1.0 - alpha))


def shown(kind: str, k: int, n: int, c: Criterion) -> bool:
    """The row's decision: robust iff lower >= p0; not robust iff upper <= p1."""
    if kind == "robust":
        return lower(k, n, c.alpha) >= c.robust_threshold
    if kind == "not_robust":
        return upper(k, n, c.alpha) <= c.not_robust_threshold
    raise ValueError(f"kind {kind!r} is not one of {', '.join(ROW_KEYS)}")


# --- the power calculation ---------------------------------------------------------------------

def critical_counts(N, c: Criterion) -> tuple[np.ndarray, np.ndarray]:
    """For each N (array): the robust test's critical count, the smallest k with
    P(X >= k | N, p0) <= alpha (N + 1 when there is none), and the not-robust test's, the
    largest k with P(X <= k | N, p1) <= alpha (-1 when there is none); exact, by bisection."""
    from scipy.special import bdtr, bdtrc

    N = np.asarray(N, dtype=np.int64)
    # robust: f(k) = P(X >= k) = bdtrc(k - 1) falls with k; find the first k in [1, N] with f <= alpha
    lo, hi = np.ones_like(N), N + 1  # invariant: f(lo - 1) > alpha (k = 0: f = 1), f(hi) <= alpha or hi = N + 1
    while np.any(lo < hi):
        mid = (lo + hi) // 2
        ok = bdtrc(mid - 1, N, c.robust_threshold) <= c.alpha
        hi, lo = np.where(ok & (lo < hi), mid, hi), np.where(~ok & (lo < hi), mid + 1, lo)
    k_robust = lo
    # not robust: g(k) = P(X <= k) = bdtr(k) rises with k; find the last k in [0, N] with g <= alpha
    lo, hi = np.full_like(N, -1), N.copy()  # invariant: g(lo) <= alpha or lo = -1; g(hi + 1) > alpha or hi = N
    while np.any(lo < hi):
        mid = (lo + hi + 1) // 2
        ok = bdtr(mid, N, c.not_robust_threshold) <= c.alpha
        lo, hi = np.where(ok & (lo < hi), mid, lo), np.where(~ok & (lo < hi), mid - 1, hi)
    return k_robust, lo


def powers(N, c: Criterion) -> tuple[np.ndarray, np.ndarray]:
    """The exact power of the robust test at p = robust.alternative and of the not-robust test
    at p = not_robust.alternative, for each N."""
    from scipy.special import bdtr, bdtrc

    N = np.asarray(N, dtype=np.int64)
    kr, kn = critical_counts(N, c)
    pr = np.where(kr <= N, bdtrc(np.maximum(kr, 1) - 1, N, c.robust_alternative), 0.0)
    pr = np.where(kr == 0, 1.0, pr)
    pn = np.where(kn >= 0, bdtr(np.maximum(kn, 0), N, c.not_robust_alternative), 0.0)
    return pr, pn


def required_n(c: Criterion) -> int:
    """The smallest N at which both tests have power >= ``c.power`` at N and at every larger
    N up to ``c.horizon`` (the exact power is a sawtooth in N); ParameterError if none."""
    N = np.arange(1, c.horizon + 1)
    pr, pn = powers(N, c)
    bad = np.nonzero((pr < c.power) | (pn < c.power))[0]
    if bad.size and bad[-1] == N.size - 1:
        raise ParameterError(f"{FILE}: no N up to the horizon {c.horizon} gives power {c.power} to both tests")
    return int(bad[-1] + 2) if bad.size else 1


def check(c: Criterion, entries, path=FILE) -> None:
    """The criterion against its own computation and against published.yaml's rows
    (``entries``: the loaded rows): the stated N and critical counts are the computed ones;
    every family row exists and compares its kind's bound with its kind's threshold; every
    row on a P(stable) bound is in the family."""
    n = required_n(c)
    if c.n_samples != n:
        raise ParameterError(f"{path}: key 'criterion.n_samples' is {c.n_samples}, but the power calculation "
                             f"gives N = {n} (power {c.power} at the alternatives, alpha {c.alpha:g} per test)")
    kr, kn = (int(x[0]) for x in critical_counts([n], c))
    if (c.robust_min_stable, c.not_robust_max_stable) != (kr, kn):
        raise ParameterError(f"{path}: key 'criterion.critical' is ({c.robust_min_stable}, {c.not_robust_max_stable}), "
                             f"but at N = {n} the exact test gives robust_min_stable {kr}, not_robust_max_stable {kn}")
    by_id = {e["id"]: e for e in entries}
    threshold = {"robust": c.robust_threshold, "not_robust": c.not_robust_threshold}
    for kind, (stat, mode) in ROW_KEYS.items():
        for rid in c.family[kind]:
            e = by_id.get(rid)
            if e is None:
                raise ParameterError(f"{path}: key 'criterion.family.{kind}': no row '{rid}' in published.yaml")
            key = e["key"] if "index" not in e else f"{e['key']}[{e['index'][0]}]"
            if not (key.endswith(f"_{stat}") or key.endswith(f"[{stat}]")) or e.get("compare") != mode:
                raise ParameterError(f"published.yaml: row '{rid}' (family {kind} of {path}) must compare "
                                     f"<controller>_{stat} with compare: {mode} (has key {key}, compare "
                                     f"{e.get('compare')})")
            if not math.isclose(float(e["value"]), threshold[kind], rel_tol=0, abs_tol=1e-12):
                raise ParameterError(f"published.yaml: row '{rid}' has value {e['value']}, but the threshold of "
                                     f"{kind} rows in {path} is {threshold[kind]}")
    family = {r for rows in c.family.values() for r in rows}
    stats = ("p_stable", "p_stable_lo", "p_stable_hi", "p_stable_lower", "p_stable_upper")
    for e in entries:
        key = e["key"] if "index" not in e else str(e["index"][0])
        if e["id"] not in family and any(key.endswith(s) for s in stats):
            raise ParameterError(f"published.yaml: row '{e['id']}' decides on P(stable) ({key}) but is not in "
                                 f"the family of {path} (its m, and so every test's level, would be wrong)")


def validate(data_dir) -> Criterion:
    """What DAG-build validation calls: :func:`load`, then :func:`check` against published.yaml."""
    data_dir = Path(data_dir)
    c = load(data_dir)
    doc = load_yaml(data_dir / "published.yaml")
    entries = doc.get("entries", []) if isinstance(doc, dict) else []
    check(c, entries, data_dir / FILE)
    return c
