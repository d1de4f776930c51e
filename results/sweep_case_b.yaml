format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 530 points (514 unverified, 16 verified),
    17 folds', code: complete}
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
  discretization: {intervals: 1200, degree: 3, scheme: radau}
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
  mesh: {intervals: 1200, degree: 3, scheme: radau}
  start_orbit:
    method: ipopt
    status: Solve_Succeeded
    iterations: 1
    solve_time_s: 0.828725471998041
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 1.2741242319971207
  continuation: {corrector: Newton (condensed collocation), time_s: 23.539567642001202, jacobian_evaluations: 3490,
    rejected_steps: 121, folds_stepped_over: 5, points: 530, continuation_time_s: 23.53960605499742, start_time_s: 1.42393048699887,
    start: harmonic balance + CVODES cycles, verification_time_s: 38.98085957500007, total_time_s: 63.94439611699636}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.9057465240039164
  wall_time_s: 64.85815362299763
  date: '2026-12-16T15:46:42Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 530
  special_points:
  - kind: fold
    parameter: 11.118741824593942
    frequency_hz: 11.1187418246
    between_points: [401, 402]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 80.24620207820281
    mean_lift_gf: 5.583636196736942
    aero_power_W: 0.23345943836147665
    collocation_multipliers:
    - [0.9999999999522269, 0.0]
    - [0.13359301402860593, 0.0]
    - [0.04932108556913255, 0.0]
    - [4.2996973606602526e-10, 0.0]
    floquet_multipliers:
    - [0.46558713045176725, 0.0]
    - [0.1235253277330748, 0.0]
    - [0.04573795325356527, 0.0]
    - [1.0626968743052925e-09, 0.0]
    periodicity_residual: 0.00512879134062154
  - kind: fold
    parameter: 11.45593200754304
    frequency_hz: 11.4559320075
    between_points: [407, 408]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 73.02528745890486
    mean_lift_gf: 4.91338392225689
    aero_power_W: 0.19847165095785083
    collocation_multipliers:
    - [1.0000000541049847, 0.0]
    - [0.1371443348002502, 0.09961848957315707]
    - [0.1371443348002502, -0.09961848957315707]
    - [7.300294430119435e-10, 0.0]
    floquet_multipliers:
    - [0.6043583708028322, 0.0]
    - [0.12490929666712156, 0.10972329271799763]
    - [0.12490929666712156, -0.10972329271799763]
    - [1.2543932705395105e-09, 0.0]
    periodicity_residual: 0.0031474051455925695
  - kind: fold
    parameter: 11.456592406478627
    frequency_hz: 11.4565924065
    between_points: [408, 409]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.99406960837166
    mean_lift_gf: 4.903922803722396
    aero_power_W: 0.19828191385777366
    collocation_multipliers:
    - [0.9964599002879355, 0.0]
    - [0.15517099157934255, 0.12142720033641269]
    - [0.15517099157934255, -0.12142720033641269]
    - [5.168843263723666e-10, 0.0]
    floquet_multipliers:
    - [0.7691620513251212, 0.0]
    - [0.16844101325489702, 0.1341609868115245]
    - [0.16844101325489702, -0.1341609868115245]
    - [6.054680993588806e-10, 0.0]
    periodicity_residual: 0.000245318338316272
  - kind: fold
    parameter: 11.602424196775937
    frequency_hz: 11.6024241968
    between_points: [416, 417]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.44963178505876
    mean_lift_gf: 4.57513671766394
    aero_power_W: 0.180829471365801
    collocation_multipliers:
    - [1.0000000019969113, 0.0]
    - [0.10940155557148756, 0.0496095987128312]
    - [0.10940155557148756, -0.0496095987128312]
    - [3.4199619510950677e-09, 0.0]
    floquet_multipliers:
    - [0.5045394866736795, 0.0]
    - [0.0954867368369473, 0.02036165340688431]
    - [0.0954867368369473, -0.02036165340688431]
    - [1.1203881259549509e-08, 0.0]
    periodicity_residual: 0.0038826923621011395
  - kind: fold
    parameter: 11.603491148910397
    frequency_hz: 11.6034911489
    between_points: [417, 418]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.38133611945409
    mean_lift_gf: 4.5630040318538745
    aero_power_W: 0.18049452642020072
    collocation_multipliers:
    - [0.9999999999906355, 0.0]
    - [0.11272932485399087, 0.0928271446975778]
    - [0.11272932485399087, -0.0928271446975778]
    - [2.6324030973013277e-09, 0.0]
    floquet_multipliers:
    - [0.5803423957417527, 0.0]
    - [0.10873484303661768, 0.101163555375879]
    - [0.10873484303661768, -0.101163555375879]
    - [4.340664864096113e-09, 0.0]
    periodicity_residual: 0.008284845010518443
  - kind: fold
    parameter: 11.93456943135662
    frequency_hz: 11.9345694314
    between_points: [441, 442]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 61.021492971850826
    mean_lift_gf: 3.768057669188659
    aero_power_W: 0.1411981142631013
    collocation_multipliers:
    - [1.0000000000080398, 0.0]
    - [0.10807932783539295, 0.11933970368252339]
    - [0.10807932783539295, -0.11933970368252339]
    - [2.0444417667762138e-08, 0.0]
    floquet_multipliers:
    - [0.5262042461545808, 0.0]
    - [0.09941938580715355, 0.12529917097667248]
    - [0.09941938580715355, -0.12529917097667248]
    - [3.837706564139792e-08, 0.0]
    periodicity_residual: 0.010845946908162948
  - kind: fold
    parameter: 11.935088801832055
    frequency_hz: 11.9350888018
    between_points: [443, 444]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 60.97296374202067
    mean_lift_gf: 3.7418120064222733
    aero_power_W: 0.14073353062861246
    collocation_multipliers:
    - [1.000000000043146, 0.0]
    - [0.18704502080308238, 0.27211323123944603]
    - [0.18704502080308238, -0.27211323123944603]
    - [5.3145383292714255e-09, 0.0]
    floquet_multipliers:
    - [5.644989302288101, 0.0]
    - [0.151134764272138, 0.19195853408753416]
    - [0.151134764272138, -0.19195853408753416]
    - [1.674369674373277e-09, 0.0]
    periodicity_residual: 0.27253972751165456
  - kind: fold
    parameter: 11.935088801832055
    frequency_hz: 11.9350888018
    between_points: [443, 444]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 60.97296374202067
    mean_lift_gf: 3.7418120064222733
    aero_power_W: 0.14073353062861246
    collocation_multipliers:
    - [1.000000000043146, 0.0]
    - [0.18704502080308238, 0.27211323123944603]
    - [0.18704502080308238, -0.27211323123944603]
    - [5.3145383292714255e-09, 0.0]
    floquet_multipliers:
    - [5.644989302288101, 0.0]
    - [0.151134764272138, 0.19195853408753416]
    - [0.151134764272138, -0.19195853408753416]
    - [1.674369674373277e-09, 0.0]
    periodicity_residual: 0.27253972751165456
  - kind: fold
    parameter: 12.138061455544474
    frequency_hz: 12.1380614555
    between_points: [455, 456]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 56.11533127108163
    mean_lift_gf: 3.329476064529724
    aero_power_W: 0.12057550706185045
    collocation_multipliers:
    - [0.16202002135567045, 0.12785656480876267]
    - [0.16202002135567045, -0.12785656480876267]
    - [0.011246053294687853, 0.0]
    - [3.8948178449770045e-06, 0.0]
    floquet_multipliers:
    - [0.37188143977289456, 0.0]
    - [0.19120979086660272, 0.0]
    - [0.07708188188211462, 0.0]
    - [3.3305451783613323e-07, 0.0]
    periodicity_residual: 0.00039857627982464077
  - kind: fold
    parameter: 12.429705989481352
    frequency_hz: 12.4297059895
    between_points: [467, 468]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.8417596527926
    mean_lift_gf: 2.7762024295861636
    aero_power_W: 0.09657321743921249
    collocation_multipliers:
    - [0.9999999999969746, 0.0]
    - [0.06330082590155055, 0.23174963291539577]
    - [0.06330082590155055, -0.23174963291539577]
    - [1.719763879293092e-07, 0.0]
    floquet_multipliers:
    - [0.8474056105927056, 0.0]
    - [0.061641437550766176, 0.2571357309690937]
    - [0.061641437550766176, -0.2571357309690937]
    - [1.722226153494339e-07, 0.0]
    periodicity_residual: 0.0029734374750704285
  - kind: fold
    parameter: 12.419195802798917
    frequency_hz: 12.4191958028
    between_points: [468, 469]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.99757909085536
    mean_lift_gf: 2.751321481136641
    aero_power_W: 0.0966881606262287
    collocation_multipliers:
    - [0.9999999996689086, 0.0]
    - [0.09317965745361777, 0.4854863704116431]
    - [0.09317965745361777, -0.4854863704116431]
    - [4.768483171418809e-08, 0.0]
    floquet_multipliers:
    - [3.244203023183986, 0.0]
    - [0.12159124760528445, 0.33865969501538906]
    - [0.12159124760528445, -0.33865969501538906]
    - [2.6638682413474136e-08, 0.0]
    periodicity_residual: 0.02112864433365855
  - kind: fold
    parameter: 12.419195802798917
    frequency_hz: 12.4191958028
    between_points: [468, 469]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.99757909085536
    mean_lift_gf: 2.751321481136641
    aero_power_W: 0.0966881606262287
    collocation_multipliers:
    - [0.9999999996689086, 0.0]
    - [0.09317965745361777, 0.4854863704116431]
    - [0.09317965745361777, -0.4854863704116431]
    - [4.768483171418809e-08, 0.0]
    floquet_multipliers:
    - [3.244203023183986, 0.0]
    - [0.12159124760528445, 0.33865969501538906]
    - [0.12159124760528445, -0.33865969501538906]
    - [2.6638682413474136e-08, 0.0]
    periodicity_residual: 0.02112864433365855
  - kind: fold
    parameter: 12.884034394689133
    frequency_hz: 12.8840343947
    between_points: [488, 489]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.049684845872655
    mean_lift_gf: 2.1763409733080383
    aero_power_W: 0.07186735000951827
    collocation_multipliers:
    - [1.0000000000992366, 0.0]
    - [0.03499828583088739, 0.23424082138051483]
    - [0.03499828583088739, -0.23424082138051483]
    - [1.361102913621078e-06, 0.0]
    floquet_multipliers:
    - [0.6183510011682608, 0.0]
    - [0.017329737438374456, 0.2562579049033563]
    - [0.017329737438374456, -0.2562579049033563]
    - [1.850532702099291e-06, 0.0]
    periodicity_residual: 0.0011218153792785736
  - kind: fold
    parameter: 12.856836157230134
    frequency_hz: 12.8568361572
    between_points: [493, 494]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 42.45067378186717
    mean_lift_gf: 2.122802664109027
    aero_power_W: 0.07188714887784134
    collocation_multipliers:
    - [1.0000633035674507, 0.0]
    - [0.24124988228468458, 0.3019077414682721]
    - [0.24124988228468458, -0.3019077414682721]
    - [7.145931707682684e-07, 0.0]
    floquet_multipliers:
    - [0.2943678783964359, 0.47120249238901035]
    - [0.2943678783964359, -0.47120249238901035]
    - [0.3215248378170429, 0.0]
    - [1.058887134276013e-06, 0.0]
    periodicity_residual: 0.000934293994074923
  - kind: fold
    parameter: 12.856836157230134
    frequency_hz: 12.8568361572
    between_points: [493, 494]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.45067378186717
    mean_lift_gf: 2.122802664109027
    aero_power_W: 0.07188714887784134
    collocation_multipliers:
    - [1.0000633035674507, 0.0]
    - [0.24124988228468458, 0.3019077414682721]
    - [0.24124988228468458, -0.3019077414682721]
    - [7.145931707682684e-07, 0.0]
    floquet_multipliers:
    - [0.2943678783964359, 0.47120249238901035]
    - [0.2943678783964359, -0.47120249238901035]
    - [0.3215248378170429, 0.0]
    - [1.058887134276013e-06, 0.0]
    periodicity_residual: 0.000934293994074923
  - kind: fold
    parameter: 13.913644063832331
    frequency_hz: 13.9136440638
    between_points: [519, 520]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.627509925467294
    mean_lift_gf: 1.3795681055406288
    aero_power_W: 0.043051892074599106
    collocation_multipliers:
    - [0.9999999999926392, 0.0]
    - [-0.1813587340183372, 0.34994928525335195]
    - [-0.1813587340183372, -0.34994928525335195]
    - [1.1820654013275137e-05, 0.0]
    floquet_multipliers:
    - [1.071388851600346, 0.0]
    - [-0.16959260592450948, 0.34420965652838387]
    - [-0.16959260592450948, -0.34420965652838387]
    - [1.1511359716719746e-05, 0.0]
    periodicity_residual: 4.656556053212864e-05
  - kind: fold
    parameter: 13.843210107531533
    frequency_hz: 13.8432101075
    between_points: [522, 523]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.31552518897358
    mean_lift_gf: 1.3304773309329159
    aero_power_W: 0.04307750500825205
    collocation_multipliers:
    - [0.9999999997710673, 0.0]
    - [-0.03622018298187164, 0.5664224238009838]
    - [-0.03622018298187164, -0.5664224238009838]
    - [8.287046225612428e-06, 0.0]
    floquet_multipliers:
    - [1.1742014781164163, 0.0]
    - [-0.018429634860368804, 0.5388958100186723]
    - [-0.018429634860368804, -0.5388958100186723]
    - [7.775200073362965e-06, 0.0]
    periodicity_residual: 0.0001448636658121788
  peaks:
    stroke_amplitude: {value_deg: 92.26298796788062, parameter: 9.75009033023557, frequency_hz: 9.750090330234292,
      stable: true}
    mean_lift: {value_gf: 6.128729052431748, parameter: 10.435934883221236, frequency_hz: 10.435934883225723,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875938902753078, -0.0890999122040177, 3.002404883281036, 41.985803898224646]
  metrics:
    stroke_amplitude_deg: 39.76521614302132
    mean_lift_N: 0.0038173266110236937
    mean_lift_gf: 0.389258983549295
    mean_drag_N: 0.004832713876463557
    lift_to_drag: 0.7898929480627778
    lift_coefficient: 1.8319988112955456
    aero_power_W: 0.008048822211391728
    damping_power_W: 0.00010806695224298731
    input_power_W: 0.008156889163653328
    rotation_amplitude_deg: 47.342188815449305
    alpha_midstroke_deg: 43.96774184616594
    flip_phase_deg: 4.057246133810734
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.26574374165895465, 0.0]
    - [0.15804724849119242, 0.0]
    - [8.709903331494939e-05, 0.00010301395773052414]
    - [8.709903331494939e-05, -0.00010301395773052414]
    stable: true
    periodicity_residual: 5.185645564473962e-08
  verification: {status: verified, energy_balance_error: 2.2818183475603208e-12}
  stable: true
  collocation_multipliers:
  - [0.2657695765999175, 0.0]
  - [0.15804856578569235, 0.0]
  - [8.708652595637524e-05, 0.00010303135251301659]
  - [8.708652595637524e-05, -0.00010303135251301659]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.0434398673998135
  frequency_hz: 5.0434398674
  initial_state: [0.6915391608177357, -0.10310854049897059, 3.1109245893209314, 42.61825467266944]
  metrics:
    stroke_amplitude_deg: 40.00653974746088
    mean_lift_N: 0.003939477491591159
    mean_lift_gf: 0.4017149068837124
    mean_drag_N: 0.004894265913713813
    lift_to_drag: 0.8049169295343513
    lift_coefficient: 1.835842926448641
    aero_power_W: 0.008254956201456509
    damping_power_W: 0.00011296201275723996
    input_power_W: 0.008367918214233008
    rotation_amplitude_deg: 47.80116209278146
    alpha_midstroke_deg: 43.53508397839765
    flip_phase_deg: 3.6210813583465473
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2779229060791323, 0.0]
    - [0.16935037656983923, 0.0]
    - [8.392878565410781e-05, 9.709358022227828e-05]
    - [8.392878565410781e-05, -9.709358022227828e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.301626415203492e-12}
  stable: true
  collocation_multipliers:
  - [0.2779229060791323, 0.0]
  - [0.16935037656983923, 0.0]
  - [8.392878565410781e-05, 9.709358022227828e-05]
  - [8.392878565410781e-05, -9.709358022227828e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.100042112151194
  frequency_hz: 5.10004211215
  initial_state: [0.6967594612173273, -0.12131079609431702, 3.256157887710868, 43.40700847309569]
  metrics:
    stroke_amplitude_deg: 40.326291721665356
    mean_lift_N: 0.00410170926864112
    mean_lift_gf: 0.41825794421551904
    mean_drag_N: 0.0049726768056592005
    lift_to_drag: 0.8248493575880765
    lift_coefficient: 1.8397268465099101
    aero_power_W: 0.008526576648895766
    damping_power_W: 0.00011957180530653097
    input_power_W: 0.008646148454222522
    rotation_amplitude_deg: 48.40404452960002
    alpha_midstroke_deg: 42.929769605699626
    flip_phase_deg: 3.071329069449002
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.2634920286941941, 0.0]
    - [0.2060151001353428, 0.0]
    - [7.965590328128048e-05, 9.038357790664298e-05]
    - [7.965590328128048e-05, -9.038357790664298e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.339142325320121e-12}
  stable: true
  collocation_multipliers:
  - [0.2634920286941941, 0.0]
  - [0.2060151001353428, 0.0]
  - [7.965590328128048e-05, 9.038357790664298e-05]
  - [7.965590328128048e-05, -9.038357790664298e-05]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.173842078536664
  frequency_hz: 5.17384207854
  initial_state: [0.7037196926713735, -0.1449222226919471, 3.4513180268570385, 44.38172171112242]
  metrics:
    stroke_amplitude_deg: 40.7531214940356
    mean_lift_N: 0.004318401976210901
    mean_lift_gf: 0.4403544509298181
    mean_drag_N: 0.005071806950258545
    lift_to_drag: 0.8514523558493806
    lift_coefficient: 1.842839623038247
    aero_power_W: 0.008885723252257529
    damping_power_W: 0.00012860010520903027
    input_power_W: 0.009014323357488106
    rotation_amplitude_deg: 49.19835246399568
    alpha_midstroke_deg: 42.156854470081406
    flip_phase_deg: 2.3827242567494746
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.24116634567751172, 0.08146396062936818]
    - [0.24116634567751172, -0.08146396062936818]
    - [7.41048477807848e-05, 8.329243599272164e-05]
    - [7.41048477807848e-05, -8.329243599272164e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3903070081471006e-12}
  stable: true
  collocation_multipliers:
  - [0.24116634567751172, 0.08146396062936818]
  - [0.24116634567751172, -0.08146396062936818]
  - [7.41048477807848e-05, 8.329243599272164e-05]
  - [7.41048477807848e-05, -8.329243599272164e-05]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.270138289504176
  frequency_hz: 5.2701382895
  initial_state: [0.7131052642959581, -0.17547071308388199, 3.714536829446023, 45.57480822025935]
  metrics:
    stroke_amplitude_deg: 41.3289795822611
    mean_lift_N: 0.0046098621356076615
    mean_lift_gf: 0.47007511592721896
    mean_drag_N: 0.005195777593986085
    lift_to_drag: 0.887232382876319
    lift_coefficient: 1.8435168888540794
    aero_power_W: 0.009362556890626128
    damping_power_W: 0.00014111661899517678
    input_power_W: 0.00950367350964507
    rotation_amplitude_deg: 50.24849488897098
    alpha_midstroke_deg: 41.13137469297226
    flip_phase_deg: 1.5259472545087853
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23409075646946426, 0.16035403861752268]
    - [0.23409075646946426, -0.16035403861752268]
    - [6.676120765371216e-05, 7.623999480851619e-05]
    - [6.676120765371216e-05, -7.623999480851619e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5006526514312117e-12}
  stable: true
  collocation_multipliers:
  - [0.23409075646946426, 0.16035403861752268]
  - [0.23409075646946426, -0.16035403861752268]
  - [6.676120765371216e-05, 7.623999480851619e-05]
  - [6.676120765371216e-05, -7.623999480851619e-05]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.395895540213548
  frequency_hz: 5.39589554021
  initial_state: [0.725975140943768, -0.2148492589875126, 4.070635526228763, 47.022910261858414]
  metrics:
    stroke_amplitude_deg: 42.1179618860875
    mean_lift_N: 0.00500520544617168
    mean_lift_gf: 0.5103889142746687
    mean_drag_N: 0.005348302542081522
    lift_to_drag: 0.9358493478612541
    lift_coefficient: 1.838538455159342
    aero_power_W: 0.009998678533648464
    damping_power_W: 0.00015880529019571336
    input_power_W: 0.010157483823872571
    rotation_amplitude_deg: 51.64242770867644
    alpha_midstroke_deg: 39.76163735698371
    flip_phase_deg: 0.46701004857982303
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.19664908364814543, 0.2565139638384154]
    - [0.19664908364814543, -0.2565139638384154]
    - [5.730248772636945e-05, 6.969878741277051e-05]
    - [5.730248772636945e-05, -6.969878741277051e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.79530340542066e-12}
  stable: true
  collocation_multipliers:
  - [0.19664908364814543, 0.2565139638384154]
  - [0.19664908364814543, -0.2565139638384154]
  - [5.730248772636945e-05, 6.969878741277051e-05]
  - [5.730248772636945e-05, -6.969878741277051e-05]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.560267697003546
  frequency_hz: 5.560267697
  initial_state: [0.7440620361361221, -0.26536649814799207, 4.553534198906723, 48.77211899751868]
  metrics:
    stroke_amplitude_deg: 43.22351555412416
    mean_lift_N: 0.0055468606562350895
    mean_lift_gf: 0.5656223742292311
    mean_drag_N: 0.005531213037078486
    lift_to_drag: 1.0028289670008568
    lift_coefficient: 1.8219155857879594
    aero_power_W: 0.010851847859334539
    damping_power_W: 0.0001844268578039196
    input_power_W: 0.01103627471717836
    rotation_amplitude_deg: 53.908980186952085
    alpha_midstroke_deg: 37.92421271175148
    flip_phase_deg: -0.8334385178726513
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10120134749772418, 0.362739404151298]
    - [0.10120134749772418, -0.362739404151298]
    - [4.478539836059924e-05, 6.412629442249093e-05]
    - [4.478539836059924e-05, -6.412629442249093e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.615541513506314e-12}
  stable: true
  collocation_multipliers:
  - [0.10120134749772418, 0.362739404151298]
  - [0.10120134749772418, -0.362739404151298]
  - [4.478539836059924e-05, 6.412629442249093e-05]
  - [4.478539836059924e-05, -6.412629442249093e-05]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 5.775256164373125
  frequency_hz: 5.77525616437
  initial_state: [0.7703980596939356, -0.32979203503761345, 5.2096659652097514, 50.89056697833527]
  metrics:
    stroke_amplitude_deg: 44.82357514509949
    mean_lift_N: 0.006297723025941551
    mean_lift_gf: 0.6421890274397017
    mean_drag_N: 0.005741422646993519
    lift_to_drag: 1.0968924277398977
    lift_coefficient: 1.7829560453083846
    aero_power_W: 0.012002619717890307
    damping_power_W: 0.00022272872320900432
    input_power_W: 0.012225348441141714
    rotation_amplitude_deg: 57.68768513799242
    alpha_midstroke_deg: 35.48620200912084
    flip_phase_deg: -2.4203438954666443
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.08496975547452536, 0.4398065379811439]
    - [-0.08496975547452536, -0.4398065379811439]
    - [2.7601920774550006e-05, 5.922660557988128e-05]
    - [2.7601920774550006e-05, -5.922660557988128e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4684102259991674e-12}
  stable: true
  collocation_multipliers:
  - [-0.08496975547452536, 0.4398065379811439]
  - [-0.08496975547452536, -0.4398065379811439]
  - [2.7601920774550006e-05, 5.922660557988128e-05]
  - [2.7601920774550006e-05, -5.922660557988128e-05]
  arclength: 0.8791419500000001
  newton_iterations: 2
- parameter: 6.05644570584708
  frequency_hz: 6.05644570585
  initial_state: [0.8107092298584698, -0.4114544489808065, 6.105149670262496, 53.486196160078414]
  metrics:
    stroke_amplitude_deg: 47.24919264390479
    mean_lift_N: 0.007352914915844812
    mean_lift_gf: 0.7497886552334193
    mean_drag_N: 0.005966386094675823
    lift_to_drag: 1.2323900597727449
    lift_coefficient: 1.703521703987808
    aero_power_W: 0.01356632604022203
    damping_power_W: 0.0002823694031931202
    input_power_W: 0.013848695443425827
    rotation_amplitude_deg: 62.49172081422561
    alpha_midstroke_deg: 32.25392062807531
    flip_phase_deg: -4.3422546971838365
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.3646705087080502, 0.39459283805210216]
    - [-0.3646705087080502, -0.39459283805210216]
    - [5.262709800983538e-07, 5.1508089326551e-05]
    - [5.262709800983538e-07, -5.1508089326551e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.708933874338054e-13}
  stable: true
  collocation_multipliers:
  - [-0.3646705087080502, 0.39459283805210216]
  - [-0.3646705087080502, -0.39459283805210216]
  - [5.262709800983538e-07, 5.1508089326551e-05]
  - [5.262709800983538e-07, -5.1508089326551e-05]
  arclength: 1.1928845350000001
  newton_iterations: 2
- parameter: 6.1480519817407755
  frequency_hz: 6.14805198174
  initial_state: [0.8256317509040088, -0.437692720296771, 6.411478079859401, 54.29559494062717]
  metrics:
    stroke_amplitude_deg: 48.141755131288996
    mean_lift_N: 0.007716692315475891
    mean_lift_gf: 0.7868836264652955
    mean_drag_N: 0.00603073277266885
    lift_to_drag: 1.2795613081129664
    lift_coefficient: 1.6711862533226527
    aero_power_W: 0.014098497765037209
    damping_power_W: 0.0003045926240636281
    input_power_W: 0.014403090389156355
    rotation_amplitude_deg: 64.02158331225358
    alpha_midstroke_deg: 31.191388374232524
    flip_phase_deg: -4.937240817477895
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.4403011877727303, 0.33188859589105135]
    - [-0.4403011877727303, -0.33188859589105135]
    - [-2.025231904140433e-05, 4.4232981068061275e-05]
    - [-2.025231904140433e-05, -4.4232981068061275e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.85460698054673e-12}
  stable: true
  collocation_multipliers:
  - [-0.4403011877727303, 0.33188859589105135]
  - [-0.4403011877727303, -0.33188859589105135]
  - [-2.025231904140433e-05, 4.4232981068061275e-05]
  - [-2.025231904140433e-05, -4.4232981068061275e-05]
  arclength: 1.294850875125
  newton_iterations: 2
- parameter: 6.206233126669723
  frequency_hz: 6.20623312667
  initial_state: [0.8365874087365455, -0.45770801383519744, 6.701338568193139, 54.671733853615855]
  metrics:
    stroke_amplitude_deg: 48.813680627576474
    mean_lift_N: 0.007986662320078088
    mean_lift_gf: 0.8144129055363541
    mean_drag_N: 0.0061218257237147505
    lift_to_drag: 1.304620987353385
    lift_coefficient: 1.650967837552307
    aero_power_W: 0.014578957756786318
    damping_power_W: 0.0003219822672903141
    input_power_W: 0.01490094003476494
    rotation_amplitude_deg: 65.0041240301596
    alpha_midstroke_deg: 30.409489123911403
    flip_phase_deg: -5.323532258581268
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.042300257944491035, 0.1114715765477785]
    - [0.042300257944491035, -0.1114715765477785]
    - [0.11262066587206697, 0.0]
    - [4.002795411919304e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.172909110763562e-10}
  stable: true
  collocation_multipliers:
  - [0.042300257944491035, 0.1114715765477785]
  - [0.042300257944491035, -0.1114715765477785]
  - [0.11262066587206697, 0.0]
  - [4.002795411919304e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 6
- parameter: 6.223442282908683
  frequency_hz: 6.22344228291
  initial_state: [0.8420922051597637, -0.4696678299463974, 6.94490224382909, 54.549885572539345]
  metrics:
    stroke_amplitude_deg: 49.176514674541565
    mean_lift_N: 0.00812988662605145
    mean_lift_gf: 0.8290177202257091
    mean_drag_N: 0.006248306847937422
    lift_to_drag: 1.3011343430957045
    lift_coefficient: 1.6467218087550175
    aero_power_W: 0.014975194273157993
    damping_power_W: 0.0003325505095255304
    input_power_W: 0.015307748770066803
    rotation_amplitude_deg: 65.14472405283699
    alpha_midstroke_deg: 29.623043816671252
    flip_phase_deg: -5.479576759392701
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [-0.2160849415838708, 0.07608197035089682]
    - [-0.2160849415838708, -0.07608197035089682]
    - [0.00785131699250034, 0.0]
    - [1.3349071233366217e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.60481363997122e-07}
  stable: true
  collocation_multipliers:
  - [-0.2160849415838708, 0.07608197035089682]
  - [-0.2160849415838708, -0.07608197035089682]
  - [0.00785131699250034, 0.0]
  - [1.3349071233366217e-06, 0.0]
  arclength: 1.4274071172875
  newton_iterations: 7
- parameter: 6.229574240925521
  frequency_hz: 6.22957424093
  initial_state: [0.8437517847923964, -0.4728530568405787, 7.00338241417399, 54.54342481997655]
  metrics:
    stroke_amplitude_deg: 49.28216690202451
    mean_lift_N: 0.008170530735358943
    mean_lift_gf: 0.8331622659479988
    mean_drag_N: 0.006276906415139524
    lift_to_drag: 1.3016811459307582
    lift_coefficient: 1.644623596196224
    aero_power_W: 0.01507437367522678
    damping_power_W: 0.00033552740290441975
    input_power_W: 0.015409903065221957
    rotation_amplitude_deg: 65.17034624190615
    alpha_midstroke_deg: 29.37339768665938
    flip_phase_deg: -5.530105179676208
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.24697905859979846, 0.06178710012678209]
    - [-0.24697905859979846, -0.06178710012678209]
    - [0.004964481214170148, 0.0]
    - [1.6501275611618854e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2894894599238495e-07}
  stable: true
  collocation_multipliers:
  - [-0.24697905859979846, 0.06178710012678209]
  - [-0.24697905859979846, -0.06178710012678209]
  - [0.004964481214170148, 0.0]
  - [1.6501275611618854e-06, 0.0]
  arclength: 1.447290553611875
  newton_iterations: 4
- parameter: 6.238361930439237
  frequency_hz: 6.23836193044
  initial_state: [0.8460449969456785, -0.47712518625962197, 7.0796408454086865, 54.54265864557702]
  metrics:
    stroke_amplitude_deg: 49.42702715186445
    mean_lift_N: 0.008226006610111292
    mean_lift_gf: 0.8388192308394092
    mean_drag_N: 0.006313299020063993
    lift_to_drag: 1.302964834069892
    lift_coefficient: 1.6414645579760065
    aero_power_W: 0.015205220506612788
    damping_power_W: 0.00033957107177327265
    input_power_W: 0.015544789632630474
    rotation_amplitude_deg: 65.20127546845053
    alpha_midstroke_deg: 29.049282808507698
    flip_phase_deg: -5.600949099166305
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.29464805774301517, 0.04392119964271205]
    - [-0.29464805774301517, -0.04392119964271205]
    - [0.002497606235317161, 0.0]
    - [2.282988000563171e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.25170917916938e-07}
  stable: true
  collocation_multipliers:
  - [-0.29464805774301517, 0.04392119964271205]
  - [-0.29464805774301517, -0.04392119964271205]
  - [0.002497606235317161, 0.0]
  - [2.282988000563171e-06, 0.0]
  arclength: 1.4731390208335624
  newton_iterations: 4
- parameter: 6.250935763510374
  frequency_hz: 6.25093576351
  initial_state: [0.8492195494127226, -0.4828823157359779, 7.1797147153205465, 54.549704833979796]
  metrics:
    stroke_amplitude_deg: 49.62619119335996
    mean_lift_N: 0.008302053353662058
    mean_lift_gf: 0.8465738405736982
    mean_drag_N: 0.006359702919861999
    lift_to_drag: 1.305415277769328
    lift_coefficient: 1.636764249179789
    aero_power_W: 0.015378926392639224
    damping_power_W: 0.00034507885480419945
    input_power_W: 0.01572397874295697
    rotation_amplitude_deg: 65.23990147332519
    alpha_midstroke_deg: 28.624125165859986
    flip_phase_deg: -5.700335128326008
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.3225148804586925, 0.031340508721774255]
    - [-0.3225148804586925, -0.031340508721774255]
    - [0.0014934396094448844, 0.0]
    - [3.0299095462658067e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6856094050505786e-06}
  stable: true
  collocation_multipliers:
  - [-0.3225148804586925, 0.031340508721774255]
  - [-0.3225148804586925, -0.031340508721774255]
  - [0.0014934396094448844, 0.0]
  - [3.0299095462658067e-06, 0.0]
  arclength: 1.506742028221756
  newton_iterations: 4
- parameter: 6.269064276560245
  frequency_hz: 6.26906427656
  initial_state: [0.8536497068583979, -0.49075403484010194, 7.313383861152047, 54.563305380575294]
  metrics:
    stroke_amplitude_deg: 49.90265066307539
    mean_lift_N: 0.008407711921374824
    mean_lift_gf: 0.8573480160273715
    mean_drag_N: 0.006419531316032645
    lift_to_drag: 1.3097080623902775
    lift_coefficient: 1.6298127822578583
    aero_power_W: 0.015613380715076734
    damping_power_W: 0.0003526395618107162
    input_power_W: 0.015965999513372357
    rotation_amplitude_deg: 65.28658072291785
    alpha_midstroke_deg: 28.010992500333025
    flip_phase_deg: -5.841053153486085
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.36233627070768126, 0.01888266108034453]
    - [-0.36233627070768126, -0.01888266108034453]
    - [0.0006971752721740734, 0.0]
    - [4.7979863296364245e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3004832598023401e-06}
  stable: true
  collocation_multipliers:
  - [-0.36233627070768126, 0.01888266108034453]
  - [-0.36233627070768126, -0.01888266108034453]
  - [0.0006971752721740734, 0.0]
  - [4.7979863296364245e-06, 0.0]
  arclength: 1.550425937826408
  newton_iterations: 4
- parameter: 6.295350990695134
  frequency_hz: 6.2953509907
  initial_state: [0.8598060657629948, -0.5018122424869027, 7.499159515058988, 54.550587963828995]
  metrics:
    stroke_amplitude_deg: 50.287006355820054
    mean_lift_N: 0.008557013432572013
    mean_lift_gf: 0.8725725331863596
    mean_drag_N: 0.006499382232874013
    lift_to_drag: 1.3165887350478416
    lift_coefficient: 1.6198817878644916
    aero_power_W: 0.015941161220750014
    damping_power_W: 0.0003630148620207949
    input_power_W: 0.016304172673249146
    rotation_amplitude_deg: 65.34528121297863
    alpha_midstroke_deg: 27.183720325178808
    flip_phase_deg: -6.043454875424229
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [-0.3688444090327119, 0.0023059537856732508]
    - [-0.3688444090327119, -0.0023059537856732508]
    - [0.00028367759461984357, 0.0]
    - [1.0302637960464462e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0911957518062372e-07}
  stable: true
  collocation_multipliers:
  - [-0.3688444090327119, 0.0023059537856732508]
  - [-0.3688444090327119, -0.0023059537856732508]
  - [0.00028367759461984357, 0.0]
  - [1.0302637960464462e-05, 0.0]
  arclength: 1.6072150203124556
  newton_iterations: 4
- parameter: 6.313239577403008
  frequency_hz: 6.3132395774
  initial_state: [0.8636165469789681, -0.5096394701408418, 7.633021330129492, 54.44682566439951]
  metrics:
    stroke_amplitude_deg: 50.52999844778003
    mean_lift_N: 0.008658345218182126
    mean_lift_gf: 0.8829054996540232
    mean_drag_N: 0.006555286964698753
    lift_to_drag: 1.3208186407107227
    lift_coefficient: 1.6141517383327644
    aero_power_W: 0.016174886087836744
    damping_power_W: 0.0003694775766529322
    input_power_W: 0.016544326516911075
    rotation_amplitude_deg: 65.38022482394292
    alpha_midstroke_deg: 26.650439301252497
    flip_phase_deg: -6.186125203673872
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.31547762320236705, 0.03850607800684055]
    - [-0.31547762320236705, -0.03850607800684055]
    - [-2.4476664751222686e-05, 5.5676495208606306e-05]
    - [-2.4476664751222686e-05, -5.5676495208606306e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.245336403628709e-06}
  stable: true
  collocation_multipliers:
  - [-0.31547762320236705, 0.03850607800684055]
  - [-0.31547762320236705, -0.03850607800684055]
  - [-2.4476664751222686e-05, 5.5676495208606306e-05]
  - [-2.4476664751222686e-05, -5.5676495208606306e-05]
  arclength: 1.6441279239283864
  newton_iterations: 3
- parameter: 6.326154148630652
  frequency_hz: 6.32615414863
  initial_state: [0.8656346419717008, -0.5167079110627559, 7.757237098893277, 54.181630830910095]
  metrics:
    stroke_amplitude_deg: 50.67293617328762
    mean_lift_N: 0.00873425443481319
    mean_lift_gf: 0.890646085545338
    mean_drag_N: 0.00660623816462874
    lift_to_drag: 1.322122245240615
    lift_coefficient: 1.612526018376652
    aero_power_W: 0.0163811420145765
    damping_power_W: 0.0003732509796912859
    input_power_W: 0.016754491131490436
    rotation_amplitude_deg: 65.4022979477525
    alpha_midstroke_deg: 26.29133456321789
    flip_phase_deg: -6.308120661061356
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.12589070729859198, 0.11667971573450175]
    - [-0.12589070729859198, -0.11667971573450175]
    - [0.004084307050168541, 0.0]
    - [2.99169971043359e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.857368145610228e-06}
  stable: true
  collocation_multipliers:
  - [-0.12589070729859198, 0.11667971573450175]
  - [-0.12589070729859198, -0.11667971573450175]
  - [0.004084307050168541, 0.0]
  - [2.99169971043359e-06, 0.0]
  arclength: 1.6681213112787414
  newton_iterations: 4
- parameter: 6.329307115661461
  frequency_hz: 6.32930711566
  initial_state: [0.8659310243522033, -0.5190268876235287, 7.797627277486528, 54.068777991118225]
  metrics:
    stroke_amplitude_deg: 50.69986248287413
    mean_lift_N: 0.008754165847798916
    mean_lift_gf: 0.8926764846098225
    mean_drag_N: 0.0066225937299413135
    lift_to_drag: 1.3218636390483356
    lift_coefficient: 1.6128777091454167
    aero_power_W: 0.016444591358660977
    damping_power_W: 0.0003740186089444635
    input_power_W: 0.01681870261527657
    rotation_amplitude_deg: 65.40784815509005
    alpha_midstroke_deg: 26.201481969580545
    flip_phase_deg: -6.34533379486941
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.07312990945896092, 0.1263791405126446]
    - [-0.07312990945896092, -0.1263791405126446]
    - [0.012986721516371098, 0.0]
    - [1.2865325022148845e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.508609864212308e-06}
  stable: true
  collocation_multipliers:
  - [-0.07312990945896092, 0.1263791405126446]
  - [-0.07312990945896092, -0.1263791405126446]
  - [0.012986721516371098, 0.0]
  - [1.2865325022148845e-06, 0.0]
  arclength: 1.6759191621676068
  newton_iterations: 3
- parameter: 6.332918037669821
  frequency_hz: 6.33291803767
  initial_state: [0.8662133758759046, -0.5220113792905415, 7.848477024594076, 53.9314815445351]
  metrics:
    stroke_amplitude_deg: 50.72882531448266
    mean_lift_N: 0.008777787217666354
    mean_lift_gf: 0.89508519399248
    mean_drag_N: 0.006642905493366328
    lift_to_drag: 1.321377705347749
    lift_coefficient: 1.6135419975455212
    aero_power_W: 0.016522488904805316
    damping_power_W: 0.00037491281107898786
    input_power_W: 0.01689751505231282
    rotation_amplitude_deg: 65.4140524492111
    alpha_midstroke_deg: 26.101849075099715
    flip_phase_deg: -6.391603934960319
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [-0.06086567526694091, 0.12537239845671513]
    - [-0.06086567526694091, -0.12537239845671513]
    - [0.02177332930337123, 0.0]
    - [8.348473078192136e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.7072837730595655e-06}
  stable: true
  collocation_multipliers:
  - [-0.06086567526694091, 0.12537239845671513]
  - [-0.06086567526694091, -0.12537239845671513]
  - [0.02177332930337123, 0.0]
  - [8.348473078192136e-07, 0.0]
  arclength: 1.6860563683231318
  newton_iterations: 4
- parameter: 6.337392655306695
  frequency_hz: 6.33739265531
  initial_state: [0.8665948799516381, -0.5259282649855523, 7.913641454744284, 53.77911898972552]
  metrics:
    stroke_amplitude_deg: 50.76708023007971
    mean_lift_N: 0.0088078286875473
    mean_lift_gf: 0.8981485713824089
    mean_drag_N: 0.00666856939047237
    lift_to_drag: 1.3207973362519656
    lift_coefficient: 1.6143430366526252
    aero_power_W: 0.016620617464174803
    damping_power_W: 0.000376175958659613
    input_power_W: 0.016996918945272547
    rotation_amplitude_deg: 65.42217787888399
    alpha_midstroke_deg: 25.98050701717728
    flip_phase_deg: -6.450541083986078
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.08946094321180478, 0.11447398131740737]
    - [-0.08946094321180478, -0.11447398131740737]
    - [0.020197856619849276, 0.0]
    - [8.197584678658042e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.3850112797022e-06}
  stable: true
  collocation_multipliers:
  - [-0.08946094321180478, 0.11447398131740737]
  - [-0.08946094321180478, -0.11447398131740737]
  - [0.020197856619849276, 0.0]
  - [8.197584678658042e-07, 0.0]
  arclength: 1.6992347363253142
  newton_iterations: 6
- parameter: 6.341840335277288
  frequency_hz: 6.34184033528
  initial_state: [0.8670650686981236, -0.5298187606916072, 7.977342882217104, 53.65799761179603]
  metrics:
    stroke_amplitude_deg: 50.80982729406699
    mean_lift_N: 0.008838047911655211
    mean_lift_gf: 0.9012300746590539
    mean_drag_N: 0.006693371636630583
    lift_to_drag: 1.3204179285799003
    lift_coefficient: 1.614889748460469
    aero_power_W: 0.016715871500627144
    damping_power_W: 0.0003776239850853589
    input_power_W: 0.017093582168615246
    rotation_amplitude_deg: 65.43089239445376
    alpha_midstroke_deg: 25.832550959677164
    flip_phase_deg: -6.50778816630377
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.11779519940351768, 0.10015277184745563]
    - [-0.11779519940351768, -0.10015277184745563]
    - [0.015263502848098935, 0.0]
    - [9.485914689051652e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.07107883463183e-06}
  stable: true
  collocation_multipliers:
  - [-0.11779519940351768, 0.10015277184745563]
  - [-0.11779519940351768, -0.10015277184745563]
  - [0.015263502848098935, 0.0]
  - [9.485914689051652e-07, 0.0]
  arclength: 1.7124131043274966
  newton_iterations: 5
- parameter: 6.347756750033778
  frequency_hz: 6.34775675003
  initial_state: [0.8678158817418051, -0.5348698749652356, 8.059408313883834, 53.53516371642476]
  metrics:
    stroke_amplitude_deg: 50.872856306824275
    mean_lift_N: 0.008878469467607758
    mean_lift_gf: 0.9053519262549146
    mean_drag_N: 0.0067250280680722216
    lift_to_drag: 1.3202129980333057
    lift_coefficient: 1.6152430473076964
    aero_power_W: 0.016838359022445758
    damping_power_W: 0.0003797720680560881
    input_power_W: 0.017218079561959178
    rotation_amplitude_deg: 65.44254359869763
    alpha_midstroke_deg: 25.669677694545296
    flip_phase_deg: -6.580756083145308
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.15405226397638638, 0.07644609987650841]
    - [-0.15405226397638638, -0.07644609987650841]
    - [0.009637624581795703, 0.0]
    - [1.1818844021342115e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9926997655333517e-06}
  stable: true
  collocation_multipliers:
  - [-0.15405226397638638, 0.07644609987650841]
  - [-0.15405226397638638, -0.07644609987650841]
  - [0.009637624581795703, 0.0]
  - [1.1818844021342115e-06, 0.0]
  arclength: 1.729544982730334
  newton_iterations: 6
- parameter: 6.35367910381293
  frequency_hz: 6.35367910381
  initial_state: [0.8686746831125929, -0.5397196833940457, 8.137875700744932, 53.446015793632135]
  metrics:
    stroke_amplitude_deg: 50.94086361761798
    mean_lift_N: 0.008918799510048913
    mean_lift_gf: 0.9094644460696479
    mean_drag_N: 0.006754911038890574
    lift_to_drag: 1.3203430006257693
    lift_coefficient: 1.6152353551384893
    aero_power_W: 0.016955441257119775
    damping_power_W: 0.0003820660465027825
    input_power_W: 0.01733739638146208
    rotation_amplitude_deg: 65.45281662233776
    alpha_midstroke_deg: 25.505172255869056
    flip_phase_deg: -6.6498544487684175
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.19964333839393, 0.04159890377694104]
    - [-0.19964333839393, -0.04159890377694104]
    - [0.0052796977318141005, 0.0]
    - [1.5042607133754394e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.397855712492774e-06}
  stable: true
  collocation_multipliers:
  - [-0.19964333839393, 0.04159890377694104]
  - [-0.19964333839393, -0.04159890377694104]
  - [0.0052796977318141005, 0.0]
  - [1.5042607133754394e-06, 0.0]
  arclength: 1.7466768611331713
  newton_iterations: 5
- parameter: 6.361684371809082
  frequency_hz: 6.36168437181
  initial_state: [0.8699542664022877, -0.5459803827921503, 8.2392394174473, 53.362692471119786]
  metrics:
    stroke_amplitude_deg: 51.03807266641557
    mean_lift_N: 0.008973048016102787
    mean_lift_gf: 0.9149962541849446
    mean_drag_N: 0.0067929610468180105
    lift_to_drag: 1.3209332357802908
    lift_coefficient: 1.6148039184196998
    aero_power_W: 0.017106814619135255
    damping_power_W: 0.00038530119496312876
    input_power_W: 0.01749206261413435
    rotation_amplitude_deg: 65.46869878038166
    alpha_midstroke_deg: 25.29117894489494
    flip_phase_deg: -6.7378408486017305
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21231425452422936, 0.02970032377530882]
    - [-0.21231425452422936, -0.02970032377530882]
    - [0.003662343218476694, 0.0]
    - [1.919646619358088e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.041377406829285e-06}
  stable: true
  collocation_multipliers:
  - [-0.21231425452422936, 0.02970032377530882]
  - [-0.21231425452422936, -0.02970032377530882]
  - [0.003662343218476694, 0.0]
  - [1.919646619358088e-06, 0.0]
  arclength: 1.7689483030568598
  newton_iterations: 5
- parameter: 6.372667359876334
  frequency_hz: 6.37266735988
  initial_state: [0.8718662873601414, -0.5541546399085535, 8.372650971149545, 53.29361940703641]
  metrics:
    stroke_amplitude_deg: 51.1785672540778
    mean_lift_N: 0.00904738203315774
    mean_lift_gf: 0.922576214421616
    mean_drag_N: 0.006842360550751773
    lift_to_drag: 1.3222603465647103
    lift_coefficient: 1.6136775368352771
    aero_power_W: 0.017306558530383834
    damping_power_W: 0.00038991559636170303
    input_power_W: 0.017696607461081218
    rotation_amplitude_deg: 65.48818762622356
    alpha_midstroke_deg: 25.120920391515735
    flip_phase_deg: -6.850660638468511
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.26962502402196686, 0.01988700289886941]
    - [-0.26962502402196686, -0.01988700289886941]
    - [0.0014057753786715392, 0.0]
    - [3.0087325462694816e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.534457436230213e-06}
  stable: true
  collocation_multipliers:
  - [-0.26962502402196686, 0.01988700289886941]
  - [-0.26962502402196686, -0.01988700289886941]
  - [0.0014057753786715392, 0.0]
  - [3.0087325462694816e-06, 0.0]
  arclength: 1.7979011775576548
  newton_iterations: 6
- parameter: 6.383262087394174
  frequency_hz: 6.38326208739
  initial_state: [0.8738391992000162, -0.5617630846627872, 8.49901030212304, 53.2565833217785]
  metrics:
    stroke_amplitude_deg: 51.320630905235504
    mean_lift_N: 0.00911973331667647
    mean_lift_gf: 0.9299539921049971
    mean_drag_N: 0.006888868647825399
    lift_to_drag: 1.323836145366959
    lift_coefficient: 1.612224007356081
    aero_power_W: 0.017496676432043085
    damping_power_W: 0.00039457181379449764
    input_power_W: 0.017891241739983032
    rotation_amplitude_deg: 65.50707345078902
    alpha_midstroke_deg: 25.05905021015257
    flip_phase_deg: -6.9531745611552305
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.2318944783561246, 0.0072023876676702596]
    - [-0.2318944783561246, -0.0072023876676702596]
    - [0.0017131033076335119, 0.0]
    - [3.237743445710341e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6363348306629845e-07}
  stable: true
  collocation_multipliers:
  - [-0.2318944783561246, 0.0072023876676702596]
  - [-0.2318944783561246, -0.0072023876676702596]
  - [0.0017131033076335119, 0.0]
  - [3.237743445710341e-06, 0.0]
  arclength: 1.8268540520584498
  newton_iterations: 4
- parameter: 6.398177509006651
  frequency_hz: 6.39817750901
  initial_state: [0.8767717723477293, -0.5719208432486446, 8.671053944640583, 53.24201915736232]
  metrics:
    stroke_amplitude_deg: 51.52764324504601
    mean_lift_N: 0.00922165627990543
    mean_lift_gf: 0.9403472419129295
    mean_drag_N: 0.00695132730724452
    lift_to_drag: 1.3266036646403951
    lift_coefficient: 1.609638583083729
    aero_power_W: 0.017756866827612027
    damping_power_W: 0.00040125546782863975
    input_power_W: 0.018157985579202354
    rotation_amplitude_deg: 65.5346633605657
    alpha_midstroke_deg: 25.018109386256775
    flip_phase_deg: -7.087323803278121
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.2889285696762103, 0.045029082616578835]
    - [-0.2889285696762103, -0.045029082616578835]
    - [0.000582979445828681, 0.0]
    - [5.7081848471213294e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.529262412745556e-06}
  stable: true
  collocation_multipliers:
  - [-0.2889285696762103, 0.045029082616578835]
  - [-0.2889285696762103, -0.045029082616578835]
  - [0.000582979445828681, 0.0]
  - [5.7081848471213294e-06, 0.0]
  arclength: 1.8644927889094833
  newton_iterations: 5
- parameter: 6.406726187507001
  frequency_hz: 6.40672618751
  initial_state: [0.8785117322766447, -0.5773898772649984, 8.765060579090754, 53.250952319033125]
  metrics:
    stroke_amplitude_deg: 51.648337709035765
    mean_lift_N: 0.009279500723602577
    mean_lift_gf: 0.9462457336197965
    mean_drag_N: 0.006984697896981498
    lift_to_drag: 1.3285471842114744
    lift_coefficient: 1.607874536841876
    aero_power_W: 0.017899457444327464
    damping_power_W: 0.00040504432615005647
    input_power_W: 0.018304761245127834
    rotation_amplitude_deg: 65.54832125869163
    alpha_midstroke_deg: 24.987823770471994
    flip_phase_deg: -7.158919826664507
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.2979639381692367, 0.055819865086200134]
    - [-0.2979639381692367, -0.055819865086200134]
    - [0.0004168822164549476, 0.0]
    - [7.1850518495495916e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4175254560191037e-05}
  stable: true
  collocation_multipliers:
  - [-0.2979639381692367, 0.055819865086200134]
  - [-0.2979639381692367, -0.055819865086200134]
  - [0.0004168822164549476, 0.0]
  - [7.1850518495495916e-06, 0.0]
  arclength: 1.8889579678626551
  newton_iterations: 4
- parameter: 6.418161751610526
  frequency_hz: 6.41816175161
  initial_state: [0.8809114463730889, -0.5846498106917968, 8.893039952869437, 53.26685686626434]
  metrics:
    stroke_amplitude_deg: 51.814462538199095
    mean_lift_N: 0.009358312729088538
    mean_lift_gf: 0.9542823215969305
    mean_drag_N: 0.007030458880372521
    lift_to_drag: 1.3311098021232821
    lift_coefficient: 1.605413141754501
    aero_power_W: 0.018094921723777524
    damping_power_W: 0.0004103178014729726
    input_power_W: 0.01850518675538876
    rotation_amplitude_deg: 65.56789261822895
    alpha_midstroke_deg: 24.985205773776812
    flip_phase_deg: -7.251671959944949
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.2736745072005017, 0.036798101961400105]
    - [-0.2736745072005017, -0.036798101961400105]
    - [0.0004702248102510553, 0.0]
    - [7.376774962720537e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.851625462404709e-06}
  stable: true
  collocation_multipliers:
  - [-0.2736745072005017, 0.036798101961400105]
  - [-0.2736745072005017, -0.036798101961400105]
  - [0.0004702248102510553, 0.0]
  - [7.376774962720537e-06, 0.0]
  arclength: 1.9207627005017784
  newton_iterations: 4
- parameter: 6.434342731742945
  frequency_hz: 6.43434273174
  initial_state: [0.8844045616433783, -0.5943286558672772, 9.067429314148075, 53.30975679340664]
  metrics:
    stroke_amplitude_deg: 52.05313652945912
    mean_lift_N: 0.00946923332352586
    mean_lift_gf: 0.965593074447019
    mean_drag_N: 0.007091593544949985
    lift_to_drag: 1.335275811212985
    lift_coefficient: 1.6014935765102403
    aero_power_W: 0.018362519672054357
    damping_power_W: 0.0004177048984158368
    input_power_W: 0.01878040854197104
    rotation_amplitude_deg: 65.59365141297597
    alpha_midstroke_deg: 24.961522993091496
    flip_phase_deg: -7.37414838353187
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [-0.32655904843555, 0.09382862524449045]
    - [-0.32655904843555, -0.09382862524449045]
    - [0.00010738498633086262, 0.0]
    - [2.0048508452668015e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.795926453573895e-06}
  stable: true
  collocation_multipliers:
  - [-0.32655904843555, 0.09382862524449045]
  - [-0.32655904843555, -0.09382862524449045]
  - [0.00010738498633086262, 0.0]
  - [2.0048508452668015e-05, 0.0]
  arclength: 1.9621088529326387
  newton_iterations: 4
- parameter: 6.457616848564061
  frequency_hz: 6.45761684856
  initial_state: [0.8896282513921551, -0.6076369518165508, 9.317385009040011, 53.382615505174314]
  metrics:
    stroke_amplitude_deg: 52.40738908148096
    mean_lift_N: 0.009630886916082295
    mean_lift_gf: 0.9820771533686116
    mean_drag_N: 0.007178730559588053
    lift_to_drag: 1.3415863481906412
    lift_coefficient: 1.5953253280873605
    aero_power_W: 0.018750081831135353
    damping_power_W: 0.0004285890407512335
    input_power_W: 0.01917818110260118
    rotation_amplitude_deg: 65.63153038829537
    alpha_midstroke_deg: 24.947077530115678
    flip_phase_deg: -7.5382469699892445
    flip_duration: 0.2225
    floquet_multipliers:
    - [-0.2980951154622965, 0.07046461547119827]
    - [-0.2980951154622965, -0.07046461547119827]
    - [0.00013261660890999727, 0.0]
    - [1.849269476287916e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5537838170707722e-05}
  stable: true
  collocation_multipliers:
  - [-0.2980951154622965, 0.07046461547119827]
  - [-0.2980951154622965, -0.07046461547119827]
  - [0.00013261660890999727, 0.0]
  - [1.849269476287916e-05, 0.0]
  arclength: 2.015858851092757
  newton_iterations: 5
- parameter: 6.470470238352634
  frequency_hz: 6.47047023835
  initial_state: [0.892572521032603, -0.6144001414043943, 9.447869591385182, 53.4350075141572]
  metrics:
    stroke_amplitude_deg: 52.604219959654195
    mean_lift_N: 0.00971895280940703
    mean_lift_gf: 0.9910573752919734
    mean_drag_N: 0.007222673109135184
    lift_to_drag: 1.345617150679929
    lift_coefficient: 1.5915459673590011
    aero_power_W: 0.018953282311928825
    damping_power_W: 0.0004343866884488023
    input_power_W: 0.01938804439983122
    rotation_amplitude_deg: 65.64954851018953
    alpha_midstroke_deg: 24.955994876458863
    flip_phase_deg: -7.621721169726772
    flip_duration: 0.21950000000000003
    floquet_multipliers:
    - [-0.3195393812663747, 0.09621720384934185]
    - [-0.3195393812663747, -0.09621720384934185]
    - [3.820170987852533e-05, 2.288133878688402e-05]
    - [3.820170987852533e-05, -2.288133878688402e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9362419739270083e-05}
  stable: true
  collocation_multipliers:
  - [-0.3195393812663747, 0.09621720384934185]
  - [-0.3195393812663747, -0.09621720384934185]
  - [3.820170987852533e-05, 2.288133878688402e-05]
  - [3.820170987852533e-05, -2.288133878688402e-05]
  arclength: 2.050796349896834
  newton_iterations: 4
- parameter: 6.4881597234874
  frequency_hz: 6.48815972349
  initial_state: [0.896722953668661, -0.6235529156135762, 9.63081219156345, 53.499638011124105]
  metrics:
    stroke_amplitude_deg: 52.88160399883689
    mean_lift_N: 0.009842322568161503
    mean_lift_gf: 1.0036375896112844
    mean_drag_N: 0.007284676710705749
    lift_to_drag: 1.3510994322777525
    lift_coefficient: 1.5861996907028955
    aero_power_W: 0.019240786129610842
    damping_power_W: 0.0004425999456152847
    input_power_W: 0.01968373007831719
    rotation_amplitude_deg: 65.67654320474016
    alpha_midstroke_deg: 24.951099334769737
    flip_phase_deg: -7.732354545664317
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.3090308436215612, 0.08899006267701427]
    - [-0.3090308436215612, -0.08899006267701427]
    - [3.108509532934503e-05, 3.211863469909663e-05]
    - [3.108509532934503e-05, -3.211863469909663e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.747651942461616e-05}
  stable: true
  collocation_multipliers:
  - [-0.3090308436215612, 0.08899006267701427]
  - [-0.3090308436215612, -0.08899006267701427]
  - [3.108509532934503e-05, 3.211863469909663e-05]
  - [3.108509532934503e-05, -3.211863469909663e-05]
  arclength: 2.096215098342134
  newton_iterations: 4
- parameter: 6.513728882461058
  frequency_hz: 6.51372888246
  initial_state: [0.9028789171936873, -0.636129445576509, 9.893451581525161, 53.584718849136756]
  metrics:
    stroke_amplitude_deg: 53.290886764354916
    mean_lift_N: 0.01002220471260015
    mean_lift_gf: 1.0219804635222172
    mean_drag_N: 0.0073728762157632315
    lift_to_drag: 1.3593344604338597
    lift_coefficient: 1.5780130488518134
    aero_power_W: 0.019657745307840205
    damping_power_W: 0.0004545254486823815
    input_power_W: 0.020112267501327004
    rotation_amplitude_deg: 65.71382127555044
    alpha_midstroke_deg: 24.92733734015631
    flip_phase_deg: -7.882579574816584
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.3201611501880548, 0.10847133347325084]
    - [-0.3201611501880548, -0.10847133347325084]
    - [1.2548577093754781e-05, 3.8901159406016984e-05]
    - [1.2548577093754781e-05, -3.8901159406016984e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6185124740024134e-07}
  stable: true
  collocation_multipliers:
  - [-0.3201611501880548, 0.10847133347325084]
  - [-0.3201611501880548, -0.10847133347325084]
  - [1.2548577093754781e-05, 3.8901159406016984e-05]
  - [1.2548577093754781e-05, -3.8901159406016984e-05]
  arclength: 2.155259471321024
  newton_iterations: 5
- parameter: 6.5281371222522795
  frequency_hz: 6.52813712225
  initial_state: [0.9064079604817601, -0.6427734905111743, 10.037518991631382, 53.629527577935]
  metrics:
    stroke_amplitude_deg: 53.52376712028417
    mean_lift_N: 0.01012338317752792
    mean_lift_gf: 1.0322977956313235
    mean_drag_N: 0.0074202838005899205
    lift_to_drag: 1.364285174203593
    lift_coefficient: 1.5731363474675166
    aero_power_W: 0.019888305121386514
    damping_power_W: 0.0004611219568456524
    input_power_W: 0.020349847251504224
    rotation_amplitude_deg: 65.73426859286556
    alpha_midstroke_deg: 24.92055397671908
    flip_phase_deg: -7.962150216209569
    flip_duration: 0.208
    floquet_multipliers:
    - [-0.3383073819872695, 0.1376084903439028]
    - [-0.3383073819872695, -0.1376084903439028]
    - [-1.7993267215036243e-06, 3.680418464158897e-05]
    - [-1.7993267215036243e-06, -3.680418464158897e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0647490217750935e-05}
  stable: true
  collocation_multipliers:
  - [-0.3383073819872695, 0.1376084903439028]
  - [-0.3383073819872695, -0.1376084903439028]
  - [-1.7993267215036243e-06, 3.680418464158897e-05]
  - [-1.7993267215036243e-06, -3.680418464158897e-05]
  arclength: 2.1936383137573023
  newton_iterations: 4
- parameter: 6.548113138547844
  frequency_hz: 6.54811313855
  initial_state: [0.9113791051252487, -0.6517391731602121, 10.239698421567999, 53.672497353880516]
  metrics:
    stroke_amplitude_deg: 53.8518033336479
    mean_lift_N: 0.010265474862726467
    mean_lift_gf: 1.046787115143955
    mean_drag_N: 0.007487053276608044
    lift_to_drag: 1.3710968098489567
    lift_coefficient: 1.5662416321592212
    aero_power_W: 0.020215021933518266
    damping_power_W: 0.00047036984435585335
    input_power_W: 0.020685593848599193
    rotation_amplitude_deg: 65.75930094865375
    alpha_midstroke_deg: 24.900869880702643
    flip_phase_deg: -8.068536987586064
    flip_duration: 0.20500000000000002
    floquet_multipliers:
    - [-0.3681219286172076, 0.1982520808502052]
    - [-0.3681219286172076, -0.1982520808502052]
    - [-1.7082392714091196e-05, 2.5917690138344313e-05]
    - [-1.7082392714091196e-05, -2.5917690138344313e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.768669275478466e-06}
  stable: true
  collocation_multipliers:
  - [-0.3681219286172076, 0.1982520808502052]
  - [-0.3681219286172076, -0.1982520808502052]
  - [-1.7082392714091196e-05, 2.5917690138344313e-05]
  - [-1.7082392714091196e-05, -2.5917690138344313e-05]
  arclength: 2.2435308089244645
  newton_iterations: 4
- parameter: 6.57727987315042
  frequency_hz: 6.57727987315
  initial_state: [0.9187145461693907, -0.6639346642080566, 10.53167517222581, 53.68894498422026]
  metrics:
    stroke_amplitude_deg: 54.33441549575815
    mean_lift_N: 0.010473971503472474
    mean_lift_gf: 1.068047855635969
    mean_drag_N: 0.007582824957973239
    lift_to_drag: 1.3812756540633624
    lift_coefficient: 1.5558986927123089
    aero_power_W: 0.020693963386208443
    damping_power_W: 0.00048362646065341637
    input_power_W: 0.021177633788175262
    rotation_amplitude_deg: 65.80020956703828
    alpha_midstroke_deg: 24.912030587368402
    flip_phase_deg: -8.2142041495326
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.3583030254204359, 0.1875903340179183]
    - [-0.3583030254204359, -0.1875903340179183]
    - [-1.957016691607206e-05, 2.3490600323346542e-05]
    - [-1.957016691607206e-05, -2.3490600323346542e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0748924947249813e-06}
  stable: true
  collocation_multipliers:
  - [-0.3583030254204359, 0.1875903340179183]
  - [-0.3583030254204359, -0.1875903340179183]
  - [-1.957016691607206e-05, 2.3490600323346542e-05]
  - [-1.957016691607206e-05, -2.3490600323346542e-05]
  arclength: 2.3083910526417752
  newton_iterations: 5
- parameter: 6.594242084341934
  frequency_hz: 6.59424208434
  initial_state: [0.9229452976028197, -0.6704169907874854, 10.700287424067959, 53.645760540829414]
  metrics:
    stroke_amplitude_deg: 54.613141501348615
    mean_lift_N: 0.010595726726343836
    mean_lift_gf: 1.0804634331136358
    mean_drag_N: 0.007638617030098842
    lift_to_drag: 1.3871263194100372
    lift_coefficient: 1.5499554963130109
    aero_power_W: 0.020976501815025944
    damping_power_W: 0.0004910138775530981
    input_power_W: 0.021467651465532603
    rotation_amplitude_deg: 65.82091886665927
    alpha_midstroke_deg: 28.079648712151222
    flip_phase_deg: -8.292928797350777
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.3466505487906733, 0.16335899693932032]
    - [-0.3466505487906733, -0.16335899693932032]
    - [-2.2490581355887265e-05, 2.1884205131274874e-05]
    - [-2.2490581355887265e-05, -2.1884205131274874e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.324536886514491e-06}
  stable: true
  collocation_multipliers:
  - [-0.3466505487906733, 0.16335899693932032]
  - [-0.3466505487906733, -0.16335899693932032]
  - [-2.2490581355887265e-05, 2.1884205131274874e-05]
  - [-2.2490581355887265e-05, -2.1884205131274874e-05]
  arclength: 2.350550211058027
  newton_iterations: 4
- parameter: 6.621460274501803
  frequency_hz: 6.6214602745
  initial_state: [0.9289202215777028, -0.678636678797343, 10.972289909061335, 53.246592614499434]
  metrics:
    stroke_amplitude_deg: 55.01821772097856
    mean_lift_N: 0.010791057526432725
    mean_lift_gf: 1.1003816314880948
    mean_drag_N: 0.007735883098701167
    lift_to_drag: 1.394935444182774
    lift_coefficient: 1.542609451797455
    aero_power_W: 0.021460479052185427
    damping_power_W: 0.0005007925303989896
    input_power_W: 0.021960875428242
    rotation_amplitude_deg: 65.85299798520846
    alpha_midstroke_deg: 28.258826909696612
    flip_phase_deg: -8.40109113953185
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.2989119152342061, 0.06313614398257958]
    - [-0.2989119152342061, -0.06313614398257958]
    - [-1.0392400647470981e-05, 3.6284922680638484e-05]
    - [-1.0392400647470981e-05, -3.6284922680638484e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8039096105826132e-05}
  stable: true
  collocation_multipliers:
  - [-0.2989119152342061, 0.06313614398257958]
  - [-0.2989119152342061, -0.06313614398257958]
  - [-1.0392400647470981e-05, 3.6284922680638484e-05]
  - [-1.0392400647470981e-05, -3.6284922680638484e-05]
  arclength: 2.4053571169991548
  newton_iterations: 5
- parameter: 6.629712909667822
  frequency_hz: 6.62971290967
  initial_state: [0.9299173258194987, -0.6797966585320434, 11.054019646420679, 52.853173180246394]
  metrics:
    stroke_amplitude_deg: 55.09790172821948
    mean_lift_N: 0.010847894279553875
    mean_lift_gf: 1.106177367353161
    mean_drag_N: 0.007770478686081434
    lift_to_drag: 1.3960393841610739
    lift_coefficient: 1.5424050922508445
    aero_power_W: 0.021624481828444266
    damping_power_W: 0.0005018336674599283
    input_power_W: 0.02212686724029761
    rotation_amplitude_deg: 65.85940973161661
    alpha_midstroke_deg: 28.282505367062704
    flip_phase_deg: -8.428392137991292
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.18676943866903983, 0.03301649281309635]
    - [-0.18676943866903983, -0.03301649281309635]
    - [0.000871570867022027, 0.0]
    - [4.140650816617076e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.493549527024742e-05}
  stable: true
  collocation_multipliers:
  - [-0.18676943866903983, 0.03301649281309635]
  - [-0.18676943866903983, -0.03301649281309635]
  - [0.000871570867022027, 0.0]
  - [4.140650816617076e-06, 0.0]
  arclength: 2.423169361430021
  newton_iterations: 4
- parameter: 6.633607945320061
  frequency_hz: 6.63360794532
  initial_state: [0.9301752745036808, -0.6804807305312056, 11.099275600436984, 52.59110669983985]
  metrics:
    stroke_amplitude_deg: 55.126439026773475
    mean_lift_N: 0.010875719540353424
    mean_lift_gf: 1.109014754309925
    mean_drag_N: 0.0077908399257955235
    lift_to_drag: 1.3959623922375615
    lift_coefficient: 1.5429472921751726
    aero_power_W: 0.02171616238339552
    damping_power_W: 0.000502123328429086
    input_power_W: 0.022218257787714954
    rotation_amplitude_deg: 65.86233525551928
    alpha_midstroke_deg: 28.29733915398884
    flip_phase_deg: -8.44539437806227
    flip_duration: 0.201
    floquet_multipliers:
    - [-0.15027525170441025, 0.014881969367803853]
    - [-0.15027525170441025, -0.014881969367803853]
    - [0.002356086126078116, 0.0]
    - [2.3871220901202074e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2568091485675471e-06}
  stable: true
  collocation_multipliers:
  - [-0.15027525170441025, 0.014881969367803853]
  - [-0.15027525170441025, -0.014881969367803853]
  - [0.002356086126078116, 0.0]
  - [2.3871220901202074e-06, 0.0]
  arclength: 2.4347473203100845
  newton_iterations: 4
- parameter: 6.638236414290743
  frequency_hz: 6.63823641429
  initial_state: [0.930421639113428, -0.6816140464079677, 11.154892125213665, 52.26822062708757]
  metrics:
    stroke_amplitude_deg: 55.15779064948607
    mean_lift_N: 0.010908633059595937
    mean_lift_gf: 1.1123709992297
    mean_drag_N: 0.00781516277844896
    lift_to_drag: 1.395829283259142
    lift_coefficient: 1.5437030051077958
    aero_power_W: 0.021825901579111812
    damping_power_W: 0.0005024147776457712
    input_power_W: 0.022328311648856364
    rotation_amplitude_deg: 65.86595089389282
    alpha_midstroke_deg: 28.30953523632058
    flip_phase_deg: -8.471689282987914
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.13792741707468203, 0.03547290845627166]
    - [-0.13792741707468203, -0.03547290845627166]
    - [0.002639030246542205, 0.0]
    - [2.3736935612277274e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1084895683479045e-07}
  stable: true
  collocation_multipliers:
  - [-0.13792741707468203, 0.03547290845627166]
  - [-0.13792741707468203, -0.03547290845627166]
  - [0.002639030246542205, 0.0]
  - [2.3736935612277274e-06, 0.0]
  arclength: 2.4497986668541665
  newton_iterations: 5
- parameter: 6.641207291786538
  frequency_hz: 6.64120729179
  initial_state: [0.9306039472848183, -0.6825836999363666, 11.191486051141611, 52.07406632798658]
  metrics:
    stroke_amplitude_deg: 55.17948866174665
    mean_lift_N: 0.010929871104135201
    mean_lift_gf: 1.1145366770645635
    mean_drag_N: 0.007830444748956961
    lift_to_drag: 1.395817409425064
    lift_coefficient: 1.5441098596772733
    aero_power_W: 0.02189568437387636
    damping_power_W: 0.0005027173133417321
    input_power_W: 0.02239855765702843
    rotation_amplitude_deg: 65.86820781873294
    alpha_midstroke_deg: 28.3180725039915
    flip_phase_deg: -8.491828451117506
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [-0.15615810888378745, 0.014119680757955654]
    - [-0.15615810888378745, -0.014119680757955654]
    - [0.001814259650393981, 0.0]
    - [2.8301880420051606e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.963386336222978e-06}
  stable: true
  collocation_multipliers:
  - [-0.15615810888378745, 0.014119680757955654]
  - [-0.15615810888378745, -0.014119680757955654]
  - [0.001814259650393981, 0.0]
  - [2.8301880420051606e-06, 0.0]
  arclength: 2.45958204210782
  newton_iterations: 4
- parameter: 6.645126144109267
  frequency_hz: 6.64512614411
  initial_state: [0.9309029997197619, -0.6842117459442725, 11.243665623112642, 51.835142362537205]
  metrics:
    stroke_amplitude_deg: 55.21250604673416
    mean_lift_N: 0.010959078435402557
    mean_lift_gf: 1.1175149959876773
    mean_drag_N: 0.00785169792787057
    lift_to_drag: 1.395759049326383
    lift_coefficient: 1.5445615793195995
    aero_power_W: 0.02199202062687665
    damping_power_W: 0.0005034046037695984
    input_power_W: 0.022495158838422655
    rotation_amplitude_deg: 65.87174536595792
    alpha_midstroke_deg: 28.331155359259192
    flip_phase_deg: -8.521547147553516
    flip_duration: 0.20375000000000001
    floquet_multipliers:
    - [-0.1738053778834721, 0.0016599794932173437]
    - [-0.1738053778834721, -0.0016599794932173437]
    - [0.0010433255798979074, 0.0]
    - [3.981757209538477e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1842202382530964e-05}
  stable: true
  collocation_multipliers:
  - [-0.1738053778834721, 0.0016599794932173437]
  - [-0.1738053778834721, -0.0016599794932173437]
  - [0.0010433255798979074, 0.0]
  - [3.981757209538477e-06, 0.0]
  arclength: 2.4723004299375693
  newton_iterations: 4
- parameter: 6.6505010918198035
  frequency_hz: 6.65050109182
  initial_state: [0.9314092168723098, -0.6867063643578096, 11.313238093785989, 51.55462580007499]
  metrics:
    stroke_amplitude_deg: 55.262255845637185
    mean_lift_N: 0.010998658251613074
    mean_lift_gf: 1.1215510140173326
    mean_drag_N: 0.0078783926965175
    lift_to_drag: 1.396053570225667
    lift_coefficient: 1.5448500191460477
    aero_power_W: 0.022116317050421275
    damping_power_W: 0.0005045080003955574
    input_power_W: 0.02262103948879752
    rotation_amplitude_deg: 65.87723899067157
    alpha_midstroke_deg: 28.344634573658055
    flip_phase_deg: -8.565169032159245
    flip_duration: 0.20475000000000002
    floquet_multipliers:
    - [-0.19745606763292095, 0.013133302622440819]
    - [-0.19745606763292095, -0.013133302622440819]
    - [0.0005893611576531339, 0.0]
    - [5.347696821135583e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.479581201074747e-06}
  stable: true
  collocation_multipliers:
  - [-0.19745606763292095, 0.013133302622440819]
  - [-0.19745606763292095, -0.013133302622440819]
  - [0.0005893611576531339, 0.0]
  - [5.347696821135583e-06, 0.0]
  arclength: 2.4888343341162433
  newton_iterations: 5
- parameter: 6.653996574213738
  frequency_hz: 6.65399657421
  initial_state: [0.9317987206620069, -0.6885127956507259, 11.359340750127235, 51.3919442597231]
  metrics:
    stroke_amplitude_deg: 55.29809517692381
    mean_lift_N: 0.011024836920159733
    mean_lift_gf: 1.1242204952924528
    mean_drag_N: 0.007895587968017839
    lift_to_drag: 1.3963288060138581
    lift_coefficient: 1.5448960260964875
    aero_power_W: 0.02219700625454308
    damping_power_W: 0.0005054116859616777
    input_power_W: 0.02270279286686229
    rotation_amplitude_deg: 65.88071501624087
    alpha_midstroke_deg: 28.351016507050975
    flip_phase_deg: -8.59520461702722
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.21932021050390416, 0.05230690201039307]
    - [-0.21932021050390416, -0.05230690201039307]
    - [0.0003576110790563315, 0.0]
    - [6.789866527731098e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.651454777970751e-05}
  stable: true
  collocation_multipliers:
  - [-0.21932021050390416, 0.05230690201039307]
  - [-0.21932021050390416, -0.05230690201039307]
  - [0.0003576110790563315, 0.0]
  - [6.789866527731098e-06, 0.0]
  arclength: 2.4995813718323814
  newton_iterations: 4
- parameter: 6.6586123886494635
  frequency_hz: 6.65861238865
  initial_state: [0.9323688916653029, -0.6911354786549508, 11.423881575738763, 51.19175014497836]
  metrics:
    stroke_amplitude_deg: 55.34961761910055
    mean_lift_N: 0.011060693664503116
    mean_lift_gf: 1.1278768656476081
    mean_drag_N: 0.007919563279258903
    lift_to_drag: 1.3966292426087101
    lift_coefficient: 1.544892328959097
    aero_power_W: 0.022308354412453456
    damping_power_W: 0.0005068634869573451
    input_power_W: 0.022815066909889943
    rotation_amplitude_deg: 65.88783182351216
    alpha_midstroke_deg: 28.362398359074888
    flip_phase_deg: -8.636087338221566
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.22272163759486602, 0.06020081070581021]
    - [-0.22272163759486602, -0.06020081070581021]
    - [0.00022055485300470987, 0.0]
    - [1.034910635089009e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.6179740543454566e-06}
  stable: true
  collocation_multipliers:
  - [-0.22272163759486602, 0.06020081070581021]
  - [-0.22272163759486602, -0.06020081070581021]
  - [0.00022055485300470987, 0.0]
  - [1.034910635089009e-05, 0.0]
  arclength: 2.513552520863361
  newton_iterations: 4
- parameter: 6.664792284050869
  frequency_hz: 6.66479228405
  initial_state: [0.933209588885512, -0.6947610370576693, 11.508310178171444, 50.96065540646623]
  metrics:
    stroke_amplitude_deg: 55.42209224842883
    mean_lift_N: 0.011108355566486722
    mean_lift_gf: 1.132737027067013
    mean_drag_N: 0.007949656564606902
    lift_to_drag: 1.3973377939297196
    lift_coefficient: 1.5446257574756534
    aero_power_W: 0.022451182527302306
    damping_power_W: 0.0005089019011025281
    input_power_W: 0.022960125977740265
    rotation_amplitude_deg: 65.89236265719308
    alpha_midstroke_deg: 28.372595779147666
    flip_phase_deg: -8.6913992399204
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.23368192126481924, 0.06964706950645552]
    - [-0.23368192126481924, -0.06964706950645552]
    - [0.00012100695336320045, 0.0]
    - [1.6459556160830185e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8096301157607695e-06}
  stable: true
  collocation_multipliers:
  - [-0.23368192126481924, 0.06964706950645552]
  - [-0.23368192126481924, -0.06964706950645552]
  - [0.00012100695336320045, 0.0]
  - [1.6459556160830185e-05, 0.0]
  arclength: 2.531715014603635
  newton_iterations: 4
- parameter: 6.673034949748452
  frequency_hz: 6.67303494975
  initial_state: [0.934447410979385, -0.6998659617639014, 11.622979920206134, 50.69393518607211]
  metrics:
    stroke_amplitude_deg: 55.52569586928122
    mean_lift_N: 0.011173113256381203
    mean_lift_gf: 1.1393404736970527
    mean_drag_N: 0.007989621524500511
    lift_to_drag: 1.3984533838202948
    lift_coefficient: 1.5440165575622682
    aero_power_W: 0.02264237130831683
    damping_power_W: 0.000511971100545902
    input_power_W: 0.02315428790258329
    rotation_amplitude_deg: 65.90416611538389
    alpha_midstroke_deg: 28.384375651306545
    flip_phase_deg: -8.765874660857252
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-0.24992361083308817, 0.11705616440063975]
    - [-0.24992361083308817, -0.11705616440063975]
    - [1.6055276052707313e-05, 3.580977933330866e-05]
    - [1.6055276052707313e-05, -3.580977933330866e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3540468906311762e-06}
  stable: true
  collocation_multipliers:
  - [-0.24992361083308817, 0.11705616440063975]
  - [-0.24992361083308817, -0.11705616440063975]
  - [1.6055276052707313e-05, 3.580977933330866e-05]
  - [1.6055276052707313e-05, -3.580977933330866e-05]
  arclength: 2.5553262564659907
  newton_iterations: 5
- parameter: 6.678216925154543
  frequency_hz: 6.67821692515
  initial_state: [0.9352893538969758, -0.7031978082843425, 11.695957024792646, 50.54679984406938]
  metrics:
    stroke_amplitude_deg: 55.594568750010694
    mean_lift_N: 0.011214425632671462
    mean_lift_gf: 1.143553163687035
    mean_drag_N: 0.008014596602126651
    lift_to_drag: 1.3992501668388082
    lift_coefficient: 1.543490039271551
    aero_power_W: 0.022762747707469964
    damping_power_W: 0.0005140661401583001
    input_power_W: 0.023276658171410815
    rotation_amplitude_deg: 65.90955091073432
    alpha_midstroke_deg: 28.38685896814424
    flip_phase_deg: -8.812966561208043
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24536460254184117, 0.1025497384402503]
    - [-0.24536460254184117, -0.1025497384402503]
    - [8.67872290546396e-06, 3.938847146058479e-05]
    - [8.67872290546396e-06, -3.938847146058479e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.688082812545623e-06}
  stable: true
  collocation_multipliers:
  - [-0.24536460254184117, 0.1025497384402503]
  - [-0.24536460254184117, -0.1025497384402503]
  - [8.67872290546396e-06, 3.938847146058479e-05]
  - [8.67872290546396e-06, -3.938847146058479e-05]
  arclength: 2.570673563676522
  newton_iterations: 4
- parameter: 6.685061452406733
  frequency_hz: 6.68506145241
  initial_state: [0.936453243762021, -0.7076304291750285, 11.79142128131667, 50.3761054592946]
  metrics:
    stroke_amplitude_deg: 55.68803907455194
    mean_lift_N: 0.011269047918059563
    mean_lift_gf: 1.1491230866870503
    mean_drag_N: 0.008046526981093528
    lift_to_drag: 1.4004859418899374
    lift_coefficient: 1.5426419529474442
    aero_power_W: 0.022918741888137736
    damping_power_W: 0.0005169081009018672
    input_power_W: 0.023435760940705645
    rotation_amplitude_deg: 65.91861999239613
    alpha_midstroke_deg: 28.38712597869794
    flip_phase_deg: -8.874380968487424
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24668883746418246, 0.10333266748103534]
    - [-0.24668883746418246, -0.10333266748103534]
    - [-2.971153718330269e-06, 3.970681110742319e-05]
    - [-2.971153718330269e-06, -3.970681110742319e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.734289034709227e-06}
  stable: true
  collocation_multipliers:
  - [-0.24668883746418246, 0.10333266748103534]
  - [-0.24668883746418246, -0.10333266748103534]
  - [-2.971153718330269e-06, 3.970681110742319e-05]
  - [-2.971153718330269e-06, -3.970681110742319e-05]
  arclength: 2.590625063050213
  newton_iterations: 4
- parameter: 6.69412701468652
  frequency_hz: 6.69412701469
  initial_state: [0.938082552258508, -0.7135830081922417, 11.918126266918968, 50.181961791089364]
  metrics:
    stroke_amplitude_deg: 55.81669480151411
    mean_lift_N: 0.011342086431477709
    mean_lift_gf: 1.1565709423174793
    mean_drag_N: 0.008088042208216642
    lift_to_drag: 1.4023277994216305
    lift_coefficient: 1.5413078653927244
    aero_power_W: 0.02312425485905031
    damping_power_W: 0.000520872903600971
    input_power_W: 0.02364558901913183
    rotation_amplitude_deg: 65.9307101957315
    alpha_midstroke_deg: 28.376948230481243
    flip_phase_deg: -8.954534966314029
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.2571459773213328, 0.14297816318515444]
    - [-0.2571459773213328, -0.14297816318515444]
    - [-2.2093366403631485e-05, 2.8266124652442587e-05]
    - [-2.2093366403631485e-05, -2.8266124652442587e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9507083548439747e-05}
  stable: true
  collocation_multipliers:
  - [-0.2571459773213328, 0.14297816318515444]
  - [-0.2571459773213328, -0.14297816318515444]
  - [-2.2093366403631485e-05, 2.8266124652442587e-05]
  - [-2.2093366403631485e-05, -2.8266124652442587e-05]
  arclength: 2.6165620122360105
  newton_iterations: 4
- parameter: 6.706309095058184
  frequency_hz: 6.70630909506
  initial_state: [0.9403986875431346, -0.7217794522014498, 12.093985513312841, 49.95376967591421]
  metrics:
    stroke_amplitude_deg: 55.998359756840415
    mean_lift_N: 0.011442946722102752
    mean_lift_gf: 1.1668558296770815
    mean_drag_N: 0.008145507890199575
    lift_to_drag: 1.404816848298748
    lift_coefficient: 1.5393334326689232
    aero_power_W: 0.023408809619714116
    damping_power_W: 0.0005266467004767055
    input_power_W: 0.02393512939088642
    rotation_amplitude_deg: 65.94775009124629
    alpha_midstroke_deg: 28.35979496362122
    flip_phase_deg: -9.059863305176373
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.25950915065272673, 0.16030706135049297]
    - [-0.25950915065272673, -0.16030706135049297]
    - [-3.012486554511594e-05, 1.5398624140943468e-05]
    - [-3.012486554511594e-05, -1.5398624140943468e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3658973764565118e-05}
  stable: true
  collocation_multipliers:
  - [-0.25950915065272673, 0.16030706135049297]
  - [-0.25950915065272673, -0.16030706135049297]
  - [-3.012486554511594e-05, 1.5398624140943468e-05]
  - [-3.012486554511594e-05, -1.5398624140943468e-05]
  arclength: 2.6502800461775475
  newton_iterations: 5
- parameter: 6.713734750844864
  frequency_hz: 6.71373475084
  initial_state: [0.9418843223938721, -0.7267510567401143, 12.19970862567412, 49.842188738377835]
  metrics:
    stroke_amplitude_deg: 56.11263591213507
    mean_lift_N: 0.011504549873662926
    mean_lift_gf: 1.1731376029187262
    mean_drag_N: 0.008179056528373677
    lift_to_drag: 1.406586423966248
    lift_coefficient: 1.5379156052446448
    aero_power_W: 0.023578499018513284
    damping_power_W: 0.0005302330191526177
    input_power_W: 0.024108596014131935
    rotation_amplitude_deg: 65.95626613630307
    alpha_midstroke_deg: 28.33821616722004
    flip_phase_deg: -9.122309331409893
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.25737165773748916, 0.14742860236122063]
    - [-0.25737165773748916, -0.14742860236122063]
    - [-3.0997721174654054e-05, 1.5084341623449254e-05]
    - [-3.0997721174654054e-05, -1.5084341623449254e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.642117603498076e-06}
  stable: true
  collocation_multipliers:
  - [-0.25737165773748916, 0.14742860236122063]
  - [-0.25737165773748916, -0.14742860236122063]
  - [-3.0997721174654054e-05, 1.5084341623449254e-05]
  - [-3.0997721174654054e-05, -1.5084341623449254e-05]
  arclength: 2.6721967682395467
  newton_iterations: 4
- parameter: 6.723594640228002
  frequency_hz: 6.72359464023
  initial_state: [0.9439142820580776, -0.7333180922032799, 12.340348154030016, 49.713944380360516]
  metrics:
    stroke_amplitude_deg: 56.26764120152545
    mean_lift_N: 0.011587030060470729
    mean_lift_gf: 1.1815482412924627
    mean_drag_N: 0.008223124154891005
    lift_to_drag: 1.4090788175171742
    lift_coefficient: 1.5359046006571362
    aero_power_W: 0.023803780999274566
    damping_power_W: 0.0005351029726520034
    input_power_W: 0.024338978156456952
    rotation_amplitude_deg: 65.97054756335827
    alpha_midstroke_deg: 28.29624331540538
    flip_phase_deg: -9.20271210432078
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.26089135850584694, 0.1742771613626688]
    - [-0.26089135850584694, -0.1742771613626688]
    - [-3.203536173033544e-05, 7.074232633851713e-08]
    - [-3.203536173033544e-05, -7.074232633851713e-08]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.869699449889196e-06}
  stable: true
  collocation_multipliers:
  - [-0.26089135850584694, 0.1742771613626688]
  - [-0.26089135850584694, -0.1742771613626688]
  - [-3.203536173033544e-05, 7.074232633851713e-08]
  - [-3.203536173033544e-05, -7.074232633851713e-08]
  arclength: 2.7006885069201454
  newton_iterations: 4
- parameter: 6.736731024432266
  frequency_hz: 6.73673102443
  initial_state: [0.9467368183764829, -0.7420404838335632, 12.529278764139779, 49.57447513253065]
  metrics:
    stroke_amplitude_deg: 56.48113700686602
    mean_lift_N: 0.011698504052219758
    mean_lift_gf: 1.192915424963648
    mean_drag_N: 0.008281709726028832
    lift_to_drag: 1.4125711283326172
    lift_coefficient: 1.5329840064414317
    aero_power_W: 0.024106229810013154
    damping_power_W: 0.0005418430324946479
    input_power_W: 0.02464812287855607
    rotation_amplitude_deg: 65.98684659202341
    alpha_midstroke_deg: 28.227737501727994
    flip_phase_deg: -9.305916711205477
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.2631780599355698, 0.22136021231126052]
    - [-0.2631780599355698, -0.22136021231126052]
    - [-2.0648071152021317e-05, 1.9824915668310742e-05]
    - [-2.0648071152021317e-05, -1.9824915668310742e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.030014557890045e-06}
  stable: true
  collocation_multipliers:
  - [-0.2631780599355698, 0.22136021231126052]
  - [-0.2631780599355698, -0.22136021231126052]
  - [-2.0648071152021317e-05, 1.9824915668310742e-05]
  - [-2.0648071152021317e-05, -1.9824915668310742e-05]
  arclength: 2.737727767204924
  newton_iterations: 4
- parameter: 6.754696052897083
  frequency_hz: 6.7546960529
  initial_state: [0.9507647148049277, -0.7538293927421243, 12.791074127910559, 49.424310064427814]
  metrics:
    stroke_amplitude_deg: 56.78357554523415
    mean_lift_N: 0.011853803788650941
    mean_lift_gf: 1.2087515908746556
    mean_drag_N: 0.008361866079838808
    lift_to_drag: 1.4176026828785862
    lift_coefficient: 1.5286681290179052
    aero_power_W: 0.024525907989796144
    damping_power_W: 0.0005513997665665958
    input_power_W: 0.02507670419215416
    rotation_amplitude_deg: 66.01233088748361
    alpha_midstroke_deg: 28.11970325670892
    flip_phase_deg: -9.439304795892493
    flip_duration: 0.198
    floquet_multipliers:
    - [-0.2612283655083829, 0.20160699693859632]
    - [-0.2612283655083829, -0.20160699693859632]
    - [-1.927893474419714e-05, 2.1507729013573615e-05]
    - [-1.927893474419714e-05, -2.1507729013573615e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4068721469773125e-05}
  stable: true
  collocation_multipliers:
  - [-0.2612283655083829, 0.20160699693859632]
  - [-0.2612283655083829, -0.20160699693859632]
  - [-1.927893474419714e-05, 2.1507729013573615e-05]
  - [-1.927893474419714e-05, -2.1507729013573615e-05]
  arclength: 2.7858788055751362
  newton_iterations: 6
- parameter: 6.772184050482003
  frequency_hz: 6.77218405048
  initial_state: [0.9548651704729392, -0.7649013075106058, 13.042482501011978, 49.33282817668928]
  metrics:
    stroke_amplitude_deg: 57.086708157900176
    mean_lift_N: 0.012005933849787091
    mean_lift_gf: 1.2242645398568412
    mean_drag_N: 0.00843662188799479
    lift_to_drag: 1.4230735961832528
    lift_coefficient: 1.523986117472713
    aero_power_W: 0.024928233225985058
    damping_power_W: 0.0005607683504449448
    input_power_W: 0.025489097483497473
    rotation_amplitude_deg: 66.0336413021276
    alpha_midstroke_deg: 27.955112293589217
    flip_phase_deg: -9.55966388995451
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.25718870620776124, 0.1801550275844321]
    - [-0.25718870620776124, -0.1801550275844321]
    - [-2.278430138478823e-05, 1.8873275473514344e-05]
    - [-2.278430138478823e-05, -1.8873275473514344e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.762670197824199e-06}
  stable: true
  collocation_multipliers:
  - [-0.25718870620776124, 0.1801550275844321]
  - [-0.25718870620776124, -0.1801550275844321]
  - [-2.278430138478823e-05, 1.8873275473514344e-05]
  - [-2.278430138478823e-05, -1.8873275473514344e-05]
  arclength: 2.8340298439453484
  newton_iterations: 5
- parameter: 6.782674329450732
  frequency_hz: 6.78267432945
  initial_state: [0.9573957121357823, -0.7713567809813178, 13.193066035359937, 49.29464182558249]
  metrics:
    stroke_amplitude_deg: 57.272377101130104
    mean_lift_N: 0.012098017496813735
    mean_lift_gf: 1.2336544586391618
    mean_drag_N: 0.008480677675811232
    lift_to_drag: 1.4265390054051879
    lift_coefficient: 1.5210182736145337
    aero_power_W: 0.02516970372265233
    damping_power_W: 0.0005664398070243678
    input_power_W: 0.02573683274503321
    rotation_amplitude_deg: 66.04667832056494
    alpha_midstroke_deg: 27.83386341926346
    flip_phase_deg: -9.627490306223637
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.2570931870498461, 0.16932078621082813]
    - [-0.2570931870498461, -0.16932078621082813]
    - [-2.5036730645602088e-05, 1.5662110943496347e-05]
    - [-2.5036730645602088e-05, -1.5662110943496347e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6779338520069793e-05}
  stable: true
  collocation_multipliers:
  - [-0.2570931870498461, 0.16932078621082813]
  - [-0.2570931870498461, -0.16932078621082813]
  - [-2.5036730645602088e-05, 1.5662110943496347e-05]
  - [-2.5036730645602088e-05, -1.5662110943496347e-05]
  arclength: 2.8653280188859864
  newton_iterations: 4
- parameter: 6.79667071634444
  frequency_hz: 6.79667071634
  initial_state: [0.9608492528303356, -0.7797470530678511, 13.394249930493592, 49.25778493601436]
  metrics:
    stroke_amplitude_deg: 57.52448722744881
    mean_lift_N: 0.012221953681655878
    mean_lift_gf: 1.246292432344978
    mean_drag_N: 0.008538966955996541
    lift_to_drag: 1.431315256826581
    lift_coefficient: 1.5168939978674632
    aero_power_W: 0.025493512905792694
    damping_power_W: 0.0005740747852734309
    input_power_W: 0.02606899076346998
    rotation_amplitude_deg: 66.06670003669504
    alpha_midstroke_deg: 27.66603663198582
    flip_phase_deg: -9.713079541682907
    flip_duration: 0.190375
    floquet_multipliers:
    - [-0.2580702232385268, 0.21295035764751127]
    - [-0.2580702232385268, -0.21295035764751127]
    - [3.5076328273235486e-06, 2.6291960802902563e-05]
    - [3.5076328273235486e-06, -2.6291960802902563e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.382150834239153e-05}
  stable: true
  collocation_multipliers:
  - [-0.2580702232385268, 0.21295035764751127]
  - [-0.2580702232385268, -0.21295035764751127]
  - [3.5076328273235486e-06, 2.6291960802902563e-05]
  - [3.5076328273235486e-06, -2.6291960802902563e-05]
  arclength: 2.906015646308816
  newton_iterations: 4
- parameter: 6.815735671744653
  frequency_hz: 6.81573567174
  initial_state: [0.9656776238324278, -0.790738112188797, 13.670081110576806, 49.22119093021785]
  metrics:
    stroke_amplitude_deg: 57.8754014239868
    mean_lift_N: 0.012393127935830323
    mean_lift_gf: 1.2637473485675865
    mean_drag_N: 0.008618491756937277
    lift_to_drag: 1.4379694597787056
    lift_coefficient: 1.511054028529895
    aero_power_W: 0.025940882432211623
    damping_power_W: 0.0005845913555098666
    input_power_W: 0.026527347843131918
    rotation_amplitude_deg: 66.09288604897573
    alpha_midstroke_deg: 27.396906192740794
    flip_phase_deg: -9.82065861389884
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.2528539545878832, 0.29329877869094784]
    - [-0.2528539545878832, -0.29329877869094784]
    - [0.00018977234470084566, 0.0]
    - [2.559047741594717e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.06461656668847e-05}
  stable: true
  collocation_multipliers:
  - [-0.2528539545878832, 0.29329877869094784]
  - [-0.2528539545878832, -0.29329877869094784]
  - [0.00018977234470084566, 0.0]
  - [2.559047741594717e-06, 0.0]
  arclength: 2.9589095619584938
  newton_iterations: 6
- parameter: 6.83494281824701
  frequency_hz: 6.83494281825
  initial_state: [0.9706135899231934, -0.8012576769407608, 13.953185486706696, 49.17054208381769]
  metrics:
    stroke_amplitude_deg: 58.23499842988093
    mean_lift_N: 0.012568971199287356
    mean_lift_gf: 1.2816783712365951
    mean_drag_N: 0.008701030304893458
    lift_to_drag: 1.4445382625800727
    lift_coefficient: 1.505131326619016
    aero_power_W: 0.02640704794074155
    damping_power_W: 0.0005952990832819666
    input_power_W: 0.02700287533705483
    rotation_amplitude_deg: 66.11828428265572
    alpha_midstroke_deg: 27.09871335030162
    flip_phase_deg: -9.918625757154695
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.19615391094000012, 0.43286771643944727]
    - [-0.19615391094000012, -0.43286771643944727]
    - [0.0005997323697825151, 0.0]
    - [5.04683190394908e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9565065746513153e-05}
  stable: true
  collocation_multipliers:
  - [-0.19615391094000012, 0.43286771643944727]
  - [-0.19615391094000012, -0.43286771643944727]
  - [0.0005997323697825151, 0.0]
  - [5.04683190394908e-07, 0.0]
  arclength: 3.0118034776081717
  newton_iterations: 5
- parameter: 6.846869772236555
  frequency_hz: 6.84686977224
  initial_state: [0.9737048194003574, -0.8072926627033171, 14.12883969740146, 49.12848983712078]
  metrics:
    stroke_amplitude_deg: 58.45983428716023
    mean_lift_N: 0.012679278775007637
    mean_lift_gf: 1.2929266135742212
    mean_drag_N: 0.008752704444303296
    lift_to_drag: 1.448612695160746
    lift_coefficient: 1.5014394635480712
    aero_power_W: 0.02670093459222294
    damping_power_W: 0.0006018472242577858
    input_power_W: 0.02730216930184291
    rotation_amplitude_deg: 66.13313463446106
    alpha_midstroke_deg: 26.8893274476165
    flip_phase_deg: -9.972466759423657
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.13785227519512389, 0.4944172909735248]
    - [-0.13785227519512389, -0.4944172909735248]
    - [0.0008646028750614752, 0.0]
    - [2.781482347008167e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2434650926252405e-05}
  stable: true
  collocation_multipliers:
  - [-0.13785227519512389, 0.4944172909735248]
  - [-0.13785227519512389, -0.4944172909735248]
  - [0.0008646028750614752, 0.0]
  - [2.781482347008167e-07, 0.0]
  arclength: 3.0461845227804623
  newton_iterations: 4
- parameter: 6.863468196243793
  frequency_hz: 6.86346819624
  initial_state: [0.9778539234616965, -0.8144568602857832, 14.369332334531899, 49.007971801901775]
  metrics:
    stroke_amplitude_deg: 58.76366427619828
    mean_lift_N: 0.012832914339434752
    mean_lift_gf: 1.3085930811678557
    mean_drag_N: 0.00882556031615819
    lift_to_drag: 1.4540622781694368
    lift_coefficient: 1.4966935170000508
    aero_power_W: 0.027115183383338234
    damping_power_W: 0.0006102843122181601
    input_power_W: 0.027723279905642207
    rotation_amplitude_deg: 66.1531070355256
    alpha_midstroke_deg: 26.576494386807425
    flip_phase_deg: -10.033616125242467
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.25614883143706135, 0.24000296220500905]
    - [-0.25614883143706135, -0.24000296220500905]
    - [0.00031142040774622965, 0.0]
    - [1.6004920426134406e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.89152626108102e-05}
  stable: true
  collocation_multipliers:
  - [-0.25614883143706135, 0.24000296220500905]
  - [-0.25614883143706135, -0.24000296220500905]
  - [0.00031142040774622965, 0.0]
  - [1.6004920426134406e-06, 0.0]
  arclength: 3.0908798815044403
  newton_iterations: 4
- parameter: 6.89094914862288
  frequency_hz: 6.89094914862
  initial_state: [0.9819395581875134, -0.8146926428959469, 14.699657323804528, 47.85032873446551]
  metrics:
    stroke_amplitude_deg: 59.09874536407181
    mean_lift_N: 0.013069653777746871
    mean_lift_gf: 1.3327337855176713
    mean_drag_N: 0.008956746997996054
    lift_to_drag: 1.4591964896039848
    lift_coefficient: 1.4950717720091615
    aero_power_W: 0.02780862125144537
    damping_power_W: 0.0006151491806554903
    input_power_W: 0.028424737938108128
    rotation_amplitude_deg: 66.17065208095542
    alpha_midstroke_deg: 26.04822010088403
    flip_phase_deg: -10.046108816235522
    flip_duration: 0.184
    floquet_multipliers:
    - [-0.12527590897270222, 0.053378424627215565]
    - [-0.12527590897270222, -0.053378424627215565]
    - [0.0035080735283506605, 0.0]
    - [8.676155395660935e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.403746445698583e-05}
  stable: true
  collocation_multipliers:
  - [-0.12527590897270222, 0.053378424627215565]
  - [-0.12527590897270222, -0.053378424627215565]
  - [0.0035080735283506605, 0.0]
  - [8.676155395660935e-07, 0.0]
  arclength: 3.148983847845612
  newton_iterations: 8
- parameter: 6.895927037668865
  frequency_hz: 6.89592703767
  initial_state: [0.9821985876083112, -0.8143424310395907, 14.758361727080937, 47.46100592380199]
  metrics:
    stroke_amplitude_deg: 59.13461197764752
    mean_lift_N: 0.01311049301311799
    mean_lift_gf: 1.3368982285610265
    mean_drag_N: 0.008983413242762951
    lift_to_drag: 1.4594111011958422
    lift_coefficient: 1.4957629655620268
    aero_power_W: 0.02794320947389054
    damping_power_W: 0.0006151301686538023
    input_power_W: 0.028560356029643186
    rotation_amplitude_deg: 66.17322856770548
    alpha_midstroke_deg: 25.975055881135997
    flip_phase_deg: -10.057074345143457
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.19995117363313333, 0.17737543099941216]
    - [-0.19995117363313333, -0.17737543099941216]
    - [0.0014013079900301807, 0.0]
    - [5.60999912112646e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.060090906251872e-05}
  stable: true
  collocation_multipliers:
  - [-0.19995117363313333, 0.17737543099941216]
  - [-0.19995117363313333, -0.17737543099941216]
  - [0.0014013079900301807, 0.0]
  - [5.60999912112646e-07, 0.0]
  arclength: 3.166415037747963
  newton_iterations: 4
- parameter: 6.902701689133789
  frequency_hz: 6.90270168913
  initial_state: [0.9827322939444102, -0.8153806388787428, 14.854387298358185, 46.97206873288717]
  metrics:
    stroke_amplitude_deg: 59.1989627512916
    mean_lift_N: 0.013170268676560173
    mean_lift_gf: 1.342993649876377
    mean_drag_N: 0.00902283631671302
    lift_to_drag: 1.4596594922335957
    lift_coefficient: 1.4963762308996693
    aero_power_W: 0.028144083851497626
    damping_power_W: 0.0006161976107058108
    input_power_W: 0.02876138979755738
    rotation_amplitude_deg: 66.17842781132134
    alpha_midstroke_deg: 25.854459791387328
    flip_phase_deg: -10.087255701787285
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.17514037184963627, 0.044249003278925794]
    - [-0.17514037184963627, -0.044249003278925794]
    - [-3.259833591818224e-05, 2.4536738556538338e-05]
    - [-3.259833591818224e-05, -2.4536738556538338e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.853552842000557e-05}
  stable: true
  collocation_multipliers:
  - [-0.17514037184963627, 0.044249003278925794]
  - [-0.17514037184963627, -0.044249003278925794]
  - [-3.259833591818224e-05, 2.4536738556538338e-05]
  - [-3.259833591818224e-05, -2.4536738556538338e-05]
  arclength: 3.18907558462102
  newton_iterations: 6
- parameter: 6.909325484119108
  frequency_hz: 6.90932548412
  initial_state: [0.9834224709862797, -0.8174477299988727, 14.957719882543309, 46.543092159359894]
  metrics:
    stroke_amplitude_deg: 59.27427617892087
    mean_lift_N: 0.0132314211234195
    mean_lift_gf: 1.3492294640289497
    mean_drag_N: 0.009062422546054256
    lift_to_drag: 1.4600313609499935
    lift_coefficient: 1.4966327377799031
    aero_power_W: 0.02834890242965484
    damping_power_W: 0.0006180446504509285
    input_power_W: 0.028965884351180048
    rotation_amplitude_deg: 66.1855355799282
    alpha_midstroke_deg: 25.73236319061195
    flip_phase_deg: -10.12669774147373
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.18584984768449092, 0.11051131448523674]
    - [-0.18584984768449092, -0.11051131448523674]
    - [8.960811534343188e-05, 0.0]
    - [1.2766472621301151e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6688986009821105e-05}
  stable: true
  collocation_multipliers:
  - [-0.18584984768449092, 0.11051131448523674]
  - [-0.18584984768449092, -0.11051131448523674]
  - [8.960811534343188e-05, 0.0]
  - [1.2766472621301151e-05, 0.0]
  arclength: 3.2117361314940767
  newton_iterations: 4
- parameter: 6.918304043883385
  frequency_hz: 6.91830404388
  initial_state: [0.9845083204783788, -0.8208077395325518, 15.088646539577045, 46.06098673167667]
  metrics:
    stroke_amplitude_deg: 59.38089087947589
    mean_lift_N: 0.01331108630101642
    mean_lift_gf: 1.3573530513494843
    mean_drag_N: 0.009107496385477401
    lift_to_drag: 1.4615527404701432
    lift_coefficient: 1.4963506054607973
    aero_power_W: 0.028597218507885644
    damping_power_W: 0.0006205081564104987
    input_power_W: 0.029218990732563465
    rotation_amplitude_deg: 66.19563834634155
    alpha_midstroke_deg: 25.569446819327904
    flip_phase_deg: -10.18636583962549
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.18267575413961884, 0.2333470190236387]
    - [-0.18267575413961884, -0.2333470190236387]
    - [0.0011272796815374629, 0.0]
    - [5.368709975516507e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3261873036348765e-05}
  stable: true
  collocation_multipliers:
  - [-0.18267575413961884, 0.2333470190236387]
  - [-0.18267575413961884, -0.2333470190236387]
  - [0.0011272796815374629, 0.0]
  - [5.368709975516507e-07, 0.0]
  arclength: 3.2411948424290506
  newton_iterations: 5
- parameter: 6.924129575687743
  frequency_hz: 6.92412957569
  initial_state: [0.9853261008275325, -0.8237041065143835, 15.188373053446583, 45.756986695082276]
  metrics:
    stroke_amplitude_deg: 59.46160768185175
    mean_lift_N: 0.01336764868548787
    mean_lift_gf: 1.3631208093985072
    mean_drag_N: 0.009142376055808896
    lift_to_drag: 1.4621635124048866
    lift_coefficient: 1.4961113826678445
    aero_power_W: 0.02878305574395465
    damping_power_W: 0.0006229625251742065
    input_power_W: 0.02940480821742945
    rotation_amplitude_deg: 66.20095316230027
    alpha_midstroke_deg: 25.485048426789184
    flip_phase_deg: -10.229654595823009
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.2033928589783353, 0.11790979482295313]
    - [-0.2033928589783353, -0.11790979482295313]
    - [0.00010793277230568881, 0.0]
    - [8.758520199684757e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1151490955433134e-05}
  stable: true
  collocation_multipliers:
  - [-0.2033928589783353, 0.11790979482295313]
  - [-0.2033928589783353, -0.11790979482295313]
  - [0.00010793277230568881, 0.0]
  - [8.758520199684757e-06, 0.0]
  arclength: 3.2603430045367836
  newton_iterations: 4
- parameter: 6.931497391545191
  frequency_hz: 6.93149739155
  initial_state: [0.9864436755568585, -0.827440083810999, 15.303869981740666, 45.42237855265392]
  metrics:
    stroke_amplitude_deg: 59.564144406486434
    mean_lift_N: 0.013436033046763532
    mean_lift_gf: 1.3700940735892004
    mean_drag_N: 0.009179863266440401
    lift_to_drag: 1.463641958141443
    lift_coefficient: 1.495407968473495
    aero_power_W: 0.028993413473868662
    damping_power_W: 0.0006258095099171003
    input_power_W: 0.02961929858874538
    rotation_amplitude_deg: 66.20853886958136
    alpha_midstroke_deg: 25.356303067139805
    flip_phase_deg: -10.287166436177985
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.19133178479292362, 0.26452929687466226]
    - [-0.19133178479292362, -0.26452929687466226]
    - [0.0013536734692725222, 0.0]
    - [3.556220423860808e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5525573940281407e-06}
  stable: true
  collocation_multipliers:
  - [-0.19133178479292362, 0.26452929687466226]
  - [-0.19133178479292362, -0.26452929687466226]
  - [0.0013536734692725222, 0.0]
  - [3.556220423860808e-07, 0.0]
  arclength: 3.2852356152768367
  newton_iterations: 4
- parameter: 6.94162708158549
  frequency_hz: 6.94162708159
  initial_state: [0.9881018086498189, -0.8331049406820659, 15.469554413313988, 45.01271499598629]
  metrics:
    stroke_amplitude_deg: 59.714218310457056
    mean_lift_N: 0.013532473344445222
    mean_lift_gf: 1.379928247102244
    mean_drag_N: 0.009232067264049574
    lift_to_drag: 1.4658118227909562
    lift_coefficient: 1.49421017974825
    aero_power_W: 0.029289621835104505
    damping_power_W: 0.0006302273873213761
    input_power_W: 0.02992092105517742
    rotation_amplitude_deg: 66.21993030008858
    alpha_midstroke_deg: 25.2004063911408
    flip_phase_deg: -10.367587839685651
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20327582097357544, 0.13197002647503722]
    - [-0.20327582097357544, -0.13197002647503722]
    - [2.1757817563818303e-05, 1.9372430619893964e-05]
    - [2.1757817563818303e-05, -1.9372430619893964e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5822184402811336e-05}
  stable: true
  collocation_multipliers:
  - [-0.20327582097357544, 0.13197002647503722]
  - [-0.20327582097357544, -0.13197002647503722]
  - [2.1757817563818303e-05, 1.9372430619893964e-05]
  - [2.1757817563818303e-05, -1.9372430619893964e-05]
  arclength: 3.3175960092389056
  newton_iterations: 5
- parameter: 6.948170319049891
  frequency_hz: 6.94817031905
  initial_state: [0.9892394184111036, -0.8371024393864921, 15.58519225652908, 44.758995335373655]
  metrics:
    stroke_amplitude_deg: 59.81798571952245
    mean_lift_N: 0.013597908710578602
    mean_lift_gf: 1.3866007974770795
    mean_drag_N: 0.009269133457286168
    lift_to_drag: 1.4670097019576003
    lift_coefficient: 1.493413976831526
    aero_power_W: 0.029496501695238486
    damping_power_W: 0.0006336188302906477
    input_power_W: 0.030128918139211
    rotation_amplitude_deg: 66.22994103903777
    alpha_midstroke_deg: 25.134849326407736
    flip_phase_deg: -10.420135898389068
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.15506043123287555, 0.326178383845841]
    - [-0.15506043123287555, -0.326178383845841]
    - [0.0010006970481417098, 0.0]
    - [3.725659813781811e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.990804822718337e-05}
  stable: true
  collocation_multipliers:
  - [-0.15506043123287555, 0.326178383845841]
  - [-0.15506043123287555, -0.326178383845841]
  - [0.0010006970481417098, 0.0]
  - [3.725659813781811e-07, 0.0]
  arclength: 3.3386302653142503
  newton_iterations: 4
- parameter: 6.956435959247082
  frequency_hz: 6.95643595925
  initial_state: [0.9908142157515436, -0.8423002313833935, 15.721740262692926, 44.4953370838024]
  metrics:
    stroke_amplitude_deg: 59.952793909092094
    mean_lift_N: 0.013678005374964558
    mean_lift_gf: 1.3947683842050607
    mean_drag_N: 0.009309562392198028
    lift_to_drag: 1.4692425700296663
    lift_coefficient: 1.4919109613889676
    aero_power_W: 0.029733841317070193
    damping_power_W: 0.0006376937184595962
    input_power_W: 0.030372648439382748
    rotation_amplitude_deg: 66.23855825116671
    alpha_midstroke_deg: 25.058295267900252
    flip_phase_deg: -10.489493992982862
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.2043196346492401, 0.19952947986405511]
    - [-0.2043196346492401, -0.19952947986405511]
    - [0.0002205033212799388, 0.0]
    - [2.653923507751869e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.66581088633079e-05}
  stable: true
  collocation_multipliers:
  - [-0.2043196346492401, 0.19952947986405511]
  - [-0.2043196346492401, -0.19952947986405511]
  - [0.0002205033212799388, 0.0]
  - [2.653923507751869e-06, 0.0]
  arclength: 3.3659747982121986
  newton_iterations: 5
- parameter: 6.968130235224014
  frequency_hz: 6.96813023522
  initial_state: [0.992998183167159, -0.8497574018877573, 15.931008004678421, 44.12153483502031]
  metrics:
    stroke_amplitude_deg: 60.147578667477795
    mean_lift_N: 0.013796629802106376
    mean_lift_gf: 1.4068647093662336
    mean_drag_N: 0.009373462654463604
    lift_to_drag: 1.4718818766015436
    lift_coefficient: 1.490104638227344
    aero_power_W: 0.03010146801898892
    damping_power_W: 0.0006440236816105258
    input_power_W: 0.030744308885512654
    rotation_amplitude_deg: 66.25307911499368
    alpha_midstroke_deg: 25.08284732838277
    flip_phase_deg: -10.58053136813216
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.20449639685622917, 0.19728261160027658]
    - [-0.20449639685622917, -0.19728261160027658]
    - [0.0001327664690200299, 0.0]
    - [4.2660275343100315e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.847265167667402e-05}
  stable: true
  collocation_multipliers:
  - [-0.20449639685622917, 0.19728261160027658]
  - [-0.20449639685622917, -0.19728261160027658]
  - [0.0001327664690200299, 0.0]
  - [4.2660275343100315e-06, 0.0]
  arclength: 3.4015226909795313
  newton_iterations: 4
- parameter: 6.974871184710554
  frequency_hz: 6.97487118471
  initial_state: [0.9943854490009756, -0.8541395416420778, 16.043236882077643, 43.95932407433999]
  metrics:
    stroke_amplitude_deg: 60.26337683274861
    mean_lift_N: 0.01386294933794251
    mean_lift_gf: 1.4136274199591614
    mean_drag_N: 0.009404873317603864
    lift_to_drag: 1.4740176576322515
    lift_coefficient: 1.4886373035047376
    aero_power_W: 0.030293211957892408
    damping_power_W: 0.0006475490212862658
    input_power_W: 0.03094202393037678
    rotation_amplitude_deg: 66.26195352868321
    alpha_midstroke_deg: 25.027702400521697
    flip_phase_deg: -10.634365505830539
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.20024980198968995, 0.2180898025287418]
    - [-0.20024980198968995, -0.2180898025287418]
    - [0.00013003934713121725, 0.0]
    - [3.947071546012226e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.081669644330324e-05}
  stable: true
  collocation_multipliers:
  - [-0.20024980198968995, 0.2180898025287418]
  - [-0.20024980198968995, -0.2180898025287418]
  - [0.00013003934713121725, 0.0]
  - [3.947071546012226e-06, 0.0]
  arclength: 3.4246288212782976
  newton_iterations: 4
- parameter: 6.984712988103049
  frequency_hz: 6.9847129881
  initial_state: [0.996379497268991, -0.8607060764047374, 16.22439240234991, 43.69291366632225]
  metrics:
    stroke_amplitude_deg: 60.43778444420335
    mean_lift_N: 0.01396564631740922
    mean_lift_gf: 1.424099597457768
    mean_drag_N: 0.009459110590261374
    lift_to_drag: 1.4764227761315687
    lift_coefficient: 1.486823475485759
    aero_power_W: 0.030609730486145854
    damping_power_W: 0.0006533714267192398
    input_power_W: 0.03126158278699163
    rotation_amplitude_deg: 66.27750907010027
    alpha_midstroke_deg: 25.014400529638653
    flip_phase_deg: -10.709606048535521
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [-0.18135885908156044, 0.26930638612808133]
    - [-0.18135885908156044, -0.26930638612808133]
    - [7.713459159819625e-05, 0.0]
    - [5.337325831684478e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.8594016618335874e-05}
  stable: true
  collocation_multipliers:
  - [-0.18135885908156044, 0.26930638612808133]
  - [-0.18135885908156044, -0.26930638612808133]
  - [7.713459159819625e-05, 0.0]
  - [5.337325831684478e-06, 0.0]
  arclength: 3.4546667906666935
  newton_iterations: 4
- parameter: 6.996571054091321
  frequency_hz: 6.99657105409
  initial_state: [0.9989998026419186, -0.8687023011872052, 16.431965370630195, 43.46267590660916]
  metrics:
    stroke_amplitude_deg: 60.65520453891434
    mean_lift_N: 0.014087103379899168
    mean_lift_gf: 1.4364847710379351
    mean_drag_N: 0.009516672925764627
    lift_to_drag: 1.4802550733629762
    lift_coefficient: 1.4839785781098223
    aero_power_W: 0.03096377867197022
    damping_power_W: 0.0006602290532413564
    input_power_W: 0.03162485501939444
    rotation_amplitude_deg: 66.29209043153678
    alpha_midstroke_deg: 25.03032575233284
    flip_phase_deg: -10.799575941397547
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.20929948724637476, 0.22293066958470753]
    - [-0.20929948724637476, -0.22293066958470753]
    - [1.9048526320851422e-05, 9.119968428695474e-06]
    - [1.9048526320851422e-05, -9.119968428695474e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6792033745034782e-05}
  stable: true
  collocation_multipliers:
  - [-0.20929948724637476, 0.22293066958470753]
  - [-0.20929948724637476, -0.22293066958470753]
  - [1.9048526320851422e-05, 9.119968428695474e-06]
  - [1.9048526320851422e-05, -9.119968428695474e-06]
  arclength: 3.493716150871608
  newton_iterations: 5
- parameter: 7.013371106994935
  frequency_hz: 7.01337110699
  initial_state: [1.0027168155448096, -0.8799215722502279, 16.739010451138384, 43.142626221431655]
  metrics:
    stroke_amplitude_deg: 60.969076904054674
    mean_lift_N: 0.014264298414089488
    mean_lift_gf: 1.45455363596024
    mean_drag_N: 0.009603299208429601
    lift_to_drag: 1.4853539501891753
    lift_coefficient: 1.4800967600070454
    aero_power_W: 0.031492694434586035
    damping_power_W: 0.0006703571268673108
    input_power_W: 0.03216344896491681
    rotation_amplitude_deg: 66.31183201179259
    alpha_midstroke_deg: 25.016019482513723
    flip_phase_deg: -10.918117103779228
    flip_duration: 0.1795
    floquet_multipliers:
    - [-0.19400577344165315, 0.24721617758799933]
    - [-0.19400577344165315, -0.24721617758799933]
    - [-2.595655902968771e-06, 1.9760592431439345e-05]
    - [-2.595655902968771e-06, -1.9760592431439345e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.235574778990826e-05}
  stable: true
  collocation_multipliers:
  - [-0.19400577344165315, 0.24721617758799933]
  - [-0.19400577344165315, -0.24721617758799933]
  - [-2.595655902968771e-06, 1.9760592431439345e-05]
  - [-2.595655902968771e-06, -1.9760592431439345e-05]
  arclength: 3.5444803191379974
  newton_iterations: 5
- parameter: 7.023286101738556
  frequency_hz: 7.02328610174
  initial_state: [1.0050998862493388, -0.8866374047441732, 16.919889226032186, 43.011700819536664]
  metrics:
    stroke_amplitude_deg: 61.16408779725601
    mean_lift_N: 0.014370237041508109
    mean_lift_gf: 1.4653563695561795
    mean_drag_N: 0.009652723812529202
    lift_to_drag: 1.4887235272240558
    lift_coefficient: 1.4774159270666645
    aero_power_W: 0.03180207617772382
    damping_power_W: 0.0006766338682545831
    input_power_W: 0.03247937805979426
    rotation_amplitude_deg: 66.32908511285704
    alpha_midstroke_deg: 25.01340376483958
    flip_phase_deg: -10.985465318558553
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.07892510874007916, 0.3889254906265285]
    - [-0.07892510874007916, -0.3889254906265285]
    - [0.00011408303659135183, 0.0]
    - [2.1122675181257228e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.056732165960144e-05}
  stable: true
  collocation_multipliers:
  - [-0.07892510874007916, 0.3889254906265285]
  - [-0.07892510874007916, -0.3889254906265285]
  - [0.00011408303659135183, 0.0]
  - [2.1122675181257228e-06, 0.0]
  arclength: 3.5774770285111503
  newton_iterations: 4
- parameter: 7.037483643458254
  frequency_hz: 7.03748364346
  initial_state: [1.0083860222551804, -0.8958442654044402, 17.1847602047152, 42.79890161532203]
  metrics:
    stroke_amplitude_deg: 61.439668997453936
    mean_lift_N: 0.014523842721946647
    mean_lift_gf: 1.481019789831048
    mean_drag_N: 0.009726297770604065
    lift_to_drag: 1.493254994294157
    lift_coefficient: 1.4738781377097143
    aero_power_W: 0.03226028030441814
    damping_power_W: 0.000685434447792015
    input_power_W: 0.032945683281739885
    rotation_amplitude_deg: 66.34400289674979
    alpha_midstroke_deg: 24.988186294371772
    flip_phase_deg: -11.074226960188764
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.16856266974815515, 0.29968518033545394]
    - [-0.16856266974815515, -0.29968518033545394]
    - [-6.596634139406647e-06, 1.614172990800628e-05]
    - [-6.596634139406647e-06, -1.614172990800628e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.552228739620054e-07}
  stable: true
  collocation_multipliers:
  - [-0.16856266974815515, 0.29968518033545394]
  - [-0.16856266974815515, -0.29968518033545394]
  - [-6.596634139406647e-06, 1.614172990800628e-05]
  - [-6.596634139406647e-06, -1.614172990800628e-05]
  arclength: 3.6203727506962493
  newton_iterations: 4
- parameter: 7.05560888490549
  frequency_hz: 7.05560888491
  initial_state: [1.0128857603122083, -0.9072755492545264, 17.521810364867207, 42.62491821965725]
  metrics:
    stroke_amplitude_deg: 61.80695067859566
    mean_lift_N: 0.014722583504451891
    mean_lift_gf: 1.5012857096410996
    mean_drag_N: 0.009817965417669407
    lift_to_drag: 1.4995554453630113
    lift_coefficient: 1.4687671990469437
    aero_power_W: 0.03284304456341901
    damping_power_W: 0.0006969346250653261
    input_power_W: 0.03354010682345622
    rotation_amplitude_deg: 66.3677144268547
    alpha_midstroke_deg: 24.97969688476365
    flip_phase_deg: -11.176174894788225
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.17610146417073336, 0.2869572987487458]
    - [-0.17610146417073336, -0.2869572987487458]
    - [1.039934986117807e-05, 1.363958289077222e-05]
    - [1.039934986117807e-05, -1.363958289077222e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.805443213345614e-06}
  stable: true
  collocation_multipliers:
  - [-0.17610146417073336, 0.2869572987487458]
  - [-0.17610146417073336, -0.2869572987487458]
  - [1.039934986117807e-05, 1.363958289077222e-05]
  - [1.039934986117807e-05, -1.363958289077222e-05]
  arclength: 3.676137189536878
  newton_iterations: 5
- parameter: 7.0674796827531265
  frequency_hz: 7.06747968275
  initial_state: [1.0157242630679417, -0.9139760799979607, 17.73938009248194, 42.503723136632146]
  metrics:
    stroke_amplitude_deg: 62.040891821543525
    mean_lift_N: 0.014852585394551929
    mean_lift_gf: 1.5145422131463782
    mean_drag_N: 0.009877388714715446
    lift_to_drag: 1.503695543785209
    lift_coefficient: 1.4656471495892751
    aero_power_W: 0.033224976497754
    damping_power_W: 0.0007039798334034057
    input_power_W: 0.0339297385391244
    rotation_amplitude_deg: 66.38346461203287
    alpha_midstroke_deg: 24.97970527460043
    flip_phase_deg: -11.232564986324432
    flip_duration: 0.17175
    floquet_multipliers:
    - [-0.1880854946452658, 0.27220025860111585]
    - [-0.1880854946452658, -0.27220025860111585]
    - [1.6071893266070774e-05, 5.6096194603181205e-06]
    - [1.6071893266070774e-05, -5.6096194603181205e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3053757578772383e-05}
  stable: true
  collocation_multipliers:
  - [-0.1880854946452658, 0.27220025860111585]
  - [-0.1880854946452658, -0.27220025860111585]
  - [1.6071893266070774e-05, 5.6096194603181205e-06]
  - [1.6071893266070774e-05, -5.6096194603181205e-06]
  arclength: 3.712384074783287
  newton_iterations: 3
- parameter: 7.083445566447966
  frequency_hz: 7.08344556645
  initial_state: [1.0194980012762893, -0.9211917659666591, 18.028300389055655, 42.33813592151085]
  metrics:
    stroke_amplitude_deg: 62.35159069393695
    mean_lift_N: 0.015029393829103444
    mean_lift_gf: 1.5325716558767208
    mean_drag_N: 0.009961321277269723
    lift_to_drag: 1.5087751324112315
    lift_coefficient: 1.4617390162712254
    aero_power_W: 0.03375007582917566
    damping_power_W: 0.0007128405956042779
    input_power_W: 0.03446283770071391
    rotation_amplitude_deg: 66.40293368308993
    alpha_midstroke_deg: 24.97137000521962
    flip_phase_deg: -11.283639671111438
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.18329820346733872, 0.2631006660259343]
    - [-0.18329820346733872, -0.2631006660259343]
    - [0.0005883430260332671, 0.0]
    - [4.918811798290484e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2843175805177465e-06}
  stable: true
  collocation_multipliers:
  - [-0.18329820346733872, 0.2631006660259343]
  - [-0.18329820346733872, -0.2631006660259343]
  - [0.0005883430260332671, 0.0]
  - [4.918811798290484e-07, 0.0]
  arclength: 3.759505025603618
  newton_iterations: 4
- parameter: 7.0946581505765645
  frequency_hz: 7.09465815058
  initial_state: [1.021509803664865, -0.9222036318952251, 18.20476638155407, 42.08622188725573]
  metrics:
    stroke_amplitude_deg: 62.525883720722504
    mean_lift_N: 0.015147991772724594
    mean_lift_gf: 1.5446652804703536
    mean_drag_N: 0.010021653602658888
    lift_to_drag: 1.5115261785445882
    lift_coefficient: 1.4604443268816356
    aero_power_W: 0.034108043938233586
    damping_power_W: 0.0007163406014377121
    input_power_W: 0.03482530183639333
    rotation_amplitude_deg: 66.41321231033311
    alpha_midstroke_deg: 24.950135908034316
    flip_phase_deg: -11.279581291599317
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.21117502146177564, 0.2200783355163095]
    - [-0.21117502146177564, -0.2200783355163095]
    - [0.005450011569810162, 0.0]
    - [5.638589215469303e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6339950371260428e-05}
  stable: true
  collocation_multipliers:
  - [-0.21117502146177564, 0.2200783355163095]
  - [-0.21117502146177564, -0.2200783355163095]
  - [0.005450011569810162, 0.0]
  - [5.638589215469303e-08, 0.0]
  arclength: 3.7901336436368336
  newton_iterations: 4
- parameter: 7.109061201453533
  frequency_hz: 7.10906120145
  initial_state: [1.0225160250590581, -0.9174398702323826, 18.397773421612417, 41.201173535064235]
  metrics:
    stroke_amplitude_deg: 62.656337186911976
    mean_lift_N: 0.015290300278395038
    mean_lift_gf: 1.5591767095180349
    mean_drag_N: 0.010110256250634712
    lift_to_drag: 1.5123553646264036
    lift_coefficient: 1.4620898880619388
    aero_power_W: 0.034580242084467555
    damping_power_W: 0.0007163263876611522
    input_power_W: 0.03529745332601796
    rotation_amplitude_deg: 66.41888987638993
    alpha_midstroke_deg: 24.93141517432064
    flip_phase_deg: -11.242477012627463
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.20036416801214546, 0.1022380349099288]
    - [-0.20036416801214546, -0.1022380349099288]
    - [0.0024913656915060813, 0.0]
    - [2.174750426439663e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5068490949815298e-05}
  stable: true
  collocation_multipliers:
  - [-0.20036416801214546, 0.1022380349099288]
  - [-0.20036416801214546, -0.1022380349099288]
  - [0.0024913656915060813, 0.0]
  - [2.174750426439663e-07, 0.0]
  arclength: 3.8299508470800134
  newton_iterations: 8
- parameter: 7.115695002589932
  frequency_hz: 7.11569500259
  initial_state: [1.0229467799232226, -0.9167041091377293, 18.49734659375017, 40.7044804590671]
  metrics:
    stroke_amplitude_deg: 62.72034428530624
    mean_lift_N: 0.015357030318733162
    mean_lift_gf: 1.5659812799205806
    mean_drag_N: 0.010152243281196363
    lift_to_drag: 1.5126735927592405
    lift_coefficient: 1.4627439010704604
    aero_power_W: 0.034810346958636655
    damping_power_W: 0.0007170169080532981
    input_power_W: 0.03552755105090779
    rotation_amplitude_deg: 66.42352221871796
    alpha_midstroke_deg: 24.966842345061412
    flip_phase_deg: -11.251866340848899
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.18798167437619556, 0.16122165891400023]
    - [-0.18798167437619556, -0.16122165891400023]
    - [3.509903983855851e-05, 0.0]
    - [1.2504286141510166e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.268705900045852e-06}
  stable: true
  collocation_multipliers:
  - [-0.18798167437619556, 0.16122165891400023]
  - [-0.18798167437619556, -0.16122165891400023]
  - [3.509903983855851e-05, 0.0]
  - [1.2504286141510166e-05, 0.0]
  arclength: 3.8538411691459213
  newton_iterations: 4
- parameter: 7.124110637163677
  frequency_hz: 7.12411063716
  initial_state: [1.0236914912521118, -0.9173660578077516, 18.63184652505511, 40.10388035272496]
  metrics:
    stroke_amplitude_deg: 62.815728649279315
    mean_lift_N: 0.015443272681657948
    mean_lift_gf: 1.5747755534925738
    mean_drag_N: 0.010203212152042968
    lift_to_drag: 1.5135696927134632
    lift_coefficient: 1.4630319028188197
    aero_power_W: 0.03510311578974383
    damping_power_W: 0.0007187800485162154
    input_power_W: 0.03582230628688203
    rotation_amplitude_deg: 66.42998661225224
    alpha_midstroke_deg: 24.928851541450683
    flip_phase_deg: -11.28342367076941
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.17810989259280424, 0.16524860450616288]
    - [-0.17810989259280424, -0.16524860450616288]
    - [5.22999845694982e-05, 0.0]
    - [8.52951281294768e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.145790610737659e-05}
  stable: true
  collocation_multipliers:
  - [-0.17810989259280424, 0.16524860450616288]
  - [-0.17810989259280424, -0.16524860450616288]
  - [5.22999845694982e-05, 0.0]
  - [8.52951281294768e-06, 0.0]
  arclength: 3.884898587831602
  newton_iterations: 5
- parameter: 7.134998678416857
  frequency_hz: 7.13499867842
  initial_state: [1.0249401096279014, -0.920229013746705, 18.82023384877078, 39.39298797502026]
  metrics:
    stroke_amplitude_deg: 62.96040927697106
    mean_lift_N: 0.015558695109490997
    mean_lift_gf: 1.5865453655928372
    mean_drag_N: 0.010268461053776701
    lift_to_drag: 1.5151924935984995
    lift_coefficient: 1.462725600702886
    aero_power_W: 0.03549149546114259
    damping_power_W: 0.0007224044165596269
    input_power_W: 0.03621421679146464
    rotation_amplitude_deg: 66.4433026480308
    alpha_midstroke_deg: 24.926430345153396
    flip_phase_deg: -11.34459979137302
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.17164288551155926, 0.13848169433147034]
    - [-0.17164288551155926, -0.13848169433147034]
    - [-2.169470099989594e-05, 7.340259882248857e-06]
    - [-2.169470099989594e-05, -7.340259882248857e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.751087017787742e-06}
  stable: true
  collocation_multipliers:
  - [-0.17164288551155926, 0.13848169433147034]
  - [-0.17164288551155926, -0.13848169433147034]
  - [-2.169470099989594e-05, 7.340259882248857e-06]
  - [-2.169470099989594e-05, -7.340259882248857e-06]
  arclength: 3.9252732321229864
  newton_iterations: 5
- parameter: 7.1498729372669825
  frequency_hz: 7.14987293727
  initial_state: [1.0270025352335512, -0.9263140820454887, 19.093657272837415, 38.541840046287746]
  metrics:
    stroke_amplitude_deg: 63.18385442187764
    mean_lift_N: 0.015721174973830992
    mean_lift_gf: 1.603113700787832
    mean_drag_N: 0.010355733441261903
    lift_to_drag: 1.5181131363608449
    lift_coefficient: 1.4614659225055444
    aero_power_W: 0.036030890305945806
    damping_power_W: 0.000728754400956192
    input_power_W: 0.03676128040372556
    rotation_amplitude_deg: 66.45438417811421
    alpha_midstroke_deg: 24.943378941060597
    flip_phase_deg: -11.445413958600001
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13036029085021478, 0.2805474461306962]
    - [-0.13036029085021478, -0.2805474461306962]
    - [0.0014054180710226685, 0.0]
    - [1.8048316716460909e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.449509934360529e-05}
  stable: true
  collocation_multipliers:
  - [-0.13036029085021478, 0.2805474461306962]
  - [-0.13036029085021478, -0.2805474461306962]
  - [0.0014054180710226685, 0.0]
  - [1.8048316716460909e-07, 0.0]
  arclength: 3.977760269701786
  newton_iterations: 6
- parameter: 7.164554428231639
  frequency_hz: 7.16455442823
  initial_state: [1.0293392077192567, -0.9338998998113369, 19.37887927671029, 37.79530166534807]
  metrics:
    stroke_amplitude_deg: 63.42716098531708
    mean_lift_N: 0.015887024391412524
    mean_lift_gf: 1.6200256347899153
    mean_drag_N: 0.010442518887116677
    lift_to_drag: 1.5213785642286877
    lift_coefficient: 1.4595743258355267
    aero_power_W: 0.03657995221568355
    damping_power_W: 0.0007363863505572223
    input_power_W: 0.03731735297015237
    rotation_amplitude_deg: 66.47202194172135
    alpha_midstroke_deg: 24.9542571671948
    flip_phase_deg: -11.555390886279064
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.07761925733882158, 0.33905158887657055]
    - [-0.07761925733882158, -0.33905158887657055]
    - [0.0026192844299921993, 0.0]
    - [7.02412387106413e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.718316897795557e-05}
  stable: true
  collocation_multipliers:
  - [-0.07761925733882158, 0.33905158887657055]
  - [-0.07761925733882158, -0.33905158887657055]
  - [0.0026192844299921993, 0.0]
  - [7.02412387106413e-08, 0.0]
  arclength: 4.030247307280586
  newton_iterations: 5
- parameter: 7.185214712220454
  frequency_hz: 7.18521471222
  initial_state: [1.0329868594103717, -0.9459836336150036, 19.792864841535835, 36.8985682828917]
  metrics:
    stroke_amplitude_deg: 63.79453061548251
    mean_lift_N: 0.016126127777101127
    mean_lift_gf: 1.6444073946863738
    mean_drag_N: 0.010562710804684879
    lift_to_drag: 1.5267035210268851
    lift_coefficient: 1.4561170064868973
    aero_power_W: 0.03736201471120193
    damping_power_W: 0.0007483084092549308
    input_power_W: 0.03811145683367832
    rotation_amplitude_deg: 66.50172842514029
    alpha_midstroke_deg: 24.900987382282075
    flip_phase_deg: -11.713278180387341
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18723850926286953, 0.09450820529724994]
    - [-0.18723850926286953, -0.09450820529724994]
    - [0.00021776913582822254, 0.0]
    - [2.2132817853914926e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.974730738869234e-05}
  stable: true
  collocation_multipliers:
  - [-0.18723850926286953, 0.09450820529724994]
  - [-0.18723850926286953, -0.09450820529724994]
  - [0.00021776913582822254, 0.0]
  - [2.2132817853914926e-06, 0.0]
  arclength: 4.098480456133026
  newton_iterations: 5
- parameter: 7.214668106432933
  frequency_hz: 7.21466810643
  initial_state: [1.038664669276804, -0.9645248475595051, 20.405152223239675, 35.859099197097905]
  metrics:
    stroke_amplitude_deg: 64.35414634009383
    mean_lift_N: 0.01647809555141303
    mean_lift_gf: 1.6802981192775344
    mean_drag_N: 0.010732668298669428
    lift_to_drag: 1.5353214217433595
    lift_coefficient: 1.450219719215135
    aero_power_W: 0.038504202279552244
    damping_power_W: 0.0007667348557211153
    input_power_W: 0.03927383310412267
    rotation_amplitude_deg: 66.53912876966254
    alpha_midstroke_deg: 24.888748160845054
    flip_phase_deg: -11.928176820781776
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.17016782770836641, 0.20364249922769412]
    - [-0.17016782770836641, -0.20364249922769412]
    - [0.00015797190260710217, 0.0]
    - [1.733550519018474e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.373787125980408e-05}
  stable: true
  collocation_multipliers:
  - [-0.17016782770836641, 0.20364249922769412]
  - [-0.17016782770836641, -0.20364249922769412]
  - [0.00015797190260710217, 0.0]
  - [1.733550519018474e-06, 0.0]
  arclength: 4.1871835496411975
  newton_iterations: 5
- parameter: 7.225037033155542
  frequency_hz: 7.22503703316
  initial_state: [1.0407667233861804, -0.9714104066445595, 20.638546400797633, 35.520772932770974]
  metrics:
    stroke_amplitude_deg: 64.56491689836187
    mean_lift_N: 0.016609155726633414
    mean_lift_gf: 1.6936625378323293
    mean_drag_N: 0.010799047846600178
    lift_to_drag: 1.538020384997406
    lift_coefficient: 1.4480607447148426
    aero_power_W: 0.03894366620292744
    damping_power_W: 0.0007741428001237921
    input_power_W: 0.03971571983451403
    rotation_amplitude_deg: 66.55169666241058
    alpha_midstroke_deg: 24.935851063538202
    flip_phase_deg: -12.00005815490859
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.09994736017150516, 0.29891272520106255]
    - [-0.09994736017150516, -0.29891272520106255]
    - [0.00013060133967641774, 0.0]
    - [1.3978960516962964e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.260306362082526e-05}
  stable: true
  collocation_multipliers:
  - [-0.09994736017150516, 0.29891272520106255]
  - [-0.09994736017150516, -0.29891272520106255]
  - [0.00013060133967641774, 0.0]
  - [1.3978960516962964e-06, 0.0]
  arclength: 4.216012055031353
  newton_iterations: 5
- parameter: 7.2359996111937495
  frequency_hz: 7.23599961119
  initial_state: [1.0431412374855489, -0.9786445478112525, 20.874612058603557, 35.24738647860303]
  metrics:
    stroke_amplitude_deg: 64.79082404717438
    mean_lift_N: 0.01674528123918771
    mean_lift_gf: 1.707543477047484
    mean_drag_N: 0.010861796175606616
    lift_to_drag: 1.54166778389694
    lift_coefficient: 1.4453763365516197
    aero_power_W: 0.039380387697639435
    damping_power_W: 0.0007815691831021177
    input_power_W: 0.040161281204912636
    rotation_amplitude_deg: 66.56476900940153
    alpha_midstroke_deg: 24.88046869298373
    flip_phase_deg: -12.072325158149386
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.010894577735936214, 0.39923636903688764]
    - [0.010894577735936214, -0.39923636903688764]
    - [-7.939017548037916e-06, 6.975780508945942e-06]
    - [-7.939017548037916e-06, -6.975780508945942e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.68240606037913e-05}
  stable: true
  collocation_multipliers:
  - [0.010894577735936214, 0.39923636903688764]
  - [0.010894577735936214, -0.39923636903688764]
  - [-7.939017548037916e-06, 6.975780508945942e-06]
  - [-7.939017548037916e-06, -6.975780508945942e-06]
  arclength: 4.253489112038555
  newton_iterations: 5
- parameter: 7.25469876159983
  frequency_hz: 7.2546987616
  initial_state: [1.0470179363981842, -0.9900945687262226, 21.285026029029208, 34.787409668808415]
  metrics:
    stroke_amplitude_deg: 65.1714792847893
    mean_lift_N: 0.01698131381923253
    mean_lift_gf: 1.7316121019137556
    mean_drag_N: 0.010974411236448253
    lift_to_drag: 1.5473553390120949
    lift_coefficient: 1.44121884978727
    aero_power_W: 0.04015346438856911
    damping_power_W: 0.0007941589139685371
    input_power_W: 0.04094421482687476
    rotation_amplitude_deg: 66.59218927232796
    alpha_midstroke_deg: 24.909295948815505
    flip_phase_deg: -12.179368577873289
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.02710692488626703, 0.3600227299689235]
    - [-0.02710692488626703, -0.3600227299689235]
    - [0.0002324203310323427, 0.0]
    - [5.470413647291609e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.324681953955675e-05}
  stable: true
  collocation_multipliers:
  - [-0.02710692488626703, 0.3600227299689235]
  - [-0.02710692488626703, -0.3600227299689235]
  - [0.0002324203310323427, 0.0]
  - [5.470413647291609e-07, 0.0]
  arclength: 4.302209286147918
  newton_iterations: 7
- parameter: 7.263265209133125
  frequency_hz: 7.26326520913
  initial_state: [1.049062591399467, -0.9949208473068818, 21.45618531846215, 34.725410503921104]
  metrics:
    stroke_amplitude_deg: 65.35119649525835
    mean_lift_N: 0.01708619887352989
    mean_lift_gf: 1.7423074009503643
    mean_drag_N: 0.011016522339263587
    lift_to_drag: 1.5509612151044792
    lift_coefficient: 1.438755964632212
    aero_power_W: 0.04046668693513045
    damping_power_W: 0.0007992405963084734
    input_power_W: 0.041270278302881006
    rotation_amplitude_deg: 66.59802568453895
    alpha_midstroke_deg: 24.89856988984482
    flip_phase_deg: -12.216842302365878
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.15998350147501866, 0.17551607206402536]
    - [-0.15998350147501866, -0.17551607206402536]
    - [0.0010303653972810495, 0.0]
    - [2.7164128497408293e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010542142241336367}
  stable: true
  collocation_multipliers:
  - [-0.15998350147501866, 0.17551607206402536]
  - [-0.15998350147501866, -0.17551607206402536]
  - [0.0010303653972810495, 0.0]
  - [2.7164128497408293e-07, 0.0]
  arclength: 4.331441390613536
  newton_iterations: 5
- parameter: 7.270417129606455
  frequency_hz: 7.27041712961
  initial_state: [1.0504381996406607, -0.9984043848368215, 21.619331271351026, 34.559555742266454]
  metrics:
    stroke_amplitude_deg: 65.49407152981219
    mean_lift_N: 0.017180020220335303
    mean_lift_gf: 1.7518745157964548
    mean_drag_N: 0.011065445493763287
    lift_to_drag: 1.5525827884668824
    lift_coefficient: 1.4375190380350984
    aero_power_W: 0.04078689414165132
    damping_power_W: 0.0008039236124724557
    input_power_W: 0.04158994357118455
    rotation_amplitude_deg: 66.60802881302489
    alpha_midstroke_deg: 24.859662636376367
    flip_phase_deg: -12.242790959195718
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.02594614708192837, 0.41295044791561886]
    - [-0.02594614708192837, -0.41295044791561886]
    - [0.0013036504827476146, 0.0]
    - [6.861979989375191e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1019094140651868e-05}
  stable: true
  collocation_multipliers:
  - [-0.02594614708192837, 0.41295044791561886]
  - [-0.02594614708192837, -0.41295044791561886]
  - [0.0013036504827476146, 0.0]
  - [6.861979989375191e-08, 0.0]
  arclength: 4.350442258516188
  newton_iterations: 5
- parameter: 7.282688233451983
  frequency_hz: 7.28268823345
  initial_state: [1.0525483484112095, -1.0012258587210965, 21.854984167248315, 34.376800328783204]
  metrics:
    stroke_amplitude_deg: 65.70501682326025
    mean_lift_N: 0.01732934579022201
    mean_lift_gf: 1.767101486259019
    mean_drag_N: 0.011137258095063645
    lift_to_drag: 1.5559795456210965
    lift_coefficient: 1.43586708527248
    aero_power_W: 0.0412628634585028
    damping_power_W: 0.0008089366678917361
    input_power_W: 0.042074583029308874
    rotation_amplitude_deg: 66.61953498716805
    alpha_midstroke_deg: 24.87950046672803
    flip_phase_deg: -12.25168855172181
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.06970296809635047, 0.07304099795520813]
    - [-0.06970296809635047, -0.07304099795520813]
    - [0.04867264867569333, 0.0]
    - [2.9575263174699327e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.614213888695869e-05}
  stable: true
  collocation_multipliers:
  - [-0.06970296809635047, 0.07304099795520813]
  - [-0.06970296809635047, -0.07304099795520813]
  - [0.04867264867569333, 0.0]
  - [2.9575263174699327e-08, 0.0]
  arclength: 4.375143386789635
  newton_iterations: 8
- parameter: 7.290156425127353
  frequency_hz: 7.29015642513
  initial_state: [1.0533296646165535, -0.9999713789078477, 21.991805882317855, 34.173919913365886]
  metrics:
    stroke_amplitude_deg: 65.80415063547295
    mean_lift_N: 0.017420012164844914
    mean_lift_gf: 1.7763468834765097
    mean_drag_N: 0.011190645714489274
    lift_to_drag: 1.5566583563886813
    lift_coefficient: 1.4360870145291833
    aero_power_W: 0.04157470969713561
    damping_power_W: 0.0008105095807193817
    input_power_W: 0.04238420586609556
    rotation_amplitude_deg: 66.6256830186273
    alpha_midstroke_deg: 24.854366094322447
    flip_phase_deg: -12.227672676758193
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.1052268141186003, 0.34740924776440474]
    - [-0.1052268141186003, -0.34740924776440474]
    - [0.016832844513431554, 0.0]
    - [6.4752981411846196e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3910127339258333e-05}
  stable: true
  collocation_multipliers:
  - [-0.1052268141186003, 0.34740924776440474]
  - [-0.1052268141186003, -0.34740924776440474]
  - [0.016832844513431554, 0.0]
  - [6.4752981411846196e-09, 0.0]
  arclength: 4.389964063753704
  newton_iterations: 7
- parameter: 7.293013830229599
  frequency_hz: 7.29301383023
  initial_state: [1.0534970193602802, -0.9988146985737397, 22.042182207732637, 34.05272791428761]
  metrics:
    stroke_amplitude_deg: 65.83451525343675
    mean_lift_N: 0.01745444082902546
    mean_lift_gf: 1.7798576301821174
    mean_drag_N: 0.01121330978875865
    lift_to_drag: 1.5565824148124
    lift_coefficient: 1.4364719596581672
    aero_power_W: 0.041698774936108386
    damping_power_W: 0.0008107782024887781
    input_power_W: 0.04250559743664273
    rotation_amplitude_deg: 66.6270064897161
    alpha_midstroke_deg: 24.853572913854155
    flip_phase_deg: -12.213849503642367
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.10507102790547318, 0.1496117172741812]
    - [-0.10507102790547318, -0.1496117172741812]
    - [0.004478571199638197, 0.0]
    - [9.455569762786192e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.306308328761789e-05}
  stable: true
  collocation_multipliers:
  - [-0.10507102790547318, 0.1496117172741812]
  - [-0.10507102790547318, -0.1496117172741812]
  - [0.004478571199638197, 0.0]
  - [9.455569762786192e-08, 0.0]
  arclength: 4.398856469932144
  newton_iterations: 3
- parameter: 7.29684383934733
  frequency_hz: 7.29684383935
  initial_state: [1.0536485765544865, -0.9965842252488321, 22.092852370153768, 33.87108478892892]
  metrics:
    stroke_amplitude_deg: 65.86383264876886
    mean_lift_N: 0.017495042737781383
    mean_lift_gf: 1.7839978726457437
    mean_drag_N: 0.011237218755900502
    lift_to_drag: 1.5568837020810855
    lift_coefficient: 1.4370221989946599
    aero_power_W: 0.041832431048360354
    damping_power_W: 0.0008101505440065051
    input_power_W: 0.042641153374319354
    rotation_amplitude_deg: 66.6289904787905
    alpha_midstroke_deg: 24.898361731648055
    flip_phase_deg: -12.193670698716987
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.011736849871886338, 0.043884564104792745]
    - [-0.011736849871886338, -0.043884564104792745]
    - [0.03698025142445085, 0.0]
    - [1.792149820160775e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3493888755002785e-05}
  stable: true
  collocation_multipliers:
  - [-0.011736849871886338, 0.043884564104792745]
  - [-0.011736849871886338, -0.043884564104792745]
  - [0.03698025142445085, 0.0]
  - [1.792149820160775e-07, 0.0]
  arclength: 4.410416597964118
  newton_iterations: 3
- parameter: 7.301242258828874
  frequency_hz: 7.30124225883
  initial_state: [1.0538153357295525, -0.99415035966833, 22.14426431048094, 33.614287640919734]
  metrics:
    stroke_amplitude_deg: 65.89458896414273
    mean_lift_N: 0.017538874125695707
    mean_lift_gf: 1.7884674303350998
    mean_drag_N: 0.011260534232451573
    lift_to_drag: 1.5575525782027886
    lift_coefficient: 1.437544370310597
    aero_power_W: 0.041969692461143286
    damping_power_W: 0.0008091667563779231
    input_power_W: 0.0427844171762983
    rotation_amplitude_deg: 66.62401071753455
    alpha_midstroke_deg: 24.866214618084072
    flip_phase_deg: -12.179063355167887
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.09651450629698896, 0.08699949670974627]
    - [-0.09651450629698896, -0.08699949670974627]
    - [0.0019601788701340316, 0.0]
    - [4.1783882702463433e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012990614676808653}
  stable: true
  collocation_multipliers:
  - [-0.09651450629698896, 0.08699949670974627]
  - [-0.09651450629698896, -0.08699949670974627]
  - [0.0019601788701340316, 0.0]
  - [4.1783882702463433e-07, 0.0]
  arclength: 4.425444764405683
  newton_iterations: 4
- parameter: 7.306197155998151
  frequency_hz: 7.306197156
  initial_state: [1.054097443311111, -0.9939620164988585, 22.258620927952027, 33.236846843672616]
  metrics:
    stroke_amplitude_deg: 65.96145632208531
    mean_lift_N: 0.0176051093954532
    mean_lift_gf: 1.7952215481793679
    mean_drag_N: 0.01130778774246792
    lift_to_drag: 1.5569012963813282
    lift_coefficient: 1.438096579387033
    aero_power_W: 0.04223584758024905
    damping_power_W: 0.0008113890371474006
    input_power_W: 0.0430395207740618
    rotation_amplitude_deg: 66.63377515244316
    alpha_midstroke_deg: 24.842796260110184
    flip_phase_deg: -12.185837540116205
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.10708501024461486, 0.3710798172566751]
    - [-0.10708501024461486, -0.3710798172566751]
    - [0.00116885035872264, 0.0]
    - [7.76343610010059e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017927344905062918}
  stable: true
  collocation_multipliers:
  - [-0.10708501024461486, 0.3710798172566751]
  - [-0.10708501024461486, -0.3710798172566751]
  - [0.00116885035872264, 0.0]
  - [7.76343610010059e-08, 0.0]
  arclength: 4.444981380779718
  newton_iterations: 5
- parameter: 7.316065119902139
  frequency_hz: 7.3160651199
  initial_state: [1.0548797824355902, -0.9931679874572192, 22.41408260251726, 32.56320004970903]
  metrics:
    stroke_amplitude_deg: 66.07282322765543
    mean_lift_N: 0.01771275870757385
    mean_lift_gf: 1.8061987230679029
    mean_drag_N: 0.01136274372283782
    lift_to_drag: 1.55884521728438
    lift_coefficient: 1.4381292662581868
    aero_power_W: 0.04259271003698616
    damping_power_W: 0.0008125735275034262
    input_power_W: 0.043407854564816946
    rotation_amplitude_deg: 66.64034581012469
    alpha_midstroke_deg: 24.847769063822323
    flip_phase_deg: -12.212009486166608
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.02777440995035997, 0.40309863097852916]
    - [-0.02777440995035997, -0.40309863097852916]
    - [0.001660190920512924, 0.0]
    - [4.952180800522762e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.922891958453358e-05}
  stable: true
  collocation_multipliers:
  - [-0.02777440995035997, 0.40309863097852916]
  - [-0.02777440995035997, -0.40309863097852916]
  - [0.001660190920512924, 0.0]
  - [4.952180800522762e-08, 0.0]
  arclength: 4.470378982065964
  newton_iterations: 6
- parameter: 7.3257654717005884
  frequency_hz: 7.3257654717
  initial_state: [1.055873957885456, -0.994903913781862, 22.599457863881664, 31.908150721589813]
  metrics:
    stroke_amplitude_deg: 66.21007865227892
    mean_lift_N: 0.017828044727634614
    mean_lift_gf: 1.817954625446469
    mean_drag_N: 0.01142339212798977
    lift_to_drag: 1.5606611878403496
    lift_coefficient: 1.4376794221517002
    aero_power_W: 0.042993432755928866
    damping_power_W: 0.0008159463687007335
    input_power_W: 0.043815191091457074
    rotation_amplitude_deg: 66.64475507904281
    alpha_midstroke_deg: 24.882699221195736
    flip_phase_deg: -12.260696448725724
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.01727910148047393, 0.36648401812700426]
    - [-0.01727910148047393, -0.36648401812700426]
    - [0.004084720130254534, 0.0]
    - [2.3617047291415208e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013264730068946173}
  stable: true
  collocation_multipliers:
  - [-0.01727910148047393, 0.36648401812700426]
  - [-0.01727910148047393, -0.36648401812700426]
  - [0.004084720130254534, 0.0]
  - [2.3617047291415208e-08, 0.0]
  arclength: 4.495776583352209
  newton_iterations: 5
- parameter: 7.336690837069349
  frequency_hz: 7.33669083707
  initial_state: [1.0571621597709464, -0.9982252348130085, 22.821602639731694, 31.20526220038435]
  metrics:
    stroke_amplitude_deg: 66.3803148939599
    mean_lift_N: 0.017962115504750097
    mean_lift_gf: 1.8316260399575897
    mean_drag_N: 0.011492645127942156
    lift_to_drag: 1.5629226609528444
    lift_coefficient: 1.4367824091203778
    aero_power_W: 0.0434624288898669
    damping_power_W: 0.0008208788043187757
    input_power_W: 0.04429043896019945
    rotation_amplitude_deg: 66.65872609552892
    alpha_midstroke_deg: 24.84541525244198
    flip_phase_deg: -12.326940215224392
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.05950939394618779, 0.3097763470868613]
    - [-0.05950939394618779, -0.3097763470868613]
    - [0.0018342890724514212, 0.0]
    - [6.793729323164685e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016101140971264756}
  stable: true
  collocation_multipliers:
  - [-0.05950939394618779, 0.3097763470868613]
  - [-0.05950939394618779, -0.3097763470868613]
  - [0.0018342890724514212, 0.0]
  - [6.793729323164685e-08, 0.0]
  arclength: 4.528793465024329
  newton_iterations: 5
- parameter: 7.3475637580217334
  frequency_hz: 7.34756375802
  initial_state: [1.05857079709795, -1.0025364118041218, 23.056529637607756, 30.52607395477856]
  metrics:
    stroke_amplitude_deg: 66.56344063893766
    mean_lift_N: 0.018100088557387838
    mean_lift_gf: 1.8456953758304657
    mean_drag_N: 0.011564234151090643
    lift_to_drag: 1.5651783179849212
    lift_coefficient: 1.4356051891787025
    aero_power_W: 0.043950817483371804
    damping_power_W: 0.0008266817650248246
    input_power_W: 0.0447842001952377
    rotation_amplitude_deg: 66.67030587248279
    alpha_midstroke_deg: 24.8806723223853
    flip_phase_deg: -12.40045744423622
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.05462279398136582, 0.30689327122455795]
    - [-0.05462279398136582, -0.30689327122455795]
    - [0.0022102324281736536, 0.0]
    - [5.529642710746936e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014962747602626875}
  stable: true
  collocation_multipliers:
  - [-0.05462279398136582, 0.30689327122455795]
  - [-0.05462279398136582, -0.30689327122455795]
  - [0.0022102324281736536, 0.0]
  - [5.529642710746936e-08, 0.0]
  arclength: 4.571715411198083
  newton_iterations: 4
- parameter: 7.36111889630619
  frequency_hz: 7.36111889631
  initial_state: [1.0604711460873042, -1.0089862847031947, 23.366865762745142, 29.708924709042694]
  metrics:
    stroke_amplitude_deg: 66.8083289830982
    mean_lift_N: 0.01827850286288866
    mean_lift_gf: 1.8638885718251041
    mean_drag_N: 0.01165732851819417
    lift_to_drag: 1.5679838510479047
    lift_coefficient: 1.4338519416105118
    aero_power_W: 0.04459101172927425
    damping_power_W: 0.0008351414629631183
    input_power_W: 0.045427741562846374
    rotation_amplitude_deg: 66.6901052584173
    alpha_midstroke_deg: 24.849413814624032
    flip_phase_deg: -12.498505725784147
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.0647571960510049, 0.36203714634463585]
    - [0.0647571960510049, -0.36203714634463585]
    - [0.0066992754941044225, 0.0]
    - [1.2610211452131107e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.496477162102912e-05}
  stable: true
  collocation_multipliers:
  - [0.0647571960510049, 0.36203714634463585]
  - [0.0647571960510049, -0.36203714634463585]
  - [0.0066992754941044225, 0.0]
  - [1.2610211452131107e-08, 0.0]
  arclength: 4.627513941223964
  newton_iterations: 4
- parameter: 7.3859968537811955
  frequency_hz: 7.38599685378
  initial_state: [1.0641804186218031, -1.0220306427418204, 23.949477330290588, 28.367314484456934]
  metrics:
    stroke_amplitude_deg: 67.27739465022105
    mean_lift_N: 0.018612094743330962
    mean_lift_gf: 1.8979054767255854
    mean_drag_N: 0.011825367731457002
    lift_to_drag: 1.5739125552789694
    lift_coefficient: 1.43005012218517
    aero_power_W: 0.045780725220050965
    damping_power_W: 0.0008515148036067042
    input_power_W: 0.04662730467415628
    rotation_amplitude_deg: 66.7248981349497
    alpha_midstroke_deg: 24.853008930093782
    flip_phase_deg: -12.676220817703003
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.029984635870623905, 0.3161165376400896]
    - [-0.029984635870623905, -0.3161165376400896]
    - [0.0016172283104497996, 0.0]
    - [6.50973335449283e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010584676802311015}
  stable: true
  collocation_multipliers:
  - [-0.029984635870623905, 0.3161165376400896]
  - [-0.029984635870623905, -0.3161165376400896]
  - [0.0016172283104497996, 0.0]
  - [6.50973335449283e-08, 0.0]
  arclength: 4.700052030257609
  newton_iterations: 8
- parameter: 7.396386649328436
  frequency_hz: 7.39638664933
  initial_state: [1.0657861302632325, -1.0278579864990953, 24.204425731808115, 27.840973550630935]
  metrics:
    stroke_amplitude_deg: 67.48266296940507
    mean_lift_N: 0.018756199516775603
    mean_lift_gf: 1.9126000741104865
    mean_drag_N: 0.011898781833513025
    lift_to_drag: 1.5763125821795134
    lift_coefficient: 1.428347169875218
    aero_power_W: 0.046302426026097035
    damping_power_W: 0.0008590061925978458
    input_power_W: 0.04715042172314462
    rotation_amplitude_deg: 66.73927939983838
    alpha_midstroke_deg: 24.83285236311356
    flip_phase_deg: -12.748806433711193
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.07407663691172672, 0.37198002824663595]
    - [0.07407663691172672, -0.37198002824663595]
    - [0.0014762670472836415, 0.0]
    - [4.8371777547082225e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023351849565446365}
  stable: true
  collocation_multipliers:
  - [0.07407663691172672, 0.37198002824663595]
  - [0.07407663691172672, -0.37198002824663595]
  - [0.0014762670472836415, 0.0]
  - [4.8371777547082225e-08, 0.0]
  arclength: 4.7435748836777964
  newton_iterations: 3
- parameter: 7.40676663515014
  frequency_hz: 7.40676663515
  initial_state: [1.0678540922426554, -1.0342069113179595, 24.419821955787558, 27.48472124825687]
  metrics:
    stroke_amplitude_deg: 67.69165022504681
    mean_lift_N: 0.01888858426603803
    mean_lift_gf: 1.9260995616278778
    mean_drag_N: 0.011947117990626692
    lift_to_drag: 1.581015963921791
    lift_coefficient: 1.4255565589314954
    aero_power_W: 0.04671534380631204
    damping_power_W: 0.0008650288023416401
    input_power_W: 0.04758856048051017
    rotation_amplitude_deg: 66.74978365237914
    alpha_midstroke_deg: 24.826059591409688
    flip_phase_deg: -12.825183223389441
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.0791487371651848, 0.3415884504983771]
    - [0.0791487371651848, -0.3415884504983771]
    - [0.001118320489405535, 0.0]
    - [6.989605544092759e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017205546404044293}
  stable: true
  collocation_multipliers:
  - [0.0791487371651848, 0.3415884504983771]
  - [0.0791487371651848, -0.3415884504983771]
  - [0.001118320489405535, 0.0]
  - [6.989605544092759e-08, 0.0]
  arclength: 4.757719811039357
  newton_iterations: 5
- parameter: 7.409542638780378
  frequency_hz: 7.40954263878
  initial_state: [1.06810402073819, -1.0356143758806347, 24.5084390972039, 27.293822794146745]
  metrics:
    stroke_amplitude_deg: 67.74798863399515
    mean_lift_N: 0.018933754376718827
    mean_lift_gf: 1.9307056310481996
    mean_drag_N: 0.011978245421031385
    lift_to_drag: 1.5806784475692048
    lift_coefficient: 1.42552124744478
    aero_power_W: 0.04690885702368856
    damping_power_W: 0.0008678119028719033
    input_power_W: 0.047771944541752695
    rotation_amplitude_deg: 66.75467692514935
    alpha_midstroke_deg: 24.80765199780094
    flip_phase_deg: -12.840793442866701
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.020793748530873277, 0.3485823509601959]
    - [0.020793748530873277, -0.3485823509601959]
    - [0.0005633111936092633, 0.0]
    - [1.414091942313666e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.889454685359259e-05}
  stable: true
  collocation_multipliers:
  - [0.020793748530873277, 0.3485823509601959]
  - [0.020793748530873277, -0.3485823509601959]
  - [0.0005633111936092633, 0.0]
  - [1.414091942313666e-07, 0.0]
  arclength: 4.776108216609386
  newton_iterations: 3
- parameter: 7.418348890736854
  frequency_hz: 7.41834889074
  initial_state: [1.0698561892570888, -1.0409835471586943, 24.70005636198006, 27.0247377288012]
  metrics:
    stroke_amplitude_deg: 67.92959411372797
    mean_lift_N: 0.019049679224965678
    mean_lift_gf: 1.9425266757726316
    mean_drag_N: 0.012023030915760364
    lift_to_drag: 1.5844323580665876
    lift_coefficient: 1.4232057495004466
    aero_power_W: 0.04727989970226537
    damping_power_W: 0.0008732110382758086
    input_power_W: 0.048161781689663036
    rotation_amplitude_deg: 66.76205931294149
    alpha_midstroke_deg: 24.837946853041434
    flip_phase_deg: -12.899646702793593
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.002313854045189966, 0.33088648469863013]
    - [0.002313854045189966, -0.33088648469863013]
    - [0.00018573941554247487, 0.0]
    - [4.6688700403092576e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018003796407966243}
  stable: true
  collocation_multipliers:
  - [0.002313854045189966, 0.33088648469863013]
  - [0.002313854045189966, -0.33088648469863013]
  - [0.00018573941554247487, 0.0]
  - [4.6688700403092576e-07, 0.0]
  arclength: 4.800013143850424
  newton_iterations: 4
- parameter: 7.425390358794636
  frequency_hz: 7.42539035879
  initial_state: [1.070824960484932, -1.0448134673321343, 24.89517221803565, 26.673993981642074]
  metrics:
    stroke_amplitude_deg: 68.07473218955842
    mean_lift_N: 0.019155856925834974
    mean_lift_gf: 1.9533537880759457
    mean_drag_N: 0.012083693651199066
    lift_to_drag: 1.5852650256433913
    lift_coefficient: 1.4223408827471649
    aero_power_W: 0.04769183284202818
    damping_power_W: 0.0008791816863475633
    input_power_W: 0.04856462725406121
    rotation_amplitude_deg: 66.77765760547608
    alpha_midstroke_deg: 24.800553397872246
    flip_phase_deg: -12.94014234259029
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1550894228841298, 0.14230065527292585]
    - [-0.1550894228841298, -0.14230065527292585]
    - [0.00036129616124776296, 0.0]
    - [5.718810052018567e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013152112300008102}
  stable: true
  collocation_multipliers:
  - [-0.1550894228841298, 0.14230065527292585]
  - [-0.1550894228841298, -0.14230065527292585]
  - [0.00036129616124776296, 0.0]
  - [5.718810052018567e-07, 0.0]
  arclength: 4.831089549263773
  newton_iterations: 3
- parameter: 7.429452377531572
  frequency_hz: 7.42945237753
  initial_state: [1.0717440987159552, -1.0472514632574221, 24.97450688420391, 26.620753389297406]
  metrics:
    stroke_amplitude_deg: 68.15922227493888
    mean_lift_N: 0.019207057019949327
    mean_lift_gf: 1.9585747446833859
    mean_drag_N: 0.012098968683761124
    lift_to_drag: 1.587495390886371
    lift_coefficient: 1.4210538570829
    aero_power_W: 0.047838723262223784
    damping_power_W: 0.0008812496506966941
    input_power_W: 0.04872538347089163
    rotation_amplitude_deg: 66.7771187125225
    alpha_midstroke_deg: 24.862199656112487
    flip_phase_deg: -12.963381570723929
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.14370793827631462, 0.1629267550666987]
    - [-0.14370793827631462, -0.1629267550666987]
    - [0.0007604092074226329, 0.0]
    - [2.532939036294778e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011104187562489901}
  stable: true
  collocation_multipliers:
  - [-0.14370793827631462, 0.1629267550666987]
  - [-0.14370793827631462, -0.1629267550666987]
  - [0.0007604092074226329, 0.0]
  - [2.532939036294778e-07, 0.0]
  arclength: 4.85128921278245
  newton_iterations: 3
- parameter: 7.4308849880881604
  frequency_hz: 7.43088498809
  initial_state: [1.0720520118787853, -1.0480672606027406, 25.003807453412094, 26.59970817556987]
  metrics:
    stroke_amplitude_deg: 68.18885290175534
    mean_lift_N: 0.01922559811263473
    mean_lift_gf: 1.9604654099651493
    mean_drag_N: 0.012105182552282148
    lift_to_drag: 1.588212158684893
    lift_coefficient: 1.4206417789362629
    aero_power_W: 0.04789453764842949
    damping_power_W: 0.0008820232869672547
    input_power_W: 0.04878518845105351
    rotation_amplitude_deg: 66.77933962146267
    alpha_midstroke_deg: 24.837961255481922
    flip_phase_deg: -12.97086173401177
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.1161199742004927, 0.23089116650829938]
    - [-0.1161199742004927, -0.23089116650829938]
    - [0.0002156557269488615, 0.0]
    - [6.278963925703386e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001768470294096952}
  stable: true
  collocation_multipliers:
  - [-0.1161199742004927, 0.23089116650829938]
  - [-0.1161199742004927, -0.23089116650829938]
  - [0.0002156557269488615, 0.0]
  - [6.278963925703386e-07, 0.0]
  arclength: 4.857854103426019
  newton_iterations: 3
- parameter: 7.43530062215023
  frequency_hz: 7.43530062215
  initial_state: [1.072596566600535, -1.0503272450684038, 25.132428793209204, 26.375146090687892]
  metrics:
    stroke_amplitude_deg: 68.27996478917163
    mean_lift_N: 0.01929443009482856
    mean_lift_gf: 1.9674843187865947
    mean_drag_N: 0.012147060913147663
    lift_to_drag: 1.5884031728156371
    lift_coefficient: 1.420237201835635
    aero_power_W: 0.04817058425630989
    damping_power_W: 0.0008859354023943813
    input_power_W: 0.049052433659940255
    rotation_amplitude_deg: 66.78702382276666
    alpha_midstroke_deg: 24.80535298885463
    flip_phase_deg: -12.993205135286606
    flip_duration: 0.158
    floquet_multipliers:
    - [0.055284027348973364, 0.36291733878769405]
    - [0.055284027348973364, -0.36291733878769405]
    - [0.00014559267499982548, 0.0]
    - [4.494551323229886e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.329859416039368e-05}
  stable: true
  collocation_multipliers:
  - [0.055284027348973364, 0.36291733878769405]
  - [0.055284027348973364, -0.36291733878769405]
  - [0.00014559267499982548, 0.0]
  - [4.494551323229886e-07, 0.0]
  arclength: 4.866388461262661
  newton_iterations: 10
- parameter: 7.436691354219861
  frequency_hz: 7.43669135422
  initial_state: [1.072815090272052, -1.051042988907052, 25.168155382457265, 26.326684266663207]
  metrics:
    stroke_amplitude_deg: 68.30855092636502
    mean_lift_N: 0.01931466927645554
    mean_lift_gf: 1.9695481409508384
    mean_drag_N: 0.012157468885197937
    lift_to_drag: 1.5887080986052693
    lift_coefficient: 1.4200060273980502
    aero_power_W: 0.04824485969362616
    damping_power_W: 0.0008869653036680657
    input_power_W: 0.0491264702948451
    rotation_amplitude_deg: 66.79079813298863
    alpha_midstroke_deg: 24.803297103508715
    flip_phase_deg: -12.999804493366517
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.07754897536781247, 0.28525449034557937]
    - [-0.07754897536781247, -0.28525449034557937]
    - [-7.761586415143e-06, 6.232572369384833e-06]
    - [-7.761586415143e-06, -6.232572369384833e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010899831428937305}
  stable: true
  collocation_multipliers:
  - [-0.07754897536781247, 0.28525449034557937]
  - [-0.07754897536781247, -0.28525449034557937]
  - [-7.761586415143e-06, 6.232572369384833e-06]
  - [-7.761586415143e-06, -6.232572369384833e-06]
  arclength: 4.871509075964645
  newton_iterations: 3
- parameter: 7.438412197980276
  frequency_hz: 7.43841219798
  initial_state: [1.0731443930783382, -1.0519069853109966, 25.205358454948218, 26.296522499221833]
  metrics:
    stroke_amplitude_deg: 68.34315987491756
    mean_lift_N: 0.019337657383068155
    mean_lift_gf: 1.9718922754526933
    mean_drag_N: 0.012166501026591038
    lift_to_drag: 1.589418135978773
    lift_coefficient: 1.4195995107063009
    aero_power_W: 0.04831820011764017
    damping_power_W: 0.0008879043610348373
    input_power_W: 0.04920346211145676
    rotation_amplitude_deg: 66.79261699392407
    alpha_midstroke_deg: 24.852862143257795
    flip_phase_deg: -13.007248229465292
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.1263784326520762, 0.19264786800778738]
    - [-0.1263784326520762, -0.19264786800778738]
    - [0.0006892218675617419, 0.0]
    - [2.311455905565778e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.370287180731269e-05}
  stable: true
  collocation_multipliers:
  - [-0.1263784326520762, 0.19264786800778738]
  - [-0.1263784326520762, -0.19264786800778738]
  - [0.0006892218675617419, 0.0]
  - [2.311455905565778e-07, 0.0]
  arclength: 4.878165875077225
  newton_iterations: 3
- parameter: 7.440420490507187
  frequency_hz: 7.44042049051
  initial_state: [1.073548719792777, -1.0528728637787625, 25.24634224933069, 26.275836740530796]
  metrics:
    stroke_amplitude_deg: 68.38318277681343
    mean_lift_N: 0.019363821821783075
    mean_lift_gf: 1.9745603056888006
    mean_drag_N: 0.012175867204294085
    lift_to_drag: 1.590344367007715
    lift_coefficient: 1.41909041891367
    aero_power_W: 0.04839772449020685
    damping_power_W: 0.0008888710491084906
    input_power_W: 0.04928846440995541
    rotation_amplitude_deg: 66.79314970360721
    alpha_midstroke_deg: 24.821330460822097
    flip_phase_deg: -13.014916274643445
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.12475759106258466, 0.1829022874356834]
    - [-0.12475759106258466, -0.1829022874356834]
    - [0.0011887083509314587, 0.0]
    - [1.4313906407576338e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.791699868191797e-05}
  stable: true
  collocation_multipliers:
  - [-0.12475759106258466, 0.1829022874356834]
  - [-0.12475759106258466, -0.1829022874356834]
  - [0.0011887083509314587, 0.0]
  - [1.4313906407576338e-07, 0.0]
  arclength: 4.886819713923579
  newton_iterations: 2
- parameter: 7.443143818722965
  frequency_hz: 7.44314381872
  initial_state: [1.0740839224742516, -1.0540839534578044, 25.30267798464499, 26.25618559047278]
  metrics:
    stroke_amplitude_deg: 68.43706800615244
    mean_lift_N: 0.01939958988616655
    mean_lift_gf: 1.9782076332046674
    mean_drag_N: 0.012189498675164879
    lift_to_drag: 1.5915002251644403
    lift_coefficient: 1.4184352270124014
    aero_power_W: 0.04850863307413942
    damping_power_W: 0.0008901815143499549
    input_power_W: 0.04940575088248313
    rotation_amplitude_deg: 66.79284719185473
    alpha_midstroke_deg: 24.85328422066064
    flip_phase_deg: -13.023245949794426
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.11024262832807902, 0.2180636566949784]
    - [-0.11024262832807902, -0.2180636566949784]
    - [0.0003354227459185491, 0.0]
    - [4.1578254259520427e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014039446562118038}
  stable: true
  collocation_multipliers:
  - [-0.11024262832807902, 0.2180636566949784]
  - [-0.11024262832807902, -0.2180636566949784]
  - [0.0003354227459185491, 0.0]
  - [4.1578254259520427e-07, 0.0]
  arclength: 4.898069704423839
  newton_iterations: 3
- parameter: 7.445123862936812
  frequency_hz: 7.44512386294
  initial_state: [1.0744370512556125, -1.054863709209175, 25.345572548657177, 26.23616013999505]
  metrics:
    stroke_amplitude_deg: 68.47537368503556
    mean_lift_N: 0.019426323587824555
    mean_lift_gf: 1.9809337121060255
    mean_drag_N: 0.012200775162526057
    lift_to_drag: 1.592220439197284
    lift_coefficient: 1.4180466328395904
    aero_power_W: 0.04859555581760142
    damping_power_W: 0.0008911778449849368
    input_power_W: 0.049495889438311
    rotation_amplitude_deg: 66.79354556669331
    alpha_midstroke_deg: 24.83169448970049
    flip_phase_deg: -13.028096986773127
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.07462272281585927, 0.2808913006868895]
    - [-0.07462272281585927, -0.2808913006868895]
    - [0.0002443387473302965, 0.0]
    - [4.085768726036722e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018498052724260386}
  stable: true
  collocation_multipliers:
  - [-0.07462272281585927, 0.2808913006868895]
  - [-0.07462272281585927, -0.2808913006868895]
  - [0.0002443387473302965, 0.0]
  - [4.085768726036722e-07, 0.0]
  arclength: 4.905382198249008
  newton_iterations: 3
- parameter: 7.448484075090442
  frequency_hz: 7.44848407509
  initial_state: [1.074675679806275, -1.0563549772822995, 25.457820291601067, 26.01263430212369]
  metrics:
    stroke_amplitude_deg: 68.54366520143564
    mean_lift_N: 0.01948342635272485
    mean_lift_gf: 1.9867565736234953
    mean_drag_N: 0.012241434306396994
    lift_to_drag: 1.5915966924352498
    lift_coefficient: 1.4181020053835127
    aero_power_W: 0.04884761060289668
    damping_power_W: 0.0008947209891237463
    input_power_W: 0.04973229831584378
    rotation_amplitude_deg: 66.8053350528642
    alpha_midstroke_deg: 24.831587393849816
    flip_phase_deg: -13.042950493732084
    flip_duration: 0.157
    floquet_multipliers:
    - [0.2149849211061099, 0.37204245255645335]
    - [0.2149849211061099, -0.37204245255645335]
    - [0.006146578687506512, 0.0]
    - [7.329155089347411e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020174567668117884}
  stable: true
  collocation_multipliers:
  - [0.2149849211061099, 0.37204245255645335]
  - [0.2149849211061099, -0.37204245255645335]
  - [0.006146578687506512, 0.0]
  - [7.329155089347411e-09, 0.0]
  arclength: 4.914888440221728
  newton_iterations: 6
- parameter: 7.449382712575563
  frequency_hz: 7.44938271258
  initial_state: [1.0747664206910121, -1.0567243839678113, 25.484782456109006, 25.96960170416143]
  metrics:
    stroke_amplitude_deg: 68.56162692485307
    mean_lift_N: 0.019497786974338675
    mean_lift_gf: 1.988220949492301
    mean_drag_N: 0.012250681742706156
    lift_to_drag: 1.5915675048817035
    lift_coefficient: 1.4180615764985687
    aero_power_W: 0.048907198317300754
    damping_power_W: 0.0008955264335578073
    input_power_W: 0.04978916545128537
    rotation_amplitude_deg: 66.80755620882283
    alpha_midstroke_deg: 24.84214595054947
    flip_phase_deg: -13.04605514681111
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.0059524341327132566, 0.34883270748847106]
    - [0.0059524341327132566, -0.34883270748847106]
    - [0.0024430149635718836, 0.0]
    - [2.766496021924627e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00027233434122237994}
  stable: true
  collocation_multipliers:
  - [0.0059524341327132566, 0.34883270748847106]
  - [0.0059524341327132566, -0.34883270748847106]
  - [0.0024430149635718836, 0.0]
  - [2.766496021924627e-08, 0.0]
  arclength: 4.9196415612080875
  newton_iterations: 3
- parameter: 7.451643626392218
  frequency_hz: 7.45164362639
  initial_state: [1.0751312561100819, -1.0574010394789168, 25.53363006449453, 25.95303602664097]
  metrics:
    stroke_amplitude_deg: 68.60335852339726
    mean_lift_N: 0.01952846769370089
    mean_lift_gf: 1.9913495121882487
    mean_drag_N: 0.012264425545502704
    lift_to_drag: 1.5922855596658474
    lift_coefficient: 1.417704868056532
    aero_power_W: 0.049008609545852844
    damping_power_W: 0.0008965635547959212
    input_power_W: 0.0498934569235329
    rotation_amplitude_deg: 66.81130785390603
    alpha_midstroke_deg: 24.821002232216966
    flip_phase_deg: -13.048646718076087
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.10036664644554269, 0.14320103136661694]
    - [-0.10036664644554269, -0.14320103136661694]
    - [0.007591070252010196, 0.0]
    - [3.5178218738634074e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002348239195737126}
  stable: true
  collocation_multipliers:
  - [-0.10036664644554269, 0.14320103136661694]
  - [-0.10036664644554269, -0.14320103136661694]
  - [0.007591070252010196, 0.0]
  - [3.5178218738634074e-08, 0.0]
  arclength: 4.925820618490356
  newton_iterations: 3
- parameter: 7.453695410469464
  frequency_hz: 7.45369541047
  initial_state: [1.0754759194319643, -1.0577604420741324, 25.572369674152576, 25.97143619403576]
  metrics:
    stroke_amplitude_deg: 68.6386689595819
    mean_lift_N: 0.01955481876513615
    mean_lift_gf: 1.9940365736654362
    mean_drag_N: 0.012274910568015458
    lift_to_drag: 1.5930721985127807
    lift_coefficient: 1.4173769862023844
    aero_power_W: 0.049088356618370195
    damping_power_W: 0.0008971366632869835
    input_power_W: 0.0499778859894509
    rotation_amplitude_deg: 66.81212278322536
    alpha_midstroke_deg: 24.79110281671678
    flip_phase_deg: -13.04686971111273
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.062519324049845, 0.1002925646446401]
    - [-0.062519324049845, -0.1002925646446401]
    - [0.06415804015630167, 0.0]
    - [9.034287533081906e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015221316499624155}
  stable: true
  collocation_multipliers:
  - [-0.062519324049845, 0.1002925646446401]
  - [-0.062519324049845, -0.1002925646446401]
  - [0.06415804015630167, 0.0]
  - [9.034287533081906e-09, 0.0]
  arclength: 4.933853392957304
  newton_iterations: 2
- parameter: 7.456432335189318
  frequency_hz: 7.45643233519
  initial_state: [1.0758834189796935, -1.0578290618906094, 25.62040342330568, 26.007305227174346]
  metrics:
    stroke_amplitude_deg: 68.68098015919392
    mean_lift_N: 0.019588931917562974
    mean_lift_gf: 1.9975151471259782
    mean_drag_N: 0.012288893064912388
    lift_to_drag: 1.5940355094710583
    lift_coefficient: 1.417059861948005
    aero_power_W: 0.04919028482347358
    damping_power_W: 0.000897567560369613
    input_power_W: 0.05008606319063032
    rotation_amplitude_deg: 66.81213350273616
    alpha_midstroke_deg: 24.82169011106544
    flip_phase_deg: -13.039841534115775
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.17281359883505776, 0.0]
    - [-0.033558860087793324, 0.09036587896192406]
    - [-0.033558860087793324, -0.09036587896192406]
    - [4.984609162928428e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.572237662336858e-05}
  stable: true
  collocation_multipliers:
  - [0.17281359883505776, 0.0]
  - [-0.033558860087793324, 0.09036587896192406]
  - [-0.033558860087793324, -0.09036587896192406]
  - [4.984609162928428e-09, 0.0]
  arclength: 4.9442959997643365
  newton_iterations: 2
- parameter: 7.460384275332221
  frequency_hz: 7.46038427533
  initial_state: [1.0763252390093003, -1.0569041795828942, 25.684627469601153, 26.07342828499643]
  metrics:
    stroke_amplitude_deg: 68.73141486798626
    mean_lift_N: 0.019637127357019335
    mean_lift_gf: 2.002429714226503
    mean_drag_N: 0.012310819225692674
    lift_to_drag: 1.5951113404408261
    lift_coefficient: 1.4169599119821545
    aero_power_W: 0.04933600582839094
    damping_power_W: 0.0008975376972344177
    input_power_W: 0.050239235507187896
    rotation_amplitude_deg: 66.81094705685763
    alpha_midstroke_deg: 24.844009865252108
    flip_phase_deg: -13.018333905356572
    flip_duration: 0.157
    floquet_multipliers:
    - [0.21061495861393267, 0.0]
    - [-0.01681504924308943, 0.0830411136047256]
    - [-0.01681504924308943, -0.0830411136047256]
    - [5.174190367577799e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001132975353839242}
  stable: true
  collocation_multipliers:
  - [0.21061495861393267, 0.0]
  - [-0.01681504924308943, 0.0830411136047256]
  - [-0.01681504924308943, -0.0830411136047256]
  - [5.174190367577799e-09, 0.0]
  arclength: 4.957871388613479
  newton_iterations: 3
- parameter: 7.463358471654455
  frequency_hz: 7.46335847165
  initial_state: [1.0765319671088462, -1.0555317165746148, 25.73065473744597, 26.100535928935155]
  metrics:
    stroke_amplitude_deg: 68.76172828221611
    mean_lift_N: 0.01967282391783766
    mean_lift_gf: 2.0060697504079026
    mean_drag_N: 0.012329062993740387
    lift_to_drag: 1.5956463137406134
    lift_coefficient: 1.4171541891162989
    aero_power_W: 0.04944860606141021
    damping_power_W: 0.0008971664115462234
    input_power_W: 0.050355587927324
    rotation_amplitude_deg: 66.80938517261984
    alpha_midstroke_deg: 24.818008646816004
    flip_phase_deg: -12.997210367550602
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.10638322499083996, 0.10673741975770604]
    - [-0.10638322499083996, -0.10673741975770604]
    - [0.0034978579800214417, 0.0]
    - [9.66018988061913e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019492284315567862}
  stable: true
  collocation_multipliers:
  - [-0.10638322499083996, 0.10673741975770604]
  - [-0.10638322499083996, -0.10673741975770604]
  - [0.0034978579800214417, 0.0]
  - [9.66018988061913e-08, 0.0]
  arclength: 4.9666953913654215
  newton_iterations: 3
- parameter: 7.468176530698498
  frequency_hz: 7.4681765307
  initial_state: [1.076703985962595, -1.054954924803512, 25.851903341164178, 25.920965675296273]
  metrics:
    stroke_amplitude_deg: 68.82908027266586
    mean_lift_N: 0.01974377828243937
    mean_lift_gf: 2.0133050820044938
    mean_drag_N: 0.012377291822064655
    lift_to_drag: 1.5951614106118663
    lift_coefficient: 1.4176523873447326
    aero_power_W: 0.04973681204748091
    damping_power_W: 0.000899296731771086
    input_power_W: 0.050632060565392024
    rotation_amplitude_deg: 66.81692954233802
    alpha_midstroke_deg: 24.799825119916164
    flip_phase_deg: -12.987847568575017
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.032088945290566696, 0.43050335869121475]
    - [-0.032088945290566696, -0.43050335869121475]
    - [0.03420087637845464, 0.0]
    - [1.2079924922992993e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.995356726093595e-05}
  stable: true
  collocation_multipliers:
  - [-0.032088945290566696, 0.43050335869121475]
  - [-0.032088945290566696, -0.43050335869121475]
  - [0.03420087637845464, 0.0]
  - [1.2079924922992993e-09, 0.0]
  arclength: 4.978166594942947
  newton_iterations: 4
- parameter: 7.4754660944893665
  frequency_hz: 7.47546609449
  initial_state: [1.0769250895629372, -1.0509059956444324, 25.96236876426333, 25.72373845343302]
  metrics:
    stroke_amplitude_deg: 68.89007865043389
    mean_lift_N: 0.01982877933105088
    mean_lift_gf: 2.021972776743422
    mean_drag_N: 0.012424086294292458
    lift_to_drag: 1.5959949779292895
    lift_coefficient: 1.4184650434819879
    aero_power_W: 0.05002075474368502
    damping_power_W: 0.0008981140456274399
    input_power_W: 0.0509235096553709
    rotation_amplitude_deg: 66.81639864265121
    alpha_midstroke_deg: 24.838094821410387
    flip_phase_deg: -12.951633162237858
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.061100702338235, 0.030387005989480232]
    - [-0.061100702338235, -0.030387005989480232]
    - [8.051201228441593e-05, 0.0]
    - [1.9778508215071283e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.11340575277071e-05}
  stable: true
  collocation_multipliers:
  - [-0.061100702338235, 0.030387005989480232]
  - [-0.061100702338235, -0.030387005989480232]
  - [8.051201228441593e-05, 0.0]
  - [1.9778508215071283e-05, 0.0]
  arclength: 4.99307915959373
  newton_iterations: 5
- parameter: 7.482626114490181
  frequency_hz: 7.48262611449
  initial_state: [1.07716603175818, -1.0505375528097325, 26.14191695046565, 25.285947622745155]
  metrics:
    stroke_amplitude_deg: 68.99141073283498
    mean_lift_N: 0.019932825586444804
    mean_lift_gf: 2.0325825420959047
    mean_drag_N: 0.012492675248454843
    lift_to_drag: 1.5955610139557734
    lift_coefficient: 1.4190029433104625
    aero_power_W: 0.050446844931305496
    damping_power_W: 0.0009015858598232093
    input_power_W: 0.051334747767877664
    rotation_amplitude_deg: 66.82721132621975
    alpha_midstroke_deg: 24.845186568916596
    flip_phase_deg: -12.9595197670809
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.10579837695634241, 0.20149668364163037]
    - [-0.10579837695634241, -0.20149668364163037]
    - [0.0017466760663066832, 0.0]
    - [8.022675930306636e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00026654505663321274}
  stable: true
  collocation_multipliers:
  - [-0.10579837695634241, 0.20149668364163037]
  - [-0.10579837695634241, -0.20149668364163037]
  - [0.0017466760663066832, 0.0]
  - [8.022675930306636e-08, 0.0]
  arclength: 5.012465493639748
  newton_iterations: 5
- parameter: 7.489993703739284
  frequency_hz: 7.48999370374
  initial_state: [1.0776997730284519, -1.048481013710497, 26.241595911486044, 24.856903315355986]
  metrics:
    stroke_amplitude_deg: 69.06617482212948
    mean_lift_N: 0.020012883273461048
    mean_lift_gf: 2.0407461542383025
    mean_drag_N: 0.012524021538619666
    lift_to_drag: 1.5979598255838487
    lift_coefficient: 1.4188239833589749
    aero_power_W: 0.05068642717717377
    damping_power_W: 0.0009009001397398133
    input_power_W: 0.05159735756831525
    rotation_amplitude_deg: 66.82521766002299
    alpha_midstroke_deg: 24.82951943357043
    flip_phase_deg: -12.970189056640836
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.08886034176763874, 0.22552812324669083]
    - [-0.08886034176763874, -0.22552812324669083]
    - [-9.022140113104037e-06, 6.464968917056624e-06]
    - [-9.022140113104037e-06, -6.464968917056624e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019439467202154927}
  stable: true
  collocation_multipliers:
  - [-0.08886034176763874, 0.22552812324669083]
  - [-0.08886034176763874, -0.22552812324669083]
  - [-9.022140113104037e-06, 6.464968917056624e-06]
  - [-9.022140113104037e-06, -6.464968917056624e-06]
  arclength: 5.037667727899572
  newton_iterations: 4
- parameter: 7.496775381218396
  frequency_hz: 7.49677538122
  initial_state: [1.0781226884380324, -1.0494048540489302, 26.40912230440449, 24.38870539825835]
  metrics:
    stroke_amplitude_deg: 69.17248373361608
    mean_lift_N: 0.02010986863264662
    mean_lift_gf: 2.050635908556604
    mean_drag_N: 0.012581669310242507
    lift_to_drag: 1.5983466213243693
    lift_coefficient: 1.4187506305851785
    aero_power_W: 0.0510706291324818
    damping_power_W: 0.0009045809744242303
    input_power_W: 0.05197545054263553
    rotation_amplitude_deg: 66.83542074899556
    alpha_midstroke_deg: 24.802586758105925
    flip_phase_deg: -12.99843882134887
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.13737933099005117, 0.09633525809563939]
    - [-0.13737933099005117, -0.09633525809563939]
    - [0.0029334312965042983, 0.0]
    - [8.222850173426956e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.625947961778196e-06}
  stable: true
  collocation_multipliers:
  - [-0.13737933099005117, 0.09633525809563939]
  - [-0.13737933099005117, -0.09633525809563939]
  - [0.0029334312965042983, 0.0]
  - [8.222850173426956e-08, 0.0]
  arclength: 5.0704306324373425
  newton_iterations: 4
- parameter: 7.499007128417159
  frequency_hz: 7.49900712842
  initial_state: [1.0783545954971596, -1.0494177330379428, 26.444147030865153, 24.23757077962614]
  metrics:
    stroke_amplitude_deg: 69.2017304500384
    mean_lift_N: 0.02013535626555072
    mean_lift_gf: 2.053234923806878
    mean_drag_N: 0.01259105481822318
    lift_to_drag: 1.599179461629266
    lift_coefficient: 1.4185036168860612
    aero_power_W: 0.05114898564678713
    damping_power_W: 0.000904832831741498
    input_power_W: 0.05206131544202411
    rotation_amplitude_deg: 66.83472951305505
    alpha_midstroke_deg: 24.775594211529857
    flip_phase_deg: -13.009613325167216
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.12512953817107525, 0.1548225690992178]
    - [-0.12512953817107525, -0.1548225690992178]
    - [0.00043760786468924616, 0.0]
    - [4.034671560592989e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014400257526776412}
  stable: true
  collocation_multipliers:
  - [-0.12512953817107525, 0.1548225690992178]
  - [-0.12512953817107525, -0.1548225690992178]
  - [0.00043760786468924616, 0.0]
  - [4.034671560592989e-07, 0.0]
  arclength: 5.081078576412118
  newton_iterations: 3
- parameter: 7.503692231408605
  frequency_hz: 7.50369223141
  initial_state: [1.0785791207874147, -1.0507472728508493, 26.585633278977518, 23.904137766828104]
  metrics:
    stroke_amplitude_deg: 69.2856066890997
    mean_lift_N: 0.020210555191090565
    mean_lift_gf: 2.060903080164028
    mean_drag_N: 0.01264151465274998
    lift_to_drag: 1.5987447506295496
    lift_coefficient: 1.4185829671577361
    aero_power_W: 0.051473427813235925
    damping_power_W: 0.0009087509057118539
    input_power_W: 0.052370932665914735
    rotation_amplitude_deg: 66.84620239284546
    alpha_midstroke_deg: 24.782161247342355
    flip_phase_deg: -13.031339272096421
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.04057938791358886, 0.3410780095363558]
    - [0.04057938791358886, -0.3410780095363558]
    - [0.0023670970387723554, 0.0]
    - [2.445821169076933e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021473845243094995}
  stable: true
  collocation_multipliers:
  - [0.04057938791358886, 0.3410780095363558]
  - [0.04057938791358886, -0.3410780095363558]
  - [0.0023670970387723554, 0.0]
  - [2.445821169076933e-08, 0.0]
  arclength: 5.094920903579326
  newton_iterations: 5
- parameter: 7.5091951976766556
  frequency_hz: 7.50919519768
  initial_state: [1.079212597382226, -1.0514644194159517, 26.6787378992222, 23.53451922189386]
  metrics:
    stroke_amplitude_deg: 69.36494820515615
    mean_lift_N: 0.02027565308548642
    mean_lift_gf: 2.067541217998646
    mean_drag_N: 0.012664808849048227
    lift_to_drag: 1.6009442643115894
    lift_coefficient: 1.417818056310935
    aero_power_W: 0.05167692068021541
    damping_power_W: 0.0009099741695012737
    input_power_W: 0.05259203766160356
    rotation_amplitude_deg: 66.848955473577
    alpha_midstroke_deg: 24.79019126872415
    flip_phase_deg: -13.064712682494767
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.16095717105776103, 0.0780183516559298]
    - [-0.16095717105776103, -0.0780183516559298]
    - [0.009617760262019477, 0.0]
    - [2.2097276742487103e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.778689161963865e-05}
  stable: true
  collocation_multipliers:
  - [-0.16095717105776103, 0.0780183516559298]
  - [-0.16095717105776103, -0.0780183516559298]
  - [0.009617760262019477, 0.0]
  - [2.2097276742487103e-08, 0.0]
  arclength: 5.103918416238011
  newton_iterations: 6
- parameter: 7.511433877368477
  frequency_hz: 7.51143387737
  initial_state: [1.0794595097482613, -1.0519632426290713, 26.723786251163073, 23.380660493117716]
  metrics:
    stroke_amplitude_deg: 69.40045249977179
    mean_lift_N: 0.02030445927869489
    mean_lift_gf: 2.070478632223531
    mean_drag_N: 0.012677144777293866
    lift_to_drag: 1.6016587043371444
    lift_coefficient: 1.417534698169353
    aero_power_W: 0.05177564687562737
    damping_power_W: 0.000910834922343726
    input_power_W: 0.05269549987618399
    rotation_amplitude_deg: 66.84729992300457
    alpha_midstroke_deg: 24.776784789623836
    flip_phase_deg: -13.079057925945076
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.01780106535537395, 0.32150183255051107]
    - [0.01780106535537395, -0.32150183255051107]
    - [0.003994344947833752, 0.0]
    - [1.6381758431793484e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017113564221016476}
  stable: true
  collocation_multipliers:
  - [0.01780106535537395, 0.32150183255051107]
  - [0.01780106535537395, -0.32150183255051107]
  - [0.003994344947833752, 0.0]
  - [1.6381758431793484e-08, 0.0]
  arclength: 5.1129159288966965
  newton_iterations: 5
- parameter: 7.512976470030272
  frequency_hz: 7.51297647003
  initial_state: [1.0795267303947507, -1.0524926413273654, 26.774299721146207, 23.264933004466794]
  metrics:
    stroke_amplitude_deg: 69.42998100856691
    mean_lift_N: 0.020330494620998965
    mean_lift_gf: 2.0731334982893204
    mean_drag_N: 0.012695533465598588
    lift_to_drag: 1.6013895498041912
    lift_coefficient: 1.417562988593975
    aero_power_W: 0.051891686073916664
    damping_power_W: 0.0009123243518641594
    input_power_W: 0.052805331919382414
    rotation_amplitude_deg: 66.85289169068521
    alpha_midstroke_deg: 24.807547429772416
    flip_phase_deg: -13.086892493842626
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.05624535258265808, 0.33878770518206286]
    - [0.05624535258265808, -0.33878770518206286]
    - [0.005583133910059854, 0.0]
    - [1.0155653516215531e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5025760724480254e-05}
  stable: true
  collocation_multipliers:
  - [0.05624535258265808, 0.33878770518206286]
  - [0.05624535258265808, -0.33878770518206286]
  - [0.005583133910059854, 0.0]
  - [1.0155653516215531e-08, 0.0]
  arclength: 5.124612695352988
  newton_iterations: 3
- parameter: 7.515915743948341
  frequency_hz: 7.51591574395
  initial_state: [1.0797549438002727, -1.0533714773788774, 26.852649295201623, 23.054055764366655]
  metrics:
    stroke_amplitude_deg: 69.48200807530344
    mean_lift_N: 0.020374509813793407
    mean_lift_gf: 2.0776217988603047
    mean_drag_N: 0.012721156412238019
    lift_to_drag: 1.6016240311448966
    lift_coefficient: 1.4173960288963037
    aero_power_W: 0.05206888320471619
    damping_power_W: 0.0009144080811594869
    input_power_W: 0.052978946710477
    rotation_amplitude_deg: 66.85594308762302
    alpha_midstroke_deg: 24.828533191233365
    flip_phase_deg: -13.10421468633147
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.10198734271602175, 0.2135980151596139]
    - [-0.10198734271602175, -0.2135980151596139]
    - [-8.977600984072585e-06, 5.800612059930129e-06]
    - [-8.977600984072585e-06, -5.800612059930129e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.200569600635133e-05}
  stable: true
  collocation_multipliers:
  - [-0.10198734271602175, 0.2135980151596139]
  - [-0.10198734271602175, -0.2135980151596139]
  - [-8.977600984072585e-06, 5.800612059930129e-06]
  - [-8.977600984072585e-06, -5.800612059930129e-06]
  arclength: 5.139818491746166
  newton_iterations: 4
- parameter: 7.52003625817257
  frequency_hz: 7.52003625817
  initial_state: [1.0803132974554257, -1.054495279529956, 26.926494874393665, 22.78063111857989]
  metrics:
    stroke_amplitude_deg: 69.54818475388318
    mean_lift_N: 0.020424634613327636
    mean_lift_gf: 2.082733105936037
    mean_drag_N: 0.012738040215546127
    lift_to_drag: 1.6034361854502872
    lift_coefficient: 1.4166266241385073
    aero_power_W: 0.05222467355560648
    damping_power_W: 0.0009156669237578311
    input_power_W: 0.05314972730566765
    rotation_amplitude_deg: 66.85801025810626
    alpha_midstroke_deg: 25.058333047326723
    flip_phase_deg: -13.134476166013503
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.10846065748772316, 0.20707746978407318]
    - [-0.10846065748772316, -0.20707746978407318]
    - [9.838037858612603e-06, 4.9471731839413844e-06]
    - [9.838037858612603e-06, -4.9471731839413844e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017661099650351223}
  stable: true
  collocation_multipliers:
  - [-0.10846065748772316, 0.20707746978407318]
  - [-0.10846065748772316, -0.20707746978407318]
  - [9.838037858612603e-06, 4.9471731839413844e-06]
  - [9.838037858612603e-06, -4.9471731839413844e-06]
  arclength: 5.159586027057297
  newton_iterations: 4
- parameter: 7.526860006432147
  frequency_hz: 7.52686000643
  initial_state: [1.080783776445974, -1.056765468463661, 27.118785072466082, 22.310488883530542]
  metrics:
    stroke_amplitude_deg: 69.67184778759108
    mean_lift_N: 0.020530123498276202
    mean_lift_gf: 2.0934899785631385
    mean_drag_N: 0.012801530458669901
    lift_to_drag: 1.6037241456838525
    lift_coefficient: 1.4163213386321964
    aero_power_W: 0.05266013618766148
    damping_power_W: 0.0009209796855877089
    input_power_W: 0.05357266230041258
    rotation_amplitude_deg: 66.87201313099932
    alpha_midstroke_deg: 25.056855011125542
    flip_phase_deg: -13.172954195582927
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.1745779371642225, 0.07597196440110474]
    - [-0.1745779371642225, -0.07597196440110474]
    - [0.010473135008040221, 0.0]
    - [1.6231885004609523e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001577963922944123}
  stable: true
  collocation_multipliers:
  - [-0.1745779371642225, 0.07597196440110474]
  - [-0.1745779371642225, -0.07597196440110474]
  - [0.010473135008040221, 0.0]
  - [1.6231885004609523e-08, 0.0]
  arclength: 5.185283822961768
  newton_iterations: 5
- parameter: 7.529575623972131
  frequency_hz: 7.52957562397
  initial_state: [1.0812572163167873, -1.057728490054833, 27.160352928700803, 22.139490797891415]
  metrics:
    stroke_amplitude_deg: 69.7171840930328
    mean_lift_N: 0.020561110254070477
    mean_lift_gf: 2.0966497482902393
    mean_drag_N: 0.012807843880451386
    lift_to_drag: 1.6053529732239242
    lift_coefficient: 1.4155931716964882
    aero_power_W: 0.052742719320186635
    damping_power_W: 0.0009216405019788633
    input_power_W: 0.0536696971286867
    rotation_amplitude_deg: 66.87334279265616
    alpha_midstroke_deg: 25.04669987454676
    flip_phase_deg: -13.196346561623093
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.1756906300889839, 0.14487407478837178]
    - [-0.1756906300889839, -0.14487407478837178]
    - [0.0054431213190968015, 0.0]
    - [2.2390679302758274e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.944730093048871e-05}
  stable: true
  collocation_multipliers:
  - [-0.1756906300889839, 0.14487407478837178]
  - [-0.1756906300889839, -0.14487407478837178]
  - [0.0054431213190968015, 0.0]
  - [2.2390679302758274e-08, 0.0]
  arclength: 5.201987390299674
  newton_iterations: 3
- parameter: 7.530582042037379
  frequency_hz: 7.53058204204
  initial_state: [1.0814191030933875, -1.0581180170130335, 27.17867046817744, 22.074846614462807]
  metrics:
    stroke_amplitude_deg: 69.73481142031811
    mean_lift_N: 0.02057357617226987
    mean_lift_gf: 2.0979209181799976
    mean_drag_N: 0.012811502586276556
    lift_to_drag: 1.605867542368364
    lift_coefficient: 1.4153570411945162
    aero_power_W: 0.05278032947106977
    damping_power_W: 0.0009220129735791306
    input_power_W: 0.05371146060529089
    rotation_amplitude_deg: 66.87334518261493
    alpha_midstroke_deg: 25.02887651039613
    flip_phase_deg: -13.20472129492109
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.08494179836820352, 0.24525599671709555]
    - [-0.08494179836820352, -0.24525599671709555]
    - [0.00042295644019853365, 0.0]
    - [2.1970490697235668e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016976191932291797}
  stable: true
  collocation_multipliers:
  - [-0.08494179836820352, 0.24525599671709555]
  - [-0.08494179836820352, -0.24525599671709555]
  - [0.00042295644019853365, 0.0]
  - [2.1970490697235668e-07, 0.0]
  arclength: 5.207416049684494
  newton_iterations: 3
- parameter: 7.5327171452846535
  frequency_hz: 7.53271714528
  initial_state: [1.0815344087724068, -1.058830368301603, 27.24204226825861, 21.93230471090778]
  metrics:
    stroke_amplitude_deg: 69.77366491589473
    mean_lift_N: 0.02060745358969656
    mean_lift_gf: 2.101375453360379
    mean_drag_N: 0.012832949221138463
    lift_to_drag: 1.6058236680117082
    lift_coefficient: 1.4153065328194085
    aero_power_W: 0.052924009161450014
    damping_power_W: 0.0009237279370079628
    input_power_W: 0.05385044027271409
    rotation_amplitude_deg: 66.87380957439657
    alpha_midstroke_deg: 25.055216329037524
    flip_phase_deg: -13.215561448670744
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.10185858159601256, 0.33536554110774064]
    - [0.10185858159601256, -0.33536554110774064]
    - [0.009894200537006107, 0.0]
    - [5.172767657166501e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0197811613429256e-05}
  stable: true
  collocation_multipliers:
  - [0.10185858159601256, 0.33536554110774064]
  - [0.10185858159601256, -0.33536554110774064]
  - [0.009894200537006107, 0.0]
  - [5.172767657166501e-09, 0.0]
  arclength: 5.214473306884759
  newton_iterations: 4
- parameter: 7.5339861684144465
  frequency_hz: 7.53398616841
  initial_state: [1.0815983087744185, -1.05930179366756, 27.282820194874972, 21.839116324708375]
  metrics:
    stroke_amplitude_deg: 69.79825376372055
    mean_lift_N: 0.020628727537673572
    mean_lift_gf: 2.103544792327
    mean_drag_N: 0.012847208095644514
    lift_to_drag: 1.6056973144746651
    lift_coefficient: 1.4152926751177295
    aero_power_W: 0.05301731736141382
    damping_power_W: 0.0009249364150240367
    input_power_W: 0.05393944104934941
    rotation_amplitude_deg: 66.8788277952924
    alpha_midstroke_deg: 25.020730194496828
    flip_phase_deg: -13.222621773026194
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.02587137712032561, 0.32039908912498755]
    - [0.02587137712032561, -0.32039908912498755]
    - [0.003521831529722982, 0.0]
    - [1.70604194358316e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.2146018455568906e-05}
  stable: true
  collocation_multipliers:
  - [0.02587137712032561, 0.32039908912498755]
  - [0.02587137712032561, -0.32039908912498755]
  - [0.003521831529722982, 0.0]
  - [1.70604194358316e-08, 0.0]
  arclength: 5.223647741245104
  newton_iterations: 3
- parameter: 7.536510152855708
  frequency_hz: 7.53651015286
  initial_state: [1.0818606704058835, -1.0602769021395342, 27.347040299916202, 21.667677806012744]
  metrics:
    stroke_amplitude_deg: 69.8451020086714
    mean_lift_N: 0.020665764912837864
    mean_lift_gf: 2.107321553521117
    mean_drag_N: 0.012866224014995136
    lift_to_drag: 1.6062027902477551
    lift_coefficient: 1.4149841228982531
    aero_power_W: 0.05315931443380662
    damping_power_W: 0.0009266747165453269
    input_power_W: 0.05408162381614717
    rotation_amplitude_deg: 66.88123149073085
    alpha_midstroke_deg: 25.016489380392017
    flip_phase_deg: -13.240012118448195
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.10747558302583518, 0.21566671943844823]
    - [-0.10747558302583518, -0.21566671943844823]
    - [2.2929343158638827e-05, 0.0]
    - [4.4948528863182315e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.071751357939726e-05}
  stable: true
  collocation_multipliers:
  - [-0.10747558302583518, 0.21566671943844823]
  - [-0.10747558302583518, -0.21566671943844823]
  - [2.2929343158638827e-05, 0.0]
  - [4.4948528863182315e-06, 0.0]
  arclength: 5.235574505913553
  newton_iterations: 3
- parameter: 7.539682969272202
  frequency_hz: 7.53968296927
  initial_state: [1.0823509254083339, -1.0615613395250225, 27.407330170402638, 21.47828175276472]
  metrics:
    stroke_amplitude_deg: 69.90118873572618
    mean_lift_N: 0.020705711900044894
    mean_lift_gf: 2.11139501257258
    mean_drag_N: 0.012878886915085284
    lift_to_drag: 1.6077252666759503
    lift_coefficient: 1.414254096763105
    aero_power_W: 0.05328335602033844
    damping_power_W: 0.0009279353590600758
    input_power_W: 0.05421778080152601
    rotation_amplitude_deg: 66.88296310561539
    alpha_midstroke_deg: 25.021269136415302
    flip_phase_deg: -13.265119461029533
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1252599001715621, 0.20174429520496104]
    - [-0.1252599001715621, -0.20174429520496104]
    - [0.0004904761542739554, 0.0]
    - [2.2235017454673735e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011969176959213944}
  stable: true
  collocation_multipliers:
  - [-0.1252599001715621, 0.20174429520496104]
  - [-0.1252599001715621, -0.20174429520496104]
  - [0.0004904761542739554, 0.0]
  - [2.2235017454673735e-07, 0.0]
  arclength: 5.2510792999825355
  newton_iterations: 3
- parameter: 7.54615959072476
  frequency_hz: 7.54615959072
  initial_state: [1.0828480266334937, -1.0641421452511577, 27.597337173831505, 21.02480861970876]
  metrics:
    stroke_amplitude_deg: 70.02620726339154
    mean_lift_N: 0.020808890884101025
    mean_lift_gf: 2.121916340860643
    mean_drag_N: 0.012940577284588887
    lift_to_drag: 1.608034203302709
    lift_coefficient: 1.413801125132097
    aero_power_W: 0.053713031046460906
    damping_power_W: 0.0009335120627279078
    input_power_W: 0.05463475636319269
    rotation_amplitude_deg: 66.89744772708775
    alpha_midstroke_deg: 25.011319068820736
    flip_phase_deg: -13.305583461521717
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.11075445584465198, 0.21914926043375021]
    - [-0.11075445584465198, -0.21914926043375021]
    - [7.516966432821215e-06, 6.387149195928216e-06]
    - [7.516966432821215e-06, -6.387149195928216e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021573713842098526}
  stable: true
  collocation_multipliers:
  - [-0.11075445584465198, 0.21914926043375021]
  - [-0.11075445584465198, -0.21914926043375021]
  - [7.516966432821215e-06, 6.387149195928216e-06]
  - [7.516966432821215e-06, -6.387149195928216e-06]
  arclength: 5.271235532272213
  newton_iterations: 5
- parameter: 7.55094046207971
  frequency_hz: 7.55094046208
  initial_state: [1.0837281725925616, -1.0664978761879271, 27.68429521059444, 20.758622644678056]
  metrics:
    stroke_amplitude_deg: 70.11593352925581
    mean_lift_N: 0.02086838788898778
    mean_lift_gf: 2.127983346911308
    mean_drag_N: 0.012955286144251552
    lift_to_drag: 1.6108010009680402
    lift_coefficient: 1.4124267644218316
    aero_power_W: 0.0538851051198029
    damping_power_W: 0.0009354308625413133
    input_power_W: 0.05482977422708719
    rotation_amplitude_deg: 66.89964030070195
    alpha_midstroke_deg: 25.021590722254285
    flip_phase_deg: -13.347110578202788
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.046647988381309596, 0.27431027680219616]
    - [-0.046647988381309596, -0.27431027680219616]
    - [0.001084401156512283, 0.0]
    - [7.121605429163062e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016848956380364818}
  stable: true
  collocation_multipliers:
  - [-0.046647988381309596, 0.27431027680219616]
  - [-0.046647988381309596, -0.27431027680219616]
  - [0.001084401156512283, 0.0]
  - [7.121605429163062e-08, 0.0]
  arclength: 5.297438634248794
  newton_iterations: 5
- parameter: 7.558340794679961
  frequency_hz: 7.55834079468
  initial_state: [1.0843940681879591, -1.0694396970167832, 27.885744374640833, 20.292191034917778]
  metrics:
    stroke_amplitude_deg: 70.25576084117321
    mean_lift_N: 0.020981429969074036
    mean_lift_gf: 2.1395104310925785
    mean_drag_N: 0.013016771356913561
    lift_to_drag: 1.611876662328422
    lift_coefficient: 1.411662352578523
    aero_power_W: 0.05433407310559894
    damping_power_W: 0.0009409577147656271
    input_power_W: 0.05527454587378457
    rotation_amplitude_deg: 66.90740488087185
    alpha_midstroke_deg: 24.99306709774038
    flip_phase_deg: -13.392500184241753
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.13374026442438572, 0.20640848527986277]
    - [-0.13374026442438572, -0.20640848527986277]
    - [0.0007242931507206617, 0.0]
    - [1.316503082965631e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.773415906671506e-06}
  stable: true
  collocation_multipliers:
  - [-0.13374026442438572, 0.20640848527986277]
  - [-0.13374026442438572, -0.20640848527986277]
  - [0.0007242931507206617, 0.0]
  - [1.316503082965631e-07, 0.0]
  arclength: 5.331502666818349
  newton_iterations: 4
- parameter: 7.565660696542069
  frequency_hz: 7.56566069654
  initial_state: [1.085167371855361, -1.072795651154926, 28.08787921051795, 19.824669368321043]
  metrics:
    stroke_amplitude_deg: 70.4018501254557
    mean_lift_N: 0.02109476432808302
    mean_lift_gf: 2.1510673194294707
    mean_drag_N: 0.013076932376404718
    lift_to_drag: 1.6131278896987515
    lift_coefficient: 1.4106698482884328
    aero_power_W: 0.054781905824609164
    damping_power_W: 0.0009468041046473941
    input_power_W: 0.05571929032191467
    rotation_amplitude_deg: 66.92259580778986
    alpha_midstroke_deg: 24.994792777570012
    flip_phase_deg: -13.44211976666796
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.012097280394125096, 0.3216146494971318]
    - [0.012097280394125096, -0.3216146494971318]
    - [0.0011918800799926121, 0.0]
    - [4.351717013700572e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016905468981145025}
  stable: true
  collocation_multipliers:
  - [0.012097280394125096, 0.3216146494971318]
  - [0.012097280394125096, -0.3216146494971318]
  - [0.0011918800799926121, 0.0]
  - [4.351717013700572e-08, 0.0]
  arclength: 5.35364428798856
  newton_iterations: 5
- parameter: 7.573373252930371
  frequency_hz: 7.57337325293
  initial_state: [1.0863354424874914, -1.0767236591091733, 28.26750915362558, 19.41910908588793]
  metrics:
    stroke_amplitude_deg: 70.55550668362496
    mean_lift_N: 0.021204095551821383
    mean_lift_gf: 2.1622160015725433
    mean_drag_N: 0.013119999956710102
    lift_to_drag: 1.6161658248311765
    lift_coefficient: 1.4089376372865834
    aero_power_W: 0.05516017368959257
    damping_power_W: 0.0009515555458639582
    input_power_W: 0.056115642469257876
    rotation_amplitude_deg: 66.92661127067502
    alpha_midstroke_deg: 24.974510311438152
    flip_phase_deg: -13.498520762208086
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.06502294218739993, 0.32541383868927287]
    - [0.06502294218739993, -0.32541383868927287]
    - [0.0024081376528425017, 0.0]
    - [2.077319057945485e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.973516882554005e-05}
  stable: true
  collocation_multipliers:
  - [0.06502294218739993, 0.32541383868927287]
  - [0.06502294218739993, -0.32541383868927287]
  - [0.0024081376528425017, 0.0]
  - [2.077319057945485e-08, 0.0]
  arclength: 5.382428395509835
  newton_iterations: 5
- parameter: 7.582941780785594
  frequency_hz: 7.58294178079
  initial_state: [1.0876379549786088, -1.081586180740833, 28.513546924396795, 18.919680131152067]
  metrics:
    stroke_amplitude_deg: 70.75154580549497
    mean_lift_N: 0.021347832865506736
    mean_lift_gf: 2.1768731284900285
    mean_drag_N: 0.013185458290337702
    lift_to_drag: 1.619043676407548
    lift_coefficient: 1.4070808616633963
    aero_power_W: 0.05569102645714167
    damping_power_W: 0.0009584627940340627
    input_power_W: 0.056656872804685746
    rotation_amplitude_deg: 66.9384716542986
    alpha_midstroke_deg: 24.973201708252187
    flip_phase_deg: -13.562573655909398
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.05801948268997281, 0.32106013478292045]
    - [0.05801948268997281, -0.32106013478292045]
    - [0.0011735671863315274, 0.0]
    - [4.2612053645934546e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013032052678705046}
  stable: true
  collocation_multipliers:
  - [0.05801948268997281, 0.32106013478292045]
  - [0.05801948268997281, -0.32106013478292045]
  - [0.0011735671863315274, 0.0]
  - [4.2612053645934546e-08, 0.0]
  arclength: 5.419847735287491
  newton_iterations: 5
- parameter: 7.593797968445339
  frequency_hz: 7.59379796845
  initial_state: [1.0888463527280619, -1.0863611780981484, 28.80056758609589, 18.379947899948256]
  metrics:
    stroke_amplitude_deg: 70.96501798141162
    mean_lift_N: 0.021513502002668383
    mean_lift_gf: 2.193766679005408
    mean_drag_N: 0.013266527936816389
    lift_to_drag: 1.621637711474269
    lift_coefficient: 1.405455084178888
    aero_power_W: 0.05632397639139007
    damping_power_W: 0.0009662890084682522
    input_power_W: 0.05729318036722675
    rotation_amplitude_deg: 66.95498110299675
    alpha_midstroke_deg: 24.963622447357988
    flip_phase_deg: -13.623413671791342
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.13777390862774747, 0.2926291254533554]
    - [0.13777390862774747, -0.2926291254533554]
    - [0.0007819044728349484, 0.0]
    - [6.171216150611987e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.087808618305309e-05}
  stable: true
  collocation_multipliers:
  - [0.13777390862774747, 0.2926291254533554]
  - [0.13777390862774747, -0.2926291254533554]
  - [0.0007819044728349484, 0.0]
  - [6.171216150611987e-08, 0.0]
  arclength: 5.468492876998445
  newton_iterations: 4
- parameter: 7.610885540812945
  frequency_hz: 7.61088554081
  initial_state: [1.0908274921469154, -1.093606609261736, 29.255769336822347, 17.742225855901165]
  metrics:
    stroke_amplitude_deg: 71.30599377769639
    mean_lift_N: 0.021778468888802003
    mean_lift_gf: 2.220785781974681
    mean_drag_N: 0.013396970971009371
    lift_to_drag: 1.6256263401577813
    lift_coefficient: 1.4028701025839627
    aero_power_W: 0.05733083526516887
    damping_power_W: 0.0009783861503956607
    input_power_W: 0.058305428060506904
    rotation_amplitude_deg: 66.98108240432654
    alpha_midstroke_deg: 24.968260885726163
    flip_phase_deg: -13.698865187674663
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.008246372210945253, 0.2989352333346906]
    - [0.008246372210945253, -0.2989352333346906]
    - [0.0009102282017963001, 0.0]
    - [5.6191739128678404e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.506006702650871e-05}
  stable: true
  collocation_multipliers:
  - [0.008246372210945253, 0.2989352333346906]
  - [0.008246372210945253, -0.2989352333346906]
  - [0.0009102282017963001, 0.0]
  - [5.6191739128678404e-08, 0.0]
  arclength: 5.531731561222685
  newton_iterations: 5
- parameter: 7.636366324027244
  frequency_hz: 7.63636632403
  initial_state: [1.092408021123147, -1.0926912096005081, 29.836654540974443, 17.919122563529374]
  metrics:
    stroke_amplitude_deg: 71.67757631130692
    mean_lift_N: 0.02214936259234913
    mean_lift_gf: 2.2586064142545244
    mean_drag_N: 0.013592520280633711
    lift_to_drag: 1.629525807947993
    lift_coefficient: 1.4025994777254402
    aero_power_W: 0.05868686755899951
    damping_power_W: 0.0009853665451971675
    input_power_W: 0.05967343684491328
    rotation_amplitude_deg: 66.99018486919363
    alpha_midstroke_deg: 24.94436441641932
    flip_phase_deg: -13.635578681577805
    flip_duration: 0.15325
    floquet_multipliers:
    - [-0.13270471806504447, 0.22963206718462695]
    - [-0.13270471806504447, -0.22963206718462695]
    - [0.027425011644083695, 0.0]
    - [2.2034251216113543e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.015537867761548e-05}
  stable: true
  collocation_multipliers:
  - [-0.13270471806504447, 0.22963206718462695]
  - [-0.13270471806504447, -0.22963206718462695]
  - [0.027425011644083695, 0.0]
  - [2.2034251216113543e-09, 0.0]
  arclength: 5.6139418507141965
  newton_iterations: 6
- parameter: 7.656042637570678
  frequency_hz: 7.65604263757
  initial_state: [1.0927148114617453, -1.0883421140766614, 30.276669341293367, 17.26422488784701]
  metrics:
    stroke_amplitude_deg: 71.92177207884495
    mean_lift_N: 0.022429170418756507
    mean_lift_gf: 2.287138871965096
    mean_drag_N: 0.013750438356582129
    lift_to_drag: 1.631160391917251
    lift_coefficient: 1.4034480331297492
    aero_power_W: 0.05976945466387745
    damping_power_W: 0.0009901044281555899
    input_power_W: 0.06075417333376819
    rotation_amplitude_deg: 67.00536252658578
    alpha_midstroke_deg: 24.962653713038943
    flip_phase_deg: -13.626756224737118
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.06686100146689758, 0.2244068954440411]
    - [-0.06686100146689758, -0.2244068954440411]
    - [0.00019454128150718565, 0.0]
    - [3.724973290924914e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.864836717086454e-05}
  stable: true
  collocation_multipliers:
  - [-0.06686100146689758, 0.2244068954440411]
  - [-0.06686100146689758, -0.2244068954440411]
  - [0.00019454128150718565, 0.0]
  - [3.724973290924914e-07, 0.0]
  arclength: 5.696152140205708
  newton_iterations: 6
- parameter: 7.6727955050295895
  frequency_hz: 7.67279550503
  initial_state: [1.0935224409094084, -1.0884271411371753, 30.662539625407856, 16.193373564278474]
  metrics:
    stroke_amplitude_deg: 72.17192202251918
    mean_lift_N: 0.02266966498721565
    mean_lift_gf: 2.3116624930241874
    mean_drag_N: 0.01387106069576044
    lift_to_drag: 1.634313733061843
    lift_coefficient: 1.4025355682472056
    aero_power_W: 0.060690291866623586
    damping_power_W: 0.0009968641367050805
    input_power_W: 0.06169016608280625
    rotation_amplitude_deg: 67.02193490943223
    alpha_midstroke_deg: 24.928443108920312
    flip_phase_deg: -13.69644140977367
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.033543575853310824, 0.30473974975313844]
    - [0.033543575853310824, -0.30473974975313844]
    - [0.004073398079381249, 0.0]
    - [9.37572859518035e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.879350581656568e-05}
  stable: true
  collocation_multipliers:
  - [0.033543575853310824, 0.30473974975313844]
  - [0.033543575853310824, -0.30473974975313844]
  - [0.004073398079381249, 0.0]
  - [9.37572859518035e-09, 0.0]
  arclength: 5.77836242969722
  newton_iterations: 5
- parameter: 7.692866515454821
  frequency_hz: 7.69286651545
  initial_state: [1.094438922691776, -1.0920050344720473, 31.191926575052847, 14.799734539958832]
  metrics:
    stroke_amplitude_deg: 72.51332007201484
    mean_lift_N: 0.022978992638609558
    mean_lift_gf: 2.343205135149063
    mean_drag_N: 0.014033316102833364
    lift_to_drag: 1.6374599182562444
    lift_coefficient: 1.4009788648695198
    aero_power_W: 0.06194341265189568
    damping_power_W: 0.0010093737998103781
    input_power_W: 0.06294241127820852
    rotation_amplitude_deg: 67.04908846516417
    alpha_midstroke_deg: 24.92720154069137
    flip_phase_deg: -13.808922007555196
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.08858427161929434, 0.3063914725814336]
    - [0.08858427161929434, -0.3063914725814336]
    - [0.010630114014863499, 0.0]
    - [3.282862876999232e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016483597127671967}
  stable: true
  collocation_multipliers:
  - [0.08858427161929434, 0.3063914725814336]
  - [0.08858427161929434, -0.3063914725814336]
  - [0.010630114014863499, 0.0]
  - [3.282862876999232e-09, 0.0]
  arclength: 5.885235806036185
  newton_iterations: 5
- parameter: 7.709513283337318
  frequency_hz: 7.70951328334
  initial_state: [1.0956729059204438, -1.0964054439305357, 31.614626799760988, 13.595976921644471]
  metrics:
    stroke_amplitude_deg: 72.81376230828035
    mean_lift_N: 0.02323253226664597
    mean_lift_gf: 2.369058982083175
    mean_drag_N: 0.014151253637279084
    lift_to_drag: 1.64172962072023
    lift_coefficient: 1.3987118508394005
    aero_power_W: 0.06292714975015849
    damping_power_W: 0.0010197058482125754
    input_power_W: 0.06394657516788771
    rotation_amplitude_deg: 67.06602256831862
    alpha_midstroke_deg: 24.943629305346608
    flip_phase_deg: -13.921881126732453
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.19652032086815358, 0.28001889540164165]
    - [0.19652032086815358, -0.28001889540164165]
    - [0.03205383047274331, 0.0]
    - [8.728554787452699e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.385387061346361e-06}
  stable: true
  collocation_multipliers:
  - [0.19652032086815358, 0.28001889540164165]
  - [0.19652032086815358, -0.28001889540164165]
  - [0.03205383047274331, 0.0]
  - [8.728554787452699e-10, 0.0]
  arclength: 5.954703500656512
  newton_iterations: 5
- parameter: 7.736734513582215
  frequency_hz: 7.73673451358
  initial_state: [1.0974592642784389, -1.1047412579999711, 32.34528744463447, 11.790249925330945]
  metrics:
    stroke_amplitude_deg: 73.32036222569916
    mean_lift_N: 0.023661887299003554
    mean_lift_gf: 2.412841010845044
    mean_drag_N: 0.014356773122515409
    lift_to_drag: 1.648134096504955
    lift_coefficient: 1.395074371220111
    aero_power_W: 0.06463646321858597
    damping_power_W: 0.0010384643059547587
    input_power_W: 0.06567608980597274
    rotation_amplitude_deg: 67.10009745011624
    alpha_midstroke_deg: 24.902324356641902
    flip_phase_deg: -14.095183396958502
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.2010309559581408, 0.29031542271896077]
    - [0.2010309559581408, -0.29031542271896077]
    - [0.008530703247526297, 0.0]
    - [2.7684170423740194e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7697177701063998e-05}
  stable: true
  collocation_multipliers:
  - [0.2010309559581408, 0.29031542271896077]
  - [0.2010309559581408, -0.29031542271896077]
  - [0.008530703247526297, 0.0]
  - [2.7684170423740194e-09, 0.0]
  arclength: 6.045011503662938
  newton_iterations: 7
- parameter: 7.744210921073596
  frequency_hz: 7.74421092107
  initial_state: [1.0980807607827094, -1.107620448647013, 32.55147629432548, 11.302208985688846]
  metrics:
    stroke_amplitude_deg: 73.4701685124337
    mean_lift_N: 0.023782739018189898
    mean_lift_gf: 2.4251644565871016
    mean_drag_N: 0.014413188196181502
    lift_to_drag: 1.6500678888305003
    lift_coefficient: 1.3937921802046156
    aero_power_W: 0.06511674393813299
    damping_power_W: 0.0010441368531132998
    input_power_W: 0.06616307358299162
    rotation_amplitude_deg: 67.1081089926531
    alpha_midstroke_deg: 24.9407961212935
    flip_phase_deg: -14.145494642023694
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.06767545229829347, 0.3130205839514703]
    - [0.06767545229829347, -0.3130205839514703]
    - [0.0012574930224630494, 0.0]
    - [2.1294322139605954e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3142229140445064e-05}
  stable: true
  collocation_multipliers:
  - [0.06767545229829347, 0.3130205839514703]
  - [0.06767545229829347, -0.3130205839514703]
  - [0.0012574930224630494, 0.0]
  - [2.1294322139605954e-08, 0.0]
  arclength: 6.072103904564865
  newton_iterations: 4
- parameter: 7.752334255856975
  frequency_hz: 7.75233425586
  initial_state: [1.0988798964715631, -1.1107591942558326, 32.76055744443338, 10.850502878811469]
  metrics:
    stroke_amplitude_deg: 73.62980433423247
    mean_lift_N: 0.023910175326858026
    mean_lift_gf: 2.4381593435941964
    mean_drag_N: 0.014466418009867596
    lift_to_drag: 1.652805505174039
    lift_coefficient: 1.3922686989959354
    aero_power_W: 0.06559697062415823
    damping_power_W: 0.0010494710196709165
    input_power_W: 0.06665987941581566
    rotation_amplitude_deg: 67.1201957767753
    alpha_midstroke_deg: 24.895300166782135
    flip_phase_deg: -14.195685641632894
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [-0.032181554222889965, 0.2572074476743745]
    - [-0.032181554222889965, -0.2572074476743745]
    - [0.00013825388591198854, 0.0]
    - [3.085843615001047e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020158710313134126}
  stable: true
  collocation_multipliers:
  - [-0.032181554222889965, 0.2572074476743745]
  - [-0.032181554222889965, -0.2572074476743745]
  - [0.00013825388591198854, 0.0]
  - [3.085843615001047e-07, 0.0]
  arclength: 6.107324025737371
  newton_iterations: 4
- parameter: 7.761283660512391
  frequency_hz: 7.76128366051
  initial_state: [1.0992061782532112, -1.1134530554100441, 33.025971577803375, 10.36465880298077]
  metrics:
    stroke_amplitude_deg: 73.79968277863979
    mean_lift_N: 0.02406066787565126
    mean_lift_gf: 2.45350531278788
    mean_drag_N: 0.014546448423467837
    lift_to_drag: 1.6540578961414458
    lift_coefficient: 1.3913748425094525
    aero_power_W: 0.06623205677202565
    damping_power_W: 0.0010565400012592238
    input_power_W: 0.06728838109677167
    rotation_amplitude_deg: 67.13400360339156
    alpha_midstroke_deg: 24.9458342676241
    flip_phase_deg: -14.239095444499439
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [-0.03736894931746426, 0.2721792896740718]
    - [-0.03736894931746426, -0.2721792896740718]
    - [1.908241259759118e-06, 5.7514393278902026e-06]
    - [1.908241259759118e-06, -5.7514393278902026e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2052563858604386e-06}
  stable: true
  collocation_multipliers:
  - [-0.03736894931746426, 0.2721792896740718]
  - [-0.03736894931746426, -0.2721792896740718]
  - [1.908241259759118e-06, 5.7514393278902026e-06]
  - [1.908241259759118e-06, -5.7514393278902026e-06]
  arclength: 6.153110183261628
  newton_iterations: 5
- parameter: 7.773842459933138
  frequency_hz: 7.77384245993
  initial_state: [1.1002525617275485, -1.117654867715985, 33.357672079195225, 10.033632307002017]
  metrics:
    stroke_amplitude_deg: 74.0395418484621
    mean_lift_N: 0.024263024235782398
    mean_lift_gf: 2.474139918910372
    mean_drag_N: 0.014637790449772639
    lift_to_drag: 1.6575605668790854
    lift_coefficient: 1.3895001158111029
    aero_power_W: 0.06700357454848394
    damping_power_W: 0.0010641206430933349
    input_power_W: 0.06807902921536063
    rotation_amplitude_deg: 67.1438866899156
    alpha_midstroke_deg: 24.939459869114593
    flip_phase_deg: -14.281350879114216
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.06748538159518831, 0.3011486669127339]
    - [0.06748538159518831, -0.3011486669127339]
    - [0.0032773691440210477, 0.0]
    - [7.947202412134543e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016648333435406943}
  stable: true
  collocation_multipliers:
  - [0.06748538159518831, 0.3011486669127339]
  - [0.06748538159518831, -0.3011486669127339]
  - [0.0032773691440210477, 0.0]
  - [7.947202412134543e-09, 0.0]
  arclength: 6.212632188043163
  newton_iterations: 4
- parameter: 7.793171333010801
  frequency_hz: 7.79317133301
  initial_state: [1.1005531736229202, -1.1183041774809888, 33.853204167004534, 10.49165400530222]
  metrics:
    stroke_amplitude_deg: 74.3256163040317
    mean_lift_N: 0.02457055591612152
    mean_lift_gf: 2.5054994229549865
    mean_drag_N: 0.014802120242650159
    lift_to_drag: 1.6599348953621544
    lift_coefficient: 1.3893832763629241
    aero_power_W: 0.06821078794636765
    damping_power_W: 0.0010711386713448253
    input_power_W: 0.06928595011343253
    rotation_amplitude_deg: 67.16314896863248
    alpha_midstroke_deg: 24.897106038273343
    flip_phase_deg: -14.239936937023565
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.015302745045143517, 0.1265304278481579]
    - [-0.015302745045143517, -0.1265304278481579]
    - [0.009765940388553749, 0.0]
    - [1.5176962582168142e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.807087459243695e-05}
  stable: true
  collocation_multipliers:
  - [-0.015302745045143517, 0.1265304278481579]
  - [-0.015302745045143517, -0.1265304278481579]
  - [0.009765940388553749, 0.0]
  - [1.5176962582168142e-08, 0.0]
  arclength: 6.2900107942591585
  newton_iterations: 5
- parameter: 7.80728150413446
  frequency_hz: 7.80728150413
  initial_state: [1.1001116595792306, -1.1154494447719956, 34.21027726174608, 10.74839707096643]
  metrics:
    stroke_amplitude_deg: 74.49931381241109
    mean_lift_N: 0.02479149399225928
    mean_lift_gf: 2.528028836785169
    mean_drag_N: 0.014931554639910222
    lift_to_drag: 1.6603424486017446
    lift_coefficient: 1.3903080819998708
    aero_power_W: 0.06911342392756148
    damping_power_W: 0.0010748870990285985
    input_power_W: 0.07017728473034307
    rotation_amplitude_deg: 67.1734809803662
    alpha_midstroke_deg: 24.902598425505964
    flip_phase_deg: -14.200902720746628
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [-0.02280312231493667, 0.16178927628915657]
    - [-0.02280312231493667, -0.16178927628915657]
    - [0.00017657663223506523, 0.0]
    - [4.721921933058882e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015712058808453738}
  stable: true
  collocation_multipliers:
  - [-0.02280312231493667, 0.16178927628915657]
  - [-0.02280312231493667, -0.16178927628915657]
  - [0.00017657663223506523, 0.0]
  - [4.721921933058882e-07, 0.0]
  arclength: 6.340306888299556
  newton_iterations: 6
- parameter: 7.818273018264221
  frequency_hz: 7.81827301826
  initial_state: [1.10009204149132, -1.1129253647077018, 34.45886422505433, 10.574606627234788]
  metrics:
    stroke_amplitude_deg: 74.63586552752068
    mean_lift_N: 0.02495359974482394
    mean_lift_gf: 2.544559023195886
    mean_drag_N: 0.015013710553065626
    lift_to_drag: 1.6620541375582003
    lift_coefficient: 1.390365441258463
    aero_power_W: 0.0697370604277609
    damping_power_W: 0.0010770024404533236
    input_power_W: 0.07081437250828411
    rotation_amplitude_deg: 67.17936946827565
    alpha_midstroke_deg: 24.88409925991795
    flip_phase_deg: -14.203125334571132
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.09351897649775093, 0.36500731992386165]
    - [0.09351897649775093, -0.36500731992386165]
    - [0.00047148023887637607, 0.0]
    - [3.329162669358093e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.372559678477407e-06}
  stable: true
  collocation_multipliers:
  - [0.09351897649775093, 0.36500731992386165]
  - [0.09351897649775093, -0.36500731992386165]
  - [0.00047148023887637607, 0.0]
  - [3.329162669358093e-08, 0.0]
  arclength: 6.390602982339953
  newton_iterations: 5
- parameter: 7.834188456927223
  frequency_hz: 7.83418845693
  initial_state: [1.100187143943838, -1.1121355846117742, 34.85583740766684, 9.777500534672813]
  metrics:
    stroke_amplitude_deg: 74.8714824265624
    mean_lift_N: 0.025198924604532318
    mean_lift_gf: 2.5695751968850034
    mean_drag_N: 0.015134939794381089
    lift_to_drag: 1.6649504356725309
    lift_coefficient: 1.3895484206094928
    aero_power_W: 0.07072399606195331
    damping_power_W: 0.001083802352389271
    input_power_W: 0.07181711790689332
    rotation_amplitude_deg: 67.19146009733912
    alpha_midstroke_deg: 24.902819214996658
    flip_phase_deg: -14.262095656921742
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.08967135641236944, 0.2931968407424852]
    - [0.08967135641236944, -0.2931968407424852]
    - [0.0018729021157732574, 0.0]
    - [1.1777411051021776e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012976700851209975}
  stable: true
  collocation_multipliers:
  - [0.08967135641236944, 0.2931968407424852]
  - [0.08967135641236944, -0.2931968407424852]
  - [0.0018729021157732574, 0.0]
  - [1.1777411051021776e-08, 0.0]
  arclength: 6.455987904592469
  newton_iterations: 8
- parameter: 7.8406263851902835
  frequency_hz: 7.84062638519
  initial_state: [1.1001365895388997, -1.112458828633444, 35.03057004030799, 9.427056039031319]
  metrics:
    stroke_amplitude_deg: 74.9728604446738
    mean_lift_N: 0.025302204763399432
    mean_lift_gf: 2.5801068421325764
    mean_drag_N: 0.01518822957144077
    lift_to_drag: 1.6659087647039852
    lift_coefficient: 1.3891887450856102
    aero_power_W: 0.07115771904769774
    damping_power_W: 0.0010873886319281907
    input_power_W: 0.07225287887542026
    rotation_amplitude_deg: 67.19574597405057
    alpha_midstroke_deg: 24.885912646685387
    flip_phase_deg: -14.290599470950587
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.00027884073619558955, 0.2534049882358472]
    - [0.00027884073619558955, -0.2534049882358472]
    - [0.001736848093761243, 0.0]
    - [1.8600627305152367e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010755551772161819}
  stable: true
  collocation_multipliers:
  - [0.00027884073619558955, 0.2534049882358472]
  - [0.00027884073619558955, -0.2534049882358472]
  - [0.001736848093761243, 0.0]
  - [1.8600627305152367e-08, 0.0]
  arclength: 6.4952188579439785
  newton_iterations: 4
- parameter: 7.848963757392637
  frequency_hz: 7.84896375739
  initial_state: [1.100377075109824, -1.1129637835902688, 35.248050653990916, 8.795394302818641]
  metrics:
    stroke_amplitude_deg: 75.1148032533062
    mean_lift_N: 0.02543495091301249
    mean_lift_gf: 2.5936431822296595
    mean_drag_N: 0.015250809110602566
    lift_to_drag: 1.6677771473337617
    lift_coefficient: 1.3882502470437377
    aero_power_W: 0.07169741055921612
    damping_power_W: 0.0010922989380149118
    input_power_W: 0.07280258567298503
    rotation_amplitude_deg: 67.20603531835083
    alpha_midstroke_deg: 24.86225324287655
    flip_phase_deg: -14.343354448038177
    flip_duration: 0.15025
    floquet_multipliers:
    - [-0.08543950977398213, 0.18463646142828932]
    - [-0.08543950977398213, -0.18463646142828932]
    - [0.001965260965344021, 0.0]
    - [2.476652322394843e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017686426429737372}
  stable: true
  collocation_multipliers:
  - [-0.08543950977398213, 0.18463646142828932]
  - [-0.08543950977398213, -0.18463646142828932]
  - [0.001965260965344021, 0.0]
  - [2.476652322394843e-08, 0.0]
  arclength: 6.546219097300941
  newton_iterations: 4
- parameter: 7.863579027909385
  frequency_hz: 7.86357902791
  initial_state: [1.1002761246943995, -1.1145521895555346, 35.66096066678376, 7.924400474407319]
  metrics:
    stroke_amplitude_deg: 75.35923670214622
    mean_lift_N: 0.02567620398006947
    mean_lift_gf: 2.618244148620525
    mean_drag_N: 0.015375388954386561
    lift_to_drag: 1.6699547605749585
    lift_coefficient: 1.3871706616859714
    aero_power_W: 0.0727295189689169
    damping_power_W: 0.0011019766436509
    input_power_W: 0.07383310778400706
    rotation_amplitude_deg: 67.22674283342367
    alpha_midstroke_deg: 24.895477518380623
    flip_phase_deg: -14.41829415848857
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.13692600205033317, 0.16719786784696308]
    - [-0.13692600205033317, -0.16719786784696308]
    - [0.00909732942201409, 0.0]
    - [4.59827691729316e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1835345790684928e-05}
  stable: true
  collocation_multipliers:
  - [-0.13692600205033317, 0.16719786784696308]
  - [-0.13692600205033317, -0.16719786784696308]
  - [0.00909732942201409, 0.0]
  - [4.59827691729316e-09, 0.0]
  arclength: 6.612519408464993
  newton_iterations: 7
- parameter: 7.8745676561236975
  frequency_hz: 7.87456765612
  initial_state: [1.1004629606321954, -1.1162391992478633, 35.96540952934544, 7.12605541579235]
  metrics:
    stroke_amplitude_deg: 75.55428935022505
    mean_lift_N: 0.025856998526480747
    mean_lift_gf: 2.636680061639882
    mean_drag_N: 0.015461339279182815
    lift_to_drag: 1.6723647324196989
    lift_coefficient: 1.3858588335305801
    aero_power_W: 0.07348429418060702
    damping_power_W: 0.0011093773006543265
    input_power_W: 0.07459832288830073
    rotation_amplitude_deg: 67.23495129591991
    alpha_midstroke_deg: 24.854794125064874
    flip_phase_deg: -14.488878093747937
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.11183061396562119, 0.3222513738837088]
    - [0.11183061396562119, -0.3222513738837088]
    - [7.57927574596445e-06, 0.0]
    - [2.0469030452958154e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.235270257148412e-05}
  stable: true
  collocation_multipliers:
  - [0.11183061396562119, 0.3222513738837088]
  - [0.11183061396562119, -0.3222513738837088]
  - [7.57927574596445e-06, 0.0]
  - [2.0469030452958154e-06, 0.0]
  arclength: 6.6522995951634245
  newton_iterations: 7
- parameter: 7.877313749897977
  frequency_hz: 7.8773137499
  initial_state: [1.100254101881334, -1.1166001755070807, 36.06123182655409, 6.967101435531154]
  metrics:
    stroke_amplitude_deg: 75.60319048798121
    mean_lift_N: 0.025908172197958365
    mean_lift_gf: 2.641898323888215
    mean_drag_N: 0.015494300170832333
    lift_to_drag: 1.6721098670032164
    lift_coefficient: 1.3858391063485807
    aero_power_W: 0.07373298321582022
    damping_power_W: 0.001112224861294054
    input_power_W: 0.0748336320982789
    rotation_amplitude_deg: 67.24753987258254
    alpha_midstroke_deg: 24.905389033145415
    flip_phase_deg: -14.501438503961536
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.08237952225318979, 0.22904837145955143]
    - [-0.08237952225318979, -0.22904837145955143]
    - [0.0012343029964905895, 0.0]
    - [2.4676066332108255e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001546895227560255}
  stable: true
  collocation_multipliers:
  - [-0.08237952225318979, 0.22904837145955143]
  - [-0.08237952225318979, -0.22904837145955143]
  - [0.0012343029964905895, 0.0]
  - [2.4676066332108255e-08, 0.0]
  arclength: 6.676167707182483
  newton_iterations: 4
- parameter: 7.885660304802173
  frequency_hz: 7.8856603048
  initial_state: [1.1003689353066362, -1.1179245966697138, 36.287266807638446, 6.427455420426749]
  metrics:
    stroke_amplitude_deg: 75.74731809177321
    mean_lift_N: 0.02604389158482996
    mean_lift_gf: 2.655737849809054
    mean_drag_N: 0.015556942137778812
    lift_to_drag: 1.6741009482566895
    lift_coefficient: 1.3848661459326854
    aero_power_W: 0.07429260214137123
    damping_power_W: 0.0011174401019645973
    input_power_W: 0.07540426732015798
    rotation_amplitude_deg: 67.25509794990754
    alpha_midstroke_deg: 24.871825660022825
    flip_phase_deg: -14.550467235471716
    flip_duration: 0.14825
    floquet_multipliers:
    - [-0.08120977996891966, 0.2024928556329854]
    - [-0.08120977996891966, -0.2024928556329854]
    - [0.0018569916870108812, 0.0]
    - [1.9562253954131467e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.658615862323182e-05}
  stable: true
  collocation_multipliers:
  - [-0.08120977996891966, 0.2024928556329854]
  - [-0.08120977996891966, -0.2024928556329854]
  - [0.0018569916870108812, 0.0]
  - [1.9562253954131467e-08, 0.0]
  arclength: 6.707196252807259
  newton_iterations: 5
- parameter: 7.893329959542552
  frequency_hz: 7.89332995954
  initial_state: [1.1003507305392204, -1.11922930053134, 36.511423386987104, 5.926382566006067]
  metrics:
    stroke_amplitude_deg: 75.88470269200451
    mean_lift_N: 0.026174329768870665
    mean_lift_gf: 2.6690388429148246
    mean_drag_N: 0.015622755331013552
    lift_to_drag: 1.6753977908692348
    lift_coefficient: 1.384073493810026
    aero_power_W: 0.07485648438465446
    damping_power_W: 0.001123207995708906
    input_power_W: 0.07596735466712928
    rotation_amplitude_deg: 67.26781085628613
    alpha_midstroke_deg: 24.848677940471386
    flip_phase_deg: -14.594858690310202
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [-0.07606426396752664, 0.2581939695786969]
    - [-0.07606426396752664, -0.2581939695786969]
    - [0.003032292855933476, 0.0]
    - [8.015874063440655e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016240809342573013}
  stable: true
  collocation_multipliers:
  - [-0.07606426396752664, 0.2581939695786969]
  - [-0.07606426396752664, -0.2581939695786969]
  - [0.003032292855933476, 0.0]
  - [8.015874063440655e-09, 0.0]
  arclength: 6.747533362119468
  newton_iterations: 4
- parameter: 7.8948650536277025
  frequency_hz: 7.89486505363
  initial_state: [1.1006564375062793, -1.119859493483817, 36.54116717205728, 5.74868279267139]
  metrics:
    stroke_amplitude_deg: 75.91803777602622
    mean_lift_N: 0.026196624996569058
    mean_lift_gf: 2.671312323430433
    mean_drag_N: 0.015625617184138428
    lift_to_drag: 1.676517777688888
    lift_coefficient: 1.3834980242276556
    aero_power_W: 0.07492094807104388
    damping_power_W: 0.0011238693129565647
    input_power_W: 0.07604596896549587
    rotation_amplitude_deg: 67.26762852522336
    alpha_midstroke_deg: 24.864347402883602
    flip_phase_deg: -14.61207977285841
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [-0.15173534884783013, 0.1988720000858817]
    - [-0.15173534884783013, -0.1988720000858817]
    - [0.01057422380063242, 0.0]
    - [2.394349556379256e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5143228643017428e-05}
  stable: true
  collocation_multipliers:
  - [-0.15173534884783013, 0.1988720000858817]
  - [-0.15173534884783013, -0.1988720000858817]
  - [0.01057422380063242, 0.0]
  - [2.394349556379256e-09, 0.0]
  arclength: 6.760642922645936
  newton_iterations: 3
- parameter: 7.896341232246022
  frequency_hz: 7.89634123225
  initial_state: [1.1008349323431048, -1.1202863627163175, 36.57325533228122, 5.627046486795621]
  metrics:
    stroke_amplitude_deg: 75.94630097452861
    mean_lift_N: 0.026218831739792843
    mean_lift_gf: 2.6735767810407065
    mean_drag_N: 0.01563130963526408
    lift_to_drag: 1.6773278984022821
    lift_coefficient: 1.3831231176055097
    aero_power_W: 0.07499481285897881
    damping_power_W: 0.0011244935235416773
    input_power_W: 0.07612950822692675
    rotation_amplitude_deg: 67.26527845773447
    alpha_midstroke_deg: 24.90182872285426
    flip_phase_deg: -14.623866379714542
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.03696913293917004, 0.2638585531522729]
    - [0.03696913293917004, -0.2638585531522729]
    - [0.0029110968010221017, 0.0]
    - [8.48440058821867e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013400644039173433}
  stable: true
  collocation_multipliers:
  - [0.03696913293917004, 0.2638585531522729]
  - [0.03696913293917004, -0.2638585531522729]
  - [0.0029110968010221017, 0.0]
  - [8.48440058821867e-09, 0.0]
  arclength: 6.769164136988141
  newton_iterations: 5
- parameter: 7.897743632845545
  frequency_hz: 7.89774363285
  initial_state: [1.1006608527708999, -1.120295782300248, 36.61980533844467, 5.589081406906295]
  metrics:
    stroke_amplitude_deg: 75.96645798880992
    mean_lift_N: 0.02624362203135597
    mean_lift_gf: 2.6761046872638437
    mean_drag_N: 0.015647474867035435
    lift_to_drag: 1.677179369474078
    lift_coefficient: 1.383204924206316
    aero_power_W: 0.07511578178157069
    damping_power_W: 0.001125555134544912
    input_power_W: 0.076245064295032
    rotation_amplitude_deg: 67.26646647295259
    alpha_midstroke_deg: 24.880686089600697
    flip_phase_deg: -14.626551776969212
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.2167564922501914, 0.2240076844536628]
    - [0.2167564922501914, -0.2240076844536628]
    - [0.03957011010092669, 0.0]
    - [4.446162710196186e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8886822391221616e-05}
  stable: true
  collocation_multipliers:
  - [0.2167564922501914, 0.2240076844536628]
  - [0.2167564922501914, -0.2240076844536628]
  - [0.03957011010092669, 0.0]
  - [4.446162710196186e-10, 0.0]
  arclength: 6.780241715633006
  newton_iterations: 4
- parameter: 7.898972091045505
  frequency_hz: 7.89897209105
  initial_state: [1.1004551296745053, -1.1202287806624174, 36.663665274195125, 5.571114440626101]
  metrics:
    stroke_amplitude_deg: 75.98354030563098
    mean_lift_N: 0.0262664963920313
    mean_lift_gf: 2.678437222908057
    mean_drag_N: 0.01566356093152969
    lift_to_drag: 1.6769173055124789
    lift_coefficient: 1.3833577588638057
    aero_power_W: 0.07523224415681806
    damping_power_W: 0.0011266486366611147
    input_power_W: 0.07635361277957187
    rotation_amplitude_deg: 67.26973422883407
    alpha_midstroke_deg: 24.859564203695328
    flip_phase_deg: -14.62747142390483
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.098926866934124, 0.27805877448900085]
    - [0.098926866934124, -0.27805877448900085]
    - [0.005514456321827973, 0.0]
    - [3.5397118099908857e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.915211625353415e-05}
  stable: true
  collocation_multipliers:
  - [0.098926866934124, 0.27805877448900085]
  - [0.098926866934124, -0.27805877448900085]
  - [0.005514456321827973, 0.0]
  - [3.5397118099908857e-09, 0.0]
  arclength: 6.794642567871331
  newton_iterations: 3
- parameter: 7.902579164268367
  frequency_hz: 7.90257916427
  initial_state: [1.100647692391154, -1.1211629828632532, 36.76087354859337, 5.289146290105933]
  metrics:
    stroke_amplitude_deg: 76.05322915635205
    mean_lift_N: 0.026326114969555944
    mean_lift_gf: 2.684516625917713
    mean_drag_N: 0.01568876120494457
    lift_to_drag: 1.67802381753754
    lift_coefficient: 1.3826947614185712
    aero_power_W: 0.07547092967192062
    damping_power_W: 0.0011291636980978548
    input_power_W: 0.07660039063330243
    rotation_amplitude_deg: 67.27494398015935
    alpha_midstroke_deg: 24.8426020760582
    flip_phase_deg: -14.653362494145927
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [-0.10501691927933629, 0.18127261664345368]
    - [-0.10501691927933629, -0.18127261664345368]
    - [0.004046565461358201, 0.0]
    - [9.522167506598034e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8807019323772945e-06}
  stable: true
  collocation_multipliers:
  - [-0.10501691927933629, 0.18127261664345368]
  - [-0.10501691927933629, -0.18127261664345368]
  - [0.004046565461358201, 0.0]
  - [9.522167506598034e-09, 0.0]
  arclength: 6.8133636757811535
  newton_iterations: 4
- parameter: 7.90673608772315
  frequency_hz: 7.90673608772
  initial_state: [1.1008370971965973, -1.1224048443228911, 36.88275084995327, 4.948036437065318]
  metrics:
    stroke_amplitude_deg: 76.13835892680302
    mean_lift_N: 0.026398228330788087
    mean_lift_gf: 2.6918701422797886
    mean_drag_N: 0.015720931128851024
    lift_to_drag: 1.67917715015888
    lift_coefficient: 1.3819293549076601
    aero_power_W: 0.07577160408715078
    damping_power_W: 0.0011325385846104377
    input_power_W: 0.07690718678957165
    rotation_amplitude_deg: 67.27792407542786
    alpha_midstroke_deg: 24.88717745272005
    flip_phase_deg: -14.683738832885748
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.1055650754695647, 0.29380283657670375]
    - [0.1055650754695647, -0.29380283657670375]
    - [0.0015966944246507203, 0.0]
    - [1.0550631140674214e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.958170799770553e-05}
  stable: true
  collocation_multipliers:
  - [0.1055650754695647, 0.29380283657670375]
  - [0.1055650754695647, -0.29380283657670375]
  - [0.0015966944246507203, 0.0]
  - [1.0550631140674214e-08, 0.0]
  arclength: 6.837701116063923
  newton_iterations: 5
- parameter: 7.9125047940734
  frequency_hz: 7.91250479407
  initial_state: [1.1009786994186703, -1.1236558327230135, 37.039872023941776, 4.5992995871504325]
  metrics:
    stroke_amplitude_deg: 76.24231214173793
    mean_lift_N: 0.02649373919590596
    mean_lift_gf: 2.701609540047413
    mean_drag_N: 0.015763491089550417
    lift_to_drag: 1.6807025198541585
    lift_coefficient: 1.3811337530337637
    aero_power_W: 0.07616127075577418
    damping_power_W: 0.0011363094939181514
    input_power_W: 0.07730575281245008
    rotation_amplitude_deg: 67.28744233240758
    alpha_midstroke_deg: 24.891838841938085
    flip_phase_deg: -14.715611887405213
    flip_duration: 0.146
    floquet_multipliers:
    - [0.13252065287078058, 0.27507925669540273]
    - [0.13252065287078058, -0.27507925669540273]
    - [0.0038791127598289056, 0.0]
    - [4.4487644750717e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010571739437785626}
  stable: true
  collocation_multipliers:
  - [0.13252065287078058, 0.27507925669540273]
  - [0.13252065287078058, -0.27507925669540273]
  - [0.0038791127598289056, 0.0]
  - [4.4487644750717e-09, 0.0]
  arclength: 6.869339788431523
  newton_iterations: 5
- parameter: 7.917937748069648
  frequency_hz: 7.91793774807
  initial_state: [1.1007293895537684, -1.1243537423826067, 37.20684243144608, 4.331640971115934]
  metrics:
    stroke_amplitude_deg: 76.33416941577423
    mean_lift_N: 0.02658847600974787
    mean_lift_gf: 2.711270006551459
    mean_drag_N: 0.01581551816317109
    lift_to_drag: 1.6811637617832402
    lift_coefficient: 1.380841661379518
    aero_power_W: 0.07658893323137173
    damping_power_W: 0.0011404921278105617
    input_power_W: 0.077725802976269
    rotation_amplitude_deg: 67.29403961732261
    alpha_midstroke_deg: 24.894793045266212
    flip_phase_deg: -14.738329501626328
    flip_duration: 0.146
    floquet_multipliers:
    - [-0.05636981090238127, 0.22359264119531186]
    - [-0.05636981090238127, -0.22359264119531186]
    - [0.0002637472467005689, 0.0]
    - [1.1558317714544168e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.6604638029745e-05}
  stable: true
  collocation_multipliers:
  - [-0.05636981090238127, 0.22359264119531186]
  - [-0.05636981090238127, -0.22359264119531186]
  - [0.0002637472467005689, 0.0]
  - [1.1558317714544168e-07, 0.0]
  arclength: 6.910470062509403
  newton_iterations: 4
- parameter: 7.928039417349345
  frequency_hz: 7.92803941735
  initial_state: [1.1008770386395406, -1.1266490496307153, 37.493504552858944, 3.792323197095237]
  metrics:
    stroke_amplitude_deg: 76.51867686932356
    mean_lift_N: 0.026760290456700697
    mean_lift_gf: 2.728790204269623
    mean_drag_N: 0.015895177445948226
    lift_to_drag: 1.6835477645782464
    lift_coefficient: 1.379548232392987
    aero_power_W: 0.07730336403987051
    damping_power_W: 0.0011473540721464682
    input_power_W: 0.07845176783189564
    rotation_amplitude_deg: 67.3044971111453
    alpha_midstroke_deg: 24.84393553140678
    flip_phase_deg: -14.786231836791346
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.07387887441937412, 0.2704041883108194]
    - [0.07387887441937412, -0.2704041883108194]
    - [0.0001928171390892312, 0.0]
    - [1.039371991292654e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3380449002924932e-05}
  stable: true
  collocation_multipliers:
  - [0.07387887441937412, 0.2704041883108194]
  - [0.07387887441937412, -0.2704041883108194]
  - [0.0001928171390892312, 0.0]
  - [1.039371991292654e-07, 0.0]
  arclength: 6.963939418810647
  newton_iterations: 5
- parameter: 7.9414157912942
  frequency_hz: 7.94141579129
  initial_state: [1.1010148441842014, -1.1297150220282144, 37.87219519970531, 3.523763755796081]
  metrics:
    stroke_amplitude_deg: 76.75507008234224
    mean_lift_N: 0.02699019442728621
    mean_lift_gf: 2.7522338848930277
    mean_drag_N: 0.01600515846249461
    lift_to_drag: 1.6863434679845986
    lift_coefficient: 1.3781883322684867
    aero_power_W: 0.0782462043403919
    damping_power_W: 0.0011552129207756353
    input_power_W: 0.0794086350248362
    rotation_amplitude_deg: 67.31695728676915
    alpha_midstroke_deg: 24.891659424308614
    flip_phase_deg: -14.813545077942576
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.052325257915633, 0.27358120937156577]
    - [0.052325257915633, -0.27358120937156577]
    - [0.007960154576639114, 0.0]
    - [2.3446607623973606e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.089393951181909e-05}
  stable: true
  collocation_multipliers:
  - [0.052325257915633, 0.27358120937156577]
  - [0.052325257915633, -0.27358120937156577]
  - [0.007960154576639114, 0.0]
  - [2.3446607623973606e-09, 0.0]
  arclength: 7.033449582002264
  newton_iterations: 5
- parameter: 7.960443612427044
  frequency_hz: 7.96044361243
  initial_state: [1.100146854679528, -1.1305184450226624, 38.38375464930446, 4.598113087802769]
  metrics:
    stroke_amplitude_deg: 77.01342572162707
    mean_lift_N: 0.02730839407876921
    mean_lift_gf: 2.7846812192511416
    mean_drag_N: 0.016176717357498063
    lift_to_drag: 1.6881295181999028
    lift_coefficient: 1.378482659948937
    aero_power_W: 0.079556231992802
    damping_power_W: 0.0011615380401962005
    input_power_W: 0.0807182494696787
    rotation_amplitude_deg: 67.3311847695829
    alpha_midstroke_deg: 24.83896603946528
    flip_phase_deg: -14.762550341000415
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [-0.029305497469043797, 0.1934977096756411]
    - [-0.029305497469043797, -0.1934977096756411]
    - [0.010531117278170844, 0.0]
    - [3.40783509881726e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.939631789038189e-06}
  stable: true
  collocation_multipliers:
  - [-0.029305497469043797, 0.1934977096756411]
  - [-0.029305497469043797, -0.1934977096756411]
  - [0.010531117278170844, 0.0]
  - [3.40783509881726e-09, 0.0]
  arclength: 7.123812794151367
  newton_iterations: 4
- parameter: 7.983951307650078
  frequency_hz: 7.98395130765
  initial_state: [1.0988079490838554, -1.1272497969414599, 38.98133264667116, 5.653472298699594]
  metrics:
    stroke_amplitude_deg: 77.30206297160491
    mean_lift_N: 0.027686313615580042
    mean_lift_gf: 2.8232182871398535
    mean_drag_N: 0.016376096938434344
    lift_to_drag: 1.690653989144438
    lift_coefficient: 1.3789857478112444
    aero_power_W: 0.08111120153716257
    damping_power_W: 0.001167384036825176
    input_power_W: 0.08228597955652941
    rotation_amplitude_deg: 67.34463547236561
    alpha_midstroke_deg: 24.84845839080435
    flip_phase_deg: -14.734620457853019
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.036660669205233906, 0.2200637991454002]
    - [-0.036660669205233906, -0.2200637991454002]
    - [0.0004430665185788484, 0.0]
    - [5.825167631098264e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.985713704224949e-05}
  stable: true
  collocation_multipliers:
  - [-0.036660669205233906, 0.2200637991454002]
  - [-0.036660669205233906, -0.2200637991454002]
  - [0.0004430665185788484, 0.0]
  - [5.825167631098264e-08, 0.0]
  arclength: 7.2412849699452
  newton_iterations: 5
- parameter: 8.009257521532428
  frequency_hz: 8.00925752153
  initial_state: [1.0975473453966684, -1.1256634832822852, 39.676149553310466, 4.917993111246651]
  metrics:
    stroke_amplitude_deg: 77.67704189351234
    mean_lift_N: 0.028107005961549004
    mean_lift_gf: 2.86611696772588
    mean_drag_N: 0.016587885727404817
    lift_to_drag: 1.6944296834112782
    lift_coefficient: 1.377708331406035
    aero_power_W: 0.08292721708736556
    damping_power_W: 0.001180471751048022
    input_power_W: 0.08411581625008337
    rotation_amplitude_deg: 67.37104661752676
    alpha_midstroke_deg: 24.8384763840534
    flip_phase_deg: -14.827382116687971
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.10938875152293656, 0.2681074048275361]
    - [0.10938875152293656, -0.2681074048275361]
    - [0.008512986339432298, 0.0]
    - [1.6600522700740497e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.662168224849111e-05}
  stable: true
  collocation_multipliers:
  - [0.10938875152293656, 0.2681074048275361]
  - [0.10938875152293656, -0.2681074048275361]
  - [0.008512986339432298, 0.0]
  - [1.6600522700740497e-09, 0.0]
  arclength: 7.393998798477183
  newton_iterations: 6
- parameter: 8.03282115653869
  frequency_hz: 8.03282115654
  initial_state: [1.0962607670076934, -1.125803635339351, 40.35649952779263, 3.7867366688455286]
  metrics:
    stroke_amplitude_deg: 78.05390891358715
    mean_lift_N: 0.028510431714130046
    mean_lift_gf: 2.9072549457898513
    mean_drag_N: 0.016789266456536767
    lift_to_drag: 1.6981344472634619
    lift_coefficient: 1.3759126211231234
    aero_power_W: 0.08471640155526294
    damping_power_W: 0.0011957336719246414
    input_power_W: 0.08591255482477625
    rotation_amplitude_deg: 67.4002650223837
    alpha_midstroke_deg: 24.859522277493053
    flip_phase_deg: -14.94620108886512
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.2932198204958856, 0.18253374563489352]
    - [0.2932198204958856, -0.18253374563489352]
    - [0.0608576293464594, 0.0]
    - [1.4598479469747607e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.884007809106729e-06}
  stable: true
  collocation_multipliers:
  - [0.2932198204958856, 0.18253374563489352]
  - [0.2932198204958856, -0.18253374563489352]
  - [0.0608576293464594, 0.0]
  - [1.4598479469747607e-10, 0.0]
  arclength: 7.546712627009166
  newton_iterations: 8
- parameter: 8.053027112782893
  frequency_hz: 8.05302711278
  initial_state: [1.0952548758032068, -1.126612348441397, 40.93943073148545, 2.67312143293173]
  metrics:
    stroke_amplitude_deg: 78.38684326150454
    mean_lift_N: 0.02885818780657477
    mean_lift_gf: 2.942716198352625
    mean_drag_N: 0.016955440832902215
    lift_to_drag: 1.7020016224276013
    lift_coefficient: 1.3739690617785771
    aero_power_W: 0.08625079382187795
    damping_power_W: 0.0012092100879928873
    input_power_W: 0.08746361783529961
    rotation_amplitude_deg: 67.42251778158887
    alpha_midstroke_deg: 24.848463402004338
    flip_phase_deg: -15.057489206846101
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.10661907004942905, 0.27200483271973996]
    - [0.10661907004942905, -0.27200483271973996]
    - [0.0012786316029856472, 0.0]
    - [8.959558642719209e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.131918525924385e-05}
  stable: true
  collocation_multipliers:
  - [0.10661907004942905, 0.27200483271973996]
  - [0.10661907004942905, -0.27200483271973996]
  - [0.0012786316029856472, 0.0]
  - [8.959558642719209e-09, 0.0]
  arclength: 7.6383409241283555
  newton_iterations: 9
- parameter: 8.060977097157119
  frequency_hz: 8.06097709716
  initial_state: [1.0949545154338378, -1.127126999733819, 41.16797394730259, 2.1548145804797385]
  metrics:
    stroke_amplitude_deg: 78.52290399678444
    mean_lift_N: 0.02899558205684487
    mean_lift_gf: 2.956726512809662
    mean_drag_N: 0.017018476349767192
    lift_to_drag: 1.7037707407479825
    lift_coefficient: 1.3730182901748784
    aero_power_W: 0.08685051364546502
    damping_power_W: 0.001214583760985534
    input_power_W: 0.08807504505457775
    rotation_amplitude_deg: 67.43135064656506
    alpha_midstroke_deg: 24.81102401041732
    flip_phase_deg: -15.104912066435679
    flip_duration: 0.144125
    floquet_multipliers:
    - [0.25260225845750967, 0.2052626418723421]
    - [0.25260225845750967, -0.2052626418723421]
    - [0.029433427417657865, 0.0]
    - [3.2688734599054683e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011294513810390373}
  stable: true
  collocation_multipliers:
  - [0.25260225845750967, 0.2052626418723421]
  - [0.25260225845750967, -0.2052626418723421]
  - [0.029433427417657865, 0.0]
  - [3.2688734599054683e-10, 0.0]
  arclength: 7.693317902399869
  newton_iterations: 4
- parameter: 8.066222270157407
  frequency_hz: 8.06622227016
  initial_state: [1.0944867090520949, -1.1273468014856591, 41.32583133860506, 1.9804870550679663]
  metrics:
    stroke_amplitude_deg: 78.60458274495089
    mean_lift_N: 0.02908768357665468
    mean_lift_gf: 2.966118254108659
    mean_drag_N: 0.01706598026586769
    lift_to_drag: 1.7044250094927533
    lift_coefficient: 1.3727315165402671
    aero_power_W: 0.08727372260299213
    damping_power_W: 0.0012182866254021093
    input_power_W: 0.08849445855036589
    rotation_amplitude_deg: 67.43736859782081
    alpha_midstroke_deg: 24.807375687679137
    flip_phase_deg: -15.126461006210976
    flip_duration: 0.144
    floquet_multipliers:
    - [0.04335141577367689, 0.24921568853252543]
    - [0.04335141577367689, -0.24921568853252543]
    - [0.001622141081406651, 0.0]
    - [8.796927452640205e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7677687527293496e-05}
  stable: true
  collocation_multipliers:
  - [0.04335141577367689, 0.24921568853252543]
  - [0.04335141577367689, -0.24921568853252543]
  - [0.001622141081406651, 0.0]
  - [8.796927452640205e-09, 0.0]
  arclength: 7.729052938276353
  newton_iterations: 7
- parameter: 8.068522409342405
  frequency_hz: 8.06852240934
  initial_state: [1.0941690326202047, -1.127476017561244, 41.40705614316389, 1.8773658387599816]
  metrics:
    stroke_amplitude_deg: 78.64380274677293
    mean_lift_N: 0.029131612166159355
    mean_lift_gf: 2.970597723601776
    mean_drag_N: 0.017092993364107134
    lift_to_drag: 1.704301379261728
    lift_coefficient: 1.3726507797305285
    aero_power_W: 0.08749413589022961
    damping_power_W: 0.00122053459873929
    input_power_W: 0.0887070550298974
    rotation_amplitude_deg: 67.44263396233848
    alpha_midstroke_deg: 24.84815979299839
    flip_phase_deg: -15.137281293550476
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.12763743939491784, 0.26081978521911064]
    - [0.12763743939491784, -0.26081978521911064]
    - [0.004930532085154368, 0.0]
    - [2.3429455569455423e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.584953100899665e-05}
  stable: true
  collocation_multipliers:
  - [0.12763743939491784, 0.26081978521911064]
  - [0.12763743939491784, -0.26081978521911064]
  - [0.004930532085154368, 0.0]
  - [2.3429455569455423e-09, 0.0]
  arclength: 7.7504939598022435
  newton_iterations: 4
- parameter: 8.074386395202549
  frequency_hz: 8.0743863952
  initial_state: [1.0942451412541183, -1.1280167682047344, 41.55715078157962, 1.4242185093502708]
  metrics:
    stroke_amplitude_deg: 78.74571728661567
    mean_lift_N: 0.02922853646359798
    mean_lift_gf: 2.9804812513547416
    mean_drag_N: 0.01712782800648576
    lift_to_drag: 1.7064940430584699
    lift_coefficient: 1.37166070553921
    aero_power_W: 0.08787841320207444
    damping_power_W: 0.0012235910198725095
    input_power_W: 0.08911646212803077
    rotation_amplitude_deg: 67.44550819256912
    alpha_midstroke_deg: 24.822599806695983
    flip_phase_deg: -15.174431647553554
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.14540292467431176, 0.25676304843283343]
    - [0.14540292467431176, -0.25676304843283343]
    - [0.005586612589908437, 0.0]
    - [1.8633668907841725e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016223608678551796}
  stable: true
  collocation_multipliers:
  - [0.14540292467431176, 0.25676304843283343]
  - [0.14540292467431176, -0.25676304843283343]
  - [0.005586612589908437, 0.0]
  - [1.8633668907841725e-09, 0.0]
  arclength: 7.778367287785901
  newton_iterations: 6
- parameter: 8.076584020656284
  frequency_hz: 8.07658402066
  initial_state: [1.0938137964654349, -1.1281461993080735, 41.644850078810464, 1.3293144570398008]
  metrics:
    stroke_amplitude_deg: 78.78453131844653
    mean_lift_N: 0.029273610451545064
    mean_lift_gf: 2.9850775189840633
    mean_drag_N: 0.017159058894788415
    lift_to_drag: 1.7060149178948332
    lift_coefficient: 1.3716759311239
    aero_power_W: 0.08812367343757883
    damping_power_W: 0.0012264630824384134
    input_power_W: 0.08934373596808687
    rotation_amplitude_deg: 67.45434656097072
    alpha_midstroke_deg: 24.812648392853763
    flip_phase_deg: -15.184214682413305
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.1495145928320436, 0.2626278927650716]
    - [0.1495145928320436, -0.2626278927650716]
    - [0.004082229377913252, 0.0]
    - [2.5891481656271844e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.163962712131721e-05}
  stable: true
  collocation_multipliers:
  - [0.1495145928320436, 0.2626278927650716]
  - [0.1495145928320436, -0.2626278927650716]
  - [0.004082229377913252, 0.0]
  - [2.5891481656271844e-09, 0.0]
  arclength: 7.806240615769559
  newton_iterations: 3
- parameter: 8.082248588563303
  frequency_hz: 8.08224858856
  initial_state: [1.093590896797647, -1.1286455783062186, 41.8080397670765, 0.9662208365664388]
  metrics:
    stroke_amplitude_deg: 78.8817121743949
    mean_lift_N: 0.029372231012769617
    mean_lift_gf: 2.9951340175054293
    mean_drag_N: 0.017203707916605276
    lift_to_drag: 1.707319791474668
    lift_coefficient: 1.3709841723598257
    aero_power_W: 0.08855153942883864
    damping_power_W: 0.0012301651030637187
    input_power_W: 0.08978203566493509
    rotation_amplitude_deg: 67.45744345224334
    alpha_midstroke_deg: 24.82873655625606
    flip_phase_deg: -15.214373976224248
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.17635756793577634, 0.23821381638795375]
    - [0.17635756793577634, -0.23821381638795375]
    - [0.009656297321309137, 0.0]
    - [1.0890643954700514e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.688188068743061e-06}
  stable: true
  collocation_multipliers:
  - [0.17635756793577634, 0.23821381638795375]
  - [0.17635756793577634, -0.23821381638795375]
  - [0.009656297321309137, 0.0]
  - [1.0890643954700514e-09, 0.0]
  arclength: 7.8424759421483135
  newton_iterations: 4
- parameter: 8.089928960705171
  frequency_hz: 8.08992896071
  initial_state: [1.093170902284891, -1.12925377732471, 42.02976620746597, 0.5536414839545201]
  metrics:
    stroke_amplitude_deg: 79.00814302898304
    mean_lift_N: 0.029505833544820607
    mean_lift_gf: 3.008757684308159
    mean_drag_N: 0.017265300346503334
    lift_to_drag: 1.7089672900359534
    lift_coefficient: 1.3702106358536417
    aero_power_W: 0.08913693096808158
    damping_power_W: 0.0012350922096473842
    input_power_W: 0.0903771273753407
    rotation_amplitude_deg: 67.46512306205352
    alpha_midstroke_deg: 24.806380315510204
    flip_phase_deg: -15.249335799856524
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.2305022821967196, 0.22057793176087442]
    - [0.2305022821967196, -0.22057793176087442]
    - [0.005679865873195418, 0.0]
    - [1.5562746572897464e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6476652444881934e-05}
  stable: true
  collocation_multipliers:
  - [0.2305022821967196, 0.22057793176087442]
  - [0.2305022821967196, -0.22057793176087442]
  - [0.005679865873195418, 0.0]
  - [1.5562746572897464e-09, 0.0]
  arclength: 7.889581866440695
  newton_iterations: 5
- parameter: 8.099090542678832
  frequency_hz: 8.09909054268
  initial_state: [1.0923892659323446, -1.1299587011174532, 42.31421364061527, 0.09767266462465024]
  metrics:
    stroke_amplitude_deg: 79.1597383662255
    mean_lift_N: 0.029671399123028925
    mean_lift_gf: 3.0256406747491678
    mean_drag_N: 0.017350520078139538
    lift_to_drag: 1.7101158345341387
    lift_coefficient: 1.3695231824492013
    aero_power_W: 0.08989892152204285
    damping_power_W: 0.0012419591368083528
    input_power_W: 0.09113463387134688
    rotation_amplitude_deg: 67.47917989117029
    alpha_midstroke_deg: 24.818020369832283
    flip_phase_deg: -15.285676778484603
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.020189217488884484, 0.23916264626299405]
    - [0.020189217488884484, -0.23916264626299405]
    - [2.605558448004872e-05, 0.0]
    - [6.009765982760675e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.854460526106021e-05}
  stable: true
  collocation_multipliers:
  - [0.020189217488884484, 0.23916264626299405]
  - [0.020189217488884484, -0.23916264626299405]
  - [2.605558448004872e-05, 0.0]
  - [6.009765982760675e-07, 0.0]
  arclength: 7.9508195680207905
  newton_iterations: 4
- parameter: 8.111906643909732
  frequency_hz: 8.11190664391
  initial_state: [1.0916304654947981, -1.1313256354046162, 42.69067178677334, -0.621995955920972]
  metrics:
    stroke_amplitude_deg: 79.3679458786132
    mean_lift_N: 0.029898162041463203
    mean_lift_gf: 3.04876405719213
    mean_drag_N: 0.017458225821133506
    lift_to_drag: 1.7125544340978178
    lift_coefficient: 1.368424665684072
    aero_power_W: 0.09088474451781035
    damping_power_W: 0.001249549823266525
    input_power_W: 0.09213511256660342
    rotation_amplitude_deg: 67.49066700650809
    alpha_midstroke_deg: 24.79604961790633
    flip_phase_deg: -15.318722585497929
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.12569100575321446, 0.26137197303549553]
    - [0.12569100575321446, -0.26137197303549553]
    - [0.004253842833146515, 0.0]
    - [2.3607477920299186e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.880713375717688e-06}
  stable: true
  collocation_multipliers:
  - [0.12569100575321446, 0.26137197303549553]
  - [0.12569100575321446, -0.26137197303549553]
  - [0.004253842833146515, 0.0]
  - [2.3607477920299186e-09, 0.0]
  arclength: 8.030428580074915
  newton_iterations: 4
- parameter: 8.131052496460365
  frequency_hz: 8.13105249646
  initial_state: [1.0898584700722027, -1.1331904132932604, 43.252440001291156, -1.2351874379057235]
  metrics:
    stroke_amplitude_deg: 79.6306052547731
    mean_lift_N: 0.030234885095032485
    mean_lift_gf: 3.083100252892933
    mean_drag_N: 0.017633119478398292
    lift_to_drag: 1.714664562448645
    lift_coefficient: 1.3682559020182814
    aero_power_W: 0.0923372354512202
    damping_power_W: 0.0012572899746013304
    input_power_W: 0.09359270846700016
    rotation_amplitude_deg: 67.50452482638721
    alpha_midstroke_deg: 24.821345509918164
    flip_phase_deg: -15.287033132701254
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.014698138236918349, 0.21095271480701455]
    - [0.014698138236918349, -0.21095271480701455]
    - [0.008394961103250463, 0.0]
    - [2.1059905504112447e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9413465548091182e-05}
  stable: true
  collocation_multipliers:
  - [0.014698138236918349, 0.21095271480701455]
  - [0.014698138236918349, -0.21095271480701455]
  - [0.008394961103250463, 0.0]
  - [2.1059905504112447e-09, 0.0]
  arclength: 8.133920295745277
  newton_iterations: 5
- parameter: 8.155429621206991
  frequency_hz: 8.15542962121
  initial_state: [1.087125393974838, -1.1346375878060264, 43.92372998161643, 0.4036292738093894]
  metrics:
    stroke_amplitude_deg: 79.91894524474996
    mean_lift_N: 0.030649757433116168
    mean_lift_gf: 3.1254054578389323
    mean_drag_N: 0.01785234265033739
    lift_to_drag: 1.716847924859706
    lift_coefficient: 1.3688203003949906
    aero_power_W: 0.094124100720023
    damping_power_W: 0.0012640543769191753
    input_power_W: 0.09538895948591182
    rotation_amplitude_deg: 67.52024770330625
    alpha_midstroke_deg: 24.825027880785704
    flip_phase_deg: -15.239357243413227
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [-0.0026562957103169436, 0.15812327586000138]
    - [-0.0026562957103169436, -0.15812327586000138]
    - [0.0003443318571969445, 0.0]
    - [7.919040897351423e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.432726113988459e-06}
  stable: true
  collocation_multipliers:
  - [-0.0026562957103169436, 0.15812327586000138]
  - [-0.0026562957103169436, -0.15812327586000138]
  - [0.0003443318571969445, 0.0]
  - [7.919040897351423e-08, 0.0]
  arclength: 8.268459526116747
  newton_iterations: 6
- parameter: 8.177631709080385
  frequency_hz: 8.17763170908
  initial_state: [1.0845365190231755, -1.134484349870103, 44.53552440279904, 2.830077322130504]
  metrics:
    stroke_amplitude_deg: 80.21594093036899
    mean_lift_N: 0.031032574194283367
    mean_lift_gf: 3.164441903635122
    mean_drag_N: 0.01804765362767071
    lift_to_drag: 1.7194797082488409
    lift_coefficient: 1.3682136349810647
    aero_power_W: 0.0958546038780917
    damping_power_W: 0.0012747555484484985
    input_power_W: 0.0971278877170828
    rotation_amplitude_deg: 67.53815107906881
    alpha_midstroke_deg: 24.800739752117106
    flip_phase_deg: -15.28818281289225
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.09620594028259136, 0.24404689761116674]
    - [0.09620594028259136, -0.24404689761116674]
    - [0.00013307652944669052, 0.0]
    - [7.344108598790558e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.51522852187679e-05}
  stable: true
  collocation_multipliers:
  - [0.09620594028259136, 0.24404689761116674]
  - [0.09620594028259136, -0.24404689761116674]
  - [0.00013307652944669052, 0.0]
  - [7.344108598790558e-08, 0.0]
  arclength: 8.402998756488216
  newton_iterations: 6
- parameter: 8.194976148573673
  frequency_hz: 8.19497614857
  initial_state: [1.0823774099165517, -1.1338876309491397, 45.04082624866643, 3.797768019225497]
  metrics:
    stroke_amplitude_deg: 80.46543728284175
    mean_lift_N: 0.03133884751740135
    mean_lift_gf: 3.1956730909537248
    mean_drag_N: 0.01820426432013836
    lift_to_drag: 1.7215113429622602
    lift_coefficient: 1.367355535474087
    aero_power_W: 0.09728275104724943
    damping_power_W: 0.0012854518256816983
    input_power_W: 0.09855567177425523
    rotation_amplitude_deg: 67.56131342888733
    alpha_midstroke_deg: 24.816836397222875
    flip_phase_deg: -15.354542536074662
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.06115518382585647, 0.24235951055857557]
    - [0.06115518382585647, -0.24235951055857557]
    - [0.007147233969262595, 0.0]
    - [1.4779786106757076e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001271474127293411}
  stable: true
  collocation_multipliers:
  - [0.06115518382585647, 0.24235951055857557]
  - [0.06115518382585647, -0.24235951055857557]
  - [0.007147233969262595, 0.0]
  - [1.4779786106757076e-09, 0.0]
  arclength: 8.537537986859686
  newton_iterations: 5
- parameter: 8.219189023733033
  frequency_hz: 8.21918902373
  initial_state: [1.079972647073685, -1.1327298218604451, 45.726362239116995, 3.8608258208151858]
  metrics:
    stroke_amplitude_deg: 80.8290172926302
    mean_lift_N: 0.03176049750804299
    mean_lift_gf: 3.238669424119652
    mean_drag_N: 0.018398855868293797
    lift_to_drag: 1.7262213332936052
    lift_coefficient: 1.3652347486197605
    aero_power_W: 0.09918895288206557
    damping_power_W: 0.001299705154375745
    input_power_W: 0.10050096331548403
    rotation_amplitude_deg: 67.58211468294402
    alpha_midstroke_deg: 24.745610795797067
    flip_phase_deg: -15.476084498385937
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.1395403029037814, 0.23110814577417207]
    - [0.1395403029037814, -0.23110814577417207]
    - [0.02576829475116283, 0.0]
    - [3.186559694832967e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001224394138798806}
  stable: true
  collocation_multipliers:
  - [0.1395403029037814, 0.23110814577417207]
  - [0.1395403029037814, -0.23110814577417207]
  - [0.02576829475116283, 0.0]
  - [3.186559694832967e-10, 0.0]
  arclength: 8.712438986342598
  newton_iterations: 5
- parameter: 8.250261989374874
  frequency_hz: 8.25026198937
  initial_state: [1.0756767074019498, -1.1323519712495511, 46.67303244815766, 3.520026760670007]
  metrics:
    stroke_amplitude_deg: 81.2946097708705
    mean_lift_N: 0.032319636361768496
    mean_lift_gf: 3.2956857195646316
    mean_drag_N: 0.018678492045708185
    lift_to_drag: 1.7303129333288272
    lift_coefficient: 1.363075951453946
    aero_power_W: 0.10185216229788373
    damping_power_W: 0.0013216193448844366
    input_power_W: 0.10316405218232484
    rotation_amplitude_deg: 67.62084259305506
    alpha_midstroke_deg: 24.79944280239202
    flip_phase_deg: -15.618140553980231
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [-0.050534211740229276, 0.1998089474312042]
    - [-0.050534211740229276, -0.1998089474312042]
    - [0.0033284864656951694, 0.0]
    - [3.677897340092942e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.431056882224039e-05}
  stable: true
  collocation_multipliers:
  - [-0.050534211740229276, 0.1998089474312042]
  - [-0.050534211740229276, -0.1998089474312042]
  - [0.0033284864656951694, 0.0]
  - [3.677897340092942e-09, 0.0]
  arclength: 8.939810285670381
  newton_iterations: 10
- parameter: 8.264114679023965
  frequency_hz: 8.26411467902
  initial_state: [1.073818721809522, -1.1322136588434832, 47.088704099190196, 3.28559085035712]
  metrics:
    stroke_amplitude_deg: 81.50238230254024
    mean_lift_N: 0.032568257142780194
    mean_lift_gf: 3.321037983692718
    mean_drag_N: 0.018798139340806392
    lift_to_drag: 1.7325255735328058
    lift_coefficient: 1.3619896667333375
    aero_power_W: 0.10302254012377728
    damping_power_W: 0.0013310048171480226
    input_power_W: 0.10434317099300193
    rotation_amplitude_deg: 67.63714747575158
    alpha_midstroke_deg: 24.792263418253807
    flip_phase_deg: -15.680613376041011
    flip_duration: 0.14025
    floquet_multipliers:
    - [-0.048045654742271474, 0.19762182474414444]
    - [-0.048045654742271474, -0.19762182474414444]
    - [0.003600418712909693, 0.0]
    - [3.364829658228958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.942143625350065e-05}
  stable: true
  collocation_multipliers:
  - [-0.048045654742271474, 0.19762182474414444]
  - [-0.048045654742271474, -0.19762182474414444]
  - [0.003600418712909693, 0.0]
  - [3.364829658228958e-09, 0.0]
  arclength: 9.008021675468717
  newton_iterations: 6
- parameter: 8.269911113741932
  frequency_hz: 8.26991111374
  initial_state: [1.073191401117691, -1.1320428806511194, 47.26213710310509, 3.0097933266217236]
  metrics:
    stroke_amplitude_deg: 81.59616386214866
    mean_lift_N: 0.03267332186393143
    mean_lift_gf: 3.3317516036497103
    mean_drag_N: 0.018845542684565862
    lift_to_drag: 1.7337426897602823
    lift_coefficient: 1.3613340140282666
    aero_power_W: 0.10350747214464759
    damping_power_W: 0.001335038947382034
    input_power_W: 0.10483761096049127
    rotation_amplitude_deg: 67.64187144888726
    alpha_midstroke_deg: 24.746665355361102
    flip_phase_deg: -15.710998969130499
    flip_duration: 0.14
    floquet_multipliers:
    - [0.03418008125932838, 0.224039662308576]
    - [0.03418008125932838, -0.224039662308576]
    - [0.00032794508806189594, 0.0]
    - [3.016541622716898e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.674020605259386e-05}
  stable: true
  collocation_multipliers:
  - [0.03418008125932838, 0.224039662308576]
  - [0.03418008125932838, -0.224039662308576]
  - [0.00032794508806189594, 0.0]
  - [3.016541622716898e-08, 0.0]
  arclength: 9.042127370367885
  newton_iterations: 6
- parameter: 8.274551076817028
  frequency_hz: 8.27455107682
  initial_state: [1.0725976400542296, -1.1320096891031184, 47.39853746155513, 2.907548230239597]
  metrics:
    stroke_amplitude_deg: 81.66498180321905
    mean_lift_N: 0.0327561250543453
    mean_lift_gf: 3.3401951792248425
    mean_drag_N: 0.018884139920469528
    lift_to_drag: 1.7345838990972096
    lift_coefficient: 1.3609572082577286
    aero_power_W: 0.10388929553764814
    damping_power_W: 0.0013378936130660022
    input_power_W: 0.10522629525922231
    rotation_amplitude_deg: 67.64677744649987
    alpha_midstroke_deg: 24.78550322945178
    flip_phase_deg: -15.729944286225528
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.31078220384128175, 0.12664218143875902]
    - [0.31078220384128175, -0.12664218143875902]
    - [0.00875458911518358, 0.0]
    - [5.375309006813188e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.494944059687834e-06}
  stable: true
  collocation_multipliers:
  - [0.31078220384128175, 0.12664218143875902]
  - [0.31078220384128175, -0.12664218143875902]
  - [0.00875458911518358, 0.0]
  - [5.375309006813188e-10, 0.0]
  arclength: 9.076233065267052
  newton_iterations: 4
- parameter: 8.276639073485532
  frequency_hz: 8.27663907349
  initial_state: [1.0721011798417148, -1.1320126589473338, 47.475399288468864, 2.875768738035237]
  metrics:
    stroke_amplitude_deg: 81.69778991756667
    mean_lift_N: 0.032797572859908766
    mean_lift_gf: 3.3444216791573846
    mean_drag_N: 0.018909753853292265
    lift_to_drag: 1.7344262180440058
    lift_coefficient: 1.3608981584180213
    aero_power_W: 0.10411397285111423
    damping_power_W: 0.0013402051651145938
    input_power_W: 0.10543945230239045
    rotation_amplitude_deg: 67.65318319334102
    alpha_midstroke_deg: 24.75704506289909
    flip_phase_deg: -15.738448047618599
    flip_duration: 0.13975
    floquet_multipliers:
    - [-0.02113416733159311, 0.19562995990027338]
    - [-0.02113416733159311, -0.19562995990027338]
    - [0.0005639656613703785, 0.0]
    - [2.0694711288503457e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013966037869910943}
  stable: true
  collocation_multipliers:
  - [-0.02113416733159311, 0.19562995990027338]
  - [-0.02113416733159311, -0.19562995990027338]
  - [0.0005639656613703785, 0.0]
  - [2.0694711288503457e-08, 0.0]
  arclength: 9.098401766951511
  newton_iterations: 5
- parameter: 8.281455829610838
  frequency_hz: 8.28145582961
  initial_state: [1.0719290432121913, -1.1318471237720853, 47.59882230769291, 2.5171302488380567]
  metrics:
    stroke_amplitude_deg: 81.7746332165657
    mean_lift_N: 0.03288008147492891
    mean_lift_gf: 3.3528352164020236
    mean_drag_N: 0.01893803274227531
    lift_to_drag: 1.73619308417029
    lift_coefficient: 1.360175246012585
    aero_power_W: 0.10444391498709826
    damping_power_W: 0.0013421172266996257
    input_power_W: 0.10579787408455979
    rotation_amplitude_deg: 67.65496120184653
    alpha_midstroke_deg: 24.7332449537732
    flip_phase_deg: -15.760266576593096
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.24070186911631258, 0.2086616074196708]
    - [0.24070186911631258, -0.2086616074196708]
    - [0.001247640294458441, 0.0]
    - [4.12370894532753e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011192919389321857}
  stable: true
  collocation_multipliers:
  - [0.24070186911631258, 0.2086616074196708]
  - [0.24070186911631258, -0.2086616074196708]
  - [0.001247640294458441, 0.0]
  - [4.12370894532753e-09, 0.0]
  arclength: 9.127221079141307
  newton_iterations: 3
- parameter: 8.286281246943469
  frequency_hz: 8.28628124694
  initial_state: [1.0711620968815352, -1.1318588939478784, 47.74679495411432, 2.452650044567104]
  metrics:
    stroke_amplitude_deg: 81.84406841619636
    mean_lift_N: 0.03296755046114612
    mean_lift_gf: 3.3617545707398673
    mean_drag_N: 0.01898169351139992
    lift_to_drag: 1.7368076479238617
    lift_coefficient: 1.359895359639414
    aero_power_W: 0.10486140319224743
    damping_power_W: 0.0013452644828367078
    input_power_W: 0.1062165213829177
    rotation_amplitude_deg: 67.65546857596381
    alpha_midstroke_deg: 24.78944796354605
    flip_phase_deg: -15.77550262890834
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.03727473669996238, 0.21393040137308156]
    - [0.03727473669996238, -0.21393040137308156]
    - [0.00010705881224043292, 0.0]
    - [1.0159876780683784e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.277001077866745e-05}
  stable: true
  collocation_multipliers:
  - [0.03727473669996238, 0.21393040137308156]
  - [0.03727473669996238, -0.21393040137308156]
  - [0.00010705881224043292, 0.0]
  - [1.0159876780683784e-07, 0.0]
  arclength: 9.164686184988042
  newton_iterations: 4
- parameter: 8.292815115429352
  frequency_hz: 8.29281511543
  initial_state: [1.070072073210002, -1.1318869080224965, 47.950315967267684, 2.392718663152545]
  metrics:
    stroke_amplitude_deg: 81.93790892343122
    mean_lift_N: 0.0330874207164119
    mean_lift_gf: 3.3739779350146994
    mean_drag_N: 0.01904373570388001
    lift_to_drag: 1.7374438099175364
    lift_coefficient: 1.3595706034831037
    aero_power_W: 0.10544084671049492
    damping_power_W: 0.001349815197459964
    input_power_W: 0.10679172765718953
    rotation_amplitude_deg: 67.66830742439892
    alpha_midstroke_deg: 24.723739096039
    flip_phase_deg: -15.794044890459215
    flip_duration: 0.13875
    floquet_multipliers:
    - [-0.028327681832765385, 0.15066096918247115]
    - [-0.028327681832765385, -0.15066096918247115]
    - [0.0001697687359486527, 0.0]
    - [1.2611696733803158e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.979698409482037e-06}
  stable: true
  collocation_multipliers:
  - [-0.028327681832765385, 0.15066096918247115]
  - [-0.028327681832765385, -0.15066096918247115]
  - [0.0001697687359486527, 0.0]
  - [1.2611696733803158e-07, 0.0]
  arclength: 9.2133908225888
  newton_iterations: 5
- parameter: 8.307820164670325
  frequency_hz: 8.30782016467
  initial_state: [1.0677757615458587, -1.1318388450320316, 48.407619108137666, 1.8753249518589066]
  metrics:
    stroke_amplitude_deg: 82.14964110521902
    mean_lift_N: 0.03336154933818508
    mean_lift_gf: 3.40193127502104
    mean_drag_N: 0.019180682528203645
    lift_to_drag: 1.7393306671506406
    lift_coefficient: 1.3588554724141189
    aero_power_W: 0.10671647463482262
    damping_power_W: 0.0013584704419353898
    input_power_W: 0.1080735431459593
    rotation_amplitude_deg: 67.681102070416
    alpha_midstroke_deg: 24.774750676509363
    flip_phase_deg: -15.814042192029678
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.011720301584333072, 0.11599479954082971]
    - [0.011720301584333072, -0.11599479954082971]
    - [0.03843337927474952, 0.0]
    - [8.861925087626093e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2972007374819384e-05}
  stable: true
  collocation_multipliers:
  - [0.011720301584333072, 0.11599479954082971]
  - [0.011720301584333072, -0.11599479954082971]
  - [0.03843337927474952, 0.0]
  - [8.861925087626093e-10, 0.0]
  arclength: 9.276706851469783
  newton_iterations: 7
- parameter: 8.318042829620136
  frequency_hz: 8.31804282962
  initial_state: [1.0663011682161327, -1.1318363862450131, 48.702663916742274, 1.5052145488078292]
  metrics:
    stroke_amplitude_deg: 82.2782243844401
    mean_lift_N: 0.033543818371297815
    mean_lift_gf: 3.4205175438399262
    mean_drag_N: 0.0192694951662545
    lift_to_drag: 1.7407730758842646
    lift_coefficient: 1.3586667367271141
    aero_power_W: 0.10751720968360681
    damping_power_W: 0.0013619981427909506
    input_power_W: 0.1088900793252359
    rotation_amplitude_deg: 67.6858202868339
    alpha_midstroke_deg: 24.755704167379818
    flip_phase_deg: -15.79988513284266
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.014737071836000397, 0.138318124039554]
    - [0.014737071836000397, -0.138318124039554]
    - [0.0002824238959601967, 0.0]
    - [8.451305995873113e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.983920395227256e-05}
  stable: true
  collocation_multipliers:
  - [0.014737071836000397, 0.138318124039554]
  - [0.014737071836000397, -0.138318124039554]
  - [0.0002824238959601967, 0.0]
  - [8.451305995873113e-08, 0.0]
  arclength: 9.314696468798372
  newton_iterations: 7
- parameter: 8.32052281948777
  frequency_hz: 8.32052281949
  initial_state: [1.0655017301998382, -1.1318959382976468, 48.79596582798899, 1.6901490572733113]
  metrics:
    stroke_amplitude_deg: 82.31163617110904
    mean_lift_N: 0.03359268050718032
    mean_lift_gf: 3.425500095055938
    mean_drag_N: 0.019302548761125415
    lift_to_drag: 1.740323566742371
    lift_coefficient: 1.358731141862429
    aero_power_W: 0.10780148143936968
    damping_power_W: 0.0013649088771037403
    input_power_W: 0.10915430726673886
    rotation_amplitude_deg: 67.69394701715449
    alpha_midstroke_deg: 24.763807576272796
    flip_phase_deg: -15.809300118259335
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.2956963091490815, 0.19394432825441696]
    - [0.2956963091490815, -0.19394432825441696]
    - [0.04743861020888008, 0.0]
    - [7.210025632700808e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011069695770262185}
  stable: true
  collocation_multipliers:
  - [0.2956963091490815, 0.19394432825441696]
  - [0.2956963091490815, -0.19394432825441696]
  - [0.04743861020888008, 0.0]
  - [7.210025632700808e-11, 0.0]
  arclength: 9.337490239195526
  newton_iterations: 5
- parameter: 8.321849501628273
  frequency_hz: 8.32184950163
  initial_state: [1.0651409000920535, -1.1319195496929368, 48.84191381828373, 1.7428220232664813]
  metrics:
    stroke_amplitude_deg: 82.3285448238782
    mean_lift_N: 0.03361800996399632
    mean_lift_gf: 3.4280829808340583
    mean_drag_N: 0.01931823757926949
    lift_to_drag: 1.7402213750633233
    lift_coefficient: 1.3587638359255003
    aero_power_W: 0.10793779869403736
    damping_power_W: 0.0013661105157897558
    input_power_W: 0.10928335793347517
    rotation_amplitude_deg: 67.69502701138921
    alpha_midstroke_deg: 24.7257415695374
    flip_phase_deg: -15.81154351907238
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.02105262456373902, 0.13618479379950185]
    - [0.02105262456373902, -0.13618479379950185]
    - [0.004256082813000463, 0.0]
    - [5.407112567468983e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018805494945033733}
  stable: true
  collocation_multipliers:
  - [0.02105262456373902, 0.13618479379950185]
  - [0.02105262456373902, -0.13618479379950185]
  - [0.004256082813000463, 0.0]
  - [5.407112567468983e-09, 0.0]
  arclength: 9.352306189953676
  newton_iterations: 4
- parameter: 8.32763278734213
  frequency_hz: 8.32763278734
  initial_state: [1.0646341663873315, -1.131872371708494, 48.986958804196014, 1.2282652890045052]
  metrics:
    stroke_amplitude_deg: 82.38877212859249
    mean_lift_N: 0.03371560210372393
    mean_lift_gf: 3.4380346095480037
    mean_drag_N: 0.01935989370628404
    lift_to_drag: 1.7415179347178007
    lift_coefficient: 1.3588274052881992
    aero_power_W: 0.10829119675153182
    damping_power_W: 0.0013652173033383316
    input_power_W: 0.10966594818613842
    rotation_amplitude_deg: 67.6949778607217
    alpha_midstroke_deg: 24.756758317230194
    flip_phase_deg: -15.775157165570004
    flip_duration: 0.139
    floquet_multipliers:
    - [0.03025129174366914, 0.10738432688277837]
    - [0.03025129174366914, -0.10738432688277837]
    - [0.039413725562885596, 0.0]
    - [8.810570405513306e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.693793676131797e-05}
  stable: true
  collocation_multipliers:
  - [0.03025129174366914, 0.10738432688277837]
  - [0.03025129174366914, -0.10738432688277837]
  - [0.039413725562885596, 0.0]
  - [8.810570405513306e-10, 0.0]
  arclength: 9.371566925939272
  newton_iterations: 4
- parameter: 8.332208726843431
  frequency_hz: 8.33220872684
  initial_state: [1.0635736882748386, -1.1319047297242937, 49.137506036737896, 1.1533642606613277]
  metrics:
    stroke_amplitude_deg: 82.44176887649729
    mean_lift_N: 0.03380066325753203
    mean_lift_gf: 3.4467084333112767
    mean_drag_N: 0.019410561317026807
    lift_to_drag: 1.7413542403785267
    lift_coefficient: 1.3590108032178776
    aero_power_W: 0.1087123127844405
    damping_power_W: 0.0013676824483066625
    input_power_W: 0.1100743407920115
    rotation_amplitude_deg: 67.7006244791399
    alpha_midstroke_deg: 24.74722681559579
    flip_phase_deg: -15.765514045661833
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.06761101759896879, 0.23244558283077557]
    - [0.06761101759896879, -0.23244558283077557]
    - [0.014233768802580133, 0.0]
    - [5.258820569860027e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.136929001778957e-05}
  stable: true
  collocation_multipliers:
  - [0.06761101759896879, 0.23244558283077557]
  - [0.06761101759896879, -0.23244558283077557]
  - [0.014233768802580133, 0.0]
  - [5.258820569860027e-10, 0.0]
  arclength: 9.396605882720545
  newton_iterations: 5
- parameter: 8.33857852927911
  frequency_hz: 8.33857852928
  initial_state: [1.062640500676466, -1.1319312127893044, 49.31341940915668, 0.8510166693740486]
  metrics:
    stroke_amplitude_deg: 82.50942512580076
    mean_lift_N: 0.03390999743148495
    mean_lift_gf: 3.4578574162925104
    mean_drag_N: 0.01946324495914223
    lift_to_drag: 1.7422581641791868
    lift_coefficient: 1.3590929489608932
    aero_power_W: 0.10917161392542304
    damping_power_W: 0.001368478258728635
    input_power_W: 0.1105493225739846
    rotation_amplitude_deg: 67.69906259488354
    alpha_midstroke_deg: 24.76809672872948
    flip_phase_deg: -15.747546625618952
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.780881637602213, 0.0]
    - [0.24822380547608083, 0.0]
    - [0.03703112884814094, 0.0]
    - [5.970171732992745e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.349567069254951e-05}
  stable: true
  collocation_multipliers:
  - [0.780881637602213, 0.0]
  - [0.24822380547608083, 0.0]
  - [0.03703112884814094, 0.0]
  - [5.970171732992745e-11, 0.0]
  arclength: 9.4291565265362
  newton_iterations: 3
- parameter: 8.338811491335514
  frequency_hz: 8.33881149134
  initial_state: [1.0622596454756352, -1.131953392410907, 49.33722385862493, 1.1458652607066646]
  metrics:
    stroke_amplitude_deg: 82.51797221033304
    mean_lift_N: 0.03391868745618089
    mean_lift_gf: 3.4587435521998735
    mean_drag_N: 0.019473950995888105
    lift_to_drag: 1.741746575378708
    lift_coefficient: 1.3590836961653368
    aero_power_W: 0.10926972838025399
    damping_power_W: 0.0013705931279735662
    input_power_W: 0.11062925184361895
    rotation_amplitude_deg: 67.70130538613012
    alpha_midstroke_deg: 24.760875967795283
    flip_phase_deg: -15.761742361549977
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.35713437231143347, 0.18234278503867823]
    - [0.35713437231143347, -0.18234278503867823]
    - [0.04798458470522667, 0.0]
    - [5.32353309686066e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010006091900770495}
  stable: true
  collocation_multipliers:
  - [0.35713437231143347, 0.18234278503867823]
  - [0.35713437231143347, -0.18234278503867823]
  - [0.04798458470522667, 0.0]
  - [5.32353309686066e-11, 0.0]
  arclength: 9.450314445016376
  newton_iterations: 3
- parameter: 8.34677179376395
  frequency_hz: 8.34677179376
  initial_state: [1.0612247475521301, -1.1319875824819503, 49.55342550000012, 0.6076063664768296]
  metrics:
    stroke_amplitude_deg: 82.60287922228335
    mean_lift_N: 0.03405375122597551
    mean_lift_gf: 3.4725162237844227
    mean_drag_N: 0.019536454688328753
    lift_to_drag: 1.743087564721736
    lift_coefficient: 1.3590958294472142
    aero_power_W: 0.10982422730881922
    damping_power_W: 0.001371257584844329
    input_power_W: 0.11120844183311902
    rotation_amplitude_deg: 67.70518182435137
    alpha_midstroke_deg: 24.756360178220547
    flip_phase_deg: -15.742366156902989
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.23766200001060506, 0.25039313611721414]
    - [0.23766200001060506, -0.25039313611721414]
    - [0.01738829888897932, 0.0]
    - [2.039011899127576e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011651039473173197}
  stable: true
  collocation_multipliers:
  - [0.23766200001060506, 0.25039313611721414]
  - [0.23766200001060506, -0.25039313611721414]
  - [0.01738829888897932, 0.0]
  - [2.039011899127576e-10, 0.0]
  arclength: 9.477819739040605
  newton_iterations: 6
- parameter: 8.348213182474504
  frequency_hz: 8.34821318247
  initial_state: [1.0605985698429654, -1.132002879577766, 49.613330717743224, 0.8572103864150928]
  metrics:
    stroke_amplitude_deg: 82.62337108882538
    mean_lift_N: 0.03408385699220848
    mean_lift_gf: 3.475586157577611
    mean_drag_N: 0.01955886936048199
    lift_to_drag: 1.742629206424054
    lift_coefficient: 1.359153234423859
    aero_power_W: 0.11001924911854116
    damping_power_W: 0.0013736177725053493
    input_power_W: 0.11138485390569765
    rotation_amplitude_deg: 67.70983559449438
    alpha_midstroke_deg: 24.757539600161113
    flip_phase_deg: -15.75059881924815
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.1800069798463474, 0.25360870530548174]
    - [0.1800069798463474, -0.25360870530548174]
    - [0.012093598003272643, 0.0]
    - [3.5312114799461147e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.193963153776869e-05}
  stable: true
  collocation_multipliers:
  - [0.1800069798463474, 0.25360870530548174]
  - [0.1800069798463474, -0.25360870530548174]
  - [0.012093598003272643, 0.0]
  - [3.5312114799461147e-10, 0.0]
  arclength: 9.505325033064834
  newton_iterations: 3
- parameter: 8.35489747102799
  frequency_hz: 8.35489747103
  initial_state: [1.0595899864984741, -1.1320514796319856, 49.80463153963893, 0.4557355115575764]
  metrics:
    stroke_amplitude_deg: 82.69979327243912
    mean_lift_N: 0.03419931783643306
    mean_lift_gf: 3.4873598870596036
    mean_drag_N: 0.019614095098627778
    lift_to_drag: 1.7436092597932638
    lift_coefficient: 1.3590608974736176
    aero_power_W: 0.11052295190872666
    damping_power_W: 0.0013752231004968071
    input_power_W: 0.11190478842865764
    rotation_amplitude_deg: 67.7092940021989
    alpha_midstroke_deg: 24.7064194140647
    flip_phase_deg: -15.748751053029755
    flip_duration: 0.14
    floquet_multipliers:
    - [0.16790824131738158, 0.23564850733144524]
    - [0.16790824131738158, -0.23564850733144524]
    - [0.0012668346267150656, 0.0]
    - [3.803882761319891e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.909862774454608e-05}
  stable: true
  collocation_multipliers:
  - [0.16790824131738158, 0.23564850733144524]
  - [0.16790824131738158, -0.23564850733144524]
  - [0.0012668346267150656, 0.0]
  - [3.803882761319891e-09, 0.0]
  arclength: 9.541081915296331
  newton_iterations: 4
- parameter: 8.36162313832439
  frequency_hz: 8.36162313832
  initial_state: [1.0584619228453471, -1.1321015584804113, 49.99943273553218, 0.31324020495691624]
  metrics:
    stroke_amplitude_deg: 82.78089278283721
    mean_lift_N: 0.03431672671916523
    mean_lift_gf: 3.4993322611865656
    mean_drag_N: 0.01967077142222149
    lift_to_drag: 1.7445541907115365
    lift_coefficient: 1.3588672626852936
    aero_power_W: 0.11106273940723381
    damping_power_W: 0.0013780744055910872
    input_power_W: 0.11245224511164258
    rotation_amplitude_deg: 67.718922576068
    alpha_midstroke_deg: 24.75922164240655
    flip_phase_deg: -15.759237641464455
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.27458003962206196, 0.2034626384767222]
    - [0.27458003962206196, -0.2034626384767222]
    - [0.0007700632177621412, 0.0]
    - [4.453155492067277e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010165469623421472}
  stable: true
  collocation_multipliers:
  - [0.27458003962206196, 0.2034626384767222]
  - [0.27458003962206196, -0.2034626384767222]
  - [0.0007700632177621412, 0.0]
  - [4.453155492067277e-09, 0.0]
  arclength: 9.587565862197279
  newton_iterations: 4
- parameter: 8.36405470661006
  frequency_hz: 8.36405470661
  initial_state: [1.0576740536717195, -1.1321138323314153, 50.08839422987304, 0.4638749078825658]
  metrics:
    stroke_amplitude_deg: 82.81188774986093
    mean_lift_N: 0.034364067737428304
    mean_lift_gf: 3.5041597015727395
    mean_drag_N: 0.019701802919299786
    lift_to_drag: 1.7442092928340804
    lift_coefficient: 1.3589329796527643
    aero_power_W: 0.1113325894115876
    damping_power_W: 0.0013805755585500805
    input_power_W: 0.11270543417943098
    rotation_amplitude_deg: 67.7238591483156
    alpha_midstroke_deg: 24.75954177566448
    flip_phase_deg: -15.76490062375051
    flip_duration: 0.14
    floquet_multipliers:
    - [0.07449939020407934, 0.22065041601281207]
    - [0.07449939020407934, -0.22065041601281207]
    - [0.00020247368442078518, 0.0]
    - [3.6503684602576015e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.859288341325719e-05}
  stable: true
  collocation_multipliers:
  - [0.07449939020407934, 0.22065041601281207]
  - [0.07449939020407934, -0.22065041601281207]
  - [0.00020247368442078518, 0.0]
  - [3.6503684602576015e-08, 0.0]
  arclength: 9.617780427682895
  newton_iterations: 4
- parameter: 8.36942191516632
  frequency_hz: 8.36942191517
  initial_state: [1.056792566465364, -1.1321523356424639, 50.24359284471127, 0.3364230536626999]
  metrics:
    stroke_amplitude_deg: 82.87782167042013
    mean_lift_N: 0.03445772678466685
    mean_lift_gf: 3.513710266468861
    mean_drag_N: 0.019746015326401658
    lift_to_drag: 1.7450471001404884
    lift_coefficient: 1.3587251528594155
    aero_power_W: 0.11175973962573361
    damping_power_W: 0.0013827336484116192
    input_power_W: 0.11314378383089504
    rotation_amplitude_deg: 67.72514249856287
    alpha_midstroke_deg: 24.726625960444057
    flip_phase_deg: -15.775946432700673
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.3040566894036374, 0.16477714170181437]
    - [0.3040566894036374, -0.16477714170181437]
    - [4.1838572350707933e-05, 0.0]
    - [7.913940083572856e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1583108726237861e-05}
  stable: true
  collocation_multipliers:
  - [0.3040566894036374, 0.16477714170181437]
  - [0.3040566894036374, -0.16477714170181437]
  - [4.1838572350707933e-05, 0.0]
  - [7.913940083572856e-08, 0.0]
  arclength: 9.657059362814195
  newton_iterations: 3
- parameter: 8.371111406359917
  frequency_hz: 8.37111140636
  initial_state: [1.0561280912699276, -1.1321613425697161, 50.31044523534156, 0.485601892565534]
  metrics:
    stroke_amplitude_deg: 82.89913257289554
    mean_lift_N: 0.034491953100492995
    mean_lift_gf: 3.5172003793847026
    mean_drag_N: 0.019771062108204798
    lift_to_drag: 1.744567535710647
    lift_coefficient: 1.3588269195448899
    aero_power_W: 0.11196959980516939
    damping_power_W: 0.0013849743730345023
    input_power_W: 0.11333398027654318
    rotation_amplitude_deg: 67.73150818028688
    alpha_midstroke_deg: 24.71912472124577
    flip_phase_deg: -15.779942433200361
    flip_duration: 0.14
    floquet_multipliers:
    - [0.040312056253376555, 0.1963471503365547]
    - [0.040312056253376555, -0.1963471503365547]
    - [1.1100808551275035e-05, 0.0]
    - [8.811726671081846e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018170985974785432}
  stable: true
  collocation_multipliers:
  - [0.040312056253376555, 0.1963471503365547]
  - [0.040312056253376555, -0.1963471503365547]
  - [1.1100808551275035e-05, 0.0]
  - [8.811726671081846e-07, 0.0]
  arclength: 9.68259067064954
  newton_iterations: 4
- parameter: 8.376623094253759
  frequency_hz: 8.37662309425
  initial_state: [1.0556289796713119, -1.13223681756672, 50.45784331907617, -0.06445214134545225]
  metrics:
    stroke_amplitude_deg: 82.96962273736762
    mean_lift_N: 0.034584259732283684
    mean_lift_gf: 3.5266130362849375
    mean_drag_N: 0.019806088321265305
    lift_to_drag: 1.7461428612913648
    lift_coefficient: 1.358359970722811
    aero_power_W: 0.11234559402485572
    damping_power_W: 0.0013860755217356732
    input_power_W: 0.11374116980137616
    rotation_amplitude_deg: 67.73129324779828
    alpha_midstroke_deg: 24.762593241401515
    flip_phase_deg: -15.79637326306002
    flip_duration: 0.14
    floquet_multipliers:
    - [0.14976549984523854, 0.2251313574016599]
    - [0.14976549984523854, -0.2251313574016599]
    - [0.000249630539654361, 0.0]
    - [2.1400330761677674e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.352520728737193e-05}
  stable: true
  collocation_multipliers:
  - [0.14976549984523854, 0.2251313574016599]
  - [0.14976549984523854, -0.2251313574016599]
  - [0.000249630539654361, 0.0]
  - [2.1400330761677674e-08, 0.0]
  arclength: 9.71578137083549
  newton_iterations: 4
- parameter: 8.382060811567532
  frequency_hz: 8.38206081157
  initial_state: [1.0546180546715571, -1.1322646719838478, 50.61745514617778, -0.04488734863917252]
  metrics:
    stroke_amplitude_deg: 83.03721401911973
    mean_lift_N: 0.03467993162532829
    mean_lift_gf: 3.5363688543313256
    mean_drag_N: 0.01985230574569609
    lift_to_drag: 1.7468969131128147
    lift_coefficient: 1.3581372147948034
    aero_power_W: 0.11280021066063675
    damping_power_W: 0.001388871640829553
    input_power_W: 0.11420111720333202
    rotation_amplitude_deg: 67.73600994913623
    alpha_midstroke_deg: 24.756499859755134
    flip_phase_deg: -15.811390778141313
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.12848744647999757, 0.22945525236926081]
    - [0.12848744647999757, -0.22945525236926081]
    - [0.003294870116148877, 0.0]
    - [1.6197641059391128e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010538339869556891}
  stable: true
  collocation_multipliers:
  - [0.12848744647999757, 0.22945525236926081]
  - [0.12848744647999757, -0.22945525236926081]
  - [0.003294870116148877, 0.0]
  - [1.6197641059391128e-09, 0.0]
  arclength: 9.758929281077224
  newton_iterations: 4
- parameter: 8.389295371478651
  frequency_hz: 8.38929537148
  initial_state: [1.0533185326217913, -1.1323348943710783, 50.8358664379459, -0.24722693124265374]
  metrics:
    stroke_amplitude_deg: 83.13133499136211
    mean_lift_N: 0.03480870381781341
    mean_lift_gf: 3.5494999635771043
    mean_drag_N: 0.01991473110907781
    lift_to_drag: 1.7478872110879982
    lift_coefficient: 1.3577504094265798
    aero_power_W: 0.11341536525331015
    damping_power_W: 0.0013929280662623956
    input_power_W: 0.1148228121759041
    rotation_amplitude_deg: 67.74418693659284
    alpha_midstroke_deg: 24.748408978872497
    flip_phase_deg: -15.836281296402019
    flip_duration: 0.14
    floquet_multipliers:
    - [0.1605523681943158, 0.22032866375197258]
    - [0.1605523681943158, -0.22032866375197258]
    - [0.007942422977024192, 0.0]
    - [5.904307823936958e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012644574763854852}
  stable: true
  collocation_multipliers:
  - [0.1605523681943158, 0.22032866375197258]
  - [0.1605523681943158, -0.22032866375197258]
  - [0.007942422977024192, 0.0]
  - [5.904307823936958e-10, 0.0]
  arclength: 9.815021564391477
  newton_iterations: 5
- parameter: 8.397439300616986
  frequency_hz: 8.39743930062
  initial_state: [1.0515267839839664, -1.132395250603295, 51.09632133217254, -0.3151963045488888]
  metrics:
    stroke_amplitude_deg: 83.23778134900165
    mean_lift_N: 0.034957559960106986
    mean_lift_gf: 3.5646790657469154
    mean_drag_N: 0.01999308215080945
    lift_to_drag: 1.7484827850163
    lift_coefficient: 1.3574346914344262
    aero_power_W: 0.11416546458900592
    damping_power_W: 0.0013985022851278187
    input_power_W: 0.11556704335757506
    rotation_amplitude_deg: 67.75288151323797
    alpha_midstroke_deg: 24.713514769513377
    flip_phase_deg: -15.864747356231714
    flip_duration: 0.14
    floquet_multipliers:
    - [0.2582545625761239, 0.16959371487598482]
    - [0.2582545625761239, -0.16959371487598482]
    - [0.02424559643730268, 0.0]
    - [1.588533360235004e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6620767927771302e-05}
  stable: true
  collocation_multipliers:
  - [0.2582545625761239, 0.16959371487598482]
  - [0.2582545625761239, -0.16959371487598482]
  - [0.02424559643730268, 0.0]
  - [1.588533360235004e-10, 0.0]
  arclength: 9.887941532700006
  newton_iterations: 5
- parameter: 8.398548312174631
  frequency_hz: 8.39854831217
  initial_state: [1.0508970300489173, -1.132357098320433, 51.14074958720865, 0.056273873273492196]
  metrics:
    stroke_amplitude_deg: 83.24735782729957
    mean_lift_N: 0.034980501141803975
    mean_lift_gf: 3.5670184152390445
    mean_drag_N: 0.020012796051941152
    lift_to_drag: 1.7479067418173695
    lift_coefficient: 1.3576544009532856
    aero_power_W: 0.11432083490777575
    damping_power_W: 0.00140018708506506
    input_power_W: 0.11570155004444577
    rotation_amplitude_deg: 67.75782379865193
    alpha_midstroke_deg: 24.71810608059301
    flip_phase_deg: -15.861994699131097
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.19435747615838278, 0.21005286489926597]
    - [0.19435747615838278, -0.21005286489926597]
    - [0.012664654917754814, 0.0]
    - [3.261098990673454e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016829461997325731}
  stable: true
  collocation_multipliers:
  - [0.19435747615838278, 0.21005286489926597]
  - [0.19435747615838278, -0.21005286489926597]
  - [0.012664654917754814, 0.0]
  - [3.261098990673454e-10, 0.0]
  arclength: 9.911640522400278
  newton_iterations: 3
- parameter: 8.40408208813803
  frequency_hz: 8.40408208814
  initial_state: [1.050149360624251, -1.13241991599904, 51.29710074431632, -0.2376549846540799]
  metrics:
    stroke_amplitude_deg: 83.32139737726209
    mean_lift_N: 0.03507631306095464
    mean_lift_gf: 3.576788511974491
    mean_drag_N: 0.020052399234938845
    lift_to_drag: 1.7492327302080877
    lift_coefficient: 1.3571656135753174
    aero_power_W: 0.11474842462995513
    damping_power_W: 0.001402537873424585
    input_power_W: 0.11615057848136309
    rotation_amplitude_deg: 67.75806660877902
    alpha_midstroke_deg: 24.73453251772846
    flip_phase_deg: -15.885903163262006
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.14171662684590192, 0.22126815658564772]
    - [0.14171662684590192, -0.22126815658564772]
    - [0.0021654159717524593, 0.0]
    - [2.431307865802672e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3062428241402167e-06}
  stable: true
  collocation_multipliers:
  - [0.14171662684590192, 0.22126815658564772]
  - [0.14171662684590192, -0.22126815658564772]
  - [0.0021654159717524593, 0.0]
  - [2.431307865802672e-09, 0.0]
  arclength: 9.942449209010631
  newton_iterations: 5
- parameter: 8.409401098909093
  frequency_hz: 8.40940109891
  initial_state: [1.049294111364555, -1.1324667379315752, 51.450569028164864, -0.3734348644447231]
  metrics:
    stroke_amplitude_deg: 83.3913333748455
    mean_lift_N: 0.035169332418607424
    mean_lift_gf: 3.5862738466864243
    mean_drag_N: 0.020093642576514997
    lift_to_drag: 1.7502716237081155
    lift_coefficient: 1.3567652922045732
    aero_power_W: 0.11517952329048181
    damping_power_W: 0.0014051463770807428
    input_power_W: 0.11659561402505643
    rotation_amplitude_deg: 67.76278054602061
    alpha_midstroke_deg: 24.70159524332233
    flip_phase_deg: -15.907050982694903
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.18229355090801336, 0.20625213013604135]
    - [0.18229355090801336, -0.20625213013604135]
    - [0.016429332685661886, 0.0]
    - [2.570935343111415e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.386594500478735e-05}
  stable: true
  collocation_multipliers:
  - [0.18229355090801336, 0.20625213013604135]
  - [0.18229355090801336, -0.20625213013604135]
  - [0.016429332685661886, 0.0]
  - [2.570935343111415e-10, 0.0]
  arclength: 9.982500501604092
  newton_iterations: 4
- parameter: 8.416516246316785
  frequency_hz: 8.41651624632
  initial_state: [1.0480499312781772, -1.1325804149855385, 51.670656681037364, -0.7685596256074713]
  metrics:
    stroke_amplitude_deg: 83.4910673006157
    mean_lift_N: 0.0352976677537377
    mean_lift_gf: 3.5993604088794546
    mean_drag_N: 0.020153641238254767
    lift_to_drag: 1.7514288031850642
    lift_coefficient: 1.3561690355343137
    aero_power_W: 0.11579984709626737
    damping_power_W: 0.0014097540933811204
    input_power_W: 0.11722520077744211
    rotation_amplitude_deg: 67.7715744153548
    alpha_midstroke_deg: 24.744415285959235
    flip_phase_deg: -15.942785770769282
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.18567247219809102, 0.2025247185993583]
    - [0.18567247219809102, -0.2025247185993583]
    - [0.016959140616014032, 0.0]
    - [2.597469232833462e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013307367093567225}
  stable: true
  collocation_multipliers:
  - [0.18567247219809102, 0.2025247185993583]
  - [0.18567247219809102, -0.2025247185993583]
  - [0.016959140616014032, 0.0]
  - [2.597469232833462e-10, 0.0]
  arclength: 10.03456718197559
  newton_iterations: 5
- parameter: 8.423544799736806
  frequency_hz: 8.42354479974
  initial_state: [1.046321606841734, -1.1325628745297338, 51.89074719653009, -0.4858913994048218]
  metrics:
    stroke_amplitude_deg: 83.57751367281583
    mean_lift_N: 0.0354255912863215
    mean_lift_gf: 3.6124049788991655
    mean_drag_N: 0.020221775599701997
    lift_to_drag: 1.751853644684078
    lift_coefficient: 1.356004105593743
    aero_power_W: 0.11645387171772313
    damping_power_W: 0.0014145392106571044
    input_power_W: 0.11787124354946901
    rotation_amplitude_deg: 67.77562879241084
    alpha_midstroke_deg: 24.729042393199894
    flip_phase_deg: -15.962639216294692
    flip_duration: 0.139
    floquet_multipliers:
    - [0.16708848078667676, 0.21321522615085287]
    - [0.16708848078667676, -0.21321522615085287]
    - [0.0059564339692566425, 0.0]
    - [7.90031531541027e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4031485572542303e-05}
  stable: true
  collocation_multipliers:
  - [0.16708848078667676, 0.21321522615085287]
  - [0.16708848078667676, -0.21321522615085287]
  - [0.0059564339692566425, 0.0]
  - [7.90031531541027e-10, 0.0]
  arclength: 10.102253866458536
  newton_iterations: 4
- parameter: 8.43450955178713
  frequency_hz: 8.43450955179
  initial_state: [1.0443894767527546, -1.1327022882263804, 52.22265773680502, -0.9186334453304531]
  metrics:
    stroke_amplitude_deg: 83.72915911148813
    mean_lift_N: 0.035622065828349994
    mean_lift_gf: 3.632439806493552
    mean_drag_N: 0.020311572813619245
    lift_to_drag: 1.7537817556139625
    lift_coefficient: 1.3550600607154348
    aero_power_W: 0.11739952977184223
    damping_power_W: 0.0014213917363000764
    input_power_W: 0.1188349442269927
    rotation_amplitude_deg: 67.79003435620274
    alpha_midstroke_deg: 24.736927280856808
    flip_phase_deg: -16.01588137831364
    flip_duration: 0.13875
    floquet_multipliers:
    - [-0.0033040534736898785, 0.19857507001793936]
    - [-0.0033040534736898785, -0.19857507001793936]
    - [0.0013655222346641252, 0.0]
    - [6.188303773472658e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011800164456346216}
  stable: true
  collocation_multipliers:
  - [-0.0033040534736898785, 0.19857507001793936]
  - [-0.0033040534736898785, -0.19857507001793936]
  - [0.0013655222346641252, 0.0]
  - [6.188303773472658e-09, 0.0]
  arclength: 10.190246556286368
  newton_iterations: 5
- parameter: 8.450274154303727
  frequency_hz: 8.4502741543
  initial_state: [1.040794006582477, -1.132750251006616, 52.71526648577634, -0.7728364321804706]
  metrics:
    stroke_amplitude_deg: 83.93357976266226
    mean_lift_N: 0.03590933674959915
    mean_lift_gf: 3.661733288085039
    mean_drag_N: 0.020456933493659075
    lift_to_drag: 1.7553626383313887
    lift_coefficient: 1.3542750092162439
    aero_power_W: 0.118850063357851
    damping_power_W: 0.0014322668064975003
    input_power_W: 0.12028213624170482
    rotation_amplitude_deg: 67.80537980255845
    alpha_midstroke_deg: 24.743341337319496
    flip_phase_deg: -16.07511657880148
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.11702647314564624, 0.21925883894483134]
    - [0.11702647314564624, -0.21925883894483134]
    - [0.0012506403388114987, 0.0]
    - [3.984702137521405e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6122314563364362e-06}
  stable: true
  collocation_multipliers:
  - [0.11702647314564624, 0.21925883894483134]
  - [0.11702647314564624, -0.21925883894483134]
  - [0.0012506403388114987, 0.0]
  - [3.984702137521405e-09, 0.0]
  arclength: 10.30463705306255
  newton_iterations: 6
- parameter: 8.463221806485558
  frequency_hz: 8.46322180649
  initial_state: [1.0379050930630684, -1.132773157752304, 53.109539324914174, -0.5447087026080346]
  metrics:
    stroke_amplitude_deg: 84.0982762944248
    mean_lift_N: 0.036143060296212774
    mean_lift_gf: 3.685566457068701
    mean_drag_N: 0.02057197234412945
    lift_to_drag: 1.7569078789145265
    lift_coefficient: 1.353604714297933
    aero_power_W: 0.12001443581571283
    damping_power_W: 0.0014405504192258334
    input_power_W: 0.12145172421727721
    rotation_amplitude_deg: 67.82084215605667
    alpha_midstroke_deg: 24.700895073383812
    flip_phase_deg: -16.12086401957332
    flip_duration: 0.138
    floquet_multipliers:
    - [0.20320101980500832, 0.18910645172466783]
    - [0.20320101980500832, -0.18910645172466783]
    - [0.015254424526078461, 0.0]
    - [2.6507264096516785e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6858553737975367e-05}
  stable: true
  collocation_multipliers:
  - [0.20320101980500832, 0.18910645172466783]
  - [0.20320101980500832, -0.18910645172466783]
  - [0.015254424526078461, 0.0]
  - [2.6507264096516785e-10, 0.0]
  arclength: 10.41902754983873
  newton_iterations: 4
- parameter: 8.482098009390155
  frequency_hz: 8.48209800939
  initial_state: [1.0339823956265963, -1.132887320273697, 53.68326950079773, -0.7072906932485168]
  metrics:
    stroke_amplitude_deg: 84.34872256782403
    mean_lift_N: 0.03648439212626338
    mean_lift_gf: 3.7203726171795037
    mean_drag_N: 0.020732730115216487
    lift_to_drag: 1.7597485677723739
    lift_coefficient: 1.3522472090115034
    aero_power_W: 0.12169468784613988
    damping_power_W: 0.0014526916459141855
    input_power_W: 0.12315308457346559
    rotation_amplitude_deg: 67.84082225868549
    alpha_midstroke_deg: 24.680453468115985
    flip_phase_deg: -16.198024970457457
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.18356798780124045, 0.1982031316629098]
    - [0.18356798780124045, -0.1982031316629098]
    - [0.008072747154158575, 0.0]
    - [5.073360387234541e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6325119921177624e-05}
  stable: true
  collocation_multipliers:
  - [0.18356798780124045, 0.1982031316629098]
  - [0.18356798780124045, -0.1982031316629098]
  - [0.008072747154158575, 0.0]
  - [5.073360387234541e-10, 0.0]
  arclength: 10.567735195647765
  newton_iterations: 7
- parameter: 8.49125066439586
  frequency_hz: 8.4912506644
  initial_state: [1.031623913196953, -1.1329184706171251, 53.978153590929885, -0.5974845313404116]
  metrics:
    stroke_amplitude_deg: 84.46701707335936
    mean_lift_N: 0.03665392394807675
    mean_lift_gf: 3.7376600519113814
    mean_drag_N: 0.020821992612828966
    lift_to_drag: 1.7603466022504168
    lift_coefficient: 1.351809230080919
    aero_power_W: 0.12258152400965594
    damping_power_W: 0.0014598140305455813
    input_power_W: 0.12402669009750299
    rotation_amplitude_deg: 67.85581600241794
    alpha_midstroke_deg: 24.673903852119548
    flip_phase_deg: -16.23082565334247
    flip_duration: 0.137
    floquet_multipliers:
    - [0.05758514254798859, 0.19632284896689547]
    - [0.05758514254798859, -0.19632284896689547]
    - [0.001331900837232952, 0.0]
    - [4.535237041425137e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000118103149306162}
  stable: true
  collocation_multipliers:
  - [0.05758514254798859, 0.19632284896689547]
  - [0.05758514254798859, -0.19632284896689547]
  - [0.001331900837232952, 0.0]
  - [4.535237041425137e-09, 0.0]
  arclength: 10.656959783133187
  newton_iterations: 5
- parameter: 8.5048962370707
  frequency_hz: 8.50489623707
  initial_state: [1.028502873549612, -1.1329754355101684, 54.39605346881639, -0.5411983624487482]
  metrics:
    stroke_amplitude_deg: 84.64208321480365
    mean_lift_N: 0.03690206464847719
    mean_lift_gf: 3.762963361441184
    mean_drag_N: 0.020942463955456778
    lift_to_drag: 1.7620689106575718
    lift_coefficient: 1.350991169254454
    aero_power_W: 0.12382106332741152
    damping_power_W: 0.0014686609125032159
    input_power_W: 0.12527406888061027
    rotation_amplitude_deg: 67.87068792126533
    alpha_midstroke_deg: 24.69009171539806
    flip_phase_deg: -16.276604543837003
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.043147428615067505, 0.20009916473725306]
    - [0.043147428615067505, -0.20009916473725306]
    - [1.766839532031309e-05, 0.0]
    - [3.8237501600424283e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001249688738009449}
  stable: true
  collocation_multipliers:
  - [0.043147428615067505, 0.20009916473725306]
  - [0.043147428615067505, -0.20009916473725306]
  - [1.766839532031309e-05, 0.0]
  - [3.8237501600424283e-07, 0.0]
  arclength: 10.772951746864235
  newton_iterations: 5
- parameter: 8.524689036889438
  frequency_hz: 8.52468903689
  initial_state: [1.0239824975873946, -1.1330613006796226, 54.996277100922484, -0.5094862814672925]
  metrics:
    stroke_amplitude_deg: 84.89077867396823
    mean_lift_N: 0.037262113443847826
    mean_lift_gf: 3.7996781208514454
    mean_drag_N: 0.021114710290895157
    lift_to_drag: 1.7647466117456305
    lift_coefficient: 1.3499010303382235
    aero_power_W: 0.1255929375382309
    damping_power_W: 0.001480349492829287
    input_power_W: 0.12706765283955795
    rotation_amplitude_deg: 67.88433680551104
    alpha_midstroke_deg: 24.685570499430167
    flip_phase_deg: -16.328015940787378
    flip_duration: 0.136
    floquet_multipliers:
    - [0.10676506168178426, 0.2135501823712013]
    - [0.10676506168178426, -0.2135501823712013]
    - [4.287018419584269e-05, 0.0]
    - [1.1081017689558677e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.434009266968312e-05}
  stable: true
  collocation_multipliers:
  - [0.10676506168178426, 0.2135501823712013]
  - [0.10676506168178426, -0.2135501823712013]
  - [4.287018419584269e-05, 0.0]
  - [1.1081017689558677e-07, 0.0]
  arclength: 10.923741299714596
  newton_iterations: 5
- parameter: 8.552260681932902
  frequency_hz: 8.55226068193
  initial_state: [1.0175810859032215, -1.1332156443363617, 55.82035102115875, -0.7968814842492724]
  metrics:
    stroke_amplitude_deg: 85.20928571351433
    mean_lift_N: 0.037764358233271955
    mean_lift_gf: 3.850892836317392
    mean_drag_N: 0.021360987017028592
    lift_to_drag: 1.7679126064337238
    lift_coefficient: 1.3491460620211126
    aero_power_W: 0.12799031138658523
    damping_power_W: 0.0014928226216018615
    input_power_W: 0.12949748540594658
    rotation_amplitude_deg: 67.90499040457881
    alpha_midstroke_deg: 24.703191884472538
    flip_phase_deg: -16.326614620615576
    flip_duration: 0.136
    floquet_multipliers:
    - [0.06301505018288939, 0.20258268390402115]
    - [0.06301505018288939, -0.20258268390402115]
    - [0.02455194897817875, 0.0]
    - [2.2416070271286328e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001108237562644232}
  stable: true
  collocation_multipliers:
  - [0.06301505018288939, 0.20258268390402115]
  - [0.06301505018288939, -0.20258268390402115]
  - [0.02455194897817875, 0.0]
  - [2.2416070271286328e-10, 0.0]
  arclength: 11.119767718420066
  newton_iterations: 6
- parameter: 8.577650719503831
  frequency_hz: 8.5776507195
  initial_state: [1.0106539620243542, -1.1332716392030189, 56.58392596304683, -0.24927838048656323]
  metrics:
    stroke_amplitude_deg: 85.4691339575263
    mean_lift_N: 0.0382236439077247
    mean_lift_gf: 3.8977269411801894
    mean_drag_N: 0.021601404904244448
    lift_to_drag: 1.76949805242594
    lift_coefficient: 1.3492403954901442
    aero_power_W: 0.13024866084865808
    damping_power_W: 0.0015037933093865253
    input_power_W: 0.13175736218115883
    rotation_amplitude_deg: 67.9211049945097
    alpha_midstroke_deg: 24.652108026021423
    flip_phase_deg: -16.304261963727782
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.09412110810157451, 0.19049019732659758]
    - [0.09412110810157451, -0.19049019732659758]
    - [0.0006192170664947453, 0.0]
    - [7.815886867840884e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.725046580301734e-05}
  stable: true
  collocation_multipliers:
  - [0.09412110810157451, 0.19049019732659758]
  - [0.09412110810157451, -0.19049019732659758]
  - [0.0006192170664947453, 0.0]
  - [7.815886867840884e-09, 0.0]
  arclength: 11.315794137125536
  newton_iterations: 4
- parameter: 8.613230130825684
  frequency_hz: 8.61323013083
  initial_state: [1.0010435346171673, -1.1334025516854773, 57.63817257176225, 0.5318877808125456]
  metrics:
    stroke_amplitude_deg: 85.83658091352004
    mean_lift_N: 0.03885835723813867
    mean_lift_gf: 3.9624496885418234
    mean_drag_N: 0.021921130046101328
    lift_to_drag: 1.7726438900009915
    lift_coefficient: 1.3487146820738183
    aero_power_W: 0.1333903492886547
    damping_power_W: 0.0015199613415859956
    input_power_W: 0.1349189343445777
    rotation_amplitude_deg: 67.95025543815164
    alpha_midstroke_deg: 24.69920741058037
    flip_phase_deg: -16.327190790696793
    flip_duration: 0.137
    floquet_multipliers:
    - [0.07131933169218962, 0.1933022289652122]
    - [0.07131933169218962, -0.1933022289652122]
    - [0.00016944373933296, 0.0]
    - [2.944817133925374e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.391774719304552e-05}
  stable: true
  collocation_multipliers:
  - [0.07131933169218962, 0.1933022289652122]
  - [0.07131933169218962, -0.1933022289652122]
  - [0.00016944373933296, 0.0]
  - [2.944817133925374e-08, 0.0]
  arclength: 11.570628481442647
  newton_iterations: 7
- parameter: 8.62983876574631
  frequency_hz: 8.62983876575
  initial_state: [0.9960335785140406, -1.13350803097924, 58.145238966049234, 1.288898920810018]
  metrics:
    stroke_amplitude_deg: 86.01172559286532
    mean_lift_N: 0.0391569462259939
    mean_lift_gf: 3.9928972917350882
    mean_drag_N: 0.02207563255650189
    lift_to_drag: 1.7737632715969938
    lift_coefficient: 1.34834398161187
    aero_power_W: 0.1349439937086941
    damping_power_W: 0.0015297494543362795
    input_power_W: 0.13646652976368004
    rotation_amplitude_deg: 67.96625852620653
    alpha_midstroke_deg: 24.652464088698434
    flip_phase_deg: -16.360408915964353
    flip_duration: 0.137
    floquet_multipliers:
    - [0.13223692392496716, 0.19971499554869593]
    - [0.13223692392496716, -0.19971499554869593]
    - [6.157949112946448e-05, 0.0]
    - [5.823726453327826e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.28583775290523e-05}
  stable: true
  collocation_multipliers:
  - [0.13223692392496716, 0.19971499554869593]
  - [0.13223692392496716, -0.19971499554869593]
  - [6.157949112946448e-05, 0.0]
  - [5.823726453327826e-08, 0.0]
  arclength: 11.723529088032913
  newton_iterations: 5
- parameter: 8.652307397394102
  frequency_hz: 8.65230739739
  initial_state: [0.989494023646394, -1.1336947487155293, 58.820192675538294, 2.1446785762760734]
  metrics:
    stroke_amplitude_deg: 86.25225595579003
    mean_lift_N: 0.03955822232255335
    mean_lift_gf: 4.0338160658893045
    mean_drag_N: 0.022276069699288935
    lift_to_drag: 1.7758169576842395
    lift_coefficient: 1.347548890911514
    aero_power_W: 0.13701096382465172
    damping_power_W: 0.0015426842716485703
    input_power_W: 0.13854095611099718
    rotation_amplitude_deg: 67.98837409135004
    alpha_midstroke_deg: 24.656044526152886
    flip_phase_deg: -16.417168001713765
    flip_duration: 0.13675
    floquet_multipliers:
    - [-0.04613863267873812, 0.13753407258131634]
    - [-0.04613863267873812, -0.13753407258131634]
    - [0.008547355107939013, 0.0]
    - [1.0918238224258028e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.161179234930711e-05}
  stable: true
  collocation_multipliers:
  - [-0.04613863267873812, 0.13753407258131634]
  - [-0.04613863267873812, -0.13753407258131634]
  - [0.008547355107939013, 0.0]
  - [1.0918238224258028e-09, 0.0]
  arclength: 11.92229987660026
  newton_iterations: 6
- parameter: 8.66269215551576
  frequency_hz: 8.66269215552
  initial_state: [0.9866900914944107, -1.1337776219432076, 59.12395610403098, 2.429632323205057]
  metrics:
    stroke_amplitude_deg: 86.3656596789855
    mean_lift_N: 0.039742105552576984
    mean_lift_gf: 4.05256693698429
    mean_drag_N: 0.02236045960658015
    lift_to_drag: 1.7773384917759842
    lift_coefficient: 1.3470244910798288
    aero_power_W: 0.13792765135776744
    damping_power_W: 0.0015478484648274323
    input_power_W: 0.13948134849056198
    rotation_amplitude_deg: 67.9937752897002
    alpha_midstroke_deg: 24.621564868009397
    flip_phase_deg: -16.44789202204906
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.2386274764882109, 0.15109450446867176]
    - [0.2386274764882109, -0.15109450446867176]
    - [0.007526908303416382, 0.0]
    - [3.19113781279226e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.193154160328015e-05}
  stable: true
  collocation_multipliers:
  - [0.2386274764882109, 0.15109450446867176]
  - [0.2386274764882109, -0.15109450446867176]
  - [0.007526908303416382, 0.0]
  - [3.19113781279226e-10, 0.0]
  arclength: 11.971992573742096
  newton_iterations: 6
- parameter: 8.66403826597164
  frequency_hz: 8.66403826597
  initial_state: [0.9858820760104494, -1.13384850472162, 59.17484918392149, 2.777603406896005]
  metrics:
    stroke_amplitude_deg: 86.37633959986681
    mean_lift_N: 0.03976779429666087
    mean_lift_gf: 4.0551864598676275
    mean_drag_N: 0.022381502025335884
    lift_to_drag: 1.77681525804853
    lift_coefficient: 1.347143188855895
    aero_power_W: 0.13811099824622475
    damping_power_W: 0.00154984242374719
    input_power_W: 0.1396414778758453
    rotation_amplitude_deg: 67.99884800095586
    alpha_midstroke_deg: 24.686088222953554
    flip_phase_deg: -16.449115125625035
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.17207789690741562, 0.18661421815538518]
    - [0.17207789690741562, -0.18661421815538518]
    - [0.0023656386485556673, 0.0]
    - [1.2100301647999667e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001386607648470603}
  stable: true
  collocation_multipliers:
  - [0.17207789690741562, 0.18661421815538518]
  - [0.17207789690741562, -0.18661421815538518]
  - [0.0023656386485556673, 0.0]
  - [1.2100301647999667e-09, 0.0]
  arclength: 11.996838922313014
  newton_iterations: 3
- parameter: 8.669151206149497
  frequency_hz: 8.66915120615
  initial_state: [0.9849057960429459, -1.1338185564048302, 59.315808050579975, 2.5148634539470383]
  metrics:
    stroke_amplitude_deg: 86.43703425768818
    mean_lift_N: 0.03985677893233523
    mean_lift_gf: 4.064260367437936
    mean_drag_N: 0.022414243986364487
    lift_to_drag: 1.7781897509718267
    lift_coefficient: 1.3466722108513278
    aero_power_W: 0.1385101323843178
    damping_power_W: 0.0015514885861510747
    input_power_W: 0.14007305995610175
    rotation_amplitude_deg: 68.00112560880041
    alpha_midstroke_deg: 24.858922803326834
    flip_phase_deg: -16.46972986705179
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.21319055091794545, 0.16735296579594947]
    - [0.21319055091794545, -0.16735296579594947]
    - [0.007251418316318455, 0.0]
    - [3.5424512710606526e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.16644230978855e-05}
  stable: true
  collocation_multipliers:
  - [0.21319055091794545, 0.16735296579594947]
  - [0.21319055091794545, -0.16735296579594947]
  - [0.007251418316318455, 0.0]
  - [3.5424512710606526e-10, 0.0]
  arclength: 12.029139175455208
  newton_iterations: 5
- parameter: 8.673252903594157
  frequency_hz: 8.67325290359
  initial_state: [0.9835090568956448, -1.1339254930904885, 59.43873281147623, 3.001884075021466]
  metrics:
    stroke_amplitude_deg: 86.47760198522985
    mean_lift_N: 0.0399298760829838
    mean_lift_gf: 4.07171420240182
    mean_drag_N: 0.022453638027038883
    lift_to_drag: 1.7783254559862356
    lift_coefficient: 1.346601943334668
    aero_power_W: 0.13890815572770626
    damping_power_W: 0.0015542433944560018
    input_power_W: 0.14046358375275209
    rotation_amplitude_deg: 68.0065378468178
    alpha_midstroke_deg: 24.867047843695648
    flip_phase_deg: -16.47796412903076
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.007071679636139069, 0.17333701088727962]
    - [0.007071679636139069, -0.17333701088727962]
    - [0.0009958769633330398, 0.0]
    - [6.140896389739165e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.43372038625715e-06}
  stable: true
  collocation_multipliers:
  - [0.007071679636139069, 0.17333701088727962]
  - [0.007071679636139069, -0.17333701088727962]
  - [0.0009958769633330398, 0.0]
  - [6.140896389739165e-09, 0.0]
  arclength: 12.07112950454006
  newton_iterations: 4
- parameter: 8.680610906118602
  frequency_hz: 8.68061090612
  initial_state: [0.9814683430019844, -1.1339906244712408, 59.65611714244205, 3.179112583080341]
  metrics:
    stroke_amplitude_deg: 86.55897640626787
    mean_lift_N: 0.040060686880470556
    mean_lift_gf: 4.085053191504801
    mean_drag_N: 0.022514811759101083
    lift_to_drag: 1.7793036561488
    lift_coefficient: 1.3461893738995168
    aero_power_W: 0.13957301780094833
    damping_power_W: 0.0015584065873367288
    input_power_W: 0.14113915651374864
    rotation_amplitude_deg: 68.01428000317871
    alpha_midstroke_deg: 24.86439938416622
    flip_phase_deg: -16.502590957920187
    flip_duration: 0.13625
    floquet_multipliers:
    - [-0.039445301019433096, 0.16264892252089103]
    - [-0.039445301019433096, -0.16264892252089103]
    - [0.00759589827929427, 0.0]
    - [8.475847079849835e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.478370180589474e-05}
  stable: true
  collocation_multipliers:
  - [-0.039445301019433096, 0.16264892252089103]
  - [-0.039445301019433096, -0.16264892252089103]
  - [0.00759589827929427, 0.0]
  - [8.475847079849835e-10, 0.0]
  arclength: 12.125716932350368
  newton_iterations: 4
- parameter: 8.694453693819941
  frequency_hz: 8.69445369382
  initial_state: [0.9774146764085145, -1.1341577738204605, 60.0685590216304, 3.653937542920905]
  metrics:
    stroke_amplitude_deg: 86.70972461567209
    mean_lift_N: 0.04030695711036447
    mean_lift_gf: 4.110165766124464
    mean_drag_N: 0.022631605910977626
    lift_to_drag: 1.7810029597065973
    lift_coefficient: 1.345464901261604
    aero_power_W: 0.1408424595107337
    damping_power_W: 0.0015664844861587822
    input_power_W: 0.1424268553124898
    rotation_amplitude_deg: 68.024505077161
    alpha_midstroke_deg: 24.872940734501373
    flip_phase_deg: -16.549049780646403
    flip_duration: 0.136
    floquet_multipliers:
    - [-0.004858398083189087, 0.17166975825160097]
    - [-0.004858398083189087, -0.17166975825160097]
    - [0.004007509942142667, 0.0]
    - [1.521693040319974e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000125757993870005}
  stable: true
  collocation_multipliers:
  - [-0.004858398083189087, 0.17166975825160097]
  - [-0.004858398083189087, -0.17166975825160097]
  - [0.004007509942142667, 0.0]
  - [1.521693040319974e-09, 0.0]
  arclength: 12.196680588503767
  newton_iterations: 6
- parameter: 8.70401998765568
  frequency_hz: 8.70401998766
  initial_state: [0.9735950911900254, -1.1345968878421413, 60.371987705951085, 4.848797997302081]
  metrics:
    stroke_amplitude_deg: 86.7988836933249
    mean_lift_N: 0.04047954839883483
    mean_lift_gf: 4.127765179631661
    mean_drag_N: 0.022732595644892974
    lift_to_drag: 1.7806830786579722
    lift_coefficient: 1.3454891220636387
    aero_power_W: 0.14183663590645457
    damping_power_W: 0.0015740661130833867
    input_power_W: 0.14338422020133157
    rotation_amplitude_deg: 68.03878320641728
    alpha_midstroke_deg: 24.832744226686774
    flip_phase_deg: -16.56705748875681
    flip_duration: 0.136
    floquet_multipliers:
    - [0.2083110509128458, 0.16556703595184297]
    - [0.2083110509128458, -0.16556703595184297]
    - [0.008034101902763624, 0.0]
    - [3.047631869603303e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018469130124082022}
  stable: true
  collocation_multipliers:
  - [0.2083110509128458, 0.16556703595184297]
  - [0.2083110509128458, -0.16556703595184297]
  - [0.008034101902763624, 0.0]
  - [3.047631869603303e-10, 0.0]
  arclength: 12.267644244657166
  newton_iterations: 5
- parameter: 8.715745660611972
  frequency_hz: 8.71574566061
  initial_state: [0.9705152802141886, -1.1346721494253602, 60.71080932509318, 4.94173079152713]
  metrics:
    stroke_amplitude_deg: 86.93071993257134
    mean_lift_N: 0.040686503525920674
    mean_lift_gf: 4.148868729476495
    mean_drag_N: 0.022821033142436904
    lift_to_drag: 1.7828510774239223
    lift_coefficient: 1.3446439163867325
    aero_power_W: 0.14285951282041867
    damping_power_W: 0.0015799366492030185
    input_power_W: 0.1444470005588639
    rotation_amplitude_deg: 68.04353936832456
    alpha_midstroke_deg: 24.840859460847582
    flip_phase_deg: -16.612000197537476
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.22256029573172437, 0.1662836561589012]
    - [0.22256029573172437, -0.1662836561589012]
    - [0.0011684035733418605, 0.0]
    - [1.896925437843161e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.227584659415985e-05}
  stable: true
  collocation_multipliers:
  - [0.22256029573172437, 0.1662836561589012]
  - [0.22256029573172437, -0.1662836561589012]
  - [0.0011684035733418605, 0.0]
  - [1.896925437843161e-09, 0.0]
  arclength: 12.359896997656586
  newton_iterations: 5
- parameter: 8.728936445303466
  frequency_hz: 8.7289364453
  initial_state: [0.966426547481594, -1.1349846794948855, 61.10419078783727, 5.465098757512479]
  metrics:
    stroke_amplitude_deg: 87.0697588749233
    mean_lift_N: 0.040920682067324965
    mean_lift_gf: 4.1727482950166435
    mean_drag_N: 0.022933301127542015
    lift_to_drag: 1.7843345726699937
    lift_coefficient: 1.3439963482427784
    aero_power_W: 0.1440839766136966
    damping_power_W: 0.001587860602368982
    input_power_W: 0.1456841407639609
    rotation_amplitude_deg: 68.05433477252339
    alpha_midstroke_deg: 24.858317988509455
    flip_phase_deg: -16.653678113527963
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.3859833607064065, 0.0]
    - [0.2212522284606839, 0.0]
    - [0.06187802034449631, 0.0]
    - [3.200598521087734e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.44535845206957e-05}
  stable: true
  collocation_multipliers:
  - [0.3859833607064065, 0.0]
  - [0.2212522284606839, 0.0]
  - [0.06187802034449631, 0.0]
  - [3.200598521087734e-11, 0.0]
  arclength: 12.479825576555832
  newton_iterations: 4
- parameter: 8.729725913519625
  frequency_hz: 8.72972591352
  initial_state: [0.9657398389213793, -1.135134202433229, 61.13921085786681, 5.670782682029081]
  metrics:
    stroke_amplitude_deg: 87.07238616822602
    mean_lift_N: 0.04093567688435636
    mean_lift_gf: 4.174277340820399
    mean_drag_N: 0.022949334140402688
    lift_to_drag: 1.7837413771534407
    lift_coefficient: 1.344164551361822
    aero_power_W: 0.14421141721966016
    damping_power_W: 0.0015893297539542315
    input_power_W: 0.14578933559260476
    rotation_amplitude_deg: 68.06004216359763
    alpha_midstroke_deg: 24.847947349051314
    flip_phase_deg: -16.651763548328386
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.24944247076343634, 0.14092037701702242]
    - [0.24944247076343634, -0.14092037701702242]
    - [0.0024484729794801018, 0.0]
    - [8.355370054844024e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.827308467552279e-05}
  stable: true
  collocation_multipliers:
  - [0.24944247076343634, 0.14092037701702242]
  - [0.24944247076343634, -0.14092037701702242]
  - [0.0024484729794801018, 0.0]
  - [8.355370054844024e-10, 0.0]
  arclength: 12.49931397062696
  newton_iterations: 3
- parameter: 8.733646456154629
  frequency_hz: 8.73364645615
  initial_state: [0.9649396313297034, -1.135048793789077, 61.24845764161555, 5.5386718167265325]
  metrics:
    stroke_amplitude_deg: 87.1214768652928
    mean_lift_N: 0.0410049810385863
    mean_lift_gf: 4.181344397789897
    mean_drag_N: 0.02297477257530896
    lift_to_drag: 1.7847828919383708
    lift_coefficient: 1.3437160789730627
    aero_power_W: 0.14453449551975298
    damping_power_W: 0.0015911062098011555
    input_power_W: 0.1461351077892531
    rotation_amplitude_deg: 68.06469132893294
    alpha_midstroke_deg: 24.840952722116675
    flip_phase_deg: -16.671752614635817
    flip_duration: 0.1355
    floquet_multipliers:
    - [-0.047213160697196874, 0.1522853554503932]
    - [-0.047213160697196874, -0.1522853554503932]
    - [0.011533045845947422, 0.0]
    - [5.464587376673359e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.504980112425449e-05}
  stable: true
  collocation_multipliers:
  - [-0.047213160697196874, 0.1522853554503932]
  - [-0.047213160697196874, -0.1522853554503932]
  - [0.011533045845947422, 0.0]
  - [5.464587376673359e-10, 0.0]
  arclength: 12.524648882919426
  newton_iterations: 5
- parameter: 8.740054552377721
  frequency_hz: 8.74005455238
  initial_state: [0.9628445569441704, -1.1352609662014082, 61.44105261373939, 5.788991605239383]
  metrics:
    stroke_amplitude_deg: 87.18650328669196
    mean_lift_N: 0.04111838743436372
    mean_lift_gf: 4.19290863183286
    mean_drag_N: 0.023030109144117586
    lift_to_drag: 1.7854186958929932
    lift_coefficient: 1.3434510233457826
    aero_power_W: 0.145134722387997
    damping_power_W: 0.0015949526183503615
    input_power_W: 0.14673991046200496
    rotation_amplitude_deg: 68.06642394282834
    alpha_midstroke_deg: 24.85937296340288
    flip_phase_deg: -16.6899976115349
    flip_duration: 0.135
    floquet_multipliers:
    - [-0.004248508479435629, 0.16811272677484038]
    - [-0.004248508479435629, -0.16811272677484038]
    - [0.005003750492555597, 0.0]
    - [1.1439989490733905e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.975236406636974e-05}
  stable: true
  collocation_multipliers:
  - [-0.004248508479435629, 0.16811272677484038]
  - [-0.004248508479435629, -0.16811272677484038]
  - [0.005003750492555597, 0.0]
  - [1.1439989490733905e-09, 0.0]
  arclength: 12.557584268899632
  newton_iterations: 5
- parameter: 8.745488508660815
  frequency_hz: 8.74548850866
  initial_state: [0.9605920928840012, -1.1355885463911113, 61.61835886524354, 6.028454237643401]
  metrics:
    stroke_amplitude_deg: 87.2353834306754
    mean_lift_N: 0.04121583374689024
    mean_lift_gf: 4.202845390310681
    mean_drag_N: 0.023087394023092005
    lift_to_drag: 1.7852094396477218
    lift_coefficient: 1.3434551273330304
    aero_power_W: 0.14570328778978298
    damping_power_W: 0.0015993923087047612
    input_power_W: 0.1472854900144543
    rotation_amplitude_deg: 68.07728829978842
    alpha_midstroke_deg: 24.84732186541178
    flip_phase_deg: -16.700829956651855
    flip_duration: 0.13525
    floquet_multipliers:
    - [-0.04690952028568748, 0.13980541979538458]
    - [-0.04690952028568748, -0.13980541979538458]
    - [0.011768240909369702, 0.0]
    - [6.268376324082528e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011671267842989916}
  stable: true
  collocation_multipliers:
  - [-0.04690952028568748, 0.13980541979538458]
  - [-0.04690952028568748, -0.13980541979538458]
  - [0.011768240909369702, 0.0]
  - [6.268376324082528e-10, 0.0]
  arclength: 12.600400270673898
  newton_iterations: 5
- parameter: 8.755150506903469
  frequency_hz: 8.7551505069
  initial_state: [0.9580255505631, -1.1357010381262134, 61.893634034048425, 6.066964920200826]
  metrics:
    stroke_amplitude_deg: 87.34166292191522
    mean_lift_N: 0.04138544090762869
    mean_lift_gf: 4.220140507474896
    mean_drag_N: 0.02315729970818998
    lift_to_drag: 1.7871445042874325
    lift_coefficient: 1.342734081314463
    aero_power_W: 0.1465355313829447
    damping_power_W: 0.0016039007781141414
    input_power_W: 0.14815705104949523
    rotation_amplitude_deg: 68.07853562828863
    alpha_midstroke_deg: 24.848239063145044
    flip_phase_deg: -16.735894317982925
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.14300457578527664, 0.19313255147537323]
    - [0.14300457578527664, -0.19313255147537323]
    - [0.0007554967961073841, 0.0]
    - [3.6599828773461527e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001189203504765869}
  stable: true
  collocation_multipliers:
  - [0.14300457578527664, 0.19313255147537323]
  - [0.14300457578527664, -0.19313255147537323]
  - [0.0007554967961073841, 0.0]
  - [3.6599828773461527e-09, 0.0]
  arclength: 12.656061072980446
  newton_iterations: 5
- parameter: 8.762441739506434
  frequency_hz: 8.76244173951
  initial_state: [0.9555331834022768, -1.1359429325285268, 62.11837285954954, 6.085691785826294]
  metrics:
    stroke_amplitude_deg: 87.41488969714129
    mean_lift_N: 0.04151480503431022
    mean_lift_gf: 4.233331977210385
    mean_drag_N: 0.023222102152320727
    lift_to_drag: 1.7877281204777318
    lift_coefficient: 1.3424386866106346
    aero_power_W: 0.14723464270422776
    damping_power_W: 0.0016087138861043283
    input_power_W: 0.14885425864859875
    rotation_amplitude_deg: 68.08794473131377
    alpha_midstroke_deg: 24.820754595217107
    flip_phase_deg: -16.757291949073753
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.26520534949448116, 0.10905283094091936]
    - [0.26520534949448116, -0.10905283094091936]
    - [0.0075157768285389216, 0.0]
    - [2.4128058253341993e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.323981433676876e-05}
  stable: true
  collocation_multipliers:
  - [0.26520534949448116, 0.10905283094091936]
  - [0.26520534949448116, -0.10905283094091936]
  - [0.0075157768285389216, 0.0]
  - [2.4128058253341993e-10, 0.0]
  arclength: 12.728420115978958
  newton_iterations: 4
- parameter: 8.770561885269242
  frequency_hz: 8.77056188527
  initial_state: [0.9521513601629902, -1.1363345865332455, 62.39237395113656, 5.89191271125592]
  metrics:
    stroke_amplitude_deg: 87.49136880008413
    mean_lift_N: 0.04166115284961629
    mean_lift_gf: 4.248255301210534
    mean_drag_N: 0.02330749437591762
    lift_to_drag: 1.787457380775452
    lift_coefficient: 1.342327841114985
    aero_power_W: 0.14809358708725934
    damping_power_W: 0.0016155499038495087
    input_power_W: 0.14968245358927362
    rotation_amplitude_deg: 68.10431986249073
    alpha_midstroke_deg: 24.838189700373736
    flip_phase_deg: -16.777923266846038
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.20131527644413472, 0.1568681776363969]
    - [0.20131527644413472, -0.1568681776363969]
    - [0.013272652905494682, 0.0]
    - [1.7828123449949e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017826673197408917}
  stable: true
  collocation_multipliers:
  - [0.20131527644413472, 0.1568681776363969]
  - [0.20131527644413472, -0.1568681776363969]
  - [0.013272652905494682, 0.0]
  - [1.7828123449949e-10, 0.0]
  arclength: 12.822486871877022
  newton_iterations: 4
- parameter: 8.783766554309796
  frequency_hz: 8.78376655431
  initial_state: [0.9476683886571543, -1.136736699147871, 62.80056853106609, 5.390831482765437]
  metrics:
    stroke_amplitude_deg: 87.6225556176216
    mean_lift_N: 0.04189438444465801
    mean_lift_gf: 4.272038305094809
    mean_drag_N: 0.023421239430503345
    lift_to_drag: 1.788734732376956
    lift_coefficient: 1.341760440447399
    aero_power_W: 0.14933999174214385
    damping_power_W: 0.0016237268684613484
    input_power_W: 0.15093541901713353
    rotation_amplitude_deg: 68.11383402210379
    alpha_midstroke_deg: 24.816542194736343
    flip_phase_deg: -16.815645840058142
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.18751093676289965, 0.1793972222229352]
    - [0.18751093676289965, -0.1793972222229352]
    - [0.0010763873410383367, 0.0]
    - [2.1000933299379847e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001874947156601838}
  stable: true
  collocation_multipliers:
  - [0.18751093676289965, 0.1793972222229352]
  - [0.18751093676289965, -0.1793972222229352]
  - [0.0010763873410383367, 0.0]
  - [2.1000933299379847e-09, 0.0]
  arclength: 12.944773654544505
  newton_iterations: 6
- parameter: 8.796833962701282
  frequency_hz: 8.7968339627
  initial_state: [0.9432501709855037, -1.137095106307332, 63.20379053712049, 4.596155236458801]
  metrics:
    stroke_amplitude_deg: 87.75048554259169
    mean_lift_N: 0.04212406317561622
    mean_lift_gf: 4.295459017668238
    mean_drag_N: 0.023531625215652045
    lift_to_drag: 1.7901042868725203
    lift_coefficient: 1.3411920808227031
    aero_power_W: 0.15055845341242385
    damping_power_W: 0.0016314045490289837
    input_power_W: 0.15216648966719834
    rotation_amplitude_deg: 68.12629350883648
    alpha_midstroke_deg: 24.846426103892153
    flip_phase_deg: -16.851357215647337
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.43520798399514815, 0.0]
    - [0.20968245672580893, 0.0]
    - [0.01202891782166851, 0.0]
    - [1.3457075084497687e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015357056803771833}
  stable: true
  collocation_multipliers:
  - [0.43520798399514815, 0.0]
  - [0.20968245672580893, 0.0]
  - [0.01202891782166851, 0.0]
  - [1.3457075084497687e-10, 0.0]
  arclength: 13.067060437211989
  newton_iterations: 5
- parameter: 8.808512615282316
  frequency_hz: 8.80851261528
  initial_state: [0.9399164298509955, -1.1371924057448723, 63.54066697749154, 4.376292791612737]
  metrics:
    stroke_amplitude_deg: 87.8749350913989
    mean_lift_N: 0.04232978289374018
    mean_lift_gf: 4.316436590858263
    mean_drag_N: 0.023617551058303862
    lift_to_drag: 1.7923019532906717
    lift_coefficient: 1.340366041615437
    aero_power_W: 0.1515780005053874
    damping_power_W: 0.0016369332593193192
    input_power_W: 0.1532319945885253
    rotation_amplitude_deg: 68.12969054323158
    alpha_midstroke_deg: 24.801277136818182
    flip_phase_deg: -16.888273309483374
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.10772612102431658, 0.18587715049013584]
    - [0.10772612102431658, -0.18587715049013584]
    - [0.000767090338443285, 0.0]
    - [4.129747010959469e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011133982732783398}
  stable: true
  collocation_multipliers:
  - [0.10772612102431658, 0.18587715049013584]
  - [0.10772612102431658, -0.18587715049013584]
  - [0.000767090338443285, 0.0]
  - [4.129747010959469e-09, 0.0]
  arclength: 13.146546845945853
  newton_iterations: 5
- parameter: 8.818251302355792
  frequency_hz: 8.81825130236
  initial_state: [0.9360526523880738, -1.1374650478998543, 63.86333680093963, 3.2583667281948427]
  metrics:
    stroke_amplitude_deg: 87.96388791054332
    mean_lift_N: 0.04250209991653552
    mean_lift_gf: 4.334008037049912
    mean_drag_N: 0.02371111035321483
    lift_to_drag: 1.792497242153527
    lift_coefficient: 1.3401369566025623
    aero_power_W: 0.15255669967845661
    damping_power_W: 0.0016440273503014594
    input_power_W: 0.154190990605945
    rotation_amplitude_deg: 68.14340335818777
    alpha_midstroke_deg: 24.824941814749923
    flip_phase_deg: -16.910619260905616
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.1785867203092794, 0.17201792130904045]
    - [0.1785867203092794, -0.17201792130904045]
    - [0.0015042291644212212, 0.0]
    - [1.5395091030952219e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.314521214775632e-05}
  stable: true
  collocation_multipliers:
  - [0.1785867203092794, 0.17201792130904045]
  - [0.1785867203092794, -0.17201792130904045]
  - [0.0015042291644212212, 0.0]
  - [1.5395091030952219e-09, 0.0]
  arclength: 13.249879177299876
  newton_iterations: 4
- parameter: 8.832422428493837
  frequency_hz: 8.83242242849
  initial_state: [0.9310114511754287, -1.137676904308059, 64.30796212303093, 1.838847503343334]
  metrics:
    stroke_amplitude_deg: 88.09757492524447
    mean_lift_N: 0.0427513093811588
    mean_lift_gf: 4.359420330200303
    mean_drag_N: 0.023833117281635303
    lift_to_drag: 1.7937774935593918
    lift_coefficient: 1.3395977849961043
    aero_power_W: 0.15389228918543046
    damping_power_W: 0.001652454584197946
    input_power_W: 0.15553520769707932
    rotation_amplitude_deg: 68.15416885974834
    alpha_midstroke_deg: 24.812131510157982
    flip_phase_deg: -16.943348898294005
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.09540813299829212, 0.1830983771133198]
    - [0.09540813299829212, -0.1830983771133198]
    - [7.767594994849461e-05, 0.0]
    - [4.030943368188002e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.131134352334554e-05}
  stable: true
  collocation_multipliers:
  - [0.09540813299829212, 0.1830983771133198]
  - [0.09540813299829212, -0.1830983771133198]
  - [7.767594994849461e-05, 0.0]
  - [4.030943368188002e-08, 0.0]
  arclength: 13.384211208060107
  newton_iterations: 5
- parameter: 8.851852330438629
  frequency_hz: 8.85185233044
  initial_state: [0.9241900278157159, -1.1377938101938339, 64.90783140318622, 0.09228991903490638]
  metrics:
    stroke_amplitude_deg: 88.2800151843627
    mean_lift_N: 0.043093090294501174
    mean_lift_gf: 4.394272284062465
    mean_drag_N: 0.02399765302716319
    lift_to_drag: 1.7957210334578828
    lift_coefficient: 1.3388351059935553
    aero_power_W: 0.15570053956651586
    damping_power_W: 0.0016633095524999837
    input_power_W: 0.15736456622627526
    rotation_amplitude_deg: 68.17060965022446
    alpha_midstroke_deg: 24.833360845479167
    flip_phase_deg: -16.981739819974063
    flip_duration: 0.133
    floquet_multipliers:
    - [0.7317967957303939, 0.0]
    - [0.16751157571910444, 0.0]
    - [0.0008565322731282054, 0.0]
    - [1.2362720486902984e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.556980498291455e-06}
  stable: true
  collocation_multipliers:
  - [0.7317967957303939, 0.0]
  - [0.16751157571910444, 0.0]
  - [0.0008565322731282054, 0.0]
  - [1.2362720486902984e-09, 0.0]
  arclength: 13.558842848048407
  newton_iterations: 5
- parameter: 8.866112652689838
  frequency_hz: 8.86611265269
  initial_state: [0.9190183904593469, -1.137773875065462, 65.34957327290967, -1.4278573464033446]
  metrics:
    stroke_amplitude_deg: 88.40804999243628
    mean_lift_N: 0.04334303725556729
    mean_lift_gf: 4.419759780920833
    mean_drag_N: 0.02412004682858595
    lift_to_drag: 1.7969715218048066
    lift_coefficient: 1.3383872757545767
    aero_power_W: 0.15702846341550258
    damping_power_W: 0.0016710702305168458
    input_power_W: 0.15870429699667413
    rotation_amplitude_deg: 68.18459397402201
    alpha_midstroke_deg: 24.814646493366453
    flip_phase_deg: -17.00319902456564
    flip_duration: 0.133
    floquet_multipliers:
    - [0.49170583063028467, 0.0]
    - [0.21932056919401136, 0.0]
    - [0.002886288196971451, 0.0]
    - [4.015968139689121e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.001399927310738e-05}
  stable: true
  collocation_multipliers:
  - [0.49170583063028467, 0.0]
  - [0.21932056919401136, 0.0]
  - [0.002886288196971451, 0.0]
  - [4.015968139689121e-10, 0.0]
  arclength: 13.672353414040803
  newton_iterations: 5
- parameter: 8.881385015805012
  frequency_hz: 8.88138501581
  initial_state: [0.9127693320030834, -1.1375496938422525, 65.84215853216014, -3.4698177888946438]
  metrics:
    stroke_amplitude_deg: 88.53516311839839
    mean_lift_N: 0.043610040626124655
    mean_lift_gf: 4.446986547508543
    mean_drag_N: 0.02426291844772499
    lift_to_drag: 1.7973946835820052
    lift_coefficient: 1.3381539606067463
    aero_power_W: 0.15852416592729307
    damping_power_W: 0.001680895875720396
    input_power_W: 0.16017966707774
    rotation_amplitude_deg: 68.20105132211064
    alpha_midstroke_deg: 24.795430504311657
    flip_phase_deg: -17.02376941627955
    flip_duration: 0.133
    floquet_multipliers:
    - [0.16436680030971884, 0.17672881086667477]
    - [0.16436680030971884, -0.17672881086667477]
    - [0.005539124707186876, 0.0]
    - [3.872908047405286e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015853900645913268}
  stable: true
  collocation_multipliers:
  - [0.16436680030971884, 0.17672881086667477]
  - [0.16436680030971884, -0.17672881086667477]
  - [0.005539124707186876, 0.0]
  - [3.872908047405286e-10, 0.0]
  arclength: 13.819917149830916
  newton_iterations: 6
- parameter: 8.89827490618016
  frequency_hz: 8.89827490618
  initial_state: [0.9065317543503268, -1.137269778939326, 66.35014726711894, -4.750666601393792]
  metrics:
    stroke_amplitude_deg: 88.67782171242808
    mean_lift_N: 0.04390505764956558
    mean_lift_gf: 4.477069911699263
    mean_drag_N: 0.024407500187775964
    lift_to_drag: 1.7988346742512615
    lift_coefficient: 1.3377823201794372
    aero_power_W: 0.16006830082291224
    damping_power_W: 0.0016888849373057468
    input_power_W: 0.16174548081333073
    rotation_amplitude_deg: 68.20734424323548
    alpha_midstroke_deg: 24.793702942531393
    flip_phase_deg: -17.033579376849115
    flip_duration: 0.133
    floquet_multipliers:
    - [0.08861249452781353, 0.16685583756848243]
    - [0.08861249452781353, -0.16685583756848243]
    - [0.006165379900584937, 0.0]
    - [5.551427062586031e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.236645393979998e-05}
  stable: true
  collocation_multipliers:
  - [0.08861249452781353, 0.16685583756848243]
  - [0.08861249452781353, -0.16685583756848243]
  - [0.006165379900584937, 0.0]
  - [5.551427062586031e-10, 0.0]
  arclength: 13.967480885621029
  newton_iterations: 5
- parameter: 8.92157191326573
  frequency_hz: 8.92157191327
  initial_state: [0.8979215507515887, -1.1368126863247756, 67.03308968648754, -5.875599118919136]
  metrics:
    stroke_amplitude_deg: 88.86578617292605
    mean_lift_N: 0.04431068048790481
    mean_lift_gf: 4.518431930160127
    mean_drag_N: 0.02460616663219861
    lift_to_drag: 1.8007957578374556
    lift_coefficient: 1.3374238237793212
    aero_power_W: 0.1621673984553085
    damping_power_W: 0.0016987705608903876
    input_power_W: 0.16387501496635493
    rotation_amplitude_deg: 68.22143933097169
    alpha_midstroke_deg: 24.78034078774301
    flip_phase_deg: -17.030275139189357
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.09175437300053411, 0.15810706099757332]
    - [0.09175437300053411, -0.15810706099757332]
    - [0.00016794294344268639, 0.0]
    - [1.9857309086407068e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.397985872252166e-05}
  stable: true
  collocation_multipliers:
  - [0.09175437300053411, 0.15810706099757332]
  - [0.09175437300053411, -0.15810706099757332]
  - [0.00016794294344268639, 0.0]
  - [1.9857309086407068e-08, 0.0]
  arclength: 14.159313742148177
  newton_iterations: 4
- parameter: 8.951330471714396
  frequency_hz: 8.95133047171
  initial_state: [0.886147564790976, -1.1358732836185945, 67.89701839193943, -6.302297030562647]
  metrics:
    stroke_amplitude_deg: 89.09206650763483
    mean_lift_N: 0.044822425288837515
    mean_lift_gf: 4.5706153772019515
    mean_drag_N: 0.024864213823825476
    lift_to_drag: 1.8026882171471519
    lift_coefficient: 1.33707163579199
    aero_power_W: 0.16490110572578198
    damping_power_W: 0.001712924050883165
    input_power_W: 0.16662337723206405
    rotation_amplitude_deg: 68.24475973884134
    alpha_midstroke_deg: 24.828260971182942
    flip_phase_deg: -17.039547916636124
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.10276131937423111, 0.1613077941014787]
    - [0.10276131937423111, -0.1613077941014787]
    - [0.00019036337927616433, 0.0]
    - [1.567902188612842e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6099303436189186e-05}
  stable: true
  collocation_multipliers:
  - [0.10276131937423111, 0.1613077941014787]
  - [0.10276131937423111, -0.1613077941014787]
  - [0.00019036337927616433, 0.0]
  - [1.567902188612842e-08, 0.0]
  arclength: 14.40869645563347
  newton_iterations: 6
- parameter: 8.9803245091364
  frequency_hz: 8.98032450914
  initial_state: [0.8744164830285897, -1.1350336264114078, 68.71222187508188, -4.888687295885118]
  metrics:
    stroke_amplitude_deg: 89.30743956316577
    mean_lift_N: 0.045316316673448834
    mean_lift_gf: 4.620978282435779
    mean_drag_N: 0.02511194166865881
    lift_to_drag: 1.8045723931417967
    lift_coefficient: 1.3366196348716262
    aero_power_W: 0.16756721245254289
    damping_power_W: 0.0017270963444137877
    input_power_W: 0.16930438697726397
    rotation_amplitude_deg: 68.26620501235223
    alpha_midstroke_deg: 24.812907095036298
    flip_phase_deg: -17.06036748700238
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.03541007953611419, 0.10191365230197592]
    - [0.03541007953611419, -0.10191365230197592]
    - [0.0046878342399253176, 0.0]
    - [1.8104302825765215e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9526988563184104e-05}
  stable: true
  collocation_multipliers:
  - [0.03541007953611419, 0.10191365230197592]
  - [0.03541007953611419, -0.10191365230197592]
  - [0.0046878342399253176, 0.0]
  - [1.8104302825765215e-09, 0.0]
  arclength: 14.658079169118762
  newton_iterations: 6
- parameter: 8.998230945944227
  frequency_hz: 8.99823094594
  initial_state: [0.8669180760848159, -1.134648574369736, 69.20868268225178, -3.2094192737448632]
  metrics:
    stroke_amplitude_deg: 89.4380367819538
    mean_lift_N: 0.04561904092021997
    mean_lift_gf: 4.651847564685185
    mean_drag_N: 0.02526491158241676
    lift_to_drag: 1.8056283621419345
    lift_coefficient: 1.3362875912919887
    aero_power_W: 0.16922496307932544
    damping_power_W: 0.0017361592463608047
    input_power_W: 0.17097491038565993
    rotation_amplitude_deg: 68.27577579154963
    alpha_midstroke_deg: 24.797429895951105
    flip_phase_deg: -17.08068372568435
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2455103674805486, 0.12297056927552366]
    - [0.2455103674805486, -0.12297056927552366]
    - [0.0033086522096587648, 0.0]
    - [4.106686702233059e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.064376195654355e-05}
  stable: true
  collocation_multipliers:
  - [0.2455103674805486, 0.12297056927552366]
  - [0.2455103674805486, -0.12297056927552366]
  - [0.0033086522096587648, 0.0]
  - [4.106686702233059e-10, 0.0]
  arclength: 14.782770525861409
  newton_iterations: 7
- parameter: 9.004923673071248
  frequency_hz: 9.00492367307
  initial_state: [0.8637378305132355, -1.1345032250281786, 69.39562560960056, -2.10340406878837]
  metrics:
    stroke_amplitude_deg: 89.48296487236315
    mean_lift_N: 0.04573095535048448
    mean_lift_gf: 4.663259660585876
    mean_drag_N: 0.02532735919797889
    lift_to_drag: 1.8055950876289457
    lift_coefficient: 1.3362325374089812
    aero_power_W: 0.16988749124129554
    damping_power_W: 0.0017407329589913811
    input_power_W: 0.17162242536388833
    rotation_amplitude_deg: 68.28380261613331
    alpha_midstroke_deg: 24.794808965705638
    flip_phase_deg: -17.091554869288817
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2094226996462985, 0.14763993621075786]
    - [0.2094226996462985, -0.14763993621075786]
    - [0.001858377916705652, 0.0]
    - [8.268846597399098e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.378833731253592e-05}
  stable: true
  collocation_multipliers:
  - [0.2094226996462985, 0.14763993621075786]
  - [0.2094226996462985, -0.14763993621075786]
  - [0.001858377916705652, 0.0]
  - [8.268846597399098e-10, 0.0]
  arclength: 14.857585339906997
  newton_iterations: 4
- parameter: 9.014580504299435
  frequency_hz: 9.0145805043
  initial_state: [0.8595121777384858, -1.1344272282276016, 69.6601152651523, -0.8020639252552849]
  metrics:
    stroke_amplitude_deg: 89.55062684925826
    mean_lift_N: 0.045892731453381234
    mean_lift_gf: 4.679756232085497
    mean_drag_N: 0.02541134723950031
    lift_to_drag: 1.8059936382296145
    lift_coefficient: 1.3360668068019053
    aero_power_W: 0.1708045256458935
    damping_power_W: 0.0017464779409985215
    input_power_W: 0.1725297211350602
    rotation_amplitude_deg: 68.29517793859793
    alpha_midstroke_deg: 24.80752322217747
    flip_phase_deg: -17.105100669583926
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.2567671607576292, 0.10828276183558717]
    - [0.2567671607576292, -0.10828276183558717]
    - [0.0028299312655012373, 0.0]
    - [4.519643398734784e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012335527868349857}
  stable: true
  collocation_multipliers:
  - [0.2567671607576292, 0.10828276183558717]
  - [0.2567671607576292, -0.10828276183558717]
  - [0.0028299312655012373, 0.0]
  - [4.519643398734784e-10, 0.0]
  arclength: 14.954844598166261
  newton_iterations: 4
- parameter: 9.028590008013495
  frequency_hz: 9.02859000801
  initial_state: [0.853667328592086, -1.134455602534894, 70.03888501864003, 0.8607133471166991]
  metrics:
    stroke_amplitude_deg: 89.65121964561142
    mean_lift_N: 0.04612705374387773
    mean_lift_gf: 4.703650455953636
    mean_drag_N: 0.025526159228666377
    lift_to_drag: 1.80705030203197
    lift_coefficient: 1.335721814331869
    aero_power_W: 0.17208359011217905
    damping_power_W: 0.0017533975921842147
    input_power_W: 0.17382472781834482
    rotation_amplitude_deg: 68.3044798756576
    alpha_midstroke_deg: 24.795376888669605
    flip_phase_deg: -17.124949980771394
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2530814972422262, 0.10083856267015258]
    - [0.2530814972422262, -0.10083856267015258]
    - [0.0007106512865183726, 0.0]
    - [1.7672888803597826e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.053016088285449e-05}
  stable: true
  collocation_multipliers:
  - [0.2530814972422262, 0.10083856267015258]
  - [0.2530814972422262, -0.10083856267015258]
  - [0.0007106512865183726, 0.0]
  - [1.7672888803597826e-09, 0.0]
  arclength: 15.081281633903304
  newton_iterations: 8
- parameter: 9.036152307578263
  frequency_hz: 9.03615230758
  initial_state: [0.8502772468031289, -1.1345399947869157, 70.24500831573597, 2.0018670300495076]
  metrics:
    stroke_amplitude_deg: 89.70290259986194
    mean_lift_N: 0.04625305620306532
    mean_lift_gf: 4.716499131004504
    mean_drag_N: 0.02559091060650221
    lift_to_drag: 1.8074017339310002
    lift_coefficient: 1.335589291223108
    aero_power_W: 0.17279916226390635
    damping_power_W: 0.0017578333671709864
    input_power_W: 0.17453718830309134
    rotation_amplitude_deg: 68.31014245187932
    alpha_midstroke_deg: 24.78415571035446
    flip_phase_deg: -17.136949196405254
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.15842516825792918, 0.16487349336312818]
    - [0.15842516825792918, -0.16487349336312818]
    - [0.0003434836722136798, 0.0]
    - [5.362896097122855e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011348485774617803}
  stable: true
  collocation_multipliers:
  - [0.15842516825792918, 0.16487349336312818]
  - [0.15842516825792918, -0.16487349336312818]
  - [0.0003434836722136798, 0.0]
  - [5.362896097122855e-09, 0.0]
  arclength: 15.157143855345529
  newton_iterations: 4
- parameter: 9.047702183772214
  frequency_hz: 9.04770218377
  initial_state: [0.845852445323326, -1.1346890865703243, 70.54922443475697, 3.086779043146936]
  metrics:
    stroke_amplitude_deg: 89.78907774434553
    mean_lift_N: 0.04644570858189858
    mean_lift_gf: 4.736144206421008
    mean_drag_N: 0.025676911632963928
    lift_to_drag: 1.808851050539573
    lift_coefficient: 1.3351637998967316
    aero_power_W: 0.17380040665454738
    damping_power_W: 0.0017624048297624766
    input_power_W: 0.17557566281305248
    rotation_amplitude_deg: 68.31635939814149
    alpha_midstroke_deg: 24.774394486282354
    flip_phase_deg: -17.15541979221544
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.17129550367374086, 0.15763572233814102]
    - [0.17129550367374086, -0.15763572233814102]
    - [2.3876146197931547e-07, 1.3097545373451935e-06]
    - [2.3876146197931547e-07, -1.3097545373451935e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.319538788418464e-05}
  stable: true
  collocation_multipliers:
  - [0.17129550367374086, 0.15763572233814102]
  - [0.17129550367374086, -0.15763572233814102]
  - [2.3876146197931547e-07, 1.3097545373451935e-06]
  - [2.3876146197931547e-07, -1.3097545373451935e-06]
  arclength: 15.255764743220423
  newton_iterations: 4
- parameter: 9.05880908347839
  frequency_hz: 9.05880908348
  initial_state: [0.8403197101701048, -1.1351118504394706, 70.85710525180353, 5.156841510186814]
  metrics:
    stroke_amplitude_deg: 89.85758225921505
    mean_lift_N: 0.04662808250187122
    mean_lift_gf: 4.754741170723052
    mean_drag_N: 0.0257791052236115
    lift_to_drag: 1.8087548849121342
    lift_coefficient: 1.3350835822090465
    aero_power_W: 0.17490535715961208
    damping_power_W: 0.0017703892085322924
    input_power_W: 0.17664806108389658
    rotation_amplitude_deg: 68.33068484273325
    alpha_midstroke_deg: 24.79505905731582
    flip_phase_deg: -17.174252330300266
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.037373468250123984, 0.1350040702668262]
    - [0.037373468250123984, -0.1350040702668262]
    - [9.03462550141493e-06, 0.0]
    - [5.192218263373981e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015672566162302368}
  stable: true
  collocation_multipliers:
  - [0.037373468250123984, 0.1350040702668262]
  - [0.037373468250123984, -0.1350040702668262]
  - [9.03462550141493e-06, 0.0]
  - [5.192218263373981e-07, 0.0]
  arclength: 15.383971897457785
  newton_iterations: 4
- parameter: 9.08061299760044
  frequency_hz: 9.0806129976
  initial_state: [0.8307669796703401, -1.1359732977875718, 71.45463743804655, 7.188288913197468]
  metrics:
    stroke_amplitude_deg: 90.0053148434478
    mean_lift_N: 0.04698694471613089
    mean_lift_gf: 4.791334932533627
    mean_drag_N: 0.02595541900548299
    lift_to_drag: 1.8102942089359093
    lift_coefficient: 1.3345139946988902
    aero_power_W: 0.17690773294104112
    damping_power_W: 0.0017819100251106647
    input_power_W: 0.17866850992517386
    rotation_amplitude_deg: 68.34516255734661
    alpha_midstroke_deg: 24.77723626873838
    flip_phase_deg: -17.21218455202059
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.01744713417081857, 0.12158543136807586]
    - [0.01744713417081857, -0.12158543136807586]
    - [0.0005404693512352266, 0.0]
    - [1.1320389656389442e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001182807254998431}
  stable: true
  collocation_multipliers:
  - [0.01744713417081857, 0.12158543136807586]
  - [0.01744713417081857, -0.12158543136807586]
  - [0.0005404693512352266, 0.0]
  - [1.1320389656389442e-08, 0.0]
  arclength: 15.550641197966355
  newton_iterations: 6
- parameter: 9.093087275078128
  frequency_hz: 9.09308727508
  initial_state: [0.8251663459104155, -1.1365892178218033, 71.80411092785123, 7.787996385745987]
  metrics:
    stroke_amplitude_deg: 90.08718115205755
    mean_lift_N: 0.047190846137092436
    mean_lift_gf: 4.812127091013999
    mean_drag_N: 0.026057621718084414
    lift_to_drag: 1.811018927500249
    lift_coefficient: 1.3342021025120483
    aero_power_W: 0.17805874901106428
    damping_power_W: 0.001788726793102089
    input_power_W: 0.17982635735015798
    rotation_amplitude_deg: 68.35188814668935
    alpha_midstroke_deg: 24.76722339463241
    flip_phase_deg: -17.23459892157868
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2749620107747681, 0.0051955166276112545]
    - [0.2749620107747681, -0.0051955166276112545]
    - [0.0011593046969237573, 0.0]
    - [1.0266109535473146e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011743803477743673}
  stable: true
  collocation_multipliers:
  - [0.2749620107747681, 0.0051955166276112545]
  - [0.2749620107747681, -0.0051955166276112545]
  - [0.0011593046969237573, 0.0]
  - [1.0266109535473146e-09, 0.0]
  arclength: 15.63397584822064
  newton_iterations: 6
- parameter: 9.101450467772091
  frequency_hz: 9.10145046777
  initial_state: [0.8212374921135336, -1.1370405212028036, 72.04607982624846, 7.868774731417969]
  metrics:
    stroke_amplitude_deg: 90.1403673673839
    mean_lift_N: 0.047327216858460835
    mean_lift_gf: 4.826033034569485
    mean_drag_N: 0.026128638285966867
    lift_to_drag: 1.81131585735485
    lift_coefficient: 1.3340240828849348
    aero_power_W: 0.17885276035959669
    damping_power_W: 0.0017939314066680121
    input_power_W: 0.18061243502269186
    rotation_amplitude_deg: 68.36702278148081
    alpha_midstroke_deg: 24.766783399668373
    flip_phase_deg: -17.249862143175605
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.12625380416235255, 0.16174208947768245]
    - [0.12625380416235255, -0.16174208947768245]
    - [1.291328955125262e-05, 0.0]
    - [1.659007131831247e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001896699059980528}
  stable: true
  collocation_multipliers:
  - [0.12625380416235255, 0.16174208947768245]
  - [0.12625380416235255, -0.16174208947768245]
  - [1.291328955125262e-05, 0.0]
  - [1.659007131831247e-07, 0.0]
  arclength: 15.717310498474925
  newton_iterations: 5
- parameter: 9.11464033493908
  frequency_hz: 9.11464033494
  initial_state: [0.8163267952094583, -1.1373797476998149, 72.40056173483923, 7.7392643907941086]
  metrics:
    stroke_amplitude_deg: 90.23922160875357
    mean_lift_N: 0.0475444760292284
    mean_lift_gf: 4.848187304454467
    mean_drag_N: 0.02621677472276891
    lift_to_drag: 1.813513543599117
    lift_coefficient: 1.3333460655127032
    aero_power_W: 0.17995417149528026
    damping_power_W: 0.0017983860127491198
    input_power_W: 0.1817807976213704
    rotation_amplitude_deg: 68.36609974155056
    alpha_midstroke_deg: 24.799732366553258
    flip_phase_deg: -17.27813310441919
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.6707748817328161, 0.0]
    - [0.15354639149883947, 0.0]
    - [0.007215579029640844, 0.0]
    - [1.192684772422092e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001553525658955324}
  stable: true
  collocation_multipliers:
  - [0.6707748817328161, 0.0]
  - [0.15354639149883947, 0.0]
  - [0.007215579029640844, 0.0]
  - [1.192684772422092e-10, 0.0]
  arclength: 15.825645543805496
  newton_iterations: 4
- parameter: 9.115598543834151
  frequency_hz: 9.11559854383
  initial_state: [0.8149247054064659, -1.13771110946629, 72.45174363672118, 7.432012868836276]
  metrics:
    stroke_amplitude_deg: 90.23286442296948
    mean_lift_N: 0.04755720337611988
    mean_lift_gf: 4.84948513265181
    mean_drag_N: 0.026240865005660256
    lift_to_drag: 1.8123336774859216
    lift_coefficient: 1.3336105114342345
    aero_power_W: 0.18014368620857546
    damping_power_W: 0.0018014229950637116
    input_power_W: 0.18191711349815193
    rotation_amplitude_deg: 68.37584299390687
    alpha_midstroke_deg: 24.76719056188219
    flip_phase_deg: -17.27658166867423
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.25309621829449314, 0.0828723896197083]
    - [0.25309621829449314, -0.0828723896197083]
    - [0.0003982998320928628, 0.0]
    - [3.051138156150549e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015389264346219939}
  stable: true
  collocation_multipliers:
  - [0.25309621829449314, 0.0828723896197083]
  - [0.25309621829449314, -0.0828723896197083]
  - [0.0003982998320928628, 0.0]
  - [3.051138156150549e-09, 0.0]
  arclength: 15.860854433537932
  newton_iterations: 3
- parameter: 9.12136774973753
  frequency_hz: 9.12136774974
  initial_state: [0.8127491827773281, -1.1378842264889377, 72.60752368254194, 7.204219646956228]
  metrics:
    stroke_amplitude_deg: 90.27459797794802
    mean_lift_N: 0.04765158185905233
    mean_lift_gf: 4.8591090595720585
    mean_drag_N: 0.026278783524231804
    lift_to_drag: 1.8133100345041677
    lift_coefficient: 1.3333336380801275
    aero_power_W: 0.18062061122459927
    damping_power_W: 0.0018032829981683093
    input_power_W: 0.1824248603953788
    rotation_amplitude_deg: 68.37372738441545
    alpha_midstroke_deg: 24.75756223604969
    flip_phase_deg: -17.288577383150546
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.6031213825605984, 0.0]
    - [0.16004027063129508, 0.0]
    - [0.005772018207745273, 0.0]
    - [1.579095113897318e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.296277103536348e-06}
  stable: true
  collocation_multipliers:
  - [0.6031213825605984, 0.0]
  - [0.16004027063129508, 0.0]
  - [0.005772018207745273, 0.0]
  - [1.579095113897318e-10, 0.0]
  arclength: 15.906625990190099
  newton_iterations: 4
- parameter: 9.123229422112368
  frequency_hz: 9.12322942211
  initial_state: [0.8113995022831374, -1.1380853251954088, 72.67563489294962, 6.850903597971521]
  metrics:
    stroke_amplitude_deg: 90.2805960391844
    mean_lift_N: 0.04768041129250021
    mean_lift_gf: 4.862048843641836
    mean_drag_N: 0.0263020310320419
    lift_to_drag: 1.8128034004071603
    lift_coefficient: 1.3334186845497316
    aero_power_W: 0.18084547032622023
    damping_power_W: 0.0018056015535922924
    input_power_W: 0.1826235528880356
    rotation_amplitude_deg: 68.37953905434522
    alpha_midstroke_deg: 24.75444691644108
    flip_phase_deg: -17.290680314631675
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1421883016417746, 0.15825912420658167]
    - [0.1421883016417746, -0.15825912420658167]
    - [0.00048202747715395415, 0.0]
    - [4.008559763348296e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015068698063156106}
  stable: true
  collocation_multipliers:
  - [0.1421883016417746, 0.15825912420658167]
  - [0.1421883016417746, -0.15825912420658167]
  - [0.00048202747715395415, 0.0]
  - [4.008559763348296e-09, 0.0]
  arclength: 15.936377502014007
  newton_iterations: 4
- parameter: 9.129104463000028
  frequency_hz: 9.129104463
  initial_state: [0.8096511328502848, -1.1381228091818458, 72.82253195830647, 6.799521886710064]
  metrics:
    stroke_amplitude_deg: 90.32948816286951
    mean_lift_N: 0.047777971864607645
    mean_lift_gf: 4.871997253354372
    mean_drag_N: 0.026333095971937125
    lift_to_drag: 1.814369716174812
    lift_coefficient: 1.332983671171596
    aero_power_W: 0.18128641817669355
    damping_power_W: 0.001806445580885217
    input_power_W: 0.18311893481874367
    rotation_amplitude_deg: 68.37745288021361
    alpha_midstroke_deg: 24.767225299497866
    flip_phase_deg: -17.30503653591308
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.6618391952512308, 0.0]
    - [0.15308490425335358, 0.0]
    - [0.008377620206825746, 0.0]
    - [1.0314986778806322e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001423722849343937}
  stable: true
  collocation_multipliers:
  - [0.6618391952512308, 0.0]
  - [0.15308490425335358, 0.0]
  - [0.008377620206825746, 0.0]
  - [1.0314986778806322e-10, 0.0]
  arclength: 15.975054467385087
  newton_iterations: 4
- parameter: 9.13431302461914
  frequency_hz: 9.13431302462
  initial_state: [0.8070653293667013, -1.1383619235390738, 72.98130796541149, 6.241122431224309]
  metrics:
    stroke_amplitude_deg: 90.36060682353039
    mean_lift_N: 0.047861764049679796
    mean_lift_gf: 4.880541678318263
    mean_drag_N: 0.02637813590530387
    lift_to_drag: 1.8144483075491395
    lift_coefficient: 1.3328804997231833
    aero_power_W: 0.1817873506618411
    damping_power_W: 0.0018098797301564474
    input_power_W: 0.18361233267844737
    rotation_amplitude_deg: 68.38134376454838
    alpha_midstroke_deg: 24.78449245864938
    flip_phase_deg: -17.31516177750951
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.09317317615116011, 0.1625667497276067]
    - [0.09317317615116011, -0.1625667497276067]
    - [0.0003606563166826076, 0.0]
    - [6.869170157549375e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.225093723020945e-05}
  stable: true
  collocation_multipliers:
  - [0.09317317615116011, 0.1625667497276067]
  - [0.09317317615116011, -0.1625667497276067]
  - [0.0003606563166826076, 0.0]
  - [6.869170157549375e-09, 0.0]
  arclength: 16.02533452236749
  newton_iterations: 7
- parameter: 9.136421418747444
  frequency_hz: 9.13642141875
  initial_state: [0.8055889522737608, -1.13857972994032, 73.05783989817428, 5.563760273429317]
  metrics:
    stroke_amplitude_deg: 90.36603592398076
    mean_lift_N: 0.04789350891674794
    mean_lift_gf: 4.883778753881085
    mean_drag_N: 0.02640296037085174
    lift_to_drag: 1.8139446578733371
    lift_coefficient: 1.3329888549444466
    aero_power_W: 0.182026342219712
    damping_power_W: 0.0018121480225223939
    input_power_W: 0.18382701376195593
    rotation_amplitude_deg: 68.38503785720502
    alpha_midstroke_deg: 24.795125336934753
    flip_phase_deg: -17.316479498516465
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.23955822571767332, 0.0968884201752316]
    - [0.23955822571767332, -0.0968884201752316]
    - [0.0010036645811547099, 0.0]
    - [1.2991952791623031e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.243086934619434e-05}
  stable: true
  collocation_multipliers:
  - [0.23955822571767332, 0.0968884201752316]
  - [0.23955822571767332, -0.0968884201752316]
  - [0.0010036645811547099, 0.0]
  - [1.2991952791623031e-09, 0.0]
  arclength: 16.055502555356934
  newton_iterations: 4
- parameter: 9.142856507823911
  frequency_hz: 9.14285650782
  initial_state: [0.8036258573421142, -1.1385951936962189, 73.21974770243277, 5.556531333625044]
  metrics:
    stroke_amplitude_deg: 90.42011894264265
    mean_lift_N: 0.048000465764823426
    mean_lift_gf: 4.894685317088244
    mean_drag_N: 0.026437195774929593
    lift_to_drag: 1.8156413476478581
    lift_coefficient: 1.3324903333067801
    aero_power_W: 0.1825181693602783
    damping_power_W: 0.0018133177276393225
    input_power_W: 0.18437561463625246
    rotation_amplitude_deg: 68.38583317442517
    alpha_midstroke_deg: 24.74850538786496
    flip_phase_deg: -17.333672332317033
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.13746539941709002, 0.15846467448576596]
    - [0.13746539941709002, -0.15846467448576596]
    - [0.0018003235774555096, 0.0]
    - [1.0848051617742119e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023933505752324295}
  stable: true
  collocation_multipliers:
  - [0.13746539941709002, 0.15846467448576596]
  - [0.13746539941709002, -0.15846467448576596]
  - [0.0018003235774555096, 0.0]
  - [1.0848051617742119e-09, 0.0]
  arclength: 16.09472099824321
  newton_iterations: 5
- parameter: 9.144805821055394
  frequency_hz: 9.14480582106
  initial_state: [0.8013519304752623, -1.1389055561494101, 73.31821339857441, 4.129462765371604]
  metrics:
    stroke_amplitude_deg: 90.41348647068615
    mean_lift_N: 0.04802749077725027
    mean_lift_gf: 4.897441101421002
    mean_drag_N: 0.02647545284697523
    lift_to_drag: 1.8140385002984876
    lift_coefficient: 1.3328677469171828
    aero_power_W: 0.18283435901509795
    damping_power_W: 0.0018178288723424828
    input_power_W: 0.18461763826708838
    rotation_amplitude_deg: 68.39981575926242
    alpha_midstroke_deg: 24.75428869498487
    flip_phase_deg: -17.331375925583263
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.25974932824995894, 0.04964478873949468]
    - [0.25974932824995894, -0.04964478873949468]
    - [0.0049172785069277036, 0.0]
    - [2.493069937514542e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001871414924183585}
  stable: true
  collocation_multipliers:
  - [0.25974932824995894, 0.04964478873949468]
  - [0.25974932824995894, -0.04964478873949468]
  - [0.0049172785069277036, 0.0]
  - [2.493069937514542e-10, 0.0]
  arclength: 16.145704973995368
  newton_iterations: 5
- parameter: 9.151795752023023
  frequency_hz: 9.15179575202
  initial_state: [0.798127078309018, -1.139086046210923, 73.52682562076677, 2.90716408065701]
  metrics:
    stroke_amplitude_deg: 90.45561077497511
    mean_lift_N: 0.04813885571454834
    mean_lift_gf: 4.908797164633013
    mean_drag_N: 0.026529563212746358
    lift_to_drag: 1.8145363091172044
    lift_coefficient: 1.3326763014027418
    aero_power_W: 0.18346283791863432
    damping_power_W: 0.001821350098543573
    input_power_W: 0.18525610245860924
    rotation_amplitude_deg: 68.39957606432799
    alpha_midstroke_deg: 24.79050112884434
    flip_phase_deg: -17.344050543056632
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.25593218772800974, 0.05695163055958565]
    - [0.25593218772800974, -0.05695163055958565]
    - [0.0055367975110350715, 0.0]
    - [2.2377427075365637e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015160395903791242}
  stable: true
  collocation_multipliers:
  - [0.25593218772800974, 0.05695163055958565]
  - [0.25593218772800974, -0.05695163055958565]
  - [0.0055367975110350715, 0.0]
  - [2.2377427075365637e-10, 0.0]
  arclength: 16.211984142473174
  newton_iterations: 4
- parameter: 9.161581594487702
  frequency_hz: 9.16158159449
  initial_state: [0.7938535491723846, -1.1392164733656387, 73.81066194694331, 1.4451724642732193]
  metrics:
    stroke_amplitude_deg: 90.51831916202364
    mean_lift_N: 0.04829613694044631
    mean_lift_gf: 4.924835386237533
    mean_drag_N: 0.02660090989016716
    lift_to_drag: 1.8155821413574516
    lift_coefficient: 1.332327818413844
    aero_power_W: 0.1843251276933151
    damping_power_W: 0.0018260260642339208
    input_power_W: 0.18613973174031317
    rotation_amplitude_deg: 68.40668267927856
    alpha_midstroke_deg: 24.78616443742691
    flip_phase_deg: -17.363923616143087
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.042033852024186844, 0.14846564894878053]
    - [0.042033852024186844, -0.14846564894878053]
    - [0.0004267966564534047, 0.0]
    - [8.313243485054887e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.136259641647244e-05}
  stable: true
  collocation_multipliers:
  - [0.042033852024186844, 0.14846564894878053]
  - [0.042033852024186844, -0.14846564894878053]
  - [0.0004267966564534047, 0.0]
  - [8.313243485054887e-09, 0.0]
  arclength: 16.298147061494323
  newton_iterations: 5
- parameter: 9.174920531669146
  frequency_hz: 9.17492053167
  initial_state: [0.7872241920618163, -1.1392344180345833, 74.21976745797707, -1.4163984574448447]
  metrics:
    stroke_amplitude_deg: 90.59244174302032
    mean_lift_N: 0.04850678831993601
    mean_lift_gf: 4.9463158489327155
    mean_drag_N: 0.026710941657125786
    lift_to_drag: 1.8159894526592124
    lift_coefficient: 1.3320684381650285
    aero_power_W: 0.18557243230488515
    damping_power_W: 0.0018341920572771155
    input_power_W: 0.18737652115095707
    rotation_amplitude_deg: 68.42140373118097
    alpha_midstroke_deg: 24.756001503252286
    flip_phase_deg: -17.387821239570215
    flip_duration: 0.133
    floquet_multipliers:
    - [0.018181330581514228, 0.13289266200675734]
    - [0.018181330581514228, -0.13289266200675734]
    - [0.002630173140005633, 0.0]
    - [1.7513195452410057e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016065626056183975}
  stable: true
  collocation_multipliers:
  - [0.018181330581514228, 0.13289266200675734]
  - [0.018181330581514228, -0.13289266200675734]
  - [0.002630173140005633, 0.0]
  - [1.7513195452410057e-09, 0.0]
  arclength: 16.410158856221813
  newton_iterations: 5
- parameter: 9.195459808003136
  frequency_hz: 9.195459808
  initial_state: [0.7774182274095729, -1.1388496372905037, 74.82567975472352, -4.880084820237622]
  metrics:
    stroke_amplitude_deg: 90.71183002595413
    mean_lift_N: 0.04883127660752189
    mean_lift_gf: 4.979404445709991
    mean_drag_N: 0.02687136257071093
    lift_to_drag: 1.817223688565264
    lift_coefficient: 1.3314838142105203
    aero_power_W: 0.18743807669910087
    damping_power_W: 0.0018454251507376345
    input_power_W: 0.18925824891781223
    rotation_amplitude_deg: 68.43312759509892
    alpha_midstroke_deg: 24.790273674009125
    flip_phase_deg: -17.428078631177836
    flip_duration: 0.133
    floquet_multipliers:
    - [0.16646200911625936, 0.148363518211724]
    - [0.16646200911625936, -0.148363518211724]
    - [0.00034092758968989965, 0.0]
    - [4.826415328173822e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013343107722209552}
  stable: true
  collocation_multipliers:
  - [0.16646200911625936, 0.148363518211724]
  - [0.16646200911625936, -0.148363518211724]
  - [0.00034092758968989965, 0.0]
  - [4.826415328173822e-09, 0.0]
  arclength: 16.55577418936755
  newton_iterations: 6
- parameter: 9.209888211373947
  frequency_hz: 9.20988821137
  initial_state: [0.7704721211737994, -1.1383250387999282, 75.23998744535334, -6.801464403308577]
  metrics:
    stroke_amplitude_deg: 90.79320429698895
    mean_lift_N: 0.04905758306942225
    mean_lift_gf: 5.002481282540138
    mean_drag_N: 0.026982547479806773
    lift_to_drag: 1.8181227367851762
    lift_coefficient: 1.3310774138675168
    aero_power_W: 0.18874093717580454
    damping_power_W: 0.0018532834317170775
    input_power_W: 0.19057259077707178
    rotation_amplitude_deg: 68.44350927597485
    alpha_midstroke_deg: 24.75020893910099
    flip_phase_deg: -17.456162639394094
    flip_duration: 0.133
    floquet_multipliers:
    - [0.19599688091004247, 0.12688592006766772]
    - [0.19599688091004247, -0.12688592006766772]
    - [0.0032275441966075, 0.0]
    - [4.333739395122644e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011349916775352454}
  stable: true
  collocation_multipliers:
  - [0.19599688091004247, 0.12688592006766772]
  - [0.19599688091004247, -0.12688592006766772]
  - [0.0032275441966075, 0.0]
  - [4.333739395122644e-10, 0.0]
  arclength: 16.70138952251329
  newton_iterations: 4
- parameter: 9.23025862682924
  frequency_hz: 9.23025862683
  initial_state: [0.7611771561531161, -1.1374582123479475, 75.79264979596401, -8.193832660902986]
  metrics:
    stroke_amplitude_deg: 90.91202785495052
    mean_lift_N: 0.0493770085486564
    mean_lift_gf: 5.035053616541469
    mean_drag_N: 0.027127607595355867
    lift_to_drag: 1.8201755674580584
    lift_coefficient: 1.3303530704411224
    aero_power_W: 0.19051082980569856
    damping_power_W: 0.0018627996193863825
    input_power_W: 0.19239194610716476
    rotation_amplitude_deg: 68.45360974894977
    alpha_midstroke_deg: 24.761327791370327
    flip_phase_deg: -17.49721718759244
    flip_duration: 0.133
    floquet_multipliers:
    - [0.4613928751891462, 0.0]
    - [0.17256872223549646, 0.0]
    - [0.006679324839371039, 0.0]
    - [1.4197310858581917e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.520503560796775e-05}
  stable: true
  collocation_multipliers:
  - [0.4613928751891462, 0.0]
  - [0.17256872223549646, 0.0]
  - [0.006679324839371039, 0.0]
  - [1.4197310858581917e-10, 0.0]
  arclength: 16.89068945560275
  newton_iterations: 4
- parameter: 9.243788704532149
  frequency_hz: 9.24378870453
  initial_state: [0.754846517399529, -1.1368421456439999, 76.15114350870755, -8.337561360825037]
  metrics:
    stroke_amplitude_deg: 90.98905118275873
    mean_lift_N: 0.04958774104360681
    mean_lift_gf: 5.056542350711691
    mean_drag_N: 0.02722549892539498
    lift_to_drag: 1.8213712512483333
    lift_coefficient: 1.3298682071462111
    aero_power_W: 0.1916984499483395
    damping_power_W: 0.0018695240779594696
    input_power_W: 0.19360504753036822
    rotation_amplitude_deg: 68.46174386851608
    alpha_midstroke_deg: 24.747536091853657
    flip_phase_deg: -17.52520706419401
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2475541508433135, 0.04619097705242716]
    - [0.2475541508433135, -0.04619097705242716]
    - [0.010716200596052449, 0.0]
    - [1.1094060489602238e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019149037973004312}
  stable: true
  collocation_multipliers:
  - [0.2475541508433135, 0.04619097705242716]
  - [0.2475541508433135, -0.04619097705242716]
  - [0.010716200596052449, 0.0]
  - [1.1094060489602238e-10, 0.0]
  arclength: 17.0137344121109
  newton_iterations: 6
- parameter: 9.253433131465629
  frequency_hz: 9.25343313147
  initial_state: [0.748932109301008, -1.1359784595454736, 76.40870121163215, -7.501162792114811]
  metrics:
    stroke_amplitude_deg: 91.02064010658846
    mean_lift_N: 0.04973014548865984
    mean_lift_gf: 5.0710635628537615
    mean_drag_N: 0.027315796627461468
    lift_to_drag: 1.8205636162433751
    lift_coefficient: 1.3299850165979026
    aero_power_W: 0.1926545590309553
    damping_power_W: 0.001877238026747424
    input_power_W: 0.19450772805384636
    rotation_amplitude_deg: 68.47634534748823
    alpha_midstroke_deg: 24.785508066906385
    flip_phase_deg: -17.535987375339943
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16960846721191292, 0.13984581812056673]
    - [0.16960846721191292, -0.13984581812056673]
    - [0.0039246857827303664, 0.0]
    - [4.0950843921206466e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012374317512821434}
  stable: true
  collocation_multipliers:
  - [0.16960846721191292, 0.13984581812056673]
  - [0.16960846721191292, -0.13984581812056673]
  - [0.0039246857827303664, 0.0]
  - [4.0950843921206466e-10, 0.0]
  arclength: 17.13677936861905
  newton_iterations: 4
- parameter: 9.270669160996952
  frequency_hz: 9.270669161
  initial_state: [0.7410786606641163, -1.1354058663504796, 76.83581849973366, -5.960612210148354]
  metrics:
    stroke_amplitude_deg: 91.11937850267309
    mean_lift_N: 0.049997726334294446
    mean_lift_gf: 5.098349215511357
    mean_drag_N: 0.027433064544896704
    lift_to_drag: 1.8225352203166592
    lift_coefficient: 1.3292882404011686
    aero_power_W: 0.19412673535456998
    damping_power_W: 0.0018849914604170258
    input_power_W: 0.1960312343482964
    rotation_amplitude_deg: 68.48616508479223
    alpha_midstroke_deg: 24.741289009478646
    flip_phase_deg: -17.572756966675776
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.028525869927023786, 0.142126573099003]
    - [0.028525869927023786, -0.142126573099003]
    - [0.002470431922552313, 0.0]
    - [1.3887434459581107e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.951237298605974e-05}
  stable: true
  collocation_multipliers:
  - [0.028525869927023786, 0.142126573099003]
  - [0.028525869927023786, -0.142126573099003]
  - [0.002470431922552313, 0.0]
  - [1.3887434459581107e-09, 0.0]
  arclength: 17.296737812079645
  newton_iterations: 6
- parameter: 9.29159916987238
  frequency_hz: 9.29159916987
  initial_state: [0.7299215775023156, -1.1348014501976473, 77.34670637651571, -2.0144091559986035]
  metrics:
    stroke_amplitude_deg: 91.21301578190435
    mean_lift_N: 0.050311918223916015
    mean_lift_gf: 5.130387871894685
    mean_drag_N: 0.02759867244505427
    lift_to_drag: 1.8229832729846396
    lift_coefficient: 1.3288895425082077
    aero_power_W: 0.1960330357793939
    damping_power_W: 0.0018977042889802976
    input_power_W: 0.19792244285240734
    rotation_amplitude_deg: 68.50542623996971
    alpha_midstroke_deg: 24.77106519968914
    flip_phase_deg: -17.609919205814414
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.1496258336968077, 0.1454298770133546]
    - [0.1496258336968077, -0.1454298770133546]
    - [0.0027583406108710037, 0.0]
    - [6.3263563960358e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.192155193358602e-05}
  stable: true
  collocation_multipliers:
  - [0.1496258336968077, 0.1454298770133546]
  - [0.1496258336968077, -0.1454298770133546]
  - [0.0027583406108710037, 0.0]
  - [6.3263563960358e-10, 0.0]
  arclength: 17.45669625554024
  newton_iterations: 6
- parameter: 9.306179040351992
  frequency_hz: 9.30617904035
  initial_state: [0.7221433639593124, -1.134786314443591, 77.68490823840229, 1.6610387953271826]
  metrics:
    stroke_amplitude_deg: 91.27283908738896
    mean_lift_N: 0.0505276972634991
    mean_lift_gf: 5.152391210403053
    mean_drag_N: 0.02771099528704133
    lift_to_drag: 1.8233808183399205
    lift_coefficient: 1.3286670067989452
    aero_power_W: 0.19733256318465564
    damping_power_W: 0.001905985861383424
    input_power_W: 0.19921629943391128
    rotation_amplitude_deg: 68.51189445259881
    alpha_midstroke_deg: 24.780708639199
    flip_phase_deg: -17.631529374261657
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.15800464216016458, 0.14119562359741536]
    - [0.15800464216016458, -0.14119562359741536]
    - [0.003322801493936274, 0.0]
    - [5.035804726456997e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001116857013758772}
  stable: true
  collocation_multipliers:
  - [0.15800464216016458, 0.14119562359741536]
  - [0.15800464216016458, -0.14119562359741536]
  - [0.003322801493936274, 0.0]
  - [5.035804726456997e-10, 0.0]
  arclength: 17.616654699000836
  newton_iterations: 4
- parameter: 9.326668892936135
  frequency_hz: 9.32666889294
  initial_state: [0.7118460450513557, -1.13527504159903, 78.17473504551853, 5.436097251648923]
  metrics:
    stroke_amplitude_deg: 91.37022432501163
    mean_lift_N: 0.05083475149181008
    mean_lift_gf: 5.183702027890266
    mean_drag_N: 0.027857101971132333
    lift_to_drag: 1.8248399113622427
    lift_coefficient: 1.3280388363714677
    aero_power_W: 0.19911276207845788
    damping_power_W: 0.0019166259208108338
    input_power_W: 0.20102358879109983
    rotation_amplitude_deg: 68.53118870742126
    alpha_midstroke_deg: 24.756626855299693
    flip_phase_deg: -17.671505581239234
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.23051056141658827, 0.07856294313520303]
    - [0.23051056141658827, -0.07856294313520303]
    - [0.005726176751559154, 0.0]
    - [2.1702127394593241e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8848396368599227e-05}
  stable: true
  collocation_multipliers:
  - [0.23051056141658827, 0.07856294313520303]
  - [0.23051056141658827, -0.07856294313520303]
  - [0.005726176751559154, 0.0]
  - [2.1702127394593241e-10, 0.0]
  arclength: 17.82460067549961
  newton_iterations: 4
- parameter: 9.35398332807647
  frequency_hz: 9.35398332808
  initial_state: [0.6976402691904335, -1.1367339827671894, 78.84126688598572, 9.416237183793593]
  metrics:
    stroke_amplitude_deg: 91.48747113814056
    mean_lift_N: 0.05123666528676252
    mean_lift_gf: 5.224685829183515
    mean_drag_N: 0.02805513507435445
    lift_to_drag: 1.8262847479069382
    lift_coefficient: 1.3273241552697912
    aero_power_W: 0.20148264864642462
    damping_power_W: 0.0019311124071091702
    input_power_W: 0.20341757049247106
    rotation_amplitude_deg: 68.54811273655719
    alpha_midstroke_deg: 24.734119198733477
    flip_phase_deg: -17.72096266781649
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.427757624483063, 0.0]
    - [0.17095640777206778, 0.0]
    - [0.006633719192851181, 0.0]
    - [1.493188067341033e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.872718727315783e-05}
  stable: true
  collocation_multipliers:
  - [0.427757624483063, 0.0]
  - [0.17095640777206778, 0.0]
  - [0.006633719192851181, 0.0]
  - [1.493188067341033e-10, 0.0]
  arclength: 18.094930444948016
  newton_iterations: 7
- parameter: 9.368569272578986
  frequency_hz: 9.36856927258
  initial_state: [0.6893772088451825, -1.1379830275555625, 79.21767404251615, 10.13730978789627]
  metrics:
    stroke_amplitude_deg: 91.53499879639311
    mean_lift_N: 0.051444022465748016
    mean_lift_gf: 5.245830376912402
    mean_drag_N: 0.02816673864098099
    lift_to_drag: 1.8264103317556228
    lift_coefficient: 1.3271700891561227
    aero_power_W: 0.2027757260263648
    damping_power_W: 0.0019399580369648237
    input_power_W: 0.2046914117669439
    rotation_amplitude_deg: 68.5607054555384
    alpha_midstroke_deg: 24.755172867787557
    flip_phase_deg: -17.741915134293787
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.23532034697495557, 0.0580100338728564]
    - [0.23532034697495557, -0.0580100338728564]
    - [0.013008585693088898, 0.0]
    - [9.172506899299804e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011857994517796909}
  stable: true
  collocation_multipliers:
  - [0.23532034697495557, 0.0580100338728564]
  - [0.23532034697495557, -0.0580100338728564]
  - [0.013008585693088898, 0.0]
  - [9.172506899299804e-11, 0.0]
  arclength: 18.25712830661706
  newton_iterations: 7
- parameter: 9.38026937933751
  frequency_hz: 9.38026937934
  initial_state: [0.6841057601752671, -1.1384620486268369, 79.51497386357805, 9.910613709335724]
  metrics:
    stroke_amplitude_deg: 91.59871349344988
    mean_lift_N: 0.05162061686342902
    mean_lift_gf: 5.263837993956042
    mean_drag_N: 0.028237987272071365
    lift_to_drag: 1.8280558159498896
    lift_coefficient: 1.3265584555515595
    aero_power_W: 0.2037163088758342
    damping_power_W: 0.0019442788785355232
    input_power_W: 0.20569256781466305
    rotation_amplitude_deg: 68.56396987438012
    alpha_midstroke_deg: 24.738573653282593
    flip_phase_deg: -17.769523085441058
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.24856453720420435, 0.02147038248245184]
    - [0.24856453720420435, -0.02147038248245184]
    - [0.005533268115246053, 0.0]
    - [2.055136385395449e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015547504041151628}
  stable: true
  collocation_multipliers:
  - [0.24856453720420435, 0.02147038248245184]
  - [0.24856453720420435, -0.02147038248245184]
  - [0.005533268115246053, 0.0]
  - [2.055136385395449e-10, 0.0]
  arclength: 18.354447023618484
  newton_iterations: 6
- parameter: 9.387858212796992
  frequency_hz: 9.3878582128
  initial_state: [0.6793691274912643, -1.139227975722859, 79.7291301313814, 8.916412606678882]
  metrics:
    stroke_amplitude_deg: 91.61424316415213
    mean_lift_N: 0.051723587109663405
    mean_lift_gf: 5.274338036909995
    mean_drag_N: 0.0283007936444691
    lift_to_drag: 1.8276373362332148
    lift_coefficient: 1.3266066426010257
    aero_power_W: 0.20440672546649868
    damping_power_W: 0.0019495002754002133
    input_power_W: 0.20635406957462832
    rotation_amplitude_deg: 68.56628881210023
    alpha_midstroke_deg: 24.72549410957013
    flip_phase_deg: -17.777018742079058
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.5014084327475664, 0.0]
    - [0.15340884172545435, 0.0]
    - [0.013374370735403053, 0.0]
    - [6.746942590867742e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0448872052894842e-05}
  stable: true
  collocation_multipliers:
  - [0.5014084327475664, 0.0]
  - [0.15340884172545435, 0.0]
  - [0.013374370735403053, 0.0]
  - [6.746942590867742e-11, 0.0]
  arclength: 18.45176574061991
  newton_iterations: 4
- parameter: 9.400992054120321
  frequency_hz: 9.40099205412
  initial_state: [0.6724578738738327, -1.1399525056293278, 80.08760486079873, 6.954071098448759]
  metrics:
    stroke_amplitude_deg: 91.66504774300837
    mean_lift_N: 0.05191201542478406
    mean_lift_gf: 5.29355237770126
    mean_drag_N: 0.02839118446020083
    lift_to_drag: 1.8284554312115815
    lift_coefficient: 1.3262504741787224
    aero_power_W: 0.20551200091409402
    damping_power_W: 0.0019560658763619083
    input_power_W: 0.20747834611488292
    rotation_amplitude_deg: 68.57522170985933
    alpha_midstroke_deg: 24.734145259711593
    flip_phase_deg: -17.8001030507665
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.41071936430905454, 0.0]
    - [0.1695015400440396, 0.0]
    - [0.010038387234398689, 0.0]
    - [1.0181447046757933e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.954408312708305e-05}
  stable: true
  collocation_multipliers:
  - [0.41071936430905454, 0.0]
  - [0.1695015400440396, 0.0]
  - [0.010038387234398689, 0.0]
  - [1.0181447046757933e-10, 0.0]
  arclength: 18.57828007272176
  newton_iterations: 5
- parameter: 9.41637271046384
  frequency_hz: 9.41637271046
  initial_state: [0.6637816666987811, -1.1405782392002366, 80.52556492169377, 3.263284653363838]
  metrics:
    stroke_amplitude_deg: 91.71402256672673
    mean_lift_N: 0.052127212178933506
    mean_lift_gf: 5.3154963396199015
    mean_drag_N: 0.028504131909511038
    lift_to_drag: 1.828759856445237
    lift_coefficient: 1.3259840686045794
    aero_power_W: 0.20684406557724286
    damping_power_W: 0.0019651231016655684
    input_power_W: 0.20879869349742838
    rotation_amplitude_deg: 68.588268270263
    alpha_midstroke_deg: 24.74549172568553
    flip_phase_deg: -17.824685512830676
    flip_duration: 0.132
    floquet_multipliers:
    - [0.23665551533220253, 0.05418893476693389]
    - [0.23665551533220253, -0.05418893476693389]
    - [0.006870264553007652, 0.0]
    - [1.6979970049372336e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.026459363440501e-05}
  stable: true
  collocation_multipliers:
  - [0.23665551533220253, 0.05418893476693389]
  - [0.23665551533220253, -0.05418893476693389]
  - [0.006870264553007652, 0.0]
  - [1.6979970049372336e-10, 0.0]
  arclength: 18.74274870445417
  newton_iterations: 5
- parameter: 9.437293688624742
  frequency_hz: 9.43729368862
  initial_state: [0.6524677800745335, -1.140681418690088, 81.1098803485731, -2.2678637892764977]
  metrics:
    stroke_amplitude_deg: 91.78518857215407
    mean_lift_N: 0.052420452946256677
    mean_lift_gf: 5.345398576094454
    mean_drag_N: 0.02864683777983147
    lift_to_drag: 1.829886193692303
    lift_coefficient: 1.325480034293207
    aero_power_W: 0.20858917944089392
    damping_power_W: 0.001975812512909992
    input_power_W: 0.21056370493795956
    rotation_amplitude_deg: 68.60352294106866
    alpha_midstroke_deg: 24.761432407082005
    flip_phase_deg: -17.85908330184527
    flip_duration: 0.132
    floquet_multipliers:
    - [0.21592210439413534, 0.08950864736119277]
    - [0.21592210439413534, -0.08950864736119277]
    - [0.007280484931118551, 0.0]
    - [1.5160751119237902e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.112239736319221e-06}
  stable: true
  collocation_multipliers:
  - [0.21592210439413534, 0.08950864736119277]
  - [0.21592210439413534, -0.08950864736119277]
  - [0.007280484931118551, 0.0]
  - [1.5160751119237902e-10, 0.0]
  arclength: 18.9565579257063
  newton_iterations: 5
- parameter: 9.464555034703299
  frequency_hz: 9.4645550347
  initial_state: [0.6373510776099303, -1.1396064368637222, 81.84745609915228, -8.613328817348593]
  metrics:
    stroke_amplitude_deg: 91.86919097617296
    mean_lift_N: 0.05279575081878478
    mean_lift_gf: 5.383668308625757
    mean_drag_N: 0.028833910238007854
    lift_to_drag: 1.8310298666738327
    lift_coefficient: 1.3248641728466448
    aero_power_W: 0.21085392044603
    damping_power_W: 0.001990072161814775
    input_power_W: 0.2128464129185219
    rotation_amplitude_deg: 68.62330802323585
    alpha_midstroke_deg: 24.7622945314401
    flip_phase_deg: -17.903443041894782
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.32050246808803984, 0.0]
    - [0.19948300127081955, 0.0]
    - [0.002985845220125947, 0.0]
    - [3.544831925863043e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1371160283873832e-05}
  stable: true
  collocation_multipliers:
  - [0.32050246808803984, 0.0]
  - [0.19948300127081955, 0.0]
  - [0.002985845220125947, 0.0]
  - [3.544831925863043e-10, 0.0]
  arclength: 19.234509913334072
  newton_iterations: 5
- parameter: 9.481016176346259
  frequency_hz: 9.48101617635
  initial_state: [0.6279550910491143, -1.138383431654856, 82.26379230720012, -10.772324558747416]
  metrics:
    stroke_amplitude_deg: 91.91246509239637
    mean_lift_N: 0.05301762314453031
    mean_lift_gf: 5.40629298940314
    mean_drag_N: 0.028946760297612797
    lift_to_drag: 1.831556367601614
    lift_coefficient: 1.3245678870162587
    aero_power_W: 0.2122082950963516
    damping_power_W: 0.0019986937019500113
    input_power_W: 0.21420919164363064
    rotation_amplitude_deg: 68.62948665873472
    alpha_midstroke_deg: 24.73460296653752
    flip_phase_deg: -17.92830097146291
    flip_duration: 0.132
    floquet_multipliers:
    - [0.07298713776547397, 0.14497164446244062]
    - [0.07298713776547397, -0.14497164446244062]
    - [0.00017651545466347486, 0.0]
    - [1.4798691829466715e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0283617206693518e-05}
  stable: true
  collocation_multipliers:
  - [0.07298713776547397, 0.14497164446244062]
  - [0.07298713776547397, -0.14497164446244062]
  - [0.00017651545466347486, 0.0]
  - [1.4798691829466715e-08, 0.0]
  arclength: 19.415178705292124
  newton_iterations: 5
- parameter: 9.506149022644896
  frequency_hz: 9.50614902264
  initial_state: [0.6134044411094514, -1.1363547853530775, 82.8424781472551, -9.939911667855426]
  metrics:
    stroke_amplitude_deg: 91.97307105456116
    mean_lift_N: 0.053351194653166886
    mean_lift_gf: 5.440307816957563
    mean_drag_N: 0.02911913150142713
    lift_to_drag: 1.8321698451257773
    lift_coefficient: 1.3241162247112055
    aero_power_W: 0.21427678052749555
    damping_power_W: 0.002012547486742613
    input_power_W: 0.21627308316259147
    rotation_amplitude_deg: 68.65086567109161
    alpha_midstroke_deg: 24.72752769876142
    flip_phase_deg: -17.966364630728318
    flip_duration: 0.132
    floquet_multipliers:
    - [0.029959634240969504, 0.12930715607156687]
    - [0.029959634240969504, -0.12930715607156687]
    - [0.0046912124205897585, 0.0]
    - [8.377900776516184e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.511268350705874e-05}
  stable: true
  collocation_multipliers:
  - [0.029959634240969504, 0.12930715607156687]
  - [0.029959634240969504, -0.12930715607156687]
  - [0.0046912124205897585, 0.0]
  - [8.377900776516184e-10, 0.0]
  arclength: 19.65004813483759
  newton_iterations: 6
- parameter: 9.521290379853905
  frequency_hz: 9.52129037985
  initial_state: [0.6055500476583324, -1.135636459824811, 83.17001448629792, -8.082140950245142]
  metrics:
    stroke_amplitude_deg: 92.02572429639916
    mean_lift_N: 0.05355924992769465
    mean_lift_gf: 5.461523550620716
    mean_drag_N: 0.029208703613928567
    lift_to_drag: 1.833674326516641
    lift_coefficient: 1.3235396248583222
    aero_power_W: 0.2154523472939156
    damping_power_W: 0.0020187985651445636
    input_power_W: 0.21750218696729418
    rotation_amplitude_deg: 68.6566566470394
    alpha_midstroke_deg: 24.72980281027089
    flip_phase_deg: -17.99564854330308
    flip_duration: 0.132
    floquet_multipliers:
    - [0.04442711218838387, 0.13587513657495642]
    - [0.04442711218838387, -0.13587513657495642]
    - [0.0024052266696311447, 0.0]
    - [1.3507884450566534e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014271630399135694}
  stable: true
  collocation_multipliers:
  - [0.04442711218838387, 0.13587513657495642]
  - [0.04442711218838387, -0.13587513657495642]
  - [0.0024052266696311447, 0.0]
  - [1.3507884450566534e-09, 0.0]
  arclength: 19.767482849610325
  newton_iterations: 5
- parameter: 9.538463849062527
  frequency_hz: 9.53846384906
  initial_state: [0.5946714004271135, -1.1347469508115722, 83.49949231803083, -2.5926179803072262]
  metrics:
    stroke_amplitude_deg: 92.04373713718276
    mean_lift_N: 0.053772857931128126
    mean_lift_gf: 5.483305505053012
    mean_drag_N: 0.029334077129806787
    lift_to_drag: 1.8331191294403715
    lift_coefficient: 1.3235194476532852
    aero_power_W: 0.2168764607759065
    damping_power_W: 0.0020296314475691073
    input_power_W: 0.2188800542686293
    rotation_amplitude_deg: 68.67474982832535
    alpha_midstroke_deg: 24.716881241218722
    flip_phase_deg: -18.014036421086246
    flip_duration: 0.132
    floquet_multipliers:
    - [0.13044550490447926, 0.13827997564406166]
    - [0.13044550490447926, -0.13827997564406166]
    - [0.0005822904575589723, 0.0]
    - [3.264871541075814e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001189599250297434}
  stable: true
  collocation_multipliers:
  - [0.13044550490447926, 0.13827997564406166]
  - [0.13044550490447926, -0.13827997564406166]
  - [0.0005822904575589723, 0.0]
  - [3.264871541075814e-09, 0.0]
  arclength: 19.920147978814878
  newton_iterations: 6
- parameter: 9.5526889310387
  frequency_hz: 9.55268893104
  initial_state: [0.5866770352943946, -1.1347009858705814, 83.77956882742346, 1.2748391123833651]
  metrics:
    stroke_amplitude_deg: 92.07776648254533
    mean_lift_N: 0.05395842127163839
    mean_lift_gf: 5.502227699738278
    mean_drag_N: 0.02942244350992483
    lift_to_drag: 1.83392046460849
    lift_coefficient: 1.3231557905154234
    aero_power_W: 0.21798545566702165
    damping_power_W: 0.0020363457710997697
    input_power_W: 0.2200126912359479
    rotation_amplitude_deg: 68.68042979999822
    alpha_midstroke_deg: 24.74771472813785
    flip_phase_deg: -18.037024058881634
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1560819935914798, 0.12854553036234237]
    - [0.1560819935914798, -0.12854553036234237]
    - [0.0015597583421388813, 0.0]
    - [1.0686117121709248e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.140762118010778e-05}
  stable: true
  collocation_multipliers:
  - [0.1560819935914798, 0.12854553036234237]
  - [0.1560819935914798, -0.12854553036234237]
  - [0.0015597583421388813, 0.0]
  - [1.0686117121709248e-09, 0.0]
  arclength: 20.07281310801943
  newton_iterations: 4
- parameter: 9.571024209437203
  frequency_hz: 9.57102420944
  initial_state: [0.5763402734485412, -1.1351876403922814, 84.14212928465663, 6.184269338160561]
  metrics:
    stroke_amplitude_deg: 92.11990382320361
    mean_lift_N: 0.05419527158609547
    mean_lift_gf: 5.526379710308359
    mean_drag_N: 0.029535576356595847
    lift_to_drag: 1.8349149829267728
    lift_coefficient: 1.3226659909337941
    aero_power_W: 0.2194062427196221
    damping_power_W: 0.002045068752935671
    input_power_W: 0.22146209847040943
    rotation_amplitude_deg: 68.68884317548684
    alpha_midstroke_deg: 24.719524594570846
    flip_phase_deg: -18.06716222077568
    flip_duration: 0.132
    floquet_multipliers:
    - [0.19287858370280425, 0.10458823371211735]
    - [0.19287858370280425, -0.10458823371211735]
    - [0.0027901673431005598, 0.0]
    - [4.5715050159182133e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.870809915623932e-05}
  stable: true
  collocation_multipliers:
  - [0.19287858370280425, 0.10458823371211735]
  - [0.19287858370280425, -0.10458823371211735]
  - [0.0027901673431005598, 0.0]
  - [4.5715050159182133e-10, 0.0]
  arclength: 20.27127777598535
  newton_iterations: 4
- parameter: 9.594537347580465
  frequency_hz: 9.59453734758
  initial_state: [0.5624568252873913, -1.1368618274618496, 84.61627740688212, 11.781811516018069]
  metrics:
    stroke_amplitude_deg: 92.15753042629767
    mean_lift_N: 0.054488258270846454
    mean_lift_gf: 5.5562560375710826
    mean_drag_N: 0.02968401465419379
    lift_to_drag: 1.8356094654180577
    lift_coefficient: 1.3222262195195769
    aero_power_W: 0.22122261024674525
    damping_power_W: 0.0020569056897640136
    input_power_W: 0.22329250240255116
    rotation_amplitude_deg: 68.7016333755021
    alpha_midstroke_deg: 24.746761242814973
    flip_phase_deg: -18.100661158181005
    flip_duration: 0.132
    floquet_multipliers:
    - [0.11838978852034548, 0.13819682827773835]
    - [0.11838978852034548, -0.13819682827773835]
    - [0.0001440090375916185, 0.0]
    - [1.4160724999431636e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.815898833220996e-05}
  stable: true
  collocation_multipliers:
  - [0.11838978852034548, 0.13819682827773835]
  - [0.11838978852034548, -0.13819682827773835]
  - [0.0001440090375916185, 0.0]
  - [1.4160724999431636e-08, 0.0]
  arclength: 20.529281844341046
  newton_iterations: 5
- parameter: 9.609371592043283
  frequency_hz: 9.60937159204
  initial_state: [0.5531996753562171, -1.1385654845441417, 84.93909395058479, 13.344912930995504]
  metrics:
    stroke_amplitude_deg: 92.16808778060657
    mean_lift_N: 0.05466550429389124
    mean_lift_gf: 5.5743301019095455
    mean_drag_N: 0.029782054233615386
    lift_to_drag: 1.8355182575750462
    lift_coefficient: 1.3221319490903218
    aero_power_W: 0.2223745947017647
    damping_power_W: 0.0020652946032477986
    input_power_W: 0.22442534823789848
    rotation_amplitude_deg: 68.71432458203714
    alpha_midstroke_deg: 24.731040641181572
    flip_phase_deg: -18.116997045310058
    flip_duration: 0.132
    floquet_multipliers:
    - [0.3730190486743329, 0.0]
    - [0.16897826592569642, 0.0]
    - [0.006655421362540591, 0.0]
    - [1.545969548943643e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.479244536414747e-05}
  stable: true
  collocation_multipliers:
  - [0.3730190486743329, 0.0]
  - [0.16897826592569642, 0.0]
  - [0.006655421362540591, 0.0]
  - [1.545969548943643e-10, 0.0]
  arclength: 20.696984488772248
  newton_iterations: 5
- parameter: 9.628240403117134
  frequency_hz: 9.62824040312
  initial_state: [0.5414658898190151, -1.1405227412652557, 85.39214618145449, 11.573057856019386]
  metrics:
    stroke_amplitude_deg: 92.1834448376228
    mean_lift_N: 0.054889170551932764
    mean_lift_gf: 5.59713771287165
    mean_drag_N: 0.02990318507411741
    lift_to_drag: 1.8355626805601348
    lift_coefficient: 1.3219027971061013
    aero_power_W: 0.22382356728745853
    damping_power_W: 0.0020758143391368753
    input_power_W: 0.22585971563920132
    rotation_amplitude_deg: 68.72901169134107
    alpha_midstroke_deg: 24.76506950989942
    flip_phase_deg: -18.142367554493514
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1306466038224679, 0.13386854600823683]
    - [0.1306466038224679, -0.13386854600823683]
    - [0.00038522100417287634, 0.0]
    - [4.998166235530707e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017562223206483795}
  stable: true
  collocation_multipliers:
  - [0.1306466038224679, 0.13386854600823683]
  - [0.1306466038224679, -0.13386854600823683]
  - [0.00038522100417287634, 0.0]
  - [4.998166235530707e-09, 0.0]
  arclength: 20.914997926532813
  newton_iterations: 5
- parameter: 9.656442666481986
  frequency_hz: 9.65644266648
  initial_state: [0.5255575478922074, -1.142117319838974, 86.09316486201044, 5.102300635990305]
  metrics:
    stroke_amplitude_deg: 92.23428947703026
    mean_lift_N: 0.05523707586623032
    mean_lift_gf: 5.63261418182869
    mean_drag_N: 0.03005983696919661
    lift_to_drag: 1.8375707068150011
    lift_coefficient: 1.3210647529138793
    aero_power_W: 0.22586761015935786
    damping_power_W: 0.002087667608959061
    input_power_W: 0.2279793247463206
    rotation_amplitude_deg: 68.74006284333092
    alpha_midstroke_deg: 24.746224859624714
    flip_phase_deg: -18.18795200336889
    flip_duration: 0.132
    floquet_multipliers:
    - [0.15892268509390473, 0.12172495299203004]
    - [0.15892268509390473, -0.12172495299203004]
    - [0.002558519769168343, 0.0]
    - [6.59140103674383e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001054787666839505}
  stable: true
  collocation_multipliers:
  - [0.15892268509390473, 0.12172495299203004]
  - [0.15892268509390473, -0.12172495299203004]
  - [0.002558519769168343, 0.0]
  - [6.59140103674383e-10, 0.0]
  arclength: 21.198415395621545
  newton_iterations: 5
- parameter: 9.67155694580224
  frequency_hz: 9.6715569458
  initial_state: [0.5158177689887677, -1.1423857281965153, 86.49480310906081, -1.3470691234800747]
  metrics:
    stroke_amplitude_deg: 92.23496945703587
    mean_lift_N: 0.055406227338472405
    mean_lift_gf: 5.649862831698123
    mean_drag_N: 0.030156533795348453
    lift_to_drag: 1.8372876576093315
    lift_coefficient: 1.3209523374362202
    aero_power_W: 0.2269958431110897
    damping_power_W: 0.0020962232672074774
    input_power_W: 0.2290858624737816
    rotation_amplitude_deg: 68.74953974179425
    alpha_midstroke_deg: 24.73547624517447
    flip_phase_deg: -18.2053058657437
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2071176856372996, 0.0819398538481859]
    - [0.2071176856372996, -0.0819398538481859]
    - [0.00223092040373608, 0.0]
    - [6.254930649769737e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7081132150983963e-05}
  stable: true
  collocation_multipliers:
  - [0.2071176856372996, 0.0819398538481859]
  - [0.2071176856372996, -0.0819398538481859]
  - [0.00223092040373608, 0.0]
  - [6.254930649769737e-10, 0.0]
  arclength: 21.382636750529223
  newton_iterations: 4
- parameter: 9.693112021571416
  frequency_hz: 9.69311202157
  initial_state: [0.5027782330162294, -1.1415178796982781, 87.0340361840522, -9.16813361457708]
  metrics:
    stroke_amplitude_deg: 92.24969103903004
    mean_lift_N: 0.05565456865994572
    mean_lift_gf: 5.675186598883994
    mean_drag_N: 0.030279342722932853
    lift_to_drag: 1.8380375416073438
    lift_coefficient: 1.320556806656104
    aero_power_W: 0.22853416598034035
    damping_power_W: 0.002106331557186327
    input_power_W: 0.2306468673597369
    rotation_amplitude_deg: 68.76141713203285
    alpha_midstroke_deg: 24.73863808517977
    flip_phase_deg: -18.233677067074765
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19819638318893928, 0.09103956725571141]
    - [0.19819638318893928, -0.09103956725571141]
    - [0.0020580785338541047, 0.0]
    - [7.083668181627154e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.761720669850876e-05}
  stable: true
  collocation_multipliers:
  - [0.19819638318893928, 0.09103956725571141]
  - [0.19819638318893928, -0.09103956725571141]
  - [0.0020580785338541047, 0.0]
  - [7.083668181627154e-10, 0.0]
  arclength: 21.622124511909202
  newton_iterations: 5
- parameter: 9.72095976290461
  frequency_hz: 9.7209597629
  initial_state: [0.48538011749480503, -1.1387805463182625, 87.65468654172817, -14.766447248885598]
  metrics:
    stroke_amplitude_deg: 92.25477357827833
    mean_lift_N: 0.055963229480381814
    mean_lift_gf: 5.7066612431749695
    mean_drag_N: 0.030440136511045737
    lift_to_drag: 1.838468413572146
    lift_coefficient: 1.3201380658873259
    aero_power_W: 0.23050670891346794
    damping_power_W: 0.0021203293987402108
    input_power_W: 0.23262355345220373
    rotation_amplitude_deg: 68.77849406349254
    alpha_midstroke_deg: 24.74597593892745
    flip_phase_deg: -18.269734736261043
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1931837023374362, 0.09211778826716928]
    - [0.1931837023374362, -0.09211778826716928]
    - [0.002461744125072863, 0.0]
    - [6.094681732650005e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4980684254494374e-05}
  stable: true
  collocation_multipliers:
  - [0.1931837023374362, 0.09211778826716928]
  - [0.1931837023374362, -0.09211778826716928]
  - [0.002461744125072863, 0.0]
  - [6.094681732650005e-10, 0.0]
  arclength: 21.933458601703176
  newton_iterations: 5
- parameter: 9.738876609073253
  frequency_hz: 9.73887660907
  initial_state: [0.4744736591493131, -1.1368826614788665, 87.9947030842156, -14.042811222335596]
  metrics:
    stroke_amplitude_deg: 92.2617911763129
    mean_lift_N: 0.05616220728250412
    mean_lift_gf: 5.726951332259652
    mean_drag_N: 0.030537537215580925
    lift_to_drag: 1.8391203876732052
    lift_coefficient: 1.319760873694997
    aero_power_W: 0.2317365469980015
    damping_power_W: 0.0021284503592570274
    input_power_W: 0.2338787347562051
    rotation_amplitude_deg: 68.7864145247696
    alpha_midstroke_deg: 24.737855925614557
    flip_phase_deg: -18.294570590945927
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.28654187564652633, 0.0]
    - [0.1921368523106274, 0.0]
    - [0.004703670089339278, 0.0]
    - [2.6859177574685543e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8737272377043246e-05}
  stable: true
  collocation_multipliers:
  - [0.28654187564652633, 0.0]
  - [0.1921368523106274, 0.0]
  - [0.004703670089339278, 0.0]
  - [2.6859177574685543e-10, 0.0]
  arclength: 22.13582576006926
  newton_iterations: 4
- parameter: 9.762626682108078
  frequency_hz: 9.76262668211
  initial_state: [0.4597128685840449, -1.1348340609493055, 88.37958622824608, -8.239499280040954]
  metrics:
    stroke_amplitude_deg: 92.26152448480546
    mean_lift_N: 0.05641743121012077
    mean_lift_gf: 5.7529769299527125
    mean_drag_N: 0.030666012521992227
    lift_to_drag: 1.8397380869019353
    lift_coefficient: 1.3193233885290947
    aero_power_W: 0.23334443275580932
    damping_power_W: 0.002139540500928124
    input_power_W: 0.23550948132675129
    rotation_amplitude_deg: 68.79763292412619
    alpha_midstroke_deg: 24.72087647333266
    flip_phase_deg: -18.32618440266267
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.37115977442851456, 0.0]
    - [0.16377230552451108, 0.0]
    - [0.003773872572446734, 0.0]
    - [3.028586920289273e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010831016174014866}
  stable: true
  collocation_multipliers:
  - [0.37115977442851456, 0.0]
  - [0.16377230552451108, 0.0]
  - [0.003773872572446734, 0.0]
  - [3.028586920289273e-10, 0.0]
  arclength: 22.398903065945166
  newton_iterations: 5
- parameter: 9.77553960123622
  frequency_hz: 9.77553960124
  initial_state: [0.4506593844421407, -1.1341718362173399, 88.54803490107865, -2.2129964478460398]
  metrics:
    stroke_amplitude_deg: 92.23776787332956
    mean_lift_N: 0.05653902570275589
    mean_lift_gf: 5.765376117507598
    mean_drag_N: 0.03074457878475287
    lift_to_drag: 1.8389917161849436
    lift_coefficient: 1.3193555352155644
    aero_power_W: 0.23424285082053556
    damping_power_W: 0.0021477758896916535
    input_power_W: 0.23635955675228135
    rotation_amplitude_deg: 68.81085138107464
    alpha_midstroke_deg: 24.75907118616684
    flip_phase_deg: -18.338778336878327
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.41098311353529493, 0.0]
    - [0.15295527148795837, 0.0]
    - [0.008530668170509828, 0.0]
    - [1.343934631054999e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013145209092784197}
  stable: true
  collocation_multipliers:
  - [0.41098311353529493, 0.0]
  - [0.15295527148795837, 0.0]
  - [0.008530668170509828, 0.0]
  - [1.343934631054999e-10, 0.0]
  arclength: 22.569903314764506
  newton_iterations: 4
- parameter: 9.797704791353706
  frequency_hz: 9.79770479135
  initial_state: [0.4375785350482401, -1.1344263643246373, 88.88590271106415, 5.3739870787761]
  metrics:
    stroke_amplitude_deg: 92.24701911232079
    mean_lift_N: 0.05678021878450132
    mean_lift_gf: 5.7899709670989905
    mean_drag_N: 0.030851775157840634
    lift_to_drag: 1.8404198297831578
    lift_coefficient: 1.3187311069613727
    aero_power_W: 0.2356616872958391
    damping_power_W: 0.0021561412185586333
    input_power_W: 0.23785168300754236
    rotation_amplitude_deg: 68.81124031031366
    alpha_midstroke_deg: 24.728246729469387
    flip_phase_deg: -18.371828789403818
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.33930178859714233, 0.0]
    - [0.1730289083388881, 0.0]
    - [0.0013260401182634742, 0.0]
    - [9.227772851912461e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014233446960114712}
  stable: true
  collocation_multipliers:
  - [0.33930178859714233, 0.0]
  - [0.1730289083388881, 0.0]
  - [0.0013260401182634742, 0.0]
  - [9.227772851912461e-10, 0.0]
  arclength: 22.792203638229648
  newton_iterations: 5
- parameter: 9.822036935788857
  frequency_hz: 9.82203693579
  initial_state: [0.42133581876403053, -1.13672911626709, 89.23204257099707, 15.212308543675315]
  metrics:
    stroke_amplitude_deg: 92.21083054231889
    mean_lift_N: 0.0570104542870071
    mean_lift_gf: 5.8134484545698175
    mean_drag_N: 0.030983556760584348
    lift_to_drag: 1.840022910459809
    lift_coefficient: 1.3185605545959598
    aero_power_W: 0.23724257516254688
    damping_power_W: 0.002169191706494214
    input_power_W: 0.23940310852902336
    rotation_amplitude_deg: 68.83121548777666
    alpha_midstroke_deg: 24.730646128656897
    flip_phase_deg: -18.39898115549031
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.5772669398737362, 0.0]
    - [0.13393816773648745, 0.0]
    - [0.008964386549456154, 0.0]
    - [1.072307342635732e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.61663642169619e-05}
  stable: true
  collocation_multipliers:
  - [0.5772669398737362, 0.0]
  - [0.13393816773648745, 0.0]
  - [0.008964386549456154, 0.0]
  - [1.072307342635732e-10, 0.0]
  arclength: 23.08119405873433
  newton_iterations: 5
- parameter: 9.838988197121976
  frequency_hz: 9.83898819712
  initial_state: [0.4103221822616961, -1.139111506279606, 89.52647075053652, 17.849357784952055]
  metrics:
    stroke_amplitude_deg: 92.18963230990899
    mean_lift_N: 0.05717152102854724
    mean_lift_gf: 5.8298726913418175
    mean_drag_N: 0.031069813291997837
    lift_to_drag: 1.8400986350076332
    lift_coefficient: 1.3183395253677914
    aero_power_W: 0.23830557105845676
    damping_power_W: 0.0021773864926767574
    input_power_W: 0.24046880530629208
    rotation_amplitude_deg: 68.83887941786675
    alpha_midstroke_deg: 24.746178139541115
    flip_phase_deg: -18.419638683639867
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.3000594607829734, 0.0]
    - [0.18048113683422917, 0.0]
    - [0.002731127563054784, 0.0]
    - [5.068596132875591e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.8852726545588915e-05}
  stable: true
  collocation_multipliers:
  - [0.3000594607829734, 0.0]
  - [0.18048113683422917, 0.0]
  - [0.002731127563054784, 0.0]
  - [5.068596132875591e-10, 0.0]
  arclength: 23.269037832062374
  newton_iterations: 5
- parameter: 9.860390922355545
  frequency_hz: 9.86039092236
  initial_state: [0.39671518291703656, -1.1419181682719484, 89.96292234143816, 15.482503042879037]
  metrics:
    stroke_amplitude_deg: 92.16826804752924
    mean_lift_N: 0.05737645260377282
    mean_lift_gf: 5.850769896322681
    mean_drag_N: 0.03117348885274944
    lift_to_drag: 1.840552813154641
    lift_coefficient: 1.3179385008899867
    aero_power_W: 0.2396181029842573
    damping_power_W: 0.0021871015544463
    input_power_W: 0.24180304277072961
    rotation_amplitude_deg: 68.84744325564382
    alpha_midstroke_deg: 24.754958186451265
    flip_phase_deg: -18.448284259436363
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.29491172004966715, 0.0]
    - [0.1817329822327662, 0.0]
    - [0.0021068221375409577, 0.0]
    - [6.685115781851714e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.940201699699544e-06}
  stable: true
  collocation_multipliers:
  - [0.29491172004966715, 0.0]
  - [0.1817329822327662, 0.0]
  - [0.0021068221375409577, 0.0]
  - [6.685115781851714e-10, 0.0]
  arclength: 23.51323473738883
  newton_iterations: 5
- parameter: 9.888893300286822
  frequency_hz: 9.88889330029
  initial_state: [0.37843665183614855, -1.1442322806836438, 90.61503391609575, 4.273930087618531]
  metrics:
    stroke_amplitude_deg: 92.13181140625746
    mean_lift_N: 0.05763997529485737
    mean_lift_gf: 5.87764173238133
    mean_drag_N: 0.031307393199708634
    lift_to_drag: 1.8410978814867858
    lift_coefficient: 1.3174124259390099
    aero_power_W: 0.24131716697688382
    damping_power_W: 0.0021999515788714208
    input_power_W: 0.24353000837641264
    rotation_amplitude_deg: 68.86173002908323
    alpha_midstroke_deg: 24.71606871208921
    flip_phase_deg: -18.48631245319677
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2513639855160462, 0.0]
    - [0.20424754684278737, 0.0]
    - [0.0015890731524547117, 0.0]
    - [9.009956947465788e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.29290855912752e-05}
  stable: true
  collocation_multipliers:
  - [0.2513639855160462, 0.0]
  - [0.20424754684278737, 0.0]
  - [0.0015890731524547117, 0.0]
  - [9.009956947465788e-10, 0.0]
  arclength: 23.830690714313228
  newton_iterations: 6
- parameter: 9.915350655559122
  frequency_hz: 9.91535065556
  initial_state: [0.36043921220201947, -1.1434047188857381, 91.23326892755543, -11.245792570155404]
  metrics:
    stroke_amplitude_deg: 92.0688707621853
    mean_lift_N: 0.05785919555467174
    mean_lift_gf: 5.899995977695925
    mean_drag_N: 0.03143312872703862
    lift_to_drag: 1.8407074923121334
    lift_coefficient: 1.3171740746381515
    aero_power_W: 0.2428563348808829
    damping_power_W: 0.002213735566369483
    input_power_W: 0.24504332605920331
    rotation_amplitude_deg: 68.88138791043772
    alpha_midstroke_deg: 24.76683790505865
    flip_phase_deg: -18.51915559668054
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.5794552703188777, 0.0]
    - [0.13450105491473957, 0.0]
    - [0.0013931992179828773, 0.0]
    - [7.363516469436025e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010914146685475663}
  stable: true
  collocation_multipliers:
  - [0.5794552703188777, 0.0]
  - [0.13450105491473957, 0.0]
  - [0.0013931992179828773, 0.0]
  - [7.363516469436025e-10, 0.0]
  arclength: 24.148146691237624
  newton_iterations: 6
- parameter: 9.929631349582111
  frequency_hz: 9.92963134958
  initial_state: [0.35134293249950466, -1.141945122484982, 91.5253281049915, -16.57770230769516]
  metrics:
    stroke_amplitude_deg: 92.0480977789703
    mean_lift_N: 0.05798605443530193
    mean_lift_gf: 5.912931983429808
    mean_drag_N: 0.03149320384187506
    lift_to_drag: 1.8412243710244731
    lift_coefficient: 1.3168619341951089
    aero_power_W: 0.2436476198318962
    damping_power_W: 0.00221943902334429
    input_power_W: 0.24586731394435948
    rotation_amplitude_deg: 68.88149949295003
    alpha_midstroke_deg: 24.76766070753596
    flip_phase_deg: -18.53943162039623
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.12108376848365536, 0.11572421962411064]
    - [0.12108376848365536, -0.11572421962411064]
    - [3.409957342339956e-07, 1.6347338616924891e-06]
    - [3.409957342339956e-07, -1.6347338616924891e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0375072428314537e-06}
  stable: true
  collocation_multipliers:
  - [0.12108376848365536, 0.11572421962411064]
  - [0.12108376848365536, -0.11572421962411064]
  - [3.409957342339956e-07, 1.6347338616924891e-06]
  - [3.409957342339956e-07, -1.6347338616924891e-06]
  arclength: 24.30687467969982
  newton_iterations: 5
- parameter: 9.94816290105639
  frequency_hz: 9.94816290106
  initial_state: [0.3392799179548987, -1.1392445961471527, 91.8509512405327, -20.2340716248679]
  metrics:
    stroke_amplitude_deg: 92.012929508473
    mean_lift_N: 0.058142842861771724
    mean_lift_gf: 5.928919953477663
    mean_drag_N: 0.03157060674481581
    lift_to_drag: 1.8416764470742815
    lift_coefficient: 1.31651357392774
    aero_power_W: 0.24466164609968186
    damping_power_W: 0.0022275124645697347
    input_power_W: 0.24690566778421905
    rotation_amplitude_deg: 68.88903693415321
    alpha_midstroke_deg: 24.44228214152692
    flip_phase_deg: -18.565359083473897
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1858352128385387, 0.07606534575195463]
    - [0.1858352128385387, -0.07606534575195463]
    - [0.00019155451507305173, 0.0]
    - [9.303924073650521e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.686448357225634e-05}
  stable: true
  collocation_multipliers:
  - [0.1858352128385387, 0.07606534575195463]
  - [0.1858352128385387, -0.07606534575195463]
  - [0.00019155451507305173, 0.0]
  - [9.303924073650521e-09, 0.0]
  arclength: 24.513221064700677
  newton_iterations: 5
- parameter: 9.97043391190939
  frequency_hz: 9.97043391191
  initial_state: [0.32430898400235203, -1.135652048612088, 92.13541527532132, -17.229030189748688]
  metrics:
    stroke_amplitude_deg: 91.95657120390618
    mean_lift_N: 0.05831650185375374
    mean_lift_gf: 5.946628242443009
    mean_drag_N: 0.03166463079648417
    lift_to_drag: 1.8416921463119924
    lift_coefficient: 1.3161651250224986
    aero_power_W: 0.24585286495286812
    damping_power_W: 0.002238041419998806
    input_power_W: 0.24810285973132476
    rotation_amplitude_deg: 68.89754094049043
    alpha_midstroke_deg: 24.44352224288787
    flip_phase_deg: -18.597153707932748
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.6002864719481626, 0.0]
    - [0.13374219644690108, 0.0]
    - [8.447886133232494e-05, 0.0]
    - [1.2272261512118874e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.817904344502902e-05}
  stable: true
  collocation_multipliers:
  - [0.6002864719481626, 0.0]
  - [0.13374219644690108, 0.0]
  - [8.447886133232494e-05, 0.0]
  - [1.2272261512118874e-08, 0.0]
  arclength: 24.78147136520179
  newton_iterations: 5
- parameter: 9.984779792248679
  frequency_hz: 9.98477979225
  initial_state: [0.31457938438261607, -1.1339136554703586, 92.26813201136912, -11.357834424944926]
  metrics:
    stroke_amplitude_deg: 91.91660015033806
    mean_lift_N: 0.05842383967073761
    mean_lift_gf: 5.957573653667421
    mean_drag_N: 0.03172475821290945
    lift_to_drag: 1.8415850257595896
    lift_coefficient: 1.3159451272674618
    aero_power_W: 0.24660612592666692
    damping_power_W: 0.002245121709516974
    input_power_W: 0.24885260392170278
    rotation_amplitude_deg: 68.90924475704662
    alpha_midstroke_deg: 24.48672284349518
    flip_phase_deg: -18.618566485956748
    flip_duration: 0.133
    floquet_multipliers:
    - [0.09581167811289797, 0.10958869462419225]
    - [0.09581167811289797, -0.10958869462419225]
    - [1.2215342183965424e-05, 0.0]
    - [2.8426855829410546e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.450156026130259e-06}
  stable: true
  collocation_multipliers:
  - [0.09581167811289797, 0.10958869462419225]
  - [0.09581167811289797, -0.10958869462419225]
  - [1.2215342183965424e-05, 0.0]
  - [2.8426855829410546e-07, 0.0]
  arclength: 24.95583406052751
  newton_iterations: 5
- parameter: 10.006632141345737
  frequency_hz: 10.0066321413
  initial_state: [0.29993089856669936, -1.1328166263616664, 92.45478029568434, -0.7360251344434031]
  metrics:
    stroke_amplitude_deg: 91.8560079972316
    mean_lift_N: 0.05858510869765502
    mean_lift_gf: 5.974018517807306
    mean_drag_N: 0.031809955494688805
    lift_to_drag: 1.84172243521173
    lift_coefficient: 1.315554386445257
    aero_power_W: 0.24771306942116494
    damping_power_W: 0.0022552785549215704
    input_power_W: 0.24997159799643973
    rotation_amplitude_deg: 68.91887128172559
    alpha_midstroke_deg: 24.475872152582713
    flip_phase_deg: -18.652848535423416
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.07749802988202781, 0.09679511505830492]
    - [0.07749802988202781, -0.09679511505830492]
    - [2.8082540422237122e-05, 0.0]
    - [1.9803724420851114e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3001558494088626e-05}
  stable: true
  collocation_multipliers:
  - [0.07749802988202781, 0.09679511505830492]
  - [0.07749802988202781, -0.09679511505830492]
  - [2.8082540422237122e-05, 0.0]
  - [1.9803724420851114e-07, 0.0]
  arclength: 25.182505564450953
  newton_iterations: 6
- parameter: 10.018215176715414
  frequency_hz: 10.0182151767
  initial_state: [0.29235517245248294, -1.13300932330272, 92.55886770930309, 4.870413235857338]
  metrics:
    stroke_amplitude_deg: 91.82684617861506
    mean_lift_N: 0.058672186830728855
    mean_lift_gf: 5.9828980162164305
    mean_drag_N: 0.03185196338800775
    lift_to_drag: 1.8420273223351409
    lift_coefficient: 1.3152999347865035
    aero_power_W: 0.24828133580477763
    damping_power_W: 0.0022601443403826253
    input_power_W: 0.2505599488620255
    rotation_amplitude_deg: 68.92328062292383
    alpha_midstroke_deg: 24.508893268442097
    flip_phase_deg: -18.6715296797577
    flip_duration: 0.133
    floquet_multipliers:
    - [0.14432737742623353, 0.10357200461710758]
    - [0.14432737742623353, -0.10357200461710758]
    - [3.085773365161297e-05, 0.0]
    - [7.365313635524569e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.370977264767413e-05}
  stable: true
  collocation_multipliers:
  - [0.14432737742623353, 0.10357200461710758]
  - [0.14432737742623353, -0.10357200461710758]
  - [3.085773365161297e-05, 0.0]
  - [7.365313635524569e-08, 0.0]
  arclength: 25.295841316412673
  newton_iterations: 5
- parameter: 10.029995055793133
  frequency_hz: 10.0299950558
  initial_state: [0.28426752379398706, -1.1338370379029252, 92.65163676112365, 11.381057908540244]
  metrics:
    stroke_amplitude_deg: 91.78716383789391
    mean_lift_N: 0.058750807814765674
    mean_lift_gf: 5.990915125426692
    mean_drag_N: 0.0318955913293994
    lift_to_drag: 1.841972679171268
    lift_coefficient: 1.315106954644221
    aero_power_W: 0.2488474817891118
    damping_power_W: 0.0022658019885446893
    input_power_W: 0.2511299717289868
    rotation_amplitude_deg: 68.92830531612974
    alpha_midstroke_deg: 24.501035757173202
    flip_phase_deg: -18.691774371282076
    flip_duration: 0.133
    floquet_multipliers:
    - [0.4705396971996776, 0.0]
    - [0.14358502267508216, 0.0]
    - [0.0007729485221744495, 0.0]
    - [1.7356544589060647e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.645145227161403e-05}
  stable: true
  collocation_multipliers:
  - [0.4705396971996776, 0.0]
  - [0.14358502267508216, 0.0]
  - [0.0007729485221744495, 0.0]
  - [1.7356544589060647e-09, 0.0]
  arclength: 25.44317779396291
  newton_iterations: 4
- parameter: 10.045212562334047
  frequency_hz: 10.0452125623
  initial_state: [0.2739362148216624, -1.1358806019521421, 92.78045160084032, 19.32727061292689]
  metrics:
    stroke_amplitude_deg: 91.73609806136861
    mean_lift_N: 0.058850872439923325
    mean_lift_gf: 6.001118877488574
    mean_drag_N: 0.03194950059347789
    lift_to_drag: 1.8419966305181317
    lift_coefficient: 1.3148211666427978
    aero_power_W: 0.2495640431445643
    damping_power_W: 0.002273043492851147
    input_power_W: 0.25185330737163597
    rotation_amplitude_deg: 68.93286314312995
    alpha_midstroke_deg: 24.501640842645926
    flip_phase_deg: -18.719810900577016
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.368779544429355, 0.0]
    - [0.15742238568485195, 0.0]
    - [0.0011225308196006728, 0.0]
    - [1.2902738221001584e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.440548424721652e-05}
  stable: true
  collocation_multipliers:
  - [0.368779544429355, 0.0]
  - [0.15742238568485195, 0.0]
  - [0.0011225308196006728, 0.0]
  - [1.2902738221001584e-09, 0.0]
  arclength: 25.63471521477822
  newton_iterations: 5
- parameter: 10.064283778505306
  frequency_hz: 10.0642837785
  initial_state: [0.26063145254412584, -1.1398130090915854, 93.00221567400575, 24.396643831197018]
  metrics:
    stroke_amplitude_deg: 91.66183085203873
    mean_lift_N: 0.05896363293020412
    mean_lift_gf: 6.012617247500841
    mean_drag_N: 0.03201644206204571
    lift_to_drag: 1.841667253842153
    lift_coefficient: 1.314480058834762
    aero_power_W: 0.2504474413745085
    damping_power_W: 0.0022833214747079982
    input_power_W: 0.25271937463178773
    rotation_amplitude_deg: 68.94735287661922
    alpha_midstroke_deg: 24.474252431566104
    flip_phase_deg: -18.75984213349745
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1768752857123171, 0.07976292748257721]
    - [0.1768752857123171, -0.07976292748257721]
    - [0.0014007530874043355, 0.0]
    - [1.7247556508627692e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.506270025926444e-05}
  stable: true
  collocation_multipliers:
  - [0.1768752857123171, 0.07976292748257721]
  - [0.1768752857123171, -0.07976292748257721]
  - [0.0014007530874043355, 0.0]
  - [1.7247556508627692e-09, 0.0]
  arclength: 25.883713861838118
  newton_iterations: 5
- parameter: 10.091041833617876
  frequency_hz: 10.0910418336
  initial_state: [0.2424879486580733, -1.1448085305474964, 93.47368165794387, 17.609738782981616]
  metrics:
    stroke_amplitude_deg: 91.56685729490862
    mean_lift_N: 0.05912648202083036
    mean_lift_gf: 6.029223233298869
    mean_drag_N: 0.0321008741163344
    lift_to_drag: 1.8418963236500805
    lift_coefficient: 1.3138505883582667
    aero_power_W: 0.25162779640079314
    damping_power_W: 0.0022960920509495124
    input_power_W: 0.2539190281245367
    rotation_amplitude_deg: 68.95863097409261
    alpha_midstroke_deg: 24.44875054298049
    flip_phase_deg: -18.817946829869456
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1582391135763288, 0.08483256495464257]
    - [0.1582391135763288, -0.08483256495464257]
    - [0.001668810869682294, 0.0]
    - [1.8045369141482474e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.914124845956353e-05}
  stable: true
  collocation_multipliers:
  - [0.1582391135763288, 0.08483256495464257]
  - [0.1582391135763288, -0.08483256495464257]
  - [0.001668810869682294, 0.0]
  - [1.8045369141482474e-09, 0.0]
  arclength: 26.207412103015987
  newton_iterations: 6
- parameter: 10.116773938113193
  frequency_hz: 10.1167739381
  initial_state: [0.22460065450102226, -1.1468237079136556, 94.02989054038187, -1.549736572448355]
  metrics:
    stroke_amplitude_deg: 91.46085751841882
    mean_lift_N: 0.05926129703638712
    mean_lift_gf: 6.042970539010479
    mean_drag_N: 0.03217379271227254
    lift_to_drag: 1.8419120669532436
    lift_coefficient: 1.313194619042565
    aero_power_W: 0.2526959599335285
    damping_power_W: 0.0023092061892461702
    input_power_W: 0.2549984455235877
    rotation_amplitude_deg: 68.97060509234318
    alpha_midstroke_deg: 24.51774326575105
    flip_phase_deg: -18.88760955197069
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.19211004054390524, 0.055633912413248165]
    - [0.19211004054390524, -0.055633912413248165]
    - [0.004365865492487848, 0.0]
    - [5.822775949185045e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6355451591800417e-05}
  stable: true
  collocation_multipliers:
  - [0.19211004054390524, 0.055633912413248165]
  - [0.19211004054390524, -0.055633912413248165]
  - [0.004365865492487848, 0.0]
  - [5.822775949185045e-10, 0.0]
  arclength: 26.531110344193856
  newton_iterations: 6
- parameter: 10.142177269066734
  frequency_hz: 10.1421772691
  initial_state: [0.2069283246487917, -1.1442661507507306, 94.53361056499698, -20.586476003945542]
  metrics:
    stroke_amplitude_deg: 91.35295385197344
    mean_lift_N: 0.05938618328153632
    mean_lift_gf: 6.0557053919061365
    mean_drag_N: 0.0322399156389134
    lift_to_drag: 1.8420080234284955
    lift_coefficient: 1.3124730731381598
    aero_power_W: 0.25370433719149177
    damping_power_W: 0.002322265500208242
    input_power_W: 0.2560170501479047
    rotation_amplitude_deg: 68.98254896106657
    alpha_midstroke_deg: 24.49019323451123
    flip_phase_deg: -18.96169397974658
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.17926406237667739, 0.06358673247125823]
    - [0.17926406237667739, -0.06358673247125823]
    - [0.004410648607907491, 0.0]
    - [6.782506019139694e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.731213913206168e-05}
  stable: true
  collocation_multipliers:
  - [0.17926406237667739, 0.06358673247125823]
  - [0.17926406237667739, -0.06358673247125823]
  - [0.004410648607907491, 0.0]
  - [6.782506019139694e-10, 0.0]
  arclength: 26.854808585371725
  newton_iterations: 6
- parameter: 10.167185006517352
  frequency_hz: 10.1671850065
  initial_state: [0.1893999037250109, -1.1384187261735759, 94.85426646307181, -28.14724105451747]
  metrics:
    stroke_amplitude_deg: 91.23738787457596
    mean_lift_N: 0.059494072985462686
    mean_lift_gf: 6.066707079936847
    mean_drag_N: 0.03229619796288602
    lift_to_drag: 1.842138602625355
    lift_coefficient: 1.3117139422713169
    aero_power_W: 0.2546260634408359
    damping_power_W: 0.0023351063181461327
    input_power_W: 0.2569545876007922
    rotation_amplitude_deg: 68.99334478066062
    alpha_midstroke_deg: 24.47766819471434
    flip_phase_deg: -19.044356744448372
    flip_duration: 0.132
    floquet_multipliers:
    - [0.151846078059998, 0.07435318437566077]
    - [0.151846078059998, -0.07435318437566077]
    - [0.0004080605928996853, 0.0]
    - [9.725343947108505e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.561603686965249e-05}
  stable: true
  collocation_multipliers:
  - [0.151846078059998, 0.07435318437566077]
  - [0.151846078059998, -0.07435318437566077]
  - [0.0004080605928996853, 0.0]
  - [9.725343947108505e-09, 0.0]
  arclength: 27.178506826549594
  newton_iterations: 6
- parameter: 10.193620149397434
  frequency_hz: 10.1936201494
  initial_state: [0.17113622249243812, -1.1328674227596738, 94.97827659845994, -19.104905807353564]
  metrics:
    stroke_amplitude_deg: 91.11294710047525
    mean_lift_N: 0.05960714785948064
    mean_lift_gf: 6.078237508168502
    mean_drag_N: 0.032352753447982746
    lift_to_drag: 1.8424134426554428
    lift_coefficient: 1.3109732550657864
    aero_power_W: 0.25553465467299025
    damping_power_W: 0.0023473664351121686
    input_power_W: 0.25789217328780834
    rotation_amplitude_deg: 69.00278969235723
    alpha_midstroke_deg: 24.47020870331037
    flip_phase_deg: -19.119886652607978
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1909899087792894, 0.0556279000981518]
    - [0.1909899087792894, -0.0556279000981518]
    - [0.00887561963332948, 0.0]
    - [3.3933912988498823e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9365986088262585e-05}
  stable: true
  collocation_multipliers:
  - [0.1909899087792894, 0.0556279000981518]
  - [0.1909899087792894, -0.0556279000981518]
  - [0.00887561963332948, 0.0]
  - [3.3933912988498823e-10, 0.0]
  arclength: 27.502205067727463
  newton_iterations: 6
- parameter: 10.219788344211022
  frequency_hz: 10.2197883442
  initial_state: [0.15317489821892621, -1.1301597573909623, 95.03978638209084, -4.912609039273109]
  metrics:
    stroke_amplitude_deg: 90.98134005567938
    mean_lift_N: 0.0597110423855335
    mean_lift_gf: 6.088831801434078
    mean_drag_N: 0.03240541462117475
    lift_to_drag: 1.842625471192594
    lift_coefficient: 1.3103242017712613
    aero_power_W: 0.256358755557764
    damping_power_W: 0.0023585682952725656
    input_power_W: 0.25874852269046134
    rotation_amplitude_deg: 69.01394055579532
    alpha_midstroke_deg: 24.529166259756206
    flip_phase_deg: -19.185985040057282
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18796488736353884, 0.06344395761871466]
    - [0.18796488736353884, -0.06344395761871466]
    - [0.0020710716742749938, 0.0]
    - [1.4381318899275864e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001205759055177195}
  stable: true
  collocation_multipliers:
  - [0.18796488736353884, 0.06344395761871466]
  - [0.18796488736353884, -0.06344395761871466]
  - [0.0020710716742749938, 0.0]
  - [1.4381318899275864e-09, 0.0]
  arclength: 27.825903308905332
  newton_iterations: 6
- parameter: 10.245063258442995
  frequency_hz: 10.2450632584
  initial_state: [0.13514706360706225, -1.1309577334283965, 95.04464170153895, 12.044617325922816]
  metrics:
    stroke_amplitude_deg: 90.82015251692884
    mean_lift_N: 0.059781313588056814
    mean_lift_gf: 6.095997469885925
    mean_drag_N: 0.03245671454408184
    lift_to_drag: 1.8418781576571293
    lift_coefficient: 1.310039173693722
    aero_power_W: 0.25705127973878605
    damping_power_W: 0.0023700404838064818
    input_power_W: 0.2594261424537259
    rotation_amplitude_deg: 69.02212995083194
    alpha_midstroke_deg: 24.485205866680793
    flip_phase_deg: -19.23907118352059
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.45263530202127883, 0.0]
    - [0.14430190697945638, 0.0]
    - [4.7174186934921065e-06, 0.0]
    - [4.0069198423548444e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.858806937408421e-05}
  stable: true
  collocation_multipliers:
  - [0.45263530202127883, 0.0]
  - [0.14430190697945638, 0.0]
  - [4.7174186934921065e-06, 0.0]
  - [4.0069198423548444e-07, 0.0]
  arclength: 28.1496015500832
  newton_iterations: 6
- parameter: 10.256830215804118
  frequency_hz: 10.2568302158
  initial_state: [0.12657562570747288, -1.1326800213032466, 95.04989259811013, 19.962972861835794]
  metrics:
    stroke_amplitude_deg: 90.73926356273802
    mean_lift_N: 0.059808726952020025
    mean_lift_gf: 6.098792855054481
    mean_drag_N: 0.03248315134057331
    lift_to_drag: 1.841223048987723
    lift_coefficient: 1.309966821124338
    aero_power_W: 0.25735251368036255
    damping_power_W: 0.002375459913530587
    input_power_W: 0.25970978944895196
    rotation_amplitude_deg: 69.02819378406777
    alpha_midstroke_deg: 24.508140402105393
    flip_phase_deg: -19.256935256455186
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.48380359613436213, 0.0]
    - [0.13927371150252385, 0.0]
    - [0.0003453951800033719, 0.0]
    - [5.608181437749006e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.001717178148538e-05}
  stable: true
  collocation_multipliers:
  - [0.48380359613436213, 0.0]
  - [0.13927371150252385, 0.0]
  - [0.0003453951800033719, 0.0]
  - [5.608181437749006e-09, 0.0]
  arclength: 28.311450670672137
  newton_iterations: 4
- parameter: 10.273414515575267
  frequency_hz: 10.2734145156
  initial_state: [0.1150166361439265, -1.1365002731882416, 95.07458843971554, 30.47033502548454]
  metrics:
    stroke_amplitude_deg: 90.63128008715746
    mean_lift_N: 0.05985491012105682
    mean_lift_gf: 6.103502227677833
    mean_drag_N: 0.032515052595128255
    lift_to_drag: 1.8408369460864693
    lift_coefficient: 1.3098648948172296
    aero_power_W: 0.2577473376203797
    damping_power_W: 0.002381662515312336
    input_power_W: 0.26010651377244176
    rotation_amplitude_deg: 69.03665323010661
    alpha_midstroke_deg: 24.499941643770487
    flip_phase_deg: -19.277163742173084
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.14679897029512207, 0.09889001393369808]
    - [0.14679897029512207, -0.09889001393369808]
    - [5.573278359352877e-05, 0.0]
    - [7.98648634417208e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.645059642743286e-05}
  stable: true
  collocation_multipliers:
  - [0.14679897029512207, 0.09889001393369808]
  - [0.14679897029512207, -0.09889001393369808]
  - [5.573278359352877e-05, 0.0]
  - [7.98648634417208e-08, 0.0]
  arclength: 28.521854527437753
  newton_iterations: 5
- parameter: 10.297021630032736
  frequency_hz: 10.29702163
  initial_state: [0.098990302433389, -1.1427751331202476, 95.27398424283285, 33.24267947014634]
  metrics:
    stroke_amplitude_deg: 90.49100119366001
    mean_lift_N: 0.0599298272536562
    mean_lift_gf: 6.111141649151973
    mean_drag_N: 0.03255695070433788
    lift_to_drag: 1.8407690510669097
    lift_coefficient: 1.3095484184639612
    aero_power_W: 0.25828680883842453
    damping_power_W: 0.00238929875451467
    input_power_W: 0.26068648782161696
    rotation_amplitude_deg: 69.03959131456809
    alpha_midstroke_deg: 24.470207793491877
    flip_phase_deg: -19.30449773357657
    flip_duration: 0.133
    floquet_multipliers:
    - [0.46659071893805937, 0.0]
    - [0.14080049950142792, 0.0]
    - [0.00304739114612937, 0.0]
    - [6.96990252617298e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.981882131484095e-05}
  stable: true
  collocation_multipliers:
  - [0.46659071893805937, 0.0]
  - [0.14080049950142792, 0.0]
  - [0.00304739114612937, 0.0]
  - [6.96990252617298e-10, 0.0]
  arclength: 28.795379541233054
  newton_iterations: 5
- parameter: 10.310637592471762
  frequency_hz: 10.3106375925
  initial_state: [0.08937066820518906, -1.1465777860081297, 95.46341769929907, 26.78576353757537]
  metrics:
    stroke_amplitude_deg: 90.39220987029424
    mean_lift_N: 0.05995742328090259
    mean_lift_gf: 6.113955660791666
    mean_drag_N: 0.03258126976683784
    lift_to_drag: 1.8402420688321053
    lift_coefficient: 1.3095511893429754
    aero_power_W: 0.2585485911813785
    damping_power_W: 0.0023941493178040725
    input_power_W: 0.2609442382099326
    rotation_amplitude_deg: 69.04041788182148
    alpha_midstroke_deg: 24.539735607116384
    flip_phase_deg: -19.314413974215604
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.10690085673781048, 0.114730481607964]
    - [0.10690085673781048, -0.114730481607964]
    - [0.0011039677599940629, 0.0]
    - [5.57695772824875e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7395816068062174e-06}
  stable: true
  collocation_multipliers:
  - [0.10690085673781048, 0.114730481607964]
  - [0.10690085673781048, -0.114730481607964]
  - [0.0011039677599940629, 0.0]
  - [5.57695772824875e-09, 0.0]
  arclength: 28.9731708002
  newton_iterations: 4
- parameter: 10.333512367195846
  frequency_hz: 10.3335123672
  initial_state: [0.0738273479350629, -1.1498663385651995, 95.8678230444752, 7.356896625475746]
  metrics:
    stroke_amplitude_deg: 90.24639485139458
    mean_lift_N: 0.060018077391195
    mean_lift_gf: 6.120140658756558
    mean_drag_N: 0.03261668305665409
    lift_to_drag: 1.8401036453322246
    lift_coefficient: 1.3092994927189985
    aero_power_W: 0.2589828781985265
    damping_power_W: 0.0024009621534805065
    input_power_W: 0.2614185371534311
    rotation_amplitude_deg: 69.04451043856544
    alpha_midstroke_deg: 24.49513139839848
    flip_phase_deg: -19.33461540636531
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.44361744719228563, 0.0]
    - [0.14152235647396977, 0.0]
    - [0.004955764729882266, 0.0]
    - [5.056944308165867e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013272509976496575}
  stable: true
  collocation_multipliers:
  - [0.44361744719228563, 0.0]
  - [0.14152235647396977, 0.0]
  - [0.004955764729882266, 0.0]
  - [5.056944308165867e-10, 0.0]
  arclength: 29.204299436857028
  newton_iterations: 6
- parameter: 10.350476327579877
  frequency_hz: 10.3504763276
  initial_state: [0.06115627193233333, -1.1492139655500886, 96.18274048138314, -14.991770057771696]
  metrics:
    stroke_amplitude_deg: 90.09404567305559
    mean_lift_N: 0.06002397133662326
    mean_lift_gf: 6.120741673927719
    mean_drag_N: 0.03264723970782166
    lift_to_drag: 1.838561908259664
    lift_coefficient: 1.3095571185181223
    aero_power_W: 0.2592056524198558
    damping_power_W: 0.002407727482250526
    input_power_W: 0.2615958161424506
    rotation_amplitude_deg: 69.05239225164088
    alpha_midstroke_deg: 24.482694047662452
    flip_phase_deg: -19.337215724436998
    flip_duration: 0.134
    floquet_multipliers:
    - [0.32194622755631763, 0.0]
    - [0.16055691015132456, 0.0]
    - [0.00303550744732296, 0.0]
    - [9.224905552317109e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.714082784183118e-05}
  stable: true
  collocation_multipliers:
  - [0.32194622755631763, 0.0]
  - [0.16055691015132456, 0.0]
  - [0.00303550744732296, 0.0]
  - [9.224905552317109e-10, 0.0]
  arclength: 29.435428073514057
  newton_iterations: 5
- parameter: 10.375766873745583
  frequency_hz: 10.3757668737
  initial_state: [0.04383158131016196, -1.1438157876812844, 96.51646854079056, -35.36782596369721]
  metrics:
    stroke_amplitude_deg: 89.91924566177208
    mean_lift_N: 0.06007328320395387
    mean_lift_gf: 6.125770084988643
    mean_drag_N: 0.03267903618096695
    lift_to_drag: 1.8382819759825715
    lift_coefficient: 1.3093272871935415
    aero_power_W: 0.25957127560711174
    damping_power_W: 0.002414821773153209
    input_power_W: 0.2620050047344703
    rotation_amplitude_deg: 69.05474134108475
    alpha_midstroke_deg: 24.50734494715792
    flip_phase_deg: -19.355057259578377
    flip_duration: 0.134
    floquet_multipliers:
    - [0.45162585760988594, 0.0]
    - [0.1375062897615735, 0.0]
    - [0.012294714535472775, 0.0]
    - [2.1834318654975324e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.216409558480111e-05}
  stable: true
  collocation_multipliers:
  - [0.45162585760988594, 0.0]
  - [0.1375062897615735, 0.0]
  - [0.012294714535472775, 0.0]
  - [2.1834318654975324e-10, 0.0]
  arclength: 29.735895301168195
  newton_iterations: 5
- parameter: 10.390819099099552
  frequency_hz: 10.3908190991
  initial_state: [0.032980576308547005, -1.1385374319376484, 96.57857206188812, -39.581868076212935]
  metrics:
    stroke_amplitude_deg: 89.79268195546852
    mean_lift_N: 0.06008143184576682
    mean_lift_gf: 6.126601015205684
    mean_drag_N: 0.03269881685300024
    lift_to_drag: 1.8374191370858155
    lift_coefficient: 1.309397147766561
    aero_power_W: 0.25972633782837307
    damping_power_W: 0.0024199107808249684
    input_power_W: 0.26214889034241756
    rotation_amplitude_deg: 69.05896247323194
    alpha_midstroke_deg: 24.55041232467709
    flip_phase_deg: -19.359655175152806
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.44477025441289486, 0.0]
    - [0.13969863713566472, 0.0]
    - [0.010058670643194852, 0.0]
    - [2.85865721632399e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0077224496647118e-05}
  stable: true
  collocation_multipliers:
  - [0.44477025441289486, 0.0]
  - [0.13969863713566472, 0.0]
  - [0.010058670643194852, 0.0]
  - [2.85865721632399e-10, 0.0]
  arclength: 29.931198999143383
  newton_iterations: 4
- parameter: 10.411193538260235
  frequency_hz: 10.4111935383
  initial_state: [0.01862069601083893, -1.1319461592696909, 96.50843471855586, -32.288940444486336]
  metrics:
    stroke_amplitude_deg: 89.62798842139165
    mean_lift_N: 0.06009549613600445
    mean_lift_gf: 6.128035173683617
    mean_drag_N: 0.03272070777144584
    lift_to_drag: 1.8366196891513324
    lift_coefficient: 1.3093813706882305
    aero_power_W: 0.25991384468178347
    damping_power_W: 0.0024261362978496652
    input_power_W: 0.26234234433885767
    rotation_amplitude_deg: 69.06074133098505
    alpha_midstroke_deg: 24.494601926365586
    flip_phase_deg: -19.368212626830708
    flip_duration: 0.135
    floquet_multipliers:
    - [0.4750034422787347, 0.0]
    - [0.1382054382433243, 0.0]
    - [0.011939207589824936, 0.0]
    - [2.0054028437428842e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.008683788703681e-06}
  stable: true
  collocation_multipliers:
  - [0.4750034422787347, 0.0]
  - [0.1382054382433243, 0.0]
  - [0.011939207589824936, 0.0]
  - [2.0054028437428842e-10, 0.0]
  arclength: 30.18509380651113
  newton_iterations: 5
- parameter: 10.438869386695488
  frequency_hz: 10.4388693867
  initial_state: [-0.0008558983090610926, -1.1259249973692742, 96.35084026148715, -16.946668450228422]
  metrics:
    stroke_amplitude_deg: 89.39663136516077
    mean_lift_N: 0.060102203896250414
    mean_lift_gf: 6.128719174871176
    mean_drag_N: 0.03274472264070215
    lift_to_drag: 1.8354775685759674
    lift_coefficient: 1.3093439120792365
    aero_power_W: 0.26009117595734915
    damping_power_W: 0.002434395098576132
    input_power_W: 0.26253272317896226
    rotation_amplitude_deg: 69.06515273061589
    alpha_midstroke_deg: 24.563143667678563
    flip_phase_deg: -19.380926799008247
    flip_duration: 0.135
    floquet_multipliers:
    - [0.4431391851141736, 0.0]
    - [0.13980495237241605, 0.0]
    - [0.008219733862753898, 0.0]
    - [3.968391250728282e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7242786919548415e-05}
  stable: true
  collocation_multipliers:
  - [0.4431391851141736, 0.0]
  - [0.13980495237241605, 0.0]
  - [0.008219733862753898, 0.0]
  - [3.968391250728282e-10, 0.0]
  arclength: 30.5151570560892
  newton_iterations: 6
- parameter: 10.466218225251177
  frequency_hz: 10.4662182253
  initial_state: [-0.020101122437334154, -1.1238153297113724, 96.17408812816034, 0.26316092958690074]
  metrics:
    stroke_amplitude_deg: 89.1558272514737
    mean_lift_N: 0.060091861186712794
    mean_lift_gf: 6.1276645120110125
    mean_drag_N: 0.03276170543623528
    lift_to_drag: 1.8342104108002164
    lift_coefficient: 1.3093302055371603
    aero_power_W: 0.2601830733788151
    damping_power_W: 0.002442903467551331
    input_power_W: 0.26262380622092296
    rotation_amplitude_deg: 69.07346358559465
    alpha_midstroke_deg: 24.567250348497577
    flip_phase_deg: -19.39369532783039
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.17909532448196042, 0.0752523257518571]
    - [0.17909532448196042, -0.0752523257518571]
    - [0.00012884173888854037, 0.0]
    - [4.460602786724488e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.265151109799852e-06}
  stable: true
  collocation_multipliers:
  - [0.17909532448196042, 0.0752523257518571]
  - [0.17909532448196042, -0.0752523257518571]
  - [0.00012884173888854037, 0.0]
  - [4.460602786724488e-08, 0.0]
  arclength: 30.845220305667272
  newton_iterations: 6
- parameter: 10.479352638732893
  frequency_hz: 10.4793526387
  initial_state: [-0.029242891802076783, -1.1243245859541942, 96.09250270746783, 8.91045749126861]
  metrics:
    stroke_amplitude_deg: 89.04064116370483
    mean_lift_N: 0.06008431555391953
    mean_lift_gf: 6.126895071601365
    mean_drag_N: 0.03276605321105946
    lift_to_drag: 1.833736738657294
    lift_coefficient: 1.3092670020365895
    aero_power_W: 0.26019389302848106
    damping_power_W: 0.002446480357492861
    input_power_W: 0.2626513208346091
    rotation_amplitude_deg: 69.06892275281558
    alpha_midstroke_deg: 24.547430834067974
    flip_phase_deg: -19.402050763772323
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.44405312285175047, 0.0]
    - [0.13915214891070893, 0.0]
    - [0.007881795366368564, 0.0]
    - [4.5585702252394935e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.168053905237337e-05}
  stable: true
  collocation_multipliers:
  - [0.44405312285175047, 0.0]
  - [0.13915214891070893, 0.0]
  - [0.007881795366368564, 0.0]
  - [4.5585702252394935e-10, 0.0]
  arclength: 31.010251930456306
  newton_iterations: 5
- parameter: 10.495828580761703
  frequency_hz: 10.4958285808
  initial_state: [-0.040896125290232385, -1.1265454236515418, 95.97397057726876, 20.746841680620683]
  metrics:
    stroke_amplitude_deg: 88.8862935678755
    mean_lift_N: 0.060062891316251935
    mean_lift_gf: 6.124710407351332
    mean_drag_N: 0.03277094993303223
    lift_to_drag: 1.8328089798736706
    lift_coefficient: 1.309229411784282
    aero_power_W: 0.260181286702688
    damping_power_W: 0.0024519499678733324
    input_power_W: 0.26263162480106456
    rotation_amplitude_deg: 69.07549342100519
    alpha_midstroke_deg: 24.564284111627348
    flip_phase_deg: -19.413660186796758
    flip_duration: 0.136
    floquet_multipliers:
    - [0.18511800232466463, 0.06371699548451093]
    - [0.18511800232466463, -0.06371699548451093]
    - [0.00022547447118642948, 0.0]
    - [2.666463761807008e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.137377773801374e-06}
  stable: true
  collocation_multipliers:
  - [0.18511800232466463, 0.06371699548451093]
  - [0.18511800232466463, -0.06371699548451093]
  - [0.00022547447118642948, 0.0]
  - [2.666463761807008e-08, 0.0]
  arclength: 31.22479304268205
  newton_iterations: 5
- parameter: 10.518427121969678
  frequency_hz: 10.518427122
  initial_state: [-0.056589222524108335, -1.1324270175535263, 95.81990215926974, 37.62979770657906]
  metrics:
    stroke_amplitude_deg: 88.6779312722514
    mean_lift_N: 0.06003226790835964
    mean_lift_gf: 6.121587688798891
    mean_drag_N: 0.03276923263585377
    lift_to_drag: 1.8319705125678345
    lift_coefficient: 1.3090752470732345
    aero_power_W: 0.26011943040325836
    damping_power_W: 0.0024587302401334666
    input_power_W: 0.26258666001547004
    rotation_amplitude_deg: 69.07669240815501
    alpha_midstroke_deg: 24.520188719990085
    flip_phase_deg: -19.434328863250823
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3042660536080335, 0.0]
    - [0.1585595538200155, 0.0]
    - [0.000557354972443089, 0.0]
    - [8.907938461583871e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2367874581740434e-05}
  stable: true
  collocation_multipliers:
  - [0.3042660536080335, 0.0]
  - [0.1585595538200155, 0.0]
  - [0.000557354972443089, 0.0]
  - [8.907938461583871e-09, 0.0]
  arclength: 31.50369648857552
  newton_iterations: 5
- parameter: 10.547496792795464
  frequency_hz: 10.5474967928
  initial_state: [-0.07689228598092031, -1.144404109674508, 95.77592465381048, 47.3662503923791]
  metrics:
    stroke_amplitude_deg: 88.39908355511268
    mean_lift_N: 0.05997195041425407
    mean_lift_gf: 6.115437016132326
    mean_drag_N: 0.03275893445002208
    lift_to_drag: 1.83070516245725
    lift_coefficient: 1.30877929289402
    aero_power_W: 0.2599574029200371
    damping_power_W: 0.002468395268924263
    input_power_W: 0.2624351864708555
    rotation_amplitude_deg: 69.08385125089451
    alpha_midstroke_deg: 24.520788692359236
    flip_phase_deg: -19.472547808737303
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.2989662191393735, 0.0]
    - [0.15764709577511854, 0.0]
    - [-2.1440178755097714e-06, 1.0062810346925985e-06]
    - [-2.1440178755097714e-06, -1.0062810346925985e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.577371624738913e-05}
  stable: true
  collocation_multipliers:
  - [0.2989662191393735, 0.0]
  - [0.15764709577511854, 0.0]
  - [-2.1440178755097714e-06, 1.0062810346925985e-06]
  - [-2.1440178755097714e-06, -1.0062810346925985e-06]
  arclength: 31.866270968237032
  newton_iterations: 6
- parameter: 10.57579841372376
  frequency_hz: 10.5757984137
  initial_state: [-0.09682684981883008, -1.1538329964602403, 96.14426870944102, 16.888374967973064]
  metrics:
    stroke_amplitude_deg: 88.1138979529892
    mean_lift_N: 0.05988537649420264
    mean_lift_gf: 6.106608933142576
    mean_drag_N: 0.03273472263998581
    lift_to_drag: 1.8294145074274135
    lift_coefficient: 1.3083327103497981
    aero_power_W: 0.25969471573781217
    damping_power_W: 0.002478897461388784
    input_power_W: 0.2621765511477093
    rotation_amplitude_deg: 69.08988128583661
    alpha_midstroke_deg: 24.54191081526869
    flip_phase_deg: -19.529739051166594
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.4918007326692949, 0.0]
    - [0.1378974254557662, 0.0]
    - [0.004103796909424044, 0.0]
    - [1.057120822790213e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1205992662251897e-05}
  stable: true
  collocation_multipliers:
  - [0.4918007326692949, 0.0]
  - [0.1378974254557662, 0.0]
  - [0.004103796909424044, 0.0]
  - [1.057120822790213e-09, 0.0]
  arclength: 32.22884544789854
  newton_iterations: 6
- parameter: 10.588504467616628
  frequency_hz: 10.5885044676
  initial_state: [-0.10586953318410935, -1.154522307918513, 96.37416066507271, -6.260865312517354]
  metrics:
    stroke_amplitude_deg: 87.98203165540308
    mean_lift_N: 0.05983542902108839
    mean_lift_gf: 6.101515708329388
    mean_drag_N: 0.03271760646945175
    lift_to_drag: 1.8288449394046107
    lift_coefficient: 1.3080181170270162
    aero_power_W: 0.2595459661250751
    damping_power_W: 0.0024843100255965787
    input_power_W: 0.262026740339639
    rotation_amplitude_deg: 69.09046860570972
    alpha_midstroke_deg: 24.564480657847373
    flip_phase_deg: -19.568209421913043
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.8162454261692926, 0.0]
    - [0.13119518172764424, 0.0]
    - [0.015035462998747879, 0.0]
    - [1.868675247994361e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.349408471843162e-05}
  stable: true
  collocation_multipliers:
  - [0.8162454261692926, 0.0]
  - [0.13119518172764424, 0.0]
  - [0.015035462998747879, 0.0]
  - [1.868675247994361e-10, 0.0]
  arclength: 32.410132687729295
  newton_iterations: 5
- parameter: 10.605993755451658
  frequency_hz: 10.6059937555
  initial_state: [-0.11821222097462297, -1.1508167855407057, 96.63742134434897, -36.25698520630454]
  metrics:
    stroke_amplitude_deg: 87.80604128568497
    mean_lift_N: 0.059765011231211564
    mean_lift_gf: 6.09433509212744
    mean_drag_N: 0.032685970343956205
    lift_to_drag: 1.8284606698929593
    lift_coefficient: 1.3073986957548618
    aero_power_W: 0.2593248575601331
    damping_power_W: 0.002491783352084659
    input_power_W: 0.2618246884423727
    rotation_amplitude_deg: 69.09574493488864
    alpha_midstroke_deg: 24.57773667876564
    flip_phase_deg: -19.63602834025398
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3041789259652616, 0.0]
    - [0.14327275586226712, 0.0]
    - [0.026410611387368044, 0.0]
    - [2.459966734026272e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.073633049202477e-05}
  stable: true
  collocation_multipliers:
  - [0.3041789259652616, 0.0]
  - [0.14327275586226712, 0.0]
  - [0.026410611387368044, 0.0]
  - [2.459966734026272e-10, 0.0]
  arclength: 32.64580609950928
  newton_iterations: 6
- parameter: 10.621739980883252
  frequency_hz: 10.6217399809
  initial_state: [-0.12947322256387703, -1.1434339711201513, 96.73130574041339, -53.95797407023903]
  metrics:
    stroke_amplitude_deg: 87.64330580465877
    mean_lift_N: 0.05968615541773377
    mean_lift_gf: 6.086294036978353
    mean_drag_N: 0.03264760663752545
    lift_to_drag: 1.8281939034737684
    lift_coefficient: 1.3066441986467479
    aero_power_W: 0.2590927329178379
    damping_power_W: 0.0024996300609180866
    input_power_W: 0.2616070448707151
    rotation_amplitude_deg: 69.0984865348468
    alpha_midstroke_deg: 24.55971942587806
    flip_phase_deg: -19.720300569506367
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.3457998153316818, 0.0]
    - [0.13754794694955266, 0.0]
    - [0.031394203602107, 0.0]
    - [2.061680608426296e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.612192885089147e-05}
  stable: true
  collocation_multipliers:
  - [0.3457998153316818, 0.0]
  - [0.13754794694955266, 0.0]
  - [0.031394203602107, 0.0]
  - [2.061680608426296e-10, 0.0]
  arclength: 32.881479511289264
  newton_iterations: 5
- parameter: 10.641162441365172
  frequency_hz: 10.6411624414
  initial_state: [-0.14371381820500168, -1.131522885304221, 96.51558130070117, -52.20863338192941]
  metrics:
    stroke_amplitude_deg: 87.4248528870207
    mean_lift_N: 0.059554531641492534
    mean_lift_gf: 6.072872147113697
    mean_drag_N: 0.032585469275043855
    lift_to_drag: 1.8276407541905006
    lift_coefficient: 1.3055076424196712
    aero_power_W: 0.2587368085203713
    damping_power_W: 0.0025115026013443602
    input_power_W: 0.2612416152317429
    rotation_amplitude_deg: 69.10838403915155
    alpha_midstroke_deg: 24.5708627422658
    flip_phase_deg: -19.86184936271186
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.2822935617949762, 0.0]
    - [0.14506595906852662, 0.0]
    - [0.020042450819023023, 0.0]
    - [3.836008497519585e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5631023475419934e-05}
  stable: true
  collocation_multipliers:
  - [0.2822935617949762, 0.0]
  - [0.14506595906852662, 0.0]
  - [0.020042450819023023, 0.0]
  - [3.836008497519585e-10, 0.0]
  arclength: 33.18785494660324
  newton_iterations: 7
- parameter: 10.65303382256427
  frequency_hz: 10.6530338226
  initial_state: [-0.15209929200738925, -1.1254828001759165, 96.32191614067445, -45.35592609646961]
  metrics:
    stroke_amplitude_deg: 87.29120140552887
    mean_lift_N: 0.05948231549579356
    mean_lift_gf: 6.065508149652895
    mean_drag_N: 0.0325499730696288
    lift_to_drag: 1.8274151984259046
    lift_coefficient: 1.3050071283901046
    aero_power_W: 0.25849357799445444
    damping_power_W: 0.0025169794305182265
    input_power_W: 0.26100440079938514
    rotation_amplitude_deg: 69.11438758568744
    alpha_midstroke_deg: 24.591797419963193
    flip_phase_deg: -19.929134007102668
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.24637775257542194, 0.0]
    - [0.16116329042773478, 0.0]
    - [0.005979693430552213, 0.0]
    - [1.648826467140324e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.358820605579477e-05}
  stable: true
  collocation_multipliers:
  - [0.24637775257542194, 0.0]
  - [0.16116329042773478, 0.0]
  - [0.005979693430552213, 0.0]
  - [1.648826467140324e-09, 0.0]
  arclength: 33.37168020779163
  newton_iterations: 5
- parameter: 10.670154468135353
  frequency_hz: 10.6701544681
  initial_state: [-0.16383389914855565, -1.1189078696889754, 96.0631603143255, -35.663384446145514]
  metrics:
    stroke_amplitude_deg: 87.09864503505392
    mean_lift_N: 0.05939368652344887
    mean_lift_gf: 6.056470509648949
    mean_drag_N: 0.03251271894570611
    lift_to_drag: 1.8267831313226075
    lift_coefficient: 1.304633850374479
    aero_power_W: 0.2581168765949861
    damping_power_W: 0.0025222276415644987
    input_power_W: 0.26064496306546464
    rotation_amplitude_deg: 69.11688780366886
    alpha_midstroke_deg: 24.588043860576732
    flip_phase_deg: -19.98361482359211
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.7093028671588812, 0.0]
    - [0.13907414977333474, 0.0]
    - [0.0011693269219897702, 0.0]
    - [3.4589075479515203e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.247819733450869e-05}
  stable: true
  collocation_multipliers:
  - [0.7093028671588812, 0.0]
  - [0.13907414977333474, 0.0]
  - [0.0011693269219897702, 0.0]
  - [3.4589075479515203e-09, 0.0]
  arclength: 33.61065304733653
  newton_iterations: 5
- parameter: 10.681623711484466
  frequency_hz: 10.6816237115
  initial_state: [-0.1717413358123295, -1.1154095063124132, 95.87857268184754, -28.766707724445187]
  metrics:
    stroke_amplitude_deg: 86.96042433571502
    mean_lift_N: 0.059329485228104065
    mean_lift_gf: 6.049923799473222
    mean_drag_N: 0.03249042635481032
    lift_to_drag: 1.826060531807091
    lift_coefficient: 1.3045637342234842
    aero_power_W: 0.2578200979518647
    damping_power_W: 0.002524975615213718
    input_power_W: 0.2603531054019401
    rotation_amplitude_deg: 69.11463433054816
    alpha_midstroke_deg: 24.563698310531702
    flip_phase_deg: -20.003778053358886
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.19128519604983255, 0.05421056590606072]
    - [0.19128519604983255, -0.05421056590606072]
    - [3.471388285638122e-05, 0.0]
    - [3.179238254238202e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.084977553572682e-05}
  stable: true
  collocation_multipliers:
  - [0.19128519604983255, 0.05421056590606072]
  - [0.19128519604983255, -0.05421056590606072]
  - [3.471388285638122e-05, 0.0]
  - [3.179238254238202e-07, 0.0]
  arclength: 33.765985393040715
  newton_iterations: 5
- parameter: 10.697210094820194
  frequency_hz: 10.6972100948
  initial_state: [-0.18236923586772458, -1.1118559226088887, 95.62231037894087, -18.975840856455104]
  metrics:
    stroke_amplitude_deg: 86.76676621732197
    mean_lift_N: 0.05924251014907045
    mean_lift_gf: 6.041054809651659
    mean_drag_N: 0.03246295266321995
    lift_to_drag: 1.8249267330568901
    lift_coefficient: 1.3046624063671037
    aero_power_W: 0.2573810748831036
    damping_power_W: 0.0025279654021844863
    input_power_W: 0.25991735817652845
    rotation_amplitude_deg: 69.11303183720214
    alpha_midstroke_deg: 24.590221147980046
    flip_phase_deg: -20.015719530037373
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.18448150235968422, 0.06956145494087508]
    - [0.18448150235968422, -0.06956145494087508]
    - [9.639207198721084e-05, 0.0]
    - [1.2242048868805072e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.200206134263815e-05}
  stable: true
  collocation_multipliers:
  - [0.18448150235968422, 0.06956145494087508]
  - [0.18448150235968422, -0.06956145494087508]
  - [9.639207198721084e-05, 0.0]
  - [1.2242048868805072e-07, 0.0]
  arclength: 33.967917442456155
  newton_iterations: 5
- parameter: 10.71893248869225
  frequency_hz: 10.7189324887
  initial_state: [-0.1969845280272524, -1.109479080418034, 95.27468347876464, -4.975639137238735]
  metrics:
    stroke_amplitude_deg: 86.49692466120825
    mean_lift_N: 0.05912262301646881
    mean_lift_gf: 6.028829724367527
    mean_drag_N: 0.03242602345614867
    lift_to_drag: 1.8233078470575734
    lift_coefficient: 1.3048538165081918
    aero_power_W: 0.25673776810355703
    damping_power_W: 0.0025313779878891884
    input_power_W: 0.2592811198972932
    rotation_amplitude_deg: 69.11488190087474
    alpha_midstroke_deg: 24.629288975222927
    flip_phase_deg: -20.018490352550682
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.5688407193681553, 0.0]
    - [0.13849902844342687, 0.0]
    - [0.02684848056503371, 0.0]
    - [2.2649631381286142e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6180785749899656e-05}
  stable: true
  collocation_multipliers:
  - [0.5688407193681553, 0.0]
  - [0.13849902844342687, 0.0]
  - [0.02684848056503371, 0.0]
  - [2.2649631381286142e-10, 0.0]
  arclength: 34.23042910669623
  newton_iterations: 6
- parameter: 10.739779974964364
  frequency_hz: 10.739779975
  initial_state: [-0.21122663010589499, -1.109896386811606, 94.89181153492666, 10.36173513012607]
  metrics:
    stroke_amplitude_deg: 86.20902353406953
    mean_lift_N: 0.05898186282747565
    mean_lift_gf: 6.014476179681711
    mean_drag_N: 0.03238931727802806
    lift_to_drag: 1.8210282829112665
    lift_coefficient: 1.3053736316546356
    aero_power_W: 0.25599464312521375
    damping_power_W: 0.002534429771157946
    input_power_W: 0.25851455998939676
    rotation_amplitude_deg: 69.11250228119894
    alpha_midstroke_deg: 24.61634592345121
    flip_phase_deg: -20.00290787450914
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.5270860143742275, 0.0]
    - [0.13972852725549234, 0.0]
    - [0.034856297007517564, 0.0]
    - [2.0801464915328482e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6139611538814026e-05}
  stable: true
  collocation_multipliers:
  - [0.5270860143742275, 0.0]
  - [0.13972852725549234, 0.0]
  - [0.034856297007517564, 0.0]
  - [2.0801464915328482e-10, 0.0]
  arclength: 34.4929407709363
  newton_iterations: 5
- parameter: 10.753847082080918
  frequency_hz: 10.7538470821
  initial_state: [-0.22032271798375205, -1.111696355067394, 94.6865964637815, 19.85307891213423]
  metrics:
    stroke_amplitude_deg: 86.04188588150929
    mean_lift_N: 0.058908275453560296
    mean_lift_gf: 6.006972355856515
    mean_drag_N: 0.032361295948521086
    lift_to_drag: 1.8203311618690725
    lift_coefficient: 1.3053931377637689
    aero_power_W: 0.25554483971639486
    damping_power_W: 0.002535732437702028
    input_power_W: 0.25809738368779583
    rotation_amplitude_deg: 69.1082988173256
    alpha_midstroke_deg: 24.627238735665543
    flip_phase_deg: -20.002777105425558
    flip_duration: 0.13775
    floquet_multipliers:
    - [0.5726041571515248, 0.0]
    - [0.13729117144870936, 0.0]
    - [0.050349544471316864, 0.0]
    - [1.4170290566058566e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.513639719527622e-05}
  stable: true
  collocation_multipliers:
  - [0.5726041571515248, 0.0]
  - [0.13729117144870936, 0.0]
  - [0.050349544471316864, 0.0]
  - [1.4170290566058566e-10, 0.0]
  arclength: 34.663573352692346
  newton_iterations: 5
- parameter: 10.771721234239722
  frequency_hz: 10.7717212342
  initial_state: [-0.23228966214366567, -1.1161133894173472, 94.36392601667322, 33.94677984523748]
  metrics:
    stroke_amplitude_deg: 85.79449216660342
    mean_lift_N: 0.05878178393944313
    mean_lift_gf: 5.994073811081575
    mean_drag_N: 0.0323253769256851
    lift_to_drag: 1.8184407895561552
    lift_coefficient: 1.3057688567817327
    aero_power_W: 0.2548550919397535
    damping_power_W: 0.002538080093204318
    input_power_W: 0.25739486355619023
    rotation_amplitude_deg: 69.10711526799236
    alpha_midstroke_deg: 24.584529176400984
    flip_phase_deg: -19.988234482282714
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.19801676825174916, 0.05846542670647365]
    - [0.19801676825174916, -0.05846542670647365]
    - [0.000692845358988087, 0.0]
    - [2.0252479616306717e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.571705468675348e-06}
  stable: true
  collocation_multipliers:
  - [0.19801676825174916, 0.05846542670647365]
  - [0.19801676825174916, -0.05846542670647365]
  - [0.000692845358988087, 0.0]
  - [2.0252479616306717e-08, 0.0]
  arclength: 34.88539570897521
  newton_iterations: 5
- parameter: 10.79509122520467
  frequency_hz: 10.7950912252
  initial_state: [-0.24799154761127082, -1.1259234161995546, 93.91780425928114, 54.05411644886823]
  metrics:
    stroke_amplitude_deg: 85.45503253823932
    mean_lift_N: 0.05859637164631247
    mean_lift_gf: 5.9751670189425
    mean_drag_N: 0.03227299269322288
    lift_to_drag: 1.8156472876039575
    lift_coefficient: 1.306337442210869
    aero_power_W: 0.2538582275325846
    damping_power_W: 0.0025414059765706144
    input_power_W: 0.25637038227850717
    rotation_amplitude_deg: 69.10614864743195
    alpha_midstroke_deg: 24.59000566426796
    flip_phase_deg: -19.967467087287538
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.5412628007690643, 0.0]
    - [0.14070774818381707, 0.0]
    - [0.023390203272096483, 0.0]
    - [3.607382651967184e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011409754273505446}
  stable: true
  collocation_multipliers:
  - [0.5412628007690643, 0.0]
  - [0.14070774818381707, 0.0]
  - [0.023390203272096483, 0.0]
  - [3.607382651967184e-10, 0.0]
  arclength: 35.17376477214293
  newton_iterations: 6
- parameter: 10.819295140811354
  frequency_hz: 10.8192951408
  initial_state: [-0.2634852970677524, -1.139316256624947, 93.55795960731825, 71.57501648115574]
  metrics:
    stroke_amplitude_deg: 85.13986443194639
    mean_lift_N: 0.05842933936342748
    mean_lift_gf: 5.958134466247646
    mean_drag_N: 0.032209396479972174
    lift_to_drag: 1.8140463885983982
    lift_coefficient: 1.306410620128383
    aero_power_W: 0.25288049244711425
    damping_power_W: 0.0025440673362308883
    input_power_W: 0.25543033791639735
    rotation_amplitude_deg: 69.10051046944395
    alpha_midstroke_deg: 24.61937104955092
    flip_phase_deg: -19.96706496990464
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.5602776979058353, 0.0]
    - [0.13987748232264754, 0.0]
    - [0.022705746877947314, 0.0]
    - [3.96865807658645e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2621169824041384e-05}
  stable: true
  collocation_multipliers:
  - [0.5602776979058353, 0.0]
  - [0.13987748232264754, 0.0]
  - [0.022705746877947314, 0.0]
  - [3.96865807658645e-10, 0.0]
  arclength: 35.46213383531065
  newton_iterations: 5
- parameter: 10.833665919155548
  frequency_hz: 10.8336659192
  initial_state: [-0.2728839132650095, -1.1489185773301236, 93.49682297040975, 67.69381637943428]
  metrics:
    stroke_amplitude_deg: 84.93398666271429
    mean_lift_N: 0.05830819287693358
    mean_lift_gf: 5.945780962605332
    mean_drag_N: 0.03216694663435126
    lift_to_drag: 1.8126741571009397
    lift_coefficient: 1.3065566827437065
    aero_power_W: 0.25221759489517437
    damping_power_W: 0.0025462145652709843
    input_power_W: 0.25476864612208067
    rotation_amplitude_deg: 69.09689764087679
    alpha_midstroke_deg: 24.629191797774677
    flip_phase_deg: -19.966193275153845
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.6222950209628477, 0.0]
    - [0.13863171802632365, 0.0]
    - [0.009548887468266478, 0.0]
    - [9.03508276560618e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8984524622374385e-05}
  stable: true
  collocation_multipliers:
  - [0.6222950209628477, 0.0]
  - [0.13863171802632365, 0.0]
  - [0.009548887468266478, 0.0]
  - [9.03508276560618e-10, 0.0]
  arclength: 35.649573726369674
  newton_iterations: 4
- parameter: 10.85265785333706
  frequency_hz: 10.8526578533
  initial_state: [-0.28526801386464123, -1.1587116095342138, 93.65920983394498, 37.9749837651979]
  metrics:
    stroke_amplitude_deg: 84.66358704249143
    mean_lift_N: 0.05814228649850274
    mean_lift_gf: 5.928863220213094
    mean_drag_N: 0.03210511558328261
    lift_to_drag: 1.810997575999318
    lift_coefficient: 1.3065893848223578
    aero_power_W: 0.25131976228583525
    damping_power_W: 0.0025495041100522167
    input_power_W: 0.2538781292140406
    rotation_amplitude_deg: 69.09276760316675
    alpha_midstroke_deg: 24.6357898865831
    flip_phase_deg: -19.976501688030005
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.5863185948400916, 0.0]
    - [0.140542302594295, 0.0]
    - [0.0028704971334717606, 0.0]
    - [3.181144116408054e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.490973476368765e-05}
  stable: true
  collocation_multipliers:
  - [0.5863185948400916, 0.0]
  - [0.140542302594295, 0.0]
  - [0.0028704971334717606, 0.0]
  - [3.181144116408054e-09, 0.0]
  arclength: 35.893245584746396
  newton_iterations: 5
- parameter: 10.876684144948152
  frequency_hz: 10.8766841449
  initial_state: [-0.30121212925530977, -1.160286779815872, 94.02434781133549, -26.199380731090184]
  metrics:
    stroke_amplitude_deg: 84.30709797090938
    mean_lift_N: 0.057901940646933485
    mean_lift_gf: 5.904354764056379
    mean_drag_N: 0.032011774587309486
    lift_to_drag: 1.8087700976717394
    lift_coefficient: 1.3064246813720988
    aero_power_W: 0.2500986572334766
    damping_power_W: 0.0025557026115969215
    input_power_W: 0.2526462408560942
    rotation_amplitude_deg: 69.09273158888249
    alpha_midstroke_deg: 24.629455945722825
    flip_phase_deg: -20.015198005145955
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.4091088727585864, 0.0]
    - [0.14438249945101764, 0.0]
    - [0.0003697237672395611, 0.0]
    - [3.9094952699661885e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.213579965316803e-05}
  stable: true
  collocation_multipliers:
  - [0.4091088727585864, 0.0]
  - [0.14438249945101764, 0.0]
  - [0.0003697237672395611, 0.0]
  - [3.9094952699661885e-08, 0.0]
  arclength: 36.21001900063614
  newton_iterations: 6
- parameter: 10.899240551731166
  frequency_hz: 10.8992405517
  initial_state: [-0.316080478824451, -1.14817374406264, 94.16636081139809, -75.18115427383484]
  metrics:
    stroke_amplitude_deg: 83.98686515819989
    mean_lift_N: 0.057665504152489125
    mean_lift_gf: 5.88024495138392
    mean_drag_N: 0.03190363165909879
    lift_to_drag: 1.8074902810020108
    lift_coefficient: 1.305609934982421
    aero_power_W: 0.24894717639035369
    damping_power_W: 0.0025633663653102604
    input_power_W: 0.251514276645498
    rotation_amplitude_deg: 69.0970131222783
    alpha_midstroke_deg: 24.654972388734503
    flip_phase_deg: -20.1054784632941
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.1846678301785538, 0.0]
    - [0.13668650103788343, 0.0]
    - [0.0014110353318587425, 0.0]
    - [2.7654573646043207e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4845637726328008e-05}
  stable: true
  collocation_multipliers:
  - [0.1846678301785538, 0.0]
  - [0.13668650103788343, 0.0]
  - [0.0014110353318587425, 0.0]
  - [2.7654573646043207e-08, 0.0]
  arclength: 36.52679241652588
  newton_iterations: 7
- parameter: 10.91075436098202
  frequency_hz: 10.910754361
  initial_state: [-0.3239472745470175, -1.1374405910119945, 94.01260288209116, -84.19956535818064]
  metrics:
    stroke_amplitude_deg: 83.81659800958282
    mean_lift_N: 0.057514548110347605
    mean_lift_gf: 5.8648517190220515
    mean_drag_N: 0.03182654367899345
    lift_to_drag: 1.8071251685525962
    lift_coefficient: 1.3047300568434106
    aero_power_W: 0.24830554835106672
    damping_power_W: 0.0025697867252598714
    input_power_W: 0.25088557993022376
    rotation_amplitude_deg: 69.09495619198903
    alpha_midstroke_deg: 24.66006014958431
    flip_phase_deg: -20.204343144665277
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.4405811045572361, 0.0]
    - [0.12293477240985587, 0.0]
    - [0.0362200106644778, 0.0]
    - [5.323522870596212e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.083476579250275e-05}
  stable: true
  collocation_multipliers:
  - [0.4405811045572361, 0.0]
  - [0.12293477240985587, 0.0]
  - [0.0362200106644778, 0.0]
  - [5.323522870596212e-10, 0.0]
  arclength: 36.716856466059724
  newton_iterations: 6
- parameter: 10.921026215031828
  frequency_hz: 10.921026215
  initial_state: [-0.33098973607853643, -1.1273247693070945, 93.72196196834965, -79.86908853667197]
  metrics:
    stroke_amplitude_deg: 83.66795368437958
    mean_lift_N: 0.0573676163107424
    mean_lift_gf: 5.849868845196107
    mean_drag_N: 0.03174599878270021
    lift_to_drag: 1.8070817901626248
    lift_coefficient: 1.303569474666312
    aero_power_W: 0.24773959334417228
    damping_power_W: 0.002577217600920169
    input_power_W: 0.25032898668648335
    rotation_amplitude_deg: 69.10273476048133
    alpha_midstroke_deg: 24.702352430291548
    flip_phase_deg: -20.331206178147035
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.5819108565892669, 0.0]
    - [0.10868870109720638, 0.02287348121223605]
    - [0.10868870109720638, -0.02287348121223605]
    - [1.5445937730314135e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.863895928338535e-05}
  stable: true
  collocation_multipliers:
  - [0.5819108565892669, 0.0]
  - [0.10868870109720638, 0.02287348121223605]
  - [0.10868870109720638, -0.02287348121223605]
  - [1.5445937730314135e-10, 0.0]
  arclength: 36.90692051559357
  newton_iterations: 5
- parameter: 10.934505360290734
  frequency_hz: 10.9345053603
  initial_state: [-0.3400802832431817, -1.1146648571819298, 93.30445521972389, -72.38586276373488]
  metrics:
    stroke_amplitude_deg: 83.4570555036582
    mean_lift_N: 0.057161096065608305
    mean_lift_gf: 5.828809640968966
    mean_drag_N: 0.03163630560251479
    lift_to_drag: 1.806819569383112
    lift_coefficient: 1.3022330677067657
    aero_power_W: 0.24692946694045997
    damping_power_W: 0.0025859037312885485
    input_power_W: 0.24952453729552218
    rotation_amplitude_deg: 69.10936543703835
    alpha_midstroke_deg: 24.676530165600667
    flip_phase_deg: -20.499043642562125
    flip_duration: 0.138
    floquet_multipliers:
    - [0.588930535384383, 0.0]
    - [0.1566147380303151, 0.0]
    - [0.028307869744775838, 0.0]
    - [4.522572833569087e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6736362175082895e-05}
  stable: true
  collocation_multipliers:
  - [0.588930535384383, 0.0]
  - [0.1566147380303151, 0.0]
  - [0.028307869744775838, 0.0]
  - [4.522572833569087e-10, 0.0]
  arclength: 37.15400377998757
  newton_iterations: 5
- parameter: 10.958291208349282
  frequency_hz: 10.9582912083
  initial_state: [-0.3550489437475137, -1.0987029658014147, 92.6103806421322, -60.31911574388824]
  metrics:
    stroke_amplitude_deg: 83.05927319345922
    mean_lift_N: 0.056868860414859224
    mean_lift_gf: 5.799009897861066
    mean_drag_N: 0.03151885642878641
    lift_to_drag: 1.804280575450081
    lift_coefficient: 1.302342367384567
    aero_power_W: 0.2453972606450849
    damping_power_W: 0.002588587806844682
    input_power_W: 0.24798879147865488
    rotation_amplitude_deg: 69.10565572834444
    alpha_midstroke_deg: 24.69124862637975
    flip_phase_deg: -20.55000772457086
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.4492871123485311, 0.0]
    - [0.16023906955378012, 0.0]
    - [0.012586616022861406, 0.0]
    - [1.4734334107734234e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1867579610116669e-05}
  stable: true
  collocation_multipliers:
  - [0.4492871123485311, 0.0]
  - [0.16023906955378012, 0.0]
  - [0.012586616022861406, 0.0]
  - [1.4734334107734234e-09, 0.0]
  arclength: 37.47521202369977
  newton_iterations: 6
- parameter: 10.985096202253583
  frequency_hz: 10.9850962023
  initial_state: [-0.37129071874790415, -1.0853961024427126, 91.84747215538779, -46.44266120017358]
  metrics:
    stroke_amplitude_deg: 82.60392492322953
    mean_lift_N: 0.05656344546906697
    mean_lift_gf: 5.7678662406700525
    mean_drag_N: 0.03141236786032826
    lift_to_drag: 1.800674362422161
    lift_coefficient: 1.3032848031895992
    aero_power_W: 0.2436078325321497
    damping_power_W: 0.0025873281580996985
    input_power_W: 0.24619102878712584
    rotation_amplitude_deg: 69.0982304939722
    alpha_midstroke_deg: 24.670933678731963
    flip_phase_deg: -20.51322216778463
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.43856520265818916, 0.0]
    - [0.1578369326548981, 0.0]
    - [0.044416311126947446, 0.0]
    - [4.89249562920204e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6783321244162465e-05}
  stable: true
  collocation_multipliers:
  - [0.43856520265818916, 0.0]
  - [0.1578369326548981, 0.0]
  - [0.044416311126947446, 0.0]
  - [4.89249562920204e-10, 0.0]
  arclength: 37.79642026741197
  newton_iterations: 6
- parameter: 11.012547233935209
  frequency_hz: 11.0125472339
  initial_state: [-0.3876272627252904, -1.075520290162409, 91.05097005221332, -30.993307403582875]
  metrics:
    stroke_amplitude_deg: 82.12597320344001
    mean_lift_N: 0.05624007528326529
    mean_lift_gf: 5.734891658544487
    mean_drag_N: 0.03130150163674992
    lift_to_drag: 1.79672131822698
    lift_coefficient: 1.3044331829582458
    aero_power_W: 0.24166863046673903
    damping_power_W: 0.0025849448892982115
    input_power_W: 0.24424977334812442
    rotation_amplitude_deg: 69.0839291737257
    alpha_midstroke_deg: 24.74475113926422
    flip_phase_deg: -20.453144498504468
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.3862295428821084, 0.0]
    - [0.1661989717915947, 0.0]
    - [0.016803835245567698, 0.0]
    - [1.5836240422947313e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5566065264686016e-05}
  stable: true
  collocation_multipliers:
  - [0.3862295428821084, 0.0]
  - [0.1661989717915947, 0.0]
  - [0.016803835245567698, 0.0]
  - [1.5836240422947313e-09, 0.0]
  arclength: 38.11762851112417
  newton_iterations: 6
- parameter: 11.039464918757789
  frequency_hz: 11.0394649188
  initial_state: [-0.40328202923042666, -1.0699445027808334, 90.28327267342874, -14.786016403383305]
  metrics:
    stroke_amplitude_deg: 81.66473214489261
    mean_lift_N: 0.055919395885880324
    mean_lift_gf: 5.702191460476342
    mean_drag_N: 0.031183175386768153
    lift_to_drag: 1.7932553433800846
    lift_coefficient: 1.3052987159414116
    aero_power_W: 0.2397386220574061
    damping_power_W: 0.0025831391681260703
    input_power_W: 0.2423317890826976
    rotation_amplitude_deg: 69.07320277189883
    alpha_midstroke_deg: 24.716152516164474
    flip_phase_deg: -20.40428947157292
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.375354443134998, 0.0]
    - [0.16640650971613105, 0.0]
    - [0.004850725017867043, 0.0]
    - [6.261289261990371e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.138069216336322e-05}
  stable: true
  collocation_multipliers:
  - [0.375354443134998, 0.0]
  - [0.16640650971613105, 0.0]
  - [0.004850725017867043, 0.0]
  - [6.261289261990371e-09, 0.0]
  arclength: 38.438836754836366
  newton_iterations: 6
- parameter: 11.06510074748816
  frequency_hz: 11.0651007475
  initial_state: [-0.41836523072360404, -1.0683185631219159, 89.47771476180192, 3.1723873210007807]
  metrics:
    stroke_amplitude_deg: 81.19007389031425
    mean_lift_N: 0.05556250669736628
    mean_lift_gf: 5.665798891299912
    mean_drag_N: 0.031056433445540585
    lift_to_drag: 1.7890820204708515
    lift_coefficient: 1.3061040720805766
    aero_power_W: 0.23772283786735482
    damping_power_W: 0.0025832805823415425
    input_power_W: 0.24028907108622938
    rotation_amplitude_deg: 69.06405936815894
    alpha_midstroke_deg: 24.721943296557605
    flip_phase_deg: -20.36886995977699
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.39408952997592783, 0.0]
    - [0.1616242623155369, 0.0]
    - [0.0023645095096755733, 0.0]
    - [1.3978380296899012e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.094523021759257e-05}
  stable: true
  collocation_multipliers:
  - [0.39408952997592783, 0.0]
  - [0.1616242623155369, 0.0]
  - [0.0023645095096755733, 0.0]
  - [1.3978380296899012e-08, 0.0]
  arclength: 38.760044998548565
  newton_iterations: 6
- parameter: 11.09032932553037
  frequency_hz: 11.0903293255
  initial_state: [-0.4327177794899621, -1.071164343462524, 88.737853948323, 21.583608407472788]
  metrics:
    stroke_amplitude_deg: 80.75282635152172
    mean_lift_N: 0.05521997797286246
    mean_lift_gf: 5.630870681921192
    mean_drag_N: 0.030913176987450146
    lift_to_drag: 1.786292557225036
    lift_coefficient: 1.3061842771654557
    aero_power_W: 0.2357800270359679
    damping_power_W: 0.0025846165760113234
    input_power_W: 0.23837269230903457
    rotation_amplitude_deg: 69.05422417746924
    alpha_midstroke_deg: 24.76243461910019
    flip_phase_deg: -20.379833420528975
    flip_duration: 0.144
    floquet_multipliers:
    - [0.33281775836293737, 0.0]
    - [0.15809850292193492, 0.0]
    - [-6.820794692725699e-06, 1.6706679098822852e-07]
    - [-6.820794692725699e-06, -1.6706679098822852e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3765180807356974e-05}
  stable: true
  collocation_multipliers:
  - [0.33281775836293737, 0.0]
  - [0.15809850292193492, 0.0]
  - [-6.820794692725699e-06, 1.6706679098822852e-07]
  - [-6.820794692725699e-06, -1.6706679098822852e-07]
  arclength: 39.081253242260765
  newton_iterations: 7
- parameter: 11.104066659815107
  frequency_hz: 11.1040666598
  initial_state: [-0.44049302009805386, -1.0747536125350197, 88.33491690640176, 32.520841722171646]
  metrics:
    stroke_amplitude_deg: 80.5173506790663
    mean_lift_N: 0.055021522082514714
    mean_lift_gf: 5.610633813026335
    mean_drag_N: 0.03082285645060398
    lift_to_drag: 1.7850883538549054
    lift_coefficient: 1.3058764736732755
    aero_power_W: 0.23470861317936215
    damping_power_W: 0.0025868899763475785
    input_power_W: 0.2373188455444437
    rotation_amplitude_deg: 69.0511107433253
    alpha_midstroke_deg: 24.730436112639417
    flip_phase_deg: -20.415422950654108
    flip_duration: 0.144
    floquet_multipliers:
    - [0.6796450642938889, 0.0]
    - [0.14755512408002944, 0.0]
    - [0.005015538238017537, 0.0]
    - [5.161192244120045e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.835876573744861e-05}
  stable: true
  collocation_multipliers:
  - [0.6796450642938889, 0.0]
  - [0.14755512408002944, 0.0]
  - [0.005015538238017537, 0.0]
  - [5.161192244120045e-09, 0.0]
  arclength: 39.27397818848808
  newton_iterations: 5
- parameter: 11.354609089910621
  frequency_hz: 11.3546090899
  initial_state: [-0.5670918842154672, -1.0400423042066558, 82.37977771978218, -111.58624743493944]
  metrics:
    stroke_amplitude_deg: 75.33721234937829
    mean_lift_N: 0.050300300954453606
    mean_lift_gf: 5.12920324009255
    mean_drag_N: 0.02876060912030114
    lift_to_drag: 1.748930307562517
    lift_coefficient: 1.3041264035838198
    aero_power_W: 0.21003653378282483
    damping_power_W: 0.0026033494717315015
    input_power_W: 0.21264583390536151
    rotation_amplitude_deg: 68.9675669102737
    alpha_midstroke_deg: 24.503582534852132
    flip_phase_deg: -21.26178705666865
    flip_duration: 0.148
    floquet_multipliers:
    - [0.3849866768356881, 0.0]
    - [0.2189578159439696, 0.0]
    - [0.039821977586542316, 0.0]
    - [3.400284589057636e-09, 0.0]
    stable: true
    periodicity_residual: 0.0002668857603490774
  verification: {status: verified, energy_balance_error: 2.7983857928911462e-05}
  stable: true
  collocation_multipliers:
  - [0.3373290145472578, 0.0]
  - [0.21944011036909214, 0.0]
  - [0.004671679549248475, 0.0]
  - [3.303223072372532e-08, 0.0]
  arclength: 39.524520618583594
  newton_iterations: 3
- parameter: 11.386698287237742
  frequency_hz: 11.3866982872
  initial_state: [-0.5798805360869623, -1.0119792928144644, 81.05018658497421, -101.86323301363154]
  metrics:
    stroke_amplitude_deg: 74.61229065850972
    mean_lift_N: 0.049718674811959726
    mean_lift_gf: 5.069893879353268
    mean_drag_N: 0.028549488599623536
    lift_to_drag: 1.7414909075679672
    lift_coefficient: 1.3068199092776496
    aero_power_W: 0.20652529775111678
    damping_power_W: 0.0025901456631516485
    input_power_W: 0.20912751981318312
    rotation_amplitude_deg: 68.94088360476908
    alpha_midstroke_deg: 24.49522969234759
    flip_phase_deg: -21.100925103384405
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.3093511340738968, 0.0]
    - [0.21695138995588706, 0.0]
    - [9.040410442364837e-07, 1.4209781616658877e-05]
    - [9.040410442364837e-07, -1.4209781616658877e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.77465793381904e-05}
  stable: true
  collocation_multipliers:
  - [0.3093511340738968, 0.0]
  - [0.21695138995588706, 0.0]
  - [9.040410442364837e-07, 1.4209781616658877e-05]
  - [9.040410442364837e-07, -1.4209781616658877e-05]
  arclength: 39.85022577770776
  newton_iterations: 6
- parameter: 11.401404998431621
  frequency_hz: 11.4014049984
  initial_state: [-0.5856265893772217, -0.9997298291654069, 80.42692346910371, -96.9074735841796]
  metrics:
    stroke_amplitude_deg: 74.2739618332314
    mean_lift_N: 0.049437980501848326
    mean_lift_gf: 5.041271025462143
    mean_drag_N: 0.028444415616238353
    lift_to_drag: 1.7380557635230574
    lift_coefficient: 1.3079265839420169
    aero_power_W: 0.20486988813832074
    damping_power_W: 0.002584937673312509
    input_power_W: 0.2074697896320863
    rotation_amplitude_deg: 68.92569394917193
    alpha_midstroke_deg: 24.560831972512535
    flip_phase_deg: -21.035436045151226
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.35952790513370614, 0.0]
    - [0.20622075698608644, 0.0]
    - [0.005970938526727232, 0.0]
    - [3.2446603268368276e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.21252982401488e-05}
  stable: true
  collocation_multipliers:
  - [0.35952790513370614, 0.0]
  - [0.20622075698608644, 0.0]
  - [0.005970938526727232, 0.0]
  - [3.2446603268368276e-08, 0.0]
  arclength: 40.01307835726985
  newton_iterations: 5
- parameter: 11.418539263310523
  frequency_hz: 11.4185392633
  initial_state: [-0.5923395924976421, -0.9852186590059575, 79.67012043551223, -90.47797336855548]
  metrics:
    stroke_amplitude_deg: 73.86892310966924
    mean_lift_N: 0.04908493614861601
    mean_lift_gf: 5.0052705203730135
    mean_drag_N: 0.02831015738025687
    lift_to_drag: 1.7338277385503762
    lift_coefficient: 1.3089292322345223
    aero_power_W: 0.20288833371678763
    damping_power_W: 0.0025812202323839215
    input_power_W: 0.2054643519830196
    rotation_amplitude_deg: 68.91400184708824
    alpha_midstroke_deg: 24.500778132838068
    flip_phase_deg: -20.983424853613418
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.4623979894974339, 0.0]
    - [0.19578939941410287, 0.0]
    - [0.003940847840022556, 0.0]
    - [4.596354054148161e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.53180958241605e-05}
  stable: true
  collocation_multipliers:
  - [0.4623979894974339, 0.0]
  - [0.19578939941410287, 0.0]
  - [0.003940847840022556, 0.0]
  - [4.596354054148161e-08, 0.0]
  arclength: 40.224786710700556
  newton_iterations: 5
- parameter: 11.439003214231686
  frequency_hz: 11.4390032142
  initial_state: [-0.6005221331985855, -0.9676109593251525, 78.75134152541304, -81.44696780370332]
  metrics:
    stroke_amplitude_deg: 73.3943673178234
    mean_lift_N: 0.04863110235095913
    mean_lift_gf: 4.958992352226207
    mean_drag_N: 0.028115199729929707
    lift_to_drag: 1.7297085853240253
    lift_coefficient: 1.308955429996174
    aero_power_W: 0.20048600358083843
    damping_power_W: 0.002581289138108664
    input_power_W: 0.2030568635908624
    rotation_amplitude_deg: 68.90369899918119
    alpha_midstroke_deg: 24.57845100708507
    flip_phase_deg: -21.011577489829534
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.8087553020931091, 0.0]
    - [0.17117272933128452, 0.0]
    - [0.005099532761836098, 0.0]
    - [2.546787247321804e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.136062825098801e-05}
  stable: true
  collocation_multipliers:
  - [0.8087553020931091, 0.0]
  - [0.17117272933128452, 0.0]
  - [0.005099532761836098, 0.0]
  - [2.546787247321804e-08, 0.0]
  arclength: 40.50000757016048
  newton_iterations: 6
- parameter: 11.447492549818236
  frequency_hz: 11.4474925498
  initial_state: [-0.6040572470830838, -0.9599521740523732, 78.36467488940008, -76.92351969014331]
  metrics:
    stroke_amplitude_deg: 73.20393667934594
    mean_lift_N: 0.04842476829510983
    mean_lift_gf: 4.9379521340223045
    mean_drag_N: 0.02801232570867441
    lift_to_drag: 1.7286950322769674
    lift_coefficient: 1.3082492969945307
    aero_power_W: 0.19947701558266726
    damping_power_W: 0.002584059863251521
    input_power_W: 0.2020599316072964
    rotation_amplitude_deg: 68.90015630851265
    alpha_midstroke_deg: 24.576383586622264
    flip_phase_deg: -21.08305532472964
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.28709911024475954, 0.0]
    - [0.1433271657987528, 0.0]
    - [0.011112942570970764, 0.0]
    - [4.14101324951243e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.66088790227697e-06}
  stable: true
  collocation_multipliers:
  - [0.28709911024475954, 0.0]
  - [0.1433271657987528, 0.0]
  - [0.011112942570970764, 0.0]
  - [4.14101324951243e-08, 0.0]
  arclength: 40.63761799989044
  newton_iterations: 4
- parameter: 11.455928896423918
  frequency_hz: 11.4559288964
  initial_state: [-0.6078598732774152, -0.9512214433824845, 77.97406570695122, -71.0516573024038]
  metrics:
    stroke_amplitude_deg: 73.02498267364112
    mean_lift_N: 0.04818294101012681
    mean_lift_gf: 4.913292613698542
    mean_drag_N: 0.02787264034320772
    lift_to_drag: 1.7286823356822205
    lift_coefficient: 1.3061779024165014
    aero_power_W: 0.198470218974575
    damping_power_W: 0.0025921744191371235
    input_power_W: 0.20107654567343686
    rotation_amplitude_deg: 68.90480170192583
    alpha_midstroke_deg: 24.58117455652577
    flip_phase_deg: -21.272750365901985
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.6054312468855451, 0.0]
    - [0.12527564937955338, 0.11010281715776475]
    - [0.12527564937955338, -0.11010281715776475]
    - [1.2446469145118357e-09, 0.0]
    stable: true
    periodicity_residual: 0.003057790033498885
  verification: {status: verified, energy_balance_error: 7.03825484833536e-05}
  stable: true
  collocation_multipliers:
  - [1.1519481185321316, 0.0]
  - [0.1376958618153672, 0.09722883014928296]
  - [0.1376958618153672, -0.09722883014928296]
  - [6.311664000451421e-10, 0.0]
  arclength: 40.81651155853939
  newton_iterations: 6
- parameter: 11.457279307931026
  frequency_hz: 11.4572793079
  initial_state: [-0.6095322068836523, -0.9431705872547734, 77.79263195737397, -65.3632143131353]
  metrics:
    stroke_amplitude_deg: 72.97646047815151
    mean_lift_N: 0.04797613910655594
    mean_lift_gf: 4.89220468830395
    mean_drag_N: 0.027717409858562792
    lift_to_drag: 1.7309026835974206
    lift_coefficient: 1.3019948745114216
    aero_power_W: 0.1981097986286191
    damping_power_W: 0.0026104121637691847
    input_power_W: 0.20071737810431076
    rotation_amplitude_deg: 68.92389619017587
    alpha_midstroke_deg: 24.62427946635082
    flip_phase_deg: -21.68273951513069
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.8294126767655885, 0.0]
    - [0.19666680003171863, 0.11199349117207716]
    - [0.19666680003171863, -0.11199349117207716]
    - [5.312648030601858e-10, 0.0]
    stable: true
    periodicity_residual: 0.0009922456520667971
  verification: {status: verified, energy_balance_error: -1.4112819250065737e-05}
  stable: true
  collocation_multipliers:
  - [0.2626668430246306, 0.0]
  - [0.08012814766433023, 0.1507468714962175]
  - [0.08012814766433023, -0.1507468714962175]
  - [3.0100956645230454e-09, 0.0]
  arclength: 40.99540511718834
  newton_iterations: 6
- parameter: 11.466388851430505
  frequency_hz: 11.4663888514
  initial_state: [-0.6126757979418764, -0.9356408688289153, 77.35965140945451, -58.96052083774604]
  metrics:
    stroke_amplitude_deg: 72.7502941431187
    mean_lift_N: 0.04771580480803685
    mean_lift_gf: 4.865657977804536
    mean_drag_N: 0.02758063313372959
    lift_to_drag: 1.7300474784852948
    lift_coefficient: 1.3009241805788956
    aero_power_W: 0.1969932003512354
    damping_power_W: 0.00261316863771753
    input_power_W: 0.19960435686044545
    rotation_amplitude_deg: 68.92426467002466
    alpha_midstroke_deg: 24.55852818337874
    flip_phase_deg: -21.86030818482773
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.26596235180785666, 0.015229712543787086]
    - [0.26596235180785666, -0.015229712543787086]
    - [0.0003662949801274407, 0.0]
    - [9.617906773931582e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.008058410718135e-05}
  stable: true
  collocation_multipliers:
  - [0.26596235180785666, 0.015229712543787086]
  - [0.26596235180785666, -0.015229712543787086]
  - [0.0003662949801274407, 0.0]
  - [9.617906773931582e-07, 0.0]
  arclength: 41.17429867583729
  newton_iterations: 5
- parameter: 11.489791476539652
  frequency_hz: 11.4897914765
  initial_state: [-0.6195984598017257, -0.9260135025121814, 76.37621669538375, -49.11375763849302]
  metrics:
    stroke_amplitude_deg: 72.1893531460461
    mean_lift_N: 0.04726813584342147
    mean_lift_gf: 4.820008447678001
    mean_drag_N: 0.02741625020969406
    lift_to_drag: 1.7240919338673097
    lift_coefficient: 1.3034982475227284
    aero_power_W: 0.19431377244134407
    damping_power_W: 0.0025992678493881654
    input_power_W: 0.1969234390911559
    rotation_amplitude_deg: 68.90060973814732
    alpha_midstroke_deg: 24.57713400677747
    flip_phase_deg: -21.745616163254873
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.35991660925980395, 0.0]
    - [0.2270702981706281, 0.0]
    - [0.004547906430300063, 0.0]
    - [7.620389755887664e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.280631128347758e-05}
  stable: true
  collocation_multipliers:
  - [0.35991660925980395, 0.0]
  - [0.2270702981706281, 0.0]
  - [0.004547906430300063, 0.0]
  - [7.620389755887664e-08, 0.0]
  arclength: 41.40686030208093
  newton_iterations: 6
- parameter: 11.514599570234484
  frequency_hz: 11.5145995702
  initial_state: [-0.6266305636858374, -0.9179916859470028, 75.32850933356221, -38.90636417620595]
  metrics:
    stroke_amplitude_deg: 71.58998658226432
    mean_lift_N: 0.04679786880650234
    mean_lift_gf: 4.772054555480448
    mean_drag_N: 0.027252340630180786
    lift_to_drag: 1.7172054848997347
    lift_coefficient: 1.3065812015406901
    aero_power_W: 0.19144849068502984
    damping_power_W: 0.0025837254921292677
    input_power_W: 0.19404878228759667
    rotation_amplitude_deg: 68.8714340704156
    alpha_midstroke_deg: 24.627955671046774
    flip_phase_deg: -21.572074434394384
    flip_duration: 0.153
    floquet_multipliers:
    - [0.31771582179131796, 0.0]
    - [0.24373888698898422, 0.0]
    - [7.0305531378646985e-06, 1.9226088496908232e-05]
    - [7.0305531378646985e-06, -1.9226088496908232e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.537085490706273e-05}
  stable: true
  collocation_multipliers:
  - [0.31771582179131796, 0.0]
  - [0.24373888698898422, 0.0]
  - [7.0305531378646985e-06, 1.9226088496908232e-05]
  - [7.0305531378646985e-06, -1.9226088496908232e-05]
  arclength: 41.639421928324566
  newton_iterations: 6
- parameter: 11.539901280101352
  frequency_hz: 11.5399012801
  initial_state: [-0.6335743832727035, -0.9113669271399105, 74.23067508041287, -27.974991387275345]
  metrics:
    stroke_amplitude_deg: 70.96441122449286
    mean_lift_N: 0.04629359664468618
    mean_lift_gf: 4.720633105564712
    mean_drag_N: 0.027075911327638646
    lift_to_drag: 1.7097705811080284
    lift_coefficient: 1.3096284456016554
    aero_power_W: 0.18845499061814475
    damping_power_W: 0.002569525977865802
    input_power_W: 0.19102998002930244
    rotation_amplitude_deg: 68.84425002792254
    alpha_midstroke_deg: 24.654463419665152
    flip_phase_deg: -21.39413432538581
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.3787007919221771, 0.0]
    - [0.2892829175638214, 0.0]
    - [0.03352952849987084, 0.0]
    - [1.009655085363402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8599873648372486e-05}
  stable: true
  collocation_multipliers:
  - [0.3787007919221771, 0.0]
  - [0.2892829175638214, 0.0]
  - [0.03352952849987084, 0.0]
  - [1.009655085363402e-08, 0.0]
  arclength: 41.8719835545682
  newton_iterations: 6
- parameter: 11.561729028855169
  frequency_hz: 11.5617290289
  initial_state: [-0.6395706974917688, -0.9071447159831981, 73.28292408601813, -17.683432528295313]
  metrics:
    stroke_amplitude_deg: 70.43470901298686
    mean_lift_N: 0.045842676685655906
    mean_lift_gf: 4.6746520662668605
    mean_drag_N: 0.02690413504088235
    lift_to_drag: 1.7039267984640791
    lift_coefficient: 1.3114855681921174
    aero_power_W: 0.18586030585689817
    damping_power_W: 0.0025601687251544354
    input_power_W: 0.18842849971157097
    rotation_amplitude_deg: 68.82560401310045
    alpha_midstroke_deg: 24.664218916880678
    flip_phase_deg: -21.284410613988378
    flip_duration: 0.157
    floquet_multipliers:
    - [0.4231146437123128, 0.0]
    - [0.2715518782571597, 0.0]
    - [0.06668603854460961, 0.0]
    - [5.407673425596273e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.25897862088263e-05}
  stable: true
  collocation_multipliers:
  - [0.4231146437123128, 0.0]
  - [0.2715518782571597, 0.0]
  - [0.06668603854460961, 0.0]
  - [5.407673425596273e-09, 0.0]
  arclength: 42.10454518081184
  newton_iterations: 5
- parameter: 11.57506537316954
  frequency_hz: 11.5750653732
  initial_state: [-0.6432766510677869, -0.9053814500427488, 72.70324897570147, -10.785660583450948]
  metrics:
    stroke_amplitude_deg: 70.11667643593375
    mean_lift_N: 0.04555672953665066
    mean_lift_gf: 4.645493571877314
    mean_drag_N: 0.026785892404024618
    lift_to_drag: 1.7007732596508787
    lift_coefficient: 1.31212605964821
    aero_power_W: 0.18426405280759833
    damping_power_W: 0.0025562347355257238
    input_power_W: 0.1868394329036714
    rotation_amplitude_deg: 68.80976059733563
    alpha_midstroke_deg: 24.613986931259216
    flip_phase_deg: -21.250450157811745
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.33179812551490306, 0.0]
    - [0.23424059810524345, 0.0]
    - [0.0026506481776181682, 0.0]
    - [2.1790378994913294e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010246959247195631}
  stable: true
  collocation_multipliers:
  - [0.33179812551490306, 0.0]
  - [0.23424059810524345, 0.0]
  - [0.0026506481776181682, 0.0]
  - [2.1790378994913294e-07, 0.0]
  arclength: 42.255710237870204
  newton_iterations: 5
- parameter: 11.589551160220982
  frequency_hz: 11.5895511602
  initial_state: [-0.6473482442158018, -0.9039790528286464, 72.02591286542354, -1.9993273435611252]
  metrics:
    stroke_amplitude_deg: 69.74717109699618
    mean_lift_N: 0.045198073785866974
    mean_lift_gf: 4.608920863482124
    mean_drag_N: 0.026634805391600833
    lift_to_drag: 1.6969552854371515
    lift_coefficient: 1.3123391013915173
    aero_power_W: 0.1824237172581852
    damping_power_W: 0.0025557530134703195
    input_power_W: 0.1849776555677738
    rotation_amplitude_deg: 68.80430034162232
    alpha_midstroke_deg: 24.63842212679761
    flip_phase_deg: -21.261978051454896
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.6263402236339397, 0.0]
    - [0.1995804756191742, 0.0]
    - [0.0016637330434207097, 0.0]
    - [2.403773620234924e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.810395078080222e-06}
  stable: true
  collocation_multipliers:
  - [0.6263402236339397, 0.0]
  - [0.1995804756191742, 0.0]
  - [0.0016637330434207097, 0.0]
  - [2.403773620234924e-07, 0.0]
  arclength: 42.452224812046076
  newton_iterations: 5
- parameter: 11.603783076648597
  frequency_hz: 11.6037830766
  initial_state: [-0.6519258811944681, -0.9042634470846584, 71.32161257044099, 10.577063881087408]
  metrics:
    stroke_amplitude_deg: 69.38456711322026
    mean_lift_N: 0.04475914329322239
    mean_lift_gf: 4.564162409510117
    mean_drag_N: 0.02641088263908234
    lift_to_drag: 1.6947234935264388
    lift_coefficient: 1.3099941839772447
    aero_power_W: 0.18050105512072817
    damping_power_W: 0.00256552610072678
    input_power_W: 0.18305012868928164
    rotation_amplitude_deg: 68.80300940729279
    alpha_midstroke_deg: 24.68681299085346
    flip_phase_deg: -21.487365923077625
    flip_duration: 0.155
    floquet_multipliers:
    - [0.5679331098385025, 0.0]
    - [0.1062182919581667, 0.09436299281868321]
    - [0.1062182919581667, -0.09436299281868321]
    - [4.835490303142276e-09, 0.0]
    stable: true
    periodicity_residual: 0.005211690281897783
  verification: {status: verified, energy_balance_error: -8.987992683272172e-05}
  stable: true
  collocation_multipliers:
  - [2.6363437292466054, 0.0]
  - [0.13334098789490195, 0.09329963440970288]
  - [0.13334098789490195, -0.09329963440970288]
  - [8.1705846941752e-10, 0.0]
  arclength: 42.70769375847471
  newton_iterations: 6
- parameter: 11.608419917405875
  frequency_hz: 11.6084199174
  initial_state: [-0.6538233927145324, -0.9059990865497575, 71.12164471424235, 16.953394785095348]
  metrics:
    stroke_amplitude_deg: 69.29641897403967
    mean_lift_N: 0.04459053141426591
    mean_lift_gf: 4.546968782842858
    mean_drag_N: 0.026291303833189485
    lift_to_drag: 1.696018261292007
    lift_coefficient: 1.3073365873343465
    aero_power_W: 0.17991297758262872
    damping_power_W: 0.0025744446008032704
    input_power_W: 0.18250102184449463
    rotation_amplitude_deg: 68.81008258085214
    alpha_midstroke_deg: 24.716895237789235
    flip_phase_deg: -21.714164895848427
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.8226862845243473, 0.0]
    - [0.15961558237808737, 0.1597466977554838]
    - [0.15961558237808737, -0.1597466977554838]
    - [1.4045331464137017e-09, 0.0]
    stable: true
    periodicity_residual: 0.0020154481496117847
  verification: {status: verified, energy_balance_error: 7.451827351530813e-05}
  stable: true
  collocation_multipliers:
  - [0.28561637939045387, 0.0]
  - [0.07690303179858013, 0.2315840549822593]
  - [0.07690303179858013, -0.2315840549822593]
  - [3.535072737246181e-09, 0.0]
  arclength: 42.83542823168903
  newton_iterations: 6
- parameter: 11.606172375530585
  frequency_hz: 11.6061723755
  initial_state: [-0.654096510738196, -0.9074641636514558, 71.12540232089734, 23.0672394018313]
  metrics:
    stroke_amplitude_deg: 69.32435699185282
    mean_lift_N: 0.04446476867536961
    mean_lift_gf: 4.534144552458751
    mean_drag_N: 0.026177032068202724
    lift_to_drag: 1.6986176492246814
    lift_coefficient: 1.3031033926648041
    aero_power_W: 0.1799500613587453
    damping_power_W: 0.002591832172488193
    input_power_W: 0.1825323354387411
    rotation_amplitude_deg: 68.83004292108613
    alpha_midstroke_deg: 24.69068788453219
    flip_phase_deg: -22.113310604033334
    flip_duration: 0.151
    floquet_multipliers:
    - [0.29125448730227665, 0.3591808886147675]
    - [0.29125448730227665, -0.3591808886147675]
    - [0.2747916822243328, 0.0]
    - [9.81017372842101e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.236383169828854e-05}
  stable: true
  collocation_multipliers:
  - [0.29125448730227665, 0.3591808886147675]
  - [0.29125448730227665, -0.3591808886147675]
  - [0.2747916822243328, 0.0]
  - [9.81017372842101e-10, 0.0]
  arclength: 42.96316270490335
  newton_iterations: 5
- parameter: 11.614824670569066
  frequency_hz: 11.6148246706
  initial_state: [-0.6558640565251201, -0.9104623489729996, 70.7295010620403, 31.44708249348499]
  metrics:
    stroke_amplitude_deg: 69.09037140143236
    mean_lift_N: 0.044198179878010585
    mean_lift_gf: 4.506960060572222
    mean_drag_N: 0.026038720752703356
    lift_to_drag: 1.6974021226992075
    lift_coefficient: 1.302136716477707
    aero_power_W: 0.17884066201850982
    damping_power_W: 0.0025933569448487086
    input_power_W: 0.18142109182253685
    rotation_amplitude_deg: 68.8292584230018
    alpha_midstroke_deg: 24.73027147920952
    flip_phase_deg: -22.303240776041285
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.28359034650280296, 0.02029825373115709]
    - [0.28359034650280296, -0.02029825373115709]
    - [-1.6196349934638536e-05, 2.3163224478646197e-05]
    - [-1.6196349934638536e-05, -2.3163224478646197e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.125489485158173e-05}
  stable: true
  collocation_multipliers:
  - [0.28359034650280296, 0.02029825373115709]
  - [0.28359034650280296, -0.02029825373115709]
  - [-1.6196349934638536e-05, 2.3163224478646197e-05]
  - [-1.6196349934638536e-05, -2.3163224478646197e-05]
  arclength: 43.12921752008196
  newton_iterations: 5
- parameter: 11.641225905274643
  frequency_hz: 11.6412259053
  initial_state: [-0.6603359470924564, -0.916027903212462, 69.62680238458414, 43.468070698250216]
  metrics:
    stroke_amplitude_deg: 68.41241831598396
    mean_lift_N: 0.043674784726847854
    mean_lift_gf: 4.453588608428755
    mean_drag_N: 0.025861022390639463
    lift_to_drag: 1.6888266854699518
    lift_coefficient: 1.3063995580937187
    aero_power_W: 0.1757424893691203
    damping_power_W: 0.0025727164805197577
    input_power_W: 0.17829683387054013
    rotation_amplitude_deg: 68.79785914872053
    alpha_midstroke_deg: 24.685658657001923
    flip_phase_deg: -22.108144113294983
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.3841880543213133, 0.0]
    - [0.23574660935615177, 0.0]
    - [-9.91811241027734e-07, 2.9166407768310964e-05]
    - [-9.91811241027734e-07, -2.9166407768310964e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001030415330496626}
  stable: true
  collocation_multipliers:
  - [0.3841880543213133, 0.0]
  - [0.23574660935615177, 0.0]
  - [-9.91811241027734e-07, 2.9166407768310964e-05]
  - [-9.91811241027734e-07, -2.9166407768310964e-05]
  arclength: 43.345088779814155
  newton_iterations: 6
- parameter: 11.66850888049121
  frequency_hz: 11.6685088805
  initial_state: [-0.6648768198113799, -0.923468311326963, 68.49754056590564, 55.60302889715795]
  metrics:
    stroke_amplitude_deg: 67.72505364509642
    mean_lift_N: 0.043140172631891835
    mean_lift_gf: 4.39907334634068
    mean_drag_N: 0.025677971639271404
    lift_to_drag: 1.6800459646085937
    lift_coefficient: 1.3105844544815641
    aero_power_W: 0.17255625931020954
    damping_power_W: 0.0025524583137062663
    input_power_W: 0.17509263685085658
    rotation_amplitude_deg: 68.76381545455752
    alpha_midstroke_deg: 24.740074643261906
    flip_phase_deg: -21.879869929615847
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.36697980864851837, 0.0]
    - [0.2515882270548079, 0.0]
    - [0.004523798602471378, 0.0]
    - [2.2164092352438214e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.184151514566783e-05}
  stable: true
  collocation_multipliers:
  - [0.36697980864851837, 0.0]
  - [0.2515882270548079, 0.0]
  - [0.004523798602471378, 0.0]
  - [2.2164092352438214e-07, 0.0]
  arclength: 43.56096003954635
  newton_iterations: 6
- parameter: 11.693377686077085
  frequency_hz: 11.6933776861
  initial_state: [-0.6688613140257016, -0.9322261730054239, 67.46943518209133, 67.01702509913638]
  metrics:
    stroke_amplitude_deg: 67.10041165719932
    mean_lift_N: 0.04264015798433596
    mean_lift_gf: 4.348086042056763
    mean_drag_N: 0.02550045224834903
    lift_to_drag: 1.6721334025398158
    lift_coefficient: 1.314017208039046
    aero_power_W: 0.16963968989131006
    damping_power_W: 0.0025361104714388856
    input_power_W: 0.17215928905809857
    rotation_amplitude_deg: 68.73451229719068
    alpha_midstroke_deg: 24.735278999402766
    flip_phase_deg: -21.68309630557248
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.3093851397860124, 0.16322315653917205]
    - [0.3093851397860124, -0.16322315653917205]
    - [0.1636076170820532, 0.0]
    - [5.266318287632871e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.590713774847552e-05}
  stable: true
  collocation_multipliers:
  - [0.3093851397860124, 0.16322315653917205]
  - [0.3093851397860124, -0.16322315653917205]
  - [0.1636076170820532, 0.0]
  - [5.266318287632871e-09, 0.0]
  arclength: 43.77683129927855
  newton_iterations: 5
- parameter: 11.708343672688095
  frequency_hz: 11.7083436727
  initial_state: [-0.6713105749021876, -0.9388799642165861, 66.86459217937569, 74.3274199377201]
  metrics:
    stroke_amplitude_deg: 66.73616077449581
    mean_lift_N: 0.04233668556707379
    mean_lift_gf: 4.31714046764938
    mean_drag_N: 0.025382485187521255
    lift_to_drag: 1.6679487943870719
    lift_coefficient: 1.3155763736068478
    aero_power_W: 0.1678958212992067
    damping_power_W: 0.002527862057891541
    input_power_W: 0.17042139070186896
    rotation_amplitude_deg: 68.71693196462613
    alpha_midstroke_deg: 24.711547651380346
    flip_phase_deg: -21.59099003410476
    flip_duration: 0.163
    floquet_multipliers:
    - [0.34294619726423714, 0.0]
    - [0.2364456423137058, 0.0]
    - [0.002102544761248478, 0.0]
    - [6.730295266086128e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3452860699170224e-05}
  stable: true
  collocation_multipliers:
  - [0.34294619726423714, 0.0]
  - [0.2364456423137058, 0.0]
  - [0.002102544761248478, 0.0]
  - [6.730295266086128e-07, 0.0]
  arclength: 43.91714761810447
  newton_iterations: 6
- parameter: 11.722438818304436
  frequency_hz: 11.7224388183
  initial_state: [-0.6736326207724814, -0.9462196011544532, 66.29308249354067, 81.76302485806143]
  metrics:
    stroke_amplitude_deg: 66.39384702407315
    mean_lift_N: 0.04203954452061044
    mean_lift_gf: 4.286840513387389
    mean_drag_N: 0.025263489955837083
    lift_to_drag: 1.6640434316121586
    lift_coefficient: 1.3166761129944367
    aero_power_W: 0.16624299470999476
    damping_power_W: 0.002521730230571709
    input_power_W: 0.16877045401571994
    rotation_amplitude_deg: 68.70393070740623
    alpha_midstroke_deg: 24.76497480668226
    flip_phase_deg: -21.5260389566799
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.34063500219102183, 0.11331129507881611]
    - [0.34063500219102183, -0.11331129507881611]
    - [0.04440130881899761, 0.0]
    - [2.091751265292826e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.394596042820591e-05}
  stable: true
  collocation_multipliers:
  - [0.34063500219102183, 0.11331129507881611]
  - [0.34063500219102183, -0.11331129507881611]
  - [0.04440130881899761, 0.0]
  - [2.091751265292826e-08, 0.0]
  arclength: 44.0574639369304
  newton_iterations: 5
- parameter: 11.738114110058705
  frequency_hz: 11.7381141101
  initial_state: [-0.6760952777458167, -0.9561748760159262, 65.59348091369883, 91.70323560144232]
  metrics:
    stroke_amplitude_deg: 65.97254440396797
    mean_lift_N: 0.04164945645581583
    mean_lift_gf: 4.247062600971365
    mean_drag_N: 0.025108084128017818
    lift_to_drag: 1.6588066314999992
    lift_coefficient: 1.3176461176519034
    aero_power_W: 0.16424106928832713
    damping_power_W: 0.002518239691806332
    input_power_W: 0.16673663815032894
    rotation_amplitude_deg: 68.69217037764253
    alpha_midstroke_deg: 24.755234908407772
    flip_phase_deg: -21.489531645508816
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.389113610544049, 0.0]
    - [0.29294462808522004, 0.0]
    - [0.0010585690723993336, 0.0]
    - [1.1250089160954837e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013596789557484865}
  stable: true
  collocation_multipliers:
  - [0.389113610544049, 0.0]
  - [0.29294462808522004, 0.0]
  - [0.0010585690723993336, 0.0]
  - [1.1250089160954837e-06, 0.0]
  arclength: 44.2398751514041
  newton_iterations: 6
- parameter: 11.752457813977916
  frequency_hz: 11.752457814
  initial_state: [-0.6787856204709631, -0.9686980577513288, 65.03414695091188, 101.96888160427851]
  metrics:
    stroke_amplitude_deg: 65.6426371520634
    mean_lift_N: 0.04131263747914643
    mean_lift_gf: 4.212716623836522
    mean_drag_N: 0.02494169655851762
    lift_to_drag: 1.6563683782384127
    lift_coefficient: 1.3169401879178315
    aero_power_W: 0.1625272708649898
    damping_power_W: 0.00251808771235354
    input_power_W: 0.1650601589161209
    rotation_amplitude_deg: 68.67911675786756
    alpha_midstroke_deg: 24.74428891688988
    flip_phase_deg: -21.55093434773064
    flip_duration: 0.163
    floquet_multipliers:
    - [0.317042344537968, 0.0]
    - [0.22690920973414222, 0.0]
    - [0.007717945847605683, 0.0]
    - [2.718965244374765e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.966633059581329e-05}
  stable: true
  collocation_multipliers:
  - [0.317042344537968, 0.0]
  - [0.22690920973414222, 0.0]
  - [0.007717945847605683, 0.0]
  - [2.718965244374765e-07, 0.0]
  arclength: 44.4222863658778
  newton_iterations: 5
- parameter: 11.761918591548824
  frequency_hz: 11.7619185915
  initial_state: [-0.6810886790716691, -0.9867765051333146, 64.57972588371968, 116.79674474642006]
  metrics:
    stroke_amplitude_deg: 65.37037207043439
    mean_lift_N: 0.040920237200903674
    mean_lift_gf: 4.172702931266404
    mean_drag_N: 0.024724622834231255
    lift_to_drag: 1.6550398958664632
    lift_coefficient: 1.3132048003882248
    aero_power_W: 0.16107030448166573
    damping_power_W: 0.002533201792810801
    input_power_W: 0.1635854707206028
    rotation_amplitude_deg: 68.68766112302997
    alpha_midstroke_deg: 24.8270381064301
    flip_phase_deg: -21.88360003294029
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.26764146390757365, 0.0]
    - [0.05368237073503985, 0.188579764109276]
    - [0.05368237073503985, -0.188579764109276]
    - [1.6307476249174837e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011025156326094113}
  stable: true
  collocation_multipliers:
  - [0.26764146390757365, 0.0]
  - [0.05368237073503985, 0.188579764109276]
  - [0.05368237073503985, -0.188579764109276]
  - [1.6307476249174837e-08, 0.0]
  arclength: 44.659420944693615
  newton_iterations: 7
- parameter: 11.763826318707766
  frequency_hz: 11.7638263187
  initial_state: [-0.6822996340982924, -0.9996004673926578, 64.52095841672465, 126.21172253107305]
  metrics:
    stroke_amplitude_deg: 65.3347766886754
    mean_lift_N: 0.04075752850329763
    mean_lift_gf: 4.156111261572263
    mean_drag_N: 0.02459235589546947
    lift_to_drag: 1.6573250922578828
    lift_coefficient: 1.308984132642052
    aero_power_W: 0.1607085574711189
    damping_power_W: 0.0025471933722207773
    input_power_W: 0.1632577703317225
    rotation_amplitude_deg: 68.69935433710425
    alpha_midstroke_deg: 24.791610098899834
    flip_phase_deg: -22.23376018950096
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.4798967682585692, 0.0]
    - [0.2520888811152805, 0.3200151525176443]
    - [0.2520888811152805, -0.3200151525176443]
    - [2.2565629829201576e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2369937300568255e-05}
  stable: true
  collocation_multipliers:
  - [0.4798967682585692, 0.0]
  - [0.2520888811152805, 0.3200151525176443]
  - [0.2520888811152805, -0.3200151525176443]
  - [2.2565629829201576e-09, 0.0]
  arclength: 44.801701691983105
  newton_iterations: 5
- parameter: 11.761584430809714
  frequency_hz: 11.7615844308
  initial_state: [-0.6825851355176299, -1.008486317951559, 64.61695154994557, 132.7526545533927]
  metrics:
    stroke_amplitude_deg: 65.38429194460322
    mean_lift_N: 0.04068547083493737
    mean_lift_gf: 4.148763424302628
    mean_drag_N: 0.02450771572265501
    lift_to_drag: 1.6601086488581875
    lift_coefficient: 1.3051890039501384
    aero_power_W: 0.16083380083225557
    damping_power_W: 0.002560586979911098
    input_power_W: 0.16339628803981893
    rotation_amplitude_deg: 68.71513762720411
    alpha_midstroke_deg: 24.8357656851955
    flip_phase_deg: -22.56796646438646
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.13475375620959873, 0.31607786436515023]
    - [0.13475375620959873, -0.31607786436515023]
    - [0.32752964595587875, 0.0]
    - [4.790330885770586e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1629564386409879e-05}
  stable: true
  collocation_multipliers:
  - [0.13475375620959873, 0.31607786436515023]
  - [0.13475375620959873, -0.31607786436515023]
  - [0.32752964595587875, 0.0]
  - [4.790330885770586e-09, 0.0]
  arclength: 44.89418417772127
  newton_iterations: 4
- parameter: 11.76557535676078
  frequency_hz: 11.7655753568
  initial_state: [-0.6830856582076786, -1.020216117984272, 64.49356078434514, 140.69522578784864]
  metrics:
    stroke_amplitude_deg: 65.28010364409137
    mean_lift_N: 0.04052199122411246
    mean_lift_gf: 4.13209314333768
    mean_drag_N: 0.02440059884126293
    lift_to_drag: 1.6606965873143757
    lift_coefficient: 1.303212806961877
    aero_power_W: 0.16032320373230738
    damping_power_W: 0.0025652843452665694
    input_power_W: 0.16290074353699358
    rotation_amplitude_deg: 68.71906735511953
    alpha_midstroke_deg: 24.868578086323097
    flip_phase_deg: -22.808966868762965
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.3031664211887581, 0.19744513855404194]
    - [0.3031664211887581, -0.19744513855404194]
    - [3.460186950043753e-05, 1.694836645112006e-05]
    - [3.460186950043753e-05, -1.694836645112006e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.523267944350333e-05}
  stable: true
  collocation_multipliers:
  - [0.3031664211887581, 0.19744513855404194]
  - [0.3031664211887581, -0.19744513855404194]
  - [3.460186950043753e-05, 1.694836645112006e-05]
  - [3.460186950043753e-05, -1.694836645112006e-05]
  arclength: 45.01441140918089
  newton_iterations: 5
- parameter: 11.782930871256028
  frequency_hz: 11.7829308713
  initial_state: [-0.6838599303442352, -1.0332120281803157, 63.81730540994688, 148.7679663926863]
  metrics:
    stroke_amplitude_deg: 64.80991789413535
    mean_lift_N: 0.04016479122702449
    mean_lift_gf: 4.095668880507053
    mean_drag_N: 0.024284205073525363
    lift_to_drag: 1.653947127584264
    lift_coefficient: 1.3066777108740857
    aero_power_W: 0.15834849063888315
    damping_power_W: 0.0025501703992650082
    input_power_W: 0.16088299975944254
    rotation_amplitude_deg: 68.70098261737495
    alpha_midstroke_deg: 24.875466406839383
    flip_phase_deg: -22.693100038991787
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.25643199869115774, 0.2486923266670742]
    - [0.25643199869115774, -0.2486923266670742]
    - [0.22169934706117878, 0.0]
    - [7.336400960476615e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.734576511526604e-05}
  stable: true
  collocation_multipliers:
  - [0.25643199869115774, 0.2486923266670742]
  - [0.25643199869115774, -0.2486923266670742]
  - [0.22169934706117878, 0.0]
  - [7.336400960476615e-09, 0.0]
  arclength: 45.17070681007839
  newton_iterations: 4
- parameter: 11.796386851498175
  frequency_hz: 11.7963868515
  initial_state: [-0.6848306616408593, -1.0429159066813962, 63.334624775611886, 154.09047239074073]
  metrics:
    stroke_amplitude_deg: 64.48543126661461
    mean_lift_N: 0.03992382320542609
    mean_lift_gf: 4.071096980663742
    mean_drag_N: 0.024198192971572493
    lift_to_drag: 1.6498679571787747
    lift_coefficient: 1.3089512276828281
    aero_power_W: 0.1569000639332845
    damping_power_W: 0.0025383624418604924
    input_power_W: 0.15944592472035168
    rotation_amplitude_deg: 68.68094694141189
    alpha_midstroke_deg: 24.816912293748867
    flip_phase_deg: -22.583268100250336
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.28198090263732156, 0.21518725473166495]
    - [0.28198090263732156, -0.21518725473166495]
    - [0.10074781567694907, 0.0]
    - [1.8210279043683145e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.702751242987945e-05}
  stable: true
  collocation_multipliers:
  - [0.28198090263732156, 0.21518725473166495]
  - [0.28198090263732156, -0.21518725473166495]
  - [0.10074781567694907, 0.0]
  - [1.8210279043683145e-08, 0.0]
  arclength: 45.27229882066177
  newton_iterations: 4
- parameter: 11.813317521557064
  frequency_hz: 11.8133175216
  initial_state: [-0.6856986209530135, -1.0544990138006334, 62.696944649995565, 160.336805562589]
  metrics:
    stroke_amplitude_deg: 64.05298569240759
    mean_lift_N: 0.039606831024320076
    mean_lift_gf: 4.038772774017638
    mean_drag_N: 0.024095683940572966
    lift_to_drag: 1.6437313471575306
    lift_coefficient: 1.3123816693436687
    aero_power_W: 0.1550330831338593
    damping_power_W: 0.0025231686375125906
    input_power_W: 0.15756241427134138
    rotation_amplitude_deg: 68.65671967746913
    alpha_midstroke_deg: 24.818464527877097
    flip_phase_deg: -22.41306640658901
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.2783981476195842, 0.2129672391961151]
    - [0.2783981476195842, -0.2129672391961151]
    - [0.1321052106053158, 0.0]
    - [1.5870180223003754e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.911148479150564e-05}
  stable: true
  collocation_multipliers:
  - [0.2783981476195842, 0.2129672391961151]
  - [0.2783981476195842, -0.2129672391961151]
  - [0.1321052106053158, 0.0]
  - [1.5870180223003754e-08, 0.0]
  arclength: 45.40436843442016
  newton_iterations: 4
- parameter: 11.835639780318504
  frequency_hz: 11.8356397803
  initial_state: [-0.6867322692766324, -1.0706928845043877, 61.84630953102432, 168.8252316312973]
  metrics:
    stroke_amplitude_deg: 63.47631410975789
    mean_lift_N: 0.03917322372580084
    mean_lift_gf: 3.9945571347810764
    mean_drag_N: 0.023955431985162416
    lift_to_drag: 1.6352543235314674
    lift_coefficient: 1.3167247690697972
    aero_power_W: 0.15254568809230648
    damping_power_W: 0.002504621263866886
    input_power_W: 0.15504080308339893
    rotation_amplitude_deg: 68.62907846803303
    alpha_midstroke_deg: 24.872713265097357
    flip_phase_deg: -22.18789650699345
    flip_duration: 0.16625
    floquet_multipliers:
    - [0.29683271420982316, 0.16828613489178823]
    - [0.29683271420982316, -0.16828613489178823]
    - [0.030965772361414057, 0.0]
    - [7.932029176758494e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.131465127487554e-05}
  stable: true
  collocation_multipliers:
  - [0.29683271420982316, 0.16828613489178823]
  - [0.29683271420982316, -0.16828613489178823]
  - [0.030965772361414057, 0.0]
  - [7.932029176758494e-08, 0.0]
  arclength: 45.57605893230607
  newton_iterations: 5
- parameter: 11.864261206738396
  frequency_hz: 11.8642612067
  initial_state: [-0.6882620438042486, -1.0946118535378275, 60.79211672936377, 180.48242558136454]
  metrics:
    stroke_amplitude_deg: 62.76389781159045
    mean_lift_N: 0.038614310960628166
    mean_lift_gf: 3.937563893952386
    mean_drag_N: 0.023756409810118426
    lift_to_drag: 1.6254270434491918
    lift_coefficient: 1.3211728736673298
    aero_power_W: 0.14939454050826806
    damping_power_W: 0.0024845941102628897
    input_power_W: 0.15186820565225118
    rotation_amplitude_deg: 68.5969221173785
    alpha_midstroke_deg: 24.918938553639382
    flip_phase_deg: -21.94396581373297
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.2900021501451757, 0.1963347098818442]
    - [0.2900021501451757, -0.1963347098818442]
    - [0.07731165981387915, 0.0]
    - [3.450941745313704e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.196349119181594e-05}
  stable: true
  collocation_multipliers:
  - [0.2900021501451757, 0.1963347098818442]
  - [0.2900021501451757, -0.1963347098818442]
  - [0.07731165981387915, 0.0]
  - [3.450941745313704e-08, 0.0]
  arclength: 45.79925657955775
  newton_iterations: 6
- parameter: 11.877173694610297
  frequency_hz: 11.8771736946
  initial_state: [-0.688984412860402, -1.1067994157864494, 60.3261908906491, 186.13122957032948]
  metrics:
    stroke_amplitude_deg: 62.447594562697255
    mean_lift_N: 0.03835627409999738
    mean_lift_gf: 3.9112514569192722
    mean_drag_N: 0.023658109254302152
    lift_to_drag: 1.6212738595339107
    lift_coefficient: 1.3227913324361564
    aero_power_W: 0.14796976142961496
    damping_power_W: 0.0024768703186385
    input_power_W: 0.15044220983126788
    rotation_amplitude_deg: 68.57990944664667
    alpha_midstroke_deg: 24.909998679880886
    flip_phase_deg: -21.852613458022738
    flip_duration: 0.171
    floquet_multipliers:
    - [0.29139602013873755, 0.21118949163977513]
    - [0.29139602013873755, -0.21118949163977513]
    - [0.09179054272968949, 0.0]
    - [2.9468059695234395e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9392794685336226e-05}
  stable: true
  collocation_multipliers:
  - [0.29139602013873755, 0.21118949163977513]
  - [0.29139602013873755, -0.21118949163977513]
  - [0.09179054272968949, 0.0]
  - [2.9468059695234395e-08, 0.0]
  arclength: 45.91085540318359
  newton_iterations: 3
- parameter: 11.893282297955764
  frequency_hz: 11.893282298
  initial_state: [-0.689863717256835, -1.124077217200863, 59.739265549558255, 194.06784398045323]
  metrics:
    stroke_amplitude_deg: 62.045235154140435
    mean_lift_N: 0.03801399308952503
    mean_lift_gf: 3.8763485073419597
    mean_drag_N: 0.023523216112747315
    lift_to_drag: 1.6160202290079335
    lift_coefficient: 1.3244505195421983
    aero_power_W: 0.1461476650348147
    damping_power_W: 0.002469200825831398
    input_power_W: 0.14861322675964758
    rotation_amplitude_deg: 68.55971774352642
    alpha_midstroke_deg: 24.905608264936074
    flip_phase_deg: -21.763697311851868
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.29914302527178677, 0.16513041055550798]
    - [0.29914302527178677, -0.16513041055550798]
    - [0.01740735251531499, 0.0]
    - [1.9009918818202003e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4487059986863632e-05}
  stable: true
  collocation_multipliers:
  - [0.29914302527178677, 0.16513041055550798]
  - [0.29914302527178677, -0.16513041055550798]
  - [0.01740735251531499, 0.0]
  - [1.9009918818202003e-07, 0.0]
  arclength: 46.05593387389718
  newton_iterations: 5
- parameter: 11.902389725707147
  frequency_hz: 11.9023897257
  initial_state: [-0.6903896448042186, -1.1352773172695276, 59.41226133182095, 199.07416483768213]
  metrics:
    stroke_amplitude_deg: 61.817215353024764
    mean_lift_N: 0.03781054639253835
    mean_lift_gf: 3.8556027178025474
    mean_drag_N: 0.02344047272642607
    lift_to_drag: 1.6130453866620147
    lift_coefficient: 1.3250684577265586
    aero_power_W: 0.14510900450571135
    damping_power_W: 0.002466365609447474
    input_power_W: 0.14756435901884596
    rotation_amplitude_deg: 68.5548802177563
    alpha_midstroke_deg: 24.891374212679015
    flip_phase_deg: -21.73367840399759
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.31850141745868776, 0.16982062109997814]
    - [0.31850141745868776, -0.16982062109997814]
    - [0.0164293005073456, 0.0]
    - [1.9024742974809512e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.461894176937948e-05}
  stable: true
  collocation_multipliers:
  - [0.31850141745868776, 0.16982062109997814]
  - [0.31850141745868776, -0.16982062109997814]
  - [0.0164293005073456, 0.0]
  - [1.9024742974809512e-07, 0.0]
  arclength: 46.15023487986102
  newton_iterations: 4
- parameter: 11.91379264861027
  frequency_hz: 11.9137926486
  initial_state: [-0.6912096353406247, -1.151319468534741, 59.130318608017376, 197.04534077872478]
  metrics:
    stroke_amplitude_deg: 61.5408784613301
    mean_lift_N: 0.03755032206291256
    mean_lift_gf: 3.829067221009474
    mean_drag_N: 0.023323866544208392
    lift_to_drag: 1.609952706243587
    lift_coefficient: 1.325252952325488
    aero_power_W: 0.14380070827817634
    damping_power_W: 0.002464249350036307
    input_power_W: 0.14626231845133356
    rotation_amplitude_deg: 68.54542699206218
    alpha_midstroke_deg: 24.909271010876438
    flip_phase_deg: -21.733175259651777
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.2726542787846918, 0.11508565898545657]
    - [0.2726542787846918, -0.11508565898545657]
    - [-4.713124092177696e-05, 4.9481286964210386e-05]
    - [-4.713124092177696e-05, -4.9481286964210386e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.804413403970192e-05}
  stable: true
  collocation_multipliers:
  - [0.2726542787846918, 0.11508565898545657]
  - [0.2726542787846918, -0.11508565898545657]
  - [-4.713124092177696e-05, 4.9481286964210386e-05]
  - [-4.713124092177696e-05, -4.9481286964210386e-05]
  arclength: 46.272826187614
  newton_iterations: 4
- parameter: 11.926426242859137
  frequency_hz: 11.9264262429
  initial_state: [-0.692362927348585, -1.1714606879525307, 59.137790637654334, 168.00299816417953]
  metrics:
    stroke_amplitude_deg: 61.239974803495244
    mean_lift_N: 0.03723811494757301
    mean_lift_gf: 3.797230955277593
    mean_drag_N: 0.023169614956526585
    lift_to_drag: 1.6071961065146447
    lift_coefficient: 1.3243708076369813
    aero_power_W: 0.1423200273837659
    damping_power_W: 0.0024655010348239477
    input_power_W: 0.14479924794085602
    rotation_amplitude_deg: 68.53581606101298
    alpha_midstroke_deg: 24.8901191659551
    flip_phase_deg: -21.80896312016352
    flip_duration: 0.17025
    floquet_multipliers:
    - [0.20392961620662592, 0.09774952048676384]
    - [0.20392961620662592, -0.09774952048676384]
    - [0.0013494015856010653, 0.0]
    - [6.735912876434672e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.474857405187865e-05}
  stable: true
  collocation_multipliers:
  - [0.20392961620662592, 0.09774952048676384]
  - [0.20392961620662592, -0.09774952048676384]
  - [0.0013494015856010653, 0.0]
  - [6.735912876434672e-06, 0.0]
  arclength: 46.43219488769288
  newton_iterations: 6
- parameter: 11.934569370773866
  frequency_hz: 11.9345693708
  initial_state: [-0.6934419239328852, -1.187886767364429, 59.560852977790496, 107.17492222955319]
  metrics:
    stroke_amplitude_deg: 61.021370247577245
    mean_lift_N: 0.03695177733717581
    mean_lift_gf: 3.7680326449068553
    mean_drag_N: 0.02301297313467803
    lift_to_drag: 1.6056933244098535
    lift_coefficient: 1.3218144215259235
    aero_power_W: 0.14119755530884856
    damping_power_W: 0.0024742360083019437
    input_power_W: 0.14367688760407735
    rotation_amplitude_deg: 68.53677864785325
    alpha_midstroke_deg: 24.93732192692632
    flip_phase_deg: -22.02030399432169
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [0.5279867992529329, 0.0]
    - [0.09949737122538015, 0.12542139206559139]
    - [0.09949737122538015, -0.12542139206559139]
    - [3.817952950758915e-08, 0.0]
    stable: true
    periodicity_residual: 0.010423269216842192
  verification: {status: verified, energy_balance_error: 3.5470471359920684e-05}
  stable: true
  collocation_multipliers:
  - [1.0113285107877126, 0.0]
  - [0.108172863851417, 0.11934780599867124]
  - [0.108172863851417, -0.11934780599867124]
  - [2.019921017544776e-08, 0.0]
  arclength: 46.59156358777176
  newton_iterations: 6
- parameter: 11.936222120084716
  frequency_hz: 11.9362221201
  initial_state: [-0.6946120638550014, -1.1962294880233877, 60.408332554413505, 19.74958150177028]
  metrics:
    stroke_amplitude_deg: 60.95212582564895
    mean_lift_N: 0.03673724668378857
    mean_lift_gf: 3.746156606362883
    mean_drag_N: 0.022861098995102556
    lift_to_drag: 1.6069764052751203
    lift_coefficient: 1.3167631905146508
    aero_power_W: 0.14070800609143375
    damping_power_W: 0.002492128762524768
    input_power_W: 0.1431845044813283
    rotation_amplitude_deg: 68.553031654225
    alpha_midstroke_deg: 24.97414239761968
    flip_phase_deg: -22.43036031594012
    flip_duration: 0.16425
    floquet_multipliers:
    - [5.505883239032071, 0.0]
    - [0.14725096993195597, 0.18194996900258795]
    - [0.14725096993195597, -0.18194996900258795]
    - [1.8899320242037304e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001091624592118582}
  stable: false
  collocation_multipliers:
  - [5.505883239032071, 0.0]
  - [0.14725096993195597, 0.18194996900258795]
  - [0.14725096993195597, -0.18194996900258795]
  - [1.8899320242037304e-09, 0.0]
  arclength: 46.75093228785064
  newton_iterations: 5
- parameter: 11.988016947610353
  frequency_hz: 11.9880169476
  initial_state: [-0.6952330435765414, -1.1431099902039397, 61.0405023663559, -220.8365252750092]
  metrics:
    stroke_amplitude_deg: 59.674330155581664
    mean_lift_N: 0.035541790177002354
    mean_lift_gf: 3.624253968174897
    mean_drag_N: 0.02229506296457887
    lift_to_drag: 1.5941551828523262
    lift_coefficient: 1.3175953935926161
    aero_power_W: 0.13537880972271168
    damping_power_W: 0.0024738592077803295
    input_power_W: 0.1378662448859378
    rotation_amplitude_deg: 68.51691478706257
    alpha_midstroke_deg: 24.451965017422456
    flip_phase_deg: -22.93658342831465
    flip_duration: 0.169
    floquet_multipliers:
    - [0.26904669555140814, 0.2634635993170088]
    - [0.26904669555140814, -0.2634635993170088]
    - [0.07173258589588061, 0.0]
    - [8.176546690160535e-08, 0.0]
    stable: true
    periodicity_residual: 0.0020282823541810362
  verification: {status: verified, energy_balance_error: 9.847193166834824e-05}
  stable: true
  collocation_multipliers:
  - [0.291788295201724, 0.23155045534901214]
  - [0.291788295201724, -0.23155045534901214]
  - [0.04487119722537157, 0.0]
  - [1.3580048787898028e-07, 0.0]
  arclength: 46.80272711537627
  newton_iterations: 3
- parameter: 11.998192388207485
  frequency_hz: 11.9981923882
  initial_state: [-0.6947890663632225, -1.1359753125681897, 60.679220965667085, -222.99611080458274]
  metrics:
    stroke_amplitude_deg: 59.418700164229286
    mean_lift_N: 0.035363792073087014
    mean_lift_gf: 3.6061032129307167
    mean_drag_N: 0.022242353199895717
    lift_to_drag: 1.5899303349455316
    lift_coefficient: 1.3200593653663044
    aero_power_W: 0.13438603076103464
    damping_power_W: 0.0024643556844939664
    input_power_W: 0.13685426550777963
    rotation_amplitude_deg: 68.50306002790232
    alpha_midstroke_deg: 24.472237259421124
    flip_phase_deg: -22.822575362851502
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.2842856931810148, 0.24218038501392897]
    - [0.2842856931810148, -0.24218038501392897]
    - [0.03938157724618756, 0.0]
    - [1.50828911021498e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8344474588540333e-05}
  stable: true
  collocation_multipliers:
  - [0.2842856931810148, 0.24218038501392897]
  - [0.2842856931810148, -0.24218038501392897]
  - [0.03938157724618756, 0.0]
  - [1.50828911021498e-07, 0.0]
  arclength: 46.8700603911596
  newton_iterations: 3
- parameter: 12.011488944562727
  frequency_hz: 12.0114889446
  initial_state: [-0.6945331005429791, -1.1255472233356716, 60.19467275036, -223.45195808303575]
  metrics:
    stroke_amplitude_deg: 59.106779639639484
    mean_lift_N: 0.03514015416347409
    mean_lift_gf: 3.5832984927038374
    mean_drag_N: 0.02216598064889652
    lift_to_drag: 1.585319175365402
    lift_coefficient: 1.3226591657128612
    aero_power_W: 0.1331209801353906
    damping_power_W: 0.0024531387472594745
    input_power_W: 0.13558397485663906
    rotation_amplitude_deg: 68.48860034893178
    alpha_midstroke_deg: 24.482646678595206
    flip_phase_deg: -22.695250590420116
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.2648197941181993, 0.27374716963140844]
    - [0.2648197941181993, -0.27374716963140844]
    - [0.06684124886174965, 0.0]
    - [9.695052879553364e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.269276475645876e-05}
  stable: true
  collocation_multipliers:
  - [0.2648197941181993, 0.27374716963140844]
  - [0.2648197941181993, -0.27374716963140844]
  - [0.06684124886174965, 0.0]
  - [9.695052879553364e-08, 0.0]
  arclength: 46.957593649677925
  newton_iterations: 4
- parameter: 12.028776975569128
  frequency_hz: 12.0287769756
  initial_state: [-0.6938719535753388, -1.1126853811433066, 59.54495605653758, -223.56251275898438]
  metrics:
    stroke_amplitude_deg: 58.683001570665375
    mean_lift_N: 0.03483531795002545
    mean_lift_gf: 3.5522138497882
    mean_drag_N: 0.022068835701888573
    lift_to_drag: 1.5784846296646438
    lift_coefficient: 1.326370229740856
    aero_power_W: 0.13144417953984583
    damping_power_W: 0.0024384972940637633
    input_power_W: 0.13388527455469004
    rotation_amplitude_deg: 68.46272564192812
    alpha_midstroke_deg: 24.420864068422944
    flip_phase_deg: -22.512915132136854
    flip_duration: 0.17700000000000002
    floquet_multipliers:
    - [0.28624500205891923, 0.2205983964279079]
    - [0.28624500205891923, -0.2205983964279079]
    - [0.029026361808869798, 0.0]
    - [2.6657616613027876e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.940258769375694e-05}
  stable: true
  collocation_multipliers:
  - [0.28624500205891923, 0.2205983964279079]
  - [0.28624500205891923, -0.2205983964279079]
  - [0.029026361808869798, 0.0]
  - [2.6657616613027876e-07, 0.0]
  arclength: 47.07138688575175
  newton_iterations: 4
- parameter: 12.051207656245113
  frequency_hz: 12.0512076562
  initial_state: [-0.6932869781258617, -1.094333499563935, 58.72009034422299, -223.93741909953548]
  metrics:
    stroke_amplitude_deg: 58.152761663957264
    mean_lift_N: 0.034440604218546125
    mean_lift_gf: 3.5119642506407516
    mean_drag_N: 0.02193020161312449
    lift_to_drag: 1.5704645504916188
    lift_coefficient: 1.330397760396536
    aero_power_W: 0.12929423594215927
    damping_power_W: 0.0024220103241923713
    input_power_W: 0.13171921583365603
    rotation_amplitude_deg: 68.43666126455156
    alpha_midstroke_deg: 24.459121150920733
    flip_phase_deg: -22.306865134230648
    flip_duration: 0.18
    floquet_multipliers:
    - [0.27712954320878114, 0.23643332082942298]
    - [0.27712954320878114, -0.23643332082942298]
    - [0.03603915607541906, 0.0]
    - [2.3520116961732743e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2544677977265677e-05}
  stable: true
  collocation_multipliers:
  - [0.27712954320878114, 0.23643332082942298]
  - [0.27712954320878114, -0.23643332082942298]
  - [0.03603915607541906, 0.0]
  - [2.3520116961732743e-07, 0.0]
  arclength: 47.21931809264772
  newton_iterations: 5
- parameter: 12.064759680166835
  frequency_hz: 12.0647596802
  initial_state: [-0.6929446219420357, -1.0825382169159221, 58.22284990863336, -224.2146835698816]
  metrics:
    stroke_amplitude_deg: 57.83325424705496
    mean_lift_N: 0.03419543593936672
    mean_lift_gf: 3.4869640437220375
    mean_drag_N: 0.021841712689054146
    lift_to_drag: 1.5656023145338587
    lift_coefficient: 1.332564083908828
    aero_power_W: 0.12799115534312128
    damping_power_W: 0.0024131990428650175
    input_power_W: 0.13040493303479192
    rotation_amplitude_deg: 68.41956418194724
    alpha_midstroke_deg: 24.412140612767722
    flip_phase_deg: -22.193493257653568
    flip_duration: 0.18175
    floquet_multipliers:
    - [0.270136698838624, 0.2544135312337092]
    - [0.270136698838624, -0.2544135312337092]
    - [0.044798160836886085, 0.0]
    - [1.803436758844497e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4373229766650905e-06}
  stable: true
  collocation_multipliers:
  - [0.270136698838624, 0.2544135312337092]
  - [0.270136698838624, -0.2544135312337092]
  - [0.044798160836886085, 0.0]
  - [1.803436758844497e-07, 0.0]
  arclength: 47.3154733771301
  newton_iterations: 4
- parameter: 12.081919683942864
  frequency_hz: 12.0819196839
  initial_state: [-0.6926397606680372, -1.0661339155116771, 57.600069356188634, -224.72089876163952]
  metrics:
    stroke_amplitude_deg: 57.43521020967581
    mean_lift_N: 0.03387914479219387
    mean_lift_gf: 3.4547113226426838
    mean_drag_N: 0.021719725686454017
    lift_to_drag: 1.559832996110229
    lift_coefficient: 1.3348015169882146
    aero_power_W: 0.1263344736623145
    damping_power_W: 0.002403567809676827
    input_power_W: 0.12874337710570605
    rotation_amplitude_deg: 68.4021520520897
    alpha_midstroke_deg: 24.425742492113883
    flip_phase_deg: -22.074680097405842
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.276561684230493, 0.22986180026028227]
    - [0.276561684230493, -0.22986180026028227]
    - [0.021384171518508386, 0.0]
    - [4.780825527813471e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.144394713467743e-05}
  stable: true
  collocation_multipliers:
  - [0.276561684230493, 0.22986180026028227]
  - [0.276561684230493, -0.22986180026028227]
  - [0.021384171518508386, 0.0]
  - [4.780825527813471e-07, 0.0]
  arclength: 47.44047524695719
  newton_iterations: 5
- parameter: 12.092107251990846
  frequency_hz: 12.092107252
  initial_state: [-0.6923982074934891, -1.0557257292015805, 57.22425202385643, -225.0552092415664]
  metrics:
    stroke_amplitude_deg: 57.192293576412546
    mean_lift_N: 0.033680932557061935
    mean_lift_gf: 3.4344992996652204
    mean_drag_N: 0.021642488240194088
    lift_to_drag: 1.5562412317503418
    lift_coefficient: 1.336034494349147
    aero_power_W: 0.12532911095671173
    damping_power_W: 0.0023987944460318444
    input_power_W: 0.12773001250338412
    rotation_amplitude_deg: 68.38905223511202
    alpha_midstroke_deg: 24.411140412289846
    flip_phase_deg: -22.012811988572285
    flip_duration: 0.183
    floquet_multipliers:
    - [0.27741092541005685, 0.2525886759684467]
    - [0.27741092541005685, -0.2525886759684467]
    - [0.028672228022076265, 0.0]
    - [3.4471340306989327e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.649651948859451e-05}
  stable: true
  collocation_multipliers:
  - [0.27741092541005685, 0.2525886759684467]
  - [0.27741092541005685, -0.2525886759684467]
  - [0.028672228022076265, 0.0]
  - [3.4471340306989327e-07, 0.0]
  arclength: 47.5217264623448
  newton_iterations: 3
- parameter: 12.10503621075202
  frequency_hz: 12.1050362108
  initial_state: [-0.6923661753780748, -1.0407024480589335, 56.763438345830274, -225.7263391212918]
  metrics:
    stroke_amplitude_deg: 56.89969632297092
    mean_lift_N: 0.033430199221787305
    mean_lift_gf: 3.4089316149538633
    mean_drag_N: 0.02153543685188759
    lift_to_drag: 1.552334389671651
    lift_coefficient: 1.3369016304162393
    aero_power_W: 0.12406879044312226
    damping_power_W: 0.002394198506498111
    input_power_W: 0.12647277808380164
    rotation_amplitude_deg: 68.37915412963201
    alpha_midstroke_deg: 24.42049074954908
    flip_phase_deg: -21.968051232531852
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.2873141743028026, 0.2368274462916916]
    - [0.2873141743028026, -0.2368274462916916]
    - [0.01122268937159269, 0.0]
    - [9.443566257227759e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.74011161104056e-05}
  stable: true
  collocation_multipliers:
  - [0.2873141743028026, 0.2368274462916916]
  - [0.2873141743028026, -0.2368274462916916]
  - [0.01122268937159269, 0.0]
  - [9.443566257227759e-07, 0.0]
  arclength: 47.627353042348695
  newton_iterations: 5
- parameter: 12.112351879340263
  frequency_hz: 12.1123518793
  initial_state: [-0.692264500340158, -1.0312337922771246, 56.49137104559006, -226.1646000802471]
  metrics:
    stroke_amplitude_deg: 56.72231178666401
    mean_lift_N: 0.033272271439728086
    mean_lift_gf: 3.3928274629693203
    mean_drag_N: 0.02146845162467992
    lift_to_drag: 1.5498216648972771
    lift_coefficient: 1.3373042283997025
    aero_power_W: 0.12331560425406389
    damping_power_W: 0.0023925245053677624
    input_power_W: 0.12571456160748876
    rotation_amplitude_deg: 68.37090681206844
    alpha_midstroke_deg: 24.453316006059783
    flip_phase_deg: -21.95393592074451
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.31485068477856953, 0.25539823601122547]
    - [0.31485068477856953, -0.25539823601122547]
    - [0.009965885158681463, 0.0]
    - [9.133426634965511e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.117026997388263e-05}
  stable: true
  collocation_multipliers:
  - [0.31485068477856953, 0.25539823601122547]
  - [0.31485068477856953, -0.25539823601122547]
  - [0.009965885158681463, 0.0]
  - [9.133426634965511e-07, 0.0]
  arclength: 47.696010319351224
  newton_iterations: 3
- parameter: 12.121574217834132
  frequency_hz: 12.1215742178
  initial_state: [-0.6923025823989728, -1.017696424326748, 56.157359027558826, -226.90843307751453]
  metrics:
    stroke_amplitude_deg: 56.5060895703381
    mean_lift_N: 0.03306986282916361
    mean_lift_gf: 3.3721875287854273
    mean_drag_N: 0.021377041429635268
    lift_to_drag: 1.5469803404749187
    lift_coefficient: 1.3373232888371107
    aero_power_W: 0.1223732465995076
    damping_power_W: 0.002391886490820284
    input_power_W: 0.1247679029878679
    rotation_amplitude_deg: 68.36541609065002
    alpha_midstroke_deg: 24.488140440933222
    flip_phase_deg: -21.96473265919991
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [0.22376055665813466, 0.1344765275160347]
    - [0.22376055665813466, -0.1344765275160347]
    - [0.00017183564234372588, 0.0]
    - [0.00013184463554218975, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2200401494947715e-05}
  stable: true
  collocation_multipliers:
  - [0.22376055665813466, 0.1344765275160347]
  - [0.22376055665813466, -0.1344765275160347]
  - [0.00017183564234372588, 0.0]
  - [0.00013184463554218975, 0.0]
  arclength: 47.785264779454515
  newton_iterations: 5
- parameter: 12.132486943795247
  frequency_hz: 12.1324869438
  initial_state: [-0.6926409235888433, -0.9982812754291926, 55.77379426976816, -228.15846832758817]
  metrics:
    stroke_amplitude_deg: 56.25914266604847
    mean_lift_N: 0.03281857877658127
    mean_lift_gf: 3.3465636865373263
    mean_drag_N: 0.021250975989954877
    lift_to_drag: 1.544332777567218
    lift_coefficient: 1.336430739555269
    aero_power_W: 0.12123489085878905
    damping_power_W: 0.0023932114945543754
    input_power_W: 0.12364336257802999
    rotation_amplitude_deg: 68.35744455040575
    alpha_midstroke_deg: 24.440271435052512
    flip_phase_deg: -22.034132612748
    flip_duration: 0.18050000000000002
    floquet_multipliers:
    - [0.42287826339658924, 0.0]
    - [0.3567524666133617, 0.0]
    - [0.01599523311347955, 0.0]
    - [6.815465170914867e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012342130113886173}
  stable: true
  collocation_multipliers:
  - [0.42287826339658924, 0.0]
  - [0.3567524666133617, 0.0]
  - [0.01599523311347955, 0.0]
  - [6.815465170914867e-07, 0.0]
  arclength: 47.9012955775888
  newton_iterations: 5
- parameter: 12.28332698136981
  frequency_hz: 12.2833269814
  initial_state: [-0.682209635212196, -0.7884218981843447, 51.204667600720754, -232.50206630808367]
  metrics:
    stroke_amplitude_deg: 52.870881151908755
    mean_lift_N: 0.029884055530861427
    mean_lift_gf: 3.0473255934352124
    mean_drag_N: 0.019933297766988066
    lift_to_drag: 1.4992027852186611
    lift_coefficient: 1.344271475141467
    aero_power_W: 0.10843167771817397
    damping_power_W: 0.0023417188888522765
    input_power_W: 0.11077659852195484
    rotation_amplitude_deg: 68.24813898431275
    alpha_midstroke_deg: 24.657265238322022
    flip_phase_deg: -22.787480065077933
    flip_duration: 0.1955
    floquet_multipliers:
    - [0.23511638541696944, 0.32199277114457997]
    - [0.23511638541696944, -0.32199277114457997]
    - [0.053010816985156584, 0.0]
    - [5.391406363976884e-07, 0.0]
    stable: true
    periodicity_residual: 0.0002468022459319535
  verification: {status: verified, energy_balance_error: 2.8904253888644408e-05}
  stable: true
  collocation_multipliers:
  - [0.16905096928491192, 0.38113597018025974]
  - [0.16905096928491192, -0.38113597018025974]
  - [0.1636249401744439, 0.0]
  - [1.605628106998096e-07, 0.0]
  arclength: 48.05213561516336
  newton_iterations: 3
- parameter: 12.302421908302733
  frequency_hz: 12.3024219083
  initial_state: [-0.6798634611178462, -0.7794855680809852, 50.60352564597164, -231.31745187348525]
  metrics:
    stroke_amplitude_deg: 52.45227739306546
    mean_lift_N: 0.02959416404612058
    mean_lift_gf: 3.0177648887357638
    mean_drag_N: 0.019840295989460247
    lift_to_drag: 1.4916190797678561
    lift_coefficient: 1.3483688642608413
    aero_power_W: 0.1069811496144123
    damping_power_W: 0.002328793124162804
    input_power_W: 0.10929032207501198
    rotation_amplitude_deg: 68.22767844822954
    alpha_midstroke_deg: 24.652593018434906
    flip_phase_deg: -22.60043145668154
    flip_duration: 0.19875
    floquet_multipliers:
    - [0.1925149507154219, 0.3633146053772972]
    - [0.1925149507154219, -0.3633146053772972]
    - [0.11289514000027671, 0.0]
    - [2.55655191568912e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017952791418855747}
  stable: true
  collocation_multipliers:
  - [0.1925149507154219, 0.3633146053772972]
  - [0.1925149507154219, -0.3633146053772972]
  - [0.11289514000027671, 0.0]
  - [2.55655191568912e-07, 0.0]
  arclength: 48.150181639586826
  newton_iterations: 5
- parameter: 12.327423517557696
  frequency_hz: 12.3274235176
  initial_state: [-0.6773140379674932, -0.76482453369246, 49.8386177595278, -230.03409324580858]
  metrics:
    stroke_amplitude_deg: 51.93248172725194
    mean_lift_N: 0.029216509955344312
    mean_lift_gf: 2.9792548888095642
    mean_drag_N: 0.019701545398121335
    lift_to_drag: 1.4829552385332314
    lift_coefficient: 1.3524403516927355
    aero_power_W: 0.10508806625003768
    damping_power_W: 0.0023142824895804634
    input_power_W: 0.10738232323621034
    rotation_amplitude_deg: 68.2010491645651
    alpha_midstroke_deg: 24.653512053483126
    flip_phase_deg: -22.403230342527323
    flip_duration: 0.201
    floquet_multipliers:
    - [0.2442232740869868, 0.27364219809754714]
    - [0.2442232740869868, -0.27364219809754714]
    - [0.028365539130526165, 0.0]
    - [1.343122891499668e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018648789488142462}
  stable: true
  collocation_multipliers:
  - [0.2442232740869868, 0.27364219809754714]
  - [0.2442232740869868, -0.27364219809754714]
  - [0.028365539130526165, 0.0]
  - [1.343122891499668e-06, 0.0]
  arclength: 48.27764147133733
  newton_iterations: 5
- parameter: 12.342492267221658
  frequency_hz: 12.3424922672
  initial_state: [-0.6764001118382237, -0.75347355625233, 49.40679037060106, -229.50383385541397]
  metrics:
    stroke_amplitude_deg: 51.65552012824045
    mean_lift_N: 0.029003633476018392
    mean_lift_gf: 2.957547529076534
    mean_drag_N: 0.019603607106146097
    lift_to_drag: 1.4795049359525885
    lift_coefficient: 1.3537104267727451
    aero_power_W: 0.10396819775904073
    damping_power_W: 0.002306566333935679
    input_power_W: 0.10629790657450866
    rotation_amplitude_deg: 68.18314551250893
    alpha_midstroke_deg: 24.612629128229173
    flip_phase_deg: -22.32819407419875
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.27041108272544856, 0.19269953229038492]
    - [0.27041108272544856, -0.19269953229038492]
    - [0.0040186667694360224, 0.0]
    - [1.2231384004822496e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021771342708455508}
  stable: true
  collocation_multipliers:
  - [0.27041108272544856, 0.19269953229038492]
  - [0.27041108272544856, -0.19269953229038492]
  - [0.0040186667694360224, 0.0]
  - [1.2231384004822496e-05, 0.0]
  arclength: 48.36049036197516
  newton_iterations: 5
- parameter: 12.351547212984183
  frequency_hz: 12.351547213
  initial_state: [-0.6752187545072632, -0.7477340376668475, 49.115588884017086, -229.01424430347595]
  metrics:
    stroke_amplitude_deg: 51.44969694857584
    mean_lift_N: 0.028847573372398173
    mean_lift_gf: 2.9416338272904787
    mean_drag_N: 0.019550628591803263
    lift_to_drag: 1.4755317578122638
    lift_coefficient: 1.3552315084434032
    aero_power_W: 0.10325725968485008
    damping_power_W: 0.002302899295675133
    input_power_W: 0.10555870541061325
    rotation_amplitude_deg: 68.17727599608678
    alpha_midstroke_deg: 24.663438616684946
    flip_phase_deg: -22.261544146118144
    flip_duration: 0.2015
    floquet_multipliers:
    - [0.26792842413491647, 0.17824075524444247]
    - [0.26792842413491647, -0.17824075524444247]
    - [3.862621591859291e-06, 0.00024470939764783026]
    - [3.862621591859291e-06, -0.00024470939764783026]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3770251409467152e-05}
  stable: true
  collocation_multipliers:
  - [0.26792842413491647, 0.17824075524444247]
  - [0.26792842413491647, -0.17824075524444247]
  - [3.862621591859291e-06, 0.00024470939764783026]
  - [3.862621591859291e-06, -0.00024470939764783026]
  arclength: 48.41434214088975
  newton_iterations: 4
- parameter: 12.363784253597531
  frequency_hz: 12.3637842536
  initial_state: [-0.6744080565811724, -0.7376309069513466, 48.76046583665269, -228.60869844079048]
  metrics:
    stroke_amplitude_deg: 51.219172174254176
    mean_lift_N: 0.02866343424226167
    mean_lift_gf: 2.9228568616460944
    mean_drag_N: 0.019466515597789426
    lift_to_drag: 1.4724481172951478
    lift_coefficient: 1.3560410862637788
    aero_power_W: 0.10233527580306238
    damping_power_W: 0.002298052442581997
    input_power_W: 0.10465644547942035
    rotation_amplitude_deg: 68.16282554240809
    alpha_midstroke_deg: 24.6780414289834
    flip_phase_deg: -22.21485695526416
    flip_duration: 0.201
    floquet_multipliers:
    - [0.23183447394924514, 0.35167366509362286]
    - [0.23183447394924514, -0.35167366509362286]
    - [0.0314724355546481, 0.0]
    - [1.142841597298463e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022088686148352097}
  stable: true
  collocation_multipliers:
  - [0.23183447394924514, 0.35167366509362286]
  - [0.23183447394924514, -0.35167366509362286]
  - [0.0314724355546481, 0.0]
  - [1.142841597298463e-06, 0.0]
  arclength: 48.484349453478714
  newton_iterations: 3
- parameter: 12.376833639457091
  frequency_hz: 12.3768336395
  initial_state: [-0.672762173345, -0.7268543727272908, 48.33767413612967, -228.03231996427772]
  metrics:
    stroke_amplitude_deg: 50.91869599620216
    mean_lift_N: 0.028420618491017728
    mean_lift_gf: 2.898096545815108
    mean_drag_N: 0.019376482603320037
    lift_to_drag: 1.4667583932982777
    lift_coefficient: 1.3576019180330496
    aero_power_W: 0.10127759452814572
    damping_power_W: 0.0022953483018786423
    input_power_W: 0.10355783032256377
    rotation_amplitude_deg: 68.15427753184937
    alpha_midstroke_deg: 24.63738435535679
    flip_phase_deg: -22.158008214350488
    flip_duration: 0.2
    floquet_multipliers:
    - [0.2387629101593443, 0.25215483513335574]
    - [0.2387629101593443, -0.25215483513335574]
    - [0.006451954301802244, 0.0]
    - [8.14871815459921e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014593302518524115}
  stable: true
  collocation_multipliers:
  - [0.2387629101593443, 0.25215483513335574]
  - [0.2387629101593443, -0.25215483513335574]
  - [0.006451954301802244, 0.0]
  - [8.14871815459921e-06, 0.0]
  arclength: 48.575358959844365
  newton_iterations: 5
- parameter: 12.394052783713335
  frequency_hz: 12.3940527837
  initial_state: [-0.6717498754875629, -0.7081797579292956, 47.83367782704366, -227.66102093310244]
  metrics:
    stroke_amplitude_deg: 50.589612759485405
    mean_lift_N: 0.02813198287639966
    mean_lift_gf: 2.8686639042282187
    mean_drag_N: 0.019235765929775803
    lift_to_drag: 1.462483115000534
    lift_coefficient: 1.3575740335190758
    aero_power_W: 0.0999313868659872
    damping_power_W: 0.002292685931916236
    input_power_W: 0.1022355580937659
    rotation_amplitude_deg: 68.1401814066149
    alpha_midstroke_deg: 24.625657940530218
    flip_phase_deg: -22.163315518274846
    flip_duration: 0.19825
    floquet_multipliers:
    - [0.19323607394448183, 0.11583555340393034]
    - [0.19323607394448183, -0.11583555340393034]
    - [0.002382764794776588, 0.0]
    - [6.295666805558417e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011234149914784495}
  stable: true
  collocation_multipliers:
  - [0.19323607394448183, 0.11583555340393034]
  - [0.19323607394448183, -0.11583555340393034]
  - [0.002382764794776588, 0.0]
  - [6.295666805558417e-05, 0.0]
  arclength: 48.69367131811972
  newton_iterations: 7
- parameter: 12.403316026512456
  frequency_hz: 12.4033160265
  initial_state: [-0.6708970887844014, -0.6952683378662304, 47.535358268182385, -227.5132954066637]
  metrics:
    stroke_amplitude_deg: 50.37952062894114
    mean_lift_N: 0.027933947304205925
    mean_lift_gf: 2.8484698958569874
    mean_drag_N: 0.019147175964923144
    lift_to_drag: 1.458906909059581
    lift_coefficient: 1.3572542195473654
    aero_power_W: 0.09913159118352469
    damping_power_W: 0.002294721203913695
    input_power_W: 0.10141525731017667
    rotation_amplitude_deg: 68.1360797292846
    alpha_midstroke_deg: 24.62567722790874
    flip_phase_deg: -22.206709012997905
    flip_duration: 0.1965
    floquet_multipliers:
    - [0.3041012050400915, 0.266927849019899]
    - [0.3041012050400915, -0.266927849019899]
    - [0.0035722284332753203, 0.0]
    - [1.381929886604924e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010900802852473177}
  stable: true
  collocation_multipliers:
  - [0.3041012050400915, 0.266927849019899]
  - [0.3041012050400915, -0.266927849019899]
  - [0.0035722284332753203, 0.0]
  - [1.381929886604924e-05, 0.0]
  arclength: 48.76465873308493
  newton_iterations: 5
- parameter: 12.412827132467324
  frequency_hz: 12.4128271325
  initial_state: [-0.6704908233164035, -0.6788709535076424, 47.246876470228116, -227.54245210148264]
  metrics:
    stroke_amplitude_deg: 50.186064719300205
    mean_lift_N: 0.027733376354953106
    mean_lift_gf: 2.82801735097644
    mean_drag_N: 0.019041578299707037
    lift_to_drag: 1.4564641606089868
    lift_coefficient: 1.355837424432272
    aero_power_W: 0.0983119267303866
    damping_power_W: 0.0022980202259265843
    input_power_W: 0.10060227238990327
    rotation_amplitude_deg: 68.13090316538754
    alpha_midstroke_deg: 24.65208092919434
    flip_phase_deg: -22.30459372289399
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [0.3412082074760373, 0.16685706591927124]
    - [0.3412082074760373, -0.16685706591927124]
    - [0.031151616468269434, 0.0]
    - [1.8926276410289485e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.628621329921231e-05}
  stable: true
  collocation_multipliers:
  - [0.3412082074760373, 0.16685706591927124]
  - [0.3412082074760373, -0.16685706591927124]
  - [0.031151616468269434, 0.0]
  - [1.8926276410289485e-06, 0.0]
  arclength: 48.856942372539706
  newton_iterations: 5
- parameter: 12.423519922395139
  frequency_hz: 12.4235199224
  initial_state: [-0.6705545316389184, -0.6546813278607096, 46.93522565704123, -227.81685114744667]
  metrics:
    stroke_amplitude_deg: 49.984737930596616
    mean_lift_N: 0.027493386396005817
    mean_lift_gf: 2.803545185767394
    mean_drag_N: 0.018896723925347348
    lift_to_drag: 1.4549287222811798
    lift_coefficient: 1.352622621888894
    aero_power_W: 0.09736002392645689
    damping_power_W: 0.0023046223782132716
    input_power_W: 0.09968218261620154
    rotation_amplitude_deg: 68.12835010408158
    alpha_midstroke_deg: 24.71768227609625
    flip_phase_deg: -22.508369198959166
    flip_duration: 0.19125
    floquet_multipliers:
    - [0.9103530197746252, 0.0]
    - [0.10301100785313444, 0.13008719928581366]
    - [0.10301100785313444, -0.13008719928581366]
    - [3.6662095407871377e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017592222673235518}
  stable: true
  collocation_multipliers:
  - [0.9103530197746252, 0.0]
  - [0.10301100785313444, 0.13008719928581366]
  - [0.10301100785313444, -0.13008719928581366]
  - [3.6662095407871377e-07, 0.0]
  arclength: 48.976911103830915
  newton_iterations: 5
- parameter: 12.429705184995992
  frequency_hz: 12.429705185
  initial_state: [-0.6714218461791162, -0.6185515650807402, 46.735612110478584, -228.73211786501344]
  metrics:
    stroke_amplitude_deg: 49.841889972871826
    mean_lift_N: 0.02722572589414614
    mean_lift_gf: 2.776251410435382
    mean_drag_N: 0.018716566279055137
    lift_to_drag: 1.4546325158270732
    lift_coefficient: 1.345802649077351
    aero_power_W: 0.09657428460632464
    damping_power_W: 0.0023226958219915374
    input_power_W: 0.09890937442367445
    rotation_amplitude_deg: 68.13755425737772
    alpha_midstroke_deg: 24.76166709315758
    flip_phase_deg: -22.970992445684626
    flip_duration: 0.18650000000000003
    floquet_multipliers:
    - [0.9447472519603248, 0.0]
    - [0.06253356563640683, 0.23405130595441598]
    - [0.06253356563640683, -0.23405130595441598]
    - [1.8104593656183886e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012530657918414053}
  stable: true
  collocation_multipliers:
  - [0.9447472519603248, 0.0]
  - [0.06253356563640683, 0.23405130595441598]
  - [0.06253356563640683, -0.23405130595441598]
  - [1.8104593656183886e-07, 0.0]
  arclength: 49.13287045450948
  newton_iterations: 5
- parameter: 12.42564506754803
  frequency_hz: 12.4256450675
  initial_state: [-0.6745559883801285, -0.5638564140705002, 46.8559980475334, -230.7122885588635]
  metrics:
    stroke_amplitude_deg: 49.90250147529043
    mean_lift_N: 0.02700040422863783
    mean_lift_gf: 2.753274994889981
    mean_drag_N: 0.01849591234678475
    lift_to_drag: 1.459803859490687
    lift_coefficient: 1.332294751060606
    aero_power_W: 0.09638692116171549
    damping_power_W: 0.0023566952648237903
    input_power_W: 0.09875441478066516
    rotation_amplitude_deg: 68.16868401440875
    alpha_midstroke_deg: 24.679720439812066
    flip_phase_deg: -23.895913797343177
    flip_duration: 0.18
    floquet_multipliers:
    - [3.0477590887281814, 0.0]
    - [0.1169424617792775, 0.3409771612650165]
    - [0.1169424617792775, -0.3409771612650165]
    - [2.9065373556910096e-08, 0.0]
    stable: false
    periodicity_residual: 0.00945320596749514
  verification: {status: verified, energy_balance_error: 0.00010934553305652792}
  stable: false
  collocation_multipliers:
  - [1.920013158168513, 0.0]
  - [0.13530221249919144, 0.3887921880582046]
  - [0.13530221249919144, -0.3887921880582046]
  - [3.511947123503915e-08, 0.0]
  arclength: 49.335617610391616
  newton_iterations: 7
- parameter: 12.486469214312672
  frequency_hz: 12.4864692143
  initial_state: [-0.6659741746067702, -0.48528602488936534, 45.484679523663594, -227.6160179108641]
  metrics:
    stroke_amplitude_deg: 48.73056088975771
    mean_lift_N: 0.026069138086079226
    mean_lift_gf: 2.6583122764735383
    mean_drag_N: 0.018062150087963063
    lift_to_drag: 1.4433020409597948
    lift_coefficient: 1.3358482377440588
    aero_power_W: 0.09296155511130497
    damping_power_W: 0.0023304507803455464
    input_power_W: 0.09529412352278874
    rotation_amplitude_deg: 68.13387065102637
    alpha_midstroke_deg: 24.77502694084862
    flip_phase_deg: -24.63015722204753
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [0.17912004479080423, 0.4235630933611898]
    - [0.17912004479080423, -0.4235630933611898]
    - [1.7157371055658843e-06, 0.0]
    - [0.046126143484394276, 0.0]
    stable: true
    periodicity_residual: 0.00012147091442834117
  verification: {status: verified, energy_balance_error: 2.222205378401954e-05}
  stable: true
  collocation_multipliers:
  - [0.26765227562042126, 0.34053826294853423]
  - [0.26765227562042126, -0.34053826294853423]
  - [0.016117847485942145, 0.0]
  - [5.58523476068718e-06, 0.0]
  arclength: 49.39644175715625
  newton_iterations: 3
- parameter: 12.509860160845635
  frequency_hz: 12.5098601608
  initial_state: [-0.662307924032965, -0.4814789236267145, 44.917052423443515, -226.02208235349602]
  metrics:
    stroke_amplitude_deg: 48.30909086516457
    mean_lift_N: 0.025826660763778445
    mean_lift_gf: 2.6335864707905805
    mean_drag_N: 0.017989041584121485
    lift_to_drag: 1.435688535323363
    lift_coefficient: 1.3415849883913238
    aero_power_W: 0.0917056811416545
    damping_power_W: 0.0023111114121744368
    input_power_W: 0.09403435581833107
    rotation_amplitude_deg: 68.10899938816812
    alpha_midstroke_deg: 24.75360244767753
    flip_phase_deg: -24.43666028054461
    flip_duration: 0.19375
    floquet_multipliers:
    - [0.21925631651008914, 0.394119866582747]
    - [0.21925631651008914, -0.394119866582747]
    - [0.03754882076027072, 0.0]
    - [2.42956811652389e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018677497547874166}
  stable: true
  collocation_multipliers:
  - [0.21925631651008914, 0.394119866582747]
  - [0.21925631651008914, -0.394119866582747]
  - [0.03754882076027072, 0.0]
  - [2.42956811652389e-06, 0.0]
  arclength: 49.47551314795029
  newton_iterations: 4
- parameter: 12.541144508079503
  frequency_hz: 12.5411445081
  initial_state: [-0.6567493185094019, -0.47940319565211365, 44.15797628340912, -223.81915905352042]
  metrics:
    stroke_amplitude_deg: 47.72263716340014
    mean_lift_N: 0.02549400205097162
    mean_lift_gf: 2.5996647225068314
    mean_drag_N: 0.017904849050536166
    lift_to_drag: 1.4238602056356457
    lift_coefficient: 1.3502910017882894
    aero_power_W: 0.09006885075395943
    damping_power_W: 0.0022856209954534006
    input_power_W: 0.0923498715708928
    rotation_amplitude_deg: 68.07836086573518
    alpha_midstroke_deg: 24.76206146105835
    flip_phase_deg: -24.137186676300672
    flip_duration: 0.20350000000000004
    floquet_multipliers:
    - [0.10079624217459894, 0.4507005272927606]
    - [0.10079624217459894, -0.4507005272927606]
    - [0.09798224563430259, 0.0]
    - [9.70664129099027e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.9812505873302764e-05}
  stable: true
  collocation_multipliers:
  - [0.10079624217459894, 0.4507005272927606]
  - [0.10079624217459894, -0.4507005272927606]
  - [0.09798224563430259, 0.0]
  - [9.70664129099027e-07, 0.0]
  arclength: 49.57830595598253
  newton_iterations: 6
- parameter: 12.572824146855694
  frequency_hz: 12.5728241469
  initial_state: [-0.6516533931976579, -0.47555649804867034, 43.40401572515889, -221.70527190122044]
  metrics:
    stroke_amplitude_deg: 47.15790646393519
    mean_lift_N: 0.025162429125427637
    mean_lift_gf: 2.5658536937106593
    mean_drag_N: 0.01780690135340921
    lift_to_drag: 1.4130717425808716
    lift_coefficient: 1.3579707636432254
    aero_power_W: 0.08841947964181932
    damping_power_W: 0.0022618669213276266
    input_power_W: 0.09067541819178276
    rotation_amplitude_deg: 68.04757667797209
    alpha_midstroke_deg: 24.776382563239345
    flip_phase_deg: -23.851930351628543
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [0.29866152705317595, 0.27441363664014273]
    - [0.29866152705317595, -0.27441363664014273]
    - [0.008960063764427177, 0.0]
    - [1.4543508266482636e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.53801381057764e-05}
  stable: true
  collocation_multipliers:
  - [0.29866152705317595, 0.27441363664014273]
  - [0.29866152705317595, -0.27441363664014273]
  - [0.008960063764427177, 0.0]
  - [1.4543508266482636e-05, 0.0]
  arclength: 49.68109876401477
  newton_iterations: 6
- parameter: 12.60571858353802
  frequency_hz: 12.6057185835
  initial_state: [-0.6465793740634643, -0.4707625876503813, 42.6319182519142, -219.58821558579558]
  metrics:
    stroke_amplitude_deg: 46.58674648570486
    mean_lift_N: 0.02481816622862376
    mean_lift_gf: 2.5307486479708934
    mean_drag_N: 0.01769776565042573
    lift_to_drag: 1.4023333068616346
    lift_coefficient: 1.3652817424655375
    aero_power_W: 0.08671729215725224
    damping_power_W: 0.0022388556395783517
    input_power_W: 0.08895826167585916
    rotation_amplitude_deg: 68.01337118447864
    alpha_midstroke_deg: 24.83525916784216
    flip_phase_deg: -23.56456140256627
    flip_duration: 0.229
    floquet_multipliers:
    - [0.10655141475386756, 0.44063579084617344]
    - [0.10655141475386756, -0.44063579084617344]
    - [0.10082925098547664, 0.0]
    - [1.2106375731710737e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3762593701160775e-05}
  stable: true
  collocation_multipliers:
  - [0.10655141475386756, 0.44063579084617344]
  - [0.10655141475386756, -0.44063579084617344]
  - [0.10082925098547664, 0.0]
  - [1.2106375731710737e-06, 0.0]
  arclength: 49.78389157204701
  newton_iterations: 7
- parameter: 12.623681228529582
  frequency_hz: 12.6236812285
  initial_state: [-0.643866446624912, -0.4676884578022971, 42.21243026824561, -218.4585013828903]
  metrics:
    stroke_amplitude_deg: 46.278426843083835
    mean_lift_N: 0.024627635371298154
    mean_lift_gf: 2.5113199075421426
    mean_drag_N: 0.01763481574119237
    lift_to_drag: 1.3965348848965613
    lift_coefficient: 1.3690082734130873
    aero_power_W: 0.08578919584516052
    damping_power_W: 0.002227257429379893
    input_power_W: 0.08802123727661815
    rotation_amplitude_deg: 67.99537976138613
    alpha_midstroke_deg: 24.822685933709728
    flip_phase_deg: -23.41290666730416
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.22664671900691064, 0.3486522056958388]
    - [0.22664671900691064, -0.3486522056958388]
    - [0.019933945462212433, 0.0]
    - [7.772269833692079e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.435054341143036e-05}
  stable: true
  collocation_multipliers:
  - [0.22664671900691064, 0.3486522056958388]
  - [0.22664671900691064, -0.3486522056958388]
  - [0.019933945462212433, 0.0]
  - [7.772269833692079e-06, 0.0]
  arclength: 49.84556725686636
  newton_iterations: 3
- parameter: 12.647970652087546
  frequency_hz: 12.6479706521
  initial_state: [-0.6400349180576836, -0.4642999880903489, 41.650825264015204, -216.93495468680933]
  metrics:
    stroke_amplitude_deg: 45.85861756963372
    mean_lift_N: 0.02436938013842927
    mean_lift_gf: 2.484985202737864
    mean_drag_N: 0.01755272345260551
    lift_to_drag: 1.388353220754008
    lift_coefficient: 1.3742743419415546
    aero_power_W: 0.08455851284571804
    damping_power_W: 0.002212226601650749
    input_power_W: 0.08676776058671623
    rotation_amplitude_deg: 67.97422256577246
    alpha_midstroke_deg: 24.78952026782187
    flip_phase_deg: -23.19941438517308
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [0.04307509181325334, 0.4602262227874088]
    - [0.04307509181325334, -0.4602262227874088]
    - [0.16300089629679654, 0.0]
    - [8.249122219341679e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.433142255159483e-05}
  stable: true
  collocation_multipliers:
  - [0.04307509181325334, 0.4602262227874088]
  - [0.04307509181325334, -0.4602262227874088]
  - [0.16300089629679654, 0.0]
  - [8.249122219341679e-07, 0.0]
  arclength: 49.925745647131514
  newton_iterations: 5
- parameter: 12.680161068562853
  frequency_hz: 12.6801610686
  initial_state: [-0.6353635984490599, -0.45751907520042856, 40.91457981608199, -215.0178912950317]
  metrics:
    stroke_amplitude_deg: 45.322345944302505
    mean_lift_N: 0.024025810712608252
    mean_lift_gf: 2.4499508713585425
    mean_drag_N: 0.017430594536539386
    lift_to_drag: 1.3783701216985715
    lift_coefficient: 1.3801183145815936
    aero_power_W: 0.08291873852067111
    damping_power_W: 0.0021943809194763086
    input_power_W: 0.08511738056121237
    rotation_amplitude_deg: 67.94283182588146
    alpha_midstroke_deg: 24.89415890396853
    flip_phase_deg: -22.948478730164744
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [0.05682964098227774, 0.4515928482898077]
    - [0.05682964098227774, -0.4515928482898077]
    - [0.15817473454855438, 0.0]
    - [9.668903801284304e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.006170346011142e-05}
  stable: true
  collocation_multipliers:
  - [0.05682964098227774, 0.4515928482898077]
  - [0.05682964098227774, -0.4515928482898077]
  - [0.15817473454855438, 0.0]
  - [9.668903801284304e-07, 0.0]
  arclength: 50.02997755447621
  newton_iterations: 6
- parameter: 12.712351415499734
  frequency_hz: 12.7123514155
  initial_state: [-0.6306583324588777, -0.4500916199007735, 40.184794964894465, -213.15426991112423]
  metrics:
    stroke_amplitude_deg: 44.78814426487751
    mean_lift_N: 0.023676087638830754
    mean_lift_gf: 2.4142890425202035
    mean_drag_N: 0.01730413307822066
    lift_to_drag: 1.3682330996766299
    lift_coefficient: 1.3856214363559172
    aero_power_W: 0.08129381542386595
    damping_power_W: 0.002178811963727042
    input_power_W: 0.08347428245794858
    rotation_amplitude_deg: 67.91512756827372
    alpha_midstroke_deg: 24.84723334307676
    flip_phase_deg: -22.7110594506732
    flip_duration: 0.23825000000000002
    floquet_multipliers:
    - [0.12353225889595305, 0.4264649000151299]
    - [0.12353225889595305, -0.4264649000151299]
    - [0.06397938413590179, 0.0]
    - [2.7916995646420196e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9827308565639828e-05}
  stable: true
  collocation_multipliers:
  - [0.12353225889595305, 0.4264649000151299]
  - [0.12353225889595305, -0.4264649000151299]
  - [0.06397938413590179, 0.0]
  - [2.7916995646420196e-06, 0.0]
  arclength: 50.13420946182091
  newton_iterations: 5
- parameter: 12.730499068106624
  frequency_hz: 12.7304990681
  initial_state: [-0.6281256365597206, -0.4446455427800814, 39.77370615864693, -212.14446433639597]
  metrics:
    stroke_amplitude_deg: 44.49167075298367
    mean_lift_N: 0.02347422259580238
    mean_lift_gf: 2.3937045367992513
    mean_drag_N: 0.017225892856532202
    lift_to_drag: 1.3627289332001598
    lift_coefficient: 1.3882110639303111
    aero_power_W: 0.08036964867943969
    damping_power_W: 0.0021714470941382766
    input_power_W: 0.08254208398572252
    rotation_amplitude_deg: 67.90136161315905
    alpha_midstroke_deg: 24.912271762054985
    flip_phase_deg: -22.59659005177075
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [0.1712637350062043, 0.3772235666860434]
    - [0.1712637350062043, -0.3772235666860434]
    - [0.0362981004738085, 0.0]
    - [5.8676110407818595e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1972221887772292e-05}
  stable: true
  collocation_multipliers:
  - [0.1712637350062043, 0.3772235666860434]
  - [0.1712637350062043, -0.3772235666860434]
  - [0.0362981004738085, 0.0]
  - [5.8676110407818595e-06, 0.0]
  arclength: 50.201960201594964
  newton_iterations: 4
- parameter: 12.753909832785473
  frequency_hz: 12.7539098328
  initial_state: [-0.6249602095431543, -0.436647212365052, 39.24798290972965, -210.88786819907435]
  metrics:
    stroke_amplitude_deg: 44.115554141496055
    mean_lift_N: 0.023212045263688266
    mean_lift_gf: 2.3669698891760453
    mean_drag_N: 0.017120114401731775
    lift_to_drag: 1.355834705248247
    lift_coefficient: 1.391091886683066
    aero_power_W: 0.07917975832672158
    damping_power_W: 0.0021630810245550428
    input_power_W: 0.08134775028249364
    rotation_amplitude_deg: 67.88114928819525
    alpha_midstroke_deg: 24.86464695303805
    flip_phase_deg: -22.467412362828135
    flip_duration: 0.23500000000000001
    floquet_multipliers:
    - [0.16540937916648213, 0.386632036174693]
    - [0.16540937916648213, -0.386632036174693]
    - [0.025394404086554724, 0.0]
    - [8.651687819010932e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.036960087963165e-05}
  stable: true
  collocation_multipliers:
  - [0.16540937916648213, 0.386632036174693]
  - [0.16540937916648213, -0.386632036174693]
  - [0.025394404086554724, 0.0]
  - [8.651687819010932e-06, 0.0]
  arclength: 50.29003616330123
  newton_iterations: 5
- parameter: 12.768218812908342
  frequency_hz: 12.7682188129
  initial_state: [-0.6230647862104538, -0.4311886071023686, 38.928760014861474, -210.14454250579436]
  metrics:
    stroke_amplitude_deg: 43.888202173169496
    mean_lift_N: 0.02305049449845192
    mean_lift_gf: 2.350496295722996
    mean_drag_N: 0.01705280861770403
    lift_to_drag: 1.3517124958830045
    lift_coefficient: 1.3926327454895358
    aero_power_W: 0.07845488463227926
    damping_power_W: 0.002158783352463391
    input_power_W: 0.08062096824543252
    rotation_amplitude_deg: 67.87096272705443
    alpha_midstroke_deg: 24.928173098438602
    flip_phase_deg: -22.399809411469036
    flip_duration: 0.2335
    floquet_multipliers:
    - [0.10723416611028126, 0.4540171930714505]
    - [0.10723416611028126, -0.4540171930714505]
    - [0.050526714461083165, 0.0]
    - [3.6437520429549276e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.05503971082122e-05}
  stable: true
  collocation_multipliers:
  - [0.10723416611028126, 0.4540171930714505]
  - [0.10723416611028126, -0.4540171930714505]
  - [0.050526714461083165, 0.0]
  - [3.6437520429549276e-06, 0.0]
  arclength: 50.347285538410304
  newton_iterations: 4
- parameter: 12.786456710647684
  frequency_hz: 12.7864567106
  initial_state: [-0.6207330576003126, -0.4227983778747128, 38.51855240952599, -209.223833957727]
  metrics:
    stroke_amplitude_deg: 43.59961257158973
    mean_lift_N: 0.022836758916186948
    mean_lift_gf: 2.328701331870409
    mean_drag_N: 0.016959765807327068
    lift_to_drag: 1.3465256051071686
    lift_coefficient: 1.3940596362744169
    aero_power_W: 0.07751370599719475
    damping_power_W: 0.002154517205024649
    input_power_W: 0.07967967359735408
    rotation_amplitude_deg: 67.85730594150931
    alpha_midstroke_deg: 24.873318223430182
    flip_phase_deg: -22.3368734753242
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.20188284737363044, 0.28176941484560986]
    - [0.20188284737363044, -0.28176941484560986]
    - [7.92126131324133e-06, 0.000615916829115869]
    - [7.92126131324133e-06, -0.000615916829115869]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014370534689365168}
  stable: true
  collocation_multipliers:
  - [0.20188284737363044, 0.28176941484560986]
  - [0.20188284737363044, -0.28176941484560986]
  - [7.92126131324133e-06, 0.000615916829115869]
  - [7.92126131324133e-06, -0.000615916829115869]
  arclength: 50.4217097260521
  newton_iterations: 6
- parameter: 12.803470455778555
  frequency_hz: 12.8034704558
  initial_state: [-0.6183895487035519, -0.41430312358744176, 38.13200418833575, -208.37448223215293]
  metrics:
    stroke_amplitude_deg: 43.32053373784308
    mean_lift_N: 0.02262560367387484
    mean_lift_gf: 2.307169489466315
    mean_drag_N: 0.016871291679311548
    lift_to_drag: 1.3410712175416615
    lift_coefficient: 1.3953068993720958
    aero_power_W: 0.07663504349557668
    damping_power_W: 0.0021523601718497543
    input_power_W: 0.07878440104572891
    rotation_amplitude_deg: 67.84712820026279
    alpha_midstroke_deg: 24.92263000622906
    flip_phase_deg: -22.293958968294724
    flip_duration: 0.229
    floquet_multipliers:
    - [0.18761947217784924, 0.30475885507117606]
    - [0.18761947217784924, -0.30475885507117606]
    - [0.0002672526692497064, 0.0005492342816533026]
    - [0.0002672526692497064, -0.0005492342816533026]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.811188074880058e-05}
  stable: true
  collocation_multipliers:
  - [0.18761947217784924, 0.30475885507117606]
  - [0.18761947217784924, -0.30475885507117606]
  - [0.0002672526692497064, 0.0005492342816533026]
  - [0.0002672526692497064, -0.0005492342816533026]
  arclength: 50.496133913693896
  newton_iterations: 4
- parameter: 12.823668575484437
  frequency_hz: 12.8236685755
  initial_state: [-0.6160179881162231, -0.4009536609846044, 37.67279198829032, -207.4344295110443]
  metrics:
    stroke_amplitude_deg: 43.00537079538357
    mean_lift_N: 0.022371144245153286
    mean_lift_gf: 2.281221848965068
    mean_drag_N: 0.01674908448722813
    lift_to_drag: 1.33566370521399
    lift_coefficient: 1.3955031002056322
    aero_power_W: 0.07556159574197367
    damping_power_W: 0.0021512959029832313
    input_power_W: 0.07771733642663045
    rotation_amplitude_deg: 67.83428648387547
    alpha_midstroke_deg: 24.928821436535095
    flip_phase_deg: -22.297479249961007
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [0.17770264074193798, 0.33878718689651377]
    - [0.17770264074193798, -0.33878718689651377]
    - [-0.00028421968445341565, 0.0005089002483332482]
    - [-0.00028421968445341565, -0.0005089002483332482]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.719163674302938e-05}
  stable: true
  collocation_multipliers:
  - [0.17770264074193798, 0.33878718689651377]
  - [0.17770264074193798, -0.33878718689651377]
  - [-0.00028421968445341565, 0.0005089002483332482]
  - [-0.00028421968445341565, -0.0005089002483332482]
  arclength: 50.592885357628234
  newton_iterations: 8
- parameter: 12.834251345718464
  frequency_hz: 12.8342513457
  initial_state: [-0.6148382177158247, -0.39253839045078465, 37.42908869747271, -206.95950418459256]
  metrics:
    stroke_amplitude_deg: 42.8406368642814
    mean_lift_N: 0.022230841170171448
    mean_lift_gf: 2.2669149169361043
    mean_drag_N: 0.016679385234277137
    lift_to_drag: 1.3328333663332947
    lift_coefficient: 1.3951328015890372
    aero_power_W: 0.07498939480275418
    damping_power_W: 0.00215201011354728
    input_power_W: 0.07714701688222686
    rotation_amplitude_deg: 67.82901060465217
    alpha_midstroke_deg: 24.89179473138024
    flip_phase_deg: -22.32481066608135
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.1859297378120731, 0.35666523260823946]
    - [0.1859297378120731, -0.35666523260823946]
    - [-0.0005621454502269103, 0.0001560947359497878]
    - [-0.0005621454502269103, -0.0001560947359497878]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.274378391019025e-05}
  stable: true
  collocation_multipliers:
  - [0.1859297378120731, 0.35666523260823946]
  - [0.1859297378120731, -0.35666523260823946]
  - [-0.0005621454502269103, 0.0001560947359497878]
  - [-0.0005621454502269103, -0.0001560947359497878]
  arclength: 50.650936223988836
  newton_iterations: 4
- parameter: 12.84682319560964
  frequency_hz: 12.8468231956
  initial_state: [-0.6134525942183008, -0.3806761137082114, 37.1334280005679, -206.4089114020337]
  metrics:
    stroke_amplitude_deg: 42.641260570668955
    mean_lift_N: 0.02205232381395212
    mean_lift_gf: 2.2487112126926236
    mean_drag_N: 0.016588179482084697
    lift_to_drag: 1.3293998800633138
    lift_coefficient: 1.3941688271855077
    aero_power_W: 0.07428971398494391
    damping_power_W: 0.0021544738734556013
    input_power_W: 0.07644847058453126
    rotation_amplitude_deg: 67.82372449178759
    alpha_midstroke_deg: 24.982604842352263
    flip_phase_deg: -22.391437101224195
    flip_duration: 0.2215
    floquet_multipliers:
    - [0.18505312566418058, 0.3344090308998682]
    - [0.18505312566418058, -0.3344090308998682]
    - [0.0029633721961135834, 0.0]
    - [0.00012232393903390708, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.602108320810592e-05}
  stable: true
  collocation_multipliers:
  - [0.18505312566418058, 0.3344090308998682]
  - [0.18505312566418058, -0.3344090308998682]
  - [0.0029633721961135834, 0.0]
  - [0.00012232393903390708, 0.0]
  arclength: 50.726402350257615
  newton_iterations: 6
- parameter: 12.857636791965472
  frequency_hz: 12.857636792
  initial_state: [-0.6123574440461483, -0.3677840895331634, 36.87094269257021, -205.95009501125074]
  metrics:
    stroke_amplitude_deg: 42.468218288877445
    mean_lift_N: 0.02188448175321344
    mean_lift_gf: 2.231596085637138
    mean_drag_N: 0.01649861642448012
    lift_to_drag: 1.3264434538124026
    lift_coefficient: 1.3925104044759387
    aero_power_W: 0.07366253255565157
    damping_power_W: 0.002158594222853391
    input_power_W: 0.07582185856518629
    rotation_amplitude_deg: 67.81948063656502
    alpha_midstroke_deg: 24.971263173118654
    flip_phase_deg: -22.496343689080483
    flip_duration: 0.21850000000000003
    floquet_multipliers:
    - [0.23223681780165553, 0.33601805203953455]
    - [0.23223681780165553, -0.33601805203953455]
    - [0.01629217011642713, 0.0]
    - [2.163424551407156e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.651394666133905e-06}
  stable: true
  collocation_multipliers:
  - [0.23223681780165553, 0.33601805203953455]
  - [0.23223681780165553, -0.33601805203953455]
  - [0.01629217011642713, 0.0]
  - [2.163424551407156e-05, 0.0]
  arclength: 50.801868476526394
  newton_iterations: 6
- parameter: 12.866939031583396
  frequency_hz: 12.8669390316
  initial_state: [-0.6115727690424101, -0.3536657782759687, 36.63762577601283, -205.56781757286305]
  metrics:
    stroke_amplitude_deg: 42.32068832473471
    mean_lift_N: 0.021727289173478777
    mean_lift_gf: 2.215566903425612
    mean_drag_N: 0.016408629012064007
    lift_to_drag: 1.3241379982144985
    lift_coefficient: 1.390151664771376
    aero_power_W: 0.07309718297263204
    damping_power_W: 0.0021641091498464105
    input_power_W: 0.07526108982018809
    rotation_amplitude_deg: 67.81885566670263
    alpha_midstroke_deg: 24.94244012695602
    flip_phase_deg: -22.64033597651647
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [0.19831784863561946, 0.259681755695889]
    - [0.19831784863561946, -0.259681755695889]
    - [0.06147727530740645, 0.0]
    - [9.881068740132571e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.688006390120642e-06}
  stable: true
  collocation_multipliers:
  - [0.19831784863561946, 0.259681755695889]
  - [0.19831784863561946, -0.259681755695889]
  - [0.06147727530740645, 0.0]
  - [9.881068740132571e-06, 0.0]
  arclength: 50.87733460279517
  newton_iterations: 4
- parameter: 12.876656786826075
  frequency_hz: 12.8766567868
  initial_state: [-0.6110502561476445, -0.3335874784516557, 36.37926733773325, -205.1699748787533]
  metrics:
    stroke_amplitude_deg: 42.1694621298375
    mean_lift_N: 0.021540615224898266
    mean_lift_gf: 2.1965314582347966
    mean_drag_N: 0.016291685890670128
    lift_to_drag: 1.3221845405965063
    lift_coefficient: 1.3860162132486749
    aero_power_W: 0.07245822235756028
    damping_power_W: 0.002172945460302303
    input_power_W: 0.07463616886508084
    rotation_amplitude_deg: 67.81902295385386
    alpha_midstroke_deg: 25.0303067107306
    flip_phase_deg: -22.8837568383156
    flip_duration: 0.2125
    floquet_multipliers:
    - [0.7847031822395185, 0.0]
    - [0.08582579822336216, 0.16461129333998936]
    - [0.08582579822336216, -0.16461129333998936]
    - [2.5574042093591362e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.700567960963414e-05}
  stable: true
  collocation_multipliers:
  - [0.7847031822395185, 0.0]
  - [0.08582579822336216, 0.16461129333998936]
  - [0.08582579822336216, -0.16461129333998936]
  - [2.5574042093591362e-06, 0.0]
  arclength: 50.97544056694459
  newton_iterations: 5
- parameter: 12.883757265091932
  frequency_hz: 12.8837572651
  initial_state: [-0.6111550245283055, -0.3036957812758622, 36.138691058017464, -204.83826529099534]
  metrics:
    stroke_amplitude_deg: 42.044515299620684
    mean_lift_N: 0.021323139109400653
    mean_lift_gf: 2.1743550661439586
    mean_drag_N: 0.016143114586737322
    lift_to_drag: 1.3208813574871776
    lift_coefficient: 1.3786687863669749
    aero_power_W: 0.07184879242655924
    damping_power_W: 0.0021895050061694994
    input_power_W: 0.07403359485468347
    rotation_amplitude_deg: 67.82684148456546
    alpha_midstroke_deg: 25.023690682487363
    flip_phase_deg: -23.329102032977527
    flip_duration: 0.20750000000000002
    floquet_multipliers:
    - [0.6417640330461445, 0.0]
    - [0.014397296641383445, 0.2607947506942628]
    - [0.014397296641383445, -0.2607947506942628]
    - [1.7325117224733202e-06, 0.0]
    stable: true
    periodicity_residual: 0.0007465240193535007
  verification: {status: verified, energy_balance_error: -6.35195150863568e-05}
  stable: true
  collocation_multipliers:
  - [1.154807525128211, 0.0]
  - [0.030435810634006813, 0.23467993707261095]
  - [0.030435810634006813, -0.23467993707261095]
  - [1.1936864076358304e-06, 0.0]
  arclength: 51.102978320338835
  newton_iterations: 5
- parameter: 12.885657448943968
  frequency_hz: 12.8856574489
  initial_state: [-0.6128443790310526, -0.25975545030655206, 35.963769286321906, -204.54890796429908]
  metrics:
    stroke_amplitude_deg: 42.00854286716268
    mean_lift_N: 0.021099775928873618
    mean_lift_gf: 2.1515783604873855
    mean_drag_N: 0.01595378265726592
    lift_to_drag: 1.322556310447418
    lift_coefficient: 1.3661614155036335
    aero_power_W: 0.0713760118366604
    damping_power_W: 0.0022146345218568182
    input_power_W: 0.07359215125580663
    rotation_amplitude_deg: 67.84250076289472
    alpha_midstroke_deg: 25.03829146831219
    flip_phase_deg: -24.074736573287197
    flip_duration: 0.2015
    floquet_multipliers:
    - [4.395319399564372, 0.0]
    - [0.018240559615600522, 0.2670865085636654]
    - [0.018240559615600522, -0.2670865085636654]
    - [2.6337699987259067e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0449154750052274e-05}
  stable: false
  collocation_multipliers:
  - [4.395319399564372, 0.0]
  - [0.018240559615600522, 0.2670865085636654]
  - [0.018240559615600522, -0.2670865085636654]
  - [2.6337699987259067e-07, 0.0]
  arclength: 51.26877739975135
  newton_iterations: 5
- parameter: 12.882277317113882
  frequency_hz: 12.8822773171
  initial_state: [-0.6146577284117399, -0.23066838852146965, 35.94002269637917, -204.4107962826045]
  metrics:
    stroke_amplitude_deg: 42.05621138812054
    mean_lift_N: 0.020997229024597636
    mean_lift_gf: 2.141121486399294
    mean_drag_N: 0.015844546129303326
    lift_to_drag: 1.3252023032559324
    lift_coefficient: 1.3571535111479465
    aero_power_W: 0.0712923846056019
    damping_power_W: 0.00223203947601564
    input_power_W: 0.07352884201390919
    rotation_amplitude_deg: 67.85695714748171
    alpha_midstroke_deg: 25.425714324611285
    flip_phase_deg: -24.617198935700355
    flip_duration: 0.19775
    floquet_multipliers:
    - [3.8420006826157334, 0.0]
    - [0.01837938376987916, 0.33150546564621347]
    - [0.01837938376987916, -0.33150546564621347]
    - [2.164991033417641e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0084344736617585e-05}
  stable: false
  collocation_multipliers:
  - [3.8420006826157334, 0.0]
  - [0.01837938376987916, 0.33150546564621347]
  - [0.01837938376987916, -0.33150546564621347]
  - [2.164991033417641e-07, 0.0]
  arclength: 51.376546801369486
  newton_iterations: 6
- parameter: 12.87525351734116
  frequency_hz: 12.8752535173
  initial_state: [-0.6169842517881368, -0.20098873504871806, 35.98781125596921, -204.29446794786136]
  metrics:
    stroke_amplitude_deg: 42.15718673635448
    mean_lift_N: 0.020925326500971883
    mean_lift_gf: 2.133789469489773
    mean_drag_N: 0.015746380271220238
    lift_to_drag: 1.32889757141311
    lift_coefficient: 1.3475037821973697
    aero_power_W: 0.07139443328834016
    damping_power_W: 0.002250741714065898
    input_power_W: 0.07364337590215037
    rotation_amplitude_deg: 67.87601991718064
    alpha_midstroke_deg: 26.007323017103253
    flip_phase_deg: -25.21014778336346
    flip_duration: 0.19425
    floquet_multipliers:
    - [3.070999649251462, 0.0]
    - [0.03315928509276731, 0.43239111229010285]
    - [0.03315928509276731, -0.43239111229010285]
    - [1.681610010690115e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.442989927685655e-05}
  stable: false
  collocation_multipliers:
  - [3.070999649251462, 0.0]
  - [0.03315928509276731, 0.43239111229010285]
  - [0.03315928509276731, -0.43239111229010285]
  - [1.681610010690115e-07, 0.0]
  arclength: 51.48431620298762
  newton_iterations: 5
- parameter: 12.86245718947394
  frequency_hz: 12.8624571895
  initial_state: [-0.6206913500846806, -0.16076287363626052, 36.12419701580159, -204.06020123541367]
  metrics:
    stroke_amplitude_deg: 42.351611530622414
    mean_lift_N: 0.02086639839850824
    mean_lift_gf: 2.1277804753415532
    mean_drag_N: 0.015624577773239898
    lift_to_drag: 1.3354855856806558
    lift_coefficient: 1.3340505946422216
    aero_power_W: 0.07172775271909253
    damping_power_W: 0.0022758151485434207
    input_power_W: 0.07399596379152949
    rotation_amplitude_deg: 67.90341797311447
    alpha_midstroke_deg: 26.726801728438062
    flip_phase_deg: -26.052134008075924
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [3.42905746770405, 0.0]
    - [0.08649369951117153, 0.5195702596510688]
    - [0.08649369951117153, -0.5195702596510688]
    - [1.0492586486862613e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010276339028272551}
  stable: false
  collocation_multipliers:
  - [3.42905746770405, 0.0]
  - [0.08649369951117153, 0.5195702596510688]
  - [0.08649369951117153, -0.5195702596510688]
  - [1.0492586486862613e-07, 0.0]
  arclength: 51.62441642509119
  newton_iterations: 5
- parameter: 13.044587478208586
  frequency_hz: 13.0445874782
  initial_state: [-0.5897819668424641, -0.13522628525159303, 33.441596750755096, -194.5748823912651]
  metrics:
    stroke_amplitude_deg: 39.8358242061665
    mean_lift_N: 0.019552097386903527
    mean_lift_gf: 1.993759070314891
    mean_drag_N: 0.015221152267890064
    lift_to_drag: 1.2845346425020563
    lift_coefficient: 1.3737180650861083
    aero_power_W: 0.06640065484905164
    damping_power_W: 0.002162113477452703
    input_power_W: 0.06856026962235792
    rotation_amplitude_deg: 67.77522958504268
    alpha_midstroke_deg: 30.518880846027045
    flip_phase_deg: -25.789268498713295
    flip_duration: 0.336
    floquet_multipliers:
    - [0.04713532268495933, 0.5170660009423453]
    - [0.04713532268495933, -0.5170660009423453]
    - [0.03483379970307607, 0.0]
    - [1.9291232995552135e-05, 0.0]
    stable: true
    periodicity_residual: 0.00016551536404278399
  verification: {status: verified, energy_balance_error: -3.644536639342403e-05}
  stable: true
  collocation_multipliers:
  - [0.05543104030173314, 0.5135945898060765]
  - [0.05543104030173314, -0.5135945898060765]
  - [0.0342074072929129, 0.0]
  - [2.026936187266732e-05, 0.0]
  arclength: 51.80654671382584
  newton_iterations: 3
- parameter: 13.102218328847359
  frequency_hz: 13.1022183288
  initial_state: [-0.5804868342352654, -0.14001770528225363, 32.641514689311215, -192.1176814019226]
  metrics:
    stroke_amplitude_deg: 39.094084036747006
    mean_lift_N: 0.019186371079190544
    mean_lift_gf: 1.9564653657661428
    mean_drag_N: 0.015123681761359378
    lift_to_drag: 1.2686309710781691
    lift_coefficient: 1.3873743551444129
    aero_power_W: 0.06475954749935263
    damping_power_W: 0.002126712188842442
    input_power_W: 0.0668927802308173
    rotation_amplitude_deg: 67.73033946985937
    alpha_midstroke_deg: 31.31776017581639
    flip_phase_deg: -25.405439545580457
    flip_duration: 0.33225000000000005
    floquet_multipliers:
    - [0.10239033458885297, 0.4818281331481294]
    - [0.10239033458885297, -0.4818281331481294]
    - [0.03261204218248921, 0.0]
    - [2.6396322499413052e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.747752447609454e-05}
  stable: true
  collocation_multipliers:
  - [0.10239033458885297, 0.4818281331481294]
  - [0.10239033458885297, -0.4818281331481294]
  - [0.03261204218248921, 0.0]
  - [2.6396322499413052e-05, 0.0]
  arclength: 51.92493140150336
  newton_iterations: 6
- parameter: 13.161534965146783
  frequency_hz: 13.1615349651
  initial_state: [-0.5710405188695596, -0.14578344178822528, 31.844387324481588, -189.68139541979278]
  metrics:
    stroke_amplitude_deg: 38.34738696126502
    mean_lift_N: 0.018814023706914474
    mean_lift_gf: 1.918496500529179
    mean_drag_N: 0.015024845317737134
    lift_to_drag: 1.2521941696600456
    lift_coefficient: 1.4012306311797387
    aero_power_W: 0.06312934433962253
    damping_power_W: 0.0020926961822233317
    input_power_W: 0.06522346472546545
    rotation_amplitude_deg: 67.68782581812161
    alpha_midstroke_deg: 32.047903629799514
    flip_phase_deg: -24.988454307972948
    flip_duration: 0.328
    floquet_multipliers:
    - [-0.030164793875634754, 0.517832009437088]
    - [-0.030164793875634754, -0.517832009437088]
    - [0.058188732069957144, 0.0]
    - [1.5266530918880337e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1835755361678636e-05}
  stable: true
  collocation_multipliers:
  - [-0.030164793875634754, 0.517832009437088]
  - [-0.030164793875634754, -0.517832009437088]
  - [0.058188732069957144, 0.0]
  - [1.5266530918880337e-05, 0.0]
  arclength: 52.04331608918088
  newton_iterations: 4
- parameter: 13.24591778348902
  frequency_hz: 13.2459177835
  initial_state: [-0.5582472751357644, -0.152721080665165, 30.739573400187904, -186.34605267063725]
  metrics:
    stroke_amplitude_deg: 37.32855647813004
    mean_lift_N: 0.018291186557934377
    mean_lift_gf: 1.8651819487729628
    mean_drag_N: 0.014872043524698283
    lift_to_drag: 1.2299040496726532
    lift_coefficient: 1.4194102880573178
    aero_power_W: 0.060856962221025136
    damping_power_W: 0.0020491275152767375
    input_power_W: 0.0629047992787827
    rotation_amplitude_deg: 67.62870150933855
    alpha_midstroke_deg: 33.05265297839048
    flip_phase_deg: -24.395467872827304
    flip_duration: 0.32200000000000006
    floquet_multipliers:
    - [0.031107980797668595, 0.491154042984676]
    - [0.031107980797668595, -0.491154042984676]
    - [0.047271050029479456, 0.0]
    - [2.4622705834474767e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0514452537270756e-05}
  stable: true
  collocation_multipliers:
  - [0.031107980797668595, 0.491154042984676]
  - [0.031107980797668595, -0.491154042984676]
  - [0.047271050029479456, 0.0]
  - [2.4622705834474767e-05, 0.0]
  arclength: 52.19721618316165
  newton_iterations: 6
- parameter: 13.282653010156185
  frequency_hz: 13.2826530102
  initial_state: [-0.5529311456461959, -0.1549621600193934, 30.26777383220241, -184.93957569097142]
  metrics:
    stroke_amplitude_deg: 36.90114526756768
    mean_lift_N: 0.018065710144272218
    mean_lift_gf: 1.8421897533074207
    mean_drag_N: 0.01479958242271591
    lift_to_drag: 1.2206905322236066
    lift_coefficient: 1.4266527035684096
    aero_power_W: 0.05987998975857436
    damping_power_W: 0.0020319826448988447
    input_power_W: 0.06191338901838048
    rotation_amplitude_deg: 67.60378689847872
    alpha_midstroke_deg: 33.455285288487495
    flip_phase_deg: -24.144239816777795
    flip_duration: 0.31925
    floquet_multipliers:
    - [-0.044386923554267634, 0.503325859918532]
    - [-0.044386923554267634, -0.503325859918532]
    - [0.06640419452163267, 0.0]
    - [1.781978959983575e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2880590607857465e-05}
  stable: true
  collocation_multipliers:
  - [-0.044386923554267634, 0.503325859918532]
  - [-0.044386923554267634, -0.503325859918532]
  - [0.06640419452163267, 0.0]
  - [1.781978959983575e-05, 0.0]
  arclength: 52.27416623015204
  newton_iterations: 4
- parameter: 13.33221892481392
  frequency_hz: 13.3322189248
  initial_state: [-0.5458545319099315, -0.15775020136366028, 29.64410613820939, -183.0921148195853]
  metrics:
    stroke_amplitude_deg: 36.334185620152844
    mean_lift_N: 0.017763182966470323
    mean_lift_gf: 1.811340566500316
    mean_drag_N: 0.014701228539684535
    lift_to_drag: 1.208278812789036
    lift_coefficient: 1.4361428035108448
    aero_power_W: 0.05858914995154468
    damping_power_W: 0.0020106589014306526
    input_power_W: 0.06059907048860845
    rotation_amplitude_deg: 67.57205301473992
    alpha_midstroke_deg: 34.03739041969198
    flip_phase_deg: -23.80831419963336
    flip_duration: 0.31575000000000003
    floquet_multipliers:
    - [0.009615249681817734, 0.48588603665388724]
    - [0.009615249681817734, -0.48588603665388724]
    - [0.050431007447608416, 0.0]
    - [2.883026803313495e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2184417367004807e-05}
  stable: true
  collocation_multipliers:
  - [0.009615249681817734, 0.48588603665388724]
  - [0.009615249681817734, -0.48588603665388724]
  - [0.050431007447608416, 0.0]
  - [2.883026803313495e-05, 0.0]
  arclength: 52.374201291239544
  newton_iterations: 5
- parameter: 13.39953404252085
  frequency_hz: 13.3995340425
  initial_state: [-0.536587678950387, -0.16001859059820905, 28.814009422080474, -180.66913673284506]
  metrics:
    stroke_amplitude_deg: 35.587668176873116
    mean_lift_N: 0.017354794275595872
    mean_lift_gf: 1.769696509572165
    mean_drag_N: 0.014559614584407453
    lift_to_drag: 1.1919817090613032
    lift_coefficient: 1.447950059963723
    aero_power_W: 0.05686393694580723
    damping_power_W: 0.001985200314373484
    input_power_W: 0.05884609909947054
    rotation_amplitude_deg: 67.53023097549423
    alpha_midstroke_deg: 34.73349474918046
    flip_phase_deg: -23.375416282400227
    flip_duration: 0.3105
    floquet_multipliers:
    - [0.026622296211233333, 0.46778417129769984]
    - [0.026622296211233333, -0.46778417129769984]
    - [0.04354323338266966, 0.0]
    - [4.031838594053416e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.162892284558722e-05}
  stable: true
  collocation_multipliers:
  - [0.026622296211233333, 0.46778417129769984]
  - [0.026622296211233333, -0.46778417129769984]
  - [0.04354323338266966, 0.0]
  - [4.031838594053416e-05, 0.0]
  arclength: 52.5042468706533
  newton_iterations: 6
- parameter: 13.429468422205781
  frequency_hz: 13.4294684222
  initial_state: [-0.5326640266724102, -0.16002614916594612, 28.44833449447559, -179.62077354254092]
  metrics:
    stroke_amplitude_deg: 35.266856414455084
    mean_lift_N: 0.017174122832456354
    mean_lift_gf: 1.7512731495930163
    mean_drag_N: 0.014490786891027299
    lift_to_drag: 1.1851753090848764
    lift_coefficient: 1.4525663927129022
    aero_power_W: 0.05609646988614543
    damping_power_W: 0.0019751420927194355
    input_power_W: 0.0580740512720556
    rotation_amplitude_deg: 67.51156673720358
    alpha_midstroke_deg: 35.0742223559898
    flip_phase_deg: -23.198970131647247
    flip_duration: 0.30800000000000005
    floquet_multipliers:
    - [-0.0732480982916339, 0.49592635530706014]
    - [-0.0732480982916339, -0.49592635530706014]
    - [0.06853673935517689, 0.0]
    - [2.375173055113132e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.200315179163753e-05}
  stable: true
  collocation_multipliers:
  - [-0.0732480982916339, 0.49592635530706014]
  - [-0.0732480982916339, -0.49592635530706014]
  - [0.06853673935517689, 0.0]
  - [2.375173055113132e-05, 0.0]
  arclength: 52.56926966036018
  newton_iterations: 4
- parameter: 13.469605140809776
  frequency_hz: 13.4696051408
  initial_state: [-0.5273684131155398, -0.16002456093732706, 27.967976478701395, -178.25407708230085]
  metrics:
    stroke_amplitude_deg: 34.83865176931452
    mean_lift_N: 0.01693154487871886
    mean_lift_gf: 1.7265370823593031
    mean_drag_N: 0.014400576468400858
    lift_to_drag: 1.175754659257683
    lift_coefficient: 1.4587361592576453
    aero_power_W: 0.05509390972851878
    damping_power_W: 0.0019631149919998223
    input_power_W: 0.057055395435382045
    rotation_amplitude_deg: 67.48822455261215
    alpha_midstroke_deg: 35.50534413841346
    flip_phase_deg: -22.966976419245896
    flip_duration: 0.30475
    floquet_multipliers:
    - [-0.05411236436921965, 0.4899536856811166]
    - [-0.05411236436921965, -0.4899536856811166]
    - [0.05736530721678975, 0.0]
    - [3.086413972922254e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8556197431078368e-05}
  stable: true
  collocation_multipliers:
  - [-0.05411236436921965, 0.4899536856811166]
  - [-0.05411236436921965, -0.4899536856811166]
  - [0.05736530721678975, 0.0]
  - [3.086413972922254e-05, 0.0]
  arclength: 52.653799286979115
  newton_iterations: 4
- parameter: 13.522953007297584
  frequency_hz: 13.5229530073
  initial_state: [-0.5206266827157034, -0.15812973109885495, 27.334751123527038, -176.49110441832192]
  metrics:
    stroke_amplitude_deg: 34.28633283365645
    mean_lift_N: 0.016609182869517854
    mean_lift_gf: 1.6936653056362625
    mean_drag_N: 0.014271092471115309
    lift_to_drag: 1.1638340164311065
    lift_coefficient: 1.465803271923015
    aero_power_W: 0.05376194827147585
    damping_power_W: 0.0019495269475810156
    input_power_W: 0.05571226486656994
    rotation_amplitude_deg: 67.45924498148973
    alpha_midstroke_deg: 36.045126027145024
    flip_phase_deg: -22.69431035897471
    flip_duration: 0.30025
    floquet_multipliers:
    - [-0.012924456187819053, 0.47181991531059614]
    - [-0.012924456187819053, -0.47181991531059614]
    - [0.04047466638351272, 0.0]
    - [5.595761897321707e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.417367459321966e-05}
  stable: true
  collocation_multipliers:
  - [-0.012924456187819053, 0.47181991531059614]
  - [-0.012924456187819053, -0.47181991531059614]
  - [0.04047466638351272, 0.0]
  - [5.595761897321707e-05, 0.0]
  arclength: 52.763687801583735
  newton_iterations: 5
- parameter: 13.554785945961807
  frequency_hz: 13.554785946
  initial_state: [-0.5166686493725825, -0.1563200667666755, 26.96245053288965, -175.47371900195614]
  metrics:
    stroke_amplitude_deg: 33.962048821382446
    mean_lift_N: 0.01641611542844011
    mean_lift_gf: 1.673977905649749
    mean_drag_N: 0.014191762722557608
    lift_to_drag: 1.1567354774292362
    lift_coefficient: 1.4696363220242121
    aero_power_W: 0.052978317429871635
    damping_power_W: 0.0019428524363803387
    input_power_W: 0.05492052539094209
    rotation_amplitude_deg: 67.44231431475285
    alpha_midstroke_deg: 36.360751572944395
    flip_phase_deg: -22.54813495846585
    flip_duration: 0.29725
    floquet_multipliers:
    - [0.00828345411766213, 0.4563647545871027]
    - [0.00828345411766213, -0.4563647545871027]
    - [0.027867604161708987, 0.0]
    - [9.287192865667979e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1734689449843172e-05}
  stable: true
  collocation_multipliers:
  - [0.00828345411766213, 0.4563647545871027]
  - [0.00828345411766213, -0.4563647545871027]
  - [0.027867604161708987, 0.0]
  - [9.287192865667979e-05, 0.0]
  arclength: 52.83511533607674
  newton_iterations: 4
- parameter: 13.596177000324712
  frequency_hz: 13.5961770003
  initial_state: [-0.5116330958750749, -0.15274826943923295, 26.48118665299401, -174.18644297783675]
  metrics:
    stroke_amplitude_deg: 33.54700594124622
    mean_lift_N: 0.016162752906071047
    mean_lift_gf: 1.6481421184676772
    mean_drag_N: 0.014083708110090232
    lift_to_drag: 1.1476205541700548
    lift_coefficient: 1.473963584272918
    aero_power_W: 0.05196241387743517
    damping_power_W: 0.00193599162660597
    input_power_W: 0.05389518622541635
    rotation_amplitude_deg: 67.42190119265798
    alpha_midstroke_deg: 36.80530675576446
    flip_phase_deg: -22.385341503944748
    flip_duration: 0.29350000000000004
    floquet_multipliers:
    - [-0.017431909483851787, 0.4647344181352929]
    - [-0.017431909483851787, -0.4647344181352929]
    - [0.03057726235153913, 0.0]
    - [8.537397822375543e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.97322108013044e-05}
  stable: true
  collocation_multipliers:
  - [-0.017431909483851787, 0.4647344181352929]
  - [-0.017431909483851787, -0.4647344181352929]
  - [0.03057726235153913, 0.0]
  - [8.537397822375543e-05, 0.0]
  arclength: 52.92797113091765
  newton_iterations: 5
- parameter: 13.621379231653885
  frequency_hz: 13.6213792317
  initial_state: [-0.5086729408575922, -0.14969520667127137, 26.188774470525, -173.42071482962893]
  metrics:
    stroke_amplitude_deg: 33.29991322015487
    mean_lift_N: 0.016007675976091748
    mean_lift_gf: 1.6323286724918038
    mean_drag_N: 0.014014013599460477
    lift_to_drag: 1.142262055226493
    lift_coefficient: 1.4760887966478673
    aero_power_W: 0.051341713318730595
    damping_power_W: 0.0019327121911630475
    input_power_W: 0.05327275243056579
    rotation_amplitude_deg: 67.40922678942786
    alpha_midstroke_deg: 37.07995484621998
    flip_phase_deg: -22.30508858535342
    flip_duration: 0.29100000000000004
    floquet_multipliers:
    - [-0.00911778349380589, 0.45796653596199033]
    - [-0.00911778349380589, -0.45796653596199033]
    - [0.02002039644178722, 0.0]
    - [0.00014636322642310267, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.140591111810462e-05}
  stable: true
  collocation_multipliers:
  - [-0.00911778349380589, 0.45796653596199033]
  - [-0.00911778349380589, -0.45796653596199033]
  - [0.02002039644178722, 0.0]
  - [0.00014636322642310267, 0.0]
  arclength: 52.988327397564234
  newton_iterations: 4
- parameter: 13.653896785041876
  frequency_hz: 13.653896785
  initial_state: [-0.5049260747022559, -0.14479092507197447, 25.812283119822023, -172.45407669044164]
  metrics:
    stroke_amplitude_deg: 32.98509708284694
    mean_lift_N: 0.015805351460455665
    mean_lift_gf: 1.6116973136041017
    mean_drag_N: 0.01392030138680212
    lift_to_drag: 1.1354173319437442
    lift_coefficient: 1.478318338687859
    aero_power_W: 0.05054082356409162
    damping_power_W: 0.0019297033513888517
    input_power_W: 0.05247078623071849
    rotation_amplitude_deg: 67.393365859831
    alpha_midstroke_deg: 37.405839436934144
    flip_phase_deg: -22.224274913061866
    flip_duration: 0.28775
    floquet_multipliers:
    - [0.005848586404220896, 0.4433177627759563]
    - [0.005848586404220896, -0.4433177627759563]
    - [0.012244964279680678, 0.0]
    - [0.000269771436093498, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.942087905452793e-06}
  stable: true
  collocation_multipliers:
  - [0.005848586404220896, 0.4433177627759563]
  - [0.005848586404220896, -0.4433177627759563]
  - [0.012244964279680678, 0.0]
  - [0.000269771436093498, 0.0]
  arclength: 53.0667905442048
  newton_iterations: 4
- parameter: 13.69586938593221
  frequency_hz: 13.6958693859
  initial_state: [-0.5001792880790937, -0.13673112182247663, 25.327715071444114, -171.24340602344608]
  metrics:
    stroke_amplitude_deg: 32.58382235016771
    mean_lift_N: 0.01553899053487064
    mean_lift_gf: 1.584536058171816
    mean_drag_N: 0.01379358182192287
    lift_to_drag: 1.1265377430953938
    lift_coefficient: 1.4803080592366569
    aero_power_W: 0.04951080967792122
    damping_power_W: 0.0019281546014670347
    input_power_W: 0.05143756318031299
    rotation_amplitude_deg: 67.37658777645257
    alpha_midstroke_deg: 37.86457983351911
    flip_phase_deg: -22.1631993228679
    flip_duration: 0.2835
    floquet_multipliers:
    - [0.02638757200637075, 0.41640866161908663]
    - [0.02638757200637075, -0.41640866161908663]
    - [0.0026182180239752253, 0.0]
    - [0.0016001197211049627, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7238830703406445e-05}
  stable: true
  collocation_multipliers:
  - [0.02638757200637075, 0.41640866161908663]
  - [0.02638757200637075, -0.41640866161908663]
  - [0.0026182180239752253, 0.0]
  - [0.0016001197211049627, 0.0]
  arclength: 53.16879263483754
  newton_iterations: 6
- parameter: 13.735023454314836
  frequency_hz: 13.7350234543
  initial_state: [-0.49592511921805843, -0.1266145371778766, 24.87183043078502, -170.14164260519888]
  metrics:
    stroke_amplitude_deg: 32.217131626588355
    mean_lift_N: 0.015283201767205632
    mean_lift_gf: 1.5584528628232508
    mean_drag_N: 0.013664969990890261
    lift_to_drag: 1.118421904870202
    lift_coefficient: 1.4807930388883777
    aero_power_W: 0.04853900983359837
    damping_power_W: 0.001929254690624746
    input_power_W: 0.05046742325726601
    rotation_amplitude_deg: 67.36154287719606
    alpha_midstroke_deg: 38.29381800757309
    flip_phase_deg: -22.167018265420847
    flip_duration: 0.27875
    floquet_multipliers:
    - [0.021301092093548857, 0.4086375929906747]
    - [0.021301092093548857, -0.4086375929906747]
    - [-0.001036323742139478, 0.0019016421284087125]
    - [-0.001036323742139478, -0.0019016421284087125]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6669504856984735e-05}
  stable: true
  collocation_multipliers:
  - [0.021301092093548857, 0.4086375929906747]
  - [0.021301092093548857, -0.4086375929906747]
  - [-0.001036323742139478, 0.0019016421284087125]
  - [-0.001036323742139478, -0.0019016421284087125]
  arclength: 53.270794725470274
  newton_iterations: 5
- parameter: 13.757772773616376
  frequency_hz: 13.7577727736
  initial_state: [-0.49352595117832854, -0.11931917097315156, 24.603959264953254, -169.51080576014692]
  metrics:
    stroke_amplitude_deg: 32.00681428391812
    mean_lift_N: 0.015129882276549683
    mean_lift_gf: 1.5428186257845118
    mean_drag_N: 0.013584617676255368
    lift_to_drag: 1.1137510555777579
    lift_coefficient: 1.4803586839436305
    aero_power_W: 0.04796774010764779
    damping_power_W: 0.0019312447991472377
    input_power_W: 0.04989873633233479
    rotation_amplitude_deg: 67.35378757857144
    alpha_midstroke_deg: 38.55609764363428
    flip_phase_deg: -22.203067613274868
    flip_duration: 0.276
    floquet_multipliers:
    - [0.021432500838126145, 0.3977754671125481]
    - [0.021432500838126145, -0.3977754671125481]
    - [-0.002117584147403838, 0.0009535112703076791]
    - [-0.002117584147403838, -0.0009535112703076791]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.981578262417112e-06}
  stable: true
  collocation_multipliers:
  - [0.021432500838126145, 0.3977754671125481]
  - [0.021432500838126145, -0.3977754671125481]
  - [-0.002117584147403838, 0.0009535112703076791]
  - [-0.002117584147403838, -0.0009535112703076791]
  arclength: 53.33709608438155
  newton_iterations: 4
- parameter: 13.786084187697131
  frequency_hz: 13.7860841877
  initial_state: [-0.49062832459143296, -0.10833204671826538, 24.265183417391977, -168.72939871101897]
  metrics:
    stroke_amplitude_deg: 31.74783097786561
    mean_lift_N: 0.014932011232470625
    mean_lift_gf: 1.5226413946118833
    mean_drag_N: 0.013477513511578113
    lift_to_drag: 1.1079203311236154
    lift_coefficient: 1.4788390417571364
    aero_power_W: 0.04724711492113498
    damping_power_W: 0.001935431461812043
    input_power_W: 0.04918228792361724
    rotation_amplitude_deg: 67.34473515981902
    alpha_midstroke_deg: 38.90146892970224
    flip_phase_deg: -22.293271083119976
    flip_duration: 0.27225000000000005
    floquet_multipliers:
    - [0.023507731939485937, 0.37809574826255926]
    - [0.023507731939485937, -0.37809574826255926]
    - [-0.002209801675079419, 0.0012712110545718652]
    - [-0.002209801675079419, -0.0012712110545718652]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.255130265223083e-06}
  stable: true
  collocation_multipliers:
  - [0.023507731939485937, 0.37809574826255926]
  - [0.023507731939485937, -0.37809574826255926]
  - [-0.002209801675079419, 0.0012712110545718652]
  - [-0.002209801675079419, -0.0012712110545718652]
  arclength: 53.42328785096621
  newton_iterations: 7
- parameter: 13.801356390987133
  frequency_hz: 13.801356391
  initial_state: [-0.48913137725221695, -0.1012919438116674, 24.078429417166465, -168.3042932776193]
  metrics:
    stroke_amplitude_deg: 31.610248451063185
    mean_lift_N: 0.014821780445203719
    mean_lift_gf: 1.5114009825173447
    mean_drag_N: 0.013414984643898056
    lift_to_drag: 1.1048674924831583
    lift_coefficient: 1.4774527024598028
    aero_power_W: 0.046849807815217845
    damping_power_W: 0.001938493647418968
    input_power_W: 0.048789846120281095
    rotation_amplitude_deg: 67.34051435015085
    alpha_midstroke_deg: 39.105962257582306
    flip_phase_deg: -22.367418789021766
    flip_duration: 0.27
    floquet_multipliers:
    - [0.013191590458714944, 0.4014743309398521]
    - [0.013191590458714944, -0.4014743309398521]
    - [-0.0018699050703266085, 0.0015501274562968014]
    - [-0.0018699050703266085, -0.0015501274562968014]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.165940799392071e-05}
  stable: true
  collocation_multipliers:
  - [0.013191590458714944, 0.4014743309398521]
  - [0.013191590458714944, -0.4014743309398521]
  - [-0.0018699050703266085, 0.0015501274562968014]
  - [-0.0018699050703266085, -0.0015501274562968014]
  arclength: 53.475002910917006
  newton_iterations: 4
- parameter: 13.820140242185804
  frequency_hz: 13.8201402422
  initial_state: [-0.4873182760303113, -0.09131270435269671, 23.844196667951266, -167.77685422791643]
  metrics:
    stroke_amplitude_deg: 31.44096136979756
    mean_lift_N: 0.01468021135282283
    mean_lift_gf: 1.4969649526416084
    mean_drag_N: 0.013333460929455558
    lift_to_drag: 1.101005315161055
    lift_coefficient: 1.475123375601581
    aero_power_W: 0.04635489304415177
    damping_power_W: 0.0019434650123066701
    input_power_W: 0.04829971866748388
    rotation_amplitude_deg: 67.33573305604374
    alpha_midstroke_deg: 39.33840777084797
    flip_phase_deg: -22.490755372114805
    flip_duration: 0.26725000000000004
    floquet_multipliers:
    - [0.014214143718345201, 0.4196478435990361]
    - [0.014214143718345201, -0.4196478435990361]
    - [-0.0005088549960190166, 0.0023723046375678397]
    - [-0.0005088549960190166, -0.0023723046375678397]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8170164609223624e-05}
  stable: true
  collocation_multipliers:
  - [0.014214143718345201, 0.4196478435990361]
  - [0.014214143718345201, -0.4196478435990361]
  - [-0.0005088549960190166, 0.0023723046375678397]
  - [-0.0005088549960190166, -0.0023723046375678397]
  arclength: 53.542232488853045
  newton_iterations: 4
- parameter: 13.842761974940249
  frequency_hz: 13.8427619749
  initial_state: [-0.48522860260970013, -0.07665812923470351, 23.551364537811406, -167.1201980374663]
  metrics:
    stroke_amplitude_deg: 31.238441754005343
    mean_lift_N: 0.014498949149951802
    mean_lift_gf: 1.4784813519348403
    mean_drag_N: 0.013225450559400432
    lift_to_drag: 1.0962915089230127
    lift_coefficient: 1.4710413174360062
    aero_power_W: 0.04574206384521289
    damping_power_W: 0.0019515043248115337
    input_power_W: 0.04769319243935867
    rotation_amplitude_deg: 67.33146203371696
    alpha_midstroke_deg: 39.64276027536734
    flip_phase_deg: -22.701106338774945
    flip_duration: 0.26325000000000004
    floquet_multipliers:
    - [0.023364241703448252, 0.3980068569492138]
    - [0.023364241703448252, -0.3980068569492138]
    - [0.010550936574734266, 0.0]
    - [0.0006649735298035975, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.878077489442041e-06}
  stable: true
  collocation_multipliers:
  - [0.023364241703448252, 0.3980068569492138]
  - [0.023364241703448252, -0.3980068569492138]
  - [0.010550936574734266, 0.0]
  - [0.0006649735298035975, 0.0]
  arclength: 53.62963094016989
  newton_iterations: 5
- parameter: 13.868451076660008
  frequency_hz: 13.8684510767
  initial_state: [-0.48308568486201114, -0.05452665512310322, 23.192822823428035, -166.30194063420356]
  metrics:
    stroke_amplitude_deg: 31.012058695893508
    mean_lift_N: 0.01427148622154555
    mean_lift_gf: 1.455286588340111
    mean_drag_N: 0.013080391918226363
    lift_to_drag: 1.0910595271736088
    lift_coefficient: 1.4637424282771174
    aero_power_W: 0.045001588161436165
    damping_power_W: 0.0019642673700627556
    input_power_W: 0.04696636032706329
    rotation_amplitude_deg: 67.32920704305725
    alpha_midstroke_deg: 40.01817416132855
    flip_phase_deg: -23.0647874251356
    flip_duration: 0.25825000000000004
    floquet_multipliers:
    - [0.001749911218095937, 0.3160403233692507]
    - [0.001749911218095937, -0.3160403233692507]
    - [0.08704669090671589, 0.0]
    - [0.00013586817521772673, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0748023922989496e-05}
  stable: true
  collocation_multipliers:
  - [0.001749911218095937, 0.3160403233692507]
  - [0.001749911218095937, -0.3160403233692507]
  - [0.08704669090671589, 0.0]
  - [0.00013586817521772673, 0.0]
  arclength: 53.74324892688179
  newton_iterations: 5
- parameter: 13.894009299460576
  frequency_hz: 13.8940092995
  initial_state: [-0.4813884395924924, -0.02079961996686348, 22.776219107100594, -165.27940654616904]
  metrics:
    stroke_amplitude_deg: 30.79043286728987
    mean_lift_N: 0.013996536656800696
    mean_lift_gf: 1.4272495354479557
    mean_drag_N: 0.012889426985236646
    lift_to_drag: 1.0858928541068673
    lift_coefficient: 1.4509297902853986
    aero_power_W: 0.044171388693089036
    damping_power_W: 0.0019844918392805007
    input_power_W: 0.046158189337307615
    rotation_amplitude_deg: 67.33124026465946
    alpha_midstroke_deg: 40.48151897953556
    flip_phase_deg: -23.69130885996425
    flip_duration: 0.25125000000000003
    floquet_multipliers:
    - [0.30369744455327474, 0.0]
    - [-0.04242345532167711, 0.2862538476018398]
    - [-0.04242345532167711, -0.2862538476018398]
    - [5.544427883111464e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.001940005067248e-05}
  stable: true
  collocation_multipliers:
  - [0.30369744455327474, 0.0]
  - [-0.04242345532167711, 0.2862538476018398]
  - [-0.04242345532167711, -0.2862538476018398]
  - [5.544427883111464e-05, 0.0]
  arclength: 53.890952309607265
  newton_iterations: 7
- parameter: 13.903348164125228
  frequency_hz: 13.9033481641
  initial_state: [-0.48102360212758927, -0.0005234601274091453, 22.581732457497033, -164.74077168680003]
  metrics:
    stroke_amplitude_deg: 30.709299172990406
    mean_lift_N: 0.013861053817089724
    mean_lift_gf: 1.413434130624599
    mean_drag_N: 0.012788520037166181
    lift_to_drag: 1.0838669194563977
    lift_coefficient: 1.4425478019100868
    aero_power_W: 0.043807450034008655
    damping_power_W: 0.0019970341519165245
    input_power_W: 0.045803728200678615
    rotation_amplitude_deg: 67.33562782005934
    alpha_midstroke_deg: 40.70637571830453
    flip_phase_deg: -24.0998115579862
    flip_duration: 0.24775
    floquet_multipliers:
    - [0.4018697173046514, 0.0]
    - [-0.1318225443533141, 0.29013861999508844]
    - [-0.1318225443533141, -0.29013861999508844]
    - [3.6460109853313566e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6504884564255648e-05}
  stable: true
  collocation_multipliers:
  - [0.4018697173046514, 0.0]
  - [-0.1318225443533141, 0.29013861999508844]
  - [-0.1318225443533141, -0.29013861999508844]
  - [3.6460109853313566e-05, 0.0]
  arclength: 53.979574339242546
  newton_iterations: 5
- parameter: 13.911144724771539
  frequency_hz: 13.9111447248
  initial_state: [-0.48116349705142253, 0.027944852736803263, 22.35412783638056, -164.00807228335032]
  metrics:
    stroke_amplitude_deg: 30.64446970513669
    mean_lift_N: 0.01369933123957855
    mean_lift_gf: 1.3969430171953265
    mean_drag_N: 0.012656908901831196
    lift_to_drag: 1.0823599463212172
    lift_coefficient: 1.4301512809421286
    aero_power_W: 0.04340559637600053
    damping_power_W: 0.0020141747404400666
    input_power_W: 0.04541979575734136
    rotation_amplitude_deg: 67.34305938705198
    alpha_midstroke_deg: 40.95492761727257
    flip_phase_deg: -24.696377819256096
    flip_duration: 0.24325000000000002
    floquet_multipliers:
    - [0.7881588275540574, 0.0]
    - [-0.11547917078868047, 0.30050766599824746]
    - [-0.11547917078868047, -0.30050766599824746]
    - [2.0256424035846214e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.425145656806523e-07}
  stable: true
  collocation_multipliers:
  - [0.7881588275540574, 0.0]
  - [-0.11547917078868047, 0.30050766599824746]
  - [-0.11547917078868047, -0.30050766599824746]
  - [2.0256424035846214e-05, 0.0]
  arclength: 54.09478297776841
  newton_iterations: 6
- parameter: 13.91366965078835
  frequency_hz: 13.9136696508
  initial_state: [-0.48196131859044994, 0.05806442777033786, 22.1622774027902, -163.23814084958224]
  metrics:
    stroke_amplitude_deg: 30.62595534576948
    mean_lift_N: 0.013557112346007765
    mean_lift_gf: 1.3824407260387355
    mean_drag_N: 0.012529716523220965
    lift_to_drag: 1.081996733196857
    lift_coefficient: 1.4165017019565496
    aero_power_W: 0.04310626255878122
    damping_power_W: 0.0020321293686765603
    input_power_W: 0.045137443809163874
    rotation_amplitude_deg: 67.3532701266143
    alpha_midstroke_deg: 41.17930308049741
    flip_phase_deg: -25.35410155607899
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [0.6523814215127147, 0.0]
    - [-0.2466846405430994, 0.3659129472634708]
    - [-0.2466846405430994, -0.3659129472634708]
    - [1.357954484674352e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1005139278972242e-05}
  stable: true
  collocation_multipliers:
  - [0.6523814215127147, 0.0]
  - [-0.2466846405430994, 0.3659129472634708]
  - [-0.2466846405430994, -0.3659129472634708]
  - [1.357954484674352e-05, 0.0]
  arclength: 54.209991616294275
  newton_iterations: 5
- parameter: 13.90984995748188
  frequency_hz: 13.9098499575
  initial_state: [-0.4839860000602833, 0.10031605148738143, 21.951860867866852, -162.0969836091563]
  metrics:
    stroke_amplitude_deg: 30.667422404512173
    mean_lift_N: 0.013396102439887316
    mean_lift_gf: 1.366022284866628
    mean_drag_N: 0.012365132426407952
    lift_to_drag: 1.083377191438528
    lift_coefficient: 1.396662878013462
    aero_power_W: 0.04284248037329481
    damping_power_W: 0.0020563809667226264
    input_power_W: 0.04490023089856629
    rotation_amplitude_deg: 67.36949949780481
    alpha_midstroke_deg: 41.410288972636444
    flip_phase_deg: -26.306895628837673
    flip_duration: 0.23275
    floquet_multipliers:
    - [1.638773480796451, 0.0]
    - [-0.18533101338630992, 0.3827229380028276]
    - [-0.18533101338630992, -0.3827229380028276]
    - [6.67642255288952e-06, 0.0]
    stable: false
    periodicity_residual: 0.00038869214208564945
  verification: {status: verified, energy_balance_error: 3.0502260711100258e-05}
  stable: false
  collocation_multipliers:
  - [2.2688957030123844, 0.0]
  - [-0.14835733918143396, 0.3448179299527688]
  - [-0.14835733918143396, -0.3448179299527688]
  - [6.301625222903596e-06, 0.0]
  arclength: 54.359762846377905
  newton_iterations: 6
- parameter: 13.898149350015604
  frequency_hz: 13.89814935
  initial_state: [-0.4870048133169777, 0.1442306865067119, 21.795313324016192, -160.80418997147936]
  metrics:
    stroke_amplitude_deg: 30.779644302270793
    mean_lift_N: 0.013267581715631301
    mean_lift_gf: 1.3529168182438756
    mean_drag_N: 0.012209419894530192
    lift_to_drag: 1.0866676574515357
    lift_coefficient: 1.375508252347158
    aero_power_W: 0.042744655285846145
    damping_power_W: 0.0020809510781732527
    input_power_W: 0.04482527516404353
    rotation_amplitude_deg: 67.38985946630501
    alpha_midstroke_deg: 41.57851445357673
    flip_phase_deg: -27.331974388036205
    flip_duration: 0.2275
    floquet_multipliers:
    - [2.3312179426850292, 0.0]
    - [-0.21223959421083738, 0.46432546714453576]
    - [-0.21223959421083738, -0.46432546714453576]
    - [3.5996660256959493e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.388688070559356e-06}
  stable: false
  collocation_multipliers:
  - [2.3312179426850292, 0.0]
  - [-0.21223959421083738, 0.46432546714453576]
  - [-0.21223959421083738, -0.46432546714453576]
  - [3.5996660256959493e-06, 0.0]
  arclength: 54.509534076461534
  newton_iterations: 5
- parameter: 13.872032599984971
  frequency_hz: 13.8720326
  initial_state: [-0.49247541570419506, 0.20538742820280245, 21.653070554750247, -158.73957069468992]
  metrics:
    stroke_amplitude_deg: 31.029413814797856
    mean_lift_N: 0.01313988179937885
    mean_lift_gf: 1.3398950507440206
    mean_drag_N: 0.012008340167522275
    lift_to_drag: 1.094229645069261
    lift_coefficient: 1.3454782621942594
    aero_power_W: 0.042834813654581236
    damping_power_W: 0.00211364112250033
    input_power_W: 0.04494646656099859
    rotation_amplitude_deg: 67.42169526466182
    alpha_midstroke_deg: 41.6854686965024
    flip_phase_deg: -28.80449151225273
    flip_duration: 0.22075000000000003
    floquet_multipliers:
    - [9.286680341089601, 0.0]
    - [-0.1525590146926713, 0.4385378297551234]
    - [-0.1525590146926713, -0.4385378297551234]
    - [1.2207178591249025e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.423520323394842e-05}
  stable: false
  collocation_multipliers:
  - [9.286680341089601, 0.0]
  - [-0.1525590146926713, 0.4385378297551234]
  - [-0.1525590146926713, -0.4385378297551234]
  - [1.2207178591249025e-06, 0.0]
  arclength: 54.70423667557025
  newton_iterations: 6
- parameter: 13.84334824131875
  frequency_hz: 13.8433482413
  initial_state: [-0.49833617981314676, 0.26551765498534263, 21.547592200410453, -156.19241866499797]
  metrics:
    stroke_amplitude_deg: 31.315916532337575
    mean_lift_N: 0.013042798112632642
    mean_lift_gf: 1.3299952698049429
    mean_drag_N: 0.011816918840961074
    lift_to_drag: 1.103739332407217
    lift_coefficient: 1.316651387830479
    aero_power_W: 0.04307401954411279
    damping_power_W: 0.0021415652754904935
    input_power_W: 0.04521644567489208
    rotation_amplitude_deg: 67.45226847727383
    alpha_midstroke_deg: 24.473586853686715
    flip_phase_deg: -30.305941179918957
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [0.0063503166742419626, 0.5862430268974412]
    - [0.0063503166742419626, -0.5862430268974412]
    - [0.6397651803169856, 0.0]
    - [1.2128305650060364e-05, 0.0]
    stable: true
    periodicity_residual: 0.00016229796106045647
  verification: {status: verified, energy_balance_error: 1.9038543962280838e-05}
  stable: true
  collocation_multipliers:
  - [0.6032336074930016, 0.0]
  - [-0.021372885264548017, 0.600384743651256]
  - [-0.021372885264548017, -0.600384743651256]
  - [1.2326795762073222e-05, 0.0]
  arclength: 54.898939274678966
  newton_iterations: 8
- parameter: 13.90652157547398
  frequency_hz: 13.9065215755
  initial_state: [-0.49049291471289563, 0.2729018205323314, 21.17000254663017, -153.95648485433307]
  metrics:
    stroke_amplitude_deg: 30.798686901810843
    mean_lift_N: 0.012823897520025758
    mean_lift_gf: 1.3076736214737712
    mean_drag_N: 0.011748196907101436
    lift_to_drag: 1.0915630391140356
    lift_coefficient: 1.3262676619736375
    aero_power_W: 0.042472085825021794
    damping_power_W: 0.0021150069000105288
    input_power_W: 0.044586896684861425
    rotation_amplitude_deg: 67.42648276236943
    alpha_midstroke_deg: 24.537535864577073
    flip_phase_deg: -30.604100903681278
    flip_duration: 0.22225000000000003
    floquet_multipliers:
    - [-0.18946795736175936, 0.6543327737817833]
    - [-0.18946795736175936, -0.6543327737817833]
    - [-0.0025518719461592315, 0.0005561845743455347]
    - [-0.0025518719461592315, -0.0005561845743455347]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.396811293745019e-06}
  stable: true
  collocation_multipliers:
  - [-0.18946795736175936, 0.6543327737817833]
  - [-0.18946795736175936, -0.6543327737817833]
  - [-0.0025518719461592315, 0.0005561845743455347]
  - [-0.0025518719461592315, -0.0005561845743455347]
  arclength: 55.015760834144196
  newton_iterations: 4
- parameter: 14.009545529043939
  frequency_hz: 14.009545529
  initial_state: [-0.4776006420405381, 0.26496866730182767, 20.643139900581147, -151.55941274061482]
  metrics:
    stroke_amplitude_deg: 29.971911354821835
    mean_lift_N: 0.012524925307672297
    mean_lift_gf: 1.2771869402571008
    mean_drag_N: 0.011695434130943715
    lift_to_drag: 1.0709243596639066
    lift_coefficient: 1.347754352283372
    aero_power_W: 0.04148161035436451
    damping_power_W: 0.0020687020875536518
    input_power_W: 0.04355028233280861
    rotation_amplitude_deg: 67.3796960008371
    alpha_midstroke_deg: 24.510693482297054
    flip_phase_deg: -30.536596576616024
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.20541633023471942, 0.6247425112230329]
    - [-0.20541633023471942, -0.6247425112230329]
    - [-0.002127778766180502, 0.0020804050400619416]
    - [-0.002127778766180502, -0.0020804050400619416]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.913642792030763e-07}
  stable: true
  collocation_multipliers:
  - [-0.20541633023471942, 0.6247425112230329]
  - [-0.20541633023471942, -0.6247425112230329]
  - [-0.002127778766180502, 0.0020804050400619416]
  - [-0.002127778766180502, -0.0020804050400619416]
  arclength: 55.167628861448996
  newton_iterations: 3
- parameter: 14.155881988363882
  frequency_hz: 14.1558819884
  initial_state: [-0.4602381762526417, 0.24888421236914857, 19.93118896307826, -148.5099771520914]
  metrics:
    stroke_amplitude_deg: 28.85810638335616
    mean_lift_N: 0.01211643434339143
    mean_lift_gf: 1.235532454343882
    mean_drag_N: 0.011620807061448506
    lift_to_drag: 1.0426499880190891
    lift_coefficient: 1.3774564513284397
    aero_power_W: 0.04009679452166315
    damping_power_W: 0.0020050032175916565
    input_power_W: 0.04210165490152565
    rotation_amplitude_deg: 67.31379582090804
    alpha_midstroke_deg: 24.461216611937274
    flip_phase_deg: -30.25832059418218
    flip_duration: 0.47150000000000003
    floquet_multipliers:
    - [-0.23442080742905047, 0.5958484924360602]
    - [-0.23442080742905047, -0.5958484924360602]
    - [0.0004892453434503826, 0.0034697478265001192]
    - [0.0004892453434503826, -0.0034697478265001192]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.392686807462094e-06}
  stable: true
  collocation_multipliers:
  - [-0.23442080742905047, 0.5958484924360602]
  - [-0.23442080742905047, -0.5958484924360602]
  - [0.0004892453434503826, 0.0034697478265001192]
  - [0.0004892453434503826, -0.0034697478265001192]
  arclength: 55.36505729694523
  newton_iterations: 3
- parameter: 14.360994240330271
  frequency_hz: 14.3609942403
  initial_state: [-0.43766771019907263, 0.22206380100464532, 18.988788480390145, -144.6631458834891]
  metrics:
    stroke_amplitude_deg: 27.406836601771154
    mean_lift_N: 0.011570113600424644
    mean_lift_gf: 1.179823242434944
    mean_drag_N: 0.011506207152012584
    lift_to_drag: 1.0055540846403832
    lift_coefficient: 1.4169788144307423
    aero_power_W: 0.03821611193259637
    damping_power_W: 0.0019217243223995132
    input_power_W: 0.040137615611474116
    rotation_amplitude_deg: 67.22453439529582
    alpha_midstroke_deg: 24.606720194752835
    flip_phase_deg: -29.64640678061636
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.24973125209097535, 0.5572073036776612]
    - [-0.24973125209097535, -0.5572073036776612]
    - [0.013157679553052627, 0.0]
    - [0.0013987057220348918, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.497175614647837e-06}
  stable: true
  collocation_multipliers:
  - [-0.24973125209097535, 0.5572073036776612]
  - [-0.24973125209097535, -0.5572073036776612]
  - [0.013157679553052627, 0.0]
  - [0.0013987057220348918, 0.0]
  arclength: 55.62171426309034
  newton_iterations: 4
- parameter: 14.644241363838466
  frequency_hz: 14.6442413638
  initial_state: [-0.4094975277774048, 0.18255355427160053, 17.781707789481445, -139.91258045727693]
  metrics:
    stroke_amplitude_deg: 25.589933937000914
    mean_lift_N: 0.010866683760177263
    mean_lift_gf: 1.1080933611556711
    mean_drag_N: 0.011327577910306755
    lift_to_drag: 0.9593122065653477
    lift_coefficient: 1.4680387314180479
    aero_power_W: 0.03576487687580829
    damping_power_W: 0.0018202766795388033
    input_power_W: 0.03758537536584798
    rotation_amplitude_deg: 67.10837346427614
    alpha_midstroke_deg: 24.62535168017323
    flip_phase_deg: -28.54428250960331
    flip_duration: 0.4685
    floquet_multipliers:
    - [-0.2110709824963924, 0.5168947648899754]
    - [-0.2110709824963924, -0.5168947648899754]
    - [0.043291880587372635, 0.0]
    - [0.000722613699503262, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.901510859763223e-06}
  stable: true
  collocation_multipliers:
  - [-0.2110709824963924, 0.5168947648899754]
  - [-0.2110709824963924, -0.5168947648899754]
  - [0.043291880587372635, 0.0]
  - [0.000722613699503262, 0.0]
  arclength: 55.955368319078985
  newton_iterations: 5
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37835580273146024, 0.1354476382939718, 16.405794100763966, -134.6031912882445]
  metrics:
    stroke_amplitude_deg: 23.574878588420127
    mean_lift_N: 0.01006814392603814
    mean_lift_gf: 1.0266649595976343
    mean_drag_N: 0.011078595797426904
    lift_to_drag: 0.9087924237091988
    lift_coefficient: 1.52749760765309
    aero_power_W: 0.03295399178920534
    damping_power_W: 0.0017164246790695567
    input_power_W: 0.034669802170841924
    rotation_amplitude_deg: 66.97523117789028
    alpha_midstroke_deg: 24.564691212350596
    flip_phase_deg: -26.967389593987054
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.30738575111252003, 0.47207795403975045]
    - [-0.30738575111252003, -0.47207795403975045]
    - [0.05391038095271037, 0.0]
    - [0.0008320863611422674, 0.0]
    stable: true
    periodicity_residual: 4.4395892020753796e-05
  verification: {status: verified, energy_balance_error: -1.7718515668131363e-05}
  stable: true
  collocation_multipliers:
  - [-0.3520609823558805, 0.4623757347081768]
  - [-0.3520609823558805, -0.4623757347081768]
  - [0.05032917883247612, 0.0]
  - [0.0008319252592097807, 0.0]
  arclength: 56.388497831737
  newton_iterations: 4
