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
    iterations: 8, orbit_solves: 35, newton_iterations: 0, marches: 0, solve_time_s: 23.546162177999577}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.1068621210015408
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, fit_node: compiled,
    interval_newton_events: compiled, model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled,
    parametric_ode_2: compiled, variational_ode: compiled}
  wall_time_s: 23.66400226299993
  date: '2026-12-24T00:09:24Z'
fit:
  parameters:
    model.aero.force_scale:
      estimate: 0.9197671172988563
      initial: 1.0
      standard_error: 0.017241811317838064
      ci95: [0.8859737880876586, 0.953560446510054]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
    model.alpha_star_deg:
      estimate: 26.863325499953532
      initial: 25.0
      standard_error: 0.1768206691083929
      ci95: [26.516763356778807, 27.20988764312826]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
  correlation:
  - [1.0, -0.6139603787057751]
  - [-0.6139603787057749, 0.9999999999999998]
  chi2: 3.450203804652216
  dof: 10
  reduced_chi2: 0.3450203804652216
  initial_chi2: 146.08661666806233
  points:
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 55.392, sd: 0.5, fitted: 55.342806870487095, initial: 55.668441133064285,
      residual: -0.09838625902581555}
    mean_lift_gf: {measured: 1.6428, sd: 0.05, fitted: 1.6480785435819398, initial: 1.7228624134079662,
      residual: 0.10557087163879597}
    aero_power_W: {measured: 0.044769, sd: 0.004, fitted: 0.04585017070955023, initial: 0.04403345178061798,
      residual: 0.27029267738755586}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 62.919, sd: 0.5, fitted: 63.221497221367194, initial: 64.55556966463766,
      residual: 0.6049944427343945}
    mean_lift_gf: {measured: 2.5308, sd: 0.05, fitted: 2.5791098965370978, initial: 2.736198996046183,
      residual: 0.9661979307419521}
    aero_power_W: {measured: 0.084063, sd: 0.004, fitted: 0.08785907545325619, initial: 0.08714888915061687,
      residual: 0.9490188633140481}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 67.807, sd: 0.5, fitted: 67.65914110748098, initial: 69.32763556154994,
      residual: -0.29571778503805035}
    mean_lift_gf: {measured: 3.5556, sd: 0.05, fitted: 3.518645518550129, initial: 3.7941079855202804,
      residual: -0.7390896289974247}
    aero_power_W: {measured: 0.13923, sd: 0.004, fitted: 0.14102576249471588, initial: 0.14237148116617762,
      residual: 0.4489406236789714}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 66.996, sd: 0.5, fitted: 67.13297275177251, initial: 69.39284398541908,
      residual: 0.2739455035450362}
    mean_lift_gf: {measured: 4.1156, sd: 0.05, fitted: 4.119462468714614, initial: 4.4975071245167335,
      residual: 0.07724937429228973}
    aero_power_W: {measured: 0.18415, sd: 0.004, fitted: 0.18219096438922255, initial: 0.18826396168426965,
      residual: -0.48975890269436356}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 10.926511732096866
    scaled_by_reduced_chi2: false
    matrix:
    - [0.0002972800575199288, -0.001871786295129528]
    - [-0.0018717862951295274, 0.031265549023939763]
    intervals: normal
