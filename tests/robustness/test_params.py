"""The sweep specification: data/robustness/montecarlo.yaml and the per-result options
(``spec_dir``: a copy to edit, conftest.py)."""
import pytest
import yaml

from replicate.params import ParameterError
from replicate.robustness import params, power


def _edit(d, fn):
    path = d / "montecarlo.yaml"
    doc = yaml.safe_load(path.read_text())
    fn(doc)
    path.write_text(yaml.safe_dump(doc))


def test_shipped_spec_loads(root):
    sw = params.validate(root / "data" / "robustness")
    # the default N is the criterion's (power.yaml), not montecarlo.yaml's
    assert sw.n_samples == power.load(root / "data" / "robustness").n_samples == 248 and sw.n_shards == 2
    assert [c.name for c in sw.controllers][:2] == ["damaren2000_pd", "damaren2000_pd_sampled"]
    assert len(sw.controllers) >= 13 and {c.plant for c in sw.controllers} == {p.name for p in sw.plants}
    assert {d.name for d in sw.plant("damaren2000").parameters} == {"J1", "J2", "J3", "k1", "k2", "zeta"}


def test_fingerprint_ignores_shards_only(root):
    sw = params.load(root / "data" / "robustness")
    assert params.with_options(sw, {"n_shards": 7}).fingerprint() == sw.fingerprint()
    assert params.with_options(sw, {"seed": 1}).fingerprint() != sw.fingerprint()
    assert params.with_options(sw, {"n_samples": 3}).fingerprint() != sw.fingerprint()


@pytest.mark.parametrize("edit, match", [
    (lambda d: d["plants"]["damaren2000"]["parameters"]["J1"].update(dist="gamma"), "dist' must be one of"),
    (lambda d: d["plants"]["damaren2000"]["parameters"]["J1"].update(sigma=-0.1), "sigma' must be non-negative"),
    (lambda d: d["plants"]["damaren2000"]["parameters"]["J1"].pop("reason"), "needs a 'reason'"),
    (lambda d: d["plants"]["damaren2000"]["parameters"]["zeta"].update(lo=0.5), "lo must not exceed hi"),
    (lambda d: d["plants"]["damaren2000"]["parameters"].update(
        mass={"dist": "lognormal", "sigma": 0.1, "reason": "x"}), "adapter damaren2000 has no such parameter"),
    (lambda d: d["controllers"]["damaren2000_pd"].update(adapter="nosuch"), "no adapter module"),
    (lambda d: d["controllers"]["damaren2000_pd"].update(plant="nosuch"), "unknown plant"),
    (lambda d: d["controllers"]["damaren2000_pd"]["settings"].update(law="lqr"), "'law' must be one of"),
    (lambda d: d["controllers"]["damaren2000_pd"]["settings"].update(mu=0.9), "unknown key 'mu'"),
    (lambda d: d["plants"]["forbes2011"]["parameters"]["E"].update(sigma=-0.05), "sigma' must be non-negative"),
    (lambda d: d["plants"]["forbes2012"]["parameters"].update(
        EA={"dist": "lognormal", "sigma": 0.1, "reason": "x"}), "adapter forbes2012 has no such parameter"),
    (lambda d: d["sweep"].update(n_shards={"value": 0, "reason": "x"}), "n_shards"),
    (lambda d: d["sweep"].update(n_samples={"value": 100, "reason": "x"}), "default N is the criterion's"),
    (lambda d: d.update(extra=1), "unknown key 'extra'"),
])
def test_bad_spec_is_one_line_error(spec_dir, edit, match):
    _edit(spec_dir, edit)
    with pytest.raises(ParameterError, match=match) as exc:
        params.load(spec_dir)
    assert "\n" not in str(exc.value) and "montecarlo.yaml" in str(exc.value)


def test_unknown_option_rejected(root):
    sw = params.load(root / "data" / "robustness")
    with pytest.raises(ParameterError, match="unknown key 'periods'"):
        params.with_options(sw, {"periods": 3})


