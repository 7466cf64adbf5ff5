# Forbes & Damaren 2011, single-link flexible manipulator (Sec. 3.2, Sec. 5, Table 1).
# SI units throughout; "source" says where the paper prints it.
link:
  L: {value: 1.0, unit: m, printed: "1", printed_unit: m, source: "Table 1"}
  m: {value: 1.0, unit: kg, printed: "1", printed_unit: kg, source: "Table 1 (link mass; uniform, rho = m/L)"}
  E: {value: 70.0e+9, unit: Pa, printed: "70e9", printed_unit: Pa, source: "Table 1"}
  h: {value: 0.075, unit: m, printed: "75", printed_unit: mm, source: "Table 1 (75 mm)"}
  w: {value: 0.002, unit: m, printed: "2", printed_unit: mm, source: "Table 1 (2 mm)"}
  I: {value: 5.0e-11, unit: m^4, printed: "5e-11", printed_unit: m^4, source: "Table 1 (I = h w^3/12 = 5e-11 m^4)"}
  m_hub: {value: 1.0, unit: kg, printed: "1", printed_unit: kg, source: "Table 1 (sits on the joint axis: no effect on the planar rotation)"}
  J_hub: {value: 3.125e-4, unit: kg m^2, printed: "3.125e-4", printed_unit: kg m^2, source: "Table 1"}
  m_tip: {value: 1.5, unit: kg, printed: "1.5", printed_unit: kg, source: "Table 1 (point mass, no rotary inertia printed)"}
control:
  mu: {value: 0.8, unit: "", printed: "0.8", printed_unit: "", source: "Sec. 3.2 (mu = 0.8)"}
  rho0: {value: 0.7853981633974483, unit: m, printed: "pi/4", printed_unit: m, source: "Sec. 5 (rho_{mu=1}(0) = pi/4 m)"}
  rhodot0: {value: 1.0, unit: m/s, printed: "1", printed_unit: m/s, source: "Sec. 5 (rho_dot_{mu=1}(0) = 1 m/s)"}
# Choices the paper leaves open, each with its reason.
choices:
  basis:
    value: clamped_tip_mass
    reason: >-
      Assumed modes of a clamped (at the hub) Euler-Bernoulli beam carrying the tip mass
      m_tip (eigenfunctions of 1 + cos(bL)cosh(bL) + alpha bL (cos(bL)sinh(bL) -
      sin(bL)cosh(bL)) = 0, alpha = m_tip/(rho L)), the standard choice of Damaren's
      flexible-link models (refs. [2], [19] of the paper); they are exact for the locked
      joint and converge fastest for a large payload. The alternative 'clamped_free'
      (no tip mass in the eigenproblem) is available for the convergence study.
  n_elastic:
    value: 2
    unit: ""
    reason: >-
      The paper says only that the plant has order six (Sec. 5.2): one joint angle plus
      two elastic coordinates and their rates. The result 'model' shows the natural
      frequencies and J2 of the published controllers for n_elastic = 1..6.
  normalization:
    value: tip_unit
    reason: >-
      phi_i(L) = 1, so each elastic coordinate is a tip deflection [m]. J2 does not depend
      on it: the calibrated weights act on physical signals (torque disturbance, sensor
      noise, true tip position and rate, control) and never on the state (a test checks
      J2 is invariant under mass normalization).
  quadrature_points: {value: 200, unit: "", reason: "Gauss-Legendre points for the modal integrals (exact to 1e-12)"}
  premise_damping:
    value: 0.005
    unit: ""
    reason: >-
      The model is undamped (lossless): Re g(jw) = 0 off the poles. To show the sign of
      Re g(jw) on a grid (PR premise only), a modal damping ratio 0.005 is added; every
      design and J2 uses the undamped model as the paper does. The premise is tested on
      the plant prewrapped with Kp of Table 2 row 5 (Kp does not alter passivity, Sec. 4);
      poles/zeros interlacing and the non-strict KYP LMI use the undamped plant.
