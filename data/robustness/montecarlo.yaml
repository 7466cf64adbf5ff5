# Robustness Monte Carlo (results/robustness/montecarlo/): for each controller, N sampled
# plants, the largest real part of the closed-loop poles and the paper's cost.
#
# WHAT to sweep lives here (distributions, shards, seed; the default N is power.yaml's);
# workflow/config.yaml options "robustness/montecarlo" {n_samples, n_shards, seed} override them.
# Sample i of plant P uses the generator
#   numpy.random.default_rng(SeedSequence(seed, spawn_key=(crc32(P), i, crc32(parameter))))
# for each parameter: a seed per sample and parameter, never per shard, so the result is
# identical for any n_shards and on any machine, every controller of one plant sees the
# same N plants (paired comparison), and adding a parameter leaves the others' draws alone.
#
# A controller with 'design_spread: true' is a searched optimum in a flat valley: every
# member of its near-optimal set (results/forbes2011/design_spread; data/forbes2011/
# parameters.yaml design_spread) is evaluated on the same N plants too, and the summary gives
# <controller>_design_spread: {statistic: [lo, hi]} over the set (issue 24).
sweep:
  # n_samples: not here. The default N is the robustness criterion's, data/robustness/power.yaml
  # criterion.n_samples (N = 248: exact binomial power of the one-sided tests at family-wise
  # alpha 0.05, Bonferroni over the 10 rows, power 0.8), written and committed before any run
  # at that N; the loader refuses an n_samples here so that there is one source. A run's own N
  # (the cluster use case, 2000 and more: workflow/profiles/README.md) is the option
  # robustness/montecarlo: n_samples.
  n_shards:
    value: 2
    reason: "One shard per core of the default 2-core machine."
  seed:
    value: 20001217
    reason: "Any fixed integer; the result is a function of it (and of nothing else random)."

# Distributions of the plant parameters, about the nominal values the adapter reads from
# data/<paper>/parameters.yaml. Kinds:
#   lognormal:   nominal * exp(sigma * z), z ~ N(0, 1)        (sigma: relative spread)
#   uniform_rel: nominal * u,  u ~ U(lo, hi)                   (lo, hi: factors)
#   uniform:     u ~ U(lo, hi)                                 (absolute, SI)
# Parameters not listed stay at their nominal values.
plants:
  damaren2000:
    source: "data/damaren2000/parameters.yaml (Table 1 of Damaren 2000)"
    parameters:
      J1:
        {dist: lognormal, sigma: 0.2, unit: kg m^2,
         reason: "drive-side inertia: the paper moves masses on disk 1 (Table 2), 20% spread"}
      J2:
        {dist: lognormal, sigma: 0.2, unit: kg m^2, reason: "middle disk, same spread as J1"}
      J3:
        {dist: lognormal, sigma: 0.1, unit: kg m^2,
         reason: "payload disk (M_nc): 10% spread; mu* = J3/(J1+J2+J3) moves with it (eq. 21)"}
      k1:
        {dist: lognormal, sigma: 0.1, unit: N m/rad,
         reason: "wire stiffness: passivity does not depend on it (Sec. 3), so the PD loop should not care"}
      k2:
        {dist: lognormal, sigma: 0.1, unit: N m/rad, reason: "as k1"}
      zeta:
        {dist: uniform, lo: 0.0, hi: 0.02, unit: "",
         reason: "structural damping of the wires is not stated (nominal 0); 0 to 2% critical"}
  forbes2011:
    source: "data/forbes2011/parameters.yaml (Table 1 of Forbes 2011, single link)"
    parameters:
      m: {dist: lognormal, sigma: 0.05, unit: kg, reason: "link mass, 5%"}
      E: {dist: lognormal, sigma: 0.1, unit: Pa, reason: "bending stiffness EI through E, 10%"}
      J_hub: {dist: lognormal, sigma: 0.1, unit: kg m^2, reason: "hub inertia, 10%"}
      m_tip:
        {dist: lognormal, sigma: 0.3, unit: kg,
         reason: "tip mass (payload): the paper's robustness test is 1.5 x m_tip (Sec. 5); 30% spread reaches it at 1.35 sigma"}
  forbes2011_twolink:
    source: "data/forbes2011/twolink.yaml (Table 3 of Forbes 2011, the two-link arm linearized about theta_b)"
    parameters:
      m_link: {dist: lognormal, sigma: 0.05, unit: kg, reason: "link mass (both links, as Table 3 prints one value), 5% as the single link"}
      E: {dist: lognormal, sigma: 0.1, unit: Pa, reason: "Young's modulus (EI of both links), 10% as the single link"}
      m_tip1: {dist: lognormal, sigma: 0.1, unit: kg, reason: "link-1 payload (motor 2), 10%"}
      J_tip1: {dist: lognormal, sigma: 0.1, unit: kg m^2, reason: "link-1 payload inertia (motor 2), 10%"}
      m_tip2:
        {dist: lognormal, sigma: 0.3, unit: kg,
         reason: "link-2 payload: the paper's robustness runs scale it by 0.5 and 1.5 (Sec. 6); 30% spread reaches 1.5 at 1.35 sigma, as the single link's tip mass"}
      J_tip2: {dist: lognormal, sigma: 0.3, unit: kg m^2, reason: "link-2 payload inertia, drawn independently of its mass, 30%"}
  forbes2012:
    source: "data/forbes2012/parameters.yaml (Sec. V-A of Forbes 2012, calibrated model)"
    parameters:
      EI:
        {dist: lognormal, sigma: 0.1, unit: N m^2,
         reason: "bending stiffness is calibrated (EI_factor), not measured: 10% spread"}
      rhoA: {dist: lognormal, sigma: 0.05, unit: kg/m, reason: "steel strip: dimensions known to ~5%"}
      J_h: {dist: lognormal, sigma: 0.1, unit: kg m^2, reason: "hub and gearbox inertia, 10%"}
      m_p: {dist: lognormal, sigma: 0.1, unit: kg, reason: "payload mass, 10% (the papers' robustness case is a payload change)"}
      J_p: {dist: lognormal, sigma: 0.2, unit: kg m^2, reason: "payload rotary inertia is calibrated: 20%"}
      modal_damping:
        {dist: uniform, lo: 0.005, hi: 0.03, unit: "", reason: "chosen 0.01 in parameters.yaml; 0.5% to 3% critical"}
      hub_damping: {dist: lognormal, sigma: 0.3, unit: N m s/rad, reason: "fitted viscous hub damping: 30%"}
      omega_f:
        {dist: lognormal, sigma: 0.1, unit: rad/s,
         reason: "sensor (derivative) filter bandwidth of eq. (6): the passivity violation the hybrid design accommodates"}
      zeta_f: {dist: uniform_rel, lo: 0.9, hi: 1.1, unit: "", reason: "filter damping, +-10%"}

