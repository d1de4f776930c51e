format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 538 points (523 unverified, 15 verified),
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
    solve_time_s: 1.2653904990002047
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 1.9941882900020573
  continuation: {corrector: Newton (condensed collocation), time_s: 73.14301101200545, jacobian_evaluations: 3453,
    rejected_steps: 123, folds_stepped_over: 4, points: 538, continuation_time_s: 73.14307255899621, start_time_s: 2.349567951001518,
    start: harmonic balance + CVODES cycles, verification_time_s: 78.53890329300339, total_time_s: 154.0315438030011}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 1.6287598019989673
  wall_time_s: 155.67196314299508
  date: '2026-12-16T13:27:26Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 538
  special_points:
  - kind: fold
    parameter: 11.121928027620525
    frequency_hz: 11.1219280276
    between_points: [402, 403]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 80.18018757763505
    mean_lift_gf: 5.576217048025806
    aero_power_W: 0.23315553907375022
    collocation_multipliers:
    - [0.999999999668294, 0.0]
    - [0.12514762005309166, 0.0]
    - [0.06672169884063939, 0.0]
    - [3.064616827157706e-10, 0.0]
    floquet_multipliers:
    - [0.4796237751467844, 0.0]
    - [0.09333848458350948, 0.02495367177038057]
    - [0.09333848458350948, -0.02495367177038057]
    - [6.399151277143743e-10, 0.0]
    periodicity_residual: 0.0033745714818941936
  - kind: fold
    parameter: 11.45746055391187
    frequency_hz: 11.4574605539
    between_points: [409, 410]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.99271430211947
    mean_lift_gf: 4.906470272373359
    aero_power_W: 0.19826713174230146
    collocation_multipliers:
    - [0.999999999975187, 0.0]
    - [0.15348598848494088, 0.11713708336516833]
    - [0.15348598848494088, -0.11713708336516833]
    - [5.835320878419852e-10, 0.0]
    floquet_multipliers:
    - [0.6990799861006455, 0.0]
    - [0.15298231042492336, 0.13012472753103324]
    - [0.15298231042492336, -0.13012472753103324]
    - [7.609993139395203e-10, 0.0]
    periodicity_residual: 0.0038937741273525925
  - kind: fold
    parameter: 11.45716575729187
    frequency_hz: 11.4571657573
    between_points: [410, 411]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.95775145808146
    mean_lift_gf: 4.88615654181166
    aero_power_W: 0.19803155592421942
    collocation_multipliers:
    - [1.000000000008304, 0.0]
    - [0.19322139019901374, 0.0]
    - [0.1276092925787866, 0.0]
    - [9.576447627266542e-10, 0.0]
    floquet_multipliers:
    - [0.5367798170581788, 0.0]
    - [0.16234886984890598, 0.025646454179645246]
    - [0.16234886984890598, -0.025646454179645246]
    - [1.5867004778396513e-09, 0.0]
    periodicity_residual: 0.005059081394886188
  - kind: fold
    parameter: 11.608008079692027
    frequency_hz: 11.6080080797
    between_points: [417, 418]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30872751895554
    mean_lift_gf: 4.5524443118165285
    aero_power_W: 0.1800151365411623
    collocation_multipliers:
    - [1.0304717410847122, 0.0]
    - [0.14039358080801975, 0.12753827123702619]
    - [0.14039358080801975, -0.12753827123702619]
    - [1.5776238619018574e-09, 0.0]
    floquet_multipliers:
    - [0.6930892182516608, 0.0]
    - [0.13554582571862264, 0.14376853252262373]
    - [0.13554582571862264, -0.14376853252262373]
    - [2.1411240203797543e-09, 0.0]
    periodicity_residual: 0.006341540927733559
  - kind: fold
    parameter: 11.607338182443785
    frequency_hz: 11.6073381824
    between_points: [418, 419]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.3007005681016
    mean_lift_gf: 4.543759532744747
    aero_power_W: 0.17993436555147663
    collocation_multipliers:
    - [1.0000000000072402, 0.0]
    - [0.16733010206599147, 0.1620162478938092]
    - [0.16733010206599147, -0.1620162478938092]
    - [1.1162924662090845e-09, 0.0]
    floquet_multipliers:
    - [0.9930859384545467, 0.0]
    - [0.18175125305532613, 0.16485080734940952]
    - [0.18175125305532613, -0.16485080734940952]
    - [9.964794425140317e-10, 0.0]
    periodicity_residual: 0.002607854269537504
  - kind: fold
    parameter: 11.758890233850988
    frequency_hz: 11.7588902339
    between_points: [431, 432]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.47755237890318
    mean_lift_gf: 4.19225683959132
    aero_power_W: 0.16166484383563795
    collocation_multipliers:
    - [0.999999999984059, 0.0]
    - [0.1120720444058575, 0.0709069250954821]
    - [0.1120720444058575, -0.0709069250954821]
    - [8.938598499800407e-09, 0.0]
    floquet_multipliers:
    - [0.5044520964897872, 0.0]
    - [0.10032588297441586, 0.046473066223209444]
    - [0.10032588297441586, -0.046473066223209444]
    - [2.5346053565411967e-08, 0.0]
    periodicity_residual: 0.0023953948204350475
  - kind: fold
    parameter: 11.75844989419957
    frequency_hz: 11.7584498942
    between_points: [432, 433]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.45893988266901
    mean_lift_gf: 4.188664158260584
    aero_power_W: 0.16160365669633156
    collocation_multipliers:
    - [0.9999999997163085, 0.0]
    - [0.10866112371634491, 0.08183006600371376]
    - [0.10866112371634491, -0.08183006600371376]
    - [8.611238723575961e-09, 0.0]
    floquet_multipliers:
    - [0.5319457235139082, 0.0]
    - [0.10095401457947611, 0.07642844789731028]
    - [0.10095401457947611, -0.07642844789731028]
    - [1.8454683701289292e-08, 0.0]
    periodicity_residual: 0.0067669764801576125
  - kind: fold
    parameter: 11.937293641259377
    frequency_hz: 11.9372936413
    between_points: [446, 447]
    located: false
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 60.952347135912866
    mean_lift_gf: 3.754186030530471
    aero_power_W: 0.1407690506171456
    collocation_multipliers:
    - [1.4576040391357499, 0.0]
    - [0.12729884539536548, 0.17822276234691353]
    - [0.12729884539536548, -0.17822276234691353]
    - [7.777297914311098e-09, 0.0]
    floquet_multipliers:
    - [0.45985246355590614, 0.0]
    - [0.09021261591307361, 0.21168065947063586]
    - [0.09021261591307361, -0.21168065947063586]
    - [2.226011959630949e-08, 0.0]
    periodicity_residual: 0.049647925969172384
  - kind: fold
    parameter: 12.429563679414803
    frequency_hz: 12.4295636794
    between_points: [465, 466]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.83288092290277
    mean_lift_gf: 2.767332716050683
    aero_power_W: 0.09642608623836796
    collocation_multipliers:
    - [1.000000041834355, 0.0]
    - [0.067708266567073, 0.3056692288193221]
    - [0.067708266567073, -0.3056692288193221]
    - [1.0866784282169975e-07, 0.0]
    floquet_multipliers:
    - [1.1511486051804785, 0.0]
    - [0.06913282152061617, 0.2934133934037631]
    - [0.06913282152061617, -0.2934133934037631]
    - [1.0129974860048308e-07, 0.0]
    periodicity_residual: 0.0024235927017757977
  - kind: fold
    parameter: 12.41757783315008
    frequency_hz: 12.4175778332
    between_points: [468, 469]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 50.03881352669387
    mean_lift_gf: 2.7491662823835896
    aero_power_W: 0.09674401366206764
    collocation_multipliers:
    - [0.9999999999704281, 0.0]
    - [0.21327098034753844, 0.5904269084943485]
    - [0.21327098034753844, -0.5904269084943485]
    - [3.0266830167404006e-08, 0.0]
    floquet_multipliers:
    - [4.657476185231918, 0.0]
    - [0.13807078354247004, 0.34160815734495903]
    - [0.13807078354247004, -0.34160815734495903]
    - [1.8254207645084794e-08, 0.0]
    periodicity_residual: 0.013241029199114051
  - kind: fold
    parameter: 12.41757783315008
    frequency_hz: 12.4175778332
    between_points: [468, 469]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.03881352669387
    mean_lift_gf: 2.7491662823835896
    aero_power_W: 0.09674401366206764
    collocation_multipliers:
    - [0.9999999999704281, 0.0]
    - [0.21327098034753844, 0.5904269084943485]
    - [0.21327098034753844, -0.5904269084943485]
    - [3.0266830167404006e-08, 0.0]
    floquet_multipliers:
    - [4.657476185231918, 0.0]
    - [0.13807078354247004, 0.34160815734495903]
    - [0.13807078354247004, -0.34160815734495903]
    - [1.8254207645084794e-08, 0.0]
    periodicity_residual: 0.013241029199114051
  - kind: fold
    parameter: 12.876676166871126
    frequency_hz: 12.8766761669
    between_points: [487, 488]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.167133576734884
    mean_lift_gf: 2.196151180973823
    aero_power_W: 0.07245242768592025
    collocation_multipliers:
    - [0.9999999999994991, 0.0]
    - [0.08402174155109515, 0.16245418802400186]
    - [0.08402174155109515, -0.16245418802400186]
    - [2.074625278289267e-06, 0.0]
    floquet_multipliers:
    - [0.33409124571107646, 0.0]
    - [0.08099998289704398, 0.20375181666007441]
    - [0.08099998289704398, -0.20375181666007441]
    - [4.322302308976521e-06, 0.0]
    periodicity_residual: 0.0002867414697091193
  - kind: fold
    parameter: 13.913707787095337
    frequency_hz: 13.9137077871
    between_points: [520, 521]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.62561112188859
    mean_lift_gf: 1.3835486430362427
    aero_power_W: 0.04312511922985386
    collocation_multipliers:
    - [1.0000000008790597, 0.0]
    - [-0.15770759073783944, 0.3313017156380018]
    - [-0.15770759073783944, -0.3313017156380018]
    - [1.3125290005741066e-05, 0.0]
    floquet_multipliers:
    - [0.9616261479125545, 0.0]
    - [-0.16315386052035447, 0.33490509008084435]
    - [-0.16315386052035447, -0.33490509008084435]
    - [1.3289379539168342e-05, 0.0]
    periodicity_residual: 2.6471409611490594e-05
  - kind: fold
    parameter: 13.84321001032198
    frequency_hz: 13.8432100103
    between_points: [528, 529]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.315069289198274
    mean_lift_gf: 1.3306071611180053
    aero_power_W: 0.04307813997005692
    collocation_multipliers:
    - [1.0000000230288486, 0.0]
    - [-0.05789159794568289, 0.5885952132010884]
    - [-0.05789159794568289, -0.5885952132010884]
    - [7.401216700713417e-06, 0.0]
    floquet_multipliers:
    - [1.35919725259025, 0.0]
    - [-0.026972126137395226, 0.5308968960716648]
    - [-0.026972126137395226, -0.5308968960716648]
    - [6.902148776386876e-06, 0.0]
    periodicity_residual: 0.00027637532387906564
  peaks:
    stroke_amplitude: {value_deg: 92.25653649429496, parameter: 9.772484426751506, frequency_hz: 9.772484426754074,
      stable: true}
    mean_lift: {value_gf: 6.12909552733934, parameter: 10.436660996758265, frequency_hz: 10.436660996714805,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875938902753082, -0.08909991220404816, 3.002404883281003, 41.98580389822588]
  metrics:
    stroke_amplitude_deg: 39.76521614302141
    mean_lift_N: 0.0038173266110237344
    mean_lift_gf: 0.38925898354929916
    mean_drag_N: 0.004832713876463457
    lift_to_drag: 0.7898929480628025
    lift_coefficient: 1.8319988112955572
    aero_power_W: 0.008048822211391561
    damping_power_W: 0.00010806695224299332
    input_power_W: 0.00815688916365314
    rotation_amplitude_deg: 47.342188815449305
    alpha_midstroke_deg: 43.96774184616592
    flip_phase_deg: 4.057246133809195
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.2657436641191859, 0.0]
    - [0.1580472166602222, 0.0]
    - [8.70991343747803e-05, 0.00010301420619363813]
    - [8.70991343747803e-05, -0.00010301420619363813]
    stable: true
    periodicity_residual: 5.194435849083808e-08
  verification: {status: verified, energy_balance_error: 2.2785286125608357e-12}
  stable: true
  collocation_multipliers:
  - [0.2657695765910181, 0.0]
  - [0.15804856579195464, 0.0]
  - [8.708652594828528e-05, 0.00010303135251940399]
  - [8.708652594828528e-05, -0.00010303135251940399]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.0434398673998215
  frequency_hz: 5.0434398674
  initial_state: [0.6915391608177375, -0.10310854049899407, 3.110924589320952, 42.61825467267078]
  metrics:
    stroke_amplitude_deg: 40.00653974746099
    mean_lift_N: 0.003939477491591213
    mean_lift_gf: 0.401714906883718
    mean_drag_N: 0.00489426591371373
    lift_to_drag: 0.8049169295343761
    lift_coefficient: 1.8358429264486558
    aero_power_W: 0.008254956201456378
    damping_power_W: 0.00011296201275724725
    input_power_W: 0.008367918214232882
    rotation_amplitude_deg: 47.801162092781986
    alpha_midstroke_deg: 43.53508397839738
    flip_phase_deg: 3.621081358345466
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2779229060870475, 0.0]
    - [0.16935037656680846, 0.0]
    - [8.392878564984996e-05, 9.709358022505445e-05]
    - [8.392878564984996e-05, -9.709358022505445e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.301169693165839e-12}
  stable: true
  collocation_multipliers:
  - [0.2779229060870475, 0.0]
  - [0.16935037656680846, 0.0]
  - [8.392878564984996e-05, 9.709358022505445e-05]
  - [8.392878564984996e-05, -9.709358022505445e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.100042112151194
  frequency_hz: 5.10004211215
  initial_state: [0.6967594612173267, -0.12131079609433681, 3.2561578877107697, 43.40700847309623]
  metrics:
    stroke_amplitude_deg: 40.32629172166549
    mean_lift_N: 0.004101709268641155
    mean_lift_gf: 0.4182579442155226
    mean_drag_N: 0.004972676805659091
    lift_to_drag: 0.8248493575881016
    lift_coefficient: 1.8397268465099135
    aero_power_W: 0.008526576648895588
    damping_power_W: 0.00011957180530653674
    input_power_W: 0.008646148454222312
    rotation_amplitude_deg: 48.404044529600235
    alpha_midstroke_deg: 42.92976960569949
    flip_phase_deg: 3.071329069447641
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.26349202871154714, 0.0]
    - [0.20601510012277158, 0.0]
    - [7.96559032761153e-05, 9.038357791085912e-05]
    - [7.96559032761153e-05, -9.038357791085912e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3348631483742858e-12}
  stable: true
  collocation_multipliers:
  - [0.26349202871154714, 0.0]
  - [0.20601510012277158, 0.0]
  - [7.96559032761153e-05, 9.038357791085912e-05]
  - [7.96559032761153e-05, -9.038357791085912e-05]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.1738420785366745
  frequency_hz: 5.17384207854
  initial_state: [0.703719692671374, -0.14492222269197316, 3.451318026856994, 44.38172171112334]
  metrics:
    stroke_amplitude_deg: 40.75312149403571
    mean_lift_N: 0.004318401976210959
    mean_lift_gf: 0.440354450929824
    mean_drag_N: 0.005071806950258448
    lift_to_drag: 0.8514523558494084
    lift_coefficient: 1.8428396230382613
    aero_power_W: 0.008885723252257388
    damping_power_W: 0.00012860010520903786
    input_power_W: 0.00901432335748796
    rotation_amplitude_deg: 49.19835246399655
    alpha_midstroke_deg: 42.156854470080766
    flip_phase_deg: 2.3827242567482663
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.2411663456802064, 0.08146396062290961]
    - [0.2411663456802064, -0.08146396062290961]
    - [7.410484777741264e-05, 8.329243599531917e-05]
    - [7.410484777741264e-05, -8.329243599531917e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3888877573472773e-12}
  stable: true
  collocation_multipliers:
  - [0.2411663456802064, 0.08146396062290961]
  - [0.2411663456802064, -0.08146396062290961]
  - [7.410484777741264e-05, 8.329243599531917e-05]
  - [7.410484777741264e-05, -8.329243599531917e-05]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.270138289504185
  frequency_hz: 5.2701382895
  initial_state: [0.7131052642959602, -0.175470713083923, 3.714536829446189, 45.57480822025974]
  metrics:
    stroke_amplitude_deg: 41.32897958226119
    mean_lift_N: 0.004609862135607689
    mean_lift_gf: 0.47007511592722173
    mean_drag_N: 0.005195777593985971
    lift_to_drag: 0.8872323828763438
    lift_coefficient: 1.843516888854082
    aero_power_W: 0.009362556890625946
    damping_power_W: 0.00014111661899518215
    input_power_W: 0.009503673509644955
    rotation_amplitude_deg: 50.24849488897099
    alpha_midstroke_deg: 41.13137469297177
    flip_phase_deg: 1.5259472545078312
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23409075648408756, 0.16035403859962089]
    - [0.23409075648408756, -0.16035403859962089]
    - [6.676120764945516e-05, 7.623999481146988e-05]
    - [6.676120764945516e-05, -7.623999481146988e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5072066870624193e-12}
  stable: true
  collocation_multipliers:
  - [0.23409075648408756, 0.16035403859962089]
  - [0.23409075648408756, -0.16035403859962089]
  - [6.676120764945516e-05, 7.623999481146988e-05]
  - [6.676120764945516e-05, -7.623999481146988e-05]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.395895540213557
  frequency_hz: 5.39589554021
  initial_state: [0.7259751409437705, -0.21484925898754706, 4.070635526228892, 47.02291026185838]
  metrics:
    stroke_amplitude_deg: 42.11796188608759
    mean_lift_N: 0.005005205446171723
    mean_lift_gf: 0.5103889142746731
    mean_drag_N: 0.0053483025420814284
    lift_to_drag: 0.9358493478612786
    lift_coefficient: 1.8385384551593498
    aero_power_W: 0.009998678533648338
    damping_power_W: 0.0001588052901957205
    input_power_W: 0.010157483823872465
    rotation_amplitude_deg: 51.642427708676806
    alpha_midstroke_deg: 39.76163735698328
    flip_phase_deg: 0.46701004857884343
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.1966490836555206, 0.25651396383152536]
    - [0.1966490836555206, -0.25651396383152536]
    - [5.730248772273659e-05, 6.969878741621307e-05]
    - [5.730248772273659e-05, -6.969878741621307e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7966509884112186e-12}
  stable: true
  collocation_multipliers:
  - [0.1966490836555206, 0.25651396383152536]
  - [0.1966490836555206, -0.25651396383152536]
  - [5.730248772273659e-05, 6.969878741621307e-05]
  - [5.730248772273659e-05, -6.969878741621307e-05]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.5602676970035585
  frequency_hz: 5.560267697
  initial_state: [0.7440620361361245, -0.2653664981480263, 4.553534198906933, 48.7721189975174]
  metrics:
    stroke_amplitude_deg: 43.22351555412432
    mean_lift_N: 0.005546860656235136
    mean_lift_gf: 0.5656223742292359
    mean_drag_N: 0.005531213037078392
    lift_to_drag: 1.0028289670008823
    lift_coefficient: 1.8219155857879616
    aero_power_W: 0.010851847859334424
    damping_power_W: 0.0001844268578039253
    input_power_W: 0.011036274717178184
    rotation_amplitude_deg: 53.908980186953954
    alpha_midstroke_deg: 37.92421271175145
    flip_phase_deg: -0.8334385178735038
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10120134752695742, 0.36273940414637307]
    - [0.10120134752695742, -0.36273940414637307]
    - [4.478539835641538e-05, 6.412629442447023e-05]
    - [4.478539835641538e-05, -6.412629442447023e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.609367137796546e-12}
  stable: true
  collocation_multipliers:
  - [0.10120134752695742, 0.36273940414637307]
  - [0.10120134752695742, -0.36273940414637307]
  - [4.478539835641538e-05, 6.412629442447023e-05]
  - [4.478539835641538e-05, -6.412629442447023e-05]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 5.775256164373131
  frequency_hz: 5.77525616437
  initial_state: [0.7703980596939421, -0.329792035037626, 5.209665965209637, 50.89056697833511]
  metrics:
    stroke_amplitude_deg: 44.823575145099646
    mean_lift_N: 0.006297723025941569
    mean_lift_gf: 0.6421890274397035
    mean_drag_N: 0.005741422646993427
    lift_to_drag: 1.0968924277399184
    lift_coefficient: 1.7829560453083777
    aero_power_W: 0.012002619717890153
    damping_power_W: 0.00022272872320901215
    input_power_W: 0.012225348441141533
    rotation_amplitude_deg: 57.6876851379938
    alpha_midstroke_deg: 35.48620200912036
    flip_phase_deg: -2.4203438954672674
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.08496975543885796, 0.4398065379888915]
    - [-0.08496975543885796, -0.4398065379888915]
    - [2.760192077134978e-05, 5.922660558130722e-05]
    - [2.760192077134978e-05, -5.922660558130722e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.465641044163719e-12}
  stable: true
  collocation_multipliers:
  - [-0.08496975543885796, 0.4398065379888915]
  - [-0.08496975543885796, -0.4398065379888915]
  - [2.760192077134978e-05, 5.922660558130722e-05]
  - [2.760192077134978e-05, -5.922660558130722e-05]
  arclength: 0.8791419500000001
  newton_iterations: 2
- parameter: 6.056445705847083
  frequency_hz: 6.05644570585
  initial_state: [0.8107092298584717, -0.41145444898082384, 6.105149670262461, 53.48619616007704]
  metrics:
    stroke_amplitude_deg: 47.249192643904976
    mean_lift_N: 0.00735291491584479
    mean_lift_gf: 0.7497886552334171
    mean_drag_N: 0.005966386094675698
    lift_to_drag: 1.2323900597727673
    lift_coefficient: 1.7035217039877897
    aero_power_W: 0.013566326040221777
    damping_power_W: 0.0002823694031931283
    input_power_W: 0.013848695443425523
    rotation_amplitude_deg: 62.49172081422667
    alpha_midstroke_deg: 32.25392062807522
    flip_phase_deg: -4.342254697184663
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.36467050868757145, 0.39459283807333323]
    - [-0.36467050868757145, -0.39459283807333323]
    - [5.262709764880325e-07, 5.15080893266033e-05]
    - [5.262709764880325e-07, -5.15080893266033e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.666775183487626e-13}
  stable: true
  collocation_multipliers:
  - [-0.36467050868757145, 0.39459283807333323]
  - [-0.36467050868757145, -0.39459283807333323]
  - [5.262709764880325e-07, 5.15080893266033e-05]
  - [5.262709764880325e-07, -5.15080893266033e-05]
  arclength: 1.1928845350000001
  newton_iterations: 2
- parameter: 6.1480519817407835
  frequency_hz: 6.14805198174
  initial_state: [0.8256317509040101, -0.43769272029679024, 6.411478079859481, 54.29559494062546]
  metrics:
    stroke_amplitude_deg: 48.1417551312891
    mean_lift_N: 0.0077166923154758805
    mean_lift_gf: 0.7868836264652945
    mean_drag_N: 0.006030732772668752
    lift_to_drag: 1.2795613081129855
    lift_coefficient: 1.6711862533226431
    aero_power_W: 0.01409849776503703
    damping_power_W: 0.00030459262406363737
    input_power_W: 0.0144030903891561
    rotation_amplitude_deg: 64.02158331225463
    alpha_midstroke_deg: 31.19138837423204
    flip_phase_deg: -4.937240817478455
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.4403011877552119, 0.3318885959187847]
    - [-0.4403011877552119, -0.3318885959187847]
    - [-2.0252319041556894e-05, 4.423298106777129e-05]
    - [-2.0252319041556894e-05, -4.423298106777129e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.84866396698478e-12}
  stable: true
  collocation_multipliers:
  - [-0.4403011877552119, 0.3318885959187847]
  - [-0.4403011877552119, -0.3318885959187847]
  - [-2.0252319041556894e-05, 4.423298106777129e-05]
  - [-2.0252319041556894e-05, -4.423298106777129e-05]
  arclength: 1.294850875125
  newton_iterations: 2
- parameter: 6.20623312666985
  frequency_hz: 6.20623312667
  initial_state: [0.8365874087366078, -0.45770801383536847, 6.7013385681967765, 54.67173385361097]
  metrics:
    stroke_amplitude_deg: 48.81368062758072
    mean_lift_N: 0.007986662320079769
    mean_lift_gf: 0.8144129055365256
    mean_drag_N: 0.006121825723716655
    lift_to_drag: 1.3046209873532535
    lift_coefficient: 1.6509678375523669
    aero_power_W: 0.01457895775679175
    damping_power_W: 0.00032198226729045025
    input_power_W: 0.01490094003477053
    rotation_amplitude_deg: 65.00412403016306
    alpha_midstroke_deg: 30.40948912390677
    flip_phase_deg: -5.323532258583265
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.042300257933209795, 0.11147157655291552]
    - [0.042300257933209795, -0.11147157655291552]
    - [0.11262066587226104, 0.0]
    - [4.002795411387027e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.172922498721582e-10}
  stable: true
  collocation_multipliers:
  - [0.042300257933209795, 0.11147157655291552]
  - [0.042300257933209795, -0.11147157655291552]
  - [0.11262066587226104, 0.0]
  - [4.002795411387027e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 6
- parameter: 6.2234422829090095
  frequency_hz: 6.22344228291
  initial_state: [0.8420922051598614, -0.4696678299466, 6.944902243832732, 54.549885572537214]
  metrics:
    stroke_amplitude_deg: 49.17651467454789
    mean_lift_N: 0.008129886626053809
    mean_lift_gf: 0.8290177202259497
    mean_drag_N: 0.006248306847939207
    lift_to_drag: 1.3011343430957103
    lift_coefficient: 1.6467218087550715
    aero_power_W: 0.014975194273163964
    damping_power_W: 0.0003325505095257168
    input_power_W: 0.015307748770072915
    rotation_amplitude_deg: 65.14472405283848
    alpha_midstroke_deg: 29.62304381666002
    flip_phase_deg: -5.479576759396073
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [-0.21608494158926422, 0.07608197032912498]
    - [-0.21608494158926422, -0.07608197032912498]
    - [0.007851316992384848, 0.0]
    - [1.3349071233895e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.604813610010352e-07}
  stable: true
  collocation_multipliers:
  - [-0.21608494158926422, 0.07608197032912498]
  - [-0.21608494158926422, -0.07608197032912498]
  - [0.007851316992384848, 0.0]
  - [1.3349071233895e-06, 0.0]
  arclength: 1.4274071172875
  newton_iterations: 7
- parameter: 6.229574240925887
  frequency_hz: 6.22957424093
  initial_state: [0.8437517847925001, -0.47285305684078704, 7.003382414177573, 54.54342481997373]
  metrics:
    stroke_amplitude_deg: 49.28216690203112
    mean_lift_N: 0.008170530735361404
    mean_lift_gf: 0.8331622659482498
    mean_drag_N: 0.006276906415141222
    lift_to_drag: 1.3016811459307982
    lift_coefficient: 1.644623596196278
    aero_power_W: 0.015074373675232742
    damping_power_W: 0.00033552740290461024
    input_power_W: 0.015409903065228034
    rotation_amplitude_deg: 65.17034624190788
    alpha_midstroke_deg: 29.373397686647536
    flip_phase_deg: -5.530105179680038
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.2469790586030608, 0.06178710009295925]
    - [-0.2469790586030608, -0.06178710009295925]
    - [0.004964481214240911, 0.0]
    - [1.6501275611921732e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2894894106027372e-07}
  stable: true
  collocation_multipliers:
  - [-0.2469790586030608, 0.06178710009295925]
  - [-0.2469790586030608, -0.06178710009295925]
  - [0.004964481214240911, 0.0]
  - [1.6501275611921732e-06, 0.0]
  arclength: 1.447290553611875
  newton_iterations: 4
- parameter: 6.238361930439635
  frequency_hz: 6.23836193044
  initial_state: [0.8460449969457899, -0.4771251862598287, 7.0796408454120785, 54.54265864557537]
  metrics:
    stroke_amplitude_deg: 49.427027151871386
    mean_lift_N: 0.008226006610113846
    mean_lift_gf: 0.8388192308396696
    mean_drag_N: 0.006313299020065633
    lift_to_drag: 1.302964834069958
    lift_coefficient: 1.6414645579760547
    aero_power_W: 0.015205220506618747
    damping_power_W: 0.0003395710717734691
    input_power_W: 0.015544789632636478
    rotation_amplitude_deg: 65.2012754684526
    alpha_midstroke_deg: 29.049282808494834
    flip_phase_deg: -5.600949099170109
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.29464805774771785, 0.043921199609817406]
    - [-0.29464805774771785, -0.043921199609817406]
    - [0.0024976062352261475, 0.0]
    - [2.2829880007322465e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.251709276535684e-07}
  stable: true
  collocation_multipliers:
  - [-0.29464805774771785, 0.043921199609817406]
  - [-0.29464805774771785, -0.043921199609817406]
  - [0.0024976062352261475, 0.0]
  - [2.2829880007322465e-06, 0.0]
  arclength: 1.4731390208335624
  newton_iterations: 4
- parameter: 6.250935763510819
  frequency_hz: 6.25093576351
  initial_state: [0.8492195494128373, -0.4828823157361892, 7.179714715323906, 54.54970483397842]
  metrics:
    stroke_amplitude_deg: 49.62619119336707
    mean_lift_N: 0.008302053353664698
    mean_lift_gf: 0.8465738405739675
    mean_drag_N: 0.006359702919863531
    lift_to_drag: 1.3054152777694288
    lift_coefficient: 1.63676424917984
    aero_power_W: 0.01537892639264512
    damping_power_W: 0.0003450788548043997
    input_power_W: 0.015723978742962958
    rotation_amplitude_deg: 65.23990147332641
    alpha_midstroke_deg: 28.624125165846387
    flip_phase_deg: -5.700335128330143
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.32251488046554266, 0.031340508667354286]
    - [-0.32251488046554266, -0.031340508667354286]
    - [0.001493439609325465, 0.0]
    - [3.0299095464141806e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6856094119382566e-06}
  stable: true
  collocation_multipliers:
  - [-0.32251488046554266, 0.031340508667354286]
  - [-0.32251488046554266, -0.031340508667354286]
  - [0.001493439609325465, 0.0]
  - [3.0299095464141806e-06, 0.0]
  arclength: 1.506742028221756
  newton_iterations: 4
- parameter: 6.269064276560674
  frequency_hz: 6.26906427656
  initial_state: [0.8536497068585077, -0.49075403484029895, 7.31338386115521, 54.563305380574505]
  metrics:
    stroke_amplitude_deg: 49.90265066308213
    mean_lift_N: 0.008407711921377322
    mean_lift_gf: 0.8573480160276263
    mean_drag_N: 0.006419531316034032
    lift_to_drag: 1.3097080623903836
    lift_coefficient: 1.6298127822579032
    aero_power_W: 0.015613380715082243
    damping_power_W: 0.00035263956181090587
    input_power_W: 0.015965999513378036
    rotation_amplitude_deg: 65.28658072291934
    alpha_midstroke_deg: 28.0109925003202
    flip_phase_deg: -5.841053153489952
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.3623362707167485, 0.0188826610627141]
    - [-0.3623362707167485, -0.0188826610627141]
    - [0.0006971752720983264, 0.0]
    - [4.7979863299359455e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3004832610343885e-06}
  stable: true
  collocation_multipliers:
  - [-0.3623362707167485, 0.0188826610627141]
  - [-0.3623362707167485, -0.0188826610627141]
  - [0.0006971752720983264, 0.0]
  - [4.7979863299359455e-06, 0.0]
  arclength: 1.550425937826408
  newton_iterations: 4
- parameter: 6.295350990695567
  frequency_hz: 6.2953509907
  initial_state: [0.8598060657631006, -0.5018122424870989, 7.499159515061924, 54.550587963827695]
  metrics:
    stroke_amplitude_deg: 50.28700635582661
    mean_lift_N: 0.008557013432574513
    mean_lift_gf: 0.8725725331866145
    mean_drag_N: 0.006499382232875338
    lift_to_drag: 1.316588735047958
    lift_coefficient: 1.6198817878645424
    aero_power_W: 0.015941161220755527
    damping_power_W: 0.00036301486202097797
    input_power_W: 0.01630417267325468
    rotation_amplitude_deg: 65.34528121297967
    alpha_midstroke_deg: 27.183720325166455
    flip_phase_deg: -6.0434548754282105
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [-0.36884440903135085, 0.0023059537251644115]
    - [-0.36884440903135085, -0.0023059537251644115]
    - [0.0002836775946034265, 0.0]
    - [1.030263796114962e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.091195851320454e-07}
  stable: true
  collocation_multipliers:
  - [-0.36884440903135085, 0.0023059537251644115]
  - [-0.36884440903135085, -0.0023059537251644115]
  - [0.0002836775946034265, 0.0]
  - [1.030263796114962e-05, 0.0]
  arclength: 1.6072150203124556
  newton_iterations: 4
- parameter: 6.313239577403504
  frequency_hz: 6.3132395774
  initial_state: [0.863616546979066, -0.5096394701410951, 7.633021330133813, 54.446825664391994]
  metrics:
    stroke_amplitude_deg: 50.52999844778655
    mean_lift_N: 0.008658345218184989
    mean_lift_gf: 0.8829054996543151
    mean_drag_N: 0.0065552869647005005
    lift_to_drag: 1.3208186407108073
    lift_coefficient: 1.6141517383328814
    aero_power_W: 0.016174886087843898
    damping_power_W: 0.0003694775766531118
    input_power_W: 0.016544326516918454
    rotation_amplitude_deg: 65.38022482394389
    alpha_midstroke_deg: 26.650439301240056
    flip_phase_deg: -6.186125203678656
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.3154776231989295, 0.03850607802707564]
    - [-0.3154776231989295, -0.03850607802707564]
    - [-2.447666476764878e-05, 5.567649520182694e-05]
    - [-2.447666476764878e-05, -5.567649520182694e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2453364008523775e-06}
  stable: true
  collocation_multipliers:
  - [-0.3154776231989295, 0.03850607802707564]
  - [-0.3154776231989295, -0.03850607802707564]
  - [-2.447666476764878e-05, 5.567649520182694e-05]
  - [-2.447666476764878e-05, -5.567649520182694e-05]
  arclength: 1.6441279239283864
  newton_iterations: 3
- parameter: 6.326154148631145
  frequency_hz: 6.32615414863
  initial_state: [0.8656346419717518, -0.5167079110631231, 7.757237098899496, 54.18163083089124]
  metrics:
    stroke_amplitude_deg: 50.67293617329207
    mean_lift_N: 0.008734254434816263
    mean_lift_gf: 0.8906460855456515
    mean_drag_N: 0.006606238164631209
    lift_to_drag: 1.322122245240586
    lift_coefficient: 1.612526018376936
    aero_power_W: 0.01638114201458618
    damping_power_W: 0.0003732509796914138
    input_power_W: 0.016754491131500363
    rotation_amplitude_deg: 65.40229794775351
    alpha_midstroke_deg: 26.291334563206682
    flip_phase_deg: -6.308120661067627
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.12589070728577728, 0.11667971574174499]
    - [-0.12589070728577728, -0.11667971574174499]
    - [0.004084307052222628, 0.0]
    - [2.9916997090339374e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.857368152673214e-06}
  stable: true
  collocation_multipliers:
  - [-0.12589070728577728, 0.11667971574174499]
  - [-0.12589070728577728, -0.11667971574174499]
  - [0.004084307052222628, 0.0]
  - [2.9916997090339374e-06, 0.0]
  arclength: 1.6681213112787414
  newton_iterations: 4
- parameter: 6.3293071156618845
  frequency_hz: 6.32930711566
  initial_state: [0.8659310243522408, -0.5190268876239008, 7.797627277492845, 54.06877799110031]
  metrics:
    stroke_amplitude_deg: 50.699862482877634
    mean_lift_N: 0.008754165847801669
    mean_lift_gf: 0.8926764846101032
    mean_drag_N: 0.006622593729943716
    lift_to_drag: 1.3218636390482719
    lift_coefficient: 1.6128777091457003
    aero_power_W: 0.016444591358670158
    damping_power_W: 0.00037401860894457504
    input_power_W: 0.01681870261528603
    rotation_amplitude_deg: 65.40784815509089
    alpha_midstroke_deg: 26.201481969570253
    flip_phase_deg: -6.345333794875339
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.07312990944313541, 0.1263791405269228]
    - [-0.07312990944313541, -0.1263791405269228]
    - [0.012986721516909543, 0.0]
    - [1.2865325020501048e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5086098740786615e-06}
  stable: true
  collocation_multipliers:
  - [-0.07312990944313541, 0.1263791405269228]
  - [-0.07312990944313541, -0.1263791405269228]
  - [0.012986721516909543, 0.0]
  - [1.2865325020501048e-06, 0.0]
  arclength: 1.6759191621676068
  newton_iterations: 3
- parameter: 6.332918037670201
  frequency_hz: 6.33291803767
  initial_state: [0.8662133758759364, -0.5220113792909072, 7.848477024599982, 53.93148154451907]
  metrics:
    stroke_amplitude_deg: 50.72882531448581
    mean_lift_N: 0.008777787217668906
    mean_lift_gf: 0.8950851939927402
    mean_drag_N: 0.006642905493368577
    lift_to_drag: 1.3213777053476856
    lift_coefficient: 1.6135419975457899
    aero_power_W: 0.016522488904813906
    damping_power_W: 0.0003749128110790931
    input_power_W: 0.016897515052321545
    rotation_amplitude_deg: 65.41405244921177
    alpha_midstroke_deg: 26.101849075090353
    flip_phase_deg: -6.3916039349661204
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [-0.060865675264292915, 0.12537239846156115]
    - [-0.060865675264292915, -0.12537239846156115]
    - [0.021773329303762762, 0.0]
    - [8.348473077628378e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.707283774836636e-06}
  stable: true
  collocation_multipliers:
  - [-0.060865675264292915, 0.12537239846156115]
  - [-0.060865675264292915, -0.12537239846156115]
  - [0.021773329303762762, 0.0]
  - [8.348473077628378e-07, 0.0]
  arclength: 1.6860563683231318
  newton_iterations: 4
- parameter: 6.337392655307053
  frequency_hz: 6.33739265531
  initial_state: [0.866594879951671, -0.5259282649859081, 7.913641454749866, 53.77911898971258]
  metrics:
    stroke_amplitude_deg: 50.767080230083046
    mean_lift_N: 0.008807828687549809
    mean_lift_gf: 0.8981485713826647
    mean_drag_N: 0.0066685693904745555
    lift_to_drag: 1.320797336251909
    lift_coefficient: 1.6143430366528733
    aero_power_W: 0.016620617464183102
    damping_power_W: 0.00037617595865973604
    input_power_W: 0.016996918945280857
    rotation_amplitude_deg: 65.42217787888481
    alpha_midstroke_deg: 25.980507017167916
    flip_phase_deg: -6.450541083991676
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.08946094320516915, 0.11447398133105874]
    - [-0.08946094320516915, -0.11447398133105874]
    - [0.02019785661950482, 0.0]
    - [8.197584678008468e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.385011273071e-06}
  stable: true
  collocation_multipliers:
  - [-0.08946094320516915, 0.11447398133105874]
  - [-0.08946094320516915, -0.11447398133105874]
  - [0.02019785661950482, 0.0]
  - [8.197584678008468e-07, 0.0]
  arclength: 1.6992347363253142
  newton_iterations: 6
- parameter: 6.341840335277648
  frequency_hz: 6.34184033528
  initial_state: [0.8670650686981624, -0.5298187606919563, 7.977342882222688, 53.65799761178486]
  metrics:
    stroke_amplitude_deg: 50.80982729407066
    mean_lift_N: 0.00883804791165772
    mean_lift_gf: 0.9012300746593097
    mean_drag_N: 0.006693371636632682
    lift_to_drag: 1.320417928579861
    lift_coefficient: 1.6148897484606937
    aero_power_W: 0.01671587150063516
    damping_power_W: 0.00037762398508549516
    input_power_W: 0.01709358216862341
    rotation_amplitude_deg: 65.43089239445466
    alpha_midstroke_deg: 25.832550959667927
    flip_phase_deg: -6.507788166309051
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.11779519940336305, 0.10015277184681788]
    - [-0.11779519940336305, -0.10015277184681788]
    - [0.015263502849673956, 0.0]
    - [9.485914688249481e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0710788353841955e-06}
  stable: true
  collocation_multipliers:
  - [-0.11779519940336305, 0.10015277184681788]
  - [-0.11779519940336305, -0.10015277184681788]
  - [0.015263502849673956, 0.0]
  - [9.485914688249481e-07, 0.0]
  arclength: 1.7124131043274966
  newton_iterations: 5
- parameter: 6.347756750034149
  frequency_hz: 6.34775675003
  initial_state: [0.8678158817418549, -0.5348698749655645, 8.059408313889085, 53.53516371641667]
  metrics:
    stroke_amplitude_deg: 50.872856306828375
    mean_lift_N: 0.008878469467610313
    mean_lift_gf: 0.9053519262551751
    mean_drag_N: 0.006725028068074188
    lift_to_drag: 1.3202129980332997
    lift_coefficient: 1.6152430473079011
    aero_power_W: 0.01683835902245342
    damping_power_W: 0.0003797720680562348
    input_power_W: 0.017218079561967144
    rotation_amplitude_deg: 65.44254359869842
    alpha_midstroke_deg: 25.669677694535768
    flip_phase_deg: -6.5807560831503835
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.15405226397898292, 0.07644609986899029]
    - [-0.15405226397898292, -0.07644609986899029]
    - [0.009637624582029812, 0.0]
    - [1.1818844021029683e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9926997565211287e-06}
  stable: true
  collocation_multipliers:
  - [-0.15405226397898292, 0.07644609986899029]
  - [-0.15405226397898292, -0.07644609986899029]
  - [0.009637624582029812, 0.0]
  - [1.1818844021029683e-06, 0.0]
  arclength: 1.729544982730334
  newton_iterations: 6
- parameter: 6.3536791038132945
  frequency_hz: 6.35367910381
  initial_state: [0.868674683112647, -0.5397196833943576, 8.13787570074983, 53.44601579362616]
  metrics:
    stroke_amplitude_deg: 50.94086361762238
    mean_lift_N: 0.008918799510051428
    mean_lift_gf: 0.9094644460699044
    mean_drag_N: 0.006754911038892402
    lift_to_drag: 1.3203430006257844
    lift_coefficient: 1.6152353551386662
    aero_power_W: 0.016955441257127026
    damping_power_W: 0.0003820660465029334
    input_power_W: 0.017337396381469434
    rotation_amplitude_deg: 65.45281662233864
    alpha_midstroke_deg: 25.50517225585884
    flip_phase_deg: -6.649854448773087
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.19964333839549764, 0.04159890378739484]
    - [-0.19964333839549764, -0.04159890378739484]
    - [0.005279697731778686, 0.0]
    - [1.504260713342089e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.397855715191592e-06}
  stable: true
  collocation_multipliers:
  - [-0.19964333839549764, 0.04159890378739484]
  - [-0.19964333839549764, -0.04159890378739484]
  - [0.005279697731778686, 0.0]
  - [1.504260713342089e-06, 0.0]
  arclength: 1.7466768611331713
  newton_iterations: 5
- parameter: 6.361684371809438
  frequency_hz: 6.36168437181
  initial_state: [0.8699542664023484, -0.5459803827924529, 8.239239417451989, 53.362692471115324]
  metrics:
    stroke_amplitude_deg: 51.038072666420184
    mean_lift_N: 0.008973048016105194
    mean_lift_gf: 0.91499625418519
    mean_drag_N: 0.006792961046819677
    lift_to_drag: 1.3209332357803214
    lift_coefficient: 1.614803918419841
    aero_power_W: 0.017106814619141934
    damping_power_W: 0.000385301194963288
    input_power_W: 0.01749206261414126
    rotation_amplitude_deg: 65.46869878038234
    alpha_midstroke_deg: 25.291178944885754
    flip_phase_deg: -6.737840848606234
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21231425452566643, 0.02970032377562711]
    - [-0.21231425452566643, -0.02970032377562711]
    - [0.0036623432185239795, 0.0]
    - [1.9196466192895413e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0413774026411635e-06}
  stable: true
  collocation_multipliers:
  - [-0.21231425452566643, 0.02970032377562711]
  - [-0.21231425452566643, -0.02970032377562711]
  - [0.0036623432185239795, 0.0]
  - [1.9196466192895413e-06, 0.0]
  arclength: 1.7689483030568598
  newton_iterations: 5
- parameter: 6.372667359876669
  frequency_hz: 6.37266735988
  initial_state: [0.8718662873602014, -0.554154639908804, 8.37265097115348, 53.29361940703371]
  metrics:
    stroke_amplitude_deg: 51.17856725408213
    mean_lift_N: 0.00904738203315997
    mean_lift_gf: 0.9225762144218432
    mean_drag_N: 0.0068423605507531935
    lift_to_drag: 1.3222603465647613
    lift_coefficient: 1.6136775368354015
    aero_power_W: 0.017306558530389704
    damping_power_W: 0.0003899155963618487
    input_power_W: 0.017696607461087376
    rotation_amplitude_deg: 65.48818762622406
    alpha_midstroke_deg: 25.120920391507187
    flip_phase_deg: -6.850660638472227
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.269625024024359, 0.01988700286303835]
    - [-0.269625024024359, -0.01988700286303835]
    - [0.0014057753786607793, 0.0]
    - [3.0087325462778537e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.534457444268767e-06}
  stable: true
  collocation_multipliers:
  - [-0.269625024024359, 0.01988700286303835]
  - [-0.269625024024359, -0.01988700286303835]
  - [0.0014057753786607793, 0.0]
  - [3.0087325462778537e-06, 0.0]
  arclength: 1.7979011775576548
  newton_iterations: 6
- parameter: 6.383262087394463
  frequency_hz: 6.38326208739
  initial_state: [0.8738391992000736, -0.5617630846630317, 8.499010302127001, 53.256583321776404]
  metrics:
    stroke_amplitude_deg: 51.32063090523977
    mean_lift_N: 0.009119733316678563
    mean_lift_gf: 0.9299539921052106
    mean_drag_N: 0.006888868647826821
    lift_to_drag: 1.3238361453669893
    lift_coefficient: 1.6122240073561838
    aero_power_W: 0.0174966764320488
    damping_power_W: 0.000394571813794649
    input_power_W: 0.01789124173998892
    rotation_amplitude_deg: 65.50707345078952
    alpha_midstroke_deg: 25.059050210144697
    flip_phase_deg: -6.953174561158741
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.2318944783625623, 0.007202387696465964]
    - [-0.2318944783625623, -0.007202387696465964]
    - [0.001713103307603251, 0.0]
    - [3.2377434455784937e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6363348182994687e-07}
  stable: true
  collocation_multipliers:
  - [-0.2318944783625623, 0.007202387696465964]
  - [-0.2318944783625623, -0.007202387696465964]
  - [0.001713103307603251, 0.0]
  - [3.2377434455784937e-06, 0.0]
  arclength: 1.8268540520584498
  newton_iterations: 4
- parameter: 6.398177509006919
  frequency_hz: 6.39817750901
  initial_state: [0.8767717723477844, -0.5719208432488354, 8.671053944643749, 53.242019157361625]
  metrics:
    stroke_amplitude_deg: 51.527643245049916
    mean_lift_N: 0.009221656279907273
    mean_lift_gf: 0.9403472419131174
    mean_drag_N: 0.00695132730724559
    lift_to_drag: 1.326603664640456
    lift_coefficient: 1.6096385830838065
    aero_power_W: 0.017756866827616628
    damping_power_W: 0.0004012554678287671
    input_power_W: 0.01815798557920706
    rotation_amplitude_deg: 65.53466336056624
    alpha_midstroke_deg: 25.01810938625011
    flip_phase_deg: -7.087323803280945
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.28892856967966324, 0.045029082624016]
    - [-0.28892856967966324, -0.045029082624016]
    - [0.0005829794457956133, 0.0]
    - [5.7081848472780585e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.529262414024372e-06}
  stable: true
  collocation_multipliers:
  - [-0.28892856967966324, 0.045029082624016]
  - [-0.28892856967966324, -0.045029082624016]
  - [0.0005829794457956133, 0.0]
  - [5.7081848472780585e-06, 0.0]
  arclength: 1.8644927889094833
  newton_iterations: 5
- parameter: 6.406726187507256
  frequency_hz: 6.40672618751
  initial_state: [0.8785117322767011, -0.5773898772651807, 8.765060579093648, 53.25095231903302]
  metrics:
    stroke_amplitude_deg: 51.648337709039566
    mean_lift_N: 0.009279500723604329
    mean_lift_gf: 0.9462457336199751
    mean_drag_N: 0.006984697896982478
    lift_to_drag: 1.328547184211539
    lift_coefficient: 1.6078745368419431
    aero_power_W: 0.017899457444331746
    damping_power_W: 0.00040504432615018316
    input_power_W: 0.01830476124513221
    rotation_amplitude_deg: 65.5483212586922
    alpha_midstroke_deg: 24.987823770465138
    flip_phase_deg: -7.158919826667267
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.29796393817406985, 0.055819865048619945]
    - [-0.29796393817406985, -0.055819865048619945]
    - [0.00041688221647553046, 0.0]
    - [7.185051849307035e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4175254558384077e-05}
  stable: true
  collocation_multipliers:
  - [-0.29796393817406985, 0.055819865048619945]
  - [-0.29796393817406985, -0.055819865048619945]
  - [0.00041688221647553046, 0.0]
  - [7.185051849307035e-06, 0.0]
  arclength: 1.8889579678626551
  newton_iterations: 4
- parameter: 6.418161751610777
  frequency_hz: 6.41816175161
  initial_state: [0.8809114463731484, -0.5846498106919787, 8.893039952872444, 53.266856866264476]
  metrics:
    stroke_amplitude_deg: 51.81446253820304
    mean_lift_N: 0.009358312729090327
    mean_lift_gf: 0.9542823215971129
    mean_drag_N: 0.007030458880373593
    lift_to_drag: 1.3311098021233336
    lift_coefficient: 1.6054131417545634
    aero_power_W: 0.018094921723782065
    damping_power_W: 0.00041031780147310717
    input_power_W: 0.01850518675539336
    rotation_amplitude_deg: 65.56789261822942
    alpha_midstroke_deg: 24.98520577377002
    flip_phase_deg: -7.251671959947481
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.2736745072118374, 0.03679810195317123]
    - [-0.2736745072118374, -0.03679810195317123]
    - [0.0004702248101998557, 0.0]
    - [7.376774962996783e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.85162546648766e-06}
  stable: true
  collocation_multipliers:
  - [-0.2736745072118374, 0.03679810195317123]
  - [-0.2736745072118374, -0.03679810195317123]
  - [0.0004702248101998557, 0.0]
  - [7.376774962996783e-06, 0.0]
  arclength: 1.9207627005017784
  newton_iterations: 4
- parameter: 6.434342731743173
  frequency_hz: 6.43434273174
  initial_state: [0.8844045616434306, -0.5943286558674215, 9.067429314150553, 53.30975679340677]
  metrics:
    stroke_amplitude_deg: 52.05313652946271
    mean_lift_N: 0.009469233323527384
    mean_lift_gf: 0.9655930744471746
    mean_drag_N: 0.007091593544950762
    lift_to_drag: 1.3352758112130538
    lift_coefficient: 1.6014935765102774
    aero_power_W: 0.018362519672057903
    damping_power_W: 0.0004177048984159503
    input_power_W: 0.01878040854197484
    rotation_amplitude_deg: 65.59365141297641
    alpha_midstroke_deg: 24.961522993085936
    flip_phase_deg: -7.37414838353402
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [-0.32655904844145983, 0.09382862521525659]
    - [-0.32655904844145983, -0.09382862521525659]
    - [0.00010738498633123087, 0.0]
    - [2.004850845282512e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.79592646101626e-06}
  stable: true
  collocation_multipliers:
  - [-0.32655904844145983, 0.09382862521525659]
  - [-0.32655904844145983, -0.09382862521525659]
  - [0.00010738498633123087, 0.0]
  - [2.004850845282512e-05, 0.0]
  arclength: 1.9621088529326387
  newton_iterations: 4
- parameter: 6.45761684856427
  frequency_hz: 6.45761684856
  initial_state: [0.8896282513922076, -0.6076369518166889, 9.31738500904258, 53.382615505173895]
  metrics:
    stroke_amplitude_deg: 52.40738908148448
    mean_lift_N: 0.009630886916083815
    mean_lift_gf: 0.9820771533687666
    mean_drag_N: 0.00717873055958888
    lift_to_drag: 1.3415863481906984
    lift_coefficient: 1.5953253280873982
    aero_power_W: 0.018750081831139055
    damping_power_W: 0.0004285890407513492
    input_power_W: 0.019178181102605125
    rotation_amplitude_deg: 65.63153038829581
    alpha_midstroke_deg: 24.9470775301097
    flip_phase_deg: -7.538246969991102
    flip_duration: 0.2225
    floquet_multipliers:
    - [-0.2980951154694763, 0.07046461546194185]
    - [-0.2980951154694763, -0.07046461546194185]
    - [0.00013261660890565827, 0.0]
    - [1.8492694762946584e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5537838164071134e-05}
  stable: true
  collocation_multipliers:
  - [-0.2980951154694763, 0.07046461546194185]
  - [-0.2980951154694763, -0.07046461546194185]
  - [0.00013261660890565827, 0.0]
  - [1.8492694762946584e-05, 0.0]
  arclength: 2.015858851092757
  newton_iterations: 5
- parameter: 6.470470238352865
  frequency_hz: 6.47047023835
  initial_state: [0.8925725210326586, -0.6144001414045235, 9.447869591387473, 53.435007514158364]
  metrics:
    stroke_amplitude_deg: 52.604219959657975
    mean_lift_N: 0.009718952809408639
    mean_lift_gf: 0.9910573752921373
    mean_drag_N: 0.007222673109135977
    lift_to_drag: 1.3456171506800039
    lift_coefficient: 1.5915459673590362
    aero_power_W: 0.018953282311932555
    damping_power_W: 0.0004343866884489201
    input_power_W: 0.01938804439983507
    rotation_amplitude_deg: 65.64954851018985
    alpha_midstroke_deg: 24.95599487645311
    flip_phase_deg: -7.621721169728706
    flip_duration: 0.21950000000000003
    floquet_multipliers:
    - [-0.31953938127178577, 0.09621720383153202]
    - [-0.31953938127178577, -0.09621720383153202]
    - [3.820170987790461e-05, 2.288133878799132e-05]
    - [3.820170987790461e-05, -2.288133878799132e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.936241973945357e-05}
  stable: true
  collocation_multipliers:
  - [-0.31953938127178577, 0.09621720383153202]
  - [-0.31953938127178577, -0.09621720383153202]
  - [3.820170987790461e-05, 2.288133878799132e-05]
  - [3.820170987790461e-05, -2.288133878799132e-05]
  arclength: 2.050796349896834
  newton_iterations: 4
- parameter: 6.488159723487628
  frequency_hz: 6.48815972349
  initial_state: [0.8967229536687185, -0.6235529156137097, 9.630812191565926, 53.49963801112353]
  metrics:
    stroke_amplitude_deg: 52.88160399884074
    mean_lift_N: 0.009842322568163121
    mean_lift_gf: 1.0036375896114496
    mean_drag_N: 0.007284676710706531
    lift_to_drag: 1.3510994322778296
    lift_coefficient: 1.5861996907029252
    aero_power_W: 0.01924078612961459
    damping_power_W: 0.0004425999456154047
    input_power_W: 0.019683730078321034
    rotation_amplitude_deg: 65.67654320474067
    alpha_midstroke_deg: 24.951099334763565
    flip_phase_deg: -7.732354545666264
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.30903084361976074, 0.08899006265875116]
    - [-0.30903084361976074, -0.08899006265875116]
    - [3.1085095333770085e-05, 3.211863469616133e-05]
    - [3.1085095333770085e-05, -3.211863469616133e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7476519423453288e-05}
  stable: true
  collocation_multipliers:
  - [-0.30903084361976074, 0.08899006265875116]
  - [-0.30903084361976074, -0.08899006265875116]
  - [3.1085095333770085e-05, 3.211863469616133e-05]
  - [3.1085095333770085e-05, -3.211863469616133e-05]
  arclength: 2.096215098342134
  newton_iterations: 4
- parameter: 6.513728882461251
  frequency_hz: 6.51372888246
  initial_state: [0.9028789171937392, -0.6361294455766121, 9.893451581527156, 53.58471884913722]
  metrics:
    stroke_amplitude_deg: 53.29088676435832
    mean_lift_N: 0.010022204712601561
    mean_lift_gf: 1.0219804635223608
    mean_drag_N: 0.0073728762157638785
    lift_to_drag: 1.359334460433932
    lift_coefficient: 1.578013048851834
    aero_power_W: 0.019657745307843408
    damping_power_W: 0.0004545254486824829
    input_power_W: 0.02011226750133031
    rotation_amplitude_deg: 65.71382127555083
    alpha_midstroke_deg: 24.927337340150824
    flip_phase_deg: -7.882579574818009
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.3201611502064167, 0.10847133344947729]
    - [-0.3201611502064167, -0.10847133344947729]
    - [1.2548577087209141e-05, 3.890115940696293e-05]
    - [1.2548577087209141e-05, -3.890115940696293e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6185124726544597e-07}
  stable: true
  collocation_multipliers:
  - [-0.3201611502064167, 0.10847133344947729]
  - [-0.3201611502064167, -0.10847133344947729]
  - [1.2548577087209141e-05, 3.890115940696293e-05]
  - [1.2548577087209141e-05, -3.890115940696293e-05]
  arclength: 2.155259471321024
  newton_iterations: 5
- parameter: 6.528137122252481
  frequency_hz: 6.52813712225
  initial_state: [0.9064079604818138, -0.6427734905112801, 10.037518991633615, 53.629527577934894]
  metrics:
    stroke_amplitude_deg: 53.52376712028773
    mean_lift_N: 0.01012338317752939
    mean_lift_gf: 1.0322977956314736
    mean_drag_N: 0.007420283800590618
    lift_to_drag: 1.364285174203663
    lift_coefficient: 1.5731363474675362
    aero_power_W: 0.01988830512138992
    damping_power_W: 0.00046112195684576
    input_power_W: 0.020349847251507788
    rotation_amplitude_deg: 65.73426859286596
    alpha_midstroke_deg: 24.920553976714427
    flip_phase_deg: -7.962150216211083
    flip_duration: 0.208
    floquet_multipliers:
    - [-0.3383073820007077, 0.1376084903033117]
    - [-0.3383073820007077, -0.1376084903033117]
    - [-1.7993267212806658e-06, 3.680418464184832e-05]
    - [-1.7993267212806658e-06, -3.680418464184832e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0647490220131518e-05}
  stable: true
  collocation_multipliers:
  - [-0.3383073820007077, 0.1376084903033117]
  - [-0.3383073820007077, -0.1376084903033117]
  - [-1.7993267212806658e-06, 3.680418464184832e-05]
  - [-1.7993267212806658e-06, -3.680418464184832e-05]
  arclength: 2.1936383137573023
  newton_iterations: 4
- parameter: 6.54811313854804
  frequency_hz: 6.54811313855
  initial_state: [0.9113791051252991, -0.6517391731603039, 10.239698421569937, 53.67249735388049]
  metrics:
    stroke_amplitude_deg: 53.851803333651304
    mean_lift_N: 0.010265474862727874
    mean_lift_gf: 1.0467871151440984
    mean_drag_N: 0.0074870532766086306
    lift_to_drag: 1.371096809849037
    lift_coefficient: 1.5662416321592376
    aero_power_W: 0.020215021933521343
    damping_power_W: 0.0004703698443559505
    input_power_W: 0.020685593848602482
    rotation_amplitude_deg: 65.75930094865394
    alpha_midstroke_deg: 24.900869880697872
    flip_phase_deg: -8.068536987587452
    flip_duration: 0.20500000000000002
    floquet_multipliers:
    - [-0.36812192864223914, 0.1982520807948011]
    - [-0.36812192864223914, -0.1982520807948011]
    - [-1.708239271522622e-05, 2.591769013812534e-05]
    - [-1.708239271522622e-05, -2.591769013812534e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.768669281011766e-06}
  stable: true
  collocation_multipliers:
  - [-0.36812192864223914, 0.1982520807948011]
  - [-0.36812192864223914, -0.1982520807948011]
  - [-1.708239271522622e-05, 2.591769013812534e-05]
  - [-1.708239271522622e-05, -2.591769013812534e-05]
  arclength: 2.2435308089244645
  newton_iterations: 4
- parameter: 6.577279873150563
  frequency_hz: 6.57727987315
  initial_state: [0.9187145461694302, -0.663934664208122, 10.531675172227285, 53.688944984220036]
  metrics:
    stroke_amplitude_deg: 54.3344154957607
    mean_lift_N: 0.010473971503473515
    mean_lift_gf: 1.068047855636075
    mean_drag_N: 0.007582824957973698
    lift_to_drag: 1.3812756540634161
    lift_coefficient: 1.5558986927123168
    aero_power_W: 0.020693963386210823
    damping_power_W: 0.00048362646065349345
    input_power_W: 0.021177633788177684
    rotation_amplitude_deg: 65.80020956703848
    alpha_midstroke_deg: 24.912030587364725
    flip_phase_deg: -8.214204149533657
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.35830302543982684, 0.18759033398146577]
    - [-0.35830302543982684, -0.18759033398146577]
    - [-1.9570166916396958e-05, 2.3490600322961633e-05]
    - [-1.9570166916396958e-05, -2.3490600322961633e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.074892493050647e-06}
  stable: true
  collocation_multipliers:
  - [-0.35830302543982684, 0.18759033398146577]
  - [-0.35830302543982684, -0.18759033398146577]
  - [-1.9570166916396958e-05, 2.3490600322961633e-05]
  - [-1.9570166916396958e-05, -2.3490600322961633e-05]
  arclength: 2.3083910526417752
  newton_iterations: 5
- parameter: 6.594242084342082
  frequency_hz: 6.59424208434
  initial_state: [0.9229452976028558, -0.670416990787551, 10.700287424069664, 53.64576054082729]
  metrics:
    stroke_amplitude_deg: 54.613141501351194
    mean_lift_N: 0.010595726726344875
    mean_lift_gf: 1.0804634331137417
    mean_drag_N: 0.007638617030099302
    lift_to_drag: 1.3871263194100896
    lift_coefficient: 1.5499554963130164
    aero_power_W: 0.02097650181502837
    damping_power_W: 0.0004910138775531712
    input_power_W: 0.02146765146553531
    rotation_amplitude_deg: 65.82091886665943
    alpha_midstroke_deg: 28.079648712152633
    flip_phase_deg: -8.292928797351871
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.3466505488068381, 0.16335899690646113]
    - [-0.3466505488068381, -0.16335899690646113]
    - [-2.2490581356400733e-05, 2.188420513064043e-05]
    - [-2.2490581356400733e-05, -2.188420513064043e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.32453689620036e-06}
  stable: true
  collocation_multipliers:
  - [-0.3466505488068381, 0.16335899690646113]
  - [-0.3466505488068381, -0.16335899690646113]
  - [-2.2490581356400733e-05, 2.188420513064043e-05]
  - [-2.2490581356400733e-05, -2.188420513064043e-05]
  arclength: 2.350550211058027
  newton_iterations: 4
- parameter: 6.62146027450198
  frequency_hz: 6.6214602745
  initial_state: [0.928920221577734, -0.6786366787973822, 10.972289909063091, 53.24659261449163]
  metrics:
    stroke_amplitude_deg: 55.01821772098073
    mean_lift_N: 0.010791057526433955
    mean_lift_gf: 1.1003816314882202
    mean_drag_N: 0.007735883098701839
    lift_to_drag: 1.3949354441828117
    lift_coefficient: 1.5426094517975093
    aero_power_W: 0.021460479052188796
    damping_power_W: 0.0005007925303990337
    input_power_W: 0.021960875428245492
    rotation_amplitude_deg: 65.85299798520863
    alpha_midstroke_deg: 28.258826909697337
    flip_phase_deg: -8.40109113953288
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.29891191523434724, 0.06313614396800901]
    - [-0.29891191523434724, -0.06313614396800901]
    - [-1.0392400645086607e-05, 3.628492268162287e-05]
    - [-1.0392400645086607e-05, -3.628492268162287e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8039096102145218e-05}
  stable: true
  collocation_multipliers:
  - [-0.29891191523434724, 0.06313614396800901]
  - [-0.29891191523434724, -0.06313614396800901]
  - [-1.0392400645086607e-05, 3.628492268162287e-05]
  - [-1.0392400645086607e-05, -3.628492268162287e-05]
  arclength: 2.4053571169991548
  newton_iterations: 5
- parameter: 6.629712909667886
  frequency_hz: 6.62971290967
  initial_state: [0.9299173258195043, -0.679796658532067, 11.054019646421544, 52.853173180240525]
  metrics:
    stroke_amplitude_deg: 55.097901728219995
    mean_lift_N: 0.010847894279554309
    mean_lift_gf: 1.1061773673532052
    mean_drag_N: 0.007770478686081709
    lift_to_drag: 1.3960393841610803
    lift_coefficient: 1.5424050922508779
    aero_power_W: 0.02162448182844566
    damping_power_W: 0.0005018336674599316
    input_power_W: 0.0221268672402991
    rotation_amplitude_deg: 65.85940973161671
    alpha_midstroke_deg: 28.282505367062782
    flip_phase_deg: -8.428392137992017
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.18676943866682394, 0.033016492848132226]
    - [-0.18676943866682394, -0.033016492848132226]
    - [0.000871570867036294, 0.0]
    - [4.140650816414014e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4935495274484183e-05}
  stable: true
  collocation_multipliers:
  - [-0.18676943866682394, 0.033016492848132226]
  - [-0.18676943866682394, -0.033016492848132226]
  - [0.000871570867036294, 0.0]
  - [4.140650816414014e-06, 0.0]
  arclength: 2.423169361430021
  newton_iterations: 4
- parameter: 6.633607945320121
  frequency_hz: 6.63360794532
  initial_state: [0.9301752745036808, -0.6804807305312168, 11.099275600437654, 52.591106699832665]
  metrics:
    stroke_amplitude_deg: 55.126439026773745
    mean_lift_N: 0.010875719540353844
    mean_lift_gf: 1.1090147543099675
    mean_drag_N: 0.007790839925795838
    lift_to_drag: 1.3959623922375588
    lift_coefficient: 1.5429472921752168
    aero_power_W: 0.02171616238339704
    damping_power_W: 0.0005021233284290846
    input_power_W: 0.022218257787716477
    rotation_amplitude_deg: 65.8623352555192
    alpha_midstroke_deg: 28.297339153989107
    flip_phase_deg: -8.445394378062982
    flip_duration: 0.201
    floquet_multipliers:
    - [-0.15027525170365708, 0.014881969384166763]
    - [-0.15027525170365708, -0.014881969384166763]
    - [0.0023560861260065505, 0.0]
    - [2.387122090102953e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2568091483527506e-06}
  stable: true
  collocation_multipliers:
  - [-0.15027525170365708, 0.014881969384166763]
  - [-0.15027525170365708, -0.014881969384166763]
  - [0.0023560861260065505, 0.0]
  - [2.387122090102953e-06, 0.0]
  arclength: 2.4347473203100845
  newton_iterations: 4
- parameter: 6.6382364142908035
  frequency_hz: 6.63823641429
  initial_state: [0.930421639113429, -0.6816140464079979, 11.154892125214609, 52.26822062708153]
  metrics:
    stroke_amplitude_deg: 55.15779064948636
    mean_lift_N: 0.010908633059596372
    mean_lift_gf: 1.1123709992297444
    mean_drag_N: 0.007815162778449273
    lift_to_drag: 1.395829283259142
    lift_coefficient: 1.543703005107841
    aero_power_W: 0.021825901579113315
    damping_power_W: 0.0005024147776457716
    input_power_W: 0.022328311648857947
    rotation_amplitude_deg: 65.86595089389282
    alpha_midstroke_deg: 28.309535236320443
    flip_phase_deg: -8.471689282988702
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.1379274170741231, 0.03547290847224079]
    - [-0.1379274170741231, -0.03547290847224079]
    - [0.00263903024645608, 0.0]
    - [2.373693561199307e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.108489532803823e-07}
  stable: true
  collocation_multipliers:
  - [-0.1379274170741231, 0.03547290847224079]
  - [-0.1379274170741231, -0.03547290847224079]
  - [0.00263903024645608, 0.0]
  - [2.373693561199307e-06, 0.0]
  arclength: 2.4497986668541665
  newton_iterations: 5
- parameter: 6.64120729178661
  frequency_hz: 6.64120729179
  initial_state: [0.9306039472848228, -0.6825836999364002, 11.19148605114255, 52.07406632798019]
  metrics:
    stroke_amplitude_deg: 55.17948866174725
    mean_lift_N: 0.010929871104135735
    mean_lift_gf: 1.114536677064618
    mean_drag_N: 0.007830444748957369
    lift_to_drag: 1.3958174094250595
    lift_coefficient: 1.5441098596773155
    aero_power_W: 0.021895684373878236
    damping_power_W: 0.0005027173133417438
    input_power_W: 0.02239855765703021
    rotation_amplitude_deg: 65.86820781873314
    alpha_midstroke_deg: 28.318072503991743
    flip_phase_deg: -8.491828451118433
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [-0.15615810888677614, 0.014119680758042298]
    - [-0.15615810888677614, -0.014119680758042298]
    - [0.0018142596502591457, 0.0]
    - [2.8301880421202084e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.963386331362563e-06}
  stable: true
  collocation_multipliers:
  - [-0.15615810888677614, 0.014119680758042298]
  - [-0.15615810888677614, -0.014119680758042298]
  - [0.0018142596502591457, 0.0]
  - [2.8301880421202084e-06, 0.0]
  arclength: 2.45958204210782
  newton_iterations: 4
- parameter: 6.645126144109342
  frequency_hz: 6.64512614411
  initial_state: [0.9309029997197659, -0.6842117459443146, 11.243665623113772, 51.835142362531656]
  metrics:
    stroke_amplitude_deg: 55.21250604673471
    mean_lift_N: 0.010959078435403096
    mean_lift_gf: 1.1175149959877324
    mean_drag_N: 0.007851697927870951
    lift_to_drag: 1.3957590493263836
    lift_coefficient: 1.5445615793196446
    aero_power_W: 0.021992020626878463
    damping_power_W: 0.0005034046037696145
    input_power_W: 0.022495158838424435
    rotation_amplitude_deg: 65.8717453659579
    alpha_midstroke_deg: 28.33115535925951
    flip_phase_deg: -8.521547147554546
    flip_duration: 0.20375000000000001
    floquet_multipliers:
    - [-0.17380537788414435, 0.0016599794811688476]
    - [-0.17380537788414435, -0.0016599794811688476]
    - [0.001043325579887067, 0.0]
    - [3.981757209563931e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1842202384790472e-05}
  stable: true
  collocation_multipliers:
  - [-0.17380537788414435, 0.0016599794811688476]
  - [-0.17380537788414435, -0.0016599794811688476]
  - [0.001043325579887067, 0.0]
  - [3.981757209563931e-06, 0.0]
  arclength: 2.4723004299375693
  newton_iterations: 4
- parameter: 6.650501091819879
  frequency_hz: 6.65050109182
  initial_state: [0.931409216872319, -0.6867063643578623, 11.313238093787, 51.55462580007037]
  metrics:
    stroke_amplitude_deg: 55.262255845637945
    mean_lift_N: 0.01099865825161361
    mean_lift_gf: 1.1215510140173872
    mean_drag_N: 0.007878392696517827
    lift_to_drag: 1.3960535702256767
    lift_coefficient: 1.5448500191460808
    aero_power_W: 0.02211631705042292
    damping_power_W: 0.0005045080003955797
    input_power_W: 0.022621039488799226
    rotation_amplitude_deg: 65.87723899067171
    alpha_midstroke_deg: 28.34463457365799
    flip_phase_deg: -8.565169032160378
    flip_duration: 0.20475000000000002
    floquet_multipliers:
    - [-0.19745606763505807, 0.013133302616180835]
    - [-0.19745606763505807, -0.013133302616180835]
    - [0.0005893611576303748, 0.0]
    - [5.347696821218113e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.479581202847402e-06}
  stable: true
  collocation_multipliers:
  - [-0.19745606763505807, 0.013133302616180835]
  - [-0.19745606763505807, -0.013133302616180835]
  - [0.0005893611576303748, 0.0]
  - [5.347696821218113e-06, 0.0]
  arclength: 2.4888343341162433
  newton_iterations: 5
- parameter: 6.653996574213801
  frequency_hz: 6.65399657421
  initial_state: [0.9317987206620112, -0.6885127956507812, 11.359340750128476, 51.391944259718166]
  metrics:
    stroke_amplitude_deg: 55.29809517692444
    mean_lift_N: 0.01102483692016023
    mean_lift_gf: 1.1242204952925037
    mean_drag_N: 0.007895587968018153
    lift_to_drag: 1.3963288060138657
    lift_coefficient: 1.5448960260965219
    aero_power_W: 0.02219700625454468
    damping_power_W: 0.0005054116859617004
    input_power_W: 0.022702792866864076
    rotation_amplitude_deg: 65.8807150162409
    alpha_midstroke_deg: 28.351016507051177
    flip_phase_deg: -8.595204617028363
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.2193202105084524, 0.05230690199639464]
    - [-0.2193202105084524, -0.05230690199639464]
    - [0.0003576110790392555, 0.0]
    - [6.789866527999934e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.65145477869604e-05}
  stable: true
  collocation_multipliers:
  - [-0.2193202105084524, 0.05230690199639464]
  - [-0.2193202105084524, -0.05230690199639464]
  - [0.0003576110790392555, 0.0]
  - [6.789866527999934e-06, 0.0]
  arclength: 2.4995813718323814
  newton_iterations: 4
- parameter: 6.658612388649536
  frequency_hz: 6.65861238865
  initial_state: [0.9323688916653138, -0.6911354786550079, 11.423881575739875, 51.191750144974]
  metrics:
    stroke_amplitude_deg: 55.34961761910142
    mean_lift_N: 0.011060693664503674
    mean_lift_gf: 1.127876865647665
    mean_drag_N: 0.007919563279259259
    lift_to_drag: 1.3966292426087181
    lift_coefficient: 1.5448923289591259
    aero_power_W: 0.022308354412455197
    damping_power_W: 0.0005068634869573748
    input_power_W: 0.022815066909891817
    rotation_amplitude_deg: 65.88783182351231
    alpha_midstroke_deg: 28.362398359075
    flip_phase_deg: -8.636087338222737
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.22272163759763394, 0.060200810695929294]
    - [-0.22272163759763394, -0.060200810695929294]
    - [0.00022055485299452753, 0.0]
    - [1.0349106351371242e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.617974049868405e-06}
  stable: true
  collocation_multipliers:
  - [-0.22272163759763394, 0.060200810695929294]
  - [-0.22272163759763394, -0.060200810695929294]
  - [0.00022055485299452753, 0.0]
  - [1.0349106351371242e-05, 0.0]
  arclength: 2.513552520863361
  newton_iterations: 4
- parameter: 6.664792284050951
  frequency_hz: 6.66479228405
  initial_state: [0.9332095888855255, -0.6947610370577277, 11.508310178172477, 50.960655406462955]
  metrics:
    stroke_amplitude_deg: 55.422092248429884
    mean_lift_N: 0.011108355566487302
    mean_lift_gf: 1.132737027067072
    mean_drag_N: 0.0079496565646072
    lift_to_drag: 1.39733779392974
    lift_coefficient: 1.5446257574756757
    aero_power_W: 0.02245118252730391
    damping_power_W: 0.000508901901102561
    input_power_W: 0.02296012597774195
    rotation_amplitude_deg: 65.89236265719327
    alpha_midstroke_deg: 28.37259577914744
    flip_phase_deg: -8.69139923992161
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.2336819212755824, 0.06964706948264428]
    - [-0.2336819212755824, -0.06964706948264428]
    - [0.00012100695335550585, 0.0]
    - [1.6459556161414553e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8096301179516952e-06}
  stable: true
  collocation_multipliers:
  - [-0.2336819212755824, 0.06964706948264428]
  - [-0.2336819212755824, -0.06964706948264428]
  - [0.00012100695335550585, 0.0]
  - [1.6459556161414553e-05, 0.0]
  arclength: 2.531715014603635
  newton_iterations: 4
- parameter: 6.673034949748521
  frequency_hz: 6.67303494975
  initial_state: [0.9344474109793974, -0.6998659617639642, 11.622979920207216, 50.69393518606838]
  metrics:
    stroke_amplitude_deg: 55.52569586928228
    mean_lift_N: 0.011173113256381742
    mean_lift_gf: 1.1393404736971078
    mean_drag_N: 0.007989621524500804
    lift_to_drag: 1.398453383820311
    lift_coefficient: 1.5440165575622842
    aero_power_W: 0.022642371308318393
    damping_power_W: 0.0005119711005459381
    input_power_W: 0.023154287902584843
    rotation_amplitude_deg: 65.904166115384
    alpha_midstroke_deg: 28.38437565130694
    flip_phase_deg: -8.765874660858499
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-0.24992361084032466, 0.11705616438556246]
    - [-0.24992361084032466, -0.11705616438556246]
    - [1.6055276051900395e-05, 3.580977933368355e-05]
    - [1.6055276051900395e-05, -3.580977933368355e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3540468926398153e-06}
  stable: true
  collocation_multipliers:
  - [-0.24992361084032466, 0.11705616438556246]
  - [-0.24992361084032466, -0.11705616438556246]
  - [1.6055276051900395e-05, 3.580977933368355e-05]
  - [1.6055276051900395e-05, -3.580977933368355e-05]
  arclength: 2.5553262564659907
  newton_iterations: 5
- parameter: 6.678216925154622
  frequency_hz: 6.67821692515
  initial_state: [0.9352893538969891, -0.703197808284414, 11.695957024793987, 50.54679984406606]
  metrics:
    stroke_amplitude_deg: 55.59456875001183
    mean_lift_N: 0.011214425632672075
    mean_lift_gf: 1.1435531636870975
    mean_drag_N: 0.008014596602126993
    lift_to_drag: 1.3992501668388249
    lift_coefficient: 1.543490039271572
    aero_power_W: 0.02276274770747174
    damping_power_W: 0.0005140661401583395
    input_power_W: 0.023276658171412744
    rotation_amplitude_deg: 65.90955091073451
    alpha_midstroke_deg: 28.38685896814443
    flip_phase_deg: -8.812966561209226
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24536460256013987, 0.10254973839600545]
    - [-0.24536460256013987, -0.10254973839600545]
    - [8.678722905898494e-06, 3.938847146056245e-05]
    - [8.678722905898494e-06, -3.938847146056245e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.688082807677569e-06}
  stable: true
  collocation_multipliers:
  - [-0.24536460256013987, 0.10254973839600545]
  - [-0.24536460256013987, -0.10254973839600545]
  - [8.678722905898494e-06, 3.938847146056245e-05]
  - [8.678722905898494e-06, -3.938847146056245e-05]
  arclength: 2.570673563676522
  newton_iterations: 4
- parameter: 6.685061452406798
  frequency_hz: 6.68506145241
  initial_state: [0.9364532437620334, -0.7076304291750811, 11.791421281317575, 50.37610545929199]
  metrics:
    stroke_amplitude_deg: 55.688039074553
    mean_lift_N: 0.011269047918060136
    mean_lift_gf: 1.1491230866871087
    mean_drag_N: 0.008046526981093833
    lift_to_drag: 1.4004859418899553
    lift_coefficient: 1.5426419529474642
    aero_power_W: 0.022918741888139364
    damping_power_W: 0.0005169081009019033
    input_power_W: 0.02343576094070721
    rotation_amplitude_deg: 65.91861999239624
    alpha_midstroke_deg: 28.387125978697867
    flip_phase_deg: -8.87438096848853
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24668883747330123, 0.10333266745462998]
    - [-0.24668883747330123, -0.10333266745462998]
    - [-2.971153716970182e-06, 3.9706811107816914e-05]
    - [-2.971153716970182e-06, -3.9706811107816914e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.73428903050363e-06}
  stable: true
  collocation_multipliers:
  - [-0.24668883747330123, 0.10333266745462998]
  - [-0.24668883747330123, -0.10333266745462998]
  - [-2.971153716970182e-06, 3.9706811107816914e-05]
  - [-2.971153716970182e-06, -3.9706811107816914e-05]
  arclength: 2.590625063050213
  newton_iterations: 4
- parameter: 6.6941270146866
  frequency_hz: 6.69412701469
  initial_state: [0.9380825522585228, -0.7135830081923078, 11.91812626692018, 50.181961791085996]
  metrics:
    stroke_amplitude_deg: 55.8166948015153
    mean_lift_N: 0.011342086431478365
    mean_lift_gf: 1.1565709423175463
    mean_drag_N: 0.008088042208217034
    lift_to_drag: 1.4023277994216437
    lift_coefficient: 1.5413078653927486
    aero_power_W: 0.023124254859052264
    damping_power_W: 0.0005208729036010149
    input_power_W: 0.023645589019133814
    rotation_amplitude_deg: 65.93071019573172
    alpha_midstroke_deg: 28.376948230481283
    flip_phase_deg: -8.954534966315187
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.2571459773325757, 0.14297816316851747]
    - [-0.2571459773325757, -0.14297816316851747]
    - [-2.2093366406611744e-05, 2.8266124649834827e-05]
    - [-2.2093366406611744e-05, -2.8266124649834827e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.950708354790164e-05}
  stable: true
  collocation_multipliers:
  - [-0.2571459773325757, 0.14297816316851747]
  - [-0.2571459773325757, -0.14297816316851747]
  - [-2.2093366406611744e-05, 2.8266124649834827e-05]
  - [-2.2093366406611744e-05, -2.8266124649834827e-05]
  arclength: 2.6165620122360105
  newton_iterations: 4
- parameter: 6.706309095058257
  frequency_hz: 6.70630909506
  initial_state: [0.9403986875431525, -0.7217794522015148, 12.093985513314136, 49.953769675911424]
  metrics:
    stroke_amplitude_deg: 55.99835975684163
    mean_lift_N: 0.01144294672210337
    mean_lift_gf: 1.1668558296771445
    mean_drag_N: 0.008145507890199893
    lift_to_drag: 1.404816848298769
    lift_coefficient: 1.5393334326689396
    aero_power_W: 0.023408809619715823
    damping_power_W: 0.000526646700476749
    input_power_W: 0.023935129390888252
    rotation_amplitude_deg: 65.94775009124636
    alpha_midstroke_deg: 28.35979496362104
    flip_phase_deg: -9.059863305177403
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.25950915066765, 0.16030706132691452]
    - [-0.25950915066765, -0.16030706132691452]
    - [-3.0124865545532977e-05, 1.5398624139955644e-05]
    - [-3.0124865545532977e-05, -1.5398624139955644e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.365897376116223e-05}
  stable: true
  collocation_multipliers:
  - [-0.25950915066765, 0.16030706132691452]
  - [-0.25950915066765, -0.16030706132691452]
  - [-3.0124865545532977e-05, 1.5398624139955644e-05]
  - [-3.0124865545532977e-05, -1.5398624139955644e-05]
  arclength: 2.6502800461775475
  newton_iterations: 5
- parameter: 6.713734750844931
  frequency_hz: 6.71373475084
  initial_state: [0.9418843223938895, -0.7267510567401719, 12.199708625674978, 49.84218873837694]
  metrics:
    stroke_amplitude_deg: 56.11263591213626
    mean_lift_N: 0.011504549873663486
    mean_lift_gf: 1.1731376029187832
    mean_drag_N: 0.00817905652837396
    lift_to_drag: 1.406586423966268
    lift_coefficient: 1.5379156052446545
    aero_power_W: 0.023578499018514797
    damping_power_W: 0.0005302330191526616
    input_power_W: 0.02410859601413339
    rotation_amplitude_deg: 65.95626613630327
    alpha_midstroke_deg: 28.338216167219556
    flip_phase_deg: -9.12230933141091
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.2573716577637461, 0.1474286023200446]
    - [-0.2573716577637461, -0.1474286023200446]
    - [-3.0997721174877115e-05, 1.5084341622493094e-05]
    - [-3.0997721174877115e-05, -1.5084341622493094e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6421176077655405e-06}
  stable: true
  collocation_multipliers:
  - [-0.2573716577637461, 0.1474286023200446]
  - [-0.2573716577637461, -0.1474286023200446]
  - [-3.0997721174877115e-05, 1.5084341622493094e-05]
  - [-3.0997721174877115e-05, -1.5084341622493094e-05]
  arclength: 2.6721967682395467
  newton_iterations: 4
- parameter: 6.723594640228069
  frequency_hz: 6.72359464023
  initial_state: [0.9439142820580922, -0.7333180922033455, 12.340348154031302, 49.7139443803581]
  metrics:
    stroke_amplitude_deg: 56.26764120152664
    mean_lift_N: 0.011587030060471333
    mean_lift_gf: 1.1815482412925242
    mean_drag_N: 0.008223124154891362
    lift_to_drag: 1.4090788175171864
    lift_coefficient: 1.535904600657151
    aero_power_W: 0.023803780999276394
    damping_power_W: 0.000535102972652052
    input_power_W: 0.02433897815645888
    rotation_amplitude_deg: 65.97054756335842
    alpha_midstroke_deg: 28.296243315405558
    flip_phase_deg: -9.202712104321797
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.2608913585182792, 0.17427716134442944]
    - [-0.2608913585182792, -0.17427716134442944]
    - [-3.203536173025617e-05, 7.074232846930852e-08]
    - [-3.203536173025617e-05, -7.074232846930852e-08]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.869699452027094e-06}
  stable: true
  collocation_multipliers:
  - [-0.2608913585182792, 0.17427716134442944]
  - [-0.2608913585182792, -0.17427716134442944]
  - [-3.203536173025617e-05, 7.074232846930852e-08]
  - [-3.203536173025617e-05, -7.074232846930852e-08]
  arclength: 2.7006885069201454
  newton_iterations: 4
- parameter: 6.736731024432315
  frequency_hz: 6.73673102443
  initial_state: [0.9467368183764956, -0.7420404838336119, 12.529278764140702, 49.57447513252912]
  metrics:
    stroke_amplitude_deg: 56.48113700686704
    mean_lift_N: 0.011698504052220223
    mean_lift_gf: 1.1929154249636953
    mean_drag_N: 0.008281709726029048
    lift_to_drag: 1.4125711283326368
    lift_coefficient: 1.532984006441437
    aero_power_W: 0.024106229810014444
    damping_power_W: 0.0005418430324946862
    input_power_W: 0.02464812287855743
    rotation_amplitude_deg: 65.98684659202351
    alpha_midstroke_deg: 28.227737501727816
    flip_phase_deg: -9.305916711206418
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.26317805994507043, 0.22136021230263347]
    - [-0.26317805994507043, -0.22136021230263347]
    - [-2.064807115110937e-05, 1.982491566907628e-05]
    - [-2.064807115110937e-05, -1.982491566907628e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.030014559152366e-06}
  stable: true
  collocation_multipliers:
  - [-0.26317805994507043, 0.22136021230263347]
  - [-0.26317805994507043, -0.22136021230263347]
  - [-2.064807115110937e-05, 1.982491566907628e-05]
  - [-2.064807115110937e-05, -1.982491566907628e-05]
  arclength: 2.737727767204924
  newton_iterations: 4
- parameter: 6.7546960528971365
  frequency_hz: 6.7546960529
  initial_state: [0.9507647148049366, -0.7538293927421723, 12.791074127911505, 49.4243100644258]
  metrics:
    stroke_amplitude_deg: 56.7835755452351
    mean_lift_N: 0.011853803788651342
    mean_lift_gf: 1.2087515908746964
    mean_drag_N: 0.008361866079838971
    lift_to_drag: 1.4176026828786066
    lift_coefficient: 1.5286681290179058
    aero_power_W: 0.02452590798979718
    damping_power_W: 0.0005513997665666311
    input_power_W: 0.025076704192155543
    rotation_amplitude_deg: 66.01233088748371
    alpha_midstroke_deg: 28.119703256708117
    flip_phase_deg: -9.439304795893333
    flip_duration: 0.198
    floquet_multipliers:
    - [-0.2612283655180141, 0.20160699693139464]
    - [-0.2612283655180141, -0.20160699693139464]
    - [-1.9278934741932966e-05, 2.150772901523284e-05]
    - [-1.9278934741932966e-05, -2.150772901523284e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.406872145734161e-05}
  stable: true
  collocation_multipliers:
  - [-0.2612283655180141, 0.20160699693139464]
  - [-0.2612283655180141, -0.20160699693139464]
  - [-1.9278934741932966e-05, 2.150772901523284e-05]
  - [-1.9278934741932966e-05, -2.150772901523284e-05]
  arclength: 2.7858788055751362
  newton_iterations: 6
- parameter: 6.772184050482029
  frequency_hz: 6.77218405048
  initial_state: [0.9548651704729457, -0.7649013075106323, 13.042482501012497, 49.33282817668854]
  metrics:
    stroke_amplitude_deg: 57.08670815790071
    mean_lift_N: 0.01200593384978733
    mean_lift_gf: 1.2242645398568655
    mean_drag_N: 0.008436621887994902
    lift_to_drag: 1.4230735961832626
    lift_coefficient: 1.5239861174727152
    aero_power_W: 0.02492823322598573
    damping_power_W: 0.0005607683504449669
    input_power_W: 0.02548909748349818
    rotation_amplitude_deg: 66.03364130212765
    alpha_midstroke_deg: 27.95511229358903
    flip_phase_deg: -9.55966388995502
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.2571887062283433, 0.18015502755571486]
    - [-0.2571887062283433, -0.18015502755571486]
    - [-2.2784301384799957e-05, 1.88732754734184e-05]
    - [-2.2784301384799957e-05, -1.88732754734184e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.762670198317511e-06}
  stable: true
  collocation_multipliers:
  - [-0.2571887062283433, 0.18015502755571486]
  - [-0.2571887062283433, -0.18015502755571486]
  - [-2.2784301384799957e-05, 1.88732754734184e-05]
  - [-2.2784301384799957e-05, -1.88732754734184e-05]
  arclength: 2.8340298439453484
  newton_iterations: 5
- parameter: 6.782674329450753
  frequency_hz: 6.78267432945
  initial_state: [0.9573957121357897, -0.771356780981349, 13.193066035360513, 49.294641825581294]
  metrics:
    stroke_amplitude_deg: 57.272377101130694
    mean_lift_N: 0.012098017496813978
    mean_lift_gf: 1.2336544586391864
    mean_drag_N: 0.008480677675811342
    lift_to_drag: 1.426539005405198
    lift_coefficient: 1.5210182736145326
    aero_power_W: 0.02516970372265305
    damping_power_W: 0.0005664398070243912
    input_power_W: 0.025736832745033984
    rotation_amplitude_deg: 66.046678320565
    alpha_midstroke_deg: 27.833863419263167
    flip_phase_deg: -9.627490306224272
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.2570931870717499, 0.16932078618107496]
    - [-0.2570931870717499, -0.16932078618107496]
    - [-2.5036730645201082e-05, 1.5662110943802702e-05]
    - [-2.5036730645201082e-05, -1.5662110943802702e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6779338521181128e-05}
  stable: true
  collocation_multipliers:
  - [-0.2570931870717499, 0.16932078618107496]
  - [-0.2570931870717499, -0.16932078618107496]
  - [-2.5036730645201082e-05, 1.5662110943802702e-05]
  - [-2.5036730645201082e-05, -1.5662110943802702e-05]
  arclength: 2.8653280188859864
  newton_iterations: 4
- parameter: 6.7966707163444635
  frequency_hz: 6.79667071634
  initial_state: [0.9608492528303417, -0.7797470530678746, 13.394249930493913, 49.25778493601363]
  metrics:
    stroke_amplitude_deg: 57.52448722744927
    mean_lift_N: 0.012221953681656019
    mean_lift_gf: 1.2462924323449922
    mean_drag_N: 0.008538966955996577
    lift_to_drag: 1.4313152568265914
    lift_coefficient: 1.5168939978674567
    aero_power_W: 0.02549351290579307
    damping_power_W: 0.0005740747852734493
    input_power_W: 0.02606899076347049
    rotation_amplitude_deg: 66.06670003669514
    alpha_midstroke_deg: 27.666036631985943
    flip_phase_deg: -9.713079541683518
    flip_duration: 0.190375
    floquet_multipliers:
    - [-0.258070223249217, 0.21295035763839013]
    - [-0.258070223249217, -0.21295035763839013]
    - [3.5076328313896897e-06, 2.629196080227601e-05]
    - [3.5076328313896897e-06, -2.629196080227601e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3821508346873844e-05}
  stable: true
  collocation_multipliers:
  - [-0.258070223249217, 0.21295035763839013]
  - [-0.258070223249217, -0.21295035763839013]
  - [3.5076328313896897e-06, 2.629196080227601e-05]
  - [3.5076328313896897e-06, -2.629196080227601e-05]
  arclength: 2.906015646308816
  newton_iterations: 4
- parameter: 6.815735671744664
  frequency_hz: 6.81573567174
  initial_state: [0.9656776238324336, -0.7907381121888131, 13.670081110576955, 49.22119093021709]
  metrics:
    stroke_amplitude_deg: 57.87540142398727
    mean_lift_N: 0.01239312793583042
    mean_lift_gf: 1.2637473485675965
    mean_drag_N: 0.008618491756937295
    lift_to_drag: 1.4379694597787138
    lift_coefficient: 1.5110540285298824
    aero_power_W: 0.025940882432211855
    damping_power_W: 0.0005845913555098845
    input_power_W: 0.026527347843132057
    rotation_amplitude_deg: 66.09288604897576
    alpha_midstroke_deg: 27.396906192740158
    flip_phase_deg: -9.820658613899322
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.2528539546083771, 0.2932987786694412]
    - [-0.2528539546083771, -0.2932987786694412]
    - [0.00018977234470259237, 0.0]
    - [2.55904774167386e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.06461656626787e-05}
  stable: true
  collocation_multipliers:
  - [-0.2528539546083771, 0.2932987786694412]
  - [-0.2528539546083771, -0.2932987786694412]
  - [0.00018977234470259237, 0.0]
  - [2.55904774167386e-06, 0.0]
  arclength: 2.9589095619584938
  newton_iterations: 6
- parameter: 6.834942818247001
  frequency_hz: 6.83494281825
  initial_state: [0.9706135899231946, -0.8012576769407562, 13.953185486706241, 49.17054208381851]
  metrics:
    stroke_amplitude_deg: 58.23499842988087
    mean_lift_N: 0.012568971199287227
    mean_lift_gf: 1.281678371236582
    mean_drag_N: 0.008701030304893297
    lift_to_drag: 1.4445382625800847
    lift_coefficient: 1.505131326619004
    aero_power_W: 0.02640704794074099
    damping_power_W: 0.000595299083281964
    input_power_W: 0.027002875337054214
    rotation_amplitude_deg: 66.11828428265574
    alpha_midstroke_deg: 27.098713350301132
    flip_phase_deg: -9.918625757155013
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.19615391097825421, 0.4328677164171641]
    - [-0.19615391097825421, -0.4328677164171641]
    - [0.0005997323697758981, 0.0]
    - [5.046831903642773e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9565065744425732e-05}
  stable: true
  collocation_multipliers:
  - [-0.19615391097825421, 0.4328677164171641]
  - [-0.19615391097825421, -0.4328677164171641]
  - [0.0005997323697758981, 0.0]
  - [5.046831903642773e-07, 0.0]
  arclength: 3.0118034776081717
  newton_iterations: 5
- parameter: 6.846869772236539
  frequency_hz: 6.84686977224
  initial_state: [0.9737048194003614, -0.8072926627033089, 14.128839697400966, 49.128489837121634]
  metrics:
    stroke_amplitude_deg: 58.45983428716018
    mean_lift_N: 0.01267927877500746
    mean_lift_gf: 1.2929266135742032
    mean_drag_N: 0.008752704444303065
    lift_to_drag: 1.448612695160764
    lift_coefficient: 1.5014394635480524
    aero_power_W: 0.026700934592222093
    damping_power_W: 0.0006018472242577779
    input_power_W: 0.02730216930184192
    rotation_amplitude_deg: 66.13313463446107
    alpha_midstroke_deg: 26.889327447615813
    flip_phase_deg: -9.97246675942395
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.13785227520148635, 0.49441729097291437]
    - [-0.13785227520148635, -0.49441729097291437]
    - [0.0008646028750342072, 0.0]
    - [2.781482347079079e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2434650931173436e-05}
  stable: true
  collocation_multipliers:
  - [-0.13785227520148635, 0.49441729097291437]
  - [-0.13785227520148635, -0.49441729097291437]
  - [0.0008646028750342072, 0.0]
  - [2.781482347079079e-07, 0.0]
  arclength: 3.0461845227804623
  newton_iterations: 4
- parameter: 6.863468196243796
  frequency_hz: 6.86346819624
  initial_state: [0.9778539234617034, -0.8144568602857892, 14.36933233453186, 49.00797180190153]
  metrics:
    stroke_amplitude_deg: 58.7636642761986
    mean_lift_N: 0.012832914339434865
    mean_lift_gf: 1.3085930811678672
    mean_drag_N: 0.008825560316158212
    lift_to_drag: 1.4540622781694459
    lift_coefficient: 1.4966935170000484
    aero_power_W: 0.027115183383338515
    damping_power_W: 0.0006102843122181713
    input_power_W: 0.02772327990564219
    rotation_amplitude_deg: 66.15310703552562
    alpha_midstroke_deg: 26.576494386806736
    flip_phase_deg: -10.03361612524276
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.25614883144480577, 0.24000296220245626]
    - [-0.25614883144480577, -0.24000296220245626]
    - [0.0003114204077569536, 0.0]
    - [1.6004920425386036e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.89152626219795e-05}
  stable: true
  collocation_multipliers:
  - [-0.25614883144480577, 0.24000296220245626]
  - [-0.25614883144480577, -0.24000296220245626]
  - [0.0003114204077569536, 0.0]
  - [1.6004920425386036e-06, 0.0]
  arclength: 3.0908798815044403
  newton_iterations: 4
- parameter: 6.890949148623182
  frequency_hz: 6.89094914862
  initial_state: [0.9819395581875238, -0.8146926428958745, 14.699657323807324, 47.85032873444017]
  metrics:
    stroke_amplitude_deg: 59.0987453640734
    mean_lift_N: 0.013069653777749126
    mean_lift_gf: 1.3327337855179011
    mean_drag_N: 0.008956746997997407
    lift_to_drag: 1.4591964896040162
    lift_coefficient: 1.4950717720093394
    aero_power_W: 0.027808621251452417
    damping_power_W: 0.0006151491806554393
    input_power_W: 0.02842473793811534
    rotation_amplitude_deg: 66.17065208095569
    alpha_midstroke_deg: 26.048220100881156
    flip_phase_deg: -10.046108816235904
    flip_duration: 0.184
    floquet_multipliers:
    - [-0.12527590897610794, 0.05337842463091376]
    - [-0.12527590897610794, -0.05337842463091376]
    - [0.00350807352795555, 0.0]
    - [8.676155396275483e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.403746446462866e-05}
  stable: true
  collocation_multipliers:
  - [-0.12527590897610794, 0.05337842463091376]
  - [-0.12527590897610794, -0.05337842463091376]
  - [0.00350807352795555, 0.0]
  - [8.676155396275483e-07, 0.0]
  arclength: 3.148983847845612
  newton_iterations: 8
- parameter: 6.8959270376691855
  frequency_hz: 6.89592703767
  initial_state: [0.9821985876083358, -0.8143424310396675, 14.758361727086667, 47.461005923775474]
  metrics:
    stroke_amplitude_deg: 59.134611977650955
    mean_lift_N: 0.013110493013121147
    mean_lift_gf: 1.3368982285613484
    mean_drag_N: 0.008983413242765404
    lift_to_drag: 1.459411101195795
    lift_coefficient: 1.4957629655622136
    aero_power_W: 0.02794320947390236
    damping_power_W: 0.0006151301686539028
    input_power_W: 0.02856035602965465
    rotation_amplitude_deg: 66.1732285677067
    alpha_midstroke_deg: 25.97505588113629
    flip_phase_deg: -10.057074345145098
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.1999511736424439, 0.17737543100740763]
    - [-0.1999511736424439, -0.17737543100740763]
    - [0.0014013079905501513, 0.0]
    - [5.609999120608263e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.06009090465806e-05}
  stable: true
  collocation_multipliers:
  - [-0.1999511736424439, 0.17737543100740763]
  - [-0.1999511736424439, -0.17737543100740763]
  - [0.0014013079905501513, 0.0]
  - [5.609999120608263e-07, 0.0]
  arclength: 3.166415037747963
  newton_iterations: 4
- parameter: 6.902701689134298
  frequency_hz: 6.90270168913
  initial_state: [0.9827322939444509, -0.8153806388788362, 14.854387298364724, 46.97206873285246]
  metrics:
    stroke_amplitude_deg: 59.19896275129634
    mean_lift_N: 0.013170268676564316
    mean_lift_gf: 1.3429936498767994
    mean_drag_N: 0.009022836316715467
    lift_to_drag: 1.4596594922336588
    lift_coefficient: 1.4963762308999005
    aero_power_W: 0.028144083851510862
    damping_power_W: 0.0006161976107058743
    input_power_W: 0.028761389797571105
    rotation_amplitude_deg: 66.17842781132235
    alpha_midstroke_deg: 25.854459791383142
    flip_phase_deg: -10.08725570179021
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.17514037186648462, 0.04424900329262426]
    - [-0.17514037186648462, -0.04424900329262426]
    - [-3.259833596082003e-05, 2.4536738493209554e-05]
    - [-3.259833596082003e-05, -2.4536738493209554e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.85355284347868e-05}
  stable: true
  collocation_multipliers:
  - [-0.17514037186648462, 0.04424900329262426]
  - [-0.17514037186648462, -0.04424900329262426]
  - [-3.259833596082003e-05, 2.4536738493209554e-05]
  - [-3.259833596082003e-05, -2.4536738493209554e-05]
  arclength: 3.18907558462102
  newton_iterations: 6
- parameter: 6.9093254841195915
  frequency_hz: 6.90932548412
  initial_state: [0.9834224709863315, -0.8174477299990351, 14.957719882550526, 46.54309215932944]
  metrics:
    stroke_amplitude_deg: 59.27427617892643
    mean_lift_N: 0.013231421123423879
    mean_lift_gf: 1.3492294640293963
    mean_drag_N: 0.009062422546056893
    lift_to_drag: 1.4600313609500517
    lift_coefficient: 1.4966327377801176
    aero_power_W: 0.028348902429669035
    damping_power_W: 0.000618044650451057
    input_power_W: 0.02896588435119429
    rotation_amplitude_deg: 66.18553557992907
    alpha_midstroke_deg: 25.732363190607582
    flip_phase_deg: -10.126697741477063
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.18584984768639679, 0.1105113144517593]
    - [-0.18584984768639679, -0.1105113144517593]
    - [8.96081151028454e-05, 0.0]
    - [1.2766472656895186e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6688986012565424e-05}
  stable: true
  collocation_multipliers:
  - [-0.18584984768639679, 0.1105113144517593]
  - [-0.18584984768639679, -0.1105113144517593]
  - [8.96081151028454e-05, 0.0]
  - [1.2766472656895186e-05, 0.0]
  arclength: 3.2117361314940767
  newton_iterations: 4
- parameter: 6.9183040438838175
  frequency_hz: 6.91830404388
  initial_state: [0.9845083204784406, -0.8208077395327826, 15.088646539585033, 46.0609867316509]
  metrics:
    stroke_amplitude_deg: 59.38089087948212
    mean_lift_N: 0.013311086301020849
    mean_lift_gf: 1.357353051349936
    mean_drag_N: 0.009107496385480342
    lift_to_drag: 1.4615527404701576
    lift_coefficient: 1.496350605460981
    aero_power_W: 0.02859721850790095
    damping_power_W: 0.0006205081564107115
    input_power_W: 0.029218990732578345
    rotation_amplitude_deg: 66.19563834634266
    alpha_midstroke_deg: 25.569446819325808
    flip_phase_deg: -10.186365839629115
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.18267575414599124, 0.23334701903608443]
    - [-0.18267575414599124, -0.23334701903608443]
    - [0.0011272796817475687, 0.0]
    - [5.368709974575631e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.326187301443785e-05}
  stable: true
  collocation_multipliers:
  - [-0.18267575414599124, 0.23334701903608443]
  - [-0.18267575414599124, -0.23334701903608443]
  - [0.0011272796817475687, 0.0]
  - [5.368709974575631e-07, 0.0]
  arclength: 3.2411948424290506
  newton_iterations: 5
- parameter: 6.924129575688277
  frequency_hz: 6.92412957569
  initial_state: [0.9853261008276103, -0.823704106514635, 15.188373053454539, 45.75698669505637]
  metrics:
    stroke_amplitude_deg: 59.461607681858794
    mean_lift_N: 0.013367648685492709
    mean_lift_gf: 1.3631208093990006
    mean_drag_N: 0.009142376055811453
    lift_to_drag: 1.462163512405007
    lift_coefficient: 1.4961113826680312
    aero_power_W: 0.028783055743969256
    damping_power_W: 0.0006229625251743865
    input_power_W: 0.02940480821744447
    rotation_amplitude_deg: 66.20095316230108
    alpha_midstroke_deg: 25.485048426783216
    flip_phase_deg: -10.229654595827359
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.2033928589913844, 0.1179097948046089]
    - [-0.2033928589913844, -0.1179097948046089]
    - [0.00010793277232002634, 0.0]
    - [8.758520198361363e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.115149094749209e-05}
  stable: true
  collocation_multipliers:
  - [-0.2033928589913844, 0.1179097948046089]
  - [-0.2033928589913844, -0.1179097948046089]
  - [0.00010793277232002634, 0.0]
  - [8.758520198361363e-06, 0.0]
  arclength: 3.2603430045367836
  newton_iterations: 4
- parameter: 6.93149739154576
  frequency_hz: 6.93149739155
  initial_state: [0.9864436755569502, -0.8274400838113345, 15.303869981750966, 45.422378552626235]
  metrics:
    stroke_amplitude_deg: 59.564144406495075
    mean_lift_N: 0.013436033046769217
    mean_lift_gf: 1.3700940735897802
    mean_drag_N: 0.009179863266443829
    lift_to_drag: 1.4636419581415159
    lift_coefficient: 1.495407968473694
    aero_power_W: 0.028993413473887297
    damping_power_W: 0.0006258095099173867
    input_power_W: 0.029619298588763936
    rotation_amplitude_deg: 66.20853886958292
    alpha_midstroke_deg: 25.35630306713497
    flip_phase_deg: -10.287166436182858
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.19133178479954444, 0.26452929687746835]
    - [-0.19133178479954444, -0.26452929687746835]
    - [0.0013536734693774413, 0.0]
    - [3.5562204232701475e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5525573816615126e-06}
  stable: true
  collocation_multipliers:
  - [-0.19133178479954444, 0.26452929687746835]
  - [-0.19133178479954444, -0.26452929687746835]
  - [0.0013536734693774413, 0.0]
  - [3.5562204232701475e-07, 0.0]
  arclength: 3.2852356152768367
  newton_iterations: 4
- parameter: 6.941627081586105
  frequency_hz: 6.94162708159
  initial_state: [0.9881018086499256, -0.8331049406824237, 15.469554413323765, 45.01271499596262]
  metrics:
    stroke_amplitude_deg: 59.71421831046627
    mean_lift_N: 0.013532473344450978
    mean_lift_gf: 1.379928247102831
    mean_drag_N: 0.00923206726405246
    lift_to_drag: 1.4658118227911214
    lift_coefficient: 1.4942101797484246
    aero_power_W: 0.029289621835121647
    damping_power_W: 0.0006302273873216452
    input_power_W: 0.02992092105519504
    rotation_amplitude_deg: 66.21993030008979
    alpha_midstroke_deg: 25.2004063911331
    flip_phase_deg: -10.367587839691058
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.2032758209907995, 0.13197002646424152]
    - [-0.2032758209907995, -0.13197002646424152]
    - [2.1757817584161243e-05, 1.937243059544439e-05]
    - [2.1757817584161243e-05, -1.937243059544439e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.582218440968226e-05}
  stable: true
  collocation_multipliers:
  - [-0.2032758209907995, 0.13197002646424152]
  - [-0.2032758209907995, -0.13197002646424152]
  - [2.1757817584161243e-05, 1.937243059544439e-05]
  - [2.1757817584161243e-05, -1.937243059544439e-05]
  arclength: 3.3175960092389056
  newton_iterations: 5
- parameter: 6.948170319050534
  frequency_hz: 6.94817031905
  initial_state: [0.9892394184112222, -0.8371024393869237, 15.585192256541273, 44.75899533534702]
  metrics:
    stroke_amplitude_deg: 59.817985719533226
    mean_lift_N: 0.013597908710585287
    mean_lift_gf: 1.3866007974777612
    mean_drag_N: 0.009269133457290097
    lift_to_drag: 1.4670097019576998
    lift_coefficient: 1.4934139768317218
    aero_power_W: 0.029496501695260226
    damping_power_W: 0.0006336188302910216
    input_power_W: 0.03012891813923265
    rotation_amplitude_deg: 66.22994103903947
    alpha_midstroke_deg: 25.134849326401845
    flip_phase_deg: -10.42013589839483
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.15506043125850982, 0.3261783838201752]
    - [-0.15506043125850982, -0.3261783838201752]
    - [0.0010006970479657666, 0.0]
    - [3.725659814512702e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.990804824255645e-05}
  stable: true
  collocation_multipliers:
  - [-0.15506043125850982, 0.3261783838201752]
  - [-0.15506043125850982, -0.3261783838201752]
  - [0.0010006970479657666, 0.0]
  - [3.725659814512702e-07, 0.0]
  arclength: 3.3386302653142503
  newton_iterations: 4
- parameter: 6.956435959247326
  frequency_hz: 6.95643595925
  initial_state: [0.990814215751588, -0.8423002313835469, 15.721740262697042, 44.49533708379459]
  metrics:
    stroke_amplitude_deg: 59.95279390909612
    mean_lift_N: 0.01367800537496696
    mean_lift_gf: 1.3947683842053056
    mean_drag_N: 0.009309562392199208
    lift_to_drag: 1.469242570029738
    lift_coefficient: 1.4919109613890293
    aero_power_W: 0.02973384131707732
    damping_power_W: 0.0006376937184597231
    input_power_W: 0.030372648439390033
    rotation_amplitude_deg: 66.2385582511669
    alpha_midstroke_deg: 25.058295267896476
    flip_phase_deg: -10.489493992985166
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.20431963465225872, 0.1995294798620752]
    - [-0.20431963465225872, -0.1995294798620752]
    - [0.00022050332127358417, 0.0]
    - [2.6539235078183007e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.665810886437715e-05}
  stable: true
  collocation_multipliers:
  - [-0.20431963465225872, 0.1995294798620752]
  - [-0.20431963465225872, -0.1995294798620752]
  - [0.00022050332127358417, 0.0]
  - [2.6539235078183007e-06, 0.0]
  arclength: 3.3659747982121986
  newton_iterations: 5
- parameter: 6.968130235224286
  frequency_hz: 6.96813023522
  initial_state: [0.992998183167213, -0.8497574018879328, 15.931008004682882, 44.12153483501277]
  metrics:
    stroke_amplitude_deg: 60.14757866748257
    mean_lift_N: 0.013796629802109075
    mean_lift_gf: 1.406864709366509
    mean_drag_N: 0.009373462654464893
    lift_to_drag: 1.4718818766016293
    lift_coefficient: 1.490104638227399
    aero_power_W: 0.030101468018996855
    damping_power_W: 0.0006440236816106763
    input_power_W: 0.03074430888552077
    rotation_amplitude_deg: 66.25307911499421
    alpha_midstroke_deg: 25.08284732837884
    flip_phase_deg: -10.580531368134718
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.20449639685985188, 0.19728261159488564]
    - [-0.20449639685985188, -0.19728261159488564]
    - [0.00013276646901511167, 0.0]
    - [4.26602753448925e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.847265167569055e-05}
  stable: true
  collocation_multipliers:
  - [-0.20449639685985188, 0.19728261159488564]
  - [-0.20449639685985188, -0.19728261159488564]
  - [0.00013276646901511167, 0.0]
  - [4.26602753448925e-06, 0.0]
  arclength: 3.4015226909795313
  newton_iterations: 4
- parameter: 6.974871184710811
  frequency_hz: 6.97487118471
  initial_state: [0.9943854490010298, -0.8541395416422629, 16.043236882082173, 43.959324074333104]
  metrics:
    stroke_amplitude_deg: 60.26337683275322
    mean_lift_N: 0.01386294933794509
    mean_lift_gf: 1.4136274199594245
    mean_drag_N: 0.009404873317605077
    lift_to_drag: 1.4740176576323356
    lift_coefficient: 1.488637303504787
    aero_power_W: 0.030293211957899947
    damping_power_W: 0.0006475490212864176
    input_power_W: 0.03094202393038472
    rotation_amplitude_deg: 66.26195352868353
    alpha_midstroke_deg: 25.02770240051764
    flip_phase_deg: -10.634365505833008
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.20024980200681708, 0.21808980251673168]
    - [-0.20024980200681708, -0.21808980251673168]
    - [0.0001300393471301537, 0.0]
    - [3.947071545938415e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.081669645128184e-05}
  stable: true
  collocation_multipliers:
  - [-0.20024980200681708, 0.21808980251673168]
  - [-0.20024980200681708, -0.21808980251673168]
  - [0.0001300393471301537, 0.0]
  - [3.947071545938415e-06, 0.0]
  arclength: 3.4246288212782976
  newton_iterations: 4
- parameter: 6.984712988103337
  frequency_hz: 6.9847129881
  initial_state: [0.9963794972690525, -0.8607060764049262, 16.224392402354805, 43.69291366631524]
  metrics:
    stroke_amplitude_deg: 60.43778444420859
    mean_lift_N: 0.013965646317412105
    mean_lift_gf: 1.4240995974580621
    mean_drag_N: 0.009459110590262774
    lift_to_drag: 1.4764227761316553
    lift_coefficient: 1.4868234754858087
    aero_power_W: 0.030609730486154438
    damping_power_W: 0.0006533714267194059
    input_power_W: 0.031261582787000315
    rotation_amplitude_deg: 66.27750907010041
    alpha_midstroke_deg: 25.01440052963467
    flip_phase_deg: -10.709606048538015
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [-0.1813588591170871, 0.2693063861084023]
    - [-0.1813588591170871, -0.2693063861084023]
    - [7.713459160204769e-05, 0.0]
    - [5.337325831300496e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.859401662030616e-05}
  stable: true
  collocation_multipliers:
  - [-0.1813588591170871, 0.2693063861084023]
  - [-0.1813588591170871, -0.2693063861084023]
  - [7.713459160204769e-05, 0.0]
  - [5.337325831300496e-06, 0.0]
  arclength: 3.4546667906666935
  newton_iterations: 4
- parameter: 6.996571054091594
  frequency_hz: 6.99657105409
  initial_state: [0.9989998026419761, -0.8687023011873862, 16.431965370635023, 43.462675906601596]
  metrics:
    stroke_amplitude_deg: 60.65520453891936
    mean_lift_N: 0.014087103379901978
    mean_lift_gf: 1.4364847710382218
    mean_drag_N: 0.009516672925766006
    lift_to_drag: 1.480255073363057
    lift_coefficient: 1.4839785781098733
    aero_power_W: 0.03096377867197877
    damping_power_W: 0.0006602290532415246
    input_power_W: 0.03162485501940317
    rotation_amplitude_deg: 66.29209043153709
    alpha_midstroke_deg: 25.03032575232971
    flip_phase_deg: -10.799575941399914
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.2092994872680251, 0.22293066956547863]
    - [-0.2092994872680251, -0.22293066956547863]
    - [1.904852631965083e-05, 9.119968431148998e-06]
    - [1.904852631965083e-05, -9.119968431148998e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6792033745414788e-05}
  stable: true
  collocation_multipliers:
  - [-0.2092994872680251, 0.22293066956547863]
  - [-0.2092994872680251, -0.22293066956547863]
  - [1.904852631965083e-05, 9.119968431148998e-06]
  - [1.904852631965083e-05, -9.119968431148998e-06]
  arclength: 3.493716150871608
  newton_iterations: 5
- parameter: 7.013371106995212
  frequency_hz: 7.013371107
  initial_state: [1.0027168155448731, -0.8799215722504086, 16.739010451143155, 43.14262622142678]
  metrics:
    stroke_amplitude_deg: 60.96907690405997
    mean_lift_N: 0.014264298414092356
    mean_lift_gf: 1.4545536359605324
    mean_drag_N: 0.009603299208430907
    lift_to_drag: 1.4853539501892719
    lift_coefficient: 1.480096760002865
    aero_power_W: 0.03149269443459443
    damping_power_W: 0.0006703571268674821
    input_power_W: 0.032163448964925345
    rotation_amplitude_deg: 66.31183201179319
    alpha_midstroke_deg: 25.016019482509474
    flip_phase_deg: -10.918117103781478
    flip_duration: 0.1795
    floquet_multipliers:
    - [-0.19400577345738013, 0.2472161775761756]
    - [-0.19400577345738013, -0.2472161775761756]
    - [-2.5956559038584342e-06, 1.9760592431192876e-05]
    - [-2.5956559038584342e-06, -1.9760592431192876e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2355747788893706e-05}
  stable: true
  collocation_multipliers:
  - [-0.19400577345738013, 0.2472161775761756]
  - [-0.19400577345738013, -0.2472161775761756]
  - [-2.5956559038584342e-06, 1.9760592431192876e-05]
  - [-2.5956559038584342e-06, -1.9760592431192876e-05]
  arclength: 3.5444803191379974
  newton_iterations: 5
- parameter: 7.023286101738838
  frequency_hz: 7.02328610174
  initial_state: [1.0050998862494094, -0.8866374047443749, 16.91988922603762, 43.011700819531555]
  metrics:
    stroke_amplitude_deg: 61.16408779726181
    mean_lift_N: 0.014370237041511169
    mean_lift_gf: 1.4653563695564917
    mean_drag_N: 0.009652723812530664
    lift_to_drag: 1.4887235272241472
    lift_coefficient: 1.4774159270666989
    aero_power_W: 0.031802076177733035
    damping_power_W: 0.0006766338682547777
    input_power_W: 0.032479378059803596
    rotation_amplitude_deg: 66.3290851128573
    alpha_midstroke_deg: 25.013403764835953
    flip_phase_deg: -10.985465318560856
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.07892510877818046, 0.3889254906193926]
    - [-0.07892510877818046, -0.3889254906193926]
    - [0.00011408303659846484, 0.0]
    - [2.1122675185540817e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0567321657235472e-05}
  stable: true
  collocation_multipliers:
  - [-0.07892510877818046, 0.3889254906193926]
  - [-0.07892510877818046, -0.3889254906193926]
  - [0.00011408303659846484, 0.0]
  - [2.1122675185540817e-06, 0.0]
  arclength: 3.5774770285111503
  newton_iterations: 4
- parameter: 7.037483643458542
  frequency_hz: 7.03748364346
  initial_state: [1.0083860222552503, -0.8958442654046369, 17.184760204720643, 42.798901615317575]
  metrics:
    stroke_amplitude_deg: 61.43966899745979
    mean_lift_N: 0.014523842721949783
    mean_lift_gf: 1.4810197898313677
    mean_drag_N: 0.009726297770605475
    lift_to_drag: 1.4932549942942632
    lift_coefficient: 1.473878137709752
    aero_power_W: 0.03226028030442736
    damping_power_W: 0.0006854344477922043
    input_power_W: 0.03294568328174939
    rotation_amplitude_deg: 66.34400289675003
    alpha_midstroke_deg: 24.988186294367512
    flip_phase_deg: -11.074226960190861
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.16856266975893328, 0.2996851803295734]
    - [-0.16856266975893328, -0.2996851803295734]
    - [-6.596634136940025e-06, 1.614172990909658e-05]
    - [-6.596634136940025e-06, -1.614172990909658e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.55222871072339e-07}
  stable: true
  collocation_multipliers:
  - [-0.16856266975893328, 0.2996851803295734]
  - [-0.16856266975893328, -0.2996851803295734]
  - [-6.596634136940025e-06, 1.614172990909658e-05]
  - [-6.596634136940025e-06, -1.614172990909658e-05]
  arclength: 3.6203727506962493
  newton_iterations: 4
- parameter: 7.055608884905763
  frequency_hz: 7.05560888491
  initial_state: [1.0128857603122758, -0.9072755492546941, 17.521810364872202, 42.62491821965437]
  metrics:
    stroke_amplitude_deg: 61.80695067860129
    mean_lift_N: 0.014722583504454862
    mean_lift_gf: 1.5012857096414027
    mean_drag_N: 0.009817965417670707
    lift_to_drag: 1.4995554453631155
    lift_coefficient: 1.468767199046973
    aero_power_W: 0.03284304456342764
    damping_power_W: 0.0006969346250655015
    input_power_W: 0.033540106823465074
    rotation_amplitude_deg: 66.36771442685519
    alpha_midstroke_deg: 24.97969688475929
    flip_phase_deg: -11.176174894789916
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.1761014642071319, 0.2869572987261435]
    - [-0.1761014642071319, -0.2869572987261435]
    - [1.039934986263521e-05, 1.363958288975011e-05]
    - [1.039934986263521e-05, -1.363958288975011e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.805443214734608e-06}
  stable: true
  collocation_multipliers:
  - [-0.1761014642071319, 0.2869572987261435]
  - [-0.1761014642071319, -0.2869572987261435]
  - [1.039934986263521e-05, 1.363958288975011e-05]
  - [1.039934986263521e-05, -1.363958288975011e-05]
  arclength: 3.676137189536878
  newton_iterations: 5
- parameter: 7.067479682753426
  frequency_hz: 7.06747968275
  initial_state: [1.0157242630680101, -0.9139760799981252, 17.739380092487377, 42.50372313662924]
  metrics:
    stroke_amplitude_deg: 62.040891821549444
    mean_lift_N: 0.014852585394555133
    mean_lift_gf: 1.5145422131467048
    mean_drag_N: 0.009877388714716856
    lift_to_drag: 1.5036955437853188
    lift_coefficient: 1.4656471495893117
    aero_power_W: 0.033224976497763334
    damping_power_W: 0.0007039798334035862
    input_power_W: 0.033929738539134245
    rotation_amplitude_deg: 66.38346461203314
    alpha_midstroke_deg: 24.979705274596004
    flip_phase_deg: -11.232564986325947
    flip_duration: 0.17175
    floquet_multipliers:
    - [-0.18808549470009173, 0.27220025856382474]
    - [-0.18808549470009173, -0.27220025856382474]
    - [1.6071893268353155e-05, 5.609619453500615e-06]
    - [1.6071893268353155e-05, -5.609619453500615e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3053757588578867e-05}
  stable: true
  collocation_multipliers:
  - [-0.18808549470009173, 0.27220025856382474]
  - [-0.18808549470009173, -0.27220025856382474]
  - [1.6071893268353155e-05, 5.609619453500615e-06]
  - [1.6071893268353155e-05, -5.609619453500615e-06]
  arclength: 3.712384074783287
  newton_iterations: 3
- parameter: 7.083445566448288
  frequency_hz: 7.08344556645
  initial_state: [1.0194980012763604, -0.9211917659667699, 18.028300389061403, 42.33813592150456]
  metrics:
    stroke_amplitude_deg: 62.35159069394275
    mean_lift_N: 0.015029393829106952
    mean_lift_gf: 1.5325716558770786
    mean_drag_N: 0.009961321277271376
    lift_to_drag: 1.5087751324113332
    lift_coefficient: 1.4617390162712942
    aero_power_W: 0.03375007582918614
    damping_power_W: 0.0007128405956044316
    input_power_W: 0.034462837700724766
    rotation_amplitude_deg: 66.40293368309004
    alpha_midstroke_deg: 24.97137000521496
    flip_phase_deg: -11.283639671112352
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.18329820348831588, 0.2631006660116118]
    - [-0.18329820348831588, -0.2631006660116118]
    - [0.0005883430260509827, 0.0]
    - [4.918811798286844e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2843175739041268e-06}
  stable: true
  collocation_multipliers:
  - [-0.18329820348831588, 0.2631006660116118]
  - [-0.18329820348831588, -0.2631006660116118]
  - [0.0005883430260509827, 0.0]
  - [4.918811798286844e-07, 0.0]
  arclength: 3.759505025603618
  newton_iterations: 4
- parameter: 7.094658150576951
  frequency_hz: 7.09465815058
  initial_state: [1.0215098036649177, -0.922203631895162, 18.204766381559494, 42.086221887240974]
  metrics:
    stroke_amplitude_deg: 62.52588372072738
    mean_lift_N: 0.01514799177272855
    mean_lift_gf: 1.5446652804707572
    mean_drag_N: 0.0100216536026611
    lift_to_drag: 1.5115261785446494
    lift_coefficient: 1.460444326881789
    aero_power_W: 0.03410804393824603
    damping_power_W: 0.0007163406014377731
    input_power_W: 0.034825301836405614
    rotation_amplitude_deg: 66.41321231033335
    alpha_midstroke_deg: 24.950135908030727
    flip_phase_deg: -11.279581291598694
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.2111750214827467, 0.22007833549116376]
    - [-0.2111750214827467, -0.22007833549116376]
    - [0.005450011570222925, 0.0]
    - [5.63858921409575e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.633995036491877e-05}
  stable: true
  collocation_multipliers:
  - [-0.2111750214827467, 0.22007833549116376]
  - [-0.2111750214827467, -0.22007833549116376]
  - [0.005450011570222925, 0.0]
  - [5.63858921409575e-08, 0.0]
  arclength: 3.7901336436368336
  newton_iterations: 4
- parameter: 7.109061201453754
  frequency_hz: 7.10906120145
  initial_state: [1.0225160250590686, -0.9174398702323272, 18.397773421615412, 41.2011735350465]
  metrics:
    stroke_amplitude_deg: 62.65633718691378
    mean_lift_N: 0.015290300278397218
    mean_lift_gf: 1.5591767095182574
    mean_drag_N: 0.010110256250636076
    lift_to_drag: 1.5123553646264154
    lift_coefficient: 1.4620898880620632
    aero_power_W: 0.0345802420844751
    damping_power_W: 0.0007163263876611584
    input_power_W: 0.03529745332602538
    rotation_amplitude_deg: 66.41888987639041
    alpha_midstroke_deg: 24.931415174319433
    flip_phase_deg: -11.242477012627665
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.2003641680270032, 0.10223803489605053]
    - [-0.2003641680270032, -0.10223803489605053]
    - [0.002491365691258375, 0.0]
    - [2.1747504259335942e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5068490946096447e-05}
  stable: true
  collocation_multipliers:
  - [-0.2003641680270032, 0.10223803489605053]
  - [-0.2003641680270032, -0.10223803489605053]
  - [0.002491365691258375, 0.0]
  - [2.1747504259335942e-07, 0.0]
  arclength: 3.8299508470800134
  newton_iterations: 8
- parameter: 7.115695002590146
  frequency_hz: 7.11569500259
  initial_state: [1.022946779923239, -0.916704109137723, 18.497346593753647, 40.70448045904946]
  metrics:
    stroke_amplitude_deg: 62.72034428530848
    mean_lift_N: 0.015357030318735379
    mean_lift_gf: 1.5659812799208066
    mean_drag_N: 0.010152243281197734
    lift_to_drag: 1.5126735927592545
    lift_coefficient: 1.4627439010705665
    aero_power_W: 0.034810346958644406
    damping_power_W: 0.0007170169080533357
    input_power_W: 0.035527551050915686
    rotation_amplitude_deg: 66.42352221871812
    alpha_midstroke_deg: 24.966842345061053
    flip_phase_deg: -11.251866340849663
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.18798167439130575, 0.16122165890147497]
    - [-0.18798167439130575, -0.16122165890147497]
    - [3.509903975761842e-05, 0.0]
    - [1.250428617006138e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2687059030903e-06}
  stable: true
  collocation_multipliers:
  - [-0.18798167439130575, 0.16122165890147497]
  - [-0.18798167439130575, -0.16122165890147497]
  - [3.509903975761842e-05, 0.0]
  - [1.250428617006138e-05, 0.0]
  arclength: 3.8538411691459213
  newton_iterations: 4
- parameter: 7.124110637163896
  frequency_hz: 7.12411063716
  initial_state: [1.0236914912521342, -0.9173660578077967, 18.63184652505876, 40.10388035270948]
  metrics:
    stroke_amplitude_deg: 62.81572864928197
    mean_lift_N: 0.015443272681660156
    mean_lift_gf: 1.574775553492799
    mean_drag_N: 0.010203212152044196
    lift_to_drag: 1.5135696927134974
    lift_coefficient: 1.4630319028189052
    aero_power_W: 0.03510311578975124
    damping_power_W: 0.0007187800485162728
    input_power_W: 0.03582230628688958
    rotation_amplitude_deg: 66.42998661225212
    alpha_midstroke_deg: 24.928851541449195
    flip_phase_deg: -11.28342367077076
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.17810989260547866, 0.165248604492774]
    - [-0.17810989260547866, -0.165248604492774]
    - [5.229998458696842e-05, 0.0]
    - [8.52951281006638e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1457906109644133e-05}
  stable: true
  collocation_multipliers:
  - [-0.17810989260547866, 0.165248604492774]
  - [-0.17810989260547866, -0.165248604492774]
  - [5.229998458696842e-05, 0.0]
  - [8.52951281006638e-06, 0.0]
  arclength: 3.884898587831602
  newton_iterations: 5
- parameter: 7.134998678417072
  frequency_hz: 7.13499867842
  initial_state: [1.0249401096279276, -0.9202290137467776, 18.820233848774414, 39.3929879750058]
  metrics:
    stroke_amplitude_deg: 62.96040927697389
    mean_lift_N: 0.015558695109493143
    mean_lift_gf: 1.586545365593056
    mean_drag_N: 0.01026846105377775
    lift_to_drag: 1.515192493598554
    lift_coefficient: 1.4627256007029563
    aero_power_W: 0.03549149546114943
    damping_power_W: 0.0007224044165596941
    input_power_W: 0.036214216791471965
    rotation_amplitude_deg: 66.44330264803102
    alpha_midstroke_deg: 24.92643034515145
    flip_phase_deg: -11.34459979137475
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.17164288552214513, 0.1384816943243322]
    - [-0.17164288552214513, -0.1384816943243322]
    - [-2.1694701001690393e-05, 7.340259875783972e-06]
    - [-2.1694701001690393e-05, -7.340259875783972e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.751087029342263e-06}
  stable: true
  collocation_multipliers:
  - [-0.17164288552214513, 0.1384816943243322]
  - [-0.17164288552214513, -0.1384816943243322]
  - [-2.1694701001690393e-05, 7.340259875783972e-06]
  - [-2.1694701001690393e-05, -7.340259875783972e-06]
  arclength: 3.9252732321229864
  newton_iterations: 5
- parameter: 7.149872937267116
  frequency_hz: 7.14987293727
  initial_state: [1.027002535233572, -0.9263140820455641, 19.09365727284005, 38.54184004627879]
  metrics:
    stroke_amplitude_deg: 63.18385442187989
    mean_lift_N: 0.01572117497383249
    mean_lift_gf: 1.6031137007879848
    mean_drag_N: 0.010355733441262716
    lift_to_drag: 1.5181131363608704
    lift_coefficient: 1.4614659225055795
    aero_power_W: 0.03603089030595097
    damping_power_W: 0.0007287544009562648
    input_power_W: 0.03676128040373068
    rotation_amplitude_deg: 66.45438417811428
    alpha_midstroke_deg: 24.943378941059517
    flip_phase_deg: -11.445413958601273
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13036029087916623, 0.2805474461173356]
    - [-0.13036029087916623, -0.2805474461173356]
    - [0.0014054180710267828, 0.0]
    - [1.8048316715223462e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.449509934048757e-05}
  stable: true
  collocation_multipliers:
  - [-0.13036029087916623, 0.2805474461173356]
  - [-0.13036029087916623, -0.2805474461173356]
  - [0.0014054180710267828, 0.0]
  - [1.8048316715223462e-07, 0.0]
  arclength: 3.977760269701786
  newton_iterations: 6
- parameter: 7.164554428231684
  frequency_hz: 7.16455442823
  initial_state: [1.0293392077192667, -0.9338998998113764, 19.37887927671126, 37.795301665345654]
  metrics:
    stroke_amplitude_deg: 63.42716098531798
    mean_lift_N: 0.01588702439141308
    mean_lift_gf: 1.620025634789972
    mean_drag_N: 0.010442518887116932
    lift_to_drag: 1.5213785642287037
    lift_coefficient: 1.4595743258355358
    aero_power_W: 0.036579952215685455
    damping_power_W: 0.0007363863505572554
    input_power_W: 0.03731735297015419
    rotation_amplitude_deg: 66.47202194172131
    alpha_midstroke_deg: 24.954257167194598
    flip_phase_deg: -11.555390886279763
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.07761925736107574, 0.33905158887065184]
    - [-0.07761925736107574, -0.33905158887065184]
    - [0.0026192844299300373, 0.0]
    - [7.024123869712319e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7183168974833895e-05}
  stable: true
  collocation_multipliers:
  - [-0.07761925736107574, 0.33905158887065184]
  - [-0.07761925736107574, -0.33905158887065184]
  - [0.0026192844299300373, 0.0]
  - [7.024123869712319e-08, 0.0]
  arclength: 4.030247307280586
  newton_iterations: 5
- parameter: 7.1852147122200165
  frequency_hz: 7.18521471222
  initial_state: [1.0329868594102887, -0.9459836336147682, 19.792864841528985, 36.89856828290317]
  metrics:
    stroke_amplitude_deg: 63.794530615475296
    mean_lift_N: 0.016126127777096693
    mean_lift_gf: 1.6444073946859217
    mean_drag_N: 0.010562710804683389
    lift_to_drag: 1.5267035210266806
    lift_coefficient: 1.456117006486826
    aero_power_W: 0.03736201471118997
    damping_power_W: 0.0007483084092547662
    input_power_W: 0.03811145683366504
    rotation_amplitude_deg: 66.50172842514046
    alpha_midstroke_deg: 24.90098738228807
    flip_phase_deg: -11.713278180384478
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18723850927099295, 0.09450820528133551]
    - [-0.18723850927099295, -0.09450820528133551]
    - [0.00021776913585951863, 0.0]
    - [2.213281785068304e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9747307358428136e-05}
  stable: true
  collocation_multipliers:
  - [-0.18723850927099295, 0.09450820528133551]
  - [-0.18723850927099295, -0.09450820528133551]
  - [0.00021776913585951863, 0.0]
  - [2.213281785068304e-06, 0.0]
  arclength: 4.098480456133026
  newton_iterations: 5
- parameter: 7.214668106433255
  frequency_hz: 7.21466810643
  initial_state: [1.038664669276879, -0.9645248475597344, 20.40515222324557, 35.85909919709114]
  metrics:
    stroke_amplitude_deg: 64.35414634010036
    mean_lift_N: 0.016478095551416633
    mean_lift_gf: 1.6802981192779014
    mean_drag_N: 0.01073266829867068
    lift_to_drag: 1.5353214217435163
    lift_coefficient: 1.4502197192151585
    aero_power_W: 0.03850420227956247
    damping_power_W: 0.0007667348557213077
    input_power_W: 0.0392738331041337
    rotation_amplitude_deg: 66.53912876966282
    alpha_midstroke_deg: 24.888748160838528
    flip_phase_deg: -11.928176820784612
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.17016782773450306, 0.20364249922366068]
    - [-0.17016782773450306, -0.20364249922366068]
    - [0.00015797190264075513, 0.0]
    - [1.7335505184605291e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.373787127538088e-05}
  stable: true
  collocation_multipliers:
  - [-0.17016782773450306, 0.20364249922366068]
  - [-0.17016782773450306, -0.20364249922366068]
  - [0.00015797190264075513, 0.0]
  - [1.7335505184605291e-06, 0.0]
  arclength: 4.1871835496411975
  newton_iterations: 5
- parameter: 7.225037033155815
  frequency_hz: 7.22503703316
  initial_state: [1.0407667233862425, -0.9714104066447453, 20.638546400803214, 35.520772932764665]
  metrics:
    stroke_amplitude_deg: 64.56491689836749
    mean_lift_N: 0.016609155726636696
    mean_lift_gf: 1.6936625378326642
    mean_drag_N: 0.01079904784660155
    lift_to_drag: 1.5380203849975145
    lift_coefficient: 1.4480607447148774
    aero_power_W: 0.038943666202937585
    damping_power_W: 0.0007741428001239764
    input_power_W: 0.03971571983452475
    rotation_amplitude_deg: 66.55169666241063
    alpha_midstroke_deg: 24.935851063534525
    flip_phase_deg: -12.000058154910791
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.09994736018771191, 0.298912725190916]
    - [-0.09994736018771191, -0.298912725190916]
    - [0.00013060133967553801, 0.0]
    - [1.3978960519049348e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.260306361095064e-05}
  stable: true
  collocation_multipliers:
  - [-0.09994736018771191, 0.298912725190916]
  - [-0.09994736018771191, -0.298912725190916]
  - [0.00013060133967553801, 0.0]
  - [1.3978960519049348e-06, 0.0]
  arclength: 4.216012055031353
  newton_iterations: 5
- parameter: 7.235999611194402
  frequency_hz: 7.23599961119
  initial_state: [1.0431412374856717, -0.9786445478116893, 20.874612058620624, 35.24738647857498]
  metrics:
    stroke_amplitude_deg: 64.79082404718832
    mean_lift_N: 0.01674528123919683
    mean_lift_gf: 1.7075434770484141
    mean_drag_N: 0.010861796175612138
    lift_to_drag: 1.5416677838969959
    lift_coefficient: 1.445376336551785
    aero_power_W: 0.03938038769767334
    damping_power_W: 0.0007815691831026926
    input_power_W: 0.0401612812049454
    rotation_amplitude_deg: 66.56476900940406
    alpha_midstroke_deg: 24.880468692983985
    flip_phase_deg: -12.072325158153815
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.010894577715746919, 0.3992363690288142]
    - [0.010894577715746919, -0.3992363690288142]
    - [-7.939017544434084e-06, 6.975780512326162e-06]
    - [-7.939017544434084e-06, -6.975780512326162e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6824060646426178e-05}
  stable: true
  collocation_multipliers:
  - [0.010894577715746919, 0.3992363690288142]
  - [0.010894577715746919, -0.3992363690288142]
  - [-7.939017544434084e-06, 6.975780512326162e-06]
  - [-7.939017544434084e-06, -6.975780512326162e-06]
  arclength: 4.253489112038555
  newton_iterations: 5
- parameter: 7.254698761601408
  frequency_hz: 7.2546987616
  initial_state: [1.0470179363985135, -0.9900945687271789, 21.28502602906529, 34.78740966876936]
  metrics:
    stroke_amplitude_deg: 65.1714792848222
    mean_lift_N: 0.016981313819253115
    mean_lift_gf: 1.7316121019158546
    mean_drag_N: 0.010974411236458521
    lift_to_drag: 1.5473553390125228
    lift_coefficient: 1.4412188497875622
    aero_power_W: 0.04015346438863825
    damping_power_W: 0.0007941589139696639
    input_power_W: 0.04094421482694397
    rotation_amplitude_deg: 66.59218927233132
    alpha_midstroke_deg: 24.90929594880362
    flip_phase_deg: -12.179368577881927
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.027106924929921818, 0.36002272996262163]
    - [-0.027106924929921818, -0.36002272996262163]
    - [0.00023242033097931115, 0.0]
    - [5.470413651719541e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.324681956541144e-05}
  stable: true
  collocation_multipliers:
  - [-0.027106924929921818, 0.36002272996262163]
  - [-0.027106924929921818, -0.36002272996262163]
  - [0.00023242033097931115, 0.0]
  - [5.470413651719541e-07, 0.0]
  arclength: 4.302209286147918
  newton_iterations: 7
- parameter: 7.263265209133377
  frequency_hz: 7.26326520913
  initial_state: [1.049062591399523, -0.9949208473070181, 21.456185318467462, 34.72541050391759]
  metrics:
    stroke_amplitude_deg: 65.35119649526371
    mean_lift_N: 0.017086198873533007
    mean_lift_gf: 1.742307400950682
    mean_drag_N: 0.01101652233926477
    lift_to_drag: 1.5509612151045953
    lift_coefficient: 1.4387559646322383
    aero_power_W: 0.04046668693513965
    damping_power_W: 0.0007992405963086163
    input_power_W: 0.041270278302890984
    rotation_amplitude_deg: 66.59802568453946
    alpha_midstroke_deg: 24.8985698898408
    flip_phase_deg: -12.216842302367125
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.15998350150757254, 0.17551607204262865]
    - [-0.15998350150757254, -0.17551607204262865]
    - [0.0010303653971730337, 0.0]
    - [2.7164128492342194e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010542142242870658}
  stable: true
  collocation_multipliers:
  - [-0.15998350150757254, 0.17551607204262865]
  - [-0.15998350150757254, -0.17551607204262865]
  - [0.0010303653971730337, 0.0]
  - [2.7164128492342194e-07, 0.0]
  arclength: 4.331441390613536
  newton_iterations: 5
- parameter: 7.270417129606857
  frequency_hz: 7.27041712961
  initial_state: [1.0504381996407337, -0.998404384837022, 21.619331271361297, 34.559555742254155]
  metrics:
    stroke_amplitude_deg: 65.49407152982066
    mean_lift_N: 0.017180020220341038
    mean_lift_gf: 1.7518745157970395
    mean_drag_N: 0.011065445493766736
    lift_to_drag: 1.5525827884669168
    lift_coefficient: 1.4375190380352068
    aero_power_W: 0.040786894141672594
    damping_power_W: 0.0008039236124727802
    input_power_W: 0.04158994357120495
    rotation_amplitude_deg: 66.60802881302533
    alpha_midstroke_deg: 24.85966263637629
    flip_phase_deg: -12.242790959197396
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.025946147136053338, 0.4129504479053658]
    - [-0.025946147136053338, -0.4129504479053658]
    - [0.001303650483263664, 0.0]
    - [6.861979994557664e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.101909416946589e-05}
  stable: true
  collocation_multipliers:
  - [-0.025946147136053338, 0.4129504479053658]
  - [-0.025946147136053338, -0.4129504479053658]
  - [0.001303650483263664, 0.0]
  - [6.861979994557664e-08, 0.0]
  arclength: 4.350442258516188
  newton_iterations: 5
- parameter: 7.282688233452054
  frequency_hz: 7.28268823345
  initial_state: [1.052548348411214, -1.0012258587211358, 21.854984167249942, 34.37680032877858]
  metrics:
    stroke_amplitude_deg: 65.70501682326142
    mean_lift_N: 0.01732934579022289
    mean_lift_gf: 1.7671014862591088
    mean_drag_N: 0.01113725809506405
    lift_to_drag: 1.5559795456211192
    lift_coefficient: 1.4358670852725022
    aero_power_W: 0.041262863458505675
    damping_power_W: 0.0008089366678917614
    input_power_W: 0.04207458302931166
    rotation_amplitude_deg: 66.61953498716817
    alpha_midstroke_deg: 24.87950046672593
    flip_phase_deg: -12.251688551722077
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.06970296810945478, 0.07304099794223458]
    - [-0.06970296810945478, -0.07304099794223458]
    - [0.04867264867084928, 0.0]
    - [2.9575263084430487e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.61421388843723e-05}
  stable: true
  collocation_multipliers:
  - [-0.06970296810945478, 0.07304099794223458]
  - [-0.06970296810945478, -0.07304099794223458]
  - [0.04867264867084928, 0.0]
  - [2.9575263084430487e-08, 0.0]
  arclength: 4.375143386789635
  newton_iterations: 8
- parameter: 7.290156425127598
  frequency_hz: 7.29015642513
  initial_state: [1.053329664616571, -0.9999713789077619, 21.991805882322357, 34.17391991335516]
  metrics:
    stroke_amplitude_deg: 65.80415063547579
    mean_lift_N: 0.017420012164847995
    mean_lift_gf: 1.776346883476824
    mean_drag_N: 0.011190645714491264
    lift_to_drag: 1.5566583563886798
    lift_coefficient: 1.436087014529313
    aero_power_W: 0.0415747096971467
    damping_power_W: 0.0008105095807194132
    input_power_W: 0.042384205866106195
    rotation_amplitude_deg: 66.62568301862734
    alpha_midstroke_deg: 24.854366094321886
    flip_phase_deg: -12.227672676757187
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.10522681415975324, 0.3474092477199135]
    - [-0.10522681415975324, -0.3474092477199135]
    - [0.016832844512103876, 0.0]
    - [6.475298168221071e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3910127350799292e-05}
  stable: true
  collocation_multipliers:
  - [-0.10522681415975324, 0.3474092477199135]
  - [-0.10522681415975324, -0.3474092477199135]
  - [0.016832844512103876, 0.0]
  - [6.475298168221071e-09, 0.0]
  arclength: 4.389964063753704
  newton_iterations: 7
- parameter: 7.29301383022982
  frequency_hz: 7.29301383023
  initial_state: [1.0534970193602893, -0.998814698573555, 22.042182207735557, 34.05272791427758]
  metrics:
    stroke_amplitude_deg: 65.83451525343838
    mean_lift_N: 0.017454440829027904
    mean_lift_gf: 1.7798576301823663
    mean_drag_N: 0.011213309788760182
    lift_to_drag: 1.556582414812405
    lift_coefficient: 1.4364719596582973
    aero_power_W: 0.0416987749361166
    damping_power_W: 0.0008107782024887337
    input_power_W: 0.042505597436651006
    rotation_amplitude_deg: 66.62700648971638
    alpha_midstroke_deg: 24.853572913852844
    flip_phase_deg: -12.213849503640816
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.1050710279017267, 0.1496117172651219]
    - [-0.1050710279017267, -0.1496117172651219]
    - [0.004478571199119411, 0.0]
    - [9.455569765009981e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.306308328508731e-05}
  stable: true
  collocation_multipliers:
  - [-0.1050710279017267, 0.1496117172651219]
  - [-0.1050710279017267, -0.1496117172651219]
  - [0.004478571199119411, 0.0]
  - [9.455569765009981e-08, 0.0]
  arclength: 4.398856469932144
  newton_iterations: 3
- parameter: 7.296843839347542
  frequency_hz: 7.29684383935
  initial_state: [1.0536485765544903, -0.9965842252486881, 22.09285237015602, 33.871084788917166]
  metrics:
    stroke_amplitude_deg: 65.86383264877014
    mean_lift_N: 0.017495042737783472
    mean_lift_gf: 1.7839978726459567
    mean_drag_N: 0.011237218755901682
    lift_to_drag: 1.556883702081108
    lift_coefficient: 1.437022198994776
    aero_power_W: 0.041832431048367
    damping_power_W: 0.0008101505440064399
    input_power_W: 0.04264115337432598
    rotation_amplitude_deg: 66.62899047879047
    alpha_midstroke_deg: 24.89836173164569
    flip_phase_deg: -12.193670698715945
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.0117368498755059, 0.04388456409997954]
    - [-0.0117368498755059, -0.04388456409997954]
    - [0.036980251422419175, 0.0]
    - [1.7921498203469912e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.349388875395511e-05}
  stable: true
  collocation_multipliers:
  - [-0.0117368498755059, 0.04388456409997954]
  - [-0.0117368498755059, -0.04388456409997954]
  - [0.036980251422419175, 0.0]
  - [1.7921498203469912e-07, 0.0]
  arclength: 4.410416597964118
  newton_iterations: 3
- parameter: 7.301242258829054
  frequency_hz: 7.30124225883
  initial_state: [1.0538153357295543, -0.9941503596682576, 22.1442643104837, 33.61428764090654]
  metrics:
    stroke_amplitude_deg: 65.89458896414382
    mean_lift_N: 0.017538874125697476
    mean_lift_gf: 1.7884674303352803
    mean_drag_N: 0.011260534232452594
    lift_to_drag: 1.5575525782028043
    lift_coefficient: 1.4375443703106945
    aero_power_W: 0.04196969246114921
    damping_power_W: 0.000809166756377892
    input_power_W: 0.04278441717630489
    rotation_amplitude_deg: 66.62401071753494
    alpha_midstroke_deg: 24.866214618082747
    flip_phase_deg: -12.179063355167633
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.09651450630706357, 0.08699949670959982]
    - [-0.09651450630706357, -0.08699949670959982]
    - [0.0019601788700870006, 0.0]
    - [4.178388269656879e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012990614678436336}
  stable: true
  collocation_multipliers:
  - [-0.09651450630706357, 0.08699949670959982]
  - [-0.09651450630706357, -0.08699949670959982]
  - [0.0019601788700870006, 0.0]
  - [4.178388269656879e-07, 0.0]
  arclength: 4.425444764405683
  newton_iterations: 4
- parameter: 7.306197155998347
  frequency_hz: 7.306197156
  initial_state: [1.0540974433111272, -0.9939620164988808, 22.258620927956432, 33.236846843658896]
  metrics:
    stroke_amplitude_deg: 65.96145632208815
    mean_lift_N: 0.017605109395455835
    mean_lift_gf: 1.7952215481796368
    mean_drag_N: 0.011307787742469683
    lift_to_drag: 1.556901296381319
    lift_coefficient: 1.4380965793871243
    aero_power_W: 0.04223584758025955
    damping_power_W: 0.0008113890371475021
    input_power_W: 0.04303952077407157
    rotation_amplitude_deg: 66.63377515244326
    alpha_midstroke_deg: 24.8427962601118
    flip_phase_deg: -12.185837540117019
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.10708501029645554, 0.3710798172292631]
    - [-0.10708501029645554, -0.3710798172292631]
    - [0.0011688503586859112, 0.0]
    - [7.763436119246708e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001792734490698746}
  stable: true
  collocation_multipliers:
  - [-0.10708501029645554, 0.3710798172292631]
  - [-0.10708501029645554, -0.3710798172292631]
  - [0.0011688503586859112, 0.0]
  - [7.763436119246708e-08, 0.0]
  arclength: 4.444981380779718
  newton_iterations: 5
- parameter: 7.316065119901904
  frequency_hz: 7.3160651199
  initial_state: [1.054879782435574, -0.9931679874571036, 22.4140826025095, 32.56320004972436]
  metrics:
    stroke_amplitude_deg: 66.07282322765099
    mean_lift_N: 0.017712758707570095
    mean_lift_gf: 1.80619872306752
    mean_drag_N: 0.011362743722834981
    lift_to_drag: 1.5588452172844394
    lift_coefficient: 1.4381292662580762
    aero_power_W: 0.04259271003697007
    damping_power_W: 0.000812573527503203
    input_power_W: 0.043407854564801535
    rotation_amplitude_deg: 66.64034581012409
    alpha_midstroke_deg: 24.847769063816433
    flip_phase_deg: -12.21200948616573
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.027774409998271875, 0.4030986309751597]
    - [-0.027774409998271875, -0.4030986309751597]
    - [0.0016601909206195174, 0.0]
    - [4.952180813104404e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9228919605360526e-05}
  stable: true
  collocation_multipliers:
  - [-0.027774409998271875, 0.4030986309751597]
  - [-0.027774409998271875, -0.4030986309751597]
  - [0.0016601909206195174, 0.0]
  - [4.952180813104404e-08, 0.0]
  arclength: 4.470378982065964
  newton_iterations: 6
- parameter: 7.325765471700128
  frequency_hz: 7.3257654717
  initial_state: [1.0558739578854175, -0.9949039137816836, 22.59945786386856, 31.908150721620473]
  metrics:
    stroke_amplitude_deg: 66.21007865227072
    mean_lift_N: 0.01782804472762776
    mean_lift_gf: 1.8179546254457701
    mean_drag_N: 0.011423392127985044
    lift_to_drag: 1.5606611878403955
    lift_coefficient: 1.437679422151504
    aero_power_W: 0.04299343275590061
    damping_power_W: 0.0008159463687003677
    input_power_W: 0.04381519109143019
    rotation_amplitude_deg: 66.64475507904085
    alpha_midstroke_deg: 24.882699221188027
    flip_phase_deg: -12.260696448723587
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.017279101554527138, 0.3664840180822492]
    - [-0.017279101554527138, -0.3664840180822492]
    - [0.004084720128271992, 0.0]
    - [2.361704724176932e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013264730072924875}
  stable: true
  collocation_multipliers:
  - [-0.017279101554527138, 0.3664840180822492]
  - [-0.017279101554527138, -0.3664840180822492]
  - [0.004084720128271992, 0.0]
  - [2.361704724176932e-08, 0.0]
  arclength: 4.495776583352209
  newton_iterations: 5
- parameter: 7.336690837066628
  frequency_hz: 7.33669083707
  initial_state: [1.057162159770635, -0.9982252348119358, 22.82160263966596, 31.20526220056531]
  metrics:
    stroke_amplitude_deg: 66.38031489391312
    mean_lift_N: 0.01796211550471321
    mean_lift_gf: 1.8316260399538282
    mean_drag_N: 0.011492645127920703
    lift_to_drag: 1.5629226609525522
    lift_coefficient: 1.436782409119452
    aero_power_W: 0.04346242888972725
    damping_power_W: 0.000820878804317048
    input_power_W: 0.04429043896006195
    rotation_amplitude_deg: 66.65872609553035
    alpha_midstroke_deg: 24.845415252431167
    flip_phase_deg: -12.326940215207674
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.059509394291671326, 0.3097763467762418]
    - [-0.059509394291671326, -0.3097763467762418]
    - [0.0018342890655315034, 0.0]
    - [6.793729358007769e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016101140980072238}
  stable: true
  collocation_multipliers:
  - [-0.059509394291671326, 0.3097763467762418]
  - [-0.059509394291671326, -0.3097763467762418]
  - [0.0018342890655315034, 0.0]
  - [6.793729358007769e-08, 0.0]
  arclength: 4.528793465024329
  newton_iterations: 5
- parameter: 7.347563758012636
  frequency_hz: 7.34756375801
  initial_state: [1.0585707970968028, -1.0025364117999733, 23.056529637383676, 30.52607395537212]
  metrics:
    stroke_amplitude_deg: 66.56344063877289
    mean_lift_N: 0.018100088557262903
    mean_lift_gf: 1.845695375817726
    mean_drag_N: 0.011564234151019051
    lift_to_drag: 1.5651783179838075
    lift_coefficient: 1.4356051891798083
    aero_power_W: 0.04395081748290075
    damping_power_W: 0.0008266817650185769
    input_power_W: 0.044784200194772875
    rotation_amplitude_deg: 66.67030587247903
    alpha_midstroke_deg: 24.88067232236534
    flip_phase_deg: -12.400457444174554
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.05462279491030667, 0.3068932704213808]
    - [-0.05462279491030667, -0.3068932704213808]
    - [0.002210232402656649, 0.0]
    - [5.5296427962085004e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014962747630646562}
  stable: true
  collocation_multipliers:
  - [-0.05462279491030667, 0.3068932704213808]
  - [-0.05462279491030667, -0.3068932704213808]
  - [0.002210232402656649, 0.0]
  - [5.5296427962085004e-08, 0.0]
  arclength: 4.571715411198083
  newton_iterations: 4
- parameter: 7.361118896285683
  frequency_hz: 7.36111889629
  initial_state: [1.0604711460854515, -1.008986284693292, 23.366865762111107, 29.708924710482115]
  metrics:
    stroke_amplitude_deg: 66.80832898270027
    mean_lift_N: 0.01827850286256538
    mean_lift_gf: 1.863888571792139
    mean_drag_N: 0.01165732851796569
    lift_to_drag: 1.5679838510509048
    lift_coefficient: 1.4338519416100244
    aero_power_W: 0.04459101172790443
    damping_power_W: 0.0008351414629439377
    input_power_W: 0.045427741561546275
    rotation_amplitude_deg: 66.69010525832921
    alpha_midstroke_deg: 24.84941381427383
    flip_phase_deg: -12.498505725669647
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.06475719592230242, 0.3620371465202172]
    - [0.06475719592230242, -0.3620371465202172]
    - [0.006699275442834532, 0.0]
    - [1.261021152850635e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.496477357904158e-05}
  stable: true
  collocation_multipliers:
  - [0.06475719592230242, 0.3620371465202172]
  - [0.06475719592230242, -0.3620371465202172]
  - [0.006699275442834532, 0.0]
  - [1.261021152850635e-08, 0.0]
  arclength: 4.627513941223964
  newton_iterations: 4
- parameter: 7.385996853732487
  frequency_hz: 7.38599685373
  initial_state: [1.0641804186144141, -1.0220306427150623, 23.949477329108472, 28.367314486976493]
  metrics:
    stroke_amplitude_deg: 67.27739464927157
    mean_lift_N: 0.01861209474266062
    mean_lift_gf: 1.8979054766572294
    mean_drag_N: 0.011825367731116834
    lift_to_drag: 1.573912555267558
    lift_coefficient: 1.4300501221933903
    aero_power_W: 0.04578072521763636
    damping_power_W: 0.0008515148035725196
    input_power_W: 0.04662730467172992
    rotation_amplitude_deg: 66.72489813486506
    alpha_midstroke_deg: 24.853008930180433
    flip_phase_deg: -12.676220817360827
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.02998463035551665, 0.3161165408320607]
    - [-0.02998463035551665, -0.3161165408320607]
    - [0.0016172284145519631, 0.0]
    - [6.509732831772831e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010584676754756541}
  stable: true
  collocation_multipliers:
  - [-0.02998463035551665, 0.3161165408320607]
  - [-0.02998463035551665, -0.3161165408320607]
  - [0.0016172284145519631, 0.0]
  - [6.509732831772831e-08, 0.0]
  arclength: 4.700052030257609
  newton_iterations: 8
- parameter: 7.39638664928964
  frequency_hz: 7.39638664929
  initial_state: [1.0657861302589515, -1.0278579864768163, 24.204425730561173, 27.8409735532956]
  metrics:
    stroke_amplitude_deg: 67.48266296857543
    mean_lift_N: 0.01875619951613904
    mean_lift_gf: 1.912600074045575
    mean_drag_N: 0.011898781833079337
    lift_to_drag: 1.576312582183469
    lift_coefficient: 1.4283471698773111
    aero_power_W: 0.04630242602338962
    damping_power_W: 0.0008590061925558997
    input_power_W: 0.047150421720588295
    rotation_amplitude_deg: 66.73927939961547
    alpha_midstroke_deg: 24.832852362527383
    flip_phase_deg: -12.748806433461418
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.07407664536721698, 0.37198002938623953]
    - [0.07407664536721698, -0.37198002938623953]
    - [0.0014762671274078068, 0.0]
    - [4.8371774341352715e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023351849157298113}
  stable: true
  collocation_multipliers:
  - [0.07407664536721698, 0.37198002938623953]
  - [0.07407664536721698, -0.37198002938623953]
  - [0.0014762671274078068, 0.0]
  - [4.8371774341352715e-08, 0.0]
  arclength: 4.7435748836777964
  newton_iterations: 3
- parameter: 7.406766635348409
  frequency_hz: 7.40676663535
  initial_state: [1.0678540922653443, -1.0342069114188361, 24.419821961398398, 27.484721236718958]
  metrics:
    stroke_amplitude_deg: 67.69165022895741
    mean_lift_N: 0.01888858426895942
    mean_lift_gf: 1.926099561925777
    mean_drag_N: 0.011947117992522224
    lift_to_drag: 1.5810159639154735
    lift_coefficient: 1.4255565589102799
    aero_power_W: 0.046715343818308046
    damping_power_W: 0.0008650288025108939
    input_power_W: 0.04758856049207563
    rotation_amplitude_deg: 66.74978365271606
    alpha_midstroke_deg: 24.82605959318796
    flip_phase_deg: -12.825183224548754
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.07914861791618788, 0.3415883963162359]
    - [0.07914861791618788, -0.3415883963162359]
    - [0.0011183202474088028, 0.0]
    - [6.989609205001216e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017205545139479427}
  stable: true
  collocation_multipliers:
  - [0.07914861791618788, 0.3415883963162359]
  - [0.07914861791618788, -0.3415883963162359]
  - [0.0011183202474088028, 0.0]
  - [6.989609205001216e-08, 0.0]
  arclength: 4.757719811039357
  newton_iterations: 5
- parameter: 7.409542639448941
  frequency_hz: 7.40954263945
  initial_state: [1.0681040208323993, -1.0356143762610188, 24.508439115677074, 27.293822758786664]
  metrics:
    stroke_amplitude_deg: 67.74798864783386
    mean_lift_N: 0.018933754386737243
    mean_lift_gf: 1.9307056320697937
    mean_drag_N: 0.011978245426743743
    lift_to_drag: 1.5806784476517726
    lift_coefficient: 1.4255212473588879
    aero_power_W: 0.04690885706244485
    damping_power_W: 0.0008678119034446615
    input_power_W: 0.04777194457969247
    rotation_amplitude_deg: 66.75467692757543
    alpha_midstroke_deg: 24.807652000788295
    flip_phase_deg: -12.840793447125376
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.020793680528808256, 0.34858232880491213]
    - [0.020793680528808256, -0.34858232880491213]
    - [0.0005633109521458145, 0.0]
    - [1.414092775733689e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.889457585638289e-05}
  stable: true
  collocation_multipliers:
  - [0.020793680528808256, 0.34858232880491213]
  - [0.020793680528808256, -0.34858232880491213]
  - [0.0005633109521458145, 0.0]
  - [1.414092775733689e-07, 0.0]
  arclength: 4.776108216609386
  newton_iterations: 3
- parameter: 7.41834888892692
  frequency_hz: 7.41834888893
  initial_state: [1.0698561889637617, -1.040983546127407, 24.70005631597279, 27.02473780426919]
  metrics:
    stroke_amplitude_deg: 67.92959407645499
    mean_lift_N: 0.019049679198978216
    mean_lift_gf: 1.942526673122648
    mean_drag_N: 0.012023030902797814
    lift_to_drag: 1.5844323576133592
    lift_coefficient: 1.4232057498152386
    aero_power_W: 0.04727989960792066
    damping_power_W: 0.0008732110369098859
    input_power_W: 0.04816178159520781
    rotation_amplitude_deg: 66.7620593081407
    alpha_midstroke_deg: 24.837946856262267
    flip_phase_deg: -12.899646691846911
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.0023136200792024985, 0.3308863900014824]
    - [0.0023136200792024985, -0.3308863900014824]
    - [0.00018573941408565333, 0.0]
    - [4.6688728637626386e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018003799049920913}
  stable: true
  collocation_multipliers:
  - [0.0023136200792024985, 0.3308863900014824]
  - [0.0023136200792024985, -0.3308863900014824]
  - [0.00018573941408565333, 0.0]
  - [4.6688728637626386e-07, 0.0]
  arclength: 4.800013143850424
  newton_iterations: 4
- parameter: 7.425390361352302
  frequency_hz: 7.42539036135
  initial_state: [1.070824961056295, -1.044813468889327, 24.89517226827043, 26.673993940688515]
  metrics:
    stroke_amplitude_deg: 68.0747322426317
    mean_lift_N: 0.019155856958111193
    mean_lift_gf: 1.9533537913672043
    mean_drag_N: 0.012083693660827474
    lift_to_drag: 1.5852650270512922
    lift_coefficient: 1.4223408819451575
    aero_power_W: 0.04769183293487688
    damping_power_W: 0.0008791816876555915
    input_power_W: 0.048564627355789924
    rotation_amplitude_deg: 66.77765760565862
    alpha_midstroke_deg: 24.80055335138952
    flip_phase_deg: -12.940142358070533
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1550894253494069, 0.14230063789907788]
    - [-0.1550894253494069, -0.14230063789907788]
    - [0.0003612966708217083, 0.0]
    - [5.718802553322975e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013152096680890763}
  stable: true
  collocation_multipliers:
  - [-0.1550894253494069, 0.14230063789907788]
  - [-0.1550894253494069, -0.14230063789907788]
  - [0.0003612966708217083, 0.0]
  - [5.718802553322975e-07, 0.0]
  arclength: 4.831089549263773
  newton_iterations: 3
- parameter: 7.429452380143656
  frequency_hz: 7.42945238014
  initial_state: [1.0717440992924572, -1.0472514647681384, 24.97450693625015, 26.620753355081504]
  metrics:
    stroke_amplitude_deg: 68.15922232904069
    mean_lift_N: 0.01920705705335818
    mean_lift_gf: 1.9585747480901408
    mean_drag_N: 0.012098968694275684
    lift_to_drag: 1.587495392268062
    lift_coefficient: 1.421053856300303
    aero_power_W: 0.04783872336003829
    damping_power_W: 0.0008812496520548387
    input_power_W: 0.04872538357686396
    rotation_amplitude_deg: 66.77711871167404
    alpha_midstroke_deg: 24.86219960720464
    flip_phase_deg: -12.963381584682352
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.14370792034078306, 0.16292683337690084]
    - [-0.14370792034078306, -0.16292683337690084]
    - [0.0007604086646263581, 0.0]
    - [2.532939779281849e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001110420149345587}
  stable: true
  collocation_multipliers:
  - [-0.14370792034078306, 0.16292683337690084]
  - [-0.14370792034078306, -0.16292683337690084]
  - [0.0007604086646263581, 0.0]
  - [2.532939779281849e-07, 0.0]
  arclength: 4.85128921278245
  newton_iterations: 3
- parameter: 7.430884991043419
  frequency_hz: 7.43088499104
  initial_state: [1.07205201248558, -1.048067262249888, 25.00380751631219, 26.59970812294315]
  metrics:
    stroke_amplitude_deg: 68.18885296269706
    mean_lift_N: 0.019225598151698137
    mean_lift_gf: 1.960465413948508
    mean_drag_N: 0.012105182566572203
    lift_to_drag: 1.5882121600370216
    lift_coefficient: 1.4206417781555072
    aero_power_W: 0.04789453777045007
    damping_power_W: 0.0008820232886528797
    input_power_W: 0.04878518857989088
    rotation_amplitude_deg: 66.77933962787962
    alpha_midstroke_deg: 24.837961213550873
    flip_phase_deg: -12.970861749086454
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.11611984796561195, 0.23089138138421442]
    - [-0.11611984796561195, -0.23089138138421442]
    - [0.00021565441684988387, 0.0]
    - [6.278995480799485e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001768471341214074}
  stable: true
  collocation_multipliers:
  - [-0.11611984796561195, 0.23089138138421442]
  - [-0.11611984796561195, -0.23089138138421442]
  - [0.00021565441684988387, 0.0]
  - [6.278995480799485e-07, 0.0]
  arclength: 4.857854103426019
  newton_iterations: 3
- parameter: 7.435300620745384
  frequency_hz: 7.43530062075
  initial_state: [1.0725965664151715, -1.0503272443420177, 25.13242875297716, 26.37514615653998]
  metrics:
    stroke_amplitude_deg: 68.27996475989238
    mean_lift_N: 0.019294430073057915
    mean_lift_gf: 1.967484316566607
    mean_drag_N: 0.012147060900337497
    lift_to_drag: 1.5884031726984948
    lift_coefficient: 1.4202372019859908
    aero_power_W: 0.04817058417035501
    damping_power_W: 0.0008859354011667291
    input_power_W: 0.049052433576424734
    rotation_amplitude_deg: 66.78702382306788
    alpha_midstroke_deg: 24.8053529799332
    flip_phase_deg: -12.993205128360541
    flip_duration: 0.158
    floquet_multipliers:
    - [0.05528416942134002, 0.3629173715792229]
    - [0.05528416942134002, -0.3629173715792229]
    - [0.0001455929072116517, 0.0]
    - [4.494542925385598e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.329851954520288e-05}
  stable: true
  collocation_multipliers:
  - [0.05528416942134002, 0.3629173715792229]
  - [0.05528416942134002, -0.3629173715792229]
  - [0.0001455929072116517, 0.0]
  - [4.494542925385598e-07, 0.0]
  arclength: 4.866388461262661
  newton_iterations: 10
- parameter: 7.436691352204801
  frequency_hz: 7.4366913522
  initial_state: [1.0728150899137991, -1.0510429878787526, 25.168155335610166, 26.326684316590583]
  metrics:
    stroke_amplitude_deg: 68.30855088544992
    mean_lift_N: 0.01931466924855444
    mean_lift_gf: 1.969548138105718
    mean_drag_N: 0.012157468872855185
    lift_to_drag: 1.588708097923214
    lift_coefficient: 1.420006027819291
    aero_power_W: 0.0482448595991429
    damping_power_W: 0.0008869653024088787
    input_power_W: 0.04912647019788428
    rotation_amplitude_deg: 66.79079812917583
    alpha_midstroke_deg: 24.803297119560185
    flip_phase_deg: -12.99980448417778
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.0775488370710162, 0.2852546446374042]
    - [-0.0775488370710162, -0.2852546446374042]
    - [-7.761646316332094e-06, 6.232491922016851e-06]
    - [-7.761646316332094e-06, -6.232491922016851e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010899833930538461}
  stable: true
  collocation_multipliers:
  - [-0.0775488370710162, 0.2852546446374042]
  - [-0.0775488370710162, -0.2852546446374042]
  - [-7.761646316332094e-06, 6.232491922016851e-06]
  - [-7.761646316332094e-06, -6.232491922016851e-06]
  arclength: 4.871509075964645
  newton_iterations: 3
- parameter: 7.438412196449846
  frequency_hz: 7.43841219645
  initial_state: [1.0731443927728659, -1.0519069845558735, 25.205358423346674, 26.296522518642522]
  metrics:
    stroke_amplitude_deg: 68.34315984432043
    mean_lift_N: 0.019337657363052756
    mean_lift_gf: 1.9718922734116906
    mean_drag_N: 0.012166501019331876
    lift_to_drag: 1.589418135281978
    lift_coefficient: 1.4195995110920454
    aero_power_W: 0.04831820005624335
    damping_power_W: 0.0008879043602738571
    input_power_W: 0.049203462046018887
    rotation_amplitude_deg: 66.79261699311726
    alpha_midstroke_deg: 24.852862166532557
    flip_phase_deg: -13.007248223188633
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.12637842493349408, 0.19264790801300116]
    - [-0.12637842493349408, -0.19264790801300116]
    - [0.0006892209962666266, 0.0]
    - [2.3114582845825238e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.370293854217291e-05}
  stable: true
  collocation_multipliers:
  - [-0.12637842493349408, 0.19264790801300116]
  - [-0.12637842493349408, -0.19264790801300116]
  - [0.0006892209962666266, 0.0]
  - [2.3114582845825238e-07, 0.0]
  arclength: 4.878165875077225
  newton_iterations: 3
- parameter: 7.440420489002082
  frequency_hz: 7.440420489
  initial_state: [1.0735487194903344, -1.0528728630740263, 25.246342218572725, 26.275836753511914]
  metrics:
    stroke_amplitude_deg: 68.38318274683903
    mean_lift_N: 0.019363821802114958
    mean_lift_gf: 1.9745603036832107
    mean_drag_N: 0.012175867197155885
    lift_to_drag: 1.5903443663247312
    lift_coefficient: 1.419090419292335
    aero_power_W: 0.04839772443033631
    damping_power_W: 0.0008888710483898069
    input_power_W: 0.04928846434607359
    rotation_amplitude_deg: 66.79314970349165
    alpha_midstroke_deg: 24.82133048413009
    flip_phase_deg: -13.014916269354067
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.124757597098653, 0.18290227219926883]
    - [-0.124757597098653, -0.18290227219926883]
    - [0.0011887085375751497, 0.0]
    - [1.431390543781792e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.791693192853919e-05}
  stable: true
  collocation_multipliers:
  - [-0.124757597098653, 0.18290227219926883]
  - [-0.124757597098653, -0.18290227219926883]
  - [0.0011887085375751497, 0.0]
  - [1.431390543781792e-07, 0.0]
  arclength: 4.886819713923579
  newton_iterations: 2
- parameter: 7.443143817058489
  frequency_hz: 7.44314381706
  initial_state: [1.0740839221619913, -1.054083952764546, 25.30267794937942, 26.25618560375082]
  metrics:
    stroke_amplitude_deg: 68.43706797358087
    mean_lift_N: 0.019399589863897414
    mean_lift_gf: 1.9782076309338472
    mean_drag_N: 0.012189498666268235
    lift_to_drag: 1.591500224499103
    lift_coefficient: 1.4184352273670096
    aero_power_W: 0.04850863300375781
    damping_power_W: 0.0008901815135349711
    input_power_W: 0.04940575080872412
    rotation_amplitude_deg: 66.79284719228949
    alpha_midstroke_deg: 24.853284241952213
    flip_phase_deg: -13.023245945366597
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.11024264401768509, 0.21806361909702135]
    - [-0.11024264401768509, -0.21806361909702135]
    - [0.0003354235710361247, 0.0]
    - [4.1578158779384676e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014039441396599021}
  stable: true
  collocation_multipliers:
  - [-0.11024264401768509, 0.21806361909702135]
  - [-0.11024264401768509, -0.21806361909702135]
  - [0.0003354235710361247, 0.0]
  - [4.1578158779384676e-07, 0.0]
  arclength: 4.898069704423839
  newton_iterations: 3
- parameter: 7.445123861031622
  frequency_hz: 7.44512386103
  initial_state: [1.0744370509404646, -1.0548637084940553, 25.345572505585146, 26.236160167449846]
  metrics:
    stroke_amplitude_deg: 68.4753736484815
    mean_lift_N: 0.019426323561523677
    mean_lift_gf: 1.9809337094240824
    mean_drag_N: 0.012200775150542072
    lift_to_drag: 1.5922204386055405
    lift_coefficient: 1.4180466331612962
    aero_power_W: 0.048595555728688886
    damping_power_W: 0.0008911778439610657
    input_power_W: 0.04949588934743142
    rotation_amplitude_deg: 66.79354556208831
    alpha_midstroke_deg: 24.83169450443329
    flip_phase_deg: -13.028096982319994
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.07462280573541266, 0.28089119422505426]
    - [-0.07462280573541266, -0.28089119422505426]
    - [0.00024433703338126424, 0.0]
    - [4.085799680969658e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001849805085266549}
  stable: true
  collocation_multipliers:
  - [-0.07462280573541266, 0.28089119422505426]
  - [-0.07462280573541266, -0.28089119422505426]
  - [0.00024433703338126424, 0.0]
  - [4.085799680969658e-07, 0.0]
  arclength: 4.905382198249008
  newton_iterations: 3
- parameter: 7.448484077760542
  frequency_hz: 7.44848407776
  initial_state: [1.0746756799496773, -1.0563549785215325, 25.457820387788235, 26.012634098895383]
  metrics:
    stroke_amplitude_deg: 68.54366525716189
    mean_lift_N: 0.019483426400320164
    mean_lift_gf: 1.9867565784768666
    mean_drag_N: 0.012241434342222652
    lift_to_drag: 1.5915966916653492
    lift_coefficient: 1.4181020055252236
    aero_power_W: 0.04884761082152371
    damping_power_W: 0.0008947209923123402
    input_power_W: 0.04973229851818331
    rotation_amplitude_deg: 66.80533505870596
    alpha_midstroke_deg: 24.83158746590514
    flip_phase_deg: -13.04295050635418
    flip_duration: 0.157
    floquet_multipliers:
    - [0.21498439143734793, 0.37204258289577125]
    - [0.21498439143734793, -0.37204258289577125]
    - [0.0061465693152320715, 0.0]
    - [7.329171975004069e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020174606747909755}
  stable: true
  collocation_multipliers:
  - [0.21498439143734793, 0.37204258289577125]
  - [0.21498439143734793, -0.37204258289577125]
  - [0.0061465693152320715, 0.0]
  - [7.329171975004069e-09, 0.0]
  arclength: 4.914888440221728
  newton_iterations: 6
- parameter: 7.4493827201265015
  frequency_hz: 7.44938272013
  initial_state: [1.0747664217031638, -1.0567243867544984, 25.484782650119378, 25.969601494009176]
  metrics:
    stroke_amplitude_deg: 68.56162707066748
    mean_lift_N: 0.01949778708566778
    mean_lift_gf: 1.9882209608447106
    mean_drag_N: 0.012250681803699162
    lift_to_drag: 1.591567506045281
    lift_coefficient: 1.418061575689268
    aero_power_W: 0.04890719873368128
    damping_power_W: 0.0008955264386819495
    input_power_W: 0.049789165861982974
    rotation_amplitude_deg: 66.8075562368412
    alpha_midstroke_deg: 24.84214595643287
    flip_phase_deg: -13.046055165780155
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.0059513046722734705, 0.3488321835805459]
    - [0.0059513046722734705, -0.3488321835805459]
    - [0.002442989602660103, 0.0]
    - [2.7665339905837004e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00027233455603259654}
  stable: true
  collocation_multipliers:
  - [0.0059513046722734705, 0.3488321835805459]
  - [0.0059513046722734705, -0.3488321835805459]
  - [0.002442989602660103, 0.0]
  - [2.7665339905837004e-08, 0.0]
  arclength: 4.9196415612080875
  newton_iterations: 3
- parameter: 7.45164362540147
  frequency_hz: 7.4516436254
  initial_state: [1.0751312559401258, -1.0574010392447617, 25.53363004508784, 25.953036022206987]
  metrics:
    stroke_amplitude_deg: 68.60335850573908
    mean_lift_N: 0.019528467680805718
    mean_lift_gf: 1.9913495108733072
    mean_drag_N: 0.012264425540324931
    lift_to_drag: 1.5922855592866467
    lift_coefficient: 1.417704868226907
    aero_power_W: 0.04900860950614772
    damping_power_W: 0.0008965635544610033
    input_power_W: 0.04989345688169987
    rotation_amplitude_deg: 66.81130785323502
    alpha_midstroke_deg: 24.8210022458961
    flip_phase_deg: -13.048646718068174
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.10036666417279368, 0.1432010750400856]
    - [-0.10036666417279368, -0.1432010750400856]
    - [0.0075910560559774186, 0.0]
    - [3.5178266191482814e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023482395570699764}
  stable: true
  collocation_multipliers:
  - [-0.10036666417279368, 0.1432010750400856]
  - [-0.10036666417279368, -0.1432010750400856]
  - [0.0075910560559774186, 0.0]
  - [3.5178266191482814e-08, 0.0]
  arclength: 4.925820618490356
  newton_iterations: 3
- parameter: 7.453695409503784
  frequency_hz: 7.4536954095
  initial_state: [1.0754759192762084, -1.0577604419653883, 25.572369656510734, 25.971436182877785]
  metrics:
    stroke_amplitude_deg: 68.63866894364537
    mean_lift_N: 0.019554818752875756
    mean_lift_gf: 1.994036572415224
    mean_drag_N: 0.01227491056312206
    lift_to_drag: 1.593072198149042
    lift_coefficient: 1.4173769863408028
    aero_power_W: 0.049088356581682965
    damping_power_W: 0.0008971366630697174
    input_power_W: 0.04997788595049621
    rotation_amplitude_deg: 66.81212278303974
    alpha_midstroke_deg: 24.79110283112365
    flip_phase_deg: -13.046869712677461
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.06251933673609339, 0.10029257349327558]
    - [-0.06251933673609339, -0.10029257349327558]
    - [0.0641580166503133, 0.0]
    - [9.034288986791346e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001522132061369837}
  stable: true
  collocation_multipliers:
  - [-0.06251933673609339, 0.10029257349327558]
  - [-0.06251933673609339, -0.10029257349327558]
  - [0.0641580166503133, 0.0]
  - [9.034288986791346e-09, 0.0]
  arclength: 4.933853392957304
  newton_iterations: 2
- parameter: 7.456432334160625
  frequency_hz: 7.45643233416
  initial_state: [1.0758834188404163, -1.0578290619626143, 25.620403405755063, 26.007305211753504]
  metrics:
    stroke_amplitude_deg: 68.68098014431818
    mean_lift_N: 0.019588931904826884
    mean_lift_gf: 1.9975151458272584
    mean_drag_N: 0.0122888930595169
    lift_to_drag: 1.5940355091345357
    lift_coefficient: 1.417059862032019
    aero_power_W: 0.04919028478538336
    damping_power_W: 0.0008975675602729209
    input_power_W: 0.050086063150292195
    rotation_amplitude_deg: 66.81213350285881
    alpha_midstroke_deg: 24.821690125779448
    flip_phase_deg: -13.039841537900926
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.1728135497884085, 0.0]
    - [-0.033558868199124056, 0.09036587949366336]
    - [-0.033558868199124056, -0.09036587949366336]
    - [4.984610301178311e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5722419602433285e-05}
  stable: true
  collocation_multipliers:
  - [0.1728135497884085, 0.0]
  - [-0.033558868199124056, 0.09036587949366336]
  - [-0.033558868199124056, -0.09036587949366336]
  - [4.984610301178311e-09, 0.0]
  arclength: 4.9442959997643365
  newton_iterations: 2
- parameter: 7.460384274150256
  frequency_hz: 7.46038427415
  initial_state: [1.076325238906001, -1.0569041800348022, 25.6846274512608, 26.073428267620805]
  metrics:
    stroke_amplitude_deg: 68.73141485486045
    mean_lift_N: 0.019637127342810073
    mean_lift_gf: 2.002429712777561
    mean_drag_N: 0.012310819218823876
    lift_to_drag: 1.5951113401766062
    lift_coefficient: 1.4169599119462923
    aero_power_W: 0.04933600578482379
    damping_power_W: 0.000897537697347713
    input_power_W: 0.05023923546171675
    rotation_amplitude_deg: 66.81094705745092
    alpha_midstroke_deg: 24.844009878109055
    flip_phase_deg: -13.018333913288112
    flip_duration: 0.157
    floquet_multipliers:
    - [0.2106150309190902, 0.0]
    - [-0.0168150471187865, 0.08304111696252078]
    - [-0.0168150471187865, -0.08304111696252078]
    - [5.174188266249714e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001132974953327304}
  stable: true
  collocation_multipliers:
  - [0.2106150309190902, 0.0]
  - [-0.0168150471187865, 0.08304111696252078]
  - [-0.0168150471187865, -0.08304111696252078]
  - [5.174188266249714e-09, 0.0]
  arclength: 4.957871388613479
  newton_iterations: 3
- parameter: 7.463358470229889
  frequency_hz: 7.46335847023
  initial_state: [1.0765319670344589, -1.0555317172881347, 25.730654714379817, 26.10053592856504]
  metrics:
    stroke_amplitude_deg: 68.76172826833975
    mean_lift_N: 0.019672823900443125
    mean_lift_gf: 2.006069748634154
    mean_drag_N: 0.012329062984221224
    lift_to_drag: 1.595646313561742
    lift_coefficient: 1.417154188974501
    aero_power_W: 0.04944860600391368
    damping_power_W: 0.0008971664116968622
    input_power_W: 0.05035558786880806
    rotation_amplitude_deg: 66.80938517103925
    alpha_midstroke_deg: 24.81800865465041
    flip_phase_deg: -12.997210377494913
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.1063831149618536, 0.10673728583454417]
    - [-0.1063831149618536, -0.10673728583454417]
    - [0.0034978313448133353, 0.0]
    - [9.660285579415694e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019492282014638807}
  stable: true
  collocation_multipliers:
  - [-0.1063831149618536, 0.10673728583454417]
  - [-0.1063831149618536, -0.10673728583454417]
  - [0.0034978313448133353, 0.0]
  - [9.660285579415694e-08, 0.0]
  arclength: 4.9666953913654215
  newton_iterations: 3
- parameter: 7.468176532744747
  frequency_hz: 7.46817653274
  initial_state: [1.0767039860266436, -1.0549549244569525, 25.85190339047263, 25.920965598035863]
  metrics:
    stroke_amplitude_deg: 68.82908029970321
    mean_lift_N: 0.019743778311832515
    mean_lift_gf: 2.0133050850017606
    mean_drag_N: 0.012377291841664834
    lift_to_drag: 1.595161410460597
    lift_coefficient: 1.4176523875669842
    aero_power_W: 0.04973681216552664
    damping_power_W: 0.0008992967325414227
    input_power_W: 0.05063206067911631
    rotation_amplitude_deg: 66.816929542182
    alpha_midstroke_deg: 24.799825140235356
    flip_phase_deg: -12.987847564123372
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.032089191817414375, 0.43050315726526056]
    - [-0.032089191817414375, -0.43050315726526056]
    - [0.03420086200967996, 0.0]
    - [1.2079940482046826e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.99536676456134e-05}
  stable: true
  collocation_multipliers:
  - [-0.032089191817414375, 0.43050315726526056]
  - [-0.032089191817414375, -0.43050315726526056]
  - [0.03420086200967996, 0.0]
  - [1.2079940482046826e-09, 0.0]
  arclength: 4.978166594942947
  newton_iterations: 4
- parameter: 7.475466093824219
  frequency_hz: 7.47546609382
  initial_state: [1.0769250895397295, -1.0509059960254554, 25.96236875539399, 25.723738479944295]
  metrics:
    stroke_amplitude_deg: 68.89007864525271
    mean_lift_N: 0.019828779323717294
    mean_lift_gf: 2.0219727759956045
    mean_drag_N: 0.012424086290641186
    lift_to_drag: 1.5959949778080593
    lift_coefficient: 1.418465043425003
    aero_power_W: 0.05002075472051945
    damping_power_W: 0.0008981140457823395
    input_power_W: 0.05092350963089756
    rotation_amplitude_deg: 66.8163986432452
    alpha_midstroke_deg: 24.838094826625746
    flip_phase_deg: -12.951633164553021
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.061100662175409465, 0.030386995042401187]
    - [-0.061100662175409465, -0.030386995042401187]
    - [8.051507134991603e-05, 0.0]
    - [1.977778033527545e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.113402884856403e-05}
  stable: true
  collocation_multipliers:
  - [-0.061100662175409465, 0.030386995042401187]
  - [-0.061100662175409465, -0.030386995042401187]
  - [8.051507134991603e-05, 0.0]
  - [1.977778033527545e-05, 0.0]
  arclength: 4.99307915959373
  newton_iterations: 5
- parameter: 7.482626114490335
  frequency_hz: 7.48262611449
  initial_state: [1.0771660317581844, -1.0505375528097087, 26.141916950468616, 25.28594762273584]
  metrics:
    stroke_amplitude_deg: 68.99141073283663
    mean_lift_N: 0.019932825586446636
    mean_lift_gf: 2.0325825420960917
    mean_drag_N: 0.01249267524845582
    lift_to_drag: 1.5955610139557954
    lift_coefficient: 1.419002943310525
    aero_power_W: 0.05044684493131209
    damping_power_W: 0.0009015858598232302
    input_power_W: 0.05133474776788463
    rotation_amplitude_deg: 66.82721132622022
    alpha_midstroke_deg: 24.845186568916127
    flip_phase_deg: -12.959519767081193
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.10579837697834721, 0.20149668361388462]
    - [-0.10579837697834721, -0.20149668361388462]
    - [0.0017466760660371698, 0.0]
    - [8.02267593224236e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000266545056626285}
  stable: true
  collocation_multipliers:
  - [-0.10579837697834721, 0.20149668361388462]
  - [-0.10579837697834721, -0.20149668361388462]
  - [0.0017466760660371698, 0.0]
  - [8.02267593224236e-08, 0.0]
  arclength: 5.012465493639748
  newton_iterations: 5
- parameter: 7.489993703739036
  frequency_hz: 7.48999370374
  initial_state: [1.077699773028432, -1.0484810137105018, 26.24159591148098, 24.856903315371408]
  metrics:
    stroke_amplitude_deg: 69.06617482212592
    mean_lift_N: 0.02001288327345769
    mean_lift_gf: 2.0407461542379597
    mean_drag_N: 0.012524021538617851
    lift_to_drag: 1.597959825583812
    lift_coefficient: 1.418823983358883
    aero_power_W: 0.05068642717716165
    damping_power_W: 0.000900900139739741
    input_power_W: 0.05159735756830331
    rotation_amplitude_deg: 66.8252176600233
    alpha_midstroke_deg: 24.829519433570823
    flip_phase_deg: -12.970189056640276
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.08886034181545747, 0.22552812319156196]
    - [-0.08886034181545747, -0.22552812319156196]
    - [-9.022140097312457e-06, 6.464968941671018e-06]
    - [-9.022140097312457e-06, -6.464968941671018e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019439467202635787}
  stable: true
  collocation_multipliers:
  - [-0.08886034181545747, 0.22552812319156196]
  - [-0.08886034181545747, -0.22552812319156196]
  - [-9.022140097312457e-06, 6.464968941671018e-06]
  - [-9.022140097312457e-06, -6.464968941671018e-06]
  arclength: 5.037667727899572
  newton_iterations: 4
- parameter: 7.496775381218957
  frequency_hz: 7.49677538122
  initial_state: [1.0781226884380897, -1.0494048540489227, 26.40912230441303, 24.388705398220072]
  metrics:
    stroke_amplitude_deg: 69.17248373362337
    mean_lift_N: 0.020109868632652978
    mean_lift_gf: 2.0506359085572523
    mean_drag_N: 0.012581669310244799
    lift_to_drag: 1.5983466213245836
    lift_coefficient: 1.4187506305853281
    aero_power_W: 0.051070629132501225
    damping_power_W: 0.0009045809744242846
    input_power_W: 0.051975450542656815
    rotation_amplitude_deg: 66.83542074899569
    alpha_midstroke_deg: 24.802586758098673
    flip_phase_deg: -12.998438821351847
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.13737933100499627, 0.09633525809563026]
    - [-0.13737933100499627, -0.09633525809563026]
    - [0.0029334312957398894, 0.0]
    - [8.222850174635332e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6259479965101045e-06}
  stable: true
  collocation_multipliers:
  - [-0.13737933100499627, 0.09633525809563026]
  - [-0.13737933100499627, -0.09633525809563026]
  - [0.0029334312957398894, 0.0]
  - [8.222850174635332e-08, 0.0]
  arclength: 5.0704306324373425
  newton_iterations: 4
- parameter: 7.499007128417766
  frequency_hz: 7.49900712842
  initial_state: [1.0783545954972231, -1.0494177330379804, 26.444147030875897, 24.237570779583137]
  metrics:
    stroke_amplitude_deg: 69.20173045004707
    mean_lift_N: 0.020135356265558117
    mean_lift_gf: 2.0532349238076324
    mean_drag_N: 0.012591054818226179
    lift_to_drag: 1.5991794616294726
    lift_coefficient: 1.4185036168862273
    aero_power_W: 0.05114898564681136
    damping_power_W: 0.0009048328317416373
    input_power_W: 0.05206131544204975
    rotation_amplitude_deg: 66.83472951305482
    alpha_midstroke_deg: 24.77559421152482
    flip_phase_deg: -13.009613325170664
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.12512953817540567, 0.15482256911906211]
    - [-0.12512953817540567, -0.15482256911906211]
    - [0.00043760786400273835, 0.0]
    - [4.03467156639174e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001440025752920736}
  stable: true
  collocation_multipliers:
  - [-0.12512953817540567, 0.15482256911906211]
  - [-0.12512953817540567, -0.15482256911906211]
  - [0.00043760786400273835, 0.0]
  - [4.03467156639174e-07, 0.0]
  arclength: 5.081078576412118
  newton_iterations: 3
- parameter: 7.503692231408551
  frequency_hz: 7.50369223141
  initial_state: [1.0785791207874178, -1.0507472728508302, 26.585633278975568, 23.904137766829365]
  metrics:
    stroke_amplitude_deg: 69.28560668909876
    mean_lift_N: 0.020210555191089642
    mean_lift_gf: 2.060903080163934
    mean_drag_N: 0.012641514652749212
    lift_to_drag: 1.5987447506295738
    lift_coefficient: 1.41858296715771
    aero_power_W: 0.05147342781323154
    damping_power_W: 0.0009087509057117958
    input_power_W: 0.052370932665910565
    rotation_amplitude_deg: 66.8462023928453
    alpha_midstroke_deg: 24.7821612473399
    flip_phase_deg: -13.031339272096586
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.04057938786440609, 0.3410780095423864]
    - [0.04057938786440609, -0.3410780095423864]
    - [0.0023670970389314244, 0.0]
    - [2.445821174916569e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021473845242575006}
  stable: true
  collocation_multipliers:
  - [0.04057938786440609, 0.3410780095423864]
  - [0.04057938786440609, -0.3410780095423864]
  - [0.0023670970389314244, 0.0]
  - [2.445821174916569e-08, 0.0]
  arclength: 5.094920903579326
  newton_iterations: 5
- parameter: 7.509195197675123
  frequency_hz: 7.50919519768
  initial_state: [1.0792125973820155, -1.0514644194157114, 26.678737899199405, 23.53451922199567]
  metrics:
    stroke_amplitude_deg: 69.3649482051339
    mean_lift_N: 0.020275653085469025
    mean_lift_gf: 2.067541217996872
    mean_drag_N: 0.012664808849043502
    lift_to_drag: 1.6009442643108132
    lift_coefficient: 1.4178180563106282
    aero_power_W: 0.051676920680166355
    damping_power_W: 0.000909974169501046
    input_power_W: 0.05259203766154838
    rotation_amplitude_deg: 66.84895547357749
    alpha_midstroke_deg: 24.79019126874994
    flip_phase_deg: -13.064712682484615
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.1609571710950713, 0.07801835155206496]
    - [-0.1609571710950713, -0.07801835155206496]
    - [0.009617760275011766, 0.0]
    - [2.2097276694095363e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.778689150770105e-05}
  stable: true
  collocation_multipliers:
  - [-0.1609571710950713, 0.07801835155206496]
  - [-0.1609571710950713, -0.07801835155206496]
  - [0.009617760275011766, 0.0]
  - [2.2097276694095363e-08, 0.0]
  arclength: 5.103918416238011
  newton_iterations: 6
- parameter: 7.511433877364098
  frequency_hz: 7.51143387736
  initial_state: [1.0794595097479842, -1.0519632426277064, 26.723786251035623, 23.380660493437468]
  metrics:
    stroke_amplitude_deg: 69.40045249969181
    mean_lift_N: 0.020304459278625918
    mean_lift_gf: 2.070478632216498
    mean_drag_N: 0.012677144777249455
    lift_to_drag: 1.6016587043373147
    lift_coefficient: 1.4175346981715795
    aero_power_W: 0.05177564687533755
    damping_power_W: 0.0009108349223402631
    input_power_W: 0.05269549987590371
    rotation_amplitude_deg: 66.84729992301088
    alpha_midstroke_deg: 24.776784789568797
    flip_phase_deg: -13.079057925921068
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.017801064836072564, 0.32150183228855517]
    - [0.017801064836072564, -0.32150183228855517]
    - [0.003994344928226806, 0.0]
    - [1.6381758547765996e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017113564245784983}
  stable: true
  collocation_multipliers:
  - [0.017801064836072564, 0.32150183228855517]
  - [0.017801064836072564, -0.32150183228855517]
  - [0.003994344928226806, 0.0]
  - [1.6381758547765996e-08, 0.0]
  arclength: 5.1129159288966965
  newton_iterations: 5
- parameter: 7.51297647002721
  frequency_hz: 7.51297647003
  initial_state: [1.079526730394614, -1.0524926413263214, 26.77429972104678, 23.26493300469478]
  metrics:
    stroke_amplitude_deg: 69.42998100850858
    mean_lift_N: 0.020330494620947423
    mean_lift_gf: 2.0731334982840646
    mean_drag_N: 0.012695533465562648
    lift_to_drag: 1.6013895498046646
    lift_coefficient: 1.4175629885927634
    aero_power_W: 0.051891686073688006
    damping_power_W: 0.0009123243518612054
    input_power_W: 0.052805331919166136
    rotation_amplitude_deg: 66.85289169067468
    alpha_midstroke_deg: 24.80754742971275
    flip_phase_deg: -13.086892493827182
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.05624535274455424, 0.3387877052556272]
    - [0.05624535274455424, -0.3387877052556272]
    - [0.005583133918946773, 0.0]
    - [1.0155653452535667e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5025761014951233e-05}
  stable: true
  collocation_multipliers:
  - [0.05624535274455424, 0.3387877052556272]
  - [0.05624535274455424, -0.3387877052556272]
  - [0.005583133918946773, 0.0]
  - [1.0155653452535667e-08, 0.0]
  arclength: 5.124612695352988
  newton_iterations: 3
- parameter: 7.51591574394024
  frequency_hz: 7.51591574394
  initial_state: [1.079754943799328, -1.053371477376788, 26.852649295039168, 23.054055764913976]
  metrics:
    stroke_amplitude_deg: 69.48200807517173
    mean_lift_N: 0.0203745098136889
    mean_lift_gf: 2.077621798849648
    mean_drag_N: 0.01272115641219521
    lift_to_drag: 1.6016240311420713
    lift_coefficient: 1.4173960288981786
    aero_power_W: 0.05206888320436348
    damping_power_W: 0.000914408081156261
    input_power_W: 0.05297894671010549
    rotation_amplitude_deg: 66.85594308763514
    alpha_midstroke_deg: 24.828533191297534
    flip_phase_deg: -13.10421468627693
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.10198734220021352, 0.21359801587230173]
    - [-0.10198734220021352, -0.21359801587230173]
    - [-8.97760001392303e-06, 5.8006135285615785e-06]
    - [-8.97760001392303e-06, -5.8006135285615785e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.200569630097655e-05}
  stable: true
  collocation_multipliers:
  - [-0.10198734220021352, 0.21359801587230173]
  - [-0.10198734220021352, -0.21359801587230173]
  - [-8.97760001392303e-06, 5.8006135285615785e-06]
  - [-8.97760001392303e-06, -5.8006135285615785e-06]
  arclength: 5.139818491746166
  newton_iterations: 4
- parameter: 7.520036258169223
  frequency_hz: 7.52003625817
  initial_state: [1.0803132974550065, -1.0544952795289457, 26.926494874326778, 22.780631118799608]
  metrics:
    stroke_amplitude_deg: 69.54818475382753
    mean_lift_N: 0.020424634613284663
    mean_lift_gf: 2.0827331059316547
    mean_drag_N: 0.012738040215529399
    lift_to_drag: 1.6034361854490193
    lift_coefficient: 1.4166266241377938
    aero_power_W: 0.05222467355546379
    damping_power_W: 0.0009156669237564884
    input_power_W: 0.053149727305515565
    rotation_amplitude_deg: 66.85801025810687
    alpha_midstroke_deg: 25.058333047361288
    flip_phase_deg: -13.134476165989993
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.10846065767707229, 0.20707746954997958]
    - [-0.10846065767707229, -0.20707746954997958]
    - [9.838038849548646e-06, 4.947171225758326e-06]
    - [9.838038849548646e-06, -4.947171225758326e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017661099635237948}
  stable: true
  collocation_multipliers:
  - [-0.10846065767707229, 0.20707746954997958]
  - [-0.10846065767707229, -0.20707746954997958]
  - [9.838038849548646e-06, 4.947171225758326e-06]
  - [9.838038849548646e-06, -4.947171225758326e-06]
  arclength: 5.159586027057297
  newton_iterations: 4
- parameter: 7.526860006436673
  frequency_hz: 7.52686000644
  initial_state: [1.0807837764466803, -1.0567654684650525, 27.118785072536735, 22.310488883259822]
  metrics:
    stroke_amplitude_deg: 69.67184778766344
    mean_lift_N: 0.020530123498327703
    mean_lift_gf: 2.0934899785683903
    mean_drag_N: 0.01280153045868229
    lift_to_drag: 1.6037241456863234
    lift_coefficient: 1.4163213386290439
    aero_power_W: 0.052660136187804824
    damping_power_W: 0.0009209796855887548
    input_power_W: 0.05357266230057718
    rotation_amplitude_deg: 66.872013131004
    alpha_midstroke_deg: 25.05685501104001
    flip_phase_deg: -13.172954195618217
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.1745779373693001, 0.07597196344127759]
    - [-0.1745779373693001, -0.07597196344127759]
    - [0.010473135134073608, 0.0]
    - [1.6231884868299588e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015779639191659044}
  stable: true
  collocation_multipliers:
  - [-0.1745779373693001, 0.07597196344127759]
  - [-0.1745779373693001, -0.07597196344127759]
  - [0.010473135134073608, 0.0]
  - [1.6231884868299588e-08, 0.0]
  arclength: 5.185283822961768
  newton_iterations: 5
- parameter: 7.529575623975985
  frequency_hz: 7.52957562398
  initial_state: [1.0812572163174636, -1.0577284900563328, 27.16035292876448, 22.139490797642566]
  metrics:
    stroke_amplitude_deg: 69.71718409309979
    mean_lift_N: 0.02056111025411618
    mean_lift_gf: 2.0966497482949
    mean_drag_N: 0.012807843880461982
    lift_to_drag: 1.6053529732261647
    lift_coefficient: 1.415593171693155
    aero_power_W: 0.05274271932031397
    damping_power_W: 0.000921640501980047
    input_power_W: 0.053669697128833516
    rotation_amplitude_deg: 66.8733427926569
    alpha_midstroke_deg: 25.046699874460668
    flip_phase_deg: -13.196346561657418
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.1756906299027544, 0.144874075049384]
    - [-0.1756906299027544, -0.144874075049384]
    - [0.005443121279974939, 0.0]
    - [2.2390679410924848e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.944730127107463e-05}
  stable: true
  collocation_multipliers:
  - [-0.1756906299027544, 0.144874075049384]
  - [-0.1756906299027544, -0.144874075049384]
  - [0.005443121279974939, 0.0]
  - [2.2390679410924848e-08, 0.0]
  arclength: 5.201987390299674
  newton_iterations: 3
- parameter: 7.530582042042802
  frequency_hz: 7.53058204204
  initial_state: [1.0814191030941305, -1.0581180170150946, 27.178670468290175, 22.074846614113632]
  metrics:
    stroke_amplitude_deg: 69.7348114204139
    mean_lift_N: 0.020573576172341214
    mean_lift_gf: 2.097920918187272
    mean_drag_N: 0.012811502586303472
    lift_to_drag: 1.6058675423705588
    lift_coefficient: 1.4153570411955358
    aero_power_W: 0.05278032947130813
    damping_power_W: 0.0009220129735816548
    input_power_W: 0.053711460605544506
    rotation_amplitude_deg: 66.87334518261376
    alpha_midstroke_deg: 25.028876510338232
    flip_phase_deg: -13.204721294962335
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.08494179766192564, 0.24525599734346926]
    - [-0.08494179766192564, -0.24525599734346926]
    - [0.00042295646485070404, 0.0]
    - [2.197048935572174e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016976191955907604}
  stable: true
  collocation_multipliers:
  - [-0.08494179766192564, 0.24525599734346926]
  - [-0.08494179766192564, -0.24525599734346926]
  - [0.00042295646485070404, 0.0]
  - [2.197048935572174e-07, 0.0]
  arclength: 5.207416049684494
  newton_iterations: 3
- parameter: 7.532717145273056
  frequency_hz: 7.53271714527
  initial_state: [1.0815344087721317, -1.0588303682976588, 27.242042267861564, 21.932304711738144]
  metrics:
    stroke_amplitude_deg: 69.7736649156732
    mean_lift_N: 0.020607453589496755
    mean_lift_gf: 2.1013754533400046
    mean_drag_N: 0.01283294922099376
    lift_to_drag: 1.6058236680142457
    lift_coefficient: 1.4153065328184318
    aero_power_W: 0.05292400916053116
    damping_power_W: 0.0009237279369962193
    input_power_W: 0.05385044027185025
    rotation_amplitude_deg: 66.87380957433894
    alpha_midstroke_deg: 25.055216328798473
    flip_phase_deg: -13.215561448618507
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.10185858117106006, 0.33536554081011233]
    - [0.10185858117106006, -0.33536554081011233]
    - [0.009894200592914227, 0.0]
    - [5.172767620885609e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0197812854002e-05}
  stable: true
  collocation_multipliers:
  - [0.10185858117106006, 0.33536554081011233]
  - [0.10185858117106006, -0.33536554081011233]
  - [0.009894200592914227, 0.0]
  - [5.172767620885609e-09, 0.0]
  arclength: 5.214473306884759
  newton_iterations: 4
- parameter: 7.5339861683973925
  frequency_hz: 7.5339861684
  initial_state: [1.0815983087731351, -1.0593017936609816, 27.28282019437307, 21.83911632594408]
  metrics:
    stroke_amplitude_deg: 69.79825376339305
    mean_lift_N: 0.02062872753740168
    mean_lift_gf: 2.1035447922992745
    mean_drag_N: 0.0128472080954787
    lift_to_drag: 1.6056973144742257
    lift_coefficient: 1.4152926751161146
    aero_power_W: 0.053017317360278884
    damping_power_W: 0.0009249364150094389
    input_power_W: 0.05393944104824837
    rotation_amplitude_deg: 66.87882779524467
    alpha_midstroke_deg: 25.020730194393167
    flip_phase_deg: -13.222621772919188
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.02587137785818041, 0.320399089461973]
    - [0.02587137785818041, -0.320399089461973]
    - [0.0035218315625089864, 0.0]
    - [1.7060419242559227e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.2146017557711075e-05}
  stable: true
  collocation_multipliers:
  - [0.02587137785818041, 0.320399089461973]
  - [0.02587137785818041, -0.320399089461973]
  - [0.0035218315625089864, 0.0]
  - [1.7060419242559227e-08, 0.0]
  arclength: 5.223647741245104
  newton_iterations: 3
- parameter: 7.536510152826315
  frequency_hz: 7.53651015283
  initial_state: [1.081860670401861, -1.0602769021282297, 27.347040299305515, 21.667677807831318]
  metrics:
    stroke_amplitude_deg: 69.84510200814984
    mean_lift_N: 0.020665764912449473
    mean_lift_gf: 2.1073215534815124
    mean_drag_N: 0.012866224014848472
    lift_to_drag: 1.6062027902358778
    lift_coefficient: 1.4149841229040574
    aero_power_W: 0.05315931443251353
    damping_power_W: 0.0009266747165314366
    input_power_W: 0.054081623814774736
    rotation_amplitude_deg: 66.88123149076812
    alpha_midstroke_deg: 25.016489380698445
    flip_phase_deg: -13.240012118228304
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.10747558142487876, 0.21566672150508953]
    - [-0.10747558142487876, -0.21566672150508953]
    - [2.2929320429657963e-05, 0.0]
    - [4.494857296294692e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.071751479176224e-05}
  stable: true
  collocation_multipliers:
  - [-0.10747558142487876, 0.21566672150508953]
  - [-0.10747558142487876, -0.21566672150508953]
  - [2.2929320429657963e-05, 0.0]
  - [4.494857296294692e-06, 0.0]
  arclength: 5.235574505913553
  newton_iterations: 3
- parameter: 7.539682969252561
  frequency_hz: 7.53968296925
  initial_state: [1.0823509254052803, -1.0615613395165349, 27.40733017001275, 21.47828175396196]
  metrics:
    stroke_amplitude_deg: 69.90118873536933
    mean_lift_N: 0.02070571189979124
    mean_lift_gf: 2.1113950125467147
    mean_drag_N: 0.012878886915001575
    lift_to_drag: 1.6077252666667046
    lift_coefficient: 1.4142540967677224
    aero_power_W: 0.05328335601953485
    damping_power_W: 0.0009279353590513705
    input_power_W: 0.054217780800651365
    rotation_amplitude_deg: 66.88296310560781
    alpha_midstroke_deg: 25.02126913668973
    flip_phase_deg: -13.265119460870517
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.12525990095050468, 0.2017442942262941]
    - [-0.12525990095050468, -0.2017442942262941]
    - [0.000490476187371286, 0.0]
    - [2.2235016033898698e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011969176844409707}
  stable: true
  collocation_multipliers:
  - [-0.12525990095050468, 0.2017442942262941]
  - [-0.12525990095050468, -0.2017442942262941]
  - [0.000490476187371286, 0.0]
  - [2.2235016033898698e-07, 0.0]
  arclength: 5.2510792999825355
  newton_iterations: 3
- parameter: 7.546159590732584
  frequency_hz: 7.54615959073
  initial_state: [1.0828480266346905, -1.0641421452545563, 27.597337173990283, 21.024808619249562]
  metrics:
    stroke_amplitude_deg: 70.02620726353503
    mean_lift_N: 0.02080889088420373
    mean_lift_gf: 2.121916340871116
    mean_drag_N: 0.012940577284623948
    lift_to_drag: 1.608034203306289
    lift_coefficient: 1.4138011251295337
    aero_power_W: 0.053713031046792134
    damping_power_W: 0.0009335120627317003
    input_power_W: 0.05463475636354858
    rotation_amplitude_deg: 66.8974477270848
    alpha_midstroke_deg: 25.01131906871631
    flip_phase_deg: -13.305583461583522
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.11075445674175477, 0.21914925945668554]
    - [-0.11075445674175477, -0.21914925945668554]
    - [7.516970621435656e-06, 6.3871442963905304e-06]
    - [7.516970621435656e-06, -6.3871442963905304e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021573713803761996}
  stable: true
  collocation_multipliers:
  - [-0.11075445674175477, 0.21914925945668554]
  - [-0.11075445674175477, -0.21914925945668554]
  - [7.516970621435656e-06, 6.3871442963905304e-06]
  - [7.516970621435656e-06, -6.3871442963905304e-06]
  arclength: 5.271235532272213
  newton_iterations: 5
- parameter: 7.550940462080144
  frequency_hz: 7.55094046208
  initial_state: [1.083728172592621, -1.0664978761881494, 27.68429521060488, 20.758622644650416]
  metrics:
    stroke_amplitude_deg: 70.11593352926438
    mean_lift_N: 0.02086838788899395
    mean_lift_gf: 2.1279833469119374
    mean_drag_N: 0.012955286144254107
    lift_to_drag: 1.6108010009681986
    lift_coefficient: 1.412426764421904
    aero_power_W: 0.05388510511982493
    damping_power_W: 0.0009354308625415897
    input_power_W: 0.05482977422711015
    rotation_amplitude_deg: 66.89964030070206
    alpha_midstroke_deg: 25.021590722251233
    flip_phase_deg: -13.347110578206426
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.04664798834807703, 0.2743102768329196]
    - [-0.04664798834807703, -0.2743102768329196]
    - [0.0010844011585987997, 0.0]
    - [7.121605412921394e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001684895638154954}
  stable: true
  collocation_multipliers:
  - [-0.04664798834807703, 0.2743102768329196]
  - [-0.04664798834807703, -0.2743102768329196]
  - [0.0010844011585987997, 0.0]
  - [7.121605412921394e-08, 0.0]
  arclength: 5.297438634248794
  newton_iterations: 5
- parameter: 7.558340794679118
  frequency_hz: 7.55834079468
  initial_state: [1.0843940681877988, -1.0694396970163214, 27.88574437462425, 20.292191034963317]
  metrics:
    stroke_amplitude_deg: 70.25576084115637
    mean_lift_N: 0.020981429969062975
    mean_lift_gf: 2.1395104310914506
    mean_drag_N: 0.013016771356910505
    lift_to_drag: 1.6118766623279508
    lift_coefficient: 1.4116623525784557
    aero_power_W: 0.054334073105565844
    damping_power_W: 0.0009409577147652208
    input_power_W: 0.055274545873748
    rotation_amplitude_deg: 66.9074048808706
    alpha_midstroke_deg: 24.993067097756587
    flip_phase_deg: -13.392500184234502
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.13374026443284995, 0.20640848525908914]
    - [-0.13374026443284995, -0.20640848525908914]
    - [0.0007242931500473217, 0.0]
    - [1.3165030846957423e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.773415962095159e-06}
  stable: true
  collocation_multipliers:
  - [-0.13374026443284995, 0.20640848525908914]
  - [-0.13374026443284995, -0.20640848525908914]
  - [0.0007242931500473217, 0.0]
  - [1.3165030846957423e-07, 0.0]
  arclength: 5.331502666818349
  newton_iterations: 4
- parameter: 7.565660696539011
  frequency_hz: 7.56566069654
  initial_state: [1.0851673718550572, -1.072795651153485, 28.08787921042924, 19.82466936852111]
  metrics:
    stroke_amplitude_deg: 70.40185012539294
    mean_lift_N: 0.02109476432803376
    mean_lift_gf: 2.1510673194244476
    mean_drag_N: 0.013076932376377328
    lift_to_drag: 1.613127889698363
    lift_coefficient: 1.410669848287653
    aero_power_W: 0.054781905824408714
    damping_power_W: 0.0009468041046445733
    input_power_W: 0.05571929032171961
    rotation_amplitude_deg: 66.92259580777782
    alpha_midstroke_deg: 24.99479277756551
    flip_phase_deg: -13.442119766647616
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.012097280573085366, 0.3216146496033753]
    - [0.012097280573085366, -0.3216146496033753]
    - [0.0011918800834210812, 0.0]
    - [4.351716998204402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016905468966477787}
  stable: true
  collocation_multipliers:
  - [0.012097280573085366, 0.3216146496033753]
  - [0.012097280573085366, -0.3216146496033753]
  - [0.0011918800834210812, 0.0]
  - [4.351716998204402e-08, 0.0]
  arclength: 5.35364428798856
  newton_iterations: 5
- parameter: 7.573373252931557
  frequency_hz: 7.57337325293
  initial_state: [1.086335442487578, -1.076723659109692, 28.26750915366229, 19.41910908580883]
  metrics:
    stroke_amplitude_deg: 70.55550668364914
    mean_lift_N: 0.021204095551840982
    mean_lift_gf: 2.1622160015745417
    mean_drag_N: 0.013119999956721987
    lift_to_drag: 1.6161658248312063
    lift_coefficient: 1.4089376372869198
    aero_power_W: 0.05516017368967548
    damping_power_W: 0.000951555545865065
    input_power_W: 0.05611564246933878
    rotation_amplitude_deg: 66.9266112706745
    alpha_midstroke_deg: 24.974510311445353
    flip_phase_deg: -13.498520762215554
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.06502294216175714, 0.32541383869425106]
    - [0.06502294216175714, -0.32541383869425106]
    - [0.0024081376527461604, 0.0]
    - [2.077319057968125e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.973516876997899e-05}
  stable: true
  collocation_multipliers:
  - [0.06502294216175714, 0.32541383869425106]
  - [0.06502294216175714, -0.32541383869425106]
  - [0.0024081376527461604, 0.0]
  - [2.077319057968125e-08, 0.0]
  arclength: 5.382428395509835
  newton_iterations: 5
- parameter: 7.5829417807869595
  frequency_hz: 7.58294178079
  initial_state: [1.0876379549787325, -1.0815861807414449, 28.51354692443721, 18.91968013106992]
  metrics:
    stroke_amplitude_deg: 70.75154580552261
    mean_lift_N: 0.021347832865528868
    mean_lift_gf: 2.1768731284922853
    mean_drag_N: 0.013185458290350307
    lift_to_drag: 1.6190436764076788
    lift_coefficient: 1.4070808616637556
    aero_power_W: 0.055691026457232326
    damping_power_W: 0.0009584627940352254
    input_power_W: 0.05665687280477482
    rotation_amplitude_deg: 66.93847165429918
    alpha_midstroke_deg: 24.973201708258127
    flip_phase_deg: -13.562573655917591
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.05801948275976335, 0.32106013478872136]
    - [0.05801948275976335, -0.32106013478872136]
    - [0.001173567187676965, 0.0]
    - [4.2612053571389585e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013032052673840017}
  stable: true
  collocation_multipliers:
  - [0.05801948275976335, 0.32106013478872136]
  - [0.05801948275976335, -0.32106013478872136]
  - [0.001173567187676965, 0.0]
  - [4.2612053571389585e-08, 0.0]
  arclength: 5.419847735287491
  newton_iterations: 5
- parameter: 7.593797968447503
  frequency_hz: 7.59379796845
  initial_state: [1.0888463527281609, -1.086361178098812, 28.80056758615858, 18.37994789981898]
  metrics:
    stroke_amplitude_deg: 70.96501798145047
    mean_lift_N: 0.02151350200270223
    mean_lift_gf: 2.1937666790088595
    mean_drag_N: 0.013266527936837174
    lift_to_drag: 1.6216377114742797
    lift_coefficient: 1.4054550841795603
    aero_power_W: 0.056323976391534046
    damping_power_W: 0.0009662890084698767
    input_power_W: 0.057293180367367164
    rotation_amplitude_deg: 66.95498110299674
    alpha_midstroke_deg: 24.963622447384783
    flip_phase_deg: -13.623413671801469
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.13777390724240512, 0.29262912539914]
    - [0.13777390724240512, -0.29262912539914]
    - [0.0007819044703498316, 0.0]
    - [6.17121618384846e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0878086092444456e-05}
  stable: true
  collocation_multipliers:
  - [0.13777390724240512, 0.29262912539914]
  - [0.13777390724240512, -0.29262912539914]
  - [0.0007819044703498316, 0.0]
  - [6.17121618384846e-08, 0.0]
  arclength: 5.468492876998445
  newton_iterations: 4
- parameter: 7.610885540726185
  frequency_hz: 7.61088554073
  initial_state: [1.090827492136665, -1.0936066092305678, 29.255769334606036, 17.742225857618386]
  metrics:
    stroke_amplitude_deg: 71.30599377601953
    mean_lift_N: 0.02177846888746752
    mean_lift_gf: 2.220785781838601
    mean_drag_N: 0.013396970970372363
    lift_to_drag: 1.6256263401354667
    lift_coefficient: 1.402870102593474
    aero_power_W: 0.05733083526022584
    damping_power_W: 0.0009783861503397208
    input_power_W: 0.05830542805554283
    rotation_amplitude_deg: 66.98108240405917
    alpha_midstroke_deg: 24.968260886174278
    flip_phase_deg: -13.69886518744649
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.008246376360852077, 0.29893523558101204]
    - [0.008246376360852077, -0.29893523558101204]
    - [0.0009102282564680685, 0.0]
    - [5.619173488894849e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.506006643357563e-05}
  stable: true
  collocation_multipliers:
  - [0.008246376360852077, 0.29893523558101204]
  - [0.008246376360852077, -0.29893523558101204]
  - [0.0009102282564680685, 0.0]
  - [5.619173488894849e-08, 0.0]
  arclength: 5.531731561222685
  newton_iterations: 5
- parameter: 7.636366323858779
  frequency_hz: 7.63636632386
  initial_state: [1.0924080211218685, -1.0926912096723493, 29.83665453761879, 17.91912256249602]
  metrics:
    stroke_amplitude_deg: 71.6775763096072
    mean_lift_N: 0.022149362590044585
    mean_lift_gf: 2.258606414019526
    mean_drag_N: 0.013592520279305674
    lift_to_drag: 1.6295258079376584
    lift_coefficient: 1.4025994777084754
    aero_power_W: 0.05868686755058086
    damping_power_W: 0.0009853665451980567
    input_power_W: 0.05967343683645673
    rotation_amplitude_deg: 66.99018486919168
    alpha_midstroke_deg: 24.9443644167432
    flip_phase_deg: -13.635578682451477
    flip_duration: 0.15325
    floquet_multipliers:
    - [-0.1327047193921289, 0.2296320711610241]
    - [-0.1327047193921289, -0.2296320711610241]
    - [0.027425012625075212, 0.0]
    - [2.2034249846045605e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.015537803032588e-05}
  stable: true
  collocation_multipliers:
  - [-0.1327047193921289, 0.2296320711610241]
  - [-0.1327047193921289, -0.2296320711610241]
  - [0.027425012625075212, 0.0]
  - [2.2034249846045605e-09, 0.0]
  arclength: 5.6139418507141965
  newton_iterations: 6
- parameter: 7.656042637419687
  frequency_hz: 7.65604263742
  initial_state: [1.0927148114560516, -1.0883421140919491, 30.276669338020284, 17.264224895773204]
  metrics:
    stroke_amplitude_deg: 71.92177207681277
    mean_lift_N: 0.022429170416659493
    mean_lift_gf: 2.2871388717512597
    mean_drag_N: 0.01375043835554838
    lift_to_drag: 1.6311603918873756
    lift_coefficient: 1.4034480331328372
    aero_power_W: 0.059769454656086074
    damping_power_W: 0.0009901044281191468
    input_power_W: 0.06075417332573385
    rotation_amplitude_deg: 67.00536252705022
    alpha_midstroke_deg: 24.962653713268605
    flip_phase_deg: -13.626756224371825
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.06686099873812443, 0.2244069026988423]
    - [-0.06686099873812443, -0.2244069026988423]
    - [0.00019454129670092, 0.0]
    - [3.724972801197288e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.864837058178399e-05}
  stable: true
  collocation_multipliers:
  - [-0.06686099873812443, 0.2244069026988423]
  - [-0.06686099873812443, -0.2244069026988423]
  - [0.00019454129670092, 0.0]
  - [3.724972801197288e-07, 0.0]
  arclength: 5.696152140205708
  newton_iterations: 6
- parameter: 7.672795504904086
  frequency_hz: 7.6727955049
  initial_state: [1.0935224409074153, -1.0884271411163042, 30.66253962178735, 16.193373572216842]
  metrics:
    stroke_amplitude_deg: 72.1719220204099
    mean_lift_N: 0.02266966498518961
    mean_lift_gf: 2.311662492817589
    mean_drag_N: 0.013871060694574978
    lift_to_drag: 1.6343137330554538
    lift_coefficient: 1.4025355682513647
    aero_power_W: 0.06069029185795322
    damping_power_W: 0.000996864136614766
    input_power_W: 0.06169016607435742
    rotation_amplitude_deg: 67.02193490883629
    alpha_midstroke_deg: 24.928443107601424
    flip_phase_deg: -13.696441409221588
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.03354356002703017, 0.3047397416704103]
    - [0.03354356002703017, -0.3047397416704103]
    - [0.004073397152449266, 0.0]
    - [9.375731386194204e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.879351087827761e-05}
  stable: true
  collocation_multipliers:
  - [0.03354356002703017, 0.3047397416704103]
  - [0.03354356002703017, -0.3047397416704103]
  - [0.004073397152449266, 0.0]
  - [9.375731386194204e-09, 0.0]
  arclength: 5.77836242969722
  newton_iterations: 5
- parameter: 7.692866514989636
  frequency_hz: 7.69286651499
  initial_state: [1.0944389226989337, -1.0920050343760648, 31.191926560004696, 14.799734568328892]
  metrics:
    stroke_amplitude_deg: 72.51332006386403
    mean_lift_N: 0.022978992630596988
    mean_lift_gf: 2.343205134332008
    mean_drag_N: 0.014033316097713154
    lift_to_drag: 1.6374599182827219
    lift_coefficient: 1.4009788648635082
    aero_power_W: 0.061943412615534967
    damping_power_W: 0.0010093737994067054
    input_power_W: 0.06294241124339345
    rotation_amplitude_deg: 67.04908846410898
    alpha_midstroke_deg: 24.92720153211718
    flip_phase_deg: -13.808922005611496
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.08858435981940602, 0.30639148996256554]
    - [0.08858435981940602, -0.30639148996256554]
    - [0.010630121142670828, 0.0]
    - [3.282859780538812e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016483594039802443}
  stable: true
  collocation_multipliers:
  - [0.08858435981940602, 0.30639148996256554]
  - [0.08858435981940602, -0.30639148996256554]
  - [0.010630121142670828, 0.0]
  - [3.282859780538812e-09, 0.0]
  arclength: 5.885235806036185
  newton_iterations: 5
- parameter: 7.709513284811266
  frequency_hz: 7.70951328481
  initial_state: [1.0956729057037378, -1.0964054439619226, 31.614626858447558, 13.595976865165971]
  metrics:
    stroke_amplitude_deg: 72.81376233074297
    mean_lift_N: 0.02323253229528648
    mean_lift_gf: 2.3690589850036945
    mean_drag_N: 0.014151253660475836
    lift_to_drag: 1.64172962005299
    lift_coefficient: 1.3987118511673151
    aero_power_W: 0.06292714989856948
    damping_power_W: 0.0010197058497984825
    input_power_W: 0.06394657530299873
    rotation_amplitude_deg: 67.06602256776749
    alpha_midstroke_deg: 24.9436293714945
    flip_phase_deg: -13.921881125912797
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.1965203729881594, 0.280018835052974]
    - [0.1965203729881594, -0.280018835052974]
    - [0.03205389392276334, 0.0]
    - [8.728538628345573e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.385619838267358e-06}
  stable: true
  collocation_multipliers:
  - [0.1965203729881594, 0.280018835052974]
  - [0.1965203729881594, -0.280018835052974]
  - [0.03205389392276334, 0.0]
  - [8.728538628345573e-10, 0.0]
  arclength: 5.954703500656512
  newton_iterations: 5
- parameter: 7.736734518794308
  frequency_hz: 7.73673451879
  initial_state: [1.0974592636421687, -1.1047412586580054, 32.34528766129381, 11.79024956461144]
  metrics:
    stroke_amplitude_deg: 73.32036232098459
    mean_lift_N: 0.02366188740403826
    mean_lift_gf: 2.4128410215556038
    mean_drag_N: 0.01435677320579283
    lift_to_drag: 1.6481340942608815
    lift_coefficient: 1.3950743719078942
    aero_power_W: 0.06463646377017873
    damping_power_W: 0.0010384643127675157
    input_power_W: 0.06567609030849136
    rotation_amplitude_deg: 67.10009747098972
    alpha_midstroke_deg: 24.902324549383984
    flip_phase_deg: -14.095183412667708
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.20102989432646395, 0.2903160326992998]
    - [0.20102989432646395, -0.2903160326992998]
    - [0.008530587609094612, 0.0]
    - [2.768453808688103e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7696326618371646e-05}
  stable: true
  collocation_multipliers:
  - [0.20102989432646395, 0.2903160326992998]
  - [0.20102989432646395, -0.2903160326992998]
  - [0.008530587609094612, 0.0]
  - [2.768453808688103e-09, 0.0]
  arclength: 6.045011503662938
  newton_iterations: 7
- parameter: 7.744210913920056
  frequency_hz: 7.74421091392
  initial_state: [1.098080760531279, -1.107620446017974, 32.551476059453414, 11.302209486122251]
  metrics:
    stroke_amplitude_deg: 73.4701683636293
    mean_lift_N: 0.02378273889025096
    mean_lift_gf: 2.4251644435409605
    mean_drag_N: 0.014413188122828418
    lift_to_drag: 1.650067888351677
    lift_coefficient: 1.393792180926317
    aero_power_W: 0.06511674337596435
    damping_power_W: 0.0010441368461220329
    input_power_W: 0.06616307303364066
    rotation_amplitude_deg: 67.10810896446915
    alpha_midstroke_deg: 24.94079607835816
    flip_phase_deg: -14.145494597992057
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.0676749670677966, 0.3130205710123666]
    - [0.0676749670677966, -0.3130205710123666]
    - [0.0012574804376687498, 0.0]
    - [2.129456118915524e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.314252881160753e-05}
  stable: true
  collocation_multipliers:
  - [0.0676749670677966, 0.3130205710123666]
  - [0.0676749670677966, -0.3130205710123666]
  - [0.0012574804376687498, 0.0]
  - [2.129456118915524e-08, 0.0]
  arclength: 6.072103904564865
  newton_iterations: 4
- parameter: 7.752334231430958
  frequency_hz: 7.75233423143
  initial_state: [1.0988798938962363, -1.1107591848929046, 32.7605568368172, 10.850504090723396]
  metrics:
    stroke_amplitude_deg: 73.62980385989358
    mean_lift_N: 0.02391017494955694
    mean_lift_gf: 2.438159305120193
    mean_drag_N: 0.014466417859993695
    lift_to_drag: 1.652805496216142
    lift_coefficient: 1.3922687037395416
    aero_power_W: 0.06559696925009206
    damping_power_W: 0.001049471005777064
    input_power_W: 0.06665987796646072
    rotation_amplitude_deg: 67.12019579692192
    alpha_midstroke_deg: 24.895300333487477
    flip_phase_deg: -14.195685501037785
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [-0.032184707485483396, 0.2572053097168021]
    - [-0.032184707485483396, -0.2572053097168021]
    - [0.00013823349643218226, 0.0]
    - [3.086339765369243e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020158618649673038}
  stable: true
  collocation_multipliers:
  - [-0.032184707485483396, 0.2572053097168021]
  - [-0.032184707485483396, -0.2572053097168021]
  - [0.00013823349643218226, 0.0]
  - [3.086339765369243e-07, 0.0]
  arclength: 6.107324025737371
  newton_iterations: 4
- parameter: 7.7612837741856335
  frequency_hz: 7.76128377419
  initial_state: [1.099206188466842, -1.1134531004405275, 33.025974710557236, 10.364653633144266]
  metrics:
    stroke_amplitude_deg: 73.79968508405972
    mean_lift_N: 0.024060669739418925
    mean_lift_gf: 2.45350550283929
    mean_drag_N: 0.014546449274769016
    lift_to_drag: 1.6540579274663567
    lift_coefficient: 1.3913748225978753
    aero_power_W: 0.0662320639942736
    damping_power_W: 0.00105654007917594
    input_power_W: 0.06728838851906485
    rotation_amplitude_deg: 67.13400351297085
    alpha_midstroke_deg: 24.94583369325493
    flip_phase_deg: -14.239096024722812
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [-0.037365155555169796, 0.2721832254024843]
    - [-0.037365155555169796, -0.2721832254024843]
    - [1.909367948850669e-06, 5.750982315858404e-06]
    - [1.909367948850669e-06, -5.750982315858404e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2034410309803916e-06}
  stable: true
  collocation_multipliers:
  - [-0.037365155555169796, 0.2721832254024843]
  - [-0.037365155555169796, -0.2721832254024843]
  - [1.909367948850669e-06, 5.750982315858404e-06]
  - [1.909367948850669e-06, -5.750982315858404e-06]
  arclength: 6.153110183261628
  newton_iterations: 5
- parameter: 7.773842596170815
  frequency_hz: 7.77384259617
  initial_state: [1.1002525646041206, -1.1176548967108684, 33.357676013085495, 10.033628958278856]
  metrics:
    stroke_amplitude_deg: 74.03954423714042
    mean_lift_N: 0.02426302649966878
    mean_lift_gf: 2.4741401497625364
    mean_drag_N: 0.014637791699762719
    lift_to_drag: 1.6575605799925468
    lift_coefficient: 1.3895001070999806
    aero_power_W: 0.06700358405075821
    damping_power_W: 0.0010641207314885917
    input_power_W: 0.06807903861283189
    rotation_amplitude_deg: 67.14388658565133
    alpha_midstroke_deg: 24.93946063916431
    flip_phase_deg: -14.281351165326047
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.06748764047363642, 0.30114664305742134]
    - [0.06748764047363642, -0.30114664305742134]
    - [0.003277808489081957, 0.0]
    - [7.945902396136227e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001664804735205936}
  stable: true
  collocation_multipliers:
  - [0.06748764047363642, 0.30114664305742134]
  - [0.06748764047363642, -0.30114664305742134]
  - [0.003277808489081957, 0.0]
  - [7.945902396136227e-09, 0.0]
  arclength: 6.212632188043163
  newton_iterations: 4
- parameter: 7.793171790445926
  frequency_hz: 7.79317179045
  initial_state: [1.1005531734476819, -1.1183040364641141, 33.85321357467341, 10.491690494440302]
  metrics:
    stroke_amplitude_deg: 74.32562095624203
    mean_lift_N: 0.024570562502271062
    mean_lift_gf: 2.5055000945553334
    mean_drag_N: 0.014802123735715298
    lift_to_drag: 1.659934948590248
    lift_coefficient: 1.3893833117516325
    aero_power_W: 0.06821081157284377
    damping_power_W: 0.00107113863384242
    input_power_W: 0.0692859741535735
    rotation_amplitude_deg: 67.16314925381444
    alpha_midstroke_deg: 24.897103854729504
    flip_phase_deg: -14.239933510561384
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.015328534759851596, 0.12657069667728474]
    - [-0.015328534759851596, -0.12657069667728474]
    - [0.009736377342219311, 0.0]
    - [1.5213967024460706e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8077366111551984e-05}
  stable: true
  collocation_multipliers:
  - [-0.015328534759851596, 0.12657069667728474]
  - [-0.015328534759851596, -0.12657069667728474]
  - [0.009736377342219311, 0.0]
  - [1.5213967024460706e-08, 0.0]
  arclength: 6.2900107942591585
  newton_iterations: 5
- parameter: 7.80727947899116
  frequency_hz: 7.80727947899
  initial_state: [1.1001116937814917, -1.1154502078772064, 34.21023269378161, 10.748359727771874]
  metrics:
    stroke_amplitude_deg: 74.4992918929224
    mean_lift_N: 0.024791464244282767
    mean_lift_gf: 2.528025803335774
    mean_drag_N: 0.014931538268261312
    lift_to_drag: 1.660342276788712
    lift_coefficient: 1.3903079531226765
    aero_power_W: 0.06911331124660039
    damping_power_W: 0.0010748870476671038
    input_power_W: 0.07017716978933655
    rotation_amplitude_deg: 67.17348516212094
    alpha_midstroke_deg: 24.90260662986368
    flip_phase_deg: -14.200909262181979
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [-0.02279535605892713, 0.1618842116018832]
    - [-0.02279535605892713, -0.1618842116018832]
    - [0.0001734989751965084, 0.0]
    - [4.800228384725931e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015715231839710347}
  stable: true
  collocation_multipliers:
  - [-0.02279535605892713, 0.1618842116018832]
  - [-0.02279535605892713, -0.1618842116018832]
  - [0.0001734989751965084, 0.0]
  - [4.800228384725931e-07, 0.0]
  arclength: 6.340306888299556
  newton_iterations: 6
- parameter: 7.818271208232896
  frequency_hz: 7.81827120823
  initial_state: [1.100092178304575, -1.1129247667071662, 34.458801239656445, 10.574681860977297]
  metrics:
    stroke_amplitude_deg: 74.63583404098225
    mean_lift_N: 0.024953566863652486
    mean_lift_gf: 2.5445556702495233
    mean_drag_N: 0.015013689703460764
    lift_to_drag: 1.6620542555838562
    lift_coefficient: 1.3903654260615745
    aero_power_W: 0.06973690442505205
    damping_power_W: 0.0010770007313346559
    input_power_W: 0.07081422278144035
    rotation_amplitude_deg: 67.17937192239663
    alpha_midstroke_deg: 24.88404503297045
    flip_phase_deg: -14.203118386692113
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.094148963910169, 0.36521791772062534]
    - [0.094148963910169, -0.36521791772062534]
    - [0.00047087147653686394, 0.0]
    - [3.327152593471133e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.485328528224972e-06}
  stable: true
  collocation_multipliers:
  - [0.094148963910169, 0.36521791772062534]
  - [0.094148963910169, -0.36521791772062534]
  - [0.00047087147653686394, 0.0]
  - [3.327152593471133e-08, 0.0]
  arclength: 6.390602982339953
  newton_iterations: 5
- parameter: 7.834197433432532
  frequency_hz: 7.83419743343
  initial_state: [1.1001865916548637, -1.1121362509126034, 34.85613868829805, 9.776957167196892]
  metrics:
    stroke_amplitude_deg: 74.8716361985103
    mean_lift_N: 0.025199087192457503
    mean_lift_gf: 2.569591776239338
    mean_drag_N: 0.015135042117498677
    lift_to_drag: 1.6649499219644115
    lift_coefficient: 1.3895484941384308
    aero_power_W: 0.07072476440898828
    damping_power_W: 0.001083810498779572
    input_power_W: 0.07181785224271753
    rotation_amplitude_deg: 67.19145786569615
    alpha_midstroke_deg: 24.90296980081914
    flip_phase_deg: -14.262134574161065
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.09175764069614567, 0.29374945424083804]
    - [0.09175764069614567, -0.29374945424083804]
    - [0.001924715476993887, 0.0]
    - [1.1382049542554996e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012917867438194772}
  stable: true
  collocation_multipliers:
  - [0.09175764069614567, 0.29374945424083804]
  - [0.09175764069614567, -0.29374945424083804]
  - [0.001924715476993887, 0.0]
  - [1.1382049542554996e-08, 0.0]
  arclength: 6.455987904592469
  newton_iterations: 9
- parameter: 7.840657540534103
  frequency_hz: 7.84065754053
  initial_state: [1.1001370720349772, -1.1124600116269188, 35.031362759890754, 9.42516309736781]
  metrics:
    stroke_amplitude_deg: 74.97335379540736
    mean_lift_N: 0.02530269231709318
    mean_lift_gf: 2.5801565587731976
    mean_drag_N: 0.01518845735293686
    lift_to_drag: 1.6659158813255395
    lift_coefficient: 1.389186190582978
    aero_power_W: 0.07115968447516281
    damping_power_W: 0.0010874046962649092
    input_power_W: 0.07225487957901072
    rotation_amplitude_deg: 67.19583500650874
    alpha_midstroke_deg: 24.88594325895124
    flip_phase_deg: -14.290756962656248
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.0005610714233542785, 0.25335600877556386]
    - [0.0005610714233542785, -0.25335600877556386]
    - [0.001747190215799901, 0.0]
    - [1.8452291410278535e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010781842871223202}
  stable: true
  collocation_multipliers:
  - [0.0005610714233542785, 0.25335600877556386]
  - [0.0005610714233542785, -0.25335600877556386]
  - [0.001747190215799901, 0.0]
  - [1.8452291410278535e-08, 0.0]
  arclength: 6.4952188579439785
  newton_iterations: 4
- parameter: 7.849006912856096
  frequency_hz: 7.84900691286
  initial_state: [1.100380553218902, -1.1129671220163673, 35.24894509823398, 8.792178752622116]
  metrics:
    stroke_amplitude_deg: 75.11550237931367
    mean_lift_N: 0.025435569507372732
    mean_lift_gf: 2.593706261299499
    mean_drag_N: 0.015251004164487918
    lift_to_drag: 1.6677963780640526
    lift_coefficient: 1.3882429020005558
    aero_power_W: 0.07169953964167242
    damping_power_W: 0.001092313286112508
    input_power_W: 0.07280491778350244
    rotation_amplitude_deg: 67.20616507761025
    alpha_midstroke_deg: 24.861781483549475
    flip_phase_deg: -14.343648926732843
    flip_duration: 0.15025
    floquet_multipliers:
    - [-0.08359291155471785, 0.1865629615329031]
    - [-0.08359291155471785, -0.1865629615329031]
    - [0.0017917570474272663, 0.0]
    - [2.69114699865433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017945018159853707}
  stable: true
  collocation_multipliers:
  - [-0.08359291155471785, 0.1865629615329031]
  - [-0.08359291155471785, -0.1865629615329031]
  - [0.0017917570474272663, 0.0]
  - [2.69114699865433e-08, 0.0]
  arclength: 6.546219097300941
  newton_iterations: 4
- parameter: 7.863480665667938
  frequency_hz: 7.86348066567
  initial_state: [1.1002634060729253, -1.1145384107029697, 35.6591721392186, 7.932986485725839]
  metrics:
    stroke_amplitude_deg: 75.35754816407555
    mean_lift_N: 0.025674858085887486
    mean_lift_gf: 2.6181069056086925
    mean_drag_N: 0.015375116527411664
    lift_to_drag: 1.6698968128217329
    lift_coefficient: 1.3871948146603084
    aero_power_W: 0.07272545569858237
    damping_power_W: 0.0011019530525259976
    input_power_W: 0.07382832168007981
    rotation_amplitude_deg: 67.2267421802732
    alpha_midstroke_deg: 24.897431834912368
    flip_phase_deg: -14.417470904896243
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.13753440578688922, 0.1648167880491232]
    - [-0.13753440578688922, -0.1648167880491232]
    - [0.009147160061229955, 0.0]
    - [4.636824830807174e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2365565824531685e-05}
  stable: true
  collocation_multipliers:
  - [-0.13753440578688922, 0.1648167880491232]
  - [-0.13753440578688922, -0.1648167880491232]
  - [0.009147160061229955, 0.0]
  - [4.636824830807174e-09, 0.0]
  arclength: 6.612519408464993
  newton_iterations: 7
- parameter: 7.874456738236217
  frequency_hz: 7.87445673824
  initial_state: [1.1004650665879252, -1.1162060968812515, 35.96097429862624, 7.139908342477959]
  metrics:
    stroke_amplitude_deg: 75.55160759192968
    mean_lift_N: 0.02585469209388351
    mean_lift_gf: 2.6364448709685275
    mean_drag_N: 0.015459895314073456
    lift_to_drag: 1.6723717443511703
    lift_coefficient: 1.3858726339917433
    aero_power_W: 0.07347283598870673
    damping_power_W: 0.0011092112420120104
    input_power_W: 0.0745874822778014
    rotation_amplitude_deg: 67.23491633813664
    alpha_midstroke_deg: 24.854523101588956
    flip_phase_deg: -14.48776771004919
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.10570851012660767, 0.3225540945092274]
    - [0.10570851012660767, -0.3225540945092274]
    - [5.342525975107219e-05, 0.0]
    - [2.939963811018993e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.28680861276751e-05}
  stable: true
  collocation_multipliers:
  - [0.10570851012660767, 0.3225540945092274]
  - [0.10570851012660767, -0.3225540945092274]
  - [5.342525975107219e-05, 0.0]
  - [2.939963811018993e-07, 0.0]
  arclength: 6.6522995951634245
  newton_iterations: 7
- parameter: 7.8770122784571805
  frequency_hz: 7.87701227846
  initial_state: [1.100221253731527, -1.116539009923164, 36.054883124085976, 6.992613907820807]
  metrics:
    stroke_amplitude_deg: 75.59771975214622
    mean_lift_N: 0.02590374447259513
    mean_lift_gf: 2.641446821554265
    mean_drag_N: 0.015493092343205962
    lift_to_drag: 1.6719544361300118
    lift_coefficient: 1.3859088926061478
    aero_power_W: 0.07371821542578205
    damping_power_W: 0.0011121067029381175
    input_power_W: 0.07481703402181197
    rotation_amplitude_deg: 67.24782216382312
    alpha_midstroke_deg: 24.910207038673732
    flip_phase_deg: -14.498969881905165
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.034470525947221074, 0.2479104120146653]
    - [-0.034470525947221074, -0.2479104120146653]
    - [0.00014691812086068786, 0.0]
    - [1.9065776228757125e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017760804183071814}
  stable: true
  collocation_multipliers:
  - [-0.034470525947221074, 0.2479104120146653]
  - [-0.034470525947221074, -0.2479104120146653]
  - [0.00014691812086068786, 0.0]
  - [1.9065776228757125e-07, 0.0]
  arclength: 6.676167707182483
  newton_iterations: 4
- parameter: 7.8793103710171675
  frequency_hz: 7.87931037102
  initial_state: [1.1005963001680485, -1.1171503881259977, 36.097832542013734, 6.757973989889931]
  metrics:
    stroke_amplitude_deg: 75.64217708155907
    mean_lift_N: 0.025936013227732736
    mean_lift_gf: 2.6447373188329077
    mean_drag_N: 0.015498485467123489
    lift_to_drag: 1.6734546922504194
    lift_coefficient: 1.3851963369447922
    aero_power_W: 0.07381367795101577
    damping_power_W: 0.0011128695674473034
    input_power_W: 0.07493152611249958
    rotation_amplitude_deg: 67.24469396184047
    alpha_midstroke_deg: 24.851936576602252
    flip_phase_deg: -14.521767502186623
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.1531339941251377, 0.194773698686244]
    - [-0.1531339941251377, -0.194773698686244]
    - [0.011788413687499407, 0.0]
    - [2.5813732452940524e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.644191430220027e-05}
  stable: true
  collocation_multipliers:
  - [-0.1531339941251377, 0.194773698686244]
  - [-0.1531339941251377, -0.194773698686244]
  - [0.011788413687499407, 0.0]
  - [2.5813732452940524e-09, 0.0]
  arclength: 6.691681979994871
  newton_iterations: 4
- parameter: 7.888613525507785
  frequency_hz: 7.88861352551
  initial_state: [1.10061576774258, -1.118545062532801, 36.354211009050516, 6.207850058222836]
  metrics:
    stroke_amplitude_deg: 75.80013594581514
    mean_lift_N: 0.02608853691013873
    mean_lift_gf: 2.660290406014157
    mean_drag_N: 0.015571049405054821
    lift_to_drag: 1.6754514247234757
    lift_coefficient: 1.384270507504465
    aero_power_W: 0.07445064120990766
    damping_power_W: 0.0011187079239942856
    input_power_W: 0.07557752746189858
    rotation_amplitude_deg: 67.25209981579128
    alpha_midstroke_deg: 24.904458907584697
    flip_phase_deg: -14.571625218945375
    flip_duration: 0.148
    floquet_multipliers:
    - [-0.006270708829166969, 0.26292631056740384]
    - [-0.006270708829166969, -0.26292631056740384]
    - [-5.056615626253579e-06, 7.018694909200474e-07]
    - [-5.056615626253579e-06, -7.018694909200474e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010821110813342105}
  stable: true
  collocation_multipliers:
  - [-0.006270708829166969, 0.26292631056740384]
  - [-0.006270708829166969, -0.26292631056740384]
  - [-5.056615626253579e-06, 7.018694909200474e-07]
  - [-5.056615626253579e-06, -7.018694909200474e-07]
  arclength: 6.711850534650975
  newton_iterations: 7
- parameter: 7.8901046794085365
  frequency_hz: 7.89010467941
  initial_state: [1.1006144654316719, -1.1189313235333296, 36.40400395600388, 6.073368237242462]
  metrics:
    stroke_amplitude_deg: 75.83116628703063
    mean_lift_N: 0.026115936732211867
    mean_lift_gf: 2.6630844102942257
    mean_drag_N: 0.01558609381985853
    lift_to_drag: 1.675592167868069
    lift_coefficient: 1.3840672032113641
    aero_power_W: 0.074576580258859
    damping_power_W: 0.0011202385915892975
    input_power_W: 0.07570105050504593
    rotation_amplitude_deg: 67.25643977172261
    alpha_midstroke_deg: 24.848168554211195
    flip_phase_deg: -14.583036443212436
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.10804954132169797, 0.30856304948342206]
    - [0.10804954132169797, -0.30856304948342206]
    - [0.0005024151486273331, 0.0]
    - [3.266578782397676e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5899549205791015e-05}
  stable: true
  collocation_multipliers:
  - [0.10804954132169797, 0.30856304948342206]
  - [0.10804954132169797, -0.30856304948342206]
  - [0.0005024151486273331, 0.0]
  - [3.266578782397676e-08, 0.0]
  arclength: 6.723951667444638
  newton_iterations: 3
- parameter: 7.891521401953824
  frequency_hz: 7.89152140195
  initial_state: [1.100435456945775, -1.11909748622149, 36.459161145243975, 5.995109826643386]
  metrics:
    stroke_amplitude_deg: 75.85678705594032
    mean_lift_N: 0.026144054796770993
    mean_lift_gf: 2.6659516549250757
    mean_drag_N: 0.015606000013419852
    lift_to_drag: 1.6752566176015184
    lift_coefficient: 1.3841244834635484
    aero_power_W: 0.07472225186934242
    damping_power_W: 0.0011219777407178192
    input_power_W: 0.07583591401187045
    rotation_amplitude_deg: 67.25980072031592
    alpha_midstroke_deg: 24.88590592243436
    flip_phase_deg: -14.588627460525514
    flip_duration: 0.148
    floquet_multipliers:
    - [0.21216945134642062, 0.23189191432582942]
    - [0.21216945134642062, -0.23189191432582942]
    - [0.043296850686629626, 0.0]
    - [4.099876816503475e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010965250828895133}
  stable: true
  collocation_multipliers:
  - [0.21216945134642062, 0.23189191432582942]
  - [0.21216945134642062, -0.23189191432582942]
  - [0.043296850686629626, 0.0]
  - [4.099876816503475e-10, 0.0]
  arclength: 6.7396831400764
  newton_iterations: 4
- parameter: 7.89238270208703
  frequency_hz: 7.89238270209
  initial_state: [1.1002829487464854, -1.1190079491242149, 36.488328168513405, 6.000585841636687]
  metrics:
    stroke_amplitude_deg: 75.8671216738267
    mean_lift_N: 0.026159433774543363
    mean_lift_gf: 2.667519874222427
    mean_drag_N: 0.015617371432452494
    lift_to_drag: 1.6750215545354026
    lift_coefficient: 1.384259214422615
    aero_power_W: 0.07480071576060932
    damping_power_W: 0.001122665537486776
    input_power_W: 0.07590812080901335
    rotation_amplitude_deg: 67.26523973958682
    alpha_midstroke_deg: 24.855763740244797
    flip_phase_deg: -14.58778326205975
    flip_duration: 0.148
    floquet_multipliers:
    - [0.12467002563579838, 0.2551985276746171]
    - [0.12467002563579838, -0.2551985276746171]
    - [0.02658854472522945, 0.0]
    - [8.202222874272177e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020103895235577148}
  stable: true
  collocation_multipliers:
  - [0.12467002563579838, 0.2551985276746171]
  - [0.12467002563579838, -0.2551985276746171]
  - [0.02658854472522945, 0.0]
  - [8.202222874272177e-10, 0.0]
  arclength: 6.749908597287044
  newton_iterations: 3
- parameter: 7.896536052744414
  frequency_hz: 7.89653605274
  initial_state: [1.100836376013155, -1.120320838528456, 36.578658821369565, 5.615266749966784]
  metrics:
    stroke_amplitude_deg: 75.94969009558471
    mean_lift_N: 0.02622205385232669
    mean_lift_gf: 2.6739053450797865
    mean_drag_N: 0.015632786720081386
    lift_to_drag: 1.6773755263124435
    lift_coefficient: 1.3831013932802474
    aero_power_W: 0.07500813565537942
    damping_power_W: 0.0011246130307238532
    input_power_W: 0.07614315926773965
    rotation_amplitude_deg: 67.26471197344705
    alpha_midstroke_deg: 24.90270654925943
    flip_phase_deg: -14.624923475187803
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.07724094563145417, 0.2694588825806744]
    - [0.07724094563145417, -0.2694588825806744]
    - [0.00603894448943471, 0.0]
    - [3.7045137930671996e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001367237941857827}
  stable: true
  collocation_multipliers:
  - [0.07724094563145417, 0.2694588825806744]
  - [0.07724094563145417, -0.2694588825806744]
  - [0.00603894448943471, 0.0]
  - [3.7045137930671996e-09, 0.0]
  arclength: 6.756555144473963
  newton_iterations: 5
- parameter: 7.897444694188498
  frequency_hz: 7.89744469419
  initial_state: [1.100726057692485, -1.1203392573469073, 36.60901848277248, 5.587698839155248]
  metrics:
    stroke_amplitude_deg: 75.96302123974675
    mean_lift_N: 0.026238221636598093
    mean_lift_gf: 2.6755540002547344
    mean_drag_N: 0.015643241172706823
    lift_to_drag: 1.677288059866814
    lift_coefficient: 1.3831501309766874
    aero_power_W: 0.0750868137174785
    damping_power_W: 0.0011253144498758515
    input_power_W: 0.07621844805376243
    rotation_amplitude_deg: 67.26552328093764
    alpha_midstroke_deg: 24.8670635832981
    flip_phase_deg: -14.626903480518683
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.20814648762371665, 0.23458499285004772]
    - [0.20814648762371665, -0.23458499285004772]
    - [0.030325125615301762, 0.0]
    - [5.787241565497028e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.291806733755892e-05}
  stable: true
  collocation_multipliers:
  - [0.20814648762371665, 0.23458499285004772]
  - [0.20814648762371665, -0.23458499285004772]
  - [0.030325125615301762, 0.0]
  - [5.787241565497028e-10, 0.0]
  arclength: 6.765195655816958
  newton_iterations: 3
- parameter: 7.898235352466283
  frequency_hz: 7.89823535247
  initial_state: [1.1005454317278467, -1.1202067765955024, 36.63792831280077, 5.595509927552049]
  metrics:
    stroke_amplitude_deg: 75.9719403579991
    mean_lift_N: 0.02625278847336621
    mean_lift_gf: 2.67703940421716
    mean_drag_N: 0.015654580849179138
    lift_to_drag: 1.6770036020953445
    lift_coefficient: 1.3833161004986487
    aero_power_W: 0.07516463090415675
    damping_power_W: 0.001125963459991368
    input_power_W: 0.07628980973854022
    rotation_amplitude_deg: 67.26796212175806
    alpha_midstroke_deg: 24.90331680100547
    flip_phase_deg: -14.625634278025764
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.19546861939318905, 0.2376013664577817]
    - [0.19546861939318905, -0.2376013664577817]
    - [0.03348542980206171, 0.0]
    - [5.16331128832262e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.028480226372869e-05}
  stable: true
  collocation_multipliers:
  - [0.19546861939318905, 0.2376013664577817]
  - [0.19546861939318905, -0.2376013664577817]
  - [0.03348542980206171, 0.0]
  - [5.16331128832262e-10, 0.0]
  arclength: 6.776428320562852
  newton_iterations: 3
- parameter: 7.900492349855072
  frequency_hz: 7.90049234986
  initial_state: [1.100484660978591, -1.1205953537547504, 36.70896045664797, 5.4527713653689815]
  metrics:
    stroke_amplitude_deg: 76.01323822269765
    mean_lift_N: 0.026292812766401996
    mean_lift_gf: 2.681120746269317
    mean_drag_N: 0.015676853751871354
    lift_to_drag: 1.67717407986047
    lift_coefficient: 1.3831294793365492
    aero_power_W: 0.07534636563781016
    damping_power_W: 0.001127948992871569
    input_power_W: 0.07646744523775359
    rotation_amplitude_deg: 67.27053222981968
    alpha_midstroke_deg: 24.860013609992023
    flip_phase_deg: -14.637970462537591
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [-0.01416914368343409, 0.2691059551134318]
    - [-0.01416914368343409, -0.2691059551134318]
    - [0.00017199452582475867, 0.0]
    - [1.332263518943773e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.983421515895075e-05}
  stable: true
  collocation_multipliers:
  - [-0.01416914368343409, 0.2691059551134318]
  - [-0.01416914368343409, -0.2691059551134318]
  - [0.00017199452582475867, 0.0]
  - [1.332263518943773e-07, 0.0]
  arclength: 6.791030784732514
  newton_iterations: 4
- parameter: 7.903939095860224
  frequency_hz: 7.90393909586
  initial_state: [1.1007715394750173, -1.1215455404659633, 36.793126990375214, 5.185314390456518]
  metrics:
    stroke_amplitude_deg: 76.07910092138323
    mean_lift_N: 0.02634729214569165
    mean_lift_gf: 2.6866760969027803
    mean_drag_N: 0.015695453867301548
    lift_to_drag: 1.6786575506797643
    lift_coefficient: 1.3823901948861421
    aero_power_W: 0.07554687023861995
    damping_power_W: 0.0011298346134495933
    input_power_W: 0.0766834519300566
    rotation_amplitude_deg: 67.27420284609448
    alpha_midstroke_deg: 24.89070834320216
    flip_phase_deg: -14.663267393622148
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.038335330753415144, 0.25365152221290216]
    - [-0.038335330753415144, -0.25365152221290216]
    - [0.0004203865484686239, 0.0]
    - [5.8050479459323915e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.798610152834874e-05}
  stable: true
  collocation_multipliers:
  - [-0.038335330753415144, 0.25365152221290216]
  - [-0.038335330753415144, -0.25365152221290216]
  - [0.0004203865484686239, 0.0]
  - [5.8050479459323915e-08, 0.0]
  arclength: 6.810013988153074
  newton_iterations: 3
- parameter: 7.907374392989961
  frequency_hz: 7.90737439299
  initial_state: [1.1007871947660262, -1.1225140384012997, 36.9055846569158, 4.908157737526187]
  metrics:
    stroke_amplitude_deg: 76.15023926368139
    mean_lift_N: 0.026410423516088605
    mean_lift_gf: 2.693113705096909
    mean_drag_N: 0.01572866002585435
    lift_to_drag: 1.6791273682993886
    lift_coefficient: 1.3819132736453816
    aero_power_W: 0.07583121450089629
    damping_power_W: 0.0011332448523512333
    input_power_W: 0.07696362461939998
    rotation_amplitude_deg: 67.2812173334726
    alpha_midstroke_deg: 24.89823515054453
    flip_phase_deg: -14.686869067786832
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.14411152847600447, 0.2790884466951428]
    - [0.14411152847600447, -0.2790884466951428]
    - [0.004568235498186613, 0.0]
    - [3.7224676981834514e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.084582296725046e-05}
  stable: true
  collocation_multipliers:
  - [0.14411152847600447, 0.2790884466951428]
  - [0.14411152847600447, -0.2790884466951428]
  - [0.004568235498186613, 0.0]
  - [3.7224676981834514e-09, 0.0]
  arclength: 6.834692152599802
  newton_iterations: 4
- parameter: 7.9133805926589815
  frequency_hz: 7.91338059266
  initial_state: [1.1008590865374932, -1.1236670832082223, 37.06996961990607, 4.567113886967432]
  metrics:
    stroke_amplitude_deg: 76.25533021562728
    mean_lift_N: 0.026509643210928788
    mean_lift_gf: 2.703231298244435
    mean_drag_N: 0.01577374543752616
    lift_to_drag: 1.6806181712468646
    lift_coefficient: 1.3811852589121243
    aero_power_W: 0.07623956762912326
    damping_power_W: 0.001137027605158892
    input_power_W: 0.07738061351241046
    rotation_amplitude_deg: 67.28609574717453
    alpha_midstroke_deg: 24.85505386300364
    flip_phase_deg: -14.717906036928367
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.19634954014812092, 0.24017880135020067]
    - [0.19634954014812092, -0.24017880135020067]
    - [0.010867638880437777, 0.0]
    - [1.5273014934476037e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1928744758066126e-05}
  stable: true
  collocation_multipliers:
  - [0.19634954014812092, 0.24017880135020067]
  - [0.19634954014812092, -0.24017880135020067]
  - [0.010867638880437777, 0.0]
  - [1.5273014934476037e-09, 0.0]
  arclength: 6.866773766380548
  newton_iterations: 4
- parameter: 7.921939923280897
  frequency_hz: 7.92193992328
  initial_state: [1.1009104539267731, -1.125499653599234, 37.318286312313305, 4.081911588781791]
  metrics:
    stroke_amplitude_deg: 76.41186270140145
    mean_lift_N: 0.026656252831365093
    mean_lift_gf: 2.718181318938179
    mean_drag_N: 0.015844282120545866
    lift_to_drag: 1.682389434154227
    lift_coefficient: 1.380152281463065
    aero_power_W: 0.07686115749102307
    damping_power_W: 0.0011431424615531624
    input_power_W: 0.07800806928638176
    rotation_amplitude_deg: 67.29506482659703
    alpha_midstroke_deg: 24.878176321651907
    flip_phase_deg: -14.760810019627224
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.07408485923942881, 0.28243566782208634]
    - [0.07408485923942881, -0.28243566782208634]
    - [0.0005678414062538612, 0.0]
    - [3.09313362528181e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8319793580529364e-05}
  stable: true
  collocation_multipliers:
  - [0.07408485923942881, 0.28243566782208634]
  - [0.07408485923942881, -0.28243566782208634]
  - [0.0005678414062538612, 0.0]
  - [3.09313362528181e-08, 0.0]
  arclength: 6.908479864295518
  newton_iterations: 4
- parameter: 7.930367389707442
  frequency_hz: 7.93036738971
  initial_state: [1.1007975151800256, -1.127021876824393, 37.56392283584072, 3.6898222323849765]
  metrics:
    stroke_amplitude_deg: 76.55861976373134
    mean_lift_N: 0.026800676687698484
    mean_lift_gf: 2.7329084537225743
    mean_drag_N: 0.015916336240768707
    lift_to_drag: 1.6838471041501508
    lift_coefficient: 1.3793787329270413
    aero_power_W: 0.07748153162404846
    damping_power_W: 0.0011489708169597677
    input_power_W: 0.07862944437225448
    rotation_amplitude_deg: 67.30718919508382
    alpha_midstroke_deg: 24.865863413656587
    flip_phase_deg: -14.794867592219425
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.07978861961274315, 0.27462109657976314]
    - [0.07978861961274315, -0.27462109657976314]
    - [5.160514911535845e-05, 0.0]
    - [3.4253246078672374e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3456393621867757e-05}
  stable: true
  collocation_multipliers:
  - [0.07978861961274315, 0.27462109657976314]
  - [0.07978861961274315, -0.27462109657976314]
  - [5.160514911535845e-05, 0.0]
  - [3.4253246078672374e-07, 0.0]
  arclength: 6.962697791584979
  newton_iterations: 4
- parameter: 7.943901695696027
  frequency_hz: 7.9439016957
  initial_state: [1.1008597897225318, -1.1298776639811279, 37.945293803089115, 3.4508970251327855]
  metrics:
    stroke_amplitude_deg: 76.79290162314489
    mean_lift_N: 0.02703285610811603
    mean_lift_gf: 2.7565841656545333
    mean_drag_N: 0.016028743312827547
    lift_to_drag: 1.6865237392929031
    lift_coefficient: 1.3781440867757901
    aero_power_W: 0.07843690593113264
    damping_power_W: 0.0011569045790611409
    input_power_W: 0.0795950054938053
    rotation_amplitude_deg: 67.32222810739394
    alpha_midstroke_deg: 24.862203940910465
    flip_phase_deg: -14.819792105818847
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.23295958380705037, 0.23171109043076935]
    - [0.23295958380705037, -0.23171109043076935]
    - [0.04460573751534589, 0.0]
    - [3.0841611679327516e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5013298938792797e-05}
  stable: true
  collocation_multipliers:
  - [0.23295958380705037, 0.23171109043076935]
  - [0.23295958380705037, -0.23171109043076935]
  - [0.04460573751534589, 0.0]
  - [3.0841611679327516e-10, 0.0]
  arclength: 7.033181097061279
  newton_iterations: 5
- parameter: 7.96781055262157
  frequency_hz: 7.96781055262
  initial_state: [1.099663392647074, -1.1299290744805934, 38.57521191736107, 5.0518058494816005]
  metrics:
    stroke_amplitude_deg: 77.1029566019312
    mean_lift_N: 0.027428493064592375
    mean_lift_gf: 2.7969279075517504
    mean_drag_N: 0.016242347260076593
    lift_to_drag: 1.6887025394421367
    lift_coefficient: 1.3787783529040931
    aero_power_W: 0.08005625801893786
    damping_power_W: 0.0011635948904622035
    input_power_W: 0.08121613918422982
    rotation_amplitude_deg: 67.34074953695831
    alpha_midstroke_deg: 24.820867287233618
    flip_phase_deg: -14.745171611199014
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.6922209175280438, 0.0]
    - [0.3966691896278764, 0.0]
    - [0.05416594429301548, 0.0]
    - [8.661809336868313e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.572644313733255e-05}
  stable: true
  collocation_multipliers:
  - [0.6922209175280438, 0.0]
  - [0.3966691896278764, 0.0]
  - [0.05416594429301548, 0.0]
  - [8.661809336868313e-11, 0.0]
  arclength: 7.124809394180469
  newton_iterations: 7
- parameter: 7.98367134514796
  frequency_hz: 7.98367134515
  initial_state: [1.0988127742723115, -1.1272902702251975, 38.97490769268764, 5.653838785792809]
  metrics:
    stroke_amplitude_deg: 77.29845013416643
    mean_lift_N: 0.027682026498066975
    mean_lift_gf: 2.8227811228163517
    mean_drag_N: 0.016374300299901168
    lift_to_drag: 1.6905776730034723
    lift_coefficient: 1.3789978138411358
    aero_power_W: 0.08109473412874364
    damping_power_W: 0.0011673235406559374
    input_power_W: 0.0822687528655256
    rotation_amplitude_deg: 67.34438013635545
    alpha_midstroke_deg: 24.848902405712856
    flip_phase_deg: -14.734099155224985
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.03928465378055496, 0.2168932157154981]
    - [-0.03928465378055496, -0.2168932157154981]
    - [0.0005041313694431092, 0.0]
    - [5.2573969461849543e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.138200583835503e-05}
  stable: true
  collocation_multipliers:
  - [-0.03928465378055496, 0.2168932157154981]
  - [-0.03928465378055496, -0.2168932157154981]
  - [0.0005041313694431092, 0.0]
  - [5.2573969461849543e-08, 0.0]
  arclength: 7.179786372451982
  newton_iterations: 6
- parameter: 7.992763410555335
  frequency_hz: 7.99276341056
  initial_state: [1.0983120833746316, -1.1266139969667182, 39.222676168158635, 5.514539283116884]
  metrics:
    stroke_amplitude_deg: 77.42801253378167
    mean_lift_N: 0.027832486903215777
    mean_lift_gf: 2.8381238142704976
    mean_drag_N: 0.016451755804840828
    lift_to_drag: 1.691763920725485
    lift_coefficient: 1.3787148249603405
    aero_power_W: 0.08174288678679162
    damping_power_W: 0.0011716936056174053
    input_power_W: 0.08291919768203726
    rotation_amplitude_deg: 67.35514768304168
    alpha_midstroke_deg: 24.833236023932738
    flip_phase_deg: -14.758527672076534
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.01000603297011866, 0.23563117893524055]
    - [0.01000603297011866, -0.23563117893524055]
    - [4.6749152749373204e-05, 0.0]
    - [4.791501205527802e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5684205314450294e-05}
  stable: true
  collocation_multipliers:
  - [0.01000603297011866, 0.23563117893524055]
  - [0.01000603297011866, -0.23563117893524055]
  - [4.6749152749373204e-05, 0.0]
  - [4.791501205527802e-07, 0.0]
  arclength: 7.234763350723496
  newton_iterations: 5
- parameter: 8.00312910566074
  frequency_hz: 8.00312910566
  initial_state: [1.0977407238681394, -1.1259162710318114, 39.51434955917766, 5.175781694189079]
  metrics:
    stroke_amplitude_deg: 77.58411754901131
    mean_lift_N: 0.02800700950309653
    mean_lift_gf: 2.855920166733444
    mean_drag_N: 0.016542041341668402
    lift_to_drag: 1.6930806134880443
    lift_coefficient: 1.3782056134393101
    aero_power_W: 0.08250918747137356
    damping_power_W: 0.0011775630972619792
    input_power_W: 0.08368584839727565
    rotation_amplitude_deg: 67.36877476915959
    alpha_midstroke_deg: 24.82217546200588
    flip_phase_deg: -14.799057007976087
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.19745252080545644, 0.27016426499759477]
    - [0.19745252080545644, -0.27016426499759477]
    - [0.000811174079617953, 0.0]
    - [1.2616870348363869e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0780453053535217e-05}
  stable: true
  collocation_multipliers:
  - [0.19745252080545644, 0.27016426499759477]
  - [0.19745252080545644, -0.27016426499759477]
  - [0.000811174079617953, 0.0]
  - [1.2616870348363869e-08, 0.0]
  arclength: 7.306233422476463
  newton_iterations: 4
- parameter: 8.017980844723244
  frequency_hz: 8.01798084472
  initial_state: [1.0969668544385434, -1.1256690753122507, 39.931463952901915, 4.570705220323954]
  metrics:
    stroke_amplitude_deg: 77.81305009514367
    mean_lift_N: 0.028256861193153914
    mean_lift_gf: 2.881397948652589
    mean_drag_N: 0.01666563444914837
    lift_to_drag: 1.6955166801104213
    lift_coefficient: 1.3772144876562264
    aero_power_W: 0.08360051058030393
    damping_power_W: 0.00118616831233717
    input_power_W: 0.08478639697317353
    rotation_amplitude_deg: 67.38369714700089
    alpha_midstroke_deg: 24.85207080449955
    flip_phase_deg: -14.86635886495526
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.28032152051393344, 0.22040089783966452]
    - [0.28032152051393344, -0.22040089783966452]
    - [0.021128330243600654, 0.0]
    - [4.102191360693048e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3250554055761243e-06}
  stable: true
  collocation_multipliers:
  - [0.28032152051393344, 0.22040089783966452]
  - [0.28032152051393344, -0.22040089783966452]
  - [0.021128330243600654, 0.0]
  - [4.102191360693048e-10, 0.0]
  arclength: 7.399144515755322
  newton_iterations: 5
- parameter: 8.031997387159311
  frequency_hz: 8.03199738716
  initial_state: [1.0966003462514937, -1.1257291509836578, 40.31490449272292, 3.7248336478984267]
  metrics:
    stroke_amplitude_deg: 78.04269253110625
    mean_lift_N: 0.02849149277460982
    mean_lift_gf: 2.905323711421313
    mean_drag_N: 0.016771510993882154
    lift_to_drag: 1.6988029751763474
    lift_coefficient: 1.375676027413728
    aero_power_W: 0.08459832173095051
    damping_power_W: 0.0011944173935689675
    input_power_W: 0.08580930691796318
    rotation_amplitude_deg: 67.39706206941469
    alpha_midstroke_deg: 24.808351792453507
    flip_phase_deg: -14.948795725767521
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.15769723604730698, 0.26846747181143094]
    - [0.15769723604730698, -0.26846747181143094]
    - [0.004045932123703494, 0.0]
    - [2.78283690410178e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001930768822027537}
  stable: true
  collocation_multipliers:
  - [0.15769723604730698, 0.26846747181143094]
  - [0.15769723604730698, -0.26846747181143094]
  - [0.004045932123703494, 0.0]
  - [2.78283690410178e-09, 0.0]
  arclength: 7.45953672638658
  newton_iterations: 5
- parameter: 8.040936054373589
  frequency_hz: 8.04093605437
  initial_state: [1.0955973613908285, -1.1260776923368958, 40.60392285402806, 3.4415982618140224]
  metrics:
    stroke_amplitude_deg: 78.1839124158607
    mean_lift_N: 0.02865323011738932
    mean_lift_gf: 2.9218163304889355
    mean_drag_N: 0.016864655016447575
    lift_to_drag: 1.6990107469998474
    lift_coefficient: 1.3754288942686659
    aero_power_W: 0.08537413226077482
    damping_power_W: 0.0012016600825187397
    input_power_W: 0.08656409694476122
    rotation_amplitude_deg: 67.40983323072726
    alpha_midstroke_deg: 24.8230559540244
    flip_phase_deg: -14.984654002440989
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.05092204010237038, 0.25074110776347214]
    - [0.05092204010237038, -0.25074110776347214]
    - [0.00256243076762927, 0.0]
    - [6.335039217185707e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013510680461214573}
  stable: true
  collocation_multipliers:
  - [0.05092204010237038, 0.25074110776347214]
  - [0.05092204010237038, -0.25074110776347214]
  - [0.00256243076762927, 0.0]
  - [6.335039217185707e-09, 0.0]
  arclength: 7.538046600207216
  newton_iterations: 4
- parameter: 8.055155309998915
  frequency_hz: 8.05515531
  initial_state: [1.0949941689542493, -1.12674258298695, 41.01523589216454, 2.5486036552878306]
  metrics:
    stroke_amplitude_deg: 78.4249723859693
    mean_lift_N: 0.02889915297965677
    mean_lift_gf: 2.9468934834685414
    mean_drag_N: 0.016980432143182983
    lift_to_drag: 1.7019091584932786
    lift_coefficient: 1.3738556352477709
    aero_power_W: 0.08645673120306996
    damping_power_W: 0.0012114530795784336
    input_power_W: 0.08766138684227334
    rotation_amplitude_deg: 67.42769887431825
    alpha_midstroke_deg: 24.81460818480651
    flip_phase_deg: -15.069350858640904
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.09742578104892549, 0.25460091989087946]
    - [0.09742578104892549, -0.25460091989087946]
    - [0.007506425850136785, 0.0]
    - [1.863355142878178e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.754201273681037e-05}
  stable: true
  collocation_multipliers:
  - [0.09742578104892549, 0.25460091989087946]
  - [0.09742578104892549, -0.25460091989087946]
  - [0.007506425850136785, 0.0]
  - [1.863355142878178e-09, 0.0]
  arclength: 7.640109436174042
  newton_iterations: 4
- parameter: 8.075110427723866
  frequency_hz: 8.07511042772
  initial_state: [1.094097269418375, -1.128049744040246, 41.58555710400866, 1.4005104476830517]
  metrics:
    stroke_amplitude_deg: 78.75786632620051
    mean_lift_N: 0.029243089098840956
    mean_lift_gf: 2.9819652071646234
    mean_drag_N: 0.017138014748433864
    lift_to_drag: 1.7063288559436733
    lift_coefficient: 1.3716742780385747
    aero_power_W: 0.08795718135857399
    damping_power_W: 0.001224449438523735
    input_power_W: 0.08919007874310403
    rotation_amplitude_deg: 67.44468268584582
    alpha_midstroke_deg: 24.84303517427456
    flip_phase_deg: -15.177269625848698
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.16943591731182384, 0.25847311009289187]
    - [0.16943591731182384, -0.25847311009289187]
    - [0.004451258451493227, 0.0]
    - [2.2216713429815378e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.471844991460543e-05}
  stable: true
  collocation_multipliers:
  - [0.16943591731182384, 0.25847311009289187]
  - [0.16943591731182384, -0.25847311009289187]
  - [0.004451258451493227, 0.0]
  - [2.2216713429815378e-09, 0.0]
  arclength: 7.772791122930915
  newton_iterations: 4
- parameter: 8.10352864373252
  frequency_hz: 8.10352864373
  initial_state: [1.0924769823575704, -1.1306511578602412, 42.42699771842089, -0.25314431676816385]
  metrics:
    stroke_amplitude_deg: 79.2355041694773
    mean_lift_N: 0.029745598833619998
    mean_lift_gf: 3.0332069395379664
    mean_drag_N: 0.017376490173207984
    lift_to_drag: 1.7118300955553944
    lift_coefficient: 1.3688229977009505
    aero_power_W: 0.09018131307047964
    damping_power_W: 0.0012437591730856039
    input_power_W: 0.09143854695474024
    rotation_amplitude_deg: 67.48078131688504
    alpha_midstroke_deg: 24.785723763321247
    flip_phase_deg: -15.300700677203242
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.06477366435707267, 0.25739559571575094]
    - [0.06477366435707267, -0.25739559571575094]
    - [-6.690778285536409e-07, 3.4745732988174525e-06]
    - [-6.690778285536409e-07, -3.4745732988174525e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014736357503221723}
  stable: true
  collocation_multipliers:
  - [0.06477366435707267, 0.25739559571575094]
  - [0.06477366435707267, -0.25739559571575094]
  - [-6.690778285536409e-07, 3.4745732988174525e-06]
  - [-6.690778285536409e-07, -3.4745732988174525e-06]
  arclength: 7.945277315714851
  newton_iterations: 6
- parameter: 8.133024332857783
  frequency_hz: 8.13302433286
  initial_state: [1.0896455372386669, -1.1333930762386135, 43.30868882207184, -1.232727051656851]
  metrics:
    stroke_amplitude_deg: 79.65325889563901
    mean_lift_N: 0.030268734383003655
    mean_lift_gf: 3.0865519196671296
    mean_drag_N: 0.017651854714392574
    lift_to_drag: 1.7147622656515416
    lift_coefficient: 1.3683449449996228
    aero_power_W: 0.09247985030105786
    damping_power_W: 0.0012576587361510499
    input_power_W: 0.09373567293436319
    rotation_amplitude_deg: 67.50274608187624
    alpha_midstroke_deg: 24.828016794741217
    flip_phase_deg: -15.277351793844566
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.0352259878152314, 0.2521531119876169]
    - [0.0352259878152314, -0.2521531119876169]
    - [0.021224991950734854, 0.0]
    - [5.621394016225355e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.958809051285175e-05}
  stable: true
  collocation_multipliers:
  - [0.0352259878152314, 0.2521531119876169]
  - [0.0352259878152314, -0.2521531119876169]
  - [0.021224991950734854, 0.0]
  - [5.621394016225355e-10, 0.0]
  arclength: 8.117763508498786
  newton_iterations: 6
- parameter: 8.162953545388312
  frequency_hz: 8.16295354539
  initial_state: [1.0863245258303234, -1.1346528637862354, 44.1218145056319, 1.703189512823732]
  metrics:
    stroke_amplitude_deg: 80.01657015534218
    mean_lift_N: 0.030778144783701594
    mean_lift_gf: 3.1384973241322567
    mean_drag_N: 0.01791786444255076
    lift_to_drag: 1.7177351063450765
    lift_coefficient: 1.3686755086103588
    aero_power_W: 0.09469210305699516
    damping_power_W: 0.0012670719051953378
    input_power_W: 0.09596190024344889
    rotation_amplitude_deg: 67.52684848016189
    alpha_midstroke_deg: 24.79351701358028
    flip_phase_deg: -15.248955144891806
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.18913739854729494, 0.2764996377243387]
    - [0.18913739854729494, -0.2764996377243387]
    - [0.0004953757601766056, 0.0]
    - [1.2588586650151588e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8399617467754238e-05}
  stable: true
  collocation_multipliers:
  - [0.18913739854729494, 0.2764996377243387]
  - [0.18913739854729494, -0.2764996377243387]
  - [0.0004953757601766056, 0.0]
  - [1.2588586650151588e-08, 0.0]
  arclength: 8.290249701282722
  newton_iterations: 5
- parameter: 8.179428927565635
  frequency_hz: 8.17942892757
  initial_state: [1.0842209788107335, -1.1343634446648103, 44.5949976312619, 3.1133255900047767]
  metrics:
    stroke_amplitude_deg: 80.24381190880577
    mean_lift_N: 0.031067087204515096
    mean_lift_gf: 3.1679612512443183
    mean_drag_N: 0.01806906821828355
    lift_to_drag: 1.7193519239182038
    lift_coefficient: 1.368182524280419
    aero_power_W: 0.09603274903544412
    damping_power_W: 0.0012764679952792018
    input_power_W: 0.09729754601762644
    rotation_amplitude_deg: 67.54812017200754
    alpha_midstroke_deg: 24.818581666974207
    flip_phase_deg: -15.295521003705476
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.08175852200030763, 0.2397767507543148]
    - [0.08175852200030763, -0.2397767507543148]
    - [6.380933053747914e-06, 0.0]
    - [1.6699308088744085e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011995177241949473}
  stable: true
  collocation_multipliers:
  - [0.08175852200030763, 0.2397767507543148]
  - [0.08175852200030763, -0.2397767507543148]
  - [6.380933053747914e-06, 0.0]
  - [1.6699308088744085e-06, 0.0]
  arclength: 8.402365726592281
  newton_iterations: 6
- parameter: 8.194253215134363
  frequency_hz: 8.19425321513
  initial_state: [1.082463380549886, -1.1338719641145325, 45.02071042302023, 3.7985097165896113]
  metrics:
    stroke_amplitude_deg: 80.45582082743798
    mean_lift_N: 0.03132657505602765
    mean_lift_gf: 3.1944216481701346
    mean_drag_N: 0.018198648033710796
    lift_to_drag: 1.7213682575759999
    lift_coefficient: 1.3673880708289496
    aero_power_W: 0.09722855196970331
    damping_power_W: 0.001285147943168473
    input_power_W: 0.09849980685764981
    rotation_amplitude_deg: 67.56135112981045
    alpha_midstroke_deg: 24.807616156918183
    flip_phase_deg: -15.352501670190659
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.10907101952367437, 0.24577376583272925]
    - [0.10907101952367437, -0.24577376583272925]
    - [0.016489228838403903, 0.0]
    - [5.435600482329761e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014104652247752522}
  stable: true
  collocation_multipliers:
  - [0.10907101952367437, 0.24577376583272925]
  - [0.10907101952367437, -0.24577376583272925]
  - [0.016489228838403903, 0.0]
  - [5.435600482329761e-10, 0.0]
  arclength: 8.51448175190184
  newton_iterations: 6
- parameter: 8.209818203122467
  frequency_hz: 8.20981820312
  initial_state: [1.080677333364375, -1.1333578903451185, 45.469076810363255, 4.002176029910118]
  metrics:
    stroke_amplitude_deg: 80.68298558741984
    mean_lift_N: 0.03159874651351922
    mean_lift_gf: 3.222175412961533
    mean_drag_N: 0.018330241515737054
    lift_to_drag: 1.7238587111026746
    lift_coefficient: 1.366316851376858
    aero_power_W: 0.09847871263493087
    damping_power_W: 0.0012944341106289464
    input_power_W: 0.09976399448894
    rotation_amplitude_deg: 67.5721939326157
    alpha_midstroke_deg: 24.79745976861946
    flip_phase_deg: -15.421140053597943
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [-0.043291289196114115, 0.17368901086460967]
    - [-0.043291289196114115, -0.17368901086460967]
    - [0.0019474423479220737, 0.0]
    - [9.353736792239407e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.173907547210881e-05}
  stable: true
  collocation_multipliers:
  - [-0.043291289196114115, 0.17368901086460967]
  - [-0.043291289196114115, -0.17368901086460967]
  - [0.0019474423479220737, 0.0]
  - [9.353736792239407e-09, 0.0]
  arclength: 8.6265977772114
  newton_iterations: 6
- parameter: 8.227099324627089
  frequency_hz: 8.22709932463
  initial_state: [1.0790452134363924, -1.1325564572713906, 45.959001153163385, 3.763740056982415]
  metrics:
    stroke_amplitude_deg: 80.94804854756575
    mean_lift_N: 0.031900833080883734
    mean_lift_gf: 3.2529796700079774
    mean_drag_N: 0.018466030398023053
    lift_to_drag: 1.7275414581955302
    lift_coefficient: 1.3646093663785135
    aero_power_W: 0.09984006882077844
    damping_power_W: 0.001304940685332638
    input_power_W: 0.10115708116903188
    rotation_amplitude_deg: 67.59339062154373
    alpha_midstroke_deg: 24.740013244509456
    flip_phase_deg: -15.513848487082434
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.07414867293099678, 0.2506807419363738]
    - [0.07414867293099678, -0.2506807419363738]
    - [1.9040821437788868e-06, 2.2559035018624567e-06]
    - [1.9040821437788868e-06, -2.2559035018624567e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011933581694233299}
  stable: true
  collocation_multipliers:
  - [0.07414867293099678, 0.2506807419363738]
  - [0.07414867293099678, -0.2506807419363738]
  - [1.9040821437788868e-06, 2.2559035018624567e-06]
  - [1.9040821437788868e-06, -2.2559035018624567e-06]
  arclength: 8.738713802520959
  newton_iterations: 6
- parameter: 8.241005398216906
  frequency_hz: 8.24100539822
  initial_state: [1.0771570305903246, -1.1323536588135434, 46.38181786764747, 3.5730405318335903]
  metrics:
    stroke_amplitude_deg: 81.15731008360196
    mean_lift_N: 0.032150783414453654
    mean_lift_gf: 3.2784675107660264
    mean_drag_N: 0.01858998369383064
    lift_to_drag: 1.7294680804439526
    lift_coefficient: 1.3636045617537538
    aero_power_W: 0.1010266721190092
    damping_power_W: 0.0013146591055486776
    input_power_W: 0.10234668226052254
    rotation_amplitude_deg: 67.61079866608289
    alpha_midstroke_deg: 24.74720254970574
    flip_phase_deg: -15.57898492724773
    flip_duration: 0.14125000000000001
    floquet_multipliers:
    - [0.2723473941624218, 0.14450274873749114]
    - [0.2723473941624218, -0.14450274873749114]
    - [0.07419909310750394, 0.0]
    - [8.08427637354734e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.228343358547358e-05}
  stable: true
  collocation_multipliers:
  - [0.2723473941624218, 0.14450274873749114]
  - [0.2723473941624218, -0.14450274873749114]
  - [0.07419909310750394, 0.0]
  - [8.08427637354734e-11, 0.0]
  arclength: 8.850829827830518
  newton_iterations: 5
- parameter: 8.254069701949037
  frequency_hz: 8.25406970195
  initial_state: [1.075525521767314, -1.1321654327805464, 46.77043268783146, 3.3175611579216913]
  metrics:
    stroke_amplitude_deg: 81.3552840987319
    mean_lift_N: 0.03238425683431393
    mean_lift_gf: 3.3022751739191194
    mean_drag_N: 0.018700911262805847
    lift_to_drag: 1.7316940537931338
    lift_coefficient: 1.3625069001169037
    aero_power_W: 0.10211636830242171
    damping_power_W: 0.0013233871729169072
    input_power_W: 0.10344806616066263
    rotation_amplitude_deg: 67.62198169406433
    alpha_midstroke_deg: 24.78925761647784
    flip_phase_deg: -15.640819082886807
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.21758196699098015, 0.20270952609896498]
    - [0.21758196699098015, -0.20270952609896498]
    - [0.019826031740802018, 0.0]
    - [3.1791181839475105e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.033678765054179e-05}
  stable: true
  collocation_multipliers:
  - [0.21758196699098015, 0.20270952609896498]
  - [0.21758196699098015, -0.20270952609896498]
  - [0.019826031740802018, 0.0]
  - [3.1791181839475105e-10, 0.0]
  arclength: 8.92370524428173
  newton_iterations: 6
- parameter: 8.261528878515376
  frequency_hz: 8.26152887852
  initial_state: [1.0740004385529618, -1.132301250663523, 47.018873096857924, 3.3988149017482394]
  metrics:
    stroke_amplitude_deg: 81.46178603687582
    mean_lift_N: 0.03252344167620885
    mean_lift_gf: 3.3164680779072215
    mean_drag_N: 0.01878077606005204
    lift_to_drag: 1.7317410937766506
    lift_coefficient: 1.3623238574484493
    aero_power_W: 0.10283121288539881
    damping_power_W: 0.001329674894619349
    input_power_W: 0.10414115273494334
    rotation_amplitude_deg: 67.63468051128498
    alpha_midstroke_deg: 24.79063819675957
    flip_phase_deg: -15.66674368663022
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.27887903776382805, 0.13675354286017674]
    - [0.27887903776382805, -0.13675354286017674]
    - [0.04312381321395024, 0.0]
    - [1.3223743116098984e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018950284836053168}
  stable: true
  collocation_multipliers:
  - [0.27887903776382805, 0.13675354286017674]
  - [0.27887903776382805, -0.13675354286017674]
  - [0.04312381321395024, 0.0]
  - [1.3223743116098984e-10, 0.0]
  arclength: 8.996580660732944
  newton_iterations: 5
- parameter: 8.261890697245398
  frequency_hz: 8.26189069725
  initial_state: [1.0738526741695245, -1.1323518361926241, 47.03336323212767, 3.4483994482968807]
  metrics:
    stroke_amplitude_deg: 81.4654196622585
    mean_lift_N: 0.03253070575207723
    mean_lift_gf: 3.3172088075007498
    mean_drag_N: 0.018786447931883495
    lift_to_drag: 1.731604924466195
    lift_coefficient: 1.3623872425656836
    aero_power_W: 0.10287519817874419
    damping_power_W: 0.0013301008935157482
    input_power_W: 0.1041803303144237
    rotation_amplitude_deg: 67.63730864321278
    alpha_midstroke_deg: 24.73952433889842
    flip_phase_deg: -15.66631019430737
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.14834756033290453, 0.2261689405476554]
    - [0.14834756033290453, -0.2261689405476554]
    - [0.011073433789606442, 0.0]
    - [6.700714846607381e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023966863764859374}
  stable: true
  collocation_multipliers:
  - [0.14834756033290453, 0.2261689405476554]
  - [0.14834756033290453, -0.2261689405476554]
  - [0.011073433789606442, 0.0]
  - [6.700714846607381e-10, 0.0]
  arclength: 9.002501788319604
  newton_iterations: 3
- parameter: 8.263480784236426
  frequency_hz: 8.26348078424
  initial_state: [1.073795934295902, -1.1322646672544179, 47.074448887080614, 3.346650748429298]
  metrics:
    stroke_amplitude_deg: 81.49152852012105
    mean_lift_N: 0.032557983669920895
    mean_lift_gf: 3.3199903810088967
    mean_drag_N: 0.018795628338906727
    lift_to_drag: 1.7322104418571767
    lift_coefficient: 1.3621317040622984
    aero_power_W: 0.10298557028796901
    damping_power_W: 0.001330822148325932
    input_power_W: 0.10430039917729049
    rotation_amplitude_deg: 67.63799252112841
    alpha_midstroke_deg: 24.732339729262705
    flip_phase_deg: -15.676136337937235
    flip_duration: 0.14025
    floquet_multipliers:
    - [-0.05295172056726068, 0.19136481247332698]
    - [-0.05295172056726068, -0.19136481247332698]
    - [0.004136352549761962, 0.0]
    - [3.1268712638603806e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015333842564940707}
  stable: true
  collocation_multipliers:
  - [-0.05295172056726068, 0.19136481247332698]
  - [-0.05295172056726068, -0.19136481247332698]
  - [0.004136352549761962, 0.0]
  - [3.1268712638603806e-09, 0.0]
  arclength: 9.010199254182263
  newton_iterations: 4
- parameter: 8.265026404943521
  frequency_hz: 8.26502640494
  initial_state: [1.0738493464311278, -1.1321426004250157, 47.10950165609594, 3.195374692146222]
  metrics:
    stroke_amplitude_deg: 81.51809204699288
    mean_lift_N: 0.03258330843263427
    mean_lift_gf: 3.322572788121761
    mean_drag_N: 0.018801669440087716
    lift_to_drag: 1.7330008133832107
    lift_coefficient: 1.361793469454621
    aero_power_W: 0.10307629218789108
    damping_power_W: 0.0013312850625507018
    input_power_W: 0.10440537383354027
    rotation_amplitude_deg: 67.63579526291205
    alpha_midstroke_deg: 24.779875333559055
    flip_phase_deg: -15.686987513568793
    flip_duration: 0.14025
    floquet_multipliers:
    - [-0.04671245226096793, 0.19677003408114896]
    - [-0.04671245226096793, -0.19677003408114896]
    - [0.0032426413568123653, 0.0]
    - [3.9281119176677025e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1104439557088427e-05}
  stable: true
  collocation_multipliers:
  - [-0.04671245226096793, 0.19677003408114896]
  - [-0.04671245226096793, -0.19677003408114896]
  - [0.0032426413568123653, 0.0]
  - [3.9281119176677025e-09, 0.0]
  arclength: 9.02020595980372
  newton_iterations: 3
- parameter: 8.267133855193372
  frequency_hz: 8.26713385519
  initial_state: [1.073816661497508, -1.1320255736488571, 47.16250954789456, 3.0256612498412543]
  metrics:
    stroke_amplitude_deg: 81.55329973218987
    mean_lift_N: 0.03261922704691239
    mean_lift_gf: 3.326235467454471
    mean_drag_N: 0.01881304961143076
    lift_to_drag: 1.7338617460027872
    lift_coefficient: 1.3614234360699735
    aero_power_W: 0.10321879737156628
    damping_power_W: 0.0013322409694526507
    input_power_W: 0.10456075825034247
    rotation_amplitude_deg: 67.63830612952123
    alpha_midstroke_deg: 24.76471206360582
    flip_phase_deg: -15.699883303135472
    flip_duration: 0.14
    floquet_multipliers:
    - [0.09717610578655078, 0.23810908227058555]
    - [0.09717610578655078, -0.23810908227058555]
    - [0.0016114233830952928, 0.0]
    - [5.055453573295901e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.295943799748912e-05}
  stable: true
  collocation_multipliers:
  - [0.09717610578655078, 0.23810908227058555]
  - [0.09717610578655078, -0.23810908227058555]
  - [0.0016114233830952928, 0.0]
  - [5.055453573295901e-09, 0.0]
  arclength: 9.033214677111614
  newton_iterations: 4
- parameter: 8.268524853461717
  frequency_hz: 8.26852485346
  initial_state: [1.0734792797502999, -1.1320168672496889, 47.21632104166644, 2.990544890758457]
  metrics:
    stroke_amplitude_deg: 81.57664728052099
    mean_lift_N: 0.03264759781405655
    mean_lift_gf: 3.3291284805776233
    mean_drag_N: 0.01883119445996915
    lift_to_drag: 1.7336976623260911
    lift_coefficient: 1.36136953001425
    aero_power_W: 0.10337618464465362
    damping_power_W: 0.0013339404426756503
    input_power_W: 0.10470934627770487
    rotation_amplitude_deg: 67.64278481627548
    alpha_midstroke_deg: 24.789020391561092
    flip_phase_deg: -15.706497322937244
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.20603313765709422, 0.21590650646410042]
    - [0.20603313765709422, -0.21590650646410042]
    - [0.007304532911263976, 0.0]
    - [8.266589736851406e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.437823385269687e-06}
  stable: true
  collocation_multipliers:
  - [0.20603313765709422, 0.21590650646410042]
  - [0.20603313765709422, -0.21590650646410042]
  - [0.007304532911263976, 0.0]
  - [8.266589736851406e-10, 0.0]
  arclength: 9.050126009611876
  newton_iterations: 3
- parameter: 8.272274818727787
  frequency_hz: 8.27227481873
  initial_state: [1.0731364058759392, -1.1319436224499004, 47.321156826990304, 2.8374065654033385]
  metrics:
    stroke_amplitude_deg: 81.63431309300965
    mean_lift_N: 0.03271324724182638
    mean_lift_gf: 3.335822859164585
    mean_drag_N: 0.0188584710453144
    lift_to_drag: 1.7346712341218327
    lift_coefficient: 1.3609458126134917
    aero_power_W: 0.10366390976898562
    damping_power_W: 0.0013359065542589443
    input_power_W: 0.10501028790442365
    rotation_amplitude_deg: 67.64320857110316
    alpha_midstroke_deg: 24.733256889163982
    flip_phase_deg: -15.723656272214521
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.0367160134378651, 0.22235165283912375]
    - [0.0367160134378651, -0.22235165283912375]
    - [0.0003632752111679367, 0.0]
    - [2.904629427712473e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.971957403466637e-05}
  stable: true
  collocation_multipliers:
  - [0.0367160134378651, 0.22235165283912375]
  - [0.0367160134378651, -0.22235165283912375]
  - [0.0003632752111679367, 0.0]
  - [2.904629427712473e-08, 0.0]
  arclength: 9.072110741862218
  newton_iterations: 4
- parameter: 8.27513302777271
  frequency_hz: 8.27513302777
  initial_state: [1.0722858515602476, -1.1320570721558465, 47.42836009027892, 2.965172884066082]
  metrics:
    stroke_amplitude_deg: 81.67283944102901
    mean_lift_N: 0.03276944410636992
    mean_lift_gf: 3.3415533445539425
    mean_drag_N: 0.018896631651372828
    lift_to_drag: 1.734142079442462
    lift_coefficient: 1.3610571712127408
    aero_power_W: 0.10398241572986214
    damping_power_W: 0.0013390610016549209
    input_power_W: 0.10530619326850019
    rotation_amplitude_deg: 67.65248335842873
    alpha_midstroke_deg: 24.750760860172544
    flip_phase_deg: -15.73095382318637
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.22342941283689305, 0.22909660343393534]
    - [0.22342941283689305, -0.22909660343393534]
    - [0.0016559758471567695, 0.0]
    - [3.059958962412781e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014513356282762466}
  stable: true
  collocation_multipliers:
  - [0.22342941283689305, 0.22909660343393534]
  - [0.22342941283689305, -0.22909660343393534]
  - [0.0016559758471567695, 0.0]
  - [3.059958962412781e-09, 0.0]
  arclength: 9.100690893787663
  newton_iterations: 5
- parameter: 8.281809818130503
  frequency_hz: 8.28180981813
  initial_state: [1.0717668459465883, -1.1318686784208112, 47.614950558757286, 2.5499362129567467]
  metrics:
    stroke_amplitude_deg: 81.77916841723197
    mean_lift_N: 0.032887639990550346
    mean_lift_gf: 3.3536059704945465
    mean_drag_N: 0.01894423474082288
    lift_to_drag: 1.7360236737185726
    lift_coefficient: 1.3602207457717477
    aero_power_W: 0.10449280233967112
    damping_power_W: 0.0013426501371680698
    input_power_W: 0.10584165990112752
    rotation_amplitude_deg: 67.65464815063298
    alpha_midstroke_deg: 24.751552183345165
    flip_phase_deg: -15.761014861914951
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.25524229096148376, 0.19305827531642636]
    - [0.25524229096148376, -0.19305827531642636]
    - [0.0017968658569600699, 0.0]
    - [2.796144449430263e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.864821370085298e-05}
  stable: true
  collocation_multipliers:
  - [0.25524229096148376, 0.19305827531642636]
  - [0.25524229096148376, -0.19305827531642636]
  - [0.0017968658569600699, 0.0]
  - [2.796144449430263e-09, 0.0]
  arclength: 9.137845091290739
  newton_iterations: 7
- parameter: 8.283428245331558
  frequency_hz: 8.28342824533
  initial_state: [1.0712453259244745, -1.1319639273596187, 47.6741278334067, 2.7040736634582574]
  metrics:
    stroke_amplitude_deg: 81.79831916544117
    mean_lift_N: 0.03291860038342348
    mean_lift_gf: 3.3567630519518366
    mean_drag_N: 0.018965254311367807
    lift_to_drag: 1.7357320836816836
    lift_coefficient: 1.360332094570101
    aero_power_W: 0.10466991901905431
    damping_power_W: 0.0013442685650668403
    input_power_W: 0.10600616149562081
    rotation_amplitude_deg: 67.66002029530274
    alpha_midstroke_deg: 24.738114138892442
    flip_phase_deg: -15.763974708449409
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.06851377483063534, 0.22396459234699276]
    - [0.06851377483063534, -0.22396459234699276]
    - [0.0008246934532704073, 0.0]
    - [1.1004747714527592e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.571341502329503e-05}
  stable: true
  collocation_multipliers:
  - [0.06851377483063534, 0.22396459234699276]
  - [0.06851377483063534, -0.22396459234699276]
  - [0.0008246934532704073, 0.0]
  - [1.1004747714527592e-08, 0.0]
  arclength: 9.160137609792585
  newton_iterations: 4
- parameter: 8.288024605872298
  frequency_hz: 8.28802460587
  initial_state: [1.0709050783981309, -1.1318648651833243, 47.79879155868132, 2.435833443008902]
  metrics:
    stroke_amplitude_deg: 81.8687985929291
    mean_lift_N: 0.032998966813893
    mean_lift_gf: 3.36495814716473
    mean_drag_N: 0.018997007429398267
    lift_to_drag: 1.7370613206597165
    lift_coefficient: 1.3597968024896052
    aero_power_W: 0.10500876515146879
    damping_power_W: 0.0013463625245183387
    input_power_W: 0.10636430100175039
    rotation_amplitude_deg: 67.66023651238517
    alpha_midstroke_deg: 24.736946043133486
    flip_phase_deg: -15.780622421756528
    flip_duration: 0.139
    floquet_multipliers:
    - [0.2369014252388738, 0.19414678500474378]
    - [0.2369014252388738, -0.19414678500474378]
    - [0.0004928914546440956, 0.0]
    - [1.0859956821085532e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.624440415502157e-05}
  stable: true
  collocation_multipliers:
  - [0.2369014252388738, 0.19414678500474378]
  - [0.2369014252388738, -0.19414678500474378]
  - [0.0004928914546440956, 0.0]
  - [1.0859956821085532e-08, 0.0]
  arclength: 9.189117883844984
  newton_iterations: 3
- parameter: 8.291838828037042
  frequency_hz: 8.29183882804
  initial_state: [1.0700610898319436, -1.1319276071981799, 47.92753002334842, 2.4977586969566095]
  metrics:
    stroke_amplitude_deg: 81.92242642845427
    mean_lift_N: 0.03307104688644072
    mean_lift_gf: 3.3723082690256834
    mean_drag_N: 0.01903922810880223
    lift_to_drag: 1.7369951500896872
    lift_coefficient: 1.3597316176491085
    aero_power_W: 0.10538294519812648
    damping_power_W: 0.0013496357596525241
    input_power_W: 0.10672548902051746
    rotation_amplitude_deg: 67.66871482145574
    alpha_midstroke_deg: 24.73616882031612
    flip_phase_deg: -15.791172798425965
    flip_duration: 0.139
    floquet_multipliers:
    - [-0.03156082941863993, 0.1551598290388418]
    - [-0.03156082941863993, -0.1551598290388418]
    - [-3.248741273504105e-06, 3.0377534387777137e-06]
    - [-3.248741273504105e-06, -3.0377534387777137e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.645026719141446e-05}
  stable: true
  collocation_multipliers:
  - [-0.03156082941863993, 0.1551598290388418]
  - [-0.03156082941863993, -0.1551598290388418]
  - [-3.248741273504105e-06, 3.0377534387777137e-06]
  - [-3.248741273504105e-06, -3.0377534387777137e-06]
  arclength: 9.226792240113104
  newton_iterations: 5
- parameter: 8.302430115044153
  frequency_hz: 8.30243011504
  initial_state: [1.0688651553683899, -1.131814527334768, 48.23131296567491, 1.9724684092462523]
  metrics:
    stroke_amplitude_deg: 82.07614137358078
    mean_lift_N: 0.033260345888023395
    mean_lift_gf: 3.3916113951271223
    mean_drag_N: 0.019123738830179246
    lift_to_drag: 1.739217743108639
    lift_coefficient: 1.358923513896374
    aero_power_W: 0.10621523776899092
    damping_power_W: 0.0013546949692111404
    input_power_W: 0.10758406543491926
    rotation_amplitude_deg: 67.6737606990696
    alpha_midstroke_deg: 24.770138442369188
    flip_phase_deg: -15.810373309044392
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.08055256849437155, 0.23236352821048858]
    - [0.08055256849437155, -0.23236352821048858]
    - [0.001024596447827596, 0.0]
    - [7.880486586190415e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013136421885592456}
  stable: true
  collocation_multipliers:
  - [0.08055256849437155, 0.23236352821048858]
  - [0.08055256849437155, -0.23236352821048858]
  - [0.001024596447827596, 0.0]
  - [7.880486586190415e-09, 0.0]
  arclength: 9.27576890326166
  newton_iterations: 5
- parameter: 8.31175443104128
  frequency_hz: 8.31175443104
  initial_state: [1.067388578344664, -1.1318060082358894, 48.51391987228286, 1.6097837495180067]
  metrics:
    stroke_amplitude_deg: 82.20013340822841
    mean_lift_N: 0.033430481027331295
    mean_lift_gf: 3.408960351122075
    mean_drag_N: 0.019210638685087447
    lift_to_drag: 1.74020664150444
    lift_coefficient: 1.3587036585804464
    aero_power_W: 0.10699563807875069
    damping_power_W: 0.001359283538750498
    input_power_W: 0.10836658337465747
    rotation_amplitude_deg: 67.68386432661816
    alpha_midstroke_deg: 24.76890769013757
    flip_phase_deg: -15.805857014411284
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.33854113673806235, 0.16182450610872753]
    - [0.33854113673806235, -0.16182450610872753]
    - [0.030181007835793923, 0.0]
    - [1.1127730467533999e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010761395988620644}
  stable: true
  collocation_multipliers:
  - [0.33854113673806235, 0.16182450610872753]
  - [0.33854113673806235, -0.16182450610872753]
  - [0.030181007835793923, 0.0]
  - [1.1127730467533999e-10, 0.0]
  arclength: 9.339438565354783
  newton_iterations: 3
- parameter: 8.320797669722726
  frequency_hz: 8.32079766972
  initial_state: [1.0653122204488272, -1.1319199247153588, 48.81107386929615, 1.779431608482954]
  metrics:
    stroke_amplitude_deg: 82.3159877439272
    mean_lift_N: 0.033599100458183116
    mean_lift_gf: 3.4261547478683463
    mean_drag_N: 0.019308632370461876
    lift_to_drag: 1.740107730756873
    lift_coefficient: 1.3587573622668254
    aero_power_W: 0.10785398308913141
    damping_power_W: 0.0013657569756504518
    input_power_W: 0.10919877505455639
    rotation_amplitude_deg: 67.69607289402035
    alpha_midstroke_deg: 24.71962546560843
    flip_phase_deg: -15.814125355421957
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.24452888487853958, 0.24341047755699055]
    - [0.24452888487853958, -0.24341047755699055]
    - [0.03548374279924398, 0.0]
    - [1.0857522452631968e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019198942675871145}
  stable: true
  collocation_multipliers:
  - [0.24452888487853958, 0.24341047755699055]
  - [0.24452888487853958, -0.24341047755699055]
  - [0.03548374279924398, 0.0]
  - [1.0857522452631968e-10, 0.0]
  arclength: 9.422209126075844
  newton_iterations: 5
- parameter: 8.339507069064714
  frequency_hz: 8.33950706906
  initial_state: [1.062002723636272, -1.1319679969856726, 49.36517818934879, 1.2316942523821508]
  metrics:
    stroke_amplitude_deg: 82.52826209365388
    mean_lift_N: 0.033933035919395685
    mean_lift_gf: 3.460206688257018
    mean_drag_N: 0.0194843144039128
    lift_to_drag: 1.741556578073967
    lift_coefficient: 1.359092845540021
    aero_power_W: 0.109359397690674
    damping_power_W: 0.00137168349227467
    input_power_W: 0.11071043726768401
    rotation_amplitude_deg: 67.70769597961993
    alpha_midstroke_deg: 24.715520031436334
    flip_phase_deg: -15.765750525442353
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.10420259966231923, 0.25975407453459015]
    - [0.10420259966231923, -0.25975407453459015]
    - [0.023313536806492088, 0.0]
    - [2.361011511342556e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018646765177837875}
  stable: true
  collocation_multipliers:
  - [0.10420259966231923, 0.25975407453459015]
  - [0.10420259966231923, -0.25975407453459015]
  - [0.023313536806492088, 0.0]
  - [2.361011511342556e-10, 0.0]
  arclength: 9.52981085501322
  newton_iterations: 6
- parameter: 8.356079808171831
  frequency_hz: 8.35607980817
  initial_state: [1.0590974238275896, -1.1320581290745795, 49.8542234864187, 0.5911470546095985]
  metrics:
    stroke_amplitude_deg: 82.71604459533826
    mean_lift_N: 0.03422425076783782
    mean_lift_gf: 3.4899023384986534
    mean_drag_N: 0.019633284492225688
    lift_to_drag: 1.7431750037233864
    lift_coefficient: 1.359132647504869
    aero_power_W: 0.11068170126250414
    damping_power_W: 0.0013770885835911314
    input_power_W: 0.11204639845574374
    rotation_amplitude_deg: 67.71881564991018
    alpha_midstroke_deg: 24.75138529195709
    flip_phase_deg: -15.752408821087524
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.2815509687149884, 0.20767587803595777]
    - [0.2815509687149884, -0.20767587803595777]
    - [0.005229556782454483, 0.0]
    - [6.435316820387735e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011059159885824324}
  stable: true
  collocation_multipliers:
  - [0.2815509687149884, 0.20767587803595777]
  - [0.2815509687149884, -0.20767587803595777]
  - [0.005229556782454483, 0.0]
  - [6.435316820387735e-10, 0.0]
  arclength: 9.6374125839506
  newton_iterations: 5
- parameter: 8.37794736031343
  frequency_hz: 8.37794736031
  initial_state: [1.0552093347145444, -1.132236407377753, 50.50536823653056, 0.018930715469474186]
  metrics:
    stroke_amplitude_deg: 82.98636722635904
    mean_lift_N: 0.034609792848277705
    mean_lift_gf: 3.5292166895196324
    mean_drag_N: 0.01982264054287037
    lift_to_drag: 1.7459728825444423
    lift_coefficient: 1.358384787851672
    aero_power_W: 0.11249101597749167
    damping_power_W: 0.0013874273242724545
    input_power_W: 0.11387729447950609
    rotation_amplitude_deg: 67.73623490495044
    alpha_midstroke_deg: 24.72792989859076
    flip_phase_deg: -15.799403349796924
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.17505464453761335, 0.22580937210242016]
    - [0.17505464453761335, -0.22580937210242016]
    - [0.0033414175173215894, 0.0]
    - [1.4212530980058727e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0088246856272171e-05}
  stable: true
  collocation_multipliers:
  - [0.17505464453761335, 0.22580937210242016]
  - [0.17505464453761335, -0.22580937210242016]
  - [0.0033414175173215894, 0.0]
  - [1.4212530980058727e-09, 0.0]
  arclength: 9.77729483156919
  newton_iterations: 7
- parameter: 8.383164591874227
  frequency_hz: 8.38316459187
  initial_state: [1.0541803544243264, -1.132256465259149, 50.65908689006467, 0.11054820070846434]
  metrics:
    stroke_amplitude_deg: 83.05024425454687
    mean_lift_N: 0.03470194764512276
    mean_lift_gf: 3.5386138635642914
    mean_drag_N: 0.019867735230588095
    lift_to_drag: 1.74664838454743
    lift_coefficient: 1.3582152650677606
    aero_power_W: 0.11293138770507956
    damping_power_W: 0.0013901273754748495
    input_power_W: 0.11432263652834261
    rotation_amplitude_deg: 67.73573749371846
    alpha_midstroke_deg: 24.731289967072215
    flip_phase_deg: -15.813071591918925
    flip_duration: 0.14
    floquet_multipliers:
    - [0.185016966753844, 0.21812862940620162]
    - [0.185016966753844, -0.21812862940620162]
    - [0.0012469024583792866, 0.0]
    - [3.767637727114944e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.809498995635651e-06}
  stable: true
  collocation_multipliers:
  - [0.185016966753844, 0.21812862940620162]
  - [0.185016966753844, -0.21812862940620162]
  - [0.0012469024583792866, 0.0]
  - [3.767637727114944e-09, 0.0]
  arclength: 9.819259505854767
  newton_iterations: 4
- parameter: 8.390169843809757
  frequency_hz: 8.39016984381
  initial_state: [1.0529064899711196, -1.132312912338702, 50.86949309244295, -0.03538872681101719]
  metrics:
    stroke_amplitude_deg: 83.14046243330999
    mean_lift_N: 0.03482645235882574
    mean_lift_gf: 3.551309811079802
    mean_drag_N: 0.01992824448953536
    lift_to_drag: 1.747592587852566
    lift_coefficient: 1.3578613648833202
    aero_power_W: 0.1135259909246915
    damping_power_W: 0.0013939982656531174
    input_power_W: 0.11492339357670814
    rotation_amplitude_deg: 67.74606019811304
    alpha_midstroke_deg: 24.723769499562938
    flip_phase_deg: -15.835938506156998
    flip_duration: 0.14
    floquet_multipliers:
    - [0.24105344586741345, 0.19097499188896502]
    - [0.24105344586741345, -0.19097499188896502]
    - [0.008008272656290455, 0.0]
    - [4.983529009669291e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9623092893191888e-05}
  stable: true
  collocation_multipliers:
  - [0.24105344586741345, 0.19097499188896502]
  - [0.24105344586741345, -0.19097499188896502]
  - [0.008008272656290455, 0.0]
  - [4.983529009669291e-10, 0.0]
  arclength: 9.873813582426017
  newton_iterations: 4
- parameter: 8.398233225322622
  frequency_hz: 8.39823322532
  initial_state: [1.0510491755289089, -1.1323632017509377, 51.12886152050876, -0.02644782752201004]
  metrics:
    stroke_amplitude_deg: 83.24432786384713
    mean_lift_N: 0.034974095264264884
    mean_lift_gf: 3.566365197520548
    mean_drag_N: 0.020007961713105794
    lift_to_drag: 1.74800890594247
    lift_coefficient: 1.3576064585955536
    aero_power_W: 0.11428047079855089
    damping_power_W: 0.0013997630654613517
    input_power_W: 0.11566578306505451
    rotation_amplitude_deg: 67.75687689388418
    alpha_midstroke_deg: 24.701091919355427
    flip_phase_deg: -15.862332611518497
    flip_duration: 0.14
    floquet_multipliers:
    - [0.24799355715919094, 0.18188250901484398]
    - [0.24799355715919094, -0.18188250901484398]
    - [0.016818836179068323, 0.0]
    - [2.2551156608668534e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012493581571656025}
  stable: true
  collocation_multipliers:
  - [0.24799355715919094, 0.18188250901484398]
  - [0.24799355715919094, -0.18188250901484398]
  - [0.016818836179068323, 0.0]
  - [2.2551156608668534e-10, 0.0]
  arclength: 9.944733881968643
  newton_iterations: 5
- parameter: 8.411437964825753
  frequency_hz: 8.41143796483
  initial_state: [1.0485002930868585, -1.1324612694121894, 51.52988460849012, -0.22268993740049847]
  metrics:
    stroke_amplitude_deg: 83.4167238088567
    mean_lift_N: 0.03521025765116435
    mean_lift_gf: 3.5904470590022437
    mean_drag_N: 0.02012253472598636
    lift_to_drag: 1.7497923661522432
    lift_coefficient: 1.3568599499458947
    aero_power_W: 0.11542687346259903
    damping_power_W: 0.0014076544528097983
    input_power_W: 0.1168228169539682
    rotation_amplitude_deg: 67.76691047984495
    alpha_midstroke_deg: 24.69619525301835
    flip_phase_deg: -15.912128917659826
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.12566321307456757, 0.22938201804585154]
    - [0.12566321307456757, -0.22938201804585154]
    - [-7.96781458204891e-06, 0.0]
    - [-6.000804055804659e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010024549780574616}
  stable: true
  collocation_multipliers:
  - [0.12566321307456757, 0.22938201804585154]
  - [0.12566321307456757, -0.22938201804585154]
  - [-7.96781458204891e-06, 0.0]
  - [-6.000804055804659e-07, 0.0]
  arclength: 10.036930271374057
  newton_iterations: 6
- parameter: 8.423219307211646
  frequency_hz: 8.42321930721
  initial_state: [1.0464243190949378, -1.1325609696742023, 51.878517660131735, -0.48802139773109915]
  metrics:
    stroke_amplitude_deg: 83.57298156012448
    mean_lift_N: 0.03541911857737599
    mean_lift_gf: 3.6117449462738027
    mean_drag_N: 0.02021769455846967
    lift_to_drag: 1.751887114277235
    lift_coefficient: 1.356008186446933
    aero_power_W: 0.11641715219038169
    damping_power_W: 0.0014141849326678398
    input_power_W: 0.1178363832102734
    rotation_amplitude_deg: 67.77427235114615
    alpha_midstroke_deg: 24.72284465117683
    flip_phase_deg: -15.961307152410644
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.15578643218490063, 0.21823572115840642]
    - [0.15578643218490063, -0.21823572115840642]
    - [0.003269635022183132, 0.0]
    - [1.4531461195262006e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2822828454111266e-05}
  stable: true
  collocation_multipliers:
  - [0.15578643218490063, 0.21823572115840642]
  - [0.15578643218490063, -0.21823572115840642]
  - [0.003269635022183132, 0.0]
  - [1.4531461195262006e-09, 0.0]
  arclength: 10.129126660779471
  newton_iterations: 6
- parameter: 8.434221942402456
  frequency_hz: 8.4342219424
  initial_state: [1.044402518302542, -1.1326938638251234, 52.215334936070384, -0.8854734903277172]
  metrics:
    stroke_amplitude_deg: 83.72485481965776
    mean_lift_N: 0.03561723448990706
    mean_lift_gf: 3.6319471470794875
    mean_drag_N: 0.02031027138241403
    lift_to_drag: 1.7536562569393732
    lift_coefficient: 1.3551080033328278
    aero_power_W: 0.11738080926154398
    damping_power_W: 0.001421319360481641
    input_power_W: 0.11881352209084951
    rotation_amplitude_deg: 67.79093201635133
    alpha_midstroke_deg: 24.739065435616013
    flip_phase_deg: -16.013998337456396
    flip_duration: 0.13875
    floquet_multipliers:
    - [-0.01896810545452974, 0.1932366888992132]
    - [-0.01896810545452974, -0.1932366888992132]
    - [0.0030309040165738695, 0.0]
    - [2.8949263495811965e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.589370488635827e-05}
  stable: true
  collocation_multipliers:
  - [-0.01896810545452974, 0.1932366888992132]
  - [-0.01896810545452974, -0.1932366888992132]
  - [0.0030309040165738695, 0.0]
  - [2.8949263495811965e-09, 0.0]
  arclength: 10.221323050184886
  newton_iterations: 5
- parameter: 8.452221080474178
  frequency_hz: 8.45222108047
  initial_state: [1.0402184020325749, -1.1327351698788, 52.77916700718952, -0.6329156961398517]
  metrics:
    stroke_amplitude_deg: 83.95675726955227
    mean_lift_N: 0.03594549393972318
    mean_lift_gf: 3.6654202953835595
    mean_drag_N: 0.020478817786530185
    lift_to_drag: 1.755252393688766
    lift_coefficient: 1.3542661344765428
    aero_power_W: 0.11904936611545652
    damping_power_W: 0.0014339900231407818
    input_power_W: 0.12047134567915477
    rotation_amplitude_deg: 67.81629065133932
    alpha_midstroke_deg: 24.7128066036424
    flip_phase_deg: -16.07963455516154
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.0384509052087906, 0.2127607381672288]
    - [0.0384509052087906, -0.2127607381672288]
    - [0.00026732583953536734, 0.0]
    - [2.578123720399029e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.969556972098615e-05}
  stable: true
  collocation_multipliers:
  - [0.0384509052087906, 0.2127607381672288]
  - [0.0384509052087906, -0.2127607381672288]
  - [0.00026732583953536734, 0.0]
  - [2.578123720399029e-08, 0.0]
  arclength: 10.341178356411923
  newton_iterations: 6
- parameter: 8.468185753529601
  frequency_hz: 8.46818575353
  initial_state: [1.0372058366496884, -1.1328483879159084, 53.25259103761476, -0.86335665874399]
  metrics:
    stroke_amplitude_deg: 84.16952072633676
    mean_lift_N: 0.03623099886430556
    mean_lift_gf: 3.694533695431728
    mean_drag_N: 0.02060727312082418
    lift_to_drag: 1.7581656074472658
    lift_coefficient: 1.3530143984338483
    aero_power_W: 0.12041907956780315
    damping_power_W: 0.0014433559787143558
    input_power_W: 0.12187356347184262
    rotation_amplitude_deg: 67.82781662423896
    alpha_midstroke_deg: 24.712252998043773
    flip_phase_deg: -16.14743712176343
    flip_duration: 0.13775
    floquet_multipliers:
    - [0.11539699909588141, 0.22546052541794123]
    - [0.11539699909588141, -0.22546052541794123]
    - [0.00032366096888472156, 0.0]
    - [1.4016644681534005e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.130713017749659e-05}
  stable: true
  collocation_multipliers:
  - [0.11539699909588141, 0.22546052541794123]
  - [0.11539699909588141, -0.22546052541794123]
  - [0.00032366096888472156, 0.0]
  - [1.4016644681534005e-08, 0.0]
  arclength: 10.461033662638961
  newton_iterations: 5
- parameter: 8.485150554752211
  frequency_hz: 8.48515055475
  initial_state: [1.0331837895100582, -1.1329083285631498, 53.78492906083613, -0.7325340351888884]
  metrics:
    stroke_amplitude_deg: 84.38991801904568
    mean_lift_N: 0.036541743784303804
    mean_lift_gf: 3.726220858734002
    mean_drag_N: 0.020763534434096776
    lift_to_drag: 1.7598999775441357
    lift_coefficient: 1.3520775577355288
    aero_power_W: 0.12200121260285399
    damping_power_W: 0.0014553811839941478
    input_power_W: 0.12345160251721429
    rotation_amplitude_deg: 67.84630722207747
    alpha_midstroke_deg: 24.723674234685166
    flip_phase_deg: -16.210530293952697
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.04148467743857745, 0.20167256987235943]
    - [0.04148467743857745, -0.20167256987235943]
    - [4.486393724620316e-06, 0.0]
    - [1.4507017954119648e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.043098292827522e-05}
  stable: true
  collocation_multipliers:
  - [0.04148467743857745, 0.20167256987235943]
  - [0.04148467743857745, -0.20167256987235943]
  - [4.486393724620316e-06, 0.0]
  - [1.4507017954119648e-06, 0.0]
  arclength: 10.61684556073411
  newton_iterations: 4
- parameter: 8.510633085357444
  frequency_hz: 8.51063308536
  initial_state: [1.0274024665754606, -1.1330253130831676, 54.566881113700205, -0.7252794928534044]
  metrics:
    stroke_amplitude_deg: 84.71859658271957
    mean_lift_N: 0.03700595899909935
    mean_lift_gf: 3.773557636817807
    mean_drag_N: 0.020987887988730754
    lift_to_drag: 1.7632054744607626
    lift_coefficient: 1.3505261385172977
    aero_power_W: 0.12431179072707987
    damping_power_W: 0.0014717080686105937
    input_power_W: 0.12578193428599993
    rotation_amplitude_deg: 67.87240282320877
    alpha_midstroke_deg: 24.72616395034158
    flip_phase_deg: -16.29511552324361
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.150892895265483, 0.20696423508054748]
    - [0.150892895265483, -0.20696423508054748]
    - [0.0005821057415414301, 0.0]
    - [7.337140631152561e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.243827024459782e-05}
  stable: true
  collocation_multipliers:
  - [0.150892895265483, 0.20696423508054748]
  - [0.150892895265483, -0.20696423508054748]
  - [0.0005821057415414301, 0.0]
  - [7.337140631152561e-09, 0.0]
  arclength: 10.819401028257802
  newton_iterations: 6
- parameter: 8.536462132881965
  frequency_hz: 8.53646213288
  initial_state: [1.0213397085017606, -1.1331136700491244, 55.34496854738141, -0.5208147358397219]
  metrics:
    stroke_amplitude_deg: 85.03199631540254
    mean_lift_N: 0.03747519354673282
    mean_lift_gf: 3.8214062444089287
    mean_drag_N: 0.021215973102935277
    lift_to_drag: 1.76636694272336
    lift_coefficient: 1.3493849711827708
    aero_power_W: 0.12661530115744443
    damping_power_W: 0.0014862012321662644
    input_power_W: 0.12810832834102362
    rotation_amplitude_deg: 67.89356596923128
    alpha_midstroke_deg: 24.653468688288907
    flip_phase_deg: -16.343428086237427
    flip_duration: 0.136
    floquet_multipliers:
    - [0.12515209693042356, 0.22179382853598498]
    - [0.12515209693042356, -0.22179382853598498]
    - [0.001025447431376703, 0.0]
    - [3.578014509490006e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.328265149750786e-05}
  stable: true
  collocation_multipliers:
  - [0.12515209693042356, 0.22179382853598498]
  - [0.12515209693042356, -0.22179382853598498]
  - [0.001025447431376703, 0.0]
  - [3.578014509490006e-09, 0.0]
  arclength: 11.021956495781495
  newton_iterations: 6
- parameter: 8.562250808771246
  frequency_hz: 8.56225080877
  initial_state: [1.0144555827915247, -1.1331961368077152, 56.133837237512985, -0.09371392677987765]
  metrics:
    stroke_amplitude_deg: 85.31545994000957
    mean_lift_N: 0.03794716266170976
    mean_lift_gf: 3.869533700265612
    mean_drag_N: 0.021462632971778473
    lift_to_drag: 1.7680571955736764
    lift_coefficient: 1.349150867079459
    aero_power_W: 0.12895861674838455
    damping_power_W: 0.0014993293801737965
    input_power_W: 0.13044590319727223
    rotation_amplitude_deg: 67.91564987287417
    alpha_midstroke_deg: 24.674743591681597
    flip_phase_deg: -16.336219897413706
    flip_duration: 0.136
    floquet_multipliers:
    - [0.26976083575690346, 0.1957537424370484]
    - [0.26976083575690346, -0.1957537424370484]
    - [0.03565591993077818, 0.0]
    - [6.057274338049431e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.232126874772548e-05}
  stable: true
  collocation_multipliers:
  - [0.26976083575690346, 0.1957537424370484]
  - [0.26976083575690346, -0.1957537424370484]
  - [0.03565591993077818, 0.0]
  - [6.057274338049431e-11, 0.0]
  arclength: 11.224511963305188
  newton_iterations: 5
- parameter: 8.583487610828936
  frequency_hz: 8.58348761083
  initial_state: [1.0092120502072486, -1.1332990809104864, 56.75388897651041, -0.2934299991953399]
  metrics:
    stroke_amplitude_deg: 85.52777792081403
    mean_lift_N: 0.03832769048972081
    mean_lift_gf: 3.908336739836826
    mean_drag_N: 0.021653586973213047
    lift_to_drag: 1.7700388640983482
    lift_coefficient: 1.3492215678664157
    aero_power_W: 0.13074260085586226
    damping_power_W: 0.0015058413256569736
    input_power_W: 0.1322555724263307
    rotation_amplitude_deg: 67.92886804732827
    alpha_midstroke_deg: 24.696207761285766
    flip_phase_deg: -16.298209262735377
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.019239489208872633, 0.10125970201048252]
    - [0.019239489208872633, -0.10125970201048252]
    - [0.011719237343669545, 0.0]
    - [1.8355523811543003e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.391262296679592e-05}
  stable: true
  collocation_multipliers:
  - [0.019239489208872633, 0.10125970201048252]
  - [0.019239489208872633, -0.10125970201048252]
  - [0.011719237343669545, 0.0]
  - [1.8355523811543003e-09, 0.0]
  arclength: 11.356173017195589
  newton_iterations: 8
- parameter: 8.595779542713013
  frequency_hz: 8.59577954271
  initial_state: [1.0054644694561694, -1.1333326422690626, 57.13465058228799, 0.21819532646462758]
  metrics:
    stroke_amplitude_deg: 85.65407453129177
    mean_lift_N: 0.03855053547823515
    mean_lift_gf: 3.9310606046137213
    mean_drag_N: 0.0217748351884527
    lift_to_drag: 1.7704168662860273
    lift_coefficient: 1.349200193952969
    aero_power_W: 0.13190037314183783
    damping_power_W: 0.0015128618116577357
    input_power_W: 0.13339765091313807
    rotation_amplitude_deg: 67.9408490040055
    alpha_midstroke_deg: 24.666700688696647
    flip_phase_deg: -16.306226099430074
    flip_duration: 0.137
    floquet_multipliers:
    - [0.0485869677980154, 0.16014611661204511]
    - [0.0485869677980154, -0.16014611661204511]
    - [0.00041163994410303224, 0.0]
    - [1.9173650629717527e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011682394892880128}
  stable: true
  collocation_multipliers:
  - [0.0485869677980154, 0.16014611661204511]
  - [0.0485869677980154, -0.16014611661204511]
  - [0.00041163994410303224, 0.0]
  - [1.9173650629717527e-08, 0.0]
  arclength: 11.43516964952983
  newton_iterations: 7
- parameter: 8.602070525474895
  frequency_hz: 8.60207052547
  initial_state: [1.0038142867887705, -1.1333552562307252, 57.31580214793952, 0.501230156304599]
  metrics:
    stroke_amplitude_deg: 85.71953390309146
    mean_lift_N: 0.03866168339515823
    mean_lift_gf: 3.9423945379062397
    mean_drag_N: 0.021827833398453952
    lift_to_drag: 1.7712103024341668
    lift_coefficient: 1.3490490225663314
    aero_power_W: 0.13244376506014977
    damping_power_W: 0.0015155427854246057
    input_power_W: 0.13395134049111548
    rotation_amplitude_deg: 67.94442388953681
    alpha_midstroke_deg: 24.669973162321135
    flip_phase_deg: -16.313830451906014
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.13139528335908174, 0.21411191697706167]
    - [0.13139528335908174, -0.21411191697706167]
    - [0.0037529432412504032, 0.0]
    - [8.229389157310695e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.9479467914810465e-05}
  stable: true
  collocation_multipliers:
  - [0.13139528335908174, 0.21411191697706167]
  - [0.13139528335908174, -0.21411191697706167]
  - [0.0037529432412504032, 0.0]
  - [8.229389157310695e-10, 0.0]
  arclength: 11.482567628930374
  newton_iterations: 5
- parameter: 8.608897833652852
  frequency_hz: 8.60889783365
  initial_state: [1.0018155954022827, -1.1333899595401802, 57.523821285400814, 0.6962218023623535]
  metrics:
    stroke_amplitude_deg: 85.7902193306992
    mean_lift_N: 0.03878430877098765
    mean_lift_gf: 3.9548988462918175
    mean_drag_N: 0.021892016794979922
    lift_to_drag: 1.771618811286556
    lift_coefficient: 1.3489565550650786
    aero_power_W: 0.1330699327077112
    damping_power_W: 0.0015191264799748721
    input_power_W: 0.1345767903445843
    rotation_amplitude_deg: 67.9476530100749
    alpha_midstroke_deg: 24.691873585395854
    flip_phase_deg: -16.321801599778098
    flip_duration: 0.137
    floquet_multipliers:
    - [0.29159751239196163, 0.14834032812155495]
    - [0.29159751239196163, -0.14834032812155495]
    - [0.004135259037091034, 0.0]
    - [4.610146767953438e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.11661146795637e-05}
  stable: true
  collocation_multipliers:
  - [0.29159751239196163, 0.14834032812155495]
  - [0.29159751239196163, -0.14834032812155495]
  - [0.004135259037091034, 0.0]
  - [4.610146767953438e-10, 0.0]
  arclength: 11.544185002151082
  newton_iterations: 4
- parameter: 8.621139203746376
  frequency_hz: 8.62113920375
  initial_state: [0.9988006760028396, -1.1334407238963706, 57.87706350224028, 0.7329892223804173]
  metrics:
    stroke_amplitude_deg: 85.920796289204
    mean_lift_N: 0.03899990547576428
    mean_lift_gf: 3.9768835918243512
    mean_drag_N: 0.021992138639952336
    lift_to_drag: 1.7733566577701787
    lift_coefficient: 1.3484977426101912
    aero_power_W: 0.13410785830007982
    damping_power_W: 0.0015240565269427039
    input_power_W: 0.13564227338553275
    rotation_amplitude_deg: 67.95332575754914
    alpha_midstroke_deg: 24.65124347906087
    flip_phase_deg: -16.342071049895914
    flip_duration: 0.137
    floquet_multipliers:
    - [0.21807909241908233, 0.1857563811256317]
    - [0.21807909241908233, -0.1857563811256317]
    - [5.909092079985318e-05, 0.0]
    - [4.1864159968672574e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.63667421054494e-05}
  stable: true
  collocation_multipliers:
  - [0.21807909241908233, 0.1857563811256317]
  - [0.21807909241908233, -0.1857563811256317]
  - [5.909092079985318e-05, 0.0]
  - [4.1864159968672574e-08, 0.0]
  arclength: 11.624287587338001
  newton_iterations: 6
- parameter: 8.629579664204064
  frequency_hz: 8.6295796642
  initial_state: [0.9961267102143929, -1.1335056399624583, 58.13670311881268, 1.2739284438157008]
  metrics:
    stroke_amplitude_deg: 86.00900379499726
    mean_lift_N: 0.03915212297539755
    mean_lift_gf: 3.9924054570518526
    mean_drag_N: 0.022072939950029832
    lift_to_drag: 1.773761133044927
    lift_coefficient: 1.3483441889178756
    aero_power_W: 0.13491698656378126
    damping_power_W: 0.0015295325481898012
    input_power_W: 0.13644062876535973
    rotation_amplitude_deg: 67.96491241010821
    alpha_midstroke_deg: 24.647728863082715
    flip_phase_deg: -16.359837404836043
    flip_duration: 0.137
    floquet_multipliers:
    - [0.16366627289484603, 0.1975793124857362]
    - [0.16366627289484603, -0.1975793124857362]
    - [0.00016642974635590007, 0.0]
    - [1.846271735827984e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.317150004829639e-05}
  stable: true
  collocation_multipliers:
  - [0.16366627289484603, 0.1975793124857362]
  - [0.16366627289484603, -0.1975793124857362]
  - [0.00016642974635590007, 0.0]
  - [1.846271735827984e-08, 0.0]
  arclength: 11.70439017252492
  newton_iterations: 5
- parameter: 8.6421957706925
  frequency_hz: 8.64219577069
  initial_state: [0.9927980271064302, -1.1335724854466018, 58.507551865968175, 1.4682901210350323]
  metrics:
    stroke_amplitude_deg: 86.14639561150464
    mean_lift_N: 0.03937591036676192
    mean_lift_gf: 4.015225420175281
    mean_drag_N: 0.022178486138699348
    lift_to_drag: 1.7754101934872237
    lift_coefficient: 1.3477854274085626
    aero_power_W: 0.1360276742518325
    damping_power_W: 0.0015357398246861173
    input_power_W: 0.13757339729889398
    rotation_amplitude_deg: 67.97580391374986
    alpha_midstroke_deg: 24.62842456856949
    flip_phase_deg: -16.391869181746852
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.21040035677793703, 0.17796222551865357]
    - [0.21040035677793703, -0.17796222551865357]
    - [0.001987347725204429, 0.0]
    - [1.2472845721609018e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.256651773805838e-05}
  stable: true
  collocation_multipliers:
  - [0.21040035677793703, 0.17796222551865357]
  - [0.21040035677793703, -0.17796222551865357]
  - [0.001987347725204429, 0.0]
  - [1.2472845721609018e-09, 0.0]
  arclength: 11.808523533267916
  newton_iterations: 6
- parameter: 8.654363996269888
  frequency_hz: 8.65436399627
  initial_state: [0.9893928199861053, -1.1336551177198027, 58.86961098697236, 1.7825163013177212]
  metrics:
    stroke_amplitude_deg: 86.27874229504751
    mean_lift_N: 0.03959220236196717
    mean_lift_gf: 4.037281065600095
    mean_drag_N: 0.0222828153450013
    lift_to_drag: 1.7768043108093559
    lift_coefficient: 1.3472379432021169
    aero_power_W: 0.13713010325665262
    damping_power_W: 0.0015425366317342567
    input_power_W: 0.1386871730169656
    rotation_amplitude_deg: 67.98951412777566
    alpha_midstroke_deg: 24.628645621298208
    flip_phase_deg: -16.427010825026997
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.03316469356689092, 0.18289479021201632]
    - [0.03316469356689092, -0.18289479021201632]
    - [1.5889535150566368e-06, 1.7790152776679542e-06]
    - [1.5889535150566368e-06, -1.7790152776679542e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010479071901580267}
  stable: true
  collocation_multipliers:
  - [0.03316469356689092, 0.18289479021201632]
  - [0.03316469356689092, -0.18289479021201632]
  - [1.5889535150566368e-06, 1.7790152776679542e-06]
  - [1.5889535150566368e-06, -1.7790152776679542e-06]
  arclength: 11.912656894010912
  newton_iterations: 8
- parameter: 8.661894762802083
  frequency_hz: 8.6618947628
  initial_state: [0.9871393806712273, -1.1337394067984643, 59.094806543178464, 2.208994292778162]
  metrics:
    stroke_amplitude_deg: 86.3590662053759
    mean_lift_N: 0.0397265439312067
    mean_lift_gf: 4.0509800932231395
    mean_drag_N: 0.022349081292542088
    lift_to_drag: 1.777547068320141
    lift_coefficient: 1.3469506196515482
    aero_power_W: 0.13782524460208306
    damping_power_W: 0.0015468472847774157
    input_power_W: 0.13938852266363067
    rotation_amplitude_deg: 67.99223279521044
    alpha_midstroke_deg: 24.840111103121178
    flip_phase_deg: -16.44752145633376
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.18450114032107243, 0.1826860271949757]
    - [0.18450114032107243, -0.1826860271949757]
    - [0.005833124759229107, 0.0]
    - [4.74287644138917e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011787754440755735}
  stable: true
  collocation_multipliers:
  - [0.18450114032107243, 0.1826860271949757]
  - [0.18450114032107243, -0.1826860271949757]
  - [0.005833124759229107, 0.0]
  - [4.74287644138917e-10, 0.0]
  arclength: 11.975136910456708
  newton_iterations: 5
- parameter: 8.669903635301807
  frequency_hz: 8.6699036353
  initial_state: [0.98449332837264, -1.1338624153766665, 59.342166748386376, 2.741903850429696]
  metrics:
    stroke_amplitude_deg: 86.44293653518092
    mean_lift_N: 0.03987093400295154
    mean_lift_gf: 4.065703782938265
    mean_drag_N: 0.02242493937709197
    lift_to_drag: 1.777972877986078
    lift_coefficient: 1.3467327337352304
    aero_power_W: 0.13860455358988927
    damping_power_W: 0.001552379429313207
    input_power_W: 0.14015810524249667
    rotation_amplitude_deg: 68.00345299705913
    alpha_midstroke_deg: 24.830002501826087
    flip_phase_deg: -16.469610217197907
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.2175586679007369, 0.16120373318116388]
    - [0.2175586679007369, -0.16120373318116388]
    - [0.014911642336503057, 0.0]
    - [1.7136546031819383e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.363578347208887e-06}
  stable: true
  collocation_multipliers:
  - [0.2175586679007369, 0.16120373318116388]
  - [0.2175586679007369, -0.16120373318116388]
  - [0.014911642336503057, 0.0]
  - [1.7136546031819383e-10, 0.0]
  arclength: 12.056360931836245
  newton_iterations: 4
- parameter: 8.676054052019017
  frequency_hz: 8.67605405202
  initial_state: [0.9826841744072492, -1.1339479235379089, 59.52418984850468, 3.055654601674246]
  metrics:
    stroke_amplitude_deg: 86.50871602551028
    mean_lift_N: 0.03998028890877396
    mean_lift_gf: 4.076854879981845
    mean_drag_N: 0.022477442272729665
    lift_to_drag: 1.7786849777511962
    lift_coefficient: 1.3464625197118567
    aero_power_W: 0.13916544161968597
    damping_power_W: 0.0015558035123295452
    input_power_W: 0.1407271954732237
    rotation_amplitude_deg: 68.00449633928038
    alpha_midstroke_deg: 24.8335455557777
    flip_phase_deg: -16.487617828770286
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.21295212502682337, 0.1675854928738767]
    - [0.21295212502682337, -0.1675854928738767]
    - [0.005981987709444272, 0.0]
    - [4.2098916030121936e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.228280957483076e-05}
  stable: true
  collocation_multipliers:
  - [0.21295212502682337, 0.1675854928738767]
  - [0.21295212502682337, -0.1675854928738767]
  - [0.005981987709444272, 0.0]
  - [4.2098916030121936e-10, 0.0]
  arclength: 12.109156545732944
  newton_iterations: 5
- parameter: 8.683265352915871
  frequency_hz: 8.68326535292
  initial_state: [0.9804304804962681, -1.1340594395317491, 59.7424167917895, 3.417874911953576]
  metrics:
    stroke_amplitude_deg: 86.585275725061
    mean_lift_N: 0.040108918869918006
    mean_lift_gf: 4.089971485667175
    mean_drag_N: 0.022542157334645103
    lift_to_drag: 1.7792848428164636
    lift_coefficient: 1.3461680929971416
    aero_power_W: 0.13984828488382095
    damping_power_W: 0.0015604792844322274
    input_power_W: 0.14140775176435405
    rotation_amplitude_deg: 68.01323881325978
    alpha_midstroke_deg: 24.85477621050978
    flip_phase_deg: -16.509728728915217
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.1502606935220483, 0.18976681532656706]
    - [0.1502606935220483, -0.18976681532656706]
    - [0.0021377065327573327, 0.0]
    - [1.4072778383045043e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.159465351052596e-06}
  stable: true
  collocation_multipliers:
  - [0.1502606935220483, 0.18976681532656706]
  - [0.1502606935220483, -0.18976681532656706]
  - [0.0021377065327573327, 0.0]
  - [1.4072778383045043e-09, 0.0]
  arclength: 12.177790843798652
  newton_iterations: 4
- parameter: 8.692137574610642
  frequency_hz: 8.69213757461
  initial_state: [0.97751498965514, -1.1342563938823031, 60.01363264073839, 4.019454264951939]
  metrics:
    stroke_amplitude_deg: 86.6780750051584
    mean_lift_N: 0.04026814848792795
    mean_lift_gf: 4.106208387974278
    mean_drag_N: 0.022625302657223373
    lift_to_drag: 1.7797838596016267
    lift_coefficient: 1.345868207369168
    aero_power_W: 0.1407062846336229
    damping_power_W: 0.0015665129426594504
    input_power_W: 0.14225732506900574
    rotation_amplitude_deg: 68.02954371555228
    alpha_midstroke_deg: 24.84753182461622
    flip_phase_deg: -16.53491393885771
    flip_duration: 0.13625
    floquet_multipliers:
    - [-0.04130645544615871, 0.15754564363307752]
    - [-0.04130645544615871, -0.15754564363307752]
    - [0.011046088782176259, 0.0]
    - [6.132672116948093e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010876422194147588}
  stable: true
  collocation_multipliers:
  - [-0.04130645544615871, 0.15754564363307752]
  - [-0.04130645544615871, -0.15754564363307752]
  - [0.011046088782176259, 0.0]
  - [6.132672116948093e-10, 0.0]
  arclength: 12.267015431284074
  newton_iterations: 4
- parameter: 8.713632382929436
  frequency_hz: 8.71363238293
  initial_state: [0.9711994326246656, -1.1346518798426142, 60.64472830152187, 4.9155423612612985]
  metrics:
    stroke_amplitude_deg: 86.90738625586755
    mean_lift_N: 0.04064840279079293
    mean_lift_gf: 4.144983535742882
    mean_drag_N: 0.022802591958701768
    lift_to_drag: 1.7826220310573495
    lift_coefficient: 1.3447582331207248
    aero_power_W: 0.14265682202341504
    damping_power_W: 0.0015785394554466343
    input_power_W: 0.1442419420894173
    rotation_amplitude_deg: 68.04028729030273
    alpha_midstroke_deg: 24.822646200580664
    flip_phase_deg: -16.603524195205527
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.0338110251992954, 0.1872416542878004]
    - [0.0338110251992954, -0.1872416542878004]
    - [4.856657199753277e-06, 0.0]
    - [9.896278831610797e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.562203240123417e-05}
  stable: true
  collocation_multipliers:
  - [0.0338110251992954, 0.1872416542878004]
  - [0.0338110251992954, -0.1872416542878004]
  - [4.856657199753277e-06, 0.0]
  - [9.896278831610797e-07, 0.0]
  arclength: 12.383007395015122
  newton_iterations: 7
- parameter: 8.722167072381287
  frequency_hz: 8.72216707238
  initial_state: [0.9686266271826268, -1.134821574227801, 60.897653319030674, 5.215070608867202]
  metrics:
    stroke_amplitude_deg: 86.99834716820968
    mean_lift_N: 0.040799808690312515
    mean_lift_gf: 4.160422640790944
    mean_drag_N: 0.022873685748159678
    lift_to_drag: 1.7837006741948047
    lift_coefficient: 1.3443114314423217
    aero_power_W: 0.14344044620793428
    damping_power_W: 0.0015835376921741842
    input_power_W: 0.1450372256603064
    rotation_amplitude_deg: 68.05113721354338
    alpha_midstroke_deg: 24.8459686074281
    flip_phase_deg: -16.63171991307655
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.2535020748441704, 0.1144993226412636]
    - [0.2535020748441704, -0.1144993226412636]
    - [0.02595285741257572, 0.0]
    - [8.483941339455453e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.129904503938804e-05}
  stable: true
  collocation_multipliers:
  - [0.2535020748441704, 0.1144993226412636]
  - [0.2535020748441704, -0.1144993226412636]
  - [0.02595285741257572, 0.0]
  - [8.483941339455453e-11, 0.0]
  arclength: 12.45260257325375
  newton_iterations: 5
- parameter: 8.730422156353931
  frequency_hz: 8.73042215635
  initial_state: [0.9653431543085172, -1.1351654551386456, 61.16762916428588, 5.7037219217730595]
  metrics:
    stroke_amplitude_deg: 87.07940349214928
    mean_lift_N: 0.04094932249313212
    mean_lift_gf: 4.175668805670858
    mean_drag_N: 0.022959917767106056
    lift_to_drag: 1.7835134650089608
    lift_coefficient: 1.3441814953463807
    aero_power_W: 0.1443073427682542
    damping_power_W: 0.001590424418625371
    input_power_W: 0.14587451320124584
    rotation_amplitude_deg: 68.06379704273517
    alpha_midstroke_deg: 24.862333039551718
    flip_phase_deg: -16.65420297261499
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.2059688149296811, 0.1668404701278606]
    - [0.2059688149296811, -0.1668404701278606]
    - [0.005781599324271224, 0.0]
    - [4.0109839958310764e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015941088764177046}
  stable: true
  collocation_multipliers:
  - [0.2059688149296811, 0.1668404701278606]
  - [0.2059688149296811, -0.1668404701278606]
  - [0.005781599324271224, 0.0]
  - [4.0109839958310764e-10, 0.0]
  arclength: 12.543076304963968
  newton_iterations: 5
- parameter: 8.743219506302358
  frequency_hz: 8.7432195063
  initial_state: [0.9612770694489682, -1.13556473090372, 61.550236186092874, 6.021180404609522]
  metrics:
    stroke_amplitude_deg: 87.2103561624099
    mean_lift_N: 0.041175510787624804
    mean_lift_gf: 4.19873359277886
    mean_drag_N: 0.023068192163139635
    lift_to_drag: 1.7849474504299743
    lift_coefficient: 1.3436083139856059
    aero_power_W: 0.14549149147383514
    damping_power_W: 0.00159791435711536
    input_power_W: 0.1470718958260428
    rotation_amplitude_deg: 68.07235677352676
    alpha_midstroke_deg: 24.83193495540426
    flip_phase_deg: -16.69191707204061
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.44829720984520594, 0.0]
    - [0.20693354680335901, 0.0]
    - [0.02776910491811335, 0.0]
    - [6.254987208209571e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011905745016309264}
  stable: true
  collocation_multipliers:
  - [0.44829720984520594, 0.0]
  - [0.20693354680335901, 0.0]
  - [0.02776910491811335, 0.0]
  - [6.254987208209571e-11, 0.0]
  arclength: 12.66069215618725
  newton_iterations: 6
- parameter: 8.757064873555327
  frequency_hz: 8.75706487356
  initial_state: [0.9565708923472457, -1.1360020785163922, 61.97872474912365, 6.065841688192533]
  metrics:
    stroke_amplitude_deg: 87.35136494232253
    mean_lift_N: 0.04142168382514615
    mean_lift_gf: 4.223836256534713
    mean_drag_N: 0.023191894107764364
    lift_to_drag: 1.786041434678622
    lift_coefficient: 1.34302406674816
    aero_power_W: 0.1468211760622103
    damping_power_W: 0.001607080330996208
    input_power_W: 0.14839937806969883
    rotation_amplitude_deg: 68.08791858938838
    alpha_midstroke_deg: 24.820528083845943
    flip_phase_deg: -16.73420117946295
    flip_duration: 0.135
    floquet_multipliers:
    - [0.2597419471540108, 0.09544109664018925]
    - [0.2597419471540108, -0.09544109664018925]
    - [0.03023771623082651, 0.0]
    - [6.79198019894136e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019459868284694786}
  stable: true
  collocation_multipliers:
  - [0.2597419471540108, 0.09544109664018925]
  - [0.2597419471540108, -0.09544109664018925]
  - [0.03023771623082651, 0.0]
  - [6.79198019894136e-11, 0.0]
  arclength: 12.778308007410534
  newton_iterations: 5
- parameter: 8.76872343284172
  frequency_hz: 8.76872343284
  initial_state: [0.9534889923598179, -1.1361153872410734, 62.309402776274474, 6.041938492552336]
  metrics:
    stroke_amplitude_deg: 87.47946367017693
    mean_lift_N: 0.04162615628538889
    mean_lift_gf: 4.244686644816414
    mean_drag_N: 0.02327492912901083
    lift_to_drag: 1.7884546953788287
    lift_coefficient: 1.3421279261616201
    aero_power_W: 0.14781935059382378
    damping_power_W: 0.001612402618415877
    input_power_W: 0.1494482659787569
    rotation_amplitude_deg: 68.09213914186891
    alpha_midstroke_deg: 24.82659574807886
    flip_phase_deg: -16.776626220279816
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.24172050359926028, 0.12356245468299439]
    - [0.24172050359926028, -0.12356245468299439]
    - [0.01707125749799775, 0.0]
    - [1.1438585862565444e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011049152299694008}
  stable: true
  collocation_multipliers:
  - [0.24172050359926028, 0.12356245468299439]
  - [0.24172050359926028, -0.12356245468299439]
  - [0.01707125749799775, 0.0]
  - [1.1438585862565444e-10, 0.0]
  arclength: 12.854758310705666
  newton_iterations: 6
- parameter: 8.776392767425028
  frequency_hz: 8.77639276743
  initial_state: [0.9506578060028464, -1.1364168550208875, 62.55374978633237, 5.829202836297438]
  metrics:
    stroke_amplitude_deg: 87.55347352412592
    mean_lift_N: 0.041762360265970785
    mean_lift_gf: 4.258575585543563
    mean_drag_N: 0.023346456084667587
    lift_to_drag: 1.7888094070687477
    lift_coefficient: 1.3418956460291036
    aero_power_W: 0.14857663330010665
    damping_power_W: 0.0016178455509835681
    input_power_W: 0.15019474176370612
    rotation_amplitude_deg: 68.10143783639501
    alpha_midstroke_deg: 24.817330636380927
    flip_phase_deg: -16.797113091544716
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.2688569405825963, 0.08622626359219535]
    - [0.2688569405825963, -0.08622626359219535]
    - [0.013579408695166642, 0.0]
    - [1.4080564047470827e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7504781646539696e-06}
  stable: true
  collocation_multipliers:
  - [0.2688569405825963, 0.08622626359219535]
  - [0.2688569405825963, -0.08622626359219535]
  - [0.013579408695166642, 0.0]
  - [1.4080564047470827e-10, 0.0]
  arclength: 12.931208614000798
  newton_iterations: 6
- parameter: 8.78353109625169
  frequency_hz: 8.78353109625
  initial_state: [0.9477970894275206, -1.1367318035560843, 62.79104124591866, 5.399257158722139]
  metrics:
    stroke_amplitude_deg: 87.6200570978335
    mean_lift_N: 0.04188977485226821
    mean_lift_gf: 4.271568257485299
    mean_drag_N: 0.02341775466600442
    lift_to_drag: 1.7888040698060452
    lift_coefficient: 1.3417612560157608
    aero_power_W: 0.14930857120507918
    damping_power_W: 0.0016233742107955894
    input_power_W: 0.15090701705781953
    rotation_amplitude_deg: 68.11114841749145
    alpha_midstroke_deg: 24.813118977014884
    flip_phase_deg: -16.814681594543867
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.23702573342666738, 0.1517963915536491]
    - [0.23702573342666738, -0.1517963915536491]
    - [0.0013372492854686583, 0.0]
    - [1.4400635098945002e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016519018493145208}
  stable: true
  collocation_multipliers:
  - [0.23702573342666738, 0.1517963915536491]
  - [0.23702573342666738, -0.1517963915536491]
  - [0.0013372492854686583, 0.0]
  - [1.4400635098945002e-09, 0.0]
  arclength: 13.007658917295931
  newton_iterations: 5
- parameter: 8.796020138290475
  frequency_hz: 8.79602013829
  initial_state: [0.9442242139590514, -1.1368575646504604, 63.15302205570009, 5.215078766580329]
  metrics:
    stroke_amplitude_deg: 87.75395886551996
    mean_lift_N: 0.042109764740252034
    mean_lift_gf: 4.29400098303213
    mean_drag_N: 0.023510776001061568
    lift_to_drag: 1.7910835753932868
    lift_coefficient: 1.3408787871432377
    aero_power_W: 0.15040566482614123
    damping_power_W: 0.0016294998758789934
    input_power_W: 0.1520502321424816
    rotation_amplitude_deg: 68.11785494454797
    alpha_midstroke_deg: 24.831337263288532
    flip_phase_deg: -16.85635421609974
    flip_duration: 0.134
    floquet_multipliers:
    - [0.29842542210770334, 0.0]
    - [0.285227049689864, 0.0]
    - [0.008616975522148946, 0.0]
    - [2.0171212406638285e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.909514934014424e-05}
  stable: true
  collocation_multipliers:
  - [0.29842542210770334, 0.0]
  - [0.285227049689864, 0.0]
  - [0.008616975522148946, 0.0]
  - [2.0171212406638285e-10, 0.0]
  arclength: 13.107044311579605
  newton_iterations: 4
- parameter: 8.809958174571046
  frequency_hz: 8.80995817457
  initial_state: [0.9391407446787514, -1.1372673800131916, 63.59628046753219, 4.105519739572046]
  metrics:
    stroke_amplitude_deg: 87.88599419454204
    mean_lift_N: 0.042355667571164254
    mean_lift_gf: 4.319076093381966
    mean_drag_N: 0.023635759993148306
    lift_to_drag: 1.7920163169469736
    lift_coefficient: 1.3404081787799282
    aero_power_W: 0.15174993559510072
    damping_power_W: 0.0016385332175068569
    input_power_W: 0.15338966187493372
    rotation_amplitude_deg: 68.13203820325622
    alpha_midstroke_deg: 24.83525114148753
    flip_phase_deg: -16.890893432430108
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.5104436790486558, 0.0]
    - [0.1942985773334141, 0.0]
    - [0.005361510445346594, 0.0]
    - [2.7107020938644827e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.777983936844458e-06}
  stable: true
  collocation_multipliers:
  - [0.5104436790486558, 0.0]
  - [0.1942985773334141, 0.0]
  - [0.005361510445346594, 0.0]
  - [2.7107020938644827e-10, 0.0]
  arclength: 13.23624532414838
  newton_iterations: 7
- parameter: 8.815588602318659
  frequency_hz: 8.81558860232
  initial_state: [0.9374905280434452, -1.137325338889901, 63.75995954645124, 3.9297986886616627]
  metrics:
    stroke_amplitude_deg: 87.94476920644573
    mean_lift_N: 0.042455066816545275
    mean_lift_gf: 4.329211995589246
    mean_drag_N: 0.02367823265056916
    lift_to_drag: 1.7929998173037112
    lift_coefficient: 1.340045187402974
    aero_power_W: 0.15224517630194465
    damping_power_W: 0.0016412507565021289
    input_power_W: 0.1539041040485209
    rotation_amplitude_deg: 68.13802454942298
    alpha_midstroke_deg: 24.812762451996146
    flip_phase_deg: -16.906584305471522
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.034218946297364175, 0.1702314759212842]
    - [0.034218946297364175, -0.1702314759212842]
    - [0.00016516725400138088, 0.0]
    - [2.8913204193845423e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011485717150562737}
  stable: true
  collocation_multipliers:
  - [0.034218946297364175, 0.1702314759212842]
  - [0.034218946297364175, -0.1702314759212842]
  - [0.00016516725400138088, 0.0]
  - [2.8913204193845423e-08, 0.0]
  arclength: 13.275005627919013
  newton_iterations: 6
- parameter: 8.820275505080616
  frequency_hz: 8.82027550508
  initial_state: [0.9355883944326823, -1.1374598266140172, 63.916738394388545, 3.320827711355956]
  metrics:
    stroke_amplitude_deg: 87.98662201472314
    mean_lift_N: 0.042537731610088426
    mean_lift_gf: 4.337641458611088
    mean_drag_N: 0.023723472104431598
    lift_to_drag: 1.7930651728733369
    lift_coefficient: 1.3399522038601404
    aero_power_W: 0.15271586785520858
    damping_power_W: 0.0016445570258418053
    input_power_W: 0.15436709083818073
    rotation_amplitude_deg: 68.14215278663086
    alpha_midstroke_deg: 24.826261061054023
    flip_phase_deg: -16.916737209225325
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.04910802098605761, 0.17443818622349747]
    - [0.04910802098605761, -0.17443818622349747]
    - [-1.2984686945026116e-06, 1.53764259508069e-06]
    - [-1.2984686945026116e-06, -1.53764259508069e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3182501491450106e-05}
  stable: true
  collocation_multipliers:
  - [0.04910802098605761, 0.17443818622349747]
  - [0.04910802098605761, -0.17443818622349747]
  - [-1.2984686945026116e-06, 1.53764259508069e-06]
  - [-1.2984686945026116e-06, -1.53764259508069e-06]
  arclength: 13.313765931689646
  newton_iterations: 4
- parameter: 8.82531835455542
  frequency_hz: 8.82531835456
  initial_state: [0.9331838043251522, -1.1376253909244642, 64.09915030858697, 2.190714575604462]
  metrics:
    stroke_amplitude_deg: 88.02566947661973
    mean_lift_N: 0.04262632212481473
    mean_lift_gf: 4.3466751770293355
    mean_drag_N: 0.023778931946661516
    lift_to_drag: 1.7926087774013468
    lift_coefficient: 1.3400191319747194
    aero_power_W: 0.15326255000843597
    damping_power_W: 0.0016490256464601176
    input_power_W: 0.1548834775741229
    rotation_amplitude_deg: 68.15148855313113
    alpha_midstroke_deg: 24.821190718003507
    flip_phase_deg: -16.92571101897761
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.051604686421934685, 0.17594623938227427]
    - [0.051604686421934685, -0.17594623938227427]
    - [1.1755053397226686e-06, 1.579924910197615e-06]
    - [1.1755053397226686e-06, -1.579924910197615e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018141432006351125}
  stable: true
  collocation_multipliers:
  - [0.051604686421934685, 0.17594623938227427]
  - [0.051604686421934685, -0.17594623938227427]
  - [1.1755053397226686e-06, 1.579924910197615e-06]
  - [1.1755053397226686e-06, -1.579924910197615e-06]
  arclength: 13.36415432659147
  newton_iterations: 5
- parameter: 8.83397578120527
  frequency_hz: 8.83397578121
  initial_state: [0.9306808001648205, -1.137672716241823, 64.34748711784214, 1.93972279574479]
  metrics:
    stroke_amplitude_deg: 88.11525831740552
    mean_lift_N: 0.0427787539741486
    mean_lift_gf: 4.362218899843331
    mean_drag_N: 0.02384216453055709
    lift_to_drag: 1.7942479139979763
    lift_coefficient: 1.3394486095907374
    aero_power_W: 0.15401055945604944
    damping_power_W: 0.001652743802428345
    input_power_W: 0.15566840930865178
    rotation_amplitude_deg: 68.15333438623887
    alpha_midstroke_deg: 24.809788438675803
    flip_phase_deg: -16.947347887838667
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.048246003167539644, 0.1678991533590648]
    - [0.048246003167539644, -0.1678991533590648]
    - [-2.086681352564788e-06, 1.32096479276579e-07]
    - [-2.086681352564788e-06, -1.32096479276579e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2800811652605665e-05}
  stable: true
  collocation_multipliers:
  - [0.048246003167539644, 0.1678991533590648]
  - [0.048246003167539644, -0.1678991533590648]
  - [-2.086681352564788e-06, 1.32096479276579e-07]
  - [-2.086681352564788e-06, -1.32096479276579e-07]
  arclength: 13.429659239963838
  newton_iterations: 4
- parameter: 8.84472303856863
  frequency_hz: 8.84472303857
  initial_state: [0.9271509111278537, -1.137744435667033, 64.66912000655424, 1.3036938400391669]
  metrics:
    stroke_amplitude_deg: 88.21936256431874
    mean_lift_N: 0.042968015697364303
    mean_lift_gf: 4.38151822460925
    mean_drag_N: 0.02392917708800835
    lift_to_drag: 1.7956328184347343
    lift_coefficient: 1.338941375524496
    aero_power_W: 0.15498685303663262
    damping_power_W: 0.001658323491715055
    input_power_W: 0.15666475788976372
    rotation_amplitude_deg: 68.16302820649032
    alpha_midstroke_deg: 24.839519702718214
    flip_phase_deg: -16.9686435797586
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1763162350509408, 0.17774201719298255]
    - [0.1763162350509408, -0.17774201719298255]
    - [4.8388098174527317e-05, 0.0]
    - [4.4265795306542353e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001249889361194097}
  stable: true
  collocation_multipliers:
  - [0.1763162350509408, 0.17774201719298255]
  - [0.1763162350509408, -0.17774201719298255]
  - [4.8388098174527317e-05, 0.0]
  - [4.4265795306542353e-08, 0.0]
  arclength: 13.514815627347918
  newton_iterations: 5
- parameter: 8.853842123013875
  frequency_hz: 8.85384212301
  initial_state: [0.9229513717389232, -1.1377742553953971, 64.9903054722788, -0.8685317028000308]
  metrics:
    stroke_amplitude_deg: 88.29019500042017
    mean_lift_N: 0.04312685791262792
    mean_lift_gf: 4.397715622830215
    mean_drag_N: 0.024022837081996776
    lift_to_drag: 1.7952441572751665
    lift_coefficient: 1.3389732164511947
    aero_power_W: 0.15593766244542828
    damping_power_W: 0.001665519467835617
    input_power_W: 0.15758050705110663
    rotation_amplitude_deg: 68.17486961967668
    alpha_midstroke_deg: 24.794063534837974
    flip_phase_deg: -16.986222330325752
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.04689014673381925, 0.159161704786823]
    - [0.04689014673381925, -0.159161704786823]
    - [3.5007191583194694e-05, 0.0]
    - [1.3636791966422483e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014389382660076066}
  stable: true
  collocation_multipliers:
  - [0.04689014673381925, 0.159161704786823]
  - [0.04689014673381925, -0.159161704786823]
  - [3.5007191583194694e-05, 0.0]
  - [1.3636791966422483e-07, 0.0]
  arclength: 13.625518930947221
  newton_iterations: 4
- parameter: 8.873223331219302
  frequency_hz: 8.87322333122
  initial_state: [0.9165451294634103, -1.13773167170712, 65.56247779863381, -2.095500677740635]
  metrics:
    stroke_amplitude_deg: 88.47075038269621
    mean_lift_N: 0.043466942180729856
    mean_lift_gf: 4.432394567026442
    mean_drag_N: 0.024178179214289774
    lift_to_drag: 1.7977756635636173
    lift_coefficient: 1.33816422156413
    aero_power_W: 0.15766843631123792
    damping_power_W: 0.0016744274260642573
    input_power_W: 0.15935627751189085
    rotation_amplitude_deg: 68.18832050610665
    alpha_midstroke_deg: 24.8277048955957
    flip_phase_deg: -17.01133958010932
    flip_duration: 0.133
    floquet_multipliers:
    - [0.08745657337391397, 0.16916060165628516]
    - [0.08745657337391397, -0.16916060165628516]
    - [3.857247486296083e-05, 0.0]
    - [8.519560923137221e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.417474854529043e-05}
  stable: true
  collocation_multipliers:
  - [0.08745657337391397, 0.16916060165628516]
  - [0.08745657337391397, -0.16916060165628516]
  - [3.857247486296083e-05, 0.0]
  - [8.519560923137221e-08, 0.0]
  arclength: 13.769433225626315
  newton_iterations: 5
- parameter: 8.894640503672873
  frequency_hz: 8.89464050367
  initial_state: [0.9083438166659727, -1.137435177675552, 66.22407430972333, -4.1404021391499235]
  metrics:
    stroke_amplitude_deg: 88.65093768444238
    mean_lift_N: 0.04384205348222699
    mean_lift_gf: 4.4706452746072305
    mean_drag_N: 0.02436811871605353
    lift_to_drag: 1.799156266148038
    lift_coefficient: 1.3377655006423452
    aero_power_W: 0.1596762270045843
    damping_power_W: 0.0016857381910365399
    input_power_W: 0.1613721416721123
    rotation_amplitude_deg: 68.20306525961172
    alpha_midstroke_deg: 24.835508400194318
    flip_phase_deg: -17.026564046993585
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2723476573432992, 0.11405137556227288]
    - [0.2723476573432992, -0.11405137556227288]
    - [0.032304608425284036, 0.0]
    - [4.115111556305059e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.306216417537135e-05}
  stable: true
  collocation_multipliers:
  - [0.2723476573432992, 0.11405137556227288]
  - [0.2723476573432992, -0.11405137556227288]
  - [0.032304608425284036, 0.0]
  - [4.115111556305059e-11, 0.0]
  arclength: 13.95652180870914
  newton_iterations: 6
- parameter: 8.915979769854378
  frequency_hz: 8.91597976985
  initial_state: [0.8998744480460097, -1.136864061897924, 66.87415984531272, -5.774745224858033]
  metrics:
    stroke_amplitude_deg: 88.82060396635092
    mean_lift_N: 0.044212762867330224
    mean_lift_gf: 4.508447111636515
    mean_drag_N: 0.02455932696971199
    lift_to_drag: 1.8002432608131327
    lift_coefficient: 1.3375025950286112
    aero_power_W: 0.16167982008318482
    damping_power_W: 0.0016969489214774495
    input_power_W: 0.16337501499737045
    rotation_amplitude_deg: 68.21666224201631
    alpha_midstroke_deg: 24.803505113606846
    flip_phase_deg: -17.036635155407332
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.07705957062589737, 0.16309048984533064]
    - [0.07705957062589737, -0.16309048984533064]
    - [0.015355403694449309, 0.0]
    - [2.2966720141987184e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0736080372207589e-05}
  stable: true
  collocation_multipliers:
  - [0.07705957062589737, 0.16309048984533064]
  - [0.07705957062589737, -0.16309048984533064]
  - [0.015355403694449309, 0.0]
  - [2.2966720141987184e-10, 0.0]
  arclength: 14.143610391791963
  newton_iterations: 6
- parameter: 8.938666895309991
  frequency_hz: 8.93866689531
  initial_state: [0.8912579524184993, -1.136343358338641, 67.53224870575183, -6.338402785039445]
  metrics:
    stroke_amplitude_deg: 88.99703421419483
    mean_lift_N: 0.044605940594390464
    mean_lift_gf: 4.548540081923028
    mean_drag_N: 0.024754803837916103
    lift_to_drag: 1.8019104851911223
    lift_coefficient: 1.3372379641463468
    aero_power_W: 0.1637277410674581
    damping_power_W: 0.0017064356755865733
    input_power_W: 0.16544916822751693
    rotation_amplitude_deg: 68.23169923105335
    alpha_midstroke_deg: 24.78741117521887
    flip_phase_deg: -17.03059587626439
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.14774989994796406, 0.18148661475143085]
    - [0.14774989994796406, -0.18148661475143085]
    - [0.013735322701166624, 0.0]
    - [1.427093343803367e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.061081801049677e-05}
  stable: true
  collocation_multipliers:
  - [0.14774989994796406, 0.18148661475143085]
  - [0.14774989994796406, -0.18148661475143085]
  - [0.013735322701166624, 0.0]
  - [1.427093343803367e-10, 0.0]
  arclength: 14.330698974874787
  newton_iterations: 5
- parameter: 8.966149200595737
  frequency_hz: 8.9661492006
  initial_state: [0.8802225880903608, -1.1354239378055972, 68.31559814535618, -5.798559601757436]
  metrics:
    stroke_amplitude_deg: 89.20284262613025
    mean_lift_N: 0.04507540608596071
    mean_lift_gf: 4.596412239241811
    mean_drag_N: 0.024990652765985107
    lift_to_drag: 1.8036906241726127
    lift_coefficient: 1.3368506998917715
    aero_power_W: 0.1662577705754021
    damping_power_W: 0.0017199737727690656
    input_power_W: 0.16798970255714282
    rotation_amplitude_deg: 68.25540841827467
    alpha_midstroke_deg: 24.82174322744727
    flip_phase_deg: -17.0482660352402
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.12542570860131788, 0.1716262982866502]
    - [0.12542570860131788, -0.1716262982866502]
    - [0.003006517418198973, 0.0]
    - [7.537001884091655e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.118417849214952e-05}
  stable: true
  collocation_multipliers:
  - [0.12542570860131788, 0.1716262982866502]
  - [0.12542570860131788, -0.1716262982866502]
  - [0.003006517418198973, 0.0]
  - [7.537001884091655e-10, 0.0]
  arclength: 14.573914132882457
  newton_iterations: 5
- parameter: 8.983134549333547
  frequency_hz: 8.98313454933
  initial_state: [0.8732650620886446, -1.134989593136701, 68.7923646117797, -4.7359893714612875]
  metrics:
    stroke_amplitude_deg: 89.32856005916328
    mean_lift_N: 0.04536437009411248
    mean_lift_gf: 4.625878367649756
    mean_drag_N: 0.02513632837855741
    lift_to_drag: 1.8047333489170454
    lift_coefficient: 1.3365677568640137
    aero_power_W: 0.1678218019747934
    damping_power_W: 0.0017282026209163382
    input_power_W: 0.16956696288166223
    rotation_amplitude_deg: 68.26396793879731
    alpha_midstroke_deg: 24.782521431659834
    flip_phase_deg: -17.062003966969005
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.20929125976521176, 0.15544665519066586]
    - [0.20929125976521176, -0.15544665519066586]
    - [0.005064437826076275, 0.0]
    - [2.8875139289699133e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010000937484692903}
  stable: true
  collocation_multipliers:
  - [0.20929125976521176, 0.15544665519066586]
  - [0.20929125976521176, -0.15544665519066586]
  - [0.005064437826076275, 0.0]
  - [2.8875139289699133e-10, 0.0]
  arclength: 14.732003985587443
  newton_iterations: 4
- parameter: 9.00434824407397
  frequency_hz: 9.00434824407
  initial_state: [0.8640791172841443, -1.1345184238376615, 69.37857000692692, -2.246993434963495]
  metrics:
    stroke_amplitude_deg: 89.47975680736837
    mean_lift_N: 0.04572155430484942
    mean_lift_gf: 4.662301020720574
    mean_drag_N: 0.025320896589756052
    lift_to_drag: 1.8056846503352793
    lift_coefficient: 1.3362244088217963
    aero_power_W: 0.1698229934460787
    damping_power_W: 0.0017401725175643754
    input_power_W: 0.17156235188459673
    rotation_amplitude_deg: 68.28256063534188
    alpha_midstroke_deg: 24.78085513584739
    flip_phase_deg: -17.090395490712453
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.22128860553893692, 0.14169719534290004]
    - [0.22128860553893692, -0.14169719534290004]
    - [0.0026762451162892155, 0.0]
    - [5.508597484796791e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.7450914341575225e-06}
  stable: true
  collocation_multipliers:
  - [0.22128860553893692, 0.14169719534290004]
  - [0.22128860553893692, -0.14169719534290004]
  - [0.0026762451162892155, 0.0]
  - [5.508597484796791e-10, 0.0]
  arclength: 14.937520794103925
  newton_iterations: 5
- parameter: 9.034124680731441
  frequency_hz: 9.03412468073
  initial_state: [0.8514009546125653, -1.1345019697850929, 70.18636457134527, 1.554109416688339]
  metrics:
    stroke_amplitude_deg: 89.69116529303614
    mean_lift_N: 0.0462195161013123
    mean_lift_gf: 4.713078992450256
    mean_drag_N: 0.025569937394468365
    lift_to_drag: 1.807572517221381
    lift_coefficient: 1.3355694377042746
    aero_power_W: 0.17257900208141047
    damping_power_W: 0.0017559066871806895
    input_power_W: 0.1743326030914846
    rotation_amplitude_deg: 68.30411638351052
    alpha_midstroke_deg: 24.800256771047856
    flip_phase_deg: -17.13350731523801
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.24413108036088044, 0.11197049579246297]
    - [0.24413108036088044, -0.11197049579246297]
    - [0.00022280616073138153, 0.0]
    - [5.9310511001166325e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3225736699119198e-05}
  stable: true
  collocation_multipliers:
  - [0.24413108036088044, 0.11197049579246297]
  - [0.24413108036088044, -0.11197049579246297]
  - [0.00022280616073138153, 0.0]
  - [5.9310511001166325e-09, 0.0]
  arclength: 15.204692645175351
  newton_iterations: 6
- parameter: 9.048460378764265
  frequency_hz: 9.04846037876
  initial_state: [0.8453323628461412, -1.1347274605731992, 70.57232996878622, 3.3533524629544496]
  metrics:
    stroke_amplitude_deg: 89.7924375432409
    mean_lift_N: 0.046458116695543505
    mean_lift_gf: 4.737409481886629
    mean_drag_N: 0.02568625518464468
    lift_to_drag: 1.8086761328804484
    lift_coefficient: 1.3351967638555462
    aero_power_W: 0.17389056805307299
    damping_power_W: 0.001763259881558838
    input_power_W: 0.17565850488268214
    rotation_amplitude_deg: 68.31410014240099
    alpha_midstroke_deg: 24.796372457813586
    flip_phase_deg: -17.15672974153072
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.2559427390597437, 0.09208933110736647]
    - [0.2559427390597437, -0.09208933110736647]
    - [6.364313329687396e-06, 0.0]
    - [2.0415465695357758e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.66252297515713e-05}
  stable: true
  collocation_multipliers:
  - [0.2559427390597437, 0.09208933110736647]
  - [0.2559427390597437, -0.09208933110736647]
  - [6.364313329687396e-06, 0.0]
  - [2.0415465695357758e-07, 0.0]
  arclength: 15.338278570711065
  newton_iterations: 4
- parameter: 9.065215211090775
  frequency_hz: 9.06521521109
  initial_state: [0.8374663284167977, -1.1353490056829496, 71.03229517660925, 5.901592535821573]
  metrics:
    stroke_amplitude_deg: 89.90055435794461
    mean_lift_N: 0.04673346585536699
    mean_lift_gf: 4.765487282136814
    mean_drag_N: 0.025832219427734067
    lift_to_drag: 1.8091153950633008
    lift_coefficient: 1.3349333544389599
    aero_power_W: 0.17549973470276342
    damping_power_W: 0.0017738705454940396
    input_power_W: 0.17724527180106497
    rotation_amplitude_deg: 68.33445600373501
    alpha_midstroke_deg: 24.764329481984532
    flip_phase_deg: -17.18511259996595
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.14496644434691197, 0.1630534523089376]
    - [0.14496644434691197, -0.1630534523089376]
    - [2.1930970156998136e-06, 0.0]
    - [8.705353329393485e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015985445989378735}
  stable: true
  collocation_multipliers:
  - [0.14496644434691197, 0.1630534523089376]
  - [0.14496644434691197, -0.1630534523089376]
  - [2.1930970156998136e-06, 0.0]
  - [8.705353329393485e-07, 0.0]
  arclength: 15.511940273907491
  newton_iterations: 6
- parameter: 9.085541102300287
  frequency_hz: 9.0855411023
  initial_state: [0.8294973722468911, -1.1358984481571106, 71.5784091077086, 7.028836482669044]
  metrics:
    stroke_amplitude_deg: 90.05021055916623
    mean_lift_N: 0.047070347448566675
    mean_lift_gf: 4.79983964438077
    mean_drag_N: 0.025981261827849874
    lift_to_drag: 1.811703671686606
    lift_coefficient: 1.3341016308007128
    aero_power_W: 0.1772668618276006
    damping_power_W: 0.0017822299073589538
    input_power_W: 0.17907965791818586
    rotation_amplitude_deg: 68.34250884977924
    alpha_midstroke_deg: 24.76512364649995
    flip_phase_deg: -17.223591184280803
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.46285468969593635, 0.0]
    - [0.1880158026519277, 0.0]
    - [0.0014063405580711794, 0.0]
    - [7.525664037251767e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001706848426094133}
  stable: true
  collocation_multipliers:
  - [0.46285468969593635, 0.0]
  - [0.1880158026519277, 0.0]
  - [0.0014063405580711794, 0.0]
  - [7.525664037251767e-10, 0.0]
  arclength: 15.685601977103918
  newton_iterations: 5
- parameter: 9.107762233976402
  frequency_hz: 9.10776223398
  initial_state: [0.8185074327590334, -1.137353217895286, 72.2234570802246, 7.754951725554759]
  metrics:
    stroke_amplitude_deg: 90.18195361961762
    mean_lift_N: 0.04742962914315849
    mean_lift_gf: 4.836476181280916
    mean_drag_N: 0.02617665908874304
    lift_to_drag: 1.8119053689152809
    lift_coefficient: 1.333827455387385
    aero_power_W: 0.17941368590294335
    damping_power_W: 0.0017968588764712989
    input_power_W: 0.18118739691338537
    rotation_amplitude_deg: 68.36365336218225
    alpha_midstroke_deg: 24.786150779990837
    flip_phase_deg: -17.26143051593355
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2118679822386591, 0.12796783034219725]
    - [0.2118679822386591, -0.12796783034219725]
    - [0.0005482275673949978, 0.0]
    - [2.6170126366288213e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012775649092384146}
  stable: true
  collocation_multipliers:
  - [0.2118679822386591, 0.12796783034219725]
  - [0.2118679822386591, -0.12796783034219725]
  - [0.0005482275673949978, 0.0]
  - [2.6170126366288213e-09, 0.0]
  arclength: 15.911362191259274
  newton_iterations: 6
- parameter: 9.121042440675346
  frequency_hz: 9.12104244068
  initial_state: [0.8132347929102325, -1.137734042544799, 72.59027190696948, 7.412143377325547]
  metrics:
    stroke_amplitude_deg: 90.27817589441477
    mean_lift_N: 0.04764794705785122
    mean_lift_gf: 4.858738413000486
    mean_drag_N: 0.026271281831662996
    lift_to_drag: 1.813689463771211
    lift_coefficient: 1.3332213532214234
    aero_power_W: 0.18056201382943224
    damping_power_W: 0.001802391901275694
    input_power_W: 0.18238290228060638
    rotation_amplitude_deg: 68.37302577631291
    alpha_midstroke_deg: 24.778649522171317
    flip_phase_deg: -17.290060786185332
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.430168628306852, 0.0]
    - [0.18858325641352033, 0.0]
    - [0.005321709088400919, 0.0]
    - [2.0468516167458423e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010141603005085595}
  stable: true
  collocation_multipliers:
  - [0.430168628306852, 0.0]
  - [0.18858325641352033, 0.0]
  - [0.005321709088400919, 0.0]
  - [2.0468516167458423e-10, 0.0]
  arclength: 16.02424229833695
  newton_iterations: 5
- parameter: 9.129143244101229
  frequency_hz: 9.1291432441
  initial_state: [0.8095777994447785, -1.1381440110997518, 72.82512700129737, 6.755382442684668]
  metrics:
    stroke_amplitude_deg: 90.32885028264349
    mean_lift_N: 0.04777831564499235
    mean_lift_gf: 4.872032309197571
    mean_drag_N: 0.026334246582353463
    lift_to_drag: 1.8143034962317293
    lift_coefficient: 1.333000763705965
    aero_power_W: 0.18129501965753447
    damping_power_W: 0.0018065899510535614
    input_power_W: 0.1831246351908708
    rotation_amplitude_deg: 68.37762142939282
    alpha_midstroke_deg: 24.77247015487699
    flip_phase_deg: -17.304757952353995
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.6579665504546708, 0.0]
    - [0.15349219894415841, 0.0]
    - [0.007768796711818234, 0.0]
    - [1.1121937627755917e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012573721858211636}
  stable: true
  collocation_multipliers:
  - [0.6579665504546708, 0.0]
  - [0.15349219894415841, 0.0]
  - [0.007768796711818234, 0.0]
  - [1.1121937627755917e-10, 0.0]
  arclength: 16.097614367937442
  newton_iterations: 6
- parameter: 9.130559402630926
  frequency_hz: 9.13055940263
  initial_state: [0.8080143304514011, -1.138380696449298, 72.89235836638719, 6.165444651201651]
  metrics:
    stroke_amplitude_deg: 90.32707279675626
    mean_lift_N: 0.0477991200925452
    mean_lift_gf: 4.874153772444739
    mean_drag_N: 0.026361562586251438
    lift_to_drag: 1.8132127007324774
    lift_coefficient: 1.3332200237589564
    aero_power_W: 0.1815258616989493
    damping_power_W: 0.001809882206580696
    input_power_W: 0.18330382856840843
    rotation_amplitude_deg: 68.38945352773122
    alpha_midstroke_deg: 24.788238971010063
    flip_phase_deg: -17.305046178854774
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.15515873889132956, 0.1547762681398695]
    - [0.15515873889132956, -0.1547762681398695]
    - [0.0010959444355106136, 0.0]
    - [1.6620170305348533e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017411167770371887}
  stable: true
  collocation_multipliers:
  - [0.15515873889132956, 0.1547762681398695]
  - [0.15515873889132956, -0.1547762681398695]
  - [0.0010959444355106136, 0.0]
  - [1.6620170305348533e-09, 0.0]
  arclength: 16.134300402737686
  newton_iterations: 4
- parameter: 9.13607609155378
  frequency_hz: 9.13607609155
  initial_state: [0.805852204702589, -1.1385563241049226, 73.04453351369139, 5.646028948375796]
  metrics:
    stroke_amplitude_deg: 90.36486144539691
    mean_lift_N: 0.047888189591042574
    mean_lift_gf: 4.883236333614698
    mean_drag_N: 0.026398208060533036
    lift_to_drag: 1.8140697081116803
    lift_coefficient: 1.3329762143761261
    aero_power_W: 0.18198266851655504
    damping_power_W: 0.001811681689597236
    input_power_W: 0.18378874758617764
    rotation_amplitude_deg: 68.3852577735272
    alpha_midstroke_deg: 24.786507418238923
    flip_phase_deg: -17.31591067544093
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.1778325791816686, 0.1393205392581825]
    - [0.1778325791816686, -0.1393205392581825]
    - [0.0009925421915501986, 0.0]
    - [1.526108900618605e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.048402063900824e-05}
  stable: true
  collocation_multipliers:
  - [0.1778325791816686, 0.1393205392581825]
  - [0.1778325791816686, -0.1393205392581825]
  - [0.0009925421915501986, 0.0]
  - [1.526108900618605e-09, 0.0]
  arclength: 16.181992247978005
  newton_iterations: 3
- parameter: 9.14357117679027
  frequency_hz: 9.14357117679
  initial_state: [0.8029530884717354, -1.1387160285659743, 73.25105325753321, 5.08892394700015]
  metrics:
    stroke_amplitude_deg: 90.41886609322795
    mean_lift_N: 0.04801055601790542
    mean_lift_gf: 4.89571423655432
    mean_drag_N: 0.026448166738807795
    lift_to_drag: 1.8152697119630152
    lift_coefficient: 1.3325990338649512
    aero_power_W: 0.18261282540363116
    damping_power_W: 0.0018144284250752737
    input_power_W: 0.18445355956700438
    rotation_amplitude_deg: 68.38857714940131
    alpha_midstroke_deg: 24.786767487254846
    flip_phase_deg: -17.33250103967631
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.5683599808933744, 0.0]
    - [0.16246863479913976, 0.0]
    - [0.006300300954347006, 0.0]
    - [1.4712879117263597e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014261442478904782}
  stable: true
  collocation_multipliers:
  - [0.5683599808933744, 0.0]
  - [0.16246863479913976, 0.0]
  - [0.006300300954347006, 0.0]
  - [1.4712879117263597e-10, 0.0]
  arclength: 16.24399164679042
  newton_iterations: 4
- parameter: 9.150714587981385
  frequency_hz: 9.15071458798
  initial_state: [0.7990833305996652, -1.1389965392497334, 73.48033531103025, 3.6174773430760307]
  metrics:
    stroke_amplitude_deg: 90.45580583712567
    mean_lift_N: 0.04812322735746081
    mean_lift_gf: 4.907203515722577
    mean_drag_N: 0.026514234560761747
    lift_to_drag: 1.8149959127493756
    lift_coefficient: 1.332552728587808
    aero_power_W: 0.18332262500882285
    damping_power_W: 0.001819727795274565
    input_power_W: 0.18513865020714626
    rotation_amplitude_deg: 68.39661785349612
    alpha_midstroke_deg: 24.798841838420618
    flip_phase_deg: -17.34462993208399
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.26457445916770617, 0.038866610910365626]
    - [0.26457445916770617, -0.038866610910365626]
    - [0.00176395256320173, 0.0]
    - [6.728507111200038e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9999049074897306e-05}
  stable: true
  collocation_multipliers:
  - [0.26457445916770617, 0.038866610910365626]
  - [0.26457445916770617, -0.038866610910365626]
  - [0.00176395256320173, 0.0]
  - [6.728507111200038e-10, 0.0]
  arclength: 16.32459086524656
  newton_iterations: 7
- parameter: 9.157614300661573
  frequency_hz: 9.15761430066
  initial_state: [0.796664600976689, -1.1390678495129807, 73.6627964224663, 3.186567678677889]
  metrics:
    stroke_amplitude_deg: 90.50826113593682
    mean_lift_N: 0.048236292613197
    mean_lift_gf: 4.918732963162446
    mean_drag_N: 0.02655488105368744
    lift_to_drag: 1.8164755667959904
    lift_coefficient: 1.3321261500938884
    aero_power_W: 0.18387328703421216
    damping_power_W: 0.0018215904074089094
    input_power_W: 0.1857361072906052
    rotation_amplitude_deg: 68.39766374407108
    alpha_midstroke_deg: 24.77959105953143
    flip_phase_deg: -17.361187080139242
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.22257450864584577, 0.10898739182678344]
    - [0.22257450864584577, -0.10898739182678344]
    - [0.004302741163160788, 0.0]
    - [3.2122328402574394e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022198079622512347}
  stable: true
  collocation_multipliers:
  - [0.22257450864584577, 0.10898739182678344]
  - [0.22257450864584577, -0.10898739182678344]
  - [0.004302741163160788, 0.0]
  - [3.2122328402574394e-10, 0.0]
  arclength: 16.372950396320242
  newton_iterations: 5
- parameter: 9.16120021578445
  frequency_hz: 9.16120021578
  initial_state: [0.7939354721290706, -1.139217374790189, 73.8022189502868, 1.40702617976085]
  metrics:
    stroke_amplitude_deg: 90.51467241665806
    mean_lift_N: 0.04828970748078789
    mean_lift_gf: 4.924179763812096
    mean_drag_N: 0.026599393598867392
    lift_to_drag: 1.815443923610502
    lift_coefficient: 1.3323687209367248
    aero_power_W: 0.1842999574883986
    damping_power_W: 0.0018260615632432623
    input_power_W: 0.18610882858370748
    rotation_amplitude_deg: 68.40795365239732
    alpha_midstroke_deg: 24.787946421551524
    flip_phase_deg: -17.362726419568066
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.03164110208777804, 0.1442984097127014]
    - [0.03164110208777804, -0.1442984097127014]
    - [0.0008879144658739345, 0.0]
    - [4.330703356666253e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.236782620803404e-05}
  stable: true
  collocation_multipliers:
  - [0.03164110208777804, 0.1442984097127014]
  - [0.03164110208777804, -0.1442984097127014]
  - [0.0008879144658739345, 0.0]
  - [4.330703356666253e-09, 0.0]
  arclength: 16.43581778671603
  newton_iterations: 3
- parameter: 9.172569694614664
  frequency_hz: 9.17256969461
  initial_state: [0.7895022975602531, -1.1392686533122753, 74.11465773770549, 0.528287259388932]
  metrics:
    stroke_amplitude_deg: 90.59711974030473
    mean_lift_N: 0.04847464260974524
    mean_lift_gf: 4.943037898746793
    mean_drag_N: 0.026674754041665034
    lift_to_drag: 1.8172479691482644
    lift_coefficient: 1.3317305566680564
    aero_power_W: 0.1852538613328374
    damping_power_W: 0.0018302123954240948
    input_power_W: 0.18712040371771546
    rotation_amplitude_deg: 68.4105613757422
    alpha_midstroke_deg: 24.74781547025988
    flip_phase_deg: -17.390751455688836
    flip_duration: 0.133
    floquet_multipliers:
    - [0.3535329642758537, 0.0]
    - [0.21466621291696536, 0.0]
    - [0.0015696360103808877, 0.0]
    - [7.027381826365982e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001941530091436967}
  stable: true
  collocation_multipliers:
  - [0.3535329642758537, 0.0]
  - [0.21466621291696536, 0.0]
  - [0.0015696360103808877, 0.0]
  - [7.027381826365982e-10, 0.0]
  arclength: 16.517545394230552
  newton_iterations: 5
- parameter: 9.180419459363453
  frequency_hz: 9.18041945936
  initial_state: [0.7846027988290549, -1.1391699901154702, 74.38382841650885, -2.4740027070365413]
  metrics:
    stroke_amplitude_deg: 90.62416601256429
    mean_lift_N: 0.04859366713740306
    mean_lift_gf: 4.955175022806265
    mean_drag_N: 0.026754061687249538
    lift_to_drag: 1.8163099011079074
    lift_coefficient: 1.3319230969359257
    aero_power_W: 0.18606841211312442
    damping_power_W: 0.0018370368892648612
    input_power_W: 0.1878798894472941
    rotation_amplitude_deg: 68.41871349833833
    alpha_midstroke_deg: 24.77217199479277
    flip_phase_deg: -17.397990680803535
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.23678088101598577, 0.08939707238819285]
    - [0.23678088101598577, -0.08939707238819285]
    - [0.0036084315361970655, 0.0]
    - [3.44008863000649e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013604199560876212}
  stable: true
  collocation_multipliers:
  - [0.23678088101598577, 0.08939707238819285]
  - [0.23678088101598577, -0.08939707238819285]
  - [0.0036084315361970655, 0.0]
  - [3.44008863000649e-10, 0.0]
  arclength: 16.623791283999434
  newton_iterations: 4
- parameter: 9.194556402007866
  frequency_hz: 9.19455640201
  initial_state: [0.7779419496790678, -1.1388706362695538, 74.79682239631333, -4.770587845969188]
  metrics:
    stroke_amplitude_deg: 90.70694231657022
    mean_lift_N: 0.048817037528259985
    mean_lift_gf: 4.977952463711867
    mean_drag_N: 0.026862525961843048
    lift_to_drag: 1.8172914043006339
    lift_coefficient: 1.331500624997588
    aero_power_W: 0.18734221045593547
    damping_power_W: 0.0018445760916900192
    input_power_W: 0.18916829336817628
    rotation_amplitude_deg: 68.42916465378005
    alpha_midstroke_deg: 24.779113815824033
    flip_phase_deg: -17.42583416815126
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2422350909036228, 0.08349145213565727]
    - [0.2422350909036228, -0.08349145213565727]
    - [0.0025830536865595597, 0.0]
    - [4.3657995242568304e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.776046038121618e-05}
  stable: true
  collocation_multipliers:
  - [0.2422350909036228, 0.08349145213565727]
  - [0.2422350909036228, -0.08349145213565727]
  - [0.0025830536865595597, 0.0]
  - [4.3657995242568304e-10, 0.0]
  arclength: 16.761910940698982
  newton_iterations: 7
- parameter: 9.202412435998616
  frequency_hz: 9.202412436
  initial_state: [0.7740496293103472, -1.1385890534777594, 75.0267092768262, -5.984167690667041]
  metrics:
    stroke_amplitude_deg: 90.74981142016595
    mean_lift_N: 0.04893998718762701
    mean_lift_gf: 4.990489839815534
    mean_drag_N: 0.026925163375357185
    lift_to_drag: 1.817630092169414
    lift_coefficient: 1.331317291083368
    aero_power_W: 0.18806740794610577
    damping_power_W: 0.0018493041908458012
    input_power_W: 0.1898892760969419
    rotation_amplitude_deg: 68.43929355819525
    alpha_midstroke_deg: 24.775524288244736
    flip_phase_deg: -17.440699012922185
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2529144964666322, 0.05150417427878118]
    - [0.2529144964666322, -0.05150417427878118]
    - [0.002847924423904927, 0.0]
    - [4.0849617636151236e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014448440993407614}
  stable: true
  collocation_multipliers:
  - [0.2529144964666322, 0.05150417427878118]
  - [0.2529144964666322, -0.05150417427878118]
  - [0.002847924423904927, 0.0]
  - [4.0849617636151236e-10, 0.0]
  arclength: 16.84478273471871
  newton_iterations: 4
- parameter: 9.20846929419339
  frequency_hz: 9.20846929419
  initial_state: [0.7714101268196218, -1.1384149403635844, 75.1934872691, -6.558272925757832]
  metrics:
    stroke_amplitude_deg: 90.78788910244299
    mean_lift_N: 0.049036108360739655
    mean_lift_gf: 5.000291471678876
    mean_drag_N: 0.026967182817408505
    lift_to_drag: 1.8183622921518034
    lift_coefficient: 1.3310606410654544
    aero_power_W: 0.18858466455890427
    damping_power_W: 0.001851804700281594
    input_power_W: 0.19042993292088872
    rotation_amplitude_deg: 68.44035066070518
    alpha_midstroke_deg: 24.778947953251
    flip_phase_deg: -17.45375909561541
    flip_duration: 0.133
    floquet_multipliers:
    - [0.3420044061866615, 0.0]
    - [0.21190351283863013, 0.0]
    - [0.0037943305980315716, 0.0]
    - [2.7082400850099346e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4324111744848806e-05}
  stable: true
  collocation_multipliers:
  - [0.3420044061866615, 0.0]
  - [0.21190351283863013, 0.0]
  - [0.0037943305980315716, 0.0]
  - [2.7082400850099346e-10, 0.0]
  arclength: 16.898649400831534
  newton_iterations: 4
- parameter: 9.21394851633903
  frequency_hz: 9.21394851634
  initial_state: [0.769560623956523, -1.1384291932615955, 75.3323926183519, -6.544414006492458]
  metrics:
    stroke_amplitude_deg: 90.83189296971211
    mean_lift_N: 0.04912574698222237
    mean_lift_gf: 5.0094320672423684
    mean_drag_N: 0.026996739397212373
    lift_to_drag: 1.8196918620214926
    lift_coefficient: 1.330618157360482
    aero_power_W: 0.18901455617225238
    damping_power_W: 0.0018531599102804713
    input_power_W: 0.19090457331012525
    rotation_amplitude_deg: 68.43877321319705
    alpha_midstroke_deg: 24.787775252099774
    flip_phase_deg: -17.47044507162908
    flip_duration: 0.133
    floquet_multipliers:
    - [0.0029677022334646218, 0.13517100671056467]
    - [0.0029677022334646218, -0.13517100671056467]
    - [0.005724438237246518, 0.0]
    - [7.700557998313183e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019306623698599207}
  stable: true
  collocation_multipliers:
  - [0.0029677022334646218, 0.13517100671056467]
  - [0.0029677022334646218, -0.13517100671056467]
  - [0.005724438237246518, 0.0]
  - [7.700557998313183e-10, 0.0]
  arclength: 16.93366273380487
  newton_iterations: 5
- parameter: 9.22140095324328
  frequency_hz: 9.22140095324
  initial_state: [0.7655291413300174, -1.1379383883463505, 75.54907916013504, -7.6244311357806565]
  metrics:
    stroke_amplitude_deg: 90.86506523705314
    mean_lift_N: 0.049239543838118155
    mean_lift_gf: 5.021036117136653
    mean_drag_N: 0.027060187556878224
    lift_to_drag: 1.819630545228883
    lift_coefficient: 1.330573577149253
    aero_power_W: 0.18971624549240124
    damping_power_W: 0.001858031765514674
    input_power_W: 0.19159019938747623
    rotation_amplitude_deg: 68.44764257920804
    alpha_midstroke_deg: 24.75286432456703
    flip_phase_deg: -17.481042792182922
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.123290482815715, 0.1560371001495074]
    - [0.123290482815715, -0.1560371001495074]
    - [0.0008331326527193931, 0.0]
    - [2.433234964019419e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.310513591628246e-05}
  stable: true
  collocation_multipliers:
  - [0.123290482815715, 0.1560371001495074]
  - [0.123290482815715, -0.1560371001495074]
  - [0.0008331326527193931, 0.0]
  - [2.433234964019419e-09, 0.0]
  arclength: 16.979180066670207
  newton_iterations: 6
- parameter: 9.224415776601518
  frequency_hz: 9.2244157766
  initial_state: [0.7633331360721802, -1.1375928119003391, 75.6457412073105, -8.072888535551627]
  metrics:
    stroke_amplitude_deg: 90.87111439143894
    mean_lift_N: 0.04928338361317346
    mean_lift_gf: 5.025506530076373
    mean_drag_N: 0.027094662432940737
    lift_to_drag: 1.8189332948934052
    lift_coefficient: 1.3307106741437813
    aero_power_W: 0.19005264536117566
    damping_power_W: 0.0018613105273051793
    input_power_W: 0.19189152398824827
    rotation_amplitude_deg: 68.4546988549275
    alpha_midstroke_deg: 24.779350842357832
    flip_phase_deg: -17.48314292791193
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.20119089166944565, 0.122005831838321]
    - [0.20119089166944565, -0.122005831838321]
    - [0.0044432014325481205, 0.0]
    - [3.251918132131573e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011689885913850328}
  stable: true
  collocation_multipliers:
  - [0.20119089166944565, 0.122005831838321]
  - [0.20119089166944565, -0.122005831838321]
  - [0.0044432014325481205, 0.0]
  - [3.251918132131573e-10, 0.0]
  arclength: 17.024697399535544
  newton_iterations: 4
- parameter: 9.23084839098035
  frequency_hz: 9.23084839098
  initial_state: [0.7604916582330645, -1.1373211842661364, 75.81493993611095, -8.27835342589238]
  metrics:
    stroke_amplitude_deg: 90.90952060195333
    mean_lift_N: 0.04938442804492982
    mean_lift_gf: 5.035810194605682
    mean_drag_N: 0.027138292568630266
    lift_to_drag: 1.819732318090429
    lift_coefficient: 1.3304563420472215
    aero_power_W: 0.190598894431009
    damping_power_W: 0.0018640202927144936
    input_power_W: 0.19246020848327428
    rotation_amplitude_deg: 68.45546041256193
    alpha_midstroke_deg: 24.79327453472857
    flip_phase_deg: -17.49648072251936
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5425341278595174, 0.0]
    - [0.1610962068570246, 0.0]
    - [0.006926840113147811, 0.0]
    - [1.1067333778639661e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4061298543436408e-05}
  stable: true
  collocation_multipliers:
  - [0.5425341278595174, 0.0]
  - [0.1610962068570246, 0.0]
  - [0.006926840113147811, 0.0]
  - [1.1067333778639661e-10, 0.0]
  arclength: 17.08386993226048
  newton_iterations: 4
- parameter: 9.23809050000329
  frequency_hz: 9.2380905
  initial_state: [0.75665107018123, -1.1368690469687448, 76.0133118732733, -8.352629233374422]
  metrics:
    stroke_amplitude_deg: 90.94440966468427
    mean_lift_N: 0.049495398009095665
    mean_lift_gf: 5.047125981767032
    mean_drag_N: 0.02719807700068829
    lift_to_drag: 1.819812408349425
    lift_coefficient: 1.3303347964918166
    aero_power_W: 0.19127425817835814
    damping_power_W: 0.0018686078144193726
    input_power_W: 0.1931269351483301
    rotation_amplitude_deg: 68.46083094162778
    alpha_midstroke_deg: 24.78957399744658
    flip_phase_deg: -17.509259126057852
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2206512556932615, 0.1021787163914687]
    - [0.2206512556932615, -0.1021787163914687]
    - [0.005649838812675369, 0.0]
    - [2.2358036642932781e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.248898288152111e-05}
  stable: true
  collocation_multipliers:
  - [0.2206512556932615, 0.1021787163914687]
  - [0.2206512556932615, -0.1021787163914687]
  - [0.005649838812675369, 0.0]
  - [2.2358036642932781e-10, 0.0]
  arclength: 17.1607942248029
  newton_iterations: 4
- parameter: 9.248502364115799
  frequency_hz: 9.24850236412
  initial_state: [0.7517624147548152, -1.1363803514268183, 76.28231462483512, -8.048285086749253]
  metrics:
    stroke_amplitude_deg: 91.00248724609649
    mean_lift_N: 0.04965697903271227
    mean_lift_gf: 5.063602660716174
    mean_drag_N: 0.027272910329149212
    lift_to_drag: 1.8207436769092817
    lift_coefficient: 1.3299751222922214
    aero_power_W: 0.1921889483023828
    damping_power_W: 0.0018739260448594878
    input_power_W: 0.19405640471197846
    rotation_amplitude_deg: 68.47345456483012
    alpha_midstroke_deg: 24.74393920750163
    flip_phase_deg: -17.530257981268473
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.01997308118974204, 0.13947062960078424]
    - [0.01997308118974204, -0.13947062960078424]
    - [0.003527743653259089, 0.0]
    - [1.1219911128745487e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.333894221856591e-05}
  stable: true
  collocation_multipliers:
  - [0.01997308118974204, 0.13947062960078424]
  - [0.01997308118974204, -0.13947062960078424]
  - [0.003527743653259089, 0.0]
  - [1.1219911128745487e-09, 0.0]
  arclength: 17.260795805108042
  newton_iterations: 5
- parameter: 9.2666410690962
  frequency_hz: 9.2666410691
  initial_state: [0.7423445802191817, -1.135396555992832, 76.73857750691299, -5.976832445150706]
  metrics:
    stroke_amplitude_deg: 91.0873569866085
    mean_lift_N: 0.04993204768101686
    mean_lift_gf: 5.0916518567519855
    mean_drag_N: 0.027415019881036312
    lift_to_drag: 1.8213391016198448
    lift_coefficient: 1.3296307896859147
    aero_power_W: 0.19382732049966195
    damping_power_W: 0.0018842797182938758
    input_power_W: 0.19569298808205432
    rotation_amplitude_deg: 68.48171391297353
    alpha_midstroke_deg: 24.736098787596003
    flip_phase_deg: -17.560702470234837
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21203227343458209, 0.10755229512720976]
    - [0.21203227343458209, -0.10755229512720976]
    - [0.007631072147439791, 0.0]
    - [1.717473874753628e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.510885435353369e-05}
  stable: true
  collocation_multipliers:
  - [0.21203227343458209, 0.10755229512720976]
  - [0.21203227343458209, -0.10755229512720976]
  - [0.007631072147439791, 0.0]
  - [1.717473874753628e-10, 0.0]
  arclength: 17.390797859504726
  newton_iterations: 6
- parameter: 9.279743173095309
  frequency_hz: 9.2797431731
  initial_state: [0.7358725794701241, -1.1350039573973403, 77.05914499386314, -4.0405946501057635]
  metrics:
    stroke_amplitude_deg: 91.15418675894826
    mean_lift_N: 0.05013219765703408
    mean_lift_gf: 5.112061474309177
    mean_drag_N: 0.027510932622581634
    lift_to_drag: 1.8222645645929274
    lift_coefficient: 1.3292423182505642
    aero_power_W: 0.19497902146234763
    damping_power_W: 0.0018910683212069637
    input_power_W: 0.19686323835250003
    rotation_amplitude_deg: 68.49212385576013
    alpha_midstroke_deg: 24.78941249970215
    flip_phase_deg: -17.58628401185006
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.23801938662389072, 0.06547556263202496]
    - [0.23801938662389072, -0.06547556263202496]
    - [0.013244581294285426, 0.0]
    - [9.345038921552291e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4802998832647787e-05}
  stable: true
  collocation_multipliers:
  - [0.23801938662389072, 0.06547556263202496]
  - [0.23801938662389072, -0.06547556263202496]
  - [0.013244581294285426, 0.0]
  - [9.345038921552291e-11, 0.0]
  arclength: 17.52079991390141
  newton_iterations: 5
- parameter: 9.297887239478682
  frequency_hz: 9.29788723948
  initial_state: [0.7269854534760255, -1.1347555839295487, 77.49428009178916, -0.9188177928369098]
  metrics:
    stroke_amplitude_deg: 91.24618648316674
    mean_lift_N: 0.05040793308127917
    mean_lift_gf: 5.140178662568683
    mean_drag_N: 0.0276411802074662
    lift_to_drag: 1.8236534295183031
    lift_coefficient: 1.3286587925171263
    aero_power_W: 0.1965651267233779
    damping_power_W: 0.0019005178928536183
    input_power_W: 0.19847165687616802
    rotation_amplitude_deg: 68.51095929735294
    alpha_midstroke_deg: 24.7312768577345
    flip_phase_deg: -17.622098090652575
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.09501714757414867, 0.15439586829219154]
    - [0.09501714757414867, -0.15439586829219154]
    - [8.045864124653252e-06, 0.0]
    - [2.842490625129554e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.029278855803671e-05}
  stable: true
  collocation_multipliers:
  - [0.09501714757414867, 0.15439586829219154]
  - [0.09501714757414867, -0.15439586829219154]
  - [8.045864124653252e-06, 0.0]
  - [2.842490625129554e-07, 0.0]
  arclength: 17.6898025846171
  newton_iterations: 5
- parameter: 9.319780341070029
  frequency_hz: 9.31978034107
  initial_state: [0.7149325011923575, -1.1351235102761184, 78.00751159818026, 4.687223088021611]
  metrics:
    stroke_amplitude_deg: 91.33077464686451
    mean_lift_N: 0.05072917333377703
    mean_lift_gf: 5.172936051942002
    mean_drag_N: 0.02781404634161469
    lift_to_drag: 1.8238688722495329
    lift_coefficient: 1.3283873181714407
    aero_power_W: 0.19854251375080778
    damping_power_W: 0.001913801493256502
    input_power_W: 0.2004239896965132
    rotation_amplitude_deg: 68.52582839876473
    alpha_midstroke_deg: 24.75458993522053
    flip_phase_deg: -17.654890706872024
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.08599932033851501, 0.1491483878683927]
    - [0.08599932033851501, -0.1491483878683927]
    - [-6.057604766890668e-05, 0.0]
    - [-3.9308965813689347e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001612858201257538}
  stable: true
  collocation_multipliers:
  - [0.08599932033851501, 0.1491483878683927]
  - [0.08599932033851501, -0.1491483878683927]
  - [-6.057604766890668e-05, 0.0]
  - [-3.9308965813689347e-08, 0.0]
  arclength: 17.9095060565475
  newton_iterations: 6
- parameter: 9.343496387758044
  frequency_hz: 9.34349638776
  initial_state: [0.7033492369346235, -1.1359968921456858, 78.58262036547944, 7.97777231191654]
  metrics:
    stroke_amplitude_deg: 91.44815517642142
    mean_lift_N: 0.05108474137073044
    mean_lift_gf: 5.2091939011518145
    mean_drag_N: 0.027975989224422765
    lift_to_drag: 1.8260209124663933
    lift_coefficient: 1.327501525185504
    aero_power_W: 0.20055505916168084
    damping_power_W: 0.001924905542370869
    input_power_W: 0.20249911833776263
    rotation_amplitude_deg: 68.53504717567543
    alpha_midstroke_deg: 24.740330514599826
    flip_phase_deg: -17.704663151167626
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.10354173155494192, 0.15197257015980128]
    - [0.10354173155494192, -0.15197257015980128]
    - [0.00019655486578631638, 0.0]
    - [1.0828900799091275e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.458625730394255e-05}
  stable: true
  collocation_multipliers:
  - [0.10354173155494192, 0.15197257015980128]
  - [0.10354173155494192, -0.15197257015980128]
  - [0.00019655486578631638, 0.0]
  - [1.0828900799091275e-08, 0.0]
  arclength: 18.129209528477897
  newton_iterations: 5
- parameter: 9.357298323488287
  frequency_hz: 9.35729832349
  initial_state: [0.6959732755273136, -1.13693628225872, 78.9232383838807, 9.657018481876177]
  metrics:
    stroke_amplitude_deg: 91.50193579318928
    mean_lift_N: 0.05128518269823845
    mean_lift_gf: 5.229633228292888
    mean_drag_N: 0.02807719879092299
    lift_to_drag: 1.8265776112543788
    lift_coefficient: 1.3272201389418765
    aero_power_W: 0.20175690704158403
    damping_power_W: 0.001932511009305471
    input_power_W: 0.2037030365825242
    rotation_amplitude_deg: 68.54453248502762
    alpha_midstroke_deg: 24.777433271231494
    flip_phase_deg: -17.72731816527144
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1068666327486906, 0.15309615085771205]
    - [0.1068666327486906, -0.15309615085771205]
    - [0.0007917327478501031, 0.0]
    - [2.5631838136419026e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.685482878987109e-05}
  stable: true
  collocation_multipliers:
  - [0.1068666327486906, 0.15309615085771205]
  - [0.1068666327486906, -0.15309615085771205]
  - [0.0007917327478501031, 0.0]
  - [2.5631838136419026e-09, 0.0]
  arclength: 18.272016785232655
  newton_iterations: 5
- parameter: 9.37450262550722
  frequency_hz: 9.37450262551
  initial_state: [0.6861809037458054, -1.1384177678521872, 79.37514450209389, 9.946928176454339]
  metrics:
    stroke_amplitude_deg: 91.55779462213533
    mean_lift_N: 0.051529395130296446
    mean_lift_gf: 5.254535965930919
    mean_drag_N: 0.028210534951026316
    lift_to_drag: 1.826601133929287
    lift_coefficient: 1.3270292615744343
    aero_power_W: 0.20328954629708923
    damping_power_W: 0.00194319569129771
    input_power_W: 0.20520755292665094
    rotation_amplitude_deg: 68.56281942696182
    alpha_midstroke_deg: 24.726445449636238
    flip_phase_deg: -17.75203663845027
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.6185423131213169, 0.0]
    - [0.14187040542324506, 0.0]
    - [0.0187574956572008, 0.0]
    - [4.339233823954724e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012274919405625085}
  stable: true
  collocation_multipliers:
  - [0.6185423131213169, 0.0]
  - [0.14187040542324506, 0.0]
  - [0.0187574956572008, 0.0]
  - [4.339233823954724e-11, 0.0]
  arclength: 18.45766621901384
  newton_iterations: 5
- parameter: 9.380286013224207
  frequency_hz: 9.38028601322
  initial_state: [0.6840920275084336, -1.1384645807118603, 79.51549311374099, 9.908700238945684]
  metrics:
    stroke_amplitude_deg: 91.59869959298888
    mean_lift_N: 0.05162082554377974
    mean_lift_gf: 5.263859273429738
    mean_drag_N: 0.02823817119891555
    lift_to_drag: 1.8280512990785385
    lift_coefficient: 1.3265595161523713
    aero_power_W: 0.20371807498010236
    damping_power_W: 0.001944297132380484
    input_power_W: 0.20569412292157585
    rotation_amplitude_deg: 68.56397686203732
    alpha_midstroke_deg: 24.73907602291573
    flip_phase_deg: -17.769526905662993
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2761882178324758, 0.0]
    - [0.2277984560229662, 0.0]
    - [0.005761968036963932, 0.0]
    - [1.9578029700798858e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015435934017965402}
  stable: true
  collocation_multipliers:
  - [0.2761882178324758, 0.0]
  - [0.2277984560229662, 0.0]
  - [0.005761968036963932, 0.0]
  - [1.9578029700798858e-10, 0.0]
  arclength: 18.487834252003285
  newton_iterations: 5
- parameter: 9.381907242464003
  frequency_hz: 9.38190724246
  initial_state: [0.68232517707595, -1.1389242503496675, 79.57104526621029, 9.41312537102425]
  metrics:
    stroke_amplitude_deg: 91.58693503079397
    mean_lift_N: 0.05163626807772272
    mean_lift_gf: 5.26543397365285
    mean_drag_N: 0.028261110432085557
    lift_to_drag: 1.82711391336905
    lift_coefficient: 1.3268385996166807
    aero_power_W: 0.20391367303737107
    damping_power_W: 0.0019468757772311959
    input_power_W: 0.20584190294042254
    rotation_amplitude_deg: 68.56748453990605
    alpha_midstroke_deg: 24.773592050230008
    flip_phase_deg: -17.76478544687108
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2953117507098306, 0.0]
    - [0.21044149484410143, 0.0]
    - [0.011755624871012926, 0.0]
    - [9.806237313162908e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.058347165164987e-05}
  stable: true
  collocation_multipliers:
  - [0.2953117507098306, 0.0]
  - [0.21044149484410143, 0.0]
  - [0.011755624871012926, 0.0]
  - [9.806237313162908e-11, 0.0]
  arclength: 18.527052694889562
  newton_iterations: 3
- parameter: 9.38767094538354
  frequency_hz: 9.38767094538
  initial_state: [0.679615434753825, -1.1391649307431724, 79.72170949325724, 9.035682781050046]
  metrics:
    stroke_amplitude_deg: 91.61646655370463
    mean_lift_N: 0.05172228376732434
    mean_lift_gf: 5.274205132978574
    mean_drag_N: 0.028297334927077804
    lift_to_drag: 1.827814665254258
    lift_coefficient: 1.3265617510414647
    aero_power_W: 0.20438119173069957
    damping_power_W: 0.0019491097428687007
    input_power_W: 0.20633679735368093
    rotation_amplitude_deg: 68.56622457652081
    alpha_midstroke_deg: 24.768598649788355
    flip_phase_deg: -17.777865358566135
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.5382639815044105, 0.0]
    - [0.14969577043841756, 0.0]
    - [0.013613904856421012, 0.0]
    - [6.539210032947983e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1481927586211724e-05}
  stable: true
  collocation_multipliers:
  - [0.5382639815044105, 0.0]
  - [0.14969577043841756, 0.0]
  - [0.013613904856421012, 0.0]
  - [6.539210032947983e-11, 0.0]
  arclength: 18.57803667064172
  newton_iterations: 4
- parameter: 9.389173519578447
  frequency_hz: 9.38917351958
  initial_state: [0.6780873633380822, -1.1394684915901454, 79.77579532349641, 8.390787925213365]
  metrics:
    stroke_amplitude_deg: 91.60932802951713
    mean_lift_N: 0.05173849560436153
    mean_lift_gf: 5.2758582802854725
    mean_drag_N: 0.028318767762775837
    lift_to_drag: 1.8270037749442691
    lift_coefficient: 1.3267596106965507
    aero_power_W: 0.20456627678012568
    damping_power_W: 0.0019516614294200242
    input_power_W: 0.20647799120183594
    rotation_amplitude_deg: 68.57856546792304
    alpha_midstroke_deg: 24.77997764179238
    flip_phase_deg: -17.775785631361668
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.18050697978944819, 0.12662719317904592]
    - [0.18050697978944819, -0.12662719317904592]
    - [0.0017677859925511515, 0.0]
    - [8.245392582660161e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019346859913372776}
  stable: true
  collocation_multipliers:
  - [0.18050697978944819, 0.12662719317904592]
  - [0.18050697978944819, -0.12662719317904592]
  - [0.0017677859925511515, 0.0]
  - [8.245392582660161e-10, 0.0]
  arclength: 18.611176254880622
  newton_iterations: 4
- parameter: 9.394458624561311
  frequency_hz: 9.39445862456
  initial_state: [0.6759517644865245, -1.1395898845416716, 79.90707145904751, 8.093257790637532]
  metrics:
    stroke_amplitude_deg: 91.64092368475049
    mean_lift_N: 0.05181883615909434
    mean_lift_gf: 5.284050736907542
    mean_drag_N: 0.02834573888911382
    lift_to_drag: 1.8280996788196395
    lift_coefficient: 1.3264100193772805
    aero_power_W: 0.2049612920541138
    damping_power_W: 0.0019527982145410804
    input_power_W: 0.20691903110870621
    rotation_amplitude_deg: 68.57345617516125
    alpha_midstroke_deg: 24.755038937395934
    flip_phase_deg: -17.789367680814895
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.49542116248361234, 0.0]
    - [0.1543098997985939, 0.0]
    - [0.013715185512659071, 0.0]
    - [6.732360118893522e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3878132547178458e-05}
  stable: true
  collocation_multipliers:
  - [0.49542116248361234, 0.0]
  - [0.1543098997985939, 0.0]
  - [0.013715185512659071, 0.0]
  - [6.732360118893522e-11, 0.0]
  arclength: 18.654257714391196
  newton_iterations: 4
- parameter: 9.40059048687201
  frequency_hz: 9.40059048687
  initial_state: [0.6728566242577988, -1.1398790249555433, 80.0728714678881, 7.225991742128101]
  metrics:
    stroke_amplitude_deg: 91.66733347223341
    mean_lift_N: 0.05190807018141161
    mean_lift_gf: 5.293150074838157
    mean_drag_N: 0.02838600074253973
    lift_to_drag: 1.8286503495936755
    lift_coefficient: 1.3261968422120551
    aero_power_W: 0.20546762938804863
    damping_power_W: 0.001955543607758432
    input_power_W: 0.2074430513685695
    rotation_amplitude_deg: 68.57451896853097
    alpha_midstroke_deg: 24.771119978043256
    flip_phase_deg: -17.801019886560518
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.4144478666731958, 0.0]
    - [0.16795012804281884, 0.0]
    - [0.013378773887803065, 0.0]
    - [7.23915297253453e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.582568628492496e-05}
  stable: true
  collocation_multipliers:
  - [0.4144478666731958, 0.0]
  - [0.16795012804281884, 0.0]
  - [0.013378773887803065, 0.0]
  - [7.23915297253453e-11, 0.0]
  arclength: 18.710263611754943
  newton_iterations: 4
- parameter: 9.402539100642652
  frequency_hz: 9.40253910064
  initial_state: [0.6711442765157124, -1.1401151533776104, 80.14068070224813, 6.266826722824646]
  metrics:
    stroke_amplitude_deg: 91.66271966063618
    mean_lift_N: 0.05193059975634015
    mean_lift_gf: 5.29544745212077
    mean_drag_N: 0.028409202524008102
    lift_to_drag: 1.8279499296910762
    lift_coefficient: 1.3263560899711977
    aero_power_W: 0.20568297987116713
    damping_power_W: 0.00195810031854293
    input_power_W: 0.20762041812108234
    rotation_amplitude_deg: 68.58132581294862
    alpha_midstroke_deg: 24.72686083228699
    flip_phase_deg: -17.8003307302641
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2414919525213885, 0.048261742483814644]
    - [0.2414919525213885, -0.048261742483814644]
    - [0.0044231112902869, 0.0]
    - [2.587816786627041e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.951848096012748e-05}
  stable: true
  collocation_multipliers:
  - [0.2414919525213885, 0.048261742483814644]
  - [0.2414919525213885, -0.048261742483814644]
  - [0.0044231112902869, 0.0]
  - [2.587816786627041e-10, 0.0]
  arclength: 18.74666744504138
  newton_iterations: 3
- parameter: 9.407718216351624
  frequency_hz: 9.40771821635
  initial_state: [0.6687328480379788, -1.140276878674221, 80.27651672075588, 5.472372398713441]
  metrics:
    stroke_amplitude_deg: 91.68697784680205
    mean_lift_N: 0.052006395866623915
    mean_lift_gf: 5.303176504374472
    mean_drag_N: 0.028439770049138717
    lift_to_drag: 1.8286503644989527
    lift_coefficient: 1.3261278973192525
    aero_power_W: 0.20608854556989245
    damping_power_W: 0.001959870103168377
    input_power_W: 0.20805260493741917
    rotation_amplitude_deg: 68.58241466869481
    alpha_midstroke_deg: 24.725394970395957
    flip_phase_deg: -17.81084704124752
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3390716523526738, 0.0]
    - [0.1898919334615205, 0.0]
    - [0.009024551261244787, 0.0]
    - [1.2064461854871608e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.013560156867398e-05}
  stable: true
  collocation_multipliers:
  - [0.3390716523526738, 0.0]
  - [0.1898919334615205, 0.0]
  - [0.009024551261244787, 0.0]
  - [1.2064461854871608e-10, 0.0]
  arclength: 18.793992428313743
  newton_iterations: 4
- parameter: 9.413804524237458
  frequency_hz: 9.41380452424
  initial_state: [0.665542680031056, -1.1404785910223134, 80.4454481745515, 4.1820113887800465]
  metrics:
    stroke_amplitude_deg: 91.71060503305463
    mean_lift_N: 0.05209350853047368
    mean_lift_gf: 5.312059523942803
    mean_drag_N: 0.02848075155740369
    lift_to_drag: 1.8290777343244566
    lift_coefficient: 1.3259486649259744
    aero_power_W: 0.20659496874213232
    damping_power_W: 0.001962783621027995
    input_power_W: 0.2085711814165766
    rotation_amplitude_deg: 68.58207038597286
    alpha_midstroke_deg: 24.747545129701088
    flip_phase_deg: -17.82161348588922
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2377422618751579, 0.050396501829041124]
    - [0.2377422618751579, -0.050396501829041124]
    - [0.006533052771561814, 0.0]
    - [1.8195888572449713e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.438594884048885e-05}
  stable: true
  collocation_multipliers:
  - [0.2377422618751579, 0.050396501829041124]
  - [0.2377422618751579, -0.050396501829041124]
  - [0.006533052771561814, 0.0]
  - [1.8195888572449713e-10, 0.0]
  arclength: 18.85551490656782
  newton_iterations: 4
- parameter: 9.420818512116323
  frequency_hz: 9.42081851212
  initial_state: [0.6615542847406294, -1.1406613060514634, 80.64593624074814, 2.243048473413591]
  metrics:
    stroke_amplitude_deg: 91.73144161082892
    mean_lift_N: 0.05219071349991841
    mean_lift_gf: 5.321971672275284
    mean_drag_N: 0.02853210427145872
    lift_to_drag: 1.8291925826209008
    lift_coefficient: 1.3258429786738841
    aero_power_W: 0.20719857507650147
    damping_power_W: 0.001966902482107206
    input_power_W: 0.20916877159869537
    rotation_amplitude_deg: 68.58998665503613
    alpha_midstroke_deg: 24.747174296073393
    flip_phase_deg: -17.832503269961293
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1927239735184086, 0.11668979241831855]
    - [0.1927239735184086, -0.11668979241831855]
    - [0.0018081857358619156, 0.0]
    - [7.329605569381177e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.574824033972114e-05}
  stable: true
  collocation_multipliers:
  - [0.1927239735184086, 0.11668979241831855]
  - [0.1927239735184086, -0.11668979241831855]
  - [0.0018081857358619156, 0.0]
  - [7.329605569381177e-10, 0.0]
  arclength: 18.935494128298117
  newton_iterations: 4
- parameter: 9.430131971948907
  frequency_hz: 9.43013197195
  initial_state: [0.6563965743247607, -1.140739772468022, 80.90955296049562, -0.25412626283947215]
  metrics:
    stroke_amplitude_deg: 91.76226196931222
    mean_lift_N: 0.0523207030302096
    mean_lift_gf: 5.335226915430815
    mean_drag_N: 0.02859797835438762
    lift_to_drag: 1.829524534281716
    lift_coefficient: 1.3256301706718163
    aero_power_W: 0.2079909861566771
    damping_power_W: 0.0019720568796268902
    input_power_W: 0.20996140948088704
    rotation_amplitude_deg: 68.59847032138295
    alpha_midstroke_deg: 24.76847313167353
    flip_phase_deg: -17.84793107667285
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.23794442481930406, 0.051796990015799765]
    - [0.23794442481930406, -0.051796990015799765]
    - [0.007792315168131432, 0.0]
    - [1.3271557852893286e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.780265054390084e-06}
  stable: true
  collocation_multipliers:
  - [0.23794442481930406, 0.051796990015799765]
  - [0.23794442481930406, -0.051796990015799765]
  - [0.007792315168131432, 0.0]
  - [1.3271557852893286e-10, 0.0]
  arclength: 19.039467116547502
  newton_iterations: 3
- parameter: 9.44315427470719
  frequency_hz: 9.44315427471
  initial_state: [0.6493737335764892, -1.1405830058672741, 81.2691111725963, -3.5884758063534052]
  metrics:
    stroke_amplitude_deg: 91.80675503782406
    mean_lift_N: 0.05250258736771188
    mean_lift_gf: 5.353773956214597
    mean_drag_N: 0.028685837740492628
    lift_to_drag: 1.8302616030488026
    lift_coefficient: 1.3252866801718153
    aero_power_W: 0.2090673202073034
    damping_power_W: 0.0019784714678026403
    input_power_W: 0.2110566836704668
    rotation_amplitude_deg: 68.6054816269853
    alpha_midstroke_deg: 24.722637362519773
    flip_phase_deg: -17.870129709378688
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18054770900934194, 0.12069536041489075]
    - [0.18054770900934194, -0.12069536041489075]
    - [0.004797689555610439, 0.0]
    - [3.0999078080084503e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1606967243721505e-05}
  stable: true
  collocation_multipliers:
  - [0.18054770900934194, 0.12069536041489075]
  - [0.18054770900934194, -0.12069536041489075]
  - [0.004797689555610439, 0.0]
  - [3.0999078080084503e-10, 0.0]
  arclength: 19.174632001271704
  newton_iterations: 4
- parameter: 9.458507495573809
  frequency_hz: 9.45850749557
  initial_state: [0.6404171195722501, -1.1399161277730456, 81.69292324560838, -7.556720432712972]
  metrics:
    stroke_amplitude_deg: 91.84691927230688
    mean_lift_N: 0.05271119359868595
    mean_lift_gf: 5.375045871799845
    mean_drag_N: 0.02879780175183122
    lift_to_drag: 1.830389487813392
    lift_coefficient: 1.325076675515327
    aero_power_W: 0.21038124730625604
    damping_power_W: 0.0019878230582763947
    input_power_W: 0.2123501870213956
    rotation_amplitude_deg: 68.62220401476236
    alpha_midstroke_deg: 24.742608694547773
    flip_phase_deg: -17.893519936418684
    flip_duration: 0.132
    floquet_multipliers:
    - [0.4013644670369628, 0.0]
    - [0.17137370701005955, 0.0]
    - [0.005766001297621615, 0.0]
    - [1.71965378314571e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.892548389858724e-05}
  stable: true
  collocation_multipliers:
  - [0.4013644670369628, 0.0]
  - [0.17137370701005955, 0.0]
  - [0.005766001297621615, 0.0]
  - [1.71965378314571e-10, 0.0]
  arclength: 19.350346351413165
  newton_iterations: 4
- parameter: 9.480557806917984
  frequency_hz: 9.48055780692
  initial_state: [0.628093120283367, -1.1383752996833434, 82.25341727130679, -10.779410391392904]
  metrics:
    stroke_amplitude_deg: 91.90894585476678
    mean_lift_N: 0.05301029932631791
    mean_lift_gf: 5.405546167785932
    mean_drag_N: 0.028945362358008306
    lift_to_drag: 1.8313918019289042
    lift_coefficient: 1.3246144133058277
    aero_power_W: 0.21217836834318587
    damping_power_W: 0.0019987103178626983
    input_power_W: 0.21417213977048188
    rotation_amplitude_deg: 68.62938707437971
    alpha_midstroke_deg: 24.73538644662458
    flip_phase_deg: -17.92681011109012
    flip_duration: 0.132
    floquet_multipliers:
    - [0.07537982945706254, 0.14522568701385752]
    - [0.07537982945706254, -0.14522568701385752]
    - [0.0001059856255597837, 0.0]
    - [2.4371218132535365e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3060378310557336e-05}
  stable: true
  collocation_multipliers:
  - [0.07537982945706254, 0.14522568701385752]
  - [0.07537982945706254, -0.14522568701385752]
  - [0.0001059856255597837, 0.0]
  - [2.4371218132535365e-08, 0.0]
  arclength: 19.578775006597066
  newton_iterations: 5
- parameter: 9.496903239497806
  frequency_hz: 9.4969032395
  initial_state: [0.6196701903355644, -1.1374389313055289, 82.63940441788012, -11.010329074234553]
  metrics:
    stroke_amplitude_deg: 91.96931876866203
    mean_lift_N: 0.05323783617260683
    mean_lift_gf: 5.428748468907
    mean_drag_N: 0.029044411548698305
    lift_to_drag: 1.8329803681284365
    lift_coefficient: 1.3239848057044947
    aero_power_W: 0.21347088453225033
    damping_power_W: 0.00200577347479673
    input_power_W: 0.21551606236457194
    rotation_amplitude_deg: 68.63945934318446
    alpha_midstroke_deg: 24.75023823137693
    flip_phase_deg: -17.959077950760175
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2301144579577457, 0.06909446044423108]
    - [0.2301144579577457, -0.06909446044423108]
    - [0.0013819430436497334, 0.0]
    - [8.419903466264401e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001828372191499232}
  stable: true
  collocation_multipliers:
  - [0.2301144579577457, 0.06909446044423108]
  - [0.2301144579577457, -0.06909446044423108]
  - [0.0013819430436497334, 0.0]
  - [8.419903466264401e-10, 0.0]
  arclength: 19.727253632466603
  newton_iterations: 5
- parameter: 9.512318819660209
  frequency_hz: 9.51231881966
  initial_state: [0.6096827844018181, -1.135855475133606, 82.97216955386283, -8.835297462977294]
  metrics:
    stroke_amplitude_deg: 91.98417720451904
    mean_lift_N: 0.05343107458863951
    mean_lift_gf: 5.448453303486869
    mean_drag_N: 0.029163210220789614
    lift_to_drag: 1.8321396781809032
    lift_coefficient: 1.3240592757886556
    aero_power_W: 0.2147885246821127
    damping_power_W: 0.002016239904545254
    input_power_W: 0.21677471367258022
    rotation_amplitude_deg: 68.65932003780395
    alpha_midstroke_deg: 24.71998310380165
    flip_phase_deg: -17.974035937356156
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.07380519435818664, 0.14200458894486434]
    - [0.07380519435818664, -0.14200458894486434]
    - [0.00045602823332769075, 0.0]
    - [5.915519279814019e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013862739601229574}
  stable: true
  collocation_multipliers:
  - [0.07380519435818664, 0.14200458894486434]
  - [0.07380519435818664, -0.14200458894486434]
  - [0.00045602823332769075, 0.0]
  - [5.915519279814019e-09, 0.0]
  arclength: 19.920275846097
  newton_iterations: 4
- parameter: 9.53961361801599
  frequency_hz: 9.53961361802
  initial_state: [0.5943070830574142, -1.1347552055257086, 83.52591959223696, -2.6416160063064495]
  metrics:
    stroke_amplitude_deg: 92.05205716446049
    mean_lift_N: 0.05379076694609327
    mean_lift_gf: 5.4851317163448545
    mean_drag_N: 0.029337533379567213
    lift_to_drag: 1.8335136171862718
    lift_coefficient: 1.3234018606225653
    aero_power_W: 0.21694977557535255
    damping_power_W: 0.0020295578621103835
    input_power_W: 0.2189719188238521
    rotation_amplitude_deg: 68.6716417793538
    alpha_midstroke_deg: 24.715266588612682
    flip_phase_deg: -18.017708490005408
    flip_duration: 0.132
    floquet_multipliers:
    - [0.07435515201002185, 0.14114292221020208]
    - [0.07435515201002185, -0.14114292221020208]
    - [0.0002272524071172498, 0.0]
    - [1.1895279026069103e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3861024969095476e-05}
  stable: true
  collocation_multipliers:
  - [0.07435515201002185, 0.14114292221020208]
  - [0.07435515201002185, -0.14114292221020208]
  - [0.0002272524071172498, 0.0]
  - [1.1895279026069103e-08, 0.0]
  arclength: 20.171204723816516
  newton_iterations: 6
- parameter: 9.566115937782955
  frequency_hz: 9.56611593778
  initial_state: [0.5787355823544313, -1.1350657415446244, 84.03835164958552, 5.465544708510404]
  metrics:
    stroke_amplitude_deg: 92.10087683142713
    mean_lift_N: 0.0541278291562299
    mean_lift_gf: 5.519502496390704
    mean_drag_N: 0.02950966912564226
    lift_to_drag: 1.834240462872416
    lift_coefficient: 1.322922402900636
    aero_power_W: 0.21904318760658525
    damping_power_W: 0.0020433654579352554
    input_power_W: 0.2210725877210693
    rotation_amplitude_deg: 68.68727011365306
    alpha_midstroke_deg: 24.734239112381193
    flip_phase_deg: -18.056101767226313
    flip_duration: 0.132
    floquet_multipliers:
    - [0.16775005657931458, 0.12209327802623346]
    - [0.16775005657931458, -0.12209327802623346]
    - [0.001874258692051347, 0.0]
    - [8.479047787234736e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.317085078330818e-05}
  stable: true
  collocation_multipliers:
  - [0.16775005657931458, 0.12209327802623346]
  - [0.16775005657931458, -0.12209327802623346]
  - [0.001874258692051347, 0.0]
  - [8.479047787234736e-10, 0.0]
  arclength: 20.422133601536032
  newton_iterations: 7
- parameter: 9.579213355653183
  frequency_hz: 9.57921335565
  initial_state: [0.5710019690211366, -1.1358081102590778, 84.29689398273983, 9.092793664131507]
  metrics:
    stroke_amplitude_deg: 92.12286185635192
    mean_lift_N: 0.054292137855596875
    mean_lift_gf: 5.536257320858486
    mean_drag_N: 0.029593217262522876
    lift_to_drag: 1.8346142419720257
    lift_coefficient: 1.3226805869074127
    aero_power_W: 0.22006336928532597
    damping_power_W: 0.0020500769988704235
    input_power_W: 0.22209893470114464
    rotation_amplitude_deg: 68.69528708492294
    alpha_midstroke_deg: 24.768937030712856
    flip_phase_deg: -18.07500699607916
    flip_duration: 0.132
    floquet_multipliers:
    - [0.14105592817964605, 0.1331830123937487]
    - [0.14105592817964605, -0.1331830123937487]
    - [0.0006876883301894854, 0.0]
    - [2.6564906343525995e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.533837306007795e-05}
  stable: true
  collocation_multipliers:
  - [0.14105592817964605, 0.1331830123937487]
  - [0.14105592817964605, -0.1331830123937487]
  - [0.0006876883301894854, 0.0]
  - [2.6564906343525995e-09, 0.0]
  arclength: 20.57269092816774
  newton_iterations: 4
- parameter: 9.59692202301681
  frequency_hz: 9.59692202302
  initial_state: [0.5606483333423663, -1.1372894463609529, 84.66341526169651, 12.47765482173725]
  metrics:
    stroke_amplitude_deg: 92.15196238054254
    mean_lift_N: 0.054513571412129855
    mean_lift_gf: 5.55883725962789
    mean_drag_N: 0.029703803574127642
    lift_to_drag: 1.8352387523735112
    lift_coefficient: 1.3223429326317468
    aero_power_W: 0.22142315369383114
    damping_power_W: 0.0020589343721839322
    input_power_W: 0.22347043388086624
    rotation_amplitude_deg: 68.70838997049152
    alpha_midstroke_deg: 24.75838194741365
    flip_phase_deg: -18.09999224018624
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2974296653512801, 0.0]
    - [0.19408493187963036, 0.0]
    - [0.008327793552796421, 0.0]
    - [1.3795312768499597e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.215090402093579e-05}
  stable: true
  collocation_multipliers:
  - [0.2974296653512801, 0.0]
  - [0.19408493187963036, 0.0]
  - [0.008327793552796421, 0.0]
  - [1.3795312768499597e-10, 0.0]
  arclength: 20.768415452788965
  newton_iterations: 4
- parameter: 9.62103867315445
  frequency_hz: 9.62103867315
  initial_state: [0.546622949005166, -1.1395513494539855, 85.20925497682965, 12.956368994734023]
  metrics:
    stroke_amplitude_deg: 92.19147358492513
    mean_lift_N: 0.05481177278753942
    mean_lift_gf: 5.5892453373516355
    mean_drag_N: 0.029849504734983816
    lift_to_drag: 1.8362707614139961
    lift_coefficient: 1.3217855070128604
    aero_power_W: 0.22324159577307495
    damping_power_W: 0.0020704489753463327
    input_power_W: 0.2253193514866329
    rotation_amplitude_deg: 68.72046494412679
    alpha_midstroke_deg: 24.716453566070143
    flip_phase_deg: -18.136648285991324
    flip_duration: 0.132
    floquet_multipliers:
    - [0.5160309218773861, 0.0]
    - [0.14203362036995007, 0.0]
    - [0.019582000664472923, 0.0]
    - [4.685096736518761e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.24283651777251e-05}
  stable: true
  collocation_multipliers:
  - [0.5160309218773861, 0.0]
  - [0.14203362036995007, 0.0]
  - [0.019582000664472923, 0.0]
  - [4.685096736518761e-11, 0.0]
  arclength: 21.022857334796555
  newton_iterations: 6
- parameter: 9.645888669925098
  frequency_hz: 9.64588866993
  initial_state: [0.5314792879582722, -1.141720734143369, 85.82985782087664, 7.697066215940934]
  metrics:
    stroke_amplitude_deg: 92.2137239297243
    mean_lift_N: 0.05510633121352881
    mean_lift_gf: 5.6192819376167
    mean_drag_N: 0.030002837138279084
    lift_to_drag: 1.8367040076760428
    lift_coefficient: 1.3214126424252124
    aero_power_W: 0.22510375796042437
    damping_power_W: 0.0020831642189694625
    input_power_W: 0.2271850137938492
    rotation_amplitude_deg: 68.73393587476289
    alpha_midstroke_deg: 24.72875118099842
    flip_phase_deg: -18.16893145269565
    flip_duration: 0.132
    floquet_multipliers:
    - [0.38140730002905887, 0.0]
    - [0.16624870154433816, 0.0]
    - [0.005183334612265593, 0.0]
    - [2.0171643336115127e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.400138339939189e-06}
  stable: true
  collocation_multipliers:
  - [0.38140730002905887, 0.0]
  - [0.16624870154433816, 0.0]
  - [0.005183334612265593, 0.0]
  - [2.0171643336115127e-10, 0.0]
  arclength: 21.277299216804145
  newton_iterations: 6
- parameter: 9.669538142017876
  frequency_hz: 9.66953814202
  initial_state: [0.517327370479808, -1.142402880861547, 86.43932568884694, -0.42745267291419836]
  metrics:
    stroke_amplitude_deg: 92.23778139977341
    mean_lift_N: 0.05538561640614186
    mean_lift_gf: 5.647761101511919
    mean_drag_N: 0.03014096499059211
    lift_to_drag: 1.8375528594863952
    lift_coefficient: 1.3209318331206923
    aero_power_W: 0.22683008033802732
    damping_power_W: 0.0020944755844980326
    input_power_W: 0.22893591440226463
    rotation_amplitude_deg: 68.74656015683168
    alpha_midstroke_deg: 24.752179786710585
    flip_phase_deg: -18.202514529386384
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3430361186651657, 0.0]
    - [0.17383312477974333, 0.0]
    - [0.006383120567845859, 0.0]
    - [1.7401150511460762e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.961423273816331e-05}
  stable: true
  collocation_multipliers:
  - [0.3430361186651657, 0.0]
  - [0.17383312477974333, 0.0]
  - [0.006383120567845859, 0.0]
  - [1.7401150511460762e-10, 0.0]
  arclength: 21.531741098811736
  newton_iterations: 5
- parameter: 9.700530928635024
  frequency_hz: 9.70053092864
  initial_state: [0.4981456509026959, -1.1409724017133287, 87.21014591983739, -11.205549171048279]
  metrics:
    stroke_amplitude_deg: 92.25272533363733
    mean_lift_N: 0.05573746546143168
    mean_lift_gf: 5.683639720131918
    mean_drag_N: 0.030323211204738014
    lift_to_drag: 1.8381122330712347
    lift_coefficient: 1.3204147531153112
    aero_power_W: 0.22906420030748575
    damping_power_W: 0.002109981678916869
    input_power_W: 0.23118216788274398
    rotation_amplitude_deg: 68.7619706507612
    alpha_midstroke_deg: 24.741303259052298
    flip_phase_deg: -18.244635682125093
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.21049168218466832, 0.07510513917249971]
    - [0.21049168218466832, -0.07510513917249971]
    - [0.002269766712713803, 0.0]
    - [5.978170787158967e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.454373844876285e-05}
  stable: true
  collocation_multipliers:
  - [0.21049168218466832, 0.07510513917249971]
  - [0.21049168218466832, -0.07510513917249971]
  - [0.002269766712713803, 0.0]
  - [5.978170787158967e-10, 0.0]
  arclength: 21.8625155454216
  newton_iterations: 6
- parameter: 9.714576661774572
  frequency_hz: 9.71457666177
  initial_state: [0.48938973632024224, -1.1395126837006824, 87.52279891847414, -14.173257231328682]
  metrics:
    stroke_amplitude_deg: 92.25453084887802
    mean_lift_N: 0.05589334489424426
    mean_lift_gf: 5.699534998622798
    mean_drag_N: 0.030403934777520465
    lift_to_drag: 1.8383589263442872
    lift_coefficient: 1.3202297127810663
    aero_power_W: 0.23005898374568384
    damping_power_W: 0.0021171315867030303
    input_power_W: 0.23217482601027228
    rotation_amplitude_deg: 68.77471554056041
    alpha_midstroke_deg: 24.752545899130087
    flip_phase_deg: -18.26162739039131
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.21546326524613285, 0.06246226964576409]
    - [0.21546326524613285, -0.06246226964576409]
    - [0.005846317658542914, 0.0]
    - [2.388925026162907e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.553238207367502e-06}
  stable: true
  collocation_multipliers:
  - [0.21546326524613285, 0.06246226964576409]
  - [0.21546326524613285, -0.06246226964576409]
  - [0.005846317658542914, 0.0]
  - [2.388925026162907e-10, 0.0]
  arclength: 22.027902768726534
  newton_iterations: 4
- parameter: 9.733311669859143
  frequency_hz: 9.73331166986
  initial_state: [0.47764108175567715, -1.1373746635799316, 87.89221186122712, -14.554731657428125]
  metrics:
    stroke_amplitude_deg: 92.25547945849327
    mean_lift_N: 0.056097784670793675
    mean_lift_gf: 5.7203820540953005
    mean_drag_N: 0.03050979646477562
    lift_to_drag: 1.838681052348549
    lift_coefficient: 1.3199354149663773
    aero_power_W: 0.231365972877658
    damping_power_W: 0.002126417859242872
    input_power_W: 0.23348766847338986
    rotation_amplitude_deg: 68.78463982112254
    alpha_midstroke_deg: 24.72068976151521
    flip_phase_deg: -18.285930573889207
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3915159473232829, 0.0]
    - [0.1608991157902045, 0.0]
    - [0.0034582801185585616, 0.0]
    - [3.1769927142217504e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0224894710234555e-05}
  stable: true
  collocation_multipliers:
  - [0.3915159473232829, 0.0]
  - [0.1608991157902045, 0.0]
  - [0.0034582801185585616, 0.0]
  - [3.1769927142217504e-10, 0.0]
  arclength: 22.242906159022947
  newton_iterations: 4
- parameter: 9.757927467380544
  frequency_hz: 9.75792746738
  initial_state: [0.4618892273616017, -1.1349636521250324, 88.29449636680994, -8.937041583989194]
  metrics:
    stroke_amplitude_deg: 92.24660021882013
    mean_lift_N: 0.05635670023820873
    mean_lift_gf: 5.746784094283852
    mean_drag_N: 0.030648532940741807
    lift_to_drag: 1.8388058034351282
    lift_coefficient: 1.3195997315578
    aero_power_W: 0.23305733420958621
    damping_power_W: 0.0021389221481022086
    input_power_W: 0.23517578491347235
    rotation_amplitude_deg: 68.79930298392287
    alpha_midstroke_deg: 24.74283911029649
    flip_phase_deg: -18.316868133818403
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2060288849897487, 0.07473587951750359]
    - [0.2060288849897487, -0.07473587951750359]
    - [0.003167855206381807, 0.0]
    - [4.694703904267179e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.70474152923645e-05}
  stable: true
  collocation_multipliers:
  - [0.2060288849897487, 0.07473587951750359]
  - [0.2060288849897487, -0.07473587951750359]
  - [0.003167855206381807, 0.0]
  - [4.694703904267179e-10, 0.0]
  arclength: 22.522410566408283
  newton_iterations: 5
- parameter: 9.77462658564716
  frequency_hz: 9.77462658565
  initial_state: [0.4520684793975033, -1.1342737092365984, 88.55485885740993, -3.7937985261034277]
  metrics:
    stroke_amplitude_deg: 92.25630218169036
    mean_lift_N: 0.05654200153312617
    mean_lift_gf: 5.765679567755163
    mean_drag_N: 0.030731399000865016
    lift_to_drag: 1.839877238635789
    lift_coefficient: 1.319141283673957
    aero_power_W: 0.23415054776410527
    damping_power_W: 0.002145463635845115
    input_power_W: 0.23631858184921808
    rotation_amplitude_deg: 68.80378725839279
    alpha_midstroke_deg: 24.750309755814612
    flip_phase_deg: -18.34159689818127
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.4956324077432024, 0.0]
    - [0.14502300406967686, 0.0]
    - [0.003342674562307514, 0.0]
    - [2.928387203910983e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.550856767625959e-05}
  stable: true
  collocation_multipliers:
  - [0.4956324077432024, 0.0]
  - [0.14502300406967686, 0.0]
  - [0.003342674562307514, 0.0]
  - [2.928387203910983e-10, 0.0]
  arclength: 22.704088431208753
  newton_iterations: 4
- parameter: 9.794240997627842
  frequency_hz: 9.79424099763
  initial_state: [0.43893678191853713, -1.134421511354971, 88.81190793190622, 5.495454531441285]
  metrics:
    stroke_amplitude_deg: 92.22938013837211
    mean_lift_N: 0.05673166527709987
    mean_lift_gf: 5.785019887229571
    mean_drag_N: 0.03084175809544303
    lift_to_drag: 1.8394432996179346
    lift_coefficient: 1.3190399557949433
    aero_power_W: 0.23545906209777656
    damping_power_W: 0.002156190158376702
    input_power_W: 0.2375974377407412
    rotation_amplitude_deg: 68.8161883947755
    alpha_midstroke_deg: 24.729316348069172
    flip_phase_deg: -18.36227625283623
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.08064880941159261, 0.1278160739921221]
    - [0.08064880941159261, -0.1278160739921221]
    - [0.00039784294843970766, 0.0]
    - [7.927632793841566e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.497772527113286e-05}
  stable: true
  collocation_multipliers:
  - [0.08064880941159261, 0.1278160739921221]
  - [0.08064880941159261, -0.1278160739921221]
  - [0.00039784294843970766, 0.0]
  - [7.927632793841566e-09, 0.0]
  arclength: 22.940269655449363
  newton_iterations: 6
- parameter: 9.818705994785988
  frequency_hz: 9.81870599479
  initial_state: [0.42374942620275213, -1.1362363441279602, 89.18263967813, 14.02598576252917]
  metrics:
    stroke_amplitude_deg: 92.22000677142469
    mean_lift_N: 0.05698209344306447
    mean_lift_gf: 5.810556453331614
    mean_drag_N: 0.03096433048135659
    lift_to_drag: 1.8402494921494588
    lift_coefficient: 1.318536511244809
    aero_power_W: 0.2370237953822974
    damping_power_W: 0.0021670501983879847
    input_power_W: 0.23919733714231384
    rotation_amplitude_deg: 68.82839738881988
    alpha_midstroke_deg: 24.7151488863739
    flip_phase_deg: -18.395769412590155
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.04380221399572688, 0.11553061732017865]
    - [0.04380221399572688, -0.11553061732017865]
    - [0.004254021699679656, 0.0]
    - [1.0881700410569651e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7138937690568144e-05}
  stable: true
  collocation_multipliers:
  - [0.04380221399572688, 0.11553061732017865]
  - [0.04380221399572688, -0.11553061732017865]
  - [0.004254021699679656, 0.0]
  - [1.0881700410569651e-09, 0.0]
  arclength: 23.176450879689973
  newton_iterations: 6
- parameter: 9.83271496191002
  frequency_hz: 9.83271496191
  initial_state: [0.41505047305524817, -1.1377590331045933, 89.42199951081052, 16.87449339515183]
  metrics:
    stroke_amplitude_deg: 92.21433396544674
    mean_lift_N: 0.05712360548975143
    mean_lift_gf: 5.824986666165452
    mean_drag_N: 0.031032643710077093
    lift_to_drag: 1.8407585903228068
    lift_coefficient: 1.3182094334919057
    aero_power_W: 0.23790307823303705
    damping_power_W: 0.0021730822987320905
    input_power_W: 0.24010371379389508
    rotation_amplitude_deg: 68.83270499790457
    alpha_midstroke_deg: 24.753876356586968
    flip_phase_deg: -18.41617311391755
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4390001627283566, 0.0]
    - [0.14788039828392527, 0.0]
    - [0.0048421487887731155, 0.0]
    - [2.371200461208406e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011475566825090522}
  stable: true
  collocation_multipliers:
  - [0.4390001627283566, 0.0]
  - [0.14788039828392527, 0.0]
  - [0.0048421487887731155, 0.0]
  - [2.371200461208406e-10, 0.0]
  arclength: 23.29454149181028
  newton_iterations: 5
- parameter: 9.844967538910586
  frequency_hz: 9.84496753891
  initial_state: [0.4067775170341283, -1.1397707152993355, 89.64311901224937, 17.829215136606898]
  metrics:
    stroke_amplitude_deg: 92.19015823817439
    mean_lift_N: 0.05723367786205518
    mean_lift_gf: 5.83621092442936
    mean_drag_N: 0.031096703281561708
    lift_to_drag: 1.8405062859506067
    lift_coefficient: 1.3181551418564197
    aero_power_W: 0.23867010194260813
    damping_power_W: 0.0021795976508693976
    input_power_W: 0.240854081295875
    rotation_amplitude_deg: 68.83909596973719
    alpha_midstroke_deg: 24.7688384830073
    flip_phase_deg: -18.428940630056516
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.48054647161114283, 0.0]
    - [0.1423447528193149, 0.0]
    - [0.005672288881090128, 0.0]
    - [1.940821170144145e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8192352705381528e-05}
  stable: true
  collocation_multipliers:
  - [0.48054647161114283, 0.0]
  - [0.1423447528193149, 0.0]
  - [0.005672288881090128, 0.0]
  - [1.940821170144145e-10, 0.0]
  arclength: 23.448059287566675
  newton_iterations: 5
- parameter: 9.86210124850436
  frequency_hz: 9.8621012485
  initial_state: [0.3954470831684292, -1.1422257561795064, 90.0016690173067, 14.788044586835513]
  metrics:
    stroke_amplitude_deg: 92.16168117370607
    mean_lift_N: 0.05738946827535539
    mean_lift_gf: 5.852097125456235
    mean_drag_N: 0.03118255828653397
    lift_to_drag: 1.8404348914546482
    lift_coefficient: 1.3179686549938332
    aero_power_W: 0.23972258121785925
    damping_power_W: 0.002188188937450913
    input_power_W: 0.2418999860396713
    rotation_amplitude_deg: 68.8499792618528
    alpha_midstroke_deg: 24.740917469510403
    flip_phase_deg: -18.44952925232897
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2022827785277798, 0.07272954083150591]
    - [0.2022827785277798, -0.07272954083150591]
    - [0.0010560906009325975, 0.0]
    - [1.5640693237629487e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4580885742952355e-05}
  stable: true
  collocation_multipliers:
  - [0.2022827785277798, 0.07272954083150591]
  - [0.2022827785277798, -0.07272954083150591]
  - [0.0010560906009325975, 0.0]
  - [1.5640693237629487e-09, 0.0]
  arclength: 23.64763242204999
  newton_iterations: 5
- parameter: 9.884267988279543
  frequency_hz: 9.88426798828
  initial_state: [0.38106307880011114, -1.14411733387504, 90.51230385886049, 5.704492810020597]
  metrics:
    stroke_amplitude_deg: 92.12934640481606
    mean_lift_N: 0.05759171147360929
    mean_lift_gf: 5.872720192278636
    mean_drag_N: 0.03128779107449231
    lift_to_drag: 1.8407087715617456
    lift_coefficient: 1.3176120324925136
    aero_power_W: 0.24104572623546597
    damping_power_W: 0.0021984742953959735
    input_power_W: 0.24323751458817813
    rotation_amplitude_deg: 68.85681953413412
    alpha_midstroke_deg: 24.723105904307587
    flip_phase_deg: -18.478485021363745
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.18904601800247567, 0.08658762322696364]
    - [0.18904601800247567, -0.08658762322696364]
    - [0.0006279108711673198, 0.0]
    - [2.8474805288161046e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.748730061285264e-05}
  stable: true
  collocation_multipliers:
  - [0.18904601800247567, 0.08658762322696364]
  - [0.18904601800247567, -0.08658762322696364]
  - [0.0006279108711673198, 0.0]
  - [2.8474805288161046e-09, 0.0]
  arclength: 23.9070774968783
  newton_iterations: 5
- parameter: 9.898870764144428
  frequency_hz: 9.89887076414
  initial_state: [0.37193840433159103, -1.144369968211788, 90.84941804757436, -0.9331659673891207]
  metrics:
    stroke_amplitude_deg: 92.11594120711587
    mean_lift_N: 0.057729456353964315
    mean_lift_gf: 5.886766261053909
    mean_drag_N: 0.031353282150667384
    lift_to_drag: 1.8412571952290961
    lift_coefficient: 1.3172528364232414
    aero_power_W: 0.24190401917576249
    damping_power_W: 0.00220474090518003
    input_power_W: 0.2441199996621703
    rotation_amplitude_deg: 68.87029703619692
    alpha_midstroke_deg: 24.769969578281536
    flip_phase_deg: -18.49971347688964
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4503617565500898, 0.0]
    - [0.14615359772736827, 0.0]
    - [0.002130789727253625, 0.0]
    - [5.501694484420791e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6041214334479894e-05}
  stable: true
  collocation_multipliers:
  - [0.4503617565500898, 0.0]
  - [0.14615359772736827, 0.0]
  - [0.002130789727253625, 0.0]
  - [5.501694484420791e-10, 0.0]
  arclength: 24.0757167955167
  newton_iterations: 4
- parameter: 9.916046915735468
  frequency_hz: 9.91604691574
  initial_state: [0.359914027727984, -1.143312087239329, 91.24879180105984, -11.72100053190213]
  metrics:
    stroke_amplitude_deg: 92.065817761427
    mean_lift_N: 0.057863627159979586
    mean_lift_gf: 5.900447875674118
    mean_drag_N: 0.031437006491909
    lift_to_drag: 1.840621408239746
    lift_coefficient: 1.317177334784119
    aero_power_W: 0.2428950928236714
    damping_power_W: 0.0022141262966323813
    input_power_W: 0.24507984048634604
    rotation_amplitude_deg: 68.87959544056594
    alpha_midstroke_deg: 24.72754389834555
    flip_phase_deg: -18.51993225832781
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1731466105666995, 0.09655406635111186]
    - [0.1731466105666995, -0.09655406635111186]
    - [0.00022532191885051714, 0.0]
    - [8.914780837527736e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011987372726956703}
  stable: true
  collocation_multipliers:
  - [0.1731466105666995, 0.09655406635111186]
  - [0.1731466105666995, -0.09655406635111186]
  - [0.00022532191885051714, 0.0]
  - [8.914780837527736e-09, 0.0]
  arclength: 24.294947883746623
  newton_iterations: 5
- parameter: 9.940963639793141
  frequency_hz: 9.94096363979
  initial_state: [0.3438873569953735, -1.1403238189469174, 91.73231258661778, -19.43595299076916]
  metrics:
    stroke_amplitude_deg: 92.02521816395779
    mean_lift_N: 0.05808077661975442
    mean_lift_gf: 5.922590958151297
    mean_drag_N: 0.03154203577384555
    lift_to_drag: 1.8413769179703554
    lift_coefficient: 1.3166620070698236
    aero_power_W: 0.2442737101187766
    damping_power_W: 0.002224588065298614
    input_power_W: 0.24650238896195004
    rotation_amplitude_deg: 68.8849493183785
    alpha_midstroke_deg: 24.736239938395155
    flip_phase_deg: -18.555169214814914
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.10968691499358248, 0.11526266460164446]
    - [0.10968691499358248, -0.11526266460164446]
    - [3.390574713902133e-05, 0.0]
    - [9.378331531563852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6595286934314284e-05}
  stable: true
  collocation_multipliers:
  - [0.10968691499358248, 0.11526266460164446]
  - [0.10968691499358248, -0.11526266460164446]
  - [3.390574713902133e-05, 0.0]
  - [9.378331531563852e-08, 0.0]
  arclength: 24.579948298445522
  newton_iterations: 5
- parameter: 9.957810494513112
  frequency_hz: 9.95781049451
  initial_state: [0.3328085543570902, -1.1376020548964043, 91.98739730856087, -19.996379676962825]
  metrics:
    stroke_amplitude_deg: 91.98893355531868
    mean_lift_N: 0.058218663616675645
    mean_lift_gf: 5.936651518783238
    mean_drag_N: 0.031612299594089274
    lift_to_drag: 1.8416459531327833
    lift_coefficient: 1.316363771295525
    aero_power_W: 0.24518083627560372
    damping_power_W: 0.002232024112423421
    input_power_W: 0.24742772647918432
    rotation_amplitude_deg: 68.89158494153932
    alpha_midstroke_deg: 24.446968234138087
    flip_phase_deg: -18.578851477623896
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16317479674856689, 0.10032484779014494]
    - [0.16317479674856689, -0.10032484779014494]
    - [3.115063344521496e-05, 0.0]
    - [7.238487361239673e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.008255973862351e-05}
  stable: true
  collocation_multipliers:
  - [0.16317479674856689, 0.10032484779014494]
  - [0.16317479674856689, -0.10032484779014494]
  - [3.115063344521496e-05, 0.0]
  - [7.238487361239673e-08, 0.0]
  arclength: 24.765198567999807
  newton_iterations: 5
- parameter: 9.977049809955608
  frequency_hz: 9.97704980996
  initial_state: [0.31949170736274035, -1.1346206245746961, 92.18863307702026, -14.298632033398746]
  metrics:
    stroke_amplitude_deg: 91.9306297685204
    mean_lift_N: 0.05835986466751886
    mean_lift_gf: 5.951050018866673
    mean_drag_N: 0.031695374158085814
    lift_to_drag: 1.841273883578076
    lift_coefficient: 1.3161400229790665
    aero_power_W: 0.24620704700919532
    damping_power_W: 0.0022420871689004026
    input_power_W: 0.24843585904888016
    rotation_amplitude_deg: 68.90613719492943
    alpha_midstroke_deg: 24.477982486700057
    flip_phase_deg: -18.606916014824087
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.46401312955750285, 0.0]
    - [0.1440386620933221, 0.0]
    - [8.04038130206489e-06, 0.0]
    - [1.577255501147542e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.3434835318822694e-05}
  stable: true
  collocation_multipliers:
  - [0.46401312955750285, 0.0]
  - [0.1440386620933221, 0.0]
  - [8.04038130206489e-06, 0.0]
  - [1.577255501147542e-07, 0.0]
  arclength: 25.006023918420375
  newton_iterations: 5
- parameter: 9.990760022692301
  frequency_hz: 9.99076002269
  initial_state: [0.31072502213125514, -1.133442725709738, 92.32262340611993, -8.687362514214254]
  metrics:
    stroke_amplitude_deg: 91.90334141585426
    mean_lift_N: 0.05847121528962036
    mean_lift_gf: 5.962404622334881
    mean_drag_N: 0.031746638332688315
    lift_to_drag: 1.841808089312397
    lift_coefficient: 1.3158156074499805
    aero_power_W: 0.2469048990488928
    damping_power_W: 0.0022474204230535765
    input_power_W: 0.24916685833194724
    rotation_amplitude_deg: 68.90826061764596
    alpha_midstroke_deg: 24.471221752602794
    flip_phase_deg: -18.627719201008993
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.14901299967519682, 0.10409216187676186]
    - [0.14901299967519682, -0.10409216187676186]
    - [4.164773338251527e-06, 0.0]
    - [5.690064645247459e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.834989491862203e-05}
  stable: true
  collocation_multipliers:
  - [0.14901299967519682, 0.10409216187676186]
  - [0.14901299967519682, -0.10409216187676186]
  - [4.164773338251527e-06, 0.0]
  - [5.690064645247459e-07, 0.0]
  arclength: 25.162560396193744
  newton_iterations: 5
- parameter: 10.007901546439777
  frequency_hz: 10.0079015464
  initial_state: [0.2993980224983457, -1.1328233223925221, 92.47810589192058, -0.7315477048470225]
  metrics:
    stroke_amplitude_deg: 91.86003407939108
    mean_lift_N: 0.05860131663687983
    mean_lift_gf: 5.9756712676479555
    mean_drag_N: 0.031812247756991194
    lift_to_drag: 1.842099215513665
    lift_coefficient: 1.3154692235879704
    aero_power_W: 0.2477711279269999
    damping_power_W: 0.002255064678929777
    input_power_W: 0.25005130244039175
    rotation_amplitude_deg: 68.91863073442154
    alpha_midstroke_deg: 24.479241935001966
    flip_phase_deg: -18.654430587445724
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1895793621000569, 0.0757665446805699]
    - [0.1895793621000569, -0.0757665446805699]
    - [6.203874255596072e-05, 0.0]
    - [3.289157427067277e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010041873094446821}
  stable: true
  collocation_multipliers:
  - [0.1895793621000569, 0.0757665446805699]
  - [0.1895793621000569, -0.0757665446805699]
  - [6.203874255596072e-05, 0.0]
  - [3.289157427067277e-08, 0.0]
  arclength: 25.366057817299126
  newton_iterations: 4
- parameter: 10.029287106556898
  frequency_hz: 10.0292871066
  initial_state: [0.2848901767147434, -1.133735920965007, 92.64970707575546, 10.80542638427444]
  metrics:
    stroke_amplitude_deg: 91.79269170023242
    mean_lift_N: 0.05874908773418462
    mean_lift_gf: 5.990739726021079
    mean_drag_N: 0.03189240425423345
    lift_to_drag: 1.8421028175191956
    lift_coefficient: 1.315095707178877
    aero_power_W: 0.24881557078960626
    damping_power_W: 0.0022652688715345337
    input_power_W: 0.25110229615228996
    rotation_amplitude_deg: 68.92744276796905
    alpha_midstroke_deg: 24.473034234454886
    flip_phase_deg: -18.690298546100706
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21612616023135298, 0.025513561502086037]
    - [0.21612616023135298, -0.025513561502086037]
    - [0.00034856923393615936, 0.0]
    - [5.143184463991022e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.544920328470056e-05}
  stable: true
  collocation_multipliers:
  - [0.21612616023135298, 0.025513561502086037]
  - [0.21612616023135298, -0.025513561502086037]
  - [0.00034856923393615936, 0.0]
  - [5.143184463991022e-09, 0.0]
  arclength: 25.63060446473612
  newton_iterations: 5
- parameter: 10.057103720105877
  frequency_hz: 10.0571037201
  initial_state: [0.2655702394131131, -1.1382592294916434, 92.90622918977397, 23.503482188706815]
  metrics:
    stroke_amplitude_deg: 91.68879686268598
    mean_lift_N: 0.0589204692805682
    mean_lift_gf: 6.008215780166336
    mean_drag_N: 0.03199119976468845
    lift_to_drag: 1.8417711656317433
    lift_coefficient: 1.3146203847310352
    aero_power_W: 0.2501153239026377
    damping_power_W: 0.0022794338545972584
    input_power_W: 0.25239439350504284
    rotation_amplitude_deg: 68.93800415924902
    alpha_midstroke_deg: 24.51505116550617
    flip_phase_deg: -18.74432242863727
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.45008047712260735, 0.0]
    - [0.14790068238178863, 0.0]
    - [0.003094711902964102, 0.0]
    - [4.0219005063583574e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4431865425049258e-06}
  stable: true
  collocation_multipliers:
  - [0.45008047712260735, 0.0]
  - [0.14790068238178863, 0.0]
  - [0.003094711902964102, 0.0]
  - [4.0219005063583574e-10, 0.0]
  arclength: 25.974515106404215
  newton_iterations: 6
- parameter: 10.071147300686963
  frequency_hz: 10.0711473007
  initial_state: [0.2562788805971428, -1.1409411980811965, 93.11028883095965, 24.230489679455896]
  metrics:
    stroke_amplitude_deg: 91.64545649140969
    mean_lift_N: 0.059014123520207656
    mean_lift_gf: 6.017765854823783
    mean_drag_N: 0.03203785082063036
    lift_to_drag: 1.8420125572907116
    lift_coefficient: 1.3142826019323164
    aero_power_W: 0.2507541902668066
    damping_power_W: 0.002285741414373209
    input_power_W: 0.2530492001314934
    rotation_amplitude_deg: 68.94974462159288
    alpha_midstroke_deg: 24.461806673738064
    flip_phase_deg: -18.771261767890707
    flip_duration: 0.133
    floquet_multipliers:
    - [0.20557632246339097, 0.044964344542356025]
    - [0.20557632246339097, -0.044964344542356025]
    - [0.002042155056145865, 0.0]
    - [1.051854741095392e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.662706820948659e-05}
  stable: true
  collocation_multipliers:
  - [0.20557632246339097, 0.044964344542356025]
  - [0.20557632246339097, -0.044964344542356025]
  - [0.002042155056145865, 0.0]
  - [1.051854741095392e-09, 0.0]
  arclength: 26.146470427238263
  newton_iterations: 5
- parameter: 10.088001159393302
  frequency_hz: 10.0880011594
  initial_state: [0.24454684184068734, -1.1443321764284038, 93.41295426531711, 19.137413549540884]
  metrics:
    stroke_amplitude_deg: 91.57794251456109
    mean_lift_N: 0.05910856601602598
    mean_lift_gf: 6.027396309241788
    mean_drag_N: 0.03208987084852101
    lift_to_drag: 1.8419695827086893
    lift_coefficient: 1.3139262332367585
    aero_power_W: 0.2514850603102764
    damping_power_W: 0.0022942203800955913
    input_power_W: 0.253785759032513
    rotation_amplitude_deg: 68.94946507524442
    alpha_midstroke_deg: 24.44849401144181
    flip_phase_deg: -18.81086786911928
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2809765323976964, 0.0]
    - [0.1770423069721189, 0.0]
    - [0.004489813987083861, 0.0]
    - [4.368310801163987e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5526815080953807e-05}
  stable: true
  collocation_multipliers:
  - [0.2809765323976964, 0.0]
  - [0.1770423069721189, 0.0]
  - [0.004489813987083861, 0.0]
  - [4.368310801163987e-10, 0.0]
  arclength: 26.370012344322525
  newton_iterations: 5
- parameter: 10.110927036918378
  frequency_hz: 10.1109270369
  initial_state: [0.22876005858392248, -1.1467592093434604, 93.89947211768268, 3.697620806299852]
  metrics:
    stroke_amplitude_deg: 91.48765745945859
    mean_lift_N: 0.05923439266809831
    mean_lift_gf: 6.040227056956077
    mean_drag_N: 0.0321582934193375
    lift_to_drag: 1.8419631880241303
    lift_coefficient: 1.313347171323168
    aero_power_W: 0.252463519245849
    damping_power_W: 0.002306126499976134
    input_power_W: 0.2547632436903892
    rotation_amplitude_deg: 68.97133739374713
    alpha_midstroke_deg: 24.505440357841394
    flip_phase_deg: -18.869301524326495
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16698875711025896, 0.07491860395826827]
    - [0.16698875711025896, -0.07491860395826827]
    - [0.010082554011429391, 0.0]
    - [2.640529389626406e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5129431322807314e-05}
  stable: true
  collocation_multipliers:
  - [0.16698875711025896, 0.07491860395826827]
  - [0.16698875711025896, -0.07491860395826827]
  - [0.010082554011429391, 0.0]
  - [2.640529389626406e-10, 0.0]
  arclength: 26.660616836532064
  newton_iterations: 6
- parameter: 10.133808392383054
  frequency_hz: 10.1338083924
  initial_state: [0.21292475294918287, -1.1456870724941879, 94.3784510678667, -14.408204097262972]
  metrics:
    stroke_amplitude_deg: 91.39342716536372
    mean_lift_N: 0.05935176616002191
    mean_lift_gf: 6.05219582222491
    mean_drag_N: 0.03221857470125336
    lift_to_drag: 1.8421598941095623
    lift_coefficient: 1.3127164110522838
    aero_power_W: 0.2533748692246215
    damping_power_W: 0.0023172647709509787
    input_power_W: 0.2556980763429798
    rotation_amplitude_deg: 68.97343427841102
    alpha_midstroke_deg: 24.481304728609704
    flip_phase_deg: -18.932367569964562
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.1932794896693829, 0.053840212230784085]
    - [0.1932794896693829, -0.053840212230784085]
    - [0.009941849222770142, 0.0]
    - [2.6546589020375424e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3239703216881033e-05}
  stable: true
  collocation_multipliers:
  - [0.1932794896693829, 0.053840212230784085]
  - [0.1932794896693829, -0.053840212230784085]
  - [0.009941849222770142, 0.0]
  - [2.6546589020375424e-10, 0.0]
  arclength: 26.951221328741603
  newton_iterations: 6
- parameter: 10.155652136833778
  frequency_hz: 10.1556521368
  initial_state: [0.19755268825755623, -1.1412840810543083, 94.73528075885848, -26.81959163513409]
  metrics:
    stroke_amplitude_deg: 91.29258091851095
    mean_lift_N: 0.05944637880133345
    mean_lift_gf: 6.061843626654714
    mean_drag_N: 0.03226961293562099
    lift_to_drag: 1.8421782411809857
    lift_coefficient: 1.3120529814837765
    aero_power_W: 0.25420800989666903
    damping_power_W: 0.0023292003607261504
    input_power_W: 0.2565317065408772
    rotation_amplitude_deg: 68.99023716737578
    alpha_midstroke_deg: 24.475640807663954
    flip_phase_deg: -19.007648874893547
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.6193204083584732, 0.0]
    - [0.14042880626450868, 0.0]
    - [0.02938255578620017, 0.0]
    - [4.3290735569211773e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1454332457342284e-05}
  stable: true
  collocation_multipliers:
  - [0.6193204083584732, 0.0]
  - [0.14042880626450868, 0.0]
  - [0.02938255578620017, 0.0]
  - [4.3290735569211773e-11, 0.0]
  arclength: 27.241825820951142
  newton_iterations: 6
- parameter: 10.179544661111795
  frequency_hz: 10.1795446611
  initial_state: [0.18120407037170805, -1.1358519180519084, 94.94869495487656, -26.026966561193767]
  metrics:
    stroke_amplitude_deg: 91.18933688516213
    mean_lift_N: 0.05955808270983496
    mean_lift_gf: 6.073234255309913
    mean_drag_N: 0.032322840996487856
    lift_to_drag: 1.8426004915937444
    lift_coefficient: 1.3113193213468308
    aero_power_W: 0.2550646546259086
    damping_power_W: 0.002339962664412739
    input_power_W: 0.25742599619313017
    rotation_amplitude_deg: 68.99598570562215
    alpha_midstroke_deg: 24.457535928093964
    flip_phase_deg: -19.075214617499988
    flip_duration: 0.132
    floquet_multipliers:
    - [0.14374005316119232, 0.07741598355444032]
    - [0.14374005316119232, -0.07741598355444032]
    - [0.0047189271698337, 0.0]
    - [8.87438746695969e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.304873293677054e-05}
  stable: true
  collocation_multipliers:
  - [0.14374005316119232, 0.07741598355444032]
  - [0.14374005316119232, -0.07741598355444032]
  - [0.0047189271698337, 0.0]
  - [8.87438746695969e-10, 0.0]
  arclength: 27.53243031316068
  newton_iterations: 7
- parameter: 10.191513331269867
  frequency_hz: 10.1915133313
  initial_state: [0.17225239004718945, -1.1329971965115289, 94.95549500534064, -19.53439689056945]
  metrics:
    stroke_amplitude_deg: 91.11426750253378
    mean_lift_N: 0.059588582800641166
    mean_lift_gf: 6.076344399019152
    mean_drag_N: 0.03234951366516074
    lift_to_drag: 1.8420240692773047
    lift_coefficient: 1.311068846567073
    aero_power_W: 0.2554654097977875
    damping_power_W: 0.0023474895430391374
    input_power_W: 0.25779586315436176
    rotation_amplitude_deg: 69.00905279746101
    alpha_midstroke_deg: 24.521843733426124
    flip_phase_deg: -19.11872661282895
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.16399373265982858, 0.07496047866833586]
    - [0.16399373265982858, -0.07496047866833586]
    - [0.0010751321885841116, 0.0]
    - [3.375005189153431e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.608401801489105e-05}
  stable: true
  collocation_multipliers:
  - [0.16399373265982858, 0.07496047866833586]
  - [0.16399373265982858, -0.07496047866833586]
  - [0.0010751321885841116, 0.0]
  - [3.375005189153431e-09, 0.0]
  arclength: 27.706793008486404
  newton_iterations: 5
- parameter: 10.210104071215602
  frequency_hz: 10.2101040712
  initial_state: [0.15995582329686914, -1.1308254756238225, 95.024554196433, -10.561719969347436]
  metrics:
    stroke_amplitude_deg: 91.03497817728356
    mean_lift_N: 0.05967748390836146
    mean_lift_gf: 6.08540978910856
    mean_drag_N: 0.03238580762345428
    lift_to_drag: 1.8427048231195615
    lift_coefficient: 1.3105275432739636
    aero_power_W: 0.25606601161562675
    damping_power_W: 0.002354242685580364
    input_power_W: 0.2584511390535098
    rotation_amplitude_deg: 69.01087851538743
    alpha_midstroke_deg: 24.499416493384558
    flip_phase_deg: -19.162087983620896
    flip_duration: 0.132
    floquet_multipliers:
    - [0.20994709740617334, 0.008736711458669196]
    - [0.20994709740617334, -0.008736711458669196]
    - [0.006497567539843055, 0.0]
    - [4.045070447818984e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011949938551554068}
  stable: true
  collocation_multipliers:
  - [0.20994709740617334, 0.008736711458669196]
  - [0.20994709740617334, -0.008736711458669196]
  - [0.006497567539843055, 0.0]
  - [4.045070447818984e-10, 0.0]
  arclength: 27.933464512409845
  newton_iterations: 5
- parameter: 10.231710199754984
  frequency_hz: 10.2317101998
  initial_state: [0.14407626340086443, -1.1300780584007724, 95.01787930401848, 3.872238828414655]
  metrics:
    stroke_amplitude_deg: 90.89056216704543
    mean_lift_N: 0.059729142456737605
    mean_lift_gf: 6.0906774950403655
    mean_drag_N: 0.032432723561826346
    lift_to_drag: 1.8416320276919151
    lift_coefficient: 1.3102821055237721
    aero_power_W: 0.25668727051313023
    damping_power_W: 0.0023655690274547647
    input_power_W: 0.2590314854028357
    rotation_amplitude_deg: 69.02359791079
    alpha_midstroke_deg: 24.53114534238606
    flip_phase_deg: -19.2153635947145
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18075591601418764, 0.07186865860882617]
    - [0.18075591601418764, -0.07186865860882617]
    - [0.00035458453935828527, 0.0]
    - [9.642580307083211e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.243838665430372e-05}
  stable: true
  collocation_multipliers:
  - [0.18075591601418764, 0.07186865860882617]
  - [0.18075591601418764, -0.07186865860882617]
  - [0.00035458453935828527, 0.0]
  - [9.642580307083211e-09, 0.0]
  arclength: 28.22813746751032
  newton_iterations: 6
- parameter: 10.255628406403364
  frequency_hz: 10.2556284064
  initial_state: [0.12771401129054522, -1.13238289597437, 95.05777234409598, 18.85050460899618]
  metrics:
    stroke_amplitude_deg: 90.75435266436452
    mean_lift_N: 0.059812831150504765
    mean_lift_gf: 6.099211366828098
    mean_drag_N: 0.03247841341774717
    lift_to_drag: 1.8416180119753405
    lift_coefficient: 1.3099280765449124
    aero_power_W: 0.2573253474101463
    damping_power_W: 0.0023743186411186576
    input_power_W: 0.25970147738923915
    rotation_amplitude_deg: 69.02890430513858
    alpha_midstroke_deg: 24.5362532897457
    flip_phase_deg: -19.255246922676168
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.45142465182196123, 0.0]
    - [0.1458803908454455, 0.0]
    - [6.0221696328173404e-05, 0.0]
    - [3.1645230580388415e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.974692606367269e-06}
  stable: true
  collocation_multipliers:
  - [0.45142465182196123, 0.0]
  - [0.1458803908454455, 0.0]
  - [6.0221696328173404e-05, 0.0]
  - [3.1645230580388415e-08, 0.0]
  arclength: 28.522810422610792
  newton_iterations: 5
- parameter: 10.271310942071606
  frequency_hz: 10.2713109421
  initial_state: [0.11719790758195191, -1.1352631181736448, 95.10542251335606, 27.842851983317555]
  metrics:
    stroke_amplitude_deg: 90.66997152426102
    mean_lift_N: 0.05987116932883096
    mean_lift_gf: 6.105160205455579
    mean_drag_N: 0.03250710198535801
    lift_to_drag: 1.8417873532927787
    lift_coefficient: 1.3096389992569966
    aero_power_W: 0.2577271960041032
    damping_power_W: 0.00237942406723908
    input_power_W: 0.26013757691634354
    rotation_amplitude_deg: 69.03137824517964
    alpha_midstroke_deg: 24.529276893442987
    flip_phase_deg: -19.277524212625796
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.5302896609120181, 0.0]
    - [0.13756609236644593, 0.0]
    - [0.000679423731254911, 0.0]
    - [2.517863437368944e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011900181960718379}
  stable: true
  collocation_multipliers:
  - [0.5302896609120181, 0.0]
  - [0.13756609236644593, 0.0]
  - [0.000679423731254911, 0.0]
  - [2.517863437368944e-09, 0.0]
  arclength: 28.7143478434261
  newton_iterations: 4
- parameter: 10.291374877896267
  frequency_hz: 10.2913748779
  initial_state: [0.10326289045767517, -1.1408061717560607, 95.22122283802287, 33.98123829268974]
  metrics:
    stroke_amplitude_deg: 90.54006511896652
    mean_lift_N: 0.05992569092271911
    mean_lift_gf: 6.110719860780095
    mean_drag_N: 0.03254406899042604
    lift_to_drag: 1.8413705717114943
    lift_coefficient: 1.30947502446048
    aero_power_W: 0.2581808937442641
    damping_power_W: 0.002386636324229781
    input_power_W: 0.2606014952608663
    rotation_amplitude_deg: 69.03598239808161
    alpha_midstroke_deg: 24.522360910746066
    flip_phase_deg: -19.300661463548785
    flip_duration: 0.133
    floquet_multipliers:
    - [0.17756690407848882, 0.08196799240808468]
    - [0.17756690407848882, -0.08196799240808468]
    - [0.0003763242899985312, 0.0]
    - [1.0007216235646868e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000130333835338862}
  stable: true
  collocation_multipliers:
  - [0.17756690407848882, 0.08196799240808468]
  - [0.17756690407848882, -0.08196799240808468]
  - [0.0003763242899985312, 0.0]
  - [1.0007216235646868e-08, 0.0]
  arclength: 28.963346490486
  newton_iterations: 5
- parameter: 10.317927236484422
  frequency_hz: 10.3179272365
  initial_state: [0.08435479021937553, -1.1480021590957417, 95.58432336711022, 21.622483119322492]
  metrics:
    stroke_amplitude_deg: 90.34503944346436
    mean_lift_N: 0.05997588870644665
    mean_lift_gf: 6.115838610172347
    mean_drag_N: 0.03259367148674841
    lift_to_drag: 1.8401084005166772
    lift_coefficient: 1.309470496235867
    aero_power_W: 0.2586917849319944
    damping_power_W: 0.002396494234515648
    input_power_W: 0.2610971834413972
    rotation_amplitude_deg: 69.04432038309314
    alpha_midstroke_deg: 24.493848831933633
    flip_phase_deg: -19.321553874777827
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.5147445089728422, 0.0]
    - [0.1349040611435941, 0.0]
    - [0.007250413375847171, 0.0]
    - [3.008265656146993e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4103297361502184e-05}
  stable: true
  collocation_multipliers:
  - [0.5147445089728422, 0.0]
  - [0.1349040611435941, 0.0]
  - [0.007250413375847171, 0.0]
  - [3.008265656146993e-10, 0.0]
  arclength: 29.28704473166387
  newton_iterations: 5
- parameter: 10.334506630614442
  frequency_hz: 10.3345066306
  initial_state: [0.07261807782982688, -1.1500049141772708, 95.8916013145588, 4.231973495648201]
  metrics:
    stroke_amplitude_deg: 90.22077802508639
    mean_lift_N: 0.06000421709239612
    mean_lift_gf: 6.118727301616364
    mean_drag_N: 0.032621190281589725
    lift_to_drag: 1.8394245143856822
    lift_coefficient: 1.3094885713257958
    aero_power_W: 0.25896956092359513
    damping_power_W: 0.0024021246228560075
    input_power_W: 0.2613724522118818
    rotation_amplitude_deg: 69.04875075644195
    alpha_midstroke_deg: 24.492395581085365
    flip_phase_deg: -19.330883125419497
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.5787231250355602, 0.0]
    - [0.12924085053419385, 0.0]
    - [0.019267336102889075, 0.0]
    - [1.0814800993507132e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.933229665922921e-06}
  stable: true
  collocation_multipliers:
  - [0.5787231250355602, 0.0]
  - [0.12924085053419385, 0.0]
  - [0.019267336102889075, 0.0]
  - [1.0814800993507132e-10, 0.0]
  arclength: 29.497448588429485
  newton_iterations: 4
- parameter: 10.358188401782309
  frequency_hz: 10.3581884018
  initial_state: [0.05603001028981099, -1.148158537631042, 96.30421685634037, -21.837764727777387]
  metrics:
    stroke_amplitude_deg: 90.04759491272794
    mean_lift_N: 0.060045129474361726
    mean_lift_gf: 6.1228992035365515
    mean_drag_N: 0.03265660907634742
    lift_to_drag: 1.8386823118708706
    lift_coefficient: 1.3094186110968518
    aero_power_W: 0.2593380988285832
    damping_power_W: 0.0024098068504457646
    input_power_W: 0.26174902585235216
    rotation_amplitude_deg: 69.05297475729729
    alpha_midstroke_deg: 24.506723196631697
    flip_phase_deg: -19.34496337654597
    flip_duration: 0.134
    floquet_multipliers:
    - [0.15968212921318697, 0.09781204138198556]
    - [0.15968212921318697, -0.09781204138198556]
    - [0.0003271888345279639, 0.0]
    - [1.4552120336457478e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.279570170418432e-06}
  stable: true
  collocation_multipliers:
  - [0.15968212921318697, 0.09781204138198556]
  - [0.15968212921318697, -0.09781204138198556]
  - [0.0003271888345279639, 0.0]
  - [1.4552120336457478e-08, 0.0]
  arclength: 29.770973602224785
  newton_iterations: 6
- parameter: 10.38105712705172
  frequency_hz: 10.3810571271
  initial_state: [0.03974451796878242, -1.1417359842675139, 96.54322883349356, -38.2077360934709]
  metrics:
    stroke_amplitude_deg: 89.8653077346251
    mean_lift_N: 0.06006805893864516
    mean_lift_gf: 6.125237358185023
    mean_drag_N: 0.03268791324428076
    lift_to_drag: 1.8376229308291794
    lift_coefficient: 1.3094498665619372
    aero_power_W: 0.25961276304165026
    damping_power_W: 0.002417092548847761
    input_power_W: 0.26202388250348174
    rotation_amplitude_deg: 69.05718711493958
    alpha_midstroke_deg: 24.526778341589623
    flip_phase_deg: -19.35413335685083
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.4472066749315605, 0.0]
    - [0.13958460048785365, 0.0]
    - [0.009661795518534667, 0.0]
    - [2.917636359451421e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2795964090039234e-05}
  stable: true
  collocation_multipliers:
  - [0.4472066749315605, 0.0]
  - [0.13958460048785365, 0.0]
  - [0.009661795518534667, 0.0]
  - [2.917636359451421e-10, 0.0]
  arclength: 30.044498616020086
  newton_iterations: 5
- parameter: 10.395886298055697
  frequency_hz: 10.3958862981
  initial_state: [0.02978614806662925, -1.137247299873968, 96.59767552973322, -39.16882266074081]
  metrics:
    stroke_amplitude_deg: 89.76626539900094
    mean_lift_N: 0.06009782722255098
    mean_lift_gf: 6.128272878358152
    mean_drag_N: 0.0327021443208748
    lift_to_drag: 1.8377335330939952
    lift_coefficient: 1.3092482000325074
    aero_power_W: 0.2598020914297293
    damping_power_W: 0.002420842576210233
    input_power_W: 0.2622519466417328
    rotation_amplitude_deg: 69.05635663885849
    alpha_midstroke_deg: 24.501529042453004
    flip_phase_deg: -19.36586233693401
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.46164366036434823, 0.0]
    - [0.13907460462609625, 0.0]
    - [0.01046243148721664, 0.0]
    - [2.3270348228083773e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011062886725822007}
  stable: true
  collocation_multipliers:
  - [0.46164366036434823, 0.0]
  - [0.13907460462609625, 0.0]
  - [0.01046243148721664, 0.0]
  - [2.3270348228083773e-10, 0.0]
  arclength: 30.22228987498703
  newton_iterations: 5
- parameter: 10.413201569687288
  frequency_hz: 10.4132015697
  initial_state: [0.016983575240154973, -1.1311985117785244, 96.48351742739054, -30.89529212334557]
  metrics:
    stroke_amplitude_deg: 89.60377558073714
    mean_lift_N: 0.06008965623265959
    mean_lift_gf: 6.12743966927132
    mean_drag_N: 0.032724022705841016
    lift_to_drag: 1.83625518087463
    lift_coefficient: 1.3094566362554678
    aero_power_W: 0.25991383064500506
    damping_power_W: 0.0024270607584259375
    input_power_W: 0.26233112341307013
    rotation_amplitude_deg: 69.06381570377607
    alpha_midstroke_deg: 24.490101592883033
    flip_phase_deg: -19.367283318395366
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.32807634583888423, 0.0]
    - [0.15907755996736345, 0.0]
    - [0.004159261699772781, 0.0]
    - [7.915064390941185e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.723534681580789e-05}
  stable: true
  collocation_multipliers:
  - [0.32807634583888423, 0.0]
  - [0.15907755996736345, 0.0]
  - [0.004159261699772781, 0.0]
  - [7.915064390941185e-10, 0.0]
  arclength: 30.45341851164406
  newton_iterations: 5
- parameter: 10.438110846843445
  frequency_hz: 10.4381108468
  initial_state: [-0.00021051295741386197, -1.1260864987637746, 96.36221987551731, -17.575975182664287]
  metrics:
    stroke_amplitude_deg: 89.40698057229513
    mean_lift_N: 0.06010582521651195
    mean_lift_gf: 6.129088446769483
    mean_drag_N: 0.03274329590946645
    lift_to_drag: 1.8356681435705648
    lift_coefficient: 1.3093099544946813
    aero_power_W: 0.2600929929288972
    damping_power_W: 0.00243391519307641
    input_power_W: 0.2625428298778511
    rotation_amplitude_deg: 69.06479082159463
    alpha_midstroke_deg: 24.53375434465741
    flip_phase_deg: -19.381178248202705
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.40180967521209887, 0.0]
    - [0.1446629666008503, 0.0]
    - [0.0049849213535988765, 0.0]
    - [6.703901875938683e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.064441327495476e-05}
  stable: true
  collocation_multipliers:
  - [0.40180967521209887, 0.0]
  - [0.1446629666008503, 0.0]
  - [0.0049849213535988765, 0.0]
  - [6.703901875938683e-10, 0.0]
  arclength: 30.753885739298198
  newton_iterations: 5
- parameter: 10.452830568715841
  frequency_hz: 10.4528305687
  initial_state: [-0.010755306701484129, -1.124309714069261, 96.25937804277325, -8.325868817449026]
  metrics:
    stroke_amplitude_deg: 89.27290236663981
    mean_lift_N: 0.06009656719433436
    mean_lift_gf: 6.128144391238023
    mean_drag_N: 0.03275456498064945
    lift_to_drag: 1.8347539413159006
    lift_coefficient: 1.3093480496305492
    aero_power_W: 0.26014289784676814
    damping_power_W: 0.0024387652025121063
    input_power_W: 0.26258279585340694
    rotation_amplitude_deg: 69.06831033903254
    alpha_midstroke_deg: 24.498927426161984
    flip_phase_deg: -19.386929689179723
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.42902261925475543, 0.0]
    - [0.14401425467852963, 0.0]
    - [0.003987647273105269, 0.0]
    - [6.92694289667463e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.314083575081612e-06}
  stable: true
  collocation_multipliers:
  - [0.42902261925475543, 0.0]
  - [0.14401425467852963, 0.0]
  - [0.003987647273105269, 0.0]
  - [6.92694289667463e-10, 0.0]
  arclength: 30.949189437273386
  newton_iterations: 4
- parameter: 10.472736335978473
  frequency_hz: 10.472736336
  initial_state: [-0.0247259731738933, -1.123954079198562, 96.13263196360464, 4.494218368025051]
  metrics:
    stroke_amplitude_deg: 89.09726085201301
    mean_lift_N: 0.06008632956470293
    mean_lift_gf: 6.12710044354626
    mean_drag_N: 0.0327642749124627
    lift_to_drag: 1.833897735421809
    lift_coefficient: 1.3093001027364861
    aero_power_W: 0.26018995575158715
    damping_power_W: 0.0024449103531625034
    input_power_W: 0.26263399124110864
    rotation_amplitude_deg: 69.07256707734417
    alpha_midstroke_deg: 24.518392861807477
    flip_phase_deg: -19.398442684066246
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.3467965617651767, 0.0]
    - [0.1522950533743157, 0.0]
    - [0.0033943076122439617, 0.0]
    - [1.2135008529390603e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.331113527533629e-06}
  stable: true
  collocation_multipliers:
  - [0.3467965617651767, 0.0]
  - [0.1522950533743157, 0.0]
  - [0.0033943076122439617, 0.0]
  - [1.2135008529390603e-09, 0.0]
  arclength: 31.203084244641133
  newton_iterations: 5
- parameter: 10.499450047579261
  frequency_hz: 10.4994500476
  initial_state: [-0.04333116020080479, -1.1272214264667488, 95.95318476539235, 23.28060232822515]
  metrics:
    stroke_amplitude_deg: 88.85567278764445
    mean_lift_N: 0.060061237144638305
    mean_lift_gf: 6.124541728789985
    mean_drag_N: 0.032770112779591326
    lift_to_drag: 1.832805323210344
    lift_coefficient: 1.309192239372433
    aero_power_W: 0.2601740320441446
    damping_power_W: 0.002452662662558024
    input_power_W: 0.26263730124051626
    rotation_amplitude_deg: 69.07319340256433
    alpha_midstroke_deg: 24.510714892709185
    flip_phase_deg: -19.416560198238095
    flip_duration: 0.136
    floquet_multipliers:
    - [0.3535070286999057, 0.0]
    - [0.15043542203727045, 0.0]
    - [0.00153335296627447, 0.0]
    - [2.830441007418177e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.038471977729319e-05}
  stable: true
  collocation_multipliers:
  - [0.3535070286999057, 0.0]
  - [0.15043542203727045, 0.0]
  - [0.00153335296627447, 0.0]
  - [2.830441007418177e-09, 0.0]
  arclength: 31.533147494219204
  newton_iterations: 6
- parameter: 10.525573625335433
  frequency_hz: 10.5255736253
  initial_state: [-0.06170794073602726, -1.1351465978622355, 95.76544697396302, 43.21103794578632]
  metrics:
    stroke_amplitude_deg: 88.60586073017994
    mean_lift_N: 0.060015162875732886
    mean_lift_gf: 6.119843460889589
    mean_drag_N: 0.03276879400946778
    lift_to_drag: 1.8314730428709982
    lift_coefficient: 1.3090526550941477
    aero_power_W: 0.2600793844761192
    damping_power_W: 0.0024613430501683954
    input_power_W: 0.26254117240993213
    rotation_amplitude_deg: 69.07852079432716
    alpha_midstroke_deg: 24.50572512742693
    flip_phase_deg: -19.44223710886077
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.25774556166845686, 0.0]
    - [0.1723456912663044, 0.0]
    - [0.0004999788834004041, 0.0]
    - [1.1229305794640027e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6945290539758604e-06}
  stable: true
  collocation_multipliers:
  - [0.25774556166845686, 0.0]
  - [0.1723456912663044, 0.0]
  - [0.0004999788834004041, 0.0]
  - [1.1229305794640027e-08, 0.0]
  arclength: 31.863210743797275
  newton_iterations: 6
- parameter: 10.5512252572005
  frequency_hz: 10.5512252572
  initial_state: [-0.0798280451952379, -1.1465391082228946, 95.7992817406712, 44.94325753988453]
  metrics:
    stroke_amplitude_deg: 88.3489727874724
    mean_lift_N: 0.059948498519696185
    mean_lift_gf: 6.113045588421753
    mean_drag_N: 0.032757289998985736
    lift_to_drag: 1.8300811367958818
    lift_coefficient: 1.3088265093661842
    aero_power_W: 0.2599037046312628
    damping_power_W: 0.0024706580484629096
    input_power_W: 0.2623545014311225
    rotation_amplitude_deg: 69.08542851990516
    alpha_midstroke_deg: 24.5162810203776
    flip_phase_deg: -19.478835065972294
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.46356629930876386, 0.0]
    - [0.13840285229487737, 0.0]
    - [1.2839069705337897e-05, 0.0]
    - [3.2981518360826015e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.570386059647074e-05}
  stable: true
  collocation_multipliers:
  - [0.46356629930876386, 0.0]
  - [0.13840285229487737, 0.0]
  - [1.2839069705337897e-05, 0.0]
  - [3.2981518360826015e-07, 0.0]
  arclength: 32.19327399337534
  newton_iterations: 6
- parameter: 10.57707436470946
  frequency_hz: 10.5770743647
  initial_state: [-0.09772159210004326, -1.1540819523151449, 96.17115406699865, 14.263085215732449]
  metrics:
    stroke_amplitude_deg: 88.09999214108194
    mean_lift_N: 0.05987921231626832
    mean_lift_gf: 6.105980361924645
    mean_drag_N: 0.03273223506583854
    lift_to_drag: 1.8293652173713644
    lift_coefficient: 1.308295341617697
    aero_power_W: 0.25967368075285957
    damping_power_W: 0.0024793089046817375
    input_power_W: 0.26215947367642
    rotation_amplitude_deg: 69.08385683913869
    alpha_midstroke_deg: 24.58968042135925
    flip_phase_deg: -19.534406225822664
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3380018568710975, 0.0]
    - [0.14789019249337315, 0.0]
    - [0.002279072120333756, 0.0]
    - [2.5815160055218623e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4733109155928127e-05}
  stable: true
  collocation_multipliers:
  - [0.3380018568710975, 0.0]
  - [0.14789019249337315, 0.0]
  - [0.002279072120333756, 0.0]
  - [2.5815160055218623e-09, 0.0]
  arclength: 32.52333724295341
  newton_iterations: 6
- parameter: 10.601827319029391
  frequency_hz: 10.601827319
  initial_state: [-0.11511243717089958, -1.1523833026664743, 96.58032324326841, -28.3941371502025]
  metrics:
    stroke_amplitude_deg: 87.85407687450582
    mean_lift_N: 0.05979150810709152
    mean_lift_gf: 6.097037021520246
    mean_drag_N: 0.03269687566373486
    lift_to_drag: 1.8286612067160954
    lift_coefficient: 1.3075755368090107
    aero_power_W: 0.2593939351122315
    damping_power_W: 0.0024892761075459
    input_power_W: 0.26189942275175815
    rotation_amplitude_deg: 69.0933937787433
    alpha_midstroke_deg: 24.5733326194556
    flip_phase_deg: -19.611986728437063
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.10638387088631589, 0.03974367869305939]
    - [0.10638387088631589, -0.03974367869305939]
    - [-0.000890135953721413, 0.0]
    - [-2.290585074535505e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.18998385349359e-05}
  stable: true
  collocation_multipliers:
  - [0.10638387088631589, 0.03974367869305939]
  - [0.10638387088631589, -0.03974367869305939]
  - [-0.000890135953721413, 0.0]
  - [-2.290585074535505e-08, 0.0]
  arclength: 32.85340049253148
  newton_iterations: 7
- parameter: 10.614784209876973
  frequency_hz: 10.6147842099
  initial_state: [-0.12495278235728942, -1.146299247356684, 96.70404336287214, -49.485451191547156]
  metrics:
    stroke_amplitude_deg: 87.69945769635757
    mean_lift_N: 0.05970117767061627
    mean_lift_gf: 6.087825880460327
    mean_drag_N: 0.032662266126262135
    lift_to_drag: 1.8278332997419755
    lift_coefficient: 1.3070112150833821
    aero_power_W: 0.2591688256140141
    damping_power_W: 0.002497872048936229
    input_power_W: 0.26164054533913994
    rotation_amplitude_deg: 69.10301974727685
    alpha_midstroke_deg: 24.534213694373552
    flip_phase_deg: -19.691959657328397
    flip_duration: 0.136
    floquet_multipliers:
    - [0.6782010183034336, 0.0]
    - [0.13435617745420766, 0.0]
    - [0.02382759864808845, 0.0]
    - [1.5320162779979402e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.995516473373326e-05}
  stable: true
  collocation_multipliers:
  - [0.6782010183034336, 0.0]
  - [0.13435617745420766, 0.0]
  - [0.02382759864808845, 0.0]
  - [1.5320162779979402e-10, 0.0]
  arclength: 33.05143844227832
  newton_iterations: 6
- parameter: 10.628068239655596
  frequency_hz: 10.6280682397
  initial_state: [-0.13429172667974917, -1.1391943616565914, 96.69324223219519, -56.75407737773402]
  metrics:
    stroke_amplitude_deg: 87.56744458976254
    mean_lift_N: 0.05963681305389572
    mean_lift_gf: 6.081262516139121
    mean_drag_N: 0.03262554427495987
    lift_to_drag: 1.8279177981305594
    lift_coefficient: 1.306270073394326
    aero_power_W: 0.2589747184591509
    damping_power_W: 0.0025043564384536875
    input_power_W: 0.261471582324442
    rotation_amplitude_deg: 69.10599085213903
    alpha_midstroke_deg: 24.57725933422056
    flip_phase_deg: -19.771406059913105
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.32029917643432954, 0.0]
    - [0.13589722555386152, 0.0]
    - [0.021627838908583066, 0.0]
    - [3.61703223861114e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.865540146255039e-05}
  stable: true
  collocation_multipliers:
  - [0.32029917643432954, 0.0]
  - [0.13589722555386152, 0.0]
  - [0.021627838908583066, 0.0]
  - [3.61703223861114e-10, 0.0]
  arclength: 33.24947639202516
  newton_iterations: 5
- parameter: 10.644462347181339
  frequency_hz: 10.6444623472
  initial_state: [-0.1460444037869778, -1.1297214499191888, 96.46213382309926, -50.32675949037166]
  metrics:
    stroke_amplitude_deg: 87.38861358964178
    mean_lift_N: 0.05953474620868807
    mean_lift_gf: 6.070854594452547
    mean_drag_N: 0.032573891664744926
    lift_to_drag: 1.8276829437952349
    lift_coefficient: 1.3053468301448332
    aero_power_W: 0.25867363311789493
    damping_power_W: 0.0025132162054852776
    input_power_W: 0.2611806665407417
    rotation_amplitude_deg: 69.11064506026516
    alpha_midstroke_deg: 24.608094900035823
    flip_phase_deg: -19.883537649361116
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.28247808567570865, 0.0]
    - [0.14731612788999873, 0.0]
    - [0.017135744057031277, 0.0]
    - [5.344179462771543e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3672436097270335e-05}
  stable: true
  collocation_multipliers:
  - [0.28247808567570865, 0.0]
  - [0.14731612788999873, 0.0]
  - [0.017135744057031277, 0.0]
  - [5.344179462771543e-10, 0.0]
  arclength: 33.50692572669605
  newton_iterations: 6
- parameter: 10.661822745201949
  frequency_hz: 10.6618227452
  initial_state: [-0.15827420975065018, -1.121671778835246, 96.17594578190338, -40.13999364496759]
  metrics:
    stroke_amplitude_deg: 87.18730182765259
    mean_lift_N: 0.05942960179672235
    mean_lift_gf: 6.060132848294
    mean_drag_N: 0.03252847067055041
    lift_to_drag: 1.8270026401987238
    lift_coefficient: 1.3048061643036233
    aero_power_W: 0.2582895652797983
    damping_power_W: 0.0025202020040802696
    input_power_W: 0.26080118933018903
    rotation_amplitude_deg: 69.11483338397085
    alpha_midstroke_deg: 24.577772341694196
    flip_phase_deg: -19.963052029295543
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.2626159871305059, 0.0]
    - [0.16666645437221445, 0.0]
    - [0.0012830288626676475, 0.0]
    - [7.17686701947958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.289077673135985e-05}
  stable: true
  collocation_multipliers:
  - [0.2626159871305059, 0.0]
  - [0.16666645437221445, 0.0]
  - [0.0012830288626676475, 0.0]
  - [7.17686701947958e-09, 0.0]
  arclength: 33.76437506136695
  newton_iterations: 5
- parameter: 10.68803250647665
  frequency_hz: 10.6880325065
  initial_state: [-0.1760062853967737, -1.1138451635048294, 95.7836741359389, -24.99692832646885]
  metrics:
    stroke_amplitude_deg: 86.88659469985946
    mean_lift_N: 0.05929954893501377
    mean_lift_gf: 6.046871147131157
    mean_drag_N: 0.032479023420502275
    lift_to_drag: 1.8257799246999873
    lift_coefficient: 1.3045564491609034
    aero_power_W: 0.25765787661271333
    damping_power_W: 0.0025260965751171733
    input_power_W: 0.2602009555081548
    rotation_amplitude_deg: 69.11407732587573
    alpha_midstroke_deg: 24.599980908805797
    flip_phase_deg: -20.010890488473148
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.20308501599995538, 0.03829528244304056]
    - [0.20308501599995538, -0.03829528244304056]
    - [0.0003413587916419011, 0.0]
    - [3.0718473465431084e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.526617202898624e-05}
  stable: true
  collocation_multipliers:
  - [0.20308501599995538, 0.03829528244304056]
  - [0.20308501599995538, -0.03829528244304056]
  - [0.0003413587916419011, 0.0]
  - [3.0718473465431084e-08, 0.0]
  arclength: 34.099059196439114
  newton_iterations: 6
- parameter: 10.700194868562432
  frequency_hz: 10.7001948686
  initial_state: [-0.18458893786878394, -1.111281348652324, 95.55709966926541, -16.73965798312305]
  metrics:
    stroke_amplitude_deg: 86.72051365033253
    mean_lift_N: 0.059217116952778544
    mean_lift_gf: 6.038465424255841
    mean_drag_N: 0.03245728580138192
    lift_to_drag: 1.8244629977734392
    lift_coefficient: 1.3047664276948536
    aero_power_W: 0.2572714917648161
    damping_power_W: 0.0025288885722578106
    input_power_W: 0.2597922349633557
    rotation_amplitude_deg: 69.11591590308045
    alpha_midstroke_deg: 24.61993755669138
    flip_phase_deg: -20.015293082664872
    flip_duration: 0.136
    floquet_multipliers:
    - [0.2900765454152606, 0.0]
    - [0.17182896544332185, 0.0]
    - [0.0029692232237414425, 0.0]
    - [3.1145282326683885e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.135341485242561e-05}
  stable: true
  collocation_multipliers:
  - [0.2900765454152606, 0.0]
  - [0.17182896544332185, 0.0]
  - [0.0029692232237414425, 0.0]
  - [3.1145282326683885e-09, 0.0]
  arclength: 34.2664012639752
  newton_iterations: 5
- parameter: 10.717226724254846
  frequency_hz: 10.7172267243
  initial_state: [-0.1958559904787484, -1.1095704901473342, 95.30113978797728, -6.067437061224042]
  metrics:
    stroke_amplitude_deg: 86.51810631649319
    mean_lift_N: 0.05913178679644181
    mean_lift_gf: 6.0297641698685895
    mean_drag_N: 0.03242852878598344
    lift_to_drag: 1.8234495677152116
    lift_coefficient: 1.3048323832787518
    aero_power_W: 0.25678795038312907
    damping_power_W: 0.0025311327341904716
    input_power_W: 0.25933214984675634
    rotation_amplitude_deg: 69.11391698290743
    alpha_midstroke_deg: 24.580860449981607
    flip_phase_deg: -20.019162986068878
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.17859012478800185, 0.08053289148454652]
    - [0.17859012478800185, -0.08053289148454652]
    - [-3.563368984919705e-06, 4.1195436513550705e-07]
    - [-3.563368984919705e-06, -4.1195436513550705e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.038607609786208e-05}
  stable: true
  collocation_multipliers:
  - [0.17859012478800185, 0.08053289148454652]
  - [0.17859012478800185, -0.08053289148454652]
  - [-3.563368984919705e-06, 4.1195436513550705e-07]
  - [-3.563368984919705e-06, -4.1195436513550705e-07]
  arclength: 34.4839459517721
  newton_iterations: 5
- parameter: 10.741533368404516
  frequency_hz: 10.7415333684
  initial_state: [-0.2122431350008037, -1.1100365314648146, 94.87928495395253, 11.225816950696807]
  metrics:
    stroke_amplitude_deg: 86.19539847622873
    mean_lift_N: 0.058978951653242094
    mean_lift_gf: 6.0141793225252345
    mean_drag_N: 0.03238546619980377
    lift_to_drag: 1.8211549368895439
    lift_coefficient: 1.3052956557895536
    aero_power_W: 0.25595717824546965
    damping_power_W: 0.0025343192807370913
    input_power_W: 0.25849463507842
    rotation_amplitude_deg: 69.11024420593235
    alpha_midstroke_deg: 24.576223023750856
    flip_phase_deg: -20.00542264279984
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.18802930219216152, 0.07181561754112248]
    - [0.18802930219216152, -0.07181561754112248]
    - [4.042269516199916e-06, 0.0]
    - [3.2363782365223105e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2137784648125127e-05}
  stable: true
  collocation_multipliers:
  - [0.18802930219216152, 0.07181561754112248]
  - [0.18802930219216152, -0.07181561754112248]
  - [4.042269516199916e-06, 0.0]
  - [3.2363782365223105e-06, 0.0]
  arclength: 34.76675404590808
  newton_iterations: 6
- parameter: 10.76488062660736
  frequency_hz: 10.7648806266
  initial_state: [-0.22806369572009788, -1.1144488714817324, 94.45113480839613, 29.39779589413807]
  metrics:
    stroke_amplitude_deg: 85.86961884567297
    mean_lift_N: 0.058812425603334134
    mean_lift_gf: 5.997198391227803
    mean_drag_N: 0.03234072059432762
    lift_to_drag: 1.8185255158986626
    lift_coefficient: 1.3058225249412925
    aero_power_W: 0.2550680860143189
    damping_power_W: 0.0025377736376703463
    input_power_W: 0.25758004426215786
    rotation_amplitude_deg: 69.11129391757589
    alpha_midstroke_deg: 24.632798279757115
    flip_phase_deg: -19.987322115027304
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.591312242805872, 0.0]
    - [0.13735607499208716, 0.0]
    - [0.04380875232513759, 0.0]
    - [1.5891775347355735e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010022278668886224}
  stable: true
  collocation_multipliers:
  - [0.591312242805872, 0.0]
  - [0.13735607499208716, 0.0]
  - [0.04380875232513759, 0.0]
  - [1.5891775347355735e-10, 0.0]
  arclength: 35.04956214004406
  newton_iterations: 6
- parameter: 10.78961726951547
  frequency_hz: 10.7896172695
  initial_state: [-0.2440631326655676, -1.1227633689171512, 94.05330890530625, 48.345938791114975]
  metrics:
    stroke_amplitude_deg: 85.55160476192937
    mean_lift_N: 0.05865644620103046
    mean_lift_gf: 5.981292918685837
    mean_drag_N: 0.032285585976561074
    lift_to_drag: 1.8167998017323983
    lift_coefficient: 1.3060503447953211
    aero_power_W: 0.25414645408673253
    damping_power_W: 0.002540199559472134
    input_power_W: 0.25668979719173934
    rotation_amplitude_deg: 69.10516278701452
    alpha_midstroke_deg: 24.60274995852066
    flip_phase_deg: -19.977389392129695
    flip_duration: 0.139
    floquet_multipliers:
    - [0.5757893542574182, 0.0]
    - [0.13925651125902083, 0.0]
    - [0.022937958036095545, 0.0]
    - [3.3109335869389196e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.224647636590799e-05}
  stable: true
  collocation_multipliers:
  - [0.5757893542574182, 0.0]
  - [0.13925651125902083, 0.0]
  - [0.022937958036095545, 0.0]
  - [3.3109335869389196e-10, 0.0]
  arclength: 35.33237023418004
  newton_iterations: 6
- parameter: 10.813081073233478
  frequency_hz: 10.8130810732
  initial_state: [-0.25926800883581397, -1.1350741884810185, 93.65412333737446, 67.92304667207512]
  metrics:
    stroke_amplitude_deg: 85.23436411544628
    mean_lift_N: 0.05848669133019621
    mean_lift_gf: 5.96398273928367
    mean_drag_N: 0.03222626417914166
    lift_to_drag: 1.8148765555038033
    lift_coefficient: 1.3062949719685788
    aero_power_W: 0.25317526781145294
    damping_power_W: 0.0025427960184253324
    input_power_W: 0.25573732303913566
    rotation_amplitude_deg: 69.09912711755759
    alpha_midstroke_deg: 24.638819050687754
    flip_phase_deg: -19.969091485795975
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.32336149242123763, 0.0]
    - [0.16138113746460914, 0.0]
    - [0.0036124430852087154, 0.0]
    - [3.6672037060876802e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.530855890922854e-05}
  stable: true
  collocation_multipliers:
  - [0.32336149242123763, 0.0]
  - [0.16138113746460914, 0.0]
  - [0.0036124430852087154, 0.0]
  - [3.6672037060876802e-09, 0.0]
  arclength: 35.61517832831602
  newton_iterations: 6
- parameter: 10.83419531647718
  frequency_hz: 10.8341953165
  initial_state: [-0.27342714026708387, -1.149726300289088, 93.49213937590865, 66.54765553047497]
  metrics:
    stroke_amplitude_deg: 84.91476798389239
    mean_lift_N: 0.05829177163433373
    mean_lift_gf: 5.944106461873701
    mean_drag_N: 0.03216520499512747
    lift_to_drag: 1.8122617792476072
    lift_coefficient: 1.30665233838376
    aero_power_W: 0.2521596183396525
    damping_power_W: 0.0025467996203710295
    input_power_W: 0.2546909559404311
    rotation_amplitude_deg: 69.09795590958555
    alpha_midstroke_deg: 24.67010974141245
    flip_phase_deg: -19.96439907694873
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5619042950697455, 0.0]
    - [0.14064282603269856, 0.0]
    - [0.007605534503762092, 0.0]
    - [1.2523969952999257e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.070894639866967e-05}
  stable: true
  collocation_multipliers:
  - [0.5619042950697455, 0.0]
  - [0.14064282603269856, 0.0]
  - [0.007605534503762092, 0.0]
  - [1.2523969952999257e-09, 0.0]
  arclength: 35.897986422452
  newton_iterations: 6
- parameter: 10.85694599054957
  frequency_hz: 10.8569459905
  initial_state: [-0.287962030417885, -1.159999410312439, 93.7198219018533, 28.739026983449026]
  metrics:
    stroke_amplitude_deg: 84.60625746497182
    mean_lift_N: 0.05810830287822598
    mean_lift_gf: 5.925397855355905
    mean_drag_N: 0.03209093053688711
    lift_to_drag: 1.8107391062229576
    lift_coefficient: 1.3065632508406957
    aero_power_W: 0.2511289868978802
    damping_power_W: 0.002550248327005728
    input_power_W: 0.25369148449410495
    rotation_amplitude_deg: 69.09475503869943
    alpha_midstroke_deg: 24.620612376988817
    flip_phase_deg: -19.980146580339042
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5161766161569662, 0.0]
    - [0.1423038410292487, 0.0]
    - [0.0012985665907405439, 0.0]
    - [8.58407562953042e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.828411660498601e-05}
  stable: true
  collocation_multipliers:
  - [0.5161766161569662, 0.0]
  - [0.1423038410292487, 0.0]
  - [0.0012985665907405439, 0.0]
  - [8.58407562953042e-09, 0.0]
  arclength: 36.18079451658798
  newton_iterations: 6
- parameter: 10.877322183921695
  frequency_hz: 10.8773221839
  initial_state: [-0.30160037804480666, -1.1601558571522699, 94.03146315409764, -27.465266179073225]
  metrics:
    stroke_amplitude_deg: 84.30007734397005
    mean_lift_N: 0.057898019088192566
    mean_lift_gf: 5.903954876353552
    mean_drag_N: 0.03200944060196658
    lift_to_drag: 1.8087794725358448
    lift_coefficient: 1.3064005219515307
    aero_power_W: 0.25007397709154494
    damping_power_W: 0.002555796805844227
    input_power_W: 0.25262412768089093
    rotation_amplitude_deg: 69.095463603557
    alpha_midstroke_deg: 24.643659247198304
    flip_phase_deg: -20.016477833839165
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.2804182923452927, 0.0]
    - [0.1545325405437199, 0.0]
    - [0.0001761880606940635, 0.0]
    - [1.1736334601096745e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.235026618427063e-05}
  stable: true
  collocation_multipliers:
  - [0.2804182923452927, 0.0]
  - [0.1545325405437199, 0.0]
  - [0.0001761880606940635, 0.0]
  - [1.1736334601096745e-07, 0.0]
  arclength: 36.46360261072396
  newton_iterations: 6
- parameter: 10.896852173955617
  frequency_hz: 10.896852174
  initial_state: [-0.3146590956136982, -1.1495920378100706, 94.16754873938932, -72.51444486517003]
  metrics:
    stroke_amplitude_deg: 84.01265153092638
    mean_lift_N: 0.05768170577995141
    mean_lift_gf: 5.881897057603912
    mean_drag_N: 0.03191364081972463
    lift_to_drag: 1.807431063907334
    lift_coefficient: 1.3057473828025712
    aero_power_W: 0.24903705075941615
    damping_power_W: 0.002562670404060186
    input_power_W: 0.2515975783372961
    rotation_amplitude_deg: 69.09164162810555
    alpha_midstroke_deg: 24.666431814594915
    flip_phase_deg: -20.095690054983486
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5217186397977853, 0.0]
    - [0.13582665626062626, 0.0]
    - [0.010639469816998691, 0.0]
    - [1.2897275816717579e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.516879194044508e-06}
  stable: true
  collocation_multipliers:
  - [0.5217186397977853, 0.0]
  - [0.13582665626062626, 0.0]
  - [0.010639469816998691, 0.0]
  - [1.2897275816717579e-09, 0.0]
  arclength: 36.74641070485994
  newton_iterations: 6
- parameter: 10.914763132690226
  frequency_hz: 10.9147631327
  initial_state: [-0.32665301935577523, -1.1337749688082528, 93.91187013754406, -83.12546261207078]
  metrics:
    stroke_amplitude_deg: 83.76013670585395
    mean_lift_N: 0.057463725083229375
    mean_lift_gf: 5.859669212547544
    mean_drag_N: 0.03180004482042775
    lift_to_drag: 1.8070328330580137
    lift_coefficient: 1.3043764863827412
    aero_power_W: 0.24809224789302092
    damping_power_W: 0.002572097814402505
    input_power_W: 0.25067682214995446
    rotation_amplitude_deg: 69.0989532940552
    alpha_midstroke_deg: 24.65656920349137
    flip_phase_deg: -20.24132955512786
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.5357371676409505, 0.0]
    - [0.1224533367949469, 0.0]
    - [0.054665142895030654, 0.0]
    - [2.9764402300128267e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9771025593933624e-05}
  stable: true
  collocation_multipliers:
  - [0.5357371676409505, 0.0]
  - [0.1224533367949469, 0.0]
  - [0.054665142895030654, 0.0]
  - [2.9764402300128267e-10, 0.0]
  arclength: 37.02921879899592
  newton_iterations: 6
- parameter: 10.929399253836038
  frequency_hz: 10.9293992538
  initial_state: [-0.3368315687021768, -1.1184556898282012, 93.44098478362312, -74.88004978000963]
  metrics:
    stroke_amplitude_deg: 83.53185999277666
    mean_lift_N: 0.05722266030266744
    mean_lift_gf: 5.835087446035847
    mean_drag_N: 0.03166749971960731
    lift_to_drag: 1.8069838417725586
    lift_coefficient: 1.3025179875445412
    aero_power_W: 0.24722265209808772
    damping_power_W: 0.0025843511190093314
    input_power_W: 0.24980446895069203
    rotation_amplitude_deg: 69.11124574331451
    alpha_midstroke_deg: 24.649312645732312
    flip_phase_deg: -20.463405166655598
    flip_duration: 0.138
    floquet_multipliers:
    - [0.23113401265358013, 0.0]
    - [0.12842483422267048, 0.0]
    - [0.00012977705238211696, 0.0]
    - [3.0098010705804437e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.014500027028882e-05}
  stable: true
  collocation_multipliers:
  - [0.23113401265358013, 0.0]
  - [0.12842483422267048, 0.0]
  - [0.00012977705238211696, 0.0]
  - [3.0098010705804437e-07, 0.0]
  arclength: 37.3120268931319
  newton_iterations: 6
- parameter: 10.949331032313982
  frequency_hz: 10.9493310323
  initial_state: [-0.34955132809460726, -1.1039768316616938, 92.86012066664125, -64.72496507908232]
  metrics:
    stroke_amplitude_deg: 83.20658585774507
    mean_lift_N: 0.056969873272352034
    mean_lift_gf: 5.809310342711531
    mean_drag_N: 0.03155759453962665
    lift_to_drag: 1.805266659371498
    lift_coefficient: 1.3021686870488665
    aero_power_W: 0.24597333018801304
    damping_power_W: 0.0025886464711608534
    input_power_W: 0.2485580359548378
    rotation_amplitude_deg: 69.11115717223034
    alpha_midstroke_deg: 24.69482805589752
    flip_phase_deg: -20.548216535583947
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.4380302821016797, 0.0]
    - [0.161359116255168, 0.0]
    - [0.0017625431165857735, 0.0]
    - [1.0582725281033493e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.585426245002335e-05}
  stable: true
  collocation_multipliers:
  - [0.4380302821016797, 0.0]
  - [0.161359116255168, 0.0]
  - [0.0017625431165857735, 0.0]
  - [1.0582725281033493e-08, 0.0]
  arclength: 37.59483498726788
  newton_iterations: 6
- parameter: 10.971753382026499
  frequency_hz: 10.971753382
  initial_state: [-0.36322635850819207, -1.0916452587999195, 92.23390742955407, -53.53478067142613]
  metrics:
    stroke_amplitude_deg: 82.83498154197594
    mean_lift_N: 0.0567185093732543
    mean_lift_gf: 5.7836783583848
    mean_drag_N: 0.031464923649788985
    lift_to_drag: 1.802594851477883
    lift_coefficient: 1.3027399928664034
    aero_power_W: 0.24451849660133745
    damping_power_W: 0.002588126085891964
    input_power_W: 0.24711117244520137
    rotation_amplitude_deg: 69.10087798510305
    alpha_midstroke_deg: 24.67797111371373
    flip_phase_deg: -20.537758882790264
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.44396833738393016, 0.0]
    - [0.16128475709617243, 0.0]
    - [0.02339560715060017, 0.0]
    - [8.072610478945959e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8411785784216995e-05}
  stable: true
  collocation_multipliers:
  - [0.44396833738393016, 0.0]
  - [0.16128475709617243, 0.0]
  - [0.02339560715060017, 0.0]
  - [8.072610478945959e-10, 0.0]
  arclength: 37.87764308140386
  newton_iterations: 6
- parameter: 10.9947267506485
  frequency_hz: 10.9947267506
  initial_state: [-0.37705398277241203, -1.0814335427499528, 91.56730974401852, -41.16884000583381]
  metrics:
    stroke_amplitude_deg: 82.43568395349827
    mean_lift_N: 0.05645108958794236
    mean_lift_gf: 5.756409129309434
    mean_drag_N: 0.03137348498252156
    lift_to_drag: 1.7993247998872854
    lift_coefficient: 1.3037236026997696
    aero_power_W: 0.24293290945355953
    damping_power_W: 0.0025864900324411395
    input_power_W: 0.2455135716569014
    rotation_amplitude_deg: 69.0932534279238
    alpha_midstroke_deg: 24.689788318636968
    flip_phase_deg: -20.491686670166303
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.45333224465419897, 0.0]
    - [0.15765902474354823, 0.0]
    - [0.05890876479757417, 0.0]
    - [3.61117515713787e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3737299164061206e-05}
  stable: true
  collocation_multipliers:
  - [0.45333224465419897, 0.0]
  - [0.15765902474354823, 0.0]
  - [0.05890876479757417, 0.0]
  - [3.61117515713787e-10, 0.0]
  arclength: 38.16045117553984
  newton_iterations: 6
- parameter: 11.018892434449048
  frequency_hz: 11.0188924344
  initial_state: [-0.3912753767196741, -1.0741405227847944, 90.89192135023538, -27.493307740908154]
  metrics:
    stroke_amplitude_deg: 82.03037439655374
    mean_lift_N: 0.056175254127669674
    mean_lift_gf: 5.728281740214006
    mean_drag_N: 0.031273082760424974
    lift_to_drag: 1.7962813118877283
    lift_coefficient: 1.3044647336783977
    aero_power_W: 0.2412599021113144
    damping_power_W: 0.002584577071244214
    input_power_W: 0.2438602539417152
    rotation_amplitude_deg: 69.0813884395131
    alpha_midstroke_deg: 24.69965194777907
    flip_phase_deg: -20.450195308898724
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.3447519433884143, 0.0]
    - [0.17284386966052004, 0.0]
    - [0.006908851713113065, 0.0]
    - [4.18883313843485e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.468770085165599e-05}
  stable: true
  collocation_multipliers:
  - [0.3447519433884143, 0.0]
  - [0.17284386966052004, 0.0]
  - [0.006908851713113065, 0.0]
  - [4.18883313843485e-09, 0.0]
  arclength: 38.44325926967582
  newton_iterations: 5
- parameter: 11.03327753581502
  frequency_hz: 11.0332775358
  initial_state: [-0.3997433612237527, -1.071019791875779, 90.46076029565519, -18.582800888570937]
  metrics:
    stroke_amplitude_deg: 81.77211302948685
    mean_lift_N: 0.05599389066619688
    mean_lift_gf: 5.709787814003445
    mean_drag_N: 0.03121104843004291
    lift_to_drag: 1.7940406837566751
    lift_coefficient: 1.3050696500592298
    aero_power_W: 0.24019018380429236
    damping_power_W: 0.00258364417308332
    input_power_W: 0.24278122619949327
    rotation_amplitude_deg: 69.07552793221562
    alpha_midstroke_deg: 24.733930574733083
    flip_phase_deg: -20.417474826164625
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.4097471371080883, 0.0]
    - [0.16362078692370563, 0.0]
    - [0.029637329344454247, 0.0]
    - [8.918433409383541e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.047279327733551e-05}
  stable: true
  collocation_multipliers:
  - [0.4097471371080883, 0.0]
  - [0.16362078692370563, 0.0]
  - [0.029637329344454247, 0.0]
  - [8.918433409383541e-10, 0.0]
  arclength: 38.62708453086421
  newton_iterations: 5
- parameter: 11.051892461181989
  frequency_hz: 11.0518924612
  initial_state: [-0.4106447928180846, -1.0686519630690616, 89.88936606590038, -6.234028051361747]
  metrics:
    stroke_amplitude_deg: 81.43208790368513
    mean_lift_N: 0.05574645865734842
    mean_lift_gf: 5.684556770900197
    mean_drag_N: 0.031124717224265668
    lift_to_drag: 1.791067152696474
    lift_coefficient: 1.3057661729737076
    aero_power_W: 0.2387609240720372
    damping_power_W: 0.002583018865783733
    input_power_W: 0.2413358813831549
    rotation_amplitude_deg: 69.06789974839188
    alpha_midstroke_deg: 24.70769741519309
    flip_phase_deg: -20.381827729923728
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.3129641425334216, 0.0]
    - [0.17417023709114163, 0.0]
    - [0.0016630917956259811, 0.0]
    - [2.252345168667509e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3403879356135074e-05}
  stable: true
  collocation_multipliers:
  - [0.3129641425334216, 0.0]
  - [0.17417023709114163, 0.0]
  - [0.0016630917956259811, 0.0]
  - [2.252345168667509e-08, 0.0]
  arclength: 38.86605737040911
  newton_iterations: 5
- parameter: 11.07715821569046
  frequency_hz: 11.0771582157
  initial_state: [-0.4250563984250883, -1.0691508840017494, 89.15903135895877, 11.124505487465239]
  metrics:
    stroke_amplitude_deg: 80.99839010921487
    mean_lift_N: 0.05542021974190487
    mean_lift_gf: 5.651289659761985
    mean_drag_N: 0.030991966468311385
    lift_to_drag: 1.788212432359555
    lift_coefficient: 1.306084642188646
    aero_power_W: 0.23685940678515696
    damping_power_W: 0.0025830259793317625
    input_power_W: 0.23946225946924815
    rotation_amplitude_deg: 69.05712096633101
    alpha_midstroke_deg: 24.72100332525945
    flip_phase_deg: -20.371038324542972
    flip_duration: 0.144
    floquet_multipliers:
    - [0.32964471128373823, 0.0]
    - [0.16626056518716537, 0.0]
    - [0.0021529713163875247, 0.0]
    - [1.8808574482822736e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.279678310632864e-05}
  stable: true
  collocation_multipliers:
  - [0.32964471128373823, 0.0]
  - [0.16626056518716537, 0.0]
  - [0.0021529713163875247, 0.0]
  - [1.8808574482822736e-08, 0.0]
  arclength: 39.17672206181748
  newton_iterations: 6
- parameter: 11.100072572183665
  frequency_hz: 11.1000725722
  initial_state: [-0.4383778532490618, -1.0736991129091003, 88.4282251514978, 29.767520625073587]
  metrics:
    stroke_amplitude_deg: 80.57444676748827
    mean_lift_N: 0.055067283392979824
    mean_lift_gf: 5.615300168047175
    mean_drag_N: 0.03084813595010239
    lift_to_drag: 1.785108944088307
    lift_coefficient: 1.3060503573589315
    aero_power_W: 0.23498235750870392
    damping_power_W: 0.0025865950735268523
    input_power_W: 0.2375706679745395
    rotation_amplitude_deg: 69.05268175972431
    alpha_midstroke_deg: 24.753362121082596
    flip_phase_deg: -20.40286512670659
    flip_duration: 0.144
    floquet_multipliers:
    - [0.8245577581030423, 0.0]
    - [0.148166617847575, 0.0]
    - [0.0020040886342492324, 0.0]
    - [8.698907292046469e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.220555985920209e-06}
  stable: true
  collocation_multipliers:
  - [0.8245577581030423, 0.0]
  - [0.148166617847575, 0.0]
  - [0.0020040886342492324, 0.0]
  - [8.698907292046469e-09, 0.0]
  arclength: 39.48738675322585
  newton_iterations: 6
- parameter: 11.110608579724275
  frequency_hz: 11.1106085797
  initial_state: [-0.44440308843800247, -1.0773666488766462, 88.11026304507507, 38.85729352650147]
  metrics:
    stroke_amplitude_deg: 80.39095587121768
    mean_lift_N: 0.05490215261167001
    mean_lift_gf: 5.598461514550841
    mean_drag_N: 0.030770245863201724
    lift_to_drag: 1.784261096117134
    lift_coefficient: 1.3056051750338362
    aero_power_W: 0.23413335047928757
    damping_power_W: 0.0025893949826761168
    input_power_W: 0.2367384617455519
    rotation_amplitude_deg: 69.04990427372049
    alpha_midstroke_deg: 24.782502731769814
    flip_phase_deg: -20.451763005628806
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.24282304121614778, 0.0]
    - [0.14005988073613604, 0.0]
    - [0.004722236330355916, 0.0]
    - [1.6996448181831543e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.638669302967932e-05}
  stable: true
  collocation_multipliers:
  - [0.24282304121614778, 0.0]
  - [0.14005988073613604, 0.0]
  - [0.004722236330355916, 0.0]
  - [1.6996448181831543e-08, 0.0]
  arclength: 39.64271909893004
  newton_iterations: 5
- parameter: 11.312540629139717
  frequency_hz: 11.3125406291
  initial_state: [-0.5497232725496959, -1.081400360997664, 84.11711664227498, -122.71954391267423]
  metrics:
    stroke_amplitude_deg: 76.29513782366185
    mean_lift_N: 0.051060029012745436
    mean_lift_gf: 5.206673941941992
    mean_drag_N: 0.029034706022890232
    lift_to_drag: 1.758586051206821
    lift_coefficient: 1.3004079043648824
    aero_power_W: 0.21458327121495605
    damping_power_W: 0.0026215521011186916
    input_power_W: 0.21721230116890988
    rotation_amplitude_deg: 69.00452687730899
    alpha_midstroke_deg: 24.44687457876654
    flip_phase_deg: -21.432965826283436
    flip_duration: 0.14425000000000002
    floquet_multipliers:
    - [0.40652096389511894, 0.0]
    - [0.21459800051878197, 0.0]
    - [-5.180005216498553e-06, 0.0]
    - [-2.022878867690388e-05, 0.0]
    stable: true
    periodicity_residual: 0.00042724529040817915
  verification: {status: verified, energy_balance_error: 3.442647030073559e-05}
  stable: true
  collocation_multipliers:
  - [0.3300262134969709, 0.0]
  - [0.21117795398417644, 0.0]
  - [-1.1584938861108492e-05, 3.207214789836236e-07]
  - [-1.1584938861108492e-05, -3.207214789836236e-07]
  arclength: 39.84465114834548
  newton_iterations: 3
- parameter: 11.335133444623091
  frequency_hz: 11.3351334446
  initial_state: [-0.5591993255910699, -1.057971356681879, 83.17846681052778, -116.85727427649904]
  metrics:
    stroke_amplitude_deg: 75.77947344231548
    mean_lift_N: 0.050644347285440525
    mean_lift_gf: 5.164286202264843
    mean_drag_N: 0.02888006043999861
    lift_to_drag: 1.7536094632024586
    lift_coefficient: 1.3022282374872651
    aero_power_W: 0.2121376325851773
    damping_power_W: 0.002612322554525071
    input_power_W: 0.21476102394829738
    rotation_amplitude_deg: 68.98431243388936
    alpha_midstroke_deg: 24.46931752650582
    flip_phase_deg: -21.36726829990601
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.3690243408493276, 0.0]
    - [0.22323927857596362, 0.0]
    - [0.0031007056077396833, 0.0]
    - [4.1697656247497995e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.154011836750193e-05}
  stable: true
  collocation_multipliers:
  - [0.3690243408493276, 0.0]
  - [0.22323927857596362, 0.0]
  - [0.0031007056077396833, 0.0]
  - [4.1697656247497995e-08, 0.0]
  arclength: 40.10716281258555
  newton_iterations: 6
- parameter: 11.359700863380963
  frequency_hz: 11.3597008634
  initial_state: [-0.569167315015097, -1.035266159795869, 82.16365059895605, -110.10727059024478]
  metrics:
    stroke_amplitude_deg: 75.21976645720775
    mean_lift_N: 0.05020650079914786
    mean_lift_gf: 5.119638286178039
    mean_drag_N: 0.02872781135177442
    lift_to_drag: 1.7476618801329873
    lift_coefficient: 1.3045921867028378
    aero_power_W: 0.20947213724557961
    damping_power_W: 0.002601125910133093
    input_power_W: 0.2120786220217473
    rotation_amplitude_deg: 68.96503062618636
    alpha_midstroke_deg: 24.525227315387145
    flip_phase_deg: -21.2350401293351
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.4236228438662684, 0.0]
    - [0.21795454873291137, 0.0]
    - [0.05939119936775848, 0.0]
    - [2.19852543099624e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5268299008634885e-05}
  stable: true
  collocation_multipliers:
  - [0.4236228438662684, 0.0]
  - [0.21795454873291137, 0.0]
  - [0.05939119936775848, 0.0]
  - [2.19852543099624e-09, 0.0]
  arclength: 40.36967447682562
  newton_iterations: 6
- parameter: 11.383629913609234
  frequency_hz: 11.3836299136
  initial_state: [-0.5786611368185272, -1.0139213638014775, 81.12979640786014, -102.76682796861319]
  metrics:
    stroke_amplitude_deg: 74.65010837308347
    mean_lift_N: 0.049750756061087184
    mean_lift_gf: 5.0731652563400536
    mean_drag_N: 0.028572460303775218
    lift_to_drag: 1.7412135858147897
    lift_coefficient: 1.3070428771825924
    aero_power_W: 0.20676116281388907
    damping_power_W: 0.002590998768999879
    input_power_W: 0.20932930518496784
    rotation_amplitude_deg: 68.94426741928578
    alpha_midstroke_deg: 24.512619406769726
    flip_phase_deg: -21.093735110870252
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.39916524076183774, 0.0]
    - [0.21456158703125836, 0.0]
    - [0.03370842379311513, 0.0]
    - [4.323829985054958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010918871536361542}
  stable: true
  collocation_multipliers:
  - [0.39916524076183774, 0.0]
  - [0.21456158703125836, 0.0]
  - [0.03370842379311513, 0.0]
  - [4.323829985054958e-09, 0.0]
  arclength: 40.632186141065695
  newton_iterations: 5
- parameter: 11.415418045670389
  frequency_hz: 11.4154180457
  initial_state: [-0.5911565123855907, -0.9876030685388224, 79.80313694628155, -91.66095141781145]
  metrics:
    stroke_amplitude_deg: 73.94233398534516
    mean_lift_N: 0.04914910665198275
    mean_lift_gf: 5.011814090640815
    mean_drag_N: 0.028334284447492895
    lift_to_drag: 1.734616123553867
    lift_coefficient: 1.3087546830859678
    aero_power_W: 0.20324269398249728
    damping_power_W: 0.002581716301376571
    input_power_W: 0.2058263113458971
    rotation_amplitude_deg: 68.91421310246074
    alpha_midstroke_deg: 24.540728789392073
    flip_phase_deg: -20.992363848498236
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.3595364474653704, 0.0]
    - [0.1972254307528115, 0.0]
    - [0.005926029748821243, 0.0]
    - [3.838387483552398e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.236243951605034e-06}
  stable: true
  collocation_multipliers:
  - [0.3595364474653704, 0.0]
  - [0.1972254307528115, 0.0]
  - [0.005926029748821243, 0.0]
  - [3.838387483552398e-08, 0.0]
  arclength: 40.97345130457779
  newton_iterations: 6
- parameter: 11.442693821822102
  frequency_hz: 11.4426938218
  initial_state: [-0.6019629003805098, -0.9651366661085438, 78.61588536498498, -79.80681585451045]
  metrics:
    stroke_amplitude_deg: 73.32590101051045
    mean_lift_N: 0.04856222189172791
    mean_lift_gf: 4.951968500122662
    mean_drag_N: 0.028077447944895317
    lift_to_drag: 1.7295810497818722
    lift_coefficient: 1.3086989347288933
    aero_power_W: 0.2001090172032164
    damping_power_W: 0.002581577372285679
    input_power_W: 0.20269808592519778
    rotation_amplitude_deg: 68.90286721914798
    alpha_midstroke_deg: 24.55141953619614
    flip_phase_deg: -21.031421671601915
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.6092203974111756, 0.0]
    - [0.16524087721515995, 0.0]
    - [0.009838946782643354, 0.0]
    - [1.9084995614568504e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.69581669285062e-05}
  stable: true
  collocation_multipliers:
  - [0.6092203974111756, 0.0]
  - [0.16524087721515995, 0.0]
  - [0.009838946782643354, 0.0]
  - [1.9084995614568504e-08, 0.0]
  arclength: 41.31471646808989
  newton_iterations: 7
- parameter: 11.453709208598916
  frequency_hz: 11.4537092086
  initial_state: [-0.6067571894016884, -0.9540721207413717, 78.08687938222954, -73.02448860697328]
  metrics:
    stroke_amplitude_deg: 73.07347428408214
    mean_lift_N: 0.04826166160635732
    mean_lift_gf: 4.921319880525696
    mean_drag_N: 0.027920716173657614
    lift_to_drag: 1.7285252035150445
    lift_coefficient: 1.3070825683610388
    aero_power_W: 0.19875287319431997
    damping_power_W: 0.0025884278026194803
    input_power_W: 0.2013532597180003
    rotation_amplitude_deg: 68.90204940023158
    alpha_midstroke_deg: 24.581097142406318
    flip_phase_deg: -21.18913370589027
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.2664283201509603, 0.0]
    - [0.0926721633990508, 0.0]
    - [0.030621584475828176, 0.0]
    - [2.6920078606733516e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9391743037085766e-05}
  stable: true
  collocation_multipliers:
  - [0.2664283201509603, 0.0]
  - [0.0926721633990508, 0.0]
  - [0.030621584475828176, 0.0]
  - [2.6920078606733516e-08, 0.0]
  arclength: 41.51947556619715
  newton_iterations: 5
- parameter: 11.457805534124086
  frequency_hz: 11.4578055341
  initial_state: [-0.6098561801880534, -0.9416015148424098, 77.74985746167489, -64.13645484498169]
  metrics:
    stroke_amplitude_deg: 72.96065569557305
    mean_lift_N: 0.047932092975216944
    mean_lift_gf: 4.887713232879418
    mean_drag_N: 0.027686329251765736
    lift_to_drag: 1.7312548925986642
    lift_coefficient: 1.3012436212659102
    aero_power_W: 0.1980231141544092
    damping_power_W: 0.002613535321093654
    input_power_W: 0.20062635233479378
    rotation_amplitude_deg: 68.92889717585876
    alpha_midstroke_deg: 24.542928118147927
    flip_phase_deg: -21.763911772970754
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.6059363338415985, 0.0]
    - [0.1742612250497384, 0.07189426778295081]
    - [0.1742612250497384, -0.07189426778295081]
    - [1.0652747398360338e-09, 0.0]
    stable: true
    periodicity_residual: 0.0013644208475132196
  verification: {status: verified, energy_balance_error: -5.1324965984003005e-05}
  stable: true
  collocation_multipliers:
  - [4.655356475855888, 0.0]
  - [0.17252998759446034, 0.04937602342502472]
  - [0.17252998759446034, -0.04937602342502472]
  - [1.5283954838684172e-10, 0.0]
  arclength: 41.78566239373659
  newton_iterations: 9
- parameter: 11.468666420288159
  frequency_hz: 11.4686664203
  initial_state: [-0.6134065789581754, -0.9348289661338031, 77.28200524462548, -58.01534978925493]
  metrics:
    stroke_amplitude_deg: 72.70786093625702
    mean_lift_N: 0.047680244210238795
    mean_lift_gf: 4.862031805992749
    mean_drag_N: 0.027563413023300926
    lift_to_drag: 1.7298381796888493
    lift_coefficient: 1.3009555691263355
    aero_power_W: 0.1967725733540528
    damping_power_W: 0.002612250761149197
    input_power_W: 0.19939348138027266
    rotation_amplitude_deg: 68.92364225976536
    alpha_midstroke_deg: 24.63773525536229
    flip_phase_deg: -21.86014450029064
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.3098508503048495, 0.04248012577859979]
    - [0.3098508503048495, -0.04248012577859979]
    - [0.009094554758975741, 0.0]
    - [2.796605145545386e-08, 0.0]
    stable: true
    periodicity_residual: 0.0005144551590630994
  verification: {status: verified, energy_balance_error: 4.3417994463705755e-05}
  stable: true
  collocation_multipliers:
  - [0.37804004572272465, 0.0]
  - [0.33079175177788356, 0.0]
  - [0.019480791120792575, 0.0]
  - [9.980675008008615e-09, 0.0]
  arclength: 41.94537449026025
  newton_iterations: 4
- parameter: 11.488097998584484
  frequency_hz: 11.4880979986
  initial_state: [-0.6190275718242448, -0.9261003194162157, 76.40903712790171, -49.715226372765976]
  metrics:
    stroke_amplitude_deg: 72.20527064236867
    mean_lift_N: 0.04728075692503418
    mean_lift_gf: 4.821295439832581
    mean_drag_N: 0.027429832020169156
    lift_to_drag: 1.7236983766531504
    lift_coefficient: 1.3036557609656656
    aero_power_W: 0.19443350625263262
    damping_power_W: 0.002599972146146239
    input_power_W: 0.19701572460297775
    rotation_amplitude_deg: 68.90171879394214
    alpha_midstroke_deg: 24.63892846738553
    flip_phase_deg: -21.74117384278692
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.3391300737862511, 0.0]
    - [0.2381513288192655, 0.0]
    - [0.002369913296815115, 0.0]
    - [1.4511482986706107e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.011359797233018e-05}
  stable: true
  collocation_multipliers:
  - [0.3391300737862511, 0.0]
  - [0.2381513288192655, 0.0]
  - [0.002369913296815115, 0.0]
  - [1.4511482986706107e-07, 0.0]
  arclength: 42.15300021574101
  newton_iterations: 5
- parameter: 11.51780796161097
  frequency_hz: 11.5178079616
  initial_state: [-0.6273986796941234, -0.9166962818811798, 75.15595327932225, -37.56003482390526]
  metrics:
    stroke_amplitude_deg: 71.48606987022511
    mean_lift_N: 0.046717991478534754
    mean_lift_gf: 4.763909334842658
    mean_drag_N: 0.027234886530103534
    lift_to_drag: 1.715373090572489
    lift_coefficient: 1.3074172940447586
    aero_power_W: 0.19100369342366164
    damping_power_W: 0.0025813466280479435
    input_power_W: 0.1935706058083025
    rotation_amplitude_deg: 68.86944068352038
    alpha_midstroke_deg: 24.606100917568163
    flip_phase_deg: -21.527777038219476
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.30934659018889266, 0.06862833618222375]
    - [0.30934659018889266, -0.06862833618222375]
    - [0.1298726472453371, 0.0]
    - [2.471196731909855e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.45683640696284e-05}
  stable: true
  collocation_multipliers:
  - [0.30934659018889266, 0.06862833618222375]
  - [0.30934659018889266, -0.06862833618222375]
  - [0.1298726472453371, 0.0]
  - [2.471196731909855e-09, 0.0]
  arclength: 42.422913658865994
  newton_iterations: 6
- parameter: 11.546020131407447
  frequency_hz: 11.5460201314
  initial_state: [-0.635270971444804, -0.9095316301152495, 73.93807320547495, -24.96876863233408]
  metrics:
    stroke_amplitude_deg: 70.80195852301523
    mean_lift_N: 0.04615463900752488
    mean_lift_gf: 4.706463370011663
    mean_drag_N: 0.02702851440283497
    lift_to_drag: 1.7076276675673971
    lift_coefficient: 1.3103061104593126
    aero_power_W: 0.18768153056060688
    damping_power_W: 0.002566852063336571
    input_power_W: 0.19023853443230998
    rotation_amplitude_deg: 68.84037975279209
    alpha_midstroke_deg: 24.656672796321864
    flip_phase_deg: -21.356839997939222
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.3341364509342878, 0.04846994965652077]
    - [0.3341364509342878, -0.04846994965652077]
    - [0.19829580284922094, 0.0]
    - [1.6674677161510606e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.176759620682595e-05}
  stable: true
  collocation_multipliers:
  - [0.3341364509342878, 0.04846994965652077]
  - [0.3341364509342878, -0.04846994965652077]
  - [0.19829580284922094, 0.0]
  - [1.6674677161510606e-09, 0.0]
  arclength: 42.69282710199098
  newton_iterations: 5
- parameter: 11.563201707186327
  frequency_hz: 11.5632017072
  initial_state: [-0.6399489656824209, -0.9065218233038813, 73.1896701777998, -16.7797513568512]
  metrics:
    stroke_amplitude_deg: 70.38194895757027
    mean_lift_N: 0.0457953074739003
    mean_lift_gf: 4.669821750944543
    mean_drag_N: 0.02689071910776886
    lift_to_drag: 1.7030153522621794
    lift_coefficient: 1.3117611665080402
    aero_power_W: 0.1856276886977033
    damping_power_W: 0.0025598702202084458
    input_power_W: 0.1881765317753536
    rotation_amplitude_deg: 68.82288308459906
    alpha_midstroke_deg: 24.668266630580657
    flip_phase_deg: -21.272709413058127
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.32832629036648203, 0.0]
    - [0.2492595948518529, 0.0]
    - [0.002732914802100002, 0.0]
    - [1.8935206518814477e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.8599988288189484e-05}
  stable: true
  collocation_multipliers:
  - [0.32832629036648203, 0.0]
  - [0.2492595948518529, 0.0]
  - [0.002732914802100002, 0.0]
  - [1.8935206518814477e-07, 0.0]
  arclength: 42.86827084002222
  newton_iterations: 5
- parameter: 11.58234641493999
  frequency_hz: 11.5823464149
  initial_state: [-0.6452849852556982, -0.904262951319794, 72.34293126060882, -6.4020281672476065]
  metrics:
    stroke_amplitude_deg: 69.91821875356939
    mean_lift_N: 0.04536796482429916
    mean_lift_gf: 4.62624492811502
    mean_drag_N: 0.02671247079836717
    lift_to_drag: 1.6983814476297838
    lift_coefficient: 1.3124659871125082
    aero_power_W: 0.183302991723101
    damping_power_W: 0.0025557388544799413
    input_power_W: 0.185852165392904
    rotation_amplitude_deg: 68.80837061939255
    alpha_midstroke_deg: 24.641901964650078
    flip_phase_deg: -21.24321590387824
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.2970046160453601, 0.0]
    - [0.2196070625821191, 0.0]
    - [-2.261456303313997e-05, 1.4791547977267359e-05]
    - [-2.261456303313997e-05, -1.4791547977267359e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.532476828050709e-05}
  stable: true
  collocation_multipliers:
  - [0.2970046160453601, 0.0]
  - [0.2196070625821191, 0.0]
  - [-2.261456303313997e-05, 1.4791547977267359e-05]
  - [-2.261456303313997e-05, -1.4791547977267359e-05]
  arclength: 43.09634769946283
  newton_iterations: 6
- parameter: 11.598713733399967
  frequency_hz: 11.5987137334
  initial_state: [-0.6500949514387576, -0.9040686161756328, 71.62174453503079, 4.330923577012283]
  metrics:
    stroke_amplitude_deg: 69.53580291436248
    mean_lift_N: 0.044971188505469696
    mean_lift_gf: 4.585785003591409
    mean_drag_N: 0.026521979616674088
    lift_to_drag: 1.6956196013813685
    lift_coefficient: 1.3116269437223995
    aero_power_W: 0.18129666811109907
    damping_power_W: 0.0025574189028190345
    input_power_W: 0.18386989612821658
    rotation_amplitude_deg: 68.79811768920428
    alpha_midstroke_deg: 24.664777724898666
    flip_phase_deg: -21.327425231247474
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.32204152853914386, 0.0]
    - [0.1650740352410755, 0.0]
    - [0.022036870505128023, 0.0]
    - [4.5516305492775456e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.597989465036768e-05}
  stable: true
  collocation_multipliers:
  - [0.32204152853914386, 0.0]
  - [0.1650740352410755, 0.0]
  - [0.022036870505128023, 0.0]
  - [4.5516305492775456e-08, 0.0]
  arclength: 43.324424558903445
  newton_iterations: 6
- parameter: 11.60733854535453
  frequency_hz: 11.6073385454
  initial_state: [-0.6533283099794889, -0.90527772104609, 71.15730598514673, 15.223053043673296]
  metrics:
    stroke_amplitude_deg: 69.30978388523381
    mean_lift_N: 0.04462972200131626
    mean_lift_gf: 4.550965110543994
    mean_drag_N: 0.026325616137225578
    lift_to_drag: 1.695296389975385
    lift_coefficient: 1.3082247478782814
    aero_power_W: 0.18003068054484017
    damping_power_W: 0.0025715463447251196
    input_power_W: 0.18260268635702367
    rotation_amplitude_deg: 68.80629663781852
    alpha_midstroke_deg: 24.70934945452597
    flip_phase_deg: -21.639440277886706
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.7344349104602627, 0.0]
    - [0.14372120767558688, 0.15031814955017822]
    - [0.14372120767558688, -0.15031814955017822]
    - [1.8297364110746744e-09, 0.0]
    stable: true
    periodicity_residual: 0.001615352595259593
  verification: {status: verified, energy_balance_error: 2.516214123406972e-06}
  stable: true
  collocation_multipliers:
  - [3.770397481371575, 0.0]
  - [0.14643553671189327, 0.11226641767551349]
  - [0.14643553671189327, -0.11226641767551349]
  - [4.5934709135822946e-10, 0.0]
  arclength: 43.55250141834406
  newton_iterations: 6
- parameter: 11.60605184973123
  frequency_hz: 11.6060518497
  initial_state: [-0.6538022031367001, -0.9064883263064226, 71.13110347263907, 20.783902272774252]
  metrics:
    stroke_amplitude_deg: 69.31965644687236
    mean_lift_N: 0.04450778235126357
    mean_lift_gf: 4.538530726727636
    mean_drag_N: 0.026220977322473114
    lift_to_drag: 1.6974112674708526
    lift_coefficient: 1.3045679675373532
    aero_power_W: 0.17998171462166815
    damping_power_W: 0.002586879917563927
    input_power_W: 0.18254776073135948
    rotation_amplitude_deg: 68.82331363553855
    alpha_midstroke_deg: 24.66465334029035
    flip_phase_deg: -21.978593092507428
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [1.3016053209156861, 0.0]
    - [0.20830342188768972, 0.1581309920006646]
    - [0.20830342188768972, -0.1581309920006646]
    - [6.813509928378175e-10, 0.0]
    stable: false
    periodicity_residual: 0.01213223489481382
  verification: {status: verified, energy_balance_error: -0.00011412798376233475}
  stable: false
  collocation_multipliers:
  - [0.18507793191751085, 0.0]
  - [0.07003996958334685, 0.0]
  - [0.011646635111130224, 0.0]
  - [4.1348620876895577e-07, 0.0]
  arclength: 43.66653984806437
  newton_iterations: 6
- parameter: 11.608160269331242
  frequency_hz: 11.6081602693
  initial_state: [-0.654759272558785, -0.9089659456148258, 71.05098591524066, 26.43390833539867]
  metrics:
    stroke_amplitude_deg: 69.2878083279188
    mean_lift_N: 0.044385795164022496
    mean_lift_gf: 4.526091495467106
    mean_drag_N: 0.02611529097298281
    lift_to_drag: 1.6996094437523657
    lift_coefficient: 1.3017156797544422
    aero_power_W: 0.1797163191763304
    damping_power_W: 0.0025956250862447764
    input_power_W: 0.18232286322076535
    rotation_amplitude_deg: 68.83229552192059
    alpha_midstroke_deg: 24.698893245203873
    flip_phase_deg: -22.253881886601594
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.18973176540913478, 0.08624978903878729]
    - [0.18973176540913478, -0.08624978903878729]
    - [0.008064640682185764, 0.0]
    - [1.8647275562692685e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9888035966978995e-05}
  stable: true
  collocation_multipliers:
  - [0.18973176540913478, 0.08624978903878729]
  - [0.18973176540913478, -0.08624978903878729]
  - [0.008064640682185764, 0.0]
  - [1.8647275562692685e-07, 0.0]
  arclength: 43.78057827778468
  newton_iterations: 7
- parameter: 11.612192132323905
  frequency_hz: 11.6121921323
  initial_state: [-0.6555467220111699, -0.9101103890064209, 70.86721838804874, 29.837071192842746]
  metrics:
    stroke_amplitude_deg: 69.178405844057
    mean_lift_N: 0.04427131267344082
    mean_lift_gf: 4.514417530292283
    mean_drag_N: 0.026062110238736176
    lift_to_drag: 1.6986848826861403
    lift_coefficient: 1.3015637510031863
    aero_power_W: 0.17920755862353616
    damping_power_W: 0.002595265437128953
    input_power_W: 0.18180822800876661
    rotation_amplitude_deg: 68.83053724146046
    alpha_midstroke_deg: 24.670042197063637
    flip_phase_deg: -22.31058043308196
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.3967762261412703, 0.07858525470468]
    - [0.3967762261412703, -0.07858525470468]
    - [-2.0130131726556575e-05, 1.1049441400409932e-06]
    - [-2.0130131726556575e-05, -1.1049441400409932e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9723341790916614e-05}
  stable: true
  collocation_multipliers:
  - [0.3967762261412703, 0.07858525470468]
  - [0.3967762261412703, -0.07858525470468]
  - [-2.0130131726556575e-05, 1.1049441400409932e-06]
  - [-2.0130131726556575e-05, -1.1049441400409932e-06]
  arclength: 43.84900133561686
  newton_iterations: 4
- parameter: 11.619880181294265
  frequency_hz: 11.6198801813
  initial_state: [-0.6567592633800549, -0.9115268502247248, 70.52146063761607, 33.926339048890426]
  metrics:
    stroke_amplitude_deg: 68.96269829903957
    mean_lift_N: 0.04409646643872182
    mean_lift_gf: 4.496588176260172
    mean_drag_N: 0.026001699994225077
    lift_to_drag: 1.6959070540970609
    lift_coefficient: 1.3028204582940488
    aero_power_W: 0.17825384778517317
    damping_power_W: 0.0025897439183489076
    input_power_W: 0.18083114947783308
    rotation_amplitude_deg: 68.82308800097577
    alpha_midstroke_deg: 24.755200988963377
    flip_phase_deg: -22.279163902193556
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.3020099130609312, 0.09162645652364744]
    - [0.3020099130609312, -0.09162645652364744]
    - [0.008911591614760283, 0.0]
    - [7.941097908754672e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.880576562682904e-05}
  stable: true
  collocation_multipliers:
  - [0.3020099130609312, 0.09162645652364744]
  - [0.3020099130609312, -0.09162645652364744]
  - [0.008911591614760283, 0.0]
  - [7.941097908754672e-08, 0.0]
  arclength: 43.9379513107987
  newton_iterations: 4
- parameter: 11.631937346789869
  frequency_hz: 11.6319373468
  initial_state: [-0.6588831998339973, -0.9141200301395292, 70.02739817501443, 39.45533900023673]
  metrics:
    stroke_amplitude_deg: 68.66101768681821
    mean_lift_N: 0.04386215847406885
    mean_lift_gf: 4.4726954132215235
    mean_drag_N: 0.025919791240273424
    lift_to_drag: 1.6922265332877025
    lift_coefficient: 1.3046018494529326
    aero_power_W: 0.17685890978186725
    damping_power_W: 0.0025805324718012395
    input_power_W: 0.17943177293658782
    rotation_amplitude_deg: 68.80950199607439
    alpha_midstroke_deg: 24.676617064496675
    flip_phase_deg: -22.196791620571382
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.30170916305007817, 0.16186651174261438]
    - [0.30170916305007817, -0.16186651174261438]
    - [0.09711323898140552, 0.0]
    - [6.689039314437666e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.274224656617345e-05}
  stable: true
  collocation_multipliers:
  - [0.30170916305007817, 0.16186651174261438]
  - [0.30170916305007817, -0.16186651174261438]
  - [0.09711323898140552, 0.0]
  - [6.689039314437666e-09, 0.0]
  arclength: 44.05358627853509
  newton_iterations: 4
- parameter: 11.648552555094257
  frequency_hz: 11.6485525551
  initial_state: [-0.6618359024396044, -0.9183718669000374, 69.36312993286258, 46.841428826345314]
  metrics:
    stroke_amplitude_deg: 68.25866155251268
    mean_lift_N: 0.04355117603166419
    mean_lift_gf: 4.4409840293743725
    mean_drag_N: 0.025807017343302343
    lift_to_drag: 1.6875710762044713
    lift_coefficient: 1.306932009483853
    aero_power_W: 0.17496213822885276
    damping_power_W: 0.002567920020659606
    input_power_W: 0.17754708178174117
    rotation_amplitude_deg: 68.78790620071409
    alpha_midstroke_deg: 24.74484914685761
    flip_phase_deg: -22.07429960776015
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.305641266139482, 0.08674144936667984]
    - [0.305641266139482, -0.08674144936667984]
    - [0.017343964299240962, 0.0]
    - [4.720028006967176e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.588179122948921e-05}
  stable: true
  collocation_multipliers:
  - [0.305641266139482, 0.08674144936667984]
  - [0.305641266139482, -0.08674144936667984]
  - [0.017343964299240962, 0.0]
  - [4.720028006967176e-08, 0.0]
  arclength: 44.2039117365924
  newton_iterations: 5
- parameter: 11.67081182204941
  frequency_hz: 11.670811822
  initial_state: [-0.6654312779230022, -0.924696298704946, 68.44640519833327, 56.50021242430254]
  metrics:
    stroke_amplitude_deg: 67.69694424282076
    mean_lift_N: 0.04311788292284253
    mean_lift_gf: 4.396800428570667
    mean_drag_N: 0.025659858158474547
    lift_to_drag: 1.6803632606442218
    lift_coefficient: 1.310478003394103
    aero_power_W: 0.172371598724905
    damping_power_W: 0.0025511579383718586
    input_power_W: 0.17493789673331525
    rotation_amplitude_deg: 68.76206763045317
    alpha_midstroke_deg: 24.69720548914321
    flip_phase_deg: -21.879384385231667
    flip_duration: 0.159
    floquet_multipliers:
    - [0.30612932128479425, 0.08834041296738053]
    - [0.30612932128479425, -0.08834041296738053]
    - [0.036839768963664095, 0.0]
    - [2.5003810450325317e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.654539880207378e-05}
  stable: true
  collocation_multipliers:
  - [0.30612932128479425, 0.08834041296738053]
  - [0.30612932128479425, -0.08834041296738053]
  - [0.036839768963664095, 0.0]
  - [2.5003810450325317e-08, 0.0]
  arclength: 44.399334832066906
  newton_iterations: 5
- parameter: 11.699314056627847
  frequency_hz: 11.6993140566
  initial_state: [-0.6699061592693107, -0.9349083922297257, 67.24605660060585, 69.81674322910546]
  metrics:
    stroke_amplitude_deg: 66.96733545316648
    mean_lift_N: 0.04252994528877909
    mean_lift_gf: 4.336847474803229
    mean_drag_N: 0.025454285378145734
    lift_to_drag: 1.6708363506167803
    lift_coefficient: 1.314499901880142
    aero_power_W: 0.1689826336905484
    damping_power_W: 0.002532772020671442
    input_power_W: 0.1715157879106008
    rotation_amplitude_deg: 68.7288502108884
    alpha_midstroke_deg: 24.77313502031147
    flip_phase_deg: -21.651603495425388
    flip_duration: 0.162
    floquet_multipliers:
    - [0.2998886545885193, 0.16412864417445516]
    - [0.2998886545885193, -0.16412864417445516]
    - [0.2575640774691745, 0.0]
    - [3.616680153598902e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.228362680874021e-06}
  stable: true
  collocation_multipliers:
  - [0.2998886545885193, 0.16412864417445516]
  - [0.2998886545885193, -0.16412864417445516]
  - [0.2575640774691745, 0.0]
  - [3.616680153598902e-09, 0.0]
  arclength: 44.653384856183756
  newton_iterations: 7
- parameter: 11.706706517248147
  frequency_hz: 11.7067065172
  initial_state: [-0.6709601686114468, -0.9378883932306064, 66.9056318605709, 73.67025006857462]
  metrics:
    stroke_amplitude_deg: 66.75971966431571
    mean_lift_N: 0.04235593041760991
    mean_lift_gf: 4.319102896260182
    mean_drag_N: 0.02539588835188033
    lift_to_drag: 1.6678262965537825
    lift_coefficient: 1.3156135169589325
    aero_power_W: 0.1680399282206013
    damping_power_W: 0.0025288304996479334
    input_power_W: 0.17054588215690653
    rotation_amplitude_deg: 68.72166914421803
    alpha_midstroke_deg: 24.759275062188745
    flip_phase_deg: -21.592815653540736
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.3013342468041189, 0.09273865093497666]
    - [0.3013342468041189, -0.09273865093497666]
    - [0.027882048133335013, 0.0]
    - [4.041751283466865e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001341372952156851}
  stable: true
  collocation_multipliers:
  - [0.3013342468041189, 0.09273865093497666]
  - [0.3013342468041189, -0.09273865093497666]
  - [0.027882048133335013, 0.0]
  - [4.041751283466865e-08, 0.0]
  arclength: 44.72959986341881
  newton_iterations: 6
- parameter: 11.714607690302618
  frequency_hz: 11.7146076903
  initial_state: [-0.6724107678688916, -0.9421352516899347, 66.62546744212604, 77.52234367443721]
  metrics:
    stroke_amplitude_deg: 66.59463577710619
    mean_lift_N: 0.042214606378546515
    mean_lift_gf: 4.304691854868534
    mean_drag_N: 0.02533003759783371
    lift_to_drag: 1.6665828550588815
    lift_coefficient: 1.315955856125545
    aero_power_W: 0.1671904478108474
    damping_power_W: 0.0025248748965654272
    input_power_W: 0.1697303757623148
    rotation_amplitude_deg: 68.70865806813521
    alpha_midstroke_deg: 24.772045588901893
    flip_phase_deg: -21.5657175303568
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [0.28347547922541444, 0.0727189775134128]
    - [0.28347547922541444, -0.0727189775134128]
    - [0.002011990487381301, 0.0]
    - [6.882374951623522e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.868804322365281e-05}
  stable: true
  collocation_multipliers:
  - [0.28347547922541444, 0.0727189775134128]
  - [0.28347547922541444, -0.0727189775134128]
  - [0.002011990487381301, 0.0]
  - [6.882374951623522e-07, 0.0]
  arclength: 44.80581487065387
  newton_iterations: 4
- parameter: 11.723629019560223
  frequency_hz: 11.7236290196
  initial_state: [-0.6737530551864274, -0.9467751880339024, 66.22121467020759, 82.59707346085045]
  metrics:
    stroke_amplitude_deg: 66.34944405187865
    mean_lift_N: 0.04199980800598627
    mean_lift_gf: 4.2827885165664386
    mean_drag_N: 0.025251489921458335
    lift_to_drag: 1.6632605892413288
    lift_coefficient: 1.316925373288638
    aero_power_W: 0.16605241604144017
    damping_power_W: 0.0025213951336292015
    input_power_W: 0.16856670089771997
    rotation_amplitude_deg: 68.70355947785544
    alpha_midstroke_deg: 24.755892369028057
    flip_phase_deg: -21.516231157965855
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.30670793291358645, 0.08978725503241668]
    - [0.30670793291358645, -0.08978725503241668]
    - [0.011684644136735227, 0.0]
    - [1.0303413595366666e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.218079437713611e-05}
  stable: true
  collocation_multipliers:
  - [0.30670793291358645, 0.08978725503241668]
  - [0.30670793291358645, -0.08978725503241668]
  - [0.011684644136735227, 0.0]
  - [1.0303413595366666e-07, 0.0]
  arclength: 44.90489438005944
  newton_iterations: 4
- parameter: 11.734836052777824
  frequency_hz: 11.7348360528
  initial_state: [-0.6756131665800653, -0.953855183670037, 65.76065454101588, 89.19233704083832]
  metrics:
    stroke_amplitude_deg: 66.07342071067113
    mean_lift_N: 0.04174765078204945
    mean_lift_gf: 4.257075635619651
    mean_drag_N: 0.025144588771785062
    lift_to_drag: 1.660303581058952
    lift_coefficient: 1.317458601868759
    aero_power_W: 0.16470338763010692
    damping_power_W: 0.0025181437146499274
    input_power_W: 0.16722148998926203
    rotation_amplitude_deg: 68.69143992034775
    alpha_midstroke_deg: 24.734387773339932
    flip_phase_deg: -21.491063003419583
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.24369383548222756, 0.05339154237596522]
    - [0.24369383548222756, -0.05339154237596522]
    - [0.00013036710809364574, 0.0]
    - [1.6524793825465983e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4730968976195076e-07}
  stable: true
  collocation_multipliers:
  - [0.24369383548222756, 0.05339154237596522]
  - [0.24369383548222756, -0.05339154237596522]
  - [0.00013036710809364574, 0.0]
  - [1.6524793825465983e-05, 0.0]
  arclength: 45.033697742286684
  newton_iterations: 4
- parameter: 11.748642033960426
  frequency_hz: 11.748642034
  initial_state: [-0.6780478735973061, -0.9649322844194531, 65.18537063587965, 98.92223971264974]
  metrics:
    stroke_amplitude_deg: 65.7317731950618
    mean_lift_N: 0.04140851757436037
    mean_lift_gf: 4.222493672595674
    mean_drag_N: 0.024989858257508928
    lift_to_drag: 1.6570129029010392
    lift_coefficient: 1.317274287908106
    aero_power_W: 0.1629955122987297
    damping_power_W: 0.002517562013861771
    input_power_W: 0.16551828096411075
    rotation_amplitude_deg: 68.68228217118985
    alpha_midstroke_deg: 24.807584179411258
    flip_phase_deg: -21.52294302040506
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [0.21361191562887946, 0.061025472294764294]
    - [0.21361191562887946, -0.061025472294764294]
    - [0.00021402020524895725, 0.0]
    - [1.349668246942115e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1456655355320655e-05}
  stable: true
  collocation_multipliers:
  - [0.21361191562887946, 0.061025472294764294]
  - [0.21361191562887946, -0.061025472294764294]
  - [0.00021402020524895725, 0.0]
  - [1.349668246942115e-05, 0.0]
  arclength: 45.2011421131821
  newton_iterations: 6
- parameter: 11.758865031687954
  frequency_hz: 11.7588650317
  initial_state: [-0.6801169554518368, -0.9773158961603249, 64.75153824707122, 109.03084182796312]
  metrics:
    stroke_amplitude_deg: 65.47396077949129
    mean_lift_N: 0.04110556214662958
    mean_lift_gf: 4.191600816448999
    mean_drag_N: 0.02483517632397217
    lift_to_drag: 1.6551347012967415
    lift_coefficient: 1.3156644018361436
    aero_power_W: 0.1616513558479165
    damping_power_W: 0.0025229813833776457
    input_power_W: 0.16417878342445075
    rotation_amplitude_deg: 68.67939540313586
    alpha_midstroke_deg: 24.752779466021877
    flip_phase_deg: -21.664819030608
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.5087133081017341, 0.0]
    - [0.1003335896291557, 0.052273849627495365]
    - [0.1003335896291557, -0.052273849627495365]
    - [2.4038167351874222e-08, 0.0]
    stable: true
    periodicity_residual: 0.0009323106631445545
  verification: {status: verified, energy_balance_error: 2.7081411275264195e-05}
  stable: true
  collocation_multipliers:
  - [1.2983855940065165, 0.0]
  - [0.11171474528346277, 0.07037986269913088]
  - [0.11171474528346277, -0.07037986269913088]
  - [7.057010465994049e-09, 0.0]
  arclength: 45.36858648407752
  newton_iterations: 6
- parameter: 11.763841752686236
  frequency_hz: 11.7638417527
  initial_state: [-0.6817020884261092, -0.9913241689198788, 64.52380722783907, 119.9819248828718]
  metrics:
    stroke_amplitude_deg: 65.3384505148418
    mean_lift_N: 0.04085642444968851
    mean_lift_gf: 4.1661958415655205
    mean_drag_N: 0.024676662279640337
    lift_to_drag: 1.655670608394937
    lift_coefficient: 1.31200931423369
    aero_power_W: 0.1608379023272975
    damping_power_W: 0.002536365587982297
    input_power_W: 0.16337641188854116
    rotation_amplitude_deg: 68.68648326497767
    alpha_midstroke_deg: 24.798708421266873
    flip_phase_deg: -21.97660919956868
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.8332198303364773, 0.0]
    - [0.1421941991467533, 0.180997194165254]
    - [0.1421941991467533, -0.180997194165254]
    - [3.8542011308767875e-09, 0.0]
    stable: true
    periodicity_residual: 0.000696200036717486
  verification: {status: verified, energy_balance_error: 1.3122905789011002e-05}
  stable: true
  collocation_multipliers:
  - [0.3595560151214756, 0.0]
  - [0.1443113050751961, 0.29268798715394034]
  - [0.1443113050751961, -0.29268798715394034]
  - [4.470908715448821e-09, 0.0]
  arclength: 45.536030854972935
  newton_iterations: 8
- parameter: 11.76403587876714
  frequency_hz: 11.7640358788
  initial_state: [-0.6823969299014829, -1.0003972301875979, 64.52063840752749, 126.70275507228318]
  metrics:
    stroke_amplitude_deg: 65.33461343940664
    mean_lift_N: 0.04075086999203768
    mean_lift_gf: 4.155432282383656
    mean_drag_N: 0.02458464253832341
    lift_to_drag: 1.6575742327151508
    lift_coefficient: 1.3087301980520225
    aero_power_W: 0.160689591300227
    damping_power_W: 0.002547736752703072
    input_power_W: 0.16324650288001502
    rotation_amplitude_deg: 68.6993211115735
    alpha_midstroke_deg: 24.809356548353268
    flip_phase_deg: -22.253151819045826
    flip_duration: 0.157
    floquet_multipliers:
    - [0.27043601901954684, 0.3559495528143179]
    - [0.27043601901954684, -0.3559495528143179]
    - [0.4295410220476696, 0.0]
    - [2.067345325733902e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.620228870501307e-05}
  stable: true
  collocation_multipliers:
  - [0.27043601901954684, 0.3559495528143179]
  - [0.27043601901954684, -0.3559495528143179]
  - [0.4295410220476696, 0.0]
  - [2.067345325733902e-09, 0.0]
  arclength: 45.63649747751018
  newton_iterations: 4
- parameter: 11.759982149565595
  frequency_hz: 11.7599821496
  initial_state: [-0.682365867755191, -1.0128586362096936, 64.666201043818, 136.13172292467038]
  metrics:
    stroke_amplitude_deg: 65.39952737839951
    mean_lift_N: 0.04064226001299467
    mean_lift_gf: 4.144357146731521
    mean_drag_N: 0.02446757586005751
    lift_to_drag: 1.6610660674129873
    lift_coefficient: 1.3035505476062381
    aero_power_W: 0.16091762369596269
    damping_power_W: 0.0025670598048032427
    input_power_W: 0.16346539821419254
    rotation_amplitude_deg: 68.7237245724202
    alpha_midstroke_deg: 24.79315524717012
    flip_phase_deg: -22.745122112778166
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.29277534650302584, 0.18246846676066328]
    - [0.29277534650302584, -0.18246846676066328]
    - [0.1277820916028762, 0.0]
    - [1.2243403925118175e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011797779092136787}
  stable: true
  collocation_multipliers:
  - [0.29277534650302584, 0.18246846676066328]
  - [0.29277534650302584, -0.18246846676066328]
  - [0.1277820916028762, 0.0]
  - [1.2243403925118175e-08, 0.0]
  arclength: 45.76710408680861
  newton_iterations: 6
- parameter: 11.771164600527632
  frequency_hz: 11.7711646005
  initial_state: [-0.6832615106120153, -1.0249346073082344, 64.26934683797185, 143.77092554508107]
  metrics:
    stroke_amplitude_deg: 65.12051023128559
    mean_lift_N: 0.0403957609162979
    mean_lift_gf: 4.11922123419291
    mean_drag_N: 0.024357530462742555
    lift_to_drag: 1.658450596134429
    lift_coefficient: 1.3042892345414918
    aero_power_W: 0.15966546122717198
    damping_power_W: 0.002560691743440208
    input_power_W: 0.16222422342480183
    rotation_amplitude_deg: 68.71172400744044
    alpha_midstroke_deg: 24.862378053919976
    flip_phase_deg: -22.789211198197847
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.30487181129388485, 0.15467035968790008]
    - [0.30487181129388485, -0.15467035968790008]
    - [0.009851544742995983, 0.0]
    - [1.7791785550976486e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1894313744417375e-05}
  stable: true
  collocation_multipliers:
  - [0.30487181129388485, 0.15467035968790008]
  - [0.30487181129388485, -0.15467035968790008]
  - [0.009851544742995983, 0.0]
  - [1.7791785550976486e-07, 0.0]
  arclength: 45.89771069610703
  newton_iterations: 4
- parameter: 11.792308875107159
  frequency_hz: 11.7923088751
  initial_state: [-0.6845562980376402, -1.0399839875341548, 63.48331269642145, 152.47901440396726]
  metrics:
    stroke_amplitude_deg: 64.58553470599453
    mean_lift_N: 0.039998403744922334
    mean_lift_gf: 4.078702079193438
    mean_drag_N: 0.024223982545059936
    lift_to_drag: 1.6511902479503446
    lift_coefficient: 1.3082387834075249
    aero_power_W: 0.15734228552860183
    damping_power_W: 0.0025418938684501416
    input_power_W: 0.1598881149812354
    rotation_amplitude_deg: 68.68632096527568
    alpha_midstroke_deg: 24.846973840010786
    flip_phase_deg: -22.618257495786743
    flip_duration: 0.159
    floquet_multipliers:
    - [0.28985429323287615, 0.198429776569344]
    - [0.28985429323287615, -0.198429776569344]
    - [0.08114357727843542, 0.0]
    - [2.2639860116191034e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.461461368713528e-05}
  stable: true
  collocation_multipliers:
  - [0.28985429323287615, 0.198429776569344]
  - [0.28985429323287615, -0.198429776569344]
  - [0.08114357727843542, 0.0]
  - [2.2639860116191034e-08, 0.0]
  arclength: 46.06749928819499
  newton_iterations: 4
- parameter: 11.806279889519102
  frequency_hz: 11.8062798895
  initial_state: [-0.6853847888348162, -1.049720684936538, 62.96668028953277, 157.76331821415664]
  metrics:
    stroke_amplitude_deg: 64.23646017753362
    mean_lift_N: 0.03974142869050886
    mean_lift_gf: 4.052497916261808
    mean_drag_N: 0.02413839474163368
    lift_to_drag: 1.6463989886603028
    lift_coefficient: 1.3108913451714854
    aero_power_W: 0.15582056743750433
    damping_power_W: 0.002529603957391143
    input_power_W: 0.1583580045169703
    rotation_amplitude_deg: 68.669504952504
    alpha_midstroke_deg: 24.81875704779223
    flip_phase_deg: -22.487305451475493
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.3013422112622118, 0.16941433193180166]
    - [0.3013422112622118, -0.16941433193180166]
    - [0.03959124062928625, 0.0]
    - [5.233406489600948e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.946464246449044e-05}
  stable: true
  collocation_multipliers:
  - [0.3013422112622118, 0.16941433193180166]
  - [0.3013422112622118, -0.16941433193180166]
  - [0.03959124062928625, 0.0]
  - [5.233406489600948e-08, 0.0]
  arclength: 46.17786187305216
  newton_iterations: 4
- parameter: 11.824484350488044
  frequency_hz: 11.8244843505
  initial_state: [-0.6863452336627826, -1.0627665124942243, 62.283993578391595, 164.65815480378546]
  metrics:
    stroke_amplitude_deg: 63.774836663775325
    mean_lift_N: 0.03939691711831101
    mean_lift_gf: 4.017367512688942
    mean_drag_N: 0.024025058739216884
    lift_to_drag: 1.639826047709184
    lift_coefficient: 1.314351963608409
    aero_power_W: 0.1538150113370597
    damping_power_W: 0.002514128161912062
    input_power_W: 0.1563342028218966
    rotation_amplitude_deg: 68.64486163004511
    alpha_midstroke_deg: 24.871914184827546
    flip_phase_deg: -22.30972025299002
    flip_duration: 0.16425
    floquet_multipliers:
    - [0.2845954921887529, 0.21116739847638383]
    - [0.2845954921887529, -0.21116739847638383]
    - [0.08725864401655631, 0.0]
    - [2.486753515578721e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.238781298952885e-05}
  stable: true
  collocation_multipliers:
  - [0.2845954921887529, 0.21116739847638383]
  - [0.2845954921887529, -0.21116739847638383]
  - [0.08725864401655631, 0.0]
  - [2.486753515578721e-08, 0.0]
  arclength: 46.32133323336648
  newton_iterations: 5
- parameter: 11.848449486477058
  frequency_hz: 11.8484494865
  initial_state: [-0.687447691961514, -1.0809779565686308, 61.37784960445624, 173.87993635418738]
  metrics:
    stroke_amplitude_deg: 63.16040173196323
    mean_lift_N: 0.03892876833434199
    mean_lift_gf: 3.9696296221790304
    mean_drag_N: 0.023869363600981734
    lift_to_drag: 1.6309093524697436
    lift_coefficient: 1.3187741460098406
    aero_power_W: 0.15114988509184857
    damping_power_W: 0.0024952576658640482
    input_power_W: 0.15363622005247413
    rotation_amplitude_deg: 68.61393607082744
    alpha_midstroke_deg: 24.911550219605136
    flip_phase_deg: -22.075514948592787
    flip_duration: 0.168
    floquet_multipliers:
    - [0.2711807126828391, 0.2246403588445523]
    - [0.2711807126828391, -0.2246403588445523]
    - [0.18982017531549783, 0.0]
    - [1.3021075597977721e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.807683393566084e-05}
  stable: true
  collocation_multipliers:
  - [0.2711807126828391, 0.2246403588445523]
  - [0.2711807126828391, -0.2246403588445523]
  - [0.18982017531549783, 0.0]
  - [1.3021075597977721e-08, 0.0]
  arclength: 46.5078460017751
  newton_iterations: 6
- parameter: 11.860058144643782
  frequency_hz: 11.8600581446
  initial_state: [-0.6881699860803451, -1.0910866979213032, 60.96310029010466, 178.67618966824656]
  metrics:
    stroke_amplitude_deg: 62.88170933091185
    mean_lift_N: 0.03870775274946073
    mean_lift_gf: 3.9470923046566084
    mean_drag_N: 0.02378486421601278
    lift_to_drag: 1.6274111299488248
    lift_coefficient: 1.320347403058781
    aero_power_W: 0.14988473870789426
    damping_power_W: 0.002487183401198588
    input_power_W: 0.15238105599941443
    rotation_amplitude_deg: 68.59749318626235
    alpha_midstroke_deg: 24.907511495677902
    flip_phase_deg: -21.986414121785028
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.2937431396605288, 0.18239341421023814]
    - [0.2937431396605288, -0.18239341421023814]
    - [0.03380114695850165, 0.0]
    - [7.79458069488433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.994111447563595e-05}
  stable: true
  collocation_multipliers:
  - [0.2937431396605288, 0.18239341421023814]
  - [0.2937431396605288, -0.18239341421023814]
  - [0.03380114695850165, 0.0]
  - [7.79458069488433e-08, 0.0]
  arclength: 46.60110238597941
  newton_iterations: 4
- parameter: 11.874053051959786
  frequency_hz: 11.874053052
  initial_state: [-0.6888829399093547, -1.103800832416515, 60.449679216212374, 184.6406201235318]
  metrics:
    stroke_amplitude_deg: 62.53261101619379
    mean_lift_N: 0.03842650293093855
    mean_lift_gf: 3.9184128046721916
    mean_drag_N: 0.023681559368497786
    lift_to_drag: 1.6226339800095728
    lift_coefficient: 1.3223071253539767
    aero_power_W: 0.14833300078998796
    damping_power_W: 0.002478464238211742
    input_power_W: 0.15081888720576744
    rotation_amplitude_deg: 68.57926235260803
    alpha_midstroke_deg: 24.86102342338
    flip_phase_deg: -21.877860363138506
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.29316489093982656, 0.17886294446035322]
    - [0.29316489093982656, -0.17886294446035322]
    - [0.03911247964798946, 0.0]
    - [7.553060592086358e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.921252042934414e-05}
  stable: true
  collocation_multipliers:
  - [0.29316489093982656, 0.17886294446035322]
  - [0.29316489093982656, -0.17886294446035322]
  - [0.03911247964798946, 0.0]
  - [7.553060592086358e-08, 0.0]
  arclength: 46.72233568544501
  newton_iterations: 4
- parameter: 11.891116792719536
  frequency_hz: 11.8911167927
  initial_state: [-0.6897161635875828, -1.121575458389889, 59.814523156479986, 192.96310879783968]
  metrics:
    stroke_amplitude_deg: 62.096575278382396
    mean_lift_N: 0.03805869978096533
    mean_lift_gf: 3.8809073211509872
    mean_drag_N: 0.02354316268916459
    lift_to_drag: 1.6165500057679723
    lift_coefficient: 1.3242986345724284
    aero_power_W: 0.14639229433511167
    damping_power_W: 0.0024702728913798782
    input_power_W: 0.14885105644101576
    rotation_amplitude_deg: 68.56690979731214
    alpha_midstroke_deg: 24.902891983696797
    flip_phase_deg: -21.771998855692022
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.2984508724575796, 0.16529110037550218]
    - [0.2984508724575796, -0.16529110037550218]
    - [0.019268146146142584, 0.0]
    - [1.7064353288630552e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.733089539976008e-05}
  stable: true
  collocation_multipliers:
  - [0.2984508724575796, 0.16529110037550218]
  - [0.2984508724575796, -0.16529110037550218]
  - [0.019268146146142584, 0.0]
  - [1.7064353288630552e-07, 0.0]
  arclength: 46.87993897475029
  newton_iterations: 5
- parameter: 11.901433062876334
  frequency_hz: 11.9014330629
  initial_state: [-0.6903983298204379, -1.134029959359548, 59.455185900669456, 198.47065479130634]
  metrics:
    stroke_amplitude_deg: 61.848667714800634
    mean_lift_N: 0.03783875541620289
    mean_lift_gf: 3.8584792376808483
    mean_drag_N: 0.02344930135991745
    lift_to_drag: 1.6136410563123107
    lift_coefficient: 1.3249216594772109
    aero_power_W: 0.14523485170299516
    damping_power_W: 0.0024663826047184377
    input_power_W: 0.14770186256961895
    rotation_amplitude_deg: 68.55410369982125
    alpha_midstroke_deg: 24.91524924905253
    flip_phase_deg: -21.73897776919263
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.31944796750950916, 0.1706148568288983]
    - [0.31944796750950916, -0.1706148568288983]
    - [0.013089340777183886, 0.0]
    - [2.283669873304701e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.253581467589091e-06}
  stable: true
  collocation_multipliers:
  - [0.31944796750950916, 0.1706148568288983]
  - [0.31944796750950916, -0.1706148568288983]
  - [0.013089340777183886, 0.0]
  - [2.283669873304701e-07, 0.0]
  arclength: 46.98238111279872
  newton_iterations: 4
- parameter: 11.913588812701086
  frequency_hz: 11.9135888127
  initial_state: [-0.691182402258813, -1.15105510329759, 59.1320909082798, 197.23872016603795]
  metrics:
    stroke_amplitude_deg: 61.54425126209488
    mean_lift_N: 0.03755347667192792
    mean_lift_gf: 3.829388901605331
    mean_drag_N: 0.023325963943012083
    lift_to_drag: 1.6099431844992655
    lift_coefficient: 1.3252643716731334
    aero_power_W: 0.14382055384901418
    damping_power_W: 0.0024643353314275406
    input_power_W: 0.1462798165915975
    rotation_amplitude_deg: 68.54595485213079
    alpha_midstroke_deg: 24.903649278102108
    flip_phase_deg: -21.732783359025333
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.255565137560264, 0.10632210585396819]
    - [0.255565137560264, -0.10632210585396819]
    - [-7.350956460345306e-05, 1.0985873266925622e-05]
    - [-7.350956460345306e-05, -1.0985873266925622e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.467729836157008e-05}
  stable: true
  collocation_multipliers:
  - [0.255565137560264, 0.10632210585396819]
  - [0.255565137560264, -0.10632210585396819]
  - [-7.350956460345306e-05, 1.0985873266925622e-05]
  - [-7.350956460345306e-05, -1.0985873266925622e-05]
  arclength: 47.11555589226168
  newton_iterations: 5
- parameter: 11.927306568414796
  frequency_hz: 11.9273065684
  initial_state: [-0.692440178544668, -1.1731350826995925, 59.158722706806856, 163.75811874707344]
  metrics:
    stroke_amplitude_deg: 61.215092190184336
    mean_lift_N: 0.03720951393340713
    mean_lift_gf: 3.7943144634923374
    mean_drag_N: 0.023155139454682776
    lift_to_drag: 1.606965659016235
    lift_coefficient: 1.3242341640244402
    aero_power_W: 0.14219723898295072
    damping_power_W: 0.002465921170050978
    input_power_W: 0.14467769226433613
    rotation_amplitude_deg: 68.53361279672609
    alpha_midstroke_deg: 24.94857814271578
    flip_phase_deg: -21.821734387345227
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.6871200335930261, 0.0]
    - [0.20259135641996973, 0.0]
    - [0.03655142129959918, 0.0]
    - [9.570981693174694e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010044472722083153}
  stable: true
  collocation_multipliers:
  - [0.6871200335930261, 0.0]
  - [0.20259135641996973, 0.0]
  - [0.03655142129959918, 0.0]
  - [9.570981693174694e-08, 0.0]
  arclength: 47.288683105563535
  newton_iterations: 5
- parameter: 12.152371945707202
  frequency_hz: 12.1523719457
  initial_state: [-0.6967568196343269, -0.8499088081794415, 55.31104410096818, -240.51037222164288]
  metrics:
    stroke_amplitude_deg: 55.7190289465073
    mean_lift_N: 0.03174770573337196
    mean_lift_gf: 3.2373650261171716
    mean_drag_N: 0.02051853992995109
    lift_to_drag: 1.5472692424391055
    lift_coefficient: 1.3136985856740262
    aero_power_W: 0.11845994716566355
    damping_power_W: 0.00245554637599426
    input_power_W: 0.12089718090433466
    rotation_amplitude_deg: 68.40808742009656
    alpha_midstroke_deg: 24.56013264452891
    flip_phase_deg: -24.04800052277707
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.2482134815466135, 0.34143345560239846]
    - [0.2482134815466135, -0.34143345560239846]
    - [0.030981511755480987, 0.0]
    - [4.825839720166992e-07, 0.0]
    stable: true
    periodicity_residual: 0.0012090984170589224
  verification: {status: verified, energy_balance_error: -0.00015147282332119235}
  stable: true
  collocation_multipliers:
  - [0.21389816037819875, 0.37647576996412124]
  - [0.21389816037819875, -0.37647576996412124]
  - [0.05144227099987249, 0.0]
  - [2.8015213938103937e-07, 0.0]
  arclength: 47.51374848285594
  newton_iterations: 4
- parameter: 12.182510799440417
  frequency_hz: 12.1825107994
  initial_state: [-0.6931992014415597, -0.8353904346487937, 54.35050026031796, -238.6401713921197]
  metrics:
    stroke_amplitude_deg: 55.03770166887862
    mean_lift_N: 0.0313165830242235
    mean_lift_gf: 3.193402744487006
    mean_drag_N: 0.02039209003981527
    lift_to_drag: 1.5357220845474058
    lift_coefficient: 1.32157785026127
    aero_power_W: 0.11610989277694804
    damping_power_W: 0.0024262142624458544
    input_power_W: 0.11851701793631916
    rotation_amplitude_deg: 68.37110140637353
    alpha_midstroke_deg: 24.610434254282975
    flip_phase_deg: -23.768655553954165
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.20344233380530546, 0.3673446495744207]
    - [0.20344233380530546, -0.3673446495744207]
    - [0.09242617674645966, 0.0]
    - [1.8803286955440017e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016106634648019742}
  stable: true
  collocation_multipliers:
  - [0.20344233380530546, 0.3673446495744207]
  - [0.20344233380530546, -0.3673446495744207]
  - [0.09242617674645966, 0.0]
  - [1.8803286955440017e-07, 0.0]
  arclength: 47.660040978096
  newton_iterations: 6
- parameter: 12.214103160586046
  frequency_hz: 12.2141031606
  initial_state: [-0.6895455941280507, -0.8216349462033781, 53.350366341538866, -236.6044840502137]
  metrics:
    stroke_amplitude_deg: 54.33975307405426
    mean_lift_N: 0.030870614846573236
    mean_lift_gf: 3.1479266463647866
    mean_drag_N: 0.020259545606760902
    lift_to_drag: 1.523756526714561
    lift_coefficient: 1.329533736341595
    aero_power_W: 0.1136817756915543
    damping_power_W: 0.0023969482851221953
    input_power_W: 0.11605994821018745
    rotation_amplitude_deg: 68.33153650440957
    alpha_midstroke_deg: 24.570841872120248
    flip_phase_deg: -23.448478578268812
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [0.17478515667841502, 0.37788796487075066]
    - [0.17478515667841502, -0.37788796487075066]
    - [0.15421329114600338, 0.0]
    - [1.3277808504039285e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001617764506929102}
  stable: true
  collocation_multipliers:
  - [0.17478515667841502, 0.37788796487075066]
  - [0.17478515667841502, -0.37788796487075066]
  - [0.15421329114600338, 0.0]
  - [1.3277808504039285e-07, 0.0]
  arclength: 47.80633347333606
  newton_iterations: 6
- parameter: 12.246028439667757
  frequency_hz: 12.2460284397
  initial_state: [-0.6859375544854824, -0.8073674622094665, 52.34699893444981, -234.59678616538613]
  metrics:
    stroke_amplitude_deg: 53.64570822962851
    mean_lift_N: 0.030414387469895807
    mean_lift_gf: 3.1014044010845505
    mean_drag_N: 0.02011726675875148
    lift_to_drag: 1.5118548575523978
    lift_coefficient: 1.3369992134674489
    aero_power_W: 0.11124343502970135
    damping_power_W: 0.0023698073540472722
    input_power_W: 0.11359296877127076
    rotation_amplitude_deg: 68.29348066012794
    alpha_midstroke_deg: 24.573619640712977
    flip_phase_deg: -23.126728579621258
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.2196625714175811, 0.34272138973964805]
    - [0.2196625714175811, -0.34272138973964805]
    - [0.07907111682633593, 0.0]
    - [3.036485465299421e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017847594527343422}
  stable: true
  collocation_multipliers:
  - [0.2196625714175811, 0.34272138973964805]
  - [0.2196625714175811, -0.34272138973964805]
  - [0.07907111682633593, 0.0]
  - [3.036485465299421e-07, 0.0]
  arclength: 47.95262596857612
  newton_iterations: 5
- parameter: 12.26550144840997
  frequency_hz: 12.2655014484
  initial_state: [-0.6845208786036191, -0.7958108525324922, 51.77172168286158, -233.69314754415578]
  metrics:
    stroke_amplitude_deg: 53.26864539736475
    mean_lift_N: 0.030151993792441052
    mean_lift_gf: 3.074647692376199
    mean_drag_N: 0.020013614260620434
    lift_to_drag: 1.5065741449693715
    lift_coefficient: 1.3400305023090313
    aero_power_W: 0.10978977006656983
    damping_power_W: 0.002355212619948423
    input_power_W: 0.1121711703950822
    rotation_amplitude_deg: 68.26801258958622
    alpha_midstroke_deg: 24.610677641002695
    flip_phase_deg: -22.97641430327739
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [0.20171367644905258, 0.35709070267633536]
    - [0.20171367644905258, -0.35709070267633536]
    - [0.10036285201037395, 0.0]
    - [2.5518400759821333e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023346202479403616}
  stable: true
  collocation_multipliers:
  - [0.20171367644905258, 0.35709070267633536]
  - [0.20171367644905258, -0.35709070267633536]
  - [0.10036285201037395, 0.0]
  - [2.5518400759821333e-07, 0.0]
  arclength: 48.04771609048216
  newton_iterations: 5
- parameter: 12.290497586878109
  frequency_hz: 12.2904975869
  initial_state: [-0.681199154382756, -0.7855992326413133, 50.973612227811174, -232.00374309505253]
  metrics:
    stroke_amplitude_deg: 52.70671770001835
    mean_lift_N: 0.029772908440177055
    mean_lift_gf: 3.035991744395594
    mean_drag_N: 0.01990100803709758
    lift_to_drag: 1.4960502696485127
    lift_coefficient: 1.346055473487524
    aero_power_W: 0.10788294121134083
    damping_power_W: 0.0023365450654424893
    input_power_W: 0.11020746223253836
    rotation_amplitude_deg: 68.2401145080318
    alpha_midstroke_deg: 24.57256286276308
    flip_phase_deg: -22.70869627839284
    flip_duration: 0.197
    floquet_multipliers:
    - [0.31164765469680844, 0.13964361379731463]
    - [0.31164765469680844, -0.13964361379731463]
    - [3.392027942348334e-05, 0.00019855058285789213]
    - [3.392027942348334e-05, -0.00019855058285789213]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001091037213033052}
  stable: true
  collocation_multipliers:
  - [0.31164765469680844, 0.13964361379731463]
  - [0.31164765469680844, -0.13964361379731463]
  - [3.392027942348334e-05, 0.00019855058285789213]
  - [3.392027942348334e-05, -0.00019855058285789213]
  arclength: 48.17133324896002
  newton_iterations: 7
- parameter: 12.30610643832574
  frequency_hz: 12.3061064383
  initial_state: [-0.6798169680605506, -0.7763728237541585, 50.505364052700294, -231.2387360461163]
  metrics:
    stroke_amplitude_deg: 52.39414267701862
    mean_lift_N: 0.029548932006544
    mean_lift_gf: 3.0131525043255345
    mean_drag_N: 0.01981482780283075
    lift_to_drag: 1.4912535350078913
    lift_coefficient: 1.348489436991736
    aero_power_W: 0.1067133848448605
    damping_power_W: 0.0023265640573548914
    input_power_W: 0.10904445757796244
    rotation_amplitude_deg: 68.22228354394412
    alpha_midstroke_deg: 24.64909401565175
    flip_phase_deg: -22.587542821327023
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [0.3250163714467099, 0.0]
    - [0.3018245624647416, 0.0]
    - [-5.9226912672566515e-05, 0.00021215132792963545]
    - [-5.9226912672566515e-05, -0.00021215132792963545]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1347133519636525e-05}
  stable: true
  collocation_multipliers:
  - [0.3250163714467099, 0.0]
  - [0.3018245624647416, 0.0]
  - [-5.9226912672566515e-05, 0.00021215132792963545]
  - [-5.9226912672566515e-05, -0.00021215132792963545]
  arclength: 48.24550354404673
  newton_iterations: 5
- parameter: 12.326897075781785
  frequency_hz: 12.3268970758
  initial_state: [-0.6773844574697921, -0.7651099233693374, 49.85552329002286, -230.06523653615403]
  metrics:
    stroke_amplitude_deg: 51.944472796587135
    mean_lift_N: 0.029225309991626904
    mean_lift_gf: 2.9801522427767795
    mean_drag_N: 0.019704275872628386
    lift_to_drag: 1.4831963468510092
    lift_coefficient: 1.3523386869821206
    aero_power_W: 0.10512858651406254
    damping_power_W: 0.002314544087384225
    input_power_W: 0.10742483175524327
    rotation_amplitude_deg: 68.20162038581137
    alpha_midstroke_deg: 24.63256288924361
    flip_phase_deg: -22.407882369445485
    flip_duration: 0.20075
    floquet_multipliers:
    - [0.2013782171395183, 0.3655727814436331]
    - [0.2013782171395183, -0.3655727814436331]
    - [0.08611563144169432, 0.0]
    - [3.7053733554211866e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001703409342561173}
  stable: true
  collocation_multipliers:
  - [0.2013782171395183, 0.3655727814436331]
  - [0.2013782171395183, -0.3655727814436331]
  - [0.08611563144169432, 0.0]
  - [3.7053733554211866e-07, 0.0]
  arclength: 48.341924927659456
  newton_iterations: 5
- parameter: 12.34994460482146
  frequency_hz: 12.3499446048
  initial_state: [-0.6751383300784558, -0.7494832446094587, 49.15326955187167, -229.01331974205965]
  metrics:
    stroke_amplitude_deg: 51.46865652693391
    mean_lift_N: 0.028864590844501107
    mean_lift_gf: 2.9433691265112047
    mean_drag_N: 0.019563825040258
    lift_to_drag: 1.4754063065430305
    lift_coefficient: 1.3553838093355755
    aero_power_W: 0.10336908937768327
    damping_power_W: 0.002303742769832284
    input_power_W: 0.10565377489700095
    rotation_amplitude_deg: 68.17895428069683
    alpha_midstroke_deg: 24.620326674363316
    flip_phase_deg: -22.259911988173855
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.2545993568137056, 0.23697390302507068]
    - [0.2545993568137056, -0.23697390302507068]
    - [0.0039719687043241, 0.0]
    - [1.2842853698874903e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018037453496746013}
  stable: true
  collocation_multipliers:
  - [0.2545993568137056, 0.23697390302507068]
  - [0.2545993568137056, -0.23697390302507068]
  - [0.0039719687043241, 0.0]
  - [1.2842853698874903e-05, 0.0]
  arclength: 48.467272726356
  newton_iterations: 5
- parameter: 12.363883154465523
  frequency_hz: 12.3638831545
  initial_state: [-0.6743915186650583, -0.7375618243972092, 48.75705602957713, -228.60298551598896]
  metrics:
    stroke_amplitude_deg: 51.216648792337615
    mean_lift_N: 0.02866146736370989
    mean_lift_gf: 2.9226562958512736
    mean_drag_N: 0.019465900419252415
    lift_to_drag: 1.4723936086389695
    lift_coefficient: 1.3560599551413863
    aero_power_W: 0.10232700499526201
    damping_power_W: 0.002298029747537729
    input_power_W: 0.10464761108547638
    rotation_amplitude_deg: 68.16291057590776
    alpha_midstroke_deg: 24.683020564229064
    flip_phase_deg: -22.214189511842292
    flip_duration: 0.201
    floquet_multipliers:
    - [0.2299954646699353, 0.358905320244813]
    - [0.2299954646699353, -0.358905320244813]
    - [0.035044180612709995, 0.0]
    - [1.0074444160817474e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021573681847545834}
  stable: true
  collocation_multipliers:
  - [0.2299954646699353, 0.358905320244813]
  - [0.2299954646699353, -0.358905320244813]
  - [0.035044180612709995, 0.0]
  - [1.0074444160817474e-06, 0.0]
  arclength: 48.54874879550876
  newton_iterations: 4
- parameter: 12.371599757314861
  frequency_hz: 12.3715997573
  initial_state: [-0.6734813489887571, -0.7314042032236574, 48.51165415996856, -228.26459085948926]
  metrics:
    stroke_amplitude_deg: 51.0443873286858
    mean_lift_N: 0.028523771081574466
    mean_lift_gf: 2.9086151827152458
    mean_drag_N: 0.01941351850253626
    lift_to_drag: 1.4692736444374062
    lift_coefficient: 1.356974853851728
    aero_power_W: 0.10171223354798967
    damping_power_W: 0.0022960446008823032
    input_power_W: 0.10401423509801172
    rotation_amplitude_deg: 68.15833150190922
    alpha_midstroke_deg: 24.700112548191296
    flip_phase_deg: -22.178162108066957
    flip_duration: 0.20075
    floquet_multipliers:
    - [0.25095561029482816, 0.2307471150975856]
    - [0.25095561029482816, -0.2307471150975856]
    - [0.004021391519544298, 0.0]
    - [1.4363941577936286e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.727051815683904e-05}
  stable: true
  collocation_multipliers:
  - [0.25095561029482816, 0.2307471150975856]
  - [0.25095561029482816, -0.2307471150975856]
  - [0.004021391519544298, 0.0]
  - [1.4363941577936286e-05, 0.0]
  arclength: 48.601708240458045
  newton_iterations: 5
- parameter: 12.381879322108412
  frequency_hz: 12.3818793221
  initial_state: [-0.6727544314443082, -0.7215154344428941, 48.207022816812255, -227.97119907060517]
  metrics:
    stroke_amplitude_deg: 50.843379213347745
    mean_lift_N: 0.028354388524740384
    mean_lift_gf: 2.891342968775309
    mean_drag_N: 0.019335990068042284
    lift_to_drag: 1.4664047935979927
    lift_coefficient: 1.357347065669221
    aero_power_W: 0.1009141338158113
    damping_power_W: 0.002293590346677866
    input_power_W: 0.10322433063198444
    rotation_amplitude_deg: 68.14811974182054
    alpha_midstroke_deg: 24.695682776934476
    flip_phase_deg: -22.160333348753802
    flip_duration: 0.19975
    floquet_multipliers:
    - [0.2671689013069358, 0.37849531036211675]
    - [0.2671689013069358, -0.37849531036211675]
    - [0.014330810232044367, 0.0]
    - [2.1576644978028513e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016087747330116266}
  stable: true
  collocation_multipliers:
  - [0.2671689013069358, 0.37849531036211675]
  - [0.2671689013069358, -0.37849531036211675]
  - [0.014330810232044367, 0.0]
  - [2.1576644978028513e-06, 0.0]
  arclength: 48.67055551889212
  newton_iterations: 4
- parameter: 12.394431646845954
  frequency_hz: 12.3944316468
  initial_state: [-0.671785569638915, -0.7077462896654273, 47.82588438397966, -227.6631603637038]
  metrics:
    stroke_amplitude_deg: 50.58650774557352
    mean_lift_N: 0.028129000142787658
    mean_lift_gf: 2.8683597500459035
    mean_drag_N: 0.019232436572109185
    lift_to_drag: 1.4625811990759527
    lift_coefficient: 1.3575137441833094
    aero_power_W: 0.099907245796645
    damping_power_W: 0.0022924733342463395
    input_power_W: 0.10221655263156362
    rotation_amplitude_deg: 68.13984997717154
    alpha_midstroke_deg: 24.632983999349474
    flip_phase_deg: -22.164383476126133
    flip_duration: 0.19825
    floquet_multipliers:
    - [0.2002854365365151, 0.14305696538765206]
    - [0.2002854365365151, -0.14305696538765206]
    - [0.0011724951665161222, 0.0]
    - [0.00010597805126456224, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016468468402523536}
  stable: true
  collocation_multipliers:
  - [0.2002854365365151, 0.14305696538765206]
  - [0.2002854365365151, -0.14305696538765206]
  - [0.0011724951665161222, 0.0]
  - [0.00010597805126456224, 0.0]
  arclength: 48.76005698085642
  newton_iterations: 6
- parameter: 12.40591568401817
  frequency_hz: 12.405915684
  initial_state: [-0.6709569520224683, -0.6919132740628237, 47.470463878619405, -227.50855690859635]
  metrics:
    stroke_amplitude_deg: 50.343708073024224
    mean_lift_N: 0.027899207979101857
    mean_lift_gf: 2.8449274705533343
    mean_drag_N: 0.01912327806788045
    lift_to_drag: 1.4589134708008824
    lift_coefficient: 1.3569267196670602
    aero_power_W: 0.09894378349883573
    damping_power_W: 0.0022941987483527356
    input_power_W: 0.10124613537203708
    rotation_amplitude_deg: 68.13301039330511
    alpha_midstroke_deg: 24.71712851932347
    flip_phase_deg: -22.218454169540713
    flip_duration: 0.19625
    floquet_multipliers:
    - [0.15762564716829525, 0.12307569616266877]
    - [0.15762564716829525, -0.12307569616266877]
    - [0.0003108207304541627, 0.00032660218525821984]
    - [0.0003108207304541627, -0.00032660218525821984]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.052776354038306e-05}
  stable: true
  collocation_multipliers:
  - [0.15762564716829525, 0.12307569616266877]
  - [0.15762564716829525, -0.12307569616266877]
  - [0.0003108207304541627, 0.00032660218525821984]
  - [0.0003108207304541627, -0.00032660218525821984]
  arclength: 48.849558442820715
  newton_iterations: 8
- parameter: 12.412214517451428
  frequency_hz: 12.4122145175
  initial_state: [-0.6706408534261963, -0.680992649669541, 47.276147297903734, -227.52027995415014]
  metrics:
    stroke_amplitude_deg: 50.21187943280878
    mean_lift_N: 0.027762842102079785
    mean_lift_gf: 2.8310220209836983
    mean_drag_N: 0.019053035852134817
    lift_to_drag: 1.4571348270973348
    lift_coefficient: 1.356016562257762
    aero_power_W: 0.09839449211503318
    damping_power_W: 0.002296550579975402
    input_power_W: 0.10069730209926311
    rotation_amplitude_deg: 68.13059559509122
    alpha_midstroke_deg: 24.67139048405955
    flip_phase_deg: -22.28344366723497
    flip_duration: 0.19475
    floquet_multipliers:
    - [0.3774830964529278, 0.17772033855859926]
    - [0.3774830964529278, -0.17772033855859926]
    - [0.027472710379690134, 0.0]
    - [1.740457488465757e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.216059540864679e-05}
  stable: true
  collocation_multipliers:
  - [0.3774830964529278, 0.17772033855859926]
  - [0.3774830964529278, -0.17772033855859926]
  - [0.027472710379690134, 0.0]
  - [1.740457488465757e-06, 0.0]
  arclength: 48.90325931999929
  newton_iterations: 5
- parameter: 12.417287216281125
  frequency_hz: 12.4172872163
  initial_state: [-0.6703528577047093, -0.6684694899520519, 47.10609074529274, -227.6527396707405]
  metrics:
    stroke_amplitude_deg: 50.088512381872604
    mean_lift_N: 0.027620440343860027
    mean_lift_gf: 2.816501082822373
    mean_drag_N: 0.018980006828421544
    lift_to_drag: 1.4552386937237503
    lift_coefficient: 1.3546074168920004
    aero_power_W: 0.097893934042703
    damping_power_W: 0.0023016937268320412
    input_power_W: 0.10018113910693786
    rotation_amplitude_deg: 68.1332943502887
    alpha_midstroke_deg: 24.66412548699804
    flip_phase_deg: -22.39239472540956
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [0.688853089954894, 0.0]
    - [0.1319223115633748, 0.04046017840872981]
    - [0.1319223115633748, -0.04046017840872981]
    - [6.504764638125036e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014462465416476708}
  stable: true
  collocation_multipliers:
  - [0.688853089954894, 0.0]
  - [0.1319223115633748, 0.04046017840872981]
  - [0.1319223115633748, -0.04046017840872981]
  - [6.504764638125036e-07, 0.0]
  arclength: 48.97307046033145
  newton_iterations: 5
- parameter: 12.423290081895084
  frequency_hz: 12.4232900819
  initial_state: [-0.6704627197611924, -0.6500649342937449, 46.92027228269325, -227.9724560244396]
  metrics:
    stroke_amplitude_deg: 49.961596262007575
    mean_lift_N: 0.027450554406876725
    mean_lift_gf: 2.7991775383924913
    mean_drag_N: 0.018877684613567907
    lift_to_drag: 1.454127186082305
    lift_coefficient: 1.3518167647840627
    aero_power_W: 0.09729540485587511
    damping_power_W: 0.0023089832529915354
    input_power_W: 0.09959009870701137
    rotation_amplitude_deg: 68.13491824449368
    alpha_midstroke_deg: 24.653082584460503
    flip_phase_deg: -22.580701729914328
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [0.8321636947854667, 0.0]
    - [0.0923300970807313, 0.15362829147902946]
    - [0.0923300970807313, -0.15362829147902946]
    - [3.5428170179895287e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014348215375621748}
  stable: true
  collocation_multipliers:
  - [0.8321636947854667, 0.0]
  - [0.0923300970807313, 0.15362829147902946]
  - [0.0923300970807313, -0.15362829147902946]
  - [3.5428170179895287e-07, 0.0]
  arclength: 49.06382494276325
  newton_iterations: 8
- parameter: 12.42743762260983
  frequency_hz: 12.4274376226
  initial_state: [-0.6708113123875314, -0.6383235132126113, 46.81161615847462, -228.17536301628073]
  metrics:
    stroke_amplitude_deg: 49.89855129340452
    mean_lift_N: 0.027358800491086098
    mean_lift_gf: 2.7898212428389
    mean_drag_N: 0.018811511324015154
    lift_to_drag: 1.4543648311850044
    lift_coefficient: 1.3498035495023
    aero_power_W: 0.09692782758539822
    damping_power_W: 0.0023122152841279315
    input_power_W: 0.09925419923131239
    rotation_amplitude_deg: 68.1313646524768
    alpha_midstroke_deg: 24.72284303098118
    flip_phase_deg: -22.69958467715145
    flip_duration: 0.18925
    floquet_multipliers:
    - [0.21383461373273543, 0.0]
    - [0.04528183364545278, 0.17399389280869174]
    - [0.04528183364545278, -0.17399389280869174]
    - [1.3975436004381796e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014262733361275853}
  stable: true
  collocation_multipliers:
  - [0.21383461373273543, 0.0]
  - [0.04528183364545278, 0.17399389280869174]
  - [0.04528183364545278, -0.17399389280869174]
  - [1.3975436004381796e-06, 0.0]
  arclength: 49.11827763222233
  newton_iterations: 4
- parameter: 12.428369582392541
  frequency_hz: 12.4283695824
  initial_state: [-0.6712167117464619, -0.6227871812263656, 46.76640754975804, -228.65412597933053]
  metrics:
    stroke_amplitude_deg: 49.8569114140294
    mean_lift_N: 0.02725277053164992
    mean_lift_gf: 2.7790091959690537
    mean_drag_N: 0.018740167601179455
    lift_to_drag: 1.4542436925662663
    lift_coefficient: 1.3466172396009304
    aero_power_W: 0.09668876211654624
    damping_power_W: 0.0023217009818491726
    input_power_W: 0.09900678913814218
    rotation_amplitude_deg: 68.1390308331176
    alpha_midstroke_deg: 24.67437077694266
    flip_phase_deg: -22.92479774708339
    flip_duration: 0.187
    floquet_multipliers:
    - [0.4354777770751319, 0.0]
    - [0.026955063256063817, 0.2646291387945478]
    - [0.026955063256063817, -0.2646291387945478]
    - [3.245866964346875e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.710816485637914e-05}
  stable: true
  collocation_multipliers:
  - [0.4354777770751319, 0.0]
  - [0.026955063256063817, 0.2646291387945478]
  - [0.026955063256063817, -0.2646291387945478]
  - [3.245866964346875e-07, 0.0]
  arclength: 49.18906612851914
  newton_iterations: 5
- parameter: 12.429472640871932
  frequency_hz: 12.4294726409
  initial_state: [-0.672216185093494, -0.6010246066670851, 46.73555329409544, -229.33401618362387]
  metrics:
    stroke_amplitude_deg: 49.83387241695058
    mean_lift_N: 0.027134550129188167
    mean_lift_gf: 2.766954069859551
    mean_drag_N: 0.018641711772754983
    lift_to_drag: 1.4555825376962184
    lift_coefficient: 1.3417775444396105
    aero_power_W: 0.09642399147728407
    damping_power_W: 0.0023335441232052467
    input_power_W: 0.09876170259346387
    rotation_amplitude_deg: 68.149137270334
    alpha_midstroke_deg: 24.693475531923273
    flip_phase_deg: -23.24878008558669
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [1.1692710559748996, 0.0]
    - [0.06976199347244688, 0.2947978534979744]
    - [0.06976199347244688, -0.2947978534979744]
    - [9.888695128632801e-08, 0.0]
    stable: false
    periodicity_residual: 0.0021371603847298516
  verification: {status: verified, energy_balance_error: 4.2192397104576705e-05}
  stable: false
  collocation_multipliers:
  - [1.5406247206144232, 0.0]
  - [0.08552420696428942, 0.2905459197864438]
  - [0.08552420696428942, -0.2905459197864438]
  - [7.511368546729717e-08, 0.0]
  arclength: 49.28109117370498
  newton_iterations: 5
- parameter: 12.424192499592424
  frequency_hz: 12.4241924996
  initial_state: [-0.674105638456277, -0.5699586637661398, 46.88016018879471, -230.60721937489328]
  metrics:
    stroke_amplitude_deg: 49.90725179465783
    mean_lift_N: 0.027026955400416094
    mean_lift_gf: 2.755982460923567
    mean_drag_N: 0.018526744278922404
    lift_to_drag: 1.4588076023246164
    lift_coefficient: 1.333662812583682
    aero_power_W: 0.09650230770861426
    damping_power_W: 0.002355456060329635
    input_power_W: 0.09883820599153534
    rotation_amplitude_deg: 68.17116283299228
    alpha_midstroke_deg: 24.692851709112137
    flip_phase_deg: -23.820406081030505
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [4.6758670156436235, 0.0]
    - [0.0880928833410584, 0.2837049050440993]
    - [0.0880928833410584, -0.2837049050440993]
    - [2.644907109597096e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019787669365661765}
  stable: false
  collocation_multipliers:
  - [4.6758670156436235, 0.0]
  - [0.0880928833410584, 0.2837049050440993]
  - [0.0880928833410584, -0.2837049050440993]
  - [2.644907109597096e-08, 0.0]
  arclength: 49.40072373244658
  newton_iterations: 5
- parameter: 12.4192629655783
  frequency_hz: 12.4192629656
  initial_state: [-0.6756968376231183, -0.5487886129095787, 47.033256291180614, -231.4908670144792]
  metrics:
    stroke_amplitude_deg: 49.99631580806917
    mean_lift_N: 0.0269821975367247
    mean_lift_gf: 2.7514184289971295
    mean_drag_N: 0.018454400151634878
    lift_to_drag: 1.4621010336298763
    lift_coefficient: 1.3277681213565808
    aero_power_W: 0.09668635945761815
    damping_power_W: 0.002370133046404636
    input_power_W: 0.09903298397572699
    rotation_amplitude_deg: 68.18656131945541
    alpha_midstroke_deg: 24.7760588172808
    flip_phase_deg: -24.234592111605405
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [5.095743755204683, 0.0]
    - [0.09992299631664374, 0.31080901794171106]
    - [0.09992299631664374, -0.31080901794171106]
    - [2.1213078815360418e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023738079326741303}
  stable: false
  collocation_multipliers:
  - [5.095743755204683, 0.0]
  - [0.09992299631664374, 0.31080901794171106]
  - [0.09992299631664374, -0.31080901794171106]
  - [2.1213078815360418e-08, 0.0]
  arclength: 49.47848489562862
  newton_iterations: 5
- parameter: 12.469807721646625
  frequency_hz: 12.4698077216
  initial_state: [-0.6689293328556128, -0.48704781168923644, 45.89630233865103, -228.81324598068673]
  metrics:
    stroke_amplitude_deg: 49.048474800755876
    mean_lift_N: 0.02624689243940944
    mean_lift_gf: 2.676438176075361
    mean_drag_N: 0.018107334621602376
    lift_to_drag: 1.4495171701359306
    lift_coefficient: 1.3311283542298853
    aero_power_W: 0.09385619749480587
    damping_power_W: 0.002344979266882261
    input_power_W: 0.09620917418321302
    rotation_amplitude_deg: 68.15334859007028
    alpha_midstroke_deg: 24.746844443991503
    flip_phase_deg: -24.776993070227835
    flip_duration: 0.1845
    floquet_multipliers:
    - [0.1816535976571788, 0.4261267736517156]
    - [0.1816535976571788, -0.4261267736517156]
    - [1.7619342756387822e-06, 0.0]
    - [0.041754261170613496, 0.0]
    stable: true
    periodicity_residual: 0.0004757476217213138
  verification: {status: verified, energy_balance_error: 8.31253525746572e-05}
  stable: true
  collocation_multipliers:
  - [0.1763323070815182, 0.431026789302381]
  - [0.1763323070815182, -0.431026789302381]
  - [0.0459376832893124, 0.0]
  - [1.6108000998513555e-06, 0.0]
  arclength: 49.529029651696945
  newton_iterations: 3
- parameter: 12.488256614372796
  frequency_hz: 12.4882566144
  initial_state: [-0.6657688095677164, -0.4846221956376022, 45.44061396224113, -227.5032338584066]
  metrics:
    stroke_amplitude_deg: 48.70071235002863
    mean_lift_N: 0.0260501688399874
    mean_lift_gf: 2.656377951694758
    mean_drag_N: 0.01805464740337132
    lift_to_drag: 1.4428511539429505
    lift_coefficient: 1.3361304381765695
    aero_power_W: 0.09285929616140298
    damping_power_W: 0.0023291075564396855
    input_power_W: 0.09519492034202358
    rotation_amplitude_deg: 68.1327218222671
    alpha_midstroke_deg: 24.823873451716565
    flip_phase_deg: -24.619311166726437
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [0.20610341837773816, 0.40629563808852165]
    - [0.20610341837773816, -0.40629563808852165]
    - [0.03265265822547237, 0.0]
    - [2.3720313023403613e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.845558730967303e-05}
  stable: true
  collocation_multipliers:
  - [0.20610341837773816, 0.40629563808852165]
  - [0.20610341837773816, -0.40629563808852165]
  - [0.03265265822547237, 0.0]
  - [2.3720313023403613e-06, 0.0]
  arclength: 49.59473783458577
  newton_iterations: 4
- parameter: 12.513260262626105
  frequency_hz: 12.5132602626
  initial_state: [-0.6617011035277846, -0.48118741670825216, 44.833188577339236, -225.77960513916125]
  metrics:
    stroke_amplitude_deg: 48.244489463034114
    mean_lift_N: 0.025789755928897443
    mean_lift_gf: 2.629823224944037
    mean_drag_N: 0.017979664442710742
    lift_to_drag: 1.4343847189736092
    lift_coefficient: 1.3425282043255933
    aero_power_W: 0.0915246298772476
    damping_power_W: 0.002308333343148928
    input_power_W: 0.09384750941829127
    rotation_amplitude_deg: 68.10716074363398
    alpha_midstroke_deg: 24.74391772610265
    flip_phase_deg: -24.40487426337609
    flip_duration: 0.19475
    floquet_multipliers:
    - [0.08582158566622863, 0.4662876845577021]
    - [0.08582158566622863, -0.4662876845577021]
    - [0.09147074518417482, 0.0]
    - [9.007859485575615e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001549982304794634}
  stable: true
  collocation_multipliers:
  - [0.08582158566622863, 0.4662876845577021]
  - [0.08582158566622863, -0.4662876845577021]
  - [0.09147074518417482, 0.0]
  - [9.007859485575615e-07, 0.0]
  arclength: 49.68015847234124
  newton_iterations: 5
- parameter: 12.547642385717491
  frequency_hz: 12.5476423857
  initial_state: [-0.6556065586548029, -0.47899432836961914, 44.001835090378734, -223.36779423373414]
  metrics:
    stroke_amplitude_deg: 47.602197288849005
    mean_lift_N: 0.02542524049154317
    mean_lift_gf: 2.592652994808948
    mean_drag_N: 0.017886814106631885
    lift_to_drag: 1.421451597806692
    lift_coefficient: 1.3520706192267966
    aero_power_W: 0.08973280087770957
    damping_power_W: 0.0022805322696430133
    input_power_W: 0.09200338738769473
    rotation_amplitude_deg: 68.07076466949886
    alpha_midstroke_deg: 24.83175212669984
    flip_phase_deg: -24.074224976767276
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [0.2238012657216138, 0.3737634596160618]
    - [0.2238012657216138, -0.3737634596160618]
    - [0.029338750905501906, 0.0]
    - [3.7423798574364477e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001081021029796036}
  stable: true
  collocation_multipliers:
  - [0.2238012657216138, 0.3737634596160618]
  - [0.2238012657216138, -0.3737634596160618]
  - [0.029338750905501906, 0.0]
  - [3.7423798574364477e-06, 0.0]
  arclength: 49.79120530142335
  newton_iterations: 5
- parameter: 12.568994985500467
  frequency_hz: 12.5689949855
  initial_state: [-0.6521780538694648, -0.476326512536376, 43.493057339435225, -221.94391567669103]
  metrics:
    stroke_amplitude_deg: 47.221524349091
    mean_lift_N: 0.025200802297149598
    mean_lift_gf: 2.569766668245486
    mean_drag_N: 0.017820593948558908
    lift_to_drag: 1.4141393025336007
    lift_coefficient: 1.3572061777493767
    aero_power_W: 0.08861940620002234
    damping_power_W: 0.002264627780676791
    input_power_W: 0.09087250645864903
    rotation_amplitude_deg: 68.05106969152857
    alpha_midstroke_deg: 24.784135987778175
    flip_phase_deg: -23.882451667825887
    flip_duration: 0.21375000000000002
    floquet_multipliers:
    - [0.1352307142587139, 0.43361716232960407]
    - [0.1352307142587139, -0.43361716232960407]
    - [0.07194884687810824, 0.0]
    - [1.4958329120457706e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012685379219019329}
  stable: true
  collocation_multipliers:
  - [0.1352307142587139, 0.43361716232960407]
  - [0.1352307142587139, -0.43361716232960407]
  - [0.07194884687810824, 0.0]
  - [1.4958329120457706e-06, 0.0]
  arclength: 49.86338574032673
  newton_iterations: 4
- parameter: 12.597297686250066
  frequency_hz: 12.5972976863
  initial_state: [-0.6480237666539731, -0.4713286107675757, 42.829118821930784, -220.14608677788738]
  metrics:
    stroke_amplitude_deg: 46.73815223848962
    mean_lift_N: 0.02490710630896678
    mean_lift_gf: 2.539818012161827
    mean_drag_N: 0.017722403725051947
    lift_to_drag: 1.4054022634502292
    lift_coefficient: 1.3631322203027256
    aero_power_W: 0.08714198512952635
    damping_power_W: 0.002244705990891568
    input_power_W: 0.0893961379671725
    rotation_amplitude_deg: 68.02063975062828
    alpha_midstroke_deg: 24.812500183254258
    flip_phase_deg: -23.646353158170257
    flip_duration: 0.22525000000000003
    floquet_multipliers:
    - [0.15882714539629453, 0.41550664700128537]
    - [0.15882714539629453, -0.41550664700128537]
    - [0.058243560038534176, 0.0]
    - [2.1431148387221016e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001056739918456345}
  stable: true
  collocation_multipliers:
  - [0.15882714539629453, 0.41550664700128537]
  - [0.15882714539629453, -0.41550664700128537]
  - [0.058243560038534176, 0.0]
  - [2.1431148387221016e-06, 0.0]
  arclength: 49.957220310901114
  newton_iterations: 5
- parameter: 12.61526308170755
  frequency_hz: 12.6152630817
  initial_state: [-0.6448976319318034, -0.47019092274787416, 42.40738344327388, -218.95218239432586]
  metrics:
    stroke_amplitude_deg: 46.41281009425136
    mean_lift_N: 0.024714868067400232
    mean_lift_gf: 2.5202151669938493
    mean_drag_N: 0.01767058178184274
    lift_to_drag: 1.3986448421746809
    lift_coefficient: 1.3677367500325988
    aero_power_W: 0.08623736354012906
    damping_power_W: 0.002232491338523075
    input_power_W: 0.08845766213718442
    rotation_amplitude_deg: 68.00479506750553
    alpha_midstroke_deg: 24.798927159355117
    flip_phase_deg: -23.47033970660813
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [0.21403947599629408, 0.356927592358619]
    - [0.21403947599629408, -0.356927592358619]
    - [0.033392410783240026, 0.0]
    - [4.306598092074158e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001378370304293931}
  stable: true
  collocation_multipliers:
  - [0.21403947599629408, 0.356927592358619]
  - [0.21403947599629408, -0.356927592358619]
  - [0.033392410783240026, 0.0]
  - [4.306598092074158e-06, 0.0]
  arclength: 50.018212781774466
  newton_iterations: 5
- parameter: 12.638257792576724
  frequency_hz: 12.6382577926
  initial_state: [-0.6417006553871086, -0.4651373503790363, 41.87616834517044, -217.55978987101946]
  metrics:
    stroke_amplitude_deg: 46.03202361652724
    mean_lift_N: 0.024474333665701033
    mean_lift_gf: 2.495687484074687
    mean_drag_N: 0.017583158739084778
    lift_to_drag: 1.3919190532755747
    lift_coefficient: 1.371920335382564
    aero_power_W: 0.08504448562236716
    damping_power_W: 0.0022181392789419334
    input_power_W: 0.0872713278342717
    rotation_amplitude_deg: 67.98146806493426
    alpha_midstroke_deg: 24.81547910010322
    flip_phase_deg: -23.291529173205276
    flip_duration: 0.23725000000000002
    floquet_multipliers:
    - [0.1976320676156007, 0.38438186358469756]
    - [0.1976320676156007, -0.38438186358469756]
    - [0.039976778104742046, 0.0]
    - [3.6187956982299714e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.972270593998188e-05}
  stable: true
  collocation_multipliers:
  - [0.1976320676156007, 0.38438186358469756]
  - [0.1976320676156007, -0.38438186358469756]
  - [0.039976778104742046, 0.0]
  - [3.6187956982299714e-06, 0.0]
  arclength: 50.09750299390982
  newton_iterations: 4
- parameter: 12.669478472781618
  frequency_hz: 12.6694784728
  initial_state: [-0.6367869007939595, -0.46038428472331216, 41.157367512396085, -215.63081306809482]
  metrics:
    stroke_amplitude_deg: 45.494475750751825
    mean_lift_N: 0.024139009748570833
    mean_lift_gf: 2.461493960584994
    mean_drag_N: 0.017474678401049985
    lift_to_drag: 1.3813707579946315
    lift_coefficient: 1.3784696725010281
    aero_power_W: 0.08346835400038449
    damping_power_W: 0.002200050582595394
    input_power_W: 0.08566226746512644
    rotation_amplitude_deg: 67.95470128402455
    alpha_midstroke_deg: 24.89343895786712
    flip_phase_deg: -23.02314103961444
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [0.1814379469340097, 0.37319821768794287]
    - [0.1814379469340097, -0.37319821768794287]
    - [0.039732960355433576, 0.0]
    - [4.291706649751719e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.164318707705799e-05}
  stable: true
  collocation_multipliers:
  - [0.1814379469340097, 0.37319821768794287]
  - [0.1814379469340097, -0.37319821768794287]
  - [0.039732960355433576, 0.0]
  - [4.291706649751719e-06, 0.0]
  arclength: 50.20058026968578
  newton_iterations: 7
- parameter: 12.686971150193116
  frequency_hz: 12.6869711502
  initial_state: [-0.634074997344153, -0.4572773934627355, 40.75786391137953, -214.57980922582186]
  metrics:
    stroke_amplitude_deg: 45.19657704466197
    mean_lift_N: 0.023949227011473912
    mean_lift_gf: 2.4421415071888886
    mean_drag_N: 0.017411273632999463
    lift_to_drag: 1.3755011561063006
    lift_coefficient: 1.3819014659110609
    aero_power_W: 0.0825889581945146
    damping_power_W: 0.00219084965923352
    input_power_W: 0.0847650627113842
    rotation_amplitude_deg: 67.93929578664174
    alpha_midstroke_deg: 24.90100181729761
    flip_phase_deg: -22.879969792941537
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.09327275537946572, 0.44099862259426237]
    - [0.09327275537946572, -0.44099862259426237]
    - [0.1037912321738286, 0.0]
    - [1.4312774243178303e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017395306382447803}
  stable: true
  collocation_multipliers:
  - [0.09327275537946572, 0.44099862259426237]
  - [0.09327275537946572, -0.44099862259426237]
  - [0.1037912321738286, 0.0]
  - [1.4312774243178303e-06, 0.0]
  arclength: 50.26242663515136
  newton_iterations: 5
- parameter: 12.710199358966172
  frequency_hz: 12.710199359
  initial_state: [-0.6310222129003791, -0.4504107884706099, 40.23367746960368, -213.28300943354316]
  metrics:
    stroke_amplitude_deg: 44.82586995519411
    mean_lift_N: 0.023700248521954355
    mean_lift_gf: 2.4167527669443034
    mean_drag_N: 0.017311689063495797
    lift_to_drag: 1.3690315505914301
    lift_coefficient: 1.3851706872545977
    aero_power_W: 0.08139986212377555
    damping_power_W: 0.0021797836016487788
    input_power_W: 0.08358464513102433
    rotation_amplitude_deg: 67.91647594844284
    alpha_midstroke_deg: 24.87884428449358
    flip_phase_deg: -22.729111029653083
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [0.12189619593589993, 0.42742169716165407]
    - [0.12189619593589993, -0.42742169716165407]
    - [0.0701035926554537, 0.0]
    - [2.536300877896335e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9812488192836535e-05}
  stable: true
  collocation_multipliers:
  - [0.12189619593589993, 0.42742169716165407]
  - [0.12189619593589993, -0.42742169716165407]
  - [0.0701035926554537, 0.0]
  - [2.536300877896335e-06, 0.0]
  arclength: 50.342826910256605
  newton_iterations: 5
- parameter: 12.724292713118567
  frequency_hz: 12.7242927131
  initial_state: [-0.6289940778889518, -0.4466340341575061, 39.91513073029854, -212.4886969489447]
  metrics:
    stroke_amplitude_deg: 44.59364106493276
    mean_lift_N: 0.023544451823541073
    mean_lift_gf: 2.400865925014258
    mean_drag_N: 0.017253757238817037
    lift_to_drag: 1.364598533389087
    lift_coefficient: 1.387356216219276
    aero_power_W: 0.08068887865292419
    damping_power_W: 0.0021738304602431646
    input_power_W: 0.08286415243517585
    rotation_amplitude_deg: 67.90475581003135
    alpha_midstroke_deg: 24.91097787744669
    flip_phase_deg: -22.63396332966859
    flip_duration: 0.23725000000000002
    floquet_multipliers:
    - [0.15682933478683186, 0.398854052370004]
    - [0.15682933478683186, -0.398854052370004]
    - [0.03832068591433429, 0.0]
    - [5.135688150833909e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.741793002254101e-05}
  stable: true
  collocation_multipliers:
  - [0.15682933478683186, 0.398854052370004]
  - [0.15682933478683186, -0.398854052370004]
  - [0.03832068591433429, 0.0]
  - [5.135688150833909e-06, 0.0]
  arclength: 50.39508708907502
  newton_iterations: 4
- parameter: 12.74205186003541
  frequency_hz: 12.74205186
  initial_state: [-0.6266095299197307, -0.44066981526537646, 39.514772193462456, -211.52530753204147]
  metrics:
    stroke_amplitude_deg: 44.308269887441085
    mean_lift_N: 0.023346649848268192
    mean_lift_gf: 2.3806957368997765
    mean_drag_N: 0.01717348579466914
    lift_to_drag: 1.359459001358669
    lift_coefficient: 1.3895968455283374
    aero_power_W: 0.07978128182880787
    damping_power_W: 0.002167057384410376
    input_power_W: 0.08195519575747846
    rotation_amplitude_deg: 67.8917528874044
    alpha_midstroke_deg: 24.875689651678485
    flip_phase_deg: -22.532554343459164
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [0.16923172374733397, 0.3829288751907537]
    - [0.16923172374733397, -0.3829288751907537]
    - [0.025780509097685433, 0.0]
    - [8.631490556265156e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.366210582318928e-05}
  stable: true
  collocation_multipliers:
  - [0.16923172374733397, 0.3829288751907537]
  - [0.16923172374733397, -0.3829288751907537]
  - [0.025780509097685433, 0.0]
  - [8.631490556265156e-06, 0.0]
  arclength: 50.46302532153896
  newton_iterations: 4
- parameter: 12.753163671063826
  frequency_hz: 12.7531636711
  initial_state: [-0.6250509663171703, -0.43696527693847964, 39.26472408994883, -210.9261750858301]
  metrics:
    stroke_amplitude_deg: 44.127134443975315
    mean_lift_N: 0.023220402173239358
    mean_lift_gf: 2.367822056792009
    mean_drag_N: 0.017123937987927277
    lift_to_drag: 1.356019987318934
    lift_coefficient: 1.3910251752622667
    aero_power_W: 0.07921825141396859
    damping_power_W: 0.0021633121555588455
    input_power_W: 0.08138588370446859
    rotation_amplitude_deg: 67.88192499069761
    alpha_midstroke_deg: 24.842184140533984
    flip_phase_deg: -22.47058731115512
    flip_duration: 0.23500000000000001
    floquet_multipliers:
    - [0.18767470900857902, 0.3501949512590103]
    - [0.18767470900857902, -0.3501949512590103]
    - [0.011179860008644406, 0.0]
    - [2.2491308720945145e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.308211626531824e-05}
  stable: true
  collocation_multipliers:
  - [0.18767470900857902, 0.3501949512590103]
  - [0.18767470900857902, -0.3501949512590103]
  - [0.011179860008644406, 0.0]
  - [2.2491308720945145e-05, 0.0]
  arclength: 50.50718517264052
  newton_iterations: 3
- parameter: 12.767530613931793
  frequency_hz: 12.7675306139
  initial_state: [-0.6231919152978166, -0.4313425467697253, 38.94455409632901, -210.18396183329378]
  metrics:
    stroke_amplitude_deg: 43.90085759350575
    mean_lift_N: 0.02305907226409723
    mean_lift_gf: 2.351370984392961
    mean_drag_N: 0.017055386888093764
    lift_to_drag: 1.3520110927647495
    lift_coefficient: 1.3924979913889284
    aero_power_W: 0.07848889255048322
    damping_power_W: 0.002158938830589074
    input_power_W: 0.08065742090471666
    rotation_amplitude_deg: 67.8707751224646
    alpha_midstroke_deg: 24.904205103022086
    flip_phase_deg: -22.404486493470422
    flip_duration: 0.2335
    floquet_multipliers:
    - [0.11362144307726271, 0.44093477309105567]
    - [0.11362144307726271, -0.44093477309105567]
    - [0.05285929157397022, 0.0]
    - [3.796061579858666e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011889201931824096}
  stable: true
  collocation_multipliers:
  - [0.11362144307726271, 0.44093477309105567]
  - [0.11362144307726271, -0.44093477309105567]
  - [0.05285929157397022, 0.0]
  - [3.796061579858666e-06, 0.0]
  arclength: 50.56459297907254
  newton_iterations: 4
- parameter: 12.785889210255228
  frequency_hz: 12.7858892103
  initial_state: [-0.6207510827893665, -0.42323639800174245, 38.53061487512611, -209.24670327490765]
  metrics:
    stroke_amplitude_deg: 43.60592705038016
    mean_lift_N: 0.022842146793271033
    mean_lift_gf: 2.3292507424320266
    mean_drag_N: 0.01696373211398968
    lift_to_drag: 1.3465283841893219
    lift_coefficient: 1.3941084758044102
    aero_power_W: 0.07754435753924369
    damping_power_W: 0.002154710195094026
    input_power_W: 0.07970660666161397
    rotation_amplitude_deg: 67.85718326411585
    alpha_midstroke_deg: 24.859421635596558
    flip_phase_deg: -22.336363804027485
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2135529454688127, 0.22320689290864928]
    - [0.2135529454688127, -0.22320689290864928]
    - [-0.0006709309297672789, 0.00016475106382214316]
    - [-0.0006709309297672789, -0.00016475106382214316]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.458346794595688e-05}
  stable: true
  collocation_multipliers:
  - [0.2135529454688127, 0.22320689290864928]
  - [0.2135529454688127, -0.22320689290864928]
  - [-0.0006709309297672789, 0.00016475106382214316]
  - [-0.0006709309297672789, -0.00016475106382214316]
  arclength: 50.63922312743418
  newton_iterations: 5
- parameter: 12.809203744122321
  frequency_hz: 12.8092037441
  initial_state: [-0.6177481488452683, -0.41072165025964374, 38.00303033623603, -208.10701971920145]
  metrics:
    stroke_amplitude_deg: 43.233340819409136
    mean_lift_N: 0.02255644933236476
    mean_lift_gf: 2.300117709142751
    mean_drag_N: 0.01683693284410245
    lift_to_drag: 1.3397006177562627
    lift_coefficient: 1.3954087697814137
    aero_power_W: 0.07633094189668918
    damping_power_W: 0.0021516336225866376
    input_power_W: 0.07848660672674836
    rotation_amplitude_deg: 67.8425681364202
    alpha_midstroke_deg: 24.936318412875764
    flip_phase_deg: -22.290680568946673
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.16764338252786598, 0.3841230290021558]
    - [0.16764338252786598, -0.3841230290021558]
    - [0.005304990782071324, 0.0]
    - [4.9831218824318824e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1361724511454335e-05}
  stable: true
  collocation_multipliers:
  - [0.16764338252786598, 0.3841230290021558]
  - [0.16764338252786598, -0.3841230290021558]
  - [0.005304990782071324, 0.0]
  - [4.9831218824318824e-05, 0.0]
  arclength: 50.7362423203043
  newton_iterations: 5
- parameter: 12.835427415382032
  frequency_hz: 12.8354274154
  initial_state: [-0.6146442949399069, -0.3915852212202042, 37.400566121000644, -206.9038581075384]
  metrics:
    stroke_amplitude_deg: 42.81868042572946
    mean_lift_N: 0.022212242606569475
    mean_lift_gf: 2.265018391251801
    mean_drag_N: 0.016672064066338883
    lift_to_drag: 1.332303098055884
    lift_coefficient: 1.3951398724489317
    aero_power_W: 0.07492584184836135
    damping_power_W: 0.00215241794704391
    input_power_W: 0.07707832732566341
    rotation_amplitude_deg: 67.82895399685472
    alpha_midstroke_deg: 24.94892323451786
    flip_phase_deg: -22.32906569624186
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.18839622924274027, 0.41389304694743095]
    - [0.18839622924274027, -0.41389304694743095]
    - [-0.0002934502932548088, 0.0004259473827076253]
    - [-0.0002934502932548088, -0.0004259473827076253]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.761251119669862e-07}
  stable: true
  collocation_multipliers:
  - [0.18839622924274027, 0.41389304694743095]
  - [0.18839622924274027, -0.41389304694743095]
  - [-0.0002934502932548088, 0.0004259473827076253]
  - [-0.0002934502932548088, -0.0004259473827076253]
  arclength: 50.86236727103546
  newton_iterations: 6
- parameter: 12.857214031530436
  frequency_hz: 12.8572140315
  initial_state: [-0.6124213157493695, -0.36840177236185684, 36.882060857961584, -205.96831887872005]
  metrics:
    stroke_amplitude_deg: 42.47651017966721
    mean_lift_N: 0.021892796045324
    mean_lift_gf: 2.2324439074835953
    mean_drag_N: 0.016502348536355682
    lift_to_drag: 1.326647294904288
    lift_coefficient: 1.3925871977958095
    aero_power_W: 0.07368790690981639
    damping_power_W: 0.0021582197381433987
    input_power_W: 0.07584943464592046
    rotation_amplitude_deg: 67.81997120634739
    alpha_midstroke_deg: 24.94421863453758
    flip_phase_deg: -22.48986318194684
    flip_duration: 0.21875
    floquet_multipliers:
    - [0.2407968754821479, 0.3300306216078432]
    - [0.2407968754821479, -0.3300306216078432]
    - [0.0162863906286269, 0.0]
    - [2.1035053035421484e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3612691065141996e-05}
  stable: true
  collocation_multipliers:
  - [0.2407968754821479, 0.3300306216078432]
  - [0.2407968754821479, -0.3300306216078432]
  - [0.0162863906286269, 0.0]
  - [2.1035053035421484e-05, 0.0]
  arclength: 50.98849222176662
  newton_iterations: 5
- parameter: 13.021176467480945
  frequency_hz: 13.0211764675
  initial_state: [-0.593721389128445, -0.13303713191087016, 33.77018592361397, -195.59441554921435]
  metrics:
    stroke_amplitude_deg: 40.14669466174318
    mean_lift_N: 0.019702268365387618
    mean_lift_gf: 2.0090722484627896
    mean_drag_N: 0.015257712101080748
    lift_to_drag: 1.2912989991462775
    lift_coefficient: 1.3678194098820007
    aero_power_W: 0.06707012930151535
    damping_power_W: 0.00217720798933255
    input_power_W: 0.06924511152568862
    rotation_amplitude_deg: 67.79293176835904
    alpha_midstroke_deg: 30.19107569755604
    flip_phase_deg: -25.943105382569637
    flip_duration: 0.2295
    floquet_multipliers:
    - [0.05059882545586335, 0.5205278808115827]
    - [0.05059882545586335, -0.5205278808115827]
    - [0.03185557026903907, 0.0]
    - [1.962904713026386e-05, 0.0]
    stable: true
    periodicity_residual: 0.00013993180262137828
  verification: {status: verified, energy_balance_error: -3.214328217891696e-05}
  stable: true
  collocation_multipliers:
  - [0.07593152977541476, 0.5086579236841193]
  - [0.07593152977541476, -0.5086579236841193]
  - [0.030148938390208737, 0.0]
  - [2.1936000686830832e-05, 0.0]
  arclength: 51.15245465771713
  newton_iterations: 3
- parameter: 13.072107617596835
  frequency_hz: 13.0721076176
  initial_state: [-0.5852058619714685, -0.13794065106807632, 33.060403399014504, -193.39616954797677]
  metrics:
    stroke_amplitude_deg: 39.475178038060164
    mean_lift_N: 0.019376994579023293
    mean_lift_gf: 1.9759035531015476
    mean_drag_N: 0.015178242105298237
    lift_to_drag: 1.2766296943082365
    lift_coefficient: 1.380573601913582
    aero_power_W: 0.06562432512491685
    damping_power_W: 0.0021448728826025934
    input_power_W: 0.06776469637582111
    rotation_amplitude_deg: 67.7542844045458
    alpha_midstroke_deg: 30.90752659750918
    flip_phase_deg: -25.603394372198085
    flip_duration: 0.334
    floquet_multipliers:
    - [0.08595488164231727, 0.5003501428587]
    - [0.08595488164231727, -0.5003501428587]
    - [0.0313149012482066, 0.0]
    - [2.2889153768926835e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.643033820102602e-05}
  stable: true
  collocation_multipliers:
  - [0.08595488164231727, 0.5003501428587]
  - [0.08595488164231727, -0.5003501428587]
  - [0.0313149012482066, 0.0]
  - [2.2889153768926835e-05, 0.0]
  arclength: 51.25903024108496
  newton_iterations: 5
- parameter: 13.142759506845378
  frequency_hz: 13.1427595068
  initial_state: [-0.5739179754927912, -0.14434567357238115, 32.0971949541528, -190.44771626400566]
  metrics:
    stroke_amplitude_deg: 38.578382951511095
    mean_lift_N: 0.018931391301153573
    mean_lift_gf: 1.9304646644015615
    mean_drag_N: 0.015058998320964443
    lift_to_drag: 1.2571481115578693
    lift_coefficient: 1.3971207461988826
    aero_power_W: 0.06365098739768237
    damping_power_W: 0.0021031437614537304
    input_power_W: 0.06575196573464268
    rotation_amplitude_deg: 67.70200843098328
    alpha_midstroke_deg: 31.828299197844732
    flip_phase_deg: -25.11735436839567
    flip_duration: 0.32925000000000004
    floquet_multipliers:
    - [0.06061722399224831, 0.49661820709600746]
    - [0.06061722399224831, -0.49661820709600746]
    - [0.04003232927300229, 0.0]
    - [2.3264093761684814e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.293322821950665e-05}
  stable: true
  collocation_multipliers:
  - [0.06061722399224831, 0.49661820709600746]
  - [0.06061722399224831, -0.49661820709600746]
  - [0.04003232927300229, 0.0]
  - [2.3264093761684814e-05, 0.0]
  arclength: 51.39757849946314
  newton_iterations: 6
- parameter: 13.214808425088751
  frequency_hz: 13.2148084251
  initial_state: [-0.562897600674695, -0.15028997285981596, 31.142386988054753, -187.5572926352295]
  metrics:
    stroke_amplitude_deg: 37.699139574425985
    mean_lift_N: 0.01848306421880566
    mean_lift_gf: 1.8847480249428359
    mean_drag_N: 0.014929417348615845
    lift_to_drag: 1.2380298431753123
    lift_coefficient: 1.4128690904203902
    aero_power_W: 0.0616866650630554
    damping_power_W: 0.00206453503340737
    input_power_W: 0.0637512099548834
    rotation_amplitude_deg: 67.64988506402284
    alpha_midstroke_deg: 32.72258236980768
    flip_phase_deg: -24.6138622607871
    flip_duration: 0.32425000000000004
    floquet_multipliers:
    - [-0.05923644958203819, 0.514202962474435]
    - [-0.05923644958203819, -0.514202962474435]
    - [0.06905345391942536, 0.0]
    - [1.4139435540737817e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5463895715795123e-07}
  stable: true
  collocation_multipliers:
  - [-0.05923644958203819, 0.514202962474435]
  - [-0.05923644958203819, -0.514202962474435]
  - [0.06905345391942536, 0.0]
  - [1.4139435540737817e-05, 0.0]
  arclength: 51.536126757841316
  newton_iterations: 5
- parameter: 13.258847579559442
  frequency_hz: 13.2588475796
  initial_state: [-0.5563961519454959, -0.1533935436604957, 30.571664553454053, -185.84614514192802]
  metrics:
    stroke_amplitude_deg: 37.178396089155655
    mean_lift_N: 0.018211701297208394
    mean_lift_gf: 1.8570767078674566
    mean_drag_N: 0.014845642136966075
    lift_to_drag: 1.226737188542403
    lift_coefficient: 1.4219038612044537
    aero_power_W: 0.060507580443212666
    damping_power_W: 0.0020429574054509204
    input_power_W: 0.06255274600111395
    rotation_amplitude_deg: 67.6197458104187
    alpha_midstroke_deg: 33.173567161926485
    flip_phase_deg: -24.308518370643924
    flip_duration: 0.32100000000000006
    floquet_multipliers:
    - [-0.056849584396313615, 0.5078422149274995]
    - [-0.056849584396313615, -0.5078422149274995]
    - [0.07115458832061454, 0.0]
    - [1.607585828090371e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5300647717728395e-05}
  stable: true
  collocation_multipliers:
  - [-0.056849584396313615, 0.5078422149274995]
  - [-0.056849584396313615, -0.5078422149274995]
  - [0.07115458832061454, 0.0]
  - [1.607585828090371e-05, 0.0]
  arclength: 51.626183125787136
  newton_iterations: 5
- parameter: 13.318701338656329
  frequency_hz: 13.3187013387
  initial_state: [-0.5477870689753515, -0.15695824998745816, 29.812284587610872, -183.58957329284937]
  metrics:
    stroke_amplitude_deg: 36.48819978155828
    mean_lift_N: 0.01784551184360535
    mean_lift_gf: 1.8197357755814014
    mean_drag_N: 0.014727903368642176
    lift_to_drag: 1.2116803999136097
    lift_coefficient: 1.4335503304718211
    aero_power_W: 0.05893679325002531
    damping_power_W: 0.002016280622852788
    input_power_W: 0.060954172907282014
    rotation_amplitude_deg: 67.58083049622473
    alpha_midstroke_deg: 33.84480833688967
    flip_phase_deg: -23.900213064959768
    flip_duration: 0.31650000000000006
    floquet_multipliers:
    - [0.05555511287960291, 0.4700462254535234]
    - [0.05555511287960291, -0.4700462254535234]
    - [0.04019291667546268, 0.0]
    - [3.739012249404063e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.803050310584588e-05}
  stable: true
  collocation_multipliers:
  - [0.05555511287960291, 0.4700462254535234]
  - [0.05555511287960291, -0.4700462254535234]
  - [0.04019291667546268, 0.0]
  - [3.739012249404063e-05, 0.0]
  arclength: 51.7432564041167
  newton_iterations: 5
- parameter: 13.354961344658353
  frequency_hz: 13.3549613447
  initial_state: [-0.5426945246316568, -0.15865927864513116, 29.36109314706177, -182.26169704722804]
  metrics:
    stroke_amplitude_deg: 36.07955854993726
    mean_lift_N: 0.017624985435680026
    mean_lift_gf: 1.7972483402262778
    mean_drag_N: 0.014654080809188078
    lift_to_drag: 1.2027356519440782
    lift_coefficient: 1.4402359164139553
    aero_power_W: 0.058001573489160345
    damping_power_W: 0.0020016165459208132
    input_power_W: 0.06000219079925982
    rotation_amplitude_deg: 67.55717199313844
    alpha_midstroke_deg: 34.2343386608461
    flip_phase_deg: -23.659461728721766
    flip_duration: 0.31375000000000003
    floquet_multipliers:
    - [-0.007794505590009909, 0.4885673351966323]
    - [-0.007794505590009909, -0.4885673351966323]
    - [0.05330730610808564, 0.0]
    - [2.759908059952943e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6653322287501125e-05}
  stable: true
  collocation_multipliers:
  - [-0.007794505590009909, 0.4885673351966323]
  - [-0.007794505590009909, -0.4885673351966323]
  - [0.05330730610808564, 0.0]
  - [2.759908059952943e-05, 0.0]
  arclength: 51.81935403503091
  newton_iterations: 4
- parameter: 13.403264285044944
  frequency_hz: 13.403264285
  initial_state: [-0.5361050478308067, -0.16000270923591817, 28.768071453405483, -180.53706963222362]
  metrics:
    stroke_amplitude_deg: 35.547863569719915
    mean_lift_N: 0.017332454084460717
    mean_lift_gf: 1.7674184440620107
    mean_drag_N: 0.014550637758209396
    lift_to_drag: 1.191181745602995
    lift_coefficient: 1.4485198732712197
    aero_power_W: 0.056766714872448554
    damping_power_W: 0.001983870890988223
    input_power_W: 0.058749431676465194
    rotation_amplitude_deg: 67.52762972593978
    alpha_midstroke_deg: 34.78154384441403
    flip_phase_deg: -23.353550217034325
    flip_duration: 0.31
    floquet_multipliers:
    - [0.06259727258529456, 0.45222153215517735]
    - [0.06259727258529456, -0.45222153215517735]
    - [0.03153787807479801, 0.0]
    - [5.9130838547157924e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9644223589056012e-05}
  stable: true
  collocation_multipliers:
  - [0.06259727258529456, 0.45222153215517735]
  - [0.06259727258529456, -0.45222153215517735]
  - [0.03153787807479801, 0.0]
  - [5.9130838547157924e-05, 0.0]
  arclength: 51.918280955219394
  newton_iterations: 5
- parameter: 13.468228715814066
  frequency_hz: 13.4682287158
  initial_state: [-0.527560255645025, -0.15997587655404163, 27.98388583894109, -178.29966033523186]
  metrics:
    stroke_amplitude_deg: 34.85364380216414
    mean_lift_N: 0.01693983013001427
    mean_lift_gf: 1.7273819428667556
    mean_drag_N: 0.014403299412612336
    lift_to_drag: 1.176107615674559
    lift_coefficient: 1.4584927658816775
    aero_power_W: 0.05512646003891759
    damping_power_W: 0.0019634933882592253
    input_power_W: 0.057089398454418294
    rotation_amplitude_deg: 67.4891002947636
    alpha_midstroke_deg: 35.485917021221425
    flip_phase_deg: -22.975483501905952
    flip_duration: 0.305
    floquet_multipliers:
    - [-0.051147029018232315, 0.4881757135617397]
    - [-0.051147029018232315, -0.4881757135617397]
    - [0.05612584052379037, 0.0]
    - [3.1164541937242276e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.721117642547438e-06}
  stable: true
  collocation_multipliers:
  - [-0.051147029018232315, 0.4881757135617397]
  - [-0.051147029018232315, -0.4881757135617397]
  - [0.05612584052379037, 0.0]
  - [3.1164541937242276e-05, 0.0]
  arclength: 52.04688595146442
  newton_iterations: 5
- parameter: 13.507172069405483
  frequency_hz: 13.5071720694
  initial_state: [-0.5225654959164906, -0.15904003575989575, 27.52240135886527, -177.007508698476]
  metrics:
    stroke_amplitude_deg: 34.44704138288212
    mean_lift_N: 0.01670466981552162
    mean_lift_gf: 1.7034022643330413
    mean_drag_N: 0.014311402668557923
    lift_to_drag: 1.167227993117802
    lift_coefficient: 1.4639213631247496
    aero_power_W: 0.054159307475687354
    damping_power_W: 0.001953272180705838
    input_power_W: 0.056109954091776756
    rotation_amplitude_deg: 67.46700532390696
    alpha_midstroke_deg: 35.89467636208757
    flip_phase_deg: -22.768822857996323
    flip_duration: 0.30175
    floquet_multipliers:
    - [-0.0028618024552682364, 0.46814745223045484]
    - [-0.0028618024552682364, -0.46814745223045484]
    - [0.034171402491106416, 0.0]
    - [6.154957507658081e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.679320557171665e-05}
  stable: true
  collocation_multipliers:
  - [-0.0028618024552682364, 0.46814745223045484]
  - [-0.0028618024552682364, -0.46814745223045484]
  - [0.034171402491106416, 0.0]
  - [6.154957507658081e-05, 0.0]
  arclength: 52.13047919902368
  newton_iterations: 4
- parameter: 13.558166279750644
  frequency_hz: 13.5581662798
  initial_state: [-0.5162823201406882, -0.1559006778079901, 26.92151643160783, -175.36476218168053]
  metrics:
    stroke_amplitude_deg: 33.92883095573607
    mean_lift_N: 0.01639529395292936
    mean_lift_gf: 1.6718547060341054
    mean_drag_N: 0.014181752753314687
    lift_to_drag: 1.1560837534061015
    lift_coefficient: 1.4699145036386692
    aero_power_W: 0.05288976497137875
    damping_power_W: 0.001942202034597808
    input_power_W: 0.054833845333655706
    rotation_amplitude_deg: 67.43978275315091
    alpha_midstroke_deg: 36.40258441355314
    flip_phase_deg: -22.536119873806847
    flip_duration: 0.297
    floquet_multipliers:
    - [0.042490627761723396, 0.433758861298494]
    - [0.042490627761723396, -0.433758861298494]
    - [0.018744759957091395, 0.0]
    - [0.00015100983514285802, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4254896181763505e-05}
  stable: true
  collocation_multipliers:
  - [0.042490627761723396, 0.433758861298494]
  - [0.042490627761723396, -0.433758861298494]
  - [0.018744759957091395, 0.0]
  - [0.00015100983514285802, 0.0]
  arclength: 52.23915042085073
  newton_iterations: 4
- parameter: 13.58878296318147
  frequency_hz: 13.5887829632
  initial_state: [-0.5125854807128157, -0.15323552428405282, 26.565120847643932, -174.40999145757957]
  metrics:
    stroke_amplitude_deg: 33.62312099565262
    mean_lift_N: 0.016208719628488064
    mean_lift_gf: 1.652829419678286
    mean_drag_N: 0.014101482381383392
    lift_to_drag: 1.1494337396674423
    lift_coefficient: 1.4730724588541189
    aero_power_W: 0.052136245791863635
    damping_power_W: 0.00193692787520082
    input_power_W: 0.05407568784784578
    rotation_amplitude_deg: 67.42412383060795
    alpha_midstroke_deg: 36.699947945653555
    flip_phase_deg: -22.41530297032514
    flip_duration: 0.29425
    floquet_multipliers:
    - [-0.014432627015563637, 0.46517091940149835]
    - [-0.014432627015563637, -0.46517091940149835]
    - [0.030300856910680445, 0.0]
    - [8.72536004161789e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6493736490164004e-05}
  stable: true
  collocation_multipliers:
  - [-0.014432627015563637, 0.46517091940149835]
  - [-0.014432627015563637, -0.46517091940149835]
  - [0.030300856910680445, 0.0]
  - [8.72536004161789e-05, 0.0]
  arclength: 52.30978671503831
  newton_iterations: 4
- parameter: 13.628858056291882
  frequency_hz: 13.6288580563
  initial_state: [-0.5078264206757974, -0.1485830626314113, 26.1015155763847, -173.19494688800694]
  metrics:
    stroke_amplitude_deg: 33.22805282727615
    mean_lift_N: 0.015961639387052487
    mean_lift_gf: 1.6276342468684502
    mean_drag_N: 0.013992163326709203
    lift_to_drag: 1.1407556511710961
    lift_coefficient: 1.4765948338742256
    aero_power_W: 0.05115497167462629
    damping_power_W: 0.001931835334100932
    input_power_W: 0.05308751558221881
    rotation_amplitude_deg: 67.40496185783641
    alpha_midstroke_deg: 37.171033100899365
    flip_phase_deg: -22.285163191350282
    flip_duration: 0.29025
    floquet_multipliers:
    - [-0.002289305874631248, 0.4514870071477042]
    - [-0.002289305874631248, -0.4514870071477042]
    - [0.018866328548180964, 0.0]
    - [0.0001639154974985649, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3347271647840164e-05}
  stable: true
  collocation_multipliers:
  - [-0.002289305874631248, 0.4514870071477042]
  - [-0.002289305874631248, -0.4514870071477042]
  - [0.018866328548180964, 0.0]
  - [0.0001639154974985649, 0.0]
  arclength: 52.40161389748216
  newton_iterations: 5
- parameter: 13.652944780713065
  frequency_hz: 13.6529447807
  initial_state: [-0.505033917413095, -0.14496048425263416, 25.82338921436074, -172.48219140716856]
  metrics:
    stroke_amplitude_deg: 32.99424790816835
    mean_lift_N: 0.015811339227185507
    mean_lift_gf: 1.6123078958854968
    mean_drag_N: 0.01392322565183665
    lift_to_drag: 1.1356089186918974
    lift_coefficient: 1.4782643164330986
    aero_power_W: 0.050564684092058026
    damping_power_W: 0.0019297719526520868
    input_power_W: 0.05249445953836821
    rotation_amplitude_deg: 67.39432048645524
    alpha_midstroke_deg: 37.39371928758139
    flip_phase_deg: -22.226098951325323
    flip_duration: 0.288
    floquet_multipliers:
    - [0.00855787598967555, 0.4412132489557614]
    - [0.00855787598967555, -0.4412132489557614]
    - [0.011690648014934486, 0.0]
    - [0.0002856506050968582, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.655289203442292e-08}
  stable: true
  collocation_multipliers:
  - [0.00855787598967555, 0.4412132489557614]
  - [0.00855787598967555, -0.4412132489557614]
  - [0.011690648014934486, 0.0]
  - [0.0002856506050968582, 0.0]
  arclength: 52.46130156607066
  newton_iterations: 4
- parameter: 13.683882414631439
  frequency_hz: 13.6838824146
  initial_state: [-0.501512100091409, -0.13928537351694656, 25.466254244643704, -171.58569352451227]
  metrics:
    stroke_amplitude_deg: 32.69729552619661
    mean_lift_N: 0.015615529005292943
    mean_lift_gf: 1.5923408100924314
    mean_drag_N: 0.013830763252170135
    lift_to_drag: 1.1290431858735466
    lift_coefficient: 1.4798814964804345
    aero_power_W: 0.04980557105206698
    damping_power_W: 0.0019283529453057184
    input_power_W: 0.05173264774501041
    rotation_amplitude_deg: 67.38156001235966
    alpha_midstroke_deg: 37.75194374658283
    flip_phase_deg: -22.17478711658736
    flip_duration: 0.28450000000000003
    floquet_multipliers:
    - [0.017045396820883754, 0.42744491563422665]
    - [0.017045396820883754, -0.42744491563422665]
    - [0.005121788862729651, 0.0]
    - [0.0007699732560712786, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.467015352827831e-05}
  stable: true
  collocation_multipliers:
  - [0.017045396820883754, 0.42744491563422665]
  - [0.017045396820883754, -0.42744491563422665]
  - [0.005121788862729651, 0.0]
  - [0.0007699732560712786, 0.0]
  arclength: 52.53889553523572
  newton_iterations: 4
- parameter: 13.702747623499791
  frequency_hz: 13.7027476235
  initial_state: [-0.4994161891029193, -0.13514448034237503, 25.247906336344915, -171.04819620952043]
  metrics:
    stroke_amplitude_deg: 32.51867504013717
    mean_lift_N: 0.015494458907622296
    mean_lift_gf: 1.5799950959422735
    mean_drag_N: 0.013771677890179213
    lift_to_drag: 1.1250959419165347
    lift_coefficient: 1.4804985400764121
    aero_power_W: 0.04934078693693439
    damping_power_W: 0.001928178732367445
    input_power_W: 0.05126740055074838
    rotation_amplitude_deg: 67.37346301496453
    alpha_midstroke_deg: 37.954501749838165
    flip_phase_deg: -22.159425521069625
    flip_duration: 0.28275
    floquet_multipliers:
    - [-0.01579819842581863, 0.4521804008752245]
    - [-0.01579819842581863, -0.4521804008752245]
    - [0.010009509286825508, 0.0]
    - [0.0003571795001915707, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.052853346645335e-05}
  stable: true
  collocation_multipliers:
  - [-0.01579819842581863, 0.4521804008752245]
  - [-0.01579819842581863, -0.4521804008752245]
  - [0.010009509286825508, 0.0]
  - [0.0003571795001915707, 0.0]
  arclength: 52.589331615193004
  newton_iterations: 4
- parameter: 13.726868357799423
  frequency_hz: 13.7268683578
  initial_state: [-0.496837781832748, -0.12881497567567438, 24.965943399364853, -170.36574816854295]
  metrics:
    stroke_amplitude_deg: 32.2946179051166
    mean_lift_N: 0.015337713236520875
    mean_lift_gf: 1.564011485728651
    mean_drag_N: 0.013691146842359694
    lift_to_drag: 1.1202650452237348
    lift_coefficient: 1.4807097845164545
    aero_power_W: 0.0487368371324519
    damping_power_W: 0.0019286454208627946
    input_power_W: 0.050668527189680665
    rotation_amplitude_deg: 67.36433073456243
    alpha_midstroke_deg: 38.21816983859828
    flip_phase_deg: -22.162117672002243
    flip_duration: 0.28
    floquet_multipliers:
    - [0.015838987139270858, 0.4163785782852573]
    - [0.015838987139270858, -0.4163785782852573]
    - [5.426086404123587e-05, 0.0021305420195968797]
    - [5.426086404123587e-05, -0.0021305420195968797]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.008930069292974e-05}
  stable: true
  collocation_multipliers:
  - [0.015838987139270858, 0.4163785782852573]
  - [0.015838987139270858, -0.4163785782852573]
  - [5.426086404123587e-05, 0.0021305420195968797]
  - [5.426086404123587e-05, -0.0021305420195968797]
  arclength: 52.654898519137475
  newton_iterations: 5
- parameter: 13.757201028145246
  frequency_hz: 13.7572010281
  initial_state: [-0.4935820502607231, -0.11952644811893075, 24.610819211888145, -169.52689882038885]
  metrics:
    stroke_amplitude_deg: 32.011919972207636
    mean_lift_N: 0.015133716972212063
    mean_lift_gf: 1.5432096559183883
    mean_drag_N: 0.013586750175966101
    lift_to_drag: 1.1138584853780873
    lift_coefficient: 1.4803846278394894
    aero_power_W: 0.04798249378357971
    damping_power_W: 0.0019311922576257445
    input_power_W: 0.04991318006547843
    rotation_amplitude_deg: 67.35374714405283
    alpha_midstroke_deg: 38.54924026501662
    flip_phase_deg: -22.201744946411214
    flip_duration: 0.276
    floquet_multipliers:
    - [0.014450687285718564, 0.41059213994729854]
    - [0.014450687285718564, -0.41059213994729854]
    - [-0.00173759419338867, 0.0014394403112484248]
    - [-0.00173759419338867, -0.0014394403112484248]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.013711661649671e-05}
  stable: true
  collocation_multipliers:
  - [0.014450687285718564, 0.41059213994729854]
  - [0.014450687285718564, -0.41059213994729854]
  - [-0.00173759419338867, 0.0014394403112484248]
  - [-0.00173759419338867, -0.0014394403112484248]
  arclength: 52.74013549426529
  newton_iterations: 5
- parameter: 13.775098801945434
  frequency_hz: 13.7750988019
  initial_state: [-0.49174942994287024, -0.11285922720344352, 24.397270967097985, -169.03172771202603]
  metrics:
    stroke_amplitude_deg: 31.848378289608526
    mean_lift_N: 0.015010105183690631
    mean_lift_gf: 1.530604761431338
    mean_drag_N: 0.013519880127870643
    lift_to_drag: 1.1102247240157075
    lift_coefficient: 1.4795587528684906
    aero_power_W: 0.047527160463425616
    damping_power_W: 0.0019335217361070875
    input_power_W: 0.049461409973025734
    rotation_amplitude_deg: 67.34827707825137
    alpha_midstroke_deg: 38.784953327185384
    flip_phase_deg: -22.251575707327113
    flip_duration: 0.27375
    floquet_multipliers:
    - [0.00676641120920253, 0.4198131035955391]
    - [0.00676641120920253, -0.4198131035955391]
    - [-0.0021109179414085058, 0.0008215261225578621]
    - [-0.0021109179414085058, -0.0008215261225578621]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4713965764975922e-05}
  stable: true
  collocation_multipliers:
  - [0.00676641120920253, 0.4198131035955391]
  - [0.00676641120920253, -0.4198131035955391]
  - [-0.0021109179414085058, 0.0008215261225578621]
  - [-0.0021109179414085058, -0.0008215261225578621]
  arclength: 52.79553952809837
  newton_iterations: 4
- parameter: 13.797371725484053
  frequency_hz: 13.7973717255
  initial_state: [-0.4894752645373116, -0.10330206240296914, 24.12860925166729, -168.41967863428007]
  metrics:
    stroke_amplitude_deg: 31.644147657945847
    mean_lift_N: 0.01485010735367728
    mean_lift_gf: 1.5142895233007478
    mean_drag_N: 0.013432900377809281
    lift_to_drag: 1.105502678945582
    lift_coefficient: 1.4779598269669272
    aero_power_W: 0.04695901310727757
    damping_power_W: 0.001937847694386599
    input_power_W: 0.048893926455883814
    rotation_amplitude_deg: 67.34227387022516
    alpha_midstroke_deg: 39.061647495918926
    flip_phase_deg: -22.34596566346738
    flip_duration: 0.2705
    floquet_multipliers:
    - [0.01165351676389631, 0.4035284612213706]
    - [0.01165351676389631, -0.4035284612213706]
    - [-0.0020659263158653574, 0.001229860388386919]
    - [-0.0020659263158653574, -0.001229860388386919]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0014525178338004e-05}
  stable: true
  collocation_multipliers:
  - [0.01165351676389631, 0.4035284612213706]
  - [0.01165351676389631, -0.4035284612213706]
  - [-0.0020659263158653574, 0.001229860388386919]
  - [-0.0020659263158653574, -0.001229860388386919]
  arclength: 52.86756477208137
  newton_iterations: 5
- parameter: 13.810592651702471
  frequency_hz: 13.8105926517
  initial_state: [-0.48818554997464314, -0.09668072603860618, 23.965329764188514, -168.05095075794804]
  metrics:
    stroke_amplitude_deg: 31.52480076043085
    mean_lift_N: 0.01475211185092521
    mean_lift_gf: 1.504296763005227
    mean_drag_N: 0.01337714994569925
    lift_to_drag: 1.1027843681806087
    lift_coefficient: 1.476513544367396
    aero_power_W: 0.046613554794874175
    damping_power_W: 0.001941031793875971
    input_power_W: 0.048551479678452907
    rotation_amplitude_deg: 67.33840025658061
    alpha_midstroke_deg: 39.21306806495046
    flip_phase_deg: -22.423296706694426
    flip_duration: 0.26875
    floquet_multipliers:
    - [0.013964903738839095, 0.3773325660554245]
    - [0.013964903738839095, -0.3773325660554245]
    - [-0.0009410352131539946, 0.0023755278694115953]
    - [-0.0009410352131539946, -0.0023755278694115953]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.399208258565679e-05}
  stable: true
  collocation_multipliers:
  - [0.013964903738839095, 0.3773325660554245]
  - [0.013964903738839095, -0.3773325660554245]
  - [-0.0009410352131539946, 0.0023755278694115953]
  - [-0.0009410352131539946, -0.0023755278694115953]
  arclength: 52.914381180670325
  newton_iterations: 4
- parameter: 13.826857577313701
  frequency_hz: 13.8268575773
  initial_state: [-0.4866811849346594, -0.08731313595166465, 23.758827732750415, -167.58562676336948]
  metrics:
    stroke_amplitude_deg: 31.380479568217574
    mean_lift_N: 0.014627711236680647
    mean_lift_gf: 1.4916114306802677
    mean_drag_N: 0.013302955956577283
    lift_to_drag: 1.0995835274827304
    lift_coefficient: 1.4740859879183397
    aero_power_W: 0.046175988743228674
    damping_power_W: 0.001945629646673636
    input_power_W: 0.04812195186788118
    rotation_amplitude_deg: 67.33432325935912
    alpha_midstroke_deg: 39.436518707101676
    flip_phase_deg: -22.545211383869685
    flip_duration: 0.266
    floquet_multipliers:
    - [0.01066503441432795, 0.4116784163637444]
    - [0.01066503441432795, -0.4116784163637444]
    - [-0.00020355999925002636, 0.002486086100063041]
    - [-0.00020355999925002636, -0.002486086100063041]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.929851469555643e-06}
  stable: true
  collocation_multipliers:
  - [0.01066503441432795, 0.4116784163637444]
  - [0.01066503441432795, -0.4116784163637444]
  - [-0.00020355999925002636, 0.002486086100063041]
  - [-0.00020355999925002636, -0.002486086100063041]
  arclength: 52.975242511835965
  newton_iterations: 4
- parameter: 13.836592441465646
  frequency_hz: 13.8365924415
  initial_state: [-0.4857989362209864, -0.08097498995019846, 23.632303322696917, -167.3013007949402]
  metrics:
    stroke_amplitude_deg: 31.2940704768391
    mean_lift_N: 0.014550023418055839
    mean_lift_gf: 1.4836894778600072
    mean_drag_N: 0.013255839806707512
    lift_to_drag: 1.0976312048289438
    lift_coefficient: 1.4722916635442995
    aero_power_W: 0.04591003431754758
    damping_power_W: 0.001948998753294386
    input_power_W: 0.047860295900087266
    rotation_amplitude_deg: 67.33253797745608
    alpha_midstroke_deg: 39.54661738464873
    flip_phase_deg: -22.63563753162692
    flip_duration: 0.26425000000000004
    floquet_multipliers:
    - [0.015294746248673989, 0.39471276505727826]
    - [0.015294746248673989, -0.39471276505727826]
    - [0.003507041390339342, 0.0]
    - [0.001990579023659054, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6385738356802876e-05}
  stable: true
  collocation_multipliers:
  - [0.015294746248673989, 0.39471276505727826]
  - [0.015294746248673989, -0.39471276505727826]
  - [0.003507041390339342, 0.0]
  - [0.001990579023659054, 0.0]
  arclength: 53.01480237709363
  newton_iterations: 3
- parameter: 13.848483511385894
  frequency_hz: 13.8484835114
  initial_state: [-0.4847284458919265, -0.07232998437295228, 23.474380071452554, -166.94657126275396]
  metrics:
    stroke_amplitude_deg: 31.187748193087398
    mean_lift_N: 0.01445074762370413
    mean_lift_gf: 1.4735661641543372
    mean_drag_N: 0.013195589592059654
    lift_to_drag: 1.095119511173624
    lift_coefficient: 1.469705815836869
    aero_power_W: 0.045581925536606206
    damping_power_W: 0.0019539538734440103
    input_power_W: 0.047535460036678426
    rotation_amplitude_deg: 67.33118313569311
    alpha_midstroke_deg: 39.729315326616764
    flip_phase_deg: -22.768370834819525
    flip_duration: 0.26225000000000004
    floquet_multipliers:
    - [0.016430121632321056, 0.3583621382049749]
    - [0.016430121632321056, -0.3583621382049749]
    - [0.024693278545665928, 0.0]
    - [0.00035803896527632467, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.822326984258232e-06}
  stable: true
  collocation_multipliers:
  - [0.016430121632321056, 0.3583621382049749]
  - [0.016430121632321056, -0.3583621382049749]
  - [0.024693278545665928, 0.0]
  - [0.00035803896527632467, 0.0]
  arclength: 53.0662302019286
  newton_iterations: 3
- parameter: 13.862606363736612
  frequency_hz: 13.8626063637
  initial_state: [-0.4835470953406391, -0.06021156129574287, 23.277538033994517, -166.49824442999076]
  metrics:
    stroke_amplitude_deg: 31.063190677396598
    mean_lift_N: 0.014325812088771574
    mean_lift_gf: 1.4608262850995573
    mean_drag_N: 0.013116150849677516
    lift_to_drag: 1.0922268471106977
    lift_coefficient: 1.4657162862777697
    aero_power_W: 0.04517571738180591
    damping_power_W: 0.0019609776713144854
    input_power_W: 0.04713613764225638
    rotation_amplitude_deg: 67.33027020871592
    alpha_midstroke_deg: 39.923782315797325
    flip_phase_deg: -22.96724643543077
    flip_duration: 0.2595
    floquet_multipliers:
    - [0.009178970565515553, 0.33932940264006933]
    - [0.009178970565515553, -0.33932940264006933]
    - [0.050592782495402944, 0.0]
    - [0.0002051417443268792, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.182555236588869e-05}
  stable: true
  collocation_multipliers:
  - [0.009178970565515553, 0.33932940264006933]
  - [0.009178970565515553, -0.33932940264006933]
  - [0.050592782495402944, 0.0]
  - [0.0002051417443268792, 0.0]
  arclength: 53.13308637421405
  newton_iterations: 4
- parameter: 13.870750041743811
  frequency_hz: 13.8707500417
  initial_state: [-0.4829041840680337, -0.05209922916945507, 23.158672063388533, -166.2224741754167]
  metrics:
    stroke_amplitude_deg: 30.991649353896644
    mean_lift_N: 0.01424908930521062
    mean_lift_gf: 1.4530027384693671
    mean_drag_N: 0.013065959255137191
    lift_to_drag: 1.0905505693819038
    lift_coefficient: 1.4628857483662627
    aero_power_W: 0.044933199316359106
    damping_power_W: 0.0019657881395807935
    input_power_W: 0.04689824789113768
    rotation_amplitude_deg: 67.32972941112567
    alpha_midstroke_deg: 40.058615955531764
    flip_phase_deg: -23.107799936901486
    flip_duration: 0.2575
    floquet_multipliers:
    - [0.011229401225582587, 0.33804768409286584]
    - [0.011229401225582587, -0.33804768409286584]
    - [0.06941470556206676, 0.0]
    - [0.00015571506667300691, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5769561454285625e-05}
  stable: true
  collocation_multipliers:
  - [0.011229401225582587, 0.33804768409286584]
  - [0.011229401225582587, -0.33804768409286584]
  - [0.06941470556206676, 0.0]
  - [0.00015571506667300691, 0.0]
  arclength: 53.1765428861996
  newton_iterations: 3
- parameter: 13.880349250102528
  frequency_hz: 13.8803492501
  initial_state: [-0.48220735047312785, -0.04097644869287783, 23.010440876929284, -165.86944719281274]
  metrics:
    stroke_amplitude_deg: 30.90791281025366
    mean_lift_N: 0.01415230715411235
    mean_lift_gf: 1.4431337056091886
    mean_drag_N: 0.013000413225773222
    lift_to_drag: 1.0886044088241371
    lift_coefficient: 1.4588131600616694
    aero_power_W: 0.044633685700926545
    damping_power_W: 0.0019724153142988633
    input_power_W: 0.04660618899140426
    rotation_amplitude_deg: 67.3290586849797
    alpha_midstroke_deg: 40.22478160401003
    flip_phase_deg: -23.308522044344116
    flip_duration: 0.25525000000000003
    floquet_multipliers:
    - [0.005773971498936634, 0.3161986319744766]
    - [0.005773971498936634, -0.3161986319744766]
    - [0.12962382143743414, 0.0]
    - [9.901774150196133e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.887650133004049e-06}
  stable: true
  collocation_multipliers:
  - [0.005773971498936634, 0.3161986319744766]
  - [0.005773971498936634, -0.3161986319744766]
  - [0.12962382143743414, 0.0]
  - [9.901774150196133e-05, 0.0]
  arclength: 53.233036351780804
  newton_iterations: 4
- parameter: 13.891154634253684
  frequency_hz: 13.8911546343
  initial_state: [-0.48152914885250425, -0.02554397686974059, 22.82833238559769, -165.41543913605676]
  metrics:
    stroke_amplitude_deg: 30.814354242390174
    mean_lift_N: 0.014031034587634699
    mean_lift_gf: 1.4307673453865182
    mean_drag_N: 0.012915143164949534
    lift_to_drag: 1.0864017849770018
    lift_coefficient: 1.452845500928684
    aero_power_W: 0.04427388314630564
    damping_power_W: 0.0019817302202827184
    input_power_W: 0.04625612539605348
    rotation_amplitude_deg: 67.33079807445797
    alpha_midstroke_deg: 40.42815417876291
    flip_phase_deg: -23.600073725611175
    flip_duration: 0.25225
    floquet_multipliers:
    - [-0.06008117936599658, 0.28417425510549277]
    - [-0.06008117936599658, -0.28417425510549277]
    - [0.26246998255219656, 0.0]
    - [6.171470336813515e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1069441306057151e-05}
  stable: true
  collocation_multipliers:
  - [-0.06008117936599658, 0.28417425510549277]
  - [-0.06008117936599658, -0.28417425510549277]
  - [0.26246998255219656, 0.0]
  - [6.171470336813515e-05, 0.0]
  arclength: 53.30647785703637
  newton_iterations: 6
- parameter: 13.89967880578474
  frequency_hz: 13.8996788058
  initial_state: [-0.48112577977898047, -0.009346460440484771, 22.66316569575936, -164.97384248578513]
  metrics:
    stroke_amplitude_deg: 30.74056266537842
    mean_lift_N: 0.013917619863977944
    mean_lift_gf: 1.4192022621361977
    mean_drag_N: 0.012831942131262087
    lift_to_drag: 1.084607436786272
    lift_coefficient: 1.4462533810740719
    aero_power_W: 0.043958915264814165
    damping_power_W: 0.0019916747591541906
    input_power_W: 0.04594973401651062
    rotation_amplitude_deg: 67.333896065482
    alpha_midstroke_deg: 40.61608766597003
    flip_phase_deg: -23.920732357404304
    flip_duration: 0.24950000000000003
    floquet_multipliers:
    - [0.3526116717564784, 0.0]
    - [-0.11470864347768085, 0.28463414133839227]
    - [-0.11470864347768085, -0.28463414133839227]
    - [4.3198508571669216e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8629214642016706e-05}
  stable: true
  collocation_multipliers:
  - [0.3526116717564784, 0.0]
  - [-0.11470864347768085, 0.28463414133839227]
  - [-0.11470864347768085, -0.28463414133839227]
  - [4.3198508571669216e-05, 0.0]
  arclength: 53.379919362291936
  newton_iterations: 5
- parameter: 13.904071217792707
  frequency_hz: 13.9040712178
  initial_state: [-0.4810119350531496, 0.0013933784492500144, 22.564624560748552, -164.69022142201146]
  metrics:
    stroke_amplitude_deg: 30.703252069708185
    mean_lift_N: 0.013849221906088527
    mean_lift_gf: 1.4122276114767558
    mean_drag_N: 0.012779154956883934
    lift_to_drag: 1.0837353450063743
    lift_coefficient: 1.4417342699515243
    aero_power_W: 0.04377558777888092
    damping_power_W: 0.001998169665753778
    input_power_W: 0.0457735166770705
    rotation_amplitude_deg: 67.33555129415868
    alpha_midstroke_deg: 40.72453137005888
    flip_phase_deg: -24.138956530376927
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [0.5428517337037824, 0.0]
    - [-0.06897114290364252, 0.2830854224745265]
    - [-0.06897114290364252, -0.2830854224745265]
    - [3.3241806064612406e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.259975236381326e-06}
  stable: true
  collocation_multipliers:
  - [0.5428517337037824, 0.0]
  - [-0.06897114290364252, 0.2830854224745265]
  - [-0.06897114290364252, -0.2830854224745265]
  - [3.3241806064612406e-05, 0.0]
  arclength: 53.427656340708054
  newton_iterations: 4
- parameter: 13.908493925827852
  frequency_hz: 13.9084939258
  initial_state: [-0.48102134088624754, 0.015964157259045448, 22.444804236073654, -164.31678715850103]
  metrics:
    stroke_amplitude_deg: 30.6656599695804
    mean_lift_N: 0.01376391448221051
    mean_lift_gf: 1.4035286751551763
    mean_drag_N: 0.012711173479648934
    lift_to_drag: 1.082820127051767
    lift_coefficient: 1.4354553717890286
    aero_power_W: 0.043562373018146
    damping_power_W: 0.002007073530311535
    input_power_W: 0.04556801534923389
    rotation_amplitude_deg: 67.33901893899288
    alpha_midstroke_deg: 40.85977184424689
    flip_phase_deg: -24.442949171840308
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [0.6034697801534515, 0.0]
    - [-0.11252260541637504, 0.3012076940656071]
    - [-0.11252260541637504, -0.3012076940656071]
    - [2.406924680555591e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.140797800119344e-05}
  stable: true
  collocation_multipliers:
  - [0.6034697801534515, 0.0]
  - [-0.11252260541637504, 0.3012076940656071]
  - [-0.11252260541637504, -0.3012076940656071]
  - [2.406924680555591e-05, 0.0]
  arclength: 53.48971441264901
  newton_iterations: 3
- parameter: 13.910613695488477
  frequency_hz: 13.9106136955
  initial_state: [-0.4811243743027817, 0.025558692991325606, 22.372586332150615, -164.0722605471606]
  metrics:
    stroke_amplitude_deg: 30.64818631844168
    mean_lift_N: 0.01371185071123002
    mean_lift_gf: 1.3982196480174187
    mean_drag_N: 0.012668042601942868
    lift_to_drag: 1.0823969528747137
    lift_coefficient: 1.431220369430864
    aero_power_W: 0.043438643993679256
    damping_power_W: 0.0020128652979973178
    input_power_W: 0.0454496931177194
    rotation_amplitude_deg: 67.34262594119997
    alpha_midstroke_deg: 40.93933307676891
    flip_phase_deg: -24.646508752211464
    flip_duration: 0.24350000000000002
    floquet_multipliers:
    - [0.6822294793771124, 0.0]
    - [-0.1295916792590811, 0.3058132153557116]
    - [-0.1295916792590811, -0.3058132153557116]
    - [2.183931340846059e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9960092854017935e-05}
  stable: true
  collocation_multipliers:
  - [0.6822294793771124, 0.0]
  - [-0.1295916792590811, 0.3058132153557116]
  - [-0.1295916792590811, -0.3058132153557116]
  - [2.183931340846059e-05, 0.0]
  arclength: 53.53005215941063
  newton_iterations: 3
- parameter: 13.912532098299925
  frequency_hz: 13.9125320983
  initial_state: [-0.4813690756256357, 0.0383651710481919, 22.283804489854283, -163.7457334481433]
  metrics:
    stroke_amplitude_deg: 30.632996866740555
    mean_lift_N: 0.013647285871316386
    mean_lift_gf: 1.391635866612593
    mean_drag_N: 0.012612033184416576
    lift_to_drag: 1.082084519740954
    lift_coefficient: 1.4255010068308596
    aero_power_W: 0.04329182840034023
    damping_power_W: 0.002020497500420621
    input_power_W: 0.04531119865639483
    rotation_amplitude_deg: 67.34630250064325
    alpha_midstroke_deg: 41.05198883821044
    flip_phase_deg: -24.922189187385516
    flip_duration: 0.24175000000000002
    floquet_multipliers:
    - [0.8628884457360999, 0.0]
    - [-0.13210885607289483, 0.31128578036252086]
    - [-0.13210885607289483, -0.31128578036252086]
    - [1.7265141852162478e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.48778315172966e-05}
  stable: true
  collocation_multipliers:
  - [0.8628884457360999, 0.0]
  - [-0.13210885607289483, 0.31128578036252086]
  - [-0.13210885607289483, -0.31128578036252086]
  - [1.7265141852162478e-05, 0.0]
  arclength: 53.58249123020074
  newton_iterations: 3
- parameter: 13.913707563676036
  frequency_hz: 13.9137075637
  initial_state: [-0.4818734772859133, 0.05557680819702078, 22.17583422141763, -163.3006413201488]
  metrics:
    stroke_amplitude_deg: 30.62561392036337
    mean_lift_N: 0.01356777456128521
    mean_lift_gf: 1.3835279694172027
    mean_drag_N: 0.01253963131745471
    lift_to_drag: 1.0819915049973887
    lift_coefficient: 1.4176396157441813
    aero_power_W: 0.04312473972454858
    damping_power_W: 0.002030607516321839
    input_power_W: 0.04515524287082186
    rotation_amplitude_deg: 67.3512514657598
    alpha_midstroke_deg: 41.16261683551459
    flip_phase_deg: -25.298348809798966
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [0.9624000083164794, 0.0]
    - [-0.16315087035523113, 0.3349276553597817]
    - [-0.16315087035523113, -0.3349276553597817]
    - [1.3279329802353971e-05, 0.0]
    stable: true
    periodicity_residual: 2.9214222382913488e-05
  verification: {status: verified, energy_balance_error: -2.3113605847096736e-06}
  stable: true
  collocation_multipliers:
  - [1.0193156121534162, 0.0]
  - [-0.155122923777739, 0.3298940394287726]
  - [-0.155122923777739, -0.3298940394287726]
  - [1.309178399757606e-05, 0.0]
  arclength: 53.65066202222788
  newton_iterations: 4
- parameter: 13.913484529238534
  frequency_hz: 13.9134845292
  initial_state: [-0.48230372973625807, 0.06688326922112842, 22.113724572594588, -163.0084726581609]
  metrics:
    stroke_amplitude_deg: 30.628767782693924
    mean_lift_N: 0.013520206160587162
    mean_lift_gf: 1.3786773424754795
    mean_drag_N: 0.012494384050482265
    lift_to_drag: 1.0821026555579025
    lift_coefficient: 1.4124237635782568
    aero_power_W: 0.04303856298405938
    damping_power_W: 0.002037306395052566
    input_power_W: 0.04507477744141443
    rotation_amplitude_deg: 67.35542508313668
    alpha_midstroke_deg: 41.24488203701523
    flip_phase_deg: -25.5507181527424
    flip_duration: 0.23725000000000002
    floquet_multipliers:
    - [1.1510240073693423, 0.0]
    - [-0.16464032978857357, 0.3427591978022271]
    - [-0.16464032978857357, -0.3427591978022271]
    - [1.1080979919745558e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4225026932951535e-05}
  stable: false
  collocation_multipliers:
  - [1.1510240073693423, 0.0]
  - [-0.16464032978857357, 0.3427591978022271]
  - [-0.16464032978857357, -0.3427591978022271]
  - [1.1080979919745558e-05, 0.0]
  arclength: 53.69497303704552
  newton_iterations: 3
- parameter: 13.912385256741535
  frequency_hz: 13.9123852567
  initial_state: [-0.4829875084465421, 0.08189401052531162, 22.03712096969256, -162.60824759627377]
  metrics:
    stroke_amplitude_deg: 30.640968629542762
    mean_lift_N: 0.013461597851750832
    mean_lift_gf: 1.3727009582019172
    mean_drag_N: 0.01243551560897676
    lift_to_drag: 1.0825122395434394
    lift_coefficient: 1.4054034399497048
    aero_power_W: 0.04293985432591125
    damping_power_W: 0.002045997418267502
    input_power_W: 0.04498498499192152
    rotation_amplitude_deg: 67.36166356127846
    alpha_midstroke_deg: 41.321336566591974
    flip_phase_deg: -25.888339167532845
    flip_duration: 0.23525
    floquet_multipliers:
    - [1.7929603568389272, 0.0]
    - [-0.14121795399844644, 0.32760720981380925]
    - [-0.14121795399844644, -0.32760720981380925]
    - [8.113917185859983e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9267590227804335e-05}
  stable: false
  collocation_multipliers:
  - [1.7929603568389272, 0.0]
  - [-0.14121795399844644, 0.32760720981380925]
  - [-0.14121795399844644, -0.32760720981380925]
  - [8.113917185859983e-06, 0.0]
  arclength: 53.75257735630846
  newton_iterations: 3
- parameter: 13.909327355187358
  frequency_hz: 13.9093273552
  initial_state: [-0.48408970198022666, 0.1020315827194298, 21.94721491074024, -162.05479810661996]
  metrics:
    stroke_amplitude_deg: 30.67135261818172
    mean_lift_N: 0.01339083952867895
    mean_lift_gf: 1.3654856172779644
    mean_drag_N: 0.01235983896957141
    lift_to_drag: 1.0834153714822459
    lift_coefficient: 1.3958612855996761
    aero_power_W: 0.04284322305603948
    damping_power_W: 0.0020575346785767397
    input_power_W: 0.0448993847376079
    rotation_amplitude_deg: 67.37053494608897
    alpha_midstroke_deg: 41.4218578549775
    flip_phase_deg: -26.348362737972057
    flip_duration: 0.23275
    floquet_multipliers:
    - [2.0251553046986306, 0.0]
    - [-0.16246328494643603, 0.3599516933588718]
    - [-0.16246328494643603, -0.3599516933588718]
    - [6.2330775128382164e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0579416986289126e-05}
  stable: false
  collocation_multipliers:
  - [2.0251553046986306, 0.0]
  - [-0.16246328494643603, 0.3599516933588718]
  - [-0.16246328494643603, -0.3599516933588718]
  - [6.2330775128382164e-06, 0.0]
  arclength: 53.82746297135027
  newton_iterations: 4
- parameter: 13.903159787925453
  frequency_hz: 13.9031597879
  initial_state: [-0.4858598482104315, 0.12899896618457418, 21.841280531704474, -161.2629155264109]
  metrics:
    stroke_amplitude_deg: 30.732885016519273
    mean_lift_N: 0.013307744387377326
    mean_lift_gf: 1.3570122709974686
    mean_drag_N: 0.012261128186315522
    lift_to_drag: 1.085360513743745
    lift_coefficient: 1.3828762921122773
    aero_power_W: 0.04275450262906325
    damping_power_W: 0.0020723820742847635
    input_power_W: 0.04482932169258025
    rotation_amplitude_deg: 67.38131262493809
    alpha_midstroke_deg: 41.5257231694795
    flip_phase_deg: -26.971219314418033
    flip_duration: 0.2295
    floquet_multipliers:
    - [2.0071009568527747, 0.0]
    - [-0.2086442030590704, 0.43623138726987726]
    - [-0.2086442030590704, -0.43623138726987726]
    - [4.513326643129801e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.436150136163434e-05}
  stable: false
  collocation_multipliers:
  - [2.0071009568527747, 0.0]
  - [-0.2086442030590704, 0.43623138726987726]
  - [-0.2086442030590704, -0.43623138726987726]
  - [4.513326643129801e-06, 0.0]
  arclength: 53.92481427090463
  newton_iterations: 4
- parameter: 13.89032597469035
  frequency_hz: 13.8903259747
  initial_state: [-0.48875249686585676, 0.16550937054311324, 21.73555380049297, -160.12118314080976]
  metrics:
    stroke_amplitude_deg: 30.854797419053703
    mean_lift_N: 0.013216742207044739
    mean_lift_gf: 1.3477326311273206
    mean_drag_N: 0.01213722731707793
    lift_to_drag: 1.0889424628677635
    lift_coefficient: 1.3651070705285575
    aero_power_W: 0.042744694528003974
    damping_power_W: 0.002092440898809486
    input_power_W: 0.04483738790421434
    rotation_amplitude_deg: 67.39933447371078
    alpha_midstroke_deg: 41.62660279298531
    flip_phase_deg: -27.837675088288524
    flip_duration: 0.225
    floquet_multipliers:
    - [3.9672703629100434, 0.0]
    - [-0.17974317095432207, 0.44712579352282317]
    - [-0.17974317095432207, -0.44712579352282317]
    - [2.451269210884319e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.630956946494673e-06}
  stable: false
  collocation_multipliers:
  - [3.9672703629100434, 0.0]
  - [-0.17974317095432207, 0.44712579352282317]
  - [-0.17974317095432207, -0.44712579352282317]
  - [2.451269210884319e-06, 0.0]
  arclength: 54.0513709603253
  newton_iterations: 5
- parameter: 13.867022905507952
  frequency_hz: 13.8670229055
  initial_state: [-0.4934829920702665, 0.2153652663924149, 21.63506936887572, -158.36528992384285]
  metrics:
    stroke_amplitude_deg: 31.078294577361948
    mean_lift_N: 0.01312337307115843
    mean_lift_gf: 1.3382116289618198
    mean_drag_N: 0.01197620696711637
    lift_to_drag: 1.0957870974668265
    lift_coefficient: 1.3405321148070366
    aero_power_W: 0.04286640469713359
    damping_power_W: 0.0021187141676287657
    input_power_W: 0.044984280914358625
    rotation_amplitude_deg: 67.42583381658517
    alpha_midstroke_deg: 41.68863286774746
    flip_phase_deg: -29.048216584830808
    flip_duration: 0.21975
    floquet_multipliers:
    - [16.198813087723337, 0.0]
    - [-0.13727208179232844, 0.3758691568498347]
    - [-0.13727208179232844, -0.3758691568498347]
    - [9.360621664899852e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.862762695544171e-05}
  stable: false
  collocation_multipliers:
  - [16.198813087723337, 0.0]
  - [-0.13727208179232844, 0.3758691568498347]
  - [-0.13727208179232844, -0.3758691568498347]
  - [9.360621664899852e-07, 0.0]
  arclength: 54.21589465657217
  newton_iterations: 5
- parameter: 13.850466572995147
  frequency_hz: 13.850466573
  initial_state: [-0.4967437624500572, 0.2464067687845351, 21.588701166692793, -157.123302809675]
  metrics:
    stroke_amplitude_deg: 31.240666123439613
    mean_lift_N: 0.013078083179794716
    mean_lift_gf: 1.3335933453110609
    mean_drag_N: 0.011878043262394677
    lift_to_drag: 1.1010301015824138
    lift_coefficient: 1.3252178851931133
    aero_power_W: 0.04299925427715983
    damping_power_W: 0.0021340734434552706
    input_power_W: 0.045134906478695114
    rotation_amplitude_deg: 67.44359348662145
    alpha_midstroke_deg: 24.484850726536113
    flip_phase_deg: -29.816840319364854
    flip_duration: 0.2165
    floquet_multipliers:
    - [13.642673059734824, 0.0]
    - [-0.12294880239721748, 0.43858484609867193]
    - [-0.12294880239721748, -0.43858484609867193]
    - [9.140476243679229e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4978649634689104e-05}
  stable: false
  collocation_multipliers:
  - [13.642673059734824, 0.0]
  - [-0.12294880239721748, 0.43858484609867193]
  - [-0.12294880239721748, -0.43858484609867193]
  - [9.140476243679229e-07, 0.0]
  arclength: 54.32283505913263
  newton_iterations: 7
- parameter: 13.843211992425541
  frequency_hz: 13.8432119924
  initial_state: [-0.4982770652226676, 0.2636795872952464, 21.557029769521655, -156.30714342861788]
  metrics:
    stroke_amplitude_deg: 31.315104944106174
    mean_lift_N: 0.013048672815525915
    mean_lift_gf: 1.3305943227836126
    mean_drag_N: 0.011823792534812892
    lift_to_drag: 1.1035945342500384
    lift_coefficient: 1.3173386398495863
    aero_power_W: 0.043078025647424203
    damping_power_W: 0.0021412584382308857
    input_power_W: 0.04521877125025748
    rotation_amplitude_deg: 67.45146225380554
    alpha_midstroke_deg: 24.54384571212076
    flip_phase_deg: -30.258700478574195
    flip_duration: 0.21525
    floquet_multipliers:
    - [1.3411132879555758, 0.0]
    - [-0.026085800563096, 0.5314788357755059]
    - [-0.026085800563096, -0.5314788357755059]
    - [6.982450362619888e-06, 0.0]
    stable: false
    periodicity_residual: 0.00025218435861823626
  verification: {status: verified, energy_balance_error: -1.1341205951210601e-05}
  stable: false
  collocation_multipliers:
  - [0.7218811175209031, 0.0]
  - [-0.13527901909462883, 0.657786683691611]
  - [-0.13527901909462883, -0.657786683691611]
  - [7.786898445550162e-06, 0.0]
  arclength: 54.386999300668904
  newton_iterations: 5
- parameter: 13.872099434016675
  frequency_hz: 13.872099434
  initial_state: [-0.4949008481676377, 0.27378422962320026, 21.35509733362451, -154.8722751961964]
  metrics:
    stroke_amplitude_deg: 31.082610868575646
    mean_lift_N: 0.01292881836576474
    mean_lift_gf: 1.3183725702217106
    mean_drag_N: 0.011769382488983814
    lift_to_drag: 1.098512889513631
    lift_coefficient: 1.3193257420618996
    aero_power_W: 0.042803430565038915
    damping_power_W: 0.0021304433080751237
    input_power_W: 0.04493406090622948
    rotation_amplitude_deg: 67.44211311732961
    alpha_midstroke_deg: 24.516936226699148
    flip_phase_deg: -30.572777271857994
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.17713684047160777, 0.6714196593540241]
    - [-0.17713684047160777, -0.6714196593540241]
    - [-0.0009282726656661462, 0.0022381939748970943]
    - [-0.0009282726656661462, -0.0022381939748970943]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.162390660171367e-06}
  stable: true
  collocation_multipliers:
  - [-0.17713684047160777, 0.6714196593540241]
  - [-0.17713684047160777, -0.6714196593540241]
  - [-0.0009282726656661462, 0.0022381939748970943]
  - [-0.0009282726656661462, -0.0022381939748970943]
  arclength: 54.47041281466606
  newton_iterations: 4
- parameter: 13.940214526506237
  frequency_hz: 13.9402145265
  initial_state: [-0.4862159802764772, 0.2708252183436567, 20.99470031450245, -153.13756775087344]
  metrics:
    stroke_amplitude_deg: 30.524270796625114
    mean_lift_N: 0.012724655310390725
    mean_lift_gf: 1.2975537324561115
    mean_drag_N: 0.011730364163909721
    lift_to_drag: 1.084762172136147
    lift_coefficient: 1.3333037117661035
    aero_power_W: 0.04214735593286172
    damping_power_W: 0.002099786415731093
    input_power_W: 0.044247089849758475
    rotation_amplitude_deg: 67.41152866466228
    alpha_midstroke_deg: 24.492813180224775
    flip_phase_deg: -30.59933251463228
    flip_duration: 0.22675
    floquet_multipliers:
    - [-0.19874658434992987, 0.6456274846549945]
    - [-0.19874658434992987, -0.6456274846549945]
    - [-0.0026566154340470277, 0.0004740202410805835]
    - [-0.0026566154340470277, -0.0004740202410805835]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1864923663635184e-06}
  stable: true
  collocation_multipliers:
  - [-0.19874658434992987, 0.6456274846549945]
  - [-0.19874658434992987, -0.6456274846549945]
  - [-0.0026566154340470277, 0.0004740202410805835]
  - [-0.0026566154340470277, -0.0004740202410805835]
  arclength: 54.57885038286237
  newton_iterations: 2
- parameter: 14.03801768895438
  frequency_hz: 14.038017689
  initial_state: [-0.47413128401476207, 0.2621431247416197, 20.50200929994039, -150.9409795466742]
  metrics:
    stroke_amplitude_deg: 29.749605904382886
    mean_lift_N: 0.012444271871958245
    mean_lift_gf: 1.2689625786541014
    mean_drag_N: 0.011681349213060592
    lift_to_drag: 1.0653111763874545
    lift_coefficient: 1.3536552040503371
    aero_power_W: 0.04121042968098289
    damping_power_W: 0.002056072230783879
    input_power_W: 0.043266418592133246
    rotation_amplitude_deg: 67.36666167369248
    alpha_midstroke_deg: 24.507065895238984
    flip_phase_deg: -30.49597927483793
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [-0.2133695590467085, 0.6200785781398666]
    - [-0.2133695590467085, -0.6200785781398666]
    - [-0.0017617559358363518, 0.0025288567814374403]
    - [-0.0017617559358363518, -0.0025288567814374403]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.925734466403689e-06}
  stable: true
  collocation_multipliers:
  - [-0.2133695590467085, 0.6200785781398666]
  - [-0.2133695590467085, -0.6200785781398666]
  - [-0.0017617559358363518, 0.0025288567814374403]
  - [-0.0017617559358363518, -0.0025288567814374403]
  arclength: 54.719819221517575
  newton_iterations: 3
- parameter: 14.17502471838394
  frequency_hz: 14.1750247184
  initial_state: [-0.4580503095479265, 0.24655070575017618, 19.84036285681309, -148.13192068255796]
  metrics:
    stroke_amplitude_deg: 28.71751342439016
    mean_lift_N: 0.012064116817653178
    mean_lift_gf: 1.2301975514220633
    mean_drag_N: 0.011610527722503119
    lift_to_drag: 1.0390670524192391
    lift_coefficient: 1.3812325034922195
    aero_power_W: 0.03991734489981005
    damping_power_W: 0.0019969173232299133
    input_power_W: 0.04191429428102419
    rotation_amplitude_deg: 67.3051352600253
    alpha_midstroke_deg: 24.488468799749967
    flip_phase_deg: -30.210707198606418
    flip_duration: 0.47150000000000003
    floquet_multipliers:
    - [-0.24046418526358876, 0.5929080279662848]
    - [-0.24046418526358876, -0.5929080279662848]
    - [0.0008518627734146418, 0.003424448596765957]
    - [0.0008518627734146418, -0.003424448596765957]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.648460929888763e-07}
  stable: true
  collocation_multipliers:
  - [-0.24046418526358876, 0.5929080279662848]
  - [-0.24046418526358876, -0.5929080279662848]
  - [0.0008518627734146418, 0.003424448596765957]
  - [0.0008518627734146418, -0.003424448596765957]
  arclength: 54.90307871176934
  newton_iterations: 4
- parameter: 14.364983692149893
  frequency_hz: 14.3649836921
  initial_state: [-0.4372496092115707, 0.22152459806812053, 18.970873465161773, -144.5918765767871]
  metrics:
    stroke_amplitude_deg: 27.379852946662293
    mean_lift_N: 0.011559770727529985
    mean_lift_gf: 1.1787685629169986
    mean_drag_N: 0.011503694841417889
    lift_to_drag: 1.0048745978474847
    lift_coefficient: 1.4177161757102186
    aero_power_W: 0.038179822171756084
    damping_power_W: 0.0019201838473989676
    input_power_W: 0.040099981241039154
    rotation_amplitude_deg: 67.22220683912893
    alpha_midstroke_deg: 24.499399034449166
    flip_phase_deg: -29.63262481312464
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.22063088295991856, 0.5532221412678625]
    - [-0.22063088295991856, -0.5532221412678625]
    - [0.017137483405518943, 0.0]
    - [0.001081058690834619, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.179084161828882e-07}
  stable: true
  collocation_multipliers:
  - [-0.22063088295991856, 0.5532221412678625]
  - [-0.22063088295991856, -0.5532221412678625]
  - [0.017137483405518943, 0.0]
  - [0.001081058690834619, 0.0]
  arclength: 55.14131604909663
  newton_iterations: 4
- parameter: 14.626707723582015
  frequency_hz: 14.6267077236
  initial_state: [-0.4111467999719591, 0.1849793013493311, 17.853625616580263, -140.191967958883]
  metrics:
    stroke_amplitude_deg: 25.696529544361546
    mean_lift_N: 0.010908515238599288
    mean_lift_gf: 1.1123589848316489
    mean_drag_N: 0.011339229324637672
    lift_to_drag: 0.9620155767462489
    lift_coefficient: 1.4649948581190693
    aero_power_W: 0.03591141555403456
    damping_power_W: 0.0018260546573436033
    input_power_W: 0.037737839437794116
    rotation_amplitude_deg: 67.11504464611627
    alpha_midstroke_deg: 24.50693020382824
    flip_phase_deg: -28.618025731702357
    flip_duration: 0.4685
    floquet_multipliers:
    - [-0.32594869727118747, 0.5153084481545172]
    - [-0.32594869727118747, -0.5153084481545172]
    - [0.0263919439454229, 0.0]
    - [0.0009683081384870263, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.783983965420403e-06}
  stable: true
  collocation_multipliers:
  - [-0.32594869727118747, 0.5153084481545172]
  - [-0.32594869727118747, -0.5153084481545172]
  - [0.0263919439454229, 0.0]
  - [0.0009683081384870263, 0.0]
  arclength: 55.45102458762211
  newton_iterations: 5
- parameter: 14.981869518921522
  frequency_hz: 14.9818695189
  initial_state: [-0.37984442060650075, 0.1377326893919105, 16.47197601506888, -134.85805401472962]
  metrics:
    stroke_amplitude_deg: 23.671208710077906
    mean_lift_N: 0.010106527931622693
    mean_lift_gf: 1.0305790388789946
    mean_drag_N: 0.01109150723361865
    lift_to_drag: 0.9111951801275071
    lift_coefficient: 1.5245499629789019
    aero_power_W: 0.03308863651157046
    damping_power_W: 0.0017210890382194704
    input_power_W: 0.03480978751292598
    rotation_amplitude_deg: 66.98137987503313
    alpha_midstroke_deg: 24.571226817386332
    flip_phase_deg: -27.05009287004776
    flip_duration: 0.46625000000000005
    floquet_multipliers:
    - [-0.2919943457138031, 0.47624265526169135]
    - [-0.2919943457138031, -0.47624265526169135]
    - [0.05430232842395475, 0.0]
    - [0.0008248813519562968, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7800492470839076e-06}
  stable: true
  collocation_multipliers:
  - [-0.2919943457138031, 0.47624265526169135]
  - [-0.2919943457138031, -0.47624265526169135]
  - [0.05430232842395475, 0.0]
  - [0.0008248813519562968, 0.0]
  arclength: 55.85364568770523
  newton_iterations: 5
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37835580273330277, 0.13544763830502596, 16.40579410059071, -134.60319128784317]
  metrics:
    stroke_amplitude_deg: 23.57487858849911
    mean_lift_N: 0.010068143926054943
    mean_lift_gf: 1.0266649595993476
    mean_drag_N: 0.011078595797391753
    lift_to_drag: 0.9087924237135989
    lift_coefficient: 1.5274976076454034
    aero_power_W: 0.03295399178910668
    damping_power_W: 0.0017164246790766975
    input_power_W: 0.034669802170550205
    rotation_amplitude_deg: 66.97523117790617
    alpha_midstroke_deg: 24.56469121275758
    flip_phase_deg: -26.967389594136858
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.3074647927101364, 0.4720735095049953]
    - [-0.3074647927101364, -0.4720735095049953]
    - [0.05390523283268682, 0.0]
    - [0.0008320942302181157, 0.0]
    stable: true
    periodicity_residual: 4.4395945195183235e-05
  verification: {status: verified, energy_balance_error: -1.7718521442604677e-05}
  stable: true
  collocation_multipliers:
  - [-0.35207414377439006, 0.462374630194681]
  - [-0.35207414377439006, -0.462374630194681]
  - [0.05032811354048856, 0.0]
  - [0.0008319293356522798, 0.0]
  arclength: 55.8747324335612
  newton_iterations: 2
