# Forbes & Damaren 2012 (IEEE TCST 20(3)): the Quanser single-link flexible manipulator.
# Every value carries its source. "printed" = as printed in the paper; "handbook" = a
# textbook material constant; "choice" = the paper leaves it open, the reason is given;
# "calibrated" = fitted (the fit, its targets and its code are named).
link:
  length: {value: 0.210, unit: m, printed: "210.00", printed_unit: mm, source: "Sec. V-A: 210.00 mm long"}
  thickness: {value: 1.27e-3, unit: m, printed: "1.27", printed_unit: mm, source: "Sec. V-A: 1.27 mm thick"}
  height: {value: 76.20e-3, unit: m, printed: "76.20", printed_unit: mm, source: "Sec. V-A: 76.20 mm high"}
  youngs_modulus: {value: 2.0e+11, unit: Pa, source: "handbook: carbon steel E = 200 GPa (the paper says 'steel' only)"}
  density: {value: 7850.0, unit: kg/m^3, source: "handbook: carbon steel 7850 kg/m^3"}
  payload_mass: {value: 0.6, unit: kg, printed: "0.6", printed_unit: kg, source: "Sec. V-A: payload mass 0.6 kg"}
  hub_inertia: {value: 6.4e-2, unit: kg m^2, printed: "6.4e-2", printed_unit: kg m^2, source: "Sec. V-A: hub inertia (including the gearbox) 6.4e-2 kg m^2"}
  n_elements: {value: 12, unit: "", source: "choice: Hermite cubic beam elements; 12 give the first two modes to < 1e-6 relative (tests)"}
loop:
  mu: {value: 0.6, unit: "", printed: "0.6", printed_unit: "", source: "Sec. V-A: mu = 0.6 is used"}
  Kp: {value: 20.0, unit: N/m, printed: "20", printed_unit: N/m, source: "Sec. V-A: K_p = 20 N/m"}
  omega_f: {value: 45.0, unit: rad/s, printed: "45", printed_unit: rad/s, source: "Sec. V-A, eq. (6): omega_f = 45 rad/s"}
  zeta_f: {value: 1.15, unit: "", printed: "1.15", printed_unit: "", source: "Sec. V-A, eq. (6): zeta_f = 1.15"}
  n_modes: {value: 2, unit: "", source: "choice: N_e = 2 flexible modes in eq. (5); Figs. 3-4 show two modes (19.6, 66.0 rad/s)"}
  # tau = input_lever * u. Eq. (5) defines u = tau / J_theta (input_lever = J_theta = 0.21 m);
  # with that scaling the printed inertias give |g1| ~ 0.066 m/(N s) beyond omega_c, 13 times
  # below the printed gamma1 = 0.85, and no hybrid gain crossover near 8.16 rad/s. With u = tau
  # (input_lever = 1 m, i.e. Kp = 20 acting as tau = -Kp rho_mu) the same fit of the hub damping
  # to omega_c = 8.25 gives gamma1 = 0.78-0.89 and |g1*(j 8.16)| = 0.86: the printed numbers
  # were computed this way (errata E5). hybrid_parameters reports both.
  input_lever: {value: 1.0, unit: m, source: "choice (evidence: errata E5): u = tau; printed eq. (5) has J_theta = 0.21 m. Chosen partly to match the printed gamma1, which is therefore calibrated (published.yaml gamma1)"}
