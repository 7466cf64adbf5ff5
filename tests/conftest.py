"""Shared fixtures: the repository root and the data directories; the published-numbers harness
(:mod:`replicate.testing`) as a plugin."""
import os
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):  # before numpy loads
    os.environ.setdefault(_var, "1")

import pytest  # noqa: E402

#: the shared harness of every tests/<paper>/test_published.py (its fixtures paper_values, built_values)
pytest_plugins = ["replicate.testing"]

ROOT = Path(__file__).resolve().parents[1]
#: the papers' texts: beside the checkout where CI runs (``../shared/papers/``), absent in a user's clone
PAPERS = ROOT.parent / "shared" / "papers"


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def damaren_data() -> Path:
    return ROOT / "data" / "damaren2000"


@pytest.fixture(scope="session")
def paper_text():
    """``paper_text(name)``: the text of ``PAPERS / name``; the test skips (one line, the path)
    where it is absent, as in any clone without ``../shared`` beside it. Every test that reads a
    file outside the repository goes through here."""
    def read(name: str) -> str:
        path = PAPERS / name
        if not path.is_file():
            pytest.skip(f"paper text not beside the checkout: {path}")
        return path.read_text()
    return read


@pytest.fixture(scope="session")
def require_built():
    """``require_built(paper, *results)``: skip (one line) unless each
    ``results/<paper>/<result>/summary.json`` exists: the DAG's outputs, absent in a fresh clone
    until ``snakemake`` has run (README, command 2 runs the tests without it)."""
    def need(paper: str, *results: str) -> None:
        for r in results:
            if not (ROOT / "results" / paper / r / "summary.json").is_file():
                pytest.skip(f"results/{paper}/{r} not built (run snakemake first)")
    return need
