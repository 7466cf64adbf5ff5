"""Loading and validating ``data/<paper>/*.yaml`` (published parameters and choices).

Parameter files hold each value with its source::

    J1: {value: 0.508e-3, unit: kg m^2, source: "Table 1 (0.508 g m^2)"}

:func:`load_yaml` rejects duplicate keys and YAML errors with one-line messages;
:func:`get` reads one value and checks its type and range, naming file and key.
Each paper's ``params.py`` builds frozen dataclasses from these.
"""
from __future__ import annotations

import difflib
import math
from pathlib import Path
from typing import Any

from replicate.errors import InputError

__all__ = ["ParameterError", "load_yaml", "load_items", "get", "check_keys", "require_positive", "require_nonnegative", "DATA_ROOT",
           "NearOptimal", "near_optimal", "SAMPLERS", "PRINTED_UNITS", "parse_printed", "check_printed",
           "printed_of", "resolve_path", "paper_path"]

#: data/ next to src/ (cli may point elsewhere with REPLICATE_DATA)
DATA_ROOT = Path(__file__).resolve().parents[2] / "data"


#: the fields of a ``{value:, unit:, source:}`` node that :func:`get` reads (others are free text,
#: but a near-miss of these, e.g. ``unt`` or ``units``, is an error)
NODE_KEYS = ("value", "unit")


class ParameterError(InputError):
    """Bad parameter or config input: one line naming file, key and problem."""


def _loader(fast: bool = True):
    """A strict safe loader (duplicate keys are errors); ``fast`` uses libyaml when present
    (~15x faster on published.yaml), the pure-Python one has the better error messages."""
    import yaml

    base = getattr(yaml, "CSafeLoader", yaml.SafeLoader) if fast else yaml.SafeLoader

    class UniqueKeyLoader(base):
        pass

    def construct_mapping(loader, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in seen:
                raise ParameterError(f"duplicate key '{key}' (line {key_node.start_mark.line + 1})")
            seen.add(key)
        return base.construct_mapping(loader, node, deep=deep)

    UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)
    return UniqueKeyLoader


def load_yaml(path) -> Any:
    """Parse a YAML file strictly: duplicate keys, syntax errors and empty files are errors."""
    import yaml

    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ParameterError(f"{path}: no such file") from None
    except UnicodeDecodeError:
        raise ParameterError(f"{path}: not UTF-8 text") from None
    if not text.strip():
        raise ParameterError(f"{path}: file is empty")
    try:
        try:
            return yaml.load(text, Loader=_loader())  # noqa: S506 (SafeLoader subclass)
        except yaml.YAMLError:
            return yaml.load(text, Loader=_loader(fast=False))  # noqa: S506 (re-raise with the clearer message)
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ParameterError(f"{path}: YAML syntax error{where}: {problem}") from None


def load_items(path, key: str, error=None, *, bare_list: bool = False) -> list[dict]:
    """The items of a file that is a list of mappings under ``key`` (``claims``, ``errata``,
    ``findings``, ``criteria``): ``[]`` when the file does not exist; otherwise each item, in
    order, after the checks every such file shares (one line, raised as ``error``, default
    :class:`ParameterError`): the top level holds the list (``bare_list``: or is it), and each
    item is a mapping."""
    error = error or ParameterError
    path = Path(path)
    if not path.is_file():
        return []
    doc = load_yaml(path)
    items = doc.get(key) if isinstance(doc, dict) else (doc if bare_list else None)
    if not isinstance(items, list):
        raise error(f"{path}: must be a list of {key} (or a mapping with a list '{key}')" if bare_list
                    else f"{path}: top level must be a mapping with a list '{key}'")
    for i, item in enumerate(items):
        if not isinstance(item, dict):
            raise error(f"{path}: {key}[{i}] must be a mapping")
    return items


def check_keys(doc: dict, allowed, path, where: str = "") -> None:
    """Reject unknown keys."""
    if not isinstance(doc, dict):
        raise ParameterError(f"{path}: {where or 'top level'} must be a mapping")
    unknown = sorted(set(doc) - set(allowed))
    if unknown:
        raise ParameterError(f"{path}: unknown key '{where + '.' if where else ''}{unknown[0]}'"
                             f" (allowed: {', '.join(sorted(allowed))})")