# Controllers, in the order of the summary and figure. "adapter" is a module
# replicate.robustness.adapters.<adapter> (see replicate.robustness.adapters for the
# interface); "settings" are passed to its setup(). Every controller is read from the
# systems.json of the result that designed (or defined) it, never redesigned here.
controllers:
  damaren2000_pd:
    plant: damaren2000
    adapter: damaren2000
    label: "PD"
    settings: {law: pd, sampled: false}
    reason: "PD law f = -Kd s_mu of Sec. 5 at mu = 0.96 (Fig. 4), continuous time (results/damaren2000/fig4/systems.json)"
  damaren2000_pd_sampled:
    plant: damaren2000
    adapter: damaren2000
    label: "PD (Ts)"
    settings: {law: pd, sampled: true}
    reason: "the same law as implemented: ZOH at Ts = 3.536 ms, rates by differencing (Sec. 5)"
  damaren2000_adaptive:
    plant: damaren2000
    adapter: damaren2000
    label: "adaptive"
    settings: {law: adaptive, sampled: false}
    reason: >-
      adaptive law (41) linearized about its converged estimate a_hat = M_t of the sampled
      plant (the adaptation converges to the true M_t, Sec. 4)
  damaren2000_adaptive_sampled:
    plant: damaren2000
    adapter: damaren2000
    label: "adaptive (Ts)"
    settings: {law: adaptive, sampled: true}
    reason: "as damaren2000_adaptive, sampled at Ts with differenced rates"
  forbes2011_third_order:
    plant: forbes2011
    adapter: forbes2011
    label: "SPR 3rd order"
    design_spread: true
    settings: {design: third_order}
    reason: "third-order optimal SPR controller (Sec. 5.1), as designed by results/forbes2011/third_order"
  forbes2011_ritz_n5:
    plant: forbes2011
    adapter: forbes2011
    label: "SPR Ritz n = 5"
    settings: {design: table2, n: 5}
    reason: "the fifth-order Ritz SPR controller of Table 2 (Sec. 5.2), the printed row as results/forbes2011/table2 evaluates it"
  forbes2011_full_order:
    plant: forbes2011
    adapter: forbes2011
    label: "SPR full order"
    design_spread: true
    settings: {design: full_order}
    reason: "full-order optimal SPR controller (Sec. 5.3), results/forbes2011/full_order"
  forbes2011_h2_optimal:
    plant: forbes2011
    adapter: forbes2011
    label: "H2 (LQG)"
    settings: {design: h2_optimal}
    reason: "unconstrained H2-optimal controller, the SPR designs' reference (results/forbes2011/h2_optimal)"
  forbes2011_twolink_decoupled:
    plant: forbes2011_twolink
    adapter: forbes2011_twolink
    label: "2-link SPR decoupled"
    settings: {design: twolink_decoupled}
    reason: "decoupled third-order SPR controllers of Sec. 6.1, results/forbes2011/twolink_decoupled"
  forbes2011_twolink_ritz_n5:
    plant: forbes2011_twolink
    adapter: forbes2011_twolink
    label: "2-link SPR Ritz n = 5"
    settings: {design: table4, n: 5}
    reason: "the fifth-order MIMO Ritz SPR controller of Table 4 (Sec. 6.2), the printed row as results/forbes2011/table4 evaluates it"
  forbes2011_twolink_full_order:
    plant: forbes2011_twolink
    adapter: forbes2011_twolink
    label: "2-link SPR full order"
    settings: {design: twolink_full_order}
    reason: "full-order SPR controller of Sec. 6.3, results/forbes2011/twolink_full_order"
  forbes2012_h2:
    plant: forbes2012
    adapter: forbes2012
    label: "H2"
    settings: {controller: h2, rate: filtered}
    reason: "H2 controller g2* (Sec. V-C) on the plant with the derivative filter, g1 (Sec. V-E: unstable nominally); results/forbes2012/margins"
  forbes2012_hybrid:
    plant: forbes2012
    adapter: forbes2012
    label: "hybrid"
    settings: {controller: hybrid, rate: filtered}
    reason: "hybrid passivity/finite-gain controller g2 (Sec. IV-V) on g1"
  forbes2012_h2_ideal:
    plant: forbes2012
    adapter: forbes2012
    label: "H2 (ideal rate)"
    settings: {controller: h2, rate: ideal}
    reason: "g2* on its design plant g1* (exact mu-tip rate)"
  forbes2012_hybrid_ideal:
    plant: forbes2012
    adapter: forbes2012
    label: "hybrid (ideal rate)"
    settings: {controller: hybrid, rate: ideal}
    reason: "g2 on g1*"
