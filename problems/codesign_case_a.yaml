format: thorax-ocp/1
name: codesign_case_a
description: >
  The paper's co-design (Section VI, eqs. 5-7) on case A: the rotational spring (K_r1, K_r2), the
  inertia scalings (delta_Jy, delta_Jyz), the damping mu_r and the flap spring (K_f1, K_f2) tuned
  jointly with the periodic orbit at 10 Hz for eq. (5), w1 = w2 = 1, L_ref = 1 gf. With
  `patterns: true` it also solves the paper's Fig. 8 comparison: (1) the optimal rotational design,
  (2) K_r1 = K_r2 = 0 with everything else optimal, (3) K_r1 = K_r2 = 0 with the original inertias.
# Model values: problems/delaware_case_a.yaml (docs/model.md §8 reference estimates); the design
# variables start from them. Bounds: eqs. (6)-(7) (delta in [0.5, 2]) and positivity (defaults).
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 1.0e-4, K2: 5.0e-5, K3: 0.2, lock_form: stop, damping: 2.0e-7}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
study:
  kind: codesign
  variables:
    K_r1: {}
    K_r2: {}
    delta_Jy: {}
    delta_Jyz: {}
    mu_r: {}
    K_f1: {}
    K_f2: {}
  objective: {kind: eq5, w1: 1, w2: 1, L_ref_gf: 1}
  max_passes: 40
  patterns: true
