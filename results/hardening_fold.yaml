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
    solve_time_s: 0.014275645000452641
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.32187186300143367
  continuation: {corrector: Newton (condensed collocation), time_s: 0.1660974369951873, jacobian_evaluations: 224,
    rejected_steps: 1, folds_stepped_over: 0, points: 85, continuation_time_s: 0.1661732499997015, start_time_s: 0.3465042480020202,
    start: harmonic balance, verification_time_s: 1.9471065440011444, total_time_s: 2.459784042002866}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.5722891660043388
  wall_time_s: 3.0407552489996306
  date: '2026-12-16T15:44:42Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 85
  special_points:
  - kind: fold
    parameter: 19.85060946313943
    frequency_hz: 19.8506094631
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173244572003
    mean_lift_gf: 16.53286777344116
    aero_power_W: 0.9712803249254331
    collocation_multipliers:
    - [0.9999999999995658, 0.0]
    - [0.07994308152919294, 0.0]
    floquet_multipliers:
    - [0.07994567633318417, 0.0]
    - [1.0000217094925865, 0.0]
    periodicity_residual: 5.338545431926383e-07
  - kind: fold
    parameter: 18.55222938329431
    frequency_hz: 18.5522293833
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.224481722600245
    mean_lift_gf: 2.6062523192835108
    aero_power_W: 0.06122463807867026
    collocation_multipliers:
    - [1.0000000000002347, 0.0]
    - [0.3437529695967668, 0.0]
    floquet_multipliers:
    - [0.34375564613531184, 0.0]
    - [1.0000169112922024, 0.0]
    periodicity_residual: 1.5016670286947715e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25294480997684, parameter: 16.390356700671504, frequency_hz: 16.39035670065053,
      stable: true}
    mean_lift: {value_gf: 22.56352979700279, parameter: 18.651589543428067, frequency_hz: 18.651589543459107,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.85060946313943, sweep: increasing, from_stroke_amplitude_deg: 76.24173244572003,
    to_stroke_amplitude_deg: 16.428793225947366}
  - {direction: up, parameter: 18.55222938329431, sweep: decreasing, from_stroke_amplitude_deg: 32.224481722600245,
    to_stroke_amplitude_deg: 95.22068828521752}
  hysteresis_band: [18.55222938329431, 19.85060946313943]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128409, -1.134464007689319, 74.13498930682452, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409618
    mean_lift_N: 0.08172624919103942
    mean_lift_gf: 8.333758132597719
    mean_drag_N: 0.038109575699819105
    lift_to_drag: 2.1445069300896824
    lift_coefficient: 1.3520910767991208
    aero_power_W: 0.34994512540877015
    damping_power_W: 0.0
    input_power_W: 0.34994512842979236
    rotation_amplitude_deg: 64.99999984172746
    alpha_midstroke_deg: 25.00000015827254
    flip_phase_deg: -0.016131280608487984
    flip_duration: .nan
    floquet_multipliers:
    - [-0.10161953732191598, 0.2040713775200708]
    - [-0.10161953732191598, -0.2040713775200708]
    stable: true
    periodicity_residual: 2.362225289490584e-08
  verification: {status: verified, energy_balance_error: 8.632845451301031e-09}
  stable: true
  collocation_multipliers:
  - [-0.1016145792705817, 0.20406672274862717]
  - [-0.1016145792705817, -0.20406672274862717]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957437, -1.134464007817954, 74.92831473669305, 0.0]
  metrics:
    stroke_amplitude_deg: 89.44765391804113
    mean_lift_N: 0.08276880599923045
    mean_lift_gf: 8.44006934062401
    mean_drag_N: 0.03859572792354023
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.3519591114803124
    aero_power_W: 0.35663947522107664
    damping_power_W: 0.0
    input_power_W: 0.3566394783244936
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261947
    flip_phase_deg: -0.03306879497229393
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922271606136257, 0.2043717557659837]
    - [-0.09922271606136257, -0.2043717557659837]
    stable: true
    periodicity_residual: 1.522813180871243e-08
  verification: {status: verified, energy_balance_error: 8.70183240070171e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427544334608, 0.20437328878112682]
  - [-0.09922427544334608, -0.20437328878112682]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.111917273110985
  frequency_hz: 12.1119172731
  initial_state: [1.1237966977243976, -1.1344640079792554, 75.96005751063966, 0.0]
  metrics:
    stroke_amplitude_deg: 89.71616915946501
    mean_lift_N: 0.08413262115926119
    mean_lift_gf: 8.579139783642853
    mean_drag_N: 0.03923168537697169
    lift_to_drag: 2.1445069298156016
    lift_coefficient: 1.351791641729681
    aero_power_W: 0.3654603566906754
    damping_power_W: 0.0
    input_power_W: 0.3654603599036036
    rotation_amplitude_deg: 64.99999984629378
    alpha_midstroke_deg: 25.000000153706218
    flip_phase_deg: -0.03611669416050789
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09611989426686313, 0.204735687982417]
    - [-0.09611989426686313, -0.204735687982417]
    stable: true
    periodicity_residual: 2.2056098464605578e-07
  verification: {status: verified, energy_balance_error: 8.79145470692293e-09}
  stable: true
  collocation_multipliers:
  - [-0.09612991595871963, 0.2047440991962311]
  - [-0.09612991595871963, -0.2047440991962311]
  arclength: 0.115
  newton_iterations: 2
- parameter: 12.194129090664338
  frequency_hz: 12.1941290907
  initial_state: [1.117888940550393, -1.134464008179446, 77.30185147545923, 0.0]
  metrics:
    stroke_amplitude_deg: 90.05975139039298
    mean_lift_N: 0.0859196259178189
    mean_lift_gf: 8.761363556139854
    mean_drag_N: 0.04006497938104522
    lift_to_drag: 2.144506929622122
    lift_coefficient: 1.3515803980321393
    aero_power_W: 0.3771266488745417
    damping_power_W: 0.0
    input_power_W: 0.37712665222203656
    rotation_amplitude_deg: 64.9999998495206
    alpha_midstroke_deg: 25.00000015047939
    flip_phase_deg: 0.0028053172950328934
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09210850521079017, 0.20516483967516605]
    - [-0.09210850521079017, -0.20516483967516605]
    stable: true
    periodicity_residual: 3.786273884828409e-08
  verification: {status: verified, energy_balance_error: 8.876314673484559e-09}
  stable: true
  collocation_multipliers:
  - [-0.09209341476687435, 0.20515037505721442]
  - [-0.09209341476687435, -0.20515037505721442]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 12.300974594032176
  frequency_hz: 12.300974594
  initial_state: [1.1098462019784539, -1.1344640084246953, 79.04682129868765, 0.0]
  metrics:
    stroke_amplitude_deg: 90.49729787421997
    mean_lift_N: 0.08826602901196251
    mean_lift_gf: 9.000630083867836
    mean_drag_N: 0.04115912511296303
    lift_to_drag: 2.1445069293798764
    lift_coefficient: 1.3513128070624376
    aero_power_W: 0.3926296246069584
    damping_power_W: 0.0
    input_power_W: 0.3926296281116067
    rotation_amplitude_deg: 64.99999985356055
    alpha_midstroke_deg: 25.00000014643945
    flip_phase_deg: 0.036692536695660444
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.08692910748570652, 0.20564990806872127]
    - [-0.08692910748570652, -0.20564990806872127]
    stable: true
    periodicity_residual: 4.614865271657576e-07
  verification: {status: verified, energy_balance_error: 8.926092283588012e-09}
  stable: true
  collocation_multipliers:
  - [-0.08693078936269935, 0.20565341052180874]
  - [-0.08693078936269935, -0.20565341052180874]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 12.439821777284429
  frequency_hz: 12.4398217773
  initial_state: [1.0987843920000469, -1.1344640087202926, 81.31586483860659, 0.0]
  metrics:
    stroke_amplitude_deg: 91.05065387296001
    mean_lift_N: 0.0913548022434751
    mean_lift_gf: 9.315597298106397
    mean_drag_N: 0.04259944372512145
    lift_to_drag: 2.144506929079968
    lift_coefficient: 1.3509817997103364
    aero_power_W: 0.4133530312341677
    damping_power_W: 0.0
    input_power_W: 0.4133530349508062
    rotation_amplitude_deg: 64.99999985856452
    alpha_midstroke_deg: 25.00000014143547
    flip_phase_deg: 0.03641255540847907
    flip_duration: .nan
    floquet_multipliers:
    - [-0.08025302807784224, 0.20616088250833198]
    - [-0.08025302807784224, -0.20616088250833198]
    stable: true
    periodicity_residual: 2.2970311703065495e-07
  verification: {status: verified, energy_balance_error: 8.991438752607167e-09}
  stable: true
  collocation_multipliers:
  - [-0.08024875566009639, 0.20615536283230176]
  - [-0.08024875566009639, -0.20615536283230176]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 12.620233611431086
  frequency_hz: 12.6202336114
  initial_state: [1.0833898917762448, -1.1344640090694167, 84.26532620381744, 0.0]
  metrics:
    stroke_amplitude_deg: 91.74389713661365
    mean_lift_N: 0.09543227423495475
    mean_lift_gf: 9.731383727873917
    mean_drag_N: 0.044500800140661725
    lift_to_drag: 2.1445069287137466
    lift_coefficient: 1.3505749420662014
    aero_power_W: 0.4412492684976242
    damping_power_W: 0.0
    input_power_W: 0.4412492725661485
    rotation_amplitude_deg: 64.99999986467681
    alpha_midstroke_deg: 25.00000013532321
    flip_phase_deg: -0.020347539843494265
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07166256916761596, 0.20662973309489518]
    - [-0.07166256916761596, -0.20662973309489518]
    stable: true
    periodicity_residual: 2.470523085234204e-07
  verification: {status: verified, energy_balance_error: 9.220466861239189e-09}
  stable: true
  collocation_multipliers:
  - [-0.07167134314323834, 0.20663753223215164]
  - [-0.07167134314323834, -0.20663753223215164]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 12.814475344453053
  frequency_hz: 12.8144753445
  initial_state: [1.0655398195761594, -1.1344640094065221, 87.44098401175634, 0.0]
  metrics:
    stroke_amplitude_deg: 92.45775194211895
    mean_lift_N: 0.09989931995174738
    mean_lift_gf: 10.186895622026622
    mean_drag_N: 0.04658381776772991
    lift_to_drag: 2.144506928346925
    lift_coefficient: 1.3501648086890539
    aero_power_W: 0.4725011799832037
    damping_power_W: 0.0
    input_power_W: 0.4725011843923127
    rotation_amplitude_deg: 64.99999987080261
    alpha_midstroke_deg: 25.000000129197385
    flip_phase_deg: 0.02862173546272777
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06250884790913229, 0.20689586770755825]
    - [-0.06250884790913229, -0.20689586770755825]
    stable: true
    periodicity_residual: 4.6003763744689134e-07
  verification: {status: verified, energy_balance_error: 9.33142427568791e-09}
  stable: true
  collocation_multipliers:
  - [-0.0625152901106971, 0.20690448358653446]
  - [-0.0625152901106971, -0.20690448358653446]
  arclength: 0.8378015000000001
  newton_iterations: 2
- parameter: 13.008587355378918
  frequency_hz: 13.0085873554
  initial_state: [1.0463966667671207, -1.1344640097085228, 90.61344564289469, 0.0]
  metrics:
    stroke_amplitude_deg: 93.13746479192336
    mean_lift_N: 0.10443851289598176
    mean_lift_gf: 10.649764485933703
    mean_drag_N: 0.048700478199469543
    lift_to_drag: 2.1445069280062907
    lift_coefficient: 1.3497836108075227
    aero_power_W: 0.5049812843367952
    damping_power_W: 0.0
    input_power_W: 0.5049812891104364
    rotation_amplitude_deg: 64.99999987649223
    alpha_midstroke_deg: 25.00000012350778
    flip_phase_deg: -0.002364262708507957
    flip_duration: .nan
    floquet_multipliers:
    - [-0.05344653902158046, 0.20692097783727076]
    - [-0.05344653902158046, -0.20692097783727076]
    stable: true
    periodicity_residual: 2.236380684236608e-08
  verification: {status: verified, energy_balance_error: 9.453105000079035e-09}
  stable: true
  collocation_multipliers:
  - [-0.05344294558532289, 0.20691573861885676]
  - [-0.05344294558532289, -0.20691573861885676]
  arclength: 1.0378015
  newton_iterations: 2
- parameter: 13.202564374484849
  frequency_hz: 13.2025643745
  initial_state: [1.0259768415398327, -1.134464009980041, 93.78152121452769, 0.0]
  metrics:
    stroke_amplitude_deg: 93.78304422120213
    mean_lift_N: 0.10904399604102832
    mean_lift_gf: 11.11939306909376
    mean_drag_N: 0.05084805025950842
    lift_to_drag: 2.1445069276896698
    lift_coefficient: 1.3494260511818492
    aero_power_W: 0.5386645366674261
    damping_power_W: 0.0
    input_power_W: 0.5386645418727568
    rotation_amplitude_deg: 64.99999988178139
    alpha_midstroke_deg: 25.00000011821861
    flip_phase_deg: -0.024039800915463535
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04446234496152823, 0.2067105745990382]
    - [-0.04446234496152823, -0.2067105745990382]
    stable: true
    periodicity_residual: 4.903470977959816e-08
  verification: {status: verified, energy_balance_error: 9.663399606583087e-09}
  stable: true
  collocation_multipliers:
  - [-0.04444923586505912, 0.20669291607827472]
  - [-0.04444923586505912, -0.20669291607827472]
  arclength: 1.2378015
  newton_iterations: 2
