# Declared tolerances of `python -m replicate diff --tolerances workflow/diff-tolerances.yaml A B`
# (schema: workflow/schemas/diff-tolerances.schema.json; reader: replicate.diff.load_tolerances).
#
# Two builds of one commit on one machine differ only in the OpenBLAS kernel (and so in NumPy's
# SIMD paths), and compute the same model to within an ulp. What the method determines (J2 of an
# optimum, statuses, verdicts) agrees to round-off or to the searches' resolution; what it leaves
# undetermined (the coordinates of an optimum whose J2 is flat, and everything simulated with that
# design) moves by more. These rules say, field by field, how much each may move and why.
#
# Key: <file>:<field path>, a glob. <file> is the last three components of the file's path on
# side A, <paper>/<result>/summary.json or <paper>/<result>/<name>.mcap in a results tree.
#   summary value   values.<name> then the element: [i] a list index, .<key> a mapping key
#                   forbes2011/table2/summary.json:values.h_optimized[2][0]
#                   forbes2011/full_order/summary.json:values.starts.eq7.J2
#   MCAP field      <topic>.<field>, the whole column (all samples)
#                   forbes2011/table2/responses_optimized.mcap:/n5_nominal.u
#                   robustness/montecarlo/samples.mcap:/forbes2011.forbes2011_full_order_alpha
# In a glob * matches any run of characters (/ . [ ] included), ? one character; the rest is literal.
# The first rule whose key matches an element is its rule. An element is equal when
# |a - b| <= atol + rtol * max(|a|, |b|) with its rule's tolerances or with --rtol/--atol (a rule only
# widens); an element no rule matches keeps --rtol/--atol (default 1e-9, 1e-12).
# Never toleranced, whatever a rule says: strings, booleans, null against a number, integers on both
# sides (counts: iterations, evaluations), shapes and lengths, a summary's status, MCAP log_time, and
# in tree mode every row status and claim verdict of report.json.
#
# Each rule: its tolerance is safety_factor x the largest difference the two builds of measured_on
# show in the elements it decides (`measured`, beyond --rtol/--atol), rounded up to two digits, in
# rtol for values (atol = 0), in atol for time series, for values that cross zero and for
# coordinates whose spread is of their own size. J2 values have their own rules ahead of their
# result's coordinates, so no coordinate rule covers a J2, a count or a status.
# tests/test_diff_tolerances.py checks the file against the schema and, where the two builds exist,
# recomputes every `measured` and the tolerance from it.

