format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: '84 points on 1 pieces (84 verified), 2 folds, 2 jumps, 1 hysteresis
    bands, 0 micro-folds', code: complete}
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
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 12.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 100, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 12.0, stop: 24.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.2, scale: null, max_points: 2000, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: all, samples: 0, min_jump_deg: 5.0, startup: false}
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
    solve_time_s: 0.012697390000084852
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.020887255999923582
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 0.04686634100016818
    jacobian_evaluations: 192
    rejected_steps: 1
    event_mesh_renewals: 0
    folds_stepped_over: 0
    points: 84
    pieces: 1
    continuation_time_s: 0.04692100300007951
    start_time_s: 0.05307663600001433
    start: harmonic balance
    verification_time_s: 0.5806154310000693
    walk_time_s: 0.18738006199987467
    total_time_s: 0.8679931320000378
    retraced_folds: []
    first_piece: branch traced from 12 to 24
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.11632958400014104
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 0.9878756970001632
  date: '2026-12-23T20:13:22Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 84
  special_points:
  - kind: fold
    parameter: 19.850609463139435
    frequency_hz: 19.8506094631
    between_points: [44, 45]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173339166347
    mean_lift_gf: 16.532868183197603
    aero_power_W: 0.9712803610905166
    collocation_multipliers:
    - [0.9999999971697151, 0.0]
    - [0.0799430797848536, 0.0]
    floquet_multipliers:
    - [0.07994568000031155, 0.0]
    - [1.0000218900172537, 0.0]
    periodicity_residual: 5.241233488204415e-07
  - kind: fold
    parameter: 18.552229383251042
    frequency_hz: 18.5522293833
    between_points: [54, 55]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.224291372716124
    mean_lift_gf: 2.6062217663000635
    aero_power_W: 0.06122356655964556
    collocation_multipliers:
    - [1.0000035502047016, 0.0]
    - [0.3437520854255114, 0.0]
    floquet_multipliers:
    - [0.3437644734944172, 0.0]
    - [0.9999974521585515, 0.0]
    periodicity_residual: 1.5099471228569055e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25271938369158, parameter: 16.39057373880342, frequency_hz: 16.390573738785978,
      stable: true}
    mean_lift: {value_gf: 22.563708174042418, parameter: 18.652579874839688, frequency_hz: 18.652579874880313,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139435, sweep: increasing, at: fold, from_stroke_amplitude_deg: 80.85459100177576,
    to_stroke_amplitude_deg: 16.173280412962377, landing_parameter: 19.910609463139433, landing_cycles: 71}
  - {direction: up, parameter: 18.552229383251042, sweep: decreasing, at: fold, from_stroke_amplitude_deg: 27.697843646734636,
    to_stroke_amplitude_deg: 95.49905439974106, landing_parameter: 18.492229383251043, landing_cycles: 29}
  hysteresis_band:
  - [18.552229383251042, 19.850609463139435]
  micro_folds: []
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: complete
    message: branch traced from 12 to 24
    points: [0, 83]
    from: 12.0
    to: 24.0
  walks:
    increasing:
    - from: 12.0
      to: 19.804473399794965
      piece: 0
      method: continuation
      points: [0, 44]
    - from: 19.889513432610592
      to: 24.0
      piece: 0
      method: continuation
      points: [62, 83]
    decreasing:
    - from: 18.617736743593905
      to: 24.0
      piece: 0
      method: continuation
      points: [55, 83]
    - from: 12.0
      to: 18.540146584706992
      piece: 0
      method: continuation
      points: [0, 36]
orbits:
- parameter: 12.0
  piece: 0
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
  verification: {status: verified, energy_balance_error: 8.632847830723402e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10161457927055918, 0.20406672274863644]
  - [-0.10161457927055918, -0.20406672274863644]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  piece: 0
  frequency_hz: 12.048664128
  initial_state: [1.128174765695743, -1.134464007817954, 74.92831473669314, 0.0]
  metrics:
    stroke_amplitude_deg: 89.4476539180411
    mean_lift_N: 0.08276880599923038
    mean_lift_gf: 8.440069340624003
    mean_drag_N: 0.03859572792354019
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.3519591114803122
    aero_power_W: 0.3566394752210762
    damping_power_W: 0.0
    input_power_W: 0.3566394783244937
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261958
    flip_phase_deg: -0.03306879497225577
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0992225832561238, 0.20437181654318853]
    - [-0.0992225832561238, -0.20437181654318853]
    stable: true
    periodicity_residual: 1.6826323237264693e-08
  verification: {status: verified, energy_balance_error: 8.701833957207777e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0992242754433601, 0.20437328878111996]
  - [-0.0992242754433601, -0.20437328878111996]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.1265125875149
  piece: 0
  frequency_hz: 12.1265125875
  initial_state: [1.122765802192389, -1.1344640080155604, 76.19820934896856, 0.0]
  metrics:
    stroke_amplitude_deg: 89.77761070053302
    mean_lift_N: 0.08444869413962866
    mean_lift_gf: 8.61137025789935
    mean_drag_N: 0.039379072628251806
    lift_to_drag: 2.1445069297808317
    lift_coefficient: 1.3517537387197804
    aero_power_W: 0.3675148978403507
    damping_power_W: 0.0
    input_power_W: 0.36751490107819945
    rotation_amplitude_deg: 64.9999998468744
    alpha_midstroke_deg: 25.0000001531256
    flip_phase_deg: -0.024781203837154445
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0954060224072719, 0.20481540107066978]
    - [-0.0954060224072719, -0.20481540107066978]
    stable: true
    periodicity_residual: 2.5395191292935123e-07
  verification: {status: verified, energy_balance_error: 8.810115609953009e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09540929837178933, 0.20481748578606032]
  - [-0.09540929837178933, -0.20481748578606032]
  arclength: 0.13
  newton_iterations: 2
- parameter: 12.251033893283845
  piece: 0
  frequency_hz: 12.2510338933
  initial_state: [1.1136565422312916, -1.134464008312085, 78.23105901936616, 0.0]
  metrics:
    stroke_amplitude_deg: 90.29406655248683
    mean_lift_N: 0.08716594827702316
    mean_lift_gf: 8.888453067767603
    mean_drag_N: 0.040646149041671964
    lift_to_drag: 2.144506929491828
    lift_coefficient: 1.35143612022327
    aero_power_W: 0.38533527971781634
    damping_power_W: 0.0
    input_power_W: 0.3853352831509402
    rotation_amplitude_deg: 64.99999985169332
    alpha_midstroke_deg: 25.00000014830668
    flip_phase_deg: -0.01727878917257213
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.08934533422258548, 0.20543332416315013]
    - [-0.08934533422258548, -0.20543332416315013]
    stable: true
    periodicity_residual: 3.3804098518793316e-07
  verification: {status: verified, energy_balance_error: 8.909445853738006e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.08933191995868581, 0.20542173993699106]
  - [-0.08933191995868581, -0.20542173993699106]
  arclength: 0.258
  newton_iterations: 2
- parameter: 12.445506217628669
  piece: 0
  frequency_hz: 12.4455062176
  initial_state: [1.0983168807337975, -1.1344640087318731, 81.40878092605377, 0.0]
  metrics:
    stroke_amplitude_deg: 91.07292105152128
    mean_lift_N: 0.091482182583492
    mean_lift_gf: 9.328586477899384
    mean_drag_N: 0.042658842153169736
    lift_to_drag: 2.1445069290680334
    lift_coefficient: 1.350969125283776
    aero_power_W: 0.41421527185985973
    damping_power_W: 0.0
    input_power_W: 0.41421527558655646
    rotation_amplitude_deg: 64.99999985876369
    alpha_midstroke_deg: 25.00000014123632
    flip_phase_deg: -0.01109453881994359
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07998101546148806, 0.20617910582884647]
    - [-0.07998101546148806, -0.20617910582884647]
    stable: true
    periodicity_residual: 2.153524138057176e-07
  verification: {status: verified, energy_balance_error: 8.997004573798631e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07997567284394509, 0.20617271718558092]
  - [-0.07997567284394509, -0.20617271718558092]
  arclength: 0.458
  newton_iterations: 2
- parameter: 12.639859431133383
  piece: 0
  frequency_hz: 12.6398594311
  initial_state: [1.0816461940541262, -1.1344640091052123, 84.58621115212499, 0.0]
  metrics:
    stroke_amplitude_deg: 91.81756444224621
    mean_lift_N: 0.09588007392938293
    mean_lift_gf: 9.777046588731414
    mean_drag_N: 0.04470961256749235
    lift_to_drag: 2.144506928675464
    lift_coefficient: 1.3505320845371083
    aero_power_W: 0.4443498243090298
    damping_power_W: 0.0
    input_power_W: 0.44434982841638665
    rotation_amplitude_deg: 64.99999986531652
    alpha_midstroke_deg: 25.000000134683486
    flip_phase_deg: 0.030098854237375083
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07073354311485731, 0.2066678405185497]
    - [-0.07073354311485731, -0.2066678405185497]
    stable: true
    periodicity_residual: 2.7572251747426826e-07
  verification: {status: verified, energy_balance_error: 9.243520714677226e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07073364069883553, 0.20666680363695236]
  - [-0.07073364069883553, -0.20666680363695236]
  arclength: 0.658
  newton_iterations: 2
- parameter: 12.834088311385836
  piece: 0
  frequency_hz: 12.8340883114
  initial_state: [1.0636646408469315, -1.1344640094385383, 87.76160405314128, 0.0]
  metrics:
    stroke_amplitude_deg: 92.52794598033162
    mean_lift_N: 0.10035464743545333
    mean_lift_gf: 10.233326103761563
    mean_drag_N: 0.046796140460350945
    lift_to_drag: 2.1445069283113423
    lift_coefficient: 1.3501255971251542
    aero_power_W: 0.4757266518671477
    damping_power_W: 0.0
    input_power_W: 0.47572665630728883
    rotation_amplitude_deg: 64.99999987139647
    alpha_midstroke_deg: 25.000000128603524
    flip_phase_deg: -0.009180563388216318
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06158946742772118, 0.20690916833763418]
    - [-0.06158946742772118, -0.20690916833763418]
    stable: true
    periodicity_residual: 3.364842191246897e-07
  verification: {status: verified, energy_balance_error: 9.33338732395673e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.061605618988152894, 0.2069293566264505]
  - [-0.061605618988152894, -0.2069293566264505]
  arclength: 0.8580000000000001
  newton_iterations: 2
- parameter: 13.028186981411658
  piece: 0
  frequency_hz: 13.0281869814
  initial_state: [1.0443917618897787, -1.1344640097372618, 90.93366156908391, 0.0]
  metrics:
    stroke_amplitude_deg: 93.20425417835132
    mean_lift_N: 0.10490079037685832
    mean_lift_gf: 10.696903670148146
    mean_drag_N: 0.0489160417290514
    lift_to_drag: 2.144506927970776
    lift_coefficient: 1.3497455194936956
    aero_power_W: 0.5083293715063693
    damping_power_W: 0.0
    input_power_W: 0.5083293763245709
    rotation_amplitude_deg: 64.99999987704409
    alpha_midstroke_deg: 25.000000122955914
    flip_phase_deg: -0.03715998776561661
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.05253554964159525, 0.20691035779858702]
    - [-0.05253554964159525, -0.20691035779858702]
    stable: true
    periodicity_residual: 9.879986317992461e-09
  verification: {status: verified, energy_balance_error: 9.47850319078873e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05253551397225592, 0.20691026990751396]
  - [-0.05253551397225592, -0.20691026990751396]
  arclength: 1.058
  newton_iterations: 2
- parameter: 13.22215005386368
  piece: 0
  frequency_hz: 13.2221500539
  initial_state: [1.0238438322928536, -1.1344640100059293, 94.10124002857272, 0.0]
  metrics:
    stroke_amplitude_deg: 93.84634570366298
    mean_lift_N: 0.10951262849649214
    mean_lift_gf: 11.167180280370172
    mean_drag_N: 0.051066577162351155
    lift_to_drag: 2.1445069276589455
    lift_coefficient: 1.3493912154796806
    aero_power_W: 0.5421325064600572
    damping_power_W: 0.0
    input_power_W: 0.5421325117035352
    rotation_amplitude_deg: 64.99999988229467
    alpha_midstroke_deg: 25.00000011770533
    flip_phase_deg: 0.029276297859516354
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04355874723064243, 0.20667643600920504]
    - [-0.04355874723064243, -0.20667643600920504]
    stable: true
    periodicity_residual: 1.967719057218568e-07
  verification: {status: verified, energy_balance_error: 9.671948964401845e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.04354459164376448, 0.20665903407268937]
  - [-0.04354459164376448, -0.20665903407268937]
  arclength: 1.258
  newton_iterations: 2
