# The robustness claims of the papers, tested over the sampled plants of montecarlo.yaml
# (format: src/replicate/claims.py). Each row is decided by the criterion of power.yaml (fixed
# first, criteria.yaml robustness_power): one-sided exact tests at family-wise alpha 0.05 over
# the 10 rows (Bonferroni); stays stable: the 99.5 % Clopper-Pearson lower bound of P(stable)
# >= 0.95; not robust: the 99.5 % upper bound <= 0.99; N = 248 from its power calculation.
# The verdict is computed from the rows' statuses; the one recorded here is what
# tests/robustness/test_published.py compares it with.
paper: robustness
claims:
  - id: spr_robust_h2_not
    claim: "the SPR designs stay stable over the sampled plants; H2 does not (the performance index we have
      chosen yields a traditional H2 controller that is not SPR, and hence not robust to mass and stiffness
      perturbations)"
    source: "Forbes 2011, Secs. 1, 4 and 5 (single link), Sec. 6 (two link)"
    evidence: [forbes2011_third_order_robust, forbes2011_ritz_n5_robust, forbes2011_full_order_robust,
               forbes2011_h2_not_robust, forbes2011_twolink_decoupled_robust, forbes2011_twolink_ritz_n5_robust,
               forbes2011_twolink_full_order_robust]
    note: >-
      Tested on the designs the Forbes 2011 results report (their systems.json) over link mass,
      stiffness, hub inertia and tip mass (single link) and link mass, stiffness and both
      payloads (two link, linearized about theta_b) drawn as in montecarlo.yaml; the two-link
      rows test the linearized arm, not the nonlinear one the passivity theorem covers. The
      "H2 does not" half is a one-sided test that at least 1 % of the plants are unstable
      (power.yaml): power at least 0.8 against a design that loses 5 % of the plants, less
      against one that loses fewer. Under the Forbes 2011 primary weights of issue 29 (the tip-force
      family) the H2 optimum is itself SPR and stays stable over every sampled plant, so the "H2 does
      not" half fails; the SPR half holds.
    verdict: not reproduced
    because: [forbes2011_h2_spr_under_primary]
  - id: hybrid_robust_h2_not_g1
    claim: "when the H2 controller g2*(s) is used to control g1(s), the closed-loop is unstable ... When g2(s)
      is used to control g1(s) the closed-loop system is stable (as we would expect)"
    source: "Forbes 2012, Sec. V-E and the hybrid theorem of Sec. III"
    evidence: [forbes2012_hybrid_robust_filtered, forbes2012_h2_not_robust_filtered]
    note: >-
      Over the sampled links and derivative filters, not only the nominal model (forbes2012
      claim hybrid_stabilizes_g1): the hybrid loop stays stable, the H2 loop is unstable for
      (nearly) every sample.
    verdict: reproduced
  - id: hybrid_robust_g1star
    claim: "When the hybrid controller g2(jw) is used to control g1*(jw), the system is significantly more robust"
    source: "Forbes 2012, Sec. V-C"
    evidence: [forbes2012_hybrid_robust_ideal]
    note: >-
      Not over the sampled links: some destabilize g2 on g1*, whose positive realness (the premise)
      fails on the model at mu = 0.6, the deviation forbes2012's own claims record.
    because: [g1star_not_pr]
    verdict: not reproduced