- parameter: 13.39640001931622
  frequency_hz: 13.3964000193
  initial_state: [1.0042957081622164, -1.134464010225001, 96.94446997090661, 0.0]
  metrics:
    stroke_amplitude_deg: 94.39438164541431
    mean_lift_N: 0.11370979501653893
    mean_lift_gf: 11.595172155276156
    mean_drag_N: 0.05302374805320078
    lift_to_drag: 2.144506927395051
    lift_coefficient: 1.3490931641134456
    aero_power_W: 0.5735217693173644
    damping_power_W: 0.0
    input_power_W: 0.5735217748776658
    rotation_amplitude_deg: 64.99999988670295
    alpha_midstroke_deg: 25.000000113297055
    flip_phase_deg: -0.03525069435922705
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03554367669716055, 0.20626797877509156]
    - [-0.03554367669716055, -0.20626797877509156]
    stable: true
    periodicity_residual: 2.936873919600154e-07
  verification: {status: verified, energy_balance_error: 9.695013465987701e-09}
  stable: true
  collocation_multipliers:
  - [-0.03554786073424647, 0.20627164360065856]
  - [-0.03554786073424647, -0.20627164360065856]
  arclength: 1.4378015
  newton_iterations: 2
- parameter: 13.59008811813147
  frequency_hz: 13.5900881181
  initial_state: [0.9813664127218558, -1.1344640104467287, 100.10170387542749, 0.0]
  metrics:
    stroke_amplitude_deg: 94.97140582161099
    mean_lift_N: 0.11842934069701411
    mean_lift_gf: 12.076431880103206
    mean_drag_N: 0.05522450834706863
    lift_to_drag: 2.1445069271187176
    lift_coefficient: 1.3487815103429526
    aero_power_W: 0.60951510679759
    damping_power_W: 0.0
    input_power_W: 0.6095151128320708
    rotation_amplitude_deg: 64.99999989128607
    alpha_midstroke_deg: 25.000000108713937
    flip_phase_deg: -0.03633519081362176
    flip_duration: .nan
    floquet_multipliers:
    - [-0.026675559633206884, 0.20559265049882686]
    - [-0.026675559633206884, -0.20559265049882686]
    stable: true
    periodicity_residual: 1.90333259293224e-07
  verification: {status: verified, energy_balance_error: 9.900461328844669e-09}
  stable: true
  collocation_multipliers:
  - [-0.026688442224609688, 0.20560956124615934]
  - [-0.026688442224609688, -0.20560956124615934]
  arclength: 1.6378015
  newton_iterations: 2
- parameter: 13.783621769870328
  frequency_hz: 13.7836217699
  initial_state: [0.9571996907400889, -1.1344640106480623, 103.25290329156928, 0.0]
  metrics:
    stroke_amplitude_deg: 95.51392299145182
    mean_lift_N: 0.12319563697675649
    mean_lift_gf: 12.562458839334175
    mean_drag_N: 0.057447068803298265
    lift_to_drag: 2.14450692686488
    lift_coefficient: 1.3484903345517707
    aero_power_W: 0.6465996774712123
    damping_power_W: 0.0
    input_power_W: 0.6465996839300707
    rotation_amplitude_deg: 64.9999998955571
    alpha_midstroke_deg: 25.0000001044429
    flip_phase_deg: -0.027810837804834506
    flip_duration: .nan
    floquet_multipliers:
    - [-0.017846032174428705, 0.20468438391849944]
    - [-0.017846032174428705, -0.20468438391849944]
    stable: true
    periodicity_residual: 5.454467936081027e-07
  verification: {status: verified, energy_balance_error: 9.988960107156325e-09}
  stable: true
  collocation_multipliers:
  - [-0.017848240232247004, 0.20468961204716]
  - [-0.017848240232247004, -0.20468961204716]
  arclength: 1.8378014999999999
  newton_iterations: 2
- parameter: 13.976993000029559
  frequency_hz: 13.976993
  initial_state: [0.9318047031531437, -1.134464010831439, 106.39808164182278, 0.0]
  metrics:
    stroke_amplitude_deg: 96.02182220720589
    mean_lift_N: 0.1280015174574213
    mean_lift_gf: 13.052522263710982
    mean_drag_N: 0.05968808767560993
    lift_to_drag: 2.1445069266262653
    lift_coefficient: 1.348218578460107
    aero_power_W: 0.6847252511766861
    damping_power_W: 0.0
    input_power_W: 0.6847252580734874
    rotation_amplitude_deg: 64.99999989954019
    alpha_midstroke_deg: 25.000000100459815
    flip_phase_deg: -0.006759249530705873
    flip_duration: .nan
    floquet_multipliers:
    - [-0.009040804367461162, 0.20353837734398453]
    - [-0.009040804367461162, -0.20353837734398453]
    stable: true
    periodicity_residual: 3.304712262032383e-08
  verification: {status: verified, energy_balance_error: 1.0072362834435276e-08}
  stable: true
  collocation_multipliers:
  - [-0.009038018313446004, 0.20353254093558518]
  - [-0.009038018313446004, -0.20353254093558518]
  arclength: 2.0378015
  newton_iterations: 2
- parameter: 14.17019435477393
  frequency_hz: 14.1701943548
  initial_state: [0.9051871718504912, -1.1344640109989357, 109.5371394002539, 0.0]
  metrics:
    stroke_amplitude_deg: 96.49483988550388
    mean_lift_N: 0.1328387936071495
    mean_lift_gf: 13.545787155363913
    mean_drag_N: 0.06194374658883863
    lift_to_drag: 2.1445069264035306
    lift_coefficient: 1.34796215865336
    aero_power_W: 0.7238285386500807
    damping_power_W: 0.0
    input_power_W: 0.7238285460716616
    rotation_amplitude_deg: 64.99999990325648
    alpha_midstroke_deg: 25.000000096743513
    flip_phase_deg: 0.026509295162444532
    flip_duration: .nan
    floquet_multipliers:
    - [-0.00024616880724905726, 0.20214844487468606]
    - [-0.00024616880724905726, -0.20214844487468606]
    stable: true
    periodicity_residual: 1.1725277029560562e-07
  verification: {status: verified, energy_balance_error: 1.025323047241638e-08}
  stable: true
  collocation_multipliers:
  - [-0.00023510198715833222, 0.2021283903284003]
  - [-0.00023510198715833222, -0.2021283903284003]
  arclength: 2.2378015
  newton_iterations: 2
- parameter: 14.36321668077068
  frequency_hz: 14.3632166808
  initial_state: [0.8773507326077197, -1.134464011152353, 112.6703042257831, 0.0]
  metrics:
    stroke_amplitude_deg: 96.93261320274175
    mean_lift_N: 0.13769913537731587
    mean_lift_gf: 14.04140408572916
    mean_drag_N: 0.06421016117751784
    lift_to_drag: 2.1445069261954917
    lift_coefficient: 1.3477226213020104
    aero_power_W: 0.7638410179449817
    damping_power_W: 0.0
    input_power_W: 0.763841025774411
    rotation_amplitude_deg: 64.9999999067255
    alpha_midstroke_deg: 25.000000093274497
    flip_phase_deg: -0.016865117352017202
    flip_duration: .nan
    floquet_multipliers:
    - [0.008552681093012552, 0.2005054643484628]
    - [0.008552681093012552, -0.2005054643484628]
    stable: true
    periodicity_residual: 3.533870398773996e-07
  verification: {status: verified, energy_balance_error: 1.0250076996258299e-08}
  stable: true
  collocation_multipliers:
  - [0.008551556317400184, 0.2005043214620637]
  - [0.008551556317400184, -0.2005043214620637]
  arclength: 2.4378015000000004
  newton_iterations: 2
- parameter: 14.55605085027303
  frequency_hz: 14.5560508503
  initial_state: [0.848296436165106, -1.1344640112932376, 115.79770094903388, 0.0]
  metrics:
    stroke_amplitude_deg: 97.33482015971482
    mean_lift_N: 0.14257338630648278
    mean_lift_gf: 14.538439355588583
    mean_drag_N: 0.06648306171355763
    lift_to_drag: 2.1445069260010983
    lift_coefficient: 1.3474958806149764
    aero_power_W: 0.8046818536093476
    damping_power_W: 0.0
    input_power_W: 0.804681862012609
    rotation_amplitude_deg: 64.99999990996467
    alpha_midstroke_deg: 25.00000009003533
    flip_phase_deg: 0.031648067074349286
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.017369774519700343, 0.19859680511288483]
    - [0.017369774519700343, -0.19859680511288483]
    stable: true
    periodicity_residual: 3.5701752140853935e-07
  verification: {status: verified, energy_balance_error: 1.044296114619117e-08}
  stable: true
  collocation_multipliers:
  - [0.017365716028276572, 0.1986019110777674]
  - [0.017365716028276572, -0.1986019110777674]
  arclength: 2.6378015000000006
  newton_iterations: 2
- parameter: 14.748686450034812
  frequency_hz: 14.74868645
  initial_state: [0.8180221044883612, -1.1344640114229314, 118.91950768623059, 0.0]
  metrics:
    stroke_amplitude_deg: 97.70090654314434
    mean_lift_N: 0.14745179161205654
    mean_lift_gf: 15.035898253945694
    mean_drag_N: 0.06875789946713132
    lift_to_drag: 2.144506925819391
    lift_coefficient: 1.3472827596320962
    aero_power_W: 0.8462605549863031
    damping_power_W: 0.0
    input_power_W: 0.8462605638414198
    rotation_amplitude_deg: 64.99999991298978
    alpha_midstroke_deg: 25.00000008701023
    flip_phase_deg: 0.027954281909354322
    flip_duration: .nan
    floquet_multipliers:
    - [0.02622079603947923, 0.19640692199858129]
    - [0.02622079603947923, -0.19640692199858129]
    stable: true
    periodicity_residual: 3.601468602759231e-07
  verification: {status: verified, energy_balance_error: 1.0463818141015384e-08}
  stable: true
  collocation_multipliers:
  - [0.026208344525190448, 0.19643619907158805]
  - [0.026208344525190448, -0.19643619907158805]
  arclength: 2.8378015000000008
  newton_iterations: 2
- parameter: 14.941111558139461
  frequency_hz: 14.9411115581
  initial_state: [0.7865231403764591, -1.1344640115426041, 122.0360032788128, 0.0]
  metrics:
    stroke_amplitude_deg: 98.03046191865916
    mean_lift_N: 0.15232426561168727
    mean_lift_gf: 15.53275232741938
    mean_drag_N: 0.07102997140731951
    lift_to_drag: 2.1445069256495652
    lift_coefficient: 1.347081119614664
    aero_power_W: 0.8884785891126914
    damping_power_W: 0.0
    input_power_W: 0.8884785985027547
    rotation_amplitude_deg: 64.99999991581528
    alpha_midstroke_deg: 25.000000084184723
    flip_phase_deg: 0.028566824658316566
    flip_duration: .nan
    floquet_multipliers:
    - [0.035121257349265064, 0.19391571377964995]
    - [0.035121257349265064, -0.19391571377964995]
    stable: true
    periodicity_residual: 1.658709152090262e-08
  verification: {status: verified, energy_balance_error: 1.0568699458053695e-08}
  stable: true
  collocation_multipliers:
  - [0.035119967030254974, 0.19391724258444507]
  - [0.035119967030254974, -0.19391724258444507]
  arclength: 3.037801500000001
  newton_iterations: 2
- parameter: 15.133314062304548
  frequency_hz: 15.1333140623
  initial_state: [0.7537912921449054, -1.1344640116532623, 125.14706417824699, 0.0]
  metrics:
    stroke_amplitude_deg: 98.32276216333537
    mean_lift_N: 0.15717941999908616
    mean_lift_gf: 16.027840291953538
    mean_drag_N: 0.07329396707968837
    lift_to_drag: 2.1445069254907967
    lift_coefficient: 1.3468896685142577
    aero_power_W: 0.9312202837111863
    damping_power_W: 0.0
    input_power_W: 0.9312202936517087
    rotation_amplitude_deg: 64.99999991845371
    alpha_midstroke_deg: 25.00000008154629
    flip_phase_deg: -0.024929459319522035
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.044088162331659964, 0.19109858796768991]
    - [0.044088162331659964, -0.19109858796768991]
    stable: true
    periodicity_residual: 5.919534172113209e-07
  verification: {status: verified, energy_balance_error: 1.0674726993153536e-08}
  stable: true
  collocation_multipliers:
  - [0.044094024021257824, 0.191084563357275]
  - [0.044094024021257824, -0.191084563357275]
  arclength: 3.237801500000001
  newton_iterations: 2
