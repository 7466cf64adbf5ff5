"""The sweep: seed per sample, identical for any number of shards, strict merging."""
import json
from dataclasses import replace

import numpy as np
import pytest

from replicate.core.result import ComputeError
from replicate.robustness.results import montecarlo as mc
from replicate.robustness import params


@pytest.fixture(scope="module")
def sweep(root, local_controllers):
    return params.with_options(params.load(root / "data" / "robustness"),
                               {"n_samples": 7, "seed": 11, "controllers": local_controllers})


def _merged(sweep, root, K):
    shards = [mc.run_shard(sweep, root / "data", k, K) for k in range(K)]
    # through JSON, as the shard files are
    return mc.merge(sweep, [json.loads(json.dumps(s)) for s in shards[::-1]])


def test_identical_for_any_number_of_shards(sweep, root):
    ref = _merged(sweep, root, 1)
    for K in (2, 3, len(mc.items(sweep)) + 2):  # more shards than items: some shards empty
        assert _merged(sweep, root, K) == ref  # bit-identical rows, not merely close
    v1, _, s1 = mc.summarize(sweep, ref)
    v3, _, s3 = mc.summarize(sweep, _merged(sweep, root, 3))
    assert v1 == v3


def test_shards_partition_the_items(sweep):
    K = 4
    parts = [mc.shard_items(sweep, k, K) for k in range(K)]
    flat = sorted(x for p in parts for x in p)
    assert flat == sorted(mc.items(sweep)) and len(flat) == len(set(flat))
    with pytest.raises(Exception, match="need 0 <= k < K"):
        mc.shard_items(sweep, 4, 4)


def test_draw_is_per_sample_and_parameter(sweep):
    plant = sweep.plant("damaren2000")
    nominal = {"J1": 1.0, "J2": 1.0, "J3": 1.0, "k1": 1.0, "k2": 1.0, "zeta": 0.0}
    a = [mc.draw(plant, nominal, 5, i) for i in range(4)]
    b = [mc.draw(plant, nominal, 5, i) for i in (3, 2, 1, 0)][::-1]
    assert a == b  # order of evaluation does not matter
    assert a[0] != a[1]  # samples differ
    assert mc.draw(plant, nominal, 6, 0) != a[0]  # the seed matters
    # dropping a distributed parameter leaves the other parameters' draws unchanged
    fewer = replace(plant, parameters=tuple(d for d in plant.parameters if d.name != "J2"))
    c = mc.draw(fewer, nominal, 5, 0)
    assert c["J2"] == 1.0 and all(c[k] == a[0][k] for k in ("J1", "J3", "k1", "k2", "zeta"))


def test_draw_distributions(sweep):
    """Lognormal spread and uniform range as specified (2000 draws, loose statistics)."""
    plant = sweep.plant("damaren2000")
    nominal = {"J1": 2.0, "J2": 1.0, "J3": 1.0, "k1": 1.0, "k2": 1.0, "zeta": 0.0}
    xs = [mc.draw(plant, nominal, 1, i) for i in range(2000)]
    logJ1 = np.log([x["J1"] / 2.0 for x in xs])
    sigma = {d.name: d for d in plant.parameters}["J1"].sigma
    np.testing.assert_allclose(np.std(logJ1), sigma, rtol=0.08)
    np.testing.assert_allclose(np.mean(logJ1), 0.0, atol=4 * sigma / np.sqrt(2000))
    z = np.array([x["zeta"] for x in xs])
    d = {d.name: d for d in plant.parameters}["zeta"]
    assert d.lo <= z.min() and z.max() <= d.hi and z.max() - z.min() > 0.9 * (d.hi - d.lo)


def test_merge_rejects_incomplete_duplicate_and_foreign(sweep, root):
    shards = [mc.run_shard(sweep, root / "data", k, 2) for k in range(2)]
    with pytest.raises(ComputeError, match="shards cover"):
        mc.merge(sweep, shards[:1])
    with pytest.raises(ComputeError, match="appears in two shards"):
        mc.merge(sweep, [shards[0], shards[0], shards[1]])
    other = params.with_options(sweep, {"seed": 12})
    with pytest.raises(ComputeError, match="another sweep"):
        mc.merge(other, shards)


def test_wilson_interval():
    # textbook values: 0/10 -> [0, 0.2775]; 5/10 -> [0.2366, 0.7634]
    np.testing.assert_allclose(mc.wilson(0, 10), (0.0, 0.27754), atol=1e-4)
    np.testing.assert_allclose(mc.wilson(5, 10), (0.23659, 0.76341), atol=1e-4)


def test_compute_merges_shard_files(sweep, root, tmp_path, monkeypatch, local_controllers):
    opts = {"n_samples": 7, "seed": 11, "controllers": local_controllers}
    files = []
    for k in range(3):
        f = tmp_path / f"{k}_of_3.json"
        mc.write_shard(f, mc.run_shard(sweep, root / "data", k, 3), {"host": "h", "slurm_job_id": str(40 + k)})
        files.append(str(f))
    monkeypatch.setenv(mc.SHARDS_ENV, " ".join(files))
    merged = mc.compute(opts, root / "data" / "robustness")
    monkeypatch.delenv(mc.SHARDS_ENV)
    local = mc.compute(opts, root / "data" / "robustness")
    assert merged.values == local.values
    assert merged.provenance["slurm_job_ids"] == ["40", "41", "42"]
    (s_m,), (s_l,) = merged.series, local.series
    for topic in s_l.channels:
        for key, arr in s_l.channels[topic].items():
            np.testing.assert_array_equal(s_m.channels[topic][key], arr)
    v = local.values
    assert v["controllers"] == [c.name for c in sweep.controllers]
    for c in v["controllers"]:
        assert v[f"{c}_n"] == 7 and 0 <= v[f"{c}_p_stable_lo"] <= v[f"{c}_p_stable"] <= v[f"{c}_p_stable_hi"] <= 1
        assert v[f"{c}_alpha_min"] <= v[f"{c}_alpha_median"] <= v[f"{c}_alpha_max"]
        stable = s_l.channels[f"/{c}"]["stable"] == 1
        assert v[f"{c}_n_stable"] == int(stable.sum())
        assert np.all(np.isnan(s_l.channels[f"/{c}"]["cost"][~stable]))
    assert v["damaren2000_pd_nominal_stable"] is True


def test_compute_with_a_bad_shard_file_fails_cleanly(root, tmp_path, monkeypatch, local_controllers):
    bad = tmp_path / "0_of_1.json"
    bad.write_text("{not json")
    monkeypatch.setenv(mc.SHARDS_ENV, str(bad))
    with pytest.raises(ComputeError, match="unreadable"):
        mc.compute({"n_samples": 2, "controllers": local_controllers}, root / "data" / "robustness")