def test_workflow_helpers(root, monkeypatch, tmp_path):
    from replicate.robustness import workflow

    monkeypatch.chdir(root)
    assert workflow.shard_files({"options": {"robustness/montecarlo": {"n_shards": 3}}}) == [
        f"results/robustness/montecarlo/shards/{k}_of_3.json" for k in range(3)]
    assert workflow.n_shards({}) == params.load(root / "data" / "robustness").n_shards
    assert workflow.data_files() == ["data/damaren2000/parameters.yaml", "data/forbes2011/parameters.yaml",
                                     "data/forbes2011/twolink.yaml", "data/forbes2012/parameters.yaml"]
    papers = ["damaren2000", "forbes2011", "forbes2012", "robustness"]
    empty = tmp_path / "results"  # no design built yet: nothing to check but the registry
    assert workflow.result_files({"papers": papers}, results_dir=empty) == sorted(
        ["results/damaren2000/fig4/systems.json", "results/forbes2012/margins/systems.json"]
        + [f"results/forbes2011/{d}/systems.json" for d in ("design_spread", "full_order", "h2_optimal", "table2",
                                                               "table4", "third_order", "twolink_decoupled",
                                                               "twolink_full_order")])
    with pytest.raises(ParameterError, match="'forbes2011' is not in papers and the file does not exist"):
        workflow.result_files({"papers": ["damaren2000", "forbes2012", "robustness"]}, results_dir=empty)
    with pytest.raises(ParameterError, match="'forbes2011/full_order' is excluded"):
        workflow.result_files({"papers": papers, "exclude": ["forbes2011/full_order"]}, results_dir=empty)
    only = {"papers": ["damaren2000", "robustness"],
            "options": {"robustness/montecarlo": {"controllers": ["damaren2000_pd"]}}}
    assert workflow.result_files(only, results_dir=empty) == ["results/damaren2000/fig4/systems.json"]


def test_designs_built_elsewhere_are_inputs(root, tree, monkeypatch):
    """papers: [robustness] sweeps the designs already on disk (checked, then rule inputs)."""
    from replicate.robustness import workflow

    monkeypatch.chdir(root)
    files = workflow.result_files({"papers": ["robustness"]}, results_dir=tree / "results")
    assert len(files) == 10 and "results/damaren2000/fig4/systems.json" in files


def _fig4(tree, tmp_path):
    """A results/ tree with only fig4's systems.json, copied from the fixture tree."""
    f = tmp_path / "results" / "damaren2000" / "fig4" / "systems.json"
    f.parent.mkdir(parents=True)
    f.write_text((tree / "results" / "damaren2000" / "fig4" / "systems.json").read_text())
    return f


@pytest.mark.parametrize("edit, match", [
    (lambda t: "{not json", "unreadable"),
    (lambda t: t.replace('"pd"', '"pd_x"', 1), r"key 'pd\.closed_loop' missing"),
    (lambda t: t.replace('"Lambda"', '"lambda"', 1), r"pd\.closed_loop\.parameters\.Lambda' must be a finite number"),
])
def test_malformed_design_is_one_line_before_any_job(root, tree, tmp_path, monkeypatch, edit, match):
    """An existing systems.json that lacks what the adapter reads stops the DAG build."""
    from replicate.robustness import workflow

    monkeypatch.chdir(root)
    f = _fig4(tree, tmp_path)
    f.write_text(edit(f.read_text()))
    cfg = {"papers": ["damaren2000", "robustness"],
           "options": {"robustness/montecarlo": {"controllers": ["damaren2000_pd"]}}}
    with pytest.raises(ParameterError, match=match) as exc:
        workflow.result_files(cfg, results_dir=tmp_path / "results")
    assert "\n" not in str(exc.value) and "systems.json" in str(exc.value) and "damaren2000/fig4" in str(exc.value)


def test_design_no_result_writes_is_one_line(root, monkeypatch):
    """A controller that would read a systems.json its result does not declare."""
    from replicate import registry
    from replicate.robustness import workflow
    from replicate.robustness.adapters import damaren2000 as ad

    monkeypatch.chdir(root)
    monkeypatch.setattr(ad, "needs", lambda settings: ("damaren2000/fig5/systems.json",))
    assert not registry.entry("damaren2000", "fig5").systems
    cfg = {"papers": ["damaren2000", "robustness"],
           "options": {"robustness/montecarlo": {"controllers": ["damaren2000_pd"]}}}
    with pytest.raises(ParameterError, match="which no result writes"):
        workflow.result_files(cfg)


def test_controllers_option(root):
    sw = params.load(root / "data" / "robustness")
    sub = params.with_options(sw, {"controllers": ["forbes2012_hybrid", "damaren2000_pd"]})
    assert [c.name for c in sub.controllers] == ["damaren2000_pd", "forbes2012_hybrid"]  # yaml order
    assert sub.fingerprint() != sw.fingerprint()
    with pytest.raises(ParameterError, match="unknown controller 'lqr'"):
        params.with_options(sw, {"controllers": ["lqr"]})
