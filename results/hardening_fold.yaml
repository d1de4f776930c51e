format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: 'branch traced from 12 to 24: 86 points (86 verified), 2 folds', code: complete}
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
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 100, degree: 3, scheme: radau}
  start_orbit:
    ipopt_status: Solve_Succeeded
    iterations: 3
    solve_time_s: 0.008385987999645295
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.14573457000005874
  continuation: {corrector: Newton (condensed collocation), time_s: 0.1727153449992329, jacobian_evaluations: 325,
    rejected_steps: 1, points: 86, continuation_time_s: 0.19464679600059753, start_time_s: 0.14573457000005874,
    verification_time_s: 1.2455097580004804, total_time_s: 1.5858911240011366}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.4296390599993174
  wall_time_s: 2.017836390999946
  date: '2026-12-14T03:08:16Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 86
  special_points:
  - kind: fold
    parameter: 19.850609463139435
    frequency_hz: 19.8506094631
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: true
    stroke_amplitude_deg: 76.24173328374397
    mean_lift_gf: 16.532868136449867
    aero_power_W: 0.9712803569645629
    collocation_multipliers:
    - [1.000000000000011, 0.0]
    - [0.0799430798439047, 0.0]
    floquet_multipliers:
    - [0.0799456760996119, 0.0]
    - [1.0000216790852485, 0.0]
    periodicity_residual: 5.351256941008222e-07
  - kind: fold
    parameter: 18.552229383294307
    frequency_hz: 18.5522293833
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: true
    stroke_amplitude_deg: 32.22448682064678
    mean_lift_gf: 2.6062531375713163
    aero_power_W: 0.061224666776803
    collocation_multipliers:
    - [1.0000000000004257, 0.0]
    - [0.34375295802786354, 0.0]
    floquet_multipliers:
    - [0.34375536640442994, 0.0]
    - [1.0000171415445747, 0.0]
    periodicity_residual: 1.5016772135398634e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25294480978724, parameter: 16.390356700402844, frequency_hz: 16.39035670043519,
      stable: true}
    mean_lift: {value_gf: 22.563529793141853, parameter: 18.65158954369202, frequency_hz: 18.651589543704816,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139435, sweep: increasing, from_stroke_amplitude_deg: 76.24173328374397,
    to_stroke_amplitude_deg: 16.43844083085725}
  - {direction: up, parameter: 18.552229383294307, sweep: decreasing, from_stroke_amplitude_deg: 32.22448682064678,
    to_stroke_amplitude_deg: 95.220688267891}
  hysteresis_band: [18.552229383294307, 19.850609463139435]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128406, -1.134464007689319, 74.13498930682461, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409618
    mean_lift_N: 0.08172624919103945
    mean_lift_gf: 8.333758132597723
    mean_drag_N: 0.03810957569981912
    lift_to_drag: 2.144506930089682
    lift_coefficient: 1.3520910767991212
    aero_power_W: 0.34994512540877026
    damping_power_W: 0.0
    input_power_W: 0.3499451284297929
    rotation_amplitude_deg: 64.99999984172744
    alpha_midstroke_deg: 25.000000158272552
    flip_phase_deg: -0.01613128060842437
    flip_duration: .nan
    floquet_multipliers:
    - [-0.1016195422027783, 0.20407137704428474]
    - [-0.1016195422027783, -0.20407137704428474]
    stable: true
    periodicity_residual: 2.4366527078944652e-08
  verification: {status: verified, energy_balance_error: 8.632846720326284e-09}
  stable: true
  collocation_multipliers:
  - [-0.10161457927079418, 0.20406672274852694]
  - [-0.10161457927079418, -0.20406672274852694]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957442, -1.134464007817954, 74.92831473669314, 0.0]
  metrics:
    stroke_amplitude_deg: 89.44765391804114
    mean_lift_N: 0.08276880599923048
    mean_lift_gf: 8.440069340624014
    mean_drag_N: 0.03859572792354024
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.3519591114803122
    aero_power_W: 0.3566394752210767
    damping_power_W: 0.0
    input_power_W: 0.3566394783244936
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261947
    flip_phase_deg: -0.033068794972319376
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922273158724677, 0.2043717121723623]
    - [-0.09922273158724677, -0.2043717121723623]
    stable: true
    periodicity_residual: 9.31440757859411e-09
  verification: {status: verified, energy_balance_error: 8.701832245051104e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427351599009, 0.20437329032059978]
  - [-0.09922427351599009, -0.20437329032059978]
  arclength: 0.05
  newton_iterations: 3
- parameter: 12.111917273110867
  frequency_hz: 12.1119172731
  initial_state: [1.1237966977244056, -1.1344640079792554, 75.96005751063778, 0.0]
  metrics:
    stroke_amplitude_deg: 89.71616915946454
    mean_lift_N: 0.0841326211592587
    mean_lift_gf: 8.5791397836426
    mean_drag_N: 0.039231685376970554
    lift_to_drag: 2.1445069298156
    lift_coefficient: 1.3517916417296547
    aero_power_W: 0.36546035669065946
    damping_power_W: 0.0
    input_power_W: 0.3654603599035879
    rotation_amplitude_deg: 64.99999984629378
    alpha_midstroke_deg: 25.000000153706218
    flip_phase_deg: -0.03611669416092772
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09611991262637484, 0.2047356522868483]
    - [-0.09611991262637484, -0.2047356522868483]
    stable: true
    periodicity_residual: 2.1820836379169624e-07
  verification: {status: verified, energy_balance_error: 8.79145531449838e-09}
  stable: true
  collocation_multipliers:
  - [-0.096129910419015, 0.20474410350152664]
  - [-0.096129910419015, -0.20474410350152664]
  arclength: 0.115
  newton_iterations: 3
- parameter: 12.194129090663667
  frequency_hz: 12.1941290907
  initial_state: [1.1178889405504415, -1.1344640081794461, 77.30185147544837, 0.0]
  metrics:
    stroke_amplitude_deg: 90.05975139039012
    mean_lift_N: 0.08591962591780429
    mean_lift_gf: 8.761363556138365
    mean_drag_N: 0.040064979381038396
    lift_to_drag: 2.144506929622122
    lift_coefficient: 1.3515803980319954
    aero_power_W: 0.3771266488744459
    damping_power_W: 0.0
    input_power_W: 0.37712665222194075
    rotation_amplitude_deg: 64.9999998495206
    alpha_midstroke_deg: 25.00000015047939
    flip_phase_deg: 0.0028053172904020057
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09210846473695204, 0.20516480731644823]
    - [-0.09210846473695204, -0.20516480731644823]
    stable: true
    periodicity_residual: 3.7606122611881644e-08
  verification: {status: verified, energy_balance_error: 8.876314673486814e-09}
  stable: true
  collocation_multipliers:
  - [-0.09209339864169297, 0.2051503871643474]
  - [-0.09209339864169297, -0.2051503871643474]
  arclength: 0.1995
  newton_iterations: 3
- parameter: 12.300974594028768
  frequency_hz: 12.300974594
  initial_state: [1.1098462019787119, -1.1344640084246953, 79.04682129863187, 0.0]
  metrics:
    stroke_amplitude_deg: 90.49729787420591
    mean_lift_N: 0.08826602901188667
    mean_lift_gf: 9.000630083860102
    mean_drag_N: 0.04115912511292767
    lift_to_drag: 2.144506929379876
    lift_coefficient: 1.3513128070616962
    aero_power_W: 0.39262962460645406
    damping_power_W: 0.0
    input_power_W: 0.3926296281111043
    rotation_amplitude_deg: 64.99999985356055
    alpha_midstroke_deg: 25.00000014643945
    flip_phase_deg: 0.03669253669943894
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.08692910765027628, 0.2056499110081002]
    - [-0.08692910765027628, -0.2056499110081002]
    stable: true
    periodicity_residual: 4.584223846337623e-07
  verification: {status: verified, energy_balance_error: 8.926097232004122e-09}
  stable: true
  collocation_multipliers:
  - [-0.08693074330928041, 0.20565344363508198]
  - [-0.08693074330928041, -0.20565344363508198]
  arclength: 0.30935
  newton_iterations: 3
- parameter: 12.439821777267714
  frequency_hz: 12.4398217773
  initial_state: [1.0987843920013898, -1.1344640087202928, 81.31586483833247, 0.0]
  metrics:
    stroke_amplitude_deg: 91.05065387289254
    mean_lift_N: 0.09135480224309686
    mean_lift_gf: 9.315597298067827
    mean_drag_N: 0.04259944372494507
    lift_to_drag: 2.144506929079968
    lift_coefficient: 1.3509817997067448
    aero_power_W: 0.4133530312316078
    damping_power_W: 0.0
    input_power_W: 0.413353034948256
    rotation_amplitude_deg: 64.99999985856452
    alpha_midstroke_deg: 25.00000014143547
    flip_phase_deg: 0.036412555351610754
    flip_duration: .nan
    floquet_multipliers:
    - [-0.08025302995774969, 0.20616092824853693]
    - [-0.08025302995774969, -0.20616092824853693]
    stable: true
    periodicity_residual: 2.331097543967456e-07
  verification: {status: verified, energy_balance_error: 8.991462119952822e-09}
  stable: true
  collocation_multipliers:
  - [-0.08024862245348084, 0.20615545293291535]
  - [-0.08024862245348084, -0.20615545293291535]
  arclength: 0.45215500000000003
  newton_iterations: 3
- parameter: 12.620233611348768
  frequency_hz: 12.6202336113
  initial_state: [1.0833898917832883, -1.1344640090694162, 84.26532620246346, 0.0]
  metrics:
    stroke_amplitude_deg: 91.74389713628898
    mean_lift_N: 0.09543227423304534
    mean_lift_gf: 9.731383727679212
    mean_drag_N: 0.044500800139771333
    lift_to_drag: 2.144506928713748
    lift_coefficient: 1.3505749420701418
    aero_power_W: 0.4412492684844145
    damping_power_W: 0.0
    input_power_W: 0.44124927255302376
    rotation_amplitude_deg: 64.99999986467681
    alpha_midstroke_deg: 25.000000135323198
    flip_phase_deg: -0.020347540424746995
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07166255099515118, 0.20662976246655798]
    - [-0.07166255099515118, -0.20662976246655798]
    stable: true
    periodicity_residual: 2.460998104758438e-07
  verification: {status: verified, energy_balance_error: 9.22065946822766e-09}
  stable: true
  collocation_multipliers:
  - [-0.07167095553484776, 0.2066377740419982]
  - [-0.07167095553484776, -0.2066377740419982]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 12.814475344146308
  frequency_hz: 12.8144753441
  initial_state: [1.0655398196049337, -1.1344640094065221, 87.44098400672618, 0.0]
  metrics:
    stroke_amplitude_deg: 92.45775194098793
    mean_lift_N: 0.09989931994456833
    mean_lift_gf: 10.186895621294562
    mean_drag_N: 0.04658381776438228
    lift_to_drag: 2.1445069283469245
    lift_coefficient: 1.3501648087093503
    aero_power_W: 0.47250117993239826
    damping_power_W: 0.0
    input_power_W: 0.47250118434167415
    rotation_amplitude_deg: 64.99999987080261
    alpha_midstroke_deg: 25.000000129197385
    flip_phase_deg: 0.028621733336730522
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06250884792126711, 0.20689586771284074]
    - [-0.06250884792126711, -0.20689586771284074]
    stable: true
    periodicity_residual: 4.6102817531011606e-07
  verification: {status: verified, energy_balance_error: 9.331777432460126e-09}
  stable: true
  collocation_multipliers:
  - [-0.06251475341534153, 0.206904789485046]
  - [-0.06251475341534153, -0.206904789485046]
  arclength: 0.8378015000000001
  newton_iterations: 3
- parameter: 13.008587354757712
  frequency_hz: 13.0085873548
  initial_state: [1.0463966668300044, -1.1344640097085228, 90.61344563272864, 0.0]
  metrics:
    stroke_amplitude_deg: 93.13746478977926
    mean_lift_N: 0.10443851288127406
    mean_lift_gf: 10.649764484433936
    mean_drag_N: 0.048700478192611245
    lift_to_drag: 2.1445069280062903
    lift_coefficient: 1.3497836108040968
    aero_power_W: 0.5049812842303825
    damping_power_W: 0.0
    input_power_W: 0.5049812890042005
    rotation_amplitude_deg: 64.99999987649223
    alpha_midstroke_deg: 25.00000012350778
    flip_phase_deg: -0.002364267212122497
    flip_duration: .nan
    floquet_multipliers:
    - [-0.05344649872029117, 0.20692099365573655]
    - [-0.05344649872029117, -0.20692099365573655]
    stable: true
    periodicity_residual: 2.2365710406547727e-08
  verification: {status: verified, energy_balance_error: 9.45345522995078e-09}
  stable: true
  collocation_multipliers:
  - [-0.05344239560050404, 0.20691602252094982]
  - [-0.05344239560050404, -0.20691602252094982]
  arclength: 1.0378015
  newton_iterations: 3
