"""Criteria fixed first, held to git (replicate.criteria; issue 27, item 7): probe repositories
where the criterion comes before or after the code it governs, and the committed records."""
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

from replicate import criteria
from replicate.criteria import CriteriaError

ROOT = Path(__file__).resolve().parents[1]
needs_git = pytest.mark.skipif(shutil.which("git") is None, reason="git not installed")


def _git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", *args],
                          check=True, capture_output=True, text=True).stdout.strip()


def _commit(repo, files: dict, msg: str, date: str) -> str:
    for rel, text in files.items():
        (repo / rel).parent.mkdir(parents=True, exist_ok=True)
        (repo / rel).write_text(text)
    _git(repo, "add", *files)
    env_date = f"{date}T12:00:00+00:00"
    subprocess.run(["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", msg],
                   check=True, env={"GIT_AUTHOR_DATE": env_date, "GIT_COMMITTER_DATE": env_date, "PATH": "/usr/bin:/bin"})
    return _git(repo, "rev-parse", "--short", "HEAD")


def _record(crit, governs=("src/fit.py",), deviation=None, where="data/p/parameters.yaml rule"):
    rec = {"id": "rule", "where": where, "decides": "a choice",
           "committed_before": {"criterion": crit, "governs": list(governs)}}
    if deviation:
        rec["process_deviation"] = deviation
    return rec


def _write_records(repo, records):
    (repo / "data" / "p" / "criteria.yaml").write_text(yaml.safe_dump({"criteria": records}))


@pytest.fixture
def repo(tmp_path):
    _git(tmp_path, "init", "-q")
    return tmp_path


@needs_git
def test_criterion_before_code_is_fixed_first(repo):
    crit = _commit(repo, {"data/p/parameters.yaml": "rule: the smallest residual wins\n"}, "criterion", "2026-01-01")
    _commit(repo, {"src/fit.py": "x = 1\n"}, "fit", "2026-01-02")
    _write_records(repo, [_record(crit)])
    criteria.check(repo / "data" / "p")  # no error
    _write_records(repo, [_record(crit, deviation="said late on 2026-01-05")])
    with pytest.raises(CriteriaError, match="but process_deviation says it was not fixed first"):
        criteria.check(repo / "data" / "p")


@needs_git
def test_criterion_after_code_needs_a_process_deviation(repo):
    fit = _commit(repo, {"src/fit.py": "x = 1\n"}, "fit first", "2026-01-01")
    crit = _commit(repo, {"data/p/parameters.yaml": "rule: written after\n"}, "criterion", "2026-01-02")
    _write_records(repo, [_record(crit)])
    with pytest.raises(CriteriaError, match=rf"not fixed first: {fit} 2026-01-01 changes src/fit.py") as exc:
        criteria.check(repo / "data" / "p")
    assert "\n" not in str(exc.value) and "criteria.yaml" in str(exc.value) and "'rule'" in str(exc.value)
    _write_records(repo, [_record(crit, deviation=f"the fit ({fit}, 2026-01-01) came first")])
    criteria.check(repo / "data" / "p")  # accepted: it says so


@needs_git
def test_criterion_committed_with_the_code_is_not_fixed_first(repo):
    crit = _commit(repo, {"data/p/parameters.yaml": "rule: r\n", "src/fit.py": "x = 1\n"}, "both", "2026-01-01")
    _write_records(repo, [_record(crit)])
    with pytest.raises(CriteriaError, match="not fixed first"):
        criteria.check(repo / "data" / "p")


@needs_git
def test_unknown_commit_and_wrong_file(repo):
    crit = _commit(repo, {"data/p/parameters.yaml": "rule: r\n"}, "criterion", "2026-01-01")
    other = _commit(repo, {"src/other.py": "y = 2\n"}, "other", "2026-01-02")
    _write_records(repo, [_record("deadbeef")])
    with pytest.raises(CriteriaError, match="is not a commit of this repository"):
        criteria.check(repo / "data" / "p")
    _write_records(repo, [_record(other)])
    with pytest.raises(CriteriaError, match="does not change data/p/parameters.yaml"):
        criteria.check(repo / "data" / "p")
    del crit


