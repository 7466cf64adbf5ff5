"""Shared fixtures: the repository root and the data directories."""
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def damaren_data() -> Path:
    return ROOT / "data" / "damaren2000"
