"""``python -m replicate new PAPER``: the skeleton of a new paper, from templates.

:func:`new_paper` writes, from ``src/replicate/templates/paper/``,

* ``src/replicate/<paper>/``: ``__init__.py`` (``PAPER``: citation, results with their
  figures, options and summary keys),
  ``params.py`` (frozen dataclasses loaded from ``parameters.yaml``), ``model.py`` (pure
  dynamics), an example result ``results/example.py`` (a log, and ``systems.json``) with its
  figure ``figures/example.py``, and ``results/example_settling.py``, a result that reuses
  the example's output (``needs``);
* ``data/<paper>/``: ``parameters.yaml``, ``published.yaml`` (a row checking each example),
  ``claims.yaml``, ``errata.yaml`` (none yet: one commented example);
* ``tests/<paper>/``: ``test_published.py`` (the shared harness :mod:`replicate.testing`,
  driven by ``published.yaml`` and ``claims.yaml``, as every paper's), ``test_errata.py``
  (each erratum names its test) and ``test_model.py``;

and adds the paper to ``papers`` of ``workflow/config.yaml`` (after the last paper that is
not a pseudo-paper), the one existing file it edits: the registry discovers the package by
its ``PAPER`` (:func:`replicate.registry.papers`), and ``workflow/config.yaml`` is not a code
input, so no existing result reruns. The result passes ``replicate validate``, ``compute``,
``check`` and its tests at once; every number in it is a placeholder for the paper's own
(marked ``TEMPLATE``, which ``validate`` and the report flag until it is replaced).

Bad input (a name that is not a lowercase ``<firstauthor><year>`` identifier, a paper the
tree has, a directory or module already there, a config it cannot edit) is one line
(:class:`ScaffoldError`, exit 2) and nothing is written: the files are rendered into a
temporary directory under the root first and moved into place at the end, and a failure
while moving puts everything back.
"""
from __future__ import annotations

import argparse
import ast
import keyword
import os
import re
import shutil
import tempfile
from pathlib import Path

from replicate.errors import InputError

__all__ = ["ScaffoldError", "TEMPLATES", "NAME_PATTERN", "new_paper", "check_name", "render", "registered_papers",
           "main_new", "cmd_new"]

#: the templates: ``<part>/<path>.tmpl`` -> ``TARGETS[part]/<path>``
TEMPLATES = Path(__file__).resolve().parent / "templates" / "paper"
#: where each part of the template tree goes, relative to the project root
TARGETS = {"package": "src/replicate/{paper}", "data": "data/{paper}", "tests": "tests/{paper}"}
#: a paper id: lowercase letters then digits or letters, as the config schema's "paper/result"
#: keys allow (``^[a-z0-9]+/...``), e.g. ``smith2024``
NAME_PATTERN = re.compile(r"[a-z][a-z0-9]*")
CONFIG = "workflow/config.yaml"
_PLACEHOLDER = re.compile(r"\{\{(\w+)\}\}")


class ScaffoldError(InputError):
    """A paper that cannot be created (one line naming the name or file and the problem)."""


def check_name(name: str, root) -> None:
    """Refuse ``name`` unless it is a new paper id for the tree at ``root``.

    Raises
    ------
    ScaffoldError
        ``name`` is not ``[a-z][a-z0-9]*`` or is a Python keyword, a package of the tree
        already declares it, or ``src/replicate/<name>`` (package or module), ``data/<name>`` or
        ``tests/<name>`` exists.
    """
    root = Path(root)
    if not (isinstance(name, str) and NAME_PATTERN.fullmatch(name)) or keyword.iskeyword(name):
        raise ScaffoldError(f"paper name {name!r}: must be a Python identifier of lowercase letters and digits, "
                            f"starting with a letter (<firstauthor><year>, e.g. smith2024)")
    papers, _ = registered_papers(root)
    if name in papers:
        raise ScaffoldError(f"paper name {name!r}: the registry already has this paper "
                            f"(src/replicate/{name}/__init__.py declares it)")
    for rel in (*(t.format(paper=name) for t in TARGETS.values()), f"src/replicate/{name}.py"):
        if (root / rel).exists():
            raise ScaffoldError(f"paper name {name!r}: {root / rel} already exists")


