# Criteria fixed first (issue 27, item 7; format and rule: src/replicate/criteria.py,
# docs/formats.md "Criteria fixed first"). validate holds each record to git log.
criteria:
  - id: robustness_rows
    where: data/robustness/published.yaml
    decides: "the P(stable) thresholds of the robustness rows (robust >= 0.95, not robust <= 0.99), read from the words; the bound, level and N are robustness_power's"
    committed_before:
      criterion: "8523f1e"
      governs: [src/replicate/robustness, data/robustness/montecarlo.yaml]
    process_deviation: >-
      Not fixed first, as the file's header says: the Monte Carlo code and its sweep were
      committed in cd2b5c0 (2026-12-14 17:18) and a development run (N = 300) was looked at
      before the criterion was committed in 8523f1e (2026-12-15 05:04).
  - id: robustness_power
    where: data/robustness/power.yaml criterion
    decides: >-
      how the robustness rows decide and on how many plants: the family (10 rows), one-sided
      tests at family-wise alpha 0.05 with Bonferroni (0.005 each), the exact Clopper-Pearson
      bound, the power (0.8 at P = 0.99 robust, P = 0.95 not robust) and the default N = 248
      that follows (recomputed by replicate.robustness.power)
    committed_before:
      criterion: "0736b32"
      governs: [src/replicate/robustness/power.py, tests/robustness/test_power.py]
