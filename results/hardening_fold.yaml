format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: 'branch traced from 12 to 24: 84 points (84 verified), 2 folds', code: complete}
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
    solve_time_s: 0.021555739999712387
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.03136955100035266
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 0.11359439499938162
    jacobian_evaluations: 192
    rejected_steps: 1
    event_mesh_renewals: 0
    folds_stepped_over: 0
    points: 84
    continuation_time_s: 0.11364244499964116
    start_time_s: 0.04916912900080206
    start: harmonic balance
    verification_time_s: 0.7210335130002932
    total_time_s: 0.8838450870007364
    retraced_folds: []
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.11935989500034339
  wall_time_s: 1.0080885699999271
  date: '2026-12-17T09:44:48Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 84
  special_points:
  - kind: fold
    parameter: 19.850609463139424
    frequency_hz: 19.8506094631
    between_points: [44, 45]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173339166653
    mean_lift_gf: 16.53286818319892
    aero_power_W: 0.9712803610906333
    collocation_multipliers:
    - [0.999999997170413, 0.0]
    - [0.07994307978478665, 0.0]
    floquet_multipliers:
    - [0.07994566830548777, 0.0]
    - [1.0000217648699534, 0.0]
    periodicity_residual: 5.296558098420037e-07
  - kind: fold
    parameter: 18.552229383251042
    frequency_hz: 18.5522293833
    between_points: [54, 55]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.224291372711164
    mean_lift_gf: 2.6062217662992664
    aero_power_W: 0.06122356655961759
    collocation_multipliers:
    - [1.0000035502036082, 0.0]
    - [0.34375208542592695, 0.0]
    floquet_multipliers:
    - [0.3437644738252089, 0.0]
    - [0.9999974534592855, 0.0]
    periodicity_residual: 1.5239995599984514e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25271938369153, parameter: 16.39057373880296, frequency_hz: 16.39057373878552,
      stable: true}
    mean_lift: {value_gf: 22.563708174042475, parameter: 18.65257987483952, frequency_hz: 18.652579874880114,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139424, sweep: increasing, from_stroke_amplitude_deg: 76.24173339166653,
    to_stroke_amplitude_deg: 16.434142829912968}
  - {direction: up, parameter: 18.552229383251042, sweep: decreasing, from_stroke_amplitude_deg: 32.224291372711164,
    to_stroke_amplitude_deg: 95.22598883612731}
  hysteresis_band: [18.552229383251042, 19.850609463139424]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128386, -1.134464007689319, 74.13498930682447, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409615
    mean_lift_N: 0.08172624919103932
    mean_lift_gf: 8.333758132597708
    mean_drag_N: 0.03810957569981907
    lift_to_drag: 2.1445069300896815
    lift_coefficient: 1.35209107679912
    aero_power_W: 0.34994512540876943
    damping_power_W: 0.0
    input_power_W: 0.3499451284297925
    rotation_amplitude_deg: 64.99999984172746
    alpha_midstroke_deg: 25.000000158272552
    flip_phase_deg: -0.016131280608437094
    flip_duration: .nan
    floquet_multipliers:
    - [-0.10161959193398362, 0.2040713310280259]
    - [-0.10161959193398362, -0.2040713310280259]
    stable: true
    periodicity_residual: 2.3035932028952738e-08
  verification: {status: verified, energy_balance_error: 8.632847830723402e-09}
  stable: true
  collocation_multipliers:
  - [-0.10161457927055918, 0.20406672274863644]
  - [-0.10161457927055918, -0.20406672274863644]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957435, -1.134464007817954, 74.92831473669311, 0.0]
  metrics:
    stroke_amplitude_deg: 89.4476539180411
    mean_lift_N: 0.08276880599923044
    mean_lift_gf: 8.440069340624008
    mean_drag_N: 0.03859572792354022
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.3519591114803131
    aero_power_W: 0.35663947522107664
    damping_power_W: 0.0
    input_power_W: 0.3566394783244938
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261947
    flip_phase_deg: -0.033068794972268487
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922257398175661, 0.20437177129232095]
    - [-0.09922257398175661, -0.20437177129232095]
    stable: true
    periodicity_residual: 7.275940125402164e-09
  verification: {status: verified, energy_balance_error: 8.701832867653528e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427544336208, 0.2043732887811192]
  - [-0.09922427544336208, -0.2043732887811192]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.1265125875149
  frequency_hz: 12.1265125875
  initial_state: [1.1227658021923883, -1.1344640080155604, 76.19820934896863, 0.0]
  metrics:
    stroke_amplitude_deg: 89.77761070053302
    mean_lift_N: 0.08444869413962869
    mean_lift_gf: 8.611370257899353
    mean_drag_N: 0.03937907262825181
    lift_to_drag: 2.1445069297808317
    lift_coefficient: 1.3517537387197809
    aero_power_W: 0.3675148978403507
    damping_power_W: 0.0
    input_power_W: 0.36751490107820006
    rotation_amplitude_deg: 64.9999998468744
    alpha_midstroke_deg: 25.0000001531256
    flip_phase_deg: -0.024781203837065387
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09540609898675391, 0.2048154482922887]
    - [-0.09540609898675391, -0.2048154482922887]
    stable: true
    periodicity_residual: 2.539845784197854e-07
  verification: {status: verified, energy_balance_error: 8.810117271443894e-09}
  stable: true
  collocation_multipliers:
  - [-0.09540929837177603, 0.20481748578606535]
  - [-0.09540929837177603, -0.20481748578606535]
  arclength: 0.13
  newton_iterations: 2
- parameter: 12.251033893283847
  frequency_hz: 12.2510338933
  initial_state: [1.113656542231291, -1.134464008312085, 78.23105901936609, 0.0]
  metrics:
    stroke_amplitude_deg: 90.29406655248678
    mean_lift_N: 0.08716594827702304
    mean_lift_gf: 8.88845306776759
    mean_drag_N: 0.040646149041671895
    lift_to_drag: 2.1445069294918286
    lift_coefficient: 1.3514361202232699
    aero_power_W: 0.3853352797178155
    damping_power_W: 0.0
    input_power_W: 0.38533528315093984
    rotation_amplitude_deg: 64.99999985169332
    alpha_midstroke_deg: 25.00000014830668
    flip_phase_deg: -0.01727878917286474
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.08934533419245255, 0.2054333237077471]
    - [-0.08934533419245255, -0.2054333237077471]
    stable: true
    periodicity_residual: 3.4365475564684346e-07
  verification: {status: verified, energy_balance_error: 8.909447150272182e-09}
  stable: true
  collocation_multipliers:
  - [-0.08933191995869263, 0.20542173993698937]
  - [-0.08933191995869263, -0.20542173993698937]
  arclength: 0.258
  newton_iterations: 2
- parameter: 12.445506217628667
  frequency_hz: 12.4455062176
  initial_state: [1.0983168807337962, -1.1344640087318731, 81.40878092605381, 0.0]
  metrics:
    stroke_amplitude_deg: 91.0729210515212
    mean_lift_N: 0.09148218258349189
    mean_lift_gf: 9.328586477899373
    mean_drag_N: 0.04265884215316968
    lift_to_drag: 2.1445069290680334
    lift_coefficient: 1.350969125283777
    aero_power_W: 0.414215271859859
    damping_power_W: 0.0
    input_power_W: 0.4142152755865569
    rotation_amplitude_deg: 64.99999985876369
    alpha_midstroke_deg: 25.00000014123632
    flip_phase_deg: -0.011094538819816367
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07998101872700816, 0.2061791187057231]
    - [-0.07998101872700816, -0.2061791187057231]
    stable: true
    periodicity_residual: 2.212064213868011e-07
  verification: {status: verified, energy_balance_error: 8.997007388118239e-09}
  stable: true
  collocation_multipliers:
  - [-0.07997567284394408, 0.2061727171855814]
  - [-0.07997567284394408, -0.2061727171855814]
  arclength: 0.458
  newton_iterations: 2
- parameter: 12.639859431133383
  frequency_hz: 12.6398594311
  initial_state: [1.0816461940541278, -1.1344640091052123, 84.58621115212509, 0.0]
  metrics:
    stroke_amplitude_deg: 91.81756444224625
    mean_lift_N: 0.09588007392938304
    mean_lift_gf: 9.777046588731427
    mean_drag_N: 0.04470961256749241
    lift_to_drag: 2.144506928675463
    lift_coefficient: 1.350532084537108
    aero_power_W: 0.4443498243090305
    damping_power_W: 0.0
    input_power_W: 0.44434982841638687
    rotation_amplitude_deg: 64.99999986531652
    alpha_midstroke_deg: 25.000000134683486
    flip_phase_deg: 0.030098854237324196
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07073347284606224, 0.20666785043916172]
    - [-0.07073347284606224, -0.20666785043916172]
    stable: true
    periodicity_residual: 2.7691601351705317e-07
  verification: {status: verified, energy_balance_error: 9.243519590337052e-09}
  stable: true
  collocation_multipliers:
  - [-0.07073364069884223, 0.2066668036369507]
  - [-0.07073364069884223, -0.2066668036369507]
  arclength: 0.658
  newton_iterations: 2
- parameter: 12.834088311385834
  frequency_hz: 12.8340883114
  initial_state: [1.0636646408469306, -1.134464009438538, 87.76160405314127, 0.0]
  metrics:
    stroke_amplitude_deg: 92.52794598033154
    mean_lift_N: 0.10035464743545305
    mean_lift_gf: 10.233326103761534
    mean_drag_N: 0.0467961404603508
    lift_to_drag: 2.144506928311343
    lift_coefficient: 1.3501255971251527
    aero_power_W: 0.4757266518671457
    damping_power_W: 0.0
    input_power_W: 0.4757266563072878
    rotation_amplitude_deg: 64.99999987139647
    alpha_midstroke_deg: 25.000000128603524
    flip_phase_deg: -0.009180563388216318
    flip_duration: .nan
    floquet_multipliers:
    - [-0.061589497552254784, 0.20690918192374183]
    - [-0.061589497552254784, -0.20690918192374183]
    stable: true
    periodicity_residual: 3.3616237456809933e-07
  verification: {status: verified, energy_balance_error: 9.333389307636998e-09}
  stable: true
  collocation_multipliers:
  - [-0.06160561898817356, 0.2069293566264459]
  - [-0.06160561898817356, -0.2069293566264459]
  arclength: 0.8580000000000001
  newton_iterations: 2
- parameter: 13.028186981411656
  frequency_hz: 13.0281869814
  initial_state: [1.0443917618897807, -1.1344640097372618, 90.93366156908387, 0.0]
  metrics:
    stroke_amplitude_deg: 93.20425417835129
    mean_lift_N: 0.10490079037685837
    mean_lift_gf: 10.696903670148151
    mean_drag_N: 0.04891604172905142
    lift_to_drag: 2.1445069279707765
    lift_coefficient: 1.3497455194936967
    aero_power_W: 0.5083293715063696
    damping_power_W: 0.0
    input_power_W: 0.5083293763245708
    rotation_amplitude_deg: 64.99999987704409
    alpha_midstroke_deg: 25.000000122955914
    flip_phase_deg: -0.037159987765591165
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.05253567209058199, 0.2069102969728701]
    - [-0.05253567209058199, -0.2069102969728701]
    stable: true
    periodicity_residual: 9.87937701131515e-09
  verification: {status: verified, energy_balance_error: 9.478502317163814e-09}
  stable: true
  collocation_multipliers:
  - [-0.05253551397225521, 0.20691026990751335]
  - [-0.05253551397225521, -0.20691026990751335]
  arclength: 1.058
  newton_iterations: 2
- parameter: 13.22215005386368
  frequency_hz: 13.2221500539
  initial_state: [1.0238438322928534, -1.1344640100059291, 94.10124002857268, 0.0]
  metrics:
    stroke_amplitude_deg: 93.84634570366303
    mean_lift_N: 0.10951262849649214
    mean_lift_gf: 11.167180280370172
    mean_drag_N: 0.051066577162351155
    lift_to_drag: 2.1445069276589455
    lift_coefficient: 1.349391215479679
    aero_power_W: 0.5421325064600572
    damping_power_W: 0.0
    input_power_W: 0.5421325117035347
    rotation_amplitude_deg: 64.99999988229467
    alpha_midstroke_deg: 25.00000011770533
    flip_phase_deg: 0.029276297859478186
    flip_duration: .nan
    floquet_multipliers:
    - [-0.043558746680086094, 0.2066763813654046]
    - [-0.043558746680086094, -0.2066763813654046]
    stable: true
    periodicity_residual: 1.9675785694208235e-07
  verification: {status: verified, energy_balance_error: 9.671948145249338e-09}
  stable: true
  collocation_multipliers:
  - [-0.043544591643772335, 0.20665903407268826]
  - [-0.043544591643772335, -0.20665903407268826]
  arclength: 1.258
  newton_iterations: 2
