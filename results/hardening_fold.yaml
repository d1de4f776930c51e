format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: 'branch traced from 12 to 24: 85 points (85 verified), 2 folds', code: complete}
problem:
  format: thorax-ocp/1
  name: hardening_fold
  description: 'A frequency response that folds: the decoupled flapping model (eq. 4) of the case B wing
    with a ten times stiffer cubic flap spring (K2 = 0.01 N m/rad^3), swept from 12 to 24 Hz through both
    folds of its hysteresis band.

    '
  model:
    type: decoupled
    air_density: 1.2
    wing:
      span: 0.13
      chord: 0.02
      elements: 10
      inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
      pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
    flap_spring: {K1: 0.008, K2: 0.01}
    rotation_spring: null
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
    excitation: {amplitude_deg: 30.0, frequency_hz: 12.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 100, degree: 3, scheme: radau}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 12.0, stop: 24.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.2, scale: null, max_points: 2000, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: all, samples: 0}
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 100, degree: 3, scheme: radau}
  start_orbit:
    method: ipopt
    status: Solve_Succeeded
    iterations: 3
    solve_time_s: 0.028634989001147915
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.3792752829976962
  continuation: {corrector: Newton (condensed collocation), time_s: 0.47950076699635247, jacobian_evaluations: 224,
    rejected_steps: 1, folds_stepped_over: 0, points: 85, continuation_time_s: 0.47955279699817766, start_time_s: 0.4504841550005949,
    start: harmonic balance, verification_time_s: 5.935085648998211, total_time_s: 6.865122600996983}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.529305830001249
  wall_time_s: 7.401851902999624
  date: '2026-12-16T13:22:50Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 85
  special_points:
  - kind: fold
    parameter: 19.850609463139413
    frequency_hz: 19.8506094631
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173244569326
    mean_lift_gf: 16.53286777342955
    aero_power_W: 0.9712803249244084
    collocation_multipliers:
    - [1.0000000000000002, 0.0]
    - [0.07994308152922847, 0.0]
    floquet_multipliers:
    - [0.07994567660108742, 0.0]
    - [1.0000217102813336, 0.0]
    periodicity_residual: 5.316907154906896e-07
  - kind: fold
    parameter: 18.552229383294307
    frequency_hz: 18.5522293833
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.22448172259469
    mean_lift_gf: 2.606252319282617
    aero_power_W: 0.061224638078638934
    collocation_multipliers:
    - [1.0000000000004492, 0.0]
    - [0.34375296959677026, 0.0]
    floquet_multipliers:
    - [0.3437556472163469, 0.0]
    - [1.0000169116424074, 0.0]
    periodicity_residual: 1.5016489342563377e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25294480997702, parameter: 16.390356700671607, frequency_hz: 16.39035670065062,
      stable: true}
    mean_lift: {value_gf: 22.56352979700281, parameter: 18.651589543428024, frequency_hz: 18.651589543459018,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139413, sweep: increasing, from_stroke_amplitude_deg: 76.24173244569326,
    to_stroke_amplitude_deg: 16.428793225947828}
  - {direction: up, parameter: 18.552229383294307, sweep: decreasing, from_stroke_amplitude_deg: 32.22448172259469,
    to_stroke_amplitude_deg: 95.22068828521758}
  hysteresis_band: [18.552229383294307, 19.850609463139413]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128382, -1.134464007689319, 74.13498930682452, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409615
    mean_lift_N: 0.08172624919103938
    mean_lift_gf: 8.333758132597715
    mean_drag_N: 0.038109575699819084
    lift_to_drag: 2.1445069300896824
    lift_coefficient: 1.352091076799121
    aero_power_W: 0.34994512540876976
    damping_power_W: 0.0
    input_power_W: 0.3499451284297928
    rotation_amplitude_deg: 64.99999984172746
    alpha_midstroke_deg: 25.000000158272552
    flip_phase_deg: -0.016131280608386207
    flip_duration: .nan
    floquet_multipliers:
    - [-0.10161957331030261, 0.2040712598553711]
    - [-0.10161957331030261, -0.2040712598553711]
    stable: true
    periodicity_residual: 1.7254759977992834e-08
  verification: {status: verified, energy_balance_error: 8.632847830723394e-09}
  stable: true
  collocation_multipliers:
  - [-0.10161457927079443, 0.20406672274852558]
  - [-0.10161457927079443, -0.20406672274852558]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957437, -1.134464007817954, 74.92831473669308, 0.0]
  metrics:
    stroke_amplitude_deg: 89.44765391804114
    mean_lift_N: 0.08276880599923041
    mean_lift_gf: 8.440069340624007
    mean_drag_N: 0.038595727923540206
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.3519591114803111
    aero_power_W: 0.3566394752210764
    damping_power_W: 0.0
    input_power_W: 0.3566394783244936
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261947
    flip_phase_deg: -0.03306879497229393
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922269180495437, 0.20437173438110973]
    - [-0.09922269180495437, -0.20437173438110973]
    stable: true
    periodicity_residual: 9.946372578194333e-09
  verification: {status: verified, energy_balance_error: 8.701833023304138e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427544350315, 0.20437328878105832]
  - [-0.09922427544350315, -0.20437328878105832]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.111917273110983
  frequency_hz: 12.1119172731
  initial_state: [1.1237966977243958, -1.1344640079792554, 75.96005751063963, 0.0]
  metrics:
    stroke_amplitude_deg: 89.71616915946497
    mean_lift_N: 0.08413262115926105
    mean_lift_gf: 8.57913978364284
    mean_drag_N: 0.03923168537697164
    lift_to_drag: 2.144506929815601
    lift_coefficient: 1.3517916417296798
    aero_power_W: 0.3654603566906745
    damping_power_W: 0.0
    input_power_W: 0.36546035990360376
    rotation_amplitude_deg: 64.99999984629378
    alpha_midstroke_deg: 25.000000153706218
    flip_phase_deg: -0.036116694160495164
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09611989056909276, 0.20473568958628174]
    - [-0.09611989056909276, -0.20473568958628174]
    stable: true
    periodicity_residual: 2.1804135392984275e-07
  verification: {status: verified, energy_balance_error: 8.791457592904524e-09}
  stable: true
  collocation_multipliers:
  - [-0.096129915958925, 0.20474409919614156]
  - [-0.096129915958925, -0.20474409919614156]
  arclength: 0.115
  newton_iterations: 2
- parameter: 12.194129090664337
  frequency_hz: 12.1941290907
  initial_state: [1.1178889405503925, -1.134464008179446, 77.30185147545923, 0.0]
  metrics:
    stroke_amplitude_deg: 90.05975139039289
    mean_lift_N: 0.08591962591781889
    mean_lift_gf: 8.761363556139854
    mean_drag_N: 0.04006497938104521
    lift_to_drag: 2.144506929622122
    lift_coefficient: 1.3515803980321417
    aero_power_W: 0.3771266488745417
    damping_power_W: 0.0
    input_power_W: 0.37712665222203656
    rotation_amplitude_deg: 64.9999998495206
    alpha_midstroke_deg: 25.00000015047939
    flip_phase_deg: 0.0028053172950965044
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09210844955294718, 0.2051648285172928]
    - [-0.09210844955294718, -0.2051648285172928]
    stable: true
    periodicity_residual: 3.7674326803152665e-08
  verification: {status: verified, energy_balance_error: 8.876314673484559e-09}
  stable: true
  collocation_multipliers:
  - [-0.09209341476708931, 0.2051503750571234]
  - [-0.09209341476708931, -0.2051503750571234]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 12.300974594032175
  frequency_hz: 12.300974594
  initial_state: [1.1098462019784536, -1.1344640084246953, 79.0468212986876, 0.0]
  metrics:
    stroke_amplitude_deg: 90.49729787421998
    mean_lift_N: 0.0882660290119625
    mean_lift_gf: 9.000630083867835
    mean_drag_N: 0.041159125112963026
    lift_to_drag: 2.1445069293798764
    lift_coefficient: 1.351312807062437
    aero_power_W: 0.39262962460695827
    damping_power_W: 0.0
    input_power_W: 0.3926296281116065
    rotation_amplitude_deg: 64.99999985356055
    alpha_midstroke_deg: 25.00000014643945
    flip_phase_deg: 0.036692536695660444
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.0869291075608887, 0.20564991293305018]
    - [-0.0869291075608887, -0.20564991293305018]
    stable: true
    periodicity_residual: 4.6080174040812934e-07
  verification: {status: verified, energy_balance_error: 8.926092142205024e-09}
  stable: true
  collocation_multipliers:
  - [-0.08693078936280241, 0.20565341052176703]
  - [-0.08693078936280241, -0.20565341052176703]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 12.439821777284429
  frequency_hz: 12.4398217773
  initial_state: [1.098784392000045, -1.1344640087202928, 81.31586483860657, 0.0]
  metrics:
    stroke_amplitude_deg: 91.05065387295997
    mean_lift_N: 0.09135480224347496
    mean_lift_gf: 9.315597298106383
    mean_drag_N: 0.04259944372512139
    lift_to_drag: 2.1445069290799674
    lift_coefficient: 1.3509817997103355
    aero_power_W: 0.41335303123416683
    damping_power_W: 0.0
    input_power_W: 0.413353034950806
    rotation_amplitude_deg: 64.99999985856452
    alpha_midstroke_deg: 25.00000014143547
    flip_phase_deg: 0.036412555408504514
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0802530310358935, 0.20616090352996205]
    - [-0.0802530310358935, -0.20616090352996205]
    stable: true
    periodicity_residual: 2.3037895474207944e-07
  verification: {status: verified, energy_balance_error: 8.991440364144426e-09}
  stable: true
  collocation_multipliers:
  - [-0.08024875566014772, 0.20615536283228297]
  - [-0.08024875566014772, -0.20615536283228297]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 12.62023361143109
  frequency_hz: 12.6202336114
  initial_state: [1.0833898917762461, -1.1344640090694162, 84.26532620381751, 0.0]
  metrics:
    stroke_amplitude_deg: 91.74389713661378
    mean_lift_N: 0.09543227423495493
    mean_lift_gf: 9.731383727873935
    mean_drag_N: 0.0445008001406618
    lift_to_drag: 2.144506928713747
    lift_coefficient: 1.3505749420662003
    aero_power_W: 0.4412492684976252
    damping_power_W: 0.0
    input_power_W: 0.44124927256614904
    rotation_amplitude_deg: 64.9999998646768
    alpha_midstroke_deg: 25.00000013532321
    flip_phase_deg: -0.020347539843545155
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07166253080656193, 0.20662974392507788]
    - [-0.07166253080656193, -0.20662974392507788]
    stable: true
    periodicity_residual: 2.4832168821875925e-07
  verification: {status: verified, energy_balance_error: 9.220465854803049e-09}
  stable: true
  collocation_multipliers:
  - [-0.07167134314340284, 0.2066375322320937]
  - [-0.07167134314340284, -0.2066375322320937]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 12.814475344453054
  frequency_hz: 12.8144753445
  initial_state: [1.0655398195761592, -1.1344640094065221, 87.44098401175638, 0.0]
  metrics:
    stroke_amplitude_deg: 92.45775194211896
    mean_lift_N: 0.09989931995174733
    mean_lift_gf: 10.186895622026618
    mean_drag_N: 0.04658381776772989
    lift_to_drag: 2.144506928346925
    lift_coefficient: 1.3501648086890528
    aero_power_W: 0.4725011799832033
    damping_power_W: 0.0
    input_power_W: 0.4725011843923127
    rotation_amplitude_deg: 64.99999987080263
    alpha_midstroke_deg: 25.000000129197385
    flip_phase_deg: 0.02862173546272777
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06250884790869378, 0.20689586770862273]
    - [-0.06250884790869378, -0.20689586770862273]
    stable: true
    periodicity_residual: 4.596998224142511e-07
  verification: {status: verified, energy_balance_error: 9.331425098073274e-09}
  stable: true
  collocation_multipliers:
  - [-0.06251529011086418, 0.20690448358648783]
  - [-0.06251529011086418, -0.20690448358648783]
  arclength: 0.8378015000000001
  newton_iterations: 2
- parameter: 13.008587355378918
  frequency_hz: 13.0085873554
  initial_state: [1.0463966667671216, -1.1344640097085228, 90.6134456428947, 0.0]
  metrics:
    stroke_amplitude_deg: 93.13746479192334
    mean_lift_N: 0.1044385128959818
    mean_lift_gf: 10.649764485933709
    mean_drag_N: 0.04870047819946955
    lift_to_drag: 2.144506928006291
    lift_coefficient: 1.3497836108075238
    aero_power_W: 0.5049812843367955
    damping_power_W: 0.0
    input_power_W: 0.5049812891104366
    rotation_amplitude_deg: 64.99999987649223
    alpha_midstroke_deg: 25.00000012350778
    flip_phase_deg: -0.002364262708457068
    flip_duration: .nan
    floquet_multipliers:
    - [-0.05344645884310548, 0.20692098318063312]
    - [-0.05344645884310548, -0.20692098318063312]
    stable: true
    periodicity_residual: 1.9295204467091336e-08
  verification: {status: verified, energy_balance_error: 9.453105000079031e-09}
  stable: true
  collocation_multipliers:
  - [-0.053442945585533815, 0.2069157386188101]
  - [-0.053442945585533815, -0.2069157386188101]
  arclength: 1.0378015
  newton_iterations: 2