fitted_problem: fit_paper_lock_a.fitted.yaml
orbits:
- direction: up
  frequency_hz: 8.5
  initial_state: [0.852336763276518, -0.9820991643725252, 25.60436838998473, 22.9783661440353]
  metrics:
    stroke_amplitude_deg: 55.34280908577434
    mean_lift_N: 0.016162130287729785
    mean_lift_gf: 1.648078629065969
    mean_drag_N: 0.012631620766771786
    lift_to_drag: 1.279497745075217
    lift_coefficient: 1.3856416360938015
    aero_power_W: 0.045850174458846316
    damping_power_W: 0.0010879942673874823
    input_power_W: 0.04693816094397502
    rotation_amplitude_deg: 63.10360779341207
    alpha_midstroke_deg: 27.088278268221103
    flip_phase_deg: -13.92137399814281
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.07633472198268565, 0.10646198788723074]
    - [-0.07633472198268565, -0.10646198788723074]
    - [0.005971930236261704, 0.0]
    - [5.102238366078036e-06, 0.0]
    stable: true
    periodicity_residual: 1.3301359509742035e-06
  verification: {status: verified, energy_balance_error: -1.657981186013616e-07, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.8122433753667274, -1.0822987164652944, 43.587590808133676, 9.413741408899114]
  metrics:
    stroke_amplitude_deg: 63.22149730990674
    mean_lift_N: 0.025292428034471456
    mean_lift_gf: 2.579109893232802
    mean_drag_N: 0.018368304794875275
    lift_to_drag: 1.3769603845820328
    lift_coefficient: 1.3302287471746561
    aero_power_W: 0.08785907583092785
    damping_power_W: 0.0016105449433731745
    input_power_W: 0.08946962071405248
    rotation_amplitude_deg: 63.17364262896371
    alpha_midstroke_deg: 27.149204030578144
    flip_phase_deg: -16.368641607163852
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.03434291750545543, 0.11310193689042952]
    - [0.03434291750545543, -0.11310193689042952]
    - [0.017328566260854897, 0.0]
    - [5.337831315227346e-07, 0.0]
    stable: true
    periodicity_residual: 1.100672568624328e-08
  verification: {status: verified, energy_balance_error: -6.73396619064969e-10, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.6099807215728246, -1.1005497643066733, 62.66801842455494, -11.545033542955323]
  metrics:
    stroke_amplitude_deg: 67.65914107366427
    mean_lift_N: 0.034506125189633134
    mean_lift_gf: 3.5186455302914994
    mean_drag_N: 0.024194151501048415
    lift_to_drag: 1.4262176207393702
    lift_coefficient: 1.2971111911147568
    aero_power_W: 0.14102576237752526
    damping_power_W: 0.002174088152128275
    input_power_W: 0.14319985025519258
    rotation_amplitude_deg: 63.16631675009821
    alpha_midstroke_deg: 27.059077541381242
    flip_phase_deg: -18.639687178124277
    flip_duration: 0.131
    floquet_multipliers:
    - [0.10447092241499298, 0.05092270845311363]
    - [0.10447092241499298, -0.05092270845311363]
    - [0.06651432441130731, 0.0]
    - [7.841893969100654e-08, 0.0]
    stable: true
    periodicity_residual: 1.0824622634831267e-06
  verification: {status: verified, energy_balance_error: -1.916628792860399e-09, intervals: 300}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [0.29804053048432866, -1.0596276896707166, 74.72019278392577, 10.053723860584702]
  metrics:
    stroke_amplitude_deg: 67.13297279824405
    mean_lift_N: 0.04039812655056004
    mean_lift_gf: 4.119462461754018
    mean_drag_N: 0.028308139916974756
    lift_to_drag: 1.427085165929098
    lift_coefficient: 1.2858975163017572
    aero_power_W: 0.18219096461626894
    damping_power_W: 0.002645450069362359
    input_power_W: 0.1848364145564046
    rotation_amplitude_deg: 63.23340641340562
    alpha_midstroke_deg: 27.032179919926335
    flip_phase_deg: -19.972006321782352
    flip_duration: 0.131
    floquet_multipliers:
    - [7.622414222030471e-08, 0.0]
    - [0.1607869443259849, 0.0]
    - [0.10759635791211881, 0.0]
    - [0.08379159737536017, 0.0]
    stable: true
    periodicity_residual: 4.25338954035112e-08
  verification: {status: verified, energy_balance_error: -6.991409201740546e-10, intervals: 300}
  startup: null
