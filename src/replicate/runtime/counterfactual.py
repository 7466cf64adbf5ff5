"""The nearest consistent paper (issue 31): for every deviating row of a finding of kind
``paper inconsistency`` or ``unstated choice``, which single printed input, changed by how
much, brings the row within its tolerance; then pairs of inputs.

The engine holds no paper logic. A paper declares, per published row, its candidate inputs
(``counterfactual: {parameters: [dotted paths]}`` in ``data/<paper>/published.yaml``) and, per
result, a cheap evaluation function (``Entry(counterfactual="module:function")`` in its
``PAPER``): ``evaluate(overrides: dict[str, float]) -> dict[key, value]``, the result's summary
keys (``"<other result>/<key>"`` for a key of another result of the paper) computed with the
printed inputs replaced by ``overrides`` (dotted path -> value in the unit of
``parameters.yaml``). A row whose own key is not continuous (a boolean, a one-sided
statement) names the continuous residual that decides it (``residual: {key, index, compare,
value}``); a row may name several (``residual: [...]``, each with its ``reading``).

For one parameter the engine scans a log grid over +-:data:`DECADES` decades around the
printed value and finds the root of the signed residual (the row's value minus its printed
value; for a one-sided residual, minus the band's edge) by :func:`scipy.optimize.brentq` on
log10 x, in the bracket nearest the printed value. A residual that has no sign change and
whose distance to the band shrinks monotonically toward an edge of the range is "outside the
range". Typographic patterns (:func:`typo_variants`: one digit changed, adjacent digits
swapped, a digit dropped or added, the decimal point moved, a unit slip g/kg, Hz vs rad/s,
degrees vs radians, a factor of 2 or pi, squared vs unsquared) are matched by substituting the
pattern's value and evaluating again; the same patterns are applied to the row's printed
output (a printed number that is a typo of the computed one). Each candidate re-evaluates
every published row of the results its evaluator returns (``also_moves``); a candidate that
turns a row reproduced today into a deviation is not plausible. Candidates are ranked:
plausible first, then those matching a pattern, then by the smallest |log change|. When no
single input brings a row within its tolerance, pairs are searched on a small log grid
refined three times.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any, Callable

from replicate.check import check_entry, pick, plain
from replicate.errors import InputError

__all__ = ["DECADES", "GRID_POINTS", "SCOPE", "PATTERNS", "Target", "Parameter", "typo_variants", "output_patterns",
           "output_nearest",
           "targets_of", "search_row", "analyse", "best_sentence", "CounterfactualError", "LazyList", "LazyValues",
           "compute_paper"]

#: the half-width of the search range in decades of the printed value (issue 31, item 5)
DECADES = 2.0
#: points of the log grid that brackets the roots (0.5 decade apart over +-2 decades)
GRID_POINTS = 9
#: brentq's tolerance on log10 x (2e-5 relative in x)
XTOL = 1e-5
#: pattern values evaluated per parameter, nearest to the needed value first
PATTERN_EVALUATIONS = 6
#: the kinds of finding the engine answers for (a model or method limitation is not a printed value)
SCOPE = ("paper inconsistency", "unstated choice")
#: the typographic patterns, in the order a tie is broken
PATTERNS = ("one digit changed", "adjacent digits swapped", "digit dropped", "digit added", "decimal point moved",
            "unit slip g/kg", "Hz vs rad/s (2 pi)", "deg vs rad", "factor 2", "factor pi", "squared vs unsquared")


class CounterfactualError(InputError):
    """A counterfactual declaration the engine cannot use (one line naming the row and the problem)."""


# --------------------------------------------------------------------------------------- patterns

def _digit_variants(s: str):
    """(pattern, text) for the digit patterns of a printed decimal string (mantissa only)."""
    mant, e, exp = s.lower().partition("e")
    sign = "-" if mant.startswith("-") else ""
    mant = mant.lstrip("+-")
    pos = [i for i, ch in enumerate(mant) if ch.isdigit()]
    out = []

    def add(kind, m):
        if m and any(ch.isdigit() for ch in m) and m != mant:
            out.append((kind, sign + m + (e + exp if e else "")))

    for i in pos:
        for d in "0123456789":
            if d != mant[i]:
                add("one digit changed", mant[:i] + d + mant[i + 1:])
    for a, b in zip(pos, pos[1:]):
        if b == a + 1 and mant[a] != mant[b]:
            add("adjacent digits swapped", mant[:a] + mant[b] + mant[a] + mant[b + 1:])
    if len(pos) > 1:
        for i in pos:
            add("digit dropped", mant[:i] + mant[i + 1:])
    for i in range(len(mant) + 1):
        for d in "0123456789":
            add("digit added", mant[:i] + d + mant[i:])
    return out


def typo_variants(printed: str, printed_unit: str | None = "") -> list[tuple[str, str, float]]:
    """Every typographic variant of a printed number: ``(pattern, as meant, number in the
    printed unit)``. Digit patterns act on the mantissa's digits; the others multiply (the
    decimal point moved: 10^k, |k| <= 3; a unit slip g/kg: 10^+-3 for a unit with grams;
    Hz vs rad/s: 2 pi for a frequency; degrees vs radians for an angle; a factor 2 or pi;
    squared vs unsquared). A value two patterns give keeps the first: the digit patterns, then
    the unit's own slip, then the decimal point; the list is in :data:`PATTERNS` order."""
    from replicate.params import parse_printed

    x = parse_printed(printed)
    if x is None or x == 0:
        return []
    out, seen = [], set()

    def add(kind, text, v):
        if v is None or not math.isfinite(v) or v == 0 or math.isclose(v, x, rel_tol=1e-12):
            return
        key = float(f"{v:.12g}")
        if key in seen:
            return
        seen.add(key)
        out.append((kind, text, v))

    if all(ch.isdigit() or ch in ".-+e" for ch in printed.lower()):
        for kind, text in _digit_variants(printed):
            add(kind, text, parse_printed(text))
    unit = printed_unit or ""
    mult = []  # a unit's own slip first: it names a factor 1e3 better than a moved decimal point
    if any(tok in ("g", "kg") for tok in unit.split()):
        mult += [("unit slip g/kg", 1e-3, "g read as kg"), ("unit slip g/kg", 1e3, "kg read as g")]
    if unit in ("Hz", "rad/s", "1/s", "s^-1"):
        mult += [("Hz vs rad/s (2 pi)", 2 * math.pi, "x 2 pi"), ("Hz vs rad/s (2 pi)", 1 / (2 * math.pi), "/ 2 pi")]
    if unit in ("deg", "rad"):
        mult += [("deg vs rad", math.pi / 180, "x pi/180"), ("deg vs rad", 180 / math.pi, "x 180/pi")]
    mult += [("decimal point moved", 10.0 ** k, f"x 1e{k}") for k in (-3, -2, -1, 1, 2, 3)]
    mult += [("factor 2", 2.0, "x 2"), ("factor 2", 0.5, "/ 2"), ("factor pi", math.pi, "x pi"),
             ("factor pi", 1 / math.pi, "/ pi")]
    for kind, f, text in mult:
        add(kind, f"{printed} {text}", x * f)
    add("squared vs unsquared", f"({printed})^2", x * x)
    if x > 0:
        add("squared vs unsquared", f"sqrt({printed})", math.sqrt(x))
    order = {k: i for i, k in enumerate(PATTERNS)}
    return sorted(out, key=lambda t: order[t[0]])


