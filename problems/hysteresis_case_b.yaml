format: thorax-ocp/1
name: hysteresis_case_b
description: >
  Hysteresis of the full model (eq. 1): case B of the paper with a ten times
  stiffer cubic flap spring (K2 = 0.01 N m/rad^3), swept from 14 to 24 Hz
  through both folds of its hysteresis band, with its stable and unstable
  branches and the jumps a bench sweep would show.
# All values but flap_spring.K2 are those of sweep_case_b (docs/model.md §8: the case B wing with its
# pterostigma, the stop lock at alpha* = 25 deg, drive amplitude 30 deg).
model:
  type: full
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
    pterostigma: {mass: 5.0e-5, span_position: 0.13, chord_position: 0.0}   # docs/model.md §8: 0.05 g at r = R, zeta = 0
  flap_spring: {K1: 0.008, K2: 0.01}       # K2: ten times docs/model.md §8
  rotation_spring: {K1: 1.0e-4, K2: 5.0e-5, K3: 0.2, lock_form: stop, damping: 2.0e-7}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 14}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
discretization: {intervals: 600, degree: 3, scheme: radau}
verification: {periodicity_tolerance: 5.0e-2}
study:
  kind: sweep
  start: 14.0
  stop: 24.0
  step: 0.05
  max_step: 0.5
  max_points: 1500
  verify: special