calibrated:
  # The printed geometry with handbook steel gives 43.7 and 658 rad/s (model result,
  # natural_frequencies_printed), far from the quoted 19.5 (Sec. V-A) and 66.0 rad/s (Sec. V-C).
  # Two physical parameters the paper does not give are fitted so that the computed free
  # (hub uncontrolled) modes are 19.5 and 66.0 rad/s: an effective bending stiffness
  # (EI_factor * E I of the printed section: clamp compliance, strain-gauge bonding) and the
  # payload rotary inertia about its centre (the second-link motor and gearbox).
  # Fit: replicate.forbes2012.calibration.fit_link (least squares in log frequency, exact to 1e-8).
  EI_factor: {value: 0.2573596355, unit: "", source: "calibrated: free modes fitted to 19.5 rad/s (Sec. V-A) and 66.0 rad/s (Sec. V-C)"}
  payload_rotary_inertia: {value: 3.75202740e-3, unit: kg m^2, source: "calibrated: same fit as EI_factor"}
  # The paper states no damping. The modal damping is a choice (lightly damped steel link);
  # the hub viscous damping (motor back-EMF through the gearbox) is fitted so that g1 stops
  # being positive real at the frequency Fig. 3 shows (8.25 rad/s, Sec. V-B): omega_c is then
  # calibrated, not reproduced. Fit: replicate.forbes2012.calibration.fit_hub_damping.
  modal_damping: {value: 0.01, unit: "", source: "choice: 1 % modal damping (not printed); not fitted: its spread is reported instead (hybrid_parameters sensitivity 0.005-0.02; margins margins_vs_modal_damping_fixed_controllers 0.8-1.2 % with the controllers held fixed, max_pole_real_vs_modal_damping 0.5-5 % redesigned)"}
  hub_damping: {value: 0.122950015, unit: N m s/rad, source: "calibrated: omega_c of g1 fitted to 8.25 rad/s (Sec. V-B, Fig. 3)"}
hybrid:
  omega_c: {value: 8.25, unit: rad/s, printed: "8.25", printed_unit: rad/s, source: "Sec. V-B: omega_c chosen to be 8.25 rad/s (design input)"}
  gamma1: {value: 0.85, unit: m/(N s), printed: "0.85", printed_unit: m/(N s), source: "Sec. V-B: gamma_1 chosen to be 0.85 m/(N s) (design input)"}
  # The design (design_method gkyp) imposes both band constraints exactly, as LMIs of the
  # generalized KYP lemma (replicate.core.gkyp; one SDP in cvxpy): no grid, no back-off.
  # gamma_margin, grid_points and grid_max belong to the gridded SOCP, which benchmarks/bench_forbes2012.py
  # runs for comparison and hybrid.claims uses only as a relaxation (an infeasibility certificate).
  delta_min: {value: 1.0e-3, unit: N s/m, source: "choice: delta_2 > 0 enforced as Re g2 >= 1e-3 on |w| <= omega_c (a strict inequality needs a floor); active only if the optimum would touch 0"}
  gamma_margin: {value: 0.02, unit: "", source: "choice (SOCP only): gamma_1 gamma_2 <= 1 - 0.02 on the grid (benchmark: without it the grid solution violates the true constraint between grid points, and with the fitted weights it does even with it); the GKYP design needs none"}
  omega_o: {value: 100.0, unit: rad/s, printed: "100", printed_unit: rad/s, source: "Sec. V-C: fourth-order Butterworth w(s), omega_o = 100 rad/s"}
  filter_order: {value: 4, unit: "", source: "Sec. V-C: fourth-order lowpass Butterworth"}
  omega_o_alternative: {value: 30.0, unit: rad/s, printed: "30", printed_unit: rad/s, source: "Sec. V-E: omega_o = 30 rad/s 'did not perform as well'"}
  grid_points: {value: 600, unit: "", source: "choice (SOCP only): log grid points per band for the gridded convex program"}
  grid_max: {value: 1.0e+4, unit: rad/s, source: "choice (SOCP only): top of the finite-gain band grid"}
  solver: {value: CLARABEL, unit: "", source: "choice: interior-point conic solver shipped with cvxpy 1.9 (SDP and SOCP)"}
  design_method: {value: gkyp, unit: "", source: "choice: the generalized KYP lemma (Iwasaki and Hara 2005; the paper's ref. [21] and closing remarks ask for an LMI formulation) makes the hybrid design one exact SDP, linear in C because A*, B* are fixed"}
  lmi_eps: {value: 1.0e-9, unit: "", source: "choice: both LMIs imposed as <= -1e-9 I in the SDP's normalized units (frequency / omega_c, gain / (1/gamma1)), so rounding cannot turn <= into a violated strict inequality; the grid-free certificate checks the result"}
