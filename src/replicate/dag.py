"""Inputs and outputs of each rule of the DAG, as paths relative to the project root.

One definition for ``workflow/rules/common.smk`` (the rules' ``input``/``output``) and for
``python -m replicate list`` (built / missing / stale), so the two never disagree. Imports
nothing heavy: the Snakefile reads it at DAG-build time.

Every function naming a result or figure file takes ``out``, the run's output prefix
(:func:`replicate.project.run_prefix`): ``""`` for the workspace (``results/...``,
``figures/...``), ``"runs/<name>/"`` for a named run. ``data/`` and ``src/`` are never prefixed.
"""
from __future__ import annotations

import re
from pathlib import Path

from replicate.registry import Entry, Figure

__all__ = ["SHARED_CODE", "COMPUTE_PATH", "CHECK_PATH", "FIGURE_PATH", "result_dir", "result_outputs", "result_code",
           "import_closure", "closure_of", "check_code", "check_inputs", "report_code", "result_data", "figure_inputs",
           "figure_outputs", "state", "priorities", "save_scan_cache"]

#: the entry point every job runs through (``python -m replicate ...``): loaded by every job
_ENTRY_FILES = ("src/replicate/__init__.py", "src/replicate/__main__.py", "src/replicate/cli.py",
                "src/replicate/project.py",  # ROOT
                "src/replicate/vocabulary.py")  # the parser's choices (cli.build_parser)
#: what ``cli.cmd_compute`` imports besides the result's module (its options and the record of
#: loaded modules come from ``runtime.job``, whose closure adds config and params);
#: tests/test_dag_code_inputs.py checks it against cli.py's source
COMPUTE_PATH = ("replicate.registry", "replicate.runtime.job", "replicate.runtime.result", "replicate.io.mcaplog",
                "replicate.io.provenance", "replicate.io.tables")
#: what ``cli.cmd_check`` imports
CHECK_PATH = ("replicate.check", "replicate.io.tables")
#: what ``cli.cmd_figure`` imports besides the figure's module
FIGURE_PATH = ("replicate.registry",)


def SHARED_CODE(root=".") -> list[str]:
    """Files every compute job loads whatever its result: the entry point and the closure
    of :data:`COMPUTE_PATH` (the registry, config reading, result and log writing)."""
    return sorted(set(_ENTRY_FILES) | closure_of(COMPUTE_PATH, root))


def result_dir(e: Entry, out: str = "") -> str:
    return f"{out}results/{e.paper}/{e.result}"


def result_outputs(e: Entry, out: str = "") -> list[str]:
    d = result_dir(e, out)
    files = [f"{d}/summary.json"] + [f"{d}/{name}.mcap" for name in e.logs]
    if e.systems:
        files.append(f"{d}/systems.json")
    return files


def result_code(e: Entry, root=".") -> list[str]:
    """The project files a result's compute job loads: the entry point, the compute path
    (:func:`SHARED_CODE`) and the import closure of the result's module
    (:func:`import_closure`: its packages' ``__init__`` files and every project module it
    imports, directly or through others, in-function imports included). Derived from the
    source, never listed by hand; each job records what it really loaded
    (``provenance.modules_loaded``), which must be a subset (tests/test_dag_code_inputs.py)."""
    return sorted(set(SHARED_CODE(root)) | import_closure(e.module, root))


def closure_of(modules, root=".") -> set[str]:
    """Union of :func:`import_closure` over ``modules``."""
    out: set[str] = set()
    for m in modules:
        out |= import_closure(m, root)
    return out


def _module_file(name: str, root: Path) -> Path | None:
    """``replicate.a.b`` -> ``src/replicate/a/b.py`` or ``.../b/__init__.py`` (None if neither)."""
    base = Path("src") / name.replace(".", "/")
    for p in (base.with_suffix(".py"), base / "__init__.py"):
        if (root / p).is_file():
            return p
    return None


_PARSED: dict[tuple[str, float], frozenset[str]] = {}

#: the line scans of earlier DAG builds, by file and modification time (:func:`save_scan_cache`)
SCAN_CACHE = Path(".snakemake") / "replicate" / "imports.json"
_SCAN_LOADED: set[str] = set()
_SCAN_DIRTY = False


def _load_scan_cache(root: Path) -> None:
    """Fill :data:`_PARSED` from ``<root>/.snakemake/replicate/imports.json`` once per root;
    an entry counts only for the file's current modification time and size (a stale or
    unreadable cache is ignored, never trusted)."""
    import json

    key = str(root.resolve())
    if key in _SCAN_LOADED:
        return
    _SCAN_LOADED.add(key)
    try:
        doc = json.loads((root / SCAN_CACHE).read_text())
    except (OSError, ValueError):
        return
    if not isinstance(doc, dict):
        return
    for rel, rec in doc.items():
        try:
            mtime, size, mods = rec
            st = (root / rel).stat()
        except (OSError, ValueError, TypeError):
            continue
        if st.st_mtime_ns == mtime and st.st_size == size:
            _PARSED[(str(root / rel), st.st_mtime)] = frozenset(mods)


