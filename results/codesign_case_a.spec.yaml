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
    inertia: {Jx: 1.516e-06, Jy: 1.110359441611962e-08, Jz: 1.5e-06, Jyz: 3.782812647621431e-08}
    pterostigma: null
  flap_spring: {K1: 0.0077671918648358415, K2: 0.0005253908677475865}
  rotation_spring: {K1: 0.0001032594776906558, K2: 5.417801210119826e-05, K3: 0.2, lock_form: stop, damping: 3.172967782177085e-07}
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
    cost: 0.33450694757768923
    success: false
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.0077671918648358415
    K2_N_m_per_rad3: 0.0005253908677475865
    deflection_range_deg: [-56.620420670901936, 56.6204523332693]
    peak_torque_N_m: 0.008182673570034323
    peak_energy_J: 0.003917849766801891
    drive_frequency_hz: 10.0
  inertia: {Jy_kg_m2: 1.110359441611962e-08, Jyz_kg_m2: 3.782812647621431e-08, delta_Jy: 0.6939746510074762,
    delta_Jyz: 0.5253906455029765, note: 'J_y, J_yz of wing plus pterostigma after scaling (MODEL.md §7)'}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 0.0001032594776906558
    K2_N_m_per_rad3: 5.417801210119826e-05
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 3.172967782177085e-07
    deflection_range_deg: [-67.28217309826933, 67.28213205710635]
    peak_spring_torque_N_m: 0.00020898856269694678
    peak_lock_torque_N_m: 0.007966286933047951
    peak_energy_J: 0.0002556058235699742
    drive_frequency_hz: 10.0
