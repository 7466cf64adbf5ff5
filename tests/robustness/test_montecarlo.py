"""The sweep: seed per sample, identical for any number of shards, strict merging."""
import json

import numpy as np
import pytest

from replicate.runtime.result import ComputeError
from replicate.robustness import params, power
from replicate.robustness.results import montecarlo as mc


@pytest.fixture(scope="module")
def sweep(root, all_controllers):
    return params.with_options(params.load(root / "data" / "robustness"),
                               {"n_samples": 7, "seed": 11, "controllers": all_controllers})


def _merged(sweep, tree, K):
    shards = [mc.run_shard(sweep, tree / "data", k, K, tree / "results") for k in range(K)]
    # through JSON, as the shard files are
    return mc.merge(sweep, [json.loads(json.dumps(s)) for s in shards[::-1]])


def _same(a, b):
    np.testing.assert_array_equal(a["samples"], b["samples"])
    for key in ("plants", "controllers"):
        assert a[key].keys() == b[key].keys()
        for name in a[key]:
            for q in a[key][name]:
                np.testing.assert_array_equal(a[key][name][q], b[key][name][q], err_msg=f"{name}.{q}")


def test_identical_for_any_number_of_shards(sweep, tree):
    ref = _merged(sweep, tree, 1)
    for K in (2, 3, sweep.n_samples + 3):  # more shards than samples: some shards empty
        _same(_merged(sweep, tree, K), ref)  # bit-identical columns, not merely close
    v1, _ = mc.summarize(sweep, ref, 0.005)
    v3, _ = mc.summarize(sweep, _merged(sweep, tree, 3), 0.005)
    assert v1.values == v3.values


def test_identical_for_any_stack_size(sweep, tree):
    """A sample's result does not depend on the samples sharing its stack (CHUNK)."""
    sp = mc.Sweeper(sweep, tree / "data", tree / "results")
    idx = np.arange(-1, sweep.n_samples)
    ref = mc.evaluate(sweep, sp, idx)
    for chunk in (1, 3):
        _same(mc.evaluate(sweep, sp, idx, chunk=chunk), ref)


def test_shards_partition_the_samples(sweep):
    K = 4
    parts = [mc.shard_samples(sweep, k, K) for k in range(K)]
    flat = sorted(int(x) for p in parts for x in p)
    assert flat == list(range(-1, sweep.n_samples))
    assert parts[0][0] == -1  # the nominal plant is shard 0's
    with pytest.raises(Exception, match="need 0 <= k < K"):
        mc.shard_samples(sweep, 4, 4)


def test_merge_rejects_incomplete_duplicate_and_foreign(sweep, tree):
    shards = [mc.run_shard(sweep, tree / "data", k, 2, tree / "results") for k in range(2)]
    with pytest.raises(ComputeError, match="shards cover"):
        mc.merge(sweep, shards[:1])
    with pytest.raises(ComputeError, match="appears in two shards"):
        mc.merge(sweep, [shards[0], shards[0], shards[1]])
    other = params.with_options(sweep, {"seed": 12})
    with pytest.raises(ComputeError, match="another sweep"):
        mc.merge(other, shards)
    broken = dict(shards[1], controllers={})
    with pytest.raises(ComputeError, match="controllers or plants differ"):
        mc.merge(sweep, [shards[0], broken])


def test_wilson_interval():
    # textbook values: 0/10 -> [0, 0.2775]; 5/10 -> [0.2366, 0.7634]
    np.testing.assert_allclose(mc.wilson(0, 10), (0.0, 0.27754), atol=1e-4)
    np.testing.assert_allclose(mc.wilson(5, 10), (0.23659, 0.76341), atol=1e-4)


def test_compute_merges_shard_files(sweep, tree, tmp_path, monkeypatch, all_controllers):
    opts = {"n_samples": 7, "seed": 11, "controllers": all_controllers}
    files = []
    for k in range(3):
        f = tmp_path / f"{k}_of_3.json"
        mc.write_shard(f, mc.run_shard(sweep, tree / "data", k, 3, tree / "results"),
                       {"host": "h", "slurm_job_id": str(40 + k)})
        files.append(str(f))
    monkeypatch.setenv(mc.SHARDS_ENV, " ".join(files))
    merged = mc.compute(opts, tree / "data" / "robustness")
    monkeypatch.delenv(mc.SHARDS_ENV)
    local = mc.compute(opts, tree / "data" / "robustness")
    assert merged.values == local.values
    assert merged.provenance["slurm_job_ids"] == ["40", "41", "42"]
    (s_m,), (s_l,) = merged.series, local.series
    assert s_m.channels.keys() == s_l.channels.keys()
    for topic in s_l.channels:
        for key, arr in s_l.channels[topic].items():
            np.testing.assert_array_equal(s_m.channels[topic][key], arr)
    v = local.values
    assert v["controllers"] == [c.name for c in sweep.swept] == all_controllers
    plant = {c.name: c.plant for c in sweep.controllers}
    assert set(s_l.channels) == {f"/{p}" for p in plant.values()}  # a topic per plant
    for c in v["controllers"]:
        ch = s_l.channels[f"/{plant[c]}"]
        assert v[f"{c}_n"] == 7 and 0 <= v[f"{c}_p_stable_lo"] <= v[f"{c}_p_stable"] <= v[f"{c}_p_stable_hi"] <= 1
        # the criterion's one-sided 99.5 % exact bounds (power.yaml): wider than the 95 % Wilson interval
        crit = power.load(tree / "data" / "robustness")
        assert v[f"{c}_p_stable_lower"] == power.lower(v[f"{c}_n_stable"], 7, crit.alpha) <= v[f"{c}_p_stable_lo"]
        assert v[f"{c}_p_stable_upper"] == power.upper(v[f"{c}_n_stable"], 7, crit.alpha) >= v[f"{c}_p_stable_hi"]
        assert v[f"{c}_alpha_min"] <= v[f"{c}_alpha_median"] <= v[f"{c}_alpha_max"]
        stable = ch[f"{c}_stable"] == 1
        assert v[f"{c}_n_stable"] == int(stable.sum()) and np.array_equal(stable, ch[f"{c}_alpha"] < 0)
        assert np.all(np.isnan(ch[f"{c}_cost"][~stable]))
        assert np.all(np.isfinite(ch[f"{c}_cost"][stable]))
    assert v["damaren2000_pd_nominal_stable"] is True


def test_compute_with_a_bad_shard_file_fails_cleanly(tree, tmp_path, monkeypatch, local_controllers):
    bad = tmp_path / "0_of_1.json"
    bad.write_text("{not json")
    monkeypatch.setenv(mc.SHARDS_ENV, str(bad))
    with pytest.raises(ComputeError, match="unreadable"):
        mc.compute({"n_samples": 2, "controllers": local_controllers}, tree / "data" / "robustness")


def test_missing_design_is_a_compute_error_naming_the_file(root, tmp_path):
    sw = params.with_options(params.load(root / "data" / "robustness"),
                             {"n_samples": 2, "controllers": ["forbes2012_hybrid"]})
    with pytest.raises(ComputeError, match=r"forbes2012/margins/systems\.json"):
        mc.run_shard(sw, root / "data", 0, 1, tmp_path)
