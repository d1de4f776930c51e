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
    solve_time_s: 0.03064703800191637
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.044598669999686535
  continuation: {corrector: Newton (condensed collocation), time_s: 0.18473035699571483, jacobian_evaluations: 224,
    rejected_steps: 1, folds_stepped_over: 0, points: 85, continuation_time_s: 0.18477472900121938, start_time_s: 0.07504655799857574,
    start: harmonic balance, verification_time_s: 1.5806104259972926, total_time_s: 1.8404317129970877}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.16416814700642135
  wall_time_s: 2.012186091997137
  date: '2026-12-16T20:18:18Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 85
  special_points:
  - kind: fold
    parameter: 19.85060946313944
    frequency_hz: 19.8506094631
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173244571767
    mean_lift_gf: 16.53286777344015
    aero_power_W: 0.971280324925344
    collocation_multipliers:
    - [0.9999999999999021, 0.0]
    - [0.07994308152917173, 0.0]
    floquet_multipliers:
    - [0.07994564112518343, 0.0]
    - [1.0000215157187293, 0.0]
    periodicity_residual: 5.310226060306425e-07
  - kind: fold
    parameter: 18.552229383294314
    frequency_hz: 18.5522293833
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.22448172260631
    mean_lift_gf: 2.6062523192844864
    aero_power_W: 0.06122463807870447
    collocation_multipliers:
    - [1.000000000000974, 0.0]
    - [0.34375296959644186, 0.0]
    floquet_multipliers:
    - [0.3437558579740352, 0.0]
    - [1.0000159344624355, 0.0]
    periodicity_residual: 1.513925749056951e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25294480997704, parameter: 16.390356700671624, frequency_hz: 16.39035670065065,
      stable: true}
    mean_lift: {value_gf: 22.563529797002783, parameter: 18.651589543428116, frequency_hz: 18.65158954345915,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.85060946313944, sweep: increasing, from_stroke_amplitude_deg: 76.24173244571767,
    to_stroke_amplitude_deg: 16.428793225947313}
  - {direction: up, parameter: 18.552229383294314, sweep: decreasing, from_stroke_amplitude_deg: 32.22448172260631,
    to_stroke_amplitude_deg: 95.22068828521738}
  hysteresis_band: [18.552229383294314, 19.85060946313944]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128393, -1.134464007689319, 74.13498930682447, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409618
    mean_lift_N: 0.08172624919103935
    mean_lift_gf: 8.333758132597712
    mean_drag_N: 0.038109575699819084
    lift_to_drag: 2.1445069300896815
    lift_coefficient: 1.3520910767991197
    aero_power_W: 0.34994512540876965
    damping_power_W: 0.0
    input_power_W: 0.3499451284297924
    rotation_amplitude_deg: 64.99999984172744
    alpha_midstroke_deg: 25.000000158272552
    flip_phase_deg: -0.01613128060846254
    flip_duration: .nan
    floquet_multipliers:
    - [-0.10161964090520578, 0.20407134467672164]
    - [-0.10161964090520578, -0.20407134467672164]
    stable: true
    periodicity_residual: 2.507277267829746e-08
  verification: {status: verified, energy_balance_error: 8.632847037582611e-09}
  stable: true
  collocation_multipliers:
  - [-0.10161457927053542, 0.2040667227486486]
  - [-0.10161457927053542, -0.2040667227486486]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.04866412797202
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957435, -1.134464007817954, 74.92831473669315, 0.0]
  metrics:
    stroke_amplitude_deg: 89.4476539180411
    mean_lift_N: 0.08276880599923037
    mean_lift_gf: 8.440069340624001
    mean_drag_N: 0.03859572792354019
    lift_to_drag: 2.14450692996901
    lift_coefficient: 1.351959111480312
    aero_power_W: 0.35663947522107614
    damping_power_W: 0.0
    input_power_W: 0.35663947832449355
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261947
    flip_phase_deg: -0.03306879497225577
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922260096043309, 0.2043717468808592]
    - [-0.09922260096043309, -0.2043717468808592]
    stable: true
    periodicity_residual: 9.063111021092353e-09
  verification: {status: verified, energy_balance_error: 8.701833645906568e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427544333501, 0.20437328878113273]
  - [-0.09922427544333501, -0.20437328878113273]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.111917273110983
  frequency_hz: 12.1119172731
  initial_state: [1.1237966977243947, -1.1344640079792554, 75.96005751063961, 0.0]
  metrics:
    stroke_amplitude_deg: 89.71616915946494
    mean_lift_N: 0.08413262115926096
    mean_lift_gf: 8.57913978364283
    mean_drag_N: 0.03923168537697158
    lift_to_drag: 2.1445069298156016
    lift_coefficient: 1.3517916417296791
    aero_power_W: 0.36546035669067384
    damping_power_W: 0.0
    input_power_W: 0.36546035990360387
    rotation_amplitude_deg: 64.99999984629378
    alpha_midstroke_deg: 25.000000153706218
    flip_phase_deg: -0.03611669416046972
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09611984041483501, 0.20473567595787737]
    - [-0.09611984041483501, -0.20473567595787737]
    stable: true
    periodicity_residual: 2.17094219286006e-07
  verification: {status: verified, energy_balance_error: 8.791459719417277e-09}
  stable: true
  collocation_multipliers:
  - [-0.09612991595874398, 0.20474409919622077]
  - [-0.09612991595874398, -0.20474409919622077]
  arclength: 0.115
  newton_iterations: 2
- parameter: 12.194129090664337
  frequency_hz: 12.1941290907
  initial_state: [1.1178889405503907, -1.1344640081794461, 77.3018514754593, 0.0]
  metrics:
    stroke_amplitude_deg: 90.05975139039286
    mean_lift_N: 0.08591962591781875
    mean_lift_gf: 8.76136355613984
    mean_drag_N: 0.04006497938104514
    lift_to_drag: 2.144506929622122
    lift_coefficient: 1.3515803980321404
    aero_power_W: 0.37712664887454084
    damping_power_W: 0.0
    input_power_W: 0.3771266522220365
    rotation_amplitude_deg: 64.9999998495206
    alpha_midstroke_deg: 25.00000015047939
    flip_phase_deg: 0.0028053172951346714
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09210839515623209, 0.20516482064182123]
    - [-0.09210839515623209, -0.20516482064182123]
    stable: true
    periodicity_residual: 3.8063209866208726e-08
  verification: {status: verified, energy_balance_error: 8.876316881409307e-09}
  stable: true
  collocation_multipliers:
  - [-0.09209341476691085, 0.20515037505719919]
  - [-0.09209341476691085, -0.20515037505719919]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 12.300974594032175
  frequency_hz: 12.300974594
  initial_state: [1.1098462019784539, -1.1344640084246953, 79.04682129868766, 0.0]
  metrics:
    stroke_amplitude_deg: 90.49729787421998
    mean_lift_N: 0.08826602901196251
    mean_lift_gf: 9.000630083867836
    mean_drag_N: 0.04115912511296304
    lift_to_drag: 2.144506929379876
    lift_coefficient: 1.3513128070624374
    aero_power_W: 0.3926296246069585
    damping_power_W: 0.0
    input_power_W: 0.3926296281116066
    rotation_amplitude_deg: 64.99999985356055
    alpha_midstroke_deg: 25.00000014643945
    flip_phase_deg: 0.036692536695660444
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.08692915707789195, 0.20564972329758835]
    - [-0.08692915707789195, -0.20564972329758835]
    stable: true
    periodicity_residual: 4.5762101299292316e-07
  verification: {status: verified, energy_balance_error: 8.92609185943904e-09}
  stable: true
  collocation_multipliers:
  - [-0.08693078936271698, 0.20565341052180228]
  - [-0.08693078936271698, -0.20565341052180228]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 12.439821777284429
  frequency_hz: 12.4398217773
  initial_state: [1.0987843920000455, -1.1344640087202928, 81.31586483860654, 0.0]
  metrics:
    stroke_amplitude_deg: 91.05065387295997
    mean_lift_N: 0.09135480224347504
    mean_lift_gf: 9.315597298106391
    mean_drag_N: 0.042599443725121415
    lift_to_drag: 2.1445069290799683
    lift_coefficient: 1.3509817997103366
    aero_power_W: 0.4133530312341674
    damping_power_W: 0.0
    input_power_W: 0.4133530349508061
    rotation_amplitude_deg: 64.99999985856452
    alpha_midstroke_deg: 25.00000014143547
    flip_phase_deg: 0.036412555408504514
    flip_duration: .nan
    floquet_multipliers:
    - [-0.08025298602403236, 0.20616100872330387]
    - [-0.08025298602403236, -0.20616100872330387]
    stable: true
    periodicity_residual: 2.3370469365438537e-07
  verification: {status: verified, energy_balance_error: 8.991439289786254e-09}
  stable: true
  collocation_multipliers:
  - [-0.0802487556600695, 0.20615536283231015]
  - [-0.0802487556600695, -0.20615536283231015]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 12.620233611431088
  frequency_hz: 12.6202336114
  initial_state: [1.083389891776246, -1.1344640090694162, 84.26532620381745, 0.0]
  metrics:
    stroke_amplitude_deg: 91.74389713661377
    mean_lift_N: 0.09543227423495486
    mean_lift_gf: 9.731383727873927
    mean_drag_N: 0.04450080014066179
    lift_to_drag: 2.144506928713746
    lift_coefficient: 1.3505749420661999
    aero_power_W: 0.44124926849762497
    damping_power_W: 0.0
    input_power_W: 0.4412492725661488
    rotation_amplitude_deg: 64.99999986467681
    alpha_midstroke_deg: 25.000000135323198
    flip_phase_deg: -0.020347539843545155
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07166265902015445, 0.20662981027911942]
    - [-0.07166265902015445, -0.20662981027911942]
    stable: true
    periodicity_residual: 2.4718558240180945e-07
  verification: {status: verified, energy_balance_error: 9.220465854803054e-09}
  stable: true
  collocation_multipliers:
  - [-0.0716713431432288, 0.20663753223215417]
  - [-0.0716713431432288, -0.20663753223215417]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 12.814475344453054
  frequency_hz: 12.8144753445
  initial_state: [1.0655398195761587, -1.1344640094065221, 87.44098401175636, 0.0]
  metrics:
    stroke_amplitude_deg: 92.4577519421189
    mean_lift_N: 0.09989931995174724
    mean_lift_gf: 10.186895622026608
    mean_drag_N: 0.04658381776772985
    lift_to_drag: 2.1445069283469245
    lift_coefficient: 1.3501648086890536
    aero_power_W: 0.4725011799832028
    damping_power_W: 0.0
    input_power_W: 0.4725011843923129
    rotation_amplitude_deg: 64.99999987080261
    alpha_midstroke_deg: 25.000000129197385
    flip_phase_deg: 0.028621735462791384
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06250872155009982, 0.2068957734706089]
    - [-0.06250872155009982, -0.2068957734706089]
    stable: true
    periodicity_residual: 4.623373584827609e-07
  verification: {status: verified, energy_balance_error: 9.331426625360375e-09}
  stable: true
  collocation_multipliers:
  - [-0.06251529011072109, 0.20690448358652755]
  - [-0.06251529011072109, -0.20690448358652755]
  arclength: 0.8378015000000001
  newton_iterations: 2
- parameter: 13.00858735537892
  frequency_hz: 13.0085873554
  initial_state: [1.0463966667671185, -1.1344640097085228, 90.61344564289486, 0.0]
  metrics:
    stroke_amplitude_deg: 93.1374647919233
    mean_lift_N: 0.10443851289598174
    mean_lift_gf: 10.649764485933703
    mean_drag_N: 0.04870047819946953
    lift_to_drag: 2.144506928006291
    lift_coefficient: 1.3497836108075236
    aero_power_W: 0.5049812843367951
    damping_power_W: 0.0
    input_power_W: 0.5049812891104372
    rotation_amplitude_deg: 64.99999987649223
    alpha_midstroke_deg: 25.00000012350778
    flip_phase_deg: -0.0023642627083807345
    flip_duration: .nan
    floquet_multipliers:
    - [-0.053446443323916445, 0.2069209798368363]
    - [-0.053446443323916445, -0.2069209798368363]
    stable: true
    periodicity_residual: 2.2077910021196128e-08
  verification: {status: verified, energy_balance_error: 9.453106758913335e-09}
  stable: true
  collocation_multipliers:
  - [-0.05344294558530571, 0.20691573861886114]
  - [-0.05344294558530571, -0.20691573861886114]
  arclength: 1.0378015
  newton_iterations: 2
- parameter: 13.20256437448485
  frequency_hz: 13.2025643745
  initial_state: [1.0259768415398314, -1.134464009980041, 93.78152121452766, 0.0]
  metrics:
    stroke_amplitude_deg: 93.78304422120213
    mean_lift_N: 0.10904399604102832
    mean_lift_gf: 11.11939306909376
    mean_drag_N: 0.05084805025950842
    lift_to_drag: 2.1445069276896698
    lift_coefficient: 1.3494260511818492
    aero_power_W: 0.5386645366674262
    damping_power_W: 0.0
    input_power_W: 0.5386645418727575
    rotation_amplitude_deg: 64.99999988178139
    alpha_midstroke_deg: 25.00000011821861
    flip_phase_deg: -0.024039800915463535
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04446237820251574, 0.20671060401940658]
    - [-0.04446237820251574, -0.20671060401940658]
    stable: true
    periodicity_residual: 5.4115890306629796e-08
  verification: {status: verified, energy_balance_error: 9.663400637115937e-09}
  stable: true
  collocation_multipliers:
  - [-0.04444923586503878, 0.20669291607827855]
  - [-0.04444923586503878, -0.20669291607827855]
  arclength: 1.2378015
  newton_iterations: 2