h2:
  D12: {value: 0.1, unit: "", printed: "1e-2", printed_unit: "", printed_power: 2, source: "Sec. V-C: D12^T D12 = 1e-2"}
  D21: {value: 0.01, unit: "", printed: "1e-4", printed_unit: "", printed_power: 2, source: "Sec. V-C: D21 D21^T = 1e-4"}
  # B1 = [sigma_d B2, 0] (a force disturbance at the input, unit-intensity sensor noise
  # through D21 = [0, 0.01]); C1 = [q_p C_rho_mu; q_v C_rho_mu_dot; 0], D12 = [0; 0; 0.1].
  # Not printed: fitted by replicate.forbes2012.weight_fit (run by hand, outside the DAG; Nelder-Mead
  # in log weights from four starts, an H2 synthesis and a GKYP SDP per evaluation) to everything
  # the paper prints about its controllers: the four H2 margins on g1*, the gain peaks of g2* and g2
  # near 19.6 and 66.0 rad/s, the phase dips of g2* (below -135 deg) and g2 (-65 deg), the roll-off
  # of g2 and the hybrid phase margin on g1 (64.3 deg at 8.1 rad/s). Objective, residual of every
  # target and the spread of each prediction: data/forbes2012/weight_fit.yaml; local optimum:
  # tests/forbes2012/test_weight_fit.py. Kept out of the fit (predictions): the hybrid margins on g1*,
  # the hybrid gain margin on g1, Table I. The earlier fit to the four H2 margins alone
  # (calibration.fit_h2_weights) sat in a corner (q_p / q_v ~ 1e6) with a degenerate hybrid design.
  sigma_d: {value: 9.99454602, unit: "", source: "calibrated: weight_fit (u = tau), objective 222.8"}
  q_p: {value: 426.995453, unit: 1/m, source: "calibrated: weight_fit (u = tau)"}
  q_v: {value: 4.03756103, unit: s/m, source: "calibrated: weight_fit (u = tau)"}
scaling:
  # Two input scalings (errata E5, a hypothesis): u = tau (input lever 1 m; the printed gamma1, omega_c and
  # crossovers fit it) and u = tau / J_theta (eq. (5) as printed; the printed units fit it). Every margin
  # and tracking number is reported under both (margins, tracking: *_by_scaling); the flat keys hold the
  # primary. Criterion for the primary, written before the weight fit was run: the scaling under which
  # more of the printed controller features can be matched, i.e. more of the FIT_TARGETS of
  # replicate.forbes2012.weight_fit within one scale unit (|residual| <= 1) at that scaling's fitted
  # weights; a tie keeps u = tau (the numbers the paper reports were evidently computed with it, E5).
  # Outcome (weight_fit.yaml): 2 of 13 targets within one scale unit under either scaling (u = tau: the
  # roll-off and the hybrid crossover on g1; u = tau / J_theta: the roll-off and the hybrid phase dip),
  # a tie: u = tau stays primary. Under u = tau / J_theta the hybrid loops have no gain crossover at all.
  primary: {value: tau, unit: "", source: "choice by the criterion above: a tie (2 of 13 targets each), which keeps u = tau"}
  other_hub_damping: {value: 0.333214483, unit: N m s/rad, source: "calibrated: omega_c of g1 fitted to 8.25 rad/s under the other scaling (calibration.fit_hub_damping, input_lever J_theta)"}
  other_sigma_d: {value: 107.635585, unit: "", source: "calibrated: weight_fit (u = tau / J_theta), objective 212.7"}
  other_q_p: {value: 2233.89622, unit: 1/m, source: "calibrated: weight_fit (u = tau / J_theta)"}
  other_q_v: {value: 6.07558126, unit: s/m, source: "calibrated: weight_fit (u = tau / J_theta)"}
trajectory:
  theta_a: {value: -0.7853981633974483, unit: rad, printed: "-pi/4", printed_unit: rad, source: "Sec. V-D: theta_a = -pi/4"}
  theta_b: {value: 0.7853981633974483, unit: rad, printed: "pi/4", printed_unit: rad, source: "Sec. V-D: theta_b = pi/4"}
  t_f: {value: 2.0, unit: s, printed: "2", printed_unit: s, source: "Sec. V-D: t_f = 2 s"}
  dwell: {value: 2.0, unit: s, printed: "2", printed_unit: s, source: "Sec. V-D: 2 s dwell between maneuvers"}
