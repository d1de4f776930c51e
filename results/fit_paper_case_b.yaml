format: thorax-ocp-result/1
name: fit_paper_case_b
status: {success: true, message: 'fit converged in 16 iterations: chi2 7.325e-25 on 0 degrees of freedom',
  code: converged, identifiable: true}
problem:
  format: thorax-ocp/1
  name: fit_paper_case_b
  description: 'Calibration of case B (delaware_case_b, docs/model.md §8) against the paper''s measurement:
    a mean lift of 4.15 gf at about 10 Hz with an aero power of about 0.24 W (Section VI.B). Two data
    values determine at most two parameters: here the aerodynamic force scale kappa and the lock angle
    alpha*, with no degree of freedom left (chi2 0, no check of the model); the flap spring, the inertias
    and the drive are held at the reference values, and whatever error they carry goes into kappa and
    alpha*.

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
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study:
    kind: fit
    data: data/paper_case_b.csv
    parameters:
      model.aero.force_scale: {lower: 0.3, upper: 1.5, initial: null}
      model.alpha_star_deg: {lower: 10.0, upper: 60.0, initial: null}
    weights: sd
    sd: {}
    profiles: true
    profile_points: 4
    max_iterations: 50
    tolerance: 1.0e-06
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 600, degree: 3, scheme: radau}
  data: {file: data/paper_case_b.csv, sha256: 5e78fc40ded9bad8df12aa83046e07e9d46752c9001695b85b2eecc70c68572d,
    rows: 1, values: 2}
  solver: {method: 'Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the collocation equations,
      their parameter sensitivities by the implicit-function theorem', iterations: 16, orbit_solves: 87,
    newton_iterations: 257, marches: 0, solve_time_s: 1.944151981999994}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.14444047500001034
  compile_time_s: 1.7592516899999282
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 3.8578065979997973
  date: '2026-12-23T20:12:31Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.6156213510435202
      initial: 1.0
      standard_error: 0.05333691304828337
      ci95: [0.5110829224223403, 0.7201597796647001]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
      profile_ci95: [0.5327253073464596, 0.7225909437260367]
    model.alpha_star_deg:
      estimate: 32.66185859203783
      initial: 25.0
      standard_error: 0.5751306390215065
      ci95: [31.534623253150173, 33.78909393092549]
      at_bound: false
      lower: 10.0
      upper: 60.0
      unit: deg
      profile_ci95: [31.662906591220015, 33.80263906867424]
  correlation:
  - [1.0, -0.32735114467198045]
  - [-0.3273511446719805, 1.0000000000000002]
  chi2: 7.3247707202034e-25
  dof: 0
  reduced_chi2: null
  initial_chi2: 331.36237280925866
  points:
  - frequency_hz: 10.0
    direction: up
    mean_lift_gf: {measured: 4.15, sd: 0.1, fitted: 4.149999999999976, initial: 5.968839798685491, residual: -2.398081733190338e-13}
    aero_power_W: {measured: 0.24, sd: 0.01, fitted: 0.2400000000000082, initial: 0.2473793731510954,
      residual: 8.215650382226158e-13}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 6.310379055859525
    scaled_by_reduced_chi2: false
    matrix:
    - [0.002844826293520141, -0.010041723179476093]
    - [-0.010041723179476094, 0.3307752519412865]
    intervals: normal
  profiles:
    model.aero.force_scale:
    - [0.45561061189867014, 14.943303628241473]
    - [0.49561329668488274, 7.851975211645408]
    - [0.5356159814710952, 3.529077579390149]
    - [0.5756186662573077, 0.6286561042271289]
    - [0.6156213510435202, 7.3247707202034e-25]
    - [0.6556240358297328, 0.49809387652693626]
    - [0.6956267206159453, 2.3019199664763472]
    - [0.7356294054021579, 4.5858977858985615]
    - [0.7756320901883704, 7.259171821319857]
    model.alpha_star_deg:
    - [30.936466674973314, 11.891089942948351]
    - [31.367814654239446, 6.905139372051082]
    - [31.799162633505574, 2.4268319385552566]
    - [32.2305106127717, 0.5690531527099187]
    - [32.66185859203783, 7.3247707202034e-25]
    - [33.093206571303966, 0.5009308548339031]
    - [33.524554550570095, 2.1342392772940895]
    - [33.95590252983622, 4.782375553379285]
    - [34.38725050910236, 8.40131369336734]
fitted_problem: fit_paper_case_b.fitted.yaml
orbits:
- direction: up
  frequency_hz: 10.0
  initial_state: [0.1935550535330035, -0.9676728724965973, 90.26603082690725, 15.309137339278008]
  metrics:
    stroke_amplitude_deg: 88.57590793219406
    mean_lift_N: 0.040697597499999766
    mean_lift_gf: 4.149999999999976
    mean_drag_N: 0.03250506411402288
    lift_to_drag: 1.252038677949956
    lift_coefficient: 0.9841246682971123
    aero_power_W: 0.2400000000000082
    damping_power_W: 0.0022719043614194403
    input_power_W: 0.24230200079033914
    rotation_amplitude_deg: 61.35474943006552
    alpha_midstroke_deg: 32.48861211812587
    flip_phase_deg: -12.635430627739346
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.2722556561793156, 0.0]
    - [0.16549607789604662, 0.0]
    - [0.07424139271537117, 0.0]
    - [1.934919292863124e-07, 0.0]
    stable: true
    periodicity_residual: 0.002246139307769222
  verification: {status: verified, energy_balance_error: 0.0001242104019501672, intervals: 600}
  startup: null
