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
    iterations: 8, orbit_solves: 35, newton_iterations: 0, marches: 0, solve_time_s: 16.932089846999588}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.10075883600075031
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, fit_node: compiled,
    interval_newton_events: compiled, model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled,
    parametric_ode_2: compiled, variational_ode: compiled}
  wall_time_s: 17.044387320001988
  date: '2026-12-24T01:07:59Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.9197671888483073
      initial: 1.0
      standard_error: 0.01724210445211861
      ci95: [0.8859732851044771, 0.9535610925921375]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
    model.alpha_star_deg:
      estimate: 26.863324639884667
      initial: 25.0
      standard_error: 0.1768080105442726
      ci95: [26.516787307039714, 27.20986197272962]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
  correlation:
  - [1.0, -0.613934188937794]
  - [-0.6139341889377937, 1.0]
  chi2: 3.4502042406395814
  dof: 10
  reduced_chi2: 0.34502042406395816
  initial_chi2: 146.08661666806233
  points:
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 55.392, sd: 0.5, fitted: 55.34280706710048, initial: 55.668441133064285,
      residual: -0.09838586579904529}
    mean_lift_gf: {measured: 1.6428, sd: 0.05, fitted: 1.6480786771216307, initial: 1.7228624134079662,
      residual: 0.10557354243261319}
    aero_power_W: {measured: 0.044769, sd: 0.004, fitted: 0.0458501725636253, initial: 0.04403345178061798,
      residual: 0.2702931409063244}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 62.919, sd: 0.5, fitted: 63.22149723046438, initial: 64.55556966463766,
      residual: 0.604994460928765}
    mean_lift_gf: {measured: 2.5308, sd: 0.05, fitted: 2.5791100025465585, initial: 2.736198996046183,
      residual: 0.9662000509311675}
    aero_power_W: {measured: 0.084063, sd: 0.004, fitted: 0.08785907472785662, initial: 0.08714888915061687,
      residual: 0.9490186819641546}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 67.807, sd: 0.5, fitted: 67.65914130303067, initial: 69.32763556154994,
      residual: -0.29571739393867347}
    mean_lift_gf: {measured: 3.5556, sd: 0.05, fitted: 3.5186456605327305, initial: 3.7941079855202804,
      residual: -0.7390867893453912}
    aero_power_W: {measured: 0.13923, sd: 0.004, fitted: 0.14102576235842032, initial: 0.14237148116617762,
      residual: 0.4489405896050819}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 66.996, sd: 0.5, fitted: 67.13297299608477, initial: 69.39284398541908,
      residual: 0.2739459921695584}
    mean_lift_gf: {measured: 4.1156, sd: 0.05, fitted: 4.1194626320912775, initial: 4.4975071245167335,
      residual: 0.07725264182555591}
    aero_power_W: {measured: 0.18415, sd: 0.004, fitted: 0.1821909653979529, initial: 0.18826396168426965,
      residual: -0.48975865051177625}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 10.927490265850812
    scaled_by_reduced_chi2: false
    matrix:
    - [0.00029729016593776843, -0.001871604274266815]
    - [-0.0018716042742668144, 0.031261072592623604]
    intervals: normal
fitted_problem: fit_paper_lock_a.fitted.yaml
orbits:
- direction: up
  frequency_hz: 8.5
  initial_state: [0.8523367246814564, -0.9820989512715741, 25.604363402402353, 22.978363964342403]
  metrics:
    stroke_amplitude_deg: 55.342806424624385
    mean_lift_N: 0.01616212986743896
    mean_lift_gf: 1.6480785862082323
    mean_drag_N: 0.01263161976916078
    lift_to_drag: 1.2794978128535563
    lift_coefficient: 1.3856417333173625
    aero_power_W: 0.04585016928405732
    damping_power_W: 0.001087994120040853
    input_power_W: 0.046938158550614825
    rotation_amplitude_deg: 63.103610559542915
    alpha_midstroke_deg: 27.088282218667416
    flip_phase_deg: -13.921373892803654
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.07636914593291888, 0.10640200120497786]
    - [-0.07636914593291888, -0.10640200120497786]
    - [0.005966677108663107, 0.0]
    - [5.109051528096363e-06, 0.0]
    stable: true
    periodicity_residual: 1.1595778135888655e-06
  verification: {status: verified, energy_balance_error: -1.0340165656504038e-07, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.812243372859976, -1.0822987143944074, 43.58759041912993, 9.413732346524306]
  metrics:
    stroke_amplitude_deg: 63.221497166283115
    mean_lift_N: 0.025292429087530113
    mean_lift_gf: 2.5791100006149006
    mean_drag_N: 0.01836830475098233
    lift_to_drag: 1.3769604452026245
    lift_coefficient: 1.3302288086030758
    aero_power_W: 0.08785907525943316
    damping_power_W: 0.0016105449423685963
    input_power_W: 0.08946962009412406
    rotation_amplitude_deg: 63.17363655584179
    alpha_midstroke_deg: 27.149201806388675
    flip_phase_deg: -16.368643195156892
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.034338735267112945, 0.11310170659550227]
    - [0.034338735267112945, -0.11310170659550227]
    - [0.01732771339664123, 0.0]
    - [5.338217051043405e-07, 0.0]
    stable: true
    periodicity_residual: 1.4153490080328085e-08
  verification: {status: verified, energy_balance_error: -1.2035113702699504e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.6099807210258668, -1.100549790243666, 62.66800166447729, -11.544259410885518]
  metrics:
    stroke_amplitude_deg: 67.65914139952056
    mean_lift_N: 0.03450612662915613
    mean_lift_gf: 3.518645677081993
    mean_drag_N: 0.024194151267352883
    lift_to_drag: 1.4262176940142564
    lift_coefficient: 1.2971112327333547
    aero_power_W: 0.14102576260892047
    damping_power_W: 0.002174088233125119
    input_power_W: 0.14319985066329255
    rotation_amplitude_deg: 63.16629766412504
    alpha_midstroke_deg: 27.059075858136797
    flip_phase_deg: -18.639689602608197
    flip_duration: 0.131
    floquet_multipliers:
    - [0.10455117203613692, 0.05072603404181907]
    - [0.10455117203613692, -0.05072603404181907]
    - [0.06785263082562591, 0.0]
    - [7.689015089215611e-08, 0.0]
    stable: true
    periodicity_residual: 3.2668500386785478e-06
  verification: {status: verified, energy_balance_error: -1.2482767066530198e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [0.2980408221798969, -1.0596279753010893, 74.7202466678046, 10.053480226131343]
  metrics:
    stroke_amplitude_deg: 67.13299860682471
    mean_lift_N: 0.040398144166726935
    mean_lift_gf: 4.119464258103117
    mean_drag_N: 0.028308144219864613
    lift_to_drag: 1.4270855713098436
    lift_coefficient: 1.2858970883353151
    aero_power_W: 0.18219109807367173
    damping_power_W: 0.00264545207129797
    input_power_W: 0.18483649650150355
    rotation_amplitude_deg: 63.23331910724738
    alpha_midstroke_deg: 27.032148072555163
    flip_phase_deg: -19.972031549133472
    flip_duration: 0.131
    floquet_multipliers:
    - [7.438081128796625e-08, 0.0]
    - [0.16275430173151317, 0.0]
    - [0.1099434327084905, 0.0]
    - [0.08303818801341599, 0.0]
    stable: true
    periodicity_residual: 1.5480956349826737e-06
  verification: {status: verified, energy_balance_error: -2.902211801600457e-07, intervals: 300}
  startup: null
