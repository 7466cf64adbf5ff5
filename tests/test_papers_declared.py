"""Issue 26, item 4: papers declared (one ``PAPER`` per package) and discovered; options
validated per result; summary keys declared, enforced and checked against published.yaml;
TEMPLATE leftovers flagged."""
import json
import shutil
from pathlib import Path

import pytest
import yaml

from replicate import registry
from replicate.config import validate_config, validate_options
from replicate.params import ParameterError

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "replicate"


def test_discovery_finds_exactly_the_packages_that_declare_paper():
    declared = sorted(d.name for d in PKG.iterdir() if (d / "__init__.py").is_file()
                      and "\nPAPER = Paper(" in (d / "__init__.py").read_text())
    assert sorted(registry.papers()) == declared == sorted(registry.names())
    assert "core" not in registry.papers() and "report" not in registry.papers()
    assert registry.papers() == ("damaren2000", "forbes2011", "forbes2012", "robustness", "synthesis")
    assert registry.pseudo_papers() == ("robustness", "synthesis")
    for name in registry.papers():
        assert registry.paper(name).name == name


def test_scan_reads_text_and_skips_what_declares_no_paper(tmp_path):
    for name, text in {"alpha2020": "PAPER = Paper(name='alpha2020')\n",
                       "beta2021": "PAPER: Paper = make()\n",
                       "tools": '"""no paper"""\nX = 1\n',
                       "gamma2022": "def f():\n    PAPER = 1\n",  # not top level
                       "Bad2020": "PAPER = 1\n"}.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "__init__.py").write_text(text)
    (tmp_path / "nopkg").mkdir()
    assert registry.scan(tmp_path) == ("alpha2020", "beta2021")


def test_a_wrong_declaration_is_one_line_naming_the_problem():
    e = registry.Entry("x2020", "a")
    with pytest.raises(registry.DeclarationError, match="belongs to another paper"):
        registry.Paper("y2020", "A citation", (e,))
    with pytest.raises(registry.DeclarationError, match="declared twice"):
        registry.Paper("x2020", "A citation", (e, e))
    with pytest.raises(registry.DeclarationError, match="non-empty"):
        registry.Paper("x2020", "  ", (e,))
    with pytest.raises(registry.DeclarationError, match="not a paper id"):
        registry.Paper("X-1", "A citation", ())
    with pytest.raises(registry.UnknownResult, match="unknown paper 'core'"):
        registry.paper("core")  # a package, but it declares no PAPER
    with pytest.raises(registry.UnknownResult, match="unknown paper 'nobody1999'"):
        registry.paper("nobody1999")


def test_every_paper_declares_its_data_validators_sections_and_adapters():
    import importlib

    from replicate.robustness import adapters

    seen = []
    for name in registry.papers():
        p = registry.paper(name)
        for mod in p.parameter_modules:
            assert callable(importlib.import_module(f"replicate.{name}.{mod}").validate), (name, mod)
        assert all(callable(f) for f in registry.report_sections(name))
        if not p.pseudo:
            for f in ("parameters.yaml", "published.yaml", "claims.yaml", "errata.yaml", "findings.yaml"):
                assert f in p.data_files and (ROOT / "data" / name / f).is_file(), (name, f)
        seen += p.robustness
    assert sorted(seen) == sorted(adapters.NAMES)  # each adapter declared by its paper, once
    for name in adapters.NAMES:
        adapters.adapter(name)


