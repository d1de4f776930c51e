# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_flap_multipoint_robust_tuned
description: 'Robust mechanism of the codesign study codesign_flap_multipoint: its optimum with the limits
  backed off for parts within +-2 %, as an orbit problem (every number to 4 significant digits).'
model:
  type: decoupled
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
    pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.006988, K2: 6.296e-15}
  rotation_spring: null
  alpha_star_deg: 25.0
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
  excitation: {amplitude_deg: 30.0, frequency_hz: 9.0}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
discretization: {intervals: 100, degree: 3, scheme: radau, max_intervals: 2400}
verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
study: {kind: orbit, samples: 201}
mechanism:
  source:
    study: codesign
    problem: codesign_flap_multipoint
    objective: max_lift
    cost: -1.865
    success: true
    operating_points: [9 Hz, 10 Hz, 11 Hz]
    robust: true
    constraints: {max_aero_power_W: 1.5, max_stroke_amplitude_deg: 87.73, stable: true}
  drive: {frequency_hz: 9.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.006988
    K2_N_m_per_rad3: 6.296e-15
    deflection_range_deg: [-99.91, 99.91]
    peak_torque_N_m: 0.01219
    peak_energy_J: 0.01063
    drive_frequency_hz: 9.0
    K1_tolerance_pct: 2.107
    K1_sensitivity_per_percent:
      max_aero_power_W: {9 Hz: 0.004049, 10 Hz: 0.004778, 11 Hz: 0.00238}
      max_stroke_amplitude_deg: {9 Hz: 0.7752, 10 Hz: 1.176, 11 Hz: 0.9358}
  inertia: {Jy_kg_m2: 1.6e-08, Jyz_kg_m2: 7.2e-08, delta_Jy: 1.0, delta_Jyz: 1.0, note: 'J_y, J_yz of
      wing plus pterostigma after scaling (docs/model.md §7)'}
  tolerances:
    target_yield: 0.95
    objective: smallest
    samples: 1000
    method: linearized stack-up of the orbit's sensitivities, confirmed by ensembles
    requirements:
    - {requirement: max_aero_power_W, operating_point: 9 Hz, limit: 1.5, value: 0.1534, margin: 1.347,
      scatter_sd: 0.001406, holds: true}
    - {requirement: max_stroke_amplitude_deg, operating_point: 9 Hz, limit: 90.0, value: 87.73, margin: 2.269,
      scatter_sd: 0.85, holds: true}
    - {requirement: max_aero_power_W, operating_point: 10 Hz, limit: 1.5, value: 0.08942, margin: 1.411,
      scatter_sd: 7.785e-05, holds: true}
    - {requirement: max_stroke_amplitude_deg, operating_point: 10 Hz, limit: 90.0, value: 65.91, margin: 24.09,
      scatter_sd: 0.4186, holds: true}
    - {requirement: max_aero_power_W, operating_point: 11 Hz, limit: 1.5, value: 0.03829, margin: 1.462,
      scatter_sd: 0.0004612, holds: true}
    - {requirement: max_stroke_amplitude_deg, operating_point: 11 Hz, limit: 90.0, value: 45.14, margin: 44.86,
      scatter_sd: 0.119, holds: true}
    stack_up_bands_pct: {flap_spring.K1: 0.6833}
    scale_of_stack_up: 3.084
    scale_that_misses: 3.221
    confirming_ensembles: 7
    achieved:
      yield: 0.965
      yield_ci95: [0.9517, 0.9747]
      samples: 1000