# --------------------------------------------------------------------------- lazy evaluation results

def _safe(compute, k):
    """``compute(k)``, or None (no value) where the model has none (a threshold that does not exist)."""
    import numpy as np

    try:
        return compute(k)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        return None


class LazyList(list):
    """A list whose element i is computed when first read (``compute(i)``): an evaluation may
    return one, so that the engine, which reads the row it searches at every step and every row
    once per candidate (``also_moves``), computes only what it reads. A failing element is None."""

    def __init__(self, n: int, compute):
        super().__init__([None] * n)
        self._compute, self._done = compute, set()

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        j = i % len(self)
        if j not in self._done:
            super().__setitem__(j, _safe(self._compute, j))
            self._done.add(j)
        return super().__getitem__(j)

    def __iter__(self):
        return (self[j] for j in range(len(self)))


class LazyValues(dict):
    """A mapping whose value for a key is computed when first read: ``LazyValues(keys, compute)``
    calls ``compute(key)``; ``LazyValues({key: thunk})`` calls ``thunk()``. A failing value is None."""

    def __init__(self, keys, compute=None):
        if compute is None:
            thunks = dict(keys)
            compute = lambda k: thunks[k]()  # noqa: E731
        super().__init__({k: None for k in keys})
        self._compute, self._done = compute, set()

    def __getitem__(self, k):
        if k not in self._done and k in self:
            super().__setitem__(k, _safe(self._compute, k))
            self._done.add(k)
        return super().__getitem__(k)

    def get(self, k, default=None):
        return self[k] if k in self else default

    def items(self):
        return ((k, self[k]) for k in self)

    def values(self):
        return (self[k] for k in self)


# ------------------------------------------------------------------------------------ declarations

@dataclass(frozen=True)
class Target:
    """What decides one row: the value ``(result, key, index)`` of an evaluation compared by
    ``compare`` (value | le | ge) with ``value`` within ``tolerance`` (``{abs, rel}``); ``reading``
    names one of several residuals of a row; ``own``: the row's own key (its status follows)."""

    result: str
    key: str
    index: Any
    compare: str
    value: float
    tolerance: tuple[float, float]
    reading: str | None = None
    own: bool = True
    why: str = ""

    @property
    def bound(self) -> float:
        return self.tolerance[0] + self.tolerance[1] * abs(self.value)

    def residual(self, v) -> float:
        """Signed residual whose root is the target: v - printed (value), v - band edge (le, ge)."""
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            return math.nan
        if self.compare == "le":
            return v - (self.value + self.bound)
        if self.compare == "ge":
            return v - (self.value - self.bound)
        return v - self.value

    def within(self, v) -> bool:
        r = self.residual(v)
        if math.isnan(r):
            return False
        if self.compare == "le":
            return r <= 0
        if self.compare == "ge":
            return r >= 0
        return abs(r) <= self.bound

    def distance(self, v) -> float:
        """Distance to the band (0 inside; inf for no value)."""
        r = self.residual(v)
        if math.isnan(r):
            return math.inf
        if self.compare == "le":
            return max(r, 0.0)
        if self.compare == "ge":
            return max(-r, 0.0)
        return max(abs(r) - self.bound, 0.0)