def registered_papers(root) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``(papers, pseudo-papers)`` of the tree at ``root``: the packages under
    ``src/replicate/`` that declare ``PAPER`` (:func:`replicate.registry.scan`), read from
    their source, not imported (``root`` need not be the tree this module runs from)."""
    from replicate.registry import scan

    pkg = Path(root) / "src" / "replicate"
    found = scan(pkg) if pkg.is_dir() else ()
    return found, tuple(n for n in found if _declares_pseudo(pkg / n / "__init__.py"))


def _declares_pseudo(init: Path) -> bool:
    """Whether the ``PAPER = Paper(..., pseudo=True, ...)`` of ``init`` marks a pseudo-paper."""
    try:
        tree = ast.parse(init.read_text(), str(init))
    except (OSError, SyntaxError):
        return False
    for node in tree.body:
        target = node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else getattr(
            node, "target", None)
        if getattr(target, "id", None) == "PAPER" and isinstance(getattr(node, "value", None), ast.Call):
            return any(k.arg == "pseudo" and isinstance(k.value, ast.Constant) and k.value.value is True
                       for k in node.value.keywords)
    return False


def _insert_at(papers, pseudo) -> int:
    """Where a new paper goes in a paper list: after the last one that is not a pseudo-paper."""
    return max((i + 1 for i, p in enumerate(papers) if p not in pseudo), default=0)


def _add_to_config(root: Path, name: str, pseudo) -> tuple[Path, str] | None:
    """``(path, new text)`` of ``workflow/config.yaml`` with ``name`` in ``papers`` (flow list
    on one line, or a block list), or None when the tree has no config."""
    from replicate.params import load_yaml

    path = root / CONFIG
    if not path.is_file():
        return None
    doc = load_yaml(path)
    papers = doc.get("papers") if isinstance(doc, dict) else None
    if not isinstance(papers, list):
        raise ScaffoldError(f"{path}: key 'papers' must be a list to add {name!r} to it")
    at = _insert_at(papers, pseudo)
    want = papers[:at] + [name] + papers[at:]
    lines = path.read_text().splitlines(keepends=True)
    for i, line in enumerate(lines):
        flow = re.fullmatch(r"papers:[ \t]*\[([^\]#]*)\][ \t]*(#.*)?\n?", line)
        if flow:
            comment = f"  {flow.group(2)}" if flow.group(2) else ""
            lines[i] = f"papers: [{', '.join(want)}]{comment}\n"
            break
        if re.fullmatch(r"papers:[ \t]*(#.*)?\n?", line):
            items = []
            for j in range(i + 1, len(lines)):
                if re.match(r"[ \t]*-[ \t]", lines[j]):
                    items.append(j)
                elif lines[j].strip() and not lines[j].lstrip().startswith("#"):
                    break
            if len(items) == len(papers) and papers:
                ref = items[at - 1] if at else items[0]
                indent = re.match(r"[ \t]*-[ \t]*", lines[ref]).group(0)
                lines.insert(ref + 1 if at else ref, f"{indent}{name}\n")
                break
    text = "".join(lines)
    import yaml

    if (yaml.safe_load(text) or {}).get("papers") != want:
        raise ScaffoldError(f"{path}: key 'papers': could not add {name!r} (not a one-line [..] list or a block "
                            f"list of one paper a line); add it by hand")
    return path, text


def _display(name: str) -> str:
    """``smith2024`` -> ``Smith 2024`` (as the report names papers)."""
    m = re.fullmatch(r"([a-z]+)(\d{4})", name)
    return f"{m.group(1).capitalize()} {m.group(2)}" if m else name.capitalize()


def _literal(text: str, indent: str = "    ", width: int = 88) -> str:
    """A Python string expression for ``text``: one literal, or a parenthesized run of
    literals of at most ``width`` characters each (implicit concatenation)."""
    words = re.findall(r"\S+\s*", text)
    chunks, cur = [], ""
    for w in words:
        if cur and len(cur) + len(w) > width:
            chunks.append(cur)
            cur = ""
        cur += w
    chunks.append(cur)
    if len(chunks) == 1:
        return f"({chunks[0]!r})"
    return "(\n" + "".join(f"{indent}{c!r}\n" for c in chunks) + ")"


def render(text: str, fields: dict, where: str = "template") -> str:
    """Replace each ``{{key}}`` of ``text`` with ``fields[key]``; an unknown key is an error."""
    def sub(m):
        if m.group(1) not in fields:
            raise KeyError(f"{where}: unknown placeholder {m.group(0)}")
        return str(fields[m.group(1)])

    return _PLACEHOLDER.sub(sub, text)


def _fields(name: str, citation: str | None) -> dict:
    display = _display(name)
    if citation is None:
        citation = (f"TEMPLATE: the full reference of {display} (authors, title, journal, volume, year, pages); "
                    f"written by 'python -m replicate new {name}'.")
    citation = " ".join(str(citation).split())
    if not citation:
        raise ScaffoldError("--citation: empty (give the full reference, or leave the option out for a placeholder)")
    return {"paper": name, "display": display, "citation_literal": _literal(citation),
            "command": f"python -m replicate new {name}"}


def _render_tree(dst: Path, fields: dict) -> list[Path]:
    """Render every template into ``dst/<part>/...``; returns the files written."""
    from replicate.io.atomic import atomic_write_bytes

    out = []
    for src in sorted(TEMPLATES.rglob("*.tmpl")):
        rel = src.relative_to(TEMPLATES)
        target = dst / rel.with_suffix("")
        atomic_write_bytes(target, render(src.read_text(), fields, str(rel)).encode())
        out.append(target)
    return out


def new_paper(name: str, root, *, citation: str | None = None) -> list[Path]:
    """Write the skeleton of paper ``name`` into the project tree at ``root`` and add it to
    ``workflow/config.yaml`` (no existing source file is edited).

    Parameters
    ----------
    name : str
        Paper id, ``<firstauthor><year>`` (lowercase letters and digits), e.g. ``smith2024``.
    root : path-like
        Project root (holds ``src/``, ``data/``, ``tests/``, ``workflow/config.yaml``).
    citation : str, optional
        The full reference, declared as the package's ``PAPER.citation`` (the report cites it).
        Default: a ``TEMPLATE`` placeholder to replace.

    Returns
    -------
    list of Path
        Every file written or edited, relative to ``root``.

    Raises
    ------
    ScaffoldError
        Bad name or a config it cannot edit (see :func:`check_name`); nothing is written.
    """
    root = Path(root).resolve()
    check_name(name, root)
    fields = _fields(name, citation)
    edits = []
    cfg = _add_to_config(root, name, registered_papers(root)[1])
    if cfg is not None:
        edits.append(cfg)
    from replicate.io.atomic import atomic_write_bytes

    tmp = Path(tempfile.mkdtemp(prefix=f".replicate-new-{name}-", dir=root))
    moved: list[Path] = []
    before = {path: path.read_bytes() for path, _ in edits}
    try:
        files = _render_tree(tmp, fields)
        for part, target in TARGETS.items():
            dst = root / target.format(paper=name)
            dst.parent.mkdir(parents=True, exist_ok=True)
            os.replace(tmp / part, dst)
            moved.append(dst)
        for path, text in edits:
            atomic_write_bytes(path, text.encode())
    except BaseException:  # put everything back, then re-raise
        for dst in moved:
            shutil.rmtree(dst, ignore_errors=True)
        for path, data in before.items():
            if path.read_bytes() != data:
                atomic_write_bytes(path, data)
        raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    written = [Path(TARGETS[f.relative_to(tmp).parts[0]].format(paper=name), *f.relative_to(tmp).parts[1:])
               for f in files]
    return written + [path.relative_to(root) for path, _ in edits]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m replicate new", description=(
        "Start a paper: its package (params, model, example results and a figure), its data files "
        "(parameters, published numbers, claims, errata) and tests, from templates; the registry discovers the "
        "package by its PAPER, and the paper is added to workflow/config.yaml (no other file is edited). The result passes 'replicate validate', compute, check and its "
        "tests at once; replace every TEMPLATE placeholder with the paper's own."))
    p.add_argument("paper", help="paper id <firstauthor><year>, lowercase letters and digits (e.g. smith2024)")
    p.add_argument("--citation", help="the full reference, declared as PAPER.citation (default: a placeholder)")
    return p


def cmd_new(args, root) -> int:
    """Run ``new`` for parsed ``args`` (``paper``, ``citation``) in the tree at ``root``."""
    import sys

    written = new_paper(args.paper, root, citation=args.citation)
    for rel in written:
        print(rel.as_posix())
    print(f"paper {args.paper} created: now 'python -m replicate validate', "
          f"'python -m replicate compute {args.paper} example', 'python -m replicate check {args.paper} example', "
          f"'pytest tests/{args.paper}'", file=sys.stderr)
    return 0


def main_new(argv=None, root=None) -> int:
    """``python -m replicate new ARGV...`` (``root``: the project root, default :data:`replicate.project.ROOT`)."""
    if root is None:
        from replicate.project import ROOT as root
    return cmd_new(build_parser().parse_args(argv), root)


if __name__ == "__main__":  # python -m replicate.scaffold PAPER: the same, with cli's one-line errors
    import sys

    try:
        sys.exit(main_new(sys.argv[1:]))
    except InputError as exc:
        print(f"replicate: error: {exc}", file=sys.stderr)
        sys.exit(2)
