# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_case_a_tolerances_tuned
description: 'Mechanism tuned by the codesign study codesign_case_a_tolerances: its optimum, as an orbit
  problem (every number to 4 significant digits).'
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 8.0e-09, Jz: 1.5e-06, Jyz: 3.601e-08}
    pterostigma: null
  flap_spring: {K1: 0.006928, K2: 3.308e-07}
  rotation_spring: {K1: 0.000113, K2: 1.726e-08, K3: 0.2, lock_form: stop, damping: 4.985e-07}
  alpha_star_deg: 25.0
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
  excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
discretization: {intervals: 300, degree: 3, scheme: radau, max_intervals: 2400}
verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
study: {kind: orbit, samples: 201}
mechanism:
  source:
    study: codesign
    problem: codesign_case_a_tolerances
    objective: eq5
    cost: 0.3031
    success: true
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.006928
    K2_N_m_per_rad3: 3.308e-07
    deflection_range_deg: [-70.12, 70.12]
    peak_torque_N_m: 0.00848
    peak_energy_J: 0.005189
    drive_frequency_hz: 10.0
    K1_tolerance_pct: 9.747
    K1_sensitivity_per_percent:
      min_lift_gf: {10 Hz: -0.002949}
    K2_tolerance_pct: 20.13
    K2_sensitivity_per_percent:
      min_lift_gf: {10 Hz: -1.121e-07}
  inertia:
    Jy_kg_m2: 8.0e-09
    Jyz_kg_m2: 3.601e-08
    delta_Jy: 0.5
    delta_Jyz: 0.5001
    note: J_y, J_yz of wing plus pterostigma after scaling (docs/model.md §7)
    Jy_tolerance_pct: 10.79
    Jy_sensitivity_per_percent:
      min_lift_gf: {10 Hz: -0.002665}
    Jyz_tolerance_pct: 20.13
    Jyz_sensitivity_per_percent:
      min_lift_gf: {10 Hz: 0.0008995}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 0.000113
    K2_N_m_per_rad3: 1.726e-08
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 4.985e-07
    deflection_range_deg: [-66.98, 66.98]
    peak_spring_torque_N_m: 0.0001321
    peak_lock_torque_N_m: 0.006898
    peak_energy_J: 0.0001962
    drive_frequency_hz: 10.0
    K1_tolerance_pct: 15.68
    K1_sensitivity_per_percent:
      min_lift_gf: {10 Hz: 0.001833}
    K2_tolerance_pct: 20.13
    K2_sensitivity_per_percent:
      min_lift_gf: {10 Hz: 2.594e-07}
    damping_tolerance_pct: 20.13
    damping_sensitivity_per_percent:
      min_lift_gf: {10 Hz: -0.0009082}
  tolerances:
    target_yield: 0.95
    objective: product
    samples: 1000
    method: linearized stack-up of the orbit's sensitivities, confirmed by ensembles
    requirements:
    - {requirement: min_lift_gf, operating_point: 10 Hz, limit: 3.8, value: 3.965, margin: 0.1649, scatter_sd: 0.04403,
      holds: true}
    stack_up_bands_pct: {rotation_spring.K1: 38.95, rotation_spring.K2: 50.0, inertia.Jy: 26.79, inertia.Jyz: 50.0,
      rotation_spring.damping: 50.0, flap_spring.K1: 24.21, flap_spring.K2: 50.0}
    scale_of_stack_up: 0.4026
    scale_that_misses: 0.4204
    confirming_ensembles: 7
    achieved:
      yield: 0.966
      yield_ci95: [0.9529, 0.9756]
      samples: 1000