- parameter: 13.396400019316225
  frequency_hz: 13.3964000193
  initial_state: [1.004295708162219, -1.134464010225001, 96.94446997090652, 0.0]
  metrics:
    stroke_amplitude_deg: 94.39438164541438
    mean_lift_N: 0.11370979501653909
    mean_lift_gf: 11.595172155276174
    mean_drag_N: 0.05302374805320085
    lift_to_drag: 2.144506927395051
    lift_coefficient: 1.3490931641134456
    aero_power_W: 0.5735217693173658
    damping_power_W: 0.0
    input_power_W: 0.5735217748776664
    rotation_amplitude_deg: 64.99999988670295
    alpha_midstroke_deg: 25.000000113297055
    flip_phase_deg: -0.03525069435927794
    flip_duration: .nan
    floquet_multipliers:
    - [-0.035543243492732565, 0.20626763072888205]
    - [-0.035543243492732565, -0.20626763072888205]
    stable: true
    periodicity_residual: 2.968251711124416e-07
  verification: {status: verified, energy_balance_error: 9.695012304508137e-09}
  stable: true
  collocation_multipliers:
  - [-0.03554786073425191, 0.20627164360065717]
  - [-0.03554786073425191, -0.20627164360065717]
  arclength: 1.4378015
  newton_iterations: 2
- parameter: 13.590088118131476
  frequency_hz: 13.5900881181
  initial_state: [0.9813664127218529, -1.1344640104467285, 100.10170387542756, 0.0]
  metrics:
    stroke_amplitude_deg: 94.97140582161099
    mean_lift_N: 0.11842934069701422
    mean_lift_gf: 12.076431880103218
    mean_drag_N: 0.055224508347068706
    lift_to_drag: 2.1445069271187163
    lift_coefficient: 1.348781510342954
    aero_power_W: 0.609515106797591
    damping_power_W: 0.0
    input_power_W: 0.6095151128320719
    rotation_amplitude_deg: 64.99999989128607
    alpha_midstroke_deg: 25.000000108713937
    flip_phase_deg: -0.03633519081359631
    flip_duration: .nan
    floquet_multipliers:
    - [-0.026675637422268562, 0.20559271974011592]
    - [-0.026675637422268562, -0.20559271974011592]
    stable: true
    periodicity_residual: 1.8785489880502825e-07
  verification: {status: verified, energy_balance_error: 9.900461510993215e-09}
  stable: true
  collocation_multipliers:
  - [-0.02668844222462699, 0.20560956124615787]
  - [-0.02668844222462699, -0.20560956124615787]
  arclength: 1.6378015
  newton_iterations: 2
- parameter: 13.783621769870335
  frequency_hz: 13.7836217699
  initial_state: [0.9571996907400869, -1.1344640106480623, 103.25290329156941, 0.0]
  metrics:
    stroke_amplitude_deg: 95.51392299145176
    mean_lift_N: 0.1231956369767565
    mean_lift_gf: 12.562458839334177
    mean_drag_N: 0.05744706880329829
    lift_to_drag: 2.1445069268648793
    lift_coefficient: 1.3484903345517723
    aero_power_W: 0.6465996774712125
    damping_power_W: 0.0
    input_power_W: 0.646599683930072
    rotation_amplitude_deg: 64.9999998955571
    alpha_midstroke_deg: 25.0000001044429
    flip_phase_deg: -0.027810837804732726
    flip_duration: .nan
    floquet_multipliers:
    - [-0.01784589158873003, 0.2046842759367625]
    - [-0.01784589158873003, -0.2046842759367625]
    stable: true
    periodicity_residual: 5.459461068613933e-07
  verification: {status: verified, energy_balance_error: 9.988961652472128e-09}
  stable: true
  collocation_multipliers:
  - [-0.017848240232258884, 0.20468961204716024]
  - [-0.017848240232258884, -0.20468961204716024]
  arclength: 1.8378014999999999
  newton_iterations: 2
- parameter: 13.976993000029566
  frequency_hz: 13.976993
  initial_state: [0.9318047031531429, -1.134464010831439, 106.39808164182288, 0.0]
  metrics:
    stroke_amplitude_deg: 96.02182220720589
    mean_lift_N: 0.12800151745742133
    mean_lift_gf: 13.052522263710985
    mean_drag_N: 0.05968808767560993
    lift_to_drag: 2.1445069266262657
    lift_coefficient: 1.3482185784601073
    aero_power_W: 0.6847252511766861
    damping_power_W: 0.0
    input_power_W: 0.6847252580734884
    rotation_amplitude_deg: 64.99999989954019
    alpha_midstroke_deg: 25.000000100459815
    flip_phase_deg: -0.006759249530654984
    flip_duration: .nan
    floquet_multipliers:
    - [-0.00904086662998577, 0.20353845791325456]
    - [-0.00904086662998577, -0.20353845791325456]
    stable: true
    periodicity_residual: 2.4625473114219987e-08
  verification: {status: verified, energy_balance_error: 1.0072364293707737e-08}
  stable: true
  collocation_multipliers:
  - [-0.009038018313425128, 0.20353254093558604]
  - [-0.009038018313425128, -0.20353254093558604]
  arclength: 2.0378015
  newton_iterations: 2
- parameter: 14.170194354773939
  frequency_hz: 14.1701943548
  initial_state: [0.9051871718504894, -1.1344640109989357, 109.53713940025402, 0.0]
  metrics:
    stroke_amplitude_deg: 96.49483988550388
    mean_lift_N: 0.1328387936071495
    mean_lift_gf: 13.545787155363913
    mean_drag_N: 0.06194374658883863
    lift_to_drag: 2.1445069264035306
    lift_coefficient: 1.34796215865336
    aero_power_W: 0.723828538650081
    damping_power_W: 0.0
    input_power_W: 0.7238285460716629
    rotation_amplitude_deg: 64.99999990325648
    alpha_midstroke_deg: 25.000000096743513
    flip_phase_deg: 0.026509295162520864
    flip_duration: .nan
    floquet_multipliers:
    - [-0.00024592378739102597, 0.20214855494816328]
    - [-0.00024592378739102597, -0.20214855494816328]
    stable: true
    periodicity_residual: 1.2075216019922558e-07
  verification: {status: verified, energy_balance_error: 1.0253231852854764e-08}
  stable: true
  collocation_multipliers:
  - [-0.00023510198716827566, 0.20212839032840016]
  - [-0.00023510198716827566, -0.20212839032840016]
  arclength: 2.2378015
  newton_iterations: 2
- parameter: 14.363216680770686
  frequency_hz: 14.3632166808
  initial_state: [0.8773507326077131, -1.134464011152353, 112.67030422578314, 0.0]
  metrics:
    stroke_amplitude_deg: 96.93261320274162
    mean_lift_N: 0.13769913537731565
    mean_lift_gf: 14.041404085729138
    mean_drag_N: 0.06421016117751774
    lift_to_drag: 2.1445069261954917
    lift_coefficient: 1.3477226213020117
    aero_power_W: 0.7638410179449798
    damping_power_W: 0.0
    input_power_W: 0.7638410257744124
    rotation_amplitude_deg: 64.9999999067255
    alpha_midstroke_deg: 25.000000093274497
    flip_phase_deg: -0.016865117351737312
    flip_duration: .nan
    floquet_multipliers:
    - [0.008552593789877931, 0.2005054880643336]
    - [0.008552593789877931, -0.2005054880643336]
    stable: true
    periodicity_residual: 3.5193268757137233e-07
  verification: {status: verified, energy_balance_error: 1.0250081211332704e-08}
  stable: true
  collocation_multipliers:
  - [0.008551556317403442, 0.20050432146206282]
  - [0.008551556317403442, -0.20050432146206282]
  arclength: 2.4378015000000004
  newton_iterations: 2
- parameter: 14.556050850273035
  frequency_hz: 14.5560508503
  initial_state: [0.8482964361651083, -1.1344640112932376, 115.79770094903394, 0.0]
  metrics:
    stroke_amplitude_deg: 97.33482015971487
    mean_lift_N: 0.142573386306483
    mean_lift_gf: 14.538439355588606
    mean_drag_N: 0.06648306171355775
    lift_to_drag: 2.144506926001098
    lift_coefficient: 1.3474958806149773
    aero_power_W: 0.8046818536093501
    damping_power_W: 0.0
    input_power_W: 0.8046818620126099
    rotation_amplitude_deg: 64.99999990996467
    alpha_midstroke_deg: 25.00000009003533
    flip_phase_deg: 0.031648067074972676
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.017369802421062387, 0.19859677404005105]
    - [0.017369802421062387, -0.19859677404005105]
    stable: true
    periodicity_residual: 3.5275796854097356e-07
  verification: {status: verified, energy_balance_error: 1.0442959214605139e-08}
  stable: true
  collocation_multipliers:
  - [0.017365716028302725, 0.19860191107776448]
  - [0.017365716028302725, -0.19860191107776448]
  arclength: 2.6378015000000006
  newton_iterations: 2
- parameter: 14.748686450034816
  frequency_hz: 14.74868645
  initial_state: [0.8180221044883598, -1.1344640114229314, 118.91950768623055, 0.0]
  metrics:
    stroke_amplitude_deg: 97.70090654314434
    mean_lift_N: 0.14745179161205643
    mean_lift_gf: 15.035898253945684
    mean_drag_N: 0.06875789946713128
    lift_to_drag: 2.144506925819391
    lift_coefficient: 1.347282759632095
    aero_power_W: 0.846260554986302
    damping_power_W: 0.0
    input_power_W: 0.8462605638414205
    rotation_amplitude_deg: 64.99999991298978
    alpha_midstroke_deg: 25.00000008701023
    flip_phase_deg: 0.02795428190940521
    flip_duration: .nan
    floquet_multipliers:
    - [0.026220815229699344, 0.19640697106464994]
    - [0.026220815229699344, -0.19640697106464994]
    stable: true
    periodicity_residual: 3.598240712241886e-07
  verification: {status: verified, energy_balance_error: 1.046382024008145e-08}
  stable: true
  collocation_multipliers:
  - [0.02620834452517739, 0.19643619907158966]
  - [0.02620834452517739, -0.19643619907158966]
  arclength: 2.8378015000000008
  newton_iterations: 2
- parameter: 14.941111558139465
  frequency_hz: 14.9411115581
  initial_state: [0.7865231403764581, -1.1344640115426041, 122.03600327881281, 0.0]
  metrics:
    stroke_amplitude_deg: 98.03046191865923
    mean_lift_N: 0.15232426561168738
    mean_lift_gf: 15.532752327419391
    mean_drag_N: 0.07102997140731956
    lift_to_drag: 2.144506925649565
    lift_coefficient: 1.3470811196146633
    aero_power_W: 0.8884785891126926
    damping_power_W: 0.0
    input_power_W: 0.888478598502756
    rotation_amplitude_deg: 64.99999991581528
    alpha_midstroke_deg: 25.000000084184723
    flip_phase_deg: 0.028566824658354733
    flip_duration: .nan
    floquet_multipliers:
    - [0.03512126708305757, 0.19391562766527354]
    - [0.03512126708305757, -0.19391562766527354]
    stable: true
    periodicity_residual: 2.178401256308702e-08
  verification: {status: verified, energy_balance_error: 1.0568699583011448e-08}
  stable: true
  collocation_multipliers:
  - [0.03511996703024928, 0.19391724258444484]
  - [0.03511996703024928, -0.19391724258444484]
  arclength: 3.037801500000001
  newton_iterations: 2
- parameter: 15.133314062304548
  frequency_hz: 15.1333140623
  initial_state: [0.7537912921449013, -1.1344640116532623, 125.14706417824692, 0.0]
  metrics:
    stroke_amplitude_deg: 98.32276216333523
    mean_lift_N: 0.15717941999908577
    mean_lift_gf: 16.0278402919535
    mean_drag_N: 0.07329396707968819
    lift_to_drag: 2.1445069254907967
    lift_coefficient: 1.346889668514258
    aero_power_W: 0.9312202837111828
    damping_power_W: 0.0
    input_power_W: 0.9312202936517081
    rotation_amplitude_deg: 64.9999999184537
    alpha_midstroke_deg: 25.0000000815463
    flip_phase_deg: -0.02492945932206648
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.04408816922836464, 0.19109849546571991]
    - [0.04408816922836464, -0.19109849546571991]
    stable: true
    periodicity_residual: 5.956592680040498e-07
  verification: {status: verified, energy_balance_error: 1.0674730092935498e-08}
  stable: true
  collocation_multipliers:
  - [0.044094024021275595, 0.19108456335727061]
  - [0.044094024021275595, -0.19108456335727061]
  arclength: 3.237801500000001
  newton_iterations: 2
