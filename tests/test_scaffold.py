"""``python -m replicate new PAPER`` (replicate.scaffold, issue 14 "A recipe for the fourth paper").

Fast tests render the templates into a small tree (a package declaring ``PAPER`` per paper,
and the config) and check the refusals (one line, exit 2, nothing written), that the config
is the one existing file edited (in each layout), and the roll-back of a failed move. The slow test
creates a paper in a copy of the whole tree and runs what a user runs next there:
``validate``, ``snakemake`` (the ``needs`` example after the example it reads), ``compute``,
``check``, ``figure`` (``systems.json`` written and valid) and the generated tests, the
errata test failing for an erratum whose test is not written and passing once it is.
"""
import argparse
import ast
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from replicate import scaffold
from replicate.scaffold import ScaffoldError, new_paper

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable

#: the paper packages of the small tree: each declares PAPER (read as text, never imported)
PACKAGES = {"damaren2000": False, "forbes2011": False, "forbes2012": False, "robustness": True, "synthesis": True}
FLOW = "# what to build\npapers: [damaren2000, forbes2011, forbes2012, robustness, synthesis]\nexclude: []\n"
BLOCK = ("papers:\n  - damaren2000\n  - forbes2011\n  # the third\n  - forbes2012\n  - robustness\n  - synthesis\n"
         "exclude: []\n")
WANT = ["damaren2000", "forbes2011", "forbes2012", "demo2026", "robustness", "synthesis"]


def _tree(tmp_path, config=FLOW, packages=PACKAGES) -> Path:
    """A small tree: a package per paper declaring ``PAPER`` (pseudo or not), the config, a
    module and directories that a new paper's name must not collide with."""
    root = tmp_path / "tree"
    for name, pseudo in packages.items():
        init = root / "src/replicate" / name / "__init__.py"
        init.parent.mkdir(parents=True)
        init.write_text(f'"""{name}"""\nfrom replicate.registry import Paper\n\nPAPER = Paper(\n    name="{name}",\n'
                        f'    citation="C",{"  pseudo=True," if pseudo else ""}\n    results=(),\n)\n')
    (root / "src/replicate/core").mkdir()
    (root / "src/replicate/core/__init__.py").write_text('"""no paper here"""\n')
    (root / "workflow").mkdir()
    (root / "workflow/config.yaml").write_text(config)
    (root / "src/replicate/check.py").write_text("")
    for d in ("data/damaren2000", "tests/core"):
        (root / d).mkdir(parents=True)
    return root


def _snapshot(root: Path) -> dict:
    return {p.relative_to(root).as_posix(): (p.read_bytes() if p.is_file() else None) for p in sorted(root.rglob("*"))}


def _citation(init: Path) -> str:
    """The ``citation=`` of the ``PAPER = Paper(...)`` of ``init``, as a literal."""
    tree = ast.parse(init.read_text())
    call = next(n.value for n in tree.body if isinstance(n, ast.Assign) and n.targets[0].id == "PAPER")
    return ast.literal_eval(next(k.value for k in call.keywords if k.arg == "citation"))


def test_registered_papers_are_the_packages_that_declare_paper(tmp_path):
    root = _tree(tmp_path)
    assert scaffold.registered_papers(root) == (tuple(PACKAGES), ("robustness", "synthesis"))


