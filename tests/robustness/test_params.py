"""The sweep specification: data/robustness/montecarlo.yaml and the per-result options."""
import shutil

import pytest
import yaml

from replicate.params import ParameterError
from replicate.robustness import params


@pytest.fixture()
def spec_dir(tmp_path, root):
    d = tmp_path / "robustness"
    d.mkdir()
    shutil.copy(root / "data" / "robustness" / "montecarlo.yaml", d / "montecarlo.yaml")
    return d


def _edit(d, fn):
    path = d / "montecarlo.yaml"
    doc = yaml.safe_load(path.read_text())
    fn(doc)
    path.write_text(yaml.safe_dump(doc))


def test_shipped_spec_loads(root):
    sw = params.validate(root / "data" / "robustness")
    assert sw.n_samples == 100 and sw.n_shards == 2
    assert [c.name for c in sw.controllers][:2] == ["damaren2000_pd", "damaren2000_pd_sampled"]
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
    (lambda d: d["controllers"]["damaren2000_pd"]["settings"].update(mu=1.5), "'mu' must be a number in"),
    (lambda d: d["sweep"].update(n_samples=0), "n_samples"),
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


def test_workflow_helpers(root, monkeypatch):
    from replicate.robustness import workflow

    monkeypatch.chdir(root)
    assert workflow.shard_files({"options": {"robustness/montecarlo": {"n_shards": 3}}}) == [
        f"results/robustness/montecarlo/shards/{k}_of_3.json" for k in range(3)]
    assert workflow.n_shards({}) == params.load(root / "data" / "robustness").n_shards
    assert workflow.data_files() == ["data/damaren2000/parameters.yaml", "data/forbes2011/parameters.yaml",
                                     "data/forbes2012/parameters.yaml"]
    cfg = {"papers": ["forbes2011", "robustness"]}
    assert workflow.result_files(cfg) == [f"results/forbes2011/{d}/systems.json"
                                          for d in ("full_order", "h2_optimal", "third_order")]
    with pytest.raises(ParameterError, match="'forbes2011' is not in papers"):
        workflow.result_files({"papers": ["robustness"]})
    with pytest.raises(ParameterError, match="'forbes2011/full_order' is excluded"):
        workflow.result_files({"papers": ["forbes2011", "robustness"], "exclude": ["forbes2011/full_order"]})
    only = {"papers": ["robustness"], "options": {"robustness/montecarlo": {"controllers": ["damaren2000_pd"]}}}
    assert workflow.result_files(only) == []


def test_controllers_option(root):
    sw = params.load(root / "data" / "robustness")
    sub = params.with_options(sw, {"controllers": ["forbes2012_hybrid", "damaren2000_pd"]})
    assert [c.name for c in sub.controllers] == ["damaren2000_pd", "forbes2012_hybrid"]  # yaml order
    assert sub.fingerprint() != sw.fingerprint()
    with pytest.raises(ParameterError, match="unknown controller 'lqr'"):
        params.with_options(sw, {"controllers": ["lqr"]})