- parameter: 15.325279180991503
  frequency_hz: 15.325279181
  initial_state: [0.7198150456532489, -1.1344640117557934, 128.2526929216187, 0.0]
  metrics:
    stroke_amplitude_deg: 98.57711797902584
    mean_lift_N: 0.162005653545411
    mean_lift_gf: 16.51997915143408
    mean_drag_N: 0.07554447674238422
    lift_to_drag: 2.144506925342402
    lift_coefficient: 1.3467088627364014
    aero_power_W: 0.9743630892426889
    damping_power_W: 0.0
    input_power_W: 0.9743630996486162
    rotation_amplitude_deg: 64.99999992091689
    alpha_midstroke_deg: 25.0000000790831
    flip_phase_deg: -0.008907747353943705
    flip_duration: .nan
    floquet_multipliers:
    - [0.05313856469840836, 0.18792521325471223]
    - [0.05313856469840836, -0.18792521325471223]
    stable: true
    periodicity_residual: 1.4722647454981964e-07
  verification: {status: verified, energy_balance_error: 1.0679722318897639e-08}
  stable: true
  collocation_multipliers:
  - [0.05314102743469812, 0.1879142614997029]
  - [0.05314102743469812, -0.1879142614997029]
  arclength: 3.4378015000000013
  newton_iterations: 2
- parameter: 15.516991940335755
  frequency_hz: 15.5169919403
  initial_state: [0.684579785750348, -1.1344640118509597, 131.35228098316958, 0.0]
  metrics:
    stroke_amplitude_deg: 98.79271269410091
    mean_lift_N: 0.16678990535642566
    mean_lift_gf: 17.007837065300144
    mean_drag_N: 0.07777541000040222
    lift_to_drag: 2.144506925203777
    lift_coefficient: 1.3465343695074805
    aero_power_W: 1.0177645947442433
    damping_power_W: 0.0
    input_power_W: 1.0177646057781495
    rotation_amplitude_deg: 64.99999992321497
    alpha_midstroke_deg: 25.000000076785025
    flip_phase_deg: -0.012920397977355474
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.06229155754409495, 0.18435804158934624]
    - [0.06229155754409495, -0.18435804158934624]
    stable: true
    periodicity_residual: 4.495803106216948e-08
  verification: {status: verified, energy_balance_error: 1.084131455396953e-08}
  stable: true
  collocation_multipliers:
  - [0.062297360157435394, 0.1843352793062769]
  - [0.062297360157435394, -0.1843352793062769]
  arclength: 3.6378015000000015
  newton_iterations: 2