- parameter: 15.325279180991505
  frequency_hz: 15.325279181
  initial_state: [0.7198150456532503, -1.1344640117557934, 128.25269292161872, 0.0]
  metrics:
    stroke_amplitude_deg: 98.57711797902596
    mean_lift_N: 0.16200565354541124
    mean_lift_gf: 16.519979151434104
    mean_drag_N: 0.07554447674238436
    lift_to_drag: 2.1445069253424016
    lift_coefficient: 1.3467088627364006
    aero_power_W: 0.9743630892426915
    damping_power_W: 0.0
    input_power_W: 0.9743630996486178
    rotation_amplitude_deg: 64.99999992091689
    alpha_midstroke_deg: 25.0000000790831
    flip_phase_deg: -0.008907747354007315
    flip_duration: .nan
    floquet_multipliers:
    - [0.05313854748531626, 0.18792533669813105]
    - [0.05313854748531626, -0.18792533669813105]
    stable: true
    periodicity_residual: 1.4294568792905048e-07
  verification: {status: verified, energy_balance_error: 1.0679721179463025e-08}
  stable: true
  collocation_multipliers:
  - [0.053141027434696717, 0.18791426149970328]
  - [0.053141027434696717, -0.18791426149970328]
  arclength: 3.4378015000000013
  newton_iterations: 2
- parameter: 15.516991940335759
  frequency_hz: 15.5169919403
  initial_state: [0.6845797857503513, -1.1344640118509597, 131.35228098316978, 0.0]
  metrics:
    stroke_amplitude_deg: 98.79271269410103
    mean_lift_N: 0.166789905356426
    mean_lift_gf: 17.007837065300176
    mean_drag_N: 0.0777754100004024
    lift_to_drag: 2.144506925203776
    lift_coefficient: 1.3465343695074807
    aero_power_W: 1.0177645947442464
    damping_power_W: 0.0
    input_power_W: 1.0177646057781509
    rotation_amplitude_deg: 64.99999992321497
    alpha_midstroke_deg: 25.000000076785025
    flip_phase_deg: -0.012920397973971365
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.06229156259674375, 0.18435800284890067]
    - [0.06229156259674375, -0.18435800284890067]
    stable: true
    periodicity_residual: 4.624931490604775e-08
  verification: {status: verified, energy_balance_error: 1.0841312808618155e-08}
  stable: true
  collocation_multipliers:
  - [0.06229736015745886, 0.18433527930626842]
  - [0.06229736015745886, -0.18433527930626842]
  arclength: 3.6378015000000015
  newton_iterations: 2
