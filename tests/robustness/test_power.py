"""The robustness criterion (data/robustness/power.yaml, replicate.robustness.power): its N
is the power calculation's, its numbers are the computed ones, its family is published.yaml's
rows, and a row just below the threshold is not shown."""
import math

import numpy as np
import pytest
import yaml

from replicate import check
from replicate.params import ParameterError
from replicate.robustness import power
from replicate.robustness.results import montecarlo as mc


@pytest.fixture(scope="module")
def crit(root):
    return power.validate(root / "data" / "robustness")


@pytest.fixture()
def crit_dir(tmp_path, root):
    """power.yaml and published.yaml copied, to edit."""
    import shutil

    d = tmp_path / "robustness"
    d.mkdir()
    for f in ("power.yaml", "published.yaml"):
        shutil.copy(root / "data" / "robustness" / f, d / f)
    return d


def _edit(path, fn):
    doc = yaml.safe_load(path.read_text())
    fn(doc)
    path.write_text(yaml.safe_dump(doc, sort_keys=False))


# --- the stated numbers are the computed ones ----------------------------------------------

def test_stated_n_is_the_power_calculation(crit):
    assert crit.n_samples == power.required_n(crit) == 248
    assert crit.alpha == pytest.approx(0.005) and crit.m == 10
    kr, kn = (int(x[0]) for x in power.critical_counts([248], crit))
    assert (kr, kn) == (crit.robust_min_stable, crit.not_robust_max_stable) == (244, 240)


def test_power_text_numbers_are_computed(root, crit):
    """Every number the criterion's power_calculation text states, recomputed."""
    text = " ".join(yaml.safe_load((root / "data/robustness/power.yaml").read_text())["criterion"]
                    ["power_calculation"].split())
    N = np.arange(1, 5001)
    pr, pn = power.powers(N, crit)
    first = int(np.nonzero(pr >= 0.8)[0][0] + 1)
    dips = [int(n) for n in N[(N > first) & (N < 248) & (pr < 0.8)]]
    assert first == 216 and (dips[0], dips[-1]) == (231, 247) and dips == list(range(231, 248))
    assert int(np.nonzero(pn < 0.8)[0][-1] + 2) == 180  # the not-robust test alone
    assert round(float(pr[247]), 3) == 0.895 and round(float(pn[247]), 3) == 0.932
    assert round(float(min(pr[247:].min(), pn[247:].min())), 2) == 0.85  # checked to 5000
    assert round(power.lower(248, 248, crit.alpha), 4) == 0.9789 == round(0.005 ** (1 / 248), 4)
    # the normal approximation the text compares with: about 260 and 121
    from scipy.stats import norm

    za, zb = norm.isf(crit.alpha), norm.isf(1 - crit.power)

    def normal(p0, p1):
        return ((za * math.sqrt(p0 * (1 - p0)) + zb * math.sqrt(p1 * (1 - p1))) / (p1 - p0)) ** 2

    assert round(normal(0.95, 0.99)) == 260 and round(normal(0.99, 0.95)) == 121
    for s in ("216", "231 to 247", "180", "N = 248", "244", "240", "0.895", "0.932", "0.9789", "0.85",
              "260 and 121"):
        assert s in text, s


def test_power_against_a_brute_force_sum(crit):
    """The bisection's critical counts and powers equal a direct sum of binomial terms."""
    def pmf(k, n, p):
        return math.comb(n, k) * p ** k * (1 - p) ** (n - k)

    for n in (30, 104, 150, 248):
        tail = [sum(pmf(j, n, 0.95) for j in range(k, n + 1)) for k in range(n + 1)]
        kr = next((k for k in range(1, n + 1) if tail[k] <= crit.alpha), n + 1)
        head = [sum(pmf(j, n, 0.99) for j in range(k + 1)) for k in range(n + 1)]
        kn = max((k for k in range(n + 1) if head[k] <= crit.alpha), default=-1)
        got_r, got_n = (int(x[0]) for x in power.critical_counts([n], crit))
        assert (got_r, got_n) == (kr, kn), n
        pr, pn = (float(x[0]) for x in power.powers([n], crit))
        want_r = sum(pmf(j, n, 0.99) for j in range(kr, n + 1)) if kr <= n else 0.0
        want_n = sum(pmf(j, n, 0.95) for j in range(kn + 1)) if kn >= 0 else 0.0
        assert pr == pytest.approx(want_r, abs=1e-12) and pn == pytest.approx(want_n, abs=1e-12), n
    # at N = 103 no count can show P >= 0.95 (0.95^103 > 0.005); at 104 only 104 of 104 can
    assert int(power.critical_counts([103], crit)[0][0]) == 104 and int(power.critical_counts([104], crit)[0][0]) == 104


