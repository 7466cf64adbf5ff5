"""The registry: every entry resolves to a compute(), every figure to a plot()."""
import importlib
import inspect

import pytest

from replicate import registry


def test_entries_unique():
    keys = [(e.paper, e.result) for e in registry.entries()]
    assert len(keys) == len(set(keys))


@pytest.mark.parametrize("e", registry.entries(), ids=lambda e: f"{e.paper}/{e.result}")
def test_entry_has_compute(e):
    mod = importlib.import_module(e.module)
    # results_root: the run's results/ tree, a keyword a result reading other results by path may
    # take (cli.cmd_compute passes it when declared; issue 32's named runs)
    params = [p for p in inspect.signature(mod.compute).parameters if p != "results_root"]
    assert params[:2] == ["options", "data_dir"]
    assert (len(params) == 3) == bool(e.needs)
    for name in e.needs:
        registry.entry(e.paper, name)


@pytest.mark.parametrize("pf", registry.figures(), ids=lambda pf: f"{pf[0]}/{pf[1].name}")
def test_figure_has_plot(pf):
    paper, fig = pf
    mod = importlib.import_module(f"replicate.{paper}.figures.{fig.module}")
    assert callable(mod.plot)


def test_unknown_names():
    with pytest.raises(registry.UnknownResult, match="unknown paper"):
        registry.entries(("nobody1999",))
    with pytest.raises(registry.UnknownResult, match="unknown result"):
        registry.entry("damaren2000", "table99")


def test_registry_imports_nothing_heavy(root):
    """The Snakefile imports the registry at DAG-build time: no numpy/scipy/control."""
    import subprocess
    import sys

    code = ("import sys, replicate.registry as r; r.entries(); "
            "heavy = [m for m in ('scipy', 'control', 'cvxpy', 'matplotlib') if m in sys.modules]; "
            "print(','.join(heavy))")
    import os

    env = dict(os.environ, PYTHONPATH=str(root / "src"))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env=env).stdout.strip()
    assert out == ""


def test_priorities_count_every_result_behind_a_result():
    """A result that others read (needs, inputs across papers, figures) starts first in the DAG."""
    from replicate import dag, registry

    pr = dag.priorities(registry.entries())
    assert set(pr) == {f"{e.paper}/{e.result}" for e in registry.entries()}
    readers_of_calibration = [e for e in registry.entries() if "calibration" in e.needs and e.paper == "forbes2011"]
    assert pr["forbes2011/calibration"] >= len(readers_of_calibration) + 1  # + synthesis, through full_order
    assert pr["forbes2011/full_order"] >= 2  # ordering (needs) and synthesis (inputs)
    assert pr["forbes2011/ordering"] == 0 and pr["forbes2011/ritz_escape"] == 0  # leaves
    # a figure behind a result counts: weights_sensitivity (its figure) goes before the leaves
    assert pr["forbes2011/weights_sensitivity"] == 1 and pr["synthesis/forbes2011_spr_h2"] == 1


def test_code_inputs_hold_every_module_a_result_imports():
    """dag.result_code covers the static import graph (in-function imports included), so an
    edit to any module a result may load reruns it (e.g. forbes2011/embedding.py, imported
    inside full_order's search)."""
    import ast
    from pathlib import Path

    from replicate import dag, registry

    root = Path(__file__).resolve().parents[1]

    def mentioned(path):
        out = set()
        for n in ast.walk(ast.parse(path.read_text())):
            if isinstance(n, ast.ImportFrom) and n.module and n.module.startswith("replicate") and not n.level:
                out |= {n.module} | {f"{n.module}.{a.name}" for a in n.names}
        return {p for m in out if (p := dag._module_file(m, root)) is not None}

    for e in registry.entries():
        code = set(dag.result_code(e, root))
        own = dag._module_file(e.module, root)
        assert own.as_posix() in code
        for p in mentioned(root / own):
            assert p.as_posix() in code, (e.paper, e.result, p)
    full = set(dag.result_code(registry.entry("forbes2011", "full_order"), root))
    assert "src/replicate/forbes2011/embedding.py" in full
    assert not any("forbes20" in p for p in dag.result_code(registry.entry("damaren2000", "fig4"), root))


def test_import_closure_follows_relative_and_in_function_imports(tmp_path):
    from replicate import dag

    pkg = tmp_path / "src" / "replicate" / "toy"
    pkg.mkdir(parents=True)
    (tmp_path / "src" / "replicate" / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def f():\n    from . import b\n    from replicate.toy.c import thing\n")
    (pkg / "b.py").write_text("import replicate.toy.d\n")
    (pkg / "c.py").write_text("thing = 1\n")
    (pkg / "d.py").write_text("")
    (pkg / "unused.py").write_text("")
    files = dag.import_closure("replicate.toy.a", tmp_path)
    assert files == {f"src/replicate/{p}" for p in ("__init__.py", "toy/__init__.py", "toy/a.py", "toy/b.py",
                                                     "toy/c.py", "toy/d.py")}


def test_every_paper_declares_its_citation_and_the_config_lists_the_registry_papers():
    """Issue 14: the citation is declared (PAPER.citation), not parsed from a docstring; the
    config schema's paper list is the registry's (filled in by the validator, not written twice)."""
    from replicate import registry
    from replicate.config import SCHEMA, validate_config
    from replicate.params import ParameterError, load_yaml

    for p in registry.papers():
        c = registry.citation(p)
        assert isinstance(c, str) and len(c) > 20 and "\n" not in c, p
    assert "enum" not in load_yaml(SCHEMA)["properties"]["papers"]["items"]
    validate_config({"papers": list(registry.papers())}, "cfg")
    with pytest.raises(ParameterError, match="papers.0"):
        validate_config({"papers": ["nosuchpaper"]}, "cfg")