- parameter: 13.415971038144656
  piece: 0
  frequency_hz: 13.4159710381
  initial_state: [1.0020361285743598, -1.1344640102484014, 97.26364438243446, 0.0]
  metrics:
    stroke_amplitude_deg: 94.45421540045007
    mean_lift_N: 0.11418418346886224
    mean_lift_gf: 11.643546314884516
    mean_drag_N: 0.053244959021459426
    lift_to_drag: 2.144506927366445
    lift_coefficient: 1.3490610637416098
    aero_power_W: 0.5771065126157167
    damping_power_W: 0.0
    input_power_W: 0.5771065182179165
    rotation_amplitude_deg: 64.99999988718078
    alpha_midstroke_deg: 25.00000011281922
    flip_phase_deg: 0.01861739883536226
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03464541124780355, 0.2062099940284305]
    - [-0.03464541124780355, -0.2062099940284305]
    stable: true
    periodicity_residual: 2.9833046173088904e-07
  verification: {status: verified, energy_balance_error: 9.70739306923312e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.034644527151980735, 0.20620743432421618]
  - [-0.034644527151980735, -0.20620743432421618]
  arclength: 1.458
  newton_iterations: 2
- parameter: 13.609643813355875
  piece: 0
  frequency_hz: 13.6096438134
  initial_state: [0.9789814282517623, -1.1344640104679482, 100.42029023112396, 0.0]
  metrics:
    stroke_amplitude_deg: 95.02776753708454
    mean_lift_N: 0.11890879635226502
    mean_lift_gf: 12.125322750609538
    mean_drag_N: 0.055448082190808226
    lift_to_drag: 2.1445069270939876
    lift_coefficient: 1.3487516302456348
    aero_power_W: 0.6132124173738589
    damping_power_W: 0.0
    input_power_W: 0.6132124234590913
    rotation_amplitude_deg: 64.99999989173124
    alpha_midstroke_deg: 25.00000010826876
    flip_phase_deg: 0.018333756759881456
    flip_duration: .nan
    floquet_multipliers:
    - [-0.02578235904453869, 0.20551165966652887]
    - [-0.02578235904453869, -0.20551165966652887]
    stable: true
    periodicity_residual: 3.010113321160615e-07
  verification: {status: verified, energy_balance_error: 9.923530894463296e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.025787493400951458, 0.2055179356996184]
  - [-0.025787493400951458, -0.2055179356996184]
  arclength: 1.658
  newton_iterations: 2
- parameter: 13.80316143325901
  piece: 0
  frequency_hz: 13.8031614333
  initial_state: [0.9546902233920669, -1.1344640106673634, 103.57087502552102, 0.0]
  metrics:
    stroke_amplitude_deg: 95.56680493143286
    mean_lift_N: 0.12367941543294306
    mean_lift_gf: 12.611790512860463
    mean_drag_N: 0.057672658402268664
    lift_to_drag: 2.1445069268400134
    lift_coefficient: 1.3484620465622803
    aero_power_W: 0.6504044951394639
    damping_power_W: 0.0
    input_power_W: 0.6504045016347965
    rotation_amplitude_deg: 64.99999989597211
    alpha_midstroke_deg: 25.000000104027887
    flip_phase_deg: 0.02877451403303948
    flip_duration: .nan
    floquet_multipliers:
    - [-0.01695569013208841, 0.20457946608206373]
    - [-0.01695569013208841, -0.20457946608206373]
    stable: true
    periodicity_residual: 4.4093382805288215e-07
  verification: {status: verified, energy_balance_error: 9.986604626473694e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.016965549428502733, 0.20459733087462884]
  - [-0.016965549428502733, -0.20459733087462884]
  arclength: 1.8579999999999999
  newton_iterations: 2
- parameter: 13.996515901798459
  piece: 0
  frequency_hz: 13.9965159018
  initial_state: [0.9291715118936021, -1.1344640108490465, 106.71542732463072, 0.0]
  metrics:
    stroke_amplitude_deg: 96.07121395152508
    mean_lift_N: 0.12848883012938542
    mean_lift_gf: 13.102214326950122
    mean_drag_N: 0.059915325306497
    lift_to_drag: 2.1445069266018413
    lift_coefficient: 1.3481912538129937
    aero_power_W: 0.6886316757047374
    damping_power_W: 0.0
    input_power_W: 0.6886316826568742
    rotation_amplitude_deg: 64.9999998999273
    alpha_midstroke_deg: 25.00000010007269
    flip_phase_deg: -0.03709944188770811
    flip_duration: .nan
    floquet_multipliers:
    - [-0.008152162090327545, 0.2034092079759174]
    - [-0.008152162090327545, -0.2034092079759174]
    stable: true
    periodicity_residual: 1.4277046409966497e-08
  verification: {status: verified, energy_balance_error: 1.0095580905262553e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.008152079027771587, 0.2034091851532112]
  - [-0.008152079027771587, -0.2034091851532112]
  arclength: 2.058
  newton_iterations: 2
- parameter: 14.189699646421166
  piece: 0
  frequency_hz: 14.1896996464
  initial_state: [0.9024307205418363, -1.134464011015043, 109.85386712961729, 0.0]
  metrics:
    stroke_amplitude_deg: 96.54063266723234
    mean_lift_N: 0.13332880303092842
    mean_lift_gf: 13.595754210757844
    mean_drag_N: 0.06217224173571487
    lift_to_drag: 2.144506926381869
    lift_coefficient: 1.3479378378502416
    aero_power_W: 0.7278298694661849
    damping_power_W: 0.0
    input_power_W: 0.7278298769315806
    rotation_amplitude_deg: 64.99999990361775
    alpha_midstroke_deg: 25.000000096382266
    flip_phase_deg: -0.003795372162078001
    flip_duration: .nan
    floquet_multipliers:
    - [0.00064230435888794, 0.2019943251096519]
    - [0.00064230435888794, -0.2019943251096519]
    stable: true
    periodicity_residual: 2.9615884637651067e-07
  verification: {status: verified, energy_balance_error: 1.0257061413175699e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0006538451936447462, 0.2019752074503553]
  - [0.0006538451936447462, -0.2019752074503553]
  arclength: 2.258
  newton_iterations: 2
- parameter: 14.382703359330653
  piece: 0
  frequency_hz: 14.3827033593
  initial_state: [0.8744713041493035, -1.1344640111671285, 112.9864528565545, 0.0]
  metrics:
    stroke_amplitude_deg: 96.97487478440179
    mean_lift_N: 0.13819099586899555
    mean_lift_gf: 14.091559897518067
    mean_drag_N: 0.06443951949153198
    lift_to_drag: 2.144506926175253
    lift_coefficient: 1.3476987207271993
    aero_power_W: 0.7679300342720988
    damping_power_W: 0.0
    input_power_W: 0.7679300421526825
    rotation_amplitude_deg: 64.99999990706286
    alpha_midstroke_deg: 25.000000092937142
    flip_phase_deg: 0.024801797313775756
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.009442135844439765, 0.20032491040575148]
    - [0.009442135844439765, -0.20032491040575148]
    stable: true
    periodicity_residual: 3.1230720494815803e-07
  verification: {status: verified, energy_balance_error: 1.026211138714314e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.009444878458645755, 0.20031808213215493]
  - [0.009444878458645755, -0.20031808213215493]
  arclength: 2.458
  newton_iterations: 2
- parameter: 14.575517934807337
  piece: 0
  frequency_hz: 14.5755179348
  initial_state: [0.8452939304895449, -1.1344640113068252, 116.11328401896337, 0.0]
  metrics:
    stroke_amplitude_deg: 97.37343034235118
    mean_lift_N: 0.14306613293821588
    mean_lift_gf: 14.588685528515434
    mean_drag_N: 0.06671283324146472
    lift_to_drag: 2.1445069259821885
    lift_coefficient: 1.347474258399414
    aero_power_W: 0.808849809253853
    damping_power_W: 0.0
    input_power_W: 0.8088498177139036
    rotation_amplitude_deg: 64.99999991027975
    alpha_midstroke_deg: 25.00000008972024
    flip_phase_deg: 0.0156497999248916
    flip_duration: .nan
    floquet_multipliers:
    - [0.018262050441189174, 0.19838867107301617]
    - [0.018262050441189174, -0.19838867107301617]
    stable: true
    periodicity_residual: 3.4182237765636495e-07
  verification: {status: verified, energy_balance_error: 1.0459359048791961e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01826391718107344, 0.19838280562613111]
  - [0.01826391718107344, -0.19838280562613111]
  arclength: 2.6580000000000004
  newton_iterations: 2
- parameter: 14.768132726966572
  piece: 0
  frequency_hz: 14.768132727
  initial_state: [0.814896143635697, -1.1344640114354574, 119.23456696712645, 0.0]
  metrics:
    stroke_amplitude_deg: 97.73584286325145
    mean_lift_N: 0.14794444945850133
    mean_lift_gf: 15.086135373292748
    mean_drag_N: 0.06898762959377931
    lift_to_drag: 2.1445069258016893
    lift_coefficient: 1.3472628924711958
    aero_power_W: 0.850498179371444
    damping_power_W: 0.0
    input_power_W: 0.8504981882654657
    rotation_amplitude_deg: 64.99999991328409
    alpha_midstroke_deg: 25.00000008671591
    flip_phase_deg: 0.0020090448402790497
    flip_duration: .nan
    floquet_multipliers:
    - [0.027117181922371662, 0.19616952913762828]
    - [0.027117181922371662, -0.19616952913762828]
    stable: true
    periodicity_residual: 7.652148612948109e-08
  verification: {status: verified, energy_balance_error: 1.0457425852312807e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.027103124940039806, 0.19620230177872672]
  - [0.027103124940039806, -0.19620230177872672]
  arclength: 2.8580000000000005
  newton_iterations: 2
- parameter: 14.960536012038734
  piece: 0
  frequency_hz: 14.960536012
  initial_state: [0.7832730692769517, -1.1344640115541753, 122.35049971884484, 0.0]
  metrics:
    stroke_amplitude_deg: 98.06166706454982
    mean_lift_N: 0.15281566408615083
    mean_lift_gf: 15.582861026563691
    mean_drag_N: 0.07125911427916755
    lift_to_drag: 2.1445069256330367
    lift_coefficient: 1.3470620226562877
    aero_power_W: 0.8927741661392867
    damping_power_W: 0.0
    input_power_W: 0.8927741755946558
    rotation_amplitude_deg: 64.99999991609002
    alpha_midstroke_deg: 25.000000083909978
    flip_phase_deg: 0.004253337176985939
    flip_duration: .nan
    floquet_multipliers:
    - [0.0360237404527997, 0.19364631847326125]
    - [0.0360237404527997, -0.19364631847326125]
    stable: true
    periodicity_residual: 4.949593052137508e-08
  verification: {status: verified, energy_balance_error: 1.059099747927798e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.036021053090713684, 0.19365306362771076]
  - [0.036021053090713684, -0.19365306362771076]
  arclength: 3.0580000000000007
  newton_iterations: 2
- parameter: 15.152715274771504
  piece: 0
  frequency_hz: 15.1527152748
  initial_state: [0.7504160950858676, -1.134464011663974, 125.46100373050675, 0.0]
  metrics:
    stroke_amplitude_deg: 98.35017797417301
    mean_lift_N: 0.15766841398331632
    mean_lift_gf: 16.077703801330355
    mean_drag_N: 0.07352198871932661
    lift_to_drag: 2.144506925475348
    lift_coefficient: 1.3468711311357657
    aero_power_W: 0.9355619332118204
    damping_power_W: 0.0
    input_power_W: 0.9355619431934
    rotation_amplitude_deg: 64.99999991871027
    alpha_midstroke_deg: 25.000000081289734
    flip_phase_deg: 0.023068782538386748
    flip_duration: .nan
    floquet_multipliers:
    - [0.04499828129880865, 0.19079475532728388]
    - [0.04499828129880865, -0.19079475532728388]
    stable: true
    periodicity_residual: 6.772277822979101e-07
  verification: {status: verified, energy_balance_error: 1.0669074075246799e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.045001756593535495, 0.19079012441608564]
  - [0.045001756593535495, -0.19079012441608564]
  arclength: 3.258000000000001
  newton_iterations: 2
- parameter: 15.34465562681882
  piece: 0
  frequency_hz: 15.3446556268
  initial_state: [0.716313430288789, -1.134464011765728, 128.5660540367573, 0.0]
  metrics:
    stroke_amplitude_deg: 98.60068750892735
    mean_lift_N: 0.16249101644662708
    mean_lift_gf: 16.56947239338888
    mean_drag_N: 0.07577080518020561
    lift_to_drag: 2.1445069253279665
    lift_coefficient: 1.3466903492228481
    aero_power_W: 0.9787375591423881
    damping_power_W: 0.0
    input_power_W: 0.9787375696131176
    rotation_amplitude_deg: 64.99999992115633
    alpha_midstroke_deg: 25.00000007884367
    flip_phase_deg: -0.029590270258301386
    flip_duration: .nan
    floquet_multipliers:
    - [0.05405818165075485, 0.1875833912601279]
    - [0.05405818165075485, -0.1875833912601279]
    stable: true
    periodicity_residual: 4.855637013080103e-08
  verification: {status: verified, energy_balance_error: 1.0698199221883033e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05406055941923827, 0.1875758816980648]
  - [0.05406055941923827, -0.1875758816980648]
  arclength: 3.458000000000001
  newton_iterations: 2