# The weights B1, C1, D12, D21 of eq. (4) are never printed ("a particular set of weights",
# Sec. 6.3.1). The result 'calibration' fits each family below to the five printed Table 2
# J2 (least squares of the relative J2 error plus 0.1 x the 25 stationarity conditions
# d ln J2 / d ln theta = 0 of the printed optima, log bounds [-7, 3]) and reports them side
# by side (values 'families'). Channels of the model (model.generalized_plant):
#   torque         w1, hub-torque disturbance added to tau_1 (Sec. 3.2, eq. (3)), sigma_1 = 1 (scale)
#   rate_noise     w2, rate-sensor noise, y = rho_mu' + sigma_2 w2 (Sec. 4)
#   position_noise noise on the position the prewrapped Kp loop measures,
#                  u_tot = -Kp (rho_mu + sigma_3 w3) + u (sensor noise, Sec. 4 "noisy system measurements")
#   tip_force      a force at the tip, generalized force [L, phi_i(L)] sigma_4 w4 (NOT in the paper)
# z = [c_p rho_{mu=1}, c_v rho_{mu=1}', r u] in every family (Sec. 4: true tip position and
# rate; u the SPR controller's output), D12^T C1 = 0 and B1 D21^T = 0 (assumptions 3-4), no
# weight on the state, so J2 does not depend on the basis normalization. J2 is homogeneous
# of degree one in the sigmas and in (c, r): sigma_1 = 1 fixes the scale.
families:
  criterion: >-
    Rewritten on 2026-12-24 for issue 29 ("Forbes 2011, third pass"), committed on its own
    before the code that evaluates it (src/replicate/forbes2011/bases.py) existed and before
    any weight fit in the clamped-free basis was run. Known when it was written (issue 29's
    measurements, all in the clamped-with-tip-mass basis): under the previous primary the J2
    of the printed Table 2 controllers is not monotone in n (2.8228 at n = 3, 2.8293 at
    n = 4), the H2 bound 2.7947 lies above the printed n = 5 value 2.7925, and c_v sits at
    the fit's lower bound; the previous criterion (975be0d) was written after the fits. The
    choice is a pair (basis, family): every weight family below in every assumed-mode basis
    of choices.basis ('clamped_tip_mass', 'clamped_free'; the eigenfunction scaling,
    choices.normalization, does not change J2). Each pair's weights are fitted as before
    (calibration: least squares, bounds [-7, 3] on the log weights). A pair is admissible
    when it meets every hard point: (0) it uses only the paper's disturbance and noise
    channels (torque, rate_noise, position_noise; not tip_force); (1) the J2 of the printed
    Table 2 controllers, at the printed parameters, decreases with n: each step n -> n + 1
    lowers it by more than core.decide.J2_BAND (1e-4 relative); (2) the printed J2 lie above
    the H2 bound: the J2 of the unconstrained H2 optimum (h2_optimal: LQG with Kp searched)
    is at most each printed J2 plus its printed rounding (0.5e-4); (3) Sec. 4's tip position
    and tip rate are both weighted, and no fitted log weight is within 1e-3 of a bound of
    the fit (-7 or 3); (4) the gains are finite: the H2 optimum's Kp and every optimized Kp
    [N/m] and a [1/s] of the pair's designs below families.FINITE = 1e3. The primary is the
    admissible pair with the smallest largest relative J2 error at the printed controllers.
    If no pair is admissible, the pair that gives up the fewest hard points, ties by the
    same J2 error; each point it gives up is a deviation. The claims are tabulated over
    every admissible pair (if none: over the pairs tied for fewest points given up). The
    previous points "the H2 optimum is not SPR" and "the SPR constraint is active" are no
    longer selected on: they are the paper's claims, tested under the primary.
  primary:
    value: torque + rate noise + tip force
    reason: >-
      The criterion's choice (calibration 'criterion_choice', in the basis of choices.basis; a
      test checks it): no pair (basis, family) meets every hard point. The position-noise family
      (the primary before issue 29) gives up three in both bases: the printed J2 do not
      decrease with n at the printed parameters, its H2 bound lies above the printed n = 5 J2,
      and c_v sits at the fit's lower bound. The tip-force family gives up only point (0), the
      tip force not being one of the paper's channels, in both bases; the clamped-with-tip-mass
      basis fits the printed J2 best (0.25 % against 0.28 %). Point (0) given up is a deviation
      (findings.yaml weights_need_tip_force).
  sets:
    torque + rate noise:
      channels: [torque, rate_noise]
      reason: >-
        the paper's two channels w = [w1; w2] literally; nothing penalizes Kp (the position
        error falls like 1/Kp), so every design runs to the Kp bound
      weights: {sigma_1: 1.0, sigma_2: 0.40521, c_p: 3.6112, c_v: 3.4787, r: 9.1188e-4}
    torque + rate noise + position noise:
      channels: [torque, rate_noise, position_noise]
      reason: >-
        adds the noise of the position sensor the Kp loop uses, which penalizes Kp (primary)
      weights: {sigma_1: 1.0, sigma_2: 0.72795, sigma_3: 0.72370, c_p: 3.5754, c_v: 9.1188e-4, r: 0.011448}
    torque + rate noise + tip force:
      channels: [torque, rate_noise, tip_force]
      reason: >-
        the family chosen before issue 12: fits the printed J2 within 0.25 % and keeps their
        decreasing trend, but the tip force is not in the paper and carries about half of J2^2
      weights: {sigma_1: 1.0, sigma_2: 0.83969, sigma_4: 3.1658, c_p: 0.57041, c_v: 1.7549, r: 0.019743}
