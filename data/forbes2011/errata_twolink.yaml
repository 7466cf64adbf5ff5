# Errors in the printed text of Forbes & Damaren 2011, two-link part (for the lead to merge into
# errata.yaml; the single-link file already lists marquez_damaren_n1_symbol for Sec. 6.1).
- id: forbes2011_twolink_table3_width
  source: "Table 3, link base width w1, w2"
  printed: "4 (mm)"
  right: "5 (mm)"
  evidence: "I = h w^3/12 with h = 50 mm: w = 4 mm gives 2.667e-10 m^4, w = 5 mm gives the printed 5.2083e-10 m^4; and with aluminium (rho = 2700 kg/m^3, consistent with E = 70 GPa) the link mass rho L h w is 0.27 kg for 4 mm and the printed 0.3375 kg for 5 mm. Both printed derived values agree with 5 mm (result twolink_model; tests/forbes2011/twolink/test_errata.py)."
- id: forbes2011_twolink_decoupled_n1_ii
  source: "Sec. 6.1, n_{1,ii}"
  printed: "n_{1,ii} = (c^2 k_{1,ii} + a_{ii} c_{ii} k_{2,ii} + a_{ii}^2 k_{3,ii}) / (a_{ii} b_{ii} c_{ii} - c_{ii}^2)"
  right: "c_{ii}^2 k_{1,ii} (the channel's own c): same as marquez_damaren_n1_symbol"
  evidence: "Re{N(jw) D(-jw)} = k1 w^4 + k2 w^2 + k3 holds only with c_ii (test_decoupled_numerator_typo: using the other channel's c breaks the identity and the SPR guarantee). The SISO formula of Sec. 5.1 is right."
