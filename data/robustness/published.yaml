# The robustness sweep reproduces no printed number; what it can check against the papers
# is their stability claims for the nominal (unperturbed) plant.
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
    reason: "a yes/no claim about the closed-loop poles of the nominal model; the same claim as forbes2012 hyb_g1_stable (claim hybrid_stabilizes_g1), recomputed through the robustness adapter"