measured_on: "commit 94f07e1 (main after issue 29, which changed the Forbes 2011 primary weight family to 'torque + rate noise + tip force', and issue 31), built twice on one machine by benchmarks/bench_kernels.py --envs env unset, one thread: OpenBLAS 0.3.30 Haswell kernel (OPENBLAS_CORETYPE=Haswell OPENBLAS_L2_SIZE=512, the environment's) against SkylakeX (both variables unset); every rule re-measured there by workflow/scripts/remeasure_tolerances.py (earlier: commit 68d8606, re-measured at fd4b343)"
safety_factor: 10
rules:
  # What the method does not determine (undetermined: true; not compared at all): an optimizer's
  # path, or a property of the one member of a flat valley the search returned. Added after the
  # kernel builds of issue 24 differed in exactly these fields (env kernel vs OPENBLAS unset vs
  # NumPy AVX-512 off, commit 8f3abed); statuses and verdicts are still compared exactly.
  - key: "forbes2011/design_spread/summary.json:values.*.slots*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "the ends of the near-optimal set's searches (J2, coordinates x, the optimizer's flag and message per slot): each search runs down a flat valley from a perturbed start, and where it stops is what the result exists to sample; what the set determines is compared below (its spreads), and the counts n_in_band, n_below_band and the unstable cells exactly"
  - key: "forbes2011/design_spread/summary.json:values.report_note"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "the report's sentence on the design spread, which prints the set's largest map spread and its ratio to the band (a sample statistic, compared as a number in values.determined)"
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.*iterations*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "SLSQP / L-BFGS-B iteration counts of each family's searches: the paths through flat valleys separate after ~300 evaluations (95 vs 104, 536 vs 155 between kernels)"
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.*nfev*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "objective evaluation counts of each family's searches: path, as the iteration counts"
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.*messages*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "optimizer messages, which name the exchange rounds and grid size the path took (3 rounds / 147 points vs 2 / 144)"
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.spr_active_by_design.table2_n5"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "whether the SPR constraint is active (slack <= families.ACTIVE = 1e-6) at the Ritz n = 5 member of the valley the search returned: +7.9e-6 on one kernel, on the boundary on another; the family's spr_active, which decides rows, holds through n = 3 on every kernel"
  - key: "forbes2011/table2/summary.json:values.optimized[*].iterations"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "SLSQP iterations of the Table 2 re-optimization: path (137 vs 91 at n = 3 at commit 94f07e1; 116 vs 90 before issue 29 changed the primary family)"
  - key: "forbes2011/table2/summary.json:values.optimized[*].message"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "SLSQP messages of the Table 2 re-optimization, which name the exchange rounds the path took"
  - key: "forbes2011/twolink_full_order/summary.json:values.starts.*.iterations"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "L-BFGS-B iterations of the two-link full-order search from each start: path (563 vs 644)"
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.iterations*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "sequential-LMI iteration counts (cold, warm): the path through a flat valley (252 vs 251 cold iterations at commit 94f07e1, 30 vs 20 warm ones at fd4b343)"
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.J2_history_warm*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "J2 per iteration of the warm-started sequential-LMI run, and so the history's length (31 vs 21 at commit fd4b343): the path; its end is compared by its own rules (the cold history is a path too)"
  - key: "forbes2011/twolink_tracking/summary.json:values.*_feedback_only_nfev"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "right-hand-side calls of the adaptive integrator in each design's feedback-only slew (issue 29): the steps it takes, a path (40482 vs 39323 for the decoupled design between kernels); the slew's errors and torques are compared below"
  # damaren2000/fig?
  - key: "damaren2000/fig?/*.mcap:/errors.tip_error"
    rtol: 0.0
    atol: 1.2e-11
    measured: {rel: 4.3e-7, abs: 1.1e-12}
    reason: "Round-off level: Damaren 2000 Figs. 4-5 simulated tip error (a difference of two nearly equal signals). At most 1.1e-12 apart (peak |x| 0.038); atol = 10x."
  # forbes2011/calibration
  - key: "forbes2011/calibration/summary.json:values.relative_residual*"
    rtol: 3.3e-7
    atol: 0.0
    measured: {rel: 3.3e-8, abs: 1.8e-11}
    reason: "Round-off level: the calibration's relative residuals of the weight fit. The two kernels differ by 3.3e-08 relative (1.8e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.stationarity_residual*"
    rtol: 1.7e-8
    atol: 0.0
    measured: {rel: 1.6e-9, abs: 2.2e-11}
    reason: "Round-off level: the calibration's stationarity residuals. The two kernels differ by 1.6e-09 relative (2.2e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.weights_fitted.*"
    rtol: 5.9e-8
    atol: 0.0
    measured: {rel: 5.9e-9, abs: 1.2e-8}
    reason: "Round-off level: the fitted weights (a linear least-squares fit). The two kernels differ by 5.9e-09 relative (1.2e-08 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.max_rel_err_by_family*"
    rtol: 7.2e-8
    atol: 0.0
    measured: {rel: 7.2e-9, abs: 5.7e-11}
    reason: "Round-off level: the fit's largest relative error per family. The two kernels differ by 7.2e-09 relative (5.7e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.max_gain_by_family.*"
    rtol: 0.73
    atol: 0.0
    measured: {rel: 0.073, abs: 6.2e+2}
    reason: "Flat valley: the largest designed gain per noise family (the Ritz pole a and Kp of the family's designs), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.073 relative (6.2e+02 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.relative_residual*"
    rtol: 8.7e-6
    atol: 0.0
    measured: {rel: 8.6e-7, abs: 1.0e-10}
    reason: "Round-off level: each family's relative residuals. The two kernels differ by 8.6e-07 relative (1e-10 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.stationarity_residual*"
    rtol: 2.0e-6
    atol: 0.0
    measured: {rel: 1.9e-7, abs: 1.0e-9}
    reason: "Round-off level: each family's stationarity residuals. The two kernels differ by 1.9e-07 relative (1e-09 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.weights_fitted.*"
    rtol: 5.9e-8
    atol: 0.0
    measured: {rel: 5.9e-9, abs: 1.5e-8}
    reason: "Round-off level: each family's fitted weights. The two kernels differ by 5.9e-09 relative (1.5e-08 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.max_rel_err"
    rtol: 7.2e-8
    atol: 0.0
    measured: {rel: 7.2e-9, abs: 5.7e-11}
    reason: "Round-off level: each family's largest relative fit error. The two kernels differ by 7.2e-09 relative (5.7e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.full_order_starts.eq7.J2"
    rtol: 0.0035
    atol: 0.0
    measured: {rel: 0.00034, abs: 0.00079}
    reason: "J2 at the end of a search: the full-order search from the eq. (7) start under the 'torque + rate noise' weights (not the winner of the family's full-order design). The two kernels' searches stop 0.00034 relative (0.00079 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise + tip force.designs.full_order_*eq7*J2*"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (a start of the full-order search, not its winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.*J2*"
    rtol: 0.00074
    atol: 0.0
    measured: {rel: 7.3e-5, abs: 0.00017}
    reason: "J2 at the end of a search: the designs re-optimized under the 'torque + rate noise' weights (Table 2 Ritz, third order, full order). The two kernels' searches stop 7.3e-05 relative (0.00017 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/calibration/summary.json:values.families.*.*J2*"
    rtol: 1.1e-5
    atol: 0.0
    measured: {rel: 1.1e-6, abs: 3.0e-6}
    reason: "J2 at the end of a search: the designs re-optimized under the other two families' weights. The two kernels' searches stop 1.1e-06 relative (3e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.third_order_x*"
    rtol: 0.0
    atol: 3.5e+24
    measured: {rel: 0.55, abs: 3.5e+23}
    reason: "Flat valley: the third-order coordinates re-optimized under the 'torque + rate noise' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.55 relative (3.5e+23 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.*_x*"
    rtol: 0.0
    atol: 4.0e+4
    measured: {rel: 1.2, abs: 4.0e+3}
    reason: "Flat valley: the optimizer coordinates (Ritz, third-order, full-order and eq. (7) x vectors) of the designs re-optimized under the 'torque + rate noise' weights, where Kp itself moves 3311 -> 7306, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.2 relative (4e+03 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.h2_*"
    rtol: 0.0087
    atol: 0.0
    measured: {rel: 0.00086, abs: 0.86}
    reason: "Flat valley: Kp and min Re g of the H2-optimal design re-optimized under each family's weights (a bounded 1-D search over Kp), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00086 relative (0.86 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.gains.h2_Kp"
    rtol: 0.0087
    atol: 0.0
    measured: {rel: 0.00086, abs: 0.86}
    reason: "Flat valley: Kp of the H2-optimal design re-optimized under each family's weights, as listed with the gains, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00086 relative (0.86 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.*Kp*"
    rtol: 0.0
    atol: 4.0e+4
    measured: {rel: 0.55, abs: 4.0e+3}
    reason: "Flat valley: Kp of the designs re-optimized under the 'torque + rate noise' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.55 relative (4e+03 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.gains.ritz_a*"
    rtol: 0.0
    atol: 6.3e+3
    measured: {rel: 0.073, abs: 6.2e+2}
    reason: "Flat valley: the Ritz pole a of the designs re-optimized under the 'torque + rate noise' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.073 relative (6.2e+02 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.torque + rate noise.designs.*spr_slack*"
    rtol: 0.0078
    atol: 0.0
    measured: {rel: 0.00077, abs: 0.0011}
    reason: "Flat valley: the SPR slacks (min Re g margins) of the designs re-optimized under the 'torque + rate noise' weights, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00077 relative (0.0011 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.full_order_*x*"
    rtol: 0.0
    atol: 1.7e+2
    measured: {rel: 2.0, abs: 16.0}
    reason: "Flat valley: the full-order and eq. (7) coordinate vectors re-optimized under the other two families' weights (sign flips: a gauge), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 2 relative (16 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.ritz_x*"
    rtol: 0.0
    atol: 37.0
    measured: {rel: 0.61, abs: 3.7}
    reason: "Flat valley: the Ritz coordinates (Kp, a, h) re-optimized under the other two families' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.61 relative (3.7 absolute) apart; atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.third_order_x*"
    rtol: 0.26
    atol: 0.0
    measured: {rel: 0.025, abs: 7.1e+10}
    reason: "Flat valley: the third-order coordinates re-optimized under the other two families' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.025 relative (7.1e+10 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.*spr_slack*"
    rtol: 0.0
    atol: 1.6
    measured: {rel: 1.0, abs: 0.16}
    reason: "Flat valley: the SPR slacks (min Re g margin) of the designs re-optimized under the other two families' weights, zero where the constraint is active, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1 relative (0.16 absolute); atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.gains.ritz_a*"
    rtol: 0.18
    atol: 0.0
    measured: {rel: 0.017, abs: 1.5}
    reason: "Flat valley: the Ritz pole a re-optimized under the other two families' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.017 relative (1.5 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families.*.designs.gains.*Kp*"
    rtol: 0.0053
    atol: 0.0
    measured: {rel: 0.00052, abs: 0.0021}
    reason: "Flat valley: Kp of the Ritz, third-order and full-order designs re-optimized under the other two families' weights, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00052 relative (0.0021 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.max_abs_relative_residual"
    rtol: 7.2e-8
    atol: 0.0
    measured: {rel: 7.2e-9, abs: 1.8e-11}
    reason: "Round-off level: the calibration's largest relative residual of the weight fit (issue 29). The two kernels differ by 7.2e-09 relative (1.8e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.relative_residual*"
    rtol: 1.9e-5
    atol: 0.0
    measured: {rel: 1.8e-6, abs: 1.1e-10}
    reason: "Round-off level: each basis' and family's relative residuals of the weight fit (issue 29: the fit per clamped basis). The two kernels differ by 1.8e-06 relative (1.1e-10 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.log_weights_fitted*"
    rtol: 1.4e-7
    atol: 0.0
    measured: {rel: 1.3e-8, abs: 1.2e-8}
    reason: "Round-off level: each basis' and family's fitted log weights (a linear least-squares fit). The two kernels differ by 1.3e-08 relative (1.2e-08 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.weights_fitted.*"
    rtol: 1.3e-7
    atol: 0.0
    measured: {rel: 1.2e-8, abs: 1.5e-8}
    reason: "Round-off level: each basis' and family's fitted weights (a linear least-squares fit). The two kernels differ by 1.2e-08 relative (1.5e-08 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.max_rel_err"
    rtol: 7.2e-8
    atol: 0.0
    measured: {rel: 7.2e-9, abs: 5.7e-11}
    reason: "Round-off level: each basis' and family's largest relative fit error. The two kernels differ by 7.2e-09 relative (5.7e-11 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.fit_cost"
    rtol: 1.3e-7
    atol: 0.0
    measured: {rel: 1.2e-8, abs: 3.5e-12}
    reason: "Round-off level: each basis' and family's fit cost (half the sum of squared residuals). The two kernels differ by 1.2e-08 relative (3.5e-12 absolute); rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.torque + rate noise + tip force.J2.full_order_eq7"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights per basis (a start of the full-order search, not its winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.torque + rate noise.J2.*"
    rtol: 0.00074
    atol: 0.0
    measured: {rel: 7.3e-5, abs: 0.00017}
    reason: "J2 at the end of a search: the designs re-optimized under the 'torque + rate noise' weights per basis (Table 2 Ritz, third order, full order, eq. (7), H2 optimal). The two kernels' searches stop 7.3e-05 relative (0.00017 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.J2.*"
    rtol: 1.1e-5
    atol: 0.0
    measured: {rel: 1.1e-6, abs: 3.0e-6}
    reason: "J2 at the end of a search: the designs re-optimized under the other two families' weights per basis. The two kernels' searches stop 1.1e-06 relative (3e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.h2_bound"
    rtol: 4.2e-6
    atol: 0.0
    measured: {rel: 4.2e-7, abs: 9.5e-7}
    reason: "J2 at the end of a search: the H2-optimal J2 per basis and family (the bound the SPR designs are measured against; a bounded 1-D search over Kp). The two kernels' searches stop 4.2e-07 relative (9.5e-07 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.printed_minus_h2_bound*"
    rtol: 0.0
    atol: 9.6e-6
    measured: {rel: 1.9e-6, abs: 9.5e-7}
    reason: "A difference of J2 values, each at its search's resolution: the printed Table 2 designs' J2 minus the H2 bound, per basis and family. The two kernels differ by 1.9e-06 relative (9.5e-07 absolute); atol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.h2_*"
    rtol: 0.0087
    atol: 0.0
    measured: {rel: 0.00086, abs: 0.86}
    reason: "Flat valley: Kp and min Re g of the H2-optimal design per basis and family (a bounded 1-D search over Kp), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00086 relative (0.86 absolute) apart; rtol = 10x."
  - key: "forbes2011/calibration/summary.json:values.families_by_basis.*.max_gain"
    rtol: 0.73
    atol: 0.0
    measured: {rel: 0.073, abs: 6.2e+2}
    reason: "Flat valley: the largest designed gain per basis and family (the Ritz pole a and Kp of the family's designs), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.073 relative (6.2e+02 absolute); rtol = 10x."
  # forbes2011/full_order
  - key: "forbes2011/full_order/summary.json:values.J2_eq7_by_family.torque + rate noise + tip force"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design re-optimized under the 'torque + rate noise + tip force' weights (a start, not the winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.*J2_by_family.torque + rate noise"
    rtol: 0.00074
    atol: 0.0
    measured: {rel: 7.3e-5, abs: 0.00017}
    reason: "J2 at the end of a search: the full-order designs re-optimized under the 'torque + rate noise' weights. The two kernels' searches stop 7.3e-05 relative (0.00017 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.J2_eq7"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (the primary family since issue 29), the J2 the result reports for eq. (7) (a start of the full-order search, not its winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.J2_eq7_best"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (the primary family since issue 29), the best eq. (7) J2 (a start of the full-order search, not its winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.J2_eq7_best_by_family.torque + rate noise + tip force"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (the primary family since issue 29), its best eq. (7) J2 as listed per family (a start, not the winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.starts.eq7.J2_start"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (the primary family since issue 29), the J2 of the eq. (7) start of the full-order search (not its winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/full_order/summary.json:values.robustness_map.J2*"
    rtol: 0.00035
    atol: 0.0
    measured: {rel: 3.5e-5, abs: 0.00024}
    reason: "Flat valley: the full-order design's J2 off nominal (robustness map, 15 x 15 EI x tip-mass grid), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.5e-05 relative (0.00024 absolute); rtol = 10x."
  - key: "forbes2011/full_order/summary.json:values.*J2*"
    rtol: 7.5e-5
    atol: 0.0
    measured: {rel: 7.4e-6, abs: 1.7e-5}
    reason: "J2 at the end of a search: the full-order design, its starts and the families' re-optimizations. The two kernels' searches stop 7.4e-06 relative (1.7e-05 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/full_order/summary.json:values.eq7_x*"
    rtol: 0.0
    atol: 1.4e+2
    measured: {rel: 1.3, abs: 13.0}
    reason: "Flat valley: the eq. (7) start's coordinates, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.3 relative (13 absolute) apart; atol = 10x."
  - key: "forbes2011/full_order/summary.json:values.Kp"
    rtol: 0.00015
    atol: 0.0
    measured: {rel: 1.4e-5, abs: 4.4e-5}
    reason: "Flat valley: the full-order design's Kp, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.4e-05 relative (4.4e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/full_order/summary.json:values.closed_loop_poles*"
    rtol: 0.0
    atol: 2.0
    measured: {rel: 0.0026, abs: 0.19}
    reason: "Flat valley: the full-order design's closed-loop poles (real and imaginary parts), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0026 relative (0.19 absolute); atol = 10x."
  - key: "forbes2011/full_order/summary.json:values.lim_w2_re_g"
    rtol: 0.0
    atol: 1.2e+2
    measured: {rel: 0.0001, abs: 11.0}
    reason: "Flat valley: the full-order design's high-frequency limit of w^2 Re g, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0001 relative (11 absolute); atol = 10x."
  - key: "forbes2011/full_order/summary.json:values.robustness_map.spectral_abscissa*"
    rtol: 0.0016
    atol: 0.0
    measured: {rel: 0.00016, abs: 5.3e-5}
    reason: "Flat valley: the full-order design's spectral abscissa off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00016 relative (5.3e-05 absolute); rtol = 10x."
  - key: "forbes2011/full_order/summary.json:values.*dc_gain_db*"
    rtol: 0.0014
    atol: 0.0
    measured: {rel: 0.00013, abs: 0.00065}
    reason: "Flat valley: the DC gain of the full-order design, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00013 relative (0.00065 absolute); rtol = 10x."
  - key: "forbes2011/full_order/summary.json:values.*slowest_pole"
    rtol: 0.0015
    atol: 0.0
    measured: {rel: 0.00015, abs: 4.8e-5}
    reason: "Flat valley: the slowest closed-loop pole of the full-order design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00015 relative (4.8e-05 absolute); rtol = 10x."
  - key: "forbes2011/full_order/summary.json:values.*overshoot_pct"
    rtol: 5.9e-5
    atol: 0.0
    measured: {rel: 5.8e-6, abs: 0.00014}
    reason: "Flat valley: the step overshoot of the full-order design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 5.8e-06 relative (0.00014 absolute); rtol = 10x."
  # forbes2011/h2_optimal
  - key: "forbes2011/h2_optimal/summary.json:values.robustness_map.J2*"
    rtol: 9.8e-6
    atol: 0.0
    measured: {rel: 9.7e-7, abs: 5.1e-6}
    reason: "Flat valley: the H2-optimal design's J2 off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9.7e-07 relative (5.1e-06 absolute); rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.*J2*"
    rtol: 4.2e-6
    atol: 0.0
    measured: {rel: 4.2e-7, abs: 9.5e-7}
    reason: "J2 at the end of a search: the H2-optimal (LQG) design, J2 minimized over Kp. The two kernels' searches stop 4.2e-07 relative (9.5e-07 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/h2_optimal/summary.json:values.closed_loop_poles*"
    rtol: 0.0
    atol: 0.00023
    measured: {rel: 2.4e-5, abs: 2.2e-5}
    reason: "Flat valley: the H2-optimal design's closed-loop poles, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.4e-05 relative (2.2e-05 absolute); atol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.Kp"
    rtol: 0.00016
    atol: 0.0
    measured: {rel: 1.6e-5, abs: 4.9e-5}
    reason: "Flat valley: Kp of the H2-optimal design (a bounded 1-D search over log Kp, stopping at its xatol), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.6e-05 relative (4.9e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.lim_w2_re_g"
    rtol: 1.4e-7
    atol: 0.0
    measured: {rel: 1.4e-8, abs: 0.0015}
    reason: "Flat valley: the high-frequency limit of w^2 Re g of the H2-optimal design, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.4e-08 relative (0.0015 absolute); rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.robustness_map.spectral_abscissa*"
    rtol: 5.9e-5
    atol: 0.0
    measured: {rel: 5.9e-6, abs: 1.7e-6}
    reason: "Flat valley: the H2-optimal design's spectral abscissa off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 5.9e-06 relative (1.7e-06 absolute); rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.*dc_gain_db*"
    rtol: 0.00035
    atol: 0.0
    measured: {rel: 3.5e-5, abs: 0.00017}
    reason: "Flat valley: the DC gain of the H2-optimal design, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.5e-05 relative (0.00017 absolute); rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.*slowest_pole"
    rtol: 4.1e-6
    atol: 0.0
    measured: {rel: 4.1e-7, abs: 1.3e-7}
    reason: "Flat valley: the slowest closed-loop pole of the H2-optimal design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 4.1e-07 relative (1.3e-07 absolute); rtol = 10x."
  - key: "forbes2011/h2_optimal/summary.json:values.*overshoot_pct"
    rtol: 0.00027
    atol: 0.0
    measured: {rel: 2.6e-5, abs: 0.00051}
    reason: "Flat valley: the step overshoot of the H2-optimal design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.6e-05 relative (0.00051 absolute); rtol = 10x."
  # forbes2011/model
  - key: "forbes2011/model/summary.json:values.convergence.J2_at_published*"
    rtol: 7.5e-7
    atol: 0.0
    measured: {rel: 7.4e-8, abs: 2.4e-7}
    reason: "Round-off level: Table 2's printed designs evaluated on models of 1 to 6 elastic modes; the difference grows with the model order. The two kernels differ by 7.4e-08 relative (2.4e-07 absolute); rtol = 10x."
  - key: "forbes2011/model/summary.json:values.convergence.J2_reoptimized_n1*"
    rtol: 5.1e-8
    atol: 0.0
    measured: {rel: 5.0e-9, abs: 1.5e-8}
    reason: "J2 at the end of a search: the n = 1 Ritz design re-optimized on models of 1 to 6 elastic modes. The two kernels' searches stop 5e-09 relative (1.5e-08 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/model/summary.json:values.convergence.Kp_reoptimized_n1*"
    rtol: 0.00015
    atol: 0.0
    measured: {rel: 1.5e-5, abs: 4.0e-5}
    reason: "Flat valley: Kp of the n = 1 Ritz design re-optimized on the larger models, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.5e-05 relative (4e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/model/summary.json:values.premise_mu08.omega_min_re_g_damped"
    rtol: 0.12
    atol: 0.0
    measured: {rel: 0.011, abs: 0.00012}
    reason: "Flat valley: the frequency of min Re g of the damped mu = 0.8 plant, the argmin of a function that is flat at its minimum, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.011 relative (0.00012 absolute); rtol = 10x."
  # forbes2011/ordering
  - key: "forbes2011/ordering/summary.json:values.J2_eq7"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.0011}
    reason: "J2 at the end of a search: the eq. (7) full-order design under the 'torque + rate noise + tip force' weights (the primary family since issue 29), as compared in the ordering (not the full-order winner). The two kernels' searches stop 0.00039 relative (0.0011 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/ordering/summary.json:values.ritz_decrease_per_order*"
    rtol: 0.0
    atol: 1.2e-9
    measured: {rel: 6.1e-9, abs: 1.2e-10}
    reason: "A difference of J2 values, each at its search's resolution: the J2 decrease per Ritz order. The two kernels differ by 6.1e-09 relative (1.2e-10 absolute); atol = 10x."
  - key: "forbes2011/ordering/summary.json:values.spread_of_spr_designs"
    rtol: 0.0
    atol: 9.0e-9
    measured: {rel: 1.2e-8, abs: 9.0e-10}
    reason: "A difference of J2 values, each at its search's resolution: the spread of the SPR designs' J2. The two kernels differ by 1.2e-08 relative (9e-10 absolute); atol = 10x."
  # forbes2011/ritz_escape
  # forbes2011/table2
  - key: "forbes2011/table2/summary.json:values.J2_by_family.torque + rate noise*"
    rtol: 0.00057
    atol: 0.0
    measured: {rel: 5.7e-5, abs: 0.00013}
    reason: "J2 at the end of a search: Table 2's Ritz designs re-optimized under the 'torque + rate noise' weights. The two kernels' searches stop 5.7e-05 relative (0.00013 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/table2/summary.json:values.optimized*.tip_mass_x1.5.J2"
    rtol: 1.3e-6
    atol: 0.0
    measured: {rel: 1.3e-7, abs: 2.9e-7}
    reason: "Flat valley: J2 of Table 2's optimized designs with the tip mass x 1.5 (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.3e-07 relative (2.9e-07 absolute); rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.robustness_map_n5.J2*"
    rtol: 2.1e-6
    atol: 0.0
    measured: {rel: 2.0e-7, abs: 1.5e-6}
    reason: "Flat valley: the n = 5 Ritz design's J2 off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2e-07 relative (1.5e-06 absolute); rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.flatness*.rel_J2_decrease"
    rtol: 0.0
    atol: 2.5e-10
    measured: {rel: 3.7e-9, abs: 2.5e-11}
    reason: "A difference of J2 values, each at its search's resolution: the relative J2 decrease of Table 2's flatness probe. The two kernels differ by 3.7e-09 relative (2.5e-11 absolute); atol = 10x."
  - key: "forbes2011/table2/summary.json:values.flatness*.max_rel_parameter_change"
    rtol: 1.5e-5
    atol: 0.0
    measured: {rel: 1.4e-6, abs: 3.5e-6}
    reason: "Flat valley: the flatness probe's largest relative change of a coordinate for a J2 change within the band, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.4e-06 relative (3.5e-06 absolute); rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.h_optimized*"
    rtol: 0.0
    atol: 0.0053
    measured: {rel: 8.6e-6, abs: 0.00052}
    reason: "Flat valley: the Ritz coefficients h of Table 2's optimized n = 3..5 designs (n = 1, 2 agree to 1e-9), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 8.6e-06 relative (0.00052 absolute) apart; atol = 10x."
  - key: "forbes2011/table2/summary.json:values.optimized*.h[*"
    rtol: 0.0
    atol: 0.0053
    measured: {rel: 8.6e-6, abs: 0.00052}
    reason: "Flat valley: the Ritz coefficients h of Table 2's optimized n = 3..5 designs, as listed per design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 8.6e-06 relative (0.00052 absolute) apart; atol = 10x."
  - key: "forbes2011/table2/summary.json:values.a_optimized*"
    rtol: 8.8e-6
    atol: 0.0
    measured: {rel: 8.8e-7, abs: 2.9e-5}
    reason: "Flat valley: the Ritz pole a of Table 2's optimized n = 3..5 designs, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 8.8e-07 relative (2.9e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.optimized*.a"
    rtol: 8.8e-6
    atol: 0.0
    measured: {rel: 8.8e-7, abs: 2.9e-5}
    reason: "Flat valley: the Ritz pole a of Table 2's optimized n = 3..5 designs, as listed per design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 8.8e-07 relative (2.9e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.Kp_optimized*"
    rtol: 2.0e-6
    atol: 0.0
    measured: {rel: 2.0e-7, abs: 5.5e-7}
    reason: "Flat valley: Kp of Table 2's optimized designs, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 2e-07 relative (5.5e-07 absolute) apart; rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.optimized*.Kp"
    rtol: 2.0e-6
    atol: 0.0
    measured: {rel: 2.0e-7, abs: 5.5e-7}
    reason: "Flat valley: Kp of Table 2's optimized designs, as listed per design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 2e-07 relative (5.5e-07 absolute) apart; rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.*closed_loop_poles*"
    rtol: 0.0
    atol: 0.0018
    measured: {rel: 9.7e-6, abs: 0.00017}
    reason: "Flat valley: the closed-loop poles of Table 2's optimized designs, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9.7e-06 relative (0.00017 absolute); atol = 10x."
  - key: "forbes2011/table2/summary.json:values.robustness_map_n5.spectral_abscissa*"
    rtol: 0.0
    atol: 2.0e-5
    measured: {rel: 1.5e-6, abs: 2.0e-6}
    reason: "Flat valley: the n = 5 design's spectral abscissa off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.5e-06 relative (2e-06 absolute); atol = 10x."
  - key: "forbes2011/table2/summary.json:values.*lim_w2_re_g"
    rtol: 0.0
    atol: 1.2
    measured: {rel: 5.3e-6, abs: 0.12}
    reason: "Flat valley: the high-frequency limit of w^2 Re g of Table 2's optimized designs, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 5.3e-06 relative (0.12 absolute); atol = 10x."
  - key: "forbes2011/table2/summary.json:values.*dc_gain_db*"
    rtol: 4.8e-5
    atol: 0.0
    measured: {rel: 4.8e-6, abs: 5.0e-5}
    reason: "Flat valley: the DC gain of Table 2's optimized designs, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 4.8e-06 relative (5e-05 absolute); rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.*slowest_pole"
    rtol: 9.7e-5
    atol: 0.0
    measured: {rel: 9.7e-6, abs: 1.0e-5}
    reason: "Flat valley: the slowest closed-loop pole of Table 2's optimized designs (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9.7e-06 relative (1e-05 absolute); rtol = 10x."
  - key: "forbes2011/table2/summary.json:values.*overshoot_pct"
    rtol: 0.00069
    atol: 0.0
    measured: {rel: 6.9e-5, abs: 0.00033}
    reason: "Flat valley: the step overshoot of Table 2's optimized designs (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 6.9e-05 relative (0.00033 absolute); rtol = 10x."
  # forbes2011/table4
  - key: "forbes2011/table4/summary.json:values.tracking_payload_*_J2_linear"
    rtol: 0.0009
    atol: 0.0
    measured: {rel: 9.0e-5, abs: 0.0093}
    reason: "Flat valley: the tracking J2 of Table 4's n = 5 design with the payload x 0.5 and x 1.5 (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9e-05 relative (0.0093 absolute); rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.J2_at_published*"
    rtol: 2.6e-5
    atol: 0.0
    measured: {rel: 2.6e-6, abs: 0.00041}
    reason: "J2 at the end of a search: Table 4's printed designs with Kp and Z re-optimized (and its ratio to the printed J2). The two kernels' searches stop 2.6e-06 relative (0.00041 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/table4/summary.json:values.*J2*"
    rtol: 1.6e-5
    atol: 0.0
    measured: {rel: 1.5e-6, abs: 0.00021}
    reason: "J2 at the end of a search: Table 4's optimized designs (n = 1..5, chain and independent) and the n = 5 design's nominal tracking J2. The two kernels' searches stop 1.5e-06 relative (0.00021 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/table4/summary.json:values.tracking_*"
    rtol: 0.013
    atol: 0.0
    measured: {rel: 0.0013, abs: 3.2e-6}
    reason: "Flat valley: the tracking errors, peak elastic deflection and peak torques of Table 4's n = 5 design (nominal, payload x 0.5, x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0013 relative (3.2e-06 absolute); rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.Kp_*"
    rtol: 0.012
    atol: 0.0
    measured: {rel: 0.0012, abs: 0.0028}
    reason: "Flat valley: the 2 x 2 Kp of Table 4's designs (optimized, and with the printed h), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0012 relative (0.0028 absolute) apart; rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.Z_*"
    rtol: 0.018
    atol: 0.0
    measured: {rel: 0.0017, abs: 0.0018}
    reason: "Flat valley: the 2 x 2 Z of Table 4's designs (optimized, and with the printed h), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0017 relative (0.0018 absolute) apart; rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.a_optimized*"
    rtol: 0.006
    atol: 0.0
    measured: {rel: 0.0006, abs: 0.19}
    reason: "Flat valley: the Ritz pole a of Table 4's optimized designs, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0006 relative (0.19 absolute) apart; rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.h_*"
    rtol: 0.026
    atol: 0.0
    measured: {rel: 0.0026, abs: 0.17}
    reason: "Flat valley: the Ritz coefficients h of Table 4's designs (optimized, and the printed h normalized), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0026 relative (0.17 absolute) apart; rtol = 10x."
  - key: "forbes2011/table4/summary.json:values.frequency.*.min_hermitian*"
    rtol: 0.0
    atol: 0.0036
    measured: {rel: 0.082, abs: 0.00036}
    reason: "Flat valley: the smallest eigenvalue of the Hermitian part of Table 4's controllers on the frequency grid (the SPR margin, near zero where the constraint is active), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.082 relative (0.00036 absolute); atol = 10x."
  - key: "forbes2011/table4/summary.json:values.frequency.*.sigma_max*"
    rtol: 0.025
    atol: 0.0
    measured: {rel: 0.0024, abs: 0.0005}
    reason: "Flat valley: the largest singular value of Table 4's controllers on the frequency grid, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0024 relative (0.0005 absolute); rtol = 10x."
  # forbes2011/third_order
  - key: "forbes2011/third_order/summary.json:values.J2_by_family.torque + rate noise"
    rtol: 0.00045
    atol: 0.0
    measured: {rel: 4.5e-5, abs: 0.0001}
    reason: "J2 at the end of a search: the third-order design re-optimized under the 'torque + rate noise' weights. The two kernels' searches stop 4.5e-05 relative (0.0001 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/third_order/summary.json:values.robustness_map.J2*"
    rtol: 7.3e-5
    atol: 0.0
    measured: {rel: 7.3e-6, abs: 5.7e-5}
    reason: "Flat valley: the third-order design's J2 off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 7.3e-06 relative (5.7e-05 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.*J2*"
    rtol: 7.3e-7
    atol: 0.0
    measured: {rel: 7.3e-8, abs: 1.6e-7}
    reason: "J2 at the end of a search: the third-order design, its start and the other families' re-optimizations. The two kernels' searches stop 7.3e-08 relative (1.6e-07 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/third_order/summary.json:values.?"
    rtol: 0.00054
    atol: 0.0
    measured: {rel: 5.3e-5, abs: 1.5}
    reason: "Flat valley: the third-order coordinates a, b, c, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 5.3e-05 relative (1.5 absolute) apart; rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.k?"
    rtol: 0.0012
    atol: 0.0
    measured: {rel: 0.00011, abs: 2.8e+5}
    reason: "Flat valley: the third-order gains k1, k2, k3, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00011 relative (2.8e+05 absolute) apart; rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.numerator*"
    rtol: 0.00058
    atol: 0.0
    measured: {rel: 5.8e-5, abs: 5.3}
    reason: "Flat valley: the third-order controller's numerator coefficients, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 5.8e-05 relative (5.3 absolute) apart; rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.Kp"
    rtol: 0.00013
    atol: 0.0
    measured: {rel: 1.3e-5, abs: 3.7e-5}
    reason: "Flat valley: the third-order design's Kp, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 1.3e-05 relative (3.7e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.spr_slack"
    rtol: 0.00029
    atol: 0.0
    measured: {rel: 2.8e-5, abs: 1.9e-6}
    reason: "Flat valley: the third-order design's SPR slack (0.065: the constraint is not active at this design), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.8e-05 relative (1.9e-06 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.closed_loop_poles*"
    rtol: 0.0
    atol: 0.025
    measured: {rel: 0.00011, abs: 0.0024}
    reason: "Flat valley: the third-order design's closed-loop poles, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00011 relative (0.0024 absolute); atol = 10x."
  - key: "forbes2011/third_order/summary.json:values.robustness_map.spectral_abscissa*"
    rtol: 0.00078
    atol: 0.0
    measured: {rel: 7.7e-5, abs: 9.5e-5}
    reason: "Flat valley: the third-order design's spectral abscissa off nominal (robustness map), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 7.7e-05 relative (9.5e-05 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.lim_w2_re_g"
    rtol: 0.00021
    atol: 0.0
    measured: {rel: 2.1e-5, abs: 1.4}
    reason: "Flat valley: the third-order design's high-frequency limit of w^2 Re g, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.1e-05 relative (1.4 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.*dc_gain_db*"
    rtol: 3.8e-5
    atol: 0.0
    measured: {rel: 3.7e-6, abs: 3.8e-5}
    reason: "Flat valley: the DC gain of the third-order design, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.7e-06 relative (3.8e-05 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.*slowest_pole"
    rtol: 0.00011
    atol: 0.0
    measured: {rel: 1.0e-5, abs: 9.9e-6}
    reason: "Flat valley: the slowest closed-loop pole of the third-order design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1e-05 relative (9.9e-06 absolute); rtol = 10x."
  - key: "forbes2011/third_order/summary.json:values.*overshoot_pct"
    rtol: 0.00093
    atol: 0.0
    measured: {rel: 9.2e-5, abs: 0.00063}
    reason: "Flat valley: the step overshoot of the third-order design (nominal, tip mass x 1.5), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9.2e-05 relative (0.00063 absolute); rtol = 10x."
  # forbes2011/twolink_decoupled
  - key: "forbes2011/twolink_decoupled/summary.json:values.tracking_payload_*_J2_linear"
    rtol: 3.3e-6
    atol: 0.0
    measured: {rel: 3.3e-7, abs: 2.4e-5}
    reason: "Flat valley: the decoupled design's tracking J2 with the payload x 0.5 and x 1.5 (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.3e-07 relative (2.4e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.*J2*"
    rtol: 1.3e-6
    atol: 0.0
    measured: {rel: 1.3e-7, abs: 0.00085}
    reason: "J2 at the end of a search: the decoupled two-link design (J2, J2 squared, both conventions, nominal tracking J2). The two kernels' searches stop 1.3e-07 relative (0.00085 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_decoupled/summary.json:values.tracking_*"
    rtol: 0.0017
    atol: 0.0
    measured: {rel: 0.00017, abs: 8.3e-7}
    reason: "Flat valley: the decoupled design's tracking errors, peak elastic deflection and peak torques, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00017 relative (8.3e-07 absolute); rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.Kp*"
    rtol: 0.00033
    atol: 0.0
    measured: {rel: 3.2e-5, abs: 4.1e-5}
    reason: "Flat valley: the decoupled design's 2 x 2 Kp, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 3.2e-05 relative (4.1e-05 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.channel_parameters*"
    rtol: 0.0036
    atol: 0.0
    measured: {rel: 0.00036, abs: 7.2e+7}
    reason: "Flat valley: the per-channel third-order coordinates a, b, c, k1..k3 of the decoupled design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00036 relative (7.2e+07 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.numerators*"
    rtol: 0.0029
    atol: 0.0
    measured: {rel: 0.00029, abs: 41.0}
    reason: "Flat valley: the per-channel numerator coefficients of the decoupled design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.00029 relative (41 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.high_frequency_limit"
    rtol: 0.00031
    atol: 0.0
    measured: {rel: 3.0e-5, abs: 0.2}
    reason: "Flat valley: the decoupled design's high-frequency limit, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3e-05 relative (0.2 absolute); rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.frequency.min_hermitian*"
    rtol: 0.27
    atol: 0.0
    measured: {rel: 0.027, abs: 7.3e-5}
    reason: "Flat valley: the decoupled controller's Hermitian-part minimum eigenvalue on the frequency grid, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.027 relative (7.3e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_decoupled/summary.json:values.frequency.sigma_max*"
    rtol: 0.0017
    atol: 0.0
    measured: {rel: 0.00017, abs: 1.2e-5}
    reason: "Flat valley: the decoupled controller's largest singular value on the frequency grid, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00017 relative (1.2e-05 absolute); rtol = 10x."
  # forbes2011/twolink_full_order
  - key: "forbes2011/twolink_full_order/summary.json:values.tracking_payload_*_J2_linear"
    rtol: 0.025
    atol: 0.0
    measured: {rel: 0.0024, abs: 0.17}
    reason: "Flat valley: the two-link full-order design's tracking J2 with the payload x 0.5 and x 1.5 (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0024 relative (0.17 absolute); rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.starts.eq7.J2_search"
    rtol: 9.9e-5
    atol: 0.0
    measured: {rel: 9.8e-6, abs: 0.00068}
    reason: "J2 at the end of a search: the two-link full-order search from the eq. (7) start (the winner). The two kernels' searches stop 9.8e-06 relative (0.00068 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_full_order/summary.json:values.starts.*.J2_search"
    rtol: 0.0036
    atol: 0.0
    measured: {rel: 0.00035, abs: 0.025}
    reason: "J2 at the end of a search: the two-link full-order searches from the decoupled and Table 4 n = 5 starts (not the winners: 71.4 to 71.5 and 70.6 against the winner's 69.3). The two kernels' searches stop 0.00035 relative (0.025 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_full_order/summary.json:values.J2_eq7"
    rtol: 0.0018
    atol: 0.0
    measured: {rel: 0.00017, abs: 0.013}
    reason: "J2 at the end of a search: the eq. (7) two-link design at the end of its weight search (diag Q, Qc, R: flat-valley coordinates, below), as reported. The two kernels' searches stop 0.00017 relative (0.013 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_full_order/summary.json:values.*eq7*J2*"
    rtol: 0.0018
    atol: 0.0
    measured: {rel: 0.00017, abs: 0.013}
    reason: "J2 at the end of a search: the eq. (7) two-link design at the end of its weight search (diag Q, Qc, R: flat-valley coordinates, below), the full-order search's start. The two kernels' searches stop 0.00017 relative (0.013 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_full_order/summary.json:values.*J2*"
    rtol: 9.9e-5
    atol: 0.0
    measured: {rel: 9.8e-6, abs: 0.00068}
    reason: "J2 at the end of a search: the two-link full-order design, its nominal tracking J2, the lower-order designs it is compared with and its starts. The two kernels' searches stop 9.8e-06 relative (0.00068 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_full_order/summary.json:values.tracking_*"
    rtol: 0.062
    atol: 0.0
    measured: {rel: 0.0062, abs: 2.9e-5}
    reason: "Flat valley: the two-link full-order design's tracking errors, peak elastic deflection and peak torques, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0062 relative (2.9e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.eq7_diag_Qc*"
    rtol: 0.0
    atol: 30.0
    measured: {rel: 0.22, abs: 3.0}
    reason: "Flat valley: the eq. (7) weight diag Qc of the two-link eq. (7) design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.22 relative (3 absolute) apart; atol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.eq7_diag_Q*"
    rtol: 0.0
    atol: 3.3e+2
    measured: {rel: 0.1, abs: 32.0}
    reason: "Flat valley: the eq. (7) weight diag Q of the two-link eq. (7) design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.1 relative (32 absolute) apart; atol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.eq7_diag_R*"
    rtol: 0.21
    atol: 0.0
    measured: {rel: 0.02, abs: 1.1}
    reason: "Flat valley: the eq. (7) weight diag R of the two-link eq. (7) design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.02 relative (1.1 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.eq7_Kp*"
    rtol: 0.033
    atol: 0.0
    measured: {rel: 0.0032, abs: 0.0051}
    reason: "Flat valley: Kp of the two-link eq. (7) design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0032 relative (0.0051 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.Kp*"
    rtol: 0.0031
    atol: 0.0
    measured: {rel: 0.0003, abs: 0.00065}
    reason: "Flat valley: Kp of the two-link full-order design, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.0003 relative (0.00065 absolute) apart; rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.*controller_poles_max_abs"
    rtol: 0.0039
    atol: 0.0
    measured: {rel: 0.00039, abs: 0.62}
    reason: "Flat valley: the largest controller pole magnitude of the two-link full-order and eq. (7) designs, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00039 relative (0.62 absolute); rtol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.high_frequency_limit"
    rtol: 0.0
    atol: 7.4
    measured: {rel: 0.16, abs: 0.73}
    reason: "Flat valley: the two-link full-order controller's high-frequency limit, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.16 relative (0.73 absolute); atol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.*frequency.min_hermitian*"
    rtol: 0.0
    atol: 0.12
    measured: {rel: 0.77, abs: 0.012}
    reason: "Flat valley: the Hermitian-part minimum eigenvalue of the two-link full-order and eq. (7) controllers on the frequency grid, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.77 relative (0.012 absolute); atol = 10x."
  - key: "forbes2011/twolink_full_order/summary.json:values.*frequency.sigma_max*"
    rtol: 0.36
    atol: 0.0
    measured: {rel: 0.035, abs: 0.017}
    reason: "Flat valley: the largest singular value of the two-link full-order and eq. (7) controllers on the frequency grid, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.035 relative (0.017 absolute); rtol = 10x."
  # forbes2011/twolink_model
  - key: "forbes2011/twolink_model/summary.json:values.energy_relative_drift"
    rtol: 0.0
    atol: 0.00038
    measured: {rel: 0.33, abs: 3.7e-5}
    reason: "Round-off level: the integrator's relative energy drift, itself an integration error (~1e-4) that depends on the steps the adaptive integrator takes. The two kernels differ by 0.33 relative (3.7e-05 absolute); atol = 10x."
  - key: "forbes2011/twolink_model/summary.json:values.residue_sweep.*.lambda_min_over_rigid*"
    rtol: 0.00023
    atol: 0.0
    measured: {rel: 2.2e-5, abs: 1.4e-10}
    reason: "Round-off level: the smallest eigenvalue of each elastic residue's symmetric part over the rigid residue's largest (payload sweep, mass only and mass and inertia scalings), a small eigenvalue (1e-7 to 1e-3 of the rigid one) of a linearization at heavy payloads. The two kernels differ by 2.2e-05 relative (1.4e-10 absolute); rtol = 10x."
  - key: "forbes2011/twolink_model/summary.json:values.residue_lambda_rate_ratio*"
    rtol: 0.00023
    atol: 0.0
    measured: {rel: 2.2e-5, abs: 0.0022}
    reason: "Round-off level: the ratios lambda_min(x100) / lambda_min(x1000) of those small eigenvalues per elastic mode, the quotient of two round-off-level values. The two kernels differ by 2.2e-05 relative (0.0022 absolute); rtol = 10x."
  - key: "forbes2011/twolink_model/summary.json:values.residue_rate_ratio*"
    rtol: 2.2e-8
    atol: 0.0
    measured: {rel: 2.1e-9, abs: 2.1e-8}
    reason: "Round-off level: the misalignment rate ratios (theta(x100) - theta_lim) / (theta(x1000) - theta_lim) per elastic mode. The two kernels differ by 2.1e-09 relative (2.1e-08 absolute); rtol = 10x."
  # forbes2011/twolink_ordering
  - key: "forbes2011/twolink_ordering/summary.json:values.*full_order_eq7*"
    rtol: 0.0018
    atol: 0.0
    measured: {rel: 0.00017, abs: 0.013}
    reason: "J2 at the end of a search: the two-link eq. (7) design at the end of its weight search. The two kernels' searches stop 0.00017 relative (0.013 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_ordering/summary.json:values.J2_conventions_by_design.full_order.*"
    rtol: 0.0002
    atol: 0.0
    measured: {rel: 2.0e-5, abs: 0.094}
    reason: "J2 at the end of a search: the two-link full-order design in both J2 conventions. The two kernels' searches stop 2e-05 relative (0.094 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_ordering/summary.json:values.*J2*"
    rtol: 0.00015
    atol: 0.0
    measured: {rel: 1.4e-5, abs: 0.13}
    reason: "J2 at the end of a search: the two-link designs compared in the ordering (decoupled, Table 4 Ritz, full order; both conventions). The two kernels' searches stop 1.4e-05 relative (0.13 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "forbes2011/twolink_ordering/summary.json:values.convention_ratio_spread*"
    rtol: 9.1e-5
    atol: 0.0
    measured: {rel: 9.0e-6, abs: 1.4e-5}
    reason: "J2 at the end of a search: the spread of ratios of the two-link designs' J2 values across conventions. The two kernels' searches stop 9e-06 relative (1.4e-05 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_ordering/summary.json:values.decoupled_over_full_order"
    rtol: 9.9e-5
    atol: 0.0
    measured: {rel: 9.9e-6, abs: 1.2e-5}
    reason: "J2 at the end of a search: the ratio of the decoupled and full-order designs' J2. The two kernels' searches stop 9.9e-06 relative (1.2e-05 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  # forbes2011/twolink_tracking
  - key: "forbes2011/twolink_tracking/summary.json:values.decoupled_tracking_payload_*_J2_linear"
    rtol: 3.3e-6
    atol: 0.0
    measured: {rel: 3.3e-7, abs: 2.4e-5}
    reason: "Flat valley: the decoupled design's tracking J2 with the payload x 0.5 and x 1.5 (off nominal; as in twolink_decoupled), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.3e-07 relative (2.4e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.decoupled_tracking_J2_linear"
    rtol: 6.4e-7
    atol: 0.0
    measured: {rel: 6.3e-8, abs: 5.2e-6}
    reason: "J2 at the end of a search: the decoupled design's nominal tracking J2 (its design J2, as in twolink_decoupled). The two kernels' searches stop 6.3e-08 relative (5.2e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_tracking/summary.json:values.decoupled_tracking_*"
    rtol: 0.0017
    atol: 0.0
    measured: {rel: 0.00017, abs: 8.3e-7}
    reason: "Flat valley: the decoupled design's tracking errors, peak elastic deflection and peak torques (as in twolink_decoupled), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00017 relative (8.3e-07 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.full_order_tracking_payload_*_J2_linear"
    rtol: 0.025
    atol: 0.0
    measured: {rel: 0.0024, abs: 0.17}
    reason: "Flat valley: the full-order design's tracking J2 with the payload x 0.5 and x 1.5 (off nominal; as in twolink_full_order), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0024 relative (0.17 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.full_order_tracking_J2_linear"
    rtol: 9.9e-5
    atol: 0.0
    measured: {rel: 9.8e-6, abs: 0.00068}
    reason: "J2 at the end of a search: the full-order design's nominal tracking J2 (its design J2, as in twolink_full_order). The two kernels' searches stop 9.8e-06 relative (0.00068 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_tracking/summary.json:values.full_order_tracking_*"
    rtol: 0.062
    atol: 0.0
    measured: {rel: 0.0062, abs: 2.9e-5}
    reason: "Flat valley: the full-order design's tracking errors, peak elastic deflection and peak torques (as in twolink_full_order), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0062 relative (2.9e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.ritz_n5_tracking_payload_*_J2_linear"
    rtol: 0.0009
    atol: 0.0
    measured: {rel: 9.0e-5, abs: 0.0093}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's tracking J2 with the payload x 0.5 and x 1.5 (off nominal; as in table4), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 9e-05 relative (0.0093 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.ritz_n5_tracking_J2_linear"
    rtol: 6.1e-6
    atol: 0.0
    measured: {rel: 6.0e-7, abs: 5.8e-5}
    reason: "J2 at the end of a search: the Table 4 n = 5 Ritz design's nominal tracking J2 (its design J2, as in table4). The two kernels' searches stop 6e-07 relative (5.8e-05 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/twolink_tracking/summary.json:values.ritz_n5_tracking_*"
    rtol: 0.013
    atol: 0.0
    measured: {rel: 0.0013, abs: 3.2e-6}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's tracking errors, peak elastic deflection and peak torques (as in table4), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0013 relative (3.2e-06 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.decoupled_feedback_only_*"
    rtol: 0.00069
    atol: 0.0
    measured: {rel: 6.8e-5, abs: 1.5e-5}
    reason: "Flat valley: the decoupled design's tracking in the feedback-only slew (issue 29, item 6: no feedforward, to the 10 s horizon; peak, RMS and final tip error, peak torques), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 6.8e-05 relative (1.5e-05 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.full_order_feedback_only_*"
    rtol: 0.031
    atol: 0.0
    measured: {rel: 0.003, abs: 0.0012}
    reason: "Flat valley: the full-order design's tracking in the feedback-only slew (issue 29, item 6: no feedforward, to the 10 s horizon; peak, RMS and final tip error, peak torques), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.003 relative (0.0012 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.ritz_n5_feedback_only_*"
    rtol: 0.008
    atol: 0.0
    measured: {rel: 0.0008, abs: 0.00018}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's tracking in the feedback-only slew (issue 29, item 6: no feedforward, to the 10 s horizon; peak, RMS and final tip error, peak torques), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0008 relative (0.00018 absolute); rtol = 10x."
  - key: "forbes2011/twolink_tracking/summary.json:values.*_over_full_order_*"
    rtol: 0.04
    atol: 0.0
    measured: {rel: 0.0039, abs: 0.01}
    reason: "Flat valley: the ratios of the decoupled and Ritz designs' tracking measures (RMS error, residual tip rate) to the full-order design's, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0039 relative (0.01 absolute); rtol = 10x."
  # forbes2011/weights_sensitivity
  - key: "forbes2011/weights_sensitivity/summary.json:values.*max_abs_J2_residual*"
    rtol: 7.2e-8
    atol: 0.0
    measured: {rel: 7.2e-9, abs: 1.8e-11}
    reason: "Round-off level: the largest J2 residual of the weight sets (a fit residual). The two kernels differ by 7.2e-09 relative (1.8e-11 absolute); rtol = 10x."
  - key: "forbes2011/weights_sensitivity/summary.json:values.sets*.h2_map.J2*"
    rtol: 5.0e-5
    atol: 0.0
    measured: {rel: 5.0e-6, abs: 1.4e-5}
    reason: "Flat valley: the H2-optimal designs' J2 off nominal per weight set, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 5e-06 relative (1.4e-05 absolute); rtol = 10x."
  - key: "forbes2011/weights_sensitivity/summary.json:values.sets*.ritz5_J2"
    rtol: 4.9e-6
    atol: 0.0
    measured: {rel: 4.9e-7, abs: 1.4e-6}
    reason: "J2 at the end of a search: the n = 5 Ritz design per weight set. The two kernels' searches stop 4.9e-07 relative (1.4e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "forbes2011/weights_sensitivity/summary.json:values.sets*.h2_map.spectral_abscissa*"
    rtol: 0.0043
    atol: 0.0
    measured: {rel: 0.00043, abs: 0.00036}
    reason: "Flat valley: the H2-optimal designs' spectral abscissa off nominal per weight set, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00043 relative (0.00036 absolute); rtol = 10x."
  - key: "forbes2011/weights_sensitivity/summary.json:values.sets*.h2_J2"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the H2-optimal design per weight set. The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "forbes2011/weights_sensitivity/summary.json:values.sets*.h2_*"
    rtol: 0.00079
    atol: 0.0
    measured: {rel: 7.8e-5, abs: 0.0003}
    reason: "Flat valley: Kp of the H2-optimal design per weight set (a bounded 1-D search) and its min Re g, coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 7.8e-05 relative (0.0003 absolute) apart; rtol = 10x."
  # forbes2012/margins
  - key: "forbes2012/margins/summary.json:values.hybrid_*"
    rtol: 1.5e-6
    atol: 0.0
    measured: {rel: 1.5e-7, abs: 2.3e-6}
    reason: "Round-off level: the hybrid design and its margins (generalized-KYP SDP, then margins on a grid). The two kernels differ by 1.5e-07 relative (2.3e-06 absolute); rtol = 10x."
  - key: "forbes2012/margins/summary.json:values.all_crossings*"
    rtol: 8.0e-8
    atol: 0.0
    measured: {rel: 7.9e-9, abs: 1.4e-7}
    reason: "Round-off level: every gain and phase crossover of the designs. The two kernels differ by 7.9e-09 relative (1.4e-07 absolute); rtol = 10x."
  - key: "forbes2012/margins/summary.json:values.margins_vs_modal_damping_fixed_controllers*"
    rtol: 1.1e-7
    atol: 0.0
    measured: {rel: 1.1e-8, abs: 1.4e-7}
    reason: "Round-off level: the margins against modal damping with the controllers fixed. The two kernels differ by 1.1e-08 relative (1.4e-07 absolute); rtol = 10x."
  - key: "forbes2012/margins/summary.json:values.max_pole_real_vs_modal_damping*"
    rtol: 2.9e-5
    atol: 0.0
    measured: {rel: 2.8e-6, abs: 1.0e-6}
    reason: "Round-off level: the largest closed-loop pole real part against modal damping (eigenvalues of a nearly defective matrix). The two kernels differ by 2.8e-06 relative (1e-06 absolute); rtol = 10x."
  - key: "forbes2012/margins/summary.json:values.weight_sweep*"
    rtol: 6.3e-5
    atol: 0.0
    measured: {rel: 6.2e-6, abs: 5.0e-5}
    reason: "Round-off level: the weight sweep (one H2 design and its margins per weight). The two kernels differ by 6.2e-06 relative (5e-05 absolute); rtol = 10x."
  - key: "forbes2012/margins/summary.json:values.whatif_hybrid_*"
    rtol: 2.8e-7
    atol: 0.0
    measured: {rel: 2.8e-8, abs: 9.8e-7}
    reason: "Round-off level: the margins of the hybrid design with the what-if G1 and G1* controllers. The two kernels differ by 2.8e-08 relative (9.8e-07 absolute); rtol = 10x."
  # forbes2012/counterfactual
  - key: "forbes2012/counterfactual/summary.json:values.*.needed"
    rtol: 1.9e-8
    atol: 0.0
    measured: {rel: 1.9e-9, abs: 1.0e-8}
    reason: "Round-off level: the parameter value each counterfactual reading needs for the paper's statement to hold (a brentq root of the model's criterion), in the findings and in what_would_agree. The two kernels differ by 1.9e-09 relative (1e-08 absolute); rtol = 10x."
  - key: "forbes2012/counterfactual/summary.json:values.*.rel_change"
    rtol: 2.1e-8
    atol: 0.0
    measured: {rel: 2.1e-9, abs: 1.7e-8}
    reason: "Round-off level: the relative change from the printed value to the needed one, of each counterfactual reading. The two kernels differ by 2.1e-09 relative (1.7e-08 absolute); rtol = 10x."
  - key: "forbes2012/counterfactual/summary.json:values.*.log10_change"
    rtol: 1.1e-8
    atol: 0.0
    measured: {rel: 1.0e-9, abs: 8.2e-10}
    reason: "Round-off level: the log10 of the change from the printed value to the needed one, of each counterfactual reading. The two kernels differ by 1e-09 relative (8.2e-10 absolute); rtol = 10x."
  - key: "forbes2012/counterfactual/summary.json:values.*also_moves*.after"
    rtol: 1.8e-8
    atol: 0.0
    measured: {rel: 1.8e-9, abs: 1.2e-9}
    reason: "Round-off level: the other model quantities a counterfactual reading moves, after the change. The two kernels differ by 1.8e-09 relative (1.2e-09 absolute); rtol = 10x."
  # forbes2012/tracking
  - key: "forbes2012/tracking/summary.json:values.rms_*"
    rtol: 1.6e-7
    atol: 0.0
    measured: {rel: 1.5e-8, abs: 3.1e-11}
    reason: "Round-off level: the simulated RMS tracking errors. The two kernels differ by 1.5e-08 relative (3.1e-11 absolute); rtol = 10x."
  - key: "forbes2012/tracking/summary.json:values.max_pole_real_*"
    rtol: 7.4e-8
    atol: 0.0
    measured: {rel: 7.3e-9, abs: 1.0e-9}
    reason: "Round-off level: the largest closed-loop pole real part. The two kernels differ by 7.3e-09 relative (1e-09 absolute); rtol = 10x."
  - key: "forbes2012/tracking/summary.json:values.testbed_sensitivity_*"
    rtol: 1.5e-7
    atol: 0.0
    measured: {rel: 1.5e-8, abs: 2.5e-11}
    reason: "Round-off level: the testbed sensitivity table. The two kernels differ by 1.5e-08 relative (2.5e-11 absolute); rtol = 10x."
  # forbes2011/design_spread and the Monte Carlo over its sets (issue 24, item 2)
  - key: "forbes2011/design_spread/summary.json:values.table2_n5.J2_spread*"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the lowest and highest J2 of the re-optimized Ritz n = 5 design's near-optimal set (members within the 1e-5 band). The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "forbes2011/design_spread/summary.json:values.table2_n5.relative_gradient*"
    rtol: 0.0
    atol: 1.5e-6
    measured: {rel: 0.0038, abs: 1.5e-7}
    reason: "Flat valley: the relative gradient max |x_i dJ2/dx_i| / J2 of each member of the re-optimized Ritz n = 5 design's set: a property of where each search stopped in the valley. The two kernels differ by 0.0038 relative (1.5e-07 absolute); atol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.table2_n5.*"
    rtol: 0.00011
    atol: 0.0
    measured: {rel: 1.0e-5, abs: 5.1e-6}
    reason: "Flat valley: the re-optimized Ritz n = 5 design's near-optimal set's spreads (Kp, roll-off, gain on GAIN_GRID, J2 per map cell, the map's largest J2): the range over 6 or 7 members of a flat valley, a sample statistic of where the searches stopped. The two kernels differ by 1e-05 relative (5.1e-06 absolute); rtol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.third_order.J2_spread*"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the lowest and highest J2 of the third-order design's near-optimal set (members within the 1e-5 band). The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "forbes2011/design_spread/summary.json:values.third_order.relative_gradient*"
    rtol: 0.0
    atol: 0.00037
    measured: {rel: 0.9, abs: 3.6e-5}
    reason: "Flat valley: the relative gradient max |x_i dJ2/dx_i| / J2 of each member of the third-order design's set: a property of where each search stopped in the valley. The two kernels differ by 0.9 relative (3.6e-05 absolute); atol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.third_order.*"
    rtol: 0.00091
    atol: 0.0
    measured: {rel: 9.0e-5, abs: 0.00027}
    reason: "Flat valley: the third-order design's near-optimal set's spreads (Kp, roll-off, gain on GAIN_GRID, J2 per map cell, the map's largest J2): the range over 6 or 7 members of a flat valley, a sample statistic of where the searches stopped. The two kernels differ by 9e-05 relative (0.00027 absolute); rtol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.full_order.J2_spread*"
    rtol: 2.3e-7
    atol: 0.0
    measured: {rel: 2.2e-8, abs: 6.2e-8}
    reason: "J2 at the end of a search: the lowest and highest J2 of the full-order design's near-optimal set (members within the 1e-5 band). The two kernels differ by 2.2e-08 relative (6.2e-08 absolute); rtol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.full_order.relative_gradient*"
    rtol: 0.0
    atol: 5.5e-5
    measured: {rel: 0.74, abs: 5.5e-6}
    reason: "Flat valley: the relative gradient max |x_i dJ2/dx_i| / J2 of each member of the full-order design's set: a property of where each search stopped in the valley. The two kernels differ by 0.74 relative (5.5e-06 absolute); atol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.full_order.*"
    rtol: 0.36
    atol: 0.0
    measured: {rel: 0.035, abs: 0.016}
    reason: "Flat valley: the full-order design's near-optimal set's spreads (Kp, roll-off, gain on GAIN_GRID, J2 per map cell, the map's largest J2): the range over 6 or 7 members of a flat valley, a sample statistic of where the searches stopped. The two kernels differ by 0.035 relative (0.016 absolute); rtol = 10x."
  - key: "forbes2011/design_spread/summary.json:values.determined*"
    rtol: 0.0
    atol: 0.15
    measured: {rel: 0.75, abs: 0.014}
    reason: "Flat valley: the relative spreads of the sets (a range over 6 or 7 members divided by its level): a sample statistic, of its own size between kernels. The two kernels differ by 0.75 relative (0.014 absolute); atol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_full_order_design_spread*"
    rtol: 0.0037
    atol: 0.0
    measured: {rel: 0.00036, abs: 0.00012}
    reason: "Flat valley: the Monte Carlo statistics' [lo, hi] over the single-link full-order design's near-optimal set (results/forbes2011/design_spread), set by where the members' searches stopped, on the same sampled plants. The two kernels differ by 0.00036 relative (0.00012 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_third_order_design_spread*"
    rtol: 0.00021
    atol: 0.0
    measured: {rel: 2.1e-5, abs: 2.1e-5}
    reason: "Flat valley: the Monte Carlo statistics' [lo, hi] over the single-link third-order design's near-optimal set (results/forbes2011/design_spread), set by where the members' searches stopped, on the same sampled plants. The two kernels differ by 2.1e-05 relative (2.1e-05 absolute); rtol = 10x."
  # robustness/montecarlo
  - key: "robustness/montecarlo/summary.json:values.forbes2012_*"
    rtol: 1.8e-6
    atol: 0.0
    measured: {rel: 1.7e-7, abs: 0.00042}
    reason: "Round-off level: the Forbes 2012 designs' Monte Carlo statistics. The two kernels differ by 1.7e-07 relative (0.00042 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_full_order_nominal_cost"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the single-link full-order design's nominal cost (its J2). The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_full_order_*"
    rtol: 0.0016
    atol: 0.0
    measured: {rel: 0.00015, abs: 5.1e-5}
    reason: "Flat valley: the single-link full-order design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00015 relative (5.1e-05 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_full_order_cost"
    rtol: 1.6e-5
    atol: 0.0
    measured: {rel: 1.6e-6, abs: 6.9e-6}
    reason: "Flat valley: the single-link full-order design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.6e-06 relative (6.9e-06 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_full_order_alpha"
    rtol: 0.0016
    atol: 0.0
    measured: {rel: 0.00015, abs: 5.1e-5}
    reason: "Flat valley: the single-link full-order design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00015 relative (5.1e-05 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_h2_optimal_nominal_cost"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the H2-optimal design's nominal cost (its J2). The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_h2_optimal_*"
    rtol: 7.0e-6
    atol: 0.0
    measured: {rel: 7.0e-7, abs: 7.1e-7}
    reason: "Flat valley: the H2-optimal design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 7e-07 relative (7.1e-07 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_h2_optimal_cost"
    rtol: 4.0e-6
    atol: 0.0
    measured: {rel: 3.9e-7, abs: 7.2e-7}
    reason: "Flat valley: the H2-optimal design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 3.9e-07 relative (7.2e-07 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_h2_optimal_alpha"
    rtol: 7.0e-6
    atol: 0.0
    measured: {rel: 7.0e-7, abs: 2.2e-7}
    reason: "Flat valley: the H2-optimal design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 7e-07 relative (2.2e-07 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_third_order_nominal_cost"
    rtol: 0.0
    atol: 0.0
    measured: {rel: 0.0, abs: 0.0}
    reason: "J2 at the end of a search: the third-order design's nominal cost (its J2). The two kernels agree within --rtol/--atol; rtol = atol = 0 keeps it there (a later rule for this result's coordinates must not cover it)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_third_order_*"
    rtol: 0.00052
    atol: 0.0
    measured: {rel: 5.1e-5, abs: 8.9e-5}
    reason: "Flat valley: the third-order design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 5.1e-05 relative (8.9e-05 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_third_order_cost"
    rtol: 8.9e-6
    atol: 0.0
    measured: {rel: 8.9e-7, abs: 3.0e-6}
    reason: "Flat valley: the third-order design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 8.9e-07 relative (3e-06 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_third_order_alpha"
    rtol: 0.0014
    atol: 0.0
    measured: {rel: 0.00014, abs: 0.00022}
    reason: "Flat valley: the third-order design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00014 relative (0.00022 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_decoupled_nominal_cost"
    rtol: 5.2e-7
    atol: 0.0
    measured: {rel: 5.1e-8, abs: 4.2e-6}
    reason: "J2 at the end of a search: the decoupled two-link design's nominal cost (its J2). The two kernels' searches stop 5.1e-08 relative (4.2e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_decoupled_*"
    rtol: 0.00013
    atol: 0.0
    measured: {rel: 1.3e-5, abs: 0.00051}
    reason: "Flat valley: the decoupled two-link design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 1.3e-05 relative (0.00051 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_decoupled_cost"
    rtol: 4.9e-5
    atol: 0.0
    measured: {rel: 4.8e-6, abs: 0.00056}
    reason: "Flat valley: the decoupled two-link design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 4.8e-06 relative (0.00056 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_decoupled_alpha"
    rtol: 0.00021
    atol: 0.0
    measured: {rel: 2.1e-5, abs: 9.1e-7}
    reason: "Flat valley: the decoupled two-link design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.1e-05 relative (9.1e-07 absolute); rtol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_full_order_nominal_cost"
    rtol: 9.9e-5
    atol: 0.0
    measured: {rel: 9.9e-6, abs: 0.00068}
    reason: "J2 at the end of a search: the two-link full-order design's nominal cost (its J2). The two kernels' searches stop 9.9e-06 relative (0.00068 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_full_order_*"
    rtol: 0.0
    atol: 2.7e+2
    measured: {rel: 0.12, abs: 26.0}
    reason: "Flat valley: the two-link full-order design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.12 relative (26 absolute); atol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_full_order_cost"
    rtol: 0.63
    atol: 0.0
    measured: {rel: 0.063, abs: 26.0}
    reason: "Flat valley: the two-link full-order design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.063 relative (26 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_full_order_alpha"
    rtol: 0.0
    atol: 0.027
    measured: {rel: 0.14, abs: 0.0026}
    reason: "Flat valley: the two-link full-order design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.14 relative (0.0026 absolute); atol = 10x."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_ritz_n5_nominal_cost"
    rtol: 2.8e-7
    atol: 0.0
    measured: {rel: 2.8e-8, abs: 3.6e-6}
    reason: "J2 at the end of a search: the Table 4 n = 5 Ritz design's nominal cost (its J2). The two kernels' searches stop 2.8e-08 relative (3.6e-06 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "robustness/montecarlo/summary.json:values.forbes2011_twolink_ritz_n5_*"
    rtol: 0.003
    atol: 0.0
    measured: {rel: 0.00029, abs: 0.0022}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's Monte Carlo statistics of cost and decay rate alpha over the sampled plants (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.00029 relative (0.0022 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_ritz_n5_cost"
    rtol: 0.00024
    atol: 0.0
    measured: {rel: 2.4e-5, abs: 0.0035}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's cost per sampled plant (off nominal), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 2.4e-05 relative (0.0035 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2011*.forbes2011_twolink_ritz_n5_alpha"
    rtol: 0.003
    atol: 0.0
    measured: {rel: 0.0003, abs: 7.7e-6}
    reason: "Flat valley: the Table 4 n = 5 Ritz design's decay rate alpha per sampled plant, set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.0003 relative (7.7e-06 absolute); rtol = 10x."
  - key: "robustness/montecarlo/samples.mcap:/forbes2012.*"
    rtol: 3.6e-6
    atol: 0.0
    measured: {rel: 3.6e-7, abs: 0.00042}
    reason: "Round-off level: the Forbes 2012 designs' cost and alpha per sampled plant. The two kernels differ by 3.6e-07 relative (0.00042 absolute); rtol = 10x."
  # synthesis/forbes2011_spr_h2
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.J2_history[*"
    rtol: 0.0
    atol: 0.0
    undetermined: true
    reason: "J2 per iteration of the cold-start sequential-LMI run, and so the history's length (253 vs 252 between kernels at commit 94f07e1): the path; its end is compared by its own rule (J2_cold_start)"
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.J2_certified"
    rtol: 0.0031
    atol: 0.0
    measured: {rel: 0.00031, abs: 0.00085}
    reason: "J2 at the end of a search: the certified synthesis design (its KYP certificate's SDP, Clarabel plus sqrtm, returns a Pc 3.4e-3 apart). The two kernels' searches stop 0.00031 relative (0.00085 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.J2_impulse"
    rtol: 0.0031
    atol: 0.0
    measured: {rel: 0.00031, abs: 0.00085}
    reason: "J2 at the end of a search: the certified design's J2 by impulse responses (the cross-check of J2_certified). The two kernels' searches stop 0.00031 relative (0.00085 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (above core.decide.J2_BAND = 1e-4: what a decision makes of it shows in the row statuses and claim verdicts, which are compared exactly)."
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.*J2*"
    rtol: 6.9e-5
    atol: 0.0
    measured: {rel: 6.8e-6, abs: 2.3e-5}
    reason: "J2 at the end of a search: the synthesis' designs (warm start, NLP designs, cold start, warm-started certified design, its history). The two kernels' searches stop 6.8e-06 relative (2.3e-05 absolute) apart, round-off carried through the stopping tolerance (the end points may differ, the J2 does not beyond this); rtol = 10x (below core.decide.J2_BAND = 1e-4)."
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.Kp*"
    rtol: 0.23
    atol: 0.0
    measured: {rel: 0.022, abs: 0.067}
    reason: "Flat valley: Kp of the synthesis designs (cold and warm), coordinates of an optimum whose J2 is flat (the J2 has its own, tighter rule). The two kernels' optima are 0.022 relative (0.067 absolute) apart; rtol = 10x."
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.*gap*"
    rtol: 0.0
    atol: 0.0031
    measured: {rel: 0.052, abs: 0.00031}
    reason: "A difference of J2 values, each at its search's resolution: the synthesis' relative gaps (cold start to the best NLP design, certified design to the bound). The two kernels differ by 0.052 relative (0.00031 absolute); atol = 10x."
  - key: "synthesis/forbes2011_spr_h2/summary.json:values.min_re_g"
    rtol: 0.0
    atol: 6.7e-7
    measured: {rel: 0.38, abs: 6.6e-8}
    reason: "Flat valley: the certified design's min Re g (SPR margin, ~1e-7: of its own size between kernels), set by the coordinates of a flat-valley optimum, not by its J2. The two kernels differ by 0.38 relative (6.6e-08 absolute); atol = 10x."
  # forbes2011/full_order
  - key: "forbes2011/full_order/responses.mcap:*.rho"
    rtol: 0.0
    atol: 0.00013
    measured: {rel: 0.023, abs: 1.3e-5}
    reason: "Flat valley: the tip deflection rho of the single-link full-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.3e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/full_order/responses.mcap:*.rho_mu"
    rtol: 0.0
    atol: 0.00013
    measured: {rel: 0.087, abs: 1.2e-5}
    reason: "Flat valley: the output rho_mu of the single-link full-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.2e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/full_order/responses.mcap:*.rhodot"
    rtol: 0.0
    atol: 0.00012
    measured: {rel: 0.04, abs: 1.2e-5}
    reason: "Flat valley: the tip rate of the single-link full-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.2e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/full_order/responses.mcap:*.u"
    rtol: 0.0
    atol: 0.0017
    measured: {rel: 0.27, abs: 0.00016}
    reason: "Flat valley: the control u of the single-link full-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 0.00016 apart (peak |x| 5.4); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/h2_optimal
  - key: "forbes2011/h2_optimal/responses.mcap:*.rho"
    rtol: 0.0
    atol: 0.00014
    measured: {rel: 0.026, abs: 1.3e-5}
    reason: "Flat valley: the tip deflection rho of the H2-optimal design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.3e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/h2_optimal/responses.mcap:*.rho_mu"
    rtol: 0.0
    atol: 0.00013
    measured: {rel: 0.11, abs: 1.3e-5}
    reason: "Flat valley: the output rho_mu of the H2-optimal design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.3e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/h2_optimal/responses.mcap:*.rhodot"
    rtol: 0.0
    atol: 9.9e-5
    measured: {rel: 0.041, abs: 9.8e-6}
    reason: "Flat valley: the tip rate of the H2-optimal design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 9.8e-06 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/h2_optimal/responses.mcap:*.u"
    rtol: 0.0
    atol: 0.00039
    measured: {rel: 0.19, abs: 3.8e-5}
    reason: "Flat valley: the control u of the H2-optimal design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3.8e-05 apart (peak |x| 5.4); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/third_order
  - key: "forbes2011/third_order/responses.mcap:*.rho"
    rtol: 0.0
    atol: 0.00012
    measured: {rel: 0.86, abs: 1.1e-5}
    reason: "Flat valley: the tip deflection rho of the third-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.1e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/third_order/responses.mcap:*.rho_mu"
    rtol: 0.0
    atol: 0.00011
    measured: {rel: 0.38, abs: 1.1e-5}
    reason: "Flat valley: the output rho_mu of the third-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.1e-05 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/third_order/responses.mcap:*.rhodot"
    rtol: 0.0
    atol: 8.3e-5
    measured: {rel: 0.16, abs: 8.2e-6}
    reason: "Flat valley: the tip rate of the third-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 8.2e-06 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/third_order/responses.mcap:*.u"
    rtol: 0.0
    atol: 0.00034
    measured: {rel: 0.44, abs: 3.4e-5}
    reason: "Flat valley: the control u of the third-order design (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3.4e-05 apart (peak |x| 5.2); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/table2
  - key: "forbes2011/table2/responses_optimized.mcap:*.rho"
    rtol: 0.0
    atol: 3.1e-5
    measured: {rel: 0.063, abs: 3.0e-6}
    reason: "Flat valley: the tip deflection rho of Table 2's optimized Ritz designs (n = 3..5; n = 1, 2 agree to 5e-9) (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3e-06 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table2/responses_optimized.mcap:*.rho_mu"
    rtol: 0.0
    atol: 3.0e-5
    measured: {rel: 0.055, abs: 2.9e-6}
    reason: "Flat valley: the output rho_mu of Table 2's optimized Ritz designs (n = 3..5; n = 1, 2 agree to 5e-9) (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 2.9e-06 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table2/responses_optimized.mcap:*.rhodot"
    rtol: 0.0
    atol: 2.9e-5
    measured: {rel: 0.21, abs: 2.9e-6}
    reason: "Flat valley: the tip rate of Table 2's optimized Ritz designs (n = 3..5; n = 1, 2 agree to 5e-9) (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 2.9e-06 apart (peak |x| 1.1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table2/responses_optimized.mcap:*.u"
    rtol: 0.0
    atol: 0.00012
    measured: {rel: 0.071, abs: 1.2e-5}
    reason: "Flat valley: the control u of Table 2's optimized Ritz designs (n = 3..5; n = 1, 2 agree to 5e-9) (nominal and tip mass x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.2e-05 apart (peak |x| 5.3); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table2/responses_published.mcap:*.u"
    rtol: 0.0
    atol: 2.6e-11
    measured: {rel: 3.3e-9, abs: 2.6e-12}
    reason: "Round-off level: the control u of Table 2's printed designs. At most 2.6e-12 apart (peak |x| 5.7); atol = 10x."
  # forbes2011/table4
  - key: "forbes2011/table4/tracking*.mcap:/controller.x_c"
    rtol: 0.0
    atol: 3.5e-6
    measured: {rel: 1.1, abs: 3.4e-7}
    reason: "Flat valley: the controller state x_c of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3.4e-07 apart (peak |x| 0.00027); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/elastic.q_e?"
    rtol: 0.0
    atol: 8.7e-7
    measured: {rel: 1.3, abs: 8.7e-8}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 8.7e-08 apart (peak |x| 0.0071); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/elastic.q_e?_dot"
    rtol: 0.0
    atol: 0.00036
    measured: {rel: 0.76, abs: 3.6e-5}
    reason: "Flat valley: the elastic rates of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3.6e-05 apart (peak |x| 0.085); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/joints.theta"
    rtol: 0.0
    atol: 4.8e-5
    measured: {rel: 1.9e-5, abs: 4.8e-6}
    reason: "Flat valley: the joint angles of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 4.8e-06 apart (peak |x| 0.52); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/joints.theta_dot"
    rtol: 0.0
    atol: 0.0016
    measured: {rel: 1.2, abs: 0.00015}
    reason: "Flat valley: the joint rates of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 0.00015 apart (peak |x| 0.63); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/tip.rho_dot"
    rtol: 0.0
    atol: 1.5e-5
    measured: {rel: 0.38, abs: 1.4e-6}
    reason: "Flat valley: the tip rates of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.4e-06 apart (peak |x| 0.62); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/tip.*"
    rtol: 0.0
    atol: 7.7e-6
    measured: {rel: 0.00032, abs: 7.6e-7}
    reason: "Flat valley: the tip position, rho_mu and tracking error norm of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 7.6e-07 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/table4/tracking*.mcap:/torques.*"
    rtol: 0.0
    atol: 0.00012
    measured: {rel: 0.5, abs: 1.2e-5}
    reason: "Flat valley: the torques tau, tau_fb of Table 4's n = 5 Ritz design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.2e-05 apart (peak |x| 5.4); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/twolink_decoupled
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/controller.x_c"
    rtol: 0.0
    atol: 3.8e-8
    measured: {rel: 0.45, abs: 3.7e-9}
    reason: "Flat valley: the controller state x_c of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 3.7e-09 apart (peak |x| 9.1e-05); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/elastic.q_e?"
    rtol: 0.0
    atol: 1.3e-7
    measured: {rel: 0.2, abs: 1.3e-8}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.3e-08 apart (peak |x| 0.0071); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/elastic.q_e?_dot"
    rtol: 0.0
    atol: 0.00021
    measured: {rel: 0.84, abs: 2.1e-5}
    reason: "Flat valley: the elastic rates of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 2.1e-05 apart (peak |x| 0.086); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/joints.theta"
    rtol: 0.0
    atol: 6.8e-6
    measured: {rel: 2.1e-6, abs: 6.7e-7}
    reason: "Flat valley: the joint angles of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 6.7e-07 apart (peak |x| 0.53); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/joints.theta_dot"
    rtol: 0.0
    atol: 0.00077
    measured: {rel: 0.19, abs: 7.7e-5}
    reason: "Flat valley: the joint rates of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 7.7e-05 apart (peak |x| 0.66); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/tip.rho_dot"
    rtol: 0.0
    atol: 2.8e-6
    measured: {rel: 0.15, abs: 2.8e-7}
    reason: "Flat valley: the tip rates of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 2.8e-07 apart (peak |x| 0.62); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/tip.*"
    rtol: 0.0
    atol: 1.7e-6
    measured: {rel: 0.00015, abs: 1.7e-7}
    reason: "Flat valley: the tip position, rho_mu and tracking error norm of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.7e-07 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_decoupled/tracking*.mcap:/torques.*"
    rtol: 0.0
    atol: 1.7e-5
    measured: {rel: 0.12, abs: 1.7e-6}
    reason: "Flat valley: the torques tau, tau_fb of the decoupled two-link design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.7e-06 apart (peak |x| 5.3); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/twolink_full_order
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/controller.x_c"
    rtol: 0.0
    atol: 0.0092
    measured: {rel: 2.0, abs: 0.00091}
    reason: "Flat valley: the controller state x_c of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 0.00091 apart (peak |x| 0.0057); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/elastic.q_e?"
    rtol: 0.0
    atol: 1.2e-5
    measured: {rel: 1.5, abs: 1.2e-6}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.2e-06 apart (peak |x| 0.0071); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/elastic.q_e?_dot"
    rtol: 0.0
    atol: 0.0038
    measured: {rel: 1.9, abs: 0.00037}
    reason: "Flat valley: the elastic rates of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 0.00037 apart (peak |x| 0.086); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/joints.theta"
    rtol: 0.0
    atol: 8.3e-5
    measured: {rel: 7.1e-5, abs: 8.3e-6}
    reason: "Flat valley: the joint angles of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 8.3e-06 apart (peak |x| 0.52); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/joints.theta_dot"
    rtol: 0.0
    atol: 0.016
    measured: {rel: 1.0, abs: 0.0016}
    reason: "Flat valley: the joint rates of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 0.0016 apart (peak |x| 0.67); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/tip.rho_dot"
    rtol: 0.0
    atol: 0.00015
    measured: {rel: 1.8, abs: 1.4e-5}
    reason: "Flat valley: the tip rates of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 1.4e-05 apart (peak |x| 0.62); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/tip.*"
    rtol: 0.0
    atol: 4.6e-5
    measured: {rel: 0.0042, abs: 4.5e-6}
    reason: "Flat valley: the tip position, rho_mu and tracking error norm of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 4.5e-06 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_full_order/tracking*.mcap:/torques.*"
    rtol: 0.0
    atol: 0.00093
    measured: {rel: 1.3, abs: 9.3e-5}
    reason: "Flat valley: the torques tau, tau_fb of the two-link full-order design tracking (nominal, payload x 0.5, x 1.5), simulated with a design whose coordinates differ between the kernels. At most 9.3e-05 apart (peak |x| 5.3); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/twolink_tracking
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/decoupled.error_norm"
    rtol: 0.0
    atol: 9.3e-5
    measured: {rel: 0.00019, abs: 9.3e-6}
    reason: "Flat valley: the tip error norm of the decoupled two-link design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 9.3e-06 apart (peak |x| 0.42); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/decoupled.rho"
    rtol: 0.0
    atol: 0.00015
    measured: {rel: 0.00014, abs: 1.5e-5}
    reason: "Flat valley: the tip positions rho of the decoupled two-link design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 1.5e-05 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/decoupled.q_e?"
    rtol: 0.0
    atol: 4.2e-7
    measured: {rel: 1.3, abs: 4.2e-8}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of the decoupled two-link design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 4.2e-08 apart (peak |x| 0.00092); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/decoupled.rho_dot"
    rtol: 0.0
    atol: 9.6e-5
    measured: {rel: 1.6, abs: 9.5e-6}
    reason: "Flat valley: the tip rates of the decoupled two-link design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 9.5e-06 apart (peak |x| 0.25); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/decoupled.tau"
    rtol: 0.0
    atol: 0.00032
    measured: {rel: 0.52, abs: 3.1e-5}
    reason: "Flat valley: the torques tau of the decoupled two-link design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 3.1e-05 apart (peak |x| 0.7); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/full_order.error_norm"
    rtol: 0.0
    atol: 0.0064
    measured: {rel: 0.0044, abs: 0.00063}
    reason: "Flat valley: the tip error norm of the two-link full-order design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.00063 apart (peak |x| 0.44); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/full_order.rho"
    rtol: 0.0
    atol: 0.0081
    measured: {rel: 0.008, abs: 0.0008}
    reason: "Flat valley: the tip positions rho of the two-link full-order design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.0008 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/full_order.q_e?"
    rtol: 0.0
    atol: 2.6e-5
    measured: {rel: 1.9, abs: 2.5e-6}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of the two-link full-order design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 2.5e-06 apart (peak |x| 0.00077); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/full_order.rho_dot"
    rtol: 0.0
    atol: 0.0065
    measured: {rel: 1.8, abs: 0.00064}
    reason: "Flat valley: the tip rates of the two-link full-order design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.00064 apart (peak |x| 0.25); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/full_order.tau"
    rtol: 0.0
    atol: 0.02
    measured: {rel: 1.9, abs: 0.0019}
    reason: "Flat valley: the torques tau of the two-link full-order design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.0019 apart (peak |x| 0.59); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/ritz_n5.error_norm"
    rtol: 0.0
    atol: 0.0018
    measured: {rel: 0.0034, abs: 0.00018}
    reason: "Flat valley: the tip error norm of the Table 4 n = 5 Ritz design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.00018 apart (peak |x| 0.47); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/ritz_n5.rho"
    rtol: 0.0
    atol: 0.0022
    measured: {rel: 0.00042, abs: 0.00021}
    reason: "Flat valley: the tip positions rho of the Table 4 n = 5 Ritz design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.00021 apart (peak |x| 1); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/ritz_n5.q_e?"
    rtol: 0.0
    atol: 2.8e-6
    measured: {rel: 0.22, abs: 2.7e-7}
    reason: "Flat valley: the elastic coordinates q_e1, q_e2 of the Table 4 n = 5 Ritz design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 2.7e-07 apart (peak |x| 0.00065); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/ritz_n5.rho_dot"
    rtol: 0.0
    atol: 0.0007
    measured: {rel: 1.1, abs: 7.0e-5}
    reason: "Flat valley: the tip rates of the Table 4 n = 5 Ritz design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 7e-05 apart (peak |x| 0.22); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  - key: "forbes2011/twolink_tracking/feedback_only.mcap:/ritz_n5.tau"
    rtol: 0.0
    atol: 0.0021
    measured: {rel: 0.19, abs: 0.00021}
    reason: "Flat valley: the torques tau of the Table 4 n = 5 Ritz design's feedback-only slew (no feedforward, to 10 s), simulated with a design whose coordinates differ between the kernels. At most 0.00021 apart (peak |x| 0.49); atol = 10x (a pointwise rtol means nothing at zero crossings)."
  # forbes2011/twolink_model
  - key: "forbes2011/twolink_model/energy.mcap:/energy.E"
    rtol: 0.0
    atol: 0.00014
    measured: {rel: 5.5e-5, abs: 1.4e-5}
    reason: "Round-off level: the two-link model's energy along an uncontrolled integration. At most 1.4e-05 apart (peak |x| 0.25); atol = 10x."
  - key: "forbes2011/twolink_model/energy.mcap:/energy.E_rel_drift"
    rtol: 0.0
    atol: 0.00055
    measured: {rel: 2.0, abs: 5.5e-5}
    reason: "Round-off level: the two-link model's relative energy drift, itself an integration error (~1e-4) that depends on the steps the adaptive integrator takes. At most 5.5e-05 apart (peak |x| 7.2e-05); atol = 10x."
  # forbes2012/tracking
  - key: "forbes2012/tracking/testbed_h2.mcap:/control.theta"
    rtol: 0.0
    atol: 0.013
    measured: {rel: 0.0021, abs: 0.0012}
    reason: "Round-off at a discontinuity: control.theta of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 0.0012 apart (peak |x| 2.2e+02); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/control.u"
    rtol: 0.0
    atol: 1.4
    measured: {rel: 0.0008, abs: 0.13}
    reason: "Round-off at a discontinuity: control.u of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 0.13 apart (peak |x| 5.2e+04); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/control.y1"
    rtol: 0.0
    atol: 0.016
    measured: {rel: 0.0014, abs: 0.0015}
    reason: "Round-off at a discontinuity: control.y1 of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 0.0015 apart (peak |x| 3.3e+02); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/error.e"
    rtol: 0.0
    atol: 0.00031
    measured: {rel: 0.0003, abs: 3.1e-5}
    reason: "Round-off at a discontinuity: error.e of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 3.1e-05 apart (peak |x| 9.8); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/error.e_dot"
    rtol: 0.0
    atol: 0.024
    measured: {rel: 0.00017, abs: 0.0023}
    reason: "Round-off at a discontinuity: error.e_dot of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 0.0023 apart (peak |x| 4.1e+02); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/tip.rho"
    rtol: 0.0
    atol: 0.00031
    measured: {rel: 0.00038, abs: 3.1e-5}
    reason: "Round-off at a discontinuity: tip.rho of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 3.1e-05 apart (peak |x| 9.9); atol = 10x."
  - key: "forbes2012/tracking/testbed_h2.mcap:/tip.rho_dot"
    rtol: 0.0
    atol: 0.024
    measured: {rel: 0.0003, abs: 0.0023}
    reason: "Round-off at a discontinuity: tip.rho_dot of the Forbes 2012 testbed simulation with the H2 controller; the testbed's encoder quantization and Coulomb friction turn a round-off difference into a different quantization step. At most 0.0023 apart (peak |x| 4.1e+02); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/control.theta"
    rtol: 0.0
    atol: 3.0e-8
    measured: {rel: 5.9e-6, abs: 2.9e-9}
    reason: "Round-off level: control.theta of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 2.9e-09 apart (peak |x| 2.6e+02); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/control.u"
    rtol: 0.0
    atol: 1.8e-6
    measured: {rel: 2.1e-5, abs: 1.8e-7}
    reason: "Round-off level: control.u of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 1.8e-07 apart (peak |x| 5.8e+04); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/control.y1"
    rtol: 0.0
    atol: 4.0e-8
    measured: {rel: 3.5e-5, abs: 3.9e-9}
    reason: "Round-off level: control.y1 of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 3.9e-09 apart (peak |x| 3.9e+02); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/error.e"
    rtol: 0.0
    atol: 1.8e-9
    measured: {rel: 2.6e-5, abs: 1.7e-10}
    reason: "Round-off level: error.e of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 1.7e-10 apart (peak |x| 10); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/error.e_dot"
    rtol: 0.0
    atol: 5.1e-8
    measured: {rel: 0.00026, abs: 5.1e-9}
    reason: "Round-off level: error.e_dot of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 5.1e-09 apart (peak |x| 4.9e+02); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/tip.rho"
    rtol: 0.0
    atol: 1.8e-9
    measured: {rel: 4.6e-7, abs: 1.7e-10}
    reason: "Round-off level: tip.rho of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 1.7e-10 apart (peak |x| 10); atol = 10x."
  - key: "forbes2012/tracking/*.mcap:/tip.rho_dot"
    rtol: 0.0
    atol: 5.1e-8
    measured: {rel: 6.9e-5, abs: 5.1e-9}
    reason: "Round-off level: tip.rho_dot of the Forbes 2012 ideal, filtered and testbed (hybrid) simulations. At most 5.1e-09 apart (peak |x| 4.9e+02); atol = 10x."