- parameter: 13.415971038144656
  frequency_hz: 13.4159710381
  initial_state: [1.0020361285743622, -1.1344640102484014, 97.26364438243444, 0.0]
  metrics:
    stroke_amplitude_deg: 94.45421540045011
    mean_lift_N: 0.11418418346886239
    mean_lift_gf: 11.643546314884532
    mean_drag_N: 0.05324495902145949
    lift_to_drag: 2.1445069273664457
    lift_coefficient: 1.3490610637416107
    aero_power_W: 0.5771065126157178
    damping_power_W: 0.0
    input_power_W: 0.5771065182179161
    rotation_amplitude_deg: 64.99999988718078
    alpha_midstroke_deg: 25.00000011281922
    flip_phase_deg: 0.018617398835298647
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03464543644659709, 0.206209954053123]
    - [-0.03464543644659709, -0.206209954053123]
    stable: true
    periodicity_residual: 3.0001929278973163e-07
  verification: {status: verified, energy_balance_error: 9.707390568325778e-09}
  stable: true
  collocation_multipliers:
  - [-0.03464452715200937, 0.20620743432421357]
  - [-0.03464452715200937, -0.20620743432421357]
  arclength: 1.458
  newton_iterations: 2
- parameter: 13.609643813355875
  frequency_hz: 13.6096438134
  initial_state: [0.9789814282517622, -1.1344640104679482, 100.4202902311239, 0.0]
  metrics:
    stroke_amplitude_deg: 95.02776753708454
    mean_lift_N: 0.11890879635226495
    mean_lift_gf: 12.12532275060953
    mean_drag_N: 0.055448082190808184
    lift_to_drag: 2.144506927093988
    lift_coefficient: 1.348751630245634
    aero_power_W: 0.6132124173738585
    damping_power_W: 0.0
    input_power_W: 0.6132124234590908
    rotation_amplitude_deg: 64.99999989173124
    alpha_midstroke_deg: 25.00000010826876
    flip_phase_deg: 0.018333756759868734
    flip_duration: .nan
    floquet_multipliers:
    - [-0.025782341955301075, 0.20551158561218663]
    - [-0.025782341955301075, -0.20551158561218663]
    stable: true
    periodicity_residual: 3.028276022797239e-07
  verification: {status: verified, energy_balance_error: 9.92353071341299e-09}
  stable: true
  collocation_multipliers:
  - [-0.025787493400974096, 0.20551793569961632]
  - [-0.025787493400974096, -0.20551793569961632]
  arclength: 1.658
  newton_iterations: 2
- parameter: 13.803161433259012
  frequency_hz: 13.8031614333
  initial_state: [0.9546902233920648, -1.1344640106673634, 103.57087502552102, 0.0]
  metrics:
    stroke_amplitude_deg: 95.56680493143284
    mean_lift_N: 0.12367941543294296
    mean_lift_gf: 12.611790512860452
    mean_drag_N: 0.057672658402268616
    lift_to_drag: 2.1445069268400134
    lift_coefficient: 1.3484620465622799
    aero_power_W: 0.6504044951394631
    damping_power_W: 0.0
    input_power_W: 0.6504045016347969
    rotation_amplitude_deg: 64.99999989597211
    alpha_midstroke_deg: 25.000000104027887
    flip_phase_deg: 0.028774514033115813
    flip_duration: .nan
    floquet_multipliers:
    - [-0.016955728000715018, 0.2045795124069382]
    - [-0.016955728000715018, -0.2045795124069382]
    stable: true
    periodicity_residual: 4.3924326287070655e-07
  verification: {status: verified, energy_balance_error: 9.986606504144157e-09}
  stable: true
  collocation_multipliers:
  - [-0.016965549428504256, 0.20459733087462875]
  - [-0.016965549428504256, -0.20459733087462875]
  arclength: 1.8579999999999999
  newton_iterations: 2
- parameter: 13.99651590179846
  frequency_hz: 13.9965159018
  initial_state: [0.9291715118935978, -1.1344640108490465, 106.71542732463072, 0.0]
  metrics:
    stroke_amplitude_deg: 96.07121395152498
    mean_lift_N: 0.12848883012938517
    mean_lift_gf: 13.102214326950097
    mean_drag_N: 0.05991532530649689
    lift_to_drag: 2.1445069266018413
    lift_coefficient: 1.3481912538129939
    aero_power_W: 0.6886316757047353
    damping_power_W: 0.0
    input_power_W: 0.6886316826568746
    rotation_amplitude_deg: 64.9999998999273
    alpha_midstroke_deg: 25.000000100072704
    flip_phase_deg: -0.03709944188761906
    flip_duration: .nan
    floquet_multipliers:
    - [-0.008152162091914158, 0.2034092079788568]
    - [-0.008152162091914158, -0.2034092079788568]
    stable: true
    periodicity_residual: 1.7226386632682772e-08
  verification: {status: verified, energy_balance_error: 1.0095584452137774e-08}
  stable: true
  collocation_multipliers:
  - [-0.008152079027801386, 0.2034091851532102]
  - [-0.008152079027801386, -0.2034091851532102]
  arclength: 2.058
  newton_iterations: 2
- parameter: 14.18969964642117
  frequency_hz: 14.1896996464
  initial_state: [0.9024307205418365, -1.134464011015043, 109.85386712961734, 0.0]
  metrics:
    stroke_amplitude_deg: 96.54063266723239
    mean_lift_N: 0.13332880303092856
    mean_lift_gf: 13.595754210757859
    mean_drag_N: 0.062172241735714916
    lift_to_drag: 2.1445069263818692
    lift_coefficient: 1.347937837850242
    aero_power_W: 0.7278298694661857
    damping_power_W: 0.0
    input_power_W: 0.7278298769315811
    rotation_amplitude_deg: 64.99999990361773
    alpha_midstroke_deg: 25.000000096382266
    flip_phase_deg: -0.003795372162116168
    flip_duration: .nan
    floquet_multipliers:
    - [0.0006423389706630631, 0.2019942598082879]
    - [0.0006423389706630631, -0.2019942598082879]
    stable: true
    periodicity_residual: 2.927112250040285e-07
  verification: {status: verified, energy_balance_error: 1.0257060955559267e-08}
  stable: true
  collocation_multipliers:
  - [0.0006538451936303445, 0.2019752074503552]
  - [0.0006538451936303445, -0.2019752074503552]
  arclength: 2.258
  newton_iterations: 2
- parameter: 14.382703359330655
  frequency_hz: 14.3827033593
  initial_state: [0.8744713041493039, -1.1344640111671285, 112.98645285655444, 0.0]
  metrics:
    stroke_amplitude_deg: 96.97487478440183
    mean_lift_N: 0.1381909958689959
    mean_lift_gf: 14.091559897518101
    mean_drag_N: 0.06443951949153212
    lift_to_drag: 2.1445069261752536
    lift_coefficient: 1.3476987207272015
    aero_power_W: 0.7679300342721015
    damping_power_W: 0.0
    input_power_W: 0.7679300421526836
    rotation_amplitude_deg: 64.99999990706286
    alpha_midstroke_deg: 25.000000092937142
    flip_phase_deg: 0.0248017973141447
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.009442085779675057, 0.2003249624055284]
    - [0.009442085779675057, -0.2003249624055284]
    stable: true
    periodicity_residual: 3.106591287255641e-07
  verification: {status: verified, energy_balance_error: 1.02621093631147e-08}
  stable: true
  collocation_multipliers:
  - [0.009444878458684105, 0.20031808213215316]
  - [0.009444878458684105, -0.20031808213215316]
  arclength: 2.458
  newton_iterations: 2
- parameter: 14.575517934807342
  frequency_hz: 14.5755179348
  initial_state: [0.8452939304895474, -1.1344640113068252, 116.11328401896355, 0.0]
  metrics:
    stroke_amplitude_deg: 97.3734303423513
    mean_lift_N: 0.14306613293821635
    mean_lift_gf: 14.588685528515482
    mean_drag_N: 0.06671283324146497
    lift_to_drag: 2.1445069259821876
    lift_coefficient: 1.3474742583994153
    aero_power_W: 0.808849809253857
    damping_power_W: 0.0
    input_power_W: 0.8088498177139051
    rotation_amplitude_deg: 64.99999991027975
    alpha_midstroke_deg: 25.00000008972024
    flip_phase_deg: 0.015649799924827987
    flip_duration: .nan
    floquet_multipliers:
    - [0.018262050868228925, 0.19838867039231448]
    - [0.018262050868228925, -0.19838867039231448]
    stable: true
    periodicity_residual: 3.4415025041124744e-07
  verification: {status: verified, energy_balance_error: 1.0459355891823987e-08}
  stable: true
  collocation_multipliers:
  - [0.018263917181066583, 0.198382805626131]
  - [0.018263917181066583, -0.198382805626131]
  arclength: 2.6580000000000004
  newton_iterations: 2
- parameter: 14.768132726966574
  frequency_hz: 14.768132727
  initial_state: [0.8148961436356986, -1.1344640114354574, 119.2345669671265, 0.0]
  metrics:
    stroke_amplitude_deg: 97.73584286325146
    mean_lift_N: 0.1479444494585015
    mean_lift_gf: 15.086135373292764
    mean_drag_N: 0.0689876295937794
    lift_to_drag: 2.1445069258016893
    lift_coefficient: 1.347262892471197
    aero_power_W: 0.8504981793714455
    damping_power_W: 0.0
    input_power_W: 0.8504981882654661
    rotation_amplitude_deg: 64.99999991328409
    alpha_midstroke_deg: 25.00000008671591
    flip_phase_deg: 0.002009044840189994
    flip_duration: .nan
    floquet_multipliers:
    - [0.02711724927414392, 0.19616944694671026]
    - [0.02711724927414392, -0.19616944694671026]
    stable: true
    periodicity_residual: 7.165491321122376e-08
  verification: {status: verified, energy_balance_error: 1.0457424546933155e-08}
  stable: true
  collocation_multipliers:
  - [0.027103124940031434, 0.19620230177872897]
  - [0.027103124940031434, -0.19620230177872897]
  arclength: 2.8580000000000005
  newton_iterations: 2
- parameter: 14.960536012038734
  frequency_hz: 14.960536012
  initial_state: [0.7832730692769514, -1.1344640115541753, 122.3504997188448, 0.0]
  metrics:
    stroke_amplitude_deg: 98.06166706454981
    mean_lift_N: 0.15281566408615088
    mean_lift_gf: 15.582861026563696
    mean_drag_N: 0.07125911427916758
    lift_to_drag: 2.1445069256330367
    lift_coefficient: 1.3470620226562886
    aero_power_W: 0.8927741661392868
    damping_power_W: 0.0
    input_power_W: 0.8927741755946562
    rotation_amplitude_deg: 64.99999991609003
    alpha_midstroke_deg: 25.000000083909963
    flip_phase_deg: 0.004253337176998661
    flip_duration: .nan
    floquet_multipliers:
    - [0.03602369721059634, 0.19364630252025747]
    - [0.03602369721059634, -0.19364630252025747]
    stable: true
    periodicity_residual: 5.035220359229784e-08
  verification: {status: verified, energy_balance_error: 1.0590997852347577e-08}
  stable: true
  collocation_multipliers:
  - [0.03602105309071511, 0.1936530636277097]
  - [0.03602105309071511, -0.1936530636277097]
  arclength: 3.0580000000000007
  newton_iterations: 2
- parameter: 15.152715274771506
  frequency_hz: 15.1527152748
  initial_state: [0.7504160950858713, -1.134464011663974, 125.46100373050683, 0.0]
  metrics:
    stroke_amplitude_deg: 98.35017797417312
    mean_lift_N: 0.15766841398331669
    mean_lift_gf: 16.07770380133039
    mean_drag_N: 0.07352198871932678
    lift_to_drag: 2.144506925475348
    lift_coefficient: 1.346871131135766
    aero_power_W: 0.9355619332118235
    damping_power_W: 0.0
    input_power_W: 0.9355619431934007
    rotation_amplitude_deg: 64.99999991871027
    alpha_midstroke_deg: 25.000000081289734
    flip_phase_deg: 0.023068782538259527
    flip_duration: .nan
    floquet_multipliers:
    - [0.04499833970491443, 0.19079471105772827]
    - [0.04499833970491443, -0.19079471105772827]
    stable: true
    periodicity_residual: 6.779329619512696e-07
  verification: {status: verified, energy_balance_error: 1.0669071464526387e-08}
  stable: true
  collocation_multipliers:
  - [0.04500175659347891, 0.19079012441610085]
  - [0.04500175659347891, -0.19079012441610085]
  arclength: 3.258000000000001
  newton_iterations: 2
- parameter: 15.344655626818822
  frequency_hz: 15.3446556268
  initial_state: [0.7163134302887884, -1.134464011765728, 128.56605403675727, 0.0]
  metrics:
    stroke_amplitude_deg: 98.60068750892738
    mean_lift_N: 0.1624910164466272
    mean_lift_gf: 16.569472393388892
    mean_drag_N: 0.07577080518020567
    lift_to_drag: 2.1445069253279665
    lift_coefficient: 1.3466903492228481
    aero_power_W: 0.9787375591423888
    damping_power_W: 0.0
    input_power_W: 0.9787375696131185
    rotation_amplitude_deg: 64.99999992115633
    alpha_midstroke_deg: 25.00000007884367
    flip_phase_deg: -0.02959027025827594
    flip_duration: .nan
    floquet_multipliers:
    - [0.05405816714395007, 0.18758339291696463]
    - [0.05405816714395007, -0.18758339291696463]
    stable: true
    periodicity_residual: 4.554457829456049e-08
  verification: {status: verified, energy_balance_error: 1.0698199448751401e-08}
  stable: true
  collocation_multipliers:
  - [0.054060559419205026, 0.18757588169807543]
  - [0.054060559419205026, -0.18757588169807543]
  arclength: 3.458000000000001
  newton_iterations: 2