- parameter: 13.202564374484849
  frequency_hz: 13.2025643745
  initial_state: [1.0259768415398332, -1.134464009980041, 93.78152121452769, 0.0]
  metrics:
    stroke_amplitude_deg: 93.78304422120215
    mean_lift_N: 0.10904399604102842
    mean_lift_gf: 11.11939306909377
    mean_drag_N: 0.050848050259508476
    lift_to_drag: 2.1445069276896693
    lift_coefficient: 1.3494260511818499
    aero_power_W: 0.5386645366674269
    damping_power_W: 0.0
    input_power_W: 0.5386645418727571
    rotation_amplitude_deg: 64.99999988178139
    alpha_midstroke_deg: 25.00000011821861
    flip_phase_deg: -0.024039800915527147
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04446233462845038, 0.20671061482361447]
    - [-0.04446233462845038, -0.20671061482361447]
    stable: true
    periodicity_residual: 4.758322489018948e-08
  verification: {status: verified, energy_balance_error: 9.663398782156791e-09}
  stable: true
  collocation_multipliers:
  - [-0.044449235865259305, 0.20669291607823517]
  - [-0.044449235865259305, -0.20669291607823517]
  arclength: 1.2378015
  newton_iterations: 2
- parameter: 13.396400019316218
  frequency_hz: 13.3964000193
  initial_state: [1.0042957081622186, -1.134464010225001, 96.94446997090651, 0.0]
  metrics:
    stroke_amplitude_deg: 94.39438164541437
    mean_lift_N: 0.11370979501653898
    mean_lift_gf: 11.595172155276163
    mean_drag_N: 0.0530237480532008
    lift_to_drag: 2.144506927395051
    lift_coefficient: 1.3490931641134447
    aero_power_W: 0.5735217693173649
    damping_power_W: 0.0
    input_power_W: 0.5735217748776655
    rotation_amplitude_deg: 64.99999988670295
    alpha_midstroke_deg: 25.000000113297055
    flip_phase_deg: -0.03525069435931611
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03554363021208566, 0.20626797666056423]
    - [-0.03554363021208566, -0.20626797666056423]
    stable: true
    periodicity_residual: 2.9476553743928547e-07
  verification: {status: verified, energy_balance_error: 9.695012304508152e-09}
  stable: true
  collocation_multipliers:
  - [-0.03554786073443246, 0.20627164360063038]
  - [-0.03554786073443246, -0.20627164360063038]
  arclength: 1.4378015
  newton_iterations: 2
- parameter: 13.590088118131469
  frequency_hz: 13.5900881181
  initial_state: [0.9813664127218549, -1.1344640104467285, 100.10170387542746, 0.0]
  metrics:
    stroke_amplitude_deg: 94.97140582161097
    mean_lift_N: 0.11842934069701402
    mean_lift_gf: 12.076431880103197
    mean_drag_N: 0.0552245083470686
    lift_to_drag: 2.144506927118717
    lift_coefficient: 1.3487815103429517
    aero_power_W: 0.6095151067975896
    damping_power_W: 0.0
    input_power_W: 0.6095151128320706
    rotation_amplitude_deg: 64.99999989128607
    alpha_midstroke_deg: 25.000000108713937
    flip_phase_deg: -0.03633519081362176
    flip_duration: .nan
    floquet_multipliers:
    - [-0.026675574496627222, 0.2055926174591632]
    - [-0.026675574496627222, -0.2055926174591632]
    stable: true
    periodicity_residual: 1.884879154553495e-07
  verification: {status: verified, energy_balance_error: 9.9004616931418e-09}
  stable: true
  collocation_multipliers:
  - [-0.02668844222481801, 0.20560956124613272]
  - [-0.02668844222481801, -0.20560956124613272]
  arclength: 1.6378015
  newton_iterations: 2
- parameter: 13.783621769870326
  frequency_hz: 13.7836217699
  initial_state: [0.9571996907400904, -1.1344640106480623, 103.25290329156927, 0.0]
  metrics:
    stroke_amplitude_deg: 95.51392299145185
    mean_lift_N: 0.12319563697675659
    mean_lift_gf: 12.562458839334186
    mean_drag_N: 0.05744706880329832
    lift_to_drag: 2.1445069268648798
    lift_coefficient: 1.3484903345517711
    aero_power_W: 0.646599677471213
    damping_power_W: 0.0
    input_power_W: 0.6465996839300705
    rotation_amplitude_deg: 64.9999998955571
    alpha_midstroke_deg: 25.0000001044429
    flip_phase_deg: -0.027810837804885392
    flip_duration: .nan
    floquet_multipliers:
    - [-0.01784590386765555, 0.2046843513728905]
    - [-0.01784590386765555, -0.2046843513728905]
    stable: true
    periodicity_residual: 5.469825282092005e-07
  verification: {status: verified, energy_balance_error: 9.988958561840505e-09}
  stable: true
  collocation_multipliers:
  - [-0.017848240232471703, 0.2046896120471471]
  - [-0.017848240232471703, -0.2046896120471471]
  arclength: 1.8378014999999999
  newton_iterations: 2
- parameter: 13.976993000029557
  frequency_hz: 13.976993
  initial_state: [0.9318047031531446, -1.134464010831439, 106.39808164182261, 0.0]
  metrics:
    stroke_amplitude_deg: 96.02182220720591
    mean_lift_N: 0.12800151745742125
    mean_lift_gf: 13.052522263710976
    mean_drag_N: 0.059688087675609895
    lift_to_drag: 2.1445069266262653
    lift_coefficient: 1.3482185784601057
    aero_power_W: 0.6847252511766856
    damping_power_W: 0.0
    input_power_W: 0.6847252580734866
    rotation_amplitude_deg: 64.99999989954019
    alpha_midstroke_deg: 25.000000100459815
    flip_phase_deg: -0.006759249530756762
    flip_duration: .nan
    floquet_multipliers:
    - [-0.009040804237303173, 0.20353837720594878]
    - [-0.009040804237303173, -0.20353837720594878]
    stable: true
    periodicity_residual: 3.315967575970238e-08
  verification: {status: verified, energy_balance_error: 1.0072362510152516e-08}
  stable: true
  collocation_multipliers:
  - [-0.009038018313708877, 0.20353254093558326]
  - [-0.009038018313708877, -0.20353254093558326]
  arclength: 2.0378015
  newton_iterations: 2
- parameter: 14.17019435477393
  frequency_hz: 14.1701943548
  initial_state: [0.9051871718504911, -1.134464010998936, 109.53713940025392, 0.0]
  metrics:
    stroke_amplitude_deg: 96.49483988550386
    mean_lift_N: 0.13283879360714942
    mean_lift_gf: 13.545787155363904
    mean_drag_N: 0.06194374658883859
    lift_to_drag: 2.1445069264035306
    lift_coefficient: 1.3479621586533597
    aero_power_W: 0.7238285386500801
    damping_power_W: 0.0
    input_power_W: 0.7238285460716616
    rotation_amplitude_deg: 64.99999990325648
    alpha_midstroke_deg: 25.000000096743513
    flip_phase_deg: 0.026509295162457255
    flip_duration: .nan
    floquet_multipliers:
    - [-0.00024605067138096237, 0.20214864250714368]
    - [-0.00024605067138096237, -0.20214864250714368]
    stable: true
    periodicity_residual: 1.156746040773108e-07
  verification: {status: verified, energy_balance_error: 1.0253231239326603e-08}
  stable: true
  collocation_multipliers:
  - [-0.00023510198728516826, 0.20212839032839924]
  - [-0.00023510198728516826, -0.20212839032839924]
  arclength: 2.2378015
  newton_iterations: 2
- parameter: 14.363216680770677
  frequency_hz: 14.3632166808
  initial_state: [0.8773507326077173, -1.134464011152353, 112.67030422578301, 0.0]
  metrics:
    stroke_amplitude_deg: 96.93261320274168
    mean_lift_N: 0.1376991353773157
    mean_lift_gf: 14.041404085729143
    mean_drag_N: 0.06421016117751777
    lift_to_drag: 2.1445069261954917
    lift_coefficient: 1.3477226213020106
    aero_power_W: 0.7638410179449804
    damping_power_W: 0.0
    input_power_W: 0.763841025774411
    rotation_amplitude_deg: 64.9999999067255
    alpha_midstroke_deg: 25.000000093274497
    flip_phase_deg: -0.0168651173519027
    flip_duration: .nan
    floquet_multipliers:
    - [0.008552681141247468, 0.20050546433612854]
    - [0.008552681141247468, -0.20050546433612854]
    stable: true
    periodicity_residual: 3.534599190624252e-07
  verification: {status: verified, energy_balance_error: 1.0250078740427026e-08}
  stable: true
  collocation_multipliers:
  - [0.008551556317070066, 0.20050432146208233]
  - [0.008551556317070066, -0.20050432146208233]
  arclength: 2.4378015000000004
  newton_iterations: 2
- parameter: 14.556050850273026
  frequency_hz: 14.5560508503
  initial_state: [0.8482964361651062, -1.1344640112932376, 115.79770094903368, 0.0]
  metrics:
    stroke_amplitude_deg: 97.33482015971478
    mean_lift_N: 0.14257338630648264
    mean_lift_gf: 14.538439355588569
    mean_drag_N: 0.06648306171355757
    lift_to_drag: 2.1445069260010983
    lift_coefficient: 1.3474958806149764
    aero_power_W: 0.8046818536093467
    damping_power_W: 0.0
    input_power_W: 0.8046818620126082
    rotation_amplitude_deg: 64.99999990996467
    alpha_midstroke_deg: 25.00000009003533
    flip_phase_deg: 0.0316480670745274
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.017369774515089177, 0.19859680512537786]
    - [0.017369774515089177, -0.19859680512537786]
    stable: true
    periodicity_residual: 3.571519678884576e-07
  verification: {status: verified, energy_balance_error: 1.0442961146191182e-08}
  stable: true
  collocation_multipliers:
  - [0.017365716028019746, 0.19860191107779487]
  - [0.017365716028019746, -0.19860191107779487]
  arclength: 2.6378015000000006
  newton_iterations: 2
- parameter: 14.74868645003481
  frequency_hz: 14.74868645
  initial_state: [0.8180221044883619, -1.1344640114229314, 118.91950768623063, 0.0]
  metrics:
    stroke_amplitude_deg: 97.70090654314437
    mean_lift_N: 0.14745179161205654
    mean_lift_gf: 15.035898253945694
    mean_drag_N: 0.06875789946713133
    lift_to_drag: 2.1445069258193907
    lift_coefficient: 1.3472827596320955
    aero_power_W: 0.8462605549863033
    damping_power_W: 0.0
    input_power_W: 0.8462605638414202
    rotation_amplitude_deg: 64.99999991298978
    alpha_midstroke_deg: 25.00000008701023
    flip_phase_deg: 0.027954281909354322
    flip_duration: .nan
    floquet_multipliers:
    - [0.02622078121793177, 0.19640693153324643]
    - [0.02622078121793177, -0.19640693153324643]
    stable: true
    periodicity_residual: 3.601490697502817e-07
  verification: {status: verified, energy_balance_error: 1.0463818534590268e-08}
  stable: true
  collocation_multipliers:
  - [0.026208344524903022, 0.19643619907162924]
  - [0.026208344524903022, -0.19643619907162924]
  arclength: 2.8378015000000008
  newton_iterations: 2
- parameter: 14.941111558139461
  frequency_hz: 14.9411115581
  initial_state: [0.7865231403764603, -1.1344640115426041, 122.03600327881287, 0.0]
  metrics:
    stroke_amplitude_deg: 98.03046191865926
    mean_lift_N: 0.1523242656116875
    mean_lift_gf: 15.532752327419404
    mean_drag_N: 0.0710299714073196
    lift_to_drag: 2.1445069256495652
    lift_coefficient: 1.3470811196146635
    aero_power_W: 0.8884785891126933
    damping_power_W: 0.0
    input_power_W: 0.8884785985027553
    rotation_amplitude_deg: 64.99999991581528
    alpha_midstroke_deg: 25.000000084184723
    flip_phase_deg: 0.02856682465826568
    flip_duration: .nan
    floquet_multipliers:
    - [0.03512125726262535, 0.19391571419298478]
    - [0.03512125726262535, -0.19391571419298478]
    stable: true
    periodicity_residual: 1.6530546323607364e-08
  verification: {status: verified, energy_balance_error: 1.0568698083518241e-08}
  stable: true
  collocation_multipliers:
  - [0.0351199670300162, 0.19391724258449172]
  - [0.0351199670300162, -0.19391724258449172]
  arclength: 3.037801500000001
  newton_iterations: 2
- parameter: 15.133314062304546
  frequency_hz: 15.1333140623
  initial_state: [0.7537912921449028, -1.1344640116532623, 125.14706417824696, 0.0]
  metrics:
    stroke_amplitude_deg: 98.3227621633353
    mean_lift_N: 0.15717941999908602
    mean_lift_gf: 16.027840291953524
    mean_drag_N: 0.0732939670796883
    lift_to_drag: 2.1445069254907967
    lift_coefficient: 1.3468896685142588
    aero_power_W: 0.931220283711185
    damping_power_W: 0.0
    input_power_W: 0.9312202936517083
    rotation_amplitude_deg: 64.99999991845371
    alpha_midstroke_deg: 25.0000000815463
    flip_phase_deg: -0.024929459320628868
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.044088198599637064, 0.19109857135994604]
    - [0.044088198599637064, -0.19109857135994604]
    stable: true
    periodicity_residual: 5.920342258396289e-07
  verification: {status: verified, energy_balance_error: 1.0674727946932604e-08}
  stable: true
  collocation_multipliers:
  - [0.04409402402102064, 0.19108456335733026]
  - [0.04409402402102064, -0.19108456335733026]
  arclength: 3.237801500000001
  newton_iterations: 2
