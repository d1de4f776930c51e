format: thorax-ocp-result/1
name: sweep_case_b_four_bar
status: {success: true, message: '296 points on 3 pieces (259 unverified, 37 verified), 14 folds, 0 jumps,
    0 hysteresis bands, 12 micro-folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_b_four_bar
  description: 'Frequency response 5-15 Hz of delaware_case_b_four_bar (study sweep): case B driven by
    the crank-rocker of drive_case_b instead of the pure cosine. Case B of the paper (Section VI.B): case
    A plus the pterostigma, a 0.05 g point mass at the tip of the leading edge (docs/model.md §8), driven
    at 10 Hz.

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
    excitation:
      kind: four_bar
      frequency_hz: 5.0
      links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.02938, rocker_m: 0.004029}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 5.0, stop: 15.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.5, scale: null, max_points: 1500, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: special, samples: 0, min_jump_deg: 5.0, startup: false}
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 600, degree: 3, scheme: radau}
  start_orbit:
    method: newton
    status: Newton_Converged
    iterations: 2
    solve_time_s: 0.030764646995521616
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.0905796789957094
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 0.9485249089993886
    jacobian_evaluations: 1061
    rejected_steps: 36
    event_mesh_renewals: 53
    folds_stepped_over: 0
    points: 296
    pieces: 3
    continuation_time_s: 0.9485692929956713
    start_time_s: 0.1832202520017745
    start: harmonic balance + CVODES cycles
    verification_time_s: 1.5714410900036455
    walk_time_s: 8.055031878997397
    total_time_s: 10.758262513998488
    retraced_folds: []
    first_piece: 'dense: 4 folds within 0.156 at 11.7201 (contacts change faster than continuation follows)'
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.17598396300309105
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, interval_newton_events: compiled, model_outputs: compiled,
    model_rhs: compiled, orbit_interval_jacobian: compiled, variational_ode: compiled}
  wall_time_s: 10.947231716003444
  date: '2026-12-24T07:53:22Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 296
  special_points:
  - kind: fold
    parameter: 11.566105810206173
    frequency_hz: 11.5661058102
    between_points: [185, 186]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30797060208025
    mean_lift_gf: 4.519054248783748
    aero_power_W: 0.1784760730099798
    collocation_multipliers:
    - [0.9999955896562871, 0.0]
    - [0.18411417596998653, 0.16484740762805192]
    - [0.18411417596998653, -0.16484740762805192]
    - [-1.62620866291405e-11, 0.0]
    floquet_multipliers:
    - [1.0092747091432694, 0.0]
    - [0.18554106262382525, 0.16448507497741383]
    - [0.18554106262382525, -0.16448507497741383]
    - [9.456317228032917e-10, 0.0]
    periodicity_residual: 0.0013786501901248633
  - kind: fold
    parameter: 11.565286251402416
    frequency_hz: 11.5652862514
    between_points: [186, 187]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.3226428921402
    mean_lift_gf: 4.508392518922092
    aero_power_W: 0.1784485835422631
    collocation_multipliers:
    - [1.0000066793710738, 0.0]
    - [0.20836342866445504, 0.1306722554082736]
    - [0.20836342866445504, -0.1306722554082736]
    - [8.442068626107461e-10, 0.0]
    floquet_multipliers:
    - [0.9752530863499784, 0.0]
    - [0.21014177753916174, 0.13008155843153998]
    - [0.21014177753916174, -0.13008155843153998]
    - [1.0311578633898953e-09, 0.0]
    periodicity_residual: 0.001947792716386046
  - kind: fold
    parameter: 11.722983971650072
    frequency_hz: 11.7229839717
    between_points: [192, 193]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.36330794621915
    mean_lift_gf: 4.142804155008359
    aero_power_W: 0.15966780457358792
    collocation_multipliers:
    - [1.0003019366913493, 0.0]
    - [0.15914913856393156, 0.1904398679926107]
    - [0.15914913856393156, -0.1904398679926107]
    - [5.237928148930837e-09, 0.0]
    floquet_multipliers:
    - [0.9856976285999288, 0.0]
    - [0.16119382318450448, 0.19201546544772696]
    - [0.16119382318450448, -0.19201546544772696]
    - [2.7210816347569067e-09, 0.0]
    periodicity_residual: 0.0005602279326978407
  - kind: fold
    parameter: 11.72012706489907
    frequency_hz: 11.7201270649
    between_points: [194, 195]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.42229096368365
    mean_lift_gf: 4.127081059412463
    aero_power_W: 0.15975203834728727
    collocation_multipliers:
    - [1.000015541402273, 0.0]
    - [0.21749254955226846, 0.14442356213995003]
    - [0.21749254955226846, -0.14442356213995003]
    - [1.920214625804371e-09, 0.0]
    floquet_multipliers:
    - [1.0024667375257574, 0.0]
    - [0.21702349125674752, 0.14394965716975028]
    - [0.21702349125674752, -0.14394965716975028]
    - [2.670159359208441e-09, 0.0]
    periodicity_residual: 0.000374754253337061
  - kind: fold
    parameter: 11.895293810478789
    frequency_hz: 11.8952938105
    between_points: [199, 200]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 61.03230067552
    mean_lift_gf: 3.7455358493555235
    aero_power_W: 0.14011889852362114
    collocation_multipliers:
    - [1.0000014255898833, 0.0]
    - [0.11175713552494305, 0.1511868005484828]
    - [0.11175713552494305, -0.1511868005484828]
    - [3.401560950992132e-08, 0.0]
    floquet_multipliers:
    - [0.5796713898575888, 0.0]
    - [0.10134902143698868, 0.160159895913326]
    - [0.10134902143698868, -0.160159895913326]
    - [2.4706643593143212e-08, 0.0]
    periodicity_residual: 0.015956734558123745
  - kind: fold
    parameter: 11.896084328650844
    frequency_hz: 11.8960843287
    between_points: [201, 202]
    located: true
    confirmed_by_cvodes: true
    stepped_over: true
    stroke_amplitude_deg: 61.00731061174712
    mean_lift_gf: 3.7395940246698105
    aero_power_W: 0.13995962015119712
    collocation_multipliers:
    - [1.0000045966148292, 0.0]
    - [0.139096963798486, 0.2202684257499594]
    - [0.139096963798486, -0.2202684257499594]
    - [7.39469967266475e-09, 0.0]
    floquet_multipliers:
    - [0.7078825425333275, 0.0]
    - [0.1121032381630885, 0.18715213638959163]
    - [0.1121032381630885, -0.18715213638959163]
    - [1.5562061638249083e-08, 0.0]
    periodicity_residual: 0.006691060244734096
  - kind: fold
    parameter: 12.10541408754995
    frequency_hz: 12.1054140875
    between_points: [207, 208]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.95704196968785
    mean_lift_gf: 3.2757319639448625
    aero_power_W: 0.1186498342511919
    collocation_multipliers:
    - [1.0000947674067564, 0.0]
    - [0.10790967306539828, 0.2463114381253291]
    - [0.10790967306539828, -0.2463114381253291]
    - [2.6137358529676565e-08, 0.0]
    floquet_multipliers:
    - [1.0710741241568202, 0.0]
    - [0.11256680877054726, 0.2533899977382928]
    - [0.11256680877054726, -0.2533899977382928]
    - [2.4976674222696246e-08, 0.0]
    periodicity_residual: 0.004010964515963953
  - kind: fold
    parameter: 12.094657034337867
    frequency_hz: 12.0946570343
    between_points: [211, 212]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.172498705342356
    mean_lift_gf: 3.2553185146879504
    aero_power_W: 0.1191198369447885
    collocation_multipliers:
    - [1.0000000271080631, 0.0]
    - [0.23828971634304957, 0.19927291325398955]
    - [0.23828971634304957, -0.19927291325398955]
    - [2.1846463355088223e-08, 0.0]
    floquet_multipliers:
    - [1.2835262448424654, 0.0]
    - [0.22339651010817504, 0.21545624050003398]
    - [0.22339651010817504, -0.21545624050003398]
    - [1.86610934637778e-08, 0.0]
    periodicity_residual: 0.0029744466505848837
  - kind: fold
    parameter: 12.38544963806793
    frequency_hz: 12.3854496381
    between_points: [225, 226]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.92124335379712
    mean_lift_gf: 2.760992361207839
    aero_power_W: 0.0960407967104788
    collocation_multipliers:
    - [0.9999724423360643, 0.0]
    - [0.06655567109940522, 0.27847805937375264]
    - [0.06655567109940522, -0.27847805937375264]
    - [1.330638222921691e-07, 0.0]
    floquet_multipliers:
    - [0.9916227247231912, 0.0]
    - [0.06573860331925295, 0.27511912968620666]
    - [0.06573860331925295, -0.27511912968620666]
    - [1.2640279628954214e-07, 0.0]
    periodicity_residual: 0.0017391973289679777
  - kind: fold
    parameter: 12.369746187642388
    frequency_hz: 12.3697461876
    between_points: [229, 230]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.21571362613461
    mean_lift_gf: 2.7339253984274685
    aero_power_W: 0.09646906386220087
    collocation_multipliers:
    - [1.0000001536967158, 0.0]
    - [0.24153506469489022, 0.258703887822928]
    - [0.24153506469489022, -0.258703887822928]
    - [8.175108403101263e-08, 0.0]
    floquet_multipliers:
    - [0.7968507079385541, 0.0]
    - [0.26729981221630283, 0.2420864703998118]
    - [0.26729981221630283, -0.2420864703998118]
    - [1.1547461705927594e-07, 0.0]
    periodicity_residual: 0.0013874748414211518
  - kind: fold
    parameter: 12.838754921920108
    frequency_hz: 12.8387549219
    between_points: [244, 245]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.09114109005509
    mean_lift_gf: 2.150980216110039
    aero_power_W: 0.07112586552226788
    collocation_multipliers:
    - [0.9998050216156947, 0.0]
    - [-0.0043218823627839235, 0.31299967690610014]
    - [-0.0043218823627839235, -0.31299967690610014]
    - [8.829823999302041e-07, 0.0]
    floquet_multipliers:
    - [1.0360945780342123, 0.0]
    - [-0.004344948184398293, 0.31515673921302106]
    - [-0.004344948184398293, -0.31515673921302106]
    - [7.71939067621207e-07, 0.0]
    periodicity_residual: 0.001964177618389991
  - kind: fold
    parameter: 12.809463484890724
    frequency_hz: 12.8094634849
    between_points: [250, 251]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.53443304153744
    mean_lift_gf: 2.117151165630399
    aero_power_W: 0.0715580781891526
    collocation_multipliers:
    - [0.9999611149273895, 0.0]
    - [0.20741430995661447, 0.3666906410361289]
    - [0.20741430995661447, -0.3666906410361289]
    - [5.434091619048717e-07, 0.0]
    floquet_multipliers:
    - [1.2102497179093612, 0.0]
    - [0.18691914263184478, 0.3675175303568081]
    - [0.18691914263184478, -0.3675175303568081]
    - [4.870566787239252e-07, 0.0]
    periodicity_residual: 0.0013684607157052066
  - kind: fold
    parameter: 13.853363398144667
    frequency_hz: 13.8533633981
    between_points: [266, 267]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.726764573134798
    mean_lift_gf: 1.3779028045599613
    aero_power_W: 0.04289982883829919
    collocation_multipliers:
    - [1.0000000134536438, 0.0]
    - [-0.1620521582459903, 0.33892488669359866]
    - [-0.1620521582459903, -0.33892488669359866]
    - [1.2019620630267705e-05, 0.0]
    floquet_multipliers:
    - [1.006014852600939, 0.0]
    - [-0.16190297011857735, 0.3389227750800549]
    - [-0.16190297011857735, -0.3389227750800549]
    - [1.2167801007659589e-05, 0.0]
    periodicity_residual: 0.00033627545781279633
  - kind: fold
    parameter: 13.786364764535515
    frequency_hz: 13.7863647645
    between_points: [271, 272]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.39358841996337
    mean_lift_gf: 1.3268514710625194
    aero_power_W: 0.042840441370848324
    collocation_multipliers:
    - [1.0001381455120584, 0.0]
    - [-0.0018589407957524534, 0.5466977494825058]
    - [-0.0018589407957524534, -0.5466977494825058]
    - [8.612068152712042e-06, 0.0]
    floquet_multipliers:
    - [0.8021964997754516, 0.0]
    - [0.009400051722181807, 0.5627376490618193]
    - [0.009400051722181807, -0.5627376490618193]
    - [1.0056393837005922e-05, 0.0]
    periodicity_residual: 0.001035303918145794
  peaks:
    stroke_amplitude: {value_deg: 91.41019946683994, parameter: 9.72881141201347, frequency_hz: 9.728811412007701,
      stable: true}
    mean_lift: {value_gf: 6.011126896228542, parameter: 10.422589755578606, frequency_hz: 10.422589755617567,
      stable: true}
  jumps: []
  hysteresis_band: []
  micro_folds:
  - {from: 11.547350031128433, to: 11.576804119999787, reason: micro_fold, sweep: increasing, span_deg: 0.7381682912044241}
  - {from: 11.72246638742585, to: 11.772983971650072, reason: micro_fold, sweep: increasing, span_deg: 1.303578006997725}
  - {from: 11.896092772967691, to: 11.927292772967691, reason: micro_fold, sweep: increasing, span_deg: 1.268121832424056}
  - {from: 12.094658216226515, to: 12.107373699213131, reason: micro_fold, sweep: increasing, span_deg: 0.2968584636346277}
  - {from: 12.369751941881427, to: 12.394598376086648, reason: micro_fold, sweep: increasing, span_deg: 0.4873531111218687}
  - {from: 12.809466938008294, to: 12.839523285289719, reason: micro_fold, sweep: increasing, span_deg: 0.4384120691902866}
  - {from: 13.749875183081809, to: 13.873454384501729, reason: micro_fold, sweep: increasing, span_deg: 0.9678512590046456}
  - {from: 13.749875183081809, to: 13.853363323566033, reason: micro_fold, sweep: decreasing, span_deg: 0.9148237420512499}
  - {from: 12.79978651983863, to: 12.837446445200408, reason: micro_fold, sweep: decreasing, span_deg: 0.6077699276425202}
  - {from: 12.345007664591195, to: 12.385218149509443, reason: micro_fold, sweep: decreasing, span_deg: 0.846531044753632}
  - {from: 12.050136170497733, to: 12.105328684842057, reason: micro_fold, sweep: decreasing, span_deg: 1.3079224901234225}
  - {from: 11.896092772967691, to: 11.927292772967691, reason: micro_fold, sweep: decreasing, span_deg: 1.2799360460007168}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: stopped
    message: 'dense: 4 folds within 0.156 at 11.7201 (contacts change faster than continuation follows)'
    points: [0, 195]
    from: 5.0
    to: 11.733313073704732
  - method: continuation
    status: complete
    message: branch traced from 11.773 to 15
    points: [196, 288]
    from: 11.772983971650072
    to: 15.0
  - method: orbit_by_orbit
    status: complete
    message: 6 orbits solved one by one, 0.1-0.3 apart
    points: [289, 295]
    from: 11.172983971650075
    to: 11.772983971650072
  walks:
    increasing:
    - from: 5.0
      to: 11.547350031128433
      piece: 0
      method: continuation
      points: [0, 185]
    - from: 11.576804119999787
      to: 11.72246638742585
      piece: 0
      method: continuation
      points: [187, 192]
    - from: 11.772983971650072
      to: 11.896092772967691
      piece: 1
      method: continuation
      points: [196, 201]
    - from: 11.927292772967691
      to: 12.105328684842057
      piece: 1
      method: continuation
      points: [202, 207]
    - from: 12.102849806637753
      to: 12.385218149509443
      piece: 1
      method: continuation
      points: [215, 225]
    - from: 12.384956010672886
      to: 12.837446445200408
      piece: 1
      method: continuation
      points: [235, 244]
    - from: 12.827915329478115
      to: 13.749875183081809
      piece: 1
      method: continuation
      points: [257, 266]
    - from: 13.840554977906221
      to: 15.0
      piece: 1
      method: continuation
      points: [281, 288]
    decreasing:
    - from: 13.786394728878118
      to: 15.0
      piece: 1
      method: continuation
      points: [272, 288]
    - from: 12.80976599657715
      to: 13.749875183081809
      piece: 1
      method: continuation
      points: [251, 266]
    - from: 12.369751941881427
      to: 12.82436908762733
      piece: 1
      method: continuation
      points: [229, 243]
    - from: 12.097855306020646
      to: 12.374527548667858
      piece: 1
      method: continuation
      points: [213, 224]
    - from: 11.927292772967691
      to: 12.050136170497733
      piece: 1
      method: continuation
      points: [202, 206]
    - from: 11.772983971650072
      to: 11.896092772967691
      piece: 1
      method: continuation
      points: [196, 201]
    - from: 11.172983971650075
      to: 11.772983971650072
      piece: 2
      method: orbit_by_orbit
      points: [289, 295]
    - from: 5.0
      to: 11.172983971650075
      piece: 0
      method: continuation
      points: [0, 169]
orbits:
- parameter: 5.0
  piece: 0
  frequency_hz: 5.0
  initial_state: [0.681871811204278, -0.10125882482495036, 3.4160503809151757, 40.614151134929386]
  metrics:
    stroke_amplitude_deg: 39.104470868359606
    mean_lift_N: 0.003714655563988076
    mean_lift_gf: 0.3787894504227311
    mean_drag_N: 0.004737748774051735
    lift_to_drag: 0.7840549892246171
    lift_coefficient: 1.8434793861750411
    aero_power_W: 0.007849947479938345
    damping_power_W: 9.788791396900484e-05
    input_power_W: 0.007947835393921023
    rotation_amplitude_deg: 48.166090940551754
    alpha_midstroke_deg: 42.82002559417135
    flip_phase_deg: 5.785668253676885
    flip_duration: 0.316875
    floquet_multipliers:
    - [0.2513250771967518, 0.0]
    - [0.15231458382270274, 0.0]
    - [0.00011578805445554788, 0.00010984364983479958]
    - [0.00011578805445554788, -0.00010984364983479958]
    stable: true
    periodicity_residual: 3.0894679442475996e-08
  verification: {status: verified, energy_balance_error: 1.7202823855620105e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0014488548516671006, crank_torque_rms_N_m: 0.0007934545581290465, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.01589567078785798, input_power_peak_W: 0.04551711758115293}
  stable: true
  collocation_multipliers:
  - [0.2512703583824738, 0.0]
  - [0.152318284090621, 0.0]
  - [0.00011579547777860478, 0.0001098013587390412]
  - [0.00011579547777860478, -0.0001098013587390412]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043566182049409
  piece: 0
  frequency_hz: 5.04356618205
  initial_state: [0.6863955509841391, -0.1185532944089103, 3.5605271471191116, 41.30327563069251]
  metrics:
    stroke_amplitude_deg: 39.34371111026991
    mean_lift_N: 0.003834265888845478
    mean_lift_gf: 0.3909863091723961
    mean_drag_N: 0.004800628099453719
    lift_to_drag: 0.7987008802622709
    lift_coefficient: 1.847433029730229
    aero_power_W: 0.00805305104596901
    damping_power_W: 0.00010276635653011209
    input_power_W: 0.008155817402513303
    rotation_amplitude_deg: 48.602140297288514
    alpha_midstroke_deg: 42.398562679354356
    flip_phase_deg: 5.267016981387027
    flip_duration: 0.31225
    floquet_multipliers:
    - [0.26432810666976214, 0.0]
    - [0.16251441122947008, 0.0]
    - [0.00011130843545835737, 0.00010227578955506688]
    - [0.00011130843545835737, -0.00010227578955506688]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7387503956220742e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.001469126677487904, crank_torque_rms_N_m: 0.0008071664658003983, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.01631163480503912, input_power_peak_W: 0.046556126274049675}
  stable: true
  collocation_multipliers:
  - [0.26432810666976214, 0.0]
  - [0.16251441122947008, 0.0]
  - [0.00011130843545835737, 0.00010227578955506688]
  - [0.00011130843545835737, -0.00010227578955506688]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.113352905142779
  piece: 0
  frequency_hz: 5.11335290514
  initial_state: [0.6935118181866095, -0.14667938175214304, 3.8172575104649784, 42.26515064157807]
  metrics:
    stroke_amplitude_deg: 39.73390260285596
    mean_lift_N: 0.004030150961231587
    mean_lift_gf: 0.4109610275916431
    mean_drag_N: 0.004898908547983974
    lift_to_drag: 0.8226630323381108
    lift_coefficient: 1.8522512870300494
    aero_power_W: 0.008382705752034939
    damping_power_W: 0.00011091012930525954
    input_power_W: 0.008493615881355353
    rotation_amplitude_deg: 49.278233156466456
    alpha_midstroke_deg: 41.75500104382535
    flip_phase_deg: 4.472563531609394
    flip_duration: 0.30675
    floquet_multipliers:
    - [0.2332621807068488, 0.0]
    - [0.21988312755503342, 0.0]
    - [0.00010417538907593316, 9.231790057206883e-05]
    - [0.00010417538907593316, -9.231790057206883e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7842499864845881e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0015005364952549243, crank_torque_rms_N_m: 0.0008294834185391938, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.0169872317627123, input_power_peak_W: 0.04820945236272139}
  stable: true
  collocation_multipliers:
  - [0.2332621807068488, 0.0]
  - [0.21988312755503342, 0.0]
  - [0.00010417538907593316, 9.231790057206883e-05]
  - [0.00010417538907593316, -9.231790057206883e-05]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.2252907927045875
  piece: 0
  frequency_hz: 5.2252907927
  initial_state: [0.7043866806585348, -0.1914989060957984, 4.277468682033418, 43.46021702417627]
  metrics:
    stroke_amplitude_deg: 40.380751283067106
    mean_lift_N: 0.004355203857129399
    mean_lift_gf: 0.4441071983938857
    mean_drag_N: 0.005050429950434279
    lift_to_drag: 0.8623431865944208
    lift_coefficient: 1.8558861942350389
    aero_power_W: 0.008922272581898956
    damping_power_W: 0.00012486635613526774
    input_power_W: 0.00904713893805162
    rotation_amplitude_deg: 50.3012349909006
    alpha_midstroke_deg: 40.776500099044995
    flip_phase_deg: 3.2697560158563395
    flip_duration: 0.25275000000000003
    floquet_multipliers:
    - [0.23085599920241098, 0.1166536870952936]
    - [0.23085599920241098, -0.1166536870952936]
    - [9.315733550282766e-05, 8.041984909336962e-05]
    - [9.315733550282766e-05, -8.041984909336962e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.922865400041162e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0015480855820817945, crank_torque_rms_N_m: 0.0008662135745803118, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.018094277876101496, input_power_peak_W: 0.050825925863282516}
  stable: true
  collocation_multipliers:
  - [0.23085599920241098, 0.1166536870952936]
  - [0.23085599920241098, -0.1166536870952936]
  - [9.315733550282766e-05, 8.041984909336962e-05]
  - [9.315733550282766e-05, -8.041984909336962e-05]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.405596665931455
  piece: 0
  frequency_hz: 5.40559666593
  initial_state: [0.7207348426865688, -0.2576660756951757, 5.037287764565557, 44.81062473823556]
  metrics:
    stroke_amplitude_deg: 41.49142500110338
    mean_lift_N: 0.004906859051647693
    mean_lift_gf: 0.5003603729762653
    mean_drag_N: 0.005278683168678893
    lift_to_drag: 0.9295611982856972
    lift_coefficient: 1.8505983764021623
    aero_power_W: 0.009818905656918675
    damping_power_W: 0.00014984815851595593
    input_power_W: 0.009968753815475438
    rotation_amplitude_deg: 52.06583109005768
    alpha_midstroke_deg: 39.275432578919144
    flip_phase_deg: 1.4702343175042085
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [0.1878411221258126, 0.251088662764294]
    - [0.1878411221258126, -0.251088662764294]
    - [7.63131265102561e-05, 6.862665317589211e-05]
    - [7.63131265102561e-05, -6.862665317589211e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.09344825914071e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0016246659529188915, crank_torque_rms_N_m: 0.0009280742973471898, negative_torque_fraction: 0.3013888888888889,
    input_power_mean_W: 0.0199375076309541, input_power_peak_W: 0.05518074831818131}
  stable: true
  collocation_multipliers:
  - [0.1878411221258126, 0.251088662764294]
  - [0.1878411221258126, -0.251088662764294]
  - [7.63131265102561e-05, 6.862665317589211e-05]
  - [7.63131265102561e-05, -6.862665317589211e-05]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.6973709662653205
  piece: 0
  frequency_hz: 5.69737096627
  initial_state: [0.7494428851926009, -0.3471679223495126, 6.093087452329489, 46.89698712428251]
  metrics:
    stroke_amplitude_deg: 43.51325780171916
    mean_lift_N: 0.005873586290689334
    mean_lift_gf: 0.5989391168940804
    mean_drag_N: 0.005602293804049374
    lift_to_drag: 1.0484252515360526
    lift_coefficient: 1.8131082286433735
    aero_power_W: 0.011337713446361721
    damping_power_W: 0.00019759835939714678
    input_power_W: 0.011535311805786335
    rotation_amplitude_deg: 56.9800253508663
    alpha_midstroke_deg: 36.8091395524495
    flip_phase_deg: -1.1044931947069805
    flip_duration: 0.2465
    floquet_multipliers:
    - [-0.0064833880579247966, 0.4077631278999835]
    - [-0.0064833880579247966, -0.4077631278999835]
    - [4.9966228886829224e-05, 6.0474287147901374e-05]
    - [4.9966228886829224e-05, -6.0474287147901374e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.381103495456033e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0017810639621344624, crank_torque_rms_N_m: 0.001037155058928494, negative_torque_fraction: 0.3055555555555556,
    input_power_mean_W: 0.023070623611583557, input_power_peak_W: 0.06375788216062912}
  stable: true
  collocation_multipliers:
  - [-0.0064833880579247966, 0.4077631278999835]
  - [-0.0064833880579247966, -0.4077631278999835]
  - [4.9966228886829224e-05, 6.0474287147901374e-05]
  - [4.9966228886829224e-05, -6.0474287147901374e-05]
  arclength: 0.7904800000000003
  newton_iterations: 3
- parameter: 6.079864905721048
  piece: 0
  frequency_hz: 6.07986490572
  initial_state: [0.7993592876032715, -0.45322131344281036, 7.351025977110903, 50.087444216649395]
  metrics:
    stroke_amplitude_deg: 46.72222220040065
    mean_lift_N: 0.007280057390250531
    mean_lift_gf: 0.742359255224825
    mean_drag_N: 0.005934130130013111
    lift_to_drag: 1.2268112142384795
    lift_coefficient: 1.7116404226839799
    aero_power_W: 0.013446321288588841
    damping_power_W: 0.00027684838461807546
    input_power_W: 0.01372316967325084
    rotation_amplitude_deg: 63.1414709150172
    alpha_midstroke_deg: 32.33939880498152
    flip_phase_deg: -3.9954545311990115
    flip_duration: 0.256125
    floquet_multipliers:
    - [-0.37262307847413373, 0.37570164664279954]
    - [-0.37262307847413373, -0.37570164664279954]
    - [9.282300020338377e-06, 5.557355412628884e-05]
    - [9.282300020338377e-06, -5.557355412628884e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2007467720624173e-12, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0020557535671727302, crank_torque_rms_N_m: 0.0012035086649966212, negative_torque_fraction: 0.3194444444444444,
    input_power_mean_W: 0.02744633934648324, input_power_peak_W: 0.07853167312965888}
  stable: true
  collocation_multipliers:
  - [-0.37262307847413373, 0.37570164664279954]
  - [-0.37262307847413373, -0.37570164664279954]
  - [9.282300020338377e-06, 5.557355412628884e-05]
  - [9.282300020338377e-06, -5.557355412628884e-05]
  arclength: 1.2164640000000004
  newton_iterations: 3
- parameter: 6.192119511930723
  piece: 0
  frequency_hz: 6.19211951193
  initial_state: [0.8178195796512645, -0.4842710615882703, 7.732738894716223, 51.102858546890886]
  metrics:
    stroke_amplitude_deg: 47.8400091862142
    mean_lift_N: 0.007733115613827754
    mean_lift_gf: 0.7885583368252924
    mean_drag_N: 0.0060269451776524844
    lift_to_drag: 1.2830904190901946
    lift_coefficient: 1.6718830919804482
    aero_power_W: 0.014130596183485387
    damping_power_W: 0.00030505539034847765
    input_power_W: 0.014435651575095704
    rotation_amplitude_deg: 64.9058910258737
    alpha_midstroke_deg: 31.139395584802912
    flip_phase_deg: -4.774044514069231
    flip_duration: 0.257875
    floquet_multipliers:
    - [-0.4589308921463358, 0.0]
    - [-0.29009012242390164, 0.0]
    - [-0.0007228732606254089, 0.0]
    - [-8.342540789732127e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.741134357566101e-11, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0021546845132255493, crank_torque_rms_N_m: 0.0012606910022359178, negative_torque_fraction: 0.3236111111111111,
    input_power_mean_W: 0.028871303150099288, input_power_peak_W: 0.08383066059527708}
  stable: true
  collocation_multipliers:
  - [-0.4589308921463358, 0.0]
  - [-0.29009012242390164, 0.0]
  - [-0.0007228732606254089, 0.0]
  - [-8.342540789732127e-06, 0.0]
  arclength: 1.3414640000000004
  newton_iterations: 4
- parameter: 6.197435648990581
  piece: 0
  frequency_hz: 6.19743564899
  initial_state: [0.8191647640233624, -0.4859258327698892, 7.747186616080901, 51.19680935319518]
  metrics:
    stroke_amplitude_deg: 47.90791626633624
    mean_lift_N: 0.007760908588807845
    mean_lift_gf: 0.7913924315447013
    mean_drag_N: 0.006040277770608748
    lift_to_drag: 1.28485955175298
    lift_coefficient: 1.670269396153778
    aero_power_W: 0.01418718617745252
    damping_power_W: 0.0003068712832285292
    input_power_W: 0.014494057490873442
    rotation_amplitude_deg: 64.98023896136617
    alpha_midstroke_deg: 31.12437595380145
    flip_phase_deg: -4.812989207208042
    flip_duration: 0.257375
    floquet_multipliers:
    - [-0.6330060057459143, 0.0]
    - [0.02266395168061467, 0.0]
    - [0.011481058850674406, 0.0]
    - [-4.802824838656875e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0830876533480145e-09, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0021626577217827253, crank_torque_rms_N_m: 0.0012645020566998011, negative_torque_fraction: 0.3236111111111111,
    input_power_mean_W: 0.028988114980878145, input_power_peak_W: 0.08421310580219282}
  stable: true
  collocation_multipliers:
  - [-0.6330060057459143, 0.0]
  - [0.02266395168061467, 0.0]
  - [0.011481058850674406, 0.0]
  - [-4.802824838656875e-06, 0.0]
  arclength: 1.3516202500000005
  newton_iterations: 4
- parameter: 6.201948260588956
  piece: 0
  frequency_hz: 6.20194826059
  initial_state: [0.8205576727315976, -0.4873781364987914, 7.755745464864948, 51.30579519929705]
  metrics:
    stroke_amplitude_deg: 47.97374021069134
    mean_lift_N: 0.007787882862044996
    mean_lift_gf: 0.7941430419200232
    mean_drag_N: 0.006056805587981695
    lift_to_drag: 1.285806973480908
    lift_coefficient: 1.6690469218097521
    aero_power_W: 0.014248591407432275
    damping_power_W: 0.0003086815655295181
    input_power_W: 0.014557273054838907
    rotation_amplitude_deg: 65.02793592847175
    alpha_midstroke_deg: 31.102814752816943
    flip_phase_deg: -4.8480496068994485
    flip_duration: 0.2565
    floquet_multipliers:
    - [-0.6551358835782696, 0.0]
    - [0.0634003846533858, 0.0]
    - [0.003768405374597595, 0.0]
    - [-4.925422785761474e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.624481538086077e-09, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0021712428947972743, crank_torque_rms_N_m: 0.0012683403039976495, negative_torque_fraction: 0.32222222222222224,
    input_power_mean_W: 0.029114546116751915, input_power_peak_W: 0.08460897181767821}
  stable: true
  collocation_multipliers:
  - [-0.6551358835782696, 0.0]
  - [0.0634003846533858, 0.0]
  - [0.003768405374597595, 0.0]
  - [-4.925422785761474e-06, 0.0]
  arclength: 1.3648233750000005
  newton_iterations: 4
- parameter: 6.208236336083852
  piece: 0
  frequency_hz: 6.20823633608
  initial_state: [0.8223990045388464, -0.48931086728162465, 7.76777107789344, 51.44770990587741]
  metrics:
    stroke_amplitude_deg: 48.06379021739256
    mean_lift_N: 0.00782418176428165
    mean_lift_gf: 0.7978444998324249
    mean_drag_N: 0.006077906775228871
    lift_to_drag: 1.2873151980826525
    lift_coefficient: 1.6671665522065808
    aero_power_W: 0.01432888906014649
    damping_power_W: 0.00031114719475058795
    input_power_W: 0.014640032110171354
    rotation_amplitude_deg: 65.06977440079243
    alpha_midstroke_deg: 30.77214102318267
    flip_phase_deg: -4.89685073480449
    flip_duration: 0.255375
    floquet_multipliers:
    - [-0.6318111503293692, 0.0]
    - [-0.01816181321791847, 0.0]
    - [-0.009275484329391629, 0.0]
    - [-7.102414773873193e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8310905962946917e-07, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002182493331890987, crank_torque_rms_N_m: 0.0012735149991363042, negative_torque_fraction: 0.32222222222222224,
    input_power_mean_W: 0.029280064203203032, input_power_peak_W: 0.08513360718224473}
  stable: true
  collocation_multipliers:
  - [-0.6318111503293692, 0.0]
  - [-0.01816181321791847, 0.0]
  - [-0.009275484329391629, 0.0]
  - [-7.102414773873193e-06, 0.0]
  arclength: 1.3819874375000005
  newton_iterations: 3
- parameter: 6.217967883167485
  piece: 0
  frequency_hz: 6.21796788317
  initial_state: [0.8249694801009908, -0.4922044467031235, 7.790463349014983, 51.63261908217067]
  metrics:
    stroke_amplitude_deg: 48.19669692281067
    mean_lift_N: 0.007876933932050172
    mean_lift_gf: 0.8032237239067543
    mean_drag_N: 0.006105170777068057
    lift_to_drag: 1.2902069769509357
    lift_coefficient: 1.6639423435573213
    aero_power_W: 0.014439288313794646
    damping_power_W: 0.0003147456497672671
    input_power_W: 0.014754023138199708
    rotation_amplitude_deg: 65.113867851886
    alpha_midstroke_deg: 30.60740662093347
    flip_phase_deg: -4.971030120658971
    flip_duration: 0.2535
    floquet_multipliers:
    - [-0.5926781557054502, 0.0]
    - [-0.12631912333151224, 0.0]
    - [-0.0006144613250992961, 0.0]
    - [-1.6212329283857268e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.337227347113412e-07, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0021978924637615434, crank_torque_rms_N_m: 0.0012809870271608252, negative_torque_fraction: 0.32222222222222224,
    input_power_mean_W: 0.02950804626097361, input_power_peak_W: 0.08586867919295305}
  stable: true
  collocation_multipliers:
  - [-0.5926781557054502, 0.0]
  - [-0.12631912333151224, 0.0]
  - [-0.0006144613250992961, 0.0]
  - [-1.6212329283857268e-05, 0.0]
  arclength: 1.4043007187500005
  newton_iterations: 6
- parameter: 6.227082180822769
  piece: 0
  frequency_hz: 6.22708218082
  initial_state: [0.8272162755712062, -0.4949425944586637, 7.817041676323474, 51.77904377168378]
  metrics:
    stroke_amplitude_deg: 48.318710013047344
    mean_lift_N: 0.007924968030791861
    mean_lift_gf: 0.8081218388330226
    mean_drag_N: 0.006128365304532319
    lift_to_drag: 1.2931618199931456
    lift_coefficient: 1.6607728372633659
    aero_power_W: 0.014536956815719891
    damping_power_W: 0.00031803179672386953
    input_power_W: 0.014854968287238137
    rotation_amplitude_deg: 65.14599364886753
    alpha_midstroke_deg: 30.467770129454326
    flip_phase_deg: -5.039844399491712
    flip_duration: 0.252
    floquet_multipliers:
    - [-0.5427299591910107, 0.0]
    - [-0.19117924764820515, 0.0]
    - [3.6637354814112344e-05, 5.9607095986032586e-05]
    - [3.6637354814112344e-05, -5.9607095986032586e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3682429494432506e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002211201832527585, crank_torque_rms_N_m: 0.0012877792910626971, negative_torque_fraction: 0.32222222222222224,
    input_power_mean_W: 0.029709936580791886, input_power_peak_W: 0.0865152866887628}
  stable: true
  collocation_multipliers:
  - [-0.5427299591910107, 0.0]
  - [-0.19117924764820515, 0.0]
  - [3.6637354814112344e-05, 5.9607095986032586e-05]
  - [3.6637354814112344e-05, -5.9607095986032586e-05]
  arclength: 1.4266140000000005
  newton_iterations: 2
- parameter: 6.243284275240948
  piece: 0
  frequency_hz: 6.24328427524
  initial_state: [0.830907683363777, -0.5011161183690119, 7.918603946245419, 51.892999176897426]
  metrics:
    stroke_amplitude_deg: 48.552584936225614
    mean_lift_N: 0.008017691015135154
    mean_lift_gf: 0.817576951878078
    mean_drag_N: 0.006180376663169498
    lift_to_drag: 1.297281937994928
    lift_coefficient: 1.6554305023134168
    aero_power_W: 0.014739735713083674
    damping_power_W: 0.0003244405761986124
    input_power_W: 0.015064138638796307
    rotation_amplitude_deg: 65.19639778485767
    alpha_midstroke_deg: 30.230980698864627
    flip_phase_deg: -5.166103884817216
    flip_duration: 0.24900000000000003
    floquet_multipliers:
    - [-0.2604751120760467, 0.0]
    - [-0.07976915643754767, 0.0]
    - [0.02672981700895963, 0.0]
    - [8.414854335695775e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.499345424400601e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0022337525962297213, crank_torque_rms_N_m: 0.0013011963176760273, negative_torque_fraction: 0.32222222222222224,
    input_power_mean_W: 0.0301282772445128, input_power_peak_W: 0.08762500358386742}
  stable: true
  collocation_multipliers:
  - [-0.2604751120760467, 0.0]
  - [-0.07976915643754767, 0.0]
  - [0.02672981700895963, 0.0]
  - [8.414854335695775e-07, 0.0]
  arclength: 1.4623152500000005
  newton_iterations: 4
- parameter: 6.256641397446314
  piece: 0
  frequency_hz: 6.25664139745
  initial_state: [0.8337770241907062, -0.5098063747236156, 8.136028612558409, 51.64922923624644]
  metrics:
    stroke_amplitude_deg: 48.802658664703706
    mean_lift_N: 0.008117044484719145
    mean_lift_gf: 0.8277081862531186
    mean_drag_N: 0.006258967110738602
    lift_to_drag: 1.2968664543375874
    lift_coefficient: 1.6517374104855742
    aero_power_W: 0.014999055837266037
    damping_power_W: 0.00033164479594324266
    input_power_W: 0.01533073490181514
    rotation_amplitude_deg: 65.24181171457111
    alpha_midstroke_deg: 29.859233335595142
    flip_phase_deg: -5.28695942099024
    flip_duration: 0.245875
    floquet_multipliers:
    - [-0.30095817622001875, 0.0]
    - [-0.17512084508424114, 0.0]
    - [0.006718135420774038, 0.0]
    - [1.6730188560323305e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2352878763072875e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002251548042003256, crank_torque_rms_N_m: 0.0013166080047759124, negative_torque_fraction: 0.32083333333333336,
    input_power_mean_W: 0.03066146986581408, input_power_peak_W: 0.08851203999244446}
  stable: true
  collocation_multipliers:
  - [-0.30095817622001875, 0.0]
  - [-0.17512084508424114, 0.0]
  - [0.006718135420774038, 0.0]
  - [1.6730188560323305e-06, 0.0]
  arclength: 1.5087268750000005
  newton_iterations: 8
- parameter: 6.26474525808373
  piece: 0
  frequency_hz: 6.26474525808
  initial_state: [0.8356160520647204, -0.5140394080543531, 8.229736869943732, 51.583999319137355]
  metrics:
    stroke_amplitude_deg: 48.93825938772994
    mean_lift_N: 0.008169562009742719
    mean_lift_gf: 0.8330634834263198
    mean_drag_N: 0.00629445893849161
    lift_to_drag: 1.2978974189162722
    lift_coefficient: 1.6489499564351335
    aero_power_W: 0.015124939775912186
    damping_power_W: 0.0003354660418073524
    input_power_W: 0.015460461899886688
    rotation_amplitude_deg: 65.26521892074386
    alpha_midstroke_deg: 29.605010165096708
    flip_phase_deg: -5.356247722638389
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.3242113203675468, 0.0]
    - [-0.24899225780198925, 0.0]
    - [0.003195689914183705, 0.0]
    - [2.3180965134410376e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6274574144568742e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0022618320672190685, crank_torque_rms_N_m: 0.0013246537635589208, negative_torque_fraction: 0.32083333333333336,
    input_power_mean_W: 0.030920923709212796, input_power_peak_W: 0.08903148995819982}
  stable: true
  collocation_multipliers:
  - [-0.3242113203675468, 0.0]
  - [-0.24899225780198925, 0.0]
  - [0.003195689914183705, 0.0]
  - [2.3180965134410376e-06, 0.0]
  arclength: 1.5365738500000006
  newton_iterations: 3
- parameter: 6.2777236761985025
  piece: 0
  frequency_hz: 6.2777236762
  initial_state: [0.838577630821647, -0.5201969063346653, 8.358173012105933, 51.5224547433365]
  metrics:
    stroke_amplitude_deg: 49.14510115757368
    mean_lift_N: 0.008249038724001942
    mean_lift_gf: 0.8411678528347541
    mean_drag_N: 0.0063436484370975555
    lift_to_drag: 1.3003618983299412
    lift_coefficient: 1.6441864150694123
    aero_power_W: 0.015307679563252343
    damping_power_W: 0.000341226768866906
    input_power_W: 0.015648999216530502
    rotation_amplitude_deg: 65.29775662383416
    alpha_midstroke_deg: 29.19422288563777
    flip_phase_deg: -5.464258640539956
    flip_duration: 0.2425
    floquet_multipliers:
    - [-0.33639985556510826, 0.0]
    - [-0.30892582108519995, 0.0]
    - [0.0016644651040899927, 0.0]
    - [2.813479369126778e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.935485711734402e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0022782371105894658, crank_torque_rms_N_m: 0.0013367461765297257, negative_torque_fraction: 0.3194444444444444,
    input_power_mean_W: 0.03129799835648318, input_power_peak_W: 0.0898630150675683}
  stable: true
  collocation_multipliers:
  - [-0.33639985556510826, 0.0]
  - [-0.30892582108519995, 0.0]
  - [0.0016644651040899927, 0.0]
  - [2.813479369126778e-06, 0.0]
  arclength: 1.5727749175000005
  newton_iterations: 2
- parameter: 6.303321019099865
  piece: 0
  frequency_hz: 6.3033210191
  initial_state: [0.8444004591514475, -0.5313340638365692, 8.57781006515323, 51.455436898601874]
  metrics:
    stroke_amplitude_deg: 49.53477728653441
    mean_lift_N: 0.008398256013851737
    mean_lift_gf: 0.8563837818064005
    mean_drag_N: 0.006427548386278053
    lift_to_drag: 1.3066033126690852
    lift_coefficient: 1.6343399621102415
    aero_power_W: 0.015637801994965866
    damping_power_W: 0.00035193716870332516
    input_power_W: 0.015989897664872094
    rotation_amplitude_deg: 65.3535626877837
    alpha_midstroke_deg: 28.12963432504047
    flip_phase_deg: -5.671836256775071
    flip_duration: 0.23937500000000003
    floquet_multipliers:
    - [-0.3657443230351646, 0.015346799546054175]
    - [-0.3657443230351646, -0.015346799546054175]
    - [0.0006876145227112432, 0.0]
    - [4.87912486010626e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.912583946734743e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0023111486560132358, crank_torque_rms_N_m: 0.0013593284960518553, negative_torque_fraction: 0.3194444444444444,
    input_power_mean_W: 0.031979795355515026, input_power_peak_W: 0.0915328900171294}
  stable: true
  collocation_multipliers:
  - [-0.3657443230351646, 0.015346799546054175]
  - [-0.3657443230351646, -0.015346799546054175]
  - [0.0006876145227112432, 0.0]
  - [4.87912486010626e-06, 0.0]
  arclength: 1.6306966255000006
  newton_iterations: 2
- parameter: 6.354188017658319
  piece: 0
  frequency_hz: 6.35418801766
  initial_state: [0.8553197376009385, -0.5536744361804361, 9.014156636008648, 51.1536505082163]
  metrics:
    stroke_amplitude_deg: 50.239399066772144
    mean_lift_N: 0.008687933109390518
    mean_lift_gf: 0.8859226248913256
    mean_drag_N: 0.006587698669153486
    lift_to_drag: 1.3188115525185231
    lift_coefficient: 1.6174097067122948
    aero_power_W: 0.016302008532181857
    damping_power_W: 0.00037092992286185376
    input_power_W: 0.01667319799348636
    rotation_amplitude_deg: 65.44760853630058
    alpha_midstroke_deg: 26.59853859784428
    flip_phase_deg: -6.09525037994527
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.3318745146874772, 0.0]
    - [-0.15366879760324761, 0.0]
    - [-0.0009238519409871296, 0.0]
    - [-9.461397303990996e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5566206480011108e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002377600614180352, crank_torque_rms_N_m: 0.0014034262749641235, negative_torque_fraction: 0.31805555555555554,
    input_power_mean_W: 0.03334639590893601, input_power_peak_W: 0.09492461270701923}
  stable: true
  collocation_multipliers:
  - [-0.3318745146874772, 0.0]
  - [-0.15366879760324761, 0.0]
  - [-0.0009238519409871296, 0.0]
  - [-9.461397303990996e-06, 0.0]
  arclength: 1.7233713583000005
  newton_iterations: 6
- parameter: 6.359167658492857
  piece: 0
  frequency_hz: 6.35916765849
  initial_state: [0.8562066195239193, -0.5568152432436139, 9.082052965872174, 51.03685166855058]
  metrics:
    stroke_amplitude_deg: 50.29011546554969
    mean_lift_N: 0.008718559957762242
    mean_lift_gf: 0.8890456942750319
    mean_drag_N: 0.006610649284401223
    lift_to_drag: 1.3188659060063794
    lift_coefficient: 1.6173034527274692
    aero_power_W: 0.01639244824077906
    damping_power_W: 0.00037234749087800093
    input_power_W: 0.016765063216700658
    rotation_amplitude_deg: 65.45826876157061
    alpha_midstroke_deg: 26.442278898660504
    flip_phase_deg: -6.1500732760533
    flip_duration: 0.238375
    floquet_multipliers:
    - [-0.27998752152361334, 0.0]
    - [-0.08207671782220337, 0.0]
    - [-0.0005226452661870874, 0.0]
    - [-3.438054063167709e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.595490814075174e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0023844197293607615, crank_torque_rms_N_m: 0.0014082600584250792, negative_torque_fraction: 0.31805555555555554,
    input_power_mean_W: 0.03353012640245865, input_power_peak_W: 0.09527146648823485}
  stable: true
  collocation_multipliers:
  - [-0.27998752152361334, 0.0]
  - [-0.08207671782220337, 0.0]
  - [-0.0005226452661870874, 0.0]
  - [-3.438054063167709e-05, 0.0]
  arclength: 1.7349556999000006
  newton_iterations: 4
- parameter: 6.365178196865024
  piece: 0
  frequency_hz: 6.36517819687
  initial_state: [0.8571591565161825, -0.5607647678065323, 9.165584440451662, 50.858625476134684]
  metrics:
    stroke_amplitude_deg: 50.34947538839584
    mean_lift_N: 0.008756816507422837
    mean_lift_gf: 0.8929467766691823
    mean_drag_N: 0.006640606069372276
    lift_to_drag: 1.3186773038399193
    lift_coefficient: 1.6175130306608738
    aero_power_W: 0.016509126711111682
    damping_power_W: 0.00037410429647878694
    input_power_W: 0.016883508757203153
    rotation_amplitude_deg: 65.46831132611538
    alpha_midstroke_deg: 26.240679507657834
    flip_phase_deg: -6.220893020648124
    flip_duration: 0.239625
    floquet_multipliers:
    - [-0.15557863581312137, 0.05888314103392163]
    - [-0.15557863581312137, -0.05888314103392163]
    - [0.004354418662057076, 0.0]
    - [3.1434943554327843e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6450941369931503e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002393568666889391, crank_torque_rms_N_m: 0.0014143128819758147, negative_torque_fraction: 0.31666666666666665,
    input_power_mean_W: 0.0337670175191267, input_power_peak_W: 0.0957274137718653}
  stable: true
  collocation_multipliers:
  - [-0.15557863581312137, 0.05888314103392163]
  - [-0.15557863581312137, -0.05888314103392163]
  - [0.004354418662057076, 0.0]
  - [3.1434943554327843e-06, 0.0]
  arclength: 1.7500153439800006
  newton_iterations: 4
- parameter: 6.37297201288296
  piece: 0
  frequency_hz: 6.37297201288
  initial_state: [0.8578946772438801, -0.5661171026473422, 9.264474465764152, 50.55065831311581]
  metrics:
    stroke_amplitude_deg: 50.42357568854707
    mean_lift_N: 0.008807752366440616
    mean_lift_gf: 0.898140788795421
    mean_drag_N: 0.00668194658617946
    lift_to_drag: 1.318141690126354
    lift_coefficient: 1.6181782714260977
    aero_power_W: 0.016668847011463653
    damping_power_W: 0.0003764077940289458
    input_power_W: 0.017045547750833608
    rotation_amplitude_deg: 65.48116269409297
    alpha_midstroke_deg: 26.03717204155903
    flip_phase_deg: -6.317392223059063
    flip_duration: 0.24162500000000003
    floquet_multipliers:
    - [-0.11594036731386745, 0.09106698395598307]
    - [-0.11594036731386745, -0.09106698395598307]
    - [0.016543521680874532, 0.0]
    - [1.0995782663786358e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.718603269846201e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0024077073798369156, crank_torque_rms_N_m: 0.0014223823185395778, negative_torque_fraction: 0.31666666666666665,
    input_power_mean_W: 0.03409109553151973, input_power_peak_W: 0.09641077712582008}
  stable: true
  collocation_multipliers:
  - [-0.11594036731386745, 0.09106698395598307]
  - [-0.11594036731386745, -0.09106698395598307]
  - [0.016543521680874532, 0.0]
  - [1.0995782663786358e-06, 0.0]
  arclength: 1.7695928812840005
  newton_iterations: 4
- parameter: 6.3822720686245
  piece: 0
  frequency_hz: 6.38227206862
  initial_state: [0.8585593437248016, -0.5735749425542136, 9.38590682404737, 50.22636298880671]
  metrics:
    stroke_amplitude_deg: 50.51635364079734
    mean_lift_N: 0.008870910670361222
    mean_lift_gf: 0.904581143444624
    mean_drag_N: 0.006733234114319433
    lift_to_drag: 1.3174813944900023
    lift_coefficient: 1.6190719914852227
    aero_power_W: 0.01686626735376213
    damping_power_W: 0.00037952921089134435
    input_power_W: 0.017246109820150648
    rotation_amplitude_deg: 65.49662413925745
    alpha_midstroke_deg: 25.791046129133637
    flip_phase_deg: -6.43750120921672
    flip_duration: 0.24387500000000004
    floquet_multipliers:
    - [-0.16329398600492237, 0.05345511062668928]
    - [-0.16329398600492237, -0.05345511062668928]
    - [0.009747437892863444, 0.0]
    - [1.1729108278827924e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.816383523233816e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002425887282689801, crank_torque_rms_N_m: 0.0014323344662756097, negative_torque_fraction: 0.31666666666666665,
    input_power_mean_W: 0.03449221971205802, input_power_peak_W: 0.09728050128478863}
  stable: true
  collocation_multipliers:
  - [-0.16329398600492237, 0.05345511062668928]
  - [-0.16329398600492237, -0.05345511062668928]
  - [0.009747437892863444, 0.0]
  - [1.1729108278827924e-06, 0.0]
  arclength: 1.7950436797792004
  newton_iterations: 5
- parameter: 6.395680241513385
  piece: 0
  frequency_hz: 6.39568024151
  initial_state: [0.8602063042809176, -0.5843377742895037, 9.564184720854806, 49.96718916212348]
  metrics:
    stroke_amplitude_deg: 50.67461789981295
    mean_lift_N: 0.008963423868443536
    mean_lift_gf: 0.9140148642445214
    mean_drag_N: 0.006802272767218007
    lift_to_drag: 1.3177101500017319
    lift_coefficient: 1.6189448502754828
    aero_power_W: 0.017136207617575686
    damping_power_W: 0.0003849239630959013
    input_power_W: 0.017520975753250553
    rotation_amplitude_deg: 65.51932601781847
    alpha_midstroke_deg: 25.427374527573775
    flip_phase_deg: -6.597619240724997
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [-0.21194931614986157, 0.01135619516671102]
    - [-0.21194931614986157, -0.01135619516671102]
    - [0.003866598596295461, 0.0]
    - [2.168205369034522e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.893763864982333e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002450793011170954, crank_torque_rms_N_m: 0.0014466766491069139, negative_torque_fraction: 0.31527777777777777,
    input_power_mean_W: 0.03504195167802119, input_power_peak_W: 0.09848571544853929}
  stable: true
  collocation_multipliers:
  - [-0.21194931614986157, 0.01135619516671102]
  - [-0.21194931614986157, -0.01135619516671102]
  - [0.003866598596295461, 0.0]
  - [2.168205369034522e-06, 0.0]
  arclength: 1.8281297178229605
  newton_iterations: 8
- parameter: 6.402815720609476
  piece: 0
  frequency_hz: 6.40281572061
  initial_state: [0.8612852504997766, -0.5897254375136877, 9.654550580182457, 49.888866037170715]
  metrics:
    stroke_amplitude_deg: 50.76514015801064
    mean_lift_N: 0.00901222766861058
    mean_lift_gf: 0.9189914668730483
    mean_drag_N: 0.006835817889830092
    lift_to_drag: 1.3183832299011968
    lift_coefficient: 1.6183466057486644
    aero_power_W: 0.0172705311797784
    damping_power_W: 0.0003879367772533282
    input_power_W: 0.017658311672609193
    rotation_amplitude_deg: 65.53260051983233
    alpha_midstroke_deg: 25.26821464578782
    flip_phase_deg: -6.675729125295113
    flip_duration: 0.245375
    floquet_multipliers:
    - [-0.24210916056238024, 0.0]
    - [-0.22464755938057127, 0.0]
    - [0.0023923574772555132, 0.0]
    - [2.429300584694233e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.85047367106467e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0024635346779151345, crank_torque_rms_N_m: 0.0014541253724524904, negative_torque_fraction: 0.31527777777777777,
    input_power_mean_W: 0.0353166234694639, input_power_peak_W: 0.09910819141140552}
  stable: true
  collocation_multipliers:
  - [-0.24210916056238024, 0.0]
  - [-0.22464755938057127, 0.0]
  - [0.0023923574772555132, 0.0]
  - [2.429300584694233e-06, 0.0]
  arclength: 1.8479813406492165
  newton_iterations: 6
- parameter: 6.410163187092705
  piece: 0
  frequency_hz: 6.41016318709
  initial_state: [0.8624838503065961, -0.5951017333601967, 9.745846080347816, 49.832081081187965]
  metrics:
    stroke_amplitude_deg: 50.861528251451645
    mean_lift_N: 0.009062496960605697
    mean_lift_gf: 0.9241175080792826
    mean_drag_N: 0.00686911411138836
    lift_to_drag: 1.31931087672294
    lift_coefficient: 1.617496921570949
    aero_power_W: 0.01740547297280522
    damping_power_W: 0.00039111599289010334
    input_power_W: 0.017796457897274402
    rotation_amplitude_deg: 65.54456949105897
    alpha_midstroke_deg: 25.179089901174418
    flip_phase_deg: -6.752441474115218
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [-0.24526626060557347, 0.008955202833306955]
    - [-0.24526626060557347, -0.008955202833306955]
    - [0.001722929059152021, 0.0]
    - [3.1706918004489244e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.364860000662609e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002476499842474952, crank_torque_rms_N_m: 0.001461746750659669, negative_torque_fraction: 0.3138888888888889,
    input_power_mean_W: 0.035592915812084916, input_power_peak_W: 0.0997441098257382}
  stable: true
  collocation_multipliers:
  - [-0.24526626060557347, 0.008955202833306955]
  - [-0.24526626060557347, -0.008955202833306955]
  - [0.001722929059152021, 0.0]
  - [3.1706918004489244e-06, 0.0]
  arclength: 1.8678329634754725
  newton_iterations: 6
- parameter: 6.41868027815993
  piece: 0
  frequency_hz: 6.41868027816
  initial_state: [0.8639543027753033, -0.6011574374684029, 9.850250618219658, 49.78699117475071]
  metrics:
    stroke_amplitude_deg: 50.97659271163427
    mean_lift_N: 0.009120925403505075
    mean_lift_gf: 0.9300755511316378
    mean_drag_N: 0.006906637775272931
    lift_to_drag: 1.3206028316932608
    lift_coefficient: 1.6162866300040741
    aero_power_W: 0.017559246722354406
    damping_power_W: 0.00039488429607782347
    input_power_W: 0.017953995985337715
    rotation_amplitude_deg: 65.55966948808214
    alpha_midstroke_deg: 25.065241125296392
    flip_phase_deg: -6.83741900036138
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.2576387084511185, 0.0265296400001109]
    - [-0.2576387084511185, -0.0265296400001109]
    - [0.0012342202106097114, 0.0]
    - [4.094051624098257e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.521060750220108e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002491432108808069, crank_torque_rms_N_m: 0.001470560548130053, negative_torque_fraction: 0.3138888888888889,
    input_power_mean_W: 0.035907991979964596, input_power_peak_W: 0.10047885306300158}
  stable: true
  collocation_multipliers:
  - [-0.2576387084511185, 0.0265296400001109]
  - [-0.2576387084511185, -0.0265296400001109]
  - [0.0012342202106097114, 0.0]
  - [4.094051624098257e-06, 0.0]
  arclength: 1.8876845863017284
  newton_iterations: 2
- parameter: 6.433146297549494
  piece: 0
  frequency_hz: 6.43314629755
  initial_state: [0.8666093657258575, -0.6110079325890662, 10.023650774414586, 49.748833697728045]
  metrics:
    stroke_amplitude_deg: 51.178263852440956
    mean_lift_N: 0.009220358582135239
    mean_lift_gf: 0.9402149135673485
    mean_drag_N: 0.006967935149572349
    lift_to_drag: 1.323255510307258
    lift_coefficient: 1.6137729389068618
    aero_power_W: 0.017814568246210687
    damping_power_W: 0.0004014084998931507
    input_power_W: 0.01821583720610048
    rotation_amplitude_deg: 65.58331784291856
    alpha_midstroke_deg: 25.042705881746553
    flip_phase_deg: -6.97305239485858
    flip_duration: 0.242375
    floquet_multipliers:
    - [-0.2766124270689333, 0.048605883837895554]
    - [-0.2766124270689333, -0.048605883837895554]
    - [0.0006569923349245, 0.0]
    - [5.745758986553922e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.660367282573263e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0025166193522316487, crank_torque_rms_N_m: 0.0014854640841857805, negative_torque_fraction: 0.3138888888888889,
    input_power_mean_W: 0.03643167443036642, input_power_peak_W: 0.10172339076395387}
  stable: true
  collocation_multipliers:
  - [-0.2766124270689333, 0.048605883837895554]
  - [-0.2766124270689333, -0.048605883837895554]
  - [0.0006569923349245, 0.0]
  - [5.745758986553922e-06, 0.0]
  arclength: 1.919447182823738
  newton_iterations: 2
- parameter: 6.45822035653255
  piece: 0
  frequency_hz: 6.45822035653
  initial_state: [0.871555572050662, -0.6269693868990519, 10.315333917088896, 49.75444570564191]
  metrics:
    stroke_amplitude_deg: 51.542057525734144
    mean_lift_N: 0.009393554313259235
    mean_lift_gf: 0.957875963071919
    mean_drag_N: 0.007068757999871326
    lift_to_drag: 1.3288832795563559
    lift_coefficient: 1.6083971723507153
    aero_power_W: 0.018245512923338963
    damping_power_W: 0.00041294790388191505
    input_power_W: 0.01865831705871431
    rotation_amplitude_deg: 65.62305998839744
    alpha_midstroke_deg: 24.973323509254126
    flip_phase_deg: -7.18693949751527
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [-0.29838825621031406, 0.07952480570330367]
    - [-0.29838825621031406, -0.07952480570330367]
    - [0.0002769192318788771, 0.0]
    - [1.1009618309695979e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.705330878290512e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002560081399411276, crank_torque_rms_N_m: 0.0015112169096369843, negative_torque_fraction: 0.3125,
    input_power_mean_W: 0.03731663407537608, input_power_peak_W: 0.10388348289317852}
  stable: true
  collocation_multipliers:
  - [-0.29838825621031406, 0.07952480570330367]
  - [-0.29838825621031406, -0.07952480570330367]
  - [0.0002769192318788771, 0.0]
  - [1.1009618309695979e-05, 0.0]
  arclength: 1.9702673372589534
  newton_iterations: 2
- parameter: 6.502653257566698
  piece: 0
  frequency_hz: 6.50265325757
  initial_state: [0.8810700899993139, -0.6524191509874893, 10.813162859627903, 49.8716229803988]
  metrics:
    stroke_amplitude_deg: 52.21918654753473
    mean_lift_N: 0.009703329262574282
    mean_lift_gf: 0.9894642168910159
    mean_drag_N: 0.0072355385109424165
    lift_to_drag: 1.3410652500708533
    lift_coefficient: 1.5965846219305355
    aero_power_W: 0.018989086133802114
    damping_power_W: 0.00043373347217944436
    input_power_W: 0.019422672406093393
    rotation_amplitude_deg: 65.68988783788998
    alpha_midstroke_deg: 24.960899154152408
    flip_phase_deg: -7.516315717234151
    flip_duration: 0.22475
    floquet_multipliers:
    - [-0.3245342454590171, 0.12407843388398855]
    - [-0.3245342454590171, -0.12407843388398855]
    - [3.0445712407130498e-05, 3.2356935839052844e-05]
    - [3.0445712407130498e-05, -3.2356935839052844e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.578765943593235e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002637288293412702, crank_torque_rms_N_m: 0.0015569353460158897, negative_torque_fraction: 0.3125,
    input_power_mean_W: 0.03884534471517987, input_power_peak_W: 0.10775267785688165}
  stable: true
  collocation_multipliers:
  - [-0.3245342454590171, 0.12407843388398855]
  - [-0.3245342454590171, -0.12407843388398855]
  - [3.0445712407130498e-05, 3.2356935839052844e-05]
  - [3.0445712407130498e-05, -3.2356935839052844e-05]
  arclength: 2.051579584355298
  newton_iterations: 2
- parameter: 6.58265502767666
  piece: 0
  frequency_hz: 6.58265502768
  initial_state: [0.8998346101463833, -0.6913327042347004, 11.676766218623818, 50.120894636477125]
  metrics:
    stroke_amplitude_deg: 53.51407104867374
    mean_lift_N: 0.010272100479263652
    mean_lift_gf: 1.0474627400043492
    mean_drag_N: 0.007513216403554769
    lift_to_drag: 1.3672041277026916
    lift_coefficient: 1.5704845069522937
    aero_power_W: 0.020310663748360828
    damping_power_W: 0.0004714082680114132
    input_power_W: 0.020781920239085445
    rotation_amplitude_deg: 65.79989215990318
    alpha_midstroke_deg: 24.907011579074283
    flip_phase_deg: -8.00451841511788
    flip_duration: 0.208375
    floquet_multipliers:
    - [-0.3454533992670621, 0.18836497867487312]
    - [-0.3454533992670621, -0.18836497867487312]
    - [-1.002323224702438e-05, 3.282542912988706e-05]
    - [-1.002323224702438e-05, -3.282542912988706e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.303333140061434e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0027790016678125723, crank_torque_rms_N_m: 0.0016406322385202727, negative_torque_fraction: 0.30972222222222223,
    input_power_mean_W: 0.04156384047674966, input_power_peak_W: 0.11493962389842406}
  stable: true
  collocation_multipliers:
  - [-0.3454533992670621, 0.18836497867487312]
  - [-0.3454533992670621, -0.18836497867487312]
  - [-1.002323224702438e-05, 3.282542912988706e-05]
  - [-1.002323224702438e-05, -3.282542912988706e-05]
  arclength: 2.1816791797094495
  newton_iterations: 2
- parameter: 6.654157306117488
  piece: 0
  frequency_hz: 6.65415730612
  initial_state: [0.9171408907584402, -0.7186231391218088, 12.429845373716356, 49.92689673863128]
  metrics:
    stroke_amplitude_deg: 54.69567746521543
    mean_lift_N: 0.0107910276345107
    mean_lift_gf: 1.1003785833603423
    mean_drag_N: 0.007754046318613596
    lift_to_drag: 1.3916640668765194
    lift_coefficient: 1.5455506320365042
    aero_power_W: 0.021525103652955086
    damping_power_W: 0.0005031254649668506
    input_power_W: 0.022028071502140104
    rotation_amplitude_deg: 65.89070794077469
    alpha_midstroke_deg: 24.881982721958718
    flip_phase_deg: -8.358121922255686
    flip_duration: 0.20037500000000003
    floquet_multipliers:
    - [-0.3369008588666138, 0.16959951145486094]
    - [-0.3369008588666138, -0.16959951145486094]
    - [-3.192344665166898e-05, 2.599702854879748e-07]
    - [-3.192344665166898e-05, -2.599702854879748e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.1552238160226705e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002909204447163328, crank_torque_rms_N_m: 0.00171736009325492, negative_torque_fraction: 0.30972222222222223,
    input_power_mean_W: 0.04405614303505013, input_power_peak_W: 0.12163181143491884}
  stable: true
  collocation_multipliers:
  - [-0.3369008588666138, 0.16959951145486094]
  - [-0.3369008588666138, -0.16959951145486094]
  - [-3.192344665166898e-05, 2.599702854879748e-07]
  - [-3.192344665166898e-05, -2.599702854879748e-07]
  arclength: 2.2857588559927704
  newton_iterations: 3
- parameter: 6.666785820696602
  piece: 0
  frequency_hz: 6.6667858207
  initial_state: [0.9193450611322315, -0.7210067236338471, 12.558989367643763, 49.53917130874147]
  metrics:
    stroke_amplitude_deg: 54.86038177634551
    mean_lift_N: 0.010881731440782966
    mean_lift_gf: 1.109627797543806
    mean_drag_N: 0.007803744382514659
    lift_to_drag: 1.3944243823727687
    lift_coefficient: 1.5433339765605754
    aero_power_W: 0.021767028505634015
    damping_power_W: 0.0005065955939688781
    input_power_W: 0.022273465296840583
    rotation_amplitude_deg: 65.90124663317391
    alpha_midstroke_deg: 24.873276816548863
    flip_phase_deg: -8.405029994970668
    flip_duration: 0.201125
    floquet_multipliers:
    - [-0.27263435767122446, 0.051426313882395394]
    - [-0.27263435767122446, -0.051426313882395394]
    - [6.0188891530510766e-05, 0.0]
    - [3.0230645034369583e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.129683692846671e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002931982044947889, crank_torque_rms_N_m: 0.0017307202281099867, negative_torque_fraction: 0.30972222222222223,
    input_power_mean_W: 0.04454693063881207, input_power_peak_W: 0.12281677178269786}
  stable: true
  collocation_multipliers:
  - [-0.27263435767122446, 0.051426313882395394]
  - [-0.27263435767122446, -0.051426313882395394]
  - [6.0188891530510766e-05, 0.0]
  - [3.0230645034369583e-05, 0.0]
  arclength: 2.3026718033888103
  newton_iterations: 3
- parameter: 6.679934848528897
  piece: 0
  frequency_hz: 6.67993484853
  initial_state: [0.9202393421735856, -0.7226711750421146, 12.704359576965228, 48.65428544380631]
  metrics:
    stroke_amplitude_deg: 54.964470152435126
    mean_lift_N: 0.010975000757927584
    mean_lift_gf: 1.1191386210303809
    mean_drag_N: 0.00786933933251006
    lift_to_drag: 1.394653387557875
    lift_coefficient: 1.5445735200351947
    aero_power_W: 0.02206622118475789
    damping_power_W: 0.0005077812489827472
    input_power_W: 0.02257384274775173
    rotation_amplitude_deg: 65.91190934323434
    alpha_midstroke_deg: 28.336178541092394
    flip_phase_deg: -8.46642158955375
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.13721018624181475, 0.019348469134340247]
    - [-0.13721018624181475, -0.019348469134340247]
    - [0.003030837746485855, 0.0]
    - [2.3355973070075613e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.073939102560564e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0029555022856855005, crank_torque_rms_N_m: 0.0017445248132546686, negative_torque_fraction: 0.30972222222222223,
    input_power_mean_W: 0.04514768536409398, input_power_peak_W: 0.12404617996477417}
  stable: true
  collocation_multipliers:
  - [-0.13721018624181475, 0.019348469134340247]
  - [-0.13721018624181475, -0.019348469134340247]
  - [0.003030837746485855, 0.0]
  - [2.3355973070075613e-06, 0.0]
  arclength: 2.324658635003662
  newton_iterations: 5
- parameter: 6.696009513018855
  piece: 0
  frequency_hz: 6.69600951302
  initial_state: [0.9215173551986854, -0.7292084036873516, 12.919447900159064, 47.704657795470666]
  metrics:
    stroke_amplitude_deg: 55.10964480270956
    mean_lift_N: 0.011095065638106291
    mean_lift_gf: 1.1313818315231288
    mean_drag_N: 0.007953834357796225
    lift_to_drag: 1.3949329517066293
    lift_coefficient: 1.5458063936649376
    aero_power_W: 0.022454286975292833
    damping_power_W: 0.000511002489406184
    input_power_W: 0.0229651310505728
    rotation_amplitude_deg: 65.92721850104867
    alpha_midstroke_deg: 28.407891200962286
    flip_phase_deg: -8.59543149760129
    flip_duration: 0.20762500000000003
    floquet_multipliers:
    - [-0.2083155223045784, 0.0498327743801721]
    - [-0.2083155223045784, -0.0498327743801721]
    - [0.0004753272661846665, 0.0]
    - [5.972529685476461e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.898028400924128e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.002985803440344252, crank_torque_rms_N_m: 0.0017626848885853221, negative_torque_fraction: 0.30694444444444446,
    input_power_mean_W: 0.04593026215400301, input_power_peak_W: 0.12561952429595044}
  stable: true
  collocation_multipliers:
  - [-0.2083155223045784, 0.0498327743801721]
  - [-0.2083155223045784, -0.0498327743801721]
  - [0.0004753272661846665, 0.0]
  - [5.972529685476461e-06, 0.0]
  arclength: 2.353241516102969
  newton_iterations: 7
- parameter: 6.70448833764989
  piece: 0
  frequency_hz: 6.70448833765
  initial_state: [0.9225282459857873, -0.7337781093758976, 13.038062286008188, 47.334215017435625]
  metrics:
    stroke_amplitude_deg: 55.20640558794872
    mean_lift_N: 0.011160919643924138
    mean_lift_gf: 1.1380970712653289
    mean_drag_N: 0.00799668470568559
    lift_to_drag: 1.3956933472678743
    lift_coefficient: 1.5456185794926678
    aero_power_W: 0.02265615369933629
    damping_power_W: 0.0005137149542291638
    input_power_W: 0.023169710146425108
    rotation_amplitude_deg: 65.93645845583673
    alpha_midstroke_deg: 28.436692534369964
    flip_phase_deg: -8.672301121688553
    flip_duration: 0.208375
    floquet_multipliers:
    - [-0.22570990474637442, 0.07987601084320672]
    - [-0.22570990474637442, -0.07987601084320672]
    - [0.00021229516964667378, 0.0]
    - [1.0435760429918504e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.84113609289302e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0030026379857826684, crank_torque_rms_N_m: 0.0017726956008085205, negative_torque_fraction: 0.30694444444444446,
    input_power_mean_W: 0.0463394204157981, input_power_peak_W: 0.12648775442834442}
  stable: true
  collocation_multipliers:
  - [-0.22570990474637442, 0.07987601084320672]
  - [-0.22570990474637442, -0.07987601084320672]
  - [0.00021229516964667378, 0.0]
  - [1.0435760429918504e-05, 0.0]
  arclength: 2.370391244762553
  newton_iterations: 3
- parameter: 6.715815176369656
  piece: 0
  frequency_hz: 6.71581517637
  initial_state: [0.9241180537306237, -0.7404658110569271, 13.199385938784415, 46.93237729522791]
  metrics:
    stroke_amplitude_deg: 55.34950816317099
    mean_lift_N: 0.011250702193430398
    mean_lift_gf: 1.1472523434027315
    mean_drag_N: 0.00805252998752241
    lift_to_drag: 1.3971636505376115
    lift_coefficient: 1.5447819877953048
    aero_power_W: 0.0229235743062888
    damping_power_W: 0.0005179750361998502
    input_power_W: 0.023441393676329164
    rotation_amplitude_deg: 65.95041132336554
    alpha_midstroke_deg: 28.476706743721607
    flip_phase_deg: -8.777026776415799
    flip_duration: 0.208875
    floquet_multipliers:
    - [-0.238672203465001, 0.11141972426588567]
    - [-0.238672203465001, -0.11141972426588567]
    - [3.4833823635760136e-05, 2.389577879065448e-05]
    - [3.4833823635760136e-05, -2.389577879065448e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.640652925077899e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003025680189280014, crank_torque_rms_N_m: 0.0017863497010242244, negative_torque_fraction: 0.30694444444444446,
    input_power_mean_W: 0.04688278735112808, input_power_peak_W: 0.1276737532573911}
  stable: true
  collocation_multipliers:
  - [-0.238672203465001, 0.11141972426588567]
  - [-0.238672203465001, -0.11141972426588567]
  - [3.4833823635760136e-05, 2.389577879065448e-05]
  - [3.4833823635760136e-05, -2.389577879065448e-05]
  arclength: 2.3926858920200127
  newton_iterations: 4
- parameter: 6.731131876626621
  piece: 0
  frequency_hz: 6.73113187663
  initial_state: [0.9265328760552037, -0.7499071172720996, 13.417296717984643, 46.51045797276729]
  metrics:
    stroke_amplitude_deg: 55.55926586406797
    mean_lift_N: 0.011373849461929963
    mean_lift_gf: 1.1598098700300268
    mean_drag_N: 0.008124379745857125
    lift_to_drag: 1.3999652672229956
    lift_coefficient: 1.542875388171232
    aero_power_W: 0.023276978211517075
    damping_power_W: 0.0005243536598416569
    input_power_W: 0.02380231634502606
    rotation_amplitude_deg: 65.97014961585955
    alpha_midstroke_deg: 28.49752433406423
    flip_phase_deg: -8.916984552046802
    flip_duration: 0.20875000000000002
    floquet_multipliers:
    - [-0.2471466247636515, 0.1431505651126333]
    - [-0.2471466247636515, -0.1431505651126333]
    - [-8.305045253172231e-06, 3.65225691033655e-05]
    - [-8.305045253172231e-06, -3.65225691033655e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.136041438396241e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0030573865162588625, crank_torque_rms_N_m: 0.0018049873776368828, negative_torque_fraction: 0.30416666666666664,
    input_power_mean_W: 0.04760463258796006, input_power_peak_W: 0.12930589172392945}
  stable: true
  collocation_multipliers:
  - [-0.2471466247636515, 0.1431505651126333]
  - [-0.2471466247636515, -0.1431505651126333]
  - [-8.305045253172231e-06, 3.65225691033655e-05]
  - [-8.305045253172231e-06, -3.65225691033655e-05]
  arclength: 2.42166893345471
  newton_iterations: 6
- parameter: 6.745778888865836
  piece: 0
  frequency_hz: 6.74577888887
  initial_state: [0.9292302926481724, -0.7595735525926989, 13.632503626158657, 46.20819894064807]
  metrics:
    stroke_amplitude_deg: 55.77862632389218
    mean_lift_N: 0.011495666467663755
    mean_lift_gf: 1.1722317476063442
    mean_drag_N: 0.008194016721458605
    lift_to_drag: 1.4029342212054248
    lift_coefficient: 1.540447469096256
    aero_power_W: 0.023622141627763722
    damping_power_W: 0.0005313214004625992
    input_power_W: 0.02415410012356823
    rotation_amplitude_deg: 65.98968292541502
    alpha_midstroke_deg: 28.512655435173006
    flip_phase_deg: -9.048867619554986
    flip_duration: 0.20775000000000002
    floquet_multipliers:
    - [-0.250848931748534, 0.16801500652602283]
    - [-0.250848931748534, -0.16801500652602283]
    - [-2.6170977911048832e-05, 2.2151508981406337e-05]
    - [-2.6170977911048832e-05, -2.2151508981406337e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6376281403533545e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003088752241268726, crank_torque_rms_N_m: 0.0018234968709275215, negative_torque_fraction: 0.30416666666666664,
    input_power_mean_W: 0.048308200215040634, input_power_peak_W: 0.13091669826472077}
  stable: true
  collocation_multipliers:
  - [-0.250848931748534, 0.16801500652602283]
  - [-0.250848931748534, -0.16801500652602283]
  - [-2.6170977911048832e-05, 2.2151508981406337e-05]
  - [-2.6170977911048832e-05, -2.2151508981406337e-05]
  arclength: 2.450651974889407
  newton_iterations: 4
- parameter: 6.765793084117163
  piece: 0
  frequency_hz: 6.76579308412
  initial_state: [0.9331122272459257, -0.7727033266483164, 13.928953690238636, 45.89175973241377]
  metrics:
    stroke_amplitude_deg: 56.09350962689012
    mean_lift_N: 0.011665055571923379
    mean_lift_gf: 1.1895046291978788
    mean_drag_N: 0.008286454498180962
    lift_to_drag: 1.4077257739705304
    lift_coefficient: 1.5365147461517163
    aero_power_W: 0.024092326434269538
    damping_power_W: 0.0005413307154845659
    input_power_W: 0.02463430921072467
    rotation_amplitude_deg: 66.0158250818125
    alpha_midstroke_deg: 28.49498349432367
    flip_phase_deg: -9.219077471539661
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.2523195086652005, 0.19583957487450687]
    - [-0.2523195086652005, -0.19583957487450687]
    - [-3.3111440738644015e-05, 0.0]
    - [-3.0414204058352464e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.646962677089802e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003132372246930052, crank_torque_rms_N_m: 0.0018491398073317256, negative_torque_fraction: 0.30416666666666664,
    input_power_mean_W: 0.04926861839387716, input_power_peak_W: 0.13315943616612674}
  stable: true
  collocation_multipliers:
  - [-0.2523195086652005, 0.19583957487450687]
  - [-0.2523195086652005, -0.19583957487450687]
  - [-3.3111440738644015e-05, 0.0]
  - [-3.0414204058352464e-05, 0.0]
  arclength: 2.4883299287545135
  newton_iterations: 2
- parameter: 6.799791194391711
  piece: 0
  frequency_hz: 6.79979119439
  initial_state: [0.9403547095264179, -0.7947066557725746, 14.438073869234294, 45.55797057930531]
  metrics:
    stroke_amplitude_deg: 56.66560822107563
    mean_lift_N: 0.01196073059025299
    mean_lift_gf: 1.2196550901942038
    mean_drag_N: 0.008439372704356804
    lift_to_drag: 1.4172535103323844
    lift_coefficient: 1.528410514189884
    aero_power_W: 0.024895671098770302
    damping_power_W: 0.0005594475446175248
    input_power_W: 0.025455795665300755
    rotation_amplitude_deg: 66.06226204749609
    alpha_midstroke_deg: 28.35724348075255
    flip_phase_deg: -9.482610965644083
    flip_duration: 0.199375
    floquet_multipliers:
    - [-0.2498660814237832, 0.23426926616717822]
    - [-0.2498660814237832, -0.23426926616717822]
    - [-1.1030263034851668e-05, 2.5841263803151787e-05]
    - [-1.1030263034851668e-05, -2.5841263803151787e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6595983163519064e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0032085552152467337, crank_torque_rms_N_m: 0.0018938162124236687, negative_torque_fraction: 0.30277777777777776,
    input_power_mean_W: 0.05091159144067951, input_power_peak_W: 0.13708342999281853}
  stable: true
  collocation_multipliers:
  - [-0.2498660814237832, 0.23426926616717822]
  - [-0.2498660814237832, -0.23426926616717822]
  - [-1.1030263034851668e-05, 2.5841263803151787e-05]
  - [-1.1030263034851668e-05, -2.5841263803151787e-05]
  arclength: 2.548614654938684
  newton_iterations: 2
- parameter: 6.858464637389915
  piece: 0
  frequency_hz: 6.85846463739
  initial_state: [0.954295682109359, -0.8300110150190879, 15.326862993846564, 45.34444446607448]
  metrics:
    stroke_amplitude_deg: 57.735028322432626
    mean_lift_N: 0.012490630539163411
    mean_lift_gf: 1.2736898471102172
    mean_drag_N: 0.008694327550239363
    lift_to_drag: 1.4366413580564414
    lift_coefficient: 1.5113475969846233
    aero_power_W: 0.026305139655444124
    damping_power_W: 0.0005923868598484042
    input_power_W: 0.02689824255066774
    rotation_amplitude_deg: 66.13968453947795
    alpha_midstroke_deg: 27.82421458138697
    flip_phase_deg: -9.858593436611923
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.2399781836882499, 0.28466063262520475]
    - [-0.2399781836882499, -0.28466063262520475]
    - [0.0001432514120513043, 0.0]
    - [3.6836802976366825e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6620154601649366e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0033454580389243294, crank_torque_rms_N_m: 0.0019738216983829168, negative_torque_fraction: 0.3013888888888889,
    input_power_mean_W: 0.053796485107366225, input_power_peak_W: 0.1441658374543004}
  stable: true
  collocation_multipliers:
  - [-0.2399781836882499, 0.28466063262520475]
  - [-0.2399781836882499, -0.28466063262520475]
  - [0.0001432514120513043, 0.0]
  - [3.6836802976366825e-06, 0.0]
  arclength: 2.6450702168333566
  newton_iterations: 2
- parameter: 6.909998946211235
  piece: 0
  frequency_hz: 6.90999894621
  initial_state: [0.967112930634659, -0.8540223867764024, 16.096016291165334, 45.15000531165459]
  metrics:
    stroke_amplitude_deg: 58.705019607913165
    mean_lift_N: 0.012970177032671924
    mean_lift_gf: 1.3225899805409516
    mean_drag_N: 0.008915037706861324
    lift_to_drag: 1.4548650784381567
    lift_coefficient: 1.4953816183789388
    aero_power_W: 0.027579907612079586
    damping_power_W: 0.0006200810233044134
    input_power_W: 0.028200731902850416
    rotation_amplitude_deg: 66.20170118448762
    alpha_midstroke_deg: 27.02193748587069
    flip_phase_deg: -10.089166520745316
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.24075230819845347, 0.27654969979081495]
    - [-0.24075230819845347, -0.27654969979081495]
    - [0.0005101494723228447, 0.0]
    - [9.006268835564327e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6356318303267122e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0034696153397740103, crank_torque_rms_N_m: 0.0020460089228749472, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.056401463799025324, input_power_peak_W: 0.150639608646961}
  stable: true
  collocation_multipliers:
  - [-0.24075230819845347, 0.27654969979081495]
  - [-0.24075230819845347, -0.27654969979081495]
  - [0.0005101494723228447, 0.0]
  - [9.006268835564327e-07, 0.0]
  arclength: 2.722234666349095
  newton_iterations: 3
- parameter: 6.930032631106149
  piece: 0
  frequency_hz: 6.93003263111
  initial_state: [0.9701080745873958, -0.8517962414999138, 16.324370052532924, 44.24260112220858]
  metrics:
    stroke_amplitude_deg: 58.9729533952518
    mean_lift_N: 0.01314876523683036
    mean_lift_gf: 1.3408009092636488
    mean_drag_N: 0.009013219430926001
    lift_to_drag: 1.4588311465839328
    lift_coefficient: 1.4935550251841978
    aero_power_W: 0.02810389492098868
    damping_power_W: 0.0006248972898716279
    input_power_W: 0.0287295402877541
    rotation_amplitude_deg: 66.21598976941212
    alpha_midstroke_deg: 26.33390677141306
    flip_phase_deg: -10.10536630378529
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [-0.22629007717326755, 0.06096216458275134]
    - [-0.22629007717326755, -0.06096216458275134]
    - [0.0007433015762841307, 0.0]
    - [1.4536372195110435e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.603859603392725e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0035162348859960695, crank_torque_rms_N_m: 0.0020718157474711937, negative_torque_fraction: 0.2986111111111111,
    input_power_mean_W: 0.05745908063884093, input_power_peak_W: 0.15310628765410292}
  stable: true
  collocation_multipliers:
  - [-0.22629007717326755, 0.06096216458275134]
  - [-0.22629007717326755, -0.06096216458275134]
  - [0.0007433015762841307, 0.0]
  - [1.4536372195110435e-06, 0.0]
  arclength: 2.74731311244171
  newton_iterations: 6
- parameter: 6.937544882143314
  piece: 0
  frequency_hz: 6.93754488214
  initial_state: [0.9705022296288303, -0.8505661518687102, 16.410402043447363, 43.62098247591985]
  metrics:
    stroke_amplitude_deg: 59.03457579961431
    mean_lift_N: 0.013212703597745906
    mean_lift_gf: 1.3473208075893304
    mean_drag_N: 0.009055418610458684
    lift_to_drag: 1.4590936284807094
    lift_coefficient: 1.4944443872518645
    aero_power_W: 0.028315178475481973
    damping_power_W: 0.0006251357774606665
    input_power_W: 0.028941061726284304
    rotation_amplitude_deg: 66.21953015097459
    alpha_midstroke_deg: 26.205528695634786
    flip_phase_deg: -10.112982617637147
    flip_duration: 0.18525
    floquet_multipliers:
    - [-0.19281618024742153, 0.0577900013313877]
    - [-0.19281618024742153, -0.0577900013313877]
    - [-0.00044649081707258067, 0.0]
    - [-3.326479148956056e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5827433310287697e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0035319876588597904, crank_torque_rms_N_m: 0.0020808868917000178, negative_torque_fraction: 0.2972222222222222,
    input_power_mean_W: 0.057882123461020174, input_power_peak_W: 0.1539589184632253}
  stable: true
  collocation_multipliers:
  - [-0.19281618024742153, 0.0577900013313877]
  - [-0.19281618024742153, -0.0577900013313877]
  - [-0.00044649081707258067, 0.0]
  - [-3.326479148956056e-06, 0.0]
  arclength: 2.7598523354880173
  newton_iterations: 4
- parameter: 6.94684651817748
  piece: 0
  frequency_hz: 6.94684651818
  initial_state: [0.9711117256554863, -0.852097201096836, 16.54749746808024, 42.961355274976526]
  metrics:
    stroke_amplitude_deg: 59.11612254509455
    mean_lift_N: 0.01329335389848228
    mean_lift_gf: 1.355544849513573
    mean_drag_N: 0.009108479644102016
    lift_to_drag: 1.4594481645562092
    lift_coefficient: 1.4954085138131288
    aero_power_W: 0.02858538805672307
    damping_power_W: 0.0006260695642194402
    input_power_W: 0.029212204176498568
    rotation_amplitude_deg: 66.22703327834584
    alpha_midstroke_deg: 26.035803244563652
    flip_phase_deg: -10.145245278491041
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.19180456491963133, 0.09491777037280123]
    - [-0.19180456491963133, -0.09491777037280123]
    - [0.0002200822911484235, 0.0]
    - [5.9225782299178554e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5556289814575174e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0035503081820217166, crank_torque_rms_N_m: 0.0020925834121185245, negative_torque_fraction: 0.2972222222222222,
    input_power_mean_W: 0.05842440840384709, input_power_peak_W: 0.15496500173735078}
  stable: true
  collocation_multipliers:
  - [-0.19180456491963133, 0.09491777037280123]
  - [-0.19180456491963133, -0.09491777037280123]
  - [0.0002200822911484235, 0.0]
  - [5.9225782299178554e-06, 0.0]
  arclength: 2.776153325448217
  newton_iterations: 4
- parameter: 6.95930751097848
  piece: 0
  frequency_hz: 6.95930751098
  initial_state: [0.9723641001502203, -0.8563393196832139, 16.74500492209157, 42.208286824652944]
  metrics:
    stroke_amplitude_deg: 59.25695051667681
    mean_lift_N: 0.013406275010068233
    mean_lift_gf: 1.3670595983407416
    mean_drag_N: 0.009178020285799537
    lift_to_drag: 1.4606935474756748
    lift_coefficient: 1.4955813641884614
    aero_power_W: 0.028954587721387967
    damping_power_W: 0.0006292637396545475
    input_power_W: 0.029584600997664235
    rotation_amplitude_deg: 66.23859275917103
    alpha_midstroke_deg: 25.82831417091779
    flip_phase_deg: -10.2216218668672
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.1967612060990398, 0.15353562494557535]
    - [-0.1967612060990398, -0.15353562494557535]
    - [0.0006223242286722031, 0.0]
    - [1.4921925402560046e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5335363548747134e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0035774179543323114, crank_torque_rms_N_m: 0.002109440112597869, negative_torque_fraction: 0.29583333333333334,
    input_power_mean_W: 0.05916920217324684, input_power_peak_W: 0.15642839082368007}
  stable: true
  collocation_multipliers:
  - [-0.1967612060990398, 0.15353562494557535]
  - [-0.1967612060990398, -0.15353562494557535]
  - [0.0006223242286722031, 0.0]
  - [1.4921925402560046e-06, 0.0]
  arclength: 2.797344612396477
  newton_iterations: 4
- parameter: 6.9758746007440715
  piece: 0
  frequency_hz: 6.97587460074
  initial_state: [0.9745800771628048, -0.8641547971960927, 17.02021306713387, 41.38147119279267]
  metrics:
    stroke_amplitude_deg: 59.483137118395746
    mean_lift_N: 0.013562955701054667
    mean_lift_gf: 1.3830365824266866
    mean_drag_N: 0.009268266699124544
    lift_to_drag: 1.4633756387627246
    lift_coefficient: 1.4944516000385575
    aero_power_W: 0.02945251537228151
    damping_power_W: 0.0006356484061332649
    input_power_W: 0.030088922095486803
    rotation_amplitude_deg: 66.25800858805046
    alpha_midstroke_deg: 25.512151709150107
    flip_phase_deg: -10.347206162501015
    flip_duration: 0.18912500000000002
    floquet_multipliers:
    - [-0.19447485708792628, 0.19700178553116857]
    - [-0.19447485708792628, -0.19700178553116857]
    - [0.0005819370268757599, 0.0]
    - [1.199231636229505e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.520253366411608e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0036167591273103704, crank_torque_rms_N_m: 0.00213322846879478, negative_torque_fraction: 0.29444444444444445,
    input_power_mean_W: 0.06017784415032279, input_power_peak_W: 0.15852513056180267}
  stable: true
  collocation_multipliers:
  - [-0.19447485708792628, 0.19700178553116857]
  - [-0.19447485708792628, -0.19700178553116857]
  - [0.0005819370268757599, 0.0]
  - [1.199231636229505e-06, 0.0]
  arclength: 2.8248932854292144
  newton_iterations: 4
- parameter: 6.997815726386357
  piece: 0
  frequency_hz: 6.99781572639
  initial_state: [0.9780892138838017, -0.8764068546525301, 17.39880351422853, 40.51015087198318]
  metrics:
    stroke_amplitude_deg: 59.82574759767939
    mean_lift_N: 0.01377881409463459
    mean_lift_gf: 1.4050480127907685
    mean_drag_N: 0.00938515852905359
    lift_to_drag: 1.4681493180940506
    lift_coefficient: 1.4914995923963486
    aero_power_W: 0.030122206477229154
    damping_power_W: 0.0006462507417214316
    input_power_W: 0.030769379628947206
    rotation_amplitude_deg: 66.28122938920457
    alpha_midstroke_deg: 25.474014397183712
    flip_phase_deg: -10.526862081605351
    flip_duration: 0.18837500000000001
    floquet_multipliers:
    - [-0.18708456374196278, 0.23407039956713832]
    - [-0.18708456374196278, -0.23407039956713832]
    - [0.00035779427379158005, 0.0]
    - [1.4864385728954094e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9978179857511412e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003672400986993903, crank_torque_rms_N_m: 0.0021663232689849775, negative_torque_fraction: 0.29305555555555557,
    input_power_mean_W: 0.06153875929666958, input_power_peak_W: 0.16147023071446628}
  stable: true
  collocation_multipliers:
  - [-0.18708456374196278, 0.23407039956713832]
  - [-0.18708456374196278, -0.23407039956713832]
  - [0.00035779427379158005, 0.0]
  - [1.4864385728954094e-06, 0.0]
  arclength: 2.860706560371773
  newton_iterations: 7
- parameter: 7.010015913095142
  piece: 0
  frequency_hz: 7.0100159131
  initial_state: [0.980247537513365, -0.8837562250283268, 17.613150636922626, 40.108569555846756]
  metrics:
    stroke_amplitude_deg: 60.02902083393766
    mean_lift_N: 0.013901140850420775
    mean_lift_gf: 1.417521870406385
    mean_drag_N: 0.009448353437410361
    lift_to_drag: 1.4712765501954856
    lift_coefficient: 1.4893696115439703
    aero_power_W: 0.030493449983205783
    damping_power_W: 0.0006526558400251707
    input_power_W: 0.03114811308559567
    rotation_amplitude_deg: 66.29821821273632
    alpha_midstroke_deg: 25.137603371092528
    flip_phase_deg: -10.625673541518024
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.18227252494710738, 0.2509791956709566]
    - [-0.18227252494710738, -0.2509791956709566]
    - [0.0002255387335261971, 0.0]
    - [2.100846327492413e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.444250279949065e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003704086587862689, crank_torque_rms_N_m: 0.0021850826422701113, negative_torque_fraction: 0.29305555555555557,
    input_power_mean_W: 0.06229622615981495, input_power_peak_W: 0.16314734195484742}
  stable: true
  collocation_multipliers:
  - [-0.18227252494710738, 0.2509791956709566]
  - [-0.18227252494710738, -0.2509791956709566]
  - [0.0002255387335261971, 0.0]
  - [2.100846327492413e-06, 0.0]
  arclength: 2.882194525337308
  newton_iterations: 5
- parameter: 7.025329545700946
  piece: 0
  frequency_hz: 7.0253295457
  initial_state: [0.9831875159598291, -0.8935386730312807, 17.890949856864037, 39.67452551050235]
  metrics:
    stroke_amplitude_deg: 60.29860214245754
    mean_lift_N: 0.014059084680866635
    mean_lift_gf: 1.433627658870933
    mean_drag_N: 0.009528842730691378
    lift_to_drag: 1.4754241494178337
    lift_coefficient: 1.486352189492607
    aero_power_W: 0.030972569764913846
    damping_power_W: 0.0006613887368816336
    input_power_W: 0.0316359990740366
    rotation_amplitude_deg: 66.31645505054631
    alpha_midstroke_deg: 25.096350239744154
    flip_phase_deg: -10.747668773990483
    flip_duration: 0.18537500000000004
    floquet_multipliers:
    - [-0.1757943042312573, 0.26788400089691666]
    - [-0.1757943042312573, -0.26788400089691666]
    - [9.862183235271283e-05, 0.0]
    - [4.301626716141918e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.45015899876032e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003745265634590976, crank_torque_rms_N_m: 0.0022094339325347163, negative_torque_fraction: 0.2916666666666667,
    input_power_mean_W: 0.06327199816667117, input_power_peak_W: 0.16532144593205989}
  stable: true
  collocation_multipliers:
  - [-0.1757943042312573, 0.26788400089691666]
  - [-0.1757943042312573, -0.26788400089691666]
  - [9.862183235271283e-05, 0.0]
  - [4.301626716141918e-06, 0.0]
  arclength: 2.910128879792504
  newton_iterations: 2
- parameter: 7.050791654321165
  piece: 0
  frequency_hz: 7.05079165432
  initial_state: [0.9884547146932002, -0.9102261490587479, 18.363494998567862, 39.10540597550801]
  metrics:
    stroke_amplitude_deg: 60.771846668047836
    mean_lift_N: 0.014328428287666945
    mean_lift_gf: 1.4610930631425558
    mean_drag_N: 0.009661626723110939
    lift_to_drag: 1.4830244117579972
    lift_coefficient: 1.4805752839562059
    aero_power_W: 0.03178194070707407
    damping_power_W: 0.0006768050950606362
    input_power_W: 0.03246083996616694
    rotation_amplitude_deg: 66.35096251887182
    alpha_midstroke_deg: 25.068864391373427
    flip_phase_deg: -10.939413536294675
    flip_duration: 0.181625
    floquet_multipliers:
    - [-0.16460711126702426, 0.2914134282698275]
    - [-0.16460711126702426, -0.2914134282698275]
    - [-9.663958218061093e-06, 1.6116160469318503e-05]
    - [-9.663958218061093e-06, -1.6116160469318503e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.451355030930547e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003815829232193538, crank_torque_rms_N_m: 0.0022510486278037077, negative_torque_fraction: 0.2902777777777778,
    input_power_mean_W: 0.06492167981199885, input_power_peak_W: 0.1690466936306583}
  stable: true
  collocation_multipliers:
  - [-0.16460711126702426, 0.2914134282698275]
  - [-0.16460711126702426, -0.2914134282698275]
  - [-9.663958218061093e-06, 1.6116160469318503e-05]
  - [-9.663958218061093e-06, -1.6116160469318503e-05]
  arclength: 2.9548238469208172
  newton_iterations: 2
- parameter: 7.093793876516491
  piece: 0
  frequency_hz: 7.09379387652
  initial_state: [0.998188179273989, -0.937900624489621, 19.183045563827434, 38.4926881334391]
  metrics:
    stroke_amplitude_deg: 61.625535392587096
    mean_lift_N: 0.01479977019571083
    mean_lift_gf: 1.509156561691386
    mean_drag_N: 0.009883936654929528
    lift_to_drag: 1.4973558322360931
    lift_coefficient: 1.4692273429447562
    aero_power_W: 0.033184507992552084
    damping_power_W: 0.0007042505814413707
    input_power_W: 0.0338909373838513
    rotation_amplitude_deg: 66.40865200618924
    alpha_midstroke_deg: 25.004227805112222
    flip_phase_deg: -11.218043523383795
    flip_duration: 0.174875
    floquet_multipliers:
    - [-0.14713542352487496, 0.3201419042071565]
    - [-0.14713542352487496, -0.3201419042071565]
    - [5.472246792021069e-05, 0.0]
    - [4.898470220540091e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.428886380948125e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.003940006729791301, crank_torque_rms_N_m: 0.0023240055647459163, negative_torque_fraction: 0.28888888888888886,
    input_power_mean_W: 0.06778187460252384, input_power_peak_W: 0.17561248849872765}
  stable: true
  collocation_multipliers:
  - [-0.14713542352487496, 0.3201419042071565]
  - [-0.14713542352487496, -0.3201419042071565]
  - [5.472246792021069e-05, 0.0]
  - [4.898470220540091e-06, 0.0]
  arclength: 3.0263357943261187
  newton_iterations: 2
- parameter: 7.1318182727229225
  piece: 0
  frequency_hz: 7.13181827272
  initial_state: [1.0068311636781093, -0.9559430002464857, 19.893680468672287, 38.12708442050903]
  metrics:
    stroke_amplitude_deg: 62.37979761792552
    mean_lift_N: 0.01522586013008044
    mean_lift_gf: 1.5526056431177253
    mean_drag_N: 0.010083125022152384
    lift_to_drag: 1.510033853257754
    lift_coefficient: 1.4595062114381459
    aero_power_W: 0.03445393861475385
    damping_power_W: 0.0007264976413312047
    input_power_W: 0.03518267682888652
    rotation_amplitude_deg: 66.45129431743023
    alpha_midstroke_deg: 24.979297324422472
    flip_phase_deg: -11.370784650659456
    flip_duration: 0.170875
    floquet_multipliers:
    - [-0.16336359316269294, 0.29311022965245703]
    - [-0.16336359316269294, -0.29311022965245703]
    - [0.0016704404076066412, 0.0]
    - [1.4867447301857537e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.368397755412439e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004051727131204194, crank_torque_rms_N_m: 0.0023892387193518174, negative_torque_fraction: 0.2861111111111111,
    input_power_mean_W: 0.07036535371094478, input_power_peak_W: 0.18156006360237856}
  stable: true
  collocation_multipliers:
  - [-0.16336359316269294, 0.29311022965245703]
  - [-0.16336359316269294, -0.29311022965245703]
  - [0.0016704404076066412, 0.0]
  - [1.4867447301857537e-07, 0.0]
  arclength: 3.08354535225036
  newton_iterations: 3
- parameter: 7.146455732579207
  piece: 0
  frequency_hz: 7.14645573258
  initial_state: [1.0086472125378299, -0.9517836626720958, 20.097093349283917, 37.56628244315244]
  metrics:
    stroke_amplitude_deg: 62.572522938070485
    mean_lift_N: 0.015379191106572508
    mean_lift_gf: 1.5682410513857952
    mean_drag_N: 0.010168574969211912
    lift_to_drag: 1.5124234372207643
    lift_coefficient: 1.459141187805248
    aero_power_W: 0.034937215200722474
    damping_power_W: 0.0007292917471174237
    input_power_W: 0.03566875559460406
    rotation_amplitude_deg: 66.46030441217327
    alpha_midstroke_deg: 24.952672564635076
    flip_phase_deg: -11.346069147934351
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [-0.2087089597955944, 0.14484924559439427]
    - [-0.2087089597955944, -0.14484924559439427]
    - [0.007295983315506478, 0.0]
    - [5.507454030141482e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.304247868124057e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004090330813591369, crank_torque_rms_N_m: 0.0024110679811659187, negative_torque_fraction: 0.2861111111111111,
    input_power_mean_W: 0.07133751128476408, input_power_peak_W: 0.18366610249774395}
  stable: true
  collocation_multipliers:
  - [-0.2087089597955944, 0.14484924559439427]
  - [-0.2087089597955944, -0.14484924559439427]
  - [0.007295983315506478, 0.0]
  - [5.507454030141482e-08, 0.0]
  arclength: 3.1021384585757383
  newton_iterations: 5
- parameter: 7.154010841250435
  piece: 0
  frequency_hz: 7.15401084125
  initial_state: [1.008987483618592, -0.9487578642088476, 20.196278650809727, 37.00133125707587]
  metrics:
    stroke_amplitude_deg: 62.636917689591705
    mean_lift_N: 0.015453896063189677
    mean_lift_gf: 1.5758588369310291
    mean_drag_N: 0.010216044300834962
    lift_to_drag: 1.5127084033813973
    lift_coefficient: 1.4601269390258156
    aero_power_W: 0.035190290431184934
    damping_power_W: 0.0007291866038680765
    input_power_W: 0.03592172746702895
    rotation_amplitude_deg: 66.46391647428685
    alpha_midstroke_deg: 24.97535670526951
    flip_phase_deg: -11.331442373810537
    flip_duration: 0.173625
    floquet_multipliers:
    - [-0.1895442571822597, 0.1223343001930556]
    - [-0.1895442571822597, -0.1223343001930556]
    - [0.002710841269037619, 0.0]
    - [1.9365310910726597e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.264821139255655e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004107799127115217, crank_torque_rms_N_m: 0.002421389519159179, negative_torque_fraction: 0.2847222222222222,
    input_power_mean_W: 0.07184345490476234, input_power_peak_W: 0.1846454713762267}
  stable: true
  collocation_multipliers:
  - [-0.1895442571822597, 0.1223343001930556]
  - [-0.1895442571822597, -0.1223343001930556]
  - [0.002710841269037619, 0.0]
  - [1.9365310910726597e-07, 0.0]
  arclength: 3.1142239776872342
  newton_iterations: 4
- parameter: 7.163681609094413
  piece: 0
  frequency_hz: 7.16368160909
  initial_state: [1.0095450700460822, -0.9482267640722919, 20.34933716234339, 36.28343946919688]
  metrics:
    stroke_amplitude_deg: 62.73097098201005
    mean_lift_N: 0.015551460467829225
    mean_lift_gf: 1.5858076374530776
    mean_drag_N: 0.010276598601810473
    lift_to_drag: 1.5132886931177265
    lift_coefficient: 1.4609897922609314
    aero_power_W: 0.035525883045380395
    damping_power_W: 0.0007301673389326597
    input_power_W: 0.036258307689784906
    rotation_amplitude_deg: 66.47067606463048
    alpha_midstroke_deg: 24.940797773087702
    flip_phase_deg: -11.346027861502098
    flip_duration: 0.17512500000000003
    floquet_multipliers:
    - [-0.1694650207292195, 0.16378923448729196]
    - [-0.1694650207292195, -0.16378923448729196]
    - [-0.00014970395704357172, 0.0]
    - [-3.3115912629728576e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.225622803922308e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004130168443650679, crank_torque_rms_N_m: 0.002435389826057363, negative_torque_fraction: 0.2833333333333333,
    input_power_mean_W: 0.07251661520162328, input_power_peak_W: 0.18590193397349095}
  stable: true
  collocation_multipliers:
  - [-0.1694650207292195, 0.16378923448729196]
  - [-0.1694650207292195, -0.16378923448729196]
  - [-0.00014970395704357172, 0.0]
  - [-3.3115912629728576e-06, 0.0]
  arclength: 3.129935152532179
  newton_iterations: 4
- parameter: 7.176534859060602
  piece: 0
  frequency_hz: 7.17653485906
  initial_state: [1.010722633885894, -0.9506107048322282, 20.57429714969318, 35.40758523565462]
  metrics:
    stroke_amplitude_deg: 62.8911268367541
    mean_lift_N: 0.015687035882556096
    mean_lift_gf: 1.5996324823008974
    mean_drag_N: 0.010355342330177764
    lift_to_drag: 1.5148737127541014
    lift_coefficient: 1.4609828278592698
    aero_power_W: 0.035987958272315136
    damping_power_W: 0.0007337945492046665
    input_power_W: 0.03672402458693799
    rotation_amplitude_deg: 66.48161771736784
    alpha_midstroke_deg: 24.97440261459983
    flip_phase_deg: -11.407231776282797
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [-0.15415960325496064, 0.2102885218721727]
    - [-0.15415960325496064, -0.2102885218721727]
    - [0.0003898599401315367, 0.0]
    - [1.0149960562117685e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.186046991694781e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004163106782293013, crank_torque_rms_N_m: 0.0024556610098138668, negative_torque_fraction: 0.2833333333333333,
    input_power_mean_W: 0.07344804923588624, input_power_peak_W: 0.18772072274163837}
  stable: true
  collocation_multipliers:
  - [-0.15415960325496064, 0.2102885218721727]
  - [-0.15415960325496064, -0.2102885218721727]
  - [0.0003898599401315367, 0.0]
  - [1.0149960562117685e-06, 0.0]
  arclength: 3.1503596798306073
  newton_iterations: 4
- parameter: 7.193306748508828
  piece: 0
  frequency_hz: 7.19330674851
  initial_state: [1.01276940248131, -0.9566497579909328, 20.88873898199134, 34.3928120313821]
  metrics:
    stroke_amplitude_deg: 63.13953648757794
    mean_lift_N: 0.01587140526973133
    mean_lift_gf: 1.6184329276288365
    mean_drag_N: 0.010456295768872215
    lift_to_drag: 1.5178802915062504
    lift_coefficient: 1.459714804113589
    aero_power_W: 0.03660838093893627
    damping_power_W: 0.0007408904697003317
    input_power_W: 0.03735156534977187
    rotation_amplitude_deg: 66.50146675472978
    alpha_midstroke_deg: 24.937920950656796
    flip_phase_deg: -11.518405859065988
    flip_duration: 0.176625
    floquet_multipliers:
    - [-0.14019733369198856, 0.24471446003766537]
    - [-0.14019733369198856, -0.24471446003766537]
    - [0.0008107196932553628, 0.0]
    - [3.838885071412263e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.141485942510615e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004209771042950322, crank_torque_rms_N_m: 0.0024839315014237406, negative_torque_fraction: 0.28194444444444444,
    input_power_mean_W: 0.07470313067114691, input_power_peak_W: 0.19026851359213987}
  stable: true
  collocation_multipliers:
  - [-0.14019733369198856, 0.24471446003766537]
  - [-0.14019733369198856, -0.24471446003766537]
  - [0.0008107196932553628, 0.0]
  - [3.838885071412263e-07, 0.0]
  arclength: 3.176911565318564
  newton_iterations: 4
- parameter: 7.215142925702028
  piece: 0
  frequency_hz: 7.2151429257
  initial_state: [1.0159864012943987, -0.9673383154736029, 21.32286738700083, 33.255934782376784]
  metrics:
    stroke_amplitude_deg: 63.505447605520594
    mean_lift_N: 0.016121363458276826
    mean_lift_gf: 1.6439215693714802
    mean_drag_N: 0.010586465630688423
    lift_to_drag: 1.5228277331334874
    lift_coefficient: 1.4568086136214944
    aero_power_W: 0.03744004928286089
    damping_power_W: 0.0007524712771068187
    input_power_W: 0.03819485314102986
    rotation_amplitude_deg: 66.52667768032872
    alpha_midstroke_deg: 24.90946002527684
    flip_phase_deg: -11.682464940224502
    flip_duration: 0.175375
    floquet_multipliers:
    - [-0.12402671689519994, 0.27159875815224915]
    - [-0.12402671689519994, -0.27159875815224915]
    - [0.0007683355357060868, 0.0]
    - [3.309108575902014e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.107055978302177e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004274534310274506, crank_torque_rms_N_m: 0.0025228444223504005, negative_torque_fraction: 0.28055555555555556,
    input_power_mean_W: 0.07638970636727589, input_power_peak_W: 0.19378208047004458}
  stable: true
  collocation_multipliers:
  - [-0.12402671689519994, 0.27159875815224915]
  - [-0.12402671689519994, -0.27159875815224915]
  - [0.0007683355357060868, 0.0]
  - [3.309108575902014e-07, 0.0]
  arclength: 3.2114290164529073
  newton_iterations: 3
- parameter: 7.243683455560066
  piece: 0
  frequency_hz: 7.24368345556
  initial_state: [1.0208759720701497, -0.9840591288131121, 21.922094172980408, 32.03330132950863]
  metrics:
    stroke_amplitude_deg: 64.03535590218272
    mean_lift_N: 0.016462403822025774
    mean_lift_gf: 1.6786980081909495
    mean_drag_N: 0.010755816405111628
    lift_to_drag: 1.5305582767480235
    lift_coefficient: 1.4516009350616812
    aero_power_W: 0.038565901140008504
    damping_power_W: 0.0007701731685217838
    input_power_W: 0.039337692773232784
    rotation_amplitude_deg: 66.56525443150517
    alpha_midstroke_deg: 24.937869471193093
    flip_phase_deg: -11.90204992123808
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [-0.10494118433229666, 0.2974684747870424]
    - [-0.10494118433229666, -0.2974684747870424]
    - [0.0003872176998788623, 0.0]
    - [5.186073383327101e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1142847696366064e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004364455171733244, crank_torque_rms_N_m: 0.002576532790245118, negative_torque_fraction: 0.2777777777777778,
    input_power_mean_W: 0.07867538517845225, input_power_peak_W: 0.19864121783363758}
  stable: true
  collocation_multipliers:
  - [-0.10494118433229666, 0.2974684747870424]
  - [-0.10494118433229666, -0.2974684747870424]
  - [0.0003872176998788623, 0.0]
  - [5.186073383327101e-07, 0.0]
  arclength: 3.256301702927554
  newton_iterations: 5
- parameter: 7.277700240730502
  piece: 0
  frequency_hz: 7.27770024073
  initial_state: [1.0273764537308097, -1.0054885873652708, 22.666747976816122, 30.941716401414457]
  metrics:
    stroke_amplitude_deg: 64.71953748592145
    mean_lift_N: 0.016884859337172434
    mean_lift_gf: 1.7217764819966486
    mean_drag_N: 0.01095685256872717
    lift_to_drag: 1.5410319004715698
    lift_coefficient: 1.4439457642501456
    aero_power_W: 0.039945459389779836
    damping_power_W: 0.0007932199848452745
    input_power_W: 0.040741119944645854
    rotation_amplitude_deg: 66.6078386136637
    alpha_midstroke_deg: 24.93820573392924
    flip_phase_deg: -12.143547641428125
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.08586659075241795, 0.31818840271053517]
    - [-0.08586659075241795, -0.31818840271053517]
    - [7.340877665495699e-06, 1.0323276829200807e-05]
    - [7.340877665495699e-06, -1.0323276829200807e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.990434293557153e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0044768305918229815, crank_torque_rms_N_m: 0.00264337270697838, negative_torque_fraction: 0.275,
    input_power_mean_W: 0.08148223964606835, input_power_peak_W: 0.20471265574833827}
  stable: true
  collocation_multipliers:
  - [-0.08586659075241795, 0.31818840271053517]
  - [-0.08586659075241795, -0.31818840271053517]
  - [7.340877665495699e-06, 1.0323276829200807e-05]
  - [7.340877665495699e-06, -1.0323276829200807e-05]
  arclength: 3.314636195344595
  newton_iterations: 4
- parameter: 7.327601295328426
  piece: 0
  frequency_hz: 7.32760129533
  initial_state: [1.036807935822657, -1.0273299793087365, 23.73926668986935, 30.075182945273404]
  metrics:
    stroke_amplitude_deg: 65.71433275142235
    mean_lift_N: 0.017521537202271273
    mean_lift_gf: 1.7866995561451946
    mean_drag_N: 0.011260238710541055
    lift_to_drag: 1.5560537971427573
    lift_coefficient: 1.4336426407014573
    aero_power_W: 0.042023694522666
    damping_power_W: 0.0008237562858647041
    input_power_W: 0.04284991539937926
    rotation_amplitude_deg: 66.66710110848682
    alpha_midstroke_deg: 24.86863073628423
    flip_phase_deg: -12.343454437686004
    flip_duration: 0.16287500000000002
    floquet_multipliers:
    - [-0.1270915995908371, 0.2721138709445751]
    - [-0.1270915995908371, -0.2721138709445751]
    - [0.005974003660441486, 0.0]
    - [2.6006344717059892e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7516819475252416e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00464559839182286, crank_torque_rms_N_m: 0.002742502867189396, negative_torque_fraction: 0.2722222222222222,
    input_power_mean_W: 0.08569983062476541, input_power_peak_W: 0.2138864940804822}
  stable: true
  collocation_multipliers:
  - [-0.1270915995908371, 0.2721138709445751]
  - [-0.1270915995908371, -0.2721138709445751]
  - [0.005974003660441486, 0.0]
  - [2.6006344717059892e-08, 0.0]
  arclength: 3.3904710354867476
  newton_iterations: 4
- parameter: 7.336468173243357
  piece: 0
  frequency_hz: 7.33646817324
  initial_state: [1.0375201616037093, -1.0228540329808224, 23.876425733707915, 29.85197537995326]
  metrics:
    stroke_amplitude_deg: 65.82128822288391
    mean_lift_N: 0.017625848146334503
    mean_lift_gf: 1.7973363122304256
    mean_drag_N: 0.011319936890909554
    lift_to_drag: 1.5570624038097682
    lift_coefficient: 1.434021834462966
    aero_power_W: 0.04237353204477609
    damping_power_W: 0.0008247299295335015
    input_power_W: 0.04320072105059276
    rotation_amplitude_deg: 66.66800005023214
    alpha_midstroke_deg: 24.906812189800103
    flip_phase_deg: -12.309609685053099
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.17130351200652028, 0.2017726747316706]
    - [-0.17130351200652028, -0.2017726747316706]
    - [0.013396282658808734, 0.0]
    - [1.3865777827891422e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.692211202410959e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004671469467840142, crank_torque_rms_N_m: 0.0027571280298798535, negative_torque_fraction: 0.2722222222222222,
    input_power_mean_W: 0.08640144186175482, input_power_peak_W: 0.2153378739439029}
  stable: true
  collocation_multipliers:
  - [-0.17130351200652028, 0.2017726747316706]
  - [-0.17130351200652028, -0.2017726747316706]
  - [0.013396282658808734, 0.0]
  - [1.3865777827891422e-08, 0.0]
  arclength: 3.402794197009847
  newton_iterations: 4
- parameter: 7.347114651967013
  piece: 0
  frequency_hz: 7.34711465197
  initial_state: [1.0379301095867355, -1.0186462001281822, 24.04732962170157, 29.224392660588038]
  metrics:
    stroke_amplitude_deg: 65.92399962788369
    mean_lift_N: 0.017746632201909626
    mean_lift_gf: 1.8096528582043436
    mean_drag_N: 0.01139328972906203
    lift_to_drag: 1.557638980832856
    lift_coefficient: 1.4351846778188342
    aero_power_W: 0.04279500148501951
    damping_power_W: 0.0008249527785572235
    input_power_W: 0.04362240886029088
    rotation_amplitude_deg: 66.67591605603631
    alpha_midstroke_deg: 24.882106882692522
    flip_phase_deg: -12.280870512573426
    flip_duration: 0.16562500000000002
    floquet_multipliers:
    - [-0.15318235196234553, 0.18474762658083335]
    - [-0.15318235196234553, -0.18474762658083335]
    - [0.003417165460513053, 0.0]
    - [6.828636383038316e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.626916940808132e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004699101577667255, crank_torque_rms_N_m: 0.0027739343339587925, negative_torque_fraction: 0.2708333333333333,
    input_power_mean_W: 0.08724481777194372, input_power_peak_W: 0.21692595518343374}
  stable: true
  collocation_multipliers:
  - [-0.15318235196234553, 0.18474762658083335]
  - [-0.15318235196234553, -0.18474762658083335]
  - [0.003417165460513053, 0.0]
  - [6.828636383038316e-08, 0.0]
  arclength: 3.418814306989877
  newton_iterations: 4
- parameter: 7.36103031107079
  piece: 0
  frequency_hz: 7.36103031107
  initial_state: [1.0387584279039472, -1.0184376398933421, 24.309513083464818, 28.268211913803036]
  metrics:
    stroke_amplitude_deg: 66.08987734716783
    mean_lift_N: 0.017909604586722867
    mean_lift_gf: 1.8262714165105176
    mean_drag_N: 0.0114873070431847
    lift_to_drag: 1.5590777298277625
    lift_coefficient: 1.4356595517232245
    aero_power_W: 0.043375097462207315
    damping_power_W: 0.0008279421897898075
    input_power_W: 0.0442054959048856
    rotation_amplitude_deg: 66.68497004082933
    alpha_midstroke_deg: 24.874894828828396
    flip_phase_deg: -12.309776497182083
    flip_duration: 0.167125
    floquet_multipliers:
    - [-0.11724418679589517, 0.22710706799628852]
    - [-0.11724418679589517, -0.22710706799628852]
    - [-0.00013051345899922406, 0.0]
    - [-1.6080043390904179e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.556442334146498e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004737571200742272, crank_torque_rms_N_m: 0.00279798061412471, negative_torque_fraction: 0.26944444444444443,
    input_power_mean_W: 0.08841099195110431, input_power_peak_W: 0.219116067223752}
  stable: true
  collocation_multipliers:
  - [-0.11724418679589517, 0.22710706799628852]
  - [-0.11724418679589517, -0.22710706799628852]
  - [-0.00013051345899922406, 0.0]
  - [-1.6080043390904179e-06, 0.0]
  arclength: 3.4396404499639157
  newton_iterations: 4
- parameter: 7.378996381033544
  piece: 0
  frequency_hz: 7.37899638103
  initial_state: [1.0404203439548692, -1.0224089728887453, 24.680727107308073, 27.051521046231528]
  metrics:
    stroke_amplitude_deg: 66.35749055941504
    mean_lift_N: 0.01813062746469564
    mean_lift_gf: 1.8488094777213053
    mean_drag_N: 0.01160630978441368
    lift_to_drag: 1.562135407504251
    lift_coefficient: 1.4346663199212204
    aero_power_W: 0.04416216142328826
    damping_power_W: 0.0008354355604082604
    input_power_W: 0.045000061352936715
    rotation_amplitude_deg: 66.70392868591048
    alpha_midstroke_deg: 24.911610167685872
    flip_phase_deg: -12.406411279286896
    flip_duration: 0.167625
    floquet_multipliers:
    - [-0.09260207336117916, 0.2588940408610811]
    - [-0.09260207336117916, -0.2588940408610811]
    - [0.0008659764766833088, 0.0]
    - [1.990584816091029e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.476368622855783e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0047931933019461, crank_torque_rms_N_m: 0.002832081420112627, negative_torque_fraction: 0.26666666666666666,
    input_power_mean_W: 0.09000012262716864, input_power_peak_W: 0.22222970484941607}
  stable: true
  collocation_multipliers:
  - [-0.09260207336117916, 0.2588940408610811]
  - [-0.09260207336117916, -0.2588940408610811]
  - [0.0008659764766833088, 0.0]
  - [1.990584816091029e-07, 0.0]
  arclength: 3.4667144358301663
  newton_iterations: 3
- parameter: 7.402012575051249
  piece: 0
  frequency_hz: 7.40201257505
  initial_state: [1.0431173151006614, -1.0311512373742304, 25.188575611988526, 25.602503228029448]
  metrics:
    stroke_amplitude_deg: 66.75105079036936
    mean_lift_N: 0.018426229343573363
    mean_lift_gf: 1.8789524805691407
    mean_drag_N: 0.011757495292356385
    lift_to_drag: 1.5671900252048037
    lift_coefficient: 1.431967604188942
    aero_power_W: 0.04521182535536804
    damping_power_W: 0.0008481606888941869
    input_power_W: 0.0460624653896514
    rotation_amplitude_deg: 66.73161677395235
    alpha_midstroke_deg: 24.85119209198412
    flip_phase_deg: -12.564836062626974
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.07170228684685917, 0.28169775884275744]
    - [-0.07170228684685917, -0.28169775884275744]
    - [0.001284154236273266, 0.0]
    - [1.0203889621114329e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.382572053407225e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0048702078788157525, crank_torque_rms_N_m: 0.0028787940528884376, negative_torque_fraction: 0.26666666666666666,
    input_power_mean_W: 0.0921249303550733, input_power_peak_W: 0.22650468318339984}
  stable: true
  collocation_multipliers:
  - [-0.07170228684685917, 0.28169775884275744]
  - [-0.07170228684685917, -0.28169775884275744]
  - [0.001284154236273266, 0.0]
  - [1.0203889621114329e-07, 0.0]
  arclength: 3.5019106174562915
  newton_iterations: 3
- parameter: 7.431777093952321
  piece: 0
  frequency_hz: 7.43177709395
  initial_state: [1.0471945562254137, -1.0457135445895887, 25.882070548534283, 23.946476844804266]
  metrics:
    stroke_amplitude_deg: 67.31384943584186
    mean_lift_N: 0.018824734187026078
    mean_lift_gf: 1.919588665551037
    mean_drag_N: 0.011952864588123856
    lift_to_drag: 1.5749140340575751
    lift_coefficient: 1.427076384573644
    aero_power_W: 0.04662338387482714
    damping_power_W: 0.0008675593115371943
    input_power_W: 0.04749344702005836
    rotation_amplitude_deg: 66.77045077195133
    alpha_midstroke_deg: 24.88573483843165
    flip_phase_deg: -12.783122996374958
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.0501864479160531, 0.30037748622170846]
    - [-0.0501864479160531, -0.30037748622170846]
    - [0.0008915824840920766, 0.0]
    - [1.2931042637197015e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2719561352714646e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.004976276774190153, crank_torque_rms_N_m: 0.0029427058080979222, negative_torque_fraction: 0.2638888888888889,
    input_power_mean_W: 0.09498689381208685, input_power_peak_W: 0.2323684016664704}
  stable: true
  collocation_multipliers:
  - [-0.0501864479160531, 0.30037748622170846]
  - [-0.0501864479160531, -0.30037748622170846]
  - [0.0008915824840920766, 0.0]
  - [1.2931042637197015e-07, 0.0]
  arclength: 3.5476656535702547
  newton_iterations: 3
- parameter: 7.470957715480087
  piece: 0
  frequency_hz: 7.47095771548
  initial_state: [1.053116487689539, -1.0668473922881963, 26.840441754672263, 22.206201043369944]
  metrics:
    stroke_amplitude_deg: 68.11185870473453
    mean_lift_N: 0.019373089771760534
    mean_lift_gf: 1.9755053735741088
    mean_drag_N: 0.01221441750560909
    lift_to_drag: 1.5860838032484192
    lift_coefficient: 1.419428240342426
    aero_power_W: 0.04857125082274663
    damping_power_W: 0.0008956974065508644
    input_power_W: 0.049466516723156315
    rotation_amplitude_deg: 66.82311679006756
    alpha_midstroke_deg: 24.816465730710302
    flip_phase_deg: -13.045069364881689
    flip_duration: 0.15912500000000002
    floquet_multipliers:
    - [-0.029811963844479768, 0.3140651331990046]
    - [-0.029811963844479768, -0.3140651331990046]
    - [4.4159847124386875e-05, 0.0]
    - [2.0155965573034194e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.723196411741522e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005124722446754247, crank_torque_rms_N_m: 0.003031444126474927, negative_torque_fraction: 0.2611111111111111,
    input_power_mean_W: 0.0989330330574909, input_power_peak_W: 0.24056170646968653}
  stable: true
  collocation_multipliers:
  - [-0.029811963844479768, 0.3140651331990046]
  - [-0.029811963844479768, -0.3140651331990046]
  - [4.4159847124386875e-05, 0.0]
  - [2.0155965573034194e-06, 0.0]
  arclength: 3.6071472005184066
  newton_iterations: 6
- parameter: 7.51570918980345
  piece: 0
  frequency_hz: 7.5157091898
  initial_state: [1.0583117768560872, -1.0711654416552674, 27.828747442177946, 21.733782410993026]
  metrics:
    stroke_amplitude_deg: 68.88794262979057
    mean_lift_N: 0.019992379407962266
    mean_lift_gf: 2.0386553418305198
    mean_drag_N: 0.012526957126444157
    lift_to_drag: 1.595948577628541
    lift_coefficient: 1.4149812743867172
    aero_power_W: 0.05074678335328257
    damping_power_W: 0.0009162909295750547
    input_power_W: 0.05166413127375266
    rotation_amplitude_deg: 66.8634680187904
    alpha_midstroke_deg: 24.81328526421885
    flip_phase_deg: -13.08800626620958
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.12832247853321543, 0.22584532060263798]
    - [-0.12832247853321543, -0.22584532060263798]
    - [0.01545454451035218, 0.0]
    - [5.549640913682816e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0458892252335313e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005286776084230734, crank_torque_rms_N_m: 0.003126242762886085, negative_torque_fraction: 0.25555555555555554,
    input_power_mean_W: 0.10332826246355495, input_power_peak_W: 0.2496552782386761}
  stable: true
  collocation_multipliers:
  - [-0.12832247853321543, 0.22584532060263798]
  - [-0.12832247853321543, -0.22584532060263798]
  - [0.01545454451035218, 0.0]
  - [5.549640913682816e-09, 0.0]
  arclength: 3.6666287474665586
  newton_iterations: 8
- parameter: 7.5279794790087395
  piece: 0
  frequency_hz: 7.52797947901
  initial_state: [1.0585987525599219, -1.0678784691376875, 28.068672644339347, 21.139378052146]
  metrics:
    stroke_amplitude_deg: 69.02231743518848
    mean_lift_N: 0.02014916138020865
    mean_lift_gf: 2.0546426537307494
    mean_drag_N: 0.012617966259668673
    lift_to_drag: 1.5968628355436525
    lift_coefficient: 1.4159033846273945
    aero_power_W: 0.051318648750290505
    damping_power_W: 0.0009175831055548843
    input_power_W: 0.05223728504590358
    rotation_amplitude_deg: 66.8711827929194
    alpha_midstroke_deg: 24.811401435857757
    flip_phase_deg: -13.065077950449838
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.09900991815832083, 0.22664984432284693]
    - [-0.09900991815832083, -0.22664984432284693]
    - [0.0013572909973355292, 0.0]
    - [8.320596406987858e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0161653831479568e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005322952795891388, crank_torque_rms_N_m: 0.0031487385940200878, negative_torque_fraction: 0.25555555555555554,
    input_power_mean_W: 0.1044745701602086, input_power_peak_W: 0.25177401742446925}
  stable: true
  collocation_multipliers:
  - [-0.09900991815832083, 0.22664984432284693]
  - [-0.09900991815832083, -0.22664984432284693]
  - [0.0013572909973355292, 0.0]
  - [8.320596406987858e-08, 0.0]
  arclength: 3.6844732115510044
  newton_iterations: 6
- parameter: 7.54002199399447
  piece: 0
  frequency_hz: 7.54002199399
  initial_state: [1.0591242701635353, -1.0678009980892174, 28.32839938421945, 20.364696508259136]
  metrics:
    stroke_amplitude_deg: 69.18302505467318
    mean_lift_N: 0.0203079538620829
    mean_lift_gf: 2.070834980557367
    mean_drag_N: 0.01270520402603605
    lift_to_drag: 1.5983965169285728
    lift_coefficient: 1.415905987397164
    aero_power_W: 0.05191005199614064
    damping_power_W: 0.0009212647046959059
    input_power_W: 0.05283237242922622
    rotation_amplitude_deg: 66.88046777945473
    alpha_midstroke_deg: 24.82221736478649
    flip_phase_deg: -13.09500906095749
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.0700863877132695, 0.2489915435654987]
    - [-0.0700863877132695, -0.2489915435654987]
    - [-0.0002021099341465719, 0.0]
    - [-5.565536119162132e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9982604246798775e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005362065221933897, crank_torque_rms_N_m: 0.003172858282857683, negative_torque_fraction: 0.25277777777777777,
    input_power_mean_W: 0.10566474509358438, input_power_peak_W: 0.25402974561240177}
  stable: true
  collocation_multipliers:
  - [-0.0700863877132695, 0.2489915435654987]
  - [-0.0700863877132695, -0.2489915435654987]
  - [-0.0002021099341465719, 0.0]
  - [-5.565536119162132e-07, 0.0]
  arclength: 3.70231767563545
  newton_iterations: 3
- parameter: 7.555545294221381
  piece: 0
  frequency_hz: 7.55554529422
  initial_state: [1.0601192780512463, -1.0701338359015473, 28.684117299363663, 19.294967386127922]
  metrics:
    stroke_amplitude_deg: 69.42348601964095
    mean_lift_N: 0.020519908792573333
    mean_lift_gf: 2.092448368461537
    mean_drag_N: 0.012816157240137358
    lift_to_drag: 1.6010968348850727
    lift_coefficient: 1.4149579558610927
    aero_power_W: 0.05270546330219395
    damping_power_W: 0.0009284300578205493
    input_power_W: 0.053634957980827735
    rotation_amplitude_deg: 66.89698007279597
    alpha_midstroke_deg: 24.838215477591056
    flip_phase_deg: -13.172573651208538
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.04821075615146014, 0.26679563539711404]
    - [-0.04821075615146014, -0.26679563539711404]
    - [0.0009867612052733858, 0.0]
    - [1.041206271023241e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.984938281512795e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005417239760807135, crank_torque_rms_N_m: 0.0032062081225564714, negative_torque_fraction: 0.25277777777777777,
    input_power_mean_W: 0.10726991593249238, input_power_peak_W: 0.2571720336627868}
  stable: true
  collocation_multipliers:
  - [-0.04821075615146014, 0.26679563539711404]
  - [-0.04821075615146014, -0.26679563539711404]
  - [0.0009867612052733858, 0.0]
  - [1.041206271023241e-07, 0.0]
  arclength: 3.7255154789452294
  newton_iterations: 3
- parameter: 7.575534535691082
  piece: 0
  frequency_hz: 7.57553453569
  initial_state: [1.0617214223835438, -1.0755556253079797, 29.165256045904478, 17.91089709140629]
  metrics:
    stroke_amplitude_deg: 69.76755697851387
    mean_lift_N: 0.02080200666548039
    mean_lift_gf: 2.1212143459265285
    mean_drag_N: 0.012958259921211218
    lift_to_drag: 1.605308644213089
    lift_coefficient: 1.412811450339453
    aero_power_W: 0.053768338815504614
    damping_power_W: 0.0009399743934790886
    input_power_W: 0.05470939350367515
    rotation_amplitude_deg: 66.92134347592746
    alpha_midstroke_deg: 24.785263342470024
    flip_phase_deg: -13.300141717745493
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.02922554192484439, 0.2807425468966032]
    - [-0.02922554192484439, -0.2807425468966032]
    - [0.0017816737976756257, 0.0]
    - [4.974203819080276e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.974605496909654e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005493445432058246, crank_torque_rms_N_m: 0.0032516040807450304, negative_torque_fraction: 0.25,
    input_power_mean_W: 0.1094187866905195, input_power_peak_W: 0.2614796925688758}
  stable: true
  collocation_multipliers:
  - [-0.02922554192484439, 0.2807425468966032]
  - [-0.02922554192484439, -0.2807425468966032]
  - [0.0017816737976756257, 0.0]
  - [4.974203819080276e-08, 0.0]
  arclength: 3.7556726232479423
  newton_iterations: 3
- parameter: 7.601451711163944
  piece: 0
  frequency_hz: 7.60145171116
  initial_state: [1.064134630906542, -1.08503828891572, 29.817024852904325, 16.197254193069867]
  metrics:
    stroke_amplitude_deg: 70.25180477254199
    mean_lift_N: 0.021180201146785246
    mean_lift_gf: 2.1597794503510626
    mean_drag_N: 0.013142683238288098
    lift_to_drag: 1.6115583677069643
    lift_coefficient: 1.4090765843029918
    aero_power_W: 0.05519742847177672
    damping_power_W: 0.0009572801984774415
    input_power_W: 0.05615581458431372
    rotation_amplitude_deg: 66.95374773907389
    alpha_midstroke_deg: 24.79905261471447
    flip_phase_deg: -13.480917089755586
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.010509927825629282, 0.2918351149456903]
    - [-0.010509927825629282, -0.2918351149456903]
    - [0.0016527194822570923, 0.0]
    - [4.5203340014725086e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9693669618079192e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005597919717859998, crank_torque_rms_N_m: 0.0033134142827517445, negative_torque_fraction: 0.24722222222222223,
    input_power_mean_W: 0.11231162909673541, input_power_peak_W: 0.2673640893056879}
  stable: true
  collocation_multipliers:
  - [-0.010509927825629282, 0.2918351149456903]
  - [-0.010509927825629282, -0.2918351149456903]
  - [0.0016527194822570923, 0.0]
  - [4.5203340014725086e-08, 0.0]
  arclength: 3.7948769108414693
  newton_iterations: 3
- parameter: 7.635522104335038
  piece: 0
  frequency_hz: 7.63552210434
  initial_state: [1.067626771284081, -1.099523139549828, 30.707359218414044, 14.25415660014452]
  metrics:
    stroke_amplitude_deg: 70.92966765706959
    mean_lift_N: 0.02169510043835691
    mean_lift_gf: 2.21228456591771
    mean_drag_N: 0.01338737307519895
    lift_to_drag: 1.6205644166702584
    lift_coefficient: 1.4032689276797214
    aero_power_W: 0.05714710954834034
    damping_power_W: 0.0009820999550017421
    input_power_W: 0.05813034640360092
    rotation_amplitude_deg: 66.99926464311245
    alpha_midstroke_deg: 25.009172813581248
    flip_phase_deg: -13.707534827763878
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.007118645217861428, 0.29986771921005]
    - [0.007118645217861428, -0.29986771921005]
    - [0.00043404023725995925, 0.0]
    - [1.25845223238276e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9557775399226963e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005742083448698996, crank_torque_rms_N_m: 0.003398314556430868, negative_torque_fraction: 0.24444444444444444,
    input_power_mean_W: 0.11626069259013518, input_power_peak_W: 0.2754787519994954}
  stable: true
  collocation_multipliers:
  - [0.007118645217861428, 0.29986771921005]
  - [0.007118645217861428, -0.29986771921005]
  - [0.00043404023725995925, 0.0]
  - [1.25845223238276e-07, 0.0]
  arclength: 3.8458424847130543
  newton_iterations: 4
- parameter: 7.690525355857132
  piece: 0
  frequency_hz: 7.69052535586
  initial_state: [1.0709166049287098, -1.1018667544955565, 32.02971713068441, 14.078656152240882]
  metrics:
    stroke_amplitude_deg: 71.8272910786527
    mean_lift_N: 0.022515553430307
    mean_lift_gf: 2.2959474877054853
    mean_drag_N: 0.013808625870727249
    lift_to_drag: 1.6305426507381497
    lift_coefficient: 1.3999231828723777
    aero_power_W: 0.06021646609402519
    damping_power_W: 0.0010059996962854434
    input_power_W: 0.06122361243920112
    rotation_amplitude_deg: 67.04371198186922
    alpha_midstroke_deg: 24.982743308413024
    flip_phase_deg: -13.730231312002678
    flip_duration: 0.153875
    floquet_multipliers:
    - [-0.07238324287762296, 0.2371724671385111]
    - [-0.07238324287762296, -0.2371724671385111]
    - [0.006565361013311373, 0.0]
    - [9.535688085769519e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8728866932267718e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005958048681682603, crank_torque_rms_N_m: 0.003525229209534805, negative_torque_fraction: 0.2388888888888889,
    input_power_mean_W: 0.12244722494450543, input_power_peak_W: 0.28789884604131805}
  stable: true
  collocation_multipliers:
  - [-0.07238324287762296, 0.2371724671385111]
  - [-0.07238324287762296, -0.2371724671385111]
  - [0.006565361013311373, 0.0]
  - [9.535688085769519e-09, 0.0]
  arclength: 3.912097730746115
  newton_iterations: 9
- parameter: 7.722422723861392
  piece: 0
  frequency_hz: 7.72242272386
  initial_state: [1.0714404123922805, -1.1009832639522021, 32.79335164811027, 12.237986228381967]
  metrics:
    stroke_amplitude_deg: 72.28509099560038
    mean_lift_N: 0.022978888169770326
    mean_lift_gf: 2.343194482292151
    mean_drag_N: 0.014053211732475635
    lift_to_drag: 1.6351342744426387
    lift_coefficient: 1.3990620499155746
    aero_power_W: 0.06202668300489605
    damping_power_W: 0.0010184618029424274
    input_power_W: 0.06304790634261412
    rotation_amplitude_deg: 67.07598485074
    alpha_midstroke_deg: 24.97956593917314
    flip_phase_deg: -13.824425264420665
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.010566353997177324, 0.26563630147291284]
    - [-0.010566353997177324, -0.26563630147291284]
    - [0.001186856826851186, 0.0]
    - [4.3868060409780616e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.380057857332072e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006076925050988432, crank_torque_rms_N_m: 0.003597821455954351, negative_torque_fraction: 0.2361111111111111,
    input_power_mean_W: 0.1260958129221437, input_power_peak_W: 0.29486099013494543}
  stable: true
  collocation_multipliers:
  - [-0.010566353997177324, 0.26563630147291284]
  - [-0.010566353997177324, -0.26563630147291284]
  - [0.001186856826851186, 0.0]
  - [4.3868060409780616e-08, 0.0]
  arclength: 3.9518508783659514
  newton_iterations: 8
- parameter: 7.7386679873058775
  piece: 0
  frequency_hz: 7.73866798731
  initial_state: [1.0720195609127592, -1.103481008147261, 33.21137445495722, 11.105041327108578]
  metrics:
    stroke_amplitude_deg: 72.56022083336316
    mean_lift_N: 0.023225691882488946
    mean_lift_gf: 2.368361457020384
    mean_drag_N: 0.014176340614734113
    lift_to_drag: 1.6383418340237559
    lift_coefficient: 1.3974993380736398
    aero_power_W: 0.06300853723986702
    damping_power_W: 0.00102809141567873
    input_power_W: 0.06403941671554488
    rotation_amplitude_deg: 67.09180211731571
    alpha_midstroke_deg: 24.932658395334578
    flip_phase_deg: -13.919733796611432
    flip_duration: 0.154125
    floquet_multipliers:
    - [0.004082340762030779, 0.27275016280708764]
    - [0.004082340762030779, -0.27275016280708764]
    - [0.0022229374069303383, 0.0]
    - [2.236414642905531e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3536623881364435e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006144588180188626, crank_torque_rms_N_m: 0.003638264517942317, negative_torque_fraction: 0.23472222222222222,
    input_power_mean_W: 0.12807883334458262, input_power_peak_W: 0.29877129117990037}
  stable: true
  collocation_multipliers:
  - [0.004082340762030779, 0.27275016280708764]
  - [0.004082340762030779, -0.27275016280708764]
  - [0.0022229374069303383, 0.0]
  - [2.236414642905531e-08, 0.0]
  arclength: 3.9757027669378533
  newton_iterations: 4
- parameter: 7.759765207613952
  piece: 0
  frequency_hz: 7.75976520761
  initial_state: [1.0729882308881717, -1.1082634769137634, 33.76990352869416, 9.600225480764202]
  metrics:
    stroke_amplitude_deg: 72.94417945289995
    mean_lift_N: 0.023554206805952393
    mean_lift_gf: 2.4018606563864715
    mean_drag_N: 0.014334608150051536
    lift_to_drag: 1.6431706091573708
    lift_coefficient: 1.3947700301699004
    aero_power_W: 0.06431762163619993
    damping_power_W: 0.0010422896833794494
    input_power_W: 0.06536492309644393
    rotation_amplitude_deg: 67.12078025924933
    alpha_midstroke_deg: 24.93728856428852
    flip_phase_deg: -14.061193055223004
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.01953088276011524, 0.27910056489864205]
    - [0.01953088276011524, -0.27910056489864205]
    - [0.0025092556836652695, 0.0]
    - [1.7974066956445348e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.667379730795378e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006236758498326847, crank_torque_rms_N_m: 0.0036928929594318475, negative_torque_fraction: 0.23333333333333334,
    input_power_mean_W: 0.13072984597944234, input_power_peak_W: 0.3040796639011027}
  stable: true
  collocation_multipliers:
  - [0.01953088276011524, 0.27910056489864205]
  - [0.01953088276011524, -0.27910056489864205]
  - [0.0025092556836652695, 0.0]
  - [1.7974066956445348e-08, 0.0]
  arclength: 4.006710222081326
  newton_iterations: 6
- parameter: 7.780869065717976
  piece: 0
  frequency_hz: 7.78086906572
  initial_state: [1.0739148188880434, -1.1138710399643745, 34.34850865612432, 8.184295560165216]
  metrics:
    stroke_amplitude_deg: 73.34280988415456
    mean_lift_N: 0.02389157547543449
    mean_lift_gf: 2.4362626865886403
    mean_drag_N: 0.014497182187789734
    lift_to_drag: 1.6480151222461141
    lift_coefficient: 1.391829563720984
    aero_power_W: 0.06567772974846468
    damping_power_W: 0.0010576490782721317
    input_power_W: 0.06673846613299449
    rotation_amplitude_deg: 67.14493071413007
    alpha_midstroke_deg: 24.960362088437034
    flip_phase_deg: -14.199307769847907
    flip_duration: 0.151
    floquet_multipliers:
    - [0.03072683144463831, 0.2828522059526391]
    - [0.03072683144463831, -0.2828522059526391]
    - [0.0018720342470257252, 0.0]
    - [2.1239912326347397e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6259772460449025e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006332859432579584, crank_torque_rms_N_m: 0.0037495763455096492, negative_torque_fraction: 0.23055555555555557,
    input_power_mean_W: 0.13347693202507743, input_power_peak_W: 0.309604898844143}
  stable: true
  collocation_multipliers:
  - [0.03072683144463831, 0.2828522059526391]
  - [0.03072683144463831, -0.2828522059526391]
  - [0.0018720342470257252, 0.0]
  - [2.1239912326347397e-08, 0.0]
  arclength: 4.037717677224798
  newton_iterations: 6
- parameter: 7.802298964429813
  piece: 0
  frequency_hz: 7.80229896443
  initial_state: [1.0749296474872518, -1.120241380176961, 34.942726837957196, 6.919731902395282]
  metrics:
    stroke_amplitude_deg: 73.75592076180875
    mean_lift_N: 0.024239324199547597
    mean_lift_gf: 2.4717231877906927
    mean_drag_N: 0.0146622883885831
    lift_to_drag: 1.6531746994160696
    lift_coefficient: 1.3886542436584797
    aero_power_W: 0.06707676832149272
    damping_power_W: 0.0010734217368966188
    input_power_W: 0.06815328511433719
    rotation_amplitude_deg: 67.1749839914452
    alpha_midstroke_deg: 24.908143427259176
    flip_phase_deg: -14.326480979512256
    flip_duration: 0.149125
    floquet_multipliers:
    - [0.03720041659725379, 0.28451288879168435]
    - [0.03720041659725379, -0.28451288879168435]
    - [0.0004777310284929043, 0.0]
    - [6.246550707185503e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.541315862704233e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006432117659248132, crank_torque_rms_N_m: 0.003808007343029201, negative_torque_fraction: 0.22777777777777777,
    input_power_mean_W: 0.13630657062285334, input_power_peak_W: 0.31532357070975076}
  stable: true
  collocation_multipliers:
  - [0.03720041659725379, 0.28451288879168435]
  - [0.03720041659725379, -0.28451288879168435]
  - [0.0004777310284929043, 0.0]
  - [6.246550707185503e-08, 0.0]
  arclength: 4.06872513236827
  newton_iterations: 3
- parameter: 7.833021703052389
  piece: 0
  frequency_hz: 7.83302170305
  initial_state: [1.0758455947745216, -1.1262366762489362, 35.76982270220766, 6.878552824385423]
  metrics:
    stroke_amplitude_deg: 74.29794996110846
    mean_lift_N: 0.02473859310007455
    mean_lift_gf: 2.5226344470409923
    mean_drag_N: 0.014908710771155274
    lift_to_drag: 1.659338186903304
    lift_coefficient: 1.3857192408017132
    aero_power_W: 0.06905565603827493
    damping_power_W: 0.0010911575827491106
    input_power_W: 0.07014990641898985
    rotation_amplitude_deg: 67.20461042923799
    alpha_midstroke_deg: 24.9089622444207
    flip_phase_deg: -14.387561281246713
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [-0.012952998826023042, 0.268083079682485]
    - [-0.012952998826023042, -0.268083079682485]
    - [0.015215307760805416, 0.0]
    - [1.5574369651943243e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.408841185531522e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006569587159251518, crank_torque_rms_N_m: 0.003888799419561826, negative_torque_fraction: 0.225,
    input_power_mean_W: 0.14029981303937886, input_power_peak_W: 0.3233309490663016}
  stable: true
  collocation_multipliers:
  - [-0.012952998826023042, 0.268083079682485]
  - [-0.012952998826023042, -0.268083079682485]
  - [0.015215307760805416, 0.0]
  - [1.5574369651943243e-09, 0.0]
  arclength: 4.109034824054784
  newton_iterations: 3
- parameter: 7.853573863340439
  piece: 0
  frequency_hz: 7.85357386334
  initial_state: [1.0751654927164682, -1.1217527888681813, 36.257607067467596, 8.035021296349978]
  metrics:
    stroke_amplitude_deg: 74.54098498803118
    mean_lift_N: 0.025052214351439193
    mean_lift_gf: 2.5546149145160877
    mean_drag_N: 0.015082871895285772
    lift_to_drag: 1.6609711018807625
    lift_coefficient: 1.3868636658125453
    aero_power_W: 0.07027562000885991
    damping_power_W: 0.001094310101185055
    input_power_W: 0.07137300551839729
    rotation_amplitude_deg: 67.2147818257875
    alpha_midstroke_deg: 24.92167079905742
    flip_phase_deg: -14.305961042783952
    flip_duration: 0.149625
    floquet_multipliers:
    - [-0.03089261410479889, 0.24412691711363743]
    - [-0.03089261410479889, -0.24412691711363743]
    - [0.0064390427899901495, 0.0]
    - [4.976204949878578e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.308923702994736e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006645554606016904, crank_torque_rms_N_m: 0.003934911453755865, negative_torque_fraction: 0.2222222222222222,
    input_power_mean_W: 0.14274601074122556, input_power_peak_W: 0.3279279483709033}
  stable: true
  collocation_multipliers:
  - [-0.03089261410479889, 0.24412691711363743]
  - [-0.03089261410479889, -0.24412691711363743]
  - [0.0064390427899901495, 0.0]
  - [4.976204949878578e-09, 0.0]
  arclength: 4.135236123651018
  newton_iterations: 5
- parameter: 7.88035392340528
  piece: 0
  frequency_hz: 7.88035392341
  initial_state: [1.0744158369161876, -1.1192246218245712, 36.94265820696322, 7.151651409540481]
  metrics:
    stroke_amplitude_deg: 74.91846983327534
    mean_lift_N: 0.025468140165072924
    mean_lift_gf: 2.597027544071923
    mean_drag_N: 0.015300081527978132
    lift_to_drag: 1.6645754546144877
    lift_coefficient: 1.386246808603196
    aero_power_W: 0.07197890593895723
    damping_power_W: 0.0011052826076006846
    input_power_W: 0.07308726478611038
    rotation_amplitude_deg: 67.23604753183
    alpha_midstroke_deg: 24.931554691443022
    flip_phase_deg: -14.369771664765668
    flip_duration: 0.150375
    floquet_multipliers:
    - [0.015442431852884495, 0.25627896037441034]
    - [0.015442431852884495, -0.25627896037441034]
    - [0.0007406188028782065, 0.0]
    - [4.847806466270741e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.208995317412604e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006754624520550646, crank_torque_rms_N_m: 0.004001234839153335, negative_torque_fraction: 0.21944444444444444,
    input_power_mean_W: 0.14617452913941326, input_power_peak_W: 0.33444661414599347}
  stable: true
  collocation_multipliers:
  - [0.015442431852884495, 0.25627896037441034]
  - [0.015442431852884495, -0.25627896037441034]
  - [0.0007406188028782065, 0.0]
  - [4.847806466270741e-08, 0.0]
  arclength: 4.169297813126122
  newton_iterations: 4
- parameter: 7.9134478051868555
  piece: 0
  frequency_hz: 7.91344780519
  initial_state: [1.0738935242808518, -1.1206819361280842, 37.844008057238426, 5.143006491223739]
  metrics:
    stroke_amplitude_deg: 75.46348138099597
    mean_lift_N: 0.026002767801527635
    mean_lift_gf: 2.651544390951817
    mean_drag_N: 0.015564259511579982
    lift_to_drag: 1.6706716938368502
    lift_coefficient: 1.383333808009649
    aero_power_W: 0.07422105094217311
    damping_power_W: 0.0011255353736078317
    input_power_W: 0.07534966919473828
    rotation_amplitude_deg: 67.27727882636617
    alpha_midstroke_deg: 24.919633075294737
    flip_phase_deg: -14.549341724017143
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.04072062176192822, 0.2642413435626169]
    - [0.04072062176192822, -0.2642413435626169]
    - [0.0031676621440701815, 0.0]
    - [9.991071388592441e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.091429982740628e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006904693390728338, crank_torque_rms_N_m: 0.004090663066603058, negative_torque_fraction: 0.21666666666666667,
    input_power_mean_W: 0.15069933882003173, input_power_peak_W: 0.34331281012629444}
  stable: true
  collocation_multipliers:
  - [0.04072062176192822, 0.2642413435626169]
  - [0.04072062176192822, -0.2642413435626169]
  - [0.0031676621440701815, 0.0]
  - [9.991071388592441e-09, 0.0]
  arclength: 4.213578009443758
  newton_iterations: 4
- parameter: 7.956039570324292
  piece: 0
  frequency_hz: 7.95603957032
  initial_state: [1.0733038633859286, -1.126204137032993, 39.05469111982689, 2.334226096991191]
  metrics:
    stroke_amplitude_deg: 76.22111703962497
    mean_lift_N: 0.02671558077661039
    mean_lift_gf: 2.7242310857031087
    mean_drag_N: 0.01590604728356656
    lift_to_drag: 1.6795864051159821
    lift_coefficient: 1.3782649238387281
    aero_power_W: 0.077247434972416
    damping_power_W: 0.0011558913685441765
    input_power_W: 0.0784064303656077
    rotation_amplitude_deg: 67.32947694954122
    alpha_midstroke_deg: 24.884060222396524
    flip_phase_deg: -14.805677635925994
    flip_duration: 0.146125
    floquet_multipliers:
    - [0.0599921269828548, 0.26704560619913814]
    - [0.0599921269828548, -0.26704560619913814]
    - [0.0019200695471391005, 0.0]
    - [9.910248469753172e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.958890403563665e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007110420782507932, crank_torque_rms_N_m: 0.004212357452268619, negative_torque_fraction: 0.2111111111111111,
    input_power_mean_W: 0.15681286046466592, input_power_peak_W: 0.3554447509342835}
  stable: true
  collocation_multipliers:
  - [0.0599921269828548, 0.26704560619913814]
  - [0.0599921269828548, -0.26704560619913814]
  - [0.0019200695471391005, 0.0]
  - [9.910248469753172e-09, 0.0]
  arclength: 4.271142264656684
  newton_iterations: 4
- parameter: 8.019900320998929
  piece: 0
  frequency_hz: 8.019900321
  initial_state: [1.0704559939495746, -1.1324680209905407, 40.814801810144886, 3.80851371297058]
  metrics:
    stroke_amplitude_deg: 77.19971691708763
    mean_lift_N: 0.027788625873858167
    mean_lift_gf: 2.8336512339951123
    mean_drag_N: 0.016450365720271226
    lift_to_drag: 1.689240613028754
    lift_coefficient: 1.3753406720999222
    aero_power_W: 0.08171426325883538
    damping_power_W: 0.001186661480187267
    input_power_W: 0.0829040198305666
    rotation_amplitude_deg: 67.38159572084514
    alpha_midstroke_deg: 24.887868045993475
    flip_phase_deg: -14.845788486753632
    flip_duration: 0.145625
    floquet_multipliers:
    - [0.002067889531685286, 0.2431474165101635]
    - [0.002067889531685286, -0.2431474165101635]
    - [0.008946243232418034, 0.0]
    - [1.5902302022627814e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.733343148229245e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007401766030165663, crank_torque_rms_N_m: 0.004385703882450407, negative_torque_fraction: 0.20555555555555555,
    input_power_mean_W: 0.16580803979137274, input_power_peak_W: 0.3729788381565848}
  stable: true
  collocation_multipliers:
  - [0.002067889531685286, 0.2431474165101635]
  - [0.002067889531685286, -0.2431474165101635]
  - [0.008946243232418034, 0.0]
  - [1.5902302022627814e-09, 0.0]
  arclength: 4.345975796433489
  newton_iterations: 8
- parameter: 8.05718336194141
  piece: 0
  frequency_hz: 8.05718336194
  initial_state: [1.0675239583219578, -1.129220305919134, 41.82766641631658, 4.05162281283278]
  metrics:
    stroke_amplitude_deg: 77.71903951694554
    mean_lift_N: 0.028402846856001192
    mean_lift_gf: 2.8962843433793592
    mean_drag_N: 0.016765479690417737
    lift_to_drag: 1.6941267044231823
    lift_coefficient: 1.3742099833438142
    aero_power_W: 0.08436188857394039
    damping_power_W: 0.0012038289679750732
    input_power_W: 0.08556794204553794
    rotation_amplitude_deg: 67.41822037887245
    alpha_midstroke_deg: 24.875473673360833
    flip_phase_deg: -14.93793924442665
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.050180077552945554, 0.24753508732217747]
    - [0.050180077552945554, -0.24753508732217747]
    - [0.0016271138131704133, 0.0]
    - [1.360564932062023e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.599692793002059e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007568079579873362, crank_torque_rms_N_m: 0.004486357057553607, negative_torque_fraction: 0.2,
    input_power_mean_W: 0.17113588423216505, input_power_peak_W: 0.38313233436667715}
  stable: true
  collocation_multipliers:
  - [0.050180077552945554, 0.24753508732217747]
  - [0.050180077552945554, -0.24753508732217747]
  - [0.0016271138131704133, 0.0]
  - [1.360564932062023e-08, 0.0]
  arclength: 4.390875915499572
  newton_iterations: 8
- parameter: 8.077740315008834
  piece: 0
  frequency_hz: 8.07774031501
  initial_state: [1.0659918936603057, -1.128666650539181, 42.41058712749237, 3.287163979719813]
  metrics:
    stroke_amplitude_deg: 78.0410267203134
    mean_lift_N: 0.028749950363069342
    mean_lift_gf: 2.931679050753248
    mean_drag_N: 0.01693455078586691
    lift_to_drag: 1.6977096544576327
    lift_coefficient: 1.372536640697683
    aero_power_W: 0.08588942441816652
    damping_power_W: 0.0012165292670550721
    input_power_W: 0.08711112865104086
    rotation_amplitude_deg: 67.43938264644844
    alpha_midstroke_deg: 24.86994295083927
    flip_phase_deg: -15.042288627210237
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.06312579549267325, 0.24929135447618547]
    - [0.06312579549267325, -0.24929135447618547]
    - [0.003498096295094095, 0.0]
    - [5.485818210752834e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.940648341262182e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007667730159261801, crank_torque_rms_N_m: 0.004545566302021129, negative_torque_fraction: 0.19722222222222222,
    input_power_mean_W: 0.17422225760797558, input_power_peak_W: 0.38916751078428286}
  stable: true
  collocation_multipliers:
  - [0.06312579549267325, 0.24929135447618547]
  - [0.06312579549267325, -0.24929135447618547]
  - [0.003498096295094095, 0.0]
  - [5.485818210752834e-09, 0.0]
  arclength: 4.417815986939221
  newton_iterations: 7
- parameter: 8.089917485473611
  piece: 0
  frequency_hz: 8.08991748547
  initial_state: [1.0650552075403263, -1.1286067546267888, 42.76294082167917, 2.74207448979357]
  metrics:
    stroke_amplitude_deg: 78.23749684571122
    mean_lift_N: 0.028958623479065814
    mean_lift_gf: 2.952957786712671
    mean_drag_N: 0.017035648263896978
    lift_to_drag: 1.6998838571019783
    lift_coefficient: 1.3714260903894582
    aero_power_W: 0.0868177330598579
    damping_power_W: 0.0012247002699646702
    input_power_W: 0.08804762038375154
    rotation_amplitude_deg: 67.45318060812994
    alpha_midstroke_deg: 24.816537697909016
    flip_phase_deg: -15.108407538654747
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [0.06873663021106868, 0.24991760283972744]
    - [0.06873663021106868, -0.24991760283972744]
    - [0.003898284066557608, 0.0]
    - [4.966718127238367e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.891191501093783e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007728432945418806, crank_torque_rms_N_m: 0.004581578841437508, negative_torque_fraction: 0.19722222222222222,
    input_power_mean_W: 0.17609524046536407, input_power_peak_W: 0.3928397296735287}
  stable: true
  collocation_multipliers:
  - [0.06873663021106868, 0.24991760283972744]
  - [0.06873663021106868, -0.24991760283972744]
  - [0.003898284066557608, 0.0]
  - [4.966718127238367e-09, 0.0]
  arclength: 4.433980029803011
  newton_iterations: 3
- parameter: 8.105796195345802
  piece: 0
  frequency_hz: 8.10579619535
  initial_state: [1.0638046394210674, -1.1287702904146728, 43.2268926253068, 1.972700260267841]
  metrics:
    stroke_amplitude_deg: 78.49797325585344
    mean_lift_N: 0.029232989176330607
    mean_lift_gf: 2.9809353016912614
    mean_drag_N: 0.01716764579188858
    lift_to_drag: 1.7027954520207247
    lift_coefficient: 1.3698643048408403
    aero_power_W: 0.08804397059716634
    damping_power_W: 0.0012357429091993085
    input_power_W: 0.08928491683067863
    rotation_amplitude_deg: 67.47289860387549
    alpha_midstroke_deg: 24.85228414991947
    flip_phase_deg: -15.196284178761736
    flip_duration: 0.144
    floquet_multipliers:
    - [0.07497626266005619, 0.25024032432015586]
    - [0.07497626266005619, -0.25024032432015586]
    - [0.003775909189821944, 0.0]
    - [4.816395304507935e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8277752812883454e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007808815874068071, crank_torque_rms_N_m: 0.004629202617670783, negative_torque_fraction: 0.19444444444444445,
    input_power_mean_W: 0.1785698335588142, input_power_peak_W: 0.3977047069512786}
  stable: true
  collocation_multipliers:
  - [0.07497626266005619, 0.25024032432015586]
  - [0.07497626266005619, -0.25024032432015586]
  - [0.003775909189821944, 0.0]
  - [4.816395304507935e-09, 0.0]
  arclength: 4.454993285525937
  newton_iterations: 3
- parameter: 8.126614291258946
  piece: 0
  frequency_hz: 8.12661429126
  initial_state: [1.0620838475292238, -1.1293186194002611, 43.84190372553467, 0.9071720778062098]
  metrics:
    stroke_amplitude_deg: 78.84336590149961
    mean_lift_N: 0.029596378592280596
    mean_lift_gf: 3.0179907095981395
    mean_drag_N: 0.01734160392798417
    lift_to_drag: 1.706669043716359
    lift_coefficient: 1.3677336666849478
    aero_power_W: 0.08967452461026429
    damping_power_W: 0.0012505578907231467
    input_power_W: 0.09093030503127107
    rotation_amplitude_deg: 67.49658696679768
    alpha_midstroke_deg: 24.856056227675587
    flip_phase_deg: -15.307611467593047
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.0811894776158388, 0.2497098858862936]
    - [0.0811894776158388, -0.2497098858862936]
    - [0.0024777955053669454, 0.0]
    - [5.328895623031951e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.743443048871586e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007916216293494522, crank_torque_rms_N_m: 0.004692502734518789, negative_torque_fraction: 0.19166666666666668,
    input_power_mean_W: 0.18186061025754177, input_power_peak_W: 0.4042101062878884}
  stable: true
  collocation_multipliers:
  - [0.0811894776158388, 0.2497098858862936]
  - [0.0811894776158388, -0.2497098858862936]
  - [0.0024777955053669454, 0.0]
  - [5.328895623031951e-09, 0.0]
  arclength: 4.482310517965741
  newton_iterations: 3
- parameter: 8.154441479135281
  piece: 0
  frequency_hz: 8.15444147914
  initial_state: [1.0595579036609508, -1.1305107861386532, 44.671756103234905, -0.5591150214739298]
  metrics:
    stroke_amplitude_deg: 79.29808532871935
    mean_lift_N: 0.030087128894095337
    mean_lift_gf: 3.06803331352657
    mean_drag_N: 0.017578099744007276
    lift_to_drag: 1.7116257918807543
    lift_coefficient: 1.3651471742263985
    aero_power_W: 0.0918720694256539
    damping_power_W: 0.0012695498547379432
    input_power_W: 0.09314686342513655
    rotation_amplitude_deg: 67.53007925214395
    alpha_midstroke_deg: 24.83556372806507
    flip_phase_deg: -15.422154848080519
    flip_duration: 0.141375
    floquet_multipliers:
    - [0.07966549456358818, 0.24787312646029017]
    - [0.07966549456358818, -0.24787312646029017]
    - [-0.00014997488763229835, 0.0]
    - [-8.239347480679064e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.629974592668165e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008060061039417579, crank_torque_rms_N_m: 0.004777311826933226, negative_torque_fraction: 0.18888888888888888,
    input_power_mean_W: 0.18629372664979682, input_power_peak_W: 0.4129642145407792}
  stable: true
  collocation_multipliers:
  - [0.07966549456358818, 0.24787312646029017]
  - [0.07966549456358818, -0.24787312646029017]
  - [-0.00014997488763229835, 0.0]
  - [-8.239347480679064e-08, 0.0]
  arclength: 4.517822920137488
  newton_iterations: 3
- parameter: 8.194655197113304
  piece: 0
  frequency_hz: 8.19465519711
  initial_state: [1.0546545510154774, -1.1328925438635715, 45.854419600790976, -2.508881474952334]
  metrics:
    stroke_amplitude_deg: 79.82231975585137
    mean_lift_N: 0.030784750308213916
    mean_lift_gf: 3.1391709001763
    mean_drag_N: 0.017941115803139288
    lift_to_drag: 1.7158771308319232
    lift_coefficient: 1.365017274525307
    aero_power_W: 0.094888940483337
    damping_power_W: 0.0012846304070325658
    input_power_W: 0.09617882294244251
    rotation_amplitude_deg: 67.5574721468866
    alpha_midstroke_deg: 24.785411492494713
    flip_phase_deg: -15.357562409433887
    flip_duration: 0.142375
    floquet_multipliers:
    - [0.0331133334596139, 0.23697284196448737]
    - [0.0331133334596139, -0.23697284196448737]
    - [0.011694809933658358, 0.0]
    - [5.44800082566629e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.460715687991897e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008246357596126123, crank_torque_rms_N_m: 0.0048889438383032165, negative_torque_fraction: 0.18472222222222223,
    input_power_mean_W: 0.19235764586382126, input_power_peak_W: 0.4245928892909368}
  stable: true
  collocation_multipliers:
  - [0.0331133334596139, 0.23697284196448737]
  - [0.0331133334596139, -0.23697284196448737]
  - [0.011694809933658358, 0.0]
  - [5.44800082566629e-10, 0.0]
  arclength: 4.563989042960758
  newton_iterations: 6
- parameter: 8.233622414742353
  piece: 0
  frequency_hz: 8.23362241474
  initial_state: [1.0491883250063905, -1.1348706484410338, 46.98712123760352, -2.556716903414811]
  metrics:
    stroke_amplitude_deg: 80.32681289479686
    mean_lift_N: 0.0314511409748355
    mean_lift_gf: 3.20712383686942
    mean_drag_N: 0.01828116165167749
    lift_to_drag: 1.7204126069280463
    lift_coefficient: 1.364099378094844
    aero_power_W: 0.09789233676320967
    damping_power_W: 0.0013024925124226268
    input_power_W: 0.09920010226757767
    rotation_amplitude_deg: 67.59132058274292
    alpha_midstroke_deg: 24.80113306560867
    flip_phase_deg: -15.426413797397077
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.07203878281686746, 0.23327399737025056]
    - [0.07203878281686746, -0.23327399737025056]
    - [0.0011093725341475317, 0.0]
    - [1.2253968937476503e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3155105940760676e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00843028080903779, crank_torque_rms_N_m: 0.004999862898357107, negative_torque_fraction: 0.17916666666666667,
    input_power_mean_W: 0.1984002047146673, input_power_peak_W: 0.4361268816625317}
  stable: true
  collocation_multipliers:
  - [0.07203878281686746, 0.23327399737025056]
  - [0.07203878281686746, -0.23327399737025056]
  - [0.0011093725341475317, 0.0]
  - [1.2253968937476503e-08, 0.0]
  arclength: 4.610155165784028
  newton_iterations: 4
- parameter: 8.282424879367928
  piece: 0
  frequency_hz: 8.28242487937
  initial_state: [1.042034952228475, -1.1356676263538448, 48.385122742868724, 1.340443280218812]
  metrics:
    stroke_amplitude_deg: 81.03080332380618
    mean_lift_N: 0.032305011941039095
    mean_lift_gf: 3.2941944436723136
    mean_drag_N: 0.018697759565918803
    lift_to_drag: 1.7277477457739272
    lift_coefficient: 1.3607150148259126
    aero_power_W: 0.10187338930897404
    damping_power_W: 0.0013333537634095843
    input_power_W: 0.10321206298895128
    rotation_amplitude_deg: 67.64419480968895
    alpha_midstroke_deg: 24.75433457676778
    flip_phase_deg: -15.645267327637443
    flip_duration: 0.14125000000000001
    floquet_multipliers:
    - [0.09295974415213548, 0.23178128969416056]
    - [0.09295974415213548, -0.23178128969416056]
    - [0.004527534415940798, 0.0]
    - [7.773136574722441e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1543554247384544e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008681769651043785, crank_torque_rms_N_m: 0.0051489325249638755, negative_torque_fraction: 0.1736111111111111,
    input_power_mean_W: 0.2064241257874375, input_power_peak_W: 0.45179938214828924}
  stable: true
  collocation_multipliers:
  - [0.09295974415213548, 0.23178128969416056]
  - [0.09295974415213548, -0.23178128969416056]
  - [0.004527534415940798, 0.0]
  - [7.773136574722441e-11, 0.0]
  arclength: 4.670171125454279
  newton_iterations: 4
- parameter: 8.346668815612043
  piece: 0
  frequency_hz: 8.34666881561
  initial_state: [1.03153574223937, -1.1352170348353188, 50.274051217829246, 4.4535058169893755]
  metrics:
    stroke_amplitude_deg: 81.97385746063163
    mean_lift_N: 0.0334521818061115
    mean_lift_gf: 3.411173214717717
    mean_drag_N: 0.01925082985015223
    lift_to_drag: 1.7377007675254565
    lift_coefficient: 1.3556884992832183
    aero_power_W: 0.10729839452136361
    damping_power_W: 0.00137673817454405
    input_power_W: 0.10868053329635304
    rotation_amplitude_deg: 67.71319797619337
    alpha_midstroke_deg: 24.731413588946417
    flip_phase_deg: -15.918205096908476
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.10076032477400691, 0.22878142635250304]
    - [0.10076032477400691, -0.22878142635250304]
    - [-0.00014550163863985378, 0.0]
    - [-5.428718891699646e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.96924360009199e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009025780122644019, crank_torque_rms_N_m: 0.005351540232744995, negative_torque_fraction: 0.16527777777777777,
    input_power_mean_W: 0.21736106661796967, input_power_peak_W: 0.47334500595892415}
  stable: true
  collocation_multipliers:
  - [0.10076032477400691, 0.22878142635250304]
  - [0.10076032477400691, -0.22878142635250304]
  - [-0.00014550163863985378, 0.0]
  - [-5.428718891699646e-08, 0.0]
  arclength: 4.748191873025605
  newton_iterations: 5
- parameter: 8.391796012940194
  piece: 0
  frequency_hz: 8.39179601294
  initial_state: [1.0227667576016637, -1.1347549247882873, 51.5991744395211, 5.088416060478868]
  metrics:
    stroke_amplitude_deg: 82.5233323269049
    mean_lift_N: 0.03425730422925405
    mean_lift_gf: 3.4932728535487705
    mean_drag_N: 0.019663889295303338
    lift_to_drag: 1.7421428545896211
    lift_coefficient: 1.355196918137153
    aero_power_W: 0.11098969015270782
    damping_power_W: 0.001396061745572297
    input_power_W: 0.11239117368442468
    rotation_amplitude_deg: 67.74522279629254
    alpha_midstroke_deg: 24.753364599985744
    flip_phase_deg: -15.879215693807335
    flip_duration: 0.139
    floquet_multipliers:
    - [0.06373117951944154, 0.2261316860035126]
    - [0.06373117951944154, -0.2261316860035126]
    - [0.016047671003241584, 0.0]
    - [1.464443455845889e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8240319651670854e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009248734198443265, crank_torque_rms_N_m: 0.005484679469065874, negative_torque_fraction: 0.1597222222222222,
    input_power_mean_W: 0.22478234742945635, input_power_peak_W: 0.48765994485276115}
  stable: true
  collocation_multipliers:
  - [0.06373117951944154, 0.2261316860035126]
  - [0.06373117951944154, -0.2261316860035126]
  - [0.016047671003241584, 0.0]
  - [1.464443455845889e-11, 0.0]
  arclength: 4.798905358946967
  newton_iterations: 5
- parameter: 8.449813097194655
  piece: 0
  frequency_hz: 8.44981309719
  initial_state: [1.0101578673569303, -1.1347698144839706, 53.31974142973195, 5.310770314242951]
  metrics:
    stroke_amplitude_deg: 83.20671445480052
    mean_lift_N: 0.03527456452085243
    mean_lift_gf: 3.597004534764923
    mean_drag_N: 0.020178069407640054
    lift_to_drag: 1.7481635040613137
    lift_coefficient: 1.3538273370253533
    aero_power_W: 0.11583057338851281
    damping_power_W: 0.0014240822778155875
    input_power_W: 0.11726011574056107
    rotation_amplitude_deg: 67.79443789952093
    alpha_midstroke_deg: 24.70095583932426
    flip_phase_deg: -15.97124458062394
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.09946083843515227, 0.2153647800562021]
    - [0.09946083843515227, -0.2153647800562021]
    - [0.001662720302439822, 0.0]
    - [5.140822661834524e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.65637800047075e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00953907871098335, crank_torque_rms_N_m: 0.005658265181292717, negative_torque_fraction: 0.1527777777777778,
    input_power_mean_W: 0.23452023152237986, input_power_peak_W: 0.5064463010781473}
  stable: true
  collocation_multipliers:
  - [0.09946083843515227, 0.2153647800562021]
  - [0.09946083843515227, -0.2153647800562021]
  - [0.001662720302439822, 0.0]
  - [5.140822661834524e-09, 0.0]
  arclength: 4.864832890644737
  newton_iterations: 4
- parameter: 8.522938828643229
  piece: 0
  frequency_hz: 8.52293882864
  initial_state: [0.9928797812980926, -1.1354654661945973, 55.538615523351496, 5.531884397677276]
  metrics:
    stroke_amplitude_deg: 84.12881216318141
    mean_lift_N: 0.036571958815844366
    mean_lift_gf: 3.7293019344877574
    mean_drag_N: 0.020808851846982137
    lift_to_drag: 1.7575193040335053
    lift_coefficient: 1.3495610525002448
    aero_power_W: 0.12225258934000396
    damping_power_W: 0.0014702480733515572
    input_power_W: 0.12372838885173341
    rotation_amplitude_deg: 67.8685435461931
    alpha_midstroke_deg: 24.705206077203158
    flip_phase_deg: -16.254933253350313
    flip_duration: 0.1375
    floquet_multipliers:
    - [0.11807492120666847, 0.20986955265274002]
    - [0.11807492120666847, -0.20986955265274002]
    - [0.004349082421505344, 0.0]
    - [1.7053823638120045e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.486794364182301e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009933078349883915, crank_torque_rms_N_m: 0.00589009268125776, negative_torque_fraction: 0.14305555555555555,
    input_power_mean_W: 0.24745677770874225, input_power_peak_W: 0.5319283052821503}
  stable: true
  collocation_multipliers:
  - [0.11807492120666847, 0.20986955265274002]
  - [0.11807492120666847, -0.20986955265274002]
  - [0.004349082421505344, 0.0]
  - [1.7053823638120045e-09, 0.0]
  arclength: 4.950538681851839
  newton_iterations: 5
- parameter: 8.62112907615638
  piece: 0
  frequency_hz: 8.62112907616
  initial_state: [0.9664955991800781, -1.1367589930901343, 58.5459942801609, 3.8223962498181407]
  metrics:
    stroke_amplitude_deg: 85.28430060033116
    mean_lift_N: 0.03832887361237532
    mean_lift_gf: 3.9084573847721003
    mean_drag_N: 0.0216726535919172
    lift_to_drag: 1.768536254677648
    lift_coefficient: 1.345154436864558
    aero_power_W: 0.13100647199633803
    damping_power_W: 0.0015281577551230763
    input_power_W: 0.13254029989158617
    rotation_amplitude_deg: 67.95505168377424
    alpha_midstroke_deg: 24.662123000371224
    flip_phase_deg: -16.475713829840927
    flip_duration: 0.13562500000000002
    floquet_multipliers:
    - [0.10376861823195971, 0.20847693458307123]
    - [0.10376861823195971, -0.20847693458307123]
    - [0.017463747180604082, 0.0]
    - [-4.780031132453581e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.278049868381691e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010462166759925931, crank_torque_rms_N_m: 0.006201173644222714, negative_torque_fraction: 0.13194444444444445,
    input_power_mean_W: 0.2650805997230797, input_power_peak_W: 0.5667162345159052}
  stable: true
  collocation_multipliers:
  - [0.10376861823195971, 0.20847693458307123]
  - [0.10376861823195971, -0.20847693458307123]
  - [0.017463747180604082, 0.0]
  - [-4.780031132453581e-11, 0.0]
  arclength: 5.061956210421071
  newton_iterations: 5
- parameter: 8.68607611703464
  piece: 0
  frequency_hz: 8.68607611703
  initial_state: [0.9466503417888767, -1.1373308652115626, 60.51796361764991, 0.47237281737960596]
  metrics:
    stroke_amplitude_deg: 85.91406269286496
    mean_lift_N: 0.03947131106694254
    mean_lift_gf: 4.024953584245643
    mean_drag_N: 0.022256079781361474
    lift_to_drag: 1.7735069003481059
    lift_coefficient: 1.344678152541136
    aero_power_W: 0.13667352722137255
    damping_power_W: 0.0015566174706421166
    input_power_W: 0.13823586922155337
    rotation_amplitude_deg: 68.00044527872113
    alpha_midstroke_deg: 24.644448000456574
    flip_phase_deg: -16.477311792504366
    flip_duration: 0.136625
    floquet_multipliers:
    - [0.11515572213032582, 0.19597570485533372]
    - [0.11515572213032582, -0.19597570485533372]
    - [4.3879135557547105e-05, 0.0]
    - [9.753392763724915e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.141131799540771e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010790452880946495, crank_torque_rms_N_m: 0.006396548507761086, negative_torque_fraction: 0.12361111111111112,
    input_power_mean_W: 0.2764717388886223, input_power_peak_W: 0.5889021932985741}
  stable: true
  collocation_multipliers:
  - [0.11515572213032582, 0.19597570485533372]
  - [0.11515572213032582, -0.19597570485533372]
  - [4.3879135557547105e-05, 0.0]
  - [9.753392763724915e-08, 0.0]
  arclength: 5.134377603991072
  newton_iterations: 5
- parameter: 8.768919266783264
  piece: 0
  frequency_hz: 8.76891926678
  initial_state: [0.9191722851157438, -1.1365465409556417, 63.06824823175139, -5.549079551462979]
  metrics:
    stroke_amplitude_deg: 86.738855424323
    mean_lift_N: 0.04091220525110871
    mean_lift_gf: 4.171883900323628
    mean_drag_N: 0.022966098071842786
    lift_to_drag: 1.781417336246093
    lift_coefficient: 1.3416707236788326
    aero_power_W: 0.14416405356199224
    damping_power_W: 0.0016036641201538956
    input_power_W: 0.14577356111988998
    rotation_amplitude_deg: 68.0742336823519
    alpha_midstroke_deg: 24.63992677975627
    flip_phase_deg: -16.69324831862658
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.1332105532257154, 0.1870857404572872]
    - [0.1332105532257154, -0.1870857404572872]
    - [0.003507373102853098, 0.0]
    - [1.485866849446008e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.008571718321782e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01123224421807308, crank_torque_rms_N_m: 0.006655447329261854, negative_torque_fraction: 0.1125,
    input_power_mean_W: 0.291547122179912, input_power_peak_W: 0.6188600920561349}
  stable: true
  collocation_multipliers:
  - [0.1332105532257154, 0.1870857404572872]
  - [0.1332105532257154, -0.1870857404572872]
  - [0.003507373102853098, 0.0]
  - [1.485866849446008e-09, 0.0]
  arclength: 5.228525415632073
  newton_iterations: 5
- parameter: 8.877222879839202
  piece: 0
  frequency_hz: 8.87722287984
  initial_state: [0.8794897301324215, -1.1341276478918767, 66.23429267814882, -1.8876236377917057]
  metrics:
    stroke_amplitude_deg: 87.76046612360462
    mean_lift_N: 0.042775534236564904
    mean_lift_gf: 4.361890577981768
    mean_drag_N: 0.023876725063118664
    lift_to_drag: 1.7915159689399114
    lift_coefficient: 1.3370754761486299
    aero_power_W: 0.15413382875608392
    damping_power_W: 0.0016694169001107984
    input_power_W: 0.15580588486902044
    rotation_amplitude_deg: 68.17232027490047
    alpha_midstroke_deg: 24.855171335461012
    flip_phase_deg: -17.01291049216242
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.1457576071415547, 0.17720092794296993]
    - [0.1457576071415547, -0.17720092794296993]
    - [0.0025822333058830634, 0.0]
    - [1.8394465157860455e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.693910873743097e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011819389112633142, crank_torque_rms_N_m: 0.00699665711671395, negative_torque_fraction: 0.09861111111111111,
    input_power_mean_W: 0.3116117700681079, input_power_peak_W: 0.6592528602508843}
  stable: true
  collocation_multipliers:
  - [0.1457576071415547, 0.17720092794296993]
  - [0.1457576071415547, -0.17720092794296993]
  - [0.0025822333058830634, 0.0]
  - [1.8394465157860455e-09, 0.0]
  arclength: 5.350917570765374
  newton_iterations: 8
- parameter: 8.941683097016504
  piece: 0
  frequency_hz: 8.94168309702
  initial_state: [0.8539015438332137, -1.1348035406804855, 68.03985033972029, 5.078857740947671]
  metrics:
    stroke_amplitude_deg: 88.31069315178698
    mean_lift_N: 0.043869350413633795
    mean_lift_gf: 4.473428786959237
    mean_drag_N: 0.02441315011898387
    lift_to_drag: 1.7969557472028415
    lift_coefficient: 1.334776770473804
    aero_power_W: 0.16005775664013192
    damping_power_W: 0.001707075137575887
    input_power_W: 0.1617674599087533
    rotation_amplitude_deg: 68.22727017123151
    alpha_midstroke_deg: 24.81319448775981
    flip_phase_deg: -17.16103551563656
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.14871851071671843, 0.17231101946112087]
    - [0.14871851071671843, -0.17231101946112087]
    - [2.4694763867592036e-07, 1.4746783744082942e-06]
    - [2.4694763867592036e-07, -1.4746783744082942e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6246351688883368e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012163981488021766, crank_torque_rms_N_m: 0.007196527951293132, negative_torque_fraction: 0.09027777777777778,
    input_power_mean_W: 0.3235349200034598, input_power_peak_W: 0.683399871539693}
  stable: true
  collocation_multipliers:
  - [0.14871851071671843, 0.17231101946112087]
  - [0.14871851071671843, -0.17231101946112087]
  - [2.4694763867592036e-07, 1.4746783744082942e-06]
  - [2.4694763867592036e-07, -1.4746783744082942e-06]
  arclength: 5.424352863845355
  newton_iterations: 5
- parameter: 9.027514433595861
  piece: 0
  frequency_hz: 9.0275144336
  initial_state: [0.817595501222872, -1.1382947687901042, 70.51021559680296, 5.6048504049828765]
  metrics:
    stroke_amplitude_deg: 88.94726390937831
    mean_lift_N: 0.04530456400653721
    mean_lift_gf: 4.619779843936228
    mean_drag_N: 0.02513138467663314
    lift_to_drag: 1.80270862865192
    lift_coefficient: 1.3330700054644975
    aero_power_W: 0.16781921119045973
    damping_power_W: 0.001751403474730441
    input_power_W: 0.16957323389361625
    rotation_amplitude_deg: 68.29031786398585
    alpha_midstroke_deg: 24.794433503719336
    flip_phase_deg: -17.24495485114113
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.14307292037591274, 0.17018677127164655]
    - [0.14307292037591274, -0.17018677127164655]
    - [0.013748349354761361, 0.0]
    - [-4.730405832305336e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5446001505928236e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01260574913065218, crank_torque_rms_N_m: 0.007453654546403245, negative_torque_fraction: 0.07916666666666666,
    input_power_mean_W: 0.339146468181835, input_power_peak_W: 0.7150175798033267}
  stable: true
  collocation_multipliers:
  - [0.14307292037591274, 0.17018677127164655]
  - [0.14307292037591274, -0.17018677127164655]
  - [0.013748349354761361, 0.0]
  - [-4.730405832305336e-11, 0.0]
  arclength: 5.5198187448493305
  newton_iterations: 6
- parameter: 9.113404263427654
  piece: 0
  frequency_hz: 9.11340426343
  initial_state: [0.7786905976588866, -1.1379676188127843, 73.05521142238719, -7.087235173129289]
  metrics:
    stroke_amplitude_deg: 89.4918862162527
    mean_lift_N: 0.04669897921882061
    mean_lift_gf: 4.761970623895072
    mean_drag_N: 0.025835533670676796
    lift_to_drag: 1.807548464610341
    lift_coefficient: 1.3319605552563243
    aero_power_W: 0.175457090650988
    damping_power_W: 0.0017929192894999
    input_power_W: 0.177252618420694
    rotation_amplitude_deg: 68.34604005105946
    alpha_midstroke_deg: 24.82003160130272
    flip_phase_deg: -17.304190725208496
    flip_duration: 0.133125
    floquet_multipliers:
    - [0.14966104750911935, 0.15968381188075487]
    - [0.14966104750911935, -0.15968381188075487]
    - [0.0036455875460837195, 0.0]
    - [6.196150001931465e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.471617304925427e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013034001683537745, crank_torque_rms_N_m: 0.007702339088290427, negative_torque_fraction: 0.06527777777777778,
    input_power_mean_W: 0.3545052373472982, input_power_peak_W: 0.7463426784282866}
  stable: true
  collocation_multipliers:
  - [0.14966104750911935, 0.15968381188075487]
  - [0.14966104750911935, -0.15968381188075487]
  - [0.0036455875460837195, 0.0]
  - [6.196150001931465e-10, 0.0]
  arclength: 5.615284625853306
  newton_iterations: 7
- parameter: 9.163117428090203
  piece: 0
  frequency_hz: 9.16311742809
  initial_state: [0.7550489060337955, -1.1355479862157807, 74.39842968358339, -7.061899145647649]
  metrics:
    stroke_amplitude_deg: 89.78199927694492
    mean_lift_N: 0.047483481129060694
    mean_lift_gf: 4.841967555593469
    mean_drag_N: 0.02622838850228339
    lift_to_drag: 1.8103850003947775
    lift_coefficient: 1.3310368316146381
    aero_power_W: 0.17985580225019648
    damping_power_W: 0.0018182468936628698
    input_power_W: 0.18167665627937302
    rotation_amplitude_deg: 68.3848270467736
    alpha_midstroke_deg: 24.781537558210573
    flip_phase_deg: -17.370861461020073
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1557923515852236, 0.15344971075511635]
    - [0.1557923515852236, -0.15344971075511635]
    - [0.0006206573206104951, 0.0]
    - [2.4486691459908956e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.435041555175951e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013280894548354724, crank_torque_rms_N_m: 0.007844472170849255, negative_torque_fraction: 0.059722222222222225,
    input_power_mean_W: 0.36335331218902034, input_power_peak_W: 0.7646284427772303}
  stable: true
  collocation_multipliers:
  - [0.1557923515852236, 0.15344971075511635]
  - [0.1557923515852236, -0.15344971075511635]
  - [0.0006206573206104951, 0.0]
  - [2.4486691459908956e-09, 0.0]
  arclength: 5.672564154455691
  newton_iterations: 5
- parameter: 9.228181032520789
  piece: 0
  frequency_hz: 9.22818103252
  initial_state: [0.7229496171281209, -1.1348204509914368, 76.00004584323989, 4.145079659522606]
  metrics:
    stroke_amplitude_deg: 90.13063547540014
    mean_lift_N: 0.04848581073774583
    mean_lift_gf: 4.944176730865874
    mean_drag_N: 0.026728393349778005
    lift_to_drag: 1.8140189012950354
    lift_coefficient: 1.3296892434822958
    aero_power_W: 0.1855650519136838
    damping_power_W: 0.0018521898660097862
    input_power_W: 0.1874198528935138
    rotation_amplitude_deg: 68.43097077370099
    alpha_midstroke_deg: 24.801788184511185
    flip_phase_deg: -17.47451860481569
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1623646163589914, 0.14611708442479374]
    - [0.1623646163589914, -0.14611708442479374]
    - [3.1708023181762772e-06, 0.0]
    - [7.424139853238955e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3931895580358108e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013600297391564011, crank_torque_rms_N_m: 0.008027583291756953, negative_torque_fraction: 0.05138888888888889,
    input_power_mean_W: 0.3748397054952483, input_power_peak_W: 0.7885774955352511}
  stable: true
  collocation_multipliers:
  - [0.1623646163589914, 0.14611708442479374]
  - [0.1623646163589914, -0.14611708442479374]
  - [3.1708023181762772e-06, 0.0]
  - [7.424139853238955e-07, 0.0]
  arclength: 5.747027541638792
  newton_iterations: 6
- parameter: 9.293329092301548
  piece: 0
  frequency_hz: 9.2933290923
  initial_state: [0.6895936562210787, -1.1386627700136238, 77.66497295520178, 9.460816144290837]
  metrics:
    stroke_amplitude_deg: 90.44110037312129
    mean_lift_N: 0.049459938092522374
    mean_lift_gf: 5.043510076582969
    mean_drag_N: 0.027214002610458757
    lift_to_drag: 1.8174444531549419
    lift_coefficient: 1.3282867218258878
    aero_power_W: 0.19119749198669045
    damping_power_W: 0.0018863773828276184
    input_power_W: 0.1930864914913338
    rotation_amplitude_deg: 68.47658382111722
    alpha_midstroke_deg: 24.79480061367382
    flip_phase_deg: -17.584691464194538
    flip_duration: 0.133125
    floquet_multipliers:
    - [0.1681297520536199, 0.13915257743495107]
    - [0.1681297520536199, -0.13915257743495107]
    - [0.0003381424910419226, 0.0]
    - [7.543830504947958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3580037606392959e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013913964484472066, crank_torque_rms_N_m: 0.008206482536725132, negative_torque_fraction: 0.043055555555555555,
    input_power_mean_W: 0.3861729834638412, input_power_peak_W: 0.8124601625355231}
  stable: true
  collocation_multipliers:
  - [0.1681297520536199, 0.13915257743495107]
  - [0.1681297520536199, -0.13915257743495107]
  - [0.0003381424910419226, 0.0]
  - [7.543830504947958e-09, 0.0]
  arclength: 5.821490928821892
  newton_iterations: 7
- parameter: 9.33027313411336
  piece: 0
  frequency_hz: 9.33027313411
  initial_state: [0.6701032848614714, -1.140413761404143, 78.70569630753226, 2.74334927017284]
  metrics:
    stroke_amplitude_deg: 90.5988647087261
    mean_lift_N: 0.04999855501200367
    mean_lift_gf: 5.0984337171208995
    mean_drag_N: 0.02748267279612009
    lift_to_drag: 1.8192755625669093
    lift_coefficient: 1.3275038773466237
    aero_power_W: 0.19434507426400094
    damping_power_W: 0.0019057327685437027
    input_power_W: 0.19625343768971154
    rotation_amplitude_deg: 68.49847056485632
    alpha_midstroke_deg: 24.751038934717574
    flip_phase_deg: -17.647476451852057
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1712262293019874, 0.13506621956296216]
    - [0.1712262293019874, -0.13506621956296216]
    - [0.0005725130910421026, 0.0]
    - [4.9183230983502935e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3404387703304645e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014088882182018656, crank_torque_rms_N_m: 0.008305637682049238, negative_torque_fraction: 0.0375,
    input_power_mean_W: 0.39250687558304664, input_power_peak_W: 0.8259443053341379}
  stable: true
  collocation_multipliers:
  - [0.1712262293019874, 0.13506621956296216]
  - [0.1712262293019874, -0.13506621956296216]
  - [0.0005725130910421026, 0.0]
  - [4.9183230983502935e-09, 0.0]
  arclength: 5.866168961131753
  newton_iterations: 4
- parameter: 9.379096381029894
  piece: 0
  frequency_hz: 9.37909638103
  initial_state: [0.6436237386348029, -1.1392644606237108, 80.06894379063995, -8.976796586485706]
  metrics:
    stroke_amplitude_deg: 90.78580920522714
    mean_lift_N: 0.050694191446245
    mean_lift_gf: 5.169368892154304
    mean_drag_N: 0.027828409199028157
    lift_to_drag: 1.821670476514891
    lift_coefficient: 1.326517049778476
    aero_power_W: 0.19844915456593018
    damping_power_W: 0.001931354585070194
    input_power_W: 0.20038132501984549
    rotation_amplitude_deg: 68.53197136693814
    alpha_midstroke_deg: 24.777503253902264
    flip_phase_deg: -17.73001505928344
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.17496910358427814, 0.1299331368848236]
    - [0.17496910358427814, -0.1299331368848236]
    - [0.0008534624479362593, 0.0]
    - [2.77239248528326e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.071581246556881e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014315519602656595, crank_torque_rms_N_m: 0.008433954327144805, negative_torque_fraction: 0.03194444444444444,
    input_power_mean_W: 0.40076264982750703, input_power_peak_W: 0.8436221677407502}
  stable: true
  collocation_multipliers:
  - [0.17496910358427814, 0.1299331368848236]
  - [0.17496910358427814, -0.1299331368848236]
  - [0.0008534624479362593, 0.0]
  - [2.77239248528326e-09, 0.0]
  arclength: 5.924250403134572
  newton_iterations: 7
- parameter: 9.40718683663292
  piece: 0
  frequency_hz: 9.40718683663
  initial_state: [0.62811441693916, -1.1371962172085988, 80.77211332434027, -10.997273592770009]
  metrics:
    stroke_amplitude_deg: 90.88272374832951
    mean_lift_N: 0.051085585029274044
    mean_lift_gf: 5.209279930381327
    mean_drag_N: 0.028024151493991283
    lift_to_drag: 1.8229128200447893
    lift_coefficient: 1.325954844660435
    aero_power_W: 0.2007728574220906
    damping_power_W: 0.0019459148663211066
    input_power_W: 0.20271955256657095
    rotation_amplitude_deg: 68.55025330285252
    alpha_midstroke_deg: 24.73565735376881
    flip_phase_deg: -17.77651180931184
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1770382194253856, 0.12689222096324737]
    - [0.1770382194253856, -0.12689222096324737]
    - [0.0009602328216716551, 0.0]
    - [2.31636624898047e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8490522959287915e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014443526009861384, crank_torque_rms_N_m: 0.008506132587271212, negative_torque_fraction: 0.02638888888888889,
    input_power_mean_W: 0.40543910507026276, input_power_peak_W: 0.8537149089741977}
  stable: true
  collocation_multipliers:
  - [0.1770382194253856, 0.12689222096324737]
  - [0.1770382194253856, -0.12689222096324737]
  - [0.0009602328216716551, 0.0]
  - [2.31636624898047e-09, 0.0]
  arclength: 5.959099268336263
  newton_iterations: 4
- parameter: 9.443808888816026
  piece: 0
  frequency_hz: 9.44380888882
  initial_state: [0.6075837460881542, -1.1348685985574454, 81.57534924146232, -5.545116530721053]
  metrics:
    stroke_amplitude_deg: 90.99700233454425
    mean_lift_N: 0.05158583132105369
    mean_lift_gf: 5.260290855802307
    mean_drag_N: 0.028274751692153495
    lift_to_drag: 1.8244486063999366
    lift_coefficient: 1.3252397490645507
    aero_power_W: 0.20376082316859734
    damping_power_W: 0.001964776584635756
    input_power_W: 0.20572633396794657
    rotation_amplitude_deg: 68.57738694119844
    alpha_midstroke_deg: 24.768488059296583
    flip_phase_deg: -17.83611835513392
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.17968290611059765, 0.12295576564718311]
    - [0.17968290611059765, -0.12295576564718311]
    - [0.001061752311240901, 0.0]
    - [2.424329000265589e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5688902791977486e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014607881557438529, crank_torque_rms_N_m: 0.008598400295471207, negative_torque_fraction: 0.022222222222222223,
    input_power_mean_W: 0.4114526675342899, input_power_peak_W: 0.8667908078689939}
  stable: true
  collocation_multipliers:
  - [0.17968290611059765, 0.12295576564718311]
  - [0.17968290611059765, -0.12295576564718311]
  - [0.001061752311240901, 0.0]
  - [2.424329000265589e-09, 0.0]
  arclength: 6.004402793098461
  newton_iterations: 4
- parameter: 9.49199816912923
  piece: 0
  frequency_hz: 9.49199816913
  initial_state: [0.5800763733316378, -1.1353246028516486, 82.54964929807663, 7.9290781127923395]
  metrics:
    stroke_amplitude_deg: 91.12625033114688
    mean_lift_N: 0.052226078640675994
    mean_lift_gf: 5.325577913015759
    mean_drag_N: 0.028596247332852886
    lift_to_drag: 1.8263263019366847
    lift_coefficient: 1.3243345137561167
    aero_power_W: 0.20761512508087604
    damping_power_W: 0.001989376539084125
    input_power_W: 0.20960517746324436
    rotation_amplitude_deg: 68.60758780982057
    alpha_midstroke_deg: 24.758185673470177
    flip_phase_deg: -17.91276099391591
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.18303622854782808, 0.11761397304739567]
    - [0.18303622854782808, -0.11761397304739567]
    - [0.0011026789161962874, 0.0]
    - [2.0887930570749568e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2243635027429368e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014818538603246473, crank_torque_rms_N_m: 0.008716477856140848, negative_torque_fraction: 0.015277777777777777,
    input_power_mean_W: 0.4192103552908433, input_power_peak_W: 0.8837773967848596}
  stable: true
  collocation_multipliers:
  - [0.18303622854782808, 0.11761397304739567]
  - [0.18303622854782808, -0.11761397304739567]
  - [0.0011026789161962874, 0.0]
  - [2.0887930570749568e-09, 0.0]
  arclength: 6.063297375289319
  newton_iterations: 5
- parameter: 9.557466664161762
  piece: 0
  frequency_hz: 9.55746666416
  initial_state: [0.5417952286523186, -1.141107678521521, 84.06486524581457, 9.42434051293917]
  metrics:
    stroke_amplitude_deg: 91.26272905141306
    mean_lift_N: 0.05306139664261431
    mean_lift_gf: 5.410756643972642
    mean_drag_N: 0.02901712496430978
    lift_to_drag: 1.8286235010490628
    lift_coefficient: 1.3231794929868026
    aero_power_W: 0.21269721320439106
    damping_power_W: 0.002022410555057915
    input_power_W: 0.21472022608330424
    rotation_amplitude_deg: 68.64771275624791
    alpha_midstroke_deg: 24.747124547626075
    flip_phase_deg: -18.0136128755932
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1874511271179867, 0.11014842104275914]
    - [0.1874511271179867, -0.11014842104275914]
    - [0.001019913888245938, 0.0]
    - [2.219112635061371e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8051565809834936e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01509527935901784, crank_torque_rms_N_m: 0.008870455276980533, negative_torque_fraction: 0.006944444444444444,
    input_power_mean_W: 0.429440451903049, input_power_peak_W: 0.9064916643945716}
  stable: true
  collocation_multipliers:
  - [0.1874511271179867, 0.11014842104275914]
  - [0.1874511271179867, -0.11014842104275914]
  - [0.001019913888245938, 0.0]
  - [2.219112635061371e-09, 0.0]
  arclength: 6.1398603321374345
  newton_iterations: 7
- parameter: 9.592681214284342
  piece: 0
  frequency_hz: 9.59268121428
  initial_state: [0.5207514909567291, -1.1421412584008166, 84.9944019715847, -2.666190765516287]
  metrics:
    stroke_amplitude_deg: 91.31778327317264
    mean_lift_N: 0.053493357333042064
    mean_lift_gf: 5.454804375912474
    mean_drag_N: 0.029235662533225633
    lift_to_drag: 1.8297296075383322
    lift_coefficient: 1.322579179582434
    aero_power_W: 0.2153502066181397
    damping_power_W: 0.002039944953215628
    input_power_W: 0.2173907161098235
    rotation_amplitude_deg: 68.66858518401926
    alpha_midstroke_deg: 24.733091531229064
    flip_phase_deg: -18.066538866653527
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.18976626686187348, 0.10600653871382174]
    - [0.18976626686187348, -0.10600653871382174]
    - [0.0009133515067549938, 0.0]
    - [2.4639427230906166e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5968839804888557e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015238821689789028, crank_torque_rms_N_m: 0.008950007516155278, negative_torque_fraction: 0.001388888888888889,
    input_power_mean_W: 0.43478143192651814, input_power_peak_W: 0.9184833075966575}
  stable: true
  collocation_multipliers:
  - [0.18976626686187348, 0.10600653871382174]
  - [0.18976626686187348, -0.10600653871382174]
  - [0.0009133515067549938, 0.0]
  - [2.4639427230906166e-09, 0.0]
  arclength: 6.185798106246303
  newton_iterations: 4
- parameter: 9.639979637687054
  piece: 0
  frequency_hz: 9.63997963769
  initial_state: [0.49197337203125135, -1.1385691095391854, 86.12660169868477, -14.73371934174297]
  metrics:
    stroke_amplitude_deg: 91.37116538849884
    mean_lift_N: 0.05405352305148472
    mean_lift_gf: 5.511925382417514
    mean_drag_N: 0.029519995756712814
    lift_to_drag: 1.8310816673878758
    lift_coefficient: 1.3218008142028634
    aero_power_W: 0.21881829330235925
    damping_power_W: 0.002063274157690997
    input_power_W: 0.22088208505665313
    rotation_amplitude_deg: 68.69618977370163
    alpha_midstroke_deg: 24.750050058155786
    flip_phase_deg: -18.136464695960125
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.19282317152610745, 0.10023164975578298]
    - [0.19282317152610745, -0.10023164975578298]
    - [0.0007087314949211218, 0.0]
    - [3.1036288307944304e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3433163570370874e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015426137265025399, crank_torque_rms_N_m: 0.009053088248812258, negative_torque_fraction: 0.004166666666666667,
    input_power_mean_W: 0.4417641703156636, input_power_peak_W: 0.9343577160352012}
  stable: true
  collocation_multipliers:
  - [0.19282317152610745, 0.10023164975578298]
  - [0.19282317152610745, -0.10023164975578298]
  - [0.0007087314949211218, 0.0]
  - [3.1036288307944304e-09, 0.0]
  arclength: 6.245517212587833
  newton_iterations: 5
- parameter: 9.703291605683468
  piece: 0
  frequency_hz: 9.70329160568
  initial_state: [0.45273080959941786, -1.1339538890084195, 87.20250815558785, 0.2396401907513553]
  metrics:
    stroke_amplitude_deg: 91.40621836226228
    mean_lift_N: 0.05476615070642149
    mean_lift_gf: 5.584593179773061
    mean_drag_N: 0.029884429086484855
    lift_to_drag: 1.8325981917850764
    lift_coefficient: 1.3207941557111111
    aero_power_W: 0.223276470015107
    damping_power_W: 0.0020940894041715018
    input_power_W: 0.22537174507806296
    rotation_amplitude_deg: 68.72986569527137
    alpha_midstroke_deg: 24.756016696774097
    flip_phase_deg: -18.228789917389555
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.19677818006579034, 0.0920451945983862]
    - [0.19677818006579034, -0.0920451945983862]
    - [0.00036051324925016567, 0.0]
    - [4.054433214907788e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2609025325740065e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01566527412326563, crank_torque_rms_N_m: 0.009183979235789744, negative_torque_fraction: 0.0125,
    input_power_mean_W: 0.4507434902244737, input_power_peak_W: 0.9550738415532133}
  stable: true
  collocation_multipliers:
  - [0.19677818006579034, 0.0920451945983862]
  - [0.19677818006579034, -0.0920451945983862]
  - [0.00036051324925016567, 0.0]
  - [4.054433214907788e-09, 0.0]
  arclength: 6.323152050831822
  newton_iterations: 10
- parameter: 9.738297280514598
  piece: 0
  frequency_hz: 9.73829728051
  initial_state: [0.43082841073559286, -1.1358976456287835, 87.739201791493, 13.49584096365639]
  metrics:
    stroke_amplitude_deg: 91.40960897967184
    mean_lift_N: 0.05514203692907852
    mean_lift_gf: 5.622922907320902
    mean_drag_N: 0.030074021704419956
    lift_to_drag: 1.8335438296559565
    lift_coefficient: 1.3202179018039655
    aero_power_W: 0.22564023191854388
    damping_power_W: 0.002110678286075458
    input_power_W: 0.22776005742660188
    rotation_amplitude_deg: 68.74887756539246
    alpha_midstroke_deg: 24.75942021218219
    flip_phase_deg: -18.280100323332565
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.1987273904756819, 0.08690194621501372]
    - [0.1987273904756819, -0.08690194621501372]
    - [0.0001826997747101747, 0.0]
    - [-9.776894761033985e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.016165997628446e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01579226773440642, crank_torque_rms_N_m: 0.009252795851531433, negative_torque_fraction: 0.018055555555555554,
    input_power_mean_W: 0.4555201148486128, input_power_peak_W: 0.9662897987545277}
  stable: true
  collocation_multipliers:
  - [0.1987273904756819, 0.08690194621501372]
  - [0.1987273904756819, -0.08690194621501372]
  - [0.0001826997747101747, 0.0]
  - [-9.776894761033985e-09, 0.0]
  arclength: 6.3697329537782155
  newton_iterations: 9
- parameter: 9.7581181883182
  piece: 0
  frequency_hz: 9.75811818832
  initial_state: [0.41824860398974484, -1.1384085194845932, 88.0863479354719, 17.556034398135015]
  metrics:
    stroke_amplitude_deg: 91.40431082236128
    mean_lift_N: 0.055347578805927965
    mean_lift_gf: 5.643882345747831
    mean_drag_N: 0.030179534466928545
    lift_to_drag: 1.833944087725381
    lift_coefficient: 1.3199141774744412
    aero_power_W: 0.22695049019706534
    damping_power_W: 0.0021202239649221453
    input_power_W: 0.2290798927403513
    rotation_amplitude_deg: 68.75972177665342
    alpha_midstroke_deg: 24.751998660060654
    flip_phase_deg: -18.309394863292564
    flip_duration: 0.133
    floquet_multipliers:
    - [0.20031000146979933, 0.08418244062100907]
    - [0.20031000146979933, -0.08418244062100907]
    - [8.066809524720688e-05, 0.0]
    - [1.8407280106586107e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.00671497354181e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01586197923871095, crank_torque_rms_N_m: 0.009290560042565517, negative_torque_fraction: 0.020833333333333332,
    input_power_mean_W: 0.4581597853527162, input_power_peak_W: 0.9725306993616182}
  stable: true
  collocation_multipliers:
  - [0.20031000146979933, 0.08418244062100907]
  - [0.20031000146979933, -0.08418244062100907]
  - [8.066809524720688e-05, 0.0]
  - [1.8407280106586107e-08, 0.0]
  arclength: 6.397681495546052
  newton_iterations: 4
- parameter: 9.783900650602602
  piece: 0
  frequency_hz: 9.7839006506
  initial_state: [0.4017765610467656, -1.1419243987688619, 88.624663602878, 14.999302687517476]
  metrics:
    stroke_amplitude_deg: 91.3913848655775
    mean_lift_N: 0.055607837068292684
    mean_lift_gf: 5.670421302717307
    mean_drag_N: 0.030313475701422978
    lift_to_drag: 1.834426299907349
    lift_coefficient: 1.3195139605788557
    aero_power_W: 0.22861940811766332
    damping_power_W: 0.0021325877084856816
    input_power_W: 0.2307612095147155
    rotation_amplitude_deg: 68.77332538903914
    alpha_midstroke_deg: 24.734834173495077
    flip_phase_deg: -18.348058904242492
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.2018747437754411, 0.08078997863364394]
    - [0.2018747437754411, -0.08078997863364394]
    - [5.333431945379271e-07, 1.4019060904592784e-06]
    - [5.333431945379271e-07, -1.4019060904592784e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.992737161441555e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015951033171273058, crank_torque_rms_N_m: 0.009338381298406277, negative_torque_fraction: 0.02361111111111111,
    input_power_mean_W: 0.4615224188285418, input_power_peak_W: 0.9805747832290097}
  stable: true
  collocation_multipliers:
  - [0.2018747437754411, 0.08078997863364394]
  - [0.2018747437754411, -0.08078997863364394]
  - [5.333431945379271e-07, 1.4019060904592784e-06]
  - [5.333431945379271e-07, -1.4019060904592784e-06]
  arclength: 6.434014599844239
  newton_iterations: 3
- parameter: 9.81737966176224
  piece: 0
  frequency_hz: 9.81737966176
  initial_state: [0.3801602991899226, -1.1441859510380599, 89.42473556727813, 0.15293674359455375]
  metrics:
    stroke_amplitude_deg: 91.36416842830381
    mean_lift_N: 0.05593336819368988
    mean_lift_gf: 5.703616239356955
    mean_drag_N: 0.0304814211869196
    lift_to_drag: 1.8349986980821091
    lift_coefficient: 1.3189871333418541
    aero_power_W: 0.23072498443582054
    damping_power_W: 0.0021486096563468095
    input_power_W: 0.23288284879932822
    rotation_amplitude_deg: 68.79074429916614
    alpha_midstroke_deg: 24.74129327578658
    flip_phase_deg: -18.399691294355527
    flip_duration: 0.133
    floquet_multipliers:
    - [0.20397556345649215, 0.07558759602503638]
    - [0.20397556345649215, -0.07558759602503638]
    - [3.596245392590929e-05, 0.0]
    - [6.259730627872777e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.973975416645178e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016063381610420997, crank_torque_rms_N_m: 0.009398246629536233, negative_torque_fraction: 0.029166666666666667,
    input_power_mean_W: 0.4657656972580123, input_power_peak_W: 0.9908603079338933}
  stable: true
  collocation_multipliers:
  - [0.20397556345649215, 0.07558759602503638]
  - [0.20397556345649215, -0.07558759602503638]
  - [3.596245392590929e-05, 0.0]
  - [6.259730627872777e-08, 0.0]
  arclength: 6.481247635431882
  newton_iterations: 4
- parameter: 9.863047469977538
  piece: 0
  frequency_hz: 9.86304746998
  initial_state: [0.3501597274691247, -1.1401008335938951, 90.4185757224511, -19.39311628593144]
  metrics:
    stroke_amplitude_deg: 91.30644750321852
    mean_lift_N: 0.05635191026011914
    mean_lift_gf: 5.7462956524520745
    mean_drag_N: 0.030699381516667536
    lift_to_drag: 1.8356040895978358
    lift_coefficient: 1.3182448260666042
    aero_power_W: 0.23348685273525163
    damping_power_W: 0.002170723025352187
    input_power_W: 0.23565901584268956
    rotation_amplitude_deg: 68.81385715125437
    alpha_midstroke_deg: 24.747975965342842
    flip_phase_deg: -18.474418947827886
    flip_duration: 0.133
    floquet_multipliers:
    - [0.20669108048326407, 0.06804511435143244]
    - [0.20669108048326407, -0.06804511435143244]
    - [0.0005831208174039454, 0.0]
    - [2.78230635793389e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.110872018147207e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016209629736221046, crank_torque_rms_N_m: 0.009475709523600353, negative_torque_fraction: 0.034722222222222224,
    input_power_mean_W: 0.4713180316297546, input_power_peak_W: 1.0045327179491728}
  stable: true
  collocation_multipliers:
  - [0.20669108048326407, 0.06804511435143244]
  - [0.20669108048326407, -0.06804511435143244]
  - [0.0005831208174039454, 0.0]
  - [2.78230635793389e-09, 0.0]
  arclength: 6.542650581695818
  newton_iterations: 7
- parameter: 9.888243283677848
  piece: 0
  frequency_hz: 9.88824328368
  initial_state: [0.33348121519899077, -1.1360616700193042, 90.7922629871342, -18.23212648176314]
  metrics:
    stroke_amplitude_deg: 91.26624927020768
    mean_lift_N: 0.056571568486735245
    mean_lift_gf: 5.768694557951517
    mean_drag_N: 0.030813218287644318
    lift_to_drag: 1.8359513102018192
    lift_coefficient: 1.3178078780343603
    aero_power_W: 0.23494810958102974
    damping_power_W: 0.002182836786962818
    input_power_W: 0.23713235529358384
    rotation_amplitude_deg: 68.82592548389589
    alpha_midstroke_deg: 24.740721622316936
    flip_phase_deg: -18.518774306236953
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.20834772057507023, 0.06348103627517841]
    - [0.20834772057507023, -0.06348103627517841]
    - [0.0013535592815805614, 0.0]
    - [1.5420380338997543e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.941515612823721e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016287307647345935, crank_torque_rms_N_m: 0.009516394572144258, negative_torque_fraction: 0.03888888888888889,
    input_power_mean_W: 0.47426471081372296, input_power_peak_W: 1.0119249664781518}
  stable: true
  collocation_multipliers:
  - [0.20834772057507023, 0.06348103627517841]
  - [0.20834772057507023, -0.06348103627517841]
  - [0.0013535592815805614, 0.0]
  - [1.5420380338997543e-09, 0.0]
  arclength: 6.5794923494541795
  newton_iterations: 5
- parameter: 9.921139847365872
  piece: 0
  frequency_hz: 9.92113984737
  initial_state: [0.3114129067156243, -1.1327904114051284, 91.11800196047093, -4.237381737438371]
  metrics:
    stroke_amplitude_deg: 91.20037615227739
    mean_lift_N: 0.05684169266220089
    mean_lift_gf: 5.796239558075478
    mean_drag_N: 0.030955133407543467
    lift_to_drag: 1.8362606264313215
    lift_coefficient: 1.3172347254845032
    aero_power_W: 0.23678988955517485
    damping_power_W: 0.0021991798015303776
    input_power_W: 0.23898516109899937
    rotation_amplitude_deg: 68.84399160932794
    alpha_midstroke_deg: 24.45190150452535
    flip_phase_deg: -18.58399360138829
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21037103225560283, 0.05704372193587342]
    - [0.21037103225560283, -0.05704372193587342]
    - [0.0036083599196743976, 0.0]
    - [5.610617272787846e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6353558053115773e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016385204122978107, crank_torque_rms_N_m: 0.009567090393409295, negative_torque_fraction: 0.043055555555555555,
    input_power_mean_W: 0.47797032276913404, input_power_peak_W: 1.0213939848409732}
  stable: true
  collocation_multipliers:
  - [0.21037103225560283, 0.05704372193587342]
  - [0.21037103225560283, -0.05704372193587342]
  - [0.0036083599196743976, 0.0]
  - [5.610617272787846e-10, 0.0]
  arclength: 6.62738664754005
  newton_iterations: 7
- parameter: 9.9396187853477
  piece: 0
  frequency_hz: 9.93961878535
  initial_state: [0.29911941998558583, -1.1328364539276619, 91.29457643348277, 4.738195680742825]
  metrics:
    stroke_amplitude_deg: 91.16215131180408
    mean_lift_N: 0.0569894850623387
    mean_lift_gf: 5.811310188733024
    mean_drag_N: 0.03103089888124111
    lift_to_drag: 1.8365399365466064
    lift_coefficient: 1.3168573034844713
    aero_power_W: 0.23779117853396706
    damping_power_W: 0.0022079882220643063
    input_power_W: 0.239998910067409
    rotation_amplitude_deg: 68.85357116367354
    alpha_midstroke_deg: 24.50531171375026
    flip_phase_deg: -18.620887497840858
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.2116103657380883, 0.05241415121578617]
    - [0.2116103657380883, -0.05241415121578617]
    - [0.004980086636718449, 0.0]
    - [7.714038850215443e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0695407836909988e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01643834540618274, crank_torque_rms_N_m: 0.009594620573005459, negative_torque_fraction: 0.04583333333333333,
    input_power_mean_W: 0.4799978208433528, input_power_peak_W: 1.0266152192648184}
  stable: true
  collocation_multipliers:
  - [0.2116103657380883, 0.05241415121578617]
  - [0.2116103657380883, -0.05241415121578617]
  - [0.004980086636718449, 0.0]
  - [7.714038850215443e-10, 0.0]
  arclength: 6.656123226391571
  newton_iterations: 7
- parameter: 9.95443131026207
  piece: 0
  frequency_hz: 9.95443131026
  initial_state: [0.28916993734247654, -1.1339223610794762, 91.42951443315006, 12.566967423316646]
  metrics:
    stroke_amplitude_deg: 91.12752250610465
    mean_lift_N: 0.05710256716376317
    mean_lift_gf: 5.822841353955037
    mean_drag_N: 0.031089291122665178
    lift_to_drag: 1.836727860357466
    lift_coefficient: 1.3165463996220945
    aero_power_W: 0.23857661433645422
    damping_power_W: 0.0022153196652788024
    input_power_W: 0.24079166555610984
    rotation_amplitude_deg: 68.85925873106433
    alpha_midstroke_deg: 24.48656113465286
    flip_phase_deg: -18.654001193979898
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21265379838110632, 0.04919035947218056]
    - [0.21265379838110632, -0.04919035947218056]
    - [0.006644452792766143, 0.0]
    - [3.8165170838314504e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1148459916989061e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016480456510069595, crank_torque_rms_N_m: 0.009616028844100804, negative_torque_fraction: 0.04861111111111111,
    input_power_mean_W: 0.4815833315829611, input_power_peak_W: 1.0307789950104864}
  stable: true
  collocation_multipliers:
  - [0.21265379838110632, 0.04919035947218056]
  - [0.21265379838110632, -0.04919035947218056]
  - [0.006644452792766143, 0.0]
  - [3.8165170838314504e-10, 0.0]
  arclength: 6.673365173702485
  newton_iterations: 3
- parameter: 9.973947334917556
  piece: 0
  frequency_hz: 9.97394733492
  initial_state: [0.276162874987195, -1.136694442697722, 91.63182728550113, 21.331015463879417]
  metrics:
    stroke_amplitude_deg: 91.0819753670306
    mean_lift_N: 0.057249762764890674
    mean_lift_gf: 5.837851128049913
    mean_drag_N: 0.031162505928297453
    lift_to_drag: 1.8371360408761095
    lift_coefficient: 1.3160950001843268
    aero_power_W: 0.23958482536930137
    damping_power_W: 0.002224636219799231
    input_power_W: 0.24181829476769254
    rotation_amplitude_deg: 68.86979473140066
    alpha_midstroke_deg: 24.494331219909483
    flip_phase_deg: -18.698577790753518
    flip_duration: 0.132625
    floquet_multipliers:
    - [0.21409442688109426, 0.044085940379631636]
    - [0.21409442688109426, -0.044085940379631636]
    - [0.00899870411776957, 0.0]
    - [1.7616368205339739e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6528165085375654e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01653449181836747, crank_torque_rms_N_m: 0.00964361565315114, negative_torque_fraction: 0.05138888888888889,
    input_power_mean_W: 0.4836365897663143, input_power_peak_W: 1.036186168034015}
  stable: true
  collocation_multipliers:
  - [0.21409442688109426, 0.044085940379631636]
  - [0.21409442688109426, -0.044085940379631636]
  - [0.00899870411776957, 0.0]
  - [1.7616368205339739e-10, 0.0]
  arclength: 6.695779705206672
  newton_iterations: 5
- parameter: 9.997845970357208
  piece: 0
  frequency_hz: 9.99784597036
  initial_state: [0.25998769779439984, -1.1415270627219904, 91.98099339887236, 23.61348847748445]
  metrics:
    stroke_amplitude_deg: 91.01657264390396
    mean_lift_N: 0.05741661863864605
    mean_lift_gf: 5.854865692019808
    mean_drag_N: 0.031248128148221407
    lift_to_drag: 1.8374418578385825
    lift_coefficient: 1.3155166389275186
    aero_power_W: 0.2407844004116061
    damping_power_W: 0.002236749460996551
    input_power_W: 0.2430298179663626
    rotation_amplitude_deg: 68.8801609875018
    alpha_midstroke_deg: 24.48260030824153
    flip_phase_deg: -18.761545089041594
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.21616244389126177, 0.03642509826039824]
    - [0.21616244389126177, -0.03642509826039824]
    - [0.012790179319722459, 0.0]
    - [9.40413152822841e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.566679114727743e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016598448736648116, crank_torque_rms_N_m: 0.009675897066031024, negative_torque_fraction: 0.05416666666666667,
    input_power_mean_W: 0.48605963569779426, input_power_peak_W: 1.0426866460572723}
  stable: true
  collocation_multipliers:
  - [0.21616244389126177, 0.03642509826039824]
  - [0.21616244389126177, -0.03642509826039824]
  - [0.012790179319722459, 0.0]
  - [9.40413152822841e-11, 0.0]
  arclength: 6.724918596162115
  newton_iterations: 3
- parameter: 10.027695986193503
  piece: 0
  frequency_hz: 10.0276959862
  initial_state: [0.23963363148494313, -1.1461574062142146, 92.5927345834545, 9.171533274889025]
  metrics:
    stroke_amplitude_deg: 90.92561208810385
    mean_lift_N: 0.05761131313721463
    mean_lift_gf: 5.874719005696607
    mean_drag_N: 0.03134784464753445
    lift_to_drag: 1.8378077914120912
    lift_coefficient: 1.3147572102317608
    aero_power_W: 0.2422177910775672
    damping_power_W: 0.0022519433251939323
    input_power_W: 0.24447855353204453
    rotation_amplitude_deg: 68.8946553891618
    alpha_midstroke_deg: 24.479147328004565
    flip_phase_deg: -18.846274261253722
    flip_duration: 0.132375
    floquet_multipliers:
    - [0.2193271584561602, 0.022688777631584976]
    - [0.2193271584561602, -0.022688777631584976]
    - [0.015086299706770896, 0.0]
    - [6.854659987733595e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6073222603781096e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016675233666717533, crank_torque_rms_N_m: 0.009714042255044044, negative_torque_fraction: 0.058333333333333334,
    input_power_mean_W: 0.4889571070568307, input_power_peak_W: 1.0506376393986192}
  stable: true
  collocation_multipliers:
  - [0.2193271584561602, 0.022688777631584976]
  - [0.2193271584561602, -0.022688777631584976]
  - [0.015086299706770896, 0.0]
  - [6.854659987733595e-11, 0.0]
  arclength: 6.762799154404191
  newton_iterations: 3
- parameter: 10.067770407822367
  piece: 0
  frequency_hz: 10.0677704078
  initial_state: [0.21197464928417672, -1.1437684767670466, 93.44199766410385, -21.507236447147278]
  metrics:
    stroke_amplitude_deg: 90.7825843439338
    mean_lift_N: 0.05784654589747377
    mean_lift_gf: 5.898706071642586
    mean_drag_N: 0.03147055405170042
    lift_to_drag: 1.8381165391127965
    lift_coefficient: 1.3137668921155607
    aero_power_W: 0.24401804075523642
    damping_power_W: 0.002272306109851807
    input_power_W: 0.24629197550491366
    rotation_amplitude_deg: 68.91653983164052
    alpha_midstroke_deg: 24.4550324021049
    flip_phase_deg: -18.965093322197315
    flip_duration: 0.13212500000000002
    floquet_multipliers:
    - [0.24785231162130106, 0.0]
    - [0.20045269322081188, 0.0]
    - [0.008396523456094448, 0.0]
    - [1.1055615031656876e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.612638605445791e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01677044642241555, crank_torque_rms_N_m: 0.009760754987189892, negative_torque_fraction: 0.06388888888888888,
    input_power_mean_W: 0.49258395067472394, input_power_peak_W: 1.0608593169468987}
  stable: true
  collocation_multipliers:
  - [0.24785231162130106, 0.0]
  - [0.20045269322081188, 0.0]
  - [0.008396523456094448, 0.0]
  - [1.1055615031656876e-10, 0.0]
  arclength: 6.81204388011889
  newton_iterations: 6
- parameter: 10.110314900669174
  piece: 0
  frequency_hz: 10.1103149007
  initial_state: [0.18249505648991907, -1.134303335338574, 93.87662330128947, -23.082998707634488]
  metrics:
    stroke_amplitude_deg: 90.60747273282409
    mean_lift_N: 0.05807722314966987
    mean_lift_gf: 5.922228605045543
    mean_drag_N: 0.031596031867987096
    lift_to_drag: 1.838117627945342
    lift_coefficient: 1.3129887811119356
    aero_power_W: 0.24574956238232984
    damping_power_W: 0.00229162089068021
    input_power_W: 0.24804460579998933
    rotation_amplitude_deg: 68.93508822511053
    alpha_midstroke_deg: 24.481119009199322
    flip_phase_deg: -19.062671117048037
    flip_duration: 0.132375
    floquet_multipliers:
    - [0.2680756585831172, 0.0]
    - [0.18828674156872077, 0.0]
    - [0.0011667189732014792, 0.0]
    - [1.6264373518915962e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3798030270558257e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016861658286176678, crank_torque_rms_N_m: 0.009804248745956095, negative_torque_fraction: 0.06944444444444445,
    input_power_mean_W: 0.49608921194166833, input_power_peak_W: 1.0711365397103076}
  stable: true
  collocation_multipliers:
  - [0.2680756585831172, 0.0]
  - [0.18828674156872077, 0.0]
  - [0.0011667189732014792, 0.0]
  - [1.6264373518915962e-09, 0.0]
  arclength: 6.861288605833589
  newton_iterations: 7
- parameter: 10.13507110580087
  piece: 0
  frequency_hz: 10.1350711058
  initial_state: [0.16532527962536994, -1.1306790684261954, 93.95328608284481, -10.430688714361]
  metrics:
    stroke_amplitude_deg: 90.4926381676169
    mean_lift_N: 0.058200352936866186
    mean_lift_gf: 5.934784349076003
    mean_drag_N: 0.031665735154427284
    lift_to_drag: 1.8379599479701014
    lift_coefficient: 1.3126776485109506
    aero_power_W: 0.24667090693530597
    damping_power_W: 0.00230204809761721
    input_power_W: 0.24897631937070586
    rotation_amplitude_deg: 68.94466820833493
    alpha_midstroke_deg: 24.508660946108886
    flip_phase_deg: -19.10713913588919
    flip_duration: 0.132375
    floquet_multipliers:
    - [0.27617013304877414, 0.0]
    - [0.18389031011360057, 0.0]
    - [-1.3515809347728509e-05, 0.0]
    - [-1.5321454710461446e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3512681813205933e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016909183952632526, crank_torque_rms_N_m: 0.009826490739993485, negative_torque_fraction: 0.07361111111111111,
    input_power_mean_W: 0.4979526384849256, input_power_peak_W: 1.0767857935900322}
  stable: true
  collocation_multipliers:
  - [0.27617013304877414, 0.0]
  - [0.18389031011360057, 0.0]
  - [-1.3515809347728509e-05, 0.0]
  - [-1.5321454710461446e-07, 0.0]
  arclength: 6.890835441262408
  newton_iterations: 3
- parameter: 10.166550175450842
  piece: 0
  frequency_hz: 10.1665501755
  initial_state: [0.14348172706950207, -1.1302638605522572, 94.03054700312865, 7.870457231873036]
  metrics:
    stroke_amplitude_deg: 90.33251845282327
    mean_lift_N: 0.05834451088640583
    mean_lift_gf: 5.949484368913526
    mean_drag_N: 0.03175030207726474
    lift_to_drag: 1.8376049067005338
    lift_coefficient: 1.3124329368236698
    aero_power_W: 0.2477494673223751
    damping_power_W: 0.00231452687005496
    input_power_W: 0.25006465995420063
    rotation_amplitude_deg: 68.95621154580992
    alpha_midstroke_deg: 24.48774768909731
    flip_phase_deg: -19.150729412200686
    flip_duration: 0.132875
    floquet_multipliers:
    - [0.2843558723651075, 0.0]
    - [0.17964876103650654, 0.0]
    - [0.0009069128866055671, 0.0]
    - [2.916869404020247e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.662358490368542e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016963802392951432, crank_torque_rms_N_m: 0.009851464482404586, negative_torque_fraction: 0.07777777777777778,
    input_power_mean_W: 0.5001293199662247, input_power_peak_W: 1.083619175407126}
  stable: true
  collocation_multipliers:
  - [0.2843558723651075, 0.0]
  - [0.17964876103650654, 0.0]
  - [0.0009069128866055671, 0.0]
  - [2.916869404020247e-09, 0.0]
  arclength: 6.9292463273198734
  newton_iterations: 5
- parameter: 10.207455414718144
  piece: 0
  frequency_hz: 10.2074554147
  initial_state: [0.1151436134281619, -1.137377448854009, 94.15032978811529, 31.66961569983424]
  metrics:
    stroke_amplitude_deg: 90.1071140503089
    mean_lift_N: 0.058512790945327804
    mean_lift_gf: 5.966644159353888
    mean_drag_N: 0.031854207464760594
    lift_to_drag: 1.8368936351676257
    lift_coefficient: 1.312230841517582
    aero_power_W: 0.24900624537178506
    damping_power_W: 0.002329682417907108
    input_power_W: 0.2513362090653143
    rotation_amplitude_deg: 68.96848599714527
    alpha_midstroke_deg: 24.471996280054146
    flip_phase_deg: -19.192609924916916
    flip_duration: 0.13337500000000002
    floquet_multipliers:
    - [0.2951940592890325, 0.0]
    - [0.1741704313266455, 0.0]
    - [0.0032218017615641024, 0.0]
    - [1.0599481421256873e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.119120970124899e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017026664508702254, crank_torque_rms_N_m: 0.009879166608860701, negative_torque_fraction: 0.08333333333333333,
    input_power_mean_W: 0.502672417724011, input_power_peak_W: 1.0920108132191813}
  stable: true
  collocation_multipliers:
  - [0.2951940592890325, 0.0]
  - [0.1741704313266455, 0.0]
  - [0.0032218017615641024, 0.0]
  - [1.0599481421256873e-09, 0.0]
  arclength: 6.979180479194579
  newton_iterations: 8
- parameter: 10.22835875198125
  piece: 0
  frequency_hz: 10.228358752
  initial_state: [0.1006480228194743, -1.1433409396573713, 94.3520633550625, 32.35914178898925]
  metrics:
    stroke_amplitude_deg: 89.98324533521942
    mean_lift_N: 0.05858920650135541
    mean_lift_gf: 5.974436377494396
    mean_drag_N: 0.03190406418308889
    lift_to_drag: 1.8364182746476323
    lift_coefficient: 1.3121847262017852
    aero_power_W: 0.24958231826803748
    damping_power_W: 0.00233704233033568
    input_power_W: 0.2519190992437523
    rotation_amplitude_deg: 68.97293083756516
    alpha_midstroke_deg: 24.480863681339677
    flip_phase_deg: -19.208583897981164
    flip_duration: 0.13362500000000002
    floquet_multipliers:
    - [0.3004675523030518, 0.0]
    - [0.1716491897330751, 0.0]
    - [0.00442260719520311, 0.0]
    - [8.56324910287721e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.037454570404716e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01705500842869656, crank_torque_rms_N_m: 0.009891111107693798, negative_torque_fraction: 0.08611111111111111,
    input_power_mean_W: 0.5038381983293596, input_power_peak_W: 1.0960686569839595}
  stable: true
  collocation_multipliers:
  - [0.3004675523030518, 0.0]
  - [0.1716491897330751, 0.0]
  - [0.00442260719520311, 0.0]
  - [8.56324910287721e-10, 0.0]
  arclength: 7.009140970319401
  newton_iterations: 3
- parameter: 10.25448167491565
  piece: 0
  frequency_hz: 10.2544816749
  initial_state: [0.08247457885358593, -1.1489859809648215, 94.78839188419732, 14.739398438409586]
  metrics:
    stroke_amplitude_deg: 89.82168538000757
    mean_lift_N: 0.05867526713481625
    mean_lift_gf: 5.983212119818313
    mean_drag_N: 0.03196213290538647
    lift_to_drag: 1.835774455619259
    lift_coefficient: 1.3121328865895152
    aero_power_W: 0.2502426641029429
    damping_power_W: 0.002346059887219608
    input_power_W: 0.25258882325958243
    rotation_amplitude_deg: 68.97997979675606
    alpha_midstroke_deg: 24.476476388186597
    flip_phase_deg: -19.227049771484335
    flip_duration: 0.134
    floquet_multipliers:
    - [0.3055928946046366, 0.0]
    - [0.16942584440175965, 0.0]
    - [0.004981969520343433, 0.0]
    - [8.996359740960667e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.930079670988941e-07, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01708742556456835, crank_torque_rms_N_m: 0.009904168194723692, negative_torque_fraction: 0.09027777777777778,
    input_power_mean_W: 0.5051776466257069, input_power_peak_W: 1.1009566458888502}
  stable: true
  collocation_multipliers:
  - [0.3055928946046366, 0.0]
  - [0.16942584440175965, 0.0]
  - [0.004981969520343433, 0.0]
  - [8.996359740960667e-10, 0.0]
  arclength: 7.048089608781671
  newton_iterations: 3
- parameter: 10.289327489036832
  piece: 0
  frequency_hz: 10.289327489
  initial_state: [0.058081720003930665, -1.147748681216862, 95.4311487382387, -22.917057393902518]
  metrics:
    stroke_amplitude_deg: 89.59356729683212
    mean_lift_N: 0.058772802496342036
    mean_lift_gf: 5.993157958766963
    mean_drag_N: 0.032032032793794026
    lift_to_drag: 1.8348133842985088
    lift_coefficient: 1.3120830729066977
    aero_power_W: 0.2510168408033541
    damping_power_W: 0.0023577936153909703
    input_power_W: 0.2533754499024671
    rotation_amplitude_deg: 68.9886400276285
    alpha_midstroke_deg: 24.478360264414086
    flip_phase_deg: -19.249161623894146
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.3119753358688137, 0.0]
    - [0.16659454464702964, 0.0]
    - [0.004937585675129101, 0.0]
    - [6.469760198723971e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2184796210333132e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017125197863082715, crank_torque_rms_N_m: 0.009918188512109037, negative_torque_fraction: 0.09583333333333334,
    input_power_mean_W: 0.5067508999733461, input_power_peak_W: 1.1071397828054894}
  stable: true
  collocation_multipliers:
  - [0.3119753358688137, 0.0]
  - [0.16659454464702964, 0.0]
  - [0.004937585675129101, 0.0]
  - [6.469760198723971e-10, 0.0]
  arclength: 7.0987228387826224
  newton_iterations: 4
- parameter: 10.348953039453782
  piece: 0
  frequency_hz: 10.3489530395
  initial_state: [0.01612794470301428, -1.1299431966059323, 95.63639134817846, -28.281951217983984]
  metrics:
    stroke_amplitude_deg: 89.16810181220103
    mean_lift_N: 0.058892345609856935
    mean_lift_gf: 6.005347963867063
    mean_drag_N: 0.0321319204697164
    lift_to_drag: 1.8328299320098724
    lift_coefficient: 1.3120776796038434
    aero_power_W: 0.2520450544629991
    damping_power_W: 0.0023769829103961948
    input_power_W: 0.25442557202451777
    rotation_amplitude_deg: 69.00163928594552
    alpha_midstroke_deg: 24.54763387285563
    flip_phase_deg: -19.279187292816864
    flip_duration: 0.135375
    floquet_multipliers:
    - [0.3248580861226754, 0.0]
    - [0.16140681051469474, 0.0]
    - [0.004693849066971332, 0.0]
    - [1.232166932152208e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3892672400696932e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01717432748965037, crank_torque_rms_N_m: 0.009932809891780001, negative_torque_fraction: 0.10416666666666667,
    input_power_mean_W: 0.508851143648381, input_power_peak_W: 1.1167501632215182}
  stable: true
  collocation_multipliers:
  - [0.3248580861226754, 0.0]
  - [0.16140681051469474, 0.0]
  - [0.004693849066971332, 0.0]
  - [1.232166932152208e-09, 0.0]
  arclength: 7.164546037783858
  newton_iterations: 8
- parameter: 10.37921979908615
  piece: 0
  frequency_hz: 10.3792197991
  initial_state: [-0.005154417074930945, -1.124616081957657, 95.48947556770031, -11.182824680660726]
  metrics:
    stroke_amplitude_deg: 88.93590639386419
    mean_lift_N: 0.05892715488967836
    mean_lift_gf: 6.008897522566662
    mean_drag_N: 0.03217091930050452
    lift_to_drag: 1.8316901155123109
    lift_coefficient: 1.3120317812696118
    aero_power_W: 0.2524274612785293
    damping_power_W: 0.0023867557050666335
    input_power_W: 0.2548163559846324
    rotation_amplitude_deg: 69.00509172311564
    alpha_midstroke_deg: 24.535821950370543
    flip_phase_deg: -19.297524850988385
    flip_duration: 0.13587500000000002
    floquet_multipliers:
    - [0.3310623172345645, 0.0]
    - [0.1590889317884821, 0.0]
    - [0.0037856733834283987, 0.0]
    - [1.8215958516388494e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.39428469280122e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017191984750449665, crank_torque_rms_N_m: 0.009935871206384483, negative_torque_fraction: 0.10833333333333334,
    input_power_mean_W: 0.5096327116259056, input_power_peak_W: 1.121167744093643}
  stable: true
  collocation_multipliers:
  - [0.3310623172345645, 0.0]
  - [0.1590889317884821, 0.0]
  - [0.0037856733834283987, 0.0]
  - [1.8215958516388494e-09, 0.0]
  arclength: 7.2040399571846
  newton_iterations: 5
- parameter: 10.421879013660805
  piece: 0
  frequency_hz: 10.4218790137
  initial_state: [-0.035007899996559656, -1.1254651975344068, 95.26062039052465, 16.380933629922048]
  metrics:
    stroke_amplitude_deg: 88.5934440908558
    mean_lift_N: 0.058949011548679875
    mean_lift_gf: 6.0111262815212
    mean_drag_N: 0.03220777211703414
    lift_to_drag: 1.8302728712335476
    lift_coefficient: 1.3118792818946172
    aero_power_W: 0.2528051016694785
    damping_power_W: 0.0024005692167227448
    input_power_W: 0.2552121069924412
    rotation_amplitude_deg: 69.01404232382284
    alpha_midstroke_deg: 24.49684429405255
    flip_phase_deg: -19.331213986022718
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3394589298347123, 0.0]
    - [0.15596925818373178, 0.0]
    - [0.0017749019486883097, 0.0]
    - [4.010581118556928e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5218655634233263e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017210008420340615, crank_torque_rms_N_m: 0.009935527249331574, negative_torque_fraction: 0.11388888888888889,
    input_power_mean_W: 0.5104242142200937, input_power_peak_W: 1.1269560473405222}
  stable: true
  collocation_multipliers:
  - [0.3394589298347123, 0.0]
  - [0.15596925818373178, 0.0]
  - [0.0017749019486883097, 0.0]
  - [4.010581118556928e-09, 0.0]
  arclength: 7.255382052405564
  newton_iterations: 5
- parameter: 10.449009014885478
  piece: 0
  frequency_hz: 10.4490090149
  initial_state: [-0.05398393377843232, -1.1319005024056046, 95.09759503654952, 36.34609975846289]
  metrics:
    stroke_amplitude_deg: 88.36267007654554
    mean_lift_N: 0.05894054288586763
    mean_lift_gf: 6.010262718244011
    mean_drag_N: 0.0322233241698148
    lift_to_drag: 1.8291267088167207
    lift_coefficient: 1.3117130339477518
    aero_power_W: 0.25294067488807714
    damping_power_W: 0.002409763709966284
    input_power_W: 0.25535476296381937
    rotation_amplitude_deg: 69.01889321902581
    alpha_midstroke_deg: 24.507713318519365
    flip_phase_deg: -19.360398454993348
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3422798366388158, 0.0]
    - [0.15427974886332088, 0.0]
    - [0.00032573404674695065, 0.0]
    - [2.1557477730784308e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6934737091844355e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01721583277499083, crank_torque_rms_N_m: 0.009932050417977538, negative_torque_fraction: 0.11805555555555555,
    input_power_mean_W: 0.5107095253668683, input_power_peak_W: 1.1302721006976408}
  stable: true
  collocation_multipliers:
  - [0.3422798366388158, 0.0]
  - [0.15427974886332088, 0.0]
  - [0.00032573404674695065, 0.0]
  - [2.1557477730784308e-08, 0.0]
  arclength: 7.288754414299191
  newton_iterations: 5
- parameter: 10.478823560120953
  piece: 0
  frequency_hz: 10.4788235601
  initial_state: [-0.07481824573972154, -1.1441194233769434, 95.06685629056234, 47.26631172990528]
  metrics:
    stroke_amplitude_deg: 88.10069811288814
    mean_lift_N: 0.05891199624012199
    mean_lift_gf: 6.007351770494714
    mean_drag_N: 0.03222695124583903
    lift_to_drag: 1.8280350440449555
    lift_coefficient: 1.3113920753855202
    aero_power_W: 0.25300001233445196
    damping_power_W: 0.0024204235509640124
    input_power_W: 0.25542471998022637
    rotation_amplitude_deg: 69.02538175392672
    alpha_midstroke_deg: 24.530606869845034
    flip_phase_deg: -19.406357327584878
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.35675920046708753, 0.0]
    - [0.15078655407418778, 0.0]
    - [0.00013402709373185252, 0.0]
    - [2.263731232135758e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6772436163279835e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017218267575681352, crank_torque_rms_N_m: 0.009925763210682519, negative_torque_fraction: 0.12222222222222222,
    input_power_mean_W: 0.5108494396867053, input_power_peak_W: 1.1336574562561832}
  stable: true
  collocation_multipliers:
  - [0.35675920046708753, 0.0]
  - [0.15078655407418778, 0.0]
  - [0.00013402709373185252, 0.0]
  - [2.263731232135758e-08, 0.0]
  arclength: 7.332138484760906
  newton_iterations: 7
- parameter: 10.492100055639167
  piece: 0
  frequency_hz: 10.4921000556
  initial_state: [-0.08411477216851128, -1.1494714247984574, 95.20813488218494, 38.189012178407225]
  metrics:
    stroke_amplitude_deg: 87.98138817622308
    mean_lift_N: 0.05889184318785525
    mean_lift_gf: 6.005296731080976
    mean_drag_N: 0.0322239858067185
    lift_to_drag: 1.8275778651682706
    lift_coefficient: 1.3111767847048947
    aero_power_W: 0.25299701006724484
    damping_power_W: 0.0024254776748537945
    input_power_W: 0.2554269049563092
    rotation_amplitude_deg: 69.03007917515004
    alpha_midstroke_deg: 24.540268493156166
    flip_phase_deg: -19.43397940509175
    flip_duration: 0.136625
    floquet_multipliers:
    - [0.3575735785101895, 0.0]
    - [0.14960882740749612, 0.0]
    - [0.0011423188740507463, 0.0]
    - [2.7335886783390625e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7293457051154304e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017218221545546954, crank_torque_rms_N_m: 0.009922164741716354, negative_torque_fraction: 0.125,
    input_power_mean_W: 0.5108538101764417, input_power_peak_W: 1.1350907469525264}
  stable: true
  collocation_multipliers:
  - [0.3575735785101895, 0.0]
  - [0.14960882740749612, 0.0]
  - [0.0011423188740507463, 0.0]
  - [2.7335886783390625e-09, 0.0]
  arclength: 7.3581689270379345
  newton_iterations: 3
- parameter: 10.508486711781192
  piece: 0
  frequency_hz: 10.5084867118
  initial_state: [-0.09565663913038398, -1.1537760509728727, 95.4795756541749, 15.796457241366875]
  metrics:
    stroke_amplitude_deg: 87.83125587504189
    mean_lift_N: 0.058858273564935705
    mean_lift_gf: 6.001873582205514
    mean_drag_N: 0.0322147490370451
    lift_to_drag: 1.827059819626473
    lift_coefficient: 1.3108154339454752
    aero_power_W: 0.25296723284146005
    damping_power_W: 0.0024322780973572203
    input_power_W: 0.2554027803705387
    rotation_amplitude_deg: 69.03472873982933
    alpha_midstroke_deg: 24.575283272087393
    flip_phase_deg: -19.478753265359416
    flip_duration: 0.136625
    floquet_multipliers:
    - [0.3554584475074291, 0.0]
    - [0.1475519032505419, 0.0]
    - [0.003482810185106828, 0.0]
    - [1.4186600872704092e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.280108116555544e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017216681450521975, crank_torque_rms_N_m: 0.00991701274679505, negative_torque_fraction: 0.12638888888888888,
    input_power_mean_W: 0.5108055607481397, input_power_peak_W: 1.1367618543876492}
  stable: true
  collocation_multipliers:
  - [0.3554584475074291, 0.0]
  - [0.1475519032505419, 0.0]
  - [0.003482810185106828, 0.0]
  - [1.4186600872704092e-09, 0.0]
  arclength: 7.392008501998072
  newton_iterations: 4
- parameter: 10.529918985747095
  piece: 0
  frequency_hz: 10.5299189857
  initial_state: [-0.11084744800670103, -1.1530885051616087, 95.87002487565528, -22.444401650474322]
  metrics:
    stroke_amplitude_deg: 87.6324915490938
    mean_lift_N: 0.058802447941447164
    mean_lift_gf: 5.996180952868428
    mean_drag_N: 0.03219377631544495
    lift_to_drag: 1.8265160124516588
    lift_coefficient: 1.310169841435055
    aero_power_W: 0.2528881649606006
    damping_power_W: 0.0024418025485345297
    input_power_W: 0.25533492116006
    rotation_amplitude_deg: 69.04105824068284
    alpha_midstroke_deg: 24.55321526276266
    flip_phase_deg: -19.5549157760766
    flip_duration: 0.13637500000000002
    floquet_multipliers:
    - [0.3649994881230877, 0.0]
    - [0.1441091045086104, 0.0]
    - [0.01375975810032507, 0.0]
    - [4.5022999793926914e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9400600992422966e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01721402656108819, crank_torque_rms_N_m: 0.009909360354250036, negative_torque_fraction: 0.13055555555555556,
    input_power_mean_W: 0.5106698419927138, input_power_peak_W: 1.1389046521871873}
  stable: true
  collocation_multipliers:
  - [0.3649994881230877, 0.0]
  - [0.1441091045086104, 0.0]
  - [0.01375975810032507, 0.0]
  - [4.5022999793926914e-10, 0.0]
  arclength: 7.435999949446251
  newton_iterations: 5
- parameter: 10.563860892662374
  piece: 0
  frequency_hz: 10.5638608927
  initial_state: [-0.13520042461596588, -1.1374171594329547, 96.05167998085628, -56.39182789624247]
  metrics:
    stroke_amplitude_deg: 87.30718912332404
    mean_lift_N: 0.058667479397171936
    mean_lift_gf: 5.982417991584479
    mean_drag_N: 0.032126722953584916
    lift_to_drag: 1.8261270992977334
    lift_coefficient: 1.3084726243344433
    aero_power_W: 0.2526607397480144
    damping_power_W: 0.002460237270172334
    input_power_W: 0.2551255671758359
    rotation_amplitude_deg: 69.05353215619773
    alpha_midstroke_deg: 24.601605277394118
    flip_phase_deg: -19.756023622733032
    flip_duration: 0.13562500000000002
    floquet_multipliers:
    - [0.38920299138227843, 0.0]
    - [0.14405002444638654, 0.0]
    - [0.044024990705405546, 0.0]
    - [5.813214506584736e-13, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7991758724854856e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017206052280627566, crank_torque_rms_N_m: 0.009894723060048172, negative_torque_fraction: 0.13472222222222222,
    input_power_mean_W: 0.5102511347955848, input_power_peak_W: 1.1420464817113751}
  stable: true
  collocation_multipliers:
  - [0.38920299138227843, 0.0]
  - [0.14405002444638654, 0.0]
  - [0.044024990705405546, 0.0]
  - [5.813214506584736e-13, 0.0]
  arclength: 7.493188831128884
  newton_iterations: 5
- parameter: 10.613484239605107
  piece: 0
  frequency_hz: 10.6134842396
  initial_state: [-0.1699117536054562, -1.1158210688364736, 95.33112927506929, -29.79825653174987]
  metrics:
    stroke_amplitude_deg: 86.77502231537777
    mean_lift_N: 0.05845361105901217
    mean_lift_gf: 5.960609490398064
    mean_drag_N: 0.03204373719480725
    lift_to_drag: 1.8241820766300847
    lift_coefficient: 1.3074301323541464
    aero_power_W: 0.25196139785833754
    damping_power_W: 0.002478289976480427
    input_power_W: 0.2544433410848237
    rotation_amplitude_deg: 69.06639643748545
    alpha_midstroke_deg: 24.585363761393857
    flip_phase_deg: -19.929002878290397
    flip_duration: 0.13587500000000002
    floquet_multipliers:
    - [0.3732711836545033, 0.0]
    - [0.15655393581480345, 0.0]
    - [0.000971445137716715, 0.0]
    - [7.78285922999919e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.435781337466626e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01716998087120723, crank_torque_rms_N_m: 0.009860134154549111, negative_torque_fraction: 0.14166666666666666,
    input_power_mean_W: 0.5088866818500984, input_power_peak_W: 1.1450057273154923}
  stable: true
  collocation_multipliers:
  - [0.3732711836545033, 0.0]
  - [0.15655393581480345, 0.0]
  - [0.000971445137716715, 0.0]
  - [7.78285922999919e-09, 0.0]
  arclength: 7.5675343773163055
  newton_iterations: 10
- parameter: 10.647517120643732
  piece: 0
  frequency_hz: 10.6475171206
  initial_state: [-0.1930780341809866, -1.1096946132881904, 94.81572624401419, -8.626896115115944]
  metrics:
    stroke_amplitude_deg: 86.38023251306782
    mean_lift_N: 0.05830834044082209
    mean_lift_gf: 5.945796009934289
    mean_drag_N: 0.03200563243681713
    lift_to_drag: 1.8218149744714336
    lift_coefficient: 1.3077291978136838
    aero_power_W: 0.2512622235356088
    damping_power_W: 0.0024849626761527886
    input_power_W: 0.2537510133792211
    rotation_amplitude_deg: 69.06497056206533
    alpha_midstroke_deg: 24.62124585299966
    flip_phase_deg: -19.941920519654982
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.37549567625445684, 0.0]
    - [0.15673310701042975, 0.0]
    - [0.007485499453883532, 0.0]
    - [1.840596704563588e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5082373104968825e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.017130951878607897, crank_torque_rms_N_m: 0.00982878757220903, negative_torque_fraction: 0.14722222222222223,
    input_power_mean_W: 0.5075020264215028, input_power_peak_W: 1.1460662162050106}
  stable: true
  collocation_multipliers:
  - [0.37549567625445684, 0.0]
  - [0.15673310701042975, 0.0]
  - [0.007485499453883532, 0.0]
  - [1.840596704563588e-09, 0.0]
  arclength: 7.612141705028758
  newton_iterations: 3
- parameter: 10.690517822839547
  piece: 0
  frequency_hz: 10.6905178228
  initial_state: [-0.2219148044700259, -1.1120003509415477, 94.14144692151525, 21.20432321410923]
  metrics:
    stroke_amplitude_deg: 85.8570921064653
    mean_lift_N: 0.05810044695627068
    mean_lift_gf: 5.924596774257334
    mean_drag_N: 0.03195168154439138
    lift_to_drag: 1.818384640431211
    lift_coefficient: 1.308405045462806
    aero_power_W: 0.25016554605460484
    damping_power_W: 0.0024915855092751105
    input_power_W: 0.25265976446416655
    rotation_amplitude_deg: 69.06097086297291
    alpha_midstroke_deg: 24.613125971979635
    flip_phase_deg: -19.924090566719475
    flip_duration: 0.13812500000000003
    floquet_multipliers:
    - [0.38047899314294337, 0.0]
    - [0.15579855928623576, 0.0]
    - [0.01087281319829935, 0.0]
    - [1.5523462046980564e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.042073435073301e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0170692109726332, crank_torque_rms_N_m: 0.009782671170322952, negative_torque_fraction: 0.15416666666666667,
    input_power_mean_W: 0.5053195293564128, input_power_peak_W: 1.1465475126255185}
  stable: true
  collocation_multipliers:
  - [0.38047899314294337, 0.0]
  - [0.15579855928623576, 0.0]
  - [0.01087281319829935, 0.0]
  - [1.5523462046980564e-09, 0.0]
  arclength: 7.670131231054947
  newton_iterations: 5
- parameter: 10.74523626186834
  piece: 0
  frequency_hz: 10.7452362619
  initial_state: [-0.2580463518679704, -1.1330890991935063, 93.24704849363252, 64.9801629996907]
  metrics:
    stroke_amplitude_deg: 85.15962234479824
    mean_lift_N: 0.05778137525731443
    mean_lift_gf: 5.892060515804523
    mean_drag_N: 0.031858345423719854
    lift_to_drag: 1.813696677866196
    lift_coefficient: 1.3091850996116368
    aero_power_W: 0.24844817856002777
    damping_power_W: 0.002499833968134558
    input_power_W: 0.25094995971442774
    rotation_amplitude_deg: 69.05796061037492
    alpha_midstroke_deg: 24.615133612431578
    flip_phase_deg: -19.8995243007584
    flip_duration: 0.139625
    floquet_multipliers:
    - [0.391187643977405, 0.0]
    - [0.1532890609266174, 0.0]
    - [0.00841954842507408, 0.0]
    - [2.1990044076453803e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.759261119751606e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01697622930586602, crank_torque_rms_N_m: 0.009715018726754177, negative_torque_fraction: 0.16111111111111112,
    input_power_mean_W: 0.5018999193580588, input_power_peak_W: 1.1461384182230283}
  stable: true
  collocation_multipliers:
  - [0.391187643977405, 0.0]
  - [0.1532890609266174, 0.0]
  - [0.00841954842507408, 0.0]
  - [2.1990044076453803e-09, 0.0]
  arclength: 7.7455176148889935
  newton_iterations: 6
- parameter: 10.787787360763607
  piece: 0
  frequency_hz: 10.7877873608
  initial_state: [-0.28588362508332893, -1.158132582994631, 93.22739901749338, 40.1867911352911]
  metrics:
    stroke_amplitude_deg: 84.59531833916103
    mean_lift_N: 0.05748103571473437
    mean_lift_gf: 5.861434405707797
    mean_drag_N: 0.03175475592282286
    lift_to_drag: 1.8101551734309331
    lift_coefficient: 1.309422330548807
    aero_power_W: 0.24686596622094079
    damping_power_W: 0.0025076180375855845
    input_power_W: 0.24937905139118116
    rotation_amplitude_deg: 69.05304381245028
    alpha_midstroke_deg: 24.666871625429906
    flip_phase_deg: -19.90959055422018
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.4025727411603534, 0.0]
    - [0.15038509593548577, 0.0]
    - [0.002191349847592467, 0.0]
    - [9.738951736470853e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1922982801852346e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016893684162493844, crank_torque_rms_N_m: 0.00965606679714127, negative_torque_fraction: 0.16805555555555557,
    input_power_mean_W: 0.49875810316147096, input_power_peak_W: 1.1450820750208839}
  stable: true
  collocation_multipliers:
  - [0.4025727411603534, 0.0]
  - [0.15038509593548577, 0.0]
  - [0.002191349847592467, 0.0]
  - [9.738951736470853e-09, 0.0]
  arclength: 7.82090399872304
  newton_iterations: 8
- parameter: 10.803637181916434
  piece: 0
  frequency_hz: 10.8036371819
  initial_state: [-0.2963133640246019, -1.161415426734944, 93.47390715061432, 1.4425480287466557]
  metrics:
    stroke_amplitude_deg: 84.37971454365017
    mean_lift_N: 0.05735413799251039
    mean_lift_gf: 5.8484944392336216
    mean_drag_N: 0.031707077180792895
    lift_to_drag: 1.8088749608006645
    lift_coefficient: 1.3093665521721793
    aero_power_W: 0.24622099223269595
    damping_power_W: 0.0025113308558518226
    input_power_W: 0.24873667949916
    rotation_amplitude_deg: 69.05439917319302
    alpha_midstroke_deg: 24.653413203485098
    flip_phase_deg: -19.927178575137166
    flip_duration: 0.14037500000000003
    floquet_multipliers:
    - [0.38397390917124874, 0.0]
    - [0.14954268309897148, 0.0]
    - [-5.738072219675e-05, 0.0]
    - [-3.4872126032190643e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7514146369610377e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016860290262356636, crank_torque_rms_N_m: 0.009632660836212349, negative_torque_fraction: 0.17083333333333334,
    input_power_mean_W: 0.4974733593593977, input_power_peak_W: 1.1444976526481407}
  stable: true
  collocation_multipliers:
  - [0.38397390917124874, 0.0]
  - [0.14954268309897148, 0.0]
  - [-5.738072219675e-05, 0.0]
  - [-3.4872126032190643e-07, 0.0]
  arclength: 7.8661358290234675
  newton_iterations: 3
- parameter: 10.82497680654733
  piece: 0
  frequency_hz: 10.8249768065
  initial_state: [-0.31048096612313614, -1.155615978792648, 93.75428346481175, -54.003615278920364]
  metrics:
    stroke_amplitude_deg: 84.08646065621768
    mean_lift_N: 0.057166279472051246
    mean_lift_gf: 5.829338201327798
    mean_drag_N: 0.03163056642379721
    lift_to_drag: 1.807311279416175
    lift_coefficient: 1.309020370534151
    aero_power_W: 0.24530537842701272
    damping_power_W: 0.0025175518146882273
    input_power_W: 0.2478283899648627
    rotation_amplitude_deg: 69.05476222732321
    alpha_midstroke_deg: 24.61709409050504
    flip_phase_deg: -19.97657929799173
    flip_duration: 0.14037500000000003
    floquet_multipliers:
    - [0.41870441110804846, 0.0]
    - [0.14458577918107676, 0.0]
    - [0.003190915632051243, 0.0]
    - [4.1972616280386676e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.203025715708053e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016813828057772425, crank_torque_rms_N_m: 0.009600210503439743, negative_torque_fraction: 0.1736111111111111,
    input_power_mean_W: 0.4956567796937989, input_power_peak_W: 1.143598151700347}
  stable: true
  collocation_multipliers:
  - [0.41870441110804846, 0.0]
  - [0.14458577918107676, 0.0]
  - [0.003190915632051243, 0.0]
  - [4.1972616280386676e-09, 0.0]
  arclength: 7.924937208414024
  newton_iterations: 5
- parameter: 10.85781371691474
  piece: 0
  frequency_hz: 10.8578137169
  initial_state: [-0.3327850698725351, -1.1280669867754756, 93.36970854622359, -79.99828016992097]
  metrics:
    stroke_amplitude_deg: 83.63181695500083
    mean_lift_N: 0.05680334134037471
    mean_lift_gf: 5.792328811609949
    mean_drag_N: 0.03145372963429026
    lift_to_drag: 1.8059334139646441
    lift_coefficient: 1.3069489282117066
    aero_power_W: 0.243802159420448
    damping_power_W: 0.002534919446404753
    input_power_W: 0.24634028139678604
    rotation_amplitude_deg: 69.06301328011533
    alpha_midstroke_deg: 24.637823673837378
    flip_phase_deg: -20.211972334312836
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.49529060573218886, 0.0]
    - [0.11877496389916306, 0.04027257195232216]
    - [0.11877496389916306, -0.04027257195232216]
    - [1.744151248523994e-12, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3000431415968983e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016742179022499592, crank_torque_rms_N_m: 0.009549110086941958, negative_torque_fraction: 0.17916666666666667,
    input_power_mean_W: 0.49268056309813246, input_power_peak_W: 1.1421791715028955}
  stable: true
  collocation_multipliers:
  - [0.49529060573218886, 0.0]
  - [0.11877496389916306, 0.04027257195232216]
  - [0.11877496389916306, -0.04027257195232216]
  - [1.744151248523994e-12, 0.0]
  arclength: 8.001379001621746
  newton_iterations: 12
- parameter: 10.881671792398727
  piece: 0
  frequency_hz: 10.8816717924
  initial_state: [-0.34870880249385716, -1.107479517474649, 92.68490601908903, -67.21156704315854]
  metrics:
    stroke_amplitude_deg: 83.28542576471874
    mean_lift_N: 0.05649628885818452
    mean_lift_gf: 5.761018172177504
    mean_drag_N: 0.031289801088388434
    lift_to_drag: 1.8055815918609388
    lift_coefficient: 1.3049781070509527
    aero_power_W: 0.24259350007088942
    damping_power_W: 0.0025485095227629254
    input_power_W: 0.24514905090609437
    rotation_amplitude_deg: 69.07081525762831
    alpha_midstroke_deg: 24.692839946043517
    flip_phase_deg: -20.458242620013458
    flip_duration: 0.138625
    floquet_multipliers:
    - [0.41487646223268776, 0.0]
    - [0.16070488674259514, 0.0]
    - [0.004257058604863248, 0.0]
    - [2.2997835351158473e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.872257679970509e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016684536344488375, crank_torque_rms_N_m: 0.009508740679282516, negative_torque_fraction: 0.18194444444444444,
    input_power_mean_W: 0.4902981021334485, input_power_peak_W: 1.1407477831477868}
  stable: true
  collocation_multipliers:
  - [0.41487646223268776, 0.0]
  - [0.16070488674259514, 0.0]
  - [0.004257058604863248, 0.0]
  - [2.2997835351158473e-09, 0.0]
  arclength: 8.04724407754638
  newton_iterations: 8
- parameter: 10.900638563869574
  piece: 0
  frequency_hz: 10.9006385639
  initial_state: [-0.36057371193909, -1.0958041089532526, 92.16224090091956, -57.5474670605253]
  metrics:
    stroke_amplitude_deg: 82.9879945741871
    mean_lift_N: 0.05629466867866102
    mean_lift_gf: 5.740458635585141
    mean_drag_N: 0.031210686241628205
    lift_to_drag: 1.8036985230903475
    lift_coefficient: 1.3051048968379415
    aero_power_W: 0.2415360107645597
    damping_power_W: 0.0025506245516321675
    input_power_W: 0.24409446913132618
    rotation_amplitude_deg: 69.06870830228203
    alpha_midstroke_deg: 24.665870548692283
    flip_phase_deg: -20.48914983653017
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.40468397949448365, 0.0]
    - [0.16536251413470285, 0.0]
    - [0.004580938885182208, 0.0]
    - [4.948472582004196e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.209337418501501e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01662876981848012, crank_torque_rms_N_m: 0.009472002008582853, negative_torque_fraction: 0.18472222222222223,
    input_power_mean_W: 0.48818893836651905, input_power_peak_W: 1.1389166181843289}
  stable: true
  collocation_multipliers:
  - [0.40468397949448365, 0.0]
  - [0.16536251413470285, 0.0]
  - [0.004580938885182208, 0.0]
  - [4.948472582004196e-09, 0.0]
  arclength: 8.074763123101159
  newton_iterations: 3
- parameter: 10.925273728443372
  piece: 0
  frequency_hz: 10.9252737284
  initial_state: [-0.37555161779224217, -1.0842739539762067, 91.48641360399131, -44.734092599489514]
  metrics:
    stroke_amplitude_deg: 82.58752074992317
    mean_lift_N: 0.05604192449083337
    mean_lift_gf: 5.714685900978761
    mean_drag_N: 0.031128174670219437
    lift_to_drag: 1.8003601266234575
    lift_coefficient: 1.3059666907623932
    aero_power_W: 0.24007948002666468
    damping_power_W: 0.0025500505019937342
    input_power_W: 0.24263309779806827
    rotation_amplitude_deg: 69.06310281189391
    alpha_midstroke_deg: 24.712651941989677
    flip_phase_deg: -20.457928889923245
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.4037160148344358, 0.0]
    - [0.16598262734354158, 0.0]
    - [0.016170405815878145, 0.0]
    - [2.8973202433859144e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4702319849300028e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0165505289994121, crank_torque_rms_N_m: 0.009421161255211676, negative_torque_fraction: 0.18888888888888888,
    input_power_mean_W: 0.48526619556576683, input_power_peak_W: 1.1361196589665157}
  stable: true
  collocation_multipliers:
  - [0.4037160148344358, 0.0]
  - [0.16598262734354158, 0.0]
  - [0.016170405815878145, 0.0]
  - [2.8973202433859144e-09, 0.0]
  arclength: 8.110537882322372
  newton_iterations: 5
- parameter: 10.957034821673455
  piece: 0
  frequency_hz: 10.9570348217
  initial_state: [-0.3945232117374493, -1.0738788749768955, 90.603150414564, -26.782205756285094]
  metrics:
    stroke_amplitude_deg: 82.06510108069979
    mean_lift_N: 0.05570740177644123
    mean_lift_gf: 5.680574077431256
    mean_drag_N: 0.03101494971044994
    lift_to_drag: 1.7961467710415666
    lift_coefficient: 1.3071408077364413
    aero_power_W: 0.2381078952582409
    damping_power_W: 0.002548690737001039
    input_power_W: 0.24066040537239963
    rotation_amplitude_deg: 69.05131004969756
    alpha_midstroke_deg: 24.685894614604575
    flip_phase_deg: -20.398022056923946
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.4065731081347358, 0.0]
    - [0.1652227720978457, 0.0]
    - [0.01862614800124443, 0.0]
    - [3.0110291768004854e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5870401081543935e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01644559428230248, crank_torque_rms_N_m: 0.009353451395688191, negative_torque_fraction: 0.19305555555555556,
    input_power_mean_W: 0.48132081060887477, input_power_peak_W: 1.132198257334018}
  stable: true
  collocation_multipliers:
  - [0.4065731081347358, 0.0]
  - [0.1652227720978457, 0.0]
  - [0.01862614800124443, 0.0]
  - [3.0110291768004854e-09, 0.0]
  arclength: 8.157045069309952
  newton_iterations: 3
- parameter: 10.996977739193206
  piece: 0
  frequency_hz: 10.9969777392
  initial_state: [-0.4179304411497957, -1.0684979636137633, 89.46318374089466, -1.4493813693442266]
  metrics:
    stroke_amplitude_deg: 81.39315297770472
    mean_lift_N: 0.05525338353813964
    mean_lift_gf: 5.634277101572875
    mean_drag_N: 0.03085471662143904
    lift_to_drag: 1.7907597148290602
    lift_coefficient: 1.3084255392810267
    aero_power_W: 0.23546293414392938
    damping_power_W: 0.00254780457776312
    input_power_W: 0.23801492042556774
    rotation_amplitude_deg: 69.03487018136563
    alpha_midstroke_deg: 24.720588808232502
    flip_phase_deg: -20.329525927109476
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.41320129828267105, 0.0]
    - [0.16266101724377524, 0.0]
    - [0.011274462628608511, 0.0]
    - [5.547296168184984e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7569082928753278e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01630713306209122, crank_torque_rms_N_m: 0.009264299118496118, negative_torque_fraction: 0.2,
    input_power_mean_W: 0.47602984104773227, input_power_peak_W: 1.1267584643629047}
  stable: true
  collocation_multipliers:
  - [0.41320129828267105, 0.0]
  - [0.16266101724377524, 0.0]
  - [0.011274462628608511, 0.0]
  - [5.547296168184984e-09, 0.0]
  arclength: 8.217504412393804
  newton_iterations: 3
- parameter: 11.04595151849717
  piece: 0
  frequency_hz: 11.0459515185
  initial_state: [-0.446181909232753, -1.0759504003052696, 88.02016449218061, 35.224296621806204]
  metrics:
    stroke_amplitude_deg: 80.55355489365684
    mean_lift_N: 0.05461987044197507
    mean_lift_gf: 5.56967674404359
    mean_drag_N: 0.03060371607416056
    lift_to_drag: 1.784746346150163
    lift_coefficient: 1.3088429843744707
    aero_power_W: 0.231976532082457
    damping_power_W: 0.002552171942456934
    input_power_W: 0.23453744780650335
    rotation_amplitude_deg: 69.02240753077591
    alpha_midstroke_deg: 24.774339310840258
    flip_phase_deg: -20.338637188007816
    flip_duration: 0.144375
    floquet_multipliers:
    - [0.43171470811448553, 0.0]
    - [0.1527141454773852, 0.0]
    - [0.0002832381813089713, 0.0]
    - [1.4597467014206635e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.728096161695871e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.016128660772701097, crank_torque_rms_N_m: 0.009150179754206608, negative_torque_fraction: 0.20694444444444443,
    input_power_mean_W: 0.4690748956617941, input_power_peak_W: 1.1193897059843274}
  stable: true
  collocation_multipliers:
  - [0.43171470811448553, 0.0]
  - [0.1527141454773852, 0.0]
  - [0.0002832381813089713, 0.0]
  - [1.4597467014206635e-07, 0.0]
  arclength: 8.296101558402812
  newton_iterations: 6
- parameter: 11.08750944158391
  piece: 0
  frequency_hz: 11.0875094416
  initial_state: [-0.4709636217010792, -1.1060621534718618, 86.68204266423722, 82.33116310902417]
  metrics:
    stroke_amplitude_deg: 79.82668440856979
    mean_lift_N: 0.05383468325027524
    mean_lift_gf: 5.489609933083697
    mean_drag_N: 0.030187400861951114
    lift_to_drag: 1.783349401177817
    lift_coefficient: 1.3037987051482138
    aero_power_W: 0.22873441671155273
    damping_power_W: 0.002581561716794025
    input_power_W: 0.2313182401059396
    rotation_amplitude_deg: 69.04037854631645
    alpha_midstroke_deg: 24.81795806357719
    flip_phase_deg: -20.899728228055302
    flip_duration: 0.141375
    floquet_multipliers:
    - [0.44704300338721936, 0.0]
    - [0.1708001005520587, 0.0]
    - [0.027148718676940364, 0.0]
    - [3.7829094075499514e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.777342209625877e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015974059659734075, crank_torque_rms_N_m: 0.009049947453045734, negative_torque_fraction: 0.21388888888888888,
    input_power_mean_W: 0.46263648049483536, input_power_peak_W: 1.1128308920679846}
  stable: true
  collocation_multipliers:
  - [0.44704300338721936, 0.0]
  - [0.1708001005520587, 0.0]
  - [0.027148718676940364, 0.0]
  - [3.7829094075499514e-10, 0.0]
  arclength: 8.37469870441182
  newton_iterations: 11
- parameter: 11.115973990943063
  piece: 0
  frequency_hz: 11.1159739909
  initial_state: [-0.48565028377705655, -1.1321123438436107, 85.81567864779937, 109.21409980436215]
  metrics:
    stroke_amplitude_deg: 79.27692316035431
    mean_lift_N: 0.05340242943117022
    mean_lift_gf: 5.445532310337395
    mean_drag_N: 0.03001630659083408
    lift_to_drag: 1.7791139382710541
    lift_coefficient: 1.3046228161817852
    aero_power_W: 0.22634854974876042
    damping_power_W: 0.0025791706755221213
    input_power_W: 0.2289317479551732
    rotation_amplitude_deg: 69.0275824301258
    alpha_midstroke_deg: 24.825262165674204
    flip_phase_deg: -20.917179257147833
    flip_duration: 0.142875
    floquet_multipliers:
    - [0.41295893371760606, 0.0]
    - [0.18459222112116294, 0.0]
    - [0.024552650690031173, 0.0]
    - [1.6659566011383207e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7592714538884533e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01584942496258415, crank_torque_rms_N_m: 0.008972177226579668, negative_torque_fraction: 0.21805555555555556,
    input_power_mean_W: 0.45786349605664234, input_power_peak_W: 1.106982869850797}
  stable: true
  collocation_multipliers:
  - [0.41295893371760606, 0.0]
  - [0.18459222112116294, 0.0]
  - [0.024552650690031173, 0.0]
  - [1.6659566011383207e-09, 0.0]
  arclength: 8.421856992017224
  newton_iterations: 5
- parameter: 11.140650180370075
  piece: 0
  frequency_hz: 11.1406501804
  initial_state: [-0.49793770663869985, -1.155912428914943, 85.3900205140312, 103.41385307279627]
  metrics:
    stroke_amplitude_deg: 78.79052085037104
    mean_lift_N: 0.053047568954884265
    mean_lift_gf: 5.40934661223601
    mean_drag_N: 0.02989350286989131
    lift_to_drag: 1.7745517875830368
    lift_coefficient: 1.306198074936475
    aero_power_W: 0.22421592632009296
    damping_power_W: 0.00257333192264821
    input_power_W: 0.22679071705407625
    rotation_amplitude_deg: 69.01306959331738
    alpha_midstroke_deg: 24.383856397689524
    flip_phase_deg: -20.83353197251512
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.44048567313886666, 0.0]
    - [0.1784440695983014, 0.0]
    - [0.06264213259252793, 0.0]
    - [1.7590088781861404e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.4324120229601764e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015736596022879204, crank_torque_rms_N_m: 0.008902576710872035, negative_torque_fraction: 0.2222222222222222,
    input_power_mean_W: 0.45358143407016904, input_power_peak_W: 1.1015423581279817}
  stable: true
  collocation_multipliers:
  - [0.44048567313886666, 0.0]
  - [0.1784440695983014, 0.0]
  - [0.06264213259252793, 0.0]
  - [1.7590088781861404e-09, 0.0]
  arclength: 8.48316276590425
  newton_iterations: 7
- parameter: 11.150550466494076
  piece: 0
  frequency_hz: 11.1505504665
  initial_state: [-0.5028317242672582, -1.1637527465990383, 85.40086246924476, 83.44524512009194]
  metrics:
    stroke_amplitude_deg: 78.604160299562
    mean_lift_N: 0.052908819272542304
    mean_lift_gf: 5.395198082173046
    mean_drag_N: 0.029841660264780613
    lift_to_drag: 1.7729851088408024
    lift_coefficient: 1.3066430428604483
    aero_power_W: 0.2233759020075029
    damping_power_W: 0.002571352138773784
    input_power_W: 0.2259574526046277
    rotation_amplitude_deg: 69.00722339963183
    alpha_midstroke_deg: 24.364848860905337
    flip_phase_deg: -20.806778263499716
    flip_duration: 0.145375
    floquet_multipliers:
    - [0.45604354710949857, 0.0]
    - [0.17528342347287226, 0.0]
    - [0.07636187472284114, 0.0]
    - [8.122523244883622e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.51344190398126e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015692200861258797, crank_torque_rms_N_m: 0.008875758953534763, negative_torque_fraction: 0.22361111111111112,
    input_power_mean_W: 0.4519149052885923, input_power_peak_W: 1.0994108900085513}
  stable: true
  collocation_multipliers:
  - [0.45604354710949857, 0.0]
  - [0.17528342347287226, 0.0]
  - [0.07636187472284114, 0.0]
  - [8.122523244883622e-10, 0.0]
  arclength: 8.519946230236465
  newton_iterations: 4
- parameter: 11.16279490140881
  piece: 0
  frequency_hz: 11.1627949014
  initial_state: [-0.5088659396123619, -1.1708276688056847, 85.48989712946526, 46.39296355598449]
  metrics:
    stroke_amplitude_deg: 78.34264899736569
    mean_lift_N: 0.05271673385711035
    mean_lift_gf: 5.375610820933789
    mean_drag_N: 0.029780308087494274
    lift_to_drag: 1.7701876589801915
    lift_coefficient: 1.30773175928628
    aero_power_W: 0.2222316465327334
    damping_power_W: 0.0025679984936217777
    input_power_W: 0.22479124401996553
    rotation_amplitude_deg: 68.99888136049373
    alpha_midstroke_deg: 24.458403429356167
    flip_phase_deg: -20.744522631591
    flip_duration: 0.146375
    floquet_multipliers:
    - [0.41998979592611313, 0.0]
    - [0.18103219889084082, 0.0]
    - [0.03371340411227775, 0.0]
    - [3.7476916463361805e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.737248052638229e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015632244302535805, crank_torque_rms_N_m: 0.00883805279059399, negative_torque_fraction: 0.225,
    input_power_mean_W: 0.4495824879570357, input_power_peak_W: 1.096412926974129}
  stable: true
  collocation_multipliers:
  - [0.41998979592611313, 0.0]
  - [0.18103219889084082, 0.0]
  - [0.03371340411227775, 0.0]
  - [3.7476916463361805e-09, 0.0]
  arclength: 8.567764733868346
  newton_iterations: 5
- parameter: 11.178770275650672
  piece: 0
  frequency_hz: 11.1787702757
  initial_state: [-0.5167790449723231, -1.1730870024768338, 85.66947429234351, -12.679731870454768]
  metrics:
    stroke_amplitude_deg: 78.03353598985947
    mean_lift_N: 0.052479278534170365
    mean_lift_gf: 5.351397116667808
    mean_drag_N: 0.029690854655493926
    lift_to_drag: 1.7675233381825108
    lift_coefficient: 1.3084278826515028
    aero_power_W: 0.22081914985397222
    damping_power_W: 0.002565203858888421
    input_power_W: 0.22338553860234747
    rotation_amplitude_deg: 68.99043678664597
    alpha_midstroke_deg: 24.40688136530555
    flip_phase_deg: -20.701963760089644
    flip_duration: 0.147125
    floquet_multipliers:
    - [0.4129656890880602, 0.0]
    - [0.18186235632176287, 0.0]
    - [0.018678684482575123, 0.0]
    - [5.219647744654393e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.304235422963151e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015558776896369012, crank_torque_rms_N_m: 0.008793252276857117, negative_torque_fraction: 0.22777777777777777,
    input_power_mean_W: 0.4467710770640421, input_power_peak_W: 1.092821808210836}
  stable: true
  collocation_multipliers:
  - [0.4129656890880602, 0.0]
  - [0.18186235632176287, 0.0]
  - [0.018678684482575123, 0.0]
  - [5.219647744654393e-09, 0.0]
  arclength: 8.62992878858979
  newton_iterations: 3
- parameter: 11.200671712422551
  piece: 0
  frequency_hz: 11.2006717124
  initial_state: [-0.5276941273613652, -1.1623746811719586, 85.79934989210446, -91.36529570864403]
  metrics:
    stroke_amplitude_deg: 77.59715964404275
    mean_lift_N: 0.05213266920411989
    mean_lift_gf: 5.316052801325619
    mean_drag_N: 0.029559115970631527
    lift_to_drag: 1.7636748425059912
    lift_coefficient: 1.309310788576211
    aero_power_W: 0.21880822360234958
    damping_power_W: 0.0025622203104074663
    input_power_W: 0.22137629055522887
    rotation_amplitude_deg: 68.97914628136569
    alpha_midstroke_deg: 24.463597236362137
    flip_phase_deg: -20.65138896129009
    flip_duration: 0.148
    floquet_multipliers:
    - [0.4166226079759531, 0.0]
    - [0.1769283972176574, 0.0]
    - [0.009124291304368173, 0.0]
    - [5.4223104521286685e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6410427499499267e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015455160238966382, crank_torque_rms_N_m: 0.008729701632174057, negative_torque_fraction: 0.23055555555555557,
    input_power_mean_W: 0.44275258111443666, input_power_peak_W: 1.08767074861915}
  stable: true
  collocation_multipliers:
  - [0.4166226079759531, 0.0]
  - [0.1769283972176574, 0.0]
  - [0.009124291304368173, 0.0]
  - [5.4223104521286685e-09, 0.0]
  arclength: 8.710742059727668
  newton_iterations: 4
- parameter: 11.232380125721091
  piece: 0
  frequency_hz: 11.2323801257
  initial_state: [-0.5436792976420114, -1.1258083388459241, 85.0736886361085, -130.19147792733082]
  metrics:
    stroke_amplitude_deg: 76.96795560208757
    mean_lift_N: 0.051588934961594904
    mean_lift_gf: 5.260607339060219
    mean_drag_N: 0.029330676461932038
    lift_to_drag: 1.7588730020786127
    lift_coefficient: 1.3095004324379094
    aero_power_W: 0.21582828890789804
    damping_power_W: 0.002562853072965958
    input_power_W: 0.21840579746757194
    rotation_amplitude_deg: 68.96346163493514
    alpha_midstroke_deg: 24.436192595450674
    flip_phase_deg: -20.663467929609972
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.4690392330956334, 0.0]
    - [0.16239102820433807, 0.0]
    - [0.0010194353016665927, 0.0]
    - [8.533743724307454e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.71020956305651e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015304461518245998, crank_torque_rms_N_m: 0.008637339176827625, negative_torque_fraction: 0.23472222222222222,
    input_power_mean_W: 0.4368115950938665, input_power_peak_W: 1.0801142964992883}
  stable: true
  collocation_multipliers:
  - [0.4690392330956334, 0.0]
  - [0.16239102820433807, 0.0]
  - [0.0010194353016665927, 0.0]
  - [8.533743724307454e-08, 0.0]
  arclength: 8.81579931220691
  newton_iterations: 8
- parameter: 11.25415729237005
  piece: 0
  frequency_hz: 11.2541572924
  initial_state: [-0.5556730597256813, -1.0895712488151996, 84.08853233491135, -124.08448704835082]
  metrics:
    stroke_amplitude_deg: 76.5216406678136
    mean_lift_N: 0.05106765004488557
    mean_lift_gf: 5.207451070945283
    mean_drag_N: 0.029059830319800105
    lift_to_drag: 1.757327881233026
    lift_coefficient: 1.306363198319049
    aero_power_W: 0.21359985917150795
    damping_power_W: 0.0025795698337076948
    input_power_W: 0.21618174886573943
    rotation_amplitude_deg: 68.97044060869216
    alpha_midstroke_deg: 24.44909233230545
    flip_phase_deg: -20.98665317647818
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.5942998212525199, 0.0]
    - [0.14024550297814437, 0.10161928324650554]
    - [0.14024550297814437, -0.10161928324650554]
    - [-2.6447706421623896e-12, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0731065577731668e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015197606310229143, crank_torque_rms_N_m: 0.008571113355928885, negative_torque_fraction: 0.2388888888888889,
    input_power_mean_W: 0.432363497760193, input_power_peak_W: 1.074652464828152}
  stable: true
  collocation_multipliers:
  - [0.5942998212525199, 0.0]
  - [0.14024550297814437, 0.10161928324650554]
  - [0.14024550297814437, -0.10161928324650554]
  - [-2.6447706421623896e-12, 0.0]
  arclength: 8.878833663694454
  newton_iterations: 8
- parameter: 11.259794035767548
  piece: 0
  frequency_hz: 11.2597940358
  initial_state: [-0.5592631594715491, -1.0738494211363634, 83.77691388375729, -120.87611361478352]
  metrics:
    stroke_amplitude_deg: 76.40505731663679
    mean_lift_N: 0.05084518933077675
    mean_lift_gf: 5.184766391252543
    mean_drag_N: 0.028910955604596625
    lift_to_drag: 1.75868241874
    lift_coefficient: 1.3033388332715892
    aero_power_W: 0.21297051431652378
    damping_power_W: 0.0025929617637683714
    input_power_W: 0.2155667877251589
    rotation_amplitude_deg: 68.98436736389968
    alpha_midstroke_deg: 24.449732044054056
    flip_phase_deg: -21.30792676931547
    flip_duration: 0.14425000000000002
    floquet_multipliers:
    - [0.4812152215045624, 0.0]
    - [0.17834290840334904, 0.0]
    - [0.07505315161429181, 0.0]
    - [2.891424966042094e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.536250041893673e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015169939932720328, crank_torque_rms_N_m: 0.008553830920245928, negative_torque_fraction: 0.24027777777777778,
    input_power_mean_W: 0.43113357533283964, input_power_peak_W: 1.07323339042799}
  stable: true
  collocation_multipliers:
  - [0.4812152215045624, 0.0]
  - [0.17834290840334904, 0.0]
  - [0.07505315161429181, 0.0]
  - [2.891424966042094e-10, 0.0]
  arclength: 8.897743969140718
  newton_iterations: 4
- parameter: 11.274970123205643
  piece: 0
  frequency_hz: 11.2749701232
  initial_state: [-0.5659500959428716, -1.0554481717851065, 83.13821634331094, -116.21166408103308]
  metrics:
    stroke_amplitude_deg: 76.07189961272033
    mean_lift_N: 0.05054878211905245
    mean_lift_gf: 5.154541267308658
    mean_drag_N: 0.028783460723435975
    lift_to_drag: 1.7561745825058064
    lift_coefficient: 1.3035987808434109
    aero_power_W: 0.21141908859532293
    damping_power_W: 0.0025911006496250476
    input_power_W: 0.21401573756879108
    rotation_amplitude_deg: 68.97935073997179
    alpha_midstroke_deg: 24.532692060969282
    flip_phase_deg: -21.36058103731231
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.39244973285695106, 0.0]
    - [0.2185289771700192, 0.0]
    - [0.013717764803996864, 0.0]
    - [1.2548348981524747e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5924840416538954e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0150889729281268, crank_torque_rms_N_m: 0.008505033222413833, negative_torque_fraction: 0.24166666666666667,
    input_power_mean_W: 0.42803147510187184, input_power_peak_W: 1.0689439840782848}
  stable: true
  collocation_multipliers:
  - [0.39244973285695106, 0.0]
  - [0.2185289771700192, 0.0]
  - [0.013717764803996864, 0.0]
  - [1.2548348981524747e-08, 0.0]
  arclength: 8.92232736622086
  newton_iterations: 6
- parameter: 11.290266784864864
  piece: 0
  frequency_hz: 11.2902667849
  initial_state: [-0.5722810320281484, -1.0408283229981727, 82.51288306757445, -111.90134001257576]
  metrics:
    stroke_amplitude_deg: 75.73135893268154
    mean_lift_N: 0.05028491546978018
    mean_lift_gf: 5.127634357275948
    mean_drag_N: 0.028689547366690955
    lift_to_drag: 1.7527259955366814
    lift_coefficient: 1.3049395298259507
    aero_power_W: 0.2098508446310959
    damping_power_W: 0.0025848864088095632
    input_power_W: 0.21243666606865183
    rotation_amplitude_deg: 68.96645258292872
    alpha_midstroke_deg: 24.501679267787452
    flip_phase_deg: -21.29731963931296
    flip_duration: 0.146625
    floquet_multipliers:
    - [0.38632491015476206, 0.0]
    - [0.21935774832688779, 0.0]
    - [0.03319018203177692, 0.0]
    - [5.291880530803049e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.40144709321826e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015005706357080425, crank_torque_rms_N_m: 0.00845506954153606, negative_torque_fraction: 0.24444444444444444,
    input_power_mean_W: 0.4248733321963341, input_power_peak_W: 1.0644873779979707}
  stable: true
  collocation_multipliers:
  - [0.38632491015476206, 0.0]
  - [0.21935774832688779, 0.0]
  - [0.03319018203177692, 0.0]
  - [5.291880530803049e-09, 0.0]
  arclength: 8.946910763301004
  newton_iterations: 4
- parameter: 11.310126312672363
  piece: 0
  frequency_hz: 11.3101263127
  initial_state: [-0.5803237597109377, -1.023278115803492, 81.70338119962798, -106.07110497593307]
  metrics:
    stroke_amplitude_deg: 75.29101950890731
    mean_lift_N: 0.04994715815674565
    mean_lift_gf: 5.0931926964606316
    mean_drag_N: 0.0285719597526297
    lift_to_drag: 1.748118035625772
    lift_coefficient: 1.3067788236754918
    aero_power_W: 0.20780119206930858
    damping_power_W: 0.0025763610433853974
    input_power_W: 0.2103788772804141
    rotation_amplitude_deg: 68.94906840276916
    alpha_midstroke_deg: 24.549327305467887
    flip_phase_deg: -21.193741787490797
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.3881855918863081, 0.0]
    - [0.21750370105301414, 0.0]
    - [0.038378758505751176, 0.0]
    - [7.713383937026546e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.294204709324616e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014897186593902486, crank_torque_rms_N_m: 0.008390320208228805, negative_torque_fraction: 0.24722222222222223,
    input_power_mean_W: 0.4207577545556464, input_power_peak_W: 1.0586479992871687}
  stable: true
  collocation_multipliers:
  - [0.3881855918863081, 0.0]
  - [0.21750370105301414, 0.0]
  - [0.038378758505751176, 0.0]
  - [7.713383937026546e-09, 0.0]
  arclength: 8.978869179505189
  newton_iterations: 2
- parameter: 11.341350878167852
  piece: 0
  frequency_hz: 11.3413508782
  initial_state: [-0.5926869690085897, -0.9975322242492733, 80.41403949965347, -95.98443493039444]
  metrics:
    stroke_amplitude_deg: 74.59584290118909
    mean_lift_N: 0.049399872453339634
    mean_lift_gf: 5.037385085971217
    mean_drag_N: 0.028376505418742357
    lift_to_drag: 1.7408723070146468
    lift_coefficient: 1.3094218203815122
    aero_power_W: 0.20452120559271747
    damping_power_W: 0.002564321572999655
    input_power_W: 0.20708749317107772
    rotation_amplitude_deg: 68.92294518382386
    alpha_midstroke_deg: 24.50698031719815
    flip_phase_deg: -21.03447867954086
    flip_duration: 0.151
    floquet_multipliers:
    - [0.39672356636312167, 0.0]
    - [0.211101855820047, 0.0]
    - [0.028474607830183244, 0.0]
    - [1.0838401834790272e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.493597756624139e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014725717540175702, crank_torque_rms_N_m: 0.008287827511745451, negative_torque_fraction: 0.2513888888888889,
    input_power_mean_W: 0.41417498638863526, input_power_peak_W: 1.0493518222677276}
  stable: true
  collocation_multipliers:
  - [0.39672356636312167, 0.0]
  - [0.211101855820047, 0.0]
  - [0.028474607830183244, 0.0]
  - [1.0838401834790272e-08, 0.0]
  arclength: 9.030002645431885
  newton_iterations: 3
- parameter: 11.380320669500632
  piece: 0
  frequency_hz: 11.3803206695
  initial_state: [-0.6079023075688613, -0.9673550633940987, 78.75759943964039, -81.02261644791344]
  metrics:
    stroke_amplitude_deg: 73.72416990265666
    mean_lift_N: 0.048659081282539506
    mean_lift_gf: 4.961845409241637
    mean_drag_N: 0.02808841060834077
    lift_to_drag: 1.7323543849109901
    lift_coefficient: 1.3114377907378048
    aero_power_W: 0.2003046298886588
    damping_power_W: 0.0025555172014674987
    input_power_W: 0.2028623966992954
    rotation_amplitude_deg: 68.89434199139305
    alpha_midstroke_deg: 24.527848854906246
    flip_phase_deg: -20.9209099682604
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.42418259527771884, 0.0]
    - [0.19217401255950656, 0.0]
    - [0.0031040753964867015, 0.0]
    - [1.012071867817272e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1089335459436595e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014509833550284412, crank_torque_rms_N_m: 0.008158682447338849, negative_torque_fraction: 0.2569444444444444,
    input_power_mean_W: 0.4057247934397776, input_power_peak_W: 1.0375207672184137}
  stable: true
  collocation_multipliers:
  - [0.42418259527771884, 0.0]
  - [0.19217401255950656, 0.0]
  - [0.0031040753964867015, 0.0]
  - [1.012071867817272e-07, 0.0]
  arclength: 9.09647615113659
  newton_iterations: 6
- parameter: 11.413416818670935
  piece: 0
  frequency_hz: 11.4134168187
  initial_state: [-0.6219957339372151, -0.938283922729511, 77.21280289637845, -61.020681236383254]
  metrics:
    stroke_amplitude_deg: 72.9838758986719
    mean_lift_N: 0.04781534708777538
    mean_lift_gf: 4.875808465457152
    mean_drag_N: 0.027661047972570525
    lift_to_drag: 1.7286166140628665
    lift_coefficient: 1.307358458218361
    aero_power_W: 0.19646649498401758
    damping_power_W: 0.00257372609335488
    input_power_W: 0.1990428492287399
    rotation_amplitude_deg: 68.8923534340054
    alpha_midstroke_deg: 24.55238495541159
    flip_phase_deg: -21.32501385414564
    flip_duration: 0.149625
    floquet_multipliers:
    - [0.7034926606613245, 0.0]
    - [0.15706257360375733, 0.13124041158932007]
    - [0.15706257360375733, -0.13124041158932007]
    - [-6.483023282711227e-13, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.320394768077517e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014323115415966845, crank_torque_rms_N_m: 0.008047067426777384, negative_torque_fraction: 0.2625,
    input_power_mean_W: 0.3980856985098811, input_power_peak_W: 1.0271480307739302}
  stable: true
  collocation_multipliers:
  - [0.7034926606613245, 0.0]
  - [0.15706257360375733, 0.13124041158932007]
  - [0.15706257360375733, -0.13124041158932007]
  - [-6.483023282711227e-13, 0.0]
  arclength: 9.162949656841295
  newton_iterations: 6
- parameter: 11.414852550752311
  piece: 0
  frequency_hz: 11.4148525508
  initial_state: [-0.6233666429693063, -0.9329828197307534, 77.08082260353571, -56.19219318055002]
  metrics:
    stroke_amplitude_deg: 72.95038223433065
    mean_lift_N: 0.04766083915446621
    mean_lift_gf: 4.860053040994244
    mean_drag_N: 0.027539564310813613
    lift_to_drag: 1.730631560345776
    lift_coefficient: 1.3040027290713267
    aero_power_W: 0.19620545270723333
    damping_power_W: 0.0025875274066711066
    input_power_W: 0.1987957094840853
    rotation_amplitude_deg: 68.90885709001017
    alpha_midstroke_deg: 24.568999741442546
    flip_phase_deg: -21.652552826683557
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.7032241599269038, 0.0]
    - [0.18688141698112548, 0.09798003744396226]
    - [0.18688141698112548, -0.09798003744396226]
    - [-1.9344198200361185e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3729522573367259e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014313848480594908, crank_torque_rms_N_m: 0.008041410137091172, negative_torque_fraction: 0.2625,
    input_power_mean_W: 0.39759141900711575, input_power_peak_W: 1.0266125994348951}
  stable: true
  collocation_multipliers:
  - [0.7032241599269038, 0.0]
  - [0.18688141698112548, 0.09798003744396226]
  - [0.18688141698112548, -0.09798003744396226]
  - [-1.9344198200361185e-11, 0.0]
  arclength: 9.179568033267472
  newton_iterations: 4
- parameter: 11.42785386636571
  piece: 0
  frequency_hz: 11.4278538664
  initial_state: [-0.6276346517666868, -0.9250575731723376, 76.48937689200025, -47.752284302105934]
  metrics:
    stroke_amplitude_deg: 72.63384054791999
    mean_lift_N: 0.04734303718159419
    mean_lift_gf: 4.827646258568848
    mean_drag_N: 0.027389604874359274
    lift_to_drag: 1.7285038392764214
    lift_coefficient: 1.303650914979173
    aero_power_W: 0.19469831189530146
    damping_power_W: 0.0025872009137249503
    input_power_W: 0.19728838752450825
    rotation_amplitude_deg: 68.90451673228306
    alpha_midstroke_deg: 24.61258452558868
    flip_phase_deg: -21.782042503753605
    flip_duration: 0.148125
    floquet_multipliers:
    - [0.3097075361248952, 0.03779060727442361]
    - [0.3097075361248952, -0.03779060727442361]
    - [0.014544249026103434, 0.0]
    - [2.322251268450732e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4571133749509696e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014235445902110656, crank_torque_rms_N_m: 0.007995202301776246, negative_torque_fraction: 0.2652777777777778,
    input_power_mean_W: 0.39457677514479644, input_power_peak_W: 1.0221523273608428}
  stable: true
  collocation_multipliers:
  - [0.3097075361248952, 0.03779060727442361]
  - [0.3097075361248952, -0.03779060727442361]
  - [0.014544249026103434, 0.0]
  - [2.322251268450732e-08, 0.0]
  arclength: 9.201171922621501
  newton_iterations: 3
- parameter: 11.444015583155075
  piece: 0
  frequency_hz: 11.4440155832
  initial_state: [-0.6323372466600425, -0.9194366223934026, 75.80232856930009, -40.609530446460745]
  metrics:
    stroke_amplitude_deg: 72.24477564596947
    mean_lift_N: 0.047038107090910906
    mean_lift_gf: 4.79655204283939
    mean_drag_N: 0.02728209281535229
    lift_to_drag: 1.7241385185978633
    lift_coefficient: 1.3055473670015587
    aero_power_W: 0.19288668051669866
    damping_power_W: 0.0025777314031207935
    input_power_W: 0.19546739021880258
    rotation_amplitude_deg: 68.8904642547172
    alpha_midstroke_deg: 24.61719054867907
    flip_phase_deg: -21.694138776149398
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.3058755704016438, 0.045071206400454616]
    - [0.3058755704016438, -0.045071206400454616]
    - [0.041678311279960266, 0.0]
    - [1.1101060802801655e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.52368074275194e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014138998283022359, crank_torque_rms_N_m: 0.007938693946810233, negative_torque_fraction: 0.26666666666666666,
    input_power_mean_W: 0.3909347804539583, input_power_peak_W: 1.0166628414947776}
  stable: true
  collocation_multipliers:
  - [0.3058755704016438, 0.045071206400454616]
  - [0.3058755704016438, -0.045071206400454616]
  - [0.041678311279960266, 0.0]
  - [1.1101060802801655e-08, 0.0]
  arclength: 9.22925697878174
  newton_iterations: 3
- parameter: 11.465069278565048
  piece: 0
  frequency_hz: 11.4650692786
  initial_state: [-0.6382731530884963, -0.9136687361219216, 74.90841608788094, -31.574193833699756]
  metrics:
    stroke_amplitude_deg: 71.73835689974547
    mean_lift_N: 0.046645777159097054
    mean_lift_gf: 4.756545523608679
    mean_drag_N: 0.02714729107211458
    lift_to_drag: 1.7182479472882333
    lift_coefficient: 1.308183559905057
    aero_power_W: 0.19051696000966398
    damping_power_W: 0.002565002568170925
    input_power_W: 0.19308506976029338
    rotation_amplitude_deg: 68.86829028939317
    alpha_midstroke_deg: 24.621589710383244
    flip_phase_deg: -21.54849457297108
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.3052838632258804, 0.038897680238306316]
    - [0.3052838632258804, -0.038897680238306316]
    - [0.04768678852197397, 0.0]
    - [1.352207581541848e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6092297878531995e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014013316343171173, crank_torque_rms_N_m: 0.007865199796653205, negative_torque_fraction: 0.2708333333333333,
    input_power_mean_W: 0.3861701396008897, input_power_peak_W: 1.0094794391942237}
  stable: true
  collocation_multipliers:
  - [0.3052838632258804, 0.038897680238306316]
  - [0.3052838632258804, -0.038897680238306316]
  - [0.04768678852197397, 0.0]
  - [1.352207581541848e-08, 0.0]
  arclength: 9.265767551790049
  newton_iterations: 2
- parameter: 11.498081449287994
  piece: 0
  frequency_hz: 11.4980814493
  initial_state: [-0.6473320740545843, -0.907310641998163, 73.49720650290669, -16.821582026892028]
  metrics:
    stroke_amplitude_deg: 70.94586124669053
    mean_lift_N: 0.04601330338785521
    mean_lift_gf: 4.692051147726819
    mean_drag_N: 0.02692261098149635
    lift_to_drag: 1.7090951326927284
    lift_coefficient: 1.311870881648618
    aero_power_W: 0.18676300238105326
    damping_power_W: 0.0025473497301737114
    input_power_W: 0.18931367218928657
    rotation_amplitude_deg: 68.83424540351716
    alpha_midstroke_deg: 24.673001621932112
    flip_phase_deg: -21.32984331034247
    flip_duration: 0.155875
    floquet_multipliers:
    - [0.3218887674891363, 0.0]
    - [0.2898387616201322, 0.0]
    - [0.03392851444264914, 0.0]
    - [1.4513098901573295e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7537444713913842e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013816525662832485, crank_torque_rms_N_m: 0.007750200532973513, negative_torque_fraction: 0.275,
    input_power_mean_W: 0.3786273442819079, input_power_peak_W: 0.998169044148786}
  stable: true
  collocation_multipliers:
  - [0.3218887674891363, 0.0]
  - [0.2898387616201322, 0.0]
  - [0.03392851444264914, 0.0]
  - [1.4513098901573295e-08, 0.0]
  arclength: 9.324184468603343
  newton_iterations: 2
- parameter: 11.547350031128433
  piece: 0
  frequency_hz: 11.5473500311
  initial_state: [-0.6607936080939218, -0.9047778430865219, 71.33547110029089, 9.51550801761008]
  metrics:
    stroke_amplitude_deg: 69.76195984700509
    mean_lift_N: 0.044960177286097795
    mean_lift_gf: 4.584662171699591
    mean_drag_N: 0.026498946852046117
    lift_to_drag: 1.6966778920357808
    lift_coefficient: 1.3144333791300544
    aero_power_W: 0.18098031816618237
    damping_power_W: 0.0025346507761837746
    input_power_W: 0.1835151633646242
    rotation_amplitude_deg: 68.79097681499617
    alpha_midstroke_deg: 24.63042444874197
    flip_phase_deg: -21.196901619054106
    flip_duration: 0.15737500000000001
    floquet_multipliers:
    - [0.42785427129201187, 0.0]
    - [0.20114287945649467, 0.0]
    - [7.00843732614676e-07, 0.0]
    - [0.000793094280184374, 0.0]
    stable: true
    periodicity_residual: 6.101659957568651e-05
  verification: {status: verified, energy_balance_error: 1.059434296801848e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01352052204153612, crank_torque_rms_N_m: 0.007577686234421163, negative_torque_fraction: 0.28194444444444444,
    input_power_mean_W: 0.3670303267444534, input_power_peak_W: 0.9809698497813781}
  stable: true
  collocation_multipliers:
  - [0.42645993137781957, 0.0]
  - [0.20139008690402496, 0.0]
  - [0.0006938404091843901, 0.0]
  - [5.88652013966438e-07, 0.0]
  arclength: 9.417651535504614
  newton_iterations: 7
- parameter: 11.565987527030686
  piece: 0
  frequency_hz: 11.565987527
  initial_state: [-0.667573462407263, -0.9110834920992691, 70.40294005872028, 32.2222613726264]
  metrics:
    stroke_amplitude_deg: 69.31001484200488
    mean_lift_N: 0.04428739241018789
    mean_lift_gf: 4.516057207118424
    mean_drag_N: 0.026104218023844845
    lift_to_drag: 1.696560776872675
    lift_coefficient: 1.3074806146421092
    aero_power_W: 0.17845612451426984
    damping_power_W: 0.0025621022467140825
    input_power_W: 0.18101854175019513
    rotation_amplitude_deg: 68.80748068246322
    alpha_midstroke_deg: 24.656260972758286
    flip_phase_deg: -21.824935018303496
    flip_duration: 0.1525
    floquet_multipliers:
    - [1.1730441862284322, 0.0]
    - [0.20119430950236683, 0.16197764804660786]
    - [0.20119430950236683, -0.16197764804660786]
    - [7.591725783385291e-10, 0.0]
    stable: false
    periodicity_residual: 0.0016829164760981943
  verification: {status: verified, energy_balance_error: 1.740093628877051e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013402174500498975, crank_torque_rms_N_m: 0.00750879574210847, negative_torque_fraction: 0.2847222222222222,
    input_power_mean_W: 0.36203708352343383, input_power_peak_W: 0.9739526784156926}
  stable: false
  collocation_multipliers:
  - [1.201140805499508, 0.0]
  - [0.1983344520559795, 0.160163151533472]
  - [0.1983344520559795, -0.160163151533472]
  - [9.822171070345607e-10, 0.0]
  arclength: 9.473731775645376
  newton_iterations: 6
- parameter: 11.576804119999787
  piece: 0
  frequency_hz: 11.57680412
  initial_state: [-0.6701982225094768, -0.9186206853342139, 69.90618321960845, 46.775143543214774]
  metrics:
    stroke_amplitude_deg: 69.02379155580067
    mean_lift_N: 0.04390460638646974
    mean_lift_gf: 4.477023895669748
    mean_drag_N: 0.025883651178118645
    lift_to_drag: 1.6962292562335846
    lift_coefficient: 1.304510758599597
    aero_power_W: 0.17705789606872432
    damping_power_W: 0.0025708241696189823
    input_power_W: 0.17962910163977633
    rotation_amplitude_deg: 68.81681799858352
    alpha_midstroke_deg: 24.67793615623209
    flip_phase_deg: -22.218260965930508
    flip_duration: 0.151875
    floquet_multipliers:
    - [0.3078958374074333, 0.12590085963203812]
    - [0.3078958374074333, -0.12590085963203812]
    - [0.01921929931180043, 0.0]
    - [3.1886979759992394e-08, 0.0]
    stable: true
    periodicity_residual: 0.000622203947892012
  verification: {status: verified, energy_balance_error: 2.1232719505935733e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01333049734314317, crank_torque_rms_N_m: 0.007467654928117164, negative_torque_fraction: 0.2861111111111111,
    input_power_mean_W: 0.3592582032833219, input_power_peak_W: 0.9696497863383521}
  stable: true
  collocation_multipliers:
  - [0.3066559728286441, 0.12678600919132002]
  - [0.3066559728286441, -0.12678600919132002]
  - [0.018804861154917592, 0.0]
  - [2.5477041174760662e-08, 0.0]
  arclength: 9.501771895715757
  newton_iterations: 6
- parameter: 11.591702677936883
  piece: 0
  frequency_hz: 11.5917026779
  initial_state: [-0.6727138274298191, -0.9231698356509075, 69.29055097315909, 54.04688666698828]
  metrics:
    stroke_amplitude_deg: 68.64711067996069
    mean_lift_N: 0.043614364263563084
    mean_lift_gf: 4.447427435828043
    mean_drag_N: 0.025783537956023932
    lift_to_drag: 1.6915585571674134
    lift_coefficient: 1.3067819461542978
    aero_power_W: 0.17535190921650598
    damping_power_W: 0.002559671958755924
    input_power_W: 0.17791199093976573
    rotation_amplitude_deg: 68.79958621787242
    alpha_midstroke_deg: 24.717515282756104
    flip_phase_deg: -22.117152492549206
    flip_duration: 0.153875
    floquet_multipliers:
    - [0.30371416635684156, 0.12639016591752952]
    - [0.30371416635684156, -0.12639016591752952]
    - [0.04811999746029866, 0.0]
    - [1.5138413916253782e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.303186545555851e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013238874890606198, crank_torque_rms_N_m: 0.007414936311765212, negative_torque_fraction: 0.28888888888888886,
    input_power_mean_W: 0.3558239817933118, input_power_peak_W: 0.9642245383055127}
  stable: true
  collocation_multipliers:
  - [0.30371416635684156, 0.12639016591752952]
  - [0.30371416635684156, -0.12639016591752952]
  - [0.04811999746029866, 0.0]
  - [1.5138413916253782e-08, 0.0]
  arclength: 9.529812015786138
  newton_iterations: 3
- parameter: 11.611034847191895
  piece: 0
  frequency_hz: 11.6110348472
  initial_state: [-0.6758683638184596, -0.9295248290962519, 68.49737036040372, 62.82897798931267]
  metrics:
    stroke_amplitude_deg: 68.16311230201755
    mean_lift_N: 0.04324582355724709
    mean_lift_gf: 4.409846742490768
    mean_drag_N: 0.025659984546814944
    lift_to_drag: 1.6853409821174268
    lift_coefficient: 1.3098334057798418
    aero_power_W: 0.1731511180517981
    damping_power_W: 0.0025450162424212495
    input_power_W: 0.17569657572294453
    rotation_amplitude_deg: 68.77401403051869
    alpha_midstroke_deg: 24.73454422925216
    flip_phase_deg: -21.956793410708524
    flip_duration: 0.15662500000000001
    floquet_multipliers:
    - [0.30258505894139875, 0.12404567923398375]
    - [0.30258505894139875, -0.12404567923398375]
    - [0.055844362817588436, 0.0]
    - [1.579415167930573e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.512449223208083e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013120767041899316, crank_torque_rms_N_m: 0.007347332149618244, negative_torque_fraction: 0.2902777777777778,
    input_power_mean_W: 0.35139315137428384, input_power_peak_W: 0.9572161592085927}
  stable: true
  collocation_multipliers:
  - [0.30258505894139875, 0.12404567923398375]
  - [0.30258505894139875, -0.12404567923398375]
  - [0.055844362817588436, 0.0]
  - [1.579415167930573e-08, 0.0]
  arclength: 9.566264171877634
  newton_iterations: 2
- parameter: 11.640667681332028
  piece: 0
  frequency_hz: 11.6406676813
  initial_state: [-0.6805378694629841, -0.9411543700395107, 67.27581897749282, 76.44630989730787]
  metrics:
    stroke_amplitude_deg: 67.42158235321918
    mean_lift_N: 0.04266843564162705
    mean_lift_gf: 4.350969560617239
    mean_drag_N: 0.025460587622065226
    lift_to_drag: 1.6758621707791523
    lift_coefficient: 1.314212602369631
    aero_power_W: 0.16975022232898068
    damping_power_W: 0.002524393883542727
    input_power_W: 0.17227510149605746
    rotation_amplitude_deg: 68.7400654874255
    alpha_midstroke_deg: 24.72282433342742
    flip_phase_deg: -21.710580974742367
    flip_duration: 0.16062500000000002
    floquet_multipliers:
    - [0.3028640288477745, 0.11653834087411785]
    - [0.3028640288477745, -0.11653834087411785]
    - [0.046681976809676756, 0.0]
    - [2.2779421320251408e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.816910452151431e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012940167652569503, crank_torque_rms_N_m: 0.007244011567386354, negative_torque_fraction: 0.29444444444444445,
    input_power_mean_W: 0.3445502029591465, input_power_peak_W: 0.9464499716913922}
  stable: true
  collocation_multipliers:
  - [0.3028640288477745, 0.11653834087411785]
  - [0.3028640288477745, -0.11653834087411785]
  - [0.046681976809676756, 0.0]
  - [2.2779421320251408e-08, 0.0]
  arclength: 9.624587621624027
  newton_iterations: 2
- parameter: 11.682844969199278
  piece: 0
  frequency_hz: 11.6828449692
  initial_state: [-0.687082451343459, -0.96406344599724, 65.53416485885673, 98.11990445163737]
  metrics:
    stroke_amplitude_deg: 66.372762739914
    mean_lift_N: 0.04179343035741988
    mean_lift_gf: 4.261743853142498
    mean_drag_N: 0.025130768992546952
    lift_to_drag: 1.6630382607796277
    lift_coefficient: 1.3186926091943552
    aero_power_W: 0.16483842063789522
    damping_power_W: 0.002502956301181441
    input_power_W: 0.16734190861466777
    rotation_amplitude_deg: 68.69494576102025
    alpha_midstroke_deg: 24.795927716479202
    flip_phase_deg: -21.450222981402945
    flip_duration: 0.16387500000000002
    floquet_multipliers:
    - [0.30699220642252323, 0.0850607434750985]
    - [0.30699220642252323, -0.0850607434750985]
    - [0.013093627336854055, 0.0]
    - [9.8915040923418e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1771813499127545e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012684189445019426, crank_torque_rms_N_m: 0.0070978879497323125, negative_torque_fraction: 0.3,
    input_power_mean_W: 0.3346838171739736, input_power_peak_W: 0.9310890128028395}
  stable: true
  collocation_multipliers:
  - [0.30699220642252323, 0.0850607434750985]
  - [0.30699220642252323, -0.0850607434750985]
  - [0.013093627336854055, 0.0]
  - [9.8915040923418e-08, 0.0]
  arclength: 9.717905141218257
  newton_iterations: 2
- parameter: 11.72246638742585
  piece: 0
  frequency_hz: 11.7224663874
  initial_state: [-0.6945590789808291, -1.0122041077820816, 63.876228829687, 134.41806799497672]
  metrics:
    stroke_amplitude_deg: 65.3786595159349
    mean_lift_N: 0.04069601937232192
    mean_lift_gf: 4.149839075762052
    mean_drag_N: 0.024591117463943032
    lift_to_drag: 1.654907282354812
    lift_coefficient: 1.3144815253365802
    aero_power_W: 0.15980707954617077
    damping_power_W: 0.002516518672447424
    input_power_W: 0.1623227526043119
    rotation_amplitude_deg: 68.6792893974295
    alpha_midstroke_deg: 24.797956710775544
    flip_phase_deg: -21.845748222764826
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.747571536012543, 0.0]
    - [0.13025942819519948, 0.16768448403673555]
    - [0.13025942819519948, -0.16768448403673555]
    - [4.871776268769006e-09, 0.0]
    stable: true
    periodicity_residual: 0.0006229322321249458
  verification: {status: verified, energy_balance_error: -5.209462584449339e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012434809652723602, crank_torque_rms_N_m: 0.006956114608481721, negative_torque_fraction: 0.3055555555555556,
    input_power_mean_W: 0.3246455051846648, input_power_peak_W: 0.9158787993383563}
  stable: true
  collocation_multipliers:
  - [0.7510923155224136, 0.0]
  - [0.12998833278264788, 0.16697387776008044]
  - [0.12998833278264788, -0.16697387776008044]
  - [6.657713336109169e-09, 0.0]
  arclength: 9.867213172569024
  newton_iterations: 7
- parameter: 11.721924226410609
  piece: 0
  frequency_hz: 11.7219242264
  initial_state: [-0.6954627625435416, -1.0269640285091235, 63.90186688515106, 144.63739666865098]
  metrics:
    stroke_amplitude_deg: 65.38445994017965
    mean_lift_N: 0.04054450214210444
    mean_lift_gf: 4.134388618142224
    mean_drag_N: 0.02445727453542527
    lift_to_drag: 1.6577686153613536
    lift_coefficient: 1.3094762980271593
    aero_power_W: 0.15965895256723828
    damping_power_W: 0.0025347122159475955
    input_power_W: 0.16219277247727037
    rotation_amplitude_deg: 68.69649079655689
    alpha_midstroke_deg: 24.860467724982154
    flip_phase_deg: -22.27251604697261
    flip_duration: 0.1565
    floquet_multipliers:
    - [1.711299106299353, 0.0]
    - [0.20824093125258375, 0.1943829341085523]
    - [0.20824093125258375, -0.1943829341085523]
    - [1.259799205538711e-09, 0.0]
    stable: false
    periodicity_residual: 0.00018760539083122185
  verification: {status: verified, energy_balance_error: -5.5015146598013504e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012431955455634731, crank_torque_rms_N_m: 0.006954744000559073, negative_torque_fraction: 0.30694444444444446,
    input_power_mean_W: 0.3243855449566969, input_power_peak_W: 0.915626225650991}
  stable: false
  collocation_multipliers:
  - [1.728630903421443, 0.0]
  - [0.20729185874143058, 0.1933778656640437]
  - [0.20729185874143058, -0.1933778656640437]
  - [1.1882511676323954e-09, 0.0]
  arclength: 9.889609377271638
  newton_iterations: 4
- parameter: 11.720132225266118
  piece: 0
  frequency_hz: 11.7201322253
  initial_state: [-0.6957126885079781, -1.0365098623662785, 63.99274186432753, 151.10697985258]
  metrics:
    stroke_amplitude_deg: 65.42246225372622
    mean_lift_N: 0.04047610431207765
    mean_lift_gf: 4.127413980521141
    mean_drag_N: 0.024380747422798284
    lift_to_drag: 1.6601666720942565
    lift_coefficient: 1.306148284300687
    aero_power_W: 0.15975443120218707
    damping_power_W: 0.002546274641958037
    input_power_W: 0.16229977710564092
    rotation_amplitude_deg: 68.70966655996492
    alpha_midstroke_deg: 24.799655580551562
    flip_phase_deg: -22.574142346004184
    flip_duration: 0.155
    floquet_multipliers:
    - [1.0727756734580582, 0.0]
    - [0.21774350879141394, 0.14938515956251275]
    - [0.21774350879141394, -0.14938515956251275]
    - [2.4231288701845008e-09, 0.0]
    stable: false
    periodicity_residual: 0.00038345030443496977
  verification: {status: verified, energy_balance_error: -5.7223646313973615e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012439077276456788, crank_torque_rms_N_m: 0.006958939986014615, negative_torque_fraction: 0.3055555555555556,
    input_power_mean_W: 0.3245995542263965, input_power_peak_W: 0.9160106975541503}
  stable: false
  collocation_multipliers:
  - [1.0776978969701916, 0.0]
  - [0.2174064914996161, 0.14965539698503183]
  - [0.2174064914996161, -0.14965539698503183]
  - [3.057964368259526e-09, 0.0]
  arclength: 9.904166910328337
  newton_iterations: 3
- parameter: 11.733313073704732
  piece: 0
  frequency_hz: 11.7333130737
  initial_state: [-0.696657015096961, -1.0566419766324195, 63.53509596558823, 163.21610753239835]
  metrics:
    stroke_amplitude_deg: 65.07602533796067
    mean_lift_N: 0.040153249679855035
    mean_lift_gf: 4.094491970229899
    mean_drag_N: 0.024234640708682042
    lift_to_drag: 1.6568535165231546
    lift_coefficient: 1.3066218414854645
    aero_power_W: 0.1582478905080788
    damping_power_W: 0.00254095755940253
    input_power_W: 0.1607878237377772
    rotation_amplitude_deg: 68.70338945701789
    alpha_midstroke_deg: 24.838184150116483
    flip_phase_deg: -22.68668048873424
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.2991037093586407, 0.19250822050620436]
    - [0.2991037093586407, -0.19250822050620436]
    - [0.029595503775406026, 0.0]
    - [5.372617307416838e-08, 0.0]
    stable: true
    periodicity_residual: 0.0009222871282254292
  verification: {status: verified, energy_balance_error: -6.370692010901311e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01235707834861508, crank_torque_rms_N_m: 0.006912775803244217, negative_torque_fraction: 0.30694444444444446,
    input_power_mean_W: 0.3215756475230016, input_power_peak_W: 0.9109957009429752}
  stable: true
  collocation_multipliers:
  - [0.299324038545313, 0.19222877617536546]
  - [0.299324038545313, -0.19222877617536546]
  - [0.029176767373189187, 0.0]
  - [5.710857520265049e-08, 0.0]
  arclength: 9.923091703302047
  newton_iterations: 4
- parameter: 11.772983971650072
  piece: 1
  frequency_hz: 11.7729839717
  initial_state: [-0.6987419850759212, -1.0881484466613995, 62.06869567764399, 179.265134582157]
  metrics:
    stroke_amplitude_deg: 64.07355384982503
    mean_lift_N: 0.039415932695113516
    mean_lift_gf: 4.019306561885406
    mean_drag_N: 0.023990770331534638
    lift_to_drag: 1.6429623622090739
    lift_coefficient: 1.3141763508059434
    aero_power_W: 0.15394161083724603
    damping_power_W: 0.0025063140452652997
    input_power_W: 0.15644944195486196
    rotation_amplitude_deg: 68.65415489625897
    alpha_midstroke_deg: 24.876471879545957
    flip_phase_deg: -22.32954130933313
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.2932922798419243, 0.18809794270085195]
    - [0.2932922798419243, -0.18809794270085195]
    - [0.06177437255536811, 0.0]
    - [3.2849638352393906e-08, 0.0]
    stable: true
    periodicity_residual: 0.001114895243491488
  verification: {status: verified, energy_balance_error: 9.696885662723681e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01212204008336043, crank_torque_rms_N_m: 0.00678081681900315, negative_torque_fraction: 0.3125,
    input_power_mean_W: 0.3128988838256258, input_power_peak_W: 0.8966896084610183}
  stable: true
  collocation_multipliers:
  - [0.2931146469367232, 0.18742534335549554]
  - [0.2931146469367232, -0.18742534335549554]
  - [0.06330983030785395, 0.0]
  - [3.529918446470871e-08, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 11.806746809512052
  piece: 1
  frequency_hz: 11.8067468095
  initial_state: [-0.7003497965079893, -1.1165562411941228, 60.825641208589154, 192.43154558030258]
  metrics:
    stroke_amplitude_deg: 63.228868385667724
    mean_lift_N: 0.038776858110728375
    mean_lift_gf: 3.95413909038544
    mean_drag_N: 0.023773283186813914
    lift_to_drag: 1.6311107643826135
    lift_coefficient: 1.320060603549218
    aero_power_W: 0.15027427209683442
    damping_power_W: 0.0024799291101966245
    input_power_W: 0.15275571631714985
    rotation_amplitude_deg: 68.6114522999702
    alpha_midstroke_deg: 24.915102841886615
    flip_phase_deg: -22.014925894392128
    flip_duration: 0.168
    floquet_multipliers:
    - [0.2923935012024282, 0.1806361424944243]
    - [0.2923935012024282, -0.1806361424944243]
    - [0.04932302796072597, 0.0]
    - [3.0673421500990525e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.918516670510424e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011924373287457815, crank_torque_rms_N_m: 0.006670222531178555, negative_torque_fraction: 0.31527777777777777,
    input_power_mean_W: 0.30551143256205593, input_power_peak_W: 0.884597446563059}
  stable: true
  collocation_multipliers:
  - [0.2923935012024282, 0.1806361424944243]
  - [0.2923935012024282, -0.1806361424944243]
  - [0.04932302796072597, 0.0]
  - [3.0673421500990525e-08, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 11.851239620643767
  piece: 1
  frequency_hz: 11.8512396206
  initial_state: [-0.7024593805844299, -1.1612038099892898, 59.49063267595946, 188.16361055013235]
  metrics:
    stroke_amplitude_deg: 62.12360987008764
    mean_lift_N: 0.03787999121755426
    mean_lift_gf: 3.862684119200161
    mean_drag_N: 0.023438692391549405
    lift_to_drag: 1.6161307373619327
    lift_coefficient: 1.325810685458187
    aero_power_W: 0.14537831673993995
    damping_power_W: 0.002454136850733231
    input_power_W: 0.14783090445066552
    rotation_amplitude_deg: 68.55789428399423
    alpha_midstroke_deg: 24.904335451718236
    flip_phase_deg: -21.69397857824497
    flip_duration: 0.17187500000000003
    floquet_multipliers:
    - [0.295087347181565, 0.14689100847875924]
    - [0.295087347181565, -0.14689100847875924]
    - [0.013133826953674509, 0.0]
    - [5.749550699103977e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.047913501861847e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011665699372461386, crank_torque_rms_N_m: 0.006525797047391244, negative_torque_fraction: 0.32083333333333336,
    input_power_mean_W: 0.29566180878879667, input_power_peak_W: 0.8686692095079717}
  stable: true
  collocation_multipliers:
  - [0.295087347181565, 0.14689100847875924]
  - [0.295087347181565, -0.14689100847875924]
  - [0.013133826953674509, 0.0]
  - [5.749550699103977e-07, 0.0]
  arclength: 0.13
  newton_iterations: 6
- parameter: 11.875642561600888
  piece: 1
  frequency_hz: 11.8756425616
  initial_state: [-0.7040064272334807, -1.1866645151321105, 59.50257202032689, 114.10921453756168]
  metrics:
    stroke_amplitude_deg: 61.518741582348774
    mean_lift_N: 0.03732380710501965
    mean_lift_gf: 3.805969123504933
    mean_drag_N: 0.023199952488169
    lift_to_drag: 1.608788083684793
    lift_coefficient: 1.3266897882337614
    aero_power_W: 0.14259143335705757
    damping_power_W: 0.002448945584838876
    input_power_W: 0.14503733666945345
    rotation_amplitude_deg: 68.53694704744748
    alpha_midstroke_deg: 24.949166587069403
    flip_phase_deg: -21.662465593018467
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.303986150724895, 0.10773089893539282]
    - [0.303986150724895, -0.10773089893539282]
    - [-3.95455193587168e-05, 5.056951367535513e-05]
    - [-3.95455193587168e-05, -5.056951367535513e-05]
    stable: true
    periodicity_residual: 0.004484868585884858
  verification: {status: verified, energy_balance_error: -2.097578811670445e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011522992534641572, crank_torque_rms_N_m: 0.006446137919380087, negative_torque_fraction: 0.3236111111111111,
    input_power_mean_W: 0.290074673176281, input_power_peak_W: 0.8598095536522294}
  stable: true
  collocation_multipliers:
  - [0.31744570686107965, 0.09856630675955123]
  - [0.31744570686107965, -0.09856630675955123]
  - [-0.0010483260837193798, 0.0]
  - [-2.1651492424558277e-06, 0.0]
  arclength: 0.21000000000000002
  newton_iterations: 4
- parameter: 11.895257891316628
  piece: 1
  frequency_hz: 11.8952578913
  initial_state: [-0.7066475228364736, -1.1938738488610119, 60.49982650840415, -59.20566338033236]
  metrics:
    stroke_amplitude_deg: 61.03019368728621
    mean_lift_N: 0.0367247099223901
    mean_lift_gf: 3.744878212477258
    mean_drag_N: 0.022876483721758323
    lift_to_drag: 1.6053476735788914
    lift_coefficient: 1.3220069084464479
    aero_power_W: 0.1401076457990414
    damping_power_W: 0.0024635303872077357
    input_power_W: 0.14257339044633258
    rotation_amplitude_deg: 68.53567678897888
    alpha_midstroke_deg: 24.949919077354192
    flip_phase_deg: -22.03692786866274
    flip_duration: 0.16687500000000002
    floquet_multipliers:
    - [0.6323369979902337, 0.0]
    - [0.1042826505908888, 0.16197915096270188]
    - [0.1042826505908888, -0.16197915096270188]
    - [2.1954637129234977e-08, 0.0]
    stable: true
    periodicity_residual: 0.006042623381330453
  verification: {status: verified, energy_balance_error: 1.5530668636813925e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011401569078469058, crank_torque_rms_N_m: 0.006379226616129872, negative_torque_fraction: 0.3263888888888889,
    input_power_mean_W: 0.28514678090371953, input_power_peak_W: 0.8521545226248618}
  stable: true
  collocation_multipliers:
  - [1.2115488125482523, 0.0]
  - [0.11687029375863617, 0.1554994967812876]
  - [0.11687029375863617, -0.1554994967812876]
  - [1.7719881960086806e-08, 0.0]
  arclength: 0.31400000000000006
  newton_iterations: 7
- parameter: 11.896092772967691
  piece: 1
  frequency_hz: 11.896092773
  initial_state: [-0.706900108321585, -1.1924432309598165, 60.62266981333979, -75.13976072565616]
  metrics:
    stroke_amplitude_deg: 61.00768290859122
    mean_lift_N: 0.03668210447575157
    mean_lift_gf: 3.74053366600741
    mean_drag_N: 0.02284906407226073
    lift_to_drag: 1.6054094977257496
    lift_coefficient: 1.3212623765307998
    aero_power_W: 0.13997453006670033
    damping_power_W: 0.0024658984672604415
    input_power_W: 0.14244236498601828
    rotation_amplitude_deg: 68.53668552798231
    alpha_midstroke_deg: 24.968457467752554
    flip_phase_deg: -22.0956637204364
    flip_duration: 0.166375
    floquet_multipliers:
    - [0.5769586587153397, 0.0]
    - [0.10370454296618936, 0.18759692723809127]
    - [0.10370454296618936, -0.18759692723809127]
    - [1.9726330746694328e-08, 0.0]
    stable: true
    periodicity_residual: 0.026128384402414856
  verification: {status: verified, energy_balance_error: 1.3594635680934912e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011395554856961329, crank_torque_rms_N_m: 0.006375898355556521, negative_torque_fraction: 0.3263888888888889,
    input_power_mean_W: 0.2848847299602723, input_power_peak_W: 0.8517647968995187}
  stable: true
  collocation_multipliers:
  - [1.0960825988364093, 0.0]
  - [0.1387320016613628, 0.21346390067621285]
  - [0.1387320016613628, -0.21346390067621285]
  - [6.6132267416504436e-09, 0.0]
  arclength: 0.34520000000000006
  newton_iterations: 6
- parameter: 11.927292772967691
  piece: 1
  frequency_hz: 11.927292773
  initial_state: [-0.7090038826458153, -1.1128751809743849, 61.090795567109915, -228.50705653469745]
  metrics:
    stroke_amplitude_deg: 60.200616560402175
    mean_lift_N: 0.035727108417280315
    mean_lift_gf: 3.6431511695920946
    mean_drag_N: 0.02232000760586358
    lift_to_drag: 1.6006763549621112
    lift_coefficient: 1.314694363666608
    aero_power_W: 0.13646648564111788
    damping_power_W: 0.002478131107939112
    input_power_W: 0.13894733055834876
    rotation_amplitude_deg: 68.54011861995446
    alpha_midstroke_deg: 25.07449529893608
    flip_phase_deg: -23.041746688941895
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.27727824300019477, 0.257492365749319]
    - [0.27727824300019477, -0.257492365749319]
    - [0.0587164806596876, 0.0]
    - [8.769784729724135e-08, 0.0]
    stable: true
    periodicity_residual: 8.564737102480151e-05
  verification: {status: verified, energy_balance_error: 1.953120855843266e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.011206921881504708, crank_torque_rms_N_m: 0.0062727832203174514, negative_torque_fraction: 0.33055555555555555,
    input_power_mean_W: 0.2778946610320945, input_power_peak_W: 0.8398623113305832}
  stable: true
  collocation_multipliers:
  - [0.27297118780201785, 0.263948941057586]
  - [0.27297118780201785, -0.263948941057586]
  - [0.06566871779321515, 0.0]
  - [8.125758419822266e-08, 0.0]
  arclength: 0.37640000000000007
  newton_iterations: 7
- parameter: 11.943147691148292
  piece: 1
  frequency_hz: 11.9431476911
  initial_state: [-0.7084379425404815, -1.1007754834942878, 60.49620847318392, -228.58537667991894]
  metrics:
    stroke_amplitude_deg: 59.812843321768945
    mean_lift_N: 0.035458773410581394
    mean_lift_gf: 3.6157886139080517
    mean_drag_N: 0.02223601276946993
    lift_to_drag: 1.594655200921018
    lift_coefficient: 1.3182864186353025
    aero_power_W: 0.1349430000256499
    damping_power_W: 0.0024632360208648465
    input_power_W: 0.13740824177444197
    rotation_amplitude_deg: 68.52151401080472
    alpha_midstroke_deg: 24.461181076446316
    flip_phase_deg: -22.880514298160065
    flip_duration: 0.1685
    floquet_multipliers:
    - [0.2642304893549524, 0.27491322223381026]
    - [0.2642304893549524, -0.27491322223381026]
    - [0.08083063390810821, 0.0]
    - [6.005269455415864e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4596853153168259e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01112129639543269, crank_torque_rms_N_m: 0.006225840857938065, negative_torque_fraction: 0.33194444444444443,
    input_power_mean_W: 0.27481648346145626, input_power_peak_W: 0.8345533150702024}
  stable: true
  collocation_multipliers:
  - [0.2642304893549524, 0.27491322223381026]
  - [0.2642304893549524, -0.27491322223381026]
  - [0.08083063390810821, 0.0]
  - [6.005269455415864e-08, 0.0]
  arclength: 0.3951200000000001
  newton_iterations: 2
- parameter: 11.969106708689601
  piece: 1
  frequency_hz: 11.9691067087
  initial_state: [-0.7075110964639475, -1.0810466887727914, 59.52741520075459, -228.60690150143455]
  metrics:
    stroke_amplitude_deg: 59.185556368879965
    mean_lift_N: 0.035017264193526396
    mean_lift_gf: 3.5707672032270343
    mean_drag_N: 0.022093617667941302
    lift_to_drag: 1.5849493152195626
    lift_coefficient: 1.323853223208806
    aero_power_W: 0.13245992172224813
    damping_power_W: 0.0024402510286732557
    input_power_W: 0.13490282153688649
    rotation_amplitude_deg: 68.48639283776699
    alpha_midstroke_deg: 24.468389853487658
    flip_phase_deg: -22.615775821377767
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [0.27303666035581564, 0.25305394867932696]
    - [0.27303666035581564, -0.25305394867932696]
    - [0.06203429298368325, 0.0]
    - [7.820525963605871e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.963477068102115e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010983369185830451, crank_torque_rms_N_m: 0.006150140289233181, negative_torque_fraction: 0.3347222222222222,
    input_power_mean_W: 0.2698056430398479, input_power_peak_W: 0.8259945638656481}
  stable: true
  collocation_multipliers:
  - [0.27303666035581564, 0.25305394867932696]
  - [0.27303666035581564, -0.25305394867932696]
  - [0.06203429298368325, 0.0]
  - [7.820525963605871e-08, 0.0]
  arclength: 0.4250720000000001
  newton_iterations: 3
- parameter: 12.003300724697512
  piece: 1
  frequency_hz: 12.0033007247
  initial_state: [-0.7062957008912962, -1.0538536477922065, 58.25698481105569, -228.62030217927952]
  metrics:
    stroke_amplitude_deg: 58.36788962309909
    mean_lift_N: 0.03442013706427786
    mean_lift_gf: 3.5098771817366643
    mean_drag_N: 0.021890210595837227
    lift_to_drag: 1.5723986260243379
    lift_coefficient: 1.3303803168499975
    aero_power_W: 0.12919050904776136
    damping_power_W: 0.0024135322890402448
    input_power_W: 0.13160427538452166
    rotation_amplitude_deg: 68.44333262703292
    alpha_midstroke_deg: 24.48616622996579
    flip_phase_deg: -22.2873993832033
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.2747217456116512, 0.24528345157291623]
    - [0.2747217456116512, -0.24528345157291623]
    - [0.0494005297347899, 0.0]
    - [1.5194420124681411e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7784203390758117e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010803796549060694, crank_torque_rms_N_m: 0.006051854026804162, negative_torque_fraction: 0.3375,
    input_power_mean_W: 0.26320855072743804, input_power_peak_W: 0.8148111295039968}
  stable: true
  collocation_multipliers:
  - [0.2747217456116512, 0.24528345157291623]
  - [0.2747217456116512, -0.24528345157291623]
  - [0.0494005297347899, 0.0]
  - [1.5194420124681411e-07, 0.0]
  arclength: 0.46400960000000013
  newton_iterations: 4
- parameter: 12.050136170497733
  piece: 1
  frequency_hz: 12.0501361705
  initial_state: [-0.70496579269198, -1.0100658037317995, 56.53790261376655, -229.1857948658376]
  metrics:
    stroke_amplitude_deg: 57.268707735024016
    mean_lift_N: 0.0335595288434826
    mean_lift_gf: 3.422119566159963
    mean_drag_N: 0.021566253567476185
    lift_to_drag: 1.5561130605499944
    lift_coefficient: 1.3369333288873742
    aero_power_W: 0.12468552074782022
    damping_power_W: 0.002386249613428416
    input_power_W: 0.1270733696016271
    rotation_amplitude_deg: 68.39085016161174
    alpha_midstroke_deg: 24.45615205648143
    flip_phase_deg: -21.94135634289228
    flip_duration: 0.18312500000000004
    floquet_multipliers:
    - [0.279216020738889, 0.22526568377015102]
    - [0.279216020738889, -0.22526568377015102]
    - [0.018559328238649576, 0.0]
    - [5.18439481325107e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2585173301705323e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01056203390055264, crank_torque_rms_N_m: 0.005919895761513905, negative_torque_fraction: 0.34305555555555556,
    input_power_mean_W: 0.25414673910528485, input_power_peak_W: 0.7996857921378487}
  stable: true
  collocation_multipliers:
  - [0.279216020738889, 0.22526568377015102]
  - [0.279216020738889, -0.22526568377015102]
  - [0.018559328238649576, 0.0]
  - [5.18439481325107e-07, 0.0]
  arclength: 0.5146284800000002
  newton_iterations: 3
- parameter: 12.105328684842057
  piece: 1
  frequency_hz: 12.1053286848
  initial_state: [-0.7067647329005754, -0.8928307694928937, 54.5547426594992, -235.74115814584243]
  metrics:
    stroke_amplitude_deg: 55.96078524490059
    mean_lift_N: 0.03215093051059875
    mean_lift_gf: 3.2784825103984288
    mean_drag_N: 0.020847795971595768
    lift_to_drag: 1.5421740770296783
    lift_coefficient: 1.3291847388527278
    aero_power_W: 0.11870039512950381
    damping_power_W: 0.0024054786857175157
    input_power_W: 0.12111107703376593
    rotation_amplitude_deg: 68.36496599460799
    alpha_midstroke_deg: 24.549945658044525
    flip_phase_deg: -22.562664757645525
    flip_duration: 0.173625
    floquet_multipliers:
    - [0.10506083692802606, 0.2413995082572297]
    - [0.10506083692802606, -0.2413995082572297]
    - [3.067486727430214e-08, 0.0]
    - [0.9556446808391177, 0.0]
    stable: true
    periodicity_residual: 0.00321499410817871
  verification: {status: verified, energy_balance_error: 4.2962367043891374e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010260710088892573, crank_torque_rms_N_m: 0.0057570667456686465, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24222215399723884, input_power_peak_W: 0.7804298487529234}
  stable: true
  collocation_multipliers:
  - [0.8984445405241748, 0.0]
  - [0.101065333232913, 0.23434774409020248]
  - [0.101065333232913, -0.23434774409020248]
  - [3.782439207776808e-08, 0.0]
  arclength: 0.5804330240000002
  newton_iterations: 6
- parameter: 12.103511020650158
  piece: 1
  frequency_hz: 12.1035110207
  initial_state: [-0.7078997206870306, -0.8727029672089694, 54.637610512025596, -237.65912706814387]
  metrics:
    stroke_amplitude_deg: 55.986821849616234
    mean_lift_N: 0.03205460890237176
    mean_lift_gf: 3.2686604398415113
    mean_drag_N: 0.020757098516554058
    lift_to_drag: 1.5442721378813031
    lift_coefficient: 1.324368015414931
    aero_power_W: 0.11866023103082475
    damping_power_W: 0.002420395785988696
    input_power_W: 0.1210775042095872
    rotation_amplitude_deg: 68.38006311939307
    alpha_midstroke_deg: 24.501462603992646
    flip_phase_deg: -22.92393188135656
    flip_duration: 0.171125
    floquet_multipliers:
    - [1.5586171781426095, 0.0]
    - [0.13712907304791538, 0.2745120515911679]
    - [0.13712907304791538, -0.2745120515911679]
    - [1.433551160875423e-08, 0.0]
    stable: false
    periodicity_residual: 0.0036199490459226046
  verification: {status: verified, energy_balance_error: -2.5790151908350918e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010261999833118172, crank_torque_rms_N_m: 0.005758024937287239, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24215500859594505, input_power_peak_W: 0.7804107472983182}
  stable: false
  collocation_multipliers:
  - [1.6217962465195437, 0.0]
  - [0.14220446044216278, 0.27918149500330397]
  - [0.14220446044216278, -0.27918149500330397]
  - [1.011234913797164e-08, 0.0]
  arclength: 0.5886585920000001
  newton_iterations: 8
- parameter: 12.100788034785579
  piece: 1
  frequency_hz: 12.1007880348
  initial_state: [-0.7089902708781817, -0.8554625449221909, 54.764600392320176, -239.35170428451124]
  metrics:
    stroke_amplitude_deg: 56.042317402852355
    mean_lift_N: 0.031997854004392576
    mean_lift_gf: 3.2628730508779835
    mean_drag_N: 0.020685581735117507
    lift_to_drag: 1.5468674951534211
    lift_coefficient: 1.3200000434289274
    aero_power_W: 0.1187588663271644
    damping_power_W: 0.002433154581553247
    input_power_W: 0.12118895322579452
    rotation_amplitude_deg: 68.3937680144282
    alpha_midstroke_deg: 24.57046671812137
    flip_phase_deg: -23.25345928347133
    flip_duration: 0.16887500000000003
    floquet_multipliers:
    - [2.810042923886131, 0.0]
    - [0.17454502074040118, 0.28556260314485565]
    - [0.17454502074040118, -0.28556260314485565]
    - [4.76885798210822e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5313222380959408e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010270161482819744, crank_torque_rms_N_m: 0.005762784104719485, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24237790636639422, input_power_peak_W: 0.7808557169035711}
  stable: false
  collocation_multipliers:
  - [2.810042923886131, 0.0]
  - [0.17454502074040118, 0.28556260314485565]
  - [0.17454502074040118, -0.28556260314485565]
  - [4.76885798210822e-09, 0.0]
  arclength: 0.5935939328000002
  newton_iterations: 5
- parameter: 12.096466508163697
  piece: 1
  frequency_hz: 12.0964665082
  initial_state: [-0.7102326134691614, -0.8365369365578422, 54.96447105890826, -241.25879685426605]
  metrics:
    stroke_amplitude_deg: 56.13436216692587
    mean_lift_N: 0.03195786712179707
    mean_lift_gf: 3.2587955236290753
    mean_drag_N: 0.020613280294862167
    lift_to_drag: 1.550353299652289
    lift_coefficient: 1.314969617639021
    aero_power_W: 0.1190105158351995
    damping_power_W: 0.0024475483413746416
    input_power_W: 0.12145507738421475
    rotation_amplitude_deg: 68.40955339426635
    alpha_midstroke_deg: 24.50076250932778
    flip_phase_deg: -23.64394972614105
    flip_duration: 0.16662500000000002
    floquet_multipliers:
    - [3.7004235823389138, 0.0]
    - [0.19796233160559384, 0.2711635434159614]
    - [0.19796233160559384, -0.2711635434159614]
    - [4.186357328846256e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.459174555498622e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010286234328026925, crank_torque_rms_N_m: 0.005771843226410138, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.2429101548990484, input_power_peak_W: 0.7817984576993703}
  stable: false
  collocation_multipliers:
  - [3.7004235823389138, 0.0]
  - [0.19796233160559384, 0.2711635434159614]
  - [0.19796233160559384, -0.2711635434159614]
  - [4.186357328846256e-09, 0.0]
  arclength: 0.6000098758400002
  newton_iterations: 4
- parameter: 12.095148248417152
  piece: 1
  frequency_hz: 12.0951482484
  initial_state: [-0.71062625733139, -0.8296682662315796, 55.03279125849321, -241.90730734690365]
  metrics:
    stroke_amplitude_deg: 56.162543079088
    mean_lift_N: 0.0319431362835645
    mean_lift_gf: 3.2572933961714248
    mean_drag_N: 0.020588428635246434
    lift_to_drag: 1.5515091923469737
    lift_coefficient: 1.3133310270537315
    aero_power_W: 0.11909371482820218
    damping_power_W: 0.002452050048535084
    input_power_W: 0.12154280702529299
    rotation_amplitude_deg: 68.4154111817021
    alpha_midstroke_deg: 24.598435414604147
    flip_phase_deg: -23.778330453916116
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [2.83155570619608, 0.0]
    - [0.20347984573861438, 0.2586309587082052]
    - [0.20347984573861438, -0.2586309587082052]
    - [7.410342959332964e-09, 0.0]
    stable: false
    periodicity_residual: 0.005733528600790395
  verification: {status: verified, energy_balance_error: -2.433588228427598e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010291293418869776, crank_torque_rms_N_m: 0.005774674266243379, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24308561407231144, input_power_peak_W: 0.7820977291113231}
  stable: false
  collocation_multipliers:
  - [2.3925962807052152, 0.0]
  - [0.2088540003281858, 0.253336564063392]
  - [0.2088540003281858, -0.253336564063392]
  - [6.658013800617006e-09, 0.0]
  arclength: 0.6020950573280002
  newton_iterations: 3
- parameter: 12.094658216226515
  piece: 1
  frequency_hz: 12.0946582162
  initial_state: [-0.7108954139992198, -0.8232233195616914, 55.07354976192605, -242.4308081012197]
  metrics:
    stroke_amplitude_deg: 56.1724069277119
    mean_lift_N: 0.031922601139636915
    mean_lift_gf: 3.255199394251545
    mean_drag_N: 0.02056536411410024
    lift_to_drag: 1.5522507144791962
    lift_coefficient: 1.3121321473649683
    aero_power_W: 0.11911924074967181
    damping_power_W: 0.0024551032538568615
    input_power_W: 0.12157141584575913
    rotation_amplitude_deg: 68.41930646116079
    alpha_midstroke_deg: 24.57227046124931
    flip_phase_deg: -23.886351980208776
    flip_duration: 0.16562500000000002
    floquet_multipliers:
    - [1.2159638956769296, 0.0]
    - [0.22572797706749892, 0.21131171168153406]
    - [0.22572797706749892, -0.21131171168153406]
    - [1.9862574700300064e-08, 0.0]
    stable: false
    periodicity_residual: 0.0028565950567951337
  verification: {status: verified, energy_balance_error: -2.408590661851756e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010292849473051579, crank_torque_rms_N_m: 0.005775564348120064, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.2431428316097606, input_power_peak_W: 0.7821842917908872}
  stable: false
  collocation_multipliers:
  - [0.9494985064430639, 0.0]
  - [0.24107211817615082, 0.19339630759831053]
  - [0.24107211817615082, -0.19339630759831053]
  - [2.4078338406189165e-08, 0.0]
  arclength: 0.6034504252952002
  newton_iterations: 4
- parameter: 12.097855306020646
  piece: 1
  frequency_hz: 12.097855306
  initial_state: [-0.7108015494629856, -0.8116067224374349, 55.009547601309954, -242.93962751877314]
  metrics:
    stroke_amplitude_deg: 56.09562465759881
    mean_lift_N: 0.03183936216898869
    mean_lift_gf: 3.2467113814593858
    mean_drag_N: 0.02051812804891054
    lift_to_drag: 1.5517673977416901
    lift_coefficient: 1.3116023355813182
    aero_power_W: 0.11885149988713427
    damping_power_W: 0.0024551410766051854
    input_power_W: 0.12130378034355607
    rotation_amplitude_deg: 68.4194770754584
    alpha_midstroke_deg: 24.573284620325126
    flip_phase_deg: -24.00000421259405
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.27847825446093255, 0.3484960510469105]
    - [0.27847825446093255, -0.3484960510469105]
    - [-0.0008259390808719232, 0.0]
    - [-1.4556959009683617e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3582283876720944e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010276902516034499, crank_torque_rms_N_m: 0.005766918055123857, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24260756065098185, input_power_peak_W: 0.7811788764931166}
  stable: true
  collocation_multipliers:
  - [0.27847825446093255, 0.3484960510469105]
  - [0.27847825446093255, -0.3484960510469105]
  - [-0.0008259390808719232, 0.0]
  - [-1.4556959009683617e-05, 0.0]
  arclength: 0.6052124036525602
  newton_iterations: 4
- parameter: 12.100023678192658
  piece: 1
  frequency_hz: 12.1000236782
  initial_state: [-0.7105849561762083, -0.8087601833529844, 54.94656574324721, -242.92018253639955]
  metrics:
    stroke_amplitude_deg: 56.045238763550245
    mean_lift_N: 0.03180221743141996
    mean_lift_gf: 3.242923672346822
    mean_drag_N: 0.020503625573779344
    lift_to_drag: 1.5510533645371285
    lift_coefficient: 1.3119584648068343
    aero_power_W: 0.11867880002479682
    damping_power_W: 0.0024534663502355624
    input_power_W: 0.12112942700506166
    rotation_amplitude_deg: 68.41874918146496
    alpha_midstroke_deg: 24.546124632350278
    flip_phase_deg: -24.00434919781838
    flip_duration: 0.16612500000000002
    floquet_multipliers:
    - [0.2666004882264271, 0.34523674282745354]
    - [0.2666004882264271, -0.34523674282745354]
    - [-0.00012734883678615117, 0.0]
    - [-0.00010041231277054414, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.344079420605877e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010266584113693243, crank_torque_rms_N_m: 0.005761347691109106, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24225885408123204, input_power_peak_W: 0.7805344179488835}
  stable: true
  collocation_multipliers:
  - [0.2666004882264271, 0.34523674282745354]
  - [0.2666004882264271, -0.34523674282745354]
  - [-0.00012734883678615117, 0.0]
  - [-0.00010041231277054414, 0.0]
  arclength: 0.6075029755171283
  newton_iterations: 4
- parameter: 12.102849806637753
  piece: 1
  frequency_hz: 12.1028498066
  initial_state: [-0.7102714854241748, -0.8059785728882229, 54.86070118730993, -242.82786185120895]
  metrics:
    stroke_amplitude_deg: 55.979750883858124
    mean_lift_N: 0.0317569891931152
    mean_lift_gf: 3.238311675558442
    mean_drag_N: 0.020487632629699135
    lift_to_drag: 1.5500565520234806
    lift_coefficient: 1.3125464502871644
    aero_power_W: 0.11845481604826137
    damping_power_W: 0.00245100728102776
    input_power_W: 0.1209030071528494
    rotation_amplitude_deg: 68.41439342851535
    alpha_midstroke_deg: 24.53671336260754
    flip_phase_deg: -23.997476658240146
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.2600201674453644, 0.34231636258943815]
    - [0.2600201674453644, -0.34231636258943815]
    - [0.008372030142165412, 0.0]
    - [1.6093299918215917e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.329285686140638e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010253198508889718, crank_torque_rms_N_m: 0.00575413151964276, negative_torque_fraction: 0.3486111111111111,
    input_power_mean_W: 0.24180601443405483, input_power_peak_W: 0.7796988216614589}
  stable: true
  collocation_multipliers:
  - [0.2600201674453644, 0.34231636258943815]
  - [0.2600201674453644, -0.34231636258943815]
  - [0.008372030142165412, 0.0]
  - [1.6093299918215917e-06, 0.0]
  arclength: 0.6104807189410667
  newton_iterations: 2
- parameter: 12.107373699213131
  piece: 1
  frequency_hz: 12.1073736992
  initial_state: [-0.7097416203290414, -0.8025050665219184, 54.719502494848896, -242.6110359675757]
  metrics:
    stroke_amplitude_deg: 55.87554846407727
    mean_lift_N: 0.031688030643625485
    mean_lift_gf: 3.2312798604646322
    mean_drag_N: 0.020465089959123602
    lift_to_drag: 1.5483943978217671
    lift_coefficient: 1.3136035930986614
    aero_power_W: 0.11809828235985279
    damping_power_W: 0.0024468085699686495
    input_power_W: 0.12054230710720318
    rotation_amplitude_deg: 68.40918915820968
    alpha_midstroke_deg: 24.582828362080345
    flip_phase_deg: -23.97332397744848
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.25487405808507413, 0.3395577872314358]
    - [0.25487405808507413, -0.3395577872314358]
    - [0.021207469562758683, 0.0]
    - [6.642607974949637e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3094154119523014e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010231909001324362, crank_torque_rms_N_m: 0.005742670364789391, negative_torque_fraction: 0.35,
    input_power_mean_W: 0.2410846141299607, input_power_peak_W: 0.7783707092510075}
  stable: true
  collocation_multipliers:
  - [0.25487405808507413, 0.3395577872314358]
  - [0.25487405808507413, -0.3395577872314358]
  - [0.021207469562758683, 0.0]
  - [6.642607974949637e-07, 0.0]
  arclength: 0.6152451084193682
  newton_iterations: 2
- parameter: 12.11460723226694
  piece: 1
  frequency_hz: 12.1146072323
  initial_state: [-0.70886010248781, -0.798052237649496, 54.489519312837274, -242.1869123481205]
  metrics:
    stroke_amplitude_deg: 55.70958501697601
    mean_lift_N: 0.03158137026623048
    mean_lift_gf: 3.220403528853429
    mean_drag_N: 0.02043221717469118
    lift_to_drag: 1.545665357617158
    lift_coefficient: 1.3154217453163033
    aero_power_W: 0.1175301802325283
    damping_power_W: 0.0024398398477063765
    input_power_W: 0.11996728269306488
    rotation_amplitude_deg: 68.4001146631779
    alpha_midstroke_deg: 24.59622948834796
    flip_phase_deg: -23.91969325622991
    flip_duration: 0.16887500000000003
    floquet_multipliers:
    - [0.2509900304646442, 0.3371710000557878]
    - [0.2509900304646442, -0.3371710000557878]
    - [0.03476857933059056, 0.0]
    - [4.2512454507614943e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2817780884497115e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010198041195005815, crank_torque_rms_N_m: 0.005724456204853527, negative_torque_fraction: 0.35,
    input_power_mean_W: 0.2399345653841164, input_power_peak_W: 0.7762577851256325}
  stable: true
  collocation_multipliers:
  - [0.2509900304646442, 0.3371710000557878]
  - [0.2509900304646442, -0.3371710000557878]
  - [0.03476857933059056, 0.0]
  - [4.2512454507614943e-07, 0.0]
  arclength: 0.6228681315846505
  newton_iterations: 2
- parameter: 12.126174607109888
  piece: 1
  frequency_hz: 12.1261746071
  initial_state: [-0.7074350693822604, -0.7920431925024016, 54.11890712828837, -241.436818466569]
  metrics:
    stroke_amplitude_deg: 55.446575872083535
    mean_lift_N: 0.03141476956066244
    mean_lift_gf: 3.2034149847973
    mean_drag_N: 0.02038270010076636
    lift_to_drag: 1.5412467143880164
    lift_coefficient: 1.3184065503832825
    aero_power_W: 0.1166275106878079
    damping_power_W: 0.0024285823218785883
    input_power_W: 0.1190534244884476
    rotation_amplitude_deg: 68.38769128014891
    alpha_midstroke_deg: 24.628629170693774
    flip_phase_deg: -23.81837944456111
    flip_duration: 0.171
    floquet_multipliers:
    - [0.24793449277052787, 0.3348366255962981]
    - [0.24793449277052787, -0.3348366255962981]
    - [0.046492417021517976, 0.0]
    - [3.466318633849521e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2414485348451254e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0101444395367538, crank_torque_rms_N_m: 0.005695648602379672, negative_torque_fraction: 0.35138888888888886,
    input_power_mean_W: 0.23810684895630982, input_power_peak_W: 0.7729150142877932}
  stable: true
  collocation_multipliers:
  - [0.24793449277052787, 0.3348366255962981]
  - [0.24793449277052787, -0.3348366255962981]
  - [0.046492417021517976, 0.0]
  - [3.466318633849521e-07, 0.0]
  arclength: 0.6350649686491022
  newton_iterations: 2
- parameter: 12.14467037554075
  piece: 1
  frequency_hz: 12.1446703755
  initial_state: [-0.7051416768431527, -0.783513027244315, 53.524509860966994, -240.17170562762126]
  metrics:
    stroke_amplitude_deg: 55.02994327990542
    mean_lift_N: 0.031151442199676072
    mean_lift_gf: 3.1765630668654508
    mean_drag_N: 0.020305142427413353
    lift_to_drag: 1.534165165845843
    lift_coefficient: 1.323186723799965
    aero_power_W: 0.11519286487608382
    damping_power_W: 0.0024108053337869124
    input_power_W: 0.11760110699961678
    rotation_amplitude_deg: 68.36280526698349
    alpha_midstroke_deg: 24.528448755290007
    flip_phase_deg: -23.64046392227112
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [0.24491347760106671, 0.33216852282490905]
    - [0.24491347760106671, -0.33216852282490905]
    - [0.05543717152673741, 0.0]
    - [3.2370006547230726e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1795800391301807e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.010059774481607347, crank_torque_rms_N_m: 0.005650153226488704, negative_torque_fraction: 0.3527777777777778,
    input_power_mean_W: 0.23520221398072827, input_power_peak_W: 0.7676333688262871}
  stable: true
  collocation_multipliers:
  - [0.24491347760106671, 0.33216852282490905]
  - [0.24491347760106671, -0.33216852282490905]
  - [0.05543717152673741, 0.0]
  - [3.2370006547230726e-07, 0.0]
  arclength: 0.654579907952225
  newton_iterations: 2
- parameter: 12.174250543645542
  piece: 1
  frequency_hz: 12.1742505436
  initial_state: [-0.701527601443605, -0.7705996557364665, 52.578974969872974, -238.12982945915738]
  metrics:
    stroke_amplitude_deg: 54.37434573657019
    mean_lift_N: 0.030731761610446388
    mean_lift_gf: 3.1337675567544867
    mean_drag_N: 0.020179099737113192
    lift_to_drag: 1.5229500825512472
    lift_coefficient: 1.330538567792556
    aero_power_W: 0.11292026635102707
    damping_power_W: 0.002383655284872577
    input_power_W: 0.11530152435559676
    rotation_amplitude_deg: 68.32782960877623
    alpha_midstroke_deg: 24.558554758391566
    flip_phase_deg: -23.343735920373604
    flip_duration: 0.181125
    floquet_multipliers:
    - [0.2416423777944817, 0.3281969678200534]
    - [0.2416423777944817, -0.3281969678200534]
    - [0.06062700293883465, 0.0]
    - [3.4427909789607257e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.079140164265871e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009927293605535173, crank_torque_rms_N_m: 0.00557885013270799, negative_torque_fraction: 0.3541666666666667,
    input_power_mean_W: 0.23060304860665357, input_power_peak_W: 0.7593691859377618}
  stable: true
  collocation_multipliers:
  - [0.2416423777944817, 0.3281969678200534]
  - [0.2416423777944817, -0.3281969678200534]
  - [0.06062700293883465, 0.0]
  - [3.4427909789607257e-07, 0.0]
  arclength: 0.6858038108372213
  newton_iterations: 2
- parameter: 12.221533849111763
  piece: 1
  frequency_hz: 12.2215338491
  initial_state: [-0.6959006273526662, -0.7495518976353285, 51.083172520925075, -234.95563144686795]
  metrics:
    stroke_amplitude_deg: 53.349828658098815
    mean_lift_N: 0.030054652320878898
    mean_lift_gf: 3.0647216247014932
    mean_drag_N: 0.019963819220934678
    lift_to_drag: 1.505456044671185
    lift_coefficient: 1.3412409101508993
    aero_power_W: 0.10932728188930406
    damping_power_W: 0.0023445251289958453
    input_power_W: 0.11166968127324023
    rotation_amplitude_deg: 68.27091059877367
    alpha_midstroke_deg: 24.627125383788183
    flip_phase_deg: -22.874448781842254
    flip_duration: 0.192
    floquet_multipliers:
    - [0.23898037619837909, 0.3222656058025829]
    - [0.23898037619837909, -0.3222656058025829]
    - [0.05663110640386138, 0.0]
    - [4.5816751680389125e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9036009017294505e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009720511832043281, crank_torque_rms_N_m: 0.005468060956604814, negative_torque_fraction: 0.35833333333333334,
    input_power_mean_W: 0.22333936262589862, input_power_peak_W: 0.7464396774487845}
  stable: true
  collocation_multipliers:
  - [0.23898037619837909, 0.3222656058025829]
  - [0.23898037619837909, -0.3222656058025829]
  - [0.05663110640386138, 0.0]
  - [4.5816751680389125e-07, 0.0]
  arclength: 0.7357620554532155
  newton_iterations: 2
- parameter: 12.296870511069097
  piece: 1
  frequency_hz: 12.2968705111
  initial_state: [-0.6875211491553438, -0.7085374591397687, 48.73898280253261, -230.46969578820372]
  metrics:
    stroke_amplitude_deg: 51.76709662140371
    mean_lift_N: 0.028929563246273216
    mean_lift_gf: 2.9499944676595184
    mean_drag_N: 0.019560639505332537
    lift_to_drag: 1.4789681716892007
    lift_coefficient: 1.3544333300731943
    aero_power_W: 0.10363044772235272
    damping_power_W: 0.0022969907409498037
    input_power_W: 0.10592580220103064
    rotation_amplitude_deg: 68.18709893278876
    alpha_midstroke_deg: 24.609211193607177
    flip_phase_deg: -22.24402339018913
    flip_duration: 0.201125
    floquet_multipliers:
    - [0.24161884113012133, 0.30408885867361496]
    - [0.24161884113012133, -0.30408885867361496]
    - [0.028053807728538646, 0.0]
    - [1.3634027481089513e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.544724928098415e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009401697365441677, crank_torque_rms_N_m: 0.005297903958056711, negative_torque_fraction: 0.36527777777777776,
    input_power_mean_W: 0.21185160436229936, input_power_peak_W: 0.7264081959467183}
  stable: true
  collocation_multipliers:
  - [0.24161884113012133, 0.30408885867361496]
  - [0.24161884113012133, -0.30408885867361496]
  - [0.028053807728538646, 0.0]
  - [1.3634027481089513e-06, 0.0]
  arclength: 0.8156952468388061
  newton_iterations: 3
- parameter: 12.345007664591195
  piece: 1
  frequency_hz: 12.3450076646
  initial_state: [-0.6829033575986264, -0.6682600165645308, 47.250902911162285, -228.33672381553183]
  metrics:
    stroke_amplitude_deg: 50.77596126707614
    mean_lift_N: 0.028130039198361677
    mean_lift_gf: 2.8684657042274044
    mean_drag_N: 0.01922348227361045
    lift_to_drag: 1.4633165208042427
    lift_coefficient: 1.3582630071094437
    aero_power_W: 0.09988687092394102
    damping_power_W: 0.0022825251472541864
    input_power_W: 0.10216817328244092
    rotation_amplitude_deg: 68.14539964841396
    alpha_midstroke_deg: 24.671023628100205
    flip_phase_deg: -22.06708313202894
    flip_duration: 0.198875
    floquet_multipliers:
    - [0.2515256101701792, 0.26998350799760423]
    - [0.2515256101701792, -0.26998350799760423]
    - [0.0009612084373622613, 0.0]
    - [5.176167820141579e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1968392063843855e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009200498661168031, crank_torque_rms_N_m: 0.00519093461269796, negative_torque_fraction: 0.3680555555555556,
    input_power_mean_W: 0.20433634653944957, input_power_peak_W: 0.71364561026974}
  stable: true
  collocation_multipliers:
  - [0.2515256101701792, 0.26998350799760423]
  - [0.2515256101701792, -0.26998350799760423]
  - [0.0009612084373622613, 0.0]
  - [5.176167820141579e-05, 0.0]
  arclength: 0.8676518212394401
  newton_iterations: 3
- parameter: 12.374527548667858
  piece: 1
  frequency_hz: 12.3745275487
  initial_state: [-0.681110037444373, -0.6218454848226193, 46.324200615593796, -227.84819425724223]
  metrics:
    stroke_amplitude_deg: 50.1646520347196
    mean_lift_N: 0.02752046227436542
    mean_lift_gf: 2.8063061569817846
    mean_drag_N: 0.018913620279738006
    lift_to_drag: 1.4550605260827747
    lift_coefficient: 1.354925554674584
    aero_power_W: 0.09737191676328458
    damping_power_W: 0.0022905887396219315
    input_power_W: 0.09966081820587468
    rotation_amplitude_deg: 68.12968925915621
    alpha_midstroke_deg: 24.661600765532167
    flip_phase_deg: -22.306037890371655
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [0.25055717051464377, 0.12300979158766505]
    - [0.25055717051464377, -0.12300979158766505]
    - [0.07623647796287304, 0.0]
    - [1.5601053960806657e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.693039513629652e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00907224336238894, crank_torque_rms_N_m: 0.005123057746692121, negative_torque_fraction: 0.37083333333333335,
    input_power_mean_W: 0.19932163634809263, input_power_peak_W: 0.7053800732508291}
  stable: true
  collocation_multipliers:
  - [0.25055717051464377, 0.12300979158766505]
  - [0.25055717051464377, -0.12300979158766505]
  - [0.07623647796287304, 0.0]
  - [1.5601053960806657e-06, 0.0]
  arclength: 0.9014235945998521
  newton_iterations: 6
- parameter: 12.385218149509443
  piece: 1
  frequency_hz: 12.3852181495
  initial_state: [-0.6820277711929478, -0.572030921024714, 45.96478667835283, -228.63743672388716]
  metrics:
    stroke_amplitude_deg: 49.92943022232251
    mean_lift_N: 0.027126814302059703
    mean_lift_gf: 2.766165235025182
    mean_drag_N: 0.018655560707697513
    lift_to_drag: 1.4540873215816477
    lift_coefficient: 1.3458319195768012
    aero_power_W: 0.09614217615763132
    damping_power_W: 0.002314349153214738
    input_power_W: 0.09845494700890299
    rotation_amplitude_deg: 68.14145087655888
    alpha_midstroke_deg: 24.691503647990874
    flip_phase_deg: -22.91487536843908
    flip_duration: 0.18587499999999998
    floquet_multipliers:
    - [0.8379457704287869, 0.0]
    - [0.06298225157327213, 0.2529524450656542]
    - [0.06298225157327213, -0.2529524450656542]
    - [1.7223973392712327e-07, 0.0]
    stable: true
    periodicity_residual: 0.0015420128465937059
  verification: {status: verified, energy_balance_error: -1.6030702275685475e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009015731251375345, crank_torque_rms_N_m: 0.0050937657107458486, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19690989403636602, input_power_peak_W: 0.701591770612335}
  stable: true
  collocation_multipliers:
  - [0.8507757176779004, 0.0]
  - [0.06321891865224144, 0.25537703239175663]
  - [0.06321891865224144, -0.25537703239175663]
  - [1.6565725292700448e-07, 0.0]
  arclength: 0.9183094812800582
  newton_iterations: 4
- parameter: 12.381574829857112
  piece: 1
  frequency_hz: 12.3815748299
  initial_state: [-0.6850969987859014, -0.5193866701235889, 46.05343991441559, -230.16024704666654]
  metrics:
    stroke_amplitude_deg: 49.98779641215562
    mean_lift_N: 0.0269090775497597
    mean_lift_gf: 2.743962265377035
    mean_drag_N: 0.01844162857286269
    lift_to_drag: 1.4591486561743832
    lift_coefficient: 1.3326976233945111
    aero_power_W: 0.09594789773104143
    damping_power_W: 0.002347011159732389
    input_power_W: 0.09829883054448087
    rotation_amplitude_deg: 68.1693324157041
    alpha_midstroke_deg: 24.70440699886687
    flip_phase_deg: -23.806221197106126
    flip_duration: 0.1795
    floquet_multipliers:
    - [2.8302132595966487, 0.0]
    - [0.11613543507750262, 0.3372582865601913]
    - [0.11613543507750262, -0.3372582865601913]
    - [3.053256189611351e-08, 0.0]
    stable: false
    periodicity_residual: 0.002488533487693451
  verification: {status: verified, energy_balance_error: 3.9895222408338515e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009015759930077655, crank_torque_rms_N_m: 0.005094725759787768, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1965976610705284, input_power_peak_W: 0.701387616708934}
  stable: false
  collocation_multipliers:
  - [2.7366494406412825, 0.0]
  - [0.11505070195991314, 0.33711419427136774]
  - [0.11505070195991314, -0.33711419427136774]
  - [3.1076577067714125e-08, 0.0]
  arclength: 0.9292853076221921
  newton_iterations: 7
- parameter: 12.376850214066954
  piece: 1
  frequency_hz: 12.3768502141
  initial_state: [-0.6867179030053373, -0.49861080033449434, 46.1942424112675, -230.86378121726136]
  metrics:
    stroke_amplitude_deg: 50.076672053698864
    mean_lift_N: 0.02686651624897109
    mean_lift_gf: 2.739622220531077
    mean_drag_N: 0.018370168820955456
    lift_to_drag: 1.4625078577570594
    lift_coefficient: 1.326883330357039
    aero_power_W: 0.09612637454144432
    damping_power_W: 0.0023612565540628303
    input_power_W: 0.09849167916137036
    rotation_amplitude_deg: 68.18388792736368
    alpha_midstroke_deg: 24.78476420364619
    flip_phase_deg: -24.212399547593737
    flip_duration: 0.177125
    floquet_multipliers:
    - [4.808517721369891, 0.0]
    - [0.1387707669340053, 0.33817659408785855]
    - [0.1387707669340053, -0.33817659408785855]
    - [1.7822951383042646e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.110058735598351e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009028906562259248, crank_torque_rms_N_m: 0.005102103596511964, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1969833583316336, input_power_peak_W: 0.7021423397051743}
  stable: false
  collocation_multipliers:
  - [4.808517721369891, 0.0]
  - [0.1387707669340053, 0.33817659408785855]
  - [0.1387707669340053, -0.33817659408785855]
  - [1.7822951383042646e-08, 0.0]
  arclength: 0.9358708034274724
  newton_iterations: 5
- parameter: 12.370436308750861
  piece: 1
  frequency_hz: 12.3704363088
  initial_state: [-0.6887835683844747, -0.47234822069073334, 46.40083105625405, -231.6732174034939]
  metrics:
    stroke_amplitude_deg: 50.201917025725116
    mean_lift_N: 0.026828342137083513
    mean_lift_gf: 2.735729544450298
    mean_drag_N: 0.018287306132586813
    lift_to_drag: 1.4670472481060028
    lift_coefficient: 1.3197624543229491
    aero_power_W: 0.09643409156073111
    damping_power_W: 0.002378026607979935
    input_power_W: 0.0988163328137186
    rotation_amplitude_deg: 68.20473321376642
    alpha_midstroke_deg: 24.78558697994761
    flip_phase_deg: -24.729850610004554
    flip_duration: 0.17462500000000003
    floquet_multipliers:
    - [3.0380751406349438, 0.0]
    - [0.17819237578790598, 0.31387722140068247]
    - [0.17819237578790598, -0.31387722140068247]
    - [3.2728619277669585e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2651299512352205e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009048635068651894, crank_torque_rms_N_m: 0.005113167437999031, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19763266563020668, input_power_peak_W: 0.7033118898085452}
  stable: false
  collocation_multipliers:
  - [3.0380751406349438, 0.0]
  - [0.17819237578790598, 0.31387722140068247]
  - [0.17819237578790598, -0.31387722140068247]
  - [3.2728619277669585e-08, 0.0]
  arclength: 0.9444319479743368
  newton_iterations: 4
- parameter: 12.369751941881427
  piece: 1
  frequency_hz: 12.3697519419
  initial_state: [-0.6891329945429469, -0.4656892962132078, 46.43172759733681, -231.79021275178218]
  metrics:
    stroke_amplitude_deg: 50.21558039780628
    mean_lift_N: 0.02681250941341789
    mean_lift_gf: 2.7341150559485543
    mean_drag_N: 0.01826689330620631
    lift_to_drag: 1.467819894930253
    lift_coefficient: 1.3184117918575604
    aero_power_W: 0.09646888761638779
    damping_power_W: 0.002380905872630738
    input_power_W: 0.09885404942902096
    rotation_amplitude_deg: 68.20789728400945
    alpha_midstroke_deg: 24.760446642863045
    flip_phase_deg: -24.842820268246772
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.9385760262356408, 0.0]
    - [0.2475424131490989, 0.25243898336841347]
    - [0.2475424131490989, -0.25243898336841347]
    - [1.0190094415090677e-07, 0.0]
    stable: true
    periodicity_residual: 0.0014876399281518985
  verification: {status: verified, energy_balance_error: 4.30527634124247e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00905043495717198, crank_torque_rms_N_m: 0.005114324403372423, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19770809883548882, input_power_peak_W: 0.7034128705752946}
  stable: true
  collocation_multipliers:
  - [1.1450163824174924, 0.0]
  - [0.22881104435320743, 0.2672030707804254]
  - [0.22881104435320743, -0.2672030707804254]
  - [7.251976171293159e-08, 0.0]
  arclength: 0.9458231339632023
  newton_iterations: 4
- parameter: 12.370320301097657
  piece: 1
  frequency_hz: 12.3703203011
  initial_state: [-0.6892253424746042, -0.4598547786109987, 46.42949714101459, -231.80071021387707]
  metrics:
    stroke_amplitude_deg: 50.204531102010755
    mean_lift_N: 0.026788273705783468
    mean_lift_gf: 2.731643701547773
    mean_drag_N: 0.01824778702697006
    lift_to_drag: 1.4680286253993784
    lift_coefficient: 1.3176788606599859
    aero_power_W: 0.09643671551889439
    damping_power_W: 0.0023820901390294085
    input_power_W: 0.09882309793044454
    rotation_amplitude_deg: 68.20884379290334
    alpha_midstroke_deg: 24.741829750904465
    flip_phase_deg: -24.924367632967027
    flip_duration: 0.17412500000000003
    floquet_multipliers:
    - [0.31156212057118726, 0.4435526906254426]
    - [0.31156212057118726, -0.4435526906254426]
    - [0.08283206737573444, 0.0]
    - [4.973458449471531e-07, 0.0]
    stable: true
    periodicity_residual: 0.0006363231045797313
  verification: {status: verified, energy_balance_error: 4.3433899671512394e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009047811340212973, crank_torque_rms_N_m: 0.005113149653777678, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19764619584562482, input_power_peak_W: 0.7032412699725873}
  stable: true
  collocation_multipliers:
  - [0.3305970126066159, 0.43371232908345697]
  - [0.3305970126066159, -0.43371232908345697]
  - [0.09933590708640988, 0.0]
  - [3.728116479679991e-07, 0.0]
  arclength: 0.9467274048559648
  newton_iterations: 3
- parameter: 12.371384631056237
  piece: 1
  frequency_hz: 12.3713846311
  initial_state: [-0.6891244359688526, -0.45687589298795617, 46.40859535469268, -231.7456793807754]
  metrics:
    stroke_amplitude_deg: 50.18344679341613
    mean_lift_N: 0.026768354292269647
    mean_lift_gf: 2.7296124866564675
    mean_drag_N: 0.01823664913305425
    lift_to_drag: 1.4678329388786415
    lift_coefficient: 1.3175789562609923
    aero_power_W: 0.09637771330385961
    damping_power_W: 0.002381873980689186
    input_power_W: 0.09876389848476766
    rotation_amplitude_deg: 68.20854329721784
    alpha_midstroke_deg: 24.80399619970542
    flip_phase_deg: -24.956616678247144
    flip_duration: 0.17412500000000003
    floquet_multipliers:
    - [0.2609890947575144, 0.4556044541129781]
    - [0.2609890947575144, -0.4556044541129781]
    - [0.02818372698469866, 0.0]
    - [1.5084272835712608e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.36515800308366e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009043662215518687, crank_torque_rms_N_m: 0.005111073191331329, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1975277969584774, input_power_peak_W: 0.7029792576239817}
  stable: true
  collocation_multipliers:
  - [0.2609890947575144, 0.4556044541129781]
  - [0.2609890947575144, -0.4556044541129781]
  - [0.02818372698469866, 0.0]
  - [1.5084272835712608e-06, 0.0]
  arclength: 0.9479029570165561
  newton_iterations: 3
- parameter: 12.372827731779287
  piece: 1
  frequency_hz: 12.3728277318
  initial_state: [-0.6889294284574157, -0.4545692483877075, 46.37653901268709, -231.65550731060634]
  metrics:
    stroke_amplitude_deg: 50.15499432419652
    mean_lift_N: 0.02674674572635297
    mean_lift_gf: 2.7274090261560238
    mean_drag_N: 0.018226755230267015
    lift_to_drag: 1.4674441714089526
    lift_coefficient: 1.317702034528939
    aero_power_W: 0.09629807419594871
    damping_power_W: 0.0023810825877641478
    input_power_W: 0.09868348304303566
    rotation_amplitude_deg: 68.20682122303359
    alpha_midstroke_deg: 24.758352772508513
    flip_phase_deg: -24.974995904466144
    flip_duration: 0.174375
    floquet_multipliers:
    - [0.2336272253075282, 0.45221787672840824]
    - [0.2336272253075282, -0.45221787672840824]
    - [0.004262816713760827, 0.0]
    - [1.09108838957069e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3839750983590125e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009038252500026803, crank_torque_rms_N_m: 0.005108299772789842, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1973669661205332, input_power_peak_W: 0.7026407034984323}
  stable: true
  collocation_multipliers:
  - [0.2336272253075282, 0.45221787672840824]
  - [0.2336272253075282, -0.45221787672840824]
  - [0.004262816713760827, 0.0]
  - [1.09108838957069e-05, 0.0]
  arclength: 0.9494311748253249
  newton_iterations: 2
- parameter: 12.375168230448882
  piece: 1
  frequency_hz: 12.3751682304
  initial_state: [-0.6885633739788062, -0.45220807316422384, 46.32156288228302, -231.4969772935408]
  metrics:
    stroke_amplitude_deg: 50.10878343960143
    mean_lift_N: 0.026715753722311966
    mean_lift_gf: 2.7242487212566946
    mean_drag_N: 0.018214649285981932
    lift_to_drag: 1.4667179863228286
    lift_coefficient: 1.3181051643122361
    aero_power_W: 0.09616883358850734
    damping_power_W: 0.0023794190364878815
    input_power_W: 0.09855259494873585
    rotation_amplitude_deg: 68.20644732979787
    alpha_midstroke_deg: 24.736615464925137
    flip_phase_deg: -24.985241524560852
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [0.2166576613206394, 0.4460401824725755]
    - [0.2166576613206394, -0.4460401824725755]
    - [-0.0017155095096781498, 0.0]
    - [-2.9362503073967054e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4060978230852606e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009029620219768341, crank_torque_rms_N_m: 0.005103821102433965, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1971051899038509, input_power_peak_W: 0.7021024110557137}
  stable: true
  collocation_multipliers:
  - [0.2166576613206394, 0.4460401824725755]
  - [0.2166576613206394, -0.4460401824725755]
  - [-0.0017155095096781498, 0.0]
  - [-2.9362503073967054e-05, 0.0]
  arclength: 0.9518763233193549
  newton_iterations: 2
- parameter: 12.378929985285327
  piece: 1
  frequency_hz: 12.3789299853
  initial_state: [-0.6879276664933177, -0.44980881109648924, 46.23029497598271, -231.23090199985717]
  metrics:
    stroke_amplitude_deg: 50.03470154898116
    mean_lift_N: 0.02667003667276747
    mean_lift_gf: 2.7195868795936913
    mean_drag_N: 0.01819911160641834
    lift_to_drag: 1.46545816353814
    lift_coefficient: 1.318946997629691
    aero_power_W: 0.09596138861290156
    damping_power_W: 0.0023763849106756335
    input_power_W: 0.098342133228581
    rotation_amplitude_deg: 68.20244905891974
    alpha_midstroke_deg: 24.75257094981871
    flip_phase_deg: -24.98227502040192
    flip_duration: 0.17512500000000003
    floquet_multipliers:
    - [0.2061935624112844, 0.4396878836557461]
    - [0.2061935624112844, -0.4396878836557461]
    - [0.0033932802710945668, 0.0]
    - [1.604190372443611e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.433201579708602e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.009015940176795653, crank_torque_rms_N_m: 0.005096665883457581, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.1966842663638794, input_power_peak_W: 0.7012518118005603}
  stable: true
  collocation_multipliers:
  - [0.2061935624112844, 0.4396878836557461]
  - [0.2061935624112844, -0.4396878836557461]
  - [0.0033932802710945668, 0.0]
  - [1.604190372443611e-05, 0.0]
  arclength: 0.9557885609098028
  newton_iterations: 2
- parameter: 12.384956010672886
  piece: 1
  frequency_hz: 12.3849560107
  initial_state: [-0.6868671026730331, -0.44736052034639184, 46.08143670899987, -230.79534991537798]
  metrics:
    stroke_amplitude_deg: 49.91655526481624
    mean_lift_N: 0.02660087673746718
    mean_lift_gf: 2.7125345288622698
    mean_drag_N: 0.018178064311780904
    lift_to_drag: 1.4633503480471015
    lift_coefficient: 1.320475570553571
    aero_power_W: 0.09562971033138885
    damping_power_W: 0.0023711937810363035
    input_power_W: 0.0980052831961204
    rotation_amplitude_deg: 68.19573255102566
    alpha_midstroke_deg: 24.720592449868445
    flip_phase_deg: -24.957935935472747
    flip_duration: 0.17637500000000003
    floquet_multipliers:
    - [0.19981826618990442, 0.4346041632929699]
    - [0.19981826618990442, -0.4346041632929699]
    - [0.013420864453527907, 0.0]
    - [4.333961785098702e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.468211868207282e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00899432170440215, crank_torque_rms_N_m: 0.0050852787380734924, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19601056642854525, input_power_peak_W: 0.6999108949496237}
  stable: true
  collocation_multipliers:
  - [0.19981826618990442, 0.4346041632929699]
  - [0.19981826618990442, -0.4346041632929699]
  - [0.013420864453527907, 0.0]
  - [4.333961785098702e-06, 0.0]
  arclength: 0.9620481410545195
  newton_iterations: 2
- parameter: 12.394598376086648
  piece: 1
  frequency_hz: 12.3945983761
  initial_state: [-0.6851284800835162, -0.4448159436119612, 45.84088240240159, -230.09099997073744]
  metrics:
    stroke_amplitude_deg: 49.72822728668441
    mean_lift_N: 0.026494105405325548
    mean_lift_gf: 2.7016468830156626
    mean_drag_N: 0.018147924836398967
    lift_to_drag: 1.4598972413742202
    lift_coefficient: 1.3230947853274413
    aero_power_W: 0.09510008420905036
    damping_power_W: 0.0023626146004642424
    input_power_W: 0.09746710064132502
    rotation_amplitude_deg: 68.18639886129
    alpha_midstroke_deg: 24.784299230829824
    flip_phase_deg: -24.899167056164327
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.19503590619039762, 0.43052830822128474]
    - [0.19503590619039762, -0.43052830822128474]
    - [0.023941130033777402, 0.0]
    - [2.5922146284275133e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.516223198857853e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008960074649706233, crank_torque_rms_N_m: 0.005067171390160946, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19493420133899184, input_power_peak_W: 0.6977887368465843}
  stable: true
  collocation_multipliers:
  - [0.19503590619039762, 0.43052830822128474]
  - [0.19503590619039762, -0.43052830822128474]
  - [0.023941130033777402, 0.0]
  - [2.5922146284275133e-06, 0.0]
  arclength: 0.9720634692860662
  newton_iterations: 2
- parameter: 12.410026068486587
  piece: 1
  frequency_hz: 12.4100260685
  initial_state: [-0.68233439591197, -0.4420289918077928, 45.455414529408095, -228.965326702912]
  metrics:
    stroke_amplitude_deg: 49.429591444218346
    mean_lift_N: 0.026327208738214602
    mean_lift_gf: 2.6846281592811616
    mean_drag_N: 0.018102740670570945
    lift_to_drag: 1.4543217083705957
    lift_coefficient: 1.3273882186233041
    aero_power_W: 0.09425710147311858
    damping_power_W: 0.002348797072937491
    input_power_W: 0.09661032890822481
    rotation_amplitude_deg: 68.17026073642586
    alpha_midstroke_deg: 24.786131043921976
    flip_phase_deg: -24.785238590738693
    flip_duration: 0.181125
    floquet_multipliers:
    - [0.19075272426927725, 0.4267077222062721]
    - [0.19075272426927725, -0.4267077222062721]
    - [0.03349497077863176, 0.0]
    - [1.9902908376238244e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.58580590585304e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00890594773003262, crank_torque_rms_N_m: 0.0050385229682373195, negative_torque_fraction: 0.3736111111111111,
    input_power_mean_W: 0.19322065790524065, input_power_peak_W: 0.6944367629888046}
  stable: true
  collocation_multipliers:
  - [0.19075272426927725, 0.4267077222062721]
  - [0.19075272426927725, -0.4267077222062721]
  - [0.03349497077863176, 0.0]
  - [1.9902908376238244e-06, 0.0]
  arclength: 0.9880879944565409
  newton_iterations: 2
- parameter: 12.434714474127505
  piece: 1
  frequency_hz: 12.4347144741
  initial_state: [-0.6779065808244653, -0.4387229164460351, 44.841553752102584, -227.1835245337143]
  metrics:
    stroke_amplitude_deg: 48.95845532587601
    mean_lift_N: 0.026063839257822498
    mean_lift_gf: 2.657771946365221
    mean_drag_N: 0.018032026398736106
    lift_to_drag: 1.4454193156931798
    lift_coefficient: 1.3342091377239795
    aero_power_W: 0.0929194342089548
    damping_power_W: 0.002327043191662967
    input_power_W: 0.09525094627628744
    rotation_amplitude_deg: 68.14218010137571
    alpha_midstroke_deg: 24.820016839513524
    flip_phase_deg: -24.582472076508243
    flip_duration: 0.186375
    floquet_multipliers:
    - [0.1854735370375319, 0.42268971163769636]
    - [0.1854735370375319, -0.42268971163769636]
    - [0.04211055566083747, 0.0]
    - [1.7796742442176145e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6916863762356226e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008820786360285455, crank_torque_rms_N_m: 0.0049934655806583034, negative_torque_fraction: 0.3763888888888889,
    input_power_mean_W: 0.19050189260668005, input_power_peak_W: 0.6891646448194473}
  stable: true
  collocation_multipliers:
  - [0.1854735370375319, 0.42268971163769636]
  - [0.1854735370375319, -0.42268971163769636]
  - [0.04211055566083747, 0.0]
  - [1.7796742442176145e-06, 0.0]
  arclength: 1.0137272347293005
  newton_iterations: 2
- parameter: 12.47423319454544
  piece: 1
  frequency_hz: 12.4742331945
  initial_state: [-0.6709839726357417, -0.4343299701020763, 43.87070320420929, -224.3939800249627]
  metrics:
    stroke_amplitude_deg: 48.22103662938592
    mean_lift_N: 0.025645788852138127
    mean_lift_gf: 2.615142668713386
    mean_drag_N: 0.017916926855702696
    lift_to_drag: 1.431372079524645
    lift_coefficient: 1.3447075140280207
    aero_power_W: 0.09080674124603508
    damping_power_W: 0.002293767345377233
    input_power_W: 0.09310503362800966
    rotation_amplitude_deg: 68.10196836233835
    alpha_midstroke_deg: 24.82914412578929
    flip_phase_deg: -24.237215025457324
    flip_duration: 0.19637500000000002
    floquet_multipliers:
    - [0.1806678298315531, 0.4168888581080059]
    - [0.1806678298315531, -0.4168888581080059]
    - [0.04947355008839075, 0.0]
    - [1.8312906603606225e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8601417356560164e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008687866138561607, crank_torque_rms_N_m: 0.00492325788859636, negative_torque_fraction: 0.37777777777777777,
    input_power_mean_W: 0.18621006729408787, input_power_peak_W: 0.6809368661106731}
  stable: true
  collocation_multipliers:
  - [0.1806678298315531, 0.4168888581080059]
  - [0.1806678298315531, -0.4168888581080059]
  - [0.04947355008839075, 0.0]
  - [1.8312906603606225e-06, 0.0]
  arclength: 1.0547500191657158
  newton_iterations: 2
- parameter: 12.53750125725278
  piece: 1
  frequency_hz: 12.5375012573
  initial_state: [-0.6603083006261679, -0.4273461157700768, 42.348053705412504, -220.09470818233368]
  metrics:
    stroke_amplitude_deg: 47.078441434608784
    mean_lift_N: 0.02497812291672932
    mean_lift_gf: 2.5470596907944425
    mean_drag_N: 0.017720740538788214
    lift_to_drag: 1.409541709730229
    lift_coefficient: 1.3602108565805024
    aero_power_W: 0.08748822812237782
    damping_power_W: 0.0022452890911418373
    input_power_W: 0.08973813275351403
    rotation_amplitude_deg: 68.03555237344239
    alpha_midstroke_deg: 24.775028437561346
    flip_phase_deg: -23.670520791230594
    flip_duration: 0.218625
    floquet_multipliers:
    - [0.1745831511402804, 0.4090624190001446]
    - [0.1745831511402804, -0.4090624190001446]
    - [0.05348432593011467, 0.0]
    - [2.1922778858133197e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1433430279300566e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008482640566949903, crank_torque_rms_N_m: 0.004815235395767997, negative_torque_fraction: 0.3819444444444444,
    input_power_mean_W: 0.17947626549730605, input_power_peak_W: 0.668223774312506}
  stable: true
  collocation_multipliers:
  - [0.1745831511402804, 0.4090624190001446]
  - [0.1745831511402804, -0.4090624190001446]
  - [0.05348432593011467, 0.0]
  - [2.1922778858133197e-06, 0.0]
  arclength: 1.1203864742639802
  newton_iterations: 2
- parameter: 12.63876553846351
  piece: 1
  frequency_hz: 12.6387655385
  initial_state: [-0.644223058548195, -0.41150347304161433, 39.98189050587891, -213.69717403942576]
  metrics:
    stroke_amplitude_deg: 45.33429233235919
    mean_lift_N: 0.023896355953803586
    mean_lift_gf: 2.436750159718516
    mean_drag_N: 0.01736119676207914
    lift_to_drag: 1.376423312360513
    lift_coefficient: 1.3809604910571798
    aero_power_W: 0.08229567205538076
    damping_power_W: 0.002182606674018288
    input_power_W: 0.08448307286600981
    rotation_amplitude_deg: 67.93958404984579
    alpha_midstroke_deg: 24.894104800220646
    flip_phase_deg: -22.8204152918691
    flip_duration: 0.239125
    floquet_multipliers:
    - [0.16720529247464372, 0.3957670628660395]
    - [0.16720529247464372, -0.3957670628660395]
    - [0.04304015195309044, 0.0]
    - [3.646352192638712e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.674671207061299e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.008171344445015745, crank_torque_rms_N_m: 0.0046519106886278895, negative_torque_fraction: 0.3875,
    input_power_mean_W: 0.16896614578785674, input_power_peak_W: 0.6489004021398662}
  stable: true
  collocation_multipliers:
  - [0.16720529247464372, 0.3957670628660395]
  - [0.16720529247464372, -0.3957670628660395]
  - [0.04304015195309044, 0.0]
  - [3.646352192638712e-06, 0.0]
  arclength: 1.2254048024212034
  newton_iterations: 2
- parameter: 12.79978651983863
  piece: 1
  frequency_hz: 12.7997865198
  initial_state: [-0.6220751264567251, -0.3381830074124537, 36.26858076067372, -204.9899392829024]
  metrics:
    stroke_amplitude_deg: 42.72479410646604
    mean_lift_N: 0.02197280427284646
    mean_lift_gf: 2.2406024761612233
    mean_drag_N: 0.016535514799645663
    lift_to_drag: 1.3288249285905094
    lift_coefficient: 1.3939033074668015
    aero_power_W: 0.07391713160729278
    damping_power_W: 0.0021452499172475636
    input_power_W: 0.0760677904781712
    rotation_amplitude_deg: 67.82446493111387
    alpha_midstroke_deg: 24.9235740513305
    flip_phase_deg: -22.302479723252734
    flip_duration: 0.22087500000000002
    floquet_multipliers:
    - [0.18915778234951278, 0.3165960332208182]
    - [0.18915778234951278, -0.3165960332208182]
    - [0.002883689825532332, 0.0]
    - [0.00014813744837085272, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.110701647630166e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007699635467915014, crank_torque_rms_N_m: 0.004407617021364005, negative_torque_fraction: 0.3958333333333333,
    input_power_mean_W: 0.15213558098147967, input_power_peak_W: 0.6192310986702316}
  stable: true
  collocation_multipliers:
  - [0.18915778234951278, 0.3165960332208182]
  - [0.18915778234951278, -0.3165960332208182]
  - [0.002883689825532332, 0.0]
  - [0.00014813744837085272, 0.0]
  arclength: 1.3934341274727606
  newton_iterations: 3
- parameter: 12.82436908762733
  piece: 1
  frequency_hz: 12.8243690876
  initial_state: [-0.6197721058820733, -0.30300957003765405, 35.63493938413893, -203.79335342984575]
  metrics:
    stroke_amplitude_deg: 42.33279565400896
    mean_lift_N: 0.02156386123558933
    mean_lift_gf: 2.19890189163367
    mean_drag_N: 0.016303505933458206
    lift_to_drag: 1.3226517856711895
    lift_coefficient: 1.3880757978900735
    aero_power_W: 0.07242971842622055
    damping_power_W: 0.0021585969414958574
    input_power_W: 0.07459398052423341
    rotation_amplitude_deg: 67.8185569917789
    alpha_midstroke_deg: 24.998785105283716
    flip_phase_deg: -22.651997296332166
    flip_duration: 0.21400000000000002
    floquet_multipliers:
    - [0.15500048323417018, 0.19946389411011986]
    - [0.15500048323417018, -0.19946389411011986]
    - [0.14908057606488795, 0.0]
    - [7.191607215031515e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.594656401482635e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007623491536756755, crank_torque_rms_N_m: 0.004369079759459395, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14918796105238077, input_power_peak_W: 0.6142848428346559}
  stable: true
  collocation_multipliers:
  - [0.15500048323417018, 0.19946389411011986]
  - [0.15500048323417018, -0.19946389411011986]
  - [0.14908057606488795, 0.0]
  - [7.191607215031515e-06, 0.0]
  arclength: 1.4207388927936386
  newton_iterations: 3
- parameter: 12.837446445200408
  piece: 1
  frequency_hz: 12.8374464452
  initial_state: [-0.6196945147321186, -0.25712955997398035, 35.19927118366154, -202.98707395215277]
  metrics:
    stroke_amplitude_deg: 42.11702417882352
    mean_lift_N: 0.021214616431660314
    mean_lift_gf: 2.1632888327471984
    mean_drag_N: 0.01606541777962598
    lift_to_drag: 1.320514456745999
    lift_coefficient: 1.3768134796743463
    aero_power_W: 0.07138871164893361
    damping_power_W: 0.002182901650441165
    input_power_W: 0.07357759681648683
    rotation_amplitude_deg: 67.82859205314891
    alpha_midstroke_deg: 25.10566397156243
    flip_phase_deg: -23.31775371662413
    flip_duration: 0.20637500000000003
    floquet_multipliers:
    - [0.7263240846277735, 0.0]
    - [0.008202381010358875, 0.2724554690116171]
    - [0.008202381010358875, -0.2724554690116171]
    - [1.38682662733875e-06, 0.0]
    stable: true
    periodicity_residual: 0.0011558053924402467
  verification: {status: verified, energy_balance_error: 8.132254070463271e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007575826920536619, crank_torque_rms_N_m: 0.004345458778455688, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.1471551936375622, input_power_peak_W: 0.611066615218725}
  stable: true
  collocation_multipliers:
  - [0.7072968368464688, 0.0]
  - [0.009029763460927494, 0.27077167983564293]
  - [0.009029763460927494, -0.27077167983564293]
  - [1.5387964195297194e-06, 0.0]
  arclength: 1.4384869902522093
  newton_iterations: 3
- parameter: 12.835962945829836
  piece: 1
  frequency_hz: 12.8359629458
  initial_state: [-0.6224135548508587, -0.19937872986018582, 35.0161443020611, -202.41960538799557]
  metrics:
    stroke_amplitude_deg: 42.1265775354547
    mean_lift_N: 0.02095364915983714
    mean_lift_gf: 2.1366775769337276
    mean_drag_N: 0.01582885575011976
    lift_to_drag: 1.323762721110059
    lift_coefficient: 1.3595743885406824
    aero_power_W: 0.07095585792179177
    damping_power_W: 0.0022176927981342846
    input_power_W: 0.07317992165632782
    rotation_amplitude_deg: 67.85371247288995
    alpha_midstroke_deg: 25.34516885435261
    flip_phase_deg: -24.34843372300313
    flip_duration: 0.198375
    floquet_multipliers:
    - [1.900157580641662, 0.0]
    - [0.005597403413796453, 0.3708763715660583]
    - [0.005597403413796453, -0.3708763715660583]
    - [3.295190485340659e-07, 0.0]
    stable: false
    periodicity_residual: 0.003947928561760357
  verification: {status: verified, energy_balance_error: 8.705852995703232e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007564689919269264, crank_torque_rms_N_m: 0.004341144230439962, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14635984333292731, input_power_peak_W: 0.6100977928416708}
  stable: false
  collocation_multipliers:
  - [1.7836114850503235, 0.0]
  - [0.004153423008521236, 0.36892466585563916]
  - [0.004153423008521236, -0.36892466585563916]
  - [3.7629479843303673e-07, 0.0]
  arclength: 1.4500232536002802
  newton_iterations: 3
- parameter: 12.824874841049844
  piece: 1
  frequency_hz: 12.824874841
  initial_state: [-0.6261315665848655, -0.15313941599888875, 35.07397534828159, -202.05809156923652]
  metrics:
    stroke_amplitude_deg: 42.289711430873524
    mean_lift_N: 0.02084346784785633
    mean_lift_gf: 2.1254422099143264
    mean_drag_N: 0.015674052039565525
    lift_to_drag: 1.32980723779925
    lift_coefficient: 1.3443329192195126
    aero_power_W: 0.071124589072345
    damping_power_W: 0.002247387136554032
    input_power_W: 0.07337141471953355
    rotation_amplitude_deg: 67.88470320665692
    alpha_midstroke_deg: 26.42111291748202
    flip_phase_deg: -25.284855511505725
    flip_duration: 0.19287500000000002
    floquet_multipliers:
    - [4.661846865223233, 0.0]
    - [0.04411531083931619, 0.40802422728719523]
    - [0.04411531083931619, -0.40802422728719523]
    - [1.109212945853534e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.652699183075273e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007583181195742492, crank_torque_rms_N_m: 0.004351942032295997, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14674282946100872, input_power_peak_W: 0.6110608181102395}
  stable: false
  collocation_multipliers:
  - [4.661846865223233, 0.0]
  - [0.04411531083931619, 0.40802422728719523]
  - [0.04411531083931619, -0.40802422728719523]
  - [1.109212945853534e-07, 0.0]
  arclength: 1.4650203959527723
  newton_iterations: 6
- parameter: 12.818743885757488
  piece: 1
  frequency_hz: 12.8187438858
  initial_state: [-0.6279793236176803, -0.1332823694102263, 35.12780730427107, -201.85724586109754]
  metrics:
    stroke_amplitude_deg: 42.384588010347294
    mean_lift_N: 0.020813193395179223
    mean_lift_gf: 2.1223550748909386
    mean_drag_N: 0.015612656726519077
    lift_to_drag: 1.3330974836477836
    lift_coefficient: 1.3376559251790037
    aero_power_W: 0.07127741943665786
    damping_power_W: 0.0022597495283399474
    input_power_W: 0.0735366414623538
    rotation_amplitude_deg: 67.89811991452879
    alpha_midstroke_deg: 26.740569112658275
    flip_phase_deg: -25.699393523425634
    flip_duration: 0.19062500000000002
    floquet_multipliers:
    - [7.213782100902934, 0.0]
    - [0.05914003638671331, 0.40655520237219084]
    - [0.05914003638671331, -0.40655520237219084]
    - [6.518171491566828e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.173330648787245e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00759568666553812, crank_torque_rms_N_m: 0.004358920033724682, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14707328289534785, input_power_peak_W: 0.6117759216947475}
  stable: false
  collocation_multipliers:
  - [7.213782100902934, 0.0]
  - [0.05914003638671331, 0.40655520237219084]
  - [0.05914003638671331, -0.40655520237219084]
  - [6.518171491566828e-08, 0.0]
  arclength: 1.4725189671290184
  newton_iterations: 4
- parameter: 12.810707877044324
  piece: 1
  frequency_hz: 12.810707877
  initial_state: [-0.6304170178084835, -0.10711420898226555, 35.20634868555085, -201.49301699212234]
  metrics:
    stroke_amplitude_deg: 42.51254342570956
    mean_lift_N: 0.020780405310756065
    mean_lift_gf: 2.11901162076306
    mean_drag_N: 0.015535920829908937
    lift_to_drag: 1.3375715246147961
    lift_coefficient: 1.3291872045215303
    aero_power_W: 0.07151452632618453
    damping_power_W: 0.002274815763830024
    input_power_W: 0.07378885939620096
    rotation_amplitude_deg: 67.91481881031697
    alpha_midstroke_deg: 27.194588870571607
    flip_phase_deg: -26.243285865408023
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [4.199776426066025, 0.0]
    - [0.10414573170452171, 0.39938455748411317]
    - [0.10414573170452171, -0.39938455748411317]
    - [1.2333666216304403e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.541554071265908e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007613089084849511, crank_torque_rms_N_m: 0.004368653188320337, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.1475777188263763, input_power_peak_W: 0.6127931587476458}
  stable: false
  collocation_multipliers:
  - [4.199776426066025, 0.0]
  - [0.10414573170452171, 0.39938455748411317]
  - [0.10414573170452171, -0.39938455748411317]
  - [1.2333666216304403e-07, 0.0]
  arclength: 1.4822671096581383
  newton_iterations: 3
- parameter: 12.809635020840451
  piece: 1
  frequency_hz: 12.8096350208
  initial_state: [-0.6308418695453879, -0.10107824503332233, 35.21378964752066, -201.35739463186133]
  metrics:
    stroke_amplitude_deg: 42.53074241128896
    mean_lift_N: 0.02076964048436385
    mean_lift_gf: 2.1179139139628567
    mean_drag_N: 0.01551874236265711
    lift_to_drag: 1.3383584828588961
    lift_coefficient: 1.3275843103781733
    aero_power_W: 0.07155059728086159
    damping_power_W: 0.002277430748102238
    input_power_W: 0.07382755741380333
    rotation_amplitude_deg: 67.91767993408563
    alpha_midstroke_deg: 27.34767358269543
    flip_phase_deg: -26.358653262042445
    flip_duration: 0.18787500000000001
    floquet_multipliers:
    - [1.946130581183454, 0.0]
    - [0.14526132776511097, 0.3791887419680989]
    - [0.14526132776511097, -0.3791887419680989]
    - [2.9021324930002435e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.374518905790773e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0076153693193068955, crank_torque_rms_N_m: 0.004370024611168783, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14765511481324767, input_power_peak_W: 0.6129253646403837}
  stable: false
  collocation_multipliers:
  - [1.946130581183454, 0.0]
  - [0.14526132776511097, 0.3791887419680989]
  - [0.14526132776511097, -0.3791887419680989]
  - [2.9021324930002435e-07, 0.0]
  arclength: 1.4838511828191203
  newton_iterations: 3
- parameter: 12.809466938008294
  piece: 1
  frequency_hz: 12.809466938
  initial_state: [-0.6309733334223349, -0.09843999397221928, 35.212560832797614, -201.28208829315298]
  metrics:
    stroke_amplitude_deg: 42.53423614616114
    mean_lift_N: 0.020763284000529195
    mean_lift_gf: 2.1172657330004836
    mean_drag_N: 0.01551115283591278
    lift_to_drag: 1.338603533868625
    lift_coefficient: 1.326994813525097
    aero_power_W: 0.07155764961057187
    damping_power_W: 0.0022783039040641137
    input_power_W: 0.07383548863073258
    rotation_amplitude_deg: 67.91818143426448
    alpha_midstroke_deg: 27.379646338121347
    flip_phase_deg: -26.406019759540484
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [1.3448000299938077, 0.0]
    - [0.17636821094272562, 0.3690750644225698]
    - [0.17636821094272562, -0.3690750644225698]
    - [4.44913593778097e-07, 0.0]
    stable: false
    periodicity_residual: 0.001442965481415546
  verification: {status: verified, energy_balance_error: -6.296212187726073e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00761566693585436, crank_torque_rms_N_m: 0.004370265006644818, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14767097722576408, input_power_peak_W: 0.6129412755299705}
  stable: false
  collocation_multipliers:
  - [1.1176448945675643, 0.0]
  - [0.19482384572946343, 0.368147305833536]
  - [0.19482384572946343, -0.368147305833536]
  - [4.954946098987718e-07, 0.0]
  arclength: 1.4843660065964395
  newton_iterations: 3
- parameter: 12.80976599657715
  piece: 1
  frequency_hz: 12.8097659966
  initial_state: [-0.6310608025558171, -0.09465717492517993, 35.202705318083204, -201.1459052140229]
  metrics:
    stroke_amplitude_deg: 42.53116123226676
    mean_lift_N: 0.020750883611461497
    mean_lift_gf: 2.1160012452225274
    mean_drag_N: 0.015499835888620176
    lift_to_drag: 1.3387808593958461
    lift_coefficient: 1.326332135284555
    aero_power_W: 0.07155169564593383
    damping_power_W: 0.0022791063449105788
    input_power_W: 0.07383034613999526
    rotation_amplitude_deg: 67.91938547382503
    alpha_midstroke_deg: 27.43336403720901
    flip_phase_deg: -26.46981925263593
    flip_duration: 0.18762500000000001
    floquet_multipliers:
    - [0.30067427953887993, 0.49471121851962857]
    - [0.30067427953887993, -0.49471121851962857]
    - [0.2567714017139236, 0.0]
    - [1.1748545998186424e-06, 0.0]
    stable: true
    periodicity_residual: 0.00080526669041856
  verification: {status: verified, energy_balance_error: -6.174301936639274e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007614826040459774, crank_torque_rms_N_m: 0.004369954068843053, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.1476606922344417, input_power_peak_W: 0.6128879052583638}
  stable: true
  collocation_multipliers:
  - [0.28251474216843, 0.5232866563391795]
  - [0.28251474216843, -0.5232866563391795]
  - [0.21280729354838304, 0.0]
  - [1.3175038627490356e-06, 0.0]
  arclength: 1.4850352775069544
  newton_iterations: 3
- parameter: 12.810516491653354
  piece: 1
  frequency_hz: 12.8105164917
  initial_state: [-0.6310129309144964, -0.09219652736904485, 35.18791126214843, -201.02858978566525]
  metrics:
    stroke_amplitude_deg: 42.520898732158834
    mean_lift_N: 0.02073924639853241
    mean_lift_gf: 2.114814579752761
    mean_drag_N: 0.015491849165294844
    lift_to_drag: 1.3387198763200518
    lift_coefficient: 1.326072876732223
    aero_power_W: 0.07153111107587723
    damping_power_W: 0.0022791895467052002
    input_power_W: 0.07380985147830045
    rotation_amplitude_deg: 67.91889182598273
    alpha_midstroke_deg: 27.47817122210971
    flip_phase_deg: -26.50805662587464
    flip_duration: 0.18762500000000001
    floquet_multipliers:
    - [0.2064142089688391, 0.5785126814609808]
    - [0.2064142089688391, -0.5785126814609808]
    - [0.08705922888139392, 0.0]
    - [3.071280549653589e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.085153580226709e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0076129874932652, crank_torque_rms_N_m: 0.004369078812573759, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14761970290201307, input_power_peak_W: 0.6127758267443094}
  stable: true
  collocation_multipliers:
  - [0.2064142089688391, 0.5785126814609808]
  - [0.2064142089688391, -0.5785126814609808]
  - [0.08705922888139392, 0.0]
  - [3.071280549653589e-06, 0.0]
  arclength: 1.4859053296906237
  newton_iterations: 3
- parameter: 12.811576448824098
  piece: 1
  frequency_hz: 12.8115764488
  initial_state: [-0.6308822277812226, -0.09033871674595448, 35.169326754261, -200.91461452428322]
  metrics:
    stroke_amplitude_deg: 42.50579794870085
    mean_lift_N: 0.020727159977288464
    mean_lift_gf: 2.113582107782827
    mean_drag_N: 0.015485134374774053
    lift_to_drag: 1.3385198652879562
    lift_coefficient: 1.3260224557065503
    aero_power_W: 0.07150067842681938
    damping_power_W: 0.0022788769466943965
    input_power_W: 0.07377911204478975
    rotation_amplitude_deg: 67.91808769182678
    alpha_midstroke_deg: 27.52192776099425
    flip_phase_deg: -26.53468836263158
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [0.16164856855997395, 0.5835210502831204]
    - [0.16164856855997395, -0.5835210502831204]
    - [0.03904922146641202, 0.0]
    - [7.165838545290297e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.008864999102239e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007610451450315413, crank_torque_rms_N_m: 0.00436781820929412, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14755822407567404, input_power_peak_W: 0.6126223833921364}
  stable: true
  collocation_multipliers:
  - [0.16164856855997395, 0.5835210502831204]
  - [0.16164856855997395, -0.5835210502831204]
  - [0.03904922146641202, 0.0]
  - [7.165838545290297e-06, 0.0]
  arclength: 1.4870363975293939
  newton_iterations: 2
- parameter: 12.813319430356604
  piece: 1
  frequency_hz: 12.8133194304
  initial_state: [-0.6306187211989395, -0.08851823317961165, 35.140537514355614, -200.76684903718873]
  metrics:
    stroke_amplitude_deg: 42.48053012763006
    mean_lift_N: 0.020710520607579504
    mean_lift_gf: 2.1118853642762314
    mean_drag_N: 0.015477491784427564
    lift_to_drag: 1.3381057406483052
    lift_coefficient: 1.3261737444000246
    aero_power_W: 0.0714495620112488
    damping_power_W: 0.0022780454532613974
    input_power_W: 0.0737271709123587
    rotation_amplitude_deg: 67.91805063401874
    alpha_midstroke_deg: 27.57974760385555
    flip_phase_deg: -26.558044153662664
    flip_duration: 0.188
    floquet_multipliers:
    - [0.1316306526670323, 0.5775104993527478]
    - [0.1316306526670323, -0.5775104993527478]
    - [0.012351538515437225, 0.0]
    - [2.399865289427189e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.921184091288459e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0076063331230353075, crank_torque_rms_N_m: 0.004365727847362668, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14745434186624176, input_power_peak_W: 0.6123741688827666}
  stable: true
  collocation_multipliers:
  - [0.1316306526670323, 0.5775104993527478]
  - [0.1316306526670323, -0.5775104993527478]
  - [0.012351538515437225, 0.0]
  - [2.399865289427189e-05, 0.0]
  arclength: 1.4888461060714262
  newton_iterations: 2
- parameter: 12.816137437637725
  piece: 1
  frequency_hz: 12.8161374376
  initial_state: [-0.6301440551847068, -0.08680938629927168, 35.09579938984057, -200.56793149956403]
  metrics:
    stroke_amplitude_deg: 42.43927241715024
    mean_lift_N: 0.020686781737183486
    mean_lift_gf: 2.109464673174171
    mean_drag_N: 0.015468456052825054
    lift_to_drag: 1.3373527174617659
    lift_coefficient: 1.3266468554403963
    aero_power_W: 0.07136581999135479
    damping_power_W: 0.0022763942988050204
    input_power_W: 0.07364178591070383
    rotation_amplitude_deg: 67.91461356722377
    alpha_midstroke_deg: 27.659657789876736
    flip_phase_deg: -26.575688777596433
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [0.11217330128258178, 0.5688764166393974]
    - [0.11217330128258178, -0.5688764166393974]
    - [0.00034550199039985947, 0.00044087112185244736]
    - [0.00034550199039985947, -0.00044087112185244736]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.817070440058264e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007599731156696965, crank_torque_rms_N_m: 0.004362332822803403, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.1472835719077039, input_power_peak_W: 0.6119772160441241}
  stable: true
  collocation_multipliers:
  - [0.11217330128258178, 0.5688764166393974]
  - [0.11217330128258178, -0.5688764166393974]
  - [0.00034550199039985947, 0.00044087112185244736]
  - [0.00034550199039985947, -0.00044087112185244736]
  arclength: 1.4917416397386778
  newton_iterations: 2
- parameter: 12.820663682433333
  piece: 1
  frequency_hz: 12.8206636824
  initial_state: [-0.6293336548395215, -0.0853233546916304, 35.02583061570822, -200.28989489535383]
  metrics:
    stroke_amplitude_deg: 42.372700255860714
    mean_lift_N: 0.020651849901494046
    mean_lift_gf: 2.105902617254011
    mean_drag_N: 0.015457280974725623
    lift_to_drag: 1.336059681858803
    lift_coefficient: 1.3276335963768726
    aero_power_W: 0.07123022959482576
    damping_power_W: 0.002273440627826289
    input_power_W: 0.07350325212965797
    rotation_amplitude_deg: 67.91286213402597
    alpha_midstroke_deg: 27.77422969049591
    flip_phase_deg: -26.583608075117482
    flip_duration: 0.189
    floquet_multipliers:
    - [0.09955999009151947, 0.5607059172099111]
    - [0.09955999009151947, -0.5607059172099111]
    - [-0.0010484926619494647, 0.0]
    - [-0.00031704703968126054, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.688088376630022e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007589202537976163, crank_torque_rms_N_m: 0.004356873025663713, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14700650430003462, input_power_peak_W: 0.6113452178537058}
  stable: true
  collocation_multipliers:
  - [0.09955999009151947, 0.5607059172099111]
  - [0.09955999009151947, -0.5607059172099111]
  - [-0.0010484926619494647, 0.0]
  - [-0.00031704703968126054, 0.0]
  arclength: 1.4963744936062804
  newton_iterations: 2
- parameter: 12.827915329478115
  piece: 1
  frequency_hz: 12.8279153295
  initial_state: [-0.6279915546947538, -0.08420822841872826, 34.9157555157924, -199.88732672914995]
  metrics:
    stroke_amplitude_deg: 42.26600311814167
    mean_lift_N: 0.020599120985192596
    mean_lift_gf: 2.1005257641694763
    mean_drag_N: 0.015442701198082961
    lift_to_drag: 1.3339065958065515
    lift_coefficient: 1.3294338378892925
    aero_power_W: 0.07101206113742847
    damping_power_W: 0.002268421763182655
    input_power_W: 0.07328007842304973
    rotation_amplitude_deg: 67.90705985786848
    alpha_midstroke_deg: 27.94311641968191
    flip_phase_deg: -26.57535968615248
    flip_duration: 0.19012500000000002
    floquet_multipliers:
    - [0.09095130505439583, 0.5537609879359443]
    - [0.09095130505439583, -0.5537609879359443]
    - [0.001271137346152271, 0.0]
    - [0.0002746889225748866, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.519611470121014e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0075724499053389915, crank_torque_rms_N_m: 0.004348141216023682, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14656015682825396, input_power_peak_W: 0.6103407430234913}
  stable: true
  collocation_multipliers:
  - [0.09095130505439583, 0.5537609879359443]
  - [0.09095130505439583, -0.5537609879359443]
  - [0.001271137346152271, 0.0]
  - [0.0002746889225748866, 0.0]
  arclength: 1.5037870597944445
  newton_iterations: 2
- parameter: 12.839523285289719
  piece: 1
  frequency_hz: 12.8395232853
  initial_state: [-0.625812114093848, -0.08366434344888231, 34.74196606384822, -199.28735394127847]
  metrics:
    stroke_amplitude_deg: 42.09582407697085
    mean_lift_N: 0.020518025271201706
    mean_lift_gf: 2.092256302733523
    mean_drag_N: 0.015422582834413744
    lift_to_drag: 1.3303883980715643
    lift_coefficient: 1.332515598140471
    aero_power_W: 0.0706626148316524
    damping_power_W: 0.002260145820889149
    input_power_W: 0.07292237513026811
    rotation_amplitude_deg: 67.89799742279016
    alpha_midstroke_deg: 28.196827387711423
    flip_phase_deg: -26.540662832824186
    flip_duration: 0.19187500000000002
    floquet_multipliers:
    - [0.0850764745096751, 0.5476170004900276]
    - [0.0850764745096751, -0.5476170004900276]
    - [0.006262634289823956, 0.0]
    - [5.911129347341028e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.28674872075029e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007545850307288578, crank_torque_rms_N_m: 0.004334240124821388, negative_torque_fraction: 0.39861111111111114,
    input_power_mean_W: 0.14584475021671664, input_power_peak_W: 0.6087471670413581}
  stable: true
  collocation_multipliers:
  - [0.0850764745096751, 0.5476170004900276]
  - [0.0850764745096751, -0.5476170004900276]
  - [0.006262634289823956, 0.0]
  - [5.911129347341028e-05, 0.0]
  arclength: 1.5156471656955073
  newton_iterations: 2
- parameter: 12.85810057414179
  piece: 1
  frequency_hz: 12.8581005741
  initial_state: [-0.6223227031463813, -0.08398596756790423, 34.467007188150085, -198.37453770559358]
  metrics:
    stroke_amplitude_deg: 41.82570507668166
    mean_lift_N: 0.020391529727210273
    mean_lift_gf: 2.0793573470257707
    mean_drag_N: 0.01539316941196396
    lift_to_drag: 1.3247128763074265
    lift_coefficient: 1.3375874936466488
    aero_power_W: 0.07010460888117578
    damping_power_W: 0.002246774904241298
    input_power_W: 0.07235102588144285
    rotation_amplitude_deg: 67.88285208547916
    alpha_midstroke_deg: 28.582172912355357
    flip_phase_deg: -26.462500184566185
    flip_duration: 0.19512500000000002
    floquet_multipliers:
    - [0.07865287859862276, 0.5412237163573271]
    - [0.07865287859862276, -0.5412237163573271]
    - [0.011562351702563289, 0.0]
    - [3.534520053893424e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.946771243021843e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007503755365434248, crank_torque_rms_N_m: 0.004312217429330319, negative_torque_fraction: 0.4013888888888889,
    input_power_mean_W: 0.14470205175643713, input_power_peak_W: 0.6062271098704526}
  stable: true
  collocation_multipliers:
  - [0.07865287859862276, 0.5412237163573271]
  - [0.07865287859862276, -0.5412237163573271]
  - [0.011562351702563289, 0.0]
  - [3.534520053893424e-05, 0.0]
  arclength: 1.5346233351372076
  newton_iterations: 2
- parameter: 12.887833443474925
  piece: 1
  frequency_hz: 12.8878334435
  initial_state: [-0.61680538073448, -0.0856646815365355, 34.032559334820135, -196.97096051345798]
  metrics:
    stroke_amplitude_deg: 41.39984553134285
    mean_lift_N: 0.020192728408728215
    mean_lift_gf: 2.059085254264016
    mean_drag_N: 0.015348060875668628
    lift_to_drag: 1.3156533957159282
    lift_coefficient: 1.3457063575702042
    aero_power_W: 0.06921734075228062
    damping_power_W: 0.0022255441127167637
    input_power_W: 0.07144256846672829
    rotation_amplitude_deg: 67.85846304977268
    alpha_midstroke_deg: 29.086896319402204
    flip_phase_deg: -26.311640525904018
    flip_duration: 0.20075
    floquet_multipliers:
    - [0.07232277560268424, 0.534387151133636]
    - [0.07232277560268424, -0.534387151133636]
    - [0.017556912525961102, 0.0]
    - [2.6161873342520412e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.428707924089196e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0074375307494065936, crank_torque_rms_N_m: 0.004277578998693758, negative_torque_fraction: 0.4013888888888889,
    input_power_mean_W: 0.14288513695165012, input_power_peak_W: 0.6022662926272824}
  stable: true
  collocation_multipliers:
  - [0.07232277560268424, 0.534387151133636]
  - [0.07232277560268424, -0.534387151133636]
  - [0.017556912525961102, 0.0]
  - [2.6161873342520412e-05, 0.0]
  arclength: 1.564985206243928
  newton_iterations: 2
- parameter: 12.93542998564858
  piece: 1
  frequency_hz: 12.9354299856
  initial_state: [-0.6081882904515781, -0.08953955167413354, 33.348841765352056, -194.80809343807928]
  metrics:
    stroke_amplitude_deg: 40.73436022916317
    mean_lift_N: 0.01987923809773338
    mean_lift_gf: 2.0271181389907236
    mean_drag_N: 0.015275895844347588
    lift_to_drag: 1.30134679499593
    lift_coefficient: 1.3584034248210155
    aero_power_W: 0.06781413299226234
    damping_power_W: 0.002192492960338676
    input_power_W: 0.07000637314869654
    rotation_amplitude_deg: 67.82039844869504
    alpha_midstroke_deg: 29.81774236035404
    flip_phase_deg: -26.03657525667574
    flip_duration: 0.21262500000000004
    floquet_multipliers:
    - [0.06383307282226156, 0.5256588505924287]
    - [0.06383307282226156, -0.5256588505924287]
    - [0.02512632602365812, 0.0]
    - [2.1455699050307695e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6111555721092423e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.007334304099432217, crank_torque_rms_N_m: 0.004223646859958497, negative_torque_fraction: 0.4013888888888889,
    input_power_mean_W: 0.14001274625984372, input_power_peak_W: 0.5961007262999405}
  stable: true
  collocation_multipliers:
  - [0.06383307282226156, 0.5256588505924287]
  - [0.06383307282226156, -0.5256588505924287]
  - [0.02512632602365812, 0.0]
  - [2.1455699050307695e-05, 0.0]
  arclength: 1.6135642000146808
  newton_iterations: 2
- parameter: 13.011643403235926
  piece: 1
  frequency_hz: 13.0116434032
  initial_state: [-0.5949027636691692, -0.09700751093936556, 32.281824531360265, -191.49453094578823]
  metrics:
    stroke_amplitude_deg: 39.70635869150593
    mean_lift_N: 0.019384909136895792
    mean_lift_gf: 1.9767106133996617
    mean_drag_N: 0.015155266453130565
    lift_to_drag: 1.2790873190415948
    lift_coefficient: 1.3778181860996628
    aero_power_W: 0.06561264947666359
    damping_power_W: 0.002142534623317432
    input_power_W: 0.06775503061543602
    rotation_amplitude_deg: 67.76170916332207
    alpha_midstroke_deg: 30.9252486967634
    flip_phase_deg: -25.54678702540942
    flip_duration: 0.33475000000000005
    floquet_multipliers:
    - [0.051491577238115, 0.5138003804003018]
    - [0.051491577238115, -0.5138003804003018]
    - [0.03499753235700102, 0.0]
    - [1.9603870106055137e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2652863354225405e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0071754891368603245, crank_torque_rms_N_m: 0.004140844910657896, negative_torque_fraction: 0.4041666666666667,
    input_power_mean_W: 0.13551006119916367, input_power_peak_W: 0.5866290049090931}
  stable: true
  collocation_multipliers:
  - [0.051491577238115, 0.5138003804003018]
  - [0.051491577238115, -0.5138003804003018]
  - [0.03499753235700102, 0.0]
  - [1.9603870106055137e-05, 0.0]
  arclength: 1.6912905900478852
  newton_iterations: 2
- parameter: 13.133738846949754
  piece: 1
  frequency_hz: 13.1337388469
  initial_state: [-0.574918254246023, -0.1090857779567674, 30.638611620534313, -186.4882305420983]
  metrics:
    stroke_amplitude_deg: 38.15116426595802
    mean_lift_N: 0.018609238066314895
    mean_lift_gf: 1.897614176738733
    mean_drag_N: 0.014944385948714247
    lift_to_drag: 1.2452327001040786
    lift_coefficient: 1.406205583979387
    aero_power_W: 0.06220349180738876
    damping_power_W: 0.0020712832558170465
    input_power_W: 0.06427478147102092
    rotation_amplitude_deg: 67.67184522336102
    alpha_midstroke_deg: 32.46629518014456
    flip_phase_deg: -24.70382852367956
    flip_duration: 0.32637499999999997
    floquet_multipliers:
    - [0.03759630204970884, 0.4979522053848113]
    - [0.03759630204970884, -0.4979522053848113]
    - [0.04557454308248789, 0.0]
    - [2.173915344723278e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.969407856293873e-08, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006936962150520234, crank_torque_rms_N_m: 0.004016776467958102, negative_torque_fraction: 0.4097222222222222,
    input_power_mean_W: 0.12854956295513423, input_power_peak_W: 0.5724500132123265}
  stable: true
  collocation_multipliers:
  - [0.03759630204970884, 0.4979522053848113]
  - [0.03759630204970884, -0.4979522053848113]
  - [0.04557454308248789, 0.0]
  - [2.173915344723278e-05, 0.0]
  arclength: 1.8156528141010124
  newton_iterations: 2
- parameter: 13.329460814229723
  piece: 1
  frequency_hz: 13.3294608142
  initial_state: [-0.5458015460078419, -0.12227001049183295, 28.157886023320273, -179.13443588670864]
  metrics:
    stroke_amplitude_deg: 35.863879994919174
    mean_lift_N: 0.017398857651119235
    mean_lift_gf: 1.7741897234141357
    mean_drag_N: 0.014553396125345404
    lift_to_drag: 1.1955187298735261
    lift_coefficient: 1.4444203427773683
    aero_power_W: 0.057015509083714166
    damping_power_W: 0.0019824259578871293
    input_power_W: 0.05899821946220833
    rotation_amplitude_deg: 67.54052519417212
    alpha_midstroke_deg: 34.68717088891993
    flip_phase_deg: -23.376267423380508
    flip_duration: 0.31162500000000004
    floquet_multipliers:
    - [0.017499957515582882, 0.476635745206686]
    - [0.017499957515582882, -0.476635745206686]
    - [0.0457311892735127, 0.0]
    - [3.367956602829184e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.820833740890566e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006588524734077894, crank_torque_rms_N_m: 0.0038369508464777278, negative_torque_fraction: 0.4152777777777778,
    input_power_mean_W: 0.1179964389112333, input_power_peak_W: 0.5517986470302153}
  stable: true
  collocation_multipliers:
  - [0.017499957515582882, 0.476635745206686]
  - [0.017499957515582882, -0.476635745206686]
  - [0.0457311892735127, 0.0]
  - [3.367956602829184e-05, 0.0]
  arclength: 2.014632372586016
  newton_iterations: 3
- parameter: 13.584407531163652
  piece: 1
  frequency_hz: 13.5844075312
  initial_state: [-0.5126501790146264, -0.11197024472981448, 25.13724361375952, -170.7860121876919]
  metrics:
    stroke_amplitude_deg: 33.205572287229664
    mean_lift_N: 0.01583428584873593
    mean_lift_gf: 1.6146478000883002
    mean_drag_N: 0.013916753026619324
    lift_to_drag: 1.1377859345817833
    lift_coefficient: 1.4764124848444633
    aero_power_W: 0.05062099958637006
    damping_power_W: 0.0019219537746881228
    input_power_W: 0.052543696368452235
    rotation_amplitude_deg: 67.401365778658
    alpha_midstroke_deg: 37.40505962658424
    flip_phase_deg: -22.158482080490614
    flip_duration: 0.288875
    floquet_multipliers:
    - [0.007945868551244982, 0.4459345873757331]
    - [0.007945868551244982, -0.4459345873757331]
    - [0.015535324663946908, 0.0]
    - [0.00019461312689854067, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4140752276834998e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.006184829296717058, crank_torque_rms_N_m: 0.0036309996525802596, negative_torque_fraction: 0.4236111111111111,
    input_power_mean_W: 0.1050873927694866, input_power_peak_W: 0.5278958984578848}
  stable: true
  collocation_multipliers:
  - [0.007945868551244982, 0.4459345873757331]
  - [0.007945868551244982, -0.4459345873757331]
  - [0.015535324663946908, 0.0]
  - [0.00019461312689854067, 0.0]
  arclength: 2.2733057986165206
  newton_iterations: 3
- parameter: 13.749875183081809
  piece: 1
  frequency_hz: 13.7498751831
  initial_state: [-0.49420420419571054, -0.06451877208635153, 23.172621737708955, -165.9935143742235]
  metrics:
    stroke_amplitude_deg: 31.64161602432341
    mean_lift_N: 0.014719977190762052
    mean_lift_gf: 1.5010199396085362
    mean_drag_N: 0.013344899289467298
    lift_to_drag: 1.103041459621959
    lift_coefficient: 1.4753833722298213
    aero_power_W: 0.0464453276556412
    damping_power_W: 0.0019314412273779217
    input_power_W: 0.04837795710953967
    rotation_amplitude_deg: 67.34019175531712
    alpha_midstroke_deg: 39.29004134616023
    flip_phase_deg: -22.31557679879291
    flip_duration: 0.2685
    floquet_multipliers:
    - [0.021011457886346105, 0.393823706998901]
    - [0.021011457886346105, -0.393823706998901]
    - [-0.0012455906774462393, 0.002133627926580824]
    - [-0.0012455906774462393, -0.002133627926580824]
    stable: true
    periodicity_residual: 7.383949304167313e-05
  verification: {status: verified, energy_balance_error: 2.4561320724095e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00594188720526322, crank_torque_rms_N_m: 0.0035092378305476885, negative_torque_fraction: 0.42916666666666664,
    input_power_mean_W: 0.09675591417699778, input_power_peak_W: 0.5133375428826916}
  stable: true
  collocation_multipliers:
  - [0.02125773186968237, 0.39371647789119646]
  - [0.02125773186968237, -0.39371647789119646]
  - [-0.0012875673100987946, 0.002151544362301179]
  - [-0.0012875673100987946, -0.002151544362301179]
  arclength: 2.4414435255363487
  newton_iterations: 3
- parameter: 13.853363323566033
  piece: 1
  frequency_hz: 13.8533633236
  initial_state: [-0.4874011124518041, 0.08978237543971118, 21.313824963518414, -160.81878095144123]
  metrics:
    stroke_amplitude_deg: 30.726792282272164
    mean_lift_N: 0.013511886947116152
    mean_lift_gf: 1.3778290187899183
    mean_drag_N: 0.01248958936625918
    lift_to_drag: 1.0818519769447925
    lift_coefficient: 1.414762944625602
    aero_power_W: 0.04289844585729378
    damping_power_W: 0.002023634920822713
    input_power_W: 0.04492396036034623
    rotation_amplitude_deg: 67.3543649246767
    alpha_midstroke_deg: 41.26608552474991
    flip_phase_deg: -25.264033240497998
    flip_duration: 0.237875
    floquet_multipliers:
    - [1.008157031786148, 0.0]
    - [-0.16200739798673264, 0.339087601345269]
    - [-0.16200739798673264, -0.339087601345269]
    - [1.2134921292466164e-05, 0.0]
    stable: false
    periodicity_residual: 0.00033766082451255376
  verification: {status: verified, energy_balance_error: 4.18391925970749e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0057729686186963535, crank_torque_rms_N_m: 0.0034298104137481388, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08984792071182232, input_power_peak_W: 0.5024979443105615}
  stable: false
  collocation_multipliers:
  - [1.002040645289622, 0.0]
  - [-0.16216432051569085, 0.3390929157120916]
  - [-0.16216432051569085, -0.3390929157120916]
  - [1.1974740236193836e-05, 0.0]
  arclength: 2.5507330480342367
  newton_iterations: 7
- parameter: 13.807780291072596
  piece: 1
  frequency_hz: 13.8077802911
  initial_state: [-0.4987039448565139, 0.2436910947666663, 20.75211789831476, -155.74776819202248]
  metrics:
    stroke_amplitude_deg: 31.17595370605474
    mean_lift_N: 0.013086144113097636
    mean_lift_gf: 1.3344153317491332
    mean_drag_N: 0.01194467467828992
    lift_to_drag: 1.0955630408990877
    lift_coefficient: 1.3397909447666234
    aero_power_W: 0.04265606068374006
    damping_power_W: 0.002109201336031737
    input_power_W: 0.044767972119010506
    rotation_amplitude_deg: 67.42656079133862
    alpha_midstroke_deg: 41.73557412816743
    flip_phase_deg: -28.897749378896886
    flip_duration: 0.21887500000000001
    floquet_multipliers:
    - [8.809013699608755, 0.0]
    - [-0.1484167894687022, 0.48905136984200587]
    - [-0.1484167894687022, -0.48905136984200587]
    - [1.019837403183922e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0536564656185346e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005805477793487257, crank_torque_rms_N_m: 0.003453700867485454, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08953594422542153, input_power_peak_W: 0.5036649211143106}
  stable: false
  collocation_multipliers:
  - [8.809013699608755, 0.0]
  - [-0.1484167894687022, 0.48905136984200587]
  - [-0.1484167894687022, -0.48905136984200587]
  - [1.019837403183922e-06, 0.0]
  arclength: 2.583519904783603
  newton_iterations: 6
- parameter: 13.792657949851174
  piece: 1
  frequency_hz: 13.7926579499
  initial_state: [-0.5017212264168007, 0.2724424847184556, 20.70155077689234, -154.55322907498638]
  metrics:
    stroke_amplitude_deg: 31.32566018632588
    mean_lift_N: 0.013044074685759795
    mean_lift_gf: 1.3301254440364239
    mean_drag_N: 0.01185457797532534
    lift_to_drag: 1.1003407049082918
    lift_coefficient: 1.3256517539481478
    aero_power_W: 0.042780277563700106
    damping_power_W: 0.0021235581334554483
    input_power_W: 0.04490664314645701
    rotation_amplitude_deg: 67.4419593707572
    alpha_midstroke_deg: 24.417176786960535
    flip_phase_deg: -29.60887512949002
    flip_duration: 0.21625000000000003
    floquet_multipliers:
    - [9.14017279689147, 0.0]
    - [-0.11977267845670633, 0.5007484087240771]
    - [-0.11977267845670633, -0.5007484087240771]
    - [1.0072416904604635e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.251746077521162e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005821519854955413, crank_torque_rms_N_m: 0.003463373566984203, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08981328628801924, input_power_peak_W: 0.504503539431948}
  stable: false
  collocation_multipliers:
  - [9.14017279689147, 0.0]
  - [-0.11977267845670633, 0.5007484087240771]
  - [-0.11977267845670633, -0.5007484087240771]
  - [1.0072416904604635e-06, 0.0]
  arclength: 2.599913333158286
  newton_iterations: 5
- parameter: 13.787862401074518
  piece: 1
  frequency_hz: 13.7878624011
  initial_state: [-0.5027618303269001, 0.28336842890911057, 20.678046285981704, -154.04446108643094]
  metrics:
    stroke_amplitude_deg: 31.375134567844665
    mean_lift_N: 0.013027355676142272
    mean_lift_gf: 1.3284205795192314
    mean_drag_N: 0.011821425449443576
    lift_to_drag: 1.1020122515559625
    lift_coefficient: 1.3206987478095398
    aero_power_W: 0.04282516245049671
    damping_power_W: 0.0021281977831411818
    input_power_W: 0.04495620466259748
    rotation_amplitude_deg: 67.4478638370816
    alpha_midstroke_deg: 24.490773716821028
    flip_phase_deg: -29.872686660020207
    flip_duration: 0.21525
    floquet_multipliers:
    - [4.05408611255954, 0.0]
    - [-0.08356401678492964, 0.5040455929431135]
    - [-0.08356401678492964, -0.5040455929431135]
    - [2.3716991799065025e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.327110975982472e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005826776407439794, crank_torque_rms_N_m: 0.003466609554091646, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08991240935286891, input_power_peak_W: 0.5047835133927849}
  stable: false
  collocation_multipliers:
  - [4.05408611255954, 0.0]
  - [-0.08356401678492964, 0.5040455929431135]
  - [-0.08356401678492964, -0.5040455929431135]
  - [2.3716991799065025e-06, 0.0]
  arclength: 2.6052411973800584
  newton_iterations: 4
- parameter: 13.786509566929173
  piece: 1
  frequency_hz: 13.7865095669
  initial_state: [-0.5031479398030525, 0.28874721091159594, 20.661143451829012, -153.76311262510808]
  metrics:
    stroke_amplitude_deg: 31.390802211037478
    mean_lift_N: 0.013016920582557559
    mean_lift_gf: 1.3273564961080042
    mean_drag_N: 0.011805385313644107
    lift_to_drag: 1.1026256438672286
    lift_coefficient: 1.3185826114780625
    aero_power_W: 0.042838714248480285
    damping_power_W: 0.002129917833066862
    input_power_W: 0.04497149456938973
    rotation_amplitude_deg: 67.44976198658424
    alpha_midstroke_deg: 24.516954479028055
    flip_phase_deg: -29.997943486530456
    flip_duration: 0.21500000000000002
    floquet_multipliers:
    - [1.3626651926095152, 0.0]
    - [-0.019853591607129444, 0.5277921246372241]
    - [-0.019853591607129444, -0.5277921246372241]
    - [6.69511655550197e-06, 0.0]
    stable: false
    periodicity_residual: 0.0014563902430204897
  verification: {status: verified, energy_balance_error: 6.365116102972837e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0058282711998225364, crank_torque_rms_N_m: 0.003467627842418757, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08994298911669094, input_power_peak_W: 0.5048634688552937}
  stable: false
  collocation_multipliers:
  - [1.6728447020167083, 0.0]
  - [-0.03371545635437848, 0.5211274384173252]
  - [-0.03371545635437848, -0.5211274384173252]
  - [5.614025019645888e-06, 0.0]
  arclength: 2.6069727532521343
  newton_iterations: 4
- parameter: 13.786394728878118
  piece: 1
  frequency_hz: 13.7863947289
  initial_state: [-0.5032776433538065, 0.2916660348376642, 20.64862970432193, -153.59263718723506]
  metrics:
    stroke_amplitude_deg: 31.39397142714468
    mean_lift_N: 0.01300962930863888
    mean_lift_gf: 1.3266129930851902
    mean_drag_N: 0.011796605549216738
    lift_to_drag: 1.1028282037880535
    lift_coefficient: 1.3175999146405328
    aero_power_W: 0.04284032612546274
    damping_power_W: 0.0021305387110134187
    input_power_W: 0.044973737024888036
    rotation_amplitude_deg: 67.44996055061205
    alpha_midstroke_deg: 24.459945236038713
    flip_phase_deg: -30.064673043722326
    flip_duration: 0.21500000000000002
    floquet_multipliers:
    - [0.01732481882574767, 0.5875455645320325]
    - [0.01732481882574767, -0.5875455645320325]
    - [0.6095159756711241, 0.0]
    - [1.2157010998797463e-05, 0.0]
    stable: true
    periodicity_residual: 0.0008747122788825635
  verification: {status: verified, energy_balance_error: 6.386368138109847e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00582840906971614, crank_torque_rms_N_m: 0.003467823298749655, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08994747401019726, input_power_peak_W: 0.5048712061064433}
  stable: true
  collocation_multipliers:
  - [0.7654491733015608, 0.0]
  - [0.012037350438801483, 0.5658240209424725]
  - [0.012037350438801483, -0.5658240209424725]
  - [1.0527589335919957e-05, 0.0]
  arclength: 2.607535508910559
  newton_iterations: 3
- parameter: 13.786985277724723
  piece: 1
  frequency_hz: 13.7869852777
  initial_state: [-0.5033047520359382, 0.2943772235158249, 20.633417723763024, -153.4141959188268]
  metrics:
    stroke_amplitude_deg: 31.390832001628127
    mean_lift_N: 0.013000857940030008
    mean_lift_gf: 1.3257185624071428
    mean_drag_N: 0.011788145496872538
    lift_to_drag: 1.102875591710266
    lift_coefficient: 1.316862125337098
    aero_power_W: 0.04283545811833288
    damping_power_W: 0.002130784035723082
    input_power_W: 0.044969123316851
    rotation_amplitude_deg: 67.45014985175973
    alpha_midstroke_deg: 24.560379859280225
    flip_phase_deg: -30.12679900114244
    flip_duration: 0.21475
    floquet_multipliers:
    - [0.0023893815420818337, 0.6573203295965339]
    - [0.0023893815420818337, -0.6573203295965339]
    - [0.2778816092091682, 0.0]
    - [2.153730171366844e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.406980128866873e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005827769804834188, crank_torque_rms_N_m: 0.003467596450124832, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08993824658433422, input_power_peak_W: 0.5048374555019717}
  stable: true
  collocation_multipliers:
  - [0.0023893815420818337, 0.6573203295965339]
  - [0.0023893815420818337, -0.6573203295965339]
  - [0.2778816092091682, 0.0]
  - [2.153730171366844e-05, 0.0]
  arclength: 2.608267091266511
  newton_iterations: 3
- parameter: 13.78787083928758
  piece: 1
  frequency_hz: 13.7878708393
  initial_state: [-0.5032497796845253, 0.29596980378498067, 20.621518925362, -153.2938678339212]
  metrics:
    stroke_amplitude_deg: 31.384420768021176
    mean_lift_N: 0.012994062111035707
    mean_lift_gf: 1.3250255807065314
    mean_drag_N: 0.011782887731614311
    lift_to_drag: 1.1027909632179327
    lift_coefficient: 1.3165424330253168
    aero_power_W: 0.04282733855989342
    damping_power_W: 0.0021306780300830498
    input_power_W: 0.04496090293078966
    rotation_amplitude_deg: 67.45027065859979
    alpha_midstroke_deg: 24.467416044136904
    flip_phase_deg: -30.163732605124896
    flip_duration: 0.21487500000000004
    floquet_multipliers:
    - [-0.04511017512641971, 0.6887860285060332]
    - [-0.04511017512641971, -0.6887860285060332]
    - [0.15334205461068295, 0.0]
    - [3.598687709908677e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.419668256280709e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005826820116766979, crank_torque_rms_N_m: 0.003467154978617554, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.0899218058281386, input_power_peak_W: 0.5047876089367228}
  stable: true
  collocation_multipliers:
  - [-0.04511017512641971, 0.6887860285060332]
  - [-0.04511017512641971, -0.6887860285060332]
  - [0.15334205461068295, 0.0]
  - [3.598687709908677e-05, 0.0]
  arclength: 2.6092181483292487
  newton_iterations: 3
- parameter: 13.789064039090507
  piece: 1
  frequency_hz: 13.7890640391
  initial_state: [-0.5031425196657601, 0.297258240385822, 20.60928554735078, -153.1828174021571]
  metrics:
    stroke_amplitude_deg: 31.37520220917847
    mean_lift_N: 0.012987073369241712
    mean_lift_gf: 1.324312927374966
    mean_drag_N: 0.011778338489397052
    lift_to_drag: 1.1026235475345503
    lift_coefficient: 1.3163798357262426
    aero_power_W: 0.042816090714807846
    damping_power_W: 0.0021303746532880924
    input_power_W: 0.04494935582372947
    rotation_amplitude_deg: 67.45021888016421
    alpha_midstroke_deg: 24.527448899341184
    flip_phase_deg: -30.194291350957275
    flip_duration: 0.21500000000000002
    floquet_multipliers:
    - [-0.07849920489348314, 0.6962452957302521]
    - [-0.07849920489348314, -0.6962452957302521]
    - [0.09323300787100533, 0.0]
    - [5.7614137736309026e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.43047176219065e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0058255429530849265, crank_torque_rms_N_m: 0.0034665253958106623, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08989871163116818, input_power_peak_W: 0.5047206406667136}
  stable: true
  collocation_multipliers:
  - [-0.07849920489348314, 0.6962452957302521]
  - [-0.07849920489348314, -0.6962452957302521]
  - [0.09323300787100533, 0.0]
  - [5.7614137736309026e-05, 0.0]
  arclength: 2.610454522510808
  newton_iterations: 2
- parameter: 13.79100122969507
  piece: 1
  frequency_hz: 13.7910012297
  initial_state: [-0.5029379167560452, 0.2985803815474613, 20.592888874329123, -153.04838796966914]
  metrics:
    stroke_amplitude_deg: 31.35969559893025
    mean_lift_N: 0.012977652281639229
    mean_lift_gf: 1.3233522437977523
    mean_drag_N: 0.011773191664324714
    lift_to_drag: 1.1023053604881239
    lift_coefficient: 1.3163562310739354
    aero_power_W: 0.04279761617310362
    damping_power_W: 0.0021297408083655518
    input_power_W: 0.04493025156972346
    rotation_amplitude_deg: 67.44878565920042
    alpha_midstroke_deg: 24.441799485975213
    flip_phase_deg: -30.226878913473726
    flip_duration: 0.215125
    floquet_multipliers:
    - [-0.10648834445741973, 0.6949367519427898]
    - [-0.10648834445741973, -0.6949367519427898]
    - [0.05227489320928931, 0.0]
    - [0.00010260454429743837, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.442403844096617e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005823469404204598, crank_torque_rms_N_m: 0.0034654707087617884, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08986050314520201, input_power_peak_W: 0.5046118716409232}
  stable: true
  collocation_multipliers:
  - [-0.10648834445741973, 0.6949367519427898]
  - [-0.10648834445741973, -0.6949367519427898]
  - [0.05227489320928931, 0.0]
  - [0.00010260454429743837, 0.0]
  arclength: 2.6124327212013023
  newton_iterations: 2
- parameter: 13.794121649707145
  piece: 1
  frequency_hz: 13.7941216497
  initial_state: [-0.5025750581973696, 0.2998674324087045, 20.57027719713954, -152.8821629861682]
  metrics:
    stroke_amplitude_deg: 31.33414120815084
    mean_lift_N: 0.012964570417456498
    mean_lift_gf: 1.322018264897442
    mean_drag_N: 0.011767331421032885
    lift_to_drag: 1.1017426087178672
    lift_coefficient: 1.3165792503574092
    aero_power_W: 0.0427676189837366
    damping_power_W: 0.0021285676696233408
    input_power_W: 0.044899085109765494
    rotation_amplitude_deg: 67.44835304918014
    alpha_midstroke_deg: 24.531817140029947
    flip_phase_deg: -30.26084707761952
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.12809515055767645, 0.6888672400564627]
    - [-0.12809515055767645, -0.6888672400564627]
    - [0.025632934506400414, 0.0]
    - [0.0002120287896181167, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.455491016058604e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005820132531047179, crank_torque_rms_N_m: 0.0034637373431885285, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08979817026547256, input_power_peak_W: 0.5044368374049542}
  stable: true
  collocation_multipliers:
  - [-0.12809515055767645, 0.6888672400564627]
  - [-0.12809515055767645, -0.6888672400564627]
  - [0.025632934506400414, 0.0]
  - [0.0002120287896181167, 0.0]
  arclength: 2.6155978391060932
  newton_iterations: 2
- parameter: 13.799129490759638
  piece: 1
  frequency_hz: 13.7991294908
  initial_state: [-0.5019570806808924, 0.3010137864622141, 20.53815939801696, -152.6705302968546]
  metrics:
    stroke_amplitude_deg: 31.292534716227614
    mean_lift_N: 0.012945856645561396
    mean_lift_gf: 1.3201099912367011
    mean_drag_N: 0.011760559631691363
    lift_to_drag: 1.100785766238198
    lift_coefficient: 1.317220554972009
    aero_power_W: 0.04271921999392737
    damping_power_W: 0.0021265221647604996
    input_power_W: 0.04484864378558564
    rotation_amplitude_deg: 67.4463648569142
    alpha_midstroke_deg: 24.488956140080187
    flip_phase_deg: -30.295127912932312
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [-0.1439345903124544, 0.681073595968262]
    - [-0.1439345903124544, -0.681073595968262]
    - [0.009441432693610825, 0.0]
    - [0.0005885669461310595, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.469820830357024e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005814783991433429, crank_torque_rms_N_m: 0.003460920159914236, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08969728764780063, input_power_peak_W: 0.5041562373120335}
  stable: true
  collocation_multipliers:
  - [-0.1439345903124544, 0.681073595968262]
  - [-0.1439345903124544, -0.681073595968262]
  - [0.009441432693610825, 0.0]
  - [0.0005885669461310595, 0.0]
  arclength: 2.620662027753759
  newton_iterations: 2
- parameter: 13.8071527059932
  piece: 1
  frequency_hz: 13.807152706
  initial_state: [-0.500931579456354, 0.3018708539396898, 20.491126669620876, -152.3905942716974]
  metrics:
    stroke_amplitude_deg: 31.225381250141755
    mean_lift_N: 0.012918324823623506
    mean_lift_gf: 1.3173025267164125
    mean_drag_N: 0.01175251705563964
    lift_to_drag: 1.0991964327696453
    lift_coefficient: 1.318545181516718
    aero_power_W: 0.042641375948856315
    damping_power_W: 0.002123073729856667
    input_power_W: 0.044767353128542894
    rotation_amplitude_deg: 67.442874991157
    alpha_midstroke_deg: 24.483832008852925
    flip_phase_deg: -30.328167301527476
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.1550855354997313, 0.6730535023594663]
    - [-0.1550855354997313, -0.6730535023594663]
    - [0.0007441602971933288, 0.0022697748361061297]
    - [0.0007441602971933288, -0.0022697748361061297]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.485641046446244e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005806241168436906, crank_torque_rms_N_m: 0.003456378585956947, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08953470628751817, input_power_peak_W: 0.5037082537498304}
  stable: true
  collocation_multipliers:
  - [-0.1550855354997313, 0.6730535023594663]
  - [-0.1550855354997313, -0.6730535023594663]
  - [0.0007441602971933288, 0.0022697748361061297]
  - [0.0007441602971933288, -0.0022697748361061297]
  arclength: 2.6287647295900243
  newton_iterations: 2
- parameter: 13.81999735904805
  piece: 1
  frequency_hz: 13.819997359
  initial_state: [-0.49925806687790847, 0.3022243043022867, 20.420512413839216, -152.00458101491037]
  metrics:
    stroke_amplitude_deg: 31.117626748107593
    mean_lift_N: 0.012876856814635003
    mean_lift_gf: 1.3130739666078632
    mean_drag_N: 0.011742532150672452
    lift_to_drag: 1.0965996643149571
    lift_coefficient: 1.3209719119494552
    aero_power_W: 0.04251658744312527
    damping_power_W: 0.0021173823520544764
    input_power_W: 0.04463687277602676
    rotation_amplitude_deg: 67.43706380810896
    alpha_midstroke_deg: 24.535445638735318
    flip_phase_deg: -30.357555605568255
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.16324246845155088, 0.6656971013964821]
    - [-0.16324246845155088, -0.6656971013964821]
    - [-0.0013221689921868722, 0.002012289196742619]
    - [-0.0013221689921868722, -0.002012289196742619]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.503548896851343e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.0057926286961429594, crank_torque_rms_N_m: 0.0034490982567591056, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08927374546638116, input_power_peak_W: 0.5029948283550353}
  stable: true
  collocation_multipliers:
  - [-0.16324246845155088, 0.6656971013964821]
  - [-0.16324246845155088, -0.6656971013964821]
  - [-0.0013221689921868722, 0.002012289196742619]
  - [-0.0013221689921868722, -0.002012289196742619]
  arclength: 2.6417290525280483
  newton_iterations: 2
- parameter: 13.840554977906221
  piece: 1
  frequency_hz: 13.8405549779
  initial_state: [-0.4965672882020567, 0.3017506609004331, 20.312304408479758, -151.4515050991975]
  metrics:
    stroke_amplitude_deg: 30.945844764177867
    mean_lift_N: 0.012813157178270609
    mean_lift_gf: 1.3065784114117063
    mean_drag_N: 0.011729365246933172
    lift_to_drag: 1.0923998791512448
    lift_coefficient: 1.325125556720491
    aero_power_W: 0.04231655623592794
    damping_power_W: 0.0021081210946679776
    input_power_W: 0.04442757609940145
    rotation_amplitude_deg: 67.42789779538954
    alpha_midstroke_deg: 24.517409471009625
    flip_phase_deg: -30.379122667032462
    flip_duration: 0.22075000000000003
    floquet_multipliers:
    - [-0.17157857262031415, 0.6568240568534651]
    - [-0.17157857262031415, -0.6568240568534651]
    - [-0.0023244017455751687, 0.0010216659338082223]
    - [-0.0023244017455751687, -0.0010216659338082223]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.524706184833144e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005770997267086346, crank_torque_rms_N_m: 0.003437501546681435, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08885515221740617, input_power_peak_W: 0.5018619177055685}
  stable: true
  collocation_multipliers:
  - [-0.17157857262031415, 0.6568240568534651]
  - [-0.17157857262031415, -0.6568240568534651]
  - [-0.0023244017455751687, 0.0010216659338082223]
  - [-0.0023244017455751687, -0.0010216659338082223]
  arclength: 2.662471969228887
  newton_iterations: 2
- parameter: 13.873454384501729
  piece: 1
  frequency_hz: 13.8734543845
  initial_state: [-0.4922893482250285, 0.29989803237346885, 20.144449949871646, -150.63649342020028]
  metrics:
    stroke_amplitude_deg: 30.67376476531877
    mean_lift_N: 0.012714053439696546
    mean_lift_gf: 1.2964726425126365
    mean_drag_N: 0.011710822991439997
    lift_to_drag: 1.0856669466347377
    lift_coefficient: 1.3319662395546936
    aero_power_W: 0.04199636338322521
    damping_power_W: 0.00209320584943041
    input_power_W: 0.04409245762401613
    rotation_amplitude_deg: 67.41274187315932
    alpha_midstroke_deg: 24.478432533313054
    flip_phase_deg: -30.384098934257725
    flip_duration: 0.225
    floquet_multipliers:
    - [-0.17998097899136128, 0.6465773088107881]
    - [-0.17998097899136128, -0.6465773088107881]
    - [-0.0026678199665618376, 4.853395983243291e-05]
    - [-0.0026678199665618376, -4.853395983243291e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.550760642877849e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005736781351445988, crank_torque_rms_N_m: 0.00341915234387345, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08818491521835771, input_power_peak_W: 0.5000722745204456}
  stable: true
  collocation_multipliers:
  - [-0.17998097899136128, 0.6465773088107881]
  - [-0.17998097899136128, -0.6465773088107881]
  - [-0.0026678199665618376, 4.853395983243291e-05]
  - [-0.0026678199665618376, -4.853395983243291e-05]
  arclength: 2.6956606359502286
  newton_iterations: 2
- parameter: 13.926106116854513
  piece: 1
  frequency_hz: 13.9261061169
  initial_state: [-0.4855559771296262, 0.2956446462059384, 19.88284999177229, -149.41778959295704]
  metrics:
    stroke_amplitude_deg: 30.24624487902048
    mean_lift_N: 0.012558982897274645
    mean_lift_gf: 1.280659847886347
    mean_drag_N: 0.011683047804927665
    lift_to_drag: 1.0749748787279232
    lift_coefficient: 1.3429650542899638
    aero_power_W: 0.041485408871722314
    damping_power_W: 0.002069407906147078
    input_power_W: 0.04355768434725813
    rotation_amplitude_deg: 67.38847399452203
    alpha_midstroke_deg: 24.487327643408253
    flip_phase_deg: -30.352396453365834
    flip_duration: 0.23312500000000003
    floquet_multipliers:
    - [-0.18995453832883613, 0.6332121306304633]
    - [-0.18995453832883613, -0.6332121306304633]
    - [-0.002498742385397196, 0.0013907443518441749]
    - [-0.002498742385397196, -0.0013907443518441749]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.583383464277154e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005683085509114962, crank_torque_rms_N_m: 0.00339036445567547, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.0871153687812939, input_power_peak_W: 0.4972717173204898}
  stable: true
  collocation_multipliers:
  - [-0.18995453832883613, 0.6332121306304633]
  - [-0.18995453832883613, -0.6332121306304633]
  - [-0.002498742385397196, 0.0013907443518441749]
  - [-0.002498742385397196, -0.0013907443518441749]
  arclength: 2.7487625027043756
  newton_iterations: 2
- parameter: 14.010376980413039
  piece: 1
  frequency_hz: 14.0103769804
  initial_state: [-0.47508896775413095, 0.2870422098058605, 19.476349972377392, -147.59559344593407]
  metrics:
    stroke_amplitude_deg: 29.581891719601135
    mean_lift_N: 0.01231646883719991
    mean_lift_gf: 1.255930295993016
    mean_drag_N: 0.011639076292661468
    lift_to_drag: 1.058199854310221
    lift_coefficient: 1.3603393320672472
    aero_power_W: 0.04067427282066672
    damping_power_W: 0.0020318853385136223
    input_power_W: 0.04270898670515401
    rotation_amplitude_deg: 67.34980973612704
    alpha_midstroke_deg: 24.483687305504848
    flip_phase_deg: -30.2372632510936
    flip_duration: 0.2575
    floquet_multipliers:
    - [-0.20345441829434036, 0.614018033412527]
    - [-0.20345441829434036, -0.614018033412527]
    - [-0.0014295563180335043, 0.0028131237277761612]
    - [-0.0014295563180335043, -0.0028131237277761612]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.62283559475279e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005599771718956319, crank_torque_rms_N_m: 0.0033457437652119858, negative_torque_fraction: 0.43472222222222223,
    input_power_mean_W: 0.08541797348249841, input_power_peak_W: 0.4929467552978297}
  stable: true
  collocation_multipliers:
  - [-0.20345441829434036, 0.614018033412527]
  - [-0.20345441829434036, -0.614018033412527]
  - [-0.0014295563180335043, 0.0028131237277761612]
  - [-0.0014295563180335043, -0.0028131237277761612]
  arclength: 2.8337254895110107
  newton_iterations: 2
- parameter: 14.145278045591306
  piece: 1
  frequency_hz: 14.1452780456
  initial_state: [-0.4591171908789584, 0.2705717383541337, 18.850254154353944, -144.90353513301585]
  metrics:
    stroke_amplitude_deg: 28.56702998841687
    mean_lift_N: 0.011939940182056621
    mean_lift_gf: 1.2175350585629772
    mean_drag_N: 0.011565777930247703
    lift_to_drag: 1.0323508071887133
    lift_coefficient: 1.3872718176402343
    aero_power_W: 0.039397681197523564
    damping_power_W: 0.00197391958350962
    input_power_W: 0.041374358636002674
    rotation_amplitude_deg: 67.28889794531592
    alpha_midstroke_deg: 24.58790018617975
    flip_phase_deg: -29.935951038805378
    flip_duration: 0.471375
    floquet_multipliers:
    - [-0.22113152108258963, 0.5870332858480455]
    - [-0.22113152108258963, -0.5870332858480455]
    - [0.0016588632993060734, 0.0032077690539086554]
    - [0.0016588632993060734, -0.0032077690539086554]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.665613825588838e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005472745544593414, crank_torque_rms_N_m: 0.0032778769238987478, negative_torque_fraction: 0.4375,
    input_power_mean_W: 0.0827487172590784, input_power_peak_W: 0.4864034122797822}
  stable: true
  collocation_multipliers:
  - [-0.22113152108258963, 0.5870332858480455]
  - [-0.22113152108258963, -0.5870332858480455]
  - [0.0016588632993060734, 0.0032077690539086554]
  - [0.0016588632993060734, -0.0032077690539086554]
  arclength: 2.969666268401627
  newton_iterations: 2
- parameter: 14.361283681833932
  piece: 1
  frequency_hz: 14.3612836818
  initial_state: [-0.435391202545793, 0.2406161533343596, 17.902850359148356, -141.00758997929543]
  metrics:
    stroke_amplitude_deg: 27.055976143228868
    mean_lift_N: 0.011365788547927797
    mean_lift_gf: 1.158987885560084
    mean_drag_N: 0.011437479115208668
    lift_to_drag: 0.9937319608142023
    lift_coefficient: 1.4282334707453224
    aero_power_W: 0.03742563829640325
    damping_power_W: 0.0018878131908143302
    input_power_W: 0.03931608636518254
    rotation_amplitude_deg: 67.19452900022637
    alpha_midstroke_deg: 24.530690349488186
    flip_phase_deg: -29.24425318473856
    flip_duration: 0.46987500000000004
    floquet_multipliers:
    - [-0.24527494480068313, 0.5500292826135543]
    - [-0.24527494480068313, -0.5500292826135543]
    - [0.016127382898387867, 0.0]
    - [0.0012064368541025762, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.70178089568703e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005284264086580984, crank_torque_rms_N_m: 0.0031775943310310955, negative_torque_fraction: 0.44027777777777777,
    input_power_mean_W: 0.078632172804365, input_power_peak_W: 0.47682349113793726}
  stable: true
  collocation_multipliers:
  - [-0.24527494480068313, 0.5500292826135543]
  - [-0.24527494480068313, -0.5500292826135543]
  - [0.016127382898387867, 0.0]
  - [0.0012064368541025762, 0.0]
  arclength: 3.187171514626613
  newton_iterations: 2
- parameter: 14.707283913050674
  piece: 1
  frequency_hz: 14.7072839131
  initial_state: [-0.40154122994036195, 0.190983049340743, 16.50894856464287, -135.49355318232327]
  metrics:
    stroke_amplitude_deg: 24.89360238345857
    mean_lift_N: 0.010521003797147859
    mean_lift_gf: 1.0728438148754018
    mean_drag_N: 0.0112050696679236
    lift_to_drag: 0.9389503241792423
    lift_coefficient: 1.4891186373643797
    aero_power_W: 0.034485207005133654
    damping_power_W: 0.0017696296422172898
    input_power_W: 0.036257272685951795
    rotation_amplitude_deg: 67.0548459855154
    alpha_midstroke_deg: 24.616039124303818
    flip_phase_deg: -27.828623586729275
    flip_duration: 0.46775
    floquet_multipliers:
    - [-0.27774932107667716, 0.5028899193955785]
    - [-0.27774932107667716, -0.5028899193955785]
    - [0.03999667905999295, 0.0]
    - [0.0008331120768563115, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.718758528672523e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.005016841236349355, crank_torque_rms_N_m: 0.003035961004483199, negative_torque_fraction: 0.44305555555555554,
    input_power_mean_W: 0.07251454536824438, input_power_peak_W: 0.46359922586466557}
  stable: true
  collocation_multipliers:
  - [-0.27774932107667716, 0.5028899193955785]
  - [-0.27774932107667716, -0.5028899193955785]
  - [0.03999667905999295, 0.0]
  - [0.0008331120768563115, 0.0]
  arclength: 3.535179908586591
  newton_iterations: 2
- parameter: 15.0
  piece: 1
  frequency_hz: 15.0
  initial_state: [-0.37635111178125974, 0.15215672742589464, 15.437349130807029, -131.33988029916765]
  metrics:
    stroke_amplitude_deg: 23.279464801492924
    mean_lift_N: 0.009877943065671824
    mean_lift_gf: 1.007269869493846
    mean_drag_N: 0.01098963706726353
    lift_to_drag: 0.8988416091643942
    lift_coefficient: 1.5369176161589655
    aero_power_W: 0.032219936007910434
    damping_power_W: 0.0016892073979102756
    input_power_W: 0.03391142473648971
    rotation_amplitude_deg: 66.94752024084254
    alpha_midstroke_deg: 24.57397589938447
    flip_phase_deg: -26.50942977774255
    flip_duration: 0.465625
    floquet_multipliers:
    - [-0.3041856504315389, 0.46846550802934706]
    - [-0.3041856504315389, -0.46846550802934706]
    - [0.054243240120774, 0.0]
    - [0.0008701007301306094, 0.0]
    stable: true
    periodicity_residual: 0.0001729743587240142
  verification: {status: verified, energy_balance_error: 6.727321800041753e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.00481897524070432, crank_torque_rms_N_m: 0.0029318659247074973, negative_torque_fraction: 0.44722222222222224,
    input_power_mean_W: 0.0678228495114257, input_power_peak_W: 0.4541777164208339}
  stable: true
  collocation_multipliers:
  - [-0.30403279312732934, 0.4686349336947447]
  - [-0.30403279312732934, -0.4686349336947447]
  - [0.054241562726946746, 0.0]
  - [0.0008754497556436892, 0.0]
  arclength: 3.8294160648170825
  newton_iterations: 2
- parameter: 11.772983971650072
  piece: 2
  frequency_hz: 11.7729839717
  initial_state: [-0.6987419850759212, -1.0881484466613995, 62.06869567764399, 179.265134582157]
  metrics:
    stroke_amplitude_deg: 64.07355384982503
    mean_lift_N: 0.039415932695113516
    mean_lift_gf: 4.019306561885406
    mean_drag_N: 0.023990770331534638
    lift_to_drag: 1.6429623622090739
    lift_coefficient: 1.3141763508059434
    aero_power_W: 0.15394161083724603
    damping_power_W: 0.0025063140452652997
    input_power_W: 0.15644944195486196
    rotation_amplitude_deg: 68.65415489625897
    alpha_midstroke_deg: 24.876471879545957
    flip_phase_deg: -22.32954130933313
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.2932922798419243, 0.18809794270085195]
    - [0.2932922798419243, -0.18809794270085195]
    - [0.06177437255536811, 0.0]
    - [3.2849638352393906e-08, 0.0]
    stable: true
    periodicity_residual: 0.001114895243491488
  verification: {status: verified, energy_balance_error: 9.696885662723681e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01212204008336043, crank_torque_rms_N_m: 0.00678081681900315, negative_torque_fraction: 0.3125,
    input_power_mean_W: 0.3128988838256258, input_power_peak_W: 0.8966896084610183}
  stable: true
  collocation_multipliers:
  - [0.2931146469367232, 0.18742534335549554]
  - [0.2931146469367232, -0.18742534335549554]
  - [0.06330983030785395, 0.0]
  - [3.529918446470871e-08, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 11.672983971650073
  piece: 2
  frequency_hz: 11.6729839717
  initial_state: [-0.6855512538391343, -0.9578203025783725, 65.94422386007737, 92.60787472150366]
  metrics:
    stroke_amplitude_deg: 66.6189250425388
    mean_lift_N: 0.04200741142183464
    mean_lift_gf: 4.283563849207899
    mean_drag_N: 0.02521486484133627
    lift_to_drag: 1.6659780524767802
    lift_coefficient: 1.3178909380124437
    aero_power_W: 0.16600351129543314
    damping_power_W: 0.002506865502785783
    input_power_W: 0.16851165022597955
    rotation_amplitude_deg: 68.70490452457327
    alpha_midstroke_deg: 24.72273321481304
    flip_phase_deg: -21.496069413973864
    flip_duration: 0.16337500000000002
    floquet_multipliers:
    - [0.30527953436161465, 0.09747047207952925]
    - [0.30527953436161465, -0.09747047207952925]
    - [0.022514040167958025, 0.0]
    - [4.87418655493579e-08, 0.0]
    stable: true
    periodicity_residual: 0.0011755771813113521
  verification: {status: verified, energy_balance_error: 7.556912290159041e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.012744099704591689, crank_torque_rms_N_m: 0.007132203806752108, negative_torque_fraction: 0.2986111111111111,
    input_power_mean_W: 0.33702330045247847, input_power_peak_W: 0.9346971491771461}
  stable: true
  collocation_multipliers:
  - [0.30527953436161465, 0.09747047207952925]
  - [0.30527953436161465, -0.09747047207952925]
  - [0.022514040167958025, 0.0]
  - [4.87418655493579e-08, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 11.572983971650073
  piece: 2
  frequency_hz: 11.5729839717
  initial_state: [-0.6695255616928409, -0.9174654665679508, 70.06839948248022, 44.57986057841945]
  metrics:
    stroke_amplitude_deg: 69.1229409528085
    mean_lift_N: 0.04398480725062756
    mean_lift_gf: 4.485202107817406
    mean_drag_N: 0.02591331024183928
    lift_to_drag: 1.6973828059840186
    lift_coefficient: 1.3040076695660805
    aero_power_W: 0.17750594054153732
    damping_power_W: 0.0025734344711065243
    input_power_W: 0.18008013533137596
    rotation_amplitude_deg: 68.81956834205076
    alpha_midstroke_deg: 24.704428424013642
    flip_phase_deg: -22.232348038243945
    flip_duration: 0.151375
    floquet_multipliers:
    - [0.31205404164453876, 0.12340759395134476]
    - [0.31205404164453876, -0.12340759395134476]
    - [0.004840995214949098, 0.0]
    - [1.2154611733692683e-07, 0.0]
    stable: true
    periodicity_residual: 6.292176969207446e-05
  verification: {status: verified, energy_balance_error: 4.22211328705063e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.01335449630265681, crank_torque_rms_N_m: 0.007481535530778928, negative_torque_fraction: 0.2861111111111111,
    input_power_mean_W: 0.3601602706712476, input_power_peak_W: 0.9710749076234277}
  stable: true
  collocation_multipliers:
  - [0.31205404164453876, 0.12340759395134476]
  - [0.31205404164453876, -0.12340759395134476]
  - [0.004840995214949098, 0.0]
  - [1.2154611733692683e-07, 0.0]
  arclength: 0.1999999999999993
  newton_iterations: 0
- parameter: 11.472983971650073
  piece: 2
  frequency_hz: 11.4729839717
  initial_state: [-0.6404693323132649, -0.9119848701141022, 74.57730560946518, -28.129612041739115]
  metrics:
    stroke_amplitude_deg: 71.54995435831371
    mean_lift_N: 0.04649827814527162
    mean_lift_gf: 4.741504810029074
    mean_drag_N: 0.02709609329987559
    lift_to_drag: 1.7160510052379068
    lift_coefficient: 1.3091154439664823
    aero_power_W: 0.18963091704814025
    damping_power_W: 0.0025605342636212196
    input_power_W: 0.19219379342118437
    rotation_amplitude_deg: 68.86034880585578
    alpha_midstroke_deg: 24.65689703134672
    flip_phase_deg: -21.494266966674136
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.304678645144551, 0.03704746019114545]
    - [0.304678645144551, -0.03704746019114545]
    - [0.04657912275270113, 0.0]
    - [7.168835592957912e-09, 0.0]
    stable: true
    periodicity_residual: 0.0014588668314353232
  verification: {status: verified, energy_balance_error: 1.218618656307398e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.013966405357942545, crank_torque_rms_N_m: 0.007837852383221603, negative_torque_fraction: 0.2708333333333333,
    input_power_mean_W: 0.38438758676635687, input_power_peak_W: 1.0067946474111085}
  stable: true
  collocation_multipliers:
  - [0.304678645144551, 0.03704746019114545]
  - [0.304678645144551, -0.03704746019114545]
  - [0.04657912275270113, 0.0]
  - [7.168835592957912e-09, 0.0]
  arclength: 0.29999999999999893
  newton_iterations: 0
- parameter: 11.372983971650074
  piece: 2
  frequency_hz: 11.3729839717
  initial_state: [-0.6050159811636044, -0.9730808701777035, 79.0795087665267, -84.15241775504659]
  metrics:
    stroke_amplitude_deg: 73.89002050748228
    mean_lift_N: 0.04880833422132055
    mean_lift_gf: 4.977064973392601
    mean_drag_N: 0.028150080296657744
    lift_to_drag: 1.7338612787941339
    lift_coefficient: 1.3112518945565357
    aero_power_W: 0.20111978907489983
    damping_power_W: 0.0025562695512624653
    input_power_W: 0.20367793613945295
    rotation_amplitude_deg: 68.89707233593323
    alpha_midstroke_deg: 24.560009032282043
    flip_phase_deg: -20.92685369543142
    flip_duration: 0.152625
    floquet_multipliers:
    - [0.41579307824826106, 0.0]
    - [0.19754261176566795, 0.0]
    - [0.007776196338559062, 0.0]
    - [2.45063135936612e-08, 0.0]
    stable: true
    periodicity_residual: 0.00010797198735351804
  verification: {status: verified, energy_balance_error: 9.218049466942321e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.014551006514259262, crank_torque_rms_N_m: 0.008183329320904506, negative_torque_fraction: 0.2569444444444444,
    input_power_mean_W: 0.407355872271455, input_power_peak_W: 1.0397940563066308}
  stable: true
  collocation_multipliers:
  - [0.41579307824826106, 0.0]
  - [0.19754261176566795, 0.0]
  - [0.007776196338559062, 0.0]
  - [2.45063135936612e-08, 0.0]
  arclength: 0.3999999999999986
  newton_iterations: 0
- parameter: 11.272983971650074
  piece: 2
  frequency_hz: 11.2729839717
  initial_state: [-0.5651303898854332, -1.0575356159628926, 83.22348192329629, -116.76153777666273]
  metrics:
    stroke_amplitude_deg: 76.11816767778477
    mean_lift_N: 0.05058499556868509
    mean_lift_gf: 5.158234011480484
    mean_drag_N: 0.028796050705031138
    lift_to_drag: 1.756664345637059
    lift_coefficient: 1.3034064256398814
    aero_power_W: 0.21163099364384724
    damping_power_W: 0.0025920171844910547
    input_power_W: 0.21422738099591826
    rotation_amplitude_deg: 68.97951925913753
    alpha_midstroke_deg: 24.538689257313088
    flip_phase_deg: -21.366893160174374
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [0.39364344432216325, 0.0]
    - [0.2182657120328543, 0.0]
    - [0.01020359009122977, 0.0]
    - [1.0698085855417657e-08, 0.0]
    stable: true
    periodicity_residual: 7.740641460757176e-05
  verification: {status: verified, energy_balance_error: 2.0399668612134105e-05, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015100163360134243, crank_torque_rms_N_m: 0.00851178745805026, negative_torque_fraction: 0.24166666666666667,
    input_power_mean_W: 0.4284547618746826, input_power_peak_W: 1.0695483044504528}
  stable: true
  collocation_multipliers:
  - [0.39364344432216325, 0.0]
  - [0.2182657120328543, 0.0]
  - [0.01020359009122977, 0.0]
  - [1.0698085855417657e-08, 0.0]
  arclength: 0.4999999999999982
  newton_iterations: 0
- parameter: 11.172983971650075
  piece: 2
  frequency_hz: 11.1729839717
  initial_state: [-0.5138919848162312, -1.1731862311250323, 85.60594441947724, 9.872182064249246]
  metrics:
    stroke_amplitude_deg: 78.15081429298785
    mean_lift_N: 0.0525703885883139
    mean_lift_gf: 5.360687756605355
    mean_drag_N: 0.029724057364090395
    lift_to_drag: 1.7686141546686738
    lift_coefficient: 1.308122428280365
    aero_power_W: 0.22135467019183858
    damping_power_W: 0.002566247469425062
    input_power_W: 0.22392023305896214
    rotation_amplitude_deg: 68.99491991064015
    alpha_midstroke_deg: 24.44799655317928
    flip_phase_deg: -20.718576755979175
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.4142741999162841, 0.0]
    - [0.18174670749084462, 0.0]
    - [0.02409767707603827, 0.0]
    - [2.72823290992166e-09, 0.0]
    stable: true
    periodicity_residual: 0.006161802493394269
  verification: {status: verified, energy_balance_error: -3.0573490039235005e-06, intervals: 600}
  startup: null
  drive: {crank_torque_peak_N_m: 0.015586584549492855, crank_torque_rms_N_m: 0.00881026464263847, negative_torque_fraction: 0.2263888888888889,
    input_power_mean_W: 0.4478404660755084, input_power_peak_W: 1.0942082976617187}
  stable: true
  collocation_multipliers:
  - [0.4142741999162841, 0.0]
  - [0.18174670749084462, 0.0]
  - [0.02409767707603827, 0.0]
  - [2.72823290992166e-09, 0.0]
  arclength: 0.5999999999999979
  newton_iterations: 0
