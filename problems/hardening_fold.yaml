format: thorax-ocp/1
name: hardening_fold
description: >
  A frequency response that folds: the decoupled flapping model (eq. 4) of the
  case B wing with a ten times stiffer cubic flap spring (K2 = 0.01 N m/rad^3),
  swept from 12 to 24 Hz through both folds of its hysteresis band.
# Why this variant (issue 3): with the docs/model.md §8 values the response of case B does not fold
# between 8 and 14 Hz, because the quadratic aerodynamic damping is strong. A ten times stiffer
# cubic term bends the resonance far enough over: harmonic balance of eq. (4) puts the folds near
# 18.5 and 19.6 Hz, and CVODES time-marching of the full model (eq. 1) with the same spring jumps
# down between 19.0 and 19.5 Hz on an up-sweep and up between 19.0 and 18.5 Hz on a down-sweep.
# The decoupled model is used here because it is smooth: on the full model the §8 lock
# (K3 = 0.2 N m/rad, lightly damped ringing) makes the collocated branch through the upper fold
# rough at practical meshes (README, "Frequency response").
# All other values: docs/model.md §8, as in problems/decoupled_flap.yaml (case B wing with pterostigma,
# alpha* = 25 deg, drive amplitude 30 deg).
model:
  type: decoupled
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
    pterostigma: {mass: 5.0e-5, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.008, K2: 0.01}     # K2: ten times docs/model.md §8
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999}
  excitation: {amplitude_deg: 30, frequency_hz: 12}
discretization: {intervals: 100, degree: 3, scheme: radau}   # smooth model: 100 intervals verify to ~1e-7
study:
  kind: sweep
  parameter: frequency_hz
  start: 12.0
  stop: 24.0
  step: 0.05
  max_step: 0.2
  verify: all
