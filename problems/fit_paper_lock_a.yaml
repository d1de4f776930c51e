format: thorax-ocp/1
name: fit_paper_lock_a
description: >
  Calibration of case A with the paper's lock form (delaware_case_a with lock_form: paper, whose
  orbits collocation does not converge on and shooting on the CVODES cycle map finds) against a
  synthetic bench sweep: the aerodynamic force scale kappa and the lock angle alpha* fitted to the
  stroke amplitude, mean lift and aero power at 8.5, 9.5, 10.5 and 11.5 Hz. The data
  (data/fit_paper_lock_a.csv) are CVODES marches at the "true" kappa = 0.9, alpha* = 27 deg, plus
  seeded noise of 0.5 deg, 0.05 gf and 0.004 W (examples/make_fit_data.py --problem fit_paper_lock_a).
  The fit follows the shot orbits by Newton's method on the cycle map and differentiates them by the
  implicit-function theorem on its fixed point.
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 0.0001, K2: 5.0e-05, K3: 0.2, lock_form: paper, damping: 2.0e-07}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
study:
  kind: fit
  data: data/fit_paper_lock_a.csv
  parameters:
    model.aero.force_scale: {lower: 0.3, upper: 1.5}
    model.alpha_star_deg: {lower: 15, upper: 45}
  weights: sd