def get(doc: dict, key: str, path, *, kind=float, positive=False, nonnegative=False, lo=None, hi=None,
        unit: str | None = None) -> Any:
    """One parameter from ``doc[key]`` (a bare value or ``{value:, unit:, source:}``).

    Raises :class:`ParameterError` naming file and key for a missing key, a wrong type,
    NaN/inf, a value out of range, or a unit that differs from ``unit``.
    """
    if not isinstance(doc, dict) or key not in doc:
        raise ParameterError(f"{path}: missing required key '{key}'")
    node = doc[key]
    if isinstance(node, dict):
        if "value" not in node:
            raise ParameterError(f"{path}: key '{key}' has no 'value'")
        for name in sorted(map(str, node)):  # a misspelt 'unit' would silently skip the unit check
            near = difflib.get_close_matches(name, NODE_KEYS, n=1, cutoff=0.7)
            if near and near[0] != name:
                raise ParameterError(f"{path}: key '{key}' has unknown field '{name}' (did you mean '{near[0]}'?)")
        if unit is not None and node.get("unit", unit) != unit:
            raise ParameterError(f"{path}: key '{key}' has unit {node.get('unit')!r}, expected {unit!r}")
        value = node["value"]
    else:
        value = node
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            hint = ""
            if isinstance(value, str):
                try:
                    float(value)
                    hint = " (YAML reads an exponent without a decimal point, e.g. 1e-3, as text: write 1.0e-3)"
                except ValueError:
                    pass
            raise ParameterError(f"{path}: key '{key}' must be a number, got {type(value).__name__} {value!r}{hint}")
        value = float(value)
        if not math.isfinite(value):
            raise ParameterError(f"{path}: key '{key}' must be finite, got {value}")
        if positive and not value > 0:
            raise ParameterError(f"{path}: key '{key}' must be positive, got {value}")
        if nonnegative and value < 0:
            raise ParameterError(f"{path}: key '{key}' must be non-negative, got {value}")
        if lo is not None and value < lo or hi is not None and value > hi:
            raise ParameterError(f"{path}: key '{key}' must lie in [{lo}, {hi}], got {value}")
    elif kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParameterError(f"{path}: key '{key}' must be an integer, got {value!r}")
        if positive and value <= 0 or lo is not None and value < lo or hi is not None and value > hi:
            raise ParameterError(f"{path}: key '{key}' out of range, got {value}")
    elif not isinstance(value, kind):
        raise ParameterError(f"{path}: key '{key}' must be {kind.__name__}, got {type(value).__name__}")
    return value


def _finite_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def require_positive(where: str, fields: dict, what: str = "") -> None:
    """Dataclass-constructor check: each ``{name: value}`` is a finite number > 0, else a
    one-line :class:`ParameterError` ``"<where>: '<name>' must be positive and finite"``."""
    for k, v in fields.items():
        if not (_finite_number(v) and v > 0):
            raise ParameterError(f"{where}: {what}'{k}' must be positive and finite, got {v!r}")


def require_nonnegative(where: str, fields: dict, what: str = "") -> None:
    """As :func:`require_positive`, for values that may be zero."""
    for k, v in fields.items():
        if not (_finite_number(v) and v >= 0):
            raise ParameterError(f"{where}: {what}'{k}' must be non-negative and finite, got {v!r}")


#: samplers of a calibration's near-optimal set (issue 27, item 4; docs/formats.md "Calibration spread")
SAMPLERS = ("sobol", "sobol_local", "interval")


class NearOptimal:
    """``near_optimal`` of a parameters file: the registered sampler of a calibration's
    near-optimal set (issue 27, item 4). ``tolerance`` (relative objective above the optimum),
    ``sampler`` (:data:`SAMPLERS`), ``domain_decades`` (half-width per log10 coordinate around
    the optimum; for ``sobol_local`` the cap of each principal half-width), ``points``,
    ``seed``, ``predictions_on`` (members whose predictions are computed: the optimum and the
    first ones in sample order), ``axis_scale`` (``sobol_local`` only: each principal
    half-width as a multiple of the Gauss-Newton ellipsoid's semi-axis)."""

    __slots__ = ("tolerance", "sampler", "domain_decades", "points", "seed", "predictions_on", "axis_scale")

    def __init__(self, tolerance, sampler, domain_decades, points, seed, predictions_on, axis_scale=None):
        self.tolerance, self.sampler, self.domain_decades = tolerance, sampler, domain_decades
        self.points, self.seed, self.predictions_on = points, seed, predictions_on
        self.axis_scale = axis_scale

    def as_dict(self) -> dict:
        """The registered values (``axis_scale`` only for the ``sobol_local`` sampler)."""
        return {k: getattr(self, k) for k in self.__slots__ if k != "axis_scale" or self.axis_scale is not None}

    def __eq__(self, other):
        return isinstance(other, NearOptimal) and self.as_dict() == other.as_dict()

    def __repr__(self):
        return f"NearOptimal({', '.join(f'{k}={v!r}' for k, v in self.as_dict().items())})"


