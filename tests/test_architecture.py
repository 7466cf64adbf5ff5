"""The layers of docs/architecture.md hold in src/: no import points up a layer, no import
circle, no private name imported from another module. Every import is counted, the
function-local ones included (``import x``, ``from x import y``, module attributes
``m._name`` of an imported project module)."""
import ast
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
DOC = ROOT / "docs" / "architecture.md"


def _layers() -> list[tuple[str, list[str]]]:
    """``[(layer, [module prefixes])]`` bottom first, from the table of docs/architecture.md."""
    out, table = [], False
    for line in DOC.read_text().splitlines():
        if line.startswith("| layer |"):
            table = True
            continue
        if table and line.startswith("|---"):
            continue
        if table and line.startswith("| "):
            cells = [c.strip() for c in line.strip("|").split("|")]
            out.append((cells[0], re.findall(r"`([\w.]+)`", cells[1])))
        elif table:
            break
    return out


LAYERS = _layers()


def _modules() -> dict[str, Path]:
    out = {}
    for f in sorted((SRC / "replicate").rglob("*.py")):
        m = ".".join(f.relative_to(SRC).with_suffix("").parts)
        out[m[:-9] if m.endswith(".__init__") else m] = f
    return out


MODULES = _modules()


def _resolve(name: str) -> str | None:
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def layer_of(module: str) -> int:
    """Index of the layer whose longest prefix names ``module``."""
    best = None
    for i, (_, prefixes) in enumerate(LAYERS):
        for p in prefixes:
            if (module == p or module.startswith(p + ".")) and (best is None or len(p) > best[1]):
                best = (i, len(p))
    if best is None:
        raise AssertionError(f"{module} is in no layer of {DOC.relative_to(ROOT)}")
    return best[0]


def imports(module: str) -> tuple[set, list]:
    """``(project modules imported, [private names taken from another module])``."""
    tree = ast.parse(MODULES[module].read_text())
    out, private, alias = set(), [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("replicate"):
                    out.add(_resolve(a.name))
                    alias[a.asname or a.name.split(".")[0]] = a.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("replicate"):
            for a in node.names:
                sub = f"{node.module}.{a.name}"
                target = sub if sub in MODULES else _resolve(node.module)
                out.add(target)
                if target == sub:
                    alias[a.asname or a.name] = sub
                elif a.name.startswith("_") and not a.name.startswith("__"):
                    private.append(f"line {node.lineno}: from {node.module} import {a.name}")
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in alias \
                and node.attr.startswith("_") and not node.attr.startswith("__"):
            private.append(f"line {node.lineno}: {node.value.id}.{node.attr} ({alias[node.value.id]})")
    out.discard(None)
    out.discard(module)
    # a submodule naming its own package (``from replicate.report import kit``) is not an arrow
    return {t for t in out if not module.startswith(t + ".")}, private


GRAPH = {m: imports(m) for m in MODULES}


def test_the_table_names_every_module_once():
    assert [name for name, _ in LAYERS][:2] == ["base", "core"] and len(LAYERS) >= 6
    prefixes = [p for _, ps in LAYERS for p in ps]
    assert len(prefixes) == len(set(prefixes))
    for m in MODULES:
        layer_of(m)  # raises for a module no layer names


def test_no_import_points_up_a_layer():
    up = [f"{m} ({LAYERS[layer_of(m)][0]}) imports {t} ({LAYERS[layer_of(t)][0]})"
          for m, (ts, _) in GRAPH.items() for t in sorted(ts) if layer_of(t) > layer_of(m)]
    assert not up, "\n".join(up)


def test_no_import_circle():
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))
    index, low, stack, on, circles = {}, {}, [], set(), []

    def visit(v):  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(GRAPH[v][0]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                circles.append(sorted(comp))

    for v in sorted(GRAPH):
        if v not in index:
            visit(v)
    assert not circles, circles


def test_no_private_name_is_imported_across_modules():
    bad = [f"{m}: {p}" for m, (_, private) in GRAPH.items() for p in private]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("snippet, found", [
    ("from replicate.report import _Raw\n", ["line 1: from replicate.report import _Raw"]),
    ("from replicate import diff\nx = diff._fmt(1)\n", ["line 2: diff._fmt (replicate.diff)"]),
    ("from replicate.report import kit\n", []),
])
def test_the_walk_sees_private_names(tmp_path, snippet, found, monkeypatch):
    """The walk itself: a private name, by import or by attribute, is found (so the test above can fail)."""
    f = tmp_path / "probe.py"
    f.write_text(snippet)
    monkeypatch.setitem(MODULES, "replicate.probe", f)
    assert imports("replicate.probe")[1] == found
