format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: 'branch traced from 12 to 24: 110 points (110 verified), 2 folds', code: complete}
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
    solve_time_s: 0.007124742000087281
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.10982708500159788
  continuation: {corrector: Newton (condensed collocation), time_s: 0.2057171999986167, jacobian_evaluations: 528,
    rejected_steps: 15, remeshed_folds: 0, points: 110, continuation_time_s: 0.22612333799770568, start_time_s: 0.10982708500159788,
    verification_time_s: 1.6509269890011637, total_time_s: 1.9868774120004673}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.5600550409999414
  wall_time_s: 2.549933524000153
  date: '2026-12-14T03:00:55Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 110
  special_points:
  - kind: fold
    parameter: 19.850609463139428
    frequency_hz: 19.8506094631
    between_points: [44, 45]
    located: true
    stroke_amplitude_deg: 76.24173328375961
    mean_lift_gf: 16.532868136456646
    aero_power_W: 0.9712803569651611
    collocation_multipliers:
    - [0.9999999999995884, 0.0]
    - [0.07994307984389704, 0.0]
    floquet_multipliers:
    - [0.07994568426899384, 0.0]
    - [1.000021745434841, 0.0]
    periodicity_residual: 5.348552676048632e-07
  - kind: fold
    parameter: 18.552229383294307
    frequency_hz: 18.5522293833
    between_points: [65, 66]
    located: true
    stroke_amplitude_deg: 32.22448678037322
    mean_lift_gf: 2.6062531311070063
    aero_power_W: 0.06122466655009344
    collocation_multipliers:
    - [1.000000000000034, 0.0]
    - [0.3437529580712495, 0.0]
    floquet_multipliers:
    - [0.3437553755851871, 0.0]
    - [1.0000172434097274, 0.0]
    periodicity_residual: 1.501671175152438e-07
  peaks:
    stroke_amplitude: {value_deg: 99.2528943610584, parameter: 16.389634784661183, frequency_hz: 16.389634784675064,
      stable: true}
    mean_lift: {value_gf: 22.562606476648728, parameter: 18.648080559727404, frequency_hz: 18.6480805597567,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139428, sweep: increasing, from_stroke_amplitude_deg: 76.24173328375961,
    to_stroke_amplitude_deg: 16.426043881778387}
  - {direction: up, parameter: 18.552229383294307, sweep: decreasing, from_stroke_amplitude_deg: 32.22448678037322,
    to_stroke_amplitude_deg: 95.21081982080169}
  hysteresis_band: [18.552229383294307, 19.850609463139428]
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
- parameter: 12.049986091021895
  frequency_hz: 12.049986091
  initial_state: [1.128084756972823, -1.1344640078213921, 74.94987113286032, 0.0]
  metrics:
    stroke_amplitude_deg: 89.45329734910982
    mean_lift_N: 0.0827972086674635
    mean_lift_gf: 8.442965606752917
    mean_drag_N: 0.03860897230524934
    lift_to_drag: 2.144506929965765
    lift_coefficient: 1.3519557215303177
    aero_power_W: 0.3568224432292479
    damping_power_W: 0.0
    input_power_W: 0.3568224463349325
    rotation_amplitude_deg: 64.99999984379214
    alpha_midstroke_deg: 25.000000156207864
    flip_phase_deg: -0.024329086971165183
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0991575906291631, 0.20437963640893764]
    - [-0.0991575906291631, -0.20437963640893764]
    stable: true
    periodicity_residual: 1.3502027354046593e-08
  verification: {status: verified, energy_balance_error: 8.703725425014519e-09}
  stable: true
  collocation_multipliers:
  - [-0.09915946525391653, 0.2043813676044797]
  - [-0.09915946525391653, -0.2043813676044797]
  arclength: 0.05
  newton_iterations: 3
- parameter: 12.114967895526535
  frequency_hz: 12.1149678955
  initial_state: [1.123581867700254, -1.1344640079868715, 76.0098322581829, 0.0]
  metrics:
    stroke_amplitude_deg: 89.72901565193905
    mean_lift_N: 0.08419864253203226
    mean_lift_gf: 8.585872090064624
    mean_drag_N: 0.03926247164869622
    lift_to_drag: 2.1445069298083332
    lift_coefficient: 1.3517840530971126
    aero_power_W: 0.3658891922168217
    damping_power_W: 0.0
    input_power_W: 0.3658891954349965
    rotation_amplitude_deg: 64.99999984641538
    alpha_midstroke_deg: 25.00000015358462
    flip_phase_deg: -0.016398375922956062
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09597064222205816, 0.20475254291321107]
    - [-0.09597064222205816, -0.20475254291321107]
    stable: true
    periodicity_residual: 2.3204991100569745e-07
  verification: {status: verified, energy_balance_error: 8.795490061929124e-09}
  stable: true
  collocation_multipliers:
  - [-0.09597915099806051, 0.20475948665113097]
  - [-0.09597915099806051, -0.20475948665113097]
  arclength: 0.115
  newton_iterations: 3
- parameter: 12.199444048892163
  frequency_hz: 12.1994440489
  initial_state: [1.117498576578081, -1.1344640081920352, 77.38862537225523, 0.0]
  metrics:
    stroke_amplitude_deg: 90.08178660133922
    mean_lift_N: 0.08603570904820852
    mean_lift_gf: 8.773200741151006
    mean_drag_N: 0.040119109833728496
    lift_to_drag: 2.144506929609827
    lift_coefficient: 1.3515659819367276
    aero_power_W: 0.3778887098643607
    damping_power_W: 0.0
    input_power_W: 0.3778887132200883
    rotation_amplitude_deg: 64.99999984972558
    alpha_midstroke_deg: 25.000000150274413
    flip_phase_deg: 0.03648201344367574
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.09184988939334948, 0.2051908498902791]
    - [-0.09184988939334948, -0.2051908498902791]
    stable: true
    periodicity_residual: 2.8110932808894876e-08
  verification: {status: verified, energy_balance_error: 8.88020076496463e-09}
  stable: true
  collocation_multipliers:
  - [-0.0918343385172648, 0.2051760687100323]
  - [-0.0918343385172648, -0.2051760687100323]
  arclength: 0.1995
  newton_iterations: 3
- parameter: 12.309262714518102
  frequency_hz: 12.3092627145
  initial_state: [1.1092052010983833, -1.134464008443051, 79.18222755120551, 0.0]
  metrics:
    stroke_amplitude_deg: 90.53078971539728
    mean_lift_N: 0.08844916315068292
    mean_lift_gf: 9.019304568908131
    mean_drag_N: 0.04124452196431801
    lift_to_drag: 2.144506929361509
    lift_coefficient: 1.3512932272598377
    aero_power_W: 0.39384837125785976
    damping_power_W: 0.0
    input_power_W: 0.3938483747741754
    rotation_amplitude_deg: 64.99999985386695
    alpha_midstroke_deg: 25.00000014613305
    flip_phase_deg: 0.008824754549200656
    flip_duration: .nan
    floquet_multipliers:
    - [-0.08652909032636981, 0.20568423376284997]
    - [-0.08652909032636981, -0.20568423376284997]
    stable: true
    periodicity_residual: 4.389793857248317e-07
  verification: {status: verified, energy_balance_error: 8.928094801906983e-09}
  stable: true
  collocation_multipliers:
  - [-0.08653429342798394, 0.2056913270601213]
  - [-0.08653429342798394, -0.2056913270601213]
  arclength: 0.30935
  newton_iterations: 3
- parameter: 12.45202639899752
  frequency_hz: 12.452026399
  initial_state: [1.0977792224429634, -1.1344640087451077, 81.51535937878194, 0.0]
  metrics:
    stroke_amplitude_deg: 91.09846634813914
    mean_lift_N: 0.09162837926688805
    mean_lift_gf: 9.343494390733639
    mean_drag_N: 0.04272701478623417
    lift_to_drag: 2.144506929054378
    lift_coefficient: 1.3509534327153407
    aero_power_W: 0.415205619746384
    damping_power_W: 0.0
    input_power_W: 0.4152056234847233
    rotation_amplitude_deg: 64.9999998589915
    alpha_midstroke_deg: 25.000000141008503
    flip_phase_deg: 0.0344470832211465
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07966907883508238, 0.20619956838696815]
    - [-0.07966907883508238, -0.20619956838696815]
    stable: true
    periodicity_residual: 1.9718516688260396e-07
  verification: {status: verified, energy_balance_error: 9.003585436552718e-09}
  stable: true
  collocation_multipliers:
  - [-0.0796628971167067, 0.20619244948090912]
  - [-0.0796628971167067, -0.20619244948090912]
  arclength: 0.45215500000000003
  newton_iterations: 3
- parameter: 12.637618184414723
  frequency_hz: 12.6376181844
  initial_state: [1.0818460061728752, -1.134464009101145, 84.549566646715, 0.0]
  metrics:
    stroke_amplitude_deg: 91.80915734191058
    mean_lift_N: 0.09582889495483056
    mean_lift_gf: 9.771827785719951
    mean_drag_N: 0.044685747419722095
    lift_to_drag: 2.144506928679823
    lift_coefficient: 1.3505373164529262
    aero_power_W: 0.44399509577554774
    damping_power_W: 0.0
    input_power_W: 0.4439950998785366
    rotation_amplitude_deg: 64.99999986524372
    alpha_midstroke_deg: 25.00000013475628
    flip_phase_deg: 0.014318666365669636
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07083951564314746, 0.20666363589951686]
    - [-0.07083951564314746, -0.20666363589951686]
    stable: true
    periodicity_residual: 2.7999302551654454e-07
  verification: {status: verified, energy_balance_error: 9.241067837675819e-09}
  stable: true
  collocation_multipliers:
  - [-0.07084054580101068, 0.20666351274302058]
  - [-0.07084054580101068, -0.20666351274302058]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 12.837557900993728
  frequency_hz: 12.837557901
  initial_state: [1.0633315350866313, -1.1344640094441654, 87.8183219709324, 0.0]
  metrics:
    stroke_amplitude_deg: 92.54033876414489
    mean_lift_N: 0.10043527679584777
    mean_lift_gf: 10.241548010365188
    mean_drag_N: 0.04683373854857534
    lift_to_drag: 2.144506928305064
    lift_coefficient: 1.350118384803139
    aero_power_W: 0.4762985826663108
    damping_power_W: 0.0
    input_power_W: 0.47629858711190076
    rotation_amplitude_deg: 64.99999987150113
    alpha_midstroke_deg: 25.000000128498872
    flip_phase_deg: 0.015815097033662746
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06142680264534105, 0.20691122874293047]
    - [-0.06142680264534105, -0.20691122874293047]
    stable: true
    periodicity_residual: 3.002394553963263e-07
  verification: {status: verified, energy_balance_error: 9.333619859497373e-09}
  stable: true
  collocation_multipliers:
  - [-0.06144509409003755, 0.20693366009603956]
  - [-0.06144509409003755, -0.20693366009603956]
  arclength: 0.8378015000000001
  newton_iterations: 3
- parameter: 13.037496152755766
  frequency_hz: 13.0374961528
  initial_state: [1.043434895615651, -1.134464009750805, 91.08574618419777, 0.0]
  metrics:
    stroke_amplitude_deg: 93.23584001695919
    mean_lift_N: 0.10512060509236462
    mean_lift_gf: 10.719318533073437
    mean_drag_N: 0.049018543014210894
    lift_to_drag: 2.1445069279576354
    lift_coefficient: 1.3497280103381724
    aero_power_W: 0.5099239914687206
    damping_power_W: 0.0
    input_power_W: 0.5099239963082743
    rotation_amplitude_deg: 64.99999987730476
    alpha_midstroke_deg: 25.000000122695237
    flip_phase_deg: 0.02803935056719204
    flip_duration: .nan
    floquet_multipliers:
    - [-0.05210335441122414, 0.20690447703281545]
    - [-0.05210335441122414, -0.20690447703281545]
    stable: true
    periodicity_residual: 1.9415722312615036e-08
  verification: {status: verified, energy_balance_error: 9.490735467986956e-09}
  stable: true
  collocation_multipliers:
  - [-0.05210340077605116, 0.2069046716516342]
  - [-0.05210340077605116, -0.2069046716516342]
  arclength: 1.0378015
  newton_iterations: 3
- parameter: 13.237432872553109
  frequency_hz: 13.2374328726
  initial_state: [1.0221703930526294, -1.1344640100259458, 94.35069819589485, 0.0]
  metrics:
    stroke_amplitude_deg: 93.8955022528359
    mean_lift_N: 0.10987875282416781
    mean_lift_gf: 11.204514571659823
    mean_drag_N: 0.05123730374018316
    lift_to_drag: 2.1445069276351236
    lift_coefficient: 1.349364164206215
    aero_power_W: 0.544847065845946
    damping_power_W: 0.0
    input_power_W: 0.5448470711182414
    rotation_amplitude_deg: 64.9999998826926
    alpha_midstroke_deg: 25.00000011730739
    flip_phase_deg: -0.036657174887796656
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04285398218921166, 0.206648085575209]
    - [-0.04285398218921166, -0.206648085575209]
    stable: true
    periodicity_residual: 3.1005615764008485e-07
  verification: {status: verified, energy_balance_error: 9.67665177539658e-09}
  stable: true
  collocation_multipliers:
  - [-0.042840765032767264, 0.20663231435311472]
  - [-0.042840765032767264, -0.20663231435311472]
  arclength: 1.2378015
  newton_iterations: 3
- parameter: 13.437367979644884
  frequency_hz: 13.4373679796
  initial_state: [0.9995509639343021, -1.1344640102737196, 97.61255418193907, 0.0]
  metrics:
    stroke_amplitude_deg: 94.51922635294545
    mean_lift_N: 0.11470348590770374
    mean_lift_gf: 11.696500426517082
    mean_drag_N: 0.053487113725589765
    lift_to_drag: 2.1445069273354025
    lift_coefficient: 1.349026405298611
    aero_power_W: 0.5810391837694355
    damping_power_W: 0.0
    input_power_W: 0.5810391894194399
    rotation_amplitude_deg: 64.9999998876993
    alpha_midstroke_deg: 25.0000001123007
    flip_phase_deg: -0.0028050044616538673
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0336644438219323, 0.20614434229117043]
    - [-0.0336644438219323, -0.20614434229117043]
    stable: true
    periodicity_residual: 2.5040619177955913e-07
  verification: {status: verified, energy_balance_error: 9.723964331750201e-09}
  stable: true
  collocation_multipliers:
  - [-0.033659872731857776, 0.20613697344459184]
  - [-0.033659872731857776, -0.20613697344459184]
  arclength: 1.4378015
  newton_iterations: 3
- parameter: 13.637301397119508
  frequency_hz: 13.6373013971
  initial_state: [0.9755864547195778, -1.1344640104976118, 100.87079380782517, 0.0]
  metrics:
    stroke_amplitude_deg: 95.10691086313703
    mean_lift_N: 0.11958773679093868
    mean_lift_gf: 12.194555407905725
    mean_drag_N: 0.05576467731679256
    lift_to_drag: 2.1445069270566175
    lift_coefficient: 1.3487087925131467
    aero_power_W: 0.6184607743243152
    damping_power_W: 0.0
    input_power_W: 0.6184607804777106
    rotation_amplitude_deg: 64.9999998923555
    alpha_midstroke_deg: 25.000000107644496
    flip_phase_deg: -0.00020947844543323208
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.02451942692689952, 0.20539290093229343]
    - [-0.02451942692689952, -0.20539290093229343]
    stable: true
    periodicity_residual: 2.92907388158396e-07
  verification: {status: verified, energy_balance_error: 9.949532036720233e-09}
  stable: true
  collocation_multipliers:
  - [-0.02451548195775484, 0.20538581365737946]
  - [-0.02451548195775484, -0.20538581365737946]
  arclength: 1.6378015
  newton_iterations: 3
- parameter: 13.837233035664838
  frequency_hz: 13.8372330357
  initial_state: [0.9502840144589091, -1.1344640107005932, 104.12526155964632, 0.0]
  metrics:
    stroke_amplitude_deg: 95.65817780499395
    mean_lift_N: 0.12452406305318373
    mean_lift_gf: 12.697920600121726
    mean_drag_N: 0.05806652405603025
    lift_to_drag: 2.144506926797038
    lift_coefficient: 1.3484136377851303
    aero_power_W: 0.6570653365087495
    damping_power_W: 0.0
    input_power_W: 0.6570653430673629
    rotation_amplitude_deg: 64.99999989668899
    alpha_midstroke_deg: 25.000000103311002
    flip_phase_deg: 0.015707753765705396
    flip_duration: .nan
    floquet_multipliers:
    - [-0.015403726417652697, 0.20439076473112677]
    - [-0.015403726417652697, -0.20439076473112677]
    stable: true
    periodicity_residual: 7.044206662120912e-08
  verification: {status: verified, energy_balance_error: 9.98167592965738e-09}
  stable: true
  collocation_multipliers:
  - [-0.015421492694011434, 0.20441912435284632]
  - [-0.015421492694011434, -0.20441912435284632]
  arclength: 1.8378014999999999
  newton_iterations: 3