- parameter: 15.708434175817452
  frequency_hz: 15.7084341758
  initial_state: [0.6480664307725753, -1.1344640119394338, 134.44511691950092, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96850015363196
    mean_lift_N: 0.17151856471120294
    mean_lift_gf: 17.490026126271758
    mean_drag_N: 0.07998042007034116
    lift_to_drag: 2.14450692507436
    lift_coefficient: 1.3463684763038088
    aero_power_W: 1.0612723172342213
    damping_power_W: 0.0
    input_power_W: 1.0612723286900019
    rotation_amplitude_deg: 64.99999992535729
    alpha_midstroke_deg: 25.000000074642717
    flip_phase_deg: 0.029973205678576628
    flip_duration: .nan
    floquet_multipliers:
    - [0.07156709653703816, 0.18035053620683678]
    - [0.07156709653703816, -0.18035053620683678]
    stable: true
    periodicity_residual: 4.3612501688568825e-07
  verification: {status: verified, energy_balance_error: 1.0794383530699858e-08}
  stable: true
  collocation_multipliers:
  - [0.07156593567646027, 0.18034739183662246]
  - [0.07156593567646027, -0.18034739183662246]
  arclength: 3.8378015000000016
  newton_iterations: 2
- parameter: 15.89958648619508
  frequency_hz: 15.8995864862
  initial_state: [0.6102528132152616, -1.1344640120217968, 137.52981792263265, 0.0]
  metrics:
    stroke_amplitude_deg: 99.10340816390924
    mean_lift_N: 0.17617668660898783
    mean_lift_gf: 17.965022368391637
    mean_drag_N: 0.08215253798389777
    lift_to_drag: 2.144506924953666
    lift_coefficient: 1.3462080089584716
    aero_power_W: 1.104714329861974
    damping_power_W: 0.0
    input_power_W: 1.104714341973248
    rotation_amplitude_deg: 64.9999999273519
    alpha_midstroke_deg: 25.000000072648103
    flip_phase_deg: 0.036556598934544875
    flip_duration: .nan
    floquet_multipliers:
    - [0.08098634642745935, 0.17584499080664281]
    - [0.08098634642745935, -0.17584499080664281]
    stable: true
    periodicity_residual: 4.1893377849762646e-07
  verification: {status: verified, energy_balance_error: 1.0963263102090892e-08}
  stable: true
  collocation_multipliers:
  - [0.08098613640274943, 0.17583723391176512]
  - [0.08098613640274943, -0.17583723391176512]
  arclength: 4.037801500000001
  newton_iterations: 2
- parameter: 16.09042615028643
  frequency_hz: 16.0904261503
  initial_state: [0.5711115369546955, -1.1344640120985563, 140.60446905922097, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19607657313217
    mean_lift_N: 0.18074816873415891
    mean_lift_gf: 18.43118381242921
    mean_drag_N: 0.08428425510798383
    lift_to_drag: 2.144506924841263
    lift_coefficient: 1.3460537239408554
    aero_power_W: 1.147902331416072
    damping_power_W: 0.0
    input_power_W: 1.147902343941423
    rotation_amplitude_deg: 64.99999992920607
    alpha_midstroke_deg: 25.000000070793927
    flip_phase_deg: -0.02172603013998364
    flip_duration: .nan
    floquet_multipliers:
    - [0.09057325976896474, 0.17076827314313855]
    - [0.09057325976896474, -0.17076827314313855]
    stable: true
    periodicity_residual: 3.290130714027527e-07
  verification: {status: verified, energy_balance_error: 1.0911512871084681e-08}
  stable: true
  collocation_multipliers:
  - [0.0905679184589814, 0.17078954893571105]
  - [0.0905679184589814, -0.17078954893571105]
  arclength: 4.2378015000000016
  newton_iterations: 2
- parameter: 16.28092756957741
  frequency_hz: 16.2809275696
  initial_state: [0.5306112385435606, -1.1344640121701526, 143.6663864414891, 0.0]
  metrics:
    stroke_amplitude_deg: 99.2451095710188
    mean_lift_N: 0.18521564516940625
    mean_lift_gf: 18.886739627641067
    mean_drag_N: 0.0863674735823675
    lift_to_drag: 2.1445069247367594
    lift_coefficient: 1.34590287361081
    aero_power_W: 1.1906289553492857
    damping_power_W: 0.0
    input_power_W: 1.190628968507572
    rotation_amplitude_deg: 64.99999993092602
    alpha_midstroke_deg: 25.000000069073973
    flip_phase_deg: 0.03483230067966047
    flip_duration: .nan
    floquet_multipliers:
    - [0.10035309854721425, 0.16502707862053212]
    - [0.10035309854721425, -0.16502707862053212]
    stable: true
    periodicity_residual: 4.05956520463853e-07
  verification: {status: verified, energy_balance_error: 1.1051542156641022e-08}
  stable: true
  collocation_multipliers:
  - [0.10034877270647875, 0.1650447884154829]
  - [0.10034877270647875, -0.1650447884154829]
  arclength: 4.437801500000002
  newton_iterations: 2
- parameter: 16.471061507136845
  frequency_hz: 16.4710615071
  initial_state: [0.4887150440644798, -1.134464012236963, 146.71179920070375, 0.0]
  metrics:
    stroke_amplitude_deg: 99.248674070561
    mean_lift_N: 0.18955989518002817
    mean_lift_gf: 19.329729844547135
    mean_drag_N: 0.08839323063157477
    lift_to_drag: 2.1445069246322563
    lift_coefficient: 1.3457563143838567
    aero_power_W: 1.2326628338734593
    damping_power_W: 0.0
    input_power_W: 1.2326628474595267
    rotation_amplitude_deg: 64.99999993251691
    alpha_midstroke_deg: 25.000000067483086
    flip_phase_deg: 0.03014432403532579
    flip_duration: .nan
    floquet_multipliers:
    - [0.11035455066650526, 0.1584995862781571]
    - [0.11035455066650526, -0.1584995862781571]
    stable: true
    periodicity_residual: 1.9859242530415623e-07
  verification: {status: verified, energy_balance_error: 1.1021722128010251e-08}
  stable: true
  collocation_multipliers:
  - [0.11034906145988106, 0.1585484233491774]
  - [0.11034906145988106, -0.1585484233491774]
  arclength: 4.637801500000002
  newton_iterations: 2
- parameter: 16.660793608219496
  frequency_hz: 16.6607936082
  initial_state: [0.44538036151388377, -1.1344640122993137, 149.73593291485386, 0.0]
  metrics:
    stroke_amplitude_deg: 99.20488798284929
    mean_lift_N: 0.1937603199415467
    mean_lift_gf: 19.758053967618572
    mean_drag_N: 0.09035192086505983
    lift_to_drag: 2.144506924550357
    lift_coefficient: 1.3456121599699893
    aero_power_W: 1.2737524685776351
    damping_power_W: 0.0
    input_power_W: 1.2737524827447704
    rotation_amplitude_deg: 64.99999993398328
    alpha_midstroke_deg: 25.00000006601672
    flip_phase_deg: -0.033353143643632156
    flip_duration: .nan
    floquet_multipliers:
    - [0.12060876355539965, 0.15102288533539363]
    - [0.12060876355539965, -0.15102288533539363]
    stable: true
    periodicity_residual: 1.978823415935247e-07
  verification: {status: verified, energy_balance_error: 1.1122361239435594e-08}
  stable: true
  collocation_multipliers:
  - [0.1206059621984326, 0.15104150503281016]
  - [0.1206059621984326, -0.15104150503281016]
  arclength: 4.837801500000002
  newton_iterations: 2
- parameter: 16.850084956619273
  frequency_hz: 16.8500849566
  initial_state: [0.4005589892762923, -1.1344640123574732, 152.73220978160379, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11132927223453
    mean_lift_N: 0.19779366202717766
    mean_lift_gf: 20.169340399338985
    mean_drag_N: 0.09223269916754857
    lift_to_drag: 2.1445069244679544
    lift_coefficient: 1.3454704092598209
    aero_power_W: 1.3136134575877878
    damping_power_W: 0.0
    input_power_W: 1.313613472179458
    rotation_amplitude_deg: 64.99999993532816
    alpha_midstroke_deg: 25.00000006467183
    flip_phase_deg: 0.025638868244179817
    flip_duration: .nan
    floquet_multipliers:
    - [0.13115156303436346, 0.1423715913115423]
    - [0.13115156303436346, -0.1423715913115423]
    stable: true
    periodicity_residual: 5.04490023814736e-07
  verification: {status: verified, energy_balance_error: 1.1108039315570603e-08}
  stable: true
  collocation_multipliers:
  - [0.1311503604039167, 0.14240940985208694]
  - [0.1311503604039167, -0.14240940985208694]
  arclength: 5.037801500000002
  newton_iterations: 2
- parameter: 17.038888563166303
  frequency_hz: 17.0388885632
  initial_state: [0.3541946595375016, -1.1344640124116692, 155.69253734573437, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96542102308659
    mean_lift_N: 0.20163484059041614
    mean_lift_gf: 20.56103160512674
    mean_drag_N: 0.09402387014792717
    lift_to_drag: 2.144506924392554
    lift_coefficient: 1.345329511328176
    aero_power_W: 1.351937056154796
    damping_power_W: 0.0
    input_power_W: 1.3519370712799943
    rotation_amplitude_deg: 64.99999993655415
    alpha_midstroke_deg: 25.000000063445853
    flip_phase_deg: 0.032031319214183375
    flip_duration: .nan
    floquet_multipliers:
    - [0.14202255688318205, 0.13221788279270225]
    - [0.14202255688318205, -0.13221788279270225]
    stable: true
    periodicity_residual: 1.7443994478821615e-07
  verification: {status: verified, energy_balance_error: 1.1187797513897864e-08}
  stable: true
  collocation_multipliers:
  - [0.1420207489463239, 0.13223662511373066]
  - [0.1420207489463239, -0.13223662511373066]
  arclength: 5.237801500000002
  newton_iterations: 2
- parameter: 17.22715045197957
  frequency_hz: 17.227150452
  initial_state: [0.3062247523165889, -1.1344640124620733, 158.6060984774304, 0.0]
  metrics:
    stroke_amplitude_deg: 98.7638726664914
    mean_lift_N: 0.20525519371837445
    mean_lift_gf: 20.930204883255183
    mean_drag_N: 0.09571206853672248
    lift_to_drag: 2.144506924323998
    lift_coefficient: 1.3451899418479403
    aero_power_W: 1.3883718131590306
    damping_power_W: 0.0
    input_power_W: 1.3883718286550712
    rotation_amplitude_deg: 64.99999993766211
    alpha_midstroke_deg: 25.00000006233789
    flip_phase_deg: -0.010719454339633444
    flip_duration: .nan
    floquet_multipliers:
    - [0.15326799645100242, 0.12005494722467239]
    - [0.15326799645100242, -0.12005494722467239]
    stable: true
    periodicity_residual: 3.7547022284086954e-07
  verification: {status: verified, energy_balance_error: 1.1161304452474278e-08}
  stable: true
  collocation_multipliers:
  - [0.1532693469895291, 0.12010679204758148]
  - [0.1532693469895291, -0.12010679204758148]
  arclength: 5.437801500000003
  newton_iterations: 2
- parameter: 17.414804451077185
  frequency_hz: 17.4148044511
  initial_state: [0.2565759649999943, -1.1344640125088166, 161.45955700695336, 0.0]
  metrics:
    stroke_amplitude_deg: 98.50310301698178
    mean_lift_N: 0.20862325585452965
    mean_lift_gf: 21.273651639910636
    mean_drag_N: 0.09728262170395983
    lift_to_drag: 2.144506924262278
    lift_coefficient: 1.3450494840395193
    aero_power_W: 1.4225323138307562
    damping_power_W: 0.0
    input_power_W: 1.422532329836171
    rotation_amplitude_deg: 64.99999993865221
    alpha_midstroke_deg: 25.000000061347794
    flip_phase_deg: -0.008399217459846143
    flip_duration: .nan
    floquet_multipliers:
    - [0.16494079196621458, 0.1050131849480832]
    - [0.16494079196621458, -0.1050131849480832]
    stable: true
    periodicity_residual: 4.1528683347214856e-07
  verification: {status: verified, energy_balance_error: 1.125135396617475e-08}
  stable: true
  collocation_multipliers:
  - [0.16493993211093938, 0.10504611984494969]
  - [0.16493993211093938, -0.10504611984494969]
  arclength: 5.637801500000003
  newton_iterations: 2
- parameter: 17.601772160047556
  frequency_hz: 17.60177216
  initial_state: [0.20516629205443004, -1.134464012551972, 164.23552204343164, 0.0]
  metrics:
    stroke_amplitude_deg: 98.17860986275105
    mean_lift_N: 0.21170272503195053
    mean_lift_gf: 21.587670104668824
    mean_drag_N: 0.09871860176443412
    lift_to_drag: 2.1445069242078936
    lift_coefficient: 1.3449076755790346
    aero_power_W: 1.4539781073245117
    damping_power_W: 0.0
    input_power_W: 1.453978123584204
    rotation_amplitude_deg: 64.9999999395227
    alpha_midstroke_deg: 25.0000000604773
    flip_phase_deg: 0.0284438199018832
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.17710275570621475, 0.08532981326956551]
    - [0.17710275570621475, -0.08532981326956551]
    stable: true
    periodicity_residual: 3.601910461149153e-07
  verification: {status: verified, energy_balance_error: 1.1182900207044781e-08}
  stable: true
  collocation_multipliers:
  - [0.17710315667206844, 0.08537118008051216]
  - [0.17710315667206844, -0.08537118008051216]
  arclength: 5.837801500000003
  newton_iterations: 2
- parameter: 17.787956657199743
  frequency_hz: 17.7879566572
  initial_state: [0.15190072556774553, -1.1344640125915615, 166.91218004995304, 0.0]
  metrics:
    stroke_amplitude_deg: 97.78511725654062
    mean_lift_N: 0.21445260636908126
    mean_lift_gf: 21.86807996299259
    mean_drag_N: 0.10000089249095559
    lift_to_drag: 2.1445069241604724
    lift_coefficient: 1.3447645537545858
    aero_power_W: 1.4822159142647593
    damping_power_W: 0.0
    input_power_W: 1.4822159310199843
    rotation_amplitude_deg: 64.99999994027026
    alpha_midstroke_deg: 25.000000059729746
    flip_phase_deg: -0.0269718774933383
    flip_duration: .nan
    floquet_multipliers:
    - [0.18982716261670446, 0.055851874171040566]
    - [0.18982716261670446, -0.055851874171040566]
    stable: true
    periodicity_residual: 5.478650030150407e-07
  verification: {status: verified, energy_balance_error: 1.1304172782505446e-08}
  stable: true
  collocation_multipliers:
  - [0.18982167307049483, 0.055838875305390834]
  - [0.18982167307049483, -0.055838875305390834]
  arclength: 6.037801500000003
  newton_iterations: 2
- parameter: 17.97323790754517
  frequency_hz: 17.9732379075
  initial_state: [0.09667007541826403, -1.1344640126275367, 169.46151665663407, 0.0]
  metrics:
    stroke_amplitude_deg: 97.31618186639484
    mean_lift_N: 0.21682509793882146
    mean_lift_gf: 22.110006774874343
    mean_drag_N: 0.10110720347883359
    lift_to_drag: 2.144506924120525
    lift_coefficient: 1.3446193405010871
    aero_power_W: 1.5066794722614394
    damping_power_W: 0.0
    input_power_W: 1.5066794891378703
    rotation_amplitude_deg: 64.99999994088942
    alpha_midstroke_deg: 25.00000005911058
    flip_phase_deg: -0.03426731478168525
    flip_duration: .nan
    floquet_multipliers:
    - [0.24224104722902157, 0.0]
    - [0.16416263486197288, 0.0]
    stable: true
    periodicity_residual: 5.435429735471368e-07
  verification: {status: verified, energy_balance_error: 1.1201075637571099e-08}
  stable: true
  collocation_multipliers:
  - [0.24224323206426093, 0.0]
  - [0.16414841500705393, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 2
- parameter: 18.157465053183053
  frequency_hz: 18.1574650532
  initial_state: [0.03934927883918805, -1.1344640126597685, 171.8476354139202, 0.0]
  metrics:
    stroke_amplitude_deg: 96.76396564093905
    mean_lift_N: 0.21876433232584533
    mean_lift_gf: 22.307753649395597
    mean_drag_N: 0.10201148332446035
    lift_to_drag: 2.1445069240885153
    lift_coefficient: 1.3444706794201435
    aero_power_W: 1.5267168496838335
    damping_power_W: 0.0
    input_power_W: 1.5267168669439923
    rotation_amplitude_deg: 64.9999999413718
    alpha_midstroke_deg: 25.000000058628206
    flip_phase_deg: 0.03031252201602821
    flip_duration: .nan
    floquet_multipliers:
    - [0.2993842845234395, 0.0]
    - [0.13528196158696346, 0.0]
    stable: true
    periodicity_residual: 6.162491468270377e-07
  verification: {status: verified, energy_balance_error: 1.1305409163568824e-08}
  stable: true
  collocation_multipliers:
  - [0.2994004414049544, 0.0]
  - [0.13524857998741166, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 2
- parameter: 18.34044184559237
  frequency_hz: 18.3404418456
  initial_state: [-0.020210707824902443, -1.1344640126880228, 174.0243562633163, 0.0]
  metrics:
    stroke_amplitude_deg: 96.11864658230348
    mean_lift_N: 0.2202038672853608
    mean_lift_gf: 22.45454536313224
    mean_drag_N: 0.10268274950026432
    lift_to_drag: 2.144506924065117
    lift_coefficient: 1.3443199096745082
    aero_power_W: 1.5415694794668353
    damping_power_W: 0.0
    input_power_W: 1.5415694968168088
    rotation_amplitude_deg: 64.99999994170543
    alpha_midstroke_deg: 25.000000058294578
    flip_phase_deg: -0.0009226215897519867
    flip_duration: .nan
    floquet_multipliers:
    - [0.3446515949681968, 0.0]
    - [0.12005358947160173, 0.0]
    stable: true
    periodicity_residual: 1.2623165626467521e-08
  verification: {status: verified, energy_balance_error: 1.1254746214005418e-08}
  stable: true
  collocation_multipliers:
  - [0.3446405820413687, 0.0]
  - [0.12005757003483883, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 2
- parameter: 18.52191291011965
  frequency_hz: 18.5219129101
  initial_state: [-0.08218038894738801, -1.1344640127119145, 175.93097717027769, 0.0]
  metrics:
    stroke_amplitude_deg: 95.36790543953646
    mean_lift_N: 0.22106280656295013
    mean_lift_gf: 22.54213279386438
    mean_drag_N: 0.10308327946329454
    lift_to_drag: 2.144506924051298
    lift_coefficient: 1.344163462968194
    aero_power_W: 1.5503335799452909
    damping_power_W: 0.0
    input_power_W: 1.5503335973137884
    rotation_amplitude_deg: 64.99999994187307
    alpha_midstroke_deg: 25.000000058126925
    flip_phase_deg: -0.02514964968885382
    flip_duration: .nan
    floquet_multipliers:
    - [0.38733848321586695, 0.0]
    - [0.10951381756964544, 0.0]
    stable: true
    periodicity_residual: 2.1452443135750886e-07
  verification: {status: verified, energy_balance_error: 1.1203071106234752e-08}
  stable: true
  collocation_multipliers:
  - [0.3873226909878072, 0.0]
  - [0.10954406933061465, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 2
- parameter: 18.701531915760455
  frequency_hz: 18.7015319158
  initial_state: [-0.1467630162416016, -1.1344640127308476, 177.48723252259492, 0.0]
  metrics:
    stroke_amplitude_deg: 94.49567338299263
    mean_lift_N: 0.22124110789946957
    mean_lift_gf: 22.560314470228832
    mean_drag_N: 0.10316642274197257
    lift_to_drag: 2.144506924048449
    lift_coefficient: 1.3440028259425392
    aero_power_W: 1.5519204717471542
    damping_power_W: 0.0
    input_power_W: 1.5519204892499276
    rotation_amplitude_deg: 64.99999994185032
    alpha_midstroke_deg: 25.000000058149684
    flip_phase_deg: -0.024661222798141917
    flip_duration: .nan
    floquet_multipliers:
    - [0.42999032334882165, 0.0]
    - [0.10154388916687858, 0.0]
    stable: true
    periodicity_residual: 9.085562140224118e-08
  verification: {status: verified, energy_balance_error: 1.1278138006454053e-08}
  stable: true
  collocation_multipliers:
  - [0.42997191432897885, 0.0]
  - [0.10152694455575116, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 2
- parameter: 18.878814502380898
  frequency_hz: 18.8788145024
  initial_state: [-0.21420288445830485, -1.1344640127439027, 178.58467580433836, 0.0]
  metrics:
    stroke_amplitude_deg: 93.48072104033044
    mean_lift_N: 0.2206113160744412
    mean_lift_gf: 22.496093576750592
    mean_drag_N: 0.10287274599091843
    lift_to_drag: 2.1445069240585517
    lift_coefficient: 1.3438376703046704
    aero_power_W: 1.5449837619245619
    damping_power_W: 0.0
    input_power_W: 1.5449837791902499
    rotation_amplitude_deg: 64.99999994160187
    alpha_midstroke_deg: 25.000000058398122
    flip_phase_deg: 0.023189683656221635
    flip_duration: .nan
    floquet_multipliers:
    - [0.4740596309780588, 0.0]
    - [0.09525440067632339, 0.0]
    stable: true
    periodicity_residual: 4.780296499783808e-08
  verification: {status: verified, energy_balance_error: 1.117531991143632e-08}
  stable: true
  collocation_multipliers:
  - [0.47404276632595677, 0.0]
  - [0.09525941652124346, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 2
- parameter: 19.053058114184886
  frequency_hz: 19.0530581142
  initial_state: [-0.2847921612997809, -1.1344640127496366, 179.07319387425832, 0.0]
  metrics:
    stroke_amplitude_deg: 92.29409190324712
    mean_lift_N: 0.21900630927198725
    mean_lift_gf: 22.332428430910376
    mean_drag_N: 0.1021243190275433
    lift_to_drag: 2.1445069240845607
    lift_coefficient: 1.3436681140266127
    aero_power_W: 1.5278121619251939
    damping_power_W: 0.0
    input_power_W: 1.527812178729648
    rotation_amplitude_deg: 64.99999994107566
    alpha_midstroke_deg: 25.00000005892434
    flip_phase_deg: -0.03009839012238841
    flip_duration: .nan
    floquet_multipliers:
    - [0.5207705089802818, 0.0]
    - [0.09018796212338913, 0.0]
    stable: true
    periodicity_residual: 5.819997252665516e-07
  verification: {status: verified, energy_balance_error: 1.0999031349830865e-08}
  stable: true
  collocation_multipliers:
  - [0.5207372801477747, 0.0]
  - [0.09018502597893738, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 2
- parameter: 19.22319202120472
  frequency_hz: 19.2231920212
  initial_state: [-0.3588811294591029, -1.1344640127457108, 178.73828783699147, 0.0]
  metrics:
    stroke_amplitude_deg: 90.89477222073178
    mean_lift_N: 0.2161981620166038
    mean_lift_gf: 22.04607710243598
    mean_drag_N: 0.10081485845716616
    lift_to_drag: 2.144506924130249
    lift_coefficient: 1.3434940552336452
    aero_power_W: 1.498151345432863
    damping_power_W: 0.0
    input_power_W: 1.4981513615181583
    rotation_amplitude_deg: 64.99999994019187
    alpha_midstroke_deg: 25.000000059808126
    flip_phase_deg: 0.037048385699509405
    flip_duration: .nan
    floquet_multipliers:
    - [0.57146325568176, 0.0]
    - [0.08608835202278256, 0.0]
    stable: true
    periodicity_residual: 2.4597483270348953e-07
  verification: {status: verified, energy_balance_error: 1.0736762473476433e-08}
  stable: true
  collocation_multipliers:
  - [0.5714674583405903, 0.0]
  - [0.08611386462452669, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 2
- parameter: 19.387473502525296
  frequency_hz: 19.3874735025
  initial_state: [-0.43688507719749053, -1.1344640127281282, 177.26116184751757, 0.0]
  metrics:
    stroke_amplitude_deg: 89.22197365737617
    mean_lift_N: 0.21186170555853998
    mean_lift_gf: 21.603881606719927
    mean_drag_N: 0.09879273560148018
    lift_to_drag: 2.1445069242051207
    lift_coefficient: 1.3433183549952494
    aero_power_W: 1.4529054359241524
    damping_power_W: 0.0
    input_power_W: 1.4529054521954325
    rotation_amplitude_deg: 64.99999993882237
    alpha_midstroke_deg: 25.000000061177623
    flip_phase_deg: 0.019856195363601243
    flip_duration: .nan
    floquet_multipliers:
    - [0.6278703046779328, 0.0]
    - [0.08282008452630152, 0.0]
    stable: true
    periodicity_residual: 1.1407098838226368e-06
  verification: {status: verified, energy_balance_error: 1.1199132109029297e-08}
  stable: true
  collocation_multipliers:
  - [0.6278790383131417, 0.0]
  - [0.08282071077614284, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 3
- parameter: 19.542833747379813
  frequency_hz: 19.5428337474
  initial_state: [-0.5192457389607669, -1.1344640126895311, 174.142900325088, 0.0]
  metrics:
    stroke_amplitude_deg: 87.1806212181857
    mean_lift_N: 0.2055065259833859
    mean_lift_gf: 20.955833641802847
    mean_drag_N: 0.09582926669663562
    lift_to_drag: 2.1445069243194035
    lift_coefficient: 1.3431459141952578
    aero_power_W: 1.3876007282264824
    damping_power_W: 0.0
    input_power_W: 1.387600743715381
    rotation_amplitude_deg: 64.99999993674747
    alpha_midstroke_deg: 25.00000006325253
    flip_phase_deg: 0.011543136823486804
    flip_duration: .nan
    floquet_multipliers:
    - [0.08034376019746858, 0.0]
    - [0.6925173703501863, 0.0]
    stable: true
    periodicity_residual: 1.12547291252831e-06
  verification: {status: verified, energy_balance_error: 1.1162359690488397e-08}
  stable: true
  collocation_multipliers:
  - [0.6925256339106196, 0.0]
  - [0.08034399772273121, 0.0]
  arclength: 8.037801500000004
  newton_iterations: 3
- parameter: 19.6832784341802
  frequency_hz: 19.6832784342
  initial_state: [-0.6062097322153023, -1.1344640126149526, 168.55651616304374, 0.0]
  metrics:
    stroke_amplitude_deg: 84.6131745256601
    mean_lift_N: 0.19634987497973766
    mean_lift_gf: 20.022115093302777
    mean_drag_N: 0.09155945021058201
    lift_to_drag: 2.144506924497068
    lift_coefficient: 1.342988673281691
    aero_power_W: 1.29546057490147
    damping_power_W: 0.0
    input_power_W: 1.2954605892296653
    rotation_amplitude_deg: 64.99999993355787
    alpha_midstroke_deg: 25.000000066442126
    flip_phase_deg: -0.01615846757014825
    flip_duration: .nan
    floquet_multipliers:
    - [0.07873665723506851, 0.0]
    - [0.7694030959585103, 0.0]
    stable: true
    periodicity_residual: 2.3564955639068447e-07
  verification: {status: verified, energy_balance_error: 1.1060309681375796e-08}
  stable: true
  collocation_multipliers:
  - [0.7694506538425625, 0.0]
  - [0.07874831087278089, 0.0]
  arclength: 8.237801500000003
  newton_iterations: 3
- parameter: 19.795640749038437
  frequency_hz: 19.795640749
  initial_state: [-0.69674329550558, -1.1344640124701304, 159.0871670604865, 0.0]
  metrics:
    stroke_amplitude_deg: 81.25260160038363
    mean_lift_N: 0.18312084323000463
    mean_lift_gf: 18.67312927758252
    mean_drag_N: 0.08539065139570574
    lift_to_drag: 2.1445069247851376
    lift_coefficient: 1.3428783512807954
    aero_power_W: 1.1663329628679047
    damping_power_W: 0.0
    input_power_W: 1.1663329757311498
    rotation_amplitude_deg: 64.99999992842612
    alpha_midstroke_deg: 25.000000071573876
    flip_phase_deg: -0.009403691869983473
    flip_duration: .nan
    floquet_multipliers:
    - [0.07828546707277895, 0.0]
    - [0.8649913238600059, 0.0]
    stable: true
    periodicity_residual: 2.0173285071801097e-08
  verification: {status: verified, energy_balance_error: 1.1028793152020268e-08}
  stable: true
  collocation_multipliers:
  - [0.8649935373442171, 0.0]
  - [0.07828584423809937, 0.0]
  arclength: 8.437801500000003
  newton_iterations: 3
- parameter: 19.850088977923303
  frequency_hz: 19.8500889779
  initial_state: [-0.7836808191075738, -1.1344640121730358, 143.79392583890944, 0.0]
  metrics:
    stroke_amplitude_deg: 76.75695092460968
    mean_lift_N: 0.1643202699534308
    mean_lift_gf: 16.75600433924233
    mean_drag_N: 0.07662380009914124
    lift_to_drag: 2.144506925274154
    lift_coefficient: 1.3428990483324075
    aero_power_W: 0.991042095502123
    damping_power_W: 0.0
    input_power_W: 0.991042106322977
    rotation_amplitude_deg: 64.99999991975868
    alpha_midstroke_deg: 25.00000008024132
    flip_phase_deg: -0.03252506752794177
    flip_duration: .nan
    floquet_multipliers:
    - [0.07966989432394089, 0.0]
    - [0.9864979272952316, 0.0]
    stable: true
    periodicity_residual: 1.3569291875712838e-07
  verification: {status: verified, energy_balance_error: 1.0918662205757442e-08}
  stable: true
  collocation_multipliers:
  - [0.9865958465046801, 0.0]
  - [0.0796835241493895, 0.0]
  arclength: 8.637801500000002
  newton_iterations: 3
- parameter: 19.810128555167168
  frequency_hz: 19.8101285552
  initial_state: [-0.8449882600478026, -1.134464011602956, 123.70356842097038, 0.0]
  metrics:
    stroke_amplitude_deg: 71.45672330102076
    mean_lift_N: 0.14186744566328563
    mean_lift_gf: 14.466453443661763
    mean_drag_N: 0.06615387618543177
    lift_to_drag: 2.1445069260284297
    lift_coefficient: 1.3431809939164763
    aero_power_W: 0.7948375836323616
    damping_power_W: 0.0
    input_power_W: 0.7948375922961554
    rotation_amplitude_deg: 64.99999990644832
    alpha_midstroke_deg: 25.000000093551673
    flip_phase_deg: -0.03685093475518406
    flip_duration: .nan
    floquet_multipliers:
    - [0.08351952183519562, 0.0]
    - [1.1217026251550757, 0.0]
    stable: false
    periodicity_residual: 4.458484225383316e-08
  verification: {status: verified, energy_balance_error: 1.0900080566731836e-08}
  stable: false
  collocation_multipliers:
  - [1.121639839794618, 0.0]
  - [0.08351227864501043, 0.0]
  arclength: 8.837801500000001
  newton_iterations: 3
- parameter: 19.697824046629304
  frequency_hz: 19.6978240466
  initial_state: [-0.8694327132943822, -1.1344640107147546, 104.36424159175618, 0.0]
  metrics:
    stroke_amplitude_deg: 66.4748701146449
    mean_lift_N: 0.12143600443967324
    mean_lift_gf: 12.383026256639448
    mean_drag_N: 0.0566265386757176
    lift_to_drag: 2.1445069269569714
    lift_coefficient: 1.3437192478593871
    aero_power_W: 0.6294693072635785
    damping_power_W: 0.0
    input_power_W: 0.6294693140029954
    rotation_amplitude_deg: 64.99999989010699
    alpha_midstroke_deg: 25.00000010989301
    flip_phase_deg: -8.276563214914778e-05
    flip_duration: .nan
    floquet_multipliers:
    - [0.08914230762197661, 0.0]
    - [1.2395830119329527, 0.0]
    stable: false
    periodicity_residual: 5.967605882496252e-07
  verification: {status: verified, energy_balance_error: 1.0706505882817322e-08}
  stable: false
  collocation_multipliers:
  - [1.2395740567921925, 0.0]
  - [0.08914183086603167, 0.0]
  arclength: 9.0378015
  newton_iterations: 3
- parameter: 19.552362302552535
  frequency_hz: 19.5523623026
  initial_state: [-0.8689005607044863, -1.134464009416339, 87.53892010371496, 0.0]
  metrics:
    stroke_amplitude_deg: 61.985579843197804
    mean_lift_N: 0.10409044102429772
    mean_lift_gf: 10.614271032849926
    mean_drag_N: 0.04853816962011498
    lift_to_drag: 2.1445069280313573
    lift_coefficient: 1.3444467676702225
    aero_power_W: 0.4996358468283247
    damping_power_W: 0.0
    input_power_W: 0.49963585215035083
    rotation_amplitude_deg: 64.99999987125165
    alpha_midstroke_deg: 25.000000128748354
    flip_phase_deg: 0.03006628654737146
    flip_duration: .nan
    floquet_multipliers:
    - [0.09603736834235899, 0.0]
    - [1.3351332906964648, 0.0]
    stable: false
    periodicity_residual: 3.221750464163805e-08
  verification: {status: verified, energy_balance_error: 1.0651809973612534e-08}
  stable: false
  collocation_multipliers:
  - [1.335116826230458, 0.0]
  - [0.09603583707136742, 0.0]
  arclength: 9.2378015
  newton_iterations: 3
- parameter: 19.391502066736148
  frequency_hz: 19.3915020667
  initial_state: [-0.8525431956092409, -1.134464007488502, 72.94535351039704, 0.0]
  metrics:
    stroke_amplitude_deg: 57.81132785394383
    mean_lift_N: 0.08911927539647325
    mean_lift_gf: 9.087637001062877
    mean_drag_N: 0.041557000436355185
    lift_to_drag: 2.144506929294861
    lift_coefficient: 1.34535044520688
    aero_power_W: 0.39595964156287394
    damping_power_W: 0.0
    input_power_W: 0.3959596457554877
    rotation_amplitude_deg: 64.9999998491455
    alpha_midstroke_deg: 25.000000150854508
    flip_phase_deg: 0.00821490238454264
    flip_duration: .nan
    floquet_multipliers:
    - [0.10436543990879721, 0.0]
    - [1.4108478738158712, 0.0]
    stable: false
    periodicity_residual: 2.6581742238535817e-09
  verification: {status: verified, energy_balance_error: 1.0588487491374277e-08}
  stable: false
  collocation_multipliers:
  - [1.4108404082473678, 0.0]
  - [0.10436481113488982, 0.0]
  arclength: 9.437801499999999
  newton_iterations: 3
- parameter: 19.222931608034823
  frequency_hz: 19.222931608
  initial_state: [-0.8247881929962995, -1.1344640045159406, 60.138733402038945, 0.0]
  metrics:
    stroke_amplitude_deg: 53.78994947642754
    mean_lift_N: 0.07587811773163108
    mean_lift_gf: 7.737414686119224
    mean_drag_N: 0.035382547214399755
    lift_to_drag: 2.1445069308280527
    lift_coefficient: 1.3464418623845857
    aero_power_W: 0.3112397529219578
    damping_power_W: 0.0
    input_power_W: 0.31123975619297894
    rotation_amplitude_deg: 64.99999982242491
    alpha_midstroke_deg: 25.000000177575085
    flip_phase_deg: -0.029570520275938983
    flip_duration: .nan
    floquet_multipliers:
    - [0.11469817801223159, 0.0]
    - [1.46673620535482, 0.0]
    stable: false
    periodicity_residual: 1.9926529270191887e-07
  verification: {status: verified, energy_balance_error: 1.0509650697078733e-08}
  stable: false
  collocation_multipliers:
  - [1.4666987134536944, 0.0]
  - [0.11469505627977616, 0.0]
  arclength: 9.637801499999998
  newton_iterations: 3
- parameter: 19.05076082063494
  frequency_hz: 19.0507608206
  initial_state: [-0.7873743090567293, -1.1344639996648411, 48.735260416142026, 0.0]
  metrics:
    stroke_amplitude_deg: 49.77508714737254
    mean_lift_N: 0.06387789131856521
    mean_lift_gf: 6.5137321428382995
    mean_drag_N: 0.02978674973839331
    lift_to_drag: 2.1445069327665007
    lift_coefficient: 1.3477658100535812
    aero_power_W: 0.2405760319013168
    damping_power_W: 0.0
    input_power_W: 0.2405760344160061
    rotation_amplitude_deg: 64.99999978879464
    alpha_midstroke_deg: 25.000000211205354
    flip_phase_deg: -0.022591255832052716
    flip_duration: .nan
    floquet_multipliers:
    - [0.12819205740363304, 0.0]
    - [1.499081851548666, 0.0]
    stable: false
    periodicity_residual: 4.1785883752326125e-07
  verification: {status: verified, energy_balance_error: 1.0452783977397933e-08}
  stable: false
  collocation_multipliers:
  - [1.4990936579567555, 0.0]
  - [0.12819358784886425, 0.0]
  arclength: 9.837801499999998
  newton_iterations: 3
- parameter: 18.878160502937224
  frequency_hz: 18.8781605029
  initial_state: [-0.7399491471078424, -1.134463991011314, 38.38066432427767, 0.0]
  metrics:
    stroke_amplitude_deg: 45.589340768619344
    mean_lift_N: 0.052683922784506926
    mean_lift_gf: 5.372265022663899
    mean_drag_N: 0.024566916485816142
    lift_to_drag: 2.144506935370758
    lift_coefficient: 1.349412419378651
    aero_power_W: 0.1803654045690059
    damping_power_W: 0.0
    input_power_W: 0.18036540645378332
    rotation_amplitude_deg: 64.99999974387153
    alpha_midstroke_deg: 25.000000256128477
    flip_phase_deg: -0.014251736512169273
    flip_duration: .nan
    floquet_multipliers:
    - [0.14739214414245394, 0.0]
    - [1.4977834124571863, 0.0]
    stable: false
    periodicity_residual: 5.580638940651129e-07
  verification: {status: verified, energy_balance_error: 1.0449772240300624e-08}
  stable: false
  collocation_multipliers:
  - [1.497832885118552, 0.0]
  - [0.14739672185401353, 0.0]
  arclength: 10.037801499999997
  newton_iterations: 3
- parameter: 18.70978377683035
  frequency_hz: 18.7097837768
  initial_state: [-0.6787779956371474, -1.1344639728387225, 28.626601559587165, 0.0]
  metrics:
    stroke_amplitude_deg: 40.90438512148281
    mean_lift_N: 0.04172663910817568
    mean_lift_gf: 4.254933041168562
    mean_drag_N: 0.01945745119496579
    lift_to_drag: 2.144506939273299
    lift_coefficient: 1.351601616141958
    aero_power_W: 0.1273006667915728
    damping_power_W: 0.0
    input_power_W: 0.1273006681213411
    rotation_amplitude_deg: 64.99999967705389
    alpha_midstroke_deg: 25.000000322946104
    flip_phase_deg: 0.006605057525926668
    flip_duration: .nan
    floquet_multipliers:
    - [0.17964044007200797, 0.0]
    - [1.4352927330275178, 0.0]
    stable: false
    periodicity_residual: 3.517416320860985e-07
  verification: {status: verified, energy_balance_error: 1.0445886442365031e-08}
  stable: false
  collocation_multipliers:
  - [1.4352445092649024, 0.0]
  - [0.17963432457384942, 0.0]
  arclength: 10.237801499999996
  newton_iterations: 3
- parameter: 18.56517376747472
  frequency_hz: 18.5651737675
  initial_state: [-0.5845769534775345, -1.1344639123858498, 18.19263461723006, 0.0]
  metrics:
    stroke_amplitude_deg: 34.479887186130505
    mean_lift_N: 0.029270754451844253
    mean_lift_gf: 2.9847862880641456
    mean_drag_N: 0.013649176790623187
    lift_to_drag: 2.1445069472580127
    lift_coefficient: 1.355241768764088
    aero_power_W: 0.07496533440923128
    damping_power_W: 0.0
    input_power_W: 0.07496533519284
    rotation_amplitude_deg: 64.99999954185766
    alpha_midstroke_deg: 25.000000458142335
    flip_phase_deg: 0.03262643669136639
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.27094269165008533, 0.0]
    - [1.1773955897581139, 0.0]
    stable: false
    periodicity_residual: 3.565862163244456e-07
  verification: {status: verified, energy_balance_error: 1.0452947586550461e-08}
  stable: false
  collocation_multipliers:
  - [1.177378988975012, 0.0]
  - [0.2709389540044762, 0.0]
  arclength: 10.437801499999996
  newton_iterations: 4
- parameter: 18.59592223299422
  frequency_hz: 18.595922233
  initial_state: [-0.48910694645371716, -1.1344637435072744, 11.143528208621966, 0.0]
  metrics:
    stroke_amplitude_deg: 28.475755474998728
    mean_lift_N: 0.02009123162658601
    mean_lift_gf: 2.0487354628324668
    mean_drag_N: 0.009368694998996657
    lift_to_drag: 2.1445069594791684
    lift_coefficient: 1.3593559084094873
    aero_power_W: 0.04274484900866367
    damping_power_W: 0.0
    input_power_W: 0.042744849462322654
    rotation_amplitude_deg: 64.99999933772766
    alpha_midstroke_deg: 25.000000662272345
    flip_phase_deg: 0.02391015899998833
    flip_duration: .nan
    floquet_multipliers:
    - [0.5509951727188717, 0.29263182238554303]
    - [0.5509951727188717, -0.29263182238554303]
    stable: true
    periodicity_residual: 3.7797110169281956e-08
  verification: {status: verified, energy_balance_error: 1.0613184771594831e-08}
  stable: true
  collocation_multipliers:
  - [0.5509778805335627, 0.29262838105266886]
  - [0.5509778805335627, -0.29262838105266886]
  arclength: 10.537801499999995
  newton_iterations: 5
- parameter: 18.712310019532058
  frequency_hz: 18.7123100195
  initial_state: [-0.4389645876427617, -1.1344635413158004, 8.428395864995156, 0.0]
  metrics:
    stroke_amplitude_deg: 25.438898424643178
    mean_lift_N: 0.01626382371144318
    mean_lift_gf: 1.6584484723573472
    mean_drag_N: 0.007583945377282778
    lift_to_drag: 2.144506968649909
    lift_coefficient: 1.3617074662318238
    aero_power_W: 0.031180486537584547
    damping_power_W: 0.0
    input_power_W: 0.031180486871793194
    rotation_amplitude_deg: 64.99999918605432
    alpha_midstroke_deg: 25.000000813945682
    flip_phase_deg: 0.01971783078435462
    flip_duration: .nan
    floquet_multipliers:
    - [0.4165957229399626, 0.5068370984367239]
    - [0.4165957229399626, -0.5068370984367239]
    stable: true
    periodicity_residual: 1.1156894995041038e-07
  verification: {status: verified, energy_balance_error: 1.071851918934014e-08}
  stable: true
  collocation_multipliers:
  - [0.4165948925415004, 0.5068400338235364]
  - [0.4165948925415004, -0.5068400338235364]
  arclength: 10.667801499999996
  newton_iterations: 3
- parameter: 18.87426484379429
  frequency_hz: 18.8742648438
  initial_state: [-0.39881390282857376, -1.1344632523048628, 6.639024589920475, 0.0]
  metrics:
    stroke_amplitude_deg: 23.045591167214187
    mean_lift_N: 0.013599365486610322
    mean_lift_gf: 1.3867493472909018
    mean_drag_N: 0.006341488102209722
    lift_to_drag: 2.144506978081621
    lift_coefficient: 1.36368926270163
    aero_power_W: 0.023872552946317026
    damping_power_W: 0.0
    input_power_W: 0.023872553207732378
    rotation_amplitude_deg: 64.99999903100789
    alpha_midstroke_deg: 25.00000096899211
    flip_phase_deg: 0.0004921921705121683
    flip_duration: .nan
    floquet_multipliers:
    - [0.28454617510918057, 0.6204802502550916]
    - [0.28454617510918057, -0.6204802502550916]
    stable: true
    periodicity_residual: 8.32431039418293e-09
  verification: {status: verified, energy_balance_error: 1.0950456320979119e-08}
  stable: true
  collocation_multipliers:
  - [0.2845467701290194, 0.6204823782766586]
  - [0.2845467701290194, -0.6204823782766586]
  arclength: 10.836801499999996
  newton_iterations: 3
- parameter: 19.070122668778694
  frequency_hz: 19.0701226688
  initial_state: [-0.36522811610466066, -1.1344628493713387, 5.368845688788761, 0.0]
  metrics:
    stroke_amplitude_deg: 21.06367680672471
    mean_lift_N: 0.01161253608849782
    mean_lift_gf: 1.184149132323252
    mean_drag_N: 0.005415014338421793
    lift_to_drag: 2.144506987932057
    lift_coefficient: 1.3654138680413308
    aero_power_W: 0.01885867945480686
    damping_power_W: 0.0
    input_power_W: 0.018858679666355422
    rotation_amplitude_deg: 64.99999886985798
    alpha_midstroke_deg: 25.000001130142028
    flip_phase_deg: 0.019532075640173438
    flip_duration: .nan
    floquet_multipliers:
    - [0.15662456542027303, 0.6877926695024758]
    - [0.15662456542027303, -0.6877926695024758]
    stable: true
    periodicity_residual: 5.403851736986508e-08
  verification: {status: verified, energy_balance_error: 1.1217570218689774e-08}
  stable: true
  collocation_multipliers:
  - [0.15662122672225035, 0.6877838350101922]
  - [0.15662122672225035, -0.6877838350101922]
  arclength: 11.036801499999996
  newton_iterations: 3
- parameter: 19.267680846680246
  frequency_hz: 19.2676808467
  initial_state: [-0.3393757783277512, -1.13446236834724, 4.516419945588851, 0.0]
  metrics:
    stroke_amplitude_deg: 19.548093609954215
    mean_lift_N: 0.010220098753333786
    mean_lift_gf: 1.0421600397009974
    mean_drag_N: 0.004765710145533838
    lift_to_drag: 2.144506997118048
    lift_coefficient: 1.366784217693972
    aero_power_W: 0.01558478879527866
    damping_power_W: 0.0
    input_power_W: 0.015584788915792515
    rotation_amplitude_deg: 64.99999872013126
    alpha_midstroke_deg: 25.000001279868737
    flip_phase_deg: -0.0033050353262577205
    flip_duration: .nan
    floquet_multipliers:
    - [0.04737902498906356, 0.7217851611484418]
    - [0.04737902498906356, -0.7217851611484418]
    stable: true
    periodicity_residual: 8.057195745515484e-08
  verification: {status: verified, energy_balance_error: 7.732787174100921e-09}
  stable: true
  collocation_multipliers:
  - [0.04734088030131871, 0.7217886773253424]
  - [0.04734088030131871, -0.7217886773253424]
  arclength: 11.236801499999995
  newton_iterations: 2
- parameter: 19.466059146126074
  frequency_hz: 19.4660591461
  initial_state: [-0.3182302503397825, -1.1344617992484738, 3.893084612408257, 0.0]
  metrics:
    stroke_amplitude_deg: 18.313825299283806
    mean_lift_N: 0.009163592501552124
    mean_lift_gf: 0.9344263842955672
    mean_drag_N: 0.004273053189442944
    lift_to_drag: 2.144507005948769
    lift_coefficient: 1.3679307998672339
    aero_power_W: 0.013241900685859367
    damping_power_W: 0.0
    input_power_W: 0.01324190083299997
    rotation_amplitude_deg: 64.99999857657305
    alpha_midstroke_deg: 25.00000142342695
    flip_phase_deg: 0.01972876866807613
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04859837989559598, 0.7366815858406166]
    - [-0.04859837989559598, -0.7366815858406166]
    stable: true
    periodicity_residual: 8.237826181095583e-08
  verification: {status: verified, energy_balance_error: 1.1111743349878235e-08}
  stable: true
  collocation_multipliers:
  - [-0.048611722837274496, 0.7366955766187558]
  - [-0.048611722837274496, -0.7366955766187558]
  arclength: 11.436801499999994
  newton_iterations: 2
- parameter: 19.66490130193003
  frequency_hz: 19.6649013019
  initial_state: [-0.30030737244675076, -1.1344611326199845, 3.4131177051444404, 0.0]
  metrics:
    stroke_amplitude_deg: 17.270911685246023
    mean_lift_N: 0.008323001751793247
    mean_lift_gf: 0.8487099826947273
    mean_drag_N: 0.0038810792854558807
    lift_to_drag: 2.144507014577933
    lift_coefficient: 1.368921322931297
    aero_power_W: 0.011469904666132883
    damping_power_W: 0.0
    input_power_W: 0.011469904801093616
    rotation_amplitude_deg: 64.99999843663849
    alpha_midstroke_deg: 25.00000156336151
    flip_phase_deg: -0.02098959732637822
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.13419013573481295, 0.7390671728559657]
    - [-0.13419013573481295, -0.7390671728559657]
    stable: true
    periodicity_residual: 2.8008853856410382e-08
  verification: {status: verified, energy_balance_error: 1.176650860677928e-08}
  stable: true
  collocation_multipliers:
  - [-0.1341974326474845, 0.7390786909971245]
  - [-0.1341974326474845, -0.7390786909971245]
  arclength: 11.636801499999994
  newton_iterations: 2
- parameter: 19.864033512438127
  frequency_hz: 19.8640335124
  initial_state: [-0.28475279337423287, -1.1344603589116513, 3.0303941877518272, 0.0]
  metrics:
    stroke_amplitude_deg: 16.367920086412955
    mean_lift_N: 0.007632465636898478
    mean_lift_gf: 0.7782948954942287
    mean_drag_N: 0.0035590770068449447
    lift_to_drag: 2.1445070230903815
    lift_coefficient: 1.3697949423683693
    aero_power_W: 0.010078391018913509
    damping_power_W: 0.0
    input_power_W: 0.01007839114077467
    rotation_amplitude_deg: 64.99999829888314
    alpha_midstroke_deg: 25.000001701116858
    flip_phase_deg: 0.014795388533929107
    flip_duration: .nan
    floquet_multipliers:
    - [-0.2112016403638443, 0.7326385563751532]
    - [-0.2112016403638443, -0.7326385563751532]
    stable: true
    periodicity_residual: 4.419769665358496e-08
  verification: {status: verified, energy_balance_error: 1.2091330856713227e-08}
  stable: true
  collocation_multipliers:
  - [-0.21120443675041867, 0.7326371682598096]
  - [-0.21120443675041867, -0.7326371682598096]
  arclength: 11.836801499999993
  newton_iterations: 2
- parameter: 20.063360015894048
  frequency_hz: 20.0633600159
  initial_state: [-0.2710231381431845, -1.1344594682404303, 2.7173288902400623, 0.0]
  metrics:
    stroke_amplitude_deg: 15.572326871695617
    mean_lift_N: 0.007051877959588454
    mean_lift_gf: 0.7190914287334057
    mean_drag_N: 0.0032883445266847183
    lift_to_drag: 2.144507031536047
    lift_coefficient: 1.3705756258485633
    aero_power_W: 0.008955263948013938
    damping_power_W: 0.0
    input_power_W: 0.008955264058717502
    rotation_amplitude_deg: 64.99999816240401
    alpha_midstroke_deg: 25.000001837595985
    flip_phase_deg: 0.02287920378772694
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2808824148906224, 0.7197227612163539]
    - [-0.2808824148906224, -0.7197227612163539]
    stable: true
    periodicity_residual: 2.5087283480184515e-08
  verification: {status: verified, energy_balance_error: 1.236184255932412e-08}
  stable: true
  collocation_multipliers:
  - [-0.2808827708421875, 0.7197174752830078]
  - [-0.2808827708421875, -0.7197174752830078]
  arclength: 12.036801499999992
  newton_iterations: 2
- parameter: 20.26282336068943
  frequency_hz: 20.2628233607
  initial_state: [-0.2587485981977008, -1.1344584503188035, 2.456191625044706, 0.0]
  metrics:
    stroke_amplitude_deg: 14.862083999580765
    mean_lift_N: 0.006555014737290441
    mean_lift_gf: 0.6684254803924318
    mean_drag_N: 0.0030566534010722395
    lift_to_drag: 2.14450703995128
    lift_coefficient: 1.3712824043274379
    aero_power_W: 0.008029476756593936
    damping_power_W: 0.0
    input_power_W: 0.008029476857959414
    rotation_amplitude_deg: 64.99999802659588
    alpha_midstroke_deg: 25.00000197340413
    flip_phase_deg: 0.0004056688744645492
    flip_duration: .nan
    floquet_multipliers:
    - [-0.344159590255237, 0.7019006512013362]
    - [-0.344159590255237, -0.7019006512013362]
    stable: true
    periodicity_residual: 6.8996529085049105e-09
  verification: {status: verified, energy_balance_error: 1.2624169706702185e-08}
  stable: true
  collocation_multipliers:
  - [-0.34415913698249, 0.7018964015073094]
  - [-0.34415913698249, -0.7018964015073094]
  arclength: 12.236801499999991
  newton_iterations: 2
- parameter: 20.462386832162398
  frequency_hz: 20.4623868322
  initial_state: [-0.247664641022793, -1.134457294413321, 2.234963242293213, 0.0]
  metrics:
    stroke_amplitude_deg: 14.22150203510622
    mean_lift_N: 0.006123805847213336
    mean_lift_gf: 0.6244544107532477
    mean_drag_N: 0.002855577393578383
    lift_to_drag: 2.1445070482013686
    lift_coefficient: 1.3719253079398255
    aero_power_W: 0.007253477652490708
    damping_power_W: 0.0
    input_power_W: 0.00725347774597222
    rotation_amplitude_deg: 64.99999789103514
    alpha_midstroke_deg: 25.000002108964868
    flip_phase_deg: 0.02451212017212153
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.40175407232003557, 0.6803050119380787]
    - [-0.40175407232003557, -0.6803050119380787]
    stable: true
    periodicity_residual: 1.3623183969667279e-09
  verification: {status: verified, energy_balance_error: 1.2887819572256607e-08}
  stable: true
  collocation_multipliers:
  - [-0.40175466829435313, 0.6803042558866977]
  - [-0.40175466829435313, -0.6803042558866977]
  arclength: 12.43680149999999
  newton_iterations: 2
- parameter: 20.662025798864736
  frequency_hz: 20.6620257989
  initial_state: [-0.23757469320950533, -1.134455989319096, 2.0451554969761725, 0.0]
  metrics:
    stroke_amplitude_deg: 13.638937357412262
    mean_lift_N: 0.005745288012943808
    mean_lift_gf: 0.5858563335026546
    mean_drag_N: 0.0026790716284980924
    lift_to_drag: 2.1445070567839424
    lift_coefficient: 1.3725162900182741
    aero_power_W: 0.006594075871616694
    damping_power_W: 0.0
    input_power_W: 0.006594075958353194
    rotation_amplitude_deg: 64.99999775541289
    alpha_midstroke_deg: 25.0000022445871
    flip_phase_deg: -0.014142887341389113
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.45424824608341385, 0.655779346684498]
    - [-0.45424824608341385, -0.655779346684498]
    stable: true
    periodicity_residual: 1.6432409544090204e-09
  verification: {status: verified, energy_balance_error: 1.3153700453962534e-08}
  stable: true
  collocation_multipliers:
  - [-0.45424929815930853, 0.6557799245665011]
  - [-0.45424929815930853, -0.6557799245665011]
  arclength: 12.63680149999999
  newton_iterations: 2
- parameter: 20.86172308541167
  frequency_hz: 20.8617230854
  initial_state: [-0.22832821443769302, -1.1344545233392145, 1.8805752752133058, 0.0]
  metrics:
    stroke_amplitude_deg: 13.105512865705553
    mean_lift_N: 0.005409859411981816
    mean_lift_gf: 0.5516521352329099
    mean_drag_N: 0.0025226587031072934
    lift_to_drag: 2.144507065231695
    lift_coefficient: 1.3730620228717694
    aero_power_W: 0.006027317592504982
    damping_power_W: 0.0
    input_power_W: 0.006027317673399503
    rotation_amplitude_deg: 64.9999976194981
    alpha_midstroke_deg: 25.000002380501897
    flip_phase_deg: 0.017011698487757607
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5021260876883955, 0.628971935145884]
    - [-0.5021260876883955, -0.628971935145884]
    stable: true
    periodicity_residual: 7.293773495101735e-09
  verification: {status: verified, energy_balance_error: 1.3421313675474486e-08}
  stable: true
  collocation_multipliers:
  - [-0.5021285515498126, 0.628975081270227]
  - [-0.5021285515498126, -0.628975081270227]
  arclength: 12.83680149999999
  newton_iterations: 2
- parameter: 21.061466333678883
  frequency_hz: 21.0614663337
  initial_state: [-0.21980706960378768, -1.1344528842664758, 1.7365824489074142, 0.0]
  metrics:
    stroke_amplitude_deg: 12.614275518388913
    mean_lift_N: 0.005110220594595067
    mean_lift_gf: 0.5210974792202299
    mean_drag_N: 0.002382934827953535
    lift_to_drag: 2.144507073650741
    lift_coefficient: 1.3735686991830505
    aero_power_W: 0.005535437642260699
    damping_power_W: 0.0
    input_power_W: 0.0055354377180473185
    rotation_amplitude_deg: 64.99999748311292
    alpha_midstroke_deg: 25.000002516887086
    flip_phase_deg: 0.015064158424189695
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.545798195684585, 0.6003927835137984]
    - [-0.545798195684585, -0.6003927835137984]
    stable: true
    periodicity_residual: 1.566231419585251e-08
  verification: {status: verified, energy_balance_error: 1.3691170062433513e-08}
  stable: true
  collocation_multipliers:
  - [-0.545803034756759, 0.6003981287299734]
  - [-0.545803034756759, -0.6003981287299734]
  arclength: 13.036801499999989
  newton_iterations: 2
- parameter: 21.261246417651563
  frequency_hz: 21.2612464177
  initial_state: [-0.2119166721169731, -1.1344510593738308, 1.6096233527002564, 0.0]
  metrics:
    stroke_amplitude_deg: 12.159675596103202
    mean_lift_N: 0.004840701575177709
    mean_lift_gf: 0.4936141878396505
    mean_drag_N: 0.0022572560451226253
    lift_to_drag: 2.144507082232551
    lift_coefficient: 1.3740402710190496
    aero_power_W: 0.005104958705108159
    damping_power_W: 0.0
    input_power_W: 0.005104958776390148
    rotation_amplitude_deg: 64.99999734611859
    alpha_midstroke_deg: 25.000002653881413
    flip_phase_deg: -0.018096696275213812
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5856189435844035, 0.5704467979767367]
    - [-0.5856189435844035, -0.5704467979767367]
    stable: true
    periodicity_residual: 2.601489464368712e-08
  verification: {status: verified, energy_balance_error: 1.3963283958657823e-08}
  stable: true
  collocation_multipliers:
  - [-0.5856223588498394, 0.5704501557276944]
  - [-0.5856223588498394, -0.5704501557276944]
  arclength: 13.236801499999988
  newton_iterations: 2
- parameter: 21.46105644869495
  frequency_hz: 21.4610564487
  initial_state: [-0.20457999651679543, -1.1344490354047636, 1.4969252765256942, 0.0]
  metrics:
    stroke_amplitude_deg: 11.737196905899355
    mean_lift_N: 0.004596817079894249
    mean_lift_gf: 0.4687448904462022
    mean_drag_N: 0.0021435308372502264
    lift_to_drag: 2.14450709082924
    lift_coefficient: 1.374481246845761
    aero_power_W: 0.004725458112368561
    damping_power_W: 0.0
    input_power_W: 0.004725458179645663
    rotation_amplitude_deg: 64.99999720840394
    alpha_midstroke_deg: 25.00000279159606
    flip_phase_deg: 0.016668845787646627
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6218993540819506, 0.539465491464427]
    - [-0.6218993540819506, -0.539465491464427]
    stable: true
    periodicity_residual: 2.5089959986587454e-08
  verification: {status: verified, energy_balance_error: 1.4237159601098016e-08}
  stable: true
  collocation_multipliers:
  - [-0.6218995813252994, 0.5394652959015954]
  - [-0.6218995813252994, -0.5394652959015954]
  arclength: 13.436801499999987
  newton_iterations: 2
- parameter: 21.66089112825095
  frequency_hz: 21.6608911283
  initial_state: [-0.19773339610399196, -1.134446798549098, 1.3962893880491285, 0.0]
  metrics:
    stroke_amplitude_deg: 11.343118597537938
    mean_lift_N: 0.004374962796411418
    mean_lift_gf: 0.4461220494675978
    mean_drag_N: 0.002040078485865547
    lift_to_drag: 2.1445070994684046
    lift_coefficient: 1.374894424024583
    aero_power_W: 0.0043887408870871975
    damping_power_W: 0.0
    input_power_W: 0.0043887409507814
    rotation_amplitude_deg: 64.99999706988163
    alpha_midstroke_deg: 25.000002930118363
    flip_phase_deg: -0.01413622458348753
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6549142102731433, 0.5077185226237846]
    - [-0.6549142102731433, -0.5077185226237846]
    stable: true
    periodicity_residual: 2.2422162339490566e-08
  verification: {status: verified, energy_balance_error: 1.4513092343393588e-08}
  stable: true
  collocation_multipliers:
  - [-0.6549118227550658, 0.5077163589237413]
  - [-0.6549118227550658, -0.5077163589237413]
  arclength: 13.636801499999986
  newton_iterations: 2
- parameter: 21.860746314566423
  frequency_hz: 21.8607463146
  initial_state: [-0.19132362608900894, -1.1344443344365813, 1.3059479843128936, 0.0]
  metrics:
    stroke_amplitude_deg: 10.974327352694678
    mean_lift_N: 0.004172203154635587
    mean_lift_gf: 0.4254463200619566
    mean_drag_N: 0.0019455301121400355
    lift_to_drag: 2.1445071081661466
    lift_coefficient: 1.375283486045081
    aero_power_W: 0.004088271024859121
    damping_power_W: 0.0
    input_power_W: 0.004088271085329988
    rotation_amplitude_deg: 64.99999693047803
    alpha_midstroke_deg: 25.00000306952196
    flip_phase_deg: -0.017725147766036786
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6849087552706206, 0.47543007745879406]
    - [-0.6849087552706206, -0.47543007745879406]
    stable: true
    periodicity_residual: 1.703163215829289e-08
  verification: {status: verified, energy_balance_error: 1.4791305607406378e-08}
  stable: true
  collocation_multipliers:
  - [-0.6849046182579022, 0.4754267553338247]
  - [-0.6849046182579022, -0.4754267553338247]
  arclength: 13.836801499999986
  newton_iterations: 2
