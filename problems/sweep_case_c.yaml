format: thorax-ocp/1
name: sweep_case_c
description: >
  Frequency response 5-15 Hz of delaware_case_c (study sweep).
  Case C of the paper (Section VI.B): the rotational spring cut
  (K_r1 = K_r2 = 0), no pterostigma; the lock alone holds the pitch at alpha*.
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
  flap_spring: {K1: 0.008, K2: 0.001}
  rotation_spring: {K1: 0.0, K2: 0.0, K3: 0.2, lock_form: stop, damping: 2.0e-7}   # spring rod cut
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 5}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
discretization: {intervals: 600, degree: 3, scheme: radau}
verification: {periodicity_tolerance: 5.0e-2}
study:
  kind: sweep
  start: 5.0
  stop: 15.0
  step: 0.05
  max_step: 0.5
  max_points: 1500
  verify: special