- parameter: 15.536341961715861
  piece: 0
  frequency_hz: 15.5363419617
  initial_state: [0.6809500260583138, -1.1344640118601892, 131.66498904069675, 0.0]
  metrics:
    stroke_amplitude_deg: 98.8122784088368
    mean_lift_N: 0.16727026974363102
    mean_lift_gf: 17.056820600677195
    mean_drag_N: 0.07799940759286102
    lift_to_drag: 2.144506925190296
    lift_coefficient: 1.3465173643978678
    aero_power_W: 1.022156780189659
    damping_power_W: 0.0
    input_power_W: 1.0221567912717926
    rotation_amplitude_deg: 64.99999992343828
    alpha_midstroke_deg: 25.00000007656175
    flip_phase_deg: 0.02634691642225579
    flip_duration: .nan
    floquet_multipliers:
    - [0.06322259207870286, 0.18397405065786138]
    - [0.06322259207870286, -0.18397405065786138]
    stable: true
    periodicity_residual: 2.7974313786720296e-07
  verification: {status: verified, energy_balance_error: 1.0841911681088527e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06322994838043507, 0.1839506916506005]
  - [0.06322994838043507, -0.1839506916506005]
  arclength: 3.6580000000000013
  newton_iterations: 2
- parameter: 15.727755788164146
  piece: 0
  frequency_hz: 15.7277557882
  initial_state: [0.6443064067710484, -1.1344640119480216, 134.75708780288826, 0.0]
  metrics:
    stroke_amplitude_deg: 98.98398748732994
    mean_lift_N: 0.17199252613813631
    mean_lift_gf: 17.53835674140877
    mean_drag_N: 0.08020143191339031
    lift_to_drag: 2.1445069250617794
    lift_coefficient: 1.3463523795094958
    aero_power_W: 1.0656661930202938
    damping_power_W: 0.0
    input_power_W: 1.065666204534349
    rotation_amplitude_deg: 64.99999992556528
    alpha_midstroke_deg: 25.000000074434723
    flip_phase_deg: 0.013459704268225618
    flip_duration: .nan
    floquet_multipliers:
    - [0.07251149575411824, 0.17991915944691061]
    - [0.07251149575411824, -0.17991915944691061]
    stable: true
    periodicity_residual: 3.5594686773352833e-07
  verification: {status: verified, energy_balance_error: 1.0804560767519273e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07251308489280966, 0.17990966822500518]
  - [0.07251308489280966, -0.17990966822500518]
  arclength: 3.8580000000000014
  newton_iterations: 2