- parameter: 14.03716279864839
  frequency_hz: 14.0371627986
  initial_state: [0.9236484385125817, -1.1344640108852002, 107.37604390784438, 0.0]
  metrics:
    stroke_amplitude_deg: 96.17283882557027
    mean_lift_N: 0.12950456842532362
    mean_lift_gf: 13.205790807801199
    mean_drag_N: 0.06038897185254006
    lift_to_drag: 2.1445069265552736
    lift_coefficient: 1.3481372699232208
    aero_power_W: 0.696797901021989
    damping_power_W: 0.0
    input_power_W: 0.6967979080907613
    rotation_amplitude_deg: 64.99999990072484
    alpha_midstroke_deg: 25.00000009927516
    flip_phase_deg: 0.0006215804146275917
    flip_duration: .nan
    floquet_multipliers:
    - [-0.006302264382467424, 0.2031322456693641]
    - [-0.006302264382467424, -0.2031322456693641]
    stable: true
    periodicity_residual: 4.1690159319100994e-08
  verification: {status: verified, energy_balance_error: 1.0144651917208736e-08}
  stable: true
  collocation_multipliers:
  - [-0.006305703058269014, 0.2031382208288152]
  - [-0.006305703058269014, -0.2031382208288152]
  arclength: 2.0378015
  newton_iterations: 3
- parameter: 14.237090584283097
  frequency_hz: 14.2370905843
  initial_state: [0.8956806271574446, -1.134464011053598, 110.62328694948985, 0.0]
  metrics:
    stroke_amplitude_deg: 96.65046847778497
    mean_lift_N: 0.1345204858280365
    mean_lift_gf: 13.717272037651645
    mean_drag_N: 0.06272793255009794
    lift_to_drag: 2.144506926329847
    lift_coefficient: 1.3478779689613902
    aero_power_W: 0.737591616801053
    damping_power_W: 0.0
    input_power_W: 0.737591624365399
    rotation_amplitude_deg: 64.99999990448536
    alpha_midstroke_deg: 25.000000095514636
    flip_phase_deg: 8.604683056000757e-05
    flip_duration: .nan
    floquet_multipliers:
    - [0.0028013283811274756, 0.20160853529070463]
    - [0.0028013283811274756, -0.20160853529070463]
    stable: true
    periodicity_residual: 5.83566385398253e-07
  verification: {status: verified, energy_balance_error: 1.0255466288603421e-08}
  stable: true
  collocation_multipliers:
  - [0.0028059507720665858, 0.2016034009712587]
  - [0.0028059507720665858, -0.2016034009712587]
  arclength: 2.2378015
  newton_iterations: 3
- parameter: 14.437016272366114
  frequency_hz: 14.4370162724
  initial_state: [0.8663786829906317, -1.134464011207656, 113.86746512506299, 0.0]
  metrics:
    stroke_amplitude_deg: 97.09070502865785
    mean_lift_N: 0.13956281065885195
    mean_lift_gf: 14.231446075760015
    mean_drag_N: 0.06507920723361228
    lift_to_drag: 2.144506926119564
    lift_coefficient: 1.3476343642775663
    aero_power_W: 0.7793727766077022
    damping_power_W: 0.0
    input_power_W: 0.7793727846424418
    rotation_amplitude_deg: 64.999999907991
    alpha_midstroke_deg: 25.000000092009003
    flip_phase_deg: 0.01534674217513824
    flip_duration: .nan
    floquet_multipliers:
    - [0.011922967839454455, 0.19980739291686048]
    - [0.011922967839454455, -0.19980739291686048]
    stable: true
    periodicity_residual: 6.237056137620989e-08
  verification: {status: verified, energy_balance_error: 1.0309238016374465e-08}
  stable: true
  collocation_multipliers:
  - [0.011926959751812478, 0.19979938848631787]
  - [0.011926959751812478, -0.19979938848631787]
  arclength: 2.4378015000000004
  newton_iterations: 3
- parameter: 14.636939743900449
  frequency_hz: 14.6369397439
  initial_state: [0.8357367968215138, -1.1344640113489712, 117.10881359130522, 0.0]
  metrics:
    stroke_amplitude_deg: 97.4929130768698
    mean_lift_N: 0.14462127231540883
    mean_lift_gf: 14.747265612151839
    mean_drag_N: 0.06743800664254818
    lift_to_drag: 2.144506925923341
    lift_coefficient: 1.3474047829761941
    aero_power_W: 0.8220509894329255
    damping_power_W: 0.0
    input_power_W: 0.8220509980522857
    rotation_amplitude_deg: 64.99999991125976
    alpha_midstroke_deg: 25.000000088740233
    flip_phase_deg: -0.03572454642538624
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.021080241713493732, 0.19771278463890377]
    - [0.021080241713493732, -0.19771278463890377]
    stable: true
    periodicity_residual: 1.4886460339645652e-07
  verification: {status: verified, energy_balance_error: 1.0485189039316225e-08}
  stable: true
  collocation_multipliers:
  - [0.02109051844004204, 0.1976915818761389]
  - [0.02109051844004204, -0.1976915818761389]
  arclength: 2.6378015000000006
  newton_iterations: 3
- parameter: 14.836860853801783
  frequency_hz: 14.8368608538
  initial_state: [0.8037452372565902, -1.1344640114789333, 120.34784149533958, 0.0]
  metrics:
    stroke_amplitude_deg: 97.85643944581207
    mean_lift_N: 0.14968529518774054
    mean_lift_gf: 15.263652234732609
    mean_drag_N: 0.06979939928898848
    lift_to_drag: 2.144506925740188
    lift_coefficient: 1.3471899752314456
    aero_power_W: 0.8655282172334309
    damping_power_W: 0.0
    input_power_W: 0.8655282262971284
    rotation_amplitude_deg: 64.99999991430813
    alpha_midstroke_deg: 25.000000085691862
    flip_phase_deg: 0.0073020801878956034
    flip_duration: .nan
    floquet_multipliers:
    - [0.030290802953708323, 0.19530442394504707]
    - [0.030290802953708323, -0.19530442394504707]
    stable: true
    periodicity_residual: 3.4895499848282883e-07
  verification: {status: verified, energy_balance_error: 1.0471868270583319e-08}
  stable: true
  collocation_multipliers:
  - [0.03029250332396586, 0.19529841224971028]
  - [0.03029250332396586, -0.19529841224971028]
  arclength: 2.8378015000000008
  newton_iterations: 3
- parameter: 15.036779451425087
  frequency_hz: 15.0367794514
  initial_state: [0.7703906132928053, -1.1344640115987377, 123.58477988548678, 0.0]
  metrics:
    stroke_amplitude_deg: 98.18061074262789
    mean_lift_N: 0.1547431346373533
    mean_lift_gf: 15.77940832367356
    mean_drag_N: 0.07215790855806141
    lift_to_drag: 2.144506925569222
    lift_coefficient: 1.3469852587657807
    aero_power_W: 0.9096895072384775
    damping_power_W: 0.0
    input_power_W: 0.9096895169390471
    rotation_amplitude_deg: 64.99999991715084
    alpha_midstroke_deg: 25.00000008284916
    flip_phase_deg: -0.013435868639680104
    flip_duration: .nan
    floquet_multipliers:
    - [0.03957369752590454, 0.19255631994581238]
    - [0.03957369752590454, -0.19255631994581238]
    stable: true
    periodicity_residual: 3.3802944997513146e-07
  verification: {status: verified, energy_balance_error: 1.0663604877494803e-08}
  stable: true
  collocation_multipliers:
  - [0.03957669343116049, 0.19254642371924907]
  - [0.03957669343116049, -0.19254642371924907]
  arclength: 3.037801500000001
  newton_iterations: 3
- parameter: 15.236695360282454
  frequency_hz: 15.2366953603
  initial_state: [0.7356543853291093, -1.1344640117094236, 126.81982845855553, 0.0]
  metrics:
    stroke_amplitude_deg: 98.46447097037228
    mean_lift_N: 0.1597822488207426
    mean_lift_gf: 16.29325496685847
    mean_drag_N: 0.07450768609209339
    lift_to_drag: 2.144506925409651
    lift_coefficient: 1.3467916893133633
    aero_power_W: 0.9544072319392795
    damping_power_W: 0.0
    input_power_W: 0.9544072420919741
    rotation_amplitude_deg: 64.999999919801
    alpha_midstroke_deg: 25.000000080198994
    flip_phase_deg: -0.01371800349328574
    flip_duration: .nan
    floquet_multipliers:
    - [0.048949226964560076, 0.18943644400459858]
    - [0.048949226964560076, -0.18943644400459858]
    stable: true
    periodicity_residual: 2.86176877899615e-07
  verification: {status: verified, energy_balance_error: 1.063769661125782e-08}
  stable: true
  collocation_multipliers:
  - [0.04894239284082566, 0.18945466754747964]
  - [0.04894239284082566, -0.18945466754747964]
  arclength: 3.237801500000001
  newton_iterations: 3
- parameter: 15.43660838498353
  frequency_hz: 15.436608385
  initial_state: [0.699513835958596, -1.1344640118118934, 130.05292626656856, 0.0]
  metrics:
    stroke_amplitude_deg: 98.70706058235668
    mean_lift_N: 0.16478910615836243
    mean_lift_gf: 16.803812327182314
    mean_drag_N: 0.07684242201191832
    lift_to_drag: 2.144506925260678
    lift_coefficient: 1.346606969142755
    aero_power_W: 0.9995377822694963
    damping_power_W: 0.0
    input_power_W: 0.9995377930624229
    rotation_amplitude_deg: 64.99999992227053
    alpha_midstroke_deg: 25.00000007772947
    flip_phase_deg: 0.00838762738304437
    flip_duration: .nan
    floquet_multipliers:
    - [0.05843855905826784, 0.18590492429441866]
    - [0.05843855905826784, -0.18590492429441866]
    stable: true
    periodicity_residual: 3.14203141175402e-07
  verification: {status: verified, energy_balance_error: 1.0797917424828237e-08}
  stable: true
  collocation_multipliers:
  - [0.05843235438657554, 0.18592325907750962]
  - [0.05843235438657554, -0.18592325907750962]
  arclength: 3.4378015000000013
  newton_iterations: 3
- parameter: 15.636518305132425
  frequency_hz: 15.6365183051
  initial_state: [0.6619403558123079, -1.1344640119069278, 133.28357061878606, 0.0]
  metrics:
    stroke_amplitude_deg: 98.90714934656788
    mean_lift_N: 0.16974876888990487
    mean_lift_gf: 17.309557177007935
    mean_drag_N: 0.07915515072550057
    lift_to_drag: 2.144506925121914
    lift_coefficient: 1.3464298124173033
    aero_power_W: 1.044918198934929
    damping_power_W: 0.0
    input_power_W: 1.0449182102218721
    rotation_amplitude_deg: 64.99999992456978
    alpha_midstroke_deg: 25.000000075430222
    flip_phase_deg: -0.0350443694888477
    flip_duration: .nan
    floquet_multipliers:
    - [0.06806546697394683, 0.18191168306730326]
    - [0.06806546697394683, -0.18191168306730326]
    stable: true
    periodicity_residual: 3.4786082738733835e-07
  verification: {status: verified, energy_balance_error: 1.0801747971726666e-08}
  stable: true
  collocation_multipliers:
  - [0.06805710615245572, 0.18194725376173565]
  - [0.06805710615245572, -0.18194725376173565]
  arclength: 3.6378015000000015
  newton_iterations: 3
- parameter: 15.836424862525998
  frequency_hz: 15.8364248625
  initial_state: [0.6228995627392423, -1.1344640119952103, 136.51098757576267, 0.0]
  metrics:
    stroke_amplitude_deg: 99.06340607866527
    mean_lift_N: 0.17464542541433703
    mean_lift_gf: 17.808877181742698
    mean_drag_N: 0.08143849916219657
    lift_to_drag: 2.14450692499263
    lift_coefficient: 1.346260129685514
    aero_power_W: 1.0903702999927227
    damping_power_W: 0.0
    input_power_W: 1.0903703118852022
    rotation_amplitude_deg: 64.99999992670833
    alpha_midstroke_deg: 25.00000007329167
    flip_phase_deg: 0.03613810264305805
    flip_duration: .nan
    floquet_multipliers:
    - [0.07785505996492209, 0.17739376139101487]
    - [0.07785505996492209, -0.17739376139101487]
    stable: true
    periodicity_residual: 7.670642623324334e-08
  verification: {status: verified, energy_balance_error: 1.0906826163582547e-08}
  stable: true
  collocation_multipliers:
  - [0.07785290762576014, 0.17740288186241077]
  - [0.07785290762576014, -0.17740288186241077]
  arclength: 3.8378015000000016
  newton_iterations: 3
- parameter: 16.036327773541355
  frequency_hz: 16.0363277735
  initial_state: [0.5823508750956607, -1.134464012077324, 139.73342333912856, 0.0]
  metrics:
    stroke_amplitude_deg: 99.17414484315259
    mean_lift_N: 0.1794611168013658
    mean_lift_gf: 18.29994104014784
    mean_drag_N: 0.0836840929352792
    lift_to_drag: 2.144506924872329
    lift_coefficient: 1.346096390624881
    aero_power_W: 1.1356880406183694
    damping_power_W: 0.0
    input_power_W: 1.135688053044542
    rotation_amplitude_deg: 64.99999992869392
    alpha_midstroke_deg: 25.000000071306072
    flip_phase_deg: -0.03652123712906014
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.08783561552922872, 0.17227125243659588]
    - [0.08783561552922872, -0.17227125243659588]
    stable: true
    periodicity_residual: 7.05360072331753e-07
  verification: {status: verified, energy_balance_error: 1.0941536720468906e-08}
  stable: true
  collocation_multipliers:
  - [0.08783487469063031, 0.1722848362090531]
  - [0.08783487469063031, -0.1722848362090531]
  arclength: 4.037801500000001
  newton_iterations: 3
- parameter: 16.236226693624115
  frequency_hz: 16.2362266936
  initial_state: [0.5402454432694198, -1.134464012153783, 142.9486947484571, 0.0]
  metrics:
    stroke_amplitude_deg: 99.237567089117
    mean_lift_N: 0.1841768943093312
    mean_lift_gf: 18.780816518314737
    mean_drag_N: 0.08588309610139853
    lift_to_drag: 2.144506924760623
    lift_coefficient: 1.3459387185667473
    aero_power_W: 1.1806488235093073
    damping_power_W: 0.0
    input_power_W: 1.1806488365028895
    rotation_amplitude_deg: 64.9999999305339
    alpha_midstroke_deg: 25.000000069466097
    flip_phase_deg: -0.0009893006269365576
    flip_duration: .nan
    floquet_multipliers:
    - [0.09803785586060305, 0.1664408001501508]
    - [0.09803785586060305, -0.1664408001501508]
    stable: true
    periodicity_residual: 2.883840496867434e-08
  verification: {status: verified, energy_balance_error: 1.1005458870118362e-08}
  stable: true
  collocation_multipliers:
  - [0.09803738145423557, 0.16644447670924775]
  - [0.09803738145423557, -0.16644447670924775]
  arclength: 4.2378015000000016
  newton_iterations: 3
- parameter: 16.436121241683136
  frequency_hz: 16.4361212417
  initial_state: [0.496527492697538, -1.1344640122250178, 146.15307012452945, 0.0]
  metrics:
    stroke_amplitude_deg: 99.25148691503414
    mean_lift_N: 0.18877097643606955
    mean_lift_gf: 19.249282521153457
    mean_drag_N: 0.08802535177928959
    lift_to_drag: 2.144506924657166
    lift_coefficient: 1.345783122440865
    aero_power_W: 1.224994070648423
    damping_power_W: 0.0
    input_power_W: 1.2249940841829436
    rotation_amplitude_deg: 64.99999993223376
    alpha_midstroke_deg: 25.00000006776623
    flip_phase_deg: -0.015487976568746727
    flip_duration: .nan
    floquet_multipliers:
    - [0.10849712591256139, 0.159765819812928]
    - [0.10849712591256139, -0.159765819812928]
    stable: true
    periodicity_residual: 8.120904716098303e-07
  verification: {status: verified, energy_balance_error: 1.1048641613966018e-08}
  stable: true
  collocation_multipliers:
  - [0.10849841150303655, 0.15977279779106138]
  - [0.10849841150303655, -0.15977279779106138]
  arclength: 4.437801500000002
  newton_iterations: 3
