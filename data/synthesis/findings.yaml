# The root causes of the synthesis pseudo-paper's deviations, each stated once (format:
# docs/formats.md "Findings"; loader src/replicate/findings.py).
paper: synthesis
findings:
  - id: forbes2011_optimum_is_h2
    finding: "Under the Forbes 2011 primary weights of issue 29 (the tip-force family) the unconstrained H2 optimum is itself SPR, so the best SPR design is the H2 optimum and the cold start, which builds a lag bank rather than an LQG controller, ends 0.56 % above it, just outside the 0.5 % goal."
    kind: unstated choice
    evidence: [cold_within_goal]
    note: >-
      The same root cause as forbes2011's finding weights_unprinted (row h2_not_spr there): the
      goal was set (issue 15) under weights whose H2 optimum was not SPR, where the best SPR
      design sat on the SPR constraint. The warm start, from the NLP designs, reaches the best
      (warm_le_best_nlp); the SDP certificates and the cross-check hold (certified,
      crosscheck_passed).
