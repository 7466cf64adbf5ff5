"""The Monte Carlo over a near-optimal set (issue 24): ``design_spread: true`` in
montecarlo.yaml evaluates every member of the controller's set (results/forbes2011/
design_spread) on the same plants, and the summary gives ``<controller>_design_spread``."""
import pytest
import yaml

from replicate.params import ParameterError
from replicate.robustness import params
from replicate.robustness.results import montecarlo as mc

SPREAD = ("forbes2011_third_order", "forbes2011_full_order")


def test_members_are_expanded_and_hidden(root):
    from replicate.forbes2011.params import load

    K = load(root / "data" / "forbes2011").design_spread.members
    sw = params.load(root / "data" / "robustness")
    for c in SPREAD:
        members = [m for m in sw.controllers if m.member_of == c]
        assert [m.name for m in members] == [f"{c}__m{k}" for k in range(K + 1)]
        assert [m.settings_dict["member"] for m in members] == list(range(K + 1))
    assert all(not c.member_of for c in sw.swept) and len(sw.swept) == len(sw.controllers) - 2 * (K + 1)
    sub = params.with_options(sw, {"controllers": ["forbes2011_full_order"]})
    assert [c.name for c in sub.swept] == ["forbes2011_full_order"] and len(sub.controllers) == K + 2
    with pytest.raises(ParameterError, match="unknown controller 'forbes2011_full_order__m0'"):
        params.with_options(sw, {"controllers": ["forbes2011_full_order__m0"]})


def _edit(d, fn):
    doc = yaml.safe_load((d / "montecarlo.yaml").read_text())
    fn(doc)
    (d / "montecarlo.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))


@pytest.mark.parametrize("edit, match", [
    (lambda d: d["controllers"]["forbes2011_h2_optimal"].update(design_spread=True),
     "key 'controllers.forbes2011_h2_optimal.design_spread': design 'h2_optimal' has no design spread"),
    (lambda d: d["controllers"]["forbes2011_full_order"].update(design_spread="yes"),
     "key 'controllers.forbes2011_full_order.design_spread' must be true or false"),
    (lambda d: d["controllers"]["forbes2012_h2"].update(design_spread=True),
     "adapter forbes2012 has no design spread"),
])
def test_bad_design_spread_is_one_line_error(spec_dir, edit, match):
    _edit(spec_dir, edit)
    with pytest.raises(ParameterError, match=match) as exc:
        params.load(spec_dir)
    assert "\n" not in str(exc.value)


def test_spread_of_statistics():
    a = {k: 1.0 for k in mc.SPREAD_STATISTICS}
    b = dict(a, p_stable=0.5, cost_median=None)
    out = mc.design_spread([a, b])
    assert out["p_stable"] == [0.5, 1.0] and out["cost_max"] == [1.0, 1.0]
    assert out["cost_median"] == [None, None]  # undefined for some member


def test_summary_spread_covers_the_reported_design(tree):
    """Member 0 of the stand-in set is the stand-in design itself: the spread contains it."""
    r = mc.compute({"n_samples": 12, "seed": 3, "controllers": list(SPREAD)}, tree / "data" / "robustness")
    v = r.values
    assert v["controllers"] == list(SPREAD)
    for c in SPREAD:
        ds = v[f"{c}_design_spread"]
        assert set(ds) == set(mc.SPREAD_STATISTICS)
        for k in ("p_stable", "p_stable_lo", "cost_median", "alpha_max"):
            lo, hi = ds[k]
            assert lo <= v[f"{c}_{k}"] <= hi, (c, k)
        assert ds["alpha_max"][0] < ds["alpha_max"][1]  # the stand-in members differ
    assert not any("__m" in k for k in v)  # members appear only as their parent's spread
    assert not any("__m" in f for ch in r.series[0].channels.values() for f in ch)


def test_a_truncated_set_is_a_one_line_error(tree):
    import json

    from replicate.robustness.adapters import forbes2011 as ad

    doc = json.loads((tree / "results" / "forbes2011" / "design_spread" / "systems.json").read_text())
    doc["full_order"] = doc["full_order"][:2]
    with pytest.raises(ParameterError, match=r"key 'full_order' must list the set's members 0..3"):
        ad.check_systems(doc, {"design": "design_spread", "of": "full_order", "member": 3})
    del doc["full_order"][1]["plant"]
    with pytest.raises(ParameterError, match=r"key 'full_order\[1\]\.controller' or 'full_order\[1\]\.plant' missing"):
        ad.check_systems(doc, {"design": "design_spread", "of": "full_order", "member": 1})
