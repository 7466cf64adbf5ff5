from pathlib import Path

import numpy as np
import pytest

DATA = Path(__file__).resolve().parents[3] / "data" / "forbes2011"


@pytest.fixture(scope="session")
def TP():
    from replicate.forbes2011.twolink.params import load

    return load(DATA)


@pytest.fixture(scope="session")
def setup2():
    from replicate.forbes2011.twolink.evaluation import setup

    return setup(DATA)


@pytest.fixture(scope="session")
def arm(TP):
    return TP.arm()


@pytest.fixture(scope="session")
def lin(TP, arm):
    from replicate.forbes2011.twolink.model import linearize

    return linearize(arm, np.array(TP.manoeuvre.theta_b), TP.manoeuvre.mu)