- parameter: 22.060618724028203
  frequency_hz: 22.060618724
  initial_state: [-0.18530565763230342, -1.1344416281254444, 1.2244626084792558, 0.0]
  metrics:
    stroke_amplitude_deg: 10.628199254131832
    mean_lift_N: 0.003986118779177815
    mean_lift_gf: 0.40647099459834035
    mean_drag_N: 0.0018587575428008045
    lift_to_drag: 2.1445071169268637
    lift_coefficient: 1.3756503208237278
    aero_power_W: 0.003818769726572286
    damping_power_W: 0.0
    input_power_W: 0.0038187697841286757
    rotation_amplitude_deg: 64.99999679013291
    alpha_midstroke_deg: 25.00000320986709
    flip_phase_deg: -0.0077452389981647485
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7121041433807103, 0.4427864494170416]
    - [-0.7121041433807103, -0.4427864494170416]
    stable: true
    periodicity_residual: 9.179156482722072e-09
  verification: {status: verified, energy_balance_error: 1.5071971611110407e-08}
  stable: true
  collocation_multipliers:
  - [-0.7120989403843012, 0.44278262624544595]
  - [-0.7120989403843012, -0.44278262624544595]
  arclength: 14.036801499999985
  newton_iterations: 2
- parameter: 22.260505720724066
  frequency_hz: 22.2605057207
  initial_state: [-0.17964104475191095, -1.1344386640904809, 1.1506500790082852, 0.0]
  metrics:
    stroke_amplitude_deg: 10.302495983856913
    mean_lift_N: 0.003814694755802665
    mean_lift_gf: 0.3889906090053856
    mean_drag_N: 0.001778821207909106
    lift_to_drag: 2.144507125753578
    lift_coefficient: 1.3759967324509947
    aero_power_W: 0.003575925863172529
    damping_power_W: 0.0
    input_power_W: 0.0035759259180819184
    rotation_amplitude_deg: 64.99999664879626
    alpha_midstroke_deg: 25.00000335120374
    flip_phase_deg: -0.003380336996822476
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7367011136736122, 0.4099438781906941]
    - [-0.7367011136736122, -0.4099438781906941]
    stable: true
    periodicity_residual: 5.087668979368752e-09
  verification: {status: verified, energy_balance_error: 1.5355292808941073e-08}
  stable: true
  collocation_multipliers:
  - [-0.7366949004276394, 0.40993989224883637]
  - [-0.7366949004276394, -0.40993989224883637]
  arclength: 14.236801499999984
  newton_iterations: 2