@pytest.mark.parametrize("config", [FLOW, BLOCK], ids=["flow", "block"])
def test_new_writes_the_skeleton_and_edits_only_the_config(tmp_path, config):
    """Issue 26: ``new`` adds files and edits ``workflow/config.yaml`` alone (not a code input):
    no existing source file changes, so no existing result reruns."""
    root = _tree(tmp_path, config)
    before = _snapshot(root)
    written = new_paper("demo2026", root, citation='A. Author, "A \'quoted\' title", J. Things 1 (2026) 1-10.')
    names = {p.as_posix() for p in written}
    for rel in ("src/replicate/demo2026/__init__.py", "src/replicate/demo2026/params.py",
                "src/replicate/demo2026/model.py", "src/replicate/demo2026/results/__init__.py",
                "src/replicate/demo2026/results/example.py", "src/replicate/demo2026/results/example_settling.py",
                "src/replicate/demo2026/figures/__init__.py", "src/replicate/demo2026/figures/example.py",
                "data/demo2026/parameters.yaml", "data/demo2026/published.yaml", "data/demo2026/claims.yaml",
                "data/demo2026/errata.yaml", "data/demo2026/findings.yaml", "tests/demo2026/test_published.py",
                "tests/demo2026/test_errata.py",
                "tests/demo2026/test_model.py", "workflow/config.yaml"):
        assert rel in names and (root / rel).is_file(), rel
    assert len(names) == len(written) == 17
    after = _snapshot(root)
    changed = sorted(k for k in before if after.get(k) != before[k])
    assert changed == ["workflow/config.yaml"]  # every other existing file is untouched
    for rel in names:
        text = (root / rel).read_text()
        assert not re.search(r"\{\{\w+\}\}", text), rel
        if rel.endswith(".py"):
            ast.parse(text, rel)
        else:
            yaml.safe_load(text)
    assert scaffold.registered_papers(root)[0] == tuple(sorted(WANT))  # discovered by its PAPER
    cfg = (root / "workflow/config.yaml").read_text()
    assert yaml.safe_load(cfg)["papers"] == WANT and "exclude: []" in cfg
    assert ("# what to build" in cfg) if config == FLOW else ("# the third" in cfg)
    assert _citation(root / "src/replicate/demo2026/__init__.py") == \
        'A. Author, "A \'quoted\' title", J. Things 1 (2026) 1-10.'
    assert not [p for p in root.iterdir() if p.name.startswith(".replicate-new")]  # no temporary left


def test_long_citation_is_wrapped_and_whitespace_normalized(tmp_path):
    root = _tree(tmp_path)
    text = "An Author and Another Author, \"" + "A rather long title " * 8 + "\",\n   Journal 3 (2026) 1-2."
    new_paper("demo2026", root, citation=text)
    src = (root / "src/replicate/demo2026/__init__.py").read_text()
    assert _citation(root / "src/replicate/demo2026/__init__.py") == " ".join(text.split())
    assert max(len(line) for line in src.splitlines()) <= 118


@pytest.mark.parametrize("name,why", [
    ("Demo2026", "lowercase"), ("2026demo", "lowercase"), ("demo_2026", "lowercase"), ("demo-2026", "lowercase"),
    ("", "lowercase"), ("class", "lowercase"),
    ("damaren2000", "already has this paper"), ("synthesis", "already has this paper"),
    ("check", "check.py already exists"), ("core", "src/replicate/core already exists"),
])
def test_bad_names_are_refused_and_nothing_is_written(tmp_path, name, why):
    root = _tree(tmp_path)
    (root / "data/damaren2000").rmdir()  # "damaren2000" is refused as a registered paper, not as a directory
    before = _snapshot(root)
    with pytest.raises(ScaffoldError, match=why) as exc:
        new_paper(name, root)
    assert "\n" not in str(exc.value)
    assert _snapshot(root) == before


def test_an_existing_data_directory_is_refused(tmp_path):
    root = _tree(tmp_path)
    (root / "data/demo2026").mkdir()
    before = _snapshot(root)
    with pytest.raises(ScaffoldError, match="data/demo2026 already exists"):
        new_paper("demo2026", root)
    assert _snapshot(root) == before


@pytest.mark.parametrize("config,match", [
    ("papers: damaren2000\n", "key 'papers' must be a list"),
    ("papers: [damaren2000,\n  forbes2011]\n", "could not add 'demo2026'"),
])
def test_a_config_it_cannot_edit_is_refused(tmp_path, config, match):
    root = _tree(tmp_path, config=config)
    before = _snapshot(root)
    with pytest.raises(ScaffoldError, match=match):
        new_paper("demo2026", root)
    assert _snapshot(root) == before