- parameter: 15.536341961715866
  frequency_hz: 15.5363419617
  initial_state: [0.6809500260583156, -1.1344640118601892, 131.66498904069667, 0.0]
  metrics:
    stroke_amplitude_deg: 98.81227840883682
    mean_lift_N: 0.1672702697436311
    mean_lift_gf: 17.056820600677202
    mean_drag_N: 0.07799940759286104
    lift_to_drag: 2.1445069251902966
    lift_coefficient: 1.346517364397868
    aero_power_W: 1.02215678018966
    damping_power_W: 0.0
    input_power_W: 1.0221567912717926
    rotation_amplitude_deg: 64.99999992343828
    alpha_midstroke_deg: 25.000000076561726
    flip_phase_deg: 0.026346916422192182
    flip_duration: .nan
    floquet_multipliers:
    - [0.06322267969762047, 0.183974075868692]
    - [0.06322267969762047, -0.183974075868692]
    stable: true
    periodicity_residual: 2.7981216181912953e-07
  verification: {status: verified, energy_balance_error: 1.0841910594931262e-08}
  stable: true
  collocation_multipliers:
  - [0.06322994838047505, 0.18395069165058625]
  - [0.06322994838047505, -0.18395069165058625]
  arclength: 3.6580000000000013
  newton_iterations: 2
- parameter: 15.72775578816415
  frequency_hz: 15.7277557882
  initial_state: [0.6443064067710489, -1.1344640119480214, 134.7570878028883, 0.0]
  metrics:
    stroke_amplitude_deg: 98.98398748732994
    mean_lift_N: 0.17199252613813645
    mean_lift_gf: 17.538356741408784
    mean_drag_N: 0.08020143191339038
    lift_to_drag: 2.1445069250617794
    lift_coefficient: 1.346352379509497
    aero_power_W: 1.065666193020295
    damping_power_W: 0.0
    input_power_W: 1.0656662045343501
    rotation_amplitude_deg: 64.99999992556528
    alpha_midstroke_deg: 25.000000074434723
    flip_phase_deg: 0.01345970426823834
    flip_duration: .nan
    floquet_multipliers:
    - [0.07251147507351076, 0.17991919194716777]
    - [0.07251147507351076, -0.17991919194716777]
    stable: true
    periodicity_residual: 3.5364232393217447e-07
  verification: {status: verified, energy_balance_error: 1.0804560559157015e-08}
  stable: true
  collocation_multipliers:
  - [0.07251308489279112, 0.1799096682250138]
  - [0.07251308489279112, -0.1799096682250138]
  arclength: 3.8580000000000014
  newton_iterations: 2
