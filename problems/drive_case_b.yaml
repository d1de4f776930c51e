format: thorax-ocp/1
name: drive_case_b
description: >
  The crank-rocker drive of case B (the paper's Section V): link lengths that swing the rocker
  through Theta_e = 30 deg with the least distortion of theta_e at constant crank speed, the crank
  no shorter than 2 mm and no link longer than 30 mm, the transmission angle within 40-140 deg.
  The left linkage is the mirror image of the right on the same crank.
# Model values: problems/delaware_case_b.yaml; the drive's result block gives the excitation that
# drives it with this linkage (model.excitation kind four_bar).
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
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
study:
  kind: drive
  min_link_m: 0.002
  max_link_m: 0.030
  transmission_angle_deg: [40, 140]