@dataclass(frozen=True)
class Parameter:
    """A candidate input: its dotted path, value (in parameters.yaml's unit), and how the paper
    prints it (``printed`` None for a value the paper does not print)."""

    path: str
    value: float
    printed: str | None
    printed_unit: str | None
    factor: float
    power: float = 1.0

    def from_printed(self, number: float) -> float:
        """The value (parameters.yaml's unit) of a number printed in the printed unit."""
        v = self.factor * number
        return v if self.power == 1 else math.copysign(abs(v) ** (1.0 / self.power), v)


def targets_of(row: dict) -> list[Target]:
    """The targets that decide a published row: its declared ``residual`` (one or a list), else
    its own value (compare value, le or ge; a boolean or text row without a residual is an error)."""
    decl = row.get("counterfactual") or {}
    res = decl.get("residual")
    tol = row["tolerance"]
    if res is None:
        if row.get("compare", "value") == "bool" or not isinstance(row.get("value"), (int, float)) \
                or isinstance(row.get("value"), bool):
            raise CounterfactualError(f"published entry '{row['id']}': counterfactual needs a 'residual' (the "
                                      f"continuous quantity that decides a {row.get('compare', 'value')} row)")
        return [Target(row["result"], row["key"], row.get("index"), row.get("compare", "value"), float(row["value"]),
                       (float(tol.get("abs", 0)), float(tol.get("rel", 0))))]
    out = []
    for r in (res if isinstance(res, list) else [res]):
        t = r.get("tolerance", {"abs": 0.0, "rel": 0.0} if "value" in r else tol)
        value = r.get("value", row.get("value"))
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CounterfactualError(f"published entry '{row['id']}': counterfactual residual {r.get('key')!r} "
                                      f"needs a numeric 'value' (its threshold or target)")
        out.append(Target(r.get("result", row["result"]), r["key"], r.get("index"), r.get("compare", "value"),
                          float(value), (float(t.get("abs", 0)), float(t.get("rel", 0))), r.get("reading"),
                          own=False, why=str(r.get("why", ""))))
    return out


# ------------------------------------------------------------------------------------------ search

class _Evaluations:
    """Evaluations by overrides, cached (one evaluation serves every row and parameter); counts them."""

    def __init__(self, evaluators: dict[str, Callable], base: dict[str, float]):
        self.evaluators, self.base, self.cache, self.count = evaluators, base, {}, 0

    def __call__(self, result: str, overrides: dict[str, float]) -> dict:
        key = (result, tuple(sorted(overrides.items())))
        if key not in self.cache:
            self.count += 1
            try:
                self.cache[key] = self.evaluators[result](dict(overrides))
            except (ArithmeticError, ValueError, InputError, RuntimeError, OverflowError) as exc:  # a value outside the model's domain
                self.cache[key] = {"__error__": f"{type(exc).__name__}: {exc}"}
        return self.cache[key]


def _value_of(values: dict, own_result: str, result: str, key: str, index) -> Any:
    name = key if result == own_result else f"{result}/{key}"
    if name not in values:
        return None
    try:
        return pick({key: values[name]}, {"id": "counterfactual", "key": key, "index": index})
    except InputError:
        return None


def _num(v) -> float:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else math.nan


class _Row:
    """One row's search: its target, its evaluator's result and the evaluations."""

    def __init__(self, target: Target, evaluator: str, ev: _Evaluations):
        self.t, self.res, self.ev = target, evaluator, ev

    def value(self, overrides) -> Any:
        return _value_of(self.ev(self.res, overrides), self.res, self.t.result, self.t.key, self.t.index)

    def h(self, p: Parameter, s: float) -> float:
        return self.t.residual(_num(self.value({p.path: p.value * 10.0 ** s})))