- parameter: 15.708434175817452
  frequency_hz: 15.7084341758
  initial_state: [0.648066430772579, -1.1344640119394338, 134.44511691950083, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96850015363205
    mean_lift_N: 0.1715185647112031
    mean_lift_gf: 17.490026126271776
    mean_drag_N: 0.07998042007034124
    lift_to_drag: 2.1445069250743596
    lift_coefficient: 1.3463684763038075
    aero_power_W: 1.0612723172342229
    damping_power_W: 0.0
    input_power_W: 1.0612723286900017
    rotation_amplitude_deg: 64.99999992535729
    alpha_midstroke_deg: 25.000000074642717
    flip_phase_deg: 0.029973205678423962
    flip_duration: .nan
    floquet_multipliers:
    - [0.07156692532974487, 0.18035057242765545]
    - [0.07156692532974487, -0.18035057242765545]
    stable: true
    periodicity_residual: 4.306075043023961e-07
  verification: {status: verified, energy_balance_error: 1.0794381856900598e-08}
  stable: true
  collocation_multipliers:
  - [0.07156593567646363, 0.1803473918366203]
  - [0.07156593567646363, -0.1803473918366203]
  arclength: 3.8378015000000016
  newton_iterations: 2
- parameter: 15.89958648619508
  frequency_hz: 15.8995864862
  initial_state: [0.6102528132152623, -1.1344640120217968, 137.52981792263265, 0.0]
  metrics:
    stroke_amplitude_deg: 99.10340816390928
    mean_lift_N: 0.17617668660898786
    mean_lift_gf: 17.965022368391637
    mean_drag_N: 0.08215253798389777
    lift_to_drag: 2.1445069249536663
    lift_coefficient: 1.3462080089584705
    aero_power_W: 1.104714329861974
    damping_power_W: 0.0
    input_power_W: 1.1047143419732472
    rotation_amplitude_deg: 64.9999999273519
    alpha_midstroke_deg: 25.000000072648103
    flip_phase_deg: 0.036556598934532156
    flip_duration: .nan
    floquet_multipliers:
    - [0.08098623338859266, 0.175845046926257]
    - [0.08098623338859266, -0.175845046926257]
    stable: true
    periodicity_residual: 4.1839859899085187e-07
  verification: {status: verified, energy_balance_error: 1.0963262499098985e-08}
  stable: true
  collocation_multipliers:
  - [0.08098613640276829, 0.17583723391175493]
  - [0.08098613640276829, -0.17583723391175493]
  arclength: 4.037801500000001
  newton_iterations: 2
- parameter: 16.09042615028643
  frequency_hz: 16.0904261503
  initial_state: [0.5711115369546963, -1.1344640120985563, 140.60446905922097, 0.0]
  metrics:
    stroke_amplitude_deg: 99.1960765731322
    mean_lift_N: 0.18074816873415922
    mean_lift_gf: 18.431183812429243
    mean_drag_N: 0.08428425510798396
    lift_to_drag: 2.1445069248412634
    lift_coefficient: 1.3460537239408568
    aero_power_W: 1.1479023314160748
    damping_power_W: 0.0
    input_power_W: 1.147902343941424
    rotation_amplitude_deg: 64.99999992920607
    alpha_midstroke_deg: 25.000000070793927
    flip_phase_deg: -0.021726030140009085
    flip_duration: .nan
    floquet_multipliers:
    - [0.09057319548052029, 0.17076829999336365]
    - [0.09057319548052029, -0.17076829999336365]
    stable: true
    periodicity_residual: 3.2408422213115706e-07
  verification: {status: verified, energy_balance_error: 1.0911511130168771e-08}
  stable: true
  collocation_multipliers:
  - [0.09056791845904344, 0.17078954893567677]
  - [0.09056791845904344, -0.17078954893567677]
  arclength: 4.2378015000000016
  newton_iterations: 2
- parameter: 16.280927569577408
  frequency_hz: 16.2809275696
  initial_state: [0.5306112385435606, -1.1344640121701526, 143.66638644148898, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24510957101873
    mean_lift_N: 0.1852156451694061
    mean_lift_gf: 18.886739627641052
    mean_drag_N: 0.08636747358236743
    lift_to_drag: 2.14450692473676
    lift_coefficient: 1.3459028736108112
    aero_power_W: 1.1906289553492841
    damping_power_W: 0.0
    input_power_W: 1.1906289685075708
    rotation_amplitude_deg: 64.99999993092602
    alpha_midstroke_deg: 25.000000069073973
    flip_phase_deg: 0.03483230067966047
    flip_duration: .nan
    floquet_multipliers:
    - [0.10035317895011803, 0.1650270097290139]
    - [0.10035317895011803, -0.1650270097290139]
    stable: true
    periodicity_residual: 4.0275558647117e-07
  verification: {status: verified, energy_balance_error: 1.10515425296281e-08}
  stable: true
  collocation_multipliers:
  - [0.10034877270652207, 0.16504478841545592]
  - [0.10034877270652207, -0.16504478841545592]
  arclength: 4.437801500000002
  newton_iterations: 2
- parameter: 16.47106150713684
  frequency_hz: 16.4710615071
  initial_state: [0.4887150440644759, -1.134464012236963, 146.71179920070367, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24867407056084
    mean_lift_N: 0.18955989518002744
    mean_lift_gf: 19.32972984454706
    mean_drag_N: 0.08839323063157442
    lift_to_drag: 2.144506924632257
    lift_coefficient: 1.3457563143838562
    aero_power_W: 1.2326628338734522
    damping_power_W: 0.0
    input_power_W: 1.2326628474595238
    rotation_amplitude_deg: 64.99999993251691
    alpha_midstroke_deg: 25.000000067483086
    flip_phase_deg: 0.030144324035529347
    flip_duration: .nan
    floquet_multipliers:
    - [0.1103545590181802, 0.15849949863356871]
    - [0.1103545590181802, -0.15849949863356871]
    stable: true
    periodicity_residual: 1.9630575625671644e-07
  verification: {status: verified, energy_balance_error: 1.1021725550558058e-08}
  stable: true
  collocation_multipliers:
  - [0.11034906145988743, 0.15854842334917169]
  - [0.11034906145988743, -0.15854842334917169]
  arclength: 4.637801500000002
  newton_iterations: 2
- parameter: 16.660793608219496
  frequency_hz: 16.6607936082
  initial_state: [0.4453803615138864, -1.1344640122993137, 149.73593291485386, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20488798284941
    mean_lift_N: 0.19376031994154727
    mean_lift_gf: 19.758053967618633
    mean_drag_N: 0.0903519208650601
    lift_to_drag: 2.144506924550357
    lift_coefficient: 1.3456121599699893
    aero_power_W: 1.2737524685776407
    damping_power_W: 0.0
    input_power_W: 1.2737524827447726
    rotation_amplitude_deg: 64.99999993398328
    alpha_midstroke_deg: 25.00000006601672
    flip_phase_deg: -0.03335314364372121
    flip_duration: .nan
    floquet_multipliers:
    - [0.12060877006006673, 0.15102296000300605]
    - [0.12060877006006673, -0.15102296000300605]
    stable: true
    periodicity_residual: 1.9658229722917347e-07
  verification: {status: verified, energy_balance_error: 1.112235862458762e-08}
  stable: true
  collocation_multipliers:
  - [0.12060596219842704, 0.15104150503281408]
  - [0.12060596219842704, -0.15104150503281408]
  arclength: 4.837801500000002
  newton_iterations: 2
- parameter: 16.850084956619273
  frequency_hz: 16.8500849566
  initial_state: [0.4005589892762936, -1.1344640123574732, 152.73220978160384, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11132927223457
    mean_lift_N: 0.1977936620271779
    mean_lift_gf: 20.16934039933901
    mean_drag_N: 0.09223269916754866
    lift_to_drag: 2.1445069244679553
    lift_coefficient: 1.3454704092598222
    aero_power_W: 1.3136134575877905
    damping_power_W: 0.0
    input_power_W: 1.3136134721794588
    rotation_amplitude_deg: 64.99999993532816
    alpha_midstroke_deg: 25.00000006467183
    flip_phase_deg: 0.025638868244154376
    flip_duration: .nan
    floquet_multipliers:
    - [0.1311514423976759, 0.14237166091422196]
    - [0.1311514423976759, -0.14237166091422196]
    stable: true
    periodicity_residual: 5.034568466380468e-07
  verification: {status: verified, energy_balance_error: 1.110803796330307e-08}
  stable: true
  collocation_multipliers:
  - [0.13115036040387587, 0.14240940985212383]
  - [0.13115036040387587, -0.14240940985212383]
  arclength: 5.037801500000002
  newton_iterations: 2
- parameter: 17.0388885631663
  frequency_hz: 17.0388885632
  initial_state: [0.35419465953749946, -1.1344640124116692, 155.6925373457342, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96542102308652
    mean_lift_N: 0.20163484059041542
    mean_lift_gf: 20.561031605126665
    mean_drag_N: 0.09402387014792683
    lift_to_drag: 2.144506924392554
    lift_coefficient: 1.3453295113281734
    aero_power_W: 1.3519370561547892
    damping_power_W: 0.0
    input_power_W: 1.351937071279991
    rotation_amplitude_deg: 64.99999993655415
    alpha_midstroke_deg: 25.000000063445853
    flip_phase_deg: 0.032031319214221546
    flip_duration: .nan
    floquet_multipliers:
    - [0.14202254766306294, 0.1322179282690389]
    - [0.14202254766306294, -0.1322179282690389]
    stable: true
    periodicity_residual: 1.7803811627200768e-07
  verification: {status: verified, energy_balance_error: 1.1187800141767009e-08}
  stable: true
  collocation_multipliers:
  - [0.14202074894636316, 0.1322366251136875]
  - [0.14202074894636316, -0.1322366251136875]
  arclength: 5.237801500000002
  newton_iterations: 2
- parameter: 17.22715045197956
  frequency_hz: 17.227150452
  initial_state: [0.3062247523165872, -1.1344640124620733, 158.6060984774302, 0.0]
  metrics:
    stroke_amplitude_deg: 98.76387266649127
    mean_lift_N: 0.2052551937183739
    mean_lift_gf: 20.930204883255126
    mean_drag_N: 0.0957120685367222
    lift_to_drag: 2.1445069243239985
    lift_coefficient: 1.3451899418479405
    aero_power_W: 1.3883718131590246
    damping_power_W: 0.0
    input_power_W: 1.3883718286550677
    rotation_amplitude_deg: 64.99999993766211
    alpha_midstroke_deg: 25.00000006233789
    flip_phase_deg: -0.010719454339582555
    flip_duration: .nan
    floquet_multipliers:
    - [0.15326799206289654, 0.12005491456219058]
    - [0.15326799206289654, -0.12005491456219058]
    stable: true
    periodicity_residual: 3.6988895716599115e-07
  verification: {status: verified, energy_balance_error: 1.1161306211722517e-08}
  stable: true
  collocation_multipliers:
  - [0.15326934698953096, 0.12010679204757854]
  - [0.15326934698953096, -0.12010679204757854]
  arclength: 5.437801500000003
  newton_iterations: 2
- parameter: 17.414804451077185
  frequency_hz: 17.4148044511
  initial_state: [0.25657596499999874, -1.1344640125088166, 161.4595570069535, 0.0]
  metrics:
    stroke_amplitude_deg: 98.50310301698195
    mean_lift_N: 0.2086232558545308
    mean_lift_gf: 21.273651639910753
    mean_drag_N: 0.09728262170396039
    lift_to_drag: 2.1445069242622776
    lift_coefficient: 1.3450494840395217
    aero_power_W: 1.4225323138307682
    damping_power_W: 0.0
    input_power_W: 1.4225323298361754
    rotation_amplitude_deg: 64.99999993865221
    alpha_midstroke_deg: 25.000000061347794
    flip_phase_deg: -0.008399217460024254
    flip_duration: .nan
    floquet_multipliers:
    - [0.16494081762363466, 0.1050131051968451]
    - [0.16494081762363466, -0.1050131051968451]
    stable: true
    periodicity_residual: 4.1584054762434944e-07
  verification: {status: verified, energy_balance_error: 1.125134865907806e-08}
  stable: true
  collocation_multipliers:
  - [0.16493993211091645, 0.1050461198449884]
  - [0.16493993211091645, -0.1050461198449884]
  arclength: 5.637801500000003
  newton_iterations: 2
- parameter: 17.60177216004756
  frequency_hz: 17.60177216
  initial_state: [0.20516629205442632, -1.134464012551972, 164.23552204343162, 0.0]
  metrics:
    stroke_amplitude_deg: 98.17860986275096
    mean_lift_N: 0.21170272503195037
    mean_lift_gf: 21.587670104668806
    mean_drag_N: 0.098718601764434
    lift_to_drag: 2.144506924207894
    lift_coefficient: 1.3449076755790357
    aero_power_W: 1.4539781073245093
    damping_power_W: 0.0
    input_power_W: 1.4539781235842029
    rotation_amplitude_deg: 64.99999993952268
    alpha_midstroke_deg: 25.000000060477316
    flip_phase_deg: 0.02844381989996214
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.17710282898035162, 0.08532965525314849]
    - [0.17710282898035162, -0.08532965525314849]
    stable: true
    periodicity_residual: 3.580174085220817e-07
  verification: {status: verified, energy_balance_error: 1.1182901123336174e-08}
  stable: true
  collocation_multipliers:
  - [0.17710315667205495, 0.08537118008054038]
  - [0.17710315667205495, -0.08537118008054038]
  arclength: 5.837801500000003
  newton_iterations: 2
- parameter: 17.78795665719975
  frequency_hz: 17.7879566572
  initial_state: [0.15190072556774326, -1.1344640125915615, 166.91218004995324, 0.0]
  metrics:
    stroke_amplitude_deg: 97.78511725654052
    mean_lift_N: 0.21445260636908117
    mean_lift_gf: 21.868079962992578
    mean_drag_N: 0.10000089249095552
    lift_to_drag: 2.1445069241604733
    lift_coefficient: 1.3447645537545883
    aero_power_W: 1.482215914264758
    damping_power_W: 0.0
    input_power_W: 1.4822159310199832
    rotation_amplitude_deg: 64.99999994027026
    alpha_midstroke_deg: 25.000000059729746
    flip_phase_deg: -0.026971877493185633
    flip_duration: .nan
    floquet_multipliers:
    - [0.18982716871302752, 0.05585210074141464]
    - [0.18982716871302752, -0.05585210074141464]
    stable: true
    periodicity_residual: 5.496697979342497e-07
  verification: {status: verified, energy_balance_error: 1.1304172932311296e-08}
  stable: true
  collocation_multipliers:
  - [0.18982167307047848, 0.05583887530544717]
  - [0.18982167307047848, -0.05583887530544717]
  arclength: 6.037801500000003
  newton_iterations: 2
- parameter: 17.973237907545172
  frequency_hz: 17.9732379075
  initial_state: [0.09667007541826292, -1.1344640126275367, 169.4615166566341, 0.0]
  metrics:
    stroke_amplitude_deg: 97.3161818663948
    mean_lift_N: 0.2168250979388215
    mean_lift_gf: 22.110006774874343
    mean_drag_N: 0.1011072034788336
    lift_to_drag: 2.144506924120525
    lift_coefficient: 1.3446193405010884
    aero_power_W: 1.5066794722614396
    damping_power_W: 0.0
    input_power_W: 1.5066794891378703
    rotation_amplitude_deg: 64.99999994088942
    alpha_midstroke_deg: 25.00000005911058
    flip_phase_deg: -0.03426731478164708
    flip_duration: .nan
    floquet_multipliers:
    - [0.24224043397736855, 0.0]
    - [0.16416311417178223, 0.0]
    stable: true
    periodicity_residual: 5.469343710177033e-07
  verification: {status: verified, energy_balance_error: 1.1201075490197615e-08}
  stable: true
  collocation_multipliers:
  - [0.2422432320640939, 0.0]
  - [0.16414841500716634, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 2
- parameter: 18.157465053183056
  frequency_hz: 18.1574650532
  initial_state: [0.03934927883918756, -1.1344640126597685, 171.84763541392027, 0.0]
  metrics:
    stroke_amplitude_deg: 96.76396564093906
    mean_lift_N: 0.21876433232584577
    mean_lift_gf: 22.307753649395643
    mean_drag_N: 0.10201148332446056
    lift_to_drag: 2.1445069240885153
    lift_coefficient: 1.344470679420146
    aero_power_W: 1.5267168496838377
    damping_power_W: 0.0
    input_power_W: 1.5267168669439952
    rotation_amplitude_deg: 64.9999999413718
    alpha_midstroke_deg: 25.000000058628206
    flip_phase_deg: 0.030312522016053653
    flip_duration: .nan
    floquet_multipliers:
    - [0.2993841484788963, 0.0]
    - [0.1352820668405682, 0.0]
    stable: true
    periodicity_residual: 6.114788644602451e-07
  verification: {status: verified, energy_balance_error: 1.130540829093311e-08}
  stable: true
  collocation_multipliers:
  - [0.29940044140465316, 0.0]
  - [0.13524857998754825, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 2
- parameter: 18.34044184559237
  frequency_hz: 18.3404418456
  initial_state: [-0.020210707824906488, -1.1344640126880228, 174.02435626331626, 0.0]
  metrics:
    stroke_amplitude_deg: 96.11864658230338
    mean_lift_N: 0.22020386728536046
    mean_lift_gf: 22.45454536313221
    mean_drag_N: 0.10268274950026414
    lift_to_drag: 2.1445069240651176
    lift_coefficient: 1.3443199096745089
    aero_power_W: 1.541569479466831
    damping_power_W: 0.0
    input_power_W: 1.5415694968168066
    rotation_amplitude_deg: 64.99999994170543
    alpha_midstroke_deg: 25.000000058294578
    flip_phase_deg: -0.0009226215895738756
    flip_duration: .nan
    floquet_multipliers:
    - [0.34465151816157774, 0.0]
    - [0.12005367778560327, 0.0]
    stable: true
    periodicity_residual: 2.0374268822335174e-08
  verification: {status: verified, energy_balance_error: 1.1254747510347538e-08}
  stable: true
  collocation_multipliers:
  - [0.3446405820411793, 0.0]
  - [0.12005757003490633, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 2
- parameter: 18.52191291011965
  frequency_hz: 18.5219129101
  initial_state: [-0.082180388947383, -1.1344640127119145, 175.93097717027777, 0.0]
  metrics:
    stroke_amplitude_deg: 95.3679054395366
    mean_lift_N: 0.2210628065629508
    mean_lift_gf: 22.54213279386445
    mean_drag_N: 0.10308327946329485
    lift_to_drag: 2.1445069240512984
    lift_coefficient: 1.3441634629681942
    aero_power_W: 1.550333579945298
    damping_power_W: 0.0
    input_power_W: 1.5503335973137922
    rotation_amplitude_deg: 64.99999994187307
    alpha_midstroke_deg: 25.000000058126925
    flip_phase_deg: -0.02514964968901921
    flip_duration: .nan
    floquet_multipliers:
    - [0.38733856111342485, 0.0]
    - [0.10951379755428294, 0.0]
    stable: true
    periodicity_residual: 2.179211741339469e-07
  verification: {status: verified, energy_balance_error: 1.1203068957878347e-08}
  stable: true
  collocation_multipliers:
  - [0.38732269098767874, 0.0]
  - [0.1095440693306509, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 2
- parameter: 18.70153191576046
  frequency_hz: 18.7015319158
  initial_state: [-0.14676301624160162, -1.1344640127308478, 177.48723252259495, 0.0]
  metrics:
    stroke_amplitude_deg: 94.49567338299263
    mean_lift_N: 0.22124110789946985
    mean_lift_gf: 22.56031447022886
    mean_drag_N: 0.1031664227419727
    lift_to_drag: 2.144506924048449
    lift_coefficient: 1.3440028259425407
    aero_power_W: 1.5519204717471569
    damping_power_W: 0.0
    input_power_W: 1.5519204892499283
    rotation_amplitude_deg: 64.99999994185033
    alpha_midstroke_deg: 25.00000005814967
    flip_phase_deg: -0.024661222798129195
    flip_duration: .nan
    floquet_multipliers:
    - [0.429990439662122, 0.0]
    - [0.10154377021236248, 0.0]
    stable: true
    periodicity_residual: 9.393277116122126e-08
  verification: {status: verified, energy_balance_error: 1.1278136718758282e-08}
  stable: true
  collocation_multipliers:
  - [0.429971914329236, 0.0]
  - [0.10152694455569064, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 2
- parameter: 18.8788145023809
  frequency_hz: 18.8788145024
  initial_state: [-0.21420288445830332, -1.1344640127439027, 178.58467580433864, 0.0]
  metrics:
    stroke_amplitude_deg: 93.48072104033052
    mean_lift_N: 0.22061131607444176
    mean_lift_gf: 22.49609357675065
    mean_drag_N: 0.10287274599091871
    lift_to_drag: 2.1445069240585513
    lift_coefficient: 1.3438376703046713
    aero_power_W: 1.5449837619245677
    damping_power_W: 0.0
    input_power_W: 1.5449837791902534
    rotation_amplitude_deg: 64.99999994160187
    alpha_midstroke_deg: 25.000000058398122
    flip_phase_deg: 0.023189683656170745
    flip_duration: .nan
    floquet_multipliers:
    - [0.4740595547287322, 0.0]
    - [0.09525447249512159, 0.0]
    stable: true
    periodicity_residual: 4.613397792683285e-08
  verification: {status: verified, energy_balance_error: 1.1175318474239296e-08}
  stable: true
  collocation_multipliers:
  - [0.4740427663258871, 0.0]
  - [0.09525941652125935, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 2
- parameter: 19.053058114184882
  frequency_hz: 19.0530581142
  initial_state: [-0.28479216129978235, -1.1344640127496366, 179.073193874258, 0.0]
  metrics:
    stroke_amplitude_deg: 92.29409190324701
    mean_lift_N: 0.2190063092719865
    mean_lift_gf: 22.3324284309103
    mean_drag_N: 0.10212431902754292
    lift_to_drag: 2.144506924084561
    lift_coefficient: 1.3436681140266111
    aero_power_W: 1.5278121619251854
    damping_power_W: 0.0
    input_power_W: 1.527812178729643
    rotation_amplitude_deg: 64.99999994107566
    alpha_midstroke_deg: 25.00000005892434
    flip_phase_deg: -0.030098390122286635
    flip_duration: .nan
    floquet_multipliers:
    - [0.5207706771385884, 0.0]
    - [0.09018789083732662, 0.0]
    stable: true
    periodicity_residual: 5.832418878934989e-07
  verification: {status: verified, energy_balance_error: 1.099903367519113e-08}
  stable: true
  collocation_multipliers:
  - [0.5207372801476821, 0.0]
  - [0.09018502597895406, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 2
- parameter: 19.22319202120473
  frequency_hz: 19.2231920212
  initial_state: [-0.3588811294591001, -1.1344640127457108, 178.73828783699216, 0.0]
  metrics:
    stroke_amplitude_deg: 90.89477222073204
    mean_lift_N: 0.21619816201660527
    mean_lift_gf: 22.04607710243613
    mean_drag_N: 0.10081485845716691
    lift_to_drag: 2.1445069241302472
    lift_coefficient: 1.3434940552336465
    aero_power_W: 1.4981513454328783
    damping_power_W: 0.0
    input_power_W: 1.4981513615181679
    rotation_amplitude_deg: 64.99999994019186
    alpha_midstroke_deg: 25.00000005980814
    flip_phase_deg: 0.037048385699407625
    flip_duration: .nan
    floquet_multipliers:
    - [0.5714631135027485, 0.0]
    - [0.08608830468217762, 0.0]
    stable: true
    periodicity_residual: 2.4845366190127415e-07
  verification: {status: verified, energy_balance_error: 1.0736758619954033e-08}
  stable: true
  collocation_multipliers:
  - [0.5714674583406076, 0.0]
  - [0.08611386462452336, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 2
- parameter: 19.387473502525303
  frequency_hz: 19.3874735025
  initial_state: [-0.4368850771974877, -1.1344640127281282, 177.2611618475181, 0.0]
  metrics:
    stroke_amplitude_deg: 89.22197365737641
    mean_lift_N: 0.21186170555854114
    mean_lift_gf: 21.603881606720044
    mean_drag_N: 0.0987927356014807
    lift_to_drag: 2.144506924205121
    lift_coefficient: 1.3433183549952497
    aero_power_W: 1.452905435924163
    damping_power_W: 0.0
    input_power_W: 1.4529054521954405
    rotation_amplitude_deg: 64.99999993882237
    alpha_midstroke_deg: 25.000000061177623
    flip_phase_deg: 0.019856195363423132
    flip_duration: .nan
    floquet_multipliers:
    - [0.6278702932959027, 0.0]
    - [0.0828201419621436, 0.0]
    stable: true
    periodicity_residual: 1.1409036796862136e-06
  verification: {status: verified, energy_balance_error: 1.119913027509348e-08}
  stable: true
  collocation_multipliers:
  - [0.6278790383130921, 0.0]
  - [0.08282071077614878, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 3
- parameter: 19.542833747379813
  frequency_hz: 19.5428337474
  initial_state: [-0.5192457389607693, -1.1344640126895311, 174.14290032508794, 0.0]
  metrics:
    stroke_amplitude_deg: 87.18062121818568
    mean_lift_N: 0.20550652598338584
    mean_lift_gf: 20.95583364180284
    mean_drag_N: 0.09582926669663559
    lift_to_drag: 2.1445069243194035
    lift_coefficient: 1.3431459141952584
    aero_power_W: 1.3876007282264813
    damping_power_W: 0.0
    input_power_W: 1.3876007437153794
    rotation_amplitude_deg: 64.99999993674747
    alpha_midstroke_deg: 25.00000006325253
    flip_phase_deg: 0.011543136823563139
    flip_duration: .nan
    floquet_multipliers:
    - [0.08034373764589497, 0.0]
    - [0.692517597508074, 0.0]
    stable: true
    periodicity_residual: 1.1235036174384704e-06
  verification: {status: verified, energy_balance_error: 1.1162359370447351e-08}
  stable: true
  collocation_multipliers:
  - [0.6925256339105821, 0.0]
  - [0.0803439977227356, 0.0]
  arclength: 8.037801500000004
  newton_iterations: 3
- parameter: 19.683278434180203
  frequency_hz: 19.6832784342
  initial_state: [-0.6062097322153025, -1.1344640126149526, 168.55651616304405, 0.0]
  metrics:
    stroke_amplitude_deg: 84.61317452566018
    mean_lift_N: 0.19634987497973824
    mean_lift_gf: 20.022115093302833
    mean_drag_N: 0.09155945021058229
    lift_to_drag: 2.144506924497068
    lift_coefficient: 1.3429886732816922
    aero_power_W: 1.2954605749014754
    damping_power_W: 0.0
    input_power_W: 1.2954605892296691
    rotation_amplitude_deg: 64.99999993355787
    alpha_midstroke_deg: 25.000000066442126
    flip_phase_deg: -0.016158467570199137
    flip_duration: .nan
    floquet_multipliers:
    - [0.07873666548100255, 0.0]
    - [0.7694028059151312, 0.0]
    stable: true
    periodicity_residual: 2.2925335519399282e-07
  verification: {status: verified, energy_balance_error: 1.1060308481561392e-08}
  stable: true
  collocation_multipliers:
  - [0.7694506538425863, 0.0]
  - [0.07874831087277845, 0.0]
  arclength: 8.237801500000003
  newton_iterations: 3
- parameter: 19.795640749038434
  frequency_hz: 19.795640749
  initial_state: [-0.6967432955055805, -1.1344640124701304, 159.08716706048617, 0.0]
  metrics:
    stroke_amplitude_deg: 81.2526016003835
    mean_lift_N: 0.1831208432300042
    mean_lift_gf: 18.673129277582476
    mean_drag_N: 0.08539065139570551
    lift_to_drag: 2.144506924785138
    lift_coefficient: 1.3428783512807965
    aero_power_W: 1.1663329628679002
    damping_power_W: 0.0
    input_power_W: 1.1663329757311454
    rotation_amplitude_deg: 64.99999992842612
    alpha_midstroke_deg: 25.000000071573876
    flip_phase_deg: -0.009403691869868972
    flip_duration: .nan
    floquet_multipliers:
    - [0.07828546668813241, 0.0]
    - [0.8649911954440698, 0.0]
    stable: true
    periodicity_residual: 2.0115057097210702e-08
  verification: {status: verified, energy_balance_error: 1.102879315202031e-08}
  stable: true
  collocation_multipliers:
  - [0.864993537344241, 0.0]
  - [0.07828584423809692, 0.0]
  arclength: 8.437801500000003
  newton_iterations: 3
- parameter: 19.850088977923292
  frequency_hz: 19.8500889779
  initial_state: [-0.7836808191075729, -1.1344640121730358, 143.79392583890902, 0.0]
  metrics:
    stroke_amplitude_deg: 76.75695092460957
    mean_lift_N: 0.1643202699534302
    mean_lift_gf: 16.756004339242267
    mean_drag_N: 0.07662380009914095
    lift_to_drag: 2.144506925274154
    lift_coefficient: 1.3428990483324066
    aero_power_W: 0.9910420955021173
    damping_power_W: 0.0
    input_power_W: 0.991042106322973
    rotation_amplitude_deg: 64.99999991975868
    alpha_midstroke_deg: 25.00000008024132
    flip_phase_deg: -0.032525067527916326
    flip_duration: .nan
    floquet_multipliers:
    - [0.07966987352697019, 0.0]
    - [0.9864978179536659, 0.0]
    stable: true
    periodicity_residual: 1.3627244675383878e-07
  verification: {status: verified, energy_balance_error: 1.0918663886144753e-08}
  stable: true
  collocation_multipliers:
  - [0.9865958465048362, 0.0]
  - [0.07968352414937663, 0.0]
  arclength: 8.637801500000002
  newton_iterations: 3
- parameter: 19.810128555167186
  frequency_hz: 19.8101285552
  initial_state: [-0.8449882600477971, -1.1344640116029558, 123.70356842097385, 0.0]
  metrics:
    stroke_amplitude_deg: 71.45672330102161
    mean_lift_N: 0.14186744566328938
    mean_lift_gf: 14.466453443662145
    mean_drag_N: 0.0661538761854335
    lift_to_drag: 2.14450692602843
    lift_coefficient: 1.3431809939164798
    aero_power_W: 0.7948375836323929
    damping_power_W: 0.0
    input_power_W: 0.7948375922961854
    rotation_amplitude_deg: 64.99999990644832
    alpha_midstroke_deg: 25.000000093551673
    flip_phase_deg: -0.03685093475583289
    flip_duration: .nan
    floquet_multipliers:
    - [0.08351954734622757, 0.0]
    - [1.121702985746359, 0.0]
    stable: false
    periodicity_residual: 5.4541056013092194e-08
  verification: {status: verified, energy_balance_error: 1.0900079030259898e-08}
  stable: false
  collocation_multipliers:
  - [1.1216398397949956, 0.0]
  - [0.08351227864498068, 0.0]
  arclength: 8.837801500000001
  newton_iterations: 3
- parameter: 19.69782404662936
  frequency_hz: 19.6978240466
  initial_state: [-0.8694327132943781, -1.1344640107147546, 104.3642415917631, 0.0]
  metrics:
    stroke_amplitude_deg: 66.47487011464669
    mean_lift_N: 0.12143600443968047
    mean_lift_gf: 12.383026256640186
    mean_drag_N: 0.05662653867572099
    lift_to_drag: 2.1445069269569705
    lift_coefficient: 1.3437192478593951
    aero_power_W: 0.6294693072636348
    damping_power_W: 0.0
    input_power_W: 0.6294693140030513
    rotation_amplitude_deg: 64.99999989010699
    alpha_midstroke_deg: 25.00000010989301
    flip_phase_deg: -8.276563389209176e-05
    flip_duration: .nan
    floquet_multipliers:
    - [0.08914226304763706, 0.0]
    - [1.2395820501193413, 0.0]
    stable: false
    periodicity_residual: 5.915808193019867e-07
  verification: {status: verified, energy_balance_error: 1.0706505177318582e-08}
  stable: false
  collocation_multipliers:
  - [1.2395740567925213, 0.0]
  - [0.08914183086599725, 0.0]
  arclength: 9.0378015
  newton_iterations: 3
- parameter: 19.552362302552613
  frequency_hz: 19.5523623026
  initial_state: [-0.8689005607044913, -1.134464009416339, 87.53892010372249, 0.0]
  metrics:
    stroke_amplitude_deg: 61.98557984319989
    mean_lift_N: 0.1040904410243056
    mean_lift_gf: 10.614271032850729
    mean_drag_N: 0.04853816962011866
    lift_to_drag: 2.144506928031357
    lift_coefficient: 1.344446767670234
    aero_power_W: 0.49963584682838147
    damping_power_W: 0.0
    input_power_W: 0.4996358521504063
    rotation_amplitude_deg: 64.99999987125165
    alpha_midstroke_deg: 25.000000128748354
    flip_phase_deg: 0.03006628654559035
    flip_duration: .nan
    floquet_multipliers:
    - [0.0960373587706882, 0.0]
    - [1.3351334775188475, 0.0]
    stable: false
    periodicity_residual: 3.7347752428626867e-08
  verification: {status: verified, energy_balance_error: 1.065180730713411e-08}
  stable: false
  collocation_multipliers:
  - [1.3351168262305295, 0.0]
  - [0.09603583707136099, 0.0]
  arclength: 9.2378015
  newton_iterations: 3
- parameter: 19.39150206673623
  frequency_hz: 19.3915020667
  initial_state: [-0.8525431956092517, -1.134464007488502, 72.94535351040352, 0.0]
  metrics:
    stroke_amplitude_deg: 57.8113278539458
    mean_lift_N: 0.08911927539647996
    mean_lift_gf: 9.087637001063559
    mean_drag_N: 0.04155700043635829
    lift_to_drag: 2.1445069292948618
    lift_coefficient: 1.3453504452068894
    aero_power_W: 0.39595964156291863
    damping_power_W: 0.0
    input_power_W: 0.39595964575553244
    rotation_amplitude_deg: 64.9999998491455
    alpha_midstroke_deg: 25.000000150854508
    flip_phase_deg: 0.008214902382876029
    flip_duration: .nan
    floquet_multipliers:
    - [0.10436539897794161, 0.0]
    - [1.4108473780245419, 0.0]
    stable: false
    periodicity_residual: 9.749742027295954e-09
  verification: {status: verified, energy_balance_error: 1.058848763156704e-08}
  stable: false
  collocation_multipliers:
  - [1.4108404082478447, 0.0]
  - [0.10436481113484342, 0.0]
  arclength: 9.437801499999999
  newton_iterations: 3
- parameter: 19.222931608034912
  frequency_hz: 19.222931608
  initial_state: [-0.8247881929963162, -1.1344640045159406, 60.138733402045304, 0.0]
  metrics:
    stroke_amplitude_deg: 53.789949476429605
    mean_lift_N: 0.07587811773163766
    mean_lift_gf: 7.7374146861198945
    mean_drag_N: 0.03538254721440282
    lift_to_drag: 2.1445069308280527
    lift_coefficient: 1.346441862384599
    aero_power_W: 0.3112397529219981
    damping_power_W: 0.0
    input_power_W: 0.3112397561930195
    rotation_amplitude_deg: 64.99999982242491
    alpha_midstroke_deg: 25.000000177575085
    flip_phase_deg: -0.029570520277516537
    flip_duration: .nan
    floquet_multipliers:
    - [0.11469814884910612, 0.0]
    - [1.4667356193534882, 0.0]
    stable: false
    periodicity_residual: 1.968250303721688e-07
  verification: {status: verified, energy_balance_error: 1.0509651588852114e-08}
  stable: false
  collocation_multipliers:
  - [1.4666987134542957, 0.0]
  - [0.11469505627972043, 0.0]
  arclength: 9.637801499999998
  newton_iterations: 3
- parameter: 19.05076082063503
  frequency_hz: 19.0507608206
  initial_state: [-0.787374309056752, -1.1344639996648411, 48.73526041614817, 0.0]
  metrics:
    stroke_amplitude_deg: 49.77508714737479
    mean_lift_N: 0.06387789131857162
    mean_lift_gf: 6.513732142838953
    mean_drag_N: 0.02978674973839628
    lift_to_drag: 2.1445069327665025
    lift_coefficient: 1.3477658100535945
    aero_power_W: 0.24057603190135277
    damping_power_W: 0.0
    input_power_W: 0.2405760344160427
    rotation_amplitude_deg: 64.99999978879464
    alpha_midstroke_deg: 25.000000211205354
    flip_phase_deg: -0.02259125583373205
    flip_duration: .nan
    floquet_multipliers:
    - [0.12819205467613104, 0.0]
    - [1.499081313983679, 0.0]
    stable: false
    periodicity_residual: 4.2794700820800595e-07
  verification: {status: verified, energy_balance_error: 1.0452786515565472e-08}
  stable: false
  collocation_multipliers:
  - [1.4990936579574687, 0.0]
  - [0.12819358784880253, 0.0]
  arclength: 9.837801499999998
  newton_iterations: 3
- parameter: 18.87816050293731
  frequency_hz: 18.8781605029
  initial_state: [-0.7399491471078691, -1.1344639910113141, 38.38066432428278, 0.0]
  metrics:
    stroke_amplitude_deg: 45.58934076862155
    mean_lift_N: 0.05268392278451252
    mean_lift_gf: 5.372265022664469
    mean_drag_N: 0.02456691648581875
    lift_to_drag: 2.144506935370758
    lift_coefficient: 1.3494124193786636
    aero_power_W: 0.18036540456903452
    damping_power_W: 0.0
    input_power_W: 0.18036540645381235
    rotation_amplitude_deg: 64.99999974387153
    alpha_midstroke_deg: 25.000000256128477
    flip_phase_deg: -0.014251736513721384
    flip_duration: .nan
    floquet_multipliers:
    - [0.1473922468104878, 0.0]
    - [1.497783692100539, 0.0]
    stable: false
    periodicity_residual: 5.559668538764235e-07
  verification: {status: verified, energy_balance_error: 1.0449774548577687e-08}
  stable: false
  collocation_multipliers:
  - [1.4978328851188927, 0.0]
  - [0.14739672185397068, 0.0]
  arclength: 10.037801499999997
  newton_iterations: 3
- parameter: 18.709783776830434
  frequency_hz: 18.7097837768
  initial_state: [-0.6787779956371858, -1.1344639728387225, 28.626601559592327, 0.0]
  metrics:
    stroke_amplitude_deg: 40.90438512148559
    mean_lift_N: 0.04172663910818172
    mean_lift_gf: 4.254933041169179
    mean_drag_N: 0.019457451194968594
    lift_to_drag: 2.1445069392733007
    lift_coefficient: 1.35160161614197
    aero_power_W: 0.12730066679160026
    damping_power_W: 0.0
    input_power_W: 0.12730066812136825
    rotation_amplitude_deg: 64.99999967705389
    alpha_midstroke_deg: 25.000000322946104
    flip_phase_deg: 0.006605057524234612
    flip_duration: .nan
    floquet_multipliers:
    - [0.17964053869583307, 0.0]
    - [1.4352927643472984, 0.0]
    stable: false
    periodicity_residual: 3.4585205172906023e-07
  verification: {status: verified, energy_balance_error: 1.0445883825982918e-08}
  stable: false
  collocation_multipliers:
  - [1.435244509265234, 0.0]
  - [0.17963432457378992, 0.0]
  arclength: 10.237801499999996
  newton_iterations: 3
- parameter: 18.565173767474775
  frequency_hz: 18.5651737675
  initial_state: [-0.5845769534776055, -1.1344639123858498, 18.192634617236376, 0.0]
  metrics:
    stroke_amplitude_deg: 34.47988718613511
    mean_lift_N: 0.02927075445185218
    mean_lift_gf: 2.984786288064954
    mean_drag_N: 0.01364917679062688
    lift_to_drag: 2.144506947258013
    lift_coefficient: 1.3552417687640932
    aero_power_W: 0.07496533440926155
    damping_power_W: 0.0
    input_power_W: 0.07496533519287019
    rotation_amplitude_deg: 64.99999954185766
    alpha_midstroke_deg: 25.000000458142335
    flip_phase_deg: 0.03262643669045039
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.27094276760782354, 0.0]
    - [1.1773940935060239, 0.0]
    stable: false
    periodicity_residual: 3.5933591766650153e-07
  verification: {status: verified, energy_balance_error: 1.0452946475809848e-08}
  stable: false
  collocation_multipliers:
  - [1.1773789889755417, 0.0]
  - [0.270938954004313, 0.0]
  arclength: 10.437801499999996
  newton_iterations: 4
- parameter: 18.59592223299419
  frequency_hz: 18.595922233
  initial_state: [-0.48910694645373204, -1.1344637435072744, 11.143528208622914, 0.0]
  metrics:
    stroke_amplitude_deg: 28.475755474999637
    mean_lift_N: 0.02009123162658722
    mean_lift_gf: 2.0487354628325902
    mean_drag_N: 0.009368694998997217
    lift_to_drag: 2.1445069594791693
    lift_coefficient: 1.3593559084094826
    aero_power_W: 0.0427448490086675
    damping_power_W: 0.0
    input_power_W: 0.04274484946232676
    rotation_amplitude_deg: 64.99999933772766
    alpha_midstroke_deg: 25.000000662272345
    flip_phase_deg: 0.023910158999555772
    flip_duration: .nan
    floquet_multipliers:
    - [0.5509949101053568, 0.29263242023391467]
    - [0.5509949101053568, -0.29263242023391467]
    stable: true
    periodicity_residual: 3.5381348086985846e-08
  verification: {status: verified, energy_balance_error: 1.0613191264908436e-08}
  stable: true
  collocation_multipliers:
  - [0.5509778805335304, 0.2926283810527107]
  - [0.5509778805335304, -0.2926283810527107]
  arclength: 10.537801499999995
  newton_iterations: 5
- parameter: 18.712310019532023
  frequency_hz: 18.7123100195
  initial_state: [-0.43896458764277224, -1.1344635413158004, 8.428395864995595, 0.0]
  metrics:
    stroke_amplitude_deg: 25.43889842464382
    mean_lift_N: 0.016263823711443946
    mean_lift_gf: 1.6584484723574253
    mean_drag_N: 0.007583945377283135
    lift_to_drag: 2.144506968649909
    lift_coefficient: 1.361707466231819
    aero_power_W: 0.031180486537586743
    damping_power_W: 0.0
    input_power_W: 0.031180486871794963
    rotation_amplitude_deg: 64.99999918605432
    alpha_midstroke_deg: 25.000000813945682
    flip_phase_deg: 0.01971783078418923
    flip_duration: .nan
    floquet_multipliers:
    - [0.41659619123963076, 0.5068369986571422]
    - [0.41659619123963076, -0.5068369986571422]
    stable: true
    periodicity_residual: 1.2070064967394466e-07
  verification: {status: verified, energy_balance_error: 1.0718505503152499e-08}
  stable: true
  collocation_multipliers:
  - [0.4165948925415147, 0.506840033823502]
  - [0.4165948925415147, -0.506840033823502]
  arclength: 10.667801499999996
  newton_iterations: 3
- parameter: 18.874264843794254
  frequency_hz: 18.8742648438
  initial_state: [-0.3988139028285811, -1.1344632523048628, 6.639024589920767, 0.0]
  metrics:
    stroke_amplitude_deg: 23.04559116721462
    mean_lift_N: 0.013599365486610787
    mean_lift_gf: 1.3867493472909491
    mean_drag_N: 0.006341488102209938
    lift_to_drag: 2.144506978081621
    lift_coefficient: 1.3636892627016248
    aero_power_W: 0.02387255294631824
    damping_power_W: 0.0
    input_power_W: 0.02387255320773353
    rotation_amplitude_deg: 64.99999903100787
    alpha_midstroke_deg: 25.000000968992126
    flip_phase_deg: 0.000492192170321335
    flip_duration: .nan
    floquet_multipliers:
    - [0.284546586049517, 0.6204803143345824]
    - [0.284546586049517, -0.6204803143345824]
    stable: true
    periodicity_residual: 9.135953239150342e-09
  verification: {status: verified, energy_balance_error: 1.09504537050018e-08}
  stable: true
  collocation_multipliers:
  - [0.2845467701288208, 0.62048237827674]
  - [0.2845467701288208, -0.62048237827674]
  arclength: 10.836801499999996
  newton_iterations: 3
- parameter: 19.070122668778662
  frequency_hz: 19.0701226688
  initial_state: [-0.3652281161046648, -1.1344628493713387, 5.368845688788915, 0.0]
  metrics:
    stroke_amplitude_deg: 21.063676806724974
    mean_lift_N: 0.01161253608849807
    mean_lift_gf: 1.1841491323232776
    mean_drag_N: 0.00541501433842191
    lift_to_drag: 2.144506987932057
    lift_coefficient: 1.3654138680413264
    aero_power_W: 0.018858679454807466
    damping_power_W: 0.0
    input_power_W: 0.01885867966635597
    rotation_amplitude_deg: 64.99999886985798
    alpha_midstroke_deg: 25.000001130142028
    flip_phase_deg: 0.019532075640071662
    flip_duration: .nan
    floquet_multipliers:
    - [0.1566247483790883, 0.6877929532138981]
    - [0.1566247483790883, -0.6877929532138981]
    stable: true
    periodicity_residual: 5.38550923651291e-08
  verification: {status: verified, energy_balance_error: 1.1217567091185338e-08}
  stable: true
  collocation_multipliers:
  - [0.1566212267221903, 0.6877838350101964]
  - [0.1566212267221903, -0.6877838350101964]
  arclength: 11.036801499999996
  newton_iterations: 3
- parameter: 19.26768084668021
  frequency_hz: 19.2676808467
  initial_state: [-0.3393757783277558, -1.13446236834724, 4.516419945589009, 0.0]
  metrics:
    stroke_amplitude_deg: 19.548093609954478
    mean_lift_N: 0.01022009875333403
    mean_lift_gf: 1.0421600397010222
    mean_drag_N: 0.004765710145533951
    lift_to_drag: 2.1445069971180484
    lift_coefficient: 1.3667842176939677
    aero_power_W: 0.015584788795279214
    damping_power_W: 0.0
    input_power_W: 0.015584788915793143
    rotation_amplitude_deg: 64.99999872013126
    alpha_midstroke_deg: 25.000001279868737
    flip_phase_deg: -0.0033050353263722205
    flip_duration: .nan
    floquet_multipliers:
    - [0.04737906905087097, 0.7217854056351338]
    - [0.04737906905087097, -0.7217854056351338]
    stable: true
    periodicity_residual: 8.386060035764528e-08
  verification: {status: verified, energy_balance_error: 7.732791849068386e-09}
  stable: true
  collocation_multipliers:
  - [0.04734088030152159, 0.7217886773253326]
  - [0.04734088030152159, -0.7217886773253326]
  arclength: 11.236801499999995
  newton_iterations: 2
- parameter: 19.466059146126042
  frequency_hz: 19.4660591461
  initial_state: [-0.3182302503397854, -1.1344617992484738, 3.893084612408304, 0.0]
  metrics:
    stroke_amplitude_deg: 18.313825299283973
    mean_lift_N: 0.009163592501552267
    mean_lift_gf: 0.9344263842955818
    mean_drag_N: 0.004273053189443008
    lift_to_drag: 2.14450700594877
    lift_coefficient: 1.3679307998672308
    aero_power_W: 0.013241900685859672
    damping_power_W: 0.0
    input_power_W: 0.01324190083300013
    rotation_amplitude_deg: 64.99999857657305
    alpha_midstroke_deg: 25.00000142342695
    flip_phase_deg: 0.019728768668063407
    flip_duration: .nan
    floquet_multipliers:
    - [-0.048598490790293686, 0.7366816668888481]
    - [-0.048598490790293686, -0.7366816668888481]
    stable: true
    periodicity_residual: 7.708975578545337e-08
  verification: {status: verified, energy_balance_error: 1.111173234565946e-08}
  stable: true
  collocation_multipliers:
  - [-0.04861172283746604, 0.7366955766187385]
  - [-0.04861172283746604, -0.7366955766187385]
  arclength: 11.436801499999994
  newton_iterations: 2
- parameter: 19.664901301929998
  frequency_hz: 19.6649013019
  initial_state: [-0.30030737244675376, -1.1344611326199845, 3.4131177051445025, 0.0]
  metrics:
    stroke_amplitude_deg: 17.270911685246205
    mean_lift_N: 0.00832300175179339
    mean_lift_gf: 0.8487099826947418
    mean_drag_N: 0.003881079285455947
    lift_to_drag: 2.144507014577933
    lift_coefficient: 1.368921322931292
    aero_power_W: 0.011469904666133176
    damping_power_W: 0.0
    input_power_W: 0.011469904801093863
    rotation_amplitude_deg: 64.99999843663849
    alpha_midstroke_deg: 25.00000156336151
    flip_phase_deg: -0.02098959732626372
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.13419018360872503, 0.739067150176218]
    - [-0.13419018360872503, -0.739067150176218]
    stable: true
    periodicity_residual: 2.904067237561138e-08
  verification: {status: verified, energy_balance_error: 1.1766504523263543e-08}
  stable: true
  collocation_multipliers:
  - [-0.13419743264743278, 0.7390786909971364]
  - [-0.13419743264743278, -0.7390786909971364]
  arclength: 11.636801499999994
  newton_iterations: 2
- parameter: 19.86403351243809
  frequency_hz: 19.8640335124
  initial_state: [-0.28475279337423604, -1.134460358911651, 3.030394187751891, 0.0]
  metrics:
    stroke_amplitude_deg: 16.367920086413132
    mean_lift_N: 0.0076324656368986134
    mean_lift_gf: 0.7782948954942425
    mean_drag_N: 0.003559077006845007
    lift_to_drag: 2.144507023090382
    lift_coefficient: 1.3697949423683637
    aero_power_W: 0.010078391018913776
    damping_power_W: 0.0
    input_power_W: 0.010078391140774929
    rotation_amplitude_deg: 64.99999829888314
    alpha_midstroke_deg: 25.000001701116858
    flip_phase_deg: 0.014795388533878217
    flip_duration: .nan
    floquet_multipliers:
    - [-0.21120165928784168, 0.7326385836903033]
    - [-0.21120165928784168, -0.7326385836903033]
    stable: true
    periodicity_residual: 4.6457152899039386e-08
  verification: {status: verified, energy_balance_error: 1.209132999609764e-08}
  stable: true
  collocation_multipliers:
  - [-0.21120443675047668, 0.7326371682597926]
  - [-0.21120443675047668, -0.7326371682597926]
  arclength: 11.836801499999993
  newton_iterations: 2
- parameter: 20.063360015894013
  frequency_hz: 20.0633600159
  initial_state: [-0.27102313814318685, -1.1344594682404303, 2.717328890240136, 0.0]
  metrics:
    stroke_amplitude_deg: 15.572326871695754
    mean_lift_N: 0.007051877959588551
    mean_lift_gf: 0.7190914287334157
    mean_drag_N: 0.0032883445266847634
    lift_to_drag: 2.1445070315360475
    lift_coefficient: 1.3705756258485584
    aero_power_W: 0.008955263948014124
    damping_power_W: 0.0
    input_power_W: 0.008955264058717754
    rotation_amplitude_deg: 64.99999816240401
    alpha_midstroke_deg: 25.000001837595985
    flip_phase_deg: 0.02287920378767605
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2808826590645835, 0.7197226373452869]
    - [-0.2808826590645835, -0.7197226373452869]
    stable: true
    periodicity_residual: 2.147417879507845e-08
  verification: {status: verified, energy_balance_error: 1.2361849920300697e-08}
  stable: true
  collocation_multipliers:
  - [-0.2808827708421955, 0.7197174752830025]
  - [-0.2808827708421955, -0.7197174752830025]
  arclength: 12.036801499999992
  newton_iterations: 2
- parameter: 20.262823360689396
  frequency_hz: 20.2628233607
  initial_state: [-0.25874859819770263, -1.1344584503188035, 2.45619162504479, 0.0]
  metrics:
    stroke_amplitude_deg: 14.86208399958088
    mean_lift_N: 0.006555014737290524
    mean_lift_gf: 0.6684254803924402
    mean_drag_N: 0.003056653401072278
    lift_to_drag: 2.14450703995128
    lift_coefficient: 1.371282404327434
    aero_power_W: 0.008029476756594087
    damping_power_W: 0.0
    input_power_W: 0.008029476857959718
    rotation_amplitude_deg: 64.99999802659588
    alpha_midstroke_deg: 25.000001973404117
    flip_phase_deg: 0.00040566887436277146
    flip_duration: .nan
    floquet_multipliers:
    - [-0.3441594509931386, 0.7019003078587357]
    - [-0.3441594509931386, -0.7019003078587357]
    stable: true
    periodicity_residual: 5.483327579922143e-09
  verification: {status: verified, energy_balance_error: 1.2624188718608535e-08}
  stable: true
  collocation_multipliers:
  - [-0.344159136982216, 0.7018964015074448]
  - [-0.344159136982216, -0.7018964015074448]
  arclength: 12.236801499999991
  newton_iterations: 2
- parameter: 20.462386832162363
  frequency_hz: 20.4623868322
  initial_state: [-0.24766464102279515, -1.134457294413321, 2.234963242293273, 0.0]
  metrics:
    stroke_amplitude_deg: 14.221502035106344
    mean_lift_N: 0.006123805847213417
    mean_lift_gf: 0.6244544107532559
    mean_drag_N: 0.0028555773935784205
    lift_to_drag: 2.144507048201369
    lift_coefficient: 1.3719253079398197
    aero_power_W: 0.007253477652490851
    damping_power_W: 0.0
    input_power_W: 0.007253477745972465
    rotation_amplitude_deg: 64.99999789103514
    alpha_midstroke_deg: 25.000002108964868
    flip_phase_deg: 0.024512120172146976
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4017540495203464, 0.6803047095262211]
    - [-0.4017540495203464, -0.6803047095262211]
    stable: true
    periodicity_residual: 5.1727634140636405e-09
  verification: {status: verified, energy_balance_error: 1.288783356296889e-08}
  stable: true
  collocation_multipliers:
  - [-0.4017546682943888, 0.6803042558866746]
  - [-0.4017546682943888, -0.6803042558866746]
  arclength: 12.43680149999999
  newton_iterations: 2
- parameter: 20.662025798864704
  frequency_hz: 20.6620257989
  initial_state: [-0.23757469320950703, -1.134455989319096, 2.0451554969762227, 0.0]
  metrics:
    stroke_amplitude_deg: 13.638937357412367
    mean_lift_N: 0.0057452880129438754
    mean_lift_gf: 0.5858563335026615
    mean_drag_N: 0.0026790716284981245
    lift_to_drag: 2.144507056783942
    lift_coefficient: 1.3725162900182692
    aero_power_W: 0.006594075871616812
    damping_power_W: 0.0
    input_power_W: 0.006594075958353411
    rotation_amplitude_deg: 64.99999775541289
    alpha_midstroke_deg: 25.0000022445871
    flip_phase_deg: -0.014142887341160114
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.45424820232977575, 0.6557791889003537]
    - [-0.45424820232977575, -0.6557791889003537]
    stable: true
    periodicity_residual: 3.382803958295097e-09
  verification: {status: verified, energy_balance_error: 1.3153715449124237e-08}
  stable: true
  collocation_multipliers:
  - [-0.45424929815937787, 0.6557799245664468]
  - [-0.45424929815937787, -0.6557799245664468]
  arclength: 12.63680149999999
  newton_iterations: 2
- parameter: 20.861723085411633
  frequency_hz: 20.8617230854
  initial_state: [-0.2283282144376942, -1.1344545233392145, 1.8805752752133336, 0.0]
  metrics:
    stroke_amplitude_deg: 13.105512865705633
    mean_lift_N: 0.005409859411981868
    mean_lift_gf: 0.5516521352329152
    mean_drag_N: 0.0025226587031073177
    lift_to_drag: 2.144507065231695
    lift_coefficient: 1.3730620228717656
    aero_power_W: 0.006027317592505069
    damping_power_W: 0.0
    input_power_W: 0.006027317673399634
    rotation_amplitude_deg: 64.9999976194981
    alpha_midstroke_deg: 25.000002380501897
    flip_phase_deg: 0.01701169848787211
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5021261759560149, 0.6289720857723602]
    - [-0.5021261759560149, -0.6289720857723602]
    stable: true
    periodicity_residual: 9.81493401554843e-09
  verification: {status: verified, energy_balance_error: 1.3421320870729074e-08}
  stable: true
  collocation_multipliers:
  - [-0.5021285515500438, 0.6289750812700269]
  - [-0.5021285515500438, -0.6289750812700269]
  arclength: 12.83680149999999
  newton_iterations: 2
- parameter: 21.06146633367885
  frequency_hz: 21.0614663337
  initial_state: [-0.21980706960378898, -1.1344528842664758, 1.7365824489074198, 0.0]
  metrics:
    stroke_amplitude_deg: 12.614275518388995
    mean_lift_N: 0.005110220594595118
    mean_lift_gf: 0.5210974792202351
    mean_drag_N: 0.0023829348279535583
    lift_to_drag: 2.1445070736507414
    lift_coefficient: 1.3735686991830462
    aero_power_W: 0.005535437642260781
    damping_power_W: 0.0
    input_power_W: 0.0055354377180473644
    rotation_amplitude_deg: 64.99999748311292
    alpha_midstroke_deg: 25.000002516887086
    flip_phase_deg: 0.015064158424189695
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5457976968350773, 0.6003921778236487]
    - [-0.5457976968350773, -0.6003921778236487]
    stable: true
    periodicity_residual: 1.873745932445314e-08
  verification: {status: verified, energy_balance_error: 1.3691163638039688e-08}
  stable: true
  collocation_multipliers:
  - [-0.545803034756743, 0.6003981287299871]
  - [-0.545803034756743, -0.6003981287299871]
  arclength: 13.036801499999989
  newton_iterations: 2
- parameter: 21.261246417651527
  frequency_hz: 21.2612464177
  initial_state: [-0.21191667211697465, -1.1344510593738308, 1.6096233527002701, 0.0]
  metrics:
    stroke_amplitude_deg: 12.159675596103277
    mean_lift_N: 0.004840701575177753
    mean_lift_gf: 0.493614187839655
    mean_drag_N: 0.002257256045122645
    lift_to_drag: 2.1445070822325523
    lift_coefficient: 1.3740402710190451
    aero_power_W: 0.005104958705108227
    damping_power_W: 0.0
    input_power_W: 0.0051049587763902
    rotation_amplitude_deg: 64.99999734611859
    alpha_midstroke_deg: 25.000002653881413
    flip_phase_deg: -0.018096696275226535
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5856191953951888, 0.5704469216360905]
    - [-0.5856191953951888, -0.5704469216360905]
    stable: true
    periodicity_residual: 2.6868414630766483e-08
  verification: {status: verified, energy_balance_error: 1.3963280900354574e-08}
  stable: true
  collocation_multipliers:
  - [-0.5856223588495792, 0.570450155727979]
  - [-0.5856223588495792, -0.570450155727979]
  arclength: 13.236801499999988
  newton_iterations: 2
- parameter: 21.461056448694908
  frequency_hz: 21.4610564487
  initial_state: [-0.2045799965167968, -1.1344490354047638, 1.4969252765257122, 0.0]
  metrics:
    stroke_amplitude_deg: 11.737196905899435
    mean_lift_N: 0.004596817079894295
    mean_lift_gf: 0.4687448904462069
    mean_drag_N: 0.0021435308372502473
    lift_to_drag: 2.144507090829241
    lift_coefficient: 1.3744812468457563
    aero_power_W: 0.00472545811236863
    damping_power_W: 0.0
    input_power_W: 0.004725458179645707
    rotation_amplitude_deg: 64.99999720840394
    alpha_midstroke_deg: 25.00000279159606
    flip_phase_deg: 0.01666884578762118
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6218994041218431, 0.5394656971640994]
    - [-0.6218994041218431, -0.5394656971640994]
    stable: true
    periodicity_residual: 2.4635863863559605e-08
  verification: {status: verified, energy_balance_error: 1.4237154278124014e-08}
  stable: true
  collocation_multipliers:
  - [-0.6218995813253382, 0.5394652959015437]
  - [-0.6218995813253382, -0.5394652959015437]
  arclength: 13.436801499999987
  newton_iterations: 2
- parameter: 21.660891128250906
  frequency_hz: 21.6608911283
  initial_state: [-0.1977333961039933, -1.134446798549098, 1.3962893880491474, 0.0]
  metrics:
    stroke_amplitude_deg: 11.343118597538027
    mean_lift_N: 0.004374962796411468
    mean_lift_gf: 0.44612204946760287
    mean_drag_N: 0.0020400784858655694
    lift_to_drag: 2.144507099468405
    lift_coefficient: 1.3748944240245768
    aero_power_W: 0.00438874088708727
    damping_power_W: 0.0
    input_power_W: 0.004388740950781489
    rotation_amplitude_deg: 64.99999706988163
    alpha_midstroke_deg: 25.000002930118363
    flip_phase_deg: -0.014136224583449365
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6549138511816468, 0.5077192147917567]
    - [-0.6549138511816468, -0.5077192147917567]
    stable: true
    periodicity_residual: 2.101268983679775e-08
  verification: {status: verified, energy_balance_error: 1.4513095900794257e-08}
  stable: true
  collocation_multipliers:
  - [-0.6549118227552319, 0.5077163589235142]
  - [-0.6549118227552319, -0.5077163589235142]
  arclength: 13.636801499999986
  newton_iterations: 2
- parameter: 21.860746314566377
  frequency_hz: 21.8607463146
  initial_state: [-0.19132362608901035, -1.1344443344365813, 1.305947984312914, 0.0]
  metrics:
    stroke_amplitude_deg: 10.974327352694765
    mean_lift_N: 0.004172203154635636
    mean_lift_gf: 0.42544632006196165
    mean_drag_N: 0.001945530112140059
    lift_to_drag: 2.144507108166146
    lift_coefficient: 1.3752834860450762
    aero_power_W: 0.004088271024859194
    damping_power_W: 0.0
    input_power_W: 0.004088271085330062
    rotation_amplitude_deg: 64.99999693047803
    alpha_midstroke_deg: 25.00000306952196
    flip_phase_deg: -0.01772514776604951
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6849089901451475, 0.4754304899873882]
    - [-0.6849089901451475, -0.4754304899873882]
    stable: true
    periodicity_residual: 1.542830373683141e-08
  verification: {status: verified, energy_balance_error: 1.4791305819564679e-08}
  stable: true
  collocation_multipliers:
  - [-0.684904618257915, 0.47542675533379897]
  - [-0.684904618257915, -0.47542675533379897]
  arclength: 13.836801499999986
  newton_iterations: 2
- parameter: 22.060618724028156
  frequency_hz: 22.060618724
  initial_state: [-0.1853056576323047, -1.1344416281254444, 1.2244626084792969, 0.0]
  metrics:
    stroke_amplitude_deg: 10.62819925413191
    mean_lift_N: 0.003986118779177857
    mean_lift_gf: 0.4064709945983447
    mean_drag_N: 0.001858757542800824
    lift_to_drag: 2.144507116926864
    lift_coefficient: 1.375650320823722
    aero_power_W: 0.003818769726572346
    damping_power_W: 0.0
    input_power_W: 0.0038187697841288947
    rotation_amplitude_deg: 64.99999679013291
    alpha_midstroke_deg: 25.00000320986709
    flip_phase_deg: -0.007745238998177471
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7121039725751572, 0.44278634764519137]
    - [-0.7121039725751572, -0.44278634764519137]
    stable: true
    periodicity_residual: 9.880290393633991e-09
  verification: {status: verified, energy_balance_error: 1.5072013176117914e-08}
  stable: true
  collocation_multipliers:
  - [-0.7120989403842791, 0.4427826262454812]
  - [-0.7120989403842791, -0.4427826262454812]
  arclength: 14.036801499999985
  newton_iterations: 2
- parameter: 22.260505720724016
  frequency_hz: 22.2605057207
  initial_state: [-0.17964104475191237, -1.1344386640904809, 1.150650079008334, 0.0]
  metrics:
    stroke_amplitude_deg: 10.302495983856979
    mean_lift_N: 0.0038146947558027017
    mean_lift_gf: 0.38899060900538934
    mean_drag_N: 0.0017788212079091234
    lift_to_drag: 2.1445071257535777
    lift_coefficient: 1.37599673245099
    aero_power_W: 0.0035759258631725796
    damping_power_W: 0.0
    input_power_W: 0.0035759259180820234
    rotation_amplitude_deg: 64.99999664879626
    alpha_midstroke_deg: 25.00000335120374
    flip_phase_deg: -0.0033803369968606425
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7367009969420404, 0.40994398590835784]
    - [-0.7367009969420404, -0.40994398590835784]
    stable: true
    periodicity_residual: 5.282007115380233e-09
  verification: {status: verified, energy_balance_error: 1.5355307968681026e-08}
  stable: true
  collocation_multipliers:
  - [-0.7366949004276055, 0.40993989224890043]
  - [-0.7366949004276055, -0.40993989224890043]
  arclength: 14.236801499999984
  newton_iterations: 2
- parameter: 22.460405165149876
  frequency_hz: 22.4604051651
  initial_state: [-0.174296683099502, -1.1344354262111176, 1.083527823798437, 0.0]
  metrics:
    stroke_amplitude_deg: 9.995291845610934
    mean_lift_N: 0.0036562373223794353
    mean_lift_gf: 0.3728324476125318
    mean_drag_N: 0.0017049312932122269
    lift_to_drag: 2.144507134648688
    lift_coefficient: 1.3763244262684748
    aero_power_W: 0.0033561834682839524
    damping_power_W: 0.0
    input_power_W: 0.0033561835207790245
    rotation_amplitude_deg: 64.99999650642854
    alpha_midstroke_deg: 25.000003493571462
    flip_phase_deg: -0.004709834023082753
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7588812312706266, 0.377033508586574]
    - [-0.7588812312706266, -0.377033508586574]
    stable: true
    periodicity_residual: 3.848381920330081e-09
  verification: {status: verified, energy_balance_error: 1.5641299638811603e-08}
  stable: true
  collocation_multipliers:
  - [-0.7588746662508824, 0.37702968081335264]
  - [-0.7588746662508824, -0.37702968081335264]
  arclength: 14.436801499999984
  newton_iterations: 2