- parameter: 13.202564373537301
  frequency_hz: 13.2025643735
  initial_state: [1.025976841642253, -1.134464009980041, 93.78152119904135, 0.0]
  metrics:
    stroke_amplitude_deg: 93.78304421810623
    mean_lift_N: 0.10904399601830045
    mean_lift_gf: 11.119393066776162
    mean_drag_N: 0.05084805024891023
    lift_to_drag: 2.14450692768967
    lift_coefficient: 1.3494260511941019
    aero_power_W: 0.5386645364994072
    damping_power_W: 0.0
    input_power_W: 0.5386645417049258
    rotation_amplitude_deg: 64.99999988178139
    alpha_midstroke_deg: 25.00000011821861
    flip_phase_deg: -0.024039807742613214
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04446240897858226, 0.20671060561514326]
    - [-0.04446240897858226, -0.20671060561514326]
    stable: true
    periodicity_residual: 4.9148458263066257e-08
  verification: {status: verified, energy_balance_error: 9.663748548021281e-09}
  stable: true
  collocation_multipliers:
  - [-0.04444867102922728, 0.20669317835274315]
  - [-0.04444867102922728, -0.20669317835274315]
  arclength: 1.2378015
  newton_iterations: 3
- parameter: 13.396400018028553
  frequency_hz: 13.396400018
  initial_state: [1.0042957083100021, -1.134464010225001, 96.94446994988634, 0.0]
  metrics:
    stroke_amplitude_deg: 94.39438164143766
    mean_lift_N: 0.11370979498527017
    mean_lift_gf: 11.595172152087631
    mean_drag_N: 0.05302374803861994
    lift_to_drag: 2.1445069273950503
    lift_coefficient: 1.3490931641179664
    aero_power_W: 0.5735217690813166
    damping_power_W: 0.0
    input_power_W: 0.5735217746418163
    rotation_amplitude_deg: 64.99999988670295
    alpha_midstroke_deg: 25.000000113297055
    flip_phase_deg: -0.03525070203843461
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03554365023937102, 0.20626798135094973]
    - [-0.03554365023937102, -0.20626798135094973]
    stable: true
    periodicity_residual: 2.939162436590042e-07
  verification: {status: verified, energy_balance_error: 9.695359397301622e-09}
  stable: true
  collocation_multipliers:
  - [-0.03554728122238027, 0.2062718835881362]
  - [-0.03554728122238027, -0.2062718835881362]
  arclength: 1.4378015
  newton_iterations: 3
- parameter: 13.590088116488916
  frequency_hz: 13.5900881165
  initial_state: [0.9813664129211692, -1.1344640104467285, 100.10170384864603, 0.0]
  metrics:
    stroke_amplitude_deg: 94.9714058168324
    mean_lift_N: 0.11842934065668273
    mean_lift_gf: 12.07643187599055
    mean_drag_N: 0.055224508328261805
    lift_to_drag: 2.144506927118717
    lift_coefficient: 1.3487815103369447
    aero_power_W: 0.6095151064868793
    damping_power_W: 0.0
    input_power_W: 0.6095151125215738
    rotation_amplitude_deg: 64.99999989128607
    alpha_midstroke_deg: 25.000000108713937
    flip_phase_deg: -0.03633519941265845
    flip_duration: .nan
    floquet_multipliers:
    - [-0.02667556504360849, 0.20559262805918094]
    - [-0.02667556504360849, -0.20559262805918094]
    stable: true
    periodicity_residual: 1.9179959644357043e-07
  verification: {status: verified, energy_balance_error: 9.9008117877252e-09}
  stable: true
  collocation_multipliers:
  - [-0.026687842353889983, 0.20560978063211285]
  - [-0.026687842353889983, -0.20560978063211285]
  arclength: 1.6378015
  newton_iterations: 3
- parameter: 13.783621767853736
  frequency_hz: 13.7836217679
  initial_state: [0.9571996909979423, -1.1344640106480623, 103.25290325872915, 0.0]
  metrics:
    stroke_amplitude_deg: 95.51392298595222
    mean_lift_N: 0.12319563692676419
    mean_lift_gf: 12.562458834236379
    mean_drag_N: 0.05744706877998646
    lift_to_drag: 2.1445069268648806
    lift_coefficient: 1.3484903345511798
    aero_power_W: 0.6465996770784077
    damping_power_W: 0.0
    input_power_W: 0.6465996835374959
    rotation_amplitude_deg: 64.9999998955571
    alpha_midstroke_deg: 25.0000001044429
    flip_phase_deg: -0.027810852552646727
    flip_duration: .nan
    floquet_multipliers:
    - [-0.017845944817575916, 0.2046843263647108]
    - [-0.017845944817575916, -0.2046843263647108]
    stable: true
    periodicity_residual: 5.462878592124178e-07
  verification: {status: verified, energy_balance_error: 9.989315364158544e-09}
  stable: true
  collocation_multipliers:
  - [-0.017847619133921726, 0.20468980919943902]
  - [-0.017847619133921726, -0.20468980919943902]
  arclength: 1.8378014999999999
  newton_iterations: 3
- parameter: 13.976992997618053
  frequency_hz: 13.9769929976
  initial_state: [0.931804703477131, -1.134464010831439, 106.3980816025976, 0.0]
  metrics:
    stroke_amplitude_deg: 96.02182220107771
    mean_lift_N: 0.12800151739715712
    mean_lift_gf: 13.052522257565746
    mean_drag_N: 0.059688087647508305
    lift_to_drag: 2.1445069266262644
    lift_coefficient: 1.3482185784604506
    aero_power_W: 0.6847252506940408
    damping_power_W: 0.0
    input_power_W: 0.6847252575910867
    rotation_amplitude_deg: 64.99999989954019
    alpha_midstroke_deg: 25.000000100459815
    flip_phase_deg: -0.006759267770334582
    flip_duration: .nan
    floquet_multipliers:
    - [-0.009040804408362312, 0.20353837728677207]
    - [-0.009040804408362312, -0.20353837728677207]
    stable: true
    periodicity_residual: 3.1276356465192185e-08
  verification: {status: verified, energy_balance_error: 1.0072720201146711e-08}
  stable: true
  collocation_multipliers:
  - [-0.009037380381018943, 0.20353271312826748]
  - [-0.009037380381018943, -0.20353271312826748]
  arclength: 2.0378015
  newton_iterations: 3
- parameter: 14.170194351947057
  frequency_hz: 14.1701943519
  initial_state: [0.9051871722485614, -1.1344640109989357, 109.53713935432259, 0.0]
  metrics:
    stroke_amplitude_deg: 96.49483987878688
    mean_lift_N: 0.13283879353605269
    mean_lift_gf: 13.545787148114053
    mean_drag_N: 0.06194374655568563
    lift_to_drag: 2.1445069264035306
    lift_coefficient: 1.3479621586713122
    aero_power_W: 0.7238285380700388
    damping_power_W: 0.0
    input_power_W: 0.7238285454918841
    rotation_amplitude_deg: 64.99999990325648
    alpha_midstroke_deg: 25.000000096743527
    flip_phase_deg: 0.026509273934290308
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0002460694036165341, 0.2021486579140299]
    - [-0.0002460694036165341, -0.2021486579140299]
    stable: true
    periodicity_residual: 1.1602404350724231e-07
  verification: {status: verified, energy_balance_error: 1.0253595836660032e-08}
  stable: true
  collocation_multipliers:
  - [-0.00023444250595510557, 0.20212853715931844]
  - [-0.00023444250595510557, -0.20212853715931844]
  arclength: 2.2378015
  newton_iterations: 3
- parameter: 14.363216677503344
  frequency_hz: 14.3632166775
  initial_state: [0.8773507330889365, -1.134464011152353, 112.67030417274296, 0.0]
  metrics:
    stroke_amplitude_deg: 96.93261319561671
    mean_lift_N: 0.1376991352947521
    mean_lift_gf: 14.04140407731
    mean_drag_N: 0.06421016113901774
    lift_to_drag: 2.144506926195491
    lift_coefficient: 1.3477226213113391
    aero_power_W: 0.7638410172591961
    damping_power_W: 0.0
    input_power_W: 0.7638410250889116
    rotation_amplitude_deg: 64.9999999067255
    alpha_midstroke_deg: 25.000000093274497
    flip_phase_deg: -0.01686514248434046
    flip_duration: .nan
    floquet_multipliers:
    - [0.008552680955902461, 0.20050546437544728]
    - [0.008552680955902461, -0.20050546437544728]
    stable: true
    periodicity_residual: 3.529195504661359e-07
  verification: {status: verified, energy_balance_error: 1.0250451711038953e-08}
  stable: true
  collocation_multipliers:
  - [0.008552237078208007, 0.2005044410853859]
  - [0.008552237078208007, -0.2005044410853859]
  arclength: 2.4378015000000004
  newton_iterations: 3
- parameter: 14.556050846538062
  frequency_hz: 14.5560508465
  initial_state: [0.8482964367394181, -1.1344640112932376, 115.79770088845092, 0.0]
  metrics:
    stroke_amplitude_deg: 97.33482015222674
    mean_lift_N: 0.14257338621183324
    mean_lift_gf: 14.538439345937016
    mean_drag_N: 0.06648306166942185
    lift_to_drag: 2.1445069260010974
    lift_coefficient: 1.3474958806313038
    aero_power_W: 0.8046818528094164
    damping_power_W: 0.0
    input_power_W: 0.8046818612129867
    rotation_amplitude_deg: 64.99999990996467
    alpha_midstroke_deg: 25.00000009003533
    flip_phase_deg: 0.03164828454787986
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.017369774337864345, 0.19859680518169107]
    - [0.017369774337864345, -0.19859680518169107]
    stable: true
    periodicity_residual: 3.555377787213704e-07
  verification: {status: verified, energy_balance_error: 1.0443344990304929e-08}
  stable: true
  collocation_multipliers:
  - [0.01736642575489156, 0.19860200202388695]
  - [0.01736642575489156, -0.19860200202388695]
  arclength: 2.6378015000000006
  newton_iterations: 3
- parameter: 14.748686445797906
  frequency_hz: 14.7486864458
  initial_state: [0.8180221051674955, -1.1344640114229314, 118.91950761754978, 0.0]
  metrics:
    stroke_amplitude_deg: 97.70090653542256
    mean_lift_N: 0.14745179150458873
    mean_lift_gf: 15.035898242987027
    mean_drag_N: 0.06875789941701821
    lift_to_drag: 2.1445069258193925
    lift_coefficient: 1.34728275963045
    aero_power_W: 0.8462605540626665
    damping_power_W: 0.0
    input_power_W: 0.8462605629181221
    rotation_amplitude_deg: 64.99999991298978
    alpha_midstroke_deg: 25.000000087010214
    flip_phase_deg: 0.027954249159513545
    flip_duration: .nan
    floquet_multipliers:
    - [0.026220798594127966, 0.19640692020518033]
    - [0.026220798594127966, -0.19640692020518033]
    stable: true
    periodicity_residual: 3.60148702735146e-07
  verification: {status: verified, energy_balance_error: 1.0464218680477448e-08}
  stable: true
  collocation_multipliers:
  - [0.02620908424782751, 0.19643625927463687]
  - [0.02620908424782751, -0.19643625927463687]
  arclength: 2.8378015000000008
  newton_iterations: 3
- parameter: 14.941111553362552
  frequency_hz: 14.9411115534
  initial_state: [0.7865231411735617, -1.1344640115426041, 122.03600320142992, 0.0]
  metrics:
    stroke_amplitude_deg: 98.03046191086437
    mean_lift_N: 0.15232426549068437
    mean_lift_gf: 15.532752315080518
    mean_drag_N: 0.07102997135089491
    lift_to_drag: 2.1445069256495657
    lift_coefficient: 1.3470811196062953
    aero_power_W: 0.8884785880557721
    damping_power_W: 0.0
    input_power_W: 0.8884785974462099
    rotation_amplitude_deg: 64.99999991581528
    alpha_midstroke_deg: 25.000000084184723
    flip_phase_deg: 0.028566787368144927
    flip_duration: .nan
    floquet_multipliers:
    - [0.035121268461337146, 0.19391571538394065]
    - [0.035121268461337146, -0.19391571538394065]
    stable: true
    periodicity_residual: 1.145661610118893e-08
  verification: {status: verified, energy_balance_error: 1.0569121078130857e-08}
  stable: true
  collocation_multipliers:
  - [0.0351207396427951, 0.1939172674652172]
  - [0.0351207396427951, -0.1939172674652172]
  arclength: 3.037801500000001
  newton_iterations: 3
- parameter: 15.13331405694354
  frequency_hz: 15.1333140569
  initial_state: [0.7537912930751381, -1.1344640116532623, 125.14706409145295, 0.0]
  metrics:
    stroke_amplitude_deg: 98.32276215565683
    mean_lift_N: 0.1571794198637766
    mean_lift_gf: 16.0278402781558
    mean_drag_N: 0.07329396701659249
    lift_to_drag: 2.1445069254907962
    lift_coefficient: 1.3468896685263627
    aero_power_W: 0.9312202825107201
    damping_power_W: 0.0
    input_power_W: 0.9312202924516583
    rotation_amplitude_deg: 64.9999999184537
    alpha_midstroke_deg: 25.0000000815463
    flip_phase_deg: -0.024928790080538846
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.04408810375966411, 0.1910986408208625]
    - [0.04408810375966411, -0.1910986408208625]
    stable: true
    periodicity_residual: 5.91623976248662e-07
  verification: {status: verified, energy_balance_error: 1.0675173494734637e-08}
  stable: true
  collocation_multipliers:
  - [0.04409482889810317, 0.1910845495827578]
  - [0.04409482889810317, -0.1910845495827578]
  arclength: 3.237801500000001
  newton_iterations: 3