def save_scan_cache(root=".") -> None:
    """Write the line scans of this build to ``<root>/.snakemake/replicate/imports.json``
    (atomic; only when a file was scanned anew). The Snakefile calls it after the rules."""
    import json
    import os

    from replicate.io.atomic import atomic_write_bytes

    global _SCAN_DIRTY
    if not _SCAN_DIRTY:
        return
    root = Path(root)
    out = {}
    for (full, _), mods in _PARSED.items():
        f = Path(full)
        try:
            rel = Path(os.path.relpath(f, root))
            st = f.stat()
        except (OSError, ValueError):
            continue
        out[rel.as_posix()] = [st.st_mtime_ns, st.st_size, sorted(mods)]
    path = root / SCAN_CACHE
    try:
        atomic_write_bytes(path, json.dumps(out, sort_keys=True).encode())
    except OSError:
        return  # a read-only tree scans every time
    _SCAN_DIRTY = False


_FROM = re.compile(r"^[ \t]*from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#]+)", re.M)
_IMPORT = re.compile(r"^[ \t]*import[ \t]+([^\n#]+)", re.M)


def _imports(path: Path, name: str, root: Path) -> frozenset[str]:
    """Project modules one file imports anywhere in it (module level or inside functions).

    A line scan, not a parse (ten times faster at DAG-build time): an import statement's
    text inside a docstring counts too, which only over-approximates. Scans persist across
    DAG builds (:data:`SCAN_CACHE`), keyed by the file's modification time and size."""
    global _SCAN_DIRTY
    _load_scan_cache(root)
    full = root / path
    key = (str(full), full.stat().st_mtime)
    if key not in _PARSED:
        _SCAN_DIRTY = True
        text = full.read_text()
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        out = set()
        for m in _IMPORT.finditer(text):
            out.update(a.split()[0] for a in m.group(1).split(",") if a.strip())
        for m in _FROM.finditer(text):
            mod = m.group(1)
            level = len(mod) - len(mod.lstrip("."))
            if level:
                parts = package.split(".")
                rest = mod.lstrip(".")
                mod = ".".join(parts[:len(parts) - level + 1] + ([rest] if rest else []))
            out.add(mod)
            names = m.group(2).strip("() \t\n").replace("\n", " ").split(",")
            out.update(f"{mod}.{a.split()[0]}" for a in names if a.strip())  # "from pkg import module"
        _PARSED[key] = frozenset(m for m in out if m == "replicate" or m.startswith("replicate."))
    return _PARSED[key]


def import_closure(module: str, root=".") -> set[str]:
    """Every project file that importing ``module`` and running it may load: the module, its
    parent packages' ``__init__`` files and, transitively, every ``replicate`` module any of
    them imports, inside functions too (a static over-approximation: an edit to any of them
    reruns the result, never leaves it stale)."""
    root = Path(root)
    key = (module, str(root.resolve()))
    hit = _CLOSURES.get(key)
    if hit is not None and all(_mtime(root / f) == t for f, t in hit.items()):
        return set(hit)  # no file of the closure changed (a new import changes its file's mtime)
    seen: set[str] = set()
    files: set[str] = set()
    todo = [module]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        parts = name.split(".")
        todo += [".".join(parts[:i]) for i in range(1, len(parts))]
        path = _module_file(name, root)
        if path is None:
            continue
        files.add(path.as_posix())
        todo += _imports(path, name, root)
    _CLOSURES[key] = {f: _mtime(root / f) for f in files}
    return files


#: memo of import_closure, validated by the modification times of the files it names
_CLOSURES: dict[tuple[str, str], dict[str, float]] = {}


def _mtime(p: Path) -> float:
    try:
        return p.stat().st_mtime_ns
    except FileNotFoundError:
        return -1.0


def result_data(e: Entry, out: str = "") -> list[str]:
    """Data files, the summaries of the same paper's results it needs, and the files of
    other papers it reads (``Entry.inputs``; those under ``results/`` are the run's)."""
    return ([f"data/{e.paper}/{name}" for name in e.data] + [f"{out}results/{e.paper}/{name}/summary.json"
                                                             for name in e.needs]
            + [f"{out}{i}" if i.startswith("results/") else i for i in e.inputs])