def test_bounds_are_clopper_pearson(crit):
    from scipy.stats import beta

    a = crit.alpha
    for k, n in ((0, 10), (3, 10), (10, 10), (244, 248), (98, 100), (0, 248), (240, 248)):
        lo = 0.0 if k == 0 else beta.ppf(a, k, n - k + 1)
        hi = 1.0 if k == n else beta.ppf(1 - a, k + 1, n - k)
        assert power.lower(k, n, a) == pytest.approx(lo, abs=1e-12)
        assert power.upper(k, n, a) == pytest.approx(hi, abs=1e-12)
    # all stable: the exact bound is alpha^(1/n); the 95 % Wilson bound is higher (not conservative near 1)
    assert power.lower(100, 100, a) == pytest.approx(a ** 0.01)
    assert power.lower(100, 100, a) < 0.95 < mc.wilson(100, 100)[0]
    with pytest.raises(ValueError):
        power.lower(5, 4, a)


# --- the decision at the threshold ---------------------------------------------------------

def _row(root, rid):
    return next(e for e in check.load_published(root / "data/robustness/published.yaml") if e["id"] == rid)


@pytest.mark.parametrize("rid, kind", [("forbes2011_ritz_n5_robust", "robust"),
                                       ("forbes2011_h2_not_robust", "not_robust")])
def test_row_decides_at_the_critical_count(root, crit, rid, kind):
    """A probe on each side of the critical count: the published row (through check.py) and
    power.shown agree, and the side just past the threshold is not reproduced."""
    e = _row(root, rid)
    N = crit.n_samples
    if kind == "robust":
        yes, no = crit.robust_min_stable, crit.robust_min_stable - 1
        bound = power.lower
    else:
        yes, no = crit.not_robust_max_stable, crit.not_robust_max_stable + 1
        bound = power.upper
    b_yes, b_no = bound(yes, N, crit.alpha), bound(no, N, crit.alpha)
    assert power.shown(kind, yes, N, crit) and not power.shown(kind, no, N, crit)
    assert check.check_entry(e, b_yes)["status"] == "reproduced"
    assert check.check_entry(e, b_no)["status"] != "reproduced"
    if kind == "robust":  # just: the critical count's bound is within 1e-3 above the threshold
        assert 0.95 <= b_yes < 0.951 and b_no < 0.95
    else:
        assert b_yes <= 0.99 < b_no


def test_design_spread_row_takes_the_worst_member(root, crit):
    """The third-order row reads the design spread's minimum of p_stable_lower: one member
    below the threshold brings it down."""
    e = _row(root, "forbes2011_third_order_robust")
    assert e["index"] == ["p_stable_lower", 0]
    N, a = crit.n_samples, crit.alpha
    members = [{k: 1.0 for k in mc.SPREAD_STATISTICS} for _ in range(3)]
    for m, k in zip(members, (248, 246, 243)):
        m["p_stable_lower"] = power.lower(k, N, a)
    spread = mc.design_spread(members)
    assert spread["p_stable_lower"][0] == power.lower(243, N, a) < 0.95
    assert check.check_entry(e, spread["p_stable_lower"][0])["status"] != "reproduced"
    spread = mc.design_spread(members[:2])
    assert check.check_entry(e, spread["p_stable_lower"][0])["status"] == "reproduced"


# --- a criterion the computation or published.yaml contradicts is refused -------------------

