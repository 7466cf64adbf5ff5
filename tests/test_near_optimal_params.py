"""parameters.yaml 'near_optimal' (issue 27, item 4): the registered sampler of each calibration's
near-optimal set is read and checked, and a malformed one is a one-line error."""
import copy

import pytest

from replicate.params import DATA_ROOT, ParameterError, load_yaml, near_optimal

PAPERS = ("damaren2000", "forbes2011", "forbes2012")


@pytest.mark.parametrize("paper", PAPERS)
def test_every_calibrating_paper_registers_its_sampler(paper):
    n = near_optimal(load_yaml(DATA_ROOT / paper / "parameters.yaml"), paper)
    assert 0 < n.tolerance <= 1 and n.points >= n.predictions_on >= 1


@pytest.mark.parametrize("change, message", [
    (("sampler", "latin"), "key 'sampler' must be one of sobol, sobol_local, interval"),
    (("points", 1000), "must be a power of two"),
    (("predictions_on", 4096), "exceeds 'points'"),
    (("tolerance", 0.0), "key 'tolerance' must be positive"),
    (("domain_decades", -1.0), "key 'domain_decades' must be positive"),
])
def test_a_malformed_sampler_is_one_line(change, message):
    doc = copy.deepcopy(load_yaml(DATA_ROOT / "forbes2012" / "parameters.yaml"))
    key, value = change
    doc["near_optimal"][key]["value"] = value
    with pytest.raises(ParameterError, match=message) as e:
        near_optimal(doc, "p.yaml")
    assert "\n" not in str(e.value)


def test_a_missing_section_names_it():
    with pytest.raises(ParameterError, match="missing required key 'near_optimal'"):
        near_optimal({}, "p.yaml")


def test_the_local_sampler_needs_its_axis_scale_and_only_it_has_one():
    doc = copy.deepcopy(load_yaml(DATA_ROOT / "forbes2011" / "parameters.yaml"))
    assert near_optimal(doc, "p.yaml").axis_scale == 2.0
    del doc["near_optimal"]["axis_scale"]
    with pytest.raises(ParameterError, match="sobol_local sampler needs 'axis_scale'"):
        near_optimal(doc, "p.yaml")
    doc = copy.deepcopy(load_yaml(DATA_ROOT / "forbes2012" / "parameters.yaml"))
    doc["near_optimal"]["axis_scale"] = {"value": 2.0, "unit": "", "reason": "x"}
    with pytest.raises(ParameterError, match="'axis_scale' is for the sobol_local sampler only"):
        near_optimal(doc, "p.yaml")
