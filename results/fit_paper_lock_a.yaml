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
    iterations: 8, orbit_solves: 35, newton_iterations: 0, marches: 0, solve_time_s: 17.019651425995107}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.10667929799819831
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, fit_node: compiled,
    interval_newton_events: compiled, model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled,
    parametric_ode_2: compiled, parametric_ode_7: compiled, reduced_node: compiled, reduced_node_values: compiled,
    variational_ode: compiled}
  wall_time_s: 17.13502408599743
  date: '2026-12-24T10:36:42Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.9197665688770517
      initial: 1.0
      standard_error: 0.017241558371328666
      ci95: [0.8859737354319024, 0.9535594023222009]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
    model.alpha_star_deg:
      estimate: 26.863338550007835
      initial: 25.0
      standard_error: 0.1768143563814511
      ci95: [26.516788779550563, 27.209888320465108]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
  correlation:
  - [1.0, -0.6139403721612189]
  - [-0.6139403721612187, 1.0000000000000002]
  chi2: 3.450200166634364
  dof: 10
  reduced_chi2: 0.3450200166634364
  initial_chi2: 146.08661666806233
  points:
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 55.392, sd: 0.5, fitted: 55.34280359618195, initial: 55.668441133064285,
      residual: -0.09839280763610248}
    mean_lift_gf: {measured: 1.6428, sd: 0.05, fitted: 1.6480780326285687, initial: 1.7228624134079662,
      residual: 0.10556065257137259}
    aero_power_W: {measured: 0.044769, sd: 0.004, fitted: 0.0458501841901191, initial: 0.04403345178061798,
      residual: 0.270296047529775}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 62.919, sd: 0.5, fitted: 63.221491230033415, initial: 64.55556966463766,
      residual: 0.6049824600668359}
    mean_lift_gf: {measured: 2.5308, sd: 0.05, fitted: 2.5791088572410845, initial: 2.736198996046183,
      residual: 0.9661771448216872}
    aero_power_W: {measured: 0.084063, sd: 0.004, fitted: 0.08785908436988127, initial: 0.08714888915061687,
      residual: 0.9490210924703174}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 67.807, sd: 0.5, fitted: 67.65912748034995, initial: 69.32763556154994,
      residual: -0.2957450393001011}
    mean_lift_gf: {measured: 3.5556, sd: 0.05, fitted: 3.51864376155676, initial: 3.7941079855202804,
      residual: -0.739124768864805}
    aero_power_W: {measured: 0.13923, sd: 0.004, fitted: 0.1410257417800188, initial: 0.14237148116617762,
      residual: 0.4489354450047042}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 66.996, sd: 0.5, fitted: 67.13297736793281, initial: 69.39284398541908,
      residual: 0.2739547358656296}
    mean_lift_gf: {measured: 4.1156, sd: 0.05, fitted: 4.119461952430285, initial: 4.4975071245167335,
      residual: 0.0772390486057084}
    aero_power_W: {measured: 0.18415, sd: 0.004, fitted: 0.1821910535319794, initial: 0.18826396168426965,
      residual: -0.48973661700515286}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 10.926387251571539
    scaled_by_reduced_chi2: false
    matrix:
    - [0.0002972713350719336, -0.0018716310197651506]
    - [-0.00187163101976515, 0.0312633166225868]
    intervals: normal
