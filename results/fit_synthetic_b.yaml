format: thorax-ocp-result/1
name: fit_synthetic_b
status: {success: true, message: 'fit converged in 12 iterations: chi2 24.74 on 33 degrees of freedom',
  code: converged, identifiable: true}
problem:
  format: thorax-ocp/1
  name: fit_synthetic_b
  description: 'Calibration of case B (delaware_case_b, docs/model.md §8) against a synthetic bench sweep:
    the flap spring K1, the aerodynamic force scale kappa and the lock angle alpha* fitted to the stroke
    amplitude, mean lift and aero power measured at 12 frequencies, 7 to 12.5 Hz. The data (data/fit_synthetic_b.csv)
    are CVODES marches at the "true" parameters K1 = 0.0088 N m/rad, kappa = 0.8, alpha* = 28 deg, plus
    seeded noise of 0.5 deg, 0.05 gf and 0.004 W (examples/make_fit_data.py). The fit starts from the
    reference values of the model below.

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
    data: data/fit_synthetic_b.csv
    parameters:
      model.flap_spring.K1: {lower: 0.004, upper: 0.016, initial: null}
      model.aero.force_scale: {lower: 0.3, upper: 1.5, initial: null}
      model.alpha_star_deg: {lower: 15.0, upper: 45.0, initial: null}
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
  data: {file: data/fit_synthetic_b.csv, sha256: 4e93dcb8d957344c65a35703237b2e4a5cbc39aede5c8d096b0680d000225dcb,
    rows: 12, values: 36}
  solver: {method: 'Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the collocation equations,
      their parameter sensitivities by the implicit-function theorem', iterations: 12, orbit_solves: 1920,
    newton_iterations: 4445, marches: 0, solve_time_s: 21.019095049000043}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.19765471600021556
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, variational_ode: compiled}
  wall_time_s: 21.232516861000022
  date: '2026-12-21T17:50:11Z'