- parameter: 15.918877613314974
  frequency_hz: 15.9188776133
  initial_state: [0.6063600194952223, -1.1344640120297964, 137.84086887561526, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11469776639359
    mean_lift_N: 0.17664264421030473
    mean_lift_gf: 18.01253682045395
    mean_drag_N: 0.08236981758176737
    lift_to_drag: 2.144506924941943
    lift_coefficient: 1.3461923512273573
    aero_power_W: 1.1090913471004777
    damping_power_W: 0.0
    input_power_W: 1.1090913592694036
    rotation_amplitude_deg: 64.99999992754542
    alpha_midstroke_deg: 25.000000072454586
    flip_phase_deg: 0.022842237024109896
    flip_duration: .nan
    floquet_multipliers:
    - [0.08194678052295673, 0.17535943747873206]
    - [0.08194678052295673, -0.17535943747873206]
    stable: true
    periodicity_residual: 2.604336705644938e-07
  verification: {status: verified, energy_balance_error: 1.0971977885563328e-08}
  stable: true
  collocation_multipliers:
  - [0.08194981262693785, 0.1753418766777517]
  - [0.08194981262693785, -0.1753418766777517]
  arclength: 4.058000000000002
  newton_iterations: 2
- parameter: 16.10968423653984
  frequency_hz: 16.1096842365
  initial_state: [0.5670829047385466, -1.1344640121060159, 140.9143921214024, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20304884244655
    mean_lift_N: 0.18120447013466795
    mean_lift_gf: 18.47771360603957
    mean_drag_N: 0.08449703194546798
    lift_to_drag: 2.1445069248303565
    lift_coefficient: 1.34603819316119
    aero_power_W: 1.1522429069502826
    damping_power_W: 0.0
    input_power_W: 1.1522429195232375
    rotation_amplitude_deg: 64.99999992938581
    alpha_midstroke_deg: 25.00000007061419
    flip_phase_deg: -0.03327036070077982
    flip_duration: .nan
    floquet_multipliers:
    - [0.09155182847593854, 0.1702202661729779]
    - [0.09155182847593854, -0.1702202661729779]
    stable: true
    periodicity_residual: 4.6451399349487037e-07
  verification: {status: verified, energy_balance_error: 1.0911722421022193e-08}
  stable: true
  collocation_multipliers:
  - [0.09154979825981643, 0.17022667094430127]
  - [0.09154979825981643, -0.17022667094430127]
  arclength: 4.258000000000002
  newton_iterations: 2
- parameter: 16.300149942746728
  frequency_hz: 16.3001499427
  initial_state: [0.5264433777046458, -1.134464012177113, 143.97482969633305, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24756187799939
    mean_lift_N: 0.18566039722225633
    mean_lift_gf: 18.93209171554571
    mean_drag_N: 0.08657486487059075
    lift_to_drag: 2.1445069247266555
    lift_coefficient: 1.345888103238555
    aero_power_W: 1.1949104067757765
    damping_power_W: 0.0
    input_power_W: 1.1949104200007954
    rotation_amplitude_deg: 64.9999999310925
    alpha_midstroke_deg: 25.00000006890749
    flip_phase_deg: 0.026083227881990783
    flip_duration: .nan
    floquet_multipliers:
    - [0.10135282584541726, 0.16440571107857108]
    - [0.10135282584541726, -0.16440571107857108]
    stable: true
    periodicity_residual: 4.893936226650858e-07
  verification: {status: verified, energy_balance_error: 1.106779105483154e-08}
  stable: true
  collocation_multipliers:
  - [0.10135171436237966, 0.16440575571464133]
  - [0.10135171436237966, -0.16440575571464133]
  arclength: 4.458000000000002
  newton_iterations: 2
- parameter: 16.490244814260766
  frequency_hz: 16.4902448143
  initial_state: [0.48440378172187126, -1.1344640122434595, 147.0183570823086, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24644082829401
    mean_lift_N: 0.18999112359404313
    mean_lift_gf: 19.373702905073916
    mean_drag_N: 0.08859431574312883
    lift_to_drag: 2.1445069246305275
    lift_coefficient: 1.3457419595740485
    aero_power_W: 1.2368611944088412
    damping_power_W: 0.0
    input_power_W: 1.2368612080295074
    rotation_amplitude_deg: 64.99999993267068
    alpha_midstroke_deg: 25.000000067329324
    flip_phase_deg: 0.024164742838876638
    flip_duration: .nan
    floquet_multipliers:
    - [0.11137832620789674, 0.15779054168287746]
    - [0.11137832620789674, -0.15779054168287746]
    stable: true
    periodicity_residual: 2.755588197946511e-07
  verification: {status: verified, energy_balance_error: 1.1012283400993089e-08}
  stable: true
  collocation_multipliers:
  - [0.11137512754433206, 0.15781762460863616]
  - [0.11137512754433206, -0.15781762460863616]
  arclength: 4.658000000000002
  newton_iterations: 2
- parameter: 16.679934322181825
  frequency_hz: 16.6799343222
  initial_state: [0.44092128644775025, -1.1344640123053749, 150.03999074029088, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19774587277236
    mean_lift_N: 0.19417574557085499
    mean_lift_gf: 19.800415592567795
    mean_drag_N: 0.09054563701740034
    lift_to_drag: 2.1445069245417074
    lift_coefficient: 1.3455978140558553
    aero_power_W: 1.2778398871747922
    damping_power_W: 0.0
    input_power_W: 1.2778399014135344
    rotation_amplitude_deg: 64.9999999341246
    alpha_midstroke_deg: 25.000000065875405
    flip_phase_deg: -0.035941058886650466
    flip_duration: .nan
    floquet_multipliers:
    - [0.12165996526073251, 0.15020678545239083]
    - [0.12165996526073251, -0.15020678545239083]
    stable: true
    periodicity_residual: 4.479420231235443e-07
  verification: {status: verified, energy_balance_error: 1.1142821702125749e-08}
  stable: true
  collocation_multipliers:
  - [0.1216579563524143, 0.15022337416185183]
  - [0.1216579563524143, -0.15022337416185183]
  arclength: 4.858000000000002
  newton_iterations: 2
- parameter: 16.869178555458916
  frequency_hz: 16.8691785555
  initial_state: [0.39594659065800564, -1.134464012363125, 153.03305901465026, 0.0]
  metrics:
    stroke_amplitude_deg: 99.0990252821765
    mean_lift_N: 0.1981908872241854
    mean_lift_gf: 20.2098460966982
    mean_drag_N: 0.09241792831892542
    lift_to_drag: 2.144506924460021
    lift_coefficient: 1.3454563631770498
    aero_power_W: 1.3175605019863965
    damping_power_W: 0.0
    input_power_W: 1.3175605166035236
    rotation_amplitude_deg: 64.99999993545741
    alpha_midstroke_deg: 25.000000064542586
    flip_phase_deg: 0.02638089590585331
    flip_duration: .nan
    floquet_multipliers:
    - [0.13223380974640178, 0.1414209241047884]
    - [0.13223380974640178, -0.1414209241047884]
    stable: true
    periodicity_residual: 1.0679911744633597e-07
  verification: {status: verified, energy_balance_error: 1.109408401367314e-08}
  stable: true
  collocation_multipliers:
  - [0.1322328736488197, 0.14146068987849733]
  - [0.1322328736488197, -0.14146068987849733]
  arclength: 5.0580000000000025
  newton_iterations: 2
- parameter: 17.05793015557016
  frequency_hz: 17.0579301556
  initial_state: [0.349423192732913, -1.1344640124169305, 155.98917704148488, 0.0]
  metrics:
    stroke_amplitude_deg: 98.94765387158475
    mean_lift_N: 0.20201108647173022
    mean_lift_gf: 20.599398007650954
    mean_drag_N: 0.09419931648373378
    lift_to_drag: 2.1445069243853085
    lift_coefficient: 1.3453153871322459
    aero_power_W: 1.3557095475800256
    damping_power_W: 0.0
    input_power_W: 1.3557095627760856
    rotation_amplitude_deg: 64.99999993667141
    alpha_midstroke_deg: 25.00000006332858
    flip_phase_deg: 0.03635845586989341
    flip_duration: .nan
    floquet_multipliers:
    - [0.1431405178699812, 0.13109153031818685]
    - [0.1431405178699812, -0.13109153031818685]
    stable: true
    periodicity_residual: 4.5717670220210584e-07
  verification: {status: verified, energy_balance_error: 1.1208934703388281e-08}
  stable: true
  collocation_multipliers:
  - [0.1431397437764636, 0.13111164938139655]
  - [0.1431397437764636, -0.13111164938139655]
  arclength: 5.258000000000003
  newton_iterations: 2
- parameter: 17.24613372993611
  frequency_hz: 17.2461337299
  initial_state: [0.3012870209368733, -1.13446401246696, 158.89734833936822, 0.0]
  metrics:
    stroke_amplitude_deg: 98.74028392753047
    mean_lift_N: 0.2056074743660603
    mean_lift_gf: 20.966127512051546
    mean_drag_N: 0.09587633970055523
    lift_to_drag: 2.144506924317529
    lift_coefficient: 1.3451763627282343
    aero_power_W: 1.3919331686930205
    damping_power_W: 0.0
    input_power_W: 1.3919331842106055
    rotation_amplitude_deg: 64.9999999377675
    alpha_midstroke_deg: 25.0000000622325
    flip_phase_deg: -0.0017087148829941395
    flip_duration: .nan
    floquet_multipliers:
    - [0.15442670279574094, 0.1186855812892482]
    - [0.15442670279574094, -0.1186855812892482]
    stable: true
    periodicity_residual: 2.5298277154804194e-07
  verification: {status: verified, energy_balance_error: 1.1148225482920799e-08}
  stable: true
  collocation_multipliers:
  - [0.154427743875851, 0.11872149830894725]
  - [0.154427743875851, -0.11872149830894725]
  arclength: 5.458000000000003
  newton_iterations: 2
- parameter: 17.43372238810966
  frequency_hz: 17.4337223881
  initial_state: [0.25146451271218906, -1.1344640125133378, 161.74380729344978, 0.0]
  metrics:
    stroke_amplitude_deg: 98.47329641158663
    mean_lift_N: 0.20894807196822035
    mean_lift_gf: 21.306773665647327
    mean_drag_N: 0.09743408594525656
    lift_to_drag: 2.144506924256651
    lift_coefficient: 1.345035461811401
    aero_power_W: 1.425839820142387
    damping_power_W: 0.0
    input_power_W: 1.4258398362111118
    rotation_amplitude_deg: 64.99999993874559
    alpha_midstroke_deg: 25.000000061254426
    flip_phase_deg: 0.00542121548325166
    flip_duration: .nan
    floquet_multipliers:
    - [0.16614578280471687, 0.10327910384227548]
    - [0.16614578280471687, -0.10327910384227548]
    stable: true
    periodicity_residual: 5.876761974228492e-07
  verification: {status: verified, energy_balance_error: 1.126965623144849e-08}
  stable: true
  collocation_multipliers:
  - [0.16614466532946806, 0.1032827607788686]
  - [0.16614466532946806, -0.1032827607788686]
  arclength: 5.658000000000003
  newton_iterations: 2
- parameter: 17.62061568051213
  frequency_hz: 17.6206156805
  initial_state: [0.1998718542871232, -1.1344640125561334, 164.51082597737303, 0.0]
  metrics:
    stroke_amplitude_deg: 98.14209001125491
    mean_lift_N: 0.21199621317724415
    mean_lift_gf: 21.617597566676096
    mean_drag_N: 0.09885545753416212
    lift_to_drag: 2.144506924202776
    lift_coefficient: 1.3448935531101534
    aero_power_W: 1.4569851144175872
    damping_power_W: 0.0
    input_power_W: 1.4569851307076354
    rotation_amplitude_deg: 64.99999993960387
    alpha_midstroke_deg: 25.000000060396136
    flip_phase_deg: -0.026662724337658324
    flip_duration: .nan
    floquet_multipliers:
    - [0.17836124423064761, 0.08294939079298089]
    - [0.17836124423064761, -0.08294939079298089]
    stable: true
    periodicity_residual: 5.959607038627955e-07
  verification: {status: verified, energy_balance_error: 1.1180655077337993e-08}
  stable: true
  collocation_multipliers:
  - [0.17836071538624737, 0.08296091227391414]
  - [0.17836071538624737, -0.08296091227391414]
  arclength: 5.858000000000003
  newton_iterations: 2
- parameter: 17.806715043901352
  frequency_hz: 17.8067150439
  initial_state: [0.146413334732478, -1.1344640125953604, 167.17597338106492, 0.0]
  metrics:
    stroke_amplitude_deg: 97.7412612376428
    mean_lift_N: 0.21471022039142718
    mean_lift_gf: 21.894349282520245
    mean_drag_N: 0.10012101988242358
    lift_to_drag: 2.1445069241560923
    lift_coefficient: 1.3447507450561644
    aero_power_W: 1.4848681132938581
    damping_power_W: 0.0
    input_power_W: 1.4848681300904842
    rotation_amplitude_deg: 64.99999994033874
    alpha_midstroke_deg: 25.00000005966126
    flip_phase_deg: -0.0017851028625831844
    flip_duration: .nan
    floquet_multipliers:
    - [0.1911470519685675, 0.051705814413503144]
    - [0.1911470519685675, -0.051705814413503144]
    stable: true
    periodicity_residual: 2.519604669226875e-07
  verification: {status: verified, energy_balance_error: 1.1311863827917986e-08}
  stable: true
  collocation_multipliers:
  - [0.19114257232308904, 0.05165744330562703]
  - [0.19114257232308904, -0.05165744330562703]
  arclength: 6.058000000000003
  newton_iterations: 2
- parameter: 17.99189721565372
  frequency_hz: 17.9918972157
  initial_state: [0.09097746659992466, -1.1344640126309653, 169.7106152431564, 0.0]
  metrics:
    stroke_amplitude_deg: 97.26429875848271
    mean_lift_N: 0.2170416551070607
    mean_lift_gf: 22.132089460423355
    mean_drag_N: 0.1012081857448119
    lift_to_drag: 2.1445069241169223
    lift_coefficient: 1.3446053066189563
    aero_power_W: 1.508915971683186
    damping_power_W: 0.0
    input_power_W: 1.5089159886090746
    rotation_amplitude_deg: 64.99999994094453
    alpha_midstroke_deg: 25.000000059055466
    flip_phase_deg: -0.002386743186517676
    flip_duration: .nan
    floquet_multipliers:
    - [0.24956904536764377, 0.0]
    - [0.15961657292545714, 0.0]
    stable: true
    periodicity_residual: 3.255066234827491e-07
  verification: {status: verified, energy_balance_error: 1.1217250541711351e-08}
  stable: true
  collocation_multipliers:
  - [0.24959472974766464, 0.0]
  - [0.15958380778642928, 0.0]
  arclength: 6.258000000000004
  newton_iterations: 2
- parameter: 18.17600789073721
  frequency_hz: 18.1760078907
  initial_state: [0.033437749984182474, -1.1344640126628078, 172.07786691753103, 0.0]
  metrics:
    stroke_amplitude_deg: 96.70318108749139
    mean_lift_N: 0.2189336123221177
    mean_lift_gf: 22.325015405068775
    mean_drag_N: 0.10209041988309464
    lift_to_drag: 2.1445069240857473
    lift_coefficient: 1.3444556718505614
    aero_power_W: 1.5284659073579123
    damping_power_W: 0.0
    input_power_W: 1.5284659246284737
    rotation_amplitude_deg: 64.99999994141247
    alpha_midstroke_deg: 25.00000005858753
    flip_phase_deg: -0.019418816574451443
    flip_duration: .nan
    floquet_multipliers:
    - [0.3042106577435503, 0.0]
    - [0.1334041053441462, 0.0]
    stable: true
    periodicity_residual: 9.95191042988962e-07
  verification: {status: verified, energy_balance_error: 1.129927801931064e-08}
  stable: true
  collocation_multipliers:
  - [0.3042307124135462, 0.0]
  - [0.13338050794435594, 0.0]
  arclength: 6.458000000000004
  newton_iterations: 2
- parameter: 18.35884523644354
  frequency_hz: 18.3588452364
  initial_state: [-0.026357688913659857, -1.1344640126906422, 174.230368936146, 0.0]
  metrics:
    stroke_amplitude_deg: 96.04787804181825
    mean_lift_N: 0.2203184889357863
    mean_lift_gf: 22.46623351866196
    mean_drag_N: 0.10273619845364813
    lift_to_drag: 2.1445069240632666
    lift_coefficient: 1.344303238158195
    aero_power_W: 1.542747718343701
    damping_power_W: 0.0
    input_power_W: 1.5427477357643011
    rotation_amplitude_deg: 64.99999994173024
    alpha_midstroke_deg: 25.000000058269755
    flip_phase_deg: -0.038841238035480626
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.34902150425418743, 0.0]
    - [0.11882887963372885, 0.0]
    stable: true
    periodicity_residual: 1.2065403130101436e-07
  verification: {status: verified, energy_balance_error: 1.129193041074969e-08}
  stable: true
  collocation_multipliers:
  - [0.34901696430982415, 0.0]
  - [0.11884007660545473, 0.0]
  arclength: 6.658000000000004
  newton_iterations: 2
- parameter: 18.54014658470702
  frequency_hz: 18.5401465847
  initial_state: [-0.08858176373754477, -1.1344640127140646, 176.10565497926993, 0.0]
  metrics:
    stroke_amplitude_deg: 95.28563112238523
    mean_lift_N: 0.22111361936410354
    mean_lift_gf: 22.547314257580677
    mean_drag_N: 0.10310697386160446
    lift_to_drag: 2.144506924050489
    lift_coefficient: 1.344147436009325
    aero_power_W: 1.550840179901236
    damping_power_W: 0.0
    input_power_W: 1.550840197296297
    rotation_amplitude_deg: 64.99999994187989
    alpha_midstroke_deg: 25.000000058120104
    flip_phase_deg: 0.0344290307219492
    flip_duration: .nan
    floquet_multipliers:
    - [0.39161982296142217, 0.0]
    - [0.10861237057791963, 0.0]
    stable: true
    periodicity_residual: 6.365454002528349e-07
  verification: {status: verified, energy_balance_error: 1.1216540040420458e-08}
  stable: true
  collocation_multipliers:
  - [0.3916161146260325, 0.0]
  - [0.10861987315105535, 0.0]
  arclength: 6.858000000000004
  newton_iterations: 2
- parameter: 18.719554949252853
  frequency_hz: 18.7195549493
  initial_state: [-0.1534403469146942, -1.134464012732452, 177.62099772573418, 0.0]
  metrics:
    stroke_amplitude_deg: 94.40004771371494
    mean_lift_N: 0.22121657296420277
    mean_lift_gf: 22.55781260310124
    mean_drag_N: 0.10315498191376532
    lift_to_drag: 2.1445069240488417
    lift_coefficient: 1.3439860623321251
    aero_power_W: 1.5516315992461278
    damping_power_W: 0.0
    input_power_W: 1.5516316167957476
    rotation_amplitude_deg: 64.99999994183618
    alpha_midstroke_deg: 25.000000058163817
    flip_phase_deg: -0.038533025951683356
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.4343567747228766, 0.0]
    - [0.10084206504411028, 0.0]
    stable: true
    periodicity_residual: 6.772024745928418e-07
  verification: {status: verified, energy_balance_error: 1.1310429336094037e-08}
  stable: true
  collocation_multipliers:
  - [0.4343559149177018, 0.0]
  - [0.10082434295493956, 0.0]
  arclength: 7.058000000000004
  newton_iterations: 2
- parameter: 18.896566611116043
  frequency_hz: 18.8965666111
  initial_state: [-0.22118485648298486, -1.1344640127448444, 178.66464800934168, 0.0]
  metrics:
    stroke_amplitude_deg: 93.36922720623204
    mean_lift_N: 0.2204967135980003
    mean_lift_gf: 22.48440737642317
    mean_drag_N: 0.10281930597851222
    lift_to_drag: 2.144506924060361
    lift_coefficient: 1.3438207972741159
    aero_power_W: 1.5437466499796095
    damping_power_W: 0.0
    input_power_W: 1.543746667404078
    rotation_amplitude_deg: 64.99999994156241
    alpha_midstroke_deg: 25.00000005843759
    flip_phase_deg: 0.021374638354282455
    flip_duration: .nan
    floquet_multipliers:
    - [0.47863758359771924, 0.0]
    - [0.09469255906545393, 0.0]
    stable: true
    periodicity_residual: 3.5428619995722093e-07
  verification: {status: verified, energy_balance_error: 1.1287129489969784e-08}
  stable: true
  collocation_multipliers:
  - [0.4786444465042463, 0.0]
  - [0.09470626979959354, 0.0]
  arclength: 7.2580000000000044
  newton_iterations: 2
- parameter: 19.070452055128104
  frequency_hz: 19.0704520551
  initial_state: [-0.2921100460666348, -1.1344640127497287, 179.08105281871374, 0.0]
  metrics:
    stroke_amplitude_deg: 92.16321873022689
    mean_lift_N: 0.21878178323075342
    mean_lift_gf: 22.30953314646219
    mean_drag_N: 0.10201962081506072
    lift_to_drag: 2.14450692408823
    lift_coefficient: 1.3436510186217538
    aero_power_W: 1.5254268292223419
    damping_power_W: 0.0
    input_power_W: 1.5254268463013114
    rotation_amplitude_deg: 64.99999994100426
    alpha_midstroke_deg: 25.00000005899575
    flip_phase_deg: -0.012924081377541245
    flip_duration: .nan
    floquet_multipliers:
    - [0.5256856623891601, 0.0]
    - [0.08973295248478727, 0.0]
    stable: true
    periodicity_residual: 2.526734968479034e-07
  verification: {status: verified, energy_balance_error: 1.1196190504538236e-08}
  stable: true
  collocation_multipliers:
  - [0.5256764634655083, 0.0]
  - [0.08972619480535435, 0.0]
  arclength: 7.458000000000005
  newton_iterations: 2
- parameter: 19.240088038521726
  frequency_hz: 19.2400880385
  initial_state: [-0.36657588367119803, -1.1344640127446428, 178.64751991080135, 0.0]
  metrics:
    stroke_amplitude_deg: 90.73944711009544
    mean_lift_N: 0.2158360983414406
    mean_lift_gf: 22.009156882466552
    mean_drag_N: 0.1006460253926627
    lift_to_drag: 2.1445069241370707
    lift_coefficient: 1.3434771537666983
    aero_power_W: 1.4943502130779958
    damping_power_W: 0.0
    input_power_W: 1.4943502297585018
    rotation_amplitude_deg: 64.99999994007831
    alpha_midstroke_deg: 25.000000059921685
    flip_phase_deg: -0.010469334338352367
    flip_duration: .nan
    floquet_multipliers:
    - [0.5768668249461866, 0.0]
    - [0.08572190417435227, 0.0]
    stable: true
    periodicity_residual: 6.04424299333556e-07
  verification: {status: verified, energy_balance_error: 1.1162380649007614e-08}
  stable: true
  collocation_multipliers:
  - [0.5768737471553179, 0.0]
  - [0.08572817478452902, 0.0]
  arclength: 7.658000000000005
  newton_iterations: 2
- parameter: 19.403639011904232
  frequency_hz: 19.4036390119
  initial_state: [-0.44500027394957037, -1.1344640127253516, 177.031216407605, 0.0]
  metrics:
    stroke_amplitude_deg: 89.03448843266077
    mean_lift_N: 0.21132156215617867
    mean_lift_gf: 21.54880230824784
    mean_drag_N: 0.09854086259646558
    lift_to_drag: 2.1445069242143844
    lift_coefficient: 1.3433014251540827
    aero_power_W: 1.447310393473979
    damping_power_W: 0.0
    input_power_W: 1.4473104096229061
    rotation_amplitude_deg: 64.99999993864967
    alpha_midstroke_deg: 25.000000061350352
    flip_phase_deg: 0.003951179536967819
    flip_duration: .nan
    floquet_multipliers:
    - [0.633973736688038, 0.0]
    - [0.08253380423740608, 0.0]
    stable: true
    periodicity_residual: 3.883764298076848e-07
  verification: {status: verified, energy_balance_error: 1.1157887746185655e-08}
  stable: true
  collocation_multipliers:
  - [0.6340235026878633, 0.0]
  - [0.08255398841458139, 0.0]
  arclength: 7.858000000000005
  newton_iterations: 2
- parameter: 19.557836341322403
  frequency_hz: 19.5578363413
  initial_state: [-0.5278220170193202, -1.1344640126839896, 173.70855720208337, 0.0]
  metrics:
    stroke_amplitude_deg: 86.9485861770897
    mean_lift_N: 0.20472539808850115
    mean_lift_gf: 20.87618076392052
    mean_drag_N: 0.0954650207772775
    lift_to_drag: 2.1445069243333754
    lift_coefficient: 1.3431287054094354
    aero_power_W: 1.3796518729591576
    damping_power_W: 0.0
    input_power_W: 1.379651888286464
    rotation_amplitude_deg: 64.99999993648525
    alpha_midstroke_deg: 25.000000063514744
    flip_phase_deg: 0.03860370258578385
    flip_duration: .nan
    floquet_multipliers:
    - [0.08013935034528386, 0.0]
    - [0.6996426086747645, 0.0]
    stable: true
    periodicity_residual: 2.2883060740617575e-07
  verification: {status: verified, energy_balance_error: 1.110954614216237e-08}
  stable: true
  collocation_multipliers:
  - [0.6997020906119371, 0.0]
  - [0.08015838687106658, 0.0]
  arclength: 8.058000000000005
  newton_iterations: 2
- parameter: 19.69622540259172
  frequency_hz: 19.6962254026
  initial_state: [-0.615234126967767, -1.1344640126043726, 167.8067928834975, 0.0]
  metrics:
    stroke_amplitude_deg: 84.31544659074237
    mean_lift_N: 0.19522505887768796
    mean_lift_gf: 19.907415771714902
    mean_drag_N: 0.09103493984817995
    lift_to_drag: 2.144506924520048
    lift_coefficient: 1.3429747056121712
    aero_power_W: 1.2842979487051418
    damping_power_W: 0.0
    input_power_W: 1.284297962792193
    rotation_amplitude_deg: 64.99999993314722
    alpha_midstroke_deg: 25.000000066852774
    flip_phase_deg: -0.013494882304632246
    flip_duration: .nan
    floquet_multipliers:
    - [0.07863110484850744, 0.0]
    - [0.7780743210399994, 0.0]
    stable: true
    periodicity_residual: 6.013338947402254e-07
  verification: {status: verified, energy_balance_error: 1.0968678384110126e-08}
  stable: true
  collocation_multipliers:
  - [0.7780502166551228, 0.0]
  - [0.07862902731253929, 0.0]
  arclength: 8.258000000000004
  newton_iterations: 2
- parameter: 19.804473399795
  frequency_hz: 19.8044733998
  initial_state: [-0.7059205762534861, -1.1344640124490273, 157.83631957674876, 0.0]
  metrics:
    stroke_amplitude_deg: 80.85459100177525
    mean_lift_N: 0.181492296851702
    mean_lift_gf: 18.507063763028356
    mean_drag_N: 0.08463124774784285
    lift_to_drag: 2.1445069248234976
    lift_coefficient: 1.3428725634622585
    aero_power_W: 1.1507641772990083
    damping_power_W: 0.0
    input_power_W: 1.1507641900371683
    rotation_amplitude_deg: 64.99999992774475
    alpha_midstroke_deg: 25.000000072255254
    flip_phase_deg: -0.00493405700114356
    flip_duration: .nan
    floquet_multipliers:
    - [0.07832648386079255, 0.0]
    - [0.8760152336766351, 0.0]
    stable: true
    periodicity_residual: 5.80508768867629e-07
  verification: {status: verified, energy_balance_error: 1.1069305243050242e-08}
  stable: true
  collocation_multipliers:
  - [0.8760349949750562, 0.0]
  - [0.07833058807483007, 0.0]
  arclength: 8.458000000000004
  newton_iterations: 3
- parameter: 19.850609442724704
  frequency_hz: 19.8506094427
  initial_state: [-0.7915056487360522, -1.1344640121293619, 141.89772947038347, 0.0]
  metrics:
    stroke_amplitude_deg: 76.23849312374935
    mean_lift_N: 0.16211828812613674
    mean_lift_gf: 16.531464682244877
    mean_drag_N: 0.07559699910994969
    lift_to_drag: 2.144506925339045
    lift_coefficient: 1.3429142531802876
    aero_power_W: 0.9711564908543369
    damping_power_W: 0.0
    input_power_W: 0.9711565014253892
    rotation_amplitude_deg: 64.99999991861452
    alpha_midstroke_deg: 25.00000008138548
    flip_phase_deg: -0.03178308330109345
    flip_duration: .nan
    floquet_multipliers:
    - [0.07994746070039838, 0.0]
    - [1.0001065399034228, 0.0]
    stable: false
    periodicity_residual: 5.246710289162452e-07
  verification: {status: verified, energy_balance_error: 1.0885014260087805e-08}
  stable: false
  collocation_multipliers:
  - [1.0000844780861478, 0.0]
  - [0.07994484048596218, 0.0]
  arclength: 8.658000000000003
  newton_iterations: 3
- parameter: 19.80122624942537
  frequency_hz: 19.8012262494
  initial_state: [-0.8489872360850336, -1.13446401152822, 121.64841726527047, 0.0]
  metrics:
    stroke_amplitude_deg: 70.9282294682628
    mean_lift_N: 0.13965576009078984
    mean_lift_gf: 14.24092428003343
    mean_drag_N: 0.0651225502655461
    lift_to_drag: 2.144506926115829
    lift_coefficient: 1.343225765898707
    aero_power_W: 0.7763149821479721
    damping_power_W: 0.0
    input_power_W: 0.7763149905788679
    rotation_amplitude_deg: 64.99999990490821
    alpha_midstroke_deg: 25.0000000950918
    flip_phase_deg: -0.005410127789145323
    flip_duration: .nan
    floquet_multipliers:
    - [0.08402313868404976, 0.0]
    - [1.13467765151976, 0.0]
    stable: false
    periodicity_residual: 1.0123957098048198e-06
  verification: {status: verified, energy_balance_error: 1.086014808630346e-08}
  stable: false
  collocation_multipliers:
  - [1.1346640068387468, 0.0]
  - [0.0840208045110733, 0.0]
  arclength: 8.858000000000002
  newton_iterations: 2
- parameter: 19.68420434926917
  frequency_hz: 19.6842043493
  initial_state: [-0.8703106429355364, -1.1344640106047654, 102.55014336652756, 0.0]
  metrics:
    stroke_amplitude_deg: 66.00158533572835
    mean_lift_N: 0.11955324587283066
    mean_lift_gf: 12.191038313066201
    mean_drag_N: 0.05574859393754199
    lift_to_drag: 2.1445069270585067
    lift_coefficient: 1.3437840390442297
    aero_power_W: 0.6148941049224345
    damping_power_W: 0.0
    input_power_W: 0.6148941115071772
    rotation_amplitude_deg: 64.9999998883227
    alpha_midstroke_deg: 25.0000001116773
    flip_phase_deg: 0.015698649751099508
    flip_duration: .nan
    floquet_multipliers:
    - [0.08978215498290498, 0.0]
    - [1.2502020107515697, 0.0]
    stable: false
    periodicity_residual: 1.786881342500365e-07
  verification: {status: verified, energy_balance_error: 1.0708742575073702e-08}
  stable: false
  collocation_multipliers:
  - [1.2501688847006611, 0.0]
  - [0.08977898314520671, 0.0]
  arclength: 9.058000000000002
  newton_iterations: 3
- parameter: 19.5366319187824
  frequency_hz: 19.5366319188
  initial_state: [-0.8678643604464248, -1.1344640092550882, 85.97069668629436, 0.0]
  metrics:
    stroke_amplitude_deg: 61.55245837257932
    mean_lift_N: 0.10248212306474727
    mean_lift_gf: 10.450268242952207
    mean_drag_N: 0.047788198638828334
    lift_to_drag: 2.144506928149404
    lift_coefficient: 1.3445299796969052
    aero_power_W: 0.4881149330828032
    damping_power_W: 0.0
    input_power_W: 0.488114938294087
    rotation_amplitude_deg: 64.9999998691833
    alpha_midstroke_deg: 25.000000130816694
    flip_phase_deg: -0.02618218619836335
    flip_duration: .nan
    floquet_multipliers:
    - [0.09680744406497821, 0.0]
    - [1.3436595977917833, 0.0]
    stable: false
    periodicity_residual: 5.837618844702871e-08
  verification: {status: verified, energy_balance_error: 1.0676345640220653e-08}
  stable: false
  collocation_multipliers:
  - [1.343677981812289, 0.0]
  - [0.09680918443005271, 0.0]
  arclength: 9.258000000000001
  newton_iterations: 3
- parameter: 19.37473428073729
  frequency_hz: 19.3747342807
  initial_state: [-0.8502103769328158, -1.1344640072450378, 71.57709133645604, 0.0]
  metrics:
    stroke_amplitude_deg: 57.40050707351352
    mean_lift_N: 0.08771189926529886
    mean_lift_gf: 8.944124575191209
    mean_drag_N: 0.04090073016848235
    lift_to_drag: 2.144506929435912
    lift_coefficient: 1.3454517204553937
    aero_power_W: 0.38663473703804124
    damping_power_W: 0.0
    input_power_W: 0.38663474107674434
    rotation_amplitude_deg: 64.99999984668398
    alpha_midstroke_deg: 25.000000153316027
    flip_phase_deg: -0.00491098684860123
    flip_duration: .nan
    floquet_multipliers:
    - [0.10530503378223788, 0.0]
    - [1.4174234109583173, 0.0]
    stable: false
    periodicity_residual: 6.529233205258934e-08
  verification: {status: verified, energy_balance_error: 1.0445784263800342e-08}
  stable: false
  collocation_multipliers:
  - [1.4174386715710712, 0.0]
  - [0.10530565191234742, 0.0]
  arclength: 9.458
  newton_iterations: 2
- parameter: 19.205644643537948
  frequency_hz: 19.2056446435
  initial_state: [-0.8214352620688479, -1.134464004130886, 58.9286451729066, 0.0]
  metrics:
    stroke_amplitude_deg: 53.3864644383004
    mean_lift_N: 0.0746164550215626
    mean_lift_gf: 7.608760894042573
    mean_drag_N: 0.034794224230690146
    lift_to_drag: 2.144506931002283
    lift_coefficient: 1.346564264144705
    aero_power_W: 0.30352833237022264
    damping_power_W: 0.0
    input_power_W: 0.3035283355620764
    rotation_amplitude_deg: 64.999999819391
    alpha_midstroke_deg: 25.000000180609003
    flip_phase_deg: 0.01771981288757738
    flip_duration: .nan
    floquet_multipliers:
    - [0.1158911157860365, 0.0]
    - [1.4711764323280792, 0.0]
    stable: false
    periodicity_residual: 3.299874723460134e-09
  verification: {status: verified, energy_balance_error: 1.0515834626677251e-08}
  stable: false
  collocation_multipliers:
  - [1.4711705944208022, 0.0]
  - [0.11589017964692494, 0.0]
  arclength: 9.658
  newton_iterations: 2
- parameter: 19.033285572651465
  frequency_hz: 19.0332855727
  initial_state: [-0.7830632186831273, -1.134463999012212, 47.647435370816865, 0.0]
  metrics:
    stroke_amplitude_deg: 49.3635248564398
    mean_lift_N: 0.06271768273946933
    mean_lift_gf: 6.395423792984284
    mean_drag_N: 0.029245735592903697
    lift_to_drag: 2.1445069329932465
    lift_coefficient: 1.3479156655872273
    aero_power_W: 0.23407099114705537
    damping_power_W: 0.0
    input_power_W: 0.23407099359250527
    rotation_amplitude_deg: 64.99999978487195
    alpha_midstroke_deg: 25.000000215128047
    flip_phase_deg: 0.009694152228393227
    flip_duration: .nan
    floquet_multipliers:
    - [0.12980913876496802, 0.0]
    - [1.5007333701454293, 0.0]
    stable: false
    periodicity_residual: 3.3865107915966553e-07
  verification: {status: verified, energy_balance_error: 1.0447470917279143e-08}
  stable: false
  collocation_multipliers:
  - [1.5007036197933223, 0.0]
  - [0.12980642130754538, 0.0]
  arclength: 9.857999999999999
  newton_iterations: 2
- parameter: 18.860841136889732
  frequency_hz: 18.8608411369
  initial_state: [-0.7345058391876093, -1.134463989771967, 37.37758235214557, 0.0]
  metrics:
    stroke_amplitude_deg: 45.146874239540075
    mean_lift_N: 0.05157877404780627
    mean_lift_gf: 5.259571214207325
    mean_drag_N: 0.024051577166494975
    lift_to_drag: 2.144506935688942
    lift_coefficient: 1.3496031962168296
    aero_power_W: 0.17473968536289974
    damping_power_W: 0.0
    input_power_W: 0.174739687184215
    rotation_amplitude_deg: 64.999999738398
    alpha_midstroke_deg: 25.000000261601993
    flip_phase_deg: 0.017652978384218424
    flip_duration: .nan
    floquet_multipliers:
    - [0.149847129809338, 0.0]
    - [1.4950050853353811, 0.0]
    stable: false
    periodicity_residual: 3.099359835058802e-08
  verification: {status: verified, energy_balance_error: 1.0423020062701716e-08}
  stable: false
  collocation_multipliers:
  - [1.4951044001609244, 0.0]
  - [0.14985584264412966, 0.0]
  arclength: 10.057999999999998
  newton_iterations: 2
- parameter: 18.69338912562895
  frequency_hz: 18.6933891256
  initial_state: [-0.6714382059138455, -1.1344639698780705, 27.64486779670853, 0.0]
  metrics:
    stroke_amplitude_deg: 40.37642280197326
    mean_lift_N: 0.040593334028431655
    mean_lift_gf: 4.139368084762039
    mean_drag_N: 0.018928982357255285
    lift_to_drag: 2.144506939797144
    lift_coefficient: 1.3518718405229238
    aero_power_W: 0.12217022936079569
    damping_power_W: 0.0
    input_power_W: 0.12217023063477112
    rotation_amplitude_deg: 64.99999966812585
    alpha_midstroke_deg: 25.000000331874148
    flip_phase_deg: -0.02200242940621827
    flip_duration: .nan
    floquet_multipliers:
    - [0.18439515068837298, 0.0]
    - [1.4229612812855068, 0.0]
    stable: false
    periodicity_residual: 5.160597600818231e-07
  verification: {status: verified, energy_balance_error: 1.0427871164145993e-08}
  stable: false
  collocation_multipliers:
  - [1.4229605887996846, 0.0]
  - [0.18439463478391183, 0.0]
  arclength: 10.257999999999997
  newton_iterations: 3
- parameter: 18.556394034000533
  frequency_hz: 18.556394034
  initial_state: [-0.569145513033885, -1.134463895640559, 16.85425411752633, 0.0]
  metrics:
    stroke_amplitude_deg: 33.48345516253163
    mean_lift_N: 0.027590216702470267
    mean_lift_gf: 2.813419129108336
    mean_drag_N: 0.012865529168386874
    lift_to_drag: 2.1445069488680524
    lift_coefficient: 1.3558760134983068
    aero_power_W: 0.06863093661661347
    damping_power_W: 0.0
    input_power_W: 0.06863093733252636
    rotation_amplitude_deg: 64.99999951447485
    alpha_midstroke_deg: 25.000000485525142
    flip_phase_deg: 0.0042515671773013216
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.29757873316240624, 0.0]
    - [1.1079941440301317, 0.0]
    stable: false
    periodicity_residual: 7.223209959823647e-08
  verification: {status: verified, energy_balance_error: 1.0431343536246859e-08}
  stable: false
  collocation_multipliers:
  - [1.108065358606577, 0.0]
  - [0.2975936992440338, 0.0]
  arclength: 10.457999999999997
  newton_iterations: 4
- parameter: 18.617736743593806
  frequency_hz: 18.6177367436
  initial_state: [-0.4763604916248333, -1.1344637033467262, 10.397798066804189, 0.0]
  metrics:
    stroke_amplitude_deg: 27.6978436467378
    mean_lift_N: 0.01906132404440846
    mean_lift_gf: 1.9437141168909322
    mean_drag_N: 0.008888441206235427
    lift_to_drag: 2.1445069615847316
    lift_coefficient: 1.3599406228498772
    aero_power_W: 0.039515815198490296
    damping_power_W: 0.0
    input_power_W: 0.03951581561893739
    rotation_amplitude_deg: 64.99999930280899
    alpha_midstroke_deg: 25.00000069719102
    flip_phase_deg: 0.021398724669122685
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.5199010718773263, 0.3592984223397005]
    - [0.5199010718773263, -0.3592984223397005]
    stable: true
    periodicity_residual: 1.9647497510817106e-07
  verification: {status: verified, energy_balance_error: 1.0639970027745132e-08}
  stable: true
  collocation_multipliers:
  - [0.5198918604541062, 0.35929407735595675]
  - [0.5198918604541062, -0.35929407735595675]
  arclength: 10.557999999999996
  newton_iterations: 4
- parameter: 18.73643905416654
  frequency_hz: 18.7364390542
  initial_state: [-0.43173670250874124, -1.1344635000426295, 8.082754528517624, 0.0]
  metrics:
    stroke_amplitude_deg: 25.005842298140532
    mean_lift_N: 0.015759408433770786
    mean_lift_gf: 1.6070124286857168
    mean_drag_N: 0.007348732670413608
    lift_to_drag: 2.1445069701907937
    lift_coefficient: 1.3620573590896032
    aero_power_W: 0.02974812989048436
    damping_power_W: 0.0
    input_power_W: 0.02974813020863211
    rotation_amplitude_deg: 64.99999916066683
    alpha_midstroke_deg: 25.000000839333175
    flip_phase_deg: 0.03007578059777438
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.39447476668374537, 0.5301386279482075]
    - [0.39447476668374537, -0.5301386279482075]
    stable: true
    periodicity_residual: 9.660243541464436e-08
  verification: {status: verified, energy_balance_error: 1.0694714104671727e-08}
  stable: true
  collocation_multipliers:
  - [0.3944660853781245, 0.5301405411393196]
  - [0.3944660853781245, -0.5301405411393196]
  arclength: 10.687999999999997
  newton_iterations: 4