- parameter: 15.325279180991503
  frequency_hz: 15.325279181
  initial_state: [0.719815045653251, -1.1344640117557934, 128.25269292161863, 0.0]
  metrics:
    stroke_amplitude_deg: 98.57711797902597
    mean_lift_N: 0.16200565354541124
    mean_lift_gf: 16.519979151434104
    mean_drag_N: 0.07554447674238435
    lift_to_drag: 2.144506925342402
    lift_coefficient: 1.3467088627363997
    aero_power_W: 0.9743630892426912
    damping_power_W: 0.0
    input_power_W: 0.9743630996486173
    rotation_amplitude_deg: 64.99999992091689
    alpha_midstroke_deg: 25.0000000790831
    flip_phase_deg: -0.008907747354045483
    flip_duration: .nan
    floquet_multipliers:
    - [0.05313856470351156, 0.18792521325657197]
    - [0.05313856470351156, -0.18792521325657197]
    stable: true
    periodicity_residual: 1.4720086367738035e-07
  verification: {status: verified, energy_balance_error: 1.0679721065519571e-08}
  stable: true
  collocation_multipliers:
  - [0.053141027434471994, 0.1879142614997744]
  - [0.053141027434471994, -0.1879142614997744]
  arclength: 3.4378015000000013
  newton_iterations: 2
- parameter: 15.516991940335757
  frequency_hz: 15.5169919403
  initial_state: [0.6845797857503506, -1.1344640118509597, 131.35228098316975, 0.0]
  metrics:
    stroke_amplitude_deg: 98.79271269410104
    mean_lift_N: 0.16678990535642596
    mean_lift_gf: 17.007837065300176
    mean_drag_N: 0.07777541000040238
    lift_to_drag: 2.1445069252037765
    lift_coefficient: 1.3465343695074798
    aero_power_W: 1.017764594744246
    damping_power_W: 0.0
    input_power_W: 1.0177646057781509
    rotation_amplitude_deg: 64.99999992321497
    alpha_midstroke_deg: 25.000000076785025
    flip_phase_deg: -0.012920397974251254
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.06229155570454012, 0.1843580439260969]
    - [0.06229155570454012, -0.1843580439260969]
    stable: true
    periodicity_residual: 4.530508149652292e-08
  verification: {status: verified, energy_balance_error: 1.0841313244955996e-08}
  stable: true
  collocation_multipliers:
  - [0.06229736015724677, 0.1843352793063423]
  - [0.06229736015724677, -0.1843352793063423]
  arclength: 3.6378015000000015
  newton_iterations: 2
