from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parents[2] / "data" / "forbes2012"


@pytest.fixture(scope="session")
def data_dir():
    return DATA


@pytest.fixture(scope="session")
def P():
    from replicate.forbes2012.params import load

    return load(DATA)


@pytest.fixture(scope="session")
def design(P):
    """Plants, H2 controller and convex hybrid design of the data (computed once)."""
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid

    pl = D.plants(P)
    syn = design_hybrid(P, pl)
    return {"pl": pl, "syn": syn, "g2s": syn.g2star, "des": syn.design, "L": syn.L, "W": syn.W,
            "g2": D.controller_ss(syn.g2star, syn.design.C)}


@pytest.fixture(scope="session")
def results():
    """Every registered result of the paper, computed once in-process: {name: Result}."""
    from replicate.testing import compute_results

    return compute_results("forbes2012", DATA.parents[1])


@pytest.fixture(scope="session")
def values(results):
    """The results' values as they are written to summary.json (plain JSON types)."""
    from replicate.io.tables import jsonable

    return {k: jsonable(dict(r.values)) for k, r in results.items()}
