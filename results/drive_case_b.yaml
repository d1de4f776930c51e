format: thorax-ocp-result/1
name: drive_case_b
status: {success: true, message: IPOPT converged, code: optimal}
problem:
  format: thorax-ocp/1
  name: drive_case_b
  description: 'The crank-rocker drive of case B (the paper''s Section V): link lengths that swing the
    rocker through Theta_e = 30 deg with the least distortion of theta_e at constant crank speed, the
    crank no shorter than 2 mm and no link longer than 30 mm, the transmission angle within 40-140 deg.
    The left linkage is the mirror image of the right on the same crank.

    '
  model:
    type: full
    air_density: 1.2
    wing:
      span: 0.13
      chord: 0.02
      elements: 10
      inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
      pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
    flap_spring: {K1: 0.008, K2: 0.001}
    rotation_spring: {K1: 0.0001, K2: 5.0e-05, K3: 0.2, lock_form: stop, damping: 2.0e-07}
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 300, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study:
    kind: drive
    amplitude_deg: null
    min_link_m: 0.002
    max_link_m: 0.03
    transmission_angle_deg: [40.0, 140.0]
  mechanism: null
drive:
  links: {ground_m: 0.02999999947792732, crank_m: 0.002000000034820159, coupler_m: 0.029384590636433082,
    rocker_m: 0.004028832535448561}
  amplitude_deg: 29.999999999999932
  mean_deg: 0.03849236054675972
  time_ratio: 1.010503050936289
  transmission_angle_deg: [66.16355232747533, 127.55405146497452]
  harmonics:
  - {order: 1, amplitude_deg: 29.62294522888475, phase_deg: -1.2798176349973893}
  - {order: 2, amplitude_deg: 0.12997202060568483, phase_deg: 113.8431288040045}
  - {order: 3, amplitude_deg: 0.3879319628386138, phase_deg: 17.550559011619658}
  - {order: 4, amplitude_deg: 0.01673537829698102, phase_deg: 25.483901274844648}
  - {order: 5, amplitude_deg: 0.013720791489906332, phase_deg: 30.580942124069992}
  second_harmonic_pct: 0.43875455192399865
  distortion_pct: 1.3830517611997388
  left_right_mismatch_deg: 1.5727332368560059
  grashof: true
  amplitude_per_percent_deg: {ground_m: 0.35782384250950566, crank_m: 0.3340754403923951, coupler_m: -0.34817329445585044,
    rocker_m: -0.34372598844604957}
  excitation:
    kind: four_bar
    frequency_hz: 10.0
    links: {ground_m: 0.02999999947792732, crank_m: 0.002000000034820159, coupler_m: 0.029384590636433082,
      rocker_m: 0.004028832535448561}
  scan: {points: 225, best_distortion_pct: 2.7844629774592478, optimum_at_or_below: true}
provenance: {thorax_ocp: 0.1.0, casadi: 3.8.2, numpy: 2.4.6, python: 3.11.7, wall_time_s: 0.3564695969980676,
  date: '2026-12-24T07:19:38Z'}