- parameter: 15.918877613314972
  piece: 0
  frequency_hz: 15.9188776133
  initial_state: [0.6063600194952222, -1.1344640120297964, 137.84086887561529, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11469776639356
    mean_lift_N: 0.17664264421030457
    mean_lift_gf: 18.012536820453935
    mean_drag_N: 0.08236981758176729
    lift_to_drag: 2.1445069249419433
    lift_coefficient: 1.3461923512273568
    aero_power_W: 1.1090913471004762
    damping_power_W: 0.0
    input_power_W: 1.109091359269403
    rotation_amplitude_deg: 64.99999992754542
    alpha_midstroke_deg: 25.000000072454586
    flip_phase_deg: 0.022842237024109896
    flip_duration: .nan
    floquet_multipliers:
    - [0.08194683754059379, 0.17535944702395104]
    - [0.08194683754059379, -0.17535944702395104]
    stable: true
    periodicity_residual: 2.6151307694661295e-07
  verification: {status: verified, energy_balance_error: 1.0971978686379618e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08194981262689, 0.17534187667777384]
  - [0.08194981262689, -0.17534187667777384]
  arclength: 4.058000000000002
  newton_iterations: 2
- parameter: 16.109684236539838
  piece: 0
  frequency_hz: 16.1096842365
  initial_state: [0.5670829047385448, -1.1344640121060159, 140.91439212140227, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20304884244645
    mean_lift_N: 0.18120447013466773
    mean_lift_gf: 18.477713606039547
    mean_drag_N: 0.08449703194546787
    lift_to_drag: 2.144506924830357
    lift_coefficient: 1.3460381931611909
    aero_power_W: 1.1522429069502806
    damping_power_W: 0.0
    input_power_W: 1.152242919523236
    rotation_amplitude_deg: 64.99999992938581
    alpha_midstroke_deg: 25.00000007061419
    flip_phase_deg: -0.03327036070075438
    flip_duration: .nan
    floquet_multipliers:
    - [0.09155183079787098, 0.17022027382097013]
    - [0.09155183079787098, -0.17022027382097013]
    stable: true
    periodicity_residual: 4.6453389627204124e-07
  verification: {status: verified, energy_balance_error: 1.0911722806435041e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09154979825983944, 0.17022667094428803]
  - [0.09154979825983944, -0.17022667094428803]
  arclength: 4.258000000000002
  newton_iterations: 2
- parameter: 16.300149942746728
  piece: 0
  frequency_hz: 16.3001499427
  initial_state: [0.5264433777046464, -1.1344640121771128, 143.97482969633302, 0.0]
  metrics:
    stroke_amplitude_deg: 99.2475618779994
    mean_lift_N: 0.18566039722225644
    mean_lift_gf: 18.93209171554572
    mean_drag_N: 0.08657486487059081
    lift_to_drag: 2.1445069247266555
    lift_coefficient: 1.3458881032385557
    aero_power_W: 1.1949104067757776
    damping_power_W: 0.0
    input_power_W: 1.194910420000796
    rotation_amplitude_deg: 64.9999999310925
    alpha_midstroke_deg: 25.00000006890749
    flip_phase_deg: 0.02608322788197806
    flip_duration: .nan
    floquet_multipliers:
    - [0.10135282586590912, 0.16440571115489827]
    - [0.10135282586590912, -0.16440571115489827]
    stable: true
    periodicity_residual: 4.908676066242066e-07
  verification: {status: verified, energy_balance_error: 1.1067790683180903e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10135171436235822, 0.1644057557146545]
  - [0.10135171436235822, -0.1644057557146545]
  arclength: 4.458000000000002
  newton_iterations: 2
- parameter: 16.490244814260766
  piece: 0
  frequency_hz: 16.4902448143
  initial_state: [0.48440378172187504, -1.1344640122434595, 147.0183570823086, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24644082829413
    mean_lift_N: 0.18999112359404363
    mean_lift_gf: 19.37370290507397
    mean_drag_N: 0.08859431574312908
    lift_to_drag: 2.144506924630527
    lift_coefficient: 1.3457419595740487
    aero_power_W: 1.2368611944088463
    damping_power_W: 0.0
    input_power_W: 1.2368612080295092
    rotation_amplitude_deg: 64.99999993267068
    alpha_midstroke_deg: 25.000000067329324
    flip_phase_deg: 0.02416474283873669
    flip_duration: .nan
    floquet_multipliers:
    - [0.11137819200580672, 0.15779068220625164]
    - [0.11137819200580672, -0.15779068220625164]
    stable: true
    periodicity_residual: 2.7220693278044797e-07
  verification: {status: verified, energy_balance_error: 1.1012280708153284e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11137512754433587, 0.157817624608634]
  - [0.11137512754433587, -0.157817624608634]
  arclength: 4.658000000000002
  newton_iterations: 2
- parameter: 16.679934322181822
  piece: 0
  frequency_hz: 16.6799343222
  initial_state: [0.44092128644775447, -1.1344640123053749, 150.039990740291, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19774587277247
    mean_lift_N: 0.19417574557085532
    mean_lift_gf: 19.80041559256783
    mean_drag_N: 0.0905456370174005
    lift_to_drag: 2.1445069245417074
    lift_coefficient: 1.3455978140558549
    aero_power_W: 1.2778398871747954
    damping_power_W: 0.0
    input_power_W: 1.2778399014135353
    rotation_amplitude_deg: 64.9999999341246
    alpha_midstroke_deg: 25.00000006587539
    flip_phase_deg: -0.035941058886803136
    flip_duration: .nan
    floquet_multipliers:
    - [0.1216599654247219, 0.15020678585257982]
    - [0.1216599654247219, -0.15020678585257982]
    stable: true
    periodicity_residual: 4.5014914172326333e-07
  verification: {status: verified, energy_balance_error: 1.1142819964469836e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12165795635237783, 0.15022337416188222]
  - [0.12165795635237783, -0.15022337416188222]
  arclength: 4.858000000000002
  newton_iterations: 2
- parameter: 16.86917855545891
  piece: 0
  frequency_hz: 16.8691785555
  initial_state: [0.3959465906580121, -1.134464012363125, 153.03305901465023, 0.0]
  metrics:
    stroke_amplitude_deg: 99.09902528217668
    mean_lift_N: 0.1981908872241859
    mean_lift_gf: 20.20984609669825
    mean_drag_N: 0.09241792831892565
    lift_to_drag: 2.144506924460021
    lift_coefficient: 1.3454563631770484
    aero_power_W: 1.3175605019864016
    damping_power_W: 0.0
    input_power_W: 1.3175605166035245
    rotation_amplitude_deg: 64.99999993545741
    alpha_midstroke_deg: 25.000000064542586
    flip_phase_deg: 0.026380895905598865
    flip_duration: .nan
    floquet_multipliers:
    - [0.1322339361126459, 0.14142083174925113]
    - [0.1322339361126459, -0.14142083174925113]
    stable: true
    periodicity_residual: 1.0679903686162762e-07
  verification: {status: verified, energy_balance_error: 1.1094080811658925e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13223287364881767, 0.1414606898784987]
  - [0.13223287364881767, -0.1414606898784987]
  arclength: 5.0580000000000025
  newton_iterations: 2
- parameter: 17.057930155570148
  piece: 0
  frequency_hz: 17.0579301556
  initial_state: [0.3494231927329139, -1.1344640124169305, 155.98917704148485, 0.0]
  metrics:
    stroke_amplitude_deg: 98.94765387158476
    mean_lift_N: 0.20201108647173002
    mean_lift_gf: 20.599398007650933
    mean_drag_N: 0.09419931648373371
    lift_to_drag: 2.144506924385308
    lift_coefficient: 1.3453153871322443
    aero_power_W: 1.3557095475800234
    damping_power_W: 0.0
    input_power_W: 1.3557095627760842
    rotation_amplitude_deg: 64.99999993667141
    alpha_midstroke_deg: 25.00000006332858
    flip_phase_deg: 0.03635845586984252
    flip_duration: .nan
    floquet_multipliers:
    - [0.14314059395252385, 0.13109139195533176]
    - [0.14314059395252385, -0.13109139195533176]
    stable: true
    periodicity_residual: 4.5831786298585086e-07
  verification: {status: verified, energy_balance_error: 1.120893535852745e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14313974377651198, 0.13111164938134273]
  - [0.14313974377651198, -0.13111164938134273]
  arclength: 5.258000000000003
  newton_iterations: 2
- parameter: 17.246133729936098
  piece: 0
  frequency_hz: 17.2461337299
  initial_state: [0.3012870209368773, -1.13446401246696, 158.89734833936825, 0.0]
  metrics:
    stroke_amplitude_deg: 98.74028392753053
    mean_lift_N: 0.2056074743660604
    mean_lift_gf: 20.966127512051557
    mean_drag_N: 0.09587633970055526
    lift_to_drag: 2.1445069243175294
    lift_coefficient: 1.3451763627282334
    aero_power_W: 1.3919331686930214
    damping_power_W: 0.0
    input_power_W: 1.3919331842106044
    rotation_amplitude_deg: 64.9999999377675
    alpha_midstroke_deg: 25.0000000622325
    flip_phase_deg: -0.001708714883134084
    flip_duration: .nan
    floquet_multipliers:
    - [0.1544266601435233, 0.1186857888248186]
    - [0.1544266601435233, -0.1186857888248186]
    stable: true
    periodicity_residual: 2.563499007993104e-07
  verification: {status: verified, energy_balance_error: 1.1148224047218672e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15442774387586883, 0.11872149830892283]
  - [0.15442774387586883, -0.11872149830892283]
  arclength: 5.458000000000003
  newton_iterations: 2
- parameter: 17.433722388109654
  piece: 0
  frequency_hz: 17.4337223881
  initial_state: [0.2514645127121908, -1.1344640125133378, 161.74380729344983, 0.0]
  metrics:
    stroke_amplitude_deg: 98.47329641158662
    mean_lift_N: 0.20894807196822032
    mean_lift_gf: 21.306773665647324
    mean_drag_N: 0.09743408594525652
    lift_to_drag: 2.144506924256652
    lift_coefficient: 1.3450354618114015
    aero_power_W: 1.4258398201423863
    damping_power_W: 0.0
    input_power_W: 1.42583983621111
    rotation_amplitude_deg: 64.99999993874559
    alpha_midstroke_deg: 25.000000061254415
    flip_phase_deg: 0.005421215483226216
    flip_duration: .nan
    floquet_multipliers:
    - [0.1661458303162136, 0.1032790088541218]
    - [0.1661458303162136, -0.1032790088541218]
    stable: true
    periodicity_residual: 5.912743317577554e-07
  verification: {status: verified, energy_balance_error: 1.1269655452803526e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16614466532946365, 0.10328276077887881]
  - [0.16614466532946365, -0.10328276077887881]
  arclength: 5.658000000000003
  newton_iterations: 2
- parameter: 17.620615680512127
  piece: 0
  frequency_hz: 17.6206156805
  initial_state: [0.19987185428712873, -1.1344640125561334, 164.5108259773731, 0.0]
  metrics:
    stroke_amplitude_deg: 98.14209001125505
    mean_lift_N: 0.21199621317724462
    mean_lift_gf: 21.617597566676146
    mean_drag_N: 0.09885545753416237
    lift_to_drag: 2.1445069242027754
    lift_coefficient: 1.344893553110153
    aero_power_W: 1.4569851144175923
    damping_power_W: 0.0
    input_power_W: 1.4569851307076374
    rotation_amplitude_deg: 64.99999993960387
    alpha_midstroke_deg: 25.000000060396136
    flip_phase_deg: -0.026662724337849157
    flip_duration: .nan
    floquet_multipliers:
    - [0.17836118311534713, 0.08294943130199016]
    - [0.17836118311534713, -0.08294943130199016]
    stable: true
    periodicity_residual: 5.902955052545241e-07
  verification: {status: verified, energy_balance_error: 1.1180652943737295e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17836071538619852, 0.08296091227402218]
  - [0.17836071538619852, -0.08296091227402218]
  arclength: 5.858000000000003
  newton_iterations: 2
- parameter: 17.806715043901338
  piece: 0
  frequency_hz: 17.8067150439
  initial_state: [0.14641333473247814, -1.1344640125953604, 167.17597338106472, 0.0]
  metrics:
    stroke_amplitude_deg: 97.74126123764273
    mean_lift_N: 0.21471022039142632
    mean_lift_gf: 21.89434928252016
    mean_drag_N: 0.10012101988242321
    lift_to_drag: 2.144506924156092
    lift_coefficient: 1.3447507450561609
    aero_power_W: 1.4848681132938502
    damping_power_W: 0.0
    input_power_W: 1.4848681300904794
    rotation_amplitude_deg: 64.99999994033874
    alpha_midstroke_deg: 25.00000005966126
    flip_phase_deg: -0.0017851028625831844
    flip_duration: .nan
    floquet_multipliers:
    - [0.19114701704057926, 0.05170597243227642]
    - [0.19114701704057926, -0.05170597243227642]
    stable: true
    periodicity_residual: 2.498888196208088e-07
  verification: {status: verified, energy_balance_error: 1.1311865921453742e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1911425723230055, 0.051657443305944066]
  - [0.1911425723230055, -0.051657443305944066]
  arclength: 6.058000000000003
  newton_iterations: 2
- parameter: 17.9918972156537
  piece: 0
  frequency_hz: 17.9918972157
  initial_state: [0.0909774665999302, -1.1344640126309653, 169.71061524315616, 0.0]
  metrics:
    stroke_amplitude_deg: 97.26429875848275
    mean_lift_N: 0.21704165510706058
    mean_lift_gf: 22.132089460423344
    mean_drag_N: 0.10120818574481187
    lift_to_drag: 2.1445069241169215
    lift_coefficient: 1.3446053066189547
    aero_power_W: 1.5089159716831848
    damping_power_W: 0.0
    input_power_W: 1.5089159886090728
    rotation_amplitude_deg: 64.99999994094453
    alpha_midstroke_deg: 25.000000059055466
    flip_phase_deg: -0.0023867431867212316
    flip_duration: .nan
    floquet_multipliers:
    - [0.24956908769741554, 0.0]
    - [0.1596165821921125, 0.0]
    stable: true
    periodicity_residual: 3.2292366835430536e-07
  verification: {status: verified, energy_balance_error: 1.121725010024622e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24959472974749627, 0.0]
  - [0.15958380778654013, 0.0]
  arclength: 6.258000000000004
  newton_iterations: 2
- parameter: 18.17600789073719
  piece: 0
  frequency_hz: 18.1760078907
  initial_state: [0.033437749984189996, -1.1344640126628078, 172.07786691753066, 0.0]
  metrics:
    stroke_amplitude_deg: 96.70318108749149
    mean_lift_N: 0.21893361232211753
    mean_lift_gf: 22.325015405068758
    mean_drag_N: 0.10209041988309454
    lift_to_drag: 2.1445069240857477
    lift_coefficient: 1.3444556718505574
    aero_power_W: 1.5284659073579105
    damping_power_W: 0.0
    input_power_W: 1.528465924628472
    rotation_amplitude_deg: 64.99999994141247
    alpha_midstroke_deg: 25.00000005858753
    flip_phase_deg: -0.01941881657475678
    flip_duration: .nan
    floquet_multipliers:
    - [0.3042110031745469, 0.0]
    - [0.13340396598531754, 0.0]
    stable: true
    periodicity_residual: 9.94163434508085e-07
  verification: {status: verified, energy_balance_error: 1.1299278019310654e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3042307124131627, 0.0]
  - [0.1333805079445263, 0.0]
  arclength: 6.458000000000004
  newton_iterations: 2
- parameter: 18.35884523644352
  piece: 0
  frequency_hz: 18.3588452364
  initial_state: [-0.026357688913649497, -1.1344640126906422, 174.230368936146, 0.0]
  metrics:
    stroke_amplitude_deg: 96.04787804181846
    mean_lift_N: 0.22031848893578695
    mean_lift_gf: 22.466233518662026
    mean_drag_N: 0.1027361984536484
    lift_to_drag: 2.1445069240632675
    lift_coefficient: 1.3443032381581927
    aero_power_W: 1.542747718343707
    damping_power_W: 0.0
    input_power_W: 1.5427477357643042
    rotation_amplitude_deg: 64.99999994173024
    alpha_midstroke_deg: 25.000000058269755
    flip_phase_deg: -0.03884123803530251
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.34902150650177066, 0.0]
    - [0.11882887865976773, 0.0]
    stable: true
    periodicity_residual: 1.1737028787526446e-07
  verification: {status: verified, energy_balance_error: 1.1291928539685594e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.34901696430977713, 0.0]
  - [0.11884007660546893, 0.0]
  arclength: 6.658000000000004
  newton_iterations: 2
- parameter: 18.540146584706992
  piece: 0
  frequency_hz: 18.5401465847
  initial_state: [-0.08858176373754033, -1.1344640127140646, 176.1056549792694, 0.0]
  metrics:
    stroke_amplitude_deg: 95.28563112238514
    mean_lift_N: 0.22111361936410234
    mean_lift_gf: 22.547314257580553
    mean_drag_N: 0.10310697386160393
    lift_to_drag: 2.1445069240504884
    lift_coefficient: 1.3441474360093202
    aero_power_W: 1.5508401799012232
    damping_power_W: 0.0
    input_power_W: 1.55084019729629
    rotation_amplitude_deg: 64.9999999418799
    alpha_midstroke_deg: 25.000000058120094
    flip_phase_deg: 0.03442903072182198
    flip_duration: .nan
    floquet_multipliers:
    - [0.39161982897011605, 0.0]
    - [0.10861239619689346, 0.0]
    stable: true
    periodicity_residual: 6.400737313934578e-07
  verification: {status: verified, energy_balance_error: 1.1216543619844831e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.39161611462581025, 0.0]
  - [0.10861987315112075, 0.0]
  arclength: 6.858000000000004
  newton_iterations: 2
- parameter: 18.719554949252824
  piece: 0
  frequency_hz: 18.7195549493
  initial_state: [-0.1534403469146856, -1.134464012732452, 177.6209977257341, 0.0]
  metrics:
    stroke_amplitude_deg: 94.40004771371505
    mean_lift_N: 0.22121657296420255
    mean_lift_gf: 22.557812603101215
    mean_drag_N: 0.10315498191376524
    lift_to_drag: 2.1445069240488412
    lift_coefficient: 1.3439860623321207
    aero_power_W: 1.5516315992461256
    damping_power_W: 0.0
    input_power_W: 1.5516316167957467
    rotation_amplitude_deg: 64.99999994183618
    alpha_midstroke_deg: 25.000000058163817
    flip_phase_deg: -0.038533025951327134
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.4343567739881547, 0.0]
    - [0.10084206481277587, 0.0]
    stable: true
    periodicity_residual: 6.886031252359297e-07
  verification: {status: verified, energy_balance_error: 1.1310430194717712e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4343559149175926, 0.0]
  - [0.10082434295496655, 0.0]
  arclength: 7.058000000000004
  newton_iterations: 2
- parameter: 18.896566611116018
  piece: 0
  frequency_hz: 18.8965666111
  initial_state: [-0.22118485648297434, -1.1344640127448444, 178.66464800934156, 0.0]
  metrics:
    stroke_amplitude_deg: 93.36922720623224
    mean_lift_N: 0.2204967135980006
    mean_lift_gf: 22.484407376423203
    mean_drag_N: 0.10281930597851237
    lift_to_drag: 2.1445069240603605
    lift_coefficient: 1.343820797274112
    aero_power_W: 1.5437466499796124
    damping_power_W: 0.0
    input_power_W: 1.5437466674040805
    rotation_amplitude_deg: 64.99999994156241
    alpha_midstroke_deg: 25.0000000584376
    flip_phase_deg: 0.02137463835390079
    flip_duration: .nan
    floquet_multipliers:
    - [0.47863728852586807, 0.0]
    - [0.09469259651313298, 0.0]
    stable: true
    periodicity_residual: 3.53678514804587e-07
  verification: {status: verified, energy_balance_error: 1.128712920230002e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.47864444650428545, 0.0]
  - [0.09470626979958531, 0.0]
  arclength: 7.2580000000000044
  newton_iterations: 2
- parameter: 19.070452055128076
  piece: 0
  frequency_hz: 19.0704520551
  initial_state: [-0.29211004606662533, -1.1344640127497287, 179.08105281871352, 0.0]
  metrics:
    stroke_amplitude_deg: 92.16321873022703
    mean_lift_N: 0.21878178323075334
    mean_lift_gf: 22.30953314646218
    mean_drag_N: 0.10201962081506069
    lift_to_drag: 2.1445069240882297
    lift_coefficient: 1.343651018621749
    aero_power_W: 1.525426829222341
    damping_power_W: 0.0
    input_power_W: 1.5254268463013128
    rotation_amplitude_deg: 64.99999994100426
    alpha_midstroke_deg: 25.00000005899575
    flip_phase_deg: -0.012924081377935633
    flip_duration: .nan
    floquet_multipliers:
    - [0.5256856680596238, 0.0]
    - [0.08973291324694566, 0.0]
    stable: true
    periodicity_residual: 2.537676319594974e-07
  verification: {status: verified, energy_balance_error: 1.1196191960160995e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5256764634654034, 0.0]
  - [0.08972619480537503, 0.0]
  arclength: 7.458000000000005
  newton_iterations: 2
- parameter: 19.240088038521705
  piece: 0
  frequency_hz: 19.2400880385
  initial_state: [-0.3665758836711875, -1.134464012744643, 178.6475199108012, 0.0]
  metrics:
    stroke_amplitude_deg: 90.7394471100956
    mean_lift_N: 0.21583609834144082
    mean_lift_gf: 22.009156882466574
    mean_drag_N: 0.10064602539266283
    lift_to_drag: 2.1445069241370702
    lift_coefficient: 1.343477153766695
    aero_power_W: 1.494350213077998
    damping_power_W: 0.0
    input_power_W: 1.4943502297585052
    rotation_amplitude_deg: 64.99999994007831
    alpha_midstroke_deg: 25.000000059921685
    flip_phase_deg: -0.010469334338784922
    flip_duration: .nan
    floquet_multipliers:
    - [0.5768668372149859, 0.0]
    - [0.08572185995024062, 0.0]
    stable: true
    periodicity_residual: 6.000938525255307e-07
  verification: {status: verified, energy_balance_error: 1.1162381391954592e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5768737471557224, 0.0]
  - [0.08572817478446249, 0.0]
  arclength: 7.658000000000005
  newton_iterations: 2
- parameter: 19.40363901190421
  piece: 0
  frequency_hz: 19.4036390119
  initial_state: [-0.44500027394955793, -1.1344640127253516, 177.03121640760563, 0.0]
  metrics:
    stroke_amplitude_deg: 89.03448843266113
    mean_lift_N: 0.21132156215618
    mean_lift_gf: 21.548802308247975
    mean_drag_N: 0.09854086259646619
    lift_to_drag: 2.144506924214385
    lift_coefficient: 1.3433014251540798
    aero_power_W: 1.447310393473993
    damping_power_W: 0.0
    input_power_W: 1.4473104096229175
    rotation_amplitude_deg: 64.99999993864965
    alpha_midstroke_deg: 25.000000061350352
    flip_phase_deg: 0.003951179536357153
    flip_duration: .nan
    floquet_multipliers:
    - [0.6339738710539671, 0.0]
    - [0.08253379559730417, 0.0]
    stable: true
    periodicity_residual: 3.928631645569113e-07
  verification: {status: verified, energy_balance_error: 1.1157885905160144e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6340235026877248, 0.0]
  - [0.08255398841459677, 0.0]
  arclength: 7.858000000000005
  newton_iterations: 2
- parameter: 19.557836341322382
  piece: 0
  frequency_hz: 19.5578363413
  initial_state: [-0.5278220170193058, -1.1344640126839896, 173.7085572020844, 0.0]
  metrics:
    stroke_amplitude_deg: 86.94858617709012
    mean_lift_N: 0.2047253980885028
    mean_lift_gf: 20.876180763920686
    mean_drag_N: 0.09546502077727825
    lift_to_drag: 2.144506924333376
    lift_coefficient: 1.343128705409433
    aero_power_W: 1.3796518729591738
    damping_power_W: 0.0
    input_power_W: 1.3796518882864794
    rotation_amplitude_deg: 64.99999993648525
    alpha_midstroke_deg: 25.000000063514744
    flip_phase_deg: 0.03860370258551668
    flip_duration: .nan
    floquet_multipliers:
    - [0.08013935727971816, 0.0]
    - [0.6996426741592834, 0.0]
    stable: true
    periodicity_residual: 2.2883141048570944e-07
  verification: {status: verified, energy_balance_error: 1.1109545659334784e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6997020906118965, 0.0]
  - [0.08015838687106946, 0.0]
  arclength: 8.058000000000005
  newton_iterations: 2
- parameter: 19.6962254025917
  piece: 0
  frequency_hz: 19.6962254026
  initial_state: [-0.6152341269677516, -1.1344640126043728, 167.80679288349918, 0.0]
  metrics:
    stroke_amplitude_deg: 84.31544659074298
    mean_lift_N: 0.19522505887769054
    mean_lift_gf: 19.907415771715165
    mean_drag_N: 0.09103493984818115
    lift_to_drag: 2.1445069245200483
    lift_coefficient: 1.3429747056121695
    aero_power_W: 1.284297948705167
    damping_power_W: 0.0
    input_power_W: 1.2842979627922162
    rotation_amplitude_deg: 64.99999993314722
    alpha_midstroke_deg: 25.000000066852774
    flip_phase_deg: -0.01349488230545919
    flip_duration: .nan
    floquet_multipliers:
    - [0.0786311100279466, 0.0]
    - [0.7780743280189956, 0.0]
    stable: true
    periodicity_residual: 6.013708292354481e-07
  verification: {status: verified, energy_balance_error: 1.0968676828083599e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.7780502166553241, 0.0]
  - [0.07862902731251559, 0.0]
  arclength: 8.258000000000004
  newton_iterations: 2
- parameter: 19.804473399794965
  piece: 0
  frequency_hz: 19.8044733998
  initial_state: [-0.705920576253469, -1.1344640124490273, 157.83631957675053, 0.0]
  metrics:
    stroke_amplitude_deg: 80.85459100177576
    mean_lift_N: 0.1814922968517037
    mean_lift_gf: 18.507063763028526
    mean_drag_N: 0.08463124774784364
    lift_to_drag: 2.1445069248234976
    lift_coefficient: 1.3428725634622543
    aero_power_W: 1.1507641772990247
    damping_power_W: 0.0
    input_power_W: 1.150764190037189
    rotation_amplitude_deg: 64.99999992774475
    alpha_midstroke_deg: 25.000000072255254
    flip_phase_deg: -0.004934057002046837
    flip_duration: .nan
    floquet_multipliers:
    - [0.07832647298943884, 0.0]
    - [0.8760154391736259, 0.0]
    stable: true
    periodicity_residual: 5.913773884712268e-07
  verification: {status: verified, energy_balance_error: 1.1069308909176893e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.87603499497519, 0.0]
  - [0.0783305880748173, 0.0]
  arclength: 8.458000000000004
  newton_iterations: 3
- parameter: 19.85060944272471
  piece: 0
  frequency_hz: 19.8506094427
  initial_state: [-0.7915056487360269, -1.1344640121293619, 141.89772947039037, 0.0]
  metrics:
    stroke_amplitude_deg: 76.23849312375124
    mean_lift_N: 0.16211828812614473
    mean_lift_gf: 16.531464682245694
    mean_drag_N: 0.07559699910995339
    lift_to_drag: 2.1445069253390456
    lift_coefficient: 1.3429142531802871
    aero_power_W: 0.9711564908544084
    damping_power_W: 0.0
    input_power_W: 0.9711565014254594
    rotation_amplitude_deg: 64.99999991861452
    alpha_midstroke_deg: 25.00000008138548
    flip_phase_deg: -0.03178308330314173
    flip_duration: .nan
    floquet_multipliers:
    - [0.07994746119709717, 0.0]
    - [1.0001064182187052, 0.0]
    stable: false
    periodicity_residual: 5.215472790090655e-07
  verification: {status: verified, energy_balance_error: 1.0885012888250833e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0000844780861478, 0.0]
  - [0.07994484048595951, 0.0]
  arclength: 8.658000000000003
  newton_iterations: 3
- parameter: 19.801226249425383
  piece: 0
  frequency_hz: 19.8012262494
  initial_state: [-0.8489872360850156, -1.13446401152822, 121.64841726527789, 0.0]
  metrics:
    stroke_amplitude_deg: 70.92822946826462
    mean_lift_N: 0.1396557600907974
    mean_lift_gf: 14.2409242800342
    mean_drag_N: 0.06512255026554961
    lift_to_drag: 2.1445069261158296
    lift_coefficient: 1.3432257658987108
    aero_power_W: 0.7763149821480347
    damping_power_W: 0.0
    input_power_W: 0.776314990578934
    rotation_amplitude_deg: 64.99999990490821
    alpha_midstroke_deg: 25.0000000950918
    flip_phase_deg: -0.005410127791333544
    flip_duration: .nan
    floquet_multipliers:
    - [0.08402312360038322, 0.0]
    - [1.1346775779998766, 0.0]
    stable: false
    periodicity_residual: 1.0201019451761563e-06
  verification: {status: verified, energy_balance_error: 1.0860152662684185e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.1346640068384344, 0.0]
  - [0.08402080451108884, 0.0]
  arclength: 8.858000000000002
  newton_iterations: 2
- parameter: 19.684204349269198
  piece: 0
  frequency_hz: 19.6842043493
  initial_state: [-0.8703106429355327, -1.1344640106047654, 102.55014336653181, 0.0]
  metrics:
    stroke_amplitude_deg: 66.00158533572947
    mean_lift_N: 0.119553245872835
    mean_lift_gf: 12.191038313066644
    mean_drag_N: 0.055748593937544014
    lift_to_drag: 2.1445069270585067
    lift_coefficient: 1.343784039044233
    aero_power_W: 0.6148941049224678
    damping_power_W: 0.0
    input_power_W: 0.6148941115072116
    rotation_amplitude_deg: 64.9999998883227
    alpha_midstroke_deg: 25.0000001116773
    flip_phase_deg: 0.01569864974997995
    flip_duration: .nan
    floquet_multipliers:
    - [0.0897821739709721, 0.0]
    - [1.250202231174135, 0.0]
    stable: false
    periodicity_residual: 1.8263154802648356e-07
  verification: {status: verified, energy_balance_error: 1.0708744380624667e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2501688847013477, 0.0]
  - [0.08977898314514943, 0.0]
  arclength: 9.058000000000002
  newton_iterations: 3
- parameter: 19.536631918782458
  piece: 0
  frequency_hz: 19.5366319188
  initial_state: [-0.8678643604464292, -1.1344640092550882, 85.97069668629982, 0.0]
  metrics:
    stroke_amplitude_deg: 61.55245837258082
    mean_lift_N: 0.102482123064753
    mean_lift_gf: 10.450268242952793
    mean_drag_N: 0.047788198638831
    lift_to_drag: 2.1445069281494042
    lift_coefficient: 1.3445299796969148
    aero_power_W: 0.4881149330828441
    damping_power_W: 0.0
    input_power_W: 0.488114938294127
    rotation_amplitude_deg: 64.9999998691833
    alpha_midstroke_deg: 25.000000130816694
    flip_phase_deg: -0.026182186199699184
    flip_duration: .nan
    floquet_multipliers:
    - [0.09680746697089582, 0.0]
    - [1.3436597198215094, 0.0]
    stable: false
    periodicity_residual: 5.986359484242972e-08
  verification: {status: verified, energy_balance_error: 1.0676343820610602e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.3436779818117202, 0.0]
  - [0.0968091844300869, 0.0]
  arclength: 9.258000000000001
  newton_iterations: 3
- parameter: 19.374734280737346
  piece: 0
  frequency_hz: 19.3747342807
  initial_state: [-0.8502103769328236, -1.1344640072450378, 71.57709133646021, 0.0]
  metrics:
    stroke_amplitude_deg: 57.400507073514795
    mean_lift_N: 0.08771189926530332
    mean_lift_gf: 8.944124575191662
    mean_drag_N: 0.04090073016848442
    lift_to_drag: 2.1445069294359125
    lift_coefficient: 1.3454517204554024
    aero_power_W: 0.3866347370380706
    damping_power_W: 0.0
    input_power_W: 0.38663474107677265
    rotation_amplitude_deg: 64.99999984668398
    alpha_midstroke_deg: 25.000000153316027
    flip_phase_deg: -0.0049109868496317296
    flip_duration: .nan
    floquet_multipliers:
    - [0.10530497767532654, 0.0]
    - [1.4174229843355277, 0.0]
    stable: false
    periodicity_residual: 6.387897522648504e-08
  verification: {status: verified, energy_balance_error: 1.0445781535871221e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.4174386715707785, 0.0]
  - [0.1053056519123654, 0.0]
  arclength: 9.458
  newton_iterations: 2
- parameter: 19.205644643538008
  piece: 0
  frequency_hz: 19.2056446435
  initial_state: [-0.8214352620688598, -1.134464004130886, 58.92864517291068, 0.0]
  metrics:
    stroke_amplitude_deg: 53.38646443830177
    mean_lift_N: 0.07461645502156694
    mean_lift_gf: 7.608760894043016
    mean_drag_N: 0.034794224230692165
    lift_to_drag: 2.1445069310022835
    lift_coefficient: 1.3465642641447149
    aero_power_W: 0.3035283323702488
    damping_power_W: 0.0
    input_power_W: 0.30352833556210224
    rotation_amplitude_deg: 64.999999819391
    alpha_midstroke_deg: 25.000000180609003
    flip_phase_deg: 0.017719812886559605
    flip_duration: .nan
    floquet_multipliers:
    - [0.11589110917357281, 0.0]
    - [1.4711762210888635, 0.0]
    stable: false
    periodicity_residual: 3.3098031548096798e-09
  verification: {status: verified, energy_balance_error: 1.0515833529359012e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.4711705944206335, 0.0]
  - [0.11589017964693249, 0.0]
  arclength: 9.658
  newton_iterations: 2
- parameter: 19.033285572651522
  piece: 0
  frequency_hz: 19.0332855727
  initial_state: [-0.7830632186831439, -1.134463999012212, 47.647435370820865, 0.0]
  metrics:
    stroke_amplitude_deg: 49.36352485644131
    mean_lift_N: 0.06271768273947359
    mean_lift_gf: 6.395423792984719
    mean_drag_N: 0.029245735592905695
    lift_to_drag: 2.1445069329932456
    lift_coefficient: 1.3479156655872364
    aero_power_W: 0.23407099114707927
    damping_power_W: 0.0
    input_power_W: 0.23407099359252864
    rotation_amplitude_deg: 64.99999978487195
    alpha_midstroke_deg: 25.000000215128047
    flip_phase_deg: 0.009694152227311839
    flip_duration: .nan
    floquet_multipliers:
    - [0.12980914237268792, 0.0]
    - [1.5007333643394432, 0.0]
    stable: false
    periodicity_residual: 3.382156760948173e-07
  verification: {status: verified, energy_balance_error: 1.0447468664303785e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.5007036197938086, 0.0]
  - [0.12980642130749387, 0.0]
  arclength: 9.857999999999999
  newton_iterations: 2
- parameter: 18.860841136889793
  piece: 0
  frequency_hz: 18.8608411369
  initial_state: [-0.7345058391876284, -1.134463989771967, 37.377582352149126, 0.0]
  metrics:
    stroke_amplitude_deg: 45.14687423954164
    mean_lift_N: 0.05157877404781014
    mean_lift_gf: 5.25957121420772
    mean_drag_N: 0.024051577166496776
    lift_to_drag: 2.1445069356889426
    lift_coefficient: 1.3496031962168376
    aero_power_W: 0.1747396853629194
    damping_power_W: 0.0
    input_power_W: 0.17473968718423494
    rotation_amplitude_deg: 64.999999738398
    alpha_midstroke_deg: 25.000000261601993
    flip_phase_deg: 0.01765297838316248
    flip_duration: .nan
    floquet_multipliers:
    - [0.14984714002682997, 0.0]
    - [1.495005110241706, 0.0]
    stable: false
    periodicity_residual: 2.9722300623068194e-08
  verification: {status: verified, energy_balance_error: 1.0423021651096161e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.4951044001605611, 0.0]
  - [0.1498558426441594, 0.0]
  arclength: 10.057999999999998
  newton_iterations: 2
- parameter: 18.693389125629007
  piece: 0
  frequency_hz: 18.6933891256
  initial_state: [-0.6714382059138709, -1.1344639698780705, 27.64486779671178, 0.0]
  metrics:
    stroke_amplitude_deg: 40.37642280197506
    mean_lift_N: 0.04059333402843547
    mean_lift_gf: 4.139368084762428
    mean_drag_N: 0.018928982357257068
    lift_to_drag: 2.1445069397971435
    lift_coefficient: 1.3518718405229306
    aero_power_W: 0.12217022936081283
    damping_power_W: 0.0
    input_power_W: 0.1221702306347881
    rotation_amplitude_deg: 64.99999966812585
    alpha_midstroke_deg: 25.000000331874148
    flip_phase_deg: -0.02200242940728694
    flip_duration: .nan
    floquet_multipliers:
    - [0.18439521568598405, 0.0]
    - [1.4229616352974974, 0.0]
    stable: false
    periodicity_residual: 5.169611397605342e-07
  verification: {status: verified, energy_balance_error: 1.0427869914612108e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.4229605888000796, 0.0]
  - [0.18439463478384366, 0.0]
  arclength: 10.257999999999997
  newton_iterations: 3
- parameter: 18.556394034000554
  piece: 0
  frequency_hz: 18.556394034
  initial_state: [-0.5691455130339343, -1.134463895640559, 16.8542541175305, 0.0]
  metrics:
    stroke_amplitude_deg: 33.483455162534845
    mean_lift_N: 0.027590216702475582
    mean_lift_gf: 2.8134191291088784
    mean_drag_N: 0.012865529168389353
    lift_to_drag: 2.1445069488680524
    lift_coefficient: 1.355876013498307
    aero_power_W: 0.06863093661663322
    damping_power_W: 0.0
    input_power_W: 0.06863093733254608
    rotation_amplitude_deg: 64.99999951447487
    alpha_midstroke_deg: 25.000000485525142
    flip_phase_deg: 0.004251567201117315
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.2975787334539476, 0.0]
    - [1.1079941456674178, 0.0]
    stable: false
    periodicity_residual: 7.223846225130895e-08
  verification: {status: verified, energy_balance_error: 1.043134313182602e-08, intervals: 100}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.108065358606966, 0.0]
  - [0.2975936992439103, 0.0]
  arclength: 10.457999999999997
  newton_iterations: 4