- parameter: 22.6603153034728
  frequency_hz: 22.6603153035
  initial_state: [-0.169243851859465, -1.1344318977594388, 1.0222728268141716, 0.0]
  metrics:
    stroke_amplitude_deg: 9.704917477747872
    mean_lift_N: 0.0035093107560240193
    mean_lift_gf: 0.3578501074295523
    mean_drag_N: 0.0016364183101342886
    lift_to_drag: 2.1445071436141756
    lift_coefficient: 1.376635002953747
    aero_power_W: 0.003156583199611535
    damping_power_W: 0.0
    input_power_W: 0.0031565832498960953
    rotation_amplitude_deg: 64.99999636299263
    alpha_midstroke_deg: 25.000003637007378
    flip_phase_deg: -0.01093551871329854
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.77881152031575, 0.34416614588347]
    - [-0.77881152031575, -0.34416614588347]
    stable: true
    periodicity_residual: 5.8322621626622845e-09
  verification: {status: verified, energy_balance_error: 1.5930059937882948e-08}
  stable: true
  collocation_multipliers:
  - [-0.778804802883116, 0.34416257430718994]
  - [-0.778804802883116, -0.34416257430718994]
  arclength: 14.636801499999983
  newton_iterations: 2
- parameter: 22.860234685172678
  frequency_hz: 22.8602346852
  initial_state: [-0.1644574639177743, -1.1344280613881514, 0.9661903521472507, 0.0]
  metrics:
    stroke_amplitude_deg: 9.429915835221239
    mean_lift_N: 0.003372688875912906
    mean_lift_gf: 0.34391855280986944
    mean_drag_N: 0.0015727104811669968
    lift_to_drag: 2.1445071526516903
    lift_coefficient: 1.3769299582075463
    aero_power_W: 0.0029746423257268483
    damping_power_W: 0.0
    input_power_W: 0.0029746423739804573
    rotation_amplitude_deg: 64.99999621845865
    alpha_midstroke_deg: 25.00000378154135
    flip_phase_deg: -0.019672738768897757
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7966443464161868, 0.31143500827560067]
    - [-0.7966443464161868, -0.31143500827560067]
    stable: true
    periodicity_residual: 1.1640012753949882e-08
  verification: {status: verified, energy_balance_error: 1.6221650518359595e-08}
  stable: true
  collocation_multipliers:
  - [-0.7966381794981319, 0.31143198319151394]
  - [-0.7966381794981319, -0.31143198319151394]
  arclength: 14.836801499999982
  newton_iterations: 2