@pytest.mark.parametrize("edit, match", [
    (lambda d: d["criterion"].update(n_samples=247), r"'criterion.n_samples' is 247, but the power calculation gives N = 248"),
    (lambda d: d["criterion"].update(n_samples=260), r"gives N = 248"),
    (lambda d: d["criterion"].update(power=0.9), r"'criterion.n_samples' is 248, but the power calculation gives"),
    (lambda d: d["criterion"]["critical"].update(robust_min_stable=245), r"'criterion.critical'"),
    (lambda d: d["criterion"].update(m=9), r"'criterion.m' is 9, but the family lists 10"),
    (lambda d: d["criterion"]["family"]["robust"].pop(), r"'criterion.m' is 10, but the family lists 9"),
    (lambda d: d["criterion"]["family"]["robust"].append("forbes2011_ritz_n5_robust"), r"listed twice"),
    (lambda d: (d["criterion"]["family"]["robust"].pop(0), d["criterion"]["family"]["robust"].append("nosuch")),
     r"no row 'nosuch' in published.yaml"),
    (lambda d: d["criterion"].update(correction="holm"), r"'criterion.correction' must be 'bonferroni'"),
    (lambda d: d["criterion"].update(familywise_alpha=1.5), r"'familywise_alpha' must be a number in \(0, 1\)"),
    (lambda d: d["criterion"]["robust"].update(alternative=0.9), r"must exceed its threshold"),
    (lambda d: d["criterion"].pop("why"), r"missing required key 'criterion.why'"),
    (lambda d: d["criterion"].update(horizon=100), r"'criterion.horizon' \(100\) must be at least n_samples"),
])
def test_bad_criterion_is_one_line_error(crit_dir, edit, match):
    _edit(crit_dir / "power.yaml", edit)
    with pytest.raises(ParameterError, match=match) as exc:
        power.validate(crit_dir)
    assert "\n" not in str(exc.value) and "power.yaml" in str(exc.value)


def _published_edit(rid, **kw):
    def fn(d):
        e = next(e for e in d["entries"] if e["id"] == rid)
        e.update(kw)
    return fn


@pytest.mark.parametrize("edit, match", [
    (_published_edit("forbes2011_ritz_n5_robust", key="forbes2011_ritz_n5_p_stable_lo"),
     r"row 'forbes2011_ritz_n5_robust' .* must compare <controller>_p_stable_lower"),
    (_published_edit("forbes2011_h2_not_robust", key="forbes2011_h2_optimal_p_stable"),
     r"must compare <controller>_p_stable_upper"),
    (_published_edit("forbes2011_h2_not_robust", compare="ge"), r"with compare: le"),
    (_published_edit("forbes2012_hybrid_robust_filtered", value=0.9), r"has value 0.9, but the threshold"),
    (_published_edit("damaren2000_pd_nominal_stable", key="damaren2000_pd_p_stable_lower", compare="ge", value=0.95),
     r"row 'damaren2000_pd_nominal_stable' decides on P\(stable\) .* not in the family"),
])
def test_published_rows_must_follow_the_criterion(crit_dir, edit, match):
    _edit(crit_dir / "published.yaml", edit)
    with pytest.raises(ParameterError, match=match) as exc:
        power.validate(crit_dir)
    assert "\n" not in str(exc.value)


def test_criterion_is_recorded_fixed_first(root):
    """criteria.yaml records power.yaml; in a git checkout, replicate.criteria holds it to git
    (the commit adds power.yaml, and no commit up to it touches what it governs)."""
    from replicate import criteria

    rec = {c["id"]: c for c in criteria.load(root / "data/robustness/criteria.yaml")}["robustness_power"]
    assert rec["where"].split()[0] == "data/robustness/power.yaml" and "process_deviation" not in rec
    assert set(rec["committed_before"]["governs"]) >= {"src/replicate/robustness/power.py",
                                                       "tests/robustness/test_power.py"}
    if not criteria.git_available(root):
        pytest.skip("not a git checkout with history")
    ok, earlier = criteria.fixed_first(root, rec["committed_before"]["criterion"], rec["committed_before"]["governs"])
    assert ok, earlier