calibration:
  starts: {value: 20, unit: "", reason: "multistart, log-uniform in [e^-6, e^2] for the five log weights, seed 0 (60 starts give the same optimum)"}
  seed: {value: 0, unit: "", reason: "seed of the multistart above (the weight fit is deterministic given it)"}
optimizer:
  omega_lo: {value: 1.0e-2, unit: rad/s, reason: "SPR grid seen by the optimizer (Sec. 5.2: N points per decade): 1e-2 .. 1e5 rad/s"}
  omega_hi: {value: 1.0e+5, unit: rad/s, reason: "upper end of the SPR grid seen by the optimizer (see omega_lo)"}
  per_decade:
    value: 20
    unit: ""
    reason: >-
      N = 20 points per decade (Sec. 5.2 leaves N open). A grid alone is not enough: one
      SLSQP run on it leaves Re g(j 75 rad/s) = -0.011 between points (errata.yaml,
      weak_spr_grid_wording). After each run Re g is checked on an independent grid
      (200/decade, 1e-4..1e7 rad/s); the frequencies of negative local minima (and +-2 %)
      are added and the run repeated from its end point (exchange step, at most 6 rounds;
      2-3 are used). Every design is then certified again (frequency sweep + KYP LMI).
  spr_margin:
    value: 1.0
    unit: "1/s"
    reason: >-
      The constraint is (1 + w^2) Re g(jw) >= margin: the weight makes the high-frequency
      end tend to condition 3 of Definition 1 (w^2 Re g > 0) instead of to zero. An absolute
      1e-6 on Re g pinned the design at the top of the grid; 1e-2 left optima so close to the
      boundary that the KYP LMI had no strict solution (both under the weights used before
      issue 12). Every design is certified afterwards (frequency sweep + KYP LMI).
  ftol: {value: 1.0e-10, unit: "", reason: "SLSQP tolerance on J2 (paper: 1e-8 convergence tolerance)"}
  maxiter: {value: 400, unit: "", reason: "iteration limit of each Ritz SLSQP search (the paper gives only its convergence tolerance, 1e-8); the third-order and full-order searches get 5 x this (families.main_part, search_one): the third-order search from the n = 3 Ritz design needs ~540 iterations in a flat valley"}
robustness:
  # Perturbed plants (tip mass x1.5, the map) keep the nominal assumed modes and change only
  # the physical values in M and K; the controller and Kp are those of the nominal design.
  tip_mass_factor: {value: 1.5, unit: "", printed: "1.5", printed_unit: "", source: "Sec. 5.1 (tip mass increased 1.5 times)"}
  map_tip_mass: {value: [0.25, 4.0], unit: "", reason: "tip-mass multipliers of the robustness map (log-spaced)"}
  map_EI: {value: [0.25, 4.0], unit: "", reason: "stiffness (EI) multipliers of the robustness map (log-spaced)"}
  map_points: {value: 15, unit: "", reason: "15 x 15 grid: the map runs in ~0.5 s per design"}
  t_final: {value: 12.0, unit: s, reason: "time responses 0..12 s (paper: rest after ~7 s)"}
  dt: {value: 0.005, unit: s, reason: "exact matrix-exponential stepping"}
# Table 2: the printed optimal variable-order controllers (Kp [N/m for u = tau/L], a [1/s], h_n).
table2:
  source: "Table 2"
  rows:
    - {n: 1, J2: 2.9226, Kp: 2.1565, a: 67.5816, h: [147.0903]}
    - {n: 2, J2: 2.8656, Kp: 3.0366, a: 51.5546, h: [154.7238, -6.8859]}
    - {n: 3, J2: 2.8497, Kp: 3.1642, a: 57.5076, h: [157.9529, 5.6230, 36.9750]}
    - {n: 4, J2: 2.8043, Kp: 3.5218, a: 33.1138, h: [124.4998, 69.1437, 64.4481, -5.0075]}
    - {n: 5, J2: 2.7925, Kp: 3.4857, a: 42.2523, h: [122.7959, 48.5093, 53.7782, 16.5547, 47.2096]}
