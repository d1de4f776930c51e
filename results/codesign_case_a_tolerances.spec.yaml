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
    inertia: {Jx: 1.516e-06, Jy: 8.0e-09, Jz: 1.5e-06, Jyz: 3.602e-08}
    pterostigma: null
  flap_spring: {K1: 0.006737, K2: 0.0002004}
  rotation_spring: {K1: 0.0001141, K2: 6.123e-07, K3: 0.2, lock_form: stop, damping: 5.047e-07}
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
    cost: 0.3032
    success: true
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.006737
    K2_N_m_per_rad3: 0.0002004
    deflection_range_deg: [-70.02, 70.02]
    peak_torque_N_m: 0.008598
    peak_energy_J: 0.005142
    drive_frequency_hz: 10.0
  inertia: {Jy_kg_m2: 8.0e-09, Jyz_kg_m2: 3.602e-08, delta_Jy: 0.5, delta_Jyz: 0.5002, note: 'J_y, J_yz
      of wing plus pterostigma after scaling (docs/model.md §7)'}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 0.0001141
    K2_N_m_per_rad3: 6.123e-07
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 5.047e-07
    deflection_range_deg: [-66.98, 66.98]
    peak_spring_torque_N_m: 0.0001343
    peak_lock_torque_N_m: 0.006923
    peak_energy_J: 0.0001981
    drive_frequency_hz: 10.0
  tolerances:
    target_yield: 0.95
    objective: product
    samples: 1000
    method: linearized stack-up of the orbit's sensitivities, confirmed by ensembles
    requirements:
    - {requirement: min_lift_gf, operating_point: model excitation, limit: 3.8, value: 3.968, margin: 0.1676,
      scatter_sd: 0.04366, holds: true}
    sensitivity_per_percent:
      K_r1:
        min_lift_gf: {model excitation: 0.001822}
      K_r2:
        min_lift_gf: {model excitation: 8.996e-06}
      delta_Jy:
        min_lift_gf: {model excitation: -0.002633}
      delta_Jyz:
        min_lift_gf: {model excitation: 0.0008581}
      mu_r:
        min_lift_gf: {model excitation: -0.0009179}
      K_f1:
        min_lift_gf: {model excitation: -0.003627}
      K_f2:
        min_lift_gf: {model excitation: -9.368e-05}
    stack_up_bands_pct: {K_r1: 46.44, K_r2: 50.0, delta_Jy: 32.13, delta_Jyz: 50.0, mu_r: 50.0, K_f1: 23.33,
      K_f2: 50.0}
    bands_pct: {K_r1: 17.42, K_r2: 18.75, delta_Jy: 12.05, delta_Jyz: 18.75, mu_r: 18.75, K_f1: 8.748,
      K_f2: 18.75}
    scale_of_stack_up: 0.375
    achieved:
      yield: 0.986
      yield_ci95: [0.9766, 0.9916]
      samples: 1000