def figure_inputs(paper: str, fig: Figure, entries, root=".", out: str = "") -> list[str]:
    """The saved outputs of the results a figure draws, and the files its job loads: the
    entry point, :data:`FIGURE_PATH` and the import closure of its module (the shared style
    ``figures_common`` among them)."""
    by_name = {e.result: e for e in entries if e.paper == paper}
    files = [f for r in fig.results if r in by_name for f in result_outputs(by_name[r], out)]
    code = set(_ENTRY_FILES) | closure_of(FIGURE_PATH + (f"replicate.{paper}.figures.{fig.module}",), root)
    precision = [FIGURE_PRECISION] if (Path(root) / FIGURE_PRECISION).is_file() else []
    return files + sorted(code) + precision


def check_code(root=".") -> list[str]:
    """The project files a check job loads (``python -m replicate check``)."""
    return sorted(set(_ENTRY_FILES) | closure_of(CHECK_PATH, root))


def check_inputs(e: Entry, entries, root=".", out: str = "") -> list[str]:
    """The summaries of the other results that ``e``'s published rows read (a ``certificate``
    or ``resolution`` naming another result, :func:`replicate.check.ref_results`), among the
    enabled ``entries`` (a result excluded by the config is not an input: its rows are
    ``missing``)."""
    from replicate.check import ref_results

    enabled = {x.result for x in entries if x.paper == e.paper}
    names = {r for p in _published(e.paper, str(root)) if p["result"] == e.result for r in ref_results(p)}
    return [f"{out}results/{e.paper}/{r}/summary.json" for r in sorted(names & enabled)]


def _published(paper: str, root: str) -> tuple:
    """The paper's published entries, loaded once per DAG build (``()`` without the file)."""
    if (paper, root) not in _PUBLISHED:
        from replicate.check import load_published

        path = Path(root) / "data" / paper / "published.yaml"
        _PUBLISHED[(paper, root)] = tuple(load_published(path)) if path.is_file() else ()
    return _PUBLISHED[(paper, root)]


_PUBLISHED: dict[tuple[str, str], tuple] = {}


def report_code(root=".") -> list[str]:
    """The project files the report job loads (``python -m replicate report --build``)."""
    return sorted(set(_ENTRY_FILES) | import_closure("replicate.report", root))


#: the declared precision of the marks a method leaves undetermined (figures_common.save)
FIGURE_PRECISION = "workflow/figure-precision.yaml"


def figure_outputs(paper: str, fig: Figure, out: str = "") -> list[str]:
    """The PNG, the PDF and the marks record of a figure (:func:`replicate.figures_common.save`
    rewrites them only when what the figure draws has changed)."""
    return [f"{out}figures/{paper}/{fig.name}.{ext}" for ext in ("png", "pdf", "marks.json.gz")]


def state(outputs, inputs, root=".") -> str:
    """``missing`` (an output does not exist), ``stale`` (an input is newer than the oldest
    output, as Snakemake judges by modification time, or an input is not there) or ``built``."""
    root = Path(root)
    outs = [root / o for o in outputs]
    if not all(o.is_file() for o in outs):
        return "missing"
    oldest = min(o.stat().st_mtime for o in outs)
    for i in inputs:
        p = root / i
        if not p.is_file() or p.stat().st_mtime > oldest:
            return "stale"
    return "built"


def priorities(entries) -> dict[str, int]:
    """Scheduling priority of each compute rule (``"paper/result"``): the number of results
    and figures that read it, directly or through others (``needs``, ``inputs`` and the
    figures' results). Snakemake starts the results that gate the most work first, so the
    long chains (Forbes 2011 calibration and the design results behind it, the two-link
    designs behind the ordering) do not wait behind leaves, and a result with a figure
    behind it (Forbes 2011 weights_sensitivity) does not wait behind the other figures."""
    ids = {f"{e.paper}/{e.result}" for e in entries}
    readers: dict[str, set[str]] = {i: set() for i in ids}
    for e in entries:
        me = f"{e.paper}/{e.result}"
        deps = {f"{e.paper}/{n}" for n in e.needs}
        deps |= {"/".join(i.split("/")[1:3]) for i in e.inputs if i.startswith("results/")}
        for d in deps & ids:
            readers[d].add(me)
        for fig in e.figures:
            readers.setdefault(f"figure {e.paper}/{fig.name}", set())
            for d in {f"{e.paper}/{r}" for r in fig.results} & ids:
                readers[d].add(f"figure {e.paper}/{fig.name}")

    def closure(i, seen):
        for r in readers[i] - seen:
            seen.add(r)
            closure(r, seen)
        return seen

    return {i: len(closure(i, set())) for i in sorted(ids)}