testbed:
  # The paper names these effects (Sec. V-D, E) but gives no numbers: all are choices.
  sample_time: {value: 1.0e-3, unit: s, source: "choice: 1 kHz, the usual Quanser real-time rate (not printed)"}
  encoder_counts: {value: 4096, unit: counts/rev, source: "choice: quadrature encoder at the hub (not printed)"}
  strain_noise: {value: 2.0e-4, unit: m, source: "choice: white strain-gauge noise on the tip deflection, std per sample (not printed)"}
  coulomb_friction: {value: 0.01, unit: N m, source: "choice: residual (uncompensated) gearbox Coulomb friction, Sec. V-D stiction"}
  seed: {value: 2012, unit: "", source: "choice: numpy default_rng seed of the sensor noise"}
# The near-optimal set of the H2 weight fit (issue 27, item 4). Written and committed on its own,
# before the code that draws the set and before any of its points was evaluated. The fit is flat
# (weight_fit.yaml): weights other than the optimum fit the printed controller features almost as
# well, and predict other margins. The set is every point of a fixed sample whose objective
# (replicate.forbes2012.weight_fit.objective, the fit's own) is within 'tolerance' of the optimum's,
# plus the optimum itself (member 0, carried over from 'h2', never re-evaluated into the set).
# Each member's predictions (the hybrid margins on g1* and g1, the hybrid J ratio) are stored per
# member; a prediction row then shows spread: [lo, hi] over the set, and a claim is 'depends' on the
# weights only if one named member reproduces all of that claim's prediction rows together. If the
# set touches an edge of the domain, the spread is a lower bound and the stored file says so; the
# domain is not widened after the run.
near_optimal:
  tolerance: {value: 0.10, unit: "", reason: "relative: objective <= (1 + 0.10) x the optimum's (issue 27's default, as weight_fit.SPREAD_TOLERANCE)"}
  sampler: {value: sobol, unit: "", reason: "scrambled Sobol points (scipy.stats.qmc.Sobol, d = 3), uniform in log weights: low discrepancy, reproducible from the seed"}
  domain_decades: {value: 0.25, unit: decade, reason: "each of log10 sigma_d, log10 q_p, log10 q_v within +-0.25 decade of the optimum. Revised on 2026-12-24 after the first registered sample (fc7dfc5: +-1 decade, 1024 points; its file is commit 0ddb1b4) put 2 of 1024 points in the set: a set of about 0.2 % of that box's volume, too few members to show a spread. +-0.25 decade has 1/64 of the volume, so a set inside it fills about 13 % (~130 of 1024 points); if it reaches the new box's edge, edges says so. Decided on that count alone, before any prediction of either sample was read; recorded as a process deviation in criteria.yaml (near_optimal)"}
  points: {value: 1024, unit: "", reason: "2^10 Sobol points (a power of two keeps the Sobol balance); ~0.4 s each (an H2 synthesis and a GKYP SDP), ~7 min by hand"}
  seed: {value: 27, unit: "", reason: "any fixed integer (the issue's number): the set is a function of it"}
  predictions_on: {value: 1024, unit: "", reason: "every member: the predictions come from the same evaluation as the objective"}