- parameter: 15.325279174997569
  frequency_hz: 15.325279175
  initial_state: [0.7198150467337617, -1.1344640117557934, 128.2526928246316, 0.0]
  metrics:
    stroke_amplitude_deg: 98.57711797169586
    mean_lift_N: 0.16200565339503872
    mean_lift_gf: 16.51997913610037
    mean_drag_N: 0.07554447667226441
    lift_to_drag: 2.1445069253424043
    lift_coefficient: 1.3467088627411743
    aero_power_W: 0.9743630878884029
    damping_power_W: 0.0
    input_power_W: 0.9743630982947865
    rotation_amplitude_deg: 64.99999992091689
    alpha_midstroke_deg: 25.0000000790831
    flip_phase_deg: -0.008907796399165559
    flip_duration: .nan
    floquet_multipliers:
    - [0.053138564443318125, 0.1879252133694846]
    - [0.053138564443318125, -0.1879252133694846]
    stable: true
    periodicity_residual: 1.4763730858327622e-07
  verification: {status: verified, energy_balance_error: 1.0680190641356119e-08}
  stable: true
  collocation_multipliers:
  - [0.05314186695937986, 0.18791420429267747]
  - [0.05314186695937986, -0.18791420429267747]
  arclength: 3.4378015000000013
  newton_iterations: 3
- parameter: 15.516991933652765
  frequency_hz: 15.5169919337
  initial_state: [0.6845797870009612, -1.1344640118509597, 131.35228087510845, 0.0]
  metrics:
    stroke_amplitude_deg: 98.79271268721396
    mean_lift_N: 0.16678990519023712
    mean_lift_gf: 17.00783704835363
    mean_drag_N: 0.07777540992290725
    lift_to_drag: 2.1445069252037765
    lift_coefficient: 1.3465343694990086
    aero_power_W: 1.017764593225768
    damping_power_W: 0.0
    input_power_W: 1.0177646042601949
    rotation_amplitude_deg: 64.99999992321497
    alpha_midstroke_deg: 25.000000076785025
    flip_phase_deg: -0.012918772349447126
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.06229155693243628, 0.1843580422609629]
    - [0.06229155693243628, -0.1843580422609629]
    stable: true
    periodicity_residual: 4.769919040752231e-08
  verification: {status: verified, energy_balance_error: 1.0841826176257231e-08}
  stable: true
  collocation_multipliers:
  - [0.062298244378662965, 0.18433517168002916]
  - [0.062298244378662965, -0.18433517168002916]
  arclength: 3.6378015000000015
  newton_iterations: 3
