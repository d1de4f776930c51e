format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 309 points (294 unverified, 15 verified),
    14 folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_b
  description: 'Frequency response 5-15 Hz of delaware_case_b (study sweep). Case B of the paper (Section
    VI.B): case A plus the pterostigma, a 0.05 g point mass at the tip of the leading edge (MODEL.md §8),
    driven at 10 Hz.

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
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 5.0, stop: 15.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.5, scale: null, max_points: 1500, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: special, samples: 0}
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
    solve_time_s: 0.050993480006582104
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.096608878011466
  continuation: {corrector: Newton (condensed collocation), time_s: 8.511170164012583, jacobian_evaluations: 1824,
    rejected_steps: 60, event_mesh_renewals: 56, folds_stepped_over: 2, points: 309, continuation_time_s: 8.511220239000977,
    start_time_s: 0.1601082179986406, start: harmonic balance + CVODES cycles, verification_time_s: 7.631429358996684,
    total_time_s: 16.3027578159963}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.2830338049971033
  wall_time_s: 16.594185959009337
  date: '2026-12-16T22:07:25Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 309
  special_points:
  - kind: fold
    parameter: 11.608394144712195
    frequency_hz: 11.6083941447
    between_points: [211, 212]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.28498059581948
    mean_lift_gf: 4.541811827779041
    aero_power_W: 0.17983279631983246
    collocation_multipliers:
    - [0.9999996834769471, 0.0]
    - [0.18496342483723943, 0.16579596068601915]
    - [0.18496342483723943, -0.16579596068601915]
    - [3.010444080867392e-10, 0.0]
    floquet_multipliers:
    - [1.0778911418789845, 0.0]
    - [0.1918438254479194, 0.16553624839607256]
    - [0.1918438254479194, -0.16553624839607256]
    - [8.721537771280305e-10, 0.0]
    periodicity_residual: 0.010086351535755026
  - kind: fold
    parameter: 11.60747430694903
    frequency_hz: 11.6074743069
    between_points: [212, 213]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30169915030692
    mean_lift_gf: 4.530821619368773
    aero_power_W: 0.17980934367092405
    collocation_multipliers:
    - [0.9999999631152026, 0.0]
    - [0.211231090522723, 0.13216154550844983]
    - [0.211231090522723, -0.13216154550844983]
    - [7.172257081828579e-10, 0.0]
    floquet_multipliers:
    - [0.8368867027710092, 0.0]
    - [0.205758321108652, 0.11839767928162684]
    - [0.205758321108652, -0.11839767928162684]
    - [1.3406297630352515e-09, 0.0]
    periodicity_residual: 0.009137123047408926
  - kind: fold
    parameter: 11.764472454933244
    frequency_hz: 11.7644724549
    between_points: [216, 217]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.32412526336104
    mean_lift_gf: 4.161034579461937
    aero_power_W: 0.16071451180577434
    collocation_multipliers:
    - [0.9999990595387915, 0.0]
    - [0.1631353961026421, 0.19455321132596395]
    - [0.1631353961026421, -0.19455321132596395]
    - [8.669138860248237e-10, 0.0]
    floquet_multipliers:
    - [0.16742089859720027, 0.19606418220362426]
    - [0.16742089859720027, -0.19606418220362426]
    - [2.489084228977357e-09, 0.0]
    - [1.0526617043093247, 0.0]
    periodicity_residual: 0.009719930854489722
  - kind: fold
    parameter: 11.76149954048077
    frequency_hz: 11.7614995405
    between_points: [217, 218]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.38656798605184
    mean_lift_gf: 4.145114568101999
    aero_power_W: 0.1608110264247601
    collocation_multipliers:
    - [1.0000004777149551, 0.0]
    - [0.21202870663448262, 0.14033585822670094]
    - [0.21202870663448262, -0.14033585822670094]
    - [3.211356138758965e-08, 0.0]
    floquet_multipliers:
    - [0.7860917493822984, 0.0]
    - [0.21752623445753216, 0.12163876479930735]
    - [0.21752623445753216, -0.12163876479930735]
    - [3.8413634307539626e-09, 0.0]
    periodicity_residual: 0.009470169239234136
  - kind: fold
    parameter: 11.93638958667689
    frequency_hz: 11.9363895867
    between_points: [228, 229]
    located: true
    confirmed_by_cvodes: true
    stepped_over: true
    stroke_amplitude_deg: 60.966018557281046
    mean_lift_gf: 3.7558209869580765
    aero_power_W: 0.14085590100826745
    collocation_multipliers:
    - [0.9999999218057039, 0.0]
    - [0.10901828821897247, 0.1338417601201652]
    - [0.10901828821897247, -0.1338417601201652]
    - [1.2457063946293701e-07, 0.0]
    floquet_multipliers:
    - [0.9195947375779685, 0.0]
    - [0.11788604807812098, 0.17971087334105226]
    - [0.11788604807812098, -0.17971087334105226]
    - [1.2645352003485603e-08, 0.0]
    periodicity_residual: 0.026537774729330426
  - kind: fold
    parameter: 12.146748839682596
    frequency_hz: 12.1467488397
    between_points: [232, 233]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.89810841428481
    mean_lift_gf: 3.2885340042092164
    aero_power_W: 0.11931615768611566
    collocation_multipliers:
    - [0.9999845149261171, 0.0]
    - [0.10790640351351419, 0.2496367338745799]
    - [0.10790640351351419, -0.2496367338745799]
    - [1.769563713649639e-08, 0.0]
    floquet_multipliers:
    - [1.0706814988887403, 0.0]
    - [0.11160498759165402, 0.2547538375659363]
    - [0.11160498759165402, -0.2547538375659363]
    - [2.559334348228913e-08, 0.0]
    periodicity_residual: 0.0038839446766445753
  - kind: fold
    parameter: 12.136272321686102
    frequency_hz: 12.1362723217
    between_points: [235, 236]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.10851969505215
    mean_lift_gf: 3.2670243182148138
    aero_power_W: 0.11974851976824559
    collocation_multipliers:
    - [1.0000012606454043, 0.0]
    - [0.2391406249114048, 0.2046758008893136]
    - [0.2391406249114048, -0.2046758008893136]
    - [1.713999530802229e-08, 0.0]
    floquet_multipliers:
    - [0.786669256512118, 0.0]
    - [0.256897412860621, 0.17739009005919815]
    - [0.256897412860621, -0.17739009005919815]
    - [3.1304518058876876e-08, 0.0]
    periodicity_residual: 0.001846176439089397
  - kind: fold
    parameter: 12.429236957368175
    frequency_hz: 12.4292369574
    between_points: [250, 251]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.839029342317865
    mean_lift_gf: 2.770579742633545
    aero_power_W: 0.09649763751379806
    collocation_multipliers:
    - [0.9999997113446584, 0.0]
    - [0.06457561672039237, 0.2790892054193061]
    - [0.06457561672039237, -0.2790892054193061]
    - [7.916850294418297e-08, 0.0]
    floquet_multipliers:
    - [0.06476197900650857, 0.2789238654418881]
    - [0.06476197900650857, -0.2789238654418881]
    - [1.2589852518732285e-07, 0.0]
    - [1.0083167925177285, 0.0]
    periodicity_residual: 0.00020124318867598625
  - kind: fold
    parameter: 12.412604664978458
    frequency_hz: 12.412604665
    between_points: [254, 255]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.14548217671235
    mean_lift_gf: 2.743229700638175
    aero_power_W: 0.09696911301510414
    collocation_multipliers:
    - [1.0000365938906342, 0.0]
    - [0.23886704414204196, 0.26023745034818646]
    - [0.23886704414204196, -0.26023745034818646]
    - [9.312810199210693e-08, 0.0]
    floquet_multipliers:
    - [0.5751029080838528, 0.0]
    - [0.31348463083513173, 0.23845944710535377]
    - [0.31348463083513173, -0.23845944710535377]
    - [1.392732684776371e-07, 0.0]
    periodicity_residual: 0.0016059050039104541
  - kind: fold
    parameter: 12.886631805527479
    frequency_hz: 12.8866318055
    between_points: [268, 269]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.99960750725476
    mean_lift_gf: 2.157751079882895
    aero_power_W: 0.07145144094629369
    collocation_multipliers:
    - [1.0000001387006883, 0.0]
    - [-0.0065884592878356855, 0.31468487508949594]
    - [-0.0065884592878356855, -0.31468487508949594]
    - [8.424257752070622e-07, 0.0]
    floquet_multipliers:
    - [-0.006787747779566656, 0.3171037124033807]
    - [-0.006787747779566656, -0.3171037124033807]
    - [7.887222233870176e-07, 0.0]
    - [1.038298934814033, 0.0]
    periodicity_residual: 0.0018389894429306779
  - kind: fold
    parameter: 12.856059661161577
    frequency_hz: 12.8560596612
    between_points: [270, 271]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 42.456787658560316
    mean_lift_gf: 2.1238785648258176
    aero_power_W: 0.07192754605264375
    collocation_multipliers:
    - [1.0000297265937335, 0.0]
    - [0.20296266164307086, 0.37477221787885895]
    - [0.20296266164307086, -0.37477221787885895]
    - [5.361340597469552e-07, 0.0]
    floquet_multipliers:
    - [1.5724162789186567, 0.0]
    - [0.15892253388732, 0.37808300488919055]
    - [0.15892253388732, -0.37808300488919055]
    - [3.927235441530035e-07, 0.0]
    periodicity_residual: 0.0026143291505696105
  - kind: fold
    parameter: 12.856059661161577
    frequency_hz: 12.8560596612
    between_points: [270, 271]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.456787658560316
    mean_lift_gf: 2.1238785648258176
    aero_power_W: 0.07192754605264375
    collocation_multipliers:
    - [1.0000297265937335, 0.0]
    - [0.20296266164307086, 0.37477221787885895]
    - [0.20296266164307086, -0.37477221787885895]
    - [5.361340597469552e-07, 0.0]
    floquet_multipliers:
    - [1.5724162789186567, 0.0]
    - [0.15892253388732, 0.37808300488919055]
    - [0.15892253388732, -0.37808300488919055]
    - [3.927235441530035e-07, 0.0]
    periodicity_residual: 0.0026143291505696105
  - kind: fold
    parameter: 13.91392433354582
    frequency_hz: 13.9139243335
    between_points: [285, 286]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.625328101890826
    mean_lift_gf: 1.3820944689165697
    aero_power_W: 0.04309096277365862
    collocation_multipliers:
    - [1.0000021546720734, 0.0]
    - [-0.16506406902606402, 0.336966036411202]
    - [-0.16506406902606402, -0.336966036411202]
    - [1.3053266947137008e-05, 0.0]
    floquet_multipliers:
    - [1.0041330854340726, 0.0]
    - [-0.16580090156881216, 0.33843344044243046]
    - [-0.16580090156881216, -0.33843344044243046]
    - [1.2558990836908858e-05, 0.0]
    periodicity_residual: 0.0005651543582649263
  - kind: fold
    parameter: 13.84307586468114
    frequency_hz: 13.8430758647
    between_points: [289, 290]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.316435533141878
    mean_lift_gf: 1.330420761474093
    aero_power_W: 0.043083421038159195
    collocation_multipliers:
    - [1.0000015657293078, 0.0]
    - [-0.010666459517399612, 0.5505053761210498]
    - [-0.010666459517399612, -0.5505053761210498]
    - [8.92034588765699e-06, 0.0]
    floquet_multipliers:
    - [1.1439194913524207, 0.0]
    - [-0.01686273775525365, 0.540493090598671]
    - [-0.01686273775525365, -0.540493090598671]
    - [7.935120654238363e-06, 0.0]
    periodicity_residual: 0.0006836814102070215
  peaks:
    stroke_amplitude: {value_deg: 92.25856363142994, parameter: 9.73395989298864, frequency_hz: 9.7339598929853,
      stable: true}
    mean_lift: {value_gf: 6.128551199087345, parameter: 10.440109639721765, frequency_hz: 10.44010963975337,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875939016468015, -0.08909991777096174, 3.0024045744706855, 41.985806956683355]
  metrics:
    stroke_amplitude_deg: 39.7652167000304
    mean_lift_N: 0.003817327173490409
    mean_lift_gf: 0.38925904090493785
    mean_drag_N: 0.004832714364433791
    lift_to_drag: 0.7898929846928069
    lift_coefficient: 1.8319990299094673
    aero_power_W: 0.008048822804958104
    damping_power_W: 0.00010806698157229352
    input_power_W: 0.008156889786545605
    rotation_amplitude_deg: 47.34218954829075
    alpha_midstroke_deg: 43.967742881541184
    flip_phase_deg: 4.057244829672314
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.26574348034223794, 0.0]
    - [0.15804726544143488, 0.0]
    - [8.709908319701361e-05, 0.00010301366104960039]
    - [8.709908319701361e-05, -0.00010301366104960039]
    stable: true
    periodicity_residual: 2.3231885800605264e-08
  verification: {status: verified, energy_balance_error: 1.8643641256074223e-12}
  stable: true
  collocation_multipliers:
  - [0.2656300950998226, 0.0]
  - [0.15804648368374785, 0.0]
  - [8.715410175304375e-05, 0.00010294771707671023]
  - [8.715410175304375e-05, -0.00010294771707671023]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043439859460749
  frequency_hz: 5.04343985946
  initial_state: [0.6915391639338263, -0.10310856344673948, 3.110924768615251, 42.618255402953515]
  metrics:
    stroke_amplitude_deg: 40.006539958496454
    mean_lift_N: 0.003939477915664714
    mean_lift_gf: 0.4017149501271804
    mean_drag_N: 0.00489426983979244
    lift_to_drag: 0.8049163704941495
    lift_coefficient: 1.8358431104840878
    aero_power_W: 0.008254956462477148
    damping_power_W: 0.00011296202818454475
    input_power_W: 0.008367918490677403
    rotation_amplitude_deg: 47.80116053595703
    alpha_midstroke_deg: 43.53508685149195
    flip_phase_deg: 3.621080716093871
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.27788741632528174, 0.0]
    - [0.16935496495848107, 0.0]
    - [8.391163081959443e-05, 9.704763060281702e-05]
    - [8.391163081959443e-05, -9.704763060281702e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8775340278764106e-12}
  stable: true
  collocation_multipliers:
  - [0.27788741632528174, 0.0]
  - [0.16935496495848107, 0.0]
  - [8.391163081959443e-05, 9.704763060281702e-05]
  - [8.391163081959443e-05, -9.704763060281702e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.100042263135983
  frequency_hz: 5.10004226314
  initial_state: [0.6967594823678749, -0.12131082633960523, 3.256157870907388, 43.40701226103682]
  metrics:
    stroke_amplitude_deg: 40.3262928781989
    mean_lift_N: 0.004101709561641073
    mean_lift_gf: 0.4182579740931993
    mean_drag_N: 0.004972674054754792
    lift_to_drag: 0.8248498728202553
    lift_coefficient: 1.8397267634711942
    aero_power_W: 0.008526577586085044
    damping_power_W: 0.00011957183483922459
    input_power_W: 0.008646149420940802
    rotation_amplitude_deg: 48.40404898262525
    alpha_midstroke_deg: 42.92976558138747
    flip_phase_deg: 3.0713272953300286
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.26349956436242183, 0.0]
    - [0.20599715625743625, 0.0]
    - [7.970881852599037e-05, 9.039764765280076e-05]
    - [7.970881852599037e-05, -9.039764765280076e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.912233863795027e-12}
  stable: true
  collocation_multipliers:
  - [0.26349956436242183, 0.0]
  - [0.20599715625743625, 0.0]
  - [7.970881852599037e-05, 9.039764765280076e-05]
  - [7.970881852599037e-05, -9.039764765280076e-05]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.173842106083681
  frequency_hz: 5.17384210608
  initial_state: [0.7037197130761531, -0.14492226025568236, 3.451317974324144, 44.38172600742672]
  metrics:
    stroke_amplitude_deg: 40.75312259544776
    mean_lift_N: 0.004318402994693401
    mean_lift_gf: 0.44035455478612995
    mean_drag_N: 0.0050718075535313946
    lift_to_drag: 0.8514524553847842
    lift_coefficient: 1.8428399384371337
    aero_power_W: 0.008885724378623304
    damping_power_W: 0.00012860016383976818
    input_power_W: 0.009014324542480676
    rotation_amplitude_deg: 49.19835327327352
    alpha_midstroke_deg: 42.15685686131786
    flip_phase_deg: 2.3827222680188465
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.24118729176000075, 0.0815343172432184]
    - [0.24118729176000075, -0.0815343172432184]
    - [7.409279570052598e-05, 8.338168528180952e-05]
    - [7.409279570052598e-05, -8.338168528180952e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.952834719925745e-12}
  stable: true
  collocation_multipliers:
  - [0.24118729176000075, 0.0815343172432184]
  - [0.24118729176000075, -0.0815343172432184]
  - [7.409279570052598e-05, 8.338168528180952e-05]
  - [7.409279570052598e-05, -8.338168528180952e-05]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.270138688391891
  frequency_hz: 5.27013868839
  initial_state: [0.7131053049501153, -0.17547083120718698, 3.714537808124535, 45.574813269614694]
  metrics:
    stroke_amplitude_deg: 41.32898203683004
    mean_lift_N: 0.0046098632732891175
    mean_lift_gf: 0.47007523193844153
    mean_drag_N: 0.005195780706949807
    lift_to_drag: 0.887232070268675
    lift_coefficient: 1.8435168457775724
    aero_power_W: 0.009362558874289396
    damping_power_W: 0.00014111667046622615
    input_power_W: 0.009503675544775492
    rotation_amplitude_deg: 50.24849994171836
    alpha_midstroke_deg: 41.131369613584205
    flip_phase_deg: 1.5259438435319501
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23408905741258149, 0.16038968977158055]
    - [0.23408905741258149, -0.16038968977158055]
    - [6.67897532426665e-05, 7.629474941111571e-05]
    - [6.67897532426665e-05, -7.629474941111571e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0907141021510016e-12}
  stable: true
  collocation_multipliers:
  - [0.23408905741258149, 0.16038968977158055]
  - [0.23408905741258149, -0.16038968977158055]
  - [6.67897532426665e-05, 7.629474941111571e-05]
  - [6.67897532426665e-05, -7.629474941111571e-05]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.395895869396568
  frequency_hz: 5.3958958694
  initial_state: [0.7259751897529498, -0.2148494181406204, 4.070636803537569, 47.02291667192216]
  metrics:
    stroke_amplitude_deg: 42.117964862121944
    mean_lift_N: 0.005005208366999909
    mean_lift_gf: 0.5103892121162588
    mean_drag_N: 0.005348305437912858
    lift_to_drag: 0.9358493872693179
    lift_coefficient: 1.8385390439035176
    aero_power_W: 0.009998681371539841
    damping_power_W: 0.00015880541621807228
    input_power_W: 0.010157486787782131
    rotation_amplitude_deg: 51.64242816994314
    alpha_midstroke_deg: 39.761640847556976
    flip_phase_deg: 0.46700572615718305
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.19662197323711678, 0.25658029949697597]
    - [0.19662197323711678, -0.25658029949697597]
    - [5.73101265551573e-05, 6.977620126011241e-05]
    - [5.73101265551573e-05, -6.977620126011241e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.384257875819053e-12}
  stable: true
  collocation_multipliers:
  - [0.19662197323711678, 0.25658029949697597]
  - [0.19662197323711678, -0.25658029949697597]
  - [5.73101265551573e-05, 6.977620126011241e-05]
  - [5.73101265551573e-05, -6.977620126011241e-05]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.560268760310654
  frequency_hz: 5.56026876031
  initial_state: [0.7440621290294807, -0.26536678783532297, 4.553537553833259, 48.77212499231314]
  metrics:
    stroke_amplitude_deg: 43.22352145234374
    mean_lift_N: 0.005546862894397199
    mean_lift_gf: 0.5656226024582501
    mean_drag_N: 0.005531207830255924
    lift_to_drag: 1.0028303156601062
    lift_coefficient: 1.8219151268771916
    aero_power_W: 0.01085185187272208
    damping_power_W: 0.00018442694034639592
    input_power_W: 0.011036278813095164
    rotation_amplitude_deg: 53.908980950913005
    alpha_midstroke_deg: 37.924199075192675
    flip_phase_deg: -0.833444922766357
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10119372754219155, 0.36286263575373984]
    - [0.10119372754219155, -0.36286263575373984]
    - [4.456126251180287e-05, 6.40645443263696e-05]
    - [4.456126251180287e-05, -6.40645443263696e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4182716955497276e-12}
  stable: true
  collocation_multipliers:
  - [0.10119372754219155, 0.36286263575373984]
  - [0.10119372754219155, -0.36286263575373984]
  - [4.456126251180287e-05, 6.40645443263696e-05]
  - [4.456126251180287e-05, -6.40645443263696e-05]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 5.77525709797346
  frequency_hz: 5.77525709797
  initial_state: [0.7703981635888753, -0.32979226163420755, 5.209668264552559, 50.89057439526178]
  metrics:
    stroke_amplitude_deg: 44.82358138996169
    mean_lift_N: 0.0062977256763295355
    mean_lift_gf: 0.6421892977040615
    mean_drag_N: 0.005741424991738771
    lift_to_drag: 1.0968924414045669
    lift_coefficient: 1.782955722408606
    aero_power_W: 0.012002623399774951
    damping_power_W: 0.0002227288185042839
    input_power_W: 0.012225352218311565
    rotation_amplitude_deg: 57.68768782951954
    alpha_midstroke_deg: 35.48618879280275
    flip_phase_deg: -2.420349639433034
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.08492389579903797, 0.43985658284999485]
    - [-0.08492389579903797, -0.43985658284999485]
    - [2.7589780066587374e-05, 5.91591443210749e-05]
    - [2.7589780066587374e-05, -5.91591443210749e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6444835853283384e-12}
  stable: true
  collocation_multipliers:
  - [-0.08492389579903797, 0.43985658284999485]
  - [-0.08492389579903797, -0.43985658284999485]
  - [2.7589780066587374e-05, 5.91591443210749e-05]
  - [2.7589780066587374e-05, -5.91591443210749e-05]
  arclength: 0.8791419500000001
  newton_iterations: 2
- parameter: 6.0564461389141595
  frequency_hz: 6.05644613891
  initial_state: [0.8107092636873829, -0.41145458407842056, 6.105151902116821, 53.486195643625756]
  metrics:
    stroke_amplitude_deg: 47.24919504565683
    mean_lift_N: 0.007352916488223275
    mean_lift_gf: 0.7497888155714005
    mean_drag_N: 0.005966377396593604
    lift_to_drag: 1.2323921199522665
    lift_coefficient: 1.7035216514734324
    aero_power_W: 0.013566327563510302
    damping_power_W: 0.000282369476283928
    input_power_W: 0.013848697039837782
    rotation_amplitude_deg: 62.491737703155216
    alpha_midstroke_deg: 32.25392081432731
    flip_phase_deg: -4.342256679875393
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.3646094589840069, 0.39455653968112125]
    - [-0.3646094589840069, -0.39455653968112125]
    - [5.340836818623847e-07, 5.159932984611804e-05]
    - [5.340836818623847e-07, -5.159932984611804e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1448618244108106e-12}
  stable: true
  collocation_multipliers:
  - [-0.3646094589840069, 0.39455653968112125]
  - [-0.3646094589840069, -0.39455653968112125]
  - [5.340836818623847e-07, 5.159932984611804e-05]
  - [5.340836818623847e-07, -5.159932984611804e-05]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.14805221907953
  frequency_hz: 6.14805221908
  initial_state: [0.8256318482622494, -0.437692922611454, 6.411480643846847, 54.29560111324585]
  metrics:
    stroke_amplitude_deg: 48.141761095580286
    mean_lift_N: 0.007716698305636336
    mean_lift_gf: 0.786884237291668
    mean_drag_N: 0.006030724370417402
    lift_to_drag: 1.2795640841238187
    lift_coefficient: 1.6711870074811295
    aero_power_W: 0.014098503713859624
    damping_power_W: 0.0003045930197361007
    input_power_W: 0.014403096733655266
    rotation_amplitude_deg: 64.02164443759997
    alpha_midstroke_deg: 31.1913968513828
    flip_phase_deg: -4.937244465164943
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.43970997887292274, 0.3321659197341386]
    - [-0.43970997887292274, -0.3321659197341386]
    - [-1.983498312779069e-05, 4.4026221536688464e-05]
    - [-1.983498312779069e-05, -4.4026221536688464e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.133881631607081e-12}
  stable: true
  collocation_multipliers:
  - [-0.43970997887292274, 0.3321659197341386]
  - [-0.43970997887292274, -0.3321659197341386]
  - [-1.983498312779069e-05, 4.4026221536688464e-05]
  - [-1.983498312779069e-05, -4.4026221536688464e-05]
  arclength: 1.294850875125
  newton_iterations: 2
- parameter: 6.206242428176944
  frequency_hz: 6.20624242818
  initial_state: [0.8365904968085369, -0.4577154214392429, 6.7014970634785085, 54.671632063959095]
  metrics:
    stroke_amplitude_deg: 48.81388938253097
    mean_lift_N: 0.007986747450850484
    mean_lift_gf: 0.8144215864592378
    mean_drag_N: 0.006121909112518467
    lift_to_drag: 1.3046171225441223
    lift_coefficient: 1.6509663656730789
    aero_power_W: 0.01457920554741224
    damping_power_W: 0.00032198823233189764
    input_power_W: 0.014901194025225004
    rotation_amplitude_deg: 65.00425200594192
    alpha_midstroke_deg: 30.409255063440778
    flip_phase_deg: -5.323615691402431
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04270750738657522, 0.11202027953173968]
    - [0.04270750738657522, -0.11202027953173968]
    - [0.11215192400054605, 0.0]
    - [4.000939827060281e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6473905764997646e-08}
  stable: true
  collocation_multipliers:
  - [0.04270750738657522, 0.11202027953173968]
  - [0.04270750738657522, -0.11202027953173968]
  - [0.11215192400054605, 0.0]
  - [4.000939827060281e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 6
- parameter: 6.211930848734277
  frequency_hz: 6.21193084873
  initial_state: [0.8386913436597295, -0.46269345564638814, 6.809124301123677, 54.594920436475796]
  metrics:
    stroke_amplitude_deg: 48.95601932488369
    mean_lift_N: 0.008044004885529522
    mean_lift_gf: 0.8202602199048117
    mean_drag_N: 0.0061792504554263996
    lift_to_drag: 1.3017768002048793
    lift_coefficient: 1.6501350029963406
    aero_power_W: 0.01475022327747596
    damping_power_W: 0.0003262199969855981
    input_power_W: 0.015076439342210722
    rotation_amplitude_deg: 65.07726726148026
    alpha_midstroke_deg: 30.108916866097047
    flip_phase_deg: -5.379746800148588
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.07113958006854758, 0.12453564601657377]
    - [-0.07113958006854758, -0.12453564601657377]
    - [0.045186976445861275, 0.0]
    - [6.371980376606825e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6082092377481814e-07}
  stable: true
  collocation_multipliers:
  - [-0.07113958006854758, 0.12453564601657377]
  - [-0.07113958006854758, -0.12453564601657377]
  - [0.045186976445861275, 0.0]
  - [6.371980376606825e-07, 0.0]
  arclength: 1.394268056746875
  newton_iterations: 7
- parameter: 6.216596299775852
  frequency_hz: 6.21659629978
  initial_state: [0.8401361090357863, -0.46575401446788917, 6.870295595580378, 54.56867741651678]
  metrics:
    stroke_amplitude_deg: 49.05055619442805
    mean_lift_N: 0.008081076272926802
    mean_lift_gf: 0.8240404493814709
    mean_drag_N: 0.006210821050492918
    lift_to_drag: 1.3011284993125751
    lift_coefficient: 1.648878188812302
    aero_power_W: 0.014850524476141819
    damping_power_W: 0.00032895694520600395
    input_power_W: 0.015179499447244005
    rotation_amplitude_deg: 65.10929928028953
    alpha_midstroke_deg: 29.898356569786458
    flip_phase_deg: -5.42132982591071
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.15166604018552748, 0.1022837538053889]
    - [-0.15166604018552748, -0.1022837538053889]
    - [0.018404301643455405, 0.0]
    - [9.661095952247682e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1875158495477909e-06}
  stable: true
  collocation_multipliers:
  - [-0.15166604018552748, 0.1022837538053889]
  - [-0.15166604018552748, -0.1022837538053889]
  - [0.018404301643455405, 0.0]
  - [9.661095952247682e-07, 0.0]
  arclength: 1.41415149307125
  newton_iterations: 6
- parameter: 6.2210391650879915
  frequency_hz: 6.22103916509
  initial_state: [0.8414163688074769, -0.46833362237688775, 6.919753342706046, 54.555221350539675]
  metrics:
    stroke_amplitude_deg: 49.13315824439573
    mean_lift_N: 0.008113130421971721
    mean_lift_gf: 0.8273090629289024
    mean_drag_N: 0.006235747600077979
    lift_to_drag: 1.3010678016971478
    lift_coefficient: 1.6475014114490762
    aero_power_W: 0.014932917465708092
    damping_power_W: 0.0003313146408228874
    input_power_W: 0.015264273115445566
    rotation_amplitude_deg: 65.13322991013652
    alpha_midstroke_deg: 29.718454925857383
    flip_phase_deg: -5.459306501364162
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.197008969396123, 0.08373881352872821]
    - [-0.197008969396123, -0.08373881352872821]
    - [0.010088539430825655, 0.0]
    - [1.0533409566144208e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6865946564581956e-06}
  stable: true
  collocation_multipliers:
  - [-0.197008969396123, 0.08373881352872821]
  - [-0.197008969396123, -0.08373881352872821]
  - [0.010088539430825655, 0.0]
  - [1.0533409566144208e-06, 0.0]
  arclength: 1.434034929395625
  newton_iterations: 2
- parameter: 6.228014952898239
  frequency_hz: 6.2280149529
  initial_state: [0.8433263205393778, -0.47203321276828414, 6.988247984173002, 54.54565309803622]
  metrics:
    stroke_amplitude_deg: 49.255028162101304
    mean_lift_N: 0.008160103373749894
    mean_lift_gf: 0.8320989709788658
    mean_drag_N: 0.006269468600207981
    lift_to_drag: 1.301562204726441
    lift_coefficient: 1.6451586870269814
    aero_power_W: 0.015048669034676353
    damping_power_W: 0.00033475439191467263
    input_power_W: 0.015383502011907997
    rotation_amplitude_deg: 65.16382747379808
    alpha_midstroke_deg: 29.443175555261284
    flip_phase_deg: -5.51716256515224
    flip_duration: 0.24000000000000002
    floquet_multipliers:
    - [-0.24302190193765177, 0.06430604864238616]
    - [-0.24302190193765177, -0.06430604864238616]
    - [0.005314275198831739, 0.0]
    - [1.5521985289226877e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.108415295248557e-06}
  stable: true
  collocation_multipliers:
  - [-0.24302190193765177, 0.06430604864238616]
  - [-0.24302190193765177, -0.06430604864238616]
  - [0.005314275198831739, 0.0]
  - [1.5521985289226877e-06, 0.0]
  arclength: 1.4598833966173124
  newton_iterations: 2
- parameter: 6.239008157072488
  frequency_hz: 6.23900815707
  initial_state: [0.8461978620286403, -0.477387203745084, 7.083884500294806, 54.544641971904035]
  metrics:
    stroke_amplitude_deg: 49.436450494235146
    mean_lift_N: 0.008229605103270917
    mean_lift_gf: 0.8391861750211251
    mean_drag_N: 0.006315155397806912
    lift_to_drag: 1.3031516383791353
    lift_coefficient: 1.6412165893622717
    aero_power_W: 0.015212658579759978
    damping_power_W: 0.0003398141279566319
    input_power_W: 0.015552608397523262
    rotation_amplitude_deg: 65.20327535421556
    alpha_midstroke_deg: 29.03265098980645
    flip_phase_deg: -5.605814729466241
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.2906696245368141, 0.04389697377721865]
    - [-0.2906696245368141, -0.04389697377721865]
    - [0.002612231127826605, 0.0]
    - [2.195303577206942e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.724569100124771e-06}
  stable: true
  collocation_multipliers:
  - [-0.2906696245368141, 0.04389697377721865]
  - [-0.2906696245368141, -0.04389697377721865]
  - [0.002612231127826605, 0.0]
  - [2.195303577206942e-06, 0.0]
  arclength: 1.493486404005506
  newton_iterations: 2
- parameter: 6.2562878282620895
  frequency_hz: 6.25628782826
  initial_state: [0.8505247346053485, -0.48518674833063363, 7.218583630767617, 54.556584204344034]
  metrics:
    stroke_amplitude_deg: 49.707476438393236
    mean_lift_N: 0.008333076518563704
    mean_lift_gf: 0.8497373229965078
    mean_drag_N: 0.006377087858427568
    lift_to_drag: 1.3067212971750455
    lift_coefficient: 1.6347113151256913
    aero_power_W: 0.015446983982251156
    damping_power_W: 0.00034727962360454304
    input_power_W: 0.01579448007855605
    rotation_amplitude_deg: 65.25341835312936
    alpha_midstroke_deg: 28.431670866952757
    flip_phase_deg: -5.741697454649801
    flip_duration: 0.23650000000000002
    floquet_multipliers:
    - [-0.33332642796694373, 0.02737742359165644]
    - [-0.33332642796694373, -0.02737742359165644]
    - [0.001237992061486744, 0.0]
    - [3.4110881583515545e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3705592034314619e-05}
  stable: true
  collocation_multipliers:
  - [-0.33332642796694373, 0.02737742359165644]
  - [-0.33332642796694373, -0.02737742359165644]
  - [0.001237992061486744, 0.0]
  - [3.4110881583515545e-06, 0.0]
  arclength: 1.537170313610158
  newton_iterations: 2
- parameter: 6.283164441971587
  frequency_hz: 6.28316444197
  initial_state: [0.8569795840986456, -0.49663248743092353, 7.411456215539199, 54.56908251384755]
  metrics:
    stroke_amplitude_deg: 50.109844404394224
    mean_lift_N: 0.008487535288684882
    mean_lift_gf: 0.8654877342094275
    mean_drag_N: 0.006461792283091559
    lift_to_drag: 1.3134955314014107
    lift_coefficient: 1.6243933518224551
    aero_power_W: 0.01578650074103859
    damping_power_W: 0.00035821168020559155
    input_power_W: 0.016145036113061017
    rotation_amplitude_deg: 65.3177743221684
    alpha_midstroke_deg: 27.571121717971156
    flip_phase_deg: -5.948990811532598
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.36622145498911773, 0.012188780447250623]
    - [-0.36622145498911773, -0.012188780447250623]
    - [0.0004885305859446543, 0.0]
    - [5.866641675169391e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.004899924463148e-05}
  stable: true
  collocation_multipliers:
  - [-0.36622145498911773, 0.012188780447250623]
  - [-0.36622145498911773, -0.012188780447250623]
  - [0.0004885305859446543, 0.0]
  - [5.866641675169391e-06, 0.0]
  arclength: 1.5939593960962055
  newton_iterations: 2
- parameter: 6.324299564412643
  frequency_hz: 6.32429956441
  initial_state: [0.8654269428228504, -0.5153869131698717, 7.733354386320013, 54.24818816549006]
  metrics:
    stroke_amplitude_deg: 50.65516398927712
    mean_lift_N: 0.008722279035933532
    mean_lift_gf: 0.8894249347058916
    mean_drag_N: 0.00659619149343847
    lift_to_drag: 1.322320470018188
    lift_coefficient: 1.6123904969275156
    aero_power_W: 0.016342807012615552
    damping_power_W: 0.0003727246925101311
    input_power_W: 0.016715989308838136
    rotation_amplitude_deg: 65.3985279590204
    alpha_midstroke_deg: 26.357278046337644
    flip_phase_deg: -6.2869610202128925
    flip_duration: 0.23375
    floquet_multipliers:
    - [-0.18035376609407772, 0.09978667057284332]
    - [-0.18035376609407772, -0.09978667057284332]
    - [0.0015594281120512115, 0.0]
    - [5.595079168201339e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.737520968688812e-05}
  stable: true
  collocation_multipliers:
  - [-0.18035376609407772, 0.09978667057284332]
  - [-0.18035376609407772, -0.09978667057284332]
  - [0.0015594281120512115, 0.0]
  - [5.595079168201339e-06, 0.0]
  arclength: 1.6677852033280671
  newton_iterations: 4
- parameter: 6.329418185290676
  frequency_hz: 6.32941818529
  initial_state: [0.8659555855681953, -0.5189786946908286, 7.796178986499443, 54.07573812726069]
  metrics:
    stroke_amplitude_deg: 50.700676793275406
    mean_lift_N: 0.008754194463299565
    mean_lift_gf: 0.892679402578818
    mean_drag_N: 0.006621684831524718
    lift_to_drag: 1.3220494007238657
    lift_coefficient: 1.6127745683172388
    aero_power_W: 0.01644230043106106
    damping_power_W: 0.0003739945650879284
    input_power_W: 0.016816767506629422
    rotation_amplitude_deg: 65.40764498212869
    alpha_midstroke_deg: 26.202050991417696
    flip_phase_deg: -6.345260917918447
    flip_duration: 0.23500000000000001
    floquet_multipliers:
    - [-0.08792820320880809, 0.12052118871064076]
    - [-0.08792820320880809, -0.12052118871064076]
    - [0.013717968882374622, 0.0]
    - [1.0928214670379898e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8097580599200884e-05}
  stable: true
  collocation_multipliers:
  - [-0.08792820320880809, 0.12052118871064076]
  - [-0.08792820320880809, -0.12052118871064076]
  - [0.013717968882374622, 0.0]
  - [1.0928214670379898e-06, 0.0]
  arclength: 1.6797818970032445
  newton_iterations: 4
- parameter: 6.332236136251586
  frequency_hz: 6.33223613625
  initial_state: [0.8661778606338523, -0.521282113531815, 7.835562648196643, 53.96808663798867]
  metrics:
    stroke_amplitude_deg: 50.72328605291363
    mean_lift_N: 0.008772555575567186
    mean_lift_gf: 0.894551714965578
    mean_drag_N: 0.0066374532013513616
    lift_to_drag: 1.3216749420969363
    lift_coefficient: 1.613279939542925
    aero_power_W: 0.016502832596899334
    damping_power_W: 0.0003746856372685874
    input_power_W: 0.016877999144672085
    rotation_amplitude_deg: 65.41251497029091
    alpha_midstroke_deg: 26.119332700848947
    flip_phase_deg: -6.381128226981892
    flip_duration: 0.23600000000000002
    floquet_multipliers:
    - [-0.07208661377378095, 0.12058626036953557]
    - [-0.07208661377378095, -0.12058626036953557]
    - [0.021717469704338677, 0.0]
    - [4.660796893025124e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.849333620892449e-05}
  stable: true
  collocation_multipliers:
  - [-0.07208661377378095, 0.12058626036953557]
  - [-0.07208661377378095, -0.12058626036953557]
  - [0.021717469704338677, 0.0]
  - [4.660796893025124e-07, 0.0]
  arclength: 1.68757974789211
  newton_iterations: 4
- parameter: 6.335687672238174
  frequency_hz: 6.33568767224
  initial_state: [0.8664543339713104, -0.5242795355361497, 7.885803248360564, 53.84351100925174]
  metrics:
    stroke_amplitude_deg: 50.75182594719191
    mean_lift_N: 0.008795606501635196
    mean_lift_gf: 0.8969022552691486
    mean_drag_N: 0.006657337521460628
    lift_to_drag: 1.3211898109839906
    lift_coefficient: 1.6139404234231212
    aero_power_W: 0.01657880081476715
    damping_power_W: 0.00037561359322884984
    input_power_W: 0.016954906001897245
    rotation_amplitude_deg: 65.41864872300926
    alpha_midstroke_deg: 26.021433315140747
    flip_phase_deg: -6.426596080723821
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.08820699826676028, 0.11290335992520935]
    - [-0.08820699826676028, -0.11290335992520935]
    - [0.02228423053382925, 0.0]
    - [7.612963130011954e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8994197973695438e-05}
  stable: true
  collocation_multipliers:
  - [-0.08820699826676028, 0.11290335992520935]
  - [-0.08820699826676028, -0.11290335992520935]
  - [0.02228423053382925, 0.0]
  - [7.612963130011954e-07, 0.0]
  arclength: 1.697716954047635
  newton_iterations: 4
- parameter: 6.340144288605514
  frequency_hz: 6.34014428861
  initial_state: [0.8668865775918898, -0.5281886460513653, 7.950121866818164, 53.70995609439401]
  metrics:
    stroke_amplitude_deg: 50.79264838905385
    mean_lift_N: 0.008825748206361148
    mean_lift_gf: 0.8999758537687332
    mean_drag_N: 0.006682470608802202
    lift_to_drag: 1.320731316758177
    lift_coefficient: 1.6145968649728255
    aero_power_W: 0.016675165631558055
    damping_power_W: 0.0003769839676532797
    input_power_W: 0.017052655568980495
    rotation_amplitude_deg: 65.42704821729258
    alpha_midstroke_deg: 25.898107485982866
    flip_phase_deg: -6.484648940952445
    flip_duration: 0.23825000000000002
    floquet_multipliers:
    - [-0.12325940263376782, 0.0956595246038738]
    - [-0.12325940263376782, -0.0956595246038738]
    - [0.016223965972717098, 0.0]
    - [9.611695734799192e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.967102496813627e-05}
  stable: true
  collocation_multipliers:
  - [-0.12325940263376782, 0.0956595246038738]
  - [-0.12325940263376782, -0.0956595246038738]
  - [0.016223965972717098, 0.0]
  - [9.611695734799192e-07, 0.0]
  arclength: 1.7108953220498173
  newton_iterations: 5
- parameter: 6.346111402422953
  frequency_hz: 6.34611140242
  initial_state: [0.867603637394973, -0.533286251037334, 8.032927138715793, 53.57577313378535]
  metrics:
    stroke_amplitude_deg: 50.8540105863417
    mean_lift_N: 0.008866221366400745
    mean_lift_gf: 0.904102967517016
    mean_drag_N: 0.006714403044104144
    lift_to_drag: 1.320477979674767
    lift_coefficient: 1.6150476492307415
    aero_power_W: 0.016798750718127635
    damping_power_W: 0.0003790550554052006
    input_power_W: 0.01717833126194317
    rotation_amplitude_deg: 65.43842427214328
    alpha_midstroke_deg: 25.713519915450682
    flip_phase_deg: -6.55894916050279
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.16052772252368214, 0.07167568880528025]
    - [-0.16052772252368214, -0.07167568880528025]
    - [0.009867089492392142, 0.0]
    - [1.3227441453608013e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.059018960117042e-05}
  stable: true
  collocation_multipliers:
  - [-0.16052772252368214, 0.07167568880528025]
  - [-0.16052772252368214, -0.07167568880528025]
  - [0.009867089492392142, 0.0]
  - [1.3227441453608013e-06, 0.0]
  arclength: 1.7280272004526547
  newton_iterations: 5
- parameter: 6.354262230389083
  frequency_hz: 6.35426223039
  initial_state: [0.8687677305415369, -0.5399603830249269, 8.140792308638087, 53.44907459293603]
  metrics:
    stroke_amplitude_deg: 50.94660997892342
    mean_lift_N: 0.008921543075883935
    mean_lift_gf: 0.9097442119259823
    mean_drag_N: 0.006755438615690379
    lift_to_drag: 1.320646013296975
    lift_coefficient: 1.6150712962920446
    aero_power_W: 0.0169596273914301
    damping_power_W: 0.0003821659643517747
    input_power_W: 0.01734234696414862
    rotation_amplitude_deg: 65.45335505498757
    alpha_midstroke_deg: 25.496786957619094
    flip_phase_deg: -6.654367991576009
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.1948357582913655, 0.04587456546487333]
    - [-0.1948357582913655, -0.04587456546487333]
    - [0.005435699469807801, 0.0]
    - [1.349115477347765e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1922344068441405e-05}
  stable: true
  collocation_multipliers:
  - [-0.1948357582913655, 0.04587456546487333]
  - [-0.1948357582913655, -0.04587456546487333]
  - [0.005435699469807801, 0.0]
  - [1.349115477347765e-06, 0.0]
  arclength: 1.7502986423763431
  newton_iterations: 7
- parameter: 6.358879467930316
  frequency_hz: 6.35887946793
  initial_state: [0.8694951599060431, -0.5436049575067102, 8.19975808605034, 53.39756132155723]
  metrics:
    stroke_amplitude_deg: 51.00225075117113
    mean_lift_N: 0.008952885719847302
    mean_lift_gf: 0.9129402721466864
    mean_drag_N: 0.006777647904153278
    lift_to_drag: 1.3209428767111169
    lift_coefficient: 1.6148632146570627
    aero_power_W: 0.017047706320209587
    damping_power_W: 0.0003840227255378494
    input_power_W: 0.017432301014732806
    rotation_amplitude_deg: 65.46246158394655
    alpha_midstroke_deg: 25.36356946940741
    flip_phase_deg: -6.705690312006596
    flip_duration: 0.24050000000000002
    floquet_multipliers:
    - [-0.20857624763308225, 0.03331781404965047]
    - [-0.20857624763308225, -0.03331781404965047]
    - [0.004175486527021654, 0.0]
    - [2.0907876590910876e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.281087131790087e-05}
  stable: true
  collocation_multipliers:
  - [-0.20857624763308225, 0.03331781404965047]
  - [-0.20857624763308225, -0.03331781404965047]
  - [0.004175486527021654, 0.0]
  - [2.0907876590910876e-06, 0.0]
  arclength: 1.7636615075305562
  newton_iterations: 4
- parameter: 6.365037738413915
  frequency_hz: 6.36503773841
  initial_state: [0.8705212080774072, -0.5483372998610028, 8.276669417059558, 53.34486519905405]
  metrics:
    stroke_amplitude_deg: 51.07908384053482
    mean_lift_N: 0.008994712809420725
    mean_lift_gf: 0.9172054482846563
    mean_drag_N: 0.006806406860648588
    lift_to_drag: 1.3215067793587072
    lift_coefficient: 1.6144020800503092
    aero_power_W: 0.01716268779667101
    damping_power_W: 0.00038657288685326434
    input_power_W: 0.017549853917142075
    rotation_amplitude_deg: 65.4734031155263
    alpha_midstroke_deg: 25.238307372860184
    flip_phase_deg: -6.771557245776279
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.22271085881364033, 0.02029127193128944]
    - [-0.22271085881364033, -0.02029127193128944]
    - [0.003037695580081642, 0.0]
    - [2.2828254078538756e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.380276671255809e-05}
  stable: true
  collocation_multipliers:
  - [-0.22271085881364033, 0.02029127193128944]
  - [-0.22271085881364033, -0.02029127193128944]
  - [0.003037695580081642, 0.0]
  - [2.2828254078538756e-06, 0.0]
  arclength: 1.7810332322310332
  newton_iterations: 4
- parameter: 6.3733661790441385
  frequency_hz: 6.37336617904
  initial_state: [0.8719945854217163, -0.5547312423980012, 8.382442729074503, 53.28782161402355]
  metrics:
    stroke_amplitude_deg: 51.1882438273663
    mean_lift_N: 0.009052521900082253
    mean_lift_gf: 0.9231003349851634
    mean_drag_N: 0.006846179760628321
    lift_to_drag: 1.3222734746379843
    lift_coefficient: 1.6136299741033318
    aero_power_W: 0.017321357767396007
    damping_power_W: 0.00039026023494489684
    input_power_W: 0.017711556408093375
    rotation_amplitude_deg: 65.48864167198464
    alpha_midstroke_deg: 25.102726425843
    flip_phase_deg: -6.858181214705508
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.2438594577422527, 0.0017332904613655451]
    - [-0.2438594577422527, -0.0017332904613655451]
    - [0.0018411262938823247, 0.0]
    - [2.8182500920769152e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.477630430077949e-06}
  stable: true
  collocation_multipliers:
  - [-0.2438594577422527, 0.0017332904613655451]
  - [-0.2438594577422527, -0.0017332904613655451]
  - [0.0018411262938823247, 0.0]
  - [2.8182500920769152e-06, 0.0]
  arclength: 1.8036164743416532
  newton_iterations: 6
- parameter: 6.382796936341824
  frequency_hz: 6.38279693634
  initial_state: [0.8737509777793231, -0.5614626378833161, 8.494103710319562, 53.25661292351753]
  metrics:
    stroke_amplitude_deg: 51.3144718672115
    mean_lift_N: 0.009116699110646076
    mean_lift_gf: 0.9296445891967263
    mean_drag_N: 0.0068871635746975395
    lift_to_drag: 1.3237233313492849
    lift_coefficient: 1.6123094887215723
    aero_power_W: 0.017489318288326613
    damping_power_W: 0.00039437953248121584
    input_power_W: 0.017883634169663553
    rotation_amplitude_deg: 65.5056101375838
    alpha_midstroke_deg: 25.04509753295548
    flip_phase_deg: -6.949027857625357
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.25919435050945916, 0.01404625014331505]
    - [-0.25919435050945916, -0.01404625014331505]
    - [0.0011953256860636437, 0.0]
    - [3.498466746674406e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5591839819470493e-06}
  stable: true
  collocation_multipliers:
  - [-0.25919435050945916, 0.01404625014331505]
  - [-0.25919435050945916, -0.01404625014331505]
  - [0.0011953256860636437, 0.0]
  - [3.498466746674406e-06, 0.0]
  arclength: 1.8261997164522732
  newton_iterations: 2
- parameter: 6.395837257988916
  frequency_hz: 6.39583725799
  initial_state: [0.8763007079489161, -0.5703659481004637, 8.644427898978538, 53.241962651538145]
  metrics:
    stroke_amplitude_deg: 51.494638021832216
    mean_lift_N: 0.009205631138542138
    mean_lift_gf: 0.9387131322665884
    mean_drag_N: 0.006941719636254933
    lift_to_drag: 1.3261312212125853
    lift_coefficient: 1.610079467764656
    aero_power_W: 0.0177164634707676
    damping_power_W: 0.0004001910347885691
    input_power_W: 0.01811658748324409
    rotation_amplitude_deg: 65.52899483674841
    alpha_midstroke_deg: 25.019187803638612
    flip_phase_deg: -7.066991444662069
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.27659601594893357, 0.03244172025730432]
    - [-0.27659601594893357, -0.03244172025730432]
    - [0.0007036573139554481, 0.0]
    - [5.09122865382495e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.699499816993296e-06}
  stable: true
  collocation_multipliers:
  - [-0.27659601594893357, 0.03244172025730432]
  - [-0.27659601594893357, -0.03244172025730432]
  - [0.0007036573139554481, 0.0]
  - [5.09122865382495e-06, 0.0]
  arclength: 1.8555579311960793
  newton_iterations: 2
- parameter: 6.414015491734335
  frequency_hz: 6.41401549173
  initial_state: [0.8800359030750814, -0.5820898470008322, 8.84776948000901, 53.258424467743666]
  metrics:
    stroke_amplitude_deg: 51.754214544087084
    mean_lift_N: 0.009329959310234538
    mean_lift_gf: 0.9513910775070527
    mean_drag_N: 0.007014480154164881
    lift_to_drag: 1.3300998941018929
    lift_coefficient: 1.6063525539666634
    aero_power_W: 0.018025801914914524
    damping_power_W: 0.0004084294645284102
    input_power_W: 0.018434158673425332
    rotation_amplitude_deg: 65.5595595181156
    alpha_midstroke_deg: 24.990677626116213
    flip_phase_deg: -7.218907817121621
    flip_duration: 0.23375
    floquet_multipliers:
    - [-0.29470027580972236, 0.05456471167450088]
    - [-0.29470027580972236, -0.05456471167450088]
    - [0.00036169912409396947, 0.0]
    - [8.115224838359086e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.944091991931571e-06}
  stable: true
  collocation_multipliers:
  - [-0.29470027580972236, 0.05456471167450088]
  - [-0.29470027580972236, -0.05456471167450088]
  - [0.00036169912409396947, 0.0]
  - [8.115224838359086e-06, 0.0]
  arclength: 1.8937236103630273
  newton_iterations: 2
- parameter: 6.439516624092859
  frequency_hz: 6.43951662409
  initial_state: [0.8855490733535004, -0.5974038762981824, 9.12431909938797, 53.3232122685373]
  metrics:
    stroke_amplitude_deg: 52.131245356495434
    mean_lift_N: 0.009505319811899764
    mean_lift_gf: 0.96927287217345
    mean_drag_N: 0.0071117136324711505
    lift_to_drag: 1.3365723513528052
    lift_coefficient: 1.6002084801508598
    aero_power_W: 0.018450498711972758
    damping_power_W: 0.00042014230227005445
    input_power_W: 0.0188705590829283
    rotation_amplitude_deg: 65.60112068688287
    alpha_midstroke_deg: 24.974572774283416
    flip_phase_deg: -7.412180360851998
    flip_duration: 0.22725
    floquet_multipliers:
    - [-0.3140384849019889, 0.08154069370848364]
    - [-0.3140384849019889, -0.08154069370848364]
    - [0.00013476203870550264, 0.0]
    - [1.7096200012859892e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.341753423968873e-06}
  stable: true
  collocation_multipliers:
  - [-0.3140384849019889, 0.08154069370848364]
  - [-0.3140384849019889, -0.08154069370848364]
  - [0.00013476203870550264, 0.0]
  - [1.7096200012859892e-05, 0.0]
  arclength: 1.9433389932800595
  newton_iterations: 2
- parameter: 6.475479427882959
  frequency_hz: 6.47547942788
  initial_state: [0.8937434563489824, -0.6171354364829948, 9.502245025501974, 53.449761961871886]
  metrics:
    stroke_amplitude_deg: 52.683164150124135
    mean_lift_N: 0.009754517496017284
    mean_lift_gf: 0.9946839640465688
    mean_drag_N: 0.007241609442090354
    lift_to_drag: 1.3470096080190643
    lift_coefficient: 1.590123315715724
    aero_power_W: 0.019038818479044456
    damping_power_W: 0.0004367966645230997
    input_power_W: 0.019475519031835507
    rotation_amplitude_deg: 65.65615290393906
    alpha_midstroke_deg: 24.957266154088476
    flip_phase_deg: -7.654329831365392
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.3325456858024183, 0.11473053727321189]
    - [-0.3325456858024183, -0.11473053727321189]
    - [1.8894019810946648e-05, 3.7786981406634935e-05]
    - [1.8894019810946648e-05, -3.7786981406634935e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.935002342782227e-06}
  stable: true
  collocation_multipliers:
  - [-0.3325456858024183, 0.11473053727321189]
  - [-0.3325456858024183, -0.11473053727321189]
  - [1.8894019810946648e-05, 3.7786981406634935e-05]
  - [1.8894019810946648e-05, -3.7786981406634935e-05]
  arclength: 2.0078389910722017
  newton_iterations: 2
- parameter: 6.526285060831479
  frequency_hz: 6.52628506083
  initial_state: [0.9059571743490019, -0.642029251866763, 10.0214340407986, 53.62066400680488]
  metrics:
    stroke_amplitude_deg: 53.49457798876079
    mean_lift_N: 0.010111054093291523
    mean_lift_gf: 1.0310405789226211
    mean_drag_N: 0.00741547762886352
    lift_to_drag: 1.3635067893585058
    lift_coefficient: 1.5738284606769057
    aero_power_W: 0.019862802889827877
    damping_power_W: 0.0004603591770535279
    input_power_W: 0.020323045877543314
    rotation_amplitude_deg: 65.73029571868881
    alpha_midstroke_deg: 24.9159121058119
    flip_phase_deg: -7.9526402100627696
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [-0.3490503918992225, 0.15517765681300894]
    - [-0.3490503918992225, -0.15517765681300894]
    - [-7.927757173589341e-06, 3.4845895093420434e-05]
    - [-7.927757173589341e-06, -3.4845895093420434e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.717122265588886e-06}
  stable: true
  collocation_multipliers:
  - [-0.3490503918992225, 0.15517765681300894]
  - [-0.3490503918992225, -0.15517765681300894]
  - [-7.927757173589341e-06, 3.4845895093420434e-05]
  - [-7.927757173589341e-06, -3.4845895093420434e-05]
  arclength: 2.0916889882019865
  newton_iterations: 2
- parameter: 6.598689496300021
  frequency_hz: 6.5986894963
  initial_state: [0.9240287038859949, -0.6720640086299324, 10.745841044739146, 53.61979027762019]
  metrics:
    stroke_amplitude_deg: 54.685118227385274
    mean_lift_N: 0.01062809145465596
    mean_lift_gf: 1.0837637169324856
    mean_drag_N: 0.00765417600197038
    lift_to_drag: 1.3885350234852214
    lift_coefficient: 1.5485105099934044
    aero_power_W: 0.021054255199970315
    damping_power_W: 0.0004929122227658394
    input_power_W: 0.021547025608630966
    rotation_amplitude_deg: 65.82495824206656
    alpha_midstroke_deg: 28.116100096988617
    flip_phase_deg: -8.312807871526584
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [-0.3544015237399231, 0.17990915830399581]
    - [-0.3544015237399231, -0.17990915830399581]
    - [-2.5938210090226684e-05, 1.5425935492979667e-05]
    - [-2.5938210090226684e-05, -1.5425935492979667e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.581609349000223e-06}
  stable: true
  collocation_multipliers:
  - [-0.3544015237399231, 0.17990915830399581]
  - [-0.3544015237399231, -0.17990915830399581]
  - [-2.5938210090226684e-05, 1.5425935492979667e-05]
  - [-2.5938210090226684e-05, -1.5425935492979667e-05]
  arclength: 2.2006939844707065
  newton_iterations: 3
- parameter: 6.625273343518007
  frequency_hz: 6.62527334352
  initial_state: [0.9294695874914098, -0.6792674403163714, 11.010257268092248, 53.09218776160102]
  metrics:
    stroke_amplitude_deg: 55.05968503972577
    mean_lift_N: 0.010817766303013822
    mean_lift_gf: 1.1031051687389497
    mean_drag_N: 0.007751606248907332
    lift_to_drag: 1.395551574170669
    lift_coefficient: 1.542322232024493
    aero_power_W: 0.02153546171399025
    damping_power_W: 0.0005014734017191791
    input_power_W: 0.02203678528630105
    rotation_amplitude_deg: 65.85408106158826
    alpha_midstroke_deg: 28.2712847433542
    flip_phase_deg: -8.413404077090638
    flip_duration: 0.19912500000000002
    floquet_multipliers:
    - [-0.26637417336644226, 0.028269831390512503]
    - [-0.26637417336644226, -0.028269831390512503]
    - [0.00012763329254454308, 0.0]
    - [1.459790017140201e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.799059229152226e-06}
  stable: true
  collocation_multipliers:
  - [-0.26637417336644226, 0.028269831390512503]
  - [-0.26637417336644226, -0.028269831390512503]
  - [0.00012763329254454308, 0.0]
  - [1.459790017140201e-05, 0.0]
  arclength: 2.2361206082580405
  newton_iterations: 4
- parameter: 6.632268285996871
  frequency_hz: 6.632268286
  initial_state: [0.9301009814799986, -0.6802721178789259, 11.08490604424256, 52.68222387477502]
  metrics:
    stroke_amplitude_deg: 55.11777582258779
    mean_lift_N: 0.010866689945008392
    mean_lift_gf: 1.108093991832929
    mean_drag_N: 0.0077845975598718024
    lift_to_drag: 1.3959218651230245
    lift_coefficient: 1.5427739852217384
    aero_power_W: 0.021687280833741863
    damping_power_W: 0.0005020933764619512
    input_power_W: 0.022189222753685102
    rotation_amplitude_deg: 65.86017628816735
    alpha_midstroke_deg: 28.298975260668872
    flip_phase_deg: -8.439192477873641
    flip_duration: 0.200625
    floquet_multipliers:
    - [-0.15827031911729494, 0.03365592757280075]
    - [-0.15827031911729494, -0.03365592757280075]
    - [0.001843722304262695, 0.0]
    - [2.748648603208782e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.825679312613391e-06}
  stable: true
  collocation_multipliers:
  - [-0.15827031911729494, 0.03365592757280075]
  - [-0.15827031911729494, -0.03365592757280075]
  - [0.001843722304262695, 0.0]
  - [2.748648603208782e-06, 0.0]
  arclength: 2.247634260988924
  newton_iterations: 4
- parameter: 6.636092458896311
  frequency_hz: 6.6360924589
  initial_state: [0.9303083008694257, -0.6810509906534672, 11.12944357548995, 52.41586600827426]
  metrics:
    stroke_amplitude_deg: 55.143413507139385
    mean_lift_N: 0.010893636754222011
    mean_lift_gf: 1.1108418016572439
    mean_drag_N: 0.007804349843238171
    lift_to_drag: 1.395841674583624
    lift_coefficient: 1.5433815752509337
    aero_power_W: 0.02177656109854622
    damping_power_W: 0.0005022849790500272
    input_power_W: 0.022278693985815376
    rotation_amplitude_deg: 65.86333178815373
    alpha_midstroke_deg: 28.310317799404558
    flip_phase_deg: -8.458584009716818
    flip_duration: 0.20174999999999998
    floquet_multipliers:
    - [-0.1342148725266175, 0.033308561612338944]
    - [-0.1342148725266175, -0.033308561612338944]
    - [0.0029006879222921752, 0.0]
    - [2.333137593672921e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.826781721034642e-06}
  stable: true
  collocation_multipliers:
  - [-0.1342148725266175, 0.033308561612338944]
  - [-0.1342148725266175, -0.033308561612338944]
  - [0.0029006879222921752, 0.0]
  - [2.333137593672921e-06, 0.0]
  arclength: 2.255118135263998
  newton_iterations: 4
- parameter: 6.640840778188043
  frequency_hz: 6.64084077819
  initial_state: [0.9305806844208107, -0.6824934189056283, 11.188253606653227, 52.09567197858027]
  metrics:
    stroke_amplitude_deg: 55.1771601494743
    mean_lift_N: 0.010927700833427664
    mean_lift_gf: 1.1143153710418607
    mean_drag_N: 0.007829345118529639
    lift_to_drag: 1.3957362548197263
    lift_coefficient: 1.5441039846648967
    aero_power_W: 0.021889783282944688
    damping_power_W: 0.0005027193768761247
    input_power_W: 0.02239235001889131
    rotation_amplitude_deg: 65.86636385592169
    alpha_midstroke_deg: 28.322654527341697
    flip_phase_deg: -8.489121459942599
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15184855984154583, 0.018272562003810805]
    - [-0.15184855984154583, -0.018272562003810805]
    - [0.0019262697144653842, 0.0]
    - [2.8623396683857443e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.816655213651637e-06}
  stable: true
  collocation_multipliers:
  - [-0.15184855984154583, 0.018272562003810805]
  - [-0.15184855984154583, -0.018272562003810805]
  - [0.0019262697144653842, 0.0]
  - [2.8623396683857443e-06, 0.0]
  arclength: 2.264847171821595
  newton_iterations: 4
- parameter: 6.647007385538166
  frequency_hz: 6.64700738554
  initial_state: [0.9310678127126484, -0.685052320708759, 11.268256663511854, 51.731935013060486]
  metrics:
    stroke_amplitude_deg: 55.22925587185948
    mean_lift_N: 0.010973029391273457
    mean_lift_gf: 1.118937597576487
    mean_drag_N: 0.007861417108732234
    lift_to_drag: 1.3958080635468297
    lift_coefficient: 1.544715154841892
    aero_power_W: 0.022036709863315157
    damping_power_W: 0.0005037623822858982
    input_power_W: 0.022540319387747983
    rotation_amplitude_deg: 65.8716255757597
    alpha_midstroke_deg: 28.337777105929092
    flip_phase_deg: -8.536235555718791
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.1863186206022685, 0.009810316236278541]
    - [-0.1863186206022685, -0.009810316236278541]
    - [0.0008355075087483998, 0.0]
    - [4.389948584888246e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.7815300414791795e-06}
  stable: true
  collocation_multipliers:
  - [-0.1863186206022685, 0.009810316236278541]
  - [-0.1863186206022685, -0.009810316236278541]
  - [0.0008355075087483998, 0.0]
  - [4.389948584888246e-06, 0.0]
  arclength: 2.2774949193464704
  newton_iterations: 5
- parameter: 6.655174809005272
  frequency_hz: 6.65517480901
  initial_state: [0.9319387721037856, -0.6892132196187462, 11.377525414338699, 51.3356944821975]
  metrics:
    stroke_amplitude_deg: 55.311359420822
    mean_lift_N: 0.011034481892868818
    mean_lift_gf: 1.1252040087969712
    mean_drag_N: 0.007902733999437602
    lift_to_drag: 1.3962866387321256
    lift_coefficient: 1.5449588541491732
    aero_power_W: 0.02222893896693188
    damping_power_W: 0.000505815953059142
    input_power_W: 0.022734603291826378
    rotation_amplitude_deg: 65.88036546274957
    alpha_midstroke_deg: 28.35876431722256
    flip_phase_deg: -8.605368446733857
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.21543110628993606, 0.04321561235230884]
    - [-0.21543110628993606, -0.04321561235230884]
    - [0.00033735911806153567, 0.0]
    - [7.515144585671013e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.669488035310417e-06}
  stable: true
  collocation_multipliers:
  - [-0.21543110628993606, 0.04321561235230884]
  - [-0.21543110628993606, -0.04321561235230884]
  - [0.00033735911806153567, 0.0]
  - [7.515144585671013e-06, 0.0]
  arclength: 2.2939369911288088
  newton_iterations: 5
- parameter: 6.666104161988313
  frequency_hz: 6.66610416199
  initial_state: [0.9333946462658519, -0.6955706322110098, 11.5273840220743, 50.91300967471034]
  metrics:
    stroke_amplitude_deg: 55.43806120822583
    mean_lift_N: 0.01111886954532641
    mean_lift_gf: 1.1338091545355866
    mean_drag_N: 0.007956580240058206
    lift_to_drag: 1.3974432746052559
    lift_coefficient: 1.544589035855427
    aero_power_W: 0.022483610827609527
    damping_power_W: 0.0005093807198278527
    input_power_W: 0.022992839165117074
    rotation_amplitude_deg: 65.89369525047469
    alpha_midstroke_deg: 28.379165269785712
    flip_phase_deg: -8.702908518527169
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-0.23683610110849718, 0.07943722487272276]
    - [-0.23683610110849718, -0.07943722487272276]
    - [8.95140969953729e-05, 0.0]
    - [2.1351490832687956e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.6273816474672965e-06}
  stable: true
  collocation_multipliers:
  - [-0.23683610110849718, 0.07943722487272276]
  - [-0.23683610110849718, -0.07943722487272276]
  - [8.95140969953729e-05, 0.0]
  - [2.1351490832687956e-05, 0.0]
  arclength: 2.3153116844458483
  newton_iterations: 6
- parameter: 6.676807086782937
  frequency_hz: 6.67680708678
  initial_state: [0.935052137732572, -0.702282180709221, 11.67643988648873, 50.58467257405794]
  metrics:
    stroke_amplitude_deg: 55.5752668340149
    mean_lift_N: 0.01120321108204245
    mean_lift_gf: 1.1424095977772686
    mean_drag_N: 0.008008056541389735
    lift_to_drag: 1.3989925051276202
    lift_coefficient: 1.543669488145903
    aero_power_W: 0.02273081031577921
    damping_power_W: 0.0005134716902398642
    input_power_W: 0.023244132762030356
    rotation_amplitude_deg: 65.90612590345675
    alpha_midstroke_deg: 28.38990001233493
    flip_phase_deg: -8.799756312300383
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.2469225582183421, 0.10536129620761216]
    - [-0.2469225582183421, -0.10536129620761216]
    - [1.1016900647613413e-05, 3.851806494641339e-05]
    - [1.1016900647613413e-05, -3.851806494641339e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.42071658447878e-06}
  stable: true
  collocation_multipliers:
  - [-0.2469225582183421, 0.10536129620761216]
  - [-0.2469225582183421, -0.10536129620761216]
  - [1.1016900647613413e-05, 3.851806494641339e-05]
  - [1.1016900647613413e-05, -3.851806494641339e-05]
  arclength: 2.336686377762888
  newton_iterations: 4
- parameter: 6.691271403468687
  frequency_hz: 6.69127140347
  initial_state: [0.9375655655979871, -0.7116336995811812, 11.875378823693001, 50.24773734239018]
  metrics:
    stroke_amplitude_deg: 55.775000112762726
    mean_lift_N: 0.011318151678636524
    mean_lift_gf: 1.1541302767649018
    mean_drag_N: 0.008073590278533408
    lift_to_drag: 1.401873427826771
    lift_coefficient: 1.5416707409946746
    aero_power_W: 0.02305418779664245
    damping_power_W: 0.0005194982898087954
    input_power_W: 0.02357495515642378
    rotation_amplitude_deg: 65.92475792048796
    alpha_midstroke_deg: 28.378075768303045
    flip_phase_deg: -8.929280926351417
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.2553334826209814, 0.1339895516777602]
    - [-0.2553334826209814, -0.1339895516777602]
    - [-1.771531819586521e-05, 3.105504230264829e-05]
    - [-1.771531819586521e-05, -3.105504230264829e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3831278325332555e-05}
  stable: true
  collocation_multipliers:
  - [-0.2553334826209814, 0.1339895516777602]
  - [-0.2553334826209814, -0.1339895516777602]
  - [-1.771531819586521e-05, 3.105504230264829e-05]
  - [-1.771531819586521e-05, -3.105504230264829e-05]
  arclength: 2.3644734790750395
  newton_iterations: 6
- parameter: 6.705275834831008
  frequency_hz: 6.70527583483
  initial_state: [0.9402119829799781, -0.7209764024165212, 12.074394462425948, 49.98597802469317]
  metrics:
    stroke_amplitude_deg: 55.98187398866296
    mean_lift_N: 0.01143295854959287
    mean_lift_gf: 1.1658373195324467
    mean_drag_N: 0.008138205808837092
    lift_to_drag: 1.4048500146282956
    lift_coefficient: 1.5393700730757673
    aero_power_W: 0.023375605249004085
    damping_power_W: 0.0005259782559521763
    input_power_W: 0.023902881027770172
    rotation_amplitude_deg: 65.94466056255995
    alpha_midstroke_deg: 28.35178396258305
    flip_phase_deg: -9.050765734660875
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.2589679204874129, 0.15651242760120404]
    - [-0.2589679204874129, -0.15651242760120404]
    - [-2.924499537826458e-05, 1.6491137414167662e-05]
    - [-2.924499537826458e-05, -1.6491137414167662e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.428311392267905e-05}
  stable: true
  collocation_multipliers:
  - [-0.2589679204874129, 0.15651242760120404]
  - [-0.2589679204874129, -0.15651242760120404]
  - [-2.924499537826458e-05, 1.6491137414167662e-05]
  - [-2.924499537826458e-05, -1.6491137414167662e-05]
  arclength: 2.392260580387191
  newton_iterations: 2
- parameter: 6.724391234373029
  frequency_hz: 6.72439123437
  initial_state: [0.9441005908577593, -0.7337643544246124, 12.348036356911061, 49.71781169262459]
  metrics:
    stroke_amplitude_deg: 56.28006568527886
    mean_lift_N: 0.011592679069572311
    mean_lift_gf: 1.182124279909277
    mean_drag_N: 0.00822472141859095
    lift_to_drag: 1.4094920033848828
    lift_coefficient: 1.5356111125274459
    aero_power_W: 0.02381470900426839
    damping_power_W: 0.0005353817496565334
    input_power_W: 0.02435142775752142
    rotation_amplitude_deg: 65.97069376177816
    alpha_midstroke_deg: 28.28650015137873
    flip_phase_deg: -9.20874004778401
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.26166229963472476, 0.18246725796845772]
    - [-0.26166229963472476, -0.18246725796845772]
    - [-3.059490111867741e-05, 3.424697820505523e-06]
    - [-3.059490111867741e-05, -3.424697820505523e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4904525919700105e-05}
  stable: true
  collocation_multipliers:
  - [-0.26166229963472476, 0.18246725796845772]
  - [-0.26166229963472476, -0.18246725796845772]
  - [-3.059490111867741e-05, 3.424697820505523e-06]
  - [-3.059490111867741e-05, -3.424697820505523e-06]
  arclength: 2.428383812092988
  newton_iterations: 2
- parameter: 6.7505737455702155
  frequency_hz: 6.75057374557
  initial_state: [0.9498440366276533, -0.7510042921681557, 12.725370959308094, 49.472685980915685]
  metrics:
    stroke_amplitude_deg: 56.712318866504404
    mean_lift_N: 0.011816370025872646
    mean_lift_gf: 1.2049344093928758
    mean_drag_N: 0.00834058067440772
    lift_to_drag: 1.4167322980437147
    lift_coefficient: 1.5295387042916262
    aero_power_W: 0.02441856158832681
    damping_power_W: 0.0005489823723993474
    input_power_W: 0.024968934447215065
    rotation_amplitude_deg: 66.00575973146998
    alpha_midstroke_deg: 28.1310298062591
    flip_phase_deg: -9.408670007720398
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.26185787281941275, 0.2125851527818395]
    - [-0.26185787281941275, -0.2125851527818395]
    - [-1.591175939057121e-05, 2.2868034269554617e-05]
    - [-1.591175939057121e-05, -2.2868034269554617e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.568865951601285e-05}
  stable: true
  collocation_multipliers:
  - [-0.26185787281941275, 0.2125851527818395]
  - [-0.26185787281941275, -0.2125851527818395]
  - [-1.591175939057121e-05, 2.2868034269554617e-05]
  - [-1.591175939057121e-05, -2.2868034269554617e-05]
  arclength: 2.4753440133105244
  newton_iterations: 2
- parameter: 6.786570146429326
  frequency_hz: 6.78657014643
  initial_state: [0.9583684364759808, -0.7736697060421143, 13.247358561517121, 49.29055505727319]
  metrics:
    stroke_amplitude_deg: 57.34242399123322
    mean_lift_N: 0.012131996737437156
    mean_lift_gf: 1.2371193768959996
    mean_drag_N: 0.008496012850483053
    lift_to_drag: 1.4279635578408258
    lift_coefficient: 1.5198197229934225
    aero_power_W: 0.02525634299399433
    damping_power_W: 0.0005685145895412714
    input_power_W: 0.025826318316100393
    rotation_amplitude_deg: 66.05254395101726
    alpha_midstroke_deg: 27.79912061749834
    flip_phase_deg: -9.651427836492386
    flip_duration: 0.192
    floquet_multipliers:
    - [-0.25862693871728465, 0.24713014832398442]
    - [-0.25862693871728465, -0.24713014832398442]
    - [3.170646477847603e-05, 0.0]
    - [1.8346041761614132e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.655984515153961e-05}
  stable: true
  collocation_multipliers:
  - [-0.25862693871728465, 0.24713014832398442]
  - [-0.25862693871728465, -0.24713014832398442]
  - [3.170646477847603e-05, 0.0]
  - [1.8346041761614132e-05, 0.0]
  arclength: 2.5363922748933216
  newton_iterations: 2
- parameter: 6.836518432016177
  frequency_hz: 6.83651843202
  initial_state: [0.9710615525374093, -0.8019719355959914, 13.973305456209898, 49.17835323789038]
  metrics:
    stroke_amplitude_deg: 58.26549830276982
    mean_lift_N: 0.012582774111581227
    mean_lift_gf: 1.2830858765818325
    mean_drag_N: 0.00870634412960182
    lift_to_drag: 1.4452419895509796
    lift_coefficient: 1.5045134104842202
    aero_power_W: 0.026439578281098892
    damping_power_W: 0.0005960765635002208
    input_power_W: 0.027037204035001365
    rotation_amplitude_deg: 66.11840051671366
    alpha_midstroke_deg: 27.072577735275384
    flip_phase_deg: -9.925078912716904
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.25111549811796663, 0.28054571910595394]
    - [-0.25111549811796663, -0.28054571910595394]
    - [0.00021672437891761545, 0.0]
    - [2.1071123575670584e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.729846918513725e-05}
  stable: true
  collocation_multipliers:
  - [-0.25111549811796663, 0.28054571910595394]
  - [-0.25111549811796663, -0.28054571910595394]
  - [0.00021672437891761545, 0.0]
  - [2.1071123575670584e-06, 0.0]
  arclength: 2.615755014950958
  newton_iterations: 2
- parameter: 6.8725780771542775
  frequency_hz: 6.87257807715
  initial_state: [0.9799024798162748, -0.8163840550371929, 14.48004446034323, 48.879614687022375]
  metrics:
    stroke_amplitude_deg: 58.910732249687264
    mean_lift_N: 0.012912044487772516
    mean_lift_gf: 1.3166621106873924
    mean_drag_N: 0.008860601742573753
    lift_to_drag: 1.4572423931133522
    lift_coefficient: 1.4944430789886987
    aero_power_W: 0.02731920835837494
    damping_power_W: 0.0006133678669447206
    input_power_W: 0.027934177247624804
    rotation_amplitude_deg: 66.16028105805239
    alpha_midstroke_deg: 26.403620656027073
    flip_phase_deg: -10.049124579195237
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [-0.25816479625868616, 0.22383682584437223]
    - [-0.25816479625868616, -0.22383682584437223]
    - [0.0007018301460009288, 0.0]
    - [6.994627418258919e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.731410275492114e-05}
  stable: true
  collocation_multipliers:
  - [-0.25816479625868616, 0.22383682584437223]
  - [-0.25816479625868616, -0.22383682584437223]
  - [0.0007018301460009288, 0.0]
  - [6.994627418258919e-07, 0.0]
  arclength: 2.6673407959884217
  newton_iterations: 3
- parameter: 6.885366772869037
  frequency_hz: 6.88536677287
  initial_state: [0.9816529183541621, -0.8158290843980399, 14.634065681722879, 48.29367035214472]
  metrics:
    stroke_amplitude_deg: 59.059111923547015
    mean_lift_N: 0.013022808811414984
    mean_lift_gf: 1.3279569283511683
    mean_drag_N: 0.0089245678717703
    lift_to_drag: 1.459208893755855
    lift_coefficient: 1.4941329823918266
    aero_power_W: 0.027651052206217885
    damping_power_W: 0.0006153103757879273
    input_power_W: 0.02826797288738371
    rotation_amplitude_deg: 66.16898053242221
    alpha_midstroke_deg: 26.16601392757909
    flip_phase_deg: -10.046700649403114
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [-0.22041314617602953, 0.05520280368013718]
    - [-0.22041314617602953, -0.05520280368013718]
    - [0.0011910860669170351, 0.0]
    - [9.349421157983211e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.696571821095984e-05}
  stable: true
  collocation_multipliers:
  - [-0.22041314617602953, 0.05520280368013718]
  - [-0.22041314617602953, -0.05520280368013718]
  - [0.0011910860669170351, 0.0]
  - [9.349421157983211e-07, 0.0]
  arclength: 2.6841061748255974
  newton_iterations: 4
- parameter: 6.898469459036257
  frequency_hz: 6.89846945904
  initial_state: [0.9823953345148055, -0.8147160624225611, 14.795151852043661, 47.281236959639436]
  metrics:
    stroke_amplitude_deg: 59.15887071226471
    mean_lift_N: 0.013133160864133799
    mean_lift_gf: 1.3392097060804453
    mean_drag_N: 0.008998544309979928
    lift_to_drag: 1.4594761565566035
    lift_coefficient: 1.4960172212696474
    aero_power_W: 0.028019876189314345
    damping_power_W: 0.0006155323930652623
    input_power_W: 0.028637027387646258
    rotation_amplitude_deg: 66.17613589273137
    alpha_midstroke_deg: 25.93056791470579
    flip_phase_deg: -10.06720481869205
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.19032776240576194, 0.0691254747650889]
    - [-0.19032776240576194, -0.0691254747650889]
    - [9.279929549151742e-05, 0.0]
    - [1.5103892186429012e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.652839747428607e-05}
  stable: true
  collocation_multipliers:
  - [-0.19032776240576194, 0.0691254747650889]
  - [-0.19032776240576194, -0.0691254747650889]
  - [9.279929549151742e-05, 0.0]
  - [1.5103892186429012e-05, 0.0]
  arclength: 2.7059011673139257
  newton_iterations: 7
- parameter: 6.905744540196307
  frequency_hz: 6.9057445402
  initial_state: [0.9830297323529004, -0.8161674709395673, 14.897700256935071, 46.78155668602274]
  metrics:
    stroke_amplitude_deg: 59.230955456935654
    mean_lift_N: 0.013196996783785843
    mean_lift_gf: 1.3457191583044
    mean_drag_N: 0.00903910024273826
    lift_to_drag: 1.459990090760185
    lift_coefficient: 1.496474041962341
    aero_power_W: 0.028230256709845008
    damping_power_W: 0.0006168085408636022
    input_power_W: 0.028848691932631218
    rotation_amplitude_deg: 66.18188442869084
    alpha_midstroke_deg: 25.79860494577544
    flip_phase_deg: -10.103853851240501
    flip_duration: 0.18675
    floquet_multipliers:
    - [-0.19920053019667572, 0.10902072390056093]
    - [-0.19920053019667572, -0.10902072390056093]
    - [0.00043899543958758467, 0.0]
    - [2.4815418551840465e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6386678689162614e-05}
  stable: true
  collocation_multipliers:
  - [-0.19920053019667572, 0.10902072390056093]
  - [-0.19920053019667572, -0.10902072390056093]
  - [0.00043899543958758467, 0.0]
  - [2.4815418551840465e-06, 0.0]
  arclength: 2.718978162806923
  newton_iterations: 4
- parameter: 6.915357916371277
  frequency_hz: 6.91535791637
  initial_state: [0.9841357754341801, -0.8195610673098592, 15.042521793490698, 46.21349930508525]
  metrics:
    stroke_amplitude_deg: 59.34377817752195
    mean_lift_N: 0.013283934347687027
    mean_lift_gf: 1.3545843226470842
    mean_drag_N: 0.009091619279857178
    lift_to_drag: 1.461118634511905
    lift_coefficient: 1.496440939445839
    aero_power_W: 0.028510563846230918
    damping_power_W: 0.0006195028473901864
    input_power_W: 0.02913170663537946
    rotation_amplitude_deg: 66.18909403472445
    alpha_midstroke_deg: 25.63644722163182
    flip_phase_deg: -10.16630110143333
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.20392835574869606, 0.14691196846552382]
    - [-0.20392835574869606, -0.14691196846552382]
    - [0.0005827867903373168, 0.0]
    - [1.4951247271205609e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.629405028970031e-05}
  stable: true
  collocation_multipliers:
  - [-0.20392835574869606, 0.14691196846552382]
  - [-0.20392835574869606, -0.14691196846552382]
  - [0.0005827867903373168, 0.0]
  - [1.4951247271205609e-06, 0.0]
  arclength: 2.7359782569478193
  newton_iterations: 4
- parameter: 6.9280771057254205
  frequency_hz: 6.92807710573
  initial_state: [0.9859274869006068, -0.8255907391346403, 15.244557241217386, 45.580800773115236]
  metrics:
    stroke_amplitude_deg: 59.5143986047185
    mean_lift_N: 0.013402459789120443
    mean_lift_gf: 1.366670554075086
    mean_drag_N: 0.009159851978982888
    lift_to_drag: 1.4631742761643027
    lift_coefficient: 1.4956416829849348
    aero_power_W: 0.02888470168305009
    damping_power_W: 0.0006242260935136338
    input_power_W: 0.02951058633599664
    rotation_amplitude_deg: 66.20469703343146
    alpha_midstroke_deg: 25.38553488650869
    flip_phase_deg: -10.261148979777053
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.20408193798648433, 0.1797184699787394]
    - [-0.20408193798648433, -0.1797184699787394]
    - [0.0005589551987248699, 0.0]
    - [1.241690143063183e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.620218500676939e-05}
  stable: true
  collocation_multipliers:
  - [-0.20408193798648433, 0.1797184699787394]
  - [-0.20408193798648433, -0.1797184699787394]
  - [0.0005589551987248699, 0.0]
  - [1.241690143063183e-06, 0.0]
  arclength: 2.758078379330984
  newton_iterations: 4
- parameter: 6.94496196448505
  frequency_hz: 6.94496196449
  initial_state: [0.9887090824824248, -0.8351411073078359, 15.524651903757526, 44.89153145999071]
  metrics:
    stroke_amplitude_deg: 59.76702387044503
    mean_lift_N: 0.013564679319031268
    mean_lift_gf: 1.3832123425462588
    mean_drag_N: 0.009248991487748817
    lift_to_drag: 1.4666117205318003
    lift_coefficient: 1.493685269974326
    aero_power_W: 0.02938677282899442
    damping_power_W: 0.0006318218239756812
    input_power_W: 0.03002029019688389
    rotation_amplitude_deg: 66.22463270442326
    alpha_midstroke_deg: 25.15707540639891
    flip_phase_deg: -10.395651914160771
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.20072046517385284, 0.2120362267004045]
    - [-0.20072046517385284, -0.2120362267004045]
    - [0.00040626158013205713, 0.0]
    - [1.4097933042567394e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.64799308290441e-05}
  stable: true
  collocation_multipliers:
  - [-0.20072046517385284, 0.2120362267004045]
  - [-0.20072046517385284, -0.2120362267004045]
  - [0.00040626158013205713, 0.0]
  - [1.4097933042567394e-06, 0.0]
  arclength: 2.786808538429099
  newton_iterations: 4
- parameter: 6.967447310452507
  frequency_hz: 6.96744731045
  initial_state: [0.9928544806173549, -0.8492576591574508, 15.917834315102557, 44.14098629748594]
  metrics:
    stroke_amplitude_deg: 60.13496846352534
    mean_lift_N: 0.013789343648295834
    mean_lift_gf: 1.4061217284491476
    mean_drag_N: 0.009369584237080494
    lift_to_drag: 1.4717135039700022
    lift_coefficient: 1.4902344699850476
    aero_power_W: 0.03007889921813368
    damping_power_W: 0.0006435929174628408
    input_power_W: 0.030721524116363075
    rotation_amplitude_deg: 66.25202282376824
    alpha_midstroke_deg: 25.08615410315367
    flip_phase_deg: -10.574747264030906
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [-0.19352380108806513, 0.24192754858988819]
    - [-0.19352380108806513, -0.24192754858988819]
    - [0.00020024224802762182, 0.0]
    - [2.3573948501358864e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.150947947046198e-05}
  stable: true
  collocation_multipliers:
  - [-0.19352380108806513, 0.24192754858988819]
  - [-0.19352380108806513, -0.24192754858988819]
  - [0.00020024224802762182, 0.0]
  - [2.3573948501358864e-06, 0.0]
  arclength: 2.8241577452566475
  newton_iterations: 6
- parameter: 6.987976344622599
  frequency_hz: 6.98797634462
  initial_state: [0.9970638289395495, -0.8628489142280642, 16.281739277169773, 43.61815074505234]
  metrics:
    stroke_amplitude_deg: 60.49576058328552
    mean_lift_N: 0.013998918059497547
    mean_lift_gf: 1.4274923709419165
    mean_drag_N: 0.009475394523882318
    lift_to_drag: 1.4773968539477575
    lift_coefficient: 1.4861214675840848
    aero_power_W: 0.030708532112164018
    damping_power_W: 0.0006551905816803923
    input_power_W: 0.03136271533253002
    rotation_amplitude_deg: 66.27823276447037
    alpha_midstroke_deg: 25.01565286403936
    flip_phase_deg: -10.734168227783895
    flip_duration: 0.1835
    floquet_multipliers:
    - [-0.18588370157204404, 0.2640776796864779]
    - [-0.18588370157204404, -0.2640776796864779]
    - [4.805347208606033e-05, 0.0]
    - [8.44014530367083e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2119709779991734e-05}
  stable: true
  collocation_multipliers:
  - [-0.18588370157204404, 0.2640776796864779]
  - [-0.18588370157204404, -0.2640776796864779]
  - [4.805347208606033e-05, 0.0]
  - [8.44014530367083e-06, 0.0]
  arclength: 2.8615069520841963
  newton_iterations: 2
- parameter: 7.015860784929652
  frequency_hz: 7.01586078493
  initial_state: [1.0032501292950555, -0.8815816222230742, 16.78784155806941, 43.08385121771386]
  metrics:
    stroke_amplitude_deg: 61.016046313852286
    mean_lift_N: 0.014291717827204758
    mean_lift_gf: 1.457349637970638
    mean_drag_N: 0.009617837167770047
    lift_to_drag: 1.4859596370686299
    lift_coefficient: 1.479608959818683
    aero_power_W: 0.031579162180909115
    damping_power_W: 0.0006719759490463076
    input_power_W: 0.03225007661261801
    rotation_amplitude_deg: 66.3175280468125
    alpha_midstroke_deg: 24.98708343933782
    flip_phase_deg: -10.935037209931915
    flip_duration: 0.1795
    floquet_multipliers:
    - [-0.17479730307674007, 0.288608447979182]
    - [-0.17479730307674007, -0.288608447979182]
    - [-1.7104281751096582e-05, 6.6858115646857185e-06]
    - [-1.7104281751096582e-05, -6.6858115646857185e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2915188083608434e-05}
  stable: true
  collocation_multipliers:
  - [-0.17479730307674007, 0.288608447979182]
  - [-0.17479730307674007, -0.288608447979182]
  - [-1.7104281751096582e-05, 6.6858115646857185e-06]
  - [-1.7104281751096582e-05, -6.6858115646857185e-06]
  arclength: 2.9100609209600097
  newton_iterations: 2
- parameter: 7.054071884896659
  frequency_hz: 7.0540718849
  initial_state: [1.0123833892298106, -0.9062854017744719, 17.49575429348924, 42.60201644132435]
  metrics:
    stroke_amplitude_deg: 61.77069214191083
    mean_lift_N: 0.014705938921874884
    mean_lift_gf: 1.4995884345698973
    mean_drag_N: 0.009811659803534056
    lift_to_drag: 1.498822749294463
    lift_coefficient: 1.4694696870069706
    aero_power_W: 0.032800862104186486
    damping_power_W: 0.0006959026964168612
    input_power_W: 0.03349562835495487
    rotation_amplitude_deg: 66.3665391114219
    alpha_midstroke_deg: 24.965775835710765
    flip_phase_deg: -11.168786542292322
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.16130145800769385, 0.3122516451121439]
    - [-0.16130145800769385, -0.3122516451121439]
    - [8.357989249065806e-05, 0.0]
    - [3.2042415240299066e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.392817822175444e-05}
  stable: true
  collocation_multipliers:
  - [-0.16130145800769385, 0.3122516451121439]
  - [-0.16130145800769385, -0.3122516451121439]
  - [8.357989249065806e-05, 0.0]
  - [3.2042415240299066e-06, 0.0]
  arclength: 2.973181080498567
  newton_iterations: 2
- parameter: 7.080884475765251
  frequency_hz: 7.08088447577
  initial_state: [1.0188436135499424, -0.9205030006646951, 17.98780646493574, 42.34051744865072]
  metrics:
    stroke_amplitude_deg: 62.301814293050214
    mean_lift_N: 0.015001981316890874
    mean_lift_gf: 1.5297763575625594
    mean_drag_N: 0.00994899157558171
    lift_to_drag: 1.5078896391580994
    lift_coefficient: 1.4624626574904163
    aero_power_W: 0.0336748068083463
    damping_power_W: 0.0007116737788025033
    input_power_W: 0.03438529211402929
    rotation_amplitude_deg: 66.40029175816922
    alpha_midstroke_deg: 24.96545529214152
    flip_phase_deg: -11.281820975046728
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.165511725961287, 0.30373725901410986]
    - [-0.165511725961287, -0.30373725901410986]
    - [0.0007929101846384426, 0.0]
    - [3.1097132089499646e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4563414949986e-05}
  stable: true
  collocation_multipliers:
  - [-0.165511725961287, 0.30373725901410986]
  - [-0.165511725961287, -0.30373725901410986]
  - [0.0007929101846384426, 0.0]
  - [3.1097132089499646e-07, 0.0]
  arclength: 3.01420918419863
  newton_iterations: 2
- parameter: 7.102496688367269
  frequency_hz: 7.10249668837
  initial_state: [1.0222814434972323, -0.9208551355292962, 18.32300449124196, 41.70110827798047]
  metrics:
    stroke_amplitude_deg: 62.613635370779086
    mean_lift_N: 0.015229233685088618
    mean_lift_gf: 1.5529496499914464
    mean_drag_N: 0.01007073380703169
    lift_to_drag: 1.5122268125541267
    lift_coefficient: 1.460934356752073
    aero_power_W: 0.03437728200544773
    damping_power_W: 0.0007173620251117442
    input_power_W: 0.03509341793017791
    rotation_amplitude_deg: 66.41752409411782
    alpha_midstroke_deg: 24.967316729512056
    flip_phase_deg: -11.264451460099757
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.21441739570853946, 0.12405502638260081]
    - [-0.21441739570853946, -0.12405502638260081]
    - [0.0083325454559386, 0.0]
    - [5.3637113294054686e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.493818652838713e-05}
  stable: true
  collocation_multipliers:
  - [-0.21441739570853946, 0.12405502638260081]
  - [-0.21441739570853946, -0.12405502638260081]
  - [0.0083325454559386, 0.0]
  - [5.3637113294054686e-08, 0.0]
  arclength: 3.0408774516036705
  newton_iterations: 4
- parameter: 7.113249610423787
  frequency_hz: 7.11324961042
  initial_state: [1.02283006850326, -0.9174225451697262, 18.467900592026098, 40.913574260916455]
  metrics:
    stroke_amplitude_deg: 62.701891765319296
    mean_lift_N: 0.015334489794381468
    mean_lift_gf: 1.563682786107536
    mean_drag_N: 0.010138007696507752
    lift_to_drag: 1.5125742900810535
    lift_coefficient: 1.4624617508725817
    aero_power_W: 0.03473578465100235
    damping_power_W: 0.0007171738738683587
    input_power_W: 0.035451716450830686
    rotation_amplitude_deg: 66.4193416433469
    alpha_midstroke_deg: 24.927009652506918
    flip_phase_deg: -11.249725609957572
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [-0.1845746322651723, 0.12532903054193847]
    - [-0.1845746322651723, -0.12532903054193847]
    - [0.0009587246824442151, 0.0]
    - [5.657129836773349e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.503565311831735e-05}
  stable: true
  collocation_multipliers:
  - [-0.1845746322651723, 0.12532903054193847]
  - [-0.1845746322651723, -0.12532903054193847]
  - [0.0009587246824442151, 0.0]
  - [5.657129836773349e-07, 0.0]
  arclength: 3.058211825416947
  newton_iterations: 7
- parameter: 7.119414093237555
  frequency_hz: 7.11941409324
  initial_state: [1.0232806953826468, -0.9171627343154491, 18.561983147476017, 40.45352776797117]
  metrics:
    stroke_amplitude_deg: 62.7648103299954
    mean_lift_N: 0.01539671402122554
    mean_lift_gf: 1.5700278914028276
    mean_drag_N: 0.010176014328722676
    lift_to_drag: 1.5130397347974431
    lift_coefficient: 1.4629169268217548
    aero_power_W: 0.034948698788078054
    damping_power_W: 0.000718018958269041
    input_power_W: 0.035665466434987705
    rotation_amplitude_deg: 66.423659360623
    alpha_midstroke_deg: 24.959326214059924
    flip_phase_deg: -11.264593331194561
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [-0.17538014625721093, 0.15737531267147262]
    - [-0.17538014625721093, -0.15737531267147262]
    - [-1.724892619186561e-05, 1.3541888766984128e-05]
    - [-1.724892619186561e-05, -1.3541888766984128e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.508467670459304e-05}
  stable: true
  collocation_multipliers:
  - [-0.17538014625721093, 0.15737531267147262]
  - [-0.17538014625721093, -0.15737531267147262]
  - [-1.724892619186561e-05, 1.3541888766984128e-05]
  - [-1.724892619186561e-05, -1.3541888766984128e-05]
  arclength: 3.0686124497049128
  newton_iterations: 4
- parameter: 7.127524160706873
  frequency_hz: 7.12752416071
  initial_state: [1.0240649920937694, -0.9183065452174297, 18.695789971976577, 39.88792603289585]
  metrics:
    stroke_amplitude_deg: 62.862051769273215
    mean_lift_N: 0.01548094056114504
    mean_lift_gf: 1.5786166082347224
    mean_drag_N: 0.010225242827743706
    lift_to_drag: 1.5139924617869494
    lift_coefficient: 1.4630373524698543
    aero_power_W: 0.03523457005809201
    damping_power_W: 0.0007200626329688217
    input_power_W: 0.03595336871198044
    rotation_amplitude_deg: 66.43246338550341
    alpha_midstroke_deg: 24.920527463601147
    flip_phase_deg: -11.300225530580981
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.166828524058309, 0.18856088013607414]
    - [-0.166828524058309, -0.18856088013607414]
    - [0.0001906516518011156, 0.0]
    - [2.166615506967348e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5156068142548164e-05}
  stable: true
  collocation_multipliers:
  - [-0.166828524058309, 0.18856088013607414]
  - [-0.166828524058309, -0.18856088013607414]
  - [0.0001906516518011156, 0.0]
  - [2.166615506967348e-06, 0.0]
  arclength: 3.0821332612792682
  newton_iterations: 4
- parameter: 7.138155513340102
  frequency_hz: 7.13815551334
  initial_state: [1.025337475114918, -0.9214674759876212, 18.88306812362734, 39.21199835515276]
  metrics:
    stroke_amplitude_deg: 63.00759927743046
    mean_lift_N: 0.015594607871434107
    mean_lift_gf: 1.5902074481534578
    mean_drag_N: 0.01028889922961132
    lift_to_drag: 1.5156731078241126
    lift_coefficient: 1.462612074867199
    aero_power_W: 0.03561670130519428
    damping_power_W: 0.0007238455181229475
    input_power_W: 0.03633926516394628
    rotation_amplitude_deg: 66.44154098264805
    alpha_midstroke_deg: 24.917780909613388
    flip_phase_deg: -11.362789179919796
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1576739088991564, 0.21697766379041056]
    - [-0.1576739088991564, -0.21697766379041056]
    - [0.0006059630832147179, 0.0]
    - [5.940668438350249e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5269270447895263e-05}
  stable: true
  collocation_multipliers:
  - [-0.1576739088991564, 0.21697766379041056]
  - [-0.1576739088991564, -0.21697766379041056]
  - [0.0006059630832147179, 0.0]
  - [5.940668438350249e-07, 0.0]
  arclength: 3.0997103163259303
  newton_iterations: 4
- parameter: 7.152074253634994
  frequency_hz: 7.15207425363
  initial_state: [1.0273025360779215, -0.9273957272056073, 19.142295899959734, 38.42233434332785]
  metrics:
    stroke_amplitude_deg: 63.220070208382445
    mean_lift_N: 0.01574786240068413
    mean_lift_gf: 1.6058350609723127
    mean_drag_N: 0.010371336285696397
    lift_to_drag: 1.5184024475614348
    lift_coefficient: 1.4613700604111437
    aero_power_W: 0.03612700605682892
    damping_power_W: 0.0007300648484323691
    input_power_W: 0.03685577162393225
    rotation_amplitude_deg: 66.45663893615509
    alpha_midstroke_deg: 24.94334284362457
    flip_phase_deg: -11.458967841417737
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.14764496140176692, 0.24131877845426689]
    - [-0.14764496140176692, -0.24131877845426689]
    - [0.0008148202832064743, 0.0]
    - [3.6681528648028774e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.525313056250124e-05}
  stable: true
  collocation_multipliers:
  - [-0.14764496140176692, 0.24131877845426689]
  - [-0.14764496140176692, -0.24131877845426689]
  - [0.0008148202832064743, 0.0]
  - [3.6681528648028774e-07, 0.0]
  arclength: 3.122560487886591
  newton_iterations: 4
- parameter: 7.170337301886726
  frequency_hz: 7.17033730189
  initial_state: [1.0302405384245081, -0.9369607739220407, 19.497773683059325, 37.51781901674218]
  metrics:
    stroke_amplitude_deg: 63.52496519776237
    mean_lift_N: 0.01595458393205371
    mean_lift_gf: 1.6269147906832313
    mean_drag_N: 0.010478457119245955
    lift_to_drag: 1.5226081235518598
    lift_coefficient: 1.4589150712248378
    aero_power_W: 0.036809414651688396
    damping_power_W: 0.0007396249112460022
    input_power_W: 0.03754770305293853
    rotation_amplitude_deg: 66.48034555733844
    alpha_midstroke_deg: 24.926068251400153
    flip_phase_deg: -11.595404637623734
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.13594647819108463, 0.26559290986622724]
    - [-0.13594647819108463, -0.26559290986622724]
    - [0.0007387900969029895, 0.0]
    - [3.5457922278868416e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.559498683538356e-05}
  stable: true
  collocation_multipliers:
  - [-0.13594647819108463, 0.26559290986622724]
  - [-0.13594647819108463, -0.26559290986622724]
  - [0.0007387900969029895, 0.0]
  - [3.5457922278868416e-07, 0.0]
  arclength: 3.1522657109154504
  newton_iterations: 4
- parameter: 7.1943392710850445
  frequency_hz: 7.19433927109
  initial_state: [1.034634420414443, -0.9515600842090737, 19.985408138951726, 36.53063504259501]
  metrics:
    stroke_amplitude_deg: 63.96323275877786
    mean_lift_N: 0.016235310712364514
    mean_lift_gf: 1.6555409556132332
    mean_drag_N: 0.010618463273494734
    lift_to_drag: 1.52896989839295
    lift_coefficient: 1.454556302145659
    aero_power_W: 0.037724795866063546
    damping_power_W: 0.0007539399056494181
    input_power_W: 0.03847855071086335
    rotation_amplitude_deg: 66.50731894158412
    alpha_midstroke_deg: 24.905662857372977
    flip_phase_deg: -11.78008935631398
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [-0.12131216970665655, 0.28729664349526396]
    - [-0.12131216970665655, -0.28729664349526396]
    - [0.00043026250045308744, 0.0]
    - [4.675754097174354e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.809454779282828e-06}
  stable: true
  collocation_multipliers:
  - [-0.12131216970665655, 0.28729664349526396]
  - [-0.12131216970665655, -0.28729664349526396]
  - [0.00043026250045308744, 0.0]
  - [4.675754097174354e-07, 0.0]
  arclength: 3.1908825008529673
  newton_iterations: 7
- parameter: 7.207068588006475
  frequency_hz: 7.20706858801
  initial_state: [1.0371422167234925, -0.9596602370769252, 20.246471867918093, 36.09920239983682]
  metrics:
    stroke_amplitude_deg: 64.20628874518165
    mean_lift_N: 0.01638643710408154
    mean_lift_gf: 1.6709515587975037
    mean_drag_N: 0.010689287606510837
    lift_to_drag: 1.532977473082544
    lift_coefficient: 1.4518597356554435
    aero_power_W: 0.03820913481973742
    damping_power_W: 0.0007618480260802977
    input_power_W: 0.03897329267139193
    rotation_amplitude_deg: 66.52652100593188
    alpha_midstroke_deg: 24.900538844722533
    flip_phase_deg: -11.874225942704387
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.11400612675462796, 0.29729626089187045]
    - [-0.11400612675462796, -0.29729626089187045]
    - [0.00025924811002608786, 0.0]
    - [7.059137768383791e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9266882931425175e-05}
  stable: true
  collocation_multipliers:
  - [-0.11400612675462796, 0.29729626089187045]
  - [-0.11400612675462796, -0.29729626089187045]
  - [0.00025924811002608786, 0.0]
  - [7.059137768383791e-07, 0.0]
  arclength: 3.2140525748154776
  newton_iterations: 5
- parameter: 7.224559980674964
  frequency_hz: 7.22455998067
  initial_state: [1.0407029436048458, -0.9710287863148209, 20.61980238413954, 35.561273033498544]
  metrics:
    stroke_amplitude_deg: 64.55322656428015
    mean_lift_N: 0.016600510798425297
    mean_lift_gf: 1.6927810004869448
    mean_drag_N: 0.01079132905045715
    lift_to_drag: 1.5383193970646327
    lift_coefficient: 1.4480225045450867
    aero_power_W: 0.03890388284399469
    damping_power_W: 0.0007734220283332349
    input_power_W: 0.039679648148542045
    rotation_amplitude_deg: 66.54892227799249
    alpha_midstroke_deg: 24.923795744632514
    flip_phase_deg: -11.996665733284615
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.10449888720075495, 0.30808529182278377]
    - [-0.10449888720075495, -0.30808529182278377]
    - [7.429621764124111e-05, 0.0]
    - [2.219024415249769e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.90548637263672e-05}
  stable: true
  collocation_multipliers:
  - [-0.10449888720075495, 0.30808529182278377]
  - [-0.10449888720075495, -0.30808529182278377]
  - [7.429621764124111e-05, 0.0]
  - [2.219024415249769e-06, 0.0]
  arclength: 3.244173670966741
  newton_iterations: 2
- parameter: 7.2481242803966355
  frequency_hz: 7.2481242804
  initial_state: [1.0457088642622479, -0.9861070597679737, 21.131228485520865, 34.97534106907804]
  metrics:
    stroke_amplitude_deg: 65.03587147356318
    mean_lift_N: 0.016895016316431068
    mean_lift_gf: 1.7228122056391395
    mean_drag_N: 0.010929230660644988
    lift_to_drag: 1.545855956473519
    lift_coefficient: 1.4424939344925718
    aero_power_W: 0.03985724976976451
    damping_power_W: 0.0007893517189466053
    input_power_W: 0.04064898592737409
    rotation_amplitude_deg: 66.58107528478813
    alpha_midstroke_deg: 24.883382098793188
    flip_phase_deg: -12.143420113550503
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.09441977381167407, 0.31805204749328153]
    - [-0.09441977381167407, -0.31805204749328153]
    - [-9.8049812257623e-06, 6.77795353957512e-06]
    - [-9.8049812257623e-06, -6.77795353957512e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.86592410259462e-05}
  stable: true
  collocation_multipliers:
  - [-0.09441977381167407, 0.31805204749328153]
  - [-0.09441977381167407, -0.31805204749328153]
  - [-9.8049812257623e-06, 6.77795353957512e-06]
  - [-9.8049812257623e-06, -6.77795353957512e-06]
  arclength: 3.283331095963383
  newton_iterations: 2
- parameter: 7.282701383241636
  frequency_hz: 7.28270138324
  initial_state: [1.0525618809547381, -1.001145940551545, 21.856458829112366, 34.3799873747646]
  metrics:
    stroke_amplitude_deg: 65.70619485939382
    mean_lift_N: 0.017330138432948373
    mean_lift_gf: 1.7671823133229363
    mean_drag_N: 0.011138038707349298
    lift_to_drag: 1.5559416597747406
    lift_coefficient: 1.4358760876297283
    aero_power_W: 0.04126704808706259
    damping_power_W: 0.0008089578261202238
    input_power_W: 0.04207843249259729
    rotation_amplitude_deg: 66.61784057356111
    alpha_midstroke_deg: 24.877877877529624
    flip_phase_deg: -12.250157427216047
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.13686597698722552, 0.2684468218706777]
    - [-0.13686597698722552, -0.2684468218706777]
    - [0.005801217581195093, 0.0]
    - [2.366439912221808e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.766800878108959e-05}
  stable: true
  collocation_multipliers:
  - [-0.13686597698722552, 0.2684468218706777]
  - [-0.13686597698722552, -0.2684468218706777]
  - [0.005801217581195093, 0.0]
  - [2.366439912221808e-08, 0.0]
  arclength: 3.334235748459018
  newton_iterations: 3
- parameter: 7.294954634438632
  frequency_hz: 7.29495463444
  initial_state: [1.0535588549685222, -0.9969811918554328, 22.05430388611792, 33.985212617215225]
  metrics:
    stroke_amplitude_deg: 65.84198730999933
    mean_lift_N: 0.01747120983579607
    mean_lift_gf: 1.7815675929900698
    mean_drag_N: 0.011220438136366797
    lift_to_drag: 1.5570880230754773
    lift_coefficient: 1.4367608933013194
    aero_power_W: 0.04174079487998784
    damping_power_W: 0.0008096435635135341
    input_power_W: 0.04255286364019083
    rotation_amplitude_deg: 66.6250021795985
    alpha_midstroke_deg: 24.887677633274993
    flip_phase_deg: -12.197001666001997
    flip_duration: 0.16425
    floquet_multipliers:
    - [-0.18550277671066523, 0.16609248171823446]
    - [-0.18550277671066523, -0.16609248171823446]
    - [0.013975562371291663, 0.0]
    - [1.4704086409138092e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.699256129886607e-05}
  stable: true
  collocation_multipliers:
  - [-0.18550277671066523, 0.16609248171823446]
  - [-0.18550277671066523, -0.16609248171823446]
  - [0.013975562371291663, 0.0]
  - [1.4704086409138092e-08, 0.0]
  arclength: 3.350779760520099
  newton_iterations: 5
- parameter: 7.309489691750207
  frequency_hz: 7.30948969175
  initial_state: [1.0543364940138529, -0.9931120561728121, 22.294480459678546, 33.03876444656663]
  metrics:
    stroke_amplitude_deg: 65.98975851456217
    mean_lift_N: 0.017635955215680624
    mean_lift_gf: 1.7983669464782188
    mean_drag_N: 0.01131915228349289
    lift_to_drag: 1.5580632519097517
    lift_coefficient: 1.4380843641360515
    aero_power_W: 0.04232128063819278
    damping_power_W: 0.0008108482672359744
    input_power_W: 0.04313455787828311
    rotation_amplitude_deg: 66.63340062323897
    alpha_midstroke_deg: 24.867621807518304
    flip_phase_deg: -12.189550553607877
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.13941941940437189, 0.20248756526915515]
    - [-0.13941941940437189, -0.20248756526915515]
    - [0.0002706058457954696, 0.0]
    - [8.31559278988471e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.631152778267346e-05}
  stable: true
  collocation_multipliers:
  - [-0.13941941940437189, 0.20248756526915515]
  - [-0.13941941940437189, -0.20248756526915515]
  - [0.0002706058457954696, 0.0]
  - [8.31559278988471e-07, 0.0]
  arclength: 3.3722869761995047
  newton_iterations: 7
- parameter: 7.317663686344032
  frequency_hz: 7.31766368634
  initial_state: [1.0550290766226373, -0.9935214995157918, 22.447296746708517, 32.46713769341442]
  metrics:
    stroke_amplitude_deg: 66.09585648496308
    mean_lift_N: 0.017732488018078637
    mean_lift_gf: 1.8082105528471635
    mean_drag_N: 0.011373338776143433
    lift_to_drag: 1.5591277431455812
    lift_coefficient: 1.4380993346051876
    aero_power_W: 0.04266334506374394
    damping_power_W: 0.0008131988908093675
    input_power_W: 0.043478980188595764
    rotation_amplitude_deg: 66.63990017010853
    alpha_midstroke_deg: 24.852883650109263
    flip_phase_deg: -12.218772010459197
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.12393854568814204, 0.22536517458707744]
    - [-0.12393854568814204, -0.22536517458707744]
    - [4.697617261824102e-05, 0.0]
    - [4.376933883868578e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6032455956658383e-05}
  stable: true
  collocation_multipliers:
  - [-0.12393854568814204, 0.22536517458707744]
  - [-0.12393854568814204, -0.22536517458707744]
  - [4.697617261824102e-05, 0.0]
  - [4.376933883868578e-06, 0.0]
  arclength: 3.3851913056071483
  newton_iterations: 4
- parameter: 7.3283117857605475
  frequency_hz: 7.32831178576
  initial_state: [1.0561344162935566, -0.9957208199289052, 22.65884343533022, 31.74213657723159]
  metrics:
    stroke_amplitude_deg: 66.25121847304966
    mean_lift_N: 0.0178616714752473
    mean_lift_gf: 1.821383599419506
    mean_drag_N: 0.011443170122748685
    lift_to_drag: 1.5609023796420558
    lift_coefficient: 1.4376032690140517
    aero_power_W: 0.04312044067859243
    damping_power_W: 0.0008173924836250946
    input_power_W: 0.04394028046268314
    rotation_amplitude_deg: 66.65103655211364
    alpha_midstroke_deg: 24.8941859106305
    flip_phase_deg: -12.274171920312991
    flip_duration: 0.1675
    floquet_multipliers:
    - [-0.10984395388169385, 0.24562435133062954]
    - [-0.10984395388169385, -0.24562435133062954]
    - [0.0006047168648543085, 0.0]
    - [3.0345074676314073e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5696059284272515e-05}
  stable: true
  collocation_multipliers:
  - [-0.10984395388169385, 0.24562435133062954]
  - [-0.10984395388169385, -0.24562435133062954]
  - [0.0006047168648543085, 0.0]
  - [3.0345074676314073e-07, 0.0]
  arclength: 3.401966933837085
  newton_iterations: 4
- parameter: 7.342161601667553
  frequency_hz: 7.34216160167
  initial_state: [1.0578164869418116, -1.0003930842503994, 22.94886078127447, 30.847834022800313]
  metrics:
    stroke_amplitude_deg: 66.47383732609804
    mean_lift_N: 0.018034377512725446
    mean_lift_gf: 1.8389947140690701
    mean_drag_N: 0.0115333312208442
    lift_to_drag: 1.56367463722293
    lift_coefficient: 1.4363634633180236
    aero_power_W: 0.04373013400142311
    damping_power_W: 0.0008241334069153009
    input_power_W: 0.04455673415405721
    rotation_amplitude_deg: 66.66421771843977
    alpha_midstroke_deg: 24.854074054921103
    flip_phase_deg: -12.362179661184022
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.09559079798745682, 0.2642203659957189]
    - [-0.09559079798745682, -0.2642203659957189]
    - [0.0011103977952491998, 0.0]
    - [1.5035833400841678e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5361905795736384e-05}
  stable: true
  collocation_multipliers:
  - [-0.09559079798745682, 0.2642203659957189]
  - [-0.09559079798745682, -0.2642203659957189]
  - [0.0011103977952491998, 0.0]
  - [1.5035833400841678e-07, 0.0]
  arclength: 3.423775250536002
  newton_iterations: 4
- parameter: 7.360184372022833
  frequency_hz: 7.36018437202
  initial_state: [1.0602987335013436, -1.0083803954792385, 23.34424379783555, 29.770895866415284]
  metrics:
    stroke_amplitude_deg: 66.78860463714553
    mean_lift_N: 0.018265702701970192
    mean_lift_gf: 1.8625833186633756
    mean_drag_N: 0.011650218418780634
    lift_to_drag: 1.567842082044155
    lift_coefficient: 1.4340583693296287
    aero_power_W: 0.0445447536924137
    damping_power_W: 0.0008343716171711463
    input_power_W: 0.04538162257689104
    rotation_amplitude_deg: 66.68560287021872
    alpha_midstroke_deg: 24.858603526798507
    flip_phase_deg: -12.489313776205966
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.0815990297902102, 0.27982653287917636]
    - [-0.0815990297902102, -0.27982653287917636]
    - [0.0012163026788970304, 0.0]
    - [1.1367386737176356e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.50281625994898e-05}
  stable: true
  collocation_multipliers:
  - [-0.0815990297902102, 0.27982653287917636]
  - [-0.0815990297902102, -0.27982653287917636]
  - [0.0012163026788970304, 0.0]
  - [1.1367386737176356e-07, 0.0]
  arclength: 3.4521260622445946
  newton_iterations: 4
- parameter: 7.383754694816264
  frequency_hz: 7.38375469482
  initial_state: [1.0639009597879436, -1.020748377266167, 23.883755601176578, 28.508824617118634]
  metrics:
    stroke_amplitude_deg: 67.23124573793262
    mean_lift_N: 0.01857766928230984
    mean_lift_gf: 1.8943950566513377
    mean_drag_N: 0.011803078754887526
    lift_to_drag: 1.5739680864721022
    lift_coefficient: 1.430233550811489
    aero_power_W: 0.04564119237482571
    damping_power_W: 0.0008494124969660276
    input_power_W: 0.04649312562331239
    rotation_amplitude_deg: 66.71601761121808
    alpha_midstroke_deg: 24.830461207694775
    flip_phase_deg: -12.661115099417277
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.06477625899284947, 0.2958141152785608]
    - [-0.06477625899284947, -0.2958141152785608]
    - [0.0009068401406898699, 0.0]
    - [1.3619120392714606e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.421772545638971e-05}
  stable: true
  collocation_multipliers:
  - [-0.06477625899284947, 0.2958141152785608]
  - [-0.06477625899284947, -0.2958141152785608]
  - [0.0009068401406898699, 0.0]
  - [1.3619120392714606e-07, 0.0]
  arclength: 3.488982117465765
  newton_iterations: 4
- parameter: 7.414754334456605
  frequency_hz: 7.41475433446
  initial_state: [1.0690938792058233, -1.0386878487951106, 24.622441503035272, 27.120490756474315]
  metrics:
    stroke_amplitude_deg: 67.8533219476143
    mean_lift_N: 0.019002394993641872
    mean_lift_gf: 1.9377050260427233
    mean_drag_N: 0.012005170641237873
    lift_to_drag: 1.5828508866311712
    lift_coefficient: 1.4242464647739572
    aero_power_W: 0.04713123325528227
    damping_power_W: 0.0008709583935355552
    input_power_W: 0.04800478939930488
    rotation_amplitude_deg: 66.75791161170442
    alpha_midstroke_deg: 24.820646773360387
    flip_phase_deg: -12.875342204350845
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.04783868451785278, 0.3088700162284048]
    - [-0.04783868451785278, -0.3088700162284048]
    - [0.00025156997917247025, 0.0]
    - [3.56019631831385e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.411440232447454e-05}
  stable: true
  collocation_multipliers:
  - [-0.04783868451785278, 0.3088700162284048]
  - [-0.04783868451785278, -0.3088700162284048]
  - [0.00025156997917247025, 0.0]
  - [3.56019631831385e-07, 0.0]
  arclength: 3.5368949892532866
  newton_iterations: 4
- parameter: 7.435099710900781
  frequency_hz: 7.4350997109
  initial_state: [1.0725900165625362, -1.050132392722263, 25.119600691117746, 26.399362619861584]
  metrics:
    stroke_amplitude_deg: 68.2731767062086
    mean_lift_N: 0.019288975933614505
    mean_lift_gf: 1.966928149124778
    mean_drag_N: 0.012140319455914334
    lift_to_drag: 1.5888359448579088
    lift_coefficient: 1.4201948275145546
    aero_power_W: 0.04814060149996551
    damping_power_W: 0.0008853595629874036
    input_power_W: 0.0490265645255003
    rotation_amplitude_deg: 66.78613793295096
    alpha_midstroke_deg: 24.862813045024602
    flip_phase_deg: -12.991858718610237
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.042456423544438106, 0.31163719943549484]
    - [-0.042456423544438106, -0.31163719943549484]
    - [-6.16364264264048e-06, 6.858779773497656e-06]
    - [-6.16364264264048e-06, -6.858779773497656e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2308889134351448e-05}
  stable: true
  collocation_multipliers:
  - [-0.042456423544438106, 0.31163719943549484]
  - [-0.042456423544438106, -0.31163719943549484]
  - [-6.16364264264048e-06, 6.858779773497656e-06]
  - [-6.16364264264048e-06, -6.858779773497656e-06]
  arclength: 3.5680383559151756
  newton_iterations: 5
- parameter: 7.465261849881422
  frequency_hz: 7.46526184988
  initial_state: [1.076565821739912, -1.0555866670544702, 25.789488598098693, 26.003027698016993]
  metrics:
    stroke_amplitude_deg: 68.79244636850521
    mean_lift_N: 0.019703925709463756
    mean_lift_gf: 2.0092412505252817
    mean_drag_N: 0.012352967842370768
    lift_to_drag: 1.5950762570496744
    lift_coefficient: 1.4174042597263616
    aero_power_W: 0.04958634144082836
    damping_power_W: 0.0008985184108831133
    input_power_W: 0.05048503717076546
    rotation_amplitude_deg: 66.81293662049055
    alpha_midstroke_deg: 24.7946774285275
    flip_phase_deg: -12.995965334101957
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.14199920335152896, 0.22736572616795556]
    - [-0.14199920335152896, -0.22736572616795556]
    - [0.02116537419949661, 0.0]
    - [4.995095437049858e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5123090706799124e-06}
  stable: true
  collocation_multipliers:
  - [-0.14199920335152896, 0.22736572616795556]
  - [-0.14199920335152896, -0.22736572616795556]
  - [0.02116537419949661, 0.0]
  - [4.995095437049858e-09, 0.0]
  arclength: 3.6085247325756313
  newton_iterations: 7
- parameter: 7.473284055877523
  frequency_hz: 7.47328405588
  initial_state: [1.0768142756514016, -1.0519094671677636, 25.932828572839917, 25.797910655867145]
  metrics:
    stroke_amplitude_deg: 68.8710524263868
    mean_lift_N: 0.019804550145337
    mean_lift_gf: 2.0195020873934526
    mean_drag_N: 0.012412922921102259
    lift_to_drag: 1.5954783793645253
    lift_coefficient: 1.4183425579530946
    aero_power_W: 0.04994546517763886
    damping_power_W: 0.0008984604057245701
    input_power_W: 0.050844099032460816
    rotation_amplitude_deg: 66.81565659823838
    alpha_midstroke_deg: 24.7916254038343
    flip_phase_deg: -12.957849647141076
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.13721974952687532, 0.20598949332974809]
    - [-0.13721974952687532, -0.20598949332974809]
    - [0.011735912786794036, 0.0]
    - [1.0116839278377779e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.411390912274584e-06}
  stable: true
  collocation_multipliers:
  - [-0.13721974952687532, 0.20598949332974809]
  - [-0.13721974952687532, -0.20598949332974809]
  - [0.011735912786794036, 0.0]
  - [1.0116839278377779e-08, 0.0]
  arclength: 3.620670645573768
  newton_iterations: 4
- parameter: 7.483904088799753
  frequency_hz: 7.4839040888
  initial_state: [1.0772549917575447, -1.0492625022480953, 26.13776904117132, 25.229298066730756]
  metrics:
    stroke_amplitude_deg: 68.99265941302677
    mean_lift_N: 0.019939969467709668
    mean_lift_gf: 2.033311015250842
    mean_drag_N: 0.01249053137440506
    lift_to_drag: 1.5964068196946053
    lift_coefficient: 1.4189753873012703
    aero_power_W: 0.05044209582644136
    damping_power_W: 0.0009001133178081233
    input_power_W: 0.051342382721117207
    rotation_amplitude_deg: 66.81978340621386
    alpha_midstroke_deg: 24.800492407891237
    flip_phase_deg: -12.955170364593757
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.10016417374791281, 0.22796885112106374]
    - [-0.10016417374791281, -0.22796885112106374]
    - [0.0007700362832225847, 0.0]
    - [1.4292065009320638e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3807715677516263e-06}
  stable: true
  collocation_multipliers:
  - [-0.10016417374791281, 0.22796885112106374]
  - [-0.10016417374791281, -0.22796885112106374]
  - [0.0007700362832225847, 0.0]
  - [1.4292065009320638e-07, 0.0]
  arclength: 3.6364603324713456
  newton_iterations: 5
- parameter: 7.497752113016662
  frequency_hz: 7.49775211302
  initial_state: [1.0781847311305168, -1.049512542978961, 26.432022628617876, 24.310782297080365]
  metrics:
    stroke_amplitude_deg: 69.18729850531176
    mean_lift_N: 0.02012320407450321
    mean_lift_gf: 2.051995745183443
    mean_drag_N: 0.012589505528451983
    lift_to_drag: 1.5984109962877613
    lift_coefficient: 1.4187138223406468
    aero_power_W: 0.05112243205886757
    damping_power_W: 0.0009050034152350434
    input_power_W: 0.05202761586475765
    rotation_amplitude_deg: 66.83468583299369
    alpha_midstroke_deg: 24.812135254589297
    flip_phase_deg: -13.003499192393049
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.0731906159641238, 0.2518477761816572]
    - [-0.0731906159641238, -0.2518477761816572]
    - [0.000281800538961362, 0.0]
    - [3.625121449873756e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4672097122282183e-06}
  stable: true
  collocation_multipliers:
  - [-0.0731906159641238, 0.2518477761816572]
  - [-0.0731906159641238, -0.2518477761816572]
  - [0.000281800538961362, 0.0]
  - [3.625121449873756e-07, 0.0]
  arclength: 3.6569869254381966
  newton_iterations: 4
- parameter: 7.515530751573827
  frequency_hz: 7.51553075157
  initial_state: [1.0797491028371555, -1.0532488329151606, 26.837456882305133, 23.080452069278245]
  metrics:
    stroke_amplitude_deg: 69.47386736882578
    mean_lift_N: 0.02036688974733243
    mean_lift_gf: 2.076844768328882
    mean_drag_N: 0.012715171466959042
    lift_to_drag: 1.6017786154324958
    lift_coefficient: 1.4173431882722844
    aero_power_W: 0.0520318093247281
    damping_power_W: 0.0009138411748955064
    input_power_W: 0.052945845303383414
    rotation_amplitude_deg: 66.85218001383197
    alpha_midstroke_deg: 24.821568036548264
    flip_phase_deg: -13.1031501151015
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.05261813401122196, 0.2695673685943377]
    - [-0.05261813401122196, -0.2695673685943377]
    - [0.0013704145813506863, 0.0]
    - [6.73985648449578e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6793020999936965e-06}
  stable: true
  collocation_multipliers:
  - [-0.05261813401122196, 0.2695673685943377]
  - [-0.05261813401122196, -0.2695673685943377]
  - [0.0013704145813506863, 0.0]
  - [6.73985648449578e-08, 0.0]
  arclength: 3.683671496295103
  newton_iterations: 4
- parameter: 7.538447704852238
  frequency_hz: 7.53844770485
  initial_state: [1.0821371611297195, -1.061159844418565, 27.389529042371965, 21.537729334178305]
  metrics:
    stroke_amplitude_deg: 69.88129728892841
    mean_lift_N: 0.020691789432785906
    mean_lift_gf: 2.109975316013716
    mean_drag_N: 0.012876652200619851
    lift_to_drag: 1.6069230659029412
    lift_coefficient: 1.41457132804719
    aero_power_W: 0.05324784002034146
    damping_power_W: 0.0009276807283222793
    input_power_W: 0.054175739033652776
    rotation_amplitude_deg: 66.88100344551265
    alpha_midstroke_deg: 25.052922283053384
    flip_phase_deg: -13.256216966651788
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.03377287599294648, 0.2835894707845577]
    - [-0.03377287599294648, -0.2835894707845577]
    - [0.00178347458212081, 0.0]
    - [4.3642597066878634e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.029201870201873e-06}
  stable: true
  collocation_multipliers:
  - [-0.03377287599294648, 0.2835894707845577]
  - [-0.03377287599294648, -0.2835894707845577]
  - [0.00178347458212081, 0.0]
  - [4.3642597066878634e-08, 0.0]
  arclength: 3.7183614384090813
  newton_iterations: 4
- parameter: 7.56825383153615
  frequency_hz: 7.56825383154
  initial_state: [1.0856353111506025, -1.0742622715403836, 28.141777990686208, 19.696983305388923]
  metrics:
    stroke_amplitude_deg: 70.45377924730177
    mean_lift_N: 0.021129205117795483
    mean_lift_gf: 2.154579302595227
    mean_drag_N: 0.013087332970754385
    lift_to_drag: 1.6144775383198298
    lift_coefficient: 1.4099241936578242
    aero_power_W: 0.05488916089018589
    damping_power_W: 0.0009481099599671586
    input_power_W: 0.055837526016497545
    rotation_amplitude_deg: 66.91771516704095
    alpha_midstroke_deg: 25.01359114339266
    flip_phase_deg: -13.46328802769977
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.014859403315671028, 0.2949373079517594]
    - [-0.014859403315671028, -0.2949373079517594]
    - [0.001205492981541954, 0.0]
    - [5.3067730949083486e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.569800324268789e-06}
  stable: true
  collocation_multipliers:
  - [-0.014859403315671028, 0.2949373079517594]
  - [-0.014859403315671028, -0.2949373079517594]
  - [0.001205492981541954, 0.0]
  - [5.3067730949083486e-08, 0.0]
  arclength: 3.763458363157253
  newton_iterations: 4
- parameter: 7.608313703489028
  frequency_hz: 7.60831370349
  initial_state: [1.0905659907782215, -1.092688005007402, 29.18574138851196, 17.82793548161834]
  metrics:
    stroke_amplitude_deg: 71.25574262090372
    mean_lift_N: 0.021737536603234284
    mean_lift_gf: 2.2166118504519163
    mean_drag_N: 0.013375715399551647
    lift_to_drag: 1.625149455853623
    lift_coefficient: 1.4031572166801958
    aero_power_W: 0.05717138338991358
    damping_power_W: 0.0009764647426101435
    input_power_W: 0.05814815148741503
    rotation_amplitude_deg: 66.96897875390019
    alpha_midstroke_deg: 24.97834756721717
    flip_phase_deg: -13.690249481484141
    flip_duration: 0.1525
    floquet_multipliers:
    - [-0.00760622961641081, 0.29693241918426755]
    - [-0.00760622961641081, -0.29693241918426755]
    - [0.00017192847017825127, 0.0]
    - [2.7300125023321104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.216930952128222e-06}
  stable: true
  collocation_multipliers:
  - [-0.00760622961641081, 0.29693241918426755]
  - [-0.00760622961641081, -0.29693241918426755]
  - [0.00017192847017825127, 0.0]
  - [2.7300125023321104e-07, 0.0]
  arclength: 3.8220843653298764
  newton_iterations: 4
- parameter: 7.640820543850882
  frequency_hz: 7.64082054385
  initial_state: [1.0924163205636732, -1.0907454059246262, 29.928003222356807, 17.89787541236018]
  metrics:
    stroke_amplitude_deg: 71.72317456750139
    mean_lift_N: 0.02221078906107042
    mean_lift_gf: 2.2648701708606325
    mean_drag_N: 0.013628967832160676
    lift_to_drag: 1.6296750667104056
    lift_coefficient: 1.4030642263911735
    aero_power_W: 0.058917926920086676
    damping_power_W: 0.0009855501585773268
    input_power_W: 0.05990378209291919
    rotation_amplitude_deg: 66.99278531037479
    alpha_midstroke_deg: 24.943879208747063
    flip_phase_deg: -13.616055659142837
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.09202278719133007, 0.23071607948092301]
    - [-0.09202278719133007, -0.23071607948092301]
    - [0.011568483165888805, 0.0]
    - [4.339498013237326e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0917361897622346e-06}
  stable: true
  collocation_multipliers:
  - [-0.09202278719133007, 0.23071607948092301]
  - [-0.09202278719133007, -0.23071607948092301]
  - [0.011568483165888805, 0.0]
  - [4.339498013237326e-09, 0.0]
  arclength: 3.8601912667420817
  newton_iterations: 7
- parameter: 7.657813556306319
  frequency_hz: 7.65781355631
  initial_state: [1.0928126232824373, -1.087827855623574, 30.30766824499785, 17.155806908137393]
  metrics:
    stroke_amplitude_deg: 71.94275741220487
    mean_lift_N: 0.022451501545991653
    mean_lift_gf: 2.289416013214671
    mean_drag_N: 0.013760515180220008
    lift_to_drag: 1.6315887342840525
    lift_coefficient: 1.403376588541686
    aero_power_W: 0.05984460938484387
    damping_power_W: 0.0009901316778602666
    input_power_W: 0.06083505920496833
    rotation_amplitude_deg: 67.00491261068956
    alpha_midstroke_deg: 24.945260488567
    flip_phase_deg: -13.631021149783473
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.04545679074275451, 0.25002307159128545]
    - [-0.04545679074275451, -0.25002307159128545]
    - [-6.53549005785309e-06, 4.517820445214747e-06]
    - [-6.53549005785309e-06, -4.517820445214747e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.229587483761624e-06}
  stable: true
  collocation_multipliers:
  - [-0.04545679074275451, 0.25002307159128545]
  - [-0.04545679074275451, -0.25002307159128545]
  - [-6.53549005785309e-06, 4.517820445214747e-06]
  - [-6.53549005785309e-06, -4.517820445214747e-06]
  arclength: 3.8830554075894046
  newton_iterations: 5
- parameter: 7.67930678336747
  frequency_hz: 7.67930678337
  initial_state: [1.0937987113005434, -1.0893993310794463, 30.832704708456653, 15.738159814006297]
  metrics:
    stroke_amplitude_deg: 72.28031738060758
    mean_lift_N: 0.02276918082576336
    mean_lift_gf: 2.321810284425707
    mean_drag_N: 0.01392288839276987
    lift_to_drag: 1.6353776733272785
    lift_coefficient: 1.4020898330465197
    aero_power_W: 0.061092775998194356
    damping_power_W: 0.0010007055949778814
    input_power_W: 0.062092968759653804
    rotation_amplitude_deg: 67.03004052991459
    alpha_midstroke_deg: 24.953220757642345
    flip_phase_deg: -13.73164388579428
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.017724563268212222, 0.2661503017329823]
    - [-0.017724563268212222, -0.2661503017329823]
    - [0.00150795725900418, 0.0]
    - [3.258175879669776e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.259123837650573e-06}
  stable: true
  collocation_multipliers:
  - [-0.017724563268212222, 0.2661503017329823]
  - [-0.017724563268212222, -0.2661503017329823]
  - [0.00150795725900418, 0.0]
  - [3.258175879669776e-08, 0.0]
  arclength: 3.9127787906909246
  newton_iterations: 6
- parameter: 7.699497307892166
  frequency_hz: 7.69949730789
  initial_state: [1.0949889894779927, -1.0936409044194777, 31.351187641277455, 14.312305954293258]
  metrics:
    stroke_amplitude_deg: 72.63043557245521
    mean_lift_N: 0.0230768858069889
    mean_lift_gf: 2.3531874602426823
    mean_drag_N: 0.01407524003569388
    lift_to_drag: 1.6395376383257012
    lift_coefficient: 1.39999902067177
    aero_power_W: 0.06231049261270521
    damping_power_W: 0.0010129918810134072
    input_power_W: 0.06332296873143572
    rotation_amplitude_deg: 67.05339410597348
    alpha_midstroke_deg: 24.95762247183466
    flip_phase_deg: -13.85517622010437
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.0013252007322238982, 0.27481814988586917]
    - [-0.0013252007322238982, -0.27481814988586917]
    - [0.002389304162180467, 0.0]
    - [1.9940766892161812e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.144947926839545e-06}
  stable: true
  collocation_multipliers:
  - [-0.0013252007322238982, 0.27481814988586917]
  - [-0.0013252007322238982, -0.27481814988586917]
  - [0.002389304162180467, 0.0]
  - [1.9940766892161812e-08, 0.0]
  arclength: 3.9425021737924446
  newton_iterations: 4
- parameter: 7.725752962152578
  frequency_hz: 7.72575296215
  initial_state: [1.0969831870865976, -1.1020217229038929, 32.047345439790575, 12.430428647962053]
  metrics:
    stroke_amplitude_deg: 73.12645859404496
    mean_lift_N: 0.023487845038032126
    mean_lift_gf: 2.3950936393194544
    mean_drag_N: 0.014269671171708624
    lift_to_drag: 1.645997637604969
    lift_coefficient: 1.3961273230642406
    aero_power_W: 0.06393031337358725
    damping_power_W: 0.001031199039620249
    input_power_W: 0.06496760767911254
    rotation_amplitude_deg: 67.08608482318833
    alpha_midstroke_deg: 24.913658082101822
    flip_phase_deg: -14.038234475820618
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.015798308041443457, 0.28247074316283866]
    - [0.015798308041443457, -0.28247074316283866]
    - [0.0020052803487784826, 0.0]
    - [1.8496696291506534e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.382007623168808e-05}
  stable: true
  collocation_multipliers:
  - [0.015798308041443457, 0.28247074316283866]
  - [0.015798308041443457, -0.28247074316283866]
  - [0.0020052803487784826, 0.0]
  - [1.8496696291506534e-08, 0.0]
  arclength: 3.9811425718244204
  newton_iterations: 7
- parameter: 7.741516397337664
  frequency_hz: 7.74151639734
  initial_state: [1.0981054545794742, -1.1074510310415835, 32.479043393132606, 11.429822996214552]
  metrics:
    stroke_amplitude_deg: 73.4300537354293
    mean_lift_N: 0.023740646139515726
    mean_lift_gf: 2.420872177503605
    mean_drag_N: 0.014389899493346686
    lift_to_drag: 1.6498132006059147
    lift_coefficient: 1.39381565434653
    aero_power_W: 0.06493875891823768
    damping_power_W: 0.0010426306753592248
    input_power_W: 0.06598752928426019
    rotation_amplitude_deg: 67.10729675568686
    alpha_midstroke_deg: 24.91130292211636
    flip_phase_deg: -14.137465035377272
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.02283226938064256, 0.28454477260556205]
    - [0.02283226938064256, -0.28454477260556205]
    - [0.0012415052234729673, 0.0]
    - [2.8469385220283718e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.304319664455219e-05}
  stable: true
  collocation_multipliers:
  - [0.02283226938064256, 0.28454477260556205]
  - [0.02283226938064256, -0.28454477260556205]
  - [0.0012415052234729673, 0.0]
  - [2.8469385220283718e-08, 0.0]
  arclength: 4.004326810643606
  newton_iterations: 3
- parameter: 7.762592092287266
  frequency_hz: 7.76259209229
  initial_state: [1.0995593327904594, -1.1146773823258886, 33.060775544911635, 10.345403342434677]
  metrics:
    stroke_amplitude_deg: 73.8366258693257
    mean_lift_N: 0.02408293865849654
    mean_lift_gf: 2.4557763006221838
    mean_drag_N: 0.014552844642800334
    lift_to_drag: 1.6548612487532455
    lift_coefficient: 1.390800489306915
    aero_power_W: 0.06630271968167321
    damping_power_W: 0.001057607725263468
    input_power_W: 0.06736651706035506
    rotation_amplitude_deg: 67.1329755591763
    alpha_midstroke_deg: 24.90341731584402
    flip_phase_deg: -14.247659227747711
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.024183262000580335, 0.28488063892303755]
    - [0.024183262000580335, -0.28488063892303755]
    - [-2.077063716463695e-06, 4.787838946130594e-06]
    - [-2.077063716463695e-06, -4.787838946130594e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.188026468442427e-05}
  stable: true
  collocation_multipliers:
  - [0.024183262000580335, 0.28488063892303755]
  - [0.024183262000580335, -0.28488063892303755]
  - [-2.077063716463695e-06, 4.787838946130594e-06]
  - [-2.077063716463695e-06, -4.787838946130594e-06]
  arclength: 4.034466321108548
  newton_iterations: 3
- parameter: 7.795075354488174
  frequency_hz: 7.79507535449
  initial_state: [1.1004634165413294, -1.1168519022958254, 33.88886332017886, 10.809674597624793]
  metrics:
    stroke_amplitude_deg: 74.33609348729456
    mean_lift_N: 0.024597614323791463
    mean_lift_gf: 2.5082586126548274
    mean_drag_N: 0.01481979145368719
    lift_to_drag: 1.659781407900415
    lift_coefficient: 1.389842073648409
    aero_power_W: 0.06830320889199065
    damping_power_W: 0.001070096504323496
    input_power_W: 0.06937953444732108
    rotation_amplitude_deg: 67.15897961387195
    alpha_midstroke_deg: 24.88255848495994
    flip_phase_deg: -14.208734226254165
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [-0.06337679792720555, 0.24654045596314345]
    - [-0.06337679792720555, -0.24654045596314345]
    - [0.023404530734622047, 0.0]
    - [9.015024056511028e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.978225432828784e-05}
  stable: true
  collocation_multipliers:
  - [-0.06337679792720555, 0.24654045596314345]
  - [-0.06337679792720555, -0.24654045596314345]
  - [0.023404530734622047, 0.0]
  - [9.015024056511028e-10, 0.0]
  arclength: 4.073647684712972
  newton_iterations: 5
- parameter: 7.814827683269344
  frequency_hz: 7.81482768327
  initial_state: [1.1001487751740804, -1.112668074006661, 34.362208732524266, 10.70290803799906]
  metrics:
    stroke_amplitude_deg: 74.58207528538122
    mean_lift_N: 0.024896981790709996
    mean_lift_gf: 2.5387855986203234
    mean_drag_N: 0.014982893768686271
    lift_to_drag: 1.661693807290006
    lift_coefficient: 1.3904376946114934
    aero_power_W: 0.06949487661421958
    damping_power_W: 0.0010748639968398337
    input_power_W: 0.0705759906029294
    rotation_amplitude_deg: 67.16969909197451
    alpha_midstroke_deg: 24.916855138118013
    flip_phase_deg: -14.193001182349295
    flip_duration: 0.15075
    floquet_multipliers:
    - [-0.017540870565884152, 0.24829566117933063]
    - [-0.017540870565884152, -0.24829566117933063]
    - [0.00024330462578193486, 0.0]
    - [1.1494543746763533e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.85569131457263e-05}
  stable: true
  collocation_multipliers:
  - [-0.017540870565884152, 0.24829566117933063]
  - [-0.017540870565884152, -0.24829566117933063]
  - [0.00024330462578193486, 0.0]
  - [1.1494543746763533e-07, 0.0]
  arclength: 4.099115571055847
  newton_iterations: 5
- parameter: 7.839758869377218
  frequency_hz: 7.83975886938
  initial_state: [1.1001868403638873, -1.1123022809688983, 35.00993936711016, 9.38244949074384]
  metrics:
    stroke_amplitude_deg: 74.9634571299881
    mean_lift_N: 0.025289254240426207
    mean_lift_gf: 2.5787862563083426
    mean_drag_N: 0.015182720285873317
    lift_to_drag: 1.6656602877651947
    lift_coefficient: 1.3891334514339158
    aero_power_W: 0.07110867913475365
    damping_power_W: 0.0010872417705648188
    input_power_W: 0.07220221108345266
    rotation_amplitude_deg: 67.19550692987318
    alpha_midstroke_deg: 24.92414169793689
    flip_phase_deg: -14.293056148247153
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.013383945508496201, 0.2595619532071425]
    - [0.013383945508496201, -0.2595619532071425]
    - [0.0016924627756975403, 0.0]
    - [2.144071143241311e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.71189128394944e-05}
  stable: true
  collocation_multipliers:
  - [0.013383945508496201, 0.2595619532071425]
  - [0.013383945508496201, -0.2595619532071425]
  - [0.0016924627756975403, 0.0]
  - [2.144071143241311e-08, 0.0]
  arclength: 4.132223823301586
  newton_iterations: 4
- parameter: 7.8713417956760106
  frequency_hz: 7.87134179568
  initial_state: [1.1005127553871417, -1.1159257261525986, 35.87495871512166, 7.2735217209625755]
  metrics:
    stroke_amplitude_deg: 75.50201097380977
    mean_lift_N: 0.025803611195677183
    mean_lift_gf: 2.6312360689610808
    mean_drag_N: 0.015434511090292861
    lift_to_drag: 1.6718126699786235
    lift_coefficient: 1.386048669218394
    aero_power_W: 0.07325724296545116
    damping_power_W: 0.0011073879942263066
    input_power_W: 0.07437100296110795
    rotation_amplitude_deg: 67.23359143794877
    alpha_midstroke_deg: 24.896031067806675
    flip_phase_deg: -14.475636590752396
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.03439856163223167, 0.2661230462593959]
    - [0.03439856163223167, -0.2661230462593959]
    - [0.0031406750489958893, 0.0]
    - [5.439505131342367e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.567857332528798e-05}
  stable: true
  collocation_multipliers:
  - [0.03439856163223167, 0.2661230462593959]
  - [0.03439856163223167, -0.2661230462593959]
  - [0.0031406750489958893, 0.0]
  - [5.439505131342367e-09, 0.0]
  arclength: 4.175264551221045
  newton_iterations: 4
- parameter: 7.912437314453363
  frequency_hz: 7.91243731445
  initial_state: [1.100986086691981, -1.1238986703027976, 37.044725269370936, 4.565119060816497]
  metrics:
    stroke_amplitude_deg: 76.24624511197304
    mean_lift_N: 0.026494831355152237
    mean_lift_gf: 2.701720909296471
    mean_drag_N: 0.01576514899613562
    lift_to_drag: 1.6805950493488322
    lift_coefficient: 1.3810717571988382
    aero_power_W: 0.07617202230732363
    damping_power_W: 0.0011366783426564823
    input_power_W: 0.07731517356716673
    rotation_amplitude_deg: 67.28553017465259
    alpha_midstroke_deg: 24.894531850297433
    flip_phase_deg: -14.718103292765726
    flip_duration: 0.146
    floquet_multipliers:
    - [0.05082344815653063, 0.26933537273742636]
    - [0.05082344815653063, -0.26933537273742636]
    - [0.0012030247140070918, 0.0]
    - [2.0660874348098372e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.372117513252188e-05}
  stable: true
  collocation_multipliers:
  - [0.05082344815653063, 0.26933537273742636]
  - [0.05082344815653063, -0.26933537273742636]
  - [0.0012030247140070918, 0.0]
  - [2.0660874348098372e-08, 0.0]
  arclength: 4.231217497516343
  newton_iterations: 4
- parameter: 7.9402172131047495
  frequency_hz: 7.9402172131
  initial_state: [1.101009777231629, -1.1295660424182843, 37.83946622612265, 3.5336400523747655]
  metrics:
    stroke_amplitude_deg: 76.73520675421283
    mean_lift_N: 0.026969973567230684
    mean_lift_gf: 2.7501719310091297
    mean_drag_N: 0.015995696833417693
    lift_to_drag: 1.6860768147897056
    lift_coefficient: 1.3782848752036727
    aero_power_W: 0.07816337043047095
    damping_power_W: 0.0011546243411897571
    input_power_W: 0.07932453229688816
    rotation_amplitude_deg: 67.31570547219229
    alpha_midstroke_deg: 24.838240896006827
    flip_phase_deg: -14.812113432494018
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.03510112497073492, 0.26409817568360555]
    - [0.03510112497073492, -0.26409817568360555]
    - [0.003592142779598974, 0.0]
    - [3.134060324665069e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.241492307807729e-05}
  stable: true
  collocation_multipliers:
  - [0.03510112497073492, 0.26409817568360555]
  - [0.03510112497073492, -0.26409817568360555]
  - [0.003592142779598974, 0.0]
  - [3.134060324665069e-09, 0.0]
  arclength: 4.267586912608286
  newton_iterations: 4
- parameter: 7.959811156895717
  frequency_hz: 7.9598111569
  initial_state: [1.1002365701313057, -1.1301918412289376, 38.35394314060682, 4.852498425545851]
  metrics:
    stroke_amplitude_deg: 76.9963947513768
    mean_lift_N: 0.027294826836097283
    mean_lift_gf: 2.7832977455193446
    mean_drag_N: 0.01616876850021987
    lift_to_drag: 1.688120331225357
    lift_coefficient: 1.378626444909788
    aero_power_W: 0.07947727387777688
    damping_power_W: 0.0011600785500162556
    input_power_W: 0.08064388629343541
    rotation_amplitude_deg: 67.32697492991855
    alpha_midstroke_deg: 24.872970225648782
    flip_phase_deg: -14.74706857985856
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [-0.022093841354595353, 0.24919655698049192]
    - [-0.022093841354595353, -0.24919655698049192]
    - [0.024150961512184925, 0.0]
    - [1.4360956909926486e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.102121490651802e-05}
  stable: true
  collocation_multipliers:
  - [-0.022093841354595353, 0.24919655698049192]
  - [-0.022093841354595353, -0.24919655698049192]
  - [0.024150961512184925, 0.0]
  - [1.4360956909926486e-10, 0.0]
  arclength: 4.29122703241805
  newton_iterations: 4
- parameter: 7.984880135614732
  frequency_hz: 7.98488013561
  initial_state: [1.0987562691727515, -1.1268897417521093, 39.00602877303055, 5.654864539135311]
  metrics:
    stroke_amplitude_deg: 77.31427313853968
    mean_lift_N: 0.02770157489981078
    mean_lift_gf: 2.8247745050359483
    mean_drag_N: 0.016385241837213165
    lift_to_drag: 1.690641808953753
    lift_coefficient: 1.3789892313878922
    aero_power_W: 0.0811770641193041
    damping_power_W: 0.0011677320820948907
    input_power_W: 0.0823513573321239
    rotation_amplitude_deg: 67.34563485774416
    alpha_midstroke_deg: 24.84498231501922
    flip_phase_deg: -14.736138182749922
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.019449846954643336, 0.2447799597767858]
    - [0.019449846954643336, -0.2447799597767858]
    - [3.014244931518246e-05, 0.0]
    - [7.171678331930195e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.967240537936245e-05}
  stable: true
  collocation_multipliers:
  - [0.019449846954643336, 0.2447799597767858]
  - [0.019449846954643336, -0.2447799597767858]
  - [3.014244931518246e-05, 0.0]
  - [7.171678331930195e-07, 0.0]
  arclength: 4.321959188170742
  newton_iterations: 5
- parameter: 8.016272325036105
  frequency_hz: 8.01627232504
  initial_state: [1.097179509436875, -1.125535156714154, 39.87816156813351, 4.551448884221296]
  metrics:
    stroke_amplitude_deg: 77.78917419924662
    mean_lift_N: 0.02822660746581575
    mean_lift_gf: 2.8783129270256156
    mean_drag_N: 0.01664786026298851
    lift_to_drag: 1.695509634266278
    lift_coefficient: 1.3771714407385587
    aero_power_W: 0.08345661220648266
    damping_power_W: 0.0011849484446837528
    input_power_W: 0.08464820612217817
    rotation_amplitude_deg: 67.37722612918465
    alpha_midstroke_deg: 24.818624083259632
    flip_phase_deg: -14.864483105419277
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.04683957163347179, 0.25038316490497364]
    - [0.04683957163347179, -0.25038316490497364]
    - [0.002653819009128603, 0.0]
    - [9.057571937448652e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.850693258833557e-05}
  stable: true
  collocation_multipliers:
  - [0.04683957163347179, 0.25038316490497364]
  - [0.04683957163347179, -0.25038316490497364]
  - [0.002653819009128603, 0.0]
  - [9.057571937448652e-09, 0.0]
  arclength: 4.361910990649242
  newton_iterations: 4
- parameter: 8.056356320345008
  frequency_hz: 8.05635632035
  initial_state: [1.0950286520341066, -1.126793160458355, 41.04028071001288, 2.495159809831621]
  metrics:
    stroke_amplitude_deg: 78.44252005567698
    mean_lift_N: 0.028916899630073684
    mean_lift_gf: 2.948703138184159
    mean_drag_N: 0.01698524941649004
    lift_to_drag: 1.7024712985374157
    lift_coefficient: 1.3736746746122162
    aero_power_W: 0.08651787444571518
    damping_power_W: 0.0012116371396194874
    input_power_W: 0.08773127740002998
    rotation_amplitude_deg: 67.42757912905721
    alpha_midstroke_deg: 24.81225363923424
    flip_phase_deg: -15.07519777687008
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.06515968496901964, 0.2523433073702233]
    - [0.06515968496901964, -0.2523433073702233]
    - [0.0036700348444252103, 0.0]
    - [4.773161089869036e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.012753886230489e-05}
  stable: true
  collocation_multipliers:
  - [0.06515968496901964, 0.2523433073702233]
  - [0.06515968496901964, -0.2523433073702233]
  - [0.0036700348444252103, 0.0]
  - [4.773161089869036e-09, 0.0]
  arclength: 4.413848333871291
  newton_iterations: 7
- parameter: 8.079864890177502
  frequency_hz: 8.07986489018
  initial_state: [1.0937257718361013, -1.1284129920255808, 41.734637355380265, 1.1317668839435684]
  metrics:
    stroke_amplitude_deg: 78.83937166045993
    mean_lift_N: 0.029329158912999677
    mean_lift_gf: 2.990741885659188
    mean_drag_N: 0.017182681049178236
    lift_to_drag: 1.7069023645994026
    lift_coefficient: 1.3712532623971168
    aero_power_W: 0.08835635555163157
    damping_power_W: 0.0012282757717330761
    input_power_W: 0.08958637397142129
    rotation_amplitude_deg: 67.4537881185691
    alpha_midstroke_deg: 24.81945762702086
    flip_phase_deg: -15.201301275024624
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.07201129963565546, 0.25225509285708775]
    - [0.07201129963565546, -0.25225509285708775]
    - [0.002210016904461373, 0.0]
    - [7.190322054156392e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9452155270801106e-05}
  stable: true
  collocation_multipliers:
  - [0.07201129963565546, 0.25225509285708775]
  - [0.07201129963565546, -0.25225509285708775]
  - [0.002210016904461373, 0.0]
  - [7.190322054156392e-09, 0.0]
  arclength: 4.445010739804521
  newton_iterations: 3
- parameter: 8.111581668622788
  frequency_hz: 8.11158166862
  initial_state: [1.0916532577182798, -1.131260776854264, 42.67973359022593, -0.594971913112039]
  metrics:
    stroke_amplitude_deg: 79.36216511742505
    mean_lift_N: 0.029891836902493526
    mean_lift_gf: 3.0481190725164584
    mean_drag_N: 0.017454998244702518
    lift_to_drag: 1.7125087315070633
    lift_coefficient: 1.3684441266971585
    aero_power_W: 0.09085609196598209
    damping_power_W: 0.0012492967184885477
    input_power_W: 0.09210709312497642
    rotation_amplitude_deg: 67.49054766604216
    alpha_midstroke_deg: 24.79872057426173
    flip_phase_deg: -15.318774359035237
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.06562636443227929, 0.2494241014989591]
    - [0.06562636443227929, -0.2494241014989591]
    - [0.0013026142708251994, 0.0]
    - [7.195860251535737e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8504986401782857e-05}
  stable: true
  collocation_multipliers:
  - [0.06562636443227929, 0.2494241014989591]
  - [0.06562636443227929, -0.2494241014989591]
  - [0.0013026142708251994, 0.0]
  - [7.195860251535737e-09, 0.0]
  arclength: 4.485521867517719
  newton_iterations: 4
- parameter: 8.157148351589235
  frequency_hz: 8.15714835159
  initial_state: [1.0869426588318216, -1.1346670294106487, 43.96924325414271, 0.7572020589734716]
  metrics:
    stroke_amplitude_deg: 79.94116431984351
    mean_lift_N: 0.03067909342593894
    mean_lift_gf: 3.128396896589451
    mean_drag_N: 0.0178682885228887
    lift_to_drag: 1.7169575802763657
    lift_coefficient: 1.3687919200752412
    aero_power_W: 0.094254470576436
    damping_power_W: 0.0012646494269495496
    input_power_W: 0.09552077048984119
    rotation_amplitude_deg: 67.52219807411298
    alpha_midstroke_deg: 24.763026215277158
    flip_phase_deg: -15.240134567425855
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.03964955825917384, 0.23503363354465906]
    - [0.03964955825917384, -0.23503363354465906]
    - [0.001518120517702158, 0.0]
    - [7.342335696499363e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.727882268086704e-05}
  stable: true
  collocation_multipliers:
  - [0.03964955825917384, 0.23503363354465906]
  - [0.03964955825917384, -0.23503363354465906]
  - [0.001518120517702158, 0.0]
  - [7.342335696499363e-09, 0.0]
  arclength: 4.5381863335448775
  newton_iterations: 8
- parameter: 8.182760954606431
  frequency_hz: 8.18276095461
  initial_state: [1.0840293451649905, -1.1341628286783023, 44.675320260786584, 3.436438214098042]
  metrics:
    stroke_amplitude_deg: 80.29020746062774
    mean_lift_N: 0.031121595123377362
    mean_lift_gf: 3.1735195121042725
    mean_drag_N: 0.018091594512350158
    lift_to_drag: 1.720224002485371
    lift_coefficient: 1.367884823280662
    aero_power_W: 0.09625607586626386
    damping_power_W: 0.0012774814020549833
    input_power_W: 0.09753518323930495
    rotation_amplitude_deg: 67.54562482695995
    alpha_midstroke_deg: 24.818029206823955
    flip_phase_deg: -15.30853282055751
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.062466443345843316, 0.23490951555193773]
    - [0.062466443345843316, -0.23490951555193773]
    - [0.0011496611337306422, 0.0]
    - [-6.204110920583666e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6670609846633843e-05}
  stable: true
  collocation_multipliers:
  - [0.062466443345843316, 0.23490951555193773]
  - [0.062466443345843316, -0.23490951555193773]
  - [0.0011496611337306422, 0.0]
  - [-6.204110920583666e-10, 0.0]
  arclength: 4.569785013161172
  newton_iterations: 4
- parameter: 8.215599680956252
  frequency_hz: 8.21559968096
  initial_state: [1.080186606051987, -1.13303696355699, 45.6293522931547, 3.96507741876983]
  metrics:
    stroke_amplitude_deg: 80.77130081469545
    mean_lift_N: 0.03169872150351576
    mean_lift_gf: 3.2323700247807112
    mean_drag_N: 0.01837447493626684
    lift_to_drag: 1.7251497859647695
    lift_coefficient: 1.3657198581398504
    aero_power_W: 0.0989221848165535
    damping_power_W: 0.001297679228104797
    input_power_W: 0.10022146043942118
    rotation_amplitude_deg: 67.58118335679073
    alpha_midstroke_deg: 24.748190681691142
    flip_phase_deg: -15.45217519583359
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.07813855329064243, 0.23577852051357617]
    - [0.07813855329064243, -0.23577852051357617]
    - [0.003829948970573262, 0.0]
    - [3.3657597517207637e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5928671921964622e-05}
  stable: true
  collocation_multipliers:
  - [0.07813855329064243, 0.23577852051357617]
  - [0.07813855329064243, -0.23577852051357617]
  - [0.003829948970573262, 0.0]
  - [3.3657597517207637e-09, 0.0]
  arclength: 4.610863296662355
  newton_iterations: 4
- parameter: 8.258357079983917
  frequency_hz: 8.25835707998
  initial_state: [1.0748210899911326, -1.1321581349504424, 46.90750867656712, 3.270137433026825]
  metrics:
    stroke_amplitude_deg: 81.42001939341579
    mean_lift_N: 0.03246311501873347
    mean_lift_gf: 3.3103164708369794
    mean_drag_N: 0.01874295317803229
    lift_to_drag: 1.7320170791858946
    lift_coefficient: 1.362238167237271
    aero_power_W: 0.1025049555247841
    damping_power_W: 0.0013266787101646506
    input_power_W: 0.10383319498601191
    rotation_amplitude_deg: 67.6278660849499
    alpha_midstroke_deg: 24.774169568661353
    flip_phase_deg: -15.659158528292382
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.0908129786122043, 0.2344084997370184]
    - [0.0908129786122043, -0.2344084997370184]
    - [0.003292596927787543, 0.0]
    - [3.453024705536712e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5031330427369154e-05}
  stable: true
  collocation_multipliers:
  - [0.0908129786122043, 0.2344084997370184]
  - [0.0908129786122043, -0.2344084997370184]
  - [0.003292596927787543, 0.0]
  - [3.453024705536712e-09, 0.0]
  arclength: 4.664265065213893
  newton_iterations: 4
- parameter: 8.31667755798551
  frequency_hz: 8.31667755799
  initial_state: [1.0663638715153558, -1.1318631762515932, 48.670156647669806, 1.6904213525921636]
  metrics:
    stroke_amplitude_deg: 82.26342942446286
    mean_lift_N: 0.03352077447090001
    mean_lift_gf: 3.4181677199553375
    mean_drag_N: 0.01926127893551212
    lift_to_drag: 1.740319247913366
    lift_coefficient: 1.3586677477488611
    aero_power_W: 0.107441972470333
    damping_power_W: 0.0013623682861162293
    input_power_W: 0.10880585456799258
    rotation_amplitude_deg: 67.68819016927173
    alpha_midstroke_deg: 24.77345273349299
    flip_phase_deg: -15.810586442640922
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.07016248325768958, 0.23254387163156182]
    - [0.07016248325768958, -0.23254387163156182]
    - [0.01389970653521664, 0.0]
    - [8.634101417478848e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3912960376561295e-05}
  stable: true
  collocation_multipliers:
  - [0.07016248325768958, 0.23254387163156182]
  - [0.07016248325768958, -0.23254387163156182]
  - [0.01389970653521664, 0.0]
  - [8.634101417478848e-10, 0.0]
  arclength: 4.733687364330893
  newton_iterations: 5
- parameter: 8.355938894688151
  frequency_hz: 8.35593889469
  initial_state: [1.059318177243814, -1.1320528073917286, 49.83755342433346, 0.5996572420507437]
  metrics:
    stroke_amplitude_deg: 82.71352050852131
    mean_lift_N: 0.03421853736787051
    mean_lift_gf: 3.489319733840864
    mean_drag_N: 0.0196257278147639
    lift_to_drag: 1.7435550768277157
    lift_coefficient: 1.359034527802935
    aero_power_W: 0.11062698045642397
    damping_power_W: 0.0013761830821414326
    input_power_W: 0.11200463143657738
    rotation_amplitude_deg: 67.7149740112122
    alpha_midstroke_deg: 24.73395899846637
    flip_phase_deg: -15.7525776846462
    flip_duration: 0.14
    floquet_multipliers:
    - [0.06901483353984586, 0.222264400467905]
    - [0.06901483353984586, -0.222264400467905]
    - [0.0016610677104176956, 0.0]
    - [3.762657263800913e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3105690301829757e-05}
  stable: true
  collocation_multipliers:
  - [0.06901483353984586, 0.222264400467905]
  - [0.06901483353984586, -0.222264400467905]
  - [0.0016610677104176956, 0.0]
  - [3.762657263800913e-09, 0.0]
  arclength: 4.778811858756943
  newton_iterations: 6
- parameter: 8.394320662627951
  frequency_hz: 8.39432066263
  initial_state: [1.0520699100006619, -1.1323408379910769, 50.99800002024909, -0.06885696678675723]
  metrics:
    stroke_amplitude_deg: 83.19446014920898
    mean_lift_N: 0.03490117800882659
    mean_lift_gf: 3.55892970676292
    mean_drag_N: 0.019966691469144756
    lift_to_drag: 1.7479700161020983
    lift_coefficient: 1.3576653389552666
    aero_power_W: 0.11389390105335422
    damping_power_W: 0.0013965527020609629
    input_power_W: 0.11529188702209237
    rotation_amplitude_deg: 67.75050184434434
    alpha_midstroke_deg: 24.6987192196073
    flip_phase_deg: -15.849865716935556
    flip_duration: 0.14
    floquet_multipliers:
    - [0.0903202613451661, 0.21908391784034928]
    - [0.0903202613451661, -0.21908391784034928]
    - [0.0016840900728188593, 0.0]
    - [5.2139214213914e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2431635167113731e-05}
  stable: true
  collocation_multipliers:
  - [0.0903202613451661, 0.21908391784034928]
  - [0.0903202613451661, -0.21908391784034928]
  - [0.0016840900728188593, 0.0]
  - [5.2139214213914e-09, 0.0]
  arclength: 4.823936353182993
  newton_iterations: 4
- parameter: 8.443705468424815
  frequency_hz: 8.44370546842
  initial_state: [1.0421636884454926, -1.1326753465482688, 52.50736756895664, -0.5503989360943268]
  metrics:
    stroke_amplitude_deg: 83.84260124525487
    mean_lift_N: 0.03578897762814831
    mean_lift_gf: 3.6494600733327194
    mean_drag_N: 0.020399308466577674
    lift_to_drag: 1.7544211210289382
    lift_coefficient: 1.3547720354059154
    aero_power_W: 0.11824805059597586
    damping_power_W: 0.0014275197014726889
    input_power_W: 0.11967696656648671
    rotation_amplitude_deg: 67.8012427255176
    alpha_midstroke_deg: 24.745019138834532
    flip_phase_deg: -16.04287203757342
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.10477095866648245, 0.21548888340735856]
    - [0.10477095866648245, -0.21548888340735856]
    - [0.004428247401040535, 0.0]
    - [-9.229056595910731e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1666982195696565e-05}
  stable: true
  collocation_multipliers:
  - [0.10477095866648245, 0.21548888340735856]
  - [0.10477095866648245, -0.21548888340735856]
  - [0.004428247401040535, 0.0]
  - [-9.229056595910731e-10, 0.0]
  arclength: 4.882598195936858
  newton_iterations: 4
- parameter: 8.508571075119576
  frequency_hz: 8.50857107512
  initial_state: [1.02788804191504, -1.1329930542650317, 54.498328295794046, -0.5768514881987573]
  metrics:
    stroke_amplitude_deg: 84.68966793113984
    mean_lift_N: 0.03696680588921914
    mean_lift_gf: 3.7695651307244717
    mean_drag_N: 0.02096899849952667
    lift_to_drag: 1.7629266314294214
    lift_coefficient: 1.3506734906867492
    aero_power_W: 0.12411162863212223
    damping_power_W: 0.0014700660060587359
    input_power_W: 0.12558306203720934
    rotation_amplitude_deg: 67.86703348568447
    alpha_midstroke_deg: 24.70583316791156
    flip_phase_deg: -16.287966910797408
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.11342410347223693, 0.2114480107450632]
    - [0.11342410347223693, -0.2114480107450632]
    - [0.0006388857117962479, 0.0]
    - [8.49081316923817e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0888403310072262e-05}
  stable: true
  collocation_multipliers:
  - [0.11342410347223693, 0.2114480107450632]
  - [0.11342410347223693, -0.2114480107450632]
  - [0.0006388857117962479, 0.0]
  - [8.49081316923817e-09, 0.0]
  arclength: 4.958858591516882
  newton_iterations: 4
- parameter: 8.598017529578241
  frequency_hz: 8.59801752958
  initial_state: [1.0050753888386106, -1.133336730161556, 57.190598001779314, 0.29561288092846627]
  metrics:
    stroke_amplitude_deg: 85.67804093908894
    mean_lift_N: 0.0385882879102212
    mean_lift_gf: 3.9349102813112737
    mean_drag_N: 0.021789231417592956
    lift_to_drag: 1.7709797638417129
    lift_coefficient: 1.3490634421387366
    aero_power_W: 0.13205811601421014
    damping_power_W: 0.0015130356179394236
    input_power_W: 0.1335724507093459
    rotation_amplitude_deg: 67.93963680326071
    alpha_midstroke_deg: 24.674398185394143
    flip_phase_deg: -16.308956621789505
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.09709097028631417, 0.2043808307624791]
    - [0.09709097028631417, -0.2043808307624791]
    - [0.002981684903706401, 0.0]
    - [9.67338323501298e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.725637206161279e-06}
  stable: true
  collocation_multipliers:
  - [0.09709097028631417, 0.2043808307624791]
  - [0.09709097028631417, -0.2043808307624791]
  - [0.002981684903706401, 0.0]
  - [9.67338323501298e-10, 0.0]
  arclength: 5.057997105770914
  newton_iterations: 7
- parameter: 8.650304153588134
  frequency_hz: 8.65030415359
  initial_state: [0.9902596795228038, -1.1336705323135245, 58.752895303809346, 2.054847955264918]
  metrics:
    stroke_amplitude_deg: 86.23145426995792
    mean_lift_N: 0.039521145913782585
    mean_lift_gf: 4.03003532437505
    mean_drag_N: 0.022254293239874233
    lift_to_drag: 1.7758886111453942
    lift_coefficient: 1.3475594154213857
    aero_power_W: 0.13679486842107727
    damping_power_W: 0.0015407813703392074
    input_power_W: 0.13833692000673942
    rotation_amplitude_deg: 67.98498746426459
    alpha_midstroke_deg: 24.68478989056588
    flip_phase_deg: -16.41138858129754
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.11456631035442136, 0.19744322673018685]
    - [0.11456631035442136, -0.19744322673018685]
    - [0.0010970535000316528, 0.0]
    - [4.7156426464358335e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.182041373171493e-06}
  stable: true
  collocation_multipliers:
  - [0.11456631035442136, 0.19744322673018685]
  - [0.11456631035442136, -0.19744322673018685]
  - [0.0010970535000316528, 0.0]
  - [4.7156426464358335e-09, 0.0]
  arclength: 5.117480214323333
  newton_iterations: 4
- parameter: 8.71771138798202
  frequency_hz: 8.71771138798
  initial_state: [0.9697800191061426, -1.134792868959649, 60.77104499985089, 5.187048307912315]
  metrics:
    stroke_amplitude_deg: 86.94893473980625
    mean_lift_N: 0.04072167553741695
    mean_lift_gf: 4.152455276513075
    mean_drag_N: 0.02284171500951812
    lift_to_drag: 1.7827766225280486
    lift_coefficient: 1.3446359094447728
    aero_power_W: 0.14305563766777563
    damping_power_W: 0.0015812999145178495
    input_power_W: 0.14463818564636588
    rotation_amplitude_deg: 68.0470531898583
    alpha_midstroke_deg: 24.818763600126474
    flip_phase_deg: -16.61458729878027
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.12707259274697652, 0.19119531109914936]
    - [0.12707259274697652, -0.19119531109914936]
    - [0.003948478226502953, 0.0]
    - [1.2531000923820419e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.628869802446895e-06}
  stable: true
  collocation_multipliers:
  - [0.12707259274697652, 0.19119531109914936]
  - [0.12707259274697652, -0.19119531109914936]
  - [0.003948478226502953, 0.0]
  - [1.2531000923820419e-09, 0.0]
  arclength: 5.194808255441478
  newton_iterations: 4
- parameter: 8.805853380749832
  frequency_hz: 8.80585338075
  initial_state: [0.9405279840363847, -1.1372282689666104, 63.470599870463765, 4.2252555760833825]
  metrics:
    stroke_amplitude_deg: 87.84407759859403
    mean_lift_N: 0.042282936381637756
    mean_lift_gf: 4.311659576067032
    mean_drag_N: 0.02360179189848753
    lift_to_drag: 1.791513820793724
    lift_coefficient: 1.3406327882450297
    aero_power_W: 0.15136057156090338
    damping_power_W: 0.001635904436074499
    input_power_W: 0.15299770460614023
    rotation_amplitude_deg: 68.12895162285915
    alpha_midstroke_deg: 24.85441746126
    flip_phase_deg: -16.878260432582316
    flip_duration: 0.13387500000000002
    floquet_multipliers:
    - [0.13652133639415492, 0.18308897729191664]
    - [0.13652133639415492, -0.18308897729191664]
    - [0.0018070925315983092, 0.0]
    - [-8.828396342860316e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.030245718513129e-06}
  stable: true
  collocation_multipliers:
  - [0.13652133639415492, 0.18308897729191664]
  - [0.13652133639415492, -0.18308897729191664]
  - [0.0018070925315983092, 0.0]
  - [-8.828396342860316e-10, 0.0]
  arclength: 5.295334708895066
  newton_iterations: 5
- parameter: 8.924038083643936
  frequency_hz: 8.92403808364
  initial_state: [0.8968494940964017, -1.136681298984945, 67.10807027338576, -6.048173331685561]
  metrics:
    stroke_amplitude_deg: 88.88372254035006
    mean_lift_N: 0.044352577366506024
    mean_lift_gf: 4.52270422279841
    mean_drag_N: 0.024628817432485413
    lift_to_drag: 1.8008407219749403
    lift_coefficient: 1.33740866704669
    aero_power_W: 0.16240412487720443
    damping_power_W: 0.001700283190734134
    input_power_W: 0.16410958990384142
    rotation_amplitude_deg: 68.22279925326107
    alpha_midstroke_deg: 24.824972516288817
    flip_phase_deg: -17.03441451635951
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.12957761153414799, 0.1799171427031302]
    - [0.12957761153414799, -0.1799171427031302]
    - [0.013418916541419391, 0.0]
    - [2.395124515844578e-12, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.157546067776935e-05}
  stable: true
  collocation_multipliers:
  - [0.12957761153414799, 0.1799171427031302]
  - [0.12957761153414799, -0.1799171427031302]
  - [0.013418916541419391, 0.0]
  - [2.395124515844578e-12, 0.0]
  arclength: 5.426019098384731
  newton_iterations: 13
- parameter: 8.994090103322423
  frequency_hz: 8.99409010332
  initial_state: [0.8684827851499396, -1.1346877400894488, 69.09582816499075, -3.467413346097279]
  metrics:
    stroke_amplitude_deg: 89.4061048674671
    mean_lift_N: 0.04554900514766447
    mean_lift_gf: 4.644705903408857
    mean_drag_N: 0.025232537958119226
    lift_to_drag: 1.8051693897485208
    lift_coefficient: 1.3364190261357949
    aero_power_W: 0.16885978554003123
    damping_power_W: 0.001734535826426471
    input_power_W: 0.17059955158517817
    rotation_amplitude_deg: 68.27595945782568
    alpha_midstroke_deg: 24.767492997420874
    flip_phase_deg: -17.076989427820056
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.13696852007558596, 0.17008805730409984]
    - [0.13696852007558596, -0.17008805730409984]
    - [0.0022295785868681572, 0.0]
    - [3.632454310519665e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.065786909681896e-05}
  stable: true
  collocation_multipliers:
  - [0.13696852007558596, 0.17008805730409984]
  - [0.13696852007558596, -0.17008805730409984]
  - [0.0022295785868681572, 0.0]
  - [3.632454310519665e-09, 0.0]
  arclength: 5.504429732078529
  newton_iterations: 6
- parameter: 9.063572310471534
  frequency_hz: 9.06357231047
  initial_state: [0.8387264921736101, -1.135160418047725, 70.98106059234492, 5.273931247429024]
  metrics:
    stroke_amplitude_deg: 89.89571338326185
    mean_lift_N: 0.04670799524241586
    mean_lift_gf: 4.762890002438739
    mean_drag_N: 0.025810156679735654
    lift_to_drag: 1.8096749981796019
    lift_coefficient: 1.3348332745754143
    aero_power_W: 0.17528561831563705
    damping_power_W: 0.001771423724303478
    input_power_W: 0.177062342292973
    rotation_amplitude_deg: 68.32612256363548
    alpha_midstroke_deg: 24.760432209491828
    flip_phase_deg: -17.182778794848392
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.1464000048684752, 0.16192057322101516]
    - [0.1464000048684752, -0.16192057322101516]
    - [2.3245192704968514e-05, 0.0]
    - [9.596990591749152e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9934389005734138e-05}
  stable: true
  collocation_multipliers:
  - [0.1464000048684752, 0.16192057322101516]
  - [0.1464000048684752, -0.16192057322101516]
  - [2.3245192704968514e-05, 0.0]
  - [9.596990591749152e-08, 0.0]
  arclength: 5.582840365772328
  newton_iterations: 7
- parameter: 9.104424206017113
  frequency_hz: 9.10442420602
  initial_state: [0.8205023508061489, -1.1370225043925912, 72.11699819066706, 7.865461083677064]
  metrics:
    stroke_amplitude_deg: 90.16686053192367
    mean_lift_N: 0.0473771434559506
    mean_lift_gf: 4.831124130661398
    mean_drag_N: 0.026142058463039207
    lift_to_drag: 1.8122958267779292
    lift_coefficient: 1.333775011497378
    aero_power_W: 0.1790555406140906
    damping_power_W: 0.0017937812181123044
    input_power_W: 0.18085466791752666
    rotation_amplitude_deg: 68.35707013681679
    alpha_midstroke_deg: 24.765219068381697
    flip_phase_deg: -17.25699404126731
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.15092190188423799, 0.15757843143993785]
    - [0.15092190188423799, -0.15757843143993785]
    - [0.0004773345349785679, 0.0]
    - [4.845547615557781e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9560117995953738e-05}
  stable: true
  collocation_multipliers:
  - [0.15092190188423799, 0.15757843143993785]
  - [0.15092190188423799, -0.15757843143993785]
  - [0.0004773345349785679, 0.0]
  - [4.845547615557781e-09, 0.0]
  arclength: 5.629886745988608
  newton_iterations: 5
- parameter: 9.157670231975322
  frequency_hz: 9.15767023198
  initial_state: [0.7959258571236276, -1.1391417899903962, 73.68600525703631, 2.4405631842514217]
  metrics:
    stroke_amplitude_deg: 90.49860162159065
    mean_lift_N: 0.04823491459372063
    mean_lift_gf: 4.918592444282261
    mean_drag_N: 0.026566896029244468
    lift_to_drag: 1.8156021893044756
    lift_coefficient: 1.3323561989694555
    aero_power_W: 0.18394291106369784
    damping_power_W: 0.001823196736816128
    input_power_W: 0.18577151582390855
    rotation_amplitude_deg: 68.4018635690872
    alpha_midstroke_deg: 24.77393720400241
    flip_phase_deg: -17.35800820689975
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.15594449680315747, 0.15185395730853374]
    - [0.15594449680315747, -0.15185395730853374]
    - [0.0012834875535745565, 0.0]
    - [-1.8058227242588446e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9111155015333567e-05}
  stable: true
  collocation_multipliers:
  - [0.15594449680315747, 0.15185395730853374]
  - [0.15594449680315747, -0.15185395730853374]
  - [0.0012834875535745565, 0.0]
  - [-1.8058227242588446e-09, 0.0]
  arclength: 5.691047040269771
  newton_iterations: 6
- parameter: 9.210764171316265
  frequency_hz: 9.21076417132
  initial_state: [0.7704814904395917, -1.138356441687226, 75.25439651644099, -6.721923704118172]
  metrics:
    stroke_amplitude_deg: 90.80316346771572
    mean_lift_N: 0.049072856214298875
    mean_lift_gf: 5.004038709885524
    mean_drag_N: 0.026981760831240292
    lift_to_drag: 1.8187417982550957
    lift_coefficient: 1.33094657612646
    aero_power_W: 0.18877289941569506
    damping_power_W: 0.0018525936224725046
    input_power_W: 0.19063096565873472
    rotation_amplitude_deg: 68.44114176430006
    alpha_midstroke_deg: 24.742435126857707
    flip_phase_deg: -17.459213072645827
    flip_duration: 0.133
    floquet_multipliers:
    - [0.16067985950137825, 0.1469321079801934]
    - [0.16067985950137825, -0.1469321079801934]
    - [0.0019146571768602998, 0.0]
    - [1.5215200922041192e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8707930782639655e-05}
  stable: true
  collocation_multipliers:
  - [0.16067985950137825, 0.1469321079801934]
  - [0.16067985950137825, -0.1469321079801934]
  - [0.0019146571768602998, 0.0]
  - [1.5215200922041192e-09, 0.0]
  arclength: 5.752207334550934
  newton_iterations: 6
- parameter: 9.263638212272154
  frequency_hz: 9.26363821227
  initial_state: [0.7442589851596247, -1.1356249464146406, 76.66342237388722, -6.669039126376228]
  metrics:
    stroke_amplitude_deg: 91.07918555141958
    mean_lift_N: 0.04988873203093215
    mean_lift_gf: 5.08723488968528
    mean_drag_N: 0.02738619766558859
    lift_to_drag: 1.8216742842551865
    lift_coefficient: 1.329577292746862
    aero_power_W: 0.19352492788115117
    damping_power_W: 0.0018817289247674573
    input_power_W: 0.1954121948813391
    rotation_amplitude_deg: 68.47848530977456
    alpha_midstroke_deg: 24.781208138901505
    flip_phase_deg: -17.558107298718685
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16487439098871523, 0.14155709710226627]
    - [0.16487439098871523, -0.14155709710226627]
    - [0.002368129290284893, 0.0]
    - [1.017474366160156e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8340480100725647e-05}
  stable: true
  collocation_multipliers:
  - [0.16487439098871523, 0.14155709710226627]
  - [0.16487439098871523, -0.14155709710226627]
  - [0.002368129290284893, 0.0]
  - [1.017474366160156e-09, 0.0]
  arclength: 5.813367628832097
  newton_iterations: 6
- parameter: 9.316066845946208
  frequency_hz: 9.31606684595
  initial_state: [0.7174470016894873, -1.1349317082496493, 77.9221218082571, 3.205638966400963]
  metrics:
    stroke_amplitude_deg: 91.32506018001664
    mean_lift_N: 0.0506781399781778
    mean_lift_gf: 5.167732097931281
    mean_drag_N: 0.027778121415238766
    lift_to_drag: 1.824390469773681
    lift_coefficient: 1.3282753453280114
    aero_power_W: 0.19816877610851652
    damping_power_W: 0.0019104168452697499
    input_power_W: 0.20008479914158808
    rotation_amplitude_deg: 68.51928370889634
    alpha_midstroke_deg: 24.77404698046727
    flip_phase_deg: -17.65314441902776
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.16887405110783035, 0.1363829389715017]
    - [0.16887405110783035, -0.1363829389715017]
    - [0.0026530954217107105, 0.0]
    - [1.1278890207502777e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8019059048284546e-05}
  stable: true
  collocation_multipliers:
  - [0.16887405110783035, 0.1363829389715017]
  - [0.16887405110783035, -0.1363829389715017]
  - [0.0026530954217107105, 0.0]
  - [1.1278890207502777e-09, 0.0]
  arclength: 5.87452792311326
  newton_iterations: 6
- parameter: 9.368505709206987
  frequency_hz: 9.36850570921
  initial_state: [0.6898707558793965, -1.1378334249808908, 79.21077159604349, 10.146806558722727]
  metrics:
    stroke_amplitude_deg: 91.54292601255929
    mean_lift_N: 0.051446688000538185
    mean_lift_gf: 5.246102185816582
    mean_drag_N: 0.02816057581126237
    lift_to_drag: 1.8269046892131697
    lift_coefficient: 1.3270270063543148
    aero_power_W: 0.20273333624866605
    damping_power_W: 0.0019388150987445201
    input_power_W: 0.20467782784803623
    rotation_amplitude_deg: 68.55607097901834
    alpha_midstroke_deg: 24.72527019340514
    flip_phase_deg: -17.744663317287255
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.17269453983020278, 0.13090974428931104]
    - [0.17269453983020278, -0.13090974428931104]
    - [0.00282003451823412, 0.0]
    - [1.0206865036803696e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7733832654699696e-05}
  stable: true
  collocation_multipliers:
  - [0.17269453983020278, 0.13090974428931104]
  - [0.17269453983020278, -0.13090974428931104]
  - [0.00282003451823412, 0.0]
  - [1.0206865036803696e-09, 0.0]
  arclength: 5.935688217394423
  newton_iterations: 6
- parameter: 9.420081129854795
  frequency_hz: 9.42008112985
  initial_state: [0.6619857429927728, -1.1406549187502748, 80.6257679539005, 2.3644453889926753]
  metrics:
    stroke_amplitude_deg: 91.72928556640316
    mean_lift_N: 0.052180535765773216
    mean_lift_gf: 5.320933832223361
    mean_drag_N: 0.028524655084432485
    lift_to_drag: 1.829313469744673
    lift_coefficient: 1.325854285662773
    aero_power_W: 0.20713383564099594
    damping_power_W: 0.001966403697427495
    input_power_W: 0.2091052644471087
    rotation_amplitude_deg: 68.5871500558417
    alpha_midstroke_deg: 24.73560286465945
    flip_phase_deg: -17.830603858743775
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1762425739220042, 0.12568038350793612]
    - [0.1762425739220042, -0.12568038350793612]
    - [0.0029035449084907758, 0.0]
    - [7.65036808095921e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.403147858830363e-05}
  stable: true
  collocation_multipliers:
  - [0.1762425739220042, 0.12568038350793612]
  - [0.1762425739220042, -0.12568038350793612]
  - [0.0029035449084907758, 0.0]
  - [7.65036808095921e-10, 0.0]
  arclength: 5.996848511675586
  newton_iterations: 8
- parameter: 9.449835999033711
  frequency_hz: 9.44983599903
  initial_state: [0.6455403787567835, -1.1403284272452683, 81.4554788509306, -5.587828282613124]
  metrics:
    stroke_amplitude_deg: 91.82425031164657
    mean_lift_N: 0.052593693994468525
    mean_lift_gf: 5.363064246655945
    mean_drag_N: 0.02873132987868636
    lift_to_drag: 1.8305346190565261
    lift_coefficient: 1.3252045578411884
    aero_power_W: 0.20962818799701294
    damping_power_W: 0.001982169338603037
    input_power_W: 0.21161541386395402
    rotation_amplitude_deg: 68.6097808366119
    alpha_midstroke_deg: 24.776772719944702
    flip_phase_deg: -17.878917812710142
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17827816604393532, 0.12248726218198096]
    - [0.17827816604393532, -0.12248726218198096]
    - [0.002937645306609665, 0.0]
    - [7.047135723402803e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3894896150133652e-05}
  stable: true
  collocation_multipliers:
  - [0.17827816604393532, 0.12248726218198096]
  - [0.17827816604393532, -0.12248726218198096]
  - [0.002937645306609665, 0.0]
  - [7.047135723402803e-10, 0.0]
  arclength: 6.033544688244284
  newton_iterations: 4
- parameter: 9.488775912355248
  frequency_hz: 9.48877591236
  initial_state: [0.6236377223756141, -1.1377726232968277, 82.44916742766632, -11.067131566789808]
  metrics:
    stroke_amplitude_deg: 91.9344874190293
    mean_lift_N: 0.05312244784488456
    mean_lift_gf: 5.416982134050319
    mean_drag_N: 0.028996448028009318
    lift_to_drag: 1.832032937053896
    lift_coefficient: 1.3243822487940808
    aero_power_W: 0.21283940458543632
    damping_power_W: 0.0020026159655430168
    input_power_W: 0.21484711110424148
    rotation_amplitude_deg: 68.63547779741852
    alpha_midstroke_deg: 24.73329037656057
    flip_phase_deg: -17.94031261545451
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18090393097707136, 0.11830664574461708]
    - [0.18090393097707136, -0.11830664574461708]
    - [0.0029497088192398887, 0.0]
    - [7.234328701322723e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.369384087122702e-05}
  stable: true
  collocation_multipliers:
  - [0.18090393097707136, 0.11830664574461708]
  - [0.18090393097707136, -0.11830664574461708]
  - [0.0029497088192398887, 0.0]
  - [7.234328701322723e-10, 0.0]
  arclength: 6.081249717783591
  newton_iterations: 5
- parameter: 9.54015737214852
  frequency_hz: 9.54015737215
  initial_state: [0.5941494332990362, -1.1347463651117633, 83.53541602709412, -2.527834072031555]
  metrics:
    stroke_amplitude_deg: 92.0553895493273
    mean_lift_N: 0.053798549546292034
    mean_lift_gf: 5.485925320705035
    mean_drag_N: 0.02933658307427134
    lift_to_drag: 1.8338382970535596
    lift_coefficient: 1.3233466435535006
    aero_power_W: 0.21697759226553034
    damping_power_W: 0.0020292657506426216
    input_power_W: 0.21901199604514182
    rotation_amplitude_deg: 68.66648422932944
    alpha_midstroke_deg: 24.71813471668851
    flip_phase_deg: -18.018429067955868
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18431432258674627, 0.11260093021687578]
    - [0.18431432258674627, -0.11260093021687578]
    - [0.0029397942202217258, 0.0]
    - [7.355584760693604e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3460034434808224e-05}
  stable: true
  collocation_multipliers:
  - [0.18431432258674627, 0.11260093021687578]
  - [0.18431432258674627, -0.11260093021687578]
  - [0.0029397942202217258, 0.0]
  - [7.355584760693604e-10, 0.0]
  arclength: 6.143266256184691
  newton_iterations: 7
- parameter: 9.569282891125544
  frequency_hz: 9.56928289113
  initial_state: [0.5771630496369843, -1.1351791620974856, 84.10054449300213, 6.211804992625988]
  metrics:
    stroke_amplitude_deg: 92.11138628766781
    mean_lift_N: 0.054170446351525944
    mean_lift_gf: 5.5238482408902065
    mean_drag_N: 0.029524261051378994
    lift_to_drag: 1.8347773804484702
    lift_coefficient: 1.3227859123419639
    aero_power_W: 0.21926988962109822
    damping_power_W: 0.002044211973081188
    input_power_W: 0.22131926738037286
    rotation_amplitude_deg: 68.68618152402297
    alpha_midstroke_deg: 24.769596099232306
    flip_phase_deg: -18.061266947315847
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18635952653050933, 0.10870211863579453]
    - [0.18635952653050933, -0.10870211863579453]
    - [0.0029343462652452524, 0.0]
    - [7.033530245680783e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.334087878832602e-05}
  stable: true
  collocation_multipliers:
  - [0.18635952653050933, 0.10870211863579453]
  - [0.18635952653050933, -0.10870211863579453]
  - [0.0029343462652452524, 0.0]
  - [7.033530245680783e-10, 0.0]
  arclength: 6.180476179225351
  newton_iterations: 4
- parameter: 9.6075646404207
  frequency_hz: 9.60756464042
  initial_state: [0.5545551795874136, -1.138276562795562, 84.8972388201599, 13.280817014445892]
  metrics:
    stroke_amplitude_deg: 92.1713088112965
    mean_lift_N: 0.05464624669437886
    mean_lift_gf: 5.572366373264964
    mean_drag_N: 0.029765131475238186
    lift_to_drag: 1.8359148435087358
    lift_coefficient: 1.3220709741442769
    aero_power_W: 0.22221973163445333
    damping_power_W: 0.0020636531869816597
    input_power_W: 0.22428858768054752
    rotation_amplitude_deg: 68.70928460967899
    alpha_midstroke_deg: 24.74170920582409
    flip_phase_deg: -18.116064668557836
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18871070659373496, 0.10470663973068862]
    - [0.18871070659373496, -0.10470663973068862]
    - [0.002847270165509197, 0.0]
    - [6.91998180037117e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3197163825127528e-05}
  stable: true
  collocation_multipliers:
  - [0.18871070659373496, 0.10470663973068862]
  - [0.18871070659373496, -0.10470663973068862]
  - [0.002847270165509197, 0.0]
  - [6.91998180037117e-10, 0.0]
  arclength: 6.228849079178208
  newton_iterations: 5
- parameter: 9.658048867823934
  frequency_hz: 9.65804886782
  initial_state: [0.5241996607575052, -1.142256832130045, 86.14363783376906, 3.6673167076266466]
  metrics:
    stroke_amplitude_deg: 92.2263235003571
    mean_lift_N: 0.05525028160712354
    mean_lift_gf: 5.6339607926380095
    mean_drag_N: 0.030072239656845138
    lift_to_drag: 1.837251971837997
    lift_coefficient: 1.321169312139668
    aero_power_W: 0.22599403992525963
    damping_power_W: 0.002088957153537677
    input_power_W: 0.22808824986639917
    rotation_amplitude_deg: 68.73760349844393
    alpha_midstroke_deg: 24.74630900533987
    flip_phase_deg: -18.185931468666684
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1919565550611878, 0.09860886854419171]
    - [0.1919565550611878, -0.09860886854419171]
    - [0.0027107022144791638, 0.0]
    - [7.517142543107546e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.302962824670089e-05}
  stable: true
  collocation_multipliers:
  - [0.1919565550611878, 0.09860886854419171]
  - [0.1919565550611878, -0.09860886854419171]
  - [0.0027107022144791638, 0.0]
  - [7.517142543107546e-10, 0.0]
  arclength: 6.291733849116923
  newton_iterations: 7
- parameter: 9.686291794217306
  frequency_hz: 9.68629179422
  initial_state: [0.5069324843719053, -1.141911907073248, 86.86788350855178, -7.023833613352539]
  metrics:
    stroke_amplitude_deg: 92.24516323697847
    mean_lift_N: 0.05557614673917244
    mean_lift_gf: 5.667189788477455
    mean_drag_N: 0.030238625867633956
    lift_to_drag: 1.8379190569852781
    lift_coefficient: 1.3206833439139447
    aero_power_W: 0.22804471323588685
    damping_power_W: 0.0021029431910159707
    input_power_W: 0.2301529379800253
    rotation_amplitude_deg: 68.75497261090659
    alpha_midstroke_deg: 24.745620167373925
    flip_phase_deg: -18.22392272337163
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19376577946115134, 0.09498368442016461]
    - [0.19376577946115134, -0.09498368442016461]
    - [0.0025995234902358656, 0.0]
    - [7.910979822413038e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.294801521478981e-05}
  stable: true
  collocation_multipliers:
  - [0.19376577946115134, 0.09498368442016461]
  - [0.19376577946115134, -0.09498368442016461]
  - [0.0025995234902358656, 0.0]
  - [7.910979822413038e-10, 0.0]
  arclength: 6.329464711080152
  newton_iterations: 4
- parameter: 9.723757291663217
  frequency_hz: 9.72375729166
  initial_state: [0.48371598127347093, -1.1385484744335235, 87.71253768341406, -14.839062010586952]
  metrics:
    stroke_amplitude_deg: 92.25793212498203
    mean_lift_N: 0.05599487311981827
    mean_lift_gf: 5.709887996392068
    mean_drag_N: 0.030453473078924303
    lift_to_drag: 1.838702369831512
    lift_coefficient: 1.3200342010320043
    aero_power_W: 0.23069876786121676
    damping_power_W: 0.0021214270845875093
    input_power_W: 0.23282562948540106
    rotation_amplitude_deg: 68.77673381319924
    alpha_midstroke_deg: 24.72443886431182
    flip_phase_deg: -18.27487310108634
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19616023797564835, 0.09004840474037548]
    - [0.19616023797564835, -0.09004840474037548]
    - [0.002437430938644919, 0.0]
    - [7.901745312944567e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3341672516026685e-05}
  stable: true
  collocation_multipliers:
  - [0.19616023797564835, 0.09004840474037548]
  - [0.19616023797564835, -0.09004840474037548]
  - [0.002437430938644919, 0.0]
  - [7.901745312944567e-10, 0.0]
  arclength: 6.37851483163235
  newton_iterations: 8
- parameter: 9.74573306187267
  frequency_hz: 9.74573306187
  initial_state: [0.46996179406841737, -1.1361304163199857, 88.11060300416887, -12.736614529743289]
  metrics:
    stroke_amplitude_deg: 92.25770816390768
    mean_lift_N: 0.05623276403923577
    mean_lift_gf: 5.734146119137093
    mean_drag_N: 0.03057584298109506
    lift_to_drag: 1.839123914719352
    lift_coefficient: 1.3196770227780767
    aero_power_W: 0.2322137210414562
    damping_power_W: 0.0021321057467619444
    input_power_W: 0.23435125818401994
    rotation_amplitude_deg: 68.7871740787211
    alpha_midstroke_deg: 24.744679531517647
    flip_phase_deg: -18.303333954465828
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1975499621768411, 0.08703597030250046]
    - [0.1975499621768411, -0.08703597030250046]
    - [0.0022997321157922435, 0.0]
    - [8.381473093940388e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3176303143737326e-05}
  stable: true
  collocation_multipliers:
  - [0.1975499621768411, 0.08703597030250046]
  - [0.1975499621768411, -0.08703597030250046]
  - [0.0022997321157922435, 0.0]
  - [8.381473093940388e-10, 0.0]
  arclength: 6.407944903963668
  newton_iterations: 4
- parameter: 9.774283974712954
  frequency_hz: 9.77428397471
  initial_state: [0.4519618215547883, -1.1342497390394648, 88.54265501727217, -3.473092436262858]
  metrics:
    stroke_amplitude_deg: 92.24961663651166
    mean_lift_N: 0.05653327635184242
    mean_lift_gf: 5.7647898468735415
    mean_drag_N: 0.03073092965382998
    lift_to_drag: 1.8396214168807843
    lift_coefficient: 1.3192213811601576
    aero_power_W: 0.23413725047163983
    damping_power_W: 0.002145878755593949
    input_power_W: 0.23628855338560092
    rotation_amplitude_deg: 68.80301872130866
    alpha_midstroke_deg: 24.763642499482586
    flip_phase_deg: -18.339848699815246
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1993599208650439, 0.08300009054915918]
    - [0.1993599208650439, -0.08300009054915918]
    - [0.0020866526670485688, 0.0]
    - [1.0031348934666808e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.295565438709367e-05}
  stable: true
  collocation_multipliers:
  - [0.1993599208650439, 0.08300009054915918]
  - [0.1993599208650439, -0.08300009054915918]
  - [0.0020866526670485688, 0.0]
  - [1.0031348934666808e-09, 0.0]
  arclength: 6.446203997994382
  newton_iterations: 4
- parameter: 9.811780436160273
  frequency_hz: 9.81178043616
  initial_state: [0.42804371354951226, -1.135545538224482, 89.07624280139889, 11.81107370887492]
  metrics:
    stroke_amplitude_deg: 92.22389884034102
    mean_lift_N: 0.056912455158198275
    mean_lift_gf: 5.80345532451941
    mean_drag_N: 0.030931037841230965
    lift_to_drag: 1.839978841005269
    lift_coefficient: 1.3186735435894779
    aero_power_W: 0.23658456300391847
    damping_power_W: 0.0021639636096490063
    input_power_W: 0.23875149998033068
    rotation_amplitude_deg: 68.82488269654888
    alpha_midstroke_deg: 24.71611747753291
    flip_phase_deg: -18.38691158871164
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2017024102266436, 0.07736138319375227]
    - [0.2017024102266436, -0.07736138319375227]
    - [0.0017242182690734632, 0.0]
    - [1.1489544082034775e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2453813959066075e-05}
  stable: true
  collocation_multipliers:
  - [0.2017024102266436, 0.07736138319375227]
  - [0.2017024102266436, -0.07736138319375227]
  - [0.0017242182690734632, 0.0]
  - [1.1489544082034775e-09, 0.0]
  arclength: 6.49594082023431
  newton_iterations: 7
- parameter: 9.8330519570992
  frequency_hz: 9.8330519571
  initial_state: [0.4144155771737464, -1.13808606055531, 89.42139177263402, 17.251752705951947]
  metrics:
    stroke_amplitude_deg: 92.20343134425715
    mean_lift_N: 0.05711992087323135
    mean_lift_gf: 5.824610939845039
    mean_drag_N: 0.031039073874830566
    lift_to_drag: 1.8402585432663188
    lift_coefficient: 1.318345779598542
    aero_power_W: 0.2379310461600315
    damping_power_W: 0.002174058837768058
    input_power_W: 0.24010804833008365
    rotation_amplitude_deg: 68.83574416686096
    alpha_midstroke_deg: 24.736171477191775
    flip_phase_deg: -18.413866014684487
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20303622234041135, 0.07401007517171365]
    - [0.20303622234041135, -0.07401007517171365]
    - [0.0014943853784521231, 0.0]
    - [1.3351978820318376e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2258365783915437e-05}
  stable: true
  collocation_multipliers:
  - [0.20303622234041135, 0.07401007517171365]
  - [0.20303622234041135, -0.07401007517171365]
  - [0.0014943853784521231, 0.0]
  - [1.3351978820318376e-09, 0.0]
  arclength: 6.525782913578267
  newton_iterations: 4
- parameter: 9.860779164874378
  frequency_hz: 9.86077916487
  initial_state: [0.39652273591042486, -1.1419344885272302, 89.97122403913536, 15.449731011420962]
  metrics:
    stroke_amplitude_deg: 92.16938611171001
    mean_lift_N: 0.0573815823921589
    mean_lift_gf: 5.851292989161324
    mean_drag_N: 0.031175816449302843
    lift_to_drag: 1.8405799407201116
    lift_coefficient: 1.31792056947122
    aero_power_W: 0.23963981311109395
    damping_power_W: 0.0021871475674744584
    input_power_W: 0.24182990039312138
    rotation_amplitude_deg: 68.84717878310404
    alpha_midstroke_deg: 24.756636291087183
    flip_phase_deg: -18.449129343777148
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20477502004535075, 0.069414372992913]
    - [0.20477502004535075, -0.069414372992913]
    - [0.00117270626877733, 0.0]
    - [1.7850083752308414e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2156125227687446e-05}
  stable: true
  collocation_multipliers:
  - [0.20477502004535075, 0.069414372992913]
  - [0.20477502004535075, -0.069414372992913]
  - [0.00117270626877733, 0.0]
  - [1.7850083752308414e-09, 0.0]
  arclength: 6.564577634925411
  newton_iterations: 5
- parameter: 9.896886532101993
  frequency_hz: 9.8968865321
  initial_state: [0.3729698118359344, -1.1443732313026809, 90.80839459095361, -0.6379428509161059]
  metrics:
    stroke_amplitude_deg: 92.11247989369599
    mean_lift_N: 0.05770702811363369
    mean_lift_gf: 5.884479217024539
    mean_drag_N: 0.03134670587376865
    lift_to_drag: 1.8409279860543089
    lift_coefficient: 1.3173681169356968
    aero_power_W: 0.24178400346119996
    damping_power_W: 0.0022040915480869474
    input_power_W: 0.24399101704743534
    rotation_amplitude_deg: 68.86652252107578
    alpha_midstroke_deg: 24.75815047937319
    flip_phase_deg: -18.495799378952515
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.20702376399510905, 0.06293102782488369]
    - [0.20702376399510905, -0.06293102782488369]
    - [0.0007265416333172261, 0.0]
    - [2.8375051994970363e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1976007083318124e-05}
  stable: true
  collocation_multipliers:
  - [0.20702376399510905, 0.06293102782488369]
  - [0.20702376399510905, -0.06293102782488369]
  - [0.0007265416333172261, 0.0]
  - [2.8375051994970363e-09, 0.0]
  arclength: 6.6150107726766985
  newton_iterations: 5
- parameter: 9.919106106422944
  frequency_hz: 9.91910610642
  initial_state: [0.3583285447705085, -1.1431904605548224, 91.31129125927235, -12.320307454694012]
  metrics:
    stroke_amplitude_deg: 92.07048866227224
    mean_lift_N: 0.05789843855973304
    mean_lift_gf: 5.903997650546623
    mean_drag_N: 0.03144767023952181
    lift_to_drag: 1.8411042254878796
    lift_coefficient: 1.3170232880501265
    aero_power_W: 0.2430566337895945
    damping_power_W: 0.002214473487196731
    input_power_W: 0.2452740200641011
    rotation_amplitude_deg: 68.87816523189873
    alpha_midstroke_deg: 24.75055820432156
    flip_phase_deg: -18.52523452663805
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.20839752492613256, 0.05858175486170789]
    - [0.20839752492613256, -0.05858175486170789]
    - [0.00045990139657217205, 0.0]
    - [4.2855654593897175e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.187564548869633e-05}
  stable: true
  collocation_multipliers:
  - [0.20839752492613256, 0.05858175486170789]
  - [0.20839752492613256, -0.05858175486170789]
  - [0.00045990139657217205, 0.0]
  - [4.2855654593897175e-09, 0.0]
  arclength: 6.647792312215035
  newton_iterations: 4
- parameter: 9.948838995990199
  frequency_hz: 9.94883899599
  initial_state: [0.3385330188908965, -1.1390122922975414, 91.85821959669394, -20.291062439028504]
  metrics:
    stroke_amplitude_deg: 92.00502569003062
    mean_lift_N: 0.058143049537452404
    mean_lift_gf: 5.928941028531905
    mean_drag_N: 0.031577447825214815
    lift_to_drag: 1.8412840030417141
    lift_coefficient: 1.3165654996061298
    aero_power_W: 0.24470178938634773
    damping_power_W: 0.002228406979666456
    input_power_W: 0.24693244568210163
    rotation_amplitude_deg: 68.89219388479195
    alpha_midstroke_deg: 24.478285041349313
    flip_phase_deg: -18.566281794687622
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21018435017889037, 0.05116909255736131]
    - [0.21018435017889037, -0.05116909255736131]
    - [0.00017112102583662225, 0.0]
    - [-1.6805730937440447e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.109034178241582e-06}
  stable: true
  collocation_multipliers:
  - [0.21018435017889037, 0.05116909255736131]
  - [0.21018435017889037, -0.05116909255736131]
  - [0.00017112102583662225, 0.0]
  - [-1.6805730937440447e-09, 0.0]
  arclength: 6.690408313614872
  newton_iterations: 7
- parameter: 9.965935781467673
  frequency_hz: 9.96593578147
  initial_state: [0.32709865751848916, -1.1362435655365573, 92.082663233224, -18.378806184577293]
  metrics:
    stroke_amplitude_deg: 91.96338767583325
    mean_lift_N: 0.05827813333896107
    mean_lift_gf: 5.942715742782813
    mean_drag_N: 0.03164916952086226
    lift_to_drag: 1.8413795439575666
    lift_coefficient: 1.3162916098405737
    aero_power_W: 0.24561742448504068
    damping_power_W: 0.0022363927888219438
    input_power_W: 0.24785606602603227
    rotation_amplitude_deg: 68.89928022643313
    alpha_midstroke_deg: 24.503299274737643
    flip_phase_deg: -18.590728381612255
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2110734997118281, 0.047769071653402426]
    - [0.2110734997118281, -0.047769071653402426]
    - [4.849732838498945e-05, 0.0]
    - [-1.346639677490698e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.072814741674844e-06}
  stable: true
  collocation_multipliers:
  - [0.2110734997118281, 0.047769071653402426]
  - [0.2110734997118281, -0.047769071653402426]
  - [4.849732838498945e-05, 0.0]
  - [-1.346639677490698e-08, 0.0]
  arclength: 6.715977914454775
  newton_iterations: 4
- parameter: 9.988094850819635
  frequency_hz: 9.98809485082
  initial_state: [0.3122284470187012, -1.1336117717822691, 92.29432933051396, -9.704735004463972]
  metrics:
    stroke_amplitude_deg: 91.90490594555872
    mean_lift_N: 0.058446742299793346
    mean_lift_gf: 5.959909071884216
    mean_drag_N: 0.031738970693509304
    lift_to_drag: 1.841481970672283
    lift_coefficient: 1.3159220826406954
    aero_power_W: 0.24677084149744505
    damping_power_W: 0.002246745051283485
    input_power_W: 0.2490198094946586
    rotation_amplitude_deg: 68.9103613773739
    alpha_midstroke_deg: 24.500208063065575
    flip_phase_deg: -18.623809001947834
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2126788463299087, 0.04222995536420967]
    - [0.2126788463299087, -0.04222995536420967]
    - [1.0984223071200206e-06, 5.359107947585386e-07]
    - [1.0984223071200206e-06, -5.359107947585386e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.92678351404451e-06}
  stable: true
  collocation_multipliers:
  - [0.2126788463299087, 0.04222995536420967]
  - [0.2126788463299087, -0.04222995536420967]
  - [1.0984223071200206e-06, 5.359107947585386e-07]
  - [1.0984223071200206e-06, -5.359107947585386e-07]
  arclength: 6.749218395546648
  newton_iterations: 4
- parameter: 10.016688324447431
  frequency_hz: 10.0166883244
  initial_state: [0.2929362460891898, -1.1330244094942596, 92.52537018894563, 5.188010957428664]
  metrics:
    stroke_amplitude_deg: 91.82010578348113
    mean_lift_N: 0.05865081275793641
    mean_lift_gf: 5.980718467360048
    mean_drag_N: 0.031849437703398494
    lift_to_drag: 1.8415022991654912
    lift_coefficient: 1.3154147491809738
    aero_power_W: 0.24820372752742442
    damping_power_W: 0.0022603277747068606
    input_power_W: 0.25045997388143837
    rotation_amplitude_deg: 68.92257512739323
    alpha_midstroke_deg: 24.439518488101797
    flip_phase_deg: -18.670350207419332
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21454326122747253, 0.03300407224280124]
    - [0.21454326122747253, -0.03300407224280124]
    - [0.00035776743071406494, 0.0]
    - [5.236517523884108e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.629570038542808e-05}
  stable: true
  collocation_multipliers:
  - [0.21454326122747253, 0.03300407224280124]
  - [0.21454326122747253, -0.03300407224280124]
  - [0.00035776743071406494, 0.0]
  - [5.236517523884108e-09, 0.0]
  arclength: 6.792431020966084
  newton_iterations: 8
- parameter: 10.03241266942937
  frequency_hz: 10.0324126694
  initial_state: [0.2823664855257718, -1.1341994317895012, 92.66092361524147, 13.269064852058484]
  metrics:
    stroke_amplitude_deg: 91.77286086580365
    mean_lift_N: 0.05876096916681133
    mean_lift_gf: 5.991951294969366
    mean_drag_N: 0.031904978741277464
    lift_to_drag: 1.8417492029477078
    lift_coefficient: 1.3151103774346458
    aero_power_W: 0.2489638704917381
    damping_power_W: 0.0022675663922120002
    input_power_W: 0.2512326632494013
    rotation_amplitude_deg: 68.93051010219591
    alpha_midstroke_deg: 24.509416895719866
    flip_phase_deg: -18.697034821507717
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21558922385039253, 0.02677080436447811]
    - [0.21558922385039253, -0.02677080436447811]
    - [0.0006816169036213158, 0.0]
    - [3.3084567191805323e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.881393348061584e-06}
  stable: true
  collocation_multipliers:
  - [0.21558922385039253, 0.02677080436447811]
  - [0.21558922385039253, -0.02677080436447811]
  - [0.0006816169036213158, 0.0]
  - [3.3084567191805323e-09, 0.0]
  arclength: 6.818358596217745
  newton_iterations: 7
- parameter: 10.04585079159005
  frequency_hz: 10.0458507916
  initial_state: [0.2733931972615416, -1.1360084927422727, 92.78580902956602, 19.615084157023492]
  metrics:
    stroke_amplitude_deg: 91.73174157420513
    mean_lift_N: 0.058853040111355635
    mean_lift_gf: 6.001339918458967
    mean_drag_N: 0.03195324626749679
    lift_to_drag: 1.8418485439215488
    lift_coefficient: 1.3148274071377386
    aero_power_W: 0.24959727218766734
    damping_power_W: 0.002273628549978237
    input_power_W: 0.2518792210797392
    rotation_amplitude_deg: 68.93543616891904
    alpha_midstroke_deg: 24.448379447913226
    flip_phase_deg: -18.720944075679974
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21645880377987653, 0.01985986543008998]
    - [0.21645880377987653, -0.01985986543008998]
    - [0.0011128062738394308, 0.0]
    - [2.044827157942799e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3033062663773544e-05}
  stable: true
  collocation_multipliers:
  - [0.21645880377987653, 0.01985986543008998]
  - [0.21645880377987653, -0.01985986543008998]
  - [0.0011128062738394308, 0.0]
  - [2.044827157942799e-09, 0.0]
  arclength: 6.833915141368742
  newton_iterations: 6
- parameter: 10.058540447309861
  frequency_hz: 10.0585404473
  initial_state: [0.2647720618711993, -1.1383716650946236, 92.92880043349214, 23.56168138446721]
  metrics:
    stroke_amplitude_deg: 91.68811598083919
    mean_lift_N: 0.05893420042225697
    mean_lift_gf: 6.00961596694661
    mean_drag_N: 0.031996694159715594
    lift_to_drag: 1.8418840436477395
    lift_coefficient: 1.3145706624909443
    aero_power_W: 0.2501819473265048
    damping_power_W: 0.00227969486878752
    input_power_W: 0.2524700028726778
    rotation_amplitude_deg: 68.9412214063987
    alpha_midstroke_deg: 24.458765516891198
    flip_phase_deg: -18.745447710844623
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2173081271742882, 0.008759261778739626]
    - [0.2173081271742882, -0.008759261778739626]
    - [0.0018223564317499806, 0.0]
    - [1.1691326092267722e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.311552774728349e-05}
  stable: true
  collocation_multipliers:
  - [0.2173081271742882, 0.008759261778739626]
  - [0.2173081271742882, -0.008759261778739626]
  - [0.0018223564317499806, 0.0]
  - [1.1691326092267722e-09, 0.0]
  arclength: 6.849471686519738
  newton_iterations: 3
- parameter: 10.074887538312622
  frequency_hz: 10.0748875383
  initial_state: [0.25362676618092134, -1.1417563532972328, 93.17101401365716, 23.67421467379749]
  metrics:
    stroke_amplitude_deg: 91.62944366630013
    mean_lift_N: 0.05903444288701645
    mean_lift_gf: 6.019837853601021
    mean_drag_N: 0.03205028179555892
    lift_to_drag: 1.8419321010524352
    lift_coefficient: 1.3142183500805356
    aero_power_W: 0.2509159313020337
    damping_power_W: 0.0022876085179017822
    input_power_W: 0.2532118007900916
    rotation_amplitude_deg: 68.94790099810241
    alpha_midstroke_deg: 24.48765306880238
    flip_phase_deg: -18.779519768330903
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.23697043511684018, 0.0]
    - [0.20002356494441514, 0.0]
    - [0.0032110744184606485, 0.0]
    - [6.471007928238896e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.262474391129902e-05}
  stable: true
  collocation_multipliers:
  - [0.23697043511684018, 0.0]
  - [0.20002356494441514, 0.0]
  - [0.0032110744184606485, 0.0]
  - [6.471007928238896e-10, 0.0]
  arclength: 6.869695195216034
  newton_iterations: 3
- parameter: 10.09546779232111
  frequency_hz: 10.0954677923
  initial_state: [0.2395275012712261, -1.1453633217850616, 93.56224948650436, 15.34721688713288]
  metrics:
    stroke_amplitude_deg: 91.55158157576484
    mean_lift_N: 0.05915382214280179
    mean_lift_gf: 6.032011149862776
    mean_drag_N: 0.032113990570583124
    lift_to_drag: 1.8419953762142391
    lift_coefficient: 1.3137441183568608
    aero_power_W: 0.2518078989584525
    damping_power_W: 0.0022976629180725006
    input_power_W: 0.25411404089801465
    rotation_amplitude_deg: 68.95804035922133
    alpha_midstroke_deg: 24.47620018488
    flip_phase_deg: -18.826141965070306
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.24899279477398772, 0.0]
    - [0.19055674663629218, 0.0]
    - [0.005404547660505926, 0.0]
    - [3.513000358167623e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.336699325889043e-05}
  stable: true
  collocation_multipliers:
  - [0.24899279477398772, 0.0]
  - [0.19055674663629218, 0.0]
  - [0.005404547660505926, 0.0]
  - [3.513000358167623e-10, 0.0]
  arclength: 6.895985756521219
  newton_iterations: 3
- parameter: 10.121692746450652
  frequency_hz: 10.1216927465
  initial_state: [0.22123819970922573, -1.1466923422899922, 94.13196607741523, -5.199789434880337]
  metrics:
    stroke_amplitude_deg: 91.44159949564835
    mean_lift_N: 0.059287987459197035
    mean_lift_gf: 6.04569220469753
    mean_drag_N: 0.03218876144814097
    lift_to_drag: 1.8418847073291522
    lift_coefficient: 1.3130623590276214
    aero_power_W: 0.25289336869762385
    damping_power_W: 0.002311400662003087
    input_power_W: 0.25520235304202404
    rotation_amplitude_deg: 68.96834456071824
    alpha_midstroke_deg: 24.485341356026396
    flip_phase_deg: -18.898919223669438
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2617446888672227, 0.0]
    - [0.1823358042244604, 0.0]
    - [0.010572772604729691, 0.0]
    - [1.581509577971793e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.468241864133429e-06}
  stable: true
  collocation_multipliers:
  - [0.2617446888672227, 0.0]
  - [0.1823358042244604, 0.0]
  - [0.010572772604729691, 0.0]
  - [1.581509577971793e-10, 0.0]
  arclength: 6.930163486217959
  newton_iterations: 6
- parameter: 10.1487235441726
  frequency_hz: 10.1487235442
  initial_state: [0.202396696711238, -1.1429825710487946, 94.63866386535042, -24.018596985400684]
  metrics:
    stroke_amplitude_deg: 91.32427466589476
    mean_lift_N: 0.05941671957752541
    mean_lift_gf: 6.058819227516574
    mean_drag_N: 0.032256165216138825
    lift_to_drag: 1.8420267623070476
    lift_coefficient: 1.3122782597200726
    aero_power_W: 0.25394684660431055
    damping_power_W: 0.0023253213139554133
    input_power_W: 0.2562697636565747
    rotation_amplitude_deg: 68.98185932996437
    alpha_midstroke_deg: 24.51180390295419
    flip_phase_deg: -18.981386217858045
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2737817371760699, 0.0]
    - [0.17630266274058803, 0.0]
    - [0.0144644353179214, 0.0]
    - [1.0502733555006547e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.381761066679513e-06}
  stable: true
  collocation_multipliers:
  - [0.2737817371760699, 0.0]
  - [0.17630266274058803, 0.0]
  - [0.0144644353179214, 0.0]
  - [1.0502733555006547e-09, 0.0]
  arclength: 6.964341215914699
  newton_iterations: 3
- parameter: 10.186706583543918
  frequency_hz: 10.1867065835
  initial_state: [0.17593702783144727, -1.1340725354301893, 94.95845398754797, -22.485395799867185]
  metrics:
    stroke_amplitude_deg: 91.14683659806704
    mean_lift_N: 0.05957872984800623
    mean_lift_gf: 6.075339677464397
    mean_drag_N: 0.03233764682453335
    lift_to_drag: 1.8423953409870908
    lift_coefficient: 1.3111519247124517
    aero_power_W: 0.2553045406188815
    damping_power_W: 0.002344196125170245
    input_power_W: 0.2576550012327029
    rotation_amplitude_deg: 69.00087799700344
    alpha_midstroke_deg: 24.52265350137761
    flip_phase_deg: -19.101098731201937
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2866006076999784, 0.0]
    - [0.17221601119882066, 0.0]
    - [0.010167094824770746, 0.0]
    - [5.3506580863672294e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4313475854009966e-05}
  stable: true
  collocation_multipliers:
  - [0.2866006076999784, 0.0]
  - [0.17221601119882066, 0.0]
  - [0.010167094824770746, 0.0]
  - [5.3506580863672294e-11, 0.0]
  arclength: 7.00877226452046
  newton_iterations: 6
- parameter: 10.223824604327236
  frequency_hz: 10.2238246043
  initial_state: [0.1499576282178824, -1.1299876378971565, 95.02301288715081, -1.565618527745867]
  metrics:
    stroke_amplitude_deg: 90.94655022783238
    mean_lift_N: 0.05971285867705086
    mean_lift_gf: 6.089017011624852
    mean_drag_N: 0.03241372773903339
    lift_to_drag: 1.842208929432797
    lift_coefficient: 1.3103315357249439
    aero_power_W: 0.2564668202556102
    damping_power_W: 0.0023612818002419506
    input_power_W: 0.25883347164083254
    rotation_amplitude_deg: 69.0156468221987
    alpha_midstroke_deg: 24.523340318604433
    flip_phase_deg: -19.198058109586274
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2964021595593328, 0.0]
    - [0.16952536351590164, 0.0]
    - [0.001593810010043, 0.0]
    - [8.537253140241567e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0745326894397302e-05}
  stable: true
  collocation_multipliers:
  - [0.2964021595593328, 0.0]
  - [0.16952536351590164, 0.0]
  - [0.001593810010043, 0.0]
  - [8.537253140241567e-10, 0.0]
  arclength: 7.053203313126222
  newton_iterations: 5
- parameter: 10.249396890747118
  frequency_hz: 10.2493968907
  initial_state: [0.1320794215813324, -1.1314458808565024, 95.0526444014473, 14.692605556424544]
  metrics:
    stroke_amplitude_deg: 90.79395781536684
    mean_lift_N: 0.05979454773721822
    mean_lift_gf: 6.097346977532411
    mean_drag_N: 0.03246656990757952
    lift_to_drag: 1.8417266716943455
    lift_coefficient: 1.309976905247571
    aero_power_W: 0.25716658922707236
    damping_power_W: 0.002371782575055083
    input_power_W: 0.25954335374969245
    rotation_amplitude_deg: 69.02636812469756
    alpha_midstroke_deg: 24.518169300410616
    flip_phase_deg: -19.245782907861535
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.302098352784795, 0.0]
    - [0.16760097894174586, 0.0]
    - [-1.8289219230830578e-07, 1.32720341625337e-06]
    - [-1.8289219230830578e-07, -1.32720341625337e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9195049663305893e-05}
  stable: true
  collocation_multipliers:
  - [0.302098352784795, 0.0]
  - [0.16760097894174586, 0.0]
  - [-1.8289219230830578e-07, 1.32720341625337e-06]
  - [-1.8289219230830578e-07, -1.32720341625337e-06]
  arclength: 7.082083494719967
  newton_iterations: 5
- parameter: 10.279473595905147
  frequency_hz: 10.2794735959
  initial_state: [0.11094973315288226, -1.1380083207528509, 95.11043459850839, 32.588462973267625]
  metrics:
    stroke_amplitude_deg: 90.59728372522648
    mean_lift_N: 0.05987631390791766
    mean_lift_gf: 6.105684806525945
    mean_drag_N: 0.032526291966769566
    lift_to_drag: 1.8408588956002179
    lift_coefficient: 1.3097714609547302
    aero_power_W: 0.25788829971783733
    damping_power_W: 0.0023834317045634003
    input_power_W: 0.2602651672608305
    rotation_amplitude_deg: 69.03435350404192
    alpha_midstroke_deg: 24.49478653590182
    flip_phase_deg: -19.28475164602384
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.30858242575582007, 0.0]
    - [0.1651761445976081, 0.0]
    - [0.001355435566570696, 0.0]
    - [1.9847999498054455e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5221052971974336e-05}
  stable: true
  collocation_multipliers:
  - [0.30858242575582007, 0.0]
  - [0.1651761445976081, 0.0]
  - [0.001355435566570696, 0.0]
  - [1.9847999498054455e-09, 0.0]
  arclength: 7.119627730791836
  newton_iterations: 7
- parameter: 10.294919613188359
  frequency_hz: 10.2949196132
  initial_state: [0.10018810259686813, -1.1425448328157224, 95.24451331540713, 33.43432087049657]
  metrics:
    stroke_amplitude_deg: 90.49435430055347
    mean_lift_N: 0.059915957726578276
    mean_lift_gf: 6.109727350989203
    mean_drag_N: 0.032555025445291166
    lift_to_drag: 1.8404518782289774
    lift_coefficient: 1.309682987104118
    aero_power_W: 0.25822305405826834
    damping_power_W: 0.0023889065829598762
    input_power_W: 0.2606054320028863
    rotation_amplitude_deg: 69.03738822006463
    alpha_midstroke_deg: 24.521889513244815
    flip_phase_deg: -19.29989955512566
    flip_duration: 0.133
    floquet_multipliers:
    - [0.3122185189894513, 0.0]
    - [0.16376804542805531, 0.0]
    - [0.002527288037500466, 0.0]
    - [1.1990240013861848e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5051812204257525e-05}
  stable: true
  collocation_multipliers:
  - [0.3122185189894513, 0.0]
  - [0.16376804542805531, 0.0]
  - [0.002527288037500466, 0.0]
  - [1.1990240013861848e-09, 0.0]
  arclength: 7.142154272434958
  newton_iterations: 3
- parameter: 10.314450531079315
  frequency_hz: 10.3144505311
  initial_state: [0.0865585907578939, -1.147561252141128, 95.52687859598774, 23.54994498289811]
  metrics:
    stroke_amplitude_deg: 90.35990010167131
    mean_lift_N: 0.0599610211204136
    mean_lift_gf: 6.114322538319772
    mean_drag_N: 0.03258949487045375
    lift_to_drag: 1.8398880178647812
    lift_coefficient: 1.3095977266563703
    aero_power_W: 0.2586093937296781
    damping_power_W: 0.002395618352442896
    input_power_W: 0.26099851037259264
    rotation_amplitude_deg: 69.04400739471723
    alpha_midstroke_deg: 24.505740054952938
    flip_phase_deg: -19.316044669771205
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.31565247795212903, 0.0]
    - [0.1624125998132494, 0.0]
    - [0.0037146933016021354, 0.0]
    - [8.742147089922621e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.491090665264923e-05}
  stable: true
  collocation_multipliers:
  - [0.31565247795212903, 0.0]
  - [0.1624125998132494, 0.0]
  - [0.0037146933016021354, 0.0]
  - [8.742147089922621e-10, 0.0]
  arclength: 7.171438776571016
  newton_iterations: 3
- parameter: 10.339217975426712
  frequency_hz: 10.3392179754
  initial_state: [0.06920810575893692, -1.1500710949283415, 95.9824855747836, -1.8024549943264372]
  metrics:
    stroke_amplitude_deg: 90.18153822248416
    mean_lift_N: 0.06000932330037655
    mean_lift_gf: 6.119247989922813
    mean_drag_N: 0.03263013973465324
    lift_to_drag: 1.839076503759087
    lift_coefficient: 1.3095456439534077
    aero_power_W: 0.25903656736098435
    damping_power_W: 0.002403761677187408
    input_power_W: 0.2614334055455725
    rotation_amplitude_deg: 69.04792399394533
    alpha_midstroke_deg: 24.479015552460098
    flip_phase_deg: -19.331396703327904
    flip_duration: 0.13362500000000002
    floquet_multipliers:
    - [0.32067087374693504, 0.0]
    - [0.16051036742576733, 0.0]
    - [0.005235930967316411, 0.0]
    - [7.100858753213224e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6482815326621963e-05}
  stable: true
  collocation_multipliers:
  - [0.32067087374693504, 0.0]
  - [0.16051036742576733, 0.0]
  - [0.005235930967316411, 0.0]
  - [7.100858753213224e-10, 0.0]
  arclength: 7.209508631947891
  newton_iterations: 3
- parameter: 10.3759059844808
  frequency_hz: 10.3759059845
  initial_state: [0.043548769854642, -1.143563542392569, 96.51376710213813, -35.86847403896667]
  metrics:
    stroke_amplitude_deg: 89.91119846116828
    mean_lift_N: 0.06006755024972834
    mean_lift_gf: 6.125185486351439
    mean_drag_N: 0.032681422916157894
    lift_to_drag: 1.8379723062801705
    lift_coefficient: 1.3094015853511436
    aero_power_W: 0.2595619926891536
    damping_power_W: 0.00241517338034372
    input_power_W: 0.26198201745385347
    rotation_amplitude_deg: 69.05590423277405
    alpha_midstroke_deg: 24.528454197536128
    flip_phase_deg: -19.352870600265618
    flip_duration: 0.13412500000000002
    floquet_multipliers:
    - [0.3267469432397765, 0.0]
    - [0.15843179724466838, 0.0]
    - [0.0058199742388469035, 0.0]
    - [7.398889719410016e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8518005179550217e-05}
  stable: true
  collocation_multipliers:
  - [0.3267469432397765, 0.0]
  - [0.15843179724466838, 0.0]
  - [0.0058199742388469035, 0.0]
  - [7.398889719410016e-10, 0.0]
  arclength: 7.258999443937828
  newton_iterations: 7
- parameter: 10.39677395028329
  frequency_hz: 10.3967739503
  initial_state: [0.02881052017641417, -1.1364783753600696, 96.57503017228346, -38.735166534522904]
  metrics:
    stroke_amplitude_deg: 89.74575078287899
    mean_lift_N: 0.060086977440363336
    mean_lift_gf: 6.1271665084777505
    mean_drag_N: 0.032706471292533026
    lift_to_drag: 1.8371586742860075
    lift_coefficient: 1.3093867328519646
    aero_power_W: 0.25978596100320656
    damping_power_W: 0.002421620940802484
    input_power_W: 0.2622125035007732
    rotation_amplitude_deg: 69.05960949663606
    alpha_midstroke_deg: 24.4837744699374
    flip_phase_deg: -19.36203380169732
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.3307224211701466, 0.0]
    - [0.15714432162074402, 0.0]
    - [0.005817771133028255, 0.0]
    - [9.400089058192104e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8769344323552336e-05}
  stable: true
  collocation_multipliers:
  - [0.3307224211701466, 0.0]
  - [0.15714432162074402, 0.0]
  - [0.005817771133028255, 0.0]
  - [9.400089058192104e-10, 0.0]
  arclength: 7.288693931131791
  newton_iterations: 3
- parameter: 10.4246080909828
  frequency_hz: 10.424608091
  initial_state: [0.009060597962047254, -1.1285207042952994, 96.42812457613194, -24.934839992334236]
  metrics:
    stroke_amplitude_deg: 89.51373655745769
    mean_lift_N: 0.060097318593519196
    mean_lift_gf: 6.128221012631142
    mean_drag_N: 0.03273364716366793
    lift_to_drag: 1.8359493610056088
    lift_coefficient: 1.309389398499395
    aero_power_W: 0.26000473897155696
    damping_power_W: 0.0024304007142388145
    input_power_W: 0.2624336703552179
    rotation_amplitude_deg: 69.06479960560289
    alpha_midstroke_deg: 24.48687108808836
    flip_phase_deg: -19.374643427386964
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3356474789711106, 0.0]
    - [0.15555119971665166, 0.0]
    - [0.005146886334624918, 0.0]
    - [1.0659471628103149e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.598864565915798e-06}
  stable: true
  collocation_multipliers:
  - [0.3356474789711106, 0.0]
  - [0.15555119971665166, 0.0]
  - [0.005146886334624918, 0.0]
  - [1.0659471628103149e-09, 0.0]
  arclength: 7.3272967644839415
  newton_iterations: 6
- parameter: 10.453983549865278
  frequency_hz: 10.4539835499
  initial_state: [-0.011480369645479953, -1.124232791099374, 96.25452611829888, -7.631105889354106]
  metrics:
    stroke_amplitude_deg: 89.26490711801883
    mean_lift_N: 0.06009813797574485
    mean_lift_gf: 6.128304566365155
    mean_drag_N: 0.03275321455765971
    lift_to_drag: 1.8348775467502996
    lift_coefficient: 1.3093279777891391
    aero_power_W: 0.26015122900266885
    damping_power_W: 0.0024389539950475793
    input_power_W: 0.2625943049138602
    rotation_amplitude_deg: 69.06854701511833
    alpha_midstroke_deg: 24.529211276014422
    flip_phase_deg: -19.38724428885324
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.3403392810667988, 0.0]
    - [0.1535666932771455, 0.0]
    - [0.004411061430498013, 0.0]
    - [1.9881384621989815e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5696898472852324e-05}
  stable: true
  collocation_multipliers:
  - [0.3403392810667988, 0.0]
  - [0.1535666932771455, 0.0]
  - [0.004411061430498013, 0.0]
  - [1.9881384621989815e-10, 0.0]
  arclength: 7.365899597836092
  newton_iterations: 4
- parameter: 10.4952448876026
  frequency_hz: 10.4952448876
  initial_state: [-0.0404174224757194, -1.1263742744884016, 95.98210167859642, 20.197545974001606]
  metrics:
    stroke_amplitude_deg: 88.89422248737894
    mean_lift_N: 0.06006555470478357
    mean_lift_gf: 6.124981997398049
    mean_drag_N: 0.03276877138880831
    lift_to_drag: 1.83301210753657
    lift_coefficient: 1.3091995241738559
    aero_power_W: 0.2601856847310799
    damping_power_W: 0.002451557096495314
    input_power_W: 0.26264210483283346
    rotation_amplitude_deg: 69.07214605014383
    alpha_midstroke_deg: 24.540900366635675
    flip_phase_deg: -19.413844288549537
    flip_duration: 0.136
    floquet_multipliers:
    - [0.34780720494861983, 0.0]
    - [0.1514754027130827, 0.0]
    - [0.0020879063141384943, 0.0]
    - [3.229189117616585e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8515710804807894e-05}
  stable: true
  collocation_multipliers:
  - [0.34780720494861983, 0.0]
  - [0.1514754027130827, 0.0]
  - [0.0020879063141384943, 0.0]
  - [3.229189117616585e-09, 0.0]
  arclength: 7.416083281193889
  newton_iterations: 5
- parameter: 10.543349228109529
  frequency_hz: 10.5433492281
  initial_state: [-0.07410011085713711, -1.1428612434251701, 95.75140709916039, 48.2414486198509]
  metrics:
    stroke_amplitude_deg: 88.43477317841833
    mean_lift_N: 0.059976992995817734
    mean_lift_gf: 6.115951216349899
    mean_drag_N: 0.03276050410551451
    lift_to_drag: 1.8307713703868778
    lift_coefficient: 1.3088622528972238
    aero_power_W: 0.2599715174791641
    damping_power_W: 0.0024670828369240576
    input_power_W: 0.26244420440457517
    rotation_amplitude_deg: 69.08029763482472
    alpha_midstroke_deg: 24.5692930989694
    flip_phase_deg: -19.46645135256059
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3588564191328109, 0.0]
    - [0.14799528199590278, 0.0]
    - [8.735037077380972e-05, 0.0]
    - [9.705178293857708e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1353447296500874e-05}
  stable: true
  collocation_multipliers:
  - [0.3588564191328109, 0.0]
  - [0.14799528199590278, 0.0]
  - [8.735037077380972e-05, 0.0]
  - [9.705178293857708e-08, 0.0]
  arclength: 7.481322069559025
  newton_iterations: 9
- parameter: 10.563486880577102
  frequency_hz: 10.5634868806
  initial_state: [-0.08821366588491349, -1.1509189559200903, 95.94810599125086, 34.124623120156315]
  metrics:
    stroke_amplitude_deg: 88.23500871815943
    mean_lift_N: 0.059921815817039356
    mean_lift_gf: 6.11032470997123
    mean_drag_N: 0.03274612783216042
    lift_to_drag: 1.8298901208768057
    lift_coefficient: 1.3085824036540457
    aero_power_W: 0.259805737183346
    damping_power_W: 0.002474229672127741
    input_power_W: 0.26228419229228184
    rotation_amplitude_deg: 69.08314773924245
    alpha_midstroke_deg: 24.560113894017423
    flip_phase_deg: -19.502021951562124
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3621908585863771, 0.0]
    - [0.14618777471791491, 0.0]
    - [0.0003360407851459004, 0.0]
    - [1.9120749851265805e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.611014667403595e-05}
  stable: true
  collocation_multipliers:
  - [0.3621908585863771, 0.0]
  - [0.14618777471791491, 0.0]
  - [0.0003360407851459004, 0.0]
  - [1.9120749851265805e-08, 0.0]
  arclength: 7.520465342578106
  newton_iterations: 3
- parameter: 10.588631455396863
  frequency_hz: 10.5886314554
  initial_state: [-0.10593299681179302, -1.1545050015662148, 96.37688671167955, -6.5049890491959514]
  metrics:
    stroke_amplitude_deg: 87.98167068083603
    mean_lift_N: 0.0598372865079548
    mean_lift_gf: 6.101705119276695
    mean_drag_N: 0.03271721470159676
    lift_to_drag: 1.8289236126519794
    lift_coefficient: 1.3080380809478025
    aero_power_W: 0.25953838251294986
    damping_power_W: 0.002483831376600924
    input_power_W: 0.2620288583780261
    rotation_amplitude_deg: 69.08772283597675
    alpha_midstroke_deg: 24.565212655439712
    flip_phase_deg: -19.56533649627132
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3739961821120448, 0.0]
    - [0.14336624099156536, 0.0]
    - [0.004933814137003517, 0.0]
    - [9.776685184633288e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5357849957559783e-05}
  stable: true
  collocation_multipliers:
  - [0.3739961821120448, 0.0]
  - [0.14336624099156536, 0.0]
  - [0.004933814137003517, 0.0]
  - [9.776685184633288e-10, 0.0]
  arclength: 7.571351597502912
  newton_iterations: 4
- parameter: 10.629454470907753
  frequency_hz: 10.6294544709
  initial_state: [-0.13511946224999075, -1.1386706250985255, 96.68926197778379, -56.79013428350915]
  metrics:
    stroke_amplitude_deg: 87.55676326426712
    mean_lift_N: 0.059641082028892484
    mean_lift_gf: 6.081697830440822
    mean_drag_N: 0.03262821021031385
    lift_to_drag: 1.8278992823835556
    lift_coefficient: 1.3063415367432436
    aero_power_W: 0.25895395464660004
    damping_power_W: 0.0025035431150669143
    input_power_W: 0.26146527808098424
    rotation_amplitude_deg: 69.1026058228733
    alpha_midstroke_deg: 24.606101202974372
    flip_phase_deg: -19.759106516951856
    flip_duration: 0.13562500000000002
    floquet_multipliers:
    - [0.3744004431555427, 0.0]
    - [0.13701942140739104, 0.0]
    - [0.01999838053171536, 0.0]
    - [-1.443334248843608e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9756606209413682e-05}
  stable: true
  collocation_multipliers:
  - [0.3744004431555427, 0.0]
  - [0.13701942140739104, 0.0]
  - [0.01999838053171536, 0.0]
  - [-1.443334248843608e-11, 0.0]
  arclength: 7.637503728905159
  newton_iterations: 5
- parameter: 10.68814432053519
  frequency_hz: 10.6881443205
  initial_state: [-0.1762269283634628, -1.1137318045048665, 95.76998290422218, -24.707878941122647]
  metrics:
    stroke_amplitude_deg: 86.87882818708388
    mean_lift_N: 0.059291912845329066
    mean_lift_gf: 6.0460924826856335
    mean_drag_N: 0.03247844031296477
    lift_to_drag: 1.8255775915957662
    lift_coefficient: 1.3045943845007018
    aero_power_W: 0.2576368247094967
    damping_power_W: 0.0025263288539036227
    input_power_W: 0.2601704308651693
    rotation_amplitude_deg: 69.11253143848043
    alpha_midstroke_deg: 24.61495032434162
    flip_phase_deg: -20.010369268273614
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.38082893406915913, 0.0]
    - [0.15338972966854444, 0.0]
    - [0.0016775121047216041, 0.0]
    - [4.938978632130183e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7971286916539166e-05}
  stable: true
  collocation_multipliers:
  - [0.38082893406915913, 0.0]
  - [0.15338972966854444, 0.0]
  - [0.0016775121047216041, 0.0]
  - [4.938978632130183e-09, 0.0]
  arclength: 7.723501499728081
  newton_iterations: 8
- parameter: 10.727057227471168
  frequency_hz: 10.7270572275
  initial_state: [-0.2025531829269688, -1.1092778016552411, 95.12805344648542, 0.817050118219458]
  metrics:
    stroke_amplitude_deg: 86.38665579462175
    mean_lift_N: 0.05906878406629081
    mean_lift_gf: 6.023339679328905
    mean_drag_N: 0.0324110676430998
    lift_to_drag: 1.822488068481334
    lift_coefficient: 1.3050167420592562
    aero_power_W: 0.25645404186970655
    damping_power_W: 0.002532516427797244
    input_power_W: 0.25899424480508043
    rotation_amplitude_deg: 69.1099154059497
    alpha_midstroke_deg: 24.58607892153919
    flip_phase_deg: -20.014688533525494
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.3830974190882579, 0.0]
    - [0.1536151456828183, 0.0]
    - [0.009080375578217498, 0.0]
    - [1.3816271963865908e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.967829490737007e-05}
  stable: true
  collocation_multipliers:
  - [0.3830974190882579, 0.0]
  - [0.1536151456828183, 0.0]
  - [0.009080375578217498, 0.0]
  - [1.3816271963865908e-09, 0.0]
  arclength: 7.775100162221834
  newton_iterations: 3
- parameter: 10.775967932542756
  frequency_hz: 10.7759679325
  initial_state: [-0.2350881234747056, -1.117475139861829, 94.29250657890873, 37.24427524842649]
  metrics:
    stroke_amplitude_deg: 85.73825031769817
    mean_lift_N: 0.058753296862023484
    mean_lift_gf: 5.991168937611058
    mean_drag_N: 0.03231532071874656
    lift_to_drag: 1.8181251355472359
    lift_coefficient: 1.305819046770343
    aero_power_W: 0.2546913962097107
    damping_power_W: 0.002538556175590941
    input_power_W: 0.2572355145168532
    rotation_amplitude_deg: 69.10475235486939
    alpha_midstroke_deg: 24.634164371066152
    flip_phase_deg: -19.986783272509804
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.3889614857948651, 0.0]
    - [0.15255022946303118, 0.0]
    - [0.010679625685142392, 0.0]
    - [7.662193649947869e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1622720183189422e-05}
  stable: true
  collocation_multipliers:
  - [0.3889614857948651, 0.0]
  - [0.15255022946303118, 0.0]
  - [0.010679625685142392, 0.0]
  - [7.662193649947869e-10, 0.0]
  arclength: 7.8421784234637135
  newton_iterations: 6
- parameter: 10.800096121488947
  frequency_hz: 10.8000961215
  initial_state: [-0.2509657938055079, -1.1279019175904168, 93.86070401452949, 57.477068679648404]
  metrics:
    stroke_amplitude_deg: 85.40292859587895
    mean_lift_N: 0.058575807150655065
    mean_lift_gf: 5.973070023979143
    mean_drag_N: 0.03226075572840683
    lift_to_drag: 1.8156985423338
    lift_coefficient: 1.3062613717314375
    aero_power_W: 0.25369732490141716
    damping_power_W: 0.0025413666096993875
    input_power_W: 0.2562384398862721
    rotation_amplitude_deg: 69.10066309217177
    alpha_midstroke_deg: 24.640897503914594
    flip_phase_deg: -19.968776766469073
    flip_duration: 0.139125
    floquet_multipliers:
    - [0.39346369796604574, 0.0]
    - [0.15122865841644886, 0.0]
    - [0.009638913334733908, 0.0]
    - [-2.1245899529812254e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.819949128959553e-07}
  stable: true
  collocation_multipliers:
  - [0.39346369796604574, 0.0]
  - [0.15122865841644886, 0.0]
  - [0.009638913334733908, 0.0]
  - [-2.1245899529812254e-10, 0.0]
  arclength: 7.875717554084653
  newton_iterations: 6
- parameter: 10.818178041698976
  frequency_hz: 10.8181780417
  initial_state: [-0.2627895322869688, -1.138726137657002, 93.56494465161664, 71.27513607386642]
  metrics:
    stroke_amplitude_deg: 85.15037737019287
    mean_lift_N: 0.05843448756836273
    mean_lift_gf: 5.958659437051667
    mean_drag_N: 0.03221118113361713
    lift_to_drag: 1.8141057083863872
    lift_coefficient: 1.3064729064789764
    aero_power_W: 0.2529138916858284
    damping_power_W: 0.0025438490006779715
    input_power_W: 0.2554574042137578
    rotation_amplitude_deg: 69.09877254925162
    alpha_midstroke_deg: 24.604801173019716
    flip_phase_deg: -19.96346155645537
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.4004987308795718, 0.0]
    - [0.150409652612719, 0.0]
    - [0.007602201108621316, 0.0]
    - [3.1560942370271103e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3171383683893399e-06}
  stable: true
  collocation_multipliers:
  - [0.4004987308795718, 0.0]
  - [0.150409652612719, 0.0]
  - [0.007602201108621316, 0.0]
  - [3.1560942370271103e-09, 0.0]
  arclength: 7.909256684705592
  newton_iterations: 5
- parameter: 10.834524314751569
  frequency_hz: 10.8345243148
  initial_state: [-0.27344223077673213, -1.1495004354102771, 93.49734672180537, 66.9821664784969]
  metrics:
    stroke_amplitude_deg: 84.9203212504977
    mean_lift_N: 0.05829977588571388
    mean_lift_gf: 5.94492266836421
    mean_drag_N: 0.03216315623470312
    lift_to_drag: 1.8126260824741478
    lift_coefficient: 1.306581493325873
    aero_power_W: 0.2521761855634872
    damping_power_W: 0.0025464107959842905
    input_power_W: 0.25472295827583125
    rotation_amplitude_deg: 69.09636599000432
    alpha_midstroke_deg: 24.6626286717846
    flip_phase_deg: -19.965263522185758
    flip_duration: 0.14
    floquet_multipliers:
    - [0.39963577670986394, 0.0]
    - [0.1494460015243182, 0.0]
    - [0.0040052537123048005, 0.0]
    - [2.3275955371926202e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4208234789939991e-06}
  stable: true
  collocation_multipliers:
  - [0.39963577670986394, 0.0]
  - [0.1494460015243182, 0.0]
  - [0.0040052537123048005, 0.0]
  - [2.3275955371926202e-09, 0.0]
  arclength: 7.952857554512813
  newton_iterations: 4
- parameter: 10.854708305465573
  frequency_hz: 10.8547083055
  initial_state: [-0.28662636618445414, -1.159465372304845, 93.68819375789757, 33.06594153341969]
  metrics:
    stroke_amplitude_deg: 84.63188972579303
    mean_lift_N: 0.05812133526506202
    mean_lift_gf: 5.926726788970955
    mean_drag_N: 0.0320964310113319
    lift_to_drag: 1.8108348322136443
    lift_coefficient: 1.3066033374022648
    aero_power_W: 0.25121735829950115
    damping_power_W: 0.0025500875071724364
    input_power_W: 0.2537694036884106
    rotation_amplitude_deg: 69.09327916309114
    alpha_midstroke_deg: 24.63858953563602
    flip_phase_deg: -19.9779248983057
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.3891372289855192, 0.0]
    - [0.14879287259276094, 0.0]
    - [0.0001186272048550228, 0.0]
    - [1.653758509650788e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.715200132757519e-06}
  stable: true
  collocation_multipliers:
  - [0.3891372289855192, 0.0]
  - [0.14879287259276094, 0.0]
  - [0.0001186272048550228, 0.0]
  - [1.653758509650788e-07, 0.0]
  arclength: 8.009538685262202
  newton_iterations: 3
- parameter: 10.882046062977409
  frequency_hz: 10.882046063
  initial_state: [-0.3046551117254237, -1.1585744323586964, 94.0903586671774, -39.620575649573965]
  metrics:
    stroke_amplitude_deg: 84.23479190631261
    mean_lift_N: 0.05785306658513871
    mean_lift_gf: 5.899370996735756
    mean_drag_N: 0.03198781056603158
    lift_to_drag: 1.8085972613134673
    lift_coefficient: 1.306275618893018
    aero_power_W: 0.24983818151288203
    damping_power_W: 0.0025568272032878655
    input_power_W: 0.2523990115340517
    rotation_amplitude_deg: 69.09121012997143
    alpha_midstroke_deg: 24.654067726502817
    flip_phase_deg: -20.029353613436673
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.41268557053149213, 0.0]
    - [0.1435718366932296, 0.0]
    - [0.0013965629442406287, 0.0]
    - [1.0672865242087008e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5859086996692777e-05}
  stable: true
  collocation_multipliers:
  - [0.41268557053149213, 0.0]
  - [0.1435718366932296, 0.0]
  - [0.0013965629442406287, 0.0]
  - [1.0672865242087008e-08, 0.0]
  arclength: 8.083224155236406
  newton_iterations: 5
- parameter: 10.938828498939088
  frequency_hz: 10.9388284989
  initial_state: [-0.34292904968966315, -1.1110704174416868, 93.1658937648636, -70.0355908973366]
  metrics:
    stroke_amplitude_deg: 83.3821627933174
    mean_lift_N: 0.05709951497251443
    mean_lift_gf: 5.822530117064892
    mean_drag_N: 0.03161004771136171
    lift_to_drag: 1.8063723121806916
    lift_coefficient: 1.3021381165058115
    aero_power_W: 0.24664281805863603
    damping_power_W: 0.0025872027559425996
    input_power_W: 0.2492342751544778
    rotation_amplitude_deg: 69.11041469572298
    alpha_midstroke_deg: 24.694813443818585
    flip_phase_deg: -20.52309805826881
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.41908156859428797, 0.0]
    - [0.15917137049126437, 0.0]
    - [0.004276895506151578, 0.0]
    - [2.281150788810108e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7069642193209464e-05}
  stable: true
  collocation_multipliers:
  - [0.41908156859428797, 0.0]
  - [0.15917137049126437, 0.0]
  - [0.004276895506151578, 0.0]
  - [2.281150788810108e-09, 0.0]
  arclength: 8.179015266202871
  newton_iterations: 12
- parameter: 10.978627620030798
  frequency_hz: 10.97862762
  initial_state: [-0.36740383591209075, -1.088220482902049, 92.02972693214869, -49.88218566308294]
  metrics:
    stroke_amplitude_deg: 82.71272186387795
    mean_lift_N: 0.056636599729188
    mean_lift_gf: 5.775325899179434
    mean_drag_N: 0.03143741085134423
    lift_to_drag: 1.8015669291915075
    lift_coefficient: 1.30307378725939
    aero_power_W: 0.24403584407858953
    damping_power_W: 0.002587505867121977
    input_power_W: 0.24662470312208587
    rotation_amplitude_deg: 69.09885922343895
    alpha_midstroke_deg: 24.68731674826502
    flip_phase_deg: -20.523211457192314
    flip_duration: 0.14
    floquet_multipliers:
    - [0.4068258097797207, 0.0]
    - [0.16449746395197817, 0.0]
    - [0.01595918138768547, 0.0]
    - [3.002170156760705e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.486783591574985e-06}
  stable: true
  collocation_multipliers:
  - [0.4068258097797207, 0.0]
  - [0.16449746395197817, 0.0]
  - [0.01595918138768547, 0.0]
  - [3.002170156760705e-09, 0.0]
  arclength: 8.23648993278275
  newton_iterations: 6
- parameter: 11.017732169916515
  frequency_hz: 11.0177321699
  initial_state: [-0.39067953160748253, -1.0742202151178692, 90.90446451150453, -27.96704302541481]
  metrics:
    stroke_amplitude_deg: 82.0383036151004
    mean_lift_N: 0.056179461468584824
    mean_lift_gf: 5.728710769588475
    mean_drag_N: 0.03127853454763821
    lift_to_drag: 1.7961027356643484
    lift_coefficient: 1.304584992404362
    aero_power_W: 0.2413017789416192
    damping_power_W: 0.0025845713766588225
    input_power_W: 0.24388841207396356
    rotation_amplitude_deg: 69.08203510603711
    alpha_midstroke_deg: 24.687257257927907
    flip_phase_deg: -20.444895109276143
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.40848486912449056, 0.0]
    - [0.16359177386384907, 0.0]
    - [0.018543519193959707, 0.0]
    - [-1.0842102986913306e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.453684486308178e-06}
  stable: true
  collocation_multipliers:
  - [0.40848486912449056, 0.0]
  - [0.16359177386384907, 0.0]
  - [0.018543519193959707, 0.0]
  - [-1.0842102986913306e-09, 0.0]
  arclength: 8.293964599362628
  newton_iterations: 3
- parameter: 11.066477375061638
  frequency_hz: 11.0664773751
  initial_state: [-0.4190426944373386, -1.0684073705914838, 89.45802019800253, 3.799862508839678]
  metrics:
    stroke_amplitude_deg: 81.1768934819836
    mean_lift_N: 0.05555524389856934
    mean_lift_gf: 5.6650582919314285
    mean_drag_N: 0.03105049268055968
    lift_to_drag: 1.7891904154342702
    lift_coefficient: 1.3060324684907645
    aero_power_W: 0.23765205836934916
    damping_power_W: 0.002582975903931056
    input_power_W: 0.2402364296673231
    rotation_amplitude_deg: 69.06172944761971
    alpha_midstroke_deg: 24.746816095150447
    flip_phase_deg: -20.3715230992711
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.42052654177562065, 0.0]
    - [0.15951370231427564, 0.0]
    - [0.0064365460109185165, 0.0]
    - [8.837273952716599e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8084198337520945e-06}
  stable: true
  collocation_multipliers:
  - [0.42052654177562065, 0.0]
  - [0.15951370231427564, 0.0]
  - [0.0064365460109185165, 0.0]
  - [8.837273952716599e-09, 0.0]
  arclength: 8.368681665916471
  newton_iterations: 7
- parameter: 11.094526933958385
  frequency_hz: 11.094526934
  initial_state: [-0.4352083921284376, -1.0721611138966893, 88.59531197151001, 25.24653292637957]
  metrics:
    stroke_amplitude_deg: 80.67127656542182
    mean_lift_N: 0.05514986142283423
    mean_lift_gf: 5.623720783635005
    mean_drag_N: 0.03088597154286165
    lift_to_drag: 1.7855958115580286
    lift_coefficient: 1.3061755806041442
    aero_power_W: 0.23541844964485434
    damping_power_W: 0.0025855056271719174
    input_power_W: 0.23800555234799897
    rotation_amplitude_deg: 69.05166858921308
    alpha_midstroke_deg: 24.778788736977663
    flip_phase_deg: -20.38823658698073
    flip_duration: 0.144
    floquet_multipliers:
    - [0.4331393574743168, 0.0]
    - [0.15273508431615843, 0.0]
    - [1.1904923393114143e-05, 0.0]
    - [3.720011717267258e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.710246702064847e-06}
  stable: true
  collocation_multipliers:
  - [0.4331393574743168, 0.0]
  - [0.15273508431615843, 0.0]
  - [1.1904923393114143e-05, 0.0]
  - [3.720011717267258e-06, 0.0]
  arclength: 8.413511905848777
  newton_iterations: 3
- parameter: 11.12672040535871
  frequency_hz: 11.1267204054
  initial_state: [-0.4541570894707237, -1.087071736267316, 87.56449220037071, 56.95939112055737]
  metrics:
    stroke_amplitude_deg: 80.09553821498493
    mean_lift_N: 0.05457430216722336
    mean_lift_gf: 5.5650300731874145
    mean_drag_N: 0.030599415556670406
    lift_to_drag: 1.783507991064445
    lift_coefficient: 1.303616245519195
    aero_power_W: 0.23273991791731882
    damping_power_W: 0.002601136224832985
    input_power_W: 0.2353507075128505
    rotation_amplitude_deg: 69.05473700690463
    alpha_midstroke_deg: 24.789249178772163
    flip_phase_deg: -20.665671504490316
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.5103227667909221, 0.0]
    - [0.11619989655627308, 0.06655682079776108]
    - [0.11619989655627308, -0.06655682079776108]
    - [1.0874500891297511e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1016960606203274e-05}
  stable: true
  collocation_multipliers:
  - [0.5103227667909221, 0.0]
  - [0.11619989655627308, 0.06655682079776108]
  - [0.11619989655627308, -0.06655682079776108]
  - [1.0874500891297511e-11, 0.0]
  arclength: 8.471791217760774
  newton_iterations: 7
- parameter: 11.1430559638164
  frequency_hz: 11.1430559638
  initial_state: [-0.46370051439875537, -1.1024435454920511, 87.0031154891966, 78.24399137066796]
  metrics:
    stroke_amplitude_deg: 79.78601764300547
    mean_lift_N: 0.05419717748798769
    mean_lift_gf: 5.526574058214344
    mean_drag_N: 0.030386959582121734
    lift_to_drag: 1.7835669719281417
    lift_coefficient: 1.3008494572999276
    aero_power_W: 0.2312749890588467
    damping_power_W: 0.002614900672787888
    input_power_W: 0.23389953420446802
    rotation_amplitude_deg: 69.06505967638743
    alpha_midstroke_deg: 24.80742590268609
    flip_phase_deg: -20.99735782470022
    flip_duration: 0.14125000000000001
    floquet_multipliers:
    - [0.426097407340326, 0.0]
    - [0.17967440861616016, 0.0]
    - [0.0014223042443164643, 0.0]
    - [5.0596412802881895e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.123339905844938e-05}
  stable: true
  collocation_multipliers:
  - [0.426097407340326, 0.0]
  - [0.17967440861616016, 0.0]
  - [0.0014223042443164643, 0.0]
  - [5.0596412802881895e-08, 0.0]
  arclength: 8.506758804907973
  newton_iterations: 6
- parameter: 11.164146572403292
  frequency_hz: 11.1641465724
  initial_state: [-0.47448773863471316, -1.11957952038004, 86.33628866576137, 97.06683510090225]
  metrics:
    stroke_amplitude_deg: 79.3584107760776
    mean_lift_N: 0.05385989307055926
    mean_lift_gf: 5.492180619330685
    mean_drag_N: 0.030259023950396032
    lift_to_drag: 1.7799613483518968
    lift_coefficient: 1.3017904300328347
    aero_power_W: 0.2293505879794922
    damping_power_W: 0.0026114301862013357
    input_power_W: 0.23196369425978627
    rotation_amplitude_deg: 69.05694902674546
    alpha_midstroke_deg: 24.81562701523018
    flip_phase_deg: -20.98215019625699
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.3981902510067319, 0.0]
    - [0.18689698693205312, 0.0]
    - [0.011240663157049894, 0.0]
    - [7.928843407010801e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.225674250802549e-06}
  stable: true
  collocation_multipliers:
  - [0.3981902510067319, 0.0]
  - [0.18689698693205312, 0.0]
  - [0.011240663157049894, 0.0]
  - [7.928843407010801e-09, 0.0]
  arclength: 8.541726392055171
  newton_iterations: 6
- parameter: 11.178922810570885
  frequency_hz: 11.1789228106
  initial_state: [-0.4818407563223957, -1.132799890793413, 85.87383456734376, 110.00338850283886]
  metrics:
    stroke_amplitude_deg: 79.05421805946635
    mean_lift_N: 0.053632835661068676
    mean_lift_gf: 5.469027207157253
    mean_drag_N: 0.030180433429063853
    lift_to_drag: 1.7770730757438389
    lift_coefficient: 1.3028467116348825
    aero_power_W: 0.22797437358415476
    damping_power_W: 0.0026072265545961887
    input_power_W: 0.2305790751904141
    rotation_amplitude_deg: 69.04398283287587
    alpha_midstroke_deg: 24.81185294423257
    flip_phase_deg: -20.928624375870598
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.40861334745495326, 0.0]
    - [0.18471241728453217, 0.0]
    - [0.028391974562361207, 0.0]
    - [4.210537153143897e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0950466059282306e-05}
  stable: true
  collocation_multipliers:
  - [0.40861334745495326, 0.0]
  - [0.18471241728453217, 0.0]
  - [0.028391974562361207, 0.0]
  - [4.210537153143897e-09, 0.0]
  arclength: 8.57669397920237
  newton_iterations: 3
- parameter: 11.196506546652612
  frequency_hz: 11.1965065467
  initial_state: [-0.4905117576513702, -1.1500452073507552, 85.49253031149921, 111.70410926087499]
  metrics:
    stroke_amplitude_deg: 78.69013928627
    mean_lift_N: 0.05335885342820441
    mean_lift_gf: 5.441088794665294
    mean_drag_N: 0.030085738588140024
    lift_to_drag: 1.7735596974587415
    lift_coefficient: 1.3041073879534586
    aero_power_W: 0.22631109934109667
    damping_power_W: 0.0026024225165839528
    input_power_W: 0.22890406490499743
    rotation_amplitude_deg: 69.03540757075584
    alpha_midstroke_deg: 24.42603605647699
    flip_phase_deg: -20.859491693020804
    flip_duration: 0.144875
    floquet_multipliers:
    - [0.3898810093108441, 0.0]
    - [0.1859665533294991, 0.0]
    - [0.005307278307861683, 0.0]
    - [2.2157341636947247e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.131404432295974e-05}
  stable: true
  collocation_multipliers:
  - [0.3898810093108441, 0.0]
  - [0.1859665533294991, 0.0]
  - [0.005307278307861683, 0.0]
  - [2.2157341636947247e-08, 0.0]
  arclength: 8.622151842493727
  newton_iterations: 5
- parameter: 11.212130428226118
  frequency_hz: 11.2121304282
  initial_state: [-0.4981694304240157, -1.163140077803012, 85.45475283823482, 85.66740662029379]
  metrics:
    stroke_amplitude_deg: 78.39597744560979
    mean_lift_N: 0.0531287044537048
    mean_lift_gf: 5.417620130595545
    mean_drag_N: 0.029994005050067045
    lift_to_drag: 1.771310779104708
    lift_coefficient: 1.304601747694062
    aero_power_W: 0.22490640076036758
    damping_power_W: 0.0025992917513548773
    input_power_W: 0.22752281455640438
    rotation_amplitude_deg: 69.02652326906227
    alpha_midstroke_deg: 24.368054263541346
    flip_phase_deg: -20.827727466064957
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.41696575186066587, 0.0]
    - [0.1833142518877595, 0.0]
    - [0.031456515611309764, 0.0]
    - [4.347308949620875e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.525418809234162e-05}
  stable: true
  collocation_multipliers:
  - [0.41696575186066587, 0.0]
  - [0.1833142518877595, 0.0]
  - [0.031456515611309764, 0.0]
  - [4.347308949620875e-09, 0.0]
  arclength: 8.681247064772492
  newton_iterations: 3
- parameter: 11.231696740098789
  frequency_hz: 11.2316967401
  initial_state: [-0.5077397302856387, -1.172803964905638, 85.61258540479561, 22.29890259912096]
  metrics:
    stroke_amplitude_deg: 77.97416821871781
    mean_lift_N: 0.0528006033518433
    mean_lift_gf: 5.384163129289135
    mean_drag_N: 0.029880558395899447
    lift_to_drag: 1.7670554429494598
    lift_coefficient: 1.3060482373908626
    aero_power_W: 0.2229556767569952
    damping_power_W: 0.002594327981503242
    input_power_W: 0.2255484913624716
    rotation_amplitude_deg: 69.01041045490584
    alpha_midstroke_deg: 24.416053207525277
    flip_phase_deg: -20.74480312172543
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.42061300035878446, 0.0]
    - [0.18101688456337575, 0.0]
    - [0.018586343605200627, 0.0]
    - [8.600932309219021e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.7097590310182195e-06}
  stable: true
  collocation_multipliers:
  - [0.42061300035878446, 0.0]
  - [0.18101688456337575, 0.0]
  - [0.018586343605200627, 0.0]
  - [8.600932309219021e-09, 0.0]
  arclength: 8.758070853734887
  newton_iterations: 3
- parameter: 11.259755611053174
  frequency_hz: 11.2597556111
  initial_state: [-0.5216337393114554, -1.164366360877896, 85.85716333132078, -84.46006694279541]
  metrics:
    stroke_amplitude_deg: 77.41074613134097
    mean_lift_N: 0.052332033506386204
    mean_lift_gf: 5.336382302456619
    mean_drag_N: 0.02969238846870661
    lift_to_drag: 1.7624730176738717
    lift_coefficient: 1.3068319572950395
    aero_power_W: 0.2202350325389332
    damping_power_W: 0.0025909268586766627
    input_power_W: 0.2228411396165163
    rotation_amplitude_deg: 68.99691767002193
    alpha_midstroke_deg: 24.473922443025305
    flip_phase_deg: -20.703925047797792
    flip_duration: 0.148
    floquet_multipliers:
    - [0.39281211281712203, 0.0]
    - [0.1746674904420307, 0.0]
    - [-0.00012892653479856288, 0.0]
    - [-4.143857681559612e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.812125863547337e-05}
  stable: true
  collocation_multipliers:
  - [0.39281211281712203, 0.0]
  - [0.1746674904420307, 0.0]
  - [-0.00012892653479856288, 0.0]
  - [-4.143857681559612e-07, 0.0]
  arclength: 8.857941779386001
  newton_iterations: 5
- parameter: 11.299243491845308
  frequency_hz: 11.2992434918
  initial_state: [-0.5424065466114548, -1.1095816140303636, 84.77913966971308, -127.95569892133138]
  metrics:
    stroke_amplitude_deg: 76.58301756409445
    mean_lift_N: 0.05147644268941614
    mean_lift_gf: 5.249136319682679
    mean_drag_N: 0.029285273268867297
    lift_to_drag: 1.757758659678956
    lift_coefficient: 1.3042396947693142
    aero_power_W: 0.21608446062931694
    damping_power_W: 0.002605210194182193
    input_power_W: 0.218696376390927
    rotation_amplitude_deg: 68.9887434500221
    alpha_midstroke_deg: 24.47553646052731
    flip_phase_deg: -20.997018303113776
    flip_duration: 0.146
    floquet_multipliers:
    - [0.3934374057557022, 0.0]
    - [0.08591399952176795, 0.0]
    - [0.012656543068107623, 0.0]
    - [1.7518007486644281e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0661538789712325e-05}
  stable: true
  collocation_multipliers:
  - [0.3934374057557022, 0.0]
  - [0.08591399952176795, 0.0]
  - [0.012656543068107623, 0.0]
  - [1.7518007486644281e-09, 0.0]
  arclength: 8.987773982732449
  newton_iterations: 11
- parameter: 11.30209432656151
  frequency_hz: 11.3020943266
  initial_state: [-0.5444400930836087, -1.1003593105781178, 84.60191644411273, -126.48511454445435]
  metrics:
    stroke_amplitude_deg: 76.51998893457971
    mean_lift_N: 0.051346794401619975
    mean_lift_gf: 5.23591587357762
    mean_drag_N: 0.029196963922219085
    lift_to_drag: 1.7586347175825607
    lift_coefficient: 1.302441586184956
    aero_power_W: 0.21572152090251004
    damping_power_W: 0.0026136398088896775
    input_power_W: 0.21833834173773595
    rotation_amplitude_deg: 68.99755476586529
    alpha_midstroke_deg: 24.511137145252924
    flip_phase_deg: -21.18124184310355
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.6960633336687316, 0.0]
    - [0.1726550837864168, 0.10124393712126804]
    - [0.1726550837864168, -0.10124393712126804]
    - [4.0085866975629637e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4569252064997363e-05}
  stable: true
  collocation_multipliers:
  - [0.6960633336687316, 0.0]
  - [0.1726550837864168, 0.10124393712126804]
  - [0.1726550837864168, -0.10124393712126804]
  - [4.0085866975629637e-11, 0.0]
  arclength: 9.007248813234416
  newton_iterations: 12
- parameter: 11.305996027382495
  frequency_hz: 11.3059960274
  initial_state: [-0.5467502918857617, -1.0900698865731404, 84.39013280497227, -124.604979331285]
  metrics:
    stroke_amplitude_deg: 76.43462468124363
    mean_lift_N: 0.05119712726084099
    mean_lift_gf: 5.220654072577383
    mean_drag_N: 0.029099816317187055
    lift_to_drag: 1.759362557577476
    lift_coefficient: 1.3006493616796106
    aero_power_W: 0.21526397082351145
    damping_power_W: 0.00262117770370469
    input_power_W: 0.21788880266722527
    rotation_amplitude_deg: 69.00316109946665
    alpha_midstroke_deg: 24.497997387866196
    flip_phase_deg: -21.380349902026694
    flip_duration: 0.144
    floquet_multipliers:
    - [0.47321189893299087, 0.0]
    - [0.18615501878128723, 0.0]
    - [0.06261680775603061, 0.0]
    - [1.5833665350756448e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6770664505903394e-05}
  stable: true
  collocation_multipliers:
  - [0.47321189893299087, 0.0]
  - [0.18615501878128723, 0.0]
  - [0.06261680775603061, 0.0]
  - [1.5833665350756448e-10, 0.0]
  arclength: 9.018933711535595
  newton_iterations: 4
- parameter: 11.315015684918103
  frequency_hz: 11.3150156849
  initial_state: [-0.5507964564381841, -1.078200523217389, 83.99924251915193, -122.03399770854399]
  metrics:
    stroke_amplitude_deg: 76.2309439467777
    mean_lift_N: 0.05100411824829114
    mean_lift_gf: 5.200972630642588
    mean_drag_N: 0.02901272552047091
    lift_to_drag: 1.7579912722196147
    lift_coefficient: 1.3006034430809488
    aero_power_W: 0.21428573128238998
    damping_power_W: 0.002620726182812675
    input_power_W: 0.21691067909681477
    rotation_amplitude_deg: 69.00124415156064
    alpha_midstroke_deg: 24.480836131036718
    flip_phase_deg: -21.43478930049973
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.39859262612444923, 0.0]
    - [0.2170708955369954, 0.0]
    - [0.003189597477445551, 0.0]
    - [3.8795484825688134e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9462534669557148e-05}
  stable: true
  collocation_multipliers:
  - [0.39859262612444923, 0.0]
  - [0.2170708955369954, 0.0]
  - [0.003189597477445551, 0.0]
  - [3.8795484825688134e-08, 0.0]
  arclength: 9.03412407932713
  newton_iterations: 3
- parameter: 11.327222118831946
  frequency_hz: 11.3272221188
  initial_state: [-0.555921188795144, -1.0654427039877716, 83.48856632807158, -118.88509327686606]
  metrics:
    stroke_amplitude_deg: 75.94881588230218
    mean_lift_N: 0.050776425625411944
    mean_lift_gf: 5.17775444473005
    mean_drag_N: 0.02892848341390572
    lift_to_drag: 1.7552398063496157
    lift_coefficient: 1.3016249027375906
    aero_power_W: 0.2129596898245934
    damping_power_W: 0.0026158382284513166
    input_power_W: 0.2155725901954849
    rotation_amplitude_deg: 68.99159292168306
    alpha_midstroke_deg: 24.54488723027156
    flip_phase_deg: -21.398344901921707
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.38676067775661227, 0.0]
    - [0.22013239534743484, 0.0]
    - [0.02602348417651163, 0.0]
    - [7.4300160488219305e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3628159114138485e-05}
  stable: true
  collocation_multipliers:
  - [0.38676067775661227, 0.0]
  - [0.22013239534743484, 0.0]
  - [0.02602348417651163, 0.0]
  - [7.4300160488219305e-09, 0.0]
  arclength: 9.053871557456125
  newton_iterations: 4
- parameter: 11.343223795842004
  frequency_hz: 11.3432237958
  initial_state: [-0.562496079000417, -1.0501514454758352, 82.83197756521056, -114.68778456790446]
  metrics:
    stroke_amplitude_deg: 75.5860747654119
    mean_lift_N: 0.05049346211637552
    mean_lift_gf: 5.148900196945493
    mean_drag_N: 0.0288288919808588
    lift_to_drag: 1.751488130376329
    lift_coefficient: 1.303140174823363
    aero_power_W: 0.211236603845129
    damping_power_W: 0.002608462842117648
    input_power_W: 0.21384233169805086
    rotation_amplitude_deg: 68.97854502431687
    alpha_midstroke_deg: 24.53462441754869
    flip_phase_deg: -21.319229306234863
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.3852430044737215, 0.0]
    - [0.21962280399000647, 0.0]
    - [0.037753021854227534, 0.0]
    - [6.7839962229996024e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2789746417634714e-05}
  stable: true
  collocation_multipliers:
  - [0.3852430044737215, 0.0]
  - [0.21962280399000647, 0.0]
  - [0.037753021854227534, 0.0]
  - [6.7839962229996024e-09, 0.0]
  arclength: 9.079543279023818
  newton_iterations: 2
- parameter: 11.363828686686087
  frequency_hz: 11.3638286867
  initial_state: [-0.5707955526206143, -1.0315348219634166, 81.98258572541405, -108.90167510527006]
  metrics:
    stroke_amplitude_deg: 75.11789761189499
    mean_lift_N: 0.05012648470658098
    mean_lift_gf: 5.111478915489079
    mean_drag_N: 0.028700012029858425
    lift_to_drag: 1.746566679290282
    lift_coefficient: 1.3050994767930244
    aero_power_W: 0.20899612740086868
    damping_power_W: 0.0025990787484164155
    input_power_W: 0.21159275127764593
    rotation_amplitude_deg: 68.95946850077596
    alpha_midstroke_deg: 24.52066475816451
    flip_phase_deg: -21.206342974797955
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.38820394099550903, 0.0]
    - [0.21697343115248463, 0.0]
    - [0.03805548105124977, 0.0]
    - [7.811369668828327e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1601870216905816e-05}
  stable: true
  collocation_multipliers:
  - [0.38820394099550903, 0.0]
  - [0.21697343115248463, 0.0]
  - [0.03805548105124977, 0.0]
  - [7.811369668828327e-09, 0.0]
  arclength: 9.11291651706182
  newton_iterations: 3
- parameter: 11.390067282034416
  frequency_hz: 11.390067282
  initial_state: [-0.58117896003127, -1.0089183795288037, 80.88573325790946, -100.72969116154077]
  metrics:
    stroke_amplitude_deg: 74.51925493139309
    mean_lift_N: 0.04964309604028593
    mean_lift_gf: 5.062186989469995
    mean_drag_N: 0.028524666998204166
    lift_to_drag: 1.7403567250552416
    lift_coefficient: 1.3073198125115388
    aero_power_W: 0.20609614970108492
    damping_power_W: 0.002588609921299624
    input_power_W: 0.208682661190221
    rotation_amplitude_deg: 68.93650799233716
    alpha_midstroke_deg: 24.47818405067304
    flip_phase_deg: -21.073655684500835
    flip_duration: 0.151
    floquet_multipliers:
    - [0.3974472243555388, 0.0]
    - [0.2104203583938852, 0.0]
    - [0.026483128542685024, 0.0]
    - [1.2900628451268284e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0055613396804774e-05}
  stable: true
  collocation_multipliers:
  - [0.3974472243555388, 0.0]
  - [0.2104203583938852, 0.0]
  - [0.026483128542685024, 0.0]
  - [1.2900628451268284e-08, 0.0]
  arclength: 9.15630172651122
  newton_iterations: 3
- parameter: 11.42287561750181
  frequency_hz: 11.4228756175
  initial_state: [-0.5940333862876487, -0.9817995215584713, 79.48877009296616, -88.76712161827166]
  metrics:
    stroke_amplitude_deg: 73.77344025413957
    mean_lift_N: 0.04899875244502928
    mean_lift_gf: 4.9964822283888255
    mean_drag_N: 0.028271714425905235
    lift_to_drag: 1.7331369335045335
    lift_coefficient: 1.3090210356305314
    aero_power_W: 0.20239945613414603
    damping_power_W: 0.0025804211178495906
    input_power_W: 0.20498429306966168
    rotation_amplitude_deg: 68.9111227732298
    alpha_midstroke_deg: 24.506679321946265
    flip_phase_deg: -20.980478410447375
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.42079348117909604, 0.0]
    - [0.19395330535783428, 0.0]
    - [0.004035738420765444, 0.0]
    - [5.153391158528879e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1542224528163834e-05}
  stable: true
  collocation_multipliers:
  - [0.42079348117909604, 0.0]
  - [0.19395330535783428, 0.0]
  - [0.004035738420765444, 0.0]
  - [5.153391158528879e-08, 0.0]
  arclength: 9.212702498795442
  newton_iterations: 7
- parameter: 11.44106938379373
  frequency_hz: 11.4410693838
  initial_state: [-0.6013239515224545, -0.9662601478787181, 78.67594066459576, -80.53689481750322]
  metrics:
    stroke_amplitude_deg: 73.35582833990571
    mean_lift_N: 0.04859281624889652
    mean_lift_gf: 4.955088256325709
    mean_drag_N: 0.02809260238660377
    lift_to_drag: 1.7297370880836755
    lift_coefficient: 1.3088267154454736
    aero_power_W: 0.20027008067983737
    damping_power_W: 0.0025812586720905264
    input_power_W: 0.2028558698609721
    rotation_amplitude_deg: 68.89997917597935
    alpha_midstroke_deg: 24.574124535229334
    flip_phase_deg: -21.02221905359116
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.4560625732587211, 0.0]
    - [0.16853342075762806, 0.0]
    - [0.005835378602158736, 0.0]
    - [3.706686998209846e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2333635439299684e-05}
  stable: true
  collocation_multipliers:
  - [0.4560625732587211, 0.0]
  - [0.16853342075762806, 0.0]
  - [0.005835378602158736, 0.0]
  - [3.706686998209846e-08, 0.0]
  arclength: 9.246542962165975
  newton_iterations: 3
- parameter: 11.457533715562082
  frequency_hz: 11.4575337156
  initial_state: [-0.6093748951801675, -0.9448197356507481, 77.81604157294, -66.51384086859161]
  metrics:
    stroke_amplitude_deg: 72.97797539584738
    mean_lift_N: 0.04801659500505154
    mean_lift_gf: 4.896330041864606
    mean_drag_N: 0.027749125696518974
    lift_to_drag: 1.7303822661005512
    lift_coefficient: 1.302980816361322
    aero_power_W: 0.19813600104794407
    damping_power_W: 0.0026060930403595736
    input_power_W: 0.20074685301171416
    rotation_amplitude_deg: 68.91684291676269
    alpha_midstroke_deg: 24.61800914241899
    flip_phase_deg: -21.58208626982209
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.9089221937653358, 0.0]
    - [0.19805319828385232, 0.12792847211037664]
    - [0.19805319828385232, -0.12792847211037664]
    - [3.5820401815837554e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.37060922207212e-05}
  stable: true
  collocation_multipliers:
  - [0.9089221937653358, 0.0]
  - [0.19805319828385232, 0.12792847211037664]
  - [0.19805319828385232, -0.12792847211037664]
  - [3.5820401815837554e-11, 0.0]
  arclength: 9.290535564547667
  newton_iterations: 6
- parameter: 11.469462513206873
  frequency_hz: 11.4694625132
  initial_state: [-0.6136150453909192, -0.934325573277368, 77.23764309374019, -57.62097298498932]
  metrics:
    stroke_amplitude_deg: 72.68126790898205
    mean_lift_N: 0.04765812013756431
    mean_lift_gf: 4.8597757784324225
    mean_drag_N: 0.027555932734815894
    lift_to_drag: 1.7295048799908723
    lift_coefficient: 1.3011230077052265
    aero_power_W: 0.19665541214702062
    damping_power_W: 0.0026116316846722678
    input_power_W: 0.19927193785883332
    rotation_amplitude_deg: 68.92132678961804
    alpha_midstroke_deg: 24.592758000048217
    flip_phase_deg: -21.85578704974106
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.30948674887051403, 0.043190833047344855]
    - [0.30948674887051403, -0.043190833047344855]
    - [0.011895944726074685, 0.0]
    - [2.5985448161410537e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.455954005877016e-05}
  stable: true
  collocation_multipliers:
  - [0.30948674887051403, 0.043190833047344855]
  - [0.30948674887051403, -0.043190833047344855]
  - [0.011895944726074685, 0.0]
  - [2.5985448161410537e-08, 0.0]
  arclength: 9.312531865738514
  newton_iterations: 5
- parameter: 11.485990577146072
  frequency_hz: 11.4859905771
  initial_state: [-0.6184642614816872, -0.9273775692157311, 76.52972647527834, -50.67643890587693]
  metrics:
    stroke_amplitude_deg: 72.2756719756892
    mean_lift_N: 0.047336058284144764
    mean_lift_gf: 4.826934609081059
    mean_drag_N: 0.027441454164632083
    lift_to_drag: 1.7249835959915651
    lift_coefficient: 1.303117192150592
    aero_power_W: 0.19473465431640266
    damping_power_W: 0.0026015044723845244
    input_power_W: 0.19734110850701647
    rotation_amplitude_deg: 68.90394507388227
    alpha_midstroke_deg: 24.622420399303206
    flip_phase_deg: -21.76663871578393
    flip_duration: 0.149875
    floquet_multipliers:
    - [0.30491805408667016, 0.05095787586976974]
    - [0.30491805408667016, -0.05095787586976974]
    - [0.04231834895128049, 0.0]
    - [1.0755463671409392e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.508204330427251e-05}
  stable: true
  collocation_multipliers:
  - [0.30491805408667016, 0.05095787586976974]
  - [0.30491805408667016, -0.05095787586976974]
  - [0.04231834895128049, 0.0]
  - [1.0755463671409392e-08, 0.0]
  arclength: 9.341127057286615
  newton_iterations: 2
- parameter: 11.50752836813659
  frequency_hz: 11.5075283681
  initial_state: [-0.6245983999101778, -0.9199636636349627, 75.61427463428767, -41.837307472765715]
  metrics:
    stroke_amplitude_deg: 71.75104324426113
    mean_lift_N: 0.046925317369493964
    mean_lift_gf: 4.7850506920807785
    mean_drag_N: 0.0273001068918802
    lift_to_drag: 1.718869363967613
    lift_coefficient: 1.3058678846758944
    aero_power_W: 0.19223865031220294
    damping_power_W: 0.002587854382322752
    input_power_W: 0.19483152287674002
    rotation_amplitude_deg: 68.87901291799602
    alpha_midstroke_deg: 24.64411341507597
    flip_phase_deg: -21.615539059785114
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.30237494055367, 0.05072397036984661]
    - [0.30237494055367, -0.05072397036984661]
    - [0.04968667777024692, 0.0]
    - [1.8083137566244773e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5756521019970872e-05}
  stable: true
  collocation_multipliers:
  - [0.30237494055367, 0.05072397036984661]
  - [0.30237494055367, -0.05072397036984661]
  - [0.04968667777024692, 0.0]
  - [1.8083137566244773e-09, 0.0]
  arclength: 9.378300806299146
  newton_iterations: 2
- parameter: 11.534946705189608
  frequency_hz: 11.5349467052
  initial_state: [-0.6322229785835043, -0.912392612426022, 74.43794638247138, -30.11093546708447]
  metrics:
    stroke_amplitude_deg: 71.08230501937979
    mean_lift_N: 0.046388665653038584
    mean_lift_gf: 4.73032744648158
    mean_drag_N: 0.027110009557481357
    lift_to_drag: 1.711126864587808
    lift_coefficient: 1.3090922811911063
    aero_power_W: 0.18902535176983948
    damping_power_W: 0.0025721180479229885
    input_power_W: 0.19160258355894802
    rotation_amplitude_deg: 68.85089523453604
    alpha_midstroke_deg: 24.644384099726498
    flip_phase_deg: -21.427332071709895
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.30466300959276726, 0.02724609770384857]
    - [0.30466300959276726, -0.02724609770384857]
    - [0.03815509798659297, 0.0]
    - [1.2205273912087101e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6689312276313438e-05}
  stable: true
  collocation_multipliers:
  - [0.30466300959276726, 0.02724609770384857]
  - [0.30466300959276726, -0.02724609770384857]
  - [0.03815509798659297, 0.0]
  - [1.2205273912087101e-08, 0.0]
  arclength: 9.426626680015437
  newton_iterations: 3
- parameter: 11.568971005333076
  frequency_hz: 11.5689710053
  initial_state: [-0.6415681220902062, -0.9058527331335046, 72.95229978799682, -13.880505283589843]
  metrics:
    stroke_amplitude_deg: 70.25236547793932
    mean_lift_N: 0.04567876621156408
    mean_lift_gf: 4.657937849476027
    mean_drag_N: 0.026840723021542334
    lift_to_drag: 1.70184559390976
    lift_coefficient: 1.3119448133443878
    aero_power_W: 0.18496535161169717
    damping_power_W: 0.0025580097874459726
    input_power_W: 0.18752473459581037
    rotation_amplitude_deg: 68.8157438709207
    alpha_midstroke_deg: 24.635801938385427
    flip_phase_deg: -21.26063879784179
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.371231095520454, 0.0]
    - [0.24614408625012424, 0.0]
    - [0.011062965213415021, 0.0]
    - [5.7071333342782904e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.3227495572450884e-06}
  stable: true
  collocation_multipliers:
  - [0.371231095520454, 0.0]
  - [0.24614408625012424, 0.0]
  - [0.011062965213415021, 0.0]
  - [5.7071333342782904e-08, 0.0]
  arclength: 9.489450315846613
  newton_iterations: 5
- parameter: 11.606958536031028
  frequency_hz: 11.606958536
  initial_state: [-0.6530398777951336, -0.9049730792232473, 71.18935955057417, 13.76844285510979]
  metrics:
    stroke_amplitude_deg: 69.32180775903697
    mean_lift_N: 0.04466762028459615
    mean_lift_gf: 4.554829659934447
    mean_drag_N: 0.026353011061355697
    lift_to_drag: 1.694972167719277
    lift_coefficient: 1.3089671919450012
    aero_power_W: 0.18011855005159524
    damping_power_W: 0.0025684239790874255
    input_power_W: 0.1826887189947353
    rotation_amplitude_deg: 68.80306253076593
    alpha_midstroke_deg: 24.708240275007974
    flip_phase_deg: -21.571886432428872
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.6419115897787464, 0.0]
    - [0.12459819053371338, 0.1310004137494848]
    - [0.12459819053371338, -0.1310004137494848]
    - [1.7696070618065267e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.551569808065778e-06}
  stable: true
  collocation_multipliers:
  - [0.6419115897787464, 0.0]
  - [0.12459819053371338, 0.1310004137494848]
  - [0.12459819053371338, -0.1310004137494848]
  - [1.7696070618065267e-09, 0.0]
  arclength: 9.571121042427142
  newton_iterations: 5
- parameter: 11.607513159292525
  frequency_hz: 11.6075131593
  initial_state: [-0.6544748184431288, -0.9077660607844305, 71.08093680705733, 23.819534087543403]
  metrics:
    stroke_amplitude_deg: 69.30166343820909
    mean_lift_N: 0.044443119869445935
    mean_lift_gf: 4.531936988619552
    mean_drag_N: 0.026165228405016054
    lift_to_drag: 1.6985565415865387
    lift_coefficient: 1.3030210212816038
    aero_power_W: 0.1798164648293814
    damping_power_W: 0.0025912961302310693
    input_power_W: 0.182409612612207
    rotation_amplitude_deg: 68.8263983369915
    alpha_midstroke_deg: 24.73282011007777
    flip_phase_deg: -22.114974649985022
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.9636620548883292, 0.0]
    - [0.21045761886123532, 0.1300431503707331]
    - [0.21045761886123532, -0.1300431503707331]
    - [1.0675842958585131e-09, 0.0]
    stable: true
    periodicity_residual: 0.01056862893638381
  verification: {status: verified, energy_balance_error: 1.0151069167978597e-05}
  stable: true
  collocation_multipliers:
  - [1.166475306688477, 0.0]
  - [0.20749126514143496, 0.14078686054995712]
  - [0.20749126514143496, -0.14078686054995712]
  - [3.447349237923375e-09, 0.0]
  arclength: 9.597664028565815
  newton_iterations: 5
- parameter: 11.655348615006439
  frequency_hz: 11.655348615
  initial_state: [-0.6628803222094116, -0.9199611292881724, 69.06535350803375, 49.85861154427242]
  metrics:
    stroke_amplitude_deg: 68.07533115661928
    mean_lift_N: 0.04340914579554716
    mean_lift_gf: 4.426500975924211
    mean_drag_N: 0.02576319931180888
    lift_to_drag: 1.6849283844825143
    lift_coefficient: 1.3081686882636674
    aero_power_W: 0.1741395199940077
    damping_power_W: 0.002562657573865306
    input_power_W: 0.1767043410972994
    rotation_amplitude_deg: 68.77928247550463
    alpha_midstroke_deg: 24.756906065455297
    flip_phase_deg: -22.009671884006753
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.30049638901904624, 0.12765310455825513]
    - [0.30049638901904624, -0.12765310455825513]
    - [0.05776651269418187, 0.0]
    - [1.3681158266014745e-08, 0.0]
    stable: true
    periodicity_residual: 0.0015216937875788647
  verification: {status: verified, energy_balance_error: 1.2243781974808864e-05}
  stable: true
  collocation_multipliers:
  - [0.3011832814879195, 0.1272270085514549]
  - [0.3011832814879195, -0.1272270085514549]
  - [0.057060508656437386, 0.0]
  - [1.6663100576054005e-08, 0.0]
  arclength: 9.632169910546088
  newton_iterations: 5
- parameter: 11.678198605217242
  frequency_hz: 11.6781986052
  initial_state: [-0.6665704902639904, -0.9269242629830935, 68.11786032295761, 60.03257144197606]
  metrics:
    stroke_amplitude_deg: 67.49760203749275
    mean_lift_N: 0.04295699704346574
    mean_lift_gf: 4.380394634606694
    mean_drag_N: 0.025607126868087752
    lift_to_drag: 1.6775406809500302
    lift_coefficient: 1.3116503615481367
    aero_power_W: 0.17146075413496933
    damping_power_W: 0.002546142895208202
    input_power_W: 0.17400918201136775
    rotation_amplitude_deg: 68.75292867001048
    alpha_midstroke_deg: 24.744114549665593
    flip_phase_deg: -21.816061402265195
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.3016181391787147, 0.12152811568719812]
    - [0.3016181391787147, -0.12152811568719812]
    - [0.04974415994382033, 0.0]
    - [2.3018080118633817e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3131382860397413e-05}
  stable: true
  collocation_multipliers:
  - [0.3016181391787147, 0.12152811568719812]
  - [0.3016181391787147, -0.12152811568719812]
  - [0.04974415994382033, 0.0]
  - [2.3018080118633817e-08, 0.0]
  arclength: 9.677027557120443
  newton_iterations: 2
- parameter: 11.705937330654555
  frequency_hz: 11.7059373307
  initial_state: [-0.6709842955431924, -0.9378691753172206, 66.96809507697297, 73.23346793372464]
  metrics:
    stroke_amplitude_deg: 66.80101218422601
    mean_lift_N: 0.04238815739523863
    mean_lift_gf: 4.322389133418509
    mean_drag_N: 0.02539981900761873
    lift_to_drag: 1.6688369859062464
    lift_coefficient: 1.315160128235052
    aero_power_W: 0.16818913923243242
    damping_power_W: 0.0025293239808399154
    input_power_W: 0.17072089436986926
    rotation_amplitude_deg: 68.72110642686836
    alpha_midstroke_deg: 24.782291341201955
    flip_phase_deg: -21.613979138158346
    flip_duration: 0.162625
    floquet_multipliers:
    - [0.3035639304814235, 0.10839579825084636]
    - [0.3035639304814235, -0.10839579825084636]
    - [0.030400652960161707, 0.0]
    - [4.46593611254896e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4240533391617818e-05}
  stable: true
  collocation_multipliers:
  - [0.3035639304814235, 0.10839579825084636]
  - [0.3035639304814235, -0.10839579825084636]
  - [0.030400652960161707, 0.0]
  - [4.46593611254896e-08, 0.0]
  arclength: 9.735342497667105
  newton_iterations: 2
- parameter: 11.736734177439546
  frequency_hz: 11.7367341774
  initial_state: [-0.6759687886901871, -0.9552184460655917, 65.68749750794166, 90.38082940009734]
  metrics:
    stroke_amplitude_deg: 66.0311934974391
    mean_lift_N: 0.04170745478014676
    mean_lift_gf: 4.252976784135944
    mean_drag_N: 0.025124325643534843
    lift_to_drag: 1.660042755849218
    lift_coefficient: 1.3174478334996078
    aero_power_W: 0.16448262279876066
    damping_power_W: 0.0025176782888040226
    input_power_W: 0.16700792831169087
    rotation_amplitude_deg: 68.68860984898481
    alpha_midstroke_deg: 24.812292618817537
    flip_phase_deg: -21.492385891062955
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.30928586755259857, 0.05846290595131668]
    - [0.30928586755259857, -0.05846290595131668]
    - [0.0025804757463093225, 0.0]
    - [6.623978780961176e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.566983258391394e-05}
  stable: true
  collocation_multipliers:
  - [0.30928586755259857, 0.05846290595131668]
  - [0.30928586755259857, -0.05846290595131668]
  - [0.0025804757463093225, 0.0]
  - [6.623978780961176e-07, 0.0]
  arclength: 9.811151920377766
  newton_iterations: 6
- parameter: 11.763373072502246
  frequency_hz: 11.7633730725
  initial_state: [-0.68250862391721, -1.0033341971900411, 64.54433754245572, 128.90921169894307]
  metrics:
    stroke_amplitude_deg: 65.34689217412316
    mean_lift_N: 0.040723681438983556
    mean_lift_gf: 4.152659821547986
    mean_drag_N: 0.024555200758685156
    lift_to_drag: 1.6584544284200007
    lift_coefficient: 1.3075129093120905
    aero_power_W: 0.16071136994812837
    damping_power_W: 0.00255222560501253
    input_power_W: 0.16327109454535924
    rotation_amplitude_deg: 68.70518196107759
    alpha_midstroke_deg: 24.801237659351532
    flip_phase_deg: -22.36053595922108
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [1.8196194324191193, 0.0]
    - [0.21280981859270182, 0.19412492846266832]
    - [0.21280981859270182, -0.19412492846266832]
    - [1.2007861138100617e-09, 0.0]
    stable: false
    periodicity_residual: 0.017378541491692198
  verification: {status: verified, energy_balance_error: 4.5929698941584006e-05}
  stable: false
  collocation_multipliers:
  - [1.7381444658650773, 0.0]
  - [0.2096591981672658, 0.19610740423992915]
  - [0.2096591981672658, -0.19610740423992915]
  - [1.7126276976981285e-10, 0.0]
  arclength: 9.886961343088426
  newton_iterations: 8
- parameter: 11.765519475051654
  frequency_hz: 11.7655194751
  initial_state: [-0.6830438755080274, -1.0201857001311272, 64.49007997544292, 140.73270114635]
  metrics:
    stroke_amplitude_deg: 65.27706728648542
    mean_lift_N: 0.04051913557205706
    mean_lift_gf: 4.131801947867729
    mean_drag_N: 0.02440038946876113
    lift_to_drag: 1.6605938042067785
    lift_coefficient: 1.3032545791756815
    aero_power_W: 0.1603181897833521
    damping_power_W: 0.002565346609746377
    input_power_W: 0.1628909974877917
    rotation_amplitude_deg: 68.71994861482027
    alpha_midstroke_deg: 24.789656627633573
    flip_phase_deg: -22.808943088858285
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.30987712251754007, 0.19454952333537331]
    - [0.30987712251754007, -0.19454952333537331]
    - [8.808758138679062e-05, 0.0]
    - [1.6589851212607348e-05, 0.0]
    stable: true
    periodicity_residual: 0.0004871298258024377
  verification: {status: verified, energy_balance_error: 4.580421759515805e-05}
  stable: true
  collocation_multipliers:
  - [0.31191860133438326, 0.19350426478244537]
  - [0.31191860133438326, -0.19350426478244537]
  - [-3.327260752828986e-05, 1.4188650855045225e-05]
  - [-3.327260752828986e-05, -1.4188650855045225e-05]
  arclength: 9.909704169901625
  newton_iterations: 7
- parameter: 11.772903342087856
  frequency_hz: 11.7729033421
  initial_state: [-0.6834938444926093, -1.0265053581609955, 64.21492569626405, 144.65871918536197]
  metrics:
    stroke_amplitude_deg: 65.08555380660704
    mean_lift_N: 0.040366770508680545
    mean_lift_gf: 4.116265035326085
    mean_drag_N: 0.02434359720617823
    lift_to_drag: 1.6582089395742938
    lift_coefficient: 1.3043682256637827
    aero_power_W: 0.15948995216719514
    damping_power_W: 0.002559577623587808
    input_power_W: 0.16205694256171926
    rotation_amplitude_deg: 68.71164574052776
    alpha_midstroke_deg: 24.8317354933094
    flip_phase_deg: -22.78579762687892
    flip_duration: 0.155875
    floquet_multipliers:
    - [0.2985093548121145, 0.19570233556773578]
    - [0.2985093548121145, -0.19570233556773578]
    - [0.02534719555439864, 0.0]
    - [6.841885828622744e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.574176717850632e-05}
  stable: true
  collocation_multipliers:
  - [0.2985093548121145, 0.19570233556773578]
  - [0.2985093548121145, -0.19570233556773578]
  - [0.02534719555439864, 0.0]
  - [6.841885828622744e-08, 0.0]
  arclength: 9.923349865989543
  newton_iterations: 2
- parameter: 11.782779069354387
  frequency_hz: 11.7827790694
  initial_state: [-0.6840374542022388, -1.0335559987144156, 63.84056101272106, 148.87956326373256]
  metrics:
    stroke_amplitude_deg: 64.82881154412438
    mean_lift_N: 0.040175103366505524
    mean_lift_gf: 4.096720426088983
    mean_drag_N: 0.024280587957521978
    lift_to_drag: 1.6546182257526232
    lift_coefficient: 1.3062851344178157
    aero_power_W: 0.15839120179251515
    damping_power_W: 0.0025507459995343274
    input_power_W: 0.16094358818196072
    rotation_amplitude_deg: 68.69826770646507
    alpha_midstroke_deg: 24.854303784833697
    flip_phase_deg: -22.707888442007707
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.2936567825198175, 0.1954849070913461]
    - [0.2936567825198175, -0.1954849070913461]
    - [0.0486610463330184, 0.0]
    - [3.588804067140852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0192328441160096e-05}
  stable: true
  collocation_multipliers:
  - [0.2936567825198175, 0.1954849070913461]
  - [0.2936567825198175, -0.1954849070913461]
  - [0.0486610463330184, 0.0]
  - [3.588804067140852e-08, 0.0]
  arclength: 9.941089270903838
  newton_iterations: 4
- parameter: 11.795713554605431
  frequency_hz: 11.7957135546
  initial_state: [-0.684755959643639, -1.0424415067189694, 63.352669368647305, 153.91762674216685]
  metrics:
    stroke_amplitude_deg: 64.49735336638666
    mean_lift_N: 0.039931718131658245
    mean_lift_gf: 4.071902039091662
    mean_drag_N: 0.024201295364101802
    lift_to_drag: 1.649982677823504
    lift_coefficient: 1.3088755197147184
    aero_power_W: 0.15695994171995223
    damping_power_W: 0.0025389761669711796
    input_power_W: 0.15950051226380924
    rotation_amplitude_deg: 68.68189506642703
    alpha_midstroke_deg: 24.886672902688797
    flip_phase_deg: -22.587936062456514
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.29292186018133703, 0.19344033243520392]
    - [0.29292186018133703, -0.19344033243520392]
    - [0.05999587342260966, 0.0]
    - [3.738869620015656e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.996061223868312e-06}
  stable: true
  collocation_multipliers:
  - [0.29292186018133703, 0.19344033243520392]
  - [0.29292186018133703, -0.19344033243520392]
  - [0.05999587342260966, 0.0]
  - [3.738869620015656e-08, 0.0]
  arclength: 9.96415049729242
  newton_iterations: 2
- parameter: 11.812340634761524
  frequency_hz: 11.8123406348
  initial_state: [-0.6856570429910215, -1.0540131168329947, 62.72877807430206, 160.1948822834087]
  metrics:
    stroke_amplitude_deg: 64.07499983886636
    mean_lift_N: 0.039620054735618485
    mean_lift_gf: 4.040121217298311
    mean_drag_N: 0.0240995513367722
    lift_to_drag: 1.6440162798866877
    lift_coefficient: 1.3121349097965676
    aero_power_W: 0.155128856910293
    damping_power_W: 0.0025242757575479435
    input_power_W: 0.1576546602615762
    rotation_amplitude_deg: 68.65948511433629
    alpha_midstroke_deg: 24.876932382395022
    flip_phase_deg: -22.42592713959646
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.2914049016615921, 0.19168878949509677]
    - [0.2914049016615921, -0.19168878949509677]
    - [0.06304813115159073, 0.0]
    - [3.6443729197207986e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.68949305234499e-06}
  stable: true
  collocation_multipliers:
  - [0.2914049016615921, 0.19168878949509677]
  - [0.2914049016615921, -0.19168878949509677]
  - [0.06304813115159073, 0.0]
  - [3.6443729197207986e-08, 0.0]
  arclength: 9.99413009159758
  newton_iterations: 2
- parameter: 11.833393670582725
  frequency_hz: 11.8333936706
  initial_state: [-0.6867609304582232, -1.0694709504132767, 61.942308079618165, 168.18904772364147]
  metrics:
    stroke_amplitude_deg: 63.543554422156255
    mean_lift_N: 0.039220705842750364
    mean_lift_gf: 3.9993989632290705
    mean_drag_N: 0.023965775960731257
    lift_to_drag: 1.6365297709122721
    lift_coefficient: 1.3160316756901764
    aero_power_W: 0.15281075483512047
    damping_power_W: 0.002506834186280795
    input_power_W: 0.15531901374290666
    rotation_amplitude_deg: 68.63020569926339
    alpha_midstroke_deg: 24.865376560362886
    flip_phase_deg: -22.22256822446497
    flip_duration: 0.16575
    floquet_multipliers:
    - [0.2863783588112875, 0.19044330289378228]
    - [0.2863783588112875, -0.19044330289378228]
    - [0.06009972626189505, 0.0]
    - [7.420623055065425e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.172872471081461e-06}
  stable: true
  collocation_multipliers:
  - [0.2863783588112875, 0.19044330289378228]
  - [0.2863783588112875, -0.19044330289378228]
  - [0.06009972626189505, 0.0]
  - [7.420623055065425e-09, 0.0]
  arclength: 10.033103564194285
  newton_iterations: 2
- parameter: 11.859502214732146
  frequency_hz: 11.8595022147
  initial_state: [-0.6879459880445484, -1.090512279748558, 60.95500571711129, 178.93908512404508]
  metrics:
    stroke_amplitude_deg: 62.87014426811052
    mean_lift_N: 0.03869917704716008
    mean_lift_gf: 3.9462178263892445
    mean_drag_N: 0.02379045461590739
    lift_to_drag: 1.6266682445523355
    lift_coefficient: 1.3206643842353003
    aero_power_W: 0.14988378058548596
    damping_power_W: 0.002487360657131179
    input_power_W: 0.1523546662276203
    rotation_amplitude_deg: 68.59898354583125
    alpha_midstroke_deg: 24.90298974974973
    flip_phase_deg: -21.975147887554677
    flip_duration: 0.169375
    floquet_multipliers:
    - [0.29598652106593604, 0.1606142047397041]
    - [0.29598652106593604, -0.1606142047397041]
    - [0.02247613889095857, 0.0]
    - [1.5342170416730406e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010813593967783937}
  stable: true
  collocation_multipliers:
  - [0.29598652106593604, 0.1606142047397041]
  - [0.29598652106593604, -0.1606142047397041]
  - [0.02247613889095857, 0.0]
  - [1.5342170416730406e-07, 0.0]
  arclength: 10.083769078570002
  newton_iterations: 4
- parameter: 11.884976906227301
  frequency_hz: 11.8849769062
  initial_state: [-0.6894566940229818, -1.1150261879527537, 60.046880653799846, 189.92409400095394]
  metrics:
    stroke_amplitude_deg: 62.25736216743618
    mean_lift_N: 0.03819490520384692
    mean_lift_gf: 3.8947964089517746
    mean_drag_N: 0.02359394935737015
    lift_to_drag: 1.6188432307504212
    lift_coefficient: 1.323548596228094
    aero_power_W: 0.1470985466144832
    damping_power_W: 0.002472863002033219
    input_power_W: 0.14957326016085856
    rotation_amplitude_deg: 68.5697219290257
    alpha_midstroke_deg: 24.886876636717385
    flip_phase_deg: -21.81006041498576
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.30463457894338664, 0.20583432938398738]
    - [0.30463457894338664, -0.20583432938398738]
    - [0.04381739506037553, 0.0]
    - [5.621676259075361e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.23721602386805e-05}
  stable: true
  collocation_multipliers:
  - [0.30463457894338664, 0.20583432938398738]
  - [0.30463457894338664, -0.20583432938398738]
  - [0.04381739506037553, 0.0]
  - [5.621676259075361e-08, 0.0]
  arclength: 10.149634247258435
  newton_iterations: 3
- parameter: 11.909986984098243
  frequency_hz: 11.9099869841
  initial_state: [-0.6907192258552964, -1.1462733312237559, 59.17849191577335, 199.61115104004756]
  metrics:
    stroke_amplitude_deg: 61.60066401223159
    mean_lift_N: 0.037606600089235
    mean_lift_gf: 3.834805982597013
    mean_drag_N: 0.02335913304719845
    lift_to_drag: 1.6099313280697847
    lift_coefficient: 1.3255108349574116
    aero_power_W: 0.14414628473709742
    damping_power_W: 0.0024655337722695116
    input_power_W: 0.1465763041319791
    rotation_amplitude_deg: 68.55025717206725
    alpha_midstroke_deg: 24.937131651356804
    flip_phase_deg: -21.726125524321773
    flip_duration: 0.171375
    floquet_multipliers:
    - [0.24905025565297395, 0.08466844802891775]
    - [0.24905025565297395, -0.08466844802891775]
    - [-0.003337107823356161, 0.0]
    - [-1.96614766507614e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002422927607442306}
  stable: true
  collocation_multipliers:
  - [0.24905025565297395, 0.08466844802891775]
  - [0.24905025565297395, -0.08466844802891775]
  - [-0.003337107823356161, 0.0]
  - [-1.96614766507614e-05, 0.0]
  arclength: 10.235258966553397
  newton_iterations: 9
- parameter: 11.918702689069761
  frequency_hz: 11.9187026891
  initial_state: [-0.6913258413032497, -1.1604221611472723, 59.06505012328822, 188.96261297407665]
  metrics:
    stroke_amplitude_deg: 61.37209935667804
    mean_lift_N: 0.0373749018980534
    mean_lift_gf: 3.811179342390459
    mean_drag_N: 0.02325446335929357
    lift_to_drag: 1.6072141214609728
    lift_coefficient: 1.3252344001671983
    aero_power_W: 0.1430779563232226
    damping_power_W: 0.0024667003035290474
    input_power_W: 0.14549253881646756
    rotation_amplitude_deg: 68.55354449622898
    alpha_midstroke_deg: 24.912868303063156
    flip_phase_deg: -21.764907360412018
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.3376162574793622, 0.027683506286192937]
    - [0.3376162574793622, -0.027683506286192937]
    - [0.00557215391199471, 0.0]
    - [-1.8397429553955603e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0003582163780221106}
  stable: true
  collocation_multipliers:
  - [0.3376162574793622, 0.027683506286192937]
  - [0.3376162574793622, -0.027683506286192937]
  - [0.00557215391199471, 0.0]
  - [-1.8397429553955603e-07, 0.0]
  arclength: 10.286633798130374
  newton_iterations: 5
- parameter: 11.92852097119439
  frequency_hz: 11.9285209712
  initial_state: [-0.6924918335831648, -1.176384538875344, 59.21306334110574, 154.59462480846193]
  metrics:
    stroke_amplitude_deg: 61.16443388605897
    mean_lift_N: 0.03714561252663109
    mean_lift_gf: 3.7877983334401746
    mean_drag_N: 0.023126200400346728
    lift_to_drag: 1.606213380650034
    lift_coefficient: 1.3238810863975352
    aero_power_W: 0.14197236040687497
    damping_power_W: 0.002468068443485871
    input_power_W: 0.14443684541535018
    rotation_amplitude_deg: 68.53512578873651
    alpha_midstroke_deg: 24.923445502755264
    flip_phase_deg: -21.859726767258106
    flip_duration: 0.169375
    floquet_multipliers:
    - [0.13354525542254098, 0.0850633223231737]
    - [0.13354525542254098, -0.0850633223231737]
    - [-0.1520531310005783, 0.0]
    - [1.1850853171874311e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4809701432882114e-05}
  stable: true
  collocation_multipliers:
  - [0.13354525542254098, 0.0850633223231737]
  - [0.13354525542254098, -0.0850633223231737]
  - [-0.1520531310005783, 0.0]
  - [1.1850853171874311e-07, 0.0]
  arclength: 10.353421079180444
  newton_iterations: 4
- parameter: 12.01534443655948
  frequency_hz: 12.0153444366
  initial_state: [-0.6944507691755505, -1.1229428063531262, 60.0512760570626, -223.44634347493627]
  metrics:
    stroke_amplitude_deg: 59.022869284695865
    mean_lift_N: 0.03507938218745772
    mean_lift_gf: 3.577101475779978
    mean_drag_N: 0.02214207530576883
    lift_to_drag: 1.5842861025008907
    lift_coefficient: 1.3232790019617635
    aero_power_W: 0.1327590832376902
    damping_power_W: 0.002449645678150204
    input_power_W: 0.1352356947948912
    rotation_amplitude_deg: 68.48252640489446
    alpha_midstroke_deg: 24.40266426316549
    flip_phase_deg: -22.662008363723047
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.2717841255450838, 0.25425635318440337]
    - [0.2717841255450838, -0.25425635318440337]
    - [0.06193799801911062, 0.0]
    - [1.0989609251296175e-07, 0.0]
    stable: true
    periodicity_residual: 0.0004785018209593061
  verification: {status: verified, energy_balance_error: 0.00019939912381632623}
  stable: true
  collocation_multipliers:
  - [0.2820819652201232, 0.23932570163711653]
  - [0.2820819652201232, -0.23932570163711653]
  - [0.043292589277655905, 0.0]
  - [1.7514208864802734e-07, 0.0]
  arclength: 10.440244544545536
  newton_iterations: 8
- parameter: 12.041177190386282
  frequency_hz: 12.0411771904
  initial_state: [-0.6936248318099316, -1.1026489187775357, 59.09265897357803, -223.7829782175795]
  metrics:
    stroke_amplitude_deg: 58.39753934103304
    mean_lift_N: 0.03462346610008502
    mean_lift_gf: 3.530610973174838
    mean_drag_N: 0.02199210896689455
    lift_to_drag: 1.574358609817952
    lift_coefficient: 1.3284833724917442
    aero_power_W: 0.13026813304655557
    damping_power_W: 0.0024291334469547683
    input_power_W: 0.13271097355862693
    rotation_amplitude_deg: 68.44918437340554
    alpha_midstroke_deg: 24.42505908248846
    flip_phase_deg: -22.40290473363786
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.2732212864817003, 0.24700653199104733]
    - [0.2732212864817003, -0.24700653199104733]
    - [0.04993127225086393, 0.0]
    - [1.53699500172482e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010328509202395088}
  stable: true
  collocation_multipliers:
  - [0.2732212864817003, 0.24700653199104733]
  - [0.2732212864817003, -0.24700653199104733]
  - [0.04993127225086393, 0.0]
  - [1.53699500172482e-07, 0.0]
  arclength: 10.49233862376459
  newton_iterations: 3
- parameter: 12.074317151661461
  frequency_hz: 12.0743171517
  initial_state: [-0.6927211771455238, -1.0736194739091405, 57.87198380832702, -224.4614290736773]
  metrics:
    stroke_amplitude_deg: 57.60754876274642
    mean_lift_N: 0.03401754131339368
    mean_lift_gf: 3.468823840291402
    mean_drag_N: 0.021773559269466163
    lift_to_drag: 1.5623325930500342
    lift_coefficient: 1.3339253978763876
    aero_power_W: 0.12706195468768708
    damping_power_W: 0.002407607961652555
    input_power_W: 0.12946970068590938
    rotation_amplitude_deg: 68.40806829739577
    alpha_midstroke_deg: 24.46126205321197
    flip_phase_deg: -22.122570866665754
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.2738904444918355, 0.2386551244174768]
    - [0.2738904444918355, -0.2386551244174768]
    - [0.0318531147508486, 0.0]
    - [2.6092368047738114e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0661689106649716e-06}
  stable: true
  collocation_multipliers:
  - [0.2738904444918355, 0.2386551244174768]
  - [0.2738904444918355, -0.2386551244174768]
  - [0.0318531147508486, 0.0]
  - [2.6092368047738114e-07, 0.0]
  arclength: 10.560060926749362
  newton_iterations: 5
- parameter: 12.119303489025036
  frequency_hz: 12.119303489
  initial_state: [-0.6922680814505092, -1.0211194703913986, 56.23720316345196, -226.71019225981226]
  metrics:
    stroke_amplitude_deg: 56.557859703827205
    mean_lift_N: 0.033119024390542116
    mean_lift_gf: 3.3772006129047245
    mean_drag_N: 0.021398694270209434
    lift_to_drag: 1.5477123964824968
    lift_coefficient: 1.337361607206084
    aero_power_W: 0.12260243302676721
    damping_power_W: 0.0023919145185991916
    input_power_W: 0.12499734270189597
    rotation_amplitude_deg: 68.36677841311557
    alpha_midstroke_deg: 24.478852626037668
    flip_phase_deg: -21.959716464345135
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.28497687848794495, 0.19286420205570343]
    - [0.28497687848794495, -0.19286420205570343]
    - [-5.4773357544559666e-05, 0.00010706318474438743]
    - [-5.4773357544559666e-05, -0.00010706318474438743]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.396176162488999e-05}
  stable: true
  collocation_multipliers:
  - [0.28497687848794495, 0.19286420205570343]
  - [0.28497687848794495, -0.19286420205570343]
  - [-5.4773357544559666e-05, 0.00010706318474438743]
  - [-5.4773357544559666e-05, -0.00010706318474438743]
  arclength: 10.648099920629566
  newton_iterations: 3
- parameter: 12.146262751580661
  frequency_hz: 12.1462627516
  initial_state: [-0.6952467025718317, -0.9277027347020904, 55.30556298762282, -234.33574538464092]
  metrics:
    stroke_amplitude_deg: 55.9023726860726
    mean_lift_N: 0.03221606702819626
    mean_lift_gf: 3.285124586703539
    mean_drag_N: 0.020869087832127747
    lift_to_drag: 1.543721857291719
    lift_coefficient: 1.3256817132806618
    aero_power_W: 0.11928928977138162
    damping_power_W: 0.0024255505399754167
    input_power_W: 0.12171817735505037
    rotation_amplitude_deg: 68.37422080980461
    alpha_midstroke_deg: 24.560360987683648
    flip_phase_deg: -22.838510385121193
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [1.2416679949408786, 0.0]
    - [0.12132136901023932, 0.2656367624224388]
    - [0.12132136901023932, -0.2656367624224388]
    - [2.0247929805305554e-08, 0.0]
    stable: false
    periodicity_residual: 0.0021010994206046296
  verification: {status: verified, energy_balance_error: 2.7416149057227688e-05}
  stable: false
  collocation_multipliers:
  - [1.190104181086821, 0.0]
  - [0.12016904345358627, 0.26514469867113266]
  - [0.12016904345358627, -0.26514469867113266]
  - [1.4198188634295135e-08, 0.0]
  arclength: 10.762550612673829
  newton_iterations: 9
- parameter: 12.137138275258975
  frequency_hz: 12.1371382753
  initial_state: [-0.6984215333248798, -0.8762057333661669, 55.73687833200636, -239.95525493924578]
  metrics:
    stroke_amplitude_deg: 56.090486313999044
    mean_lift_N: 0.03206250660339048
    mean_lift_gf: 3.2694657812189156
    mean_drag_N: 0.020657446958165637
    lift_to_drag: 1.5521040266167336
    lift_coefficient: 1.3124991555158372
    aero_power_W: 0.11969794108569498
    damping_power_W: 0.0024633692842809555
    input_power_W: 0.12216592034938249
    rotation_amplitude_deg: 68.41458410938253
    alpha_midstroke_deg: 24.5986754017518
    flip_phase_deg: -23.85316101040761
    flip_duration: 0.16625
    floquet_multipliers:
    - [2.962091499768899, 0.0]
    - [0.20477618940541625, 0.26400221735575974]
    - [0.20477618940541625, -0.26400221735575974]
    - [3.225683217927957e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7735396200280785e-05}
  stable: false
  collocation_multipliers:
  - [2.962091499768899, 0.0]
  - [0.20477618940541625, 0.26400221735575974]
  - [0.20477618940541625, -0.26400221735575974]
  - [3.225683217927957e-09, 0.0]
  arclength: 10.796885820287109
  newton_iterations: 6
- parameter: 12.136308223732922
  frequency_hz: 12.1363082237
  initial_state: [-0.6986969431095456, -0.8701045031318355, 55.786960069772896, -240.55268391981414]
  metrics:
    stroke_amplitude_deg: 56.10795021719961
    mean_lift_N: 0.032044248029993075
    mean_lift_gf: 3.2676039248869975
    mean_drag_N: 0.02063327471572148
    lift_to_drag: 1.5530374345075253
    lift_coefficient: 1.3111146031491845
    aero_power_W: 0.11974823056584351
    damping_power_W: 0.00246697473159423
    input_power_W: 0.12221996672761368
    rotation_amplitude_deg: 68.41965310754289
    alpha_midstroke_deg: 24.583250108015935
    flip_phase_deg: -23.973484937739126
    flip_duration: 0.16575
    floquet_multipliers:
    - [1.325589612606495, 0.0]
    - [0.22529689961280872, 0.22587541687071033]
    - [0.22529689961280872, -0.22587541687071033]
    - [1.1538023165441423e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.895787491540201e-05}
  stable: false
  collocation_multipliers:
  - [1.325589612606495, 0.0]
  - [0.22529689961280872, 0.22587541687071033]
  - [0.22529689961280872, -0.22587541687071033]
  - [1.1538023165441423e-08, 0.0]
  arclength: 10.80117772123877
  newton_iterations: 3
- parameter: 12.136592474011708
  frequency_hz: 12.136592474
  initial_state: [-0.6987850070666679, -0.8651797121711694, 55.79592110457444, -240.92740027132723]
  metrics:
    stroke_amplitude_deg: 56.10035768500405
    mean_lift_N: 0.032018436491220575
    mean_lift_gf: 3.264971880430175
    mean_drag_N: 0.02061205589892686
    lift_to_drag: 1.5533839345393767
    lift_coefficient: 1.3103517494963135
    aero_power_W: 0.1197171250025021
    damping_power_W: 0.0024686392413995075
    input_power_W: 0.12219064878771684
    rotation_amplitude_deg: 68.42165287356646
    alpha_midstroke_deg: 24.569032329767136
    flip_phase_deg: -24.05433360227225
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.36403959741659137, 0.3206374244401706]
    - [0.36403959741659137, -0.3206374244401706]
    - [0.10848623930948244, 0.0]
    - [9.493239338344369e-08, 0.0]
    stable: true
    periodicity_residual: 0.0008439437252722971
  verification: {status: verified, energy_balance_error: 3.997477600524324e-05}
  stable: true
  collocation_multipliers:
  - [0.38560445937057575, 0.2937989327267549]
  - [0.38560445937057575, -0.2937989327267549]
  - [0.1416662597047667, 0.0]
  - [5.867982185693856e-08, 0.0]
  arclength: 10.803967456857348
  newton_iterations: 3
- parameter: 12.139003412807693
  frequency_hz: 12.1390034128
  initial_state: [-0.6985946022761521, -0.8595745765594337, 55.735145807110385, -241.13857499378733]
  metrics:
    stroke_amplitude_deg: 56.04330632351091
    mean_lift_N: 0.03196373054103668
    mean_lift_gf: 3.2593934259952873
    mean_drag_N: 0.020583565080827423
    lift_to_drag: 1.5528763076523282
    lift_coefficient: 1.3102569350775255
    aero_power_W: 0.11951887712629228
    damping_power_W: 0.00246791617796659
    input_power_W: 0.12199181962346727
    rotation_amplitude_deg: 68.42115107190568
    alpha_midstroke_deg: 24.50011673526659
    flip_phase_deg: -24.110278759515065
    flip_duration: 0.16575
    floquet_multipliers:
    - [0.27982395253537534, 0.3518794099775058]
    - [0.27982395253537534, -0.3518794099775058]
    - [0.004232051001247827, 0.0]
    - [2.6002279954508173e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1202100467978015e-05}
  stable: true
  collocation_multipliers:
  - [0.27982395253537534, 0.3518794099775058]
  - [0.27982395253537534, -0.3518794099775058]
  - [0.004232051001247827, 0.0]
  - [2.6002279954508173e-06, 0.0]
  arclength: 10.807594113161501
  newton_iterations: 3
- parameter: 12.142305553281929
  frequency_hz: 12.1423055533
  initial_state: [-0.6982454137629495, -0.8559238129547867, 55.63698244026071, -241.09544220869003]
  metrics:
    stroke_amplitude_deg: 55.96693715863663
    mean_lift_N: 0.031907493689016256
    mean_lift_gf: 3.2536588630180803
    mean_drag_N: 0.02056165348249187
    lift_to_drag: 1.5517961002594127
    lift_coefficient: 1.310810367148443
    aero_power_W: 0.11925577093937643
    damping_power_W: 0.002465330694999591
    input_power_W: 0.12172622165794326
    rotation_amplitude_deg: 68.4176441755192
    alpha_midstroke_deg: 24.531250707628743
    flip_phase_deg: -24.116123593065335
    flip_duration: 0.166375
    floquet_multipliers:
    - [0.2608353483307049, 0.347052438195556]
    - [0.2608353483307049, -0.347052438195556]
    - [0.0031191616365636794, 0.0]
    - [4.123213653070998e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.206179652586916e-05}
  stable: true
  collocation_multipliers:
  - [0.2608353483307049, 0.347052438195556]
  - [0.2608353483307049, -0.347052438195556]
  - [0.0031191616365636794, 0.0]
  - [4.123213653070998e-06, 0.0]
  arclength: 10.8123087663569
  newton_iterations: 2
- parameter: 12.146607988501634
  frequency_hz: 12.1466079885
  initial_state: [-0.6977579438932583, -0.8525611415411022, 55.50376855246398, -240.92715297198757]
  metrics:
    stroke_amplitude_deg: 55.86790613663255
    mean_lift_N: 0.031840421256512465
    mean_lift_gf: 3.2468193783312818
    mean_drag_N: 0.020538800671362052
    lift_to_drag: 1.5502570849187238
    lift_coefficient: 1.3117665592513124
    aero_power_W: 0.11891524533245913
    damping_power_W: 0.0024614416956897514
    input_power_W: 0.12138189433477313
    rotation_amplitude_deg: 68.41168383399408
    alpha_midstroke_deg: 24.58035856024112
    flip_phase_deg: -24.099266295856115
    flip_duration: 0.16725
    floquet_multipliers:
    - [0.2535129707640913, 0.34336768915046745]
    - [0.2535129707640913, -0.34336768915046745]
    - [0.01624145234452603, 0.0]
    - [8.687602413624143e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.290019242807544e-05}
  stable: true
  collocation_multipliers:
  - [0.2535129707640913, 0.34336768915046745]
  - [0.2535129707640913, -0.34336768915046745]
  - [0.01624145234452603, 0.0]
  - [8.687602413624143e-07, 0.0]
  arclength: 10.818437815510917
  newton_iterations: 2
- parameter: 12.152187935151753
  frequency_hz: 12.1521879352
  initial_state: [-0.6971111469796002, -0.8490455030798151, 55.32802168571639, -240.6423250322647]
  metrics:
    stroke_amplitude_deg: 55.7402865594133
    mean_lift_N: 0.031757273652488094
    mean_lift_gf: 3.2383406823418897
    mean_drag_N: 0.02051256767339369
    lift_to_drag: 1.5481861733808984
    lift_coefficient: 1.3131321476560829
    aero_power_W: 0.11847602075994089
    damping_power_W: 0.0024561259990033978
    input_power_W: 0.12093744620819712
    rotation_amplitude_deg: 68.404735315057
    alpha_midstroke_deg: 24.542641547531787
    flip_phase_deg: -24.062446094955863
    flip_duration: 0.168
    floquet_multipliers:
    - [0.2495531588513809, 0.34068378625801005]
    - [0.2495531588513809, -0.34068378625801005]
    - [0.02944228853567566, 0.0]
    - [5.133711930633675e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.381975491450413e-05}
  stable: true
  collocation_multipliers:
  - [0.2495531588513809, 0.34068378625801005]
  - [0.2495531588513809, -0.34068378625801005]
  - [0.02944228853567566, 0.0]
  - [5.133711930633675e-07, 0.0]
  arclength: 10.82640557941114
  newton_iterations: 2
- parameter: 12.159415492571602
  frequency_hz: 12.1594154926
  initial_state: [-0.6962650621008574, -0.8451069047473452, 55.09857061255885, -240.22623134873518]
  metrics:
    stroke_amplitude_deg: 55.57590087055513
    mean_lift_N: 0.03165227452552769
    mean_lift_gf: 3.227633751130885
    mean_drag_N: 0.020480875847996318
    lift_to_drag: 1.5454551241090744
    lift_coefficient: 1.3149797803393533
    aero_power_W: 0.11790958370026831
    damping_power_W: 0.002449095860283435
    input_power_W: 0.12036408305353787
    rotation_amplitude_deg: 68.39588723885711
    alpha_midstroke_deg: 24.552848735061556
    flip_phase_deg: -24.00389477050741
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.2468806811001562, 0.3386098251548491]
    - [0.2468806811001562, -0.3386098251548491]
    - [0.04037515356725379, 0.0]
    - [3.980259371393163e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.489290201058606e-05}
  stable: true
  collocation_multipliers:
  - [0.2468806811001562, 0.3386098251548491]
  - [0.2468806811001562, -0.3386098251548491]
  - [0.04037515356725379, 0.0]
  - [3.980259371393163e-07, 0.0]
  arclength: 10.836763672481432
  newton_iterations: 2
- parameter: 12.168778625806796
  frequency_hz: 12.1687786258
  initial_state: [-0.6951674970427423, -0.8404784925103238, 54.800415824777645, -239.652854673011]
  metrics:
    stroke_amplitude_deg: 55.3642992465571
    mean_lift_N: 0.03151824001489222
    mean_lift_gf: 3.2139660347715298
    mean_drag_N: 0.020441315882873023
    lift_to_drag: 1.5418889955758728
    lift_coefficient: 1.3174099336950127
    aero_power_W: 0.11717896694415945
    damping_power_W: 0.00243996267811589
    input_power_W: 0.11962445613067203
    rotation_amplitude_deg: 68.38506094374877
    alpha_midstroke_deg: 24.627890786221908
    flip_phase_deg: -23.919473028118688
    flip_duration: 0.171
    floquet_multipliers:
    - [0.24369143281852731, 0.33791979633433455]
    - [0.24369143281852731, -0.33791979633433455]
    - [0.04893756631895025, 0.0]
    - [3.326646874798371e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.619881732754706e-05}
  stable: true
  collocation_multipliers:
  - [0.24369143281852731, 0.33791979633433455]
  - [0.24369143281852731, -0.33791979633433455]
  - [0.04893756631895025, 0.0]
  - [3.326646874798371e-07, 0.0]
  arclength: 10.85022919347281
  newton_iterations: 2
- parameter: 12.180891766207305
  frequency_hz: 12.1808917662
  initial_state: [-0.6937437803773697, -0.8348910202743423, 54.41429023091058, -238.8863434959431]
  metrics:
    stroke_amplitude_deg: 55.09210589062266
    mean_lift_N: 0.031346107464571844
    mean_lift_gf: 3.196413399537237
    mean_drag_N: 0.0203908092658022
    lift_to_drag: 1.5372664741238582
    lift_coefficient: 1.320563452377443
    aero_power_W: 0.1162373042171796
    damping_power_W: 0.0024282501624572853
    input_power_W: 0.11867123022325853
    rotation_amplitude_deg: 68.37072546569856
    alpha_midstroke_deg: 24.550672379607125
    flip_phase_deg: -23.80288514336572
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.23720731243349535, 0.3406191470684402]
    - [0.23720731243349535, -0.3406191470684402]
    - [0.057066926824219176, 0.0]
    - [2.7494153148951267e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7828303548960826e-05}
  stable: true
  collocation_multipliers:
  - [0.23720731243349535, 0.3406191470684402]
  - [0.23720731243349535, -0.3406191470684402]
  - [0.057066926824219176, 0.0]
  - [2.7494153148951267e-07, 0.0]
  arclength: 10.8677343707616
  newton_iterations: 2
- parameter: 12.196587887652456
  frequency_hz: 12.1965878877
  initial_state: [-0.6919257567086301, -0.8279004954652471, 53.91610997762929, -237.87867205110675]
  metrics:
    stroke_amplitude_deg: 54.743368751532934
    mean_lift_N: 0.031124159868886104
    mean_lift_gf: 3.173781043362015
    mean_drag_N: 0.02032525448572996
    lift_to_drag: 1.531304805592367
    lift_coefficient: 1.324556447580404
    aero_power_W: 0.11502559145277039
    damping_power_W: 0.0024134419302888946
    input_power_W: 0.11744489666880209
    rotation_amplitude_deg: 68.3512921467264
    alpha_midstroke_deg: 24.5880417318438
    flip_phase_deg: -23.64682857076908
    flip_duration: 0.17687500000000003
    floquet_multipliers:
    - [0.23796014012768826, 0.33342674777329906]
    - [0.23796014012768826, -0.33342674777329906]
    - [0.06017258135905726, 0.0]
    - [2.3590237042085466e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9923716645968876e-05}
  stable: true
  collocation_multipliers:
  - [0.23796014012768826, 0.33342674777329906]
  - [0.23796014012768826, -0.33342674777329906]
  - [0.06017258135905726, 0.0]
  - [2.3590237042085466e-07, 0.0]
  arclength: 10.890491101237027
  newton_iterations: 2
- parameter: 12.216864508296464
  frequency_hz: 12.2168645083
  initial_state: [-0.6895989978141752, -0.8190234111123224, 53.27537210950114, -236.57563018366145]
  metrics:
    stroke_amplitude_deg: 54.29772845795256
    mean_lift_N: 0.030837337832626294
    mean_lift_gf: 3.1445333353006677
    mean_drag_N: 0.02023885525251281
    lift_to_drag: 1.5236700617638739
    lift_coefficient: 1.3295559335596903
    aero_power_W: 0.11347012973073342
    damping_power_W: 0.002395021111944839
    input_power_W: 0.11587125301647733
    rotation_amplitude_deg: 68.32431159074231
    alpha_midstroke_deg: 24.54205449198039
    flip_phase_deg: -23.44181148533435
    flip_duration: 0.18137500000000004
    floquet_multipliers:
    - [0.23875639469894144, 0.33106927160698396]
    - [0.23875639469894144, -0.33106927160698396]
    - [0.06157935260275755, 0.0]
    - [3.579785964394578e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.26633970049412e-05}
  stable: true
  collocation_multipliers:
  - [0.23875639469894144, 0.33106927160698396]
  - [0.23875639469894144, -0.33106927160698396]
  - [0.06157935260275755, 0.0]
  - [3.579785964394578e-07, 0.0]
  arclength: 10.920074850855082
  newton_iterations: 2
- parameter: 12.242967251044039
  frequency_hz: 12.242967251
  initial_state: [-0.6866488794958163, -0.8074506861683637, 52.45610452536019, -234.92743516854472]
  metrics:
    stroke_amplitude_deg: 53.73148801226799
    mean_lift_N: 0.030466054109548706
    mean_lift_gf: 3.1066729320969655
    mean_drag_N: 0.02012315000933209
    lift_to_drag: 1.5139803706387969
    lift_coefficient: 1.3356653787171404
    aero_power_W: 0.11148081344423343
    damping_power_W: 0.002372682909683418
    input_power_W: 0.11385991026089008
    rotation_amplitude_deg: 68.29438535659402
    alpha_midstroke_deg: 24.58044449911667
    flip_phase_deg: -23.17882512517225
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [0.23719989341557118, 0.3274079241481945]
    - [0.23719989341557118, -0.3274079241481945]
    - [0.060657344574958874, 0.0]
    - [4.034152692915691e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.633156532919917e-05}
  stable: true
  collocation_multipliers:
  - [0.23719989341557118, 0.3274079241481945]
  - [0.23719989341557118, -0.3274079241481945]
  - [0.060657344574958874, 0.0]
  - [4.034152692915691e-07, 0.0]
  arclength: 10.958533725358555
  newton_iterations: 2
- parameter: 12.276368338662135
  frequency_hz: 12.2763683387
  initial_state: [-0.6829749163791469, -0.7917616523863048, 51.418068264117636, -232.91014748275816]
  metrics:
    stroke_amplitude_deg: 53.018712557533554
    mean_lift_N: 0.02998502903541806
    mean_lift_gf: 3.0576220254029725
    mean_drag_N: 0.01996542882143414
    lift_to_drag: 1.5018474836476967
    lift_coefficient: 1.342823301040661
    aero_power_W: 0.10895176689014913
    damping_power_W: 0.002346740201966958
    input_power_W: 0.11130534215931212
    rotation_amplitude_deg: 68.25594632541439
    alpha_midstroke_deg: 24.65750438765082
    flip_phase_deg: -22.854914992327203
    flip_duration: 0.194375
    floquet_multipliers:
    - [0.2361759961751489, 0.32229404714473275]
    - [0.2361759961751489, -0.32229404714473275]
    - [0.05458911819871756, 0.0]
    - [5.310686499453882e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.14082582510115e-05}
  stable: true
  collocation_multipliers:
  - [0.2361759961751489, 0.32229404714473275]
  - [0.2361759961751489, -0.32229404714473275]
  - [0.05458911819871756, 0.0]
  - [5.310686499453882e-07, 0.0]
  arclength: 11.00853026221307
  newton_iterations: 2
- parameter: 12.31853655290465
  frequency_hz: 12.3185365529
  initial_state: [-0.6785609240980242, -0.7691139026780178, 50.123819094960936, -230.5949330727495]
  metrics:
    stroke_amplitude_deg: 52.136904744686404
    mean_lift_N: 0.029361817996659365
    mean_lift_gf: 2.9940721853700665
    mean_drag_N: 0.01974535539440185
    lift_to_drag: 1.4870240322432458
    lift_coefficient: 1.3504757541094103
    aero_power_W: 0.10577045572066678
    damping_power_W: 0.002319157938678239
    input_power_W: 0.1080970505973053
    rotation_amplitude_deg: 68.20891487993616
    alpha_midstroke_deg: 24.65169139576305
    flip_phase_deg: -22.490311633614006
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [0.23635712537590642, 0.31364750044296813]
    - [0.23635712537590642, -0.31364750044296813]
    - [0.03936313308183691, 0.0]
    - [8.397131644153737e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.879871300090196e-05}
  stable: true
  collocation_multipliers:
  - [0.23635712537590642, 0.31364750044296813]
  - [0.23635712537590642, -0.31364750044296813]
  - [0.03936313308183691, 0.0]
  - [8.397131644153737e-07, 0.0]
  arclength: 11.073525760123939
  newton_iterations: 2
- parameter: 12.369470435264855
  frequency_hz: 12.3694704353
  initial_state: [-0.6736706998775523, -0.7330909271961357, 48.57384772184477, -228.34292164005683]
  metrics:
    stroke_amplitude_deg: 51.08787389295364
    mean_lift_N: 0.028557983624042254
    mean_lift_gf: 2.912103891139406
    mean_drag_N: 0.01942698415667734
    lift_to_drag: 1.4700163130686683
    lift_coefficient: 1.3567575257351228
    aero_power_W: 0.10187170471310192
    damping_power_W: 0.002296628073569651
    input_power_W: 0.10417670730069221
    rotation_amplitude_deg: 68.15973092803932
    alpha_midstroke_deg: 24.609827909847535
    flip_phase_deg: -22.187662348428237
    flip_duration: 0.20075
    floquet_multipliers:
    - [0.24191153086598696, 0.29601958296132064]
    - [0.24191153086598696, -0.29601958296132064]
    - [0.011255970009072792, 0.0]
    - [3.904071197047744e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.038758603181195e-05}
  stable: true
  collocation_multipliers:
  - [0.24191153086598696, 0.29601958296132064]
  - [0.24191153086598696, -0.29601958296132064]
  - [0.011255970009072792, 0.0]
  - [3.904071197047744e-06, 0.0]
  arclength: 11.158019907408068
  newton_iterations: 3
- parameter: 12.4206577774588
  frequency_hz: 12.4206577775
  initial_state: [-0.6704384822760097, -0.6612360120283592, 47.01345811001745, -227.7356542237854]
  metrics:
    stroke_amplitude_deg: 50.0316892428984
    mean_lift_N: 0.027552281259202113
    mean_lift_gf: 2.809550790453632
    mean_drag_N: 0.018935161215853997
    lift_to_drag: 1.4550856443795783
    lift_coefficient: 1.353600822395218
    aero_power_W: 0.09760538298570164
    damping_power_W: 0.002303167952378151
    input_power_W: 0.09991203756461714
    rotation_amplitude_deg: 68.128345912283
    alpha_midstroke_deg: 24.648792757798322
    flip_phase_deg: -22.45185578921702
    flip_duration: 0.192
    floquet_multipliers:
    - [0.3156530206272725, 0.0]
    - [0.1393395950626864, 0.09376670955034659]
    - [0.1393395950626864, -0.09376670955034659]
    - [1.1072504375408994e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.489696159082267e-05}
  stable: true
  collocation_multipliers:
  - [0.3156530206272725, 0.0]
  - [0.1393395950626864, 0.09376670955034659]
  - [0.1393395950626864, -0.09376670955034659]
  - [1.1072504375408994e-06, 0.0]
  arclength: 11.267862298877438
  newton_iterations: 6
- parameter: 12.42917481125398
  frequency_hz: 12.4291748113
  initial_state: [-0.6721068055937817, -0.6033590226723516, 46.74336651416891, -229.27759534327035]
  metrics:
    stroke_amplitude_deg: 49.83838244347565
    mean_lift_N: 0.02714824096134506
    mean_lift_gf: 2.7683501462115054
    mean_drag_N: 0.01865216890242636
    lift_to_drag: 1.455500489158314
    lift_coefficient: 1.342275913700078
    aero_power_W: 0.09646155230437026
    damping_power_W: 0.0023323801315418852
    input_power_W: 0.0987979869097964
    rotation_amplitude_deg: 68.14503769374615
    alpha_midstroke_deg: 24.74979589456924
    flip_phase_deg: -23.216259155209514
    flip_duration: 0.1845
    floquet_multipliers:
    - [1.0968249742313525, 0.0]
    - [0.06743982582706859, 0.2882756478116397]
    - [0.06743982582706859, -0.2882756478116397]
    - [1.0936217802146423e-07, 0.0]
    stable: false
    periodicity_residual: 0.00019967644467741127
  verification: {status: verified, energy_balance_error: 4.103802122966999e-05}
  stable: false
  collocation_multipliers:
  - [1.101345691240612, 0.0]
  - [0.06708035578053201, 0.2871684897763971]
  - [0.06708035578053201, -0.2871684897763971]
  - [1.0802074622475697e-07, 0.0]
  arclength: 11.322783494612121
  newton_iterations: 3
- parameter: 12.423594318015136
  frequency_hz: 12.423594318
  initial_state: [-0.67503186712539, -0.5571628865227134, 46.91328052211761, -231.0138979187928]
  metrics:
    stroke_amplitude_deg: 49.93328380392082
    mean_lift_N: 0.026986288045536853
    mean_lift_gf: 2.7518355448126375
    mean_drag_N: 0.018474073030919604
    lift_to_drag: 1.460765473881724
    lift_coefficient: 1.3303960420542622
    aero_power_W: 0.09646542277007719
    damping_power_W: 0.0023618403171640693
    input_power_W: 0.09883131314614575
    rotation_amplitude_deg: 68.17225469936156
    alpha_midstroke_deg: 24.7803876381046
    flip_phase_deg: -24.033451107639323
    flip_duration: 0.179
    floquet_multipliers:
    - [3.1911819773488133, 0.0]
    - [0.1215600543360201, 0.342920954024801]
    - [0.1215600543360201, -0.342920954024801]
    - [1.950862331347969e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.097951120514149e-05}
  stable: false
  collocation_multipliers:
  - [3.1911819773488133, 0.0]
  - [0.1215600543360201, 0.342920954024801]
  - [0.1215600543360201, -0.342920954024801]
  - [1.950862331347969e-08, 0.0]
  arclength: 11.358482271839666
  newton_iterations: 6
- parameter: 12.417793042520428
  frequency_hz: 12.4177930425
  initial_state: [-0.6768977127618553, -0.5334653502753518, 47.09910584236969, -231.96777165601253]
  metrics:
    stroke_amplitude_deg: 50.043936898851015
    mean_lift_N: 0.026944968362564853
    mean_lift_gf: 2.747622109748472
    mean_drag_N: 0.018394747939117002
    lift_to_drag: 1.4648185695040452
    lift_coefficient: 1.3237271562046877
    aero_power_W: 0.09670954386624628
    damping_power_W: 0.002377875323822091
    input_power_W: 0.09909163382629099
    rotation_amplitude_deg: 68.19153079600325
    alpha_midstroke_deg: 24.77175044729472
    flip_phase_deg: -24.503134341184516
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [5.521916593256325, 0.0]
    - [0.1492139878405547, 0.3427662543232028]
    - [0.1492139878405547, -0.3427662543232028]
    - [8.652436195039782e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.253271502225633e-05}
  stable: false
  collocation_multipliers:
  - [5.521916593256325, 0.0]
  - [0.1492139878405547, 0.3427662543232028]
  - [0.1492139878405547, -0.3427662543232028]
  - [8.652436195039782e-09, 0.0]
  arclength: 11.376331660453438
  newton_iterations: 5
- parameter: 12.413816302565923
  frequency_hz: 12.4138163026
  initial_state: [-0.6780953486762984, -0.5179981379725875, 47.232833890076506, -232.54373532437822]
  metrics:
    stroke_amplitude_deg: 50.12151036984958
    mean_lift_N: 0.026923872580038182
    mean_lift_gf: 2.745470938601682
    mean_drag_N: 0.01834518907367563
    lift_to_drag: 1.4676257885328916
    lift_coefficient: 1.3194446286601758
    aero_power_W: 0.09690641803234303
    damping_power_W: 0.002387846409892304
    input_power_W: 0.09929858699893743
    rotation_amplitude_deg: 68.20228376865767
    alpha_midstroke_deg: 24.751206588077636
    flip_phase_deg: -24.816905778520013
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [3.9162420739844097, 0.0]
    - [0.1706374447046092, 0.32573850940542876]
    - [0.1706374447046092, -0.32573850940542876]
    - [1.6149055612452177e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.353089840184785e-05}
  stable: false
  collocation_multipliers:
  - [3.9162420739844097, 0.0]
  - [0.1706374447046092, 0.32573850940542876]
  - [0.1706374447046092, -0.32573850940542876]
  - [1.6149055612452177e-08, 0.0]
  arclength: 11.38793376305239
  newton_iterations: 4
- parameter: 12.413099547425585
  frequency_hz: 12.4130995474
  initial_state: [-0.6785838569343918, -0.5051864947432444, 47.28195943215205, -232.78821164435817]
  metrics:
    stroke_amplitude_deg: 50.13602172403588
    mean_lift_N: 0.026882287950003424
    mean_lift_gf: 2.7412304864559687
    mean_drag_N: 0.018299371429231815
    lift_to_drag: 1.4690279419686008
    lift_coefficient: 1.3167962578063057
    aero_power_W: 0.09694183537787472
    damping_power_W: 0.002393176957589719
    input_power_W: 0.09933942643342468
    rotation_amplitude_deg: 68.21011365698092
    alpha_midstroke_deg: 24.757209243729424
    flip_phase_deg: -25.0535562867805
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.30462985798632786, 0.44743636260450587]
    - [0.30462985798632786, -0.44743636260450587]
    - [0.0861320283899196, 0.0]
    - [4.965589226629437e-07, 0.0]
    stable: true
    periodicity_residual: 0.000672681672490486
  verification: {status: verified, energy_balance_error: 4.443450217822073e-05}
  stable: true
  collocation_multipliers:
  - [0.32565583623693317, 0.4345187678738573]
  - [0.32565583623693317, -0.4345187678738573]
  - [0.11649638781485488, 0.0]
  - [3.309546983927144e-07, 0.0]
  arclength: 11.395475129741708
  newton_iterations: 5
- parameter: 12.422952855391644
  frequency_hz: 12.4229528554
  initial_state: [-0.6770081644572288, -0.49637534545291495, 47.05256954080932, -232.15611067868664]
  metrics:
    stroke_amplitude_deg: 49.94354656632538
    mean_lift_N: 0.026750214514840512
    mean_lift_gf: 2.7277627441420376
    mean_drag_N: 0.018246164145120203
    lift_to_drag: 1.4660733238002055
    lift_coefficient: 1.3183520777852409
    aero_power_W: 0.09640088718979854
    damping_power_W: 0.0023864325694904084
    input_power_W: 0.09879180439596
    rotation_amplitude_deg: 68.20142630035271
    alpha_midstroke_deg: 24.729024327607753
    flip_phase_deg: -25.10872042374921
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [0.1991287759951441, 0.44096887796807094]
    - [0.1991287759951441, -0.44096887796807094]
    - [0.00647893400804568, 0.0]
    - [8.60628755105194e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5394824990466044e-05}
  stable: true
  collocation_multipliers:
  - [0.1991287759951441, 0.44096887796807094]
  - [0.1991287759951441, -0.44096887796807094]
  - [0.00647893400804568, 0.0]
  - [8.60628755105194e-06, 0.0]
  arclength: 11.405278906437823
  newton_iterations: 3
- parameter: 12.432704841797513
  frequency_hz: 12.4327048418
  initial_state: [-0.6753121520229179, -0.49341684346511977, 46.81189361895245, -231.4606733676119]
  metrics:
    stroke_amplitude_deg: 49.754050072961775
    mean_lift_N: 0.02664100398738841
    mean_lift_gf: 2.7166263695949597
    mean_drag_N: 0.018214234435485924
    lift_to_drag: 1.4626474739715116
    lift_coefficient: 1.3209154930186824
    aero_power_W: 0.09586630352597163
    damping_power_W: 0.0023779014840391932
    input_power_W: 0.0982487179144615
    rotation_amplitude_deg: 68.19112066346536
    alpha_midstroke_deg: 24.806125335892432
    flip_phase_deg: -25.059014729418426
    flip_duration: 0.17725
    floquet_multipliers:
    - [0.19153510920395178, 0.4346619706506627]
    - [0.19153510920395178, -0.4346619706506627]
    - [0.020620686977980966, 0.0]
    - [2.974651835354994e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.593346912286786e-05}
  stable: true
  collocation_multipliers:
  - [0.19153510920395178, 0.4346619706506627]
  - [0.19153510920395178, -0.4346619706506627]
  - [0.020620686977980966, 0.0]
  - [2.974651835354994e-06, 0.0]
  arclength: 11.418023816142773
  newton_iterations: 2
- parameter: 12.445358643336654
  frequency_hz: 12.4453586433
  initial_state: [-0.673110547999163, -0.4908143495679083, 46.498204451976676, -230.5522276555741]
  metrics:
    stroke_amplitude_deg: 49.51042338325094
    mean_lift_N: 0.026504021162480865
    mean_lift_gf: 2.7026580088491854
    mean_drag_N: 0.018176849603724198
    lift_to_drag: 1.4581196269044632
    lift_coefficient: 1.3243910210235887
    aero_power_W: 0.0951758654366273
    damping_power_W: 0.002366612796535583
    input_power_W: 0.09754701869848668
    rotation_amplitude_deg: 68.17899010636388
    alpha_midstroke_deg: 24.73442401932168
    flip_phase_deg: -24.971237637526468
    flip_duration: 0.17975000000000002
    floquet_multipliers:
    - [0.1866559441950657, 0.4307315499062307]
    - [0.1866559441950657, -0.4307315499062307]
    - [0.03103160169172096, 0.0]
    - [2.074603937359841e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.654642842375072e-05}
  stable: true
  collocation_multipliers:
  - [0.1866559441950657, 0.4307315499062307]
  - [0.1866559441950657, -0.4307315499062307]
  - [0.03103160169172096, 0.0]
  - [2.074603937359841e-06, 0.0]
  arclength: 11.434592198759207
  newton_iterations: 2
- parameter: 12.461777883693578
  frequency_hz: 12.4617778837
  initial_state: [-0.670257686032248, -0.48824033294047037, 46.09138125821687, -229.37414656977117]
  metrics:
    stroke_amplitude_deg: 49.197008928179514
    mean_lift_N: 0.026329042309892137
    mean_lift_gf: 2.6848151315578854
    mean_drag_N: 0.018130165600360244
    lift_to_drag: 1.452222935535072
    lift_coefficient: 1.3289548374492068
    aero_power_W: 0.09428473438005115
    damping_power_W: 0.0023520163773307788
    input_power_W: 0.09664132133045175
    rotation_amplitude_deg: 68.16065753763972
    alpha_midstroke_deg: 24.753318504509586
    flip_phase_deg: -24.84185594617367
    flip_duration: 0.183
    floquet_multipliers:
    - [0.18301506946496038, 0.42728967088186165]
    - [0.18301506946496038, -0.42728967088186165]
    - [0.038834724034127056, 0.0]
    - [1.7950533979190462e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.729419058946911e-05}
  stable: true
  collocation_multipliers:
  - [0.18301506946496038, 0.42728967088186165]
  - [0.18301506946496038, -0.42728967088186165]
  - [0.038834724034127056, 0.0]
  - [1.7950533979190462e-06, 0.0]
  arclength: 11.45613109616057
  newton_iterations: 2
- parameter: 12.483106497028018
  frequency_hz: 12.483106497
  initial_state: [-0.6665970372022232, -0.4854397981649333, 45.56600543927255, -227.85810356323756]
  metrics:
    stroke_amplitude_deg: 48.79507246787572
    mean_lift_N: 0.02610375814096412
    mean_lift_gf: 2.6618425395995695
    mean_drag_N: 0.01806990424210033
    lift_to_drag: 1.444598587309945
    lift_coefficient: 1.3348065287493829
    aero_power_W: 0.09313610313526659
    damping_power_W: 0.002333430875847673
    input_power_W: 0.09547413960765878
    rotation_amplitude_deg: 68.13848250780418
    alpha_midstroke_deg: 24.793218155225407
    flip_phase_deg: -24.66194567043949
    flip_duration: 0.1875
    floquet_multipliers:
    - [0.18068260343052805, 0.42388479379816674]
    - [0.18068260343052805, -0.42388479379816674]
    - [0.045035247333362824, 0.0]
    - [1.7958775933073412e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.823920449505611e-05}
  stable: true
  collocation_multipliers:
  - [0.18068260343052805, 0.42388479379816674]
  - [0.18068260343052805, -0.42388479379816674]
  - [0.045035247333362824, 0.0]
  - [1.7958775933073412e-06, 0.0]
  arclength: 11.484131662782342
  newton_iterations: 2
- parameter: 12.510812379084141
  frequency_hz: 12.5108123791
  initial_state: [-0.6619204903130055, -0.4821760612002682, 44.88970944218939, -225.91895619741487]
  metrics:
    stroke_amplitude_deg: 48.2812426649649
    mean_lift_N: 0.025812626768035325
    mean_lift_gf: 2.632155401491368
    mean_drag_N: 0.017990365265161738
    lift_to_drag: 1.4348028173736618
    lift_coefficient: 1.3421988790819446
    aero_power_W: 0.0916585840093964
    damping_power_W: 0.0023101173198388815
    input_power_W: 0.09397334950008793
    rotation_amplitude_deg: 68.10823487616794
    alpha_midstroke_deg: 24.79049225694154
    flip_phase_deg: -24.418298548255233
    flip_duration: 0.194375
    floquet_multipliers:
    - [0.17687658292130484, 0.4202127698389432]
    - [0.17687658292130484, -0.4202127698389432]
    - [0.0503065656588697, 0.0]
    - [1.7784586653221028e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.946264954235393e-05}
  stable: true
  collocation_multipliers:
  - [0.17687658292130484, 0.4202127698389432]
  - [0.17687658292130484, -0.4202127698389432]
  - [0.0503065656588697, 0.0]
  - [1.7784586653221028e-06, 0.0]
  arclength: 11.520532399390646
  newton_iterations: 2
- parameter: 12.546808539849273
  frequency_hz: 12.5468085398
  initial_state: [-0.6560000119016948, -0.4779937085489853, 44.02266497072906, -223.4601757430444]
  metrics:
    stroke_amplitude_deg: 47.62790143087556
    mean_lift_N: 0.025435523156965407
    mean_lift_gf: 2.593701534873316
    mean_drag_N: 0.017883373276600396
    lift_to_drag: 1.4223000752462438
    lift_coefficient: 1.351337447205223
    aero_power_W: 0.08976331114765246
    damping_power_W: 0.0022814621116480564
    input_power_W: 0.09204947552762466
    rotation_amplitude_deg: 68.07142523546369
    alpha_midstroke_deg: 24.804275406478073
    flip_phase_deg: -24.095283496336425
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [0.1717205972224931, 0.41593169952392384]
    - [0.1717205972224931, -0.41593169952392384]
    - [0.054295888438135556, 0.0]
    - [1.9085042195223336e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.10841403189983e-05}
  stable: true
  collocation_multipliers:
  - [0.1717205972224931, 0.41593169952392384]
  - [0.1717205972224931, -0.41593169952392384]
  - [0.054295888438135556, 0.0]
  - [1.9085042195223336e-06, 0.0]
  arclength: 11.567853356981441
  newton_iterations: 2
- parameter: 12.593477694963015
  frequency_hz: 12.593477695
  initial_state: [-0.6485511930428886, -0.47210546756920196, 42.91700490585394, -220.38049568585234]
  metrics:
    stroke_amplitude_deg: 46.80154893488834
    mean_lift_N: 0.02494570091603241
    mean_lift_gf: 2.5437535668176605
    mean_drag_N: 0.01773608241075797
    lift_to_drag: 1.4064944184574484
    lift_coefficient: 1.3623744001998594
    aero_power_W: 0.0873397378301263
    damping_power_W: 0.0022473327558521308
    input_power_W: 0.089591844926092
    rotation_amplitude_deg: 68.02503679496398
    alpha_midstroke_deg: 24.81540362478671
    flip_phase_deg: -23.676996782967255
    flip_duration: 0.22362500000000002
    floquet_multipliers:
    - [0.16887113892912498, 0.4101385928162586]
    - [0.16887113892912498, -0.4101385928162586]
    - [0.054838060397588075, 0.0]
    - [2.3106611566831925e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.32898961674993e-05}
  stable: true
  collocation_multipliers:
  - [0.16887113892912498, 0.4101385928162586]
  - [0.16887113892912498, -0.4101385928162586]
  - [0.054838060397588075, 0.0]
  - [2.3106611566831925e-06, 0.0]
  arclength: 11.629370601849477
  newton_iterations: 2
- parameter: 12.65373170156859
  frequency_hz: 12.6537317016
  initial_state: [-0.6392971565904717, -0.46263777650989346, 41.51781652351528, -216.59997687741844]
  metrics:
    stroke_amplitude_deg: 45.766168049709336
    mean_lift_N: 0.02430805153247797
    mean_lift_gf: 2.478731425357076
    mean_drag_N: 0.017528356673832353
    lift_to_drag: 1.386784396552522
    lift_coefficient: 1.375106623525533
    aero_power_W: 0.08425588324067512
    damping_power_W: 0.0022089736332450926
    input_power_W: 0.08646973449734367
    rotation_amplitude_deg: 67.96667539873141
    alpha_midstroke_deg: 24.847328763073694
    flip_phase_deg: -23.16024428949383
    flip_duration: 0.238625
    floquet_multipliers:
    - [0.16546849195833496, 0.4025913320537011]
    - [0.16546849195833496, -0.4025913320537011]
    - [0.049279657487382375, 0.0]
    - [3.1636107536343887e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6408446860763534e-05}
  stable: true
  collocation_multipliers:
  - [0.16546849195833496, 0.4025913320537011]
  - [0.16546849195833496, -0.4025913320537011]
  - [0.049279657487382375, 0.0]
  - [3.1636107536343887e-06, 0.0]
  arclength: 11.709343020177922
  newton_iterations: 2
- parameter: 12.730662539305484
  frequency_hz: 12.7306625393
  initial_state: [-0.6281470334520384, -0.44439704385290996, 39.76963759555947, -212.14029135749854]
  metrics:
    stroke_amplitude_deg: 44.49118710210058
    mean_lift_N: 0.02347266743833766
    mean_lift_gf: 2.393545954871201
    mean_drag_N: 0.017223991101301375
    lift_to_drag: 1.3627891062115192
    lift_coefficient: 1.3881136258610431
    aero_power_W: 0.0803578099879481
    damping_power_W: 0.0021713571813546544
    input_power_W: 0.08253421065690379
    rotation_amplitude_deg: 67.89994977696175
    alpha_midstroke_deg: 24.9127024677991
    flip_phase_deg: -22.59877622137522
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [0.16483557297976004, 0.38932641594790196]
    - [0.16483557297976004, -0.38932641594790196]
    - [0.03126581163086851, 0.0]
    - [6.7969074007800265e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.110784317066799e-05}
  stable: true
  collocation_multipliers:
  - [0.16483557297976004, 0.38932641594790196]
  - [0.16483557297976004, -0.38932641594790196]
  - [0.03126581163086851, 0.0]
  - [6.7969074007800265e-06, 0.0]
  arclength: 11.8133071640049
  newton_iterations: 3
- parameter: 12.824395298314672
  frequency_hz: 12.8243952983
  initial_state: [-0.6159522367037046, -0.40014710842856716, 37.65407225462337, -207.40108765319818]
  metrics:
    stroke_amplitude_deg: 42.99418771753319
    mean_lift_N: 0.022360145680901312
    mean_lift_gf: 2.2801003075363466
    mean_drag_N: 0.016743051873196812
    lift_to_drag: 1.3354880490274685
    lift_coefficient: 1.3953845525382675
    aero_power_W: 0.07551700063102831
    damping_power_W: 0.00215140873843299
    input_power_W: 0.07767377107999324
    rotation_amplitude_deg: 67.83456041678019
    alpha_midstroke_deg: 24.960521054870064
    flip_phase_deg: -22.30219170467475
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [0.1777239027880882, 0.3494725542254506]
    - [0.1777239027880882, -0.3494725542254506]
    - [-0.0002468340840356774, 0.0005404064831857568]
    - [-0.0002468340840356774, -0.0005404064831857568]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.902858529182415e-05}
  stable: true
  collocation_multipliers:
  - [0.1777239027880882, 0.3494725542254506]
  - [0.1777239027880882, -0.3494725542254506]
  - [-0.0002468340840356774, 0.0005404064831857568]
  - [-0.0002468340840356774, -0.0005404064831857568]
  arclength: 11.948460550979972
  newton_iterations: 3
- parameter: 12.87244341226734
  frequency_hz: 12.8724434123
  initial_state: [-0.611254131280551, -0.3431179456730537, 36.492758707111264, -205.34087090535382]
  metrics:
    stroke_amplitude_deg: 42.23605985509809
    mean_lift_N: 0.021626128443501553
    mean_lift_gf: 2.2052513797781663
    mean_drag_N: 0.016345498657969526
    lift_to_drag: 1.3230632418153463
    lift_coefficient: 1.3880418907504135
    aero_power_W: 0.07273934064604864
    damping_power_W: 0.0021683436710722634
    input_power_W: 0.07491338300387516
    rotation_amplitude_deg: 67.81746174182652
    alpha_midstroke_deg: 25.006865761887262
    flip_phase_deg: -22.761272990977712
    flip_duration: 0.21400000000000002
    floquet_multipliers:
    - [0.14831000236328262, 0.20070426206361863]
    - [0.14831000236328262, -0.20070426206361863]
    - [0.16181937857875642, 0.0]
    - [6.862307667216107e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.60703431850257e-05}
  stable: true
  collocation_multipliers:
  - [0.14831000236328262, 0.20070426206361863]
  - [0.14831000236328262, -0.20070426206361863]
  - [0.16181937857875642, 0.0]
  - [6.862307667216107e-06, 0.0]
  arclength: 12.036310252513768
  newton_iterations: 4
- parameter: 12.886483388870115
  frequency_hz: 12.8864833889
  initial_state: [-0.6117927262099219, -0.2820017795906666, 36.016283403106335, -204.64402719827646]
  metrics:
    stroke_amplitude_deg: 42.003766136571414
    mean_lift_N: 0.02119922413207264
    mean_lift_gf: 2.161719255002742
    mean_drag_N: 0.016043536473077376
    lift_to_drag: 1.3213560593480753
    lift_coefficient: 1.3727366774723446
    aero_power_W: 0.07152757420566358
    damping_power_W: 0.002200870939707194
    input_power_W: 0.07373447445419831
    rotation_amplitude_deg: 67.83247760514996
    alpha_midstroke_deg: 25.140272572283624
    flip_phase_deg: -23.673256027716146
    flip_duration: 0.20450000000000002
    floquet_multipliers:
    - [0.8939000687136722, 0.0]
    - [-0.003511539558077128, 0.29949852934880333]
    - [-0.003511539558077128, -0.29949852934880333]
    - [1.0254605504535629e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.177055403416848e-05}
  stable: true
  collocation_multipliers:
  - [0.8939000687136722, 0.0]
  - [-0.003511539558077128, 0.29949852934880333]
  - [-0.003511539558077128, -0.29949852934880333]
  - [1.0254605504535629e-06, 0.0]
  arclength: 12.093412558510737
  newton_iterations: 3
- parameter: 12.867384307811411
  frequency_hz: 12.8673843078
  initial_state: [-0.6192920940409635, -0.17549513282088375, 36.06913439247852, -204.16797928265026]
  metrics:
    stroke_amplitude_deg: 42.2759052597529
    mean_lift_N: 0.0208853760741251
    mean_lift_gf: 2.1297156596926676
    mean_drag_N: 0.015666864455799064
    lift_to_drag: 1.3330922810399635
    lift_coefficient: 1.3390244118634822
    aero_power_W: 0.07158736479095075
    damping_power_W: 0.002266725762232896
    input_power_W: 0.07385046819712149
    rotation_amplitude_deg: 67.89306148162787
    alpha_midstroke_deg: 26.476256347358337
    flip_phase_deg: -25.74088789748061
    flip_duration: 0.1915
    floquet_multipliers:
    - [5.8908646940377105, 0.0]
    - [0.051721226124152114, 0.4133799230488]
    - [0.051721226124152114, -0.4133799230488]
    - [9.508378048370404e-08, 0.0]
    stable: false
    periodicity_residual: 0.009304598557199732
  verification: {status: verified, energy_balance_error: -4.904987267634972e-05}
  stable: false
  collocation_multipliers:
  - [6.475703281049926, 0.0]
  - [0.05501796914193924, 0.4160094739651707]
  - [0.05501796914193924, -0.4160094739651707]
  - [7.559660314289724e-08, 0.0]
  arclength: 12.167645556306795
  newton_iterations: 7
- parameter: 12.857881909516834
  frequency_hz: 12.8578819095
  initial_state: [-0.6220737069243091, -0.14583223364343037, 36.17652635833042, -203.89709687619052]
  metrics:
    stroke_amplitude_deg: 42.425951384725444
    mean_lift_N: 0.020848467229237742
    mean_lift_gf: 2.125952004939275
    mean_drag_N: 0.015578392353633081
    lift_to_drag: 1.338293885272161
    lift_coefficient: 1.329182629440524
    aero_power_W: 0.07186416259003776
    damping_power_W: 0.002284193122838525
    input_power_W: 0.07414474048216872
    rotation_amplitude_deg: 67.91162696912339
    alpha_midstroke_deg: 26.974835981585073
    flip_phase_deg: -26.36799157379958
    flip_duration: 0.1885
    floquet_multipliers:
    - [5.1907664350549165, 0.0]
    - [0.09422514512616109, 0.40652707866375853]
    - [0.09422514512616109, -0.40652707866375853]
    - [9.590893829033451e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.8759098542343466e-05}
  stable: false
  collocation_multipliers:
  - [5.1907664350549165, 0.0]
  - [0.09422514512616109, 0.40652707866375853]
  - [0.09422514512616109, -0.40652707866375853]
  - [9.590893829033451e-08, 0.0]
  arclength: 12.189915455645613
  newton_iterations: 5
- parameter: 12.86511962680195
  frequency_hz: 12.8651196268
  initial_state: [-0.6214312493824458, -0.12595901443051472, 36.046530029545366, -202.94782625553592]
  metrics:
    stroke_amplitude_deg: 42.33108829425426
    mean_lift_N: 0.020736066148741725
    mean_lift_gf: 2.1144902845254725
    mean_drag_N: 0.015499744890041533
    lift_to_drag: 1.337832738270711
    lift_coefficient: 1.3264546763307408
    aero_power_W: 0.07165886428273409
    damping_power_W: 0.0022851270268410616
    input_power_W: 0.07394485837257865
    rotation_amplitude_deg: 67.91309749951729
    alpha_midstroke_deg: 27.56132633363543
    flip_phase_deg: -26.741080943000327
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [0.09757080027319723, 0.5664409379682863]
    - [0.09757080027319723, -0.5664409379682863]
    - [-0.00042338681515000163, 0.00039157763801818814]
    - [-0.00042338681515000163, -0.00039157763801818814]
    stable: true
    periodicity_residual: 2.056719443031556e-05
  verification: {status: verified, energy_balance_error: 1.1725805182173957e-05}
  stable: true
  collocation_multipliers:
  - [0.09750492498116817, 0.5658365403948443]
  - [0.09750492498116817, -0.5658365403948443]
  - [-0.0004435913363770369, 0.00036778651871979427]
  - [-0.0004435913363770369, -0.00036778651871979427]
  arclength: 12.19715317293073
  newton_iterations: 5
- parameter: 12.873062135745398
  frequency_hz: 12.8730621357
  initial_state: [-0.6199960330525185, -0.12465071055235905, 35.925882556917614, -202.5076600300345]
  metrics:
    stroke_amplitude_deg: 42.215502606989126
    mean_lift_N: 0.020678004141758646
    mean_lift_gf: 2.1085696075376044
    mean_drag_N: 0.01548305104738707
    lift_to_drag: 1.3355251544719464
    lift_coefficient: 1.328353087837769
    aero_power_W: 0.07142195644028802
    damping_power_W: 0.002279737482361074
    input_power_W: 0.07370257250927525
    rotation_amplitude_deg: 67.90772916421766
    alpha_midstroke_deg: 27.754456186744566
    flip_phase_deg: -26.737852664013886
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [0.08500386674988493, 0.5559369815859129]
    - [0.08500386674988493, -0.5559369815859129]
    - [0.0005401327644065289, 0.0002677208274246509]
    - [0.0005401327644065289, -0.0002677208274246509]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1920705020810532e-05}
  stable: true
  collocation_multipliers:
  - [0.08500386674988493, 0.5559369815859129]
  - [0.08500386674988493, -0.5559369815859129]
  - [0.0005401327644065289, 0.0002677208274246509]
  - [0.0005401327644065289, -0.0002677208274246509]
  arclength: 12.20656220540138
  newton_iterations: 2
- parameter: 12.883404060083107
  frequency_hz: 12.8834040601
  initial_state: [-0.6181038501911127, -0.12409549787142353, 35.770323820843885, -201.97277439312182]
  metrics:
    stroke_amplitude_deg: 42.06534988623993
    mean_lift_N: 0.02060603396874281
    mean_lift_gf: 2.101230692310097
    mean_drag_N: 0.015464963261685201
    lift_to_drag: 1.3324334251601315
    lift_coefficient: 1.3310571908122586
    aero_power_W: 0.07111264942977735
    damping_power_W: 0.002272433497961593
    input_power_W: 0.07338597317094406
    rotation_amplitude_deg: 67.89998040811211
    alpha_midstroke_deg: 27.98385544257271
    flip_phase_deg: -26.709648705987696
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [0.07908382974203154, 0.5498255348516979]
    - [0.07908382974203154, -0.5498255348516979]
    - [0.005751333741138854, 0.0]
    - [6.642819612546116e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2130972264120558e-05}
  stable: true
  collocation_multipliers:
  - [0.07908382974203154, 0.5498255348516979]
  - [0.07908382974203154, -0.5498255348516979]
  - [0.005751333741138854, 0.0]
  - [6.642819612546116e-05, 0.0]
  arclength: 12.218793947613225
  newton_iterations: 2
- parameter: 12.896857330473626
  frequency_hz: 12.8968573305
  initial_state: [-0.6156410411405906, -0.12412694185927015, 35.5695104684301, -201.30441528824693]
  metrics:
    stroke_amplitude_deg: 41.87115340622074
    mean_lift_N: 0.02051482769159262
    mean_lift_gf: 2.091930240356556
    mean_drag_N: 0.015443616471664118
    lift_to_drag: 1.328369409408291
    lift_coefficient: 1.3346973706230398
    aero_power_W: 0.0707107264684949
    damping_power_W: 0.0022628100616275816
    input_power_W: 0.07297443975756854
    rotation_amplitude_deg: 67.88889668990788
    alpha_midstroke_deg: 28.265940486385826
    flip_phase_deg: -26.656644200989042
    flip_duration: 0.19400000000000003
    floquet_multipliers:
    - [0.073285653029621, 0.5451161235843504]
    - [0.073285653029621, -0.5451161235843504]
    - [0.010285181516426259, 0.0]
    - [3.915008251214023e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2377312509141742e-05}
  stable: true
  collocation_multipliers:
  - [0.073285653029621, 0.5451161235843504]
  - [0.073285653029621, -0.5451161235843504]
  - [0.010285181516426259, 0.0]
  - [3.915008251214023e-05, 0.0]
  arclength: 12.234695212488624
  newton_iterations: 2
- parameter: 12.914361909873868
  frequency_hz: 12.9143619099
  initial_state: [-0.6124573437056036, -0.12474848944167043, 35.31026372815244, -200.4595021797391]
  metrics:
    stroke_amplitude_deg: 41.62076423584351
    mean_lift_N: 0.020398056735431432
    mean_lift_gf: 2.080022916636306
    mean_drag_N: 0.015417192319019526
    lift_to_drag: 1.3230720816959147
    lift_coefficient: 1.3394773061712337
    aero_power_W: 0.07018953191339596
    damping_power_W: 0.0022502953846282336
    input_power_W: 0.07244074576394827
    rotation_amplitude_deg: 67.87624256798559
    alpha_midstroke_deg: 28.534568629189938
    flip_phase_deg: -26.574214958961903
    flip_duration: 0.197
    floquet_multipliers:
    - [0.06966895239195671, 0.5401909126919081]
    - [0.06966895239195671, -0.5401909126919081]
    - [0.014682147841473554, 0.0]
    - [2.9677012255734067e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2678857932665734e-05}
  stable: true
  collocation_multipliers:
  - [0.06966895239195671, 0.5401909126919081]
  - [0.06966895239195671, -0.5401909126919081]
  - [0.014682147841473554, 0.0]
  - [2.9677012255734067e-05, 0.0]
  arclength: 12.255366856826644
  newton_iterations: 2
- parameter: 12.937148279512849
  frequency_hz: 12.9371482795
  initial_state: [-0.6083629427793021, -0.12605681356526452, 34.9759741743487, -199.3865134842691]
  metrics:
    stroke_amplitude_deg: 41.29882265477905
    mean_lift_N: 0.020247870422539706
    mean_lift_gf: 2.0647081748139993
    mean_drag_N: 0.015383543577689899
    lift_to_drag: 1.3162032739910676
    lift_coefficient: 1.3456727882739268
    aero_power_W: 0.06951501824783021
    damping_power_W: 0.0022341637902057046
    input_power_W: 0.07175011892631462
    rotation_amplitude_deg: 67.85769568074367
    alpha_midstroke_deg: 28.976705514072343
    flip_phase_deg: -26.454071478299777
    flip_duration: 0.2015
    floquet_multipliers:
    - [0.0651032510284314, 0.5350122632804765]
    - [0.0651032510284314, -0.5350122632804765]
    - [0.019153072384790477, 0.0]
    - [2.5127259446213545e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3057654715092764e-05}
  stable: true
  collocation_multipliers:
  - [0.0651032510284314, 0.5350122632804765]
  - [0.0651032510284314, -0.5350122632804765]
  - [0.019153072384790477, 0.0]
  - [2.5127259446213545e-05, 0.0]
  arclength: 12.28223999446607
  newton_iterations: 2
- parameter: 12.966826902237676
  frequency_hz: 12.9668269022
  initial_state: [-0.603119483618551, -0.12821760570171878, 34.54537059324074, -198.02117506426546]
  metrics:
    stroke_amplitude_deg: 40.886178664134704
    mean_lift_N: 0.02005410472069101
    mean_lift_gf: 2.044949572044583
    mean_drag_N: 0.015339647874495146
    lift_to_drag: 1.3073380096315297
    lift_coefficient: 1.3536156869228646
    aero_power_W: 0.06864344892193944
    damping_power_W: 0.002213546675477878
    input_power_W: 0.07085795528690643
    rotation_amplitude_deg: 67.83445238219115
    alpha_midstroke_deg: 29.45055153148887
    flip_phase_deg: -26.28376829186848
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [0.05939574336430814, 0.529484665416145]
    - [0.05939574336430814, -0.529484665416145]
    - [0.02408234185952043, 0.0]
    - [2.1509113255886108e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3543849596399615e-05}
  stable: true
  collocation_multipliers:
  - [0.05939574336430814, 0.529484665416145]
  - [0.05939574336430814, -0.529484665416145]
  - [0.02408234185952043, 0.0]
  - [2.1509113255886108e-05, 0.0]
  arclength: 12.31717507339732
  newton_iterations: 2
- parameter: 13.005502335618742
  frequency_hz: 13.0055023356
  initial_state: [-0.596425577302031, -0.1314987749937381, 33.99206124669773, -196.2857071526031]
  metrics:
    stroke_amplitude_deg: 40.358975119767045
    mean_lift_N: 0.019803909900181438
    mean_lift_gf: 2.0194368005569117
    mean_drag_N: 0.015281377855059298
    lift_to_drag: 1.2959505411107177
    lift_coefficient: 1.363731875684205
    aero_power_W: 0.0675201079177527
    damping_power_W: 0.0021874538379576224
    input_power_W: 0.06970855010977066
    rotation_amplitude_deg: 67.80423120910159
    alpha_midstroke_deg: 29.98782827601639
    flip_phase_deg: -26.045497936102826
    flip_duration: 0.22075000000000003
    floquet_multipliers:
    - [0.05375898836028997, 0.5232304810494446]
    - [0.05375898836028997, -0.5232304810494446]
    - [0.029766620658086117, 0.0]
    - [2.0001240658478772e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4178376379614023e-05}
  stable: true
  collocation_multipliers:
  - [0.05375898836028997, 0.5232304810494446]
  - [0.05375898836028997, -0.5232304810494446]
  - [0.029766620658086117, 0.0]
  - [2.0001240658478772e-05, 0.0]
  arclength: 12.36259067600795
  newton_iterations: 2
- parameter: 13.055942712543798
  frequency_hz: 13.0559427125
  initial_state: [-0.5879367890797909, -0.1361540823034168, 33.28345981739967, -194.0858482924884]
  metrics:
    stroke_amplitude_deg: 39.68885400781114
    mean_lift_N: 0.019480750799557436
    mean_lift_gf: 1.9864837431291456
    mean_drag_N: 0.015202563476183336
    lift_to_drag: 1.2814122322249402
    lift_coefficient: 1.3764634132149318
    aero_power_W: 0.06607639096802155
    damping_power_W: 0.0021548909942074933
    input_power_W: 0.06823230725648527
    rotation_amplitude_deg: 67.76571508683611
    alpha_midstroke_deg: 30.703364931773994
    flip_phase_deg: -25.715744207763354
    flip_duration: 0.335
    floquet_multipliers:
    - [0.04622448152066385, 0.5153519944971745]
    - [0.04622448152066385, -0.5153519944971745]
    - [0.036197897069808534, 0.0]
    - [1.9641607570259806e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5026521855279279e-05}
  stable: true
  collocation_multipliers:
  - [0.04622448152066385, 0.5153519944971745]
  - [0.04622448152066385, -0.5153519944971745]
  - [0.036197897069808534, 0.0]
  - [1.9641607570259806e-05, 0.0]
  arclength: 12.421630959401766
  newton_iterations: 2
- parameter: 13.121801911521151
  frequency_hz: 13.1218019115
  initial_state: [-0.5772635134101795, -0.14230442055388134, 32.3795781861356, -191.3094579827584]
  metrics:
    stroke_amplitude_deg: 38.84306214199943
    mean_lift_N: 0.019063816620468323
    mean_lift_gf: 1.9439682889129646
    mean_drag_N: 0.015094260055944024
    lift_to_drag: 1.262984508668321
    lift_coefficient: 1.3922221822356435
    aero_power_W: 0.06422836284240899
    damping_power_W: 0.0021150872966703782
    input_power_W: 0.06634452428860854
    rotation_amplitude_deg: 67.71630310515275
    alpha_midstroke_deg: 31.560845187383578
    flip_phase_deg: -25.265525100700426
    flip_duration: 0.33075
    floquet_multipliers:
    - [0.037935591940811836, 0.5065387477192003]
    - [0.037935591940811836, -0.5065387477192003]
    - [0.04290202907730097, 0.0]
    - [2.023427362933391e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6190477521609334e-05}
  stable: true
  collocation_multipliers:
  - [0.037935591940811836, 0.5065387477192003]
  - [0.037935591940811836, -0.5065387477192003]
  - [0.04290202907730097, 0.0]
  - [2.023427362933391e-05, 0.0]
  arclength: 12.498383327813727
  newton_iterations: 2
- parameter: 13.207867505588506
  frequency_hz: 13.2078675056
  initial_state: [-0.5639448355861693, -0.14977351671791653, 31.23396902786637, -187.8319363635163]
  metrics:
    stroke_amplitude_deg: 37.78299687999648
    mean_lift_N: 0.01852672926949441
    mean_lift_gf: 1.889200620955618
    mean_drag_N: 0.01494248546422041
    lift_to_drag: 1.2398693185184237
    lift_coefficient: 1.411409753319056
    aero_power_W: 0.061874856545676656
    damping_power_W: 0.002067999756265214
    input_power_W: 0.06394399784741214
    rotation_amplitude_deg: 67.65496124127415
    alpha_midstroke_deg: 32.614637730282425
    flip_phase_deg: -24.662582129785434
    flip_duration: 0.325
    floquet_multipliers:
    - [0.02824018454930166, 0.4964192675898942]
    - [0.02824018454930166, -0.4964192675898942]
    - [0.04841192458119833, 0.0]
    - [2.263134101793743e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.785226930911064e-05}
  stable: true
  collocation_multipliers:
  - [0.02824018454930166, 0.4964192675898942]
  - [0.02824018454930166, -0.4964192675898942]
  - [0.04841192458119833, 0.0]
  - [2.263134101793743e-05, 0.0]
  arclength: 12.598161406749275
  newton_iterations: 2
- parameter: 13.320464421473126
  frequency_hz: 13.3204644215
  initial_state: [-0.5475242820561879, -0.1571658250909896, 29.791455774226502, -183.52587461136798]
  metrics:
    stroke_amplitude_deg: 36.46816925038281
    mean_lift_N: 0.017835481473702914
    mean_lift_gf: 1.8187129625002334
    mean_drag_N: 0.014725017341367906
    lift_to_drag: 1.2112367041902619
    lift_coefficient: 1.4339392473678874
    aero_power_W: 0.058894067354334736
    damping_power_W: 0.002015441208877311
    input_power_W: 0.06091074897870832
    rotation_amplitude_deg: 67.57885547208606
    alpha_midstroke_deg: 33.866623792613304
    flip_phase_deg: -23.887303631423574
    flip_duration: 0.31650000000000006
    floquet_multipliers:
    - [0.016348022287096958, 0.48373731653833685]
    - [0.016348022287096958, -0.48373731653833685]
    - [0.04943152761036084, 0.0]
    - [2.7508172920115413e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.036447617331782e-05}
  stable: true
  collocation_multipliers:
  - [0.016348022287096958, 0.48373731653833685]
  - [0.016348022287096958, -0.48373731653833685]
  - [0.04943152761036084, 0.0]
  - [2.7508172920115413e-05, 0.0]
  arclength: 12.72787290936549
  newton_iterations: 2
- parameter: 13.467802129414835
  frequency_hz: 13.4678021294
  initial_state: [-0.5276364980420885, -0.1599613084789998, 27.989176290606153, -178.3139117299053]
  metrics:
    stroke_amplitude_deg: 34.859477493601275
    mean_lift_N: 0.0169432308678059
    mean_lift_gf: 1.7277287216129769
    mean_drag_N: 0.014404047286412909
    lift_to_drag: 1.1762826468771843
    lift_coefficient: 1.4583897361657534
    aero_power_W: 0.05513694817096252
    damping_power_W: 0.0019635025958084323
    input_power_W: 0.057101848325576784
    rotation_amplitude_deg: 67.48900400613647
    alpha_midstroke_deg: 35.473315354287536
    flip_phase_deg: -22.97834241817329
    flip_duration: 0.305
    floquet_multipliers:
    - [0.006388503666501628, 0.4688946001566793]
    - [0.006388503666501628, -0.4688946001566793]
    - [0.040305582710249845, 0.0]
    - [4.8731509084317424e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4474843578856942e-05}
  stable: true
  collocation_multipliers:
  - [0.006388503666501628, 0.4688946001566793]
  - [0.006388503666501628, -0.4688946001566793]
  - [0.040305582710249845, 0.0]
  - [4.8731509084317424e-05, 0.0]
  arclength: 12.896497862766568
  newton_iterations: 2
- parameter: 13.65966741318433
  frequency_hz: 13.6596674132
  initial_state: [-0.5042768003669995, -0.14383412564604806, 25.7456547082571, -172.28444577663336]
  metrics:
    stroke_amplitude_deg: 32.93043734068091
    mean_lift_N: 0.01576978739264645
    mean_lift_gf: 1.6080707879496516
    mean_drag_N: 0.013903236575122472
    lift_to_drag: 1.1342529710573912
    lift_coefficient: 1.4786424221526742
    aero_power_W: 0.05039889118764515
    damping_power_W: 0.0019292147212929386
    input_power_W: 0.052329784364498054
    rotation_amplitude_deg: 67.39165648314149
    alpha_midstroke_deg: 37.473518569499035
    flip_phase_deg: -22.212246861347047
    flip_duration: 0.28725
    floquet_multipliers:
    - [0.0018413363983451406, 0.4434767667818223]
    - [0.0018413363983451406, -0.4434767667818223]
    - [0.01248563979009677, 0.0]
    - [0.00025634987933126786, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.207457436234779e-05}
  stable: true
  collocation_multipliers:
  - [0.0018413363983451406, 0.4434767667818223]
  - [0.0018413363983451406, -0.4434767667818223]
  - [0.01248563979009677, 0.0]
  - [0.00025634987933126786, 0.0]
  arclength: 13.115710302187969
  newton_iterations: 3
- parameter: 13.894659200720298
  frequency_hz: 13.8946592007
  initial_state: [-0.48135145340291197, -0.01963865874009561, 22.76379084891115, -165.2466789024034]
  metrics:
    stroke_amplitude_deg: 30.784918336227587
    mean_lift_N: 0.013988273968324142
    mean_lift_gf: 1.4264069757077231
    mean_drag_N: 0.0128835050083561
    lift_to_drag: 1.0857506524235059
    lift_coefficient: 1.4504571083626845
    aero_power_W: 0.04414802381288204
    damping_power_W: 0.001985170749962036
    input_power_W: 0.04613557691302494
    rotation_amplitude_deg: 67.33177696870183
    alpha_midstroke_deg: 40.4924319978713
    flip_phase_deg: -23.713600824360054
    flip_duration: 0.25125000000000003
    floquet_multipliers:
    - [0.30599028805378486, 0.0]
    - [-0.06359246820459882, 0.2855520448427041]
    - [-0.06359246820459882, -0.2855520448427041]
    - [5.3095995292880514e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.16380273157109e-05}
  stable: true
  collocation_multipliers:
  - [0.30599028805378486, 0.0]
  - [-0.06359246820459882, 0.2855520448427041]
  - [-0.06359246820459882, -0.2855520448427041]
  - [5.3095995292880514e-05, 0.0]
  arclength: 13.40068647343579
  newton_iterations: 4
- parameter: 13.899240496624744
  frequency_hz: 13.8992404966
  initial_state: [-0.4867993266242328, 0.1417816931833214, 21.799168695817908, -160.87188511585026]
  metrics:
    stroke_amplitude_deg: 30.770547239224232
    mean_lift_N: 0.013273351524537274
    mean_lift_gf: 1.353505175012596
    mean_drag_N: 0.01221664925761567
    lift_to_drag: 1.0864968981787597
    lift_coefficient: 1.376704044273929
    aero_power_W: 0.04273695855091993
    damping_power_W: 0.002079366046829337
    input_power_W: 0.044819218804909265
    rotation_amplitude_deg: 67.38804713263475
    alpha_midstroke_deg: 41.55617166316422
    flip_phase_deg: -27.270216726988885
    flip_duration: 0.22775
    floquet_multipliers:
    - [2.8390230534694427, 0.0]
    - [-0.18604788258832733, 0.4271879927461144]
    - [-0.18604788258832733, -0.4271879927461144]
    - [3.5112629700822264e-06, 0.0]
    stable: false
    periodicity_residual: 0.001906085245917931
  verification: {status: verified, energy_balance_error: 6.457513622879384e-05}
  stable: false
  collocation_multipliers:
  - [2.767261838663284, 0.0]
  - [-0.18722875146577722, 0.42813813548674273]
  - [-0.18722875146577722, -0.42813813548674273]
  - [3.830184887889556e-06, 0.0]
  arclength: 13.493303729091332
  newton_iterations: 4
- parameter: 13.864992847582492
  frequency_hz: 13.8649928476
  initial_state: [-0.4938596777260922, 0.21898192874310224, 21.631095842751915, -158.2310814248458]
  metrics:
    stroke_amplitude_deg: 31.097320678058082
    mean_lift_N: 0.013118134080073047
    mean_lift_gf: 1.3376774005468786
    mean_drag_N: 0.011965528426596398
    lift_to_drag: 1.0963271835880388
    lift_coefficient: 1.3387497187488648
    aero_power_W: 0.04288512831038398
    damping_power_W: 0.0021206439078816906
    input_power_W: 0.04500375982445948
    rotation_amplitude_deg: 67.42830618591279
    alpha_midstroke_deg: 41.69196542648608
    flip_phase_deg: -29.138454886003263
    flip_duration: 0.21950000000000003
    floquet_multipliers:
    - [9.443982623069534, 0.0]
    - [-0.15252031221333998, 0.4862849101427422]
    - [-0.15252031221333998, -0.4862849101427422]
    - [1.0265054143499891e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.471612625344774e-05}
  stable: false
  collocation_multipliers:
  - [9.443982623069534, 0.0]
  - [-0.15252031221333998, 0.4862849101427422]
  - [-0.15252031221333998, -0.4862849101427422]
  - [1.0265054143499891e-06, 0.0]
  arclength: 13.553504945267434
  newton_iterations: 6
- parameter: 13.846250902813166
  frequency_hz: 13.8462509028
  initial_state: [-0.49752514979342854, 0.2540286229873271, 21.582138349682566, -156.79667159817296]
  metrics:
    stroke_amplitude_deg: 31.280998274358048
    mean_lift_N: 0.013068116412014517
    mean_lift_gf: 1.3325770178414156
    mean_drag_N: 0.011855937344568317
    lift_to_drag: 1.1022423644977803
    lift_coefficient: 1.3215997962992228
    aero_power_W: 0.04304981243033221
    damping_power_W: 0.0021377980309879078
    input_power_W: 0.04518559344022357
    rotation_amplitude_deg: 67.44781689963884
    alpha_midstroke_deg: 24.45785455464761
    flip_phase_deg: -30.01239400088219
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [6.500550223448835, 0.0]
    - [-0.10822098918123782, 0.5012060560202259]
    - [-0.10822098918123782, -0.5012060560202259]
    - [1.5451236641849665e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4638588164483834e-05}
  stable: false
  collocation_multipliers:
  - [6.500550223448835, 0.0]
  - [-0.10822098918123782, 0.5012060560202259]
  - [-0.10822098918123782, -0.5012060560202259]
  - [1.5451236641849665e-06, 0.0]
  arclength: 13.583605553355486
  newton_iterations: 5
- parameter: 13.843740532329287
  frequency_hz: 13.8437405323
  initial_state: [-0.4980784245504691, 0.2603858584780008, 21.569049328197003, -156.48992639053407]
  metrics:
    stroke_amplitude_deg: 31.30741614516463
    mean_lift_N: 0.013056842779544754
    mean_lift_gf: 1.3314274272605584
    mean_drag_N: 0.011835572680517568
    lift_to_drag: 1.1031863968050746
    lift_coefficient: 1.3187102808741429
    aero_power_W: 0.04307547053222185
    damping_power_W: 0.002140341593632433
    input_power_W: 0.04521379457967855
    rotation_amplitude_deg: 67.45032485903117
    alpha_midstroke_deg: 24.556724175390592
    flip_phase_deg: -30.174600582027107
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [2.7907370637087316, 0.0]
    - [-0.06900238755575344, 0.5076932948897322]
    - [-0.06900238755575344, -0.5076932948897322]
    - [3.54412272610042e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.462235904963673e-05}
  stable: false
  collocation_multipliers:
  - [2.7907370637087316, 0.0]
  - [-0.06900238755575344, 0.5076932948897322]
  - [-0.06900238755575344, -0.5076932948897322]
  - [3.54412272610042e-06, 0.0]
  arclength: 13.588496902169794
  newton_iterations: 3
- parameter: 13.843120648268457
  frequency_hz: 13.8431206483
  initial_state: [-0.49833278718158, 0.2652634386140398, 21.55187746459176, -156.21321621027232]
  metrics:
    stroke_amplitude_deg: 31.31680545561304
    mean_lift_N: 0.013044248751456163
    mean_lift_gf: 1.3301431937976946
    mean_drag_N: 0.011819132579873768
    lift_to_drag: 1.1036553370818927
    lift_coefficient: 1.3167663710146662
    aero_power_W: 0.043083390153614176
    damping_power_W: 0.0021416734601711527
    input_power_W: 0.045223045975631315
    rotation_amplitude_deg: 67.45258272277032
    alpha_midstroke_deg: 24.458497216615726
    flip_phase_deg: -30.301650842065232
    flip_duration: 0.21525
    floquet_multipliers:
    - [0.8190754256334952, 0.0]
    - [-0.0006908518017184617, 0.5645225426648438]
    - [-0.0006908518017184617, -0.5645225426648438]
    - [1.0195201952183271e-05, 0.0]
    stable: true
    periodicity_residual: 0.0005638106022220818
  verification: {status: verified, energy_balance_error: -4.461526441851749e-05}
  stable: true
  collocation_multipliers:
  - [0.7158926854856029, 0.0]
  - [0.002686420224143893, 0.5770968498266484]
  - [0.002686420224143893, -0.5770968498266484]
  - [1.1361722665098837e-05, 0.0]
  arclength: 13.591676278899094
  newton_iterations: 4
- parameter: 13.846606757717396
  frequency_hz: 13.8466067577
  initial_state: [-0.49805375932991885, 0.27022342863662474, 21.511886843403023, -155.8115325971321]
  metrics:
    stroke_amplitude_deg: 31.291736083896378
    mean_lift_N: 0.013018707112219806
    mean_lift_gf: 1.32753867143416
    mean_drag_N: 0.01179971310245233
    lift_to_drag: 1.1033070888405019
    lift_coefficient: 1.3156318943755698
    aero_power_W: 0.04305253916524757
    damping_power_W: 0.0021411535103833187
    input_power_W: 0.04519167584004433
    rotation_amplitude_deg: 67.45190462627006
    alpha_midstroke_deg: 24.428610576898443
    flip_phase_deg: -30.43835159403231
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.1038674413664214, 0.6957247582696074]
    - [-0.1038674413664214, -0.6957247582696074]
    - [0.07153088845889624, 0.0]
    - [7.788359664779912e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4628475246135455e-05}
  stable: true
  collocation_multipliers:
  - [-0.1038674413664214, 0.6957247582696074]
  - [-0.1038674413664214, -0.6957247582696074]
  - [0.07153088845889624, 0.0]
  - [7.788359664779912e-05, 0.0]
  arclength: 13.595809468647184
  newton_iterations: 3
- parameter: 13.851412763916487
  frequency_hz: 13.8514127639
  initial_state: [-0.4974903104518389, 0.27197706906479074, 21.478037554494303, -155.56755834620358]
  metrics:
    stroke_amplitude_deg: 31.25292814638346
    mean_lift_N: 0.012998569381802319
    mean_lift_gf: 1.325485194414231
    mean_drag_N: 0.011790496230777412
    lift_to_drag: 1.102461603598278
    lift_coefficient: 1.3159474852859114
    aero_power_W: 0.04300729396964829
    damping_power_W: 0.002139361000172387
    input_power_W: 0.04514463919166415
    rotation_amplitude_deg: 67.4502670304204
    alpha_midstroke_deg: 24.427232587244834
    flip_phase_deg: -30.492773348921883
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [-0.14132122983896328, 0.6863486507990184]
    - [-0.14132122983896328, -0.6863486507990184]
    - [0.022403554570296434, 0.0]
    - [0.0002551978344932636, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.465155093977163e-05}
  stable: true
  collocation_multipliers:
  - [-0.14132122983896328, 0.6863486507990184]
  - [-0.14132122983896328, -0.6863486507990184]
  - [0.022403554570296434, 0.0]
  - [0.0002551978344932636, 0.0]
  arclength: 13.601182615319702
  newton_iterations: 2
- parameter: 13.857800707107835
  frequency_hz: 13.8578007071
  initial_state: [-0.49669854996121254, 0.27301650625459895, 21.438482167194135, -155.32273477006987]
  metrics:
    stroke_amplitude_deg: 31.20038195625198
    mean_lift_N: 0.012975607288355555
    mean_lift_gf: 1.323143712517073
    mean_drag_N: 0.011782661840594247
    lift_to_drag: 1.1012458359495059
    lift_coefficient: 1.3168363917182992
    aero_power_W: 0.04294637359701168
    damping_power_W: 0.002136713160296967
    input_power_W: 0.04508107236670699
    rotation_amplitude_deg: 67.44747531016127
    alpha_midstroke_deg: 24.57481244058521
    flip_phase_deg: -30.530958752097234
    flip_duration: 0.2165
    floquet_multipliers:
    - [-0.15855958932868983, 0.6766867758793511]
    - [-0.15855958932868983, -0.6766867758793511]
    - [0.005322458981883964, 0.0]
    - [0.0011177938198326325, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4683733014804636e-05}
  stable: true
  collocation_multipliers:
  - [-0.15855958932868983, 0.6766867758793511]
  - [-0.15855958932868983, -0.6766867758793511]
  - [0.005322458981883964, 0.0]
  - [0.0011177938198326325, 0.0]
  arclength: 13.608167705993976
  newton_iterations: 2
- parameter: 13.866167657472868
  frequency_hz: 13.8661676575
  initial_state: [-0.4956388235376521, 0.27358921927970187, 21.390010159930522, -155.0509396659123]
  metrics:
    stroke_amplitude_deg: 31.13114051978359
    mean_lift_N: 0.01294783747196924
    mean_lift_gf: 1.3203119793170186
    mean_drag_N: 0.011775051409369892
    lift_to_drag: 1.0995992307656606
    lift_coefficient: 1.318277539926338
    aero_power_W: 0.04286605726012951
    damping_power_W: 0.002133089374139893
    input_power_W: 0.04499713405071669
    rotation_amplitude_deg: 67.44392892201918
    alpha_midstroke_deg: 24.57360423166145
    flip_phase_deg: -30.55996265769904
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.168372079314291, 0.6689050441195099]
    - [-0.168372079314291, -0.6689050441195099]
    - [-0.00010511154612327826, 0.0024814271622890264]
    - [-0.00010511154612327826, -0.0024814271622890264]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.472692750704923e-05}
  stable: true
  collocation_multipliers:
  - [-0.168372079314291, 0.6689050441195099]
  - [-0.168372079314291, -0.6689050441195099]
  - [-0.00010511154612327826, 0.0024814271622890264]
  - [-0.00010511154612327826, -0.0024814271622890264]
  arclength: 13.61724832387053
  newton_iterations: 2
- parameter: 13.877080507786884
  frequency_hz: 13.8770805078
  initial_state: [-0.4942435924758498, 0.27374972886955184, 21.329330442739096, -154.73295106488175]
  metrics:
    stroke_amplitude_deg: 31.04074174147038
    mean_lift_N: 0.012913318876610898
    mean_lift_gf: 1.316792062183406
    mean_drag_N: 0.01176702240903772
    lift_to_drag: 1.0974160180652635
    lift_coefficient: 1.3203529798297633
    aero_power_W: 0.04276098303938355
    damping_power_W: 0.002128255382287348
    input_power_W: 0.044887228181889935
    rotation_amplitude_deg: 67.43967299594333
    alpha_midstroke_deg: 24.435816443148784
    flip_phase_deg: -30.582035726667524
    flip_duration: 0.21875
    floquet_multipliers:
    - [-0.17470997406070168, 0.6627308273704736]
    - [-0.17470997406070168, -0.6627308273704736]
    - [-0.0015896578087152824, 0.0019229922436304527]
    - [-0.0015896578087152824, -0.0019229922436304527]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.47842262127366e-05}
  stable: true
  collocation_multipliers:
  - [-0.17470997406070168, 0.6627308273704736]
  - [-0.17470997406070168, -0.6627308273704736]
  - [-0.0015896578087152824, 0.0019229922436304527]
  - [-0.0015896578087152824, -0.0019229922436304527]
  arclength: 13.629053127110051
  newton_iterations: 2
- parameter: 13.891293291918263
  frequency_hz: 13.8912932919
  initial_state: [-0.49242149857265827, 0.2734697430317278, 21.252543331389482, -154.3494469728326]
  metrics:
    stroke_amplitude_deg: 30.923270923016478
    mean_lift_N: 0.012869780871761842
    mean_lift_gf: 1.3123524212408766
    mean_drag_N: 0.011758040784011402
    lift_to_drag: 1.094551474022967
    lift_coefficient: 1.323206151386286
    aero_power_W: 0.04262404666888379
    damping_power_W: 0.0021218829540383807
    input_power_W: 0.044743922413007314
    rotation_amplitude_deg: 67.43389426181562
    alpha_midstroke_deg: 24.485738087172713
    flip_phase_deg: -30.59746497957021
    flip_duration: 0.22025
    floquet_multipliers:
    - [-0.18028486994828985, 0.6567947961383539]
    - [-0.18028486994828985, -0.6567947961383539]
    - [-0.0022754026481218714, 0.0011371945416265045]
    - [-0.0022754026481218714, -0.0011371945416265045]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.485994536478705e-05}
  stable: true
  collocation_multipliers:
  - [-0.18028486994828985, 0.6567947961383539]
  - [-0.18028486994828985, -0.6567947961383539]
  - [-0.0022754026481218714, 0.0011371945416265045]
  - [-0.0022754026481218714, -0.0011371945416265045]
  arclength: 13.644399371321429
  newton_iterations: 2
- parameter: 13.909795135036171
  frequency_hz: 13.909795135
  initial_state: [-0.4900561326098533, 0.27267104610016, 21.154543168905082, -153.87763426140515]
  metrics:
    stroke_amplitude_deg: 30.771231579424235
    mean_lift_N: 0.012814333248937822
    mean_lift_gf: 1.3066983372444028
    mean_drag_N: 0.011747521829961395
    lift_to_drag: 1.0908116140934154
    lift_coefficient: 1.327019670351801
    aero_power_W: 0.04244563900951557
    damping_power_W: 0.002113538939105118
    input_power_W: 0.04455717468040475
    rotation_amplitude_deg: 67.42471240924773
    alpha_midstroke_deg: 24.577743807670632
    flip_phase_deg: -30.6051051154278
    flip_duration: 0.22275
    floquet_multipliers:
    - [-0.18545619837721716, 0.6501394446719536]
    - [-0.18545619837721716, -0.6501394446719536]
    - [-0.0026074517528868087, 0.00034628271134338454]
    - [-0.0026074517528868087, -0.00034628271134338454]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4959498224580794e-05}
  stable: true
  collocation_multipliers:
  - [-0.18545619837721716, 0.6501394446719536]
  - [-0.18545619837721716, -0.6501394446719536]
  - [-0.0026074517528868087, 0.00034628271134338454]
  - [-0.0026074517528868087, -0.00034628271134338454]
  arclength: 13.66434948879622
  newton_iterations: 2
- parameter: 13.933876741683378
  frequency_hz: 13.9338767417
  initial_state: [-0.4869960770835227, 0.2712015774547693, 21.02913169788034, -153.2911003378984]
  metrics:
    stroke_amplitude_deg: 30.57495243332823
    mean_lift_N: 0.012743364537523127
    mean_lift_gf: 1.2994615426800311
    mean_drag_N: 0.011734747954572888
    lift_to_drag: 1.0859512779358156
    lift_coefficient: 1.3320519690113795
    aero_power_W: 0.04221363950723618
    damping_power_W: 0.002102662349693649
    input_power_W: 0.044314303700291664
    rotation_amplitude_deg: 67.41361038430483
    alpha_midstroke_deg: 24.56811613928826
    flip_phase_deg: -30.60218140346484
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.19085672091380104, 0.6434180837859966]
    - [-0.19085672091380104, -0.6434180837859966]
    - [-0.0026772396110121667, 0.00042950096506249376]
    - [-0.0026772396110121667, -0.00042950096506249376]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.509055702825839e-05}
  stable: true
  collocation_multipliers:
  - [-0.19085672091380104, 0.6434180837859966]
  - [-0.19085672091380104, -0.6434180837859966]
  - [-0.0026772396110121667, 0.00042950096506249376]
  - [-0.0026772396110121667, -0.00042950096506249376]
  arclength: 13.690284641513447
  newton_iterations: 2
- parameter: 13.965224824596582
  frequency_hz: 13.9652248246
  initial_state: [-0.483057826574223, 0.26883477986117765, 20.86838178867286, -152.55790645562263]
  metrics:
    stroke_amplitude_deg: 30.32245989251975
    mean_lift_N: 0.01265222916919598
    mean_lift_gf: 1.2901683214141404
    mean_drag_N: 0.011718777404671869
    lift_to_drag: 1.0796543642984444
    lift_coefficient: 1.3386125635388924
    aero_power_W: 0.0419120044049842
    damping_power_W: 0.0020885395774902574
    input_power_W: 0.043998552482049896
    rotation_amplitude_deg: 67.40027009548007
    alpha_midstroke_deg: 24.474841374552206
    flip_phase_deg: -30.583695109865733
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.1973418621507233, 0.6347204442129785]
    - [-0.1973418621507233, -0.6347204442129785]
    - [-0.0025836885035737975, 0.0012156595468731056]
    - [-0.0025836885035737975, -0.0012156595468731056]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.52628623492823e-05}
  stable: true
  collocation_multipliers:
  - [-0.1973418621507233, 0.6347204442129785]
  - [-0.1973418621507233, -0.6347204442129785]
  - [-0.0025836885035737975, 0.0012156595468731056]
  - [-0.0025836885035737975, -0.0012156595468731056]
  arclength: 13.724000340045844
  newton_iterations: 2
- parameter: 14.006040704235867
  frequency_hz: 14.0060407042
  initial_state: [-0.4780097428247821, 0.2652294596262888, 20.662384931935577, -151.63968309976133]
  metrics:
    stroke_amplitude_deg: 29.998814149104895
    mean_lift_N: 0.012535090856213899
    mean_lift_gf: 1.2782235377232694
    mean_drag_N: 0.011698337790277874
    lift_to_drag: 1.0715275179206591
    lift_coefficient: 1.3471039640849196
    aero_power_W: 0.04152041037439165
    damping_power_W: 0.002070273118882845
    input_power_W: 0.0435887006572345
    rotation_amplitude_deg: 67.38165503217317
    alpha_midstroke_deg: 24.470015659849924
    flip_phase_deg: -30.54121741952254
    flip_duration: 0.23775000000000002
    floquet_multipliers:
    - [-0.20473649593533555, 0.6251356997125764]
    - [-0.20473649593533555, -0.6251356997125764]
    - [-0.0021616334668434186, 0.002037960501187498]
    - [-0.0021616334668434186, -0.002037960501187498]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5489679896415675e-05}
  stable: true
  collocation_multipliers:
  - [-0.20473649593533555, 0.6251356997125764]
  - [-0.20473649593533555, -0.6251356997125764]
  - [-0.0021616334668434186, 0.002037960501187498]
  - [-0.0021616334668434186, -0.002037960501187498]
  arclength: 13.76783074813796
  newton_iterations: 2
- parameter: 14.059201723128044
  frequency_hz: 14.0592017231
  initial_state: [-0.4715661274460908, 0.25988344184846207, 20.39898079431412, -150.49140193834367]
  metrics:
    stroke_amplitude_deg: 29.5856427412037
    mean_lift_N: 0.012384670751090746
    mean_lift_gf: 1.262884955728077
    mean_drag_N: 0.011671629113916964
    lift_to_drag: 1.061091869028255
    lift_coefficient: 1.3580435416528647
    aero_power_W: 0.04101326972701445
    damping_power_W: 0.002046763600050342
    input_power_W: 0.043058061739967735
    rotation_amplitude_deg: 67.35709453204011
    alpha_midstroke_deg: 24.570171438189128
    flip_phase_deg: -30.461169805084015
    flip_duration: 0.25225
    floquet_multipliers:
    - [-0.21188387263290237, 0.6131653009653175]
    - [-0.21188387263290237, -0.6131653009653175]
    - [-0.0013477550178946922, 0.002876269492774456]
    - [-0.0013477550178946922, -0.002876269492774456]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5789035023468444e-05}
  stable: true
  collocation_multipliers:
  - [-0.21188387263290237, 0.6131653009653175]
  - [-0.21188387263290237, -0.6131653009653175]
  - [-0.0013477550178946922, 0.002876269492774456]
  - [-0.0013477550178946922, -0.002876269492774456]
  arclength: 13.824810278657711
  newton_iterations: 2
- parameter: 14.12847395507737
  frequency_hz: 14.1284739551
  initial_state: [-0.46338770914533783, 0.25209568198070975, 20.06329163876771, -149.0607345835316]
  metrics:
    stroke_amplitude_deg: 29.060966105259613
    mean_lift_N: 0.012191964311690616
    mean_lift_gf: 1.2432343676679207
    mean_drag_N: 0.011636063096349642
    lift_to_drag: 1.047773994583732
    lift_coefficient: 1.3720680369034695
    aero_power_W: 0.040358470335297894
    damping_power_W: 0.002016708575164918
    input_power_W: 0.042373221918262885
    rotation_amplitude_deg: 67.32612265780652
    alpha_midstroke_deg: 24.498228517874075
    flip_phase_deg: -30.322411975917646
    flip_duration: 0.47175000000000006
    floquet_multipliers:
    - [-0.22138337111433393, 0.5988134577644182]
    - [-0.22138337111433393, -0.5988134577644182]
    - [0.00012237871541801023, 0.0034020570945694976]
    - [0.00012237871541801023, -0.0034020570945694976]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.6184644719777494e-05}
  stable: true
  collocation_multipliers:
  - [-0.22138337111433393, 0.5988134577644182]
  - [-0.22138337111433393, -0.5988134577644182]
  - [0.00012237871541801023, 0.0034020570945694976]
  - [0.00012237871541801023, -0.0034020570945694976]
  arclength: 13.898883668333387
  newton_iterations: 2
- parameter: 14.218797427384663
  frequency_hz: 14.2187974274
  initial_state: [-0.4530879013215473, 0.24095055667576765, 19.63718507201236, -147.28774399447855]
  metrics:
    stroke_amplitude_deg: 28.399314359817044
    mean_lift_N: 0.011945948276670075
    mean_lift_gf: 1.2181477137116217
    mean_drag_N: 0.011587834750664147
    lift_to_drag: 1.030904265871189
    lift_coefficient: 1.3899262503188134
    aero_power_W: 0.03951621617321905
    damping_power_W: 0.0019786653483351746
    input_power_W: 0.04149294349712793
    rotation_amplitude_deg: 67.28636878919944
    alpha_midstroke_deg: 24.579021807258844
    flip_phase_deg: -30.093467729130232
    flip_duration: 0.47125
    floquet_multipliers:
    - [-0.2320870778058432, 0.5816863726705798]
    - [-0.2320870778058432, -0.5816863726705798]
    - [0.0026124658413538234, 0.0026172339988049147]
    - [0.0026124658413538234, -0.0026172339988049147]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.670732570287213e-05}
  stable: true
  collocation_multipliers:
  - [-0.2320870778058432, 0.5816863726705798]
  - [-0.2320870778058432, -0.5816863726705798]
  - [0.0026124658413538234, 0.0026172339988049147]
  - [0.0026124658413538234, -0.0026172339988049147]
  arclength: 13.995179074911766
  newton_iterations: 2
- parameter: 14.336662261053302
  frequency_hz: 14.3366622611
  initial_state: [-0.4402277508734562, 0.22531938840208493, 19.098878815429927, -145.101282245133]
  metrics:
    stroke_amplitude_deg: 27.572201089951538
    mean_lift_N: 0.011633572776869315
    mean_lift_gf: 1.18629427754323
    mean_drag_N: 0.011521237893297818
    lift_to_drag: 1.0097502442542954
    lift_coefficient: 1.4124942838145138
    aero_power_W: 0.03843931419481591
    damping_power_W: 0.0019312011494510787
    input_power_W: 0.04036860204496147
    rotation_amplitude_deg: 67.23519330446703
    alpha_midstroke_deg: 24.553321514378172
    flip_phase_deg: -29.729011030708843
    flip_duration: 0.4705
    floquet_multipliers:
    - [-0.24535491330403392, 0.560643352283196]
    - [-0.24535491330403392, -0.560643352283196]
    - [0.011394171655302073, 0.0]
    - [0.0015619992299234608, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.739572857608109e-05}
  stable: true
  collocation_multipliers:
  - [-0.24535491330403392, 0.560643352283196]
  - [-0.24535491330403392, -0.560643352283196]
  - [0.011394171655302073, 0.0]
  - [0.0015619992299234608, 0.0]
  arclength: 14.120363103463658
  newton_iterations: 2
- parameter: 14.490611552364266
  frequency_hz: 14.4906115524
  initial_state: [-0.42435674832989, 0.2039574772414219, 18.42485973137218, -142.42378289169986]
  metrics:
    stroke_amplitude_deg: 26.549565822287065
    mean_lift_N: 0.011240901846628426
    mean_lift_gf: 1.1462529861500539
    mean_drag_N: 0.011428032798662282
    lift_to_drag: 0.9836252699540939
    lift_coefficient: 1.440872163541251
    aero_power_W: 0.03707633670888335
    damping_power_W: 0.001873258092099143
    input_power_W: 0.03894771367198736
    rotation_amplitude_deg: 67.17015001336877
    alpha_midstroke_deg: 24.610945061103497
    flip_phase_deg: -29.16875173421913
    flip_duration: 0.4695000000000001
    floquet_multipliers:
    - [-0.2611525492385165, 0.5367653496564828]
    - [-0.2611525492385165, -0.5367653496564828]
    - [0.02304986728967444, 0.0]
    - [0.0009822908519103897, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.829882983559598e-05}
  stable: true
  collocation_multipliers:
  - [-0.2611525492385165, 0.5367653496564828]
  - [-0.2611525492385165, -0.5367653496564828]
  - [0.02304986728967444, 0.0]
  - [0.0009822908519103897, 0.0]
  arclength: 14.283102340581118
  newton_iterations: 2
- parameter: 14.691917855999852
  frequency_hz: 14.691917856
  initial_state: [-0.405046564707998, 0.17585840049296642, 17.59033787224898, -139.1658322052832]
  metrics:
    stroke_amplitude_deg: 25.302964913493938
    mean_lift_N: 0.010754543907868046
    mean_lift_gf: 1.0966582786036054
    mean_drag_N: 0.011296605297885325
    lift_to_drag: 0.9520155501831378
    lift_coefficient: 1.4764024548202936
    aero_power_W: 0.035376088716687126
    damping_power_W: 0.0018048224564977586
    input_power_W: 0.03717907175333658
    rotation_amplitude_deg: 67.09026283528372
    alpha_midstroke_deg: 24.55476301348582
    flip_phase_deg: -28.33991358901564
    flip_duration: 0.468
    floquet_multipliers:
    - [-0.2797458185166517, 0.509322351434956]
    - [-0.2797458185166517, -0.509322351434956]
    - [0.0373091188890613, 0.0]
    - [0.0008296213759137414, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.94746038983125e-05}
  stable: true
  collocation_multipliers:
  - [-0.2797458185166517, 0.509322351434956]
  - [-0.2797458185166517, -0.509322351434956]
  - [0.0373091188890613, 0.0]
  - [0.0008296213759137414, 0.0]
  arclength: 14.494663348833816
  newton_iterations: 2
- parameter: 14.955473692621107
  frequency_hz: 14.9554736926
  initial_state: [-0.3820071972225386, 0.14095015577513526, 16.57108842318254, -135.23510210878376]
  metrics:
    stroke_amplitude_deg: 23.8119169936625
    mean_lift_N: 0.010163270282535988
    mean_lift_gf: 1.0363651483978715
    mean_drag_N: 0.011111541707059533
    lift_to_drag: 0.9146588790715624
    lift_coefficient: 1.5203969165481446
    aero_power_W: 0.033292938300154805
    damping_power_W: 0.0017279916110551786
    input_power_W: 0.03501914451436679
    rotation_amplitude_deg: 66.99192601386721
    alpha_midstroke_deg: 24.640921811044773
    flip_phase_deg: -27.168638549019484
    flip_duration: 0.4665
    floquet_multipliers:
    - [-0.3035546390219629, 0.47721603455119704]
    - [-0.3035546390219629, -0.47721603455119704]
    - [0.051987747625675616, 0.0]
    - [0.0008140193101358788, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.098345113666795e-05}
  stable: true
  collocation_multipliers:
  - [-0.3035546390219629, 0.47721603455119704]
  - [-0.3035546390219629, -0.47721603455119704]
  - [0.051987747625675616, 0.0]
  - [0.0008140193101358788, 0.0]
  arclength: 14.769692659562324
  newton_iterations: 2
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37834460085810456, 0.13538202313966036, 16.40673334060081, -134.60451900121507]
  metrics:
    stroke_amplitude_deg: 23.574548044510365
    mean_lift_N: 0.010068402060289477
    mean_lift_gf: 1.0266912819657557
    mean_drag_N: 0.011079170493600866
    lift_to_drag: 0.9087685820978032
    lift_coefficient: 1.527579606882307
    aero_power_W: 0.03295701948335524
    damping_power_W: 0.0017164171230122582
    input_power_W: 0.03467166023881542
    rotation_amplitude_deg: 66.97547844862484
    alpha_midstroke_deg: 24.56227062248752
    flip_phase_deg: -26.96657585581697
    flip_duration: 0.46599999999999997
    floquet_multipliers:
    - [-0.30738480017676234, 0.4720831790668343]
    - [-0.30738480017676234, -0.4720831790668343]
    - [0.05390525028612521, 0.0]
    - [0.0008321435248970334, 0.0]
    stable: true
    periodicity_residual: 0.0001425601125725956
  verification: {status: verified, energy_balance_error: -5.123399167636458e-05}
  stable: true
  collocation_multipliers:
  - [-0.30724820368430783, 0.47198873510012335]
  - [-0.30724820368430783, -0.47198873510012335]
  - [0.053948860735321694, 0.0]
  - [0.0008239327714577877, 0.0]
  arclength: 14.815991797280233
  newton_iterations: 2
