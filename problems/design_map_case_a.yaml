format: thorax-ocp/1
name: design_map_case_a
description: >
  A design map of the case A mechanism: mean lift, power and stability over a 25 x 25 grid of the
  flap spring's K_f1 (linear, 5-10 mN m/rad) and the rotation spring's K_r1 (logarithmic,
  3e-5 to 4e-4 N m/rad), the rest at the co-design optimum (results/codesign_case_a.spec.yaml:
  K_f1 = 6.98e-3, K_r1 = 1.16e-4) at 10 Hz. The heat map shows where the mechanism lifts 3.8 gf.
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
  method: grid
  parameters:
    model.flap_spring.K1: {grid: {from: 5.0e-3, to: 1.0e-2, count: 25}}
    model.rotation_spring.K1: {grid: {from: 3.0e-5, to: 4.0e-4, count: 25, log: true}}
  chunk_size: 25
  requirements: {min_lift_gf: 3.8, stable: true}