- parameter: 16.636010946715544
  frequency_hz: 16.6360109467
  initial_state: [0.45112966963398643, -1.1344640122914047, 149.3419528800558, 0.0]
  metrics:
    stroke_amplitude_deg: 99.2133589055377
    mean_lift_N: 0.19322008774176092
    mean_lift_gf: 19.702965614329145
    mean_drag_N: 0.09010000645311747
    lift_to_drag: 2.1445069245616626
    lift_coefficient: 1.34563150012301
    aero_power_W: 1.2684433997811824
    damping_power_W: 0.0
    input_power_W: 1.2684434138575
    rotation_amplitude_deg: 64.99999993379849
    alpha_midstroke_deg: 25.000000066201512
    flip_phase_deg: 0.007497133699412705
    flip_duration: .nan
    floquet_multipliers:
    - [0.11925242879047285, 0.15206175731744928]
    - [0.11925242879047285, -0.15206175731744928]
    stable: true
    periodicity_residual: 3.643693362570321e-08
  verification: {status: verified, energy_balance_error: 1.109731621706752e-08}
  stable: true
  collocation_multipliers:
  - [0.11925221201703434, 0.1520659581610761]
  - [0.11925221201703434, -0.1520659581610761]
  arclength: 4.637801500000002
  newton_iterations: 3
- parameter: 16.835895274450554
  frequency_hz: 16.8358952745
  initial_state: [0.4039757270447505, -1.1344640123532481, 152.50845521254405, 0.0]
  metrics:
    stroke_amplitude_deg: 99.12012201257124
    mean_lift_N: 0.19749727516138774
    mean_lift_gf: 20.139117350103014
    mean_drag_N: 0.09209449170225373
    lift_to_drag: 2.1445069244739052
    lift_coefficient: 1.345481070615374
    aero_power_W: 1.3106708750554268
    damping_power_W: 0.0
    input_power_W: 1.3106708896317818
    rotation_amplitude_deg: 64.99999993523139
    alpha_midstroke_deg: 25.00000006476861
    flip_phase_deg: -0.01825690072863143
    flip_duration: .nan
    floquet_multipliers:
    - [0.13034940438723805, 0.14306814868046247]
    - [0.13034940438723805, -0.14306814868046247]
    stable: true
    periodicity_residual: 7.760678060050781e-07
  verification: {status: verified, energy_balance_error: 1.1121293016580385e-08}
  stable: true
  collocation_multipliers:
  - [0.13035083914265186, 0.1430857625486873]
  - [0.13035083914265186, -0.1430857625486873]
  arclength: 4.837801500000002
  newton_iterations: 3
- parameter: 17.035773558306413
  frequency_hz: 17.0357735583
  initial_state: [0.35497352262415793, -1.134464012410805, 155.6439741099165, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96824136407646
    mean_lift_N: 0.20157308807049798
    mean_lift_gf: 20.55473460055146
    mean_drag_N: 0.09399507447497886
    lift_to_drag: 2.144506924393746
    lift_coefficient: 1.3453326949403492
    aero_power_W: 1.3513182008159317
    damping_power_W: 0.0
    input_power_W: 1.3513182159318626
    rotation_amplitude_deg: 64.99999993653485
    alpha_midstroke_deg: 25.000000063465166
    flip_phase_deg: 0.002088396775671529
    flip_duration: .nan
    floquet_multipliers:
    - [0.14183990277477831, 0.13240041095705296]
    - [0.14183990277477831, -0.13240041095705296]
    stable: true
    periodicity_residual: 1.4439885752149376e-07
  verification: {status: verified, energy_balance_error: 1.1186063188645507e-08}
  stable: true
  collocation_multipliers:
  - [0.1418398503466085, 0.1324153681572314]
  - [0.1418398503466085, -0.1324153681572314]
  arclength: 5.037801500000002
  newton_iterations: 3
- parameter: 17.235645012942214
  frequency_hz: 17.2356450129
  initial_state: [0.3040175320788181, -1.1344640124642644, 158.73649329806602, 0.0]
  metrics:
    stroke_amplitude_deg: 98.75340611802872
    mean_lift_N: 0.20541314011877138
    mean_lift_gf: 20.94631093378181
    mean_drag_N: 0.09578572015280444
    lift_to_drag: 2.144506924321091
    lift_coefficient: 1.3451835370185299
    aero_power_W: 1.389968226587842
    damping_power_W: 0.0
    input_power_W: 1.3899682420935497
    rotation_amplitude_deg: 64.99999993770943
    alpha_midstroke_deg: 25.000000062290564
    flip_phase_deg: -0.01618185671890319
    flip_duration: .nan
    floquet_multipliers:
    - [0.15378594794865136, 0.1194456668491602]
    - [0.15378594794865136, -0.1194456668491602]
    stable: true
    periodicity_residual: 8.970916789722081e-08
  verification: {status: verified, energy_balance_error: 1.1155440361333619e-08}
  stable: true
  collocation_multipliers:
  - [0.1537882557855033, 0.11949631037320338]
  - [0.1537882557855033, -0.11949631037320338]
  arclength: 5.237801500000002
  newton_iterations: 3
- parameter: 17.435508652847687
  frequency_hz: 17.4355086528
  initial_state: [0.25098086109046064, -1.1344640125137628, 161.77060959399265, 0.0]
  metrics:
    stroke_amplitude_deg: 98.47046939391224
    mean_lift_N: 0.2089785930013474
    mean_lift_gf: 21.309885944878975
    mean_drag_N: 0.09744831813673845
    lift_to_drag: 2.1445069242561052
    lift_coefficient: 1.3450335342515303
    aero_power_W: 1.4261507188558968
    damping_power_W: 0.0
    input_power_W: 1.4261507349297342
    rotation_amplitude_deg: 64.99999993875436
    alpha_midstroke_deg: 25.000000061245636
    flip_phase_deg: 0.023691362649084488
    flip_duration: .nan
    floquet_multipliers:
    - [0.16625987765910671, 0.10311293492585254]
    - [0.16625987765910671, -0.10311293492585254]
    stable: true
    periodicity_residual: 5.905838286662163e-07
  verification: {status: verified, energy_balance_error: 1.1270784341757814e-08}
  stable: true
  collocation_multipliers:
  - [0.1662585829758215, 0.1031143166388689]
  - [0.1662585829758215, -0.1031143166388689]
  arclength: 5.437801500000003
  newton_iterations: 3
- parameter: 17.63536325676386
  frequency_hz: 17.6353632568
  initial_state: [0.19571351774173207, -1.1344640125593657, 164.72563622102544, 0.0]
  metrics:
    stroke_amplitude_deg: 98.11301220795039
    mean_lift_N: 0.2122236042595598
    mean_lift_gf: 21.640785004008485
    mean_drag_N: 0.09896149173724207
    lift_to_drag: 2.1445069241988186
    lift_coefficient: 1.3448821172946792
    aero_power_W: 1.459316022858869
    damping_power_W: 0.0
    input_power_W: 1.4593160391763682
    rotation_amplitude_deg: 64.99999993966654
    alpha_midstroke_deg: 25.000000060333466
    flip_phase_deg: 0.038418055071013306
    flip_duration: .nan
    floquet_multipliers:
    - [0.17935049693924804, 0.08101857844468088]
    - [0.17935049693924804, -0.08101857844468088]
    stable: true
    periodicity_residual: 5.84201891933565e-07
  verification: {status: verified, energy_balance_error: 1.1181607473374637e-08}
  stable: true
  collocation_multipliers:
  - [0.1793486074402581, 0.08101453031551809]
  - [0.1793486074402581, -0.08101453031551809]
  arclength: 5.637801500000003
  newton_iterations: 3
- parameter: 17.835207265649288
  frequency_hz: 17.8352072656
  initial_state: [0.13803475647372157, -1.1344640126010634, 167.5743373903651, 0.0]
  metrics:
    stroke_amplitude_deg: 97.67319399678789
    mean_lift_N: 0.21509425436071028
    mean_lift_gf: 21.93350984900147
    mean_drag_N: 0.10030009786329191
    lift_to_drag: 2.144506924149583
    lift_coefficient: 1.344727479683689
    aero_power_W: 1.4888238183890259
    damping_power_W: 0.0
    input_power_W: 1.4888238352184506
    rotation_amplitude_deg: 64.99999994044029
    alpha_midstroke_deg: 25.000000059559714
    flip_phase_deg: 0.038853542679920236
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.1931660497876663, 0.044566520347561665]
    - [0.1931660497876663, -0.044566520347561665]
    stable: true
    periodicity_residual: 4.252538858874799e-07
  verification: {status: verified, energy_balance_error: 1.1303838872388903e-08}
  stable: true
  collocation_multipliers:
  - [0.19316209172488383, 0.044495150483071906]
  - [0.19316209172488383, -0.044495150483071906]
  arclength: 5.837801500000003
  newton_iterations: 3
- parameter: 18.03503862860063
  frequency_hz: 18.0350386286
  initial_state: [0.07772025049076099, -1.134464012638753, 170.28053585051805, 0.0]
  metrics:
    stroke_amplitude_deg: 97.14103270660607
    mean_lift_N: 0.21752557988224244
    mean_lift_gf: 22.181436054334807
    mean_drag_N: 0.1014338435734502
    lift_to_drag: 2.1445069241088945
    lift_coefficient: 1.3445697002074595
    aero_power_W: 1.5139152642399547
    damping_power_W: 0.0
    input_power_W: 1.5139152812837529
    rotation_amplitude_deg: 64.99999994106663
    alpha_midstroke_deg: 25.000000058933374
    flip_phase_deg: 0.03882569890837559
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.26441094196944614, 0.0]
    - [0.15127379754552225, 0.0]
    stable: true
    periodicity_residual: 1.6966983731706914e-08
  verification: {status: verified, energy_balance_error: 1.1258092418581657e-08}
  stable: true
  collocation_multipliers:
  - [0.2644111566842043, 0.0]
  - [0.15127412658718495, 0.0]
  arclength: 6.037801500000003
  newton_iterations: 3