- parameter: 15.708434168375176
  frequency_hz: 15.7084341684
  initial_state: [0.6480664322174796, -1.1344640119394338, 134.44511679926504, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96850014748215
    mean_lift_N: 0.171518564528295
    mean_lift_gf: 17.490026107620338
    mean_drag_N: 0.07998041998504983
    lift_to_drag: 2.1445069250743587
    lift_coefficient: 1.3463684763038681
    aero_power_W: 1.0612723155396957
    damping_power_W: 0.0
    input_power_W: 1.0612723269960656
    rotation_amplitude_deg: 64.99999992535729
    alpha_midstroke_deg: 25.000000074642717
    flip_phase_deg: 0.029973144582334865
    flip_duration: .nan
    floquet_multipliers:
    - [0.07156694001334066, 0.18035056834342836]
    - [0.07156694001334066, -0.18035056834342836]
    stable: true
    periodicity_residual: 4.303600040196477e-07
  verification: {status: verified, energy_balance_error: 1.0794938830834873e-08}
  stable: true
  collocation_multipliers:
  - [0.07156686611458937, 0.18034722657311075]
  - [0.07156686611458937, -0.18034722657311075]
  arclength: 3.8378015000000016
  newton_iterations: 3
- parameter: 15.899586477913452
  frequency_hz: 15.8995864779
  initial_state: [0.610252814882614, -1.1344640120217968, 137.52981778901272, 0.0]
  metrics:
    stroke_amplitude_deg: 99.10340815887423
    mean_lift_N: 0.17617668640852358
    mean_lift_gf: 17.96502234794997
    mean_drag_N: 0.08215253789041974
    lift_to_drag: 2.1445069249536663
    lift_coefficient: 1.3462080089689776
    aero_power_W: 1.1047143279800862
    damping_power_W: 0.0
    input_power_W: 1.104714340092037
    rotation_amplitude_deg: 64.9999999273519
    alpha_midstroke_deg: 25.000000072648103
    flip_phase_deg: 0.03655654103219068
    flip_duration: .nan
    floquet_multipliers:
    - [0.08098631656128268, 0.1758449546302288]
    - [0.08098631656128268, -0.1758449546302288]
    stable: true
    periodicity_residual: 4.177404523877676e-07
  verification: {status: verified, energy_balance_error: 1.0963875760545172e-08}
  stable: true
  collocation_multipliers:
  - [0.08098712479560097, 0.1758369990453562]
  - [0.08098712479560097, -0.1758369990453562]
  arclength: 4.037801500000001
  newton_iterations: 3
- parameter: 16.090426141065215
  frequency_hz: 16.0904261411
  initial_state: [0.5711115388793712, -1.1344640120985563, 140.60446891071547, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19607656968302
    mean_lift_N: 0.1807481685151392
    mean_lift_gf: 18.431183790095414
    mean_drag_N: 0.08428425500585322
    lift_to_drag: 2.144506924841264
    lift_coefficient: 1.346053723942659
    aero_power_W: 1.1479023293338877
    damping_power_W: 0.0
    input_power_W: 1.147902341860029
    rotation_amplitude_deg: 64.99999992920607
    alpha_midstroke_deg: 25.000000070793927
    flip_phase_deg: -0.021726109984577475
    flip_duration: .nan
    floquet_multipliers:
    - [0.09057328248098931, 0.17076819814860064]
    - [0.09057328248098931, -0.17076819814860064]
    stable: true
    periodicity_residual: 3.244636780142141e-07
  verification: {status: verified, energy_balance_error: 1.091220113295738e-08}
  stable: true
  collocation_multipliers:
  - [0.09056896899774186, 0.17078923187790215]
  - [0.09056896899774186, -0.17078923187790215]
  arclength: 4.2378015000000016
  newton_iterations: 3
- parameter: 16.28092755929902
  frequency_hz: 16.2809275593
  initial_state: [0.5306112407672202, -1.1344640121701526, 143.66638627642658, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24510956945521
    mean_lift_N: 0.1852156449309328
    mean_lift_gf: 18.88673960332354
    mean_drag_N: 0.08636747347116545
    lift_to_drag: 2.1445069247367607
    lift_coefficient: 1.345902873623259
    aero_power_W: 1.190628953054887
    damping_power_W: 0.0
    input_power_W: 1.1906289662140974
    rotation_amplitude_deg: 64.99999993092602
    alpha_midstroke_deg: 25.000000069073973
    flip_phase_deg: 0.034832217552250765
    flip_duration: .nan
    floquet_multipliers:
    - [0.10035309066191939, 0.165027107460963]
    - [0.10035309066191939, -0.165027107460963]
    stable: true
    periodicity_residual: 4.015005303704283e-07
  verification: {status: verified, energy_balance_error: 1.1052318364022458e-08}
  stable: true
  collocation_multipliers:
  - [0.10034989838177222, 0.1650443690248784]
  - [0.10034989838177222, -0.1650443690248784]
  arclength: 4.437801500000002
  newton_iterations: 3
- parameter: 16.47106149565398
  frequency_hz: 16.4710614957
  initial_state: [0.4887150466394618, -1.134464012236963, 146.71179901702897, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24867407158648
    mean_lift_N: 0.1895598949210768
    mean_lift_gf: 19.329729818141445
    mean_drag_N: 0.08839323051082378
    lift_to_drag: 2.1445069246322563
    lift_coefficient: 1.345756314380513
    aero_power_W: 1.2326628313536776
    damping_power_W: 0.0
    input_power_W: 1.2326628449408508
    rotation_amplitude_deg: 64.99999993251691
    alpha_midstroke_deg: 25.000000067483086
    flip_phase_deg: 0.030144222742394297
    flip_duration: .nan
    floquet_multipliers:
    - [0.1103545574865614, 0.15849949959437548]
    - [0.1103545574865614, -0.15849949959437548]
    stable: true
    periodicity_residual: 1.9706755540255852e-07
  verification: {status: verified, energy_balance_error: 1.1022619218319423e-08}
  stable: true
  collocation_multipliers:
  - [0.11035027032913754, 0.15854787821112662]
  - [0.11035027032913754, -0.15854787821112662]
  arclength: 4.637801500000002
  newton_iterations: 3
- parameter: 16.66079359535364
  frequency_hz: 16.6607935954
  initial_state: [0.4453803645044988, -1.1344640122993137, 149.7359327102586, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20488798741074
    mean_lift_N: 0.19376031966129323
    mean_lift_gf: 19.758053939040675
    mean_drag_N: 0.0903519207343755
    lift_to_drag: 2.144506924550357
    lift_coefficient: 1.3456121599675515
    aero_power_W: 1.2737524658215567
    damping_power_W: 0.0
    input_power_W: 1.2737524799900224
    rotation_amplitude_deg: 64.99999993398328
    alpha_midstroke_deg: 25.00000006601672
    flip_phase_deg: -0.033353256019969774
    flip_duration: .nan
    floquet_multipliers:
    - [0.12060880714679881, 0.15102295185314885]
    - [0.12060880714679881, -0.15102295185314885]
    stable: true
    periodicity_residual: 1.964995570713364e-07
  verification: {status: verified, energy_balance_error: 1.1123405808088386e-08}
  stable: true
  collocation_multipliers:
  - [0.12060727012611698, 0.15104079867863435]
  - [0.12060727012611698, -0.15104079867863435]
  arclength: 4.837801500000002
  newton_iterations: 3
- parameter: 16.85008494214316
  frequency_hz: 16.8500849421
  initial_state: [0.40055899276539975, -1.1344640123574734, 152.7322095532257, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11132928111442
    mean_lift_N: 0.19779366172473486
    mean_lift_gf: 20.169340368498403
    mean_drag_N: 0.0922326990265172
    lift_to_drag: 2.144506924467954
    lift_coefficient: 1.345470409277026
    aero_power_W: 1.3136134545839235
    damping_power_W: 0.0
    input_power_W: 1.313613469177249
    rotation_amplitude_deg: 64.99999993532816
    alpha_midstroke_deg: 25.00000006467183
    flip_phase_deg: 0.025638732900700626
    flip_duration: .nan
    floquet_multipliers:
    - [0.13115150181964882, 0.14237157333986153]
    - [0.13115150181964882, -0.14237157333986153]
    stable: true
    periodicity_residual: 5.035624547682675e-07
  verification: {status: verified, energy_balance_error: 1.1109299485260708e-08}
  stable: true
  collocation_multipliers:
  - [0.13115177848779458, 0.14240849575482606]
  - [0.13115177848779458, -0.14240849575482606]
  arclength: 5.037801500000002
  newton_iterations: 3
- parameter: 17.038888546797647
  frequency_hz: 17.0388885468
  initial_state: [0.3541946636298342, -1.1344640124116692, 155.69253709034638, 0.0]
  metrics:
    stroke_amplitude_deg: 98.9654210378631
    mean_lift_N: 0.2016348402653478
    mean_lift_gf: 20.561031571978994
    mean_drag_N: 0.0940238699963453
    lift_to_drag: 2.1445069243925543
    lift_coefficient: 1.3453295113473143
    aero_power_W: 1.3519370528967825
    damping_power_W: 0.0
    input_power_W: 1.351937068024066
    rotation_amplitude_deg: 64.99999993655415
    alpha_midstroke_deg: 25.000000063445853
    flip_phase_deg: 0.03203116656384311
    flip_duration: .nan
    floquet_multipliers:
    - [0.14202254671169456, 0.13221792926173254]
    - [0.14202254671169456, -0.13221792926173254]
    stable: true
    periodicity_residual: 1.783601404566444e-07
  verification: {status: verified, energy_balance_error: 1.118934010001777e-08}
  stable: true
  collocation_multipliers:
  - [0.14202230220801304, 0.1322354218582657]
  - [0.14202230220801304, -0.1322354218582657]
  arclength: 5.237801500000002
  newton_iterations: 3
- parameter: 17.227150433347727
  frequency_hz: 17.2271504333
  initial_state: [0.30622475715166214, -1.1344640124620733, 158.60609819102592, 0.0]
  metrics:
    stroke_amplitude_deg: 98.76387268935432
    mean_lift_N: 0.20525519337048664
    mean_lift_gf: 20.9302048477805
    mean_drag_N: 0.09571206837449969
    lift_to_drag: 2.1445069243239994
    lift_coefficient: 1.3451899418655708
    aero_power_W: 1.388371809643317
    damping_power_W: 0.0
    input_power_W: 1.3883718251420638
    rotation_amplitude_deg: 64.99999993766211
    alpha_midstroke_deg: 25.00000006233789
    flip_phase_deg: -0.010719639106476999
    flip_duration: .nan
    floquet_multipliers:
    - [0.1532679909360386, 0.1200549157947497]
    - [0.1532679909360386, -0.1200549157947497]
    stable: true
    periodicity_residual: 3.6933040023527807e-07
  verification: {status: verified, energy_balance_error: 1.1163253567805605e-08}
  stable: true
  collocation_multipliers:
  - [0.1532710604475962, 0.12010517791564487]
  - [0.1532710604475962, -0.12010517791564487]
  arclength: 5.437801500000003
  newton_iterations: 3
- parameter: 17.414804429698652
  frequency_hz: 17.4148044297
  initial_state: [0.25657597076256106, -1.1344640125088166, 161.459556684952, 0.0]
  metrics:
    stroke_amplitude_deg: 98.50310305031223
    mean_lift_N: 0.20862325548466384
    mean_lift_gf: 21.27365160219482
    mean_drag_N: 0.0972826215314886
    lift_to_drag: 2.1445069242622776
    lift_coefficient: 1.3450494840503484
    aero_power_W: 1.4225323100655933
    damping_power_W: 0.0
    input_power_W: 1.4225323260745617
    rotation_amplitude_deg: 64.99999993865221
    alpha_midstroke_deg: 25.000000061347794
    flip_phase_deg: -0.008399435671341729
    flip_duration: .nan
    floquet_multipliers:
    - [0.16494077750477643, 0.10501319323454655]
    - [0.16494077750477643, -0.10501319323454655]
    stable: true
    periodicity_residual: 4.1598997958643996e-07
  verification: {status: verified, energy_balance_error: 1.1253852077546477e-08}
  stable: true
  collocation_multipliers:
  - [0.1649418443637156, 0.10504385242678718]
  - [0.1649418443637156, -0.10504385242678718]
  arclength: 5.637801500000003
  newton_iterations: 3
- parameter: 17.601772135263243
  frequency_hz: 17.6017721353
  initial_state: [0.20516629900076855, -1.134464012551972, 164.23552168021845, 0.0]
  metrics:
    stroke_amplitude_deg: 98.17860990992676
    mean_lift_N: 0.21170272464219675
    mean_lift_gf: 21.587670064925
    mean_drag_N: 0.0987186015826889
    lift_to_drag: 2.1445069242078945
    lift_coefficient: 1.344907675585052
    aero_power_W: 1.4539781033320236
    damping_power_W: 0.0
    input_power_W: 1.4539781195965826
    rotation_amplitude_deg: 64.9999999395227
    alpha_midstroke_deg: 25.0000000604773
    flip_phase_deg: 0.028447456761406704
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.17710277845473957, 0.08532983145419472]
    - [0.17710277845473957, -0.08532983145419472]
    stable: true
    periodicity_residual: 3.570578113020562e-07
  verification: {status: verified, energy_balance_error: 1.1186247450155474e-08}
  stable: true
  collocation_multipliers:
  - [0.17710530956486642, 0.08536775134414894]
  - [0.17710530956486642, -0.08536775134414894]
  arclength: 5.837801500000003
  newton_iterations: 3
- parameter: 17.787956628109296
  frequency_hz: 17.7879566281
  initial_state: [0.15190073405525148, -1.1344640125915615, 166.91217963923825, 0.0]
  metrics:
    stroke_amplitude_deg: 97.78511732361142
    mean_lift_N: 0.21445260596448684
    mean_lift_gf: 21.86807992173544
    mean_drag_N: 0.10000089230229009
    lift_to_drag: 2.144506924160473
    lift_coefficient: 1.3447645537726578
    aero_power_W: 1.482215910099839
    damping_power_W: 0.0
    input_power_W: 1.4822159268618884
    rotation_amplitude_deg: 64.99999994027026
    alpha_midstroke_deg: 25.000000059729746
    flip_phase_deg: -0.026972190982751255
    flip_duration: .nan
    floquet_multipliers:
    - [0.18982717152999884, 0.055851868149360134]
    - [0.18982717152999884, -0.055851868149360134]
    stable: true
    periodicity_residual: 5.513526757769526e-07
  verification: {status: verified, energy_balance_error: 1.1308776946964836e-08}
  stable: true
  collocation_multipliers:
  - [0.18982412988370118, 0.0558323725453169]
  - [0.18982412988370118, -0.0558323725453169]
  arclength: 6.037801500000003
  newton_iterations: 3
- parameter: 17.97323787286467
  frequency_hz: 17.9732378729
  initial_state: [0.09667008596882794, -1.1344640126275367, 169.46151619121454, 0.0]
  metrics:
    stroke_amplitude_deg: 97.31618196140636
    mean_lift_N: 0.21682509752919288
    mean_lift_gf: 22.11000673310385
    mean_drag_N: 0.10110720328782064
    lift_to_drag: 2.1445069241205252
    lift_coefficient: 1.3446193405122764
    aero_power_W: 1.5066794680308364
    damping_power_W: 0.0
    input_power_W: 1.5066794849172622
    rotation_amplitude_deg: 64.99999994088942
    alpha_midstroke_deg: 25.00000005911058
    flip_phase_deg: -0.03426768331356125
    flip_duration: .nan
    floquet_multipliers:
    - [0.24224112569169717, 0.0]
    - [0.1641626078114685, 0.0]
    stable: true
    periodicity_residual: 5.47104635421546e-07
  verification: {status: verified, energy_balance_error: 1.1207709391582417e-08}
  stable: true
  collocation_multipliers:
  - [0.24225771303901714, 0.0]
  - [0.16413961680755446, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 3
- parameter: 18.157465011052206
  frequency_hz: 18.1574650111
  initial_state: [0.039349292229415626, -1.1344640126597685, 171.8476348870377, 0.0]
  metrics:
    stroke_amplitude_deg: 96.76396577660194
    mean_lift_N: 0.21876433193091555
    mean_lift_gf: 22.307753609123967
    mean_drag_N: 0.10201148314030153
    lift_to_drag: 2.1445069240885157
    lift_coefficient: 1.3444706794577084
    aero_power_W: 1.526716845602009
    damping_power_W: 0.0
    input_power_W: 1.526716862877246
    rotation_amplitude_deg: 64.9999999413718
    alpha_midstroke_deg: 25.000000058628206
    flip_phase_deg: 0.030312034923620407
    flip_duration: .nan
    floquet_multipliers:
    - [0.2993837531133356, 0.0]
    - [0.13528227892936362, 0.0]
    stable: true
    periodicity_residual: 6.101834633361965e-07
  verification: {status: verified, energy_balance_error: 1.1315285393592152e-08}
  stable: true
  collocation_multipliers:
  - [0.2994108525238086, 0.0]
  - [0.1352448747151277, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 3
- parameter: 18.34044179316894
  frequency_hz: 18.3404417932
  initial_state: [-0.02021069037423961, -1.1344640126880228, 174.02435567034843, 0.0]
  metrics:
    stroke_amplitude_deg: 96.11864678187928
    mean_lift_N: 0.22020386694324487
    mean_lift_gf: 22.454545328246127
    mean_drag_N: 0.10268274934073303
    lift_to_drag: 2.1445069240651176
    lift_coefficient: 1.3443199096850191
    aero_power_W: 1.5415694759460936
    damping_power_W: 0.0
    input_power_W: 1.5415694933200197
    rotation_amplitude_deg: 64.99999994170543
    alpha_midstroke_deg: 25.000000058294578
    flip_phase_deg: -0.0009232714064108461
    flip_duration: .nan
    floquet_multipliers:
    - [0.3446518162374266, 0.0]
    - [0.12005360484397408, 0.0]
    stable: true
    periodicity_residual: 1.944103911497849e-08
  verification: {status: verified, energy_balance_error: 1.12702840519857e-08}
  stable: true
  collocation_multipliers:
  - [0.3446513073790639, 0.0]
  - [0.12005491367244157, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 3
- parameter: 18.521912842937933
  frequency_hz: 18.5219128429
  initial_state: [-0.08218036545045579, -1.1344640127119145, 175.93097651618095, 0.0]
  metrics:
    stroke_amplitude_deg: 95.36790573830001
    mean_lift_N: 0.22106280635084177
    mean_lift_gf: 22.542132772235348
    mean_drag_N: 0.10308327936438676
    lift_to_drag: 2.144506924051299
    lift_coefficient: 1.3441634630102415
    aero_power_W: 1.5503335778152314
    damping_power_W: 0.0
    input_power_W: 1.5503335952235242
    rotation_amplitude_deg: 64.99999994187307
    alpha_midstroke_deg: 25.000000058126925
    flip_phase_deg: -0.02515052188233901
    flip_duration: .nan
    floquet_multipliers:
    - [0.387338532225185, 0.0]
    - [0.1095137721021017, 0.0]
    stable: true
    periodicity_residual: 2.1842905101272167e-07
  verification: {status: verified, energy_balance_error: 1.1228739969841823e-08}
  stable: true
  collocation_multipliers:
  - [0.3873348914545747, 0.0]
  - [0.10954184545321591, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 3
- parameter: 18.701531826376755
  frequency_hz: 18.7015318264
  initial_state: [-0.14676298327215845, -1.1344640127308476, 177.4872318403627, 0.0]
  metrics:
    stroke_amplitude_deg: 94.49567384967781
    mean_lift_N: 0.22124110797902616
    mean_lift_gf: 22.560314478341347
    mean_drag_N: 0.10316642277907041
    lift_to_drag: 2.144506924048449
    lift_coefficient: 1.344002826000223
    aero_power_W: 1.551920472734235
    damping_power_W: 0.0
    input_power_W: 1.5519204903073294
    rotation_amplitude_deg: 64.99999994185033
    alpha_midstroke_deg: 25.000000058149684
    flip_phase_deg: -0.024662458499460763
    flip_duration: .nan
    floquet_multipliers:
    - [0.42999015563779475, 0.0]
    - [0.10154386854704403, 0.0]
    stable: true
    periodicity_residual: 9.251559366782474e-08
  verification: {status: verified, energy_balance_error: 1.1323450152765424e-08}
  stable: true
  collocation_multipliers:
  - [0.4299866434718752, 0.0]
  - [0.10152494279932449, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 3
- parameter: 18.878814377481554
  frequency_hz: 18.8788143775
  initial_state: [-0.21420283559808043, -1.1344640127439027, 178.58467520476376, 0.0]
  metrics:
    stroke_amplitude_deg: 93.48072180751383
    mean_lift_N: 0.22061131680272442
    mean_lift_gf: 22.496093651014814
    mean_drag_N: 0.10287274633052247
    lift_to_drag: 2.1445069240585517
    lift_coefficient: 1.343837670464915
    aero_power_W: 1.5449837698059075
    damping_power_W: 0.0
    input_power_W: 1.5449837872077186
    rotation_amplitude_deg: 64.99999994160189
    alpha_midstroke_deg: 25.00000005839811
    flip_phase_deg: 0.02318782130321601
    flip_duration: .nan
    floquet_multipliers:
    - [0.4740595238595898, 0.0]
    - [0.09525446594346149, 0.0]
    stable: true
    periodicity_residual: 4.565690424324909e-08
  verification: {status: verified, energy_balance_error: 1.1263426352624225e-08}
  stable: true
  collocation_multipliers:
  - [0.47406150130090435, 0.0]
  - [0.09525752430915077, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 3
- parameter: 19.053057928543627
  frequency_hz: 19.0530579285
  initial_state: [-0.28479208371550285, -1.1344640127496366, 179.07319371017462, 0.0]
  metrics:
    stroke_amplitude_deg: 92.29409326903733
    mean_lift_N: 0.21900631150845842
    mean_lift_gf: 22.33242865896697
    mean_drag_N: 0.1021243200704269
    lift_to_drag: 2.144506924084561
    lift_coefficient: 1.3436681141722058
    aero_power_W: 1.527812185709165
    damping_power_W: 0.0
    input_power_W: 1.527812202798729
    rotation_amplitude_deg: 64.99999994107566
    alpha_midstroke_deg: 25.00000005892434
    flip_phase_deg: -0.030101363024188886
    flip_duration: .nan
    floquet_multipliers:
    - [0.5207706918536974, 0.0]
    - [0.09018792192136048, 0.0]
    stable: true
    periodicity_residual: 5.832247257899132e-07
  verification: {status: verified, energy_balance_error: 1.1185644384077866e-08}
  stable: true
  collocation_multipliers:
  - [0.5207625502019333, 0.0]
  - [0.09018314364314872, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 3
- parameter: 19.22319172216002
  frequency_hz: 19.2231917222
  initial_state: [-0.35888099444415733, -1.1344640127457108, 178.73828924360222, 0.0]
  metrics:
    stroke_amplitude_deg: 90.89477489117775
    mean_lift_N: 0.21619816804895942
    mean_lift_gf: 22.046077717565062
    mean_drag_N: 0.10081486127009985
    lift_to_drag: 2.1445069241302472
    lift_coefficient: 1.3434940555710848
    aero_power_W: 1.4981514088121215
    damping_power_W: 0.0
    input_power_W: 1.4981514255719102
    rotation_amplitude_deg: 64.99999994019187
    alpha_midstroke_deg: 25.00000005980814
    flip_phase_deg: 0.0370439027068971
    flip_duration: .nan
    floquet_multipliers:
    - [0.5714627547491836, 0.0]
    - [0.08608840314930102, 0.0]
    stable: true
    periodicity_residual: 2.4931446923241373e-07
  verification: {status: verified, energy_balance_error: 1.1186979087644064e-08}
  stable: true
  collocation_multipliers:
  - [0.5715038540803141, 0.0]
  - [0.0861119382924862, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 4
- parameter: 19.387472969754977
  frequency_hz: 19.3874729698
  initial_state: [-0.4368848112539886, -1.1344640127281282, 177.26116913040252, 0.0]
  metrics:
    stroke_amplitude_deg: 89.22197974675858
    mean_lift_N: 0.21186172297156383
    mean_lift_gf: 21.6038833823542
    mean_drag_N: 0.09879274372130657
    lift_to_drag: 2.14450692420512
    lift_coefficient: 1.3433183558602373
    aero_power_W: 1.4529056164368666
    damping_power_W: 0.0
    input_power_W: 1.452905632708149
    rotation_amplitude_deg: 64.99999993882238
    alpha_midstroke_deg: 25.00000006117761
    flip_phase_deg: 0.019845005218014564
    flip_duration: .nan
    floquet_multipliers:
    - [0.6278700938018275, 0.0]
    - [0.08282015140598631, 0.0]
    stable: true
    periodicity_residual: 1.1417682084146926e-06
  verification: {status: verified, energy_balance_error: 1.1199132398728012e-08}
  stable: true
  collocation_multipliers:
  - [0.6278788411251008, 0.0]
  - [0.08282071974590238, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 4
- parameter: 19.54283325180464
  frequency_hz: 19.5428332518
  initial_state: [-0.5192454579015335, -1.1344640126895313, 174.14291418848975, 0.0]
  metrics:
    stroke_amplitude_deg: 87.18062874251694
    mean_lift_N: 0.20550655118682556
    mean_lift_gf: 20.955836211838452
    mean_drag_N: 0.09582927844919253
    lift_to_drag: 2.1445069243194035
    lift_coefficient: 1.343145915196136
    aero_power_W: 1.3876009849727597
    damping_power_W: 0.0
    input_power_W: 1.3876010004616615
    rotation_amplitude_deg: 64.99999993674749
    alpha_midstroke_deg: 25.000000063252514
    flip_phase_deg: 0.011530484915133239
    flip_duration: .nan
    floquet_multipliers:
    - [0.08034380202485397, 0.0]
    - [0.6925172423495599, 0.0]
    stable: true
    periodicity_residual: 1.12522230130618e-06
  verification: {status: verified, energy_balance_error: 1.1162359865416303e-08}
  stable: true
  collocation_multipliers:
  - [0.6925254109218872, 0.0]
  - [0.08034400398389635, 0.0]
  arclength: 8.037801500000004
  newton_iterations: 4
- parameter: 19.683278003932717
  frequency_hz: 19.6832780039
  initial_state: [-0.6062094361020082, -1.1344640126149528, 168.55654016677306, 0.0]
  metrics:
    stroke_amplitude_deg: 84.61318419687073
    mean_lift_N: 0.19634991128409757
    mean_lift_gf: 20.022118795317216
    mean_drag_N: 0.09155946713958305
    lift_to_drag: 2.1445069244970676
    lift_coefficient: 1.342988673309138
    aero_power_W: 1.295460935728965
    damping_power_W: 0.0
    input_power_W: 1.2954609500571646
    rotation_amplitude_deg: 64.99999993355789
    alpha_midstroke_deg: 25.000000066442116
    flip_phase_deg: -0.016173167642272654
    flip_duration: .nan
    floquet_multipliers:
    - [0.07873662291364081, 0.0]
    - [0.7694024301036145, 0.0]
    stable: true
    periodicity_residual: 2.2935326311288633e-07
  verification: {status: verified, energy_balance_error: 1.1060309857362275e-08}
  stable: true
  collocation_multipliers:
  - [0.7694504201739523, 0.0]
  - [0.07874831525284132, 0.0]
  arclength: 8.237801500000003
  newton_iterations: 4
- parameter: 19.795640447800313
  frequency_hz: 19.7956404478
  initial_state: [-0.6967429921865822, -1.134464012470131, 159.08720732931096, 0.0]
  metrics:
    stroke_amplitude_deg: 81.25261455782527
    mean_lift_N: 0.18312089600223538
    mean_lift_gf: 18.67313465885245
    mean_drag_N: 0.08539067600380107
    lift_to_drag: 2.1445069247851367
    lift_coefficient: 1.342878350839358
    aero_power_W: 1.1663334685368354
    damping_power_W: 0.0
    input_power_W: 1.166333481400118
    rotation_amplitude_deg: 64.99999992842615
    alpha_midstroke_deg: 25.00000007157385
    flip_phase_deg: -0.009421444108241792
    flip_duration: .nan
    floquet_multipliers:
    - [0.07828545484366578, 0.0]
    - [0.8649898289956224, 0.0]
    stable: true
    periodicity_residual: 1.5928681303879016e-08
  verification: {status: verified, energy_balance_error: 1.1028820544374416e-08}
  stable: true
  collocation_multipliers:
  - [0.8649933955843971, 0.0]
  - [0.07828584647894221, 0.0]
  arclength: 8.437801500000003
  newton_iterations: 4
- parameter: 19.85008894198439
  frequency_hz: 19.850088942
  initial_state: [-0.783680544343418, -1.1344640121730376, 143.79399029012134, 0.0]
  metrics:
    stroke_amplitude_deg: 76.75696865395165
    mean_lift_N: 0.16432034517467287
    mean_lift_gf: 16.75601200967434
    mean_drag_N: 0.07662383517538249
    lift_to_drag: 2.1445069252741513
    lift_coefficient: 1.342899047565136
    aero_power_W: 0.9910427771442539
    damping_power_W: 0.0
    input_power_W: 0.9910427879652115
    rotation_amplitude_deg: 64.99999991975872
    alpha_midstroke_deg: 25.000000080241282
    flip_phase_deg: -0.032545584074095225
    flip_duration: .nan
    floquet_multipliers:
    - [0.07966984230097807, 0.0]
    - [0.9864971259412839, 0.0]
    stable: true
    periodicity_residual: 1.3611248373667715e-07
  verification: {status: verified, energy_balance_error: 1.0918759215884613e-08}
  stable: true
  collocation_multipliers:
  - [0.9865958080998168, 0.0]
  - [0.0796835270936187, 0.0]
  arclength: 8.637801500000002
  newton_iterations: 4
- parameter: 19.81012889059511
  frequency_hz: 19.8101288906
  initial_state: [-0.8449880952909165, -1.134464011602959, 123.70364940787915, 0.0]
  metrics:
    stroke_amplitude_deg: 71.45674414957747
    mean_lift_N: 0.14186753305792998
    mean_lift_gf: 14.46646235543534
    mean_drag_N: 0.06615391693822369
    lift_to_drag: 2.144506926028427
    lift_coefficient: 1.3431809920885682
    aero_power_W: 0.7948383184685056
    damping_power_W: 0.0
    input_power_W: 0.7948383271323115
    rotation_amplitude_deg: 64.99999990644838
    alpha_midstroke_deg: 25.000000093551623
    flip_phase_deg: -0.0368667780248279
    flip_duration: .nan
    floquet_multipliers:
    - [0.08351948310650559, 0.0]
    - [1.1217020932175485, 0.0]
    stable: false
    periodicity_residual: 5.11315472700016e-08
  verification: {status: verified, energy_balance_error: 1.0900085714517899e-08}
  stable: false
  collocation_multipliers:
  - [1.1216393339125585, 0.0]
  - [0.08351225693449993, 0.0]
  arclength: 8.837801500000001
  newton_iterations: 4
- parameter: 19.69782457604878
  frequency_hz: 19.697824576
  initial_state: [-0.86943267396409, -1.1344640107147588, 104.36431343934508, 0.0]
  metrics:
    stroke_amplitude_deg: 66.47488880185315
    mean_lift_N: 0.12143607909006598
    mean_lift_gf: 12.383033868861027
    mean_drag_N: 0.05662657348576743
    lift_to_drag: 2.144506926956967
    lift_coefficient: 1.3437192461720882
    aero_power_W: 0.629469887438154
    damping_power_W: 0.0
    input_power_W: 0.6294698941775678
    rotation_amplitude_deg: 64.99999989010705
    alpha_midstroke_deg: 25.000000109892945
    flip_phase_deg: -0.00010120525781377806
    flip_duration: .nan
    floquet_multipliers:
    - [0.08914223794134757, 0.0]
    - [1.2395816274729754, 0.0]
    stable: false
    periodicity_residual: 5.950929212871828e-07
  verification: {status: verified, energy_balance_error: 1.0706491076284036e-08}
  stable: false
  collocation_multipliers:
  - [1.2395736931162364, 0.0]
  - [0.0891418135672366, 0.0]
  arclength: 9.0378015
  newton_iterations: 4
- parameter: 19.552362920111115
  frequency_hz: 19.5523629201
  initial_state: [-0.8689005985090185, -1.1344640094163454, 87.53898240722857, 0.0]
  metrics:
    stroke_amplitude_deg: 61.985596983636675
    mean_lift_N: 0.10409050493273203
    mean_lift_gf: 10.614277549696586
    mean_drag_N: 0.04853819942110733
    lift_to_drag: 2.144506928031352
    lift_coefficient: 1.3444467646592075
    aero_power_W: 0.4996363064154257
    damping_power_W: 0.0
    input_power_W: 0.4996363117374516
    rotation_amplitude_deg: 64.99999987125173
    alpha_midstroke_deg: 25.000000128748265
    flip_phase_deg: 0.030051457055716345
    flip_duration: .nan
    floquet_multipliers:
    - [0.09603731679845628, 0.0]
    - [1.3351333847111602, 0.0]
    stable: false
    periodicity_residual: 3.732646926811087e-08
  verification: {status: verified, energy_balance_error: 1.0651799620101194e-08}
  stable: false
  collocation_multipliers:
  - [1.335116491772666, 0.0]
  - [0.09603581042717502, 0.0]
  arclength: 9.2378015
  newton_iterations: 4
- parameter: 19.391502726772686
  frequency_hz: 19.3915027268
  initial_state: [-0.852543285408275, -1.1344640074885115, 72.9454078463326, 0.0]
  metrics:
    stroke_amplitude_deg: 57.81134408011327
    mean_lift_N: 0.0891193312618138
    mean_lift_gf: 9.087642697742226
    mean_drag_N: 0.04155702648679128
    lift_to_drag: 2.144506929294857
    lift_coefficient: 1.3453504417489717
    aero_power_W: 0.39596001318637836
    damping_power_W: 0.0
    input_power_W: 0.3959600173789961
    rotation_amplitude_deg: 64.9999998491456
    alpha_midstroke_deg: 25.000000150854405
    flip_phase_deg: 0.008201216075865464
    flip_duration: .nan
    floquet_multipliers:
    - [0.10436535100847211, 0.0]
    - [1.4108469087308144, 0.0]
    stable: false
    periodicity_residual: 5.890532775167008e-09
  verification: {status: verified, energy_balance_error: 1.0588487647632522e-08}
  stable: false
  collocation_multipliers:
  - [1.410840142324321, 0.0]
  - [0.10436477606352623, 0.0]
  arclength: 9.437801499999999
  newton_iterations: 4
- parameter: 19.222932289340545
  frequency_hz: 19.2229322893
  initial_state: [-0.824788323367971, -1.1344640045159555, 60.13878142209639, 0.0]
  metrics:
    stroke_amplitude_deg: 53.78996539907574
    mean_lift_N: 0.07587816775284778
    mean_lift_gf: 7.737419786863789
    mean_drag_N: 0.03538257053967617
    lift_to_drag: 2.144506930828046
    lift_coefficient: 1.3464418574246952
    aero_power_W: 0.31124005993631276
    damping_power_W: 0.0
    input_power_W: 0.3112400632073373
    rotation_amplitude_deg: 64.99999982242502
    alpha_midstroke_deg: 25.00000017757497
    flip_phase_deg: -0.029582273748992128
    flip_duration: .nan
    floquet_multipliers:
    - [0.11469813581035648, 0.0]
    - [1.4667354840745845, 0.0]
    stable: false
    periodicity_residual: 1.9617149697932527e-07
  verification: {status: verified, energy_balance_error: 1.050965138811352e-08}
  stable: false
  collocation_multipliers:
  - [1.4666985310522547, 0.0]
  - [0.11469501124550319, 0.0]
  arclength: 9.637801499999998
  newton_iterations: 4
- parameter: 19.05076150999448
  frequency_hz: 19.05076151
  initial_state: [-0.7873744771538455, -1.1344639996648662, 48.73530354213194, 0.0]
  metrics:
    stroke_amplitude_deg: 49.77510335471802
    mean_lift_N: 0.06387793725114095
    mean_lift_gf: 6.513736826657518
    mean_drag_N: 0.029786771157105135
    lift_to_drag: 2.1445069327664923
    lift_coefficient: 1.3477658039482554
    aero_power_W: 0.24057629060991348
    damping_power_W: 0.0
    input_power_W: 0.2405762931246055
    rotation_amplitude_deg: 64.99999978879481
    alpha_midstroke_deg: 25.00000021120519
    flip_phase_deg: -0.022602904302642553
    flip_duration: .nan
    floquet_multipliers:
    - [0.12819200691885757, 0.0]
    - [1.499081424698456, 0.0]
    stable: false
    periodicity_residual: 4.21315299375836e-07
  verification: {status: verified, energy_balance_error: 1.0452783927790936e-08}
  stable: false
  collocation_multipliers:
  - [1.4990935835807708, 0.0]
  - [0.1281935274338899, 0.0]
  arclength: 9.837801499999998
  newton_iterations: 4
- parameter: 18.878161187008025
  frequency_hz: 18.878161187
  initial_state: [-0.739949359209808, -1.1344639910113612, 38.380704025020215, 0.0]
  metrics:
    stroke_amplitude_deg: 45.58935813695077
    mean_lift_N: 0.052683966441109766
    mean_lift_gf: 5.372269474398471
    mean_drag_N: 0.024566936843224377
    lift_to_drag: 2.1445069353707455
    lift_coefficient: 1.3494124115909532
    aero_power_W: 0.1803656279704739
    damping_power_W: 0.0
    input_power_W: 0.18036562985525367
    rotation_amplitude_deg: 64.99999974387174
    alpha_midstroke_deg: 25.00000025612826
    flip_phase_deg: -0.014263483377569178
    flip_duration: .nan
    floquet_multipliers:
    - [0.1473921385918544, 0.0]
    - [1.4977837271768495, 0.0]
    stable: false
    periodicity_residual: 5.558085439557374e-07
  verification: {status: verified, energy_balance_error: 1.044977237740792e-08}
  stable: false
  collocation_multipliers:
  - [1.4978329568141355, 0.0]
  - [0.14739663395397762, 0.0]
  arclength: 10.037801499999997
  newton_iterations: 4
- parameter: 18.709784427342463
  frequency_hz: 18.7097844273
  initial_state: [-0.6787782797921038, -1.134463972838833, 28.626640232458094, 0.0]
  metrics:
    stroke_amplitude_deg: 40.90440566896109
    mean_lift_N: 0.041726683623547756
    mean_lift_gf: 4.254937580473225
    mean_drag_N: 0.01945747195282468
    lift_to_drag: 2.1445069392732803
    lift_coefficient: 1.351601606191898
    aero_power_W: 0.12730086968397955
    damping_power_W: 0.0
    input_power_W: 0.12730087101375928
    rotation_amplitude_deg: 64.99999967705423
    alpha_midstroke_deg: 25.00000032294576
    flip_phase_deg: 0.006592249588580483
    flip_duration: .nan
    floquet_multipliers:
    - [0.1796403540546161, 0.0]
    - [1.4352932222429915, 0.0]
    stable: false
    periodicity_residual: 3.464046573480713e-07
  verification: {status: verified, energy_balance_error: 1.0445959404555656e-08}
  stable: false
  collocation_multipliers:
  - [1.435244534822855, 0.0]
  - [0.17963426508353475, 0.0]
  arclength: 10.237801499999996
  newton_iterations: 4
- parameter: 18.565174178210025
  frequency_hz: 18.5651741782
  initial_state: [-0.5845775248691883, -1.1344639123864206, 18.19268580482608, 0.0]
  metrics:
    stroke_amplitude_deg: 34.47992430711158
    mean_lift_N: 0.02927081827407962
    mean_lift_gf: 2.984792796120961
    mean_drag_N: 0.013649206551420306
    lift_to_drag: 2.1445069472579537
    lift_coefficient: 1.3552417456817383
    aero_power_W: 0.07496557846956473
    damping_power_W: 0.0
    input_power_W: 0.07496557925317725
    rotation_amplitude_deg: 64.99999954185866
    alpha_midstroke_deg: 25.000000458141344
    flip_phase_deg: 0.03261887743031319
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.27094182197665106, 0.0]
    - [1.1773966186136342, 0.0]
    stable: false
    periodicity_residual: 3.581464506658332e-07
  verification: {status: verified, energy_balance_error: 1.0452964279063992e-08}
  stable: false
  collocation_multipliers:
  - [1.1773812056996698, 0.0]
  - [0.2709381281031302, 0.0]
  arclength: 10.437801499999996
  newton_iterations: 5
- parameter: 18.595920776247542
  frequency_hz: 18.5959207762
  initial_state: [-0.4891079037846118, -1.134463743510065, 11.14358573049631, 0.0]
  metrics:
    stroke_amplitude_deg: 28.475814063415864
    mean_lift_N: 0.020091310517429774
    mean_lift_gf: 2.0487435074597107
    mean_drag_N: 0.009368731786401255
    lift_to_drag: 2.144506959479017
    lift_coefficient: 1.3593558653697966
    aero_power_W: 0.042745099546828536
    damping_power_W: 0.0
    input_power_W: 0.042745100000489575
    rotation_amplitude_deg: 64.9999993377302
    alpha_midstroke_deg: 25.000000662269798
    flip_phase_deg: 0.023884667748473875
    flip_duration: .nan
    floquet_multipliers:
    - [0.5509977736116107, 0.2926263206857412]
    - [0.5509977736116107, -0.2926263206857412]
    stable: true
    periodicity_residual: 3.4428847901319425e-08
  verification: {status: verified, energy_balance_error: 1.0613170615697142e-08}
  stable: true
  collocation_multipliers:
  - [0.5509801222733648, 0.2926228782043565]
  - [0.5509801222733648, -0.2926228782043565]
  arclength: 10.537801499999995
  newton_iterations: 6
- parameter: 18.683231221274422
  frequency_hz: 18.6832312213
  initial_state: [-0.4486055582817154, -1.1344635906788991, 8.906487034665618, 0.0]
  metrics:
    stroke_amplitude_deg: 26.018222223251694
    mean_lift_N: 0.016954416810750203
    mean_lift_gf: 1.728869370350752
    mean_drag_N: 0.007905974228160403
    lift_to_drag: 2.144506966688561
    lift_coefficient: 1.3612447326696078
    aero_power_W: 0.0331772211204946
    damping_power_W: 0.0
    input_power_W: 0.033177221475203
    rotation_amplitude_deg: 64.99999921839932
    alpha_midstroke_deg: 25.000000781600676
    flip_phase_deg: 0.02333094341455015
    flip_duration: .nan
    floquet_multipliers:
    - [0.4449988014586681, 0.4735272939082933]
    - [0.4449988014586681, -0.4735272939082933]
    stable: true
    periodicity_residual: 5.6258370397460005e-08
  verification: {status: verified, energy_balance_error: 1.0691323316660228e-08}
  stable: true
  collocation_multipliers:
  - [0.44501061994588476, 0.4735381364062876]
  - [0.44501061994588476, -0.4735381364062876]
  arclength: 10.637801499999995
  newton_iterations: 4
- parameter: 18.806078740401208
  frequency_hz: 18.8060787404
  initial_state: [-0.4136764814852229, -1.13446337788267, 7.265035784132758, 0.0]
  metrics:
    stroke_amplitude_deg: 23.928154823101572
    mean_lift_N: 0.014547241834302614
    mean_lift_gf: 1.483405835254915
    mean_drag_N: 0.006783490102122513
    lift_to_drag: 2.1445069743303478
    lift_coefficient: 1.3629449328629641
    aero_power_W: 0.026398356318035027
    damping_power_W: 0.0
    input_power_W: 0.026398356604406252
    rotation_amplitude_deg: 64.99999909257615
    alpha_midstroke_deg: 25.00000090742385
    flip_phase_deg: -0.021851182000272213
    flip_duration: .nan
    floquet_multipliers:
    - [0.3360509841639421, 0.5827538898615182]
    - [0.3360509841639421, -0.5827538898615182]
    stable: true
    periodicity_residual: 1.4682720078420163e-08
  verification: {status: verified, energy_balance_error: 1.0848070189962181e-08}
  stable: true
  collocation_multipliers:
  - [0.3360477067992954, 0.5827503388173684]
  - [0.3360477067992954, -0.5827503388173684]
  arclength: 10.767801499999996
  newton_iterations: 4
- parameter: 18.97037673585641
  frequency_hz: 18.9703767359
  initial_state: [-0.38100427010894633, -1.1344630630043282, 5.941471014427567, 0.0]
  metrics:
    stroke_amplitude_deg: 21.992635611884758
    mean_lift_N: 0.012519820197108674
    mean_lift_gf: 1.2766663638560236
    mean_drag_N: 0.0058380878663943665
    lift_to_drag: 2.1445069830442582
    lift_coefficient: 1.3645963155630343
    aero_power_W: 0.02109991296039587
    damping_power_W: 0.0
    input_power_W: 0.021099913194355256
    rotation_amplitude_deg: 64.99999894970576
    alpha_midstroke_deg: 25.00000105029424
    flip_phase_deg: -0.002947211536197205
    flip_duration: .nan
    floquet_multipliers:
    - [0.21870708123316684, 0.6592981685102518]
    - [0.21870708123316684, -0.6592981685102518]
    stable: true
    periodicity_residual: 8.604713111751721e-08
  verification: {status: verified, energy_balance_error: 1.1088168203882194e-08}
  stable: true
  collocation_multipliers:
  - [0.21870856979790498, 0.6593044214800469]
  - [0.21870856979790498, -0.6593044214800469]
  arclength: 10.936801499999996
  newton_iterations: 4
- parameter: 19.167244953726655
  frequency_hz: 19.1672449537
  initial_state: [-0.35177748855692964, -1.1344626229629076, 4.912460324893211, 0.0]
  metrics:
    stroke_amplitude_deg: 20.274168302131105
    mean_lift_N: 0.010873826839404766
    mean_lift_gf: 1.1088217525255581
    mean_drag_N: 0.005070548558419646
    lift_to_drag: 2.1445069925124325
    lift_coefficient: 1.366122055790148
    aero_power_W: 0.017096207121590507
    damping_power_W: 0.0
    input_power_W: 0.017096207315359754
    rotation_amplitude_deg: 64.99999879514115
    alpha_midstroke_deg: 25.000001204858854
    flip_phase_deg: -0.019288293947036888
    flip_duration: .nan
    floquet_multipliers:
    - [0.10093258303980854, 0.7075259063567506]
    - [0.10093258303980854, -0.7075259063567506]
    stable: true
    periodicity_residual: 2.155036623211688e-08
  verification: {status: verified, energy_balance_error: 1.1334048751345766e-08}
  stable: true
  collocation_multipliers:
  - [0.10092932183026213, 0.7075129293411166]
  - [0.10092932183026213, -0.7075129293411166]
  arclength: 11.136801499999995
  newton_iterations: 4
- parameter: 19.36527098208216
  frequency_hz: 19.3652709821
  initial_state: [-0.32849034169353986, -1.1344620997687953, 4.187572832983448, 0.0]
  metrics:
    stroke_amplitude_deg: 18.912157763766714
    mean_lift_N: 0.009667254489937247
    mean_lift_gf: 0.9857856138372683
    mean_drag_N: 0.004507914631745413
    lift_to_drag: 2.144507001498872
    lift_coefficient: 1.3673711151904089
    aero_power_W: 0.01434312331108329
    damping_power_W: 0.0
    input_power_W: 0.01434312347686185
    rotation_amplitude_deg: 64.99999864887965
    alpha_midstroke_deg: 25.00000135112035
    flip_phase_deg: -0.024134888494333376
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.001316170445631315, 0.7309990848791937]
    - [-0.001316170445631315, -0.7309990848791937]
    stable: true
    periodicity_residual: 1.0148518226550638e-07
  verification: {status: verified, energy_balance_error: 1.1558051462802717e-08}
  stable: true
  collocation_multipliers:
  - [-0.0013161519856444426, 0.7309982787869358]
  - [-0.0013161519856444426, -0.7309982787869358]
  arclength: 11.336801499999995
  newton_iterations: 3
- parameter: 19.563907059721075
  frequency_hz: 19.5639070597
  initial_state: [-0.3090666508845213, -1.1344614838347409, 3.6423302703369895, 0.0]
  metrics:
    stroke_amplitude_deg: 17.780259816518384
    mean_lift_N: 0.008727683647127305
    mean_lift_gf: 0.8899760516718048
    mean_drag_N: 0.004069785552825457
    lift_to_drag: 2.144507009974541
    lift_coefficient: 1.3684350187176002
    aero_power_W: 0.012312517740146118
    damping_power_W: 0.0
    input_power_W: 0.01231251788514906
    rotation_amplitude_deg: 64.99999850733501
    alpha_midstroke_deg: 25.000001492664996
    flip_phase_deg: 0.01882666667815359
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.09190497591976572, 0.7391464579750975]
    - [-0.09190497591976572, -0.7391464579750975]
    stable: true
    periodicity_residual: 1.7330432722537582e-08
  verification: {status: verified, energy_balance_error: 1.177687157881836e-08}
  stable: true
  collocation_multipliers:
  - [-0.0919060354850623, 0.7391685896595676]
  - [-0.0919060354850623, -0.7391685896595676]
  arclength: 11.536801499999994
  newton_iterations: 3
- parameter: 19.762907529285357
  frequency_hz: 19.7629075293
  initial_state: [-0.29239266459756064, -1.1344607657008536, 3.2145611162956143, 0.0]
  metrics:
    stroke_amplitude_deg: 16.81120896431893
    mean_lift_N: 0.007967204228984929
    mean_lift_gf: 0.8124287324402246
    mean_drag_N: 0.0037151681758153814
    lift_to_drag: 2.144507018780203
    lift_coefficient: 1.3693641407083565
    aero_power_W: 0.010745523634046404
    damping_power_W: 0.0
    input_power_W: 0.010745523763050907
    rotation_amplitude_deg: 64.99999836861217
    alpha_midstroke_deg: 25.000001631387825
    flip_phase_deg: 0.025883554499650054
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.173089015779409, 0.7368365284197]
    - [-0.173089015779409, -0.7368365284197]
    stable: true
    periodicity_residual: 4.6981135963675024e-08
  verification: {status: verified, energy_balance_error: 1.2005417893537703e-08}
  stable: true
  collocation_multipliers:
  - [-0.17308963211889059, 0.7368400731580538]
  - [-0.17308963211889059, -0.7368400731580538]
  arclength: 11.736801499999993
  newton_iterations: 3
- parameter: 19.96214440600115
  frequency_hz: 19.962144406
  initial_state: [-0.27779149832858824, -1.1344599356692637, 2.868834303437746, 0.0]
  metrics:
    stroke_amplitude_deg: 15.96437293072796
    mean_lift_N: 0.0073347650492512325
    mean_lift_gf: 0.7479378839105334
    mean_drag_N: 0.003420256942987648
    lift_to_drag: 2.1445070272539817
    lift_coefficient: 1.370189588821576
    aero_power_W: 0.009497036836741038
    damping_power_W: 0.0
    input_power_W: 0.009497036953055574
    rotation_amplitude_deg: 64.99999823157587
    alpha_midstroke_deg: 25.000001768424124
    flip_phase_deg: -0.019114083417508584
    flip_duration: .nan
    floquet_multipliers:
    - [-0.24635877645581344, 0.7269794778883187]
    - [-0.24635877645581344, -0.7269794778883187]
    stable: true
    periodicity_residual: 3.513923542625736e-08
  verification: {status: verified, energy_balance_error: 1.224745535925087e-08}
  stable: true
  collocation_multipliers:
  - [-0.24635813261433223, 0.7269752329209269]
  - [-0.24635813261433223, -0.7269752329209269]
  arclength: 11.936801499999993
  newton_iterations: 3
- parameter: 20.1615438965334
  frequency_hz: 20.1615438965
  initial_state: [-0.2648167549616103, -1.1344589836636334, 2.583127526598865, 0.0]
  metrics:
    stroke_amplitude_deg: 15.213092758698071
    mean_lift_N: 0.006798073047983809
    mean_lift_gf: 0.6932105304037371
    mean_drag_N: 0.0031699933527262656
    lift_to_drag: 2.1445070356811042
    lift_coefficient: 1.3709316411540449
    aero_power_W: 0.008478198890386143
    damping_power_W: 0.0
    input_power_W: 0.008478198996352646
    rotation_amplitude_deg: 64.99999809548906
    alpha_midstroke_deg: 25.00000190451094
    flip_phase_deg: -0.024722264121943366
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.3127860823319669, 0.7114833768916032]
    - [-0.3127860823319669, -0.7114833768916032]
    stable: true
    periodicity_residual: 1.6814546358828997e-08
  verification: {status: verified, energy_balance_error: 1.2498704380384648e-08}
  stable: true
  collocation_multipliers:
  - [-0.31278462188588596, 0.7114781530802926]
  - [-0.31278462188588596, -0.7114781530802926]
  arclength: 12.136801499999992
  newton_iterations: 3
- parameter: 20.361060230546855
  frequency_hz: 20.3610602305
  initial_state: [-0.25315654138714705, -1.1344578991810557, 2.3428834714286535, 0.0]
  metrics:
    stroke_amplitude_deg: 14.538813778075923
    mean_lift_N: 0.006335421030494647
    mean_lift_gf: 0.6460331540836725
    mean_drag_N: 0.002954255173913138
    lift_to_drag: 2.144507044089524
    lift_coefficient: 1.3716058479436792
    aero_power_W: 0.007631050074010155
    damping_power_W: 0.0
    input_power_W: 0.007631050171357499
    rotation_amplitude_deg: 64.99999795984809
    alpha_midstroke_deg: 25.000002040151912
    flip_phase_deg: 0.017804405354383917
    flip_duration: .nan
    floquet_multipliers:
    - [-0.37318538819868663, 0.6916824932312788]
    - [-0.37318538819868663, -0.6916824932312788]
    stable: true
    periodicity_residual: 2.2129936703412776e-09
  verification: {status: verified, energy_balance_error: 1.2756742721082854e-08}
  stable: true
  collocation_multipliers:
  - [-0.37318443674498325, 0.6916798991619049]
  - [-0.37318443674498325, -0.6916798991619049]
  arclength: 12.336801499999991
  newton_iterations: 3
- parameter: 20.560663405070088
  frequency_hz: 20.5606634051
  initial_state: [-0.24258325761652486, -1.1344566712583026, 2.1380201899822144, 0.0]
  metrics:
    stroke_amplitude_deg: 13.928052310606214
    mean_lift_N: 0.005931532748820823
    mean_lift_gf: 0.6048480111782131
    mean_drag_N: 0.002765918975132507
    lift_to_drag: 2.144507052502021
    lift_coefficient: 1.3722223180605957
    aero_power_W: 0.006915937241582296
    damping_power_W: 0.0
    input_power_W: 0.0069159373316276295
    rotation_amplitude_deg: 64.9999978242902
    alpha_midstroke_deg: 25.0000021757098
    flip_phase_deg: 0.0092833055318065
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.42820301553945006, 0.6685528209077901]
    - [-0.42820301553945006, -0.6685528209077901]
    stable: true
    periodicity_residual: 2.402277039561309e-09
  verification: {status: verified, energy_balance_error: 1.3019975290577677e-08}
  stable: true
  collocation_multipliers:
  - [-0.4282032021886539, 0.6685526464554341]
  - [-0.4282032021886539, -0.6685526464554341]
  arclength: 12.53680149999999
  newton_iterations: 3
- parameter: 20.760332883869673
  frequency_hz: 20.7603328839
  initial_state: [-0.23292510766808677, -1.1344552884512837, 1.9612962684986512, 0.0]
  metrics:
    stroke_amplitude_deg: 13.370654729127684
    mean_lift_N: 0.005575265826068217
    mean_lift_gf: 0.5685188954503543
    mean_drag_N: 0.0025997889807018587
    lift_to_drag: 2.1445070609396444
    lift_coefficient: 1.372790218591424
    aero_power_W: 0.006304698925016931
    damping_power_W: 0.0
    input_power_W: 0.006304699008780524
    rotation_amplitude_deg: 64.99999768854816
    alpha_midstroke_deg: 25.00000231145184
    flip_phase_deg: -0.0018339537515161878
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.47836916080576547, 0.6428324831342748]
    - [-0.47836916080576547, -0.6428324831342748]
    stable: true
    periodicity_residual: 4.215556056487297e-09
  verification: {status: verified, energy_balance_error: 1.3285898708209708e-08}
  stable: true
  collocation_multipliers:
  - [-0.4783703199780118, 0.6428342896375455]
  - [-0.4783703199780118, -0.6428342896375455]
  arclength: 12.73680149999999
  newton_iterations: 3
- parameter: 20.96005411275886
  frequency_hz: 20.9600541128
  initial_state: [-0.2240488521884016, -1.1344537388132876, 1.80735516813714, 0.0]
  metrics:
    stroke_amplitude_deg: 12.858771608915374
    mean_lift_N: 0.0052582553574988386
    mean_lift_gf: 0.5361928240019618
    mean_drag_N: 0.00245196457150161
    lift_to_drag: 2.144507069398081
    lift_coefficient: 1.3733159995461142
    aero_power_W: 0.005776722679536165
    damping_power_W: 0.0
    input_power_W: 0.005776722757835258
    rotation_amplitude_deg: 64.99999755242177
    alpha_midstroke_deg: 25.000002447578233
    flip_phase_deg: 0.023563897922903716
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5241287738030265, 0.6150962910829134]
    - [-0.5241287738030265, -0.6150962910829134]
    stable: true
    periodicity_residual: 1.0071131284590598e-08
  verification: {status: verified, energy_balance_error: 1.3554241078576721e-08}
  stable: true
  collocation_multipliers:
  - [-0.5241321271004489, 0.6151005126015159]
  - [-0.5241321271004489, -0.6151005126015159]
  arclength: 12.936801499999989
  newton_iterations: 3
- parameter: 21.159816478688096
  frequency_hz: 21.1598164787
  initial_state: [-0.215848845379767, -1.1344520098817952, 1.6721380073208367, 0.0]
  metrics:
    stroke_amplitude_deg: 12.38619093936309
    mean_lift_N: 0.004974071354092808
    mean_lift_gf: 0.5072141204277514
    mean_drag_N: 0.0023194473946079354
    lift_to_drag: 2.144507077701408
    lift_coefficient: 1.3738054900928582
    aero_power_W: 0.005316542355728769
    damping_power_W: 0.0
    input_power_W: 0.005316542429230685
    rotation_amplitude_deg: 64.99999741575158
    alpha_midstroke_deg: 25.00000258424842
    flip_phase_deg: -0.001328702388768996
    flip_duration: .nan
    floquet_multipliers:
    - [-0.5658634505137239, 0.5857982899338567]
    - [-0.5658634505137239, -0.5857982899338567]
    stable: true
    periodicity_residual: 2.3435427395904948e-08
  verification: {status: verified, energy_balance_error: 1.3825134913772314e-08}
  stable: true
  collocation_multipliers:
  - [-0.5658685393040437, 0.5858041848651432]
  - [-0.5658685393040437, -0.5858041848651432]
  arclength: 13.136801499999988
  newton_iterations: 3
- parameter: 21.35961205585692
  frequency_hz: 21.3596120559
  initial_state: [-0.20823976525742804, -1.1344500886722912, 1.5525066814711843, 0.0]
  metrics:
    stroke_amplitude_deg: 11.947918545613666
    mean_lift_N: 0.004717672454521697
    mean_lift_gf: 0.48106870893951525
    mean_drag_N: 0.0021998866239717487
    lift_to_drag: 2.144507086462599
    lift_coefficient: 1.3742607045226112
    aero_power_W: 0.004912308961238631
    damping_power_W: 0.0
    input_power_W: 0.004912309030492271
    rotation_amplitude_deg: 64.99999727841609
    alpha_midstroke_deg: 25.000002721583908
    flip_phase_deg: 0.0023227868092386868
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6039050470153255, 0.5553059661655907]
    - [-0.6039050470153255, -0.5553059661655907]
    stable: true
    periodicity_residual: 2.6351626265729906e-08
  verification: {status: verified, energy_balance_error: 1.4097981156935719e-08}
  stable: true
  collocation_multipliers:
  - [-0.6039065320474938, 0.5553071916276395]
  - [-0.6039065320474938, -0.5553071916276395]
  arclength: 13.336801499999988
  newton_iterations: 3
- parameter: 21.559434803630392
  frequency_hz: 21.5594348036
  initial_state: [-0.2011516081019148, -1.1344479616568761, 1.445992170209818, 0.0]
  metrics:
    stroke_amplitude_deg: 11.539842508489336
    mean_lift_N: 0.004485038409107286
    mean_lift_gf: 0.45734663815954335
    mean_drag_N: 0.0020914075870424723
    lift_to_drag: 2.144507095075487
    lift_coefficient: 1.3746882848525241
    aero_power_W: 0.004554781116686118
    damping_power_W: 0.0
    input_power_W: 0.004554781182151138
    rotation_amplitude_deg: 64.99999714031318
    alpha_midstroke_deg: 25.000002859686813
    flip_phase_deg: -0.009586487239785571
    flip_duration: .nan
    floquet_multipliers:
    - [-0.6385450730090233, 0.5239168832209042]
    - [-0.6385450730090233, -0.5239168832209042]
    stable: true
    periodicity_residual: 2.5523440478674764e-08
  verification: {status: verified, energy_balance_error: 1.4372813329966653e-08}
  stable: true
  collocation_multipliers:
  - [-0.6385439914291315, 0.5239155616167471]
  - [-0.6385439914291315, -0.5239155616167471]
  arclength: 13.536801499999987
  newton_iterations: 3
- parameter: 21.75928003738436
  frequency_hz: 21.7592800374
  initial_state: [-0.19452616431457068, -1.1344456147508777, 1.3506228203201591, 0.0]
  metrics:
    stroke_amplitude_deg: 11.158569596316026
    mean_lift_N: 0.004272916406586998
    mean_lift_gf: 0.43571621364961516
    mean_drag_N: 0.0019924934728029376
    lift_to_drag: 2.1445071037427685
    lift_coefficient: 1.3750892020411043
    aero_power_W: 0.004236639689315766
    damping_power_W: 0.0
    input_power_W: 0.004236639751381628
    rotation_amplitude_deg: 64.99999700136561
    alpha_midstroke_deg: 25.00000299863438
    flip_phase_deg: 0.01244875025031615
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6700440975227999, 0.49187810366626095]
    - [-0.6700440975227999, -0.49187810366626095]
    stable: true
    periodicity_residual: 1.869178127360581e-08
  verification: {status: verified, energy_balance_error: 1.4649785122332406e-08}
  stable: true
  collocation_multipliers:
  - [-0.6700406811897992, 0.4918750247451147]
  - [-0.6700406811897992, -0.4918750247451147]
  arclength: 13.736801499999986
  newton_iterations: 3
- parameter: 21.959144068835812
  frequency_hz: 21.9591440688
  initial_state: [-0.18831446818774783, -1.134443033304169, 1.2648037729594432, 0.0]
  metrics:
    stroke_amplitude_deg: 10.801240422124593
    mean_lift_N: 0.0040786411799008035
    mean_lift_gf: 0.41590565380642763
    mean_drag_N: 0.0019019014468089357
    lift_to_drag: 2.1445071124710817
    lift_coefficient: 1.3754664092529345
    aero_power_W: 0.003952009835399069
    damping_power_W: 0.0
    input_power_W: 0.003952009894399381
    rotation_amplitude_deg: 64.99999686150528
    alpha_midstroke_deg: 25.00000313849472
    flip_phase_deg: 0.022496841673501362
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6986342110765622, 0.4593933994876204]
    - [-0.6986342110765622, -0.4593933994876204]
    stable: true
    periodicity_residual: 1.5626616858244105e-08
  verification: {status: verified, energy_balance_error: 1.492919148096438e-08}
  stable: true
  collocation_multipliers:
  - [-0.6986295248170595, 0.45938963751116646]
  - [-0.6986295248170595, -0.45938963751116646]
  arclength: 13.936801499999985
  newton_iterations: 3
- parameter: 22.159023955331552
  frequency_hz: 22.1590239553
  initial_state: [-0.18247490838130234, -1.1344402020892372, 1.1872301293161334, 0.0]
  metrics:
    stroke_amplitude_deg: 10.465427842452813
    mean_lift_N: 0.0039000044389012646
    mean_lift_gf: 0.39768977570335073
    mean_drag_N: 0.001818601766452808
    lift_to_drag: 2.14450712126396
    lift_coefficient: 1.3758226129514968
    aero_power_W: 0.0036961198918237636
    damping_power_W: 0.0
    input_power_W: 0.003696119948045957
    rotation_amplitude_deg: 64.99999672067774
    alpha_midstroke_deg: 25.00000327932226
    flip_phase_deg: 0.018126730718309687
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7245264293319369, 0.42663381965369707]
    - [-0.7245264293319369, -0.42663381965369707]
    stable: true
    periodicity_residual: 9.132839180139082e-09
  verification: {status: verified, energy_balance_error: 1.521113880438383e-08}
  stable: true
  collocation_multipliers:
  - [-0.7245208184584957, 0.42662989504147625]
  - [-0.7245208184584957, -0.42662989504147625]
  arclength: 14.136801499999985
  newton_iterations: 3
- parameter: 22.35891732138761
  frequency_hz: 22.3589173214
  initial_state: [-0.17697180410172447, -1.134437105289262, 1.1168233481713845, 0.0]
  metrics:
    stroke_amplitude_deg: 10.149055666752421
    mean_lift_N: 0.0037351583760938277
    mean_lift_gf: 0.38088015541431863
    mean_drag_N: 0.0017417327849489224
    lift_to_drag: 2.144507130124076
    lift_coefficient: 1.3761595338037664
    aero_power_W: 0.0034650532732856975
    damping_power_W: 0.0
    input_power_W: 0.0034650533269793673
    rotation_amplitude_deg: 64.99999657883791
    alpha_midstroke_deg: 25.000003421162088
    flip_phase_deg: 0.014790488616487109
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7479119232865005, 0.3937429729252288]
    - [-0.7479119232865005, -0.3937429729252288]
    stable: true
    periodicity_residual: 2.2140852307131817e-09
  verification: {status: verified, energy_balance_error: 1.5495770099128747e-08}
  stable: true
  collocation_multipliers:
  - [-0.7479055161019827, 0.39373891519158266]
  - [-0.7479055161019827, -0.39373891519158266]
  arclength: 14.336801499999984
  newton_iterations: 3
- parameter: 22.558822229215895
  frequency_hz: 22.5588222292
  initial_state: [-0.1717743144069111, -1.1344337264861672, 1.0526838581395945, 0.0]
  metrics:
    stroke_amplitude_deg: 9.850330792290055
    mean_lift_N: 0.0035825431367941495
    mean_lift_gf: 0.3653177320281798
    mean_drag_N: 0.0016705671301123113
    lift_to_drag: 2.144507139053608
    lift_coefficient: 1.376478795327672
    aero_power_W: 0.0032555648620906565
    damping_power_W: 0.0
    input_power_W: 0.003255564913473653
    rotation_amplitude_deg: 64.9999964359489
    alpha_midstroke_deg: 25.000003564051102
    flip_phase_deg: 0.020505662767226828
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7689644794920889, 0.36084097811638766]
    - [-0.7689644794920889, -0.36084097811638766]
    stable: true
    periodicity_residual: 9.657226203994998e-10
  verification: {status: verified, energy_balance_error: 1.5783127582372117e-08}
  stable: true
  collocation_multipliers:
  - [-0.7689578422223255, 0.36083724000598866]
  - [-0.7689578422223255, -0.36083724000598866]
  arclength: 14.536801499999983
  newton_iterations: 3