# The solutions of the link calibration (issue 30, item 3). calibration.fit_link fits (EI_factor,
# payload rotary inertia) so that the free modes are 19.5 and 66.0 rad/s; the fit is not unique.
# Criterion, written and committed on its own before the code that searches
# (src/replicate/forbes2012/link_solutions.py) and before any solution is stored here: every
# solution in the box below is sought by a multi-start of fit_link's least squares (log frequency
# residuals, log parameters, bounded by the box) from a starts x starts grid uniform in log10 over
# the box; a start whose largest |log residual| ends <= residual is a solution, and two solutions
# are one when both parameters agree to within same (relative). The search runs for each hub
# inertia in hub_inertia: as printed, and the misprint reading ten times smaller. Each solution is
# stored under solutions (by link_solutions.py --write, its modes and per-mode passive limits with
# it) as a documented choice; the primary is the one every result uses (calibrated: EI_factor,
# payload_rotary_inertia), by the rule in primary. (An exploratory multi-start with this box was run
# before this criterion was written, on 2026-12-24; it found two solutions per hub inertia. The box,
# the grid and the thresholds are those of that run, not changed after it.)
link_solutions:
  EI_factor_box: {value: [1.0e-3, 10.0], unit: "", reason: "three decades below and one above handbook steel: a clamp or a laminate can soften the link a lot, nothing stiffens it tenfold"}
  payload_rotary_inertia_box: {value: [1.0e-6, 1.0], unit: kg m^2, reason: "from a point mass to 1 kg m^2, fifteen times the printed hub inertia"}
  starts: {value: 9, unit: "", reason: "9 x 9 = 81 starts, uniform in log10 over the box"}
  residual: {value: 1.0e-8, unit: "", reason: "a solution reproduces both frequencies to 1e-8 in log (fit_link's own exactness)"}
  same: {value: 1.0e-5, unit: "", reason: "relative agreement of both parameters for two starts to be one solution"}
  hub_inertia: {value: [6.4e-2, 6.4e-3], unit: kg m^2, reason: "as printed (Sec. V-A), and the misprint reading ten times smaller"}
  primary: {value: "radius of gyration", unit: "", reason: "the primary is the solution with the printed hub inertia whose payload radius of gyration sqrt(J_p / m_p) is shorter than the link (a payload smaller than the link it sits on); if several, the one the results use"}
  solutions:
    value: [
      {"name": "EI x 0.2574, J_p = 0.003752 kg m^2, J_h = 0.064 kg m^2", "hub_inertia": 0.064, "EI_factor": 0.2573596351052264, "payload_rotary_inertia": 0.0037520273920384384, "primary": true, "natural_frequencies": [19.49999999363089, 66.00000000263428], "mu_passive_limit": [0.35727721534636236, 0.16333439145271575], "reason": "the primary (every result uses it): printed hub inertia; payload radius of gyration 0.079 m against the 0.21 m link; binding passive mu 0.163, below the mu = 0.6 used"},
      {"name": "EI x 0.6216, J_p = 0.02773 kg m^2, J_h = 0.064 kg m^2", "hub_inertia": 0.064, "EI_factor": 0.6216118065756819, "payload_rotary_inertia": 0.027730145794003364, "primary": false, "natural_frequencies": [19.499999999364253, 65.99999999597749], "mu_passive_limit": [0.6778581497868555, 0.18264358407987316], "reason": "printed hub inertia; payload radius of gyration 0.215 m against the 0.21 m link; binding passive mu 0.183, below the mu = 0.6 used"},
      {"name": "EI x 0.05663, J_p = 0.0006118 kg m^2, J_h = 0.0064 kg m^2", "hub_inertia": 0.0064, "EI_factor": 0.05662732475778099, "payload_rotary_inertia": 0.000611809812075176, "primary": false, "natural_frequencies": [19.49999997426801, 65.99999999997364], "mu_passive_limit": [0.8188312375051015, 0.7435090684489682], "reason": "misprint reading of the hub inertia (6.4e-03 kg m^2, printed 6.4e-02); payload radius of gyration 0.032 m against the 0.21 m link; binding passive mu 0.744, above the mu = 0.6 used"},
      {"name": "EI x 0.3522, J_p = 0.09681 kg m^2, J_h = 0.0064 kg m^2", "hub_inertia": 0.0064, "EI_factor": 0.3522464982998, "payload_rotary_inertia": 0.09680773194501098, "primary": false, "natural_frequencies": [19.499999994758046, 65.99999999920203], "mu_passive_limit": [1.9931030539473127, 0.724643777162179], "reason": "misprint reading of the hub inertia (6.4e-03 kg m^2, printed 6.4e-02); payload radius of gyration 0.402 m against the 0.21 m link; binding passive mu 0.725, above the mu = 0.6 used"}]
    unit: ''
    reason: "every solution of the search in the box (python -m replicate.forbes2012.link_solutions --write; tests/forbes2012/test_link_solutions.py holds them to a fresh search)"
