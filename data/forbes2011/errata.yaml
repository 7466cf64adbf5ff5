# Errors in the printed text of Forbes & Damaren 2011 (single-link part and shared sections).
errata:
  - id: state_space_form_eq5
    source: "Sec. 5.3, first paragraph"
    printed: "the single-link flexible manipulator can be represented in the state-space form of Eq. (5)"
    right: "the state-space form of Eq. (4)"
    evidence: "Eq. (5) is the third-order transfer function g(s) of Sec. 5.1; the plant state-space form is Eq. (4) (Sec. 4). Sec. 6.3 cites Eq. (4) for the same statement."
    test: tests/forbes2011/test_errata.py::test_eq5_is_a_transfer_function_not_the_plant
  - id: definition_2_1_reference
    source: "Sec. 5.1 ('satisfy Definition 2.1') and Sec. 5.2 ('return to Definition 2.1')"
    printed: "Definition 2.1"
    right: "Definition 1"
    evidence: "Section 2 numbers the definitions 1 and 2; there is no Definition 2.1. The frequency-domain conditions used are those of Definition 1."
  - id: marquez_damaren_n1_symbol
    source: "Sec. 6.1, numerator n_{1,ii}"
    printed: "n_{1,ii} = (c^2 k_{1,ii} + ...)"
    right: "n_{1,ii} = (c_{ii}^2 k_{1,ii} + a_{ii} c_{ii} k_{2,ii} + a_{ii}^2 k_{3,ii}) / (a_{ii} b_{ii} c_{ii} - c_{ii}^2)"
    evidence: "Every other symbol carries the index ii; the SISO formula of Sec. 5.1 has c^2 k_1 with c the controller's own coefficient."
  - id: haddad_volume
    source: "Reference [7]"
    printed: "IEEE Transaction on Automatic Control 30 (4) (1994) 827-831"
    right: "volume 39 (1994)"
    evidence: "IEEE TAC volume 30 is 1985; 1994 is volume 39."
  - id: table3_second_moment
    source: "Table 3 (two-link manipulator)"
    printed: "h = 50 mm, w = 4 mm, I = h w^3/12 = 5.2083e-10 m^4"
    right: "h w^3/12 = 0.05 x 0.004^3 / 12 = 2.6667e-10 m^4; 5.2083e-10 m^4 is h w^3/12 with w = 5 mm"
    test: tests/forbes2011/test_errata.py::test_table3_second_moment
    evidence: "Arithmetic (test_table3_second_moment). The printed link mass agrees with 5 mm too: with aluminium (rho = 2700 kg/m^3, consistent with E = 70 GPa) rho L h w is 0.27 kg for w = 4 mm and the printed 0.3375 kg for 5 mm. The two-link model uses the printed I and m, i.e. w = 5 mm (result twolink_model; tests/forbes2011/twolink/test_twolink_errata.py)."
  - id: reference_8_authors
    source: "Introduction and reference [8]"
    printed: "Germeol and Gapsik; J.C. Germeol, P.B. Gapsik"
    right: "J.C. Geromel, P.B. Gapski, Synthesis of positive real H2 controllers, IEEE TAC 42 (7) (1997)"
    evidence: "Spelling of the authors of the cited IEEE TAC paper (Geromel is the author of the H2/LMI literature the sentence describes)."
  - id: definition_2_2_reference
    source: "Sec. 5.3 ('Recall the definition of an SPR controller in state-space form (Definition 2.2)')"
    printed: "Definition 2.2"
    right: "Definition 2"
    evidence: "Section 2 numbers the definitions 1 and 2; there is no Definition 2.2. The state-space SPR conditions recalled are those of Definition 2 (the KYP form, eqs. (1a)-(1b)), as in definition_2_1_reference."
    test: tests/forbes2011/test_errata.py::test_definition_numbers
  - id: two_orders_of_magnitude
    source: "Sec. 7 ('the diagonal-decoupled controller could only minimize the closed-loop H2-norm to a value two orders of magnitude greater than both the variable-order and full-order controller')"
    printed: "two orders of magnitude greater"
    right: "a factor 56 (vs. the variable-order 99.0982) and 68 (vs. the full-order 80.9141) by the printed numbers, 1.7-1.8 orders; our designs give 1.18x (twolink_ordering decoupled_over_full_order)"
    evidence: "Arithmetic on the printed J2 (5538.3361 / 99.0982 = 55.9, 5538.3361 / 80.9141 = 68.4); the measured ratio of our designs is row twolink_two_orders_of_magnitude."
    test: tests/forbes2011/test_errata.py::test_two_orders_of_magnitude
# Methodological remarks on the paper (not errors of the printed text).
notes:
  - id: weak_spr_grid_wording
    source: "Sec. 5.2"
    printed: "Re{g(jw)} > 0 will be checked at N logarithmically spaced points within each decade over w in (0, inf)"
    right: "a finite grid cannot cover (0, inf); an SPR check on a grid does not certify SPR between the points"
    evidence: "A narrow dip between two grid points passes the printed check and is not SPR (test_grid_only_check_misses_violation). With an earlier weight set of the calibration search (position noise instead of tip force) one SLSQP run on the 20/decade grid gave Ritz n = 3..5 designs with Re g(j 75 rad/s) = -0.011 between points; the exchange step (parameters.yaml optimizer.per_decade) closes the gap and every design is certified on an independent grid and by the KYP LMI."
