format: thorax-ocp/1
name: sweep_case_b_four_bar
description: >
  Frequency response 5-15 Hz of delaware_case_b_four_bar (study sweep): case B driven by the
  crank-rocker of drive_case_b instead of the pure cosine.
  Case B of the paper (Section VI.B): case A plus the pterostigma, a 0.05 g
  point mass at the tip of the leading edge (docs/model.md §8), driven at 10 Hz.
# Every value is the reference estimate of docs/model.md §8 (the paper gives no parameter table):
#   geometry: span 0.13 m, rectangular chord 0.020 m, 10 blade elements (sized so that
#     L ~ C_L 1/2 rho S_2 (pi f Theta_f)^2 and P_a ~ 4/(3 pi) C_a w^3 Theta_f^3 match the paper near 10 Hz, 90 deg);
#   inertia: Jz = m R^2/3 of a 0.27 g wing, Jy = m c^2/3 of a 0.1 g membrane, Jx = Jz + Jy (flat plate),
#     Jyz = m (R/2)(c/2) of the membrane;
#   flap spring K1, K2: resonance near 10 Hz with the pterostigma; rotational spring K1, K2 and
#     lock K3 >> K1 (holds theta_r within a few degrees of theta_r*); damping ~10 % of critical
#     for the pitch mode; alpha* = 25 deg, the tuned case of Section IV.B;
#   drive amplitude Theta_e = 30 deg (Section V); aero and smoothing: docs/model.md defaults.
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
  excitation: {kind: four_bar, frequency_hz: 5, links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.02938, rocker_m: 0.004029}}
  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}
# Sweep settings (README, "Frequency response"): 600 intervals. The branch is traced on event meshes
# (the lock's contact entries and exits pinned to interval edges, their phases unknowns), so the
# contacts do not move across the nodes; on 600 intervals every point verifies with CVODES
# (258 of 258 points, largest residual 1.8e-2, median 3.3e-4). On one fixed mesh the lock's lightly damped ringing made the
# collocated branch fold where the true one does not, and 1200 intervals were needed. CVODES checks
# the ends and the special points (verify: special), every other point carries the multipliers of
# the collocation. The periodicity tolerance is 5e-2: next to the lock's micro-folds the ringing's
# phase error gives residuals of a few 1e-2, while a wrong orbit misses x(0) by 0.1 to 1.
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