- parameter: 15.708434175817452
  frequency_hz: 15.7084341758
  initial_state: [0.6480664307725789, -1.1344640119394338, 134.44511691950095, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96850015363209
    mean_lift_N: 0.17151856471120322
    mean_lift_gf: 17.490026126271786
    mean_drag_N: 0.0799804200703413
    lift_to_drag: 2.1445069250743596
    lift_coefficient: 1.3463684763038075
    aero_power_W: 1.0612723172342247
    damping_power_W: 0.0
    input_power_W: 1.0612723286900025
    rotation_amplitude_deg: 64.99999992535729
    alpha_midstroke_deg: 25.000000074642717
    flip_phase_deg: 0.029973205678423962
    flip_duration: .nan
    floquet_multipliers:
    - [0.07156704021628037, 0.1803505638675824]
    - [0.07156704021628037, -0.1803505638675824]
    stable: true
    periodicity_residual: 4.307972347390813e-07
  verification: {status: verified, energy_balance_error: 1.0794381020000959e-08}
  stable: true
  collocation_multipliers:
  - [0.07156593567619368, 0.18034739183672924]
  - [0.07156593567619368, -0.18034739183672924]
  arclength: 3.8378015000000016
  newton_iterations: 2
- parameter: 15.89958648619508
  frequency_hz: 15.8995864862
  initial_state: [0.610252813215261, -1.1344640120217968, 137.52981792263256, 0.0]
  metrics:
    stroke_amplitude_deg: 99.10340816390926
    mean_lift_N: 0.17617668660898786
    mean_lift_gf: 17.965022368391637
    mean_drag_N: 0.08215253798389777
    lift_to_drag: 2.1445069249536663
    lift_coefficient: 1.346208008958471
    aero_power_W: 1.104714329861974
    damping_power_W: 0.0
    input_power_W: 1.1047143419732481
    rotation_amplitude_deg: 64.9999999273519
    alpha_midstroke_deg: 25.000000072648103
    flip_phase_deg: 0.036556598934595765
    flip_duration: .nan
    floquet_multipliers:
    - [0.08098626738990106, 0.17584501689529256]
    - [0.08098626738990106, -0.17584501689529256]
    stable: true
    periodicity_residual: 4.172947124845959e-07
  verification: {status: verified, energy_balance_error: 1.0963263303088194e-08}
  stable: true
  collocation_multipliers:
  - [0.08098613640247616, 0.17583723391189368]
  - [0.08098613640247616, -0.17583723391189368]
  arclength: 4.037801500000001
  newton_iterations: 2
- parameter: 16.09042615028643
  frequency_hz: 16.0904261503
  initial_state: [0.5711115369546964, -1.1344640120985563, 140.60446905922097, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19607657313226
    mean_lift_N: 0.18074816873415944
    mean_lift_gf: 18.431183812429264
    mean_drag_N: 0.08428425510798407
    lift_to_drag: 2.1445069248412634
    lift_coefficient: 1.3460537239408572
    aero_power_W: 1.1479023314160768
    damping_power_W: 0.0
    input_power_W: 1.1479023439414253
    rotation_amplitude_deg: 64.99999992920607
    alpha_midstroke_deg: 25.000000070793927
    flip_phase_deg: -0.02172603014003453
    flip_duration: .nan
    floquet_multipliers:
    - [0.09057328469834652, 0.17076820115787986]
    - [0.09057328469834652, -0.17076820115787986]
    stable: true
    periodicity_residual: 3.2406546251074146e-07
  verification: {status: verified, energy_balance_error: 1.0911510549863458e-08}
  stable: true
  collocation_multipliers:
  - [0.09056791845863771, 0.17078954893590093]
  - [0.09056791845863771, -0.17078954893590093]
  arclength: 4.2378015000000016
  newton_iterations: 2
- parameter: 16.28092756957741
  frequency_hz: 16.2809275696
  initial_state: [0.5306112385435596, -1.1344640121701526, 143.6663864414892, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24510957101876
    mean_lift_N: 0.18521564516940622
    mean_lift_gf: 18.886739627641063
    mean_drag_N: 0.08636747358236749
    lift_to_drag: 2.1445069247367594
    lift_coefficient: 1.3459028736108116
    aero_power_W: 1.190628955349285
    damping_power_W: 0.0
    input_power_W: 1.1906289685075717
    rotation_amplitude_deg: 64.99999993092602
    alpha_midstroke_deg: 25.000000069073973
    flip_phase_deg: 0.034832300679685915
    flip_duration: .nan
    floquet_multipliers:
    - [0.10035318017339055, 0.16502700096852352]
    - [0.10035318017339055, -0.16502700096852352]
    stable: true
    periodicity_residual: 4.0297890642379507e-07
  verification: {status: verified, energy_balance_error: 1.1051542529628093e-08}
  stable: true
  collocation_multipliers:
  - [0.10034877270628759, 0.16504478841560316]
  - [0.10034877270628759, -0.16504478841560316]
  arclength: 4.437801500000002
  newton_iterations: 2
- parameter: 16.47106150713685
  frequency_hz: 16.4710615071
  initial_state: [0.4887150440644783, -1.134464012236963, 146.7117992007038, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24867407056095
    mean_lift_N: 0.18955989518002803
    mean_lift_gf: 19.32972984454712
    mean_drag_N: 0.08839323063157471
    lift_to_drag: 2.1445069246322563
    lift_coefficient: 1.3457563143838571
    aero_power_W: 1.232662833873458
    damping_power_W: 0.0
    input_power_W: 1.232662847459527
    rotation_amplitude_deg: 64.99999993251691
    alpha_midstroke_deg: 25.000000067483086
    flip_phase_deg: 0.03014432403544029
    flip_duration: .nan
    floquet_multipliers:
    - [0.11035455864388488, 0.15849949879691527]
    - [0.11035455864388488, -0.15849949879691527]
    stable: true
    periodicity_residual: 1.9595900370630906e-07
  verification: {status: verified, energy_balance_error: 1.1021723388948906e-08}
  stable: true
  collocation_multipliers:
  - [0.11034906145960047, 0.15854842334938254]
  - [0.11034906145960047, -0.15854842334938254]
  arclength: 4.637801500000002
  newton_iterations: 2
- parameter: 16.660793608219503
  frequency_hz: 16.6607936082
  initial_state: [0.44538036151388366, -1.1344640122993137, 149.73593291485395, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20488798284937
    mean_lift_N: 0.19376031994154735
    mean_lift_gf: 19.758053967618643
    mean_drag_N: 0.09035192086506012
    lift_to_drag: 2.1445069245503574
    lift_coefficient: 1.3456121599699913
    aero_power_W: 1.2737524685776418
    damping_power_W: 0.0
    input_power_W: 1.2737524827447735
    rotation_amplitude_deg: 64.99999993398328
    alpha_midstroke_deg: 25.00000006601672
    flip_phase_deg: -0.03335314364361944
    flip_duration: .nan
    floquet_multipliers:
    - [0.12060876995522171, 0.1510229552829578]
    - [0.12060876995522171, -0.1510229552829578]
    stable: true
    periodicity_residual: 1.9616714839598993e-07
  verification: {status: verified, energy_balance_error: 1.1122358450264416e-08}
  stable: true
  collocation_multipliers:
  - [0.12060596219814006, 0.15104150503305236]
  - [0.12060596219814006, -0.15104150503305236]
  arclength: 4.837801500000002
  newton_iterations: 2
- parameter: 16.85008495661928
  frequency_hz: 16.8500849566
  initial_state: [0.40055898927628997, -1.1344640123574734, 152.73220978160398, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11132927223451
    mean_lift_N: 0.19779366202717794
    mean_lift_gf: 20.169340399339013
    mean_drag_N: 0.09223269916754866
    lift_to_drag: 2.1445069244679558
    lift_coefficient: 1.3454704092598235
    aero_power_W: 1.313613457587791
    damping_power_W: 0.0
    input_power_W: 1.31361347217946
    rotation_amplitude_deg: 64.99999993532816
    alpha_midstroke_deg: 25.00000006467183
    flip_phase_deg: 0.025638868244281597
    flip_duration: .nan
    floquet_multipliers:
    - [0.1311514287038314, 0.14237166339420557]
    - [0.1311514287038314, -0.14237166339420557]
    stable: true
    periodicity_residual: 5.035600285140011e-07
  verification: {status: verified, energy_balance_error: 1.1108038470403383e-08}
  stable: true
  collocation_multipliers:
  - [0.13115036040362715, 0.1424094098523642]
  - [0.13115036040362715, -0.1424094098523642]
  arclength: 5.037801500000002
  newton_iterations: 2
- parameter: 17.038888563166314
  frequency_hz: 17.0388885632
  initial_state: [0.3541946595374964, -1.1344640124116692, 155.69253734573448, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96542102308652
    mean_lift_N: 0.20163484059041592
    mean_lift_gf: 20.56103160512672
    mean_drag_N: 0.09402387014792707
    lift_to_drag: 2.144506924392554
    lift_coefficient: 1.3453295113281767
    aero_power_W: 1.3519370561547939
    damping_power_W: 0.0
    input_power_W: 1.3519370712799947
    rotation_amplitude_deg: 64.99999993655415
    alpha_midstroke_deg: 25.000000063445853
    flip_phase_deg: 0.03203131921439965
    flip_duration: .nan
    floquet_multipliers:
    - [0.1420225476654095, 0.13221792827945988]
    - [0.1420225476654095, -0.13221792827945988]
    stable: true
    periodicity_residual: 1.7586983225361784e-07
  verification: {status: verified, energy_balance_error: 1.1187799484799699e-08}
  stable: true
  collocation_multipliers:
  - [0.14202074894620798, 0.13223662511385567]
  - [0.14202074894620798, -0.13223662511385567]
  arclength: 5.237801500000002
  newton_iterations: 2
- parameter: 17.22715045197958
  frequency_hz: 17.227150452
  initial_state: [0.30622475231658475, -1.1344640124620733, 158.60609847743066, 0.0]
  metrics:
    stroke_amplitude_deg: 98.76387266649137
    mean_lift_N: 0.20525519371837478
    mean_lift_gf: 20.930204883255218
    mean_drag_N: 0.09571206853672262
    lift_to_drag: 2.1445069243239985
    lift_coefficient: 1.3451899418479434
    aero_power_W: 1.3883718131590332
    damping_power_W: 0.0
    input_power_W: 1.388371828655074
    rotation_amplitude_deg: 64.99999993766211
    alpha_midstroke_deg: 25.00000006233789
    flip_phase_deg: -0.010719454339480777
    flip_duration: .nan
    floquet_multipliers:
    - [0.15326799206425124, 0.12005491454412821]
    - [0.15326799206425124, -0.12005491454412821]
    stable: true
    periodicity_residual: 3.7090661826099737e-07
  verification: {status: verified, energy_balance_error: 1.1161304452474258e-08}
  stable: true
  collocation_multipliers:
  - [0.15326934698907344, 0.12010679204817648]
  - [0.15326934698907344, -0.12010679204817648]
  arclength: 5.437801500000003
  newton_iterations: 2
- parameter: 17.414804451077202
  frequency_hz: 17.4148044511
  initial_state: [0.25657596499999086, -1.1344640125088166, 161.45955700695376, 0.0]
  metrics:
    stroke_amplitude_deg: 98.50310301698188
    mean_lift_N: 0.20862325585453087
    mean_lift_gf: 21.27365163991076
    mean_drag_N: 0.0972826217039604
    lift_to_drag: 2.144506924262278
    lift_coefficient: 1.3450494840395244
    aero_power_W: 1.4225323138307684
    damping_power_W: 0.0
    input_power_W: 1.4225323298361783
    rotation_amplitude_deg: 64.99999993865221
    alpha_midstroke_deg: 25.000000061347794
    flip_phase_deg: -0.00839921745976981
    flip_duration: .nan
    floquet_multipliers:
    - [0.16494060760110746, 0.10501341428365371]
    - [0.16494060760110746, -0.10501341428365371]
    stable: true
    periodicity_residual: 4.179410344847097e-07
  verification: {status: verified, energy_balance_error: 1.1251350532170973e-08}
  stable: true
  collocation_multipliers:
  - [0.16493993211056424, 0.10504611984554295]
  - [0.16493993211056424, -0.10504611984554295]
  arclength: 5.637801500000003
  newton_iterations: 2
- parameter: 17.601772160047577
  frequency_hz: 17.60177216
  initial_state: [0.20516629205442227, -1.134464012551972, 164.23552204343179, 0.0]
  metrics:
    stroke_amplitude_deg: 98.17860986275093
    mean_lift_N: 0.2117027250319506
    mean_lift_gf: 21.58767010466883
    mean_drag_N: 0.09871860176443412
    lift_to_drag: 2.144506924207894
    lift_coefficient: 1.3449076755790377
    aero_power_W: 1.4539781073245122
    damping_power_W: 0.0
    input_power_W: 1.4539781235842062
    rotation_amplitude_deg: 64.9999999395227
    alpha_midstroke_deg: 25.0000000604773
    flip_phase_deg: 0.028443819897494033
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.17710282922744136, 0.085329654599742]
    - [0.17710282922744136, -0.085329654599742]
    stable: true
    periodicity_residual: 3.5599830390964244e-07
  verification: {status: verified, energy_balance_error: 1.1182901428766612e-08}
  stable: true
  collocation_multipliers:
  - [0.1771031566718385, 0.08537118008098633]
  - [0.1771031566718385, -0.08537118008098633]
  arclength: 5.837801500000003
  newton_iterations: 2
- parameter: 17.787956657199764
  frequency_hz: 17.7879566572
  initial_state: [0.1519007255677332, -1.1344640125915615, 166.9121800499534, 0.0]
  metrics:
    stroke_amplitude_deg: 97.78511725654032
    mean_lift_N: 0.21445260636908064
    mean_lift_gf: 21.868079962992525
    mean_drag_N: 0.10000089249095531
    lift_to_drag: 2.1445069241604724
    lift_coefficient: 1.3447645537545905
    aero_power_W: 1.482215914264753
    damping_power_W: 0.0
    input_power_W: 1.4822159310199823
    rotation_amplitude_deg: 64.99999994027026
    alpha_midstroke_deg: 25.000000059729746
    flip_phase_deg: -0.02697187749282941
    flip_duration: .nan
    floquet_multipliers:
    - [0.18982716869914462, 0.05585210076789663]
    - [0.18982716869914462, -0.05585210076789663]
    stable: true
    periodicity_residual: 5.495967202799723e-07
  verification: {status: verified, energy_balance_error: 1.1304175628816451e-08}
  stable: true
  collocation_multipliers:
  - [0.1898216730702293, 0.05583887530631256]
  - [0.1898216730702293, -0.05583887530631256]
  arclength: 6.037801500000003
  newton_iterations: 2
- parameter: 17.973237907545194
  frequency_hz: 17.9732379075
  initial_state: [0.09667007541825631, -1.1344640126275367, 169.46151665663442, 0.0]
  metrics:
    stroke_amplitude_deg: 97.31618186639477
    mean_lift_N: 0.21682509793882188
    mean_lift_gf: 22.110006774874382
    mean_drag_N: 0.10110720347883376
    lift_to_drag: 2.1445069241205257
    lift_coefficient: 1.3446193405010916
    aero_power_W: 1.5066794722614427
    damping_power_W: 0.0
    input_power_W: 1.5066794891378736
    rotation_amplitude_deg: 64.99999994088942
    alpha_midstroke_deg: 25.00000005911058
    flip_phase_deg: -0.03426731478143081
    flip_duration: .nan
    floquet_multipliers:
    - [0.24224065090037092, 0.0]
    - [0.16416294068467793, 0.0]
    stable: true
    periodicity_residual: 5.481875407364307e-07
  verification: {status: verified, energy_balance_error: 1.1201075637571074e-08}
  stable: true
  collocation_multipliers:
  - [0.24224323206188192, 0.0]
  - [0.16414841500867086, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 2
- parameter: 18.15746505318308
  frequency_hz: 18.1574650532
  initial_state: [0.039349278839186805, -1.1344640126597685, 171.8476354139208, 0.0]
  metrics:
    stroke_amplitude_deg: 96.76396564093926
    mean_lift_N: 0.21876433232584713
    mean_lift_gf: 22.30775364939578
    mean_drag_N: 0.10201148332446118
    lift_to_drag: 2.1445069240885153
    lift_coefficient: 1.3444706794201489
    aero_power_W: 1.5267168496838517
    damping_power_W: 0.0
    input_power_W: 1.5267168669440043
    rotation_amplitude_deg: 64.9999999413718
    alpha_midstroke_deg: 25.000000058628206
    flip_phase_deg: 0.030312522016079098
    flip_duration: .nan
    floquet_multipliers:
    - [0.2993841485735601, 0.0]
    - [0.13528206675608007, 0.0]
    stable: true
    periodicity_residual: 6.10533930003191e-07
  verification: {status: verified, energy_balance_error: 1.1305405091268838e-08}
  stable: true
  collocation_multipliers:
  - [0.29940044140401606, 0.0]
  - [0.13524857998784218, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 2
- parameter: 18.34044184559239
  frequency_hz: 18.3404418456
  initial_state: [-0.020210707824913507, -1.1344640126880228, 174.02435626331646, 0.0]
  metrics:
    stroke_amplitude_deg: 96.1186465823033
    mean_lift_N: 0.22020386728536043
    mean_lift_gf: 22.454545363132205
    mean_drag_N: 0.10268274950026414
    lift_to_drag: 2.1445069240651176
    lift_coefficient: 1.3443199096745115
    aero_power_W: 1.541569479466831
    damping_power_W: 0.0
    input_power_W: 1.5415694968168079
    rotation_amplitude_deg: 64.99999994170543
    alpha_midstroke_deg: 25.000000058294578
    flip_phase_deg: -0.0009226215893194312
    flip_duration: .nan
    floquet_multipliers:
    - [0.34465151938121213, 0.0]
    - [0.12005367597868472, 0.0]
    stable: true
    periodicity_residual: 1.8511379962392625e-08
  verification: {status: verified, energy_balance_error: 1.1254748374575598e-08}
  stable: true
  collocation_multipliers:
  - [0.3446405820400485, 0.0]
  - [0.12005757003530237, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 2
- parameter: 18.521912910119678
  frequency_hz: 18.5219129101
  initial_state: [-0.08218038894739212, -1.1344640127119145, 175.93097717027817, 0.0]
  metrics:
    stroke_amplitude_deg: 95.36790543953651
    mean_lift_N: 0.22106280656295121
    mean_lift_gf: 22.542132793864493
    mean_drag_N: 0.10308327946329501
    lift_to_drag: 2.144506924051299
    lift_coefficient: 1.3441634629681984
    aero_power_W: 1.5503335799453015
    damping_power_W: 0.0
    input_power_W: 1.5503335973137948
    rotation_amplitude_deg: 64.99999994187307
    alpha_midstroke_deg: 25.000000058126925
    flip_phase_deg: -0.025149649688650265
    flip_duration: .nan
    floquet_multipliers:
    - [0.38733856239860326, 0.0]
    - [0.1095137968669575, 0.0]
    stable: true
    periodicity_residual: 2.1765437012914697e-07
  verification: {status: verified, energy_balance_error: 1.1203068384983292e-08}
  stable: true
  collocation_multipliers:
  - [0.3873226909869802, 0.0]
  - [0.10954406933085249, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 2
- parameter: 18.701531915760487
  frequency_hz: 18.7015319158
  initial_state: [-0.14676301624161361, -1.1344640127308478, 177.48723252259524, 0.0]
  metrics:
    stroke_amplitude_deg: 94.49567338299249
    mean_lift_N: 0.22124110789946996
    mean_lift_gf: 22.56031447022887
    mean_drag_N: 0.10316642274197271
    lift_to_drag: 2.14450692404845
    lift_coefficient: 1.3440028259425458
    aero_power_W: 1.5519204717471575
    damping_power_W: 0.0
    input_power_W: 1.5519204892499283
    rotation_amplitude_deg: 64.99999994185033
    alpha_midstroke_deg: 25.00000005814967
    flip_phase_deg: -0.02466122279768392
    flip_duration: .nan
    floquet_multipliers:
    - [0.42999055357718863, 0.0]
    - [0.10154378595496052, 0.0]
    stable: true
    periodicity_residual: 9.277420368495081e-08
  verification: {status: verified, energy_balance_error: 1.1278136289526359e-08}
  stable: true
  collocation_multipliers:
  - [0.4299719143283424, 0.0]
  - [0.1015269445559048, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 2
- parameter: 18.878814502380926
  frequency_hz: 18.8788145024
  initial_state: [-0.21420288445831612, -1.1344640127439027, 178.5846758043386, 0.0]
  metrics:
    stroke_amplitude_deg: 93.4807210403303
    mean_lift_N: 0.22061131607444126
    mean_lift_gf: 22.4960935767506
    mean_drag_N: 0.10287274599091843
    lift_to_drag: 2.144506924058552
    lift_coefficient: 1.3438376703046748
    aero_power_W: 1.544983761924562
    damping_power_W: 0.0
    input_power_W: 1.5449837791902499
    rotation_amplitude_deg: 64.99999994160187
    alpha_midstroke_deg: 25.000000058398122
    flip_phase_deg: 0.023189683656654192
    flip_duration: .nan
    floquet_multipliers:
    - [0.4740596074840796, 0.0]
    - [0.0952544099997873, 0.0]
    stable: true
    periodicity_residual: 4.573177451245129e-08
  verification: {status: verified, energy_balance_error: 1.117531976771662e-08}
  stable: true
  collocation_multipliers:
  - [0.4740427663250475, 0.0]
  - [0.09525941652142948, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 2
- parameter: 19.053058114184914
  frequency_hz: 19.0530581142
  initial_state: [-0.2847921612997945, -1.1344640127496366, 179.0731938742581, 0.0]
  metrics:
    stroke_amplitude_deg: 92.29409190324681
    mean_lift_N: 0.21900630927198628
    mean_lift_gf: 22.332428430910277
    mean_drag_N: 0.10212431902754279
    lift_to_drag: 2.1445069240845616
    lift_coefficient: 1.3436681140266158
    aero_power_W: 1.527812161925183
    damping_power_W: 0.0
    input_power_W: 1.5278121787296404
    rotation_amplitude_deg: 64.99999994107566
    alpha_midstroke_deg: 25.00000005892434
    flip_phase_deg: -0.03009839012181591
    flip_duration: .nan
    floquet_multipliers:
    - [0.5207706969182662, 0.0]
    - [0.09018794033334626, 0.0]
    stable: true
    periodicity_residual: 5.835016818268537e-07
  verification: {status: verified, energy_balance_error: 1.0999033529856135e-08}
  stable: true
  collocation_multipliers:
  - [0.5207372801465101, 0.0]
  - [0.09018502597916263, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 2
- parameter: 19.22319202120476
  frequency_hz: 19.2231920212
  initial_state: [-0.3588811294591191, -1.1344640127457108, 178.73828783699145, 0.0]
  metrics:
    stroke_amplitude_deg: 90.89477222073153
    mean_lift_N: 0.21619816201660344
    mean_lift_gf: 22.046077102435945
    mean_drag_N: 0.100814858457166
    lift_to_drag: 2.1445069241302486
    lift_coefficient: 1.3434940552336496
    aero_power_W: 1.4981513454328594
    damping_power_W: 0.0
    input_power_W: 1.4981513615181523
    rotation_amplitude_deg: 64.99999994019187
    alpha_midstroke_deg: 25.00000005980814
    flip_phase_deg: 0.037048385700031015
    flip_duration: .nan
    floquet_multipliers:
    - [0.57146303245282, 0.0]
    - [0.08608829960966799, 0.0]
    stable: true
    periodicity_residual: 2.4791128640341496e-07
  verification: {status: verified, energy_balance_error: 1.0736760843140106e-08}
  stable: true
  collocation_multipliers:
  - [0.5714674583398257, 0.0]
  - [0.08611386462464343, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 2
- parameter: 19.387473502525342
  frequency_hz: 19.3874735025
  initial_state: [-0.43688507719750697, -1.1344640127281282, 177.26116184751785, 0.0]
  metrics:
    stroke_amplitude_deg: 89.22197365737601
    mean_lift_N: 0.2118617055585402
    mean_lift_gf: 21.60388160671995
    mean_drag_N: 0.09879273560148029
    lift_to_drag: 2.1445069242051207
    lift_coefficient: 1.3433183549952554
    aero_power_W: 1.452905435924155
    damping_power_W: 0.0
    input_power_W: 1.4529054521954297
    rotation_amplitude_deg: 64.99999993882237
    alpha_midstroke_deg: 25.000000061177623
    flip_phase_deg: 0.01985619536421191
    flip_duration: .nan
    floquet_multipliers:
    - [0.6278702932949644, 0.0]
    - [0.08282014196182647, 0.0]
    stable: true
    periodicity_residual: 1.1383061796105725e-06
  verification: {status: verified, energy_balance_error: 1.1199128288329828e-08}
  stable: true
  collocation_multipliers:
  - [0.6278790383125201, 0.0]
  - [0.08282071077623104, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 3
- parameter: 19.542833747379852
  frequency_hz: 19.5428337474
  initial_state: [-0.5192457389607978, -1.1344640126895311, 174.14290032508617, 0.0]
  metrics:
    stroke_amplitude_deg: 87.18062121818477
    mean_lift_N: 0.20550652598338265
    mean_lift_gf: 20.955833641802517
    mean_drag_N: 0.09582926669663407
    lift_to_drag: 2.1445069243194044
    lift_coefficient: 1.3431459141952655
    aero_power_W: 1.3876007282264495
    damping_power_W: 0.0
    input_power_W: 1.3876007437153495
    rotation_amplitude_deg: 64.99999993674747
    alpha_midstroke_deg: 25.00000006325253
    flip_phase_deg: 0.011543136824860804
    flip_duration: .nan
    floquet_multipliers:
    - [0.08034377068169163, 0.0]
    - [0.6925173693633309, 0.0]
    stable: true
    periodicity_residual: 1.1235919162187067e-06
  verification: {status: verified, energy_balance_error: 1.1162360650611823e-08}
  stable: true
  collocation_multipliers:
  - [0.692525633909898, 0.0]
  - [0.0803439977228197, 0.0]
  arclength: 8.037801500000004
  newton_iterations: 3
- parameter: 19.68327843418025
  frequency_hz: 19.6832784342
  initial_state: [-0.6062097322153406, -1.1344640126149526, 168.5565161630408, 0.0]
  metrics:
    stroke_amplitude_deg: 84.61317452565888
    mean_lift_N: 0.19634987497973302
    mean_lift_gf: 20.022115093302304
    mean_drag_N: 0.09155945021057985
    lift_to_drag: 2.144506924497068
    lift_coefficient: 1.342988673281698
    aero_power_W: 1.2954605749014234
    damping_power_W: 0.0
    input_power_W: 1.2954605892296185
    rotation_amplitude_deg: 64.99999993355787
    alpha_midstroke_deg: 25.000000066442126
    flip_phase_deg: -0.016158467568290806
    flip_duration: .nan
    floquet_multipliers:
    - [0.0787366662139879, 0.0]
    - [0.769403040705386, 0.0]
    stable: true
    periodicity_residual: 2.3039729562973316e-07
  verification: {status: verified, energy_balance_error: 1.1060309509974143e-08}
  stable: true
  collocation_multipliers:
  - [0.7694506538421796, 0.0]
  - [0.07874831087282474, 0.0]
  arclength: 8.237801500000003
  newton_iterations: 3
- parameter: 19.795640749038473
  frequency_hz: 19.795640749
  initial_state: [-0.696743295505631, -1.1344640124701304, 159.08716706047946, 0.0]
  metrics:
    stroke_amplitude_deg: 81.25260160038131
    mean_lift_N: 0.18312084322999497
    mean_lift_gf: 18.673129277581538
    mean_drag_N: 0.08539065139570123
    lift_to_drag: 2.1445069247851376
    lift_coefficient: 1.3428783512808011
    aero_power_W: 1.166332962867813
    damping_power_W: 0.0
    input_power_W: 1.1663329757310588
    rotation_amplitude_deg: 64.99999992842612
    alpha_midstroke_deg: 25.000000071573876
    flip_phase_deg: -0.009403691866904696
    flip_duration: .nan
    floquet_multipliers:
    - [0.07828546689312943, 0.0]
    - [0.864991195354206, 0.0]
    stable: true
    periodicity_residual: 2.131447166717665e-08
  verification: {status: verified, energy_balance_error: 1.1028793723156327e-08}
  stable: true
  collocation_multipliers:
  - [0.8649935373438673, 0.0]
  - [0.07828584423813822, 0.0]
  arclength: 8.437801500000003
  newton_iterations: 3
- parameter: 19.850088977923303
  frequency_hz: 19.8500889779
  initial_state: [-0.7836808191076371, -1.1344640121730363, 143.79392583889407, 0.0]
  metrics:
    stroke_amplitude_deg: 76.7569509246055
    mean_lift_N: 0.16432026995341278
    mean_lift_gf: 16.756004339240494
    mean_drag_N: 0.07662380009913287
    lift_to_drag: 2.144506925274153
    lift_coefficient: 1.342899048332407
    aero_power_W: 0.9910420955019601
    damping_power_W: 0.0
    input_power_W: 0.991042106322815
    rotation_amplitude_deg: 64.99999991975868
    alpha_midstroke_deg: 25.00000008024132
    flip_phase_deg: -0.032525067523107326
    flip_duration: .nan
    floquet_multipliers:
    - [0.07966987336126441, 0.0]
    - [0.9864977968954074, 0.0]
    stable: true
    periodicity_residual: 1.3560892379486587e-07
  verification: {status: verified, energy_balance_error: 1.0918663101965768e-08}
  stable: true
  collocation_multipliers:
  - [0.9865958465040847, 0.0]
  - [0.07968352414944968, 0.0]
  arclength: 8.637801500000002
  newton_iterations: 3
- parameter: 19.810128555167022
  frequency_hz: 19.8101285552
  initial_state: [-0.8449882600478684, -1.1344640116029558, 123.70356842093781, 0.0]
  metrics:
    stroke_amplitude_deg: 71.45672330101233
    mean_lift_N: 0.14186744566325027
    mean_lift_gf: 14.466453443658157
    mean_drag_N: 0.0661538761854153
    lift_to_drag: 2.1445069260284293
    lift_coefficient: 1.3431809939164583
    aero_power_W: 0.7948375836320645
    damping_power_W: 0.0
    input_power_W: 0.7948375922958588
    rotation_amplitude_deg: 64.99999990644832
    alpha_midstroke_deg: 25.000000093551673
    flip_phase_deg: -0.036850934748784786
    flip_duration: .nan
    floquet_multipliers:
    - [0.08351953197263384, 0.0]
    - [1.1217028173137642, 0.0]
    stable: false
    periodicity_residual: 5.0267306478672355e-08
  verification: {status: verified, energy_balance_error: 1.090008126513205e-08}
  stable: false
  collocation_multipliers:
  - [1.1216398397943246, 0.0]
  - [0.08351227864506017, 0.0]
  arclength: 8.837801500000001
  newton_iterations: 3
- parameter: 19.69782404662905
  frequency_hz: 19.6978240466
  initial_state: [-0.8694327132944022, -1.1344640107147546, 104.3642415917217, 0.0]
  metrics:
    stroke_amplitude_deg: 66.47487011463599
    mean_lift_N: 0.12143600443963759
    mean_lift_gf: 12.383026256635812
    mean_drag_N: 0.05662653867570098
    lift_to_drag: 2.1445069269569714
    lift_coefficient: 1.3437192478593534
    aero_power_W: 0.6294693072633015
    damping_power_W: 0.0
    input_power_W: 0.6294693140027176
    rotation_amplitude_deg: 64.99999989010699
    alpha_midstroke_deg: 25.00000010989301
    flip_phase_deg: -8.276562325631689e-05
    flip_duration: .nan
    floquet_multipliers:
    - [0.08914226470307485, 0.0]
    - [1.2395820480139415, 0.0]
    stable: false
    periodicity_residual: 5.931079824587556e-07
  verification: {status: verified, energy_balance_error: 1.0706504471826469e-08}
  stable: false
  collocation_multipliers:
  - [1.2395740567920708, 0.0]
  - [0.08914183086606542, 0.0]
  arclength: 9.0378015
  newton_iterations: 3
- parameter: 19.55236230255223
  frequency_hz: 19.5523623026
  initial_state: [-0.8689005607044683, -1.134464009416339, 87.53892010368486, 0.0]
  metrics:
    stroke_amplitude_deg: 61.98557984318952
    mean_lift_N: 0.10409044102426683
    mean_lift_gf: 10.614271032846775
    mean_drag_N: 0.04853816962010061
    lift_to_drag: 2.1445069280313556
    lift_coefficient: 1.344446767670183
    aero_power_W: 0.49963584682810286
    damping_power_W: 0.0
    input_power_W: 0.49963585215012823
    rotation_amplitude_deg: 64.99999987125165
    alpha_midstroke_deg: 25.000000128748354
    flip_phase_deg: 0.030066286554572236
    flip_duration: .nan
    floquet_multipliers:
    - [0.09603733378097656, 0.0]
    - [1.3351331232532808, 0.0]
    stable: false
    periodicity_residual: 3.7315820146106834e-08
  verification: {status: verified, energy_balance_error: 1.0651808418172222e-08}
  stable: false
  collocation_multipliers:
  - [1.3351168262303246, 0.0]
  - [0.09603583707140873, 0.0]
  arclength: 9.2378015
  newton_iterations: 3
- parameter: 19.391502066735818
  frequency_hz: 19.3915020667
  initial_state: [-0.852543195609197, -1.134464007488502, 72.94535351036977, 0.0]
  metrics:
    stroke_amplitude_deg: 57.81132785393575
    mean_lift_N: 0.08911927539644532
    mean_lift_gf: 9.087637001060028
    mean_drag_N: 0.04155700043634214
    lift_to_drag: 2.1445069292948618
    lift_coefficient: 1.3453504452068341
    aero_power_W: 0.39595964156268804
    damping_power_W: 0.0
    input_power_W: 0.39595964575530185
    rotation_amplitude_deg: 64.9999998491455
    alpha_midstroke_deg: 25.000000150854508
    flip_phase_deg: 0.008214902391387195
    flip_duration: .nan
    floquet_multipliers:
    - [0.1043653989522928, 0.0]
    - [1.410847377669642, 0.0]
    stable: false
    periodicity_residual: 1.15085790905142e-08
  verification: {status: verified, energy_balance_error: 1.0588487631573206e-08}
  stable: false
  collocation_multipliers:
  - [1.4108404082472998, 0.0]
  - [0.10436481113492402, 0.0]
  arclength: 9.437801499999999
  newton_iterations: 3
- parameter: 19.22293160803448
  frequency_hz: 19.222931608
  initial_state: [-0.8247881929962346, -1.1344640045159406, 60.138733402015205, 0.0]
  metrics:
    stroke_amplitude_deg: 53.78994947641962
    mean_lift_N: 0.0758781177316063
    mean_lift_gf: 7.737414686116696
    mean_drag_N: 0.0353825472143882
    lift_to_drag: 2.144506930828052
    lift_coefficient: 1.3464418623845424
    aero_power_W: 0.3112397529218056
    damping_power_W: 0.0
    input_power_W: 0.31123975619282684
    rotation_amplitude_deg: 64.99999982242491
    alpha_midstroke_deg: 25.000000177575085
    flip_phase_deg: -0.029570520270150374
    flip_duration: .nan
    floquet_multipliers:
    - [0.11469814537008216, 0.0]
    - [1.4667356250862926, 0.0]
    stable: false
    periodicity_residual: 1.9662508829556736e-07
  verification: {status: verified, energy_balance_error: 1.050965105379377e-08}
  stable: false
  collocation_multipliers:
  - [1.4666987134538778, 0.0]
  - [0.1146950562797997, 0.0]
  arclength: 9.637801499999998
  newton_iterations: 3
- parameter: 19.05076082063459
  frequency_hz: 19.0507608206
  initial_state: [-0.7873743090566448, -1.1344639996648411, 48.73526041612056, 0.0]
  metrics:
    stroke_amplitude_deg: 49.775087147364445
    mean_lift_N: 0.06387789131854227
    mean_lift_gf: 6.51373214283596
    mean_drag_N: 0.0297867497383826
    lift_to_drag: 2.1445069327665016
    lift_coefficient: 1.3477658100535355
    aero_power_W: 0.24057603190118745
    damping_power_W: 0.0
    input_power_W: 0.2405760344158774
    rotation_amplitude_deg: 64.99999978879464
    alpha_midstroke_deg: 25.000000211205354
    flip_phase_deg: -0.02259125582628955
    flip_duration: .nan
    floquet_multipliers:
    - [0.1281920565301713, 0.0]
    - [1.4990813138218446, 0.0]
    stable: false
    periodicity_residual: 4.266748735227229e-07
  verification: {status: verified, energy_balance_error: 1.0452786630943977e-08}
  stable: false
  collocation_multipliers:
  - [1.4990936579571543, 0.0]
  - [0.1281935878488738, 0.0]
  arclength: 9.837801499999998
  newton_iterations: 3
- parameter: 18.878160502936872
  frequency_hz: 18.8781605029
  initial_state: [-0.7399491471077343, -1.134463991011314, 38.38066432425738, 0.0]
  metrics:
    stroke_amplitude_deg: 45.58934076861048
    mean_lift_N: 0.05268392278448464
    mean_lift_gf: 5.372265022661626
    mean_drag_N: 0.024566916485805744
    lift_to_drag: 2.1445069353707584
    lift_coefficient: 1.349412419378605
    aero_power_W: 0.18036540456889183
    damping_power_W: 0.0
    input_power_W: 0.18036540645366927
    rotation_amplitude_deg: 64.99999974387154
    alpha_midstroke_deg: 25.000000256128462
    flip_phase_deg: -0.014251736506151663
    flip_duration: .nan
    floquet_multipliers:
    - [0.14739223502988108, 0.0]
    - [1.4977832409339626, 0.0]
    stable: false
    periodicity_residual: 5.540320904343191e-07
  verification: {status: verified, energy_balance_error: 1.044977239419248e-08}
  stable: false
  collocation_multipliers:
  - [1.4978328851187894, 0.0]
  - [0.14739672185404173, 0.0]
  arclength: 10.037801499999997
  newton_iterations: 3
- parameter: 18.709783776830015
  frequency_hz: 18.7097837768
  initial_state: [-0.678777995637004, -1.1344639728387225, 28.626601559567675, 0.0]
  metrics:
    stroke_amplitude_deg: 40.904385121472465
    mean_lift_N: 0.04172663910815325
    mean_lift_gf: 4.254933041166275
    mean_drag_N: 0.019457451194955337
    lift_to_drag: 2.1445069392732985
    lift_coefficient: 1.3516016161419153
    aero_power_W: 0.12730066679147067
    damping_power_W: 0.0
    input_power_W: 0.12730066812123905
    rotation_amplitude_deg: 64.99999967705389
    alpha_midstroke_deg: 25.000000322946104
    flip_phase_deg: 0.006605057532402277
    flip_duration: .nan
    floquet_multipliers:
    - [0.17964053852421769, 0.0]
    - [1.4352927631637578, 0.0]
    stable: false
    periodicity_residual: 3.458274624896572e-07
  verification: {status: verified, energy_balance_error: 1.0445886878436718e-08}
  stable: false
  collocation_multipliers:
  - [1.4352445092650419, 0.0]
  - [0.17963432457390205, 0.0]
  arclength: 10.237801499999996
  newton_iterations: 3
- parameter: 18.565173767474505
  frequency_hz: 18.5651737675
  initial_state: [-0.5845769534772367, -1.1344639123858498, 18.192634617203442, 0.0]
  metrics:
    stroke_amplitude_deg: 34.47988718611116
    mean_lift_N: 0.02927075445181103
    mean_lift_gf: 2.9847862880607576
    mean_drag_N: 0.013649176790607695
    lift_to_drag: 2.1445069472580127
    lift_coefficient: 1.3552417687640703
    aero_power_W: 0.07496533440910423
    damping_power_W: 0.0
    input_power_W: 0.07496533519271299
    rotation_amplitude_deg: 64.99999954185766
    alpha_midstroke_deg: 25.000000458142335
    flip_phase_deg: 0.03262643669527211
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.2709427893891403, 0.0]
    - [1.177394265135229, 0.0]
    stable: false
    periodicity_residual: 3.5863941451396803e-07
  verification: {status: verified, energy_balance_error: 1.0452948141936372e-08}
  stable: false
  collocation_multipliers:
  - [1.177378988974547, 0.0]
  - [0.2709389540047662, 0.0]
  arclength: 10.437801499999996
  newton_iterations: 4
- parameter: 18.59592223299551
  frequency_hz: 18.595922233
  initial_state: [-0.48910694645286684, -1.1344637435072744, 11.143528208570842, 0.0]
  metrics:
    stroke_amplitude_deg: 28.475755474946695
    mean_lift_N: 0.02009123162651595
    mean_lift_gf: 2.0487354628253227
    mean_drag_N: 0.009368694998963974
    lift_to_drag: 2.1445069594791715
    lift_coefficient: 1.3593559084097153
    aero_power_W: 0.04274484900844114
    damping_power_W: 0.0
    input_power_W: 0.04274484946209991
    rotation_amplitude_deg: 64.99999933772766
    alpha_midstroke_deg: 25.000000662272345
    flip_phase_deg: 0.023910159022659323
    flip_duration: .nan
    floquet_multipliers:
    - [0.5509947878144197, 0.2926323646436799]
    - [0.5509947878144197, -0.2926323646436799]
    stable: true
    periodicity_residual: 3.5385124997137054e-08
  verification: {status: verified, energy_balance_error: 1.0613179739331301e-08}
  stable: true
  collocation_multipliers:
  - [0.5509778805319456, 0.2926283810568895]
  - [0.5509778805319456, -0.2926283810568895]
  arclength: 10.537801499999995
  newton_iterations: 5
- parameter: 18.712310019533536
  frequency_hz: 18.7123100195
  initial_state: [-0.43896458764229723, -1.1344635413158004, 8.428395864972563, 0.0]
  metrics:
    stroke_amplitude_deg: 25.43889842461533
    mean_lift_N: 0.016263823711410424
    mean_lift_gf: 1.6584484723540072
    mean_drag_N: 0.007583945377267502
    lift_to_drag: 2.1445069686499094
    lift_coefficient: 1.3617074662320627
    aero_power_W: 0.031180486537490802
    damping_power_W: 0.0
    input_power_W: 0.031180486871699237
    rotation_amplitude_deg: 64.99999918605432
    alpha_midstroke_deg: 25.000000813945668
    flip_phase_deg: 0.019717830796071784
    flip_duration: .nan
    floquet_multipliers:
    - [0.41659619123808567, 0.5068369986586824]
    - [0.41659619123808567, -0.5068369986586824]
    stable: true
    periodicity_residual: 1.1976766914042828e-07
  verification: {status: verified, energy_balance_error: 1.0718512401913828e-08}
  stable: true
  collocation_multipliers:
  - [0.4165948925406163, 0.5068400338246477]
  - [0.4165948925406163, -0.5068400338246477]
  arclength: 10.667801499999996
  newton_iterations: 3
- parameter: 18.87426484379582
  frequency_hz: 18.8742648438
  initial_state: [-0.39881390282826296, -1.1344632523048628, 6.639024589907823, 0.0]
  metrics:
    stroke_amplitude_deg: 23.045591167195767
    mean_lift_N: 0.013599365486590957
    mean_lift_gf: 1.3867493472889272
    mean_drag_N: 0.006341488102200687
    lift_to_drag: 2.144506978081622
    lift_coefficient: 1.363689262701868
    aero_power_W: 0.02387255294626627
    damping_power_W: 0.0
    input_power_W: 0.023872553207681755
    rotation_amplitude_deg: 64.99999903100789
    alpha_midstroke_deg: 25.000000968992126
    flip_phase_deg: 0.0004921921781454996
    flip_duration: .nan
    floquet_multipliers:
    - [0.2845465628374079, 0.6204802664313155]
    - [0.2845465628374079, -0.6204802664313155]
    stable: true
    periodicity_residual: 9.137457175279335e-09
  verification: {status: verified, energy_balance_error: 1.0950461988952054e-08}
  stable: true
  collocation_multipliers:
  - [0.2845467701287292, 0.6204823782770303]
  - [0.2845467701287292, -0.6204823782770303]
  arclength: 10.836801499999996
  newton_iterations: 3
- parameter: 19.07012266878025
  frequency_hz: 19.0701226688
  initial_state: [-0.36522811610443073, -1.1344628493713387, 5.3688456887807385, 0.0]
  metrics:
    stroke_amplitude_deg: 21.063676806711207
    mean_lift_N: 0.011612536088484938
    mean_lift_gf: 1.1841491323219384
    mean_drag_N: 0.005415014338415784
    lift_to_drag: 2.1445069879320577
    lift_coefficient: 1.3654138680415673
    aero_power_W: 0.018858679454775627
    damping_power_W: 0.0
    input_power_W: 0.018858679666324242
    rotation_amplitude_deg: 64.99999886985798
    alpha_midstroke_deg: 25.000001130142028
    flip_phase_deg: 0.019532075645020602
    flip_duration: .nan
    floquet_multipliers:
    - [0.15662474758831946, 0.6877929508051432]
    - [0.15662474758831946, -0.6877929508051432]
    stable: true
    periodicity_residual: 5.407956540123452e-08
  verification: {status: verified, energy_balance_error: 1.121757297827077e-08}
  stable: true
  collocation_multipliers:
  - [0.15662122672223316, 0.6877838350103771]
  - [0.15662122672223316, -0.6877838350103771]
  arclength: 11.036801499999996
  newton_iterations: 3
- parameter: 19.267680846681802
  frequency_hz: 19.2676808467
  initial_state: [-0.33937577832756816, -1.13446236834724, 4.51641994558315, 0.0]
  metrics:
    stroke_amplitude_deg: 19.548093609943496
    mean_lift_N: 0.010220098753324318
    mean_lift_gf: 1.042160039700032
    mean_drag_N: 0.004765710145529419
    lift_to_drag: 2.1445069971180497
    lift_coefficient: 1.3667842176942042
    aero_power_W: 0.0155847887952571
    damping_power_W: 0.0
    input_power_W: 0.015584788915770875
    rotation_amplitude_deg: 64.99999872013126
    alpha_midstroke_deg: 25.000001279868737
    flip_phase_deg: -0.0033050353222247772
    flip_duration: .nan
    floquet_multipliers:
    - [0.04737906994768744, 0.7217854128451007]
    - [0.04737906994768744, -0.7217854128451007]
    stable: true
    periodicity_residual: 8.385812692920928e-08
  verification: {status: verified, energy_balance_error: 7.732781942600098e-09}
  stable: true
  collocation_multipliers:
  - [0.047340880301188784, 0.7217886773254891]
  - [0.047340880301188784, -0.7217886773254891]
  arclength: 11.236801499999995
  newton_iterations: 2
- parameter: 19.466059146127634
  frequency_hz: 19.4660591461
  initial_state: [-0.31823025033962987, -1.1344617992484738, 3.8930846124039546, 0.0]
  metrics:
    stroke_amplitude_deg: 18.31382529927492
    mean_lift_N: 0.009163592501544766
    mean_lift_gf: 0.9344263842948168
    mean_drag_N: 0.004273053189439508
    lift_to_drag: 2.1445070059487708
    lift_coefficient: 1.367930799867463
    aero_power_W: 0.01324190068584348
    damping_power_W: 0.0
    input_power_W: 0.013241900832983915
    rotation_amplitude_deg: 64.99999857657305
    alpha_midstroke_deg: 25.00000142342695
    flip_phase_deg: 0.019728768670964073
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04859849078976039, 0.7366816669480555]
    - [-0.04859849078976039, -0.7366816669480555]
    stable: true
    periodicity_residual: 7.711805988951488e-08
  verification: {status: verified, energy_balance_error: 1.1111730642639229e-08}
  stable: true
  collocation_multipliers:
  - [-0.0486117228374692, 0.7366955766188644]
  - [-0.0486117228374692, -0.7366955766188644]
  arclength: 11.436801499999994
  newton_iterations: 2
- parameter: 19.664901301931593
  frequency_hz: 19.6649013019
  initial_state: [-0.30030737244661987, -1.1344611326199845, 3.4131177051410795, 0.0]
  metrics:
    stroke_amplitude_deg: 17.270911685238417
    mean_lift_N: 0.008323001751787278
    mean_lift_gf: 0.8487099826941186
    mean_drag_N: 0.003881079285453097
    lift_to_drag: 2.144507014577933
    lift_coefficient: 1.3689213229315216
    aero_power_W: 0.011469904666120603
    damping_power_W: 0.0
    input_power_W: 0.01146990480108136
    rotation_amplitude_deg: 64.99999843663849
    alpha_midstroke_deg: 25.00000156336151
    flip_phase_deg: -0.020989597333159162
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.13419018354950774, 0.739067151321373]
    - [-0.13419018354950774, -0.739067151321373]
    stable: true
    periodicity_residual: 2.9094542892631503e-08
  verification: {status: verified, energy_balance_error: 1.176651072417025e-08}
  stable: true
  collocation_multipliers:
  - [-0.1341974326476014, 0.7390786909972075]
  - [-0.1341974326476014, -0.7390786909972075]
  arclength: 11.636801499999994
  newton_iterations: 2
- parameter: 19.864033512439693
  frequency_hz: 19.8640335124
  initial_state: [-0.2847527933741183, -1.1344603589116513, 3.0303941877491463, 0.0]
  metrics:
    stroke_amplitude_deg: 16.36792008640632
    mean_lift_N: 0.0076324656368935255
    mean_lift_gf: 0.7782948954937237
    mean_drag_N: 0.0035590770068426353
    lift_to_drag: 2.1445070230903815
    lift_coefficient: 1.3697949423685911
    aero_power_W: 0.010078391018903746
    damping_power_W: 0.0
    input_power_W: 0.010078391140765025
    rotation_amplitude_deg: 64.99999829888314
    alpha_midstroke_deg: 25.00000170111687
    flip_phase_deg: 0.014795388536015551
    flip_duration: .nan
    floquet_multipliers:
    - [-0.21120164953556309, 0.7326385389153564]
    - [-0.21120164953556309, -0.7326385389153564]
    stable: true
    periodicity_residual: 4.655653518323393e-08
  verification: {status: verified, energy_balance_error: 1.2091342561092561e-08}
  stable: true
  collocation_multipliers:
  - [-0.21120443675003447, 0.7326371682600242]
  - [-0.21120443675003447, -0.7326371682600242]
  arclength: 11.836801499999993
  newton_iterations: 2
- parameter: 20.063360015895622
  frequency_hz: 20.0633600159
  initial_state: [-0.2710231381430818, -1.1344594682404303, 2.7173288902378285, 0.0]
  metrics:
    stroke_amplitude_deg: 15.57232687168967
    mean_lift_N: 0.007051877959584209
    mean_lift_gf: 0.7190914287329729
    mean_drag_N: 0.0032883445266827394
    lift_to_drag: 2.144507031536047
    lift_coefficient: 1.3705756258487853
    aero_power_W: 0.008955263948005889
    damping_power_W: 0.0
    input_power_W: 0.008955264058709517
    rotation_amplitude_deg: 64.99999816240401
    alpha_midstroke_deg: 25.000001837595985
    flip_phase_deg: 0.02287920378908822
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2808826570136127, 0.7197226307532426]
    - [-0.2808826570136127, -0.7197226307532426]
    stable: true
    periodicity_residual: 2.1895311581015505e-08
  verification: {status: verified, energy_balance_error: 1.2361849726602147e-08}
  stable: true
  collocation_multipliers:
  - [-0.2808827708419055, 0.7197174752832228]
  - [-0.2808827708419055, -0.7197174752832228]
  arclength: 12.036801499999992
  newton_iterations: 2
- parameter: 20.262823360691005
  frequency_hz: 20.2628233607
  initial_state: [-0.25874859819760865, -1.1344584503188035, 2.456191625042842, 0.0]
  metrics:
    stroke_amplitude_deg: 14.862083999575434
    mean_lift_N: 0.006555014737286791
    mean_lift_gf: 0.6684254803920596
    mean_drag_N: 0.0030566534010705365
    lift_to_drag: 2.144507039951281
    lift_coefficient: 1.371282404327658
    aero_power_W: 0.008029476756587252
    damping_power_W: 0.0
    input_power_W: 0.008029476857952857
    rotation_amplitude_deg: 64.99999802659588
    alpha_midstroke_deg: 25.00000197340413
    flip_phase_deg: 0.0004056688760929932
    flip_duration: .nan
    floquet_multipliers:
    - [-0.3441594507629778, 0.7019003072532762]
    - [-0.3441594507629778, -0.7019003072532762]
    stable: true
    periodicity_residual: 5.308234305321101e-09
  verification: {status: verified, energy_balance_error: 1.2624185477953384e-08}
  stable: true
  collocation_multipliers:
  - [-0.3441591369821846, 0.7018964015075488]
  - [-0.3441591369821846, -0.7018964015075488]
  arclength: 12.236801499999991
  newton_iterations: 2
- parameter: 20.462386832163975
  frequency_hz: 20.4623868322
  initial_state: [-0.24766464102270982, -1.134457294413321, 2.234963242291613, 0.0]
  metrics:
    stroke_amplitude_deg: 14.221502035101395
    mean_lift_N: 0.0061238058472101444
    mean_lift_gf: 0.6244544107529222
    mean_drag_N: 0.002855577393576895
    lift_to_drag: 2.1445070482013686
    lift_coefficient: 1.3719253079400415
    aero_power_W: 0.00725347765248506
    damping_power_W: 0.0
    input_power_W: 0.00725347774596666
    rotation_amplitude_deg: 64.99999789103514
    alpha_midstroke_deg: 25.000002108964868
    flip_phase_deg: 0.024512120171269143
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.40175404952900884, 0.6803047095425223]
    - [-0.40175404952900884, -0.6803047095425223]
    stable: true
    periodicity_residual: 5.177778192590251e-09
  verification: {status: verified, energy_balance_error: 1.2887831649719344e-08}
  stable: true
  collocation_multipliers:
  - [-0.40175466829393036, 0.6803042558870461]
  - [-0.40175466829393036, -0.6803042558870461]
  arclength: 12.43680149999999
  newton_iterations: 2
- parameter: 20.662025798866313
  frequency_hz: 20.6620257989
  initial_state: [-0.23757469320942884, -1.134455989319096, 2.045155496974776, 0.0]
  metrics:
    stroke_amplitude_deg: 13.638937357407848
    mean_lift_N: 0.005745288012940985
    mean_lift_gf: 0.5858563335023668
    mean_drag_N: 0.002679071628496776
    lift_to_drag: 2.1445070567839424
    lift_coefficient: 1.3725162900184888
    aero_power_W: 0.006594075871611853
    damping_power_W: 0.0
    input_power_W: 0.006594075958348333
    rotation_amplitude_deg: 64.99999775541289
    alpha_midstroke_deg: 25.0000022445871
    flip_phase_deg: -0.014142887346083611
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4542482023300011, 0.6557791888998757]
    - [-0.4542482023300011, -0.6557791888998757]
    stable: true
    periodicity_residual: 3.3846757951671227e-09
  verification: {status: verified, energy_balance_error: 1.3153697428632502e-08}
  stable: true
  collocation_multipliers:
  - [-0.4542492981586059, 0.6557799245670983]
  - [-0.4542492981586059, -0.6557799245670983]
  arclength: 12.63680149999999
  newton_iterations: 2
- parameter: 20.861723085413242
  frequency_hz: 20.8617230854
  initial_state: [-0.22832821443762302, -1.1344545233392143, 1.8805752752120866, 0.0]
  metrics:
    stroke_amplitude_deg: 13.105512865701515
    mean_lift_N: 0.0054098594119793226
    mean_lift_gf: 0.5516521352326557
    mean_drag_N: 0.0025226587031061307
    lift_to_drag: 2.144507065231695
    lift_coefficient: 1.3730620228719825
    aero_power_W: 0.006027317592500832
    damping_power_W: 0.0
    input_power_W: 0.006027317673395334
    rotation_amplitude_deg: 64.9999976194981
    alpha_midstroke_deg: 25.000002380501897
    flip_phase_deg: 0.017011698484589777
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5021261779477344, 0.6289720919621903]
    - [-0.5021261779477344, -0.6289720919621903]
    stable: true
    periodicity_residual: 9.81494332179877e-09
  verification: {status: verified, energy_balance_error: 1.3421310509571622e-08}
  stable: true
  collocation_multipliers:
  - [-0.502128551549687, 0.6289750812704032]
  - [-0.502128551549687, -0.6289750812704032]
  arclength: 12.83680149999999
  newton_iterations: 2
- parameter: 21.061466333680457
  frequency_hz: 21.0614663337
  initial_state: [-0.21980706960372295, -1.1344528842664758, 1.7365824489063544, 0.0]
  metrics:
    stroke_amplitude_deg: 12.614275518385183
    mean_lift_N: 0.005110220594592824
    mean_lift_gf: 0.5210974792200012
    mean_drag_N: 0.002382934827952489
    lift_to_drag: 2.144507073650741
    lift_coefficient: 1.3735686991832599
    aero_power_W: 0.0055354376422570685
    damping_power_W: 0.0
    input_power_W: 0.005535437718043743
    rotation_amplitude_deg: 64.99999748311292
    alpha_midstroke_deg: 25.000002516887086
    flip_phase_deg: 0.015064158425169307
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5457976971710222, 0.6003921782402725]
    - [-0.5457976971710222, -0.6003921782402725]
    stable: true
    periodicity_residual: 1.8744700315127733e-08
  verification: {status: verified, energy_balance_error: 1.3691180090764243e-08}
  stable: true
  collocation_multipliers:
  - [-0.5458030347561684, 0.6003981287306038]
  - [-0.5458030347561684, -0.6003981287306038]
  arclength: 13.036801499999989
  newton_iterations: 2
- parameter: 21.261246417653137
  frequency_hz: 21.2612464177
  initial_state: [-0.21191667211691304, -1.1344510593738308, 1.6096233526992882, 0.0]
  metrics:
    stroke_amplitude_deg: 12.159675596099733
    mean_lift_N: 0.004840701575175681
    mean_lift_gf: 0.4936141878394437
    mean_drag_N: 0.0022572560451216794
    lift_to_drag: 2.1445070822325514
    lift_coefficient: 1.3740402710192579
    aero_power_W: 0.005104958705104962
    damping_power_W: 0.0
    input_power_W: 0.005104958776386902
    rotation_amplitude_deg: 64.99999734611859
    alpha_midstroke_deg: 25.000002653881413
    flip_phase_deg: -0.01809669627439959
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5856191911489387, 0.5704469168233677]
    - [-0.5856191911489387, -0.5704469168233677]
    stable: true
    periodicity_residual: 2.6868472270505925e-08
  verification: {status: verified, energy_balance_error: 1.3963274443945924e-08}
  stable: true
  collocation_multipliers:
  - [-0.5856223588492695, 0.5704501557283701]
  - [-0.5856223588492695, -0.5704501557283701]
  arclength: 13.236801499999988
  newton_iterations: 2
- parameter: 21.46105644869652
  frequency_hz: 21.4610564487
  initial_state: [-0.2045799965167394, -1.1344490354047638, 1.496925276524857, 0.0]
  metrics:
    stroke_amplitude_deg: 11.737196905896132
    mean_lift_N: 0.004596817079892411
    mean_lift_gf: 0.46874489044601475
    mean_drag_N: 0.0021435308372493704
    lift_to_drag: 2.144507090829239
    lift_coefficient: 1.374481246845966
    aero_power_W: 0.004725458112365739
    damping_power_W: 0.0
    input_power_W: 0.0047254581796428155
    rotation_amplitude_deg: 64.99999720840394
    alpha_midstroke_deg: 25.00000279159606
    flip_phase_deg: 0.016668845788422683
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6218994039617938, 0.5394656970048225]
    - [-0.6218994039617938, -0.5394656970048225]
    stable: true
    periodicity_residual: 2.49574813259062e-08
  verification: {status: verified, energy_balance_error: 1.4237154094581904e-08}
  stable: true
  collocation_multipliers:
  - [-0.6218995813249483, 0.5394652959020765]
  - [-0.6218995813249483, -0.5394652959020765]
  arclength: 13.436801499999987
  newton_iterations: 2
- parameter: 21.66089112825252
  frequency_hz: 21.6608911283
  initial_state: [-0.1977333961039396, -1.134446798549098, 1.3962893880483813, 0.0]
  metrics:
    stroke_amplitude_deg: 11.343118597534941
    mean_lift_N: 0.004374962796409751
    mean_lift_gf: 0.44612204946742784
    mean_drag_N: 0.0020400784858647693
    lift_to_drag: 2.1445070994684046
    lift_coefficient: 1.3748944240247851
    aero_power_W: 0.004388740887084698
    damping_power_W: 0.0
    input_power_W: 0.004388740950778876
    rotation_amplitude_deg: 64.99999706988163
    alpha_midstroke_deg: 25.000002930118363
    flip_phase_deg: -0.01413622458589203
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6549138555292585, 0.5077192185098585]
    - [-0.6549138555292585, -0.5077192185098585]
    stable: true
    periodicity_residual: 2.1012521472456866e-08
  verification: {status: verified, energy_balance_error: 1.4513086809667103e-08}
  stable: true
  collocation_multipliers:
  - [-0.6549118227547895, 0.5077163589241631]
  - [-0.6549118227547895, -0.5077163589241631]
  arclength: 13.636801499999986
  newton_iterations: 2
- parameter: 21.860746314567994
  frequency_hz: 21.8607463146
  initial_state: [-0.1913236260889601, -1.1344443344365813, 1.3059479843122057, 0.0]
  metrics:
    stroke_amplitude_deg: 10.974327352691867
    mean_lift_N: 0.004172203154634062
    mean_lift_gf: 0.4254463200618011
    mean_drag_N: 0.0019455301121393245
    lift_to_drag: 2.1445071081661466
    lift_coefficient: 1.375283486045283
    aero_power_W: 0.004088271024856887
    damping_power_W: 0.0
    input_power_W: 0.004088271085327701
    rotation_amplitude_deg: 64.99999693047805
    alpha_midstroke_deg: 25.00000306952196
    flip_phase_deg: -0.017725147765413396
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6849090048232922, 0.4754304980949524]
    - [-0.6849090048232922, -0.4754304980949524]
    stable: true
    periodicity_residual: 1.5428103112686385e-08
  verification: {status: verified, energy_balance_error: 1.4791292665742021e-08}
  stable: true
  collocation_multipliers:
  - [-0.6849046182571483, 0.47542675533505124]
  - [-0.6849046182571483, -0.47542675533505124]
  arclength: 13.836801499999986
  newton_iterations: 2
- parameter: 22.060618724029766
  frequency_hz: 22.060618724
  initial_state: [-0.18530565763225776, -1.1344416281254444, 1.2244626084786578, 0.0]
  metrics:
    stroke_amplitude_deg: 10.628199254129207
    mean_lift_N: 0.003986118779176418
    mean_lift_gf: 0.40647099459819797
    mean_drag_N: 0.0018587575428001526
    lift_to_drag: 2.1445071169268646
    lift_coefficient: 1.3756503208239255
    aero_power_W: 0.0038187697265702845
    damping_power_W: 0.0
    input_power_W: 0.0038187697841267146
    rotation_amplitude_deg: 64.99999679013291
    alpha_midstroke_deg: 25.00000320986709
    flip_phase_deg: -0.0077452389974777495
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7121041176795494, 0.4427864481942321]
    - [-0.7121041176795494, -0.4427864481942321]
    stable: true
    periodicity_residual: 9.880332399847299e-09
  verification: {status: verified, energy_balance_error: 1.5071982172718636e-08}
  stable: true
  collocation_multipliers:
  - [-0.71209894038408, 0.44278262624588666]
  - [-0.71209894038408, -0.44278262624588666]
  arclength: 14.036801499999985
  newton_iterations: 2
- parameter: 22.26050572072563
  frequency_hz: 22.2605057207
  initial_state: [-0.17964104475186787, -1.1344386640904809, 1.1506500790077425, 0.0]
  metrics:
    stroke_amplitude_deg: 10.302495983854431
    mean_lift_N: 0.0038146947558013724
    mean_lift_gf: 0.38899060900525384
    mean_drag_N: 0.0017788212079085034
    lift_to_drag: 2.144507125753578
    lift_coefficient: 1.3759967324511915
    aero_power_W: 0.0035759258631707174
    damping_power_W: 0.0
    input_power_W: 0.0035759259180801503
    rotation_amplitude_deg: 64.99999664879626
    alpha_midstroke_deg: 25.00000335120374
    flip_phase_deg: -0.003380336996199087
    flip_duration: .nan
    floquet_multipliers:
    - [-0.736700996944236, 0.40994398590917835]
    - [-0.736700996944236, -0.40994398590917835]
    stable: true
    periodicity_residual: 5.281408378956674e-09
  verification: {status: verified, energy_balance_error: 1.5355304936740988e-08}
  stable: true
  collocation_multipliers:
  - [-0.7366949004269401, 0.40993989225024546]
  - [-0.7366949004269401, -0.40993989225024546]
  arclength: 14.236801499999984
  newton_iterations: 2
- parameter: 22.46040516515149
  frequency_hz: 22.4604051652
  initial_state: [-0.17429668309946, -1.1344354262111176, 1.0835278237979171, 0.0]
  metrics:
    stroke_amplitude_deg: 9.995291845608524
    mean_lift_N: 0.0036562373223782063
    mean_lift_gf: 0.3728324476124065
    mean_drag_N: 0.0017049312932116531
    lift_to_drag: 2.144507134648689
    lift_coefficient: 1.3763244262564205
    aero_power_W: 0.003356183468282266
    damping_power_W: 0.0
    input_power_W: 0.0033561835207773245
    rotation_amplitude_deg: 64.99999650642854
    alpha_midstroke_deg: 25.000003493571462
    flip_phase_deg: -0.004709834022484809
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7588812137006065, 0.37703349886617354]
    - [-0.7588812137006065, -0.37703349886617354]
    stable: true
    periodicity_residual: 3.849372316715114e-09
  verification: {status: verified, energy_balance_error: 1.5641295633047238e-08}
  stable: true
  collocation_multipliers:
  - [-0.7588746662503466, 0.3770296808145388]
  - [-0.7588746662503466, -0.3770296808145388]
  arclength: 14.436801499999984
  newton_iterations: 2
- parameter: 22.660315303474412
  frequency_hz: 22.6603153035
  initial_state: [-0.1692438518594252, -1.1344318977594385, 1.0222728268136925, 0.0]
  metrics:
    stroke_amplitude_deg: 9.704917477745585
    mean_lift_N: 0.003509310756022872
    mean_lift_gf: 0.35785010742943535
    mean_drag_N: 0.0016364183101337543
    lift_to_drag: 2.1445071436141747
    lift_coefficient: 1.376635002953946
    aero_power_W: 0.0031565831996099936
    damping_power_W: 0.0
    input_power_W: 0.0031565832498945544
    rotation_amplitude_deg: 64.99999636299263
    alpha_midstroke_deg: 25.000003637007378
    flip_phase_deg: -0.010935518712764207
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7788115201024142, 0.3441661457804663]
    - [-0.7788115201024142, -0.3441661457804663]
    stable: true
    periodicity_residual: 5.834625897576208e-09
  verification: {status: verified, energy_balance_error: 1.5930060075280057e-08}
  stable: true
  collocation_multipliers:
  - [-0.7788048028830024, 0.344162574307539]
  - [-0.7788048028830024, -0.344162574307539]
  arclength: 14.636801499999983
  newton_iterations: 2