def near_optimal(doc: dict, path) -> NearOptimal:
    """The ``near_optimal`` section of a parameters file ``doc`` (read from ``path``), validated:
    a missing key, an unknown sampler, a tolerance outside (0, 1], a non-positive domain or
    count, a Sobol count that is not a power of two, or ``predictions_on`` above ``points`` is a
    one-line :class:`ParameterError`."""
    if "near_optimal" not in doc:
        raise ParameterError(f"{path}: missing required key 'near_optimal'")
    sec = doc["near_optimal"]
    keys = NearOptimal.__slots__
    check_keys(sec, keys, path, "near_optimal")
    for k in keys[:-1]:
        if k not in sec:
            raise ParameterError(f"{path}: missing required key 'near_optimal.{k}'")
    where = f"{path}: near_optimal"
    tol = get(sec, "tolerance", where, hi=1.0, positive=True)
    sampler = get(sec, "sampler", where, kind=str)
    if sampler not in SAMPLERS:
        raise ParameterError(f"{where}: key 'sampler' must be one of {', '.join(SAMPLERS)}, got {sampler!r}")
    decades = get(sec, "domain_decades", where, positive=True, unit="decade")
    points = get(sec, "points", where, kind=int, positive=True)
    if sampler.startswith("sobol") and points & (points - 1):
        raise ParameterError(f"{where}: key 'points' must be a power of two for the Sobol sampler, got {points}")
    seed = get(sec, "seed", where, kind=int, lo=0)
    on = get(sec, "predictions_on", where, kind=int, positive=True)
    if on > points:
        raise ParameterError(f"{where}: key 'predictions_on' ({on}) exceeds 'points' ({points})")
    scale = None
    if sampler == "sobol_local":
        if "axis_scale" not in sec:
            raise ParameterError(f"{where}: the sobol_local sampler needs 'axis_scale' (half-width per semi-axis)")
        scale = get(sec, "axis_scale", where, positive=True)
    elif "axis_scale" in sec:
        raise ParameterError(f"{where}: key 'axis_scale' is for the sobol_local sampler only (sampler is {sampler!r})")
    return NearOptimal(tol, sampler, decades, points, seed, on, scale)


#: the units a paper prints a parameter in (``printed_unit``): ``{printed unit: (SI unit, factor)}``,
#: SI value = factor x printed number (issue 31, item 1). "N m s/rad/s" is Damaren 2000's K_d as
#: printed: the number is the SI value in N m s/rad (errata.yaml kd_units).
PRINTED_UNITS = {
    "": ("", 1.0), "kg": ("kg", 1.0), "g": ("kg", 1e-3), "m": ("m", 1.0), "mm": ("m", 1e-3), "s": ("s", 1.0),
    "s^-1": ("1/s", 1.0), "1/s": ("1/s", 1.0), "rad": ("rad", 1.0), "deg": ("rad", math.pi / 180.0),
    "rad/s": ("rad/s", 1.0), "Hz": ("rad/s", 2.0 * math.pi), "kg m^2": ("kg m^2", 1.0), "g m^2": ("kg m^2", 1e-3),
    "g m^2 s^2": ("kg m^2 s^2", 1e-3), "N m/rad": ("N m/rad", 1.0), "N m s/rad": ("N m s/rad", 1.0),
    "N m s/rad/s": ("N m s/rad", 1.0), "N/m": ("N/m", 1.0), "m/(N s)": ("m/(N s)", 1.0), "Pa": ("Pa", 1.0),
    "GPa": ("Pa", 1e9), "m^4": ("m^4", 1.0), "counts/rev": ("counts/rev", 1.0), "m/s": ("m/s", 1.0),
}

