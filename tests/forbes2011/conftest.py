from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2011"


@pytest.fixture(scope="session")
def P():
    from replicate.forbes2011.params import load

    return load(DATA)


@pytest.fixture(scope="session")
def M(P):
    from replicate.forbes2011.model import Model

    return Model(P.link, P.disc, P.mu, P.weights)
