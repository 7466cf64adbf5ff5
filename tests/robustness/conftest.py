"""Fixtures of the robustness tests: a project tree whose ``results/`` holds a
``systems.json`` for every swept controller, so the whole sweep runs without building
the papers' results (``tree``: ``data/`` links to the repository's data).

Damaren 2000's laws and Forbes 2012's H2 and hybrid controllers are the ones the papers'
results write (:func:`replicate.damaren2000.results.fig4.systems`; the margins result's
``design_hybrid`` on the nominal model). The Forbes 2011 designs would need the paper's
optimizations (minutes): here each is an LQG controller of the nominal plant at a fixed
Kp, in the format of the Forbes 2011 results (plumbing, not the paper's designs;
test_published.py reads only rows about the other two papers).
"""
import json
from pathlib import Path

import numpy as np
import pytest

#: every controller of montecarlo.yaml (the fixture tree has a systems.json for each)
ALL = ["damaren2000_pd", "damaren2000_pd_sampled", "damaren2000_adaptive", "damaren2000_adaptive_sampled",
       "forbes2011_third_order", "forbes2011_ritz_n5", "forbes2011_full_order", "forbes2011_h2_optimal",
       "forbes2011_twolink_decoupled", "forbes2011_twolink_ritz_n5", "forbes2011_twolink_full_order",
       "forbes2012_h2", "forbes2012_hybrid", "forbes2012_h2_ideal", "forbes2012_hybrid_ideal"]
#: the controllers whose fixture systems.json is the paper's own design
PAPER_DESIGNS = [c for c in ALL if not c.startswith("forbes2011")]


def _design_group(G, Kp, Ac, Bc, Cc) -> dict:
    from replicate.core.h2 import closed_loop
    from replicate.io.systems import controller, generalized_plant, system

    cl = closed_loop(G, Ac, Bc, Cc)
    return {"plant": generalized_plant(G, parameters={"Kp": np.asarray(Kp, dtype=float)}),
            "controller": controller(Ac, Bc, Cc), "closed_loop": system(cl.A, cl.B, cl.C)}


def _write(root: Path, rel: str, doc) -> None:
    from replicate.io.schemas import validate

    validate("systems", json.loads(json.dumps(doc)), rel)
    f = root / rel
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text(json.dumps(doc))


def write_designs(results: Path, data: Path) -> None:
    """A systems.json for every controller of montecarlo.yaml under ``results``."""
    from replicate.core.h2 import h2_optimal_controller
    from replicate.damaren2000.params import load as load_d
    from replicate.damaren2000.results.fig4 import systems
    from replicate.forbes2011.model import Model
    from replicate.forbes2011.params import load as load_f
    from replicate.forbes2011.twolink import plant as tlp
    from replicate.forbes2011.twolink import model as tlm
    from replicate.forbes2011.twolink.params import load as load_t
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid
    from replicate.forbes2012.params import load as load_g
    from replicate.io.systems import system

    _write(results, "damaren2000/fig4/systems.json", systems(load_d(data / "damaren2000")))

    P = load_f(data / "forbes2011")
    M = Model(P.link, P.disc, P.mu, P.weights)

    def lqg(Kp):
        return _design_group(M.plant(Kp), Kp, *h2_optimal_controller(M.plant(Kp)))

    for name, Kp in (("third_order", 5.0), ("full_order", 3.0), ("h2_optimal", 4.0)):
        _write(results, f"forbes2011/{name}/systems.json", lqg(Kp))
    _write(results, "forbes2011/table2/systems.json", {"designs": [lqg(k) for k in (2.0, 2.5, 3.0, 3.5, 4.5)]})
    # the near-optimal sets (design_spread): member 0 the design above, then nearby stand-ins
    K = P.design_spread.members
    _write(results, "forbes2011/design_spread/systems.json",
           {d: [lqg(Kp * (1 + 0.01 * k)) for k in range(K + 1)]
            for d, Kp in (("table2_n5", 4.5), ("third_order", 5.0), ("full_order", 3.0))})

    T = load_t(data / "forbes2011")
    lin = tlm.linearize(T.arm(), np.array(T.manoeuvre.theta_b), T.manoeuvre.mu)

    def lqg2(k):
        Kp = np.array([[2.0, -1.2], [-1.2, 1.3]]) * k
        G = tlp.generalized_plant(lin, T.W(), Kp)
        return _design_group(G, Kp, *h2_optimal_controller(G))

    _write(results, "forbes2011/twolink_decoupled/systems.json", lqg2(1.0))
    _write(results, "forbes2011/twolink_full_order/systems.json", lqg2(1.2))
    _write(results, "forbes2011/table4/systems.json", {"designs": [lqg2(k) for k in (0.8, 0.9, 1.0, 1.1, 1.3)]})

    P2 = load_g(data / "forbes2012")
    pl = D.plants(P2)
    syn = design_hybrid(P2, pl)
    g2s, g2 = syn.g2star, D.controller_ss(syn.g2star, syn.design.C)
    _write(results, "forbes2012/margins/systems.json",
           {"g1star": system(pl.g1star.A, pl.g1star.B, pl.g1star.C, pl.g1star.D),
            "g1": system(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D),
            "h2_controller": system(g2s.A, g2s.B, g2s.C, g2s.D),
            "hybrid_controller": system(g2.A, g2.B, g2.C, g2.D)})


@pytest.fixture(scope="session")
def tree(tmp_path_factory, root) -> Path:
    """``<tmp>/data`` -> the repository's data, ``<tmp>/results`` with every controller's systems.json."""
    t = tmp_path_factory.mktemp("tree")
    (t / "data").symlink_to(root / "data", target_is_directory=True)
    write_designs(t / "results", root / "data")
    return t


@pytest.fixture(scope="session")
def local_controllers():
    """The controllers whose fixture design is the paper's own (Damaren 2000, Forbes 2012)."""
    return list(PAPER_DESIGNS)


@pytest.fixture(scope="session")
def all_controllers():
    return list(ALL)


@pytest.fixture()
def spec_dir(tmp_path, root):
    """A copy of data/robustness/montecarlo.yaml to edit (and power.yaml, whose criterion gives
    the default N), with the single link's parameters
    beside it (the near-optimal sets' sizes come from their design_spread)."""
    import shutil

    d = tmp_path / "robustness"
    d.mkdir()
    shutil.copy(root / "data" / "robustness" / "montecarlo.yaml", d / "montecarlo.yaml")
    shutil.copy(root / "data" / "robustness" / "power.yaml", d / "power.yaml")  # the default N
    (tmp_path / "forbes2011").mkdir()
    shutil.copy(root / "data" / "forbes2011" / "parameters.yaml", tmp_path / "forbes2011" / "parameters.yaml")
    return d