- parameter: 18.89915389897651
  frequency_hz: 18.899153899
  initial_state: [-0.39389860230576307, -1.134463204739165, 6.440909243915332, 0.0]
  metrics:
    stroke_amplitude_deg: 22.754512290579306
    mean_lift_N: 0.013295403499228125
    mean_lift_gf: 1.3557538506246398
    mean_drag_N: 0.006199748299706097
    lift_to_drag: 2.1445069793975993
    lift_coefficient: 1.3639369887969406
    aero_power_W: 0.023080495118802676
    damping_power_W: 0.0
    input_power_W: 0.023080495372386895
    rotation_amplitude_deg: 64.99999900943322
    alpha_midstroke_deg: 25.000000990566768
    flip_phase_deg: 0.029372148081278488
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.26682534642397365, 0.6318881782372294]
    - [0.26682534642397365, -0.6318881782372294]
    stable: true
    periodicity_residual: 2.0690008456404723e-08
  verification: {status: verified, energy_balance_error: 1.0986948741939309e-08}
  stable: true
  collocation_multipliers:
  - [0.2668272597462247, 0.6318932502210425]
  - [0.2668272597462247, -0.6318932502210425]
  arclength: 10.856999999999998
  newton_iterations: 3
- parameter: 19.09531853722979
  frequency_hz: 19.0953185372
  initial_state: [-0.3615794483053986, -1.1344627924355035, 5.242213094060883, 0.0]
  metrics:
    stroke_amplitude_deg: 20.8492920167999
    mean_lift_N: 0.011409037019950071
    mean_lift_gf: 1.1633980023708475
    mean_drag_N: 0.005320121164330497
    lift_to_drag: 2.144506989134678
    lift_coefficient: 1.3656050727269775
    aero_power_W: 0.01836748059091624
    damping_power_W: 0.0
    input_power_W: 0.01836748067360553
    rotation_amplitude_deg: 64.99999885022855
    alpha_midstroke_deg: 25.000001149771457
    flip_phase_deg: 0.01701611199816317
    flip_duration: .nan
    floquet_multipliers:
    - [0.14176710053103714, 0.693570525587995]
    - [0.14176710053103714, -0.693570525587995]
    stable: true
    periodicity_residual: 3.456043387151859e-08
  verification: {status: verified, energy_balance_error: 4.501939646097717e-09}
  stable: true
  collocation_multipliers:
  - [0.14171350932699195, 0.6935840529759193]
  - [0.14171350932699195, -0.6935840529759193]
  arclength: 11.056999999999997
  newton_iterations: 2
