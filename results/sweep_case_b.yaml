format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: '290 points on 6 pieces (254 unverified, 36 verified), 13 folds, 0 jumps,
    0 hysteresis bands, 13 micro-folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_b
  description: 'Frequency response 5-15 Hz of delaware_case_b (study sweep). Case B of the paper (Section
    VI.B): case A plus the pterostigma, a 0.05 g point mass at the tip of the leading edge (docs/model.md
    §8), driven at 10 Hz.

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
    solve_time_s: 0.032466780000049766
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.07045588500000122
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 1.3232669009998972
    jacobian_evaluations: 1259
    rejected_steps: 49
    event_mesh_renewals: 49
    folds_stepped_over: 1
    points: 290
    pieces: 6
    continuation_time_s: 1.3233305800001745
    start_time_s: 0.17935619699983363
    start: harmonic balance + CVODES cycles
    verification_time_s: 2.7600915259999965
    walk_time_s: 4.707431105999831
    total_time_s: 8.970209408999835
    retraced_folds: []
    first_piece: 'dense: 4 folds within 0.293 at 12.4121 (contacts change faster than continuation follows)'
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.16969811600006324
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 9.144198791999997
  date: '2026-12-23T20:13:48Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 290
  special_points:
  - kind: fold
    parameter: 11.60741688589738
    frequency_hz: 11.6074168859
    between_points: [175, 176]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30672991574299
    mean_lift_gf: 4.544477476966076
    aero_power_W: 0.1799500603879849
    collocation_multipliers:
    - [0.9998587943787043, 0.0]
    - [0.1817892008151798, 0.16457107427930381]
    - [0.1817892008151798, -0.16457107427930381]
    - [9.799841935451307e-10, 0.0]
    floquet_multipliers:
    - [0.9317199650497157, 0.0]
    - [0.17397830748712942, 0.16351253930181492]
    - [0.17397830748712942, -0.16351253930181492]
    - [1.114394456913456e-09, 0.0]
    periodicity_residual: 0.00887183955391843
  - kind: fold
    parameter: 11.60655068890533
    frequency_hz: 11.6065506889
    between_points: [176, 177]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.32336356782015
    mean_lift_gf: 4.533049791652344
    aero_power_W: 0.17992168594672994
    collocation_multipliers:
    - [1.000001706863641, 0.0]
    - [0.21179547854990968, 0.13174333433572097]
    - [0.21179547854990968, -0.13174333433572097]
    - [5.903791062113844e-10, 0.0]
    floquet_multipliers:
    - [1.1786832227128055, 0.0]
    - [0.21439348972689865, 0.14090314185671876]
    - [0.21439348972689865, -0.14090314185671876]
    - [8.000347218801153e-10, 0.0]
    periodicity_residual: 0.010521988795582462
  - kind: fold
    parameter: 11.935610868030277
    frequency_hz: 11.935610868
    between_points: [186, 187]
    located: true
    confirmed_by_cvodes: true
    stepped_over: true
    stroke_amplitude_deg: 60.99041680126138
    mean_lift_gf: 3.7625126347559417
    aero_power_W: 0.14102535888803233
    collocation_multipliers:
    - [1.000166693852934, 0.0]
    - [0.10970790008751967, 0.12433739564004885]
    - [0.10970790008751967, -0.12433739564004885]
    - [9.579519430196806e-08, 0.0]
    floquet_multipliers:
    - [0.5671678944052618, 0.0]
    - [0.10039813817567765, 0.1546721121150585]
    - [0.10039813817567765, -0.1546721121150585]
    - [2.727631800340863e-08, 0.0]
    periodicity_residual: 0.013961933746220791
  - kind: fold
    parameter: 12.146741774675982
    frequency_hz: 12.1467417747
    between_points: [190, 191]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.898137722742995
    mean_lift_gf: 3.28855005687186
    aero_power_W: 0.11931655645408276
    collocation_multipliers:
    - [0.9999601285899331, 0.0]
    - [0.10787948201397628, 0.24952679871727604]
    - [0.10787948201397628, -0.24952679871727604]
    - [1.665607225238133e-08, 0.0]
    floquet_multipliers:
    - [1.070012082174822, 0.0]
    - [0.1115508086809282, 0.2546909446524906]
    - [0.1115508086809282, -0.2546909446524906]
    - [2.5621877024042564e-08, 0.0]
    periodicity_residual: 0.003852935664640057
  - kind: fold
    parameter: 12.13551759704521
    frequency_hz: 12.135517597
    between_points: [194, 195]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.117952872923304
    mean_lift_gf: 3.267900431361139
    aero_power_W: 0.11980821967271517
    collocation_multipliers:
    - [1.0001087736244196, 0.0]
    - [0.23922450152338753, 0.20458607269832638]
    - [0.23922450152338753, -0.20458607269832638]
    - [1.6678940739739926e-08, 0.0]
    floquet_multipliers:
    - [1.4131912667273618, 0.0]
    - [0.22028869465659512, 0.2253836871591821]
    - [0.22028869465659512, -0.2253836871591821]
    - [1.6915166479113694e-08, 0.0]
    periodicity_residual: 0.003539012397076173
  - kind: fold
    parameter: 12.428737434771454
    frequency_hz: 12.4287374348
    between_points: [208, 209]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.84154080184307
    mean_lift_gf: 2.770979100818647
    aero_power_W: 0.0965261390471471
    collocation_multipliers:
    - [0.9998775192493099, 0.0]
    - [0.06454267698976393, 0.27763131498734234]
    - [0.06454267698976393, -0.27763131498734234]
    - [1.1250563280414439e-07, 0.0]
    floquet_multipliers:
    - [0.9807440585179654, 0.0]
    - [0.06414183441225074, 0.275622886612758]
    - [0.06414183441225074, -0.275622886612758]
    - [1.3182473331341864e-07, 0.0]
    periodicity_residual: 0.001501833623291272
  - kind: fold
    parameter: 12.411919330764368
    frequency_hz: 12.4119193308
    between_points: [211, 212]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.15218650864954
    mean_lift_gf: 2.7439470554334346
    aero_power_W: 0.0970137755102543
    collocation_multipliers:
    - [1.0000139767230065, 0.0]
    - [0.24118349601790123, 0.2661241530136137]
    - [0.24118349601790123, -0.2661241530136137]
    - [7.941858643214222e-08, 0.0]
    floquet_multipliers:
    - [1.3439384809744719, 0.0]
    - [0.21500142946321227, 0.2785904586331197]
    - [0.21500142946321227, -0.2785904586331197]
    - [7.392379300404007e-08, 0.0]
    periodicity_residual: 0.0016545453962188302
  - kind: fold
    parameter: 12.88620799060319
    frequency_hz: 12.8862079906
    between_points: [223, 224]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.00261928904345
    mean_lift_gf: 2.158196705807638
    aero_power_W: 0.07147731800606918
    collocation_multipliers:
    - [0.9999651861022008, 0.0]
    - [-0.006639303324332279, 0.31508769173843576]
    - [-0.006639303324332279, -0.31508769173843576]
    - [8.872525149600579e-07, 0.0]
    floquet_multipliers:
    - [-0.0062608612311408594, 0.3143853038427087]
    - [-0.0062608612311408594, -0.3143853038427087]
    - [8.187814924510313e-07, 0.0]
    - [1.0122726297611426, 0.0]
    periodicity_residual: 0.0002366735940524396
  - kind: fold
    parameter: 12.856648527407591
    frequency_hz: 12.8566485274
    between_points: [229, 230]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.45167800403133
    mean_lift_gf: 2.1233688255535728
    aero_power_W: 0.07189416998987914
    collocation_multipliers:
    - [1.0000476705399792, 0.0]
    - [0.20203751878399884, 0.37659825271319375]
    - [0.20203751878399884, -0.37659825271319375]
    - [5.409064288844668e-07, 0.0]
    floquet_multipliers:
    - [0.8252381047774581, 0.0]
    - [0.22449684591894006, 0.37769518675039015]
    - [0.22449684591894006, -0.37769518675039015]
    - [6.567283105680621e-07, 0.0]
    periodicity_residual: 0.0007782587906559092
  - kind: fold
    parameter: 13.91381700801368
    frequency_hz: 13.913817008
    between_points: [249, 250]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.62606939102399
    mean_lift_gf: 1.3820015293946188
    aero_power_W: 0.04309044730192631
    collocation_multipliers:
    - [0.9999222818233542, 0.0]
    - [-0.16541483523357137, 0.33785964342847774]
    - [-0.16541483523357137, -0.33785964342847774]
    - [1.2733129644135938e-05, 0.0]
    floquet_multipliers:
    - [1.0051793924355859, 0.0]
    - [-0.16588319182110295, 0.3385912263537417]
    - [-0.16588319182110295, -0.3385912263537417]
    - [1.2534961766479688e-05, 0.0]
    periodicity_residual: 0.0002691600924375228
  - kind: fold
    parameter: 13.843146244522258
    frequency_hz: 13.8431462445
    between_points: [255, 256]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.31617509104269
    mean_lift_gf: 1.3303825529768047
    aero_power_W: 0.043080626943708934
    collocation_multipliers:
    - [1.0000005712894802, 0.0]
    - [-0.011231120967831167, 0.551110307155788]
    - [-0.011231120967831167, -0.551110307155788]
    - [8.745576090115111e-06, 0.0]
    floquet_multipliers:
    - [-0.013926040973582528, 0.5439567654776385]
    - [-0.013926040973582528, -0.5439567654776385]
    - [1.0828914999821135, 0.0]
    - [8.283200962619154e-06, 0.0]
    periodicity_residual: 0.00037704018025962784
  - kind: fold
    parameter: 11.93115500198794
    frequency_hz: 11.931155002
    between_points: [282, 283]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 61.071192858465345
    mean_lift_gf: 3.7289926342715978
    aero_power_W: 0.14093478248044264
    collocation_multipliers:
    - [0.9998068823040971, 0.0]
    - [0.22960673406181986, 0.1774746011437849]
    - [0.22960673406181986, -0.1774746011437849]
    - [-8.525910072320437e-09, 0.0]
    floquet_multipliers:
    - [1.2954099867445765, 0.0]
    - [0.21803857850951752, 0.1726505531311699]
    - [0.21803857850951752, -0.1726505531311699]
    - [6.112126561090302e-09, 0.0]
    periodicity_residual: 0.009495962083422163
  - kind: fold
    parameter: 11.937190787048696
    frequency_hz: 11.937190787
    between_points: [284, 285]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 60.94298327347414
    mean_lift_gf: 3.7449311991505
    aero_power_W: 0.1406287754559949
    collocation_multipliers:
    - [1.0000023906784385, 0.0]
    - [0.1472628388812372, 0.23651365274741287]
    - [0.1472628388812372, -0.23651365274741287]
    - [-1.323689796277468e-09, 0.0]
    floquet_multipliers:
    - [1.1843536419093692, 0.0]
    - [0.14882036782229208, 0.22645645323176042]
    - [0.14882036782229208, -0.22645645323176042]
    - [6.459444925332917e-09, 0.0]
    periodicity_residual: 0.0033678245555355977
  peaks:
    stroke_amplitude: {value_deg: 92.25641155056383, parameter: 9.731241479513951, frequency_hz: 9.731241479513615,
      stable: true}
    mean_lift: {value_gf: 6.128691186635472, parameter: 10.436007284117984, frequency_hz: 10.436007284145234,
      stable: true}
  jumps: []
  hysteresis_band: []
  micro_folds:
  - {from: 11.575053482416111, to: 11.69702068520757, reason: micro_fold, sweep: increasing, span_deg: 3.07774369067963}
  - {from: 11.933220144056914, to: 11.983220144056915, reason: micro_fold, sweep: increasing, span_deg: 1.26975663375501}
  - {from: 12.117964787832657, to: 12.148492005597523, reason: micro_fold, sweep: increasing, span_deg: 0.7722078665781988}
  - {from: 12.428219706511618, to: 12.478737434771455, reason: micro_fold, sweep: increasing, span_deg: 0.9830492030385364}
  - {from: 12.85679200628436, to: 12.88940430527337, reason: micro_fold, sweep: increasing, span_deg: 0.4718078940157137}
  - {from: 13.84315707145213, to: 13.922150651628796, reason: micro_fold, sweep: increasing, span_deg: 0.6887875251884256}
  - {from: 13.749502897501126, to: 13.913436531828735, reason: micro_fold, sweep: decreasing, span_deg: 1.4561589744073562}
  - {from: 12.812607581551317, to: 12.885697727850133, reason: micro_fold, sweep: decreasing, span_deg: 1.1704619243661154}
  - {from: 12.385922969433238, to: 12.412851678703836, reason: micro_fold, sweep: decreasing, span_deg: 1.0808996899927275}
  - {from: 12.117964787832657, to: 12.146695441073025, reason: micro_fold, sweep: decreasing, span_deg: 0.6914312227566147}
  - {from: 11.967255785836688, to: 12.017255785836689, reason: micro_fold, sweep: decreasing, span_deg: 1.1907595779283506}
  - {from: 11.920966877732113, to: 11.93714277565927, reason: micro_fold, sweep: decreasing, span_deg: 0.42069548583402705}
  - {from: 11.575053482416111, to: 11.69702068520757, reason: micro_fold, sweep: decreasing, span_deg: 3.07774369067963}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: stopped
    message: 'dense: 4 folds within 0.293 at 12.4121 (contacts change faster than continuation follows)'
    points: [0, 212]
    from: 5.0
    to: 12.428219706511618
  - method: continuation
    status: stopped
    message: met a traced piece at 12.1024
    points: [213, 216]
    from: 11.983220144056915
    to: 12.102360479495196
  - method: continuation
    status: complete
    message: branch traced from 12.4787 to 15
    points: [217, 271]
    from: 12.478737434771455
    to: 15.0
  - method: continuation
    status: stopped
    message: met a traced piece at 12.4154
    points: [272, 275]
    from: 12.415403511951517
    to: 12.478737434771455
  - method: continuation
    status: left_range
    message: the branch turned back and left the range at 12.4154
    points: [276, 278]
    from: 12.412851678703836
    to: 12.415403511951517
  - method: continuation
    status: stopped
    message: met a traced piece at 11.8794
    points: [279, 289]
    from: 11.879377645982254
    to: 11.967255785836688
  walks:
    increasing:
    - from: 5.0
      to: 11.575053482416111
      piece: 0
      method: continuation
      points: [0, 175]
    - from: 11.69702068520757
      to: 11.933220144056914
      piece: 0
      method: continuation
      points: [177, 186]
    - from: 11.983220144056915
      to: 12.102360479495196
      piece: 1
      method: continuation
      points: [213, 216]
    - from: 12.102360479495196
      to: 12.117964787832657
      piece: 0
      method: continuation
      points: [189, 190]
    - from: 12.142873696154245
      to: 12.428219706511618
      piece: 0
      method: continuation
      points: [198, 208]
    - from: 12.478737434771455
      to: 12.880065697179308
      piece: 2
      method: continuation
      points: [217, 223]
    - from: 12.876963852814507
      to: 13.913436531828735
      piece: 2
      method: continuation
      points: [238, 249]
    - from: 13.892487714008281
      to: 15.0
      piece: 2
      method: continuation
      points: [264, 271]
    decreasing:
    - from: 13.84315707145213
      to: 15.0
      piece: 2
      method: continuation
      points: [256, 271]
    - from: 12.856796042236283
      to: 13.858166697485176
      piece: 2
      method: continuation
      points: [230, 247]
    - from: 12.478737434771455
      to: 12.864406846032931
      piece: 2
      method: continuation
      points: [217, 222]
    - from: 12.415403511951517
      to: 12.478737434771455
      piece: 3
      method: continuation
      points: [272, 275]
    - from: 12.412851678703836
      to: 12.415403511951517
      piece: 4
      method: continuation
      points: [276, 277]
    - from: 12.136704831090418
      to: 12.385922969433238
      piece: 0
      method: continuation
      points: [196, 206]
    - from: 12.017255785836689
      to: 12.117964787832657
      piece: 0
      method: continuation
      points: [187, 190]
    - from: 11.933375735407115
      to: 11.967255785836688
      piece: 5
      method: continuation
      points: [279, 282]
    - from: 11.879377645982254
      to: 11.934051808963298
      piece: 5
      method: continuation
      points: [286, 289]
    - from: 11.69702068520757
      to: 11.879377645982254
      piece: 0
      method: continuation
      points: [177, 185]
    - from: 5.0
      to: 11.575053482416111
      piece: 0
      method: continuation
      points: [0, 175]
orbits:
- parameter: 5.0
  piece: 0
  frequency_hz: 5.0
  initial_state: [0.6875939016468003, -0.08909991777096797, 3.002404574470742, 41.985806956683824]
  metrics:
    stroke_amplitude_deg: 39.76521670003042
    mean_lift_N: 0.003817327173490411
    mean_lift_gf: 0.38925904090493807
    mean_drag_N: 0.004832714364433802
    lift_to_drag: 0.7898929846928057
    lift_coefficient: 1.8319990299094664
    aero_power_W: 0.008048822804958108
    damping_power_W: 0.0001080669815722961
    input_power_W: 0.008156889786545597
    rotation_amplitude_deg: 47.342189548291195
    alpha_midstroke_deg: 43.96774288154078
    flip_phase_deg: 4.057244829672123
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.2657437437297624, 0.0]
    - [0.15804730377252976, 0.0]
    - [8.709884051649099e-05, 0.00010301449851481432]
    - [8.709884051649099e-05, -0.00010301449851481432]
    stable: true
    periodicity_residual: 1.7084182521527445e-08
  verification: {status: verified, energy_balance_error: 1.8625580944602404e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2656300950999427, 0.0]
  - [0.15804648368250354, 0.0]
  - [8.715410175140229e-05, 0.0001029477170787426]
  - [8.715410175140229e-05, -0.0001029477170787426]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.04343985946075
  piece: 0
  frequency_hz: 5.04343985946
  initial_state: [0.6915391639338233, -0.10310856344674009, 3.1109247686153574, 42.61825540295271]
  metrics:
    stroke_amplitude_deg: 40.00653995849646
    mean_lift_N: 0.003939477915664724
    mean_lift_gf: 0.40171495012718145
    mean_drag_N: 0.004894269839792449
    lift_to_drag: 0.8049163704941502
    lift_coefficient: 1.8358431104840918
    aero_power_W: 0.008254956462477194
    damping_power_W: 0.0001129620281845428
    input_power_W: 0.00836791849067742
    rotation_amplitude_deg: 47.801160535956434
    alpha_midstroke_deg: 43.53508685149165
    flip_phase_deg: 3.621080716093782
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.27788741632463554, 0.0]
    - [0.16935496495881874, 0.0]
    - [8.391163081866605e-05, 9.704763060363788e-05]
    - [8.391163081866605e-05, -9.704763060363788e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8742430379830642e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27788741632463554, 0.0]
  - [0.16935496495881874, 0.0]
  - [8.391163081866605e-05, 9.704763060363788e-05]
  - [8.391163081866605e-05, -9.704763060363788e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.113127422838652
  piece: 0
  frequency_hz: 5.11312742284
  initial_state: [0.697980235099976, -0.1255082594046203, 3.2903042968247136, 43.58406118230099]
  metrics:
    stroke_amplitude_deg: 40.4011314766889
    mean_lift_N: 0.00413970427362285
    mean_lift_gf: 0.4221323564747238
    mean_drag_N: 0.004990509826657686
    lift_to_drag: 0.829515303528688
    lift_coefficient: 1.8404397344482164
    aero_power_W: 0.008589847408813148
    damping_power_W: 0.00012113813056287379
    input_power_W: 0.008710985539392717
    rotation_amplitude_deg: 48.54420356849262
    alpha_midstroke_deg: 42.80039528175485
    flip_phase_deg: 2.9470028519651805
    flip_duration: 0.22775
    floquet_multipliers:
    - [0.23661857167120465, 0.009139376330801497]
    - [0.23661857167120465, -0.009139376330801497]
    - [7.866679501985138e-05, 8.908784375357247e-05]
    - [7.866679501985138e-05, -8.908784375357247e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.916630167599322e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23661857167120465, 0.009139376330801497]
  - [0.23661857167120465, -0.009139376330801497]
  - [7.866679501985138e-05, 8.908784375357247e-05]
  - [7.866679501985138e-05, -8.908784375357247e-05]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.22508911979337
  piece: 0
  frequency_hz: 5.22508911979
  initial_state: [0.7086684157764092, -0.1612194546076876, 3.5902793315725043, 45.02684669173914]
  metrics:
    stroke_amplitude_deg: 41.056761798431594
    mean_lift_N: 0.004472288591764418
    mean_lift_gf: 0.45604651861384043
    mean_drag_N: 0.005138547319685308
    lift_to_drag: 0.8703410348351736
    lift_coefficient: 1.843680239764527
    aero_power_W: 0.009138349423020414
    damping_power_W: 0.00013515436948713106
    input_power_W: 0.00927350379252602
    rotation_amplitude_deg: 49.75529750469841
    alpha_midstroke_deg: 41.61587778907099
    flip_phase_deg: 1.9213155434000486
    flip_duration: 0.22400000000000003
    floquet_multipliers:
    - [0.23968361886075112, 0.12418504672933764]
    - [0.23968361886075112, -0.12418504672933764]
    - [7.021658462058464e-05, 7.924465594921499e-05]
    - [7.021658462058464e-05, -7.924465594921499e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.992132261003809e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23968361886075112, 0.12418504672933764]
  - [0.23968361886075112, -0.12418504672933764]
  - [7.021658462058464e-05, 7.924465594921499e-05]
  - [7.021658462058464e-05, -7.924465594921499e-05]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.405349090023015
  piece: 0
  frequency_hz: 5.40534909002
  initial_state: [0.7269741649062919, -0.2177843894349949, 4.097905140206522, 47.12749839132336]
  metrics:
    stroke_amplitude_deg: 42.17915035708016
    mean_lift_N: 0.005035595182628245
    mean_lift_gf: 0.5134878049719573
    mean_drag_N: 0.005359331715388433
    lift_to_drag: 0.9395938617065572
    lift_coefficient: 1.8378930363685058
    aero_power_W: 0.01004709385064777
    damping_power_W: 0.00016019983229359792
    input_power_W: 0.010207293682963194
    rotation_amplitude_deg: 51.74821923358254
    alpha_midstroke_deg: 39.6594583437776
    flip_phase_deg: 0.3898158485720348
    flip_duration: 0.22025
    floquet_multipliers:
    - [0.1925345418367687, 0.2634074658985375]
    - [0.1925345418367687, -0.2634074658985375]
    - [5.656882642935536e-05, 6.93405659050271e-05]
    - [5.656882642935536e-05, -6.93405659050271e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1383485416015925e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1925345418367687, 0.2634074658985375]
  - [0.1925345418367687, -0.2634074658985375]
  - [5.656882642935536e-05, 6.93405659050271e-05]
  - [5.656882642935536e-05, -6.93405659050271e-05]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.696283598211497
  piece: 0
  frequency_hz: 5.69628359821
  initial_state: [0.7603286891756094, -0.30633979892094393, 4.96570944692706, 50.12982833535743]
  metrics:
    stroke_amplitude_deg: 44.21327739600547
    mean_lift_N: 0.00601632400049084
    mean_lift_gf: 0.6134943125828739
    mean_drag_N: 0.0056680852398684955
    lift_to_drag: 1.0614385186328679
    lift_coefficient: 1.7995137244131036
    aero_power_W: 0.01157545657285948
    damping_power_W: 0.00020798496270919479
    input_power_W: 0.011783441535588782
    rotation_amplitude_deg: 56.310810570509005
    alpha_midstroke_deg: 36.39014948875414
    flip_phase_deg: -1.8506828681641794
    flip_duration: 0.22725
    floquet_multipliers:
    - [-0.010583535386376491, 0.42154147669081443]
    - [-0.010583535386376491, -0.42154147669081443]
    - [3.4038476104184684e-05, 6.088474028674198e-05]
    - [3.4038476104184684e-05, -6.088474028674198e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7064066028285633e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.010583535386376491, 0.42154147669081443]
  - [-0.010583535386376491, -0.42154147669081443]
  - [3.4038476104184684e-05, 6.088474028674198e-05]
  - [3.4038476104184684e-05, -6.088474028674198e-05]
  arclength: 0.7904800000000003
  newton_iterations: 2
- parameter: 6.144501369611917
  piece: 0
  frequency_hz: 6.14450136961
  initial_state: [0.8250326816685956, -0.43666839800870383, 6.399186284506271, 54.26494335007495]
  metrics:
    stroke_amplitude_deg: 48.10591685295205
    mean_lift_N: 0.0077023144105041585
    mean_lift_gf: 0.7854174881844624
    mean_drag_N: 0.006028156889846324
    lift_to_drag: 1.2777229510196961
    lift_coefficient: 1.6724900028284642
    aero_power_W: 0.014077250552359028
    damping_power_W: 0.00030369744248985624
    input_power_W: 0.01438094799490018
    rotation_amplitude_deg: 63.962786595039965
    alpha_midstroke_deg: 31.2330663968851
    flip_phase_deg: -4.914405493711118
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.4379843350027428, 0.3354631057650081]
    - [-0.4379843350027428, -0.3354631057650081]
    - [-1.866181797794984e-05, 4.5037035803592786e-05]
    - [-1.866181797794984e-05, -4.5037035803592786e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5668993262519525e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4379843350027428, 0.3354631057650081]
  - [-0.4379843350027428, -0.3354631057650081]
  - [-1.866181797794984e-05, 4.5037035803592786e-05]
  - [-1.866181797794984e-05, -4.5037035803592786e-05]
  arclength: 1.2904800000000003
  newton_iterations: 3
- parameter: 6.200115584556113
  piece: 0
  frequency_hz: 6.20011558456
  initial_state: [0.8348948946824848, -0.4538299243938397, 6.623622872888993, 54.698889791356926]
  metrics:
    stroke_amplitude_deg: 48.701552133699565
    mean_lift_N: 0.007940503772983065
    mean_lift_gf: 0.8097060436523241
    mean_drag_N: 0.006084901576326797
    lift_to_drag: 1.3049518835071146
    lift_coefficient: 1.652248821851625
    aero_power_W: 0.014457244811048467
    damping_power_W: 0.0003187878007740882
    input_power_W: 0.014776032613368429
    rotation_amplitude_deg: 64.88586411807803
    alpha_midstroke_deg: 30.563672805188176
    flip_phase_deg: -5.274425304418096
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [-0.29810673754605665, 0.0736043438533569]
    - [-0.29810673754605665, -0.0736043438533569]
    - [0.0017246474913077995, 0.0]
    - [4.12959416531078e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0462031484938272e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.29810673754605665, 0.0736043438533569]
  - [-0.29810673754605665, -0.0736043438533569]
  - [0.0017246474913077995, 0.0]
  - [4.12959416531078e-06, 0.0]
  arclength: 1.3529800000000003
  newton_iterations: 3
- parameter: 6.20642675888886
  piece: 0
  frequency_hz: 6.20642675889
  initial_state: [0.8366639818181711, -0.45790186943092964, 6.705664084770875, 54.66823492721747]
  metrics:
    stroke_amplitude_deg: 48.81895927728895
    mean_lift_N: 0.007988838879693722
    mean_lift_gf: 0.8146348528492118
    mean_drag_N: 0.0061241244274833585
    lift_to_drag: 1.3044867024324402
    lift_coefficient: 1.6509576397211845
    aero_power_W: 0.014585695740869492
    damping_power_W: 0.00032214070202975177
    input_power_W: 0.014907836883729916
    rotation_amplitude_deg: 65.00783794651502
    alpha_midstroke_deg: 30.386609528512942
    flip_phase_deg: -5.325496669391117
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04606214019301609, 0.11104479629815255]
    - [0.04606214019301609, -0.11104479629815255]
    - [0.11244024253866794, 0.0]
    - [3.960122106217776e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9570398193466663e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04606214019301609, 0.11104479629815255]
  - [0.04606214019301609, -0.11104479629815255]
  - [0.11244024253866794, 0.0]
  - [3.960122106217776e-07, 0.0]
  arclength: 1.3732925000000002
  newton_iterations: 8
- parameter: 6.208141146784433
  piece: 0
  frequency_hz: 6.20814114678
  initial_state: [0.8373506888520369, -0.4596105493439813, 6.743660985104704, 54.63755610340125]
  metrics:
    stroke_amplitude_deg: 48.866100519825615
    mean_lift_N: 0.008008103103360443
    mean_lift_gf: 0.8165992569695505
    mean_drag_N: 0.006144505117202784
    lift_to_drag: 1.3032950499040419
    lift_coefficient: 1.6508351004087123
    aero_power_W: 0.014645317417409947
    damping_power_W: 0.000323559534276193
    input_power_W: 0.014968876032760746
    rotation_amplitude_deg: 65.03722839329417
    alpha_midstroke_deg: 30.294108555253178
    flip_phase_deg: -5.343216030713464
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [0.020693128159058244, 0.12349992505140497]
    - [0.020693128159058244, -0.12349992505140497]
    - [0.09162736512223864, 0.0]
    - [4.368529081496662e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.138907098575729e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.020693128159058244, 0.12349992505140497]
  - [0.020693128159058244, -0.12349992505140497]
  - [0.09162736512223864, 0.0]
  - [4.368529081496662e-07, 0.0]
  arclength: 1.3854800000000003
  newton_iterations: 4
- parameter: 6.210873762532795
  piece: 0
  frequency_hz: 6.21087376253
  initial_state: [0.8383334880356541, -0.46189367984238533, 6.792463185712526, 54.6046676980841]
  metrics:
    stroke_amplitude_deg: 48.93222387763521
    mean_lift_N: 0.00803457608641737
    mean_lift_gf: 0.8192987499724543
    mean_drag_N: 0.006170460168395347
    lift_to_drag: 1.302103225229439
    lift_coefficient: 1.6503658422504444
    aero_power_W: 0.014723284364752901
    damping_power_W: 0.0003255185373733494
    input_power_W: 0.015048820108717652
    rotation_amplitude_deg: 65.06771785393163
    alpha_midstroke_deg: 30.163955259115347
    flip_phase_deg: -5.369799125682205
    flip_duration: 0.24325000000000002
    floquet_multipliers:
    - [-0.05244818452866995, 0.12796653857267423]
    - [-0.05244818452866995, -0.12796653857267423]
    - [0.05366542546769739, 0.0]
    - [5.859765183307357e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1433847489226862e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05244818452866995, 0.12796653857267423]
  - [-0.05244818452866995, -0.12796653857267423]
  - [0.05366542546769739, 0.0]
  - [5.859765183307357e-07, 0.0]
  arclength: 1.4013237500000002
  newton_iterations: 2
- parameter: 6.216716745743108
  piece: 0
  frequency_hz: 6.21671674574
  initial_state: [0.8401717472684831, -0.46582720412733813, 6.871721659157797, 54.568203261385875]
  metrics:
    stroke_amplitude_deg: 49.0528681343101
    mean_lift_N: 0.008081976910121214
    mean_lift_gf: 0.8241322888163862
    mean_drag_N: 0.006211546926859634
    lift_to_drag: 1.3011214445106367
    lift_coefficient: 1.6488426214092817
    aero_power_W: 0.014852885580668211
    damping_power_W: 0.00032902329243005116
    input_power_W: 0.015181927448472644
    rotation_amplitude_deg: 65.1101682515484
    alpha_midstroke_deg: 29.894574042171783
    flip_phase_deg: -5.422376410002491
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.15309335774273117, 0.10173950323970497]
    - [-0.15309335774273117, -0.10173950323970497]
    - [0.01807181552861114, 0.0]
    - [9.696941400633637e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2235188479702926e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.15309335774273117, 0.10173950323970497]
  - [-0.15309335774273117, -0.10173950323970497]
  - [0.01807181552861114, 0.0]
  - [9.696941400633637e-07, 0.0]
  arclength: 1.4266737500000002
  newton_iterations: 5
- parameter: 6.224564036882672
  piece: 0
  frequency_hz: 6.22456403688
  initial_state: [0.8423934487510177, -0.4702435519640743, 6.955411521036337, 54.54914320077717]
  metrics:
    stroke_amplitude_deg: 49.195654538279705
    mean_lift_N: 0.00813725681813704
    mean_lift_gf: 0.8297692706619528
    mean_drag_N: 0.006253425778962078
    lift_to_drag: 1.3012478449032834
    lift_coefficient: 1.646338859860632
    aero_power_W: 0.014992997508299384
    damping_power_W: 0.0003330837250411178
    input_power_W: 0.015326140498674708
    rotation_amplitude_deg: 65.14946420830928
    alpha_midstroke_deg: 29.568192934214665
    flip_phase_deg: -5.488749008140252
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.22300521767265863, 0.072964654290283]
    - [-0.22300521767265863, -0.072964654290283]
    - [0.007144120403240409, 0.0]
    - [1.4167865646423744e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.866944467234359e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.22300521767265863, 0.072964654290283]
  - [-0.22300521767265863, -0.072964654290283]
  - [0.007144120403240409, 0.0]
  - [1.4167865646423744e-06, 0.0]
  arclength: 1.4596287500000003
  newton_iterations: 2
- parameter: 6.241563035792631
  piece: 0
  frequency_hz: 6.24156303579
  initial_state: [0.8468491957426842, -0.47857987629100956, 7.1048060549569065, 54.545593486243575]
  metrics:
    stroke_amplitude_deg: 49.477412195433466
    mean_lift_N: 0.00824526078494813
    mean_lift_gf: 0.8407826102642727
    mean_drag_N: 0.006324926450741642
    lift_to_drag: 1.3036137019397775
    lift_coefficient: 1.6402735884504014
    aero_power_W: 0.015248746682042322
    damping_power_W: 0.0003409495184634834
    input_power_W: 0.015589842246766851
    rotation_amplitude_deg: 65.21109569111614
    alpha_midstroke_deg: 28.93658049656856
    flip_phase_deg: -5.626137059846346
    flip_duration: 0.23825000000000002
    floquet_multipliers:
    - [-0.29874982086220464, 0.04029479316671661]
    - [-0.29874982086220464, -0.04029479316671661]
    - [0.002247033999523289, 0.0]
    - [2.1761488306841126e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.368039697499847e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.29874982086220464, 0.04029479316671661]
  - [-0.29874982086220464, -0.04029479316671661]
  - [0.002247033999523289, 0.0]
  - [2.1761488306841126e-06, 0.0]
  arclength: 1.5123567500000004
  newton_iterations: 2
- parameter: 6.2786827265187934
  piece: 0
  frequency_hz: 6.27868272652
  initial_state: [0.8559251196581577, -0.4947533709568001, 7.379950459523235, 54.56970620403085]
  metrics:
    stroke_amplitude_deg: 50.04410400050059
    mean_lift_N: 0.008462096436251345
    mean_lift_gf: 0.8628936931828244
    mean_drag_N: 0.006448233339769123
    lift_to_drag: 1.3123123792778764
    lift_coefficient: 1.6261014226701331
    aero_power_W: 0.01573088869501459
    damping_power_W: 0.000356437276606872
    input_power_W: 0.01608762842062145
    rotation_amplitude_deg: 65.30875563958558
    alpha_midstroke_deg: 27.71190416288818
    flip_phase_deg: -5.91457880453259
    flip_duration: 0.23425
    floquet_multipliers:
    - [-0.3631513976321593, 0.014832326791465036]
    - [-0.3631513976321593, -0.014832326791465036]
    - [0.0005689949181951685, 0.0]
    - [5.315618993722961e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8800098565267574e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.3631513976321593, 0.014832326791465036]
  - [-0.3631513976321593, -0.014832326791465036]
  - [0.0005689949181951685, 0.0]
  - [5.315618993722961e-06, 0.0]
  arclength: 1.5967215500000003
  newton_iterations: 2
- parameter: 6.315375724489067
  piece: 0
  frequency_hz: 6.31537572449
  initial_state: [0.8640095713354945, -0.5105610029196472, 7.6483000667004575, 54.42778255241108]
  metrics:
    stroke_amplitude_deg: 50.55539465829363
    mean_lift_N: 0.00866987739380643
    mean_lift_gf: 0.8840814542995242
    mean_drag_N: 0.006561207236131269
    lift_to_drag: 1.321384477244238
    lift_coefficient: 1.613586048377238
    aero_power_W: 0.016201093962460545
    damping_power_W: 0.0003700925829162474
    input_power_W: 0.01657161197155565
    rotation_amplitude_deg: 65.38270483699338
    alpha_midstroke_deg: 26.604528884668895
    flip_phase_deg: -6.203437682657398
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.3069798400042517, 0.04610808355197104]
    - [-0.3069798400042517, -0.04610808355197104]
    - [-4.707423082199046e-05, 3.358302899660912e-05]
    - [-4.707423082199046e-05, -3.358302899660912e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5671985295466647e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.3069798400042517, 0.04610808355197104]
  - [-0.3069798400042517, -0.04610808355197104]
  - [-4.707423082199046e-05, 3.358302899660912e-05]
  - [-4.707423082199046e-05, -3.358302899660912e-05]
  arclength: 1.6642133900000002
  newton_iterations: 3
- parameter: 6.326848484168511
  piece: 0
  frequency_hz: 6.32684848417
  initial_state: [0.8657175190507636, -0.5170771592490453, 7.763108208581181, 54.168156123633636]
  metrics:
    stroke_amplitude_deg: 50.678896257364336
    mean_lift_N: 0.008737956176193887
    mean_lift_gf: 0.891023558115553
    mean_drag_N: 0.006608313780025349
    lift_to_drag: 1.322267142127196
    lift_coefficient: 1.6124760386762893
    aero_power_W: 0.01639045922770515
    damping_power_W: 0.00037337340316431815
    input_power_W: 0.01676429167264541
    rotation_amplitude_deg: 65.40335806937405
    alpha_midstroke_deg: 26.27938620619046
    flip_phase_deg: -6.314787998232467
    flip_duration: 0.23425
    floquet_multipliers:
    - [-0.12900440072066527, 0.11343025066683264]
    - [-0.12900440072066527, -0.11343025066683264]
    - [0.005654522095082169, 0.0]
    - [2.329867034300331e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.73821158033267e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12900440072066527, 0.11343025066683264]
  - [-0.12900440072066527, -0.11343025066683264]
  - [0.005654522095082169, 0.0]
  - [2.329867034300331e-06, 0.0]
  arclength: 1.6861482380000001
  newton_iterations: 4
- parameter: 6.3378047201471555
  piece: 0
  frequency_hz: 6.33780472015
  initial_state: [0.8666476146758808, -0.5261430721415545, 7.91659486791436, 53.77599830081724]
  metrics:
    stroke_amplitude_deg: 50.7706033834492
    mean_lift_N: 0.008809904465192881
    mean_lift_gf: 0.8983602417943825
    mean_drag_N: 0.006669418921514469
    lift_to_drag: 1.3209403351127864
    lift_coefficient: 1.6142894676345914
    aero_power_W: 0.016625030443276005
    damping_power_W: 0.00037624237990034766
    input_power_W: 0.01700176507177993
    rotation_amplitude_deg: 65.42276711868004
    alpha_midstroke_deg: 25.974286558757544
    flip_phase_deg: -6.454409586524699
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.105170102101106, 0.10516784576692394]
    - [-0.105170102101106, -0.10516784576692394]
    - [0.0194820267295941, 0.0]
    - [8.84473456680782e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.895279410697591e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.105170102101106, 0.10516784576692394]
  - [-0.105170102101106, -0.10516784576692394]
  - [0.0194820267295941, 0.0]
  - [8.84473456680782e-07, 0.0]
  arclength: 1.7146635404000001
  newton_iterations: 5
- parameter: 6.353129353354335
  piece: 0
  frequency_hz: 6.35312935335
  initial_state: [0.8685964544161876, -0.5390518426089494, 8.126104105911452, 53.46376553025107]
  metrics:
    stroke_amplitude_deg: 50.93329889987907
    mean_lift_N: 0.00891386068844542
    mean_lift_gf: 0.9089608264234391
    mean_drag_N: 0.006749889935499522
    lift_to_drag: 1.3205934872456189
    lift_coefficient: 1.6150999581426504
    aero_power_W: 0.016937734773179457
    damping_power_W: 0.00038172080795903084
    input_power_W: 0.01732000032242689
    rotation_amplitude_deg: 65.45110620897279
    alpha_midstroke_deg: 25.523870825964607
    flip_phase_deg: -6.641487946632913
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.19182328072835092, 0.04822229540429563]
    - [-0.19182328072835092, -0.04822229540429563]
    - [0.005791548457953656, 0.0]
    - [1.5267023242589622e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.145157495729054e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.19182328072835092, 0.04822229540429563]
  - [-0.19182328072835092, -0.04822229540429563]
  - [0.005791548457953656, 0.0]
  - [1.5267023242589622e-06, 0.0]
  arclength: 1.75173343352
  newton_iterations: 8
- parameter: 6.361281699034595
  piece: 0
  frequency_hz: 6.36128169903
  initial_state: [0.8698886223868763, -0.5454742446146863, 8.230141732193085, 53.374662387816784]
  metrics:
    stroke_amplitude_deg: 51.03185528098574
    mean_lift_N: 0.00896922800919286
    mean_lift_gf: 0.9146067218869705
    mean_drag_N: 0.006789037500413779
    lift_to_drag: 1.3211339617208184
    lift_coefficient: 1.614714199808631
    aero_power_W: 0.017093068333165783
    damping_power_W: 0.00038500987415881165
    input_power_W: 0.017478644714886842
    rotation_amplitude_deg: 65.46672505463775
    alpha_midstroke_deg: 25.30602153529606
    flip_phase_deg: -6.73180349753733
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21730780074219097, 0.02660166576336198]
    - [-0.21730780074219097, -0.02660166576336198]
    - [0.0034874583545310587, 0.0]
    - [2.1003158193326154e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.241141241148094e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.21730780074219097, 0.02660166576336198]
  - [-0.21730780074219097, -0.02660166576336198]
  - [0.0034874583545310587, 0.0]
  - [2.1003158193326154e-06, 0.0]
  arclength: 1.7739753693920002
  newton_iterations: 4
- parameter: 6.372606960774515
  piece: 0
  frequency_hz: 6.37260696077
  initial_state: [0.8718571423281859, -0.5541757157273167, 8.373287558424382, 53.291389258402766]
  metrics:
    stroke_amplitude_deg: 51.17825276166732
    mean_lift_N: 0.009047352343493591
    mean_lift_gf: 0.9225731869184268
    mean_drag_N: 0.006842794362311205
    lift_to_drag: 1.322172180611574
    lift_coefficient: 1.613722662712602
    aero_power_W: 0.017307610727510865
    damping_power_W: 0.0003899315382298832
    input_power_W: 0.017697488807801642
    rotation_amplitude_deg: 65.48753210034033
    alpha_midstroke_deg: 25.097999484018636
    flip_phase_deg: -6.850616285816449
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.24283164113712452, 0.00316475814637166]
    - [-0.24283164113712452, -0.00316475814637166]
    - [0.0019014446610130546, 0.0]
    - [2.784831398142635e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.020651104034702e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.24283164113712452, 0.00316475814637166]
  - [-0.24283164113712452, -0.00316475814637166]
  - [0.0019014446610130546, 0.0]
  - [2.784831398142635e-06, 0.0]
  arclength: 1.8028898860256002
  newton_iterations: 6
- parameter: 6.384718927657529
  piece: 0
  frequency_hz: 6.38471892766
  initial_state: [0.8741191534553583, -0.5628023463264598, 8.516512348804454, 53.25271510053283]
  metrics:
    stroke_amplitude_deg: 51.34067067055309
    mean_lift_N: 0.009129801055506497
    mean_lift_gf: 0.9309806157562976
    mean_drag_N: 0.006895339546843201
    lift_to_drag: 1.3240538763150929
    lift_coefficient: 1.6120081884453208
    aero_power_W: 0.017523114732947574
    damping_power_W: 0.0003952289388525099
    input_power_W: 0.017918289270035623
    rotation_amplitude_deg: 65.50892745545471
    alpha_midstroke_deg: 25.048696374018437
    flip_phase_deg: -6.966931701932886
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.26162122962836065, 0.016942094247902783]
    - [-0.26162122962836065, -0.016942094247902783]
    - [0.0011324611846802047, 0.0]
    - [3.879522588502561e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0361025899740155e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.26162122962836065, 0.016942094247902783]
  - [-0.26162122962836065, -0.016942094247902783]
  - [0.0011324611846802047, 0.0]
  - [3.879522588502561e-06, 0.0]
  arclength: 1.8318044026592002
  newton_iterations: 2
- parameter: 6.405858848241264
  piece: 0
  frequency_hz: 6.40585884824
  initial_state: [0.8783370917339911, -0.5769183377629639, 8.75724570400833, 53.24697196808479]
  metrics:
    stroke_amplitude_deg: 51.636659622851255
    mean_lift_N: 0.009274101234990355
    mean_lift_gf: 0.9456951390118292
    mean_drag_N: 0.006982225052917478
    lift_to_drag: 1.328244386954447
    lift_coefficient: 1.6081012658606235
    aero_power_W: 0.01788778769502944
    damping_power_W: 0.0004047159034950018
    input_power_W: 0.01829244600362985
    rotation_amplitude_deg: 65.5462496039163
    alpha_midstroke_deg: 25.005617795656203
    flip_phase_deg: -7.152364310829703
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.28650630451641523, 0.04521513674500873]
    - [-0.28650630451641523, -0.04521513674500873]
    - [0.0004995519802114683, 0.0]
    - [6.656746276873317e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.1485616838261327e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.28650630451641523, 0.04521513674500873]
  - [-0.28650630451641523, -0.04521513674500873]
  - [0.0004995519802114683, 0.0]
  - [6.656746276873317e-06, 0.0]
  arclength: 1.8780676292729601
  newton_iterations: 2
- parameter: 6.443645991116872
  piece: 0
  frequency_hz: 6.44364599112
  initial_state: [0.8864675620014317, -0.5997709354310264, 9.16829340020583, 53.33652232875705]
  metrics:
    stroke_amplitude_deg: 52.19354924749945
    mean_lift_N: 0.009533793845734368
    mean_lift_gf: 0.9721764155684529
    mean_drag_N: 0.007126982680585535
    lift_to_drag: 1.337704085026778
    lift_coefficient: 1.5991209812247273
    aero_power_W: 0.018518468827267254
    damping_power_W: 0.00042204794894462177
    input_power_W: 0.01894044984250013
    rotation_amplitude_deg: 65.60743475625846
    alpha_midstroke_deg: 24.982611991585966
    flip_phase_deg: -7.441608646791333
    flip_duration: 0.226
    floquet_multipliers:
    - [-0.3157796667368434, 0.08591583968165104]
    - [-0.3157796667368434, -0.08591583968165104]
    - [0.00011438710838983964, 0.0]
    - [1.9911394954115263e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.533902959145109e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.3157796667368434, 0.08591583968165104]
  - [-0.3157796667368434, -0.08591583968165104]
  - [0.00011438710838983964, 0.0]
  - [1.9911394954115263e-05, 0.0]
  arclength: 1.952088791854976
  newton_iterations: 2
- parameter: 6.512534465369674
  piece: 0
  frequency_hz: 6.51253446537
  initial_state: [0.9025882668133507, -0.6355958665062712, 9.882070232876083, 53.57987220200951]
  metrics:
    stroke_amplitude_deg: 53.271743115284515
    mean_lift_N: 0.010013989885027807
    mean_lift_gf: 1.0211427842359835
    mean_drag_N: 0.0073692396780583105
    lift_to_drag: 1.3588905127952564
    lift_coefficient: 1.578431847330887
    aero_power_W: 0.019639710280085484
    damping_power_W: 0.0004539881181060065
    input_power_W: 0.0200936104161377
    rotation_amplitude_deg: 65.71068077557707
    alpha_midstroke_deg: 24.910807451721382
    flip_phase_deg: -7.876026525497127
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.34667116537302456, 0.14469095004817703]
    - [-0.34667116537302456, -0.14469095004817703]
    - [-3.7251635344849547e-06, 3.656024653559344e-05]
    - [-3.7251635344849547e-06, -3.656024653559344e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3786085212963105e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.34667116537302456, 0.14469095004817703]
  - [-0.34667116537302456, -0.14469095004817703]
  - [-3.7251635344849547e-06, 3.656024653559344e-05]
  - [-3.7251635344849547e-06, -3.656024653559344e-05]
  arclength: 2.070522651986202
  newton_iterations: 2
- parameter: 6.57363682096728
  piece: 0
  frequency_hz: 6.57363682097
  initial_state: [0.9177990521618404, -0.6625255124124964, 10.496610997675722, 53.68988362312995]
  metrics:
    stroke_amplitude_deg: 54.27442799111316
    mean_lift_N: 0.010448206686913656
    mean_lift_gf: 1.065420575519026
    mean_drag_N: 0.007571563823776883
    lift_to_drag: 1.3799271762199625
    lift_coefficient: 1.5572287140338943
    aero_power_W: 0.020635996251756616
    damping_power_W: 0.0004820266523185748
    input_power_W: 0.02111791751625341
    rotation_amplitude_deg: 65.79456953071725
    alpha_midstroke_deg: 24.888990878851576
    flip_phase_deg: -8.196913114270517
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.35713648309141344, 0.18302872134890158]
    - [-0.35713648309141344, -0.18302872134890158]
    - [-1.8515650391045126e-05, 2.5023703752752096e-05]
    - [-1.8515650391045126e-05, -2.5023703752752096e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.990445752898997e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35713648309141344, 0.18302872134890158]
  - [-0.35713648309141344, -0.18302872134890158]
  - [-1.8515650391045126e-05, 2.5023703752752096e-05]
  - [-1.8515650391045126e-05, -2.5023703752752096e-05]
  arclength: 2.1652697400911824
  newton_iterations: 2
- parameter: 6.62987193987648
  piece: 0
  frequency_hz: 6.62987193988
  initial_state: [0.9299356469292193, -0.679909465615866, 11.058416132602842, 52.83947282964393]
  metrics:
    stroke_amplitude_deg: 55.10026301096936
    mean_lift_N: 0.010849905749853565
    mean_lift_gf: 1.1063824802408126
    mean_drag_N: 0.007772706838056113
    lift_to_drag: 1.3958979768452238
    lift_coefficient: 1.5424848720229636
    aero_power_W: 0.021633185784794836
    damping_power_W: 0.0005019557292926346
    input_power_W: 0.022135023142494253
    rotation_amplitude_deg: 65.8589462980672
    alpha_midstroke_deg: 28.28882727019826
    flip_phase_deg: -8.4293262315152
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.1939250869692771, 0.02194048460555927]
    - [-0.1939250869692771, -0.02194048460555927]
    - [0.0009266017295958555, 0.0]
    - [3.7775687479361403e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.347705871183894e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1939250869692771, 0.02194048460555927]
  - [-0.1939250869692771, -0.02194048460555927]
  - [0.0009266017295958555, 0.0]
  - [3.7775687479361403e-06, 0.0]
  arclength: 2.241067410575167
  newton_iterations: 6
- parameter: 6.652753729335157
  piece: 0
  frequency_hz: 6.65275372934
  initial_state: [0.9316566051075926, -0.6879060135418066, 11.344726048494664, 51.44451641773862]
  metrics:
    stroke_amplitude_deg: 55.28565187876745
    mean_lift_N: 0.011016088359106436
    mean_lift_gf: 1.1233283903378255
    mean_drag_N: 0.007890572956676795
    lift_to_drag: 1.396107534850801
    lift_coefficient: 1.5449421362120679
    aero_power_W: 0.02217207574263923
    damping_power_W: 0.0005051366448948094
    input_power_W: 0.022677093635363122
    rotation_amplitude_deg: 65.87822525582718
    alpha_midstroke_deg: 28.351983561352593
    flip_phase_deg: -8.584330747192684
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.20886013768939188, 0.03454593377300434]
    - [-0.20886013768939188, -0.03454593377300434]
    - [0.0004281310895685047, 0.0]
    - [6.536303757324707e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.236657431838481e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.20886013768939188, 0.03454593377300434]
  - [-0.20886013768939188, -0.03454593377300434]
  - [0.0004281310895685047, 0.0]
  - [6.536303757324707e-06, 0.0]
  arclength: 2.278966245817159
  newton_iterations: 9
- parameter: 6.6645735046799
  piece: 0
  frequency_hz: 6.66457350468
  initial_state: [0.9331739285715285, -0.6946399593523354, 11.50615419917018, 50.96623862746883]
  metrics:
    stroke_amplitude_deg: 55.419391288685624
    mean_lift_N: 0.011106927179241477
    mean_lift_gf: 1.1325913721037741
    mean_drag_N: 0.007949100552670521
    lift_to_drag: 1.3972558411668443
    lift_coefficient: 1.5446790934226675
    aero_power_W: 0.022448000459945504
    damping_power_W: 0.0005088355077647431
    input_power_W: 0.022956719253500305
    rotation_amplitude_deg: 65.89098449037968
    alpha_midstroke_deg: 28.377173054273413
    flip_phase_deg: -8.68906434891388
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.23283134696590882, 0.07343367032544505]
    - [-0.23283134696590882, -0.07343367032544505]
    - [0.00012405136617198704, 0.0]
    - [1.6042467484354097e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.084097978212949e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.23283134696590882, 0.07343367032544505]
  - [-0.23283134696590882, -0.07343367032544505]
  - [0.00012405136617198704, 0.0]
  - [1.6042467484354097e-05, 0.0]
  arclength: 2.3017055469623546
  newton_iterations: 4
- parameter: 6.680603314371403
  piece: 0
  frequency_hz: 6.68060331437
  initial_state: [0.9356825916787682, -0.7047275721321349, 11.72954095998369, 50.483637704927766]
  metrics:
    stroke_amplitude_deg: 55.62645373349279
    mean_lift_N: 0.011233508632933067
    mean_lift_gf: 1.145499088162937
    mean_drag_N: 0.00802604812431886
    lift_to_drag: 1.399631357666001
    lift_coefficient: 1.5432414422986265
    aero_power_W: 0.022818124996089612
    damping_power_W: 0.0005150294890659618
    input_power_W: 0.023333049095409158
    rotation_amplitude_deg: 65.91230767483412
    alpha_midstroke_deg: 28.390617772057347
    flip_phase_deg: -8.83398009895213
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24775484722250984, 0.11140292007158678]
    - [-0.24775484722250984, -0.11140292007158678]
    - [4.276012058423026e-06, 3.847650405467099e-05]
    - [4.276012058423026e-06, -3.847650405467099e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.516758439298931e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.24775484722250984, 0.11140292007158678]
  - [-0.24775484722250984, -0.11140292007158678]
  - [4.276012058423026e-06, 3.847650405467099e-05]
  - [4.276012058423026e-06, -3.847650405467099e-05]
  arclength: 2.3312666384511087
  newton_iterations: 4
- parameter: 6.702517310324443
  piece: 0
  frequency_hz: 6.70251731032
  initial_state: [0.9396684314986142, -0.7191257863132525, 12.035133672269586, 50.030585951882756]
  metrics:
    stroke_amplitude_deg: 55.93992262511414
    mean_lift_N: 0.01141016790667126
    mean_lift_gf: 1.1635133207233113
    mean_drag_N: 0.00812560179701164
    lift_to_drag: 1.4042243506034946
    lift_coefficient: 1.5398733229826291
    aero_power_W: 0.02331251872311697
    damping_power_W: 0.0005246605711591002
    input_power_W: 0.023838424016692165
    rotation_amplitude_deg: 65.94153087207516
    alpha_midstroke_deg: 28.361752910051905
    flip_phase_deg: -9.027211137610058
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.25821145214053076, 0.15206879194578973]
    - [-0.25821145214053076, -0.15206879194578973]
    - [-2.7864252751392992e-05, 1.971612221686926e-05]
    - [-2.7864252751392992e-05, -1.971612221686926e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.221496250019511e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.25821145214053076, 0.15206879194578973]
  - [-0.25821145214053076, -0.15206879194578973]
  - [-2.7864252751392992e-05, 1.971612221686926e-05]
  - [-2.7864252751392992e-05, -1.971612221686926e-05]
  arclength: 2.3696960573864887
  newton_iterations: 7
- parameter: 6.714484165512344
  piece: 0
  frequency_hz: 6.71448416551
  initial_state: [0.9420389612833813, -0.7271424774905897, 12.206092818914337, 49.84274997228566]
  metrics:
    stroke_amplitude_deg: 56.122962191016306
    mean_lift_N: 0.011509482875066243
    mean_lift_gf: 1.1736406290696868
    mean_drag_N: 0.008180170030173179
    lift_to_drag: 1.406998000360951
    lift_coefficient: 1.5376656186370556
    aero_power_W: 0.023587408761325018
    damping_power_W: 0.0005304280787008889
    input_power_W: 0.02411909232508305
    rotation_amplitude_deg: 65.95629499755287
    alpha_midstroke_deg: 28.32954697044866
    flip_phase_deg: -9.128161811134746
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.26098519473234855, 0.16924176471930494]
    - [-0.26098519473234855, -0.16924176471930494]
    - [-3.1239869478297375e-05, 6.576268825648857e-06]
    - [-3.1239869478297375e-05, -6.576268825648857e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2053578145510095e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.26098519473234855, 0.16924176471930494]
  - [-0.26098519473234855, -0.16924176471930494]
  - [-3.1239869478297375e-05, 6.576268825648857e-06]
  - [-3.1239869478297375e-05, -6.576268825648857e-06]
  arclength: 2.392753708747717
  newton_iterations: 2
- parameter: 6.734437561626839
  piece: 0
  frequency_hz: 6.73443756163
  initial_state: [0.9462371835421733, -0.7404362339311087, 12.492734988100326, 49.60538274020448]
  metrics:
    stroke_amplitude_deg: 56.4422432545848
    mean_lift_N: 0.01167786366568556
    mean_lift_gf: 1.1908106912845426
    mean_drag_N: 0.008269617129922562
    lift_to_drag: 1.4121407898596285
    lift_coefficient: 1.5334329047503208
    aero_power_W: 0.024046600129221534
    damping_power_W: 0.0005405032163931394
    input_power_W: 0.024588374376555935
    rotation_amplitude_deg: 65.98301165312903
    alpha_midstroke_deg: 28.24322122803216
    flip_phase_deg: -9.287949291006086
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.2622168259133407, 0.1944152743871734]
    - [-0.2622168259133407, -0.1944152743871734]
    - [-2.6752402209559587e-05, 1.2168036289708812e-05]
    - [-2.6752402209559587e-05, -1.2168036289708812e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.169235354061291e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2622168259133407, 0.1944152743871734]
  - [-0.2622168259133407, -0.1944152743871734]
  - [-2.6752402209559587e-05, 1.2168036289708812e-05]
  - [-2.6752402209559587e-05, -1.2168036289708812e-05]
  arclength: 2.4296459509256816
  newton_iterations: 2
- parameter: 6.768174194434339
  piece: 0
  frequency_hz: 6.76817419443
  initial_state: [0.9539071533134125, -0.7622811443990233, 12.980573093891497, 49.360467011134446]
  metrics:
    stroke_amplitude_deg: 57.01468247561605
    mean_lift_N: 0.011969555702645287
    mean_lift_gf: 1.2205550012129818
    mean_drag_N: 0.00841740883912447
    lift_to_drag: 1.422000039609611
    lift_coefficient: 1.5250150365677302
    aero_power_W: 0.02482779164421659
    damping_power_W: 0.0005584239856510713
    input_power_W: 0.02538750705010864
    rotation_amplitude_deg: 66.02892788292898
    alpha_midstroke_deg: 27.995640744555256
    flip_phase_deg: -9.532400902760273
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.26046840685842515, 0.23001642928816157]
    - [-0.26046840685842515, -0.23001642928816157]
    - [1.5104346968710347e-06, 2.6348817681703074e-05]
    - [1.5104346968710347e-06, -2.6348817681703074e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.086833608466067e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.26046840685842515, 0.23001642928816157]
  - [-0.26046840685842515, -0.23001642928816157]
  - [1.5104346968710347e-06, 2.6348817681703074e-05]
  - [1.5104346968710347e-06, -2.6348817681703074e-05]
  arclength: 2.4886735384104255
  newton_iterations: 2
- parameter: 6.826284299649102
  piece: 0
  frequency_hz: 6.82628429965
  initial_state: [0.9683762879784452, -0.7966367386942901, 13.825768188586169, 49.193656794012625]
  metrics:
    stroke_amplitude_deg: 58.07217783433062
    mean_lift_N: 0.012489444240654865
    mean_lift_gf: 1.2735688783279575
    mean_drag_N: 0.00866396903837247
    lift_to_drag: 1.441538420248211
    lift_coefficient: 1.5078242179577899
    aero_power_W: 0.02619639593851902
    damping_power_W: 0.0005904755720098102
    input_power_W: 0.0267881843279704
    rotation_amplitude_deg: 66.10588597674328
    alpha_midstroke_deg: 27.255256143988255
    flip_phase_deg: -9.876269994415091
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [-0.2523087154176923, 0.27582425871309985]
    - [-0.2523087154176923, -0.27582425871309985]
    - [0.000173957380859942, 0.0]
    - [2.8478360742397047e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.900733194519828e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2523087154176923, 0.27582425871309985]
  - [-0.2523087154176923, -0.27582425871309985]
  - [0.000173957380859942, 0.0]
  - [2.8478360742397047e-06, 0.0]
  arclength: 2.5831176783860155
  newton_iterations: 2
- parameter: 6.879977264179699
  piece: 0
  frequency_hz: 6.87997726418
  initial_state: [0.9811319239371294, -0.8169242455532755, 14.574021508631933, 48.62444383019586]
  metrics:
    stroke_amplitude_deg: 59.009459128917634
    mean_lift_N: 0.012977479091964629
    mean_lift_gf: 1.3233345833658414
    mean_drag_N: 0.008896366503079229
    lift_to_drag: 1.458739260289337
    lift_coefficient: 1.4937765415508373
    aero_power_W: 0.027509800455747146
    damping_power_W: 0.0006151702063656691
    input_power_W: 0.02812628589974387
    rotation_amplitude_deg: 66.16566344634792
    alpha_midstroke_deg: 26.24681883383677
    flip_phase_deg: -10.053189811215637
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.25353889777388705, 0.1409320786118567]
    - [-0.25353889777388705, -0.1409320786118567]
    - [0.0011668343931649436, 0.0]
    - [5.765058034879547e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.676186666607299e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.25353889777388705, 0.1409320786118567]
  - [-0.25353889777388705, -0.1409320786118567]
  - [0.0011668343931649436, 0.0]
  - [5.765058034879547e-07, 0.0]
  arclength: 2.6586729903664876
  newton_iterations: 4
- parameter: 6.888037955447095
  piece: 0
  frequency_hz: 6.88803795545
  initial_state: [0.9818360978154465, -0.8155107103441553, 14.666638449282626, 48.111872090923704]
  metrics:
    stroke_amplitude_deg: 59.080860309230424
    mean_lift_N: 0.01304551761659354
    mean_lift_gf: 1.3302725820329613
    mean_drag_N: 0.00893945850813129
    lift_to_drag: 1.4593185487384273
    lift_coefficient: 1.4944768851264536
    aero_power_W: 0.027725614230221053
    damping_power_W: 0.000615395723010153
    input_power_W: 0.02834232163799603
    rotation_amplitude_deg: 66.17005256582182
    alpha_midstroke_deg: 26.108153681430945
    flip_phase_deg: -10.046982007907964
    flip_duration: 0.18312500000000004
    floquet_multipliers:
    - [-0.2019020441967942, 0.03370236410388123]
    - [-0.2019020441967942, -0.03370236410388123]
    - [0.0008092805097467846, 0.0]
    - [1.7361457441926766e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.62800747792874e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2019020441967942, 0.03370236410388123]
  - [-0.2019020441967942, -0.03370236410388123]
  - [0.0008092805097467846, 0.0]
  - [1.7361457441926766e-06, 0.0]
  arclength: 2.6709507285633145
  newton_iterations: 4
- parameter: 6.8971521397611655
  piece: 0
  frequency_hz: 6.89715213976
  initial_state: [0.9823182432935684, -0.8147291239502513, 14.778879884067585, 47.393648477665245]
  metrics:
    stroke_amplitude_deg: 59.148588547489105
    mean_lift_N: 0.013122180269470507
    mean_lift_gf: 1.3380899970398155
    mean_drag_N: 0.00899119664083673
    lift_to_drag: 1.459447590087335
    lift_coefficient: 1.495857378000588
    aero_power_W: 0.02798318113476876
    damping_power_W: 0.0006154978893304095
    input_power_W: 0.028599988461291477
    rotation_amplitude_deg: 66.1745935120922
    alpha_midstroke_deg: 25.93680520108613
    flip_phase_deg: -10.062220735527822
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [-0.18780599527935873, 0.058742741647678544]
    - [-0.18780599527935873, -0.058742741647678544]
    - [5.586634108460983e-06, 3.848436787095062e-05]
    - [5.586634108460983e-06, -3.848436787095062e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5784535685333684e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.18780599527935873, 0.058742741647678544]
  - [-0.18780599527935873, -0.058742741647678544]
  - [5.586634108460983e-06, 3.848436787095062e-05]
  - [5.586634108460983e-06, -3.848436787095062e-05]
  arclength: 2.6869117882191893
  newton_iterations: 4
- parameter: 6.909411904810923
  piece: 0
  frequency_hz: 6.90941190481
  initial_state: [0.9834181996316887, -0.8173249837204308, 14.95267645904605, 46.56223648163226]
  metrics:
    stroke_amplitude_deg: 59.27209436921793
    mean_lift_N: 0.013230070221742813
    mean_lift_gf: 1.3490917103947642
    mean_drag_N: 0.009059415666630233
    lift_to_drag: 1.4603668391632492
    lift_coefficient: 1.4965526701474967
    aero_power_W: 0.02833804211156151
    damping_power_W: 0.00061776149011411
    input_power_W: 0.028957114952553015
    rotation_amplitude_deg: 66.1838597294056
    alpha_midstroke_deg: 25.727411323462697
    flip_phase_deg: -10.125368719833006
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.20146877084671272, 0.12377524189813449]
    - [-0.20146877084671272, -0.12377524189813449]
    - [0.0005154511501173688, 0.0]
    - [1.984206120526143e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5285964418161004e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.20146877084671272, 0.12377524189813449]
  - [-0.20146877084671272, -0.12377524189813449]
  - [0.0005154511501173688, 0.0]
  - [1.984206120526143e-06, 0.0]
  arclength: 2.7076611657718264
  newton_iterations: 4
- parameter: 6.925773303647602
  piece: 0
  frequency_hz: 6.92577330365
  initial_state: [0.9855618822180804, -0.8243464489061734, 15.20754493498978, 45.68899557218513]
  metrics:
    stroke_amplitude_deg: 59.48123567415397
    mean_lift_N: 0.013380833850057897
    mean_lift_gf: 1.364465322006791
    mean_drag_N: 0.009147810181963388
    lift_to_drag: 1.462736281568315
    lift_coefficient: 1.4958885609511676
    aero_power_W: 0.028817872561445412
    damping_power_W: 0.0006232819800615268
    input_power_W: 0.029442473637876807
    rotation_amplitude_deg: 66.20227514283972
    alpha_midstroke_deg: 25.452242780036688
    flip_phase_deg: -10.24189004291542
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.2041861109358131, 0.17361532254721512]
    - [-0.2041861109358131, -0.17361532254721512]
    - [0.0005763098050392831, 0.0]
    - [1.2723139447650311e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.480249812200276e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2041861109358131, 0.17361532254721512]
  - [-0.2041861109358131, -0.17361532254721512]
  - [0.0005763098050392831, 0.0]
  - [1.2723139447650311e-06, 0.0]
  arclength: 2.7346353565902546
  newton_iterations: 4
- parameter: 6.947393259005826
  piece: 0
  frequency_hz: 6.94739325901
  initial_state: [0.9891005927621597, -0.8365010900399843, 15.565961485339626, 44.79845957467627]
  metrics:
    stroke_amplitude_deg: 59.80322795224935
    mean_lift_N: 0.013588361224779735
    mean_lift_gf: 1.3856272248708514
    mean_drag_N: 0.009262080017736842
    lift_to_drag: 1.4670960733180973
    lift_coefficient: 1.4934360697963194
    aero_power_W: 0.029461005384926322
    damping_power_W: 0.0006329395280896775
    input_power_W: 0.030095266356704634
    rotation_amplitude_deg: 66.2260661289613
    alpha_midstroke_deg: 25.1297055983574
    flip_phase_deg: -10.413600143688631
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.1999745861694328, 0.21422649065943367]
    - [-0.1999745861694328, -0.21422649065943367]
    - [0.00039197310883438285, 0.0]
    - [1.432140556692973e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3908688927081656e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1999745861694328, 0.21422649065943367]
  - [-0.1999745861694328, -0.21422649065943367]
  - [0.00039197310883438285, 0.0]
  - [1.432140556692973e-06, 0.0]
  arclength: 2.7697018046542112
  newton_iterations: 4
- parameter: 6.975973432315701
  piece: 0
  frequency_hz: 6.97597343232
  initial_state: [0.994612518294419, -0.8549840740467418, 16.068336716231617, 43.918821685794924]
  metrics:
    stroke_amplitude_deg: 60.28497848563483
    mean_lift_N: 0.013875976509533932
    mean_lift_gf: 1.4149558217672633
    mean_drag_N: 0.009413010151626454
    lift_to_drag: 1.4741274349030986
    lift_coefficient: 1.488498052369308
    aero_power_W: 0.03033838438748021
    damping_power_W: 0.0006484143571634991
    input_power_W: 0.030986053611365624
    rotation_amplitude_deg: 66.26336668417439
    alpha_midstroke_deg: 25.072539447996693
    flip_phase_deg: -10.64326064424214
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.19043545378028326, 0.2521151276168141]
    - [-0.19043545378028326, -0.2521151276168141]
    - [0.00012597295435418944, 0.0]
    - [3.3985118048351603e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.404737587532305e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.19043545378028326, 0.2521151276168141]
  - [-0.19043545378028326, -0.2521151276168141]
  - [0.00012597295435418944, 0.0]
  - [3.3985118048351603e-06, 0.0]
  arclength: 2.815288187137355
  newton_iterations: 6
- parameter: 7.001560458476659
  piece: 0
  frequency_hz: 7.00156045848
  initial_state: [1.0000763104262085, -0.8721059729940939, 16.527185375965484, 43.34936147544444]
  metrics:
    stroke_amplitude_deg: 60.74851593755338
    mean_lift_N: 0.01414075545495758
    mean_lift_gf: 1.4419557601176325
    mean_drag_N: 0.009544195449211958
    lift_to_drag: 1.481607908199863
    lift_coefficient: 1.482941950082218
    aero_power_W: 0.031129338202403305
    damping_power_W: 0.0006633620540369847
    input_power_W: 0.03179192532529627
    rotation_amplitude_deg: 66.2971979648312
    alpha_midstroke_deg: 25.029557878975027
    flip_phase_deg: -10.8355498694186
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.18055851678355314, 0.27713663204271854]
    - [-0.18055851678355314, -0.27713663204271854]
    - [-3.0247295196948208e-06, 1.8550820203360644e-05]
    - [-3.0247295196948208e-06, -1.8550820203360644e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.437509323808343e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.18055851678355314, 0.27713663204271854]
  - [-0.18055851678355314, -0.27713663204271854]
  - [-3.0247295196948208e-06, 1.8550820203360644e-05]
  - [-3.0247295196948208e-06, -1.8550820203360644e-05]
  arclength: 2.860874569620499
  newton_iterations: 2
- parameter: 7.044904212326173
  piece: 0
  frequency_hz: 7.04490421233
  initial_state: [1.0102137731615488, -0.9006712200294477, 17.32519007715887, 42.71585578970973]
  metrics:
    stroke_amplitude_deg: 61.5902099680611
    mean_lift_N: 0.014605683225445398
    mean_lift_gf: 1.4893651986606433
    mean_drag_N: 0.009764262956862604
    lift_to_drag: 1.4958305905905682
    lift_coefficient: 1.4718409915508661
    aero_power_W: 0.03250321240450808
    damping_power_W: 0.0006902576817260629
    input_power_W: 0.03319264039970188
    rotation_amplitude_deg: 66.35578195912784
    alpha_midstroke_deg: 24.988632067765135
    flip_phase_deg: -11.118097524737456
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [-0.16405155585452108, 0.30818933746789096]
    - [-0.16405155585452108, -0.30818933746789096]
    - [1.389562779077711e-05, 8.995389471659633e-06]
    - [1.389562779077711e-05, -8.995389471659633e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.499609920383094e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.16405155585452108, 0.30818933746789096]
  - [-0.16405155585452108, -0.30818933746789096]
  - [1.389562779077711e-05, 8.995389471659633e-06]
  - [1.389562779077711e-05, -8.995389471659633e-06]
  arclength: 2.933812781593529
  newton_iterations: 2
- parameter: 7.082830747719621
  piece: 0
  frequency_hz: 7.08283074772
  initial_state: [1.0193286268717028, -0.9211095837208629, 18.020892689707498, 42.33146692977431]
  metrics:
    stroke_amplitude_deg: 62.33997004861727
    mean_lift_N: 0.015023405758641944
    mean_lift_gf: 1.5319610426233163
    mean_drag_N: 0.009958355950598631
    lift_to_drag: 1.5086230933268494
    lift_coefficient: 1.4619551910196007
    aero_power_W: 0.03373619047223831
    damping_power_W: 0.0007126340583404959
    input_power_W: 0.03444794370514912
    rotation_amplitude_deg: 66.40121062479744
    alpha_midstroke_deg: 24.937751665596295
    flip_phase_deg: -11.284055933278813
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.1690887665512138, 0.2975564981248312]
    - [-0.1690887665512138, -0.2975564981248312]
    - [0.0010203919713015336, 0.0]
    - [2.393594981486881e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.556975351632084e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1690887665512138, 0.2975564981248312]
  - [-0.1690887665512138, -0.2975564981248312]
  - [0.0010203919713015336, 0.0]
  - [2.393594981486881e-07, 0.0]
  arclength: 2.9921633511719534
  newton_iterations: 2
- parameter: 7.10168527423732
  piece: 0
  frequency_hz: 7.10168527424
  initial_state: [1.0221858862854818, -0.9206364511074814, 18.30855206979252, 41.73539970138601]
  metrics:
    stroke_amplitude_deg: 62.60270552700932
    mean_lift_N: 0.015220545854461583
    mean_lift_gf: 1.5520637378168471
    mean_drag_N: 0.01006544550967001
    lift_to_drag: 1.5121581891073772
    lift_coefficient: 1.4609446087006983
    aero_power_W: 0.03434822191849042
    damping_power_W: 0.000717070900611686
    input_power_W: 0.035064387267423856
    rotation_amplitude_deg: 66.41603753024651
    alpha_midstroke_deg: 24.974270896092516
    flip_phase_deg: -11.261988151774718
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.2146315817574653, 0.1263524517893124]
    - [-0.2146315817574653, -0.1263524517893124]
    - [0.008206679796849721, 0.0]
    - [5.215590546968076e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5825395759641232e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2146315817574653, 0.1263524517893124]
  - [-0.2146315817574653, -0.1263524517893124]
  - [0.008206679796849721, 0.0]
  - [5.215590546968076e-08, 0.0]
  arclength: 3.015503579003323
  newton_iterations: 4
- parameter: 7.110990149810995
  piece: 0
  frequency_hz: 7.11099014981
  initial_state: [1.0226536589208641, -0.9174367095635032, 18.43239838477368, 41.061901346812014]
  metrics:
    stroke_amplitude_deg: 62.67794376897334
    mean_lift_N: 0.01531140689231835
    mean_lift_gf: 1.5613289851599017
    mean_drag_N: 0.010123666499115743
    lift_to_drag: 1.5124369114347784
    lift_coefficient: 1.4623052323256918
    aero_power_W: 0.03465704355897638
    damping_power_W: 0.0007167922394162315
    input_power_W: 0.03537291936402842
    rotation_amplitude_deg: 66.41958158778776
    alpha_midstroke_deg: 24.93903282108747
    flip_phase_deg: -11.245521345343482
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18795905159671072, 0.11670712871007206]
    - [-0.18795905159671072, -0.11670712871007206]
    - [0.0017196151077700406, 0.0]
    - [3.172542031962947e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5907795586693762e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.18795905159671072, 0.11670712871007206]
  - [-0.18795905159671072, -0.11670712871007206]
  - [0.0017196151077700406, 0.0]
  - [3.172542031962947e-07, 0.0]
  arclength: 3.030674727093713
  newton_iterations: 4
- parameter: 7.1234668223692115
  piece: 0
  frequency_hz: 7.12346682237
  initial_state: [1.02363170459694, -0.9174069798810746, 18.62607588027242, 40.14557483111918]
  metrics:
    stroke_amplitude_deg: 62.810157809055056
    mean_lift_N: 0.015438104206405817
    mean_lift_gf: 1.5742485156914765
    mean_drag_N: 0.010200350896356259
    lift_to_drag: 1.5134875616799197
    lift_coefficient: 1.4630661360012787
    aero_power_W: 0.03508962960043133
    damping_power_W: 0.0007188139303752648
    input_power_W: 0.0358075128312864
    rotation_amplitude_deg: 66.42856779059
    alpha_midstroke_deg: 24.943743261785162
    flip_phase_deg: -11.280817542748029
    flip_duration: 0.17525000000000002
    floquet_multipliers:
    - [-0.17025015488846598, 0.1768916149819009]
    - [-0.17025015488846598, -0.1768916149819009]
    - [3.215398182760688e-05, 0.0]
    - [1.3554654484152217e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.599173878890408e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.17025015488846598, 0.1768916149819009]
  - [-0.17025015488846598, -0.1768916149819009]
  - [3.215398182760688e-05, 0.0]
  - [1.3554654484152217e-05, 0.0]
  arclength: 3.0503972196112206
  newton_iterations: 4
- parameter: 7.139855846824439
  piece: 0
  frequency_hz: 7.13985584682
  initial_state: [1.0255698095630787, -0.9221102466984835, 18.913460561498397, 39.09832166260865]
  metrics:
    stroke_amplitude_deg: 63.03266169301649
    mean_lift_N: 0.015612947494863338
    mean_lift_gf: 1.5920775692885274
    mean_drag_N: 0.010298638382475505
    lift_to_drag: 1.5160205567981524
    lift_coefficient: 1.4624710918176191
    aero_power_W: 0.035677630129849904
    damping_power_W: 0.0007245298017888794
    input_power_W: 0.036401209724874505
    rotation_amplitude_deg: 66.4438776230172
    alpha_midstroke_deg: 24.966827448988887
    flip_phase_deg: -11.375507915844231
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.15604437050457104, 0.22156601981369795]
    - [-0.15604437050457104, -0.22156601981369795]
    - [0.0006604164043803798, 0.0]
    - [5.234291280972679e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6103713900176256e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.15604437050457104, 0.22156601981369795]
  - [-0.15604437050457104, -0.22156601981369795]
  - [0.0006604164043803798, 0.0]
  - [5.234291280972679e-07, 0.0]
  arclength: 3.07603645988398
  newton_iterations: 4
- parameter: 7.1610763380777165
  piece: 0
  frequency_hz: 7.16107633808
  initial_state: [1.0287349159093206, -0.9320171549309437, 19.315622040351084, 37.95532186175117]
  metrics:
    stroke_amplitude_deg: 63.368702629753756
    mean_lift_N: 0.015849025408000816
    mean_lift_gf: 1.6161508168437557
    mean_drag_N: 0.010423915824921158
    lift_to_drag: 1.5204483299941356
    lift_coefficient: 1.4601884017135922
    aero_power_W: 0.03646079029123183
    damping_power_W: 0.0007346715822432551
    input_power_W: 0.037194486851277034
    rotation_amplitude_deg: 66.46890689405004
    alpha_midstroke_deg: 24.938070891658636
    flip_phase_deg: -11.527565083432703
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.14264174942462676, 0.2554502483658714]
    - [-0.14264174942462676, -0.2554502483658714]
    - [0.0007887095441922792, 0.0]
    - [3.311815602280061e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.621415915617172e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.14264174942462676, 0.2554502483658714]
  - [-0.14264174942462676, -0.2554502483658714]
  - [0.0007887095441922792, 0.0]
  - [3.311815602280061e-07, 0.0]
  arclength: 3.1093674722385676
  newton_iterations: 4
- parameter: 7.188670659617055
  piece: 0
  frequency_hz: 7.18867065962
  initial_state: [1.0335558456637446, -0.9480100166356393, 19.869539006998792, 36.74225337322354]
  metrics:
    stroke_amplitude_deg: 63.857200402141416
    mean_lift_N: 0.016168530009209887
    mean_lift_gf: 1.6487312190411494
    mean_drag_N: 0.01058533137946399
    lift_to_drag: 1.527446749619719
    lift_coefficient: 1.4556809027126072
    aero_power_W: 0.03750900901560987
    damping_power_W: 0.0007504872564637809
    input_power_W: 0.03825848959463354
    rotation_amplitude_deg: 66.50262098196428
    alpha_midstroke_deg: 24.89650398047587
    flip_phase_deg: -11.737093066492779
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.12509789998046572, 0.28329214795293833]
    - [-0.12509789998046572, -0.28329214795293833]
    - [0.0005055463241233864, 0.0]
    - [4.287465509139218e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6312524377751766e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12509789998046572, 0.28329214795293833]
  - [-0.12509789998046572, -0.28329214795293833]
  - [0.0005055463241233864, 0.0]
  - [4.287465509139218e-07, 0.0]
  arclength: 3.1526977882995313
  newton_iterations: 3
- parameter: 7.224855084806644
  piece: 0
  frequency_hz: 7.22485508481
  initial_state: [1.0407445280308867, -0.9712678799430026, 20.631072511530974, 35.53827799834377]
  metrics:
    stroke_amplitude_deg: 64.56042556327378
    mean_lift_N: 0.016605718168114948
    mean_lift_gf: 1.6933120044168954
    mean_drag_N: 0.010795146891861696
    lift_to_drag: 1.538257731410191
    lift_coefficient: 1.4480354163456939
    aero_power_W: 0.03892726859619105
    damping_power_W: 0.000773831588266264
    input_power_W: 0.03970112280180995
    rotation_amplitude_deg: 66.55086698067426
    alpha_midstroke_deg: 24.932748213482178
    flip_phase_deg: -11.998746795702564
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.10410731193768671, 0.30799490433124316]
    - [-0.10410731193768671, -0.30799490433124316]
    - [7.598529946341319e-05, 0.0]
    - [2.2462798645808946e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.696905034687976e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10410731193768671, 0.30799490433124316]
  - [-0.10410731193768671, -0.30799490433124316]
  - [7.598529946341319e-05, 0.0]
  - [2.2462798645808946e-06, 0.0]
  arclength: 3.209027199178784
  newton_iterations: 5
- parameter: 7.270289898053738
  piece: 0
  frequency_hz: 7.27028989805
  initial_state: [1.0503691624768494, -0.9983058764886942, 21.614830594775015, 34.551619251252156]
  metrics:
    stroke_amplitude_deg: 65.48864312950954
    mean_lift_N: 0.017177467568367275
    mean_lift_gf: 1.751614217736666
    mean_drag_N: 0.01106283485715135
    lift_to_drag: 1.552718429785042
    lift_coefficient: 1.437594051207987
    aero_power_W: 0.040777684414348064
    damping_power_W: 0.0008036948656249989
    input_power_W: 0.04158139185937869
    rotation_amplitude_deg: 66.60897923684381
    alpha_midstroke_deg: 24.86871863859061
    flip_phase_deg: -12.243132508558093
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.09851898752116514, 0.31224542208106726]
    - [-0.09851898752116514, -0.31224542208106726]
    - [0.0007053433421424128, 0.0]
    - [1.9440957324130777e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.025248810304345e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09851898752116514, 0.31224542208106726]
  - [-0.09851898752116514, -0.31224542208106726]
  - [0.0007053433421424128, 0.0]
  - [1.9440957324130777e-07, 0.0]
  arclength: 3.2822554333218124
  newton_iterations: 3
- parameter: 7.288621039163411
  piece: 0
  frequency_hz: 7.28862103916
  initial_state: [1.0532010396156815, -1.0001330535982271, 21.963533255029237, 34.23135377134448]
  metrics:
    stroke_amplitude_deg: 65.78509097302155
    mean_lift_N: 0.017401754567656982
    mean_lift_gf: 1.7744851266902544
    mean_drag_N: 0.011178891593364326
    lift_to_drag: 1.5566618946360016
    lift_coefficient: 1.436018088410416
    aero_power_W: 0.04151053739594678
    damping_power_W: 0.0008101606777793653
    input_power_W: 0.04232069867786421
    rotation_amplitude_deg: 66.62563957428864
    alpha_midstroke_deg: 24.85437284289157
    flip_phase_deg: -12.23023425528189
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.17242510112234408, 0.21622996745123416]
    - [-0.17242510112234408, -0.21622996745123416]
    - [0.013175478661939844, 0.0]
    - [1.3164556330012834e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.427523845744503e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.17242510112234408, 0.21622996745123416]
  - [-0.17242510112234408, -0.21622996745123416]
  - [0.013175478661939844, 0.0]
  - [1.3164556330012834e-08, 0.0]
  arclength: 3.3060546094182968
  newton_iterations: 4
- parameter: 7.310663345377517
  piece: 0
  frequency_hz: 7.31066334538
  initial_state: [1.0544202655268946, -0.9932292043840613, 22.321594100144672, 32.94961231414477]
  metrics:
    stroke_amplitude_deg: 66.00661038149137
    mean_lift_N: 0.017651507698873345
    mean_lift_gf: 1.7999528584045872
    mean_drag_N: 0.011328798797849563
    lift_to_drag: 1.558109382454913
    lift_coefficient: 1.438155826123905
    aero_power_W: 0.04238227200545532
    damping_power_W: 0.0008114140086057498
    input_power_W: 0.043193668406239644
    rotation_amplitude_deg: 66.63641594375616
    alpha_midstroke_deg: 24.87725819052403
    flip_phase_deg: -12.193337120439839
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.13710779947598292, 0.20580667231985994]
    - [-0.13710779947598292, -0.20580667231985994]
    - [0.00013837214159416472, 0.0]
    - [1.5926542493219839e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.07648205816568e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13710779947598292, 0.20580667231985994]
  - [-0.13710779947598292, -0.20580667231985994]
  - [0.00013837214159416472, 0.0]
  - [1.5926542493219839e-06, 0.0]
  arclength: 3.336993538343726
  newton_iterations: 6
- parameter: 7.331964737378504
  piece: 0
  frequency_hz: 7.33196473738
  initial_state: [1.0565415250697854, -0.9968788133728251, 22.73937353888183, 31.493164200555523]
  metrics:
    stroke_amplitude_deg: 66.30991457508
    mean_lift_N: 0.01790849430600653
    mean_lift_gf: 1.826158199385777
    mean_drag_N: 0.011468785186263306
    lift_to_drag: 1.5614988000173167
    lift_coefficient: 1.4373878592507359
    aero_power_W: 0.04329195110403416
    damping_power_W: 0.0008193035480388456
    input_power_W: 0.04411123046708084
    rotation_amplitude_deg: 66.65543113184191
    alpha_midstroke_deg: 24.896321475407508
    flip_phase_deg: -12.29614244253347
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.10578946751935159, 0.25126241926048465]
    - [-0.10578946751935159, -0.25126241926048465]
    - [0.0007867495438687181, 0.0]
    - [2.177655153580847e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.48272898021009e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10578946751935159, 0.25126241926048465]
  - [-0.10578946751935159, -0.25126241926048465]
  - [0.0007867495438687181, 0.0]
  - [2.177655153580847e-07, 0.0]
  arclength: 3.3679324672691555
  newton_iterations: 4
- parameter: 7.358686460138684
  piece: 0
  frequency_hz: 7.35868646014
  initial_state: [1.0600612378600711, -1.0077065384249548, 23.315890633372454, 29.847523690285325]
  metrics:
    stroke_amplitude_deg: 66.76301636490277
    mean_lift_N: 0.018247844611505974
    mean_lift_gf: 1.8607623002254565
    mean_drag_N: 0.011642206719240383
    lift_to_drag: 1.5673870986458989
    lift_coefficient: 1.434338473214935
    aero_power_W: 0.04448823385388178
    damping_power_W: 0.0008336989112993129
    input_power_W: 0.04532190589541948
    rotation_amplitude_deg: 66.68743082110036
    alpha_midstroke_deg: 24.876609591229155
    flip_phase_deg: -12.47831438942723
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.08279013772587406, 0.2785675406961179]
    - [-0.08279013772587406, -0.2785675406961179]
    - [0.0012363452911254, 0.0]
    - [1.0235869556801503e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.928647766372283e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.08279013772587406, 0.2785675406961179]
  - [-0.08279013772587406, -0.2785675406961179]
  - [0.0012363452911254, 0.0]
  - [1.0235869556801503e-07, 0.0]
  arclength: 3.408153074872214
  newton_iterations: 4
- parameter: 7.392991315855598
  piece: 0
  frequency_hz: 7.39299131586
  initial_state: [1.0653816111105918, -1.0260280512460414, 24.106029363260227, 28.051235066032646]
  metrics:
    stroke_amplitude_deg: 67.41404012388088
    mean_lift_N: 0.018704264830255696
    mean_lift_gf: 1.907304209924459
    mean_drag_N: 0.011864623993237422
    lift_to_drag: 1.5764734593289025
    lift_coefficient: 1.4286048218349083
    aero_power_W: 0.046092058952622784
    damping_power_W: 0.0008559100199876679
    input_power_W: 0.0469479410437098
    rotation_amplitude_deg: 66.73235016247709
    alpha_midstroke_deg: 24.869960042027785
    flip_phase_deg: -12.72731095284123
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.05974622546533488, 0.2996703524139285]
    - [-0.05974622546533488, -0.2996703524139285]
    - [0.0007350079929987728, 0.0]
    - [1.4074854316997801e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.948908521179845e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05974622546533488, 0.2996703524139285]
  - [-0.05974622546533488, -0.2996703524139285]
  - [0.0007350079929987728, 0.0]
  - [1.4074854316997801e-07, 0.0]
  arclength: 3.4604398647561903
  newton_iterations: 3
- parameter: 7.438491362343609
  piece: 0
  frequency_hz: 7.43849136234
  initial_state: [1.0731855676983717, -1.0519280566390423, 25.2031598045434, 26.311515999230906]
  metrics:
    stroke_amplitude_deg: 68.34396092336236
    mean_lift_N: 0.019337460370061427
    mean_lift_gf: 1.9718721857169805
    mean_drag_N: 0.012162814510410814
    lift_to_drag: 1.5898836863383425
    lift_coefficient: 1.4195215554198624
    aero_power_W: 0.04831070648707481
    damping_power_W: 0.0008877158257189852
    input_power_W: 0.049198667050859776
    rotation_amplitude_deg: 66.79180660286741
    alpha_midstroke_deg: 24.845201530938823
    flip_phase_deg: -13.00707400889549
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.04334747272260622, 0.31075553367569175]
    - [-0.04334747272260622, -0.31075553367569175]
    - [5.1782742234451554e-05, 0.0]
    - [1.5867393283977048e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.974485705579449e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.04334747272260622, 0.31075553367569175]
  - [-0.04334747272260622, -0.31075553367569175]
  - [5.1782742234451554e-05, 0.0]
  - [1.5867393283977048e-06, 0.0]
  arclength: 3.528412691605359
  newton_iterations: 6
- parameter: 7.463924131679684
  piece: 0
  frequency_hz: 7.46392413168
  initial_state: [1.0765291585409233, -1.0565673397767141, 25.767598239817175, 25.98792867706718]
  metrics:
    stroke_amplitude_deg: 68.78130934300385
    mean_lift_N: 0.01968742210238703
    mean_lift_gf: 2.0075583509544064
    mean_drag_N: 0.01234021613328243
    lift_to_drag: 1.595387138259975
    lift_coefficient: 1.417183585376366
    aero_power_W: 0.04952903418763415
    damping_power_W: 0.0008987918241587815
    input_power_W: 0.05042806071753666
    rotation_amplitude_deg: 66.8148677864078
    alpha_midstroke_deg: 24.796606170315865
    flip_phase_deg: -13.010129640158924
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.13133995847069346, 0.23986235648490578]
    - [-0.13133995847069346, -0.23986235648490578]
    - [0.0191381305574198, 0.0]
    - [4.698274358062226e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.654268682691136e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13133995847069346, 0.23986235648490578]
  - [-0.13133995847069346, -0.23986235648490578]
  - [0.0191381305574198, 0.0]
  - [4.698274358062226e-09, 0.0]
  arclength: 3.5623991050299435
  newton_iterations: 4
- parameter: 7.479257190792735
  piece: 0
  frequency_hz: 7.47925719079
  initial_state: [1.0770590383474146, -1.0503448951577452, 26.047120267589115, 25.51173277194865]
  metrics:
    stroke_amplitude_deg: 68.93844731173726
    mean_lift_N: 0.0198807093063327
    mean_lift_gf: 2.027268160516863
    mean_drag_N: 0.012454159930765644
    lift_to_drag: 1.5963107441089759
    lift_coefficient: 1.418745560982047
    aero_power_W: 0.05022268019841417
    damping_power_W: 0.0008992946330067328
    input_power_W: 0.05112219507467089
    rotation_amplitude_deg: 66.82085457712783
    alpha_midstroke_deg: 24.793651870389823
    flip_phase_deg: -12.952600757317661
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.11666747949545378, 0.2157842647208916]
    - [-0.11666747949545378, -0.2157842647208916]
    - [0.0039336753810076674, 0.0]
    - [2.99003039577484e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3081727938830145e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11666747949545378, 0.2157842647208916]
  - [-0.11666747949545378, -0.2157842647208916]
  - [0.0039336753810076674, 0.0]
  - [2.99003039577484e-08, 0.0]
  arclength: 3.5844902737559234
  newton_iterations: 5
- parameter: 7.49978970852121
  piece: 0
  frequency_hz: 7.49978970852
  initial_state: [1.078349027227989, -1.0498368273924952, 26.477108026395864, 24.187147567026354]
  metrics:
    stroke_amplitude_deg: 69.21839394341104
    mean_lift_N: 0.020150823759172265
    mean_lift_gf: 2.0548121692088803
    mean_drag_N: 0.012601356473527378
    lift_to_drag: 1.5990995732486915
    lift_coefficient: 1.4186137570578319
    aero_power_W: 0.05122410877565912
    damping_power_W: 0.0009059015998609185
    input_power_W: 0.052130225195714114
    rotation_amplitude_deg: 66.83746015557902
    alpha_midstroke_deg: 24.811356068569136
    flip_phase_deg: -13.01242877085212
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.07112621077334338, 0.25357074117745754]
    - [-0.07112621077334338, -0.25357074117745754]
    - [0.0003751384786943592, 0.0]
    - [2.738334686681292e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1208376382644945e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07112621077334338, 0.25357074117745754]
  - [-0.07112621077334338, -0.25357074117745754]
  - [0.0003751384786943592, 0.0]
  - [2.738334686681292e-07, 0.0]
  arclength: 3.6132087930996972
  newton_iterations: 4
- parameter: 7.525281387206542
  piece: 0
  frequency_hz: 7.52528138721
  initial_state: [1.0807065318549545, -1.056197167291433, 27.06785968892319, 22.429372012355863]
  metrics:
    stroke_amplitude_deg: 69.64128976894725
    mean_lift_N: 0.020503582867868703
    mean_lift_gf: 2.0907835874502205
    mean_drag_N: 0.012781201789894826
    lift_to_drag: 1.6041983535601017
    lift_coefficient: 1.4163260070659829
    aero_power_W: 0.052542025593389774
    damping_power_W: 0.0009193653969352147
    input_power_W: 0.05346160889625521
    rotation_amplitude_deg: 66.86720283797159
    alpha_midstroke_deg: 25.0369274764286
    flip_phase_deg: -13.164179301394546
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.04441973097568966, 0.2758060635225323]
    - [-0.04441973097568966, -0.2758060635225323]
    - [0.0016691206271845995, 0.0]
    - [5.075787271137268e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.075932893150208e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.04441973097568966, 0.2758060635225323]
  - [-0.04441973097568966, -0.2758060635225323]
  - [0.0016691206271845995, 0.0]
  - [5.075787271137268e-08, 0.0]
  arclength: 3.6505428682466032
  newton_iterations: 3
- parameter: 7.557798720270883
  piece: 0
  frequency_hz: 7.55779872027
  initial_state: [1.0843346386670396, -1.0692330781182682, 27.87244945127193, 20.324143151955578]
  metrics:
    stroke_amplitude_deg: 70.24572479720284
    mean_lift_N: 0.020973568426208424
    mean_lift_gf: 2.13870877682067
    mean_drag_N: 0.013010409745819441
    lift_to_drag: 1.6120605604252962
    lift_coefficient: 1.411739152588806
    aero_power_W: 0.05430409163797468
    damping_power_W: 0.0009405568534552965
    input_power_W: 0.05524487723146426
    rotation_amplitude_deg: 66.9063004355407
    alpha_midstroke_deg: 24.9949302647804
    flip_phase_deg: -13.389050502334596
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.02125125336793036, 0.29152035907857143]
    - [-0.02125125336793036, -0.29152035907857143]
    - [0.0015216102662817116, 0.0]
    - [4.3467225208353e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.140475022299867e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.02125125336793036, 0.29152035907857143]
  - [-0.02125125336793036, -0.29152035907857143]
  - [0.0015216102662817116, 0.0]
  - [4.3467225208353e-08, 0.0]
  arclength: 3.699077165937581
  newton_iterations: 4
- parameter: 7.600632348570218
  piece: 0
  frequency_hz: 7.60063234857
  initial_state: [1.0896053236337429, -1.089328472615292, 28.984103428341072, 18.071520177585317]
  metrics:
    stroke_amplitude_deg: 71.10093025414324
    mean_lift_N: 0.021619309077490847
    mean_lift_gf: 2.2045559979698313
    mean_drag_N: 0.01331634002843174
    lift_to_drag: 1.6235173502127027
    lift_coefficient: 1.404443797194646
    aero_power_W: 0.056729406592440836
    damping_power_W: 0.0009712081420354738
    input_power_W: 0.05770086388422413
    rotation_amplitude_deg: 66.9636715288237
    alpha_midstroke_deg: 24.95460446957438
    flip_phase_deg: -13.65820184973148
    flip_duration: 0.153
    floquet_multipliers:
    - [-0.0038460792395611405, 0.29929385798520797]
    - [-0.0038460792395611405, -0.29929385798520797]
    - [2.3502447102929058e-05, 0.0]
    - [2.246355390525724e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3179552444845146e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0038460792395611405, 0.29929385798520797]
  - [-0.0038460792395611405, -0.29929385798520797]
  - [2.3502447102929058e-05, 0.0]
  - [2.246355390525724e-06, 0.0]
  arclength: 3.762171752935852
  newton_iterations: 4
- parameter: 7.63335323293349
  piece: 0
  frequency_hz: 7.63335323293
  initial_state: [1.0923966101753515, -1.0941488228401572, 29.777291106410676, 17.858863821296563]
  metrics:
    stroke_amplitude_deg: 71.64859416267846
    mean_lift_N: 0.022108344858686086
    mean_lift_gf: 2.2544237694509426
    mean_drag_N: 0.013565609775120259
    lift_to_drag: 1.6297346912656638
    lift_coefficient: 1.402241238417662
    aero_power_W: 0.05853761476234192
    damping_power_W: 0.0009855791465888566
    input_power_W: 0.059523436817081006
    rotation_amplitude_deg: 66.99315513518434
    alpha_midstroke_deg: 24.950464591336235
    flip_phase_deg: -13.655989234747297
    flip_duration: 0.15275
    floquet_multipliers:
    - [-0.10304813844075336, 0.24278674249453114]
    - [-0.10304813844075336, -0.24278674249453114]
    - [0.025609939618455844, 0.0]
    - [2.260400417083536e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.080882476182295e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10304813844075336, 0.24278674249453114]
  - [-0.10304813844075336, -0.24278674249453114]
  - [0.025609939618455844, 0.0]
  - [2.260400417083536e-09, 0.0]
  arclength: 3.803183234484728
  newton_iterations: 4
- parameter: 7.653634088180225
  piece: 0
  frequency_hz: 7.65363408818
  initial_state: [1.0926889802063688, -1.0883244792868734, 30.21200210746776, 17.400438503745885]
  metrics:
    stroke_amplitude_deg: 71.8853531679108
    mean_lift_N: 0.02239195224027464
    mean_lift_gf: 2.2833436739635493
    mean_drag_N: 0.013725243479384227
    lift_to_drag: 1.6314429885275332
    lift_coefficient: 1.4034221231614028
    aero_power_W: 0.05961221300186422
    damping_power_W: 0.0009887264970703166
    input_power_W: 0.06060116116493727
    rotation_amplitude_deg: 67.00496646976043
    alpha_midstroke_deg: 24.94283725036451
    flip_phase_deg: -13.620161107988654
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.055573561128004906, 0.24418490250120437]
    - [-0.055573561128004906, -0.24418490250120437]
    - [0.0004901430936456304, 0.0]
    - [1.292407374190401e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6577847432914045e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.055573561128004906, 0.24418490250120437]
  - [-0.055573561128004906, -0.24418490250120437]
  - [0.0004901430936456304, 0.0]
  - [1.292407374190401e-07, 0.0]
  arclength: 3.8298406974914974
  newton_iterations: 5
- parameter: 7.679533954750542
  piece: 0
  frequency_hz: 7.67953395475
  initial_state: [1.093810067952795, -1.089435747942447, 30.83845096222764, 15.72232120564644]
  metrics:
    stroke_amplitude_deg: 72.28405166014178
    mean_lift_N: 0.02277260216022042
    mean_lift_gf: 2.3221591634472953
    mean_drag_N: 0.013924668664187996
    lift_to_drag: 1.6354142931090263
    lift_coefficient: 1.40207267387236
    aero_power_W: 0.061106290555937276
    damping_power_W: 0.001000830884864006
    input_power_W: 0.062106591463111205
    rotation_amplitude_deg: 67.03028264722391
    alpha_midstroke_deg: 24.953407149868728
    flip_phase_deg: -13.732833887083816
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.01754608416244911, 0.2662593254644632]
    - [-0.01754608416244911, -0.2662593254644632]
    - [0.0015205162809608182, 0.0]
    - [3.2839189227011975e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.533356566378048e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.01754608416244911, 0.2662593254644632]
  - [-0.01754608416244911, -0.2662593254644632]
  - [0.0015205162809608182, 0.0]
  - [3.2839189227011975e-08, 0.0]
  arclength: 3.864495399400298
  newton_iterations: 7
- parameter: 7.693559975488009
  piece: 0
  frequency_hz: 7.69355997549
  initial_state: [1.0946198896436716, -1.0922003360015275, 31.19667605064501, 14.733453969234889]
  metrics:
    stroke_amplitude_deg: 72.52489584914086
    mean_lift_N: 0.02298555618247995
    mean_lift_gf: 2.343874430358986
    mean_drag_N: 0.014030499354838077
    lift_to_drag: 1.638256458388556
    lift_coefficient: 1.4006791792740223
    aero_power_W: 0.06194833599445036
    damping_power_W: 0.0010092019958269094
    input_power_W: 0.06295700527954014
    rotation_amplitude_deg: 67.0466325567798
    alpha_midstroke_deg: 24.95669790486948
    flip_phase_deg: -13.817223811938911
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.005791324347555593, 0.27259707694919905]
    - [-0.005791324347555593, -0.27259707694919905]
    - [0.0022293698718200373, 0.0]
    - [2.1914609121224314e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.461500587092753e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.005791324347555593, 0.27259707694919905]
  - [-0.005791324347555593, -0.27259707694919905]
  - [0.0022293698718200373, 0.0]
  - [2.1914609121224314e-08, 0.0]
  arclength: 3.8852882205455783
  newton_iterations: 3
- parameter: 7.711808439711188
  piece: 0
  frequency_hz: 7.71180843971
  initial_state: [1.0957854041199537, -1.0970209821011134, 31.676286960399608, 13.445046277136413]
  metrics:
    stroke_amplitude_deg: 72.85444920211376
    mean_lift_N: 0.023268287296857624
    mean_lift_gf: 2.3727049804834093
    mean_drag_N: 0.014168327981954167
    lift_to_drag: 1.6422747501676866
    lift_coefficient: 1.398467454653453
    aero_power_W: 0.06307121844613968
    damping_power_W: 0.0010211915734463805
    input_power_W: 0.06409187463551315
    rotation_amplitude_deg: 67.06866351365626
    alpha_midstroke_deg: 24.959412427752408
    flip_phase_deg: -13.935596208793545
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.0066867720675590075, 0.2783772498815636]
    - [0.0066867720675590075, -0.2783772498815636]
    - [0.0024470345363397424, 0.0]
    - [1.75978211972792e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.353384511768228e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0066867720675590075, 0.2783772498815636]
  - [0.0066867720675590075, -0.2783772498815636]
  - [0.0024470345363397424, 0.0]
  - [1.75978211972792e-08, 0.0]
  arclength: 3.912318888034443
  newton_iterations: 3
- parameter: 7.735671318087954
  piece: 0
  frequency_hz: 7.73567131809
  initial_state: [1.0976568627807355, -1.1052242811179362, 32.316486063329506, 11.801259868792258]
  metrics:
    stroke_amplitude_deg: 73.31413641620834
    mean_lift_N: 0.023645709245020692
    mean_lift_gf: 2.411191308450969
    mean_drag_N: 0.0143448860198077
    lift_to_drag: 1.6483720548472978
    lift_coefficient: 1.394740629491122
    aero_power_W: 0.06456033192471179
    damping_power_W: 0.0010381907896502918
    input_power_W: 0.06560461057277697
    rotation_amplitude_deg: 67.09947391943886
    alpha_midstroke_deg: 24.91250508192821
    flip_phase_deg: -14.09955017128394
    flip_duration: 0.151
    floquet_multipliers:
    - [0.020415268673128546, 0.2838697498303284]
    - [0.020415268673128546, -0.2838697498303284]
    - [0.0016210455274329194, 0.0]
    - [2.3516282081162132e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.27961977327086e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.020415268673128546, 0.2838697498303284]
  - [0.020415268673128546, -0.2838697498303284]
  - [0.0016210455274329194, 0.0]
  - [2.3516282081162132e-08, 0.0]
  arclength: 3.9474587557699663
  newton_iterations: 6
- parameter: 7.76002985780114
  piece: 0
  frequency_hz: 7.7600298578
  initial_state: [1.0993591843130732, -1.113670914211336, 32.988472691154925, 10.444620212074543]
  metrics:
    stroke_amplitude_deg: 73.78524467987846
    mean_lift_N: 0.02404026463754053
    mean_lift_gf: 2.4514247615180036
    mean_drag_N: 0.014532426716368386
    lift_to_drag: 1.6542498446225178
    lift_coefficient: 1.3911885261570596
    aero_power_W: 0.06613428141013222
    damping_power_W: 0.001055724282660592
    input_power_W: 0.06719614646937562
    rotation_amplitude_deg: 67.12989235865508
    alpha_midstroke_deg: 24.90523915354201
    flip_phase_deg: -14.236286642255132
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.026140391946787696, 0.28442373418881045]
    - [0.026140391946787696, -0.28442373418881045]
    - [0.00011331343337610265, 0.0]
    - [2.800242184063916e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.13858443594471e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.026140391946787696, 0.28442373418881045]
  - [0.026140391946787696, -0.28442373418881045]
  - [0.00011331343337610265, 0.0]
  - [2.800242184063916e-07, 0.0]
  arclength: 3.9825986235054898
  newton_iterations: 3
- parameter: 7.798109538918897
  piece: 0
  frequency_hz: 7.79810953892
  initial_state: [1.100421018190139, -1.11632094012644, 33.96178896876989, 10.851874610940769]
  metrics:
    stroke_amplitude_deg: 74.37374466787396
    mean_lift_N: 0.024643875009056584
    mean_lift_gf: 2.5129758897336587
    mean_drag_N: 0.014844812679663167
    lift_to_drag: 1.6601000996676611
    lift_coefficient: 1.3899641815382893
    aero_power_W: 0.06848555344147314
    damping_power_W: 0.0010707550176018619
    input_power_W: 0.06956248915586787
    rotation_amplitude_deg: 67.15880152918511
    alpha_midstroke_deg: 24.8856396988244
    flip_phase_deg: -14.20194251809857
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [-0.05987979487645167, 0.24409880031509051]
    - [-0.05987979487645167, -0.24409880031509051]
    - [0.019260735179010596, 0.0]
    - [1.5532378053314566e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.885100099011892e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05987979487645167, 0.24409880031509051]
  - [-0.05987979487645167, -0.24409880031509051]
  - [0.019260735179010596, 0.0]
  - [1.5532378053314566e-09, 0.0]
  arclength: 4.02828045156167
  newton_iterations: 6
- parameter: 7.836521647375472
  piece: 0
  frequency_hz: 7.83652164738
  initial_state: [1.1001494622156829, -1.1121845301338944, 34.92490897091876, 9.607976520464579]
  metrics:
    stroke_amplitude_deg: 74.9109156095667
    mean_lift_N: 0.0252381859683716
    mean_lift_gf: 2.5735787418100577
    mean_drag_N: 0.015156993855656506
    lift_to_drag: 1.6651181763825054
    lift_coefficient: 1.3894208810049626
    aero_power_W: 0.07089686380307113
    damping_power_W: 0.0010853983681061775
    input_power_W: 0.07198848503900854
    rotation_amplitude_deg: 67.19404150288459
    alpha_midstroke_deg: 24.915880221806407
    flip_phase_deg: -14.274787964166247
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.00968659394813539, 0.25821655873592964]
    - [0.00968659394813539, -0.25821655873592964]
    - [0.0013005142333111703, 0.0]
    - [2.915059848047944e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.64425446355756e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.00968659394813539, 0.25821655873592964]
  - [0.00968659394813539, -0.25821655873592964]
  - [0.0013005142333111703, 0.0]
  - [2.915059848047944e-08, 0.0]
  arclength: 4.073962279617851
  newton_iterations: 4
- parameter: 7.881069856994209
  piece: 0
  frequency_hz: 7.88106985699
  initial_state: [1.1006049735017813, -1.1174391418210339, 36.1466876211702, 6.642607643265194]
  metrics:
    stroke_amplitude_deg: 75.67252863808193
    mean_lift_N: 0.025964530960555093
    mean_lift_gf: 2.6476453182845407
    mean_drag_N: 0.015512212843607832
    lift_to_drag: 1.6738121905833945
    lift_coefficient: 1.3849886229400112
    aero_power_W: 0.07393398418717229
    damping_power_W: 0.0011139451574136345
    input_power_W: 0.07505422561822236
    rotation_amplitude_deg: 67.24642732292526
    alpha_midstroke_deg: 24.86354621912992
    flip_phase_deg: -14.532106467034653
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.038926317215638336, 0.26744973919566617]
    - [0.038926317215638336, -0.26744973919566617]
    - [0.0030633695710943058, 0.0]
    - [1.0273236639548681e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.38896622352917e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.038926317215638336, 0.26744973919566617]
  - [0.038926317215638336, -0.26744973919566617]
  - [0.0030633695710943058, 0.0]
  - [1.0273236639548681e-08, 0.0]
  arclength: 4.133348656090886
  newton_iterations: 4
- parameter: 7.93977096934212
  piece: 0
  frequency_hz: 7.93977096934
  initial_state: [1.1009984643096504, -1.1293499821359523, 37.82602120712368, 3.4852910637556986]
  metrics:
    stroke_amplitude_deg: 76.7270815627921
    mean_lift_N: 0.026961443883180083
    mean_lift_gf: 2.749302145297332
    mean_drag_N: 0.01599133657480477
    lift_to_drag: 1.6860031528358497
    lift_coefficient: 1.3782957244073784
    aero_power_W: 0.07813129645716377
    damping_power_W: 0.0011544209784293243
    input_power_W: 0.0792921369793315
    rotation_amplitude_deg: 67.31572788164341
    alpha_midstroke_deg: 24.838832130071985
    flip_phase_deg: -14.815342122529952
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.03845260863011766, 0.2645218454497275]
    - [0.03845260863011766, -0.2645218454497275]
    - [0.0023885570297542836, 0.0]
    - [4.926014347796531e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.096065994645806e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.03845260863011766, 0.2645218454497275]
  - [0.03845260863011766, -0.2645218454497275]
  - [0.0023885570297542836, 0.0]
  - [4.926014347796531e-09, 0.0]
  arclength: 4.210550945505831
  newton_iterations: 5
- parameter: 7.960672132336142
  piece: 0
  frequency_hz: 7.96067213234
  initial_state: [1.1002118240294223, -1.1302878308001003, 38.37813002878893, 4.791645850587084]
  metrics:
    stroke_amplitude_deg: 77.01058443766794
    mean_lift_N: 0.027309041503880846
    mean_lift_gf: 2.784747238239444
    mean_drag_N: 0.016175662058083008
    lift_to_drag: 1.6882796763322876
    lift_coefficient: 1.3785379143286465
    aero_power_W: 0.07953963001606383
    damping_power_W: 0.001160640884423127
    input_power_W: 0.08070668768152417
    rotation_amplitude_deg: 67.32984770902215
    alpha_midstroke_deg: 24.876650036638033
    flip_phase_deg: -14.751879368273652
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [-0.02270808021461693, 0.24982094971771288]
    - [-0.02270808021461693, -0.24982094971771288]
    - [0.025383161465471236, 0.0]
    - [5.341626218606911e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.950742647911476e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.02270808021461693, 0.24982094971771288]
  - [-0.02270808021461693, -0.24982094971771288]
  - [0.025383161465471236, 0.0]
  - [5.341626218606911e-11, 0.0]
  arclength: 4.235641689565688
  newton_iterations: 4
- parameter: 7.987420148730823
  piece: 0
  frequency_hz: 7.98742014873
  initial_state: [1.0986254363176267, -1.1268106182385607, 39.075285939276895, 5.616057260060718]
  metrics:
    stroke_amplitude_deg: 77.35099538625873
    mean_lift_N: 0.027743519834531435
    mean_lift_gf: 2.829051698034643
    mean_drag_N: 0.016406583671247827
    lift_to_drag: 1.6909991982761978
    lift_coefficient: 1.3788888444110228
    aero_power_W: 0.08135748696975457
    damping_power_W: 0.001168950742453789
    input_power_W: 0.08253289846469716
    rotation_amplitude_deg: 67.34882810668036
    alpha_midstroke_deg: 24.856888109178765
    flip_phase_deg: -14.74290409065411
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.021464706095352615, 0.24505792100435936]
    - [0.021464706095352615, -0.24505792100435936]
    - [-3.7899650882955295e-06, 2.799915501376405e-06]
    - [-3.7899650882955295e-06, -2.799915501376405e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.828093534801387e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.021464706095352615, 0.24505792100435936]
  - [0.021464706095352615, -0.24505792100435936]
  - [-3.7899650882955295e-06, 2.799915501376405e-06]
  - [-3.7899650882955295e-06, -2.799915501376405e-06]
  arclength: 4.268259656843503
  newton_iterations: 4
- parameter: 8.020735486870299
  piece: 0
  frequency_hz: 8.02073548687
  initial_state: [1.0968787664187614, -1.1256273994685293, 40.008335702178194, 4.409806357026993]
  metrics:
    stroke_amplitude_deg: 77.85824764302748
    mean_lift_N: 0.028303405189233386
    mean_lift_gf: 2.886144115394491
    mean_drag_N: 0.016687293887789282
    lift_to_drag: 1.6961051551890056
    lift_coefficient: 1.3769355792583033
    aero_power_W: 0.08379974171228265
    damping_power_W: 0.001187772486775159
    input_power_W: 0.08499067641037496
    rotation_amplitude_deg: 67.38275009063966
    alpha_midstroke_deg: 24.85092439374685
    flip_phase_deg: -14.882242615726863
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.04881573716790271, 0.24983081947809316]
    - [0.04881573716790271, -0.24983081947809316]
    - [0.0028900617014065333, 0.0]
    - [2.5369286179615684e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7206567246072944e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04881573716790271, 0.24983081947809316]
  - [0.04881573716790271, -0.24983081947809316]
  - [0.0028900617014065333, 0.0]
  - [2.5369286179615684e-09, 0.0]
  arclength: 4.310663014304661
  newton_iterations: 7
- parameter: 8.039776163436233
  piece: 0
  frequency_hz: 8.03977616344
  initial_state: [1.0959249392620696, -1.1260184837688267, 40.55580987818591, 3.4109329403370725]
  metrics:
    stroke_amplitude_deg: 78.167657286586
    mean_lift_N: 0.028629575803143452
    mean_lift_gf: 2.9194042617145968
    mean_drag_N: 0.016845952824228762
    lift_to_drag: 1.6994928159817024
    lift_coefficient: 1.3752617896746662
    aero_power_W: 0.08523881587352833
    damping_power_W: 0.0012002116268736705
    input_power_W: 0.08644217189724566
    rotation_amplitude_deg: 67.40730816581292
    alpha_midstroke_deg: 24.83081362627725
    flip_phase_deg: -14.984293522977843
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.05837428078138488, 0.2517251695915687]
    - [0.05837428078138488, -0.2517251695915687]
    - [0.0037140397005593156, 0.0]
    - [4.9460595291774114e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.637572697043767e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05837428078138488, 0.2517251695915687]
  - [0.05837428078138488, -0.2517251695915687]
  - [0.0037140397005593156, 0.0]
  - [4.9460595291774114e-09, 0.0]
  arclength: 4.336105028781357
  newton_iterations: 3
- parameter: 8.064620969398703
  piece: 0
  frequency_hz: 8.0646209694
  initial_state: [1.0946227676334852, -1.1273236821721333, 41.282831710981135, 1.9931730213760919]
  metrics:
    stroke_amplitude_deg: 78.58312674635178
    mean_lift_N: 0.029061446334296224
    mean_lift_gf: 2.963442799966984
    mean_drag_N: 0.017053573971149382
    lift_to_drag: 1.7041264419681954
    lift_coefficient: 1.372787336494889
    aero_power_W: 0.08715832845798538
    damping_power_W: 0.0012174773886095734
    input_power_W: 0.08837893123864358
    rotation_amplitude_deg: 67.43702045325566
    alpha_midstroke_deg: 24.846339261935263
    flip_phase_deg: -15.122114815103165
    flip_duration: 0.144
    floquet_multipliers:
    - [0.06803776414644891, 0.25251199198110763]
    - [0.06803776414644891, -0.25251199198110763]
    - [0.003319520308244804, 0.0]
    - [5.265154366376489e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.536354202104229e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06803776414644891, 0.25251199198110763]
  - [0.06803776414644891, -0.25251199198110763]
  - [0.003319520308244804, 0.0]
  - [5.265154366376489e-09, 0.0]
  arclength: 4.369179647601061
  newton_iterations: 3
- parameter: 8.09757641278446
  piece: 0
  frequency_hz: 8.09757641278
  initial_state: [1.0926738778325398, -1.1299813798892069, 42.26213547906914, 0.10610510606720706]
  metrics:
    stroke_amplitude_deg: 79.13806986297757
    mean_lift_N: 0.029643254758425667
    mean_lift_gf: 3.0227707482601773
    mean_drag_N: 0.017332546804297123
    lift_to_drag: 1.7102653806811845
    lift_coefficient: 1.3694855054170998
    aero_power_W: 0.08975305497434621
    damping_power_W: 0.0012405655452758272
    input_power_W: 0.09099671752910961
    rotation_amplitude_deg: 67.47498665256559
    alpha_midstroke_deg: 24.841349372652306
    flip_phase_deg: -15.281359743657648
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.07282682627724729, 0.2511719407069712]
    - [0.07282682627724729, -0.2511719407069712]
    - [0.0002604495819683068, 0.0]
    - [4.9013464285780346e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.40342989468445e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07282682627724729, 0.2511719407069712]
  - [0.07282682627724729, -0.2511719407069712]
  - [0.0002604495819683068, 0.0]
  - [4.9013464285780346e-08, 0.0]
  arclength: 4.412176652066676
  newton_iterations: 4
- parameter: 8.146094800995137
  piece: 0
  frequency_hz: 8.146094801
  initial_state: [1.0882244233540588, -1.1343531765302783, 43.66830228777741, -0.5587164479832227]
  metrics:
    stroke_amplitude_deg: 79.80341082541831
    mean_lift_N: 0.030490534603783447
    mean_lift_gf: 3.109169247784253
    mean_drag_N: 0.017769124003516924
    lift_to_drag: 1.7159278418986024
    lift_coefficient: 1.3687867203396757
    aero_power_W: 0.09341839682633077
    damping_power_W: 0.0012604914264014576
    input_power_W: 0.09468193106287455
    rotation_amplitude_deg: 67.51217238167199
    alpha_midstroke_deg: 24.812253187894537
    flip_phase_deg: -15.2381694776946
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.024789968474496382, 0.2370875455381503]
    - [0.024789968474496382, -0.2370875455381503]
    - [0.009836957251625934, 0.0]
    - [8.182074595634353e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.213717874324969e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.024789968474496382, 0.2370875455381503]
  - [0.024789968474496382, -0.2370875455381503]
  - [0.009836957251625934, 0.0]
  - [8.182074595634353e-10, 0.0]
  arclength: 4.468072757871975
  newton_iterations: 6
- parameter: 8.193211989262933
  piece: 0
  frequency_hz: 8.19321198926
  initial_state: [1.0828638644591504, -1.1337389638159365, 44.972850642793404, 3.8411704351665374]
  metrics:
    stroke_amplitude_deg: 80.44116295222939
    mean_lift_N: 0.031303849455435954
    mean_lift_gf: 3.192104281832833
    mean_drag_N: 0.01818078642274828
    lift_to_drag: 1.7218094271360973
    lift_coefficient: 1.36724156428357
    aero_power_W: 0.09708968410042429
    damping_power_W: 0.0012835312379004165
    input_power_W: 0.0983762213837436
    rotation_amplitude_deg: 67.55489221518278
    alpha_midstroke_deg: 24.819807925881843
    flip_phase_deg: -15.35135280786654
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.06841701710091523, 0.23585580023236688]
    - [0.06841701710091523, -0.23585580023236688]
    - [0.002239581630487067, 0.0]
    - [6.1127540910130475e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0556626150280195e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06841701710091523, 0.23585580023236688]
  - [0.06841701710091523, -0.23585580023236688]
  - [0.002239581630487067, 0.0]
  - [6.1127540910130475e-09, 0.0]
  arclength: 4.523968863677275
  newton_iterations: 4
- parameter: 8.251814564069257
  piece: 0
  frequency_hz: 8.25181456407
  initial_state: [1.075718389407482, -1.1322198193054518, 46.709538997449364, 3.3870857468731277]
  metrics:
    stroke_amplitude_deg: 81.3216387971314
    mean_lift_N: 0.03234530289433763
    mean_lift_gf: 3.298302977503799
    mean_drag_N: 0.01868527845511455
    lift_to_drag: 1.7310581146562496
    lift_coefficient: 1.3627388266168294
    aero_power_W: 0.1019475846781931
    damping_power_W: 0.0013221659407781164
    input_power_W: 0.10327270656234296
    rotation_amplitude_deg: 67.62183893919659
    alpha_midstroke_deg: 24.772115914739576
    flip_phase_deg: -15.629634466663818
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.08942454236806123, 0.2347379539824132]
    - [0.08942454236806123, -0.2347379539824132]
    - [0.0036859710850001668, 0.0]
    - [3.1071900997900412e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8622696839540262e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08942454236806123, 0.2347379539824132]
  - [0.08942454236806123, -0.2347379539824132]
  - [0.0036859710850001668, 0.0]
  - [3.1071900997900412e-09, 0.0]
  arclength: 4.596633801224164
  newton_iterations: 4
- parameter: 8.333239343230167
  piece: 0
  frequency_hz: 8.33323934323
  initial_state: [1.0635134575135667, -1.131906788661183, 49.16042746920002, 1.1290805132465471]
  metrics:
    stroke_amplitude_deg: 82.45312419505326
    mean_lift_N: 0.033816914375937555
    mean_lift_gf: 3.4483655862029905
    mean_drag_N: 0.01941641548553535
    lift_to_drag: 1.741666189680075
    lift_coefficient: 1.3589535294608348
    aero_power_W: 0.10876908928258276
    damping_power_W: 0.0013674989627786682
    input_power_W: 0.11013947578920517
    rotation_amplitude_deg: 67.69756811117388
    alpha_midstroke_deg: 24.73750359225816
    flip_phase_deg: -15.763861783043707
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.05209866175398351, 0.2307330537091363]
    - [0.05209866175398351, -0.2307330537091363]
    - [0.02007367707534746, 0.0]
    - [9.207787182346776e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.621715622898154e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05209866175398351, 0.2307330537091363]
  - [0.05209866175398351, -0.2307330537091363]
  - [0.02007367707534746, 0.0]
  - [9.207787182346776e-10, 0.0]
  arclength: 4.69109822003512
  newton_iterations: 6
- parameter: 8.374355912165626
  piece: 0
  frequency_hz: 8.37435591217
  initial_state: [1.0559183322800378, -1.1321925185214576, 50.391368741389925, 0.2015826344948825]
  metrics:
    stroke_amplitude_deg: 82.94004068918237
    mean_lift_N: 0.03454476711120527
    mean_lift_gf: 3.5225859096842727
    mean_drag_N: 0.01978921797562271
    lift_to_drag: 1.7456357878193642
    lift_coefficient: 1.3585121377518394
    aero_power_W: 0.11217212284395182
    damping_power_W: 0.001385200704841142
    input_power_W: 0.11356017463375026
    rotation_amplitude_deg: 67.73011553802816
    alpha_midstroke_deg: 24.759349968404624
    flip_phase_deg: -15.788382979303371
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.08156561350333597, 0.22029326575270475]
    - [0.08156561350333597, -0.22029326575270475]
    - [0.00015113517902683505, 0.0]
    - [5.4620546590293467e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5106380528997557e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08156561350333597, 0.22029326575270475]
  - [0.08156561350333597, -0.22029326575270475]
  - [0.00015113517902683505, 0.0]
  - [5.4620546590293467e-08, 0.0]
  arclength: 4.738330429440598
  newton_iterations: 4
- parameter: 8.426301476887375
  piece: 0
  frequency_hz: 8.42630147689
  initial_state: [1.0457882094900113, -1.1325741051122833, 51.97341101060176, -0.4758818802238067]
  metrics:
    stroke_amplitude_deg: 83.61375696266063
    mean_lift_N: 0.03547475224700331
    mean_lift_gf: 3.6174180017644466
    mean_drag_N: 0.020245892069557726
    lift_to_drag: 1.7521950687638068
    lift_coefficient: 1.355821386602891
    aero_power_W: 0.11669460974283301
    damping_power_W: 0.0014162258894295056
    input_power_W: 0.1181136499666514
    rotation_amplitude_deg: 67.78146670473095
    alpha_midstroke_deg: 24.749977494877474
    flip_phase_deg: -15.972914621749684
    flip_duration: 0.139
    floquet_multipliers:
    - [0.10058343481448749, 0.217078441711558]
    - [0.10058343481448749, -0.217078441711558]
    - [0.003915393193531808, 0.0]
    - [1.828904429235651e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3827342476333186e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10058343481448749, 0.217078441711558]
  - [0.10058343481448749, -0.217078441711558]
  - [0.003915393193531808, 0.0]
  - [1.828904429235651e-09, 0.0]
  arclength: 4.79973230166772
  newton_iterations: 4
- parameter: 8.493991471162815
  piece: 0
  frequency_hz: 8.49399147116
  initial_state: [1.0312804370673108, -1.1329384877763633, 54.05086260184614, -0.6768470518831878]
  metrics:
    stroke_amplitude_deg: 84.5038810351385
    mean_lift_N: 0.03670120027982724
    mean_lift_gf: 3.7424808961089915
    mean_drag_N: 0.020838964712543973
    lift_to_drag: 1.7611815551343117
    lift_coefficient: 1.3514994924444843
    aero_power_W: 0.12278336595532235
    damping_power_W: 0.0014606568242435127
    input_power_W: 0.12424679760259157
    rotation_amplitude_deg: 67.85358982364066
    alpha_midstroke_deg: 24.670259555180067
    flip_phase_deg: -16.241270474386756
    flip_duration: 0.137
    floquet_multipliers:
    - [0.11292035558577032, 0.21229149128927358]
    - [0.11292035558577032, -0.21229149128927358]
    - [0.002012153499265009, 0.0]
    - [2.4124248478515255e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2333155294467103e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11292035558577032, 0.21229149128927358]
  - [0.11292035558577032, -0.21229149128927358]
  - [0.002012153499265009, 0.0]
  - [2.4124248478515255e-09, 0.0]
  arclength: 4.879554735562977
  newton_iterations: 4
- parameter: 8.587255513454842
  piece: 0
  frequency_hz: 8.58725551345
  initial_state: [1.0080493974472817, -1.1332969589695616, 56.8697346013015, 0.012637189939485703]
  metrics:
    stroke_amplitude_deg: 85.56778437596341
    mean_lift_N: 0.03839588223167268
    mean_lift_gf: 3.915290362322779
    mean_drag_N: 0.0216902510864294
    lift_to_drag: 1.7701907681324738
    lift_coefficient: 1.3491737330556979
    aero_power_W: 0.13110009109292242
    damping_power_W: 0.0015080704932219616
    input_power_W: 0.13261087222652207
    rotation_amplitude_deg: 67.92880683294345
    alpha_midstroke_deg: 24.682397790721748
    flip_phase_deg: -16.303711546932135
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.09233769348581072, 0.2069185827287014]
    - [0.09233769348581072, -0.2069185827287014]
    - [0.007395928397948093, 0.0]
    - [2.935153941427781e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0440559150053245e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09233769348581072, 0.2069185827287014]
  - [0.09233769348581072, -0.2069185827287014]
  - [0.007395928397948093, 0.0]
  - [2.935153941427781e-10, 0.0]
  arclength: 4.9833238996268125
  newton_iterations: 6
- parameter: 8.679169259744308
  piece: 0
  frequency_hz: 8.67916925974
  initial_state: [0.9817321399151585, -1.1340162242340215, 59.6157187648184, 3.3165664496236076]
  metrics:
    stroke_amplitude_deg: 86.54123354714812
    mean_lift_N: 0.040035356902256465
    mean_lift_gf: 4.082470252558872
    mean_drag_N: 0.022505539245140874
    lift_to_drag: 1.7789112478564768
    lift_coefficient: 1.3463370491137112
    aero_power_W: 0.13945607804486462
    damping_power_W: 0.0015577022109735082
    input_power_W: 0.141016453028415
    rotation_amplitude_deg: 68.00774174418915
    alpha_midstroke_deg: 24.86492417179426
    flip_phase_deg: -16.495383937863153
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.12073567250120411, 0.19472757678261574]
    - [0.12073567250120411, -0.19472757678261574]
    - [0.002718436620752853, 0.0]
    - [1.8883477404640817e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.895362221553342e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12073567250120411, 0.19472757678261574]
  - [0.12073567250120411, -0.19472757678261574]
  - [0.002718436620752853, 0.0]
  - [1.8883477404640817e-09, 0.0]
  arclength: 5.087093063690648
  newton_iterations: 4
- parameter: 8.797904627601696
  piece: 0
  frequency_hz: 8.7979046276
  initial_state: [0.9433282800371592, -1.1369340284470053, 63.22079074849053, 5.032626687747666]
  metrics:
    stroke_amplitude_deg: 87.7705986602199
    mean_lift_N: 0.04214367330376723
    mean_lift_gf: 4.297458694229654
    mean_drag_N: 0.02353184268129777
    lift_to_drag: 1.7909210882691076
    lift_coefficient: 1.3408751343555894
    aero_power_W: 0.15061667085595282
    damping_power_W: 0.0016313167008720612
    input_power_W: 0.15225032259248533
    rotation_amplitude_deg: 68.12277965379691
    alpha_midstroke_deg: 24.815194342223727
    flip_phase_deg: -16.861228317346473
    flip_duration: 0.134
    floquet_multipliers:
    - [0.1359286812297845, 0.18435692172465437]
    - [0.1359286812297845, -0.18435692172465437]
    - [0.0018312968211212732, 0.0]
    - [1.6594176224856188e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.53368191324243e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1359286812297845, 0.18435692172465437]
  - [0.1359286812297845, -0.18435692172465437]
  - [0.0018312968211212732, 0.0]
  - [1.6594176224856188e-09, 0.0]
  arclength: 5.221992976973634
  newton_iterations: 8
- parameter: 8.869251894895584
  piece: 0
  frequency_hz: 8.8692518949
  initial_state: [0.9177468671939117, -1.1377597327993778, 65.44906161120461, -1.6492229949750619]
  metrics:
    stroke_amplitude_deg: 88.4348466624023
    mean_lift_N: 0.04339868256995117
    mean_lift_gf: 4.425434023846183
    mean_drag_N: 0.024149258615928086
    lift_to_drag: 1.7971020667825708
    lift_coefficient: 1.3383456266310834
    aero_power_W: 0.15733308807644
    damping_power_W: 0.0016728973503613263
    input_power_W: 0.15900819337744396
    rotation_amplitude_deg: 68.18488441346962
    alpha_midstroke_deg: 24.797622981486196
    flip_phase_deg: -17.005204623231513
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1358468705735083, 0.1804497345312264]
    - [0.1358468705735083, -0.1804497345312264]
    - [0.0022101274520350198, 0.0]
    - [6.911148737786137e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3885766486174813e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1358468705735083, 0.1804497345312264]
  - [0.1358468705735083, -0.1804497345312264]
  - [0.0022101274520350198, 0.0]
  - [6.911148737786137e-10, 0.0]
  arclength: 5.302932924943425
  newton_iterations: 5
- parameter: 8.964232425167898
  piece: 0
  frequency_hz: 8.96423242517
  initial_state: [0.8807354486229071, -1.1354753260462176, 68.2691511955631, -5.863670666898896]
  metrics:
    stroke_amplitude_deg: 89.18637878719156
    mean_lift_N: 0.04504313551935771
    mean_lift_gf: 4.593121557245105
    mean_drag_N: 0.02497906320084144
    lift_to_drag: 1.8032355800212874
    lift_coefficient: 1.3369584412727793
    aero_power_W: 0.1661103478033737
    damping_power_W: 0.0017195346986262185
    input_power_W: 0.16783192759465687
    rotation_amplitude_deg: 68.25163750034483
    alpha_midstroke_deg: 24.81303299017102
    flip_phase_deg: -17.045760491743803
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.13248090613488428, 0.1744572986564926]
    - [0.13248090613488428, -0.1744572986564926]
    - [0.006223897663611841, 0.0]
    - [2.554015908573511e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.218536119003221e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13248090613488428, 0.1744572986564926]
  - [0.13248090613488428, -0.1744572986564926]
  - [0.006223897663611841, 0.0]
  - [2.554015908573511e-10, 0.0]
  arclength: 5.4081548573041545
  newton_iterations: 6
- parameter: 9.058773717092137
  piece: 0
  frequency_hz: 9.05877371709
  initial_state: [0.8407798086936639, -1.134987481863695, 70.85411173786223, 4.599384753886468]
  metrics:
    stroke_amplitude_deg: 89.86310200142796
    mean_lift_N: 0.04662880580142366
    mean_lift_gf: 4.754814926751099
    mean_drag_N: 0.025771184385209887
    lift_to_drag: 1.8093388764927694
    lift_coefficient: 1.3349507060830479
    aero_power_W: 0.17485079352317587
    damping_power_W: 0.0017689807836083695
    input_power_W: 0.17662167171716686
    rotation_amplitude_deg: 68.32531375462943
    alpha_midstroke_deg: 24.810525084868253
    flip_phase_deg: -17.17462569764853
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.1459488460507053, 0.16242994711197808]
    - [0.1459488460507053, -0.16242994711197808]
    - [1.3770912368121315e-05, 0.0]
    - [1.6057802054400293e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0742794834726767e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1459488460507053, 0.16242994711197808]
  - [0.1459488460507053, -0.16242994711197808]
  - [1.3770912368121315e-05, 0.0]
  - [1.6057802054400293e-07, 0.0]
  arclength: 5.513376789664884
  newton_iterations: 8
- parameter: 9.113976063938994
  piece: 0
  frequency_hz: 9.11397606394
  initial_state: [0.8161104869156169, -1.1374812104165957, 72.39352673588337, 7.65199972931266]
  metrics:
    stroke_amplitude_deg: 90.22845885665068
    mean_lift_N: 0.04753215001858927
    mean_lift_gf: 4.846930401165461
    mean_drag_N: 0.026219152527517747
    lift_to_drag: 1.8128789619993602
    lift_coefficient: 1.3335127856177942
    aero_power_W: 0.17994409680520906
    damping_power_W: 0.0017992367216271335
    input_power_W: 0.18174515078979067
    rotation_amplitude_deg: 68.36834447702421
    alpha_midstroke_deg: 24.771284048684432
    flip_phase_deg: -17.275660115944596
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.15199336608554925, 0.1565978530513454]
    - [0.15199336608554925, -0.1565978530513454]
    - [0.0006609059936672623, 0.0]
    - [3.3384836517653546e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.998962539451301e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15199336608554925, 0.1565978530513454]
  - [0.15199336608554925, -0.1565978530513454]
  - [0.0006609059936672623, 0.0]
  - [3.3384836517653546e-09, 0.0]
  arclength: 5.576509949081321
  newton_iterations: 5
- parameter: 9.186493306591874
  piece: 0
  frequency_hz: 9.18649330659
  initial_state: [0.7821664712161931, -1.139139323083032, 74.54966336098917, -2.864322768764784]
  metrics:
    stroke_amplitude_deg: 90.6674599692197
    mean_lift_N: 0.04869193659644563
    mean_lift_gf: 4.965195718868893
    mean_drag_N: 0.026793394354153413
    lift_to_drag: 1.8173112354798593
    lift_coefficient: 1.3315797888170386
    aero_power_W: 0.18658100827932353
    damping_power_W: 0.0018393859335525914
    input_power_W: 0.18842211329702996
    rotation_amplitude_deg: 68.42428100976356
    alpha_midstroke_deg: 24.75612837237944
    flip_phase_deg: -17.414010829695233
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1587082086913163, 0.14921410719269182]
    - [0.1587082086913163, -0.14921410719269182]
    - [0.0016776237789489154, 0.0]
    - [1.1899819843887138e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.12357962532696e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1587082086913163, 0.14921410719269182]
  - [0.1587082086913163, -0.14921410719269182]
  - [0.0016776237789489154, 0.0]
  - [1.1899819843887138e-09, 0.0]
  arclength: 5.65858305632269
  newton_iterations: 6
- parameter: 9.259354424444215
  piece: 0
  frequency_hz: 9.25935442444
  initial_state: [0.7463428448390416, -1.1358436566644354, 76.55913291219692, -7.191402063778749]
  metrics:
    stroke_amplitude_deg: 91.05775946163746
    mean_lift_N: 0.049823246499613116
    mean_lift_gf: 5.080557223885131
    mean_drag_N: 0.02735394209901822
    lift_to_drag: 1.8214283820320494
    lift_coefficient: 1.3296864950688634
    aero_power_W: 0.19315228611125465
    damping_power_W: 0.001879622655623212
    input_power_W: 0.19503353743042662
    rotation_amplitude_deg: 68.47720353429082
    alpha_midstroke_deg: 24.778437826091817
    flip_phase_deg: -17.551111693010593
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16458845833947566, 0.14204551399762647]
    - [0.16458845833947566, -0.14204551399762647]
    - [0.0023556767491998494, 0.0]
    - [8.344474133779486e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.350684555142401e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16458845833947566, 0.14204551399762647]
  - [0.16458845833947566, -0.14204551399762647]
  - [0.0023556767491998494, 0.0]
  - [8.344474133779486e-10, 0.0]
  arclength: 5.740656163564059
  newton_iterations: 7
- parameter: 9.30098034777318
  piece: 0
  frequency_hz: 9.30098034777
  initial_state: [0.7251711252978056, -1.1347475155567335, 77.56827661404797, -0.08748379592222527]
  metrics:
    stroke_amplitude_deg: 91.2570951197014
    mean_lift_N: 0.05045284675114423
    mean_lift_gf: 5.144758582303257
    mean_drag_N: 0.027666446654402783
    lift_to_drag: 1.8236113723377363
    lift_coefficient: 1.3286405808473891
    aero_power_W: 0.19684964287544168
    damping_power_W: 0.0019024257296708026
    input_power_W: 0.19875364890139696
    rotation_amplitude_deg: 68.50901072464701
    alpha_midstroke_deg: 24.78830295009406
    flip_phase_deg: -17.627045891687658
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16778008386241072, 0.13788559432718384]
    - [0.16778008386241072, -0.13788559432718384]
    - [0.002597132925555353, 0.0]
    - [7.397376753932527e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.951030299125261e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16778008386241072, 0.13788559432718384]
  - [0.16778008386241072, -0.13788559432718384]
  - [0.002597132925555353, 0.0]
  - [7.397376753932527e-10, 0.0]
  arclength: 5.78990002790888
  newton_iterations: 5
- parameter: 9.356093760828475
  piece: 0
  frequency_hz: 9.35609376083
  initial_state: [0.6964548623780095, -1.1368527576039669, 78.89656533200854, 9.545708115810385]
  metrics:
    stroke_amplitude_deg: 91.4959108930137
    mean_lift_N: 0.0512672834484825
    mean_lift_gf: 5.2278080127752595
    mean_drag_N: 0.028072414799919294
    lift_to_drag: 1.826251279552548
    lift_coefficient: 1.3272733541681467
    aero_power_W: 0.20166842205471083
    damping_power_W: 0.0019323051241836777
    input_power_W: 0.20360687146903605
    rotation_amplitude_deg: 68.54630580529589
    alpha_midstroke_deg: 24.76454050344921
    flip_phase_deg: -17.72597368072348
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17179897240332986, 0.1322157913114487]
    - [0.17179897240332986, -0.1322157913114487]
    - [0.0028398695578168024, 0.0]
    - [6.335260521396713e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.017722386878515e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17179897240332986, 0.1322157913114487]
  - [0.17179897240332986, -0.1322157913114487]
  - [0.0028398695578168024, 0.0]
  - [6.335260521396713e-10, 0.0]
  arclength: 5.853917051557147
  newton_iterations: 8
- parameter: 9.387665605018116
  piece: 0
  frequency_hz: 9.38766560502
  initial_state: [0.6795875235184383, -1.1391149927307003, 79.7222513759398, 9.104009795792336]
  metrics:
    stroke_amplitude_deg: 91.61736423054198
    mean_lift_N: 0.05172249292462016
    mean_lift_gf: 5.274226461087136
    mean_drag_N: 0.028299323318986918
    lift_to_drag: 1.8276936286288474
    lift_coefficient: 1.3265426291520936
    aero_power_W: 0.2043864989823264
    damping_power_W: 0.0019492910579266786
    input_power_W: 0.20634193656272318
    rotation_amplitude_deg: 68.56929452976185
    alpha_midstroke_deg: 24.764850836313627
    flip_phase_deg: -17.77980098780115
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17402836743687303, 0.12897302115456752]
    - [0.17402836743687303, -0.12897302115456752]
    - [0.0028943232497822763, 0.0]
    - [6.410388686760977e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9788042956762394e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17402836743687303, 0.12897302115456752]
  - [0.17402836743687303, -0.12897302115456752]
  - [0.0028943232497822763, 0.0]
  - [6.410388686760977e-10, 0.0]
  arclength: 5.892327265746108
  newton_iterations: 4
- parameter: 9.428904874002347
  piece: 0
  frequency_hz: 9.428904874
  initial_state: [0.6571155227459324, -1.1407342898387758, 80.87304746666179, 0.34659537863318923]
  metrics:
    stroke_amplitude_deg: 91.7603613241352
    mean_lift_N: 0.052304579414640784
    mean_lift_gf: 5.33358276421008
    mean_drag_N: 0.02859005743067763
    lift_to_drag: 1.829467448306594
    lift_coefficient: 1.3256215233239268
    aero_power_W: 0.2078845178301836
    damping_power_W: 0.0019712938633310645
    input_power_W: 0.2098619752426461
    rotation_amplitude_deg: 68.59875942531681
    alpha_midstroke_deg: 24.742493000153694
    flip_phase_deg: -17.84810022164749
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17689738519394943, 0.12463557000280175]
    - [0.17689738519394943, -0.12463557000280175]
    - [0.0029497300911755916, 0.0]
    - [6.477704748538857e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9369537403361252e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17689738519394943, 0.12463557000280175]
  - [0.17689738519394943, -0.12463557000280175]
  - [0.0029497300911755916, 0.0]
  - [6.477704748538857e-10, 0.0]
  arclength: 5.942260544191757
  newton_iterations: 4
- parameter: 9.483533281125105
  piece: 0
  frequency_hz: 9.48353328113
  initial_state: [0.6265913417042214, -1.1382954141550978, 82.3268209263106, -10.824553711901963]
  metrics:
    stroke_amplitude_deg: 91.92242106294316
    mean_lift_N: 0.0530527135420406
    mean_lift_gf: 5.409871214129249
    mean_drag_N: 0.028964923900321963
    lift_to_drag: 1.831619296657323
    lift_coefficient: 1.3244541221813328
    aero_power_W: 0.21241802748938443
    damping_power_W: 0.002000075629943928
    input_power_W: 0.21442428803506075
    rotation_amplitude_deg: 68.6309720873548
    alpha_midstroke_deg: 24.759369285847605
    flip_phase_deg: -17.93510807131129
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18042214889064923, 0.1190685343984654]
    - [0.18042214889064923, -0.1190685343984654]
    - [0.003041604841236138, 0.0]
    - [5.763384572999008e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8844287133087645e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18042214889064923, 0.1190685343984654]
  - [0.18042214889064923, -0.1190685343984654]
  - [0.003041604841236138, 0.0]
  - [5.763384572999008e-10, 0.0]
  arclength: 6.0071738061710995
  newton_iterations: 5
- parameter: 9.557821843769979
  piece: 0
  frequency_hz: 9.55782184377
  initial_state: [0.5838692172251467, -1.134765807066611, 83.88534364448343, 2.3930326354978826]
  metrics:
    stroke_amplitude_deg: 92.09258407811127
    mean_lift_N: 0.05402557776632612
    mean_lift_gf: 5.509075756382263
    mean_drag_N: 0.029454805603452348
    lift_to_drag: 1.834185514366249
    lift_coefficient: 1.3229542034961184
    aero_power_W: 0.21837943487539233
    damping_power_W: 0.0020385062567724946
    input_power_W: 0.22042416148094002
    rotation_amplitude_deg: 68.68077570202819
    alpha_midstroke_deg: 24.752834403349393
    flip_phase_deg: -18.047405176809633
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18545750271026548, 0.11051056695657975]
    - [0.18545750271026548, -0.11051056695657975]
    - [0.002954854702324401, 0.0]
    - [5.048155705509903e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8219904448793012e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18545750271026548, 0.11051056695657975]
  - [0.18545750271026548, -0.11051056695657975]
  - [0.002954854702324401, 0.0]
  - [5.048155705509903e-10, 0.0]
  arclength: 6.091561046744245
  newton_iterations: 9
- parameter: 9.59800076851176
  piece: 0
  frequency_hz: 9.59800076851
  initial_state: [0.5602276271866343, -1.137221824330268, 84.69053628868194, 12.349106023953105]
  metrics:
    stroke_amplitude_deg: 92.15985200401825
    mean_lift_N: 0.05452923490490771
    mean_lift_gf: 5.560434491381635
    mean_drag_N: 0.029709590341157256
    lift_to_drag: 1.8354085087927763
    lift_coefficient: 1.3221991610885524
    aero_power_W: 0.22149632404388095
    damping_power_W: 0.0020589738234015847
    input_power_W: 0.22356154010095033
    rotation_amplitude_deg: 68.70443145735518
    alpha_midstroke_deg: 24.752342313982943
    flip_phase_deg: -18.105309454224624
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18778211883189577, 0.10540130361473272]
    - [0.18778211883189577, -0.10540130361473272]
    - [0.0029811001271638714, 0.0]
    - [-6.58149240454884e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.792176894550897e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18778211883189577, 0.10540130361473272]
  - [0.18778211883189577, -0.10540130361473272]
  - [0.0029811001271638714, 0.0]
  - [-6.58149240454884e-10, 0.0]
  arclength: 6.142193391088133
  newton_iterations: 5
- parameter: 9.651315256498727
  piece: 0
  frequency_hz: 9.6513152565
  initial_state: [0.5282686444568121, -1.1419418075599352, 85.96677705774401, 6.385515793242183]
  metrics:
    stroke_amplitude_deg: 92.22232501762544
    mean_lift_N: 0.055171703773742684
    mean_lift_gf: 5.625948083570096
    mean_drag_N: 0.030035998626998614
    lift_to_drag: 1.8368526533407885
    lift_coefficient: 1.3212464365975536
    aero_power_W: 0.22550502949889834
    damping_power_W: 0.0020857709288468326
    input_power_W: 0.22759707509051832
    rotation_amplitude_deg: 68.73687995851378
    alpha_midstroke_deg: 24.743268243777706
    flip_phase_deg: -18.179396479790917
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1915440254811393, 0.09937867464678785]
    - [0.1915440254811393, -0.09937867464678785]
    - [0.0027771439986530107, 0.0]
    - [6.426731121512865e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.75691713993324e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1915440254811393, 0.09937867464678785]
  - [0.1915440254811393, -0.09937867464678785]
  - [0.0027771439986530107, 0.0]
  - [6.426731121512865e-10, 0.0]
  arclength: 6.208015438735187
  newton_iterations: 5
- parameter: 9.683431003667854
  piece: 0
  frequency_hz: 9.68343100367
  initial_state: [0.5086734700922946, -1.1420950807360675, 86.79461361388104, -5.591944773027515]
  metrics:
    stroke_amplitude_deg: 92.24533669705806
    mean_lift_N: 0.05554392641014632
    mean_lift_gf: 5.663904229287914
    mean_drag_N: 0.03022601100434008
    lift_to_drag: 1.8376201345976781
    lift_coefficient: 1.3206927151582157
    aero_power_W: 0.227845329830864
    damping_power_W: 0.0021016919160602742
    input_power_W: 0.22995331733557275
    rotation_amplitude_deg: 68.7558952883302
    alpha_midstroke_deg: 24.74717955660211
    flip_phase_deg: -18.22263948278791
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19358764728236116, 0.09530639886921675]
    - [0.19358764728236116, -0.09530639886921675]
    - [0.0026585220504075444, 0.0]
    - [6.402772502615634e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7377681354738593e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19358764728236116, 0.09530639886921675]
  - [0.19358764728236116, -0.09530639886921675]
  - [0.0026585220504075444, 0.0]
  - [6.402772502615634e-10, 0.0]
  arclength: 6.250799769705773
  newton_iterations: 4
- parameter: 9.726542154680434
  piece: 0
  frequency_hz: 9.72654215468
  initial_state: [0.4818938368338963, -1.1382066772252823, 87.76620496756654, -14.860992833761655]
  metrics:
    stroke_amplitude_deg: 92.25630605626604
    mean_lift_N: 0.05602420456890839
    mean_lift_gf: 5.712878971810801
    mean_drag_N: 0.03047037338561649
    lift_to_drag: 1.8386451606580758
    lift_coefficient: 1.3200160161403673
    aero_power_W: 0.2308929905319876
    damping_power_W: 0.0021229255069370773
    input_power_W: 0.2330185650823251
    rotation_amplitude_deg: 68.7774693357346
    alpha_midstroke_deg: 24.719495954075036
    flip_phase_deg: -18.278486868311504
    flip_duration: 0.132
    floquet_multipliers:
    - [0.19628747139613678, 0.08939015477832754]
    - [0.19628747139613678, -0.08939015477832754]
    - [0.0024297771822509306, 0.0]
    - [4.597070455069917e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1368379165307284e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19628747139613678, 0.08939015477832754]
  - [0.19628747139613678, -0.08939015477832754]
  - [0.0024297771822509306, 0.0]
  - [4.597070455069917e-10, 0.0]
  arclength: 6.306419399967534
  newton_iterations: 6
- parameter: 9.77026481428673
  piece: 0
  frequency_hz: 9.77026481429
  initial_state: [0.45441522464746187, -1.1343770948122003, 88.48305972239172, -4.94025477131346]
  metrics:
    stroke_amplitude_deg: 92.24923829966907
    mean_lift_N: 0.05649035504193141
    mean_lift_gf: 5.760413091313691
    mean_drag_N: 0.030710611272228166
    lift_to_drag: 1.8394409196607577
    lift_coefficient: 1.3193153870207408
    aero_power_W: 0.2338697110195093
    damping_power_W: 0.0021440942547165977
    input_power_W: 0.23601643620223772
    rotation_amplitude_deg: 68.79947730292623
    alpha_midstroke_deg: 24.759931215814152
    flip_phase_deg: -18.33471241969074
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.199070287405448, 0.08347629514738968]
    - [0.199070287405448, -0.08347629514738968]
    - [0.002110153070552776, 0.0]
    - [7.531793808698959e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1147223702588448e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.199070287405448, 0.08347629514738968]
  - [0.199070287405448, -0.08347629514738968]
  - [0.002110153070552776, 0.0]
  - [7.531793808698959e-10, 0.0]
  arclength: 6.362039030229295
  newton_iterations: 6
- parameter: 9.813001330987822
  piece: 0
  frequency_hz: 9.81300133099
  initial_state: [0.42728722458902685, -1.1356253048246612, 89.09706532529769, 12.069356150303923]
  metrics:
    stroke_amplitude_deg: 92.22380048372278
    mean_lift_N: 0.05692467957972094
    mean_lift_gf: 5.804701868601503
    mean_drag_N: 0.03093735408190074
    lift_to_drag: 1.839998321415067
    lift_coefficient: 1.3186314202779603
    aero_power_W: 0.2366636834214533
    damping_power_W: 0.0021645285134558523
    input_power_W: 0.2388323668242079
    rotation_amplitude_deg: 68.82500286810127
    alpha_midstroke_deg: 24.732560726858125
    flip_phase_deg: -18.389481554624208
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20178184298241542, 0.07716126136853421]
    - [0.20178184298241542, -0.07716126136853421]
    - [0.0017459614403060738, 0.0]
    - [1.1558219185368907e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7396675978135793e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20178184298241542, 0.07716126136853421]
  - [0.20178184298241542, -0.07716126136853421]
  - [0.0017459614403060738, 0.0]
  - [1.1558219185368907e-09, 0.0]
  arclength: 6.417658660491056
  newton_iterations: 7
- parameter: 9.836922601620468
  piece: 0
  frequency_hz: 9.83692260162
  initial_state: [0.41194969165994527, -1.138568277290417, 89.4920086984199, 17.599073686168065]
  metrics:
    stroke_amplitude_deg: 92.2000963649486
    mean_lift_N: 0.057157224660309223
    mean_lift_gf: 5.828414867493917
    mean_drag_N: 0.03105850511542848
    lift_to_drag: 1.840308297127799
    lift_coefficient: 1.3182641617499635
    aero_power_W: 0.23817377930377345
    damping_power_W: 0.002175871298648593
    input_power_W: 0.24035377103628972
    rotation_amplitude_deg: 68.83629970922689
    alpha_midstroke_deg: 24.741212593767585
    flip_phase_deg: -18.4196876457931
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20328717924540585, 0.07331329199222415]
    - [0.20328717924540585, -0.07331329199222415]
    - [0.0014819362601341615, 0.0]
    - [1.3243535453626296e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7143204576752486e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20328717924540585, 0.07331329199222415]
  - [0.20328717924540585, -0.07331329199222415]
  - [0.0014819362601341615, 0.0]
  - [1.3243535453626296e-09, 0.0]
  arclength: 6.451030438648113
  newton_iterations: 4
- parameter: 9.868168649235562
  piece: 0
  frequency_hz: 9.86816864924
  initial_state: [0.3917505093657094, -1.1427430924500386, 90.13421867579461, 13.297385742732077]
  metrics:
    stroke_amplitude_deg: 92.15979212969175
    mean_lift_N: 0.05744981901135883
    mean_lift_gf: 5.858251187853021
    mean_drag_N: 0.03121156343133746
    lift_to_drag: 1.840658163047266
    lift_coefficient: 1.317786750944253
    aero_power_W: 0.24008709502054973
    damping_power_W: 0.002190595231166494
    input_power_W: 0.24228179914752496
    rotation_amplitude_deg: 68.85124406797003
    alpha_midstroke_deg: 24.766214812046577
    flip_phase_deg: -18.45938701461652
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20524717676836202, 0.06806695552356141]
    - [0.20524717676836202, -0.06806695552356141]
    - [0.0011144085536065377, 0.0]
    - [1.760258711613554e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.695916004912849e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20524717676836202, 0.06806695552356141]
  - [0.20524717676836202, -0.06806695552356141]
  - [0.0011144085536065377, 0.0]
  - [1.760258711613554e-09, 0.0]
  arclength: 6.494413750252286
  newton_iterations: 3
- parameter: 9.909164108373966
  piece: 0
  frequency_hz: 9.90916410837
  initial_state: [0.3649060403219797, -1.1440000331874287, 91.0908533585855, -7.148155358502432]
  metrics:
    stroke_amplitude_deg: 92.0905166241189
    mean_lift_N: 0.05781380763804237
    mean_lift_gf: 5.895367698249899
    mean_drag_N: 0.031402938546672525
    lift_to_drag: 1.841031773256403
    lift_coefficient: 1.3171653083198684
    aero_power_W: 0.24249219008012377
    damping_power_W: 0.002209816439287064
    input_power_W: 0.24470609136823673
    rotation_amplitude_deg: 68.87315393618971
    alpha_midstroke_deg: 24.74256557250575
    flip_phase_deg: -18.51254322865029
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.20782711664843917, 0.060374597750111364]
    - [0.20782711664843917, -0.060374597750111364]
    - [0.0006064303191942366, 0.0]
    - [3.3034269565406576e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6692877578422372e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20782711664843917, 0.060374597750111364]
  - [0.20782711664843917, -0.060374597750111364]
  - [0.0006064303191942366, 0.0]
  - [3.3034269565406576e-09, 0.0]
  arclength: 6.550812055337711
  newton_iterations: 4
- parameter: 9.97055423568843
  piece: 0
  frequency_hz: 9.97055423569
  initial_state: [0.3240091388289607, -1.1355707275865805, 92.13237436902969, -17.026581137734947]
  metrics:
    stroke_amplitude_deg: 91.95171294030338
    mean_lift_N: 0.058313840479479795
    mean_lift_gf: 5.946356857793415
    mean_drag_N: 0.03166819763117948
    lift_to_drag: 1.8414006745387328
    lift_coefficient: 1.3162123674547113
    aero_power_W: 0.24586121930248592
    damping_power_W: 0.002238540489308743
    input_power_W: 0.2481017433514006
    rotation_amplitude_deg: 68.9006082586646
    alpha_midstroke_deg: 24.461192975723034
    flip_phase_deg: -18.59743074060243
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21162656948639602, 0.04702023747358215]
    - [0.21162656948639602, -0.04702023747358215]
    - [2.252911204256247e-05, 0.0]
    - [9.225977522762992e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.994944248010038e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21162656948639602, 0.04702023747358215]
  - [0.21162656948639602, -0.04702023747358215]
  - [2.252911204256247e-05, 0.0]
  - [9.225977522762992e-08, 0.0]
  arclength: 6.624129851948764
  newton_iterations: 8
- parameter: 10.000620847193314
  piece: 0
  frequency_hz: 10.0006208472
  initial_state: [0.3039793664378863, -1.1329200279435374, 92.40408694543454, -3.7470314776385347]
  metrics:
    stroke_amplitude_deg: 91.87337427768087
    mean_lift_N: 0.05854142169021396
    mean_lift_gf: 5.969563682828892
    mean_drag_N: 0.03178506674114016
    lift_to_drag: 1.8417901137971318
    lift_coefficient: 1.315656687103334
    aero_power_W: 0.24740849894776368
    damping_power_W: 0.0022523280021417105
    input_power_W: 0.24966778833928266
    rotation_amplitude_deg: 68.91449230505225
    alpha_midstroke_deg: 24.482712475434035
    flip_phase_deg: -18.643241791919227
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21352033692929834, 0.0387328964210084]
    - [0.21352033692929834, -0.0387328964210084]
    - [6.381268355915635e-05, 0.0]
    - [3.376444383911772e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7882609220741757e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21352033692929834, 0.0387328964210084]
  - [0.21352033692929834, -0.0387328964210084]
  - [6.381268355915635e-05, 0.0]
  - [3.376444383911772e-08, 0.0]
  arclength: 6.668120529915396
  newton_iterations: 7
- parameter: 10.016841135675302
  piece: 0
  frequency_hz: 10.0168411357
  initial_state: [0.2930403570804921, -1.1329869044758398, 92.53771789797618, 4.668693136149052]
  metrics:
    stroke_amplitude_deg: 91.82517673521595
    mean_lift_N: 0.058656912479830105
    mean_lift_gf: 5.981340465891013
    mean_drag_N: 0.03184677174489116
    lift_to_drag: 1.8418479885403083
    lift_coefficient: 1.3153661232879679
    aero_power_W: 0.24821287589298627
    damping_power_W: 0.0022599490116945076
    input_power_W: 0.2504798145937834
    rotation_amplitude_deg: 68.92201147394987
    alpha_midstroke_deg: 24.495514468471292
    flip_phase_deg: -18.6698058318267
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21457039815090892, 0.033301054490953]
    - [0.21457039815090892, -0.033301054490953]
    - [0.0002726977354403188, 0.0]
    - [8.423553838297092e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.790519912328614e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21457039815090892, 0.033301054490953]
  - [0.21457039815090892, -0.033301054490953]
  - [0.0002726977354403188, 0.0]
  - [8.423553838297092e-09, 0.0]
  arclength: 6.694514936695375
  newton_iterations: 4
- parameter: 10.037850385204084
  piece: 0
  frequency_hz: 10.0378503852
  initial_state: [0.278572221445432, -1.1349967617946302, 92.69854515909405, 16.66651867164196]
  metrics:
    stroke_amplitude_deg: 91.75191095524549
    mean_lift_N: 0.05879438617324159
    mean_lift_gf: 5.995358881293978
    mean_drag_N: 0.03192614527961677
    lift_to_drag: 1.8415748490244086
    lift_coefficient: 1.3150333255174524
    aero_power_W: 0.24921979687311596
    damping_power_W: 0.002270458864344386
    input_power_W: 0.2514857886187162
    rotation_amplitude_deg: 68.93029115709561
    alpha_midstroke_deg: 24.504524557406906
    flip_phase_deg: -18.708199058727704
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21591368784684709, 0.02401862637507848]
    - [0.21591368784684709, -0.02401862637507848]
    - [0.001076190965449259, 0.0]
    - [1.8843566701812036e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.776290727482501e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21591368784684709, 0.02401862637507848]
  - [0.21591368784684709, -0.02401862637507848]
  - [0.001076190965449259, 0.0]
  - [1.8843566701812036e-09, 0.0]
  arclength: 6.728827665509348
  newton_iterations: 6
- parameter: 10.066490980643335
  piece: 0
  frequency_hz: 10.0664909806
  initial_state: [0.25910486574872865, -1.1403379279568484, 93.03500638488642, 24.42965216905293]
  metrics:
    stroke_amplitude_deg: 91.65351471720007
    mean_lift_N: 0.05897693543455649
    mean_lift_gf: 6.013973725436973
    mean_drag_N: 0.03202361477088797
    lift_to_drag: 1.8416701504969153
    lift_coefficient: 1.3144386110766901
    aero_power_W: 0.2505393606155
    damping_power_W: 0.0022842483465876015
    input_power_W: 0.2528191582553009
    rotation_amplitude_deg: 68.94438484971279
    alpha_midstroke_deg: 24.455901004747428
    flip_phase_deg: -18.765214865561553
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2309970252641832, 0.0]
    - [0.20417039340621335, 0.0]
    - [0.0029628167829809393, 0.0]
    - [2.978915061676718e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7604309805510625e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2309970252641832, 0.0]
  - [0.20417039340621335, 0.0]
  - [0.0029628167829809393, 0.0]
  - [2.978915061676718e-10, 0.0]
  arclength: 6.763140394323321
  newton_iterations: 4
- parameter: 10.102177512907367
  piece: 0
  frequency_hz: 10.1021775129
  initial_state: [0.2347019797051823, -1.1462528218591999, 93.71064681466203, 10.083319100380795]
  metrics:
    stroke_amplitude_deg: 91.52010862302392
    mean_lift_N: 0.05918413830358184
    mean_lift_gf: 6.035102537929042
    mean_drag_N: 0.03213310338379909
    lift_to_drag: 1.8418432106194065
    lift_coefficient: 1.3135749417470932
    aero_power_W: 0.2520918130038439
    damping_power_W: 0.0023017195572339064
    input_power_W: 0.25438893347770375
    rotation_amplitude_deg: 68.96153207145795
    alpha_midstroke_deg: 24.44461450404342
    flip_phase_deg: -18.84787630944135
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2528273274231564, 0.0]
    - [0.18797591050306484, 0.0]
    - [0.007419795462496361, 0.0]
    - [2.4892878580344374e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.807894435975297e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2528273274231564, 0.0]
  - [0.18797591050306484, 0.0]
  - [0.007419795462496361, 0.0]
  - [2.4892878580344374e-10, 0.0]
  arclength: 6.8077469417814855
  newton_iterations: 6
- parameter: 10.137594776794492
  piece: 0
  frequency_hz: 10.1375947768
  initial_state: [0.21014822229485736, -1.144996895278337, 94.45325708514699, -17.84073447761726]
  metrics:
    stroke_amplitude_deg: 91.37306321055527
    mean_lift_N: 0.059364001952870504
    mean_lift_gf: 6.053443525859545
    mean_drag_N: 0.03222774440636418
    lift_to_drag: 1.842015413934696
    lift_coefficient: 1.3125912892693337
    aero_power_W: 0.25352207102578744
    damping_power_W: 0.0023197527338549937
    input_power_W: 0.255837252369474
    rotation_amplitude_deg: 68.97880901028849
    alpha_midstroke_deg: 24.45290215329545
    flip_phase_deg: -18.948849524890104
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.26853635235264384, 0.0]
    - [0.1787431572908328, 0.0]
    - [0.013661716926372114, 0.0]
    - [9.390643178143538e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7868352345393136e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.26853635235264384, 0.0]
  - [0.1787431572908328, 0.0]
  - [0.013661716926372114, 0.0]
  - [9.390643178143538e-11, 0.0]
  arclength: 6.8523534892396505
  newton_iterations: 3
- parameter: 10.190666058776845
  piece: 0
  frequency_hz: 10.1906660588
  initial_state: [0.17312259773118194, -1.1332815904869729, 94.96508002070907, -20.369813409995427]
  metrics:
    stroke_amplitude_deg: 91.12558386461038
    mean_lift_N: 0.059593127081359575
    mean_lift_gf: 6.07680778669164
    mean_drag_N: 0.03234660070615657
    lift_to_drag: 1.8423304390688924
    lift_coefficient: 1.311061178435319
    aero_power_W: 0.25543255719893504
    damping_power_W: 0.0023461405760504543
    input_power_W: 0.2577860506061134
    rotation_amplitude_deg: 69.00260721812957
    alpha_midstroke_deg: 24.480071587168897
    flip_phase_deg: -19.11330815598282
    flip_duration: 0.132
    floquet_multipliers:
    - [0.28832111238853003, 0.0]
    - [0.17151052103099174, 0.0]
    - [0.009140378062078111, 0.0]
    - [3.1790884620468743e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8522998473516685e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.28832111238853003, 0.0]
  - [0.17151052103099174, 0.0]
  - [0.009140378062078111, 0.0]
  - [3.1790884620468743e-09, 0.0]
  arclength: 6.910342000935264
  newton_iterations: 7
- parameter: 10.219374661203354
  piece: 0
  frequency_hz: 10.2193746612
  initial_state: [0.1530164222713032, -1.1300942202266384, 95.01399932764905, -4.128176261950977]
  metrics:
    stroke_amplitude_deg: 90.9703974148469
    mean_lift_N: 0.059696620259847746
    mean_lift_gf: 6.087361153895341
    mean_drag_N: 0.032405534267134085
    lift_to_drag: 1.8421736166341336
    lift_coefficient: 1.3104289783589351
    aero_power_W: 0.2563307397387567
    damping_power_W: 0.002359366826003059
    input_power_W: 0.2586972478006591
    rotation_amplitude_deg: 69.01550549687896
    alpha_midstroke_deg: 24.48546728456334
    flip_phase_deg: -19.188597728143137
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.29562043003812694, 0.0]
    - [0.16968603224891388, 0.0]
    - [0.0023013582349147334, 0.0]
    - [1.3507563983670848e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.760460716173115e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29562043003812694, 0.0]
  - [0.16968603224891388, 0.0]
  - [0.0023013582349147334, 0.0]
  - [1.3507563983670848e-09, 0.0]
  arclength: 6.945135107952633
  newton_iterations: 3
- parameter: 10.255729275379661
  piece: 0
  frequency_hz: 10.2557292754
  initial_state: [0.12766546352074665, -1.1323177035255865, 95.06573121014164, 18.496464020356456]
  metrics:
    stroke_amplitude_deg: 90.75644793485972
    mean_lift_N: 0.05981525401728283
    mean_lift_gf: 6.099458430481646
    mean_drag_N: 0.03247735161824079
    lift_to_drag: 1.8417528227174718
    lift_coefficient: 1.3098948857255668
    aero_power_W: 0.25733023412241407
    damping_power_W: 0.0023741961680095887
    input_power_W: 0.25971390237887754
    rotation_amplitude_deg: 69.0285143167206
    alpha_midstroke_deg: 24.528295866802498
    flip_phase_deg: -19.255525406035094
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.30322022817540933, 0.0]
    - [0.16718970463953084, 0.0]
    - [4.561340411634751e-05, 0.0]
    - [3.347615955444793e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6471241497346396e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.30322022817540933, 0.0]
  - [0.16718970463953084, 0.0]
  - [4.561340411634751e-05, 0.0]
  - [3.347615955444793e-08, 0.0]
  arclength: 6.990366147075212
  newton_iterations: 6
- parameter: 10.29286061828452
  piece: 0
  frequency_hz: 10.2928606183
  initial_state: [0.10178958911811854, -1.1416246789668394, 95.22696455357149, 33.81948206023826]
  metrics:
    stroke_amplitude_deg: 90.51628575471265
    mean_lift_N: 0.059917007780359605
    mean_lift_gf: 6.109834426675736
    mean_drag_N: 0.03254985298583222
    lift_to_drag: 1.840776602168966
    lift_coefficient: 1.3095951403089694
    aero_power_W: 0.2581928723487308
    damping_power_W: 0.002387935849475527
    input_power_W: 0.26058928696081207
    rotation_amplitude_deg: 69.03889518335477
    alpha_midstroke_deg: 24.51998000127296
    flip_phase_deg: -19.300670740270323
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.31068988318793966, 0.0]
    - [0.1641530048421985, 0.0]
    - [0.001887280403211474, 0.0]
    - [1.3492384156807517e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2536880946436765e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.31068988318793966, 0.0]
  - [0.1641530048421985, 0.0]
  - [0.001887280403211474, 0.0]
  - [1.3492384156807517e-09, 0.0]
  arclength: 7.0355971861977915
  newton_iterations: 7
- parameter: 10.311235154395577
  piece: 0
  frequency_hz: 10.3112351544
  initial_state: [0.08897021545249048, -1.1466138226934834, 95.4719344856855, 26.639215928976338]
  metrics:
    stroke_amplitude_deg: 90.39042454733999
    mean_lift_N: 0.05996000932512329
    mean_lift_gf: 6.114219363913598
    mean_drag_N: 0.032582437505381694
    lift_to_drag: 1.840255484729146
    lift_coefficient: 1.309507613620284
    aero_power_W: 0.25856216815001043
    damping_power_W: 0.002394302128086783
    input_power_W: 0.26096482734932164
    rotation_amplitude_deg: 69.04252911690926
    alpha_midstroke_deg: 24.47388526061526
    flip_phase_deg: -19.31678096597523
    flip_duration: 0.133
    floquet_multipliers:
    - [0.31423118585402865, 0.0]
    - [0.16291835385717088, 0.0]
    - [0.003048337135718059, 0.0]
    - [9.876699404488399e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2023745534252695e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.31423118585402865, 0.0]
  - [0.16291835385717088, 0.0]
  - [0.003048337135718059, 0.0]
  - [9.876699404488399e-10, 0.0]
  arclength: 7.062735809671339
  newton_iterations: 3
- parameter: 10.33435020590012
  piece: 0
  frequency_hz: 10.3343502059
  initial_state: [0.07279414281740323, -1.1499798144737405, 95.8862568947458, 4.9595297242880605]
  metrics:
    stroke_amplitude_deg: 90.2255102397999
    mean_lift_N: 0.06000659263121423
    mean_lift_gf: 6.118969539161103
    mean_drag_N: 0.032620820244443044
    lift_to_drag: 1.8395182028396835
    lift_coefficient: 1.3094426890226456
    aero_power_W: 0.2589727922350514
    damping_power_W: 0.002401985364005807
    input_power_W: 0.26138271357116477
    rotation_amplitude_deg: 69.0486099668624
    alpha_midstroke_deg: 24.478548585653893
    flip_phase_deg: -19.332571524028477
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.3176815978984462, 0.0]
    - [0.16137215377892386, 0.0]
    - [0.004157957141750594, 0.0]
    - [4.123163496182103e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.036150325001803e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3176815978984462, 0.0]
  - [0.16137215377892386, 0.0]
  - [0.004157957141750594, 0.0]
  - [4.123163496182103e-10, 0.0]
  arclength: 7.09801602018695
  newton_iterations: 3
- parameter: 10.366370012883994
  piece: 0
  frequency_hz: 10.3663700129
  initial_state: [0.050289973015996255, -1.1463696311865028, 96.4158607227476, -29.12060537733638]
  metrics:
    stroke_amplitude_deg: 89.98719287627296
    mean_lift_N: 0.060056917995580536
    mean_lift_gf: 6.124101298157937
    mean_drag_N: 0.032667923828301824
    lift_to_drag: 1.8384063312756436
    lift_coefficient: 1.309365190918415
    aero_power_W: 0.25944802120707505
    damping_power_W: 0.002412268533156916
    input_power_W: 0.2618689652161453
    rotation_amplitude_deg: 69.05446685592892
    alpha_midstroke_deg: 24.49547926494115
    flip_phase_deg: -19.35122960778235
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.32314597899834907, 0.0]
    - [0.15896227447819675, 0.0]
    - [0.005264461399937168, 0.0]
    - [1.2907053009150508e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.312907242043042e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.32314597899834907, 0.0]
  - [0.15896227447819675, 0.0]
  - [0.005264461399937168, 0.0]
  - [1.2907053009150508e-11, 0.0]
  arclength: 7.143880293857245
  newton_iterations: 3
- parameter: 10.416463217311346
  piece: 0
  frequency_hz: 10.4164632173
  initial_state: [0.014884203528473732, -1.130474402421836, 96.4771861532381, -29.43111809895352]
  metrics:
    stroke_amplitude_deg: 89.58368364031472
    mean_lift_N: 0.06009726583939158
    mean_lift_gf: 6.12821563320722
    mean_drag_N: 0.03272623184960849
    lift_to_drag: 1.8363637498984027
    lift_coefficient: 1.3093895873695491
    aero_power_W: 0.2599491906184691
    damping_power_W: 0.0024276634848941912
    input_power_W: 0.26238169841066167
    rotation_amplitude_deg: 69.063293539025
    alpha_midstroke_deg: 24.489270491591842
    flip_phase_deg: -19.370306229189833
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.3338884731990416, 0.0]
    - [0.1561501444068847, 0.0]
    - [0.005018995675317987, 0.0]
    - [1.7375229281396181e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8462824685236794e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3338884731990416, 0.0]
  - [0.1561501444068847, 0.0]
  - [0.005018995675317987, 0.0]
  - [1.7375229281396181e-09, 0.0]
  arclength: 7.203503849628629
  newton_iterations: 7
- parameter: 10.443718042367436
  piece: 0
  frequency_hz: 10.4437180424
  initial_state: [-0.0042816121874709795, -1.1252713577661502, 96.3214746475536, -14.059964817553007]
  metrics:
    stroke_amplitude_deg: 89.35512805140021
    mean_lift_N: 0.06010125636991627
    mean_lift_gf: 6.128622554074661
    mean_drag_N: 0.032746514171794534
    lift_to_drag: 1.8353482161372499
    lift_coefficient: 1.3093232570932505
    aero_power_W: 0.26011409616331466
    damping_power_W: 0.002435939448085555
    input_power_W: 0.2625572214767176
    rotation_amplitude_deg: 69.06705711747838
    alpha_midstroke_deg: 24.54539706850886
    flip_phase_deg: -19.384387813568008
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.33875114183221045, 0.0]
    - [0.15423391034858933, 0.0]
    - [0.004852802475137934, 0.0]
    - [5.889781558925567e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7368758996571257e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.33875114183221045, 0.0]
  - [0.15423391034858933, 0.0]
  - [0.004852802475137934, 0.0]
  - [5.889781558925567e-10, 0.0]
  arclength: 7.239277983091459
  newton_iterations: 5
- parameter: 10.482255795111943
  piece: 0
  frequency_hz: 10.4822557951
  initial_state: [-0.03133979483044608, -1.1246043953351235, 96.07205269408892, 10.919207186432477]
  metrics:
    stroke_amplitude_deg: 89.01356585724659
    mean_lift_N: 0.06007989285129551
    mean_lift_gf: 6.1264440814442755
    mean_drag_N: 0.03276562942599342
    lift_to_drag: 1.8336254759578436
    lift_coefficient: 1.3092416583719126
    aero_power_W: 0.26019497093274013
    damping_power_W: 0.002447603157288813
    input_power_W: 0.26265004711533396
    rotation_amplitude_deg: 69.0714381688873
    alpha_midstroke_deg: 24.555049554307363
    flip_phase_deg: -19.405950449206703
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.3460602377887439, 0.0]
    - [0.15200978251100364, 0.0]
    - [0.003137683494338983, 0.0]
    - [9.382320706452713e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8452404205108818e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3460602377887439, 0.0]
  - [0.15200978251100364, 0.0]
  - [0.003137683494338983, 0.0]
  - [9.382320706452713e-10, 0.0]
  arclength: 7.285784356593139
  newton_iterations: 2
- parameter: 10.512302882618856
  piece: 0
  frequency_hz: 10.5123028826
  initial_state: [-0.05239162576585458, -1.1305222200893144, 95.85668386227864, 33.18587061750729]
  metrics:
    stroke_amplitude_deg: 88.73228970872627
    mean_lift_N: 0.060039531556727546
    mean_lift_gf: 6.122328374799503
    mean_drag_N: 0.0327709503162821
    lift_to_drag: 1.8320961393328035
    lift_coefficient: 1.3091540648471385
    aero_power_W: 0.2601353493065048
    damping_power_W: 0.0024569386938976833
    input_power_W: 0.2625940388926845
    rotation_amplitude_deg: 69.07653292658493
    alpha_midstroke_deg: 24.503384787393536
    flip_phase_deg: -19.42684002039032
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.35265215150990564, 0.0]
    - [0.15005489906688946, 0.0]
    - [0.001317837425579268, 0.0]
    - [5.593722192189627e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.667677185017849e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.35265215150990564, 0.0]
  - [0.15005489906688946, 0.0]
  - [0.001317837425579268, 0.0]
  - [5.593722192189627e-09, 0.0]
  arclength: 7.322989455394482
  newton_iterations: 5
- parameter: 10.546084196077423
  piece: 0
  frequency_hz: 10.5460841961
  initial_state: [-0.07613071652994105, -1.1442502766263116, 95.76060016974179, 47.621529137634255]
  metrics:
    stroke_amplitude_deg: 88.40246804812126
    mean_lift_N: 0.05996499505591097
    mean_lift_gf: 6.114727766965372
    mean_drag_N: 0.03276030780895319
    lift_to_drag: 1.830416106149128
    lift_coefficient: 1.308877870177645
    aero_power_W: 0.2599417177883333
    damping_power_W: 0.002468408543857948
    input_power_W: 0.2624037098643116
    rotation_amplitude_deg: 69.0813585085927
    alpha_midstroke_deg: 24.585080147820218
    flip_phase_deg: -19.469943350832562
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3645522657317979, 0.0]
    - [0.14721932084432718, 0.0]
    - [6.9290684488648945e-06, 0.0]
    - [1.0232698097031043e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4452656873497198e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3645522657317979, 0.0]
  - [0.14721932084432718, 0.0]
  - [6.9290684488648945e-06, 0.0]
  - [1.0232698097031043e-06, 0.0]
  arclength: 7.371356083836228
  newton_iterations: 8
- parameter: 10.560897534722743
  piece: 0
  frequency_hz: 10.5608975347
  initial_state: [-0.08650867335136558, -1.150194883414776, 95.91209995296505, 36.69394058872807]
  metrics:
    stroke_amplitude_deg: 88.25628002960829
    mean_lift_N: 0.05992462543810999
    mean_lift_gf: 6.110611211587034
    mean_drag_N: 0.03274945868973586
    lift_to_drag: 1.8297897991483811
    lift_coefficient: 1.308654506538464
    aero_power_W: 0.2598209269219345
    damping_power_W: 0.0024736672392656747
    input_power_W: 0.2622887740791124
    rotation_amplitude_deg: 69.08492375624095
    alpha_midstroke_deg: 24.570093984041467
    flip_phase_deg: -19.497304624802116
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3631189709728945, 0.0]
    - [0.14622576909728383, 0.0]
    - [0.00033388088117494583, 0.0]
    - [1.825799470930801e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2189596593312072e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3631189709728945, 0.0]
  - [0.14622576909728383, 0.0]
  - [0.00033388088117494583, 0.0]
  - [1.825799470930801e-08, 0.0]
  arclength: 7.400376060901276
  newton_iterations: 3
- parameter: 10.57913065285831
  piece: 0
  frequency_hz: 10.5791306529
  initial_state: [-0.09935186250691024, -1.1543755525605692, 96.21055740583809, 9.838859684212505]
  metrics:
    stroke_amplitude_deg: 88.07290204057595
    mean_lift_N: 0.05986488846028678
    mean_lift_gf: 6.1045197351069715
    mean_drag_N: 0.03272970961275986
    lift_to_drag: 1.8290687320045185
    lift_coefficient: 1.308278408086448
    aero_power_W: 0.2596380153744743
    damping_power_W: 0.0024806910891772465
    input_power_W: 0.26211263814118546
    rotation_amplitude_deg: 69.08871536309084
    alpha_midstroke_deg: 24.592683584642497
    flip_phase_deg: -19.542045692799896
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3648654829327608, 0.0]
    - [0.14422813526578696, 0.0]
    - [0.0023966868674652943, 0.0]
    - [2.537623126436689e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.315158288094972e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3648654829327608, 0.0]
  - [0.14422813526578696, 0.0]
  - [0.0023966868674652943, 0.0]
  - [2.537623126436689e-09, 0.0]
  arclength: 7.438102031085838
  newton_iterations: 3
- parameter: 10.603875973025467
  piece: 0
  frequency_hz: 10.603875973
  initial_state: [-0.11692288652003373, -1.1512683817398575, 96.61386682412557, -34.23136808537323]
  metrics:
    stroke_amplitude_deg: 87.82014466752578
    mean_lift_N: 0.05976536733649898
    mean_lift_gf: 6.094371404760951
    mean_drag_N: 0.032689528676631434
    lift_to_drag: 1.8282725311736625
    lift_coefficient: 1.307508705465877
    aero_power_W: 0.2593335675571262
    damping_power_W: 0.002491343514687087
    input_power_W: 0.2618206484788376
    rotation_amplitude_deg: 69.09432620651116
    alpha_midstroke_deg: 24.53259286861607
    flip_phase_deg: -19.62967086034184
    flip_duration: 0.136
    floquet_multipliers:
    - [0.38073384793318255, 0.0]
    - [0.14026996706346054, 0.0]
    - [0.01658116704564809, 0.0]
    - [2.1548435973875147e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6280583676069702e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38073384793318255, 0.0]
  - [0.14026996706346054, 0.0]
  - [0.01658116704564809, 0.0]
  - [2.1548435973875147e-10, 0.0]
  arclength: 7.4871457923257685
  newton_iterations: 4
- parameter: 10.646425845085547
  piece: 0
  frequency_hz: 10.6464258451
  initial_state: [-0.14731052570572017, -1.1289831796800192, 96.44265608255571, -49.4689063458614]
  metrics:
    stroke_amplitude_deg: 87.37142819550857
    mean_lift_N: 0.05952860228369668
    mean_lift_gf: 6.070228088460043
    mean_drag_N: 0.03257081522920102
    lift_to_drag: 1.8276669424696173
    lift_coefficient: 1.3052440436833972
    aero_power_W: 0.2586452712406502
    damping_power_W: 0.0025136925720071774
    input_power_W: 0.2611621224015384
    rotation_amplitude_deg: 69.10923949827459
    alpha_midstroke_deg: 24.5801253486919
    flip_phase_deg: -19.89173595051467
    flip_duration: 0.135125
    floquet_multipliers:
    - [0.38950752400310495, 0.0]
    - [0.14533607383417643, 0.0]
    - [0.023335860983995503, 0.0]
    - [4.2175690069284625e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2094360591081611e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38950752400310495, 0.0]
  - [0.14533607383417643, 0.0]
  - [0.023335860983995503, 0.0]
  - [4.2175690069284625e-11, 0.0]
  arclength: 7.5509026819376786
  newton_iterations: 8
- parameter: 10.671394959152682
  piece: 0
  frequency_hz: 10.6713949592
  initial_state: [-0.16488434551166442, -1.1182298712467142, 96.02407164758033, -34.52849489029849]
  metrics:
    stroke_amplitude_deg: 87.07473244471576
    mean_lift_N: 0.05937722299229945
    mean_lift_gf: 6.054791696685356
    mean_drag_N: 0.032510351040801376
    lift_to_drag: 1.8264097769285672
    lift_coefficient: 1.3046852973700014
    aero_power_W: 0.25805839500642064
    damping_power_W: 0.0025228750168420746
    input_power_W: 0.2605757939188929
    rotation_amplitude_deg: 69.11562595637189
    alpha_midstroke_deg: 24.573965859827833
    flip_phase_deg: -19.986988789781805
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.3812438199651078, 0.0]
    - [0.15240991512035265, 0.0]
    - [7.849821245797324e-05, 0.0]
    - [6.816249044921432e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.101539934868477e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3812438199651078, 0.0]
  - [0.15240991512035265, 0.0]
  - [7.849821245797324e-05, 0.0]
  - [6.816249044921432e-08, 0.0]
  arclength: 7.589156815704825
  newton_iterations: 5
- parameter: 10.709159319860223
  piece: 0
  frequency_hz: 10.7091593199
  initial_state: [-0.19063235484419205, -1.1100726418766107, 95.40878869537443, -10.853761870069986]
  metrics:
    stroke_amplitude_deg: 86.60757890290147
    mean_lift_N: 0.059166716529907376
    mean_lift_gf: 6.033326011421574
    mean_drag_N: 0.032443341622346036
    lift_to_drag: 1.8236936632062293
    lift_coefficient: 1.3048707146319276
    aero_power_W: 0.2570003372191384
    damping_power_W: 0.0025301827880785783
    input_power_W: 0.259525158579421
    rotation_amplitude_deg: 69.11361496075153
    alpha_midstroke_deg: 24.59408721348113
    flip_phase_deg: -20.015917092337638
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3817337305945214, 0.0]
    - [0.15370914420234288, 0.0]
    - [0.0065028887142107765, 0.0]
    - [1.8266488896290741e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0658605220909926e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3817337305945214, 0.0]
  - [0.15370914420234288, 0.0]
  - [0.0065028887142107765, 0.0]
  - [1.8266488896290741e-09, 0.0]
  arclength: 7.638887189602114
  newton_iterations: 5
- parameter: 10.757229435084263
  piece: 0
  frequency_hz: 10.7572294351
  initial_state: [-0.22281209262563254, -1.1124791428293928, 94.60004926878003, 23.138322594194054]
  metrics:
    stroke_amplitude_deg: 85.98204544049895
    mean_lift_N: 0.05887284380019986
    mean_lift_gf: 6.00335933271809
    mean_drag_N: 0.032355835710355385
    lift_to_drag: 1.819543291269642
    lift_coefficient: 1.3056031155585304
    aero_power_W: 0.25537734776279786
    damping_power_W: 0.002536476729161134
    input_power_W: 0.2579089653358108
    rotation_amplitude_deg: 69.10730432150352
    alpha_midstroke_deg: 24.612854052203204
    flip_phase_deg: -19.9958816518485
    flip_duration: 0.13775
    floquet_multipliers:
    - [0.38674371234906735, 0.0]
    - [0.15307839794516045, 0.0]
    - [0.010937360417524505, 0.0]
    - [1.4205004325733474e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8840586413313324e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38674371234906735, 0.0]
  - [0.15307839794516045, 0.0]
  - [0.010937360417524505, 0.0]
  - [1.4205004325733474e-09, 0.0]
  arclength: 7.703536675668591
  newton_iterations: 3
- parameter: 10.78745578156337
  piece: 0
  frequency_hz: 10.7874557816
  initial_state: [-0.24269106750557823, -1.1219999868345534, 94.08995270149592, 46.545768859932785]
  metrics:
    stroke_amplitude_deg: 85.58104010458013
    mean_lift_N: 0.058670162784225065
    mean_lift_gf: 5.982691620912856
    mean_drag_N: 0.032287697167119996
    lift_to_drag: 1.8171058307611827
    lift_coefficient: 1.3059804825177876
    aero_power_W: 0.2542289937072455
    damping_power_W: 0.0025400357244025795
    input_power_W: 0.2567756707412399
    rotation_amplitude_deg: 69.10248983800905
    alpha_midstroke_deg: 24.618404966514266
    flip_phase_deg: -19.982195673502613
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.38916406835890505, 0.0]
    - [0.15260833987566064, 0.0]
    - [0.00882984024675904, 0.0]
    - [2.6754093111058176e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.58642478575343e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38916406835890505, 0.0]
  - [0.15260833987566064, 0.0]
  - [0.00882984024675904, 0.0]
  - [2.6754093111058176e-09, 0.0]
  arclength: 7.745558841611801
  newton_iterations: 5
- parameter: 10.81803064173745
  piece: 0
  frequency_hz: 10.8180306417
  initial_state: [-0.2626936711060965, -1.1386292191559957, 93.56672555368633, 71.21172985016389]
  metrics:
    stroke_amplitude_deg: 85.15249376950366
    mean_lift_N: 0.058435693254766476
    mean_lift_gf: 5.958782382849034
    mean_drag_N: 0.032211482961192694
    lift_to_drag: 1.8141261402080688
    lift_coefficient: 1.3064705214671541
    aero_power_W: 0.25292050623114093
    damping_power_W: 0.002543829640996692
    input_power_W: 0.2554641031344539
    rotation_amplitude_deg: 69.09839162970515
    alpha_midstroke_deg: 24.599880997450438
    flip_phase_deg: -19.963549652764733
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.4012031801828712, 0.0]
    - [0.1503292834493804, 0.0]
    - [0.007887956111033463, 0.0]
    - [3.0709160111299765e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.110386973163021e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4012031801828712, 0.0]
  - [0.1503292834493804, 0.0]
  - [0.007887956111033463, 0.0]
  - [3.0709160111299765e-09, 0.0]
  arclength: 7.800187657337974
  newton_iterations: 7
- parameter: 10.830203337628067
  piece: 0
  frequency_hz: 10.8302033376
  initial_state: [-0.2706262249703652, -1.1467356498210381, 93.49305029271251, 70.19781794563056]
  metrics:
    stroke_amplitude_deg: 84.98172693265563
    mean_lift_N: 0.058336345982490795
    mean_lift_gf: 5.948651780423569
    mean_drag_N: 0.032176165734768586
    lift_to_drag: 1.8130297582180315
    lift_coefficient: 1.3065543138345088
    aero_power_W: 0.2523750904720629
    damping_power_W: 0.002545704792190021
    input_power_W: 0.2549215562886026
    rotation_amplitude_deg: 69.09785536994319
    alpha_midstroke_deg: 24.601594240044353
    flip_phase_deg: -19.96449620104253
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.4041790351646174, 0.0]
    - [0.1497291956420571, 0.0]
    - [0.0061160730261139344, 0.0]
    - [1.164815162041218e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9853275679228498e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4041790351646174, 0.0]
  - [0.1497291956420571, 0.0]
  - [0.0061160730261139344, 0.0]
  - [1.164815162041218e-09, 0.0]
  arclength: 7.832964946773678
  newton_iterations: 3
- parameter: 10.845927866941052
  piece: 0
  frequency_hz: 10.8459278669
  initial_state: [-0.280865843885018, -1.1558605112693452, 93.57974833502098, 51.192782766912586]
  metrics:
    stroke_amplitude_deg: 84.76150105499792
    mean_lift_N: 0.058203142402937245
    mean_lift_gf: 5.935068795453824
    mean_drag_N: 0.03212620909757859
    lift_to_drag: 1.811702782178683
    lift_coefficient: 1.3065568236378011
    aero_power_W: 0.25165076825986893
    damping_power_W: 0.0025483747957982276
    input_power_W: 0.25420575011134017
    rotation_amplitude_deg: 69.09538262626519
    alpha_midstroke_deg: 24.653193988778167
    flip_phase_deg: -19.97350031961538
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.4076693841665241, 0.0]
    - [0.14850529323282396, 0.0]
    - [0.0032677347451547244, 0.0]
    - [6.037046485406379e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.59909764830934e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4076693841665241, 0.0]
  - [0.14850529323282396, 0.0]
  - [0.0032677347451547244, 0.0]
  - [6.037046485406379e-09, 0.0]
  arclength: 7.875575423040092
  newton_iterations: 5
- parameter: 10.86513065861589
  piece: 0
  frequency_hz: 10.8651306586
  initial_state: [-0.29348552344211953, -1.1614237827671712, 93.84875823640884, 6.418897478906184]
  metrics:
    stroke_amplitude_deg: 84.47931041353304
    mean_lift_N: 0.058021292760313745
    mean_lift_gf: 5.916525292563081
    mean_drag_N: 0.03205759097937701
    lift_to_drag: 1.809908074428907
    lift_coefficient: 1.3065599609550997
    aero_power_W: 0.25069511049179183
    damping_power_W: 0.0025523792753463378
    input_power_W: 0.25324871576178926
    rotation_amplitude_deg: 69.09414062601172
    alpha_midstroke_deg: 24.61384064473524
    flip_phase_deg: -19.9909765066621
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.3976213564576419, 0.0]
    - [0.1469572590393291, 0.0]
    - [2.043080055695484e-06, 3.947632010618788e-06]
    - [2.043080055695484e-06, -3.947632010618788e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.841069568317506e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3976213564576419, 0.0]
  - [0.1469572590393291, 0.0]
  - [2.043080055695484e-06, 3.947632010618788e-06]
  - [2.043080055695484e-06, -3.947632010618788e-06]
  arclength: 7.930969042186431
  newton_iterations: 4
- parameter: 10.89280361940308
  piece: 0
  frequency_hz: 10.8928036194
  initial_state: [-0.3119126017010336, -1.1526040151032477, 94.16797511985443, -65.06992780905247]
  metrics:
    stroke_amplitude_deg: 84.07210870289484
    mean_lift_N: 0.0577266045116527
    mean_lift_gf: 5.886475454069708
    mean_drag_N: 0.03193156102738759
    lift_to_drag: 1.8078228139908596
    lift_coefficient: 1.3058862675412881
    aero_power_W: 0.24925493013928146
    damping_power_W: 0.0025613229845332514
    input_power_W: 0.2518131038653493
    rotation_amplitude_deg: 69.09513956830062
    alpha_midstroke_deg: 24.674739573057487
    flip_phase_deg: -20.07973848827741
    flip_duration: 0.14
    floquet_multipliers:
    - [0.41594953540402724, 0.0]
    - [0.13835008198688467, 0.0]
    - [0.009182898356942063, 0.0]
    - [1.244530258753359e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2506332740814955e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.41594953540402724, 0.0]
  - [0.13835008198688467, 0.0]
  - [0.009182898356942063, 0.0]
  - [1.244530258753359e-09, 0.0]
  arclength: 8.002980747076672
  newton_iterations: 6
- parameter: 10.923247508080776
  piece: 0
  frequency_hz: 10.9232475081
  initial_state: [-0.3326174315558292, -1.1247974125079254, 93.64096382261671, -78.5040638216816]
  metrics:
    stroke_amplitude_deg: 83.62928974312383
    mean_lift_N: 0.0573253529543925
    mean_lift_gf: 5.845559182227621
    mean_drag_N: 0.031724782885780275
    lift_to_drag: 1.8069580857584668
    lift_coefficient: 1.3032836382341961
    aero_power_W: 0.24759254022740518
    damping_power_W: 0.00257932764243459
    input_power_W: 0.2501769991794063
    rotation_amplitude_deg: 69.10587609759776
    alpha_midstroke_deg: 24.668697352892227
    flip_phase_deg: -20.367548917024923
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.4121564630353328, 0.0]
    - [0.12404844841606225, 0.0]
    - [0.038850191101005994, 0.0]
    - [-2.3104517484111004e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0510716745910475e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4121564630353328, 0.0]
  - [0.12404844841606225, 0.0]
  - [0.038850191101005994, 0.0]
  - [-2.3104517484111004e-09, 0.0]
  arclength: 8.074992451966912
  newton_iterations: 10
- parameter: 10.945551835321236
  piece: 0
  frequency_hz: 10.9455518353
  initial_state: [-0.34716965847896675, -1.1063483482529715, 92.96748161181632, -66.62469430337164]
  metrics:
    stroke_amplitude_deg: 83.26829118430832
    mean_lift_N: 0.05701425756271278
    mean_lift_gf: 5.813836280759768
    mean_drag_N: 0.03157560779616436
    lift_to_drag: 1.80564244181037
    lift_coefficient: 1.3021512013895857
    aero_power_W: 0.2462077256789801
    damping_power_W: 0.0025881780065834677
    input_power_W: 0.24879659430257356
    rotation_amplitude_deg: 69.1094178847393
    alpha_midstroke_deg: 24.71829120383502
    flip_phase_deg: -20.54319113976977
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.41193381914725663, 0.0]
    - [0.16232204863549896, 0.0]
    - [0.00021078847270196115, 0.0]
    - [8.525259401797469e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.775829837691486e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.41193381914725663, 0.0]
  - [0.16232204863549896, 0.0]
  - [0.00021078847270196115, 0.0]
  - [8.525259401797469e-08, 0.0]
  arclength: 8.118199474901056
  newton_iterations: 8
- parameter: 10.963511199922982
  piece: 0
  frequency_hz: 10.9635111999
  initial_state: [-0.35823635703711826, -1.0957334452627534, 92.45904222850073, -57.692187789924624]
  metrics:
    stroke_amplitude_deg: 82.96926246715887
    mean_lift_N: 0.05680849545421544
    mean_lift_gf: 5.792854384954642
    mean_drag_N: 0.03149879780652677
    lift_to_drag: 1.803513130981917
    lift_coefficient: 1.3025430026766864
    aero_power_W: 0.24504725934094942
    damping_power_W: 0.0025883683078284027
    input_power_W: 0.2476370695592843
    rotation_amplitude_deg: 69.10528751824033
    alpha_midstroke_deg: 24.718629658543986
    flip_phase_deg: -20.5445055561727
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.40672914794732296, 0.0]
    - [0.1642349154710464, 0.0]
    - [0.009615803314543104, 0.0]
    - [2.4739820849451052e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.822676342598233e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.40672914794732296, 0.0]
  - [0.1642349154710464, 0.0]
  - [0.009615803314543104, 0.0]
  - [2.4739820849451052e-09, 0.0]
  arclength: 8.144123688661542
  newton_iterations: 3
- parameter: 10.986674849590237
  piece: 0
  frequency_hz: 10.9866748496
  initial_state: [-0.3722360689080173, -1.084822425629024, 91.80874624400774, -45.616760190744614]
  metrics:
    stroke_amplitude_deg: 82.58146636789049
    mean_lift_N: 0.05654799829968279
    mean_lift_gf: 5.766291067763485
    mean_drag_N: 0.0314058474480051
    lift_to_drag: 1.800556357961763
    lift_coefficient: 1.3032630533367096
    aero_power_W: 0.24350866851368821
    damping_power_W: 0.0025872652079112035
    input_power_W: 0.24610187052752022
    rotation_amplitude_deg: 69.09534115712106
    alpha_midstroke_deg: 24.713077134595764
    flip_phase_deg: -20.515145667125502
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.4072056998160818, 0.0]
    - [0.16452153968066285, 0.0]
    - [0.017530221336906987, 0.0]
    - [2.547390390038e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4123367726050635e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4072056998160818, 0.0]
  - [0.16452153968066285, 0.0]
  - [0.017530221336906987, 0.0]
  - [2.547390390038e-09, 0.0]
  arclength: 8.177825166550175
  newton_iterations: 5
- parameter: 11.016436793452812
  piece: 0
  frequency_hz: 11.0164367935
  initial_state: [-0.38990384936549893, -1.074669831347351, 90.95106213640828, -28.772324934467367]
  metrics:
    stroke_amplitude_deg: 82.06710442967692
    mean_lift_N: 0.05619862637331823
    mean_lift_gf: 5.730665045996159
    mean_drag_N: 0.031284573960734786
    lift_to_drag: 1.7963686014664297
    lift_coefficient: 1.3044209238799567
    aero_power_W: 0.2414173876787131
    damping_power_W: 0.0025849492595428694
    input_power_W: 0.24400846410668384
    rotation_amplitude_deg: 69.08138648369577
    alpha_midstroke_deg: 24.70782433475573
    flip_phase_deg: -20.454122838705032
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.410060288810773, 0.0]
    - [0.1637962125553678, 0.0]
    - [0.018674413191114226, 0.0]
    - [2.9203244313373933e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5110474959555482e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.410060288810773, 0.0]
  - [0.1637962125553678, 0.0]
  - [0.018674413191114226, 0.0]
  - [2.9203244313373933e-09, 0.0]
  arclength: 8.221637087805398
  newton_iterations: 3
- parameter: 11.053884460382674
  piece: 0
  frequency_hz: 11.0538844604
  initial_state: [-0.41175358452137933, -1.0686364361362986, 89.84440839707602, -5.0280330894489875]
  metrics:
    stroke_amplitude_deg: 81.40650466767526
    mean_lift_N: 0.05572748104090044
    mean_lift_gf: 5.682621592582629
    mean_drag_N: 0.031114326728446783
    lift_to_drag: 1.791055340109631
    lift_coefficient: 1.3056715056010393
    aero_power_W: 0.23863825565221672
    damping_power_W: 0.002583032186039304
    input_power_W: 0.24122769673138564
    rotation_amplitude_deg: 69.0678000371005
    alpha_midstroke_deg: 24.754374942878393
    flip_phase_deg: -20.387604710815317
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.4167999279692983, 0.0]
    - [0.16127699471609752, 0.0]
    - [0.010802041784530682, 0.0]
    - [5.4339031770554894e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6567816285008718e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4167999279692983, 0.0]
  - [0.16127699471609752, 0.0]
  - [0.010802041784530682, 0.0]
  - [5.4339031770554894e-09, 0.0]
  arclength: 8.278592585437188
  newton_iterations: 3
- parameter: 11.099833169523377
  piece: 0
  frequency_hz: 11.0998331695
  initial_state: [-0.43827570855950415, -1.0736204123730173, 88.42895698490244, 29.70317327830633]
  metrics:
    stroke_amplitude_deg: 80.57521022205324
    mean_lift_N: 0.05506730849426256
    mean_lift_gf: 5.6153027276656715
    mean_drag_N: 0.03084973875343576
    lift_to_drag: 1.7850170121174744
    lift_coefficient: 1.3060825407088843
    aero_power_W: 0.2349840326989664
    damping_power_W: 0.0025865577455793996
    input_power_W: 0.23757306130113626
    rotation_amplitude_deg: 69.05185764889507
    alpha_midstroke_deg: 24.756149176231407
    flip_phase_deg: -20.40255557165634
    flip_duration: 0.144
    floquet_multipliers:
    - [0.436798589078941, 0.0]
    - [0.15052357398563163, 0.0]
    - [0.0008803878380999585, 0.0]
    - [4.535052297559699e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0400407255480848e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.436798589078941, 0.0]
  - [0.15052357398563163, 0.0]
  - [0.0008803878380999585, 0.0]
  - [4.535052297559699e-08, 0.0]
  arclength: 8.352634732358515
  newton_iterations: 6
- parameter: 11.12070232183638
  piece: 0
  frequency_hz: 11.1207023218
  initial_state: [-0.45050874215949355, -1.0827388193195457, 87.75857543590723, 49.693242479424455]
  metrics:
    stroke_amplitude_deg: 80.19767673513921
    mean_lift_N: 0.05470291056458096
    mean_lift_gf: 5.57814447997848
    mean_drag_N: 0.030675044929110395
    lift_to_drag: 1.7833033559037528
    lift_coefficient: 1.3047731150372048
    aero_power_W: 0.2332396279896522
    damping_power_W: 0.0025953146590292045
    input_power_W: 0.23583752172638855
    rotation_amplitude_deg: 69.05413176213283
    alpha_midstroke_deg: 24.793765367772245
    flip_phase_deg: -20.549185277991118
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.4728535832212187, 0.0]
    - [0.10814044687688129, 0.0]
    - [0.07025142486026772, 0.0]
    - [1.520381195179169e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.093582432630897e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4728535832212187, 0.0]
  - [0.10814044687688129, 0.0]
  - [0.07025142486026772, 0.0]
  - [1.520381195179169e-10, 0.0]
  arclength: 8.389655805819178
  newton_iterations: 4
- parameter: 11.131100974486365
  piece: 0
  frequency_hz: 11.1311009745
  initial_state: [-0.45699314604844155, -1.0914992816546114, 87.39724462288356, 63.756568214167146]
  metrics:
    stroke_amplitude_deg: 80.01192183191537
    mean_lift_N: 0.05445306116415099
    mean_lift_gf: 5.552666931536354
    mean_drag_N: 0.0305272384996523
    lift_to_drag: 1.7837532590696403
    lift_coefficient: 1.3024144970254754
    aero_power_W: 0.23233389866448997
    damping_power_W: 0.002607591850182186
    input_power_W: 0.2349441402847238
    rotation_amplitude_deg: 69.06334097517649
    alpha_midstroke_deg: 24.763018867873033
    flip_phase_deg: -20.797423822658043
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.5376911713959929, 0.0]
    - [0.13785016928667665, 0.07269684414082724]
    - [0.13785016928667665, -0.07269684414082724]
    - [1.0921716681195746e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1278298102793734e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5376911713959929, 0.0]
  - [0.13785016928667665, 0.07269684414082724]
  - [0.13785016928667665, -0.07269684414082724]
  - [1.0921716681195746e-10, 0.0]
  arclength: 8.41371950356861
  newton_iterations: 4
- parameter: 11.147958361305005
  piece: 0
  frequency_hz: 11.1479583613
  initial_state: [-0.46626600945378993, -1.1064888665814496, 86.8358629907423, 83.06561552596952]
  metrics:
    stroke_amplitude_deg: 79.68031275081002
    mean_lift_N: 0.05410837792026577
    mean_lift_gf: 5.517519022323196
    mean_drag_N: 0.030352186433630635
    lift_to_drag: 1.7826846852888645
    lift_coefficient: 1.3010211296588134
    aero_power_W: 0.23080910511690284
    damping_power_W: 0.0026146304783401207
    input_power_W: 0.23342272869908073
    rotation_amplitude_deg: 69.0644284240556
    alpha_midstroke_deg: 24.788287025163996
    flip_phase_deg: -21.00605805917519
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.41629913174031424, 0.0]
    - [0.18296066450482282, 0.0]
    - [0.0024801240305015204, 0.0]
    - [2.1239507163567057e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.313616620942608e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.41629913174031424, 0.0]
  - [0.18296066450482282, 0.0]
  - [0.0024801240305015204, 0.0]
  - [2.1239507163567057e-08, 0.0]
  arclength: 8.44500231064287
  newton_iterations: 6
- parameter: 11.167024928635094
  piece: 0
  frequency_hz: 11.1670249286
  initial_state: [-0.4759399247480587, -1.122112571061304, 86.2434324972337, 99.84978418930082]
  metrics:
    stroke_amplitude_deg: 79.29811699171012
    mean_lift_N: 0.05381410233691199
    mean_lift_gf: 5.487511263980257
    mean_drag_N: 0.0302428308199102
    lift_to_drag: 1.779400303409553
    lift_coefficient: 1.3019909057900816
    aero_power_W: 0.2290792112932138
    damping_power_W: 0.002610645633350847
    input_power_W: 0.2316899138879225
    rotation_amplitude_deg: 69.05427214459218
    alpha_midstroke_deg: 24.77737654488921
    flip_phase_deg: -20.973112344508785
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.4292765485065465, 0.0]
    - [0.18119069656970896, 0.0]
    - [0.03907935272383063, 0.0]
    - [2.555914768215612e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.458516942596993e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4292765485065465, 0.0]
  - [0.18119069656970896, 0.0]
  - [0.03907935272383063, 0.0]
  - [2.555914768215612e-09, 0.0]
  arclength: 8.476285117717131
  newton_iterations: 5
- parameter: 11.184753684403551
  piece: 0
  frequency_hz: 11.1847536844
  initial_state: [-0.4847336602367147, -1.1384290364141818, 85.70967307514847, 114.0351947769725]
  metrics:
    stroke_amplitude_deg: 78.93847257064719
    mean_lift_N: 0.05354500256259181
    mean_lift_gf: 5.460070723701958
    mean_drag_N: 0.030148333092100205
    lift_to_drag: 1.7760518433645094
    lift_coefficient: 1.3031704656747198
    aero_power_W: 0.22744119507930063
    damping_power_W: 0.002605827313418479
    input_power_W: 0.23004619742255059
    rotation_amplitude_deg: 69.04159254774153
    alpha_midstroke_deg: 24.783344392198117
    flip_phase_deg: -20.91103792699017
    flip_duration: 0.144125
    floquet_multipliers:
    - [0.44359212197395215, 0.0]
    - [0.17783029589722008, 0.0]
    - [0.06599764109184557, 0.0]
    - [2.022390380533675e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.586106520214276e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.44359212197395215, 0.0]
  - [0.17783029589722008, 0.0]
  - [0.06599764109184557, 0.0]
  - [2.022390380533675e-09, 0.0]
  arclength: 8.51695276691367
  newton_iterations: 7
- parameter: 11.191814204484977
  piece: 0
  frequency_hz: 11.1918142045
  initial_state: [-0.4882179945539274, -1.145116352190119, 85.57534494653346, 114.03866310600408]
  metrics:
    stroke_amplitude_deg: 78.81074061384662
    mean_lift_N: 0.05344558171132143
    mean_lift_gf: 5.449932618307111
    mean_drag_N: 0.030107415698183215
    lift_to_drag: 1.7751633765945087
    lift_coefficient: 1.3033245575054722
    aero_power_W: 0.22682960507980765
    damping_power_W: 0.0026044950573412976
    input_power_W: 0.22945001280831412
    rotation_amplitude_deg: 69.04065688400084
    alpha_midstroke_deg: 24.39923884228346
    flip_phase_deg: -20.900804450628172
    flip_duration: 0.144375
    floquet_multipliers:
    - [0.38074118588220085, 0.0]
    - [0.1903599020291707, 0.0]
    - [-0.010858665396254396, 0.0]
    - [-1.43883641679058e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.935136315928093e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38074118588220085, 0.0]
  - [0.1903599020291707, 0.0]
  - [-0.010858665396254396, 0.0]
  - [-1.43883641679058e-08, 0.0]
  arclength: 8.541353356431593
  newton_iterations: 4
- parameter: 11.200153215761931
  piece: 0
  frequency_hz: 11.2001532158
  initial_state: [-0.49229199963088566, -1.1532480756859367, 85.46739194394075, 107.709744399773]
  metrics:
    stroke_amplitude_deg: 78.62615782115982
    mean_lift_N: 0.05330856794999386
    mean_lift_gf: 5.43596110292443
    mean_drag_N: 0.03006406558761699
    lift_to_drag: 1.7731656350547276
    lift_coefficient: 1.3041500192839177
    aero_power_W: 0.22600016699472997
    damping_power_W: 0.0026017078015403167
    input_power_W: 0.2286033537792213
    rotation_amplitude_deg: 69.03216252088649
    alpha_midstroke_deg: 24.440693745172638
    flip_phase_deg: -20.854824569010244
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [0.3865318139996744, 0.0]
    - [0.18728448216861995, 0.0]
    - [-0.0015157823884784684, 0.0]
    - [-8.6037534976966e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.469646777150772e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3865318139996744, 0.0]
  - [0.18728448216861995, 0.0]
  - [-0.0015157823884784684, 0.0]
  - [-8.6037534976966e-08, 0.0]
  arclength: 8.573074122804893
  newton_iterations: 4
- parameter: 11.210846122324476
  piece: 0
  frequency_hz: 11.2108461223
  initial_state: [-0.49752235780596105, -1.1622183031613005, 85.44880033217169, 88.38945952235576]
  metrics:
    stroke_amplitude_deg: 78.41177508695824
    mean_lift_N: 0.05314327273836087
    mean_lift_gf: 5.419105682201452
    mean_drag_N: 0.030003268642612945
    lift_to_drag: 1.771249438565594
    lift_coefficient: 1.304732598024318
    aero_power_W: 0.22499658145381243
    damping_power_W: 0.002599066420748022
    input_power_W: 0.22760332392827357
    rotation_amplitude_deg: 69.02520556296122
    alpha_midstroke_deg: 24.40122655488683
    flip_phase_deg: -20.81995618531052
    flip_duration: 0.145875
    floquet_multipliers:
    - [0.3809554075980472, 0.0]
    - [0.18802583564469705, 0.0]
    - [-0.011189498465678772, 0.0]
    - [-3.415492181221768e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.372557825881852e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3809554075980472, 0.0]
  - [0.18802583564469705, 0.0]
  - [-0.011189498465678772, 0.0]
  - [-3.415492181221768e-09, 0.0]
  arclength: 8.614311119090184
  newton_iterations: 5
- parameter: 11.224848948351834
  piece: 0
  frequency_hz: 11.2248489484
  initial_state: [-0.504363805353616, -1.1706996971094137, 85.53794361370046, 47.78831149874521]
  metrics:
    stroke_amplitude_deg: 78.12201712940073
    mean_lift_N: 0.05291782132351665
    mean_lift_gf: 5.396116035905905
    mean_drag_N: 0.029922084817719012
    lift_to_drag: 1.7685205307679701
    lift_coefficient: 1.3055894111157675
    aero_power_W: 0.22364720319032463
    damping_power_W: 0.0025958407204539897
    input_power_W: 0.22624520787636007
    rotation_amplitude_deg: 69.01611915885631
    alpha_midstroke_deg: 24.403053093438583
    flip_phase_deg: -20.769593984398288
    flip_duration: 0.146625
    floquet_multipliers:
    - [0.4176077591221562, 0.0]
    - [0.18140060488044965, 0.0]
    - [0.023308947935680367, 0.0]
    - [6.386218936529112e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.56469134422778e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4176077591221562, 0.0]
  - [0.18140060488044965, 0.0]
  - [0.023308947935680367, 0.0]
  - [6.386218936529112e-09, 0.0]
  arclength: 8.66791921426106
  newton_iterations: 5
- parameter: 11.242445070278006
  piece: 0
  frequency_hz: 11.2424450703
  initial_state: [-0.5130295507029913, -1.1728846986668082, 85.73247557076573, -20.0241737516533]
  metrics:
    stroke_amplitude_deg: 77.74840274405537
    mean_lift_N: 0.05261787185815706
    mean_lift_gf: 5.365529702615782
    mean_drag_N: 0.029812232625894185
    lift_to_drag: 1.764975891555819
    lift_coefficient: 1.3065960776500096
    aero_power_W: 0.22189080219333635
    damping_power_W: 0.002592434595638945
    input_power_W: 0.22447680968447276
    rotation_amplitude_deg: 69.0045815214495
    alpha_midstroke_deg: 24.408581413522803
    flip_phase_deg: -20.713584883219408
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.44597370180801715, 0.0]
    - [0.17593265437159336, 0.0]
    - [0.02239487942693638, 0.0]
    - [3.082149926612031e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.863148541521282e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.44597370180801715, 0.0]
  - [0.17593265437159336, 0.0]
  - [0.02239487942693638, 0.0]
  - [3.082149926612031e-09, 0.0]
  arclength: 8.7376097379832
  newton_iterations: 3
- parameter: 11.267959670108997
  piece: 0
  frequency_hz: 11.2679596701
  initial_state: [-0.5257819177714983, -1.1563767472543618, 85.823140503013, -109.64888926595916]
  metrics:
    stroke_amplitude_deg: 77.22121292437834
    mean_lift_N: 0.05216484053354613
    mean_lift_gf: 5.319333363946519
    mean_drag_N: 0.029628873253705768
    lift_to_drag: 1.7606083122658647
    lift_coefficient: 1.3071536794342145
    aero_power_W: 0.21934109618681208
    damping_power_W: 0.002590916755294885
    input_power_W: 0.22192724685161422
    rotation_amplitude_deg: 68.9907264288167
    alpha_midstroke_deg: 24.49018429084463
    flip_phase_deg: -20.695747824179755
    flip_duration: 0.148
    floquet_multipliers:
    - [0.42795938148535, 0.0]
    - [0.16773891663280302, 0.0]
    - [0.0005098753146798792, 0.0]
    - [2.1279511050290572e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1475914113117564e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.42795938148535, 0.0]
  - [0.16773891663280302, 0.0]
  - [0.0005098753146798792, 0.0]
  - [2.1279511050290572e-07, 0.0]
  arclength: 8.828207418821982
  newton_iterations: 5
- parameter: 11.301089001155642
  piece: 0
  frequency_hz: 11.3010890012
  initial_state: [-0.5434608020794484, -1.1058993459117659, 84.6840292615301, -127.37858054924851]
  metrics:
    stroke_amplitude_deg: 76.54270582348475
    mean_lift_N: 0.0514307282238795
    mean_lift_gf: 5.244474741515146
    mean_drag_N: 0.029261755927461545
    lift_to_drag: 1.7576090905608586
    lift_coefficient: 1.3040283495471503
    aero_power_W: 0.21587125093323709
    damping_power_W: 0.002606228444825087
    input_power_W: 0.2184873615526967
    rotation_amplitude_deg: 68.99095601993703
    alpha_midstroke_deg: 24.488972368050234
    flip_phase_deg: -21.021525575094834
    flip_duration: 0.145875
    floquet_multipliers:
    - [0.6349903437976427, 0.0]
    - [0.14265495638927772, 0.09739263151270851]
    - [0.14265495638927772, -0.09739263151270851]
    - [3.66238244255702e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.522996005037566e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6349903437976427, 0.0]
  - [0.14265495638927772, 0.09739263151270851]
  - [0.14265495638927772, -0.09739263151270851]
  - [3.66238244255702e-11, 0.0]
  arclength: 8.9459844039124
  newton_iterations: 10
- parameter: 11.308164461546648
  piece: 0
  frequency_hz: 11.3081644615
  initial_state: [-0.5477879153110434, -1.0867015041025132, 84.2906847944193, -123.90251782392279]
  metrics:
    stroke_amplitude_deg: 76.38493854695044
    mean_lift_N: 0.05114369105859212
    mean_lift_gf: 5.215205096398069
    mean_drag_N: 0.029072461137744615
    lift_to_drag: 1.7591799612793204
    lift_coefficient: 1.3004837799180473
    aero_power_W: 0.2150215977051816
    damping_power_W: 0.0026217683845077885
    input_power_W: 0.21764540662871068
    rotation_amplitude_deg: 69.00474432088534
    alpha_midstroke_deg: 24.439904935429677
    flip_phase_deg: -21.40777624601713
    flip_duration: 0.144
    floquet_multipliers:
    - [0.440917951017355, 0.0]
    - [0.2021565123062793, 0.0]
    - [0.020756181890289375, 0.0]
    - [1.0339666356901693e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.375520728467957e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.440917951017355, 0.0]
  - [0.2021565123062793, 0.0]
  - [0.020756181890289375, 0.0]
  - [1.0339666356901693e-08, 0.0]
  arclength: 8.981317499439525
  newton_iterations: 9
- parameter: 11.321221488606525
  piece: 0
  frequency_hz: 11.3212214886
  initial_state: [-0.5534570406201159, -1.0714670916830136, 83.74020157556937, -120.41574279823897]
  metrics:
    stroke_amplitude_deg: 76.09058496427427
    mean_lift_N: 0.05088693488997209
    mean_lift_gf: 5.189023253605675
    mean_drag_N: 0.02896646712992902
    lift_to_drag: 1.7567532368279108
    lift_coefficient: 1.300979471854637
    aero_power_W: 0.21361794072123552
    damping_power_W: 0.0026187096906969388
    input_power_W: 0.2162397434405791
    rotation_amplitude_deg: 68.99602911618967
    alpha_midstroke_deg: 24.478219373920815
    flip_phase_deg: -21.426243190019907
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.3893447859623078, 0.0]
    - [0.21952373965552333, 0.0]
    - [0.014489544388131452, 0.0]
    - [5.967488581139828e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4303701056241229e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3893447859623078, 0.0]
  - [0.21952373965552333, 0.0]
  - [0.014489544388131452, 0.0]
  - [5.967488581139828e-09, 0.0]
  arclength: 9.0025173567558
  newton_iterations: 3
- parameter: 11.338406358713222
  piece: 0
  frequency_hz: 11.3384063587
  initial_state: [-0.5605491079153025, -1.0548217703116005, 83.04388638097207, -115.99117695235039]
  metrics:
    stroke_amplitude_deg: 75.70559581774786
    mean_lift_N: 0.05058602907441637
    mean_lift_gf: 5.158339399735523
    mean_drag_N: 0.028858891911535567
    lift_to_drag: 1.7528749624026958
    lift_coefficient: 1.3025162840114317
    aero_power_W: 0.21178735411857524
    damping_power_W: 0.0026109228043428227
    input_power_W: 0.2144074335795672
    rotation_amplitude_deg: 68.98244987767008
    alpha_midstroke_deg: 24.51158085394689
    flip_phase_deg: -21.352032627355165
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.38513928476908077, 0.0]
    - [0.22019364747266312, 0.0]
    - [0.03511793397526899, 0.0]
    - [8.146635083191979e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.270680589879563e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38513928476908077, 0.0]
  - [0.22019364747266312, 0.0]
  - [0.03511793397526899, 0.0]
  - [8.146635083191979e-09, 0.0]
  arclength: 9.030077171266957
  newton_iterations: 5
- parameter: 11.360636208960905
  piece: 0
  frequency_hz: 11.360636209
  initial_state: [-0.569539216552898, -1.034512693004239, 82.12807515362898, -109.84679059352065]
  metrics:
    stroke_amplitude_deg: 75.20035909719874
    mean_lift_N: 0.050191124531488655
    mean_lift_gf: 5.1180703432353205
    mean_drag_N: 0.02872036519672522
    lift_to_drag: 1.7475796072819991
    lift_coefficient: 1.3046510325184573
    aero_power_W: 0.20937376683607276
    damping_power_W: 0.0026006760016325943
    input_power_W: 0.21198420795270934
    rotation_amplitude_deg: 68.96225145302633
    alpha_midstroke_deg: 24.46888239846503
    flip_phase_deg: -21.231523187365784
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.38697458439037724, 0.0]
    - [0.2177993720482339, 0.0]
    - [0.038548151567878115, 0.0]
    - [7.180643877333679e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6065294666499467e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38697458439037724, 0.0]
  - [0.2177993720482339, 0.0]
  - [0.038548151567878115, 0.0]
  - [7.180643877333679e-09, 0.0]
  arclength: 9.065904930131461
  newton_iterations: 3
- parameter: 11.388982269610391
  piece: 0
  frequency_hz: 11.3889822696
  initial_state: [-0.5807628114964791, -1.0100345210405772, 80.94663038871414, -101.1220887962534]
  metrics:
    stroke_amplitude_deg: 74.55480360374284
    mean_lift_N: 0.04967209006623109
    mean_lift_gf: 5.065143557303574
    mean_drag_N: 0.028533008969170506
    lift_to_drag: 1.7408640679958096
    lift_coefficient: 1.3070852408394673
    aero_power_W: 0.20625043013123165
    damping_power_W: 0.0025890889355343807
    input_power_W: 0.20885006791766955
    rotation_amplitude_deg: 68.93780226323877
    alpha_midstroke_deg: 24.509332397390367
    flip_phase_deg: -21.085998494183126
    flip_duration: 0.151
    floquet_multipliers:
    - [0.3960993060730904, 0.0]
    - [0.21137905465708323, 0.0]
    - [0.027883772329148758, 0.0]
    - [1.3330107721191397e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0509205042157556e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3960993060730904, 0.0]
  - [0.21137905465708323, 0.0]
  - [0.027883772329148758, 0.0]
  - [1.3330107721191397e-08, 0.0]
  arclength: 9.112481016655318
  newton_iterations: 3
- parameter: 11.424366940410263
  piece: 0
  frequency_hz: 11.4243669404
  initial_state: [-0.5946145046734523, -0.9806066073427328, 79.42605750380206, -88.16737595661628]
  metrics:
    stroke_amplitude_deg: 73.74050620969972
    mean_lift_N: 0.04896823421385648
    mean_lift_gf: 4.993370234876995
    mean_drag_N: 0.028260442746933134
    lift_to_drag: 1.732748303073581
    lift_coefficient: 1.3090327077796458
    aero_power_W: 0.20223332986627
    damping_power_W: 0.0025802480652864753
    input_power_W: 0.20481827329024765
    rotation_amplitude_deg: 68.90822243716781
    alpha_midstroke_deg: 24.575558326908673
    flip_phase_deg: -20.980036732312406
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.42333986893963066, 0.0]
    - [0.19261558046196625, 0.0]
    - [0.0030774708518823504, 0.0]
    - [9.816448162396062e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.292451066871209e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.42333986893963066, 0.0]
  - [0.19261558046196625, 0.0]
  - [0.0030774708518823504, 0.0]
  - [9.816448162396062e-08, 0.0]
  arclength: 9.17302992913633
  newton_iterations: 6
- parameter: 11.455141089497822
  piece: 0
  frequency_hz: 11.4551410895
  initial_state: [-0.6075710664450801, -0.9515107166638332, 77.99465006991815, -71.32660493259115]
  metrics:
    stroke_amplitude_deg: 73.0343326573453
    mean_lift_N: 0.04819047916652722
    mean_lift_gf: 4.914061291728288
    mean_drag_N: 0.027878907341096902
    lift_to_drag: 1.7285641283182065
    lift_coefficient: 1.3062274312908189
    aero_power_W: 0.1985314285622219
    damping_power_W: 0.0025924232876837414
    input_power_W: 0.20112882188417805
    rotation_amplitude_deg: 68.90467302400131
    alpha_midstroke_deg: 24.564162018165145
    flip_phase_deg: -21.271784661248468
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.5945792573082413, 0.0]
    - [0.1228120205326585, 0.10721333285250097]
    - [0.1228120205326585, -0.10721333285250097]
    - [1.3880322268871855e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4710701459188443e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5945792573082413, 0.0]
  - [0.1228120205326585, 0.10721333285250097]
  - [0.1228120205326585, -0.10721333285250097]
  - [1.3880322268871855e-10, 0.0]
  arclength: 9.233578841617343
  newton_iterations: 6
- parameter: 11.460909143315847
  piece: 0
  frequency_hz: 11.4609091433
  initial_state: [-0.6109606049991914, -0.939207341076968, 77.6196500887958, -61.95206901803793]
  metrics:
    stroke_amplitude_deg: 72.89446889711654
    mean_lift_N: 0.04784961228010715
    mean_lift_gf: 4.879302542673304
    mean_drag_N: 0.027637993192256963
    lift_to_drag: 1.731298359734478
    lift_coefficient: 1.3006597557821118
    aero_power_W: 0.1976728262338021
    damping_power_W: 0.0026146434002138554
    input_power_W: 0.20029265135887728
    rotation_amplitude_deg: 68.9266560429043
    alpha_midstroke_deg: 24.547996130796406
    flip_phase_deg: -21.8356107219273
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.40745309104732336, 0.0]
    - [0.25471825078405824, 0.0]
    - [0.02679325454743832, 0.0]
    - [3.452273448731304e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.587076872842896e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.40745309104732336, 0.0]
  - [0.25471825078405824, 0.0]
  - [0.02679325454743832, 0.0]
  - [3.452273448731304e-09, 0.0]
  arclength: 9.26385329785785
  newton_iterations: 6
- parameter: 11.478602185891821
  piece: 0
  frequency_hz: 11.4786021859
  initial_state: [-0.6163183106063695, -0.9303406884905863, 76.84895866707663, -53.73789555947425]
  metrics:
    stroke_amplitude_deg: 72.4589539648076
    mean_lift_N: 0.047479299049409625
    mean_lift_gf: 4.841541102151053
    mean_drag_N: 0.02749278309863266
    lift_to_drag: 1.7269731798004466
    lift_coefficient: 1.3021311847850974
    aero_power_W: 0.19560169670700478
    damping_power_W: 0.0026062327769646606
    input_power_W: 0.19821319836649717
    rotation_amplitude_deg: 68.91126110597283
    alpha_midstroke_deg: 24.600006268246933
    flip_phase_deg: -21.81404816156179
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.30564188016187266, 0.05125837445628551]
    - [0.30564188016187266, -0.05125837445628551]
    - [0.033042588975342346, 0.0]
    - [1.0607253843742426e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6581895510260996e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.30564188016187266, 0.05125837445628551]
  - [0.30564188016187266, -0.05125837445628551]
  - [0.033042588975342346, 0.0]
  - [1.0607253843742426e-08, 0.0]
  arclength: 9.294127754098357
  newton_iterations: 3
- parameter: 11.501421439857914
  piece: 0
  frequency_hz: 11.5014214399
  initial_state: [-0.6228766140845798, -0.9219408220944855, 75.87563433870945, -44.366915794938194]
  metrics:
    stroke_amplitude_deg: 71.90060030932219
    mean_lift_N: 0.047042456539576026
    mean_lift_gf: 4.796995563171524
    mean_drag_N: 0.027341865784114138
    lift_to_drag: 1.7205283981354376
    lift_coefficient: 1.305072072013231
    aero_power_W: 0.1929512948874894
    damping_power_W: 0.0025916705662935957
    input_power_W: 0.19554832603576824
    rotation_amplitude_deg: 68.8870367322408
    alpha_midstroke_deg: 24.58532594953156
    flip_phase_deg: -21.65978137185389
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.304256646460833, 0.048333869026382405]
    - [0.304256646460833, -0.048333869026382405]
    - [0.04893024652113981, 0.0]
    - [1.1807307319214689e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7413080407842965e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.304256646460833, 0.048333869026382405]
  - [0.304256646460833, -0.048333869026382405]
  - [0.04893024652113981, 0.0]
  - [1.1807307319214689e-08, 0.0]
  arclength: 9.333484547211015
  newton_iterations: 3
- parameter: 11.530638054237173
  piece: 0
  frequency_hz: 11.5306380542
  initial_state: [-0.6310362119434156, -0.9134714892840992, 74.62619474590431, -32.01991564926304]
  metrics:
    stroke_amplitude_deg: 71.18881085204055
    mean_lift_N: 0.04647524514846997
    mean_lift_gf: 4.739156098001863
    mean_drag_N: 0.02714273026778678
    lift_to_drag: 1.7122538775558325
    lift_coefficient: 1.3085915262335603
    aero_power_W: 0.18953906608172247
    damping_power_W: 0.002574413151779071
    input_power_W: 0.19211895750881308
    rotation_amplitude_deg: 68.855295295547
    alpha_midstroke_deg: 24.650261911278285
    flip_phase_deg: -21.455865885923533
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.30478615508081613, 0.03096443217316278]
    - [0.30478615508081613, -0.03096443217316278]
    - [0.040528901675704006, 0.0]
    - [1.5091780593858597e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.851501685507284e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.30478615508081613, 0.03096443217316278]
  - [0.30478615508081613, -0.03096443217316278]
  - [0.040528901675704006, 0.0]
  - [1.5091780593858597e-08, 0.0]
  arclength: 9.38464837825747
  newton_iterations: 2
- parameter: 11.575053482416111
  piece: 0
  frequency_hz: 11.5750534824
  initial_state: [-0.6432245397674666, -0.9052016625819561, 72.68197340949921, -10.693687869677952]
  metrics:
    stroke_amplitude_deg: 70.10157411356728
    mean_lift_N: 0.04554346705747932
    mean_lift_gf: 4.644141175373783
    mean_drag_N: 0.0267849704643863
    lift_to_drag: 1.7003366540215006
    lift_coefficient: 1.312312021273526
    aero_power_W: 0.18421767218536447
    damping_power_W: 0.0025564507563459508
    input_power_W: 0.18677648840824115
    rotation_amplitude_deg: 68.81059022542127
    alpha_midstroke_deg: 24.644168571329345
    flip_phase_deg: -21.24359292768117
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.3835935448716712, 0.0]
    - [0.23556193749754467, 0.0]
    - [0.005742004848673688, 0.0]
    - [8.557374021397315e-08, 0.0]
    stable: true
    periodicity_residual: 0.0004252717309205328
  verification: {status: verified, energy_balance_error: 1.2664691101590179e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38651970699940497, 0.0]
  - [0.2338224301432561, 0.0]
  - [0.005186366518341203, 0.0]
  - [1.2993484016751848e-07, 0.0]
  arclength: 9.4665105079318
  newton_iterations: 6
- parameter: 11.60666174110626
  piece: 0
  frequency_hz: 11.6066617411
  initial_state: [-0.6541751847841086, -0.9074744101552954, 71.12367021123725, 22.56843945139835]
  metrics:
    stroke_amplitude_deg: 69.3220086737346
    mean_lift_N: 0.04447581337919849
    mean_lift_gf: 4.535270798814936
    mean_drag_N: 0.026184521285922763
    lift_to_drag: 1.698553618511614
    lift_coefficient: 1.3034054668887025
    aero_power_W: 0.17993101044516943
    damping_power_W: 0.0025901725027547666
    input_power_W: 0.18252359782565325
    rotation_amplitude_deg: 68.8272217491049
    alpha_midstroke_deg: 24.663325941157247
    flip_phase_deg: -22.07954980494769
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [1.3270811343563385, 0.0]
    - [0.21424619284597246, 0.1511439330673562]
    - [0.21424619284597246, -0.1511439330673562]
    - [6.731049806436378e-10, 0.0]
    stable: false
    periodicity_residual: 0.012664901774203447
  verification: {status: verified, energy_balance_error: 1.3230495989666622e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2247527701850027, 0.0]
  - [0.2150208369473139, 0.14654040229136217]
  - [0.2150208369473139, -0.14654040229136217]
  - [9.490412057419398e-12, 0.0]
  arclength: 9.548372637606128
  newton_iterations: 8
- parameter: 11.69702068520757
  piece: 0
  frequency_hz: 11.6970206852
  initial_state: [-0.6695158468899408, -0.933937051136905, 67.34186804026349, 68.62893546433183]
  metrics:
    stroke_amplitude_deg: 67.02383042288766
    mean_lift_N: 0.0425781438908897
    mean_lift_gf: 4.341762364404736
    mean_drag_N: 0.025472316228834817
    lift_to_drag: 1.6715458267862968
    lift_coefficient: 1.3142872421830083
    aero_power_W: 0.16925179124716752
    damping_power_W: 0.0025338517911793782
    input_power_W: 0.17178782616391963
    rotation_amplitude_deg: 68.72815841692885
    alpha_midstroke_deg: 24.769467215564553
    flip_phase_deg: -21.66392068699456
    flip_duration: 0.162
    floquet_multipliers:
    - [0.3019585080518723, 0.11448684378853018]
    - [0.3019585080518723, -0.11448684378853018]
    - [0.03792219153354067, 0.0]
    - [2.651005369652474e-08, 0.0]
    stable: true
    periodicity_residual: 0.0007240210994737455
  verification: {status: verified, energy_balance_error: 1.2708267061077148e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2982435708380428, 0.11747542750756747]
  - [0.2982435708380428, -0.11747542750756747]
  - [0.039140934167444616, 0.0]
  - [4.485260675711032e-09, 0.0]
  arclength: 9.597489915410726
  newton_iterations: 6
- parameter: 11.718770878829915
  piece: 0
  frequency_hz: 11.7187708788
  initial_state: [-0.6729891410231984, -0.9441544131336432, 66.4365922868932, 79.75256239470262]
  metrics:
    stroke_amplitude_deg: 66.47822004224558
    mean_lift_N: 0.042114881138841306
    mean_lift_gf: 4.294522710491483
    mean_drag_N: 0.025295179421295694
    lift_to_drag: 1.6649370394813376
    lift_coefficient: 1.316513323900548
    aero_power_W: 0.1666601120988804
    damping_power_W: 0.002523050812479619
    input_power_W: 0.1691852651103907
    rotation_amplitude_deg: 68.70555407217633
    alpha_midstroke_deg: 24.79425712488481
    flip_phase_deg: -21.536858542447078
    flip_duration: 0.1635
    floquet_multipliers:
    - [0.3047343119907524, 0.09669404888160286]
    - [0.3047343119907524, -0.09669404888160286]
    - [0.01778762496452276, 0.0]
    - [7.031266803025102e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2425426229076883e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3047343119907524, 0.09669404888160286]
  - [0.3047343119907524, -0.09669404888160286]
  - [0.01778762496452276, 0.0]
  - [7.031266803025102e-08, 0.0]
  arclength: 9.646607193215324
  newton_iterations: 4
- parameter: 11.742490528233551
  piece: 0
  frequency_hz: 11.7424905282
  initial_state: [-0.6769261615720573, -0.9595757488088271, 65.43722619739297, 94.38721768786438]
  metrics:
    stroke_amplitude_deg: 65.88100438856803
    mean_lift_N: 0.0415608876878089
    mean_lift_gf: 4.23803110010135
    mean_drag_N: 0.025063532146954427
    lift_to_drag: 1.6582214926501941
    lift_coefficient: 1.3175179047203176
    aero_power_W: 0.16375295287787497
    damping_power_W: 0.0025173139384013716
    input_power_W: 0.16627024811411353
    rotation_amplitude_deg: 68.68520775421275
    alpha_midstroke_deg: 24.75912075810075
    flip_phase_deg: -21.49751312394843
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.32023617803961013, 0.0]
    - [0.30140543332586345, 0.0]
    - [-2.430597542208055e-05, 2.7323709950931667e-05]
    - [-2.430597542208055e-05, -2.7323709950931667e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1248051304704792e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.32023617803961013, 0.0]
  - [0.30140543332586345, 0.0]
  - [-2.430597542208055e-05, 2.7323709950931667e-05]
  - [-2.430597542208055e-05, -2.7323709950931667e-05]
  arclength: 9.710459654361301
  newton_iterations: 4
- parameter: 11.759490842092314
  piece: 0
  frequency_hz: 11.7594908421
  initial_state: [-0.6802615756744584, -0.9786240290361299, 64.71265155313965, 110.21256798614989]
  metrics:
    stroke_amplitude_deg: 65.45088968815433
    mean_lift_N: 0.041073118796959344
    mean_lift_gf: 4.188292515482794
    mean_drag_N: 0.024819314166655823
    lift_to_drag: 1.6548853252415867
    lift_coefficient: 1.3154129322221604
    aero_power_W: 0.16153275372590167
    damping_power_W: 0.0025241629730751833
    input_power_W: 0.16405694574199128
    rotation_amplitude_deg: 68.68051755587746
    alpha_midstroke_deg: 24.82125811703909
    flip_phase_deg: -21.689742740896648
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.5276448478267941, 0.0]
    - [0.10089372244437392, 0.07463997127289146]
    - [0.10089372244437392, -0.07463997127289146]
    - [1.6209006316783495e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7703008120533624e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5276448478267941, 0.0]
  - [0.10089372244437392, 0.07463997127289146]
  - [0.10089372244437392, -0.07463997127289146]
  - [1.6209006316783495e-08, 0.0]
  arclength: 9.751963754106187
  newton_iterations: 4
- parameter: 11.763910890495572
  piece: 0
  frequency_hz: 11.7639108905
  initial_state: [-0.6828359901560256, -1.018495507488127, 64.53865044584563, 139.7360444174039]
  metrics:
    stroke_amplitude_deg: 65.30979765693125
    mean_lift_N: 0.04054868664647846
    mean_lift_gf: 4.13481531883757
    mean_drag_N: 0.024416550055928663
    lift_to_drag: 1.6607049953247879
    lift_coefficient: 1.30325450422519
    aero_power_W: 0.16047936095610407
    damping_power_W: 0.002566182033056764
    input_power_W: 0.16304554111046413
    rotation_amplitude_deg: 68.71999373222572
    alpha_midstroke_deg: 24.816429256745884
    flip_phase_deg: -22.80327981498692
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.3178369076205905, 0.19075072442874058]
    - [0.3178369076205905, -0.19075072442874058]
    - [0.002512395762481642, 0.0]
    - [4.5126190389510265e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1522527372153494e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3178369076205905, 0.19075072442874058]
  - [0.3178369076205905, -0.19075072442874058]
  - [0.002512395762481642, 0.0]
  - [4.5126190389510265e-07, 0.0]
  arclength: 9.805919083774539
  newton_iterations: 7
- parameter: 11.782214045820119
  piece: 0
  frequency_hz: 11.7822140458
  initial_state: [-0.6840064874399736, -1.0331630789454984, 63.862031683603256, 148.6505882951657]
  metrics:
    stroke_amplitude_deg: 64.84345756931388
    mean_lift_N: 0.0401858589444478
    mean_lift_gf: 4.097817189809752
    mean_drag_N: 0.02428364496522043
    lift_to_drag: 1.6548528444557178
    lift_coefficient: 1.306169931359814
    aero_power_W: 0.1584543232968231
    damping_power_W: 0.0025512669921993977
    input_power_W: 0.1610071601120961
    rotation_amplitude_deg: 68.69954400818192
    alpha_midstroke_deg: 24.8338882139917
    flip_phase_deg: -22.71284307393223
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.2942569281208872, 0.19522704789502096]
    - [0.2942569281208872, -0.19522704789502096]
    - [0.047771948044178725, 0.0]
    - [3.86971581126913e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.750020263075004e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2942569281208872, 0.19522704789502096]
  - [0.2942569281208872, -0.19522704789502096]
  - [0.047771948044178725, 0.0]
  - [3.86971581126913e-08, 0.0]
  arclength: 9.83829228157555
  newton_iterations: 5
- parameter: 11.805756437787414
  piece: 0
  frequency_hz: 11.8057564378
  initial_state: [-0.6853058940652392, -1.049385692194974, 62.97595264038489, 157.71683730538334]
  metrics:
    stroke_amplitude_deg: 64.24218767483602
    mean_lift_N: 0.03974382376092082
    mean_lift_gf: 4.052742145474838
    mean_drag_N: 0.024139695855276172
    lift_to_drag: 1.646409465935093
    lift_coefficient: 1.3108528349486948
    aero_power_W: 0.1558546563993588
    damping_power_W: 0.002530026400287642
    input_power_W: 0.15838616745677242
    rotation_amplitude_deg: 68.66860283959711
    alpha_midstroke_deg: 24.81483984103322
    flip_phase_deg: -22.490550426187255
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.29233796342229634, 0.1921474519156197]
    - [0.29233796342229634, -0.1921474519156197]
    - [0.06276548635490883, 0.0]
    - [3.86348012104405e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.373653961157994e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29233796342229634, 0.1921474519156197]
  - [0.29233796342229634, -0.1921474519156197]
  - [0.06276548635490883, 0.0]
  - [3.86348012104405e-08, 0.0]
  arclength: 9.880377438716863
  newton_iterations: 2
- parameter: 11.842070694063436
  piece: 0
  frequency_hz: 11.8420706941
  initial_state: [-0.6872180714113478, -1.0762371137477185, 61.62151851861715, 171.56693333081392]
  metrics:
    stroke_amplitude_deg: 63.32677015614579
    mean_lift_N: 0.03905441480375301
    mean_lift_gf: 3.982441996375216
    mean_drag_N: 0.023908135726429334
    lift_to_drag: 1.6335198716719752
    lift_coefficient: 1.3175063903659205
    aero_power_W: 0.15185876262498904
    damping_power_W: 0.0025001611930268513
    input_power_W: 0.15436022976613897
    rotation_amplitude_deg: 68.62057791758593
    alpha_midstroke_deg: 24.84146963150604
    flip_phase_deg: -22.14274428464118
    flip_duration: 0.16725
    floquet_multipliers:
    - [0.2918640721519896, 0.18582675750545521]
    - [0.2918640721519896, -0.18582675750545521]
    - [0.05423083335662605, 0.0]
    - [5.3618724204620307e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.460392453804496e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2918640721519896, 0.18582675750545521]
  - [0.2918640721519896, -0.18582675750545521]
  - [0.05423083335662605, 0.0]
  - [5.3618724204620307e-08, 0.0]
  arclength: 9.947713690142965
  newton_iterations: 2
- parameter: 11.893763024832644
  piece: 0
  frequency_hz: 11.8937630248
  initial_state: [-0.6902707819255529, -1.1245784979058475, 59.776710092899066, 193.31577984223966]
  metrics:
    stroke_amplitude_deg: 62.082553698475024
    mean_lift_N: 0.038043880163203876
    mean_lift_gf: 3.8793961407008384
    mean_drag_N: 0.02352020808262472
    lift_to_drag: 1.6174976016180889
    lift_coefficient: 1.3237917433174349
    aero_power_W: 0.1462216939647983
    damping_power_W: 0.0024688383072753485
    input_power_W: 0.14873271151794829
    rotation_amplitude_deg: 68.56305508921899
    alpha_midstroke_deg: 24.878572825273658
    flip_phase_deg: -21.786366950572646
    flip_duration: 0.17187500000000003
    floquet_multipliers:
    - [0.3064731990906153, 0.18668789671693567]
    - [0.3064731990906153, -0.18668789671693567]
    - [0.0287759033614229, 0.0]
    - [1.2719836862337565e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002835909158392239, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3064731990906153, 0.18668789671693567]
  - [0.3064731990906153, -0.18668789671693567]
  - [0.0287759033614229, 0.0]
  - [1.2719836862337565e-07, 0.0]
  arclength: 10.055451692424729
  newton_iterations: 5
- parameter: 11.933220144056914
  piece: 0
  frequency_hz: 11.9332201441
  initial_state: [-0.6932007942275172, -1.185740933846142, 59.47487376979532, 118.71751132439731]
  metrics:
    stroke_amplitude_deg: 61.04915326829012
    mean_lift_N: 0.03699017406505117
    mean_lift_gf: 3.771948021500836
    mean_drag_N: 0.02303705708849381
    lift_to_drag: 1.6056813994495178
    lift_coefficient: 1.3222828080947844
    aero_power_W: 0.1413598763535714
    damping_power_W: 0.0024731114208804464
    input_power_W: 0.14383025803295565
    rotation_amplitude_deg: 68.53682681207407
    alpha_midstroke_deg: 24.935183592185147
    flip_phase_deg: -21.985017384824467
    flip_duration: 0.168
    floquet_multipliers:
    - [0.6006164040160623, 0.0]
    - [0.10376679844662862, 0.10397417688043889]
    - [0.10376679844662862, -0.10397417688043889]
    - [3.925707910603616e-08, 0.0]
    stable: true
    periodicity_residual: 0.01833966895835122
  verification: {status: verified, energy_balance_error: -1.8978909817127585e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.21784345158795715, 0.0]
  - [0.13447523707503434, 0.10551262168927217]
  - [0.13447523707503434, -0.10551262168927217]
  - [3.4826541209583195e-07, 0.0]
  arclength: 10.195511095391021
  newton_iterations: 10
- parameter: 12.017255785836689
  piece: 0
  frequency_hz: 12.0172557858
  initial_state: [-0.6944426411600277, -1.1212827555153377, 59.98167800317979, -223.50554363048883]
  metrics:
    stroke_amplitude_deg: 58.97999462173662
    mean_lift_N: 0.03504683628634427
    mean_lift_gf: 3.573782717476842
    mean_drag_N: 0.02212962443264117
    lift_to_drag: 1.583706781514567
    lift_coefficient: 1.3235529594412643
    aero_power_W: 0.13257758773291942
    damping_power_W: 0.0024482140438746147
    input_power_W: 0.13505540164542196
    rotation_amplitude_deg: 68.48057045386379
    alpha_midstroke_deg: 24.483575863171467
    flip_phase_deg: -22.6475813719939
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.2717398171665687, 0.25398376314774856]
    - [0.2717398171665687, -0.25398376314774856]
    - [0.06146260241424283, 0.0]
    - [1.1182870618770457e-07, 0.0]
    stable: true
    periodicity_residual: 0.0008712829514229
  verification: {status: verified, energy_balance_error: 0.00021916834326729678, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2665879689668861, 0.26341823323670566]
  - [0.2665879689668861, -0.26341823323670566]
  - [0.07172223620270365, 0.0]
  - [9.641939720227657e-08, 0.0]
  arclength: 10.279546737170795
  newton_iterations: 9
- parameter: 12.04207912911188
  piece: 0
  frequency_hz: 12.0420791291
  initial_state: [-0.693627418216315, -1.1017425145739772, 59.05959999861945, -223.8231235750239]
  metrics:
    stroke_amplitude_deg: 58.37737405351287
    mean_lift_N: 0.03460718950974771
    mean_lift_gf: 3.528951222868942
    mean_drag_N: 0.02198528314269536
    lift_to_drag: 1.5741070644908204
    lift_coefficient: 1.3285773308977467
    aero_power_W: 0.1301802376823586
    damping_power_W: 0.0024285861485176595
    input_power_W: 0.1326240059643193
    rotation_amplitude_deg: 68.4474933983847
    alpha_midstroke_deg: 24.467058517830903
    flip_phase_deg: -22.397924663559344
    flip_duration: 0.178875
    floquet_multipliers:
    - [0.26962734535158184, 0.2547777578159826]
    - [0.26962734535158184, -0.2547777578159826]
    - [0.057728557433445064, 0.0]
    - [1.4869679410819712e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011447500271664745, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.26962734535158184, 0.2547777578159826]
  - [0.26962734535158184, -0.2547777578159826]
  - [0.057728557433445064, 0.0]
  - [1.4869679410819712e-07, 0.0]
  arclength: 10.329968122238661
  newton_iterations: 3
- parameter: 12.074216878214935
  piece: 0
  frequency_hz: 12.0742168782
  initial_state: [-0.6927226510656536, -1.0737157193542304, 57.87559135427759, -224.45821904413344]
  metrics:
    stroke_amplitude_deg: 57.60985342358305
    mean_lift_N: 0.034019387581323036
    mean_lift_gf: 3.4690121072255087
    mean_drag_N: 0.02177432165024087
    lift_to_drag: 1.5623626824189358
    lift_coefficient: 1.3339132206874273
    aero_power_W: 0.12707154698542908
    damping_power_W: 0.0024076637195599897
    input_power_W: 0.12947933379568569
    rotation_amplitude_deg: 68.40830916524534
    alpha_midstroke_deg: 24.456964643718504
    flip_phase_deg: -22.12325578793925
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.2740152902646244, 0.23818401233303438]
    - [0.2740152902646244, -0.23818401233303438]
    - [0.03179586840151303, 0.0]
    - [2.695680229979505e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.506590203146012e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2740152902646244, 0.23818401233303438]
  - [0.2740152902646244, -0.23818401233303438]
  - [0.03179586840151303, 0.0]
  - [2.695680229979505e-07, 0.0]
  arclength: 10.395515922826885
  newton_iterations: 4
- parameter: 12.117964787832657
  piece: 0
  frequency_hz: 12.1179647878
  initial_state: [-0.69225763132149, -1.0231451400929987, 56.2855310669708, -226.59682856607685]
  metrics:
    stroke_amplitude_deg: 56.58913966143003
    mean_lift_N: 0.03314863985100349
    mean_lift_gf: 3.3802205494234516
    mean_drag_N: 0.021412385812347046
    lift_to_drag: 1.548105855251728
    lift_coefficient: 1.3373735491429064
    aero_power_W: 0.12274017931859757
    damping_power_W: 0.0023919870631567276
    input_power_W: 0.12513504255608981
    rotation_amplitude_deg: 68.36710122353635
    alpha_midstroke_deg: 24.522972770931517
    flip_phase_deg: -21.957257296875763
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.28507560484852174, 0.19642523368369025]
    - [0.28507560484852174, -0.19642523368369025]
    - [8.042762141160652e-05, 8.160384616013036e-05]
    - [8.042762141160652e-05, -8.160384616013036e-05]
    stable: true
    periodicity_residual: 0.00012399067818426201
  verification: {status: verified, energy_balance_error: 2.2984563530462354e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.286773742321467, 0.19699101233744304]
  - [0.286773742321467, -0.19699101233744304]
  - [0.00010204796476041937, 6.323526449488616e-05]
  - [0.00010204796476041937, -6.323526449488616e-05]
  arclength: 10.480728063591577
  newton_iterations: 3
- parameter: 12.146695441073025
  piece: 0
  frequency_hz: 12.1466954411
  initial_state: [-0.6951280450304157, -0.9298316667335402, 55.290396271224836, -234.0929910324208]
  metrics:
    stroke_amplitude_deg: 55.89770843867342
    mean_lift_N: 0.03222816516284832
    mean_lift_gf: 3.2863582531086886
    mean_drag_N: 0.02087951849837316
    lift_to_drag: 1.5435300945929094
    lift_coefficient: 1.3263063804157709
    aero_power_W: 0.11928393919247
    damping_power_W: 0.0024233825915845326
    input_power_W: 0.12171535123164641
    rotation_amplitude_deg: 68.372702095001
    alpha_midstroke_deg: 24.505074498203257
    flip_phase_deg: -22.789475215445943
    flip_duration: 0.172625
    floquet_multipliers:
    - [1.1911660493472684, 0.0]
    - [0.11881874764034878, 0.2634625001258316]
    - [0.11881874764034878, -0.2634625001258316]
    - [2.1524753525027582e-08, 0.0]
    stable: false
    periodicity_residual: 0.0046208872648016664
  verification: {status: verified, energy_balance_error: 6.596906232963087e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.08984436817018, 0.0]
  - [0.11453435800403687, 0.25954353488735665]
  - [0.11453435800403687, -0.25954353488735665]
  - [2.2387894401710273e-08, 0.0]
  arclength: 10.591503846585677
  newton_iterations: 4
- parameter: 12.145269656609536
  piece: 0
  frequency_hz: 12.1452696566
  initial_state: [-0.695382381173494, -0.9247623878559761, 55.33740679547481, -234.70353615691957]
  metrics:
    stroke_amplitude_deg: 55.914988124881056
    mean_lift_N: 0.03220595862483025
    mean_lift_gf: 3.284093816423575
    mean_drag_N: 0.02085914565256811
    lift_to_drag: 1.5439730447860005
    lift_coefficient: 1.3248844546271015
    aero_power_W: 0.11933086390432235
    damping_power_W: 0.002428580451079768
    input_power_W: 0.12175462140451224
    rotation_amplitude_deg: 68.3769048978005
    alpha_midstroke_deg: 24.49753902671918
    flip_phase_deg: -22.903950836556856
    flip_duration: 0.17175
    floquet_multipliers:
    - [1.532878946847554, 0.0]
    - [0.12215962845001718, 0.2593396496222532]
    - [0.12215962845001718, -0.2593396496222532]
    - [2.5207007555233886e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9612056070184865e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.532878946847554, 0.0]
  - [0.12215962845001718, 0.2593396496222532]
  - [0.12215962845001718, -0.2593396496222532]
  - [2.5207007555233886e-08, 0.0]
  arclength: 10.609504911322219
  newton_iterations: 10
- parameter: 12.143610182009345
  piece: 0
  frequency_hz: 12.143610182
  initial_state: [-0.6962101618693576, -0.9108666721245957, 55.41748844455703, -236.19580819999567]
  metrics:
    stroke_amplitude_deg: 55.946131483328884
    mean_lift_N: 0.032150960208907675
    mean_lift_gf: 3.2784855387831393
    mean_drag_N: 0.020798457464477383
    lift_to_drag: 1.5458338804125134
    lift_coefficient: 1.3215109331420376
    aero_power_W: 0.11935302137963416
    damping_power_W: 0.0024384909585798754
    input_power_W: 0.12178681303778012
    rotation_amplitude_deg: 68.38795578729533
    alpha_midstroke_deg: 24.519643557237035
    flip_phase_deg: -23.15874124958897
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [2.0844617911092147, 0.0]
    - [0.1535547177525092, 0.28386960196393574]
    - [0.1535547177525092, -0.28386960196393574]
    - [9.908252485899596e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.8586283003058806e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.0844617911092147, 0.0]
  - [0.1535547177525092, 0.28386960196393574]
  - [0.1535547177525092, -0.28386960196393574]
  - [9.908252485899596e-09, 0.0]
  arclength: 10.620305550164144
  newton_iterations: 4
- parameter: 12.140167322251495
  piece: 0
  frequency_hz: 12.1401673223
  initial_state: [-0.6973471407911942, -0.8932038167454487, 55.57755023137684, -238.15669212585163]
  metrics:
    stroke_amplitude_deg: 56.01886887852859
    mean_lift_N: 0.03210287986204074
    mean_lift_gf: 3.2735827078605575
    mean_drag_N: 0.020727070547258506
    lift_to_drag: 1.5488382590701835
    lift_coefficient: 1.3168567947972245
    aero_power_W: 0.11952223011495837
    damping_power_W: 0.0024518238653268203
    input_power_W: 0.12196950941589263
    rotation_amplitude_deg: 68.40045799264715
    alpha_midstroke_deg: 24.571944482577496
    flip_phase_deg: -23.513119712330987
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [3.3907273152754436, 0.0]
    - [0.17747504278738896, 0.2838261484336681]
    - [0.17747504278738896, -0.2838261484336681]
    - [5.944959269668841e-09, 0.0]
    stable: false
    periodicity_residual: 0.00937358184649071
  verification: {status: verified, energy_balance_error: -3.725983989214819e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.54896135100541, 0.0]
  - [0.18588415556457083, 0.28563623341246236]
  - [0.18588415556457083, -0.28563623341246236]
  - [3.049503466986702e-09, 0.0]
  arclength: 10.634346380658645
  newton_iterations: 3
- parameter: 12.135533810908553
  piece: 0
  frequency_hz: 12.1355338109
  initial_state: [-0.6986746745341921, -0.8688733748248688, 55.81503641485057, -240.7097919298959]
  metrics:
    stroke_amplitude_deg: 56.1174162820215
    mean_lift_N: 0.03204308693753658
    mean_lift_gf: 3.267485526406732
    mean_drag_N: 0.020632145601657347
    lift_to_drag: 1.5530661500839065
    lift_coefficient: 1.3107921003829426
    aero_power_W: 0.11980543823137373
    damping_power_W: 0.0024683491775044
    input_power_W: 0.12226946024791642
    rotation_amplitude_deg: 68.42215217459841
    alpha_midstroke_deg: 24.604740362096887
    flip_phase_deg: -24.011687806483263
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [1.1589972394008843, 0.0]
    - [0.2287748792886492, 0.2115859287036276]
    - [0.2287748792886492, -0.2115859287036276]
    - [2.115470273756974e-08, 0.0]
    stable: false
    periodicity_residual: 0.0030049242013403077
  verification: {status: verified, energy_balance_error: -3.5390366105584066e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.7952575471114995, 0.0]
  - [0.25749133495120535, 0.18329415677236643]
  - [0.25749133495120535, -0.18329415677236643]
  - [2.2799161929813136e-08, 0.0]
  arclength: 10.652599460301497
  newton_iterations: 4
- parameter: 12.136704831090418
  piece: 0
  frequency_hz: 12.1367048311
  initial_state: [-0.6986563997501708, -0.8632994554875287, 55.796434661282014, -241.04669034455253]
  metrics:
    stroke_amplitude_deg: 56.08920360244329
    mean_lift_N: 0.03200363463723414
    mean_lift_gf: 3.2634625113809648
    mean_drag_N: 0.020606433236003287
    lift_to_drag: 1.5530894779654447
    lift_coefficient: 1.3102426976239598
    aero_power_W: 0.11970447711770006
    damping_power_W: 0.002469158936937238
    input_power_W: 0.12216936870785129
    rotation_amplitude_deg: 68.42294299406076
    alpha_midstroke_deg: 24.503863785022457
    flip_phase_deg: -24.08849809463891
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.3139758101793545, 0.3505006138880889]
    - [0.3139758101793545, -0.3505006138880889]
    - [0.04037562507337979, 0.0]
    - [2.475035670447793e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.492976047221967e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3139758101793545, 0.3505006138880889]
  - [0.3139758101793545, -0.3505006138880889]
  - [0.04037562507337979, 0.0]
  - [2.475035670447793e-07, 0.0]
  arclength: 10.65556558574346
  newton_iterations: 3
- parameter: 12.139354816711268
  piece: 0
  frequency_hz: 12.1393548167
  initial_state: [-0.6984040195452205, -0.8591174472386025, 55.7223067602629, -241.11785802576355]
  metrics:
    stroke_amplitude_deg: 56.02736788026368
    mean_lift_N: 0.031952742893328535
    mean_lift_gf: 3.258272997744238
    mean_drag_N: 0.020583592589938693
    lift_to_drag: 1.552340426177455
    lift_coefficient: 1.3104759793671024
    aero_power_W: 0.11949089988743461
    damping_power_W: 0.002467571194623307
    input_power_W: 0.12195425630273739
    rotation_amplitude_deg: 68.4213052501225
    alpha_midstroke_deg: 24.529965481970535
    flip_phase_deg: -24.115147220134393
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.26972377742150244, 0.35030113308050165]
    - [0.26972377742150244, -0.35030113308050165]
    - [-4.363896154985596e-05, 0.00010303955089068535]
    - [-4.363896154985596e-05, -0.00010303955089068535]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.456032981797858e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.26972377742150244, 0.35030113308050165]
  - [0.26972377742150244, -0.35030113308050165]
  - [-4.363896154985596e-05, 0.00010303955089068535]
  - [-4.363896154985596e-05, -0.00010303955089068535]
  arclength: 10.659421548818013
  newton_iterations: 3
- parameter: 12.142873696154245
  piece: 0
  frequency_hz: 12.1428736962
  initial_state: [-0.6980207612269014, -0.8557403619983924, 55.61574074910887, -241.0312468034661]
  metrics:
    stroke_amplitude_deg: 55.94616919695099
    mean_lift_N: 0.031895138573527854
    mean_lift_gf: 3.252398991860406
    mean_drag_N: 0.020562396317001512
    lift_to_drag: 1.5511391805611752
    lift_coefficient: 1.3111530821005237
    aero_power_W: 0.11921143202089916
    damping_power_W: 0.002464618672712145
    input_power_W: 0.12167188433792935
    rotation_amplitude_deg: 68.41756578985756
    alpha_midstroke_deg: 24.56005492565886
    flip_phase_deg: -24.112302036382193
    flip_duration: 0.1665
    floquet_multipliers:
    - [0.2574292580431098, 0.3462013291011645]
    - [0.2574292580431098, -0.3462013291011645]
    - [0.00711307799163557, 0.0]
    - [1.9140991432128577e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4242550813068796e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2574292580431098, 0.3462013291011645]
  - [0.2574292580431098, -0.3462013291011645]
  - [0.00711307799163557, 0.0]
  - [1.9140991432128577e-06, 0.0]
  arclength: 10.664434300814932
  newton_iterations: 2
- parameter: 12.148492005597523
  piece: 0
  frequency_hz: 12.1484920056
  initial_state: [-0.6973756338924922, -0.8517759446693917, 55.44039231124188, -240.7788296598962]
  metrics:
    stroke_amplitude_deg: 55.81693179485183
    mean_lift_N: 0.031809407451295756
    mean_lift_gf: 3.24365685033072
    mean_drag_N: 0.020534289443297396
    lift_to_drag: 1.5490873224093311
    lift_coefficient: 1.3124763478244343
    aero_power_W: 0.1187673738862634
    damping_power_W: 0.002459385089936798
    input_power_W: 0.12122265597552095
    rotation_amplitude_deg: 68.41084414475155
    alpha_midstroke_deg: 24.533635785676303
    flip_phase_deg: -24.082674525570802
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.24554988809002704, 0.3483542525061058]
    - [0.24554988809002704, -0.3483542525061058]
    - [0.024198105521073637, 0.0]
    - [4.925853130718212e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.384681391635094e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24554988809002704, 0.3483542525061058]
  - [0.24554988809002704, -0.3483542525061058]
  - [0.024198105521073637, 0.0]
  - [4.925853130718212e-07, 0.0]
  arclength: 10.672454704010002
  newton_iterations: 3
- parameter: 12.155750982743587
  piece: 0
  frequency_hz: 12.1557509827
  initial_state: [-0.6965173750600966, -0.847611941726525, 55.21016092632272, -240.37574546343788]
  metrics:
    stroke_amplitude_deg: 55.65041343030506
    mean_lift_N: 0.03170257648100262
    mean_lift_gf: 3.232763123085113
    mean_drag_N: 0.020501521945138136
    lift_to_drag: 1.5463523423206529
    lift_coefficient: 1.3143370500334368
    aero_power_W: 0.11819513432418484
    damping_power_W: 0.002452331839898104
    input_power_W: 0.12064343577467687
    rotation_amplitude_deg: 68.40206999519071
    alpha_midstroke_deg: 24.549010036934245
    flip_phase_deg: -24.02723855709279
    flip_duration: 0.169
    floquet_multipliers:
    - [0.2462893090448251, 0.34031097904799945]
    - [0.2462893090448251, -0.34031097904799945]
    - [0.037116135132172, 0.0]
    - [4.0505772405156033e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.340744881966901e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2462893090448251, 0.34031097904799945]
  - [0.2462893090448251, -0.34031097904799945]
  - [0.037116135132172, 0.0]
  - [4.0505772405156033e-07, 0.0]
  arclength: 10.682881228163593
  newton_iterations: 3
- parameter: 12.165187086868842
  piece: 0
  frequency_hz: 12.1651870869
  initial_state: [-0.6954166101640136, -0.8428039290121042, 54.91016040282158, -239.8098065690112]
  metrics:
    stroke_amplitude_deg: 55.43681847292584
    mean_lift_N: 0.03156703804707715
    mean_lift_gf: 3.218942049229569
    mean_drag_N: 0.02046135071410779
    lift_to_drag: 1.5427641355715662
    lift_coefficient: 1.3167769756174095
    aero_power_W: 0.11745795867017368
    damping_power_W: 0.0024431218497558433
    input_power_W: 0.11989713847678636
    rotation_amplitude_deg: 68.39046087350593
    alpha_midstroke_deg: 24.509014661983205
    flip_phase_deg: -23.944478295863245
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.24476852398419813, 0.3376715637584678]
    - [0.24476852398419813, -0.3376715637584678]
    - [0.046839827509277364, 0.0]
    - [3.578592771759813e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2878542334248066e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24476852398419813, 0.3376715637584678]
  - [0.24476852398419813, -0.3376715637584678]
  - [0.046839827509277364, 0.0]
  - [3.578592771759813e-07, 0.0]
  arclength: 10.69643570956326
  newton_iterations: 2
- parameter: 12.180196437380822
  piece: 0
  frequency_hz: 12.1801964374
  initial_state: [-0.6936528822095128, -0.8358216256596386, 54.431495190490104, -238.86385800911495]
  metrics:
    stroke_amplitude_deg: 55.09905659489959
    mean_lift_N: 0.031353507592668
    mean_lift_gf: 3.1971680025970133
    mean_drag_N: 0.020398721491850742
    lift_to_drag: 1.5370329755810275
    lift_coefficient: 1.320692750047354
    aero_power_W: 0.11628986447664119
    damping_power_W: 0.0024285756663315326
    input_power_W: 0.11871463268341727
    rotation_amplitude_deg: 68.37172148796995
    alpha_midstroke_deg: 24.528015330639448
    flip_phase_deg: -23.800755300554954
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.2423848856713684, 0.33524357663870413]
    - [0.2423848856713684, -0.33524357663870413]
    - [0.05528416390221271, 0.0]
    - [3.276692784025661e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2072369423994685e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2423848856713684, 0.33524357663870413]
  - [0.2423848856713684, -0.33524357663870413]
  - [0.05528416390221271, 0.0]
  - [3.276692784025661e-07, 0.0]
  arclength: 10.71812287980273
  newton_iterations: 2
- parameter: 12.20407911094054
  piece: 0
  frequency_hz: 12.2040791109
  initial_state: [-0.6908871589973972, -0.8252566452355721, 53.67358236133007, -237.32714946603124]
  metrics:
    stroke_amplitude_deg: 54.56923950562197
    mean_lift_N: 0.031015708803997042
    mean_lift_gf: 3.162722112443805
    mean_drag_N: 0.020298615734415378
    lift_to_drag: 1.5279716217993782
    lift_coefficient: 1.3267480273350576
    aero_power_W: 0.11444757051981243
    damping_power_W: 0.002406202192275465
    input_power_W: 0.1168501751019729
    rotation_amplitude_deg: 68.3417898791121
    alpha_midstroke_deg: 24.595901883970324
    flip_phase_deg: -23.561506765438942
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.23996225153619244, 0.33219146742477174]
    - [0.23996225153619244, -0.33219146742477174]
    - [0.060836020556694424, 0.0]
    - [3.4473503715077594e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0788230414292176e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23996225153619244, 0.33219146742477174]
  - [0.23996225153619244, -0.33219146742477174]
  - [0.060836020556694424, 0.0]
  - [3.4473503715077594e-07, 0.0]
  arclength: 10.752822352185879
  newton_iterations: 2
- parameter: 12.241878402503575
  piece: 0
  frequency_hz: 12.2418784025
  initial_state: [-0.6866186952209893, -0.8085158347356981, 52.48587828678165, -234.93764687280574]
  metrics:
    stroke_amplitude_deg: 53.74694559782755
    mean_lift_N: 0.03047911837252719
    mean_lift_gf: 3.108005116173942
    mean_drag_N: 0.020133050329660118
    lift_to_drag: 1.5138847752059303
    lift_coefficient: 1.3357072146283038
    aero_power_W: 0.11156262623710136
    damping_power_W: 0.0023733228156153636
    input_power_W: 0.11393268701467237
    rotation_amplitude_deg: 68.29418354479316
    alpha_midstroke_deg: 24.543996653937768
    flip_phase_deg: -23.18020536100178
    flip_duration: 0.187
    floquet_multipliers:
    - [0.23710185285899005, 0.3275111869030453]
    - [0.23710185285899005, -0.3275111869030453]
    - [0.06087418858912961, 0.0]
    - [4.098298424962315e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.863127456954193e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23710185285899005, 0.3275111869030453]
  - [0.23710185285899005, -0.3275111869030453]
  - [0.06087418858912961, 0.0]
  - [4.098298424962315e-07, 0.0]
  arclength: 10.808341507998916
  newton_iterations: 2
- parameter: 12.300704136770879
  piece: 0
  frequency_hz: 12.3007041368
  initial_state: [-0.680241668062758, -0.7797407460486905, 50.66411534097082, -231.4821976876212]
  metrics:
    stroke_amplitude_deg: 52.49912470575529
    mean_lift_N: 0.029624904193354396
    mean_lift_gf: 3.020899511388129
    mean_drag_N: 0.0198462361379101
    lift_to_drag: 1.4927215411271446
    lift_coefficient: 1.3477379417060942
    aero_power_W: 0.10711255332801241
    damping_power_W: 0.0023298754069681596
    input_power_W: 0.10943972736222725
    rotation_amplitude_deg: 68.22714945293616
    alpha_midstroke_deg: 24.585456559597333
    flip_phase_deg: -22.626746718957097
    flip_duration: 0.1985
    floquet_multipliers:
    - [0.23597428632435652, 0.3178521141003106]
    - [0.23597428632435652, -0.3178521141003106]
    - [0.04651045038464398, 0.0]
    - [7.011397812697494e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.468365755680222e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23597428632435652, 0.3178521141003106]
  - [0.23597428632435652, -0.3178521141003106]
  - [0.04651045038464398, 0.0]
  - [7.011397812697494e-07, 0.0]
  arclength: 10.897172157299776
  newton_iterations: 2
- parameter: 12.385922969433238
  piece: 0
  frequency_hz: 12.3859229694
  initial_state: [-0.672177196463043, -0.7174181960540477, 48.06923594283578, -227.81094521023695]
  metrics:
    stroke_amplitude_deg: 50.742803861503
    mean_lift_N: 0.02826889640583681
    mean_lift_gf: 2.8826251988025278
    mean_drag_N: 0.019304831938639435
    lift_to_drag: 1.4643430461186986
    lift_coefficient: 1.3577373147886898
    aero_power_W: 0.10056533646133083
    damping_power_W: 0.0022935926193561967
    input_power_W: 0.10285729100397552
    rotation_amplitude_deg: 68.14590878620558
    alpha_midstroke_deg: 24.701519794933454
    flip_phase_deg: -22.153390236611745
    flip_duration: 0.19925
    floquet_multipliers:
    - [0.24798073250321206, 0.27654778793489304]
    - [0.24798073250321206, -0.27654778793489304]
    - [0.001723767714172322, 0.0]
    - [3.167732283284721e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.592572286821596e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24798073250321206, 0.27654778793489304]
  - [0.24798073250321206, -0.27654778793489304]
  - [0.001723767714172322, 0.0]
  - [3.167732283284721e-05, 0.0]
  arclength: 11.039301196181153
  newton_iterations: 3
- parameter: 12.423635599733837
  piece: 0
  frequency_hz: 12.4236355997
  initial_state: [-0.6704970389450524, -0.6502999250756845, 46.915172358998575, -227.94962885155894]
  metrics:
    stroke_amplitude_deg: 49.9614878603218
    mean_lift_N: 0.027452928055638495
    mean_lift_gf: 2.7994195832051205
    mean_drag_N: 0.01887804622613561
    lift_to_drag: 1.4542250679326887
    lift_coefficient: 1.351864325526569
    aero_power_W: 0.09727997650223531
    damping_power_W: 0.0023081271863627933
    input_power_W: 0.09958465989065123
    rotation_amplitude_deg: 68.13145791941231
    alpha_midstroke_deg: 24.74888091437843
    flip_phase_deg: -22.57222655862015
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [0.48206088367840283, 0.0]
    - [0.09233313599929271, 0.15702804248605498]
    - [0.09233313599929271, -0.15702804248605498]
    - [5.564724504705947e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4581610768791553e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.48206088367840283, 0.0]
  - [0.09233313599929271, 0.15702804248605498]
  - [0.09233313599929271, -0.15702804248605498]
  - [5.564724504705947e-07, 0.0]
  arclength: 11.131685071454049
  newton_iterations: 6
- parameter: 12.428219706511618
  piece: 0
  frequency_hz: 12.4282197065
  initial_state: [-0.6712333104122788, -0.622145633552434, 46.76875756728797, -228.68359441161743]
  metrics:
    stroke_amplitude_deg: 49.85719091521989
    mean_lift_N: 0.02724959998447107
    mean_lift_gf: 2.778685890132825
    mean_drag_N: 0.01873807056651536
    lift_to_drag: 1.454237237913154
    lift_coefficient: 1.3464779541994811
    aero_power_W: 0.09668680012124888
    damping_power_W: 0.0023221915051083323
    input_power_W: 0.09900566664165016
    rotation_amplitude_deg: 68.13895066409006
    alpha_midstroke_deg: 24.687734464093854
    flip_phase_deg: -22.936686348407488
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.77227277986681, 0.0]
    - [0.06222249106835272, 0.24331041936879647]
    - [0.06222249106835272, -0.24331041936879647]
    - [2.0577222107448493e-07, 0.0]
    stable: true
    periodicity_residual: 0.0011873672366246083
  verification: {status: verified, energy_balance_error: -3.358378181611174e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.7733176761337744, 0.0]
  - [0.06219546052131608, 0.24597835577605698]
  - [0.06219546052131608, -0.24597835577605698]
  - [1.9196385506304386e-07, 0.0]
  arclength: 11.154781040272272
  newton_iterations: 4
- parameter: 12.42598511326845
  piece: 0
  frequency_hz: 12.4259851133
  initial_state: [-0.6738248476273657, -0.574115056204614, 46.83347892798896, -230.38337534947146]
  metrics:
    stroke_amplitude_deg: 49.88420947323066
    mean_lift_N: 0.027034892044602726
    mean_lift_gf: 2.756791773398941
    mean_drag_N: 0.01853902437119154
    lift_to_drag: 1.4582694052990848
    lift_coefficient: 1.3349019405958278
    aero_power_W: 0.09642235419234056
    damping_power_W: 0.0023513351738957584
    input_power_W: 0.09877060443019227
    rotation_amplitude_deg: 68.16318439802212
    alpha_midstroke_deg: 24.73468866908272
    flip_phase_deg: -23.726274075238514
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [2.0525324360430997, 0.0]
    - [0.09761485352026639, 0.32939054918727895]
    - [0.09761485352026639, -0.32939054918727895]
    - [4.558225568613974e-08, 0.0]
    stable: false
    periodicity_residual: 0.002516601273814656
  verification: {status: verified, energy_balance_error: -3.1233341760422714e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.091007397898967, 0.0]
  - [0.09999952097894756, 0.33276736857023825]
  - [0.09999952097894756, -0.33276736857023825]
  - [3.604160759249583e-08, 0.0]
  arclength: 11.184805799735964
  newton_iterations: 4
- parameter: 12.420625318836457
  piece: 0
  frequency_hz: 12.4206253188
  initial_state: [-0.6757785232755832, -0.5475824899441735, 47.002219859288985, -231.44650391619103]
  metrics:
    stroke_amplitude_deg: 49.98366464846675
    mean_lift_N: 0.026971838859874493
    mean_lift_gf: 2.750362137924214
    mean_drag_N: 0.018445282793914254
    lift_to_drag: 1.4622621491481522
    lift_coefficient: 1.3276390481766276
    aero_power_W: 0.09659701810747566
    damping_power_W: 0.002369080412665972
    input_power_W: 0.09896313473462699
    rotation_amplitude_deg: 68.18185177752372
    alpha_midstroke_deg: 24.69063504936499
    flip_phase_deg: -24.231962416050244
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [4.233538480342238, 0.0]
    - [0.1334183544557484, 0.34347641455328715]
    - [0.1334183544557484, -0.34347641455328715]
    - [1.362951469870645e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.994837949088107e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.233538480342238, 0.0]
  - [0.1334183544557484, 0.34347641455328715]
  - [0.1334183544557484, -0.34347641455328715]
  - [1.362951469870645e-08, 0.0]
  arclength: 11.204321893387363
  newton_iterations: 5
- parameter: 12.412070692357027
  piece: 0
  frequency_hz: 12.4120706924
  initial_state: [-0.6784126336704437, -0.512711303776269, 47.29056172617498, -232.74295387934734]
  metrics:
    stroke_amplitude_deg: 50.14898222908449
    mean_lift_N: 0.026917677013105903
    mean_lift_gf: 2.744839166596738
    mean_drag_N: 0.018331376138054235
    lift_to_drag: 1.4683936879799933
    lift_coefficient: 1.318066800292461
    aero_power_W: 0.0970058242695152
    damping_power_W: 0.002391476257589892
    input_power_W: 0.09939449503262555
    rotation_amplitude_deg: 68.20648804555759
    alpha_midstroke_deg: 24.714334585408153
    flip_phase_deg: -24.93504534666415
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [2.3922725752867526, 0.0]
    - [0.18531828279174006, 0.3055611715873258]
    - [0.18531828279174006, -0.3055611715873258]
    - [3.9974883556826216e-08, 0.0]
    stable: false
    periodicity_residual: 0.00265639152179271
  verification: {status: verified, energy_balance_error: -2.8225853741930614e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.8464834971087134, 0.0]
  - [0.19733541499652157, 0.2973856512789449]
  - [0.19733541499652157, -0.2973856512789449]
  - [4.033222092554484e-08, 0.0]
  arclength: 11.22969281513418
  newton_iterations: 4
- parameter: 12.412705513580844
  piece: 0
  frequency_hz: 12.4127055136
  initial_state: [-0.6785086279928166, -0.50506904203856, 47.29330163927157, -232.80389876196654]
  metrics:
    stroke_amplitude_deg: 50.137128922483846
    mean_lift_N: 0.02688261196256294
    mean_lift_gf: 2.7412635265419834
    mean_drag_N: 0.018302066244651208
    lift_to_drag: 1.4688293443599245
    lift_coefficient: 1.3168375708609452
    aero_power_W: 0.09697065729814525
    damping_power_W: 0.002393544570108729
    input_power_W: 0.09936143698013243
    rotation_amplitude_deg: 68.21082335063691
    alpha_midstroke_deg: 24.764041571316113
    flip_phase_deg: -25.065244444623737
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.3139923320482515, 0.4426611692111665]
    - [0.3139923320482515, -0.4426611692111665]
    - [0.09773776469988685, 0.0]
    - [4.343515714125665e-07, 0.0]
    stable: true
    periodicity_residual: 0.0004991224100801146
  verification: {status: verified, energy_balance_error: -2.7826571410165767e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2976506494629235, 0.44998614242901547]
  - [0.2976506494629235, -0.44998614242901547]
  - [0.07952720128174653, 0.0]
  - [4.930106538154672e-07, 0.0]
  arclength: 11.233815589918038
  newton_iterations: 4
- parameter: 11.983220144056915
  piece: 1
  frequency_hz: 11.9832201441
  initial_state: [-0.6951817860193404, -1.1472526601831112, 61.17904000425259, -218.12629326177426]
  metrics:
    stroke_amplitude_deg: 59.779914944531654
    mean_lift_N: 0.035618499567640335
    mean_lift_gf: 3.6320761491070175
    mean_drag_N: 0.022324849688385818
    lift_to_drag: 1.5954642501432093
    lift_coefficient: 1.3168324823416058
    aero_power_W: 0.13583069782720605
    damping_power_W: 0.0024778837581147716
    input_power_W: 0.13830930816074544
    rotation_amplitude_deg: 68.52305608941552
    alpha_midstroke_deg: 24.39865957567406
    flip_phase_deg: -22.97412001118174
    flip_duration: 0.1685
    floquet_multipliers:
    - [0.27492011132871036, 0.2561298884685724]
    - [0.27492011132871036, -0.2561298884685724]
    - [0.06176681318525643, 0.0]
    - [9.339465477592507e-08, 0.0]
    stable: true
    periodicity_residual: 0.0021887187632090373
  verification: {status: verified, energy_balance_error: 5.253264832809893e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27905005850543685, 0.2524299568144425]
  - [0.27905005850543685, -0.2524299568144425]
  - [0.05696440394659234, 0.0]
  - [1.2450649057641497e-07, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 12.012779927637613
  piece: 1
  frequency_hz: 12.0127799276
  initial_state: [-0.6943751353095997, -1.1247875857696152, 60.13810320349872, -223.39582459145635]
  metrics:
    stroke_amplitude_deg: 59.06677632746303
    mean_lift_N: 0.03511172718458709
    mean_lift_gf: 3.580399747578132
    mean_drag_N: 0.02216027429097526
    lift_to_drag: 1.5844446112693782
    lift_coefficient: 1.3230954759373603
    aero_power_W: 0.13298042432797286
    damping_power_W: 0.0024518789297975456
    input_power_W: 0.1354335376501359
    rotation_amplitude_deg: 68.48517219656414
    alpha_midstroke_deg: 24.4183023255846
    flip_phase_deg: -22.675669220839385
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [0.274768727988862, 0.25043834541555937]
    - [0.274768727988862, -0.25043834541555937]
    - [0.05553566247528033, 0.0]
    - [1.0588404182259172e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.114377331678335e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.274768727988862, 0.25043834541555937]
  - [0.274768727988862, -0.25043834541555937]
  - [0.05553566247528033, 0.0]
  - [1.0588404182259172e-07, 0.0]
  arclength: 0.05
  newton_iterations: 6
- parameter: 12.051552035600455
  piece: 1
  frequency_hz: 12.0515520356
  initial_state: [-0.6932787240960165, -1.0938111903997079, 58.7051314544814, -223.97415597170135]
  metrics:
    stroke_amplitude_deg: 58.142382065763286
    mean_lift_N: 0.03443118659501418
    mean_lift_gf: 3.5110039203004266
    mean_drag_N: 0.021927020517790385
    lift_to_drag: 1.5702628894371946
    lift_coefficient: 1.3304328490476585
    aero_power_W: 0.1292538381161448
    damping_power_W: 0.0024219910946493006
    input_power_W: 0.1316753588576091
    rotation_amplitude_deg: 68.4378775216686
    alpha_midstroke_deg: 24.48419893167613
    flip_phase_deg: -22.30577862937201
    flip_duration: 0.18
    floquet_multipliers:
    - [0.27063218929859767, 0.2494491658992498]
    - [0.27063218929859767, -0.2494491658992498]
    - [0.049627339570598866, 0.0]
    - [1.4048881196554952e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5720668551210057e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27063218929859767, 0.2494491658992498]
  - [0.27063218929859767, -0.2494491658992498]
  - [0.049627339570598866, 0.0]
  - [1.4048881196554952e-07, 0.0]
  arclength: 0.1
  newton_iterations: 3
- parameter: 12.102360479495196
  piece: 1
  frequency_hz: 12.1023604795
  initial_state: [-0.692254989344808, -1.0440611596608877, 56.84991011561817, -225.52738541344573]
  metrics:
    stroke_amplitude_deg: 56.95120413406757
    mean_lift_N: 0.03347601213804148
    mean_lift_gf: 3.4136032323006815
    mean_drag_N: 0.021558734551382203
    lift_to_drag: 1.5527818693743887
    lift_coefficient: 1.3369042278826786
    aero_power_W: 0.1243141098927304
    damping_power_W: 0.0023951064744167196
    input_power_W: 0.12670778899241303
    rotation_amplitude_deg: 68.38162098912235
    alpha_midstroke_deg: 24.426036251629643
    flip_phase_deg: -21.970296185379247
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.2795525092564367, 0.2196341663948719]
    - [0.2795525092564367, -0.2196341663948719]
    - [0.009737221377787146, 0.0]
    - [1.1679122038470395e-06, 0.0]
    stable: true
    periodicity_residual: 0.00022672969527735406
  verification: {status: verified, energy_balance_error: -1.1265090689666571e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27982050496651484, 0.2197053417599044]
  - [0.27982050496651484, -0.2197053417599044]
  - [0.009578610432245832, 0.0]
  - [1.1840614394926013e-06, 0.0]
  arclength: 0.165
  newton_iterations: 5
- parameter: 12.478737434771455
  piece: 2
  frequency_hz: 12.4787374348
  initial_state: [-0.6672659554087872, -0.4863077384895714, 45.67352991844101, -228.15798550358954]
  metrics:
    stroke_amplitude_deg: 48.87386208130349
    mean_lift_N: 0.026149840103511932
    mean_lift_gf: 2.666541592033154
    mean_drag_N: 0.01808417384260626
    lift_to_drag: 1.446006897030761
    lift_coefficient: 1.3337885881720648
    aero_power_W: 0.09337557530817327
    damping_power_W: 0.0023371071103635366
    input_power_W: 0.09571294271538229
    rotation_amplitude_deg: 68.1438328785308
    alpha_midstroke_deg: 24.78340032091356
    flip_phase_deg: -24.695879375866227
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.18028269045165124, 0.42468682703677735]
    - [0.18028269045165124, -0.42468682703677735]
    - [1.7295139854148468e-06, 0.0]
    - [0.04426765722898681, 0.0]
    stable: true
    periodicity_residual: 6.36644699647582e-05
  verification: {status: verified, energy_balance_error: 2.7195574402177188e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18098067764387293, 0.4245036053682283]
  - [0.18098067764387293, -0.4245036053682283]
  - [0.044201767247055206, 0.0]
  - [1.774315173973257e-06, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 12.527731128393
  piece: 2
  frequency_hz: 12.5277311284
  initial_state: [-0.6590545362950662, -0.4805227220811728, 44.481404967624115, -224.74831189858452]
  metrics:
    stroke_amplitude_deg: 47.96967693119094
    mean_lift_N: 0.025635474487572606
    mean_lift_gf: 2.6140908962359832
    mean_drag_N: 0.017942650180765813
    lift_to_drag: 1.428745153547794
    lift_coefficient: 1.346714376589591
    aero_power_W: 0.09077029299929495
    damping_power_W: 0.0022963381706561517
    input_power_W: 0.09306690389805006
    rotation_amplitude_deg: 68.09264387174207
    alpha_midstroke_deg: 24.81939074216175
    flip_phase_deg: -24.26319688618838
    flip_duration: 0.19925
    floquet_multipliers:
    - [0.17396975061414938, 0.417937812821269]
    - [0.17396975061414938, -0.417937812821269]
    - [0.05264285746699776, 0.0]
    - [1.7627143668165579e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.930452046085337e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17396975061414938, 0.417937812821269]
  - [0.17396975061414938, -0.417937812821269]
  - [0.05264285746699776, 0.0]
  - [1.7627143668165579e-06, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.606133426426323
  piece: 2
  frequency_hz: 12.6061334264
  initial_state: [-0.6465045664868198, -0.47067803495584715, 42.62114086867006, -219.55917679832146]
  metrics:
    stroke_amplitude_deg: 46.57867226768456
    mean_lift_N: 0.024812770765635213
    mean_lift_gf: 2.5301984638622987
    mean_drag_N: 0.01769641965614923
    lift_to_drag: 1.4021350786068842
    lift_coefficient: 1.3653683328625559
    aero_power_W: 0.08669468714888655
    damping_power_W: 0.0022386474412303486
    input_power_W: 0.08893362755431893
    rotation_amplitude_deg: 68.01355964041625
    alpha_midstroke_deg: 24.850462292182613
    flip_phase_deg: -23.56098841611656
    flip_duration: 0.22925
    floquet_multipliers:
    - [0.16474574702216196, 0.41016705803636694]
    - [0.16474574702216196, -0.41016705803636694]
    - [0.05475173219817636, 0.0]
    - [2.2824261963364623e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2941892744613344e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16474574702216196, 0.41016705803636694]
  - [0.16474574702216196, -0.41016705803636694]
  - [0.05475173219817636, 0.0]
  - [2.2824261963364623e-06, 0.0]
  arclength: 0.13
  newton_iterations: 2
- parameter: 12.731495967988812
  piece: 2
  frequency_hz: 12.731495968
  initial_state: [-0.6279770682125865, -0.4444527958886525, 39.75201501817721, -212.0894472041063]
  metrics:
    stroke_amplitude_deg: 44.475544078835426
    mean_lift_N: 0.023463656134684378
    mean_lift_gf: 2.392627057627669
    mean_drag_N: 0.017222560316617116
    lift_to_drag: 1.3623790948228276
    lift_coefficient: 1.3883751877273147
    aero_power_W: 0.0803225168455353
    damping_power_W: 0.0021710202987532236
    input_power_W: 0.08249386892815572
    rotation_amplitude_deg: 67.89961720608927
    alpha_midstroke_deg: 24.844236827217454
    flip_phase_deg: -22.589248075307555
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [0.1647764444004171, 0.38911183944010125]
    - [0.1647764444004171, -0.38911183944010125]
    - [0.03113121059870252, 0.0]
    - [6.6861341506409674e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.021921525795337e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1647764444004171, 0.38911183944010125]
  - [0.1647764444004171, -0.38911183944010125]
  - [0.03113121059870252, 0.0]
  - [6.6861341506409674e-06, 0.0]
  arclength: 0.258
  newton_iterations: 3
- parameter: 12.812607581551317
  piece: 2
  frequency_hz: 12.8126075816
  initial_state: [-0.6172986409886574, -0.4085836383838087, 37.924329785167, -207.94299363165698]
  metrics:
    stroke_amplitude_deg: 43.17750925094983
    mean_lift_N: 0.02251180799067161
    mean_lift_gf: 2.295565559153392
    mean_drag_N: 0.016817266917002385
    lift_to_drag: 1.3386127544846185
    lift_coefficient: 1.3955092685389296
    aero_power_W: 0.0761508431295976
    damping_power_W: 0.0021515936181140754
    input_power_W: 0.07830280711142908
    rotation_amplitude_deg: 67.84062143277602
    alpha_midstroke_deg: 24.884757255790625
    flip_phase_deg: -22.289498053390304
    flip_duration: 0.22775
    floquet_multipliers:
    - [0.17467677945729557, 0.35842988738395326]
    - [0.17467677945729557, -0.35842988738395326]
    - [0.002154425082037569, 0.0]
    - [0.0001474285317566921, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.729890677707988e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17467677945729557, 0.35842988738395326]
  - [0.17467677945729557, -0.35842988738395326]
  - [0.002154425082037569, 0.0]
  - [0.0001474285317566921, 0.0]
  arclength: 0.34120000000000006
  newton_iterations: 3
- parameter: 12.864406846032931
  piece: 2
  frequency_hz: 12.864406846
  initial_state: [-0.6117668521832286, -0.35787117111597205, 36.70199754412067, -205.67076801622505]
  metrics:
    stroke_amplitude_deg: 42.36062609016356
    mean_lift_N: 0.021771718384275003
    mean_lift_gf: 2.2200974220834846
    mean_drag_N: 0.016434350939726474
    lift_to_drag: 1.3247689832183516
    lift_coefficient: 1.3909163287175734
    aero_power_W: 0.07325324041929801
    damping_power_W: 0.00216236464360529
    input_power_W: 0.07541602248900868
    rotation_amplitude_deg: 67.81906802209011
    alpha_midstroke_deg: 24.975981167227978
    flip_phase_deg: -22.594673058235063
    flip_duration: 0.21675000000000003
    floquet_multipliers:
    - [0.1839581775668117, 0.26516442575835064]
    - [0.1839581775668117, -0.26516442575835064]
    - [0.04443124330304798, 0.0]
    - [1.4059781643024264e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.53497906151842e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1839581775668117, 0.26516442575835064]
  - [0.1839581775668117, -0.26516442575835064]
  - [0.04443124330304798, 0.0]
  - [1.4059781643024264e-05, 0.0]
  arclength: 0.3952800000000001
  newton_iterations: 3
- parameter: 12.880065697179308
  piece: 2
  frequency_hz: 12.8800656972
  initial_state: [-0.6109602806893423, -0.3222635445118257, 36.27258008911623, -205.02019099256643]
  metrics:
    stroke_amplitude_deg: 42.109559547574335
    mean_lift_N: 0.021450069983586662
    mean_lift_gf: 2.1872984131774524
    mean_drag_N: 0.01623273034107106
    lift_to_drag: 1.3214086313819313
    lift_coefficient: 1.3833871281686176
    aero_power_W: 0.07219044527450955
    damping_power_W: 0.0021790615558350906
    input_power_W: 0.07436995639013612
    rotation_amplitude_deg: 67.82104725803053
    alpha_midstroke_deg: 24.99835423425275
    flip_phase_deg: -23.044342084115414
    flip_duration: 0.21025
    floquet_multipliers:
    - [0.4560390893584043, 0.0]
    - [0.046592589930911484, 0.22533889984109318]
    - [0.046592589930911484, -0.22533889984109318]
    - [2.977877749216198e-06, 0.0]
    stable: true
    periodicity_residual: 3.168533916138415e-05
  verification: {status: verified, energy_balance_error: 6.044911323114805e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4549954802169355, 0.0]
  - [0.04675458915926026, 0.22504914871694007]
  - [0.04675458915926026, -0.22504914871694007]
  - [3.1357340194918667e-06, 0.0]
  arclength: 0.41285600000000006
  newton_iterations: 3
- parameter: 12.885697727850133
  piece: 2
  frequency_hz: 12.8856977279
  initial_state: [-0.6128024260585927, -0.2603164892006809, 35.96354488089423, -204.54780726788377]
  metrics:
    stroke_amplitude_deg: 42.00704732658372
    mean_lift_N: 0.021101054338625552
    mean_lift_gf: 2.151708722002473
    mean_drag_N: 0.01595594179468414
    lift_to_drag: 1.3224574650714478
    lift_coefficient: 1.3663329317191941
    aero_power_W: 0.07137630858005732
    damping_power_W: 0.002214305320316424
    input_power_W: 0.07359112236367787
    rotation_amplitude_deg: 67.84228499910037
    alpha_midstroke_deg: 25.12027690462743
    flip_phase_deg: -24.063786446120005
    flip_duration: 0.2015
    floquet_multipliers:
    - [1.2684409519633801, 0.0]
    - [-0.006704323694362326, 0.3386209882193761]
    - [-0.006704323694362326, -0.3386209882193761]
    - [5.824070148884907e-07, 0.0]
    stable: false
    periodicity_residual: 0.00030986414363875966
  verification: {status: verified, energy_balance_error: 6.909302206541088e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.260993521562647, 0.0]
  - [-0.006739344371079474, 0.33849331045625103]
  - [-0.006739344371079474, -0.33849331045625103]
  - [6.000265054877346e-07, 0.0]
  arclength: 0.42428040000000006
  newton_iterations: 5
- parameter: 12.873045930877957
  piece: 2
  frequency_hz: 12.8730459309
  initial_state: [-0.6177879169436856, -0.19159345662910823, 36.0039214082113, -204.23110122462953]
  metrics:
    stroke_amplitude_deg: 42.19343377716586
    mean_lift_N: 0.020906005293673043
    mean_lift_gf: 2.1318192546560795
    mean_drag_N: 0.015714608340617265
    lift_to_drag: 1.33035484184723
    lift_coefficient: 1.3444084968121546
    aero_power_W: 0.0714307165866141
    damping_power_W: 0.0022562041194015155
    input_power_W: 0.07368890346197696
    rotation_amplitude_deg: 67.88084167660739
    alpha_midstroke_deg: 26.123214907058284
    flip_phase_deg: -25.397278856495447
    flip_duration: 0.19325
    floquet_multipliers:
    - [4.577803248849612, 0.0]
    - [0.03913434823238428, 0.40909382046560117]
    - [0.03913434823238428, -0.40909382046560117]
    - [1.1779410918907108e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6907117193953918e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.577803248849612, 0.0]
  - [0.03913434823238428, 0.40909382046560117]
  - [0.03913434823238428, -0.40909382046560117]
  - [1.1779410918907108e-07, 0.0]
  arclength: 0.43913212000000007
  newton_iterations: 5
- parameter: 12.86451010602865
  piece: 2
  frequency_hz: 12.864510106
  initial_state: [-0.6203167274244836, -0.16429307567236956, 36.09330915414446, -204.0534579929548]
  metrics:
    stroke_amplitude_deg: 42.32517592019438
    mean_lift_N: 0.020866241950386926
    mean_lift_gf: 2.1277645220729737
    mean_drag_N: 0.015631061048291834
    lift_to_drag: 1.3349216592476423
    lift_coefficient: 1.335281282610111
    aero_power_W: 0.0716492830942545
    damping_power_W: 0.0022729077762182782
    input_power_W: 0.07392423154765275
    rotation_amplitude_deg: 67.89956789131406
    alpha_midstroke_deg: 26.605893530875345
    flip_phase_deg: -25.96634363338096
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [7.732683310666199, 0.0]
    - [0.0639633395334146, 0.414783979318401]
    - [0.0639633395334146, -0.414783979318401]
    - [5.718100717760345e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7604983335601665e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [7.732683310666199, 0.0]
  - [0.0639633395334146, 0.414783979318401]
  - [0.0639633395334146, -0.414783979318401]
  - [5.718100717760345e-08, 0.0]
  arclength: 0.4487857380000001
  newton_iterations: 9
- parameter: 12.859347082133867
  piece: 2
  frequency_hz: 12.8593470821
  initial_state: [-0.6218075468208699, -0.14848227184875895, 36.15272965013856, -203.90180515994408]
  metrics:
    stroke_amplitude_deg: 42.40652007572874
    mean_lift_N: 0.020847617818600353
    mean_lift_gf: 2.125865389159433
    mean_drag_N: 0.015584128987655394
    lift_to_drag: 1.3377467444676767
    lift_coefficient: 1.3300436706115253
    aero_power_W: 0.07180320385093829
    damping_power_W: 0.002282193471905913
    input_power_W: 0.07408746878772808
    rotation_amplitude_deg: 67.91018486951475
    alpha_midstroke_deg: 26.950862250953247
    flip_phase_deg: -26.302328063818223
    flip_duration: 0.189
    floquet_multipliers:
    - [6.366545400489261, 0.0]
    - [0.08518705166367183, 0.40925814069348954]
    - [0.08518705166367183, -0.40925814069348954]
    - [8.574558972728476e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.79597200143915e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [6.366545400489261, 0.0]
  - [0.08518705166367183, 0.40925814069348954]
  - [0.08518705166367183, -0.40925814069348954]
  - [8.574558972728476e-08, 0.0]
  arclength: 0.4545779088000001
  newton_iterations: 2
- parameter: 12.857356254649101
  piece: 2
  frequency_hz: 12.8573562546
  initial_state: [-0.6224233158359006, -0.14105467900514243, 36.17512700311404, -203.7934846195477]
  metrics:
    stroke_amplitude_deg: 42.438812732728415
    mean_lift_N: 0.020836648368973476
    mean_lift_gf: 2.124746816596236
    mean_drag_N: 0.01556169746840939
    lift_to_drag: 1.3389701484219416
    lift_coefficient: 1.3277326272395333
    aero_power_W: 0.07186753792899257
    damping_power_W: 0.0022861044778986137
    input_power_W: 0.07415572880310235
    rotation_amplitude_deg: 67.91336865224864
    alpha_midstroke_deg: 27.04020185484588
    flip_phase_deg: -26.45983777165376
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [3.3690476633939257, 0.0]
    - [0.10944551277959788, 0.3904213807128109]
    - [0.10944551277959788, -0.3904213807128109]
    - [2.170722754953295e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8135334179051616e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.3690476633939257, 0.0]
  - [0.10944551277959788, 0.3904213807128109]
  - [0.10944551277959788, -0.3904213807128109]
  - [2.170722754953295e-07, 0.0]
  arclength: 0.4568947771200001
  newton_iterations: 3
- parameter: 12.85679200628436
  piece: 2
  frequency_hz: 12.8567920063
  initial_state: [-0.6226362655343018, -0.1377334317859541, 36.18038966630426, -203.72534441925154]
  metrics:
    stroke_amplitude_deg: 42.4485268782545
    mean_lift_N: 0.020829672984220764
    mean_lift_gf: 2.124035525303826
    mean_drag_N: 0.015551225441848053
    lift_to_drag: 1.3394232539493967
    lift_coefficient: 1.326797181882081
    aero_power_W: 0.07188747903708163
    damping_power_W: 0.0022875866105158404
    input_power_W: 0.07417715891902414
    rotation_amplitude_deg: 67.91635329399719
    alpha_midstroke_deg: 27.173815033162015
    flip_phase_deg: -26.529297873798416
    flip_duration: 0.188
    floquet_multipliers:
    - [1.6149260051589986, 0.0]
    - [0.15591333819332626, 0.3785785646428137]
    - [0.15591333819332626, -0.3785785646428137]
    - [3.8461849810007336e-07, 0.0]
    stable: false
    periodicity_residual: 0.0011250281597545095
  verification: {status: verified, energy_balance_error: 2.821989217668227e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.8563156232051514, 0.0]
  - [0.14572945771637463, 0.3841080825199923]
  - [0.14572945771637463, -0.3841080825199923]
  - [3.0747945875748075e-07, 0.0]
  arclength: 0.4576477593240001
  newton_iterations: 3
- parameter: 12.856796042236283
  piece: 2
  frequency_hz: 12.8567960422
  initial_state: [-0.6227758146909762, -0.13338550109775069, 36.1762138869001, -203.59576281985872]
  metrics:
    stroke_amplitude_deg: 42.45038986402503
    mean_lift_N: 0.02081560975399505
    mean_lift_gf: 2.1226014749170257
    mean_drag_N: 0.015536433526400342
    lift_to_drag: 1.339793313479831
    lift_coefficient: 1.3257841825718033
    aero_power_W: 0.07189199772303505
    damping_power_W: 0.0022889570382154173
    input_power_W: 0.07418305742387184
    rotation_amplitude_deg: 67.91825342984546
    alpha_midstroke_deg: 27.251150398113786
    flip_phase_deg: -26.617693056709708
    flip_duration: 0.188
    floquet_multipliers:
    - [0.2884769010148329, 0.49755018608968904]
    - [0.2884769010148329, -0.49755018608968904]
    - [0.2687175532805049, 0.0]
    - [1.1831839211060483e-06, 0.0]
    stable: true
    periodicity_residual: 0.0005164226281940734
  verification: {status: verified, energy_balance_error: 2.8344243205801853e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29294258094040426, 0.4701545427943043]
  - [0.29294258094040426, -0.4701545427943043]
  - [0.3275024320070467, 0.0]
  - [1.0333195596324291e-06, 0.0]
  arclength: 0.4581371977566001
  newton_iterations: 7
- parameter: 12.85704686858287
  piece: 2
  frequency_hz: 12.8570468686
  initial_state: [-0.6227650583486108, -0.13224946918143213, 36.171374251887876, -203.54871667399493]
  metrics:
    stroke_amplitude_deg: 42.44720161529727
    mean_lift_N: 0.020810264943587196
    mean_lift_gf: 2.1220564559342074
    mean_drag_N: 0.015532199845310589
    lift_to_drag: 1.3398143953105353
    lift_coefficient: 1.3255911568683054
    aero_power_W: 0.07188581075565284
    damping_power_W: 0.0022891267754404664
    input_power_W: 0.0741770427816748
    rotation_amplitude_deg: 67.91735722244978
    alpha_midstroke_deg: 27.27675568038048
    flip_phase_deg: -26.63991354712494
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [0.26077615939713017, 0.5422461457923953]
    - [0.26077615939713017, -0.5422461457923953]
    - [0.18543132559999367, 0.0]
    - [1.5881085228838722e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8381430460856347e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.26077615939713017, 0.5422461457923953]
  - [0.26077615939713017, -0.5422461457923953]
  - [0.18543132559999367, 0.0]
  - [1.5881085228838722e-06, 0.0]
  arclength: 0.45843086081616014
  newton_iterations: 2
- parameter: 12.857486973192499
  piece: 2
  frequency_hz: 12.8574869732
  initial_state: [-0.6227195001070274, -0.131073107359137, 36.16366632843175, -203.49061604096542]
  metrics:
    stroke_amplitude_deg: 42.441219576941975
    mean_lift_N: 0.020803506426356477
    mean_lift_gf: 2.121367278974622
    mean_drag_N: 0.015527536093864475
    lift_to_drag: 1.3397815532740407
    lift_coefficient: 1.3254434895531344
    aero_power_W: 0.07187403486231475
    damping_power_W: 0.0022891680139226016
    input_power_W: 0.07416531090703163
    rotation_amplitude_deg: 67.91838753834372
    alpha_midstroke_deg: 27.30723428921043
    flip_phase_deg: -26.662301500533747
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [0.21487901848691587, 0.5748897810019253]
    - [0.21487901848691587, -0.5748897810019253]
    - [0.10900763915601361, 0.0]
    - [2.5771781617840573e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8423406691016132e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21487901848691587, 0.5748897810019253]
  - [0.21487901848691587, -0.5748897810019253]
  - [0.10900763915601361, 0.0]
  - [2.5771781617840573e-06, 0.0]
  arclength: 0.4589007217114561
  newton_iterations: 2
- parameter: 12.858214936823272
  piece: 2
  frequency_hz: 12.8582149368
  initial_state: [-0.6226211321423253, -0.12985590323927454, 36.151573412801945, -203.41646750497634]
  metrics:
    stroke_amplitude_deg: 42.43102032717844
    mean_lift_N: 0.020794671776269348
    mean_lift_gf: 2.120466395381639
    mean_drag_N: 0.015522300159814524
    lift_to_drag: 1.3396643256586673
    lift_coefficient: 1.3253675348734573
    aero_power_W: 0.0718536859573284
    damping_power_W: 0.002289008394097042
    input_power_W: 0.07414480539928628
    rotation_amplitude_deg: 67.91875893000929
    alpha_midstroke_deg: 27.34463121407102
    flip_phase_deg: -26.684449131394544
    flip_duration: 0.188
    floquet_multipliers:
    - [0.17194856896299138, 0.5851463307355453]
    - [0.17194856896299138, -0.5851463307355453]
    - [0.059372118691127095, 0.0]
    - [4.8465236334247e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8471959019528262e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17194856896299138, 0.5851463307355453]
  - [0.17194856896299138, -0.5851463307355453]
  - [0.059372118691127095, 0.0]
  - [4.8465236334247e-06, 0.0]
  arclength: 0.45965249914392975
  newton_iterations: 2
- parameter: 12.859394206021657
  piece: 2
  frequency_hz: 12.859394206
  initial_state: [-0.6224395016419333, -0.12860116414309994, 36.13262865564278, -203.3181342537612]
  metrics:
    stroke_amplitude_deg: 42.41421277137714
    mean_lift_N: 0.020782666274309435
    mean_lift_gf: 2.1192421748822925
    mean_drag_N: 0.015516257315780302
    lift_to_drag: 1.3394123242061153
    lift_coefficient: 1.3254092398103916
    aero_power_W: 0.07181983935555432
    damping_power_W: 0.0022885271481733523
    input_power_W: 0.07411048088051968
    rotation_amplitude_deg: 67.91703962717104
    alpha_midstroke_deg: 27.39238111599562
    flip_phase_deg: -26.705694781351692
    flip_duration: 0.188
    floquet_multipliers:
    - [0.13956817036915697, 0.5833947083744078]
    - [0.13956817036915697, -0.5833947083744078]
    - [0.02676339329559091, 0.0]
    - [1.105518563828562e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8530064396901433e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13956817036915697, 0.5833947083744078]
  - [0.13956817036915697, -0.5833947083744078]
  - [0.02676339329559091, 0.0]
  - [1.105518563828562e-05, 0.0]
  arclength: 0.4608553430358875
  newton_iterations: 2
- parameter: 12.861289664715919
  piece: 2
  frequency_hz: 12.8612896647
  initial_state: [-0.6221241015738647, -0.12733650130303026, 36.10288452493245, -203.18313223168244]
  metrics:
    stroke_amplitude_deg: 42.38688051378576
    mean_lift_N: 0.020765767170562437
    mean_lift_gf: 2.1175189458747314
    mean_drag_N: 0.01550908349448836
    lift_to_drag: 1.3389422513549691
    lift_coefficient: 1.325649160275103
    aero_power_W: 0.07176447508922182
    damping_power_W: 0.0022875224780455833
    input_power_W: 0.07405411566294598
    rotation_amplitude_deg: 67.91725845872244
    alpha_midstroke_deg: 27.455735408614487
    flip_phase_deg: -26.724499239248278
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.11649656957136315, 0.5765279133626088]
    - [0.11649656957136315, -0.5765279133626088]
    - [0.0077599363049395504, 0.0]
    - [3.967685902527216e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8601998141711183e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11649656957136315, 0.5765279133626088]
  - [0.11649656957136315, -0.5765279133626088]
  - [0.0077599363049395504, 0.0]
  - [3.967685902527216e-05, 0.0]
  arclength: 0.4627798932630199
  newton_iterations: 2
- parameter: 12.864326819663535
  piece: 2
  frequency_hz: 12.8643268197
  initial_state: [-0.6215942106537751, -0.12612075214375124, 36.05602440117423, -202.99201896070406]
  metrics:
    stroke_amplitude_deg: 42.34278732149342
    mean_lift_N: 0.020741279567041124
    mean_lift_gf: 2.115021905241966
    mean_drag_N: 0.015500316213463467
    lift_to_drag: 1.3381197700357488
    lift_coefficient: 1.3262185569662168
    aero_power_W: 0.07167475682112469
    damping_power_W: 0.002285667991526584
    input_power_W: 0.07396254710732109
    rotation_amplitude_deg: 67.91443606747481
    alpha_midstroke_deg: 27.542741812185174
    flip_phase_deg: -26.738040334349858
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [0.10056574371854188, 0.5683346965455836]
    - [0.10056574371854188, -0.5683346965455836]
    - [-9.760795393761694e-05, 0.0005587384008562124]
    - [-9.760795393761694e-05, -0.0005587384008562124]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8694180403690904e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10056574371854188, 0.5683346965455836]
  - [0.10056574371854188, -0.5683346965455836]
  - [-9.760795393761694e-05, 0.0005587384008562124]
  - [-9.760795393761694e-05, -0.0005587384008562124]
  arclength: 0.46585917362643176
  newton_iterations: 2
- parameter: 12.869187533992628
  piece: 2
  frequency_hz: 12.869187534
  initial_state: [-0.6207219969697921, -0.12504635876044043, 35.98193111960595, -202.7138066448392]
  metrics:
    stroke_amplitude_deg: 42.27202108974001
    mean_lift_N: 0.02070487168202102
    mean_lift_gf: 2.111309334178442
    mean_drag_N: 0.015489196282496119
    lift_to_drag: 1.3367298925263786
    lift_coefficient: 1.3273236420926795
    aero_power_W: 0.07153012225273786
    damping_power_W: 0.0022824458053985835
    input_power_W: 0.07381469517139702
    rotation_amplitude_deg: 67.9120358490925
    alpha_midstroke_deg: 27.66615593848628
    flip_phase_deg: -26.741810201371347
    flip_duration: 0.18950000000000003
    floquet_multipliers:
    - [0.0893937455467236, 0.5606303583868367]
    - [0.0893937455467236, -0.5606303583868367]
    - [-0.0003343577140178871, 0.000471848972589765]
    - [-0.0003343577140178871, -0.000471848972589765]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8816934834434177e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0893937455467236, 0.5606303583868367]
  - [0.0893937455467236, -0.5606303583868367]
  - [-0.0003343577140178871, 0.000471848972589765]
  - [-0.0003343577140178871, -0.000471848972589765]
  arclength: 0.47078602220789073
  newton_iterations: 2
- parameter: 12.876963852814507
  piece: 2
  frequency_hz: 12.8769638528
  initial_state: [-0.6193045398856394, -0.12424976677346836, 35.86445259440608, -202.29874043823838]
  metrics:
    stroke_amplitude_deg: 42.15887000504113
    mean_lift_N: 0.020649549497982166
    mean_lift_gf: 2.1056680413782654
    mean_drag_N: 0.015474407039283045
    lift_to_drag: 1.334432359544479
    lift_coefficient: 1.329285524902679
    aero_power_W: 0.07129779814766109
    damping_power_W: 0.002277042443857962
    input_power_W: 0.07357697338889775
    rotation_amplitude_deg: 67.90600389131484
    alpha_midstroke_deg: 27.84625731613849
    flip_phase_deg: -26.72867210683208
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [0.08220730235263927, 0.5538283712763874]
    - [0.08220730235263927, -0.5538283712763874]
    - [0.002757559608730532, 0.0]
    - [0.00012793256581320703, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8987294264317956e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08220730235263927, 0.5538283712763874]
  - [0.08220730235263927, -0.5538283712763874]
  - [0.002757559608730532, 0.0]
  - [0.00012793256581320703, 0.0]
  arclength: 0.4786689799382251
  newton_iterations: 2
- parameter: 12.88940430527337
  piece: 2
  frequency_hz: 12.8894043053
  initial_state: [-0.6170243484639796, -0.12393438147001895, 35.678031949555994, -201.66781103246734]
  metrics:
    stroke_amplitude_deg: 41.97858197000931
    mean_lift_N: 0.02056410267724655
    mean_lift_gf: 2.096954890533113
    mean_drag_N: 0.015453705914007744
    lift_to_drag: 1.330690695919519
    lift_coefficient: 1.3326040031463144
    aero_power_W: 0.07092587184745726
    damping_power_W: 0.002268191277343538
    input_power_W: 0.07319620287699774
    rotation_amplitude_deg: 67.896494767342
    alpha_midstroke_deg: 28.114941876472503
    flip_phase_deg: -26.687276249400536
    flip_duration: 0.1925
    floquet_multipliers:
    - [0.07646490655797225, 0.5478679954806823]
    - [0.07646490655797225, -0.5478679954806823]
    - [0.007911636585514187, 0.0]
    - [4.7012563327300825e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9233103806481863e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07646490655797225, 0.5478679954806823]
  - [0.07646490655797225, -0.5478679954806823]
  - [0.007911636585514187, 0.0]
  - [4.7012563327300825e-05, 0.0]
  arclength: 0.4912817123067601
  newton_iterations: 2
- parameter: 12.909308574994819
  piece: 2
  frequency_hz: 12.909308575
  initial_state: [-0.6133943302194619, -0.12441006528578714, 35.382418415436064, -200.69715387716084]
  metrics:
    stroke_amplitude_deg: 41.692821555615616
    mean_lift_N: 0.020430596487590366
    mean_lift_gf: 2.083341047920581
    mean_drag_N: 0.015423182505724251
    lift_to_drag: 1.324668010639674
    lift_coefficient: 1.3380276240538866
    aero_power_W: 0.0703324524782057
    damping_power_W: 0.0022539489791792247
    input_power_W: 0.07258855003559452
    rotation_amplitude_deg: 67.87951542653624
    alpha_midstroke_deg: 28.437905822983762
    flip_phase_deg: -26.599043064520725
    flip_duration: 0.196
    floquet_multipliers:
    - [0.07038952327293842, 0.5417779843596671]
    - [0.07038952327293842, -0.5417779843596671]
    - [0.01347648931797829, 0.0]
    - [2.97992110968358e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9599409390819902e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07038952327293842, 0.5417779843596671]
  - [0.07038952327293842, -0.5417779843596671]
  - [0.01347648931797829, 0.0]
  - [2.97992110968358e-05, 0.0]
  arclength: 0.5114620840964161
  newton_iterations: 2
- parameter: 12.941159599345834
  piece: 2
  frequency_hz: 12.9411595993
  initial_state: [-0.6076690397815058, -0.12619841772825152, 34.91489647017627, -199.19549403414004]
  metrics:
    stroke_amplitude_deg: 41.24266751944093
    mean_lift_N: 0.02022050732910076
    mean_lift_gf: 2.0619179158123067
    mean_drag_N: 0.01537602619048789
    lift_to_drag: 1.3150671752633865
    lift_coefficient: 1.3466810167861663
    aero_power_W: 0.0693893844570661
    damping_power_W: 0.002231403336527798
    input_power_W: 0.0716229479061407
    rotation_amplitude_deg: 67.85468361801948
    alpha_midstroke_deg: 28.97523163644801
    flip_phase_deg: -26.43196639346983
    flip_duration: 0.20225
    floquet_multipliers:
    - [0.06304311155322168, 0.5346205545153078]
    - [0.06304311155322168, -0.5346205545153078]
    - [0.019763170361746976, 0.0]
    - [2.2748700166690024e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.015950348236943e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06304311155322168, 0.5346205545153078]
  - [0.06304311155322168, -0.5346205545153078]
  - [0.019763170361746976, 0.0]
  - [2.2748700166690024e-05, 0.0]
  arclength: 0.5437506789598657
  newton_iterations: 2
- parameter: 12.992138064739361
  piece: 2
  frequency_hz: 12.9921380647
  initial_state: [-0.5987380813621965, -0.13019613461418733, 34.179664825270365, -196.8757506114649]
  metrics:
    stroke_amplitude_deg: 40.539755046561815
    mean_lift_N: 0.019888989846313456
    mean_lift_gf: 2.0281125406039227
    mean_drag_N: 0.015300066138537998
    lift_to_drag: 1.2999283575785872
    lift_coefficient: 1.360196968520381
    aero_power_W: 0.06789932962829735
    damping_power_W: 0.002196425373946849
    input_power_W: 0.07009793035550434
    rotation_amplitude_deg: 67.81538701975636
    alpha_midstroke_deg: 29.833084531784017
    flip_phase_deg: -26.12987433568372
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [0.05503279236771674, 0.5250664910112165]
    - [0.05503279236771674, -0.5250664910112165]
    - [0.027812946707158715, 0.0]
    - [2.0589763731930537e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.103305973661171e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05503279236771674, 0.5250664910112165]
  - [0.05503279236771674, -0.5250664910112165]
  - [0.027812946707158715, 0.0]
  - [2.0589763731930537e-05, 0.0]
  arclength: 0.5954124307413852
  newton_iterations: 2
- parameter: 13.073752014472918
  piece: 2
  frequency_hz: 13.0737520145
  initial_state: [-0.5850293569286035, -0.13766656671513744, 33.03404258038305, -193.32029710138568]
  metrics:
    stroke_amplitude_deg: 39.45715387583526
    mean_lift_N: 0.01936629848015222
    mean_lift_gf: 1.974812854558103
    mean_drag_N: 0.015172285381477272
    lift_to_drag: 1.27642593012356
    lift_coefficient: 1.380725021985118
    aero_power_W: 0.06556529802562108
    damping_power_W: 0.0021438951889639745
    input_power_W: 0.06771138853479283
    rotation_amplitude_deg: 67.75271035572315
    alpha_midstroke_deg: 30.929911131878253
    flip_phase_deg: -25.596602510655533
    flip_duration: 0.334
    floquet_multipliers:
    - [0.04379530103290402, 0.5128276100244821]
    - [0.04379530103290402, -0.5128276100244821]
    - [0.03818821765785343, 0.0]
    - [1.9553663675927915e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.242172779616174e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04379530103290402, 0.5128276100244821]
  - [0.04379530103290402, -0.5128276100244821]
  - [0.03818821765785343, 0.0]
  - [1.9553663675927915e-05, 0.0]
  arclength: 0.6780712335918162
  newton_iterations: 2
- parameter: 13.204460549194387
  piece: 2
  frequency_hz: 13.2044605492
  initial_state: [-0.5644756696801162, -0.14934093018131997, 31.276088434043313, -187.9623889194145]
  metrics:
    stroke_amplitude_deg: 37.824012920061854
    mean_lift_N: 0.018546658287047157
    mean_lift_gf: 1.8912328151863438
    mean_drag_N: 0.014947151745925254
    lift_to_drag: 1.2408155481597465
    lift_coefficient: 1.410592948062252
    aero_power_W: 0.06195989233269352
    damping_power_W: 0.002069842441952259
    input_power_W: 0.06403195682969838
    rotation_amplitude_deg: 67.65728924403324
    alpha_midstroke_deg: 32.56727647913637
    flip_phase_deg: -24.68778287767349
    flip_duration: 0.32475000000000004
    floquet_multipliers:
    - [0.02778100131387791, 0.496639406509346]
    - [0.02778100131387791, -0.496639406509346]
    - [0.048152601129601, 0.0]
    - [2.2010373607762357e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.470228246358291e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.02778100131387791, 0.496639406509346]
  - [0.02778100131387791, -0.496639406509346]
  - [0.048152601129601, 0.0]
  - [2.2010373607762357e-05, 0.0]
  arclength: 0.8103253181525059
  newton_iterations: 2
- parameter: 13.41389626522549
  piece: 2
  frequency_hz: 13.4138962652
  initial_state: [-0.5347207917530122, -0.15990431619217874, 28.636272133394456, -180.16071063215446]
  metrics:
    stroke_amplitude_deg: 35.433924249334375
    mean_lift_N: 0.01726760511249782
    mean_lift_gf: 1.7608056892514587
    mean_drag_N: 0.014525165299179214
    lift_to_drag: 1.1888061000912378
    lift_coefficient: 1.450094441466784
    aero_power_W: 0.05648887577679413
    damping_power_W: 0.001980281983201709
    input_power_W: 0.058471422581372515
    rotation_amplitude_deg: 67.52105510317169
    alpha_midstroke_deg: 34.86673182945734
    flip_phase_deg: -23.29214417240168
    flip_duration: 0.30925
    floquet_multipliers:
    - [0.0091551870555181, 0.47469897964529567]
    - [0.0091551870555181, -0.47469897964529567]
    - [0.04493982658571107, 0.0]
    - [3.818254705248401e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.873381690900531e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0091551870555181, 0.47469897964529567]
  - [0.0091551870555181, -0.47469897964529567]
  - [0.04493982658571107, 0.0]
  - [3.818254705248401e-05, 0.0]
  arclength: 1.0219318534496094
  newton_iterations: 2
- parameter: 13.749502897501126
  piece: 2
  frequency_hz: 13.7495028975
  initial_state: [-0.49441626607866285, -0.12187459220953908, 24.699377752833477, -169.73518594468746]
  metrics:
    stroke_amplitude_deg: 32.083831063451456
    mean_lift_N: 0.01518533848643143
    mean_lift_gf: 1.5484735854171843
    mean_drag_N: 0.013612418558155884
    lift_to_drag: 1.115550364658243
    lift_coefficient: 1.48043932419657
    aero_power_W: 0.04816921803744779
    damping_power_W: 0.0019304088263224636
    input_power_W: 0.05010199356478607
    rotation_amplitude_deg: 67.35576738895325
    alpha_midstroke_deg: 38.48024559487533
    flip_phase_deg: -22.190557187966196
    flip_duration: 0.277
    floquet_multipliers:
    - [0.008015885769822137, 0.4224757936933552]
    - [0.008015885769822137, -0.4224757936933552]
    - [-0.001084463965863966, 0.0018942262331167164]
    - [-0.001084463965863966, -0.0018942262331167164]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7237661566458925e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.008015885769822137, 0.4224757936933552]
  - [0.008015885769822137, -0.4224757936933552]
  - [-0.001084463965863966, 0.0018942262331167164]
  - [-0.001084463965863966, -0.0018942262331167164]
  arclength: 1.3605023099249751
  newton_iterations: 3
- parameter: 13.858166697485176
  piece: 2
  frequency_hz: 13.8581666975
  initial_state: [-0.48393108615395664, -0.06405232529270394, 23.338426025918853, -166.63700719673616]
  metrics:
    stroke_amplitude_deg: 31.10305413201166
    mean_lift_N: 0.01436552940946652
    mean_lift_gf: 1.4648763246844254
    mean_drag_N: 0.013140263496356136
    lift_to_drag: 1.0932451555062161
    lift_coefficient: 1.4669542582938444
    aero_power_W: 0.04529905992998846
    damping_power_W: 0.00195856875412869
    input_power_W: 0.04726005255370208
    rotation_amplitude_deg: 67.32981662615015
    alpha_midstroke_deg: 39.87492706480728
    flip_phase_deg: -22.902441040137578
    flip_duration: 0.26025
    floquet_multipliers:
    - [0.012062948699460403, 0.34301763730907986]
    - [0.012062948699460403, -0.34301763730907986]
    - [0.04276537600522423, 0.0]
    - [0.00023187692680518943, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.128791556420373e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.012062948699460403, 0.34301763730907986]
  - [0.012062948699460403, -0.34301763730907986]
  - [0.04276537600522423, 0.0]
  - [0.00023187692680518943, 0.0]
  arclength: 1.470537708279469
  newton_iterations: 3
- parameter: 13.892898828401178
  piece: 2
  frequency_hz: 13.8928988284
  initial_state: [-0.48145116413043104, -0.022381450157223842, 22.794417522066944, -165.3265538540421]
  metrics:
    stroke_amplitude_deg: 30.7998619841394
    mean_lift_N: 0.014008809106724713
    mean_lift_gf: 1.4285009770640038
    mean_drag_N: 0.012898003759089227
    lift_to_drag: 1.0861222688706926
    lift_coefficient: 1.4515449912665754
    aero_power_W: 0.04420726516650899
    damping_power_W: 0.0019835288281817914
    input_power_W: 0.046193247072490985
    rotation_amplitude_deg: 67.33136903472598
    alpha_midstroke_deg: 40.45983893684473
    flip_phase_deg: -23.660770273525294
    flip_duration: 0.25175000000000003
    floquet_multipliers:
    - [-0.05790751317359287, 0.28624467830617145]
    - [-0.05790751317359287, -0.28624467830617145]
    - [0.28387468762024, 0.0]
    - [5.840644015767274e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.310468424864178e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05790751317359287, 0.28624467830617145]
  - [-0.05790751317359287, -0.28624467830617145]
  - [0.28387468762024, 0.0]
  - [5.840644015767274e-05, 0.0]
  arclength: 1.5062992127446795
  newton_iterations: 3
- parameter: 13.913436531828735
  piece: 2
  frequency_hz: 13.9134365318
  initial_state: [-0.48161028706210196, 0.04716510201429248, 22.224835249804936, -163.51294684018782]
  metrics:
    stroke_amplitude_deg: 30.627672089044104
    mean_lift_N: 0.013605812729467055
    mean_lift_gf: 1.3874067830979033
    mean_drag_N: 0.012573575329569308
    lift_to_drag: 1.0820957741009618
    lift_coefficient: 1.4214783850216852
    aero_power_W: 0.04319587966627884
    damping_power_W: 0.0020254538002783466
    input_power_W: 0.04522382907581464
    rotation_amplitude_deg: 67.34910674376601
    alpha_midstroke_deg: 41.10183700521568
    flip_phase_deg: -25.110889565328716
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [0.8716925848847492, 0.0]
    - [-0.1564227123442557, 0.3268054829009688]
    - [-0.1564227123442557, -0.3268054829009688]
    - [1.5164715201376362e-05, 0.0]
    stable: true
    periodicity_residual: 0.00018018962528846866
  verification: {status: verified, energy_balance_error: 5.518350189392177e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.865391250495273, 0.0]
  - [-0.15639502281536521, 0.32690458247281695]
  - [-0.15639502281536521, -0.32690458247281695]
  - [1.5560018399417847e-05, 0.0]
  arclength: 1.5295441906470664
  newton_iterations: 5
- parameter: 13.906941917634953
  piece: 2
  frequency_hz: 13.9069419176
  initial_state: [-0.48485739138182177, 0.11443183402077742, 21.894039763458697, -161.69188481111757]
  metrics:
    stroke_amplitude_deg: 30.696254104178454
    mean_lift_N: 0.013350916931370256
    mean_lift_gf: 1.361414645303978
    mean_drag_N: 0.012313174436090863
    lift_to_drag: 1.0842790379252396
    lift_coefficient: 1.389919412701147
    aero_power_W: 0.04278999920279764
    damping_power_W: 0.002064237096906886
    input_power_W: 0.044856787091385214
    rotation_amplitude_deg: 67.37587420560511
    alpha_midstroke_deg: 41.46816327700779
    flip_phase_deg: -26.63083424376836
    flip_duration: 0.23125
    floquet_multipliers:
    - [1.9604655514624953, 0.0]
    - [-0.18760044897211964, 0.3983436123994692]
    - [-0.18760044897211964, -0.3983436123994692]
    - [5.374167839691601e-06, 0.0]
    stable: false
    periodicity_residual: 0.0009226206112714707
  verification: {status: verified, energy_balance_error: 5.686523369338167e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.9363600604247375, 0.0]
  - [-0.1878870621560335, 0.3981551631493574]
  - [-0.1878870621560335, -0.3981551631493574]
  - [5.527770114656269e-06, 0.0]
  arclength: 1.537098808465342
  newton_iterations: 4
- parameter: 13.898285782876632
  piece: 2
  frequency_hz: 13.8982857829
  initial_state: [-0.4870142401052928, 0.1445208252866561, 21.791219547804513, -160.7875859631025]
  metrics:
    stroke_amplitude_deg: 30.779543587717054
    mean_lift_N: 0.013266463710510667
    mean_lift_gf: 1.352802813449105
    mean_drag_N: 0.012207317953527934
    lift_to_drag: 1.086763182626585
    lift_coefficient: 1.375374341596986
    aero_power_W: 0.04273608124814118
    damping_power_W: 0.0020808866640626192
    input_power_W: 0.04481955719629412
    rotation_amplitude_deg: 67.38948023548032
    alpha_midstroke_deg: 41.57106581257749
    flip_phase_deg: -27.335290451486955
    flip_duration: 0.2275
    floquet_multipliers:
    - [2.8815967853764537, 0.0]
    - [-0.18602059122939857, 0.42959305028689976]
    - [-0.18602059122939857, -0.42959305028689976]
    - [3.463783987253329e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.777130012641584e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.8815967853764537, 0.0]
  - [-0.18602059122939857, 0.42959305028689976]
  - [-0.18602059122939857, -0.42959305028689976]
  - [3.463783987253329e-06, 0.0]
  arclength: 1.5469198116291005
  newton_iterations: 5
- parameter: 13.886466559561017
  piece: 2
  frequency_hz: 13.8864665596
  initial_state: [-0.4895976989987976, 0.17528799226552766, 21.709083562764118, -159.7888480435464]
  metrics:
    stroke_amplitude_deg: 30.8925822939594
    mean_lift_N: 0.013195434560394726
    mean_lift_gf: 1.3455598558523783
    mean_drag_N: 0.012103898469352024
    lift_to_drag: 1.090180539254072
    lift_coefficient: 1.360330196454264
    aero_power_W: 0.04274884095089579
    damping_power_W: 0.0020974977329254276
    input_power_W: 0.04484898295526226
    rotation_amplitude_deg: 67.40525263174895
    alpha_midstroke_deg: 41.63974010968735
    flip_phase_deg: -28.069305282366244
    flip_duration: 0.22412500000000002
    floquet_multipliers:
    - [4.566145085964559, 0.0]
    - [-0.17620665415625764, 0.45691377701595054]
    - [-0.17620665415625764, -0.45691377701595054]
    - [2.0140371555417092e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.895945162640211e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.566145085964559, 0.0]
  - [-0.17620665415625764, 0.45691377701595054]
  - [-0.17620665415625764, -0.45691377701595054]
  - [2.0140371555417092e-06, 0.0]
  arclength: 1.5596871157419865
  newton_iterations: 3
- parameter: 13.870779168517913
  piece: 2
  frequency_hz: 13.8707791685
  initial_state: [-0.4927248899811633, 0.20787914672692154, 21.648649690785735, -158.6475077200269]
  metrics:
    stroke_amplitude_deg: 31.04150147576216
    mean_lift_N: 0.013135721599319446
    mean_lift_gf: 1.33947082839904
    mean_drag_N: 0.01200043151101623
    lift_to_drag: 1.094604105465794
    lift_coefficient: 1.3442478534173203
    aero_power_W: 0.04284229525608012
    damping_power_W: 0.0021149065521267945
    input_power_W: 0.04495583489163112
    rotation_amplitude_deg: 67.42237517957402
    alpha_midstroke_deg: 41.68632927811076
    flip_phase_deg: -28.865405499788466
    flip_duration: 0.2205
    floquet_multipliers:
    - [7.970678189552888, 0.0]
    - [-0.15823054517798818, 0.47638032456778506]
    - [-0.15823054517798818, -0.47638032456778506]
    - [1.1991625169450466e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.040576554932869e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [7.970678189552888, 0.0]
  - [-0.15823054517798818, 0.47638032456778506]
  - [-0.15823054517798818, -0.47638032456778506]
  - [1.1991625169450466e-06, 0.0]
  arclength: 1.5762846110887383
  newton_iterations: 6
- parameter: 13.854904708514656
  piece: 2
  frequency_hz: 13.8549047085
  initial_state: [-0.49583133937274093, 0.23769792261130795, 21.604090708410602, -157.49279167607392]
  metrics:
    stroke_amplitude_deg: 31.195664069743195
    mean_lift_N: 0.013090905791222506
    mean_lift_gf: 1.3349008877876243
    mean_drag_N: 0.011906785065230649
    lift_to_drag: 1.0994492400345448
    lift_coefficient: 1.329495012265626
    aero_power_W: 0.04296680727543596
    damping_power_W: 0.0021300263329953003
    input_power_W: 0.04509547397279858
    rotation_amplitude_deg: 67.43884199090526
    alpha_midstroke_deg: 24.467249397225636
    flip_phase_deg: -29.60176036411396
    flip_duration: 0.2175
    floquet_multipliers:
    - [11.277577682889426, 0.0]
    - [-0.13789670571797302, 0.4964964227555782]
    - [-0.13789670571797302, -0.4964964227555782]
    - [8.570910721172415e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0150157275209486e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [11.277577682889426, 0.0]
  - [-0.13789670571797302, 0.4964964227555782]
  - [-0.13789670571797302, -0.4964964227555782]
  - [8.570910721172415e-07, 0.0]
  arclength: 1.59288210643549
  newton_iterations: 5
- parameter: 13.844621302719816
  piece: 2
  frequency_hz: 13.8446213027
  initial_state: [-0.49788958598924254, 0.25805164971079286, 21.5732972919775, -156.6049158387647]
  metrics:
    stroke_amplitude_deg: 31.298399490077134
    mean_lift_N: 0.013060993597679623
    mean_lift_gf: 1.3318506929154832
    mean_drag_N: 0.01184299441859233
    lift_to_drag: 1.1028455419328034
    lift_coefficient: 1.3197217279556108
    aero_power_W: 0.04306405491546573
    damping_power_W: 0.0021394131252528603
    input_power_W: 0.04520212011152731
    rotation_amplitude_deg: 67.44951775990846
    alpha_midstroke_deg: 24.461428075080025
    flip_phase_deg: -30.11374288893063
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [4.39771160855208, 0.0]
    - [-0.09122422223880608, 0.5023450180543527]
    - [-0.09122422223880608, -0.5023450180543527]
    - [2.2830893286893176e-06, 0.0]
    stable: false
    periodicity_residual: 0.0009394144608735393
  verification: {status: verified, energy_balance_error: -2.9820043572212874e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.09185322071566, 0.0]
  - [-0.08874063565785387, 0.5050070778527721]
  - [-0.08874063565785387, -0.5050070778527721]
  - [2.4317196932607795e-06, 0.0]
  arclength: 1.6036704784108788
  newton_iterations: 4
- parameter: 13.84315707145213
  piece: 2
  frequency_hz: 13.8431570715
  initial_state: [-0.49832238303707255, 0.2648503748355649, 21.552763544909315, -156.2377706437961]
  metrics:
    stroke_amplitude_deg: 31.316459614232528
    mean_lift_N: 0.013045269662435884
    mean_lift_gf: 1.3302472977454975
    mean_drag_N: 0.011820447506950126
    lift_to_drag: 1.1036189327659205
    lift_coefficient: 1.3168915838513535
    aero_power_W: 0.043080713269696605
    damping_power_W: 0.0021415516807280445
    input_power_W: 0.04522092142047328
    rotation_amplitude_deg: 67.45182267688357
    alpha_midstroke_deg: 24.439606069915474
    flip_phase_deg: -30.289866205247826
    flip_duration: 0.21525
    floquet_multipliers:
    - [0.9238351500820057, 0.0]
    - [-0.0057038799921200235, 0.5549243830905054]
    - [-0.0057038799921200235, -0.5549243830905054]
    - [9.346943110033444e-06, 0.0]
    stable: true
    periodicity_residual: 0.0003414179826790885
  verification: {status: verified, energy_balance_error: -2.9710362132575132e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8517264926816153, 0.0]
  - [-0.0040737709810537495, 0.5632506983441192]
  - [-0.0040737709810537495, -0.5632506983441192]
  - [9.857528523803052e-06, 0.0]
  arclength: 1.6054235888568795
  newton_iterations: 8
- parameter: 13.844673825310759
  piece: 2
  frequency_hz: 13.8446738253
  initial_state: [-0.4982612302265978, 0.26868987746849443, 21.528270152108988, -155.96090533328385]
  metrics:
    stroke_amplitude_deg: 31.307011191700884
    mean_lift_N: 0.01302916263431292
    mean_lift_gf: 1.3286048379735098
    mean_drag_N: 0.011806205951307703
    lift_to_drag: 1.1035859181221346
    lift_coefficient: 1.3157712795910603
    aero_power_W: 0.04306803986850749
    damping_power_W: 0.002141683609664517
    input_power_W: 0.04520838277389068
    rotation_amplitude_deg: 67.45284402085879
    alpha_midstroke_deg: 24.48439542945333
    flip_phase_deg: -30.393560066090156
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.058952306008188404, 0.6891174012519761]
    - [-0.058952306008188404, -0.6891174012519761]
    - [0.15424881492656206, 0.0]
    - [3.6762483516477593e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9656099136169887e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.058952306008188404, 0.6891174012519761]
  - [-0.058952306008188404, -0.6891174012519761]
  - [0.15424881492656206, 0.0]
  - [3.6762483516477593e-05, 0.0]
  arclength: 1.60647545512448
  newton_iterations: 3
- parameter: 13.84602131403183
  piece: 2
  frequency_hz: 13.846021314
  initial_state: [-0.4981267464558105, 0.26984403824058395, 21.51598513399731, -155.85202557106768]
  metrics:
    stroke_amplitude_deg: 31.296692088765184
    mean_lift_N: 0.013021554367661557
    mean_lift_gf: 1.3278290106878043
    mean_drag_N: 0.011801346296942752
    lift_to_drag: 1.1033956669024203
    lift_coefficient: 1.3156141439272797
    aero_power_W: 0.043055688849189186
    damping_power_W: 0.002141319846062908
    input_power_W: 0.045195668961718505
    rotation_amplitude_deg: 67.45168394852931
    alpha_midstroke_deg: 24.559416454910544
    flip_phase_deg: -30.42626186622651
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.09377939174948081, 0.6958769579285984]
    - [-0.09377939174948081, -0.6958769579285984]
    - [0.08871398866827293, 0.0]
    - [6.253661301291957e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.964296279637008e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09377939174948081, 0.6958769579285984]
  - [-0.09377939174948081, -0.6958769579285984]
  - [0.08871398866827293, 0.0]
  - [6.253661301291957e-05, 0.0]
  arclength: 1.6078428812723604
  newton_iterations: 4
- parameter: 13.847781789137391
  piece: 2
  frequency_hz: 13.8477817891
  initial_state: [-0.49793156787305626, 0.2708041883981556, 21.502238657822044, -155.74319809634588]
  metrics:
    stroke_amplitude_deg: 31.282739541452138
    mean_lift_N: 0.013013232208624517
    mean_lift_gf: 1.3269803866380994
    mean_drag_N: 0.011796880494639811
    lift_to_drag: 1.1031079118363014
    lift_coefficient: 1.315611830757878
    aero_power_W: 0.04303926406604414
    damping_power_W: 0.0021407292809436347
    input_power_W: 0.04517865450574099
    rotation_amplitude_deg: 67.45202091318676
    alpha_midstroke_deg: 24.47352454007431
    flip_phase_deg: -30.454577454572643
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.11759769870425028, 0.6938416005108903]
    - [-0.11759769870425028, -0.6938416005108903]
    - [0.05241610968850052, 0.0]
    - [0.00010534689515292272, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9634376265417086e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11759769870425028, 0.6938416005108903]
  - [-0.11759769870425028, -0.6938416005108903]
  - [0.05241610968850052, 0.0]
  - [0.00010534689515292272, 0.0]
  arclength: 1.6096205352646051
  newton_iterations: 2
- parameter: 13.850604935743952
  piece: 2
  frequency_hz: 13.8506049357
  initial_state: [-0.4975991754514091, 0.2717826574658722, 21.482564076322316, -155.60307659374334]
  metrics:
    stroke_amplitude_deg: 31.25991210693013
    mean_lift_N: 0.013001551944204968
    mean_lift_gf: 1.325789331138051
    mean_drag_N: 0.01179164946429936
    lift_to_drag: 1.10260672042268
    lift_coefficient: 1.3158148320104432
    aero_power_W: 0.04301262589763709
    damping_power_W: 0.0021396654693054866
    input_power_W: 0.04515095356986199
    rotation_amplitude_deg: 67.45007518861433
    alpha_midstroke_deg: 24.563212511153434
    flip_phase_deg: -30.485171036871918
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [-0.13783699056249304, 0.68805653412725]
    - [-0.13783699056249304, -0.68805653412725]
    - [0.027036373130823677, 0.0]
    - [0.00020886301736013795, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.96294313809685e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13783699056249304, 0.68805653412725]
  - [-0.13783699056249304, -0.68805653412725]
  - [0.027036373130823677, 0.0]
  - [0.00020886301736013795, 0.0]
  arclength: 1.6124647816521966
  newton_iterations: 2
- parameter: 13.855126892230345
  piece: 2
  frequency_hz: 13.8551268922
  initial_state: [-0.49704473358463147, 0.2726975797061672, 21.45380854490048, -155.41875062094797]
  metrics:
    stroke_amplitude_deg: 31.222841487704127
    mean_lift_N: 0.01298476642186545
    mean_lift_gf: 1.32407768421076
    mean_drag_N: 0.011785498841208079
    lift_to_drag: 1.1017578972952866
    lift_coefficient: 1.316378708050146
    aero_power_W: 0.04296959152143647
    damping_power_W: 0.0021378274985064867
    input_power_W: 0.04510608244438105
    rotation_amplitude_deg: 67.44921360660926
    alpha_midstroke_deg: 24.518148670424267
    flip_phase_deg: -30.516948028123576
    flip_duration: 0.2165
    floquet_multipliers:
    - [-0.15301563504385765, 0.6803589116844203]
    - [-0.15301563504385765, -0.6803589116844203]
    - [0.0105811707176966, 0.0]
    - [0.0005430632773524243, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9631825454029146e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.15301563504385765, 0.6803589116844203]
  - [-0.15301563504385765, -0.6803589116844203]
  - [0.0105811707176966, 0.0]
  - [0.0005430632773524243, 0.0]
  arclength: 1.617015575872343
  newton_iterations: 2
- parameter: 13.86236562060761
  piece: 2
  frequency_hz: 13.8623656206
  initial_state: [-0.4961340061003978, 0.2734237184538266, 21.410940060972916, -155.16928692754405]
  metrics:
    stroke_amplitude_deg: 31.16301635151332
    mean_lift_N: 0.012960074434391535
    mean_lift_gf: 1.3215598022149802
    mean_drag_N: 0.011778148111632785
    lift_to_drag: 1.1003490796308981
    lift_coefficient: 1.31754784043789
    aero_power_W: 0.042900315959397084
    damping_power_W: 0.0021347374932795347
    input_power_W: 0.04503371831866374
    rotation_amplitude_deg: 67.4463093695241
    alpha_midstroke_deg: 24.506754249074955
    flip_phase_deg: -30.548272462444352
    flip_duration: 0.21725000000000003
    floquet_multipliers:
    - [-0.1640531458570444, 0.6724623509336244]
    - [-0.1640531458570444, -0.6724623509336244]
    - [0.00103865076256142, 0.0021713604963344004]
    - [0.00103865076256142, -0.0021713604963344004]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9647430030749433e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1640531458570444, 0.6724623509336244]
  - [-0.1640531458570444, -0.6724623509336244]
  - [0.00103865076256142, 0.0021713604963344004]
  - [0.00103865076256142, -0.0021713604963344004]
  arclength: 1.624296846624577
  newton_iterations: 2
- parameter: 13.87395016646669
  piece: 2
  frequency_hz: 13.8739501665
  initial_state: [-0.4946551578161472, 0.2737696812534358, 21.345951331288532, -154.8206677223735]
  metrics:
    stroke_amplitude_deg: 31.066970020711498
    mean_lift_N: 0.01292296753710224
    mean_lift_gf: 1.31777595173706
    mean_drag_N: 0.011769065666282465
    lift_to_drag: 1.0980453252228528
    lift_coefficient: 1.3197047121356695
    aero_power_W: 0.042789169366820444
    damping_power_W: 0.002129637954548466
    input_power_W: 0.044917473919447046
    rotation_amplitude_deg: 67.44072360460767
    alpha_midstroke_deg: 24.545313943080647
    flip_phase_deg: -30.576689793561375
    flip_duration: 0.21850000000000003
    floquet_multipliers:
    - [-0.17270392434697812, 0.6647995626340554]
    - [-0.17270392434697812, -0.6647995626340554]
    - [-0.0012468873433012049, 0.0020962667957538155]
    - [-0.0012468873433012049, -0.0020962667957538155]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.968559461414962e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.17270392434697812, 0.6647995626340554]
  - [-0.17270392434697812, -0.6647995626340554]
  - [-0.0012468873433012049, 0.0020962667957538155]
  - [-0.0012468873433012049, -0.0020962667957538155]
  arclength: 1.6359468798281518
  newton_iterations: 2
- parameter: 13.892487714008281
  piece: 2
  frequency_hz: 13.892487714
  initial_state: [-0.49227805326689617, 0.27345355277434935, 21.245572772870215, -154.31727652402495]
  metrics:
    stroke_amplitude_deg: 30.913712667813645
    mean_lift_N: 0.012866052301114811
    mean_lift_gf: 1.3119722128468754
    mean_drag_N: 0.011757219295631147
    lift_to_drag: 1.094310821088086
    lift_coefficient: 1.3234133427012296
    aero_power_W: 0.04261063322273241
    damping_power_W: 0.00212133460573619
    input_power_W: 0.04473063660680547
    rotation_amplitude_deg: 67.43304490612499
    alpha_midstroke_deg: 24.50349594717816
    flip_phase_deg: -30.598167170125855
    flip_duration: 0.2205
    floquet_multipliers:
    - [-0.1804590377487919, 0.6564193920408313]
    - [-0.1804590377487919, -0.6564193920408313]
    - [-0.0023053393507530737, 0.0010738455135146706]
    - [-0.0023053393507530737, -0.0010738455135146706]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.976084768994703e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1804590377487919, 0.6564193920408313]
  - [-0.1804590377487919, -0.6564193920408313]
  - [-0.0023053393507530737, 0.0010738455135146706]
  - [-0.0023053393507530737, -0.0010738455135146706]
  arclength: 1.6545869329538712
  newton_iterations: 2
- parameter: 13.922150651628796
  piece: 2
  frequency_hz: 13.9221506516
  initial_state: [-0.48848815418160774, 0.2719849637810709, 21.089413516607785, -153.57255589421482]
  metrics:
    stroke_amplitude_deg: 30.670475559305817
    mean_lift_N: 0.01277772429430555
    mean_lift_gf: 1.3029652627865325
    mean_drag_N: 0.01174079327815028
    lift_to_drag: 1.088318650332172
    lift_coefficient: 1.3295736711855626
    aero_power_W: 0.042324943186721906
    damping_power_W: 0.0021079465272683885
    input_power_W: 0.04443156131154894
    rotation_amplitude_deg: 67.41899295915671
    alpha_midstroke_deg: 24.579594848543156
    flip_phase_deg: -30.60497924631771
    flip_duration: 0.22450000000000003
    floquet_multipliers:
    - [-0.18823231370149227, 0.6468511956409327]
    - [-0.18823231370149227, -0.6468511956409327]
    - [-0.0026589500159259786, 6.389547007559948e-05]
    - [-0.0026589500159259786, -6.389547007559948e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9897721397605977e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.18823231370149227, 0.6468511956409327]
  - [-0.18823231370149227, -0.6468511956409327]
  - [-0.0026589500159259786, 6.389547007559948e-05]
  - [-0.0026589500159259786, -6.389547007559948e-05]
  arclength: 1.6844110179550222
  newton_iterations: 2
- parameter: 13.969617326482679
  piece: 2
  frequency_hz: 13.9696173265
  initial_state: [-0.4825147155878417, 0.2684908277127476, 20.845560058999254, -152.4563070574046]
  metrics:
    stroke_amplitude_deg: 30.28752413231844
    mean_lift_N: 0.012639523778085398
    mean_lift_gf: 1.2888727320833717
    mean_drag_N: 0.011716509342533321
    lift_to_drag: 1.0787789612560923
    lift_coefficient: 1.339512334360916
    aero_power_W: 0.041868274527165024
    damping_power_W: 0.0020865547168489687
    input_power_W: 0.04395350460671104
    rotation_amplitude_deg: 67.39753503430245
    alpha_midstroke_deg: 24.525425552687583
    flip_phase_deg: -30.5799683868367
    flip_duration: 0.23125
    floquet_multipliers:
    - [-0.1977838437542904, 0.6339807150973883]
    - [-0.1977838437542904, -0.6339807150973883]
    - [-0.0025300635092643108, 0.0013286114071419423]
    - [-0.0025300635092643108, -0.0013286114071419423]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.01372396764552e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1977838437542904, 0.6339807150973883]
  - [-0.1977838437542904, -0.6339807150973883]
  - [-0.0025300635092643108, 0.0013286114071419423]
  - [-0.0025300635092643108, -0.0013286114071419423]
  arclength: 1.732129553956864
  newton_iterations: 2
- parameter: 14.045577969520055
  piece: 2
  frequency_hz: 14.0455779695
  initial_state: [-0.4732064724585751, 0.26132470585871753, 20.465684977889516, -150.7805819081454]
  metrics:
    stroke_amplitude_deg: 29.6907313608664
    mean_lift_N: 0.012423048331716759
    mean_lift_gf: 1.2667983798459983
    mean_drag_N: 0.011678496956437192
    lift_to_drag: 1.0637540411284836
    lift_coefficient: 1.3552509645318476
    aero_power_W: 0.041141632146974576
    damping_power_W: 0.0020527426602264605
    input_power_W: 0.0431930551351452
    rotation_amplitude_deg: 67.36325163316046
    alpha_midstroke_deg: 24.582688454709352
    flip_phase_deg: -30.48402454643855
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.21006735746069743, 0.6161095001617374]
    - [-0.21006735746069743, -0.6161095001617374]
    - [-0.0015948661921179382, 0.002701265139214004]
    - [-0.0015948661921179382, -0.002701265139214004]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.055287595900728e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.21006735746069743, 0.6161095001617374]
  - [-0.21006735746069743, -0.6161095001617374]
  - [-0.0015948661921179382, 0.002701265139214004]
  - [-0.0015948661921179382, -0.002701265139214004]
  arclength: 1.8084792115598107
  newton_iterations: 2
- parameter: 14.16714942870886
  piece: 2
  frequency_hz: 14.1671494287
  initial_state: [-0.45893513773994027, 0.2474671252003156, 19.878690544537562, -148.28874124916803]
  metrics:
    stroke_amplitude_deg: 28.774834154154448
    mean_lift_N: 0.012085778428413931
    mean_lift_gf: 1.232406420991259
    mean_drag_N: 0.011615719298051337
    lift_to_drag: 1.0404675008323807
    lift_coefficient: 1.379737891249082
    aero_power_W: 0.039994394169277095
    damping_power_W: 0.002000244398850323
    input_power_W: 0.04199332523580196
    rotation_amplitude_deg: 67.3086496930452
    alpha_midstroke_deg: 24.56058790882558
    flip_phase_deg: -30.230483622628288
    flip_duration: 0.47150000000000003
    floquet_multipliers:
    - [-0.22685013580010363, 0.5903568882628695]
    - [-0.22685013580010363, -0.5903568882628695]
    - [0.001033814742483625, 0.0033967259075235253]
    - [0.001033814742483625, -0.0033967259075235253]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.127478755454374e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.22685013580010363, 0.5903568882628695]
  - [-0.22685013580010363, -0.5903568882628695]
  - [0.001033814742483625, 0.0033967259075235253]
  - [0.001033814742483625, -0.0033967259075235253]
  arclength: 1.9306386637245254
  newton_iterations: 2
- parameter: 14.361748347171957
  piece: 2
  frequency_hz: 14.3617483472
  initial_state: [-0.43757874834886845, 0.22192049910770736, 18.986193156112627, -144.65091525854527]
  metrics:
    stroke_amplitude_deg: 27.401460588882745
    mean_lift_N: 0.011568218573852002
    mean_lift_gf: 1.1796300035029295
    mean_drag_N: 0.011506640489799914
    lift_to_drag: 1.0053515258521089
    lift_coefficient: 1.4171538671195438
    aero_power_W: 0.03821195328302439
    damping_power_W: 0.00192143430934859
    input_power_W: 0.0401320821344438
    rotation_amplitude_deg: 67.22411070983014
    alpha_midstroke_deg: 24.61055621099396
    flip_phase_deg: -29.643627847218934
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.24844779180144066, 0.5563992298989521]
    - [-0.24844779180144066, -0.5563992298989521]
    - [0.01325908148657593, 0.0]
    - [0.0013913709242708845, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.252903561799828e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.24844779180144066, 0.5563992298989521]
  - [-0.24844779180144066, -0.5563992298989521]
  - [0.01325908148657593, 0.0]
  - [0.0013913709242708845, 0.0]
  arclength: 2.126093787188069
  newton_iterations: 2
- parameter: 14.673310013442526
  piece: 2
  frequency_hz: 14.6733100134
  initial_state: [-0.40677134074807464, 0.17845799799459378, 17.66477135461758, -139.45556828184365]
  metrics:
    stroke_amplitude_deg: 25.414313120330213
    mean_lift_N: 0.010798037043808294
    mean_lift_gf: 1.1010933441907576
    mean_drag_N: 0.011309396865327634
    lift_to_drag: 0.954784518784811
    lift_coefficient: 1.4731414341466904
    aero_power_W: 0.0355277145681291
    damping_power_W: 0.001810793456868802
    input_power_W: 0.03733721323688998
    rotation_amplitude_deg: 67.09728100843425
    alpha_midstroke_deg: 24.559835694981956
    flip_phase_deg: -28.420085384494232
    flip_duration: 0.46825
    floquet_multipliers:
    - [-0.27806790346688565, 0.5115546298697318]
    - [-0.27806790346688565, -0.5115546298697318]
    - [0.03599191053840549, 0.0]
    - [0.0008284688778385557, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4678220351029065e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.27806790346688565, 0.5115546298697318]
  - [-0.27806790346688565, -0.5115546298697318]
  - [0.03599191053840549, 0.0]
  - [0.0008284688778385557, 0.0]
  arclength: 2.4388219847297385
  newton_iterations: 2
- parameter: 15.0
  piece: 2
  frequency_hz: 15.0
  initial_state: [-0.3783497585249409, 0.1354159234996934, 16.40617179317847, -134.60338220227285]
  metrics:
    stroke_amplitude_deg: 23.574753824330486
    mean_lift_N: 0.010068180440113194
    mean_lift_gf: 1.0266686829970677
    mean_drag_N: 0.011079372381474628
    lift_to_drag: 0.9087320195995752
    lift_coefficient: 1.5275193153966102
    aero_power_W: 0.03295549111145635
    damping_power_W: 0.0017164207903423827
    input_power_W: 0.03467062828535876
    rotation_amplitude_deg: 66.97523621310485
    alpha_midstroke_deg: 24.563517905366556
    flip_phase_deg: -26.96703845397527
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.30735873819967174, 0.47208203224836814]
    - [-0.30735873819967174, -0.47208203224836814]
    - [0.05390934056547841, 0.0]
    - [0.0008321158424174416, 0.0]
    stable: true
    periodicity_residual: 8.902367248041772e-05
  verification: {status: verified, energy_balance_error: -3.702316639335007e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.30764924299187213, 0.4719665799113964]
  - [-0.30764924299187213, -0.4719665799113964]
  - [0.05385429981714917, 0.0]
  - [0.0008175429602520214, 0.0]
  arclength: 2.7666183866911003
  newton_iterations: 2
- parameter: 12.478737434771455
  piece: 3
  frequency_hz: 12.4787374348
  initial_state: [-0.667265955408788, -0.4863077384895683, 45.67352991844084, -228.1579855035891]
  metrics:
    stroke_amplitude_deg: 48.873862081303386
    mean_lift_N: 0.02614984010351187
    mean_lift_gf: 2.666541592033148
    mean_drag_N: 0.018084173842606247
    lift_to_drag: 1.4460068970307587
    lift_coefficient: 1.3337885881720677
    aero_power_W: 0.09337557530817239
    damping_power_W: 0.0023371071103635223
    input_power_W: 0.09571294271538287
    rotation_amplitude_deg: 68.14383287853077
    alpha_midstroke_deg: 24.783400320912772
    flip_phase_deg: -24.695879375865708
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.1802413198615729, 0.4247222886448082]
    - [0.1802413198615729, -0.4247222886448082]
    - [1.728939039714965e-06, 0.0]
    - [0.044279850455138416, 0.0]
    stable: true
    periodicity_residual: 6.365676489728946e-05
  verification: {status: verified, energy_balance_error: 2.719557455591581e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1809806775886617, 0.4245036054083333]
  - [0.1809806775886617, -0.4245036054083333]
  - [0.044201767175280966, 0.0]
  - [1.7743151787903225e-06, 0.0]
  arclength: 0.0
  newton_iterations: 2
- parameter: 12.435976238619386
  piece: 3
  frequency_hz: 12.4359762386
  initial_state: [-0.6746664004697628, -0.4929462222734546, 46.73100883007923, -231.2163397246009]
  metrics:
    stroke_amplitude_deg: 49.687797314355755
    mean_lift_N: 0.02660519608054465
    mean_lift_gf: 2.7129749792788207
    mean_drag_N: 0.01820603595043151
    lift_to_drag: 1.461339313674928
    lift_coefficient: 1.3219644571761546
    aero_power_W: 0.09569224195415725
    damping_power_W: 0.002374911996173855
    input_power_W: 0.0980674027732906
    rotation_amplitude_deg: 68.18984431156157
    alpha_midstroke_deg: 24.79313984142881
    flip_phase_deg: -25.035219012428307
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.18877432478895279, 0.43316667752720406]
    - [0.18877432478895279, -0.43316667752720406]
    - [0.024245720886318736, 0.0]
    - [2.50975969354807e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.537264702173342e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18877432478895279, 0.43316667752720406]
  - [0.18877432478895279, -0.43316667752720406]
  - [0.024245720886318736, 0.0]
  - [2.50975969354807e-06, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.418825136376308
  piece: 3
  frequency_hz: 12.4188251364
  initial_state: [-0.6776421284975879, -0.49852500955938595, 47.15342478457564, -232.43515316975626]
  metrics:
    stroke_amplitude_deg: 50.021242029299
    mean_lift_N: 0.02679868243560416
    mean_lift_gf: 2.73270509660324
    mean_drag_N: 0.018263508642573773
    lift_to_drag: 1.4673348347279875
    lift_coefficient: 1.3175164528566539
    aero_power_W: 0.09663251072771276
    damping_power_W: 0.0023898014028855045
    input_power_W: 0.09902255540781561
    rotation_amplitude_deg: 68.20683537027149
    alpha_midstroke_deg: 24.810361218447735
    flip_phase_deg: -25.116113413656187
    flip_duration: 0.175
    floquet_multipliers:
    - [0.20698895817049462, 0.4461242695402676]
    - [0.20698895817049462, -0.4461242695402676]
    - [0.00013960648604863953, 0.0001856882726765612]
    - [0.00013960648604863953, -0.0001856882726765612]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.456785894390302e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20698895817049462, 0.4461242695402676]
  - [0.20698895817049462, -0.4461242695402676]
  - [0.00013960648604863953, 0.0001856882726765612]
  - [0.00013960648604863953, -0.0001856882726765612]
  arclength: 0.07
  newton_iterations: 2
- parameter: 12.415403511951517
  piece: 3
  frequency_hz: 12.415403512
  initial_state: [-0.6782040082750412, -0.5010739750587306, 47.234363895075376, -232.66175196995022]
  metrics:
    stroke_amplitude_deg: 50.088200560064024
    mean_lift_N: 0.026842616715785986
    mean_lift_gf: 2.737185146383932
    mean_drag_N: 0.018280074000625222
    lift_to_drag: 1.46840853679629
    lift_coefficient: 1.316876002700221
    aero_power_W: 0.09682045405408307
    damping_power_W: 0.00239232994190187
    input_power_W: 0.09921302573489
    rotation_amplitude_deg: 68.21032358108216
    alpha_midstroke_deg: 24.787582039490307
    flip_phase_deg: -25.10624574399777
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.2268966482937561, 0.45494137329670575]
    - [0.2268966482937561, -0.45494137329670575]
    - [8.863213125086904e-06, 0.0]
    - [0.005563777833590561, 0.0]
    stable: true
    periodicity_residual: 2.5343406560635538e-05
  verification: {status: verified, energy_balance_error: 2.4365641837240115e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22732828768348254, 0.45504535599721524]
  - [0.22732828768348254, -0.45504535599721524]
  - [0.0060164095501868894, 0.0]
  - [8.090152912961738e-06, 0.0]
  arclength: 0.07400000000000001
  newton_iterations: 2
- parameter: 12.415403511951517
  piece: 4
  frequency_hz: 12.415403512
  initial_state: [-0.6782040082726258, -0.5010739750619432, 47.23436389506316, -232.66175196948808]
  metrics:
    stroke_amplitude_deg: 50.0882005599051
    mean_lift_N: 0.02684261671567307
    mean_lift_gf: 2.7371851463724175
    mean_drag_N: 0.018280074000628112
    lift_to_drag: 1.4684085367898807
    lift_coefficient: 1.3168760027030382
    aero_power_W: 0.09682045405378321
    damping_power_W: 0.00239232994189833
    input_power_W: 0.0992130257346666
    rotation_amplitude_deg: 68.21032358110988
    alpha_midstroke_deg: 24.787582039583977
    flip_phase_deg: -25.106245743981894
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.22689939531908682, 0.45491764952871294]
    - [0.22689939531908682, -0.45491764952871294]
    - [8.863698417979681e-06, 0.0]
    - [0.005564095736480774, 0.0]
    stable: true
    periodicity_residual: 2.5358281237332457e-05
  verification: {status: verified, energy_balance_error: 2.4365649900033656e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2273260737794672, 0.4550430816703255]
  - [0.2273260737794672, -0.4550430816703255]
  - [0.006015272401107592, 0.0]
  - [8.091884501673551e-06, 0.0]
  arclength: 0.0
  newton_iterations: 2
- parameter: 12.412851678703836
  piece: 4
  frequency_hz: 12.4128516787
  initial_state: [-0.6785604369491114, -0.505326835270277, 47.288828345177016, -232.79921739986005]
  metrics:
    stroke_amplitude_deg: 50.138067696269445
    mean_lift_N: 0.026884161899749938
    mean_lift_gf: 2.7414215761498513
    mean_drag_N: 0.018300990827161363
    lift_to_drag: 1.4690003483226648
    lift_coefficient: 1.3168331666349464
    aero_power_W: 0.0969603988235441
    damping_power_W: 0.0023934089820339993
    input_power_W: 0.099354047703767
    rotation_amplitude_deg: 68.21138830790298
    alpha_midstroke_deg: 24.754410086099288
    flip_phase_deg: -25.056665703501128
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.31725512987367704, 0.4405293649062842]
    - [0.31725512987367704, -0.4405293649062842]
    - [0.1057377214623333, 0.0]
    - [3.8053213962612756e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4145789170322578e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.31725512987367704, 0.4405293649062842]
  - [0.31725512987367704, -0.4405293649062842]
  - [0.1057377214623333, 0.0]
  - [3.8053213962612756e-07, 0.0]
  arclength: 0.003125
  newton_iterations: 3
- parameter: 12.415403511951517
  piece: 4
  frequency_hz: 12.415403512
  initial_state: [-0.6782040082726294, -0.5010739750619491, 47.23436389506327, -232.66175196948936]
  metrics:
    stroke_amplitude_deg: 50.08820055990513
    mean_lift_N: 0.026842616715673156
    mean_lift_gf: 2.7371851463724264
    mean_drag_N: 0.018280074000628165
    lift_to_drag: 1.4684085367898814
    lift_coefficient: 1.3168760027030404
    aero_power_W: 0.09682045405378387
    damping_power_W: 0.0023923299418983327
    input_power_W: 0.09921302573466666
    rotation_amplitude_deg: 68.21032358110989
    alpha_midstroke_deg: 24.78758203958403
    flip_phase_deg: -25.106245743982072
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.22689269427589434, 0.45492722090824766]
    - [0.22689269427589434, -0.45492722090824766]
    - [8.86560175538492e-06, 0.0]
    - [0.005562634691978986, 0.0]
    stable: true
    periodicity_residual: 2.5358243238860626e-05
  verification: {status: verified, energy_balance_error: 2.4365649839623533e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22732609635506765, 0.45504313430558624]
  - [0.22732609635506765, -0.45504313430558624]
  - [0.006015277520955127, 0.0]
  - [8.091873123726532e-06, 0.0]
  arclength: -0.000914329788372443
  newton_iterations: 3
- parameter: 11.967255785836688
  piece: 5
  frequency_hz: 11.9672557858
  initial_state: [-0.6956799491227618, -1.158436355542611, 61.63040349232015, -205.7409723422931]
  metrics:
    stroke_amplitude_deg: 60.17010289932571
    mean_lift_N: 0.035887568219718176
    mean_lift_gf: 3.659513515799807
    mean_drag_N: 0.02240852062329507
    lift_to_drag: 1.6015143892368686
    lift_coefficient: 1.313124627416954
    aero_power_W: 0.13737084024251822
    damping_power_W: 0.0024931950422901884
    input_power_W: 0.1398644021637087
    rotation_amplitude_deg: 68.54489366250982
    alpha_midstroke_deg: 25.074520913300464
    flip_phase_deg: -23.139749188108294
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.2744036354919476, 0.2607460829566978]
    - [0.2744036354919476, -0.2607460829566978]
    - [0.06052766433792356, 0.0]
    - [8.712326703830629e-08, 0.0]
    stable: true
    periodicity_residual: 2.849667806935694e-05
  verification: {status: verified, energy_balance_error: 2.6231041968235247e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27766808583883473, 0.25755936933086276]
  - [0.27766808583883473, -0.25755936933086276]
  - [0.056180827440841054, 0.0]
  - [1.0778645957021441e-07, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 11.953232812833305
  piece: 5
  frequency_hz: 11.9532328128
  initial_state: [-0.6960780071228994, -1.1680708122193206, 61.95352870287296, -187.96306447566636]
  metrics:
    stroke_amplitude_deg: 60.5145624903944
    mean_lift_N: 0.03612562538266453
    mean_lift_gf: 3.683788590666999
    mean_drag_N: 0.02248290445089995
    lift_to_drag: 1.6068042036810097
    lift_coefficient: 1.3098977405400214
    aero_power_W: 0.13873087505339943
    damping_power_W: 0.002506815224752033
    input_power_W: 0.14123745930408574
    rotation_amplitude_deg: 68.56206829255923
    alpha_midstroke_deg: 25.024732466642554
    flip_phase_deg: -23.27487113661714
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.2675864460199981, 0.2762096978712798]
    - [0.2675864460199981, -0.2762096978712798]
    - [0.06070819976270731, 0.0]
    - [7.295188430370988e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.635359817853919e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2675864460199981, 0.2762096978712798]
  - [0.2675864460199981, -0.2762096978712798]
  - [0.06070819976270731, 0.0]
  - [7.295188430370988e-08, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 11.943042180107035
  piece: 5
  frequency_hz: 11.9430421801
  initial_state: [-0.6963734067308428, -1.1750258681952603, 62.13775137134124, -169.88048668489026]
  metrics:
    stroke_amplitude_deg: 60.76857678382204
    mean_lift_N: 0.03630323048826492
    mean_lift_gf: 3.701899271235837
    mean_drag_N: 0.022539970549801915
    lift_to_drag: 1.6106157019173195
    lift_coefficient: 1.3075845532417045
    aero_power_W: 0.13972930015351806
    damping_power_W: 0.0025166827586698905
    input_power_W: 0.1422459589118911
    rotation_amplitude_deg: 68.57598206361038
    alpha_midstroke_deg: 25.005485196565434
    flip_phase_deg: -23.35929382663433
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.2726549570351832, 0.28006095489042143]
    - [0.2726549570351832, -0.28006095489042143]
    - [0.033549007627003434, 0.0]
    - [1.1299863402055189e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.687239274710441e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2726549570351832, 0.28006095489042143]
  - [0.2726549570351832, -0.28006095489042143]
  - [0.033549007627003434, 0.0]
  - [1.1299863402055189e-07, 0.0]
  arclength: 0.09000000000000001
  newton_iterations: 3
- parameter: 11.933375735407115
  piece: 5
  frequency_hz: 11.9333757354
  initial_state: [-0.6965723496929609, -1.1829200717623098, 62.19257056830107, -141.41075155484887]
  metrics:
    stroke_amplitude_deg: 61.01083616806888
    mean_lift_N: 0.03648784690799221
    mean_lift_gf: 3.720724906873622
    mean_drag_N: 0.022608553064818
    lift_to_drag: 1.6138957147493125
    lift_coefficient: 1.3059309776571517
    aero_power_W: 0.14068518167147123
    damping_power_W: 0.002524735548227895
    input_power_W: 0.1432099313353329
    rotation_amplitude_deg: 68.58740918066755
    alpha_midstroke_deg: 24.959058199558818
    flip_phase_deg: -23.3806587321571
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.3117208984352143, 0.2667979556924625]
    - [0.3117208984352143, -0.2667979556924625]
    - [0.008974158920026185, 0.0]
    - [4.1868339251970856e-07, 0.0]
    stable: true
    periodicity_residual: 0.0004833260742037063
  verification: {status: verified, energy_balance_error: 9.856602579107506e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2980882050314671, 0.2521969836359542]
  - [0.2980882050314671, -0.2521969836359542]
  - [0.006783656508171578, 0.0]
  - [2.8990221190921877e-07, 0.0]
  arclength: 0.14200000000000002
  newton_iterations: 5
- parameter: 11.931722889116429
  piece: 5
  frequency_hz: 11.9317228891
  initial_state: [-0.696301539965808, -1.1906323180062366, 61.788581739420614, -97.45796309755445]
  metrics:
    stroke_amplitude_deg: 61.05965785226019
    mean_lift_N: 0.03659272312452481
    mean_lift_gf: 3.73141930470903
    mean_drag_N: 0.0226852186915035
    lift_to_drag: 1.6130645960327554
    lift_coefficient: 1.307953339653935
    aero_power_W: 0.14090556495739484
    damping_power_W: 0.002519735290728437
    input_power_W: 0.14342405810747869
    rotation_amplitude_deg: 68.58219030434223
    alpha_midstroke_deg: 24.937198563238695
    flip_phase_deg: -23.149571262917036
    flip_duration: 0.16
    floquet_multipliers:
    - [2.4284270712442995, 0.0]
    - [0.21435323018719343, 0.21179832015699587]
    - [0.21435323018719343, -0.21179832015699587]
    - [2.74148598984972e-09, 0.0]
    stable: false
    periodicity_residual: 0.006220392325402533
  verification: {status: verified, energy_balance_error: -8.660615666454773e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.574980902080056, 0.0]
  - [0.21184083407403492, 0.20925223447379884]
  - [0.21184083407403492, -0.20925223447379884]
  - [1.6943436078700506e-08, 0.0]
  arclength: 0.20960000000000004
  newton_iterations: 5
- parameter: 11.935489965974783
  piece: 5
  frequency_hz: 11.935489966
  initial_state: [-0.695479863697453, -1.195878320788881, 61.002313482871116, -34.899937315183266]
  metrics:
    stroke_amplitude_deg: 60.9753467796115
    mean_lift_N: 0.036656333271127876
    mean_lift_gf: 3.737905734489135
    mean_drag_N: 0.022777120745037942
    lift_to_drag: 1.6093488585080955
    lift_coefficient: 1.3130235927409308
    aero_power_W: 0.140665024506455
    damping_power_W: 0.0025036002483829083
    input_power_W: 0.1431662533562272
    rotation_amplitude_deg: 68.56388034922136
    alpha_midstroke_deg: 24.95591908367433
    flip_phase_deg: -22.72599348709473
    flip_duration: 0.1625
    floquet_multipliers:
    - [2.239614975087675, 0.0]
    - [0.18414974501745335, 0.23268979990053648]
    - [0.18414974501745335, -0.23268979990053648]
    - [2.9442681654597588e-09, 0.0]
    stable: false
    periodicity_residual: 0.010619526381927893
  verification: {status: verified, energy_balance_error: -1.6563949639645702e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.030089010842808, 0.0]
  - [0.18719463550324758, 0.2374049500431542]
  - [0.18719463550324758, -0.2374049500431542]
  - [5.388372911801409e-09, 0.0]
  arclength: 0.2974800000000001
  newton_iterations: 6
- parameter: 11.93714277565927
  piece: 5
  frequency_hz: 11.9371427757
  initial_state: [-0.6945769140020441, -1.1957905835842484, 60.27941033559078, 30.157668004340707]
  metrics:
    stroke_amplitude_deg: 60.94477447566215
    mean_lift_N: 0.03675647807489877
    mean_lift_gf: 3.7481176624942023
    mean_drag_N: 0.02287592972551074
    lift_to_drag: 1.6067752662270482
    lift_coefficient: 1.317567086738815
    aero_power_W: 0.14067840672725718
    damping_power_W: 0.002488570185821029
    input_power_W: 0.14316771098813524
    rotation_amplitude_deg: 68.54840525992948
    alpha_midstroke_deg: 24.917075054417563
    flip_phase_deg: -22.3598004049059
    flip_duration: 0.165
    floquet_multipliers:
    - [1.1043590290923124, 0.0]
    - [0.13673017407647292, 0.21211444122359432]
    - [0.13673017407647292, -0.21211444122359432]
    - [7.879590310040163e-09, 0.0]
    stable: false
    periodicity_residual: 0.012892143421573516
  verification: {status: verified, energy_balance_error: 5.127378596551994e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.971578289553015, 0.0]
  - [0.13583152301400242, 0.21603412068187053]
  - [0.13583152301400242, -0.21603412068187053]
  - [6.536724836715452e-09, 0.0]
  arclength: 0.3853600000000001
  newton_iterations: 3
- parameter: 11.934051808963298
  piece: 5
  frequency_hz: 11.934051809
  initial_state: [-0.6933693078877561, -1.1873852279996848, 59.544471246826106, 110.14158114019519]
  metrics:
    stroke_amplitude_deg: 61.03120957400604
    mean_lift_N: 0.036963107498318166
    mean_lift_gf: 3.769187999808106
    mean_drag_N: 0.02302022126460145
    lift_to_drag: 1.605679939973336
    lift_coefficient: 1.3219080706391746
    aero_power_W: 0.14125383803347782
    damping_power_W: 0.002474175556960148
    input_power_W: 0.14372860395807707
    rotation_amplitude_deg: 68.53628181126004
    alpha_midstroke_deg: 24.914829245220208
    flip_phase_deg: -22.01361910929442
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [0.6487507470716696, 0.0]
    - [0.10594435497632027, 0.11322619955816425]
    - [0.10594435497632027, -0.11322619955816425]
    - [8.483245088794897e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.10751668660413e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6487507470716696, 0.0]
  - [0.10594435497632027, 0.11322619955816425]
  - [0.10594435497632027, -0.11322619955816425]
  - [8.483245088794897e-08, 0.0]
  arclength: 0.49960400000000016
  newton_iterations: 4
- parameter: 11.920966877732113
  piece: 5
  frequency_hz: 11.9209668777
  initial_state: [-0.6917958350161483, -1.1627048416117405, 59.08529945297356, 184.7312455337291]
  metrics:
    stroke_amplitude_deg: 61.36546996149618
    mean_lift_N: 0.037372422728741625
    mean_lift_gf: 3.810926537476266
    mean_drag_N: 0.023238613506679807
    lift_to_drag: 1.608203635642855
    lift_coefficient: 1.3249293844756818
    aero_power_W: 0.14295068078015874
    damping_power_W: 0.0024645258042607114
    input_power_W: 0.1454194575070617
    rotation_amplitude_deg: 68.53924751110925
    alpha_midstroke_deg: 24.937345984579657
    flip_phase_deg: -21.765357934818205
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.25226332951671937, 0.09430031326041724]
    - [0.25226332951671937, -0.09430031326041724]
    - [0.0043740279288940155, 0.0]
    - [1.2312187876882988e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9232144825203636e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.25226332951671937, 0.09430031326041724]
  - [0.25226332951671937, -0.09430031326041724]
  - [0.0043740279288940155, 0.0]
  - [1.2312187876882988e-06, 0.0]
  arclength: 0.6481212000000002
  newton_iterations: 4
- parameter: 11.906307923515891
  piece: 5
  frequency_hz: 11.9063079235
  initial_state: [-0.6907678273657089, -1.140849041694672, 59.30578859180778, 200.03160130591456]
  metrics:
    stroke_amplitude_deg: 61.732872146120776
    mean_lift_N: 0.0377303920834607
    mean_lift_gf: 3.8474292529518945
    mean_drag_N: 0.023399693075775458
    lift_to_drag: 1.6124310674194742
    lift_coefficient: 1.3250025154929779
    aero_power_W: 0.14468065999081617
    damping_power_W: 0.0024653169551323304
    input_power_W: 0.14715388967075457
    rotation_amplitude_deg: 68.54838600503707
    alpha_midstroke_deg: 24.877301325344224
    flip_phase_deg: -21.737427194176668
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.33412931197822426, 0.18230850793996037]
    - [0.33412931197822426, -0.18230850793996037]
    - [0.014792725184538075, 0.0]
    - [-3.1357759779896933e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3771767934767606e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.33412931197822426, 0.18230850793996037]
  - [0.33412931197822426, -0.18230850793996037]
  - [0.014792725184538075, 0.0]
  - [-3.1357759779896933e-06, 0.0]
  arclength: 0.7446573800000003
  newton_iterations: 5
- parameter: 11.879377645982254
  piece: 5
  frequency_hz: 11.879377646
  initial_state: [-0.6892202117738553, -1.1088239665898594, 60.261520454069405, 186.91358354913393]
  metrics:
    stroke_amplitude_deg: 62.4075003469118
    mean_lift_N: 0.038322835956086744
    mean_lift_gf: 3.9078417151715157
    mean_drag_N: 0.02364014782649404
    lift_to_drag: 1.621091214714719
    lift_coefficient: 1.3228459074881227
    aero_power_W: 0.14775496698078677
    damping_power_W: 0.00247541830214008
    input_power_W: 0.15024612359232922
    rotation_amplitude_deg: 68.575488029848
    alpha_midstroke_deg: 24.890700856085857
    flip_phase_deg: -21.84558264434005
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.2940069451956341, 0.17176162374894569]
    - [0.2940069451956341, -0.17176162374894569]
    - [0.028722873673929002, 0.0]
    - [1.0581636093756472e-07, 0.0]
    stable: true
    periodicity_residual: 0.0036014680224239646
  verification: {status: verified, energy_balance_error: 0.0001047501860685177, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29491025563900897, 0.17775623360970946]
  - [0.29491025563900897, -0.17775623360970946]
  - [0.033474246667198226, 0.0]
  - [1.4266444117637005e-07, 0.0]
  arclength: 0.8701544140000003
  newton_iterations: 8