- parameter: 22.758737083187963
  frequency_hz: 22.7587370832
  initial_state: [-0.1668555903978241, -1.1344300486486194, 0.994055210813192, 0.0]
  metrics:
    stroke_amplitude_deg: 9.567693425950868
    mean_lift_N: 0.0034408314756205695
    mean_lift_gf: 0.3508671641815064
    mean_drag_N: 0.0016044858972572376
    lift_to_drag: 2.144507148054366
    lift_coefficient: 1.376781920039415
    aero_power_W: 0.0030649430135292204
    damping_power_W: 0.0
    input_power_W: 0.0030649430627928834
    rotation_amplitude_deg: 64.99999629197468
    alpha_midstroke_deg: 25.000003708025336
    flip_phase_deg: 0.020131905894777657
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7878439214378786, 0.3280297354447239]
    - [-0.7878439214378786, -0.3280297354447239]
    stable: true
    periodicity_residual: 7.842230929028505e-09
  verification: {status: verified, energy_balance_error: 1.6073271841635393e-08}
  stable: true
  collocation_multipliers:
  - [-0.7878374040675121, 0.32802662144517747]
  - [-0.7878374040675121, -0.32802662144517747]
  arclength: 14.736801499999983
  newton_iterations: 3
- parameter: 22.95866055826497
  frequency_hz: 22.9586605583
  initial_state: [-0.16219210754132532, -1.134426054119954, 0.9402965929226473, 0.0]
  metrics:
    stroke_amplitude_deg: 9.299777911370091
    mean_lift_N: 0.003308885954182968
    mean_lift_gf: 0.33741246543753145
    mean_drag_N: 0.001542958690151704
    lift_to_drag: 2.1445071571278667
    lift_coefficient: 1.3770703301600202
    aero_power_W: 0.002890904400094122
    damping_power_W: 0.0
    input_power_W: 0.0028909044474073092
    rotation_amplitude_deg: 64.99999614689237
    alpha_midstroke_deg: 25.000003853107636
    flip_phase_deg: 0.009500702266976876
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8046970446291344, 0.29539564907120713]
    - [-0.8046970446291344, -0.29539564907120713]
    stable: true
    periodicity_residual: 1.2353049874978203e-08
  verification: {status: verified, energy_balance_error: 1.6366223126005962e-08}
  stable: true
  collocation_multipliers:
  - [-0.8046909247867842, 0.2953930469446576]
  - [-0.8046909247867842, -0.2953930469446576]
  arclength: 14.936801499999982
  newton_iterations: 3
