# Criteria fixed first (issue 27, item 7; format and rule: src/replicate/criteria.py,
# docs/formats.md "Criteria fixed first"). validate holds each record to git log.
criteria:
  - id: robustness_rows
    where: data/robustness/published.yaml
    decides: the P(stable) thresholds of the robustness rows (Wilson lower bound >= 0.95; at least 1 % unstable)
    committed_before:
      criterion: "8523f1e"
      governs: [src/replicate/robustness, data/robustness/montecarlo.yaml]
    process_deviation: >-
      Not fixed first, as the file's header says: the Monte Carlo code and its sweep were
      committed in cd2b5c0 (2026-12-14 17:18) and a development run (N = 300) was looked at
      before the criterion was committed in 8523f1e (2026-12-15 05:04).