- parameter: 22.860234685174294
  frequency_hz: 22.8602346852
  initial_state: [-0.1644574639177364, -1.1344280613881519, 0.9661903521468199, 0.0]
  metrics:
    stroke_amplitude_deg: 9.429915835219068
    mean_lift_N: 0.0033726888759118374
    mean_lift_gf: 0.34391855280976047
    mean_drag_N: 0.0015727104811664987
    lift_to_drag: 2.14450715265169
    lift_coefficient: 1.3769299582077437
    aero_power_W: 0.002974642325725439
    damping_power_W: 0.0
    input_power_W: 0.0029746423739790795
    rotation_amplitude_deg: 64.99999621845866
    alpha_midstroke_deg: 25.000003781541338
    flip_phase_deg: -0.01967273876863059
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7966443461441612, 0.31143500815089437]
    - [-0.7966443461441612, -0.31143500815089437]
    stable: true
    periodicity_residual: 1.1640135816945758e-08
  verification: {status: verified, energy_balance_error: 1.622166116122748e-08}
  stable: true
  collocation_multipliers:
  - [-0.7966381794978277, 0.31143198319247106]
  - [-0.7966381794978277, -0.31143198319247106]
  arclength: 14.836801499999982
  newton_iterations: 2
- parameter: 23.06016210090673
  frequency_hz: 23.0601621009
  initial_state: [-0.1599154717210452, -1.1344238991184756, 0.9146898078410979, 0.0]
  metrics:
    stroke_amplitude_deg: 9.169007336966994
    mean_lift_N: 0.0032453172982836523
    mean_lift_gf: 0.3309302665317567
    mean_drag_N: 0.0015133161390872864
    lift_to_drag: 2.1445071617626263
    lift_coefficient: 1.377210685543351
    aero_power_W: 0.002808262677407575
    damping_power_W: 0.0
    input_power_W: 0.0028082627237890835
    rotation_amplitude_deg: 64.99999607280185
    alpha_midstroke_deg: 25.000003927198147
    flip_phase_deg: -0.008585359181161972
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8125213025498402, 0.27891927253751436]
    - [-0.8125213025498402, -0.27891927253751436]
    stable: true
    periodicity_residual: 1.2716780764884021e-08
  verification: {status: verified, energy_balance_error: 1.6516085923893036e-08}
  stable: true
  collocation_multipliers:
  - [-0.8125155449450637, 0.27891685881067435]
  - [-0.8125155449450637, -0.27891685881067435]
  arclength: 15.036801499999982
  newton_iterations: 2
