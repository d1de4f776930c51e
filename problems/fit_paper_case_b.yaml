format: thorax-ocp/1
name: fit_paper_case_b
description: >
  Calibration of case B (delaware_case_b, docs/model.md §8) against the paper's measurement: a mean
  lift of 4.15 gf at about 10 Hz with an aero power of about 0.24 W (Section VI.B). Two data values
  determine at most two parameters: here the aerodynamic force scale kappa and the lock angle alpha*,
  with no degree of freedom left (chi2 0, no check of the model); the flap spring, the inertias and
  the drive are held at the reference values, and whatever error they carry goes into kappa and alpha*.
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
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
discretization: {intervals: 600, degree: 3, scheme: radau}
verification: {periodicity_tolerance: 5.0e-2}
study:
  kind: fit
  data: data/paper_case_b.csv
  parameters:
    model.aero.force_scale: {lower: 0.3, upper: 1.5}
    model.alpha_star_deg: {lower: 10, upper: 60}
  weights: sd
  profiles: true
  profile_points: 4
