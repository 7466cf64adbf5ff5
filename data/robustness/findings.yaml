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
  - id: forbes2011_h2_spr_under_primary
    finding: "Under the Forbes 2011 primary weights (the pair that fits Table 2, which needs a tip-force channel) the unconstrained H2 optimum is SPR, so it stays stable over the sampled single-link plants and the paper's 'H2 not robust' half fails."
    kind: unstated choice
    evidence: [forbes2011_h2_not_robust]
    note: >-
      The same root cause as forbes2011's finding weights_unprinted (row h2_not_spr there):
      the weights are not printed, and the calibration's criterion (issue 29) picks the
      tip-force family because no pair on the paper's channels fits the printed Table 2 and
      its trend. Under the paper-channel position-noise family (inadmissible) the H2 optimum is
      not SPR and loses part of the tip-mass/EI map (forbes2011 ws_h2_not_robust_position_noise).