- parameter: 23.260096535011574
  frequency_hz: 23.260096535
  initial_state: [-0.15559839121554264, -1.1344193923279484, 0.8672659014293386, 0.0]
  metrics:
    stroke_amplitude_deg: 8.92106195995893
    mean_lift_N: 0.0031262837190890935
    mean_lift_gf: 0.3187922194724084
    mean_drag_N: 0.0014578098695314013
    lift_to_drag: 2.1445071709481613
    lift_coefficient: 1.3774784809961107
    aero_power_W: 0.0026556592053990176
    damping_power_W: 0.0
    input_power_W: 0.0026556592500496107
    rotation_amplitude_deg: 64.9999959260013
    alpha_midstroke_deg: 25.000004073998696
    flip_phase_deg: 0.019558301253075238
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.826571959714598, 0.24668586672207718]
    - [-0.826571959714598, -0.24668586672207718]
    stable: true
    periodicity_residual: 1.578466032336628e-08
  verification: {status: verified, energy_balance_error: 1.6813374350593402e-08}
  stable: true
  collocation_multipliers:
  - [-0.8265668458696788, 0.24668389974513463]
  - [-0.8265668458696788, -0.24668389974513463]
  arclength: 15.23680149999998
  newton_iterations: 2
- parameter: 23.46003712878652
  frequency_hz: 23.4600371288
  initial_state: [-0.1514889165188556, -1.1344145217381472, 0.8234837705676253, 0.0]
  metrics:
    stroke_amplitude_deg: 8.685076667621384
    mean_lift_N: 0.0030147942707366582
    mean_lift_gf: 0.307423459666314
    mean_drag_N: 0.0014058214859613732
    lift_to_drag: 2.14450718020929
    lift_coefficient: 1.3777345487625978
    aero_power_W: 0.002515303930763678
    damping_power_W: 0.0
    input_power_W: 0.0025153039738094567
    rotation_amplitude_deg: 64.99999577803635
    alpha_midstroke_deg: 25.000004221963646
    flip_phase_deg: 0.00014772772706435306
    flip_duration: .nan
    floquet_multipliers:
    - [-0.838916826155353, 0.21479077703330288]
    - [-0.838916826155353, -0.21479077703330288]
    stable: true
    periodicity_residual: 1.7512559775917207e-08
  verification: {status: verified, energy_balance_error: 1.711354937424812e-08}
  stable: true
  collocation_multipliers:
  - [-0.8389123419762143, 0.21478936432763365]
  - [-0.8389123419762143, -0.21478936432763365]
  arclength: 15.43680149999998
  newton_iterations: 2
