format: thorax-ocp-result/1
name: fit_paper_case_b
status: {success: true, message: 'fit converged in 17 iterations: chi2 1.645e-25 on 0 degrees of freedom',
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
      their parameter sensitivities by the implicit-function theorem', iterations: 17, orbit_solves: 87,
    newton_iterations: 256, marches: 0, solve_time_s: 1.8180147149998902}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.14356493099990075
  compile_time_s: 1.7991278439999405
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, variational_ode: compiled}
  wall_time_s: 3.7706528449998586
  date: '2026-12-21T17:50:55Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.6156213510435532
      initial: 1.0
      standard_error: 0.053336913047534705
      ci95: [0.5110829224238407, 0.7201597796632657]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
      profile_ci95: [0.5327251108003594, 0.7225882619426955]
    model.alpha_star_deg:
      estimate: 32.66185859203745
      initial: 25.0
      standard_error: 0.5751306390224589
      ci95: [31.53462325314792, 33.789093930926974]
      at_bound: false
      lower: 10.0
      upper: 60.0
      unit: deg
      profile_ci95: [31.66278714626224, 33.80263906867274]
  correlation:
  - [1.0000000000000002, -0.32735114464902837]
  - [-0.3273511446490284, 0.9999999999999998]
  chi2: 1.6445562017441272e-25
  dof: 0
  reduced_chi2: null
  initial_chi2: 331.3623728092779
  points:
  - frequency_hz: 10.0
    direction: up
    mean_lift_gf: {measured: 4.15, sd: 0.1, fitted: 4.150000000000034, initial: 5.968839798685543, residual: 3.375077994860476e-13}
    aero_power_W: {measured: 0.24, sd: 0.01, fitted: 0.24000000000000224, initial: 0.24737937315109843,
      residual: 2.248201624865942e-13}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 6.310379055526211
    scaled_by_reduced_chi2: false
    matrix:
    - [0.002844826293440278, -0.0100417231786477]
    - [-0.010041723178647701, 0.33077525194238183]
    intervals: normal
  profiles:
    model.aero.force_scale:
    - [0.4556106119009491, 14.943303695197027]
    - [0.49561329668660015, 7.851948297313571]
    - [0.5356159814722512, 3.5290567814849703]
    - [0.5756186662579021, 0.6286561042053237]
    - [0.6156213510435532, 1.6445562017441272e-25]
    - [0.6556240358292043, 0.49809387651408366]
    - [0.6956267206148552, 2.302389487293883]
    - [0.7356294054005063, 4.585897861635164]
    - [0.7756320901861573, 7.259171821015948]
    model.alpha_star_deg:
    - [30.936466674970074, 11.890834665465794]
    - [31.367814654236916, 6.901217030498544]
    - [31.799162633503762, 2.4268319385796326]
    - [32.23051061277061, 0.5690531527096329]
    - [32.66185859203745, 1.6445562017441272e-25]
    - [33.09320657130429, 0.5009308547783118]
    - [33.52455455057114, 2.134239277278981]
    - [33.955902529837985, 4.7823755534162]
    - [34.38725050910483, 8.40131369351102]
fitted_problem: fit_paper_case_b.fitted.yaml
orbits:
- direction: up
  frequency_hz: 10.0
  initial_state: [0.1935550535329553, -0.9676728724966159, 90.26603082690507, 15.309137339324467]
  metrics:
    stroke_amplitude_deg: 88.57590793219232
    mean_lift_N: 0.040697597500000335
    mean_lift_gf: 4.150000000000034
    mean_drag_N: 0.032505064114021966
    lift_to_drag: 1.2520386779500088
    lift_coefficient: 0.9841246682971644
    aero_power_W: 0.24000000000000224
    damping_power_W: 0.0022719043614195062
    input_power_W: 0.24230200079033432
    rotation_amplitude_deg: 61.3547494300658
    alpha_midstroke_deg: 32.48861211812944
    flip_phase_deg: -12.635430627740503
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.27227598389154417, 0.0]
    - [0.16548817264959784, 0.0]
    - [0.07423744459428308, 0.0]
    - [1.934792632502505e-07, 0.0]
    stable: true
    periodicity_residual: 0.002246148315931728
  verification: {status: verified, energy_balance_error: 0.00012421040195459415, intervals: 600}
  startup: null