- parameter: 19.293013434454693
  frequency_hz: 19.2930134345
  initial_state: [-0.3364496401125076, -1.1344623006831487, 4.426326989421362, 0.0]
  metrics:
    stroke_amplitude_deg: 19.377029259844043
    mean_lift_N: 0.010069587631268206
    mean_lift_gf: 1.0268121765606202
    mean_drag_N: 0.004695525656677216
    lift_to_drag: 2.144506998263095
    lift_coefficient: 1.366940884834186
    aero_power_W: 0.015243388327672185
    damping_power_W: 0.0
    input_power_W: 0.015243388500783847
    rotation_amplitude_deg: 64.9999987014987
    alpha_midstroke_deg: 25.000001298501303
    flip_phase_deg: -0.024165586969946206
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.034441660750095165, 0.7245734136103688]
    - [0.034441660750095165, -0.7245734136103688]
    stable: true
    periodicity_residual: 9.435292966980261e-08
  verification: {status: verified, energy_balance_error: 1.1356507914820276e-08}
  stable: true
  collocation_multipliers:
  - [0.034434205393234524, 0.7245682068448839]
  - [0.034434205393234524, -0.7245682068448839]
  arclength: 11.256999999999996
  newton_iterations: 2
- parameter: 19.491465394470385
  frequency_hz: 19.4914653945
  initial_state: [-0.315780803123909, -1.1344617196385345, 3.824940746932449, 0.0]
  metrics:
    stroke_amplitude_deg: 18.171127158023143
    mean_lift_N: 0.00904580034150398
    mean_lift_gf: 0.9224149267592888
    mean_drag_N: 0.004218125803145713
    lift_to_drag: 2.1445070070593855
    lift_coefficient: 1.3680653759253087
    aero_power_W: 0.012988567460616779
    damping_power_W: 0.0
    input_power_W: 0.012988567612485269
    rotation_amplitude_deg: 64.99999855851438
    alpha_midstroke_deg: 25.000001441485622
    flip_phase_deg: -0.013975823731721609
    flip_duration: .nan
    floquet_multipliers:
    - [-0.060077547687732824, 0.7375875521546897]
    - [-0.060077547687732824, -0.7375875521546897]
    stable: true
    periodicity_residual: 6.813368807327792e-08
  verification: {status: verified, energy_balance_error: 1.1692474069268462e-08}
  stable: true
  collocation_multipliers:
  - [-0.06007867810031578, 0.7376022732267307]
  - [-0.06007867810031578, -0.7376022732267307]
  arclength: 11.456999999999995
  newton_iterations: 2
- parameter: 19.69035209309894
  frequency_hz: 19.6903520931
  initial_state: [-0.2981998992733027, -1.1344610398550128, 3.3594637710374915, 0.0]
  metrics:
    stroke_amplitude_deg: 17.14845229827026
    mean_lift_N: 0.008227355956647165
    mean_lift_gf: 0.8389568258933646
    mean_drag_N: 0.003836478918707808
    lift_to_drag: 2.1445070156721413
    lift_coefficient: 1.3690396777788945
    aero_power_W: 0.011273648000009516
    damping_power_W: 0.0
    input_power_W: 0.011273648134389368
    rotation_amplitude_deg: 64.9999984189242
    alpha_midstroke_deg: 25.00000158107579
    flip_phase_deg: 0.004062114000703503
    flip_duration: .nan
    floquet_multipliers:
    - [-0.14448611785248106, 0.7386779319440563]
    - [-0.14448611785248106, -0.7386779319440563]
    stable: true
    periodicity_residual: 3.7763752194837914e-08
  verification: {status: verified, energy_balance_error: 1.1919819665254918e-08}
  stable: true
  collocation_multipliers:
  - [-0.14448776189978468, 0.7386866385646943]
  - [-0.14448776189978468, -0.7386866385646943]
  arclength: 11.656999999999995
  newton_iterations: 2