- parameter: 22.460405165149925
  frequency_hz: 22.4604051651
  initial_state: [-0.17429668309950028, -1.1344354262111176, 1.0835278237984365, 0.0]
  metrics:
    stroke_amplitude_deg: 9.995291845610852
    mean_lift_N: 0.0036562373223793954
    mean_lift_gf: 0.37283244761252776
    mean_drag_N: 0.0017049312932122082
    lift_to_drag: 2.1445071346486886
    lift_coefficient: 1.3763244262684826
    aero_power_W: 0.0033561834682838986
    damping_power_W: 0.0
    input_power_W: 0.0033561835207789833
    rotation_amplitude_deg: 64.99999650642854
    alpha_midstroke_deg: 25.000003493571462
    flip_phase_deg: -0.004709834023082753
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7588814264890218, 0.3770334889483406]
    - [-0.7588814264890218, -0.3770334889483406]
    stable: true
    periodicity_residual: 1.626265348387871e-09
  verification: {status: verified, energy_balance_error: 1.5641303386147158e-08}
  stable: true
  collocation_multipliers:
  - [-0.7588746662508532, 0.37702968081341504]
  - [-0.7588746662508532, -0.37702968081341504]
  arclength: 14.436801499999984
  newton_iterations: 2
- parameter: 22.66031530347285
  frequency_hz: 22.6603153035
  initial_state: [-0.1692438518594637, -1.1344318977594388, 1.0222728268141699, 0.0]
  metrics:
    stroke_amplitude_deg: 9.704917477747808
    mean_lift_N: 0.0035093107560239855
    mean_lift_gf: 0.35785010742954887
    mean_drag_N: 0.0016364183101342732
    lift_to_drag: 2.144507143614175
    lift_coefficient: 1.376635002953752
    aero_power_W: 0.0031565831996114902
    damping_power_W: 0.0
    input_power_W: 0.0031565832498961126
    rotation_amplitude_deg: 64.99999636299262
    alpha_midstroke_deg: 25.000003637007378
    flip_phase_deg: -0.01093551871329854
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7788115197751929, 0.344166077576198]
    - [-0.7788115197751929, -0.344166077576198]
    stable: true
    periodicity_residual: 4.993792590796869e-09
  verification: {status: verified, energy_balance_error: 1.5930079584557557e-08}
  stable: true
  collocation_multipliers:
  - [-0.7788048028831929, 0.3441625743070016]
  - [-0.7788048028831929, -0.3441625743070016]
  arclength: 14.636801499999983
  newton_iterations: 2