- parameter: 23.15859154564605
  frequency_hz: 23.1585915456
  initial_state: [-0.15776313363574776, -1.134421724606027, 0.8908614884795029, 0.0]
  metrics:
    stroke_amplitude_deg: 9.04538386139155
    mean_lift_N: 0.003185725433932166
    mean_lift_gf: 0.32485358750767757
    mean_drag_N: 0.0014855279963765162
    lift_to_drag: 2.144507166275394
    lift_coefficient: 1.3773446429363532
    aero_power_W: 0.002731512874353935
    damping_power_W: 0.0
    input_power_W: 0.0027315129198667303
    rotation_amplitude_deg: 64.99999600067405
    alpha_midstroke_deg: 25.00000399932595
    flip_phase_deg: -0.007258555473465174
    flip_duration: .nan
    floquet_multipliers:
    - [-0.819659125180173, 0.26301127849157363]
    - [-0.819659125180173, -0.26301127849157363]
    stable: true
    periodicity_residual: 1.3840248036566412e-08
  verification: {status: verified, energy_balance_error: 1.666211974483751e-08}
  stable: true
  collocation_multipliers:
  - [-0.8196536844153738, 0.26300918655830846]
  - [-0.8196536844153738, -0.26300918655830846]
  arclength: 15.136801499999981
  newton_iterations: 3
