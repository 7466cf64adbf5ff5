"""The plant samples: a generator per (sample, parameter), and the fast path that gives the
same numbers bit for bit."""
from dataclasses import replace

import numpy as np
import pytest

from replicate.robustness import params, sampling


@pytest.fixture(scope="module")
def sweep(root):
    return params.load(root / "data" / "robustness")


@pytest.mark.parametrize("seed", [0, 7, 20001217, 2**40 + 5])
def test_seed_states_are_numpys_seed_sequence(seed):
    rng = np.random.default_rng(1)
    keys = np.column_stack([rng.integers(0, 2**32, 300, dtype=np.uint64), np.arange(300),
                            rng.integers(0, 2**32, 300, dtype=np.uint64)])
    st = sampling.seed_states(seed, keys)
    for k in range(0, 300, 7):
        ref = np.random.SeedSequence(seed, spawn_key=tuple(int(x) for x in keys[k])).generate_state(4, np.uint64)
        np.testing.assert_array_equal(st[k], ref)


def test_draws_equal_draw_bit_for_bit(sweep):
    """Every plant of montecarlo.yaml, every kind of distribution, the nominal at -1."""
    kinds = {d.dist for p in sweep.plants for d in p.parameters}
    assert kinds == {"lognormal", "uniform", "uniform_rel"}
    idx = np.array([-1, 0, 5, 3, 199, 12345, 70000])
    for p in sweep.plants:
        nom = {d.name: 1.0 + 0.5 * k for k, d in enumerate(p.parameters)}
        got = sampling.draws(p, nom, sweep.seed, idx)
        for j, i in enumerate(idx):
            ref = nom if i < 0 else sampling.draw(p, nom, sweep.seed, int(i))
            assert {q: got[q][j] for q in nom} == ref, (p.name, i)


def test_draw_is_per_sample_and_parameter(sweep):
    plant = sweep.plant("damaren2000")
    nominal = {"J1": 1.0, "J2": 1.0, "J3": 1.0, "k1": 1.0, "k2": 1.0, "zeta": 0.0}
    a = [sampling.draw(plant, nominal, 5, i) for i in range(4)]
    b = [sampling.draw(plant, nominal, 5, i) for i in (3, 2, 1, 0)][::-1]
    assert a == b  # order of evaluation does not matter
    assert a[0] != a[1]  # samples differ
    assert sampling.draw(plant, nominal, 6, 0) != a[0]  # the seed matters
    # dropping a distributed parameter leaves the other parameters' draws unchanged
    fewer = replace(plant, parameters=tuple(d for d in plant.parameters if d.name != "J2"))
    c = sampling.draw(fewer, nominal, 5, 0)
    assert c["J2"] == 1.0 and all(c[k] == a[0][k] for k in ("J1", "J3", "k1", "k2", "zeta"))


def test_draw_distributions(sweep):
    """Lognormal spread and uniform range as specified (2000 draws, loose statistics)."""
    plant = sweep.plant("damaren2000")
    nominal = {"J1": 2.0, "J2": 1.0, "J3": 1.0, "k1": 1.0, "k2": 1.0, "zeta": 0.0}
    xs = sampling.draws(plant, nominal, 1, np.arange(2000))
    logJ1 = np.log(xs["J1"] / 2.0)
    sigma = {d.name: d for d in plant.parameters}["J1"].sigma
    np.testing.assert_allclose(np.std(logJ1), sigma, rtol=0.08)
    np.testing.assert_allclose(np.mean(logJ1), 0.0, atol=4 * sigma / np.sqrt(2000))
    z = xs["zeta"]
    d = {d.name: d for d in plant.parameters}["zeta"]
    assert d.lo <= z.min() and z.max() <= d.hi and z.max() - z.min() > 0.9 * (d.hi - d.lo)


def test_bad_spawn_keys_rejected():
    with pytest.raises(ValueError, match="32-bit"):
        sampling.seed_states(1, np.array([[2**32, 0, 0]], dtype=np.uint64))