- parameter: 23.06016210090511
  frequency_hz: 23.0601621009
  initial_state: [-0.15991547172108123, -1.1344238991184756, 0.9146898078415052, 0.0]
  metrics:
    stroke_amplitude_deg: 9.169007336969054
    mean_lift_N: 0.00324531729828465
    mean_lift_gf: 0.3309302665318585
    mean_drag_N: 0.0015133161390877517
    lift_to_drag: 2.1445071617626263
    lift_coefficient: 1.3772106855431554
    aero_power_W: 0.002808262677408865
    damping_power_W: 0.0
    input_power_W: 0.0028082627237904162
    rotation_amplitude_deg: 64.99999607280185
    alpha_midstroke_deg: 25.000003927198172
    flip_phase_deg: -0.008585359179406307
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8125213025283942, 0.27891927253408444]
    - [-0.8125213025283942, -0.27891927253408444]
    stable: true
    periodicity_residual: 1.2712703591977037e-08
  verification: {status: verified, energy_balance_error: 1.6516101212485394e-08}
  stable: true
  collocation_multipliers:
  - [-0.8125155449454375, 0.27891685880938033]
  - [-0.8125155449454375, -0.27891685880938033]
  arclength: 15.036801499999982
  newton_iterations: 2
- parameter: 23.260096535009954
  frequency_hz: 23.260096535
  initial_state: [-0.1555983912155765, -1.1344193923279484, 0.8672659014297239, 0.0]
  metrics:
    stroke_amplitude_deg: 8.921061959960888
    mean_lift_N: 0.0031262837190900302
    mean_lift_gf: 0.31879221947250386
    mean_drag_N: 0.001457809869531838
    lift_to_drag: 2.1445071709481613
    lift_coefficient: 1.3774784809959184
    aero_power_W: 0.002655659205400207
    damping_power_W: 0.0
    input_power_W: 0.0026556592500508692
    rotation_amplitude_deg: 64.99999592600132
    alpha_midstroke_deg: 25.000004073998696
    flip_phase_deg: 0.019558301252808073
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8265719590953592, 0.24668586650986427]
    - [-0.8265719590953592, -0.24668586650986427]
    stable: true
    periodicity_residual: 1.578171973324524e-08
  verification: {status: verified, energy_balance_error: 1.6813400315986744e-08}
  stable: true
  collocation_multipliers:
  - [-0.826566845869904, 0.24668389974425387]
  - [-0.826566845869904, -0.24668389974425387]
  arclength: 15.23680149999998
  newton_iterations: 2