- parameter: 18.234854623762356
  frequency_hz: 18.2348546238
  initial_state: [0.014494096104409831, -1.134464012672197, 172.79501174317252, 0.0]
  metrics:
    stroke_amplitude_deg: 96.5036197532086
    mean_lift_N: 0.21943714043309223
    mean_lift_gf: 22.376360982913862
    mean_drag_N: 0.1023252188973386
    lift_to_drag: 2.1445069240775365
    lift_coefficient: 1.3444073823704399
    aero_power_W: 1.5336666116164819
    damping_power_W: 0.0
    input_power_W: 1.5336666288376495
    rotation_amplitude_deg: 64.99999994153161
    alpha_midstroke_deg: 25.000000058468387
    flip_phase_deg: -0.03382887763286442
    flip_duration: .nan
    floquet_multipliers:
    - [0.3190777881812162, 0.0]
    - [0.1280322248307544, 0.0]
    stable: true
    periodicity_residual: 1.903404784700863e-07
  verification: {status: verified, energy_balance_error: 1.122875550608153e-08}
  stable: true
  collocation_multipliers:
  - [0.31905508789076437, 0.0]
  - [0.1280742893731792, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 3
- parameter: 18.434651473681555
  frequency_hz: 18.4346514737
  initial_state: [-0.051997802837273205, -1.134464012700975, 175.05022179582534, 0.0]
  metrics:
    stroke_amplitude_deg: 95.74385366420809
    mean_lift_N: 0.22072708266132404
    mean_lift_gf: 22.507898483307148
    mean_drag_N: 0.10292672883694039
    lift_to_drag: 2.14450692405669
    lift_coefficient: 1.344239102789272
    aero_power_W: 1.546933028362354
    damping_power_W: 0.0
    input_power_W: 1.546933045887061
    rotation_amplitude_deg: 64.99999994181432
    alpha_midstroke_deg: 25.000000058185677
    flip_phase_deg: 0.01548026196979727
    flip_duration: .nan
    floquet_multipliers:
    - [0.36688116117761727, 0.0]
    - [0.11418892690252581, 0.0]
    stable: true
    periodicity_residual: 1.7700696637548259e-07
  verification: {status: verified, energy_balance_error: 1.1328678423072696e-08}
  stable: true
  collocation_multipliers:
  - [0.3668881548228243, 0.0]
  - [0.1141639617072418, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 3
- parameter: 18.634423715071662
  frequency_hz: 18.6344237151
  initial_state: [-0.12222566179161246, -1.1344640127243792, 176.9508840488916, 0.0]
  metrics:
    stroke_amplitude_deg: 94.8381957316045
    mean_lift_N: 0.22126138777142906
    mean_lift_gf: 22.562382441652254
    mean_drag_N: 0.10317587940157373
    lift_to_drag: 2.144506924048124
    lift_coefficient: 1.3440632428599173
    aero_power_W: 1.5522453451793872
    damping_power_W: 0.0
    input_power_W: 1.5522453626992585
    rotation_amplitude_deg: 64.99999994188312
    alpha_midstroke_deg: 25.000000058116886
    flip_phase_deg: 0.03817036108937867
    flip_duration: .nan
    floquet_multipliers:
    - [0.41389936686688944, 0.0]
    - [0.10430100133258038, 0.0]
    stable: true
    periodicity_residual: 1.145004560339559e-07
  verification: {status: verified, energy_balance_error: 1.1286792508760885e-08}
  stable: true
  collocation_multipliers:
  - [0.41389966386331445, 0.0]
  - [0.10430875004628423, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 3
- parameter: 18.83416304565396
  frequency_hz: 18.8341630457
  initial_state: [-0.19683527653822588, -1.1344640127412196, 178.3574723761209, 0.0]
  metrics:
    stroke_amplitude_deg: 93.75271427579105
    mean_lift_N: 0.22085562407854287
    mean_lift_gf: 22.521006060024867
    mean_drag_N: 0.10298666868417956
    lift_to_drag: 2.144506924054627
    lift_coefficient: 1.3438805939058316
    aero_power_W: 1.5476336125480687
    damping_power_W: 0.0
    input_power_W: 1.5476336299006133
    rotation_amplitude_deg: 64.99999994168867
    alpha_midstroke_deg: 25.000000058311333
    flip_phase_deg: -0.011747245892027225
    flip_duration: .nan
    floquet_multipliers:
    - [0.4626950221305943, 0.0]
    - [0.09671832770210595, 0.0]
    stable: true
    periodicity_residual: 3.5779632010702535e-07
  verification: {status: verified, energy_balance_error: 1.121230773042842e-08}
  stable: true
  collocation_multipliers:
  - [0.4626891541480004, 0.0]
  - [0.09671015287519008, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 4
- parameter: 19.033855868204835
  frequency_hz: 19.0338558682
  initial_state: [-0.27677448364282214, -1.134464012749423, 179.05491502081404, 0.0]
  metrics:
    stroke_amplitude_deg: 92.43569541287816
    mean_lift_N: 0.21923945531128375
    mean_lift_gf: 22.3562027105366
    mean_drag_N: 0.10223303681113576
    lift_to_drag: 2.144506924080759
    lift_coefficient: 1.343687593246341
    aero_power_W: 1.5302923085336644
    damping_power_W: 0.0
    input_power_W: 1.5302923256545113
    rotation_amplitude_deg: 64.99999994115008
    alpha_midstroke_deg: 25.000000058849928
    flip_phase_deg: 0.015761004694593385
    flip_duration: .nan
    floquet_multipliers:
    - [0.5154049582024175, 0.0]
    - [0.09070018914779028, 0.0]
    stable: true
    periodicity_residual: 6.26441225510052e-07
  verification: {status: verified, energy_balance_error: 1.1187958454309088e-08}
  stable: true
  collocation_multipliers:
  - [0.5154079419478912, 0.0]
  - [0.09070605878175309, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 4
- parameter: 19.233477501202554
  frequency_hz: 19.2334775012
  initial_state: [-0.36355747191861326, -1.134464012745078, 178.68446980074035, 0.0]
  metrics:
    stroke_amplitude_deg: 90.80062829210178
    mean_lift_N: 0.21597977111299332
    mean_lift_gf: 22.02380742791813
    mean_drag_N: 0.10071302110630616
    lift_to_drag: 2.144506924134656
    lift_coefficient: 1.3434834255799284
    aero_power_W: 1.4958580344104007
    damping_power_W: 0.0
    input_power_W: 1.4958580511182622
    rotation_amplitude_deg: 64.99999994012339
    alpha_midstroke_deg: 25.000000059876612
    flip_phase_deg: -0.03659177349171729
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.57474317021987, 0.0]
    - [0.0858644920523037, 0.0]
    stable: true
    periodicity_residual: 3.9433583421178677e-07
  verification: {status: verified, energy_balance_error: 1.116941646050145e-08}
  stable: true
  collocation_multipliers:
  - [0.5747620258791193, 0.0]
  - [0.0858765944437681, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 4
- parameter: 19.432975288586196
  frequency_hz: 19.4329752886
  initial_state: [-0.45996578153095674, -1.134464012719696, 176.56563070205902, 0.0]
  metrics:
    stroke_amplitude_deg: 88.68146723899004
    mean_lift_N: 0.21027844208149546
    mean_lift_gf: 21.44243366302412
    mean_drag_N: 0.0980544477172572
    lift_to_drag: 2.144506924232946
    lift_coefficient: 1.343268978417942
    aero_power_W: 1.4365291455995692
    damping_power_W: 0.0
    input_power_W: 1.4365291615795117
    rotation_amplitude_deg: 64.9999999383144
    alpha_midstroke_deg: 25.000000061685597
    flip_phase_deg: 0.013591348851354447
    flip_duration: .nan
    floquet_multipliers:
    - [0.08203073757170459, 0.0]
    - [0.6453677055203648, 0.0]
    stable: true
    periodicity_residual: 6.115998659002938e-07
  verification: {status: verified, energy_balance_error: 1.112399449155654e-08}
  stable: true
  collocation_multipliers:
  - [0.6453569043082974, 0.0]
  - [0.08202778076570966, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 4
- parameter: 19.63219857053353
  frequency_hz: 19.6321985705
  initial_state: [-0.5725929076114977, -1.1344640126490944, 171.0462993507286, 0.0]
  metrics:
    stroke_amplitude_deg: 85.6659933441167
    mean_lift_N: 0.200231655587695
    mean_lift_gf: 20.417946555418517
    mean_drag_N: 0.0933695542353499
    lift_to_drag: 2.144506924419769
    lift_coefficient: 1.343044872067275
    aero_power_W: 1.3342447359137197
    damping_power_W: 0.0
    input_power_W: 1.3342447508226398
    rotation_amplitude_deg: 64.99999993494218
    alpha_midstroke_deg: 25.000000065057822
    flip_phase_deg: -0.03451486056990362
    flip_duration: .nan
    floquet_multipliers:
    - [0.07923394137980988, 0.0]
    - [0.7383613852004053, 0.0]
    stable: true
    periodicity_residual: 6.521929017363757e-07
  verification: {status: verified, energy_balance_error: 1.1174051904109296e-08}
  stable: true
  collocation_multipliers:
  - [0.7383543187996564, 0.0]
  - [0.07923296153815296, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 4
- parameter: 19.83008390972567
  frequency_hz: 19.8300839097
  initial_state: [-0.7374507894722546, -1.1344640123622092, 152.9841729354816, 0.0]
  metrics:
    stroke_amplitude_deg: 79.3730690160425
    mean_lift_N: 0.17535366240757125
    mean_lift_gf: 17.881097256205866
    mean_drag_N: 0.08176875549593034
    lift_to_drag: 2.1445069249745234
    lift_coefficient: 1.3428637871275897
    aero_power_W: 1.0927304431481821
    damping_power_W: 0.0
    input_power_W: 1.0927304551117418
    rotation_amplitude_deg: 64.99999992506581
    alpha_midstroke_deg: 25.000000074934196
    flip_phase_deg: -0.010127492451113477
    flip_duration: .nan
    floquet_multipliers:
    - [0.07862714102269674, 0.0]
    - [0.9165766132193857, 0.0]
    stable: true
    periodicity_residual: 5.611522402295834e-07
  verification: {status: verified, energy_balance_error: 1.0948317256550322e-08}
  stable: true
  collocation_multipliers:
  - [0.9165979559213585, 0.0]
  - [0.07863111850478888, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 6
- parameter: 19.841741517379948
  frequency_hz: 19.8417415174
  initial_state: [-0.7573612022314103, -1.1344640122923215, 149.3874565101201, 0.0]
  metrics:
    stroke_amplitude_deg: 78.32521737205832
    mean_lift_N: 0.1709559201072381
    mean_lift_gf: 17.43265234379101
    mean_drag_N: 0.07971805458269292
    lift_to_drag: 2.144506925089379
    lift_coefficient: 1.3428698490574287
    aero_power_W: 1.0517924531480576
    damping_power_W: 0.0
    input_power_W: 1.0517924647129993
    rotation_amplitude_deg: 64.9999999230311
    alpha_midstroke_deg: 25.0000000769689
    flip_phase_deg: -0.009299930494084065
    flip_duration: .nan
    floquet_multipliers:
    - [0.07897049127347378, 0.0]
    - [0.9448355985495386, 0.0]
    stable: true
    periodicity_residual: 1.538368582704314e-07
  verification: {status: verified, energy_balance_error: 1.0995459711853498e-08}
  stable: true
  collocation_multipliers:
  - [0.9448612165602387, 0.0]
  - [0.0789744356529275, 0.0]
  arclength: 7.850301500000005
  newton_iterations: 4
- parameter: 19.848568488413928
  frequency_hz: 19.8485684884
  initial_state: [-0.7757628336394485, -1.134464012212932, 145.59421205681429, 0.0]
  metrics:
    stroke_amplitude_deg: 77.2548274848368
    mean_lift_N: 0.16643190409012293
    mean_lift_gf: 16.971331095748592
    mean_drag_N: 0.0776084712682961
    lift_to_drag: 2.1445069252138733
    lift_coefficient: 1.3428871511676792
    aero_power_W: 1.0102403110632752
    damping_power_W: 0.0
    input_power_W: 1.010240322163644
    rotation_amplitude_deg: 64.99999992082786
    alpha_midstroke_deg: 25.000000079172132
    flip_phase_deg: -0.015841537907332334
    flip_duration: .nan
    floquet_multipliers:
    - [0.07942464058174148, 0.0]
    - [0.9733532042824061, 0.0]
    stable: true
    periodicity_residual: 9.479129542194445e-07
  verification: {status: verified, energy_balance_error: 1.0987849725256149e-08}
  stable: true
  collocation_multipliers:
  - [0.9733267712444265, 0.0]
  - [0.07941982294496097, 0.0]
  arclength: 7.858426500000005
  newton_iterations: 4
- parameter: 19.8503419349008
  frequency_hz: 19.8503419349
  initial_state: [-0.796811868423481, -1.134464012096939, 140.53753956079748, 0.0]
  metrics:
    stroke_amplitude_deg: 75.86994450341086
    mean_lift_N: 0.1605517881617187
    mean_lift_gf: 16.371726141110237
    mean_drag_N: 0.07486652818004204
    lift_to_drag: 2.1445069253861657
    lift_coefficient: 1.3429263674085499
    aero_power_W: 0.9570934829661265
    damping_power_W: 0.0
    input_power_W: 0.9570934933965163
    rotation_amplitude_deg: 64.9999999177817
    alpha_midstroke_deg: 25.000000082218303
    flip_phase_deg: -0.03725957494066286
    flip_duration: .nan
    floquet_multipliers:
    - [0.08015832504926834, 0.0]
    - [1.0097321968984971, 0.0]
    stable: false
    periodicity_residual: 8.008134269298927e-08
  verification: {status: verified, energy_balance_error: 1.0897984205380412e-08}
  stable: false
  collocation_multipliers:
  - [1.0097127168424525, 0.0]
  - [0.08015567460230821, 0.0]
  arclength: 7.863707750000005
  newton_iterations: 5
- parameter: 19.84495400037681
  frequency_hz: 19.8449540004
  initial_state: [-0.8146260429883772, -1.1344640119665332, 135.43703957878043, 0.0]
  metrics:
    stroke_amplitude_deg: 74.50861787838964
    mean_lift_N: 0.1547644931597165
    mean_lift_gf: 15.781586286827459
    mean_drag_N: 0.07216786820060624
    lift_to_drag: 2.1445069255685234
    lift_coefficient: 1.3429835497536005
    aero_power_W: 0.9057480542451669
    damping_power_W: 0.0
    input_power_W: 0.9057480641659312
    rotation_amplitude_deg: 64.99999991456066
    alpha_midstroke_deg: 25.00000008543934
    flip_phase_deg: 0.03737308333869199
    flip_duration: .nan
    floquet_multipliers:
    - [0.0810325182276388, 0.0]
    - [1.0449293623092493, 0.0]
    stable: false
    periodicity_residual: 4.183722187378011e-07
  verification: {status: verified, energy_balance_error: 1.0953116781203576e-08}
  stable: false
  collocation_multipliers:
  - [1.0448718769675507, 0.0]
  - [0.08102476360796629, 0.0]
  arclength: 7.870573375000005
  newton_iterations: 4
- parameter: 19.83683543865917
  frequency_hz: 19.8368354387
  initial_state: [-0.8259839420395131, -1.1344640118591325, 131.62907561878714, 0.0]
  metrics:
    stroke_amplitude_deg: 73.5089036947802
    mean_lift_N: 0.15052217891431804
    mean_lift_gf: 15.348990625169456
    mean_drag_N: 0.07018964457967694
    lift_to_drag: 2.144506925711104
    lift_coefficient: 1.343038291148737
    aero_power_W: 0.8687252576065918
    damping_power_W: 0.0
    input_power_W: 0.8687252670238507
    rotation_amplitude_deg: 64.9999999120441
    alpha_midstroke_deg: 25.000000087955897
    flip_phase_deg: 0.017909428813705306
    flip_duration: .nan
    floquet_multipliers:
    - [0.08176778164359222, 0.0]
    - [1.07041085916953, 0.0]
    stable: false
    periodicity_residual: 4.863467029286362e-07
  verification: {status: verified, energy_balance_error: 1.0840318820094626e-08}
  stable: false
  collocation_multipliers:
  - [1.070450788421729, 0.0]
  - [0.08177303624399701, 0.0]
  arclength: 7.879498687500004
  newton_iterations: 4
- parameter: 19.825799283785088
  frequency_hz: 19.8257992838
  initial_state: [-0.8356903972465245, -1.1344640117441602, 127.88866517561992, 0.0]
  metrics:
    stroke_amplitude_deg: 72.5367335275235
    mean_lift_N: 0.1464108379402781
    mean_lift_gf: 14.929750520338555
    mean_drag_N: 0.06827249479819589
    lift_to_drag: 2.1445069258571614
    lift_coefficient: 1.3431001516011443
    aero_power_W: 0.833348469230695
    damping_power_W: 0.0
    input_power_W: 0.8333484782770406
    rotation_amplitude_deg: 64.99999990946752
    alpha_midstroke_deg: 25.000000090532478
    flip_phase_deg: 0.03195940862529567
    flip_duration: .nan
    floquet_multipliers:
    - [0.08255717566364906, 0.0]
    - [1.0948848068152381, 0.0]
    stable: false
    periodicity_residual: 1.662984328915873e-08
  verification: {status: verified, energy_balance_error: 1.0855417388221344e-08}
  stable: false
  collocation_multipliers:
  - [1.0948860778893899, 0.0]
  - [0.08255727322942197, 0.0]
  arclength: 7.891101593750005
  newton_iterations: 4
- parameter: 19.81116886694964
  frequency_hz: 19.8111688669
  initial_state: [-0.8444715699358598, -1.1344640116118865, 123.9561799863928, 0.0]
  metrics:
    stroke_amplitude_deg: 71.52174033277555
    mean_lift_N: 0.14214013826474758
    mean_lift_gf: 14.494260350348751
    mean_drag_N: 0.06628103483381566
    lift_to_drag: 2.144506926017843
    lift_coefficient: 1.3431761073554986
    aero_power_W: 0.7971315698039234
    damping_power_W: 0.0
    input_power_W: 0.7971315784944953
    rotation_amplitude_deg: 64.99999990663493
    alpha_midstroke_deg: 25.000000093365077
    flip_phase_deg: -0.018766835884812125
    flip_duration: .nan
    floquet_multipliers:
    - [0.08345905696521339, 0.0]
    - [1.1200993081067452, 0.0]
    stable: false
    periodicity_residual: 1.0474756901209597e-07
  verification: {status: verified, energy_balance_error: 1.0902305420108265e-08}
  stable: false
  collocation_multipliers:
  - [1.1200394303921892, 0.0]
  - [0.08345223863848528, 0.0]
  arclength: 7.906185371875004
  newton_iterations: 3
- parameter: 19.791949983490184
  frequency_hz: 19.7919499835
  initial_state: [-0.8524936629944578, -1.1344640114527762, 119.67433022413337, 0.0]
  metrics:
    stroke_amplitude_deg: 70.421266815605
    mean_lift_N: 0.13754221097639077
    mean_lift_gf: 14.025402250145643
    mean_drag_N: 0.0641369861276169
    lift_to_drag: 2.144506926201918
    lift_coefficient: 1.3432713010508466
    aero_power_W: 0.7587528681443455
    damping_power_W: 0.0
    input_power_W: 0.7587528763376881
    rotation_amplitude_deg: 64.99999990339055
    alpha_midstroke_deg: 25.000000096609448
    flip_phase_deg: -0.0018696864738349307
    flip_duration: .nan
    floquet_multipliers:
    - [0.08452653914079389, 0.0]
    - [1.1470271953007802, 0.0]
    stable: false
    periodicity_residual: 4.2277489450061364e-08
  verification: {status: verified, energy_balance_error: 1.079843360794531e-08}
  stable: false
  collocation_multipliers:
  - [1.1471302656921012, 0.0]
  - [0.08453789267838752, 0.0]
  arclength: 7.925794283437504
  newton_iterations: 3
- parameter: 19.766809180078145
  frequency_hz: 19.7668091801
  initial_state: [-0.8596528851484646, -1.1344640112546525, 114.91537078394543, 0.0]
  metrics:
    stroke_amplitude_deg: 69.19970327428031
    mean_lift_N: 0.13248640199050962
    mean_lift_gf: 13.509853210883392
    mean_drag_N: 0.061779423679330134
    lift_to_drag: 2.144506926419197
    lift_coefficient: 1.3433905005719533
    aero_power_W: 0.7172970395790279
    damping_power_W: 0.0
    input_power_W: 0.7172970473207751
    rotation_amplitude_deg: 64.99999989956555
    alpha_midstroke_deg: 25.000000100434445
    flip_phase_deg: 0.025487029398925855
    flip_duration: .nan
    floquet_multipliers:
    - [0.08582185273544773, 0.0]
    - [1.176382961366505, 0.0]
    stable: false
    periodicity_residual: 7.486560505818109e-09
  verification: {status: verified, energy_balance_error: 1.079294453000962e-08}
  stable: false
  collocation_multipliers:
  - [1.1763839333187565, 0.0]
  - [0.0858219033522396, 0.0]
  arclength: 7.951285868468754
  newton_iterations: 3
- parameter: 19.73399493748359
  frequency_hz: 19.7339949375
  initial_state: [-0.8656335389106312, -1.1344640109999593, 109.55718790966691, 0.0]
  metrics:
    stroke_amplitude_deg: 67.82063912966571
    mean_lift_N: 0.12685100877848804
    mean_lift_gf: 12.935203028402976
    mean_drag_N: 0.05915159666784944
    lift_to_drag: 2.1445069266817463
    lift_coefficient: 1.3435465410523042
    aero_power_W: 0.6720243271149808
    damping_power_W: 0.0
    input_power_W: 0.6720243343901531
    rotation_amplitude_deg: 64.99999989494607
    alpha_midstroke_deg: 25.00000010505396
    flip_phase_deg: 0.0026056287069818425
    flip_duration: .nan
    floquet_multipliers:
    - [0.08742630608616309, 0.0]
    - [1.2087878319090246, 0.0]
    stable: false
    periodicity_residual: 5.137419659956702e-07
  verification: {status: verified, energy_balance_error: 1.0825757149133388e-08}
  stable: false
  collocation_multipliers:
  - [1.2087250994432543, 0.0]
  - [0.08741945927157269, 0.0]
  arclength: 7.984424929009379
  newton_iterations: 3
- parameter: 19.69122130557408
  frequency_hz: 19.6912213056
  initial_state: [-0.8698911094396393, -1.1344640106616461, 103.47638194412328, 0.0]
  metrics:
    stroke_amplitude_deg: 66.24348982307558
    mean_lift_N: 0.12051402208417336
    mean_lift_gf: 12.289010221041167
    mean_drag_N: 0.056196611242664216
    lift_to_drag: 2.144506927006297
    lift_coefficient: 1.343749879514461
    aero_power_W: 0.6223175062502448
    damping_power_W: 0.0
    input_power_W: 0.6223175129115497
    rotation_amplitude_deg: 64.99999988924014
    alpha_midstroke_deg: 25.000000110759864
    flip_phase_deg: -0.03654116285828935
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.08945275273089015, 0.0]
    - [1.2447893727393762, 0.0]
    stable: false
    periodicity_residual: 4.3849489175010407e-07
  verification: {status: verified, energy_balance_error: 1.0704029217970883e-08}
  stable: false
  collocation_multipliers:
  - [1.244756395299053, 0.0]
  - [0.08944978014392979, 0.0]
  arclength: 8.027505707712193
  newton_iterations: 3
- parameter: 19.63551186384296
  frequency_hz: 19.6355118638
  initial_state: [-0.8715939176226889, -1.1344640101951597, 96.54196523478785, 0.0]
  metrics:
    stroke_amplitude_deg: 64.41836923760476
    mean_lift_N: 0.11334380279787411
    mean_lift_gf: 11.55785133535653
    mean_drag_N: 0.052853083078812195
    lift_to_drag: 2.1445069274172863
    lift_coefficient: 1.344022204854946
    aero_power_W: 0.5676466195594263
    damping_power_W: 0.0
    input_power_W: 0.5676466256739721
    rotation_amplitude_deg: 64.99999988202188
    alpha_midstroke_deg: 25.000000117978118
    flip_phase_deg: 0.014709550295544218
    flip_duration: .nan
    floquet_multipliers:
    - [0.09206636847991123, 0.0]
    - [1.2848532902303742, 0.0]
    stable: false
    periodicity_residual: 3.7598427465942446e-08
  verification: {status: verified, energy_balance_error: 1.0771746861608886e-08}
  stable: false
  collocation_multipliers:
  - [1.284784835209407, 0.0]
  - [0.09205982870066332, 0.0]
  arclength: 8.08351072002585
  newton_iterations: 3
- parameter: 19.562994153367463
  frequency_hz: 19.5629941534
  initial_state: [-0.8695166725921737, -1.1344640095225933, 88.62044793009868, 0.0]
  metrics:
    stroke_amplitude_deg: 62.28249774409789
    mean_lift_N: 0.10520000293472921
    mean_lift_gf: 10.7274148597869
    mean_drag_N: 0.04905556683614612
    lift_to_drag: 2.14450692795203
    lift_coefficient: 1.344391106715955
    aero_power_W: 0.507636430087602
    damping_power_W: 0.0
    input_power_W: 0.5076364354895935
    rotation_amplitude_deg: 64.99999987264206
    alpha_midstroke_deg: 25.00000012735793
    flip_phase_deg: 0.028852336021722592
    flip_duration: .nan
    floquet_multipliers:
    - [0.09552087627975059, 0.0]
    - [1.3292094843711506, 0.0]
    stable: false
    periodicity_residual: 2.569534122922189e-07
  verification: {status: verified, energy_balance_error: 1.064145743510388e-08}
  stable: false
  collocation_multipliers:
  - [1.329172671890755, 0.0]
  - [0.09551762607530478, 0.0]
  arclength: 8.156317236033603
  newton_iterations: 3
- parameter: 19.468632850719697
  frequency_hz: 19.4686328507
  initial_state: [-0.8618649153500195, -1.134464008495871, 79.57578214878856, 0.0]
  metrics:
    stroke_amplitude_deg: 59.7507602906629
    mean_lift_N: 0.0959258849304581
    mean_lift_gf: 9.781718010784324
    mean_drag_N: 0.044730974588121364
    lift_to_drag: 2.144506928671568
    lift_coefficient: 1.3449018897408946
    aero_power_W: 0.44209427064196927
    damping_power_W: 0.0
    input_power_W: 0.4420942753550933
    rotation_amplitude_deg: 64.99999986004204
    alpha_midstroke_deg: 25.000000139957965
    flip_phase_deg: -0.03253343913829555
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.10023466712348306, 0.0]
    - [1.3775538235010596, 0.0]
    stable: false
    periodicity_residual: 9.41641928915044e-07
  verification: {status: verified, energy_balance_error: 1.0660902708845225e-08}
  stable: false
  collocation_multipliers:
  - [1.3775492357072343, 0.0]
  - [0.1002336601063678, 0.0]
  arclength: 8.250965706843681
  newton_iterations: 3
- parameter: 19.34588206966717
  frequency_hz: 19.3458820697
  initial_state: [-0.8459617676331096, -1.1344640068027905, 69.27698468982574, 0.0]
  metrics:
    stroke_amplitude_deg: 56.700781075944555
    mean_lift_N: 0.08534299160910916
    mean_lift_gf: 8.70256322078479
    mean_drag_N: 0.03979609038693903
    lift_to_drag: 2.1445069296836885
    lift_coefficient: 1.3456288154550098
    aero_power_W: 0.37110787405047085
    damping_power_W: 0.0
    input_power_W: 0.37110787799785094
    rotation_amplitude_deg: 64.99999984235974
    alpha_midstroke_deg: 25.000000157640258
    flip_phase_deg: 0.03653685917786933
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.1069615553247174, 0.0]
    - [1.4282076239386163, 0.0]
    stable: false
    periodicity_residual: 4.978056115599768e-07
  verification: {status: verified, energy_balance_error: 1.0636745602816081e-08}
  stable: false
  collocation_multipliers:
  - [1.4281784905355617, 0.0]
  - [0.10695937525487831, 0.0]
  arclength: 8.374008718896784
  newton_iterations: 4
- parameter: 19.186235403713997
  frequency_hz: 19.1862354037
  initial_state: [-0.8175639675999186, -1.1344640036760854, 57.58930552854847, 0.0]
  metrics:
    stroke_amplitude_deg: 52.934291818213836
    mean_lift_N: 0.07321724005577512
    mean_lift_gf: 7.466080675437088
    mean_drag_N: 0.0341417595767346
    lift_to_drag: 2.1445069312030403
    lift_coefficient: 1.3467040719456218
    aero_power_W: 0.2950520728892681
    damping_power_W: 0.0
    input_power_W: 0.2950520759998703
    rotation_amplitude_deg: 64.99999981590582
    alpha_midstroke_deg: 25.00000018409418
    flip_phase_deg: 0.011440455258026028
    flip_duration: .nan
    floquet_multipliers:
    - [0.1172670020685953, 0.0]
    - [1.4758637484113495, 0.0]
    stable: false
    periodicity_residual: 6.965227369415072e-08
  verification: {status: verified, energy_balance_error: 1.0542553241509383e-08}
  stable: false
  collocation_multipliers:
  - [1.4758870557696866, 0.0]
  - [0.11726917293618566, 0.0]
  arclength: 8.533964634565818
  newton_iterations: 4
- parameter: 18.986576668663666
  frequency_hz: 18.9865766687
  initial_state: [-0.7710369282746672, -1.134463997065552, 44.78980168607997, 0.0]
  metrics:
    stroke_amplitude_deg: 48.253690364930534
    mean_lift_N: 0.05965388035025699
    mean_lift_gf: 6.0830028960202505
    mean_drag_N: 0.027817061075740546
    lift_to_drag: 2.144506933634393
    lift_coefficient: 1.348332084938846
    aero_power_W: 0.2171813108057578
    damping_power_W: 0.0
    input_power_W: 0.21718131308032762
    rotation_amplitude_deg: 64.99999977379177
    alpha_midstroke_deg: 25.000000226208233
    flip_phase_deg: 0.005016841384634498
    flip_duration: .nan
    floquet_multipliers:
    - [0.13443330213148252, 0.0]
    - [1.5033969244801604, 0.0]
    stable: false
    periodicity_residual: 2.1255678028048515e-08
  verification: {status: verified, energy_balance_error: 1.0473137757655815e-08}
  stable: false
  collocation_multipliers:
  - [1.5034077935752541, 0.0]
  - [0.1344344025146953, 0.0]
  arclength: 8.733964634565817
  newton_iterations: 4
- parameter: 18.78693599633542
  frequency_hz: 18.7869359963
  initial_state: [-0.7093925161695867, -1.1344639832008991, 33.121410815165845, 0.0]
  metrics:
    stroke_amplitude_deg: 43.17720387983943
    mean_lift_N: 0.04683822782720455
    mean_lift_gf: 4.776170030255444
    mean_drag_N: 0.021841024159988013
    lift_to_drag: 2.144506937225523
    lift_coefficient: 1.3504922166913091
    aero_power_W: 0.15129230327683435
    damping_power_W: 0.0
    input_power_W: 0.15129230485267994
    rotation_amplitude_deg: 64.9999997120446
    alpha_midstroke_deg: 25.00000028795541
    flip_phase_deg: -0.015230232671307433
    flip_duration: .nan
    floquet_multipliers:
    - [0.16209368747630926, 0.0]
    - [1.4752658340135514, 0.0]
    stable: false
    periodicity_residual: 7.47379198435269e-09
  verification: {status: verified, energy_balance_error: 1.0415900494340298e-08}
  stable: false
  collocation_multipliers:
  - [1.4752680941994705, 0.0]
  - [0.162094015446282, 0.0]
  arclength: 8.933964634565816
  newton_iterations: 4
- parameter: 18.587546068981677
  frequency_hz: 18.587546069
  initial_state: [-0.6083869539140211, -1.1344639334390465, 20.437341776147562, 0.0]
  metrics:
    stroke_amplitude_deg: 36.04289156828627
    mean_lift_N: 0.032039146094703964
    mean_lift_gf: 3.2670836722738104
    mean_drag_N: 0.014940099014461049
    lift_to_drag: 2.14450694494676
    lift_coefficient: 1.3542852158028178
    aero_power_W: 0.08579556086000643
    damping_power_W: 0.0
    input_power_W: 0.08579556175655778
    rotation_amplitude_deg: 64.99999958081071
    alpha_midstroke_deg: 25.00000041918929
    flip_phase_deg: -0.03329152712614728
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.23925252770682448, 0.0]
    - [1.266047016031348, 0.0]
    stable: false
    periodicity_residual: 2.228078697366851e-07
  verification: {status: verified, energy_balance_error: 1.0449856947093763e-08}
  stable: false
  collocation_multipliers:
  - [1.2660265893175968, 0.0]
  - [0.2392500549237283, 0.0]
  arclength: 9.133964634565816
  newton_iterations: 5
- parameter: 18.562837778871028
  frequency_hz: 18.5628377789
  initial_state: [-0.5811729896662331, -1.1344639089243889, 17.88987728018122, 0.0]
  metrics:
    stroke_amplitude_deg: 34.25903635805467
    mean_lift_N: 0.028892679420349208
    mean_lift_gf: 2.9462333641303817
    mean_drag_N: 0.013472877508079949
    lift_to_drag: 2.144506947608015
    lift_coefficient: 1.3553809130030212
    aero_power_W: 0.07352417754641796
    damping_power_W: 0.0
    input_power_W: 0.07352417831469588
    rotation_amplitude_deg: 64.99999953596978
    alpha_midstroke_deg: 25.00000046403023
    flip_phase_deg: -0.020988923830515198
    flip_duration: .nan
    floquet_multipliers:
    - [0.2763115920425714, 0.0]
    - [1.1629976203102632, 0.0]
    stable: false
    periodicity_residual: 3.675721743392034e-07
  verification: {status: verified, energy_balance_error: 1.0449323353489294e-08}
  stable: false
  collocation_multipliers:
  - [1.1629972224492782, 0.0]
  - [0.2763109771686876, 0.0]
  arclength: 9.158964634565816
  newton_iterations: 4
- parameter: 18.554997349632387
  frequency_hz: 18.5549973496
  initial_state: [-0.5654564256677531, -1.1344638912112301, 16.546957900026623, 0.0]
  metrics:
    stroke_amplitude_deg: 33.24697893227953
    mean_lift_N: 0.02720087772800688
    mean_lift_gf: 2.773717602647885
    mean_drag_N: 0.012683977422862792
    lift_to_drag: 2.1445069492931657
    lift_coefficient: 1.356030068606181
    aero_power_W: 0.06719000930696639
    damping_power_W: 0.0
    input_power_W: 0.06719001000752803
    rotation_amplitude_deg: 64.9999995076576
    alpha_midstroke_deg: 25.000000492342394
    flip_phase_deg: -0.006588045675265373
    flip_duration: .nan
    floquet_multipliers:
    - [0.30495912855934537, 0.0]
    - [1.0896840522529618, 0.0]
    stable: false
    periodicity_residual: 7.173322444185706e-08
  verification: {status: verified, energy_balance_error: 1.0426574373202195e-08}
  stable: false
  collocation_multipliers:
  - [1.0897279466555903, 0.0]
  - [0.304969336027588, 0.0]
  arclength: 9.167089634565816
  newton_iterations: 4
- parameter: 18.552682570172184
  frequency_hz: 18.5526825702
  initial_state: [-0.5558497104981615, -1.1344638788120571, 15.768682643763825, 0.0]
  metrics:
    stroke_amplitude_deg: 32.634159743439426
    mean_lift_N: 0.026208590997724202
    mean_lift_gf: 2.6725325159686744
    mean_drag_N: 0.012221266521444707
    lift_to_drag: 2.144506950383242
    lift_coefficient: 1.3564317489744007
    aero_power_W: 0.06356368237955079
    damping_power_W: 0.0
    input_power_W: 0.06356368304220034
    rotation_amplitude_deg: 64.99999948938394
    alpha_midstroke_deg: 25.00000051061607
    flip_phase_deg: -0.03237863284441661
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.326638370389692, 0.0]
    - [1.038231582958126, 0.0]
    stable: false
    periodicity_residual: 1.9302211955770314e-07
  verification: {status: verified, energy_balance_error: 1.0424970905254567e-08}
  stable: false
  collocation_multipliers:
  - [1.0382288919383384, 0.0]
  - [0.32663926910994, 0.0]
  arclength: 9.169730259565815
  newton_iterations: 4
- parameter: 18.552236364721203
  frequency_hz: 18.5522363647
  initial_state: [-0.5501902237394757, -1.134463870875799, 15.32461895099451, 0.0]
  metrics:
    stroke_amplitude_deg: 32.27504510799894
    mean_lift_N: 0.025638241676222452
    mean_lift_gf: 2.614373070949045
    mean_drag_N: 0.011955308265004868
    lift_to_drag: 2.1445069510478247
    lift_coefficient: 1.356671040962483
    aero_power_W: 0.06150965954895657
    damping_power_W: 0.0
    input_power_W: 0.0615096601905306
    rotation_amplitude_deg: 64.99999947825272
    alpha_midstroke_deg: 25.000000521747282
    flip_phase_deg: -0.02388020630474293
    flip_duration: .nan
    floquet_multipliers:
    - [0.3415043424755817, 0.0]
    - [1.0049239749376289, 0.0]
    stable: false
    periodicity_residual: 1.5990211433117563e-07
  verification: {status: verified, energy_balance_error: 1.043045967131528e-08}
  stable: false
  collocation_multipliers:
  - [1.0049083526907039, 0.0]
  - [0.34150209426525713, 0.0]
  arclength: 9.170588462690816
  newton_iterations: 4
- parameter: 18.552979251056275
  frequency_hz: 18.5529792511
  initial_state: [-0.5411702112409182, -1.134463857158119, 14.638215335294262, 0.0]
  metrics:
    stroke_amplitude_deg: 31.70546874008446
    mean_lift_N: 0.024750322409553292
    mean_lift_gf: 2.5238305037452435
    mean_drag_N: 0.011541264711133719
    lift_to_drag: 2.1445069521433777
    lift_coefficient: 1.3570559623768217
    aero_power_W: 0.05835671830724223
    damping_power_W: 0.0
    input_power_W: 0.058356718916938236
    rotation_amplitude_deg: 64.99999945992165
    alpha_midstroke_deg: 25.000000540078346
    flip_phase_deg: 0.006225862923029582
    flip_duration: .nan
    floquet_multipliers:
    - [0.36972784743688003, 0.0]
    - [0.9458978592154982, 0.0]
    stable: true
    periodicity_residual: 5.908092480594512e-08
  verification: {status: verified, energy_balance_error: 1.0447743126635457e-08}
  stable: true
  collocation_multipliers:
  - [0.9458801720737289, 0.0]
  - [0.36972405778471207, 0.0]
  arclength: 9.171704126753315
  newton_iterations: 4
- parameter: 18.554259867263255
  frequency_hz: 18.5542598673
  initial_state: [-0.535914162012795, -1.134463848506981, 14.249989703150026, 0.0]
  metrics:
    stroke_amplitude_deg: 31.37507803602563
    mean_lift_N: 0.02424456771801121
    mean_lift_gf: 2.4722578778697324
    mean_drag_N: 0.011305427425320277
    lift_to_drag: 2.144506952803191
    lift_coefficient: 1.357282085482804
    aero_power_W: 0.05658550151506022
    damping_power_W: 0.0
    input_power_W: 0.05658550210707065
    rotation_amplitude_deg: 64.99999944889122
    alpha_midstroke_deg: 25.000000551108776
    flip_phase_deg: -0.0007094072255036961
    flip_duration: .nan
    floquet_multipliers:
    - [0.38980193952640163, 0.0]
    - [0.9070611899197206, 0.0]
    stable: true
    periodicity_residual: 1.4592524150977398e-08
  verification: {status: verified, energy_balance_error: 1.046222803982237e-08}
  stable: true
  collocation_multipliers:
  - [0.9070510630212206, 0.0]
  - [0.38979996167807884, 0.0]
  arclength: 9.173154490034566
  newton_iterations: 4
- parameter: 18.5560314373406
  frequency_hz: 18.5560314373
  initial_state: [-0.5310152338940262, -1.1344638399714984, 13.895720598174517, 0.0]
  metrics:
    stroke_amplitude_deg: 31.06810275566841
    mean_lift_N: 0.023780707343156186
    mean_lift_gf: 2.4249572833899635
    mean_drag_N: 0.011089125780227171
    lift_to_drag: 2.144506953429923
    lift_coefficient: 1.3574932364815886
    aero_power_W: 0.05497695385713166
    damping_power_W: 0.0
    input_power_W: 0.05497695443320265
    rotation_amplitude_deg: 64.99999943836963
    alpha_midstroke_deg: 25.00000056163037
    flip_phase_deg: -0.020525703979317748
    flip_duration: .nan
    floquet_multipliers:
    - [0.4121228645849798, 0.0]
    - [0.8667064548872543, 0.0]
    stable: true
    periodicity_residual: 1.7735316003523118e-09
  verification: {status: verified, energy_balance_error: 1.04784085524759e-08}
  stable: true
  collocation_multipliers:
  - [0.866704221951684, 0.0]
  - [0.41212379366766816, 0.0]
  arclength: 9.175039962300191
  newton_iterations: 4
- parameter: 18.558394321451892
  frequency_hz: 18.5583943215
  initial_state: [-0.5260774746570311, -1.1344638308772537, 13.545887937110273, 0.0]
  metrics:
    stroke_amplitude_deg: 30.75959432003397
    mean_lift_N: 0.023320383651845994
    mean_lift_gf: 2.3780173302652785
    mean_drag_N: 0.010874473317722552
    lift_to_drag: 2.144506954082995
    lift_coefficient: 1.3577076307376967
    aero_power_W: 0.05339590744159839
    damping_power_W: 0.0
    input_power_W: 0.05339590800203367
    rotation_amplitude_deg: 64.99999942752223
    alpha_midstroke_deg: 25.00000057247778
    flip_phase_deg: -0.025622198302485227
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.4400304902106593, 0.0]
    - [0.82007896958803, 0.0]
    stable: true
    periodicity_residual: 9.202257235246915e-09
  verification: {status: verified, energy_balance_error: 1.0495847013117398e-08}
  stable: true
  collocation_multipliers:
  - [0.8200802141402459, 0.0]
  - [0.4400324080633262, 0.0]
  arclength: 9.177491076245504
  newton_iterations: 4
- parameter: 18.56150696293688
  frequency_hz: 18.5615069629
  initial_state: [-0.5209027264290561, -1.1344638207827262, 13.186909163424891, 0.0]
  metrics:
    stroke_amplitude_deg: 30.437216965953972
    mean_lift_N: 0.0228455938648491
    mean_lift_gf: 2.3296022459095713
    mean_drag_N: 0.010653075204032464
    lift_to_drag: 2.1445069547806677
    lift_coefficient: 1.3579340478760455
    aero_power_W: 0.05178123506475257
    damping_power_W: 0.0
    input_power_W: 0.05178123560920371
    rotation_amplitude_deg: 64.99999941588436
    alpha_midstroke_deg: 25.000000584115632
    flip_phase_deg: 0.030823542290497136
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.47993841841329254, 0.0]
    - [0.7599626212903533, 0.0]
    stable: true
    periodicity_residual: 2.789905984623962e-08
  verification: {status: verified, energy_balance_error: 1.0514448536171427e-08}
  stable: true
  collocation_multipliers:
  - [0.7599702883950938, 0.0]
  - [0.47994393668777846, 0.0]
  arclength: 9.18067752437441
  newton_iterations: 3
- parameter: 18.565584746307156
  frequency_hz: 18.5655847463
  initial_state: [-0.5153553277413478, -1.134463809276141, 12.810582492918718, 0.0]
  metrics:
    stroke_amplitude_deg: 30.092659074025633
    mean_lift_N: 0.022345116667176593
    mean_lift_gf: 2.27856777464033
    mean_drag_N: 0.010419698854055769
    lift_to_drag: 2.144506955542095
    lift_coefficient: 1.358178348764251
    aero_power_W: 0.050097044430576325
    damping_power_W: 0.0
    input_power_W: 0.05009704495833718
    rotation_amplitude_deg: 64.99999940309102
    alpha_midstroke_deg: 25.00000059690897
    flip_phase_deg: 0.027569301162808292
    flip_duration: .nan
    floquet_multipliers:
    - [0.5677018989589311, 0.0]
    - [0.6498541532657791, 0.0]
    stable: true
    periodicity_residual: 9.068241866988723e-08
  verification: {status: verified, energy_balance_error: 1.053477019032999e-08}
  stable: true
  collocation_multipliers:
  - [0.6498819421317117, 0.0]
  - [0.5677051002936184, 0.0]
  arclength: 9.184819906941987
  newton_iterations: 3
- parameter: 18.57091169591601
  frequency_hz: 18.5709116959
  initial_state: [-0.5093241016583151, -1.1344637959015607, 12.411193961144718, 0.0]
  metrics:
    stroke_amplitude_deg: 29.71922363347353
    mean_lift_N: 0.02181077312832144
    mean_lift_gf: 2.2240798976532696
    mean_drag_N: 0.010170530369772722
    lift_to_drag: 2.144506956406526
    lift_coefficient: 1.3584456317591405
    aero_power_W: 0.048319324378967826
    damping_power_W: 0.0
    input_power_W: 0.04831932488904438
    rotation_amplitude_deg: 64.99999938879573
    alpha_midstroke_deg: 25.00000061120428
    flip_phase_deg: 0.03155999672338867
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.59622667190912, 0.13427892932984614]
    - [0.59622667190912, -0.13427892932984614]
    stable: true
    periodicity_residual: 1.6058681876520761e-07
  verification: {status: verified, energy_balance_error: 1.0556367490917185e-08}
  stable: true
  collocation_multipliers:
  - [0.5962305760931574, 0.13428275438582832]
  - [0.5962305760931574, -0.13428275438582832]
  arclength: 9.19020500427984
  newton_iterations: 3
