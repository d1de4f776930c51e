format: thorax-ocp/1
name: codesign_case_a_paper
description: >
  The paper's co-design (Section VI, eqs. 5-7) of case A on the paper's own lock form
  (tau_lock = K_r3 theta_r beyond theta_r*, lock_form: paper): the seven design variables of
  codesign_case_a tuned jointly with the periodic orbit at 10 Hz for eq. (5), w1 = w2 = 1,
  L_ref = 1 gf, and the Fig. 8 rotational patterns. Collocation does not converge on this lock's
  orbits (the wing rebounds off the stop thousands of times a cycle), so the co-design holds each
  orbit as a fixed point of the CVODES cycle map (shooting) and differentiates it by the
  implicit-function theorem on that fixed point.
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
  rotation_spring: {K1: 1.0e-4, K2: 5.0e-5, K3: 0.2, lock_form: paper, damping: 2.0e-7}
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