- parameter: 23.4600371287849
  frequency_hz: 23.4600371288
  initial_state: [-0.15148891651888824, -1.1344145217381472, 0.8234837705679862, 0.0]
  metrics:
    stroke_amplitude_deg: 8.685076667623255
    mean_lift_N: 0.0030147942707375343
    mean_lift_gf: 0.30742345966640333
    mean_drag_N: 0.0014058214859617817
    lift_to_drag: 2.14450718020929
    lift_coefficient: 1.3777345487624046
    aero_power_W: 0.002515303930764771
    damping_power_W: 0.0
    input_power_W: 0.002515303973810647
    rotation_amplitude_deg: 64.99999577803635
    alpha_midstroke_deg: 25.000004221963646
    flip_phase_deg: 0.00014772772663179762
    flip_duration: .nan
    floquet_multipliers:
    - [-0.8389168260146627, 0.21479077699148627]
    - [-0.8389168260146627, -0.21479077699148627]
    stable: true
    periodicity_residual: 1.7622925606155423e-08
  verification: {status: verified, energy_balance_error: 1.711358816803852e-08}
  stable: true
  collocation_multipliers:
  - [-0.8389123419764346, 0.2147893643266764]
  - [-0.8389123419764346, -0.2147893643266764]
  arclength: 15.43680149999998
  newton_iterations: 2