- parameter: 18.5778590399644
  frequency_hz: 18.57785904
  initial_state: [-0.502707239065475, -1.1344637801073383, 11.984442391874149, 0.0]
  metrics:
    stroke_amplitude_deg: 29.310875740780816
    mean_lift_N: 0.021236019117144306
    mean_lift_gf: 2.165471299286128
    mean_drag_N: 0.009902518172804239
    lift_to_drag: 2.1445069573783573
    lift_coefficient: 1.3587412596938073
    aero_power_W: 0.046431010194369675
    damping_power_W: 0.0
    input_power_W: 0.04643101068548888
    rotation_amplitude_deg: 64.99999937263067
    alpha_midstroke_deg: 25.00000062736933
    flip_phase_deg: -0.026324545670876307
    flip_duration: .nan
    floquet_multipliers:
    - [0.5819633359355307, 0.1998098118681521]
    - [0.5819633359355307, -0.1998098118681521]
    stable: true
    periodicity_residual: 1.453716215117643e-07
  verification: {status: verified, energy_balance_error: 1.0577396454459237e-08}
  stable: true
  collocation_multipliers:
  - [0.5819551691182788, 0.19981254884720062]
  - [0.5819551691182788, -0.19981254884720062]
  arclength: 9.197205630819047
  newton_iterations: 3
