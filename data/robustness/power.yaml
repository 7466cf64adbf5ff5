# The decision rule and sample size of the robustness rows (issue 27, item 8), written and
# committed before any run at the N it gives. Loaded and checked by
# src/replicate/robustness/power.py, which recomputes N from the numbers below (exact binomial)
# and refuses this file when the stated N, the critical counts or the family disagree with the
# computation or with data/robustness/published.yaml.
#
# What was known when this was written: the default sweep's results at N = 100 (on main), and,
# by the header of published.yaml, a development run at N = 300. The thresholds p0 = 0.95 and
# p1 = 0.99 are the reading of words of that header (criterion robustness_rows, committed after
# the development run: a process deviation recorded in criteria.yaml); they are kept, not
# re-read. What this file fixes first is everything else: which rows form the family, the
# family-wise level and its correction, one-sided tests, the exact (Clopper-Pearson) bound,
# the alternatives and power, and N. None of these numbers was chosen from a result.
criterion:
  statement: >-
    Each robustness row is a one-sided exact binomial test on the N sampled plants of one
    controller (k of them stable; for a design with a near-optimal set, each member).
    "Stays stable over the sampled plants" (robust rows) is shown iff the one-sided
    Clopper-Pearson lower bound of P(stable) at confidence 1 - alpha/m is at least p0 = 0.95
    (H0: P < p0 rejected); for a design with a near-optimal set, iff that holds for every
    member (an intersection-union test: the claim is about every near-optimal design, so the
    members need no further correction). "Is not robust" (not-robust rows) is shown iff the
    one-sided Clopper-Pearson upper bound at confidence 1 - alpha/m is at most p1 = 0.99
    (H0: P >= p1 rejected). Family: the m rows listed in `family`, one per controller the
    papers' robustness claims are about; family-wise error alpha = 0.05, Bonferroni: each
    test at alpha/m = 0.005. A row not shown is a deviation of its claim (a finding), with its
    bound in the report.
  why: >-
    One-sided: every claim has a direction (robust: P high; not robust: P below near-certainty),
    and a two-sided interval would spend half of alpha on the direction no claim states.
    Family-wise 0.05 over the controllers: the robustness claims are read together (the claims
    of claims.yaml combine several rows), so the chance that any one row is shown wrongly is
    what must be small. Bonferroni rather than Holm: the decision stays per row (check.py
    compares one value with one threshold), and Holm's first step is Bonferroni's level, so N
    computed at alpha/m serves either. Clopper-Pearson rather than Wilson: near P = 1, where
    every robust row lives, the Wilson bound is not conservative (its coverage falls below
    the nominal level), the exact bound is; the summary keeps the 95 % Wilson interval as the
    description of the data. Alternatives: a robust design is to be shown robust with power
    0.8 when it truly loses 1 plant in 100 (p = 0.99; the passivity and hybrid theorems promise
    p = 1 when their premise holds, which gives more power); a non-robust design is to be
    shown not robust with power 0.8 when it truly loses 5 in 100 (p = 0.95): the same gap,
    0.04, between the same two thresholds, mirrored. A design losing fewer than 5 % of the
    plants may fail to be shown non-robust; that is the effect size this N can resolve.
  power_calculation: >-
    For N = 1, 2, ...: the robust test's critical count is the smallest k with
    P(X >= k | N, p0) <= alpha/m (then the Clopper-Pearson lower bound of k/N is >= p0), and
    its power is P(X >= k | N, 0.99); the not-robust test's critical count is the largest k
    with P(X <= k | N, p1) <= alpha/m, and its power is P(X <= k | N, 0.95); X ~ Binomial(N, p),
    computed exactly (scipy.special.bdtr/bdtrc). The exact power is a sawtooth in N, so N is
    the smallest N at which both powers are >= 0.8 at N and at every larger N up to the
    horizon, 2000 (checked to 5000 when this was written: from N = 248 on the
    lowest power is 0.85). Result: the robust test needs N >= 248
    (its first N with power >= 0.8 is 216, but it dips below 0.8 again from 231 to 247),
    the not-robust test N >= 180; N = 248. At N = 248 a robust row is shown iff at least 244
    plants are stable (at most 4 unstable), power 0.895 at p = 0.99; a not-robust row iff at
    most 240 are stable (at least 8 unstable), power 0.932 at p = 0.95; a design with every
    plant stable has lower bound 0.005^(1/248) = 0.9789. The normal approximation gives about
    260 and 121: it is poor near p = 1 (it puts the not-robust test's N at two thirds of the
    exact one).
  family:
    robust:
      - forbes2011_third_order_robust
      - forbes2011_ritz_n5_robust
      - forbes2011_full_order_robust
      - forbes2011_twolink_decoupled_robust
      - forbes2011_twolink_ritz_n5_robust
      - forbes2011_twolink_full_order_robust
      - forbes2012_hybrid_robust_filtered
      - forbes2012_hybrid_robust_ideal
    not_robust:
      - forbes2011_h2_not_robust
      - forbes2012_h2_not_robust_filtered
  m: 10
  familywise_alpha: 0.05
  correction: bonferroni
  sided: one
  bound: clopper-pearson
  robust: {threshold: 0.95, alternative: 0.99}
  not_robust: {threshold: 0.99, alternative: 0.95}
  power: 0.8
  horizon: 2000
  n_samples: 248
  critical: {robust_min_stable: 244, not_robust_max_stable: 240}