def _single(row: _Row, p: Parameter) -> dict:
    """Root of the row's residual in log10 x/x0 within +-DECADES: ``{status, s}``."""
    from scipy.optimize import brentq

    t = row.t
    v0 = row.value({})
    if t.within(_num(v0)) if not isinstance(v0, bool) else False:
        return {"status": "agrees as printed", "s": 0.0}
    grid = [(-DECADES + 2 * DECADES * i / (GRID_POINTS - 1)) for i in range(GRID_POINTS)]
    hs = [row.h(p, s) for s in grid]
    i0 = grid.index(0.0)
    brackets = [(i, i + 1) for i in range(GRID_POINTS - 1)
                if not (math.isnan(hs[i]) or math.isnan(hs[i + 1])) and (hs[i] == 0 or hs[i] * hs[i + 1] < 0)]
    if brackets:
        i, j = min(brackets, key=lambda b: min(abs(grid[b[0]]), abs(grid[b[1]])))
        if hs[i] == 0:
            s = grid[i]
        else:
            s = float(brentq(lambda x: row.h(p, x), grid[i], grid[j], xtol=XTOL))
        if t.compare in ("le", "ge"):  # just past the edge, into the band
            step = 1e-4 if s >= 0 else -1e-4
            s = s + step if not t.within(_num(row.value({p.path: p.value * 10.0 ** s}))) else s
        return {"status": "agrees", "s": s, "grid": grid, "h": hs, "bracket": (grid[i], grid[j])}
    # no sign change: outside the range when the distance to the band falls monotonically to an edge
    d = [t.distance(_num(row.value({p.path: p.value * 10.0 ** s}))) for s in grid]
    for side, seq in (("above", d[i0:]), ("below", d[i0::-1])):
        if all(math.isfinite(x) for x in seq) and seq[-1] < seq[0] and all(b <= a for a, b in zip(seq, seq[1:])):
            return {"status": "outside the range", "side": side,
                    "edge": p.value * 10.0 ** (DECADES if side == "above" else -DECADES)}
    return {"status": "no value in range"}


