format: thorax-ocp/1
name: tolerance_case_a
description: >
  How much of the case A co-design survives manufacturing scatter: a Monte Carlo of 2000 orbits of
  the tuned mechanism (results/codesign_case_a.spec.yaml, the optimum of problems/codesign_case_a.yaml)
  at 10 Hz. The four spring constants scatter normally with a relative sd of 5 %, the lock angle
  alpha* is set by hand within +-2 deg (uniform), and a membrane heavier or lighter than its CAD
  scales J_y and J_yz together (relative sd 10 %). A sample counts for the yield where it lifts
  3.8 gf (the optimum lifts 3.96 gf) and its orbit is stable.
# The model: the co-design optimum (K_f1, K_f2, K_r1, K_r2, mu_r and the scaled J_y, J_yz).
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 8.000200e-09, Jz: 1.5e-06, Jyz: 3.601793e-08}
  flap_spring: {K1: 6.975089e-03, K2: 2.363999e-07}
  rotation_spring: {K1: 1.157154e-04, K2: 8.246366e-09, K3: 0.2, lock_form: stop, damping: 5.096343e-07}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
# 600 intervals: a sample's cycle metrics agree with its variant solved alone (on a mesh of its own)
# within 4e-5. Each sample's orbit is checked by one CVODES cycle at 1e-6 (its periodicity residual
# within 1.1e-4 of the tight-tolerance one, against a tolerance of 1e-2) and its Floquet multipliers
# by the variational equations at 1e-4 (within 0.5 %; docs/accuracy.md).
discretization: {intervals: 600}
verification: {integrator_tolerance: 1.0e-6}
study:
  kind: ensemble
  base: {kind: orbit}
  method: monte_carlo
  samples: 2000
  seed: 1
  parameters:
    model.flap_spring.K1: {distribution: normal, relative_sd: 0.05}
    model.flap_spring.K2: {distribution: normal, relative_sd: 0.05}
    model.rotation_spring.K1: {distribution: normal, relative_sd: 0.05}
    model.rotation_spring.K2: {distribution: normal, relative_sd: 0.05}
    model.alpha_star_deg: {distribution: uniform, half_width: 2}
  groups:
    membrane: {paths: [model.wing.inertia.Jy, model.wing.inertia.Jyz], distribution: normal, relative_sd: 0.1}
  requirements: {min_lift_gf: 3.8, stable: true}