- parameter: 18.586910466402756
  frequency_hz: 18.5869104664
  initial_state: [-0.49540460893353694, -1.1344637611902464, 11.526967005179777, 0.0]
  metrics:
    stroke_amplitude_deg: 28.86177704991393
    mean_lift_N: 0.020615312088797525
    mean_lift_gf: 2.1021767972546717
    mean_drag_N: 0.009613077732015324
    lift_to_drag: 2.144506958488481
    lift_coefficient: 1.3590703443194596
    aero_power_W: 0.044419857495974976
    damping_power_W: 0.0
    input_power_W: 0.04441985796672433
    rotation_amplitude_deg: 64.99999935417883
    alpha_midstroke_deg: 25.000000645821178
    flip_phase_deg: 0.014800320952098116
    flip_duration: .nan
    floquet_multipliers:
    - [0.5656144738910751, 0.2536970138748012]
    - [0.5656144738910751, -0.2536970138748012]
    stable: true
    periodicity_residual: 5.865325743830374e-08
  verification: {status: verified, energy_balance_error: 1.0597723129045479e-08}
  stable: true
  collocation_multipliers:
  - [0.5655988443255737, 0.25369616787600235]
  - [0.5655988443255737, -0.25369616787600235]
  arclength: 9.206306445320017
  newton_iterations: 3
- parameter: 18.598695430582456
  frequency_hz: 18.5986954306
  initial_state: [-0.487315307409289, -1.1344637382285425, 11.036280258833749, 0.0]
  metrics:
    stroke_amplitude_deg: 28.366138570755314
    mean_lift_N: 0.01994399786322901
    mean_lift_gf: 2.033721797273178
    mean_drag_N: 0.009300038767604301
    lift_to_drag: 2.1445069597668573
    lift_coefficient: 1.359437935255592
    aero_power_W: 0.04227811664195821
    damping_power_W: 0.0
    input_power_W: 0.04227811709083712
    rotation_amplitude_deg: 64.99999933295298
    alpha_midstroke_deg: 25.00000066704702
    flip_phase_deg: -0.011186994059790803
    flip_duration: .nan
    floquet_multipliers:
    - [0.5467467958807095, 0.30284256610782617]
    - [0.5467467958807095, -0.30284256610782617]
    stable: true
    periodicity_residual: 7.011044532731349e-08
  verification: {status: verified, energy_balance_error: 1.0617287077919792e-08}
  stable: true
  collocation_multipliers:
  - [0.5467299361175664, 0.3028377981949935]
  - [0.5467299361175664, -0.3028377981949935]
  arclength: 9.218137504171278
  newton_iterations: 3
- parameter: 18.614032633889458
  frequency_hz: 18.6140326339
  initial_state: [-0.47833626942079666, -1.1344637099854533, 10.510788014106655, 0.0]
  metrics:
    stroke_amplitude_deg: 27.81813365816329
    mean_lift_N: 0.01921831423491461
    mean_lift_gf: 1.9597226611446936
    mean_drag_N: 0.00896164693432363
    lift_to_drag: 2.1445069612492036
    lift_coefficient: 1.35984979605118
    aero_power_W: 0.040002593487279144
    damping_power_W: 0.0
    input_power_W: 0.040002593912751655
    rotation_amplitude_deg: 64.99999930836927
    alpha_midstroke_deg: 25.000000691630735
    flip_phase_deg: -0.01512461978813203
    flip_duration: .nan
    floquet_multipliers:
    - [0.5248544465515481, 0.3497590895689211]
    - [0.5248544465515481, -0.3497590895689211]
    stable: true
    periodicity_residual: 1.8575506880053742e-07
  verification: {status: verified, energy_balance_error: 1.0636123055356179e-08}
  stable: true
  collocation_multipliers:
  - [0.5248430495671139, 0.349754587069759]
  - [0.5248430495671139, -0.349754587069759]
  arclength: 9.233517880677915
  newton_iterations: 3
- parameter: 18.633986648029637
  frequency_hz: 18.633986648
  initial_state: [-0.46836209204999935, -1.1344636747671393, 9.949892263594688, 0.0]
  metrics:
    stroke_amplitude_deg: 27.211887711746265
    mean_lift_N: 0.018435509227787136
    mean_lift_gf: 1.8798987654078747
    mean_drag_N: 0.008596618964658293
    lift_to_drag: 2.1445069629790123
    lift_coefficient: 1.3603128765939005
    aero_power_W: 0.03759504073808896
    damping_power_W: 0.0
    input_power_W: 0.03759504113865163
    rotation_amplitude_deg: 64.99999927971872
    alpha_midstroke_deg: 25.00000072028127
    flip_phase_deg: 0.004631376324925683
    flip_duration: .nan
    floquet_multipliers:
    - [0.49934222530671973, 0.39564306236911406]
    - [0.49934222530671973, -0.39564306236911406]
    stable: true
    periodicity_residual: 2.3063670061262351e-07
  verification: {status: verified, energy_balance_error: 1.0654667590126203e-08}
  stable: true
  collocation_multipliers:
  - [0.4993427603047884, 0.3956437378422324]
  - [0.4993427603047884, -0.3956437378422324]
  arclength: 9.253512370136544
  newton_iterations: 3
- parameter: 18.659941581836122
  frequency_hz: 18.6599415818
  initial_state: [-0.4572858687353878, -1.134463630207637, 9.354143157299506, 0.0]
  metrics:
    stroke_amplitude_deg: 26.541560877378306
    mean_lift_N: 0.017594037175703254
    mean_lift_gf: 1.7940924959801006
    mean_drag_N: 0.008204234102662628
    lift_to_drag: 2.1445069650064266
    lift_coefficient: 1.3608322647285946
    aero_power_W: 0.03506270765008519
    damping_power_W: 0.0
    input_power_W: 0.03506270802433821
    rotation_amplitude_deg: 64.99999924612634
    alpha_midstroke_deg: 25.000000753873667
    flip_phase_deg: -0.029501052456732724
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.4695072101391692, 0.44108453296699757]
    - [0.4695072101391692, -0.44108453296699757]
    stable: true
    periodicity_residual: 1.0454768840128498e-07
  verification: {status: verified, energy_balance_error: 1.06738195237441e-08}
  stable: true
  collocation_multipliers:
  - [0.4695269984658458, 0.44109866528637076]
  - [0.4695269984658458, -0.44109866528637076]
  arclength: 9.279505206432763
  newton_iterations: 3
- parameter: 18.693696882883525
  frequency_hz: 18.6936968829
  initial_state: [-0.44500145621470866, -1.1344635729382229, 8.725442829339388, 0.0]
  metrics:
    stroke_amplitude_deg: 25.801422405173646
    mean_lift_N: 0.016693841034144015
    mean_lift_gf: 1.7022980359392876
    mean_drag_N: 0.007784465747998006
    lift_to_drag: 2.1445069674097166
    lift_coefficient: 1.361416953379213
    aero_power_W: 0.03241900871947558
    damping_power_W: 0.0
    input_power_W: 0.032419009066399114
    rotation_amplitude_deg: 64.99999920650434
    alpha_midstroke_deg: 25.000000793495655
    flip_phase_deg: 0.030221323594449147
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.4345289384877852, 0.4862938762234727]
    - [0.4345289384877852, -0.4862938762234727]
    stable: true
    periodicity_residual: 9.012550795584994e-08
  verification: {status: verified, energy_balance_error: 1.0701237994609946e-08}
  stable: true
  collocation_multipliers:
  - [0.43453396387301757, 0.48630147860649564]
  - [0.43453396387301757, -0.48630147860649564]
  arclength: 9.313295893617846
  newton_iterations: 3
- parameter: 18.7375918921311
  frequency_hz: 18.7375918921
  initial_state: [-0.4314061479944285, -1.1344634980600552, 8.067203846268566, 0.0]
  metrics:
    stroke_amplitude_deg: 24.98606234550125
    mean_lift_N: 0.015736608269045736
    mean_lift_gf: 1.6046874589228468
    mean_drag_N: 0.007338100778995118
    lift_to_drag: 2.144506970262776
    lift_coefficient: 1.3620734111709063
    aero_power_W: 0.02968391229343176
    damping_power_W: 0.0
    input_power_W: 0.02968391261259905
    rotation_amplitude_deg: 64.9999991594816
    alpha_midstroke_deg: 25.000000840518403
    flip_phase_deg: -0.009018363466406934
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.3934459818073509, 0.5311723061948158]
    - [0.3934459818073509, -0.5311723061948158]
    stable: true
    periodicity_residual: 9.977212841959207e-08
  verification: {status: verified, energy_balance_error: 1.0752197460790373e-08}
  stable: true
  collocation_multipliers:
  - [0.3934414246437744, 0.5311690524888513]
  - [0.3934414246437744, -0.5311690524888513]
  arclength: 9.357223786958455
  newton_iterations: 3
- parameter: 18.794667777594135
  frequency_hz: 18.7946677776
  initial_state: [-0.4164035087104045, -1.1344633982772856, 7.384414960279238, 0.0]
  metrics:
    stroke_amplitude_deg: 24.09049353884788
    mean_lift_N: 0.014725957815123635
    mean_lift_gf: 1.5016297935710599
    mean_drag_N: 0.006866826732613657
    lift_to_drag: 2.144506973677291
    lift_coefficient: 1.3628103451360392
    aero_power_W: 0.026883895182599607
    damping_power_W: 0.0
    input_power_W: 0.026883895473785984
    rotation_amplitude_deg: 64.99999910330872
    alpha_midstroke_deg: 25.000000896691272
    flip_phase_deg: -0.004395505389234901
    flip_duration: .nan
    floquet_multipliers:
    - [0.3451640822973002, 0.5752967923621433]
    - [0.3451640822973002, -0.5752967923621433]
    stable: true
    periodicity_residual: 2.6701460505213172e-08
  verification: {status: verified, energy_balance_error: 1.0831256853298296e-08}
  stable: true
  collocation_multipliers:
  - [0.3451595354347025, 0.5752922667144703]
  - [0.3451595354347025, -0.5752922667144703]
  arclength: 9.414330048301245
  newton_iterations: 3