- parameter: 19.889513432610503
  frequency_hz: 19.8895134326
  initial_state: [-0.28290440647661536, -1.1344602517488993, 2.9869214343415043, 0.0]
  metrics:
    stroke_amplitude_deg: 16.260737557786392
    mean_lift_N: 0.007552745163097472
    mean_lift_gf: 0.7701656695301119
    mean_drag_N: 0.0035219027393997336
    lift_to_drag: 2.1445070241731736
    lift_coefficient: 1.3698991739013548
    aero_power_W: 0.00992159742922597
    damping_power_W: 0.0
    input_power_W: 0.009921597549852288
    rotation_amplitude_deg: 64.99999828137439
    alpha_midstroke_deg: 25.000001718625608
    flip_phase_deg: -0.026004012836234183
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.22049890852813087, 0.7313099088095028]
    - [-0.22049890852813087, -0.7313099088095028]
    stable: true
    periodicity_residual: 4.229863644198533e-08
  verification: {status: verified, energy_balance_error: 1.2157953127604336e-08}
  stable: true
  collocation_multipliers:
  - [-0.22049871511013797, 0.7313075394467996]
  - [-0.22049871511013797, -0.7313075394467996]
  arclength: 11.856999999999994
  newton_iterations: 2
- parameter: 20.08886008409425
  frequency_hz: 20.0888600841
  initial_state: [-0.26937874674164974, -1.1344593453879461, 2.6813360806003077, 0.0]
  metrics:
    stroke_amplitude_deg: 15.477123764835387
    mean_lift_N: 0.006984114402305972
    mean_lift_gf: 0.7121814689324052
    mean_drag_N: 0.0032567458609800955
    lift_to_drag: 2.1445070326132694
    lift_coefficient: 1.3706697141463149
    aero_power_W: 0.008827050970490337
    damping_power_W: 0.0
    input_power_W: 0.008827051080000847
    rotation_amplitude_deg: 64.99999814501001
    alpha_midstroke_deg: 25.000001854989993
    flip_phase_deg: -0.02533042574498415
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2893122354145444, 0.7176912125307953]
    - [-0.2893122354145444, -0.7176912125307953]
    stable: true
    periodicity_residual: 2.018756960570157e-08
  verification: {status: verified, energy_balance_error: 1.2406239529221077e-08}
  stable: true
  collocation_multipliers:
  - [-0.28931306395191214, 0.7176847616793984]
  - [-0.28931306395191214, -0.7176847616793984]
  arclength: 12.056999999999993
  newton_iterations: 2
- parameter: 20.288337964858915
  frequency_hz: 20.2883379649
  initial_state: [-0.25726949963883977, -1.1344583104295747, 2.425882296614269, 0.0]
  metrics:
    stroke_amplitude_deg: 14.776565043426228
    mean_lift_N: 0.006496524743153702
    mean_lift_gf: 0.66246116086061
    mean_drag_N: 0.003029379068881117
    lift_to_drag: 2.1445070410264484
    lift_coefficient: 1.3713671651270425
    aero_power_W: 0.007922701494369884
    damping_power_W: 0.0
    input_power_W: 0.007922701594687212
    rotation_amplitude_deg: 64.99999800925379
    alpha_midstroke_deg: 25.000001990746206
    flip_phase_deg: 0.02448117086549875
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.35182811804153025, 0.6993293118128393]
    - [-0.35182811804153025, -0.6993293118128393]
    stable: true
    periodicity_residual: 6.270597862989875e-09
  verification: {status: verified, energy_balance_error: 1.2662010068507478e-08}
  stable: true
  collocation_multipliers:
  - [-0.35182680053005, 0.6993256696873744]
  - [-0.35182680053005, -0.6993256696873744]
  arclength: 12.256999999999993
  newton_iterations: 2
- parameter: 20.487912273252437
  frequency_hz: 20.4879122733
  initial_state: [-0.24632247878142005, -1.1344571360811422, 2.20908763161362, 0.0]
  metrics:
    stroke_amplitude_deg: 14.14397843456753
    mean_lift_N: 0.00607269278521287
    mean_lift_gf: 0.6192423289515655
    mean_drag_N: 0.0028317429812298807
    lift_to_drag: 2.1445070493563585
    lift_coefficient: 1.372003752980991
    aero_power_W: 0.007163230630440678
    damping_power_W: 0.0
    input_power_W: 0.007163230723015616
    rotation_amplitude_deg: 64.99999787370048
    alpha_midstroke_deg: 25.000002126299513
    flip_phase_deg: -0.023603127449249563
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4087402563541329, 0.6773165183363477]
    - [-0.4087402563541329, -0.6773165183363477]
    stable: true
    periodicity_residual: 3.6976174411792056e-09
  verification: {status: verified, energy_balance_error: 1.2923629138715353e-08}
  stable: true
  collocation_multipliers:
  - [-0.4087404072576087, 0.6773165006514057]
  - [-0.4087404072576087, -0.6773165006514057]
  arclength: 12.456999999999992
  newton_iterations: 2
- parameter: 20.687559534305173
  frequency_hz: 20.6875595343
  initial_state: [-0.23634799782551133, -1.1344558110762006, 2.0228128799089706, 0.0]
  metrics:
    stroke_amplitude_deg: 13.568144888473025
    mean_lift_N: 0.00570016387997985
    mean_lift_gf: 0.5812549525046626
    mean_drag_N: 0.0026580298997292717
    lift_to_drag: 2.1445070578628287
    lift_coefficient: 1.3725887846615756
    aero_power_W: 0.006516858003847275
    damping_power_W: 0.0
    input_power_W: 0.006516858089796154
    rotation_amplitude_deg: 64.99999773805291
    alpha_midstroke_deg: 25.000002261947092
    flip_phase_deg: -0.016811507322819177
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4606189266942644, 0.6524666495186384]
    - [-0.4606189266942644, -0.6524666495186384]
    stable: true
    periodicity_residual: 3.4329894955731465e-09
  verification: {status: verified, energy_balance_error: 1.3188698895380712e-08}
  stable: true
  collocation_multipliers:
  - [-0.4606197113053021, 0.6524676299391823]
  - [-0.4606197113053021, -0.6524676299391823]
  arclength: 12.656999999999991
  newton_iterations: 2
- parameter: 20.88726330724368
  frequency_hz: 20.8872633072
  initial_state: [-0.22720029425494787, -1.134454323653245, 1.8610975404868495, 0.0]
  metrics:
    stroke_amplitude_deg: 13.040470378545894
    mean_lift_N: 0.005369679423244934
    mean_lift_gf: 0.5475549166376831
    mean_drag_N: 0.0025039224666557015
    lift_to_drag: 2.144507066313761
    lift_coefficient: 1.3731289787553602
    aero_power_W: 0.005960560508757252
    damping_power_W: 0.0
    input_power_W: 0.005960560588963485
    rotation_amplitude_deg: 64.99999760208632
    alpha_midstroke_deg: 25.00000239791368
    flip_phase_deg: -0.02320392928850493
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5079372977251643, 0.6254069647308825]
    - [-0.5079372977251643, -0.6254069647308825]
    stable: true
    periodicity_residual: 8.48677106302182e-09
  verification: {status: verified, energy_balance_error: 1.3456156002616278e-08}
  stable: true
  collocation_multipliers:
  - [-0.5079398173040217, 0.6254102527195092]
  - [-0.5079398173040217, -0.6254102527195092]
  arclength: 12.85699999999999
  newton_iterations: 2
- parameter: 21.087011719983877
  frequency_hz: 21.08701172
  initial_state: [-0.21876466403441588, -1.1344526615390207, 1.7194622271061533, 0.0]
  metrics:
    stroke_amplitude_deg: 12.554204815925138
    mean_lift_N: 0.0050741799228331145
    mean_lift_gf: 0.5174223534880019
    mean_drag_N: 0.002366128786828349
    lift_to_drag: 2.144507074627473
    lift_coefficient: 1.3736305324298819
    aero_power_W: 0.005477209805290261
    damping_power_W: 0.0
    input_power_W: 0.005477209880470995
    rotation_amplitude_deg: 64.99999746563016
    alpha_midstroke_deg: 25.000002534369845
    flip_phase_deg: 0.02323927558846754
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5510981376902195, 0.5966315733119721]
    - [-0.5510981376902195, -0.5966315733119721]
    stable: true
    periodicity_residual: 1.5829446262084774e-08
  verification: {status: verified, energy_balance_error: 1.3726100637866895e-08}
  stable: true
  collocation_multipliers:
  - [-0.5511032668865171, 0.5966377938485949]
  - [-0.5511032668865171, -0.5966377938485949]
  arclength: 13.05699999999999
  newton_iterations: 2
- parameter: 21.286795979046143
  frequency_hz: 21.286795979
  initial_state: [-0.21094905454294977, -1.1344508119397707, 1.594467666838318, 0.0]
  metrics:
    stroke_amplitude_deg: 12.103941780820483
    mean_lift_N: 0.004808168093776449
    mean_lift_gf: 0.4902966959947025
    mean_drag_N: 0.002242085433593205
    lift_to_drag: 2.144507083332144
    lift_coefficient: 1.3740988170406496
    aero_power_W: 0.005053777515851389
    damping_power_W: 0.0
    input_power_W: 0.005053777586595801
    rotation_amplitude_deg: 64.99999732855012
    alpha_midstroke_deg: 25.00000267144988
    flip_phase_deg: -0.0032949818259679392
    flip_duration: .nan
    floquet_multipliers:
    - [-0.5904497210644506, 0.566536649730822]
    - [-0.5904497210644506, -0.566536649730822]
    stable: true
    periodicity_residual: 2.6186466816913905e-08
  verification: {status: verified, energy_balance_error: 1.3998323205238973e-08}
  stable: true
  collocation_multipliers:
  - [-0.5904525743586195, 0.5665394432195322]
  - [-0.5904525743586195, -0.5665394432195322]
  arclength: 13.256999999999989
  newton_iterations: 2
- parameter: 21.486609429706743
  frequency_hz: 21.4866094297
  initial_state: [-0.20367835397395556, -1.1344487615291328, 1.4834244423367955, 0.0]
  metrics:
    stroke_amplitude_deg: 11.68529131098293
    mean_lift_N: 0.00456728593435645
    mean_lift_gf: 0.46573355165693175
    mean_drag_N: 0.0021297602379313886
    lift_to_drag: 2.1445070919309686
    lift_coefficient: 1.3745353266458449
    aero_power_W: 0.004680165377236593
    damping_power_W: 0.0
    input_power_W: 0.004680165444033786
    rotation_amplitude_deg: 64.99999719073718
    alpha_midstroke_deg: 25.00000280926282
    flip_phase_deg: 0.02288641028455487
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6262979461320917, 0.5354432091873811]
    - [-0.6262979461320917, -0.5354432091873811]
    stable: true
    periodicity_residual: 2.415156862404734e-08
  verification: {status: verified, energy_balance_error: 1.4272400077125014e-08}
  stable: true
  collocation_multipliers:
  - [-0.6262976555139971, 0.5354428927607252]
  - [-0.6262976555139971, -0.5354428927607252]
  arclength: 13.456999999999988
  newton_iterations: 2
- parameter: 21.686446942081766
  frequency_hz: 21.6864469421
  initial_state: [-0.1968903921828839, -1.134446496425725, 1.3841957885282705, 0.0]
  metrics:
    stroke_amplitude_deg: 11.294607353189441
    mean_lift_N: 0.004348024992957038
    mean_lift_gf: 0.44337515797515337
    mean_drag_N: 0.0020275171818207685
    lift_to_drag: 2.144507100577262
    lift_coefficient: 1.3749456127156443
    aero_power_W: 0.004348418076130575
    damping_power_W: 0.0
    input_power_W: 0.004348418139393863
    rotation_amplitude_deg: 64.99999705210608
    alpha_midstroke_deg: 25.000002947893922
    flip_phase_deg: -0.021448829734338846
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6589133548301465, 0.5036155169283689]
    - [-0.6589133548301465, -0.5036155169283689]
    stable: true
    periodicity_residual: 2.0503840838670715e-08
  verification: {status: verified, energy_balance_error: 1.4548575292644657e-08}
  stable: true
  collocation_multipliers:
  - [-0.658910666914404, 0.5036132121390229]
  - [-0.658910666914404, -0.5036132121390229]
  arclength: 13.656999999999988
  newton_iterations: 2
- parameter: 21.88630449859412
  frequency_hz: 21.8863044986
  initial_state: [-0.19053308335612795, -1.134444002186877, 1.2950610957917372, 0.0]
  metrics:
    stroke_amplitude_deg: 10.928850813646521
    mean_lift_N: 0.004147523207282747
    mean_lift_gf: 0.4229296658168433
    mean_drag_N: 0.0019340216636864946
    lift_to_drag: 2.1445071092828574
    lift_coefficient: 1.3753319321439375
    aero_power_W: 0.004052179989716019
    damping_power_W: 0.0
    input_power_W: 0.004052180049798041
    rotation_amplitude_deg: 64.99999691258493
    alpha_midstroke_deg: 25.00000308741506
    flip_phase_deg: -0.0066205943675996075
    flip_duration: .nan
    floquet_multipliers:
    - [-0.6885380754055379, 0.47127210906217104]
    - [-0.6885380754055379, -0.47127210906217104]
    stable: true
    periodicity_residual: 1.6572610307838723e-08
  verification: {status: verified, energy_balance_error: 1.4827086149185523e-08}
  stable: true
  collocation_multipliers:
  - [-0.6885337657654926, 0.4712685812247544]
  - [-0.6885337657654926, -0.4712685812247544]
  arclength: 13.856999999999987
  newton_iterations: 2