- parameter: 22.860234685172728
  frequency_hz: 22.8602346852
  initial_state: [-0.16445746391777297, -1.1344280613881514, 0.9661903521472446, 0.0]
  metrics:
    stroke_amplitude_deg: 9.429915835221168
    mean_lift_N: 0.00337268887591287
    mean_lift_gf: 0.3439185528098658
    mean_drag_N: 0.0015727104811669803
    lift_to_drag: 2.14450715265169
    lift_coefficient: 1.3769299582075518
    aero_power_W: 0.0029746423257268006
    damping_power_W: 0.0
    input_power_W: 0.0029746423739804846
    rotation_amplitude_deg: 64.99999621845865
    alpha_midstroke_deg: 25.00000378154135
    flip_phase_deg: -0.019672738768897757
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7966447372671845, 0.31143505173699404]
    - [-0.7966447372671845, -0.31143505173699404]
    stable: true
    periodicity_residual: 1.1733736103198725e-08
  verification: {status: verified, energy_balance_error: 1.6221675740480597e-08}
  stable: true
  collocation_multipliers:
  - [-0.7966381794982264, 0.311431983191272]
  - [-0.7966381794982264, -0.311431983191272]
  arclength: 14.836801499999982
  newton_iterations: 2
- parameter: 23.06016210090516
  frequency_hz: 23.0601621009
  initial_state: [-0.15991547172108014, -1.1344238991184756, 0.9146898078414898, 0.0]
  metrics:
    stroke_amplitude_deg: 9.16900733696899
    mean_lift_N: 0.003245317298284617
    mean_lift_gf: 0.3309302665318551
    mean_drag_N: 0.001513316139087736
    lift_to_drag: 2.144507161762627
    lift_coefficient: 1.3772106855431607
    aero_power_W: 0.0028082626774088223
    damping_power_W: 0.0
    input_power_W: 0.0028082627237903364
    rotation_amplitude_deg: 64.99999607280182
    alpha_midstroke_deg: 25.000003927198172
    flip_phase_deg: -0.008585359179495362
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8125215265354968, 0.27891947793256194]
    - [-0.8125215265354968, -0.27891947793256194]
    stable: true
    periodicity_residual: 1.4090246896944617e-08
  verification: {status: verified, energy_balance_error: 1.6516087931479632e-08}
  stable: true
  collocation_multipliers:
  - [-0.8125155449454546, 0.2789168588093285]
  - [-0.8125155449454546, -0.2789168588093285]
  arclength: 15.036801499999982
  newton_iterations: 2
