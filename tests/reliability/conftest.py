"""Fixtures of the reliability tests: the helper module on sys.path, and (for the slow
DAG-level tests) one clean run of the small DAG in a fresh copy of the tree."""
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import reliability_support as rs  # noqa: E402


@pytest.fixture(scope="session")
def clean_small_run(tmp_path_factory):
    """A fresh copy of the tree with the small config, where ``snakemake --cores 2`` ran to
    completion: ``(tree, decoded results)``."""
    tree = rs.small_tree(tmp_path_factory.mktemp("clean_a") / "tree")
    r = rs.run_snakemake(tree)
    assert r.returncode == 0, r.stderr[-3000:]
    return tree, rs.decoded_tree(tree / "results")
