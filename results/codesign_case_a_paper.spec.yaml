# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_case_a_paper_tuned
description: 'Mechanism tuned by the codesign study codesign_case_a_paper: its optimum, as an orbit problem
  (every number to 4 significant digits).'
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 8.0e-09, Jz: 1.5e-06, Jyz: 4.374e-08}
    pterostigma: null
  flap_spring: {K1: 0.006902, K2: 8.32e-10}
  rotation_spring: {K1: 0.0001068, K2: 6.97e-11, K3: 0.2, lock_form: paper, damping: 7.486e-07}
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
    problem: codesign_case_a_paper
    objective: eq5
    cost: 0.3178
    success: true
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.006902
    K2_N_m_per_rad3: 8.32e-10
    deflection_range_deg: [-69.4, 69.4]
    peak_torque_N_m: 0.008361
    peak_energy_J: 0.005063
    drive_frequency_hz: 10.0
  inertia: {Jy_kg_m2: 8.0e-09, Jyz_kg_m2: 4.374e-08, delta_Jy: 0.5, delta_Jyz: 0.6075, note: 'J_y, J_yz
      of wing plus pterostigma after scaling (docs/model.md §7)'}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 0.0001068
    K2_N_m_per_rad3: 6.97e-11
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 7.486e-07
    deflection_range_deg: [-64.96, 64.96]
    peak_spring_torque_N_m: 0.0001211
    peak_lock_torque_N_m: 0.0
    peak_energy_J: 6.863e-05
    drive_frequency_hz: 10.0