- parameter: 23.260096535010003
  frequency_hz: 23.260096535
  initial_state: [-0.15559839121557567, -1.1344193923279484, 0.8672659014297002, 0.0]
  metrics:
    stroke_amplitude_deg: 8.921061959960829
    mean_lift_N: 0.00312628371909
    mean_lift_gf: 0.3187922194725008
    mean_drag_N: 0.0014578098695318244
    lift_to_drag: 2.1445071709481605
    lift_coefficient: 1.377478480995923
    aero_power_W: 0.00265565920540017
    damping_power_W: 0.0
    input_power_W: 0.0026556592500507786
    rotation_amplitude_deg: 64.99999592600132
    alpha_midstroke_deg: 25.000004073998685
    flip_phase_deg: 0.01955830125284624
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.826572208346838, 0.24668585748748606]
    - [-0.826572208346838, -0.24668585748748606]
    stable: true
    periodicity_residual: 1.5457630265147464e-08
  verification: {status: verified, energy_balance_error: 1.6813380229544796e-08}
  stable: true
  collocation_multipliers:
  - [-0.8265668458698933, 0.2466838997442962]
  - [-0.8265668458698933, -0.2466838997442962]
  arclength: 15.23680149999998
  newton_iterations: 2
- parameter: 23.46003712878495
  frequency_hz: 23.4600371288
  initial_state: [-0.15148891651888735, -1.1344145217381472, 0.8234837705679738, 0.0]
  metrics:
    stroke_amplitude_deg: 8.685076667623198
    mean_lift_N: 0.0030147942707375074
    mean_lift_gf: 0.3074234596664006
    mean_drag_N: 0.0014058214859617691
    lift_to_drag: 2.14450718020929
    lift_coefficient: 1.3777345487624106
    aero_power_W: 0.0025153039307647374
    damping_power_W: 0.0
    input_power_W: 0.0025153039738105495
    rotation_amplitude_deg: 64.99999577803635
    alpha_midstroke_deg: 25.000004221963646
    flip_phase_deg: 0.00014772772664451984
    flip_duration: .nan
    floquet_multipliers:
    - [-0.8389169460357517, 0.21479083520310435]
    - [-0.8389169460357517, -0.21479083520310435]
    stable: true
    periodicity_residual: 1.704138981168108e-08
  verification: {status: verified, energy_balance_error: 1.7113562650340617e-08}
  stable: true
  collocation_multipliers:
  - [-0.8389123419764984, 0.21478936432641574]
  - [-0.8389123419764984, -0.21478936432641574]
  arclength: 15.43680149999998
  newton_iterations: 2
- parameter: 23.659983151778615
  frequency_hz: 23.6599831518
  initial_state: [-0.14757160514434056, -1.1344092674023196, 0.7829671364686862, 0.0]
  metrics:
    stroke_amplitude_deg: 8.460164345980886
    mean_lift_N: 0.0029101545309418186
    mean_lift_gf: 0.296753175747255
    mean_drag_N: 0.001357027173947945
    lift_to_drag: 2.144507189546855
    lift_coefficient: 1.3779776088605387
    aero_power_W: 0.002385881536594541
    damping_power_W: 0.0
    input_power_W: 0.002385881578148662
    rotation_amplitude_deg: 64.99999562889138
    alpha_midstroke_deg: 25.00000437110862
    flip_phase_deg: -0.02029595797809041
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8496671235677974, 0.18328155365918114]
    - [-0.8496671235677974, -0.18328155365918114]
    stable: true
    periodicity_residual: 1.5791465629215498e-08
  verification: {status: verified, energy_balance_error: 1.7416673834794808e-08}
  stable: true
  collocation_multipliers:
  - [-0.8496635592815346, 0.1832805729031176]
  - [-0.8496635592815346, -0.1832805729031176]
  arclength: 15.63680149999998
  newton_iterations: 2
- parameter: 23.8599339791313
  frequency_hz: 23.8599339791
  initial_state: [-0.14383261868300778, -1.1344036086929252, 0.7453887817863591, 0.0]
  metrics:
    stroke_amplitude_deg: 8.245516986559553
    mean_lift_N: 0.0028117541343185702
    mean_lift_gf: 0.2867191277672365
    mean_drag_N: 0.00131114231543737
    lift_to_drag: 2.1445071989615614
    lift_coefficient: 1.378210825464459
    aero_power_W: 0.0022662538642895576
    damping_power_W: 0.0
    input_power_W: 0.0022662539044536823
    rotation_amplitude_deg: 64.99999547855276
    alpha_midstroke_deg: 25.000004521447234
    flip_phase_deg: 0.01998754949588123
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8589270803914593, 0.15219783855855515]
    - [-0.8589270803914593, -0.15219783855855515]
    stable: true
    periodicity_residual: 1.4561719105874064e-08
  verification: {status: verified, energy_balance_error: 1.7722694068561346e-08}
  stable: true
  collocation_multipliers:
  - [-0.8589241123624187, 0.15219716289280955]
  - [-0.8589241123624187, -0.15219716289280955]
  arclength: 15.836801499999979
  newton_iterations: 2
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.14131298132610884, -1.1343993925842326, 0.7206608139011097, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129289
    mean_lift_N: 0.0027462503098209636
    mean_lift_gf: 0.2800395965820095
    mean_drag_N: 0.0012805973804359946
    lift_to_drag: 2.144507205602724
    lift_coefficient: 1.378368307099871
    aero_power_W: 0.0021877537478277574
    damping_power_W: 0.0
    input_power_W: 0.002187753787073531
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.00000462747377
    flip_phase_deg: -0.01761754588926473
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.864577250081632, 0.13069533388412263]
    - [-0.864577250081632, -0.13069533388412263]
    stable: true
    periodicity_residual: 1.3741271180427685e-08
  verification: {status: verified, energy_balance_error: 1.793884392448662e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751712925337, 0.13069485276354578]
  - [-0.8645751712925337, -0.13069485276354578]
  arclength: 15.976900436435935
  newton_iterations: 2
