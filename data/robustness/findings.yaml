# The root causes of the robustness pseudo-paper's deviations, each stated once (format:
# docs/formats.md "Findings"; loader src/replicate/findings.py). First cut (issue 27).
paper: robustness
findings:
  - id: g1star_not_pr
    finding: "g1* is not positive real at mu = 0.6 on the Forbes 2012 model, so the hybrid theorem does not cover g2 on g1*, and some sampled links destabilize that loop."
    kind: paper inconsistency
    evidence: [forbes2012_hybrid_robust_ideal, forbes2012_hybrid_robust_filtered]
    note: >-
      The same root cause as forbes2012's finding g1star_not_pr (rows g1star_pr,
      g1star_pr_printed there; errata E4), and of the same kind: on the printed inertias mu =
      0.6, [14]'s "mu of about 0.4" and a positive real g1* cannot all hold (issue 30). 237 of
      248 sampled links keep g2 on g1* stable (Clopper-Pearson lower bound 0.91 < 0.95), while
      g2 on g1, where the theorem's premises hold, stays stable for all 248
      (forbes2012_hybrid_robust_filtered, reproduced).
