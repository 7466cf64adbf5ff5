"""systems.json reloads into plain matrices and gives J2 independently of the optimizer code."""
import json

import numpy as np
from numpy.testing import assert_allclose

from replicate.forbes2011 import controllers
from replicate.forbes2011 import evaluation

DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "forbes2011"

RESULTS = DATA.parents[1] / "results" / "forbes2011"


def _J2_from_object(obj):
    import control
    from scipy.linalg import solve_continuous_lyapunov

    from replicate.io.systems import matrices, split_plant

    pl = split_plant(obj["plant"])
    A, B1, B2, C1, C2, D12, D21 = pl.A, pl.B1, pl.B2, pl.C1, pl.C2, pl.D12, pl.D21
    assert not pl.D11.any() and not pl.D22.any()
    Ac, Bc, Cc, Dc = matrices(obj["controller"])
    assert not Dc.any()
    Acl = np.block([[A, -B2 @ Cc], [Bc @ C2, Ac]])
    Bcl = np.vstack([B1, Bc @ D21])
    Ccl = np.hstack([C1, -D12 @ Cc])
    cl = obj["closed_loop"]
    assert_allclose(np.array(cl["A"]), Acl, atol=1e-12)
    # controllability Gramian route (the design code uses the observability one)
    Y = solve_continuous_lyapunov(Acl, -Bcl @ Bcl.T)
    J = np.sqrt(np.trace(Ccl @ Y @ Ccl.T))
    ref = control.system_norm(control.ss(np.array(cl["A"]), np.array(cl["B"]), np.array(cl["C"]),
                                         np.array(cl["D"])), p=2, method="scipy")
    assert_allclose(J, ref, rtol=1e-7)
    return J


def test_roundtrip_printed_design(P, M):
    r = P.table2[4]
    c = controllers.ritz(r.a, r.h)
    obj = json.loads(json.dumps(evaluation.systems_object(M.plant(r.Kp), r.Kp, c.Ac, c.Bc, c.Cc)))
    from replicate.forbes2011 import optimize

    assert_allclose(_J2_from_object(obj), optimize.j2(M, r.Kp, c), rtol=1e-7)


def test_written_systems_files():
    """Every systems.json written by the pipeline (when present) matches its summary J2."""
    checked = 0
    for name in ("third_order", "full_order", "h2_optimal", "table2"):
        p = RESULTS / name / "systems.json"
        if not p.is_file():
            continue
        s = json.loads(p.read_text())
        v = json.loads((RESULTS / name / "summary.json").read_text())["values"]
        if name == "table2":
            assert len(s["designs"]) == 5 and len(s["designs_optimized"]) == 5
            for obj, J in zip(s["designs_optimized"], v["J2_optimized"]):
                assert_allclose(_J2_from_object(obj), J, rtol=1e-6)
        else:
            assert_allclose(_J2_from_object(s), v["J2"], rtol=1e-6)
        checked += 1
    assert checked in (0, 4)