def test_a_failed_move_puts_everything_back(tmp_path, monkeypatch):
    root = _tree(tmp_path)
    before = _snapshot(root)
    moved = []
    real = os.replace

    def replace(src, dst):  # the package moves into place, then moving the data fails
        if Path(dst) == root / "data/demo2026":
            raise OSError("disk full")
        if Path(dst) == root / "src/replicate/demo2026":
            moved.append(dst)
        return real(src, dst)

    monkeypatch.setattr(scaffold.os, "replace", replace)
    with pytest.raises(OSError, match="disk full"):
        new_paper("demo2026", root)
    assert moved and _snapshot(root) == before


def test_render_refuses_an_unknown_placeholder():
    assert scaffold.render("a {{paper}} b", {"paper": "x"}) == "a x b"
    with pytest.raises(KeyError, match=r"t.tmpl: unknown placeholder \{\{nope\}\}"):
        scaffold.render("{{nope}}", {"paper": "x"}, "t.tmpl")


def test_cli_refusal_is_one_line_and_exit_2(tmp_path):
    root = _tree(tmp_path)
    before = _snapshot(root)
    env = dict(_env(ROOT), REPLICATE_ROOT=str(root))
    r = subprocess.run([PY, "-m", "replicate.scaffold", "Bad2026"], capture_output=True, text=True, env=env,
                       timeout=60)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert r.stderr.startswith("replicate: error: paper name 'Bad2026': must be a Python identifier")
    assert _snapshot(root) == before


# ----------------------------------------------------------------------------- end to end
def _env(tree: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "REPLICATE_ROOT")}
    env["PYTHONPATH"] = str(tree / "src")
    return env


def _copy(dst: Path) -> Path:
    """What a user's checkout holds that ``new``, the DAG and the generated tests read."""
    dst.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", ".snakemake")
    for rel in ("src", "data", "workflow"):
        shutil.copytree(ROOT / rel, dst / rel, ignore=ignore)
    for rel in ("Snakefile", "pyproject.toml", "tests/conftest.py"):
        (dst / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / rel, dst / rel)
    return dst


def _new_command() -> list:
    """``python -m replicate new`` once cli.py has the subcommand, until then the module itself."""
    from replicate.cli import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return ["-m", "replicate", "new"] if "new" in sub.choices else ["-m", "replicate.scaffold"]