- parameter: 23.3585291109807
  frequency_hz: 23.358529111
  initial_state: [-0.15355030033232417, -1.1344170411629788, 0.8452809300675568, 0.0]
  metrics:
    stroke_amplitude_deg: 8.803447911742868
    mean_lift_N: 0.0030704985557635845
    mean_lift_gf: 0.31310371592374403
    mean_drag_N: 0.0014317968206613752
    lift_to_drag: 2.14450717549803
    lift_coefficient: 1.3776055610520797
    aero_power_W: 0.0025851161526140314
    damping_power_W: 0.0
    input_power_W: 0.0025851161964598303
    rotation_amplitude_deg: 64.99999585330151
    alpha_midstroke_deg: 25.00000414669848
    flip_phase_deg: -0.02085493207503904
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8328556098516824, 0.23093793404748525]
    - [-0.8328556098516824, -0.23093793404748525]
    stable: true
    periodicity_residual: 1.7138976272417017e-08
  verification: {status: verified, energy_balance_error: 1.6960861957929327e-08}
  stable: true
  collocation_multipliers:
  - [-0.8328507323062831, 0.2309363933822787]
  - [-0.8328507323062831, -0.2309363933822787]
  arclength: 15.33680149999998
  newton_iterations: 3
- parameter: 23.55847246187874
  frequency_hz: 23.5584724619
  initial_state: [-0.14953725470703008, -1.13441198418491, 0.8031502187748574, 0.0]
  metrics:
    stroke_amplitude_deg: 8.573019435829938
    mean_lift_N: 0.0029624625385805373
    mean_lift_gf: 0.3020871080930325
    mean_drag_N: 0.0013814187984925723
    lift_to_drag: 2.1445071847966934
    lift_coefficient: 1.3778551609389371
    aero_power_W: 0.002450295893738644
    damping_power_W: 0.0
    input_power_W: 0.002450295936036864
    rotation_amplitude_deg: 64.99999570475883
    alpha_midstroke_deg: 25.000004295241173
    flip_phase_deg: 0.02062663890947404
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8444018292238322, 0.1992275450870732]
    - [-0.8444018292238322, -0.1992275450870732]
    stable: true
    periodicity_residual: 1.922203639866828e-08
  verification: {status: verified, energy_balance_error: 1.72624942939717e-08}
  stable: true
  collocation_multipliers:
  - [-0.8443979182411823, 0.19922635431113994]
  - [-0.8443979182411823, -0.19922635431113994]
  arclength: 15.53680149999998
  newton_iterations: 3