# Start of the eq. (7) full-order optimization (Sec. 5.3): [log diag(Q) (6), log r, log
# diag(Qc) (6), log Kp]. The J2 landscape of this parameterization has many local minima; this
# is the best start of a seeded 40-start study under the tip-force weights (the family used
# before issue 12; replicate.forbes2011.full_order.multistart, seed 1; benchmarks/
# bench_forbes2011.py --multistart reruns it), rounded to 3 decimals. Under every family the
# eq. (7) optimum from it is one start of the search over all full-order SPR controllers
# (full_order winning_start says which start wins).
full_order_start:
  value: [4.493, -0.975, -5.015, 5.122, 1.468, -4.599, -7.095, 0.659, -3.079, 2.318, 2.164, -3.679, 4.074, 1.03]
  unit: "log of [Q diag, r, Qc diag, Kp N/m]"
  reason: "best of the 40-start multistart study under the tip-force weights (see the comment above)"
# Further starts of the eq. (7) design alone, per family (issue 29, item 3). The start above
# was chosen under the tip-force weights; from it the eq. (7) optimum under the primary family
# ends at J2 2.8437, while the same seeded 40-start study run under the primary's own weights
# (replicate.forbes2011.results.full_order.multistart(P, M) with M under that family, seed 1;
# benchmarks/bench_forbes2011.py --multistart runs it under the primary) finds 2.8048. Each
# entry is that study's best start under the family named, rounded to 3 decimals. Result
# full_order runs eq. (7) from it and reports, per family, the better of the two eq. (7)
# optima (J2_eq7_best_by_family; core.decide.select, the stored start above first). They are
# not starts of the search over every full-order SPR controller (calibration's designs are
# unchanged). No entry for 'torque + rate noise' (no Kp penalty: the eq. (7) search runs to
# the Kp bound and does not converge, as every design of that family) nor for the tip-force
# family (its best start is the one above).
full_order_eq7_starts:
  value:
    "torque + rate noise + position noise": [2.513, 2.678, 3.663, -2.745, 1.52, 3.635, -0.894, 5.058, 5.039, -3.024,
                                             -0.236, 0.564, 4.917, 1.03]
  unit: "log of [Q diag, r, Qc diag, Kp N/m], per weight family"
  reason: "best of the seeded 40-start multistart study under each family's own weights (see the comment above)"
# The design spread (issue 24, item 2). Written and committed before any of these searches
# was run, so nothing below was chosen by looking at their result. Every searched optimum
# here sits in a flat valley: the kernel matrix (benchmarks/bench_kernels.py) finds equal J2
# and different controllers under two BLAS kernels, so J2 does not pin the controller down,
# and what a controller does off-nominal need not be pinned down either. For each design in
# 'designs' the result 'design_spread' re-runs that design's own search (same optimizer,
# settings, grid and bounds) from 'members' starts: the reported optimum x with each
# coordinate multiplied by exp(sigma z_k), z_k ~ N(0, I) from
# numpy.random.default_rng(SeedSequence(seed, spawn_key=(crc32(design), k))). A search that
# ends with J2 within 'band' (relative) of the reported J2 joins the set; the reported design
# is member 0, carried over, never re-searched. The robustness map and the Monte Carlo then
# report design_spread: [lo, hi] over the set, per cell and per statistic.
design_spread:
  designs:
    value: [table2_n5, third_order, full_order]
    reason: >-
      The searched single-link optima the robustness map and the Monte Carlo show: the
      re-optimized Ritz n = 5 design (Table 2, Sec. 5.2), the third-order design (Sec. 5.1)
      and the full-order search (Sec. 5.3). The unconstrained H2 optimum is unique (an LQG
      controller for a given Kp) and the printed Table 2 rows are not searched.
  members:
    value: 6
    unit: ""
    reason: >-
      Searches per design besides the reported one: with the reported design, a set of 7.
      A 15 x 15 map takes ~0.5 s per controller, so 3 designs x 6 members add ~10 s of
      single-core time to the DAG (two workers).
  sigma:
    value: 0.01
    unit: ""
    reason: >-
      1 % relative perturbation of every coordinate: large against the spread between BLAS
      kernels (1e-3 relative on Table 2, up to 181 % on full-order coordinates in the flat
      gauge directions), small against the basin (the searches return near the optimum).
  band:
    value: 1.0e-5
    unit: ""
    reason: >-
      Relative J2 band of the set (issue 24's example): ten times below core.decide.J2_BAND
      (1e-4), so every member would be "the same optimum" for every decision the project
      makes, and above the largest J2 spread of one search between kernels (Table 2 n = 2:
      1.4e-5 relative is the one exception; it is not a member here).
  seed:
    value: 24
    unit: ""
    reason: "Any fixed integer: the set is a function of it (the issue that asked for the spread)."
  claim_design:
    value: worst
    reason: >-
      The paper's robustness claim (Secs. 1, 5.1.1, 5.3: an SPR controller keeps the loop
      stable under mass and stiffness errors, by the passivity theorem) is about every SPR
      controller, not about one member of a valley the paper's own search could land
      anywhere in. So it is tested on the worst member of the set: per cell of the map,
      per statistic of the Monte Carlo (the lower end of P(stable) and of its 95 % bound).
