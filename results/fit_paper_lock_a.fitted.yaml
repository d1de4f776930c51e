# Fitted model written by thorax-ocp (study fit): the problem's model with the estimated
# parameters, as an orbit problem; sweeps and co-designs can start from it.
# Solve it: thorax-ocp solve <this file>
format: thorax-ocp/1
name: fit_paper_lock_a_fitted
description: The model of fit_paper_lock_a with the parameters fitted to data/fit_paper_lock_a.csv (chi2
  3.45 on 10 degrees of freedom), as an orbit problem.
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.02
    elements: 10
    inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
    pterostigma: null
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 0.0001, K2: 5.0e-05, K3: 0.2, lock_form: paper, damping: 2.0e-07}
  alpha_star_deg: 26.863338550007835
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 0.9197665688770517}
  excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
  smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
discretization: {intervals: 300, degree: 3, scheme: radau, max_intervals: 2400}
verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
study: {kind: orbit}