- parameter: 22.086178908720704
  frequency_hz: 22.0861789087
  initial_state: [-0.18456232198381664, -1.1344412637968755, 1.2146182015379978, 0.0]
  metrics:
    stroke_amplitude_deg: 10.58545294457716
    mean_lift_N: 0.003963418457495049
    mean_lift_gf: 0.4041562059923673
    mean_drag_N: 0.001848172208957525
    lift_to_drag: 2.144507118051864
    lift_coefficient: 1.3756958753419852
    aero_power_W: 0.0037863103089074836
    damping_power_W: 0.0
    input_power_W: 0.0037863103661114417
    rotation_amplitude_deg: 64.99999677211584
    alpha_midstroke_deg: 25.000003227884168
    flip_phase_deg: 0.003365512493485713
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7153906034747146, 0.4385949536026219]
    - [-0.7153906034747146, -0.4385949536026219]
    stable: true
    periodicity_residual: 1.0519085385831818e-08
  verification: {status: verified, energy_balance_error: 1.5108100662374508e-08}
  stable: true
  collocation_multipliers:
  - [-0.7153850717178545, 0.43859092253455295]
  - [-0.7153850717178545, -0.43859092253455295]
  arclength: 14.056999999999986
  newton_iterations: 2
- parameter: 22.286067607465434
  frequency_hz: 22.2860676075
  initial_state: [-0.17894040753812224, -1.1344382656550465, 1.1417122940715432, 0.0]
  metrics:
    stroke_amplitude_deg: 10.262217913586571
    mean_lift_N: 0.003793741052131116
    mean_lift_gf: 0.38685392586980427
    mean_drag_N: 0.0017690503354203435
    lift_to_drag: 2.144507126887199
    lift_coefficient: 1.376039507091083
    aero_power_W: 0.0035466050036406013
    damping_power_W: 0.0
    input_power_W: 0.0035466050582289546
    rotation_amplitude_deg: 64.99999663064982
    alpha_midstroke_deg: 25.00000336935018
    flip_phase_deg: 0.006916525758722238
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7396682767178278, 0.40573666867731595]
    - [-0.7396682767178278, -0.40573666867731595]
    stable: true
    periodicity_residual: 8.372158633066983e-09
  verification: {status: verified, energy_balance_error: 1.5391720384024922e-08}
  stable: true
  collocation_multipliers:
  - [-0.7396622540694591, 0.4057327116136352]
  - [-0.7396622540694591, -0.4057327116136352]
  arclength: 14.256999999999985
  newton_iterations: 2
- parameter: 22.485968510123776
  frequency_hz: 22.4859685101
  initial_state: [-0.1736348446602781, -1.1344349915638203, 1.0753832574979796, 0.0]
  metrics:
    stroke_amplitude_deg: 9.957253544784518
    mean_lift_N: 0.0036368333931289256
    mean_lift_gf: 0.3708537974873097
    mean_drag_N: 0.0016958830924044142
    lift_to_drag: 2.144507135791207
    lift_coefficient: 1.376365091805175
    aero_power_W: 0.0033295923079772563
    damping_power_W: 0.0
    input_power_W: 0.003329592360178832
    rotation_amplitude_deg: 64.99999648814567
    alpha_midstroke_deg: 25.00000351185433
    flip_phase_deg: 0.004868880097760889
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7615519033578828, 0.3728258176392503]
    - [-0.7615519033578828, -0.3728258176392503]
    stable: true
    periodicity_residual: 6.446786181228389e-09
  verification: {status: verified, energy_balance_error: 1.5678068157978843e-08}
  stable: true
  collocation_multipliers:
  - [-0.7615453661723286, 0.3728222324439424]
  - [-0.7615453661723286, -0.3728222324439424]
  arclength: 14.456999999999985
  newton_iterations: 2
- parameter: 22.68587990575114
  frequency_hz: 22.6858799058
  initial_state: [-0.16861741530816454, -1.13443142471675, 1.0148260522602142, 0.0]
  metrics:
    stroke_amplitude_deg: 9.668920957242818
    mean_lift_N: 0.003491288999882646
    mean_lift_gf: 0.356012399737183
    mean_drag_N: 0.0016280146272321693
    lift_to_drag: 2.1445071447658175
    lift_coefficient: 1.376673948183684
    aero_power_W: 0.003132379845551801
    damping_power_W: 0.0
    input_power_W: 0.003132379895567151
    rotation_amplitude_deg: 64.99999634457207
    alpha_midstroke_deg: 25.00000365542793
    flip_phase_deg: -0.0022051156830623984
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7812058293811803, 0.3399709780916329]
    - [-0.7812058293811803, -0.3399709780916329]
    stable: true
    periodicity_residual: 6.622981121116883e-09
  verification: {status: verified, energy_balance_error: 1.5967204362838655e-08}
  stable: true
  collocation_multipliers:
  - [-0.7811991237841496, 0.3399676988712836]
  - [-0.7811991237841496, -0.3399676988712836]
  arclength: 14.656999999999984
  newton_iterations: 2
- parameter: 22.885800377779915
  frequency_hz: 22.8858003778
  initial_state: [-0.16386345139427838, -1.134427547686467, 0.9593604795175704, 0.0]
  metrics:
    stroke_amplitude_deg: 9.395789987215041
    mean_lift_N: 0.0033559055739927957
    mean_lift_gf: 0.3422071323023454
    mean_drag_N: 0.0015648842989525315
    lift_to_drag: 2.144507153812649
    lift_coefficient: 1.3769668686666066
    aero_power_W: 0.002952538700891353
    damping_power_W: 0.0
    input_power_W: 0.0029525387488970826
    rotation_amplitude_deg: 64.99999619989471
    alpha_midstroke_deg: 25.000003800105294
    flip_phase_deg: -0.013289038731384732
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7987810322239108, 0.30726331261489137]
    - [-0.7987810322239108, -0.30726331261489137]
    stable: true
    periodicity_residual: 1.0109281212755226e-08
  verification: {status: verified, energy_balance_error: 1.6259136181625087e-08}
  stable: true
  collocation_multipliers:
  - [-0.7987747647762584, 0.3072605328793574]
  - [-0.7987747647762584, -0.3072605328793574]
  arclength: 14.856999999999983
  newton_iterations: 2
- parameter: 23.085728744023598
  frequency_hz: 23.085728744
  initial_state: [-0.15935125758865562, -1.13442334241256, 0.908407811505295, 0.0]
  metrics:
    stroke_amplitude_deg: 9.136599972467513
    mean_lift_N: 0.003229648413633698
    mean_lift_gf: 0.3293324849600728
    mean_drag_N: 0.0015060096181802804
    lift_to_drag: 2.1445071629330625
    lift_coefficient: 1.3772456830657693
    aero_power_W: 0.0027880143627558155
    damping_power_W: 0.0
    input_power_W: 0.0027880144089084294
    rotation_amplitude_deg: 64.99999605409417
    alpha_midstroke_deg: 25.00000394590584
    flip_phase_deg: -0.02091476298583203
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8144175244028923, 0.2747803109204155]
    - [-0.8144175244028923, -0.2747803109204155]
    stable: true
    periodicity_residual: 1.2758977225725146e-08
  verification: {status: verified, energy_balance_error: 1.6553936630042525e-08}
  stable: true
  collocation_multipliers:
  - [-0.8144115881685512, 0.274778005038451]
  - [-0.8144115881685512, -0.274778005038451]
  arclength: 15.056999999999983
  newton_iterations: 2
- parameter: 23.28566401075005
  frequency_hz: 23.2856640108
  initial_state: [-0.15506164820985843, -1.1344187901893714, 0.861472519824935, 0.0]
  metrics:
    stroke_amplitude_deg: 8.890238264308092
    mean_lift_N: 0.0031116215687926655
    mean_lift_gf: 0.3172970962349697
    mean_drag_N: 0.0014509727965631783
    lift_to_drag: 2.1445071721282125
    lift_coefficient: 1.3775116798850944
    aero_power_W: 0.0026370575048327233
    damping_power_W: 0.0
    input_power_W: 0.002637057549271399
    rotation_amplitude_deg: 64.99999590714516
    alpha_midstroke_deg: 25.00000409285483
    flip_phase_deg: 0.020452941693647832
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8282433128849673, 0.24258718016098205]
    - [-0.8282433128849673, -0.24258718016098205]
    stable: true
    periodicity_residual: 1.4103099982515678e-08
  verification: {status: verified, energy_balance_error: 1.6851613967130166e-08}
  stable: true
  collocation_multipliers:
  - [-0.8282382436409627, 0.24258538493472565]
  - [-0.8282382436409627, -0.24258538493472565]
  arclength: 15.256999999999982
  newton_iterations: 2
- parameter: 23.485605337114585
  frequency_hz: 23.4856053371
  initial_state: [-0.15097757192049593, -1.1344138716537058, 0.8181278395038057, 0.0]
  metrics:
    stroke_amplitude_deg: 8.655716638607878
    mean_lift_N: 0.003001044863095101
    mean_lift_gf: 0.30602141027722013
    mean_drag_N: 0.0013994100318830485
    lift_to_drag: 2.1445071813990713
    lift_coefficient: 1.377766056024041
    aero_power_W: 0.002498169609021784
    damping_power_W: 0.0
    input_power_W: 0.0024981696518708413
    rotation_amplitude_deg: 64.99999575902973
    alpha_midstroke_deg: 25.000004240970274
    flip_phase_deg: 0.006945251318785826
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8403783966070948, 0.21073934779956394]
    - [-0.8403783966070948, -0.21073934779956394]
    stable: true
    periodicity_residual: 1.2091264881512901e-08
  verification: {status: verified, energy_balance_error: 1.7152180665407588e-08}
  stable: true
  collocation_multipliers:
  - [-0.8403738240734941, 0.21073770982534715]
  - [-0.8403738240734941, -0.21073770982534715]
  arclength: 15.456999999999981
  newton_iterations: 2
- parameter: 23.68555200732315
  frequency_hz: 23.6855520073
  initial_state: [-0.14708380479636943, -1.1344085667724504, 0.7780042542352028, 0.0]
  metrics:
    stroke_amplitude_deg: 8.43215876835
    mean_lift_N: 0.002897235415430541
    mean_lift_gf: 0.2954357925928366
    mean_drag_N: 0.0013510028914484845
    lift_to_drag: 2.144507190746465
    lift_coefficient: 1.3780081451323007
    aero_power_W: 0.0023700598310004936
    damping_power_W: 0.0
    input_power_W: 0.0023700598723714952
    rotation_amplitude_deg: 64.99999560973254
    alpha_midstroke_deg: 25.00000439026747
    flip_phase_deg: -0.01692555033929239
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.850932287541357, 0.1792823012626957]
    - [-0.850932287541357, -0.1792823012626957]
    stable: true
    periodicity_residual: 1.5974718730522806e-08
  verification: {status: verified, energy_balance_error: 1.7455677874979688e-08}
  stable: true
  collocation_multipliers:
  - [-0.8509288005048071, 0.17928125214544907]
  - [-0.8509288005048071, -0.17928125214544907]
  arclength: 15.65699999999998
  newton_iterations: 2
- parameter: 23.885503408633753
  frequency_hz: 23.8855034086
  initial_state: [-0.14336669721164605, -1.1344028548301044, 0.7407802309843065, 0.0]
  metrics:
    stroke_amplitude_deg: 8.218771586830691
    mean_lift_N: 0.002799592651082101
    mean_lift_gf: 0.28547900160422784
    mean_drag_N: 0.00130547132266973
    lift_to_drag: 2.1445072001710814
    lift_coefficient: 1.3782398300660412
    aero_power_W: 0.002251610476973554
    damping_power_W: 0.0
    input_power_W: 0.002251610516966852
    rotation_amplitude_deg: 64.99999545924105
    alpha_midstroke_deg: 25.00000454075895
    flip_phase_deg: 0.018894560422896944
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8600085312196247, 0.1482555753320438]
    - [-0.8600085312196247, -0.1482555753320438]
    stable: true
    periodicity_residual: 2.0897011431608363e-08
  verification: {status: verified, energy_balance_error: 1.7762085154005004e-08}
  stable: true
  collocation_multipliers:
  - [-0.8600058294913884, 0.14825474666838676]
  - [-0.8600058294913884, -0.14825474666838676]
  arclength: 15.85699999999998
  newton_iterations: 2
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610898, -1.1343993925842326, 0.7206608139011085, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129287
    mean_lift_N: 0.002746250309820963
    mean_lift_gf: 0.28003959658200944
    mean_drag_N: 0.0012805973804359942
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.3783683070998716
    aero_power_W: 0.0021877537478277565
    damping_power_W: 0.0
    input_power_W: 0.002187753787073535
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.01761754588926473
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8645772500780533, 0.13069533388331442]
    - [-0.8645772500780533, -0.13069533388331442]
    stable: true
    periodicity_residual: 1.3740447250342728e-08
  verification: {status: verified, energy_balance_error: 1.7938846105028836e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751709173399, 0.1306948533389945]
  - [-0.8645751709173399, -0.1306948533389945]
  arclength: 15.971523187999898
  newton_iterations: 2