#: a printed number: decimal digits with an optional exponent ("0.508", "6.4e-2", "70e9"), an
#: optional factor of pi ("pi/4", "-pi/4", "2pi"), or a product of two numbers ("4000x4")
_PRINTED = __import__("re").compile(
    r"^(?P<sign>[+-]?)(?:(?P<num>\d+\.?\d*(?:e[+-]?\d+)?)(?:x(?P<times>\d+))?)?(?P<pi>pi)?(?:/(?P<div>\d+))?$")


def parse_printed(text) -> float | None:
    """The number a ``printed`` string states (module :data:`_PRINTED`), or None when it is not
    one."""
    if not isinstance(text, str):
        return None
    m = _PRINTED.match(text.strip())
    if m is None or not (m["num"] or m["pi"]):
        return None
    v = float(m["num"]) if m["num"] else 1.0
    if m["times"]:
        v *= float(m["times"])
    if m["pi"]:
        v *= math.pi
    if m["div"]:
        if float(m["div"]) == 0:
            return None
        v /= float(m["div"])
    return -v if m["sign"] == "-" else v


def _printed_leaves(printed, value, where):
    """Pairs (printed string, SI number) of a node's ``printed`` and ``value`` (nested lists in step)."""
    if isinstance(printed, list):
        if not isinstance(value, list) or len(value) != len(printed):
            raise ParameterError(f"{where}: 'printed' has {len(printed)} entries, the value "
                                 f"{'is not a list' if not isinstance(value, list) else f'has {len(value)}'}")
        out = []
        for i, (p, v) in enumerate(zip(printed, value)):
            out += _printed_leaves(p, v, f"{where}[{i}]")
        return out
    return [(printed, value, where)]


def check_printed(doc, path) -> int:
    """Every ``printed:`` of a parameters file against its SI value (issue 31, item 1): a node
    ``{value (or rows), unit, printed, printed_unit[, printed_power]}`` holds when the printed
    string parses as a number (:func:`parse_printed`), ``printed_unit`` is one of
    :data:`PRINTED_UNITS` whose SI unit is the node's ``unit``, and factor x number^power equals
    the value to 1e-9 relative. Returns the count of printed numbers; a problem is one line
    (:class:`ParameterError`) naming file, key and the two numbers."""
    count = 0

    def walk(node, where):
        nonlocal count
        if not isinstance(node, dict):
            return
        if "printed" in node or "printed_unit" in node:
            count += _check_node(node, where, path)
        for k, v in node.items():
            if isinstance(v, dict):
                walk(v, f"{where}.{k}" if where else str(k))

    walk(doc, "")
    return count


def _check_node(node, where, path) -> int:
    w = f"{path}: key '{where}'"
    if "printed" not in node or "printed_unit" not in node:
        raise ParameterError(f"{w}: 'printed' and 'printed_unit' go together (one is missing)")
    pu = node["printed_unit"]
    if pu not in PRINTED_UNITS:
        raise ParameterError(f"{w}: printed_unit {pu!r} is not a known printed unit (known: "
                             f"{', '.join(repr(u) for u in PRINTED_UNITS)})")
    si, factor = PRINTED_UNITS[pu]
    unit = node.get("unit", "")
    if unit == pu:  # a value kept in the printed unit (Damaren 2000's Table 2 rows, g m^2)
        si, factor = unit, 1.0
    if si != unit:
        raise ParameterError(f"{w}: printed_unit {pu!r} is in {si!r}, the value's unit is {unit!r}")
    power = node.get("printed_power", 1)
    if isinstance(power, bool) or not isinstance(power, (int, float)) or power == 0:
        raise ParameterError(f"{w}: printed_power must be a non-zero number, got {power!r}")
    value = node["value"] if "value" in node else node.get("rows")
    leaves = _printed_leaves(node["printed"], value, w)
    for text, v, lw in leaves:
        num = parse_printed(text)
        if num is None:
            raise ParameterError(f"{lw}: printed {text!r} is not a number as printed (digits, e.g. '0.508', "
                                 f"'6.4e-2', 'pi/4', '4000x4')")
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ParameterError(f"{lw}: printed {text!r} needs a numeric value, got {v!r}")
        # the value is factor x printed; with printed_power p the paper prints value^p (in its unit)
        si_value = factor * num if power == 1 else (factor * num) ** (1.0 / power)
        if not math.isclose(si_value, float(v), rel_tol=1e-9, abs_tol=0.0):
            raise ParameterError(f"{lw}: printed {text!r} {pu} is {si_value:.10g} {si}, not the value {v!r}")
    return len(leaves)


