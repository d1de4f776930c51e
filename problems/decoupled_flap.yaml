format: thorax-ocp/1
name: decoupled_flap
description: >
  The decoupled flapping model, eq. (4) of the paper (docs/model.md §5): the case B
  wing held at alpha* = 25 deg with an instantaneous flip, a hardening flap
  spring and quadratic aerodynamic damping C_a, driven at 10 Hz.
# Values: docs/model.md §8 (see delaware_case_b.yaml); J = sin^2(theta_r*) Jx + cos^2(theta_r*) Jz
# with the pterostigma included. The rotational spring does not enter eq. (4) and is omitted.
model:
  type: decoupled
  air_density: 1.2
  wing:
    span: 0.13
    chord: 0.020
    elements: 10
    inertia: {Jx: 1.516e-6, Jy: 1.6e-8, Jz: 1.5e-6, Jyz: 7.2e-8}
    pterostigma: {mass: 5.0e-5, span_position: 0.13, chord_position: 0.0}
  flap_spring: {K1: 0.008, K2: 0.001}
  alpha_star_deg: 25
  aero: {normal_coefficient: dickinson1999}
  excitation: {amplitude_deg: 30, frequency_hz: 10}
study:
  kind: orbit
