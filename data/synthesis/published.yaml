# Synthesis is not a paper: it reproduces no printed number. These rows test the goals of
# issue 15 against the run (the report checks them, and tests/synthesis/test_published.py
# against the built summary).
# Tolerance rule (issue 27, item 9; docs/formats.md "Tolerances"). Every row names its rule in
# `tolerance_rule`, and its `tolerance` is the one that rule gives (src/replicate/tolerance.py,
# checked when this file is loaded and by tests/test_tolerances.py on every row):
#   half-unit      a printed number tolerates half a unit of its last printed digit (`digits`,
#                  or `printed` when it is a bare number); with compare le/ge, a printed bound
#   approximately  the paper says "approximately": 5 % (rel 0.05)
#   truncated      a value the paper truncated: one-sided (ge; le if negative), tolerance 0
#   exact          a yes/no statement, a count, an index, an infinite (null) value: 0
#   echo           a design input echoed from the project's own files: rel 1e-9 (round-off)
# Any other tolerance is {reason: ...} naming one of the reasons of docs/formats.md, with its
# fields: read from a figure (figure, resolution), calibrated fit residual (criterion,
# residual), order of magnitude (why; rel 0.5), reading of words (words, threshold).
# Free text in `reason` alone is not a reason.
paper: synthesis
entries:
  - id: certified
    result: forbes2011_spr_h2
    key: certified
    quantity: "cold- and warm-start designs are SPR with a KYP certificate re-verified by an independent KYP solve"
    value: true
    printed: "(issue 15: every iterate an SPR controller with a KYP certificate)"
    unit: ""
    source: "issue 15, item 1"
    kind: by construction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "every iterate lies in the convex set Ac + Ac^T <= -eps I with Cc = Bc^T (the KYP equations (1a)-(1b) of Forbes 2011 with Pc = I), imposed as an LMI in every step and checked in numpy before a step is accepted; what the row proves: the built-in certificate Pc = I holds in numpy (max eig(Ac + Ac^T) below minus its round-off bound 64 n eps ||Ac + Ac^T||, Cc = Bc^T by the parametrization), the loop is Hurwitz and Kp > 0; an independent KYP solve (core.passivity.kyp_check, Clarabel) must not contradict it: it confirms when its P, verified in numpy whatever the solver's status string, attains 1 % of the margin Pc = I has in its normalization (core.passivity.kyp_margin), and is 'unresolved' when that margin is below the solver's resolution (1e-8; the warm design's is ~2e-11) and the solve returns P > 0, P Bc = Cc^T with t > -1e-8. An absolute threshold of 1e-9 on t decided on the design's scale and failed on one BLAS kernel (issue 23); certificate_cold / certificate_warm in the provenance carry kyp_check, t and the design's margin"
  - id: nonincreasing
    result: forbes2011_spr_h2
    key: nonincreasing
    quantity: "J2 never increases over the iterations (cold and warm)"
    value: true
    printed: "(issue 15: a cost that never increases)"
    unit: ""
    source: "issue 15, item 1"
    kind: by construction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "a candidate is accepted only if its exact (Lyapunov) J2 is not larger than the current one (the MM step's bound and the quasi-Newton step's Armijo backtracking)"
  - id: cold_within_goal
    result: forbes2011_spr_h2
    key: cold_within_goal
    quantity: "cold start reaches the best NLP design's J2 within 0.5 % (or beats it)"
    value: true
    printed: "(issue 15 goal)"
    unit: ""
    source: "issue 15, item 1 (Goal)"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the cold start uses no NLP design and no printed parameter (the LQG optimum's Kp and a lag bank built from the plant's frequencies); the comparison is with the best SPR design of the forbes2011 results under the primary weights"
    deviation: "Under the Forbes 2011 primary weights of issue 29 (the tip-force family) the best NLP design is the full-order one, at the H2 optimum itself (the H2 optimum is SPR there), and the cold start ends 0.56 % above it (forbes2011_spr_h2 cold_gap_to_best_nlp_rel): just outside the 0.5 % goal; the warm start reaches it (warm_le_best_nlp)."
    finding: forbes2011_optimum_is_h2
  - id: crosscheck_passed
    result: forbes2011_spr_h2
    key: crosscheck_passed
    quantity: "the final designs pass the cross-check tier (SPR on a dense frequency sweep, Hurwitz closed loop, J2 by Lyapunov = J2 by the impulse-response integral to 1e-6)"
    value: true
    printed: "(issue 15, item 2)"
    unit: ""
    source: "issue 15, item 2"
    kind: prediction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "checks independent of the LMIs: frequency response, eigenvalues and a time-domain integral"
  - id: warm_le_best_nlp
    result: forbes2011_spr_h2
    key: warm_le_best_nlp
    quantity: "warm start from the forbes2011 full-order design ends at or below its J2"
    value: true
    printed: "(issue 15: the warm start can only improve it)"
    unit: ""
    source: "issue 15, item 1"
    kind: by construction
    compare: bool
    tolerance: {abs: 0, rel: 0}
    tolerance_rule: exact
    reason: "the warm start is the full-order design itself (in KYP coordinates) and J2 never increases"