- parameter: 23.758420922389337
  frequency_hz: 23.7584209224
  initial_state: [-0.14570937341860762, -1.1344065333914712, 0.7641182966665331, 0.0]
  metrics:
    stroke_amplitude_deg: 8.353251692556062
    mean_lift_N: 0.0028609660744151675
    mean_lift_gf: 0.29173734908609644
    mean_drag_N: 0.0013340902199768957
    lift_to_drag: 2.1445071941721565
    lift_coefficient: 1.3780945006216445
    aero_power_W: 0.002325827966576959
    damping_power_W: 0.0
    input_power_W: 0.0023258280074348377
    rotation_amplitude_deg: 64.99999555502875
    alpha_midstroke_deg: 25.000004444971253
    flip_phase_deg: -0.00024855373406213604
    flip_duration: .nan
    floquet_multipliers:
    - [-0.8544060051894271, 0.16792331826731488]
    - [-0.8544060051894271, -0.16792331826731488]
    stable: true
    periodicity_residual: 1.888725579777679e-08
  verification: {status: verified, energy_balance_error: 1.7567024982787585e-08}
  stable: true
  collocation_multipliers:
  - [-0.8544027778261999, 0.1679224637525316]
  - [-0.8544027778261999, -0.1679224637525316]
  arclength: 15.736801499999979
  newton_iterations: 3
- parameter: 23.958373912765325
  frequency_hz: 23.9583739128
  initial_state: [-0.14205352630878404, -1.1344006678153566, 0.7278791695259043, 0.0]
  metrics:
    stroke_amplitude_deg: 8.143392816460768
    mean_lift_N: 0.0027654354123292377
    mean_lift_gf: 0.2819959325895426
    mean_drag_N: 0.0012895435406579954
    lift_to_drag: 2.1445072036250608
    lift_coefficient: 1.3783218621989486
    aero_power_W: 0.0022106505515755
    damping_power_W: 0.0
    input_power_W: 0.0022106505910897546
    rotation_amplitude_deg: 64.99999540409853
    alpha_midstroke_deg: 25.000004595901473
    flip_phase_deg: -0.01954696897966995
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.862967833207282, 0.13706144086130964]
    - [-0.862967833207282, -0.13706144086130964]
    stable: true
    periodicity_residual: 1.6450959585098397e-08
  verification: {status: verified, energy_balance_error: 1.7874491280872383e-08}
  stable: true
  collocation_multipliers:
  - [-0.8629652993856414, 0.1370609754147216]
  - [-0.8629652993856414, -0.1370609754147216]
  arclength: 15.936801499999978
  newton_iterations: 3
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610862, -1.1343993925842326, 0.720660813901104, 0.0]
  metrics:
    stroke_amplitude_deg: 8.10088494312928
    mean_lift_N: 0.0027462503098209605
    mean_lift_gf: 0.2800395965820092
    mean_drag_N: 0.001280597380435993
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.3783683070998727
    aero_power_W: 0.002187753747827754
    damping_power_W: 0.0
    input_power_W: 0.00218775378707352
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.017617545889252007
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8645769873413836, 0.1306952114474021]
    - [-0.8645769873413836, -0.1306952114474021]
    stable: true
    periodicity_residual: 1.7554636955016986e-08
  verification: {status: verified, energy_balance_error: 1.793884035632667e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751706260567, 0.13069485378557985]
  - [-0.8645751706260567, -0.13069485378557985]
  arclength: 15.978436944373339
  newton_iterations: 2