fitted_problem: fit_paper_lock_a.fitted.yaml
orbits:
- direction: up
  frequency_hz: 8.5
  initial_state: [0.8523366049114192, -0.9820984980878713, 25.604362185976154, 22.978402134421696]
  metrics:
    stroke_amplitude_deg: 55.342801612945344
    mean_lift_N: 0.016162122756161246
    mean_lift_gf: 1.6480778610597142
    mean_drag_N: 0.012631622286554461
    lift_to_drag: 1.2794969948844
    lift_coefficient: 1.3856413645841898
    aero_power_W: 0.04585017716093365
    damping_power_W: 0.0010879939333146031
    input_power_W: 0.04693816901415998
    rotation_amplitude_deg: 63.10358281321427
    alpha_midstroke_deg: 27.08828771470107
    flip_phase_deg: -13.921360487422762
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.076310808014813, 0.10650311656027991]
    - [-0.076310808014813, -0.10650311656027991]
    - [0.0059751006023730565, 0.0]
    - [5.0981558601562e-06, 0.0]
    stable: true
    periodicity_residual: 6.224638826171859e-07
  verification: {status: verified, energy_balance_error: -4.431549660974957e-08, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.812243210037822, -1.082298675728402, 43.58759338028282, 9.413831077499934]
  metrics:
    stroke_amplitude_deg: 63.22149128066767
    mean_lift_N: 0.025292417924036272
    mean_lift_gf: 2.579108862255334
    mean_drag_N: 0.01836830873188574
    lift_to_drag: 1.3769595390201004
    lift_coefficient: 1.3302284691464679
    aero_power_W: 0.08785908432254691
    damping_power_W: 0.001610544719293487
    input_power_W: 0.0894696292912414
    rotation_amplitude_deg: 63.17366395856743
    alpha_midstroke_deg: 27.149231621048024
    flip_phase_deg: -16.368627924458067
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.03433867129908179, 0.11310157482538746]
    - [0.03433867129908179, -0.11310157482538746]
    - [0.017327443034986928, 0.0]
    - [5.338361952519745e-07, 0.0]
    stable: true
    periodicity_residual: 5.817201524743106e-09
  verification: {status: verified, energy_balance_error: 2.787549318854504e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.6099805115696986, -1.1005494085787033, 62.66820688830802, -11.554073147932566]
  metrics:
    stroke_amplitude_deg: 67.65912754880952
    mean_lift_N: 0.03450610785420657
    mean_lift_gf: 3.5186437625699467
    mean_drag_N: 0.024194156520319435
    lift_to_drag: 1.4262166083461787
    lift_coefficient: 1.297111058040029
    aero_power_W: 0.141025742937253
    damping_power_W: 0.0021740871643424462
    input_power_W: 0.14319982926224142
    rotation_amplitude_deg: 63.16644012008953
    alpha_midstroke_deg: 27.059106902639723
    flip_phase_deg: -18.639665994619126
    flip_duration: 0.131
    floquet_multipliers:
    - [0.1046663291166898, 0.05055204608069505]
    - [0.1046663291166898, -0.05055204608069505]
    - [0.06770472183053804, 0.0]
    - [7.701397979934804e-08, 0.0]
    stable: true
    periodicity_residual: 7.589112003794782e-07
  verification: {status: verified, energy_balance_error: -5.861417808576665e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [0.2980403848047979, -1.0596274701769208, 74.72017756160585, 10.053933111174095]
  metrics:
    stroke_amplitude_deg: 67.1329574266832
    mean_lift_N: 0.04039810504652275
    mean_lift_gf: 4.119460268952471
    mean_drag_N: 0.028308145161540635
    lift_to_drag: 1.427084141895934
    lift_coefficient: 1.2858974206834135
    aero_power_W: 0.18219092169756682
    damping_power_W: 0.0026454487694905445
    input_power_W: 0.18483636979401022
    rotation_amplitude_deg: 63.233444141149356
    alpha_midstroke_deg: 27.03221098016947
    flip_phase_deg: -19.97198147486801
    flip_duration: 0.131
    floquet_multipliers:
    - [7.622537698259713e-08, 0.0]
    - [0.16078427753313476, 0.0]
    - [0.10759650282782104, 0.0]
    - [0.08379242030144564, 0.0]
    stable: true
    periodicity_residual: 2.2835643991160284e-08
  verification: {status: verified, energy_balance_error: -3.641313350686572e-09, intervals: 300}
  startup: null
