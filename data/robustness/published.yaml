# The robustness sweep reproduces no printed number; what it can check against the papers
# is their stability claims for the nominal (unperturbed) plant, and their robustness
# claims over the sampled plants (data/robustness/claims.yaml).
#
# Criterion of the robustness rows: data/robustness/power.yaml (issue 27, item 8), committed
# (0736b32) before the code that reads it and before any run at its N (criteria.yaml record
# robustness_power). Each of the 10 rows below that decides on P(stable) is a one-sided exact
# binomial test, family-wise alpha 0.05 over the 10 (Bonferroni, 0.005 each):
#   "stays stable over the sampled plants": the one-sided Clopper-Pearson lower bound
#     <c>_p_stable_lower (confidence 0.995) is at least 0.95 (at the default N = 248: at least
#     244 of the 248 plants stable); for a design with a near-optimal set, every member's;
#   "is not robust": the one-sided Clopper-Pearson upper bound <c>_p_stable_upper (confidence
#     0.995) is at most 0.99 (at N = 248: at most 240 stable, at least 8 unstable).
# N = 248 is the criterion's power calculation (power 0.8 at P = 0.99 for the robust test and
# at P = 0.95 for the not-robust one), recomputed and checked by validate
# (replicate.robustness.power). The thresholds 0.95 and 0.99 are the reading of words of the
# earlier criterion (robustness_rows), written after a development run (N = 300) had been seen:
# a process deviation recorded in criteria.yaml. Before power.yaml, the rows used the two-sided
# 95 % Wilson lower bound per row at N = 100 and the point estimate p_stable <= 0.99 for "not
# robust" (no interval: the "H2 does not" half rested on 2 unstable plants of 100).
# The distributions are those of montecarlo.yaml (each with its reason); the rows test the
# controllers the papers' results designed (their systems.json).
# Tolerance rule (issue 27, item 9; docs/formats.md "Tolerances"). Every row names its rule in
# `tolerance_rule`, and its `tolerance` is the one that rule gives (src/replicate/tolerance.py,
# checked when this file is loaded and by tests/test_tolerances.py on every row):
#   half-unit      a printed number tolerates half a unit of its last printed digit (`digits`,
#                  or `printed` when it is a bare number); with compare le/ge, a printed bound
#   approximately  the paper says "approximately": 5 % (rel 0.05)
#   truncated      a value the paper truncated: one-sided (ge; le if negative), tolerance 0
#   exact          a yes/no statement, a count, an index, an infinite (null) value: 0
#   echo           a design input echoed from the project's own files: rel 1e-9 (round-off)
# Any other tolerance is {reason: ...} naming one of the reasons of docs/formats.md, with its
# fields: read from a figure (figure, resolution), calibrated fit residual (criterion,
# residual), order of magnitude (why; rel 0.5), reading of words (words, threshold).
# Free text in `reason` alone is not a reason.
paper: robustness
entries:
  - id: damaren2000_pd_nominal_stable
    result: montecarlo
    key: damaren2000_pd_nominal_stable
    quantity: "PD law at mu = 0.96 < mu* stabilizes the nominal apparatus (continuous time)"
    value: true
    printed: "stable (mu < mu* = 0.973)"
    unit: ""
    source: "Damaren 2000, Sec. 3 (G(s) passive iff mu < mu*, eq. 21) and Sec. 5 / Fig. 4 (PD at mu = 0.96)"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no claim: the computed closed-loop poles all lie in the open left half plane. Kind prediction: the passivity theorem predicts it, the poles are computed independently (robustness adapter); it re-tests the nominal stability claim of Damaren 2000, not a robustness claim"
  - id: damaren2000_adaptive_nominal_stable
    result: montecarlo
    key: damaren2000_adaptive_nominal_stable
    quantity: "adaptive law (41), linearized at a_hat = M_t, mu = 0.96, stabilizes the nominal apparatus"
    value: true
    printed: "stable for mu < mu_cr"
    unit: ""
    source: "Damaren 2000, Sec. 4 (passivity argument of Fig. 2) and Sec. 5 (Fig. 4, Table 2)"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no claim: the computed closed-loop poles all lie in the open left half plane (as the PD row: a re-test of Damaren 2000's nominal claim)"
  - id: forbes2012_h2_nominal_unstable_filtered
    result: montecarlo
    key: forbes2012_h2_nominal_stable
    quantity: "H2 controller g2* on the plant with the derivative filter, g1: closed loop stable?"
    value: false
    printed: "the closed-loop is unstable"
    unit: ""
    source: "Forbes 2012, Sec. V-E (g2* controlling g1)"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no claim about the closed-loop poles of the nominal model; the same claim as forbes2012 h2_g1_unstable (claim hybrid_stabilizes_g1), recomputed through the robustness adapter"
  - id: forbes2012_hybrid_nominal_stable_filtered
    result: montecarlo
    key: forbes2012_hybrid_nominal_stable
    quantity: "hybrid controller g2 on g1: closed loop stable?"
    value: true
    printed: "the closed-loop system is stable (as we would expect)"
    unit: ""
    source: "Forbes 2012, Sec. V-E (g2 controlling g1) and the hybrid theorem of Sec. III"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a yes/no claim about the closed-loop poles of the nominal model; the same claim as forbes2012 hyb_g1_stable (claim hybrid_stabilizes_g1), recomputed through the robustness adapter"
  - id: forbes2011_third_order_robust
    result: montecarlo
    key: forbes2011_third_order_design_spread
    index: [p_stable_lower, 0]
    quantity: "third-order SPR controller (Sec. 5.1), worst member of its near-optimal set: one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled single-link plants"
    value: 0.95
    printed: "robust to modeling errors associated with, for example, the flexible manipulator mass distribution"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 5.1.1 (SPR controllers and the passivity theorem)"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it); on the worst member of the near-optimal set (data/forbes2011/parameters.yaml design_spread.claim_design: worst)"
  - id: forbes2011_ritz_n5_robust
    result: montecarlo
    key: forbes2011_ritz_n5_p_stable_lower
    quantity: "fifth-order Ritz SPR controller (Table 2): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled single-link plants"
    value: 0.95
    printed: "robust to modeling errors associated with, for example, the flexible manipulator mass distribution"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 5.2"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it)"
  - id: forbes2011_full_order_robust
    result: montecarlo
    key: forbes2011_full_order_design_spread
    index: [p_stable_lower, 0]
    quantity: "full-order SPR controller (Sec. 5.3), worst member of its near-optimal set: one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled single-link plants"
    value: 0.95
    printed: "robust to modeling errors associated with, for example, the flexible manipulator mass distribution"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 5.3"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it); on the worst member of the near-optimal set (data/forbes2011/parameters.yaml design_spread.claim_design: worst)"
  - id: forbes2011_h2_not_robust
    result: montecarlo
    key: forbes2011_h2_optimal_p_stable_upper
    quantity: "unconstrained H2 (LQG) controller: one-sided 99.5% Clopper-Pearson upper bound of P(stable) over the sampled single-link plants"
    value: 0.99
    printed: "a traditional H2 controller that is not SPR, and hence not robust to mass and stiffness perturbations"
    unit: ""
    source: "Forbes 2011, Sec. 4"
    kind: prediction
    compare: le
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "not robust", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'not robust' = the one-sided Clopper-Pearson upper bound at 1 - 0.05/10 is <= 0.99, at least 1 % of the plants unstable with 99.5 % confidence (the threshold is the value, read from the words; no tolerance beyond it)"
    deviation: "Under the Forbes 2011 primary weights the H2 optimum is SPR (forbes2011 h2_not_spr) and every sampled plant stays stable with it: the upper bound is 1."
    finding: forbes2011_h2_spr_under_primary
  - id: forbes2011_twolink_decoupled_robust
    result: montecarlo
    key: forbes2011_twolink_decoupled_p_stable_lower
    quantity: "two-link decoupled SPR controllers (Sec. 6.1): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled arms (linearized)"
    value: 0.95
    printed: "the robust stability of nonlinear flexible robotic manipulators is assured via the passivity theorem when the controllers employed are SPR"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 6"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it); on the arm linearized about theta_b (the nonlinear arm is not sampled)"
  - id: forbes2011_twolink_ritz_n5_robust
    result: montecarlo
    key: forbes2011_twolink_ritz_n5_p_stable_lower
    quantity: "two-link fifth-order Ritz SPR controller (Table 4): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled arms (linearized)"
    value: 0.95
    printed: "the robust stability of nonlinear flexible robotic manipulators is assured via the passivity theorem when the controllers employed are SPR"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 6.2"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it); on the arm linearized about theta_b (the nonlinear arm is not sampled)"
  - id: forbes2011_twolink_full_order_robust
    result: montecarlo
    key: forbes2011_twolink_full_order_p_stable_lower
    quantity: "two-link full-order SPR controller (Sec. 6.3): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled arms (linearized)"
    value: 0.95
    printed: "the robust stability of nonlinear flexible robotic manipulators is assured via the passivity theorem when the controllers employed are SPR"
    unit: ""
    source: "Forbes 2011, Secs. 1 and 6.3"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it); on the arm linearized about theta_b (the nonlinear arm is not sampled)"
  - id: forbes2012_hybrid_robust_filtered
    result: montecarlo
    key: forbes2012_hybrid_p_stable_lower
    quantity: "hybrid controller g2 on g1 (derivative filter): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled links"
    value: 0.95
    printed: "the closed-loop system is stable (as we would expect)"
    unit: ""
    source: "Forbes 2012, Sec. III (hybrid passivity/finite-gain theorem) and Sec. V-E"
    kind: prediction
    distinct: "every sampled plant stable gives the same bound, a function of N alone: each row is another controller"
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it)"
  - id: forbes2012_h2_not_robust_filtered
    result: montecarlo
    key: forbes2012_h2_p_stable_upper
    quantity: "H2 controller g2* on g1 (derivative filter): one-sided 99.5% Clopper-Pearson upper bound of P(stable) over the sampled links"
    value: 0.99
    printed: "when the H2 controller g2*(s) is used to control g1(s), the closed-loop is unstable"
    unit: ""
    source: "Forbes 2012, Sec. V-E"
    kind: prediction
    compare: le
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "not robust", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'not robust' = the one-sided Clopper-Pearson upper bound at 1 - 0.05/10 is <= 0.99, at least 1 % of the plants unstable with 99.5 % confidence (the threshold is the value, read from the words; no tolerance beyond it)"
  - id: forbes2012_hybrid_robust_ideal
    result: montecarlo
    key: forbes2012_hybrid_ideal_p_stable_lower
    quantity: "hybrid controller g2 on g1* (ideal rate): one-sided 99.5% Clopper-Pearson lower bound of P(stable) over the sampled links"
    value: 0.95
    printed: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust"
    unit: ""
    source: "Forbes 2012, Sec. V-C (premise: g1* positive real, Sec. V-B)"
    kind: prediction
    finding: g1star_not_pr
    compare: ge
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: {reason: reading of words, words: "stays stable over the sampled plants", threshold: {abs: 0}}
    reason: "data/robustness/power.yaml (fixed first): 'stays stable' = the one-sided Clopper-Pearson lower bound at 1 - 0.05/10 is >= 0.95 (the threshold is the value, read from the words; no tolerance beyond it)"
    deviation: >-
      The premise fails on the model: g1* is not positive real at mu = 0.6 (forbes2012 claim
      g1star_positive_real, errata E4), so the hybrid theorem does not cover the loop g2 / g1*
      and some sampled links destabilize it; g2 on g1, where the theorem applies, stays stable
      (forbes2012_hybrid_robust_filtered).
