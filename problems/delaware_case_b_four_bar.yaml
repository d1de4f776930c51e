format: thorax-ocp/1
name: delaware_case_b_four_bar
description: >
  Case B of the paper (Section VI.B): case A plus the pterostigma, a 0.05 g
  point mass at the tip of the leading edge (docs/model.md §8), driven at 10 Hz
  by the crank-rocker of drive_case_b (kind four_bar: theta_e of the linkage at constant
  crank speed, not the pure cosine).
# Every value is the reference estimate of docs/model.md §8 (the paper gives no parameter table):
#   geometry: span 0.13 m, rectangular chord 0.020 m, 10 blade elements (sized so that
#     L ~ C_L 1/2 rho S_2 (pi f Theta_f)^2 and P_a ~ 4/(3 pi) C_a w^3 Theta_f^3 match the paper near 10 Hz, 90 deg);
#   inertia: Jz = m R^2/3 of a 0.27 g wing, Jy = m c^2/3 of a 0.1 g membrane, Jx = Jz + Jy (flat plate),
#     Jyz = m (R/2)(c/2) of the membrane;
#   flap spring K1, K2: resonance near 10 Hz with the pterostigma; rotational spring K1, K2 and
#     lock K3 >> K1 (holds theta_r within a few degrees of theta_r*); damping ~10 % of critical
#     for the pitch mode; alpha* = 25 deg, the tuned case of Section IV.B;
#   drive amplitude Theta_e = 30 deg (Section V); aero and smoothing: docs/model.md defaults.
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
    pterostigma: {mass: 5.0e-5, span_position: 0.13, chord_position: 0.0}   # docs/model.md §8: 0.05 g at r = R, zeta = 0
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 1.0e-4, K2: 5.0e-5, K3: 0.2, lock_form: stop, damping: 2.0e-7}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {kind: four_bar, frequency_hz: 10, links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.02938, rocker_m: 0.004029}}
  # an illustrative micro DC motor (the paper gives no motor data) through two gear stages (N = 20,
  # eta = 0.8): K_t = 1.18 mN m/A, R_m = 1.5 ohm, I_0 = 40 mA at 3.7 V; friction B_s = 2e-7 N m s/rad
  # at the crank; rockers of 2e-9 kg m^2 each
  drive_train: {gear_ratio: 20, efficiency: 0.8, torque_constant_N_m_per_A: 1.18e-3, resistance_ohm: 1.5,
                no_load_current_A: 0.04, supply_voltage_V: 3.7, shaft_damping_N_m_s: 2.0e-7,
                rocker_inertia_kg_m2: 2.0e-9}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
study:
  kind: orbit
