"""replicate.runtime.parallel.forked_map: the numbers do not depend on the number of workers."""
import os

import numpy as np
import pytest

from replicate.runtime.parallel import default_workers, forked_map


def _eig(ctx, seed):
    A = np.random.default_rng(seed).standard_normal((ctx, ctx))
    return os.getpid(), np.linalg.eigvals(A @ A.T)


def _boom(ctx, item):
    if item == 2:
        raise ValueError("item 2 is bad")
    return item


def test_forked_map_same_numbers_in_order():
    one = forked_map(_eig, range(6), 1, 30)
    two = forked_map(_eig, range(6), 2, 30)
    for (_, a), (_, b) in zip(one, two):
        assert np.array_equal(a, b)  # bit for bit, in the order of the items
    assert {p for p, _ in one} == {os.getpid()}
    assert os.getpid() not in {p for p, _ in two}  # really forked


def test_forked_map_raises_the_workers_error():
    with pytest.raises(ValueError, match="item 2 is bad"):
        forked_map(_boom, range(4), 2)


def test_default_workers():
    assert default_workers({"workers": 3}) == 3
    assert 1 <= default_workers({}) <= 2
    with pytest.raises(ValueError, match="workers must be >= 1"):
        default_workers({"workers": 0})


@pytest.mark.slow
def test_twolink_slews_do_not_depend_on_workers():
    from pathlib import Path

    from replicate.forbes2011.twolink import evaluation
    from replicate.forbes2011.results import twolink_decoupled
    from replicate.forbes2011.twolink import controllers as dz

    S = evaluation.setup(Path(__file__).resolve().parents[2] / "data" / "forbes2011")
    p1, p2, Kp = dz.decoupled_params(twolink_decoupled.optimize(S).x)
    Ac, Bc, Cc = dz.decoupled_ss(p1, p2)
    s1, m1 = evaluation.track_all(S, Kp, Ac, Bc, Cc, scales=(1.0, 1.5), workers=1)
    s2, m2 = evaluation.track_all(S, Kp, Ac, Bc, Cc, scales=(1.0, 1.5), workers=2)
    assert m1 == m2
    for a, b in zip(s1, s2):
        assert a.name == b.name and np.array_equal(a.t, b.t)
        for ch in a.channels:
            for k in a.channels[ch]:
                assert np.array_equal(a.channels[ch][k], b.channels[ch][k]), (a.name, ch, k)
