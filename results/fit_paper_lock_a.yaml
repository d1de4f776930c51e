format: thorax-ocp-result/1
name: fit_paper_lock_a
status: {success: true, message: 'fit converged in 8 iterations: chi2 3.45 on 10 degrees of freedom',
  code: converged, identifiable: true}
problem:
  format: thorax-ocp/1
  name: fit_paper_lock_a
  description: 'Calibration of case A with the paper''s lock form (delaware_case_a with lock_form: paper,
    whose orbits collocation does not converge on and shooting on the CVODES cycle map finds) against
    a synthetic bench sweep: the aerodynamic force scale kappa and the lock angle alpha* fitted to the
    stroke amplitude, mean lift and aero power at 8.5, 9.5, 10.5 and 11.5 Hz. The data (data/fit_paper_lock_a.csv)
    are CVODES marches at the "true" kappa = 0.9, alpha* = 27 deg, plus seeded noise of 0.5 deg, 0.05
    gf and 0.004 W (examples/make_fit_data.py --problem fit_paper_lock_a). The fit follows the shot orbits
    by Newton''s method on the cycle map and differentiates them by the implicit-function theorem on its
    fixed point.

    '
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
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 300, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study:
    kind: fit
    data: data/fit_paper_lock_a.csv
    parameters:
      model.aero.force_scale: {lower: 0.3, upper: 1.5, initial: null}
      model.alpha_star_deg: {lower: 15.0, upper: 45.0, initial: null}
    weights: sd
    sd: {}
    profiles: false
    profile_points: 6
    max_iterations: 50
    tolerance: 1.0e-06
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 300, degree: 3, scheme: radau}
  data: {file: data/fit_paper_lock_a.csv, sha256: 3223ba81dd5d7688fd474e996b84686dd7bedaaa5d0786066e0911dc906741eb,
    rows: 4, values: 12}
  solver: {method: 'Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the CVODES cycle map
      (shooting), their parameter sensitivities by the implicit-function theorem on its fixed point',
    iterations: 8, orbit_solves: 35, newton_iterations: 0, marches: 0, solve_time_s: 40.86214974399991}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.18860967899945535
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, fit_node: compiled,
    interval_newton_events: compiled, model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled,
    parametric_ode_2: compiled, variational_ode: compiled}
  wall_time_s: 41.06894806800028
  date: '2026-12-23T21:25:15Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.9197672915774555
      initial: 1.0
      standard_error: 0.017241742387637142
      ci95: [0.8859740974669691, 0.9535604856879419]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
    model.alpha_star_deg:
      estimate: 26.863323750144993
      initial: 25.0
      standard_error: 0.17681904002856266
      ci95: [26.516764799908064, 27.20988270038192]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
  correlation:
  - [1.0000000000000002, -0.6139549560637678]
  - [-0.6139549560637678, 1.0]
  chi2: 3.450204024102557
  dof: 10
  reduced_chi2: 0.3450204024102557
  initial_chi2: 146.08661808253487
  points:
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 55.392, sd: 0.5, fitted: 55.34280925065811, initial: 55.66844113263728,
      residual: -0.09838149868379276}
    mean_lift_gf: {measured: 1.6428, sd: 0.05, fitted: 1.6480788522039573, initial: 1.7228624119350764,
      residual: 0.10557704407914592}
    aero_power_W: {measured: 0.044769, sd: 0.004, fitted: 0.04585017580185168, initial: 0.04403345173077621,
      residual: 0.27029395046291976}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 62.919, sd: 0.5, fitted: 63.221496798066255, initial: 64.55556970991135,
      residual: 0.6049935961325161}
    mean_lift_gf: {measured: 2.5308, sd: 0.05, fitted: 2.5791101453981033, initial: 2.7361989943371445,
      residual: 0.9662029079620638}
    aero_power_W: {measured: 0.084063, sd: 0.004, fitted: 0.08785907412675535, initial: 0.0871488890564524,
      residual: 0.9490185316888382}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 67.807, sd: 0.5, fitted: 67.65914124348997, initial: 69.3276354772024,
      residual: -0.2957175130200653}
    mean_lift_gf: {measured: 3.5556, sd: 0.05, fitted: 3.5186458383012256, initial: 3.7941079872011136,
      residual: -0.7390832339754905}
    aero_power_W: {measured: 0.13923, sd: 0.004, fitted: 0.14102576239955608, initial: 0.14237148065851496,
      residual: 0.44894059988902224}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 66.996, sd: 0.5, fitted: 67.1329726456945, initial: 69.39284405670811,
      residual: 0.2739452913889977}
    mean_lift_gf: {measured: 4.1156, sd: 0.05, fitted: 4.119462797408967, initial: 4.497507129569235,
      residual: 0.07725594817934223}
    aero_power_W: {measured: 0.18415, sd: 0.004, fitted: 0.1821909642899215, initial: 0.1882639601746565,
      residual: -0.4897589275196304}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 10.92646892166955
    scaled_by_reduced_chi2: false
    matrix:
    - [0.00029727768056164337, -0.0018717450351425084]
    - [-0.0018717450351425084, 0.03126497291662245]
    intervals: normal