- parameter: 18.617736743593905
  piece: 0
  frequency_hz: 18.6177367436
  initial_state: [-0.4763604916247814, -1.1344637033467262, 10.397798066801215, 0.0]
  metrics:
    stroke_amplitude_deg: 27.697843646734636
    mean_lift_N: 0.01906132404440434
    mean_lift_gf: 1.9437141168905119
    mean_drag_N: 0.008888441206233503
    lift_to_drag: 2.144506961584732
    lift_coefficient: 1.3599406228498943
    aero_power_W: 0.03951581519847754
    damping_power_W: 0.0
    input_power_W: 0.03951581561892449
    rotation_amplitude_deg: 64.99999930280899
    alpha_midstroke_deg: 25.00000069719102
    flip_phase_deg: 0.021398724661654746
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.5199010718795652, 0.35929842233625053]
    - [0.5199010718795652, -0.35929842233625053]
    stable: true
    periodicity_residual: 1.9651545028443584e-07
  verification: {status: verified, energy_balance_error: 1.0639966340192883e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5198918604537563, 0.359294077356521]
  - [0.5198918604537563, -0.359294077356521]
  arclength: 10.557999999999996
  newton_iterations: 4
- parameter: 18.736439054166638
  piece: 0
  frequency_hz: 18.7364390542
  initial_state: [-0.4317367025087119, -1.1344635000426295, 8.082754528516288, 0.0]
  metrics:
    stroke_amplitude_deg: 25.00584229813879
    mean_lift_N: 0.01575940843376876
    mean_lift_gf: 1.6070124286855103
    mean_drag_N: 0.007348732670412664
    lift_to_drag: 2.1445069701907933
    lift_coefficient: 1.3620573590896177
    aero_power_W: 0.029748129890478654
    damping_power_W: 0.0
    input_power_W: 0.029748130208626728
    rotation_amplitude_deg: 64.99999916066683
    alpha_midstroke_deg: 25.000000839333175
    flip_phase_deg: 0.03007578059754538
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.39447491256651956, 0.5301387749718856]
    - [0.39447491256651956, -0.5301387749718856]
    stable: true
    periodicity_residual: 9.65787554167855e-08
  verification: {status: verified, energy_balance_error: 1.0694725067648853e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.39446608537732025, 0.5301405411399199]
  - [0.39446608537732025, -0.5301405411399199]
  arclength: 10.687999999999997
  newton_iterations: 4
