"""Issue 6, part 1: every malformed config or parameter file in ``bad_inputs/`` is rejected
at DAG-build time with the one line it names, before any job, with no traceback and no
change under ``results/``.

The fast tests run the Snakefile's validation in this process (``validate_in_process``
mirrors ``workflow/rules/preflight.smk`` and ``common.smk``); the slow test runs the real
``snakemake`` on a tree with finished results, with and without ``--forceall``.
"""
import shutil

import pytest

import reliability_support as rs

CASES = rs.load_cases()
TARGETS = {"workflow/config.yaml", "data/damaren2000/parameters.yaml"}


def _tree(tmp_path):
    """The files DAG-build-time validation reads: the config and every data directory."""
    (tmp_path / "workflow").mkdir()
    shutil.copy(rs.ROOT / "workflow" / "config.yaml", tmp_path / "workflow" / "config.yaml")
    shutil.copytree(rs.ROOT / "data", tmp_path / "data")
    return tmp_path


def _check_message(case, msg):
    assert msg is not None, f"{case.name}: accepted ({case.description})"
    assert "\n" not in msg and "Traceback" not in msg, msg
    assert msg.startswith(f"{case.target}: "), f"{case.name}: message does not name {case.target}: {msg}"
    for part in case.expect:
        assert part in msg, f"{case.name}: expected {part!r} in {msg!r}"


def test_catalogue_covers_the_issue():
    """At least 25 cases, both files of the issue, and every kind of error it lists."""
    assert len(CASES) >= 25
    assert TARGETS <= {c.target for c in CASES}
    names = " ".join(c.name for c in CASES)
    for kind in ("unknown_key", "wrong_type", "missing", "negative_inertia", "zero_inertia", "zero_stiffness",
                 "zero_length", "mu_above_one", "mu_negative", "nan", "inf", "unit_in_value", "unknown_paper",
                 "unknown_result", "empty", "yaml_syntax", "duplicate_key"):
        assert kind in names, f"no bad-input case for {kind}"
    assert all(c.expect and all(c.expect) for c in CASES), "every case names the message it must produce"


def test_unmodified_tree_is_valid(tmp_path):
    """The rejections below are caused by the mutation, not by the tree."""
    assert rs.validate_in_process(_tree(tmp_path)) is None


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_bad_input_rejected_in_process(case, tmp_path):
    tree = _tree(tmp_path)
    rs.apply_case(case, tree)
    _check_message(case, rs.validate_in_process(tree))




def _dag_cases():
    """Through the real Snakefile (each start costs ~2 s): every config case, and every other
    parameter case of a paper the small DAG builds (it validates only the papers it builds)."""
    import yaml

    papers = yaml.safe_load(rs.SMALL_CONFIG.read_text())["papers"]
    return [c for i, c in enumerate(CASES) if c.target == "workflow/config.yaml"
            or (i % 2 == 0 and c.target.split("/")[1] in papers)]


DAG_CASES = _dag_cases()


@pytest.mark.slow
def test_bad_inputs_rejected_by_snakefile(clean_small_run, tmp_path):
    """The real Snakefile process, on a tree whose results are complete: exit 1, exactly
    one error line naming file, key and problem, no traceback, no job started, nothing
    under results/ or figures/ changed. Every other case also passes ``--forceall``
    (which would otherwise rerun every job)."""
    tree, _ = clean_small_run
    before = rs.tree_hashes(tree / "results"), rs.tree_hashes(tree / "figures")
    originals = {t: (tree / t).read_bytes() for t in {c.target for c in CASES}}
    failures = []
    try:
        for i, case in enumerate(DAG_CASES):
            rs.apply_case(case, tree)
            args = ("--forceall",) if i % 2 == 0 else ()
            r = rs.run_snakemake(tree, *args, timeout=120)
            (tree / case.target).write_bytes(originals[case.target])
            out = r.stdout + r.stderr
            lines = rs.error_lines(r.stderr)
            try:
                assert r.returncode == 1, f"exit {r.returncode}"
                assert "Traceback" not in out, "traceback"
                assert len(lines) == 1, f"{len(lines)} error lines"
                _check_message(case, lines[0][len(rs.ERROR_PREFIX):])
                assert "Select jobs to execute" not in out and "localrule" not in out, "a job was scheduled"
                assert (rs.tree_hashes(tree / "results"), rs.tree_hashes(tree / "figures")) == before, \
                    "results/ or figures/ changed"
            except AssertionError as exc:
                failures.append(f"{case.name}: {exc} :: {out[-400:]}")
    finally:
        for t, data in originals.items():
            (tree / t).write_bytes(data)
    assert not failures, "\n".join(failures)
    # and the restored tree is complete: nothing to do
    r = rs.run_snakemake(tree, "--dry-run")
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout[-2000:]


def test_excluding_a_needed_result_is_a_config_error():
    """``exclude`` of a result another kept result reads (``Entry.needs``) is one line at DAG
    build, not a MissingInputException (discovered from the registry)."""
    from replicate import registry
    from replicate.params import ParameterError
    from replicate.validate import validate_config

    pairs = [(e, n) for e in registry.entries() for n in getattr(e, "needs", ())]
    if not pairs:
        pytest.skip("no registered result needs another")
    e, need = pairs[0]
    cfg = {"papers": [e.paper], "exclude": [f"{e.paper}/{need}"]}
    with pytest.raises(ParameterError, match=rf"key 'exclude': {e.paper}/{need} is needed by {e.paper}/{e.result}"):
        validate_config(cfg, "workflow/config.yaml")
    cfg["exclude"].append(f"{e.paper}/{e.result}")
    others = [f"{x.paper}/{x.result}" for x in registry.entries((e.paper,)) if need in getattr(x, "needs", ())]
    cfg["exclude"] = sorted(set(cfg["exclude"]) | set(others))
    validate_config(cfg, "workflow/config.yaml")  # excluding both is fine
