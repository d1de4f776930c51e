format: thorax-ocp/1
name: fit_synthetic_b
description: >
  Calibration of case B (delaware_case_b, docs/model.md §8) against a synthetic bench sweep:
  the flap spring K1, the aerodynamic force scale kappa and the lock angle alpha* fitted to the
  stroke amplitude, mean lift and aero power measured at 12 frequencies, 7 to 12.5 Hz.
  The data (data/fit_synthetic_b.csv) are CVODES marches at the "true" parameters K1 = 0.0088 N m/rad,
  kappa = 0.8, alpha* = 28 deg, plus seeded noise of 0.5 deg, 0.05 gf and 0.004 W
  (examples/make_fit_data.py). The fit starts from the reference values of the model below.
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
# 600 intervals, as the sweeps of case B: on 300 the lock's ringing is resolved coarsely enough that chi2
# is rough at the level of its profile's resolution; periodicity tolerance as the sweeps (docs/accuracy.md).
discretization: {intervals: 600, degree: 3, scheme: radau}
verification: {periodicity_tolerance: 5.0e-2}
study:
  kind: fit
  data: data/fit_synthetic_b.csv
  parameters:
    model.flap_spring.K1: {lower: 0.004, upper: 0.016}
    model.aero.force_scale: {lower: 0.3, upper: 1.5}
    model.alpha_star_deg: {lower: 15, upper: 45}
  weights: sd
  profiles: true
  profile_points: 4
