"""Issue 27, item 6: choices and readings. A choice states whether it is admissible (meets
the paper's premises and the written criterion for it); an inadmissible one is shown and
never flips a verdict. A reading of the claim's words is a choice too; a claim with several
readings names its primary one, whose verdict is the claim's, and every reading's verdict
is shown."""
import pytest
import yaml

from replicate.claims import ClaimsError, evaluate, load_claims

KINDS = {"a": "prediction", "b": "prediction", "c": "prediction"}


def _load(tmp_path, **claim):
    c = {"id": "c1", "claim": "the paper says so", "source": "Sec. 5", "evidence": ["a", "b", "c"]}
    c.update(claim)
    p = tmp_path / "claims.yaml"
    p.write_text(yaml.safe_dump({"paper": "p", "claims": [c]}, sort_keys=False))
    return load_claims(p, {"a", "b", "c"})


def _eval(claims, statuses):
    rows = [{"paper": "p", "id": k, "status": s, "kind": KINDS[k]} for k, s in statuses.items()]
    return evaluate("p", claims, rows)[0]


def test_short_and_full_forms_are_one_choice(tmp_path):
    (c,) = _load(tmp_path, choices={"chosen": ["a"], "other": {"rows": ["b"], "admissible": True, "why": "in range"}})
    assert c["choices"] == {"chosen": ["a"], "other": ["b"]}
    assert c["choice_info"]["chosen"]["admissible"] and c["choice_info"]["other"]["why"] == "in range"


def test_an_inadmissible_choice_cannot_flip_the_verdict(tmp_path):
    """Friction off fails, but the paper's premise (a plant with friction) excludes it: the
    claim is reproduced, not 'depends', and the reason shows the inadmissible choice."""
    choices = {"friction chosen": ["a"], "friction 5x": ["b"],
               "friction off": {"rows": ["c"], "admissible": False, "why": "the paper's premise has friction"}}
    (c,) = _load(tmp_path, choices=choices)
    got = _eval([c], {"a": "reproduced", "b": "reproduced", "c": "deviation"})
    assert got["verdict"] == "reproduced"
    assert "inadmissible, shown, not judged: friction off (the paper's premise has friction)" in got["why"]
    # the same choice admissible: the claim depends on it
    choices["friction off"]["admissible"] = True
    (c,) = _load(tmp_path, choices=choices)
    assert _eval([c], {"a": "reproduced", "b": "reproduced", "c": "deviation"})["verdict"] == "depends"


def test_the_primary_reading_decides_and_every_reading_is_shown(tmp_path):
    choices = {"literal: every mu below mu_cr": {"rows": ["a"], "reading": True},
               "the mu tried": {"rows": [], "reading": True, "untestable": "the mu tried are not printed"},
               "the printed rows": {"rows": ["b"], "reading": True}}
    (c,) = _load(tmp_path, choices=choices, primary="the printed rows",
                 primary_why="the table reports one mu_cr per row")
    got = _eval([c], {"a": "deviation", "b": "reproduced", "c": "reproduced"})
    assert got["verdict"] == "reproduced" and got["why"].startswith("under the primary reading 'the printed rows'")
    assert got["readings"] == {"literal: every mu below mu_cr": "not reproduced", "the mu tried": "untestable",
                               "the printed rows": "reproduced"}


@pytest.mark.parametrize("claim,match", [
    ({"choices": {"x": ["a"], "y": {"rows": ["b"], "admissible": False}}}, "an inadmissible choice says why"),
    ({"choices": {"x": ["a"], "y": {"rows": ["b"], "admissible": "no", "why": "w"}}}, "admissible must be true or false"),
    ({"choices": {"x": ["a"], "y": {"rows": ["b"], "weight": 1}}}, "unknown key 'weight'"),
    ({"choices": {"x": ["a"], "y": {"rows": []}}}, "only a reading may have none"),
    ({"choices": {"x": ["a"], "y": {"rows": ["b"], "reading": True, "untestable": "w"}}}, "both rows and 'untestable'"),
    ({"choices": {"x": {"rows": ["a"], "reading": True}, "y": {"rows": ["b"], "reading": True}}},
     "2 readings; name the 'primary' one"),
    ({"choices": {"x": {"rows": ["a"], "reading": True}, "y": {"rows": ["b"], "reading": True}}, "primary": "z",
      "primary_why": "w"}, "primary 'z' is not one of its readings"),
    ({"choices": {"x": {"rows": ["a"], "reading": True}, "y": {"rows": ["b"], "reading": True}}, "primary": "x"},
     "primary needs 'primary_why'"),
])
def test_bad_choices_are_one_line(tmp_path, claim, match):
    with pytest.raises(ClaimsError, match=match) as exc:
        _load(tmp_path, **claim)
    assert "\n" not in str(exc.value)
