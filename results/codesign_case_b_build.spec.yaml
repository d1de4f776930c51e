# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned
# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,
# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: codesign_case_b_build_tuned
description: 'Mechanism tuned by the codesign study codesign_case_b_build: its optimum, as an orbit problem
  (every number to 4 significant digits).'
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 8.02e-09, Jz: 1.5e-06, Jyz: 5.323e-08}
    pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.008544, K2: 0.0}
  rotation_spring: {K1: 5.19e-05, K2: 1.656e-07, K3: 0.2, lock_form: stop, damping: 8.856e-07}
  alpha_star_deg: 25.0
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
  excitation:
    kind: four_bar
    frequency_hz: 10.0
    links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.02938, rocker_m: 0.004029}
  drive_train: {gear_ratio: 20.0, efficiency: 0.8, torque_constant_N_m_per_A: 0.00118, resistance_ohm: 1.5,
    no_load_current_A: 0.04, supply_voltage_V: 3.7, shaft_damping_N_m_s: 2.0e-07, rocker_inertia_kg_m2: 2.0e-09}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
discretization: {intervals: 300, degree: 3, scheme: radau, max_intervals: 2400}
verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
study: {kind: orbit, samples: 201}
mechanism:
  source:
    study: codesign
    problem: codesign_case_b_build
    objective: eq5
    cost: 0.2662
    success: true
    operating_points: [10 Hz]
  drive: {frequency_hz: 10.0, amplitude_deg: 30.0}
  flap_spring:
    law: tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)
    K1_N_m_per_rad: 0.008544
    K2_N_m_per_rad3: 0.0
    deflection_range_deg: [-97.9, 98.21]
    peak_torque_N_m: 0.01465
    peak_energy_J: 0.01255
    drive_frequency_hz: 10.0
  inertia: {Jy_kg_m2: 8.0e-09, Jyz_kg_m2: 5.323e-08, delta_Jy: 0.5, delta_Jyz: 0.7393, note: 'J_y, J_yz
      of wing plus pterostigma after scaling (docs/model.md §7)'}
  rotation_spring:
    law: tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*
    K1_N_m_per_rad: 5.19e-05
    K2_N_m_per_rad3: 1.656e-07
    K3_N_m_per_rad: 0.2
    lock_angle_deg: 65.0
    damping_N_m_s_per_rad: 8.856e-07
    deflection_range_deg: [-67.28, 67.27]
    peak_spring_torque_N_m: 6.121e-05
    peak_lock_torque_N_m: 0.007959
    peak_energy_J: 0.0001942
    drive_frequency_hz: 10.0
  parts:
    flap_spring:
      form: helical_torsion_pair
      material: titanium_6al4v
      sized: true
      passes: true
      message: 'titanium Ti-6Al-4V, annealed, d = 0.8 mm: fatigue factor 2.09 (required 2)'
      dimensions: {diameter_m: 0.0008, mean_diameter_m: 0.0072, active_turns: 11.17, body_length_m: 0.009733}
      law: {K1_N_m_per_rad: 0.008544, K2_N_m_per_rad3: -8.914e-20, tuned_K1_N_m_per_rad: 0.008544, tuned_K2_N_m_per_rad3: 0.0,
        max_departure_pct: 0.0}
      deflection_range_deg: [-97.9, 98.21]
      peak_stress_MPa: 317.7
      allowable_MPa: 880.0
      fatigue_safety_factor: 2.089
      required_fatigue_safety_factor: 2.0
      cycles: 10000000.0
      miner_damage: 0.0
      mass_g: 1.125
      tolerances_pct: {diameter_m: 1.25, mean_diameter_m: 5.0, active_turns: 5.0}
      acceptance:
      - {deflection_deg: -97.9, torque_N_m: -0.0146, low_N_m: -0.01533, high_N_m: -0.01387}
      - {deflection_deg: -65.21, torque_N_m: -0.009725, low_N_m: -0.01021, high_N_m: -0.009238}
      - {deflection_deg: -32.53, torque_N_m: -0.004851, low_N_m: -0.005093, high_N_m: -0.004608}
      - {deflection_deg: 0.1562, torque_N_m: 2.329e-05, low_N_m: 2.213e-05, high_N_m: 2.446e-05}
      - {deflection_deg: 32.84, torque_N_m: 0.004897, low_N_m: 0.004652, high_N_m: 0.005142}
      - {deflection_deg: 65.52, torque_N_m: 0.009771, low_N_m: 0.009283, high_N_m: 0.01026}
      - {deflection_deg: 98.21, torque_N_m: 0.01465, low_N_m: 0.01391, high_N_m: 0.01538}
    rotation_spring:
      form: cantilever_rod
      material: carbon_rod
      sized: true
      passes: true
      message: 'pultruded carbon-fibre rod, unidirectional, d = 0.315 mm: fatigue factor 2.06 (required
        2)'
      dimensions: {diameter_m: 0.000315, length_m: 0.01897, offset_m: 0.0015}
      law: {K1_N_m_per_rad: 5.951e-05, K2_N_m_per_rad3: -9.209e-06, tuned_K1_N_m_per_rad: 5.19e-05, tuned_K2_N_m_per_rad3: 1.656e-07,
        max_departure_pct: 9.993}
      deflection_range_deg: [-67.28, 67.27]
      peak_stress_MPa: 272.2
      allowable_MPa: 840.0
      fatigue_safety_factor: 2.057
      required_fatigue_safety_factor: 2.0
      cycles: 10000000.0
      miner_damage: null
      mass_g: 0.002292
      tolerances_pct: {diameter_m: 1.25, length_m: 1.667, offset_m: 2.5}
      acceptance:
      - {deflection_deg: -67.28, torque_N_m: -5.509e-05, low_N_m: -5.785e-05, high_N_m: -5.234e-05}
      - {deflection_deg: -44.86, torque_N_m: -4.213e-05, low_N_m: -4.423e-05, high_N_m: -4.002e-05}
      - {deflection_deg: -22.43, torque_N_m: -2.279e-05, low_N_m: -2.393e-05, high_N_m: -2.165e-05}
      - {deflection_deg: -0.006915, torque_N_m: -7.209e-09, low_N_m: -7.569e-09, high_N_m: -6.849e-09}
      - {deflection_deg: 22.42, torque_N_m: 2.278e-05, low_N_m: 2.164e-05, high_N_m: 2.392e-05}
      - {deflection_deg: 44.84, torque_N_m: 4.212e-05, low_N_m: 4.001e-05, high_N_m: 4.422e-05}
      - {deflection_deg: 67.27, torque_N_m: 5.509e-05, low_N_m: 5.233e-05, high_N_m: 5.784e-05}
    lock: {form: stop lock, material: null, sized: true, passes: true, message: '8 contacts a cycle, the
        peak contact torque to carry', lock_angle_deg: 65.0, peak_contact_torque_N_m: 0.007959, contacts_per_cycle: 8,
      contacts: 80000000.0, cycles: 10000000.0}
    pterostigma:
      form: tube
      material: brass
      sized: true
      passes: true
      message: cartridge brass C26000, half hard tube, 5.97 mm long
      mass_g: 0.05
      dimensions: {outside_diameter_m: 0.0015, inside_diameter_m: 0.001, length_m: 0.005971}
      inertia_added_kg_m2: {Jx: 1.587e-10, Jy: 2.031e-11, Jz: 1.587e-10}
