# Damaren 2000, three-disk torsional apparatus (Educational Control Products model 205).
# Every value in SI units; "source" says where the paper prints it (in its units).
apparatus:
  J1: {value: 0.508e-3, unit: kg m^2, source: "Table 1 (0.508 g m^2)"}
  J2: {value: 0.008e-3, unit: kg m^2, source: "Table 1 (0.008 g m^2)"}
  J3: {value: 18.725e-3, unit: kg m^2, source: "Table 1 (18.725 g m^2)"}
  k1: {value: 2.8, unit: N m/rad, source: "Table 1"}
  k2: {value: 2.7, unit: N m/rad, source: "Table 1"}
controller:
  Kd: {value: 0.605, unit: N m s/rad, source: "Sec. 5 (K_d = 0.605 N m s/rad)"}
  Lambda: {value: 11.3, unit: 1/s, source: "Sec. 5 (Lambda = 11.3 s^-1)"}
  Ts: {value: 0.003536, unit: s, source: "Sec. 5 (sampling period)"}
  Gamma: {value: 12.4e-3, unit: kg m^2 s^2, source: "Sec. 5 (Gamma = 12.4 g m^2 s^2)"}
  encoder_counts: {value: 16000, unit: counts/rev, source: "Sec. 5 (4000 x 4 counts per revolution)"}
trajectory:
  amplitude: {value: 3.141592653589793, unit: rad, source: "Sec. 5 (0 -> 180 deg)"}
  T: {value: 1.0, unit: s, source: "Sec. 5 (T = 1 s each way, period 2 s)"}
# Choices the paper leaves open. Each has its reason; the sensitivity is computed by the
# result named in "sensitivity" and reported there.
choices:
  delay_samples:
    value: 0
    unit: samples
    reason: >-
      The paper states only the sampling period and that rates are differenced. The DSP
      computes f[k] from the samples at k and holds it (ZOH) until k+1: no extra delay.
    sensitivity: "table2: mu_cr_delay1 (one sample of computational delay)"
  a_hat_linearization:
    value: converged
    unit: ""
    reason: >-
      Table 2 was observed with the adaptive law (41). Its linearization about a regulated
      equilibrium is a PD loop with rate gain Kd + a_hat*Lambda; a_hat is taken at its
      converged value M_t (what the experiment ran with after adaptation).
    sensitivity: "table2: mu_cr_pd (a_hat = 0, i.e. the plain PD law)"
  friction_b1:
    value: 2.0e-3
    unit: N m s/rad
    reason: >-
      The paper attributes the oscillation of a_hat (Fig. 5) to drive and support friction
      without a value. Small viscous friction on disk 1 (drive) and disk 3 (support) is
      included in the tracking simulations only (Figs. 4-6), not in the Table 2 boundary.
    sensitivity: "fig5: a_hat_final_over_Mt with friction off (a_hat_final_over_Mt_nofriction)"
  friction_b3:
    value: 2.0e-3
    unit: N m s/rad
    reason: "See friction_b1."
    sensitivity: "fig5"
  modal_damping:
    value: calibrated
    unit: ""
    reason: >-
      No structural damping is stated. Undamped, the sampled loop of Sec. 5 is unstable at
      every mu for nine of the ten Table 2 rows (the 132 Hz second mode sits next to the
      141 Hz Nyquist frequency and the differenced rate adds phase lag), so the experiment
      must have had damping. One modal damping ratio zeta, the same for both modes and all
      configurations, is fitted by least squares to the measured mu_cr of Table 2 rows 1-5
      (the nominal disk 3); rows 6-10 are predictions. Figs. 4-6 run with the same zeta.
      The model result (eigenvalues, frequencies) is undamped.
    sensitivity: "table2: mu_cr_zeta_sensitivity (zeta = 0, 0.5, 1, 2, 5 %) and zeta_row_match (the zeta each row alone needs)"
# Table 2: inertia configurations [g m^2] as printed (converted to SI in params.py).
table2_configurations:
  source: "Table 2"
  unit: g m^2
  rows:
    - [0.508, 0.008, 18.725]
    - [2.408, 0.008, 18.725]
    - [6.233, 0.008, 18.725]
    - [9.083, 0.008, 18.725]
    - [14.283, 0.008, 18.725]
    - [19.233, 1.908, 18.725]
    - [2.408, 0.008, 1.900]
    - [19.233, 0.008, 9.438]
    - [7.083, 0.008, 1.900]
    - [17.483, 0.008, 1.900]