def test_validate_holds_the_records_to_git(repo):
    """The DAG-build validation runs the check (a wrong record stops the build with one line)."""
    from replicate.params import ParameterError
    from replicate.validate import validate_verdict_files

    _commit(repo, {"data/p/parameters.yaml": "rule: r\n"}, "criterion", "2026-01-01")
    _write_records(repo, [_record("deadbeef")])
    with pytest.raises(ParameterError, match="is not a commit of this repository") as exc:
        validate_verdict_files(repo / "data" / "p")
    assert "\n" not in str(exc.value)


def test_outside_a_checkout_only_the_shape_is_checked(tmp_path):
    (tmp_path / "data" / "p").mkdir(parents=True)
    (tmp_path / "data" / "p" / "parameters.yaml").write_text("rule: r\n")
    _write_records(tmp_path, [_record("abcdef0")])  # would be an unknown commit in git
    criteria.git_available.cache_clear()
    criteria.check(tmp_path / "data" / "p")  # no .git: skipped
    _write_records(tmp_path, [_record("abcdef0", where="data/p/parameters.yaml nokey")])
    with pytest.raises(CriteriaError, match="has no key 'nokey'"):
        criteria.check(tmp_path / "data" / "p")


@pytest.mark.parametrize("record,match", [
    ({"id": "r", "where": "f", "decides": "d"}, "missing 'committed_before'"),
    ({"id": "r", "where": "f", "decides": "d", "committed_before": {"criterion": 1007822, "governs": ["a"]}},
     "is not a commit"),
    ({"id": "r", "where": "f", "decides": "d", "committed_before": {"criterion": "abcdef0", "governs": []}},
     "non-empty list of paths"),
    ({"id": "r", "where": "f", "decides": "d", "committed_before": {"criterion": "abcdef0", "governs": ["a"]},
      "process_deviation": "it came later"}, "with dates"),
    ({"id": "r", "where": "f", "decides": "d", "committed_before": {"criterion": "abcdef0"}}, "committed_before must be"),
    ({"id": "r", "where": "f", "decides": "d", "committed_before": {"criterion": "abcdef0", "governs": ["a"]},
      "note": "x"}, "unknown key"),
])
def test_malformed_records(tmp_path, record, match):
    p = tmp_path / "criteria.yaml"
    p.write_text(yaml.safe_dump({"criteria": [record]}))
    with pytest.raises(CriteriaError, match=match):
        criteria.load(p)


@pytest.mark.skipif(not criteria.git_available(ROOT), reason="not a full git checkout")
def test_committed_records_hold_against_this_repository():
    files = sorted((ROOT / "data").glob("*/criteria.yaml"))
    assert {f.parent.name for f in files} >= {"damaren2000", "forbes2011", "forbes2012", "robustness"}
    for f in files:
        criteria.check(f.parent)


def test_forbes2011_weight_criterion_is_recorded_as_not_fixed_first():
    recs = {c["id"]: c for c in criteria.load(ROOT / "data" / "forbes2011" / "criteria.yaml")}
    c = recs["weight_family"]
    assert c["committed_before"]["criterion"] == "975be0d"
    assert all(h in c["process_deviation"] for h in ("0dea067", "812f6e3", "975be0d"))
    text = yaml.safe_load((ROOT / "data" / "forbes2011" / "parameters.yaml").read_text())["families"]["criterion"]
    assert not re.match(r"\s*Written before the fit", text)


PRE_REGISTERED = re.compile(r"(?i)\b(written|committed|decided)( and committed)? before\b|\bwritten first\b")


def test_every_claim_of_pre_registration_has_a_record():
    """A data file that says a rule was written (or committed) before something is named by a
    criteria record of its paper, or refers to a file of its paper that one names (so git can
    hold it to that)."""
    named = set()
    for f in (ROOT / "data").glob("*/criteria.yaml"):
        named |= {c["where"].split(" ")[0] for c in criteria.load(f)}
    for f in sorted((ROOT / "data").glob("*/*.yaml")):
        if f.name in ("criteria.yaml", "claims.yaml"):
            continue
        text = f.read_text()
        if PRE_REGISTERED.search(text):
            refers = any(Path(w).name in text and Path(w).parent.name == f.parent.name for w in named)
            assert str(f.relative_to(ROOT)) in named or refers, (
                f"{f.relative_to(ROOT)} claims a rule fixed first but no criteria record names it")