- parameter: 18.868878069918768
  frequency_hz: 18.8688780699
  initial_state: [-0.3999099616795771, -1.134463262472575, 6.683796839217871, 0.0]
  metrics:
    stroke_amplitude_deg: 23.1105587597382
    mean_lift_N: 0.013667782335682452
    mean_lift_gf: 1.3937259243148732
    mean_drag_N: 0.00637339140287891
    lift_to_drag: 2.1445069777934256
    lift_coefficient: 1.3636332340713873
    aero_power_W: 0.024052044131584717
    damping_power_W: 0.0
    input_power_W: 0.024052044394774826
    rotation_amplitude_deg: 64.99999903573371
    alpha_midstroke_deg: 25.00000096426629
    flip_phase_deg: -0.02541332964793141
    flip_duration: .nan
    floquet_multipliers:
    - [0.2884510032957146, 0.6178639111666474]
    - [0.2884510032957146, -0.6178639111666474]
    stable: true
    periodicity_residual: 9.041399151522105e-09
  verification: {status: verified, energy_balance_error: 1.0942525478335445e-08}
  stable: true
  collocation_multipliers:
  - [0.2884515126724864, 0.6178658814066685]
  - [0.2884515126724864, -0.6178658814066685]
  arclength: 9.488568188046873
  newton_iterations: 3
- parameter: 18.96536235587362
  frequency_hz: 18.9653623559
  initial_state: [-0.3818619599802528, -1.1344630732668322, 5.97379802751078, 0.0]
  metrics:
    stroke_amplitude_deg: 22.043242563963123
    mean_lift_N: 0.012570444680357243
    mean_lift_gf: 1.281828624490243
    mean_drag_N: 0.0058616944506259695
    lift_to_drag: 2.144506982791443
    lift_coefficient: 1.3645516010659413
    aero_power_W: 0.021227395719444268
    damping_power_W: 0.0
    input_power_W: 0.02122739595467112
    rotation_amplitude_deg: 64.99999895382632
    alpha_midstroke_deg: 25.00000104617368
    flip_phase_deg: -0.02267145055109186
    flip_duration: .nan
    floquet_multipliers:
    - [0.22198330726086135, 0.6575885661183822]
    - [0.22198330726086135, -0.6575885661183822]
    stable: true
    periodicity_residual: 8.317196673549425e-08
  verification: {status: verified, energy_balance_error: 1.1081286295691107e-08}
  stable: true
  collocation_multipliers:
  - [0.22198320433673832, 0.6575961050740684]
  - [0.22198320433673832, -0.6575961050740684]
  arclength: 9.58507776971619
  newton_iterations: 3
- parameter: 19.090802084536325
  frequency_hz: 19.0908020845
  initial_state: [-0.3622246880517149, -1.1344628027325605, 5.264451889857195, 0.0]
  metrics:
    stroke_amplitude_deg: 20.887188246134347
    mean_lift_N: 0.011444854010230673
    mean_lift_gf: 1.1670503189397676
    mean_drag_N: 0.005336822901190416
    lift_to_drag: 2.144506988919909
    lift_coefficient: 1.3655717256604862
    aero_power_W: 0.018453624136990542
    damping_power_W: 0.0
    input_power_W: 0.018453624344464098
    rotation_amplitude_deg: 64.99999885373312
    alpha_midstroke_deg: 25.00000114626688
    flip_phase_deg: 0.002470629896624336
    flip_duration: .nan
    floquet_multipliers:
    - [0.14440822919539115, 0.6925717302607005]
    - [0.14440822919539115, -0.6925717302607005]
    stable: true
    periodicity_residual: 3.9258095034970934e-08
  verification: {status: verified, energy_balance_error: 1.1242970585285834e-08}
  stable: true
  collocation_multipliers:
  - [0.144404205457479, 0.6925608180050006]
  - [0.144404205457479, -0.6925608180050006]
  arclength: 9.710540225886302
  newton_iterations: 3
- parameter: 19.253883117820664
  frequency_hz: 19.2538831178
  initial_state: [-0.3410015519142697, -1.134462404608043, 4.567022179173181, 0.0]
  metrics:
    stroke_amplitude_deg: 19.643185295665212
    mean_lift_N: 0.010304333564645185
    mean_lift_gf: 1.0507495999801344
    mean_drag_N: 0.004804989483131557
    lift_to_drag: 2.144506996491809
    lift_coefficient: 1.3666962133678078
    aero_power_W: 0.01577694147443823
    damping_power_W: 0.0
    input_power_W: 0.01577694165482392
    rotation_amplitude_deg: 64.99999873032384
    alpha_midstroke_deg: 25.000001269676165
    flip_phase_deg: -0.022185108499622994
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.05451737755630047, 0.7201394081060181]
    - [0.05451737755630047, -0.7201394081060181]
    stable: true
    periodicity_residual: 7.610096417115774e-08
  verification: {status: verified, energy_balance_error: 1.1433501686914871e-08}
  stable: true
  collocation_multipliers:
  - [0.05451582093281168, 0.7201290938893664]
  - [0.05451582093281168, -0.7201290938893664]
  arclength: 9.873641418907447
  newton_iterations: 3
- parameter: 19.45386630067551
  frequency_hz: 19.4538663007
  initial_state: [-0.31942433719716423, -1.1344618368949284, 3.926603135312928, 0.0]
  metrics:
    stroke_amplitude_deg: 18.38340572836216
    mean_lift_N: 0.009221355000301449
    mean_lift_gf: 0.9403165199432475
    mean_drag_N: 0.004299988284963013
    lift_to_drag: 2.144507005414032
    lift_coefficient: 1.36786587328216
    aero_power_W: 0.013366717458980305
    damping_power_W: 0.0
    input_power_W: 0.013366717614780688
    rotation_amplitude_deg: 64.99999858526229
    alpha_midstroke_deg: 25.000001414737703
    flip_phase_deg: -0.004753290023270455
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0430288168752718, 0.7361758616589026]
    - [-0.0430288168752718, -0.7361758616589026]
    stable: true
    periodicity_residual: 8.865566665188986e-08
  verification: {status: verified, energy_balance_error: 1.1655844576178464e-08}
  stable: true
  collocation_multipliers:
  - [-0.04302855064146588, 0.7361852520668261]
  - [-0.04302855064146588, -0.7361852520668261]
  arclength: 10.073641418907446
  newton_iterations: 3
- parameter: 19.653854407394306
  frequency_hz: 19.6538544074
  initial_state: [-0.3012340909559438, -1.1344611723436708, 3.4368927896853014, 0.0]
  metrics:
    stroke_amplitude_deg: 17.32476930893265
    mean_lift_N: 0.0083652698685866
    mean_lift_gf: 0.85302013109335
    mean_drag_N: 0.0039007892320131886
    lift_to_drag: 2.144507014102196
    lift_coefficient: 1.3688697848892843
    aero_power_W: 0.011556990111266739
    damping_power_W: 0.0
    input_power_W: 0.011556990248541968
    rotation_amplitude_deg: 64.9999984443392
    alpha_midstroke_deg: 25.000001555660806
    flip_phase_deg: 0.02559602313768434
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.12967727668322265, 0.7391920847653315]
    - [-0.12967727668322265, -0.7391920847653315]
    stable: true
    periodicity_residual: 2.3738592080237324e-08
  verification: {status: verified, energy_balance_error: 1.1878112417335436e-08}
  stable: true
  collocation_multipliers:
  - [-0.1296785988735802, 0.7392040197906016]
  - [-0.1296785988735802, -0.7392040197906016]
  arclength: 10.273641418907445
  newton_iterations: 3
- parameter: 19.853845546396055
  frequency_hz: 19.8538455464
  initial_state: [-0.2855001600472628, -1.1344604012272161, 3.048090753034832, 0.0]
  metrics:
    stroke_amplitude_deg: 16.411262307894052
    mean_lift_N: 0.007664838619111375
    mean_lift_gf: 0.7815960209767224
    mean_drag_N: 0.003574172776368161
    lift_to_drag: 2.144507022657108
    lift_coefficient: 1.3697532341322176
    aero_power_W: 0.010142292898314588
    damping_power_W: 0.0
    input_power_W: 0.010142293021184016
    rotation_amplitude_deg: 64.99999830589022
    alpha_midstroke_deg: 25.000001694109777
    flip_phase_deg: 0.00045924505079270896
    flip_duration: .nan
    floquet_multipliers:
    - [-0.20745031738495015, 0.7331408218848263]
    - [-0.20745031738495015, -0.7331408218848263]
    stable: true
    periodicity_residual: 4.3198943744015053e-08
  verification: {status: verified, energy_balance_error: 1.2114561067885441e-08}
  stable: true
  collocation_multipliers:
  - [-0.20745037679839023, 0.7331396017317032]
  - [-0.20745037679839023, -0.7331396017317032]
  arclength: 10.473641418907444
  newton_iterations: 3
- parameter: 20.053838696759815
  frequency_hz: 20.0538386968
  initial_state: [-0.2716431961486475, -1.1344595135797029, 2.7309830878865515, 0.0]
  metrics:
    stroke_amplitude_deg: 15.608228546084655
    mean_lift_N: 0.007077527277260652
    mean_lift_gf: 0.721706931241622
    mean_drag_N: 0.003300304999941709
    lift_to_drag: 2.1445070311336853
    lift_coefficient: 1.3705404473075717
    aero_power_W: 0.009003952851780026
    damping_power_W: 0.0
    input_power_W: 0.009003952963087255
    rotation_amplitude_deg: 64.99999816890166
    alpha_midstroke_deg: 25.00000183109834
    flip_phase_deg: 0.012668943245831935
    flip_duration: .nan
    floquet_multipliers:
    - [-0.27770720711731955, 0.7204612983699411]
    - [-0.27770720711731955, -0.7204612983699411]
    stable: true
    periodicity_residual: 2.655529285036012e-08
  verification: {status: verified, energy_balance_error: 1.2362040263319701e-08}
  stable: true
  collocation_multipliers:
  - [-0.2777058958555967, 0.7204563844014351]
  - [-0.2777058958555967, -0.7204563844014351]
  arclength: 10.673641418907444
  newton_iterations: 3
- parameter: 20.253833254272916
  frequency_hz: 20.2538332543
  initial_state: [-0.2592743763901826, -1.134458499072427, 2.4670249525243775, 0.0]
  metrics:
    stroke_amplitude_deg: 14.892490110228872
    mean_lift_N: 0.0065758772547792116
    mean_lift_gf: 0.6705528651251152
    mean_drag_N: 0.003066381752745568
    lift_to_drag: 2.1445070395723955
    lift_coefficient: 1.3712516655997797
    aero_power_W: 0.008067675765792275
    damping_power_W: 0.0
    input_power_W: 0.008067675867584773
    rotation_amplitude_deg: 64.99999803270704
    alpha_midstroke_deg: 25.000001967292963
    flip_phase_deg: -0.009192507303431179
    flip_duration: .nan
    floquet_multipliers:
    - [-0.3414352823335774, 0.7027920965522516]
    - [-0.3414352823335774, -0.7027920965522516]
    stable: true
    periodicity_residual: 6.920954846980504e-09
  verification: {status: verified, energy_balance_error: 1.2617326193130468e-08}
  stable: true
  collocation_multipliers:
  - [-0.3414339762442321, 0.7027879210256717]
  - [-0.3414339762442321, -0.7027879210256717]
  arclength: 10.873641418907443
  newton_iterations: 3
- parameter: 20.453828836462826
  frequency_hz: 20.4538288365
  initial_state: [-0.24811825378146576, -1.1344573469523949, 2.2437525213062197, 0.0]
  metrics:
    stroke_amplitude_deg: 14.247704263683573
    mean_lift_N: 0.006141133983518432
    mean_lift_gf: 0.6262213889063474
    mean_drag_N: 0.0028636576361239733
    lift_to_drag: 2.144507047927209
    lift_coefficient: 1.3718989546068612
    aero_power_W: 0.007284157255532312
    damping_power_W: 0.0
    input_power_W: 0.0072841573493421675
    rotation_amplitude_deg: 64.99999789684668
    alpha_midstroke_deg: 25.00000210315332
    flip_phase_deg: 0.023115062443499652
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.399393086288645, 0.6812959618078409]
    - [-0.399393086288645, -0.6812959618078409]
    stable: true
    periodicity_residual: 6.1718622287964895e-09
  verification: {status: verified, energy_balance_error: 1.2878614672609036e-08}
  stable: true
  collocation_multipliers:
  - [-0.3993930252455604, 0.681295471357371]
  - [-0.3993930252455604, -0.681295471357371]
  arclength: 11.073641418907442
  newton_iterations: 3
- parameter: 20.653825188501763
  frequency_hz: 20.6538251885
  initial_state: [-0.23797158175310718, -1.1344560460071091, 2.052417959918406, 0.0]
  metrics:
    stroke_amplitude_deg: 13.661842813941464
    mean_lift_N: 0.005759928802018716
    mean_lift_gf: 0.587349278501702
    mean_drag_N: 0.0026858987405652237
    lift_to_drag: 2.1445070564375
    lift_coefficient: 1.3724929554811056
    aero_power_W: 0.006619194016488124
    damping_power_W: 0.0
    input_power_W: 0.00661919410348925
    rotation_amplitude_deg: 64.99999776098713
    alpha_midstroke_deg: 25.000002239012876
    flip_phase_deg: 0.017760367407202868
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.45218608543593497, 0.6568348505983825]
    - [-0.45218608543593497, -0.6568348505983825]
    stable: true
    periodicity_residual: 6.21940462990522e-10
  verification: {status: verified, energy_balance_error: 1.3143764114081509e-08}
  stable: true
  collocation_multipliers:
  - [-0.4521868215528121, 0.6568360786568339]
  - [-0.4521868215528121, -0.6568360786568339]
  arclength: 11.273641418907442
  newton_iterations: 3
- parameter: 20.853822133623066
  frequency_hz: 20.8538221336
  initial_state: [-0.22867953262052299, -1.1344545845395642, 1.8866683937053839, 0.0]
  metrics:
    stroke_amplitude_deg: 13.125772716950332
    mean_lift_N: 0.0054224069371457025
    mean_lift_gf: 0.5529316267171462
    mean_drag_N: 0.002528509710181858
    lift_to_drag: 2.1445070648970166
    lift_coefficient: 1.3730412615914367
    aero_power_W: 0.006048214866541154
    damping_power_W: 0.0
    input_power_W: 0.006048214947655052
    rotation_amplitude_deg: 64.99999762488288
    alpha_midstroke_deg: 25.00000237511713
    flip_phase_deg: 0.02431921893906943
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5003143900339581, 0.6300692330989297]
    - [-0.5003143900339581, -0.6300692330989297]
    stable: true
    periodicity_residual: 6.845205701374856e-09
  verification: {status: verified, energy_balance_error: 1.3411212942333526e-08}
  stable: true
  collocation_multipliers:
  - [-0.5003165748637226, 0.6300722113833697]
  - [-0.5003165748637226, -0.6300722113833697]
  arclength: 11.473641418907441
  newton_iterations: 3
- parameter: 21.05381954514967
  frequency_hz: 21.0538195451
  initial_state: [-0.2201211026645194, -1.134452950346962, 1.741760989956997, 0.0]
  metrics:
    stroke_amplitude_deg: 12.632372893622248
    mean_lift_N: 0.005121104226046681
    mean_lift_gf: 0.5222073007649586
    mean_drag_N: 0.0023880099486324182
    lift_to_drag: 2.1445070733392337
    lift_coefficient: 1.373550145826976
    aero_power_W: 0.005553061270411935
    damping_power_W: 0.0
    input_power_W: 0.005553061346383732
    rotation_amplitude_deg: 64.99999748834419
    alpha_midstroke_deg: 25.00000251165581
    flip_phase_deg: 0.010158711095706907
    flip_duration: .nan
    floquet_multipliers:
    - [-0.5441991892659679, 0.6015138065041203]
    - [-0.5441991892659679, -0.6015138065041203]
    stable: true
    periodicity_residual: 1.86390466432558e-08
  verification: {status: verified, energy_balance_error: 1.3681065756437697e-08}
  stable: true
  collocation_multipliers:
  - [-0.5442040035752369, 0.6015195724288231]
  - [-0.5442040035752369, -0.6015195724288231]
  arclength: 11.67364141890744
  newton_iterations: 3
- parameter: 21.253817329832568
  frequency_hz: 21.2538173298
  initial_state: [-0.21219972076317128, -1.1344511307094853, 1.6140736442990267, 0.0]
  metrics:
    stroke_amplitude_deg: 12.175979384919856
    mean_lift_N: 0.004850239581895093
    mean_lift_gf: 0.4945867938485714
    mean_drag_N: 0.0022617036907007153
    lift_to_drag: 2.1445070819123986
    lift_coefficient: 1.374023204489805
    aero_power_W: 0.005119995963680227
    damping_power_W: 0.0
    input_power_W: 0.0051199960351209495
    rotation_amplitude_deg: 64.99999735122465
    alpha_midstroke_deg: 25.00000264877535
    flip_phase_deg: -0.021502046438168464
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5842034578133422, 0.5715807818173716]
    - [-0.5842034578133422, -0.5715807818173716]
    stable: true
    periodicity_residual: 2.6899071052932777e-08
  verification: {status: verified, energy_balance_error: 1.395327687199555e-08}
  stable: true
  collocation_multipliers:
  - [-0.5842068686848714, 0.5715842379372562]
  - [-0.5842068686848714, -0.5715842379372562]
  arclength: 11.87364141890744
  newton_iterations: 3
