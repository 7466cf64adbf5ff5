"""Forbes 2011 controllers of the sweep (single link and two link), read from systems.json
files in the format of the Forbes 2011 results (here: the fixture tree's LQG designs)."""
import json
from pathlib import Path

import numpy as np
import pytest

from replicate.runtime.result import ComputeError
from replicate.robustness.adapters import forbes2011 as ad
from replicate.robustness.adapters import forbes2011_twolink as ad2


def test_reads_the_designed_controller_and_reproduces_its_J2(tree, root):
    """The nominal sample's J2 is the H2 norm of the stored closed loop (w -> z)."""
    from replicate.core.h2 import h2_balanced
    from replicate.io.systems import matrices

    for mod, settings in ((ad, {"design": "h2_optimal"}), (ad, {"design": "table2", "n": 5}),
                          (ad2, {"design": "twolink_full_order"}), (ad2, {"design": "table4", "n": 5})):
        ctx = mod.setup(Path(root) / "data", settings, tree / "results")
        ev = mod.evaluate(ctx, mod.nominal(ctx))
        doc = json.loads((tree / "results" / mod.needs(settings)[0]).read_text())
        node = doc["designs"][settings["n"] - 1] if "n" in settings else doc
        A, B, C, _ = matrices(node["closed_loop"])
        assert ev.alpha < 0
        np.testing.assert_allclose(ev.cost, h2_balanced(A, B, C), rtol=1e-5)  # balanced: ~1e-6 off (batch.h2_norm)


def test_perturbations_change_the_loop(tree, root):
    for mod, settings, key in ((ad, {"design": "h2_optimal"}, "m_tip"), (ad, {"design": "h2_optimal"}, "E"),
                               (ad2, {"design": "twolink_decoupled"}, "m_tip2"),
                               (ad2, {"design": "twolink_decoupled"}, "E")):
        ctx = mod.setup(Path(root) / "data", settings, tree / "results")
        nom = mod.nominal(ctx)
        assert mod.evaluate(ctx, dict(nom, **{key: 1.5 * nom[key]})).alpha != mod.evaluate(ctx, nom).alpha, key


def test_missing_stale_or_malformed_design_is_a_compute_error(tmp_path, tree, root):
    with pytest.raises(ComputeError, match="no usable controller"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, tmp_path)
    with pytest.raises(ComputeError, match="no results directory"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, None)
    f = tmp_path / "forbes2011" / "third_order" / "systems.json"
    f.parent.mkdir(parents=True)
    doc = json.loads((tree / "results" / "forbes2011" / "third_order" / "systems.json").read_text())
    doc["plant"]["parameters"]["Kp"] *= 1.01  # the stored plant is not the plant at this Kp
    f.write_text(json.dumps(doc))
    with pytest.raises(ComputeError, match="stale"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, tmp_path)
    doc["controller"]["D"] = [[1.0]]
    f.write_text(json.dumps(doc))
    with pytest.raises(ComputeError, match=r"'controller\.D' is not zero"):
        ad.setup(Path(root) / "data", {"design": "third_order"}, tmp_path)


def test_settings_and_needs():
    from replicate.params import ParameterError

    assert ad.needs({"design": "full_order"}) == ("forbes2011/full_order/systems.json",)
    assert ad2.needs({"design": "table4", "n": 5}) == ("forbes2011/table4/systems.json",)
    with pytest.raises(ParameterError, match="'n' must be one of"):
        ad.check_settings({"design": "table2", "n": 6})
    with pytest.raises(ParameterError, match="unknown key 'n'"):
        ad.check_settings({"design": "full_order", "n": 2})
    with pytest.raises(ParameterError, match="'design' must be one of"):
        ad2.check_settings({"design": "third_order"})
    with pytest.raises(ParameterError, match="Table 2 rows 1..5"):
        ad.check_systems({"designs": [{}]}, {"design": "table2", "n": 5})
