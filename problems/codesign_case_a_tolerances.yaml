format: thorax-ocp/1
name: codesign_case_a_tolerances
description: >
  The case A co-design (problems/codesign_case_a.yaml: eq. 5 over all seven variables at 10 Hz) with
  a lift requirement of 3.8 gf, and the tolerance band of every tuned part (the four spring
  constants, the damper and the scaled inertias) that keeps 3.8 gf and a stable orbit at a yield of
  95 %, with alpha* set by hand within +-0.5 deg and the air density scattered by 2 %.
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
  constraints: {min_lift_gf: 3.8}
  max_passes: 40
  tolerances:
    yield: 0.95
    samples: 1000
    objective: product        # wide bands where the lift is insensitive
    scatter:
      model.alpha_star_deg: {distribution: uniform, half_width: 0.5}
      model.air_density: {distribution: normal, relative_sd: 0.02}