- parameter: 18.8991538989766
  piece: 0
  frequency_hz: 18.899153899
  initial_state: [-0.39389860230574497, -1.134463204739165, 6.4409092439146685, 0.0]
  metrics:
    stroke_amplitude_deg: 22.754512290578255
    mean_lift_N: 0.013295403499227042
    mean_lift_gf: 1.3557538506245295
    mean_drag_N: 0.006199748299705593
    lift_to_drag: 2.144506979397599
    lift_coefficient: 1.3639369887969552
    aero_power_W: 0.023080495118799872
    damping_power_W: 0.0
    input_power_W: 0.023080495372384362
    rotation_amplitude_deg: 64.99999900943322
    alpha_midstroke_deg: 25.000000990566768
    flip_phase_deg: 0.029372148081303933
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.26682534839271677, 0.6318881818888069]
    - [0.26682534839271677, -0.6318881818888069]
    stable: true
    periodicity_residual: 2.0709149333883746e-08
  verification: {status: verified, energy_balance_error: 1.0986960466856201e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2668272597465516, 0.6318932502209231]
  - [0.2668272597465516, -0.6318932502209231]
  arclength: 10.856999999999998
  newton_iterations: 3
- parameter: 19.095318537229886
  piece: 0
  frequency_hz: 19.0953185372
  initial_state: [-0.3615794483053846, -1.1344627924355035, 5.242213094060414, 0.0]
  metrics:
    stroke_amplitude_deg: 20.84929201679907
    mean_lift_N: 0.011409037019949287
    mean_lift_gf: 1.1633980023707675
    mean_drag_N: 0.0053201211643301325
    lift_to_drag: 2.1445069891346775
    lift_coefficient: 1.3656050727269922
    aero_power_W: 0.018367480590914368
    damping_power_W: 0.0
    input_power_W: 0.018367480673603748
    rotation_amplitude_deg: 64.99999885022855
    alpha_midstroke_deg: 25.000001149771457
    flip_phase_deg: 0.017016111998468506
    flip_duration: .nan
    floquet_multipliers:
    - [0.14176710052939717, 0.6935705255860435]
    - [0.14176710052939717, -0.6935705255860435]
    stable: true
    periodicity_residual: 3.4527510162889133e-08
  verification: {status: verified, energy_balance_error: 4.501944557257303e-09, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14171350932677912, 0.6935840529759603]
  - [0.14171350932677912, -0.6935840529759603]
  arclength: 11.056999999999997
  newton_iterations: 2
- parameter: 19.293013434454785
  piece: 0
  frequency_hz: 19.2930134345
  initial_state: [-0.33644964011249673, -1.1344623006831487, 4.426326989421015, 0.0]
  metrics:
    stroke_amplitude_deg: 19.377029259843415
    mean_lift_N: 0.01006958763126765
    mean_lift_gf: 1.0268121765605636
    mean_drag_N: 0.0046955256566769575
    lift_to_drag: 2.144506998263095
    lift_coefficient: 1.366940884834199
    aero_power_W: 0.015243388327670925
    damping_power_W: 0.0
    input_power_W: 0.015243388500782573
    rotation_amplitude_deg: 64.9999987014987
    alpha_midstroke_deg: 25.000001298501303
    flip_phase_deg: -0.02416558696974265
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.03444166786611019, 0.7245734898964162]
    - [0.03444166786611019, -0.7245734898964162]
    stable: true
    periodicity_residual: 9.43056494547751e-08
  verification: {status: verified, energy_balance_error: 1.135650700440765e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.03443420539317105, 0.7245682068448949]
  - [0.03443420539317105, -0.7245682068448949]
  arclength: 11.256999999999996
  newton_iterations: 2
- parameter: 19.491465394470474
  piece: 0
  frequency_hz: 19.4914653945
  initial_state: [-0.3157808031239006, -1.1344617196385345, 3.8249407469322483, 0.0]
  metrics:
    stroke_amplitude_deg: 18.171127158022653
    mean_lift_N: 0.009045800341503577
    mean_lift_gf: 0.9224149267592477
    mean_drag_N: 0.004218125803145525
    lift_to_drag: 2.1445070070593855
    lift_coefficient: 1.3680653759253214
    aero_power_W: 0.012988567460615915
    damping_power_W: 0.0
    input_power_W: 0.012988567612484509
    rotation_amplitude_deg: 64.99999855851438
    alpha_midstroke_deg: 25.000001441485622
    flip_phase_deg: -0.013975823731594388
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06007754768775686, 0.7375875521768451]
    - [-0.06007754768775686, -0.7375875521768451]
    stable: true
    periodicity_residual: 6.744431487442593e-08
  verification: {status: verified, energy_balance_error: 1.1692482082732343e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06007867810015413, 0.7376022732267528]
  - [-0.06007867810015413, -0.7376022732267528]
  arclength: 11.456999999999995
  newton_iterations: 2
- parameter: 19.690352093099033
  piece: 0
  frequency_hz: 19.6903520931
  initial_state: [-0.29819989927329543, -1.1344610398550128, 3.3594637710372846, 0.0]
  metrics:
    stroke_amplitude_deg: 17.148452298269838
    mean_lift_N: 0.008227355956646839
    mean_lift_gf: 0.8389568258933314
    mean_drag_N: 0.003836478918707655
    lift_to_drag: 2.1445070156721417
    lift_coefficient: 1.3690396777789078
    aero_power_W: 0.011273648000008844
    damping_power_W: 0.0
    input_power_W: 0.011273648134388602
    rotation_amplitude_deg: 64.9999984189242
    alpha_midstroke_deg: 25.00000158107579
    flip_phase_deg: 0.004062114000881614
    flip_duration: .nan
    floquet_multipliers:
    - [-0.14448612441779213, 0.738678016510102]
    - [-0.14448612441779213, -0.738678016510102]
    stable: true
    periodicity_residual: 3.780063178721518e-08
  verification: {status: verified, energy_balance_error: 1.1919811202175273e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1444877618993427, 0.7386866385647964]
  - [-0.1444877618993427, -0.7386866385647964]
  arclength: 11.656999999999995
  newton_iterations: 2
