format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 527 points (512 unverified, 15 verified),
    13 folds', code: complete}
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
    method: newton
    status: Newton_Converged
    iterations: 2
    solve_time_s: 0.08932033300516196
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.19712552999408217
  continuation: {corrector: Newton (condensed collocation), time_s: 27.9215830250032, jacobian_evaluations: 3297,
    rejected_steps: 116, folds_stepped_over: 3, points: 527, continuation_time_s: 27.921658467996167,
    start_time_s: 0.31665079000231344, start: harmonic balance + CVODES cycles, verification_time_s: 11.53748341499886,
    total_time_s: 39.77579267299734}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.6259509930023341
  wall_time_s: 40.422123324002314
  date: '2026-12-16T20:19:41Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 527
  special_points:
  - kind: fold
    parameter: 11.118741925992154
    frequency_hz: 11.118741926
    between_points: [383, 384]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 80.24620036405133
    mean_lift_gf: 5.583636033011864
    aero_power_W: 0.23345943009402642
    collocation_multipliers:
    - [0.9999999999949137, 0.0]
    - [0.13359301328666956, 0.0]
    - [0.04932065496208376, 0.0]
    - [4.2997651243114794e-10, 0.0]
    floquet_multipliers:
    - [0.4656200603331688, 0.0]
    - [0.12352586347889581, 0.0]
    - [0.04573561643033777, 0.0]
    - [1.0626077123814342e-09, 0.0]
    periodicity_residual: 0.0051285427292629675
  - kind: fold
    parameter: 11.458357464241779
    frequency_hz: 11.4583574642
    between_points: [392, 393]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.97104688390834
    mean_lift_gf: 4.895218089863441
    aero_power_W: 0.19808162673684537
    collocation_multipliers:
    - [0.9999999999237266, 0.0]
    - [0.22621459042290684, 0.11748853137688706]
    - [0.22621459042290684, -0.11748853137688706]
    - [3.525677720877429e-10, 0.0]
    floquet_multipliers:
    - [0.918891835495984, 0.0]
    - [0.19864591986042457, 0.1257220081486332]
    - [0.19864591986042457, -0.1257220081486332]
    - [4.401927359438199e-10, 0.0]
    periodicity_residual: 0.0032052591205130676
  - kind: fold
    parameter: 11.456994084955424
    frequency_hz: 11.456994085
    between_points: [393, 394]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.98076733740042
    mean_lift_gf: 4.8928847087504055
    aero_power_W: 0.19813944649843673
    collocation_multipliers:
    - [1.0000000000116331, 0.0]
    - [0.1711743780284105, 0.10582111624387412]
    - [0.1711743780284105, -0.10582111624387412]
    - [5.676711872280447e-10, 0.0]
    floquet_multipliers:
    - [0.858424319080999, 0.0]
    - [0.19814049192671973, 0.11490548752456681]
    - [0.19814049192671973, -0.11490548752456681]
    - [4.993165395983698e-10, 0.0]
    periodicity_residual: 0.0025564792035409783
  - kind: fold
    parameter: 11.604620017193072
    frequency_hz: 11.6046200172
    between_points: [402, 403]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.3939446282299
    mean_lift_gf: 4.56736977577086
    aero_power_W: 0.18051945850321754
    collocation_multipliers:
    - [0.9999999999526004, 0.0]
    - [0.11410295397100831, 0.08064383236914442]
    - [0.11410295397100831, -0.08064383236914442]
    - [2.4800893722093065e-09, 0.0]
    floquet_multipliers:
    - [0.5415729358201897, 0.0]
    - [0.10115320972850878, 0.07606685755581792]
    - [0.10115320972850878, -0.07606685755581792]
    - [6.359562214034699e-09, 0.0]
    periodicity_residual: 0.004079239968379665
  - kind: fold
    parameter: 11.605844364534578
    frequency_hz: 11.6058443645
    between_points: [404, 405]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.3129821579179
    mean_lift_gf: 4.5284459616133805
    aero_power_W: 0.1798999763315446
    collocation_multipliers:
    - [1.0000000001367297, 0.0]
    - [0.18970938035773738, 0.028249768337756585]
    - [0.18970938035773738, -0.028249768337756585]
    - [1.5550483298774351e-09, 0.0]
    floquet_multipliers:
    - [0.5847691251898766, 0.0]
    - [0.1919802878321929, 0.055693266011035865]
    - [0.1919802878321929, -0.055693266011035865]
    - [2.709213718343308e-09, 0.0]
    periodicity_residual: 0.009103480557259175
  - kind: fold
    parameter: 11.933117958752641
    frequency_hz: 11.9331179588
    between_points: [427, 428]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 61.068547797696965
    mean_lift_gf: 3.775632880584108
    aero_power_W: 0.14144298316922618
    collocation_multipliers:
    - [1.3257425425755804, 0.0]
    - [0.1139341155556911, 0.10203209978357515]
    - [0.1139341155556911, -0.10203209978357515]
    - [1.6684588144272556e-08, 0.0]
    floquet_multipliers:
    - [0.41207322995939044, 0.0]
    - [0.10115832870084773, 0.07631254421648015]
    - [0.10115832870084773, -0.07631254421648015]
    - [7.635587711016459e-08, 0.0]
    periodicity_residual: 0.026121855762180235
  - kind: fold
    parameter: 12.42775742039208
    frequency_hz: 12.4277574204
    between_points: [453, 454]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.891489250468666
    mean_lift_gf: 2.7886036103040595
    aero_power_W: 0.0968883823153717
    collocation_multipliers:
    - [1.0000000000445863, 0.0]
    - [0.07885522685769325, 0.1830019645432698]
    - [0.07885522685769325, -0.1830019645432698]
    - [2.420699970286606e-07, 0.0]
    floquet_multipliers:
    - [0.613491496776306, 0.0]
    - [0.06979396766521465, 0.2064970034638074]
    - [0.06979396766521465, -0.2064970034638074]
    - [3.3318274480726943e-07, 0.0]
    periodicity_residual: 0.0024897060039158468
  - kind: fold
    parameter: 12.411360935278623
    frequency_hz: 12.4113609353
    between_points: [460, 461]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.15392987452719
    mean_lift_gf: 2.7429951491969224
    aero_power_W: 0.0970597946431477
    collocation_multipliers:
    - [0.9999999999682776, 0.0]
    - [0.4559011730501861, 0.0]
    - [0.17703190093978352, 0.0]
    - [1.4750304678833926e-07, 0.0]
    floquet_multipliers:
    - [0.7910771647241963, 0.0]
    - [0.2680614920975551, 0.24657049165819625]
    - [0.2680614920975551, -0.24657049165819625]
    - [1.1728772968910514e-07, 0.0]
    periodicity_residual: 0.004143096732333055
  - kind: fold
    parameter: 12.885709835633742
    frequency_hz: 12.8857098356
    between_points: [481, 482]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.017112333157655
    mean_lift_gf: 2.167197397797291
    aero_power_W: 0.07165304122975774
    collocation_multipliers:
    - [0.9999999999868712, 0.0]
    - [0.011515093244271662, 0.2639108228996371]
    - [0.011515093244271662, -0.2639108228996371]
    - [1.0950187085018577e-06, 0.0]
    floquet_multipliers:
    - [0.7819483626404744, 0.0]
    - [0.0019152760375625785, 0.28395162455786804]
    - [0.0019152760375625785, -0.28395162455786804]
    - [1.246135721479534e-06, 0.0]
    periodicity_residual: 0.0006404991042282357
  - kind: fold
    parameter: 12.88541433679448
    frequency_hz: 12.8854143368
    between_points: [482, 483]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.01410552297561
    mean_lift_gf: 2.1648010621840745
    aero_power_W: 0.07162615747308548
    collocation_multipliers:
    - [1.0000000000031497, 0.0]
    - [0.007236472805300763, 0.2812657594984973]
    - [0.007236472805300763, -0.2812657594984973]
    - [1.0038496064800214e-06, 0.0]
    floquet_multipliers:
    - [0.8249697435382055, 0.0]
    - [-0.000514734426935122, 0.29069420961813536]
    - [-0.000514734426935122, -0.29069420961813536]
    - [1.1357778480441242e-06, 0.0]
    periodicity_residual: 0.0010573931339475256
  - kind: fold
    parameter: 12.88360808660666
    frequency_hz: 12.8836080866
    between_points: [484, 485]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.0375098507286
    mean_lift_gf: 2.1438135985256666
    aero_power_W: 0.07129931884784155
    collocation_multipliers:
    - [0.9999999998345956, 0.0]
    - [-0.049276676343687556, 0.39959887677069605]
    - [-0.049276676343687556, -0.39959887677069605]
    - [5.263210565929482e-07, 0.0]
    floquet_multipliers:
    - [1.8353981202888574, 0.0]
    - [0.0017076786078245101, 0.3695662355958285]
    - [0.0017076786078245101, -0.3695662355958285]
    - [3.5425442238478154e-07, 0.0]
    periodicity_residual: 0.0014793482496367994
  - kind: fold
    parameter: 13.913644036037628
    frequency_hz: 13.913644036
    between_points: [514, 515]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.62750415943504
    mean_lift_gf: 1.3795761984980068
    aero_power_W: 0.04305206347590696
    collocation_multipliers:
    - [0.9942627680859811, 0.0]
    - [-0.18226046976729732, 0.35036772861058063]
    - [-0.18226046976729732, -0.35036772861058063]
    - [1.1840966058686433e-05, 0.0]
    floquet_multipliers:
    - [1.0709398390743248, 0.0]
    - [-0.1696056481663947, 0.3442071872006948]
    - [-0.1696056481663947, -0.3442071872006948]
    - [1.1515150060821032e-05, 0.0]
    periodicity_residual: 4.8377396368577054e-05
  - kind: fold
    parameter: 13.843209965485547
    frequency_hz: 13.8432099655
    between_points: [520, 521]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.31507095688545
    mean_lift_gf: 1.3306068112041352
    aero_power_W: 0.04307813903362037
    collocation_multipliers:
    - [0.9999999999847862, 0.0]
    - [-0.059151598992012756, 0.5897851712703295]
    - [-0.059151598992012756, -0.5897851712703295]
    - [7.36556513741174e-06, 0.0]
    floquet_multipliers:
    - [1.3587552043134317, 0.0]
    - [-0.026952119072561717, 0.5309096640181536]
    - [-0.026952119072561717, -0.5309096640181536]
    - [6.903928866666553e-06, 0.0]
    periodicity_residual: 0.00027616977452853066
  peaks:
    stroke_amplitude: {value_deg: 92.25929669115682, parameter: 9.733285246880742, frequency_hz: 9.733285246881419,
      stable: true}
    mean_lift: {value_gf: 6.129281147498096, parameter: 10.44604665927906, frequency_hz: 10.446046659283308,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875938902748682, -0.08909991220349564, 3.002404883286078, 41.98580389812526]
  metrics:
    stroke_amplitude_deg: 39.76521614301092
    mean_lift_N: 0.0038173266110194323
    mean_lift_gf: 0.38925898354886046
    mean_drag_N: 0.004832713876593984
    lift_to_drag: 0.7898929480405781
    lift_coefficient: 1.8319988112944596
    aero_power_W: 0.008048822211381847
    damping_power_W: 0.00010806695224246764
    input_power_W: 0.008156889163642857
    rotation_amplitude_deg: 47.342188815397165
    alpha_midstroke_deg: 43.967741846162056
    flip_phase_deg: 4.057246133828024
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.2657435959730193, 0.0]
    - [0.15804730237117104, 0.0]
    - [8.70989008844875e-05, 0.00010301414488418474]
    - [8.70989008844875e-05, -0.00010301414488418474]
    stable: true
    periodicity_residual: 5.885970101242307e-08
  verification: {status: verified, energy_balance_error: 2.2732201765417213e-12}
  stable: true
  collocation_multipliers:
  - [0.2657695719728095, 0.0]
  - [0.15804856815716234, 0.0]
  - [8.708652197053412e-05, 0.00010303134737083263]
  - [8.708652197053412e-05, -0.00010303134737083263]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043439867458416
  frequency_hz: 5.04343986746
  initial_state: [0.6915391608233742, -0.1031085405187929, 3.1109245894765327, 42.61825467354067]
  metrics:
    stroke_amplitude_deg: 40.00653974776344
    mean_lift_N: 0.003939477491723652
    mean_lift_gf: 0.40171490689722295
    mean_drag_N: 0.0048942659140168735
    lift_to_drag: 0.8049169295115807
    lift_coefficient: 1.835842926438935
    aero_power_W: 0.008254956201707651
    damping_power_W: 0.00011296201276252057
    input_power_W: 0.008367918214489414
    rotation_amplitude_deg: 47.80116209343075
    alpha_midstroke_deg: 43.535083977798806
    flip_phase_deg: 3.6210813578273537
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2779229075882152, 0.0]
    - [0.16935037686937232, 0.0]
    - [8.392878428382007e-05, 9.709358149383813e-05]
    - [8.392878428382007e-05, -9.709358149383813e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2995403939112495e-12}
  stable: true
  collocation_multipliers:
  - [0.2779229075882152, 0.0]
  - [0.16935037686937232, 0.0]
  - [8.392878428382007e-05, 9.709358149383813e-05]
  - [8.392878428382007e-05, -9.709358149383813e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.100042112160878
  frequency_hz: 5.10004211216
  initial_state: [0.6967594612178718, -0.121310796095691, 3.2561578877178294, 43.40700847320257]
  metrics:
    stroke_amplitude_deg: 40.32629172176032
    mean_lift_N: 0.0041017092687180914
    mean_lift_gf: 0.418257944223368
    mean_drag_N: 0.004972676805728203
    lift_to_drag: 0.8248493575921094
    lift_coefficient: 1.8397268465285543
    aero_power_W: 0.008526576648986251
    damping_power_W: 0.00011957180530996525
    input_power_W: 0.008646148454316393
    rotation_amplitude_deg: 48.40404452969409
    alpha_midstroke_deg: 42.92976960587559
    flip_phase_deg: 3.0713290692710693
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.2634920286587894, 0.0]
    - [0.20601510088981437, 0.0]
    - [7.965590584318872e-05, 9.038358132344554e-05]
    - [7.965590584318872e-05, -9.038358132344554e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.333579395265126e-12}
  stable: true
  collocation_multipliers:
  - [0.2634920286587894, 0.0]
  - [0.20601510088981437, 0.0]
  - [7.965590584318872e-05, 9.038358132344554e-05]
  - [7.965590584318872e-05, -9.038358132344554e-05]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.173842078322018
  frequency_hz: 5.17384207832
  initial_state: [0.7037196926498083, -0.14492222262106086, 3.45131802626701, 44.381721708234544]
  metrics:
    stroke_amplitude_deg: 40.753121492842006
    mean_lift_N: 0.004318401975622654
    mean_lift_gf: 0.44035445086983366
    mean_drag_N: 0.005071806949989474
    lift_to_drag: 0.8514523557785685
    lift_coefficient: 1.8428396230518864
    aero_power_W: 0.008885723251270055
    damping_power_W: 0.0001286001051855541
    input_power_W: 0.009014323356477139
    rotation_amplitude_deg: 49.19835246208292
    alpha_midstroke_deg: 42.15685447217849
    flip_phase_deg: 2.3827242585977206
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.24116634571078166, 0.08146396153222649]
    - [0.24116634571078166, -0.08146396153222649]
    - [7.410484768767813e-05, 8.329243733628107e-05]
    - [7.410484768767813e-05, -8.329243733628107e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.38840064187447e-12}
  stable: true
  collocation_multipliers:
  - [0.24116634571078166, 0.08146396153222649]
  - [0.24116634571078166, -0.08146396153222649]
  - [7.410484768767813e-05, 8.329243733628107e-05]
  - [7.410484768767813e-05, -8.329243733628107e-05]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.2701382887144455
  frequency_hz: 5.27013828871
  initial_state: [0.713105264218118, -0.1754707128354563, 3.7145368272475157, 45.57480821091236]
  metrics:
    stroke_amplitude_deg: 41.32897957744046
    mean_lift_N: 0.004609862133193296
    mean_lift_gf: 0.47007511568102217
    mean_drag_N: 0.005195777592820753
    lift_to_drag: 0.887232382610633
    lift_coefficient: 1.8435168888713065
    aero_power_W: 0.009362556886679694
    damping_power_W: 0.00014111661888910082
    input_power_W: 0.009503673505592634
    rotation_amplitude_deg: 50.24849488002047
    alpha_midstroke_deg: 41.13137470149865
    flip_phase_deg: 1.5259472613534917
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23409075625925327, 0.16035403282507157]
    - [0.23409075625925327, -0.16035403282507157]
    - [6.676120612605522e-05, 7.623998868889628e-05]
    - [6.676120612605522e-05, -7.623998868889628e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.508433074259682e-12}
  stable: true
  collocation_multipliers:
  - [0.23409075625925327, 0.16035403282507157]
  - [0.23409075625925327, -0.16035403282507157]
  - [6.676120612605522e-05, 7.623998868889628e-05]
  - [6.676120612605522e-05, -7.623998868889628e-05]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.395895538229109
  frequency_hz: 5.39589553823
  initial_state: [0.7259751407335843, -0.21484925836529437, 4.070635520434757, 47.02291023984367]
  metrics:
    stroke_amplitude_deg: 42.11796187332044
    mean_lift_N: 0.005005205439842577
    mean_lift_gf: 0.5103889136292799
    mean_drag_N: 0.005348302539487889
    lift_to_drag: 0.9358493471317042
    lift_coefficient: 1.8385384552984088
    aero_power_W: 0.00999867852354439
    damping_power_W: 0.0001588052899068942
    input_power_W: 0.010157483813479716
    rotation_amplitude_deg: 51.642427686463456
    alpha_midstroke_deg: 39.7616373783587
    flip_phase_deg: 0.46701006474894885
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.19664909019639157, 0.25651395643643166]
    - [0.19664909019639157, -0.25651395643643166]
    - [5.7302484853457284e-05, 6.96987771746726e-05]
    - [5.7302484853457284e-05, -6.96987771746726e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7990446188840148e-12}
  stable: true
  collocation_multipliers:
  - [0.19664909019639157, 0.25651395643643166]
  - [0.19664909019639157, -0.25651395643643166]
  - [5.7302484853457284e-05, 6.96987771746726e-05]
  - [5.7302484853457284e-05, -6.96987771746726e-05]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.560267692871142
  frequency_hz: 5.56026769287
  initial_state: [0.7440620356603924, -0.2653664968877854, 4.5535341864808885, 48.77211895526027]
  metrics:
    stroke_amplitude_deg: 43.22351552520205
    mean_lift_N: 0.005546860642253428
    mean_lift_gf: 0.5656223728034985
    mean_drag_N: 0.005531213032564666
    lift_to_drag: 1.0028289652914537
    lift_coefficient: 1.8219155863402805
    aero_power_W: 0.010851847837633335
    damping_power_W: 0.00018442685712349556
    input_power_W: 0.011036274694796653
    rotation_amplitude_deg: 53.90898011175171
    alpha_midstroke_deg: 37.92421275794644
    flip_phase_deg: -0.8334384862378749
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10120135427412155, 0.36273940180079395]
    - [0.10120135427412155, -0.36273940180079395]
    - [4.478539350467673e-05, 6.412628716008017e-05]
    - [4.478539350467673e-05, -6.412628716008017e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6082717705848404e-12}
  stable: true
  collocation_multipliers:
  - [0.10120135427412155, 0.36273940180079395]
  - [0.10120135427412155, -0.36273940180079395]
  - [4.478539350467673e-05, 6.412628716008017e-05]
  - [4.478539350467673e-05, -6.412628716008017e-05]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 5.775256156813907
  frequency_hz: 5.77525615681
  initial_state: [0.7703980587051981, -0.3297920328023229, 5.209665941665383, 50.890566906321034]
  metrics:
    stroke_amplitude_deg: 44.823575085326276
    mean_lift_N: 0.006297722998633258
    mean_lift_gf: 0.6421890246550308
    mean_drag_N: 0.005741422640195044
    lift_to_drag: 1.0968924242823754
    lift_coefficient: 1.7829560470002175
    aero_power_W: 0.012002619676724283
    damping_power_W: 0.00022272872175513415
    input_power_W: 0.012225348398521744
    rotation_amplitude_deg: 57.68768500302009
    alpha_midstroke_deg: 35.48620209638782
    flip_phase_deg: -2.4203438416179197
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.0849697545466453, 0.43980653694334043]
    - [-0.0849697545466453, -0.43980653694334043]
    - [2.7601918679850185e-05, 5.9226609221574296e-05]
    - [2.7601918679850185e-05, -5.9226609221574296e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4621801332189257e-12}
  stable: true
  collocation_multipliers:
  - [-0.0849697545466453, 0.43980653694334043]
  - [-0.0849697545466453, -0.43980653694334043]
  - [2.7601918679850185e-05, 5.9226609221574296e-05]
  - [2.7601918679850185e-05, -5.9226609221574296e-05]
  arclength: 0.8791419500000001
  newton_iterations: 2
- parameter: 6.0564456934331385
  frequency_hz: 6.05644569343
  initial_state: [0.810709227906256, -0.41145444543960885, 6.105149630023366, 53.4861960477576]
  metrics:
    stroke_amplitude_deg: 47.2491925270831
    mean_lift_N: 0.007352914867230073
    mean_lift_gf: 0.7497886502760955
    mean_drag_N: 0.005966386085719851
    lift_to_drag: 1.2323900534745458
    lift_coefficient: 1.7035217081353813
    aero_power_W: 0.013566325969657685
    damping_power_W: 0.0002823694002951067
    input_power_W: 0.013848695369963354
    rotation_amplitude_deg: 62.49172059808064
    alpha_midstroke_deg: 32.25392077233408
    flip_phase_deg: -4.342254615713661
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.36467052705477565, 0.3945928397047107]
    - [-0.36467052705477565, -0.3945928397047107]
    - [5.262585148588868e-07, 5.150807854371546e-05]
    - [5.262585148588868e-07, -5.150807854371546e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.627552375079591e-13}
  stable: true
  collocation_multipliers:
  - [-0.36467052705477565, 0.3945928397047107]
  - [-0.36467052705477565, -0.3945928397047107]
  - [5.262585148588868e-07, 5.150807854371546e-05]
  - [5.262585148588868e-07, -5.150807854371546e-05]
  arclength: 1.1928845350000001
  newton_iterations: 2
- parameter: 6.148051967697115
  frequency_hz: 6.1480519677
  initial_state: [0.8256317485293704, -0.4376927162401666, 6.41147803110028, 54.29559481942931]
  metrics:
    stroke_amplitude_deg: 48.14175498915646
    mean_lift_N: 0.007716692258484337
    mean_lift_gf: 0.7868836206537744
    mean_drag_N: 0.00603073276225812
    lift_to_drag: 1.2795613008716595
    lift_coefficient: 1.6711862584808719
    aero_power_W: 0.014098497680655697
    damping_power_W: 0.0003045926205083754
    input_power_W: 0.014403090301219588
    rotation_amplitude_deg: 64.02158307776104
    alpha_midstroke_deg: 31.19138853943127
    flip_phase_deg: -4.937240727186171
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.44030115269355785, 0.33188862968278304]
    - [-0.44030115269355785, -0.33188862968278304]
    - [-2.025229504789653e-05, 4.4232981055860986e-05]
    - [-2.025229504789653e-05, -4.4232981055860986e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.854445161405113e-12}
  stable: true
  collocation_multipliers:
  - [-0.44030115269355785, 0.33188862968278304]
  - [-0.44030115269355785, -0.33188862968278304]
  - [-2.025229504789653e-05, 4.4232981055860986e-05]
  - [-2.025229504789653e-05, -4.4232981055860986e-05]
  arclength: 1.294850875125
  newton_iterations: 2
- parameter: 6.2062331149162215
  frequency_hz: 6.20623311492
  initial_state: [0.8365874041095029, -0.45770800181282045, 6.701338297000638, 54.67173408657247]
  metrics:
    stroke_amplitude_deg: 48.81368030416513
    mean_lift_N: 0.007986662186280942
    mean_lift_gf: 0.8144128918928424
    mean_drag_N: 0.006121825581721649
    lift_to_drag: 1.3046209957577464
    lift_coefficient: 1.650967838022488
    aero_power_W: 0.014578957342053785
    damping_power_W: 0.0003219822575603025
    input_power_W: 0.014900939610302262
    rotation_amplitude_deg: 65.00412378548168
    alpha_midstroke_deg: 30.409489472224656
    flip_phase_deg: -5.323532138779925
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04230002937597768, 0.11147172424657953]
    - [0.04230002937597768, -0.11147172424657953]
    - [0.1126205717851706, 0.0]
    - [4.002799680215104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.172819419295316e-10}
  stable: true
  collocation_multipliers:
  - [0.04230002937597768, 0.11147172424657953]
  - [0.04230002937597768, -0.11147172424657953]
  - [0.1126205717851706, 0.0]
  - [4.002799680215104e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 6
- parameter: 6.223442258172639
  frequency_hz: 6.22344225817
  initial_state: [0.8420921983153749, -0.46966781681556297, 6.944902002098067, 54.5498855973845]
  metrics:
    stroke_amplitude_deg: 49.176514240081694
    mean_lift_N: 0.008129886458659162
    mean_lift_gf: 0.8290177031564461
    mean_drag_N: 0.006248306727075114
    lift_to_drag: 1.301134341473795
    lift_coefficient: 1.646721817038429
    aero_power_W: 0.014975193859285542
    damping_power_W: 0.00033255049727104116
    input_power_W: 0.015307748343545036
    rotation_amplitude_deg: 65.14472395938937
    alpha_midstroke_deg: 29.623044564212414
    flip_phase_deg: -5.479576553838898
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [-0.2160857365369695, 0.07608184465750806]
    - [-0.2160857365369695, -0.07608184465750806]
    - [0.007851250384125786, 0.0]
    - [1.334910846331963e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.604555786719312e-07}
  stable: true
  collocation_multipliers:
  - [-0.2160857365369695, 0.07608184465750806]
  - [-0.2160857365369695, -0.07608184465750806]
  - [0.007851250384125786, 0.0]
  - [1.334910846331963e-06, 0.0]
  arclength: 1.4274071172875
  newton_iterations: 7
- parameter: 6.229574215228887
  frequency_hz: 6.22957421523
  initial_state: [0.8437517778493293, -0.472853042525538, 7.003382136506854, 54.543424931382624]
  metrics:
    stroke_amplitude_deg: 49.28216644409306
    mean_lift_N: 0.0081705305594259
    mean_lift_gf: 0.8331622480078212
    mean_drag_N: 0.0062769062859308385
    lift_to_drag: 1.3016811446969445
    lift_coefficient: 1.6446236049166678
    aero_power_W: 0.015074373232691124
    damping_power_W: 0.00033552738966193105
    input_power_W: 0.015409902612176726
    rotation_amplitude_deg: 65.17034612724916
    alpha_midstroke_deg: 29.373398495439385
    flip_phase_deg: -5.530104963444124
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.24697866796270984, 0.0617871281476979]
    - [-0.24697866796270984, -0.0617871281476979]
    - [0.0049645028283411006, 0.0]
    - [1.6501240485467861e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2912629761768976e-07}
  stable: true
  collocation_multipliers:
  - [-0.24697866796270984, 0.0617871281476979]
  - [-0.24697866796270984, -0.0617871281476979]
  - [0.0049645028283411006, 0.0]
  - [1.6501240485467861e-06, 0.0]
  arclength: 1.447290553611875
  newton_iterations: 4
- parameter: 6.2383618933819065
  frequency_hz: 6.23836189338
  initial_state: [0.8460449875074539, -0.47712517080867944, 7.079640602503672, 54.54265848162778]
  metrics:
    stroke_amplitude_deg: 49.42702658510764
    mean_lift_N: 0.00822600639367058
    mean_lift_gf: 0.8388192087685988
    mean_drag_N: 0.006313298896565928
    lift_to_drag: 1.3029648252746366
    lift_coefficient: 1.641464571932784
    aero_power_W: 0.015205220033124273
    damping_power_W: 0.0003395710566299324
    input_power_W: 0.015544789139487657
    rotation_amplitude_deg: 65.20127531199869
    alpha_midstroke_deg: 29.049283819904087
    flip_phase_deg: -5.600948812540888
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.29464730841669406, 0.0439213790653865]
    - [-0.29464730841669406, -0.0439213790653865]
    - [0.002497629426916681, 0.0]
    - [2.2829779626647903e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2546111305523812e-07}
  stable: true
  collocation_multipliers:
  - [-0.29464730841669406, 0.0439213790653865]
  - [-0.29464730841669406, -0.0439213790653865]
  - [0.002497629426916681, 0.0]
  - [2.2829779626647903e-06, 0.0]
  arclength: 1.4731390208335624
  newton_iterations: 4
- parameter: 6.250935723697893
  frequency_hz: 6.2509357237
  initial_state: [0.8492195395069089, -0.48288229797040527, 7.17971441008191, 54.54970480363754]
  metrics:
    stroke_amplitude_deg: 49.62619057345432
    mean_lift_N: 0.008302053116933265
    mean_lift_gf: 0.8465738164340795
    mean_drag_N: 0.00635970278015176
    lift_to_drag: 1.3054152692235022
    lift_coefficient: 1.6367642642475277
    aero_power_W: 0.015378925859223227
    damping_power_W: 0.0003450788377307399
    input_power_W: 0.015723978192602184
    rotation_amplitude_deg: 65.2399013737988
    alpha_midstroke_deg: 28.624126266435617
    flip_phase_deg: -5.700334816501692
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.3225100757976682, 0.031341302641706384]
    - [-0.3225100757976682, -0.031341302641706384]
    - [0.001493522402055829, 0.0]
    - [3.029830613178172e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6856008993808076e-06}
  stable: true
  collocation_multipliers:
  - [-0.3225100757976682, 0.031341302641706384]
  - [-0.3225100757976682, -0.031341302641706384]
  - [0.001493522402055829, 0.0]
  - [3.029830613178172e-06, 0.0]
  arclength: 1.506742028221756
  newton_iterations: 4
- parameter: 6.269064232133679
  frequency_hz: 6.26906423213
  initial_state: [0.8536496961668517, -0.49075401854990297, 7.313383628477429, 54.5633051367172]
  metrics:
    stroke_amplitude_deg: 49.90265003486196
    mean_lift_N: 0.008407711680634474
    mean_lift_gf: 0.8573479914786878
    mean_drag_N: 0.00641953120184138
    lift_to_drag: 1.3097080481862609
    lift_coefficient: 1.6298127997272411
    aero_power_W: 0.0156133802262719
    damping_power_W: 0.00035263954571457376
    input_power_W: 0.01596599900056863
    rotation_amplitude_deg: 65.2865805862792
    alpha_midstroke_deg: 28.01099360090382
    flip_phase_deg: -5.84105282290633
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.3623326453020207, 0.01888287855790577]
    - [-0.3623326453020207, -0.01888287855790577]
    - [0.0006972057665234379, 0.0]
    - [4.7978652459101135e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3009782753420397e-06}
  stable: true
  collocation_multipliers:
  - [-0.3623326453020207, 0.01888287855790577]
  - [-0.3623326453020207, -0.01888287855790577]
  - [0.0006972057665234379, 0.0]
  - [4.7978652459101135e-06, 0.0]
  arclength: 1.550425937826408
  newton_iterations: 4
- parameter: 6.295350932863483
  frequency_hz: 6.29535093286
  initial_state: [0.8598060527276118, -0.5018122188088825, 7.499159125857144, 54.55058804007992]
  metrics:
    stroke_amplitude_deg: 50.28700554662951
    mean_lift_N: 0.008557013111232858
    mean_lift_gf: 0.872572500418885
    mean_drag_N: 0.006499382067573018
    lift_to_drag: 1.3165887190915975
    lift_coefficient: 1.6198818089320737
    aero_power_W: 0.015941160518755403
    damping_power_W: 0.00036301484065041423
    input_power_W: 0.016304171947704546
    rotation_amplitude_deg: 65.345281097773
    alpha_midstroke_deg: 27.18372175191134
    flip_phase_deg: -6.043454431867037
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [-0.3688458240295273, 0.0023060387753537064]
    - [-0.3688458240295273, -0.0023060387753537064]
    - [0.00028367130564288333, 0.0]
    - [1.0302783998426623e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0925326853283073e-07}
  stable: true
  collocation_multipliers:
  - [-0.3688458240295273, 0.0023060387753537064]
  - [-0.3688458240295273, -0.0023060387753537064]
  - [0.00028367130564288333, 0.0]
  - [1.0302783998426623e-05, 0.0]
  arclength: 1.6072150203124556
  newton_iterations: 4
- parameter: 6.3132395078577925
  frequency_hz: 6.31323950786
  initial_state: [0.8636165339071031, -0.5096394355211601, 7.63302069633511, 54.44682667567269]
  metrics:
    stroke_amplitude_deg: 50.52999755148895
    mean_lift_N: 0.008658344811344428
    mean_lift_gf: 0.8829054581681234
    mean_drag_N: 0.006555286710334127
    lift_to_drag: 1.320818629899882
    lift_coefficient: 1.6141517553097169
    aero_power_W: 0.016174885056088082
    damping_power_W: 0.000369477552219923
    input_power_W: 0.01654432546804945
    rotation_amplitude_deg: 65.38022464321284
    alpha_midstroke_deg: 26.650440973752215
    flip_phase_deg: -6.186124607645826
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.31547559843988043, 0.038506184639860525]
    - [-0.31547559843988043, -0.038506184639860525]
    - [-2.447282666333542e-05, 5.567859363443222e-05]
    - [-2.447282666333542e-05, -5.567859363443222e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.244894095457159e-06}
  stable: true
  collocation_multipliers:
  - [-0.31547559843988043, 0.038506184639860525]
  - [-0.31547559843988043, -0.038506184639860525]
  - [-2.447282666333542e-05, 5.567859363443222e-05]
  - [-2.447282666333542e-05, -5.567859363443222e-05]
  arclength: 1.6441279239283864
  newton_iterations: 3
- parameter: 6.326154085338088
  frequency_hz: 6.32615408534
  initial_state: [0.865634639131241, -0.5167078535594634, 7.757235960606124, 54.181634582909275]
  metrics:
    stroke_amplitude_deg: 50.67293557658319
    mean_lift_N: 0.008734253982021446
    mean_lift_gf: 0.8906460393734299
    mean_drag_N: 0.0066062377215951795
    lift_to_drag: 1.3221222653659552
    lift_coefficient: 1.6125260050237897
    aero_power_W: 0.01638114040191601
    damping_power_W: 0.0003732509590643259
    input_power_W: 0.016754489532789407
    rotation_amplitude_deg: 65.40229775399456
    alpha_midstroke_deg: 26.291335986240686
    flip_phase_deg: -6.3081198383052035
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.12589496370233624, 0.11667834357122842]
    - [-0.12589496370233624, -0.11667834357122842]
    - [0.004084204376033663, 0.0]
    - [2.9916935067017016e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.859433012233813e-06}
  stable: true
  collocation_multipliers:
  - [-0.12589496370233624, 0.11667834357122842]
  - [-0.12589496370233624, -0.11667834357122842]
  - [0.004084204376033663, 0.0]
  - [2.9916935067017016e-06, 0.0]
  arclength: 1.6681213112787414
  newton_iterations: 4
- parameter: 6.329307066151056
  frequency_hz: 6.32930706615
  initial_state: [0.8659310257700001, -0.5190268303647327, 7.797626154836816, 54.06878190743907]
  metrics:
    stroke_amplitude_deg: 50.69986206902869
    mean_lift_N: 0.008754165451698503
    mean_lift_gf: 0.8926764442188212
    mean_drag_N: 0.0066225932966632334
    lift_to_drag: 1.3218636657197798
    lift_coefficient: 1.612877687731099
    aero_power_W: 0.01644458982872913
    damping_power_W: 0.0003740185916969047
    input_power_W: 0.016818701106223292
    rotation_amplitude_deg: 65.40784796189281
    alpha_midstroke_deg: 26.201483051511104
    flip_phase_deg: -6.345333028148831
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.07313467621351954, 0.12637786238404977]
    - [-0.07313467621351954, -0.12637786238404977]
    - [0.012986888182606498, 0.0]
    - [1.2865048289689297e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.51087724746902e-06}
  stable: true
  collocation_multipliers:
  - [-0.07313467621351954, 0.12637786238404977]
  - [-0.07313467621351954, -0.12637786238404977]
  - [0.012986888182606498, 0.0]
  - [1.2865048289689297e-06, 0.0]
  arclength: 1.6759191621676068
  newton_iterations: 3
- parameter: 6.332917994326944
  frequency_hz: 6.33291799433
  initial_state: [0.8662133781696758, -0.5220113222332065, 7.848475942710361, 53.93148508687817]
  metrics:
    stroke_amplitude_deg: 50.72882495586883
    mean_lift_N: 0.008777786855212626
    mean_lift_gf: 0.8950851570324857
    mean_drag_N: 0.006642905081509493
    lift_to_drag: 1.3213777327099812
    lift_coefficient: 1.6135419758167964
    aero_power_W: 0.016522487456729185
    damping_power_W: 0.0003749127943082204
    input_power_W: 0.016897513625402677
    rotation_amplitude_deg: 65.41405227631493
    alpha_midstroke_deg: 26.101850040681196
    flip_phase_deg: -6.3916032002924155
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [-0.06086851237565973, 0.12537122624869335]
    - [-0.06086851237565973, -0.12537122624869335]
    - [0.021773478718583074, 0.0]
    - [8.348397708703172e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.7095294482564595e-06}
  stable: true
  collocation_multipliers:
  - [-0.06086851237565973, 0.12537122624869335]
  - [-0.06086851237565973, -0.12537122624869335]
  - [0.021773478718583074, 0.0]
  - [8.348397708703172e-07, 0.0]
  arclength: 1.6860563683231318
  newton_iterations: 4
- parameter: 6.337392614403817
  frequency_hz: 6.3373926144
  initial_state: [0.8665948814261814, -0.5259282072809627, 7.913640370612448, 53.77912207288496]
  metrics:
    stroke_amplitude_deg: 50.76707983335455
    mean_lift_N: 0.008807828329842454
    mean_lift_gf: 0.8981485349066658
    mean_drag_N: 0.006668568988164988
    lift_to_drag: 1.3207973622937854
    lift_coefficient: 1.6143430171638757
    aero_power_W: 0.016620616056327475
    damping_power_W: 0.0003761759393989128
    input_power_W: 0.01699691755936801
    rotation_amplitude_deg: 65.42217769515838
    alpha_midstroke_deg: 25.980508024832584
    flip_phase_deg: -6.450540376185566
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.0894640439833132, 0.11447226494247167]
    - [-0.0894640439833132, -0.11447226494247167]
    - [0.020197819584500298, 0.0]
    - [8.197537925773849e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.387436056212176e-06}
  stable: true
  collocation_multipliers:
  - [-0.0894640439833132, 0.11447226494247167]
  - [-0.0894640439833132, -0.11447226494247167]
  - [0.020197819584500298, 0.0]
  - [8.197537925773849e-07, 0.0]
  arclength: 1.6992347363253142
  newton_iterations: 6
- parameter: 6.34184029925658
  frequency_hz: 6.34184029926
  initial_state: [0.8670650704562194, -0.5298187026124653, 7.977341758462166, 53.65800054963573]
  metrics:
    stroke_amplitude_deg: 50.8098268723706
    mean_lift_N: 0.008838047564430646
    mean_lift_gf: 0.9012300392520021
    mean_drag_N: 0.006693371233322393
    lift_to_drag: 1.32041795626562
    lift_coefficient: 1.6148897301654062
    aero_power_W: 0.01671587011176638
    damping_power_W: 0.00037762396321238615
    input_power_W: 0.017093580810785602
    rotation_amplitude_deg: 65.43089217179045
    alpha_midstroke_deg: 25.83255196259067
    flip_phase_deg: -6.50778750579153
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.11779631854105643, 0.10015213110635511]
    - [-0.11779631854105643, -0.10015213110635511]
    - [0.015263434312462769, 0.0]
    - [9.485912496548046e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0741742057901225e-06}
  stable: true
  collocation_multipliers:
  - [-0.11779631854105643, 0.10015213110635511]
  - [-0.11779631854105643, -0.10015213110635511]
  - [0.015263434312462769, 0.0]
  - [9.485912496548046e-07, 0.0]
  arclength: 1.7124131043274966
  newton_iterations: 5
- parameter: 6.347756709037583
  frequency_hz: 6.34775670904
  initial_state: [0.867815880191438, -0.5348698200392671, 8.059407276218375, 53.53516591112025]
  metrics:
    stroke_amplitude_deg: 50.872855786766074
    mean_lift_N: 0.008878469108173078
    mean_lift_gf: 0.9053518896027775
    mean_drag_N: 0.0067250276974335065
    lift_to_drag: 1.3202130173473332
    lift_coefficient: 1.6152430358012735
    aero_power_W: 0.01683835771160211
    damping_power_W: 0.0003797720443653047
    input_power_W: 0.01721807827125281
    rotation_amplitude_deg: 65.44254340185667
    alpha_midstroke_deg: 25.669678837402408
    flip_phase_deg: -6.580755443014023
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.15404648639054658, 0.07645007443983108]
    - [-0.15404648639054658, -0.07645007443983108]
    - [0.009638057965223747, 0.0]
    - [1.1818782598286558e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9901545220524307e-06}
  stable: true
  collocation_multipliers:
  - [-0.15404648639054658, 0.07645007443983108]
  - [-0.15404648639054658, -0.07645007443983108]
  - [0.009638057965223747, 0.0]
  - [1.1818782598286558e-06, 0.0]
  arclength: 1.729544982730334
  newton_iterations: 6
- parameter: 6.353679039744888
  frequency_hz: 6.35367903974
  initial_state: [0.8686746722043542, -0.5397196390440064, 8.137875034310094, 53.446016151550815]
  metrics:
    stroke_amplitude_deg: 50.940862890019105
    mean_lift_N: 0.008918799104088822
    mean_lift_gf: 0.9094644046732393
    mean_drag_N: 0.006754910779482844
    lift_to_drag: 1.3203429912321722
    lift_coefficient: 1.6152353603345528
    aero_power_W: 0.016955440183687075
    damping_power_W: 0.00038206602425501377
    input_power_W: 0.017337395270873055
    rotation_amplitude_deg: 65.45281647109061
    alpha_midstroke_deg: 25.505173596961615
    flip_phase_deg: -6.649853772178066
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.19963844991492063, 0.0416028680506255]
    - [-0.19963844991492063, -0.0416028680506255]
    - [0.005279956605791553, 0.0]
    - [1.5042438417409654e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.3987160297192655e-06}
  stable: true
  collocation_multipliers:
  - [-0.19963844991492063, 0.0416028680506255]
  - [-0.19963844991492063, -0.0416028680506255]
  - [0.005279956605791553, 0.0]
  - [1.5042438417409654e-06, 0.0]
  arclength: 1.7466768611331713
  newton_iterations: 5
- parameter: 6.361684319334902
  frequency_hz: 6.36168431933
  initial_state: [0.869954258522188, -0.5459803381959936, 8.239238655775825, 53.36269321774681]
  metrics:
    stroke_amplitude_deg: 51.03807199332669
    mean_lift_N: 0.008973047643350765
    mean_lift_gf: 0.9149962161748165
    mean_drag_N: 0.006792960770570206
    lift_to_drag: 1.3209332346251075
    lift_coefficient: 1.6148039205729319
    aero_power_W: 0.017106813542061033
    damping_power_W: 0.00038530117111438113
    input_power_W: 0.017492061524306973
    rotation_amplitude_deg: 65.4686985861537
    alpha_midstroke_deg: 25.291180233611655
    flip_phase_deg: -6.737840261623443
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21231844585701284, 0.02969717715515238]
    - [-0.21231844585701284, -0.02969717715515238]
    - [0.0036621848309470926, 0.0]
    - [1.919664636075204e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0407432747764256e-06}
  stable: true
  collocation_multipliers:
  - [-0.21231844585701284, 0.02969717715515238]
  - [-0.21231844585701284, -0.02969717715515238]
  - [0.0036621848309470926, 0.0]
  - [1.919664636075204e-06, 0.0]
  arclength: 1.7689483030568598
  newton_iterations: 5
- parameter: 6.372667277816806
  frequency_hz: 6.37266727782
  initial_state: [0.8718662685491152, -0.5541546074992064, 8.372650660222302, 53.29361809233786]
  metrics:
    stroke_amplitude_deg: 51.17856632899821
    mean_lift_N: 0.009047381597520478
    mean_lift_gf: 0.922576169998978
    mean_drag_N: 0.006842360410128953
    lift_to_drag: 1.3222603100718526
    lift_coefficient: 1.6136775590300376
    aero_power_W: 0.01730655773450494
    damping_power_W: 0.00038991557567083897
    input_power_W: 0.01769660657310687
    rotation_amplitude_deg: 65.48818754430772
    alpha_midstroke_deg: 25.120921576229772
    flip_phase_deg: -6.850659995880426
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.2696257988654622, 0.019887757226996428]
    - [-0.2696257988654622, -0.019887757226996428]
    - [0.0014057668396420587, 0.0]
    - [3.008733849087962e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.530422883163182e-06}
  stable: true
  collocation_multipliers:
  - [-0.2696257988654622, 0.019887757226996428]
  - [-0.2696257988654622, -0.019887757226996428]
  - [0.0014057668396420587, 0.0]
  - [3.008733849087962e-06, 0.0]
  arclength: 1.7979011775576548
  newton_iterations: 6
- parameter: 6.383262049360852
  frequency_hz: 6.38326204936
  initial_state: [0.8738391961540252, -0.561763030020494, 8.499009148655366, 53.25658515630928]
  metrics:
    stroke_amplitude_deg: 51.3206302196879
    mean_lift_N: 0.009119732933917
    mean_lift_gf: 0.9299539530743933
    mean_drag_N: 0.00688886825971502
    lift_to_drag: 1.3238361643882368
    lift_coefficient: 1.6122240019733936
    aero_power_W: 0.017496675067958153
    damping_power_W: 0.00039457178174137934
    input_power_W: 0.01789124041750415
    rotation_amplitude_deg: 65.50707334417389
    alpha_midstroke_deg: 25.05905141371632
    flip_phase_deg: -6.9531740411554805
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.23189010037157004, 0.007205693895783624]
    - [-0.23189010037157004, -0.007205693895783624]
    - [0.0017131983345235054, 0.0]
    - [3.23768863598686e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.595164579663778e-07}
  stable: true
  collocation_multipliers:
  - [-0.23189010037157004, 0.007205693895783624]
  - [-0.23189010037157004, -0.007205693895783624]
  - [0.0017131983345235054, 0.0]
  - [3.23768863598686e-06, 0.0]
  arclength: 1.8268540520584498
  newton_iterations: 4
- parameter: 6.398177448821365
  frequency_hz: 6.39817744882
  initial_state: [0.8767717589185475, -0.5719208111025268, 8.67105346411861, 53.24201864897603]
  metrics:
    stroke_amplitude_deg: 51.5276424435496
    mean_lift_N: 0.009221655902888076
    mean_lift_gf: 0.9403472034678586
    mean_drag_N: 0.006951327121306498
    lift_to_drag: 1.326603645888394
    lift_coefficient: 1.609638597635182
    aero_power_W: 0.017756865977991552
    damping_power_W: 0.0004012554451372471
    input_power_W: 0.018157984684812736
    rotation_amplitude_deg: 65.53466324837915
    alpha_midstroke_deg: 25.018110593033608
    flip_phase_deg: -7.087323323346211
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.28892522153271993, 0.045026053606691506]
    - [-0.28892522153271993, -0.045026053606691506]
    - [0.0005830079555447242, 0.0]
    - [5.708054523206636e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.5304786537037485e-06}
  stable: true
  collocation_multipliers:
  - [-0.28892522153271993, 0.045026053606691506]
  - [-0.28892522153271993, -0.045026053606691506]
  - [0.0005830079555447242, 0.0]
  - [5.708054523206636e-06, 0.0]
  arclength: 1.8644927889094833
  newton_iterations: 5
- parameter: 6.4067261251578795
  frequency_hz: 6.40672612516
  initial_state: [0.8785117179330112, -0.5773898494540595, 8.765060196351714, 53.25095153269116]
  metrics:
    stroke_amplitude_deg: 51.64833690348796
    mean_lift_N: 0.009279500357222217
    mean_lift_gf: 0.9462456962593971
    mean_drag_N: 0.006984697755336245
    lift_to_drag: 1.328547158698852
    lift_coefficient: 1.6078745548094142
    aero_power_W: 0.017899456715815845
    damping_power_W: 0.00040504430533211074
    input_power_W: 0.01830476045964989
    rotation_amplitude_deg: 65.54832110748097
    alpha_midstroke_deg: 24.98782491163443
    flip_phase_deg: -7.158919377718082
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.2979657163081229, 0.05582149444531981]
    - [-0.2979657163081229, -0.05582149444531981]
    - [0.00041687213569579536, 0.0]
    - [7.185126780472833e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.417328036096455e-05}
  stable: true
  collocation_multipliers:
  - [-0.2979657163081229, 0.05582149444531981]
  - [-0.2979657163081229, -0.05582149444531981]
  - [0.00041687213569579536, 0.0]
  - [7.185126780472833e-06, 0.0]
  arclength: 1.8889579678626551
  newton_iterations: 4
- parameter: 6.41816171399341
  frequency_hz: 6.41816171399
  initial_state: [0.8809114419072291, -0.58464976292912, 8.893038887875562, 53.26685831669493]
  metrics:
    stroke_amplitude_deg: 51.814461811242076
    mean_lift_N: 0.009358312354167921
    mean_lift_gf: 0.9542822833656673
    mean_drag_N: 0.007030458525695775
    lift_to_drag: 1.3311098159478536
    lift_coefficient: 1.6054131413052148
    aero_power_W: 0.018094920441744555
    damping_power_W: 0.0004103177690516818
    input_power_W: 0.018505185516875886
    rotation_amplitude_deg: 65.56789252366481
    alpha_midstroke_deg: 24.985206894508813
    flip_phase_deg: -7.251671539708577
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.273672399445174, 0.036796253962533845]
    - [-0.273672399445174, -0.036796253962533845]
    - [0.00047024018224553206, 0.0]
    - [7.376668436411967e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.847521863648131e-06}
  stable: true
  collocation_multipliers:
  - [-0.273672399445174, 0.036796253962533845]
  - [-0.273672399445174, -0.036796253962533845]
  - [0.00047024018224553206, 0.0]
  - [7.376668436411967e-06, 0.0]
  arclength: 1.9207627005017784
  newton_iterations: 4
- parameter: 6.434342672945618
  frequency_hz: 6.43434267295
  initial_state: [0.884404547151401, -0.5943286296661171, 9.06742891499601, 53.30975604747433]
  metrics:
    stroke_amplitude_deg: 52.053135711618985
    mean_lift_N: 0.009469232957985883
    mean_lift_gf: 0.9655930371723149
    mean_drag_N: 0.00709159339045342
    lift_to_drag: 1.3352757887576014
    lift_coefficient: 1.6014935942775061
    aero_power_W: 0.018362518909874455
    damping_power_W: 0.0004177048768611565
    input_power_W: 0.018780407728762914
    rotation_amplitude_deg: 65.5936512713754
    alpha_midstroke_deg: 24.961524165636362
    flip_phase_deg: -7.374147987650964
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [-0.32656498561276814, 0.09383529027832287]
    - [-0.32656498561276814, -0.09383529027832287]
    - [0.00010736577785032793, 0.0]
    - [2.0051204343914814e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.79435750058221e-06}
  stable: true
  collocation_multipliers:
  - [-0.32656498561276814, 0.09383529027832287]
  - [-0.32656498561276814, -0.09383529027832287]
  - [0.00010736577785032793, 0.0]
  - [2.0051204343914814e-05, 0.0]
  arclength: 1.9621088529326387
  newton_iterations: 4
- parameter: 6.457616791603648
  frequency_hz: 6.4576167916
  initial_state: [0.8896282421726294, -0.6076368993611433, 9.31738381158115, 53.38261672867328]
  metrics:
    stroke_amplitude_deg: 52.407388046225684
    mean_lift_N: 0.009630886419200327
    mean_lift_gf: 0.9820771027007518
    mean_drag_N: 0.007178730175078234
    lift_to_drag: 1.341586350833331
    lift_coefficient: 1.5953253369519869
    aero_power_W: 0.018750080324661543
    damping_power_W: 0.0004285890001045094
    input_power_W: 0.019178179632870523
    rotation_amplitude_deg: 65.63153006466653
    alpha_midstroke_deg: 24.947078973266525
    flip_phase_deg: -7.538246496267697
    flip_duration: 0.2225
    floquet_multipliers:
    - [-0.29808114293691246, 0.07045002296217776]
    - [-0.29808114293691246, -0.07045002296217776]
    - [0.00013266723399771522, 0.0]
    - [1.8487698432945858e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.553380481897671e-05}
  stable: true
  collocation_multipliers:
  - [-0.29808114293691246, 0.07045002296217776]
  - [-0.29808114293691246, -0.07045002296217776]
  - [0.00013266723399771522, 0.0]
  - [1.8487698432945858e-05, 0.0]
  arclength: 2.015858851092757
  newton_iterations: 5
- parameter: 6.470470186130085
  frequency_hz: 6.47047018613
  initial_state: [0.8925725100735904, -0.6144001064227196, 9.447868839888317, 53.435007799592675]
  metrics:
    stroke_amplitude_deg: 52.60421908384647
    mean_lift_N: 0.009718952410101065
    mean_lift_gf: 0.9910573345740967
    mean_drag_N: 0.0072226728602188825
    lift_to_drag: 1.3456171417691114
    lift_coefficient: 1.591545980654357
    aero_power_W: 0.01895328125660062
    damping_power_W: 0.0004343866589932088
    input_power_W: 0.019388043342908647
    rotation_amplitude_deg: 65.64954843350317
    alpha_midstroke_deg: 24.955996101807195
    flip_phase_deg: -7.621720803526038
    flip_duration: 0.21950000000000003
    floquet_multipliers:
    - [-0.3195487043418809, 0.0962284001216772]
    - [-0.3195487043418809, -0.0962284001216772]
    - [3.819170992532053e-05, 2.2894912921244244e-05]
    - [3.819170992532053e-05, -2.2894912921244244e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9363857825988036e-05}
  stable: true
  collocation_multipliers:
  - [-0.3195487043418809, 0.0962284001216772]
  - [-0.3195487043418809, -0.0962284001216772]
  - [3.819170992532053e-05, 2.2894912921244244e-05]
  - [3.819170992532053e-05, -2.2894912921244244e-05]
  arclength: 2.050796349896834
  newton_iterations: 4
- parameter: 6.488159673263988
  frequency_hz: 6.48815967326
  initial_state: [0.896722947069629, -0.6235528604489705, 9.63081082053285, 53.49963981163114]
  metrics:
    stroke_amplitude_deg: 52.88160297339213
    mean_lift_N: 0.009842322068321693
    mean_lift_gf: 1.0036375386418086
    mean_drag_N: 0.007284676281842454
    lift_to_drag: 1.3510994432044074
    lift_coefficient: 1.586199696225268
    aero_power_W: 0.01924078448778417
    damping_power_W: 0.00044259990186568457
    input_power_W: 0.019683728505085665
    rotation_amplitude_deg: 65.67654291061012
    alpha_midstroke_deg: 24.95110070516215
    flip_phase_deg: -7.732354123050671
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.309048153838122, 0.08901087937262236]
    - [-0.309048153838122, -0.08901087937262236]
    - [3.106723724451022e-05, 3.213162626238512e-05]
    - [3.106723724451022e-05, -3.213162626238512e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7482228314659018e-05}
  stable: true
  collocation_multipliers:
  - [-0.309048153838122, 0.08901087937262236]
  - [-0.309048153838122, -0.08901087937262236]
  - [3.106723724451022e-05, 3.213162626238512e-05]
  - [3.106723724451022e-05, -3.213162626238512e-05]
  arclength: 2.096215098342134
  newton_iterations: 4
- parameter: 6.513728787799358
  frequency_hz: 6.5137287878
  initial_state: [0.9028788986340416, -0.6361293773592075, 9.89344993833937, 53.58472012506284]
  metrics:
    stroke_amplitude_deg: 53.29088504960584
    mean_lift_N: 0.010022203928488113
    mean_lift_gf: 1.0219803835650414
    mean_drag_N: 0.0073728756956380976
    lift_to_drag: 1.3593344499782354
    lift_coefficient: 1.5780130728085637
    aero_power_W: 0.01965774311021163
    damping_power_W: 0.00045452538808540686
    input_power_W: 0.020112265339097764
    rotation_amplitude_deg: 65.71382086081259
    alpha_midstroke_deg: 24.927339578867862
    flip_phase_deg: -7.882578953525023
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.3201552795420106, 0.1084634849972271]
    - [-0.3201552795420106, -0.1084634849972271]
    - [1.255306614520528e-05, 3.890074354215725e-05]
    - [1.255306614520528e-05, -3.890074354215725e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5707824150997755e-07}
  stable: true
  collocation_multipliers:
  - [-0.3201552795420106, 0.1084634849972271]
  - [-0.3201552795420106, -0.1084634849972271]
  - [1.255306614520528e-05, 3.890074354215725e-05]
  - [1.255306614520528e-05, -3.890074354215725e-05]
  arclength: 2.155259471321024
  newton_iterations: 5
- parameter: 6.528137026135841
  frequency_hz: 6.52813702614
  initial_state: [0.9064079383201956, -0.6427734416524388, 10.037517871731263, 53.629527700361436]
  metrics:
    stroke_amplitude_deg: 53.523765521873635
    mean_lift_N: 0.010123382478421603
    mean_lift_gf: 1.032297724342319
    mean_drag_N: 0.007420283448261992
    lift_to_drag: 1.3642851447666384
    lift_coefficient: 1.5731363791086574
    aero_power_W: 0.019888303452192595
    damping_power_W: 0.0004611219090608325
    input_power_W: 0.02034984555598951
    rotation_amplitude_deg: 65.73426818803554
    alpha_midstroke_deg: 24.920556081890798
    flip_phase_deg: -7.96214967968353
    flip_duration: 0.208
    floquet_multipliers:
    - [-0.33832314931467367, 0.1376335391652088]
    - [-0.33832314931467367, -0.1376335391652088]
    - [-1.8079941416473942e-06, 3.68013103975747e-05]
    - [-1.8079941416473942e-06, -3.68013103975747e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.064854668924655e-05}
  stable: true
  collocation_multipliers:
  - [-0.33832314931467367, 0.1376335391652088]
  - [-0.33832314931467367, -0.1376335391652088]
  - [-1.8079941416473942e-06, 3.68013103975747e-05]
  - [-1.8079941416473942e-06, -3.68013103975747e-05]
  arclength: 2.1936383137573023
  newton_iterations: 4
- parameter: 6.548113017753484
  frequency_hz: 6.54811301775
  initial_state: [0.9113790719500278, -0.6517391419333938, 10.239697832410418, 53.67249583573056]
  metrics:
    stroke_amplitude_deg: 53.851801540670465
    mean_lift_N: 0.010265474127959084
    mean_lift_gf: 1.0467870402185337
    mean_drag_N: 0.0074870530875630606
    lift_to_drag: 1.3710967463301857
    lift_coefficient: 1.5662416821362397
    aero_power_W: 0.02021502065759989
    damping_power_W: 0.00047036980572547516
    input_power_W: 0.020685592437960545
    rotation_amplitude_deg: 65.75930076345931
    alpha_midstroke_deg: 24.900872521704606
    flip_phase_deg: -8.06853644236426
    flip_duration: 0.20500000000000002
    floquet_multipliers:
    - [-0.3681249818878258, 0.1982585037508759]
    - [-0.3681249818878258, -0.1982585037508759]
    - [-1.7083162812096557e-05, 2.5916670431759293e-05]
    - [-1.7083162812096557e-05, -2.5916670431759293e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.764024684555376e-06}
  stable: true
  collocation_multipliers:
  - [-0.3681249818878258, 0.1982585037508759]
  - [-0.3681249818878258, -0.1982585037508759]
  - [-1.7083162812096557e-05, 2.5916670431759293e-05]
  - [-1.7083162812096557e-05, -2.5916670431759293e-05]
  arclength: 2.2435308089244645
  newton_iterations: 4
- parameter: 6.577279741257228
  frequency_hz: 6.57727974126
  initial_state: [0.9187145124939337, -0.6639346190254165, 10.531674065588083, 53.688944732148094]
  metrics:
    stroke_amplitude_deg: 54.33441339251743
    mean_lift_N: 0.01047397060763814
    mean_lift_gf: 1.0680477642862893
    mean_drag_N: 0.007582824609591504
    lift_to_drag: 1.3812755993841173
    lift_coefficient: 1.5558987424909692
    aero_power_W: 0.02069396148075985
    damping_power_W: 0.0004836264078883176
    input_power_W: 0.02117763179773527
    rotation_amplitude_deg: 65.80020914620737
    alpha_midstroke_deg: 24.91203334810432
    flip_phase_deg: -8.214203547133293
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.3583063848133119, 0.18759762454247736]
    - [-0.3583063848133119, -0.18759762454247736]
    - [-1.9570881399390394e-05, 2.3489374333285026e-05]
    - [-1.9570881399390394e-05, -2.3489374333285026e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0733709756559162e-06}
  stable: true
  collocation_multipliers:
  - [-0.3583063848133119, 0.18759762454247736]
  - [-0.3583063848133119, -0.18759762454247736]
  - [-1.9570881399390394e-05, 2.3489374333285026e-05]
  - [-1.9570881399390394e-05, -2.3489374333285026e-05]
  arclength: 2.3083910526417752
  newton_iterations: 5
- parameter: 6.594241945283617
  frequency_hz: 6.59424194528
  initial_state: [0.9229452660092774, -0.6704169228053805, 10.700285530267616, 53.645762190993885]
  metrics:
    stroke_amplitude_deg: 54.61313908543927
    mean_lift_N: 0.010595725628118504
    mean_lift_gf: 1.080463321125818
    mean_drag_N: 0.007638616398756518
    lift_to_drag: 1.3871262902851582
    lift_coefficient: 1.549955538164586
    aero_power_W: 0.020976498896021167
    damping_power_W: 0.0004910138052656378
    input_power_W: 0.02146764855557883
    rotation_amplitude_deg: 65.82091863220464
    alpha_midstroke_deg: 28.079647617305564
    flip_phase_deg: -8.292928118039843
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.3466483654956375, 0.16335442865260383]
    - [-0.3466483654956375, -0.16335442865260383]
    - [-2.2490086868942944e-05, 2.1885185876479076e-05]
    - [-2.2490086868942944e-05, -2.1885185876479076e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.328326629355111e-06}
  stable: true
  collocation_multipliers:
  - [-0.3466483654956375, 0.16335442865260383]
  - [-0.3466483654956375, -0.16335442865260383]
  - [-2.2490086868942944e-05, 2.1885185876479076e-05]
  - [-2.2490086868942944e-05, -2.1885185876479076e-05]
  arclength: 2.350550211058027
  newton_iterations: 4
- parameter: 6.6214600649970645
  frequency_hz: 6.621460065
  initial_state: [0.9289201893007359, -0.6786366339601657, 10.972287688437776, 53.24660005406938]
  metrics:
    stroke_amplitude_deg: 55.01821524474202
    mean_lift_N: 0.010791056047434619
    mean_lift_gf: 1.10038148067226
    mean_drag_N: 0.007735882255569803
    lift_to_drag: 1.3949354050296079
    lift_coefficient: 1.5426094768440064
    aero_power_W: 0.02146047499406127
    damping_power_W: 0.0005007924832334699
    input_power_W: 0.02196087133009401
    rotation_amplitude_deg: 65.85299746228013
    alpha_midstroke_deg: 28.258826269036824
    flip_phase_deg: -8.401090453535899
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.2989082120544472, 0.06312893529475297]
    - [-0.2989082120544472, -0.06312893529475297]
    - [-1.039677899119936e-05, 3.628432909696669e-05]
    - [-1.039677899119936e-05, -3.628432909696669e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.803877427153774e-05}
  stable: true
  collocation_multipliers:
  - [-0.2989082120544472, 0.06312893529475297]
  - [-0.2989082120544472, -0.06312893529475297]
  - [-1.039677899119936e-05, 3.628432909696669e-05]
  - [-1.039677899119936e-05, -3.628432909696669e-05]
  arclength: 2.4053571169991548
  newton_iterations: 5
- parameter: 6.629712759230452
  frequency_hz: 6.62971275923
  initial_state: [0.9299173163935167, -0.6797966005909001, 11.054017061628034, 52.85318298194683]
  metrics:
    stroke_amplitude_deg: 55.097900372988555
    mean_lift_N: 0.010847893095004963
    mean_lift_gf: 1.1061772465627877
    mean_drag_N: 0.0077704777299832635
    lift_to_drag: 1.396039403490875
    lift_coefficient: 1.5424050697022864
    aero_power_W: 0.021624477719905864
    damping_power_W: 0.0005018336403967448
    input_power_W: 0.022126863215088895
    rotation_amplitude_deg: 65.85940936677935
    alpha_midstroke_deg: 28.282505221614414
    flip_phase_deg: -8.428391507347754
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.18677375991172082, 0.03301279764842381]
    - [-0.18677375991172082, -0.03301279764842381]
    - [0.0008715231976219439, 0.0]
    - [4.140732866810659e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.494048889450893e-05}
  stable: true
  collocation_multipliers:
  - [-0.18677375991172082, 0.03301279764842381]
  - [-0.18677375991172082, -0.03301279764842381]
  - [0.0008715231976219439, 0.0]
  - [4.140732866810659e-06, 0.0]
  arclength: 2.423169361430021
  newton_iterations: 4
- parameter: 6.633607797622781
  frequency_hz: 6.63360779762
  initial_state: [0.9301752631064001, -0.680480753680956, 11.099275236696668, 52.591117062096615]
  metrics:
    stroke_amplitude_deg: 55.126438220746266
    mean_lift_N: 0.010875718645978368
    mean_lift_gf: 1.1090146631090503
    mean_drag_N: 0.007790839413350124
    lift_to_drag: 1.3959623692592222
    lift_coefficient: 1.5429472791183323
    aero_power_W: 0.021716159805778054
    damping_power_W: 0.0005021233400396489
    input_power_W: 0.022218255094373515
    rotation_amplitude_deg: 65.86233523326395
    alpha_midstroke_deg: 28.297339970812697
    flip_phase_deg: -8.445393719819634
    flip_duration: 0.201
    floquet_multipliers:
    - [-0.1502768180587173, 0.014881377630530943]
    - [-0.1502768180587173, -0.014881377630530943]
    - [0.0023560306990341256, 0.0]
    - [2.3871282294590235e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.262540378114398e-06}
  stable: true
  collocation_multipliers:
  - [-0.1502768180587173, 0.014881377630530943]
  - [-0.1502768180587173, -0.014881377630530943]
  - [0.0023560306990341256, 0.0]
  - [2.3871282294590235e-06, 0.0]
  arclength: 2.4347473203100845
  newton_iterations: 4
- parameter: 6.638236286208311
  frequency_hz: 6.63823628621
  initial_state: [0.9304216333482882, -0.6816139907018165, 11.154890034231093, 52.26822932689207]
  metrics:
    stroke_amplitude_deg: 55.15778968405058
    mean_lift_N: 0.010908632090130254
    mean_lift_gf: 1.1123709003717124
    mean_drag_N: 0.007815162015115649
    lift_to_drag: 1.3958292955451708
    lift_coefficient: 1.5437029815253496
    aero_power_W: 0.021825898209870586
    damping_power_W: 0.0005024147594791742
    input_power_W: 0.022328308309798872
    rotation_amplitude_deg: 65.86595074077736
    alpha_midstroke_deg: 28.30953500506123
    flip_phase_deg: -8.471688446800316
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.13792661195167666, 0.0354740482635258]
    - [-0.13792661195167666, -0.0354740482635258]
    - [0.002639063877790427, 0.0]
    - [2.373679820419136e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0868356094804182e-07}
  stable: true
  collocation_multipliers:
  - [-0.13792661195167666, 0.0354740482635258]
  - [-0.13792661195167666, -0.0354740482635258]
  - [0.002639063877790427, 0.0]
  - [2.373679820419136e-06, 0.0]
  arclength: 2.4497986668541665
  newton_iterations: 5
- parameter: 6.641207158669439
  frequency_hz: 6.64120715867
  initial_state: [0.9306039379330627, -0.6825836520024746, 11.19148438139178, 52.07407487675486]
  metrics:
    stroke_amplitude_deg: 55.17948761817768
    mean_lift_N: 0.010929870122141437
    mean_lift_gf: 1.1145365769290672
    mean_drag_N: 0.007830444031894288
    lift_to_drag: 1.395817411838056
    lift_coefficient: 1.5441098412539804
    aero_power_W: 0.021895681135953513
    damping_power_W: 0.0005027172949157241
    input_power_W: 0.022398554404632058
    rotation_amplitude_deg: 65.86820753171557
    alpha_midstroke_deg: 28.318072278103557
    flip_phase_deg: -8.491827494343314
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [-0.15615892809442, 0.01411481426393043]
    - [-0.15615892809442, -0.01411481426393043]
    - [0.0018142758577890626, 0.0]
    - [2.830184091199851e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.9635638087992625e-06}
  stable: true
  collocation_multipliers:
  - [-0.15615892809442, 0.01411481426393043]
  - [-0.15615892809442, -0.01411481426393043]
  - [0.0018142758577890626, 0.0]
  - [2.830184091199851e-06, 0.0]
  arclength: 2.45958204210782
  newton_iterations: 4
- parameter: 6.645126001023317
  frequency_hz: 6.64512600102
  initial_state: [0.9309029870717259, -0.6842116946527641, 11.243664139051534, 51.835149935391826]
  metrics:
    stroke_amplitude_deg: 55.21250488480445
    mean_lift_N: 0.010959077457862499
    mean_lift_gf: 1.1175148963063328
    mean_drag_N: 0.007851697322644261
    lift_to_drag: 1.395759032414121
    lift_coefficient: 1.5445615730740143
    aero_power_W: 0.021992017691086413
    damping_power_W: 0.0005034045862187919
    input_power_W: 0.02249515582235686
    rotation_amplitude_deg: 65.87174499257578
    alpha_midstroke_deg: 28.331155456479102
    flip_phase_deg: -8.521546047131302
    flip_duration: 0.20375000000000001
    floquet_multipliers:
    - [-0.1738033013510871, 0.0016564277344424958]
    - [-0.1738033013510871, -0.0016564277344424958]
    - [0.0010433582836086434, 0.0]
    - [3.981730679746272e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.18449923374595e-05}
  stable: true
  collocation_multipliers:
  - [-0.1738033013510871, 0.0016564277344424958]
  - [-0.1738033013510871, -0.0016564277344424958]
  - [0.0010433582836086434, 0.0]
  - [3.981730679746272e-06, 0.0]
  arclength: 2.4723004299375693
  newton_iterations: 4
- parameter: 6.650500953251039
  frequency_hz: 6.65050095325
  initial_state: [0.9314092053558233, -0.6867062726847664, 11.31323540248334, 51.554633842772716]
  metrics:
    stroke_amplitude_deg: 55.26225428925124
    mean_lift_N: 0.01099865706360275
    mean_lift_gf: 1.1215508928739937
    mean_drag_N: 0.007878391751670533
    lift_to_drag: 1.396053586859348
    lift_coefficient: 1.5448500036746795
    aero_power_W: 0.022116312954728184
    damping_power_W: 0.0005045079489527654
    input_power_W: 0.022621035457696035
    rotation_amplitude_deg: 65.87723870400153
    alpha_midstroke_deg: 28.34463422776812
    flip_phase_deg: -8.565167807931015
    flip_duration: 0.20475000000000002
    floquet_multipliers:
    - [-0.19745970501323296, 0.013139703277236911]
    - [-0.19745970501323296, -0.013139703277236911]
    - [0.0005893535045182417, 0.0]
    - [5.347652977048685e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.484712381374384e-06}
  stable: true
  collocation_multipliers:
  - [-0.19745970501323296, 0.013139703277236911]
  - [-0.19745970501323296, -0.013139703277236911]
  - [0.0005893535045182417, 0.0]
  - [5.347652977048685e-06, 0.0]
  arclength: 2.4888343341162433
  newton_iterations: 5
- parameter: 6.653996429048723
  frequency_hz: 6.65399642905
  initial_state: [0.9317987025341704, -0.688512715016988, 11.359338750163635, 51.39195098527814]
  metrics:
    stroke_amplitude_deg: 55.29809359529535
    mean_lift_N: 0.011024835780000474
    mean_lift_gf: 1.1242203790285648
    mean_drag_N: 0.007895587170531638
    lift_to_drag: 1.3963288026440892
    lift_coefficient: 1.5448960221064916
    aero_power_W: 0.022197002614392024
    damping_power_W: 0.0005054116416715502
    input_power_W: 0.022702789208577327
    rotation_amplitude_deg: 65.88071476024349
    alpha_midstroke_deg: 28.35101625494356
    flip_phase_deg: -8.595203348240956
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.21932211222626138, 0.052314827075575505]
    - [-0.21932211222626138, -0.052314827075575505]
    - [0.0003576003825331295, 0.0]
    - [6.789846375957363e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6515702555654468e-05}
  stable: true
  collocation_multipliers:
  - [-0.21932211222626138, 0.052314827075575505]
  - [-0.21932211222626138, -0.052314827075575505]
  - [0.0003576003825331295, 0.0]
  - [6.789846375957363e-06, 0.0]
  arclength: 2.4995813718323814
  newton_iterations: 4
- parameter: 6.658612236598164
  frequency_hz: 6.6586122366
  initial_state: [0.9323688703339865, -0.6911354050746983, 11.423880040914144, 51.19175520460682]
  metrics:
    stroke_amplitude_deg: 55.349616025964686
    mean_lift_N: 0.011060692603964705
    mean_lift_gf: 1.1278767575027868
    mean_drag_N: 0.007919562712770674
    lift_to_drag: 1.3966292085961778
    lift_coefficient: 1.5448923403185661
    aero_power_W: 0.02230835150889824
    damping_power_W: 0.000506863451881727
    input_power_W: 0.02281506388335259
    rotation_amplitude_deg: 65.88783127729292
    alpha_midstroke_deg: 28.36239870412819
    flip_phase_deg: -8.636086028790157
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.2227200505344411, 0.06019646384492373]
    - [-0.2227200505344411, -0.06019646384492373]
    - [0.00022056405520945167, 0.0]
    - [1.0348912756170105e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.6218279357228826e-06}
  stable: true
  collocation_multipliers:
  - [-0.2227200505344411, 0.06019646384492373]
  - [-0.2227200505344411, -0.06019646384492373]
  - [0.00022056405520945167, 0.0]
  - [1.0348912756170105e-05, 0.0]
  arclength: 2.513552520863361
  newton_iterations: 4
- parameter: 6.664792132210876
  frequency_hz: 6.66479213221
  initial_state: [0.9332095687883741, -0.6947609397174809, 11.50830780765337, 50.96066131527793]
  metrics:
    stroke_amplitude_deg: 55.42209035409859
    mean_lift_N: 0.011108354340466123
    mean_lift_gf: 1.1327369020477047
    mean_drag_N: 0.007949655746770815
    lift_to_drag: 1.3973377834604204
    lift_coefficient: 1.5446257629678697
    aero_power_W: 0.02245117873324709
    damping_power_W: 0.0005089018421278167
    input_power_W: 0.02296012216579064
    rotation_amplitude_deg: 65.89236235110144
    alpha_midstroke_deg: 28.372595532090624
    flip_phase_deg: -8.691397856908232
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.2336811569247377, 0.06964509874929212]
    - [-0.2336811569247377, -0.06964509874929212]
    - [0.0001210113223012656, 0.0]
    - [1.6459139903067985e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8114196184970266e-06}
  stable: true
  collocation_multipliers:
  - [-0.2336811569247377, 0.06964509874929212]
  - [-0.2336811569247377, -0.06964509874929212]
  - [0.0001210113223012656, 0.0]
  - [1.6459139903067985e-05, 0.0]
  arclength: 2.531715014603635
  newton_iterations: 4
- parameter: 6.673034793914753
  frequency_hz: 6.67303479391
  initial_state: [0.9344473836834485, -0.6998658710286557, 11.622978163565252, 50.693938779586475]
  metrics:
    stroke_amplitude_deg: 55.52569395132851
    mean_lift_N: 0.011173112101946952
    mean_lift_gf: 1.1393403559775206
    mean_drag_N: 0.00798962090618956
    lift_to_drag: 1.398453347553842
    lift_coefficient: 1.5440165768135063
    aero_power_W: 0.022642368164725514
    damping_power_W: 0.0005119710497235137
    input_power_W: 0.023154284642180854
    rotation_amplitude_deg: 65.9041659653555
    alpha_midstroke_deg: 28.384376172956365
    flip_phase_deg: -8.765873287785793
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-0.24992473347348493, 0.11706188321023929]
    - [-0.24992473347348493, -0.11706188321023929]
    - [1.6053808630942043e-05, 3.5809926259957856e-05]
    - [1.6053808630942043e-05, -3.5809926259957856e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.356897179796865e-06}
  stable: true
  collocation_multipliers:
  - [-0.24992473347348493, 0.11706188321023929]
  - [-0.24992473347348493, -0.11706188321023929]
  - [1.6053808630942043e-05, 3.5809926259957856e-05]
  - [1.6053808630942043e-05, -3.5809926259957856e-05]
  arclength: 2.5553262564659907
  newton_iterations: 5
- parameter: 6.678216770123327
  frequency_hz: 6.67821677012
  initial_state: [0.935289327827151, -0.7031977156520258, 11.69595513437851, 50.546803337061164]
  metrics:
    stroke_amplitude_deg: 55.59456674905372
    mean_lift_N: 0.0112144244671835
    mean_lift_gf: 1.143553044840338
    mean_drag_N: 0.008014595984630944
    lift_to_drag: 1.3992501292253103
    lift_coefficient: 1.5434900616288378
    aero_power_W: 0.022762744560628496
    damping_power_W: 0.00051406608440544
    input_power_W: 0.023276654915043618
    rotation_amplitude_deg: 65.90955022090907
    alpha_midstroke_deg: 28.386859154839147
    flip_phase_deg: -8.812965184661039
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24536287844079285, 0.10254359869410405]
    - [-0.24536287844079285, -0.10254359869410405]
    - [8.681283660473876e-06, 3.93884901455484e-05]
    - [8.681283660473876e-06, -3.93884901455484e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.690393911270703e-06}
  stable: true
  collocation_multipliers:
  - [-0.24536287844079285, 0.10254359869410405]
  - [-0.24536287844079285, -0.10254359869410405]
  - [8.681283660473876e-06, 3.93884901455484e-05]
  - [8.681283660473876e-06, -3.93884901455484e-05]
  arclength: 2.570673563676522
  newton_iterations: 4
- parameter: 6.685061293816956
  frequency_hz: 6.68506129382
  initial_state: [0.9364532197799428, -0.7076303151174119, 11.791418499739033, 50.37611072079956]
  metrics:
    stroke_amplitude_deg: 55.68803673733369
    mean_lift_N: 0.011269046535308143
    mean_lift_gf: 1.1491229456856462
    mean_drag_N: 0.00804652606293075
    lift_to_drag: 1.4004859298502874
    lift_coefficient: 1.5426419663411002
    aero_power_W: 0.022918737640527327
    damping_power_W: 0.0005169080201257636
    input_power_W: 0.023435756698261867
    rotation_amplitude_deg: 65.91861979546067
    alpha_midstroke_deg: 28.387126086444727
    flip_phase_deg: -8.874379510430817
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.2466819942409333, 0.10331551380420367]
    - [-0.2466819942409333, -0.10331551380420367]
    - [-2.9655802231872214e-06, 3.970877923991933e-05]
    - [-2.9655802231872214e-06, -3.970877923991933e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7379570545070564e-06}
  stable: true
  collocation_multipliers:
  - [-0.2466819942409333, 0.10331551380420367]
  - [-0.2466819942409333, -0.10331551380420367]
  - [-2.9655802231872214e-06, 3.970877923991933e-05]
  - [-2.9655802231872214e-06, -3.970877923991933e-05]
  arclength: 2.590625063050213
  newton_iterations: 4
- parameter: 6.694126854019158
  frequency_hz: 6.69412685402
  initial_state: [0.9380825233482927, -0.7135828922853648, 11.918123619096237, 50.181965989527484]
  metrics:
    stroke_amplitude_deg: 55.81669234846565
    mean_lift_N: 0.011342085026959494
    mean_lift_gf: 1.1565707990964798
    mean_drag_N: 0.008088041291692903
    lift_to_drag: 1.4023277846774553
    lift_coefficient: 1.5413078839923262
    aero_power_W: 0.02312425057821008
    damping_power_W: 0.0005208728199683634
    input_power_W: 0.023645584729743
    rotation_amplitude_deg: 65.93070968654322
    alpha_midstroke_deg: 28.376947790637516
    flip_phase_deg: -8.954533517577733
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.25714780048788394, 0.14298837213347007]
    - [-0.25714780048788394, -0.14298837213347007]
    - [-2.2094926687928286e-05, 2.8263898549512492e-05]
    - [-2.2094926687928286e-05, -2.8263898549512492e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9510262479414124e-05}
  stable: true
  collocation_multipliers:
  - [-0.25714780048788394, 0.14298837213347007]
  - [-0.25714780048788394, -0.14298837213347007]
  - [-2.2094926687928286e-05, 2.8263898549512492e-05]
  - [-2.2094926687928286e-05, -2.8263898549512492e-05]
  arclength: 2.6165620122360105
  newton_iterations: 4
- parameter: 6.706308939692794
  frequency_hz: 6.70630893969
  initial_state: [0.9403986550568977, -0.7217793581446306, 12.093983756107901, 49.95377087047395]
  metrics:
    stroke_amplitude_deg: 55.99835752309643
    mean_lift_N: 0.011442945544862054
    mean_lift_gf: 1.166855709631939
    mean_drag_N: 0.00814550736636446
    lift_to_drag: 1.4048167941157141
    lift_coefficient: 1.5393334684356763
    aero_power_W: 0.023408806714342492
    damping_power_W: 0.0005266466383919015
    input_power_W: 0.02393512633729831
    rotation_amplitude_deg: 65.94774942427283
    alpha_midstroke_deg: 28.35979585880015
    flip_phase_deg: -9.05986203069697
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.25950798523428864, 0.16029902517964742]
    - [-0.25950798523428864, -0.16029902517964742]
    - [-3.0124272694043095e-05, 1.540108625637128e-05]
    - [-3.0124272694043095e-05, -1.540108625637128e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3662574054422527e-05}
  stable: true
  collocation_multipliers:
  - [-0.25950798523428864, 0.16029902517964742]
  - [-0.25950798523428864, -0.16029902517964742]
  - [-3.0124272694043095e-05, 1.540108625637128e-05]
  - [-3.0124272694043095e-05, -1.540108625637128e-05]
  arclength: 2.6502800461775475
  newton_iterations: 5
- parameter: 6.713734587170116
  frequency_hz: 6.71373458717
  initial_state: [0.9418842915661726, -0.7267509456179405, 12.199706123538892, 49.84219172234763]
  metrics:
    stroke_amplitude_deg: 56.11263333417875
    mean_lift_N: 0.011504548487480674
    mean_lift_gf: 1.1731374615674746
    mean_drag_N: 0.008179055743755055
    lift_to_drag: 1.4065863894208972
    lift_coefficient: 1.5379156362365678
    aero_power_W: 0.023578495123403993
    damping_power_W: 0.000530232934913358
    input_power_W: 0.024108592065112233
    rotation_amplitude_deg: 65.9562655372083
    alpha_midstroke_deg: 28.33821680161849
    flip_phase_deg: -9.122307958897204
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.2573705324558997, 0.1474224971894151]
    - [-0.2573705324558997, -0.1474224971894151]
    - [-3.099717384584129e-05, 1.5086531451779959e-05]
    - [-3.099717384584129e-05, -1.5086531451779959e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.640860517729983e-06}
  stable: true
  collocation_multipliers:
  - [-0.2573705324558997, 0.1474224971894151]
  - [-0.2573705324558997, -0.1474224971894151]
  - [-3.099717384584129e-05, 1.5086531451779959e-05]
  - [-3.099717384584129e-05, -1.5086531451779959e-05]
  arclength: 2.6721967682395467
  newton_iterations: 4
- parameter: 6.723594472137084
  frequency_hz: 6.72359447214
  initial_state: [0.9439142489914103, -0.7333179732262823, 12.340345396625285, 49.71394751178776]
  metrics:
    stroke_amplitude_deg: 56.267638436167566
    mean_lift_N: 0.011587028567303759
    mean_lift_gf: 1.1815480890318057
    mean_drag_N: 0.008223123278005959
    lift_to_drag: 1.4090787861949114
    lift_coefficient: 1.5359046304961828
    aero_power_W: 0.023803776672790593
    damping_power_W: 0.0005351028789802614
    input_power_W: 0.024338973804588812
    rotation_amplitude_deg: 65.97054729157063
    alpha_midstroke_deg: 28.29624370021537
    flip_phase_deg: -9.202710720713796
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.2608937680586114, 0.17428752104564202]
    - [-0.2608937680586114, -0.17428752104564202]
    - [-3.203476194036643e-05, 7.573634024995376e-08]
    - [-3.203476194036643e-05, -7.573634024995376e-08]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.872505830141731e-06}
  stable: true
  collocation_multipliers:
  - [-0.2608937680586114, 0.17428752104564202]
  - [-0.2608937680586114, -0.17428752104564202]
  - [-3.203476194036643e-05, 7.573634024995376e-08]
  - [-3.203476194036643e-05, -7.573634024995376e-08]
  arclength: 2.7006885069201454
  newton_iterations: 4
- parameter: 6.7367308713939975
  frequency_hz: 6.73673087139
  initial_state: [0.9467367801547109, -0.7420403936418151, 12.529277131983095, 49.5744745655271]
  metrics:
    stroke_amplitude_deg: 56.48113460682349
    mean_lift_N: 0.011698502862654047
    mean_lift_gf: 1.1929153036617037
    mean_drag_N: 0.008281709242857942
    lift_to_drag: 1.412571067107036
    lift_coefficient: 1.5329840504914867
    aero_power_W: 0.0241062270018107
    damping_power_W: 0.0005418429679839741
    input_power_W: 0.024648119890300413
    rotation_amplitude_deg: 65.9868463358317
    alpha_midstroke_deg: 28.22773915115795
    flip_phase_deg: -9.305915587511207
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.2631778064873995, 0.2213757913717125]
    - [-0.2631778064873995, -0.2213757913717125]
    - [-2.0643877105002024e-05, 1.9828088411258417e-05]
    - [-2.0643877105002024e-05, -1.9828088411258417e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0253271228237732e-06}
  stable: true
  collocation_multipliers:
  - [-0.2631778064873995, 0.2213757913717125]
  - [-0.2631778064873995, -0.2213757913717125]
  - [-2.0643877105002024e-05, 1.9828088411258417e-05]
  - [-2.0643877105002024e-05, -1.9828088411258417e-05]
  arclength: 2.737727767204924
  newton_iterations: 4
- parameter: 6.754695899017546
  frequency_hz: 6.75469589902
  initial_state: [0.9507646808323381, -0.7538292959457134, 12.791071942323947, 49.42431115199197]
  metrics:
    stroke_amplitude_deg: 56.78357294652874
    mean_lift_N: 0.011853802481393977
    mean_lift_gf: 1.2087514575715435
    mean_drag_N: 0.008361865462602874
    lift_to_drag: 1.4176026311841827
    lift_coefficient: 1.5286681700028855
    aero_power_W: 0.024525904575203938
    damping_power_W: 0.000551399685708913
    input_power_W: 0.02507670069206444
    rotation_amplitude_deg: 66.01233008318503
    alpha_midstroke_deg: 28.11970436563431
    flip_phase_deg: -9.439303709950964
    flip_duration: 0.198
    floquet_multipliers:
    - [-0.26122750837258235, 0.20158881444174057]
    - [-0.26122750837258235, -0.20158881444174057]
    - [-1.9285582839815557e-05, 2.1503164848253243e-05]
    - [-1.9285582839815557e-05, -2.1503164848253243e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.406890985467019e-05}
  stable: true
  collocation_multipliers:
  - [-0.26122750837258235, 0.20158881444174057]
  - [-0.26122750837258235, -0.20158881444174057]
  - [-1.9285582839815557e-05, 2.1503164848253243e-05]
  - [-1.9285582839815557e-05, -2.1503164848253243e-05]
  arclength: 2.7858788055751362
  newton_iterations: 6
- parameter: 6.772183870866886
  frequency_hz: 6.77218387087
  initial_state: [0.9548651405922077, -0.7649011706797445, 13.042478653564007, 49.33283388386298]
  metrics:
    stroke_amplitude_deg: 57.08670476450613
    mean_lift_N: 0.012005932029249718
    mean_lift_gf: 1.2242643542136935
    mean_drag_N: 0.008436620689410323
    lift_to_drag: 1.4230735825683865
    lift_coefficient: 1.523986148398332
    aero_power_W: 0.024928227457290432
    damping_power_W: 0.000560768220976438
    input_power_W: 0.025489091842690187
    rotation_amplitude_deg: 66.03364078097884
    alpha_midstroke_deg: 27.95511392953183
    flip_phase_deg: -9.559662573174238
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.2571877485255758, 0.1801451793765709]
    - [-0.2571877485255758, -0.1801451793765709]
    - [-2.278816960599391e-05, 1.8869570842540777e-05]
    - [-2.278816960599391e-05, -1.8869570842540777e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7727677357225077e-06}
  stable: true
  collocation_multipliers:
  - [-0.2571877485255758, 0.1801451793765709]
  - [-0.2571877485255758, -0.1801451793765709]
  - [-2.278816960599391e-05, 1.8869570842540777e-05]
  - [-2.278816960599391e-05, -1.8869570842540777e-05]
  arclength: 2.8340298439453484
  newton_iterations: 5
- parameter: 6.782674142443235
  frequency_hz: 6.78267414244
  initial_state: [0.9573956821230872, -0.7713566333631088, 13.193061750899052, 49.294648541458784]
  metrics:
    stroke_amplitude_deg: 57.2723734185321
    mean_lift_N: 0.012098015520677016
    mean_lift_gf: 1.2336542571292965
    mean_drag_N: 0.008480676317224194
    lift_to_drag: 1.4265390009174186
    lift_coefficient: 1.5210183046418342
    aero_power_W: 0.025169697286494555
    damping_power_W: 0.0005664396628555252
    input_power_W: 0.025736826489195383
    rotation_amplitude_deg: 66.04667779217002
    alpha_midstroke_deg: 27.833865515924966
    flip_phase_deg: -9.627488950499139
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.25709273453757897, 0.16931741845469986]
    - [-0.25709273453757897, -0.16931741845469986]
    - [-2.5037953214380147e-05, 1.5660602028234548e-05]
    - [-2.5037953214380147e-05, -1.5660602028234548e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6791952985818468e-05}
  stable: true
  collocation_multipliers:
  - [-0.25709273453757897, 0.16931741845469986]
  - [-0.25709273453757897, -0.16931741845469986]
  - [-2.5037953214380147e-05, 1.5660602028234548e-05]
  - [-2.5037953214380147e-05, -1.5660602028234548e-05]
  arclength: 2.8653280188859864
  newton_iterations: 4
- parameter: 6.796670531022503
  frequency_hz: 6.79667053102
  initial_state: [0.9608492203342833, -0.7797469090384511, 13.394245762664834, 49.25779097069131]
  metrics:
    stroke_amplitude_deg: 57.52448355787939
    mean_lift_N: 0.012221951710510728
    mean_lift_gf: 1.2462922313441112
    mean_drag_N: 0.008538965607659023
    lift_to_drag: 1.4313152519958918
    lift_coefficient: 1.5168940294740454
    aero_power_W: 0.025493506477653045
    damping_power_W: 0.0005740746437897617
    input_power_W: 0.026068984508280112
    rotation_amplitude_deg: 66.06669948706458
    alpha_midstroke_deg: 27.666038299118792
    flip_phase_deg: -9.713078259336795
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [-0.25807063210787096, 0.21296717185701106]
    - [-0.25807063210787096, -0.21296717185701106]
    - [3.5202507518696773e-06, 2.6289391269474155e-05]
    - [3.5202507518696773e-06, -2.6289391269474155e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.383358284862334e-05}
  stable: true
  collocation_multipliers:
  - [-0.25807063210787096, 0.21296717185701106]
  - [-0.25807063210787096, -0.21296717185701106]
  - [3.5202507518696773e-06, 2.6289391269474155e-05]
  - [3.5202507518696773e-06, -2.6289391269474155e-05]
  arclength: 2.906015646308816
  newton_iterations: 4
- parameter: 6.815735543070754
  frequency_hz: 6.81573554307
  initial_state: [0.9656775857258523, -0.79073804790752, 13.670079606138115, 49.22118962441219]
  metrics:
    stroke_amplitude_deg: 57.8753990553916
    mean_lift_N: 0.012393126823751249
    mean_lift_gf: 1.2637472351670804
    mean_drag_N: 0.00861849133963756
    lift_to_drag: 1.4379694003698362
    lift_coefficient: 1.511054073672259
    aero_power_W: 0.02594087979811384
    damping_power_W: 0.0005845912941415123
    input_power_W: 0.02652734504889182
    rotation_amplitude_deg: 66.09288573174852
    alpha_midstroke_deg: 27.396908524636988
    flip_phase_deg: -9.820657959865986
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.2528411142724257, 0.2933343515756698]
    - [-0.2528411142724257, -0.2933343515756698]
    - [0.00018987705431162011, 0.0]
    - [2.55732837437447e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.064244963125265e-05}
  stable: true
  collocation_multipliers:
  - [-0.2528411142724257, 0.2933343515756698]
  - [-0.2528411142724257, -0.2933343515756698]
  - [0.00018987705431162011, 0.0]
  - [2.55732837437447e-06, 0.0]
  arclength: 2.9589095619584938
  newton_iterations: 6
- parameter: 6.8349428051630285
  frequency_hz: 6.83494280516
  initial_state: [0.9706135583932731, -0.8012577769004497, 13.95318915762794, 49.170529500735235]
  metrics:
    stroke_amplitude_deg: 58.234999064960526
    mean_lift_N: 0.01256897198966455
    mean_lift_gf: 1.281678451832639
    mean_drag_N: 0.008701031790457028
    lift_to_drag: 1.4445381067851903
    lift_coefficient: 1.5051313942033202
    aero_power_W: 0.02640705351342356
    damping_power_W: 0.0005952991989591938
    input_power_W: 0.027002880042136475
    rotation_amplitude_deg: 66.11828420243994
    alpha_midstroke_deg: 27.098721625359058
    flip_phase_deg: -9.918626257584313
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.196139283418387, 0.43289088472626674]
    - [-0.196139283418387, -0.43289088472626674]
    - [0.0005997923735831073, 0.0]
    - [5.046009538355351e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9528648532960966e-05}
  stable: true
  collocation_multipliers:
  - [-0.196139283418387, 0.43289088472626674]
  - [-0.196139283418387, -0.43289088472626674]
  - [0.0005997923735831073, 0.0]
  - [5.046009538355351e-07, 0.0]
  arclength: 3.0118034776081717
  newton_iterations: 5
- parameter: 6.846869772078115
  frequency_hz: 6.84686977208
  initial_state: [0.9737047882741563, -0.8072927800471292, 14.128843613876779, 49.128477113907124]
  metrics:
    stroke_amplitude_deg: 58.4598352157423
    mean_lift_N: 0.012679279711261687
    mean_lift_gf: 1.2929267090455647
    mean_drag_N: 0.008752706013768199
    lift_to_drag: 1.448612542374541
    lift_coefficient: 1.5014395267883973
    aero_power_W: 0.026700940677533407
    damping_power_W: 0.0006018473521182198
    input_power_W: 0.02730217450088425
    rotation_amplitude_deg: 66.13313441387058
    alpha_midstroke_deg: 26.889336776780524
    flip_phase_deg: -9.972467375026033
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.1378861377057135, 0.49438099032233]
    - [-0.1378861377057135, -0.49438099032233]
    - [0.0008644941873395349, 0.0]
    - [2.782102288671228e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2471791298450906e-05}
  stable: true
  collocation_multipliers:
  - [-0.1378861377057135, 0.49438099032233]
  - [-0.1378861377057135, -0.49438099032233]
  - [0.0008644941873395349, 0.0]
  - [2.782102288671228e-07, 0.0]
  arclength: 3.0461845227804623
  newton_iterations: 4
- parameter: 6.8634680066970315
  frequency_hz: 6.8634680067
  initial_state: [0.9778538770844494, -0.8144568063861638, 14.369330094535753, 49.007972956619525]
  metrics:
    stroke_amplitude_deg: 58.76366103207603
    mean_lift_N: 0.01283291269725731
    mean_lift_gf: 1.3085929137123593
    mean_drag_N: 0.008825559637310864
    lift_to_drag: 1.4540622039428517
    lift_coefficient: 1.4966935733924935
    aero_power_W: 0.027115179280334235
    damping_power_W: 0.0006102842370914001
    input_power_W: 0.02772327565499659
    rotation_amplitude_deg: 66.15310643860614
    alpha_midstroke_deg: 26.576497529990004
    flip_phase_deg: -10.033615663494844
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.25615060785405885, 0.23994943337063898]
    - [-0.25615060785405885, -0.23994943337063898]
    - [0.00031125922581617347, 0.0]
    - [1.601643138530074e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.891789037743659e-05}
  stable: true
  collocation_multipliers:
  - [-0.25615060785405885, 0.23994943337063898]
  - [-0.25615060785405885, -0.23994943337063898]
  - [0.00031125922581617347, 0.0]
  - [1.601643138530074e-06, 0.0]
  arclength: 3.0908798815044403
  newton_iterations: 4
- parameter: 6.890949147511153
  frequency_hz: 6.89094914751
  initial_state: [0.9819395638892463, -0.8146922922271944, 14.699651036086093, 47.85031830601148]
  metrics:
    stroke_amplitude_deg: 59.098744105038975
    mean_lift_N: 0.013069653090293933
    mean_lift_gf: 1.3327337154169805
    mean_drag_N: 0.008956746065254807
    lift_to_drag: 1.4591965648098475
    lift_coefficient: 1.4950717575529535
    aero_power_W: 0.0278086173421333
    damping_power_W: 0.0006151490683244407
    input_power_W: 0.02842473459572517
    rotation_amplitude_deg: 66.1706515906245
    alpha_midstroke_deg: 26.0482241169744
    flip_phase_deg: -10.046108351758779
    flip_duration: 0.184
    floquet_multipliers:
    - [-0.12526433370809595, 0.05337599570558458]
    - [-0.12526433370809595, -0.05337599570558458]
    - [0.0035093195935990314, 0.0]
    - [8.674608032408029e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.406136525806017e-05}
  stable: true
  collocation_multipliers:
  - [-0.12526433370809595, 0.05337599570558458]
  - [-0.12526433370809595, -0.05337599570558458]
  - [0.0035093195935990314, 0.0]
  - [8.674608032408029e-07, 0.0]
  arclength: 3.148983847845612
  newton_iterations: 8
- parameter: 6.89592709042571
  frequency_hz: 6.89592709043
  initial_state: [0.9821985897087434, -0.8143427134741966, 14.758368792381457, 47.46100738566486]
  metrics:
    stroke_amplitude_deg: 59.1346143364172
    mean_lift_N: 0.01311049456641759
    mean_lift_gf: 1.336898386953505
    mean_drag_N: 0.0089834150906561
    lift_to_drag: 1.4594109739016936
    lift_coefficient: 1.4957630005621587
    aero_power_W: 0.027943217288832548
    damping_power_W: 0.0006151303492486699
    input_power_W: 0.028560362901804283
    rotation_amplitude_deg: 66.17322931888017
    alpha_midstroke_deg: 25.975065839421294
    flip_phase_deg: -10.057075052648825
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.1999496173958446, 0.17740774104693166]
    - [-0.1999496173958446, -0.17740774104693166]
    - [0.0014017396997929403, 0.0]
    - [5.607424776372327e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.056155868867364e-05}
  stable: true
  collocation_multipliers:
  - [-0.1999496173958446, 0.17740774104693166]
  - [-0.1999496173958446, -0.17740774104693166]
  - [0.0014017396997929403, 0.0]
  - [5.607424776372327e-07, 0.0]
  arclength: 3.166415037747963
  newton_iterations: 4
- parameter: 6.902702126428218
  frequency_hz: 6.90270212643
  initial_state: [0.9827323383506203, -0.8153806253342923, 14.854390306990734, 46.972038740346036]
  metrics:
    stroke_amplitude_deg: 59.198966272268144
    mean_lift_N: 0.013170271828659312
    mean_lift_gf: 1.3429939713010368
    mean_drag_N: 0.00902283790088066
    lift_to_drag: 1.4596595853034051
    lift_coefficient: 1.4963762214372325
    aero_power_W: 0.02814409308907008
    damping_power_W: 0.0006161976095861296
    input_power_W: 0.028761399548456346
    rotation_amplitude_deg: 66.17842822873337
    alpha_midstroke_deg: 25.854457984272592
    flip_phase_deg: -10.087257808447793
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.17516505661627896, 0.044342527945963175]
    - [-0.17516505661627896, -0.044342527945963175]
    - [-3.269447759190807e-05, 2.4394208704571156e-05]
    - [-3.269447759190807e-05, -2.4394208704571156e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.855340204390558e-05}
  stable: true
  collocation_multipliers:
  - [-0.17516505661627896, 0.044342527945963175]
  - [-0.17516505661627896, -0.044342527945963175]
  - [-3.269447759190807e-05, 2.4394208704571156e-05]
  - [-3.269447759190807e-05, -2.4394208704571156e-05]
  arclength: 3.18907558462102
  newton_iterations: 6
- parameter: 6.909325709311235
  frequency_hz: 6.90932570931
  initial_state: [0.9834224975456324, -0.8174478156123038, 14.957723568154723, 46.54307856928234]
  metrics:
    stroke_amplitude_deg: 59.274278952728906
    mean_lift_N: 0.013231423247345404
    mean_lift_gf: 1.3492296806091177
    mean_drag_N: 0.009062423913146475
    lift_to_drag: 1.460031375066348
    lift_coefficient: 1.4966327403910713
    aero_power_W: 0.02834890962288572
    damping_power_W: 0.0006180447255871718
    input_power_W: 0.028965891519996033
    rotation_amplitude_deg: 66.18553532178446
    alpha_midstroke_deg: 25.732363207912815
    flip_phase_deg: -10.126699119013029
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.1858391883577593, 0.11045031346466593]
    - [-0.1858391883577593, -0.11045031346466593]
    - [8.897947260153687e-05, 0.0]
    - [1.2860673878286244e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.669241376968909e-05}
  stable: true
  collocation_multipliers:
  - [-0.1858391883577593, 0.11045031346466593]
  - [-0.1858391883577593, -0.11045031346466593]
  - [8.897947260153687e-05, 0.0]
  - [1.2860673878286244e-05, 0.0]
  arclength: 3.2117361314940767
  newton_iterations: 4
- parameter: 6.918304135040013
  frequency_hz: 6.91830413504
  initial_state: [0.9845083212476043, -0.820807868866768, 15.088651901293106, 46.060978233498325]
  metrics:
    stroke_amplitude_deg: 59.380893212077595
    mean_lift_N: 0.013311088006213721
    mean_lift_gf: 1.3573532252312177
    mean_drag_N: 0.009107498173420337
    lift_to_drag: 1.4615526407747517
    lift_coefficient: 1.4963506401554878
    aero_power_W: 0.028597226414709034
    damping_power_W: 0.0006205083115243984
    input_power_W: 0.02921899783409631
    rotation_amplitude_deg: 66.19563870711796
    alpha_midstroke_deg: 25.569453797019243
    flip_phase_deg: -10.186366529206612
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.18266297641620755, 0.23339998190842545]
    - [-0.18266297641620755, -0.23339998190842545]
    - [0.0011278729678868445, 0.0]
    - [5.364660619170124e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.322899334359486e-05}
  stable: true
  collocation_multipliers:
  - [-0.18266297641620755, 0.23339998190842545]
  - [-0.18266297641620755, -0.23339998190842545]
  - [0.0011278729678868445, 0.0]
  - [5.364660619170124e-07, 0.0]
  arclength: 3.2411948424290506
  newton_iterations: 5
- parameter: 6.9241299020772615
  frequency_hz: 6.92412990208
  initial_state: [0.9853261582996874, -0.8237042308594682, 15.188376213815207, 45.75697280101491]
  metrics:
    stroke_amplitude_deg: 59.46161160724931
    mean_lift_N: 0.013367651320164094
    mean_lift_gf: 1.3631210780607133
    mean_drag_N: 0.00914237716187135
    lift_to_drag: 1.4621636236923607
    lift_coefficient: 1.4961113389604694
    aero_power_W: 0.028783062683390828
    damping_power_W: 0.0006229625884270867
    input_power_W: 0.029404815740537334
    rotation_amplitude_deg: 66.20095274579954
    alpha_midstroke_deg: 25.485046148313625
    flip_phase_deg: -10.229657079674757
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20339629550639549, 0.11790460721630275]
    - [-0.20339629550639549, -0.11790460721630275]
    - [0.00010793287536985773, 0.0]
    - [8.758484632796569e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1133782005434204e-05}
  stable: true
  collocation_multipliers:
  - [-0.20339629550639549, 0.11790460721630275]
  - [-0.20339629550639549, -0.11790460721630275]
  - [0.00010793287536985773, 0.0]
  - [8.758484632796569e-06, 0.0]
  arclength: 3.2603430045367836
  newton_iterations: 4
- parameter: 6.931497785271338
  frequency_hz: 6.93149778527
  initial_state: [0.9864437253772886, -0.827440336905762, 15.30387914106792, 45.42235731375714]
  metrics:
    stroke_amplitude_deg: 59.56415094389639
    mean_lift_N: 0.013436037447583257
    mean_lift_gf: 1.3700945223479228
    mean_drag_N: 0.009179866364075641
    lift_to_drag: 1.4636419436522143
    lift_coefficient: 1.4954079601398746
    aero_power_W: 0.02899342922496204
    damping_power_W: 0.0006258097683926224
    input_power_W: 0.02961931386547777
    rotation_amplitude_deg: 66.20854006731984
    alpha_midstroke_deg: 25.356305656926057
    flip_phase_deg: -10.287169597270827
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.19131735266034086, 0.26456750314291677]
    - [-0.19131735266034086, -0.26456750314291677]
    - [0.0013540263515216557, 0.0]
    - [3.554759197478661e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5278142312330203e-06}
  stable: true
  collocation_multipliers:
  - [-0.19131735266034086, 0.26456750314291677]
  - [-0.19131735266034086, -0.26456750314291677]
  - [0.0013540263515216557, 0.0]
  - [3.554759197478661e-07, 0.0]
  arclength: 3.2852356152768367
  newton_iterations: 4
- parameter: 6.941627731072528
  frequency_hz: 6.94162773107
  initial_state: [0.9881019289477596, -0.8331052686112851, 15.469562404093168, 45.01269586031616]
  metrics:
    stroke_amplitude_deg: 59.71422716573014
    mean_lift_N: 0.013532478951083188
    mean_lift_gf: 1.3799288188202075
    mean_drag_N: 0.009232069615159731
    lift_to_drag: 1.4658120567962216
    lift_coefficient: 1.4942100760430155
    aero_power_W: 0.029289636966759527
    damping_power_W: 0.0006302275934960585
    input_power_W: 0.029920937087843182
    rotation_amplitude_deg: 66.21993130834086
    alpha_midstroke_deg: 25.200400766526528
    flip_phase_deg: -10.367592712529982
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20327810387532097, 0.13198568127300314]
    - [-0.20327810387532097, -0.13198568127300314]
    - [2.1787906851763618e-05, 1.9336625435700923e-05]
    - [2.1787906851763618e-05, -1.9336625435700923e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.584538761094027e-05}
  stable: true
  collocation_multipliers:
  - [-0.20327810387532097, 0.13198568127300314]
  - [-0.20327810387532097, -0.13198568127300314]
  - [2.1787906851763618e-05, 1.9336625435700923e-05]
  - [2.1787906851763618e-05, -1.9336625435700923e-05]
  arclength: 3.3175960092389056
  newton_iterations: 5
- parameter: 6.948171066251349
  frequency_hz: 6.94817106625
  initial_state: [0.9892395311627065, -0.8371029431461945, 15.585209344949764, 44.75895857118837]
  metrics:
    stroke_amplitude_deg: 59.81799897965938
    mean_lift_N: 0.013597917221188714
    mean_lift_gf: 1.3866016653177908
    mean_drag_N: 0.009269139245690247
    lift_to_drag: 1.4670097040036554
    lift_coefficient: 1.4934139282187515
    aero_power_W: 0.02949653169471554
    damping_power_W: 0.0006336193546071659
    input_power_W: 0.030128947351844647
    rotation_amplitude_deg: 66.22994311324926
    alpha_midstroke_deg: 25.13485160764805
    flip_phase_deg: -10.420142021857105
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.15509987028274033, 0.32611676403266754]
    - [-0.15509987028274033, -0.32611676403266754]
    - [0.001000390960700789, 0.0]
    - [3.727594900917134e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.995152781156896e-05}
  stable: true
  collocation_multipliers:
  - [-0.15509987028274033, 0.32611676403266754]
  - [-0.15509987028274033, -0.32611676403266754]
  - [0.001000390960700789, 0.0]
  - [3.727594900917134e-07, 0.0]
  arclength: 3.3386302653142503
  newton_iterations: 4
- parameter: 6.956436046479712
  frequency_hz: 6.95643604648
  initial_state: [0.9908142412874498, -0.8423002779429708, 15.721740555477064, 44.495337546796826]
  metrics:
    stroke_amplitude_deg: 59.95279507247636
    mean_lift_N: 0.0136780059705102
    mean_lift_gf: 1.3947684449338154
    mean_drag_N: 0.009309562391582343
    lift_to_drag: 1.4692426340982236
    lift_coefficient: 1.4919109310307312
    aero_power_W: 0.0297338421172027
    damping_power_W: 0.0006376937290393
    input_power_W: 0.030372649573249557
    rotation_amplitude_deg: 66.238558187158
    alpha_midstroke_deg: 25.058294107865308
    flip_phase_deg: -10.489494716339683
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.2043196244578644, 0.1995265359652583]
    - [-0.2043196244578644, -0.1995265359652583]
    - [0.00022047740321829565, 0.0]
    - [2.6542745971511456e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.666874715267114e-05}
  stable: true
  collocation_multipliers:
  - [-0.2043196244578644, 0.1995265359652583]
  - [-0.2043196244578644, -0.1995265359652583]
  - [0.00022047740321829565, 0.0]
  - [2.6542745971511456e-06, 0.0]
  arclength: 3.3659747982121986
  newton_iterations: 5
- parameter: 6.968130262522095
  frequency_hz: 6.96813026252
  initial_state: [0.9929981952081618, -0.8497574161567439, 15.931007796248906, 44.121536163829546]
  metrics:
    stroke_amplitude_deg: 60.147578916332705
    mean_lift_N: 0.01379662993356081
    mean_lift_gf: 1.4068647227708555
    mean_drag_N: 0.009373462598688544
    lift_to_drag: 1.4718818993838112
    lift_coefficient: 1.490104628418768
    aero_power_W: 0.030101467944139784
    damping_power_W: 0.0006440236712850755
    input_power_W: 0.03074430900386771
    rotation_amplitude_deg: 66.25307817840104
    alpha_midstroke_deg: 25.082848191040572
    flip_phase_deg: -10.58053152561917
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.20449799829989757, 0.1972706859425401]
    - [-0.20449799829989757, -0.1972706859425401]
    - [0.0001327586056554052, 0.0]
    - [4.2664763484580906e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.846603145320494e-05}
  stable: true
  collocation_multipliers:
  - [-0.20449799829989757, 0.1972706859425401]
  - [-0.20449799829989757, -0.1972706859425401]
  - [0.0001327586056554052, 0.0]
  - [4.2664763484580906e-06, 0.0]
  arclength: 3.4015226909795313
  newton_iterations: 4
- parameter: 6.974871117285109
  frequency_hz: 6.97487111729
  initial_state: [0.9943854540574205, -0.8541394966454356, 16.04323385390986, 43.959332742817054]
  metrics:
    stroke_amplitude_deg: 60.26337536595174
    mean_lift_N: 0.013862948216044935
    mean_lift_gf: 1.4136273055574466
    mean_drag_N: 0.009404872188689692
    lift_to_drag: 1.474017715277038
    lift_coefficient: 1.488637284277541
    aero_power_W: 0.03029320680508439
    damping_power_W: 0.000647548935470243
    input_power_W: 0.03094201919910462
    rotation_amplitude_deg: 66.26195337741134
    alpha_midstroke_deg: 25.027702892718768
    flip_phase_deg: -10.634365045296361
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.20025183553351794, 0.21808425370165732]
    - [-0.20025183553351794, -0.21808425370165732]
    - [0.00013003081655826922, 0.0]
    - [3.947407330719461e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0833099541926704e-05}
  stable: true
  collocation_multipliers:
  - [-0.20025183553351794, 0.21808425370165732]
  - [-0.20025183553351794, -0.21808425370165732]
  - [0.00013003081655826922, 0.0]
  - [3.947407330719461e-06, 0.0]
  arclength: 3.4246288212782976
  newton_iterations: 4
- parameter: 6.984712960916517
  frequency_hz: 6.98471296092
  initial_state: [0.9963794906687938, -0.8607060618052812, 16.22439223063014, 43.69291327297964]
  metrics:
    stroke_amplitude_deg: 60.437784120668674
    mean_lift_N: 0.013965646132204714
    mean_lift_gf: 1.4240995785721642
    mean_drag_N: 0.009459110650133986
    lift_to_drag: 1.476422747206884
    lift_coefficient: 1.4868234832583478
    aero_power_W: 0.030609730307765273
    damping_power_W: 0.0006533714210652712
    input_power_W: 0.03126158254011445
    rotation_amplitude_deg: 66.27750783155531
    alpha_midstroke_deg: 25.014401565732683
    flip_phase_deg: -10.709605883643825
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [-0.1813587285157517, 0.269319548405865]
    - [-0.1813587285157517, -0.269319548405865]
    - [7.713918775701665e-05, 0.0]
    - [5.336841470050393e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.859602722113704e-05}
  stable: true
  collocation_multipliers:
  - [-0.1813587285157517, 0.269319548405865]
  - [-0.1813587285157517, -0.269319548405865]
  - [7.713918775701665e-05, 0.0]
  - [5.336841470050393e-06, 0.0]
  arclength: 3.4546667906666935
  newton_iterations: 4
- parameter: 6.996571039813349
  frequency_hz: 6.99657103981
  initial_state: [0.9989997964499784, -0.8687022889331488, 16.431965170529082, 43.462675720155175]
  metrics:
    stroke_amplitude_deg: 60.65520392069543
    mean_lift_N: 0.014087103191135784
    mean_lift_gf: 1.436484751789427
    mean_drag_N: 0.009516672834521657
    lift_to_drag: 1.4802550677201938
    lift_coefficient: 1.4839785945329604
    aero_power_W: 0.030963778285992245
    damping_power_W: 0.0006602290329343261
    input_power_W: 0.031624854579402284
    rotation_amplitude_deg: 66.29209033904488
    alpha_midstroke_deg: 25.030328104922106
    flip_phase_deg: -10.799575696177634
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.20929885570103204, 0.22293396653438252]
    - [-0.20929885570103204, -0.22293396653438252]
    - [1.904702898942689e-05, 9.122515305207737e-06]
    - [1.904702898942689e-05, -9.122515305207737e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6790968274209787e-05}
  stable: true
  collocation_multipliers:
  - [-0.20929885570103204, 0.22293396653438252]
  - [-0.20929885570103204, -0.22293396653438252]
  - [1.904702898942689e-05, 9.122515305207737e-06]
  - [1.904702898942689e-05, -9.122515305207737e-06]
  arclength: 3.493716150871608
  newton_iterations: 5
- parameter: 7.01337108720039
  frequency_hz: 7.0133710872
  initial_state: [1.0027168282423027, -0.8799215554244441, 16.739008593788657, 43.1426337876678]
  metrics:
    stroke_amplitude_deg: 60.96907624720343
    mean_lift_N: 0.014264297825827034
    mean_lift_gf: 1.454553575974164
    mean_drag_N: 0.00960329841369903
    lift_to_drag: 1.4853540118548358
    lift_coefficient: 1.4800967392121878
    aero_power_W: 0.031492691062334044
    damping_power_W: 0.0006703570698156808
    input_power_W: 0.03216344598871492
    rotation_amplitude_deg: 66.31183164460137
    alpha_midstroke_deg: 25.016019788756257
    flip_phase_deg: -10.918116896138649
    flip_duration: 0.1795
    floquet_multipliers:
    - [-0.19400624396473487, 0.24721127180221864]
    - [-0.19400624396473487, -0.24721127180221864]
    - [-2.593668637308702e-06, 1.9760973927761064e-05]
    - [-2.593668637308702e-06, -1.9760973927761064e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2369836407956727e-05}
  stable: true
  collocation_multipliers:
  - [-0.19400624396473487, 0.24721127180221864]
  - [-0.19400624396473487, -0.24721127180221864]
  - [-2.593668637308702e-06, 1.9760973927761064e-05]
  - [-2.593668637308702e-06, -1.9760973927761064e-05]
  arclength: 3.5444803191379974
  newton_iterations: 5
- parameter: 7.023286270405994
  frequency_hz: 7.02328627041
  initial_state: [1.0050998975237329, -0.8866375300520226, 16.919895016693527, 43.01168558484716]
  metrics:
    stroke_amplitude_deg: 61.16409162959773
    mean_lift_N: 0.014370239607367923
    mean_lift_gf: 1.4653566312010649
    mean_drag_N: 0.00965272599930508
    lift_to_drag: 1.488723455778447
    lift_coefficient: 1.4774159347619913
    aero_power_W: 0.03180208679573435
    damping_power_W: 0.0006766340683252096
    input_power_W: 0.032479387938861654
    rotation_amplitude_deg: 66.32908500925868
    alpha_midstroke_deg: 25.013410113714148
    flip_phase_deg: -10.985466583227499
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.07892904982056087, 0.3889223306199971]
    - [-0.07892904982056087, -0.3889223306199971]
    - [0.00011407576915566046, 0.0]
    - [2.112422941886763e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.053840433671076e-05}
  stable: true
  collocation_multipliers:
  - [-0.07892904982056087, 0.3889223306199971]
  - [-0.07892904982056087, -0.3889223306199971]
  - [0.00011407576915566046, 0.0]
  - [2.112422941886763e-06, 0.0]
  arclength: 3.5774770285111503
  newton_iterations: 4
- parameter: 7.037483674264509
  frequency_hz: 7.03748367426
  initial_state: [1.0083860376490095, -0.8958442840159881, 17.18476023681919, 42.79890453061542]
  metrics:
    stroke_amplitude_deg: 61.439669604418725
    mean_lift_N: 0.014523842922296403
    mean_lift_gf: 1.4810198102610375
    mean_drag_N: 0.009726297615129437
    lift_to_drag: 1.4932550387625703
    lift_coefficient: 1.473878116019149
    aero_power_W: 0.032260280163039695
    damping_power_W: 0.0006854344533528053
    input_power_W: 0.032945683323558066
    rotation_amplitude_deg: 66.34400294430124
    alpha_midstroke_deg: 24.988185528198922
    flip_phase_deg: -11.074227099796145
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1685581832686712, 0.29969220266898555]
    - [-0.1685581832686712, -0.29969220266898555]
    - [-6.591582084720013e-06, 1.614357597581386e-05]
    - [-6.591582084720013e-06, -1.614357597581386e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.498310940310331e-07}
  stable: true
  collocation_multipliers:
  - [-0.1685581832686712, 0.29969220266898555]
  - [-0.1685581832686712, -0.29969220266898555]
  - [-6.591582084720013e-06, 1.614357597581386e-05]
  - [-6.591582084720013e-06, -1.614357597581386e-05]
  arclength: 3.6203727506962493
  newton_iterations: 4
- parameter: 7.0556089400058255
  frequency_hz: 7.05560894001
  initial_state: [1.0128857779803893, -0.907275580296656, 17.52181113481416, 42.62491904606138]
  metrics:
    stroke_amplitude_deg: 61.80695172338192
    mean_lift_N: 0.01472258406430286
    mean_lift_gf: 1.5012857667300108
    mean_drag_N: 0.00981796560321404
    lift_to_drag: 1.4995554740468056
    lift_coefficient: 1.4687671823027764
    aero_power_W: 0.032843045973678014
    damping_power_W: 0.0006969346474282217
    input_power_W: 0.033540108372307816
    rotation_amplitude_deg: 66.36771354609894
    alpha_midstroke_deg: 24.979696505452942
    flip_phase_deg: -11.176175165138515
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.17611020199618166, 0.28693994059341565]
    - [-0.17611020199618166, -0.28693994059341565]
    - [1.0376354767554323e-05, 1.3657740019076972e-05]
    - [1.0376354767554323e-05, -1.3657740019076972e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8089084316994377e-06}
  stable: true
  collocation_multipliers:
  - [-0.17611020199618166, 0.28693994059341565]
  - [-0.17611020199618166, -0.28693994059341565]
  - [1.0376354767554323e-05, 1.3657740019076972e-05]
  - [1.0376354767554323e-05, -1.3657740019076972e-05]
  arclength: 3.676137189536878
  newton_iterations: 5
- parameter: 7.067479695780732
  frequency_hz: 7.06747969578
  initial_state: [1.0157242756285292, -0.9139760610154063, 17.739378957118827, 42.503728373644584]
  metrics:
    stroke_amplitude_deg: 62.040891575024055
    mean_lift_N: 0.014852585162985148
    mean_lift_gf: 1.514542189533138
    mean_drag_N: 0.009877388150694062
    lift_to_drag: 1.503695606205522
    lift_coefficient: 1.4656471329815577
    aero_power_W: 0.0332249744043233
    damping_power_W: 0.0007039797948495256
    input_power_W: 0.03392973676480746
    rotation_amplitude_deg: 66.38346446365458
    alpha_midstroke_deg: 24.97970512987836
    flip_phase_deg: -11.232564887764475
    flip_duration: 0.17175
    floquet_multipliers:
    - [-0.18807910370253783, 0.2722170849252931]
    - [-0.18807910370253783, -0.2722170849252931]
    - [1.6099849457366924e-05, 5.527255617336719e-06]
    - [1.6099849457366924e-05, -5.527255617336719e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.30643002054507e-05}
  stable: true
  collocation_multipliers:
  - [-0.18807910370253783, 0.2722170849252931]
  - [-0.18807910370253783, -0.2722170849252931]
  - [1.6099849457366924e-05, 5.527255617336719e-06]
  - [1.6099849457366924e-05, -5.527255617336719e-06]
  arclength: 3.712384074783287
  newton_iterations: 3
- parameter: 7.0834456570945425
  frequency_hz: 7.08344565709
  initial_state: [1.0194980197791046, -0.9211918035822497, 18.02830219790162, 42.33813368868625]
  metrics:
    stroke_amplitude_deg: 62.35159230991483
    mean_lift_N: 0.015029394886014517
    mean_lift_gf: 1.5325717636516565
    mean_drag_N: 0.009961321855542483
    lift_to_drag: 1.508775150925593
    lift_coefficient: 1.4617390058877497
    aero_power_W: 0.0337500792929465
    damping_power_W: 0.0007128406400224499
    input_power_W: 0.03446284121384785
    rotation_amplitude_deg: 66.40293234371967
    alpha_midstroke_deg: 24.971369980483185
    flip_phase_deg: -11.283639987999871
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.183303786621574, 0.2630810596001003]
    - [-0.183303786621574, -0.2630810596001003]
    - [0.0005881093947195968, 0.0]
    - [4.921158429237805e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2841738617536235e-06}
  stable: true
  collocation_multipliers:
  - [-0.183303786621574, 0.2630810596001003]
  - [-0.183303786621574, -0.2630810596001003]
  - [0.0005881093947195968, 0.0]
  - [4.921158429237805e-07, 0.0]
  arclength: 3.759505025603618
  newton_iterations: 4
- parameter: 7.09465819350005
  frequency_hz: 7.0946581935
  initial_state: [1.0215098106278242, -0.9222035761334669, 18.204766107251796, 42.08622171756824]
  metrics:
    stroke_amplitude_deg: 62.52588391652793
    mean_lift_N: 0.015147992025709676
    mean_lift_gf: 1.5446653062676527
    mean_drag_N: 0.01002165364800603
    lift_to_drag: 1.5115261969489053
    lift_coefficient: 1.4604443244550713
    aero_power_W: 0.03410804403979039
    damping_power_W: 0.0007163405725286527
    input_power_W: 0.034825302087639676
    rotation_amplitude_deg: 66.41321223530964
    alpha_midstroke_deg: 24.950133784925697
    flip_phase_deg: -11.279580774919227
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.2111725321938403, 0.2200726219144817]
    - [-0.2111725321938403, -0.2200726219144817]
    - [0.005449737930527244, 0.0]
    - [5.639078805488783e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.634507859612601e-05}
  stable: true
  collocation_multipliers:
  - [-0.2111725321938403, 0.2200726219144817]
  - [-0.2111725321938403, -0.2200726219144817]
  - [0.005449737930527244, 0.0]
  - [5.639078805488783e-08, 0.0]
  arclength: 3.7901336436368336
  newton_iterations: 4
- parameter: 7.109061095253413
  frequency_hz: 7.10906109525
  initial_state: [1.0225160181873947, -0.9174397539761017, 18.397769250150663, 41.2011799564328]
  metrics:
    stroke_amplitude_deg: 62.65633514053456
    mean_lift_N: 0.015290298680625567
    mean_lift_gf: 1.5591765465908916
    mean_drag_N: 0.010110254882002928
    lift_to_drag: 1.5123554113203947
    lift_coefficient: 1.46208987446804
    aero_power_W: 0.03458023523278235
    damping_power_W: 0.0007163262911661033
    input_power_W: 0.03529744686282736
    rotation_amplitude_deg: 66.41888923585987
    alpha_midstroke_deg: 24.931410674044894
    flip_phase_deg: -11.242476466165549
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.20035849163059966, 0.10223188851902054]
    - [-0.20035849163059966, -0.10223188851902054]
    - [0.0024914139686683713, 0.0]
    - [2.174850598998208e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5082235617462022e-05}
  stable: true
  collocation_multipliers:
  - [-0.20035849163059966, 0.10223188851902054]
  - [-0.20035849163059966, -0.10223188851902054]
  - [0.0024914139686683713, 0.0]
  - [2.174850598998208e-07, 0.0]
  arclength: 3.8299508470800134
  newton_iterations: 8
- parameter: 7.11569489116627
  frequency_hz: 7.11569489117
  initial_state: [1.0229467697941501, -0.9167041801982464, 18.49734633477671, 40.70449021550483]
  metrics:
    stroke_amplitude_deg: 62.72034360559374
    mean_lift_N: 0.015357029474918061
    mean_lift_gf: 1.5659811938753867
    mean_drag_N: 0.010152242948840241
    lift_to_drag: 1.5126735591638296
    lift_coefficient: 1.4627438982101686
    aero_power_W: 0.034810344779262634
    damping_power_W: 0.0007170169303047564
    input_power_W: 0.03552754866293624
    rotation_amplitude_deg: 66.4235209596174
    alpha_midstroke_deg: 24.966845342677455
    flip_phase_deg: -11.25186618546421
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.18798508081461085, 0.16121269365157123]
    - [-0.18798508081461085, -0.16121269365157123]
    - [3.51502006802338e-05, 0.0]
    - [1.2486412140135109e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.262208508202657e-06}
  stable: true
  collocation_multipliers:
  - [-0.18798508081461085, 0.16121269365157123]
  - [-0.18798508081461085, -0.16121269365157123]
  - [3.51502006802338e-05, 0.0]
  - [1.2486412140135109e-05, 0.0]
  arclength: 3.8538411691459213
  newton_iterations: 4
- parameter: 7.124110522359355
  frequency_hz: 7.12411052236
  initial_state: [1.0236914814015006, -0.9173660231924873, 18.63184435801656, 40.10388683305341]
  metrics:
    stroke_amplitude_deg: 62.815727202394214
    mean_lift_N: 0.015443271476787028
    mean_lift_gf: 1.5747754306299326
    mean_drag_N: 0.010203211467143546
    lift_to_drag: 1.5135696762257216
    lift_coefficient: 1.4630319032241428
    aero_power_W: 0.03510311168472568
    damping_power_W: 0.0007187800087795951
    input_power_W: 0.03582230221663758
    rotation_amplitude_deg: 66.42998548175098
    alpha_midstroke_deg: 24.928852702441826
    flip_phase_deg: -11.28342314245989
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.17811276092938894, 0.16527489446161764]
    - [-0.17811276092938894, -0.16527489446161764]
    - [5.253433395585118e-05, 0.0]
    - [8.490054041053069e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1459987407484581e-05}
  stable: true
  collocation_multipliers:
  - [-0.17811276092938894, 0.16527489446161764]
  - [-0.17811276092938894, -0.16527489446161764]
  - [5.253433395585118e-05, 0.0]
  - [8.490054041053069e-06, 0.0]
  arclength: 3.884898587831602
  newton_iterations: 5
- parameter: 7.1349985363420885
  frequency_hz: 7.13499853634
  initial_state: [1.024940112056009, -0.9202288928661007, 18.82022797618893, 39.39299613459862]
  metrics:
    stroke_amplitude_deg: 62.96040645383209
    mean_lift_N: 0.01555869294928461
    mean_lift_gf: 1.5865451453130897
    mean_drag_N: 0.010268459287309222
    lift_to_drag: 1.515192543881786
    lift_coefficient: 1.462725587046349
    aero_power_W: 0.03549148623098729
    damping_power_W: 0.0007224042709585367
    input_power_W: 0.03621420819439466
    rotation_amplitude_deg: 66.44330175103516
    alpha_midstroke_deg: 24.926432995840603
    flip_phase_deg: -11.344598901082803
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.17164344993277839, 0.13851523141708283]
    - [-0.17164344993277839, -0.13851523141708283]
    - [-2.171646013398817e-05, 7.268572436513542e-06]
    - [-2.171646013398817e-05, -7.268572436513542e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.772591330128853e-06}
  stable: true
  collocation_multipliers:
  - [-0.17164344993277839, 0.13851523141708283]
  - [-0.17164344993277839, -0.13851523141708283]
  - [-2.171646013398817e-05, 7.268572436513542e-06]
  - [-2.171646013398817e-05, -7.268572436513542e-06]
  arclength: 3.9252732321229864
  newton_iterations: 5
- parameter: 7.149872528755955
  frequency_hz: 7.14987252876
  initial_state: [1.0270024597430496, -0.9263139094485572, 19.093651554083575, 38.54186023415149]
  metrics:
    stroke_amplitude_deg: 63.18384847510463
    mean_lift_N: 0.01572117086881071
    mean_lift_gf: 1.6031132821922582
    mean_drag_N: 0.010355731721737925
    lift_to_drag: 1.5181129920360996
    lift_coefficient: 1.4614659830008212
    aero_power_W: 0.03603087836843816
    damping_power_W: 0.0007287542646915384
    input_power_W: 0.036761267781781626
    rotation_amplitude_deg: 66.45438323095665
    alpha_midstroke_deg: 24.94338803751337
    flip_phase_deg: -11.445410969423023
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1303517650535094, 0.28056363521150685]
    - [-0.1303517650535094, -0.28056363521150685]
    - [0.001405685122079639, 0.0]
    - [1.8043881045144936e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.448020295808382e-05}
  stable: true
  collocation_multipliers:
  - [-0.1303517650535094, 0.28056363521150685]
  - [-0.1303517650535094, -0.28056363521150685]
  - [0.001405685122079639, 0.0]
  - [1.8043881045144936e-07, 0.0]
  arclength: 3.977760269701786
  newton_iterations: 6
- parameter: 7.164554162386311
  frequency_hz: 7.16455416239
  initial_state: [1.0293391360013056, -0.933899742496926, 19.37887676768361, 37.79530962507529]
  metrics:
    stroke_amplitude_deg: 63.42715706556475
    mean_lift_N: 0.01588702206149674
    mean_lift_gf: 1.6200253972046252
    mean_drag_N: 0.010442518382484646
    lift_to_drag: 1.5213784146307294
    lift_coefficient: 1.4595744004972073
    aero_power_W: 0.03657994704245352
    damping_power_W: 0.0007363862947039638
    input_power_W: 0.03731734683616664
    rotation_amplitude_deg: 66.47202169719495
    alpha_midstroke_deg: 24.95426950379543
    flip_phase_deg: -11.55538871276747
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.07762903961678827, 0.33904266004040495]
    - [-0.07762903961678827, -0.33904266004040495]
    - [0.0026191089210334723, 0.0]
    - [7.024884254167869e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7158924604192122e-05}
  stable: true
  collocation_multipliers:
  - [-0.07762903961678827, 0.33904266004040495]
  - [-0.07762903961678827, -0.33904266004040495]
  - [0.0026191089210334723, 0.0]
  - [7.024884254167869e-08, 0.0]
  arclength: 4.030247307280586
  newton_iterations: 5
- parameter: 7.1852141236120595
  frequency_hz: 7.18521412361
  initial_state: [1.0329868220300635, -0.9459833486939586, 19.792848563941988, 36.89860587164772]
  metrics:
    stroke_amplitude_deg: 63.79451889924167
    mean_lift_N: 0.016126120056226767
    mean_lift_gf: 1.6444066073762973
    mean_drag_N: 0.010562706127084138
    lift_to_drag: 1.526703466157912
    lift_coefficient: 1.456117082744456
    aero_power_W: 0.03736198663230014
    damping_power_W: 0.0007483079404560645
    input_power_W: 0.03811142935414645
    rotation_amplitude_deg: 66.50172620067208
    alpha_midstroke_deg: 24.901002662980385
    flip_phase_deg: -11.71327364793101
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18723711873279986, 0.09452314911505574]
    - [-0.18723711873279986, -0.09452314911505574]
    - [0.00021762526958877182, 0.0]
    - [2.214636848419288e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9775356355662906e-05}
  stable: true
  collocation_multipliers:
  - [-0.18723711873279986, 0.09452314911505574]
  - [-0.18723711873279986, -0.09452314911505574]
  - [0.00021762526958877182, 0.0]
  - [2.214636848419288e-06, 0.0]
  arclength: 4.098480456133026
  newton_iterations: 5
- parameter: 7.214666367067242
  frequency_hz: 7.21466636707
  initial_state: [1.0386643633646082, -0.964523838782153, 20.40511587280125, 35.85915942821072]
  metrics:
    stroke_amplitude_deg: 64.35411154919443
    mean_lift_N: 0.01647807470608817
    mean_lift_gf: 1.6802959936459616
    mean_drag_N: 0.01073265905512435
    lift_to_drag: 1.5353208018119842
    lift_coefficient: 1.4502201519215567
    aero_power_W: 0.03850413708168364
    damping_power_W: 0.0007667337452991213
    input_power_W: 0.03927376598361482
    rotation_amplitude_deg: 66.5391255293172
    alpha_midstroke_deg: 24.888785068805547
    flip_phase_deg: -11.928164240685296
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.17017507268481835, 0.20362669256955304]
    - [-0.17017507268481835, -0.20362669256955304]
    - [0.00015794610938296968, 0.0]
    - [1.7339337780082293e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.371731637000513e-05}
  stable: true
  collocation_multipliers:
  - [-0.17017507268481835, 0.20362669256955304]
  - [-0.17017507268481835, -0.20362669256955304]
  - [0.00015794610938296968, 0.0]
  - [1.7339337780082293e-06, 0.0]
  arclength: 4.1871835496411975
  newton_iterations: 5
- parameter: 7.225035299170216
  frequency_hz: 7.22503529917
  initial_state: [1.0407663746228748, -0.9714093038029334, 20.6385092799505, 35.520823218143356]
  metrics:
    stroke_amplitude_deg: 64.56488167042257
    mean_lift_N: 0.016609134448753726
    mean_lift_gf: 1.69366036809244
    mean_drag_N: 0.010799038062348085
    lift_to_drag: 1.5380198081404228
    lift_coefficient: 1.4480611648578845
    aero_power_W: 0.0389435982176501
    damping_power_W: 0.0007741416453010199
    input_power_W: 0.039715650396888603
    rotation_amplitude_deg: 66.5516959504163
    alpha_midstroke_deg: 24.93587524469245
    flip_phase_deg: -12.00004637887908
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.09991758389599942, 0.2989350929808072]
    - [-0.09991758389599942, -0.2989350929808072]
    - [0.00013062158779870078, 0.0]
    - [1.397584796572094e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.261064697765294e-05}
  stable: true
  collocation_multipliers:
  - [-0.09991758389599942, 0.2989350929808072]
  - [-0.09991758389599942, -0.2989350929808072]
  - [0.00013062158779870078, 0.0]
  - [1.397584796572094e-06, 0.0]
  arclength: 4.216012055031353
  newton_iterations: 5
- parameter: 7.23599742344985
  frequency_hz: 7.23599742345
  initial_state: [1.0431407584269654, -0.9786430642340829, 20.87456113821446, 35.24744693843674]
  metrics:
    stroke_amplitude_deg: 64.79077839974134
    mean_lift_N: 0.016745252555052395
    mean_lift_gf: 1.7075405520797005
    mean_drag_N: 0.01086178103906964
    lift_to_drag: 1.541667291470893
    lift_coefficient: 1.445376771297697
    aero_power_W: 0.039380289028760854
    damping_power_W: 0.0007815675197058482
    input_power_W: 0.040161182957327235
    rotation_amplitude_deg: 66.56476173732706
    alpha_midstroke_deg: 24.88048709014342
    flip_phase_deg: -12.072311359819246
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.010891015630233578, 0.3992341519785737]
    - [0.010891015630233578, -0.3992341519785737]
    - [-7.9434014594615e-06, 6.971028168636407e-06]
    - [-7.9434014594615e-06, -6.971028168636407e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.677219369216787e-05}
  stable: true
  collocation_multipliers:
  - [0.010891015630233578, 0.3992341519785737]
  - [0.010891015630233578, -0.3992341519785737]
  - [-7.9434014594615e-06, 6.971028168636407e-06]
  - [-7.9434014594615e-06, -6.971028168636407e-06]
  arclength: 4.253489112038555
  newton_iterations: 5
- parameter: 7.254695863010089
  frequency_hz: 7.25469586301
  initial_state: [1.0470173072808193, -0.9900928115036943, 21.284961426853606, 34.78746867280762]
  metrics:
    stroke_amplitude_deg: 65.17141900953185
    mean_lift_N: 0.01698127658310232
    mean_lift_gf: 1.7316083048851871
    mean_drag_N: 0.010974393284494946
    lift_to_drag: 1.5473544771804502
    lift_coefficient: 1.4412195070758884
    aero_power_W: 0.040153341819940465
    damping_power_W: 0.0007941569188669199
    input_power_W: 0.04094409104688333
    rotation_amplitude_deg: 66.59218332478196
    alpha_midstroke_deg: 24.909324332535466
    flip_phase_deg: -12.179353475238015
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.027112857314995048, 0.3600277355951038]
    - [-0.027112857314995048, -0.3600277355951038]
    - [0.00023230403970040734, 0.0]
    - [5.472954393760397e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.322792952346446e-05}
  stable: true
  collocation_multipliers:
  - [-0.027112857314995048, 0.3600277355951038]
  - [-0.027112857314995048, -0.3600277355951038]
  - [0.00023230403970040734, 0.0]
  - [5.472954393760397e-07, 0.0]
  arclength: 4.302209286147918
  newton_iterations: 7
- parameter: 7.263263491240334
  frequency_hz: 7.26326349124
  initial_state: [1.0490622854525293, -0.9949199999020589, 21.456147621839467, 34.725454477341216]
  metrics:
    stroke_amplitude_deg: 65.35116184199966
    mean_lift_N: 0.017086177135157768
    mean_lift_gf: 1.7423051842533146
    mean_drag_N: 0.01101651216179933
    lift_to_drag: 1.5509606746866313
    lift_coefficient: 1.4387563405534773
    aero_power_W: 0.04046661685516654
    damping_power_W: 0.0007992395430336161
    input_power_W: 0.041270207087563314
    rotation_amplitude_deg: 66.5980208637206
    alpha_midstroke_deg: 24.898596620511192
    flip_phase_deg: -12.216835614222315
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.15998407836776302, 0.1755227872355358]
    - [-0.15998407836776302, -0.1755227872355358]
    - [0.0010302875980487472, 0.0]
    - [2.716531756981932e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010541961550927769}
  stable: true
  collocation_multipliers:
  - [-0.15998407836776302, 0.1755227872355358]
  - [-0.15998407836776302, -0.1755227872355358]
  - [0.0010302875980487472, 0.0]
  - [2.716531756981932e-07, 0.0]
  arclength: 4.331441390613536
  newton_iterations: 5
- parameter: 7.270415391026799
  frequency_hz: 7.27041539103
  initial_state: [1.0504378274994806, -0.9984036727016916, 21.619295659531065, 34.559577228123935]
  metrics:
    stroke_amplitude_deg: 65.49403804123386
    mean_lift_N: 0.017179998148328934
    mean_lift_gf: 1.75187226507818
    mean_drag_N: 0.011065434656384958
    lift_to_drag: 1.5525823143707926
    lift_coefficient: 1.4375193487648106
    aero_power_W: 0.04078682168812717
    damping_power_W: 0.0008039226228331773
    input_power_W: 0.04158987042191372
    rotation_amplitude_deg: 66.60802703294112
    alpha_midstroke_deg: 24.85968400668661
    flip_phase_deg: -12.242786138829915
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.025933274723227803, 0.4129516184328711]
    - [-0.025933274723227803, -0.4129516184328711]
    - [0.0013037466696262639, 0.0]
    - [6.861548456150475e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1012064662837244e-05}
  stable: true
  collocation_multipliers:
  - [-0.025933274723227803, 0.4129516184328711]
  - [-0.025933274723227803, -0.4129516184328711]
  - [0.0013037466696262639, 0.0]
  - [6.861548456150475e-08, 0.0]
  arclength: 4.350442258516188
  newton_iterations: 5
- parameter: 7.282686036310107
  frequency_hz: 7.28268603631
  initial_state: [1.0525481660794898, -1.0012254201302437, 21.854938349548085, 34.376876888497215]
  metrics:
    stroke_amplitude_deg: 65.70498395881113
    mean_lift_N: 0.01732931935633128
    mean_lift_gf: 1.7670987907523241
    mean_drag_N: 0.011137244183522802
    lift_to_drag: 1.5559791157285978
    lift_coefficient: 1.4358671977965787
    aero_power_W: 0.041262777654359574
    damping_power_W: 0.0008089360942441816
    input_power_W: 0.04207449641122961
    rotation_amplitude_deg: 66.61953245028037
    alpha_midstroke_deg: 24.879541662391144
    flip_phase_deg: -12.251693457239496
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.0697126593323387, 0.07305477125984776]
    - [-0.0697126593323387, -0.07305477125984776]
    - [0.04866646740078276, 0.0]
    - [2.956957624208735e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.613656402814578e-05}
  stable: true
  collocation_multipliers:
  - [-0.0697126593323387, 0.07305477125984776]
  - [-0.0697126593323387, -0.07305477125984776]
  - [0.04866646740078276, 0.0]
  - [2.956957624208735e-08, 0.0]
  arclength: 4.375143386789635
  newton_iterations: 8
- parameter: 7.29015388679955
  frequency_hz: 7.2901538868
  initial_state: [1.0533294596235085, -0.9999725714692123, 21.991766177343674, 34.17400162898883]
  metrics:
    stroke_amplitude_deg: 65.80412349042362
    mean_lift_N: 0.01741998246790554
    mean_lift_gf: 1.7763438552314543
    mean_drag_N: 0.01119062739925817
    lift_to_drag: 1.5566582503730146
    lift_coefficient: 1.4360867512028423
    aero_power_W: 0.041574607260554605
    damping_power_W: 0.0008105094488253704
    input_power_W: 0.0423841043193548
    rotation_amplitude_deg: 66.62568281392646
    alpha_midstroke_deg: 24.854378819027577
    flip_phase_deg: -12.22768544901063
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.10517946791212157, 0.34752669155921234]
    - [-0.10517946791212157, -0.34752669155921234]
    - [0.01683888266196459, 0.0]
    - [6.469528152651468e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.388607808127917e-05}
  stable: true
  collocation_multipliers:
  - [-0.10517946791212157, 0.34752669155921234]
  - [-0.10517946791212157, -0.34752669155921234]
  - [0.01683888266196459, 0.0]
  - [6.469528152651468e-09, 0.0]
  arclength: 4.389964063753704
  newton_iterations: 7
- parameter: 7.293011431951339
  frequency_hz: 7.29301143195
  initial_state: [1.0534969033275574, -0.9988160980935392, 22.04214808298328, 34.05282805570267]
  metrics:
    stroke_amplitude_deg: 65.83449507312218
    mean_lift_N: 0.017454414215272357
    mean_lift_gf: 1.7798549163345645
    mean_drag_N: 0.011213293194795103
    lift_to_drag: 1.5565823449059735
    lift_coefficient: 1.436471594791321
    aero_power_W: 0.04169868444200156
    damping_power_W: 0.0008107784520105703
    input_power_W: 0.04250550716295767
    rotation_amplitude_deg: 66.62700286011892
    alpha_midstroke_deg: 24.853582157471955
    flip_phase_deg: -12.213864211663411
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.10510655545977508, 0.14967002993036646]
    - [-0.10510655545977508, -0.14967002993036646]
    - [0.004483169272275093, 0.0]
    - [9.438950350243452e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.306396555373084e-05}
  stable: true
  collocation_multipliers:
  - [-0.10510655545977508, 0.14967002993036646]
  - [-0.10510655545977508, -0.14967002993036646]
  - [0.004483169272275093, 0.0]
  - [9.438950350243452e-08, 0.0]
  arclength: 4.398856469932144
  newton_iterations: 3
- parameter: 7.296841655580888
  frequency_hz: 7.29684165558
  initial_state: [1.0536485626571979, -0.9965851102393759, 22.092818678409984, 33.87120613757734]
  metrics:
    stroke_amplitude_deg: 65.86381739316252
    mean_lift_N: 0.017495019944011703
    mean_lift_gf: 1.783995548328094
    mean_drag_N: 0.011237205139084579
    lift_to_drag: 1.5568835602334574
    lift_coefficient: 1.4370218525687193
    aero_power_W: 0.041832355601532895
    damping_power_W: 0.0008101509843159853
    input_power_W: 0.04264107674119212
    rotation_amplitude_deg: 66.6289892779194
    alpha_midstroke_deg: 24.898385939292798
    flip_phase_deg: -12.193681657213885
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.011742195194258254, 0.04389178750235569]
    - [-0.011742195194258254, -0.04389178750235569]
    - [0.03698217663590082, 0.0]
    - [1.7914255208503398e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.353209548240775e-05}
  stable: true
  collocation_multipliers:
  - [-0.011742195194258254, 0.04389178750235569]
  - [-0.011742195194258254, -0.04389178750235569]
  - [0.03698217663590082, 0.0]
  - [1.7914255208503398e-07, 0.0]
  arclength: 4.410416597964118
  newton_iterations: 3
- parameter: 7.301240231970331
  frequency_hz: 7.30124023197
  initial_state: [1.0538152624012203, -0.9941510564967432, 22.144233277399465, 33.61442239826989]
  metrics:
    stroke_amplitude_deg: 65.89457147263354
    mean_lift_N: 0.017538852299602475
    mean_lift_gf: 1.7884652046929863
    mean_drag_N: 0.011260521317428676
    lift_to_drag: 1.5575524263211862
    lift_coefficient: 1.437544142692271
    aero_power_W: 0.04196961769937416
    damping_power_W: 0.0008091668531530036
    input_power_W: 0.04278434152378516
    rotation_amplitude_deg: 66.62400710365786
    alpha_midstroke_deg: 24.866227009012047
    flip_phase_deg: -12.179066503326062
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.09652034120157335, 0.08696273974143864]
    - [-0.09652034120157335, -0.08696273974143864]
    - [0.001961522245971718, 0.0]
    - [4.1770591050403155e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001298832951515269}
  stable: true
  collocation_multipliers:
  - [-0.09652034120157335, 0.08696273974143864]
  - [-0.09652034120157335, -0.08696273974143864]
  - [0.001961522245971718, 0.0]
  - [4.1770591050403155e-07, 0.0]
  arclength: 4.425444764405683
  newton_iterations: 4
- parameter: 7.306195608979043
  frequency_hz: 7.30619560898
  initial_state: [1.0540973131864373, -0.9939622286794274, 22.258591832437986, 33.23696012932023]
  metrics:
    stroke_amplitude_deg: 65.96143639153703
    mean_lift_N: 0.017605090132610586
    mean_lift_gf: 1.7952195839160758
    mean_drag_N: 0.011307775605001683
    lift_to_drag: 1.5569012640137163
    lift_coefficient: 1.438096483937689
    aero_power_W: 0.04223577518973766
    damping_power_W: 0.0008113885042610439
    input_power_W: 0.04303944969337181
    rotation_amplitude_deg: 66.63377458075021
    alpha_midstroke_deg: 24.84279629581519
    flip_phase_deg: -12.185834335072691
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.1070355837939963, 0.3711367936760122]
    - [-0.1070355837939963, -0.3711367936760122]
    - [0.0011693536418314115, 0.0]
    - [7.758553609186803e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017923093073560694}
  stable: true
  collocation_multipliers:
  - [-0.1070355837939963, 0.3711367936760122]
  - [-0.1070355837939963, -0.3711367936760122]
  - [0.0011693536418314115, 0.0]
  - [7.758553609186803e-08, 0.0]
  arclength: 4.444981380779718
  newton_iterations: 5
- parameter: 7.316064479112895
  frequency_hz: 7.31606447911
  initial_state: [1.0548796785888404, -0.9931681889680933, 22.414077576500485, 32.5632553573902]
  metrics:
    stroke_amplitude_deg: 66.07281629351185
    mean_lift_N: 0.017712752410680477
    mean_lift_gf: 1.8061980809634766
    mean_drag_N: 0.01136274137861359
    lift_to_drag: 1.558844984716327
    lift_coefficient: 1.4381293087792022
    aero_power_W: 0.04259269201017332
    damping_power_W: 0.0008125735240849289
    input_power_W: 0.04340783478420832
    rotation_amplitude_deg: 66.64034516262915
    alpha_midstroke_deg: 24.847789088468772
    flip_phase_deg: -12.212006945616027
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.027790618938941136, 0.4030899914892034]
    - [-0.027790618938941136, -0.4030899914892034]
    - [0.0016597465055369109, 0.0]
    - [4.953701907157047e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9188622580327464e-05}
  stable: true
  collocation_multipliers:
  - [-0.027790618938941136, 0.4030899914892034]
  - [-0.027790618938941136, -0.4030899914892034]
  - [0.0016597465055369109, 0.0]
  - [4.953701907157047e-08, 0.0]
  arclength: 4.470378982065964
  newton_iterations: 6
- parameter: 7.325764638778435
  frequency_hz: 7.32576463878
  initial_state: [1.055873826044986, -0.9949037817503311, 22.59944456814864, 31.90821300381077]
  metrics:
    stroke_amplitude_deg: 66.21006668418673
    mean_lift_N: 0.017828035054724134
    mean_lift_gf: 1.8179536390841045
    mean_drag_N: 0.011423387423788817
    lift_to_drag: 1.5606609837637
    lift_coefficient: 1.4376794887826956
    aero_power_W: 0.042993400316548906
    damping_power_W: 0.0008159460879051746
    input_power_W: 0.04381515766851798
    rotation_amplitude_deg: 66.64475267918439
    alpha_midstroke_deg: 24.88271450691665
    flip_phase_deg: -12.260691745123161
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.01725395757980766, 0.36650629886934855]
    - [-0.01725395757980766, -0.36650629886934855]
    - [0.00408533045972252, 0.0]
    - [2.361086593085873e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013263136259514634}
  stable: true
  collocation_multipliers:
  - [-0.01725395757980766, 0.36650629886934855]
  - [-0.01725395757980766, -0.36650629886934855]
  - [0.00408533045972252, 0.0]
  - [2.361086593085873e-08, 0.0]
  arclength: 4.495776583352209
  newton_iterations: 5
- parameter: 7.3366909592128025
  frequency_hz: 7.33669095921
  initial_state: [1.0571621435172398, -0.9982253255928868, 22.82160979117249, 31.205252395543702]
  metrics:
    stroke_amplitude_deg: 66.38031801610309
    mean_lift_N: 0.0179621182609388
    mean_lift_gf: 1.8316263210106205
    mean_drag_N: 0.011492647582352907
    lift_to_drag: 1.562922566991425
    lift_coefficient: 1.436782446592424
    aero_power_W: 0.043462442887812675
    damping_power_W: 0.0008208790278301302
    input_power_W: 0.044290451523917175
    rotation_amplitude_deg: 66.65872581015064
    alpha_midstroke_deg: 24.845428044248177
    flip_phase_deg: -12.326940710558443
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.05936997109116357, 0.3099148350242268]
    - [-0.05936997109116357, -0.3099148350242268]
    - [0.0018376396052373473, 0.0]
    - [6.776683560470663e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016097393521762398}
  stable: true
  collocation_multipliers:
  - [-0.05936997109116357, 0.3099148350242268]
  - [-0.05936997109116357, -0.3099148350242268]
  - [0.0018376396052373473, 0.0]
  - [6.776683560470663e-08, 0.0]
  arclength: 4.528793465024329
  newton_iterations: 5
- parameter: 7.347566728535849
  frequency_hz: 7.34756672854
  initial_state: [1.0585711386761574, -1.0025377805178257, 23.056606959628187, 30.525876157687314]
  metrics:
    stroke_amplitude_deg: 66.56349532670478
    mean_lift_N: 0.018100130504050176
    mean_lift_gf: 1.8456996531996324
    mean_drag_N: 0.011564259177574254
    lift_to_drag: 1.5651785580135105
    lift_coefficient: 1.4356049964227413
    aero_power_W: 0.04395097948036636
    damping_power_W: 0.0008266839531441128
    input_power_W: 0.044784358667633424
    rotation_amplitude_deg: 66.67030702360528
    alpha_midstroke_deg: 24.88069031236138
    flip_phase_deg: -12.400477307477868
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.05422781528703509, 0.3072494998222819]
    - [-0.05422781528703509, -0.3072494998222819]
    - [0.002222041699904455, 0.0]
    - [5.489942044448437e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001494993859941343}
  stable: true
  collocation_multipliers:
  - [-0.05422781528703509, 0.3072494998222819]
  - [-0.05422781528703509, -0.3072494998222819]
  - [0.002222041699904455, 0.0]
  - [5.489942044448437e-08, 0.0]
  arclength: 4.571715411198083
  newton_iterations: 4
- parameter: 7.361126980081923
  frequency_hz: 7.36112698008
  initial_state: [1.0604717667676538, -1.0089900887465555, 23.36712624154398, 29.70834309492136]
  metrics:
    stroke_amplitude_deg: 66.80848721610172
    mean_lift_N: 0.018278633335228788
    mean_lift_gf: 1.8639018763011617
    mean_drag_N: 0.011657423779305533
    lift_to_drag: 1.5679822301456814
    lift_coefficient: 1.4338522351706666
    aero_power_W: 0.04459157513714465
    damping_power_W: 0.0008351493924316712
    input_power_W: 0.04542827301599182
    rotation_amplitude_deg: 66.69014114202868
    alpha_midstroke_deg: 24.849585968136157
    flip_phase_deg: -12.498549088189835
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.06477481584257722, 0.36195730135591575]
    - [0.06477481584257722, -0.36195730135591575]
    - [0.006721216120542233, 0.0]
    - [1.2572638901318973e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.408640286523047e-05}
  stable: true
  collocation_multipliers:
  - [0.06477481584257722, 0.36195730135591575]
  - [0.06477481584257722, -0.36195730135591575]
  - [0.006721216120542233, 0.0]
  - [1.2572638901318973e-08, 0.0]
  arclength: 4.627513941223964
  newton_iterations: 4
- parameter: 7.386015905619556
  frequency_hz: 7.38601590562
  initial_state: [1.0641833084006864, -1.0220411065606854, 23.949939731466507, 28.366328708903197]
  metrics:
    stroke_amplitude_deg: 67.27776632342331
    mean_lift_N: 0.018612356982383782
    mean_lift_gf: 1.897932217666969
    mean_drag_N: 0.01182550067557308
    lift_to_drag: 1.5739170368346203
    lift_coefficient: 1.430047093005166
    aero_power_W: 0.04578166940725742
    damping_power_W: 0.0008515281796573832
    input_power_W: 0.0466282535842013
    rotation_amplitude_deg: 66.72493088532434
    alpha_midstroke_deg: 24.853081644135706
    flip_phase_deg: -12.676354997323704
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.032264201515712146, 0.31479027293141104]
    - [-0.032264201515712146, -0.31479027293141104]
    - [0.0015745905580495949, 0.0]
    - [6.731224056076096e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010603019271512535}
  stable: true
  collocation_multipliers:
  - [-0.032264201515712146, 0.31479027293141104]
  - [-0.032264201515712146, -0.31479027293141104]
  - [0.0015745905580495949, 0.0]
  - [6.731224056076096e-08, 0.0]
  arclength: 4.700052030257609
  newton_iterations: 8
- parameter: 7.396402785180332
  frequency_hz: 7.39640278518
  initial_state: [1.065787812093781, -1.0278671679072056, 24.204953514884725, 27.839838639397346]
  metrics:
    stroke_amplitude_deg: 67.48300946723944
    mean_lift_N: 0.018756466973371196
    mean_lift_gf: 1.9126273470931658
    mean_drag_N: 0.011898966776656104
    lift_to_drag: 1.576310559179678
    lift_coefficient: 1.4283466373235936
    aero_power_W: 0.04630357352423747
    damping_power_W: 0.0008590240210152764
    input_power_W: 0.047151501896844264
    rotation_amplitude_deg: 66.73937368147682
    alpha_midstroke_deg: 24.833125315112653
    flip_phase_deg: -12.7489098345185
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.07030086713149264, 0.3714436000973836]
    - [0.07030086713149264, -0.3714436000973836]
    - [0.001441106088722343, 0.0]
    - [4.9875238640761874e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023531908766667874}
  stable: true
  collocation_multipliers:
  - [0.07030086713149264, 0.3714436000973836]
  - [0.07030086713149264, -0.3714436000973836]
  - [0.001441106088722343, 0.0]
  - [4.9875238640761874e-08, 0.0]
  arclength: 4.7435748836777964
  newton_iterations: 3
- parameter: 7.406679807447966
  frequency_hz: 7.40667980745
  initial_state: [1.067844117697702, -1.0341621730412944, 24.417329030691945, 27.489851610383024]
  metrics:
    stroke_amplitude_deg: 67.68992537880312
    mean_lift_N: 0.018887268763954204
    mean_lift_gf: 1.9259654177475696
    mean_drag_N: 0.011946286902672073
    lift_to_drag: 1.5810158351152286
    lift_coefficient: 1.4255633451366079
    aero_power_W: 0.04671001781114083
    damping_power_W: 0.0008649536803465999
    input_power_W: 0.047583410952450875
    rotation_amplitude_deg: 66.74961506451378
    alpha_midstroke_deg: 24.825183077587525
    flip_phase_deg: -12.824675455233583
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.0837062530040869, 0.3473262723128519]
    - [0.0837062530040869, -0.3473262723128519]
    - [0.0011067412079952834, 0.0]
    - [6.947073947123969e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017736141219217217}
  stable: true
  collocation_multipliers:
  - [0.0837062530040869, 0.3473262723128519]
  - [0.0837062530040869, -0.3473262723128519]
  - [0.0011067412079952834, 0.0]
  - [6.947073947123969e-08, 0.0]
  arclength: 4.757719811039357
  newton_iterations: 5
- parameter: 7.409434493884605
  frequency_hz: 7.40943449388
  initial_state: [1.0680888735118188, -1.035552972017923, 24.505444816962658, 27.29956822823806]
  metrics:
    stroke_amplitude_deg: 67.74575317850915
    mean_lift_N: 0.018932141930999645
    mean_lift_gf: 1.9305412073439598
    mean_drag_N: 0.011977319183427284
    lift_to_drag: 1.5806660606653595
    lift_coefficient: 1.425535530036445
    aero_power_W: 0.04690256144801498
    damping_power_W: 0.0008677188634369763
    input_power_W: 0.04776579271886604
    rotation_amplitude_deg: 66.7542769877833
    alpha_midstroke_deg: 24.80714372809167
    flip_phase_deg: -12.840106705786077
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.028885698433974705, 0.35029845136414556]
    - [0.028885698433974705, -0.35029845136414556]
    - [0.0005969286943690887, 0.0]
    - [1.309781771379563e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.39499237944801e-05}
  stable: true
  collocation_multipliers:
  - [0.028885698433974705, 0.35029845136414556]
  - [0.028885698433974705, -0.35029845136414556]
  - [0.0005969286943690887, 0.0]
  - [1.309781771379563e-07, 0.0]
  arclength: 4.776108216609386
  newton_iterations: 3
- parameter: 7.418532244056099
  frequency_hz: 7.41853224406
  initial_state: [1.0698848377458532, -1.041086892128019, 24.70480860708937, 27.016723475533105]
  metrics:
    stroke_amplitude_deg: 67.93336397837672
    mean_lift_N: 0.019052339831664492
    mean_lift_gf: 1.9427979821513455
    mean_drag_N: 0.012024415672172845
    lift_to_drag: 1.5844711586073839
    lift_coefficient: 1.4231761969561536
    aero_power_W: 0.047289708565067826
    damping_power_W: 0.0008733527777942487
    input_power_W: 0.048171550062233934
    rotation_amplitude_deg: 66.76255267394346
    alpha_midstroke_deg: 24.837910471411053
    flip_phase_deg: -12.900746443734779
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.02873796990589482, 0.34012701702020554]
    - [0.02873796990589482, -0.34012701702020554]
    - [0.00018584913213480012, 0.0]
    - [4.3778529179689905e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017621852236211394}
  stable: true
  collocation_multipliers:
  - [0.02873796990589482, 0.34012701702020554]
  - [0.02873796990589482, -0.34012701702020554]
  - [0.00018584913213480012, 0.0]
  - [4.3778529179689905e-07, 0.0]
  arclength: 4.800013143850424
  newton_iterations: 4
- parameter: 7.425187574859659
  frequency_hz: 7.42518757486
  initial_state: [1.0707800147295268, -1.0446906368116629, 24.891180254637, 26.677353313170176]
  metrics:
    stroke_amplitude_deg: 68.0705322142711
    mean_lift_N: 0.019153296240931088
    mean_lift_gf: 1.9530926708846637
    mean_drag_N: 0.01208292365618898
    lift_to_drag: 1.58515412212512
    lift_coefficient: 1.4224039385243397
    aero_power_W: 0.047684443497194404
    damping_power_W: 0.0008790778304273632
    input_power_W: 0.04855654055128199
    rotation_amplitude_deg: 66.77763718608331
    alpha_midstroke_deg: 24.804215358698045
    flip_phase_deg: -12.938914936752667
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.15484617362074232, 0.14385979567112217]
    - [-0.15484617362074232, -0.14385979567112217]
    - [0.000322366229414754, 0.0]
    - [6.353041357072726e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014376593267402803}
  stable: true
  collocation_multipliers:
  - [-0.15484617362074232, 0.14385979567112217]
  - [-0.15484617362074232, -0.14385979567112217]
  - [0.000322366229414754, 0.0]
  - [6.353041357072726e-07, 0.0]
  arclength: 4.831089549263773
  newton_iterations: 3
- parameter: 7.4292469839088815
  frequency_hz: 7.42924698391
  initial_state: [1.071698923478197, -1.047132893559167, 24.970417127984884, 26.623494238634436]
  metrics:
    stroke_amplitude_deg: 68.15497327097158
    mean_lift_N: 0.019204429098842044
    mean_lift_gf: 1.9583067713074336
    mean_drag_N: 0.01209814265654234
    lift_to_drag: 1.587386563709994
    lift_coefficient: 1.4211151700329951
    aero_power_W: 0.04783104368271859
    damping_power_W: 0.0008811431732562297
    input_power_W: 0.04871705838911869
    rotation_amplitude_deg: 66.77718218609606
    alpha_midstroke_deg: 24.86606686363522
    flip_phase_deg: -12.962281406552767
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.1447524305009205, 0.1562290829544555]
    - [-0.1447524305009205, -0.1562290829544555]
    - [0.000790486775113047, 0.0]
    - [2.5182919901410776e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.999645514231077e-05}
  stable: true
  collocation_multipliers:
  - [-0.1447524305009205, 0.1562290829544555]
  - [-0.1447524305009205, -0.1562290829544555]
  - [0.000790486775113047, 0.0]
  - [2.5182919901410776e-07, 0.0]
  arclength: 4.85128921278245
  newton_iterations: 3
- parameter: 7.435777079635805
  frequency_hz: 7.43577707964
  initial_state: [1.0726638068148315, -1.0505736537287924, 25.145578482841906, 26.354855429481]
  metrics:
    stroke_amplitude_deg: 68.28985482374047
    mean_lift_N: 0.019301648984663033
    mean_lift_gf: 1.968220440686986
    mean_drag_N: 0.012151124416679263
    lift_to_drag: 1.5884660812269018
    lift_coefficient: 1.420175063885934
    aero_power_W: 0.048198427866399454
    damping_power_W: 0.0008863299049417222
    input_power_W: 0.04907971083680122
    rotation_amplitude_deg: 66.78839005520094
    alpha_midstroke_deg: 24.807041506718303
    flip_phase_deg: -12.995526924835685
    flip_duration: 0.158
    floquet_multipliers:
    - [0.006035815487852925, 0.346283039465523]
    - [0.006035815487852925, -0.346283039465523]
    - [6.442987274469864e-05, 0.0]
    - [1.1341850417947284e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010283138294643043}
  stable: true
  collocation_multipliers:
  - [0.006035815487852925, 0.346283039465523]
  - [0.006035815487852925, -0.346283039465523]
  - [6.442987274469864e-05, 0.0]
  - [1.1341850417947284e-06, 0.0]
  arclength: 4.86441899406959
  newton_iterations: 7
- parameter: 7.438261715751952
  frequency_hz: 7.43826171575
  initial_state: [1.0731145194230647, -1.0518326943459682, 25.2022386456178, 26.298510337323535]
  metrics:
    stroke_amplitude_deg: 68.340149922947
    mean_lift_N: 0.019335685978344428
    mean_lift_gf: 1.9716912481167808
    mean_drag_N: 0.012165781220023979
    lift_to_drag: 1.589350131212233
    lift_coefficient: 1.4196372655697986
    aero_power_W: 0.04831213330300467
    damping_power_W: 0.0008878289434123222
    input_power_W: 0.049197004140587
    rotation_amplitude_deg: 66.79252993393702
    alpha_midstroke_deg: 24.855133436001793
    flip_phase_deg: -13.006627794511084
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.12548869985597294, 0.1968649312762896]
    - [-0.12548869985597294, -0.1968649312762896]
    - [0.000603425904893452, 0.0]
    - [2.57610686845108e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0127763502352536e-05}
  stable: true
  collocation_multipliers:
  - [-0.12548869985597294, 0.1968649312762896]
  - [-0.12548869985597294, -0.1968649312762896]
  - [0.000603425904893452, 0.0]
  - [2.57610686845108e-07, 0.0]
  arclength: 4.872296862841874
  newton_iterations: 3
- parameter: 7.440645005130672
  frequency_hz: 7.44064500513
  initial_state: [1.0735939004227564, -1.0529777435308303, 25.250930633190336, 26.273974317122963]
  metrics:
    stroke_amplitude_deg: 68.38765347960651
    mean_lift_N: 0.019366757380909067
    mean_lift_gf: 1.9748596494122934
    mean_drag_N: 0.012176933676140363
    lift_to_drag: 1.5904461579565417
    lift_coefficient: 1.4190343509837633
    aero_power_W: 0.04840666016764232
    damping_power_W: 0.0008889781541739891
    input_power_W: 0.04929799696840481
    rotation_amplitude_deg: 66.79316021136019
    alpha_midstroke_deg: 24.817874756625955
    flip_phase_deg: -13.015696909702628
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.12380077478265114, 0.1853938785144586]
    - [-0.12380077478265114, -0.1853938785144586]
    - [0.001154691676042214, 0.0]
    - [1.452148233748144e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.784467389239143e-05}
  stable: true
  collocation_multipliers:
  - [-0.12380077478265114, 0.1853938785144586]
  - [-0.12380077478265114, -0.1853938785144586]
  - [0.001154691676042214, 0.0]
  - [1.452148233748144e-07, 0.0]
  arclength: 4.882538092245843
  newton_iterations: 2
- parameter: 7.443941867362331
  frequency_hz: 7.44394186736
  initial_state: [1.0742313495866251, -1.0544088121647877, 25.319683281950116, 26.249480214158577]
  metrics:
    stroke_amplitude_deg: 68.452616567877
    mean_lift_N: 0.019410286490542317
    mean_lift_gf: 1.9792983832952453
    mean_drag_N: 0.012193845676224791
    lift_to_drag: 1.591810082391639
    lift_coefficient: 1.418268521752389
    aero_power_W: 0.048542754532869936
    damping_power_W: 0.000890574307719598
    input_power_W: 0.049441386887566455
    rotation_amplitude_deg: 66.79259786149625
    alpha_midstroke_deg: 24.843492900113894
    flip_phase_deg: -13.02528617602803
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.10246501211530862, 0.23534628375561004]
    - [-0.10246501211530862, -0.23534628375561004]
    - [4.3014102388062965e-05, 0.0]
    - [2.965895581876679e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016298181511868314}
  stable: true
  collocation_multipliers:
  - [-0.10246501211530862, 0.23534628375561004]
  - [-0.10246501211530862, -0.23534628375561004]
  - [4.3014102388062965e-05, 0.0]
  - [2.965895581876679e-06, 0.0]
  arclength: 4.895851690471003
  newton_iterations: 3
- parameter: 7.446634612304666
  frequency_hz: 7.4466346123
  initial_state: [1.0746516688721093, -1.055439513876143, 25.38359293586289, 26.196897102021175]
  metrics:
    stroke_amplitude_deg: 68.50465431445046
    mean_lift_N: 0.01944833808984095
    mean_lift_gf: 1.9831785665687007
    mean_drag_N: 0.012212499011155306
    lift_to_drag: 1.592494547764236
    lift_coefficient: 1.4178647949894219
    aero_power_W: 0.04867628422154102
    damping_power_W: 0.0008921624602172797
    input_power_W: 0.04957615760753996
    rotation_amplitude_deg: 66.79767719057071
    alpha_midstroke_deg: 24.830608011095194
    flip_phase_deg: -13.032065406124087
    flip_duration: 0.157
    floquet_multipliers:
    - [0.10941215016970401, 0.3798023933938386]
    - [0.10941215016970401, -0.3798023933938386]
    - [0.004670815511807532, 0.0]
    - [1.1548755124694674e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015553697893852465}
  stable: true
  collocation_multipliers:
  - [0.10941215016970401, 0.3798023933938386]
  - [0.10941215016970401, -0.3798023933938386]
  - [0.004670815511807532, 0.0]
  - [1.1548755124694674e-08, 0.0]
  arclength: 4.904505529317357
  newton_iterations: 5
- parameter: 7.447779130939601
  frequency_hz: 7.44777913094
  initial_state: [1.074682012334224, -1.055993308241408, 25.427793811955176, 26.091810151709677]
  metrics:
    stroke_amplitude_deg: 68.52862076472402
    mean_lift_N: 0.019469512807216
    mean_lift_gf: 1.9853377868299573
    mean_drag_N: 0.012229513366016104
    lift_to_drag: 1.5920104279307399
    lift_coefficient: 1.4179799673513294
    aero_power_W: 0.04877764083542565
    damping_power_W: 0.000893652467289451
    input_power_W: 0.04966911957654088
    rotation_amplitude_deg: 66.80269010326107
    alpha_midstroke_deg: 24.799804907844003
    flip_phase_deg: -13.038390338223707
    flip_duration: 0.157
    floquet_multipliers:
    - [0.3553900357551798, 0.28508302068405483]
    - [0.3553900357551798, -0.28508302068405483]
    - [0.01005645732695442, 0.0]
    - [4.027289682714758e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.376413741074095e-05}
  stable: true
  collocation_multipliers:
  - [0.3553900357551798, 0.28508302068405483]
  - [0.3553900357551798, -0.28508302068405483]
  - [0.01005645732695442, 0.0]
  - [4.027289682714758e-09, 0.0]
  arclength: 4.915755519817617
  newton_iterations: 3
- parameter: 7.448299437801687
  frequency_hz: 7.4482994378
  initial_state: [1.074668120978306, -1.0562672221342448, 25.450901347474787, 26.02806961985696]
  metrics:
    stroke_amplitude_deg: 68.53978485503264
    mean_lift_N: 0.01948005620493603
    mean_lift_gf: 1.986412914189456
    mean_drag_N: 0.01223881455151631
    lift_to_drag: 1.5916620129293957
    lift_coefficient: 1.4180875599703053
    aero_power_W: 0.048831783650805906
    damping_power_W: 0.0008944872006065362
    input_power_W: 0.04971774199102297
    rotation_amplitude_deg: 66.80486491239853
    alpha_midstroke_deg: 24.8258948159306
    flip_phase_deg: -13.042014543210536
    flip_duration: 0.157
    floquet_multipliers:
    - [0.262687848977941, 0.35372147435570656]
    - [0.262687848977941, -0.35372147435570656]
    - [0.007163533585527325, 0.0]
    - [6.002954931292749e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017154561023736956}
  stable: true
  collocation_multipliers:
  - [0.262687848977941, 0.35372147435570656]
  - [0.262687848977941, -0.35372147435570656]
  - [0.007163533585527325, 0.0]
  - [6.002954931292749e-09, 0.0]
  arclength: 4.923068013642786
  newton_iterations: 2
- parameter: 7.448927883852863
  frequency_hz: 7.44892788385
  initial_state: [1.0747110652766099, -1.0565489289281425, 25.47237824933404, 25.985684447388543]
  metrics:
    stroke_amplitude_deg: 68.55273562676986
    mean_lift_N: 0.019490916468853696
    mean_lift_gf: 1.9875203529088625
    mean_drag_N: 0.012246641516494218
    lift_to_drag: 1.5915315592934298
    lift_coefficient: 1.4181027905555421
    aero_power_W: 0.048880218725082226
    damping_power_W: 0.0008951799207764672
    input_power_W: 0.04976295323463024
    rotation_amplitude_deg: 66.8059647260234
    alpha_midstroke_deg: 24.839912684242602
    flip_phase_deg: -13.044742046251246
    flip_duration: 0.157
    floquet_multipliers:
    - [0.09907526531813138, 0.3784409414394443]
    - [0.09907526531813138, -0.3784409414394443]
    - [0.0041791108546989425, 0.0]
    - [1.2873134681503125e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002500939035868022}
  stable: true
  collocation_multipliers:
  - [0.09907526531813138, 0.3784409414394443]
  - [0.09907526531813138, -0.3784409414394443]
  - [0.0041791108546989425, 0.0]
  - [1.2873134681503125e-08, 0.0]
  arclength: 4.927821134629146
  newton_iterations: 3
- parameter: 7.452715344649849
  frequency_hz: 7.45271534465
  initial_state: [1.0753141928353678, -1.057620529800718, 25.554179618665536, 25.960944384873308]
  metrics:
    stroke_amplitude_deg: 68.6221373572955
    mean_lift_N: 0.019542308414590055
    mean_lift_gf: 1.992760872937247
    mean_drag_N: 0.01226993178886881
    lift_to_drag: 1.5926990264378398
    lift_coefficient: 1.4175255159530793
    aero_power_W: 0.04905074329875525
    damping_power_W: 0.0008968910486737515
    input_power_W: 0.049937996035354607
    rotation_amplitude_deg: 66.81184622972238
    alpha_midstroke_deg: 24.8056473619502
    flip_phase_deg: -13.048139440928054
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.07889113327787026, 0.11228153076919214]
    - [-0.07889113327787026, -0.11228153076919214]
    - [0.03211558521622271, 0.0]
    - [1.3446122282977299e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000193005583715691}
  stable: true
  collocation_multipliers:
  - [-0.07889113327787026, 0.11228153076919214]
  - [-0.07889113327787026, -0.11228153076919214]
  - [0.03211558521622271, 0.0]
  - [1.3446122282977299e-08, 0.0]
  arclength: 4.934000191911414
  newton_iterations: 5
- parameter: 7.454770523617007
  frequency_hz: 7.45477052362
  initial_state: [1.0756444640434109, -1.0578458290415131, 25.591697588644532, 25.98450312958452]
  metrics:
    stroke_amplitude_deg: 68.65598172071287
    mean_lift_N: 0.019568375726811946
    mean_lift_gf: 1.9954189990273892
    mean_drag_N: 0.012280355471543429
    lift_to_drag: 1.5934698121855375
    lift_coefficient: 1.4172355181993452
    aero_power_W: 0.04912884686626959
    damping_power_W: 0.000897350051052055
    input_power_W: 0.050020900234875376
    rotation_amplitude_deg: 66.81224288788948
    alpha_midstroke_deg: 24.846667450475238
    flip_phase_deg: -13.044750441427766
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.049095117646861586, 0.09372187714888883]
    - [-0.049095117646861586, -0.09372187714888883]
    - [0.10241463886480062, 0.0]
    - [7.031755247369195e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010588938666428817}
  stable: true
  collocation_multipliers:
  - [-0.049095117646861586, 0.09372187714888883]
  - [-0.049095117646861586, -0.09372187714888883]
  - [0.10241463886480062, 0.0]
  - [7.031755247369195e-09, 0.0]
  arclength: 4.942032966378362
  newton_iterations: 2
- parameter: 7.457584783697965
  frequency_hz: 7.4575847837
  initial_state: [1.0760321061970224, -1.057690982909978, 25.63973543133414, 26.026204267920704]
  metrics:
    stroke_amplitude_deg: 68.69706230713615
    mean_lift_N: 0.019603092178644567
    mean_lift_gf: 1.9989590919064681
    mean_drag_N: 0.012295045136233633
    lift_to_drag: 1.5943896066614704
    lift_coefficient: 1.4169822918746722
    aero_power_W: 0.04923277493480508
    damping_power_W: 0.0008976380703529491
    input_power_W: 0.05013095006933598
    rotation_amplitude_deg: 66.81192793367367
    alpha_midstroke_deg: 24.805689645642776
    flip_phase_deg: -13.034898574696888
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.27389254538813534, 0.0]
    - [-0.02066021844993513, 0.08785097658765778]
    - [-0.02066021844993513, -0.08785097658765778]
    - [3.514883837359426e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0713225606325404e-05}
  stable: true
  collocation_multipliers:
  - [0.27389254538813534, 0.0]
  - [-0.02066021844993513, 0.08785097658765778]
  - [-0.02066021844993513, -0.08785097658765778]
  - [3.514883837359426e-09, 0.0]
  arclength: 4.952475573185395
  newton_iterations: 3
- parameter: 7.461737512286474
  frequency_hz: 7.46173751229
  initial_state: [1.0764325017811216, -1.056328810281978, 25.70542567149003, 26.090737213042157]
  metrics:
    stroke_amplitude_deg: 68.74577896977893
    mean_lift_N: 0.019653342867937785
    mean_lift_gf: 2.0040832361650294
    mean_drag_N: 0.012318834614428953
    lift_to_drag: 1.5953897818319585
    lift_coefficient: 1.4170233031043922
    aero_power_W: 0.04938616414819122
    damping_power_W: 0.0008973794320305481
    input_power_W: 0.050291408477323316
    rotation_amplitude_deg: 66.81015138727626
    alpha_midstroke_deg: 24.830377308980502
    flip_phase_deg: -13.008895413317369
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.09570647616397254, 0.0]
    - [-0.026000887629939178, 0.07832480675766032]
    - [-0.026000887629939178, -0.07832480675766032]
    - [1.1901350633545331e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015638649502318727}
  stable: true
  collocation_multipliers:
  - [0.09570647616397254, 0.0]
  - [-0.026000887629939178, 0.07832480675766032]
  - [-0.026000887629939178, -0.07832480675766032]
  - [1.1901350633545331e-08, 0.0]
  arclength: 4.966050962034537
  newton_iterations: 3
- parameter: 7.465313810498902
  frequency_hz: 7.4653138105
  initial_state: [1.076615333174333, -1.0547761450895647, 25.768453028380236, 26.071846611793763]
  metrics:
    stroke_amplitude_deg: 68.78329144714111
    mean_lift_N: 0.019698378106475956
    mean_lift_gf: 2.0086755524542994
    mean_drag_N: 0.012344788981750761
    lift_to_drag: 1.5956836634142526
    lift_coefficient: 1.4173626879057333
    aero_power_W: 0.04954133639490935
    damping_power_W: 0.0008973204699952177
    input_power_W: 0.05044740429571867
    rotation_amplitude_deg: 66.81240186091192
    alpha_midstroke_deg: 24.819333720900303
    flip_phase_deg: -12.986883096624535
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.012450809122884751, 0.44753151130097046]
    - [0.012450809122884751, -0.44753151130097046]
    - [0.03669759231013285, 0.0]
    - [1.0542194216981547e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017339704462953053}
  stable: true
  collocation_multipliers:
  - [0.012450809122884751, 0.44753151130097046]
  - [0.012450809122884751, -0.44753151130097046]
  - [0.03669759231013285, 0.0]
  - [1.0542194216981547e-09, 0.0]
  arclength: 4.97487496478648
  newton_iterations: 5
- parameter: 7.466975017335793
  frequency_hz: 7.46697501734
  initial_state: [1.0766660187615276, -1.0549858487527115, 25.819459082320567, 25.976925132527377]
  metrics:
    stroke_amplitude_deg: 68.81123454112162
    mean_lift_N: 0.019725489045263687
    mean_lift_gf: 2.0114400988373897
    mean_drag_N: 0.012364625858345834
    lift_to_drag: 1.5953162894896202
    lift_coefficient: 1.417529986323967
    aero_power_W: 0.049660311906635606
    damping_power_W: 0.0008986230371773605
    input_power_W: 0.05055920678208432
    rotation_amplitude_deg: 66.81626891760709
    alpha_midstroke_deg: 24.854334643902117
    flip_phase_deg: -12.98857213442782
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.09959023609226036, 0.49319979421326193]
    - [0.09959023609226036, -0.49319979421326193]
    - [0.03962003285219462, 0.0]
    - [7.741137085079617e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.37663244063475e-06}
  stable: true
  collocation_multipliers:
  - [0.09959023609226036, 0.49319979421326193]
  - [0.09959023609226036, -0.49319979421326193]
  - [0.03962003285219462, 0.0]
  - [7.741137085079617e-10, 0.0]
  arclength: 4.986346168364006
  newton_iterations: 3
- parameter: 7.472559331627911
  frequency_hz: 7.47255933163
  initial_state: [1.0768326913362556, -1.0527259349406233, 25.92507477040016, 25.816382754010665]
  metrics:
    stroke_amplitude_deg: 68.86891285523957
    mean_lift_N: 0.019797136326120554
    mean_lift_gf: 2.018746088227943
    mean_drag_N: 0.012408130351362678
    lift_to_drag: 1.595497126925847
    lift_coefficient: 1.4181747415665582
    aero_power_W: 0.04992200662918125
    damping_power_W: 0.0008989360596523918
    input_power_W: 0.05081909027360207
    rotation_amplitude_deg: 66.81835194328565
    alpha_midstroke_deg: 24.790349491907655
    flip_phase_deg: -12.96522331570935
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.054955442509449524, 0.0]
    - [-0.02038774213580883, 0.0435912024499979]
    - [-0.02038774213580883, -0.0435912024499979]
    - [5.96361342862659e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.645116867689867e-05}
  stable: true
  collocation_multipliers:
  - [0.054955442509449524, 0.0]
  - [-0.02038774213580883, 0.0435912024499979]
  - [-0.02038774213580883, -0.0435912024499979]
  - [5.96361342862659e-08, 0.0]
  arclength: 5.001258733014788
  newton_iterations: 5
- parameter: 7.478089951859813
  frequency_hz: 7.47808995186
  initial_state: [1.0770282882908586, -1.0497005488834947, 26.001678023262567, 25.601016007119387]
  metrics:
    stroke_amplitude_deg: 68.91360681251355
    mean_lift_N: 0.0198589155807569
    mean_lift_gf: 2.02504581898578
    mean_drag_N: 0.012439402231990828
    lift_to_drag: 1.596452563426646
    lift_coefficient: 1.4186549237638086
    aero_power_W: 0.050120190821585184
    damping_power_W: 0.0008978150773050004
    input_power_W: 0.05102712093771186
    rotation_amplitude_deg: 66.81362139690434
    alpha_midstroke_deg: 24.82334321856877
    flip_phase_deg: -12.946230927214028
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.13911220739941116, 0.20033616872614954]
    - [-0.13911220739941116, -0.20033616872614954]
    - [0.004624828409130249, 0.0]
    - [2.6743858250290486e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017863125832249312}
  stable: true
  collocation_multipliers:
  - [-0.13911220739941116, 0.20033616872614954]
  - [-0.13911220739941116, -0.20033616872614954]
  - [0.004624828409130249, 0.0]
  - [2.6743858250290486e-08, 0.0]
  arclength: 5.020645067060807
  newton_iterations: 4
- parameter: 7.482851080766544
  frequency_hz: 7.48285108077
  initial_state: [1.0771769404383387, -1.0504849527597055, 26.146018856780678, 25.27336676095632]
  metrics:
    stroke_amplitude_deg: 68.99396166180996
    mean_lift_N: 0.019935616564049196
    mean_lift_gf: 2.0328671426072304
    mean_drag_N: 0.012494166129390628
    lift_to_drag: 1.5955940042412025
    lift_coefficient: 1.419011361085277
    aero_power_W: 0.05045673805252185
    damping_power_W: 0.0009016136807089834
    input_power_W: 0.05134480550981931
    rotation_amplitude_deg: 66.82777022949625
    alpha_midstroke_deg: 24.844675538117457
    flip_phase_deg: -12.959621329604557
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.11014351880022837, 0.15707760345935648]
    - [-0.11014351880022837, -0.15707760345935648]
    - [0.001259170757430079, 0.0]
    - [1.5637164306142778e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002638285076166021}
  stable: true
  collocation_multipliers:
  - [-0.11014351880022837, 0.15707760345935648]
  - [-0.11014351880022837, -0.15707760345935648]
  - [0.001259170757430079, 0.0]
  - [1.5637164306142778e-07, 0.0]
  arclength: 5.04584730132063
  newton_iterations: 5
- parameter: 7.491213162006749
  frequency_hz: 7.49121316201
  initial_state: [1.0777638739760513, -1.0486741329896705, 26.274524346963098, 24.7701034536699]
  metrics:
    stroke_amplitude_deg: 69.08611893663529
    mean_lift_N: 0.020031178949758116
    mean_lift_gf: 2.042611794013054
    mean_drag_N: 0.012535955815541948
    lift_to_drag: 1.5978980178698197
    lift_coefficient: 1.418839203849184
    aero_power_W: 0.05076238795164713
    damping_power_W: 0.0009016882347045599
    input_power_W: 0.05167090893933241
    rotation_amplitude_deg: 66.8283402057332
    alpha_midstroke_deg: 24.843903892058563
    flip_phase_deg: -12.975054559257366
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.04549952171651119, 0.3690886792961583]
    - [0.04549952171651119, -0.3690886792961583]
    - [0.0005466967764206607, 0.0]
    - [9.578130729364258e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000132235974187066}
  stable: true
  collocation_multipliers:
  - [0.04549952171651119, 0.3690886792961583]
  - [0.04549952171651119, -0.3690886792961583]
  - [0.0005466967764206607, 0.0]
  - [9.578130729364258e-08, 0.0]
  arclength: 5.078610205858401
  newton_iterations: 4
- parameter: 7.494446220687014
  frequency_hz: 7.49444622069
  initial_state: [1.0779115405749957, -1.0494707864386337, 26.370139878100115, 24.54610652714697]
  metrics:
    stroke_amplitude_deg: 69.14229524561463
    mean_lift_N: 0.020082353958889108
    mean_lift_gf: 2.0478301926640707
    mean_drag_N: 0.012570395057086844
    lift_to_drag: 1.5975913141701323
    lift_coefficient: 1.4189284907601234
    aero_power_W: 0.05098205789711386
    damping_power_W: 0.0009042507844894924
    input_power_W: 0.05188056761646609
    rotation_amplitude_deg: 66.8333969550921
    alpha_midstroke_deg: 24.824126640235264
    flip_phase_deg: -12.988388445105022
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.08576737248721265, 0.24826468901515303]
    - [-0.08576737248721265, -0.24826468901515303]
    - [7.108450594326215e-05, 0.0]
    - [1.4448564698537064e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001106592583894734}
  stable: true
  collocation_multipliers:
  - [-0.08576737248721265, 0.24826468901515303]
  - [-0.08576737248721265, -0.24826468901515303]
  - [7.108450594326215e-05, 0.0]
  - [1.4448564698537064e-06, 0.0]
  arclength: 5.0999060938079515
  newton_iterations: 4
- parameter: 7.501251093414961
  frequency_hz: 7.50125109341
  initial_state: [1.0785363066206357, -1.0497861244924662, 26.49483981934705, 24.08374092076731]
  metrics:
    stroke_amplitude_deg: 69.23667440304503
    mean_lift_N: 0.02016594142332804
    mean_lift_gf: 2.05635374193308
    mean_drag_N: 0.012607095370423867
    lift_to_drag: 1.5995707838172746
    lift_coefficient: 1.418375651215071
    aero_power_W: 0.05126335911122408
    damping_power_W: 0.0009058682017141081
    input_power_W: 0.05217667737751968
    rotation_amplitude_deg: 66.83434242128797
    alpha_midstroke_deg: 24.778848949877588
    flip_phase_deg: -13.020896855655769
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.060177275308043766, 0.359640508412252]
    - [0.060177275308043766, -0.359640508412252]
    - [0.004473850268409429, 0.0]
    - [1.179350686411877e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001427853392730925}
  stable: true
  collocation_multipliers:
  - [0.060177275308043766, 0.359640508412252]
  - [0.060177275308043766, -0.359640508412252]
  - [0.004473850268409429, 0.0]
  - [1.179350686411877e-08, 0.0]
  arclength: 5.127590748142367
  newton_iterations: 4
- parameter: 7.5030359464388345
  frequency_hz: 7.50303594644
  initial_state: [1.0785585747251383, -1.050525234354002, 26.56290497255116, 23.955413854786496]
  metrics:
    stroke_amplitude_deg: 69.27286126914461
    mean_lift_N: 0.02019903579081355
    mean_lift_gf: 2.0597284282414026
    mean_drag_N: 0.012633010352239692
    lift_to_drag: 1.5989091457708247
    lift_coefficient: 1.4185443003747784
    aero_power_W: 0.0514205486292235
    damping_power_W: 0.0009080368174120819
    input_power_W: 0.05232173449018396
    rotation_amplitude_deg: 66.84375975257264
    alpha_midstroke_deg: 24.838955418706345
    flip_phase_deg: -13.02821152491871
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.09385728888080766, 0.36504728834312444]
    - [0.09385728888080766, -0.36504728834312444]
    - [0.003715970477675594, 0.0]
    - [1.3035172627520591e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013093901642180278}
  stable: true
  collocation_multipliers:
  - [0.09385728888080766, 0.36504728834312444]
  - [0.09385728888080766, -0.36504728834312444]
  - [0.003715970477675594, 0.0]
  - [1.3035172627520591e-08, 0.0]
  arclength: 5.145585773459738
  newton_iterations: 3
- parameter: 7.503730836757864
  frequency_hz: 7.50373083676
  initial_state: [1.0785807644842718, -1.0507586968729559, 26.58685967555386, 23.901172542310107]
  metrics:
    stroke_amplitude_deg: 69.28632379052809
    mean_lift_N: 0.02021119736866607
    mean_lift_gf: 2.0609685640525632
    mean_drag_N: 0.012641961081046666
    lift_to_drag: 1.5987390911183477
    lift_coefficient: 1.4185840799415865
    aero_power_W: 0.051476270108243995
    damping_power_W: 0.0009087876419452151
    input_power_W: 0.05237360858236048
    rotation_amplitude_deg: 66.84630625356837
    alpha_midstroke_deg: 24.78290966518258
    flip_phase_deg: -13.03153010069538
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.035849573291672564, 0.33852141034853306]
    - [0.035849573291672564, -0.33852141034853306]
    - [0.0022783849129085778, 0.0]
    - [2.5865685158095808e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021860567065421795}
  stable: true
  collocation_multipliers:
  - [0.035849573291672564, 0.33852141034853306]
  - [0.035849573291672564, -0.33852141034853306]
  - [0.0022783849129085778, 0.0]
  - [2.5865685158095808e-08, 0.0]
  arclength: 5.151434156687883
  newton_iterations: 3
- parameter: 7.506377174172175
  frequency_hz: 7.50637717417
  initial_state: [1.0788373538068243, -1.0511360735497914, 26.639329620594925, 23.719621909696716]
  metrics:
    stroke_amplitude_deg: 69.32607742636976
    mean_lift_N: 0.020244998063461358
    mean_lift_gf: 2.0644152757018306
    mean_drag_N: 0.012657164309007441
    lift_to_drag: 1.5994892354406787
    lift_coefficient: 1.4183267360955443
    aero_power_W: 0.05159360113592851
    damping_power_W: 0.0009097263956482335
    input_power_W: 0.052495338420578415
    rotation_amplitude_deg: 66.84899866852531
    alpha_midstroke_deg: 24.841698059600468
    flip_phase_deg: -13.046311780075088
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.1499580443448395, 0.05158431630384744]
    - [-0.1499580443448395, -0.05158431630384744]
    - [0.011201238750927302, 0.0]
    - [2.3474641092980433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015218705581664056}
  stable: true
  collocation_multipliers:
  - [-0.1499580443448395, 0.05158431630384744]
  - [-0.1499580443448395, -0.05158431630384744]
  - [0.011201238750927302, 0.0]
  - [2.3474641092980433e-08, 0.0]
  arclength: 5.159037054884473
  newton_iterations: 5
- parameter: 7.508196375077054
  frequency_hz: 7.50819637508
  initial_state: [1.0790766692657878, -1.0513241171149963, 26.664440828572157, 23.60090815686754]
  metrics:
    stroke_amplitude_deg: 69.35084729734865
    mean_lift_N: 0.02026465142708235
    mean_lift_gf: 2.0664193610542183
    mean_drag_N: 0.01266205851395086
    lift_to_drag: 1.6004231385248355
    lift_coefficient: 1.4180022506013348
    aero_power_W: 0.05164677889717037
    damping_power_W: 0.000909860233717699
    input_power_W: 0.05255719476720059
    rotation_amplitude_deg: 66.84918672421675
    alpha_midstroke_deg: 24.807895676305442
    flip_phase_deg: -13.057940431195698
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.16395676271993526, 0.013636370568863092]
    - [-0.16395676271993526, -0.013636370568863092]
    - [0.01989537888990752, 0.0]
    - [1.2092992387271929e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0572031383740551e-05}
  stable: true
  collocation_multipliers:
  - [-0.16395676271993526, 0.013636370568863092]
  - [-0.16395676271993526, -0.013636370568863092]
  - [0.01989537888990752, 0.0]
  - [1.2092992387271929e-08, 0.0]
  arclength: 5.168920822540039
  newton_iterations: 3
- parameter: 7.510869957281434
  frequency_hz: 7.51086995728
  initial_state: [1.0794152802775765, -1.0518012657465117, 26.70894554216538, 23.421065104546646]
  metrics:
    stroke_amplitude_deg: 69.39057220419511
    mean_lift_N: 0.020296088574548368
    mean_lift_gf: 2.0696250579503057
    mean_drag_N: 0.012672225857402158
    lift_to_drag: 1.601619857705813
    lift_coefficient: 1.4175666840356127
    aero_power_W: 0.05174228271517553
    damping_power_W: 0.0009104616554614451
    input_power_W: 0.05266254750420233
    rotation_amplitude_deg: 66.84798011966132
    alpha_midstroke_deg: 24.772994735881227
    flip_phase_deg: -13.075781999693955
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.05512289641022088, 0.2669942198620266]
    - [-0.05512289641022088, -0.2669942198620266]
    - [0.0011679672615405976, 0.0]
    - [7.84409668053716e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018615000659760893}
  stable: true
  collocation_multipliers:
  - [-0.05512289641022088, 0.2669942198620266]
  - [-0.05512289641022088, -0.2669942198620266]
  - [0.0011679672615405976, 0.0]
  - [7.84409668053716e-08, 0.0]
  arclength: 5.181769720492274
  newton_iterations: 4
- parameter: 7.5136566642357625
  frequency_hz: 7.51365666424
  initial_state: [1.0795630502324296, -1.052716967309259, 26.79538749073554, 23.214232893717416]
  metrics:
    stroke_amplitude_deg: 69.44272397161117
    mean_lift_N: 0.02034162905312442
    mean_lift_gf: 2.0742688943853835
    mean_drag_N: 0.012702988482835
    lift_to_drag: 1.6013262611873724
    lift_coefficient: 1.4175621633211453
    aero_power_W: 0.05194004371065581
    damping_power_W: 0.0009129385502348135
    input_power_W: 0.05285141663707275
    rotation_amplitude_deg: 66.85479488290986
    alpha_midstroke_deg: 24.818694712017745
    flip_phase_deg: -13.09055280780516
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.02519820224454793, 0.32446885718941876]
    - [0.02519820224454793, -0.32446885718941876]
    - [0.004230726624507077, 0.0]
    - [1.4917522091403046e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.962311925577629e-05}
  stable: true
  collocation_multipliers:
  - [0.02519820224454793, 0.32446885718941876]
  - [0.02519820224454793, -0.32446885718941876]
  - [0.004230726624507077, 0.0]
  - [1.4917522091403046e-08, 0.0]
  arclength: 5.19847328783018
  newton_iterations: 4
- parameter: 7.5207064298313675
  frequency_hz: 7.52070642983
  initial_state: [1.0803926745213515, -1.0547052076973071, 26.940822595315364, 22.735802227578695]
  metrics:
    stroke_amplitude_deg: 69.55957132713917
    mean_lift_N: 0.020433531690330693
    mean_lift_gf: 2.0836403553028497
    mean_drag_N: 0.012741857141470178
    lift_to_drag: 1.6036541191336129
    lift_coefficient: 1.4165272720254896
    aero_power_W: 0.052255730819321486
    damping_power_W: 0.0009159820570761705
    input_power_W: 0.053182085083351524
    rotation_amplitude_deg: 66.85781387457118
    alpha_midstroke_deg: 25.05325326370417
    flip_phase_deg: -13.139127368250199
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.06011627564956267, 0.2630764623385014]
    - [-0.06011627564956267, -0.2630764623385014]
    - [0.000772802249159729, 0.0]
    - [1.1764480877698585e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001950319724698926}
  stable: true
  collocation_multipliers:
  - [-0.06011627564956267, 0.2630764623385014]
  - [-0.06011627564956267, -0.2630764623385014]
  - [0.000772802249159729, 0.0]
  - [1.1764480877698585e-07, 0.0]
  arclength: 5.220187925369458
  newton_iterations: 5
- parameter: 7.525882513064306
  frequency_hz: 7.52588251306
  initial_state: [1.080638296548503, -1.056465551968554, 27.102383002523865, 22.37040105426362]
  metrics:
    stroke_amplitude_deg: 69.65602884869925
    mean_lift_N: 0.020518523924203568
    mean_lift_gf: 2.0923071511885882
    mean_drag_N: 0.012798337710125084
    lift_to_drag: 1.6032178857079895
    lift_coefficient: 1.416532016880355
    aero_power_W: 0.05262634866886526
    damping_power_W: 0.0009207087649287535
    input_power_W: 0.05353465415404281
    rotation_amplitude_deg: 66.87075462080684
    alpha_midstroke_deg: 25.022134934150333
    flip_phase_deg: -13.16556392234663
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.13658014015331071, 0.1640991011276192]
    - [-0.13658014015331071, -0.1640991011276192]
    - [0.0013949471651075996, 0.0]
    - [9.755306226173888e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002316869315250403}
  stable: true
  collocation_multipliers:
  - [-0.13658014015331071, 0.1640991011276192]
  - [-0.13658014015331071, -0.1640991011276192]
  - [0.0013949471651075996, 0.0]
  - [9.755306226173888e-08, 0.0]
  arclength: 5.248416954170519
  newton_iterations: 4
- parameter: 7.529146502353832
  frequency_hz: 7.52914650235
  initial_state: [1.0811803167979206, -1.0575614668616553, 27.153464038463476, 22.16731952362715]
  metrics:
    stroke_amplitude_deg: 69.70974127868729
    mean_lift_N: 0.02055608053951201
    mean_lift_gf: 2.0961368601420474
    mean_drag_N: 0.012806760913258504
    lift_to_drag: 1.6050959863107024
    lift_coefficient: 1.415710471819243
    aero_power_W: 0.05272903582566653
    damping_power_W: 0.0009215161110280755
    input_power_W: 0.05365376340779404
    rotation_amplitude_deg: 66.87324173937436
    alpha_midstroke_deg: 25.056798563818777
    flip_phase_deg: -13.192489128346844
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.1935651460685418, 0.11948295746304032]
    - [-0.1935651460685418, -0.11948295746304032]
    - [0.00954998853571978, 0.0]
    - [1.2843699052159539e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9855467640338564e-05}
  stable: true
  collocation_multipliers:
  - [-0.1935651460685418, 0.11948295746304032]
  - [-0.1935651460685418, -0.11948295746304032]
  - [0.00954998853571978, 0.0]
  - [1.2843699052159539e-08, 0.0]
  arclength: 5.266765822891209
  newton_iterations: 4
- parameter: 7.530134873486532
  frequency_hz: 7.53013487349
  initial_state: [1.0813520618277215, -1.0579463405699592, 27.16999170024154, 22.103532242887614]
  metrics:
    stroke_amplitude_deg: 69.72694308277502
    mean_lift_N: 0.020567874493707596
    mean_lift_gf: 2.097339508772883
    mean_drag_N: 0.01280959759062747
    lift_to_drag: 1.6056612511197623
    lift_coefficient: 1.4154522513491385
    aero_power_W: 0.052762235221950456
    damping_power_W: 0.0009218273426860179
    input_power_W: 0.0536918080274628
    rotation_amplitude_deg: 66.87338995014781
    alpha_midstroke_deg: 25.03532372248377
    flip_phase_deg: -13.201161981305725
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.13556865602700224, 0.19440240945459272]
    - [-0.13556865602700224, -0.19440240945459272]
    - [0.0006633994153018327, 0.0]
    - [1.6838320626772418e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014425781345206787}
  stable: true
  collocation_multipliers:
  - [-0.13556865602700224, 0.19440240945459272]
  - [-0.13556865602700224, -0.19440240945459272]
  - [0.0006633994153018327, 0.0]
  - [1.6838320626772418e-07, 0.0]
  arclength: 5.272729205225433
  newton_iterations: 3
- parameter: 7.534079633545346
  frequency_hz: 7.53407963355
  initial_state: [1.0816054048346437, -1.0593379221742627, 27.285562535552756, 21.832343986275706]
  metrics:
    stroke_amplitude_deg: 69.80004827970362
    mean_lift_N: 0.020630214895011767
    mean_lift_gf: 2.1036964605662245
    mean_drag_N: 0.012848111000817276
    lift_to_drag: 1.6057002382450982
    lift_coefficient: 1.4152868268486531
    aero_power_W: 0.053023512508065654
    damping_power_W: 0.0009250161113237806
    input_power_W: 0.0539454554033605
    rotation_amplitude_deg: 66.87908368663751
    alpha_midstroke_deg: 25.02128149902834
    flip_phase_deg: -13.223213305529095
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.021559658755862604, 0.31855785989166546]
    - [0.021559658755862604, -0.31855785989166546]
    - [0.0033309267528062085, 0.0]
    - [1.8288381309713564e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.696895143352399e-05}
  stable: true
  collocation_multipliers:
  - [0.021559658755862604, 0.31855785989166546]
  - [0.021559658755862604, -0.31855785989166546]
  - [0.0033309267528062085, 0.0]
  - [1.8288381309713564e-08, 0.0]
  arclength: 5.280481602259925
  newton_iterations: 10
- parameter: 7.534904443134473
  frequency_hz: 7.53490444313
  initial_state: [1.0816769046863175, -1.0596574081935508, 27.30856846167708, 21.773805026583158]
  metrics:
    stroke_amplitude_deg: 69.81569657259112
    mean_lift_N: 0.020642942980813643
    mean_lift_gf: 2.1049943641114592
    mean_drag_N: 0.012855445894309828
    lift_to_drag: 1.6057741715478555
    lift_coefficient: 1.4152153653888593
    aero_power_W: 0.053075195773472104
    damping_power_W: 0.0009256736773442956
    input_power_W: 0.05399608363773349
    rotation_amplitude_deg: 66.88083455051867
    alpha_midstroke_deg: 25.02375843772205
    flip_phase_deg: -13.228623758380419
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.011469023261182426, 0.30174476052291144]
    - [-0.011469023261182426, -0.30174476052291144]
    - [0.0019897599577815787, 0.0]
    - [3.3652380007822625e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.863259630119358e-05}
  stable: true
  collocation_multipliers:
  - [-0.011469023261182426, 0.30174476052291144]
  - [-0.011469023261182426, -0.30174476052291144]
  - [0.0019897599577815787, 0.0]
  - [3.3652380007822625e-08, 0.0]
  arclength: 5.28513304048062
  newton_iterations: 2
- parameter: 7.53617902865472
  frequency_hz: 7.53617902865
  initial_state: [1.0818169040607093, -1.0601497098802062, 27.33995474114304, 21.68844183236692]
  metrics:
    stroke_amplitude_deg: 69.83919364476479
    mean_lift_N: 0.02066132553553808
    mean_lift_gf: 2.106868863020306
    mean_drag_N: 0.012864462079297397
    lift_to_drag: 1.6060776896989786
    lift_coefficient: 1.4150438716640936
    aero_power_W: 0.053144214235767935
    damping_power_W: 0.0009265084556552258
    input_power_W: 0.05406573717529014
    rotation_amplitude_deg: 66.8815499202306
    alpha_midstroke_deg: 25.019565490605704
    flip_phase_deg: -13.23755870026853
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.08685080402248865, 0.24001204704609663]
    - [-0.08685080402248865, -0.24001204704609663]
    - [4.397497205603011e-05, 0.0]
    - [2.074509878354264e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.221211794186506e-05}
  stable: true
  collocation_multipliers:
  - [-0.08685080402248865, 0.24001204704609663]
  - [-0.08685080402248865, -0.24001204704609663]
  - [4.397497205603011e-05, 0.0]
  - [2.074509878354264e-06, 0.0]
  arclength: 5.291179910167523
  newton_iterations: 3
- parameter: 7.537876940513252
  frequency_hz: 7.53787694051
  initial_state: [1.0820636559087435, -1.0608094275045314, 27.373401454924533, 21.58581350543077]
  metrics:
    stroke_amplitude_deg: 69.86906335318758
    mean_lift_N: 0.02068311635146209
    mean_lift_gf: 2.109090907849479
    mean_drag_N: 0.01287194445243443
    lift_to_drag: 1.606836980060954
    lift_coefficient: 1.4146878300605796
    aero_power_W: 0.05321396346654621
    damping_power_W: 0.0009272266326841145
    input_power_W: 0.05414118421601043
    rotation_amplitude_deg: 66.88181448013916
    alpha_midstroke_deg: 25.049323645763145
    flip_phase_deg: -13.250532533848947
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.15343576816177512, 0.1381185872525998]
    - [-0.15343576816177512, -0.1381185872525998]
    - [0.0033966032587773526, 0.0]
    - [4.029439615517852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0866441102805124e-07}
  stable: true
  collocation_multipliers:
  - [-0.15343576816177512, 0.1381185872525998]
  - [-0.15343576816177512, -0.1381185872525998]
  - [0.0033966032587773526, 0.0]
  - [4.029439615517852e-08, 0.0]
  arclength: 5.299040840760497
  newton_iterations: 3
- parameter: 7.539879856519975
  frequency_hz: 7.53987985652
  initial_state: [1.0823813634646469, -1.0616466712702013, 27.411277125461886, 21.466235994630015]
  metrics:
    stroke_amplitude_deg: 69.90477624342722
    mean_lift_N: 0.020708268125019018
    mean_lift_gf: 2.1116556749775937
    mean_drag_N: 0.012879745615299278
    lift_to_drag: 1.6078165472787431
    lift_coefficient: 1.4142096597812044
    aero_power_W: 0.05329151554829985
    damping_power_W: 0.0009280244434305919
    input_power_W: 0.054226630714079425
    rotation_amplitude_deg: 66.88303181795662
    alpha_midstroke_deg: 25.018604575706362
    flip_phase_deg: -13.266712474978759
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.11659989704205875, 0.21226207194441118]
    - [-0.11659989704205875, -0.21226207194441118]
    - [0.00018907443917063534, 0.0]
    - [5.543801456361876e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013076088732809447}
  stable: true
  collocation_multipliers:
  - [-0.11659989704205875, 0.21226207194441118]
  - [-0.11659989704205875, -0.21226207194441118]
  - [0.00018907443917063534, 0.0]
  - [5.543801456361876e-07, 0.0]
  arclength: 5.309260050531364
  newton_iterations: 3
- parameter: 7.543974936659183
  frequency_hz: 7.54397493666
  initial_state: [1.082671610842287, -1.063273963457182, 27.53499602404336, 21.174223489121122]
  metrics:
    stroke_amplitude_deg: 69.98443756954136
    mean_lift_N: 0.02077458504682337
    mean_lift_gf: 2.1184181190134623
    mean_drag_N: 0.01292074698587452
    lift_to_drag: 1.6078470594258196
    lift_coefficient: 1.4139742541498512
    aero_power_W: 0.05357199724204404
    damping_power_W: 0.0009316579846491773
    input_power_W: 0.05449776585585938
    rotation_amplitude_deg: 66.89130550002407
    alpha_midstroke_deg: 24.999969325174543
    flip_phase_deg: -13.29182830772704
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.11064340639782656, 0.34162449628093117]
    - [0.11064340639782656, -0.34162449628093117]
    - [0.005907799551635585, 0.0]
    - [7.902738309252037e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010806628017403125}
  stable: true
  collocation_multipliers:
  - [0.11064340639782656, 0.34162449628093117]
  - [0.11064340639782656, -0.34162449628093117]
  - [0.005907799551635585, 0.0]
  - [7.902738309252037e-09, 0.0]
  arclength: 5.3225450232334905
  newton_iterations: 4
- parameter: 7.545137014434302
  frequency_hz: 7.54513701443
  initial_state: [1.082726977974949, -1.0637208365888484, 27.572757984520173, 21.089127396142153]
  metrics:
    stroke_amplitude_deg: 70.00716531353682
    mean_lift_N: 0.02079425868039203
    mean_lift_gf: 2.120424271325277
    mean_drag_N: 0.012933849314609638
    lift_to_drag: 1.607739364715154
    lift_coefficient: 1.4139588368102882
    aero_power_W: 0.0536593764078905
    damping_power_W: 0.000932849201212118
    input_power_W: 0.05458022382246751
    rotation_amplitude_deg: 66.89642318832622
    alpha_midstroke_deg: 25.015920653658025
    flip_phase_deg: -13.298340983696189
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.0358499632836579, 0.318163840951174]
    - [0.0358499632836579, -0.318163840951174]
    - [0.004626547283487083, 0.0]
    - [1.2348161056266606e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021989258736184285}
  stable: true
  collocation_multipliers:
  - [0.0358499632836579, 0.318163840951174]
  - [0.0358499632836579, -0.318163840951174]
  - [0.004626547283487083, 0.0]
  - [1.2348161056266606e-08, 0.0]
  arclength: 5.331180255489873
  newton_iterations: 3
- parameter: 7.550533290028107
  frequency_hz: 7.55053329003
  initial_state: [1.0836673065041769, -1.0663002260582586, 27.675119395016882, 20.782881058775477]
  metrics:
    stroke_amplitude_deg: 70.10806383686733
    mean_lift_N: 0.020862756733063276
    mean_lift_gf: 2.1274091288119057
    mean_drag_N: 0.012953135801658803
    lift_to_drag: 1.6106336760857207
    lift_coefficient: 1.4125149886769612
    aero_power_W: 0.05386588339978873
    damping_power_W: 0.0009351985384305051
    input_power_W: 0.05480948052947422
    rotation_amplitude_deg: 66.8995668657105
    alpha_midstroke_deg: 25.02558091439592
    flip_phase_deg: -13.343903212226325
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.09835454766537874, 0.23745086419820127]
    - [-0.09835454766537874, -0.23745086419820127]
    - [-1.3721801304388026e-05, 0.0]
    - [-6.603578175640167e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015323245493026398}
  stable: true
  collocation_multipliers:
  - [-0.09835454766537874, 0.23745086419820127]
  - [-0.09835454766537874, -0.23745086419820127]
  - [-1.3721801304388026e-05, 0.0]
  - [-6.603578175640167e-06, 0.0]
  arclength: 5.34240605742317
  newton_iterations: 5
- parameter: 7.555481009659892
  frequency_hz: 7.55548100966
  initial_state: [1.0839835616417755, -1.0680965342552933, 27.820734687859694, 20.456797062869242]
  metrics:
    stroke_amplitude_deg: 70.20082956279336
    mean_lift_N: 0.02094162205932349
    mean_lift_gf: 2.1354511539948393
    mean_drag_N: 0.013000883162456775
    lift_to_drag: 1.6107845749893006
    lift_coefficient: 1.4122583900946415
    aero_power_W: 0.054196294574532344
    damping_power_W: 0.0009392691138151524
    input_power_W: 0.05513045844579599
    rotation_amplitude_deg: 66.90712039449397
    alpha_midstroke_deg: 25.018937224650927
    flip_phase_deg: -13.371024447672331
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.0030522866011713917, 0.3063170877529629]
    - [0.0030522866011713917, -0.3063170877529629]
    - [0.002233949526233616, 0.0]
    - [2.664733640337709e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.260294028799884e-05}
  stable: true
  collocation_multipliers:
  - [0.0030522866011713917, 0.3063170877529629]
  - [0.0030522866011713917, -0.3063170877529629]
  - [0.002233949526233616, 0.0]
  - [2.664733640337709e-08, 0.0]
  arclength: 5.356999599936456
  newton_iterations: 5
- parameter: 7.560625295240863
  frequency_hz: 7.56062529524
  initial_state: [1.084823993590295, -1.0707483517118186, 27.932936589548977, 20.1675646053551]
  metrics:
    stroke_amplitude_deg: 70.30217973744355
    mean_lift_N: 0.02101183707195906
    mean_lift_gf: 2.142611092672733
    mean_drag_N: 0.013025874650981612
    lift_to_drag: 1.6130845440291133
    lift_coefficient: 1.4109888587375408
    aero_power_W: 0.05442857440469598
    damping_power_W: 0.0009421719069134362
    input_power_W: 0.05537840435344633
    rotation_amplitude_deg: 66.90972342329478
    alpha_midstroke_deg: 25.005086570287823
    flip_phase_deg: -13.412579281955091
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.032892912581105826, 0.27913182779658646]
    - [-0.032892912581105826, -0.27913182779658646]
    - [0.0014582453979423292, 0.0]
    - [5.018599378735627e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013828570769276104}
  stable: true
  collocation_multipliers:
  - [-0.032892912581105826, 0.27913182779658646]
  - [-0.032892912581105826, -0.27913182779658646]
  - [0.0014582453979423292, 0.0]
  - [5.018599378735627e-08, 0.0]
  arclength: 5.375971205203728
  newton_iterations: 4
- parameter: 7.566417173562151
  frequency_hz: 7.56641717356
  initial_state: [1.0852571594052862, -1.0731610347184455, 28.108176593416424, 19.778160352872273]
  metrics:
    stroke_amplitude_deg: 70.41716064445002
    mean_lift_N: 0.021106393547596358
    mean_lift_gf: 2.1522531697976737
    mean_drag_N: 0.013082733607345843
    lift_to_drag: 1.6133014843125215
    lift_coefficient: 1.410551733708283
    aero_power_W: 0.054826803358817906
    damping_power_W: 0.0009474219834639361
    input_power_W: 0.05576393290791122
    rotation_amplitude_deg: 66.92474513587403
    alpha_midstroke_deg: 24.99271278355669
    flip_phase_deg: -13.447423373523607
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.06307963195335899, 0.2725604634630442]
    - [-0.06307963195335899, -0.2725604634630442]
    - [0.00018120330257848463, 0.0]
    - [3.813495869281414e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018457152919287018}
  stable: true
  collocation_multipliers:
  - [-0.06307963195335899, 0.2725604634630442]
  - [-0.06307963195335899, -0.2725604634630442]
  - [0.00018120330257848463, 0.0]
  - [3.813495869281414e-07, 0.0]
  arclength: 5.400634292051181
  newton_iterations: 5
- parameter: 7.573488513128723
  frequency_hz: 7.57348851313
  initial_state: [1.0863443444071146, -1.0767743047683462, 28.271094544213945, 19.41143259709335]
  metrics:
    stroke_amplitude_deg: 70.5578691001642
    mean_lift_N: 0.021206018592696316
    mean_lift_gf: 2.162412097168382
    mean_drag_N: 0.01312117320145667
    lift_to_drag: 1.616167873642739
    lift_coefficient: 1.4089281759330634
    aero_power_W: 0.055168316584572406
    damping_power_W: 0.0009516639779412588
    input_power_W: 0.05612352901782431
    rotation_amplitude_deg: 66.92656349363172
    alpha_midstroke_deg: 24.97527960891758
    flip_phase_deg: -13.499213093673117
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.06553238474662224, 0.32554107463339615]
    - [0.06553238474662224, -0.32554107463339615]
    - [0.0024033028498945536, 0.0]
    - [2.077339427250561e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.322580516128498e-05}
  stable: true
  collocation_multipliers:
  - [0.06553238474662224, 0.32554107463339615]
  - [0.06553238474662224, -0.32554107463339615]
  - [0.0024033028498945536, 0.0]
  - [2.077339427250561e-08, 0.0]
  arclength: 5.43269630495287
  newton_iterations: 3
- parameter: 7.583767702201272
  frequency_hz: 7.5837677022
  initial_state: [1.0876956652078855, -1.0819161041447158, 28.538497747835226, 18.86855860229872]
  metrics:
    stroke_amplitude_deg: 70.7677851052672
    mean_lift_N: 0.0213613308632645
    mean_lift_gf: 2.1782495412056613
    mean_drag_N: 0.01319357192953802
    lift_to_drag: 1.6190710883563186
    lift_coefficient: 1.407017918017368
    aero_power_W: 0.055747818664608234
    damping_power_W: 0.0009591796173684889
    input_power_W: 0.0567120878454525
    rotation_amplitude_deg: 66.93867522368387
    alpha_midstroke_deg: 24.97984567081202
    flip_phase_deg: -13.567030333916508
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.12023620843026576, 0.31123633463027894]
    - [0.12023620843026576, -0.31123633463027894]
    - [0.0022603616788765277, 0.0]
    - [2.094493392413207e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.974389180746919e-05}
  stable: true
  collocation_multipliers:
  - [0.12023620843026576, 0.31123633463027894]
  - [0.12023620843026576, -0.31123633463027894]
  - [0.0022603616788765277, 0.0]
  - [2.094493392413207e-08, 0.0]
  arclength: 5.474376921725066
  newton_iterations: 4
- parameter: 7.596618424774166
  frequency_hz: 7.59661842477
  initial_state: [1.0890661633742287, -1.0874565595107417, 28.882190398043956, 18.224798198895805]
  metrics:
    stroke_amplitude_deg: 71.0198864823318
    mean_lift_N: 0.02155873827681968
    mean_lift_gf: 2.198379495222087
    mean_drag_N: 0.013292171731516117
    lift_to_drag: 1.6219124092192774
    lift_coefficient: 1.4051909327754248
    aero_power_W: 0.05650899455737586
    damping_power_W: 0.0009685558964404105
    input_power_W: 0.057474923680899966
    rotation_amplitude_deg: 66.95773735725537
    alpha_midstroke_deg: 24.979769733055694
    flip_phase_deg: -13.637525395915791
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.00687717119026867, 0.30778554892937543]
    - [0.00687717119026867, -0.30778554892937543]
    - [0.00016133346951757835, 0.0]
    - [3.2335301988209406e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5702938744022536e-05}
  stable: true
  collocation_multipliers:
  - [0.00687717119026867, 0.30778554892937543]
  - [0.00687717119026867, -0.30778554892937543]
  - [0.00016133346951757835, 0.0]
  - [3.2335301988209406e-07, 0.0]
  arclength: 5.528561723528922
  newton_iterations: 4
- parameter: 7.613794450222186
  frequency_hz: 7.61379445022
  initial_state: [1.091229700830873, -1.0945730376024265, 29.323478027242512, 17.73482598838578]
  metrics:
    stroke_amplitude_deg: 71.36092723585374
    mean_lift_N: 0.0218211682061161
    mean_lift_gf: 2.225139900589508
    mean_drag_N: 0.013415223908967447
    lift_to_drag: 1.6265973907099436
    lift_coefficient: 1.4023851467489274
    aero_power_W: 0.05747798634917878
    damping_power_W: 0.0009798009213767404
    input_power_W: 0.058457574507851606
    rotation_amplitude_deg: 66.9834044648551
    alpha_midstroke_deg: 24.99213230071733
    flip_phase_deg: -13.703056193316236
    flip_duration: 0.15225
    floquet_multipliers:
    - [-0.0713507964109005, 0.21237906771571216]
    - [-0.0713507964109005, -0.21237906771571216]
    - [0.00023330397006837266, 0.0]
    - [3.977399850864163e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6396088223515274e-06}
  stable: true
  collocation_multipliers:
  - [-0.0713507964109005, 0.21237906771571216]
  - [-0.0713507964109005, -0.21237906771571216]
  - [0.00023330397006837266, 0.0]
  - [3.977399850864163e-07, 0.0]
  arclength: 5.599001965873934
  newton_iterations: 4
- parameter: 7.629616781083292
  frequency_hz: 7.62961678108
  initial_state: [1.092303663500763, -1.0949920006907685, 29.696302001376765, 17.835510348516607]
  metrics:
    stroke_amplitude_deg: 71.6035523518356
    mean_lift_N: 0.02205532713489367
    mean_lift_gf: 2.2490174661983113
    mean_drag_N: 0.013538945370633916
    lift_to_drag: 1.6290284457999111
    lift_coefficient: 1.4020112151244921
    aero_power_W: 0.05834215933819216
    damping_power_W: 0.0009851042010963573
    input_power_W: 0.05932655563766157
    rotation_amplitude_deg: 66.9911734803399
    alpha_midstroke_deg: 24.950705601960202
    flip_phase_deg: -13.67045178311535
    flip_duration: 0.1525
    floquet_multipliers:
    - [-0.0964525748541488, 0.3392464281175983]
    - [-0.0964525748541488, -0.3392464281175983]
    - [0.04787437844121879, 0.0]
    - [7.26139934047536e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1932289332079561e-05}
  stable: true
  collocation_multipliers:
  - [-0.0964525748541488, 0.3392464281175983]
  - [-0.0964525748541488, -0.3392464281175983]
  - [0.04787437844121879, 0.0]
  - [7.26139934047536e-10, 0.0]
  arclength: 5.644788123398191
  newton_iterations: 5
- parameter: 7.646020385950157
  frequency_hz: 7.64602038595
  initial_state: [1.0924889667281585, -1.089075848517469, 30.038683486824585, 17.74813045813949]
  metrics:
    stroke_amplitude_deg: 71.78330010020629
    mean_lift_N: 0.022283539367613847
    mean_lift_gf: 2.272288637568777
    mean_drag_N: 0.013670000795908549
    lift_to_drag: 1.6301051989904305
    lift_coefficient: 1.4033920103162634
    aero_power_W: 0.059195088398121654
    damping_power_W: 0.0009864099978796259
    input_power_W: 0.06018031368385339
    rotation_amplitude_deg: 66.99871735411853
    alpha_midstroke_deg: 24.98351677319504
    flip_phase_deg: -13.608005270402737
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.08243856261282193, 0.1770598109792098]
    - [-0.08243856261282193, -0.1770598109792098]
    - [0.002189845917540583, 0.0]
    - [4.9038077683070087e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.968604142067742e-05}
  stable: true
  collocation_multipliers:
  - [-0.08243856261282193, 0.1770598109792098]
  - [-0.08243856261282193, -0.1770598109792098]
  - [0.002189845917540583, 0.0]
  - [4.9038077683070087e-08, 0.0]
  arclength: 5.704310128179727
  newton_iterations: 6
- parameter: 7.659341031519988
  frequency_hz: 7.65934103152
  initial_state: [1.092875852311941, -1.0879765886949133, 30.343813148820317, 17.08561091608862]
  metrics:
    stroke_amplitude_deg: 71.9655161198378
    mean_lift_N: 0.0224736561635626
    mean_lift_gf: 2.2916751554876127
    mean_drag_N: 0.013771261313114694
    lift_to_drag: 1.6319243134367374
    lift_coefficient: 1.4033131687872684
    aero_power_W: 0.05992936875088546
    damping_power_W: 0.0009907721899185386
    input_power_W: 0.06092094496165515
    rotation_amplitude_deg: 67.00632974720172
    alpha_midstroke_deg: 24.94752739925085
    flip_phase_deg: -13.635868355111183
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.07672535483022722, 0.1848262578992009]
    - [-0.07672535483022722, -0.1848262578992009]
    - [9.677445800040968e-05, 0.0]
    - [1.0238850093700617e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3197773797745007e-05}
  stable: true
  collocation_multipliers:
  - [-0.07672535483022722, 0.1848262578992009]
  - [-0.07672535483022722, -0.1848262578992009]
  - [9.677445800040968e-05, 0.0]
  - [1.0238850093700617e-06, 0.0]
  arclength: 5.763832132961262
  newton_iterations: 5
- parameter: 7.675363123463588
  frequency_hz: 7.67536312346
  initial_state: [1.0934739361731542, -1.0889824479146777, 30.746665407219883, 16.050548485529372]
  metrics:
    stroke_amplitude_deg: 72.21646619997853
    mean_lift_N: 0.022713944179483126
    mean_lift_gf: 2.316177714049459
    mean_drag_N: 0.013900180413019528
    lift_to_drag: 1.6340754943157596
    lift_coefficient: 1.4026031072939737
    aero_power_W: 0.06089271365620781
    damping_power_W: 0.000999098679819114
    input_power_W: 0.06188310075434838
    rotation_amplitude_deg: 67.02698331984004
    alpha_midstroke_deg: 24.925514687510443
    flip_phase_deg: -13.705489585856899
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.061747710043489404, 0.22347139617407577]
    - [-0.061747710043489404, -0.22347139617407577]
    - [2.321333736239167e-05, 0.0]
    - [3.0029516142419028e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001407748088307346}
  stable: true
  collocation_multipliers:
  - [-0.061747710043489404, 0.22347139617407577]
  - [-0.061747710043489404, -0.22347139617407577]
  - [2.321333736239167e-05, 0.0]
  - [3.0029516142419028e-06, 0.0]
  arclength: 5.841210739177258
  newton_iterations: 5
- parameter: 7.694900141125687
  frequency_hz: 7.69490014113
  initial_state: [1.0946088658163518, -1.0924495772515324, 31.238717756155843, 14.656885599719264]
  metrics:
    stroke_amplitude_deg: 72.5480633939572
    mean_lift_N: 0.023008313109130808
    mean_lift_gf: 2.346194991065329
    mean_drag_N: 0.01404539234518668
    lift_to_drag: 1.6381395794198443
    lift_coefficient: 1.4006825749080998
    aero_power_W: 0.06205060289076128
    damping_power_W: 0.0010103370830575917
    input_power_W: 0.06305480911954212
    rotation_amplitude_deg: 67.04772370461873
    alpha_midstroke_deg: 24.97288314780886
    flip_phase_deg: -13.822462372410444
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.11586824466881424, 0.17861845399411747]
    - [-0.11586824466881424, -0.17861845399411747]
    - [0.001775623624298353, 0.0]
    - [4.3823152559415614e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.723055802347156e-05}
  stable: true
  collocation_multipliers:
  - [-0.11586824466881424, 0.17861845399411747]
  - [-0.11586824466881424, -0.17861845399411747]
  - [0.001775623624298353, 0.0]
  - [4.3823152559415614e-08, 0.0]
  arclength: 5.941802927258053
  newton_iterations: 5
- parameter: 7.711815220392495
  frequency_hz: 7.71181522039
  initial_state: [1.095563241326738, -1.0966972097232153, 31.689602457862453, 13.483898774190566]
  metrics:
    stroke_amplitude_deg: 72.85087687371545
    mean_lift_N: 0.02327213975754857
    mean_lift_gf: 2.373097822146051
    mean_drag_N: 0.014177750173770196
    lift_to_drag: 1.641455059675379
    lift_coefficient: 1.3988337119107312
    aero_power_W: 0.06311179469942245
    damping_power_W: 0.0010216312851037985
    input_power_W: 0.06412139691925073
    rotation_amplitude_deg: 67.07203967818711
    alpha_midstroke_deg: 24.943331918415065
    flip_phase_deg: -13.92769940069854
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.04187159885594943, 0.2531901261547753]
    - [-0.04187159885594943, -0.2531901261547753]
    - [0.0005148027623670089, 0.0]
    - [9.307580901313363e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018759830342854192}
  stable: true
  collocation_multipliers:
  - [-0.04187159885594943, 0.2531901261547753]
  - [-0.04187159885594943, -0.2531901261547753]
  - [0.0005148027623670089, 0.0]
  - [9.307580901313363e-08, 0.0]
  arclength: 6.007187849510569
  newton_iterations: 9
- parameter: 7.719213234179439
  frequency_hz: 7.71921323418
  initial_state: [1.0962421679676595, -1.0990942745097785, 31.87417046925737, 12.951581384552364]
  metrics:
    stroke_amplitude_deg: 72.98984724000962
    mean_lift_N: 0.023384550115063987
    mean_lift_gf: 2.3845604885525624
    mean_drag_N: 0.014225955124446157
    lift_to_drag: 1.6437947336751768
    lift_coefficient: 1.39756045963655
    aero_power_W: 0.06353628780822299
    damping_power_W: 0.0010262454594550641
    input_power_W: 0.06456062615636929
    rotation_amplitude_deg: 67.07798444327047
    alpha_midstroke_deg: 24.96145386283911
    flip_phase_deg: -13.981767429551834
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.164604434784704, 0.31868418233369633]
    - [0.164604434784704, -0.31868418233369633]
    - [0.006278957431675708, 0.0]
    - [3.968274343048742e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9539851490007307e-05}
  stable: true
  collocation_multipliers:
  - [0.164604434784704, 0.31868418233369633]
  - [0.164604434784704, -0.31868418233369633]
  - [0.006278957431675708, 0.0]
  - [3.968274343048742e-09, 0.0]
  arclength: 6.046418802862078
  newton_iterations: 4
- parameter: 7.729193720722839
  frequency_hz: 7.72919372072
  initial_state: [1.0968167275871268, -1.1022295144188852, 32.15483545717406, 12.265051010639723]
  metrics:
    stroke_amplitude_deg: 73.17937829163183
    mean_lift_N: 0.023546010238630247
    mean_lift_gf: 2.401024839127556
    mean_drag_N: 0.014307573752060586
    lift_to_drag: 1.6457025241780867
    lift_coefficient: 1.396317187482507
    aero_power_W: 0.06419853066913739
    damping_power_W: 0.0010338389613791204
    input_power_W: 0.06522249558431749
    rotation_amplitude_deg: 67.09187327229772
    alpha_midstroke_deg: 24.925277470052997
    flip_phase_deg: -14.045968991196919
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.10303701408143871, 0.2909022520104548]
    - [0.10303701408143871, -0.2909022520104548]
    - [0.009923298697977916, 0.0]
    - [3.177295072407924e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001513901930700432}
  stable: true
  collocation_multipliers:
  - [0.10303701408143871, 0.2909022520104548]
  - [0.10303701408143871, -0.2909022520104548]
  - [0.009923298697977916, 0.0]
  - [3.177295072407924e-09, 0.0]
  arclength: 6.097419042219041
  newton_iterations: 4
- parameter: 7.744270450881636
  frequency_hz: 7.74427045088
  initial_state: [1.0980826922720985, -1.1076421084060926, 32.55344057337532, 11.29804021420196]
  metrics:
    stroke_amplitude_deg: 73.47140556352335
    mean_lift_N: 0.023783806312721766
    mean_lift_gf: 2.425273290340918
    mean_drag_N: 0.014413803906241756
    lift_to_drag: 1.6500714500786584
    lift_coefficient: 1.393786364274957
    aero_power_W: 0.06512144972603165
    damping_power_W: 0.0010441954041471588
    input_power_W: 0.06616766594580861
    rotation_amplitude_deg: 67.10834345055427
    alpha_midstroke_deg: 24.94118207990924
    flip_phase_deg: -14.145858769504258
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.07135855857966994, 0.3130421755357821]
    - [0.07135855857966994, -0.3130421755357821]
    - [0.001356732067508349, 0.0]
    - [1.95316970821205e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.054083291164214e-05}
  stable: true
  collocation_multipliers:
  - [0.07135855857966994, 0.3130421755357821]
  - [0.07135855857966994, -0.3130421755357821]
  - [0.001356732067508349, 0.0]
  - [1.95316970821205e-08, 0.0]
  arclength: 6.163719353383093
  newton_iterations: 5
- parameter: 7.760780004938344
  frequency_hz: 7.76078000494
  initial_state: [1.099158429614907, -1.1132552290015927, 33.01248145484652, 10.387125429216693]
  metrics:
    stroke_amplitude_deg: 73.78958155954432
    mean_lift_N: 0.02405253828698496
    mean_lift_gf: 2.4526763254510926
    mean_drag_N: 0.014542870895326616
    lift_to_drag: 1.653905783810148
    lift_coefficient: 1.3914661485112563
    aero_power_W: 0.06620113175742176
    damping_power_W: 0.0010562148606770069
    input_power_W: 0.06725634863403654
    rotation_amplitude_deg: 67.13433595798206
    alpha_midstroke_deg: 24.948781621295392
    flip_phase_deg: -14.236504559083103
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [-0.05787893353770478, 0.24895043157703312]
    - [-0.05787893353770478, -0.24895043157703312]
    - [-4.384828761931873e-06, 4.835942770187406e-06]
    - [-4.384828761931873e-06, -4.835942770187406e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4838510898929934e-05}
  stable: true
  collocation_multipliers:
  - [-0.05787893353770478, 0.24895043157703312]
  - [-0.05787893353770478, -0.24895043157703312]
  - [-4.384828761931873e-06, 4.835942770187406e-06]
  - [-4.384828761931873e-06, -4.835942770187406e-06]
  arclength: 6.24990975789636
  newton_iterations: 5
- parameter: 7.785913804324577
  frequency_hz: 7.78591380432
  initial_state: [1.1004402701082712, -1.119414920781811, 33.69346133524412, 9.971379704410765]
  metrics:
    stroke_amplitude_deg: 74.23833978387766
    mean_lift_N: 0.024461776776728415
    mean_lift_gf: 2.4944070377476932
    mean_drag_N: 0.014745809054856479
    lift_to_drag: 1.6588968896672385
    lift_coefficient: 1.3890724084872783
    aero_power_W: 0.06781895985073401
    damping_power_W: 0.0010707933367982468
    input_power_W: 0.06888714314880917
    rotation_amplitude_deg: 67.15597795059301
    alpha_midstroke_deg: 24.934458632859602
    flip_phase_deg: -14.285697121993607
    flip_duration: 0.148
    floquet_multipliers:
    - [-0.033485857955998274, 0.2049967324050132]
    - [-0.033485857955998274, -0.2049967324050132]
    - [9.60596715322981e-05, 0.0]
    - [5.857909635370169e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.78886190336936e-05}
  stable: true
  collocation_multipliers:
  - [-0.033485857955998274, 0.2049967324050132]
  - [-0.033485857955998274, -0.2049967324050132]
  - [9.60596715322981e-05, 0.0]
  - [5.857909635370169e-07, 0.0]
  arclength: 6.361957283763607
  newton_iterations: 5
- parameter: 7.797401398436236
  frequency_hz: 7.79740139844
  initial_state: [1.1004660488607574, -1.116999012401139, 33.94902228131005, 10.741920090530561]
  metrics:
    stroke_amplitude_deg: 74.3707820961954
    mean_lift_N: 0.024634096992419877
    mean_lift_gf: 2.5119788095241367
    mean_drag_N: 0.014838478336719469
    lift_to_drag: 1.66014981006914
    lift_coefficient: 1.3897757763851075
    aero_power_W: 0.06845228497685085
    damping_power_W: 0.0010712526954701949
    input_power_W: 0.06952819975117443
    rotation_amplitude_deg: 67.16059974435264
    alpha_midstroke_deg: 24.89289858061144
    flip_phase_deg: -14.21366836145632
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [-0.05875894075080311, 0.2350537989114596]
    - [-0.05875894075080311, -0.2350537989114596]
    - [0.019497751638196805, 0.0]
    - [2.0866774057217478e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.705306436905315e-05}
  stable: true
  collocation_multipliers:
  - [-0.05875894075080311, 0.2350537989114596]
  - [-0.05875894075080311, -0.2350537989114596]
  - [0.019497751638196805, 0.0]
  - [2.0866774057217478e-09, 0.0]
  arclength: 6.398372729670462
  newton_iterations: 4
- parameter: 7.806261830496565
  frequency_hz: 7.8062618305
  initial_state: [1.1001418707159016, -1.1158285673598516, 34.18615717211521, 10.72847180415357]
  metrics:
    stroke_amplitude_deg: 74.48789553956443
    mean_lift_N: 0.024775980720135676
    mean_lift_gf: 2.5264469232750915
    mean_drag_N: 0.01492236962480826
    lift_to_drag: 1.6603248239439068
    lift_coefficient: 1.3902272232941988
    aero_power_W: 0.069051802083445
    damping_power_W: 0.00107476995629222
    input_power_W: 0.07011572526622187
    rotation_amplitude_deg: 67.17470006062973
    alpha_midstroke_deg: 24.904693979738838
    flip_phase_deg: -14.204458070923407
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.0012159833223759284, 0.24320357477051469]
    - [0.0012159833223759284, -0.24320357477051469]
    - [0.0034565956027414746, 0.0]
    - [1.1128555502909054e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015469815756971277}
  stable: true
  collocation_multipliers:
  - [0.0012159833223759284, 0.24320357477051469]
  - [0.0012159833223759284, -0.24320357477051469]
  - [0.0034565956027414746, 0.0]
  - [1.1128555502909054e-08, 0.0]
  arclength: 6.445712809349374
  newton_iterations: 5
- parameter: 7.819987476327691
  frequency_hz: 7.81998747633
  initial_state: [1.1000777918946887, -1.1129039969297227, 34.502194623698706, 10.512011639349677]
  metrics:
    stroke_amplitude_deg: 74.6603215680354
    mean_lift_N: 0.024979896246671456
    mean_lift_gf: 2.547240520123738
    mean_drag_N: 0.015027159635931932
    lift_to_drag: 1.6623165556144894
    lift_coefficient: 1.390309127711103
    aero_power_W: 0.06984347770825848
    damping_power_W: 0.0010776587316361811
    input_power_W: 0.07092265749865523
    rotation_amplitude_deg: 67.17445641699057
    alpha_midstroke_deg: 24.895614265177183
    flip_phase_deg: -14.207775741613892
    flip_duration: 0.1505
    floquet_multipliers:
    - [-0.05709905491028834, 0.24556928994762317]
    - [-0.05709905491028834, -0.24556928994762317]
    - [0.0001988388606859287, 0.0]
    - [1.7328199295830097e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1446725407819592e-05}
  stable: true
  collocation_multipliers:
  - [-0.05709905491028834, 0.24556928994762317]
  - [-0.05709905491028834, -0.24556928994762317]
  - [0.0001988388606859287, 0.0]
  - [1.7328199295830097e-07, 0.0]
  arclength: 6.507254912931959
  newton_iterations: 5
- parameter: 7.834390950629162
  frequency_hz: 7.83439095063
  initial_state: [1.1001706670052638, -1.1121550047618147, 34.86300941948902, 9.765648393583554]
  metrics:
    stroke_amplitude_deg: 74.87499562015086
    mean_lift_N: 0.025202659562646966
    mean_lift_gf: 2.5699560566194335
    mean_drag_N: 0.01513741778744172
    lift_to_drag: 1.6649246203375292
    lift_coefficient: 1.3895521306885974
    aero_power_W: 0.07074238232582652
    damping_power_W: 0.0010840044493588322
    input_power_W: 0.07183447641485215
    rotation_amplitude_deg: 67.19134411994067
    alpha_midstroke_deg: 24.907182825884895
    flip_phase_deg: -14.262925221778962
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.13922427204834753, 0.3019654472801291]
    - [0.13922427204834753, -0.3019654472801291]
    - [0.003310928155384911, 0.0]
    - [5.737627166135528e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011261500146630428}
  stable: true
  collocation_multipliers:
  - [0.13922427204834753, 0.3019654472801291]
  - [0.13922427204834753, -0.3019654472801291]
  - [0.003310928155384911, 0.0]
  - [5.737627166135528e-09, 0.0]
  arclength: 6.58725964758932
  newton_iterations: 4
- parameter: 7.8520099686532285
  frequency_hz: 7.85200996865
  initial_state: [1.0999896515138505, -1.1133195879203586, 35.35647948704707, 8.74768526261872]
  metrics:
    stroke_amplitude_deg: 75.16126047477027
    mean_lift_N: 0.02549128766341113
    mean_lift_gf: 2.599387932006458
    mean_drag_N: 0.015289623259576505
    lift_to_drag: 1.6672279774745211
    lift_coefficient: 1.3885277097157782
    aero_power_W: 0.07197665515971097
    damping_power_W: 0.0010950999735279345
    input_power_W: 0.07306407854605194
    rotation_amplitude_deg: 67.21206981360874
    alpha_midstroke_deg: 24.90161111783595
    flip_phase_deg: -14.34627752067387
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.17318843889793128, 0.2822205015137914]
    - [0.17318843889793128, -0.2822205015137914]
    - [0.033964664779503884, 0.0]
    - [5.36530574369432e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010506650244167281}
  stable: true
  collocation_multipliers:
  - [0.17318843889793128, 0.2822205015137914]
  - [0.17318843889793128, -0.2822205015137914]
  - [0.033964664779503884, 0.0]
  - [5.36530574369432e-10, 0.0]
  arclength: 6.69126580264389
  newton_iterations: 8
- parameter: 7.858123378266888
  frequency_hz: 7.85812337827
  initial_state: [1.1002442280299751, -1.1138584181324032, 35.50433635586899, 8.31929625554113]
  metrics:
    stroke_amplitude_deg: 75.2624198535567
    mean_lift_N: 0.025584745560608566
    mean_lift_gf: 2.6089179853067628
    mean_drag_N: 0.015328429110363518
    lift_to_drag: 1.6691042099878828
    lift_coefficient: 1.387712919094499
    aero_power_W: 0.0723370301173881
    damping_power_W: 0.001097982142338942
    input_power_W: 0.07344129599296778
    rotation_amplitude_deg: 67.21557338688693
    alpha_midstroke_deg: 24.880555847812026
    flip_phase_deg: -14.384442059710567
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.10746322776689816, 0.28666165215989786]
    - [0.10746322776689816, -0.28666165215989786]
    - [0.006634964025397922, 0.0]
    - [3.0855552448848085e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.556130656170503e-05}
  stable: true
  collocation_multipliers:
  - [0.10746322776689816, 0.28666165215989786]
  - [0.10746322776689816, -0.28666165215989786]
  - [0.006634964025397922, 0.0]
  - [3.0855552448848085e-09, 0.0]
  arclength: 6.706866725902075
  newton_iterations: 5
- parameter: 7.859603013000442
  frequency_hz: 7.859603013
  initial_state: [1.1000292711849216, -1.1140848747048953, 35.56993717311192, 8.216864194186996]
  metrics:
    stroke_amplitude_deg: 75.29238643668168
    mean_lift_N: 0.02561668463610769
    mean_lift_gf: 2.612174864618161
    mean_drag_N: 0.0153532584552437
    lift_to_drag: 1.668485208581808
    lift_coefficient: 1.3878168203356036
    aero_power_W: 0.07251038521179856
    damping_power_W: 0.0011002567573987826
    input_power_W: 0.07359890051756757
    rotation_amplitude_deg: 67.22476754192688
    alpha_midstroke_deg: 24.86229788128649
    flip_phase_deg: -14.391341888141886
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.21409748622595998, 0.28046010658200016]
    - [0.21409748622595998, -0.28046010658200016]
    - [0.011051593090223966, 0.0]
    - [1.381631732890308e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015953297599838982}
  stable: true
  collocation_multipliers:
  - [0.21409748622595998, 0.28046010658200016]
  - [0.21409748622595998, -0.28046010658200016]
  - [0.011051593090223966, 0.0]
  - [1.381631732890308e-09, 0.0]
  arclength: 6.727147926137716
  newton_iterations: 3
- parameter: 7.8601073099274
  frequency_hz: 7.86010730993
  initial_state: [1.099953114268719, -1.114149716408949, 35.59045247362433, 8.192531673603188]
  metrics:
    stroke_amplitude_deg: 75.30130189631278
    mean_lift_N: 0.02562688128657844
    mean_lift_gf: 2.6132146335984703
    mean_drag_N: 0.015360980680920205
    lift_to_drag: 1.6683102348022256
    lift_coefficient: 1.3878623935447536
    aero_power_W: 0.07256417109252718
    damping_power_W: 0.001100903591449454
    input_power_W: 0.07364817778087877
    rotation_amplitude_deg: 67.22585118441992
    alpha_midstroke_deg: 24.879368804455787
    flip_phase_deg: -14.392978368061703
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.1018425788200088, 0.28484834749764787]
    - [0.1018425788200088, -0.28484834749764787]
    - [0.007860213796575095, 0.0]
    - [2.6758604942604386e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022942730705612194}
  stable: true
  collocation_multipliers:
  - [0.1018425788200088, 0.28484834749764787]
  - [0.1018425788200088, -0.28484834749764787]
  - [0.007860213796575095, 0.0]
  - [2.6758604942604386e-09, 0.0]
  arclength: 6.7337393162143
  newton_iterations: 3
- parameter: 7.86458317265026
  frequency_hz: 7.86458317265
  initial_state: [1.1004053528836513, -1.1147079968729303, 35.6797817589123, 7.8324210757289805]
  metrics:
    stroke_amplitude_deg: 75.37683601690898
    mean_lift_N: 0.025690126405207805
    mean_lift_gf: 2.619663840884278
    mean_drag_N: 0.015378340366369841
    lift_to_drag: 1.6705395896548314
    lift_coefficient: 1.386920557155318
    aero_power_W: 0.0727724818813327
    damping_power_W: 0.0011022605155220136
    input_power_W: 0.0738831986581642
    rotation_amplitude_deg: 67.22663416756404
    alpha_midstroke_deg: 24.87616323448371
    flip_phase_deg: -14.427033283114445
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [-0.10555348650799076, 0.20600327077431718]
    - [-0.10555348650799076, -0.20600327077431718]
    - [0.004658226162975374, 0.0]
    - [7.77666246349754e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011445445599358275}
  stable: true
  collocation_multipliers:
  - [-0.10555348650799076, 0.20600327077431718]
  - [-0.10555348650799076, -0.20600327077431718]
  - [0.004658226162975374, 0.0]
  - [7.77666246349754e-09, 0.0]
  arclength: 6.742308123313858
  newton_iterations: 5
- parameter: 7.8655623378132775
  frequency_hz: 7.86556233781
  initial_state: [1.1004927628588903, -1.1148680146090566, 35.70139598202313, 7.7476498752323675]
  metrics:
    stroke_amplitude_deg: 75.39416619470816
    mean_lift_N: 0.02570464820068983
    mean_lift_gf: 2.621144651913735
    mean_drag_N: 0.015382916436189806
    lift_to_drag: 1.6709866628552401
    lift_coefficient: 1.3867213296493617
    aero_power_W: 0.07282372637752503
    damping_power_W: 0.0011026875543688564
    input_power_W: 0.07393916579296683
    rotation_amplitude_deg: 67.22616672289257
    alpha_midstroke_deg: 24.86554195249736
    flip_phase_deg: -14.4348454132331
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.011150728252448243, 0.2522410465424115]
    - [0.011150728252448243, -0.2522410465424115]
    - [0.004278594931282262, 0.0]
    - [6.784724985945019e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017246422699238}
  stable: true
  collocation_multipliers:
  - [0.011150728252448243, 0.2522410465424115]
  - [0.011150728252448243, -0.2522410465424115]
  - [0.004278594931282262, 0.0]
  - [6.784724985945019e-09, 0.0]
  arclength: 6.747877847928571
  newton_iterations: 3
- parameter: 7.866580957486145
  frequency_hz: 7.86658095749
  initial_state: [1.100372376794939, -1.1149391686435937, 35.73684859915556, 7.722210040821143]
  metrics:
    stroke_amplitude_deg: 75.4097822887141
    mean_lift_N: 0.025723241919484323
    mean_lift_gf: 2.6230406835651645
    mean_drag_N: 0.015395547026372643
    lift_to_drag: 1.6708235099032396
    lift_coefficient: 1.3867905271392897
    aero_power_W: 0.07291543206581493
    damping_power_W: 0.001103582116424803
    input_power_W: 0.0740256705017314
    rotation_amplitude_deg: 67.22689930697838
    alpha_midstroke_deg: 24.894403642535934
    flip_phase_deg: -14.436544039837253
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.23029353058501847, 0.25999294589913063]
    - [0.23029353058501847, -0.25999294589913063]
    - [0.02687195629718545, 0.0]
    - [5.415165885980354e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.99190705947116e-05}
  stable: true
  collocation_multipliers:
  - [0.23029353058501847, 0.25999294589913063]
  - [0.23029353058501847, -0.25999294589913063]
  - [0.02687195629718545, 0.0]
  - [5.415165885980354e-10, 0.0]
  arclength: 6.755118489927698
  newton_iterations: 4
- parameter: 7.8671261627784155
  frequency_hz: 7.86712616278
  initial_state: [1.1002380026586538, -1.1149843038882348, 35.76179519022965, 7.710079097643225]
  metrics:
    stroke_amplitude_deg: 75.4186325730309
    mean_lift_N: 0.02573492900860621
    mean_lift_gf: 2.624232434991175
    mean_drag_N: 0.01540515581171661
    lift_to_drag: 1.6705400012269362
    lift_coefficient: 1.386902746520285
    aero_power_W: 0.07298124771914698
    damping_power_W: 0.00110433597433524
    input_power_W: 0.07408501198602879
    rotation_amplitude_deg: 67.23025679229768
    alpha_midstroke_deg: 24.863096064965053
    flip_phase_deg: -14.43688809007312
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.19920521976301686, 0.2771036090922765]
    - [0.19920521976301686, -0.2771036090922765]
    - [0.014527419045791865, 0.0]
    - [1.1191283015295197e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.716911128156723e-06}
  stable: true
  collocation_multipliers:
  - [0.19920521976301686, 0.2771036090922765]
  - [0.19920521976301686, -0.2771036090922765]
  - [0.014527419045791865, 0.0]
  - [1.1191283015295197e-09, 0.0]
  arclength: 6.764531324526563
  newton_iterations: 3
- parameter: 7.868249208843426
  frequency_hz: 7.86824920884
  initial_state: [1.1001142169476135, -1.115120945604306, 35.803536577432844, 7.650686310243853]
  metrics:
    stroke_amplitude_deg: 75.43834696283804
    mean_lift_N: 0.025756480218162424
    mean_lift_gf: 2.626430046770551
    mean_drag_N: 0.015420005013348384
    lift_to_drag: 1.670328913373649
    lift_coefficient: 1.386942781607786
    aero_power_W: 0.07308944151016535
    damping_power_W: 0.0011055615740068908
    input_power_W: 0.07418648908108977
    rotation_amplitude_deg: 67.23374014701086
    alpha_midstroke_deg: 24.892037138334555
    flip_phase_deg: -14.441320102778004
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.07523960360268203, 0.28299350038554955]
    - [0.07523960360268203, -0.28299350038554955]
    - [0.003476983782585824, 0.0]
    - [6.019698385584453e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011476487414253937}
  stable: true
  collocation_multipliers:
  - [0.07523960360268203, 0.28299350038554955]
  - [0.07523960360268203, -0.28299350038554955]
  - [0.003476983782585824, 0.0]
  - [6.019698385584453e-09, 0.0]
  arclength: 6.776768009505087
  newton_iterations: 3
- parameter: 7.872102616818268
  frequency_hz: 7.87210261682
  initial_state: [1.1003912877305075, -1.1157171902830416, 35.89158759735166, 7.354783897018898]
  metrics:
    stroke_amplitude_deg: 75.5051842215123
    mean_lift_N: 0.02581433800366641
    mean_lift_gf: 2.6323298989630923
    mean_drag_N: 0.015440308916702342
    lift_to_drag: 1.671879632909553
    lift_coefficient: 1.3862403213953702
    aero_power_W: 0.07329976576305824
    damping_power_W: 0.0011072502596944092
    input_power_W: 0.07441353350317267
    rotation_amplitude_deg: 67.23370337044574
    alpha_midstroke_deg: 24.86012409362239
    flip_phase_deg: -14.469022622748934
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [-0.07294617913888601, 0.20388574872970047]
    - [-0.07294617913888601, -0.20388574872970047]
    - [0.0012556975535280908, 0.0]
    - [3.172340691622938e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.758461147047487e-05}
  stable: true
  collocation_multipliers:
  - [-0.07294617913888601, 0.20388574872970047]
  - [-0.07294617913888601, -0.20388574872970047]
  - [0.0012556975535280908, 0.0]
  - [3.172340691622938e-08, 0.0]
  arclength: 6.792675699977169
  newton_iterations: 4
- parameter: 7.8751210153121445
  frequency_hz: 7.87512101531
  initial_state: [1.1004363449590442, -1.116388472621619, 35.98803022582862, 7.063845233062377]
  metrics:
    stroke_amplitude_deg: 75.56714926111952
    mean_lift_N: 0.025868548016331223
    mean_lift_gf: 2.637857781845097
    mean_drag_N: 0.015468967950788266
    lift_to_drag: 1.6722866126962928
    lift_coefficient: 1.3858112211327402
    aero_power_W: 0.07354336103302876
    damping_power_W: 0.0011102218693842157
    input_power_W: 0.07465342076803189
    rotation_amplitude_deg: 67.23927479473926
    alpha_midstroke_deg: 24.8594308110408
    flip_phase_deg: -14.493750374824103
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.15572249451926015, 0.30074957353504933]
    - [0.15572249451926015, -0.30074957353504933]
    - [0.002849856992134318, 0.0]
    - [5.719521159415242e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.171827887098e-06}
  stable: true
  collocation_multipliers:
  - [0.15572249451926015, 0.30074957353504933]
  - [0.15572249451926015, -0.30074957353504933]
  - [0.002849856992134318, 0.0]
  - [5.719521159415242e-09, 0.0]
  arclength: 6.8133556975908744
  newton_iterations: 5
- parameter: 7.881501983460629
  frequency_hz: 7.88150198346
  initial_state: [1.1007996197895662, -1.1176438228162249, 36.14721610769992, 6.580859919985397]
  metrics:
    stroke_amplitude_deg: 75.68209990548097
    mean_lift_N: 0.025968997166121204
    mean_lift_gf: 2.6481007445071665
    mean_drag_N: 0.015508708881554959
    lift_to_drag: 1.674478344035913
    lift_coefficient: 1.3847246535901085
    aero_power_W: 0.0739300459406943
    damping_power_W: 0.001113859596976454
    input_power_W: 0.07505913727494683
    rotation_amplitude_deg: 67.24767915440249
    alpha_midstroke_deg: 24.8893772164752
    flip_phase_deg: -14.538703861135813
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.10036750005587464, 0.268383257492907]
    - [0.10036750005587464, -0.268383257492907]
    - [0.012034314326799658, 0.0]
    - [1.7842741867745814e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020292982079288068}
  stable: true
  collocation_multipliers:
  - [0.10036750005587464, 0.268383257492907]
  - [0.10036750005587464, -0.268383257492907]
  - [0.012034314326799658, 0.0]
  - [1.7842741867745814e-09, 0.0]
  arclength: 6.840239694488693
  newton_iterations: 5
- parameter: 7.8843502405341725
  frequency_hz: 7.88435024053
  initial_state: [1.1002942045215427, -1.1176529949477692, 36.25403593091258, 6.529535447540404]
  metrics:
    stroke_amplitude_deg: 75.72322853821866
    mean_lift_N: 0.026023085227492512
    mean_lift_gf: 2.6536161918180534
    mean_drag_N: 0.015548495425062559
    lift_to_drag: 1.6736722439102374
    lift_coefficient: 1.3851005251357682
    aero_power_W: 0.07421150698035592
    damping_power_W: 0.0011166512870588125
    input_power_W: 0.07531952613384493
    rotation_amplitude_deg: 67.25330465219474
    alpha_midstroke_deg: 24.879235937717397
    flip_phase_deg: -14.541008413109731
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.026855759084300587, 0.2695466253094511]
    - [0.026855759084300587, -0.2695466253094511]
    - [0.0008920680130812695, 0.0]
    - [2.7066737495681483e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011460684915167936}
  stable: true
  collocation_multipliers:
  - [0.026855759084300587, 0.2695466253094511]
  - [0.026855759084300587, -0.2695466253094511]
  - [0.0008920680130812695, 0.0]
  - [2.7066737495681483e-08, 0.0]
  arclength: 6.875188890455856
  newton_iterations: 4
- parameter: 7.891299684827422
  frequency_hz: 7.89129968483
  initial_state: [1.1004835940871234, -1.1191178576850171, 36.4507130335491, 5.995205246707796]
  metrics:
    stroke_amplitude_deg: 75.85396214493969
    mean_lift_N: 0.02613984600684323
    mean_lift_gf: 2.6655224777924396
    mean_drag_N: 0.01560255642353298
    lift_to_drag: 1.6753566080630926
    lift_coefficient: 1.3840825118573143
    aero_power_W: 0.0746993317211877
    damping_power_W: 0.0011217510772974764
    input_power_W: 0.07581523746348018
    rotation_amplitude_deg: 67.25952152032411
    alpha_midstroke_deg: 24.876101378007075
    flip_phase_deg: -14.58884517283261
    flip_duration: 0.148
    floquet_multipliers:
    - [0.19206509792095944, 0.24931538665536193]
    - [0.19206509792095944, -0.24931538665536193]
    - [0.02674654973253658, 0.0]
    - [6.582695958504573e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.709973879346113e-05}
  stable: true
  collocation_multipliers:
  - [0.19206509792095944, 0.24931538665536193]
  - [0.19206509792095944, -0.24931538665536193]
  - [0.02674654973253658, 0.0]
  - [6.582695958504573e-10, 0.0]
  arclength: 6.920622845213169
  newton_iterations: 4
- parameter: 7.898045122280562
  frequency_hz: 7.89804512228
  initial_state: [1.1005862603199978, -1.1202348076243276, 36.63099671558789, 5.594322880508099]
  metrics:
    stroke_amplitude_deg: 75.96967673557049
    mean_lift_N: 0.02624926163265918
    mean_lift_gf: 2.676679766552205
    mean_drag_N: 0.015651917563926147
    lift_to_drag: 1.6770636265780832
    lift_coefficient: 1.3832793216445984
    aero_power_W: 0.07514599232788545
    damping_power_W: 0.0011258021319596532
    input_power_W: 0.07627267351448246
    rotation_amplitude_deg: 67.26741055804807
    alpha_midstroke_deg: 24.895390862687947
    flip_phase_deg: -14.625856766194879
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.2080214062088729, 0.2280033366282893]
    - [0.2080214062088729, -0.2280033366282893]
    - [0.03984921876206306, 0.0]
    - [4.37578784555264e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.152515831487092e-05}
  stable: true
  collocation_multipliers:
  - [0.2080214062088729, 0.2280033366282893]
  - [0.2080214062088729, -0.2280033366282893]
  - [0.03984921876206306, 0.0]
  - [4.37578784555264e-10, 0.0]
  arclength: 6.950154915805421
  newton_iterations: 7
- parameter: 7.90090807488705
  frequency_hz: 7.90090807489
  initial_state: [1.1005069938757008, -1.1207119399886172, 36.72060644047368, 5.417800652314058]
  metrics:
    stroke_amplitude_deg: 76.0215755042741
    mean_lift_N: 0.026299874422326956
    mean_lift_gf: 2.6818408347730323
    mean_drag_N: 0.015679934246864372
    lift_to_drag: 1.6772949432225028
    lift_coefficient: 1.3830519597864914
    aero_power_W: 0.07537513101675374
    damping_power_W: 0.0011282753194095329
    input_power_W: 0.076496900030218
    rotation_amplitude_deg: 67.27182708504908
    alpha_midstroke_deg: 24.857830419189856
    flip_phase_deg: -14.641144171996585
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [-0.03334607426867787, 0.259901221285937]
    - [-0.03334607426867787, -0.259901221285937]
    - [0.0005826630224436956, 0.0]
    - [4.1897043626810686e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.505319748508353e-05}
  stable: true
  collocation_multipliers:
  - [-0.03334607426867787, 0.259901221285937]
  - [-0.03334607426867787, -0.259901221285937]
  - [0.0005826630224436956, 0.0]
  - [4.1897043626810686e-08, 0.0]
  arclength: 6.967874158160773
  newton_iterations: 4
- parameter: 7.904867596593426
  frequency_hz: 7.90486759659
  initial_state: [1.1008174114769191, -1.121832265631365, 36.82051303636647, 5.1068352668795]
  metrics:
    stroke_amplitude_deg: 76.0984199974684
    mean_lift_N: 0.026363501149830004
    mean_lift_gf: 2.688328955334391
    mean_drag_N: 0.015702625890607443
    lift_to_drag: 1.6789230879912502
    lift_coefficient: 1.3822136477362001
    aero_power_W: 0.07561402599143704
    damping_power_W: 0.001130586466559965
    input_power_W: 0.0767523597663763
    rotation_amplitude_deg: 67.27293924949828
    alpha_midstroke_deg: 24.885825229845796
    flip_phase_deg: -14.670272425334671
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [-0.024961526205847996, 0.26039041242233074]
    - [-0.024961526205847996, -0.26039041242233074]
    - [0.00029250220664558024, 0.0]
    - [7.825144649976473e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010093902523484217}
  stable: true
  collocation_multipliers:
  - [-0.024961526205847996, 0.26039041242233074]
  - [-0.024961526205847996, -0.26039041242233074]
  - [0.00029250220664558024, 0.0]
  - [7.825144649976473e-08, 0.0]
  arclength: 6.99090917322273
  newton_iterations: 3
- parameter: 7.908944800843414
  frequency_hz: 7.90894480084
  initial_state: [1.1006621956029414, -1.1226612833221168, 36.95631505289008, 4.835539773527514]
  metrics:
    stroke_amplitude_deg: 76.17579922312774
    mean_lift_N: 0.026438337101485056
    mean_lift_gf: 2.6959600986560197
    mean_drag_N: 0.01574578703798618
    lift_to_drag: 1.6790737127146111
    lift_coefficient: 1.3818966978596285
    aero_power_W: 0.07596400143892132
    damping_power_W: 0.0011346452717201274
    input_power_W: 0.07709020351062854
    rotation_amplitude_deg: 67.2857739324163
    alpha_midstroke_deg: 24.86564934419935
    flip_phase_deg: -14.692759607169373
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.04890428731118853, 0.2627442954772028]
    - [0.04890428731118853, -0.2627442954772028]
    - [0.003001541404666025, 0.0]
    - [7.826815754688942e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010952364410021322}
  stable: true
  collocation_multipliers:
  - [0.04890428731118853, 0.2627442954772028]
  - [0.04890428731118853, -0.2627442954772028]
  - [0.003001541404666025, 0.0]
  - [7.826815754688942e-09, 0.0]
  arclength: 7.020854692803274
  newton_iterations: 4
- parameter: 7.915458459343903
  frequency_hz: 7.91545845934
  initial_state: [1.1006249870150642, -1.1236784196948233, 37.137832380434, 4.49672330749018]
  metrics:
    stroke_amplitude_deg: 76.28623428239243
    mean_lift_N: 0.02654655408287116
    mean_lift_gf: 2.7069951596999138
    mean_drag_N: 0.01579688579824297
    lift_to_drag: 1.680492878275023
    lift_coefficient: 1.3812625060563526
    aero_power_W: 0.0764178611091077
    damping_power_W: 0.001138699062074109
    input_power_W: 0.0775508837714671
    rotation_amplitude_deg: 67.2905651695319
    alpha_midstroke_deg: 24.84140946548576
    flip_phase_deg: -14.723441363645176
    flip_duration: 0.146
    floquet_multipliers:
    - [0.029547668729103048, 0.2609498830069472]
    - [0.029547668729103048, -0.2609498830069472]
    - [0.0008755339193812987, 0.0]
    - [2.6408985046460168e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.319580949503872e-05}
  stable: true
  collocation_multipliers:
  - [0.029547668729103048, 0.2609498830069472]
  - [0.029547668729103048, -0.2609498830069472]
  - [0.0008755339193812987, 0.0]
  - [2.6408985046460168e-08, 0.0]
  arclength: 7.059783868257982
  newton_iterations: 4
- parameter: 7.923624219044456
  frequency_hz: 7.92362421904
  initial_state: [1.1008300512167286, -1.1257589249657918, 37.37210715089196, 3.997204767779965]
  metrics:
    stroke_amplitude_deg: 76.44152892273387
    mean_lift_N: 0.026686575372559106
    mean_lift_gf: 2.7212733576256016
    mean_drag_N: 0.01586112841759544
    lift_to_drag: 1.6825142997363622
    lift_coefficient: 1.380063104094933
    aero_power_W: 0.07699984359021128
    damping_power_W: 0.0011445842862698539
    input_power_W: 0.07814317883450228
    rotation_amplitude_deg: 67.29745472679379
    alpha_midstroke_deg: 24.896978113625252
    flip_phase_deg: -14.767750122334622
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.10002740229677605, 0.2648043045730183]
    - [0.10002740229677605, -0.2648043045730183]
    - [0.0011455483539026202, 0.0]
    - [1.676489160221272e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.598401802286263e-05}
  stable: true
  collocation_multipliers:
  - [0.10002740229677605, 0.2648043045730183]
  - [0.10002740229677605, -0.2648043045730183]
  - [0.0011455483539026202, 0.0]
  - [1.676489160221272e-08, 0.0]
  arclength: 7.110391796349102
  newton_iterations: 3
- parameter: 7.935622982565868
  frequency_hz: 7.93562298257
  initial_state: [1.1009214654832655, -1.1283961271344851, 37.71340212298754, 3.5110493661041042]
  metrics:
    stroke_amplitude_deg: 76.65594899864927
    mean_lift_N: 0.026891629637723964
    mean_lift_gf: 2.7421830734984898
    mean_drag_N: 0.01595900026835342
    lift_to_drag: 1.68504475127116
    lift_coefficient: 1.3787194753039933
    aero_power_W: 0.07785389081248116
    damping_power_W: 0.0011524319347473544
    input_power_W: 0.07900708072898191
    rotation_amplitude_deg: 67.31644482269884
    alpha_midstroke_deg: 24.850125603214313
    flip_phase_deg: -14.811063761094369
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [-0.035959488746229354, 0.21372449599588342]
    - [-0.035959488746229354, -0.21372449599588342]
    - [0.0010316549874534553, 0.0]
    - [3.16206886440008e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.593845847752972e-06}
  stable: true
  collocation_multipliers:
  - [-0.035959488746229354, 0.21372449599588342]
  - [-0.035959488746229354, -0.21372449599588342]
  - [0.0010316549874534553, 0.0]
  - [3.16206886440008e-08, 0.0]
  arclength: 7.176182102867558
  newton_iterations: 5
- parameter: 7.955035678516108
  frequency_hz: 7.95503567852
  initial_state: [1.100438272425277, -1.1308439149232905, 38.24839190138731, 3.900972004939046]
  metrics:
    stroke_amplitude_deg: 76.95185149619226
    mean_lift_N: 0.027220040410570023
    mean_lift_gf: 2.7756716524572633
    mean_drag_N: 0.01612747369897126
    lift_to_drag: 1.68780559923073
    lift_coefficient: 1.3780942667298912
    aero_power_W: 0.07920821192840855
    damping_power_W: 0.0011611244011427435
    input_power_W: 0.08036809873073306
    rotation_amplitude_deg: 67.33058942659365
    alpha_midstroke_deg: 24.841828068954968
    flip_phase_deg: -14.798424278930318
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.007399603160361649, 0.19327534237850108]
    - [0.007399603160361649, -0.19327534237850108]
    - [0.005601119282595023, 0.0]
    - [6.660305430507506e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.539913022427895e-05}
  stable: true
  collocation_multipliers:
  - [0.007399603160361649, 0.19327534237850108]
  - [0.007399603160361649, -0.19327534237850108]
  - [0.005601119282595023, 0.0]
  - [6.660305430507506e-09, 0.0]
  arclength: 7.261709501341551
  newton_iterations: 5
- parameter: 7.967898623069979
  frequency_hz: 7.96789862307
  initial_state: [1.0996251931638177, -1.130008168932505, 38.58196549342475, 5.009069257148843]
  metrics:
    stroke_amplitude_deg: 77.10594700230034
    mean_lift_N: 0.027431134237793184
    mean_lift_gf: 2.7971972322651655
    mean_drag_N: 0.01624471695378655
    lift_to_drag: 1.6886187870081137
    lift_coefficient: 1.3787736849984231
    aero_power_W: 0.08007495715519966
    damping_power_W: 0.0011639616629353481
    input_power_W: 0.08123240468387588
    rotation_amplitude_deg: 67.34117156384285
    alpha_midstroke_deg: 24.83022900178214
    flip_phase_deg: -14.74759935426422
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.34323666416357307, 0.30828285017435286]
    - [0.34323666416357307, -0.30828285017435286]
    - [0.04542529300249003, 0.0]
    - [1.3734695842420726e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.019132616446293e-05}
  stable: true
  collocation_multipliers:
  - [0.34323666416357307, 0.30828285017435286]
  - [0.34323666416357307, -0.30828285017435286]
  - [0.04542529300249003, 0.0]
  - [1.3734695842420726e-10, 0.0]
  arclength: 7.317302310349646
  newton_iterations: 5
- parameter: 7.9862673574745076
  frequency_hz: 7.98626735747
  initial_state: [1.0986900203958834, -1.1271518430217433, 39.04231444483069, 5.6262876278424105]
  metrics:
    stroke_amplitude_deg: 77.33415248708012
    mean_lift_N: 0.027723948360897657
    mean_lift_gf: 2.82705596313702
    mean_drag_N: 0.016395116412149868
    lift_to_drag: 1.6909881981900643
    lift_coefficient: 1.3789143826609536
    aero_power_W: 0.0812711215822185
    damping_power_W: 0.0011684672107740526
    input_power_W: 0.08244621779881103
    rotation_amplitude_deg: 67.34718276262565
    alpha_midstroke_deg: 24.864706033239457
    flip_phase_deg: -14.74022983330244
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.2182108171458844, 0.3217251309967171]
    - [0.2182108171458844, -0.3217251309967171]
    - [0.00030184917203822875, 0.0]
    - [2.7801668186284485e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.04040014868828e-05}
  stable: true
  collocation_multipliers:
  - [0.2182108171458844, 0.3217251309967171]
  - [0.2182108171458844, -0.3217251309967171]
  - [0.00030184917203822875, 0.0]
  - [2.7801668186284485e-08, 0.0]
  arclength: 7.3895729620601704
  newton_iterations: 6
- parameter: 8.001999579104467
  frequency_hz: 8.0019995791
  initial_state: [1.0979217108860302, -1.1259966593308877, 39.46828817934265, 5.241150769088302]
  metrics:
    stroke_amplitude_deg: 77.56288630698236
    mean_lift_N: 0.027983464101850326
    mean_lift_gf: 2.853519203994262
    mean_drag_N: 0.01652465819946987
    lift_to_drag: 1.6934367878633683
    lift_coefficient: 1.3781899360546064
    aero_power_W: 0.08238158497885113
    damping_power_W: 0.001176016464929597
    input_power_W: 0.08356853590199717
    rotation_amplitude_deg: 67.36382087077551
    alpha_midstroke_deg: 24.869039495756375
    flip_phase_deg: -14.792994919165382
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.06829843406364397, 0.25961462045683353]
    - [0.06829843406364397, -0.25961462045683353]
    - [0.0009190081932504714, 0.0]
    - [1.8068189309214603e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013084419989437183}
  stable: true
  collocation_multipliers:
  - [0.06829843406364397, 0.25961462045683353]
  - [0.06829843406364397, -0.25961462045683353]
  - [0.0009190081932504714, 0.0]
  - [1.8068189309214603e-08, 0.0]
  arclength: 7.461843613770695
  newton_iterations: 7
- parameter: 8.008064720049727
  frequency_hz: 8.00806472005
  initial_state: [1.097620035538143, -1.125661347785419, 39.6426251964275, 4.957835224787277]
  metrics:
    stroke_amplitude_deg: 77.65917149848293
    mean_lift_N: 0.02808699094071265
    mean_lift_gf: 2.864076003600888
    mean_drag_N: 0.016577631071021642
    lift_to_drag: 1.6942704793213685
    lift_coefficient: 1.377771289636494
    aero_power_W: 0.08283926028134234
    damping_power_W: 0.0011797801013462765
    input_power_W: 0.08402764032434064
    rotation_amplitude_deg: 67.36876544275795
    alpha_midstroke_deg: 24.827195125185995
    flip_phase_deg: -14.82258227913324
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.01993132167750466, 0.2439589301759605]
    - [0.01993132167750466, -0.2439589301759605]
    - [0.0019019240416548787, 0.0]
    - [1.0575528718296579e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010234658046840884}
  stable: true
  collocation_multipliers:
  - [0.01993132167750466, 0.2439589301759605]
  - [0.01993132167750466, -0.2439589301759605]
  - [0.0019019240416548787, 0.0]
  - [1.0575528718296579e-08, 0.0]
  arclength: 7.505206004797009
  newton_iterations: 3
- parameter: 8.016539765276631
  frequency_hz: 8.01653976528
  initial_state: [1.097222301595508, -1.1256115223352423, 39.87427077071631, 4.624127038708395]
  metrics:
    stroke_amplitude_deg: 77.78780886851706
    mean_lift_N: 0.028227547702478623
    mean_lift_gf: 2.878408804482532
    mean_drag_N: 0.0166445372531941
    lift_to_drag: 1.6959046246276228
    lift_coefficient: 1.3771737684132777
    aero_power_W: 0.0834431405255843
    damping_power_W: 0.001184361452265163
    input_power_W: 0.08464056633448316
    rotation_amplitude_deg: 67.37683302558854
    alpha_midstroke_deg: 24.81813584594288
    flip_phase_deg: -14.860431811684746
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.013546846419712814, 0.2373062753290138]
    - [0.013546846419712814, -0.2373062753290138]
    - [0.000673686022827235, 0.0]
    - [3.033248798539804e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000154351006845533}
  stable: true
  collocation_multipliers:
  - [0.013546846419712814, 0.2373062753290138]
  - [0.013546846419712814, -0.2373062753290138]
  - [0.000673686022827235, 0.0]
  - [3.033248798539804e-08, 0.0]
  arclength: 7.561577113131218
  newton_iterations: 3
- parameter: 8.025960372018197
  frequency_hz: 8.02596037202
  initial_state: [1.0964055321673187, -1.1257510963818913, 40.170687505517606, 4.216888008614014]
  metrics:
    stroke_amplitude_deg: 77.94091135283821
    mean_lift_N: 0.028395977419566204
    mean_lift_gf: 2.895583855808681
    mean_drag_N: 0.01673869553088316
    lift_to_drag: 1.6964271419582948
    lift_coefficient: 1.376716165216129
    aero_power_W: 0.08423332028179636
    damping_power_W: 0.0011917551561744248
    input_power_W: 0.08541523896547484
    rotation_amplitude_deg: 67.39299974555502
    alpha_midstroke_deg: 24.855538836054887
    flip_phase_deg: -14.90484550960992
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.05336579649790825, 0.26398923899332427]
    - [0.05336579649790825, -0.26398923899332427]
    - [1.5161076364837072e-06, 3.6327019832914044e-06]
    - [1.5161076364837072e-06, -3.6327019832914044e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001151606272496853}
  stable: true
  collocation_multipliers:
  - [0.05336579649790825, 0.26398923899332427]
  - [0.05336579649790825, -0.26398923899332427]
  - [1.5161076364837072e-06, 3.6327019832914044e-06]
  - [1.5161076364837072e-06, -3.6327019832914044e-06]
  arclength: 7.63485955396569
  newton_iterations: 5
- parameter: 8.039817176847649
  frequency_hz: 8.03981717685
  initial_state: [1.0956974019895083, -1.1260356336264956, 40.56708837638165, 3.5071889764001223]
  metrics:
    stroke_amplitude_deg: 78.16439803030464
    mean_lift_N: 0.02863258640539993
    mean_lift_gf: 2.919711257707773
    mean_drag_N: 0.016853082124388075
    lift_to_drag: 1.6989525235841432
    lift_coefficient: 1.3755070786324401
    aero_power_W: 0.08527520202396999
    damping_power_W: 0.0012006429774945571
    input_power_W: 0.08646752042710397
    rotation_amplitude_deg: 67.40874171605282
    alpha_midstroke_deg: 24.812318854340436
    flip_phase_deg: -14.978259824276682
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.1187264322521957, 0.26811206341728366]
    - [0.1187264322521957, -0.26811206341728366]
    - [0.0031155700577815315, 0.0]
    - [3.820050611018425e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.627400345766606e-05}
  stable: true
  collocation_multipliers:
  - [0.1187264322521957, 0.26811206341728366]
  - [0.1187264322521957, -0.26811206341728366]
  - [0.0031155700577815315, 0.0]
  - [3.820050611018425e-09, 0.0]
  arclength: 7.730126727050503
  newton_iterations: 5
- parameter: 8.059912718221561
  frequency_hz: 8.05991271822
  initial_state: [1.095248770009008, -1.1271342537433822, 41.12504287469622, 2.128619994604754]
  metrics:
    stroke_amplitude_deg: 78.50832815262699
    mean_lift_N: 0.02897431538204141
    mean_lift_gf: 2.95455791550034
    mean_drag_N: 0.017001825677767743
    lift_to_drag: 1.704188475472335
    lift_coefficient: 1.3728832880326436
    aero_power_W: 0.08673051773229988
    damping_power_W: 0.0012134051553942908
    input_power_W: 0.08796503705392696
    rotation_amplitude_deg: 67.42762211189266
    alpha_midstroke_deg: 24.831430527534955
    flip_phase_deg: -15.104115967985356
    flip_duration: 0.14425000000000002
    floquet_multipliers:
    - [0.11696068712999863, 0.25217976441149176]
    - [0.11696068712999863, -0.25217976441149176]
    - [0.009920060543699977, 0.0]
    - [1.2868823727163145e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00024002907223060328}
  stable: true
  collocation_multipliers:
  - [0.11696068712999863, 0.25217976441149176]
  - [0.11696068712999863, -0.25217976441149176]
  - [0.009920060543699977, 0.0]
  - [1.2868823727163145e-09, 0.0]
  arclength: 7.853974052060759
  newton_iterations: 6
- parameter: 8.07580714758716
  frequency_hz: 8.07580714759
  initial_state: [1.0939517680821402, -1.12809381616424, 41.61427585028586, 1.3683207355154465]
  metrics:
    stroke_amplitude_deg: 78.77043711976368
    mean_lift_N: 0.029257682368787466
    mean_lift_gf: 2.9834533065611057
    mean_drag_N: 0.01714831254788088
    lift_to_drag: 1.7061551850711407
    lift_coefficient: 1.3716840928989382
    aero_power_W: 0.0880377183210174
    damping_power_W: 0.0012254183518479146
    input_power_W: 0.08926430080104053
    rotation_amplitude_deg: 67.44853670450644
    alpha_midstroke_deg: 24.796536656749012
    flip_phase_deg: -15.180471511650655
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.17505520757791293, 0.263078530568017]
    - [0.17505520757791293, -0.263078530568017]
    - [0.003704065405513984, 0.0]
    - [2.511596366022221e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3041363286050233e-05}
  stable: true
  collocation_multipliers:
  - [0.17505520757791293, 0.263078530568017]
  - [0.17505520757791293, -0.263078530568017]
  - [0.003704065405513984, 0.0]
  - [2.511596366022221e-09, 0.0]
  arclength: 7.977821377071016
  newton_iterations: 4
- parameter: 8.102036826772805
  frequency_hz: 8.10203682677
  initial_state: [1.0924832754382137, -1.130426427249454, 42.386892861039364, -0.14379909379592776]
  metrics:
    stroke_amplitude_deg: 79.21033143486983
    mean_lift_N: 0.029720105849254372
    mean_lift_gf: 3.030607378590484
    mean_drag_N: 0.017366639425667074
    lift_to_drag: 1.7113331555286082
    lift_coefficient: 1.3690232893746013
    aero_power_W: 0.0900802478352049
    damping_power_W: 0.001243110122585045
    input_power_W: 0.09133137536506669
    rotation_amplitude_deg: 67.48029991214212
    alpha_midstroke_deg: 24.7920208573686
    flip_phase_deg: -15.2965187302786
    flip_duration: 0.14175
    floquet_multipliers:
    - [-0.04936380084228722, 0.1404283257733801]
    - [-0.04936380084228722, -0.1404283257733801]
    - [0.0002717143571992596, 0.0]
    - [1.4335258771622542e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.77837133701987e-05}
  stable: true
  collocation_multipliers:
  - [-0.04936380084228722, 0.1404283257733801]
  - [-0.04936380084228722, -0.1404283257733801]
  - [0.0002717143571992596, 0.0]
  - [1.4335258771622542e-07, 0.0]
  arclength: 8.13882289958435
  newton_iterations: 7
- parameter: 8.130165059492906
  frequency_hz: 8.13016505949
  initial_state: [1.0899487557858987, -1.1330880907642675, 43.227122662940516, -1.2297666193756127]
  metrics:
    stroke_amplitude_deg: 79.62032962273457
    mean_lift_N: 0.0302195516628552
    mean_lift_gf: 3.0815366779537556
    mean_drag_N: 0.01762475341612981
    lift_to_drag: 1.7146084798666679
    lift_coefficient: 1.368213653803605
    aero_power_W: 0.09227393481918886
    damping_power_W: 0.0012571575268339997
    input_power_W: 0.0935287509161836
    rotation_amplitude_deg: 67.50582457116774
    alpha_midstroke_deg: 24.81988618719122
    flip_phase_deg: -15.291878473626536
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.01675880328477256, 0.21387481143597392]
    - [0.01675880328477256, -0.21387481143597392]
    - [0.0069002555870989355, 0.0]
    - [2.5479420915433108e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5034332398605966e-05}
  stable: true
  collocation_multipliers:
  - [0.01675880328477256, 0.21387481143597392]
  - [0.01675880328477256, -0.21387481143597392]
  - [0.0069002555870989355, 0.0]
  - [2.5479420915433108e-09, 0.0]
  arclength: 8.23542381309235
  newton_iterations: 10
- parameter: 8.142810783884547
  frequency_hz: 8.14281078388
  initial_state: [1.0886969713405887, -1.1342826874826175, 43.5672896159328, -0.6047559343546554]
  metrics:
    stroke_amplitude_deg: 79.75978010087417
    mean_lift_N: 0.030431871488629414
    mean_lift_gf: 3.103187274821617
    mean_drag_N: 0.017735814812196556
    lift_to_drag: 1.7158428756090778
    lift_coefficient: 1.368751632891828
    aero_power_W: 0.09314343791530079
    damping_power_W: 0.0012586224996590822
    input_power_W: 0.0944119858626696
    rotation_amplitude_deg: 67.50880826302385
    alpha_midstroke_deg: 24.776268612970796
    flip_phase_deg: -15.235706263017864
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.013032013298523392, 0.18866787842824903]
    - [0.013032013298523392, -0.18866787842824903]
    - [0.001673491088576981, 0.0]
    - [1.2398745155505543e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010512910642693622}
  stable: true
  collocation_multipliers:
  - [0.013032013298523392, 0.18866787842824903]
  - [0.013032013298523392, -0.18866787842824903]
  - [0.001673491088576981, 0.0]
  - [1.2398745155505543e-08, 0.0]
  arclength: 8.29338436119715
  newton_iterations: 5
- parameter: 8.153675785811842
  frequency_hz: 8.15367578581
  initial_state: [1.0872335247707012, -1.1345691665011353, 43.8855387246779, -0.06655822442984259]
  metrics:
    stroke_amplitude_deg: 79.89883752346284
    mean_lift_N: 0.030621513151442518
    mean_lift_gf: 3.1225253426442787
    mean_drag_N: 0.017839862734905544
    lift_to_drag: 1.716465737795636
    lift_coefficient: 1.3688360046817534
    aero_power_W: 0.09401411785798733
    damping_power_W: 0.0012638826412368779
    input_power_W: 0.09527375660435712
    rotation_amplitude_deg: 67.51826987985226
    alpha_midstroke_deg: 24.765433273136477
    flip_phase_deg: -15.240948036153405
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.000920694528935832, 0.16529218341081708]
    - [0.000920694528935832, -0.16529218341081708]
    - [4.605316337115668e-05, 0.0]
    - [5.831285129952686e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4544216774286305e-05}
  stable: true
  collocation_multipliers:
  - [0.000920694528935832, 0.16529218341081708]
  - [0.000920694528935832, -0.16529218341081708]
  - [4.605316337115668e-05, 0.0]
  - [5.831285129952686e-07, 0.0]
  arclength: 8.36873307373339
  newton_iterations: 6
- parameter: 8.165474806887179
  frequency_hz: 8.16547480689
  initial_state: [1.0858509910809278, -1.1346561071866057, 44.20560450315882, 1.8436281104121237]
  metrics:
    stroke_amplitude_deg: 80.0519185689505
    mean_lift_N: 0.030825138298745974
    mean_lift_gf: 3.143289329051814
    mean_drag_N: 0.017946399583638743
    lift_to_drag: 1.7176224208697792
    lift_coefficient: 1.3687093330197482
    aero_power_W: 0.09492951186647738
    damping_power_W: 0.0012690744568806867
    input_power_W: 0.09619022474782579
    rotation_amplitude_deg: 67.5328280346845
    alpha_midstroke_deg: 24.77250744539031
    flip_phase_deg: -15.25491461000789
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.018090102193435695, 0.20117331258851287]
    - [0.018090102193435695, -0.20117331258851287]
    - [1.3515080209552388e-05, 0.0]
    - [1.3039244894316881e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.692749761422769e-05}
  stable: true
  collocation_multipliers:
  - [0.018090102193435695, 0.20117331258851287]
  - [0.018090102193435695, -0.20117331258851287]
  - [1.3515080209552388e-05, 0.0]
  - [1.3039244894316881e-06, 0.0]
  arclength: 8.44408178626963
  newton_iterations: 5
- parameter: 8.179237615999769
  frequency_hz: 8.179237616
  initial_state: [1.0842479892017758, -1.1343774629635872, 44.5891494952915, 3.085095209148777]
  metrics:
    stroke_amplitude_deg: 80.24090504500954
    mean_lift_N: 0.031063674772388413
    mean_lift_gf: 3.167613280007792
    mean_drag_N: 0.018067004322449925
    lift_to_drag: 1.7193594587116428
    lift_coefficient: 1.368195364157077
    aero_power_W: 0.09601534015172733
    damping_power_W: 0.0012763198079743148
    input_power_W: 0.09728068089431295
    rotation_amplitude_deg: 67.54802805804195
    alpha_midstroke_deg: 24.81743076681364
    flip_phase_deg: -15.29472070656796
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.1069915275724248, 0.24521630036077138]
    - [0.1069915275724248, -0.24521630036077138]
    - [3.6114754161574634e-05, 0.0]
    - [2.6114967891483786e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011285966841269234}
  stable: true
  collocation_multipliers:
  - [0.1069915275724248, 0.24521630036077138]
  - [0.1069915275724248, -0.24521630036077138]
  - [3.6114754161574634e-05, 0.0]
  - [2.6114967891483786e-07, 0.0]
  arclength: 8.542035112566742
  newton_iterations: 5
- parameter: 8.19687302908173
  frequency_hz: 8.19687302908
  initial_state: [1.0822600363139774, -1.1338054286868868, 45.08754730122646, 3.850328071396561]
  metrics:
    stroke_amplitude_deg: 80.49183281406523
    mean_lift_N: 0.03136971630027488
    mean_lift_gf: 3.1988208307908286
    mean_drag_N: 0.018216753369143694
    lift_to_drag: 1.7220256356662451
    lift_coefficient: 1.367171868543941
    aero_power_W: 0.09741001153022447
    damping_power_W: 0.0012860814718811827
    input_power_W: 0.09869085791780854
    rotation_amplitude_deg: 67.55934930580973
    alpha_midstroke_deg: 24.7537509486677
    flip_phase_deg: -15.362593127556371
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.03864008590019331, 0.23751142570684342]
    - [0.03864008590019331, -0.23751142570684342]
    - [0.003631875841387004, 0.0]
    - [3.144849051745966e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.304528106812545e-05}
  stable: true
  collocation_multipliers:
  - [0.03864008590019331, 0.23751142570684342]
  - [0.03864008590019331, -0.23751142570684342]
  - [0.003631875841387004, 0.0]
  - [3.144849051745966e-09, 0.0]
  arclength: 8.669374436752989
  newton_iterations: 6
- parameter: 8.214171398728613
  frequency_hz: 8.21417139873
  initial_state: [1.0804950630579406, -1.132956439219201, 45.580988962353274, 3.942070451064466]
  metrics:
    stroke_amplitude_deg: 80.75200632352875
    mean_lift_N: 0.031672411042555075
    mean_lift_gf: 3.2296871044194577
    mean_drag_N: 0.01835809041801726
    lift_to_drag: 1.7252562941661234
    lift_coefficient: 1.3657132785773496
    aero_power_W: 0.09878634903685073
    damping_power_W: 0.0012966076208767259
    input_power_W: 0.10008965148594953
    rotation_amplitude_deg: 67.57867408917568
    alpha_midstroke_deg: 24.781482625776988
    flip_phase_deg: -15.449122672201181
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.15525987600818825, 0.2552722204236438]
    - [0.15525987600818825, -0.2552722204236438]
    - [4.2204295656557645e-05, 0.0]
    - [1.6656844128957404e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.688831585171357e-05}
  stable: true
  collocation_multipliers:
  - [0.15525987600818825, 0.2552722204236438]
  - [0.15525987600818825, -0.2552722204236438]
  - [4.2204295656557645e-05, 0.0]
  - [1.6656844128957404e-07, 0.0]
  arclength: 8.796713760939236
  newton_iterations: 5
- parameter: 8.234721262427808
  frequency_hz: 8.23472126243
  initial_state: [1.0776627760518498, -1.1325498236713099, 46.211942794067305, 3.7345199721620883]
  metrics:
    stroke_amplitude_deg: 81.06259459684294
    mean_lift_N: 0.03204306780776947
    mean_lift_gf: 3.267483575713365
    mean_drag_N: 0.018546212094890446
    lift_to_drag: 1.7277419045907203
    lift_coefficient: 1.3642936348393313
    aero_power_W: 0.10056068351570224
    damping_power_W: 0.0013114689143476207
    input_power_W: 0.10185913967389462
    rotation_amplitude_deg: 67.60779793514311
    alpha_midstroke_deg: 24.7917677995781
    flip_phase_deg: -15.546619013401715
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.18809422136722256, 0.2352535707550947]
    - [0.18809422136722256, -0.2352535707550947]
    - [0.00497504416020928, 0.0]
    - [1.2635452224925668e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012775246479503196}
  stable: true
  collocation_multipliers:
  - [0.18809422136722256, 0.2352535707550947]
  - [0.18809422136722256, -0.2352535707550947]
  - [0.00497504416020928, 0.0]
  - [1.2635452224925668e-09, 0.0]
  arclength: 8.962254882381355
  newton_iterations: 6
- parameter: 8.247050512169555
  frequency_hz: 8.24705051217
  initial_state: [1.0764383494555207, -1.1322534736333654, 46.56005139944625, 3.45473191589589]
  metrics:
    stroke_amplitude_deg: 81.2492554645937
    mean_lift_N: 0.03225839919418927
    mean_lift_gf: 3.289441266302893
    mean_drag_N: 0.01864044257716651
    lift_to_drag: 1.7305597257494298
    lift_coefficient: 1.363073560975667
    aero_power_W: 0.1015254628788339
    damping_power_W: 0.0013186135699278163
    input_power_W: 0.10285225502002393
    rotation_amplitude_deg: 67.61488031017504
    alpha_midstroke_deg: 24.793109790597995
    flip_phase_deg: -15.608132138484534
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [0.12359714916882547, 0.2632501403321835]
    - [0.12359714916882547, -0.2632501403321835]
    - [-4.219658127318027e-06, 0.0]
    - [-1.6039948120749714e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.951766600174866e-05}
  stable: true
  collocation_multipliers:
  - [0.12359714916882547, 0.2632501403321835]
  - [0.12359714916882547, -0.2632501403321835]
  - [-4.219658127318027e-06, 0.0]
  - [-1.6039948120749714e-06, 0.0]
  arclength: 9.045025443102416
  newton_iterations: 5
- parameter: 8.260717309162482
  frequency_hz: 8.26071730916
  initial_state: [1.0746839476208825, -1.132011327250067, 46.97470077517214, 3.07056443139872]
  metrics:
    stroke_amplitude_deg: 81.46111872312217
    mean_lift_N: 0.03250543242964264
    mean_lift_gf: 3.314631645836513
    mean_drag_N: 0.018759059473547966
    lift_to_drag: 1.7327858294536755
    lift_coefficient: 1.3618593543821702
    aero_power_W: 0.10268964475707816
    damping_power_W: 0.0013282561362259662
    input_power_W: 0.10402662118284348
    rotation_amplitude_deg: 67.63176564976808
    alpha_midstroke_deg: 24.768497699690617
    flip_phase_deg: -15.67533473845395
    flip_duration: 0.14
    floquet_multipliers:
    - [0.29532594076899454, 0.13009347868980234]
    - [0.29532594076899454, -0.13009347868980234]
    - [0.025296104639555925, 0.0]
    - [2.1055973730538202e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.382748031412114e-05}
  stable: true
  collocation_multipliers:
  - [0.29532594076899454, 0.13009347868980234]
  - [0.29532594076899454, -0.13009347868980234]
  - [0.025296104639555925, 0.0]
  - [2.1055973730538202e-10, 0.0]
  arclength: 9.152627172039795
  newton_iterations: 5
- parameter: 8.262281839525059
  frequency_hz: 8.26228183953
  initial_state: [1.0738000567832233, -1.1323473044198653, 47.045169633095554, 3.4412842318785053]
  metrics:
    stroke_amplitude_deg: 81.47137497973192
    mean_lift_N: 0.032537806309861333
    mean_lift_gf: 3.3179328628901135
    mean_drag_N: 0.01878973743940883
    lift_to_drag: 1.7316796690100558
    lift_coefficient: 1.3623564060299347
    aero_power_W: 0.10290843864723748
    damping_power_W: 0.0013303724802414905
    input_power_W: 0.10421387395587792
    rotation_amplitude_deg: 67.63836027304392
    alpha_midstroke_deg: 24.74272251748047
    flip_phase_deg: -15.668126351045847
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.04497987184530733, 0.23050853440127095]
    - [0.04497987184530733, -0.23050853440127095]
    - [0.00047300255913056523, 0.0]
    - [1.9538336295125983e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023928840426379468}
  stable: true
  collocation_multipliers:
  - [0.04497987184530733, 0.23050853440127095]
  - [0.04497987184530733, -0.23050853440127095]
  - [0.00047300255913056523, 0.0]
  - [1.9538336295125983e-08, 0.0]
  arclength: 9.187597733944443
  newton_iterations: 3
- parameter: 8.268682385151635
  frequency_hz: 8.26868238515
  initial_state: [1.0734243802738543, -1.1320261508826086, 47.22264552676691, 3.001153562165511]
  metrics:
    stroke_amplitude_deg: 81.57871530085701
    mean_lift_N: 0.03265076804635184
    mean_lift_gf: 3.329451754304665
    mean_drag_N: 0.018833489607338473
    lift_to_drag: 1.7336547143992616
    lift_coefficient: 1.3613808235457703
    aero_power_W: 0.1033949908106983
    damping_power_W: 0.0013341277786677952
    input_power_W: 0.10472663079640852
    rotation_amplitude_deg: 67.64289836839752
    alpha_midstroke_deg: 24.79479334935755
    flip_phase_deg: -15.706791026936218
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.20063686837317363, 0.21474912841900554]
    - [0.20063686837317363, -0.21474912841900554]
    - [0.008244488000214758, 0.0]
    - [7.448170491847521e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.375511308498229e-05}
  stable: true
  collocation_multipliers:
  - [0.20063686837317363, 0.21474912841900554]
  - [0.20063686837317363, -0.21474912841900554]
  - [0.008244488000214758, 0.0]
  - [7.448170491847521e-10, 0.0]
  arclength: 9.233059464420485
  newton_iterations: 3
- parameter: 8.27525502202216
  frequency_hz: 8.27525502202
  initial_state: [1.0722446387046667, -1.1320572160516855, 47.43378426209096, 2.9627786952977027]
  metrics:
    stroke_amplitude_deg: 81.67493205556245
    mean_lift_N: 0.03277214347065118
    mean_lift_gf: 3.341828603106176
    mean_drag_N: 0.01889861271257106
    lift_to_drag: 1.734103130694438
    lift_coefficient: 1.361059408167235
    aero_power_W: 0.10399870330092365
    damping_power_W: 0.0013392608966237515
    input_power_W: 0.10532096444935135
    rotation_amplitude_deg: 67.65329295837792
    alpha_midstroke_deg: 24.75417422229967
    flip_phase_deg: -15.731510647813996
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.19369743049515864, 0.24118233402743805]
    - [0.19369743049515864, -0.24118233402743805]
    - [0.0011354729672137102, 0.0]
    - [4.812277956488749e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016140896814727528}
  stable: true
  collocation_multipliers:
  - [0.19369743049515864, 0.24118233402743805]
  - [0.19369743049515864, -0.24118233402743805]
  - [0.0011354729672137102, 0.0]
  - [4.812277956488749e-09, 0.0]
  arclength: 9.29215971403934
  newton_iterations: 4
- parameter: 8.287635910387573
  frequency_hz: 8.28763591039
  initial_state: [1.0710228480493582, -1.1318451866949708, 47.7848689366785, 2.3986543707668355]
  metrics:
    stroke_amplitude_deg: 81.86408036090808
    mean_lift_N: 0.03299148683113033
    mean_lift_gf: 3.364195401195141
    mean_drag_N: 0.018992034317936272
    lift_to_drag: 1.7371223260676627
    lift_coefficient: 1.359772825039496
    aero_power_W: 0.10496679378911955
    damping_power_W: 0.0013459677004898222
    input_power_W: 0.106325277921064
    rotation_amplitude_deg: 67.65850699716299
    alpha_midstroke_deg: 24.725802671753115
    flip_phase_deg: -15.77972738900021
    flip_duration: 0.139
    floquet_multipliers:
    - [0.14373199775565437, 0.22632410132394423]
    - [0.14373199775565437, -0.22632410132394423]
    - [0.0002862596966065052, 0.0]
    - [2.4633735877588055e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011771830461537601}
  stable: true
  collocation_multipliers:
  - [0.14373199775565437, 0.22632410132394423]
  - [0.14373199775565437, -0.22632410132394423]
  - [0.0002862596966065052, 0.0]
  - [2.4633735877588055e-08, 0.0]
  arclength: 9.368990038543851
  newton_iterations: 5
- parameter: 8.30104413375885
  frequency_hz: 8.30104413376
  initial_state: [1.0689968366899794, -1.1318323996505235, 48.19281398770166, 2.065060028443772]
  metrics:
    stroke_amplitude_deg: 82.0564670315594
    mean_lift_N: 0.03323577468147112
    mean_lift_gf: 3.3891058293577436
    mean_drag_N: 0.01911316225925675
    lift_to_drag: 1.738894602088914
    lift_coefficient: 1.359024552275954
    aero_power_W: 0.10611208779568775
    damping_power_W: 0.001354200231236583
    input_power_W: 0.10747613885435948
    rotation_amplitude_deg: 67.67284530394052
    alpha_midstroke_deg: 24.770641986416123
    flip_phase_deg: -15.809853766707464
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.016584961874778946, 0.18507439785622123]
    - [0.016584961874778946, -0.18507439785622123]
    - [0.00022567878631909522, 0.0]
    - [6.281200947358818e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.165594838222714e-05}
  stable: true
  collocation_multipliers:
  - [0.016584961874778946, 0.18507439785622123]
  - [0.016584961874778946, -0.18507439785622123]
  - [0.00022567878631909522, 0.0]
  - [6.281200947358818e-08, 0.0]
  arclength: 9.468869460399716
  newton_iterations: 5
- parameter: 8.321495245802266
  frequency_hz: 8.3214952458
  initial_state: [1.0651807526114816, -1.1319226228711674, 48.832418599042484, 1.7670051094112078]
  metrics:
    stroke_amplitude_deg: 82.32446734555533
    mean_lift_N: 0.03361183697386559
    mean_lift_gf: 3.427453511022173
    mean_drag_N: 0.01931541403568072
    lift_to_drag: 1.7401561732912154
    lift_coefficient: 1.358764594695194
    aero_power_W: 0.10791340883425779
    damping_power_W: 0.0013660864579818552
    input_power_W: 0.10925768662673885
    rotation_amplitude_deg: 67.69566613430068
    alpha_midstroke_deg: 24.72656146601201
    flip_phase_deg: -15.813091301006912
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.023087834017479936, 0.17216116421834754]
    - [0.023087834017479936, -0.17216116421834754]
    - [0.001491365429862981, 0.0]
    - [9.974371941592555e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019960760816127422}
  stable: true
  collocation_multipliers:
  - [0.023087834017479936, 0.17216116421834754]
  - [0.023087834017479936, -0.17216116421834754]
  - [0.001491365429862981, 0.0]
  - [9.974371941592555e-09, 0.0]
  arclength: 9.598712708812341
  newton_iterations: 7
- parameter: 8.338167011827242
  frequency_hz: 8.33816701183
  initial_state: [1.0628432821254998, -1.1319248191924738, 49.29538100614519, 0.7551291821316857]
  metrics:
    stroke_amplitude_deg: 82.50313001378197
    mean_lift_N: 0.03390119218512676
    mean_lift_gf: 3.4569595310454395
    mean_drag_N: 0.01945652040197126
    lift_to_drag: 1.7424077627822918
    lift_coefficient: 1.3590815363540105
    aero_power_W: 0.1091110803946263
    damping_power_W: 0.0013676536470619747
    input_power_W: 0.11049488122850054
    rotation_amplitude_deg: 67.69767199061529
    alpha_midstroke_deg: 24.739461959982616
    flip_phase_deg: -15.743288459643393
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.11144155318855897, 0.2619545581767409]
    - [0.11144155318855897, -0.2619545581767409]
    - [0.021535152797367278, 0.0]
    - [2.4689447973849994e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014613515696597191}
  stable: true
  collocation_multipliers:
  - [0.11144155318855897, 0.2619545581767409]
  - [0.11144155318855897, -0.2619545581767409]
  - [0.021535152797367278, 0.0]
  - [2.4689447973849994e-10, 0.0]
  arclength: 9.676618657859915
  newton_iterations: 5
- parameter: 8.350316837521166
  frequency_hz: 8.35031683752
  initial_state: [1.06025910729309, -1.132015247755241, 49.67329419747132, 0.7756960305496415]
  metrics:
    stroke_amplitude_deg: 82.64708881156744
    mean_lift_N: 0.03412020885499584
    mean_lift_gf: 3.4792930159632327
    mean_drag_N: 0.019576517915233592
    lift_to_drag: 1.7429151089451398
    lift_coefficient: 1.3591369594489442
    aero_power_W: 0.11018015686009078
    damping_power_W: 0.001374196800492522
    input_power_W: 0.11154957064605366
    rotation_amplitude_deg: 67.71079225598919
    alpha_midstroke_deg: 24.76946411796595
    flip_phase_deg: -15.749790460312465
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.005024645090406645, 0.11712455184252059]
    - [0.005024645090406645, -0.11712455184252059]
    - [0.005009546854692628, 0.0]
    - [5.777615805312639e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.287792863695033e-05}
  stable: true
  collocation_multipliers:
  - [0.005024645090406645, 0.11712455184252059]
  - [0.005024645090406645, -0.11712455184252059]
  - [0.005009546854692628, 0.0]
  - [5.777615805312639e-09, 0.0]
  arclength: 9.777896391621763
  newton_iterations: 5
- parameter: 8.372725674460748
  frequency_hz: 8.37272567446
  initial_state: [1.0560391089531995, -1.1321777063620049, 50.349820101846426, 0.3126787826974585]
  metrics:
    stroke_amplitude_deg: 82.9190166667116
    mean_lift_N: 0.034517880742426926
    mean_lift_gf: 3.5198442630691344
    mean_drag_N: 0.019779718563815284
    lift_to_drag: 1.745114857476962
    lift_coefficient: 1.3586721848624288
    aero_power_W: 0.11206668251246782
    damping_power_W: 0.0013850389822914419
    input_power_W: 0.11344278364461484
    rotation_amplitude_deg: 67.73340124597607
    alpha_midstroke_deg: 24.705499029009793
    flip_phase_deg: -15.783896110417507
    flip_duration: 0.14
    floquet_multipliers:
    - [-0.03880611849274343, 0.08984625826588191]
    - [-0.03880611849274343, -0.08984625826588191]
    - [0.0018856282514164901, 0.0]
    - [2.1207078129031547e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.878729573863055e-05}
  stable: true
  collocation_multipliers:
  - [-0.03880611849274343, 0.08984625826588191]
  - [-0.03880611849274343, -0.08984625826588191]
  - [0.0018856282514164901, 0.0]
  - [2.1207078129031547e-08, 0.0]
  arclength: 9.909557445512164
  newton_iterations: 7
- parameter: 8.380811289977594
  frequency_hz: 8.38081128998
  initial_state: [1.0547695605128662, -1.1322529631129454, 50.58421027983246, 0.0016129849515280391]
  metrics:
    stroke_amplitude_deg: 83.02156522720202
    mean_lift_N: 0.03465883312088038
    mean_lift_gf: 3.5342174056258133
    mean_drag_N: 0.019844096750187182
    lift_to_drag: 1.74655634656455
    lift_coefficient: 1.358227597599413
    aero_power_W: 0.1127109993041013
    damping_power_W: 0.0013885308055820497
    input_power_W: 0.11410557406045051
    rotation_amplitude_deg: 67.73548059472171
    alpha_midstroke_deg: 24.751957863366165
    flip_phase_deg: -15.807426419551977
    flip_duration: 0.14
    floquet_multipliers:
    - [-0.0019339176823660667, 0.19000420630685894]
    - [-0.0019339176823660667, -0.19000420630685894]
    - [4.646834854009193e-06, 0.0]
    - [2.280812738057919e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.296805889561137e-05}
  stable: true
  collocation_multipliers:
  - [-0.0019339176823660667, 0.19000420630685894]
  - [-0.0019339176823660667, -0.19000420630685894]
  - [4.646834854009193e-06, 0.0]
  - [2.280812738057919e-06, 0.0]
  arclength: 9.949055761679285
  newton_iterations: 5
- parameter: 8.38811409588021
  frequency_hz: 8.38811409588
  initial_state: [1.0534541491051248, -1.1323196297804128, 50.80387404374338, -0.18278526319890562]
  metrics:
    stroke_amplitude_deg: 83.11590839777129
    mean_lift_N: 0.034788595156990024
    mean_lift_gf: 3.547449450830816
    mean_drag_N: 0.019907087156918295
    lift_to_drag: 1.7475482416271015
    lift_coefficient: 1.3578521760867042
    aero_power_W: 0.11333005171709643
    damping_power_W: 0.0013925678246570115
    input_power_W: 0.11473116489621141
    rotation_amplitude_deg: 67.74243203983127
    alpha_midstroke_deg: 24.746355420546085
    flip_phase_deg: -15.831743538341325
    flip_duration: 0.14
    floquet_multipliers:
    - [-0.05299217587035979, 0.1519938363638631]
    - [-0.05299217587035979, -0.1519938363638631]
    - [0.005223952841633581, 0.0]
    - [2.7647167252374618e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.448154532119599e-05}
  stable: true
  collocation_multipliers:
  - [-0.05299217587035979, 0.1519938363638631]
  - [-0.05299217587035979, -0.1519938363638631]
  - [0.005223952841633581, 0.0]
  - [2.7647167252374618e-09, 0.0]
  arclength: 10.000403572696541
  newton_iterations: 5
- parameter: 8.401729689866286
  frequency_hz: 8.40172968987
  initial_state: [1.0507661447574217, -1.1324103963653178, 51.21779706180935, -0.27574956754819546]
  metrics:
    stroke_amplitude_deg: 83.29082093178306
    mean_lift_N: 0.03503210612064149
    mean_lift_gf: 3.572280658598144
    mean_drag_N: 0.02002748733666098
    lift_to_drag: 1.7492012618334831
    lift_coefficient: 1.3572102288216663
    aero_power_W: 0.11451560274582988
    damping_power_W: 0.0014006707756860518
    input_power_W: 0.11592287747258814
    rotation_amplitude_deg: 67.75911482103538
    alpha_midstroke_deg: 24.693029635871323
    flip_phase_deg: -15.878135199557196
    flip_duration: 0.13975
    floquet_multipliers:
    - [-0.014291129186550448, 0.18909155490216695]
    - [-0.014291129186550448, -0.18909155490216695]
    - [0.0005996942462282702, 0.0]
    - [1.6873974931565612e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.69684881551923e-05}
  stable: true
  collocation_multipliers:
  - [-0.014291129186550448, 0.18909155490216695]
  - [-0.014291129186550448, -0.18909155490216695]
  - [0.0005996942462282702, 0.0]
  - [1.6873974931565612e-08, 0.0]
  arclength: 10.067155727018974
  newton_iterations: 6
- parameter: 8.411470465962555
  frequency_hz: 8.41147046596
  initial_state: [1.0484927028418667, -1.1324619695358304, 51.53109426081151, -0.2261222071732922]
  metrics:
    stroke_amplitude_deg: 83.41724044449371
    mean_lift_N: 0.03521088994657337
    mean_lift_gf: 3.5905115351902404
    mean_drag_N: 0.020122889656537232
    lift_to_drag: 1.7497929247519661
    lift_coefficient: 1.356857023059986
    aero_power_W: 0.1154303829363157
    damping_power_W: 0.0014076913735158853
    input_power_W: 0.11682616598983021
    rotation_amplitude_deg: 67.76723573009717
    alpha_midstroke_deg: 24.69636845709627
    flip_phase_deg: -15.912339054306727
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.11883888136997514, 0.23063696644994905]
    - [0.11883888136997514, -0.23063696644994905]
    - [1.593860934629365e-05, 0.0]
    - [2.997223066754906e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010193195933873234}
  stable: true
  collocation_multipliers:
  - [0.11883888136997514, 0.23063696644994905]
  - [0.11883888136997514, -0.23063696644994905]
  - [1.593860934629365e-05, 0.0]
  - [2.997223066754906e-07, 0.0]
  arclength: 10.133907881341408
  newton_iterations: 6
- parameter: 8.419752866418527
  frequency_hz: 8.41975286642
  initial_state: [1.0469076291755282, -1.1325142869934646, 51.77877935637386, -0.29105108320197365]
  metrics:
    stroke_amplitude_deg: 83.52477766104961
    mean_lift_N: 0.03535841334708288
    mean_lift_gf: 3.6055547355195587
    mean_drag_N: 0.020192860246915537
    lift_to_drag: 1.7510354112654192
    lift_coefficient: 1.3563631876887305
    aero_power_W: 0.11614295109821719
    damping_power_W: 0.0014125676912849073
    input_power_W: 0.11754728378494231
    rotation_amplitude_deg: 67.77698433216729
    alpha_midstroke_deg: 24.712818398195218
    flip_phase_deg: -15.943885370576838
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.02631396705711156, 0.2036542119365101]
    - [0.02631396705711156, -0.2036542119365101]
    - [0.00021746804264851093, 0.0]
    - [3.6646356073462946e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.005695320751236e-05}
  stable: true
  collocation_multipliers:
  - [0.02631396705711156, 0.2036542119365101]
  - [0.02631396705711156, -0.2036542119365101]
  - [0.00021746804264851093, 0.0]
  - [3.6646356073462946e-08, 0.0]
  arclength: 10.20066003566384
  newton_iterations: 4
- parameter: 8.430608384599337
  frequency_hz: 8.4306083846
  initial_state: [1.0448224383550937, -1.132604865562396, 52.10922599616702, -0.5126721799710832]
  metrics:
    stroke_amplitude_deg: 83.67011077827925
    mean_lift_N: 0.035553399306112565
    mean_lift_gf: 3.6254377698921205
    mean_drag_N: 0.020285305160856297
    lift_to_drag: 1.7526677081850595
    lift_coefficient: 1.3556113036582085
    aero_power_W: 0.11709072185267727
    damping_power_W: 0.0014192841586310068
    input_power_W: 0.11850829869314394
    rotation_amplitude_deg: 67.7855277280317
    alpha_midstroke_deg: 24.746383377229062
    flip_phase_deg: -15.990636914837962
    flip_duration: 0.139
    floquet_multipliers:
    - [0.07312354745349559, 0.21350230711433738]
    - [0.07312354745349559, -0.21350230711433738]
    - [0.00018458778058121677, 0.0]
    - [3.2425564675211224e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4406739301484681e-05}
  stable: true
  collocation_multipliers:
  - [0.07312354745349559, 0.21350230711433738]
  - [0.07312354745349559, -0.21350230711433738]
  - [0.00018458778058121677, 0.0]
  - [3.2425564675211224e-08, 0.0]
  arclength: 10.287437836283004
  newton_iterations: 5
- parameter: 8.443689486264404
  frequency_hz: 8.44368948626
  initial_state: [1.0421364543629823, -1.1326799031864323, 52.50888266418459, -0.5709592084149038]
  metrics:
    stroke_amplitude_deg: 83.84254845289414
    mean_lift_N: 0.03578934772630275
    mean_lift_gf: 3.649497812841567
    mean_drag_N: 0.02039934882859475
    lift_to_drag: 1.7544357923883875
    lift_coefficient: 1.3547928800509605
    aero_power_W: 0.1182529258386451
    damping_power_W: 0.0014276660996218947
    input_power_W: 0.11968014732284746
    rotation_amplitude_deg: 67.8013361313872
    alpha_midstroke_deg: 24.678994909335554
    flip_phase_deg: -16.04333669735101
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.18507504844335837, 0.1927588881898963]
    - [0.18507504844335837, -0.1927588881898963]
    - [0.027359012691439408, 0.0]
    - [1.6343527933667352e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.715030683778445e-06}
  stable: true
  collocation_multipliers:
  - [0.18507504844335837, 0.1927588881898963]
  - [0.18507504844335837, -0.1927588881898963]
  - [0.027359012691439408, 0.0]
  - [1.6343527933667352e-10, 0.0]
  arclength: 10.400248977087916
  newton_iterations: 5
- parameter: 8.462339831566677
  frequency_hz: 8.46233983157
  initial_state: [1.0382962249898935, -1.1327944065242168, 53.0773426979369, -0.7117863336759831]
  metrics:
    stroke_amplitude_deg: 84.08978714540814
    mean_lift_N: 0.03612579994309566
    mean_lift_gf: 3.683806390877176
    mean_drag_N: 0.020559507245452923
    lift_to_drag: 1.7571335495448452
    lift_coefficient: 1.353513568636212
    aero_power_W: 0.11990957248092254
    damping_power_W: 0.0014396150282653768
    input_power_W: 0.12135563552350855
    rotation_amplitude_deg: 67.81669327696363
    alpha_midstroke_deg: 24.737200025055365
    flip_phase_deg: -16.120994740289586
    flip_duration: 0.138
    floquet_multipliers:
    - [0.1991776323148008, 0.18657958615635947]
    - [0.1991776323148008, -0.18657958615635947]
    - [0.02188608919199825, 0.0]
    - [1.8522400823163262e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.313320879421149e-05}
  stable: true
  collocation_multipliers:
  - [0.1991776323148008, 0.18657958615635947]
  - [0.1991776323148008, -0.18657958615635947]
  - [0.02188608919199825, 0.0]
  - [1.8522400823163262e-10, 0.0]
  arclength: 10.5469034601343
  newton_iterations: 6
- parameter: 8.480739953198558
  frequency_hz: 8.4807399532
  initial_state: [1.0343751553784415, -1.1328900910233093, 53.63846140849439, -0.7685551854497612]
  metrics:
    stroke_amplitude_deg: 84.33189596720764
    mean_lift_N: 0.03645893720469884
    mean_lift_gf: 3.7177769375575593
    mean_drag_N: 0.02071888900777622
    lift_to_drag: 1.7596955701155141
    lift_coefficient: 1.352276042666227
    aero_power_W: 0.12156062823770633
    damping_power_W: 0.0014516931134122381
    input_power_W: 0.12302004648255371
    rotation_amplitude_deg: 67.83995698410557
    alpha_midstroke_deg: 24.725733012221447
    flip_phase_deg: -16.193920195569753
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.04739813195681591, 0.2085304250545842]
    - [0.04739813195681591, -0.2085304250545842]
    - [0.0001249399158403016, 0.0]
    - [5.12898173463089e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.279571221134175e-05}
  stable: true
  collocation_multipliers:
  - [0.04739813195681591, 0.2085304250545842]
  - [0.04739813195681591, -0.2085304250545842]
  - [0.0001249399158403016, 0.0]
  - [5.12898173463089e-08, 0.0]
  arclength: 10.693557943180686
  newton_iterations: 6
- parameter: 8.498010614319345
  frequency_hz: 8.49801061432
  initial_state: [1.0301367991203434, -1.1329320718676632, 54.17867935588886, -0.4740855362343543]
  metrics:
    stroke_amplitude_deg: 84.55148752543161
    mean_lift_N: 0.03677516425570907
    mean_lift_gf: 3.7500231226472924
    mean_drag_N: 0.020878681011348335
    lift_to_drag: 1.7613739218354076
    lift_coefficient: 1.3514193989821115
    aero_power_W: 0.12317490464004016
    damping_power_W: 0.0014637145645606225
    input_power_W: 0.12462959856140748
    rotation_amplitude_deg: 67.86108707335988
    alpha_midstroke_deg: 24.68098225627885
    flip_phase_deg: -16.252459925534808
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.09584000021810933, 0.21480085452845965]
    - [0.09584000021810933, -0.21480085452845965]
    - [0.0007173370036614587, 0.0]
    - [7.225604496262639e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.237962167434229e-05}
  stable: true
  collocation_multipliers:
  - [0.09584000021810933, 0.21480085452845965]
  - [0.09584000021810933, -0.21480085452845965]
  - [0.0007173370036614587, 0.0]
  - [7.225604496262639e-09, 0.0]
  arclength: 10.84021242622707
  newton_iterations: 5
- parameter: 8.522233995306834
  frequency_hz: 8.52223399531
  initial_state: [1.0249838348451514, -1.1330950227810013, 54.91112125317103, -0.8679188708083834]
  metrics:
    stroke_amplitude_deg: 84.8655635003625
    mean_lift_N: 0.03721604420459085
    mean_lift_gf: 3.7949803658324552
    mean_drag_N: 0.021084815901822405
    lift_to_drag: 1.7650637490922645
    lift_coefficient: 1.3498107190743938
    aero_power_W: 0.12531692091228244
    damping_power_W: 0.0014779156573108878
    input_power_W: 0.12680864095971825
    rotation_amplitude_deg: 67.882179066774
    alpha_midstroke_deg: 24.674387013423505
    flip_phase_deg: -16.321997517148954
    flip_duration: 0.136
    floquet_multipliers:
    - [0.16095740096388816, 0.212028920137974]
    - [0.16095740096388816, -0.212028920137974]
    - [0.0006301995341262131, 0.0]
    - [5.691064752455741e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010886001159262084}
  stable: true
  collocation_multipliers:
  - [0.16095740096388816, 0.212028920137974]
  - [0.16095740096388816, -0.212028920137974]
  - [0.0006301995341262131, 0.0]
  - [5.691064752455741e-09, 0.0]
  arclength: 11.030863254187372
  newton_iterations: 6
- parameter: 8.54528305929967
  frequency_hz: 8.5452830593
  initial_state: [1.0190333092828963, -1.1331473919324868, 55.61820929844446, -0.4573493472531609]
  metrics:
    stroke_amplitude_deg: 85.13340611475572
    mean_lift_N: 0.03763779009959582
    mean_lift_gf: 3.837986478521801
    mean_drag_N: 0.021300094006014757
    lift_to_drag: 1.7670246004063457
    lift_coefficient: 1.3492230804708285
    aero_power_W: 0.12742291089658517
    damping_power_W: 0.001490939301451845
    input_power_W: 0.12891631478552631
    rotation_amplitude_deg: 67.89797357120615
    alpha_midstroke_deg: 24.681294754114955
    flip_phase_deg: -16.345141178203093
    flip_duration: 0.136
    floquet_multipliers:
    - [0.1471730876617643, 0.225123782939064]
    - [0.1471730876617643, -0.225123782939064]
    - [0.003933347239319253, 0.0]
    - [8.974075849828319e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9117731478769364e-05}
  stable: true
  collocation_multipliers:
  - [0.1471730876617643, 0.225123782939064]
  - [0.1471730876617643, -0.225123782939064]
  - [0.003933347239319253, 0.0]
  - [8.974075849828319e-10, 0.0]
  arclength: 11.221514082147673
  newton_iterations: 4
- parameter: 8.57980579193485
  frequency_hz: 8.57980579193
  initial_state: [1.0098075929244386, -1.133271922994195, 56.65872101770291, -0.053169205496180025]
  metrics:
    stroke_amplitude_deg: 85.4917269009282
    mean_lift_N: 0.03826462761762564
    mean_lift_gf: 3.9019061165255864
    mean_drag_N: 0.02162800049613408
    lift_to_drag: 1.7692170676834085
    lift_coefficient: 1.3492951766825958
    aero_power_W: 0.1304899523556121
    damping_power_W: 0.0015059174969699995
    input_power_W: 0.13198217740853732
    rotation_amplitude_deg: 67.92962905721745
    alpha_midstroke_deg: 24.702752436268536
    flip_phase_deg: -16.306829969791167
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.2711835819422808, 0.1988221742145684]
    - [0.2711835819422808, -0.1988221742145684]
    - [0.052675823710465836, 0.0]
    - [3.673865310130608e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010374464426649443}
  stable: true
  collocation_multipliers:
  - [0.2711835819422808, 0.1988221742145684]
  - [0.2711835819422808, -0.1988221742145684]
  - [0.052675823710465836, 0.0]
  - [3.673865310130608e-11, 0.0]
  arclength: 11.469360158496064
  newton_iterations: 6
- parameter: 8.616091050894543
  frequency_hz: 8.61609105089
  initial_state: [1.0000433227818954, -1.1334184175132693, 57.734727052949886, 0.5746771031097455]
  metrics:
    stroke_amplitude_deg: 85.86713966713843
    mean_lift_N: 0.03891158844883435
    mean_lift_gf: 3.9678777614001057
    mean_drag_N: 0.021951927534224196
    lift_to_drag: 1.7725818558834598
    lift_coefficient: 1.3487050356544856
    aero_power_W: 0.1336836099854501
    damping_power_W: 0.001522048923071599
    input_power_W: 0.13520448569623317
    rotation_amplitude_deg: 67.95456092562404
    alpha_midstroke_deg: 24.67146409069202
    flip_phase_deg: -16.332159524011946
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.1591729002714537, 0.20268681088394522]
    - [0.1591729002714537, -0.20268681088394522]
    - [4.128732294678355e-05, 0.0]
    - [7.220189918612095e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.677317786324972e-06}
  stable: true
  collocation_multipliers:
  - [0.1591729002714537, 0.20268681088394522]
  - [0.1591729002714537, -0.20268681088394522]
  - [4.128732294678355e-05, 0.0]
  - [7.220189918612095e-08, 0.0]
  arclength: 11.717206234844456
  newton_iterations: 8
- parameter: 8.634203997330133
  frequency_hz: 8.63420399733
  initial_state: [0.9952115088928571, -1.1335069975556937, 58.26674281046123, 0.9903389143490071]
  metrics:
    stroke_amplitude_deg: 86.06174764462976
    mean_lift_N: 0.03923261900645708
    mean_lift_gf: 4.000613767847031
    mean_drag_N: 0.022105614335455867
    lift_to_drag: 1.7747807598149712
    lift_coefficient: 1.3480156654708721
    aero_power_W: 0.13528181895357852
    damping_power_W: 0.0015309504539944847
    input_power_W: 0.13682801008019801
    rotation_amplitude_deg: 67.96660452151293
    alpha_midstroke_deg: 24.655085826128747
    flip_phase_deg: -16.372729046716028
    flip_duration: 0.137
    floquet_multipliers:
    - [0.054557463189276914, 0.18192839875026942]
    - [0.054557463189276914, -0.18192839875026942]
    - [-9.864384121169367e-06, 0.0]
    - [-5.314831702907395e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011138561918774808}
  stable: true
  collocation_multipliers:
  - [0.054557463189276914, 0.18192839875026942]
  - [0.054557463189276914, -0.18192839875026942]
  - [-9.864384121169367e-06, 0.0]
  - [-5.314831702907395e-07, 0.0]
  arclength: 11.86591388065349
  newton_iterations: 6
- parameter: 8.650161114602499
  frequency_hz: 8.6501611146
  initial_state: [0.9901260922330486, -1.133665783861386, 58.75727392355316, 1.9894453100181715]
  metrics:
    stroke_amplitude_deg: 86.22966651668457
    mean_lift_N: 0.03951999006277636
    mean_lift_gf: 4.029917460373967
    mean_drag_N: 0.02225646575642335
    lift_to_drag: 1.7756633283687753
    lift_coefficient: 1.347620446936015
    aero_power_W: 0.1368111308846484
    damping_power_W: 0.0015413018151732637
    input_power_W: 0.13834378753609955
    rotation_amplitude_deg: 67.98568428835503
    alpha_midstroke_deg: 24.625876691291918
    flip_phase_deg: -16.412012571817222
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.21924523460627726, 0.16943354459663426]
    - [0.21924523460627726, -0.16943354459663426]
    - [0.0045154966822287135, 0.0]
    - [5.696545907823244e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.249043687539198e-05}
  stable: true
  collocation_multipliers:
  - [0.21924523460627726, 0.16943354459663426]
  - [0.21924523460627726, -0.16943354459663426]
  - [0.0045154966822287135, 0.0]
  - [5.696545907823244e-10, 0.0]
  arclength: 12.014621526462525
  newton_iterations: 5
- parameter: 8.674463552964417
  frequency_hz: 8.67446355296
  initial_state: [0.9833491710464773, -1.1339091331086586, 59.46964368782721, 2.905332964386838]
  metrics:
    stroke_amplitude_deg: 86.49241102310236
    mean_lift_N: 0.0399503932823679
    mean_lift_gf: 4.073806374487506
    mean_drag_N: 0.02245952351675934
    lift_to_drag: 1.7787729669579517
    lift_coefficient: 1.3464566325792215
    aero_power_W: 0.138991519145247
    damping_power_W: 0.0015544052560800424
    input_power_W: 0.1405589006293118
    rotation_amplitude_deg: 68.00507027505219
    alpha_midstroke_deg: 24.862020381630906
    flip_phase_deg: -16.48335480827011
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.04923519539139781, 0.1858842159348113]
    - [0.04923519539139781, -0.1858842159348113]
    - [6.835872802457635e-05, 0.0]
    - [7.162204640686566e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.231879252528928e-05}
  stable: true
  collocation_multipliers:
  - [0.04923519539139781, 0.1858842159348113]
  - [0.04923519539139781, -0.1858842159348113]
  - [6.835872802457635e-05, 0.0]
  - [7.162204640686566e-08, 0.0]
  arclength: 12.20794146601427
  newton_iterations: 6
- parameter: 8.696540094737106
  frequency_hz: 8.69654009474
  initial_state: [0.9763844527321565, -1.1343134766214436, 60.13721709580945, 4.160081635053955]
  metrics:
    stroke_amplitude_deg: 86.72575039334674
    mean_lift_N: 0.040345120247470875
    mean_lift_gf: 4.114057323089013
    mean_drag_N: 0.022657350919395827
    lift_to_drag: 1.7806636085127425
    lift_coefficient: 1.3455952509549953
    aero_power_W: 0.14107998638813585
    damping_power_W: 0.0015684384065794473
    input_power_W: 0.14264742210591888
    rotation_amplitude_deg: 68.02842769886277
    alpha_midstroke_deg: 24.82456223215139
    flip_phase_deg: -16.5490747078747
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.2735945905079548, 0.09587797170072054]
    - [0.2735945905079548, -0.09587797170072054]
    - [0.021258494471527792, 0.0]
    - [1.0057037172303317e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.029140671532301e-06}
  stable: true
  collocation_multipliers:
  - [0.2735945905079548, 0.09587797170072054]
  - [0.2735945905079548, -0.09587797170072054]
  - [0.021258494471527792, 0.0]
  - [1.0057037172303317e-10, 0.0]
  arclength: 12.401261405566016
  newton_iterations: 6
- parameter: 8.699394937605497
  frequency_hz: 8.69939493761
  initial_state: [0.9754979652976413, -1.1343455529107944, 60.22439051530737, 4.223409657580193]
  metrics:
    stroke_amplitude_deg: 86.75688084533309
    mean_lift_N: 0.04039599433368912
    mean_lift_gf: 4.119245036142732
    mean_drag_N: 0.022682439514034116
    lift_to_drag: 1.780936936201031
    lift_coefficient: 1.345441811024331
    aero_power_W: 0.1413496946111162
    damping_power_W: 0.001570298720456698
    input_power_W: 0.1429183207233966
    rotation_amplitude_deg: 68.03183587995329
    alpha_midstroke_deg: 24.849666328614536
    flip_phase_deg: -16.559710707063676
    flip_duration: 0.136
    floquet_multipliers:
    - [-0.0054382854341209, 0.1654833033493992]
    - [-0.0054382854341209, -0.1654833033493992]
    - [0.0035812143663633885, 0.0]
    - [1.671681729984524e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1703245377044644e-05}
  stable: true
  collocation_multipliers:
  - [-0.0054382854341209, 0.1654833033493992]
  - [-0.0054382854341209, -0.1654833033493992]
  - [0.0035812143663633885, 0.0]
  - [1.671681729984524e-09, 0.0]
  arclength: 12.425426398009984
  newton_iterations: 5
- parameter: 8.703596901426577
  frequency_hz: 8.70359690143
  initial_state: [0.9738559606095247, -1.1345514959120961, 60.356255978227985, 4.74575213296703]
  metrics:
    stroke_amplitude_deg: 86.79604065635866
    mean_lift_N: 0.040471691958165565
    mean_lift_gf: 4.126964045638986
    mean_drag_N: 0.022725858863802167
    lift_to_drag: 1.7808652337724857
    lift_coefficient: 1.3454469083946323
    aero_power_W: 0.1417797188211192
    damping_power_W: 0.0015734623259348879
    input_power_W: 0.1433350254859171
    rotation_amplitude_deg: 68.03672032439076
    alpha_midstroke_deg: 24.87210233988221
    flip_phase_deg: -16.567137691104307
    flip_duration: 0.136
    floquet_multipliers:
    - [0.2749928703067609, 0.09248716024017811]
    - [0.2749928703067609, -0.09248716024017811]
    - [0.01954280352246664, 0.0]
    - [1.0765027007281914e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012666590789968502}
  stable: true
  collocation_multipliers:
  - [0.2749928703067609, 0.09248716024017811]
  - [0.2749928703067609, -0.09248716024017811]
  - [0.01954280352246664, 0.0]
  - [1.0765027007281914e-10, 0.0]
  arclength: 12.456840888187143
  newton_iterations: 5
- parameter: 8.708399171648125
  frequency_hz: 8.70839917165
  initial_state: [0.9730466422948758, -1.1344690525103265, 60.48348372411145, 4.501334820120507]
  metrics:
    stroke_amplitude_deg: 86.85510189663695
    mean_lift_N: 0.04055477642869488
    mean_lift_gf: 4.135436303803529
    mean_drag_N: 0.022752774119533865
    lift_to_drag: 1.7824101894404831
    lift_coefficient: 1.3448915311391327
    aero_power_W: 0.1421425393468748
    damping_power_W: 0.0015749196383810374
    input_power_W: 0.14373467155717318
    rotation_amplitude_deg: 68.03881305147418
    alpha_midstroke_deg: 24.86159664775596
    flip_phase_deg: -16.590087346459132
    flip_duration: 0.136
    floquet_multipliers:
    - [0.12047263938900753, 0.1987603920418771]
    - [0.12047263938900753, -0.1987603920418771]
    - [0.00020917029884246898, 0.0]
    - [1.4840633277169985e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011975240024465413}
  stable: true
  collocation_multipliers:
  - [0.12047263938900753, 0.1987603920418771]
  - [0.12047263938900753, -0.1987603920418771]
  - [0.00020917029884246898, 0.0]
  - [1.4840633277169985e-08, 0.0]
  arclength: 12.477260306802297
  newton_iterations: 10
- parameter: 8.709328499067707
  frequency_hz: 8.70932849907
  initial_state: [0.9726594733168225, -1.1344746162101185, 60.51736105456988, 4.503444610592135]
  metrics:
    stroke_amplitude_deg: 86.86591014801131
    mean_lift_N: 0.040572287814601316
    mean_lift_gf: 4.13722196821558
    mean_drag_N: 0.02276358698595873
    lift_to_drag: 1.7823328036845656
    lift_coefficient: 1.3448504010515312
    aero_power_W: 0.1422493281035465
    damping_power_W: 0.0015758882968641627
    input_power_W: 0.1438371299435647
    rotation_amplitude_deg: 68.0373163369857
    alpha_midstroke_deg: 24.870523228438174
    flip_phase_deg: -16.594459844440127
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.2035327502998191, 0.17503970061829388]
    - [0.2035327502998191, -0.17503970061829388]
    - [0.002341561350376882, 0.0]
    - [1.0130253591538093e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.282661895927238e-05}
  stable: true
  collocation_multipliers:
  - [0.2035327502998191, 0.17503970061829388]
  - [0.2035327502998191, -0.17503970061829388]
  - [0.002341561350376882, 0.0]
  - [1.0130253591538093e-09, 0.0]
  arclength: 12.489511957971388
  newton_iterations: 3
- parameter: 8.710386925437563
  frequency_hz: 8.71038692544
  initial_state: [0.9721053326568495, -1.1345487546166773, 60.55550909570479, 4.687397122588636]
  metrics:
    stroke_amplitude_deg: 86.87502039907544
    mean_lift_N: 0.04059224814294664
    mean_lift_gf: 4.1392573552585885
    mean_drag_N: 0.022777661285785962
    lift_to_drag: 1.782107813161555
    lift_coefficient: 1.3449029375233295
    aero_power_W: 0.1423796836380437
    damping_power_W: 0.0015771250374715176
    input_power_W: 0.14395595132593914
    rotation_amplitude_deg: 68.04204876937398
    alpha_midstroke_deg: 24.842073592581492
    flip_phase_deg: -16.595634255769724
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.20710745903810363, 0.15689029546686623]
    - [0.20710745903810363, -0.15689029546686623]
    - [0.025878600844297224, 0.0]
    - [9.627950183695784e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.955638292084658e-06}
  stable: true
  collocation_multipliers:
  - [0.20710745903810363, 0.15689029546686623]
  - [0.20710745903810363, -0.15689029546686623]
  - [0.025878600844297224, 0.0]
  - [9.627950183695784e-11, 0.0]
  arclength: 12.505439104491208
  newton_iterations: 3
- parameter: 8.712232135952908
  frequency_hz: 8.71223213595
  initial_state: [0.9713854653024506, -1.1346815933320291, 60.60984328041, 4.987492302795115]
  metrics:
    stroke_amplitude_deg: 86.89004773756633
    mean_lift_N: 0.04062457415803507
    mean_lift_gf: 4.142553691427253
    mean_drag_N: 0.022796227843641773
    lift_to_drag: 1.7820744044443257
    lift_coefficient: 1.3449385559380116
    aero_power_W: 0.14256073063932978
    damping_power_W: 0.0015783508913385252
    input_power_W: 0.1441307888967018
    rotation_amplitude_deg: 68.04393785664071
    alpha_midstroke_deg: 24.828044816298412
    flip_phase_deg: -16.596809934094498
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.04445698758998812, 0.19068717540961413]
    - [0.04445698758998812, -0.19068717540961413]
    - [4.7476921650177425e-05, 0.0]
    - [9.168759400735337e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.75354789214597e-05}
  stable: true
  collocation_multipliers:
  - [0.04445698758998812, 0.19068717540961413]
  - [0.04445698758998812, -0.19068717540961413]
  - [4.7476921650177425e-05, 0.0]
  - [9.168759400735337e-08, 0.0]
  arclength: 12.526144394966973
  newton_iterations: 4
- parameter: 8.715638252884093
  frequency_hz: 8.71563825288
  initial_state: [0.9705748171423851, -1.1346703434200835, 60.706334787430926, 4.939440719249972]
  metrics:
    stroke_amplitude_deg: 86.92952575286945
    mean_lift_N: 0.0406843643878356
    mean_lift_gf: 4.14865059809778
    mean_drag_N: 0.022819464112926527
    lift_to_drag: 1.7828799215661315
    lift_coefficient: 1.3446433031740646
    aero_power_W: 0.14284495115163637
    damping_power_W: 0.001579778931577956
    input_power_W: 0.1444336494835049
    rotation_amplitude_deg: 68.04336615761274
    alpha_midstroke_deg: 24.839059948757477
    flip_phase_deg: -16.61147792257721
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.22033036708224996, 0.1680117234889985]
    - [0.22033036708224996, -0.1680117234889985]
    - [0.0010146530033448625, 0.0]
    - [2.2033457733617842e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.17543094872414e-05}
  stable: true
  collocation_multipliers:
  - [0.22033036708224996, 0.1680117234889985]
  - [0.22033036708224996, -0.1680117234889985]
  - [0.0010146530033448625, 0.0]
  - [2.2033457733617842e-09, 0.0]
  arclength: 12.553061272585468
  newton_iterations: 4
- parameter: 8.717643700138103
  frequency_hz: 8.71764370014
  initial_state: [0.9693119707567911, -1.1349087532386868, 60.78271504158968, 5.387067665597199]
  metrics:
    stroke_amplitude_deg: 86.94289425196789
    mean_lift_N: 0.04072214569573823
    mean_lift_gf: 4.152503219319363
    mean_drag_N: 0.022851527094066362
    lift_to_drag: 1.782031700905983
    lift_coefficient: 1.3448591679613395
    aero_power_W: 0.14311613172493587
    damping_power_W: 0.001582594653112883
    input_power_W: 0.14466994303924777
    rotation_amplitude_deg: 68.05365824836437
    alpha_midstroke_deg: 24.85803411758407
    flip_phase_deg: -16.610417973651735
    flip_duration: 0.136
    floquet_multipliers:
    - [0.17432252661995873, 0.17713976968585715]
    - [0.17432252661995873, -0.17713976968585715]
    - [0.015129900075609201, 0.0]
    - [1.6906054562067712e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001989586654719032}
  stable: true
  collocation_multipliers:
  - [0.17432252661995873, 0.17713976968585715]
  - [0.17432252661995873, -0.17713976968585715]
  - [0.015129900075609201, 0.0]
  - [1.6906054562067712e-10, 0.0]
  arclength: 12.588053213489511
  newton_iterations: 4
- parameter: 8.723786361467443
  frequency_hz: 8.72378636147
  initial_state: [0.9678059275101607, -1.1348869329472482, 60.95890990586644, 5.319220738969676]
  metrics:
    stroke_amplitude_deg: 87.01467070044079
    mean_lift_N: 0.04083051471432955
    mean_lift_gf: 4.163553783843571
    mean_drag_N: 0.022894824199205
    lift_to_drag: 1.7833949874027577
    lift_coefficient: 1.3443192603431742
    aero_power_W: 0.1436420287003398
    damping_power_W: 0.0015855263159858433
    input_power_W: 0.14522349336016216
    rotation_amplitude_deg: 68.0536114514534
    alpha_midstroke_deg: 24.821308598608205
    flip_phase_deg: -16.63714255429424
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.14537883691147413, 0.1962358850806385]
    - [0.14537883691147413, -0.1962358850806385]
    - [0.00039078167282810273, 0.0]
    - [7.269309778210046e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7968313318300853e-05}
  stable: true
  collocation_multipliers:
  - [0.14537883691147413, 0.1962358850806385]
  - [0.14537883691147413, -0.1962358850806385]
  - [0.00039078167282810273, 0.0]
  - [7.269309778210046e-09, 0.0]
  arclength: 12.633542736664767
  newton_iterations: 4
- parameter: 8.729710391127075
  frequency_hz: 8.72971039113
  initial_state: [0.9657500839023174, -1.1351334712152956, 61.13851996770884, 5.670033472261967]
  metrics:
    stroke_amplitude_deg: 87.07223259428231
    mean_lift_N: 0.04093536200490133
    mean_lift_gf: 4.174245232051856
    mean_drag_N: 0.022949071025997574
    lift_to_drag: 1.7837481072121921
    lift_coefficient: 1.3441637336227823
    aero_power_W: 0.1442090750811016
    damping_power_W: 0.0015893014113670225
    input_power_W: 0.1457872864025107
    rotation_amplitude_deg: 68.05992957351248
    alpha_midstroke_deg: 24.847563050489246
    flip_phase_deg: -16.651702384734023
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.2513813677912746, 0.13871451472744503]
    - [0.2513813677912746, -0.13871451472744503]
    - [0.002561937291623891, 0.0]
    - [7.965619949296206e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.607035038217097e-05}
  stable: true
  collocation_multipliers:
  - [0.2513813677912746, 0.13871451472744503]
  - [0.2513813677912746, -0.13871451472744503]
  - [0.002561937291623891, 0.0]
  - [7.965619949296206e-10, 0.0]
  arclength: 12.6926791167926
  newton_iterations: 4
- parameter: 8.737978432546884
  frequency_hz: 8.73797843255
  initial_state: [0.9631018906664178, -1.1353490709511274, 61.388823543193965, 5.878975335526488]
  metrics:
    stroke_amplitude_deg: 87.15889985006488
    mean_lift_N: 0.041082352743082334
    mean_lift_gf: 4.189234115939932
    mean_drag_N: 0.023020796235937013
    lift_to_drag: 1.7845756646310094
    lift_coefficient: 1.3437623290405567
    aero_power_W: 0.1449885650546075
    damping_power_W: 0.0015945509161443669
    input_power_W: 0.1465702973853616
    rotation_amplitude_deg: 68.06970524389556
    alpha_midstroke_deg: 24.82011303101702
    flip_phase_deg: -16.6782410545524
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.05586583106930222, 0.1931628462320857]
    - [0.05586583106930222, -0.1931628462320857]
    - [0.0008331655248289022, 0.0]
    - [4.853129841268796e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.745691056743379e-05}
  stable: true
  collocation_multipliers:
  - [0.05586583106930222, 0.1931628462320857]
  - [0.05586583106930222, -0.1931628462320857]
  - [0.0008331655248289022, 0.0]
  - [4.853129841268796e-09, 0.0]
  arclength: 12.769556410958783
  newton_iterations: 4
- parameter: 8.749662883508845
  frequency_hz: 8.74966288351
  initial_state: [0.9596229924606949, -1.1355437680768827, 61.73570634283694, 6.000449725999896]
  metrics:
    stroke_amplitude_deg: 87.2852412723801
    mean_lift_N: 0.041289484664328496
    mean_lift_gf: 4.2103556937719295
    mean_drag_N: 0.023115115926224117
    lift_to_drag: 1.786254708655194
    lift_coefficient: 1.3430363258376623
    aero_power_W: 0.1460539953123916
    damping_power_W: 0.0016012504473741696
    input_power_W: 0.14765966803913078
    rotation_amplitude_deg: 68.0783035310454
    alpha_midstroke_deg: 24.852541333824128
    flip_phase_deg: -16.719735630599363
    flip_duration: 0.135
    floquet_multipliers:
    - [0.273992131834097, 0.07306386772049095]
    - [0.273992131834097, -0.07306386772049095]
    - [0.026788494433295985, 0.0]
    - [7.001150036319603e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9949135222420417e-05}
  stable: true
  collocation_multipliers:
  - [0.273992131834097, 0.07306386772049095]
  - [0.273992131834097, -0.07306386772049095]
  - [0.026788494433295985, 0.0]
  - [7.001150036319603e-11, 0.0]
  arclength: 12.869496893374821
  newton_iterations: 5
- parameter: 8.764101392814132
  frequency_hz: 8.76410139281
  initial_state: [0.9545823544257375, -1.1360737571858035, 62.18398054156179, 6.050227067896324]
  metrics:
    stroke_amplitude_deg: 87.42867378609809
    mean_lift_N: 0.041545859343852284
    mean_lift_gf: 4.236498635502673
    mean_drag_N: 0.023245207772032865
    lift_to_drag: 1.787287072298729
    lift_coefficient: 1.3425106815355121
    aero_power_W: 0.14744665792469636
    damping_power_W: 0.001610802678665005
    input_power_W: 0.14904691532108807
    rotation_amplitude_deg: 68.09422421943067
    alpha_midstroke_deg: 24.861332203196852
    flip_phase_deg: -16.760440040684063
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.1856474361584789, 0.16367225756649592]
    - [0.1856474361584789, -0.16367225756649592]
    - [0.014305397848218713, 0.0]
    - [1.7581148991361218e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.075142917630149e-05}
  stable: true
  collocation_multipliers:
  - [0.1856474361584789, 0.16367225756649592]
  - [0.1856474361584789, -0.16367225756649592]
  - [0.014305397848218713, 0.0]
  - [1.7581148991361218e-10, 0.0]
  arclength: 12.999419520515671
  newton_iterations: 7
- parameter: 8.773020257008111
  frequency_hz: 8.77302025701
  initial_state: [0.9517978988853105, -1.1362684055031853, 62.45183152981766, 5.95501393379346]
  metrics:
    stroke_amplitude_deg: 87.5222186858052
    mean_lift_N: 0.041703684819457354
    mean_lift_gf: 4.252592355132217
    mean_drag_N: 0.02331882268641379
    lift_to_drag: 1.7884129649373384
    lift_coefficient: 1.3419987137886045
    aero_power_W: 0.14826703107458736
    damping_power_W: 0.0016159687890070565
    input_power_W: 0.14988275725440647
    rotation_amplitude_deg: 68.09914227049326
    alpha_midstroke_deg: 24.827124646202527
    flip_phase_deg: -16.789431455790535
    flip_duration: 0.1345
    floquet_multipliers:
    - [-0.014497234421312958, 0.17317191736557622]
    - [-0.014497234421312958, -0.17317191736557622]
    - [0.004615060029559734, 0.0]
    - [1.0182019946286678e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6186597603677002e-06}
  stable: true
  collocation_multipliers:
  - [-0.014497234421312958, 0.17317191736557622]
  - [-0.014497234421312958, -0.17317191736557622]
  - [0.004615060029559734, 0.0]
  - [1.0182019946286678e-09, 0.0]
  arclength: 13.07737309680018
  newton_iterations: 6
- parameter: 8.786890372480112
  frequency_hz: 8.78689037248
  initial_state: [0.9472058241116191, -1.1366386794345955, 62.87631098896657, 5.576846723394645]
  metrics:
    stroke_amplitude_deg: 87.66265747282212
    mean_lift_N: 0.04194917662801524
    mean_lift_gf: 4.277625552866192
    mean_drag_N: 0.023436092474174823
    lift_to_drag: 1.7899390299061473
    lift_coefficient: 1.3413321429496083
    aero_power_W: 0.149565706556638
    damping_power_W: 0.0016243622036150262
    input_power_W: 0.15119523442980676
    rotation_amplitude_deg: 68.11324974584033
    alpha_midstroke_deg: 24.853017890462798
    flip_phase_deg: -16.83043309791324
    flip_duration: 0.13425
    floquet_multipliers:
    - [-0.016109781626325776, 0.15424443406167507]
    - [-0.016109781626325776, -0.15424443406167507]
    - [0.004296599078828701, 0.0]
    - [1.3977786081415211e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4165558016468254e-05}
  stable: true
  collocation_multipliers:
  - [-0.016109781626325776, 0.15424443406167507]
  - [-0.016109781626325776, -0.15424443406167507]
  - [0.004296599078828701, 0.0]
  - [1.3977786081415211e-09, 0.0]
  arclength: 13.155326673084689
  newton_iterations: 6
- parameter: 8.799955059649088
  frequency_hz: 8.79995505965
  initial_state: [0.9425136845690801, -1.1370731834116339, 63.28867161766428, 4.691407770320913]
  metrics:
    stroke_amplitude_deg: 87.78701477020806
    mean_lift_N: 0.04217952844827676
    mean_lift_gf: 4.301114901447156
    mean_drag_N: 0.02355210497999386
    lift_to_drag: 1.7909027020771946
    lift_coefficient: 1.3408889780536086
    aero_power_W: 0.15081712406567443
    damping_power_W: 0.0016326688213692659
    input_power_W: 0.15244492159493112
    rotation_amplitude_deg: 68.12564804811798
    alpha_midstroke_deg: 24.84782430387722
    flip_phase_deg: -16.863402641206235
    flip_duration: 0.134
    floquet_multipliers:
    - [-0.009459071210389615, 0.15427573101944625]
    - [-0.009459071210389615, -0.15427573101944625]
    - [0.0034952401089900216, 0.0]
    - [1.6635565362590483e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.195444007986841e-05}
  stable: true
  collocation_multipliers:
  - [-0.009459071210389615, 0.15427573101944625]
  - [-0.009459071210389615, -0.15427573101944625]
  - [0.0034952401089900216, 0.0]
  - [1.6635565362590483e-09, 0.0]
  arclength: 13.233280249369198
  newton_iterations: 6
- parameter: 8.812336789301424
  frequency_hz: 8.8123367893
  initial_state: [0.9378941478838445, -1.137412581848387, 63.68726762123592, 3.4652058840614703]
  metrics:
    stroke_amplitude_deg: 87.90260737182017
    mean_lift_N: 0.0423976824152842
    mean_lift_gf: 4.3233604151554506
    mean_drag_N: 0.023664751417964272
    lift_to_drag: 1.7915963563893376
    lift_coefficient: 1.340506735972956
    aero_power_W: 0.1520203933017846
    damping_power_W: 0.0016408482772462762
    input_power_W: 0.15364001982105435
    rotation_amplitude_deg: 68.13918128433424
    alpha_midstroke_deg: 24.83991304462244
    flip_phase_deg: -16.893649747686315
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.016219689200672953, 0.1672924518506003]
    - [0.016219689200672953, -0.1672924518506003]
    - [0.0009849110387705263, 0.0]
    - [4.912185388516916e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013812649855969873}
  stable: true
  collocation_multipliers:
  - [0.016219689200672953, 0.1672924518506003]
  - [0.016219689200672953, -0.1672924518506003]
  - [0.0009849110387705263, 0.0]
  - [4.912185388516916e-09, 0.0]
  arclength: 13.311233825653707
  newton_iterations: 6
- parameter: 8.823662983392904
  frequency_hz: 8.82366298339
  initial_state: [0.9342944402796761, -1.1375417576581377, 64.02600489058793, 2.8536225377596978]
  metrics:
    stroke_amplitude_deg: 88.01632588045032
    mean_lift_N: 0.04259687706279561
    mean_lift_gf: 4.343672616316031
    mean_drag_N: 0.023753956021422856
    lift_to_drag: 1.793254017325745
    lift_coefficient: 1.3398804068196044
    aero_power_W: 0.15304420052973516
    damping_power_W: 0.0016468100512083035
    input_power_W: 0.1546905549613614
    rotation_amplitude_deg: 68.14725414213163
    alpha_midstroke_deg: 24.819795904619443
    flip_phase_deg: -16.92386715371435
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.5842200307128254, 0.0]
    - [0.17949999212948275, 0.0]
    - [0.0028598228225841724, 0.0]
    - [4.642810899358174e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.945361351853644e-06}
  stable: true
  collocation_multipliers:
  - [0.5842200307128254, 0.0]
  - [0.17949999212948275, 0.0]
  - [0.0028598228225841724, 0.0]
  - [4.642810899358174e-10, 0.0]
  arclength: 13.389187401938216
  newton_iterations: 5
- parameter: 8.837207764062626
  frequency_hz: 8.83720776406
  initial_state: [0.9298068743513667, -1.1376786734426338, 64.4368928171337, 1.9685356828220617]
  metrics:
    stroke_amplitude_deg: 88.14933146570135
    mean_lift_N: 0.042835822689012495
    mean_lift_gf: 4.368038289223383
    mean_drag_N: 0.023864906264466627
    lift_to_drag: 1.794929433801816
    lift_coefficient: 1.3392187054545408
    aero_power_W: 0.15428405624487707
    damping_power_W: 0.0016540177987077456
    input_power_W: 0.15595712058625527
    rotation_amplitude_deg: 68.15322448424422
    alpha_midstroke_deg: 24.819741350332666
    flip_phase_deg: -16.954548560144552
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.20372696479809688, 0.16240127935898044]
    - [0.20372696479809688, -0.16240127935898044]
    - [2.234735613011658e-05, 0.0]
    - [9.00381773864806e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012212679099782238}
  stable: true
  collocation_multipliers:
  - [0.20372696479809688, 0.16240127935898044]
  - [0.20372696479809688, -0.16240127935898044]
  - [2.234735613011658e-05, 0.0]
  - [9.00381773864806e-08, 0.0]
  arclength: 13.490527051108078
  newton_iterations: 6
- parameter: 8.84648257444327
  frequency_hz: 8.84648257444
  initial_state: [0.925953264490156, -1.1377792403067037, 64.74803201073736, 0.3403256961285109]
  metrics:
    stroke_amplitude_deg: 88.22787095656463
    mean_lift_N: 0.042998209256711606
    mean_lift_gf: 4.384597110808646
    mean_drag_N: 0.023954111916001143
    lift_to_drag: 1.79502414481036
    lift_coefficient: 1.3390909923632728
    aero_power_W: 0.1552146426764528
    damping_power_W: 0.0016606508225506455
    input_power_W: 0.15686618974544914
    rotation_amplitude_deg: 68.16839941960339
    alpha_midstroke_deg: 24.796595940457493
    flip_phase_deg: -16.97236923504507
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.10035917366155767, 0.17822010133709257]
    - [0.10035917366155767, -0.17822010133709257]
    - [-1.3247258539391828e-06, 1.2178275254974747e-06]
    - [-1.3247258539391828e-06, -1.2178275254974747e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.803515447834084e-05}
  stable: true
  collocation_multipliers:
  - [0.10035917366155767, 0.17822010133709257]
  - [0.10035917366155767, -0.17822010133709257]
  - [-1.3247258539391828e-06, 1.2178275254974747e-06]
  - [-1.3247258539391828e-06, -1.2178275254974747e-06]
  arclength: 13.59186670027794
  newton_iterations: 5
- parameter: 8.860836402978293
  frequency_hz: 8.86083640298
  initial_state: [0.9207895288007065, -1.1377898470644443, 65.19183034804722, -0.9283630610250544]
  metrics:
    stroke_amplitude_deg: 88.35992314240272
    mean_lift_N: 0.04325094740769325
    mean_lift_gf: 4.41036922982805
    mean_drag_N: 0.024077608610529398
    lift_to_drag: 1.7963140819881567
    lift_coefficient: 1.338591616737322
    aero_power_W: 0.15655719946227148
    damping_power_W: 0.0016686443552213158
    input_power_W: 0.15822116694904625
    rotation_amplitude_deg: 68.17940438492344
    alpha_midstroke_deg: 24.824388821506822
    flip_phase_deg: -16.99587979195925
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.11339549030100138, 0.17648610370237233]
    - [0.11339549030100138, -0.17648610370237233]
    - [0.001331451734161816, 0.0]
    - [2.244825594685531e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9559056709816953e-05}
  stable: true
  collocation_multipliers:
  - [0.11339549030100138, 0.17648610370237233]
  - [0.11339549030100138, -0.17648610370237233]
  - [0.001331451734161816, 0.0]
  - [2.244825594685531e-09, 0.0]
  arclength: 13.723608244198761
  newton_iterations: 4
- parameter: 8.880117112820493
  frequency_hz: 8.88011711282
  initial_state: [0.9138463134262474, -1.1376480115267185, 65.78028664016358, -2.8829395981598167]
  metrics:
    stroke_amplitude_deg: 88.52939696614833
    mean_lift_N: 0.04358796835437337
    mean_lift_gf: 4.444735802172339
    mean_drag_N: 0.0242405199156108
    lift_to_drag: 1.7981449451627844
    lift_coefficient: 1.3380329223803964
    aero_power_W: 0.15832632681968067
    damping_power_W: 0.0016783650537318898
    input_power_W: 0.16001408240110718
    rotation_amplitude_deg: 68.19052458716804
    alpha_midstroke_deg: 24.7964965830739
    flip_phase_deg: -17.018693828245326
    flip_duration: 0.133
    floquet_multipliers:
    - [0.14270978418707164, 0.1779810736478036]
    - [0.14270978418707164, -0.1779810736478036]
    - [0.006695326248525602, 0.0]
    - [3.265960686941481e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.868563287495045e-05}
  stable: true
  collocation_multipliers:
  - [0.14270978418707164, 0.1779810736478036]
  - [0.14270978418707164, -0.1779810736478036]
  - [0.006695326248525602, 0.0]
  - [3.265960686941481e-10, 0.0]
  arclength: 13.89487225129583
  newton_iterations: 5
- parameter: 8.905581144322976
  frequency_hz: 8.90558114432
  initial_state: [0.9040630917192057, -1.1372011929419639, 66.55841838470948, -5.0023507370615805]
  metrics:
    stroke_amplitude_deg: 88.73949016747541
    mean_lift_N: 0.044032903716812524
    mean_lift_gf: 4.490106582452981
    mean_drag_N: 0.024466700400656283
    lift_to_drag: 1.799707479788791
    lift_coefficient: 1.3376161634247148
    aero_power_W: 0.16070368664741597
    damping_power_W: 0.001691445026506823
    input_power_W: 0.16239867687587498
    rotation_amplitude_deg: 68.21299918786623
    alpha_midstroke_deg: 24.784770524292906
    flip_phase_deg: -17.029764070073313
    flip_duration: 0.133
    floquet_multipliers:
    - [0.09395955398656014, 0.1624461741854258]
    - [0.09395955398656014, -0.1624461741854258]
    - [-1.2812012149995887e-06, 1.204957742102743e-06]
    - [-1.2812012149995887e-06, -1.204957742102743e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1830239139791475e-05}
  stable: true
  collocation_multipliers:
  - [0.09395955398656014, 0.1624461741854258]
  - [0.09395955398656014, -0.1624461741854258]
  - [-1.2812012149995887e-06, 1.204957742102743e-06]
  - [-1.2812012149995887e-06, -1.204957742102743e-06]
  arclength: 14.117515460522018
  newton_iterations: 5
- parameter: 8.940746321809385
  frequency_hz: 8.94074632181
  initial_state: [0.8900994768178834, -1.136122132613185, 67.59977814335998, -6.380307368928598]
  metrics:
    stroke_amplitude_deg: 89.01067643462046
    mean_lift_N: 0.04464019180201752
    mean_lift_gf: 4.5520327330961665
    mean_drag_N: 0.024777083300820135
    lift_to_drag: 1.8016725883364932
    lift_coefficient: 1.3372323511520297
    aero_power_W: 0.16396636512767798
    damping_power_W: 0.001708904022007872
    input_power_W: 0.16566732700638476
    rotation_amplitude_deg: 68.23938941206768
    alpha_midstroke_deg: 24.79178126065436
    flip_phase_deg: -17.0400591773998
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.31229410759875975, 0.04375118602476884]
    - [0.31229410759875975, -0.04375118602476884]
    - [0.03280984278133225, 0.0]
    - [3.453174046605878e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.794031173564454e-05}
  stable: true
  collocation_multipliers:
  - [0.31229410759875975, 0.04375118602476884]
  - [0.31229410759875975, -0.04375118602476884]
  - [0.03280984278133225, 0.0]
  - [3.453174046605878e-11, 0.0]
  arclength: 14.406951632516062
  newton_iterations: 7
- parameter: 8.960818768236104
  frequency_hz: 8.96081876824
  initial_state: [0.8819471556548555, -1.1354778671842438, 68.1753966122855, -5.8991048725664275]
  metrics:
    stroke_amplitude_deg: 89.1606372499121
    mean_lift_N: 0.04498431532862349
    mean_lift_gf: 4.587123567030892
    mean_drag_N: 0.02495228626829378
    lift_to_drag: 1.802813371285496
    lift_coefficient: 1.3370017344120269
    aero_power_W: 0.16581954677585192
    damping_power_W: 0.0017185669132775462
    input_power_W: 0.16753187117385773
    rotation_amplitude_deg: 68.24956480251932
    alpha_midstroke_deg: 24.792605112594785
    flip_phase_deg: -17.04885494873682
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.15249878531938338, 0.17708838794980547]
    - [0.15249878531938338, -0.17708838794980547]
    - [0.011062731083866528, 0.0]
    - [1.8212526532868598e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7261657904231915e-05}
  stable: true
  collocation_multipliers:
  - [0.15249878531938338, 0.17708838794980547]
  - [0.15249878531938338, -0.17708838794980547]
  - [0.011062731083866528, 0.0]
  - [1.8212526532868598e-10, 0.0]
  arclength: 14.580613335712489
  newton_iterations: 5
- parameter: 8.985525920343054
  frequency_hz: 8.98552592034
  initial_state: [0.8717312118436243, -1.1347969595968364, 68.86495601887007, -4.065431003243713]
  metrics:
    stroke_amplitude_deg: 89.34154756342929
    mean_lift_N: 0.045403600551211516
    mean_lift_gf: 4.629878760964398
    mean_drag_N: 0.025165362484607122
    lift_to_drag: 1.8042100756141901
    lift_coefficient: 1.3366229714819466
    aero_power_W: 0.16811501425484776
    damping_power_W: 0.0017314094962339738
    input_power_W: 0.1698276746423939
    rotation_amplitude_deg: 68.27623017064624
    alpha_midstroke_deg: 24.80185563426151
    flip_phase_deg: -17.070095760446502
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.24922868315890442, 0.1292373875424055]
    - [0.24922868315890442, -0.1292373875424055]
    - [0.009272194355220559, 0.0]
    - [1.4108995957588812e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011040078554520025}
  stable: true
  collocation_multipliers:
  - [0.24922868315890442, 0.1292373875424055]
  - [0.24922868315890442, -0.1292373875424055]
  - [0.009272194355220559, 0.0]
  - [1.4108995957588812e-10, 0.0]
  arclength: 14.806373549867844
  newton_iterations: 4
- parameter: 9.002615353866334
  frequency_hz: 9.00261535387
  initial_state: [0.8649069166779393, -1.1345554524302435, 69.33035039628311, -2.5604353705825327]
  metrics:
    stroke_amplitude_deg: 89.46811849053968
    mean_lift_N: 0.04569277477019973
    mean_lift_gf: 4.659366324912149
    mean_drag_N: 0.02530495554477082
    lift_to_drag: 1.8056848465652404
    lift_coefficient: 1.3362450366007987
    aero_power_W: 0.1696556882309532
    damping_power_W: 0.0017391870319374077
    input_power_W: 0.17139405448776102
    rotation_amplitude_deg: 68.28493728678185
    alpha_midstroke_deg: 24.807200252327554
    flip_phase_deg: -17.087401878450244
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.06164114008108827, 0.1456822170253736]
    - [0.06164114008108827, -0.1456822170253736]
    - [4.733950437170694e-06, 0.0]
    - [8.297027967532869e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.78881914570788e-06}
  stable: true
  collocation_multipliers:
  - [0.06164114008108827, 0.1456822170253736]
  - [0.06164114008108827, -0.1456822170253736]
  - [4.733950437170694e-06, 0.0]
  - [8.297027967532869e-07, 0.0]
  arclength: 14.953117689068826
  newton_iterations: 6
- parameter: 9.019055363189576
  frequency_hz: 9.01905536319
  initial_state: [0.8579034769494723, -1.1344272137240978, 69.77757014807997, -0.4676243553186545]
  metrics:
    stroke_amplitude_deg: 89.58530033460929
    mean_lift_N: 0.045968191669476244
    mean_lift_gf: 4.687451032664186
    mean_drag_N: 0.0254434278981808
    lift_to_drag: 1.8066823327985204
    lift_coefficient: 1.335901313843328
    aero_power_W: 0.17117798056195327
    damping_power_W: 0.001747753837515169
    input_power_W: 0.1729268929142781
    rotation_amplitude_deg: 68.29221724761659
    alpha_midstroke_deg: 24.784410560975097
    flip_phase_deg: -17.11057795201155
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.238501553615817, 0.12309756394314154]
    - [0.238501553615817, -0.12309756394314154]
    - [0.0011941011243702033, 0.0]
    - [1.1708007212962578e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.699448478684779e-06}
  stable: true
  collocation_multipliers:
  - [0.238501553615817, 0.12309756394314154]
  - [0.238501553615817, -0.12309756394314154]
  - [0.0011941011243702033, 0.0]
  - [1.1708007212962578e-09, 0.0]
  arclength: 15.099861828269807
  newton_iterations: 5
- parameter: 9.041394772013668
  frequency_hz: 9.04139477201
  initial_state: [0.8489413860654109, -1.1345457537289056, 70.37597058853926, 1.8427094414310006]
  metrics:
    stroke_amplitude_deg: 89.74917016721167
    mean_lift_N: 0.046341703273123994
    mean_lift_gf: 4.725538616461686
    mean_drag_N: 0.025618808445830827
    lift_to_drag: 1.8088937809543435
    lift_coefficient: 1.335219958753821
    aero_power_W: 0.17317761308804624
    damping_power_W: 0.0017580377941200992
    input_power_W: 0.1749674936690762
    rotation_amplitude_deg: 68.30678795478384
    alpha_midstroke_deg: 24.780490370057525
    flip_phase_deg: -17.144712766366897
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.2701954337150015, 0.06729907228665541]
    - [0.2701954337150015, -0.06729907228665541]
    - [1.7178444181593872e-07, 1.103418960486992e-06]
    - [1.7178444181593872e-07, -1.103418960486992e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018199258754940132}
  stable: true
  collocation_multipliers:
  - [0.2701954337150015, 0.06729907228665541]
  - [0.2701954337150015, -0.06729907228665541]
  - [1.7178444181593872e-07, 1.103418960486992e-06]
  - [1.7178444181593872e-07, -1.103418960486992e-06]
  arclength: 15.290629209231081
  newton_iterations: 6
- parameter: 9.05916700821646
  frequency_hz: 9.05916700822
  initial_state: [0.8402447570822995, -1.1351057249602348, 70.86589132384587, 5.127771696273227]
  metrics:
    stroke_amplitude_deg: 89.86095609696467
    mean_lift_N: 0.046634179386183354
    mean_lift_gf: 4.7553628799012255
    mean_drag_N: 0.025780604175723244
    lift_to_drag: 1.8088862102811867
    lift_coefficient: 1.3350523877864238
    aero_power_W: 0.17492908848135147
    damping_power_W: 0.0017703456227220618
    input_power_W: 0.17667659358825005
    rotation_amplitude_deg: 68.32921864520627
    alpha_midstroke_deg: 24.793128110232047
    flip_phase_deg: -17.174863595761778
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.029010454929066697, 0.1280285471146998]
    - [0.029010454929066697, -0.1280285471146998]
    - [2.132728161727745e-05, 0.0]
    - [2.555080105209485e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012927867443895087}
  stable: true
  collocation_multipliers:
  - [0.029010454929066697, 0.1280285471146998]
  - [0.029010454929066697, -0.1280285471146998]
  - [2.132728161727745e-05, 0.0]
  - [2.555080105209485e-07, 0.0]
  arclength: 15.481396590192356
  newton_iterations: 7
- parameter: 9.075205753041358
  frequency_hz: 9.07520575304
  initial_state: [0.8335529692998835, -1.1356153251312546, 71.2999250905363, 6.522541002481655]
  metrics:
    stroke_amplitude_deg: 89.97401224583133
    mean_lift_N: 0.04689915860606776
    mean_lift_gf: 4.782383240563063
    mean_drag_N: 0.02590594945381492
    lift_to_drag: 1.8103624686552986
    lift_coefficient: 1.3345365942693195
    aero_power_W: 0.1763687509298916
    damping_power_W: 0.0017779835221847131
    input_power_W: 0.17814626712024945
    rotation_amplitude_deg: 68.33817610289292
    alpha_midstroke_deg: 24.79313210071691
    flip_phase_deg: -17.20322477290061
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.031030291737332155, 0.13329354986841652]
    - [0.031030291737332155, -0.13329354986841652]
    - [0.000250111806448472, 0.0]
    - [1.9651136922218625e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6233040659242055e-06}
  stable: true
  collocation_multipliers:
  - [0.031030291737332155, 0.13329354986841652]
  - [0.031030291737332155, -0.13329354986841652]
  - [0.000250111806448472, 0.0]
  - [1.9651136922218625e-08, 0.0]
  arclength: 15.59585701876912
  newton_iterations: 5
- parameter: 9.094661919477735
  frequency_hz: 9.09466191948
  initial_state: [0.8243864122936011, -1.136683681420686, 71.85051965522649, 7.830546983187197]
  metrics:
    stroke_amplitude_deg: 90.0969343987393
    mean_lift_N: 0.047216579124500835
    mean_lift_gf: 4.8147511254608695
    mean_drag_N: 0.026071381590986493
    lift_to_drag: 1.8110501340222318
    lift_coefficient: 1.3341785158903203
    aero_power_W: 0.17821391547457852
    damping_power_W: 0.0017898407272981648
    input_power_W: 0.17997732615243908
    rotation_amplitude_deg: 68.3574732436627
    alpha_midstroke_deg: 24.789804588044955
    flip_phase_deg: -17.23741135578238
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.0493592504303952, 0.14562351153268985]
    - [0.0493592504303952, -0.14562351153268985]
    - [0.0001624135378626337, 0.0]
    - [2.3606616624260825e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001468521063326198}
  stable: true
  collocation_multipliers:
  - [0.0493592504303952, 0.14562351153268985]
  - [0.0493592504303952, -0.14562351153268985]
  - [0.0001624135378626337, 0.0]
  - [2.3606616624260825e-08, 0.0]
  arclength: 15.744655575918914
  newton_iterations: 6
- parameter: 9.114225024781364
  frequency_hz: 9.11422502478
  initial_state: [0.8168444065042983, -1.1372332281552933, 72.38163794684998, 7.810035529342864]
  metrics:
    stroke_amplitude_deg: 90.24150177600062
    mean_lift_N: 0.04753885297515047
    mean_lift_gf: 4.847613912513495
    mean_drag_N: 0.026208259969841205
    lift_to_drag: 1.8138881799041657
    lift_coefficient: 1.3332424960958944
    aero_power_W: 0.17988558071929667
    damping_power_W: 0.0017974240096367
    input_power_W: 0.18172836299067668
    rotation_amplitude_deg: 68.36472556715452
    alpha_midstroke_deg: 24.767631823999615
    flip_phase_deg: -17.279210459104775
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.22512122773751644, 0.11350485265258235]
    - [0.22512122773751644, -0.11350485265258235]
    - [0.0021118005290549457, 0.0]
    - [6.629385450665685e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002495937397820716}
  stable: true
  collocation_multipliers:
  - [0.22512122773751644, 0.11350485265258235]
  - [0.22512122773751644, -0.11350485265258235]
  - [0.0021118005290549457, 0.0]
  - [6.629385450665685e-10, 0.0]
  arclength: 15.893454133068708
  newton_iterations: 5
- parameter: 9.130722493482358
  frequency_hz: 9.13072249348
  initial_state: [0.8079480195014249, -1.1383866254408879, 72.89690709749853, 6.1492991598930535]
  metrics:
    stroke_amplitude_deg: 90.3281670092552
    mean_lift_N: 0.04780176566302499
    mean_lift_gf: 4.874423545555821
    mean_drag_N: 0.026362647651818158
    lift_to_drag: 1.813238423331438
    lift_coefficient: 1.333213883834785
    aero_power_W: 0.1815396524636576
    damping_power_W: 0.0018099441675597946
    input_power_W: 0.18331826826890046
    rotation_amplitude_deg: 68.38957806647535
    alpha_midstroke_deg: 24.789972992937162
    flip_phase_deg: -17.305364555247632
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.11116848386095496, 0.16174961780088576]
    - [0.11116848386095496, -0.16174961780088576]
    - [0.0004281225875838375, 0.0]
    - [5.298667722175418e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017089601932626135}
  stable: true
  collocation_multipliers:
  - [0.11116848386095496, 0.16174961780088576]
  - [0.11116848386095496, -0.16174961780088576]
  - [0.0004281225875838375, 0.0]
  - [5.298667722175418e-09, 0.0]
  arclength: 16.08689225736344
  newton_iterations: 5
- parameter: 9.158519342187692
  frequency_hz: 9.15851934219
  initial_state: [0.7957561021311936, -1.1391201632554737, 73.70462766602805, 2.7147520098994518]
  metrics:
    stroke_amplitude_deg: 90.50846933517872
    mean_lift_N: 0.0482496932040189
    mean_lift_gf: 4.920099443134903
    mean_drag_N: 0.026570697828228424
    lift_to_drag: 1.8158986081561979
    lift_coefficient: 1.3322267601847624
    aero_power_W: 0.18400858612851995
    damping_power_W: 0.0018233525064897454
    input_power_W: 0.18584616982405472
    rotation_amplitude_deg: 68.40163309175644
    alpha_midstroke_deg: 24.758034288292116
    flip_phase_deg: -17.361769525926764
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.4982420357010887, 0.0]
    - [0.1744395980371677, 0.0]
    - [0.0026415829410827234, 0.0]
    - [3.65795378720281e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.657510003300052e-05}
  stable: true
  collocation_multipliers:
  - [0.4982420357010887, 0.0]
  - [0.1744395980371677, 0.0]
  - [0.0026415829410827234, 0.0]
  - [3.65795378720281e-10, 0.0]
  arclength: 16.338361818946595
  newton_iterations: 5
- parameter: 9.16551160261569
  frequency_hz: 9.16551160262
  initial_state: [0.7919416040554468, -1.1392482753648894, 73.93020580229783, 0.768768156737543]
  metrics:
    stroke_amplitude_deg: 90.54163955454887
    mean_lift_N: 0.048358541048662614
    mean_lift_gf: 4.931198834327993
    mean_drag_N: 0.026633706625615126
    lift_to_drag: 1.8156894843226026
    lift_coefficient: 1.3322190174962552
    aero_power_W: 0.1846904673374023
    damping_power_W: 0.0018282902918225388
    input_power_W: 0.18650633250808318
    rotation_amplitude_deg: 68.40750807351345
    alpha_midstroke_deg: 24.779245437580272
    flip_phase_deg: -17.37185102841428
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.42341273598474344, 0.0]
    - [0.18467963281689626, 0.0]
    - [0.00799993296324962, 0.0]
    - [1.3396561924914764e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.662037140810941e-05}
  stable: true
  collocation_multipliers:
  - [0.42341273598474344, 0.0]
  - [0.18467963281689626, 0.0]
  - [0.00799993296324962, 0.0]
  - [1.3396561924914764e-10, 0.0]
  arclength: 16.420089426461118
  newton_iterations: 5
- parameter: 9.178495482499407
  frequency_hz: 9.1784954825
  initial_state: [0.7863656661898334, -1.1392599507675676, 74.30139326321279, -1.0358031346477772]
  metrics:
    stroke_amplitude_deg: 90.62632166206843
    mean_lift_N: 0.04856701146878492
    mean_lift_gf: 4.952456901060497
    mean_drag_N: 0.02672608833337095
    lift_to_drag: 1.8172136102739276
    lift_coefficient: 1.3316872695188464
    aero_power_W: 0.18582068925775666
    damping_power_W: 0.0018341859716244197
    input_power_W: 0.1876736564290492
    rotation_amplitude_deg: 68.41581071845864
    alpha_midstroke_deg: 24.796315362232235
    flip_phase_deg: -17.39992001218884
    flip_duration: 0.133
    floquet_multipliers:
    - [0.11972566755430308, 0.15935039511150645]
    - [0.11972566755430308, -0.15935039511150645]
    - [8.90844313700394e-05, 0.0]
    - [2.3497409741526652e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010007371319707424}
  stable: true
  collocation_multipliers:
  - [0.11972566755430308, 0.15935039511150645]
  - [0.11972566755430308, -0.15935039511150645]
  - [8.90844313700394e-05, 0.0]
  - [2.3497409741526652e-08, 0.0]
  arclength: 16.52633531623
  newton_iterations: 6
- parameter: 9.187692486917374
  frequency_hz: 9.18769248692
  initial_state: [0.7812471918662814, -1.1390496283584461, 74.59517926678241, -3.6298330481183436]
  metrics:
    stroke_amplitude_deg: 90.66773029187372
    mean_lift_N: 0.04870903805768219
    mean_lift_gf: 4.966939582597746
    mean_drag_N: 0.026808776969085055
    lift_to_drag: 1.8169063853174559
    lift_coefficient: 1.3316918263859874
    aero_power_W: 0.1867203126570346
    damping_power_W: 0.0018408746592477358
    input_power_W: 0.18854007345833285
    rotation_amplitude_deg: 68.4250590342682
    alpha_midstroke_deg: 24.74692439733461
    flip_phase_deg: -17.412675649948046
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5834920524451721, 0.0]
    - [0.15695895851000916, 0.0]
    - [0.008424187509307506, 0.0]
    - [1.006780545279921e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011198604923715772}
  stable: true
  collocation_multipliers:
  - [0.5834920524451721, 0.0]
  - [0.15695895851000916, 0.0]
  - [0.008424187509307506, 0.0]
  - [1.006780545279921e-10, 0.0]
  arclength: 16.632581205998882
  newton_iterations: 4
- parameter: 9.2024593515517
  frequency_hz: 9.20245935155
  initial_state: [0.7740030623200796, -1.13858344355755, 75.02864052925052, -6.003293753542476]
  metrics:
    stroke_amplitude_deg: 90.74977248675182
    mean_lift_N: 0.04894063511884615
    mean_lift_gf: 4.990555910412439
    mean_drag_N: 0.02692597201579491
    lift_to_drag: 1.8175995685554946
    lift_coefficient: 1.3313224844544718
    aero_power_W: 0.18807425876837114
    damping_power_W: 0.001849397878473718
    input_power_W: 0.18989466399427518
    rotation_amplitude_deg: 68.43999782653803
    alpha_midstroke_deg: 24.777381244153013
    flip_phase_deg: -17.440714960103975
    flip_duration: 0.133
    floquet_multipliers:
    - [0.4016391891801491, 0.0]
    - [0.19079518200768425, 0.0]
    - [0.0033902834167260118, 0.0]
    - [3.112664058880012e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015267755270126742}
  stable: true
  collocation_multipliers:
  - [0.4016391891801491, 0.0]
  - [0.19079518200768425, 0.0]
  - [0.0033902834167260118, 0.0]
  - [3.112664058880012e-10, 0.0]
  arclength: 16.77070086269843
  newton_iterations: 5
- parameter: 9.222419313565732
  frequency_hz: 9.22241931357
  initial_state: [0.7648339179121323, -1.1378354197448561, 75.5812625599506, -7.781398744233733]
  metrics:
    stroke_amplitude_deg: 90.86777546896478
    mean_lift_N: 0.04925467950697897
    mean_lift_gf: 5.0225795258298165
    mean_drag_N: 0.02707120451213455
    lift_to_drag: 1.8194491303444134
    lift_coefficient: 1.3306092788442372
    aero_power_W: 0.18982493325649896
    damping_power_W: 0.0018589973391916277
    input_power_W: 0.1916904767936212
    rotation_amplitude_deg: 68.4500606660849
    alpha_midstroke_deg: 24.7783410634209
    flip_phase_deg: -17.481960279954887
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2566991462941924, 0.037456809934987845]
    - [0.2566991462941924, -0.037456809934987845]
    - [0.0041790140264444785, 0.0]
    - [2.698369484543186e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.414983383683132e-05}
  stable: true
  collocation_multipliers:
  - [0.2566991462941924, 0.037456809934987845]
  - [0.2566991462941924, -0.037456809934987845]
  - [0.0041790140264444785, 0.0]
  - [2.698369484543186e-10, 0.0]
  arclength: 16.95025641640784
  newton_iterations: 6
- parameter: 9.239142436624245
  frequency_hz: 9.23914243662
  initial_state: [0.7560367187857815, -1.136754805836764, 76.04085316855809, -8.323465311536784]
  metrics:
    stroke_amplitude_deg: 90.94771419606877
    mean_lift_N: 0.04951077795192413
    mean_lift_gf: 5.048694299472718
    mean_drag_N: 0.027207452347665202
    lift_to_drag: 1.8197506080047543
    lift_coefficient: 1.3303484862291175
    aero_power_W: 0.19137746650955678
    damping_power_W: 0.0018694599152565567
    input_power_W: 0.193222204034034
    rotation_amplitude_deg: 68.46670501682677
    alpha_midstroke_deg: 24.757909686994658
    flip_phase_deg: -17.50995959523298
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.17482730851778783, 0.13817798489860383]
    - [0.17482730851778783, -0.13817798489860383]
    - [0.0044422787689605845, 0.0]
    - [3.580203918361045e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012794798042453501}
  stable: true
  collocation_multipliers:
  - [0.17482730851778783, 0.13817798489860383]
  - [0.17482730851778783, -0.13817798489860383]
  - [0.0044422787689605845, 0.0]
  - [3.580203918361045e-10, 0.0]
  arclength: 17.12981197011725
  newton_iterations: 5
- parameter: 9.263982023499988
  frequency_hz: 9.2639820235
  initial_state: [0.744235398255001, -1.1356799104628994, 76.67428472005888, -6.801928645049265]
  metrics:
    stroke_amplitude_deg: 91.0843278890461
    mean_lift_N: 0.049895016134079574
    mean_lift_gf: 5.087875689871625
    mean_drag_N: 0.02738699458180039
    lift_to_drag: 1.821850732290156
    lift_coefficient: 1.3294959393801509
    aero_power_W: 0.19355159604739613
    damping_power_W: 0.00188182485448716
    input_power_W: 0.1954428650455764
    rotation_amplitude_deg: 68.47971391708882
    alpha_midstroke_deg: 24.769636903144313
    flip_phase_deg: -17.560612324837663
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1503174992535546, 0.14784390296326153]
    - [0.1503174992535546, -0.14784390296326153]
    - [0.0012196451401956018, 0.0]
    - [1.3943478588240153e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.832176242862453e-05}
  stable: true
  collocation_multipliers:
  - [0.1503174992535546, 0.14784390296326153]
  - [0.1503174992535546, -0.14784390296326153]
  - [0.0012196451401956018, 0.0]
  - [1.3943478588240153e-09, 0.0]
  arclength: 17.363234189939483
  newton_iterations: 5
- parameter: 9.293906264251445
  frequency_hz: 9.29390626425
  initial_state: [0.7285497032757352, -1.1347444184050715, 77.39458578602526, -1.049984368586663]
  metrics:
    stroke_amplitude_deg: 91.21835918067067
    mean_lift_N: 0.050344775899031496
    mean_lift_gf: 5.133738422298287
    mean_drag_N: 0.027618025973770003
    lift_to_drag: 1.8228955229039918
    lift_coefficient: 1.3289415964975808
    aero_power_W: 0.1962372668366816
    damping_power_W: 0.001898906481009524
    input_power_W: 0.1981245817966259
    rotation_amplitude_deg: 68.50223714317957
    alpha_midstroke_deg: 24.772513336262527
    flip_phase_deg: -17.610142998547953
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1782792491217525, 0.13255746760503054]
    - [0.1782792491217525, -0.13255746760503054]
    - [0.0032810692448978574, 0.0]
    - [4.68032481844674e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.850622350905895e-05}
  stable: true
  collocation_multipliers:
  - [0.1782792491217525, 0.13255746760503054]
  - [0.1782792491217525, -0.13255746760503054]
  - [0.0032810692448978574, 0.0]
  - [4.68032481844674e-10, 0.0]
  arclength: 17.666683075708388
  newton_iterations: 5
- parameter: 9.313698806312006
  frequency_hz: 9.31369880631
  initial_state: [0.7187689341579474, -1.1348657713243593, 77.86809890405506, 2.520636633859649]
  metrics:
    stroke_amplitude_deg: 91.3167293188507
    mean_lift_N: 0.05064343070044797
    mean_lift_gf: 5.164192736607095
    mean_drag_N: 0.02775900047373718
    lift_to_drag: 1.8243967663159115
    lift_coefficient: 1.328283000934164
    aero_power_W: 0.19795915238662598
    damping_power_W: 0.001909082450438465
    input_power_W: 0.19987537105623715
    rotation_amplitude_deg: 68.51491834636643
    alpha_midstroke_deg: 24.73063449585564
    flip_phase_deg: -17.649993386511355
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.1659580928460198, 0.13693847422177727]
    - [0.1659580928460198, -0.13693847422177727]
    - [0.004232981663403061, 0.0]
    - [3.793046005609411e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5703344213912534e-05}
  stable: true
  collocation_multipliers:
  - [0.1659580928460198, 0.13693847422177727]
  - [0.1659580928460198, -0.13693847422177727]
  - [0.004232981663403061, 0.0]
  - [3.793046005609411e-10, 0.0]
  arclength: 17.863924851458176
  newton_iterations: 4
- parameter: 9.339317063397557
  frequency_hz: 9.3393170634
  initial_state: [0.7057405905817856, -1.135730234982202, 78.47974896042713, 7.201852703656268]
  metrics:
    stroke_amplitude_deg: 91.4335628609655
    mean_lift_N: 0.05102477780501126
    mean_lift_gf: 5.2030793191366325
    mean_drag_N: 0.027943168002970503
    lift_to_drag: 1.8260197912987912
    lift_coefficient: 1.3275539151034723
    aero_power_W: 0.2001815380449423
    damping_power_W: 0.0019224729023784109
    input_power_W: 0.20212675837606597
    rotation_amplitude_deg: 68.53407751556315
    alpha_midstroke_deg: 24.727650641011607
    flip_phase_deg: -17.698036701145888
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19142297013775944, 0.12085410770157354]
    - [0.19142297013775944, -0.12085410770157354]
    - [0.005548251189200416, 0.0]
    - [2.46317767553747e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011254041240273615}
  stable: true
  collocation_multipliers:
  - [0.19142297013775944, 0.12085410770157354]
  - [0.19142297013775944, -0.12085410770157354]
  - [0.005548251189200416, 0.0]
  - [2.46317767553747e-10, 0.0]
  arclength: 18.1203391599329
  newton_iterations: 5
- parameter: 9.354130564640267
  frequency_hz: 9.35413056464
  initial_state: [0.6974757249060429, -1.1367665316037259, 78.84573625331132, 9.46086411037677]
  metrics:
    stroke_amplitude_deg: 91.48669583232724
    mean_lift_N: 0.05123826835861886
    mean_lift_gf: 5.224849297019763
    mean_drag_N: 0.028057347907207535
    lift_to_drag: 1.8261978476396366
    lift_coefficient: 1.3273463951412843
    aero_power_W: 0.20150222656171746
    damping_power_W: 0.0019313846907405815
    input_power_W: 0.20343264531305297
    rotation_amplitude_deg: 68.54913780983195
    alpha_midstroke_deg: 24.74108224507182
    flip_phase_deg: -17.720807402862214
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.4434592248669203, 0.0]
    - [0.1682091474666846, 0.0]
    - [0.006145884495285435, 0.0]
    - [1.5862295149252422e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.748202549222754e-06}
  stable: true
  collocation_multipliers:
  - [0.4434592248669203, 0.0]
  - [0.1682091474666846, 0.0]
  - [0.006145884495285435, 0.0]
  - [1.5862295149252422e-10, 0.0]
  arclength: 18.28700846044147
  newton_iterations: 4
- parameter: 9.37455208891127
  frequency_hz: 9.37455208891
  initial_state: [0.6860930012903684, -1.1384471340859121, 79.3772135908583, 9.925890137787876]
  metrics:
    stroke_amplitude_deg: 91.55675345090924
    mean_lift_N: 0.051529631895220696
    mean_lift_gf: 5.254560109234111
    mean_drag_N: 0.028211727777992253
    lift_to_drag: 1.826532295388819
    lift_coefficient: 1.3270515367766027
    aero_power_W: 0.20329787115325884
    damping_power_W: 0.001943349399449563
    input_power_W: 0.20521236825996125
    rotation_amplitude_deg: 68.5636802160924
    alpha_midstroke_deg: 24.731960993495353
    flip_phase_deg: -17.75156800065763
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.5972897018870358, 0.0]
    - [0.14363092474187317, 0.0]
    - [0.018539294006018132, 0.0]
    - [4.466177478940602e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001405972407598812}
  stable: true
  collocation_multipliers:
  - [0.5972897018870358, 0.0]
  - [0.14363092474187317, 0.0]
  - [0.018539294006018132, 0.0]
  - [4.466177478940602e-11, 0.0]
  arclength: 18.503678551102613
  newton_iterations: 5
- parameter: 9.388954300118705
  frequency_hz: 9.38895430012
  initial_state: [0.6782290705894035, -1.1394530057932064, 79.76928295851995, 8.428219606464067]
  metrics:
    stroke_amplitude_deg: 91.60876714035582
    mean_lift_N: 0.05173541758058306
    mean_lift_gf: 5.275544409210389
    mean_drag_N: 0.02831660553603242
    lift_to_drag: 1.8270345827557113
    lift_coefficient: 1.3267588787621418
    aero_power_W: 0.20454442109060147
    damping_power_W: 0.001951444255272214
    input_power_W: 0.20645814589546205
    rotation_amplitude_deg: 68.5771428548347
    alpha_midstroke_deg: 24.776145746594445
    flip_phase_deg: -17.775412353895042
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.226978454216741, 0.0811598313683398]
    - [0.226978454216741, -0.0811598313683398]
    - [0.003214020742928681, 0.0]
    - [3.837895160223057e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018269780660890123}
  stable: true
  collocation_multipliers:
  - [0.226978454216741, 0.0811598313683398]
  - [0.226978454216741, -0.0811598313683398]
  - [0.003214020742928681, 0.0]
  - [3.837895160223057e-10, 0.0]
  arclength: 18.644514110032354
  newton_iterations: 5
- parameter: 9.407656284640405
  frequency_hz: 9.40765628464
  initial_state: [0.6687888794995417, -1.1402694697202946, 80.27430058171937, 5.514382960548423]
  metrics:
    stroke_amplitude_deg: 91.68721429479484
    mean_lift_N: 0.05200570629322865
    mean_lift_gf: 5.303106187457352
    mean_drag_N: 0.02843907511373185
    lift_to_drag: 1.8286708018896722
    lift_coefficient: 1.3261209338302347
    aero_power_W: 0.2060820766497665
    damping_power_W: 0.001959798582014975
    input_power_W: 0.2080471973777887
    rotation_amplitude_deg: 68.58231240427594
    alpha_midstroke_deg: 24.722773790837962
    flip_phase_deg: -17.810932974143984
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3547945587697576, 0.0]
    - [0.18422928370591915, 0.0]
    - [0.009573858741606822, 0.0]
    - [1.1112296864065076e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5581435723805907e-05}
  stable: true
  collocation_multipliers:
  - [0.3547945587697576, 0.0]
  - [0.18422928370591915, 0.0]
  - [0.009573858741606822, 0.0]
  - [1.1112296864065076e-10, 0.0]
  arclength: 18.82760033664102
  newton_iterations: 5
- parameter: 9.430894601008156
  frequency_hz: 9.43089460101
  initial_state: [0.6558768190904181, -1.140735226940968, 80.93311484388792, -0.6468940491112571]
  metrics:
    stroke_amplitude_deg: 91.76237437614317
    mean_lift_N: 0.05233054966557597
    mean_lift_gf: 5.336230992803452
    mean_drag_N: 0.02860483473107642
    lift_to_drag: 1.8294302399420552
    lift_coefficient: 1.3256619776071807
    aero_power_W: 0.20806352320110855
    damping_power_W: 0.001972809711662911
    input_power_W: 0.21002493772524838
    rotation_amplitude_deg: 68.60245901890084
    alpha_midstroke_deg: 24.731943569703205
    flip_phase_deg: -17.848118863697533
    flip_duration: 0.132
    floquet_multipliers:
    - [0.20946467991611398, 0.09693390088568608]
    - [0.20946467991611398, -0.09693390088568608]
    - [0.005354575444932485, 0.0]
    - [2.4730874677511335e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4256354728603205e-05}
  stable: true
  collocation_multipliers:
  - [0.20946467991611398, 0.09693390088568608]
  - [0.20946467991611398, -0.09693390088568608]
  - [0.005354575444932485, 0.0]
  - [2.4730874677511335e-10, 0.0]
  arclength: 19.065612431232285
  newton_iterations: 5
- parameter: 9.44505712653856
  frequency_hz: 9.44505712654
  initial_state: [0.6479674557386553, -1.1404754298949458, 81.32814371507088, -4.533435180418725]
  metrics:
    stroke_amplitude_deg: 91.80570020057645
    mean_lift_N: 0.052526317931139405
    mean_lift_gf: 5.356193800241612
    mean_drag_N: 0.028704255699142173
    lift_to_drag: 1.8299139501014532
    lift_coefficient: 1.3253819646486924
    aero_power_W: 0.20925477628213313
    damping_power_W: 0.0019805385268786475
    input_power_W: 0.2112179877822913
    rotation_amplitude_deg: 68.61443264993392
    alpha_midstroke_deg: 24.775712715459964
    flip_phase_deg: -17.87069667018628
    flip_duration: 0.132
    floquet_multipliers:
    - [0.28728809833989144, 0.0]
    - [0.21877511484609788, 0.0]
    - [0.0025362157472425097, 0.0]
    - [4.363187682693132e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.203385943777592e-05}
  stable: true
  collocation_multipliers:
  - [0.28728809833989144, 0.0]
  - [0.21877511484609788, 0.0]
  - [0.0025362157472425097, 0.0]
  - [4.363187682693132e-10, 0.0]
  arclength: 19.220320292716607
  newton_iterations: 4
- parameter: 9.464472325577313
  frequency_hz: 9.46447232558
  initial_state: [0.6374200823274373, -1.1396142708522652, 81.8449321530017, -8.591276438127835]
  metrics:
    stroke_amplitude_deg: 91.86925459189167
    mean_lift_N: 0.05279476552170444
    mean_lift_gf: 5.383567836285015
    mean_drag_N: 0.02883296741271765
    lift_to_drag: 1.8310555679544005
    lift_coefficient: 1.3248607682257005
    aero_power_W: 0.21084532960153862
    damping_power_W: 0.0019899751796629305
    input_power_W: 0.21283888315870092
    rotation_amplitude_deg: 68.62310913728678
    alpha_midstroke_deg: 24.760282587919114
    flip_phase_deg: -17.90333085131011
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.24061186846628507, 0.04399729834889959]
    - [0.24061186846628507, -0.04399729834889959]
    - [0.0026884092224024416, 0.0]
    - [4.2834787592551457e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6812611710139605e-05}
  stable: true
  collocation_multipliers:
  - [0.24061186846628507, 0.04399729834889959]
  - [0.24061186846628507, -0.04399729834889959]
  - [0.0026884092224024416, 0.0]
  - [4.2834787592551457e-10, 0.0]
  arclength: 19.421440512646225
  newton_iterations: 4
- parameter: 9.48976025436311
  frequency_hz: 9.48976025436
  initial_state: [0.6233456428653307, -1.1378330352068506, 82.47282637276986, -11.053061417627603]
  metrics:
    stroke_amplitude_deg: 91.94291032214048
    mean_lift_N: 0.05313849594776881
    mean_lift_gf: 5.418618585120179
    mean_drag_N: 0.029001587620629207
    lift_to_drag: 1.8322616210834852
    lift_coefficient: 1.3242648579568397
    aero_power_W: 0.21290957498029445
    damping_power_W: 0.0020027625180271073
    input_power_W: 0.214929717766184
    rotation_amplitude_deg: 68.6365828163884
    alpha_midstroke_deg: 24.72712518244936
    flip_phase_deg: -17.944511814076957
    flip_duration: 0.132
    floquet_multipliers:
    - [0.16078813558967225, 0.1320848973988336]
    - [0.16078813558967225, -0.1320848973988336]
    - [0.0007148715033350377, 0.0]
    - [2.1724665855306587e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.086488943027725e-05}
  stable: true
  collocation_multipliers:
  - [0.16078813558967225, 0.1320848973988336]
  - [0.16078813558967225, -0.1320848973988336]
  - [0.0007148715033350377, 0.0]
  - [2.1724665855306587e-09, 0.0]
  arclength: 19.68289679855473
  newton_iterations: 5
- parameter: 9.50410926388209
  frequency_hz: 9.50410926388
  initial_state: [0.6145371323252431, -1.1364683921543477, 82.79676545893291, -10.140959143260998]
  metrics:
    stroke_amplitude_deg: 91.96676949474185
    mean_lift_N: 0.053323312061954335
    mean_lift_gf: 5.437464583925635
    mean_drag_N: 0.029105630509543536
    lift_to_drag: 1.8320617395479541
    lift_coefficient: 1.3241737803090414
    aero_power_W: 0.21410998929092953
    damping_power_W: 0.0020114219668518393
    input_power_W: 0.2161048078274011
    rotation_amplitude_deg: 68.64501999202359
    alpha_midstroke_deg: 24.759087846544297
    flip_phase_deg: -17.96233504358362
    flip_duration: 0.132
    floquet_multipliers:
    - [0.3862078701295802, 0.0]
    - [0.16955869839251164, 0.0]
    - [0.009504276966675307, 0.0]
    - [1.0857717039827003e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.683045346001365e-05}
  stable: true
  collocation_multipliers:
  - [0.3862078701295802, 0.0]
  - [0.16955869839251164, 0.0]
  - [0.009504276966675307, 0.0]
  - [1.0857717039827003e-10, 0.0]
  arclength: 19.852843384395257
  newton_iterations: 4
- parameter: 9.52493790554026
  frequency_hz: 9.52493790554
  initial_state: [0.6024225960415576, -1.135164511418912, 83.23112082389574, -6.143446399647273]
  metrics:
    stroke_amplitude_deg: 92.01322282005958
    mean_lift_N: 0.05359658835295936
    mean_lift_gf: 5.465331010381665
    mean_drag_N: 0.029246508272456624
    lift_to_drag: 1.8325807598521022
    lift_coefficient: 1.323807770581494
    aero_power_W: 0.21580208198689396
    damping_power_W: 0.0020227804482861036
    input_power_W: 0.21779506955500913
    rotation_amplitude_deg: 68.66413225489212
    alpha_midstroke_deg: 24.741506310221304
    flip_phase_deg: -17.993243067808393
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2074146590411492, 0.09292083424001678]
    - [0.2074146590411492, -0.09292083424001678]
    - [0.0030254903121987023, 0.0]
    - [4.3728336909033075e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013679318008349634}
  stable: true
  collocation_multipliers:
  - [0.2074146590411492, 0.09292083424001678]
  - [0.2074146590411492, -0.09292083424001678]
  - [0.0030254903121987023, 0.0]
  - [4.3728336909033075e-10, 0.0]
  arclength: 20.07377394598794
  newton_iterations: 5
- parameter: 9.552583889921626
  frequency_hz: 9.55258388992
  initial_state: [0.5867275916645481, -1.134700166942255, 83.77738778525212, 1.2575665348908827]
  metrics:
    stroke_amplitude_deg: 92.07735499269423
    mean_lift_N: 0.05395698099619617
    mean_lift_gf: 5.50208083251632
    mean_drag_N: 0.02942196119312671
    lift_to_drag: 1.8339015758338064
    lift_coefficient: 1.323161397121286
    aero_power_W: 0.21797810793256417
    damping_power_W: 0.0020363270700145364
    input_power_W: 0.22000435959725612
    rotation_amplitude_deg: 68.68105334238369
    alpha_midstroke_deg: 24.746736010142044
    flip_phase_deg: -18.036799394736224
    flip_duration: 0.132
    floquet_multipliers:
    - [0.14399418817926954, 0.1333432757033086]
    - [0.14399418817926954, -0.1333432757033086]
    - [0.0010598041690269035, 0.0]
    - [1.6567376401149773e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.579638940352602e-05}
  stable: true
  collocation_multipliers:
  - [0.14399418817926954, 0.1333432757033086]
  - [0.14399418817926954, -0.1333432757033086]
  - [0.0010598041690269035, 0.0]
  - [1.6567376401149773e-09, 0.0]
  arclength: 20.36098367605843
  newton_iterations: 5
- parameter: 9.569581028841181
  frequency_hz: 9.56958102884
  initial_state: [0.5769783088550517, -1.1351606321703842, 84.11112528572288, 6.0424605927277915]
  metrics:
    stroke_amplitude_deg: 92.11312863331136
    mean_lift_N: 0.054174604483233024
    mean_lift_gf: 5.524272252321947
    mean_drag_N: 0.029528460125887716
    lift_to_drag: 1.8346572849472071
    lift_coefficient: 1.3227549804900307
    aero_power_W: 0.21930060445361987
    damping_power_W: 0.0020445906581314783
    input_power_W: 0.22134789451418757
    rotation_amplitude_deg: 68.68895346527242
    alpha_midstroke_deg: 24.767517505022443
    flip_phase_deg: -18.06362465811512
    flip_duration: 0.132
    floquet_multipliers:
    - [0.12917044882540213, 0.13742012280829757]
    - [0.12917044882540213, -0.13742012280829757]
    - [0.00041946854013622225, 0.0]
    - [4.502009644621981e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2195293034718912e-05}
  stable: true
  collocation_multipliers:
  - [0.12917044882540213, 0.13742012280829757]
  - [0.12917044882540213, -0.13742012280829757]
  - [0.00041946854013622225, 0.0]
  - [4.502009644621981e-09, 0.0]
  arclength: 20.547670000604253
  newton_iterations: 4
- parameter: 9.591677419254081
  frequency_hz: 9.59167741925
  initial_state: [0.5635679232766323, -1.1368338079785258, 84.5525345217997, 11.756833940240025]
  metrics:
    stroke_amplitude_deg: 92.14110473405137
    mean_lift_N: 0.054446465818468785
    mean_lift_gf: 5.5519943934441205
    mean_drag_N: 0.029672816127706583
    lift_to_drag: 1.834893782381179
    lift_coefficient: 1.3224714552334231
    aero_power_W: 0.22102931926316388
    damping_power_W: 0.0020565767159677097
    input_power_W: 0.2230669421420844
    rotation_amplitude_deg: 68.70170040296306
    alpha_midstroke_deg: 24.740635834524934
    flip_phase_deg: -18.092456684713206
    flip_duration: 0.132
    floquet_multipliers:
    - [0.11679936385486858, 0.13800369186852712]
    - [0.11679936385486858, -0.13800369186852712]
    - [0.00011006268495569056, 0.0]
    - [1.8641067824404945e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.496927812426915e-05}
  stable: true
  collocation_multipliers:
  - [0.11679936385486858, 0.13800369186852712]
  - [0.11679936385486858, -0.13800369186852712]
  - [0.00011006268495569056, 0.0]
  - [1.8641067824404945e-08, 0.0]
  arclength: 20.790362222513817
  newton_iterations: 5
- parameter: 9.607031639029586
  frequency_hz: 9.60703163903
  initial_state: [0.5551311676701659, -1.1380244610325871, 84.88706051754754, 13.136278478837784]
  metrics:
    stroke_amplitude_deg: 92.17736061237109
    mean_lift_N: 0.05464306752542364
    mean_lift_gf: 5.572042188252221
    mean_drag_N: 0.029760786360556367
    lift_to_drag: 1.8360760654444652
    lift_coefficient: 1.3219671514743143
    aero_power_W: 0.222174159596611
    damping_power_W: 0.0020630684403210482
    input_power_W: 0.22425513182852413
    rotation_amplitude_deg: 68.709938819158
    alpha_midstroke_deg: 24.765896226658494
    flip_phase_deg: -18.119057666443013
    flip_duration: 0.132
    floquet_multipliers:
    - [0.10238816842971832, 0.1392605326390442]
    - [0.10238816842971832, -0.1392605326390442]
    - [-1.0278128646911387e-06, 1.1091504621864764e-06]
    - [-1.0278128646911387e-06, -1.1091504621864764e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.983670851190908e-05}
  stable: true
  collocation_multipliers:
  - [0.10238816842971832, 0.1392605326390442]
  - [0.10238816842971832, -0.1392605326390442]
  - [-1.0278128646911387e-06, 1.1091504621864764e-06]
  - [-1.0278128646911387e-06, -1.1091504621864764e-06]
  arclength: 20.948112166755035
  newton_iterations: 4
- parameter: 9.626753464349157
  frequency_hz: 9.62675346435
  initial_state: [0.5433348474820876, -1.1400275407174478, 85.34548017978614, 12.420901157880634]
  metrics:
    stroke_amplitude_deg: 92.20162399356815
    mean_lift_N: 0.054882384481280744
    mean_lift_gf: 5.596445726245022
    mean_drag_N: 0.0298828409138809
    lift_to_drag: 1.8365852376434293
    lift_coefficient: 1.3216263904485586
    aero_power_W: 0.22366541864401812
    damping_power_W: 0.0020730137626191756
    input_power_W: 0.2257556531487058
    rotation_amplitude_deg: 68.7183834175941
    alpha_midstroke_deg: 24.738071912243658
    flip_phase_deg: -18.14612479840035
    flip_duration: 0.132
    floquet_multipliers:
    - [0.5778040019458872, 0.0]
    - [0.13716825539615643, 0.0]
    - [0.015260050049892152, 0.0]
    - [5.6662926932223436e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.628044670561584e-05}
  stable: true
  collocation_multipliers:
  - [0.5778040019458872, 0.0]
  - [0.13716825539615643, 0.0]
  - [0.015260050049892152, 0.0]
  - [5.6662926932223436e-11, 0.0]
  arclength: 21.153187094268617
  newton_iterations: 5
- parameter: 9.65225264019542
  frequency_hz: 9.6522526402
  initial_state: [0.5273547821283534, -1.142067674885498, 85.9975294368663, 5.4736235667428765]
  metrics:
    stroke_amplitude_deg: 92.21500023059389
    mean_lift_N: 0.05517829200751168
    mean_lift_gf: 5.62661989644901
    mean_drag_N: 0.03004425837212017
    lift_to_drag: 1.8365669514650047
    lift_coefficient: 1.321357455786698
    aero_power_W: 0.225588595732364
    damping_power_W: 0.002086935711464577
    input_power_W: 0.22765928543279368
    rotation_amplitude_deg: 68.73907333512341
    alpha_midstroke_deg: 24.726755899327795
    flip_phase_deg: -18.177510576538833
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.4537107515842348, 0.0]
    - [0.15271412142481153, 0.0]
    - [0.005085987297623119, 0.0]
    - [1.9375606611783302e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.136107365012331e-05}
  stable: true
  collocation_multipliers:
  - [0.4537107515842348, 0.0]
  - [0.15271412142481153, 0.0]
  - [0.005085987297623119, 0.0]
  - [1.9375606611783302e-10, 0.0]
  arclength: 21.419784500036275
  newton_iterations: 8
- parameter: 9.666588458978891
  frequency_hz: 9.66658845898
  initial_state: [0.5186735234554419, -1.1423982520215947, 86.36984506213783, 0.15433830667060602]
  metrics:
    stroke_amplitude_deg: 92.22690140339517
    mean_lift_N: 0.055346395662895204
    mean_lift_gf: 5.6437616987345525
    mean_drag_N: 0.030128770710083866
    lift_to_drag: 1.8369948178593027
    lift_coefficient: 1.3211137730694762
    aero_power_W: 0.22664114986040823
    damping_power_W: 0.0020941770532100024
    input_power_W: 0.22871611648893114
    rotation_amplitude_deg: 68.75015055081843
    alpha_midstroke_deg: 24.728326668695438
    flip_phase_deg: -18.196774014888476
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.03744381483225068, 0.13484840392365718]
    - [0.03744381483225068, -0.13484840392365718]
    - [0.0047261291456368835, 0.0]
    - [7.33203142982825e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.399243998190345e-05}
  stable: true
  collocation_multipliers:
  - [0.03744381483225068, 0.13484840392365718]
  - [0.03744381483225068, -0.13484840392365718]
  - [0.0047261291456368835, 0.0]
  - [7.33203142982825e-10, 0.0]
  arclength: 21.57974294349687
  newton_iterations: 6
- parameter: 9.687904655305518
  frequency_hz: 9.68790465531
  initial_state: [0.5059687086034599, -1.1418637390745134, 86.90627244675653, -7.314988170494759]
  metrics:
    stroke_amplitude_deg: 92.24750760097191
    mean_lift_N: 0.055595059046660567
    mean_lift_gf: 5.669118307134502
    mean_drag_N: 0.030249732563993534
    lift_to_drag: 1.8378694399710414
    lift_coefficient: 1.3206257866139275
    aero_power_W: 0.22816049179467174
    damping_power_W: 0.002103673690105769
    input_power_W: 0.23027368752358834
    rotation_amplitude_deg: 68.75220297259428
    alpha_midstroke_deg: 24.765124182676043
    flip_phase_deg: -18.22759125301931
    flip_duration: 0.132
    floquet_multipliers:
    - [0.22232069978314326, 0.05673096173220341]
    - [0.22232069978314326, -0.05673096173220341]
    - [0.002204484451459022, 0.0]
    - [5.900908574354571e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.135096333948972e-05}
  stable: true
  collocation_multipliers:
  - [0.22232069978314326, 0.05673096173220341]
  - [0.22232069978314326, -0.05673096173220341]
  - [0.002204484451459022, 0.0]
  - [5.900908574354571e-10, 0.0]
  arclength: 21.739701386957467
  newton_iterations: 6
- parameter: 9.701411401452033
  frequency_hz: 9.70141140145
  initial_state: [0.4975310491805496, -1.1408707334796833, 87.23102033910236, -11.510390802926596]
  metrics:
    stroke_amplitude_deg: 92.25147420694995
    mean_lift_N: 0.05574652727987139
    mean_lift_gf: 5.684563768450122
    mean_drag_N: 0.03032905472685931
    lift_to_drag: 1.8380568659959735
    lift_coefficient: 1.3204255391472353
    aero_power_W: 0.22913087883409997
    damping_power_W: 0.0021106297449523534
    input_power_W: 0.2312435740324918
    rotation_amplitude_deg: 68.76243297461119
    alpha_midstroke_deg: 24.760111605563228
    flip_phase_deg: -18.245400340304773
    flip_duration: 0.132
    floquet_multipliers:
    - [0.22856981669199888, 0.030265526585155633]
    - [0.22856981669199888, -0.030265526585155633]
    - [0.0054535519977884205, 0.0]
    - [2.415801069301121e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.931938749506044e-06}
  stable: true
  collocation_multipliers:
  - [0.22856981669199888, 0.030265526585155633]
  - [0.22856981669199888, -0.030265526585155633]
  - [0.0054535519977884205, 0.0]
  - [2.415801069301121e-10, 0.0]
  arclength: 21.899659830418063
  newton_iterations: 4
- parameter: 9.719762369236205
  frequency_hz: 9.71976236924
  initial_state: [0.4861921452206188, -1.13899124965873, 87.6315981083033, -14.639930261789083]
  metrics:
    stroke_amplitude_deg: 92.25678702357229
    mean_lift_N: 0.055951013634470775
    mean_lift_gf: 5.705415573561897
    mean_drag_N: 0.030432906387667033
    lift_to_drag: 1.83850378671506
    lift_coefficient: 1.320117487323701
    aero_power_W: 0.2304218037302105
    damping_power_W: 0.002119592130978873
    input_power_W: 0.2325435676390229
    rotation_amplitude_deg: 68.77490455861485
    alpha_midstroke_deg: 24.717507867515213
    flip_phase_deg: -18.26936688665345
    flip_duration: 0.132
    floquet_multipliers:
    - [0.26921848073937066, 0.0]
    - [0.20083281461236732, 0.0]
    - [0.0073848950325040436, 0.0]
    - [1.652237365708918e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.339229872327788e-06}
  stable: true
  collocation_multipliers:
  - [0.26921848073937066, 0.0]
  - [0.20083281461236732, 0.0]
  - [0.0073848950325040436, 0.0]
  - [1.652237365708918e-10, 0.0]
  arclength: 22.107605806916837
  newton_iterations: 4
- parameter: 9.744474474010627
  frequency_hz: 9.74447447401
  initial_state: [0.47077776687916084, -1.1362201738222941, 88.0873664149232, -12.946369712652139]
  metrics:
    stroke_amplitude_deg: 92.2573382343288
    mean_lift_N: 0.056219644212564285
    mean_lift_gf: 5.732808269140255
    mean_drag_N: 0.030570322918030413
    lift_to_drag: 1.8390268353824248
    lift_coefficient: 1.3197205477716945
    aero_power_W: 0.23212610909686138
    damping_power_W: 0.0021315161059717383
    input_power_W: 0.23426105211969517
    rotation_amplitude_deg: 68.78998413112377
    alpha_midstroke_deg: 24.727958505623903
    flip_phase_deg: -18.30081007552893
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19476111653950967, 0.09112069599171718]
    - [0.19476111653950967, -0.09112069599171718]
    - [0.0016967998522361043, 0.0]
    - [9.00828922430745e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4628624054421989e-05}
  stable: true
  collocation_multipliers:
  - [0.19476111653950967, 0.09112069599171718]
  - [0.19476111653950967, -0.09112069599171718]
  - [0.0016967998522361043, 0.0]
  - [9.00828922430745e-10, 0.0]
  arclength: 22.377935576365243
  newton_iterations: 5
- parameter: 9.758807200570242
  frequency_hz: 9.75880720057
  initial_state: [0.4614291296420731, -1.1349199230481974, 88.30881916134385, -8.721766689210394]
  metrics:
    stroke_amplitude_deg: 92.24814899936224
    mean_lift_N: 0.05636744348188291
    mean_lift_gf: 5.747879600259305
    mean_drag_N: 0.03065176039515123
    lift_to_drag: 1.8389626812690216
    lift_coefficient: 1.3195690235332849
    aero_power_W: 0.23310882766048543
    damping_power_W: 0.0021390228492951056
    input_power_W: 0.2352367145688895
    rotation_amplitude_deg: 68.79626947832875
    alpha_midstroke_deg: 24.753233751139625
    flip_phase_deg: -18.31826387737637
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.12062892423228344, 0.12863663619441915]
    - [0.12062892423228344, -0.12863663619441915]
    - [0.0003522659470476749, 0.0]
    - [5.395725126966209e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.7339297827910705e-05}
  stable: true
  collocation_multipliers:
  - [0.12062892423228344, 0.12863663619441915]
  - [0.12062892423228344, -0.12863663619441915]
  - [0.0003522659470476749, 0.0]
  - [5.395725126966209e-09, 0.0]
  arclength: 22.553649926506704
  newton_iterations: 4
- parameter: 9.779929007538662
  frequency_hz: 9.77992900754
  initial_state: [0.4485003387463343, -1.134150269648382, 88.62447589684163, -1.3332277648387914]
  metrics:
    stroke_amplitude_deg: 92.2489841093915
    mean_lift_N: 0.056593443914065865
    mean_lift_gf: 5.770925230743003
    mean_drag_N: 0.03076165138405295
    lift_to_drag: 1.8397401104221698
    lift_coefficient: 1.3191193936490755
    aero_power_W: 0.23450793341725112
    damping_power_W: 0.0021484255200527897
    input_power_W: 0.2366665529765531
    rotation_amplitude_deg: 68.80585245035904
    alpha_midstroke_deg: 24.73944952126669
    flip_phase_deg: -18.34714738231409
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3601651751862268, 0.0]
    - [0.16670805713163975, 0.0]
    - [0.0022811043017979273, 0.0]
    - [5.174593694604468e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3073425969856386e-05}
  stable: true
  collocation_multipliers:
  - [0.3601651751862268, 0.0]
  - [0.16670805713163975, 0.0]
  - [0.0022811043017979273, 0.0]
  - [5.174593694604468e-10, 0.0]
  arclength: 22.782078581690605
  newton_iterations: 5
- parameter: 9.805308383208033
  frequency_hz: 9.80530838321
  initial_state: [0.4317587586985988, -1.1351490214855482, 88.96749557238991, 10.185826954527169]
  metrics:
    stroke_amplitude_deg: 92.21848083142298
    mean_lift_N: 0.05684069637104401
    mean_lift_gf: 5.796137964650927
    mean_drag_N: 0.030900509143526433
    lift_to_drag: 1.839474427655247
    lift_coefficient: 1.3189050157869446
    aero_power_W: 0.23618054931586602
    damping_power_W: 0.0021617760801803452
    input_power_W: 0.2383159096450418
    rotation_amplitude_deg: 68.82414615493528
    alpha_midstroke_deg: 24.7535844349402
    flip_phase_deg: -18.37573519506424
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.17126051180814875, 0.10617318303395158]
    - [0.17126051180814875, -0.10617318303395158]
    - [0.0011229330692236665, 0.0]
    - [1.5913634832665774e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011084342226214454}
  stable: true
  collocation_multipliers:
  - [0.17126051180814875, 0.10617318303395158]
  - [0.17126051180814875, -0.10617318303395158]
  - [0.0011229330692236665, 0.0]
  - [1.5913634832665774e-09, 0.0]
  arclength: 23.07903583342968
  newton_iterations: 5
- parameter: 9.822039264211416
  frequency_hz: 9.82203926421
  initial_state: [0.4213325949720569, -1.1367304817419335, 89.2320375259749, 15.215347445197777]
  metrics:
    stroke_amplitude_deg: 92.21078283961896
    mean_lift_N: 0.05701044748480172
    mean_lift_gf: 5.8134477609379065
    mean_drag_N: 0.030983583130688604
    lift_to_drag: 1.8400211248754519
    lift_coefficient: 1.3185611363553396
    aero_power_W: 0.23724276247250714
    damping_power_W: 0.0021691966243462834
    input_power_W: 0.2394031816770855
    rotation_amplitude_deg: 68.83123449996103
    alpha_midstroke_deg: 24.730829887523985
    flip_phase_deg: -18.39897139596008
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.5769849813083858, 0.0]
    - [0.13395719840898296, 0.0]
    - [0.008961827741126754, 0.0]
    - [1.0729372594059604e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.666375570468255e-05}
  stable: true
  collocation_multipliers:
  - [0.5769849813083858, 0.0]
  - [0.13395719840898296, 0.0]
  - [0.008961827741126754, 0.0]
  - [1.0729372594059604e-10, 0.0]
  arclength: 23.272058047060074
  newton_iterations: 5
- parameter: 9.845634360028482
  frequency_hz: 9.84563436003
  initial_state: [0.4061049318309503, -1.1400503244537519, 89.65503464201635, 17.74304892992269]
  metrics:
    stroke_amplitude_deg: 92.18292229116695
    mean_lift_N: 0.05723541063464455
    mean_lift_gf: 5.836387618059638
    mean_drag_N: 0.03110229235378145
    lift_to_drag: 1.8402312595999315
    lift_coefficient: 1.318223424141743
    aero_power_W: 0.23871937452445416
    damping_power_W: 0.0021805450361529095
    input_power_W: 0.24088423700223924
    rotation_amplitude_deg: 68.8439616418636
    alpha_midstroke_deg: 24.74413102951383
    flip_phase_deg: -18.428112030374056
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4026423425104771, 0.0]
    - [0.15346361069673792, 0.0]
    - [0.00325344479861965, 0.0]
    - [3.732060381046476e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.510412870097787e-05}
  stable: true
  collocation_multipliers:
  - [0.4026423425104771, 0.0]
  - [0.15346361069673792, 0.0]
  - [0.00325344479861965, 0.0]
  - [3.732060381046476e-10, 0.0]
  arclength: 23.52298692477959
  newton_iterations: 6
- parameter: 9.868115814214471
  frequency_hz: 9.86811581421
  initial_state: [0.3917882627855233, -1.142803689632855, 90.13413921705623, 13.129872800744057]
  metrics:
    stroke_amplitude_deg: 92.15874187959575
    mean_lift_N: 0.05744898639148693
    mean_lift_gf: 5.858166284254758
    mean_drag_N: 0.031209239849592132
    lift_to_drag: 1.8407685245892882
    lift_coefficient: 1.317811798579301
    aero_power_W: 0.24007987769405198
    damping_power_W: 0.0021905008720663733
    input_power_W: 0.24227428074191865
    rotation_amplitude_deg: 68.84949192881562
    alpha_midstroke_deg: 24.715810329033367
    flip_phase_deg: -18.45814326169952
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.3707501791654363, 0.0]
    - [0.15885622451505174, 0.0]
    - [0.0030831827489678047, 0.0]
    - [4.210330664388939e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6106438489234453e-05}
  stable: true
  collocation_multipliers:
  - [0.3707501791654363, 0.0]
  - [0.15885622451505174, 0.0]
  - [0.0030831827489678047, 0.0]
  - [4.210330664388939e-10, 0.0]
  arclength: 23.773915802499108
  newton_iterations: 5
- parameter: 9.881409747988583
  frequency_hz: 9.88140974799
  initial_state: [0.3829070023711675, -1.1439650338898821, 90.4448755441958, 7.1587723143567885]
  metrics:
    stroke_amplitude_deg: 92.1338213047913
    mean_lift_N: 0.0575658703969439
    mean_lift_gf: 5.870085135794986
    mean_drag_N: 0.03127576193136156
    lift_to_drag: 1.8405905033833918
    lift_coefficient: 1.3176548402875157
    aero_power_W: 0.24088902470520757
    damping_power_W: 0.0021975569717297824
    input_power_W: 0.24306792375520397
    rotation_amplitude_deg: 68.86386218616056
    alpha_midstroke_deg: 24.729493745428734
    flip_phase_deg: -18.474835475992837
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2521199896534243, 0.0]
    - [0.2036443565903664, 0.0]
    - [0.0010533834541792252, 0.0]
    - [1.4309095857259704e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.676011480710693e-05}
  stable: true
  collocation_multipliers:
  - [0.2521199896534243, 0.0]
  - [0.2036443565903664, 0.0]
  - [0.0010533834541792252, 0.0]
  - [1.4309095857259704e-09, 0.0]
  arclength: 23.937019573016794
  newton_iterations: 4
- parameter: 9.899638451494681
  frequency_hz: 9.89963845149
  initial_state: [0.3712989021804461, -1.1443547720690004, 90.87019775950519, -1.7655180545544622]
  metrics:
    stroke_amplitude_deg: 92.1109995719808
    mean_lift_N: 0.057733187972888136
    mean_lift_gf: 5.8871467802856365
    mean_drag_N: 0.03135818718180551
    lift_to_drag: 1.841088186576863
    lift_coefficient: 1.3172750088315863
    aero_power_W: 0.2419475167893932
    damping_power_W: 0.002205257167648058
    input_power_W: 0.24415807146141363
    rotation_amplitude_deg: 68.8696580893638
    alpha_midstroke_deg: 24.738692722549906
    flip_phase_deg: -18.500014560657313
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2149261284920168, 0.0460433533677204]
    - [0.2149261284920168, -0.0460433533677204]
    - [0.0011883348062812138, 0.0]
    - [1.3466183294901857e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.169702742439054e-05}
  stable: true
  collocation_multipliers:
  - [0.2149261284920168, 0.0460433533677204]
  - [0.2149261284920168, -0.0460433533677204]
  - [0.0011883348062812138, 0.0]
  - [1.3466183294901857e-09, 0.0]
  arclength: 24.149054474689787
  newton_iterations: 4
- parameter: 9.922671151284744
  frequency_hz: 9.92267115128
  initial_state: [0.35598109131677846, -1.1428133873166126, 91.38583992097222, -13.894474966992146]
  metrics:
    stroke_amplitude_deg: 92.06320159269005
    mean_lift_N: 0.05792793901248029
    mean_lift_gf: 5.907005859542279
    mean_drag_N: 0.0314629336037894
    lift_to_drag: 1.8411486907725427
    lift_coefficient: 1.3169561160473813
    aero_power_W: 0.24325915235872583
    damping_power_W: 0.002216155901249974
    input_power_W: 0.24547576803467788
    rotation_amplitude_deg: 68.8790816678836
    alpha_midstroke_deg: 24.757029886174678
    flip_phase_deg: -18.529955055691175
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1733272433360634, 0.09675100556581312]
    - [0.1733272433360634, -0.09675100556581312]
    - [0.000310491950491217, 0.0]
    - [6.517745139850443e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8729942501310555e-06}
  stable: true
  collocation_multipliers:
  - [0.1733272433360634, 0.09675100556581312]
  - [0.1733272433360634, -0.09675100556581312]
  - [0.000310491950491217, 0.0]
  - [6.517745139850443e-09, 0.0]
  arclength: 24.424699846864677
  newton_iterations: 5
- parameter: 9.9373650603083
  frequency_hz: 9.93736506031
  initial_state: [0.3463044771369093, -1.1408749176911155, 91.66969370996034, -18.715307819242952]
  metrics:
    stroke_amplitude_deg: 92.03354105041394
    mean_lift_N: 0.05805168204491862
    mean_lift_gf: 5.919624137184321
    mean_drag_N: 0.03152568105311257
    lift_to_drag: 1.8414092925420593
    lift_coefficient: 1.3167175557477402
    aero_power_W: 0.24407609750211345
    damping_power_W: 0.0022229106040466354
    input_power_W: 0.2463030594623597
    rotation_amplitude_deg: 68.88354011572746
    alpha_midstroke_deg: 24.729793723200043
    flip_phase_deg: -18.550132297287213
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.5551000544902447, 0.0]
    - [0.13509093332962907, 0.0]
    - [0.0008317921168332173, 0.0]
    - [1.2448066426497826e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6448663725295074e-05}
  stable: true
  collocation_multipliers:
  - [0.5551000544902447, 0.0]
  - [0.13509093332962907, 0.0]
  - [0.0008317921168332173, 0.0]
  - [1.2448066426497826e-09, 0.0]
  arclength: 24.603869338778356
  newton_iterations: 4
- parameter: 9.95777812405482
  frequency_hz: 9.95777812405
  initial_state: [0.33282558814244767, -1.137604676326776, 91.98687848091926, -19.998252808811394]
  metrics:
    stroke_amplitude_deg: 91.98890612131595
    mean_lift_N: 0.05821831601441886
    mean_lift_gf: 5.9366160732175475
    mean_drag_N: 0.03161220809820907
    lift_to_drag: 1.8416402876241067
    lift_coefficient: 1.3163652552922664
    aero_power_W: 0.24517917979759224
    damping_power_W: 0.002232019358577003
    input_power_W: 0.24742578411853583
    rotation_amplitude_deg: 68.89151481202062
    alpha_midstroke_deg: 24.4465560546373
    flip_phase_deg: -18.57880100118923
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1626666062042496, 0.100621742034938]
    - [0.1626666062042496, -0.100621742034938]
    - [3.122444041205364e-05, 0.0]
    - [7.244545811928575e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.894681679416212e-05}
  stable: true
  collocation_multipliers:
  - [0.1626666062042496, 0.100621742034938]
  - [0.1626666062042496, -0.100621742034938]
  - [3.122444041205364e-05, 0.0]
  - [7.244545811928575e-08, 0.0]
  arclength: 24.836789678266136
  newton_iterations: 5
- parameter: 9.982220201903669
  frequency_hz: 9.9822202019
  initial_state: [0.31565469637785293, -1.1339068207560603, 92.22084550648377, -11.382311285056174]
  metrics:
    stroke_amplitude_deg: 91.90803049273194
    mean_lift_N: 0.058391419756816915
    mean_lift_gf: 5.9542677424825925
    mean_drag_N: 0.03171861183476212
    lift_to_drag: 1.8409197748314647
    lift_coefficient: 1.3161348683292076
    aero_power_W: 0.2464813448203605
    damping_power_W: 0.0022454262248795412
    input_power_W: 0.24868900784153164
    rotation_amplitude_deg: 68.9091314685508
    alpha_midstroke_deg: 24.480232457566522
    flip_phase_deg: -18.614918342071196
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4207667137725539, 0.0]
    - [0.14978045224915282, 0.0]
    - [1.0273881448604337e-05, 0.0]
    - [1.313180715187327e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001518491067866487}
  stable: true
  collocation_multipliers:
  - [0.4207667137725539, 0.0]
  - [0.14978045224915282, 0.0]
  - [1.0273881448604337e-05, 0.0]
  - [1.313180715187327e-07, 0.0]
  arclength: 25.139586119600253
  newton_iterations: 5
- parameter: 9.998976508152596
  frequency_hz: 9.99897650815
  initial_state: [0.3047316887743182, -1.1329323645069804, 92.37702976173347, -3.930193495023196]
  metrics:
    stroke_amplitude_deg: 91.86953831651151
    mean_lift_N: 0.05852230482476872
    mean_lift_gf: 5.96761430506531
    mean_drag_N: 0.031782230472305044
    lift_to_drag: 1.8413529810554017
    lift_coefficient: 1.3157695429675038
    aero_power_W: 0.2473291533665414
    damping_power_W: 0.0022524158334630037
    input_power_W: 0.24956691028031364
    rotation_amplitude_deg: 68.91345260726618
    alpha_midstroke_deg: 24.47580693894026
    flip_phase_deg: -18.64104836380646
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4227923340977712, 0.0]
    - [0.1491460097548862, 0.0]
    - [0.00018290923368094138, 0.0]
    - [7.518525973296167e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.873743307679229e-05}
  stable: true
  collocation_multipliers:
  - [0.4227923340977712, 0.0]
  - [0.1491460097548862, 0.0]
  - [0.00018290923368094138, 0.0]
  - [7.518525973296167e-09, 0.0]
  arclength: 25.336403806467427
  newton_iterations: 5
- parameter: 10.020527496012553
  frequency_hz: 10.020527496
  initial_state: [0.29024382997434145, -1.1332288986346657, 92.55595252027771, 7.261107779316715]
  metrics:
    stroke_amplitude_deg: 91.80631033403387
    mean_lift_N: 0.05867612236936211
    mean_lift_gf: 5.983299329471543
    mean_drag_N: 0.03186341654682836
    lift_to_drag: 1.8414887268327993
    lift_coefficient: 1.3153694212667821
    aero_power_W: 0.24839463113713198
    damping_power_W: 0.002262443219051911
    input_power_W: 0.2506457305172588
    rotation_amplitude_deg: 68.92593553427112
    alpha_midstroke_deg: 24.462317678914225
    flip_phase_deg: -18.676889773260115
    flip_duration: 0.133
    floquet_multipliers:
    - [0.402969101328153, 0.0]
    - [0.15207881218891842, 0.0]
    - [0.0009835663022169075, 0.0]
    - [1.464228104101411e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.525845663389257e-05}
  stable: true
  collocation_multipliers:
  - [0.402969101328153, 0.0]
  - [0.15207881218891842, 0.0]
  - [0.0009835663022169075, 0.0]
  - [1.464228104101411e-09, 0.0]
  arclength: 25.592266799394753
  newton_iterations: 5
- parameter: 10.0503416268835
  frequency_hz: 10.0503416269
  initial_state: [0.2705510607065919, -1.1366818220540031, 92.83673607923369, 21.164089600966427]
  metrics:
    stroke_amplitude_deg: 91.72144860141135
    mean_lift_N: 0.05888665105778591
    mean_lift_gf: 6.0047672811598165
    mean_drag_N: 0.031967803914737414
    lift_to_drag: 1.8420611942829985
    lift_coefficient: 1.3146978976051096
    aero_power_W: 0.24980921221332458
    damping_power_W: 0.0022754535567798074
    input_power_W: 0.2521004518143084
    rotation_amplitude_deg: 68.93751310576837
    alpha_midstroke_deg: 24.46558937980691
    flip_phase_deg: -18.72883716311033
    flip_duration: 0.133
    floquet_multipliers:
    - [0.20571289619575292, 0.04793325073293041]
    - [0.20571289619575292, -0.04793325073293041]
    - [0.000791518056269655, 0.0]
    - [2.5537843105004143e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.261807184557937e-05}
  stable: true
  collocation_multipliers:
  - [0.20571289619575292, 0.04793325073293041]
  - [0.20571289619575292, -0.04793325073293041]
  - [0.000791518056269655, 0.0]
  - [2.5537843105004143e-09, 0.0]
  arclength: 25.92488869020028
  newton_iterations: 7
- parameter: 10.065379784116802
  frequency_hz: 10.0653797841
  initial_state: [0.26010454020661755, -1.1398692381954536, 93.02076255968959, 24.39872883807618]
  metrics:
    stroke_amplitude_deg: 91.66317366844584
    mean_lift_N: 0.05897571058253018
    mean_lift_gf: 6.01384882529
    mean_drag_N: 0.03201888329617296
    lift_to_drag: 1.8419040425928663
    lift_coefficient: 1.3144244876771352
    aero_power_W: 0.25049293813904616
    damping_power_W: 0.002283184493282982
    input_power_W: 0.2527807773306918
    rotation_amplitude_deg: 68.94498071060788
    alpha_midstroke_deg: 24.482456400968747
    flip_phase_deg: -18.760580053859496
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.14963035246598028, 0.092020376954966]
    - [0.14963035246598028, -0.092020376954966]
    - [0.0004922199231132, 0.0]
    - [6.179825941420039e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8413972817981594e-05}
  stable: true
  collocation_multipliers:
  - [0.14963035246598028, 0.092020376954966]
  - [0.14963035246598028, -0.092020376954966]
  - [0.0004922199231132, 0.0]
  - [6.179825941420039e-09, 0.0]
  arclength: 26.124461824683596
  newton_iterations: 4
- parameter: 10.085993348445117
  frequency_hz: 10.0859933484
  initial_state: [0.24592561582232264, -1.1440360632042996, 93.3742247832805, 19.952738565686424]
  metrics:
    stroke_amplitude_deg: 91.58509015809797
    mean_lift_N: 0.05909626857029666
    mean_lift_gf: 6.026142318762948
    mean_drag_N: 0.03208470344080207
    lift_to_drag: 1.8418829608112888
    lift_coefficient: 1.3139708223017539
    aero_power_W: 0.251403999137103
    damping_power_W: 0.002293521281374068
    input_power_W: 0.25369618188261406
    rotation_amplitude_deg: 68.95591973303301
    alpha_midstroke_deg: 24.478413548001036
    flip_phase_deg: -18.807064145622096
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.17053701876770094, 0.07972727184626845]
    - [0.17053701876770094, -0.07972727184626845]
    - [0.0020024304021055914, 0.0]
    - [1.367061821911728e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.276137201047749e-06}
  stable: true
  collocation_multipliers:
  - [0.17053701876770094, 0.07972727184626845]
  - [0.17053701876770094, -0.07972727184626845]
  - [0.0020024304021055914, 0.0]
  - [1.367061821911728e-09, 0.0]
  arclength: 26.383906899511906
  newton_iterations: 5
- parameter: 10.113397713257847
  frequency_hz: 10.1133977133
  initial_state: [0.22708562791292508, -1.1468111424197422, 93.95082065694228, 2.056435437700178]
  metrics:
    stroke_amplitude_deg: 91.47881114757588
    mean_lift_N: 0.05924904484777565
    mean_lift_gf: 6.041721163473322
    mean_drag_N: 0.0321646842911399
    lift_to_drag: 1.8420527405610636
    lift_coefficient: 1.3132842264239812
    aero_power_W: 0.25255697755962214
    damping_power_W: 0.002306890672411025
    input_power_W: 0.25486929786658896
    rotation_amplitude_deg: 68.96646646806694
    alpha_midstroke_deg: 24.483274339352345
    flip_phase_deg: -18.87407815070271
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20937147277752322, 0.027374760824119684]
    - [0.20937147277752322, -0.027374760824119684]
    - [0.007020795820332366, 0.0]
    - [3.26752082568875e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.13036038520289e-05}
  stable: true
  collocation_multipliers:
  - [0.20937147277752322, 0.027374760824119684]
  - [0.20937147277752322, -0.027374760824119684]
  - [0.007020795820332366, 0.0]
  - [3.26752082568875e-10, 0.0]
  arclength: 26.72118549678871
  newton_iterations: 6
- parameter: 10.14052798499153
  frequency_hz: 10.140527985
  initial_state: [0.208420808330565, -1.14475143486271, 94.50393886940049, -18.846660350694858]
  metrics:
    stroke_amplitude_deg: 91.3682301948209
    mean_lift_N: 0.05938766829777711
    mean_lift_gf: 6.055856821419864
    mean_drag_N: 0.03223493670673436
    lift_to_drag: 1.8423386041694987
    lift_coefficient: 1.312493871177462
    aero_power_W: 0.2536387008981156
    damping_power_W: 0.0023203701390821525
    input_power_W: 0.25597206419548985
    rotation_amplitude_deg: 68.97879701274695
    alpha_midstroke_deg: 24.495103364708164
    flip_phase_deg: -18.951633027243076
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2654574417009741, 0.0]
    - [0.1813500890629, 0.0]
    - [0.018773012567538924, 0.0]
    - [1.173033621784687e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.076006373177318e-05}
  stable: true
  collocation_multipliers:
  - [0.2654574417009741, 0.0]
  - [0.1813500890629, 0.0]
  - [0.018773012567538924, 0.0]
  - [1.173033621784687e-10, 0.0]
  arclength: 27.058464094065513
  newton_iterations: 6
- parameter: 10.166046103792025
  frequency_hz: 10.1660461038
  initial_state: [0.19004135759050497, -1.1384988288533175, 94.83893677660144, -28.171014189505804]
  metrics:
    stroke_amplitude_deg: 91.2385440333148
    mean_lift_N: 0.05948415132496089
    mean_lift_gf: 6.065695352129513
    mean_drag_N: 0.032293445762472936
    lift_to_drag: 1.8419883639077408
    lift_coefficient: 1.311755816305577
    aero_power_W: 0.25458619598173626
    damping_power_W: 0.002335158276369536
    input_power_W: 0.2569019829979728
    rotation_amplitude_deg: 68.99348856870581
    alpha_midstroke_deg: 24.466965369918967
    flip_phase_deg: -19.04487594390698
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2694800443820592, 0.0]
    - [0.1774897661323107, 0.0]
    - [0.007598612932146844, 0.0]
    - [3.1046925465278567e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.54033110486472e-05}
  stable: true
  collocation_multipliers:
  - [0.2694800443820592, 0.0]
  - [0.1774897661323107, 0.0]
  - [0.007598612932146844, 0.0]
  - [3.1046925465278567e-10, 0.0]
  arclength: 27.395742691342317
  newton_iterations: 7
- parameter: 10.181102822788514
  frequency_hz: 10.1811028228
  initial_state: [0.17951142710069085, -1.135010156603113, 94.92749496239284, -24.59347869742747]
  metrics:
    stroke_amplitude_deg: 91.16615320859694
    mean_lift_N: 0.05954708063361738
    mean_lift_gf: 6.072112355760365
    mean_drag_N: 0.03232750860091051
    lift_to_drag: 1.8419941161794398
    lift_coefficient: 1.3113425057698733
    aero_power_W: 0.25511772560787094
    damping_power_W: 0.0023426300292090575
    input_power_W: 0.25743912305462746
    rotation_amplitude_deg: 69.00340570525357
    alpha_midstroke_deg: 24.477327188946507
    flip_phase_deg: -19.08899809912928
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2019985492867103, 0.03654326468179017]
    - [0.2019985492867103, -0.03654326468179017]
    - [0.005017465916843912, 0.0]
    - [5.391279832392879e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.247612950432788e-05}
  stable: true
  collocation_multipliers:
  - [0.2019985492867103, 0.03654326468179017]
  - [0.2019985492867103, -0.03654326468179017]
  - [0.005017465916843912, 0.0]
  - [5.391279832392879e-10, 0.0]
  arclength: 27.5981098497084
  newton_iterations: 5
- parameter: 10.200952986683435
  frequency_hz: 10.2009529867
  initial_state: [0.16557739631144786, -1.1315282640400028, 94.96931932181505, -14.229091096797767]
  metrics:
    stroke_amplitude_deg: 91.06273385307584
    mean_lift_N: 0.05962172659049019
    mean_lift_gf: 6.079724125006011
    mean_drag_N: 0.03236939163056564
    lift_to_drag: 1.8419168105152408
    lift_coefficient: 1.310853804746356
    aero_power_W: 0.25577039237440535
    damping_power_W: 0.002352166794240642
    input_power_W: 0.25809969414564404
    rotation_amplitude_deg: 69.013588438948
    alpha_midstroke_deg: 24.476257572736337
    flip_phase_deg: -19.145814680613555
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.30382307814972764, 0.0]
    - [0.16780896470718004, 0.0]
    - [0.0030268869289401435, 0.0]
    - [7.830632845745707e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.858988801842477e-05}
  stable: true
  collocation_multipliers:
  - [0.30382307814972764, 0.0]
  - [0.16780896470718004, 0.0]
  - [0.0030268869289401435, 0.0]
  - [7.830632845745707e-10, 0.0]
  arclength: 27.861187155584307
  newton_iterations: 5
- parameter: 10.214420533386624
  frequency_hz: 10.2144205334
  initial_state: [0.15659341419939665, -1.1303472937499572, 95.0088986101998, -7.132269519397839]
  metrics:
    stroke_amplitude_deg: 91.00057858817631
    mean_lift_N: 0.059681455540527936
    mean_lift_gf: 6.085814782879774
    mean_drag_N: 0.03239464702556734
    lift_to_drag: 1.8423246128727564
    lift_coefficient: 1.3104975165015693
    aero_power_W: 0.2561870658721843
    damping_power_W: 0.002357050517212773
    input_power_W: 0.2585534486119243
    rotation_amplitude_deg: 69.01070967020713
    alpha_midstroke_deg: 24.501331188088766
    flip_phase_deg: -19.177280655350312
    flip_duration: 0.132
    floquet_multipliers:
    - [0.44916034471028154, 0.0]
    - [0.14611390541609623, 0.0]
    - [0.010128009970524343, 0.0]
    - [1.6823553017207393e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.60939781593321e-05}
  stable: true
  collocation_multipliers:
  - [0.44916034471028154, 0.0]
  - [0.14611390541609623, 0.0]
  - [0.010128009970524343, 0.0]
  - [1.6823553017207393e-10, 0.0]
  arclength: 28.032187404403647
  newton_iterations: 4
- parameter: 10.231104431225026
  frequency_hz: 10.2311044312
  initial_state: [0.1445377479108028, -1.1300541116754257, 95.01972444465228, 3.3812715360433834]
  metrics:
    stroke_amplitude_deg: 90.89541051504604
    mean_lift_N: 0.059728435581796926
    mean_lift_gf: 6.09060541385661
    mean_drag_N: 0.0324316388992563
    lift_to_drag: 1.8416718244592498
    lift_coefficient: 1.3102819695753296
    aero_power_W: 0.25667240981663
    damping_power_W: 0.0023652581958437066
    input_power_W: 0.25901820950104004
    rotation_amplitude_deg: 69.02529887609364
    alpha_midstroke_deg: 24.510638254631843
    flip_phase_deg: -19.213967920643853
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.5668088676447197, 0.0]
    - [0.13737151555601917, 0.0]
    - [0.0010075985212728152, 0.0]
    - [1.636474133525931e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.512410602762084e-05}
  stable: true
  collocation_multipliers:
  - [0.5668088676447197, 0.0]
  - [0.13737151555601917, 0.0]
  - [0.0010075985212728152, 0.0]
  - [1.636474133525931e-09, 0.0]
  arclength: 28.25448772786879
  newton_iterations: 5
- parameter: 10.242037924364103
  frequency_hz: 10.2420379244
  initial_state: [0.13686169609357585, -1.130738547059099, 95.02849401585047, 10.52302686053304]
  metrics:
    stroke_amplitude_deg: 90.8284356063399
    mean_lift_N: 0.05976190688251484
    mean_lift_gf: 6.094018536657762
    mean_drag_N: 0.032453410024989776
    lift_to_drag: 1.841467717460106
    lift_coefficient: 1.3101486997033338
    aero_power_W: 0.2569679623410248
    damping_power_W: 0.0023697807483708585
    input_power_W: 0.259315581884327
    rotation_amplitude_deg: 69.02761862973387
    alpha_midstroke_deg: 24.503739589067685
    flip_phase_deg: -19.234111705567326
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.16732611688954588, 0.08204159368949035]
    - [0.16732611688954588, -0.08204159368949035]
    - [1.961432009512218e-05, 0.0]
    - [1.9059002965191056e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.546036804892014e-05}
  stable: true
  collocation_multipliers:
  - [0.16732611688954588, 0.08204159368949035]
  - [0.16732611688954588, -0.08204159368949035]
  - [1.961432009512218e-05, 0.0]
  - [1.9059002965191056e-07, 0.0]
  arclength: 28.39898293812113
  newton_iterations: 5
- parameter: 10.25670016526778
  frequency_hz: 10.2567001653
  initial_state: [0.12670720753148865, -1.1326270166769328, 95.05243702792137, 19.754303695008247]
  metrics:
    stroke_amplitude_deg: 90.7415436106474
    mean_lift_N: 0.059809595553792956
    mean_lift_gf: 6.098881427785528
    mean_drag_N: 0.03248279297101406
    lift_to_drag: 1.84127010282533
    lift_coefficient: 1.309953233635207
    aero_power_W: 0.2573512172035678
    damping_power_W: 0.002375328380798226
    input_power_W: 0.25971117097802965
    rotation_amplitude_deg: 69.02862596233156
    alpha_midstroke_deg: 24.50037418825663
    flip_phase_deg: -19.256811497502017
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4890469785369183, 0.0]
    - [0.13882401809073627, 0.0]
    - [0.0002715890464609736, 0.0]
    - [7.312894450802135e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.9198864178518836e-05}
  stable: true
  collocation_multipliers:
  - [0.4890469785369183, 0.0]
  - [0.13882401809073627, 0.0]
  - [0.0002715890464609736, 0.0]
  - [7.312894450802135e-09, 0.0]
  arclength: 28.586826711449174
  newton_iterations: 4
- parameter: 10.276667709683498
  frequency_hz: 10.2766677097
  initial_state: [0.1129935731317486, -1.1370047124014462, 95.10435048533074, 31.226073467313647]
  metrics:
    stroke_amplitude_deg: 90.62072015843313
    mean_lift_N: 0.059872540336802935
    mean_lift_gf: 6.105300009361294
    mean_drag_N: 0.03252005514123847
    lift_to_drag: 1.841095904566255
    lift_coefficient: 1.3097264852452581
    aero_power_W: 0.2578361936165502
    damping_power_W: 0.002382371405004644
    input_power_W: 0.26021817727781527
    rotation_amplitude_deg: 69.03455700382452
    alpha_midstroke_deg: 24.47846067217814
    flip_phase_deg: -19.282919319527544
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.49326609997279913, 0.0]
    - [0.13894125273365973, 0.0]
    - [0.0015561696947959482, 0.0]
    - [1.3114161247986514e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4900716914761448e-06}
  stable: true
  collocation_multipliers:
  - [0.49326609997279913, 0.0]
  - [0.13894125273365973, 0.0]
  - [0.0015561696947959482, 0.0]
  - [1.3114161247986514e-09, 0.0]
  arclength: 28.83102361677563
  newton_iterations: 5
- parameter: 10.28837536064682
  frequency_hz: 10.2883753606
  initial_state: [0.10454298595067633, -1.1407399422434354, 95.17305106101763, 34.00689995966801]
  metrics:
    stroke_amplitude_deg: 90.53247826189804
    mean_lift_N: 0.059893824430445705
    mean_lift_gf: 6.107470382897901
    mean_drag_N: 0.03254365066713169
    lift_to_drag: 1.8404150487928215
    lift_coefficient: 1.3097614295700084
    aero_power_W: 0.2580814782149883
    damping_power_W: 0.0023871169450747597
    input_power_W: 0.2604461264050818
    rotation_amplitude_deg: 69.03774865305532
    alpha_midstroke_deg: 24.513897011240047
    flip_phase_deg: -19.29343678197529
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21413516136983818, 0.013147040396947349]
    - [0.21413516136983818, -0.013147040396947349]
    - [0.0014135896666415371, 0.0]
    - [2.223605585861548e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.627025977069791e-05}
  stable: true
  collocation_multipliers:
  - [0.21413516136983818, 0.013147040396947349]
  - [0.21413516136983818, -0.013147040396947349]
  - [0.0014135896666415371, 0.0]
  - [2.223605585861548e-09, 0.0]
  arclength: 28.989751605237828
  newton_iterations: 4
- parameter: 10.304337562175586
  frequency_hz: 10.3043375622
  initial_state: [0.0933673720995212, -1.1453863969075322, 95.36512255965303, 29.694554735409728]
  metrics:
    stroke_amplitude_deg: 90.42136769700576
    mean_lift_N: 0.05993067447570204
    mean_lift_gf: 6.111228041757586
    mean_drag_N: 0.032572910186998635
    lift_to_drag: 1.839893154515348
    lift_coefficient: 1.3097229514985032
    aero_power_W: 0.25840951055737627
    damping_power_W: 0.002392858932304163
    input_power_W: 0.2607711304707354
    rotation_amplitude_deg: 69.04481574609014
    alpha_midstroke_deg: 24.487621258510927
    flip_phase_deg: -19.306386547671902
    flip_duration: 0.133
    floquet_multipliers:
    - [0.15273009964883244, 0.09773684282456228]
    - [0.15273009964883244, -0.09773684282456228]
    - [0.0002941583169874979, 0.0]
    - [1.4962155274313124e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001197947751678792}
  stable: true
  collocation_multipliers:
  - [0.15273009964883244, 0.09773684282456228]
  - [0.15273009964883244, -0.09773684282456228]
  - [0.0002941583169874979, 0.0]
  - [1.4962155274313124e-08, 0.0]
  arclength: 29.196097990238684
  newton_iterations: 4
- parameter: 10.327683859688802
  frequency_hz: 10.3276838597
  initial_state: [0.07763173727593478, -1.1494240881757964, 95.76035472615074, 12.684202594150866]
  metrics:
    stroke_amplitude_deg: 90.27915104138378
    mean_lift_N: 0.05999885077330053
    mean_lift_gf: 6.118180089357786
    mean_drag_N: 0.032608891192500884
    lift_to_drag: 1.8399537236365324
    lift_coefficient: 1.3094071245335928
    aero_power_W: 0.25887232111039105
    damping_power_W: 0.0023996264722081656
    input_power_W: 0.26128624046881477
    rotation_amplitude_deg: 69.0472156569637
    alpha_midstroke_deg: 24.515560451827895
    flip_phase_deg: -19.32912091922937
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.2719938722693031, 0.0]
    - [0.17817475826835602, 0.0]
    - [0.002131349465803561, 0.0]
    - [1.4652912098398926e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.470202407103822e-05}
  stable: true
  collocation_multipliers:
  - [0.2719938722693031, 0.0]
  - [0.17817475826835602, 0.0]
  - [0.002131349465803561, 0.0]
  - [1.4652912098398926e-09, 0.0]
  arclength: 29.464348290739796
  newton_iterations: 5
- parameter: 10.356003582347098
  frequency_hz: 10.3560035823
  initial_state: [0.05732359065489021, -1.1483968122131705, 96.27077547465954, -20.531850628911805]
  metrics:
    stroke_amplitude_deg: 90.05504501369597
    mean_lift_N: 0.060034137764365045
    mean_lift_gf: 6.121778361047355
    mean_drag_N: 0.03265508548323319
    lift_to_drag: 1.8384314992894346
    lift_coefficient: 1.309514674101171
    aero_power_W: 0.25929352168506237
    damping_power_W: 0.002409542331358871
    input_power_W: 0.26168617656081195
    rotation_amplitude_deg: 69.0556292484692
    alpha_midstroke_deg: 24.547710143890587
    flip_phase_deg: -19.341386153668275
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.4789377186535465, 0.0]
    - [0.13851635795196202, 0.0]
    - [0.006836171186406012, 0.0]
    - [3.4516151859695674e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.453323530969423e-05}
  stable: true
  collocation_multipliers:
  - [0.4789377186535465, 0.0]
  - [0.13851635795196202, 0.0]
  - [0.006836171186406012, 0.0]
  - [3.4516151859695674e-10, 0.0]
  arclength: 29.813073681391245
  newton_iterations: 5
- parameter: 10.375223568013432
  frequency_hz: 10.375223568
  initial_state: [0.04437878786882433, -1.1441620827763135, 96.5155621701981, -34.720965873282914]
  metrics:
    stroke_amplitude_deg: 89.92953222616337
    mean_lift_N: 0.06007785944377129
    mean_lift_gf: 6.126236731582272
    mean_drag_N: 0.03267722095367181
    lift_to_drag: 1.8385241367051006
    lift_coefficient: 1.309264599183252
    aero_power_W: 0.2595750956477285
    damping_power_W: 0.0024143951380847443
    input_power_W: 0.26201969788923807
    rotation_amplitude_deg: 69.0546572416742
    alpha_midstroke_deg: 24.478416690288796
    flip_phase_deg: -19.35652525385922
    flip_duration: 0.134
    floquet_multipliers:
    - [0.4573188443742333, 0.0]
    - [0.1381515211050968, 0.0]
    - [0.012154904452208104, 0.0]
    - [2.2633043197947964e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001152856203871262}
  stable: true
  collocation_multipliers:
  - [0.4573188443742333, 0.0]
  - [0.1381515211050968, 0.0]
  - [0.012154904452208104, 0.0]
  - [2.2633043197947964e-10, 0.0]
  arclength: 30.039745185314686
  newton_iterations: 5
- parameter: 10.398330128726645
  frequency_hz: 10.3983301287
  initial_state: [0.027416003441156744, -1.135636012634682, 96.5528187868839, -37.9419292119053]
  metrics:
    stroke_amplitude_deg: 89.722527190404
    mean_lift_N: 0.06007907235452711
    mean_lift_gf: 6.126360414058533
    mean_drag_N: 0.03270932029268721
    lift_to_drag: 1.8367569798739882
    lift_coefficient: 1.3095002667767133
    aero_power_W: 0.25978789247440154
    damping_power_W: 0.002422816502374588
    input_power_W: 0.26218953295253317
    rotation_amplitude_deg: 69.06262000785505
    alpha_midstroke_deg: 24.548889988207062
    flip_phase_deg: -19.359746826279245
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.44192841150245216, 0.0]
    - [0.14069437778432164, 0.0]
    - [0.007574509007874765, 0.0]
    - [3.830351086486056e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.076609315595258e-05}
  stable: true
  collocation_multipliers:
  - [0.44192841150245216, 0.0]
  - [0.14069437778432164, 0.0]
  - [0.007574509007874765, 0.0]
  - [3.830351086486056e-10, 0.0]
  arclength: 30.33441814041516
  newton_iterations: 6
- parameter: 10.422696143850661
  frequency_hz: 10.4226961439
  initial_state: [0.010354503001229658, -1.128860927965179, 96.43342981839004, -25.841093445720873]
  metrics:
    stroke_amplitude_deg: 89.526875755345
    mean_lift_N: 0.06009457077159638
    mean_lift_gf: 6.127940812774635
    mean_drag_N: 0.03273242274629513
    lift_to_drag: 1.8359340901033145
    lift_coefficient: 1.3094255082368988
    aero_power_W: 0.2599842312798889
    damping_power_W: 0.0024297667482803278
    input_power_W: 0.26240970136933517
    rotation_amplitude_deg: 69.06388862889966
    alpha_midstroke_deg: 24.5161654437265
    flip_phase_deg: -19.3717139582425
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3940103137673827, 0.0]
    - [0.14601919522695087, 0.0]
    - [0.006114295036782941, 0.0]
    - [5.4227283434968e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6373856651021716e-05}
  stable: true
  collocation_multipliers:
  - [0.3940103137673827, 0.0]
  - [0.14601919522695087, 0.0]
  - [0.006114295036782941, 0.0]
  - [5.4227283434968e-10, 0.0]
  arclength: 30.629091095515633
  newton_iterations: 5
- parameter: 10.438034508299067
  frequency_hz: 10.4380345083
  initial_state: [-0.00014640329216555778, -1.1261011461280102, 96.36320341732112, -17.633737486837283]
  metrics:
    stroke_amplitude_deg: 89.40795416018736
    mean_lift_N: 0.060106152361077116
    mean_lift_gf: 6.129121806231192
    mean_drag_N: 0.0327431675807995
    lift_to_drag: 1.8356853292447852
    lift_coefficient: 1.3093077169620557
    aero_power_W: 0.2600932645366987
    damping_power_W: 0.0024338756271896035
    input_power_W: 0.2625435855679483
    rotation_amplitude_deg: 69.06473605152158
    alpha_midstroke_deg: 24.531032864217135
    flip_phase_deg: -19.381163090002186
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.4156017533560239, 0.0]
    - [0.14337390418418558, 0.0]
    - [0.005180871580579546, 0.0]
    - [6.341942745411749e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.26387577684216e-05}
  stable: true
  collocation_multipliers:
  - [0.4156017533560239, 0.0]
  - [0.14337390418418558, 0.0]
  - [0.005180871580579546, 0.0]
  - [6.341942745411749e-10, 0.0]
  arclength: 30.82062851633094
  newton_iterations: 4
- parameter: 10.457753209854838
  frequency_hz: 10.4577532099
  initial_state: [-0.013932262039345434, -1.1240669695119232, 96.2463302439736, -5.752147579498619]
  metrics:
    stroke_amplitude_deg: 89.23988944246896
    mean_lift_N: 0.06010433655893384
    mean_lift_gf: 6.1289366459426855
    mean_drag_N: 0.03275540020532096
    lift_to_drag: 1.8349443506164267
    lift_coefficient: 1.3092529288780579
    aero_power_W: 0.26017737351168246
    damping_power_W: 0.0024397702581154855
    input_power_W: 0.26263683897415874
    rotation_amplitude_deg: 69.06786064189119
    alpha_midstroke_deg: 24.53663002509709
    flip_phase_deg: -19.39157994132326
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.18398201931700597, 0.05934240283165383]
    - [0.18398201931700597, -0.05934240283165383]
    - [0.0012602832143751813, 0.0]
    - [3.979704848756384e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.49902581744285e-05}
  stable: true
  collocation_multipliers:
  - [0.18398201931700597, 0.05934240283165383]
  - [0.18398201931700597, -0.05934240283165383]
  - [0.0012602832143751813, 0.0]
  - [3.979704848756384e-09, 0.0]
  arclength: 31.06962716339084
  newton_iterations: 5
- parameter: 10.483516159553073
  frequency_hz: 10.4835161596
  initial_state: [-0.03234774694329572, -1.1247700674606953, 96.05254343339438, 12.170346647875629]
  metrics:
    stroke_amplitude_deg: 88.99616564064742
    mean_lift_N: 0.06007374765006152
    mean_lift_gf: 6.125817445311245
    mean_drag_N: 0.032768422056888936
    lift_to_drag: 1.8332816742218492
    lift_coefficient: 1.3093048233609308
    aero_power_W: 0.2601850546658191
    damping_power_W: 0.0024482488961092403
    input_power_W: 0.2626273598137532
    rotation_amplitude_deg: 69.07235736113046
    alpha_midstroke_deg: 24.528574009425764
    flip_phase_deg: -19.403975741847134
    flip_duration: 0.136
    floquet_multipliers:
    - [0.44052665967448434, 0.0]
    - [0.13982936746732866, 0.0]
    - [0.007476002345127593, 0.0]
    - [4.706416859929447e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2631869655042905e-05}
  stable: true
  collocation_multipliers:
  - [0.44052665967448434, 0.0]
  - [0.13982936746732866, 0.0]
  - [0.007476002345127593, 0.0]
  - [4.706416859929447e-10, 0.0]
  arclength: 31.39332540456871
  newton_iterations: 6
- parameter: 10.510495357883542
  frequency_hz: 10.5104953579
  initial_state: [-0.05103083888365284, -1.1298476383262916, 95.88235983744258, 31.226734620954094]
  metrics:
    stroke_amplitude_deg: 88.75516923081564
    mean_lift_N: 0.06004738312499669
    mean_lift_gf: 6.123129011945638
    mean_drag_N: 0.03277074671446667
    lift_to_drag: 1.8323471127525064
    lift_coefficient: 1.3091004567596625
    aero_power_W: 0.2601542811817933
    damping_power_W: 0.0024561758944424343
    input_power_W: 0.26262259787952247
    rotation_amplitude_deg: 69.07405899500405
    alpha_midstroke_deg: 24.510535819510782
    flip_phase_deg: -19.427518544415527
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3697669531835043, 0.0]
    - [0.14835196833837877, 0.0]
    - [0.0008831801825124158, 0.0]
    - [4.956948546210801e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.622908837537827e-05}
  stable: true
  collocation_multipliers:
  - [0.3697669531835043, 0.0]
  - [0.14835196833837877, 0.0]
  - [0.0008831801825124158, 0.0]
  - [4.956948546210801e-09, 0.0]
  arclength: 31.71702364574658
  newton_iterations: 6
- parameter: 10.536168862064057
  frequency_hz: 10.5361688621
  initial_state: [-0.06900227862837027, -1.1395477896926367, 95.73658146723679, 48.13894882580504]
  metrics:
    stroke_amplitude_deg: 88.50688361450436
    mean_lift_N: 0.05999630803408992
    mean_lift_gf: 6.117920802117942
    mean_drag_N: 0.032765225852706886
    lift_to_drag: 1.8310970387873382
    lift_coefficient: 1.3089334132755552
    aero_power_W: 0.2600295722698971
    damping_power_W: 0.00246470156152277
    input_power_W: 0.2624977754215121
    rotation_amplitude_deg: 69.08187693127958
    alpha_midstroke_deg: 24.579816792040067
    flip_phase_deg: -19.455554841539744
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.24935190673312455, 0.0]
    - [0.1753659725034828, 0.0]
    - [0.0001909282841699481, 0.0]
    - [3.135460986154478e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.333950387430102e-05}
  stable: true
  collocation_multipliers:
  - [0.24935190673312455, 0.0]
  - [0.1753659725034828, 0.0]
  - [0.0001909282841699481, 0.0]
  - [3.135460986154478e-08, 0.0]
  arclength: 32.04072188692445
  newton_iterations: 6
- parameter: 10.56088308509329
  frequency_hz: 10.5608830851
  initial_state: [-0.08660881075537125, -1.150234153023008, 95.910563468105, 36.4848400390677]
  metrics:
    stroke_amplitude_deg: 88.2530999546298
    mean_lift_N: 0.05992119601264939
    mean_lift_gf: 6.110261507512697
    mean_drag_N: 0.032749896258747274
    lift_to_drag: 1.8296606358453684
    lift_coefficient: 1.308677501988018
    aero_power_W: 0.25982137922603243
    damping_power_W: 0.002474122489550707
    input_power_W: 0.26227555251169055
    rotation_amplitude_deg: 69.0896693751031
    alpha_midstroke_deg: 24.574774636744003
    flip_phase_deg: -19.49715626732937
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.5242013976586416, 0.0]
    - [0.135552408316188, 0.0]
    - [0.0004703004310588096, 0.0]
    - [8.386510177638881e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.60620031167619e-05}
  stable: true
  collocation_multipliers:
  - [0.5242013976586416, 0.0]
  - [0.135552408316188, 0.0]
  - [0.0004703004310588096, 0.0]
  - [8.386510177638881e-09, 0.0]
  arclength: 32.364420128102324
  newton_iterations: 6
- parameter: 10.586112623892825
  frequency_hz: 10.5861126239
  initial_state: [-0.1041327172425685, -1.154623488235333, 96.33365828792806, -1.9231064113856153]
  metrics:
    stroke_amplitude_deg: 88.00743976652825
    mean_lift_N: 0.05984535986759144
    mean_lift_gf: 6.1025283728481625
    mean_drag_N: 0.03272007789852112
    lift_to_drag: 1.8290103114423308
    lift_coefficient: 1.3080708262388199
    aero_power_W: 0.2595707177133764
    damping_power_W: 0.002483043060867277
    input_power_W: 0.26205827458461195
    rotation_amplitude_deg: 69.08683153759162
    alpha_midstroke_deg: 24.566942445476855
    flip_phase_deg: -19.560931123123822
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.29047784379951747, 0.0]
    - [0.15155990452013704, 0.0]
    - [0.0024338454652990857, 0.0]
    - [2.8391327997850984e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.72244527497102e-05}
  stable: true
  collocation_multipliers:
  - [0.29047784379951747, 0.0]
  - [0.15155990452013704, 0.0]
  - [0.0024338454652990857, 0.0]
  - [2.8391327997850984e-09, 0.0]
  arclength: 32.6881183692802
  newton_iterations: 7
- parameter: 10.599009592225299
  frequency_hz: 10.5990095922
  initial_state: [-0.11354367268556803, -1.1527158360249485, 96.54647814366194, -26.336276668515126]
  metrics:
    stroke_amplitude_deg: 87.86703615578392
    mean_lift_N: 0.05978305799288533
    mean_lift_gf: 6.096175349674489
    mean_drag_N: 0.03269903779133372
    lift_to_drag: 1.8282818709952906
    lift_coefficient: 1.3077001451499362
    aero_power_W: 0.25939480935882986
    damping_power_W: 0.0024893805638447094
    input_power_W: 0.2618699068624879
    rotation_amplitude_deg: 69.09187043241542
    alpha_midstroke_deg: 24.5355778161797
    flip_phase_deg: -19.60913693679543
    flip_duration: 0.136
    floquet_multipliers:
    - [0.1824559853578096, 0.0]
    - [0.17719481404019516, 0.0]
    - [2.7821346978687763e-06, 1.310885129538288e-06]
    - [2.7821346978687763e-06, -1.310885129538288e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.454257939675493e-05}
  stable: true
  collocation_multipliers:
  - [0.1824559853578096, 0.0]
  - [0.17719481404019516, 0.0]
  - [2.7821346978687763e-06, 1.310885129538288e-06]
  - [2.7821346978687763e-06, -1.310885129538288e-06]
  arclength: 32.882337313986916
  newton_iterations: 5
- parameter: 10.616917605877038
  frequency_hz: 10.6169176059
  initial_state: [-0.1262337345402985, -1.145769757222721, 96.71645011186023, -50.464881527534]
  metrics:
    stroke_amplitude_deg: 87.68619455283651
    mean_lift_N: 0.05970298319076571
    mean_lift_gf: 6.088009992277252
    mean_drag_N: 0.03266073114039334
    lift_to_drag: 1.8279744851433444
    lift_coefficient: 1.306920781667198
    aero_power_W: 0.2591524254774089
    damping_power_W: 0.0024977131105527565
    input_power_W: 0.2616465782856317
    rotation_amplitude_deg: 69.09768802861909
    alpha_midstroke_deg: 24.567398865644318
    flip_phase_deg: -19.69356200418314
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.22140591278666022, 0.0]
    - [0.14378675379801956, 0.0]
    - [0.01578185925411263, 0.0]
    - [6.65187461596713e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3607295586629638e-05}
  stable: true
  collocation_multipliers:
  - [0.22140591278666022, 0.0]
  - [0.14378675379801956, 0.0]
  - [0.01578185925411263, 0.0]
  - [6.65187461596713e-10, 0.0]
  arclength: 33.13482194210565
  newton_iterations: 6
- parameter: 10.63302928904263
  frequency_hz: 10.633029289
  initial_state: [-0.1378822828600633, -1.1362632056842337, 96.64198568022132, -56.26251582927544]
  metrics:
    stroke_amplitude_deg: 87.51380070974565
    mean_lift_N: 0.05960600014823547
    mean_lift_gf: 6.07812047419205
    mean_drag_N: 0.03261181722262837
    lift_to_drag: 1.8277423714639442
    lift_coefficient: 1.3059767314994994
    aero_power_W: 0.2588871346834388
    damping_power_W: 0.0025070149136407656
    input_power_W: 0.26138736055370965
    rotation_amplitude_deg: 69.10658990184771
    alpha_midstroke_deg: 24.592339064928286
    flip_phase_deg: -19.80444489292488
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.21540796778878396, 0.0]
    - [0.1342623182679228, 0.0]
    - [0.0227115194149981, 0.0]
    - [5.422150551566632e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.597311268441439e-05}
  stable: true
  collocation_multipliers:
  - [0.21540796778878396, 0.0]
  - [0.1342623182679228, 0.0]
  - [0.0227115194149981, 0.0]
  - [5.422150551566632e-10, 0.0]
  arclength: 33.38730657022439
  newton_iterations: 6
- parameter: 10.649250822681402
  frequency_hz: 10.6492508227
  initial_state: [-0.14950378786280044, -1.127203897656203, 96.37837424132859, -47.452636878108954]
  metrics:
    stroke_amplitude_deg: 87.33199923019085
    mean_lift_N: 0.059501638905677355
    mean_lift_gf: 6.067478589087747
    mean_drag_N: 0.03256099621937313
    lift_to_drag: 1.8273900007480448
    lift_coefficient: 1.3051384440528104
    aero_power_W: 0.2585694721239825
    damping_power_W: 0.0025155769863631165
    input_power_W: 0.2610735340136394
    rotation_amplitude_deg: 69.11086398522437
    alpha_midstroke_deg: 24.548306648071495
    flip_phase_deg: -19.91157157267575
    flip_duration: 0.135
    floquet_multipliers:
    - [0.22650491558830826, 0.0]
    - [0.16187550738280648, 0.0]
    - [0.008168916847677768, 0.0]
    - [1.2015405707797038e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.410671786290407e-05}
  stable: true
  collocation_multipliers:
  - [0.22650491558830826, 0.0]
  - [0.16187550738280648, 0.0]
  - [0.008168916847677768, 0.0]
  - [1.2015405707797038e-09, 0.0]
  arclength: 33.639791198343126
  newton_iterations: 6
- parameter: 10.66667191111956
  frequency_hz: 10.6666719111
  initial_state: [-0.16177151946670992, -1.119635274305367, 96.08334639562803, -36.97888131877193]
  metrics:
    stroke_amplitude_deg: 87.12313320152415
    mean_lift_N: 0.05939458863620855
    mean_lift_gf: 6.056562499549647
    mean_drag_N: 0.032518627071750544
    lift_to_drag: 1.8264789748090438
    lift_coefficient: 1.3047719288796096
    aero_power_W: 0.25815856150969946
    damping_power_W: 0.002522036996454047
    input_power_W: 0.26065786635355803
    rotation_amplitude_deg: 69.11678348878512
    alpha_midstroke_deg: 24.596507081153405
    flip_phase_deg: -19.977582296242165
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.16640171097244252, 0.059402087539584876]
    - [0.16640171097244252, -0.059402087539584876]
    - [-9.215068500993886e-07, 3.448871235107059e-06]
    - [-9.215068500993886e-07, -3.448871235107059e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.721069083193833e-05}
  stable: true
  collocation_multipliers:
  - [0.16640171097244252, 0.059402087539584876]
  - [0.16640171097244252, -0.059402087539584876]
  - [-9.215068500993886e-07, 3.448871235107059e-06]
  - [-9.215068500993886e-07, -3.448871235107059e-06]
  arclength: 33.89227582646186
  newton_iterations: 6
- parameter: 10.686392905761112
  frequency_hz: 10.6863929058
  initial_state: [-0.17520603555519035, -1.1139339381277498, 95.77730664270642, -25.314087972116624]
  metrics:
    stroke_amplitude_deg: 86.8901584765221
    mean_lift_N: 0.059292039237239996
    mean_lift_gf: 6.046105371073709
    mean_drag_N: 0.032481881738413446
    lift_to_drag: 1.8253880644827467
    lift_coefficient: 1.3046845040450958
    aero_power_W: 0.25765892479448915
    damping_power_W: 0.0025263452685693726
    input_power_W: 0.26017486185414307
    rotation_amplitude_deg: 69.11683496284691
    alpha_midstroke_deg: 24.586198887652994
    flip_phase_deg: -20.007464998988816
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.208587630828803, 0.037755163732848686]
    - [0.208587630828803, -0.037755163732848686]
    - [0.00023405781602578194, 0.0]
    - [3.4720750478834624e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.000466778873902e-05}
  stable: true
  collocation_multipliers:
  - [0.208587630828803, 0.037755163732848686]
  - [0.208587630828803, -0.037755163732848686]
  - [0.00023405781602578194, 0.0]
  - [3.4720750478834624e-08, 0.0]
  arclength: 34.1447604545806
  newton_iterations: 6
- parameter: 10.7062839829937
  frequency_hz: 10.706283983
  initial_state: [-0.18868615028062372, -1.1104134799452061, 95.45633195077444, -12.747492895733]
  metrics:
    stroke_amplitude_deg: 86.64394002602607
    mean_lift_N: 0.05918269898974879
    mean_lift_gf: 6.034955768763929
    mean_drag_N: 0.03244798917438291
    lift_to_drag: 1.8239250103199751
    lift_coefficient: 1.3048285012582124
    aero_power_W: 0.25708979521606623
    damping_power_W: 0.002529760188417553
    input_power_W: 0.25961212305837184
    rotation_amplitude_deg: 69.11431230580212
    alpha_midstroke_deg: 24.581259356410314
    flip_phase_deg: -20.015777192978142
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.18471675224847273, 0.07497045636436714]
    - [0.18471675224847273, -0.07497045636436714]
    - [2.3315980899777784e-06, 2.385595047801196e-06]
    - [2.3315980899777784e-06, -2.385595047801196e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8628655797699197e-05}
  stable: true
  collocation_multipliers:
  - [0.18471675224847273, 0.07497045636436714]
  - [0.18471675224847273, -0.07497045636436714]
  - [2.3315980899777784e-06, 2.385595047801196e-06]
  - [2.3315980899777784e-06, -2.385595047801196e-06]
  arclength: 34.397245082699335
  newton_iterations: 5
- parameter: 10.719545787781817
  frequency_hz: 10.7195457878
  initial_state: [-0.19762276865061412, -1.1093956809721162, 95.24042586801411, -4.020376915097577]
  metrics:
    stroke_amplitude_deg: 86.47632725684917
    mean_lift_N: 0.0591074327856677
    mean_lift_gf: 6.02728075190485
    mean_drag_N: 0.03242502591633993
    lift_to_drag: 1.822895467783781
    lift_coefficient: 1.3049907342390517
    aero_power_W: 0.2566821697750137
    damping_power_W: 0.0025317839931459133
    input_power_W: 0.2592065415033818
    rotation_amplitude_deg: 69.11633313015929
    alpha_midstroke_deg: 24.59798736460902
    flip_phase_deg: -20.014547865267527
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.535238760389334, 0.0]
    - [0.14051789124164932, 0.0]
    - [0.018394262140586013, 0.0]
    - [3.506211084891514e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.859597884686596e-05}
  stable: true
  collocation_multipliers:
  - [0.535238760389334, 0.0]
  - [0.14051789124164932, 0.0]
  - [0.018394262140586013, 0.0]
  - [3.506211084891514e-10, 0.0]
  arclength: 34.561360090976514
  newton_iterations: 5
- parameter: 10.736211774724625
  frequency_hz: 10.7362117747
  initial_state: [-0.20885322643506932, -1.109619421724668, 94.95490046926774, 7.717583921955303]
  metrics:
    stroke_amplitude_deg: 86.25715735225678
    mean_lift_N: 0.059004123204871514
    mean_lift_gf: 6.016746106455468
    mean_drag_N: 0.03239615497558884
    lift_to_drag: 1.821331057631139
    lift_coefficient: 1.305276472783364
    aero_power_W: 0.25612169749411645
    damping_power_W: 0.0025340424923283285
    input_power_W: 0.2586426356859182
    rotation_amplitude_deg: 69.11118012104207
    alpha_midstroke_deg: 24.57981993345768
    flip_phase_deg: -20.006498614214074
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.16843377399738269, 0.08965600812055638]
    - [0.16843377399738269, -0.08965600812055638]
    - [0.0002243140987835319, 0.0]
    - [6.414061587479464e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.066566264996009e-05}
  stable: true
  collocation_multipliers:
  - [0.16843377399738269, 0.08965600812055638]
  - [0.16843377399738269, -0.08965600812055638]
  - [0.0002243140987835319, 0.0]
  - [6.414061587479464e-08, 0.0]
  arclength: 34.774709601736845
  newton_iterations: 5
- parameter: 10.760664052968112
  frequency_hz: 10.760664053
  initial_state: [-0.2251540187031429, -1.1133061689834143, 94.53537640557856, 25.87356355225582]
  metrics:
    stroke_amplitude_deg: 85.9326275531591
    mean_lift_N: 0.058846953838207317
    mean_lift_gf: 6.000719291318372
    mean_drag_N: 0.03234815456602542
    lift_to_drag: 1.8191749924434029
    lift_coefficient: 1.3056964681029801
    aero_power_W: 0.25524322019908907
    damping_power_W: 0.002537055773630035
    input_power_W: 0.25776649650131067
    rotation_amplitude_deg: 69.10914542588951
    alpha_midstroke_deg: 24.644053636445214
    flip_phase_deg: -19.992042946579012
    flip_duration: 0.138
    floquet_multipliers:
    - [0.28502592455617726, 0.0]
    - [0.17589315646613396, 0.0]
    - [0.002870911186928064, 0.0]
    - [3.957581952347118e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.34571854584097e-05}
  stable: true
  collocation_multipliers:
  - [0.28502592455617726, 0.0]
  - [0.17589315646613396, 0.0]
  - [0.002870911186928064, 0.0]
  - [3.957581952347118e-09, 0.0]
  arclength: 35.05206396572528
  newton_iterations: 7
- parameter: 10.774015022596046
  frequency_hz: 10.7740150226
  initial_state: [-0.23368197991823839, -1.116728348420929, 94.33966524826647, 35.34458774699162]
  metrics:
    stroke_amplitude_deg: 85.77194875243087
    mean_lift_N: 0.05877353435746506
    mean_lift_gf: 5.993232587832242
    mean_drag_N: 0.0323196907719641
    lift_to_drag: 1.8185054669040488
    lift_coefficient: 1.3057158338702557
    aero_power_W: 0.2547861129372053
    damping_power_W: 0.0025380710160790936
    input_power_W: 0.2573433810410975
    rotation_amplitude_deg: 69.10603013607063
    alpha_midstroke_deg: 24.63438309630625
    flip_phase_deg: -19.990444918475138
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.5619320605801122, 0.0]
    - [0.13937297749417668, 0.0]
    - [0.03031210086631059, 0.0]
    - [2.4778906364810884e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.459716949166341e-05}
  stable: true
  collocation_multipliers:
  - [0.5619320605801122, 0.0]
  - [0.13937297749417668, 0.0]
  - [0.03031210086631059, 0.0]
  - [2.4778906364810884e-10, 0.0]
  arclength: 35.21847658411834
  newton_iterations: 4
- parameter: 10.790500367591576
  frequency_hz: 10.7905003676
  initial_state: [-0.24482458702190665, -1.1234686761352108, 94.01901175246067, 49.6177205260544]
  metrics:
    stroke_amplitude_deg: 85.52959799777958
    mean_lift_N: 0.05864012732308811
    mean_lift_gf: 5.979628856244295
    mean_drag_N: 0.03228298200895564
    lift_to_drag: 1.816440851307377
    lift_coefficient: 1.3061451629872831
    aero_power_W: 0.25408105714669027
    damping_power_W: 0.002540657242216756
    input_power_W: 0.2566094299991756
    rotation_amplitude_deg: 69.103367904224
    alpha_midstroke_deg: 24.648508516034372
    flip_phase_deg: -19.975056474412526
    flip_duration: 0.139
    floquet_multipliers:
    - [0.43703020841599594, 0.0]
    - [0.1478897369893458, 0.0]
    - [0.010055281442041894, 0.0]
    - [9.807298913115578e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.7871934135429595e-05}
  stable: true
  collocation_multipliers:
  - [0.43703020841599594, 0.0]
  - [0.1478897369893458, 0.0]
  - [0.010055281442041894, 0.0]
  - [9.807298913115578e-10, 0.0]
  arclength: 35.43481298802932
  newton_iterations: 5
- parameter: 10.813358995854408
  frequency_hz: 10.8133589959
  initial_state: [-0.2594429789660163, -1.1352321727652974, 93.65036917251811, 68.1141615762256]
  metrics:
    stroke_amplitude_deg: 85.23091904954002
    mean_lift_N: 0.05848493145258353
    mean_lift_gf: 5.96380328171022
    mean_drag_N: 0.03222551755086546
    lift_to_drag: 1.8148639928053798
    lift_coefficient: 1.3062941153015972
    aero_power_W: 0.2531638754118871
    damping_power_W: 0.002542803354673571
    input_power_W: 0.25572721935853504
    rotation_amplitude_deg: 69.09903137695355
    alpha_midstroke_deg: 24.646419476761476
    flip_phase_deg: -19.969180930558526
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.41945776152809733, 0.0]
    - [0.14896557771387237, 0.0]
    - [0.007510269487736332, 0.0]
    - [1.4836625140729772e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.032227474992802e-05}
  stable: true
  collocation_multipliers:
  - [0.41945776152809733, 0.0]
  - [0.14896557771387237, 0.0]
  - [0.007510269487736332, 0.0]
  - [1.4836625140729772e-09, 0.0]
  arclength: 35.71605031311359
  newton_iterations: 6
- parameter: 10.834212466047434
  frequency_hz: 10.834212466
  initial_state: [-0.2734434596450101, -1.1497473293520106, 93.49203235235858, 66.51537170579313]
  metrics:
    stroke_amplitude_deg: 84.91423551757207
    mean_lift_N: 0.058291332070612475
    mean_lift_gf: 5.944061638848381
    mean_drag_N: 0.0321651566523372
    lift_to_drag: 1.81225083716099
    lift_coefficient: 1.3066547356326936
    aero_power_W: 0.252158044086635
    damping_power_W: 0.0025468168065704956
    input_power_W: 0.25468884571113004
    rotation_amplitude_deg: 69.09798031381676
    alpha_midstroke_deg: 24.67121733410472
    flip_phase_deg: -19.964353898271227
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5567136003442257, 0.0]
    - [0.1407666804967886, 0.0]
    - [0.007576903229513652, 0.0]
    - [1.2660631354232554e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.288136424169113e-05}
  stable: true
  collocation_multipliers:
  - [0.5567136003442257, 0.0]
  - [0.1407666804967886, 0.0]
  - [0.007576903229513652, 0.0]
  - [1.2660631354232554e-09, 0.0]
  arclength: 35.99728763819786
  newton_iterations: 6
- parameter: 10.856854597656238
  frequency_hz: 10.8568545977
  initial_state: [-0.28788517365448585, -1.1599623798768148, 93.71856667532116, 29.057873383056176]
  metrics:
    stroke_amplitude_deg: 84.60844705588316
    mean_lift_N: 0.0581100902634558
    mean_lift_gf: 5.925580117925673
    mean_drag_N: 0.03209131844296699
    lift_to_drag: 1.8107729156322958
    lift_coefficient: 1.3065578104378774
    aero_power_W: 0.25113645522845296
    damping_power_W: 0.0025501998242469207
    input_power_W: 0.25369998145429073
    rotation_amplitude_deg: 69.09493442969003
    alpha_midstroke_deg: 24.616081506002683
    flip_phase_deg: -19.980106899983536
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5056480238241219, 0.0]
    - [0.14267909301918086, 0.0]
    - [0.0013231006131038659, 0.0]
    - [8.590686286735368e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.252819300365584e-05}
  stable: true
  collocation_multipliers:
  - [0.5056480238241219, 0.0]
  - [0.14267909301918086, 0.0]
  - [0.0013231006131038659, 0.0]
  - [8.590686286735368e-09, 0.0]
  arclength: 36.27852496328213
  newton_iterations: 6
- parameter: 10.876944110175728
  frequency_hz: 10.8769441102
  initial_state: [-0.3013830544629785, -1.160224404285817, 94.02731342960054, -26.816262704401744]
  metrics:
    stroke_amplitude_deg: 84.30360831649192
    mean_lift_N: 0.05789970160146441
    mean_lift_gf: 5.904126444959737
    mean_drag_N: 0.03201055356510783
    lift_to_drag: 1.808769144954003
    lift_coefficient: 1.3064198658677282
    aero_power_W: 0.25008657348526203
    damping_power_W: 0.0025557811287417512
    input_power_W: 0.25263426691514895
    rotation_amplitude_deg: 69.09428871248983
    alpha_midstroke_deg: 24.63646400935389
    flip_phase_deg: -20.0157743887731
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.37738636751996246, 0.0]
    - [0.1458258924535482, 0.0]
    - [0.0003510508043633865, 0.0]
    - [4.5492898424884475e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.201346734782508e-05}
  stable: true
  collocation_multipliers:
  - [0.37738636751996246, 0.0]
  - [0.1458258924535482, 0.0]
  - [0.0003510508043633865, 0.0]
  - [4.5492898424884475e-08, 0.0]
  arclength: 36.5597622883664
  newton_iterations: 6
- parameter: 10.896398244308838
  frequency_hz: 10.8963982443
  initial_state: [-0.3142816198295799, -1.1500481920014833, 94.17177789865701, -71.56538079131936]
  metrics:
    stroke_amplitude_deg: 84.02237034624393
    mean_lift_N: 0.05769065469740292
    mean_lift_gf: 5.8828095932253035
    mean_drag_N: 0.03191638986505689
    lift_to_drag: 1.8075557712297698
    lift_coefficient: 1.3057566465362889
    aero_power_W: 0.24907009451545659
    damping_power_W: 0.002562254342694868
    input_power_W: 0.25163661505869267
    rotation_amplitude_deg: 69.09248298562154
    alpha_midstroke_deg: 24.64626551893184
    flip_phase_deg: -20.092843593116584
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.5288859131024206, 0.0]
    - [0.13602241431216625, 0.0]
    - [0.011471088212536758, 0.0]
    - [1.1672319149335526e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6953814691159625e-05}
  stable: true
  collocation_multipliers:
  - [0.5288859131024206, 0.0]
  - [0.13602241431216625, 0.0]
  - [0.011471088212536758, 0.0]
  - [1.1672319149335526e-09, 0.0]
  arclength: 36.84099961345067
  newton_iterations: 6
- parameter: 10.91400561785935
  frequency_hz: 10.9140056179
  initial_state: [-0.32613926523582437, -1.1344179890961743, 93.93196555081398, -83.43541177336407]
  metrics:
    stroke_amplitude_deg: 83.77082847244098
    mean_lift_N: 0.057472972819320955
    mean_lift_gf: 5.860612219190137
    mean_drag_N: 0.03180492474951153
    lift_to_drag: 1.8070463386398563
    lift_coefficient: 1.304434467926515
    aero_power_W: 0.24813776561329487
    damping_power_W: 0.0025718992505434253
    input_power_W: 0.2507165917736469
    rotation_amplitude_deg: 69.10277075151572
    alpha_midstroke_deg: 24.70584319589959
    flip_phase_deg: -20.2357025726997
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.3038574389623978, 0.0]
    - [0.10790013234228264, 0.0]
    - [0.023589721826880492, 0.0]
    - [1.2355358162723946e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.762844596608096e-05}
  stable: true
  collocation_multipliers:
  - [0.3038574389623978, 0.0]
  - [0.10790013234228264, 0.0]
  - [0.023589721826880492, 0.0]
  - [1.2355358162723946e-09, 0.0]
  arclength: 37.12223693853494
  newton_iterations: 6
- parameter: 10.928288011104296
  frequency_hz: 10.9282880111
  initial_state: [-0.33620276859223397, -1.118993913272634, 93.45857679822929, -75.26430138085787]
  metrics:
    stroke_amplitude_deg: 83.54299846836876
    mean_lift_N: 0.057229629821278286
    mean_lift_gf: 5.8357981391482605
    mean_drag_N: 0.03167216655509004
    lift_to_drag: 1.8069376378699582
    lift_coefficient: 1.3025941589094416
    aero_power_W: 0.2472666162944744
    damping_power_W: 0.0025842349998471802
    input_power_W: 0.24984111541931386
    rotation_amplitude_deg: 69.11065666442872
    alpha_midstroke_deg: 24.69743156263932
    flip_phase_deg: -20.45872429380256
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.49875192251235745, 0.0]
    - [0.14962440045738737, 0.0]
    - [0.05621599851423986, 0.0]
    - [2.817907670379011e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.89682658572353e-05}
  stable: true
  collocation_multipliers:
  - [0.49875192251235745, 0.0]
  - [0.14962440045738737, 0.0]
  - [0.05621599851423986, 0.0]
  - [2.817907670379011e-10, 0.0]
  arclength: 37.40347426361921
  newton_iterations: 7
- parameter: 10.938972736044883
  frequency_hz: 10.938972736
  initial_state: [-0.34302746807216106, -1.1109384397022326, 93.15939110602747, -69.9277954687225]
  metrics:
    stroke_amplitude_deg: 83.3781717988392
    mean_lift_N: 0.05709552541408894
    mean_lift_gf: 5.8221232953239825
    mean_drag_N: 0.03160754611066314
    lift_to_drag: 1.8063890570368308
    lift_coefficient: 1.3021374471422198
    aero_power_W: 0.2466262870620427
    damping_power_W: 0.0025872223840353787
    input_power_W: 0.24921840094172742
    rotation_amplitude_deg: 69.10799740650893
    alpha_midstroke_deg: 24.707502459593037
    flip_phase_deg: -20.52556605216249
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.5284010866467366, 0.0]
    - [0.15726972639334438, 0.0]
    - [0.004388958776989423, 0.0]
    - [3.3443851206550576e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9627345456268995e-05}
  stable: true
  collocation_multipliers:
  - [0.5284010866467366, 0.0]
  - [0.15726972639334438, 0.0]
  - [0.004388958776989423, 0.0]
  - [3.3443851206550576e-09, 0.0]
  arclength: 37.572216658669774
  newton_iterations: 4
- parameter: 10.954753093362413
  frequency_hz: 10.9547530934
  initial_state: [-0.3528690381545096, -1.1007437237206383, 92.71030455401291, -62.09134160725045]
  metrics:
    stroke_amplitude_deg: 83.11804473465726
    mean_lift_N: 0.05690928685448347
    mean_lift_gf: 5.803132247452848
    mean_drag_N: 0.03153374937104198
    lift_to_drag: 1.8047104448272273
    lift_coefficient: 1.302266566013166
    aero_power_W: 0.24563184231372232
    damping_power_W: 0.002588775420079053
    input_power_W: 0.24821729445553734
    rotation_amplitude_deg: 69.11006336057798
    alpha_midstroke_deg: 24.72332188698065
    flip_phase_deg: -20.550365590018796
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.40908718609139894, 0.0]
    - [0.1626498928885931, 0.0]
    - [0.00523570220556506, 0.0]
    - [3.799592587699415e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3388584672645186e-05}
  stable: true
  collocation_multipliers:
  - [0.40908718609139894, 0.0]
  - [0.1626498928885931, 0.0]
  - [0.00523570220556506, 0.0]
  - [3.799592587699415e-09, 0.0]
  arclength: 37.7915817722355
  newton_iterations: 5
- parameter: 10.977366513132862
  frequency_hz: 10.9773665131
  initial_state: [-0.36664540455249034, -1.0886894715685616, 92.06091741761458, -50.521006616703886]
  metrics:
    stroke_amplitude_deg: 82.73128271635642
    mean_lift_N: 0.056649083375584545
    mean_lift_gf: 5.776598876842199
    mean_drag_N: 0.03144270416969935
    lift_to_drag: 1.8016606672837014
    lift_coefficient: 1.3030756005359143
    aero_power_W: 0.24411047298063707
    damping_power_W: 0.002587442019664951
    input_power_W: 0.24669768575728673
    rotation_amplitude_deg: 69.09494830478087
    alpha_midstroke_deg: 24.727539560473367
    flip_phase_deg: -20.52300166609693
    flip_duration: 0.14
    floquet_multipliers:
    - [0.4207811086155562, 0.0]
    - [0.16238172088318115, 0.0]
    - [0.025230557128885483, 0.0]
    - [8.529125713833078e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.292467198483554e-07}
  stable: true
  collocation_multipliers:
  - [0.4207811086155562, 0.0]
  - [0.16238172088318115, 0.0]
  - [0.025230557128885483, 0.0]
  - [8.529125713833078e-10, 0.0]
  arclength: 38.076756419870954
  newton_iterations: 6
- parameter: 11.000683004571188
  frequency_hz: 11.0006830046
  initial_state: [-0.380617970833646, -1.0793982653215284, 91.39819291220371, -37.819076083232]
  metrics:
    stroke_amplitude_deg: 82.33482700708868
    mean_lift_N: 0.05638183643955924
    mean_lift_gf: 5.749347273488831
    mean_drag_N: 0.0313505604147338
    lift_to_drag: 1.7984315333980923
    lift_coefficient: 1.303903146555555
    aero_power_W: 0.24252536001098512
    damping_power_W: 0.0025862294181972136
    input_power_W: 0.24510411234396895
    rotation_amplitude_deg: 69.0926077402884
    alpha_midstroke_deg: 24.72479474150873
    flip_phase_deg: -20.481812688732006
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [0.3880639903692569, 0.0]
    - [0.16763484901402526, 0.0]
    - [0.011458897895026715, 0.0]
    - [2.192178391768513e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.050575178802354e-05}
  stable: true
  collocation_multipliers:
  - [0.3880639903692569, 0.0]
  - [0.16763484901402526, 0.0]
  - [0.011458897895026715, 0.0]
  - [2.192178391768513e-09, 0.0]
  arclength: 38.361931067506404
  newton_iterations: 5
- parameter: 11.015242576762162
  frequency_hz: 11.0152425768
  initial_state: [-0.3891936889961881, -1.0750044470199014, 90.98288143266873, -29.511348582331173]
  metrics:
    stroke_amplitude_deg: 82.08458417645816
    mean_lift_N: 0.056212213794036396
    mean_lift_gf: 5.732050577316046
    mean_drag_N: 0.03128966177533213
    lift_to_drag: 1.7965107516231604
    lift_coefficient: 1.3044634780627353
    aero_power_W: 0.2414973850623796
    damping_power_W: 0.002584948483301557
    input_power_W: 0.24408080065808407
    rotation_amplitude_deg: 69.0858060069055
    alpha_midstroke_deg: 24.744231283931818
    flip_phase_deg: -20.45097130695523
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.49325477232153325, 0.0]
    - [0.15692877398559305, 0.0]
    - [0.05157339547875007, 0.0]
    - [4.3254986995516155e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.280246512467944e-06}
  stable: true
  collocation_multipliers:
  - [0.49325477232153325, 0.0]
  - [0.15692877398559305, 0.0]
  - [0.05157339547875007, 0.0]
  - [4.3254986995516155e-10, 0.0]
  arclength: 38.54729458846945
  newton_iterations: 5
- parameter: 11.034927231459381
  frequency_hz: 11.0349272315
  initial_state: [-0.4007093688003339, -1.0706588011035951, 90.40730866932405, -17.515756018600808]
  metrics:
    stroke_amplitude_deg: 81.73964772982045
    mean_lift_N: 0.05597131278928646
    mean_lift_gf: 5.707485511289427
    mean_drag_N: 0.03120350914182566
    lift_to_drag: 1.7937505853872588
    lift_coefficient: 1.305189567516633
    aero_power_W: 0.24005955486090647
    damping_power_W: 0.0025835487919345333
    input_power_W: 0.24264438320674317
    rotation_amplitude_deg: 69.07355657232102
    alpha_midstroke_deg: 24.72257730542788
    flip_phase_deg: -20.411053567210203
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.44694222288465024, 0.0]
    - [0.16073957348690693, 0.0]
    - [0.007688786717153371, 0.0]
    - [3.43634193984321e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2733711996963394e-06}
  stable: true
  collocation_multipliers:
  - [0.44694222288465024, 0.0]
  - [0.16073957348690693, 0.0]
  - [0.007688786717153371, 0.0]
  - [3.43634193984321e-09, 0.0]
  arclength: 38.78826716572141
  newton_iterations: 5
- parameter: 11.060024182219957
  frequency_hz: 11.0600241822
  initial_state: [-0.41540161793810276, -1.0683254925086052, 89.63670177811375, -0.5201690079040524]
  metrics:
    stroke_amplitude_deg: 81.28307666630856
    mean_lift_N: 0.05563435771859023
    mean_lift_gf: 5.67312565642602
    mean_drag_N: 0.0310835015982915
    lift_to_drag: 1.7898355995274409
    lift_coefficient: 1.3060001566397998
    aero_power_W: 0.23812813272093158
    damping_power_W: 0.002583283952774222
    input_power_W: 0.24069299980905717
    rotation_amplitude_deg: 69.06876471685042
    alpha_midstroke_deg: 24.76558942570811
    flip_phase_deg: -20.37233128237416
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.5877814541220657, 0.0]
    - [0.15317931685465055, 0.0]
    - [0.02740032941156693, 0.0]
    - [8.613965956439985e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.651599615794194e-05}
  stable: true
  collocation_multipliers:
  - [0.5877814541220657, 0.0]
  - [0.15317931685465055, 0.0]
  - [0.02740032941156693, 0.0]
  - [8.613965956439985e-10, 0.0]
  arclength: 39.10153151614895
  newton_iterations: 6
- parameter: 11.072379525902198
  frequency_hz: 11.0723795259
  initial_state: [-0.4223910988508064, -1.0686658882734263, 89.28584332473773, 7.906436970426079]
  metrics:
    stroke_amplitude_deg: 81.0739009235112
    mean_lift_N: 0.05547740450022713
    mean_lift_gf: 5.657120882281628
    mean_drag_N: 0.031018316402633212
    lift_to_drag: 1.7885369334719126
    lift_coefficient: 1.3061246887370868
    aero_power_W: 0.23720278053937244
    damping_power_W: 0.0025830537802889854
    input_power_W: 0.23978995219532895
    rotation_amplitude_deg: 69.0585534833542
    alpha_midstroke_deg: 24.72560759232336
    flip_phase_deg: -20.36804177082199
    flip_duration: 0.144
    floquet_multipliers:
    - [0.4216445379475947, 0.0]
    - [0.15827598696598774, 0.0]
    - [0.0063458774876188956, 0.0]
    - [5.305550315713316e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7172844941270844e-05}
  stable: true
  collocation_multipliers:
  - [0.4216445379475947, 0.0]
  - [0.15827598696598774, 0.0]
  - [0.0063458774876188956, 0.0]
  - [5.305550315713316e-09, 0.0]
  arclength: 39.258163691362725
  newton_iterations: 5
- parameter: 11.087393243975042
  frequency_hz: 11.087393244
  initial_state: [-0.4309833318797614, -1.070635622711119, 88.83852241329548, 19.060151960555896]
  metrics:
    stroke_amplitude_deg: 80.81082392839278
    mean_lift_N: 0.05526914168443948
    mean_lift_gf: 5.635883985299718
    mean_drag_N: 0.030932016517622896
    lift_to_drag: 1.7867940052647713
    lift_coefficient: 1.3061628259848657
    aero_power_W: 0.2360371899055269
    damping_power_W: 0.0025841909591738264
    input_power_W: 0.23863229311608505
    rotation_amplitude_deg: 69.05627523887487
    alpha_midstroke_deg: 24.719085358979918
    flip_phase_deg: -20.376120472202775
    flip_duration: 0.144
    floquet_multipliers:
    - [0.8516087529104657, 0.0]
    - [0.14983821524377428, 0.0]
    - [0.002572911731262869, 0.0]
    - [6.256798809198168e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.572830961737008e-05}
  stable: true
  collocation_multipliers:
  - [0.8516087529104657, 0.0]
  - [0.14983821524377428, 0.0]
  - [0.002572911731262869, 0.0]
  - [6.256798809198168e-09, 0.0]
  arclength: 39.461785519140626
  newton_iterations: 4
- parameter: 11.096031429230818
  frequency_hz: 11.0960314292
  initial_state: [-0.4361836458156465, -1.0725826608158748, 88.5282647779799, 26.915541918056984]
  metrics:
    stroke_amplitude_deg: 80.63345667991634
    mean_lift_N: 0.05511427472994214
    mean_lift_gf: 5.620091950864173
    mean_drag_N: 0.03087295715839699
    lift_to_drag: 1.7851958413692763
    lift_coefficient: 1.3062032365255347
    aero_power_W: 0.23526480752914838
    damping_power_W: 0.00258651070651525
    input_power_W: 0.2378322810867276
    rotation_amplitude_deg: 69.0558662188884
    alpha_midstroke_deg: 24.718764543372945
    flip_phase_deg: -20.393093667958563
    flip_duration: 0.144
    floquet_multipliers:
    - [0.839842898846459, 0.0]
    - [0.14769674736705285, 0.0]
    - [0.0012394258760372566, 0.0]
    - [1.61970881185095e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.004442815350414e-05}
  stable: true
  collocation_multipliers:
  - [0.839842898846459, 0.0]
  - [0.14769674736705285, 0.0]
  - [0.0012394258760372566, 0.0]
  - [1.61970881185095e-08, 0.0]
  arclength: 39.59413970719626
  newton_iterations: 5
- parameter: 11.108140929850709
  frequency_hz: 11.1081409299
  initial_state: [-0.4431587052435306, -1.0766308055628346, 88.15698446303182, 37.29736200011235]
  metrics:
    stroke_amplitude_deg: 80.42060493680309
    mean_lift_N: 0.05492585839674534
    mean_lift_gf: 5.600878831889109
    mean_drag_N: 0.03078622451652696
    lift_to_drag: 1.784105042411404
    lift_coefficient: 1.3057859481928922
    aero_power_W: 0.23428526630783164
    damping_power_W: 0.0025893036069241726
    input_power_W: 0.23686823020019598
    rotation_amplitude_deg: 69.05296764029535
    alpha_midstroke_deg: 24.78712246850865
    flip_phase_deg: -20.44041222797987
    flip_duration: 0.144
    floquet_multipliers:
    - [0.8156897491780917, 0.0]
    - [0.14354068387121785, 0.0]
    - [0.017955311995020543, 0.0]
    - [1.1976832087856877e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6764731405607618e-05}
  stable: true
  collocation_multipliers:
  - [0.8156897491780917, 0.0]
  - [0.14354068387121785, 0.0]
  - [0.017955311995020543, 0.0]
  - [1.1976832087856877e-09, 0.0]
  arclength: 39.76620015166859
  newton_iterations: 6
- parameter: 11.280201374323038
  frequency_hz: 11.2802013743
  initial_state: [-0.5320838247699096, -1.140804565886005, 85.584462518058, -130.33625942312824]
  metrics:
    stroke_amplitude_deg: 76.96529079987332
    mean_lift_N: 0.051923547692709585
    mean_lift_gf: 5.294728341758866
    mean_drag_N: 0.029522223628028962
    lift_to_drag: 1.7587952840859988
    lift_coefficient: 1.3069332122167063
    aero_power_W: 0.21807456720590063
    damping_power_W: 0.002592557472099596
    input_power_W: 0.22066230096722564
    rotation_amplitude_deg: 68.98617924634803
    alpha_midstroke_deg: 24.406429355502553
    flip_phase_deg: -20.729928055414668
    flip_duration: 0.148
    floquet_multipliers:
    - [0.4591619721680118, 0.0]
    - [0.1583236653781709, 0.0]
    - [0.00309641336953303, 0.0]
    - [3.0398403955690034e-08, 0.0]
    stable: true
    periodicity_residual: 0.0013755237127896216
  verification: {status: verified, energy_balance_error: -2.1860148985307466e-05}
  stable: true
  collocation_multipliers:
  - [0.5344571727297895, 0.0]
  - [0.15736987434495656, 0.0]
  - [0.004544805745343733, 0.0]
  - [1.7200457240037238e-08, 0.0]
  arclength: 39.93826059614092
  newton_iterations: 3
- parameter: 11.293308731680833
  frequency_hz: 11.2933087317
  initial_state: [-0.5390651463826573, -1.120543030667825, 85.03876881988248, -129.70319577946492]
  metrics:
    stroke_amplitude_deg: 76.69413339631812
    mean_lift_N: 0.051631747242060134
    mean_lift_gf: 5.264972976710715
    mean_drag_N: 0.02937775728388867
    lift_to_drag: 1.7575115330664122
    lift_coefficient: 1.305758021421576
    aero_power_W: 0.21669169492794388
    damping_power_W: 0.0025986322579042657
    input_power_W: 0.21928760508106135
    rotation_amplitude_deg: 68.98360474863229
    alpha_midstroke_deg: 24.464326409940533
    flip_phase_deg: -20.85346286760005
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.6813524084190001, 0.0]
    - [0.11164822176203229, 0.04846843183689938]
    - [0.11164822176203229, -0.04846843183689938]
    - [7.55422708304421e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2413400136270602e-05}
  stable: true
  collocation_multipliers:
  - [0.6813524084190001, 0.0]
  - [0.11164822176203229, 0.04846843183689938]
  - [0.11164822176203229, -0.04846843183689938]
  - [7.55422708304421e-10, 0.0]
  arclength: 40.16193917395495
  newton_iterations: 4
- parameter: 11.303300808584597
  frequency_hz: 11.3033008086
  initial_state: [-0.5453755110170009, -1.0952712502539432, 84.50801796946175, -125.63057228412734]
  metrics:
    stroke_amplitude_deg: 76.48671439190427
    mean_lift_N: 0.05127330966970632
    mean_lift_gf: 5.228422516323752
    mean_drag_N: 0.02915067109080184
    lift_to_drag: 1.7589066649613094
    lift_coefficient: 1.3014315807851573
    aero_power_W: 0.21554718037664866
    damping_power_W: 0.002618649199892341
    input_power_W: 0.21815281867196185
    rotation_amplitude_deg: 69.00512387947275
    alpha_midstroke_deg: 24.501402180035196
    flip_phase_deg: -21.29138068524806
    flip_duration: 0.14425000000000002
    floquet_multipliers:
    - [0.788857790544435, 0.0]
    - [0.17338697419769514, 0.06665516315748277]
    - [0.17338697419769514, -0.06665516315748277]
    - [3.200538829243876e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.964123983528158e-05}
  stable: true
  collocation_multipliers:
  - [0.788857790544435, 0.0]
  - [0.17338697419769514, 0.06665516315748277]
  - [0.17338697419769514, -0.06665516315748277]
  - [3.200538829243876e-10, 0.0]
  arclength: 40.45272132511318
  newton_iterations: 6
- parameter: 11.323410426898816
  frequency_hz: 11.3234104269
  initial_state: [-0.5543048652791234, -1.0695817303822859, 83.65718426206406, -119.88653835328343]
  metrics:
    stroke_amplitude_deg: 76.04102545780835
    mean_lift_N: 0.05085094952490645
    mean_lift_gf: 5.185353767586938
    mean_drag_N: 0.028955607512093015
    lift_to_drag: 1.7561693189710859
    lift_coefficient: 1.3012514009408467
    aero_power_W: 0.213389504100446
    damping_power_W: 0.0026174831149409035
    input_power_W: 0.21601085771898
    rotation_amplitude_deg: 68.99668012230907
    alpha_midstroke_deg: 24.467599069223095
    flip_phase_deg: -21.4146092738182
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.40881762515906006, 0.0]
    - [0.21798532422903863, 0.0]
    - [0.04148043256295214, 0.0]
    - [2.698064492153987e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.791809742326295e-05}
  stable: true
  collocation_multipliers:
  - [0.40881762515906006, 0.0]
  - [0.21798532422903863, 0.0]
  - [0.04148043256295214, 0.0]
  - [2.698064492153987e-09, 0.0]
  arclength: 40.743503476271414
  newton_iterations: 6
- parameter: 11.350451212466057
  frequency_hz: 11.3504512125
  initial_state: [-0.5654558880078868, -1.043149116180638, 82.51839120716043, -112.6769922212979]
  metrics:
    stroke_amplitude_deg: 75.41371111876617
    mean_lift_N: 0.05035848086640941
    mean_lift_gf: 5.135135940041645
    mean_drag_N: 0.028786977253229512
    lift_to_drag: 1.7493493819591588
    lift_coefficient: 1.3039421167702883
    aero_power_W: 0.2104285018677629
    damping_power_W: 0.0026052745584197465
    input_power_W: 0.2130178482523714
    rotation_amplitude_deg: 68.97406330989763
    alpha_midstroke_deg: 24.55280908617699
    flip_phase_deg: -21.275910204506943
    flip_duration: 0.148
    floquet_multipliers:
    - [0.3893277349466236, 0.0]
    - [0.21857498095729574, 0.0]
    - [0.07606127086523909, 0.0]
    - [1.7481647336234461e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.477389308886286e-05}
  stable: true
  collocation_multipliers:
  - [0.3893277349466236, 0.0]
  - [0.21857498095729574, 0.0]
  - [0.07606127086523909, 0.0]
  - [1.7481647336234461e-09, 0.0]
  arclength: 41.03428562742965
  newton_iterations: 6
- parameter: 11.37838078802853
  frequency_hz: 11.378380788
  initial_state: [-0.576607026689773, -1.0188782642518484, 81.38572025982094, -104.48809385487435]
  metrics:
    stroke_amplitude_deg: 74.79390939774551
    mean_lift_N: 0.04986650043901485
    mean_lift_gf: 5.084967898213442
    mean_drag_N: 0.02860606775630605
    lift_to_drag: 1.743214092332633
    lift_coefficient: 1.3062553041320044
    aero_power_W: 0.2074172540775522
    damping_power_W: 0.0025932162209483236
    input_power_W: 0.21001652963317488
    rotation_amplitude_deg: 68.94628623371003
    alpha_midstroke_deg: 24.539176384153883
    flip_phase_deg: -21.13654179123498
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.390231386667209, 0.0]
    - [0.21262154008359516, 0.0]
    - [0.04142366090540406, 0.0]
    - [3.843815807731772e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.885170364890274e-05}
  stable: true
  collocation_multipliers:
  - [0.390231386667209, 0.0]
  - [0.21262154008359516, 0.0]
  - [0.04142366090540406, 0.0]
  - [3.843815807731772e-09, 0.0]
  arclength: 41.32506777858788
  newton_iterations: 6
- parameter: 11.404207020164522
  frequency_hz: 11.4042070202
  initial_state: [-0.5867565204048607, -0.9965278459948901, 80.25887974735097, -95.76079658829391]
  metrics:
    stroke_amplitude_deg: 74.18122656569864
    mean_lift_N: 0.04935759090834915
    mean_lift_gf: 5.033073568277562
    mean_drag_N: 0.02842373468021242
    lift_to_drag: 1.7364921064616512
    lift_coefficient: 1.3084234538938753
    aero_power_W: 0.20446259049351043
    damping_power_W: 0.0025844886679055375
    input_power_W: 0.20702381960955674
    rotation_amplitude_deg: 68.92692422104507
    alpha_midstroke_deg: 24.54546395849393
    flip_phase_deg: -21.012206484518156
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.3719845711723311, 0.0]
    - [0.20605506243973512, 0.0]
    - [0.0004070408966186542, 0.0]
    - [4.343553825198406e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011235205641116559}
  stable: true
  collocation_multipliers:
  - [0.3719845711723311, 0.0]
  - [0.20605506243973512, 0.0]
  - [0.0004070408966186542, 0.0]
  - [4.343553825198406e-07, 0.0]
  arclength: 41.61584992974611
  newton_iterations: 6
- parameter: 11.429204998210713
  frequency_hz: 11.4292049982
  initial_state: [-0.5965393048689459, -0.9766041045478684, 79.21619103529265, -86.13965350809791]
  metrics:
    stroke_amplitude_deg: 73.63268640577756
    mean_lift_N: 0.048868254963114144
    mean_lift_gf: 4.98317518858266
    mean_drag_N: 0.02821566786409014
    lift_to_drag: 1.731954572137149
    lift_coefficient: 1.3090796338564044
    aero_power_W: 0.20167996054705117
    damping_power_W: 0.002579849934752387
    input_power_W: 0.20427076284258613
    rotation_amplitude_deg: 68.9042199133127
    alpha_midstroke_deg: 24.51567825825912
    flip_phase_deg: -20.981910214516517
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.39312854348311055, 0.0]
    - [0.1889848955419972, 0.0]
    - [0.001463594605249063, 0.0]
    - [1.5857563098426725e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.361687903918894e-05}
  stable: true
  collocation_multipliers:
  - [0.39312854348311055, 0.0]
  - [0.1889848955419972, 0.0]
  - [0.001463594605249063, 0.0]
  - [1.5857563098426725e-07, 0.0]
  arclength: 41.906632080904345
  newton_iterations: 6
- parameter: 11.449071143978843
  frequency_hz: 11.449071144
  initial_state: [-0.6046548740398463, -0.9591832056029703, 78.31968943641918, -76.2229471916347]
  metrics:
    stroke_amplitude_deg: 73.18121394120813
    mean_lift_N: 0.04840020691364729
    mean_lift_gf: 4.935447570133255
    mean_drag_N: 0.027995986947207653
    lift_to_drag: 1.7288265995021395
    lift_coefficient: 1.308037101502268
    aero_power_W: 0.1993420340445635
    damping_power_W: 0.002584405271970884
    input_power_W: 0.20193648427434593
    rotation_amplitude_deg: 68.90106279627686
    alpha_midstroke_deg: 24.545961912777525
    flip_phase_deg: -21.097873241627017
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.7799591009706424, 0.0]
    - [0.11969250481201514, 0.0]
    - [0.08308648087110504, 0.0]
    - [2.535577952151588e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.974315487195725e-05}
  stable: true
  collocation_multipliers:
  - [0.7799591009706424, 0.0]
  - [0.11969250481201514, 0.0]
  - [0.08308648087110504, 0.0]
  - [2.535577952151588e-09, 0.0]
  arclength: 42.19741423206258
  newton_iterations: 6
- parameter: 11.458320238835572
  frequency_hz: 11.4583202388
  initial_state: [-0.6097009868413114, -0.9443780303372655, 77.79767536002818, -66.0253849517712]
  metrics:
    stroke_amplitude_deg: 72.9715254872053
    mean_lift_N: 0.04800386068724617
    mean_lift_gf: 4.895031502831872
    mean_drag_N: 0.02773786071656943
    lift_to_drag: 1.7306259187670767
    lift_coefficient: 1.302686688977442
    aero_power_W: 0.19808310875650031
    damping_power_W: 0.002606784479597441
    input_power_W: 0.20070338987574415
    rotation_amplitude_deg: 68.92029462960915
    alpha_midstroke_deg: 24.55569902930071
    flip_phase_deg: -21.604661853754816
    flip_duration: 0.148
    floquet_multipliers:
    - [0.9175935942428408, 0.0]
    - [0.19894037209207194, 0.12519002980559624]
    - [0.19894037209207194, -0.12519002980559624]
    - [4.411411107670775e-10, 0.0]
    stable: true
    periodicity_residual: 0.002823422173936108
  verification: {status: verified, energy_balance_error: 6.724669500975396e-05}
  stable: true
  collocation_multipliers:
  - [2.045834137986644, 0.0]
  - [0.19881734857975053, 0.10115354809561375]
  - [0.19881734857975053, -0.10115354809561375]
  - [2.2207427568576448e-10, 0.0]
  arclength: 42.48819638322081
  newton_iterations: 7
- parameter: 11.458588515136608
  frequency_hz: 11.4585885151
  initial_state: [-0.6101715911031022, -0.9405422323258367, 77.70510248813152, -63.27641637028506]
  metrics:
    stroke_amplitude_deg: 72.93929727004536
    mean_lift_N: 0.047898908314841726
    mean_lift_gf: 4.88432933925874
    mean_drag_N: 0.027665181636593296
    lift_to_drag: 1.7313787758214054
    lift_coefficient: 1.3009265857195984
    aero_power_W: 0.1979097326809765
    damping_power_W: 0.0026145605678390927
    input_power_W: 0.20051794431261832
    rotation_amplitude_deg: 68.92757409011428
    alpha_midstroke_deg: 24.621488634708975
    flip_phase_deg: -21.804518241532207
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.4914415163804912, 0.0]
    - [0.20982528447179385, 0.0]
    - [0.09863749807611977, 0.0]
    - [2.2813745580100756e-09, 0.0]
    stable: true
    periodicity_residual: 0.0014560855882857107
  verification: {status: verified, energy_balance_error: -3.166268345227523e-05}
  stable: true
  collocation_multipliers:
  - [0.19314414766651208, 0.04298536279769289]
  - [0.19314414766651208, -0.04298536279769289]
  - [0.008122158511089574, 0.0]
  - [7.397078188739708e-08, 0.0]
  arclength: 42.57543102856828
  newton_iterations: 4
- parameter: 11.46602606916142
  frequency_hz: 11.4660260692
  initial_state: [-0.6125487542471685, -0.9356876667795695, 77.36677914081535, -59.08610908307417]
  metrics:
    stroke_amplitude_deg: 72.75369551141608
    mean_lift_N: 0.04771849621437379
    mean_lift_gf: 4.865932424872285
    mean_drag_N: 0.027583471945965683
    lift_to_drag: 1.729967000088001
    lift_coefficient: 1.3009582340023271
    aero_power_W: 0.19701907771690857
    damping_power_W: 0.0026133266223674744
    input_power_W: 0.1996241013183552
    rotation_amplitude_deg: 68.92493560209368
    alpha_midstroke_deg: 24.551705220164852
    flip_phase_deg: -21.859476385111883
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.266260133125985, 0.016241292871581634]
    - [0.266260133125985, -0.016241292871581634]
    - [0.0003674997926697403, 0.0]
    - [9.58049423340466e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.159327889775386e-05}
  stable: true
  collocation_multipliers:
  - [0.266260133125985, 0.016241292871581634]
  - [0.266260133125985, -0.016241292871581634]
  - [0.0003674997926697403, 0.0]
  - [9.58049423340466e-07, 0.0]
  arclength: 42.68883606751999
  newton_iterations: 5
- parameter: 11.480024796597457
  frequency_hz: 11.4800247966
  initial_state: [-0.6167451231099491, -0.9297656824366483, 76.78999579217458, -53.149748025364715]
  metrics:
    stroke_amplitude_deg: 72.42570792558402
    mean_lift_N: 0.04745360892353392
    mean_lift_gf: 4.838921438364163
    mean_drag_N: 0.02748299489736543
    lift_to_drag: 1.726653485209609
    lift_coefficient: 1.3022988825064588
    aero_power_W: 0.19544462819502928
    damping_power_W: 0.0026054836140897474
    input_power_W: 0.19805357890222708
    rotation_amplitude_deg: 68.9120826782833
    alpha_midstroke_deg: 24.55869052045556
    flip_phase_deg: -21.806028380777672
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.3144713863557893, 0.09125489497832967]
    - [0.3144713863557893, -0.09125489497832967]
    - [0.15176519906420366, 0.0]
    - [1.6437075382241672e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7505834165023093e-05}
  stable: true
  collocation_multipliers:
  - [0.3144713863557893, 0.09125489497832967]
  - [0.3144713863557893, -0.09125489497832967]
  - [0.15176519906420366, 0.0]
  - [1.6437075382241672e-09, 0.0]
  arclength: 42.83626261815722
  newton_iterations: 5
- parameter: 11.499146659398486
  frequency_hz: 11.4991466594
  initial_state: [-0.6221647352918473, -0.922140557875972, 75.93452643601631, -45.20146008883365]
  metrics:
    stroke_amplitude_deg: 71.93232601596806
    mean_lift_N: 0.0470679948705704
    mean_lift_gf: 4.79959974818826
    mean_drag_N: 0.027358881062867987
    lift_to_drag: 1.7203918085104735
    lift_coefficient: 1.3051452128605283
    aero_power_W: 0.19314658015551683
    damping_power_W: 0.002592898236053129
    input_power_W: 0.19571473363439812
    rotation_amplitude_deg: 68.89109237032892
    alpha_midstroke_deg: 24.616827864460074
    flip_phase_deg: -21.660023066769106
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.31479541806302, 0.07610331573418401]
    - [0.31479541806302, -0.07610331573418401]
    - [0.13038155249248085, 0.0]
    - [2.1810087421002764e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012643277648205918}
  stable: true
  collocation_multipliers:
  - [0.31479541806302, 0.07610331573418401]
  - [0.31479541806302, -0.07610331573418401]
  - [0.13038155249248085, 0.0]
  - [2.1810087421002764e-09, 0.0]
  arclength: 43.02791713398561
  newton_iterations: 5
- parameter: 11.525877380557459
  frequency_hz: 11.5258773806
  initial_state: [-0.6297855883221267, -0.9146569612220813, 74.83599199121052, -34.02074691482675]
  metrics:
    stroke_amplitude_deg: 71.31121843801638
    mean_lift_N: 0.04657335520400862
    mean_lift_gf: 4.749160539430756
    mean_drag_N: 0.02717379929574392
    lift_to_drag: 1.7139066457778371
    lift_coefficient: 1.3079356985286634
    aero_power_W: 0.1901122375916116
    damping_power_W: 0.002577291403261606
    input_power_W: 0.1927025031926184
    rotation_amplitude_deg: 68.86053168152537
    alpha_midstroke_deg: 24.626107851799066
    flip_phase_deg: -21.494267817283756
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.31724126748383974, 0.0]
    - [0.23470396890353132, 0.0]
    - [-5.91617807563863e-06, 1.9401227707635604e-05]
    - [-5.91617807563863e-06, -1.9401227707635604e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.732760358699474e-05}
  stable: true
  collocation_multipliers:
  - [0.31724126748383974, 0.0]
  - [0.23470396890353132, 0.0]
  - [-5.91617807563863e-06, 1.9401227707635604e-05]
  - [-5.91617807563863e-06, -1.9401227707635604e-05]
  arclength: 43.27706800456252
  newton_iterations: 5
- parameter: 11.543165952294395
  frequency_hz: 11.5431659523
  initial_state: [-0.6344665009312696, -0.9106106319173752, 74.08744314778477, -26.486061352825033]
  metrics:
    stroke_amplitude_deg: 70.8836227160673
    mean_lift_N: 0.046226233108148586
    mean_lift_gf: 4.71376393652762
    mean_drag_N: 0.027051420920747086
    lift_to_drag: 1.7088282809090956
    lift_coefficient: 1.3099640783519455
    aero_power_W: 0.18806198418576175
    damping_power_W: 0.0025678074083491415
    input_power_W: 0.1906367811974161
    rotation_amplitude_deg: 68.83956193957708
    alpha_midstroke_deg: 24.608960981911405
    flip_phase_deg: -21.37418308544192
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.3441490205778778, 0.0]
    - [0.24760372599881392, 0.0]
    - [0.018789486771638816, 0.0]
    - [2.326692666422016e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.666450546054023e-05}
  stable: true
  collocation_multipliers:
  - [0.3441490205778778, 0.0]
  - [0.24760372599881392, 0.0]
  - [0.018789486771638816, 0.0]
  - [2.326692666422016e-08, 0.0]
  arclength: 43.43901607043752
  newton_iterations: 5
- parameter: 11.562300393679548
  frequency_hz: 11.5623003937
  initial_state: [-0.6397038742793467, -0.9068600629815434, 73.24263046459912, -17.32343954337046]
  metrics:
    stroke_amplitude_deg: 70.41117087294866
    mean_lift_N: 0.045821703341441734
    mean_lift_gf: 4.672513380353305
    mean_drag_N: 0.026899290444217717
    lift_to_drag: 1.703453979072953
    lift_coefficient: 1.3116325059078897
    aero_power_W: 0.18576132975425164
    damping_power_W: 0.0025600415674399534
    input_power_W: 0.18831832955204422
    rotation_amplitude_deg: 68.82436469551754
    alpha_midstroke_deg: 24.616010564362234
    flip_phase_deg: -21.277980693330033
    flip_duration: 0.157
    floquet_multipliers:
    - [0.43314941324462203, 0.0]
    - [0.26232800101872716, 0.0]
    - [0.04091699507187593, 0.0]
    - [8.954900792726003e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6152276066820893e-05}
  stable: true
  collocation_multipliers:
  - [0.43314941324462203, 0.0]
  - [0.26232800101872716, 0.0]
  - [0.04091699507187593, 0.0]
  - [8.954900792726003e-09, 0.0]
  arclength: 43.649548556075004
  newton_iterations: 5
- parameter: 11.585757105009833
  frequency_hz: 11.585757105
  initial_state: [-0.6462425209950526, -0.9036858829443675, 72.1559651415648, -4.0060358997430665]
  metrics:
    stroke_amplitude_deg: 69.81528454321058
    mean_lift_N: 0.04526433472012137
    mean_lift_gf: 4.6156775983767515
    mean_drag_N: 0.02667204446188872
    lift_to_drag: 1.6970703083822047
    lift_coefficient: 1.3125590459954832
    aero_power_W: 0.1828122976163192
    damping_power_W: 0.0025564112404306144
    input_power_W: 0.1853394634770461
    rotation_amplitude_deg: 68.80795735318864
    alpha_midstroke_deg: 24.68004810568902
    flip_phase_deg: -21.25033879675059
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.4282991132229317, 0.0]
    - [0.205121731387573, 0.0]
    - [0.00011308002200548647, 0.0]
    - [4.8787618512786116e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015779359212039632}
  stable: true
  collocation_multipliers:
  - [0.4282991132229317, 0.0]
  - [0.205121731387573, 0.0]
  - [0.00011308002200548647, 0.0]
  - [4.8787618512786116e-06, 0.0]
  arclength: 43.92324078740374
  newton_iterations: 5
- parameter: 11.59841291838207
  frequency_hz: 11.5984129184
  initial_state: [-0.6500065439789166, -0.9039921183058879, 71.62972692536799, 4.178328641029671]
  metrics:
    stroke_amplitude_deg: 69.53992943546501
    mean_lift_N: 0.04497535562203878
    mean_lift_gf: 4.586209931224096
    mean_drag_N: 0.02652507316298403
    lift_to_drag: 1.6955789469716631
    lift_coefficient: 1.311660842580539
    aero_power_W: 0.18132375587996602
    damping_power_W: 0.0025574796351278822
    input_power_W: 0.18389305050292418
    rotation_amplitude_deg: 68.79921707047936
    alpha_midstroke_deg: 24.655137603680235
    flip_phase_deg: -21.32561980691377
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.23538274964969236, 0.0]
    - [0.1809099184844294, 0.0]
    - [0.009003363839149068, 0.0]
    - [1.3625613233458725e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.424923507420372e-05}
  stable: true
  collocation_multipliers:
  - [0.23538274964969236, 0.0]
  - [0.1809099184844294, 0.0]
  - [0.009003363839149068, 0.0]
  - [1.3625613233458725e-07, 0.0]
  arclength: 44.10114073776742
  newton_iterations: 5
- parameter: 11.607147610432694
  frequency_hz: 11.6071476104
  initial_state: [-0.6532959533230134, -0.9052276957210406, 71.15808697623768, 15.317890569191398]
  metrics:
    stroke_amplitude_deg: 69.31066607695823
    mean_lift_N: 0.04462674460059736
    mean_lift_gf: 4.550661500165434
    mean_drag_N: 0.02632426052824367
    lift_to_drag: 1.6952705870965188
    lift_coefficient: 1.3081472082052694
    aero_power_W: 0.1800386099320562
    damping_power_W: 0.0025720775727526768
    input_power_W: 0.1826060517954535
    rotation_amplitude_deg: 68.80770525694663
    alpha_midstroke_deg: 24.717089626450438
    flip_phase_deg: -21.647644054843436
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.7442780668728866, 0.0]
    - [0.14557255131137128, 0.15158950550721184]
    - [0.14557255131137128, -0.15158950550721184]
    - [1.7686430370220138e-09, 0.0]
    stable: true
    periodicity_residual: 0.00031454171989640664
  verification: {status: verified, energy_balance_error: -2.5386394973194613e-05}
  stable: true
  collocation_multipliers:
  - [3.832953502216661, 0.0]
  - [0.14976496948672355, 0.11334862793760851]
  - [0.14976496948672355, -0.11334862793760851]
  - [4.3752581301594723e-10, 0.0]
  arclength: 44.332410673240204
  newton_iterations: 7
- parameter: 11.608187840572757
  frequency_hz: 11.6081878406
  initial_state: [-0.6544809061113845, -0.9073953885130359, 71.07717282510238, 22.2922561961879]
  metrics:
    stroke_amplitude_deg: 69.29458868169039
    mean_lift_N: 0.04447421398123711
    mean_lift_gf: 4.535107705611714
    mean_drag_N: 0.02619286016963205
    lift_to_drag: 1.6979517965281403
    lift_coefficient: 1.3040473344114634
    aero_power_W: 0.1797982570180733
    damping_power_W: 0.002587230020317374
    input_power_W: 0.18239419071893148
    rotation_amplitude_deg: 68.82199638430718
    alpha_midstroke_deg: 24.648734153000404
    flip_phase_deg: -22.014483736080855
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [11.711443400425006, 0.0]
    - [0.19071626540731523, 0.11371894952192506]
    - [0.19071626540731523, -0.11371894952192506]
    - [1.0987015639519096e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7719066635242695e-05}
  stable: false
  collocation_multipliers:
  - [11.711443400425006, 0.0]
  - [0.19071626540731523, 0.11371894952192506]
  - [0.19071626540731523, -0.11371894952192506]
  - [1.0987015639519096e-10, 0.0]
  arclength: 44.471172634523874
  newton_iterations: 6
- parameter: 11.606279380698512
  frequency_hz: 11.6062793807
  initial_state: [-0.6542241861036308, -0.9081797305871344, 71.08834643565969, 25.669554538572726]
  metrics:
    stroke_amplitude_deg: 69.30689914449954
    mean_lift_N: 0.04440143503164762
    mean_lift_gf: 4.527686318125722
    mean_drag_N: 0.026131197820201457
    lift_to_drag: 1.6991733535200533
    lift_coefficient: 1.3018789339911758
    aero_power_W: 0.17985941292927826
    damping_power_W: 0.002596566489916141
    input_power_W: 0.1824353576914885
    rotation_amplitude_deg: 68.83608191800997
    alpha_midstroke_deg: 24.663326033557613
    flip_phase_deg: -22.250068474212426
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.5479023525483853, 0.0]
    - [0.19055089059442637, 0.025516460998414366]
    - [0.19055089059442637, -0.025516460998414366]
    - [3.135945830205825e-09, 0.0]
    stable: true
    periodicity_residual: 0.007673058432685851
  verification: {status: verified, energy_balance_error: -0.00011303580603480207}
  stable: true
  collocation_multipliers:
  - [0.14692860161939686, 0.10674347017019199]
  - [0.14692860161939686, -0.10674347017019199]
  - [0.05670569723315353, 0.0]
  - [3.459301519815154e-08, 0.0]
  arclength: 44.540553615165706
  newton_iterations: 6
- parameter: 11.611135752495038
  frequency_hz: 11.6111357525
  initial_state: [-0.6553359458442304, -0.9099591371522104, 70.91939540067565, 29.066853387001704]
  metrics:
    stroke_amplitude_deg: 69.20867783680313
    mean_lift_N: 0.0443002119326009
    mean_lift_gf: 4.517364434603142
    mean_drag_N: 0.02607243793962343
    lift_to_drag: 1.6991204288294006
    lift_coefficient: 1.30151106472623
    aero_power_W: 0.17934414679415733
    damping_power_W: 0.002595553080775901
    input_power_W: 0.18195157235267134
    rotation_amplitude_deg: 68.83149804418196
    alpha_midstroke_deg: 24.70382283165285
    flip_phase_deg: -22.30695625467668
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.3010383937636506, 0.11955438472027988]
    - [0.3010383937636506, -0.11955438472027988]
    - [0.0012382201124338254, 0.0]
    - [5.199307114379793e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.52507564765427e-05}
  stable: true
  collocation_multipliers:
  - [0.3010383937636506, 0.11955438472027988]
  - [0.3010383937636506, -0.11955438472027988]
  - [0.0012382201124338254, 0.0]
  - [5.199307114379793e-07, 0.0]
  arclength: 44.60993459580754
  newton_iterations: 4
- parameter: 11.618574022506582
  frequency_hz: 11.6185740225
  initial_state: [-0.6566246474348576, -0.9113688348789312, 70.58723921451673, 33.3319366339483]
  metrics:
    stroke_amplitude_deg: 69.00592552400033
    mean_lift_N: 0.0441283995229716
    mean_lift_gf: 4.499844444634162
    mean_drag_N: 0.026010287398605038
    lift_to_drag: 1.6965748531228555
    lift_coefficient: 1.3024237854719107
    aero_power_W: 0.17843166093629942
    damping_power_W: 0.002591067528589934
    input_power_W: 0.1810180963306332
    rotation_amplitude_deg: 68.82541027280253
    alpha_midstroke_deg: 24.68870574012077
    flip_phase_deg: -22.29315124418845
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.29892348868474417, 0.1891942802329868]
    - [0.29892348868474417, -0.1891942802329868]
    - [0.11362414392066567, 0.0]
    - [4.86674136949958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5589343552079195e-05}
  stable: true
  collocation_multipliers:
  - [0.29892348868474417, 0.1891942802329868]
  - [0.29892348868474417, -0.1891942802329868]
  - [0.11362414392066567, 0.0]
  - [4.86674136949958e-09, 0.0]
  arclength: 44.70012987064192
  newton_iterations: 4
- parameter: 11.631354994496355
  frequency_hz: 11.6313549945
  initial_state: [-0.6588141911852626, -0.9140881698095282, 70.05984323837194, 39.159112776329096]
  metrics:
    stroke_amplitude_deg: 68.68129649105254
    mean_lift_N: 0.04387799946917498
    mean_lift_gf: 4.474310745175465
    mean_drag_N: 0.025923452458483966
    lift_to_drag: 1.6925986050447932
    lift_coefficient: 1.3044330645347586
    aero_power_W: 0.17694311823829384
    damping_power_W: 0.0025810677945411783
    input_power_W: 0.17952183729964313
    rotation_amplitude_deg: 68.80892742421779
    alpha_midstroke_deg: 24.73622292218585
    flip_phase_deg: -22.20416809025231
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.3044108182297389, 0.16613532882356521]
    - [0.3044108182297389, -0.16613532882356521]
    - [0.10038765640809097, 0.0]
    - [6.324017595537747e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.308327291662111e-05}
  stable: true
  collocation_multipliers:
  - [0.3044108182297389, 0.16613532882356521]
  - [0.3044108182297389, -0.16613532882356521]
  - [0.10038765640809097, 0.0]
  - [6.324017595537747e-09, 0.0]
  arclength: 44.817383727926625
  newton_iterations: 6
- parameter: 11.644089506702228
  frequency_hz: 11.6440895067
  initial_state: [-0.6610738663549006, -0.9172274277871565, 69.54734489361186, 44.84367118825012]
  metrics:
    stroke_amplitude_deg: 68.37059825628619
    mean_lift_N: 0.043637915476531286
    mean_lift_gf: 4.449828991197941
    mean_drag_N: 0.025837528754003594
    lift_to_drag: 1.6889353425400435
    lift_coefficient: 1.306251305385701
    aero_power_W: 0.17548616152580243
    damping_power_W: 0.002571436434675762
    input_power_W: 0.17806903060116458
    rotation_amplitude_deg: 68.79478958414005
    alpha_midstroke_deg: 24.755369263151863
    flip_phase_deg: -22.110184144905297
    flip_duration: 0.155
    floquet_multipliers:
    - [0.30105649963503556, 0.1657106201491589]
    - [0.30105649963503556, -0.1657106201491589]
    - [0.11633747749599746, 0.0]
    - [5.9099227381541944e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.42034195827874e-05}
  stable: true
  collocation_multipliers:
  - [0.30105649963503556, 0.1657106201491589]
  - [0.30105649963503556, -0.1657106201491589]
  - [0.11633747749599746, 0.0]
  - [5.9099227381541944e-09, 0.0]
  arclength: 44.93463758521133
  newton_iterations: 4
- parameter: 11.66067862774673
  frequency_hz: 11.6606786277
  initial_state: [-0.6635956069553645, -0.9211982219155581, 68.83026583964937, 51.989611320089004]
  metrics:
    stroke_amplitude_deg: 67.92647317340956
    mean_lift_N: 0.043299511912229735
    mean_lift_gf: 4.41532143109316
    mean_drag_N: 0.02573244021078295
    lift_to_drag: 1.6826819204688355
    lift_coefficient: 1.3093923143810318
    aero_power_W: 0.17348936310203877
    damping_power_W: 0.0025580161482592813
    input_power_W: 0.17603420368476771
    rotation_amplitude_deg: 68.77238070233713
    alpha_midstroke_deg: 24.70113749076774
    flip_phase_deg: -21.945229169929746
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.29278351078436715, 0.15194226385602108]
    - [0.29278351078436715, -0.15194226385602108]
    - [0.16813213856983328, 0.0]
    - [4.677012376218431e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.484662215948855e-05}
  stable: true
  collocation_multipliers:
  - [0.29278351078436715, 0.15194226385602108]
  - [0.29278351078436715, -0.15194226385602108]
  - [0.16813213856983328, 0.0]
  - [4.677012376218431e-09, 0.0]
  arclength: 45.08706759968144
  newton_iterations: 5
- parameter: 11.683855361905296
  frequency_hz: 11.6838553619
  initial_state: [-0.667504936209691, -0.9290329764975618, 67.90021258291962, 62.458169944140984]
  metrics:
    stroke_amplitude_deg: 67.36473963718115
    mean_lift_N: 0.04285384702545205
    mean_lift_gf: 4.369876260032942
    mean_drag_N: 0.025567883665705088
    lift_to_drag: 1.6760811174580361
    lift_coefficient: 1.3123956155867935
    aero_power_W: 0.17082897818199794
    damping_power_W: 0.002542235120741286
    input_power_W: 0.17338332180422178
    rotation_amplitude_deg: 68.74578342714449
    alpha_midstroke_deg: 24.764231084262207
    flip_phase_deg: -21.771516746579763
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.34429296574654916, 0.0]
    - [0.2315380647532734, 0.0]
    - [-1.5542507031321464e-05, 3.128346171374842e-05]
    - [-1.5542507031321464e-05, -3.128346171374842e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.983659879483205e-05}
  stable: true
  collocation_multipliers:
  - [0.34429296574654916, 0.0]
  - [0.2315380647532734, 0.0]
  - [-1.5542507031321464e-05, 3.128346171374842e-05]
  - [-1.5542507031321464e-05, -3.128346171374842e-05]
  arclength: 45.28522661849259
  newton_iterations: 6
- parameter: 11.7066936629076
  frequency_hz: 11.7066936629
  initial_state: [-0.670958079583256, -0.9378820884611333, 66.90611148646859, 73.66450024743064]
  metrics:
    stroke_amplitude_deg: 66.7600139230945
    mean_lift_N: 0.04235616959320925
    mean_lift_gf: 4.319127285383821
    mean_drag_N: 0.025395990006705012
    lift_to_drag: 1.6678290384437242
    lift_coefficient: 1.3156122374023314
    aero_power_W: 0.16804137527791438
    damping_power_W: 0.002528838350702323
    input_power_W: 0.17054728646331607
    rotation_amplitude_deg: 68.7217093518282
    alpha_midstroke_deg: 24.75878551633844
    flip_phase_deg: -21.59289272253301
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.30159979794283365, 0.09405390165538978]
    - [0.30159979794283365, -0.09405390165538978]
    - [0.028782443229131496, 0.0]
    - [3.9009222192511326e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013443289410272085}
  stable: true
  collocation_multipliers:
  - [0.30159979794283365, 0.09405390165538978]
  - [0.30159979794283365, -0.09405390165538978]
  - [0.028782443229131496, 0.0]
  - [3.9009222192511326e-08, 0.0]
  arclength: 45.48338563730373
  newton_iterations: 6
- parameter: 11.726587520420013
  frequency_hz: 11.7265875204
  initial_state: [-0.6743109847618358, -0.9486468052292436, 66.12624112749056, 84.01231037397716]
  metrics:
    stroke_amplitude_deg: 66.29327882322097
    mean_lift_N: 0.04195085295676215
    mean_lift_gf: 4.277796490826343
    mean_drag_N: 0.025225749053868
    lift_to_drag: 1.6630171364655515
    lift_coefficient: 1.3169554054812125
    aero_power_W: 0.16575062375924154
    damping_power_W: 0.002520066198229243
    input_power_W: 0.16828380404481694
    rotation_amplitude_deg: 68.69851552029633
    alpha_midstroke_deg: 24.76764166977068
    flip_phase_deg: -21.510925086559386
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.31311456562376394, 0.08960323384093401]
    - [0.31311456562376394, -0.08960323384093401]
    - [0.020123109841431876, 0.0]
    - [5.958771885958681e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.792839852049676e-05}
  stable: true
  collocation_multipliers:
  - [0.31311456562376394, 0.08960323384093401]
  - [0.31311456562376394, -0.08960323384093401]
  - [0.020123109841431876, 0.0]
  - [5.958771885958681e-08, 0.0]
  arclength: 45.68154465611488
  newton_iterations: 4
- parameter: 11.73734424334593
  frequency_hz: 11.7373442433
  initial_state: [-0.6760630771303258, -0.9556323445008, 65.66342007228253, 90.74599163388751]
  metrics:
    stroke_amplitude_deg: 66.01613403312881
    mean_lift_N: 0.041693039786172864
    mean_lift_gf: 4.251506863829428
    mean_drag_N: 0.02512001225087021
    lift_to_drag: 1.6597539591059924
    lift_coefficient: 1.3174564587400783
    aero_power_W: 0.1644140572184575
    damping_power_W: 0.002517656122033741
    input_power_W: 0.1669353215177187
    rotation_amplitude_deg: 68.68922241137447
    alpha_midstroke_deg: 24.75468731532124
    flip_phase_deg: -21.491492228527672
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.5268376186399001, 0.0]
    - [0.2994043951606833, 0.0]
    - [0.009880736623073538, 0.0]
    - [8.674208809726192e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1614222769928613e-05}
  stable: true
  collocation_multipliers:
  - [0.5268376186399001, 0.0]
  - [0.2994043951606833, 0.0]
  - [0.009880736623073538, 0.0]
  - [8.674208809726192e-08, 0.0]
  arclength: 45.810348018342125
  newton_iterations: 4
- parameter: 11.750319989610125
  frequency_hz: 11.7503199896
  initial_state: [-0.6783351699115838, -0.9667408493044302, 65.10154059016956, 100.57966511567555]
  metrics:
    stroke_amplitude_deg: 65.68085299858818
    mean_lift_N: 0.04135206577985059
    mean_lift_gf: 4.216737191584342
    mean_drag_N: 0.024965860147563565
    lift_to_drag: 1.656344525501404
    lift_coefficient: 1.3171426877028845
    aero_power_W: 0.1627529489355231
    damping_power_W: 0.002518497425391576
    input_power_W: 0.16526531737055317
    rotation_amplitude_deg: 68.68332081485049
    alpha_midstroke_deg: 24.752452267095858
    flip_phase_deg: -21.539292545794616
    flip_duration: 0.163
    floquet_multipliers:
    - [0.667165170869016, 0.0]
    - [0.20619061626098037, 0.0]
    - [0.013137734394538948, 0.0]
    - [7.788806693072321e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.708576281482613e-05}
  stable: true
  collocation_multipliers:
  - [0.667165170869016, 0.0]
  - [0.20619061626098037, 0.0]
  - [0.013137734394538948, 0.0]
  - [7.788806693072321e-08, 0.0]
  arclength: 45.97779238923754
  newton_iterations: 4
- parameter: 11.762287835911286
  frequency_hz: 11.7622878359
  initial_state: [-0.6810050382609307, -0.9839919832759466, 64.60539674874386, 114.23280905465106]
  metrics:
    stroke_amplitude_deg: 65.38771632874621
    mean_lift_N: 0.04097591223006646
    mean_lift_gf: 4.178380204255935
    mean_drag_N: 0.024757077490079365
    lift_to_drag: 1.6551191168055395
    lift_coefficient: 1.3142114801762297
    aero_power_W: 0.1611575529075707
    damping_power_W: 0.002528001288730925
    input_power_W: 0.16369564668525113
    rotation_amplitude_deg: 68.67920408171827
    alpha_midstroke_deg: 24.77872075926293
    flip_phase_deg: -21.787965929108264
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.47471338820375375, 0.0]
    - [0.11151648147164214, 0.15141641763190344]
    - [0.11151648147164214, -0.15141641763190344]
    - [9.459753158814681e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.165398502575832e-05}
  stable: true
  collocation_multipliers:
  - [0.47471338820375375, 0.0]
  - [0.11151648147164214, 0.15141641763190344]
  - [0.11151648147164214, -0.15141641763190344]
  - [9.459753158814681e-09, 0.0]
  arclength: 46.19547007140159
  newton_iterations: 6
- parameter: 11.76440902592238
  frequency_hz: 11.7644090259
  initial_state: [-0.6819237508023593, -0.9930757959912623, 64.51341410703776, 121.14248947119576]
  metrics:
    stroke_amplitude_deg: 65.33244300081448
    mean_lift_N: 0.040836470231367376
    mean_lift_gf: 4.164161077571584
    mean_drag_N: 0.024659284289757746
    lift_to_drag: 1.6560282022592536
    lift_coefficient: 1.3114832232979616
    aero_power_W: 0.160777099055438
    damping_power_W: 0.002537803513652139
    input_power_W: 0.16332497509933813
    rotation_amplitude_deg: 68.6896062278616
    alpha_midstroke_deg: 24.847915613631585
    flip_phase_deg: -22.01704983890056
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.6653698104856773, 0.0]
    - [0.1316240820749435, 0.1921982231008539]
    - [0.1316240820749435, -0.1921982231008539]
    - [4.04431842811384e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.167170845654598e-05}
  stable: true
  collocation_multipliers:
  - [0.6653698104856773, 0.0]
  - [0.1316240820749435, 0.1921982231008539]
  - [0.1316240820749435, -0.1921982231008539]
  - [4.04431842811384e-09, 0.0]
  arclength: 46.304308912483606
  newton_iterations: 5
- parameter: 11.762627303650259
  frequency_hz: 11.7626273037
  initial_state: [-0.6826307174669303, -1.0063640370536573, 64.5844715272028, 131.04874603821764]
  metrics:
    stroke_amplitude_deg: 65.36842711560287
    mean_lift_N: 0.04070350210926438
    mean_lift_gf: 4.1506021025798185
    mean_drag_N: 0.02452778163709734
    lift_to_drag: 1.6594856685980062
    lift_coefficient: 1.3061696992842855
    aero_power_W: 0.1607721440480906
    damping_power_W: 0.0025568084901547187
    input_power_W: 0.16333806050859345
    rotation_amplitude_deg: 68.71052516546392
    alpha_midstroke_deg: 24.78056895642832
    flip_phase_deg: -22.47549975814045
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.0647260275718079, 0.3814405088932102]
    - [0.0647260275718079, -0.3814405088932102]
    - [0.2827292608365743, 0.0]
    - [4.309796037764836e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.57614699218348e-05}
  stable: true
  collocation_multipliers:
  - [0.0647260275718079, 0.3814405088932102]
  - [0.0647260275718079, -0.3814405088932102]
  - [0.2827292608365743, 0.0]
  - [4.309796037764836e-09, 0.0]
  arclength: 46.445799405890234
  newton_iterations: 5
- parameter: 11.77027994929598
  frequency_hz: 11.7702799493
  initial_state: [-0.6831693269034803, -1.0242131526815141, 64.29712848493405, 143.38793101509296]
  metrics:
    stroke_amplitude_deg: 65.13913830608801
    mean_lift_N: 0.04040991360875923
    mean_lift_gf: 4.1206644071889205
    mean_drag_N: 0.024364209366628677
    lift_to_drag: 1.6585768493726758
    lift_coefficient: 1.3041960782046313
    aero_power_W: 0.1597542959364654
    damping_power_W: 0.0025614030318654867
    input_power_W: 0.16230894445000182
    rotation_amplitude_deg: 68.71257500099622
    alpha_midstroke_deg: 24.8349704279595
    flip_phase_deg: -22.79252765441808
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.30287040210007266, 0.16702243084901472]
    - [0.30287040210007266, -0.16702243084901472]
    - [0.014523611382900434, 0.0]
    - [1.1859102012909073e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1615194726000157e-05}
  stable: true
  collocation_multipliers:
  - [0.30287040210007266, 0.16702243084901472]
  - [0.30287040210007266, -0.16702243084901472]
  - [0.014523611382900434, 0.0]
  - [1.1859102012909073e-07, 0.0]
  arclength: 46.62973704731885
  newton_iterations: 6
- parameter: 11.793270544727152
  frequency_hz: 11.7932705447
  initial_state: [-0.6845862171006989, -1.0405643913940894, 63.445859708908934, 152.78679458455161]
  metrics:
    stroke_amplitude_deg: 64.5596512402662
    mean_lift_N: 0.039980409691619374
    mean_lift_gf: 4.076867196404417
    mean_drag_N: 0.024218242530511254
    lift_to_drag: 1.650838604050241
    lift_coefficient: 1.3084855677377714
    aero_power_W: 0.15723279979602428
    damping_power_W: 0.00254086217676358
    input_power_W: 0.1597785695415447
    rotation_amplitude_deg: 68.68311576301454
    alpha_midstroke_deg: 24.881598123266645
    flip_phase_deg: -22.607038294796897
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.29308596152703037, 0.1916291002725757]
    - [0.29308596152703037, -0.1916291002725757]
    - [0.06970376833521373, 0.0]
    - [2.6459030104778077e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.071481219870631e-05}
  stable: true
  collocation_multipliers:
  - [0.29308596152703037, 0.1916291002725757]
  - [0.29308596152703037, -0.1916291002725757]
  - [0.06970376833521373, 0.0]
  - [2.6459030104778077e-08, 0.0]
  arclength: 46.81367468874746
  newton_iterations: 4
- parameter: 11.808310522583525
  frequency_hz: 11.8083105226
  initial_state: [-0.6854396040610939, -1.0510327457331565, 62.884419063996965, 158.51422854822746]
  metrics:
    stroke_amplitude_deg: 64.17985453161812
    mean_lift_N: 0.039699904366953524
    mean_lift_gf: 4.0482636136655765
    mean_drag_N: 0.024126914618122067
    lift_to_drag: 1.645461303084911
    lift_coefficient: 1.311381475181612
    aero_power_W: 0.1555863976497797
    damping_power_W: 0.002527718865732863
    input_power_W: 0.15811621718459581
    rotation_amplitude_deg: 68.66534174497832
    alpha_midstroke_deg: 24.81335291396435
    flip_phase_deg: -22.463595348600617
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.28564585197007364, 0.20734008991015465]
    - [0.28564585197007364, -0.20734008991015465]
    - [0.08720745197975108, 0.0]
    - [2.291455338705168e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3285601696435036e-05}
  stable: true
  collocation_multipliers:
  - [0.28564585197007364, 0.20734008991015465]
  - [0.28564585197007364, -0.20734008991015465]
  - [0.08720745197975108, 0.0]
  - [2.291455338705168e-08, 0.0]
  arclength: 46.93323415567606
  newton_iterations: 4
- parameter: 11.82825799115143
  frequency_hz: 11.8282579912
  initial_state: [-0.6865435733784017, -1.0655855833250707, 62.14260262285189, 166.1172999486492]
  metrics:
    stroke_amplitude_deg: 63.67948248848439
    mean_lift_N: 0.039324802022635594
    mean_lift_gf: 4.010013819462874
    mean_drag_N: 0.024000011723167382
    lift_to_drag: 1.6385326172434775
    lift_coefficient: 1.3150385624102248
    aero_power_W: 0.1533929675246319
    damping_power_W: 0.0025108456309720414
    input_power_W: 0.1559141438446143
    rotation_amplitude_deg: 68.63603590838488
    alpha_midstroke_deg: 24.838057716759355
    flip_phase_deg: -22.273555432835185
    flip_duration: 0.165
    floquet_multipliers:
    - [0.30017183721147644, 0.16305034411641353]
    - [0.30017183721147644, -0.16305034411641353]
    - [0.01529306438738419, 0.0]
    - [1.5281896805774017e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.625883165957082e-05}
  stable: true
  collocation_multipliers:
  - [0.30017183721147644, 0.16305034411641353]
  - [0.30017183721147644, -0.16305034411641353]
  - [0.01529306438738419, 0.0]
  - [1.5281896805774017e-07, 0.0]
  arclength: 47.08866146268324
  newton_iterations: 5
- parameter: 11.854507021881561
  frequency_hz: 11.8545070219
  initial_state: [-0.6878511974544518, -1.0863112357234672, 61.16263011122775, 176.44359289575485]
  metrics:
    stroke_amplitude_deg: 63.01626955590252
    mean_lift_N: 0.03881371537835815
    mean_lift_gf: 3.957897485722255
    mean_drag_N: 0.02382476831550704
    lift_to_drag: 1.629132962149106
    lift_coefficient: 1.3195486634705618
    aero_power_W: 0.1504914777883743
    damping_power_W: 0.0024910865935103034
    input_power_W: 0.15298390368935894
    rotation_amplitude_deg: 68.60663116524071
    alpha_midstroke_deg: 24.875388761839243
    flip_phase_deg: -22.031193840959777
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.29876055816016184, 0.1378031299671416]
    - [0.29876055816016184, -0.1378031299671416]
    - [0.014614057949240769, 0.0]
    - [1.9854723653370733e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.754564643981708e-06}
  stable: true
  collocation_multipliers:
  - [0.29876055816016184, 0.1378031299671416]
  - [0.29876055816016184, -0.1378031299671416]
  - [0.014614057949240769, 0.0]
  - [1.9854723653370733e-07, 0.0]
  arclength: 47.290716961792576
  newton_iterations: 4
- parameter: 11.870202000301166
  frequency_hz: 11.8702020003
  initial_state: [-0.6886705104722862, -1.1001945429988222, 60.587611381742704, 183.00529254146775]
  metrics:
    stroke_amplitude_deg: 62.62641654967631
    mean_lift_N: 0.03850259957097053
    mean_lift_gf: 3.9261725024315677
    mean_drag_N: 0.023711030524830794
    lift_to_drag: 1.623826494198539
    lift_coefficient: 1.3218168385008986
    aero_power_W: 0.14875836115069535
    damping_power_W: 0.002480905935606818
    input_power_W: 0.151241012952748
    rotation_amplitude_deg: 68.5866819296208
    alpha_midstroke_deg: 24.88078216059215
    flip_phase_deg: -21.905569162546175
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.29317250578373083, 0.12481191392009792]
    - [0.29317250578373083, -0.12481191392009792]
    - [0.008658360642687823, 0.0]
    - [3.843175265558143e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1543604553722375e-05}
  stable: true
  collocation_multipliers:
  - [0.29317250578373083, 0.12481191392009792]
  - [0.29317250578373083, -0.12481191392009792]
  - [0.008658360642687823, 0.0]
  - [3.843175265558143e-07, 0.0]
  arclength: 47.42205303621364
  newton_iterations: 5
- parameter: 11.88967949518557
  frequency_hz: 11.8896794952
  initial_state: [-0.6897029294446332, -1.1199689151892693, 59.87630654545913, 192.15030580350054]
  metrics:
    stroke_amplitude_deg: 62.14017348921765
    mean_lift_N: 0.03809618047429159
    mean_lift_gf: 3.884729288216832
    mean_drag_N: 0.023555167710001892
    lift_to_drag: 1.6173173098706217
    lift_coefficient: 1.3240634228573964
    aero_power_W: 0.14657227214661495
    damping_power_W: 0.002470693427742964
    input_power_W: 0.1490427269129869
    rotation_amplitude_deg: 68.56363396128778
    alpha_midstroke_deg: 24.911020699810987
    flip_phase_deg: -21.782349200059237
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.304926187668489, 0.1823768946673506]
    - [0.304926187668489, -0.1823768946673506]
    - [0.024544208428085718, 0.0]
    - [1.228564653142518e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.601294984049818e-06}
  stable: true
  collocation_multipliers:
  - [0.304926187668489, 0.1823768946673506]
  - [0.304926187668489, -0.1823768946673506]
  - [0.024544208428085718, 0.0]
  - [1.228564653142518e-07, 0.0]
  arclength: 47.592789932961026
  newton_iterations: 5
- parameter: 11.912348266896132
  frequency_hz: 11.9123482669
  initial_state: [-0.6910547694164035, -1.1492802991537463, 59.14944613321639, 198.21649863386526]
  metrics:
    stroke_amplitude_deg: 61.57031503356091
    mean_lift_N: 0.037578743713956836
    mean_lift_gf: 3.831965422846419
    mean_drag_N: 0.023338606791336942
    lift_to_drag: 1.6101536844052615
    lift_coefficient: 1.325309506432122
    aero_power_W: 0.14395264587212234
    damping_power_W: 0.002464526038478689
    input_power_W: 0.14640839339657713
    rotation_amplitude_deg: 68.54421429016193
    alpha_midstroke_deg: 24.938550452499467
    flip_phase_deg: -21.730402485432194
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.3385397532928776, 0.12434285082077882]
    - [0.3385397532928776, -0.12434285082077882]
    - [0.00037523791568338046, 0.0]
    - [8.87449790173077e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.995908991445031e-05}
  stable: true
  collocation_multipliers:
  - [0.3385397532928776, 0.12434285082077882]
  - [0.3385397532928776, -0.12434285082077882]
  - [0.00037523791568338046, 0.0]
  - [8.87449790173077e-06, 0.0]
  arclength: 47.81474789873263
  newton_iterations: 7
- parameter: 11.923056536931501
  frequency_hz: 11.9230565369
  initial_state: [-0.6919551185280028, -1.1663094505302671, 59.09521053973801, 178.7745020737219]
  metrics:
    stroke_amplitude_deg: 61.309333743013866
    mean_lift_N: 0.03731312157603415
    mean_lift_gf: 3.8048795027898565
    mean_drag_N: 0.023210750239899113
    lift_to_drag: 1.607579297970867
    lift_coefficient: 1.3247860748791511
    aero_power_W: 0.14268535386837705
    damping_power_W: 0.0024650953730543544
    input_power_W: 0.1451514242331598
    rotation_amplitude_deg: 68.5373309268961
    alpha_midstroke_deg: 24.90221590218784
    flip_phase_deg: -21.78130227839272
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.40464417175202405, 0.0]
    - [0.281080871789807, 0.0]
    - [0.009180273620982232, 0.0]
    - [4.485783567716344e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.717066219246369e-06}
  stable: true
  collocation_multipliers:
  - [0.40464417175202405, 0.0]
  - [0.281080871789807, 0.0]
  - [0.009180273620982232, 0.0]
  - [4.485783567716344e-07, 0.0]
  arclength: 47.94792267819559
  newton_iterations: 5
- parameter: 12.096183750233351
  frequency_hz: 12.0961837502
  initial_state: [-0.692357052080846, -1.051100561095819, 57.075875668732316, -225.2505621860684]
  metrics:
    stroke_amplitude_deg: 57.09729489395279
    mean_lift_N: 0.03360030484591
    mean_lift_gf: 3.4262775612375274
    mean_drag_N: 0.02160935022792469
    lift_to_drag: 1.554896583724669
    lift_coefficient: 1.3363738586635143
    aero_power_W: 0.12492805907517307
    damping_power_W: 0.002397312277985554
    input_power_W: 0.12732529924986208
    rotation_amplitude_deg: 68.38662207267258
    alpha_midstroke_deg: 24.488070352833184
    flip_phase_deg: -21.995642917370848
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.27801048052761923, 0.2253188461504101]
    - [0.27801048052761923, -0.2253188461504101]
    - [0.01474614400647327, 0.0]
    - [7.361375031469805e-07, 0.0]
    stable: true
    periodicity_residual: 0.00011738954882074593
  verification: {status: verified, energy_balance_error: -5.662919857280985e-07}
  stable: true
  collocation_multipliers:
  - [0.2722798298910179, 0.16274646075571098]
  - [0.2722798298910179, -0.16274646075571098]
  - [0.002256734010781274, 0.0]
  - [5.944882651881948e-06, 0.0]
  arclength: 48.12104989149744
  newton_iterations: 2
- parameter: 12.109443479308998
  frequency_hz: 12.1094434793
  initial_state: [-0.6922074045054879, -1.0350598780819866, 56.59105388145047, -225.95698753804018]
  metrics:
    stroke_amplitude_deg: 56.78437274539016
    mean_lift_N: 0.0333283195299148
    mean_lift_gf: 3.3985427775963046
    mean_drag_N: 0.02149537426012981
    lift_to_drag: 1.5504879853026357
    lift_coefficient: 1.3372726205635959
    aero_power_W: 0.12360051960700111
    damping_power_W: 0.002393392668162495
    input_power_W: 0.12599020986892395
    rotation_amplitude_deg: 68.37624538494578
    alpha_midstroke_deg: 24.432424068924032
    flip_phase_deg: -21.95560833261468
    flip_duration: 0.183
    floquet_multipliers:
    - [0.26715064704947245, 0.17387261646470642]
    - [0.26715064704947245, -0.17387261646470642]
    - [0.0016617930151586124, 0.0]
    - [8.661514086689504e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.938645981701816e-05}
  stable: true
  collocation_multipliers:
  - [0.26715064704947245, 0.17387261646470642]
  - [0.26715064704947245, -0.17387261646470642]
  - [0.0016617930151586124, 0.0]
  - [8.661514086689504e-06, 0.0]
  arclength: 48.23358258014365
  newton_iterations: 4
- parameter: 12.124286388487736
  frequency_hz: 12.1242863885
  initial_state: [-0.6922219447266846, -1.0127570178722771, 56.045676142643096, -227.19302811972142]
  metrics:
    stroke_amplitude_deg: 56.42878773796609
    mean_lift_N: 0.032993300083420204
    mean_lift_gf: 3.3643803014709617
    mean_drag_N: 0.02134451601919609
    lift_to_drag: 1.5457506768365155
    lift_coefficient: 1.3372866675516801
    aero_power_W: 0.1220537869063952
    damping_power_W: 0.002392595648853344
    input_power_W: 0.12443675368607149
    rotation_amplitude_deg: 68.36368234108727
    alpha_midstroke_deg: 24.450878404511027
    flip_phase_deg: -21.978110183196694
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [0.3820330507054545, 0.1694578876185035]
    - [0.3820330507054545, -0.1694578876185035]
    - [0.0016321536832549022, 0.0]
    - [5.891536559538235e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.737962371915775e-05}
  stable: true
  collocation_multipliers:
  - [0.3820330507054545, 0.1694578876185035]
  - [0.3820330507054545, -0.1694578876185035]
  - [0.0016321536832549022, 0.0]
  - [5.891536559538235e-06, 0.0]
  arclength: 48.37987507538371
  newton_iterations: 6
- parameter: 12.136658591893028
  frequency_hz: 12.1366585919
  initial_state: [-0.6927597061130141, -0.9872796490801184, 55.61002880165315, -228.96803876353349]
  metrics:
    stroke_amplitude_deg: 56.1444060227518
    mean_lift_N: 0.032685383230635856
    mean_lift_gf: 3.3329815207676274
    mean_drag_N: 0.021184670076634556
    lift_to_drag: 1.5428790305630442
    lift_coefficient: 1.3355338463401631
    aero_power_W: 0.12072405295390122
    damping_power_W: 0.0023967954150080316
    input_power_W: 0.12311861003896098
    rotation_amplitude_deg: 68.35679184940142
    alpha_midstroke_deg: 24.455626428465767
    flip_phase_deg: -22.110794384684116
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.8757903491537269, 0.0]
    - [0.1438467940173486, 0.0]
    - [0.10078202900426246, 0.0]
    - [1.4492936100561255e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8180273051871446e-05}
  stable: true
  collocation_multipliers:
  - [0.8757903491537269, 0.0]
  - [0.1438467940173486, 0.0]
  - [0.10078202900426246, 0.0]
  - [1.4492936100561255e-07, 0.0]
  arclength: 48.52616757062377
  newton_iterations: 6
- parameter: 12.142816466824708
  frequency_hz: 12.1428164668
  initial_state: [-0.6935531053359072, -0.9596047281033651, 55.37778122974482, -231.3473118650914]
  metrics:
    stroke_amplitude_deg: 55.97002778384438
    mean_lift_N: 0.03242310741912375
    mean_lift_gf: 3.3062368310405437
    mean_drag_N: 0.021031507324378126
    lift_to_drag: 1.5416444917165468
    lift_coefficient: 1.331733422932777
    aero_power_W: 0.11985245510181275
    damping_power_W: 0.0024095826904640466
    input_power_W: 0.12223629762958199
    rotation_amplitude_deg: 68.36505942120029
    alpha_midstroke_deg: 24.5430635576408
    flip_phase_deg: -22.4043589289343
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [0.8482649520035053, 0.0]
    - [0.0939316789800821, 0.16899938096649778]
    - [0.0939316789800821, -0.16899938096649778]
    - [6.339296879886236e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021057708057230275}
  stable: true
  collocation_multipliers:
  - [0.8482649520035053, 0.0]
  - [0.0939316789800821, 0.16899938096649778]
  - [0.0939316789800821, -0.16899938096649778]
  - [6.339296879886236e-08, 0.0]
  arclength: 48.67246006586383
  newton_iterations: 5
- parameter: 12.14476214216956
  frequency_hz: 12.1447621422
  initial_state: [-0.6957786231542569, -0.9182299490716552, 55.36716628153391, -235.39045332026024]
  metrics:
    stroke_amplitude_deg: 55.92592758234179
    mean_lift_N: 0.03217819379119377
    mean_lift_gf: 3.2812625913225997
    mean_drag_N: 0.02082938050546433
    lift_to_drag: 1.5448464145514178
    lift_coefficient: 1.3233350489722717
    aero_power_W: 0.11932345895173235
    damping_power_W: 0.0024329843552423234
    input_power_W: 0.1217530183136995
    rotation_amplitude_deg: 68.3809569216702
    alpha_midstroke_deg: 24.501202796815864
    flip_phase_deg: -23.018667778840722
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.38395104370893973, 0.0]
    - [0.0018300405753011659, 0.3410972225058742]
    - [0.0018300405753011659, -0.3410972225058742]
    - [4.99196061429576e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8130664213599564e-05}
  stable: true
  collocation_multipliers:
  - [0.38395104370893973, 0.0]
  - [0.0018300405753011659, 0.3410972225058742]
  - [0.0018300405753011659, -0.3410972225058742]
  - [4.99196061429576e-08, 0.0]
  arclength: 48.86264030967591
  newton_iterations: 6
- parameter: 12.14155494382782
  frequency_hz: 12.1415549438
  initial_state: [-0.6971539919530053, -0.8965033454812903, 55.525025329369385, -237.7386018020724]
  metrics:
    stroke_amplitude_deg: 55.99453722985698
    mean_lift_N: 0.03210668805963357
    mean_lift_gf: 3.273971035943321
    mean_drag_N: 0.020737518313639937
    lift_to_drag: 1.5482415771281395
    lift_coefficient: 1.3178565554707835
    aero_power_W: 0.1194377594683769
    damping_power_W: 0.002448629268689464
    input_power_W: 0.12188554617601147
    rotation_amplitude_deg: 68.39990284608842
    alpha_midstroke_deg: 24.523672303822757
    flip_phase_deg: -23.432457980085292
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.27886509069921483, 0.49276710861601714]
    - [-0.27886509069921483, -0.49276710861601714]
    - [0.252306617664321, 0.0]
    - [2.773878978331239e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.912723299263847e-06}
  stable: true
  collocation_multipliers:
  - [-0.27886509069921483, 0.49276710861601714]
  - [-0.27886509069921483, -0.49276710861601714]
  - [0.252306617664321, 0.0]
  - [2.773878978331239e-08, 0.0]
  arclength: 48.95773043158195
  newton_iterations: 6
- parameter: 12.138205888685425
  frequency_hz: 12.1382058887
  initial_state: [-0.6986455609080578, -0.8737775954376535, 55.718695376264215, -240.1048068898398]
  metrics:
    stroke_amplitude_deg: 56.08275669542296
    mean_lift_N: 0.03204991844483338
    mean_lift_gf: 3.2681821462816947
    mean_drag_N: 0.020643786718425455
    lift_to_drag: 1.5525212928220902
    lift_coefficient: 1.3121146810705693
    aero_power_W: 0.11962355395471835
    damping_power_W: 0.0024633682839876785
    input_power_W: 0.12210748865948773
    rotation_amplitude_deg: 68.41549815971929
    alpha_midstroke_deg: 24.520270328894174
    flip_phase_deg: -23.87457647663699
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.007240671488467559, 0.575048468475414]
    - [-0.007240671488467559, -0.575048468475414]
    - [0.29303422348528557, 0.0]
    - [2.4679799391827034e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016842882453383783}
  stable: true
  collocation_multipliers:
  - [-0.007240671488467559, 0.575048468475414]
  - [-0.007240671488467559, -0.575048468475414]
  - [0.29303422348528557, 0.0]
  - [2.4679799391827034e-08, 0.0]
  arclength: 49.05282055348799
  newton_iterations: 5
- parameter: 12.148829550284479
  frequency_hz: 12.1488295503
  initial_state: [-0.697422590123332, -0.8513493233288004, 55.43264892249408, -240.79175876548157]
  metrics:
    stroke_amplitude_deg: 55.81345423845955
    mean_lift_N: 0.0318059872312303
    mean_lift_gf: 3.24330808494545
    mean_drag_N: 0.020530735866531882
    lift_to_drag: 1.5491888570384238
    lift_coefficient: 1.3124258349535027
    aero_power_W: 0.11874344526714738
    damping_power_W: 0.002459215815735307
    input_power_W: 0.12120217264355457
    rotation_amplitude_deg: 68.41065705644722
    alpha_midstroke_deg: 24.54114445485584
    flip_phase_deg: -24.082917274798294
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.15475480117901197, 0.41956705224070423]
    - [0.15475480117901197, -0.41956705224070423]
    - [0.08408487030835796, 0.0]
    - [1.549493332985929e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.029955218313814e-06}
  stable: true
  collocation_multipliers:
  - [0.15475480117901197, 0.41956705224070423]
  - [0.15475480117901197, -0.41956705224070423]
  - [0.08408487030835796, 0.0]
  - [1.549493332985929e-07, 0.0]
  arclength: 49.176437711965846
  newton_iterations: 5
- parameter: 12.164077953428505
  frequency_hz: 12.1640779534
  initial_state: [-0.6954414041084264, -0.8436734635969388, 54.941086787924384, -239.8376280748985]
  metrics:
    stroke_amplitude_deg: 55.45631784090208
    mean_lift_N: 0.031580215197047214
    mean_lift_gf: 3.2202857445761004
    mean_drag_N: 0.02046746813062373
    lift_to_drag: 1.5429468361939906
    lift_coefficient: 1.3166404901489488
    aero_power_W: 0.11754288760903774
    damping_power_W: 0.0024440607249043233
    input_power_W: 0.11997527363391636
    rotation_amplitude_deg: 68.39179006928077
    alpha_midstroke_deg: 24.595736912645847
    flip_phase_deg: -23.94967725396796
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.20667977739107138, 0.37120877953690695]
    - [0.20667977739107138, -0.37120877953690695]
    - [0.07492853714565272, 0.0]
    - [2.087957887628859e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.730921774202347e-05}
  stable: true
  collocation_multipliers:
  - [0.20667977739107138, 0.37120877953690695]
  - [0.20667977739107138, -0.37120877953690695]
  - [0.07492853714565272, 0.0]
  - [2.087957887628859e-07, 0.0]
  arclength: 49.25678886497645
  newton_iterations: 5
- parameter: 12.18520234726526
  frequency_hz: 12.1852023473
  initial_state: [-0.6930770957450301, -0.8335967535678518, 54.273115452908854, -238.54200086964818]
  metrics:
    stroke_amplitude_deg: 54.98803131421588
    mean_lift_N: 0.03128312460251638
    mean_lift_gf: 3.1899909349794657
    mean_drag_N: 0.020377790463807346
    lift_to_drag: 1.5351578306822722
    lift_coefficient: 1.321967754931936
    aero_power_W: 0.11590903968007009
    damping_power_W: 0.002423924250738578
    input_power_W: 0.11832515001999776
    rotation_amplitude_deg: 68.36537968372238
    alpha_midstroke_deg: 24.56990538764087
    flip_phase_deg: -23.750988548292728
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [0.3644969734611745, 0.14182002231912083]
    - [0.3644969734611745, -0.14182002231912083]
    - [0.0050389689581249435, 0.0]
    - [3.943284504138564e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.603761592179605e-05}
  stable: true
  collocation_multipliers:
  - [0.3644969734611745, 0.14182002231912083]
  - [0.3644969734611745, -0.14182002231912083]
  - [0.0050389689581249435, 0.0]
  - [3.943284504138564e-06, 0.0]
  arclength: 49.361245363890234
  newton_iterations: 6
- parameter: 12.2077764038768
  frequency_hz: 12.2077764039
  initial_state: [-0.6907146165890019, -0.8227322563576124, 53.56622499086692, -237.19202254402614]
  metrics:
    stroke_amplitude_deg: 54.50054195353547
    mean_lift_N: 0.03096782088869036
    mean_lift_gf: 3.1578389040794117
    mean_drag_N: 0.020277801542859412
    lift_to_drag: 1.5271784183919737
    lift_coefficient: 1.3272368873787181
    aero_power_W: 0.11417084294646329
    damping_power_W: 0.002403296334896883
    input_power_W: 0.11658275887765063
    rotation_amplitude_deg: 68.33584904741645
    alpha_midstroke_deg: 24.59066535192366
    flip_phase_deg: -23.537154727373217
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.14775648281511805, 0.39441788438095715]
    - [0.14775648281511805, -0.39441788438095715]
    - [0.20370757683053703, 0.0]
    - [9.561177182035206e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.393542898996961e-05}
  stable: true
  collocation_multipliers:
  - [0.14775648281511805, 0.39441788438095715]
  - [0.14775648281511805, -0.39441788438095715]
  - [0.20370757683053703, 0.0]
  - [9.561177182035206e-08, 0.0]
  arclength: 49.46570186280402
  newton_iterations: 9
- parameter: 12.22066387559829
  frequency_hz: 12.2206638756
  initial_state: [-0.6892595228542774, -0.8171102275538679, 53.16162713553258, -236.37100200968587]
  metrics:
    stroke_amplitude_deg: 54.22006010636746
    mean_lift_N: 0.03078688458645539
    mean_lift_gf: 3.1393885359888842
    mean_drag_N: 0.0202225351052419
    lift_to_drag: 1.5224048036625784
    lift_coefficient: 1.3303586172619524
    aero_power_W: 0.11318838010206805
    damping_power_W: 0.0023917693447696306
    input_power_W: 0.11559022428354275
    rotation_amplitude_deg: 68.32185551353646
    alpha_midstroke_deg: 24.536302495785456
    flip_phase_deg: -23.406732163001468
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [0.19930931251137496, 0.3628352443871137]
    - [0.19930931251137496, -0.3628352443871137]
    - [0.11041556566521463, 0.0]
    - [1.8767981068604925e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.715993733477364e-05}
  stable: true
  collocation_multipliers:
  - [0.19930931251137496, 0.3628352443871137]
  - [0.19930931251137496, -0.3628352443871137]
  - [0.11041556566521463, 0.0]
  - [1.8767981068604925e-07, 0.0]
  arclength: 49.52837576215229
  newton_iterations: 5
- parameter: 12.23722793040959
  frequency_hz: 12.2372279304
  initial_state: [-0.6875316735525998, -0.8092121610365748, 52.64694015385604, -235.3824112526951]
  metrics:
    stroke_amplitude_deg: 53.86765185123057
    mean_lift_N: 0.03055380271449489
    mean_lift_gf: 3.115620799609947
    mean_drag_N: 0.02014627160716735
    lift_to_drag: 1.5165983716622233
    lift_coefficient: 1.3339994590986013
    aero_power_W: 0.11192745970671009
    damping_power_W: 0.002377767388647349
    input_power_W: 0.11432380316089188
    rotation_amplitude_deg: 68.30145200572137
    alpha_midstroke_deg: 24.607501154505368
    flip_phase_deg: -23.248026200361178
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.14427361854503934, 0.38811990884540976]
    - [0.14427361854503934, -0.38811990884540976]
    - [0.23731673382809304, 0.0]
    - [9.417046406100232e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016248642033284033}
  stable: true
  collocation_multipliers:
  - [0.14427361854503934, 0.38811990884540976]
  - [0.14427361854503934, -0.38811990884540976]
  - [0.23731673382809304, 0.0]
  - [9.417046406100232e-08, 0.0]
  arclength: 49.60985183130504
  newton_iterations: 5
- parameter: 12.259073554332243
  frequency_hz: 12.2590735543
  initial_state: [-0.6845546997927457, -0.8011881593752797, 51.9437001528718, -233.82241060691334]
  metrics:
    stroke_amplitude_deg: 53.369890814013
    mean_lift_N: 0.03022897065378259
    mean_lift_gf: 3.0824971477296113
    mean_drag_N: 0.02005592700897804
    lift_to_drag: 1.5072337788350838
    lift_coefficient: 1.3397630620474665
    aero_power_W: 0.11025613324405872
    damping_power_W: 0.00235938960353987
    input_power_W: 0.11260141381558582
    rotation_amplitude_deg: 68.2745079041794
    alpha_midstroke_deg: 24.65409509801017
    flip_phase_deg: -23.001218408239104
    flip_duration: 0.191
    floquet_multipliers:
    - [0.19927858722584013, 0.3597392353735335]
    - [0.19927858722584013, -0.3597392353735335]
    - [0.10711407966279325, 0.0]
    - [2.3160470609380118e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012530066483785416}
  stable: true
  collocation_multipliers:
  - [0.19927858722584013, 0.3597392353735335]
  - [0.19927858722584013, -0.3597392353735335]
  - [0.10711407966279325, 0.0]
  - [2.3160470609380118e-07, 0.0]
  arclength: 49.715770721203626
  newton_iterations: 5
- parameter: 12.287794777394529
  frequency_hz: 12.2877947774
  initial_state: [-0.6814590992480609, -0.7870344411476672, 51.05509299039124, -232.1477546358132]
  metrics:
    stroke_amplitude_deg: 52.76166058116486
    mean_lift_N: 0.029811265833567552
    mean_lift_gf: 3.0399031099883804
    mean_drag_N: 0.019915077294256178
    lift_to_drag: 1.4969194140243478
    lift_coefficient: 1.345575831661721
    aero_power_W: 0.10808396204416647
    damping_power_W: 0.0023383987157305952
    input_power_W: 0.11040850295421503
    rotation_amplitude_deg: 68.24147209875353
    alpha_midstroke_deg: 24.5968862310897
    flip_phase_deg: -22.73200361825728
    flip_duration: 0.19675000000000004
    floquet_multipliers:
    - [0.19712640927393188, 0.36067751934780395]
    - [0.19712640927393188, -0.36067751934780395]
    - [0.10678218518807563, 0.0]
    - [2.5935778398045823e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012551393517017123}
  stable: true
  collocation_multipliers:
  - [0.19712640927393188, 0.36067751934780395]
  - [0.19712640927393188, -0.36067751934780395]
  - [0.10678218518807563, 0.0]
  - [2.5935778398045823e-07, 0.0]
  arclength: 49.85346527807178
  newton_iterations: 6
- parameter: 12.315683046869815
  frequency_hz: 12.3156830469
  initial_state: [-0.6785260793424347, -0.7718917655140336, 50.198806153849034, -230.62915623025302]
  metrics:
    stroke_amplitude_deg: 52.17774503437213
    mean_lift_N: 0.029396275283749974
    mean_lift_gf: 2.9975858508002196
    mean_drag_N: 0.019768002776152413
    lift_to_drag: 1.4870634943056995
    lift_coefficient: 1.3505704937939311
    aero_power_W: 0.10597880110098573
    damping_power_W: 0.002320675966106937
    input_power_W: 0.1082832447884664
    rotation_amplitude_deg: 68.21205206265678
    alpha_midstroke_deg: 24.670934522369524
    flip_phase_deg: -22.49315816670612
    flip_duration: 0.20025
    floquet_multipliers:
    - [0.25583628001724157, 0.28017086932714297]
    - [0.25583628001724157, -0.28017086932714297]
    - [0.02099693809611309, 0.0]
    - [1.7561557170030387e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014990572787114225}
  stable: true
  collocation_multipliers:
  - [0.25583628001724157, 0.28017086932714297]
  - [0.25583628001724157, -0.28017086932714297]
  - [0.02099693809611309, 0.0]
  - [1.7561557170030387e-06, 0.0]
  arclength: 49.991159834939936
  newton_iterations: 7
- parameter: 12.33075816812856
  frequency_hz: 12.3307581681
  initial_state: [-0.677313543600474, -0.761760439143011, 49.752096991575485, -229.98157819212736]
  metrics:
    stroke_amplitude_deg: 51.88271955002111
    mean_lift_N: 0.029176212692561813
    mean_lift_gf: 2.9751457115897697
    mean_drag_N: 0.019676709833077566
    lift_to_drag: 1.482779028611536
    lift_coefficient: 1.3524351871467104
    aero_power_W: 0.10484696040950856
    damping_power_W: 0.0023124446409391094
    input_power_W: 0.10716480313879473
    rotation_amplitude_deg: 68.19661752550013
    alpha_midstroke_deg: 24.640410106412517
    flip_phase_deg: -22.396165520475442
    flip_duration: 0.201
    floquet_multipliers:
    - [0.28730583605712845, 0.15615256961914434]
    - [0.28730583605712845, -0.15615256961914434]
    - [0.0017425841434618122, 0.0]
    - [2.8473618346576423e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.037184027738008e-05}
  stable: true
  collocation_multipliers:
  - [0.28730583605712845, 0.15615256961914434]
  - [0.28730583605712845, -0.15615256961914434]
  - [0.0017425841434618122, 0.0]
  - [2.8473618346576423e-05, 0.0]
  arclength: 50.073776569060826
  newton_iterations: 4
- parameter: 12.350730041565013
  frequency_hz: 12.3507300416
  initial_state: [-0.6751675821640255, -0.7486407972334095, 49.13422782304063, -229.01112517812405]
  metrics:
    stroke_amplitude_deg: 51.45867396980981
    mean_lift_N: 0.028855789291562118
    mean_lift_gf: 2.942471617888078
    mean_drag_N: 0.01955740678202527
    lift_to_drag: 1.475440461671164
    lift_coefficient: 1.3553238768797564
    aero_power_W: 0.10331331004015454
    damping_power_W: 0.002303340182852937
    input_power_W: 0.10560551607499234
    rotation_amplitude_deg: 68.17849822488886
    alpha_midstroke_deg: 24.642731611025752
    flip_phase_deg: -22.260364656108894
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.26580785031136334, 0.14399787233668973]
    - [0.26580785031136334, -0.14399787233668973]
    - [-0.00021982915008460967, 0.00013818890203829074]
    - [-0.00021982915008460967, -0.00013818890203829074]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010543150044573459}
  stable: true
  collocation_multipliers:
  - [0.26580785031136334, 0.14399787233668973]
  - [0.26580785031136334, -0.14399787233668973]
  - [-0.00021982915008460967, 0.00013818890203829074]
  - [-0.00021982915008460967, -0.00013818890203829074]
  arclength: 50.18117832341799
  newton_iterations: 6
- parameter: 12.369897491631832
  frequency_hz: 12.3698974916
  initial_state: [-0.6734611390393147, -0.7330980638211784, 48.55378002634597, -228.28329018725165]
  metrics:
    stroke_amplitude_deg: 51.06770297397846
    mean_lift_N: 0.028543613702065235
    mean_lift_gf: 2.9106385668974863
    mean_drag_N: 0.019426886387105963
    lift_to_drag: 1.4692840187200682
    lift_coefficient: 1.3570525877428443
    aero_power_W: 0.10183115413896077
    damping_power_W: 0.0022968220913048387
    input_power_W: 0.10411974528553458
    rotation_amplitude_deg: 68.16089852256293
    alpha_midstroke_deg: 24.652118519919163
    flip_phase_deg: -22.178541980301826
    flip_duration: 0.2005
    floquet_multipliers:
    - [0.24476003350683895, 0.14093581587852236]
    - [0.24476003350683895, -0.14093581587852236]
    - [-0.00020855697204098144, 0.00019580287335927503]
    - [-0.00020855697204098144, -0.00019580287335927503]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.905267832197728e-05}
  stable: true
  collocation_multipliers:
  - [0.24476003350683895, 0.14093581587852236]
  - [0.24476003350683895, -0.14093581587852236]
  - [-0.00020855697204098144, 0.00019580287335927503]
  - [-0.00020855697204098144, -0.00019580287335927503]
  arclength: 50.28858007777515
  newton_iterations: 6
- parameter: 12.38711801927753
  frequency_hz: 12.3871180193
  initial_state: [-0.6721594455054427, -0.7161624060273464, 48.03819788084428, -227.79496188147658]
  metrics:
    stroke_amplitude_deg: 50.72388706733644
    mean_lift_N: 0.02825219258405592
    mean_lift_gf: 2.880921883013661
    mean_drag_N: 0.019294733749421897
    lift_to_drag: 1.46424371286815
    lift_coefficient: 1.3576853270620597
    aero_power_W: 0.10048153096318585
    damping_power_W: 0.002293363575661147
    input_power_W: 0.10277680153169874
    rotation_amplitude_deg: 68.14645216830255
    alpha_midstroke_deg: 24.63548647305944
    flip_phase_deg: -22.154082483560344
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [0.22286365218070525, 0.18580075543398628]
    - [0.22286365218070525, -0.18580075543398628]
    - [-0.00018816064177661665, 0.00022771790014618253]
    - [-0.00018816064177661665, -0.00022771790014618253]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8554701287882927e-05}
  stable: true
  collocation_multipliers:
  - [0.22286365218070525, 0.18580075543398628]
  - [0.22286365218070525, -0.18580075543398628]
  - [-0.00018816064177661665, 0.00022771790014618253]
  - [-0.00018816064177661665, -0.00022771790014618253]
  arclength: 50.395981832132314
  newton_iterations: 6
- parameter: 12.40146822650076
  frequency_hz: 12.4014682265
  initial_state: [-0.6712374239870998, -0.6985268027375403, 47.607065333338916, -227.54418478263207]
  metrics:
    stroke_amplitude_deg: 50.43657014621293
    mean_lift_N: 0.027989540416293188
    mean_lift_gf: 2.8541388156295153
    mean_drag_N: 0.019167870772709105
    lift_to_drag: 1.46023211175569
    lift_coefficient: 1.3572849637506197
    aero_power_W: 0.09932014796549486
    damping_power_W: 0.0022932382154610556
    input_power_W: 0.10162284033080406
    rotation_amplitude_deg: 68.13602732124404
    alpha_midstroke_deg: 24.685647209298352
    flip_phase_deg: -22.189504149672366
    flip_duration: 0.197
    floquet_multipliers:
    - [0.25641818172492503, 0.25656371975418196]
    - [0.25641818172492503, -0.25656371975418196]
    - [0.0001945880091713073, 0.00015036733312935615]
    - [0.0001945880091713073, -0.00015036733312935615]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.303174185413155e-05}
  stable: true
  collocation_multipliers:
  - [0.25641818172492503, 0.25656371975418196]
  - [0.25641818172492503, -0.25656371975418196]
  - [0.0001945880091713073, 0.00015036733312935615]
  - [0.0001945880091713073, -0.00015036733312935615]
  arclength: 50.50338358648948
  newton_iterations: 6
- parameter: 12.412453338635501
  frequency_hz: 12.4124533386
  initial_state: [-0.6705814036548591, -0.6801825356453538, 47.26495913161685, -227.5291361611434]
  metrics:
    stroke_amplitude_deg: 50.20191836076761
    mean_lift_N: 0.0277514370455811
    mean_lift_gf: 2.8298590288815344
    mean_drag_N: 0.019048895699227932
    lift_to_drag: 1.4568528004857464
    lift_coefficient: 1.355945281533428
    aero_power_W: 0.09836348101199913
    damping_power_W: 0.00229713199835464
    input_power_W: 0.10066115037158088
    rotation_amplitude_deg: 68.12973700796664
    alpha_midstroke_deg: 24.7047155643679
    flip_phase_deg: -22.291610990932437
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [0.42100441967123553, 0.09682194021170931]
    - [0.42100441967123553, -0.09682194021170931]
    - [0.034060783727581215, 0.0]
    - [1.313031597720937e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.338317962113326e-06}
  stable: true
  collocation_multipliers:
  - [0.42100441967123553, 0.09682194021170931]
  - [0.42100441967123553, -0.09682194021170931]
  - [0.034060783727581215, 0.0]
  - [1.313031597720937e-06, 0.0]
  arclength: 50.61078534084664
  newton_iterations: 8
- parameter: 12.417286023890727
  frequency_hz: 12.4172860239
  initial_state: [-0.6703532046986815, -0.6684776229861084, 47.10616488526747, -227.65256951097828]
  metrics:
    stroke_amplitude_deg: 50.088582891963135
    mean_lift_N: 0.027620532614977288
    mean_lift_gf: 2.8165104918577994
    mean_drag_N: 0.018980047736767525
    lift_to_drag: 1.4552404186777517
    lift_coefficient: 1.3546083885711462
    aero_power_W: 0.09789415683458827
    damping_power_W: 0.0023016871748559103
    input_power_W: 0.10018141020583694
    rotation_amplitude_deg: 68.13328009901736
    alpha_midstroke_deg: 24.66383128984236
    flip_phase_deg: -22.392295619975727
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [0.6931683289919734, 0.0]
    - [0.13178135413817726, 0.040791751013471954]
    - [0.13178135413817726, -0.040791751013471954]
    - [6.465471233467271e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014407666629547675}
  stable: true
  collocation_multipliers:
  - [0.6931683289919734, 0.0]
  - [0.13178135413817726, 0.040791751013471954]
  - [0.13178135413817726, -0.040791751013471954]
  - [6.465471233467271e-07, 0.0]
  arclength: 50.67522639346094
  newton_iterations: 5
- parameter: 12.42036863778497
  frequency_hz: 12.4203686378
  initial_state: [-0.6703718944682618, -0.6603533288557539, 47.0126565983367, -227.7706793689217]
  metrics:
    stroke_amplitude_deg: 50.025900396558725
    mean_lift_N: 0.027541659181860953
    mean_lift_gf: 2.8084676400056034
    mean_drag_N: 0.01893325469135887
    lift_to_drag: 1.4546711397925132
    lift_coefficient: 1.353455156033964
    aero_power_W: 0.09760062175320122
    damping_power_W: 0.0023044301777329964
    input_power_W: 0.09989484316520764
    rotation_amplitude_deg: 68.13115826119036
    alpha_midstroke_deg: 24.687176560009647
    flip_phase_deg: -22.46846125622486
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [0.5046456441733447, 0.0]
    - [0.11677749776958193, 0.10915993409094238]
    - [0.11677749776958193, -0.10915993409094238]
    - [6.750363105169534e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010219512242187336}
  stable: true
  collocation_multipliers:
  - [0.5046456441733447, 0.0]
  - [0.11677749776958193, 0.10915993409094238]
  - [0.11677749776958193, -0.10915993409094238]
  - [6.750363105169534e-07, 0.0]
  arclength: 50.71711307766023
  newton_iterations: 4
- parameter: 12.423374421973696
  frequency_hz: 12.423374422
  initial_state: [-0.6704660285444319, -0.6495610860104681, 46.91696892016942, -227.9849546758214]
  metrics:
    stroke_amplitude_deg: 49.9589383129956
    mean_lift_N: 0.02744617813169518
    mean_lift_gf: 2.798731282516984
    mean_drag_N: 0.018875168392837375
    lift_to_drag: 1.454089180052575
    lift_coefficient: 1.3517267208130646
    aero_power_W: 0.09728395119787189
    damping_power_W: 0.0023092932117076423
    input_power_W: 0.09957753096757624
    rotation_amplitude_deg: 68.13538680140084
    alpha_midstroke_deg: 24.66748006006142
    flip_phase_deg: -22.587074216736205
    flip_duration: 0.19025
    floquet_multipliers:
    - [0.47709218716922175, 0.0]
    - [0.08927469388248417, 0.1623361982619893]
    - [0.08927469388248417, -0.1623361982619893]
    - [5.798505832303576e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000157801080731887}
  stable: true
  collocation_multipliers:
  - [0.47709218716922175, 0.0]
  - [0.08927469388248417, 0.1623361982619893]
  - [0.08927469388248417, -0.1623361982619893]
  - [5.798505832303576e-07, 0.0]
  arclength: 50.77156576711931
  newton_iterations: 4
- parameter: 12.427513391970672
  frequency_hz: 12.427513392
  initial_state: [-0.6708679081191697, -0.6344855419763005, 46.80107576028031, -228.29889867362624]
  metrics:
    stroke_amplitude_deg: 49.88649513626889
    mean_lift_N: 0.0273301891791607
    mean_lift_gf: 2.78690370097441
    mean_drag_N: 0.018793942207066955
    lift_to_drag: 1.4542020443632055
    lift_coefficient: 1.349027316013756
    aero_power_W: 0.09686951895764198
    damping_power_W: 0.0023147840969556504
    input_power_W: 0.09919101507542263
    rotation_amplitude_deg: 68.13217635234649
    alpha_midstroke_deg: 24.717763472885277
    flip_phase_deg: -22.75689236450529
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.6325636367184526, 0.0]
    - [0.06825138304398048, 0.21151894570056473]
    - [0.06825138304398048, -0.21151894570056473]
    - [3.117527057749366e-07, 0.0]
    stable: true
    periodicity_residual: 0.0008683371051740704
  verification: {status: verified, energy_balance_error: 6.766762916881641e-05}
  stable: true
  collocation_multipliers:
  - [1.5759748420594777, 0.0]
  - [0.08272826503541117, 0.19517911948305225]
  - [0.08272826503541117, -0.19517911948305225]
  - [1.4030155128429848e-07, 0.0]
  arclength: 50.84235426341612
  newton_iterations: 4
- parameter: 12.428769572290078
  frequency_hz: 12.4287695723
  initial_state: [-0.6716301804026217, -0.6131855106725941, 46.753609751273004, -228.96821427530605]
  metrics:
    stroke_amplitude_deg: 49.84569482542076
    mean_lift_N: 0.027199189861719854
    mean_lift_gf: 2.773545488186063
    mean_drag_N: 0.018697052331249974
    lift_to_drag: 1.4547314400066975
    lift_coefficient: 1.3444880875092657
    aero_power_W: 0.09657458726656792
    damping_power_W: 0.0023272110903304424
    input_power_W: 0.09889827088458787
    rotation_amplitude_deg: 68.1428427437731
    alpha_midstroke_deg: 24.660367410929616
    flip_phase_deg: -23.069278825546235
    flip_duration: 0.18575
    floquet_multipliers:
    - [2.8157087032047747, 0.0]
    - [0.08023009657547708, 0.23074877736589494]
    - [0.08023009657547708, -0.23074877736589494]
    - [6.26985824661054e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.566768436842691e-05}
  stable: false
  collocation_multipliers:
  - [2.8157087032047747, 0.0]
  - [0.08023009657547708, 0.23074877736589494]
  - [0.08023009657547708, -0.23074877736589494]
  - [6.26985824661054e-08, 0.0]
  arclength: 50.93437930860196
  newton_iterations: 5
- parameter: 12.428210863276188
  frequency_hz: 12.4282108633
  initial_state: [-0.6732909860096861, -0.582563554165286, 46.77464931676684, -230.00199371803077]
  metrics:
    stroke_amplitude_deg: 49.854439245820465
    mean_lift_N: 0.027059002924108608
    mean_lift_gf: 2.7592503988730717
    mean_drag_N: 0.018566902139191925
    lift_to_drag: 1.457378442631587
    lift_coefficient: 1.3372095299315305
    aero_power_W: 0.09635580077063265
    damping_power_W: 0.002344854071845438
    input_power_W: 0.09870723164774878
    rotation_amplitude_deg: 68.15830103323722
    alpha_midstroke_deg: 24.70296795868314
    flip_phase_deg: -23.55957120204725
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [4.225197004382792, 0.0]
    - [0.09236923496128874, 0.27693456242516157]
    - [0.09236923496128874, -0.27693456242516157]
    - [3.034396103517914e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.662941671957356e-05}
  stable: false
  collocation_multipliers:
  - [4.225197004382792, 0.0]
  - [0.09236923496128874, 0.27693456242516157]
  - [0.09236923496128874, -0.27693456242516157]
  - [3.034396103517914e-08, 0.0]
  arclength: 51.05401186734356
  newton_iterations: 6
- parameter: 12.419853454143079
  frequency_hz: 12.4198534541
  initial_state: [-0.6756287172391442, -0.5496895035838907, 47.01765761447772, -231.43460767159203]
  metrics:
    stroke_amplitude_deg: 49.98850978676887
    mean_lift_N: 0.026982282254994872
    mean_lift_gf: 2.7514270678564925
    mean_drag_N: 0.01845619858049365
    lift_to_drag: 1.4619631522339838
    lift_coefficient: 1.3280607112586091
    aero_power_W: 0.09665602261812306
    damping_power_W: 0.0023691197392108785
    input_power_W: 0.09900611056318606
    rotation_amplitude_deg: 68.18465151958365
    alpha_midstroke_deg: 24.76408513626016
    flip_phase_deg: -24.211138888056265
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [18.90695765744929, 0.0]
    - [0.08576032102813438, 0.2594190460967693]
    - [0.08576032102813438, -0.2594190460967693]
    - [8.306786371148679e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019222848003640734}
  stable: false
  collocation_multipliers:
  - [18.90695765744929, 0.0]
  - [0.08576032102813438, 0.2594190460967693]
  - [0.08576032102813438, -0.2594190460967693]
  - [8.306786371148679e-09, 0.0]
  arclength: 51.17364442608516
  newton_iterations: 6
- parameter: 12.418372494963773
  frequency_hz: 12.418372495
  initial_state: [-0.6769669435485922, -0.5327299584405647, 47.087683761183904, -231.95764702129821]
  metrics:
    stroke_amplitude_deg: 50.04042548342069
    mean_lift_N: 0.02694120212283435
    mean_lift_gf: 2.7472380601769566
    mean_drag_N: 0.018389618710171127
    lift_to_drag: 1.4650223339287303
    lift_coefficient: 1.3236043586949215
    aero_power_W: 0.09667448003093493
    damping_power_W: 0.0023775638053452446
    input_power_W: 0.09906599470180313
    rotation_amplitude_deg: 68.19056608671431
    alpha_midstroke_deg: 24.779914206874892
    flip_phase_deg: -24.506378720578077
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [22.956515541261098, 0.0]
    - [0.10921952978705701, 0.2748949252123496]
    - [0.10921952978705701, -0.2748949252123496]
    - [6.093310871294087e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001408239584627831}
  stable: false
  collocation_multipliers:
  - [22.956515541261098, 0.0]
  - [0.10921952978705701, 0.2748949252123496]
  - [0.10921952978705701, -0.2748949252123496]
  - [6.093310871294087e-09, 0.0]
  arclength: 51.23346070545596
  newton_iterations: 7
- parameter: 12.416068617019192
  frequency_hz: 12.416068617
  initial_state: [-0.6777502527006555, -0.5226748029207754, 47.165572326983025, -232.3184470538642]
  metrics:
    stroke_amplitude_deg: 50.086959271497314
    mean_lift_N: 0.02692496362361391
    mean_lift_gf: 2.745582194084005
    mean_drag_N: 0.01835618330146248
    lift_to_drag: 1.4668062081003916
    lift_coefficient: 1.3208398235023335
    aero_power_W: 0.0967805664582642
    damping_power_W: 0.0023839183671169064
    input_power_W: 0.09917958563862318
    rotation_amplitude_deg: 68.19883105653443
    alpha_midstroke_deg: 24.6959566227348
    flip_phase_deg: -24.704793976156072
    flip_duration: 0.17525000000000002
    floquet_multipliers:
    - [9.689852991802757, 0.0]
    - [0.12201517038554749, 0.2928763875607177]
    - [0.12201517038554749, -0.2928763875607177]
    - [1.2770041805486235e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001522572729542938}
  stable: false
  collocation_multipliers:
  - [9.689852991802757, 0.0]
  - [0.12201517038554749, 0.2928763875607177]
  - [0.12201517038554749, -0.2928763875607177]
  - [1.2770041805486235e-08, 0.0]
  arclength: 51.26935047307844
  newton_iterations: 4
- parameter: 12.412192083761623
  frequency_hz: 12.4121920838
  initial_state: [-0.6785414418973641, -0.5098955474740504, 47.294972969123386, -232.7845783719353]
  metrics:
    stroke_amplitude_deg: 50.150404610072556
    mean_lift_N: 0.02690776041320788
    mean_lift_gf: 2.7438279548273754
    mean_drag_N: 0.01831949621399881
    lift_to_drag: 1.4688046056990565
    lift_coefficient: 1.3174807096793875
    aero_power_W: 0.09699824471076787
    damping_power_W: 0.0023923775826709746
    input_power_W: 0.09939133298392921
    rotation_amplitude_deg: 68.20859732879255
    alpha_midstroke_deg: 24.762046319591356
    flip_phase_deg: -24.982527166244697
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [5.664655694089904, 0.0]
    - [0.1550529441256953, 0.21441512728967063]
    - [0.1550529441256953, -0.21441512728967063]
    - [3.0603448060194704e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.150427195524255e-06}
  stable: false
  collocation_multipliers:
  - [5.664655694089904, 0.0]
  - [0.1550529441256953, 0.21441512728967063]
  - [0.1550529441256953, -0.21441512728967063]
  - [3.0603448060194704e-08, 0.0]
  arclength: 51.31600717098766
  newton_iterations: 4
- parameter: 12.419097186744489
  frequency_hz: 12.4190971867
  initial_state: [-0.6774978953839148, -0.49859140742804636, 47.14660840770223, -232.4034793453694]
  metrics:
    stroke_amplitude_deg: 50.011838655376714
    mean_lift_N: 0.02679426035342884
    mean_lift_gf: 2.73225416971431
    mean_drag_N: 0.018264021224984068
    lift_to_drag: 1.4670515339073262
    lift_coefficient: 1.317736725355312
    aero_power_W: 0.09662247174509951
    damping_power_W: 0.0023895198284467276
    input_power_W: 0.09900674600422818
    rotation_amplitude_deg: 68.20768346617439
    alpha_midstroke_deg: 24.71609518437274
    flip_phase_deg: -25.115082105130178
    flip_duration: 0.175
    floquet_multipliers:
    - [0.2055963561530611, 0.4457714309691933]
    - [0.2055963561530611, -0.4457714309691933]
    - [0.0006530073312095072, 0.0]
    - [8.258157382758883e-05, 0.0]
    stable: true
    periodicity_residual: 0.00023380640608142842
  verification: {status: verified, energy_balance_error: -5.2981938400792415e-05}
  stable: true
  collocation_multipliers:
  - [0.22878869136915872, 0.40186313824475867]
  - [0.22878869136915872, -0.40186313824475867]
  - [0.0010515931719076279, 0.0]
  - [5.89881729816672e-05, 0.0]
  arclength: 51.376660878269654
  newton_iterations: 4
- parameter: 12.438339376151113
  frequency_hz: 12.4383393762
  initial_state: [-0.6742571723499639, -0.49246244547879564, 46.67314934292517, -231.04790609557773]
  metrics:
    stroke_amplitude_deg: 49.64269864606928
    mean_lift_N: 0.026580285179579347
    mean_lift_gf: 2.7104347743194004
    mean_drag_N: 0.01819926033540084
    lift_to_drag: 1.4605145862920539
    lift_coefficient: 1.322624728466126
    aero_power_W: 0.09556640725850922
    damping_power_W: 0.0023728541321420913
    input_power_W: 0.09793843538086097
    rotation_amplitude_deg: 68.18879641178532
    alpha_midstroke_deg: 24.750648511283266
    flip_phase_deg: -25.019235200905996
    flip_duration: 0.1785
    floquet_multipliers:
    - [0.23115121039857062, 0.385747495335426]
    - [0.23115121039857062, -0.385747495335426]
    - [0.02205854259494878, 0.0]
    - [3.03395296985953e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.433969637427375e-06}
  stable: true
  collocation_multipliers:
  - [0.23115121039857062, 0.385747495335426]
  - [0.23115121039857062, -0.385747495335426]
  - [0.02205854259494878, 0.0]
  - [3.03395296985953e-06, 0.0]
  arclength: 51.455510697736244
  newton_iterations: 4
- parameter: 12.466944278688521
  frequency_hz: 12.4669442787
  initial_state: [-0.6694394848910683, -0.48726707142278586, 45.965217696976076, -229.01765619387575]
  metrics:
    stroke_amplitude_deg: 49.10228269639793
    mean_lift_N: 0.026275600428792602
    mean_lift_gf: 2.679365576296962
    mean_drag_N: 0.01811425438909267
    lift_to_drag: 1.4505482734422792
    lift_coefficient: 1.330276192296291
    aero_power_W: 0.09400352790817351
    damping_power_W: 0.0023475216230207582
    input_power_W: 0.09636041720539591
    rotation_amplitude_deg: 68.15525210597077
    alpha_midstroke_deg: 24.78265186296705
    flip_phase_deg: -24.802057997820665
    flip_duration: 0.184
    floquet_multipliers:
    - [0.21680484766946445, 0.405504827538446]
    - [0.21680484766946445, -0.405504827538446]
    - [0.03149430350598513, 0.0]
    - [2.410858808771951e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.721496101116483e-05}
  stable: true
  collocation_multipliers:
  - [0.21680484766946445, 0.405504827538446]
  - [0.21680484766946445, -0.405504827538446]
  - [0.03149430350598513, 0.0]
  - [2.410858808771951e-06, 0.0]
  arclength: 51.55801546304281
  newton_iterations: 4
- parameter: 12.48598011319255
  frequency_hz: 12.4859801132
  initial_state: [-0.666023161892191, -0.48549570185593666, 45.49666939519672, -227.64580594227905]
  metrics:
    stroke_amplitude_deg: 48.73842522620083
    mean_lift_N: 0.026074186455000464
    mean_lift_gf: 2.6588270668373464
    mean_drag_N: 0.018064375477821477
    lift_to_drag: 1.4434037028854403
    lift_coefficient: 1.3357804247805845
    aero_power_W: 0.09299002405558278
    damping_power_W: 0.002330814959528665
    input_power_W: 0.09532113442168716
    rotation_amplitude_deg: 68.13492549866318
    alpha_midstroke_deg: 24.762027766597846
    flip_phase_deg: -24.63279797933623
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [0.27483226226549295, 0.3334013596481141]
    - [0.27483226226549295, -0.3334013596481141]
    - [0.015175984407212286, 0.0]
    - [5.93713998119856e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.099066933136939e-06}
  stable: true
  collocation_multipliers:
  - [0.27483226226549295, 0.3334013596481141]
  - [0.27483226226549295, -0.3334013596481141]
  - [0.015175984407212286, 0.0]
  - [5.93713998119856e-06, 0.0]
  arclength: 51.624643560492075
  newton_iterations: 3
- parameter: 12.51177275614683
  frequency_hz: 12.5117727561
  initial_state: [-0.6619782455858236, -0.48131633675619007, 44.87068422485048, -225.88827077935372]
  metrics:
    stroke_amplitude_deg: 48.27364322935241
    mean_lift_N: 0.02580670431143076
    mean_lift_gf: 2.631551478989335
    mean_drag_N: 0.017983793282563186
    lift_to_drag: 1.4349978286534548
    lift_coefficient: 1.3421073914923394
    aero_power_W: 0.09160541022024923
    damping_power_W: 0.0023095300525287385
    input_power_W: 0.09393181573220108
    rotation_amplitude_deg: 68.10801457297246
    alpha_midstroke_deg: 24.80275059345735
    flip_phase_deg: -24.41900433772033
    flip_duration: 0.19425
    floquet_multipliers:
    - [0.1346398409029479, 0.44171050843088344]
    - [0.1346398409029479, -0.44171050843088344]
    - [0.06999530857144776, 0.0]
    - [1.243690383232967e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017965648051794262}
  stable: true
  collocation_multipliers:
  - [0.1346398409029479, 0.44171050843088344]
  - [0.1346398409029479, -0.44171050843088344]
  - [0.06999530857144776, 0.0]
  - [1.243690383232967e-06, 0.0]
  arclength: 51.71126008717612
  newton_iterations: 5
- parameter: 12.546576990949298
  frequency_hz: 12.5465769909
  initial_state: [-0.6557648208334543, -0.47919516593066475, 44.027422602217854, -223.4376545676669]
  metrics:
    stroke_amplitude_deg: 47.62084563952459
    mean_lift_N: 0.025436423061571976
    mean_lift_gf: 2.5937932996050614
    mean_drag_N: 0.017890574814881426
    lift_to_drag: 1.4217778536894128
    lift_coefficient: 1.3518356409933654
    aero_power_W: 0.08978966162864165
    damping_power_W: 0.0022813114619320753
    input_power_W: 0.0920604946721435
    rotation_amplitude_deg: 68.07219855790379
    alpha_midstroke_deg: 24.803488376892457
    flip_phase_deg: -24.083025877915244
    flip_duration: 0.20575
    floquet_multipliers:
    - [0.16816670352288504, 0.418313537214104]
    - [0.16816670352288504, -0.418313537214104]
    - [0.055485818746613916, 0.0]
    - [1.8442234694850557e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011382100940840601}
  stable: true
  collocation_multipliers:
  - [0.16816670352288504, 0.418313537214104]
  - [0.16816670352288504, -0.418313537214104]
  - [0.055485818746613916, 0.0]
  - [1.8442234694850557e-06, 0.0]
  arclength: 51.82386157186538
  newton_iterations: 8
- parameter: 12.566514871985774
  frequency_hz: 12.566514872
  initial_state: [-0.6526070421878074, -0.47665777466867276, 43.55434474114349, -222.1148472216502]
  metrics:
    stroke_amplitude_deg: 47.268145044221015
    mean_lift_N: 0.02522915242113645
    mean_lift_gf: 2.572657576352419
    mean_drag_N: 0.017828624500039886
    lift_to_drag: 1.4150924778902605
    lift_coefficient: 1.3565893822089456
    aero_power_W: 0.08875253620503645
    damping_power_W: 0.0022663250833445643
    input_power_W: 0.0910110947136837
    rotation_amplitude_deg: 68.0530988911182
    alpha_midstroke_deg: 24.809813819835075
    flip_phase_deg: -23.905235330352156
    flip_duration: 0.21275000000000002
    floquet_multipliers:
    - [0.07917242890796866, 0.4592872001683817]
    - [0.07917242890796866, -0.4592872001683817]
    - [0.10994349618130121, 0.0]
    - [8.39126895417818e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.533657046708898e-05}
  stable: true
  collocation_multipliers:
  - [0.07917242890796866, 0.4592872001683817]
  - [0.07917242890796866, -0.4592872001683817]
  - [0.10994349618130121, 0.0]
  - [8.39126895417818e-07, 0.0]
  arclength: 51.89142246267893
  newton_iterations: 4
- parameter: 12.593086606455806
  frequency_hz: 12.5930866065
  initial_state: [-0.6486355485679509, -0.4722139822485302, 42.928981183987126, -220.41219368960446]
  metrics:
    stroke_amplitude_deg: 46.810378123861476
    mean_lift_N: 0.02495248821168752
    mean_lift_gf: 2.5444456783598395
    mean_drag_N: 0.017737826656715076
    lift_to_drag: 1.4067387563651246
    lift_coefficient: 1.3623156677772454
    aero_power_W: 0.08736653873950552
    damping_power_W: 0.0022475718837473265
    input_power_W: 0.08961998255436199
    rotation_amplitude_deg: 68.02613068824058
    alpha_midstroke_deg: 24.79600092688116
    flip_phase_deg: -23.680164044287483
    flip_duration: 0.22350000000000003
    floquet_multipliers:
    - [0.22414957854281153, 0.35678356344164924]
    - [0.22414957854281153, -0.35678356344164924]
    - [0.028893399116311166, 0.0]
    - [4.620512991596801e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.552033309735959e-05}
  stable: true
  collocation_multipliers:
  - [0.22414957854281153, 0.35678356344164924]
  - [0.22414957854281153, -0.35678356344164924]
  - [0.028893399116311166, 0.0]
  - [4.620512991596801e-06, 0.0]
  arclength: 51.979251620736555
  newton_iterations: 5
- parameter: 12.628497923572167
  frequency_hz: 12.6284979236
  initial_state: [-0.6431117085223782, -0.4671427276660997, 42.102439442735054, -218.15636047990955]
  metrics:
    stroke_amplitude_deg: 46.19616319440114
    mean_lift_N: 0.024578498551185112
    mean_lift_gf: 2.5063093463297976
    mean_drag_N: 0.0176191445574378
    lift_to_drag: 1.3949881886183553
    lift_coefficient: 1.370101406885095
    aero_power_W: 0.08555001120673315
    damping_power_W: 0.002224154286582909
    input_power_W: 0.08777784804524438
    rotation_amplitude_deg: 67.9929147614791
    alpha_midstroke_deg: 24.844762537716846
    flip_phase_deg: -23.369417342402304
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [0.12353817027642178, 0.4324346398535999]
    - [0.12353817027642178, -0.4324346398535999]
    - [0.07738321099868403, 0.0]
    - [1.7399172053266546e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.195308964993374e-05}
  stable: true
  collocation_multipliers:
  - [0.12353817027642178, 0.4324346398535999]
  - [0.12353817027642178, -0.4324346398535999]
  - [0.07738321099868403, 0.0]
  - [1.7399172053266546e-06, 0.0]
  arclength: 52.093429526211466
  newton_iterations: 6
- parameter: 12.663660207257312
  frequency_hz: 12.6636602073
  initial_state: [-0.6378150938220212, -0.46091853830142104, 41.29262045951536, -216.0025023013606]
  metrics:
    stroke_amplitude_deg: 45.5998092061257
    mean_lift_N: 0.02420437391068862
    mean_lift_gf: 2.4681592501709164
    mean_drag_N: 0.01749296516620774
    lift_to_drag: 1.3836633001159648
    lift_coefficient: 1.3770885758463067
    aero_power_W: 0.08375885259426362
    damping_power_W: 0.002203271882783207
    input_power_W: 0.08596670813555982
    rotation_amplitude_deg: 67.95812937615527
    alpha_midstroke_deg: 24.819665717114685
    flip_phase_deg: -23.077985209832285
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.09960942080563193, 0.44584882032316814]
    - [0.09960942080563193, -0.44584882032316814]
    - [0.0866719714212765, 0.0]
    - [1.6082244957226408e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3318995369255755e-05}
  stable: true
  collocation_multipliers:
  - [0.09960942080563193, 0.44584882032316814]
  - [0.09960942080563193, -0.44584882032316814]
  - [0.0866719714212765, 0.0]
  - [1.6082244957226408e-06, 0.0]
  arclength: 52.20760743168638
  newton_iterations: 6
- parameter: 12.6982909579139
  frequency_hz: 12.6982909579
  initial_state: [-0.6326656362146228, -0.45365513682149694, 40.502467261706556, -213.95446379810954]
  metrics:
    stroke_amplitude_deg: 45.019023941783665
    mean_lift_N: 0.023829110295737102
    mean_lift_gf: 2.4298930109402397
    mean_drag_N: 0.01736127704409844
    lift_to_drag: 1.3725436346191624
    lift_coefficient: 1.3833679228340234
    aero_power_W: 0.08200551820505961
    damping_power_W: 0.002185353503838936
    input_power_W: 0.08419043634058948
    rotation_amplitude_deg: 67.92771152624508
    alpha_midstroke_deg: 24.82895032825588
    flip_phase_deg: -22.809717725040358
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [0.09696386005402921, 0.43979882436773954]
    - [0.09696386005402921, -0.43979882436773954]
    - [0.10272301141166972, 0.0]
    - [1.5838974952223876e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.171232363040464e-06}
  stable: true
  collocation_multipliers:
  - [0.09696386005402921, 0.43979882436773954]
  - [0.09696386005402921, -0.43979882436773954]
  - [0.10272301141166972, 0.0]
  - [1.5838974952223876e-06, 0.0]
  arclength: 52.32178533716129
  newton_iterations: 5
- parameter: 12.719341855912626
  frequency_hz: 12.7193418559
  initial_state: [-0.6296423186825398, -0.44815578495904707, 40.02537346687512, -212.75727118128358]
  metrics:
    stroke_amplitude_deg: 44.67172655042294
    mean_lift_N: 0.023597369864922474
    mean_lift_gf: 2.406262063489823
    mean_drag_N: 0.017275711289659133
    lift_to_drag: 1.3659275423899535
    lift_coefficient: 1.3866964848297938
    aero_power_W: 0.08094084710681436
    damping_power_W: 0.0021760498595711237
    input_power_W: 0.08311233996087206
    rotation_amplitude_deg: 67.91263358710444
    alpha_midstroke_deg: 24.868651925605253
    flip_phase_deg: -22.664258462597207
    flip_duration: 0.23775000000000002
    floquet_multipliers:
    - [0.2099837027790739, 0.34378741608026825]
    - [0.2099837027790739, -0.34378741608026825]
    - [0.017807938380141705, 0.0]
    - [1.2201487275065692e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.482946955376788e-05}
  stable: true
  collocation_multipliers:
  - [0.2099837027790739, 0.34378741608026825]
  - [0.2099837027790739, -0.34378741608026825]
  - [0.017807938380141705, 0.0]
  - [1.2201487275065692e-05, 0.0]
  arclength: 52.39600097571998
  newton_iterations: 5
- parameter: 12.745733739924075
  frequency_hz: 12.7457337399
  initial_state: [-0.626001743815246, -0.43996467497038183, 39.43280381174436, -211.31709510273888]
  metrics:
    stroke_amplitude_deg: 44.245057196652915
    mean_lift_N: 0.023305081804964926
    mean_lift_gf: 2.3764569761299654
    mean_drag_N: 0.017160682985159645
    lift_to_drag: 1.3580509485035581
    lift_coefficient: 1.3902855138119172
    aero_power_W: 0.07960578535423694
    damping_power_W: 0.0021658365471113913
    input_power_W: 0.08176991524605332
    rotation_amplitude_deg: 67.89004208355092
    alpha_midstroke_deg: 24.890977387351267
    flip_phase_deg: -22.505217472217645
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [0.1121141341203753, 0.4429644828975279]
    - [0.1121141341203753, -0.4429644828975279]
    - [0.0554065088214711, 0.0]
    - [3.3712939611410795e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0871432847696376e-05}
  stable: true
  collocation_multipliers:
  - [0.1121141341203753, 0.4429644828975279]
  - [0.1121141341203753, -0.4429644828975279]
  - [0.0554065088214711, 0.0]
  - [3.3712939611410795e-06, 0.0]
  arclength: 52.492481305846276
  newton_iterations: 5
- parameter: 12.761583970074454
  frequency_hz: 12.7615839701
  initial_state: [-0.62374328281597, -0.4344978530741664, 39.07495233812804, -210.46584647551356]
  metrics:
    stroke_amplitude_deg: 43.98439746609442
    mean_lift_N: 0.02312186282376861
    mean_lift_gf: 2.3577738395648473
    mean_drag_N: 0.017088921374728734
    lift_to_drag: 1.3530323135526534
    lift_coefficient: 1.3922875271517514
    aero_power_W: 0.0787989202914674
    damping_power_W: 0.0021608571834321726
    input_power_W: 0.08095239583548004
    rotation_amplitude_deg: 67.87549276760237
    alpha_midstroke_deg: 24.923018761487842
    flip_phase_deg: -22.420278187831634
    flip_duration: 0.234
    floquet_multipliers:
    - [0.18518733887547528, 0.3524929611385602]
    - [0.18518733887547528, -0.3524929611385602]
    - [0.01283509901203064, 0.0]
    - [2.0255980181629857e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.118494077101767e-05}
  stable: true
  collocation_multipliers:
  - [0.18518733887547528, 0.3524929611385602]
  - [0.18518733887547528, -0.3524929611385602]
  - [0.01283509901203064, 0.0]
  - [2.0255980181629857e-05, 0.0]
  arclength: 52.55519352042837
  newton_iterations: 5
- parameter: 12.781319662739914
  frequency_hz: 12.7813196627
  initial_state: [-0.6211848989028176, -0.4258331510284366, 38.63102567473579, -209.45970716577216]
  metrics:
    stroke_amplitude_deg: 43.670687809803944
    mean_lift_N: 0.022892010773667884
    mean_lift_gf: 2.334335453357455
    mean_drag_N: 0.016990141023969944
    lift_to_drag: 1.3473702626347535
    lift_coefficient: 1.3940073227525631
    aero_power_W: 0.07778341323213402
    damping_power_W: 0.0021559172382790474
    input_power_W: 0.07993494677692403
    rotation_amplitude_deg: 67.86182503053061
    alpha_midstroke_deg: 24.908626841635925
    flip_phase_deg: -22.344896833837794
    flip_duration: 0.23175
    floquet_multipliers:
    - [0.14638970947151148, 0.40502219580931453]
    - [0.14638970947151148, -0.40502219580931453]
    - [0.024898952553841454, 0.0]
    - [8.964659942982414e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4840763217935354e-05}
  stable: true
  collocation_multipliers:
  - [0.14638970947151148, 0.40502219580931453]
  - [0.14638970947151148, -0.40502219580931453]
  - [0.024898952553841454, 0.0]
  - [8.964659942982414e-06, 0.0]
  arclength: 52.63671939938509
  newton_iterations: 5
- parameter: 12.806625850148706
  frequency_hz: 12.8066258501
  initial_state: [-0.6181419404759614, -0.4120860642038483, 38.06250957982818, -208.23591651342994]
  metrics:
    stroke_amplitude_deg: 43.27788586909521
    mean_lift_N: 0.022590539700995962
    mean_lift_gf: 2.3035939593027144
    mean_drag_N: 0.0168505832792908
    lift_to_drag: 1.340638441208116
    lift_coefficient: 1.395203830423771
    aero_power_W: 0.07646513319002643
    damping_power_W: 0.002151695923484278
    input_power_W: 0.07862589275987242
    rotation_amplitude_deg: 67.84409098030501
    alpha_midstroke_deg: 24.928031615990268
    flip_phase_deg: -22.295088121752425
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.1685251778099005, 0.37858641018191136]
    - [0.1685251778099005, -0.37858641018191136]
    - [0.00604393964083786, 0.0]
    - [4.702380196660827e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011527559234705023}
  stable: true
  collocation_multipliers:
  - [0.1685251778099005, 0.37858641018191136]
  - [0.1685251778099005, -0.37858641018191136]
  - [0.00604393964083786, 0.0]
  - [4.702380196660827e-05, 0.0]
  arclength: 52.742703042028836
  newton_iterations: 7
- parameter: 12.819425846884608
  frequency_hz: 12.8194258469
  initial_state: [-0.6164963741183891, -0.4040253397384035, 37.76958141537692, -207.62767492529505]
  metrics:
    stroke_amplitude_deg: 43.070999996173036
    mean_lift_N: 0.022425458950122767
    mean_lift_gf: 2.2867604074911174
    mean_drag_N: 0.016776251900825975
    lift_to_drag: 1.3367383300329827
    lift_coefficient: 1.395554661804686
    aero_power_W: 0.07579033783011467
    damping_power_W: 0.002151379354959037
    input_power_W: 0.0779428007691783
    rotation_amplitude_deg: 67.837933559129
    alpha_midstroke_deg: 24.951910677886424
    flip_phase_deg: -22.29199978385245
    flip_duration: 0.2265
    floquet_multipliers:
    - [0.17922084974940197, 0.31980235391030776]
    - [0.17922084974940197, -0.31980235391030776]
    - [-0.0003269278907328104, 0.0005215218108288365]
    - [-0.0003269278907328104, -0.0005215218108288365]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3902298787005545e-05}
  stable: true
  collocation_multipliers:
  - [0.17922084974940197, 0.31980235391030776]
  - [0.17922084974940197, -0.31980235391030776]
  - [-0.0003269278907328104, 0.0005215218108288365]
  - [-0.0003269278907328104, -0.0005215218108288365]
  arclength: 52.80629322761508
  newton_iterations: 4
- parameter: 12.834948560986858
  frequency_hz: 12.834948561
  initial_state: [-0.614727813733162, -0.39195630121005787, 37.41212976023674, -206.92660733762548]
  metrics:
    stroke_amplitude_deg: 42.827800499420675
    mean_lift_N: 0.022219916771196425
    mean_lift_gf: 2.2658009382609174
    mean_drag_N: 0.016674847924084486
    lift_to_drag: 1.332540894667043
    lift_coefficient: 1.395131652849397
    aero_power_W: 0.07495115335969536
    damping_power_W: 0.002152241096199068
    input_power_W: 0.07710619013081743
    rotation_amplitude_deg: 67.82847830027326
    alpha_midstroke_deg: 24.92543564213018
    flip_phase_deg: -22.327502747819008
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.18814460461873334, 0.4077862757280031]
    - [0.18814460461873334, -0.4077862757280031]
    - [-0.0003391836943692748, 0.00039865468763698617]
    - [-0.0003391836943692748, -0.00039865468763698617]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.625746413170036e-05}
  stable: true
  collocation_multipliers:
  - [0.18814460461873334, 0.4077862757280031]
  - [0.18814460461873334, -0.4077862757280031]
  - [-0.0003391836943692748, 0.00039865468763698617]
  - [-0.0003391836943692748, -0.00039865468763698617]
  arclength: 52.888960468877194
  newton_iterations: 5
- parameter: 12.853008723524239
  frequency_hz: 12.8530087235
  initial_state: [-0.6127269555547233, -0.3734932024721026, 36.98155405083263, -206.14160328596554]
  metrics:
    stroke_amplitude_deg: 42.53686793528127
    mean_lift_N: 0.021952977389801245
    mean_lift_gf: 2.238580696751821
    mean_drag_N: 0.01653830832666951
    lift_to_drag: 1.3274016275534115
    lift_coefficient: 1.3933665452532304
    aero_power_W: 0.07393103302799359
    damping_power_W: 0.002157100216348895
    input_power_W: 0.07608321135029959
    rotation_amplitude_deg: 67.8218358733957
    alpha_midstroke_deg: 24.937910442881368
    flip_phase_deg: -22.448978257205383
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.2525926590935864, 0.3528948584709854]
    - [0.2525926590935864, -0.3528948584709854]
    - [0.011049694080460342, 0.0]
    - [2.835018854719717e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.469093451152762e-05}
  stable: true
  collocation_multipliers:
  - [0.2525926590935864, 0.3528948584709854]
  - [0.2525926590935864, -0.3528948584709854]
  - [0.011049694080460342, 0.0]
  - [2.835018854719717e-05, 0.0]
  arclength: 52.99642788251795
  newton_iterations: 5
- parameter: 12.871533259374925
  frequency_hz: 12.8715332594
  initial_state: [-0.6112271827239387, -0.34446528105372975, 36.51412574768405, -205.37907556014449]
  metrics:
    stroke_amplitude_deg: 42.24395673516665
    mean_lift_N: 0.021636372067537712
    mean_lift_gf: 2.2062959387290983
    mean_drag_N: 0.016354543647855223
    lift_to_drag: 1.3229578601158438
    lift_coefficient: 1.3883765429498407
    aero_power_W: 0.07279524498588529
    damping_power_W: 0.0021685179955983165
    input_power_W: 0.07495900923042337
    rotation_amplitude_deg: 67.81896369213668
    alpha_midstroke_deg: 24.98003673213958
    flip_phase_deg: -22.750910001354338
    flip_duration: 0.21425
    floquet_multipliers:
    - [0.1174312617376083, 0.2072227202465291]
    - [0.1174312617376083, -0.2072227202465291]
    - [0.1383290444005426, 0.0]
    - [8.60088013979277e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.34180081759176e-05}
  stable: true
  collocation_multipliers:
  - [0.1174312617376083, 0.2072227202465291]
  - [0.1174312617376083, -0.2072227202465291]
  - [0.1383290444005426, 0.0]
  - [8.60088013979277e-06, 0.0]
  arclength: 53.136135520250924
  newton_iterations: 5
- parameter: 12.884273582422656
  frequency_hz: 12.8842735824
  initial_state: [-0.611201632396217, -0.3014989059633827, 36.12157668132013, -204.8099520944069]
  metrics:
    stroke_amplitude_deg: 42.0376112532985
    mean_lift_N: 0.021308861313331318
    mean_lift_gf: 2.1728991361302095
    mean_drag_N: 0.01613211673585163
    lift_to_drag: 1.3208967962632587
    lift_coefficient: 1.3780877703677963
    aero_power_W: 0.07180454511241773
    damping_power_W: 0.002190521517650942
    input_power_W: 0.07399253150624745
    rotation_amplitude_deg: 67.8266034443472
    alpha_midstroke_deg: 24.98775251364378
    flip_phase_deg: -23.36129215870131
    flip_duration: 0.20700000000000002
    floquet_multipliers:
    - [0.32826474681083195, 0.0]
    - [-0.05105189968725682, 0.26749611977948284]
    - [-0.05105189968725682, -0.26749611977948284]
    - [3.17294765571341e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.426188791778639e-05}
  stable: true
  collocation_multipliers:
  - [0.32826474681083195, 0.0]
  - [-0.05105189968725682, 0.26749611977948284]
  - [-0.05105189968725682, -0.26749611977948284]
  - [3.17294765571341e-06, 0.0]
  arclength: 53.317755449303796
  newton_iterations: 8
- parameter: 12.885523117123855
  frequency_hz: 12.8855231171
  initial_state: [-0.611556845503101, -0.2887759250203466, 36.05633297686705, -204.71698025707502]
  metrics:
    stroke_amplitude_deg: 42.01463545651299
    mean_lift_N: 0.021235969418577354
    mean_lift_gf: 2.1654662314426796
    mean_drag_N: 0.016074830369624375
    lift_to_drag: 1.3210695808464437
    lift_coefficient: 1.3746095416395747
    aero_power_W: 0.07163263012059919
    damping_power_W: 0.0021978194107267848
    input_power_W: 0.07382730839516241
    rotation_amplitude_deg: 67.8303555117326
    alpha_midstroke_deg: 25.005399409626484
    flip_phase_deg: -23.56995964932656
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [0.8128176899807, 0.0]
    - [8.090288467457914e-05, 0.28886431953196623]
    - [8.090288467457914e-05, -0.28886431953196623]
    - [1.1650089202187545e-06, 0.0]
    stable: true
    periodicity_residual: 0.0005145527825536123
  verification: {status: verified, energy_balance_error: -4.254707684515505e-05}
  stable: true
  collocation_multipliers:
  - [1.3862874466293498, 0.0]
  - [0.019157966803304737, 0.2627917037446278]
  - [0.019157966803304737, -0.2627917037446278]
  - [8.287779081925603e-07, 0.0]
  arclength: 53.372241428019656
  newton_iterations: 4
- parameter: 12.885542762454746
  frequency_hz: 12.8855427625
  initial_state: [-0.6122525282616844, -0.2714128473534216, 36.00004870452533, -204.6288201254977]
  metrics:
    stroke_amplitude_deg: 42.006586648491606
    mean_lift_N: 0.021150505368717445
    mean_lift_gf: 2.156751323715789
    mean_drag_N: 0.01600316339116033
    lift_to_drag: 1.3216452804825047
    lift_coefficient: 1.3695979596808432
    aero_power_W: 0.0714780998590271
    damping_power_W: 0.002208349164589139
    input_power_W: 0.0736788221935307
    rotation_amplitude_deg: 67.83870248871146
    alpha_midstroke_deg: 25.09278885196009
    flip_phase_deg: -23.873043048386236
    flip_duration: 0.20275
    floquet_multipliers:
    - [1.0458161915141653, 0.0]
    - [-0.006507082128004899, 0.3184412009445269]
    - [-0.006507082128004899, -0.3184412009445269]
    - [7.749523850088275e-07, 0.0]
    stable: false
    periodicity_residual: 0.0019788819727595244
  verification: {status: verified, energy_balance_error: -0.00010351454947952239}
  stable: false
  collocation_multipliers:
  - [0.5285725327105512, 0.0]
  - [-0.07882461567913636, 0.36206565909931626]
  - [-0.07882461567913636, -0.36206565909931626]
  - [1.158849164893704e-06, 0.0]
  arclength: 53.44307320035028
  newton_iterations: 4
- parameter: 12.88472248051245
  frequency_hz: 12.8847224805
  initial_state: [-0.6135046502267802, -0.24806882693429327, 35.944855089758384, -204.4870401153617]
  metrics:
    stroke_amplitude_deg: 42.02058420682402
    mean_lift_N: 0.021053780633326642
    mean_lift_gf: 2.146888145628389
    mean_drag_N: 0.015908441114838145
    lift_to_drag: 1.3234345515909367
    lift_coefficient: 1.3625999067022287
    aero_power_W: 0.07131884698018692
    damping_power_W: 0.002221551098739942
    input_power_W: 0.07354285872868035
    rotation_amplitude_deg: 67.84798722513632
    alpha_midstroke_deg: 25.24227248095887
    flip_phase_deg: -24.28764979131182
    flip_duration: 0.19975
    floquet_multipliers:
    - [-0.2659233949055676, 0.3480712574824463]
    - [-0.2659233949055676, -0.3480712574824463]
    - [0.3137377537590606, 0.0]
    - [1.4142482904386297e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.345871776031811e-05}
  stable: true
  collocation_multipliers:
  - [-0.2659233949055676, 0.3480712574824463]
  - [-0.2659233949055676, -0.3480712574824463]
  - [0.3137377537590606, 0.0]
  - [1.4142482904386297e-06, 0.0]
  arclength: 53.53515450438008
  newton_iterations: 6
- parameter: 12.976803784542255
  frequency_hz: 12.9768037845
  initial_state: [-0.6014026192740337, -0.12888695977523124, 34.399687170881556, -197.56564044436882]
  metrics:
    stroke_amplitude_deg: 40.749432416489725
    mean_lift_N: 0.01998856055031062
    mean_lift_gf: 2.0382659267242755
    mean_drag_N: 0.0153235118871602
    lift_to_drag: 1.3044373050709959
    lift_coefficient: 1.3561742291418923
    aero_power_W: 0.068346384857123
    damping_power_W: 0.0022067965923536206
    input_power_W: 0.07055525144205027
    rotation_amplitude_deg: 67.82744230036508
    alpha_midstroke_deg: 29.555268773634733
    flip_phase_deg: -26.224440776952168
    flip_duration: 0.21075
    floquet_multipliers:
    - [0.057491847637403365, 0.527785982518566]
    - [0.057491847637403365, -0.527785982518566]
    - [0.025621284140936604, 0.0]
    - [2.1153348415649754e-05, 0.0]
    stable: true
    periodicity_residual: 0.000129620168875919
  verification: {status: verified, energy_balance_error: 2.9338603879211165e-05}
  stable: true
  collocation_multipliers:
  - [0.03260934909948082, 0.5351621246275402]
  - [0.03260934909948082, -0.5351621246275402]
  - [0.028574138301362243, 0.0]
  - [1.8765663388377062e-05, 0.0]
  arclength: 53.627235808409885
  newton_iterations: 2
- parameter: 13.033938337916894
  frequency_hz: 13.0339383379
  initial_state: [-0.5916293241796736, -0.13396384174119233, 33.58891751584862, -195.0343322649099]
  metrics:
    stroke_amplitude_deg: 39.97907702494716
    mean_lift_N: 0.019620389881753096
    mean_lift_gf: 2.0007229667371726
    mean_drag_N: 0.01523650044035036
    lift_to_drag: 1.2877228572640613
    lift_coefficient: 1.3708923501110375
    aero_power_W: 0.06669861661930454
    damping_power_W: 0.0021689708781251556
    input_power_W: 0.06886868949026684
    rotation_amplitude_deg: 67.78181035068626
    alpha_midstroke_deg: 30.408596570419707
    flip_phase_deg: -25.86236178672902
    flip_duration: 0.33649999999999997
    floquet_multipliers:
    - [0.028567286984343913, 0.5274267522912852]
    - [0.028567286984343913, -0.5274267522912852]
    - [0.03503000619100949, 0.0]
    - [1.8523708199252804e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6001362089190772e-05}
  stable: true
  collocation_multipliers:
  - [0.028567286984343913, 0.5274267522912852]
  - [0.028567286984343913, -0.5274267522912852]
  - [0.03503000619100949, 0.0]
  - [1.8523708199252804e-05, 0.0]
  arclength: 53.746941503648635
  newton_iterations: 5
- parameter: 13.070282890618216
  frequency_hz: 13.0702828906
  initial_state: [-0.5855005230105728, -0.13778867679392864, 33.08574829351672, -193.47406649482522]
  metrics:
    stroke_amplitude_deg: 39.49869370135645
    mean_lift_N: 0.0193885224027443
    mean_lift_gf: 1.9770790639764142
    mean_drag_N: 0.015181351950724481
    lift_to_drag: 1.2771275223494867
    lift_coefficient: 1.380135869393376
    aero_power_W: 0.06567666052678131
    damping_power_W: 0.002146008687881856
    input_power_W: 0.06781752104225981
    rotation_amplitude_deg: 67.7552782607751
    alpha_midstroke_deg: 30.877631713159808
    flip_phase_deg: -25.615539779192442
    flip_duration: 0.33425
    floquet_multipliers:
    - [0.03995394099144728, 0.5141480146440564]
    - [0.03995394099144728, -0.5141480146440564]
    - [0.03793022772042561, 0.0]
    - [1.8182934266842105e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.591212896364258e-05}
  stable: true
  collocation_multipliers:
  - [0.03995394099144728, 0.5141480146440564]
  - [0.03995394099144728, -0.5141480146440564]
  - [0.03793022772042561, 0.0]
  - [1.8182934266842105e-05, 0.0]
  arclength: 53.82475020555382
  newton_iterations: 4
- parameter: 13.119103018799859
  frequency_hz: 13.1191030188
  initial_state: [-0.5776183727058934, -0.14236559755477918, 32.41790647070727, -191.4239818897415]
  metrics:
    stroke_amplitude_deg: 38.87400547433145
    mean_lift_N: 0.019080165578562663
    mean_lift_gf: 1.945635418676374
    mean_drag_N: 0.015100852878885825
    lift_to_drag: 1.263515758453667
    lift_coefficient: 1.3917711910419692
    aero_power_W: 0.06431079851125109
    damping_power_W: 0.0021166899806499455
    input_power_W: 0.06642258155102071
    rotation_amplitude_deg: 67.71845940135223
    alpha_midstroke_deg: 31.52588198806423
    flip_phase_deg: -25.280436996447985
    flip_duration: 0.33075
    floquet_multipliers:
    - [-0.021070831600677437, 0.5243022593242577]
    - [-0.021070831600677437, -0.5243022593242577]
    - [0.05122401165407313, 0.0]
    - [1.5014601557108104e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.387458851704326e-05}
  stable: true
  collocation_multipliers:
  - [-0.021070831600677437, 0.5243022593242577]
  - [-0.021070831600677437, -0.5243022593242577]
  - [0.05122401165407313, 0.0]
  - [1.5014601557108104e-05, 0.0]
  arclength: 53.925901518030564
  newton_iterations: 4
- parameter: 13.186849111976269
  frequency_hz: 13.186849112
  initial_state: [-0.5671233298364413, -0.1480564122814502, 31.50945454575619, -188.66496192547575]
  metrics:
    stroke_amplitude_deg: 38.03645243524354
    mean_lift_N: 0.01865631392171559
    mean_lift_gf: 1.9024145780379222
    mean_drag_N: 0.014980556446407604
    lift_to_drag: 1.2453685541293391
    lift_coefficient: 1.4068776455995948
    aero_power_W: 0.06244226627495991
    damping_power_W: 0.002079026496742981
    input_power_W: 0.06452109235902541
    rotation_amplitude_deg: 67.66925343900083
    alpha_midstroke_deg: 32.369192775990406
    flip_phase_deg: -24.809614685817813
    flip_duration: 0.32625
    floquet_multipliers:
    - [0.05893490756758385, 0.48884753671643755]
    - [0.05893490756758385, -0.48884753671643755]
    - [0.041466939798919425, 0.0]
    - [2.473010464713494e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.106157539446523e-06}
  stable: true
  collocation_multipliers:
  - [0.05893490756758385, 0.48884753671643755]
  - [0.05893490756758385, -0.48884753671643755]
  - [0.041466939798919425, 0.0]
  - [2.473010464713494e-05, 0.0]
  arclength: 54.05739822425033
  newton_iterations: 5
- parameter: 13.228191769533803
  frequency_hz: 13.2281917695
  initial_state: [-0.5608549774206687, -0.15150729464416401, 30.969468704681034, -187.03496163565868]
  metrics:
    stroke_amplitude_deg: 37.537771474322696
    mean_lift_N: 0.01840039243783515
    mean_lift_gf: 1.876317849401697
    mean_drag_N: 0.01490596409381332
    lift_to_drag: 1.2344315551834841
    lift_coefficient: 1.415799387567849
    aero_power_W: 0.06133170979367936
    damping_power_W: 0.002057783451762543
    input_power_W: 0.06338735304313761
    rotation_amplitude_deg: 67.64112607719517
    alpha_midstroke_deg: 32.858202143350006
    flip_phase_deg: -24.518007889962618
    flip_duration: 0.3235
    floquet_multipliers:
    - [0.16664569646740998, 0.4105090733144051]
    - [0.16664569646740998, -0.4105090733144051]
    - [0.027027725014903855, 0.0]
    - [4.9622519616504636e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.376386931376966e-05}
  stable: true
  collocation_multipliers:
  - [0.16664569646740998, 0.4105090733144051]
  - [0.16664569646740998, -0.4105090733144051]
  - [0.027027725014903855, 0.0]
  - [4.9622519616504636e-05, 0.0]
  arclength: 54.14287108329317
  newton_iterations: 5
- parameter: 13.284256409818633
  frequency_hz: 13.2842564098
  initial_state: [-0.5526868271623979, -0.1551198896145043, 30.2477702934761, -184.87945983641188]
  metrics:
    stroke_amplitude_deg: 36.88210927700087
    mean_lift_N: 0.01805584500868415
    mean_lift_gf: 1.841183789437183
    mean_drag_N: 0.014796892161773129
    lift_to_drag: 1.2202457658865913
    lift_coefficient: 1.427001367835249
    aero_power_W: 0.05983924579273239
    damping_power_W: 0.002031260015023964
    input_power_W: 0.0618710173748348
    rotation_amplitude_deg: 67.60302379988627
    alpha_midstroke_deg: 33.4795880539216
    flip_phase_deg: -24.132517195373183
    flip_duration: 0.31925
    floquet_multipliers:
    - [-0.04663673545412361, 0.5044059614913016]
    - [-0.04663673545412361, -0.5044059614913016]
    - [0.06662721783011413, 0.0]
    - [1.76855143266463e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.268282956242778e-06}
  stable: true
  collocation_multipliers:
  - [-0.04663673545412361, 0.5044059614913016]
  - [-0.04663673545412361, -0.5044059614913016]
  - [0.06662721783011413, 0.0]
  - [1.76855143266463e-05, 0.0]
  arclength: 54.25398580004887
  newton_iterations: 5
- parameter: 13.362701538260307
  frequency_hz: 13.3627015383
  initial_state: [-0.5416282307257555, -0.1589251105095384, 29.265285926036093, -181.9816749559299]
  metrics:
    stroke_amplitude_deg: 35.99354158839259
    mean_lift_N: 0.01757796340502838
    mean_lift_gf: 1.792453427524015
    mean_drag_N: 0.014637609474942278
    lift_to_drag: 1.2008766482750899
    lift_coefficient: 1.4415955333441954
    aero_power_W: 0.05780190293134072
    damping_power_W: 0.0019986150357791752
    input_power_W: 0.05979998253902579
    rotation_amplitude_deg: 67.552557548161
    alpha_midstroke_deg: 34.341570686014705
    flip_phase_deg: -23.60950351875394
    flip_duration: 0.31325000000000003
    floquet_multipliers:
    - [0.02903619760053562, 0.474534814536532]
    - [0.02903619760053562, -0.474534814536532]
    - [0.04389077889222475, 0.0]
    - [3.6983361882840624e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.953649673008515e-06}
  stable: true
  collocation_multipliers:
  - [0.02903619760053562, 0.474534814536532]
  - [0.02903619760053562, -0.474534814536532]
  - [0.04389077889222475, 0.0]
  - [3.6983361882840624e-05, 0.0]
  arclength: 54.39843493183128
  newton_iterations: 6
- parameter: 13.39667922983019
  frequency_hz: 13.3966792298
  initial_state: [-0.5369866256430911, -0.15989991198315556, 28.848444659129747, -180.76928360244457]
  metrics:
    stroke_amplitude_deg: 35.61934160137232
    mean_lift_N: 0.017372182467726975
    mean_lift_gf: 1.7714696117152111
    mean_drag_N: 0.014565379620503317
    lift_to_drag: 1.1927037207648603
    lift_coefficient: 1.4474409686758063
    aero_power_W: 0.05693503324268065
    damping_power_W: 0.0019861921831215066
    input_power_W: 0.058919211569963985
    rotation_amplitude_deg: 67.53137093691362
    alpha_midstroke_deg: 34.69297492572526
    flip_phase_deg: -23.393909556024575
    flip_duration: 0.31075
    floquet_multipliers:
    - [-0.060870580907663854, 0.4960336635829958]
    - [-0.060870580907663854, -0.4960336635829958]
    - [0.06812785751905438, 0.0]
    - [2.2950340344444066e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.417995225173249e-05}
  stable: true
  collocation_multipliers:
  - [-0.060870580907663854, 0.4960336635829958]
  - [-0.060870580907663854, -0.4960336635829958]
  - [0.06812785751905438, 0.0]
  - [2.2950340344444066e-05, 0.0]
  arclength: 54.47065949772249
  newton_iterations: 4
- parameter: 13.442066935453422
  frequency_hz: 13.4420669355
  initial_state: [-0.5309784779288481, -0.1601544613732481, 28.297128154639253, -179.18804773796438]
  metrics:
    stroke_amplitude_deg: 35.13111395133541
    mean_lift_N: 0.017097860650145943
    mean_lift_gf: 1.743496571219116
    mean_drag_N: 0.014462930558045928
    lift_to_drag: 1.1821850752532423
    lift_coefficient: 1.4545826244423512
    aero_power_W: 0.05578162979199157
    damping_power_W: 0.0019712094693141104
    input_power_W: 0.05775332715020409
    rotation_amplitude_deg: 67.50442567912715
    alpha_midstroke_deg: 35.190868588748906
    flip_phase_deg: -23.123841291196293
    flip_duration: 0.30700000000000005
    floquet_multipliers:
    - [0.045273546079000124, 0.4564203143095644]
    - [0.045273546079000124, -0.4564203143095644]
    - [0.03346605061700976, 0.0]
    - [6.0840918673305546e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.447805909853201e-06}
  stable: true
  collocation_multipliers:
  - [0.045273546079000124, 0.4564203143095644]
  - [0.045273546079000124, -0.4564203143095644]
  - [0.03346605061700976, 0.0]
  - [6.0840918673305546e-05, 0.0]
  arclength: 54.564551433381055
  newton_iterations: 5
- parameter: 13.502335085797062
  frequency_hz: 13.5023350858
  initial_state: [-0.5232085567234329, -0.15905181918255132, 27.578265539136112, -177.16433174321412]
  metrics:
    stroke_amplitude_deg: 34.49815262368907
    mean_lift_N: 0.01673378763858306
    mean_lift_gf: 1.7063714559592789
    mean_drag_N: 0.014321974867655567
    lift_to_drag: 1.1683994556068018
    lift_coefficient: 1.4631787416789273
    aero_power_W: 0.05427471548760712
    damping_power_W: 0.0019544343976600417
    input_power_W: 0.0562291398083125
    rotation_amplitude_deg: 67.47018628010687
    alpha_midstroke_deg: 35.828811722523945
    flip_phase_deg: -22.795502559358525
    flip_duration: 0.302
    floquet_multipliers:
    - [-0.037133934408411715, 0.48214624670663864]
    - [-0.037133934408411715, -0.48214624670663864]
    - [0.048220918817889806, 0.0]
    - [4.2639102228824624e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7921232124287834e-07}
  stable: true
  collocation_multipliers:
  - [-0.037133934408411715, 0.48214624670663864]
  - [-0.037133934408411715, -0.48214624670663864]
  - [0.048220918817889806, 0.0]
  - [4.2639102228824624e-05, 0.0]
  arclength: 54.686610949737194
  newton_iterations: 5
- parameter: 13.538472545395374
  frequency_hz: 13.5384725454
  initial_state: [-0.5186489145007483, -0.15749141560246924, 27.153884057679136, -175.9938113123346]
  metrics:
    stroke_amplitude_deg: 34.12602907784995
    mean_lift_N: 0.016514767206528586
    mean_lift_gf: 1.6840375874053408
    mean_drag_N: 0.014234004552130104
    lift_to_drag: 1.1602333795837636
    lift_coefficient: 1.4678246514693702
    aero_power_W: 0.05338362942249713
    damping_power_W: 0.0019462132892174785
    input_power_W: 0.05532677333710529
    rotation_amplitude_deg: 67.45066923863233
    alpha_midstroke_deg: 36.203327401198855
    flip_phase_deg: -22.61903265386653
    flip_duration: 0.29875
    floquet_multipliers:
    - [-0.03760206791858657, 0.4790786378499154]
    - [-0.03760206791858657, -0.4790786378499154]
    - [0.04101371456533929, 0.0]
    - [5.3133523690121495e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.547720252210458e-05}
  stable: true
  collocation_multipliers:
  - [-0.03760206791858657, 0.4790786378499154]
  - [-0.03760206791858657, -0.4790786378499154]
  - [0.04101371456533929, 0.0]
  - [5.3133523690121495e-05, 0.0]
  arclength: 54.765949635368685
  newton_iterations: 5
- parameter: 13.585952686469904
  frequency_hz: 13.5859526865
  initial_state: [-0.5129111853070848, -0.15354108566717917, 26.59805943443792, -174.49765680903928]
  metrics:
    stroke_amplitude_deg: 33.65055200635638
    mean_lift_N: 0.01622569799670759
    mean_lift_gf: 1.6545607314126218
    mean_drag_N: 0.014109178730051335
    lift_to_drag: 1.150010096771136
    lift_coefficient: 1.4728257829992721
    aero_power_W: 0.05220651631977647
    damping_power_W: 0.0019374251737526243
    input_power_W: 0.054145343582708394
    rotation_amplitude_deg: 67.42631983214343
    alpha_midstroke_deg: 36.71317794393036
    flip_phase_deg: -22.425465697750834
    flip_duration: 0.29450000000000004
    floquet_multipliers:
    - [0.04883216294868319, 0.4226930637774801]
    - [0.04883216294868319, -0.4226930637774801]
    - [0.012819810376986603, 0.0]
    - [0.0002491325280841202, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5894917023794946e-05}
  stable: true
  collocation_multipliers:
  - [0.04883216294868319, 0.4226930637774801]
  - [0.04883216294868319, -0.4226930637774801]
  - [0.012819810376986603, 0.0]
  - [0.0002491325280841202, 0.0]
  arclength: 54.86908992668962
  newton_iterations: 5
- parameter: 13.614307954264417
  frequency_hz: 13.6143079543
  initial_state: [-0.5095449485632403, -0.1504050025194999, 26.26917145595708, -173.6311120515878]
  metrics:
    stroke_amplitude_deg: 33.37077318661153
    mean_lift_N: 0.01605154349112714
    mean_lift_gf: 1.636801914122268
    mean_drag_N: 0.014032193676961444
    lift_to_drag: 1.1439083482350403
    lift_coefficient: 1.4753861166675146
    aero_power_W: 0.05150965617029272
    damping_power_W: 0.0019334579965944463
    input_power_W: 0.05344501816828334
    rotation_amplitude_deg: 67.41240702621948
    alpha_midstroke_deg: 36.983799366501685
    flip_phase_deg: -22.328895618198377
    flip_duration: 0.29175
    floquet_multipliers:
    - [0.0005325049408637164, 0.452357107223675]
    - [0.0005325049408637164, -0.452357107223675]
    - [0.022394481240925822, 0.0]
    - [0.00013085059451653372, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.562542331228643e-05}
  stable: true
  collocation_multipliers:
  - [0.0005325049408637164, 0.452357107223675]
  - [0.0005325049408637164, -0.452357107223675]
  - [0.022394481240925822, 0.0]
  - [0.00013085059451653372, 0.0]
  arclength: 54.93613111604822
  newton_iterations: 4
- parameter: 13.651143180081437
  frequency_hz: 13.6511431801
  initial_state: [-0.5052365599259163, -0.14526906658810157, 25.8442891066126, -172.53532220260124]
  metrics:
    stroke_amplitude_deg: 33.01144535199927
    mean_lift_N: 0.015822574966719273
    mean_lift_gf: 1.6134536224622347
    mean_drag_N: 0.013928610995300059
    lift_to_drag: 1.135976514245268
    lift_coefficient: 1.4781639637541708
    aero_power_W: 0.05060950558051572
    damping_power_W: 0.0019299246567208053
    input_power_W: 0.052538900596816776
    rotation_amplitude_deg: 67.39592326524351
    alpha_midstroke_deg: 37.37134715584194
    flip_phase_deg: -22.229805135096576
    flip_duration: 0.28825
    floquet_multipliers:
    - [0.028081881775990677, 0.42069820549447845]
    - [0.028081881775990677, -0.42069820549447845]
    - [0.010806815001583247, 0.0]
    - [0.00033083189835056887, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0080919351769836e-05}
  stable: true
  collocation_multipliers:
  - [0.028081881775990677, 0.42069820549447845]
  - [0.028081881775990677, -0.42069820549447845]
  - [0.010806815001583247, 0.0]
  - [0.00033083189835056887, 0.0]
  arclength: 55.023284662214415
  newton_iterations: 5
- parameter: 13.673434910353107
  frequency_hz: 13.6734349104
  initial_state: [-0.5026808945813444, -0.1414305953585378, 25.58766628589052, -171.88737483250074]
  metrics:
    stroke_amplitude_deg: 32.79680931018405
    mean_lift_N: 0.01568234709146165
    mean_lift_gf: 1.5991543586710701
    mean_drag_N: 0.013863121829873558
    lift_to_drag: 1.1312276761261562
    lift_coefficient: 1.4794666785920314
    aero_power_W: 0.05006468393703897
    damping_power_W: 0.00192867251806327
    input_power_W: 0.05199145451739022
    rotation_amplitude_deg: 67.38628760608015
    alpha_midstroke_deg: 37.61705273891701
    flip_phase_deg: -22.187422706245084
    flip_duration: 0.28575
    floquet_multipliers:
    - [0.013870141490768068, 0.43204124578018455]
    - [0.013870141490768068, -0.43204124578018455]
    - [0.0066005108055976385, 0.0]
    - [0.0005684200746293291, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6581736934987054e-05}
  stable: true
  collocation_multipliers:
  - [0.013870141490768068, 0.43204124578018455]
  - [0.013870141490768068, -0.43204124578018455]
  - [0.0066005108055976385, 0.0]
  - [0.0005684200746293291, 0.0]
  arclength: 55.07993446722244
  newton_iterations: 4
- parameter: 13.701773964680015
  frequency_hz: 13.7017739647
  initial_state: [-0.49953242747913207, -0.1353263601368858, 25.258808170239902, -171.07498654578995]
  metrics:
    stroke_amplitude_deg: 32.528184970299115
    mean_lift_N: 0.015500719867073182
    mean_lift_gf: 1.58063353612836
    mean_drag_N: 0.013774419321888593
    lift_to_drag: 1.1253265567748012
    lift_coefficient: 1.480441256767496
    aero_power_W: 0.04936351979217841
    damping_power_W: 0.0019281606858282609
    input_power_W: 0.05129082707374419
    rotation_amplitude_deg: 67.37330726020659
    alpha_midstroke_deg: 37.94084070030064
    flip_phase_deg: -22.160508088656176
    flip_duration: 0.28250000000000003
    floquet_multipliers:
    - [-0.024464763082503657, 0.46157236316797723]
    - [-0.024464763082503657, -0.46157236316797723]
    - [0.010573030833685196, 0.0]
    - [0.0003303582804136985, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.663853580003974e-05}
  stable: true
  collocation_multipliers:
  - [-0.024464763082503657, 0.46157236316797723]
  - [-0.024464763082503657, -0.46157236316797723]
  - [0.010573030833685196, 0.0]
  - [0.0003303582804136985, 0.0]
  arclength: 55.15357921373287
  newton_iterations: 5
- parameter: 13.738358440095471
  frequency_hz: 13.7383584401
  initial_state: [-0.49556949736888595, -0.1255682348829911, 24.83232117079126, -170.04836171677834]
  metrics:
    stroke_amplitude_deg: 32.18600433220397
    mean_lift_N: 0.015260555131887735
    mean_lift_gf: 1.556143548702945
    mean_drag_N: 0.013653089045961495
    lift_to_drag: 1.1177364390223266
    lift_coefficient: 1.4807409475823379
    aero_power_W: 0.048454363464513886
    damping_power_W: 0.0019295120920189714
    input_power_W: 0.050383334139907435
    rotation_amplitude_deg: 67.36020269872097
    alpha_midstroke_deg: 38.33881440158701
    flip_phase_deg: -22.171526293982
    flip_duration: 0.27825
    floquet_multipliers:
    - [-0.0011767528804629973, 0.43777610643604636]
    - [-0.0011767528804629973, -0.43777610643604636]
    - [-6.789029383881324e-05, 0.002042205040492179]
    - [-6.789029383881324e-05, -0.002042205040492179]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0745946743406487e-05}
  stable: true
  collocation_multipliers:
  - [-0.0011767528804629973, 0.43777610643604636]
  - [-0.0011767528804629973, -0.43777610643604636]
  - [-6.789029383881324e-05, 0.002042205040492179]
  - [-6.789029383881324e-05, -0.002042205040492179]
  arclength: 55.24931738419643
  newton_iterations: 5
- parameter: 13.783976064872176
  frequency_hz: 13.7839760649
  initial_state: [-0.49081608958087075, -0.10931116895953148, 24.291479887923835, -168.7900724888981]
  metrics:
    stroke_amplitude_deg: 31.765995068419798
    mean_lift_N: 0.014946808491110925
    mean_lift_gf: 1.5241502950661974
    mean_drag_N: 0.013486672734910138
    lift_to_drag: 1.1082650839759194
    lift_coefficient: 1.4790644282186978
    aero_power_W: 0.047304493501574243
    damping_power_W: 0.0019351515277424135
    input_power_W: 0.049237097795525174
    rotation_amplitude_deg: 67.34504260495656
    alpha_midstroke_deg: 38.87739968412117
    flip_phase_deg: -22.283904235246666
    flip_duration: 0.2725
    floquet_multipliers:
    - [0.014519472955223364, 0.40225148151779094]
    - [0.014519472955223364, -0.40225148151779094]
    - [-0.0023323779839225724, 0.0004096896451147124]
    - [-0.0023323779839225724, -0.0004096896451147124]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.173403603236978e-05}
  stable: true
  collocation_multipliers:
  - [0.014519472955223364, 0.40225148151779094]
  - [0.014519472955223364, -0.40225148151779094]
  - [-0.0023323779839225724, 0.0004096896451147124]
  - [-0.0023323779839225724, -0.0004096896451147124]
  arclength: 55.373777005799056
  newton_iterations: 7
- parameter: 13.806360678469682
  frequency_hz: 13.8063606785
  initial_state: [-0.4886432602103193, -0.0987983327442316, 24.016675478960327, -168.16475697162184]
  metrics:
    stroke_amplitude_deg: 31.565110488653033
    mean_lift_N: 0.014784714085371704
    mean_lift_gf: 1.5076212657096668
    mean_drag_N: 0.013393895532620142
    lift_to_drag: 1.1038397342553774
    lift_coefficient: 1.4769046039029197
    aero_power_W: 0.04671896053325691
    damping_power_W: 0.0019396737483808647
    input_power_W: 0.048660328843942516
    rotation_amplitude_deg: 67.33894529572021
    alpha_midstroke_deg: 39.14294578695306
    flip_phase_deg: -22.396377921980875
    flip_duration: 0.26925
    floquet_multipliers:
    - [0.018457952795887494, 0.3785313997349085]
    - [0.018457952795887494, -0.3785313997349085]
    - [-0.0009014230928173603, 0.0024748960773492866]
    - [-0.0009014230928173603, -0.0024748960773492866]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.482430852816356e-05}
  stable: true
  collocation_multipliers:
  - [0.018457952795887494, 0.3785313997349085]
  - [0.018457952795887494, -0.3785313997349085]
  - [-0.0009014230928173603, 0.0024748960773492866]
  - [-0.0009014230928173603, -0.0024748960773492866]
  arclength: 55.44845277876063
  newton_iterations: 5
- parameter: 13.819559711757984
  frequency_hz: 13.8195597118
  initial_state: [-0.48737884052822017, -0.09164875572138119, 23.851461416792414, -167.7928630705392]
  metrics:
    stroke_amplitude_deg: 31.44645233701312
    mean_lift_N: 0.014684856007070916
    mean_lift_gf: 1.4974385755656536
    mean_drag_N: 0.013335921593150259
    lift_to_drag: 1.1011504457714802
    lift_coefficient: 1.475198750060341
    aero_power_W: 0.04636984892662738
    damping_power_W: 0.001943250005163898
    input_power_W: 0.04831501963706953
    rotation_amplitude_deg: 67.33543541930474
    alpha_midstroke_deg: 39.32859563506184
    flip_phase_deg: -22.486056794856445
    flip_duration: 0.2675
    floquet_multipliers:
    - [0.015092791575695444, 0.39876944191480673]
    - [0.015092791575695444, -0.39876944191480673]
    - [2.8143526840022866e-06, 0.0025515935979909263]
    - [2.8143526840022866e-06, -0.0025515935979909263]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9753792768426274e-05}
  stable: true
  collocation_multipliers:
  - [0.015092791575695444, 0.39876944191480673]
  - [0.015092791575695444, -0.39876944191480673]
  - [2.8143526840022866e-06, 0.0025515935979909263]
  - [2.8143526840022866e-06, -0.0025515935979909263]
  arclength: 55.496992031185655
  newton_iterations: 4
- parameter: 13.835698361648756
  frequency_hz: 13.8356983616
  initial_state: [-0.48587914473865396, -0.08158563966878145, 23.644055488394766, -167.32772129543568]
  metrics:
    stroke_amplitude_deg: 31.30201108009821
    mean_lift_N: 0.014557254585630678
    mean_lift_gf: 1.4844268517414896
    mean_drag_N: 0.013260334906704528
    lift_to_drag: 1.097804443707558
    lift_coefficient: 1.4724664098215687
    aero_power_W: 0.045934886149157514
    damping_power_W: 0.0019486757608987474
    input_power_W: 0.04788454831007921
    rotation_amplitude_deg: 67.33216390781834
    alpha_midstroke_deg: 39.533580711132984
    flip_phase_deg: -22.62667060196233
    flip_duration: 0.2645
    floquet_multipliers:
    - [0.014887536188222306, 0.3420778813398405]
    - [0.014887536188222306, -0.3420778813398405]
    - [0.017946176697588367, 0.0]
    - [0.0005095549224353595, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.059954740645177e-05}
  stable: true
  collocation_multipliers:
  - [0.014887536188222306, 0.3420778813398405]
  - [0.014887536188222306, -0.3420778813398405]
  - [0.017946176697588367, 0.0]
  - [0.0005095549224353595, 0.0]
  arclength: 55.560093059338186
  newton_iterations: 4
- parameter: 13.854751730903512
  frequency_hz: 13.8547517309
  initial_state: [-0.484201484576838, -0.06721507494462965, 23.388111392039008, -166.75073888662922]
  metrics:
    stroke_amplitude_deg: 31.132694168760995
    mean_lift_N: 0.014396503559568188
    mean_lift_gf: 1.4680348089886137
    mean_drag_N: 0.013161227899172527
    lift_to_drag: 1.0938571742590466
    lift_coefficient: 1.4680427194830874
    aero_power_W: 0.04540304030283113
    damping_power_W: 0.001956851471805138
    input_power_W: 0.047359879080041245
    rotation_amplitude_deg: 67.3301672770604
    alpha_midstroke_deg: 39.8245404049818
    flip_phase_deg: -22.850238082838057
    flip_duration: 0.261
    floquet_multipliers:
    - [0.007690419992579044, 0.34200657506040033]
    - [0.007690419992579044, -0.34200657506040033]
    - [0.03298868677680718, 0.0]
    - [0.000296410820231752, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6804534273105927e-07}
  stable: true
  collocation_multipliers:
  - [0.007690419992579044, 0.34200657506040033]
  - [0.007690419992579044, -0.34200657506040033]
  - [0.03298868677680718, 0.0]
  - [0.000296410820231752, 0.0]
  arclength: 55.64212439593648
  newton_iterations: 9
- parameter: 13.864665278261121
  frequency_hz: 13.8646652783
  initial_state: [-0.483382029522261, -0.058294558988753936, 23.24814665366151, -166.43033482354335]
  metrics:
    stroke_amplitude_deg: 31.045204920464887
    mean_lift_N: 0.014307092193723487
    mean_lift_gf: 1.4589173870509795
    mean_drag_N: 0.01310384771724423
    lift_to_drag: 1.0918237530260542
    lift_coefficient: 1.4650623462641346
    aero_power_W: 0.04511486101415216
    damping_power_W: 0.0019620637590708565
    input_power_W: 0.047077052942998895
    rotation_amplitude_deg: 67.32925323161004
    alpha_midstroke_deg: 39.95611243081729
    flip_phase_deg: -22.99968082018816
    flip_duration: 0.259
    floquet_multipliers:
    - [0.00799811361315108, 0.3275621496112312]
    - [0.00799811361315108, -0.3275621496112312]
    - [0.06755545343360518, 0.0]
    - [0.00016411526022981916, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7225530883660682e-06}
  stable: true
  collocation_multipliers:
  - [0.00799811361315108, 0.3275621496112312]
  - [0.00799811361315108, -0.3275621496112312]
  - [0.06755545343360518, 0.0]
  - [0.00016411526022981916, 0.0]
  arclength: 55.691343197895456
  newton_iterations: 4
- parameter: 13.876300836985221
  frequency_hz: 13.876300837
  initial_state: [-0.48250202664875064, -0.045928359945923085, 23.07403534284545, -166.02183122296609]
  metrics:
    stroke_amplitude_deg: 30.943640261656004
    mean_lift_N: 0.014194488538660111
    mean_lift_gf: 1.4474350097801094
    mean_drag_N: 0.013028745356349344
    lift_to_drag: 1.0894747076887692
    lift_coefficient: 1.4606363321322333
    aero_power_W: 0.044760436334371906
    damping_power_W: 0.001969357831901422
    input_power_W: 0.046730981168480276
    rotation_amplitude_deg: 67.32912582686805
    alpha_midstroke_deg: 40.150398212746055
    flip_phase_deg: -23.217432712535715
    flip_duration: 0.25625
    floquet_multipliers:
    - [-0.016242115752799543, 0.3005497713665514]
    - [-0.016242115752799543, -0.3005497713665514]
    - [0.13021901007419173, 0.0]
    - [0.00010603326706546892, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.540075507228897e-05}
  stable: true
  collocation_multipliers:
  - [-0.016242115752799543, 0.3005497713665514]
  - [-0.016242115752799543, -0.3005497713665514]
  - [0.13021901007419173, 0.0]
  - [0.00010603326706546892, 0.0]
  arclength: 55.755327640442125
  newton_iterations: 4
- parameter: 13.88294973395744
  frequency_hz: 13.882949734
  initial_state: [-0.4820420570995615, -0.03767670108520648, 22.96852026876737, -165.7666857768933]
  metrics:
    stroke_amplitude_deg: 30.885936210711872
    mean_lift_N: 0.014125298150889868
    mean_lift_gf: 1.440379553760955
    mean_drag_N: 0.012981195173047905
    lift_to_drag: 1.0881354114617579
    lift_coefficient: 1.457555672328411
    aero_power_W: 0.04454882389228376
    damping_power_W: 0.0019742924675525356
    input_power_W: 0.046524828494690265
    rotation_amplitude_deg: 67.32866821262193
    alpha_midstroke_deg: 40.26765166504978
    flip_phase_deg: -23.368761964156178
    flip_duration: 0.25475000000000003
    floquet_multipliers:
    - [-0.02781603081406623, 0.2947625914141334]
    - [-0.02781603081406623, -0.2947625914141334]
    - [0.17259348028675575, 0.0]
    - [8.300828147950992e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.680045492618787e-05}
  stable: true
  collocation_multipliers:
  - [-0.02781603081406623, 0.2947625914141334]
  - [-0.02781603081406623, -0.2947625914141334]
  - [0.17259348028675575, 0.0]
  - [8.300828147950992e-05, 0.0]
  arclength: 55.79691752809746
  newton_iterations: 3
- parameter: 13.89054648086451
  frequency_hz: 13.8905464809
  initial_state: [-0.4815561620038025, -0.026466567304345077, 22.83913555618587, -165.44352831861298]
  metrics:
    stroke_amplitude_deg: 30.819178200751825
    mean_lift_N: 0.014037797967960293
    mean_lift_gf: 1.4314570182437727
    mean_drag_N: 0.012920441755169546
    lift_to_drag: 1.086479722130529
    lift_coefficient: 1.4532180611940935
    aero_power_W: 0.04429605827507129
    damping_power_W: 0.001981252490900139
    input_power_W: 0.04627652196963385
    rotation_amplitude_deg: 67.33122937275445
    alpha_midstroke_deg: 40.41920548966361
    flip_phase_deg: -23.58295117140776
    flip_duration: 0.2525
    floquet_multipliers:
    - [-0.07797216480834337, 0.2798467900093156]
    - [-0.07797216480834337, -0.2798467900093156]
    - [0.2566079811371209, 0.0]
    - [6.316198270444966e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7045281365234697e-05}
  stable: true
  collocation_multipliers:
  - [-0.07797216480834337, 0.2798467900093156]
  - [-0.07797216480834337, -0.2798467900093156]
  - [0.2566079811371209, 0.0]
  - [6.316198270444966e-05, 0.0]
  arclength: 55.8509843820494
  newton_iterations: 4
- parameter: 13.898887417335194
  frequency_hz: 13.8988874173
  initial_state: [-0.4811552102798964, -0.011086914554828914, 22.679760156074796, -165.01991798958406]
  metrics:
    stroke_amplitude_deg: 30.747392274811464
    mean_lift_N: 0.01392925886133126
    mean_lift_gf: 1.4203891095665961
    mean_drag_N: 0.012840489436901803
    lift_to_drag: 1.084791894404
    lift_coefficient: 1.4469846669946524
    aero_power_W: 0.04398970087912686
    damping_power_W: 0.0019905979691893826
    input_power_W: 0.045979883421868775
    rotation_amplitude_deg: 67.33315376263315
    alpha_midstroke_deg: 40.596800928914945
    flip_phase_deg: -23.88563155135842
    flip_duration: 0.24950000000000003
    floquet_multipliers:
    - [0.4578087706032218, 0.0]
    - [-0.023659897959827494, 0.2745755119419601]
    - [-0.023659897959827494, -0.2745755119419601]
    - [4.2417814004264625e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.034960868801107e-06}
  stable: true
  collocation_multipliers:
  - [0.4578087706032218, 0.0]
  - [-0.023659897959827494, 0.2745755119419601]
  - [-0.023659897959827494, -0.2745755119419601]
  - [4.2417814004264625e-05, 0.0]
  arclength: 55.921271292186916
  newton_iterations: 5
- parameter: 13.90705239657999
  frequency_hz: 13.9070523966
  initial_state: [-0.48099708197003516, 0.010577858740437901, 22.487374980879643, -164.45373365697318]
  metrics:
    stroke_amplitude_deg: 30.677914111529898
    mean_lift_N: 0.01379449180082316
    mean_lift_gf: 1.4066466939090474
    mean_drag_N: 0.012735885621118234
    lift_to_drag: 1.0831199502883082
    lift_coefficient: 1.4377932495367771
    aero_power_W: 0.04363674068954275
    damping_power_W: 0.0020037701966542933
    input_power_W: 0.04563977665472552
    rotation_amplitude_deg: 67.33834953326028
    alpha_midstroke_deg: 40.81136498307184
    flip_phase_deg: -24.329600606812186
    flip_duration: 0.246
    floquet_multipliers:
    - [0.6303054010483572, 0.0]
    - [-0.08541556520211224, 0.28775376021384513]
    - [-0.08541556520211224, -0.28775376021384513]
    - [2.783648366988766e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6087534281349665e-05}
  stable: true
  collocation_multipliers:
  - [0.6303054010483572, 0.0]
  - [-0.08541556520211224, 0.28775376021384513]
  - [-0.08541556520211224, -0.28775376021384513]
  - [2.783648366988766e-05, 0.0]
  arclength: 56.01264427536569
  newton_iterations: 4
- parameter: 13.913078963328967
  frequency_hz: 13.9130789633
  initial_state: [-0.48143636376711507, 0.04095804865786118, 22.263292755263016, -163.6703235582024]
  metrics:
    stroke_amplitude_deg: 30.630247706233746
    mean_lift_N: 0.013634295480236858
    mean_lift_gf: 1.3903112153729213
    mean_drag_N: 0.012599542508955192
    lift_to_drag: 1.0821262335950856
    lift_coefficient: 1.4242878025482888
    aero_power_W: 0.043254702990691056
    damping_power_W: 0.002021773871885351
    input_power_W: 0.04527890762459071
    rotation_amplitude_deg: 67.34583567986695
    alpha_midstroke_deg: 41.06237489985719
    flip_phase_deg: -24.975442257019125
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [0.7306530435759839, 0.0]
    - [-0.1689187440801786, 0.3256277688237789]
    - [-0.1689187440801786, -0.3256277688237789]
    - [1.7187062447269113e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3684201802288384e-05}
  stable: true
  collocation_multipliers:
  - [0.7306530435759839, 0.0]
  - [-0.1689187440801786, 0.3256277688237789]
  - [-0.1689187440801786, -0.3256277688237789]
  - [1.7187062447269113e-05, 0.0]
  arclength: 56.13142915349809
  newton_iterations: 5
- parameter: 13.912194718499263
  frequency_hz: 13.9121947185
  initial_state: [-0.48309974029932123, 0.08413302526760523, 22.02565342797927, -162.5458922654578]
  metrics:
    stroke_amplitude_deg: 30.64336997369074
    mean_lift_N: 0.013453089194028482
    mean_lift_gf: 1.3718333165789012
    mean_drag_N: 0.012426802729733719
    lift_to_drag: 1.0825865258035487
    lift_coefficient: 1.4043334752934986
    aero_power_W: 0.04292519891473385
    damping_power_W: 0.002047239658465495
    input_power_W: 0.04497204945156462
    rotation_amplitude_deg: 67.36338389518497
    alpha_midstroke_deg: 41.33069536355518
    flip_phase_deg: -25.93846759781156
    flip_duration: 0.23500000000000001
    floquet_multipliers:
    - [1.3454301731989986, 0.0]
    - [-0.17997618869607973, 0.36486517653472916]
    - [-0.17997618869607973, -0.36486517653472916]
    - [8.551797302525249e-06, 0.0]
    stable: false
    periodicity_residual: 6.7780960421596e-05
  verification: {status: verified, energy_balance_error: -8.652521721161381e-06}
  stable: false
  collocation_multipliers:
  - [1.2618110902902373, 0.0]
  - [-0.19026091148947794, 0.37160486559433115]
  - [-0.19026091148947794, -0.37160486559433115]
  - [8.767249466677783e-06, 0.0]
  arclength: 56.28584949507021
  newton_iterations: 6
- parameter: 13.90319812995955
  frequency_hz: 13.90319813
  initial_state: [-0.48584733379403944, 0.12882141305065495, 21.842049972291996, -161.26860385929527]
  metrics:
    stroke_amplitude_deg: 30.732448923416147
    mean_lift_N: 0.01330826659085894
    mean_lift_gf: 1.3570655209331361
    mean_drag_N: 0.012261824537111969
    lift_to_drag: 1.085341463709563
    lift_coefficient: 1.382962176913393
    aero_power_W: 0.042755341386424374
    damping_power_W: 0.002072295391884599
    input_power_W: 0.04482987714216689
    rotation_amplitude_deg: 67.38146725670317
    alpha_midstroke_deg: 41.5255139231627
    flip_phase_deg: -26.967188697695917
    flip_duration: 0.2295
    floquet_multipliers:
    - [1.7821830754320567, 0.0]
    - [-0.22653423398927627, 0.4526764609084814]
    - [-0.22653423398927627, -0.4526764609084814]
    - [4.6154160654094685e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.997479361399399e-05}
  stable: false
  collocation_multipliers:
  - [1.7821830754320567, 0.0]
  - [-0.22653423398927627, 0.4526764609084814]
  - [-0.22653423398927627, -0.4526764609084814]
  - [4.6154160654094685e-06, 0.0]
  arclength: 56.44026983664233
  newton_iterations: 5
- parameter: 13.878826297509962
  frequency_hz: 13.8788262975
  initial_state: [-0.4911858872351993, 0.19231171158637872, 21.672107068316123, -159.20004271040813]
  metrics:
    stroke_amplitude_deg: 30.96610034844343
    mean_lift_N: 0.013161739267248583
    mean_lift_gf: 1.3421238921801617
    mean_drag_N: 0.012048192044296142
    lift_to_drag: 1.09242442508041
    lift_coefficient: 1.351908629006082
    aero_power_W: 0.042781226381414766
    damping_power_W: 0.0021065129759752377
    input_power_W: 0.044890555071397595
    rotation_amplitude_deg: 67.41390894958523
    alpha_midstroke_deg: 41.66495200731473
    flip_phase_deg: -28.481825380054413
    flip_duration: 0.22225000000000003
    floquet_multipliers:
    - [8.292453130993705, 0.0]
    - [-0.1524876308286482, 0.41167354213105173]
    - [-0.1524876308286482, -0.41167354213105173]
    - [1.4788316166202545e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.272397396539919e-05}
  stable: false
  collocation_multipliers:
  - [8.292453130993705, 0.0]
  - [-0.1524876308286482, 0.41167354213105173]
  - [-0.1524876308286482, -0.41167354213105173]
  - [1.4788316166202545e-06, 0.0]
  arclength: 56.64101628068609
  newton_iterations: 7
- parameter: 13.870067226181286
  frequency_hz: 13.8700672262
  initial_state: [-0.49288039259650523, 0.20944770430090645, 21.64490949738874, -158.58727560831656]
  metrics:
    stroke_amplitude_deg: 31.048793436755087
    mean_lift_N: 0.013132898655887314
    mean_lift_gf: 1.3391829682804335
    mean_drag_N: 0.011994958605762355
    lift_to_drag: 1.0948681931739468
    lift_coefficient: 1.3434656781137715
    aero_power_W: 0.04284489195614463
    damping_power_W: 0.0021156652534363813
    input_power_W: 0.04495986750206154
    rotation_amplitude_deg: 67.42348936509931
    alpha_midstroke_deg: 41.68550527821932
    flip_phase_deg: -28.903052632129306
    flip_duration: 0.22025
    floquet_multipliers:
    - [10.66993335091154, 0.0]
    - [-0.14578422034428484, 0.42973553557444755]
    - [-0.14578422034428484, -0.42973553557444755]
    - [1.1112273971296105e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.534051494797453e-05}
  stable: false
  collocation_multipliers:
  - [10.66993335091154, 0.0]
  - [-0.14578422034428484, 0.42973553557444755]
  - [-0.14578422034428484, -0.42973553557444755]
  - [1.1112273971296105e-06, 0.0]
  arclength: 56.70124021389922
  newton_iterations: 4
- parameter: 13.858102298891103
  frequency_hz: 13.8581022989
  initial_state: [-0.49520698461218066, 0.231826886417783, 21.61216584677646, -157.72956111202015]
  metrics:
    stroke_amplitude_deg: 31.164351016250997
    mean_lift_N: 0.013099233805156346
    mean_lift_gf: 1.3357501088706485
    mean_drag_N: 0.011924858690491723
    lift_to_drag: 1.098481260461477
    lift_coefficient: 1.3324004309339563
    aero_power_W: 0.042939463094523886
    damping_power_W: 0.002127118487738082
    input_power_W: 0.045065119269108375
    rotation_amplitude_deg: 67.4349657623698
    alpha_midstroke_deg: 41.69154236250081
    flip_phase_deg: -29.45587165665706
    flip_duration: 0.218
    floquet_multipliers:
    - [13.325491063870677, 0.0]
    - [-0.13904518438732133, 0.45490276431873206]
    - [-0.13904518438732133, -0.45490276431873206]
    - [8.404533814227028e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2448891233604635e-05}
  stable: false
  collocation_multipliers:
  - [13.325491063870677, 0.0]
  - [-0.13904518438732133, 0.45490276431873206]
  - [-0.13904518438732133, -0.45490276431873206]
  - [8.404533814227028e-07, 0.0]
  arclength: 56.779531327076285
  newton_iterations: 4
- parameter: 13.84389811506554
  frequency_hz: 13.8438981151
  initial_state: [-0.49808122535913973, 0.2604842252400491, 21.566177457070204, -156.48044491351658]
  metrics:
    stroke_amplitude_deg: 31.306854122229037
    mean_lift_N: 0.013056050646350256
    mean_lift_gf: 1.3313466521544315
    mean_drag_N: 0.011834232820941867
    lift_to_drag: 1.1032443626802964
    lift_coefficient: 1.3186476016046786
    aero_power_W: 0.0430682454623396
    damping_power_W: 0.0021402471367481463
    input_power_W: 0.045208664040757726
    rotation_amplitude_deg: 67.44976854488098
    alpha_midstroke_deg: 24.56350815033195
    flip_phase_deg: -30.17517236902009
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [2.603414064456844, 0.0]
    - [-0.07341687918788352, 0.5179937490080159]
    - [-0.07341687918788352, -0.5179937490080159]
    - [3.6095498195518745e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7922303968800533e-06}
  stable: false
  collocation_multipliers:
  - [2.603414064456844, 0.0]
  - [-0.07341687918788352, 0.5179937490080159]
  - [-0.07341687918788352, -0.5179937490080159]
  - [3.6095498195518745e-06, 0.0]
  arclength: 56.88130977420647
  newton_iterations: 5
- parameter: 13.913563748473727
  frequency_hz: 13.9135637485
  initial_state: [-0.4895934108360384, 0.2725279165268609, 21.133120894896, -153.7813125598885]
  metrics:
    stroke_amplitude_deg: 30.740970503267363
    mean_lift_N: 0.012802998571380767
    mean_lift_gf: 1.305542521797022
    mean_drag_N: 0.011744432055718672
    lift_to_drag: 1.0901334786254437
    lift_coefficient: 1.3277379095101485
    aero_power_W: 0.042404119984886315
    damping_power_W: 0.002111811196724688
    input_power_W: 0.044515999992999156
    rotation_amplitude_deg: 67.42352298582252
    alpha_midstroke_deg: 24.47297266733037
    flip_phase_deg: -30.605090475113833
    flip_duration: 0.22325
    floquet_multipliers:
    - [-0.18664697170736158, 0.649219590034247]
    - [-0.18664697170736158, -0.649219590034247]
    - [-0.0026329754601688267, 0.0002207701079896826]
    - [-0.0026329754601688267, -0.0002207701079896826]
    stable: true
    periodicity_residual: 3.4520835832263494e-06
  verification: {status: verified, energy_balance_error: 1.54576754791545e-06}
  stable: true
  collocation_multipliers:
  - [-0.1913052312400802, 0.6522829872040328]
  - [-0.1913052312400802, -0.6522829872040328]
  - [-0.0026234317963514065, 0.0002923394067171614]
  - [-0.0026234317963514065, -0.0002923394067171614]
  arclength: 57.01362175547571
  newton_iterations: 4
- parameter: 14.032587214723483
  frequency_hz: 14.0325872147
  initial_state: [-0.4747917808038537, 0.2627040448155332, 20.528674142099405, -151.05752297942945]
  metrics:
    stroke_amplitude_deg: 29.791876265839367
    mean_lift_N: 0.012459491263677359
    mean_lift_gf: 1.2705145247028657
    mean_drag_N: 0.011684009400502088
    lift_to_drag: 1.0663712118497566
    lift_coefficient: 1.3525136901759585
    aero_power_W: 0.041261632468949094
    damping_power_W: 0.002058458036792794
    input_power_W: 0.04332025453621281
    rotation_amplitude_deg: 67.36894254662312
    alpha_midstroke_deg: 24.451542619226778
    flip_phase_deg: -30.504333822549754
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [-0.21896799852534082, 0.6238903117613941]
    - [-0.21896799852534082, -0.6238903117613941]
    - [-0.0019299677429106296, 0.0023094202312451823]
    - [-0.0019299677429106296, -0.0023094202312451823]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.786461383491099e-06}
  stable: true
  collocation_multipliers:
  - [-0.21896799852534082, 0.6238903117613941]
  - [-0.21896799852534082, -0.6238903117613941]
  - [-0.0019299677429106296, 0.0023094202312451823]
  - [-0.0019299677429106296, -0.0023094202312451823]
  arclength: 57.18562733112572
  newton_iterations: 3
- parameter: 14.20202302804395
  frequency_hz: 14.202023028
  initial_state: [-0.45498583691453104, 0.24315304718010888, 19.713980331680133, -147.60735522054864]
  metrics:
    stroke_amplitude_deg: 28.520810867833376
    mean_lift_N: 0.011990983804629879
    mean_lift_gf: 1.222740059513685
    mean_drag_N: 0.011596185505259864
    lift_to_drag: 1.0340455315406036
    lift_coefficient: 1.386574551849016
    aero_power_W: 0.039667404263141096
    damping_power_W: 0.001985621307695956
    input_power_W: 0.041652626730702434
    rotation_amplitude_deg: 67.29364826575119
    alpha_midstroke_deg: 24.580790059244972
    flip_phase_deg: -30.139744220515183
    flip_duration: 0.47150000000000003
    floquet_multipliers:
    - [-0.2315252148211717, 0.5851229578589312]
    - [-0.2315252148211717, -0.5851229578589312]
    - [0.0020997748195844884, 0.0030216291417104234]
    - [0.0020997748195844884, -0.0030216291417104234]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.575389739424218e-06}
  stable: true
  collocation_multipliers:
  - [-0.2315252148211717, 0.5851229578589312]
  - [-0.2315252148211717, -0.5851229578589312]
  - [0.0020997748195844884, 0.0030216291417104234]
  - [0.0020997748195844884, -0.0030216291417104234]
  arclength: 57.40923457947074
  newton_iterations: 4
- parameter: 14.439709801773713
  frequency_hz: 14.4397098018
  initial_state: [-0.42950847679272597, 0.21115540136553057, 18.64277271711865, -143.28675216199426]
  metrics:
    stroke_amplitude_deg: 26.881212988513713
    mean_lift_N: 0.011368616383600708
    mean_lift_gf: 1.1592762445484144
    mean_drag_N: 0.011458710123122592
    lift_to_drag: 0.9921375321869708
    lift_coefficient: 1.4315467291334958
    aero_power_W: 0.03751677864794082
    damping_power_W: 0.0018918955841522099
    input_power_W: 0.039408506391864065
    rotation_amplitude_deg: 67.1912984250323
    alpha_midstroke_deg: 24.513969408766854
    flip_phase_deg: -29.363119063184527
    flip_duration: 0.47000000000000003
    floquet_multipliers:
    - [-0.20685961700592587, 0.5417804452449944]
    - [-0.20685961700592587, -0.5417804452449944]
    - [0.02642602175302732, 0.0]
    - [0.0008626159490269389, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.2589847809942994e-06}
  stable: true
  collocation_multipliers:
  - [-0.20685961700592587, 0.5417804452449944]
  - [-0.20685961700592587, -0.5417804452449944]
  - [0.02642602175302732, 0.0]
  - [0.0008626159490269389, 0.0]
  arclength: 57.699924002319264
  newton_iterations: 4
- parameter: 14.7680321807632
  frequency_hz: 14.7680321808
  initial_state: [-0.3981587614935341, 0.1655591111447211, 17.28639216412516, -137.9922922730339]
  metrics:
    stroke_amplitude_deg: 24.85712057243792
    mean_lift_N: 0.010578200246908795
    mean_lift_gf: 1.078676229590002
    mean_drag_N: 0.011243873142721324
    lift_to_drag: 0.940796833318646
    lift_coefficient: 1.4892837720378196
    aero_power_W: 0.0347538797001615
    damping_power_W: 0.0017811598005551673
    input_power_W: 0.036534658111310896
    rotation_amplitude_deg: 67.06076753324946
    alpha_midstroke_deg: 24.552107268707914
    flip_phase_deg: -28.009093950810374
    flip_duration: 0.4675
    floquet_multipliers:
    - [-0.2707486252412754, 0.5000259075424676]
    - [-0.2707486252412754, -0.5000259075424676]
    - [0.04387268397026224, 0.0]
    - [0.0007919587811088591, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.043911248900562e-05}
  stable: true
  collocation_multipliers:
  - [-0.2707486252412754, 0.5000259075424676]
  - [-0.2707486252412754, -0.5000259075424676]
  - [0.04387268397026224, 0.0]
  - [0.0007919587811088591, 0.0]
  arclength: 58.07782025202234
  newton_iterations: 5
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37835579995623386, 0.135447631502243, 16.405794061311795, -134.6031906998058]
  metrics:
    stroke_amplitude_deg: 23.574878584699267
    mean_lift_N: 0.010068143926912507
    mean_lift_gf: 1.026664959686795
    mean_drag_N: 0.011078595798195897
    lift_to_drag: 0.9087924237250412
    lift_coefficient: 1.5274976082679197
    aero_power_W: 0.03295399180089254
    damping_power_W: 0.0017164246781468887
    input_power_W: 0.03466980218820677
    rotation_amplitude_deg: 66.97523110702478
    alpha_midstroke_deg: 24.564691222084747
    flip_phase_deg: -26.96738958600656
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.3073559803461713, 0.47208007114307277]
    - [-0.3073559803461713, -0.47208007114307277]
    - [0.05391178075028073, 0.0]
    - [0.0008320859390295809, 0.0]
    stable: true
    periodicity_residual: 4.439324571839521e-05
  verification: {status: verified, energy_balance_error: -1.7718325282807792e-05}
  stable: true
  collocation_multipliers:
  - [-0.35168979337827777, 0.46240955438299425]
  - [-0.35168979337827777, -0.46240955438299425]
  - [0.05035915858654785, 0.0]
  - [0.0008318366632637923, 0.0]
  arclength: 58.35246461402726
  newton_iterations: 4