- parameter: 23.65998315177856
  frequency_hz: 23.6599831518
  initial_state: [-0.14757160514434156, -1.1344092674023196, 0.7829671364687028, 0.0]
  metrics:
    stroke_amplitude_deg: 8.460164345980942
    mean_lift_N: 0.0029101545309418468
    mean_lift_gf: 0.2967531757472579
    mean_drag_N: 0.0013570271739479576
    lift_to_drag: 2.144507189546856
    lift_coefficient: 1.3779776088605333
    aero_power_W: 0.0023858815365945746
    damping_power_W: 0.0
    input_power_W: 0.0023858815781487596
    rotation_amplitude_deg: 64.99999562889138
    alpha_midstroke_deg: 25.00000437110862
    flip_phase_deg: -0.02029595797809041
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.849667204412059, 0.18328153341143263]
    - [-0.849667204412059, -0.18328153341143263]
    stable: true
    periodicity_residual: 1.3755039844763017e-08
  verification: {status: verified, energy_balance_error: 1.741670055493324e-08}
  stable: true
  collocation_multipliers:
  - [-0.8496635592815259, 0.18328057290316263]
  - [-0.8496635592815259, -0.18328057290316263]
  arclength: 15.63680149999998
  newton_iterations: 2
- parameter: 23.85993397913124
  frequency_hz: 23.8599339791
  initial_state: [-0.1438326186830087, -1.1344036086929252, 0.7453887817863738, 0.0]
  metrics:
    stroke_amplitude_deg: 8.245516986559613
    mean_lift_N: 0.0028117541343185963
    mean_lift_gf: 0.2867191277672392
    mean_drag_N: 0.0013111423154373821
    lift_to_drag: 2.1445071989615614
    lift_coefficient: 1.3782108254644518
    aero_power_W: 0.0022662538642895893
    damping_power_W: 0.0
    input_power_W: 0.0022662539044537465
    rotation_amplitude_deg: 64.99999547855276
    alpha_midstroke_deg: 25.000004521447234
    flip_phase_deg: 0.01998754949588123
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8589271906895224, 0.15219787011210312]
    - [-0.8589271906895224, -0.15219787011210312]
    stable: true
    periodicity_residual: 1.206511805617362e-08
  verification: {status: verified, energy_balance_error: 1.7722708420909057e-08}
  stable: true
  collocation_multipliers:
  - [-0.858924112362445, 0.15219716289265156]
  - [-0.858924112362445, -0.15219716289265156]
  arclength: 15.836801499999979
  newton_iterations: 2
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610887, -1.1343993925842326, 0.7206608139010928, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129284
    mean_lift_N: 0.0027462503098209623
    mean_lift_gf: 0.2800395965820094
    mean_drag_N: 0.0012805973804359938
    lift_to_drag: 2.1445072056027246
    lift_coefficient: 1.378368307099872
    aero_power_W: 0.0021877537478277556
    damping_power_W: 0.0
    input_power_W: 0.0021877537870734747
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.017617545889226562
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.864576987341564, 0.13069521144743199]
    - [-0.864576987341564, -0.13069521144743199]
    stable: true
    periodicity_residual: 1.7629102533560388e-08
  verification: {status: verified, energy_balance_error: 1.7938818947366797e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751712925337, 0.13069485276354578]
  - [-0.8645751712925337, -0.13069485276354578]
  arclength: 15.976900436435992
  newton_iterations: 2