def test_options_are_validated_per_result():
    ok = {"damaren2000/fig4": {"periods": 3}, "forbes2011/table4": {"weights_family": "torque_noise",
                                                                    "weight_scale": 2.0, "workers": 1},
          "robustness/montecarlo": {"n_samples": 10, "seed": 1}, "synthesis/forbes2011_spr_h2": {"solver": "SCS"}}
    validate_config({"papers": ["damaren2000"], "options": ok}, "cfg", partial=True)
    for key, opts, why in [
        ("damaren2000/fig4", {"weights_family": "torque_noise"},
         r"key 'options.damaren2000/fig4.weights_family': damaren2000/fig4 takes no option 'weights_family' "
         r"\(it takes: periods\)"),
        ("damaren2000/fig4", {"solver": "SCS"}, "damaren2000/fig4 takes no option 'solver'"),
        ("forbes2012/tracking", {"periods": 3}, r"forbes2012/tracking takes no option 'periods' \(it takes: no options\)"),
        ("damaren2000/fig4", {"periods": 1}, r"key 'options.damaren2000/fig4.periods': 1 is less than the minimum"),
        ("forbes2011/table4", {"weights_family": "tip"}, "options.forbes2011/table4.weights_family"),
        ("damaren2000/nofig", {}, "unknown result damaren2000/nofig"),
    ]:
        with pytest.raises(ParameterError, match=why) as exc:
            validate_config({"papers": ["damaren2000"], "options": {key: opts}}, "cfg", partial=True)
        assert "\n" not in str(exc.value)
        with pytest.raises(ParameterError):
            validate_options(opts, key, "--options")
    assert validate_options({"periods": 4}, "damaren2000/fig4", "--options") == {"periods": 4}


def test_every_result_declares_options_the_config_uses():
    cfg = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
    for key, opts in cfg.get("options", {}).items():
        validate_options(opts, key, "workflow/config.yaml")


def test_undeclared_and_missing_summary_keys():
    e = registry.Entry("x2020", "a", summary="J2 Kp *_p_stable")
    assert e.summary == ("J2", "Kp", "*_p_stable")
    assert e.undeclared_keys({"J2": 1, "Kp": 2, "pd_p_stable": 0.5}) == ([], [])
    assert e.undeclared_keys({"J2": 1, "J3": 2}) == (["J3"], ["Kp"])
    assert registry.key_declared(e, "ab_p_stable") and not registry.key_declared(e, "p_stable")


BUILT = sorted((ROOT / "results").glob("*/*/summary.json"))


@pytest.mark.skipif(not BUILT, reason="no results (run snakemake first)")
def test_every_built_summary_writes_exactly_its_declared_keys():
    """The declarations cannot drift: each summary's keys are the declared ones (the compute
    job refuses a mismatch; this reads what the last build wrote)."""
    for path in BUILT:
        doc = json.loads(path.read_text())
        try:
            e = registry.entry(doc["paper"], doc["result"])
        except registry.UnknownResult:
            continue  # left by an earlier run of a result since removed
        if doc["status"] == "ok":
            assert e.undeclared_keys(doc["values"]) == ([], []), e.key


def _data_copy(tmp_path, paper):
    d = tmp_path / "data" / paper
    shutil.copytree(ROOT / "data" / paper, d)
    return d


def test_validate_refuses_a_published_key_the_result_does_not_declare(tmp_path):
    from replicate import paperdata
    from replicate.validate import validate_published_keys

    d = _data_copy(tmp_path, "damaren2000")
    validate_published_keys("damaren2000", paperdata.load(d))
    text = (d / "published.yaml").read_text()
    (d / "published.yaml").write_text(text.replace("key: mu_star\n", "key: mu_starr\n", 1))
    with pytest.raises(ParameterError, match=r"entry 'mu_star_nominal': key 'key': 'mu_starr' is not a summary key "
                                             r"of damaren2000/model \(did you mean 'mu_star'\?\)") as exc:
        validate_published_keys("damaren2000", paperdata.load(d))
    assert "\n" not in str(exc.value)


def test_template_leftovers_are_flagged(tmp_path, capsys):
    from replicate.validate import template_leftovers, warn_template_leftovers

    assert template_leftovers("damaren2000", ROOT) == []
    d = _data_copy(tmp_path, "damaren2000")
    (d / "claims.yaml").write_text((d / "claims.yaml").read_text() + "# TEMPLATE: replace\n")
    assert template_leftovers("damaren2000", tmp_path) == ["data/damaren2000/claims.yaml (1)"]
    warn_template_leftovers(["damaren2000"], tmp_path)
    err = capsys.readouterr().err
    assert err.startswith("replicate: warning: damaren2000: TEMPLATE placeholders left in "
                          "data/damaren2000/claims.yaml (1)") and err.count("\n") == 1