- parameter: 23.659983151780185
  frequency_hz: 23.6599831518
  initial_state: [-0.1475716051443106, -1.1344092674023194, 0.7829671364683733, 0.0]
  metrics:
    stroke_amplitude_deg: 8.460164345979159
    mean_lift_N: 0.002910154530941018
    mean_lift_gf: 0.2967531757471734
    mean_drag_N: 0.0013570271739475716
    lift_to_drag: 2.144507189546855
    lift_coefficient: 1.3779776088607227
    aero_power_W: 0.0023858815365935594
    damping_power_W: 0.0
    input_power_W: 0.0023858815781477223
    rotation_amplitude_deg: 64.99999562889138
    alpha_midstroke_deg: 25.00000437110862
    flip_phase_deg: -0.020295957978001357
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8496672043662999, 0.18328153339878106]
    - [-0.8496672043662999, -0.18328153339878106]
    stable: true
    periodicity_residual: 1.3755052231012773e-08
  verification: {status: verified, energy_balance_error: 1.7416691284688456e-08}
  stable: true
  collocation_multipliers:
  - [-0.8496635592811888, 0.18328057290500135]
  - [-0.8496635592811888, -0.18328057290500135]
  arclength: 15.63680149999998
  newton_iterations: 2
- parameter: 23.85993397913287
  frequency_hz: 23.8599339791
  initial_state: [-0.14383261868297884, -1.1344036086929252, 0.7453887817860748, 0.0]
  metrics:
    stroke_amplitude_deg: 8.245516986557902
    mean_lift_N: 0.0028117541343178182
    mean_lift_gf: 0.28671912776715985
    mean_drag_N: 0.0013111423154370193
    lift_to_drag: 2.1445071989615614
    lift_coefficient: 1.3782108254646424
    aero_power_W: 0.0022662538642886513
    damping_power_W: 0.0
    input_power_W: 0.002266253904452816
    rotation_amplitude_deg: 64.99999547855276
    alpha_midstroke_deg: 25.000004521447234
    flip_phase_deg: 0.01998754949600845
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8589272237962142, 0.15219787719013558]
    - [-0.8589272237962142, -0.15219787719013558]
    stable: true
    periodicity_residual: 1.2082108965827642e-08
  verification: {status: verified, energy_balance_error: 1.7722711674115264e-08}
  stable: true
  collocation_multipliers:
  - [-0.8589241123624127, 0.15219716289292995]
  - [-0.8589241123624127, -0.15219716289292995]
  arclength: 15.836801499999979
  newton_iterations: 2
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610876, -1.1343993925842326, 0.7206608139010985, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129282
    mean_lift_N: 0.0027462503098209623
    mean_lift_gf: 0.2800395965820094
    mean_drag_N: 0.0012805973804359938
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.378368307099873
    aero_power_W: 0.0021877537478277556
    damping_power_W: 0.0
    input_power_W: 0.0021877537870734773
    rotation_amplitude_deg: 64.99999537252621
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.017617545889226562
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8645769873420608, 0.13069521144751775]
    - [-0.8645769873420608, -0.13069521144751775]
    stable: true
    periodicity_residual: 1.7626571516281946e-08
  verification: {status: verified, energy_balance_error: 1.7938820136753458e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751712923604, 0.1306948527648749]
  - [-0.8645751712923604, -0.1306948527648749]
  arclength: 15.976900436434365
  newton_iterations: 2
