# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_case_a_tuned
description: 'Mechanism tuned by the codesign study codesign_case_a: its optimum, as an orbit problem.'
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 8.000001850933067e-09, Jz: 1.5e-06, Jyz: 3.6029237213038114e-08}
    pterostigma: null
  flap_spring: {K1: 0.0063836807494048724, K2: 0.00040389118130947647}
  rotation_spring: {K1: 0.00011720084196207424, K2: 1.448026201923005e-07, K3: 0.2, lock_form: stop, damping: 5.148633694363433e-07}
  alpha_star_deg: 25.0
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
discretization: {intervals: 300, degree: 3, scheme: radau}
verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
study: {kind: orbit, samples: 201}
mechanism:
  source:
    study: codesign
    problem: codesign_case_a
    objective: eq5
    cost: 0.30307968327967594
    success: true
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.0063836807494048724
    K2_N_m_per_rad3: 0.00040389118130947647
    deflection_range_deg: [-71.37068186823838, 71.37068186718919]
    peak_torque_N_m: 0.008732502919603296
    peak_energy_J: 0.005195731291765252
    drive_frequency_hz: 10.0
  inertia: {Jy_kg_m2: 8.000001850933067e-09, Jyz_kg_m2: 3.6029237213038114e-08, delta_Jy: 0.5000001156833166,
    delta_Jyz: 0.5004060724033071, note: 'J_y, J_yz of wing plus pterostigma after scaling (MODEL.md §7)'}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 0.00011720084196207424
    K2_N_m_per_rad3: 1.448026201923005e-07
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 5.148633694363433e-07
    deflection_range_deg: [-66.97970107579891, 66.97970106592265]
    peak_spring_torque_N_m: 0.00013724102976818406
    peak_lock_torque_N_m: 0.0069104603955929544
    peak_energy_J: 0.00019953705059578907
    drive_frequency_hz: 10.0