fitted_problem: fit_paper_lock_a.fitted.yaml
orbits:
- direction: up
  frequency_hz: 8.5
  initial_state: [0.8523366809670866, -0.9820992092575327, 25.604370791484396, 22.978366774865805]
  metrics:
    stroke_amplitude_deg: 55.34280811664056
    mean_lift_N: 0.016162132403417986
    mean_lift_gf: 1.648078844806125
    mean_drag_N: 0.012631620861244256
    lift_to_drag: 1.2794979029972218
    lift_coefficient: 1.3856418660091376
    aero_power_W: 0.04585017495136416
    damping_power_W: 0.0010879942477829488
    input_power_W: 0.04693816260276035
    rotation_amplitude_deg: 63.10362067523009
    alpha_midstroke_deg: 27.088280098822466
    flip_phase_deg: -13.921376292219104
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.07641914955653692, 0.10630725863408465]
    - [-0.07641914955653692, -0.10630725863408465]
    - [0.005959060788522725, 0.0]
    - [5.118929819469744e-06, 0.0]
    stable: true
    periodicity_residual: 1.105057653800583e-06
  verification: {status: verified, energy_balance_error: -1.4053355302864962e-07, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.8122433633476571, -1.0822986954164735, 43.58759008059977, 9.413715327859538]
  metrics:
    stroke_amplitude_deg: 63.221496921164906
    mean_lift_N: 0.025292430506256645
    mean_lift_gf: 2.579110145284745
    mean_drag_N: 0.018368304375312557
    lift_to_drag: 1.3769605506020621
    lift_coefficient: 1.3302288935344622
    aero_power_W: 0.08785907444404681
    damping_power_W: 0.0016105449612850457
    input_power_W: 0.08946961951746527
    rotation_amplitude_deg: 63.173627120675405
    alpha_midstroke_deg: 27.14919995214467
    flip_phase_deg: -16.368645772438196
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.03539114835007947, 0.1131800162933426]
    - [0.03539114835007947, -0.1131800162933426]
    - [0.017624189052267033, 0.0]
    - [5.215500073660977e-07, 0.0]
    stable: true
    periodicity_residual: 2.7897102919198743e-09
  verification: {status: verified, energy_balance_error: 1.253312707355214e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.6099807162959198, -1.1005498166439387, 62.66798401890088, -11.543489256675674]
  metrics:
    stroke_amplitude_deg: 67.65914096921847
    mean_lift_N: 0.034506128158689406
    mean_lift_gf: 3.5186458330509813
    mean_drag_N: 0.02419415098193064
    lift_to_drag: 1.4262177740587074
    lift_coefficient: 1.2971113067285307
    aero_power_W: 0.1410257623747465
    damping_power_W: 0.002174088260009866
    input_power_W: 0.14319985024402782
    rotation_amplitude_deg: 63.16627773590989
    alpha_midstroke_deg: 27.05907388025831
    flip_phase_deg: -18.639692298296886
    flip_duration: 0.131
    floquet_multipliers:
    - [0.1044279000297717, 0.050942659607567324]
    - [0.1044279000297717, -0.050942659607567324]
    - [0.06729444968009522, 0.0]
    - [7.754538469212666e-08, 0.0]
    stable: true
    periodicity_residual: 5.634014590804556e-07
  verification: {status: verified, energy_balance_error: -2.728554257461453e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [0.2980407624006777, -1.0596279551826953, 74.72024962395156, 10.053254028498504]
  metrics:
    stroke_amplitude_deg: 67.13299835845271
    mean_lift_N: 0.040398145046214105
    mean_lift_gf: 4.11946434778585
    mean_drag_N: 0.028308142812297973
    lift_to_drag: 1.4270856733372081
    lift_coefficient: 1.285897125844787
    aero_power_W: 0.18219109817646453
    damping_power_W: 0.0026454523123510243
    input_power_W: 0.18483649716160586
    rotation_amplitude_deg: 63.23327728749632
    alpha_midstroke_deg: 27.03215170999595
    flip_phase_deg: -19.97203817717076
    flip_duration: 0.131
    floquet_multipliers:
    - [7.36350636021399e-08, 0.0]
    - [0.1633937222502494, 0.0]
    - [0.11094695524045328, 0.0]
    - [0.08280139107387056, 0.0]
    stable: true
    periodicity_residual: 4.139301724499556e-06
  verification: {status: verified, energy_balance_error: -2.8851017261402606e-07, intervals: 300}
  startup: null