fit:
  parameters:
    model.flap_spring.K1:
      estimate: 0.008806308544285466
      initial: 0.008
      standard_error: 1.412834173722077e-05
      ci95: [0.00877861750331924, 0.008833999585251693]
      at_bound: false
      lower: 0.004
      upper: 0.016
      unit: N m/rad
      profile_ci95: [0.00878199051763604, 0.00883621252215671]
    model.aero.force_scale:
      estimate: 0.7992388918557407
      initial: 1.0
      standard_error: 0.005739735964283489
      ci95: [0.7879892160849757, 0.8104885676265057]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
      profile_ci95: [0.7899227235546331, 0.809635398446784]
    model.alpha_star_deg:
      estimate: 28.002163971563146
      initial: 25.0
      standard_error: 0.08089793283249684
      ci95: [27.84360693678771, 28.16072100633858]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
      profile_ci95: [27.87989162743638, 28.158147470480394]
  correlation:
  - [0.9999999999999999, -0.09243201698908697, 0.46898096231527897]
  - [-0.09243201698908704, 1.0, -0.6834786158189294]
  - [0.46898096231527897, -0.6834786158189294, 0.9999999999999999]
  chi2: 24.741571703213356
  dof: 33
  reduced_chi2: 0.7497445970670714
  initial_chi2: 3962.82746113357
  points:
  - frequency_hz: 7.0
    direction: up
    stroke_amplitude_deg: {measured: 56.062, sd: 0.5, fitted: 56.42500521772171, initial: 60.71859925031894,
      residual: 0.7260104354434276}
    mean_lift_gf: {measured: 1.1211, sd: 0.05, fitted: 1.1071443866024981, initial: 1.4401954379309485,
      residual: -0.27911226795003685}
    aero_power_W: {measured: 0.020119, sd: 0.004, fitted: 0.02766318788412391, initial: 0.03107459224006826,
      residual: 1.8860469710309766}
    stable: true
    verification: verified
  - frequency_hz: 7.5
    direction: up
    stroke_amplitude_deg: {measured: 65.149, sd: 0.5, fitted: 64.40244072099011, initial: 69.22170218027298,
      residual: -1.4931185580197734}
    mean_lift_gf: {measured: 1.6069, sd: 0.05, fitted: 1.5720350298654657, initial: 2.0550722535340165,
      residual: -0.6972994026906854}
    aero_power_W: {measured: 0.043272, sd: 0.004, fitted: 0.04436264994850264, initial: 0.051232118433964406,
      residual: 0.2726624871256609}
    stable: true
    verification: verified
  - frequency_hz: 8.0
    direction: up
    stroke_amplitude_deg: {measured: 72.261, sd: 0.5, fitted: 72.37298988241807, initial: 77.5367870707424,
      residual: 0.22397976483614457}
    mean_lift_gf: {measured: 2.2159, sd: 0.05, fitted: 2.1970196681284357, initial: 2.850476650805181,
      residual: -0.37760663743128475}
    aero_power_W: {measured: 0.070178, sd: 0.004, fitted: 0.0711290512579402, initial: 0.08227608731552474,
      residual: 0.23776281448504785}
    stable: true
    verification: verified
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 79.961, sd: 0.5, fitted: 80.04529610006225, initial: 84.58456646705936,
      residual: 0.16859220012449327}
    mean_lift_gf: {measured: 3.0088, sd: 0.05, fitted: 2.9687282759668503, initial: 3.7537291961537016,
      residual: -0.8014344806629925}
    aero_power_W: {measured: 0.11168, sd: 0.004, fitted: 0.10947078860467076, initial: 0.12333040805917243,
      residual: -0.5523028488323111}
    stable: true
    verification: verified
  - frequency_hz: 9.0
    direction: up
    stroke_amplitude_deg: {measured: 86.1, sd: 0.5, fitted: 86.1239417707172, initial: 89.4487688448784,
      residual: 0.04788354143440188}
    mean_lift_gf: {measured: 3.8054, sd: 0.05, fitted: 3.805973041983073, initial: 4.654834803561797,
      residual: 0.011460839661454614}
    aero_power_W: {measured: 0.15739, sd: 0.004, fitted: 0.1566170053305147, initial: 0.16941173617497676,
      residual: -0.1932486673713249}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 89.894, sd: 0.5, fitted: 90.2104787093523, initial: 91.96376747126367,
      residual: 0.6329574187045921}
    mean_lift_gf: {measured: 4.5862, sd: 0.05, fitted: 4.603675913364872, initial: 5.432195511270395,
      residual: 0.3495182672974373}
    aero_power_W: {measured: 0.20942, sd: 0.004, fitted: 0.2071714530258375, initial: 0.21376728215246243,
      residual: -0.5621367435406227}
    stable: true
    verification: verified
  - frequency_hz: 10.0
    direction: up
    stroke_amplitude_deg: {measured: 91.835, sd: 0.5, fitted: 91.93627730083446, initial: 91.87323943343837,
      residual: 0.20255460166893613}
    mean_lift_gf: {measured: 5.1806, sd: 0.05, fitted: 5.24882022585468, initial: 5.968957516185356, residual: 1.3644045170936003}
    aero_power_W: {measured: 0.25065, sd: 0.004, fitted: 0.2526496777393826, initial: 0.2473756168712472,
      residual: 0.4999194348456609}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 91.092, sd: 0.5, fitted: 90.81555376368497, initial: 88.8536828046771,
      residual: -0.5528924726300488}
    mean_lift_gf: {measured: 5.6233, sd: 0.05, fitted: 5.636515436814632, initial: 6.124619186520581,
      residual: 0.26430873629262663}
    aero_power_W: {measured: 0.28119, sd: 0.004, fitted: 0.2820444901126004, initial: 0.26018144219135203,
      residual: 0.21362252815010363}
    stable: true
    verification: verified
  - frequency_hz: 11.0
    direction: up
    stroke_amplitude_deg: {measured: 86.982, sd: 0.5, fitted: 86.73838906247396, initial: 82.35657721331883,
      residual: -0.4872218750520858}
    mean_lift_gf: {measured: 5.7236, sd: 0.05, fitted: 5.637264951927828, initial: 5.751006750120111,
      residual: -1.7267009614434414}
    aero_power_W: {measured: 0.28253, sd: 0.004, fitted: 0.28587830710568246, initial: 0.2425945867886885,
      residual: 0.8370767764206144}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 79.734, sd: 0.5, fitted: 79.16120687992974, initial: 71.93500330822653,
      residual: -1.145586240140517}
    mean_lift_gf: {measured: 5.0691, sd: 0.05, fitted: 5.138155440121151, initial: 4.799846612947419,
      residual: 1.3811088024230322}
    aero_power_W: {measured: 0.25623, sd: 0.004, fitted: 0.25621400060063676, initial: 0.19311237719552393,
      residual: -0.003999849840813363}
    stable: true
    verification: verified
  - frequency_hz: 12.0
    direction: up
    stroke_amplitude_deg: {measured: 67.618, sd: 0.5, fitted: 68.30705387602417, initial: 59.372967559610196,
      residual: 1.3781077520483507}
    mean_lift_gf: {measured: 4.2827, sd: 0.05, fitted: 4.223700955908517, initial: 3.6027445488104783,
      residual: -1.1799808818296675}
    aero_power_W: {measured: 0.20215, sd: 0.004, fitted: 0.19949820316325884, initial: 0.1342071496702902,
      residual: -0.6629492091852901}
    stable: true
    verification: verified
  - frequency_hz: 12.5
    direction: up
    stroke_amplitude_deg: {measured: 57.147, sd: 0.5, fitted: 56.67866622017982, initial: 48.4773733693765,
      residual: -0.9366675596403553}
    mean_lift_gf: {measured: 3.1677, sd: 0.05, fitted: 3.219090985529603, initial: 2.643638536100184,
      residual: 1.0278197105920572}
    aero_power_W: {measured: 0.14476, sd: 0.004, fitted: 0.1425405659586022, initial: 0.09223453415687873,
      residual: -0.5548585103494486}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 23.49564640873191
    scaled_by_reduced_chi2: false
    matrix:
    - [1.996100402436944e-10, -7.495585041609885e-09, 5.360234983873981e-07]
    - [-7.49558504160989e-09, 3.2944568939689314e-05, -0.0003173615220047879]
    - [5.360234983873981e-07, -0.0003173615220047879, 0.0065444755365711696]
    intervals: normal
  profiles:
    model.flap_spring.K1:
    - [0.008763923519073803, 36.1122921701578]
    - [0.00877451977537672, 30.918316991845856]
    - [0.008785116031679634, 27.606023099745475]
    - [0.00879571228798255, 25.958684546685323]
    - [0.008806308544285466, 24.741571703213356]
    - [0.00881690480058838, 25.08304096173971]
    - [0.008827501056891297, 26.782766698305558]
    - [0.008838097313194212, 28.972531144096603]
    - [0.008848693569497128, 32.804026940456104]
    model.aero.force_scale:
    - [0.7820196839628902, 34.17877262259458]
    - [0.7863244859361029, 32.676818155832585]
    - [0.7906292879093155, 27.779157983233024]
    - [0.7949340898825281, 25.37814771752545]
    - [0.7992388918557407, 24.741571703213356]
    - [0.8035436938289533, 26.09910781520844]
    - [0.807848495802166, 27.418356906773816]
    - [0.8121532977753786, 30.224155700729625]
    - [0.8164580997485912, 34.74667322923967]
    model.alpha_star_deg:
    - [27.82014362269003, 34.78903854308039]
    - [27.8808170723144, 28.486904831364477]
    - [27.941490521938775, 25.311775425639993]
    - [28.002163971563146, 24.741571703213356]
    - [28.062837421187517, 25.31201896459554]
    - [28.12351087081189, 27.029409649545144]
    - [28.184184320436263, 29.750910569328504]
    - [28.244857770060637, 34.44365848887114]
