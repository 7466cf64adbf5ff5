"""The DAG build's validation stamp (replicate.validate.validate_params(stamp=True)): it skips
only when nothing it reads changed, and it never touches the files it validates."""
import hashlib
import shutil
from pathlib import Path

import pytest

from replicate import validate as V
from replicate.params import ParameterError

ROOT = Path(__file__).resolve().parents[1]
PAPERS = ["damaren2000", "forbes2012"]


def _digest(root):
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted((root / "data").rglob("*")) if p.is_file()}


@pytest.fixture
def tree(tmp_path):
    for paper in PAPERS:
        shutil.copytree(ROOT / "data" / paper, tmp_path / "data" / paper)
    return tmp_path


def test_stamp_skips_only_unchanged_inputs_and_never_writes_them(tree, monkeypatch):
    cfg = {"papers": PAPERS}
    before = _digest(tree)
    V.validate_params(cfg, tree, stamp=True)
    assert _digest(tree) == before, "validation changed a data file"
    assert (tree / V.STAMP).is_file()
    calls = []
    real = V.validate_verdict_files
    monkeypatch.setattr(V, "validate_verdict_files", lambda d: (calls.append(d), real(d)))
    V.validate_params(cfg, tree, stamp=True)
    assert calls == [], "unchanged inputs were validated again"
    # a broken data file is found on the next build, and no stamp is recorded for it
    p = tree / "data" / "damaren2000" / "parameters.yaml"
    p.write_text(p.read_text().replace("apparatus:", "apparatus_typo:", 1))
    stamp = (tree / V.STAMP).read_text()
    with pytest.raises(ParameterError, match="parameters.yaml"):
        V.validate_params(cfg, tree, stamp=True)
    assert (tree / V.STAMP).read_text() == stamp
