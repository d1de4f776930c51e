# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_flap_multipoint_tuned
description: 'Mechanism tuned by the codesign study codesign_flap_multipoint: its optimum, as an orbit
  problem (every number to 4 significant digits).'
model:
  type: decoupled
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
    pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.007212, K2: 7.728e-15}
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
    cost: -2.125
    success: true
    operating_points: [9 Hz, 10 Hz, 11 Hz]
  drive: {frequency_hz: 9.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.007212
    K2_N_m_per_rad3: 7.728e-15
    deflection_range_deg: [-99.59, 99.59]
    peak_torque_N_m: 0.01254
    peak_energy_J: 0.0109
    drive_frequency_hz: 9.0
    K1_tolerance_pct: null
    K1_sensitivity_per_percent:
      max_aero_power_W: {9 Hz: 0.003636, 10 Hz: 0.005274, 11 Hz: 0.002891}
      max_stroke_amplitude_deg: {9 Hz: 0.6618, 10 Hz: 1.165, 11 Hz: 0.9977}
  inertia: {Jy_kg_m2: 1.6e-08, Jyz_kg_m2: 7.2e-08, delta_Jy: 1.0, delta_Jyz: 1.0, note: 'J_y, J_yz of
      wing plus pterostigma after scaling (docs/model.md §7)'}
  tolerances:
    target_yield: 0.95
    objective: smallest
    samples: 1000
    method: linearized stack-up of the orbit's sensitivities, confirmed by ensembles
    requirements:
    - {requirement: max_aero_power_W, operating_point: 9 Hz, limit: 1.5, value: 0.1656, margin: 1.334,
      scatter_sd: 0.001607, holds: true}
    - requirement: max_stroke_amplitude_deg
      operating_point: 9 Hz
      limit: 90.0
      value: 90.0
      margin: -0.0001324
      scatter_sd: 0.8881
      holds: false
      needed_margin: {1%: 2.429, 2%: 2.943, 5%: 5.293}
    - {requirement: max_aero_power_W, operating_point: 10 Hz, limit: 1.5, value: 0.1053, margin: 1.395,
      scatter_sd: 0.0001233, holds: true}
    - {requirement: max_stroke_amplitude_deg, operating_point: 10 Hz, limit: 90.0, value: 69.6, margin: 20.4,
      scatter_sd: 0.4894, holds: true}
    - {requirement: max_aero_power_W, operating_point: 11 Hz, limit: 1.5, value: 0.04658, margin: 1.453,
      scatter_sd: 0.0004932, holds: true}
    - {requirement: max_stroke_amplitude_deg, operating_point: 11 Hz, limit: 90.0, value: 48.19, margin: 41.81,
      scatter_sd: 0.1504, holds: true}
    stack_up_bands_pct: {flap_spring.K1: 12.05}
    achieved: null
    message: 'no band holds every requirement at the asked yield: see requirements[].needed_margin'
