format: thorax-ocp/1
name: codesign_case_b_build
description: >
  Case B's co-design (Section VI, eqs. 5-7) for a mechanism a builder can make: the wing of
  delaware_case_b_four_bar driven by the synthesized crank-rocker of drive_case_b (excitation kind
  four_bar) through the illustrative motor and gears, the rotational spring (kept at K_r1 >= 5e-5 N m/rad,
  a rod a builder can make), the inertia scalings, the damping and the flap spring tuned jointly with the
  orbit at 10 Hz for eq. (5), under a crank-torque limit of 0.014 N m (below the unlimited optimum's
  0.0160 N m, so it binds). The springs, the lock and the pterostigma are then sized as parts with a
  fatigue factor of 2 over 10^7 cycles (docs/model.md §12-13).
# The model is delaware_case_b_four_bar's (docs/model.md §8 gives every estimate).
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
    pterostigma: {mass: 5.0e-5, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 1.0e-4, K2: 5.0e-5, K3: 0.2, lock_form: stop, damping: 2.0e-7}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {kind: four_bar, frequency_hz: 10, links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.02938, rocker_m: 0.004029}}
  drive_train: {gear_ratio: 20, efficiency: 0.8, torque_constant_N_m_per_A: 1.18e-3, resistance_ohm: 1.5,
                no_load_current_A: 0.04, supply_voltage_V: 3.7, shaft_damping_N_m_s: 2.0e-7,
                rocker_inertia_kg_m2: 2.0e-9}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
study:
  kind: codesign
  variables:
    K_r1: {lower: 5.0e-5}
    K_r2: {}
    delta_Jy: {}
    delta_Jyz: {}
    mu_r: {}
    K_f1: {}
    K_f2: {}
  objective: {kind: eq5, w1: 1, w2: 1, L_ref_gf: 1}
  constraints: {max_crank_torque_N_m: 0.014}
  max_passes: 40
  parts:
    fatigue_safety_factor: 2
    rotation_spring: {form: cantilever_rod, offset_m: 1.5e-3, max_length_m: 0.035}
    flap_spring: {form: helical_torsion_pair, max_length_m: 0.025, max_outside_diameter_m: 8.0e-3}
    pterostigma: {material: brass, outside_diameter_m: 1.5e-3, inside_diameter_m: 1.0e-3}
