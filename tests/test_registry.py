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
    params = list(inspect.signature(mod.compute).parameters)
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
    """A result that others read (needs, or inputs across papers) starts first in the DAG."""
    from replicate import dag, registry

    pr = dag.priorities(registry.entries())
    assert set(pr) == {f"{e.paper}/{e.result}" for e in registry.entries()}
    readers_of_calibration = [e for e in registry.entries() if "calibration" in e.needs and e.paper == "forbes2011"]
    assert pr["forbes2011/calibration"] >= len(readers_of_calibration) + 1  # + synthesis, through full_order
    assert pr["forbes2011/full_order"] >= 2  # ordering (needs) and synthesis (inputs)
    assert pr["synthesis/forbes2011_spr_h2"] == 0 and pr["forbes2011/ordering"] == 0