- parameter: 19.889513432610592
  piece: 0
  frequency_hz: 19.8895134326
  initial_state: [-0.28290440647660886, -1.1344602517488993, 2.986921434341351, 0.0]
  metrics:
    stroke_amplitude_deg: 16.260737557786033
    mean_lift_N: 0.0075527451630972055
    mean_lift_gf: 0.7701656695300847
    mean_drag_N: 0.003521902739399611
    lift_to_drag: 2.144507024173173
    lift_coefficient: 1.3698991739013664
    aero_power_W: 0.00992159742922545
    damping_power_W: 0.0
    input_power_W: 0.009921597549851745
    rotation_amplitude_deg: 64.99999828137439
    alpha_midstroke_deg: 25.000001718625608
    flip_phase_deg: -0.026004012836259627
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.22049890883867151, 0.731309910114963]
    - [-0.22049890883867151, -0.731309910114963]
    stable: true
    periodicity_residual: 4.2077929972581436e-08
  verification: {status: verified, energy_balance_error: 1.2157950854643912e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.22049871511016816, 0.7313075394467962]
  - [-0.22049871511016816, -0.7313075394467962]
  arclength: 11.856999999999994
  newton_iterations: 2
- parameter: 20.088860084094343
  piece: 0
  frequency_hz: 20.0888600841
  initial_state: [-0.26937874674164375, -1.1344593453879461, 2.6813360806001905, 0.0]
  metrics:
    stroke_amplitude_deg: 15.477123764835047
    mean_lift_N: 0.00698411440230573
    mean_lift_gf: 0.7121814689323805
    mean_drag_N: 0.0032567458609799823
    lift_to_drag: 2.14450703261327
    lift_coefficient: 1.370669714146328
    aero_power_W: 0.008827050970489879
    damping_power_W: 0.0
    input_power_W: 0.008827051080000444
    rotation_amplitude_deg: 64.99999814501001
    alpha_midstroke_deg: 25.000001854989993
    flip_phase_deg: -0.025330425744945984
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2893122335120486, 0.7176912079195624]
    - [-0.2893122335120486, -0.7176912079195624]
    stable: true
    periodicity_residual: 2.0388567113627338e-08
  verification: {status: verified, energy_balance_error: 1.2406245817975466e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.289313063952266, 0.7176847616792478]
  - [-0.289313063952266, -0.7176847616792478]
  arclength: 12.056999999999993
  newton_iterations: 2
- parameter: 20.288337964859007
  piece: 0
  frequency_hz: 20.2883379649
  initial_state: [-0.2572694996388347, -1.1344583104295747, 2.4258822966141858, 0.0]
  metrics:
    stroke_amplitude_deg: 14.776565043425919
    mean_lift_N: 0.006496524743153496
    mean_lift_gf: 0.6624611608605891
    mean_drag_N: 0.0030293790688810207
    lift_to_drag: 2.144507041026449
    lift_coefficient: 1.3713671651270565
    aero_power_W: 0.007922701494369508
    damping_power_W: 0.0
    input_power_W: 0.007922701594686929
    rotation_amplitude_deg: 64.99999800925379
    alpha_midstroke_deg: 25.00000199074622
    flip_phase_deg: 0.02448117086552419
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.3518281180416492, 0.6993293118125752]
    - [-0.3518281180416492, -0.6993293118125752]
    stable: true
    periodicity_residual: 6.377036844751386e-09
  verification: {status: verified, energy_balance_error: 1.266202189213483e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35182680053022575, 0.6993256696872865]
  - [-0.35182680053022575, -0.6993256696872865]
  arclength: 12.256999999999993
  newton_iterations: 2
- parameter: 20.487912273252533
  piece: 0
  frequency_hz: 20.4879122733
  initial_state: [-0.24632247878141575, -1.1344571360811422, 2.209087631613569, 0.0]
  metrics:
    stroke_amplitude_deg: 14.143978434567265
    mean_lift_N: 0.0060726927852127
    mean_lift_gf: 0.6192423289515482
    mean_drag_N: 0.0028317429812298018
    lift_to_drag: 2.1445070493563585
    lift_coefficient: 1.372003752981004
    aero_power_W: 0.007163230630440381
    damping_power_W: 0.0
    input_power_W: 0.007163230723015386
    rotation_amplitude_deg: 64.99999787370048
    alpha_midstroke_deg: 25.000002126299513
    flip_phase_deg: -0.02360312744923684
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4087402563582762, 0.6773165183444182]
    - [-0.4087402563582762, -0.6773165183444182]
    stable: true
    periodicity_residual: 2.8272590668467828e-09
  verification: {status: verified, energy_balance_error: 1.2923638583366957e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.40874040725765926, 0.6773165006513748]
  - [-0.40874040725765926, -0.6773165006513748]
  arclength: 12.456999999999992
  newton_iterations: 2
- parameter: 20.687559534305276
  piece: 0
  frequency_hz: 20.6875595343
  initial_state: [-0.23634799782550653, -1.1344558110762006, 2.0228128799088974, 0.0]
  metrics:
    stroke_amplitude_deg: 13.568144888472741
    mean_lift_N: 0.005700163879979669
    mean_lift_gf: 0.5812549525046442
    mean_drag_N: 0.0026580298997291875
    lift_to_drag: 2.1445070578628287
    lift_coefficient: 1.3725887846615894
    aero_power_W: 0.006516858003846968
    damping_power_W: 0.0
    input_power_W: 0.006516858089795855
    rotation_amplitude_deg: 64.99999773805291
    alpha_midstroke_deg: 25.000002261947092
    flip_phase_deg: -0.016811507322768288
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.46061892714748776, 0.6524666502626657]
    - [-0.46061892714748776, -0.6524666502626657]
    stable: true
    periodicity_residual: 3.5880361187766293e-09
  verification: {status: verified, energy_balance_error: 1.3188700093237023e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4606197113054082, 0.6524676299391087]
  - [-0.4606197113054082, -0.6524676299391087]
  arclength: 12.656999999999991
  newton_iterations: 2
- parameter: 20.887263307243785
  piece: 0
  frequency_hz: 20.8872633072
  initial_state: [-0.22720029425494306, -1.134454323653245, 1.8610975404867751, 0.0]
  metrics:
    stroke_amplitude_deg: 13.040470378545617
    mean_lift_N: 0.005369679423244764
    mean_lift_gf: 0.5475549166376656
    mean_drag_N: 0.0025039224666556217
    lift_to_drag: 2.1445070663137615
    lift_coefficient: 1.3731289787553755
    aero_power_W: 0.005960560508756968
    damping_power_W: 0.0
    input_power_W: 0.005960560588963242
    rotation_amplitude_deg: 64.99999760208632
    alpha_midstroke_deg: 25.00000239791368
    flip_phase_deg: -0.023203929288492207
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5079373307569861, 0.6254070149708573]
    - [-0.5079373307569861, -0.6254070149708573]
    stable: true
    periodicity_residual: 8.479594450130704e-09
  verification: {status: verified, energy_balance_error: 1.34561628419067e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.5079398173038665, 0.6254102527196556]
  - [-0.5079398173038665, -0.6254102527196556]
  arclength: 12.85699999999999
  newton_iterations: 2
- parameter: 21.087011719983984
  piece: 0
  frequency_hz: 21.08701172
  initial_state: [-0.2187646640344113, -1.1344526615390207, 1.7194622271060889, 0.0]
  metrics:
    stroke_amplitude_deg: 12.55420481592489
    mean_lift_N: 0.0050741799228329705
    mean_lift_gf: 0.5174223534879873
    mean_drag_N: 0.002366128786828282
    lift_to_drag: 2.1445070746274726
    lift_coefficient: 1.3736305324298965
    aero_power_W: 0.0054772098052900285
    damping_power_W: 0.0
    input_power_W: 0.0054772098804707955
    rotation_amplitude_deg: 64.99999746563016
    alpha_midstroke_deg: 25.000002534369845
    flip_phase_deg: 0.023239275588442094
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5510981529739721, 0.5966315912552421]
    - [-0.5510981529739721, -0.5966315912552421]
    stable: true
    periodicity_residual: 1.576488370768264e-08
  verification: {status: verified, energy_balance_error: 1.3726106655483437e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.5511032668867197, 0.5966377938484068]
  - [-0.5511032668867197, -0.5966377938484068]
  arclength: 13.05699999999999
  newton_iterations: 2
- parameter: 21.28679597904625
  piece: 0
  frequency_hz: 21.286795979
  initial_state: [-0.21094905454294596, -1.1344508119397707, 1.5944676668382654, 0.0]
  metrics:
    stroke_amplitude_deg: 12.103941780820271
    mean_lift_N: 0.004808168093776328
    mean_lift_gf: 0.4902966959946901
    mean_drag_N: 0.0022420854335931484
    lift_to_drag: 2.144507083332144
    lift_coefficient: 1.374098817040663
    aero_power_W: 0.0050537775158512
    damping_power_W: 0.0
    input_power_W: 0.0050537775865957145
    rotation_amplitude_deg: 64.99999732855012
    alpha_midstroke_deg: 25.00000267144988
    flip_phase_deg: -0.003294981825904328
    flip_duration: .nan
    floquet_multipliers:
    - [-0.5904497224059311, 0.5665366511815334]
    - [-0.5904497224059311, -0.5665366511815334]
    stable: true
    periodicity_residual: 2.6186151373098428e-08
  verification: {status: verified, energy_balance_error: 1.3998343457156383e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.5904525743588858, 0.5665394432192438]
  - [-0.5904525743588858, -0.5665394432192438]
  arclength: 13.256999999999989
  newton_iterations: 2
- parameter: 21.486609429706846
  piece: 0
  frequency_hz: 21.4866094297
  initial_state: [-0.20367835397395212, -1.1344487615291328, 1.483424442336759, 0.0]
  metrics:
    stroke_amplitude_deg: 11.685291310982729
    mean_lift_N: 0.004567285934356344
    mean_lift_gf: 0.465733551656921
    mean_drag_N: 0.0021297602379313396
    lift_to_drag: 2.144507091930968
    lift_coefficient: 1.3745353266458604
    aero_power_W: 0.0046801653772364305
    damping_power_W: 0.0
    input_power_W: 0.00468016544403357
    rotation_amplitude_deg: 64.99999719073718
    alpha_midstroke_deg: 25.00000280926282
    flip_phase_deg: 0.02288641028456759
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6262979461331262, 0.5354432091881632]
    - [-0.6262979461331262, -0.5354432091881632]
    stable: true
    periodicity_residual: 2.4772072818042492e-08
  verification: {status: verified, energy_balance_error: 1.4272388586842177e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.6262976555139232, 0.5354428927608174]
  - [-0.6262976555139232, -0.5354428927608174]
  arclength: 13.456999999999988
  newton_iterations: 2
- parameter: 21.68644694208187
  piece: 0
  frequency_hz: 21.6864469421
  initial_state: [-0.1968903921828802, -1.134446496425725, 1.3841957885281992, 0.0]
  metrics:
    stroke_amplitude_deg: 11.29460735318924
    mean_lift_N: 0.004348024992956929
    mean_lift_gf: 0.44337515797514226
    mean_drag_N: 0.0020275171818207177
    lift_to_drag: 2.144507100577262
    lift_coefficient: 1.3749456127156587
    aero_power_W: 0.004348418076130412
    damping_power_W: 0.0
    input_power_W: 0.00434841813939361
    rotation_amplitude_deg: 64.99999705210608
    alpha_midstroke_deg: 25.000002947893922
    flip_phase_deg: -0.0214488297343134
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6589133548312498, 0.5036155169292446]
    - [-0.6589133548312498, -0.5036155169292446]
    stable: true
    periodicity_residual: 2.054894100006056e-08
  verification: {status: verified, energy_balance_error: 1.4548554548177549e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.6589106669143777, 0.5036132121390673]
  - [-0.6589106669143777, -0.5036132121390673]
  arclength: 13.656999999999988
  newton_iterations: 2
- parameter: 21.886304498594225
  piece: 0
  frequency_hz: 21.8863044986
  initial_state: [-0.19053308335612457, -1.1344440021868771, 1.2950610957916964, 0.0]
  metrics:
    stroke_amplitude_deg: 10.928850813646324
    mean_lift_N: 0.00414752320728264
    mean_lift_gf: 0.42292966581683245
    mean_drag_N: 0.0019340216636864447
    lift_to_drag: 2.1445071092828574
    lift_coefficient: 1.3753319321439517
    aero_power_W: 0.004052179989715863
    damping_power_W: 0.0
    input_power_W: 0.004052180049797935
    rotation_amplitude_deg: 64.99999691258493
    alpha_midstroke_deg: 25.00000308741506
    flip_phase_deg: -0.0066205943675996075
    flip_duration: .nan
    floquet_multipliers:
    - [-0.6885382267772397, 0.47127222282186937]
    - [-0.6885382267772397, -0.47127222282186937]
    stable: true
    periodicity_residual: 1.665661216203416e-08
  verification: {status: verified, energy_balance_error: 1.4827098349931797e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.6885337657652528, 0.47126858122514115]
  - [-0.6885337657652528, -0.47126858122514115]
  arclength: 13.856999999999987
  newton_iterations: 2