@pytest.mark.slow
def test_a_new_paper_passes_validate_compute_check_and_its_tests(tmp_path):
    tree = _copy(tmp_path / "t")
    env = _env(tree)

    def run(*args, ok=True):
        r = subprocess.run([PY, *args], cwd=tree, capture_output=True, text=True, env=env, timeout=300)
        assert (r.returncode == 0) == ok, (args, r.returncode, r.stdout[-2000:], r.stderr[-2000:])
        return r

    run(*_new_command(), "demo2026")
    r = run(*_new_command(), "demo2026", ok=False)  # a second time: refused, one line, nothing changed
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "already" in r.stderr
    run("-m", "replicate", "validate")
    r = run("-m", "snakemake", "-n", "--cores", "1", "results/demo2026/example/check.json",
            "figures/demo2026/example.png", "results/demo2026/example_settling/check.json")
    for job in ("compute_demo2026_example", "check_demo2026_example", "figure_demo2026_example",
                "compute_demo2026_example_settling", "check_demo2026_example_settling"):
        assert f"rule {job}:" in r.stdout, (job, r.stdout[-2000:])
    # the needs example: the DAG computes example first, and example_settling from its summary
    r = run("-m", "snakemake", "--cores", "1", "results/demo2026/example_settling/check.json")
    log = r.stdout + r.stderr
    done = re.search(r"Finished jobid: \d+ \(Rule: compute_demo2026_example\)", log)
    assert done and done.end() < log.index("rule compute_demo2026_example_settling:"), log[-3000:]
    settling = yaml.safe_load((tree / "results/demo2026/example_settling/summary.json").read_text())
    check = yaml.safe_load((tree / "results/demo2026/example_settling/check.json").read_text())
    assert [(row["id"], row["status"]) for row in check["rows"]] == [("example_settling_time", "reproduced")]
    run("-m", "replicate", "compute", "demo2026", "example")  # by hand: into runs/scratch/ (README "Runs")
    run("-m", "replicate", "check", "demo2026", "example")
    check = yaml.safe_load((tree / "runs/scratch/results/demo2026/example/check.json").read_text())
    assert [(row["id"], row["status"]) for row in check["rows"]] == [("example_omega_n", "reproduced")]
    summary = yaml.safe_load((tree / "runs/scratch/results/demo2026/example/summary.json").read_text())
    assert summary["status"] == "ok" and summary["units"]["omega_n"] == "rad/s"
    wn, zeta = summary["values"]["omega_n"], summary["values"]["zeta"]
    assert abs(wn - 20.0) < 1e-12  # sqrt(k/J) of the template's parameters
    assert settling["status"] == "ok" and abs(settling["values"]["settling_time"] - math.log(50) / (zeta * wn)) < 1e-12
    # systems.json: valid against its schema, and the oscillator's poles are -zeta wn +- j wd
    from replicate.io.systems import read_system, read_systems

    systems = read_systems(tree / "runs/scratch/results/demo2026/example/systems.json")
    poles = np.linalg.eigvals(read_system(systems["oscillator"]).A)
    assert np.allclose(sorted(poles.imag), [-wn * math.sqrt(1 - zeta ** 2), wn * math.sqrt(1 - zeta ** 2)])
    assert np.allclose(poles.real, -zeta * wn) and systems["oscillator"]["parameters"]["zeta"] == zeta
    run("-m", "replicate", "figure", "demo2026", "example")
    assert (tree / "runs/scratch/figures/demo2026/example.png").stat().st_size > 0
    assert not (tree / "figures/demo2026/example.png").exists()  # the workspace's figures: the DAG's only
    r = run("-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider", "tests/demo2026")
    assert "failed" not in r.stdout and "error" not in r.stdout.lower(), r.stdout[-3000:]
    for test in ("test_published.py::test_published_number[example_omega_n]",
                 "test_published.py::test_published_number[example_settling_time]",
                 "test_published.py::test_claim_verdict[example_frequency]",
                 "test_published.py::test_every_result_has_a_published_number",
                 "test_errata.py::test_every_erratum_names_a_test_here"):
        assert f"PASSED tests/demo2026/{test}" in r.stdout, (test, r.stdout[-3000:])
    # the errata test: errata.yaml's commented example without its test fails it; with the test, both pass
    _uncomment(tree / "data/demo2026/errata.yaml", "# errata:\n", "errata: []\n")
    run("-m", "replicate", "validate")
    r = run("-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/demo2026/test_errata.py", ok=False)
    assert "tests/demo2026/test_errata.py has no test function test_eq5_printed_natural_frequency" in r.stdout, \
        r.stdout[-3000:]
    _uncomment(tree / "tests/demo2026/test_errata.py", "# def test_eq5_printed_natural_frequency", None)
    r = run("-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/demo2026/test_errata.py")
    assert "2 passed" in r.stdout, r.stdout[-3000:]


def _uncomment(path: Path, start: str, end) -> None:
    """Uncomment the lines of ``path`` from the one starting with ``start`` to the line
    ``end`` (dropped; ``None``: to the end of the file)."""
    text = path.read_text()
    i = text.index(start)
    j = text.index(end, i) if end else len(text)
    block = "".join(line[2:] if line.startswith("# ") else line.lstrip("#")
                    for line in text[i:j].splitlines(keepends=True))
    path.write_text(text[:i] + block + (text[j + len(end):] if end else ""))
