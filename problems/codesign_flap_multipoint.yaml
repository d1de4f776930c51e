format: thorax-ocp/1
name: codesign_flap_multipoint
description: >
  Multi-point co-design of the flap spring (K_f1, K_f2) of the decoupled model (eq. 4): one spring
  that must work at 9, 10 and 11 Hz. Maximises the worst mean lift of the three operating points
  with the stroke amplitude at most 90 deg and the aero power within the paper's 1.5 W motor.
# Model values: those of problems/decoupled_flap.yaml (docs/model.md §8 reference estimates, case B
# wing with its 0.05 g pterostigma); the design variables start from them.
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
  aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
  excitation: {amplitude_deg: 30, frequency_hz: 10}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
discretization: {intervals: 100, degree: 3, scheme: radau}
study:
  kind: codesign
  variables:                 # start from a spring that meets the stroke limit at all three points
    K_f1: {initial: 0.004}
    K_f2: {initial: 0.0}
  objective: {kind: max_lift, aggregate: worst}
  constraints: {max_stroke_amplitude_deg: 90, max_aero_power_W: 1.5}
  operating_points:
    - {frequency_hz: 9}
    - {frequency_hz: 10}
    - {frequency_hz: 11}
  # the spring's tolerance band that keeps the constraints at all three points at a yield of 95 %,
  # the air density scattered by 2 %. The stroke limit binds at 9 Hz, so no band holds it: the spec
  # says what margin it needs, and the robust optimum (the limit tightened by the margin a 2 % spring
  # needs) is written as <name>.robust.spec.yaml with its band
  tolerances:
    yield: 0.95
    samples: 1000
    robust_band_pct: 2
    scatter:
      model.air_density: {distribution: normal, relative_sd: 0.02}
