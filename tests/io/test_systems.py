"""replicate.io.systems reads and writes core.lti.System, in the systems.json format of before."""
import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core.lti import System
from replicate.io.systems import controller, matrices, read_system, system


def _old_system(A, B, C, D=None, *, parameters=None, description=None):
    """The writer before System (2-D inputs): the format must not change by a byte."""
    def mat(x):
        return np.atleast_2d(np.asarray(x, dtype=float))

    A, B, C = mat(A), mat(B), mat(C)
    D = np.zeros((C.shape[0], B.shape[1])) if D is None else mat(D)
    out = {k: v.tolist() for k, v in zip("ABCD", (A, B, C, D))}
    if parameters is not None:
        out["parameters"] = {k: (float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float).tolist())
                             for k, v in parameters.items()}
    if description is not None:
        out["description"] = str(description)
    return out


def _mimo(seed=0):
    rng = np.random.default_rng(seed)
    return rng.standard_normal((4, 4)), rng.standard_normal((4, 2)), rng.standard_normal((3, 4)), \
        rng.standard_normal((3, 2))


@pytest.mark.parametrize("with_d", [False, True])
def test_written_bytes_are_the_old_format(with_d):
    A, B, C, D = _mimo()
    D = D if with_d else None
    kw = {"parameters": {"Kp": np.diag([1.0, 2.0]), "mu": 0.6}, "description": "x = [q, q']"}
    old = json.dumps(_old_system(A, B, C, D, **kw))
    assert json.dumps(system(A, B, C, D, **kw)) == old
    assert json.dumps(system(System(A, B, C, D), **kw)) == old
    assert json.dumps(controller(System(A, B, C, D), **kw)) == old
    # -0.0 and integers survive as before
    assert json.dumps(system([[-0.0]], [[1]], [[2]])) == json.dumps(_old_system([[-0.0]], [[1]], [[2]]))


def test_read_system_round_trip():
    A, B, C, D = _mimo(1)
    s = read_system(json.loads(json.dumps(system(A, B, C, D))))
    assert isinstance(s, System) and not s.is_discrete
    for k, M in zip("ABCD", (A, B, C, D)):
        assert_allclose(getattr(s, k), M, rtol=0, atol=0)
    for got, M in zip(matrices(system(A, B, C, D)), (A, B, C, D)):
        assert_allclose(got, M, rtol=0, atol=0)


def test_discrete_system_is_written_with_its_period_as_parameters_ts():
    s = System([[0.5]], [[1.0]], [[2.0]], [[0.1]], dt=0.002)
    d = system(s, parameters={"kp": 3.0})
    assert d["parameters"] == {"kp": 3.0, "Ts": 0.002}
    back = read_system(json.loads(json.dumps(d)))
    assert back.dt == 0.002 and back.is_discrete
    # a period that is given must be the system's; an unspecified one (dt = True) cannot be written
    assert system(s, parameters={"Ts": 0.002})["parameters"] == {"Ts": 0.002}
    with pytest.raises(ValueError, match="Ts = 0.001 is not the system's dt = 0.002"):
        system(s, parameters={"Ts": 0.001})
    with pytest.raises(ValueError, match="sampling period"):
        system(System([[0.5]], [[1.0]], [[2.0]], dt=True))


def test_writer_validates_as_system():
    with pytest.raises(ValueError, match="matrix B has 3 rows"):
        system(np.eye(2), np.ones((3, 1)), np.ones((1, 2)))
    with pytest.raises(ValueError, match="matrix A has non-finite"):
        system([[np.nan]], [[1.0]], [[1.0]])
    # a 1-D B follows python-control's rule (a column of n entries), where the old writer made a row
    assert system([[-1.0, 0.0], [0.0, -2.0]], [1.0, 1.0], [1.0, 0.0])["B"] == [[1.0], [1.0]]