fitted_problem: fit_synthetic_b.fitted.yaml
orbits:
- direction: up
  frequency_hz: 7.0
  initial_state: [0.9470947296623745, -0.668122135036536, 12.821611976107844, 53.017286183855525]
  metrics:
    stroke_amplitude_deg: 56.42500521772171
    mean_lift_N: 0.010857377498875389
    mean_lift_gf: 1.1071443866024981
    mean_drag_N: 0.009010426982028799
    lift_to_drag: 1.2049792446606928
    lift_coefficient: 1.3203777986885077
    aero_power_W: 0.027663187884123905
    damping_power_W: 0.000610884905710255
    input_power_W: 0.028274465773772003
    rotation_amplitude_deg: 63.249263157000534
    alpha_midstroke_deg: 33.04600676158167
    flip_phase_deg: -7.075570796278639
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.250885498504867, 0.15697755003052338]
    - [-0.250885498504867, -0.15697755003052338]
    - [2.0180641922955814e-05, 0.00016150772869233672]
    - [2.0180641922955814e-05, -0.00016150772869233672]
    stable: true
    periodicity_residual: 0.0001522405142288674
  verification: {status: verified, energy_balance_error: 1.389889877983721e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 7.5
  initial_state: [1.039486204647821, -0.9279319145586994, 21.305360683851653, 38.242808383231484]
  metrics:
    stroke_amplitude_deg: 64.40244072099011
    mean_lift_N: 0.015416397325630169
    mean_lift_gf: 1.5720350298654657
    mean_drag_N: 0.011703841109251942
    lift_to_drag: 1.3172083576428113
    lift_coefficient: 1.2536268525895575
    aero_power_W: 0.044362649948502635
    damping_power_W: 0.0008825902440342875
    input_power_W: 0.045246053293876445
    rotation_amplitude_deg: 63.8217878466306
    alpha_midstroke_deg: 27.942630116164885
    flip_phase_deg: -10.289153802677811
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.09828749436620683, 0.3148857071476872]
    - [-0.09828749436620683, -0.3148857071476872]
    - [-7.477582241934439e-05, 2.3398767143363504e-05]
    - [-7.477582241934439e-05, -2.3398767143363504e-05]
    stable: true
    periodicity_residual: 0.00028458168871417304
  verification: {status: verified, energy_balance_error: 1.7970657777422204e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 8.0
  initial_state: [1.0913604323815753, -1.0396633984813677, 32.575390207133275, 13.661912236795857]
  metrics:
    stroke_amplitude_deg: 72.37298988241807
    mean_lift_N: 0.021545402928451727
    mean_lift_gf: 2.197019668128436
    mean_drag_N: 0.015337366141088738
    lift_to_drag: 1.4047655073403826
    lift_coefficient: 1.2193663005581759
    aero_power_W: 0.07112905125794018
    damping_power_W: 0.0011416906804549035
    input_power_W: 0.07227050013473559
    rotation_amplitude_deg: 64.32502050565007
    alpha_midstroke_deg: 27.816057814458357
    flip_phase_deg: -12.18859594719605
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.019452151470641346, 0.28227371380042643]
    - [0.019452151470641346, -0.28227371380042643]
    - [0.006655236116935636, 0.0]
    - [3.2314382678119453e-07, 0.0]
    stable: true
    periodicity_residual: 0.00039240403788649505
  verification: {status: verified, energy_balance_error: -3.3458141157077785e-06, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 8.5
  initial_state: [1.0796265387797421, -1.0706761109353782, 46.56214202695817, 0.9083877007682815]
  metrics:
    stroke_amplitude_deg: 80.04529610006225
    mean_lift_N: 0.029113279147510305
    mean_lift_gf: 2.9687282759668494
    mean_drag_N: 0.019718932925644608
    lift_to_drag: 1.4764125045350849
    lift_coefficient: 1.1931477135083515
    aero_power_W: 0.10947078860467076
    damping_power_W: 0.001433804837722398
    input_power_W: 0.11090635971497265
    rotation_amplitude_deg: 64.82698203942164
    alpha_midstroke_deg: 27.85142456626044
    flip_phase_deg: -13.696137651275915
    flip_duration: 0.139
    floquet_multipliers:
    - [0.09305592676344711, 0.23814317509362876]
    - [0.09305592676344711, -0.23814317509362876]
    - [0.01464384147174972, 0.0]
    - [4.905536344082847e-08, 0.0]
    stable: true
    periodicity_residual: 0.002985976045821677
  verification: {status: verified, energy_balance_error: 1.592580068474374e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 9.0
  initial_state: [0.979128705119963, -1.0848439963291692, 61.77694896918589, 10.039502047093967]
  metrics:
    stroke_amplitude_deg: 86.1239417707172
    mean_lift_N: 0.0373238455321633
    mean_lift_gf: 3.805973041983073
    mean_drag_N: 0.024464080132500024
    lift_to_drag: 1.5256590613672552
    lift_coefficient: 1.1785991902456516
    aero_power_W: 0.1566170053305147
    damping_power_W: 0.0017168391373938593
    input_power_W: 0.15834000269005968
    rotation_amplitude_deg: 65.27351638493182
    alpha_midstroke_deg: 27.779875217799276
    flip_phase_deg: -14.502863907212346
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.1259684051216461, 0.19279605847320697]
    - [0.1259684051216461, -0.19279605847320697]
    - [0.00729753316659604, 0.0]
    - [4.13252789539598e-08, 0.0]
    stable: true
    periodicity_residual: 0.008901447395046728
  verification: {status: verified, energy_balance_error: 3.8892396403302266e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.7876166195399658, -1.0825351901191111, 76.60099288791781, 15.477573433782677]
  metrics:
    stroke_amplitude_deg: 90.2104787093523
    mean_lift_N: 0.04514663839579961
    mean_lift_gf: 4.603675913364871
    mean_drag_N: 0.028962252278267084
    lift_to_drag: 1.5588096520268588
    lift_coefficient: 1.1662101155548361
    aero_power_W: 0.2071714530258375
    damping_power_W: 0.002013456597103513
    input_power_W: 0.20918681932296368
    rotation_amplitude_deg: 65.68714430542393
    alpha_midstroke_deg: 27.625492334214616
    flip_phase_deg: -15.433866787276239
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.16712995639311723, 0.14574481299325318]
    - [0.16712995639311723, -0.14574481299325318]
    - [0.020793603471319443, 0.0]
    - [8.36708269137264e-09, 0.0]
    stable: true
    periodicity_residual: 0.003593145982051888
  verification: {status: verified, energy_balance_error: 9.12916037847428e-06, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 10.0
  initial_state: [0.5185613196956623, -1.082041448059767, 89.66792656418329, -23.279493597505983]
  metrics:
    stroke_amplitude_deg: 91.93627730083446
    mean_lift_N: 0.0514733428678778
    mean_lift_gf: 5.24882022585468
    mean_drag_N: 0.03261910465076374
    lift_to_drag: 1.5780121318159055
    lift_coefficient: 1.1553700796091158
    aero_power_W: 0.2526496777393826
    damping_power_W: 0.0023081962589700015
    input_power_W: 0.25496729542893737
    rotation_amplitude_deg: 66.04608352503509
    alpha_midstroke_deg: 27.581754845707927
    flip_phase_deg: -16.453169922732965
    flip_duration: 0.1285
    floquet_multipliers:
    - [0.20524725833082114, 0.09411984751626604]
    - [0.20524725833082114, -0.09411984751626604]
    - [-0.0005629090400730431, 0.0]
    - [-2.6487866811565257e-07, 0.0]
    stable: true
    periodicity_residual: 0.008444940032298669
  verification: {status: verified, energy_balance_error: 3.695152575897753e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.19756493214468096, -1.0993149614059803, 97.35389687475136, 9.481419094757486]
  metrics:
    stroke_amplitude_deg: 90.81555376368497
    mean_lift_N: 0.0552753341084382
    mean_lift_gf: 5.636515436814631
    mean_drag_N: 0.03504424319800492
    lift_to_drag: 1.5773014071419593
    lift_coefficient: 1.153306868310414
    aero_power_W: 0.28204449011260035
    damping_power_W: 0.0025276589900567656
    input_power_W: 0.284581632546405
    rotation_amplitude_deg: 66.25485970144476
    alpha_midstroke_deg: 27.64556646785879
    flip_phase_deg: -16.746692213984588
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.281575461966106, 0.0]
    - [0.178358815662084, 0.0]
    - [0.030159101319639253, 0.0]
    - [7.238297069301107e-09, 0.0]
    stable: true
    periodicity_residual: 0.001711381685561212
  verification: {status: verified, energy_balance_error: 3.33241596199609e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 11.0
  initial_state: [-0.14368144832697521, -1.0432393763710586, 98.23009848216503, 4.5496149690758]
  metrics:
    stroke_amplitude_deg: 86.73838906247396
    mean_lift_N: 0.05528268434082303
    mean_lift_gf: 5.637264951927827
    mean_drag_N: 0.03544808779682614
    lift_to_drag: 1.5595392523760558
    lift_coefficient: 1.1521091335304838
    aero_power_W: 0.28587830710568246
    damping_power_W: 0.0027046270951211655
    input_power_W: 0.28859579247817474
    rotation_amplitude_deg: 66.3612581640693
    alpha_midstroke_deg: 27.710867650829933
    flip_phase_deg: -17.268853761276933
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.3696226061027994, 0.0]
    - [0.15332948486990655, 0.0]
    - [0.030101859620865225, 0.0]
    - [1.7949786328363313e-08, 0.0]
    stable: true
    periodicity_residual: 0.002404908666169322
  verification: {status: verified, energy_balance_error: 4.455462521022587e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [-0.4466661450481338, -1.0297938846026593, 89.12367570416913, 85.034625249832]
  metrics:
    stroke_amplitude_deg: 79.16120687992974
    mean_lift_N: 0.05038809204686409
    mean_lift_gf: 5.138155440121151
    mean_drag_N: 0.03323764050406675
    lift_to_drag: 1.5159948565151282
    lift_coefficient: 1.153506353470594
    aero_power_W: 0.2562140006006367
    damping_power_W: 0.0027993279442621003
    input_power_W: 0.2590302226318442
    rotation_amplitude_deg: 66.31127690388317
    alpha_midstroke_deg: 27.46327317954721
    flip_phase_deg: -18.15529261527483
    flip_duration: 0.148375
    floquet_multipliers:
    - [0.39446673761049655, 0.0]
    - [0.1822530749611379, 0.0]
    - [0.07006493777068566, 0.0]
    - [3.701007029698462e-08, 0.0]
    stable: true
    periodicity_residual: 0.002200474036706827
  verification: {status: verified, energy_balance_error: 6.522052436107797e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 12.0
  initial_state: [-0.634451264531838, -0.7902761582512975, 72.95470253865926, -28.938334195130427]
  metrics:
    stroke_amplitude_deg: 68.30705387602417
    mean_lift_N: 0.04142035697926025
    mean_lift_gf: 4.223700955908516
    mean_drag_N: 0.028951278022550767
    lift_to_drag: 1.4306918315314803
    lift_coefficient: 1.1695877417331857
    aero_power_W: 0.19949820316325878
    damping_power_W: 0.0027301548432110906
    input_power_W: 0.20223497421318795
    rotation_amplitude_deg: 66.02712262498241
    alpha_midstroke_deg: 27.788664323819663
    flip_phase_deg: -18.28679251352686
    flip_duration: 0.16975
    floquet_multipliers:
    - [0.2974274505217438, 0.06544482649409372]
    - [0.2974274505217438, -0.06544482649409372]
    - [0.033176827068828615, 0.0]
    - [6.443251105316243e-07, 0.0]
    stable: true
    periodicity_residual: 0.0001637905616484847
  verification: {status: verified, energy_balance_error: 3.2715442735961697e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 12.5
  initial_state: [-0.6664092318606836, -1.0760519398274155, 53.88577141822908, 208.27977785038965]
  metrics:
    stroke_amplitude_deg: 56.67866622017982
    mean_lift_N: 0.03156849861324388
    mean_lift_gf: 3.219090985529603
    mean_drag_N: 0.024004882968560466
    lift_to_drag: 1.3150865452912055
    lift_coefficient: 1.1931834727351749
    aero_power_W: 0.14254056595860218
    damping_power_W: 0.0025760022280767974
    input_power_W: 0.1451293335220556
    rotation_amplitude_deg: 65.65922766325876
    alpha_midstroke_deg: 27.53152414304181
    flip_phase_deg: -19.063510852559357
    flip_duration: 0.21375000000000002
    floquet_multipliers:
    - [0.25129264355848135, 0.25684964636676955]
    - [0.25129264355848135, -0.25684964636676955]
    - [0.07933818202515171, 0.0]
    - [2.545723687646814e-06, 0.0]
    stable: true
    periodicity_residual: 0.0005231352217340157
  verification: {status: verified, energy_balance_error: 8.795834079040413e-05, intervals: 600}
  startup: null