def _promising(row: _Row, found: dict, s: float) -> bool:
    """Whether a value at log10 change ``s`` may agree, from the grid the root search evaluated:
    inside the root's bracket, or where the residual interpolated between grid points is in the
    band (two-sided: within 4 bands; one-sided: on the passing side)."""
    lo, hi = found["bracket"]
    if lo <= s <= hi:
        return True
    grid, hs = found["grid"], found["h"]
    k = max(0, min(len(grid) - 2, int((s - grid[0]) // (grid[1] - grid[0]))))
    a, b = hs[k], hs[k + 1]
    if math.isnan(a) or math.isnan(b):
        return True
    h = a + (b - a) * (s - grid[k]) / (grid[k + 1] - grid[k])
    t = row.t
    if t.compare == "le":
        return h <= 0
    if t.compare == "ge":
        return h >= 0
    return abs(h) <= 4 * max(t.bound, 1e-300)


def _patterns(row: _Row, p: Parameter, found: dict) -> list[dict]:
    """The typographic patterns of ``p``'s printed digits whose value brings the row within its
    tolerance, each evaluated: of those the grid of the root search makes promising
    (:func:`_promising`), the :data:`PATTERN_EVALUATIONS` nearest to the needed value and every
    pattern that scales the number (the decimal point, a unit slip, 2 pi, a factor, a square);
    sorted by the size of the change, then in :data:`PATTERNS` order."""
    s_needed = found.get("s")
    if p.printed is None or s_needed is None:
        return []
    cands = []
    for kind, text, num in typo_variants(p.printed, p.printed_unit):
        v = p.from_printed(num)
        if v == 0 or (v > 0) != (p.value > 0):
            continue
        s = math.log10(v / p.value)
        if abs(s) <= DECADES + 1e-9 and ("grid" not in found or _promising(row, found, s)):
            cands.append((abs(s - s_needed), kind, text, v, num))
    near = sorted(cands, key=lambda c: c[0])[:PATTERN_EVALUATIONS]
    scaled = [c for c in cands if c[1] in PATTERNS[4:] and c not in near]
    out = []
    for _, kind, text, v, num in near + scaled:
        if row.t.within(_num(row.value({p.path: v}))):
            shown = text if kind in PATTERNS[:4] else f"{num:.4g}"
            out.append({"kind": kind, "printed": p.printed, "meant": shown, "how": text, "value": v})
    order = {k: i for i, k in enumerate(PATTERNS)}
    return sorted(out, key=lambda m: (abs(math.log10(m["value"] / p.value)), order[m["kind"]]))


def _far_patterns(row: _Row, p: Parameter) -> list[dict]:
    """The scaling patterns (a power of ten, a unit slip, 2 pi, degrees, a factor, a square) of a
    parameter whose residual has no root in the range, each evaluated: the ones that agree."""
    out = []
    for kind, text, num in typo_variants(p.printed, p.printed_unit):
        if kind not in PATTERNS[4:]:
            continue
        v = p.from_printed(num)
        if v != 0 and (v > 0) == (p.value > 0) and row.t.within(_num(row.value({p.path: v}))):
            out.append({"kind": kind, "printed": p.printed, "meant": f"{num:.4g}", "how": text, "value": v})
    return sorted(out, key=lambda m: abs(math.log10(m["value"] / p.value)))


def _output_variants(row: dict, reproduced):
    """``(digits, [(kind, text, meant value, bound)])``: the typographic variants of the row's
    printed output tried against the computed value, with the tolerance band of each, or None.
    Which patterns: the row's declaration ``outputs`` (``all``; ``scaling``: the decimal point, a
    unit slip, 2 pi, degrees, a factor 2 or pi, a square, sparse enough not to match a wide band
    by chance), else all of them for a row whose tolerance is its printing (half-unit or
    truncated) and none otherwise: a measured or approximate number has a tolerance wide enough
    for a digit pattern to match by chance."""
    declared = (row.get("counterfactual") or {}).get("outputs")
    if declared is None and row.get("tolerance_rule") not in ("half-unit", "truncated"):
        return None  # a number the paper computed and printed to its digits: a typo is a question there
    digits = row.get("digits") or row.get("printed")
    p = row.get("value")
    if not isinstance(digits, str) or isinstance(p, bool) or not isinstance(p, (int, float)) or p == 0 \
            or isinstance(reproduced, bool) or not isinstance(reproduced, (int, float)):
        return None
    from replicate.params import parse_printed

    num = parse_printed(digits.replace(" ", ""))
    if num is None or num == 0:
        return None
    scale = p / num  # the row's SI unit against the printed one
    tol = row["tolerance"]
    unit = {"Hz": "Hz", "rad/s": "rad/s", "deg": "deg", "rad": "rad"}.get(row.get("unit", ""), "")
    out = []
    for kind, text, v in typo_variants(digits.replace(" ", ""), unit):
        if declared == "scaling" and kind not in PATTERNS[4:]:
            continue
        meant = v * scale
        out.append((kind, text, meant, float(tol.get("abs", 0)) * abs(meant / p) + float(tol.get("rel", 0)) * abs(meant)))
    return digits, out


def output_patterns(row: dict, reproduced) -> dict | None:
    """A typographic pattern of the row's printed output that the computed value matches (the
    paper's number a typo of the model's): ``{kind, printed, meant, value}`` or None (which
    patterns are tried: :func:`_output_variants`)."""
    found = _output_variants(row, reproduced)
    if found is None:
        return None
    digits, variants = found
    for kind, text, meant, bound in variants:
        if abs(reproduced - meant) <= bound:
            return {"kind": kind, "printed": digits, "meant": text, "value": meant}
    return None


def output_nearest(row: dict, reproduced) -> dict | None:
    """For a row that declares ``outputs``: the tried pattern of its printed output nearest to
    the computed value (smallest |log ratio|), whether or not it matches: ``{kind, printed,
    meant, value, computed, ratio (computed / meant), matches}``; None when none was tried."""
    if (row.get("counterfactual") or {}).get("outputs") is None:
        return None
    found = _output_variants(row, reproduced)
    if found is None:
        return None
    digits, variants = found
    same = [v for v in variants if v[2] != 0 and (v[2] > 0) == (reproduced > 0)]
    if not same:
        return None
    kind, text, meant, bound = min(same, key=lambda v: abs(math.log(reproduced / v[2])))
    return {"kind": kind, "printed": digits, "meant": text, "value": meant, "computed": reproduced,
            "ratio": reproduced / meant, "matches": abs(reproduced - meant) <= bound}


def _also_moves(ev: _Evaluations, evaluator: str, overrides: dict, rows: list[dict], statuses: dict,
                skip: str) -> list[dict]:
    """Every published row of the evaluator's results whose value moves under ``overrides``."""
    before_all, after_all = ev(evaluator, {}), ev(evaluator, overrides)
    out = []
    for r in rows:
        if r["id"] == skip:
            continue
        b = _value_of(before_all, evaluator, r["result"], r["key"], r.get("index"))
        a = _value_of(after_all, evaluator, r["result"], r["key"], r.get("index"))
        if a is None and b is None:
            continue
        ok = check_entry({**plain(r), "deviation": ""}, a)["status"] == "reproduced"
        ok_before = check_entry({**plain(r), "deviation": ""}, b)["status"] == "reproduced"
        if ok == ok_before and not _moved(r, b, a):
            continue
        out.append({"row": r["id"], "before": b, "after": a, "status": "reproduced" if ok else "deviation",
                    "was": statuses.get(r["id"], "reproduced" if ok_before else "deviation")})
    return out


#: a row "moves" when its value changes by more than this fraction of its tolerance band (or,
#: for a band of 0, by more than MOVE_REL relative): round-off of a refit (1e-9) is no move
MOVE_FRACTION = 0.01
MOVE_REL = 1e-6


def _moved(r: dict, b, a) -> bool:
    """Whether row ``r``'s value moves from ``b`` to ``a`` (numbers: beyond :data:`MOVE_FRACTION`
    of its band; lists element by element; anything else: when it differs)."""
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        return any(_moved(r, x, y) for x, y in zip(b, a))
    if isinstance(a, bool) or isinstance(b, bool) or not (isinstance(a, (int, float)) and isinstance(b, (int, float))):
        return a != b
    tol = r.get("tolerance", {})
    p = r.get("value") if isinstance(r.get("value"), (int, float)) and not isinstance(r.get("value"), bool) else 0.0
    band = float(tol.get("abs", 0)) + float(tol.get("rel", 0)) * abs(p)
    return abs(a - b) > (MOVE_FRACTION * band if band > 0 else MOVE_REL * max(abs(a), abs(b)))


def _candidate(row: _Row, p: Parameter, found: dict, rows, statuses, row_id) -> dict:
    s = found.get("s")
    patterns = _patterns(row, p, found) if found["status"] == "agrees" else []
    if found["status"] in ("outside the range", "no value in range") and p.printed is not None:
        # a slip of more than the root search's range (g read as kg: 3 decades) shows only by its pattern
        far = [m for m in _far_patterns(row, p)]
        if far:
            patterns = far
            s = math.log10(far[0]["value"] / p.value)
            found = {"status": "agrees", "s": s, "by_pattern": True}
    pattern = patterns[0] if patterns else None
    needed = p.value * 10.0 ** s if s is not None else None
    at = pattern["value"] if pattern else needed
    moves = _also_moves(row.ev, row.res, {p.path: at}, rows, statuses, row_id) if at is not None else []
    broken = [m["row"] for m in moves if m["was"] == "reproduced" and m["status"] != "reproduced"]
    return {"parameter": p.path, "printed": p.printed, "printed_unit": p.printed_unit, "value": p.value,
            "needed": needed, "rel_change": (needed / p.value - 1.0) if needed is not None else None,
            "log10_change": s, "pattern": pattern, "patterns": patterns, "status": found["status"],
            "plausible": found["status"] in ("agrees", "agrees as printed") and not broken,
            "found_by_pattern": bool(found.get("by_pattern")),
            "breaks": broken, "also_moves": moves, "reading": row.t.reading,
            **({"edge": found["edge"], "side": found["side"]} if found["status"] == "outside the range" else {})}


def _rank(c: dict):
    """Plausible first, then matching a pattern, then the smallest |log change| (of the pattern's
    value when one matches: the correction it proposes), then an input before a printed output
    (the same typo read on either side), then the parameter's name."""
    agrees = c["status"] in ("agrees", "agrees as printed")
    change = c.get("log10_change")
    if c["pattern"] is not None and c.get("value"):
        change = math.log10(abs(c["pattern"]["value"] / c["value"]))
    return (not agrees, not c["plausible"], c["pattern"] is None,
            round(abs(change), 9) if change is not None else math.inf, c["parameter"].startswith("output:"),
            c["parameter"])


def _pair(row: _Row, p: Parameter, q: Parameter, rows, statuses, row_id, rounds: int = 3) -> dict:
    """A small grid (5 x 5 over +-DECADES) refined ``rounds`` times (3 x 3, half the step each
    time) for two parameters: the smallest change that brings the row within its tolerance and
    breaks the fewest rows reproduced today, else the point nearest to its band."""
    t = row.t

    def at(x):
        return {p.path: p.value * 10.0 ** x[0], q.path: q.value * 10.0 ** x[1]}

    def score(x):
        d = t.distance(_num(row.value(at(x))))
        broken = sum(m["was"] == "reproduced" and m["status"] != "reproduced"
                     for m in _also_moves(row.ev, row.res, at(x), rows, statuses, row_id)) if d == 0 else 0
        return (d > 0, broken, d if d > 0 else math.hypot(*x), math.hypot(*x))

    step = DECADES / 2
    pts = [(a * step, b * step) for a in range(-2, 3) for b in range(-2, 3)]
    best = min(pts, key=score)
    for _ in range(rounds):
        step /= 2
        pts = [(best[0] + a * step, best[1] + b * step) for a in (-1, 0, 1) for b in (-1, 0, 1)]
        best = min((x for x in pts if abs(x[0]) <= DECADES and abs(x[1]) <= DECADES), key=score)
    sc = score(best)
    moves = _also_moves(row.ev, row.res, at(best), rows, statuses, row_id)
    broken = [m["row"] for m in moves if m["was"] == "reproduced" and m["status"] != "reproduced"]
    return {"parameters": [p.path, q.path], "printed": [p.printed, q.printed],
            "needed": [p.value * 10.0 ** best[0], q.value * 10.0 ** best[1]],
            "rel_change": [10.0 ** best[0] - 1.0, 10.0 ** best[1] - 1.0],
            "agrees": not sc[0], "distance": sc[2] if sc[0] else 0.0, "reading": t.reading,
            "plausible": not sc[0] and not broken, "breaks": broken, "also_moves": moves}


def search_row(row: dict, params: list[Parameter], evaluators: dict[str, Callable], rows: list[dict],
               statuses: dict, ev: _Evaluations | None = None, pairs: bool = True) -> dict:
    """Every candidate of one row, ranked; ``best_pair`` when no single input brings it within its tolerance."""
    decl = row.get("counterfactual") or {}
    evaluator = decl.get("evaluator", row["result"])
    if evaluator not in evaluators:
        raise CounterfactualError(f"published entry '{row['id']}': no counterfactual evaluator for result "
                                  f"{evaluator!r} (declare Entry(counterfactual=...) in the paper's PAPER)")
    ev = ev or _Evaluations(evaluators, {})
    own = [r for r in rows if r["result"] == evaluator or f"{r['result']}/{r['key']}" in ev(evaluator, {})]
    cands, best_pair, outputs, nearest = [], None, [], None
    for t in targets_of(row):
        rr = _Row(t, evaluator, ev)
        for p in params:
            cands.append(_candidate(rr, p, _single(rr, p), own, statuses, row["id"]))
        if t.own:
            nearest = output_nearest(row, rr.value({}))
            pat = output_patterns(row, rr.value({}))
            if pat:
                outputs.append({"parameter": f"output:{row['id']}", "printed": pat["printed"], "printed_unit": row.get("unit", ""),
                                "value": row["value"], "needed": rr.value({}), "rel_change": rr.value({}) / row["value"] - 1.0,
                                "log10_change": math.log10(abs(rr.value({}) / row["value"])), "pattern": pat,
                                "patterns": [pat],
                                "status": "agrees", "plausible": True, "breaks": [], "also_moves": [],
                                "reading": None})
    cands = sorted(cands + outputs, key=_rank)
    if pairs and not any(c["status"] in ("agrees", "agrees as printed") and c["plausible"] for c in cands):
        found = []
        by_path = {p.path: p for p in params}
        combos = [(by_path[a], by_path[b]) for a, b in decl["pairs"]] if "pairs" in decl \
            else list(itertools.combinations(params, 2))
        for t in targets_of(row):
            rr = _Row(t, evaluator, ev)
            for p, q in combos:
                found.append(_pair(rr, p, q, own, statuses, row["id"]))
        if found:
            best_pair = min(found, key=lambda b: (not b["agrees"], not b["plausible"], b["distance"],
                                                  math.hypot(*[math.log10(1 + x) for x in b["rel_change"]])))
    out = {"row": row["id"], "candidates": cands, "best_pair": best_pair}
    if nearest is not None:
        out["output_nearest"] = nearest
    return out


def _fmt(x) -> str:
    return "null" if x is None else f"{x:.4g}" if isinstance(x, float) else str(x)


def best_sentence(entry: dict) -> str:
    """One sentence for a finding's row: its best candidate (printed, needed, change, pattern,
    what else moves), or "no single printed value; best pair ..."."""
    cands = entry["candidates"]
    best = cands[0] if cands else None
    near = entry.get("output_nearest")
    out_tail = ""
    if near is not None and not near["matches"]:
        out_tail = (f"; printed output {near['printed']} is no typographic pattern of the computed {_fmt(near['computed'])}"
                    f" (nearest: {near['kind']}, {near['meant']} = {_fmt(near['value'])}, computed x{near['ratio']:.3g})")
    skipped = entry.get("inputs_not_searched")
    skip_tail = f"; inputs not searched ({skipped['why']}: {', '.join(skipped['parameters'])})" if skipped else ""
    if best is None:
        if out_tail or skip_tail:
            return f"{entry['row']}: no single printed value{out_tail}{skip_tail}."
        return f"{entry['row']}: no candidate declared."
    if best["status"] == "agrees as printed":
        return f"{entry['row']}: agrees as printed (no change needed)."
    def single(c):
        unit = f" {c['printed_unit']}" if c.get("printed_unit") else ""
        shown = f"printed {c['printed']}{unit} ({_fmt(c['value'])})" if c["printed"] else f"{_fmt(c['value'])} (not printed)"
        pats = c.get("patterns") or ([c["pattern"]] if c["pattern"] else [])
        pat = ("; pattern" + ("s" if len(pats) > 1 else "") + ": " + ", ".join(
            f"{m['kind']} ({m['printed']} -> {m['meant']})" for m in pats[:3])
            + (f" and {len(pats) - 3} more" if len(pats) > 3 else "")) if pats else ""
        moves = c["also_moves"]
        broken = f", breaks {', '.join(c['breaks'])}" if c["breaks"] else ""
        also = (f"; also moves {len(moves)} row{'s' if len(moves) != 1 else ''}{broken}" if moves else "; moves no other row")
        return f"{c['parameter']} {shown} -> {_fmt(c['needed'])} ({c['rel_change']:+.1%}){pat}{also}"

    reading = f" [{best['reading']}]" if best.get("reading") else ""
    if best["status"] == "agrees" and best["plausible"]:
        return f"{entry['row']}{reading}: {single(best)}{skip_tail}."
    bp = entry.get("best_pair")
    out = [c for c in cands if c["status"] == "outside the range"]
    tail = f"; outside the range: {', '.join(c['parameter'] for c in out)}" if out else ""
    near = f" (nearest single, not plausible: {single(best)})" if best["status"] == "agrees" else ""
    if bp:
        pair = " and ".join(f"{a} {_fmt(b)} ({c:+.1%})" for a, b, c in zip(bp["parameters"], bp["needed"], bp["rel_change"]))
        state = ("agrees" + ("" if bp["plausible"] else f", breaks {', '.join(bp['breaks'])}")) if bp["agrees"] \
            else f"nearest, {_fmt(bp['distance'])} from the band"
        return f"{entry['row']}{reading}: no single printed value{near}; best pair {pair} ({state}){tail}{out_tail}{skip_tail}."
    return f"{entry['row']}{reading}: no single printed value{near}{tail}{out_tail}{skip_tail}."


def analyse(findings: list[dict], rows: list[dict], statuses: dict, evaluators: dict[str, Callable],
            parameters: Callable[[str], Parameter], *, expensive: bool = False, pairs: bool = True) -> dict:
    """``{finding id: {kind, rows: [search_row ...], best}}`` for every finding in :data:`SCOPE`:
    each of its rows that deviates today and declares candidates (rows declared ``expensive``
    only when ``expensive``); ``evaluations``: how many evaluations it took."""
    ev = _Evaluations(evaluators, {})
    out = {}
    for f in findings:
        if f.get("kind") not in SCOPE:
            continue
        entries, skipped = [], []
        for row in rows:
            if row.get("finding") != f["id"]:
                continue
            if row["id"] not in statuses:
                skipped.append({"row": row["id"], "why": f"result {row['result']} not read by the counterfactual result"})
                continue
            if statuses[row["id"]] != "deviation":
                continue
            decl = row.get("counterfactual")
            if not decl:
                skipped.append({"row": row["id"], "why": "no candidates declared"})
                continue
            lazy = decl.get("expensive") and not expensive
            if lazy and "outputs" not in decl:
                skipped.append({"row": row["id"], "why": "expensive (config option expensive: true)"})
                continue
            # an expensive row that declares ``outputs`` still has its printed output tried: that
            # needs only its value at the printed inputs (no search over the inputs)
            params = [] if lazy else [parameters(path) for path in decl["parameters"]]
            entry = search_row(row, params, evaluators, rows, statuses, ev, pairs=pairs and not lazy)
            if lazy:
                entry["inputs_not_searched"] = {"why": "expensive, config option expensive: true",
                                                "parameters": list(decl["parameters"])}
            entry["sentence"] = best_sentence(entry)
            entries.append(entry)
        ranked = sorted((c for e in entries for c in e["candidates"]), key=_rank)
        out[f["id"]] = {"kind": f["kind"], "rows": entries, "skipped": skipped,
                        "best": ranked[0] if ranked else None,
                        "sentence": " ".join(e["sentence"] for e in entries) if entries else
                        ("not searched: " + "; ".join(f"{s['row']} ({s['why']})" for s in skipped) if skipped
                         else "no deviating row")}
    return {"findings": out, "evaluations": ev.count}


# --------------------------------------------------------------------------------- the paper's run

def evaluators_of(paper: str, data_dir, needs: dict) -> dict[str, Callable]:
    """``{result: evaluate}`` from the paper's declarations (``Entry.counterfactual``:
    ``"module:function"``, a factory ``(data_dir, needs) -> evaluate(overrides)``)."""
    import importlib

    from replicate import registry

    out = {}
    for e in registry.paper(paper).results:
        spec = getattr(e, "counterfactual", "")
        if spec:
            mod, _, fn = spec.partition(":")
            out[e.result] = getattr(importlib.import_module(mod), fn)(data_dir, needs)
    return out


def statuses_today(rows: list[dict], needs: dict) -> dict:
    """Each row's status against the summaries in ``needs`` (its own value and tolerance: the
    comparison of :func:`replicate.check.check_entry` without the fields that read other
    summaries); rows of results not in ``needs`` are left out."""
    out = {}
    for e in rows:
        if e["result"] not in needs:
            continue
        try:
            v = pick(needs[e["result"]], e)
        except InputError:
            continue
        out[e["id"]] = check_entry(plain(e), v)["status"]
    return out


def compute_paper(paper: str, options: dict, data_dir, needs: dict):
    """The ``counterfactual`` result of a paper: every finding in :data:`SCOPE` with its rows'
    candidates (``what_would_agree``: {finding id: [candidates, ranked]}), the per-row detail
    (``findings``), the number of evaluations and which rows were searched."""
    import time
    from pathlib import Path

    from replicate.check import load_published
    from replicate.params import load_items, paper_path, printed_of
    from replicate.runtime.result import Result

    data_dir = Path(data_dir)
    rows = load_published(data_dir / "published.yaml")
    findings = load_items(data_dir / "findings.yaml", "findings")
    docs = {}

    def parameter(path):
        doc, inner, where = paper_path(data_dir, path, docs)
        p = printed_of(doc, inner, str(where))
        return Parameter(path, p["value"], p["printed"], p["printed_unit"], p["factor"], p["power"])

    t0 = time.perf_counter()
    evaluators = evaluators_of(paper, data_dir, needs)
    statuses = statuses_today(rows, needs)
    res = analyse(findings, [r for r in rows if r["kind"] != "design input"], statuses, evaluators, parameter,
                  expensive=bool(options.get("expensive", False)), pairs=bool(options.get("pairs", True)))
    wwa = {fid: sorted((c for r in f["rows"] for c in r["candidates"]), key=_rank) for fid, f in res["findings"].items()}
    values = {"what_would_agree": {fid: [_jsonable(c) for c in cs] for fid, cs in wwa.items()},
              "findings": _jsonable(res["findings"]), "evaluations": res["evaluations"],
              "searched_rows": sorted(r["row"] for f in res["findings"].values() for r in f["rows"]),
              "scope": list(SCOPE)}
    units = {"what_would_agree": "per finding: candidates ranked (parameter: dotted path; needed in parameters.yaml's "
                                 "unit; rel_change = needed / value - 1)",
             "findings": "per finding: rows searched, each with its candidates, best pair and sentence",
             "evaluations": "count of evaluations (cached by overrides)", "searched_rows": "row ids",
             "scope": "finding kinds searched"}
    return Result(values=values, units=units, provenance={"counterfactual_seconds": round(time.perf_counter() - t0, 3)})


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x