- parameter: 22.08617890872081
  piece: 0
  frequency_hz: 22.0861789087
  initial_state: [-0.1845623219838133, -1.1344412637968755, 1.2146182015379559, 0.0]
  metrics:
    stroke_amplitude_deg: 10.585452944576964
    mean_lift_N: 0.0039634184574949445
    mean_lift_gf: 0.4041562059923567
    mean_drag_N: 0.0018481722089574765
    lift_to_drag: 2.144507118051864
    lift_coefficient: 1.3756958753419997
    aero_power_W: 0.0037863103089073344
    damping_power_W: 0.0
    input_power_W: 0.003786310366111311
    rotation_amplitude_deg: 64.99999677211584
    alpha_midstroke_deg: 25.000003227884168
    flip_phase_deg: 0.0033655124935111575
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7153905982464479, 0.4385949500485499]
    - [-0.7153905982464479, -0.4385949500485499]
    stable: true
    periodicity_residual: 1.0238037275510023e-08
  verification: {status: verified, energy_balance_error: 1.5108105587559593e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7153850717176828, 0.4385909225348478]
  - [-0.7153850717176828, -0.4385909225348478]
  arclength: 14.056999999999986
  newton_iterations: 2
- parameter: 22.286067607465544
  piece: 0
  frequency_hz: 22.2860676075
  initial_state: [-0.17894040753811907, -1.1344382656550465, 1.1417122940715112, 0.0]
  metrics:
    stroke_amplitude_deg: 10.262217913586392
    mean_lift_N: 0.0037937410521310245
    mean_lift_gf: 0.38685392586979495
    mean_drag_N: 0.0017690503354203008
    lift_to_drag: 2.144507126887199
    lift_coefficient: 1.376039507091098
    aero_power_W: 0.0035466050036404733
    damping_power_W: 0.0
    input_power_W: 0.003546605058228838
    rotation_amplitude_deg: 64.99999663064982
    alpha_midstroke_deg: 25.00000336935018
    flip_phase_deg: 0.006916525758760404
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7396682767190799, 0.4057366686780559]
    - [-0.7396682767190799, -0.4057366686780559]
    stable: true
    periodicity_residual: 8.369983481032434e-09
  verification: {status: verified, energy_balance_error: 1.539172356332011e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7396622540695796, 0.4057327116134224]
  - [-0.7396622540695796, -0.4057327116134224]
  arclength: 14.256999999999985
  newton_iterations: 2
- parameter: 22.485968510123882
  piece: 0
  frequency_hz: 22.4859685101
  initial_state: [-0.17363484466027504, -1.1344349915638203, 1.075383257497928, 0.0]
  metrics:
    stroke_amplitude_deg: 9.957253544784356
    mean_lift_N: 0.0036368333931288423
    mean_lift_gf: 0.3708537974873012
    mean_drag_N: 0.0016958830924043752
    lift_to_drag: 2.1445071357912076
    lift_coefficient: 1.376365091805188
    aero_power_W: 0.003329592307977142
    damping_power_W: 0.0
    input_power_W: 0.0033295923601786973
    rotation_amplitude_deg: 64.99999648814567
    alpha_midstroke_deg: 25.00000351185433
    flip_phase_deg: 0.004868880097799055
    flip_duration: .nan
    floquet_multipliers:
    - [-0.761551903357875, 0.37282581763922884]
    - [-0.761551903357875, -0.37282581763922884]
    stable: true
    periodicity_residual: 6.450946198755548e-09
  verification: {status: verified, energy_balance_error: 1.567806190595837e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7615453661724771, 0.3728222324436317]
  - [-0.7615453661724771, -0.3728222324436317]
  arclength: 14.456999999999985
  newton_iterations: 2
- parameter: 22.685879905751243
  piece: 0
  frequency_hz: 22.6858799058
  initial_state: [-0.16861741530816235, -1.1344314247167502, 1.0148260522601769, 0.0]
  metrics:
    stroke_amplitude_deg: 9.66892095724268
    mean_lift_N: 0.0034912889998825747
    mean_lift_gf: 0.35601239973717574
    mean_drag_N: 0.001628014627232136
    lift_to_drag: 2.1445071447658175
    lift_coefficient: 1.3766739481836958
    aero_power_W: 0.0031323798455517044
    damping_power_W: 0.0
    input_power_W: 0.003132379895567017
    rotation_amplitude_deg: 64.99999634457207
    alpha_midstroke_deg: 25.00000365542793
    flip_phase_deg: -0.0022051156829860654
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7812058293811404, 0.33997097809156956]
    - [-0.7812058293811404, -0.33997097809156956]
    stable: true
    periodicity_residual: 6.6210755668952735e-09
  verification: {status: verified, energy_balance_error: 1.5967192456060477e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7811991237842444, 0.33996769887106576]
  - [-0.7811991237842444, -0.33996769887106576]
  arclength: 14.656999999999984
  newton_iterations: 2
- parameter: 22.885800377780015
  piece: 0
  frequency_hz: 22.8858003778
  initial_state: [-0.16386345139427586, -1.134427547686467, 0.9593604795175267, 0.0]
  metrics:
    stroke_amplitude_deg: 9.395789987214908
    mean_lift_N: 0.003355905573992731
    mean_lift_gf: 0.34220713230233885
    mean_drag_N: 0.0015648842989525015
    lift_to_drag: 2.144507153812649
    lift_coefficient: 1.376966868666619
    aero_power_W: 0.0029525387008912693
    damping_power_W: 0.0
    input_power_W: 0.0029525387488969677
    rotation_amplitude_deg: 64.99999619989471
    alpha_midstroke_deg: 25.000003800105294
    flip_phase_deg: -0.013289038731359287
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.798781032236956, 0.3072633126204342]
    - [-0.798781032236956, -0.3072633126204342]
    stable: true
    periodicity_residual: 1.0107539069368121e-08
  verification: {status: verified, energy_balance_error: 1.6259125605973634e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7987747647763672, 0.3072605328790617]
  - [-0.7987747647763672, -0.3072605328790617]
  arclength: 14.856999999999983
  newton_iterations: 2
- parameter: 23.085728744023697
  piece: 0
  frequency_hz: 23.085728744
  initial_state: [-0.1593512575886534, -1.13442334241256, 0.9084078115052744, 0.0]
  metrics:
    stroke_amplitude_deg: 9.136599972467387
    mean_lift_N: 0.0032296484136336346
    mean_lift_gf: 0.32933248496006634
    mean_drag_N: 0.001506009618180251
    lift_to_drag: 2.1445071629330625
    lift_coefficient: 1.3772456830657804
    aero_power_W: 0.002788014362755734
    damping_power_W: 0.0
    input_power_W: 0.002788014408908322
    rotation_amplitude_deg: 64.99999605409417
    alpha_midstroke_deg: 25.000003945905824
    flip_phase_deg: -0.020914762985844753
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8144175226151182, 0.2747803102000329]
    - [-0.8144175226151182, -0.2747803102000329]
    stable: true
    periodicity_residual: 1.2754605347236967e-08
  verification: {status: verified, energy_balance_error: 1.655392729693066e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.8144115881685419, 0.27477800503850114]
  - [-0.8144115881685419, -0.27477800503850114]
  arclength: 15.056999999999983
  newton_iterations: 2
- parameter: 23.28566401075015
  piece: 0
  frequency_hz: 23.2856640108
  initial_state: [-0.15506164820985627, -1.1344187901893714, 0.8614725198249131, 0.0]
  metrics:
    stroke_amplitude_deg: 8.890238264307962
    mean_lift_N: 0.0031116215687926043
    mean_lift_gf: 0.31729709623496344
    mean_drag_N: 0.0014509727965631497
    lift_to_drag: 2.1445071721282125
    lift_coefficient: 1.3775116798851075
    aero_power_W: 0.002637057504832646
    damping_power_W: 0.0
    input_power_W: 0.0026370575492712825
    rotation_amplitude_deg: 64.99999590714516
    alpha_midstroke_deg: 25.00000409285483
    flip_phase_deg: 0.02045294169363511
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8282433111406005, 0.24258717956344636]
    - [-0.8282433111406005, -0.24258717956344636]
    stable: true
    periodicity_residual: 1.4215105051778865e-08
  verification: {status: verified, energy_balance_error: 1.6851599001602727e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.8282382436410789, 0.2425853849343157]
  - [-0.8282382436410789, -0.2425853849343157]
  arclength: 15.256999999999982
  newton_iterations: 2
- parameter: 23.48560533711468
  piece: 0
  frequency_hz: 23.4856053371
  initial_state: [-0.15097757192049405, -1.1344138716537058, 0.8181278395038011, 0.0]
  metrics:
    stroke_amplitude_deg: 8.655716638607771
    mean_lift_N: 0.0030010448630950503
    mean_lift_gf: 0.30602141027721497
    mean_drag_N: 0.0013994100318830249
    lift_to_drag: 2.1445071813990713
    lift_coefficient: 1.3777660560240514
    aero_power_W: 0.0024981696090217212
    damping_power_W: 0.0
    input_power_W: 0.002498169651870853
    rotation_amplitude_deg: 64.99999575902972
    alpha_midstroke_deg: 25.000004240970284
    flip_phase_deg: 0.00694525131874766
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8403783966054558, 0.2107393477989511]
    - [-0.8403783966054558, -0.2107393477989511]
    stable: true
    periodicity_residual: 1.2091020187403345e-08
  verification: {status: verified, energy_balance_error: 1.7152210524512316e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.840373824073473, 0.21073770982545637]
  - [-0.840373824073473, -0.21073770982545637]
  arclength: 15.456999999999981
  newton_iterations: 2
- parameter: 23.685552007323246
  piece: 0
  frequency_hz: 23.6855520073
  initial_state: [-0.1470838047963678, -1.1344085667724504, 0.7780042542351866, 0.0]
  metrics:
    stroke_amplitude_deg: 8.432158768349895
    mean_lift_N: 0.002897235415430493
    mean_lift_gf: 0.2954357925928317
    mean_drag_N: 0.0013510028914484624
    lift_to_drag: 2.144507190746465
    lift_coefficient: 1.3780081451323123
    aero_power_W: 0.0023700598310004346
    damping_power_W: 0.0
    input_power_W: 0.002370059872371419
    rotation_amplitude_deg: 64.99999560973254
    alpha_midstroke_deg: 25.00000439026747
    flip_phase_deg: -0.016925550339279668
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8509322875421037, 0.17928230126286687]
    - [-0.8509322875421037, -0.17928230126286687]
    stable: true
    periodicity_residual: 1.6168206653573086e-08
  verification: {status: verified, energy_balance_error: 1.7455670555656818e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.8509288005048057, 0.1792812521454547]
  - [-0.8509288005048057, -0.1792812521454547]
  arclength: 15.65699999999998
  newton_iterations: 2
- parameter: 23.885503408633852
  piece: 0
  frequency_hz: 23.8855034086
  initial_state: [-0.14336669721164433, -1.1344028548301044, 0.7407802309843103, 0.0]
  metrics:
    stroke_amplitude_deg: 8.218771586830588
    mean_lift_N: 0.0027995926510820533
    mean_lift_gf: 0.28547900160422296
    mean_drag_N: 0.0013054713226697083
    lift_to_drag: 2.1445072001710805
    lift_coefficient: 1.3782398300660519
    aero_power_W: 0.0022516104769734974
    damping_power_W: 0.0
    input_power_W: 0.0022516105169668203
    rotation_amplitude_deg: 64.99999545924105
    alpha_midstroke_deg: 25.00000454075895
    flip_phase_deg: 0.018894560422909663
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8600085308884857, 0.14825557526352406]
    - [-0.8600085308884857, -0.14825557526352406]
    stable: true
    periodicity_residual: 2.0893937243520015e-08
  verification: {status: verified, energy_balance_error: 1.7762096325338044e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.8600058294914058, 0.14825474666828772]
  - [-0.8600058294914058, -0.14825474666828772]
  arclength: 15.85699999999998
  newton_iterations: 2
- parameter: 24.0
  piece: 0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610898, -1.1343993925842326, 0.7206608139011079, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129289
    mean_lift_N: 0.002746250309820965
    mean_lift_gf: 0.28003959658200966
    mean_drag_N: 0.001280597380435995
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.3783683070998718
    aero_power_W: 0.002187753747827759
    damping_power_W: 0.0
    input_power_W: 0.0021877537870735337
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.01761754588926473
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8645772500775073, 0.13069533388320412]
    - [-0.8645772500775073, -0.13069533388320412]
    stable: true
    periodicity_residual: 1.3740582679417443e-08
  verification: {status: verified, energy_balance_error: 1.7938844320948826e-08, intervals: 100}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.8645751709173431, 0.13069485333897257]
  - [-0.8645751709173431, -0.13069485333897257]
  arclength: 15.971523187999798
  newton_iterations: 2