def resolve_path(doc, dotted: str, where=""):
    """The node a dotted path names in a parameters document (``apparatus.J2``,
    ``table2_configurations.rows.5.1``): ``(quantity node, index path into its value)``. A
    step through a ``{value: ...}`` or ``{rows: ...}`` node continues into the value. A bad
    path is a one-line :class:`ParameterError`."""
    parts = [p for p in str(dotted).split(".")]
    node, i = doc, 0
    while i < len(parts):
        p = parts[i]
        if isinstance(node, dict) and p in node and isinstance(node[p], dict):
            node = node[p]
            i += 1
            if "value" in node and not isinstance(node["value"], dict):
                break
            if i < len(parts) and parts[i] == "rows" and "rows" in node:
                break
            continue
        raise ParameterError(f"{where or 'parameters'}: dotted path {dotted!r} names no parameter "
                             f"(no key {p!r} at {'.'.join(parts[:i]) or 'the top level'})")
    if not (isinstance(node, dict) and ("value" in node or "rows" in node)):
        raise ParameterError(f"{where or 'parameters'}: dotted path {dotted!r} names a section, not a parameter")
    rest = parts[i:]
    if rest and rest[0] == "rows":
        rest = rest[1:]
    value = node["value"] if "value" in node else node["rows"]
    idx = []
    for r in rest:
        if not (r.isdigit() and isinstance(value, list) and int(r) < len(value)):
            raise ParameterError(f"{where or 'parameters'}: dotted path {dotted!r}: no index {r!r} in "
                                 f"{'a list of ' + str(len(value)) if isinstance(value, list) else 'a scalar'}")
        value = value[int(r)]
        idx.append(int(r))
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(f"{where or 'parameters'}: dotted path {dotted!r} names {value!r}, not a number")
    return node, tuple(idx)


def printed_of(doc, dotted: str, where="") -> dict:
    """What a dotted path's parameter is and how the paper prints it: ``{value (SI), unit,
    printed (string or None), printed_unit, factor (SI per printed unit), power}`` (printed None:
    a value the paper does not print, e.g. a handbook constant or a choice)."""
    node, idx = resolve_path(doc, dotted, where)
    value = node["value"] if "value" in node else node["rows"]
    printed = node.get("printed")
    for j in idx:
        value = value[j]
        printed = printed[j] if isinstance(printed, list) else None  # a list value needs a list of printed
    pu = node.get("printed_unit")
    si, factor = PRINTED_UNITS.get(pu, (node.get("unit", ""), 1.0)) if pu is not None else (node.get("unit", ""), 1.0)
    if pu is not None and node.get("unit", "") == pu:
        si, factor = pu, 1.0
    return {"value": float(value), "unit": node.get("unit", si), "printed": printed if isinstance(printed, str) else None,
            "printed_unit": pu, "factor": factor, "power": node.get("printed_power", 1)}


def paper_path(data_dir, dotted: str, docs: dict | None = None):
    """Where a dotted path of a paper's counterfactual declarations lives: ``(document, path
    in it, file)``. A path names ``data/<paper>/parameters.yaml`` (``apparatus.J2``), or, when
    its first step is no top-level key of parameters.yaml and ``data/<paper>/<step>.yaml``
    exists, that parameter file (Forbes 2011's ``twolink.table3.w``: ``table3.w`` of
    ``twolink.yaml``). ``docs`` caches the parsed files by name. A path that names neither is
    one :class:`ParameterError` line (from :func:`resolve_path` on parameters.yaml)."""
    data_dir = Path(data_dir)
    docs = {} if docs is None else docs

    def doc_of(name):
        if name not in docs:
            docs[name] = load_yaml(data_dir / name)
        return docs[name]

    main = doc_of("parameters.yaml")
    head, _, rest = str(dotted).partition(".")
    if rest and not (isinstance(main, dict) and head in main) and (data_dir / f"{head}.yaml").is_file() \
            and f"{head}.yaml" not in ("published.yaml", "claims.yaml", "findings.yaml", "errata.yaml"):
        return doc_of(f"{head}.yaml"), rest, data_dir / f"{head}.yaml"
    return main, str(dotted), data_dir / "parameters.yaml"