# The near-optimal set of the weight calibration (issue 27, item 4). Written and committed on its
# own, before the code that draws the set and before any of its points was evaluated. The result
# 'calibration' fits five log weights of the primary family (sigma_2, sigma_3, c_p, c_v, r;
# sigma_1 = 1) by least squares (relative J2 error at the five printed controllers plus 0.1 x the
# stationarity conditions). The set is every point of a fixed sample whose sum of squared
# residuals (the calibration's own) is within 'tolerance' of the optimum's, plus the optimum
# (member 0, carried over from 'families', never re-evaluated into the set). The sample: scrambled
# Sobol points uniform in the five log weights within +-'domain_decades' of the optimum, clipped
# to the calibration's bounds [-7, 3]. Predictions (the re-optimized third-order, full-order and
# Table 2 n = 5 designs' J2, and the orderings between them) need a design search per member, so
# they are computed on member 0 and the first 'predictions_on' - 1 other members in Sobol order
# (a Sobol prefix is itself balanced); all members' objectives are stored. A prediction row shows
# spread: [lo, hi] over those members, an ordering is unresolved when its sign differs between
# them, and a claim is 'depends' on the weights only if one named member reproduces all of that
# claim's prediction rows together. If the set touches an edge of the domain, the spread is a
# lower bound and the stored file says so; the domain is not widened after the run.
# The sampler was revised once, after that first sample held no member (sampler.reason).
near_optimal:
  tolerance: {value: 0.10, unit: "", reason: "relative: sum of squares <= (1 + 0.10) x the optimum's (issue 27's default)"}
  sampler:
    value: sobol_local
    unit: ""
    reason: >-
      Revised on 2026-12-24 after the first registered sample (fc7dfc5: 'sobol', +-1 decade in
      every log weight, 16384 points; its file is commit 92651f7) put no point in the set (the
      smallest J/J* was 1.34): the objective is sharp in sigma_2, sigma_3 and c_p (half-widths
      about 0.003 decade) and flat in c_v, so the set fills about 1e-7 of that box. The revised
      sampler follows the fit's own curvature: scrambled Sobol points uniform in the box, in the
      principal axes of the Gauss-Newton Hessian Jr^T Jr of the calibration's residuals at the
      optimum, whose half-width along each axis is axis_scale x the semi-axis of the quadratic
      model's set (sqrt(2 tolerance J* / lambda_i) in natural-log weights), capped at
      domain_decades; points outside the calibration's bounds are clipped to them. The sampler
      is defined by the objective's curvature alone. It was chosen after reading the first
      sample's report, which gave, besides its count and objectives, the predictions at member 0
      (the DAG's own values) and at two points outside the set (the best sample point, J/J* =
      1.34, where the Ritz n = 4 design's J2 drops below the third order's, and member 0 with
      c_v x 10); no prediction of the revised sample was seen. Recorded as a process deviation
      in criteria.yaml (near_optimal_sampler).
  domain_decades: {value: 1.0, unit: decade, reason: "the cap of each principal half-width (the flat c_v direction), as fixed first"}
  axis_scale: {value: 2.0, unit: "", reason: "twice the quadratic model's semi-axes: the set's true extent may exceed the quadratic model's, and edges says when it reaches the box; a 5-D ellipsoid fills about 0.5 % of the box of twice its semi-axes, ~80 of 16384 points if the model holds"}
  points: {value: 16384, unit: "", reason: "2^14 Sobol points: the objective is a J2 evaluation at five fixed controllers (milliseconds), so the sample costs well under a minute"}
  seed: {value: 27, unit: "", reason: "any fixed integer (the issue's number): the set is a function of it"}
  predictions_on: {value: 16, unit: "", reason: "the optimum and the first 15 other members in Sobol order: a design set (Ritz n = 1..5, third-order, full-order, H2; 3-7 s) per member"}