- parameter: 21.4538154174647
  frequency_hz: 21.4538154175
  initial_state: [-0.20483694993600207, -1.134449112380402, 1.5007866757700388, 0.0]
  metrics:
    stroke_amplitude_deg: 11.751989514349095
    mean_lift_N: 0.004605250553204416
    mean_lift_gf: 0.46960486539281165
    mean_drag_N: 0.002147463430439757
    lift_to_drag: 2.1445070905171852
    lift_coefficient: 1.3744658836871704
    aero_power_W: 0.004738419149203158
    damping_power_W: 0.0
    input_power_W: 0.004738419216617978
    rotation_amplitude_deg: 64.99999721340825
    alpha_midstroke_deg: 25.00000278659175
    flip_phase_deg: 0.01300221171649706
    flip_duration: .nan
    floquet_multipliers:
    - [-0.6206432833128984, 0.540603024058666]
    - [-0.6206432833128984, -0.540603024058666]
    stable: true
    periodicity_residual: 2.506422897344608e-08
  verification: {status: verified, energy_balance_error: 1.422728051375728e-08}
  stable: true
  collocation_multipliers:
  - [-0.6206434840802612, 0.5406029704190939]
  - [-0.6206434840802612, -0.5406029704190939]
  arclength: 12.073641418907439
  newton_iterations: 3
- parameter: 21.65381375415778
  frequency_hz: 21.6538137542
  initial_state: [-0.19796811458732547, -1.1344468815609479, 1.3996681395367279, 0.0]
  metrics:
    stroke_amplitude_deg: 11.356625925204055
    mean_lift_N: 0.004382477811212727
    mean_lift_gf: 0.44688836771096424
    mean_drag_N: 0.0020435827948185824
    lift_to_drag: 2.144507099161489
    lift_coefficient: 1.374880211524741
    aero_power_W: 0.004400011887385203
    damping_power_W: 0.0
    input_power_W: 0.004400011951200024
    rotation_amplitude_deg: 64.9999970748017
    alpha_midstroke_deg: 25.0000029251983
    flip_phase_deg: 0.001621743559040038
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6537978969694676, 0.5088534205664252]
    - [-0.6537978969694676, -0.5088534205664252]
    stable: true
    periodicity_residual: 2.9519064786104595e-08
  verification: {status: verified, energy_balance_error: 1.4503328927979154e-08}
  stable: true
  collocation_multipliers:
  - [-0.6537955987062887, 0.5088511972885191]
  - [-0.6537955987062887, -0.5088511972885191]
  arclength: 12.273641418907438
  newton_iterations: 3
- parameter: 21.85381229786183
  frequency_hz: 21.8538122979
  initial_state: [-0.1915392041138093, -1.1344444238933902, 1.3089264550459578, 0.0]
  metrics:
    stroke_amplitude_deg: 10.986728869042519
    mean_lift_N: 0.004178945690071214
    mean_lift_gf: 0.42613386733198527
    mean_drag_N: 0.0019486742080490642
    lift_to_drag: 2.1445071078633555
    lift_coefficient: 1.3752703082378503
    aero_power_W: 0.004098149402890451
    damping_power_W: 0.0
    input_power_W: 0.004098149463467839
    rotation_amplitude_deg: 64.99999693532975
    alpha_midstroke_deg: 25.000003064670253
    flip_phase_deg: -0.0201644482524393
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6839162063693608, 0.4765574606036842]
    - [-0.6839162063693608, -0.4765574606036842]
    stable: true
    periodicity_residual: 1.857591572359397e-08
  verification: {status: verified, energy_balance_error: 1.4781644527962758e-08}
  stable: true
  collocation_multipliers:
  - [-0.6839120855920358, 0.4765539501585157]
  - [-0.6839120855920358, -0.4765539501585157]
  arclength: 12.473641418907437
  newton_iterations: 3
- parameter: 22.053811015287923
  frequency_hz: 22.0538110153
  initial_state: [-0.18550460925560408, -1.1344417244494631, 1.2271056085725829, 0.0]
  metrics:
    stroke_amplitude_deg: 10.639640680652635
    mean_lift_N: 0.0039922050245121046
    mean_lift_gf: 0.407091618902694
    mean_drag_N: 0.0018615956056096002
    lift_to_drag: 2.144507116627412
    lift_coefficient: 1.3756380760426519
    aero_power_W: 0.0038274880381028147
    damping_power_W: 0.0
    input_power_W: 0.0038274880957540917
    rotation_amplitude_deg: 64.99999679492876
    alpha_midstroke_deg: 25.000003205071234
    flip_phase_deg: -0.010632232344447733
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7112218258239468, 0.4439025248650273]
    - [-0.7112218258239468, -0.4439025248650273]
    stable: true
    periodicity_residual: 7.1212722997189675e-09
  verification: {status: verified, energy_balance_error: 1.506243142739984e-08}
  stable: true
  collocation_multipliers:
  - [-0.7112165181535595, 0.44389855457421157]
  - [-0.7112165181535595, -0.44389855457421157]
  arclength: 12.673641418907437
  newton_iterations: 3
- parameter: 22.253809879746512
  frequency_hz: 22.2538098797
  initial_state: [-0.17982543696396533, -1.1344387677182766, 1.1530092812843484, 0.0]
  metrics:
    stroke_amplitude_deg: 10.313097063206307
    mean_lift_N: 0.0038202183847840313
    mean_lift_gf: 0.389553862408063
    mean_drag_N: 0.0017813969184039269
    lift_to_drag: 2.1445071254568138
    lift_coefficient: 1.37598533152609
    aero_power_W: 0.003583668423941571
    damping_power_W: 0.0
    input_power_W: 0.003583668478935733
    rotation_amplitude_deg: 64.99999665354679
    alpha_midstroke_deg: 25.000003346453212
    flip_phase_deg: -0.006082949769748847
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7359174632631694, 0.41104584954802664]
    - [-0.7359174632631694, -0.41104584954802664]
    stable: true
    periodicity_residual: 4.397376533758842e-09
  verification: {status: verified, energy_balance_error: 1.5345772725714103e-08}
  stable: true
  collocation_multipliers:
  - [-0.7359110651949958, 0.4110418113066093]
  - [-0.7359110651949958, -0.4110418113066093]
  arclength: 12.873641418907436
  newton_iterations: 3
- parameter: 22.453808869597275
  frequency_hz: 22.4538088696
  initial_state: [-0.17446823355388844, -1.1344355375942647, 1.0856449162955668, 0.0]
  metrics:
    stroke_amplitude_deg: 10.005152031937563
    mean_lift_N: 0.0036612747294735687
    mean_lift_gf: 0.3733461201810576
    mean_drag_N: 0.0017072802747174656
    lift_to_drag: 2.1445071343540625
    lift_coefficient: 1.376313790808552
    aero_power_W: 0.0033630981395001034
    damping_power_W: 0.0
    input_power_W: 0.0033630981920714747
    rotation_amplitude_deg: 64.99999651114331
    alpha_midstroke_deg: 25.000003488856695
    flip_phase_deg: -0.007165902322814129
    flip_duration: .nan
    floquet_multipliers:
    - [-0.75818616538403, 0.37811956608508485]
    - [-0.75818616538403, -0.37811956608508485]
    stable: true
    periodicity_residual: 3.2428240174431354e-09
  verification: {status: verified, energy_balance_error: 1.563182764787819e-08}
  stable: true
  collocation_multipliers:
  - [-0.7581795444952736, 0.37811551180605635]
  - [-0.7581795444952736, -0.37811551180605635]
  arclength: 13.073641418907435
  newton_iterations: 3
- parameter: 22.653807967116997
  frequency_hz: 22.6538079671
  initial_state: [-0.16940400169852785, -1.1344320173651266, 1.0241818018451674, 0.0]
  metrics:
    stroke_amplitude_deg: 9.714120174575616
    mean_lift_N: 0.00351392489206023
    mean_lift_gf: 0.35832061836205326
    mean_drag_N: 0.0016385699171037413
    lift_to_drag: 2.1445071433212184
    lift_coefficient: 1.3766250639313913
    aero_power_W: 0.0031627898983764987
    damping_power_W: 0.0
    input_power_W: 0.003162789948730026
    rotation_amplitude_deg: 64.99999636767856
    alpha_midstroke_deg: 25.00000363232144
    flip_phase_deg: -0.013044443309642814
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7781961984581621, 0.34523416210432617]
    - [-0.7781961984581621, -0.34523416210432617]
    stable: true
    periodicity_residual: 6.603285574893496e-09
  verification: {status: verified, energy_balance_error: 1.5920604325157426e-08}
  stable: true
  collocation_multipliers:
  - [-0.7781898604531351, 0.3452307460945485]
  - [-0.7781898604531351, -0.3452307460945485]
  arclength: 13.273641418907435
  newton_iterations: 3
- parameter: 22.853807157659187
  frequency_hz: 22.8538071577
  initial_state: [-0.16460743285668564, -1.134428189699729, 0.9679191951856415, 0.0]
  metrics:
    stroke_amplitude_deg: 9.438531599232103
    mean_lift_N: 0.0033769321022530077
    mean_lift_gf: 0.34435124147930307
    mean_drag_N: 0.0015746891301046688
    lift_to_drag: 2.1445071523599992
    lift_coefficient: 1.376920654595057
    aero_power_W: 0.002980239271095507
    damping_power_W: 0.0
    input_power_W: 0.0029802393194118862
    rotation_amplitude_deg: 64.9999962231229
    alpha_midstroke_deg: 25.000003776877094
    flip_phase_deg: -0.020727914152747363
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7961024911372319, 0.31248443794140457]
    - [-0.7961024911372319, -0.31248443794140457]
    stable: true
    periodicity_residual: 1.127765500468982e-08
  verification: {status: verified, energy_balance_error: 1.6212248054953396e-08}
  stable: true
  collocation_multipliers:
  - [-0.7960959816872031, 0.3124813174386071]
  - [-0.7960959816872031, -0.3124813174386071]
  arclength: 13.473641418907434
  newton_iterations: 3
- parameter: 23.05380642902107
  frequency_hz: 23.053806429
  initial_state: [-0.16005630027834614, -1.1344240366359497, 0.9162617617296762, 0.0]
  metrics:
    stroke_amplitude_deg: 9.177096332982279
    mean_lift_N: 0.003249233541011409
    mean_lift_gf: 0.33132961215210177
    mean_drag_N: 0.001515142313062429
    lift_to_drag: 2.144507161471854
    lift_coefficient: 1.3772019632783277
    aero_power_W: 0.002813331042343178
    damping_power_W: 0.0
    input_power_W: 0.002813331088781941
    rotation_amplitude_deg: 64.99999607744948
    alpha_midstroke_deg: 25.000003922550516
    flip_phase_deg: -0.0006388301578660078
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8120454175235565, 0.27994883791177844]
    - [-0.8120454175235565, -0.27994883791177844]
    stable: true
    periodicity_residual: 9.161384268963846e-09
  verification: {status: verified, energy_balance_error: 1.6506682479166407e-08}
  stable: true
  collocation_multipliers:
  - [-0.8120395687709439, 0.2799464843769835]
  - [-0.8120395687709439, -0.2799464843769835]
  arclength: 13.673641418907433
  newton_iterations: 3
- parameter: 23.253805770960465
  frequency_hz: 23.253805771
  initial_state: [-0.15573097348807274, -1.1344195395684529, 0.8687004252001123, 0.0]
  metrics:
    stroke_amplitude_deg: 8.928675865345328
    mean_lift_N: 0.0031299101159743725
    mean_lift_gf: 0.31916200904226955
    mean_drag_N: 0.0014595008861705118
    lift_to_drag: 2.1445071706580032
    lift_coefficient: 1.3774702919896618
    aero_power_W: 0.0026602666279773412
    damping_power_W: 0.0
    input_power_W: 0.002660266672680563
    rotation_amplitude_deg: 64.99999593063781
    alpha_midstroke_deg: 25.000004069362184
    flip_phase_deg: 0.01850394014916107
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8261564590795545, 0.24769507258408616]
    - [-0.8261564590795545, -0.24769507258408616]
    stable: true
    periodicity_residual: 1.7006339774234607e-08
  verification: {status: verified, energy_balance_error: 1.6804037750151944e-08}
  stable: true
  collocation_multipliers:
  - [-0.8261513314908038, 0.2476931880275914]
  - [-0.8261513314908038, -0.2476931880275914]
  arclength: 13.873641418907432
  newton_iterations: 3
- parameter: 23.45380517482268
  frequency_hz: 23.4538051748
  initial_state: [-0.15161402590417175, -1.134414679236383, 0.8247972754132235, 0.0]
  metrics:
    stroke_amplitude_deg: 8.692260662441752
    mean_lift_N: 0.0030181624453105398
    mean_lift_gf: 0.3077669178884267
    mean_drag_N: 0.0014073920915591703
    lift_to_drag: 2.1445071799194833
    lift_coefficient: 1.3777266928535077
    aero_power_W: 0.0025195071968342492
    damping_power_W: 0.0
    input_power_W: 0.002519507239928473
    rotation_amplitude_deg: 64.99999578266603
    alpha_midstroke_deg: 25.000004217333966
    flip_phase_deg: -0.0015325637918673692
    flip_duration: .nan
    floquet_multipliers:
    - [-0.8385566871646895, 0.215779272975661]
    - [-0.8385566871646895, -0.215779272975661]
    stable: true
    periodicity_residual: 1.8919630746096198e-08
  verification: {status: verified, energy_balance_error: 1.7104227069848304e-08}
  stable: true
  collocation_multipliers:
  - [-0.8385521738392188, 0.21577787981015242]
  - [-0.8385521738392188, -0.21577787981015242]
  arclength: 14.073641418907432
  newton_iterations: 3
- parameter: 23.653804633249173
  frequency_hz: 23.6538046332
  initial_state: [-0.1476899147354724, -1.1344094357109789, 0.784173556894886, 0.0]
  metrics:
    stroke_amplitude_deg: 8.466956781042947
    mean_lift_N: 0.002913291588780717
    mean_lift_gf: 0.2970730666211925
    mean_drag_N: 0.00135849000804229
    lift_to_drag: 2.1445071892571663
    lift_coefficient: 1.3779702116002643
    aero_power_W: 0.0023897286524043253
    damping_power_W: 0.0
    input_power_W: 0.00238972869400315
    rotation_amplitude_deg: 64.999995633518
    alpha_midstroke_deg: 25.00000436648201
    flip_phase_deg: -0.020537566943194804
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8493578122265444, 0.1842489931397577]
    - [-0.8493578122265444, -0.1842489931397577]
    stable: true
    periodicity_residual: 1.456924870679837e-08
  verification: {status: verified, energy_balance_error: 1.7407341992312777e-08}
  stable: true
  collocation_multipliers:
  - [-0.8493541701145175, 0.18424803491407207]
  - [-0.8493541701145175, -0.18424803491407207]
  arclength: 14.273641418907431
  newton_iterations: 3
- parameter: 23.853804139947812
  frequency_hz: 23.8538041399
  initial_state: [-0.1439447175922109, -1.1344037883831009, 0.746500023362012, 0.0]
  metrics:
    stroke_amplitude_deg: 8.251951867945323
    mean_lift_N: 0.002814683449876368
    mean_lift_gf: 0.28701783482395804
    mean_drag_N: 0.0013125082777151115
    lift_to_drag: 2.1445071986717887
    lift_coefficient: 1.3782038549991333
    aero_power_W: 0.0022697856743323294
    damping_power_W: 0.0
    input_power_W: 0.0022697857145378055
    rotation_amplitude_deg: 64.99999548317966
    alpha_midstroke_deg: 25.00000451682034
    flip_phase_deg: 0.019473723586051192
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8586643132038239, 0.153144223737122]
    - [-0.8586643132038239, -0.153144223737122]
    stable: true
    periodicity_residual: 1.4789928274891989e-08
  verification: {status: verified, energy_balance_error: 1.7713335599770867e-08}
  stable: true
  collocation_multipliers:
  - [-0.8586614049200221, 0.153143415700622]
  - [-0.8586614049200221, -0.153143415700622]
  arclength: 14.47364141890743
  newton_iterations: 3
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610884, -1.1343993925842326, 0.7206608139010972, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129287
    mean_lift_N: 0.0027462503098209614
    mean_lift_gf: 0.2800395965820093
    mean_drag_N: 0.0012805973804359933
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.3783683070998707
    aero_power_W: 0.0021877537478277543
    damping_power_W: 0.0
    input_power_W: 0.002187753787073515
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.017617545889226562
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.864576987341614, 0.13069521144745147]
    - [-0.864576987341614, -0.13069521144745147]
    stable: true
    periodicity_residual: 1.7602079996439765e-08
  verification: {status: verified, energy_balance_error: 1.793883797755335e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751714200869, 0.13069485256923713]
  - [-0.8645751714200869, -0.13069485256923713]
  arclength: 14.619837623518707
  newton_iterations: 2
